"""The committed generated/ outputs: up to date, deterministic, consistent, written atomically.

* staleness: rendering every configs/*.toml gives byte-identical files to generated/<name>/
  (``flexmex generate --update`` fixes a failure); the C files are skipped while the C
  emitter (flexmex.derive.emit.c) is absent;
* determinism: two fresh interpreters with different PYTHONHASHSEED generate identical bytes;
* the manifest lists (states, inputs, parameters, velocities, outputs, structure) match the model;
* atomicity: a failing emitter, a failing second spacecraft or a failing rename leave the
  previous directory intact.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from flexmex.derive.emit import casadi as ce
from flexmex.derive.emit import equations_md, manifest, pipeline
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

REPO = Path(__file__).resolve().parent.parent
GEN = REPO / "generated"
CONFIGS = sorted((REPO / "configs").glob("*.toml"))


@pytest.fixture(scope="module")
def models():
    out = {}
    for cfg in CONFIGS:
        sc = load_spacecraft(cfg)
        out[sc.name] = (cfg, sc, derive(sc))
    return out


@pytest.fixture(scope="module")
def rendered(models):
    return {name: pipeline.render(model, pipeline.source_path(cfg), sc.sha256)
            for name, (cfg, sc, model) in models.items()}


def _tree(d: Path) -> dict[str, bytes]:
    return {f: (d / f).read_bytes() for f in sorted(os.listdir(d))}


# ----------------------------------------------------------------------------- staleness

def test_generated_dirs_match_configs(models):
    assert GEN.is_dir(), "generated/ missing: run flexmex generate --update"
    dirs = sorted(p.name for p in GEN.iterdir() if p.is_dir() and not p.name.startswith("."))
    assert dirs == sorted(models), "generated/ and configs/ disagree"
    assert not [p.name for p in GEN.iterdir() if p.name.startswith(".")], "stray temporary directories"


def test_committed_outputs_up_to_date(rendered):
    stale = []
    for name, files in rendered.items():
        committed = _tree(GEN / name) if (GEN / name).is_dir() else {}
        for f in sorted(set(files) | set(committed)):
            if files.get(f) != committed.get(f):
                stale.append(f"{name}/{f}")
    assert not stale, f"stale generated files (run `flexmex generate --update`): {stale}"


def test_check_up_to_date_reports_differences(tmp_path, models, rendered, monkeypatch):
    cfg = models["pyramid4"][0]
    monkeypatch.setattr(pipeline, "render_config", lambda p, modes=None: ("pyramid4", rendered["pyramid4"]))
    out = tmp_path / "gen"
    pipeline.write([("pyramid4", rendered["pyramid4"])], out)
    assert pipeline.check_up_to_date([cfg], out) == []
    d = out / "pyramid4"
    (d / "equations.md").write_bytes((d / "equations.md").read_bytes() + b" ")
    (d / "pyramid4.casadi").unlink()
    (d / "extra.txt").write_bytes(b"x")
    assert pipeline.check_up_to_date([cfg], out) == sorted(
        [d / "equations.md", d / "extra.txt", d / "pyramid4.casadi"])
    assert not (out / "pyramid4" / "pyramid4.casadi").exists()       # check never writes out/


def test_check_up_to_date_real_pipeline():
    """The CLI's path: pyramid4 regenerated from its file into a temporary folder."""
    assert pipeline.check_up_to_date([REPO / "configs" / "pyramid4.toml"], GEN) == []


# ----------------------------------------------------------------------------- determinism

_GEN_SCRIPT = """
import sys
from flexmex.derive.emit import pipeline
pipeline.generate([sys.argv[1]], sys.argv[2])
"""


def test_identical_across_hash_seeds(tmp_path):
    cfg = REPO / "configs" / "smallsat_cmg.toml"            # devices and appendages
    procs = []
    for seed in ("0", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        procs.append((tmp_path / f"seed{seed}", subprocess.Popen(
            [sys.executable, "-c", _GEN_SCRIPT, str(cfg), str(tmp_path / f"seed{seed}")],
            env=env, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE)))
    trees = []
    for out, pr in procs:
        _, err = pr.communicate(timeout=900)
        assert pr.returncode == 0, err.decode()
        trees.append(_tree(out / "smallsat_cmg"))
    assert trees[0] == trees[1]
    committed = _tree(GEN / "smallsat_cmg")
    assert set(trees[0]) == set(committed)
    # a different working directory gives the same (repo-relative) source path
    assert b'"source": "configs/smallsat_cmg.toml"' in trees[0]["manifest.json"]


def test_serialization_twice_same_bytes(models):
    _, _, model = models["pyramid4"]
    assert ce.serialize(ce.build(model).functions) == ce.serialize(ce.build(model).functions)


# ----------------------------------------------------------------------------- manifest

def _vars_ok(rows, vars_, with_default=False):
    assert [r["index"] for r in rows] == list(range(len(vars_)))
    assert [r["name"] for r in rows] == [v.name for v in vars_]
    assert [r["unit"] for r in rows] == [v.unit for v in vars_]
    assert [r["meaning"] for r in rows] == [v.meaning for v in vars_]
    if with_default:
        assert [r["default"] for r in rows] == [v.default for v in vars_]


@pytest.mark.parametrize("name", [p.stem for p in CONFIGS])
def test_manifest_matches_model(name, models):
    cfg, sc, model = models[name]
    man = json.loads((GEN / name / "manifest.json").read_text())
    assert man["spacecraft"] == {"name": sc.name, "description": sc.description,
                                 "source": f"configs/{cfg.name}", "sha256": sc.sha256}
    assert man["generator"]["name"] == "flexmex"
    assert man["generator"]["version"] == manifest.generator_version()
    # one version: the installed package's metadata (pyproject.toml: dynamic, from derive) is it
    from importlib.metadata import version

    assert version("flexmex") == manifest.generator_version()
    assert man["generator"]["dependencies"] == manifest.dependency_versions()
    _vars_ok(man["states"], model.states)
    _vars_ok(man["inputs"], model.inputs)
    _vars_ok(man["parameters"], model.params, with_default=True)
    _vars_ok(man["velocities"], model.velocities)
    assert [(m["index"], m["name"], m["velocity"]) for m in man["momenta"]] == \
        [(i, s.name, v.name) for i, (s, v) in enumerate(zip(model.pbar, model.velocities))]
    assert [man["states"][m["state_index"]]["name"] for m in man["momenta"]] == [s.name for s in model.pbar]
    assert [(o["index"], o["name"], o["unit"], o["meaning"]) for o in man["outputs"]] == \
        [(i, o[0], o[2], o[3]) for i, o in enumerate(model.outputs)]
    assert man["dimensions"] == {"nx": len(model.states), "nu": len(model.inputs), "np": len(model.params),
                                 "nv": len(model.velocities), "ny": len(model.outputs)}
    assert [(d["name"], d["kind"]) for d in man["structure"]["devices"]] == [(d.name, d.kind) for d in sc.devices]
    assert [(a["name"], a["modes"]) for a in man["structure"]["appendages"]] == \
        [(a.name, a.modes) for a in sc.appendages]
    # the initial conditions the runtime reads (it never re-reads the spacecraft file)
    assert man["initial"]["devices"] == [{"index": j, "name": d.name, "kind": d.kind, "delta0": d.delta0,
                                          "omega_swr": d.omega_swr} for j, d in enumerate(sc.devices, 1)]
    assert man["initial"]["units"] == {"delta0": "rad", "omega_swr": "rad/s"}
    assert [f["name"] for f in man["casadi"]["functions"]] == list(ce.FUNCTION_NAMES)
    assert [c["code"] for c in man["c"]["return_codes"]] == [0, 1, 2, 3]
    header = (GEN / name / f"{name}.h").read_text()
    for c in man["c"]["return_codes"]:                  # every code is a macro of the header
        assert f"#define {c['macro']} {c['code']}\n" in header, c
    assert [f["name"] for f in man["c"]["functions"]] == [
        f"{name}_{f}" for f in ("rhs", "phi", "velocities", "energy", "power", "outputs", "default_params")]
    # the recorded hashes are those of the committed files
    import hashlib
    for fname, info in man["files"].items():
        data = (GEN / name / fname).read_bytes()
        assert info == {"bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}, fname
    raw = (GEN / name / "manifest.json").read_bytes()
    assert raw == manifest.render(man) and raw.endswith(b"}\n")


def test_committed_casadi_file_loads(models):
    import numpy as np

    _, _, model = models["pyramid4"]
    fns = ce.load(GEN / "pyramid4" / "pyramid4.casadi")
    assert list(fns) == list(ce.FUNCTION_NAMES)
    nm = model.numeric()
    x = nm.state_from(omega=(0.01, -0.02, 0.03))
    v = np.asarray(fns["velocities"](x, nm.default_params())).ravel()
    assert np.allclose(v, nm.velocities(x), rtol=1e-12, atol=1e-15)


def test_no_absolute_paths_in_outputs():
    needles = [str(REPO).encode(), os.path.expanduser("~").encode() + b"/"]
    for d in GEN.iterdir():
        if d.is_dir():
            for f, data in _tree(d).items():
                for n in needles:
                    if len(n) > 2:
                        assert n not in data, f"{d.name}/{f} contains {n!r}"


# ----------------------------------------------------------------------------- atomic write

@pytest.fixture
def out_with_previous(tmp_path, rendered):
    out = tmp_path / "gen"
    pipeline.write([("pyramid4", rendered["pyramid4"])], out)
    (out / "pyramid4" / "equations.md").write_bytes(b"previous run")    # a file generation rewrites
    return out, _tree(out / "pyramid4")


def _leftovers(out: Path) -> list[str]:
    return sorted(p.name for p in out.iterdir() if p.name.startswith("."))


def test_failing_emitter_leaves_previous_intact(out_with_previous, models, monkeypatch):
    out, before = out_with_previous
    cfg, sc, model = models["pyramid4"]
    monkeypatch.setattr(pipeline, "render_config",
                        lambda p, modes=None: (sc.name, pipeline.render(model, pipeline.source_path(cfg), sc.sha256)))

    def boom(*a, **k):
        raise RuntimeError("emitter failed")

    monkeypatch.setattr(equations_md, "emit", boom)
    with pytest.raises(RuntimeError, match="emitter failed"):
        pipeline.generate([cfg], out)
    assert _tree(out / "pyramid4") == before
    assert _leftovers(out) == []


def test_failing_second_spacecraft_leaves_all_intact(out_with_previous, rendered, monkeypatch):
    out, before = out_with_previous
    calls = []

    def render_config(p, modes=None):
        calls.append(p)
        if len(calls) == 2:
            raise RuntimeError("second spacecraft failed")
        return "pyramid4", rendered["pyramid4"]

    monkeypatch.setattr(pipeline, "render_config", render_config)
    with pytest.raises(RuntimeError, match="second"):
        pipeline.generate(["a.toml", "b.toml"], out)
    assert _tree(out / "pyramid4") == before
    assert _leftovers(out) == []


def test_failing_write_leaves_previous_intact(out_with_previous, rendered, monkeypatch):
    out, before = out_with_previous
    real = pipeline._write_tree

    def bad_write(dest, files):
        real(dest, dict(list(files.items())[:1]))
        raise OSError("disk full")

    monkeypatch.setattr(pipeline, "_write_tree", bad_write)
    with pytest.raises(OSError, match="disk full"):
        pipeline.write([("pyramid4", rendered["pyramid4"])], out)
    assert _tree(out / "pyramid4") == before
    assert _leftovers(out) == []


@pytest.mark.parametrize("exchange", [True, False])
def test_successful_write_replaces_directory(out_with_previous, rendered, monkeypatch, exchange):
    out, before = out_with_previous
    if not exchange:
        monkeypatch.setattr(pipeline, "_exchange", lambda a, b: False)
    written = pipeline.write([("pyramid4", rendered["pyramid4"])], out)
    assert _tree(out / "pyramid4") == rendered["pyramid4"]          # the previous equations.md replaced
    assert sorted(p.name for p in written) == sorted(rendered["pyramid4"])
    assert _leftovers(out) == []
    assert oct((out / "pyramid4").stat().st_mode & 0o777) == oct(0o755)


def test_failing_rename_in_fallback_restores_previous(out_with_previous, rendered, monkeypatch):
    out, before = out_with_previous
    monkeypatch.setattr(pipeline, "_exchange", lambda a, b: False)
    real_rename = os.rename

    def rename(src, dst):
        if Path(src).name.startswith(".pyramid4.tmp-"):
            raise OSError("interrupted")
        return real_rename(src, dst)

    monkeypatch.setattr(pipeline.os, "rename", rename)
    with pytest.raises(OSError, match="interrupted"):
        pipeline.write([("pyramid4", rendered["pyramid4"])], out)
    monkeypatch.undo()
    assert _tree(out / "pyramid4") == before
    assert _leftovers(out) == []


def test_duplicate_names_rejected(tmp_path, rendered, monkeypatch):
    monkeypatch.setattr(pipeline, "render_config", lambda p, modes=None: ("pyramid4", rendered["pyramid4"]))
    with pytest.raises(pipeline.GenerateError, match="already used"):
        pipeline.generate(["a.toml", "b.toml"], tmp_path / "gen")
    assert not (tmp_path / "gen").exists() or list((tmp_path / "gen").iterdir()) == []


def test_source_path_is_repo_relative(tmp_path):
    assert pipeline.source_path(REPO / "configs" / "hubble.toml") == "configs/hubble.toml"
    outside = tmp_path / "x" / "my.toml"
    assert pipeline.source_path(outside) in ("my.toml", "x/my.toml")
