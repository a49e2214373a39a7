"""Which directories flexmex may write into or replace (issue 8, "nothing lost").

A leaf (standard library only, like :mod:`flexmex.derive.integrity`): ``flexmex generate``
(:mod:`flexmex.derive.emit.pipeline`) and the runtime's output writers (:mod:`flexmex.runtime.fileio`) ask the
same functions, so the rule exists once and the data still flows one way (derive -> runtime).
"""
from __future__ import annotations

import json as _json
import os
import tempfile
from pathlib import Path

from .integrity import MANIFEST

# ----------------------------------------------------------------------------- output directories
#
# Which directories flexmex may overwrite (issue 8, "nothing lost"):
#
# * a generated model directory ``<out>/<name>/`` (``flexmex generate``) is recognised by its
#   ``manifest.json`` (``"format": "flexmex-manifest"``); generate replaces it whole, so it is
#   replaced only if every entry in it is ``manifest.json`` or a file that manifest lists or
#   that the new generation writes;
# * every other output directory (``simulate --out``: ``<out>/<spacecraft>_<law>/``;
#   ``reproduce --out`` and ``run --out``: ``<out>/`` and ``<out>/<scenario>/``) is recognised by
#   the marker file ``.flexmex-output`` that flexmex writes into it before any other file;
#   flexmex writes into such a directory only if it is new, empty or carries the marker.
#
# The functions below return the reason a path is refused (None: fine); the callers raise
# their own error class (GenerateError, UsageError), which the CLI prints as one line, exit 2.


MANIFEST_FORMAT = "flexmex-manifest"
OUTPUT_MARKER = ".flexmex-output"
OUTPUT_MARKER_TEXT = ('{"format": "flexmex-output", "format_version": 1, "note": "flexmex output: flexmex '
                      'may overwrite the files it wrote here; delete this file to protect the directory"}\n')


def read_manifest(d) -> dict | None:
    """The manifest of a generated model directory ``d``, or None if ``d`` is not one."""
    p = Path(d) / MANIFEST
    try:
        if not p.is_file():
            return None
        with open(p, "rb") as fh:
            raw = fh.read(64 << 20)
        m = _json.loads(raw)
    except (OSError, ValueError, RecursionError):
        return None
    return m if isinstance(m, dict) and m.get("format") == MANIFEST_FORMAT else None


def is_model_dir(d) -> bool:
    try:
        return Path(d).is_dir() and read_manifest(d) is not None
    except OSError:
        return False


def enclosing_model_dir(path) -> Path | None:
    """``path`` itself or its nearest ancestor that is a generated model directory, or None."""
    p = Path(os.path.abspath(path))
    for q in (p, *p.parents):
        if is_model_dir(q):
            return q
    return None


def _exists(p: Path) -> bool:
    try:
        return p.exists()
    except OSError:
        return True          # it is there, but cannot be looked at (EACCES): the caller says why


def _can_create_in(d: Path) -> bool:
    """Whether a file can be created in the existing directory d (tried: a hidden temporary
    file, removed at once; permissions alone do not say it for root or /proc-like trees)."""
    try:
        fd, tmp = tempfile.mkstemp(dir=d, prefix=".flexmex-probe-")
    except OSError:
        return False
    os.close(fd)
    try:
        os.unlink(tmp)
    except OSError:
        pass
    return True


def target_problem(path, option: str = "--out") -> str | None:
    """Why files cannot be written into the directory ``path`` (created if missing), or None:
    it is a file, a dangling link, below a file, not writable, or inside a generated model
    directory."""
    p = Path(path)
    what = f"{option} {p}"
    if p.is_symlink() and not _exists(p):
        return f"{what}: is a dangling symbolic link"
    if _exists(p) and not p.is_dir():
        return f"{what}: exists and is not a directory"
    q = Path(os.path.abspath(p))
    while not _exists(q):
        q = q.parent
    if not q.is_dir():
        return f"{what}: cannot be created: {q} is a file, not a directory"
    if not os.access(q, os.W_OK | os.X_OK) or not _can_create_in(q):
        return f"{what}: cannot write there: {q} is not writable"
    enc = enclosing_model_dir(p)
    if enc is not None:
        return (f"{what}: is inside the generated model directory {enc} (generated output, replaced whole by "
                f"'flexmex generate'): choose a directory outside it")
    return None


def output_dir_problem(d, option: str = "--out") -> str | None:
    """Why flexmex must not write its files into the directory ``d``, or None: a
    :func:`target_problem`, or ``d`` exists, is not empty and carries no OUTPUT_MARKER."""
    prob = target_problem(d, option)
    if prob:
        return prob
    d = Path(d)
    if d.is_dir():
        try:
            entries = sorted(os.listdir(d))
        except OSError as e:
            return f"{option} {d}: cannot list the directory: {e.strerror or e}"
        if entries and OUTPUT_MARKER not in entries:
            shown = ", ".join(entries[:3]) + (", ..." if len(entries) > 3 else "")
            return (f"{option} {d}: the directory exists and is not flexmex output (no {OUTPUT_MARKER} marker; "
                    f"it holds {shown}): flexmex would overwrite files in it; choose a new or empty directory")
    return None


def model_dir_problem(dest, new_files) -> str | None:
    """Why ``flexmex generate`` must not replace the directory ``dest`` (``<out>/<name>``) by a
    generation writing ``new_files``, or None: it is not a directory, or it is not empty and
    has no flexmex manifest, or it holds an entry that is neither ``manifest.json`` nor a file
    of the old manifest nor of the new generation."""
    dest = Path(dest)
    if dest.is_symlink():
        return f"{dest} is a symbolic link: generate replaces the directory and would not follow it"
    if not _exists(dest):
        return None
    if not dest.is_dir():
        return f"{dest} exists and is not a directory"
    try:
        entries = sorted(os.listdir(dest))
    except OSError as e:
        return f"{dest}: cannot list the directory: {e.strerror or e}"
    if not entries:
        return None
    man = read_manifest(dest)
    if man is None:
        return (f"{dest} exists and is not flexmex output (no flexmex {MANIFEST}): generate would replace it "
                f"and lose its files; move it away or choose another --out")
    listed = man.get("files")
    ours = {MANIFEST, *new_files, *(k for k in (listed if isinstance(listed, (dict, list)) else ())
                                     if isinstance(k, str))}
    extra = [e for e in entries if e not in ours or (dest / e).is_dir() or (dest / e).is_symlink()]
    if extra:
        shown = ", ".join(extra[:3]) + (", ..." if len(extra) > 3 else "")
        return (f"{dest} holds files flexmex did not generate ({shown}): generate replaces the directory whole "
                f"and would delete them; move them away first")
    return None
