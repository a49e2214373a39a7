"""No silent wrong numbers (issue 8, sec. 3).

* a generated model whose .c, .h or .casadi is not the file its manifest describes is refused
  -- by the loader (by name or path) and by ``flexmex generate --check``, with the same line;
* ``<name>_phi`` returns 3 instead of writing a non-finite entry;
* sigma33 (eq. 280) of a cluster of fewer than 3 devices is 0 -- in the metrics, in the C
  laws' singular values and in the numpy reference -- and the singular intervals cover the run;
* a law parameter the chosen law does not read is an error naming the law and the parameter;
* every run reports the quaternion norm drift beside the energy residual.

The small spacecraft (1 MW, 1 CMG, 2 CMGs, rigid) are generated into a temporary directory.
"""
from __future__ import annotations

import json
import math
import shutil
import textwrap
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive import integrity
from flexmex.runtime import laws_ref as lr
from flexmex.runtime import model as rmodel
from flexmex.runtime import runs
from flexmex.runtime.reproduction import scenarios
from flexmex.runtime import sim
from flexmex.runtime.cli import UsageError, main

REPO = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                                reason="no C compiler")

_HUB = """
[hub]
mass = 50.0
inertia = [[10.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 14.0]]
first_moment = [0.0, 0.0, 0.0]
"""
_DEV = """
[[devices]]
name = "{name}"
kind = "{kind}"
spin_axis = {spin}
gimbal_axis = {gimbal}
I_sw = 0.05
I_tw = 0.03
I_sg = 0.0
I_gg = 0.0
I_tg = 0.01
h_swr = 1.8
delta0_deg = {delta0}
"""
TINY = {   # name: devices (kind, spin axis, gimbal axis, delta0 in degrees)
    "tiny_mw1": [("mw", [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.0)],
    "tiny_cmg1": [("cmg", [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 10.0)],
    "tiny_cmg2": [("cmg", [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 10.0),
                  ("cmg", [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], -20.0)],
}


def _toml(name, devices) -> str:
    text = f'name = "{name}"\ndescription = "test spacecraft: rigid hub, {len(devices)} device(s)"\n' + _HUB
    for j, (kind, spin, gimbal, d0) in enumerate(devices, 1):
        text += _DEV.format(name=f"{kind}{j}", kind=kind, spin=spin, gimbal=gimbal, delta0=d0)
    return text


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """configs and generated directories of the small spacecraft: {name: (toml, generated dir)}."""
    from flexmex.derive.emit import pipeline

    root = tmp_path_factory.mktemp("tiny")
    cfgs = []
    for name, devs in TINY.items():
        p = root / f"{name}.toml"
        p.write_text(_toml(name, devs))
        cfgs.append(p)
    pipeline.generate(cfgs, root / "generated")
    return {p.stem: (p, root / "generated" / p.stem) for p in cfgs}


def _snapshot(d: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(d.iterdir())}


# ================================================================= the files the manifest describes

def _corrupt(kind: str, d: Path, name: str) -> Path:
    if kind == "edited .c":
        f = d / f"{name}.c"
        data = f.read_bytes()
        i = data.index(b"_default_params(double *restrict p)\n{")   # one digit of a default parameter
        j = data.index(b"0.05", i)
        f.write_bytes(data[:j] + b"0.06" + data[j + 4:])
    elif kind == "truncated .casadi":
        f = d / f"{name}.casadi"
        f.write_bytes(f.read_bytes()[:-1000])
    elif kind == "edited .h":
        f = d / f"{name}.h"
        f.write_bytes(f.read_bytes().replace(b"generated -- do not edit", b"generated -- edited  !!", 1))
    else:
        raise AssertionError(kind)
    return f


CORRUPTIONS = ("edited .c", "truncated .casadi", "edited .h")


@pytest.mark.parametrize("kind", CORRUPTIONS)
def test_an_edited_or_truncated_file_is_refused(tiny, tmp_path, kind, capsys):
    """The loader (by path and by name, through FLEXMEX_GENERATED), the CLI and generate --check
    all refuse the copy with one line naming the file; nothing is compiled, run or rewritten."""
    toml, src = tiny["tiny_cmg1"]
    gen = tmp_path / "generated"
    d = gen / "tiny_cmg1"
    shutil.copytree(src, d)
    assert integrity.problems(d) == []
    bad = _corrupt(kind, d, "tiny_cmg1")
    before = _snapshot(d)
    line = integrity.problems(d)
    assert len(line) == 1
    line = line[0]
    assert line.startswith(f"{bad}: its SHA-256 does not match the manifest")
    if kind == "truncated .casadi":
        assert f"{bad.stat().st_size} bytes, the manifest says {bad.stat().st_size + 1000}" in line
    # the loader, by path and by name
    with pytest.raises(UsageError) as e:
        rmodel.load(d)
    assert str(e.value) == line
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("FLEXMEX_GENERATED", str(gen))
        with pytest.raises(UsageError) as e:
            rmodel.load("tiny_cmg1")
        assert str(e.value) == line
    # the CLI: exit 2, one line, no output directory
    capsys.readouterr()
    out = tmp_path / "sim"
    assert main(["simulate", str(d), "--law", "none", "--t-final", "1", "--quiet", "--out", str(out)]) == 2
    cap = capsys.readouterr()
    assert cap.err == f"flexmex: error: {line}\n" and cap.out == ""
    assert not out.exists()
    # generate --check: the same line, exit 2 (and the file is listed as stale)
    assert main(["generate", str(toml), "--out", str(gen), "--check"]) == 2
    cap = capsys.readouterr()
    assert cap.err == f"flexmex: error: {line}\n"
    assert f"stale: {bad}" in cap.out.splitlines()
    assert _snapshot(d) == before                        # nothing of the user's directory changed


def test_a_missing_hash_or_file_is_refused(tiny, tmp_path):
    _, src = tiny["tiny_cmg1"]
    d = tmp_path / "tiny_cmg1"
    shutil.copytree(src, d)
    man = json.loads((d / "manifest.json").read_text())
    del man["files"]["tiny_cmg1.c"]
    (d / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(UsageError, match=r"tiny_cmg1\.c: the manifest records no SHA-256"):
        rmodel.load(d)
    del man["files"]
    (d / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(UsageError, match="records no file hashes"):
        rmodel.load(d)
    shutil.rmtree(d)
    shutil.copytree(src, d)
    (d / "tiny_cmg1.casadi").unlink()
    with pytest.raises(UsageError, match=r"tiny_cmg1\.casadi: missing"):
        rmodel.load(d)


def test_intact_models_load_and_generate_check_passes(tiny, capsys):
    toml, d = tiny["tiny_cmg1"]
    assert rmodel.load(d).name == "tiny_cmg1"
    capsys.readouterr()
    assert main(["generate", str(toml), "--out", str(d.parent), "--check"]) == 0
    assert "up to date" in capsys.readouterr().out
    for name in ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble"):    # the committed models
        assert integrity.problems(REPO / "generated" / name) == [], name


# ================================================================= phi: no non-finite entry

def test_phi_returns_3_instead_of_a_non_finite_entry():
    """Finite but huge parameters whose sum overflows: phi returns 3 and writes nothing; the
    loader's call raises ModelError with the code's meaning; a NaN parameter is code 1."""
    m = rmodel.load("smallsat_mw")
    x = m.initial_state()
    p = m.default_params.copy()
    big = np.finfo(float).max
    for k in ("I_xx", "I_sw_1"):                   # hub and wheel 1 (spin axis x) add into Phi_xx
        p[m.param_index(k)] = big
    Phi = np.full(m.nv * m.nv, 7.0)
    work = np.zeros(m.nwork)
    rc = m._phi(rmodel._ptr(np.ascontiguousarray(x)), rmodel._ptr(p), rmodel._ptr(Phi), rmodel._ptr(work))
    assert rc == 3
    assert np.all(Phi == 7.0)                      # nothing written
    with pytest.raises(rmodel.ModelError, match=r"smallsat_mw_phi returned 3 \(non-finite result"):
        m.phi(x, p)
    p1 = m.default_params.copy()
    p1[m.param_index("I_xx")] = big                # one huge entry alone is finite: 0
    assert np.all(np.isfinite(m.phi(x, p1)))
    pn = m.default_params.copy()
    pn[m.param_index("EI_1")] = math.nan
    with pytest.raises(rmodel.ModelError, match=r"returned 1 \(non-finite input"):
        m.phi(x, pn)
    assert "3" in {str(c["code"]) for c in m.manifest["c"]["return_codes"]}
    header = (m.dir / "smallsat_mw.h").read_text()
    assert "#define SMALLSAT_MW_ERR_NONFINITE_RESULT 3" in header and "returns 0, 1 or 3" in header


def test_a_model_code_at_set_up_is_exit_2(tmp_path, capsys):
    """Parameters the rules accept but whose sum overflows: the generated code's return code
    (RC_MEANING) reaches the user as one line, exit 2, not a traceback."""
    out = tmp_path / "sim"
    assert main(["simulate", "smallsat_mw", "--law", "none", "--set", "I_sw_1=1.7e308", "--set", "I_tw_1=1.7e308",
                 "--t-final", "1", "--quiet", "--out", str(out)]) == 2
    cap = capsys.readouterr()
    assert cap.err.startswith("flexmex: error: smallsat_mw") and cap.err.count("\n") == 1
    assert "Traceback" not in cap.err and not out.exists()


# ================================================================= sigma33 for N < 3

def test_svd_of_fewer_than_3_columns_has_zero_trailing_values():
    rng = np.random.default_rng(8)
    for n in (1, 2):
        D = rng.normal(size=(3, n))
        S = lr.singular_values3(D)
        assert S.shape == (3,) and np.all(S[n:] == 0.0) and np.all(S[:n] > 0)
        assert np.allclose(S[:n], np.linalg.svd(D, compute_uv=False), rtol=1e-14)
        cl = lr.Cluster(kind=np.full(n, lr.KIND_CMG), a_s0=np.eye(3)[:n], a_g=np.eye(3)[[2, 0]][:n],
                        I_sw=np.full(n, 0.05), I_tw=np.full(n, 0.03), I_sg=np.zeros(n), I_gg=np.zeros(n),
                        I_tg=np.full(n, 0.01), omega_swr=np.full(n, 36.0), h_swr=np.full(n, 1.8),
                        delta0=np.zeros(n))
        assert lr.alpha_of(cl, lr.ALPHA_SIGMA, 0.5, 10.0, D) == 0.5       # sigma33 = 0: alpha = alpha0


@pytest.mark.parametrize("name", list(TINY))
def test_sigma33_is_zero_for_fewer_than_3_devices(tiny, tmp_path, name):
    """min sigma33 = 0 and the near-singular and singular intervals are the whole run."""
    _, d = tiny[name]
    s = runs.simulate(str(d), "none", t_final=2.0, overrides={"dt": 0.01}, out=tmp_path)
    m = s["metrics"]
    assert m["min_sigma33"] == 0.0
    assert m["near_singular_intervals_s"] == [[0.0, 2.0]] and m["singular_intervals_s"] == [[0.0, 2.0]]
    saved = json.loads((Path(s["out"]) / "summary.json").read_text())["metrics"]
    assert saved["min_sigma33"] == 0.0 and saved["singular_intervals_s"] == [[0.0, 2.0]]


def test_c_law_singular_values_for_two_cmgs(tiny):
    """The compiled steering (SDA, alpha of eq. 282) on 2 CMGs: S33 = 0 exactly, S11, S22 those
    of numpy, alpha = alpha0 (sigma33 = 0), and the run completes."""
    _, d = tiny["tiny_cmg2"]
    m = rmodel.load(d)
    x0 = m.initial_state(q=(0.99, 0.1, 0.0, 0.0))
    r = sim.simulate(m, "lyapunov", dict(k0=0.1, inverse="sda", alpha_mode="sigma", alpha0=0.3, K_delta=10.0),
                     x0, 2.0, dt=0.01, t_out=0.1)
    S = np.stack([r.aux_(f"S_{k}") for k in (1, 2, 3)], axis=1)
    assert np.all(S[:, 2] == 0.0) and np.all(S[:, 1] > 0)
    cl = runs._cluster(m, x0)
    for k in range(0, len(r.t), 5):
        xk = r.x[k]
        delta = np.array([xk[m.state_index(f"delta_{j}")] for j in (1, 2)])
        omega = m.velocities(xk)[:3]
        _, D = lr.cmg_BD(cl, delta, omega, lr.D_FULL)
        ref = lr.singular_values3(D)
        assert ref[2] == 0.0
        assert np.allclose(S[k], ref, rtol=1e-12, atol=1e-15), (k, S[k], ref)
    assert np.all(r.aux_("alpha") == 0.3)


# ================================================================= law parameters a law does not read

@pytest.mark.parametrize("law, sets, expect", [
    ("none", ["k0=5"], "law 'none' does not use parameter 'k0' (it takes hold)"),
    ("lyapunov", ["k0=5", "inverse=sda"], "law 'lyapunov' on momentum wheels does not use parameter 'inverse' "
                                          "(it takes k0, K1, q_f, omega_f, omega_f_dot, k2_mode, k2, h_sq, t_r, "
                                          "t_start, dist, hold)"),
    ("direct", ["k0=5"], "law 'direct' on momentum wheels does not use parameter 'k0' (it takes t_man, "),
    ("spm", ["l_r_x=1"], "law 'spm' on momentum wheels does not use parameter 'l_r_x' (it takes t_man, "),
])
def test_unused_law_parameter_exit_2(tmp_path, capsys, law, sets, expect):
    out = tmp_path / "sim"
    argv = ["simulate", "smallsat_mw", "--law", law, "--t-final", "1", "--quiet", "--out", str(out)]
    for s_ in sets:
        argv += ["--set", s_]
    assert main(argv) == 2
    cap = capsys.readouterr()
    assert cap.err.startswith(f"flexmex: error: {expect}") and cap.err.count("\n") == 1 and cap.out == ""
    assert not out.exists()


def test_law_parameter_sets_are_data_and_a_run_records_its_own():
    m = rmodel.load("smallsat_cmg")
    x0 = m.initial_state()
    with pytest.raises(UsageError, match="law 'torque' on CMGs does not use parameter 'k0'"):
        sim.simulate(m, "torque", dict(k0=1.0, l_r=[0, 0, 0.01]), x0, 0.1)
    with pytest.raises(UsageError, match="law 'lyapunov' on CMGs does not use parameter 'dist'"):
        sim.pack_law(m, "lyapunov", dict(dist="exact"), x0)
    pk = sim.pack_law(m, "lyapunov", dict(k0=1.0, K_delta_2=5.0), x0)
    assert set(pk.resolved) == set(sim.LAW_PARAMS["lyapunov"]["cmg"]) and pk.resolved["k0"] == 1.0
    assert sim.pack_law(m, "none", None, x0).resolved == {"hold": "stage"}     # where an input table is read
    # every parameter a scenario sets is one its law reads
    for scen in scenarios.SCENARIOS.values():
        mm = rmodel.load(scen.spacecraft)
        kinds = {d.kind for d in mm.devices}
        for run in scen.runs:
            sim.normalize_law_params(run.law_params, len(mm.devices), run.law, kinds)


# ================================================================= quaternion norm drift

def test_quaternion_norm_drift_is_reported(tmp_path):
    s = runs.simulate("smallsat_mw", "lyapunov", t_final=20.0, overrides={"k0": 0.05}, out=tmp_path)
    m = s["metrics"]
    keys = list(m)
    assert keys.index("quaternion_norm_drift") == keys.index("energy_balance_residual_rel") + 1
    d = Path(s["out"])
    with np.load(d / "trajectory.npz") as z:
        names = list(z["state_names"])
        q = z["x"][:, [names.index(f"q_{i}") for i in range(4)]]
    drift = float(np.abs(np.linalg.norm(q, axis=1) - 1.0).max())
    assert m["quaternion_norm_drift"] == drift and 0.0 <= drift < 1e-10      # RK4, dt = 0.01 s
    assert json.loads((d / "summary.json").read_text())["metrics"]["quaternion_norm_drift"] == drift
    text = str(s).splitlines()
    i = next(k for k, ln in enumerate(text) if ln.split()[0] == "energy_balance_residual_rel")
    assert text[i + 1].split()[0] == "quaternion_norm_drift"
    # the metric measures |q|: a state scaled off the unit sphere shows as drift
    model = rmodel.load("smallsat_mw")
    r = sim.simulate(model, "none", None, model.initial_state(), 1.0, dt=0.01, t_out=0.1)
    iq = [model.state_index(f"q_{i}") for i in range(4)]
    r.x[-1, iq] *= 1.0 + 1e-6
    met = runs.metrics(model, r, runs.series(model, r))
    assert abs(met["quaternion_norm_drift"] - 1e-6) < 1e-12


def test_reproduce_report_lists_quaternion_drift():
    from flexmex.runtime.reproduction import report

    assert ("quaternion_norm_drift", "quaternion norm drift, max abs(abs(q) - 1)") in report.METRIC_ROWS
    rows = [k for k, _ in report.METRIC_ROWS]
    assert rows.index("quaternion_norm_drift") == rows.index("energy_balance_residual_rel") + 1
