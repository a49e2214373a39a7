"""flexmex linearize / flexmex modes (runtime/linear) and the stored Jacobians of <name>.casadi.

References that share no code with the derivation: a Hermite-cubic finite-element model of a
free rigid hub with a uniform beam (written here), and the clamped-free roots of
cos b cosh b + 1 = 0 found here with scipy.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from scipy.io import loadmat
from scipy.linalg import eigh
from scipy.optimize import brentq

from flexmex.derive.spec import spacecraft_from_dict
from flexmex.runtime import cli
from flexmex.runtime.linear import access, equilibrium, linearization, modal

HUB = {"mass": 5.0, "inertia": [[2.0, 0, 0], [0, 2.0, 0], [0, 0, 2.0]], "first_moment": [0.0, 0.0, 0.0]}
R, RHO, L, EI = 0.5, 1.0, 2.0, 10.0


def _beamsat(modes: int):
    """A purpose-built spacecraft: a free rigid hub and one uniform beam along x bending along y."""
    data = {"name": "beamsat", "hub": HUB,
            "appendages": [{"name": "beam", "attach": [R, 0, 0], "direction": [L, 0, 0], "normal": [0, 0, 1],
                            "rho": RHO, "length": L, "EI": EI, "modes": modes}]}
    return _in_memory(spacecraft_from_dict(data, "beamsat.toml"))


def _in_memory(sc) -> access.Generated:
    """What 'flexmex generate' would write, without files: the CasADi functions and the manifest
    (flexmex.derive.emit; the runtime itself never derives)."""
    from flexmex.derive.emit import casadi as ce
    from flexmex.derive.emit import manifest as me
    from flexmex.derive.model import derive

    model = derive(sc)
    cm = ce.build(model)
    man = me.build(model, str(sc.source), sc.sha256, files=None, casadi_functions=cm.functions)
    return access.Generated(Path("."), man, dict(cm.functions))


def fe_free_hub_beam(m, Izz, r, rho, length, ei, ne):
    """Planar finite elements: hub translation y_h and rotation theta (inertia Izz about the
    origin, the hub's centre at the origin), Hermite-cubic beam elements in absolute nodal
    deflection W and slope S; the root node moves with the hub (W_0 = y_h + r theta, S_0 = theta).
    Returns the flexible frequencies (Hz), the two rigid ones dropped."""
    n = 2 + 2 * ne
    M, K = np.zeros((n, n)), np.zeros((n, n))
    M[0, 0], M[1, 1] = m, Izz
    h = length / ne
    Me = rho * h / 420 * np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                   [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    Ke = ei / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                               [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    for e in range(ne):
        T = np.zeros((4, n))
        if e == 0:
            T[0, 0], T[0, 1], T[1, 1] = 1.0, r, 1.0
        else:
            T[0, 2 * e], T[1, 2 * e + 1] = 1.0, 1.0
        T[2, 2 * e + 2], T[3, 2 * e + 3] = 1.0, 1.0
        M += T.T @ Me @ T
        K += T.T @ Ke @ T
    w2 = eigh(K, M, eigvals_only=True)
    # the two rigid motions: zero up to eigh's rounding, which scales with the largest eigenvalue
    # (observed 5e-18 and 1.5e-17 of it with two BLAS builds; against w2[2], the first flexible
    # one, the same zeros were 0.7 and 20 parts in 1e9, too close to a 1e-8 bound)
    assert abs(w2[0]) < 1e-13 * w2[-1] and abs(w2[1]) < 1e-13 * w2[-1] < 1e-3 * w2[2]
    return np.sqrt(w2[2:]) / (2 * math.pi)


@pytest.fixture(scope="module")
def beamsats():
    return {n: _beamsat(n) for n in (1, 2, 3, 4)}


def test_free_floating_frequencies_converge_from_above_to_finite_elements(beamsats):
    ref = fe_free_hub_beam(HUB["mass"], HUB["inertia"][2][2], R, RHO, L, EI, ne=60)
    prev = None
    errs = {}
    for n, gm in beamsats.items():
        res = modal.analyse(gm, equilibrium.default_state(gm))
        f = np.array([m["frequency_hz"] for m in res["modes"]])
        assert len(f) == n and res["rigid_zero_eigenvalues"] == 3       # one bending plane, 3 attitude angles
        assert res["max_abs_real"] < 1e-9 * f.max() * 2 * math.pi           # conservative: imaginary pairs
        assert np.all(f >= ref[:n] * (1 - 1e-7)), (n, f, ref[:n])          # Ritz: from above
        if prev is not None:
            assert np.all(f[:n - 1] <= prev * (1 + 1e-10)), (n, f, prev)   # adding a mode lowers each
        errs[n] = (f - ref[:n]) / ref[:n]
        prev = f
    assert errs[4][0] < 4e-4 and errs[4][1] < 3e-3          # and get close (observed 3.6e-6, 2.6e-5)
    assert errs[4][0] < errs[1][0] / 10


def _classical_betas(n):
    f = lambda b: math.cos(b) * math.cosh(b) + 1.0                         # noqa: E731
    return [brentq(f, (k - 0.5) * math.pi - 0.5 + (0.4 if k == 1 else 0), (k - 0.5) * math.pi + 0.5)
            for k in range(1, n + 1)]


def test_clamped_hub_frequencies_are_the_classical_cantilever_ones(beamsats):
    gm = beamsats[4]
    cant = modal.cantilever(gm, equilibrium.default_state(gm), gm.default_params())
    got = np.array(cant[0]["frequencies_hz"])
    betas = np.array(_classical_betas(4))
    want = betas**2 * math.sqrt(EI / (RHO * L**4)) / (2 * math.pi)
    assert np.allclose(got, want, rtol=1e-10, atol=0), (got, want)
    assert abs(betas[0] - 1.8751040687) < 1e-9


@pytest.fixture(scope="module")
def cmg():
    return access.open_model("smallsat_cmg")


def test_stored_jacobians_equal_casadi_ad_of_rhs(cmg):
    fns = cmg.functions
    listed = {f["name"]: f["stored"] for f in cmg.manifest["casadi"]["functions"]}
    assert listed["rhs_jac_x"] and listed["rhs_jac_u"]
    raw = {f.name() for f in ca.FileDeserializer(str(cmg.dir / "smallsat_cmg.casadi")).unpack()}
    assert {"rhs_jac_x", "rhs_jac_u"} <= raw                              # read from the file, not rebuilt
    x, u, p = ca.SX.sym("x", len(cmg.states)), ca.SX.sym("u", len(cmg.inputs)), ca.SX.sym("p", len(cmg.default_params()))
    xdot = fns["rhs"](x, u, p)
    ad = ca.Function("ad", [x, u, p], [ca.jacobian(xdot, x), ca.jacobian(xdot, u)])
    rng = np.random.default_rng(7)
    x0 = equilibrium.default_state(cmg) + 0.05 * rng.standard_normal(len(cmg.states))
    u0 = 0.1 * rng.standard_normal(len(cmg.inputs))
    A_ad, B_ad = (np.asarray(v) for v in ad(x0, u0, cmg.default_params()))
    A = np.asarray(fns["rhs_jac_x"](x0, u0, cmg.default_params()))
    B = np.asarray(fns["rhs_jac_u"](x0, u0, cmg.default_params()))
    assert np.abs(A - A_ad).max() <= 1e-13 * np.abs(A_ad).max()
    assert np.abs(B - B_ad).max() <= 1e-13 * np.abs(B_ad).max()
    assert np.abs(A_ad).max() > 0.1                                       # a point where A is not trivial


def _run(argv, capsys):
    rc = cli.main(argv)
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.mark.parametrize("suffix", [".npz", ".mat", ".json"])
def test_linearize_files_round_trip_with_the_manifest_names(suffix, tmp_path, capsys):
    gm = access.open_model("smallsat_mw")
    x0 = equilibrium.default_state(gm)
    ss = linearization.linearize(gm, x0)
    for reduced in (False, True):
        out = tmp_path / f"ss{'_r' if reduced else ''}{suffix}"
        rc, so, _ = _run(["linearize", "smallsat_mw", "--out", str(out)] + (["--reduced"] if reduced else []), capsys)
        assert rc == 0 and out.is_file() and f"wrote {out}" in so
        if suffix == ".npz":
            d = dict(np.load(out))
            names = {k: [str(s) for s in d[k]] for k in ("states", "inputs", "outputs")}
        elif suffix == ".mat":
            d = loadmat(out, squeeze_me=True)
            names = {k: [str(s).strip() for s in d[k]] for k in ("states", "inputs", "outputs")}
        else:
            d = json.loads(out.read_text())
            names = {k: d[k] for k in ("states", "inputs", "outputs")}
        want = linearization.reduce(gm, ss) if reduced else ss
        assert names == {"states": want.states, "inputs": want.inputs, "outputs": want.outputs}
        for k in ("A", "B", "C", "D"):
            got = np.atleast_2d(np.asarray(d[k], dtype=float))
            assert got.shape == getattr(want, k).shape and np.array_equal(got, getattr(want, k)), k
    assert ss.states == gm.states and ss.inputs == gm.inputs and ss.outputs == gm.outputs
    # C is the AD Jacobian of the outputs: the output omega_x reads h, and J the modal amplitudes
    assert np.abs(ss.C[gm.outputs.index("omega_x")]).max() > 0


def test_reduced_model_frequencies_equal_modes_and_the_full_model(cmg, tmp_path, capsys):
    at = tmp_path / "at.json"                        # another equilibrium: a gimbal turned, another attitude
    at.write_text(json.dumps({"delta_1": 0.4, "q_0": 0.8, "q_2": 0.6}))
    rc, _, err = _run(["modes", "smallsat_cmg", "--at", str(at), "--out", str(tmp_path / "m")], capsys)
    assert rc == 0 and "warning" not in err
    res = json.loads((tmp_path / "m" / "modes.json").read_text())
    assert (tmp_path / "m" / "modes.md").is_file() and (tmp_path / "m" / "mode_shapes.png").stat().st_size > 1000
    f_modes = np.array([m["frequency_hz"] for m in res["modes"]])
    rc, _, _ = _run(["linearize", "smallsat_cmg", "--at", str(at), "--reduced", "--out", str(tmp_path / "r.json")],
                    capsys)
    red = json.loads((tmp_path / "r.json").read_text())
    assert red["reduction"]["eliminated_states"] == ["h_x", "h_y", "h_z", "p_x", "p_y", "p_z", "q_0"]
    assert set(red["reduction"]["dropped_inputs"]) == {f"{g}_{a}" for g in ("g_e", "f_e") for a in "xyz"}
    lam_r = np.linalg.eigvals(np.array(red["A"]))
    f_r = np.sort(lam_r.imag[lam_r.imag > 1e-6] / (2 * math.pi))
    assert np.allclose(f_r, f_modes, rtol=1e-12)
    x0 = equilibrium.state_from_file(cmg, at)
    assert np.abs(equilibrium.residual(cmg, x0)).max() < 1e-12
    ss = linearization.linearize(cmg, x0)
    lam = np.linalg.eigvals(ss.A)
    f_full = np.sort(lam.imag[lam.imag > 1e-6] / (2 * math.pi))
    assert np.allclose(f_full, f_modes, rtol=1e-9)
    assert np.sum(np.abs(lam) < 1e-9) == res["rigid_zero_eigenvalues"] + 7   # + the 7 conserved directions
    W, _ = linearization.conserved_rows(cmg, x0)
    assert np.abs(W @ ss.A).max() < 1e-12 * np.abs(ss.A).max()             # conserved: w A = 0
    assert len(f_modes) == 9                                                # 6 beam modes + 3 gyroscopic
    for m in res["modes"]:
        assert abs(sum(m["shares"].values()) - 1) < 1e-9


@pytest.mark.parametrize("argv, needle", [
    (["linearize", "smallsat_mw", "--at", "{tmp}/missing.json", "--out", "{tmp}/x.npz"], "missing.json: no such file"),
    (["linearize", "smallsat_mw", "--at", "{tmp}/bad.json", "--out", "{tmp}/x.npz"], "'omega_q' is not a state"),
    (["linearize", "smallsat_mw", "--at", "{tmp}/nan.json", "--out", "{tmp}/x.npz"], "h_x: the value must be"),
    (["linearize", "smallsat_mw", "--out", "{tmp}/x.txt"], "the suffix must be one of .npz, .mat, .json"),
    (["linearize", "no_such_craft", "--out", "{tmp}/x.npz"], "unknown spacecraft 'no_such_craft'"),
    (["modes", "smallsat_mw", "--at", "{tmp}/bad.json", "--out", "{tmp}/m"], "'omega_q' is not a state"),
    (["modes", "smallsat_mw", "--at", "{tmp}/missing.json"], "no such file"),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(argv, needle, tmp_path, capsys):
    (tmp_path / "bad.json").write_text('{"omega_q": 1.0}')
    (tmp_path / "nan.json").write_text('{"h_x": "fast"}')
    before = sorted(p.name for p in tmp_path.iterdir())
    rc, out, err = _run([a.replace("{tmp}", str(tmp_path)) for a in argv], capsys)
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("flexmex: error: ") and needle in lines[0], err
    assert "Traceback" not in err and out == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_rigid_jordan_chains_are_not_reported_as_slow_modes():
    """pyramid4 starts singular (delta = 0): the gimbal and attitude chains' zero eigenvalues
    split by rounding into pairs up to ~1e-5 rad/s, which must be counted as rigid, not listed."""
    gm = access.open_model("pyramid4")
    res = modal.analyse(gm, equilibrium.default_state(gm))
    f = [m["frequency_hz"] for m in res["modes"]]
    assert len(f) == 2 and min(f) > 0.1                                # the two gyroscopic modes (0.21, 0.26 Hz)
    assert res["rigid_zero_eigenvalues"] == 7
    assert res["largest_zero_eigenvalue"] < res["zero_threshold"] / 10
