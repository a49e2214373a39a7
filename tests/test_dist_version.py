"""The manifest's dependency versions without importlib.metadata
(flexmex.derive.emit.manifest.dist_version) are importlib.metadata.version's: for the
generator's dependencies in this environment, and on a made-up sys.path (name normalization,
the first directory wins, the header ends at the first empty line); cases it does not handle
give None (then the manifest asks importlib.metadata).

Each check runs in a fresh interpreter, as ``generate`` does: a test worker that has run other
tests may carry another finder of distributions on ``sys.meta_path`` (dist_version then answers
None, rightly, and the plain case would go unchecked)."""
from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _fresh(code: str, *args: str) -> None:
    """Run ``code`` (assertions) in a fresh interpreter; it prints ok when they hold."""
    head = "import sys\nfrom importlib import metadata\nfrom flexmex.derive.emit import manifest\n"
    proc = subprocess.run([sys.executable, "-c", head + textwrap.dedent(code) + "\nprint('ok')\n", *args],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stdout + proc.stderr


def test_dependency_versions_are_importlib_metadatas():
    _fresh("""
        for name in manifest.DEPENDENCIES:
            assert manifest.dist_version(name) is not None, name
            assert manifest.dist_version(name) == metadata.version(name), name
        assert manifest.dependency_versions() == {n: metadata.version(n) for n in manifest.DEPENDENCIES}
    """)


def _dist(root, dirname, text):
    d = root / dirname
    d.mkdir(parents=True)
    (d / "METADATA").write_text(text, encoding="utf-8")


def test_dist_version_on_a_made_up_path(tmp_path):
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    a.mkdir()
    _dist(b, "Foo_Bar-1.0.dist-info", "Metadata-Version: 2.1\nName: Foo_Bar\nVersion: 1.0\n\nVersion: 9\n")
    _dist(c, "foo.bar-2.0.dist-info", "Metadata-Version: 2.1\nName: foo.bar\nVersion: 2.0\n")
    _dist(c, "two-1.dist-info", "Name: two\nVersion: 1\n")
    _dist(c, "Two-2.dist-info", "Name: two\nVersion: 2\n")
    _dist(c, "folded-1.dist-info", "Name: folded\nVersion: 1\n  .5\n")
    _dist(c, "old-1.egg-info", "Name: old\nVersion: 1\n")
    _dist(c, "lonely-3.dist-info", "Name: lonely\nVersion: 3.1.dev0+g1\n")
    _fresh("""
        sys.path[:] = sys.argv[1:]
        for name in ("foo-bar", "Foo.Bar", "FOO__bar", "foo_bar"):
            assert manifest.dist_version(name) == metadata.version(name) == "1.0", name
        assert manifest.dist_version("lonely") == metadata.version("lonely") == "3.1.dev0+g1"
        for name in ("two", "folded", "old", "absent"):       # importlib.metadata's to decide
            assert manifest.dist_version(name) is None, name
    """, str(a), str(b), str(c), str(tmp_path / "missing"))
