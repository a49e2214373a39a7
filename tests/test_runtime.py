"""The runtime: compiled-model loader, parameters, initial states, the compiled simulation loop.

Every simulation here is short and coarse (a few thousand RK4 steps); the physics checks are
the conservation laws of a spacecraft without external load and the seed's statements about
the steering laws (Sec. 5.3-5.4).
"""
from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import laws_ref as lr
from flexmex.runtime import model as rmodel
from flexmex.runtime import sim
from flexmex.runtime.cli import UsageError, main

REPO = Path(__file__).resolve().parent.parent
SPACECRAFT = ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble")
TABLE2_DELTA0 = np.radians([13.455, -13.455, -54.343, 54.343])
TABLE2_DDOT0 = np.radians([5.541, 9.204, 10.820, -1.983])

pytestmark = pytest.mark.skipif(not (REPO / "generated" / "pyramid4" / "manifest.json").is_file(),
                                reason="generated/ not present (run 'flexmex generate')")


@pytest.fixture(scope="module")
def models():
    return {n: rmodel.load(n) for n in SPACECRAFT}


def _rot(axis, angle_deg):
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    h = math.radians(angle_deg) / 2
    return np.array([math.cos(h), *(math.sin(h) * a)])


def _att_err_deg(q, qf=(1.0, 0, 0, 0)):
    q = np.asarray(q) / np.linalg.norm(q)
    return 2 * math.degrees(math.acos(min(1.0, abs(float(q @ np.asarray(qf))))))


# ------------------------------------------------------------------------------ loader

def test_loader_compiles_once_and_caches(tmp_path, monkeypatch):
    """Two first builds racing on a fresh cache both succeed (temp name + rename, race-safe
    mkdir); afterwards load() finds the library by content hash and does not recompile it."""
    cache = tmp_path / "new" / "cache"
    monkeypatch.setenv("FLEXMEX_CACHE", str(cache))
    d = rmodel.find("pyramid4")
    out, errs = [], []

    def build():
        try:
            out.append(rmodel.build_library(d, "pyramid4"))
        except Exception as e:  # noqa: BLE001
            errs.append(e)

    ts = [threading.Thread(target=build) for _ in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errs and len({p for p, _ in out}) == 1 and any(now for _, now in out)
    lib = out[0][0]
    assert lib.is_file() and lib.parent == cache
    assert sorted(p.suffix for p in cache.iterdir()) == [".so"]          # no temp files left
    # the first load of a host build also compiles the portable build its check compares with
    # (runtime/model.py checked_library: compiled_now counts it); after that nothing is compiled
    a = rmodel.load("pyramid4")
    assert a.compiled_now == a.isa.startswith("native")
    b = rmodel.load(REPO / "generated" / "pyramid4")
    assert not b.compiled_now and a.library == b.library == lib
    # the key covers the sources: another header byte -> another library
    assert lib.name.startswith("pyramid4-")
    b.set_param("m", 101.0)                                              # own parameters per loader
    assert a.param("m") == 100.0 and b.param("m") == 101.0


def test_unknown_spacecraft_is_a_usage_error(tmp_path):
    with pytest.raises(UsageError, match="unknown spacecraft"):
        rmodel.load("no_such_craft")
    # a spacecraft file finds its generated directory, if that is current
    assert rmodel.find(REPO / "configs" / "hubble.toml") == (REPO / "generated" / "hubble").resolve()
    edited = tmp_path / "hubble.toml"
    edited.write_text((REPO / "configs" / "hubble.toml").read_text().replace("mass = 10788.0", "mass = 10789.0"))
    with pytest.raises(UsageError, match="different version"):
        rmodel.find(edited)


def test_manifest_names_match_the_c(models):
    for m in models.values():
        assert (len(m.states), len(m.inputs), len(m.param_names), len(m.velocity_names), len(m.output_names)) \
            == (m.nx, m.nu, m.np, m.nv, m.ny)
        assert m.states[-4:] == ["q_0", "q_1", "q_2", "q_3"]
        assert [m.states[i] for i in m._mom_idx] == m.momenta
        assert set(m.names) >= {"states", "inputs", "params", "velocities", "outputs"}


def test_c_functions_agree_with_casadi(models):
    m = models["smallsat_cmg"]
    fns = m.casadi_functions()
    if "rhs" not in fns:
        pytest.skip("no CasADi functions")
    rng = np.random.default_rng(1)
    x = m.initial_state(q=rng.normal(size=4), omega=rng.normal(size=3) * 0.1, delta=rng.normal(size=3),
                        delta_dot=rng.normal(size=3) * 0.1, nu=rng.normal(size=6) * 0.01)
    u = rng.normal(size=m.nu)
    ref = np.asarray(fns["rhs"](x, u, m.params)).ravel()
    assert np.allclose(m.rhs(x, u), ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())
    vref = np.asarray(fns["velocities"](x, m.params)).ravel()
    assert np.allclose(m.velocities(x), vref, rtol=1e-10, atol=1e-14)
    if "p0" in fns:
        assert np.allclose(m.p0(x), np.asarray(fns["p0"](x, m.params)).ravel(), atol=1e-12)
    # the Jacobian rebuilt by AD is the input map B of the momentum rows (xdot = f(x) + B u)
    Bu = np.asarray(fns["rhs_jac_u"](x, u, m.params))
    Bmap = np.zeros_like(Bu)
    for i, k in enumerate(sim.input_state_map(m)):
        if k >= 0:
            Bmap[k, i] = 1.0
    assert np.allclose(Bu, Bmap, atol=1e-12)


def test_bad_inputs_raise():
    m = rmodel.load("pyramid4")
    x = m.initial_state()
    x[0] = np.nan
    with pytest.raises(rmodel.ModelError, match="non-finite"):
        m.rhs(x)
    with pytest.raises(UsageError, match="entries"):
        m.velocities(np.zeros(3))


# ------------------------------------------------------------------------------ parameters

def test_param_validation():
    m = rmodel.load("smallsat_cmg")
    p0 = m.params.copy()
    with pytest.raises(UsageError, match="unknown parameter 'no_such'"):
        m.set_param("no_such", 1.0)
    with pytest.raises(UsageError, match="unit vector"):
        m.set_param("a_g_1_y", 0.9)                      # axes are not re-normalised
    with pytest.raises(UsageError, match="orthogonal"):
        m.set_param("a_g_1", [1.0, 0.0, 0.0])            # a_s0_1 = x
    with pytest.raises(UsageError, match="positive"):
        m.set_param("EI_2", -1.0)
    with pytest.raises(UsageError, match="l_1"):
        m.set_param("l_1", 2.0)                          # |r0_1| = 1
    with pytest.raises(UsageError, match="not a number"):
        m.set_param("m", "heavy")
    with pytest.raises(UsageError, match="finite"):
        m.set_param("m", float("inf"))
    with pytest.raises(UsageError, match="3-vector"):
        m.set_param("a_g_1", [0.0, 1.0])
    assert np.array_equal(m.params, p0)                  # all or nothing
    m.set_param("a_g_1", [0.0, 0.0, 1.0])                # another axis orthogonal to x: fine
    m.set_params({"l_1": 2.0, "r0_1": [2.0, 0.0, 0.0]})  # length and direction together
    assert m.param("a_g_1_z") == 1.0 and m.param("l_1") == 2.0
    m.reset_params()
    assert np.array_equal(m.params, m.default_params)


# ------------------------------------------------------------------------------ initial states

@pytest.mark.parametrize("name", SPACECRAFT)
def test_initial_state_round_trip(models, name):
    m = models[name]
    rng = np.random.default_rng(7)
    ng, ns, nm = len(m.gimballed), len(m.free_spin), sum(m.modes)
    kw = dict(q=rng.normal(size=4), omega=rng.normal(size=3) * 0.05, v=rng.normal(size=3) * 0.1,
              delta=rng.normal(size=ng), delta_dot=rng.normal(size=ng) * 0.2, omega_swr=rng.normal(size=ns) * 50,
              nu=rng.normal(size=nm) * 0.01, mu=rng.normal(size=nm) * 0.01)
    x = m.initial_state(**kw)
    vbar = np.concatenate([kw["omega"], kw["v"], kw["delta_dot"], kw["omega_swr"], kw["mu"]])
    assert np.allclose(m.velocities(x), vbar, rtol=1e-10, atol=1e-12)
    # p = Phi vbar + p0 (seed eq. 209)
    assert np.allclose(x[m._mom_idx], m.phi(x) @ vbar + m.p0(x), rtol=1e-12, atol=1e-10)
    q = x[[m.state_index(f"q_{i}") for i in range(4)]]
    assert abs(np.linalg.norm(q) - 1) < 1e-15


def test_initial_state_defaults_come_from_the_spacecraft_file(models):
    m = models["pyramid4"]
    assert np.allclose(m.default_delta(), TABLE2_DELTA0, atol=1e-12)
    w = models["smallsat_mw"]
    assert np.allclose(w.default_omega_swr(), 144.0)      # h_swr 7.2 / I_sw 0.05 (Table 5)
    x = w.initial_state()
    assert np.allclose(w.outputs(x)[[w.output_index(f"h_c_{a}") for a in "xyz"]], 7.2)


def test_initial_conditions_come_from_the_manifest(tmp_path, monkeypatch):
    """delta0 / omega_swr are the manifest's "initial" section, written at generation: a bogus
    configs/ in the cwd (or an edited spacecraft file) changes nothing, and a manifest without
    the section is refused rather than silently falling back to zeros or to the TOML."""
    ref = {n: rmodel.load(n) for n in ("pyramid4", "smallsat_mw")}
    d0, w0 = ref["pyramid4"].default_delta(), ref["smallsat_mw"].default_omega_swr()
    x0 = ref["pyramid4"].initial_state()
    bogus = tmp_path / "configs"
    bogus.mkdir()
    for n in ("pyramid4", "smallsat_mw"):
        text = (REPO / "configs" / f"{n}.toml").read_text()
        bogus.joinpath(f"{n}.toml").write_text(text.replace("delta0_deg", "#delta0_deg")
                                               .replace("h_swr = ", "h_swr = 9"))
    monkeypatch.chdir(tmp_path)
    m, w = rmodel.load("pyramid4"), rmodel.load("smallsat_mw")
    assert np.array_equal(m.default_delta(), d0) and np.allclose(d0, TABLE2_DELTA0, atol=1e-12)
    assert np.array_equal(w.default_omega_swr(), w0) and np.allclose(w0, 144.0)
    assert np.array_equal(m.initial_state(), x0)
    man = json.loads((m.dir / "manifest.json").read_text())
    assert [d["delta0"] for d in man["initial"]["devices"]] == d0.tolist()
    # a copy of the generated directory with an edited "initial" section: the runtime follows it
    gen = tmp_path / "gen" / "pyramid4"
    shutil.copytree(m.dir, gen)
    man["initial"]["devices"][0]["delta0"] = 0.5
    (gen / "manifest.json").write_text(json.dumps(man))
    assert rmodel.load(gen).default_delta()[0] == 0.5
    del man["initial"]
    (gen / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(UsageError, match="initial"):
        rmodel.load(gen).default_delta()


# ------------------------------------------------------------------------------ closed loop

CLOSED_LOOP = {   # spacecraft: (law params, initial-state extras, t_final)
    "pyramid4": (dict(k0=10.0, K_delta=10.0), dict(delta=np.radians([45, -45, 45, -45])), 60.0),
    "smallsat_mw": (dict(k0=5.0), {}, 60.0),
    "smallsat_cmg": (dict(k0=5.0, K_delta=10.0), {}, 60.0),
    "hubble": (dict(k0=3000.0, K_delta=10.0, alpha0=9.0e4), dict(delta=np.radians([60, 60, 60, 60])), 60.0),
}
ATT_BOUND_DEG = 0.1


@pytest.mark.parametrize("name", SPACECRAFT)
def test_lyapunov_reaches_the_target(models, name):
    """A 20 deg eigen-axis maneuver (axis (1, -2, 3)) with the Lyapunov law (eqs. 232-235 / 243,
    SDA steering for CMGs) ends within ATT_BOUND_DEG of q_f = [1, 0, 0, 0]."""
    m = models[name]
    lp, init, tf = CLOSED_LOOP[name]
    x0 = m.initial_state(q=_rot([1, -2, 3], 20.0), **init)
    r = sim.simulate(m, "lyapunov", lp, x0, tf, dt=0.02, t_out=1.0)
    assert r.t[-1] == pytest.approx(tf)
    err = _att_err_deg(r.x[-1, [m.state_index(f"q_{i}") for i in range(4)]])
    assert err < ATT_BOUND_DEG, f"{name}: final attitude error {err:.3g} deg"
    omega = r.y[-1, [m.output_index(f"omega_{a}") for a in "xyz"]]
    assert np.degrees(np.linalg.norm(omega)) < 0.05


def _conservation(m, r, x0):
    hq = [m.state_index(f"q_{i}") for i in range(4)]
    hh = [m.state_index(f"h_{a}") for a in "xyz"]
    h = r.x[:, hh]
    q = r.x[:, hq]
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    h_in = np.einsum("nji,nj->ni", np.array([lr.quat_dcm(qq) for qq in q]), h)
    h0 = np.linalg.norm(h[0])
    E = r.output("E")
    res = np.abs(E - E[0] - r.W).max()
    scale = max(np.abs(r.TV[:, 0]).max(), np.abs(r.W).max())
    return (np.abs(np.linalg.norm(h, axis=1) - h0).max() / h0, np.linalg.norm(h_in - h_in[0], axis=1).max() / h0,
            res / scale, np.ptp(r.y[:, [m.output_index(f"omega_{a}") for a in "xyz"]], axis=0).max())


@pytest.mark.parametrize("name,law,lp", [
    ("smallsat_mw", "lyapunov", dict(k0=5.0, k2_mode="quat", k2=0.1)),
    ("smallsat_cmg", "lyapunov", dict(k0=5.0, K_delta=10.0)),
    ("pyramid4", "torque", dict(l_r=[0.0, -0.5, 0.5], inverse="sda", K_delta=100.0, alpha0=0.5)),
])
def test_zero_external_load_conserves_momentum_and_balances_energy(models, name, law, lp):
    """No external torque or force and p = 0: |h| and R(q) h stay constant (p_dot = -omega x p,
    h_dot = -omega x h - v x p), and E(t) - E(0) = int power dt (seed eqs. 105-108)."""
    m = models[name]
    x0 = m.initial_state(q=_rot([1, 2, -1], 30.0), omega=[0.01, -0.02, 0.005], zero_linear_momentum=True,
                         **({"delta_dot": TABLE2_DDOT0} if name == "pyramid4" else {}))
    assert np.allclose(x0[[m.state_index(f"p_{a}") for a in "xyz"]], 0.0, atol=1e-14)
    tf = 4.0 if name == "pyramid4" else 30.0
    r = sim.simulate(m, law, lp, x0, tf, dt=0.005 if name == "pyramid4" else 0.01, t_out=0.1)
    dnorm, dinert, eres, dw = _conservation(m, r, x0)
    assert dw > 1e-3                        # the internal torques changed the motion (rad/s)
    assert dnorm < 1e-11 and dinert < 1e-11, (dnorm, dinert)
    assert eres < 1e-9, eres
    # tighter with the adaptive integrator
    r5 = sim.simulate(m, law, lp, x0, tf, method="dp54", rtol=1e-11, atol=1e-12, t_out=0.1)
    dnorm5, dinert5, eres5, _ = _conservation(m, r5, x0)
    assert dnorm5 < 1e-11 and dinert5 < 1e-11 and eres5 < 1e-11, (dnorm5, dinert5, eres5)
    assert np.allclose(r5.x[-1], r.x[-1], rtol=1e-5, atol=1e-7)


@pytest.mark.parametrize("name,law,lp", [
    ("smallsat_mw", "spm", dict(t_man=40.0)),
    ("smallsat_cmg", "lyapunov", dict(k0=1.0, K_delta=10.0, inverse="sr", alpha0=0.5)),
    ("hubble", "lyapunov", dict(k0=1000.0, K_delta=10.0, alpha0=9e4)),
])
def test_fast_path_equals_the_general_path(models, name, law, lp):
    """driver.c's one-rhs-per-stage path (velocities read off rhs(x, 0), xdot = rhs(x, 0) + B u)
    gives the same trajectory as the general path (velocities() and rhs(x, u) per stage)."""
    m = models[name]
    init = dict(delta=np.radians([60] * 4)) if name == "hubble" else {}
    x0 = m.initial_state(q=_rot([1, -2, 3], 30.0), omega=[0.01, 0.0, -0.01], **init)
    a = sim.simulate(m, law, lp, x0, 50.0, dt=0.01, t_out=0.5)
    b = sim.simulate(m, law, lp, x0, 50.0, dt=0.01, t_out=0.5, fast=False)
    assert a.stats["fast_path"] and not b.stats["fast_path"]
    assert np.allclose(a.x, b.x, rtol=1e-10, atol=1e-12) and np.allclose(a.W, b.W, rtol=1e-9, atol=1e-12)
    assert np.allclose(a.u, b.u, rtol=1e-9, atol=1e-12)


def test_free_motion_with_no_law(models):
    m = models["smallsat_mw"]
    x0 = m.initial_state(omega=[0.02, 0.0, -0.01], nu=np.full(6, 0.01))
    r = sim.simulate(m, "none", None, x0, 20.0, dt=0.01, t_out=0.5)
    assert np.all(r.u == 0) and np.all(r.W == 0)
    E = r.output("E")
    assert np.abs(E - E[0]).max() < 1e-8 * abs(E[0])


# ------------------------------------------------------------------------------ steering (Sec. 5.4.1)

def _table2_x0(m):
    return m.initial_state(q=[1.0, 0, 0, 0], delta=TABLE2_DELTA0, delta_dot=TABLE2_DDOT0)


def test_table2_starts_at_the_stated_singularity(models):
    """Sec. 5.4.1: delta0 of Table 2 permits no torque output in the [1, 1, 1] direction."""
    m = models["pyramid4"]
    x0 = _table2_x0(m)
    _, cl = sim._cluster_flat(m, x0, m.params)
    A_s, A_t, _ = lr.axes(cl, TABLE2_DELTA0)
    U, S, _ = np.linalg.svd(A_t)
    assert S[2] / S[0] < 1e-4
    ang = math.degrees(math.acos(min(1.0, abs(U[:, 2] @ np.ones(3)) / math.sqrt(3))))
    assert ang < 0.01
    # and the compiled steering chain sees the same (SVD of D, eq. 251)
    _, aux = sim.eval_law(m, "torque", dict(l_r=[0, -0.5, 0.5], inverse="sda", alpha0=0.5, K_delta=100.0), x0)
    assert aux["S_3"] / aux["S_1"] < 1e-4
    u3 = np.array([aux["U_13"], aux["U_23"], aux["U_33"]])
    assert math.degrees(math.acos(min(1.0, abs(u3 @ np.ones(3)) / math.sqrt(3)))) < 0.01
    # Table 2's delta_dot0 produces the requested torque l_r = D delta_dot (to the print's 3 decimals)
    _, D = lr.cmg_BD(cl, TABLE2_DELTA0, np.zeros(3), lr.D_APPROX)
    assert np.allclose(D @ TABLE2_DDOT0, [0.0, -0.5, 0.5], atol=1e-4)


def test_sda_torque_error_never_exceeds_sr(models):
    """Eq. 271: at the same states, ||l_r - D delta_dot_des|| is never larger for SDA than for SR."""
    m = models["pyramid4"]
    x0 = _table2_x0(m)
    base = dict(l_r=[0.0, -0.5, 0.5], K_delta=100.0, alpha0=0.5, alpha_mode="det")
    r = sim.simulate(m, "torque", dict(base, inverse="sr"), x0, 3.0, dt=0.002, t_out=0.01)
    pk = {inv: sim.pack_law(m, "torque", dict(base, inverse=inv), x0) for inv in ("sr", "sda")}
    _, cl = sim._cluster_flat(m, x0, m.params)
    n_strict = 0
    for k in range(len(r.t)):
        x = r.x[k]
        delta = x[[m.state_index(f"delta_{j}") for j in range(1, 5)]]
        omega = m.velocities(x)[:3]
        _, D = lr.cmg_BD(cl, delta, omega, lr.D_FULL)
        err = {}
        for inv in ("sr", "sda"):
            _, aux = sim.eval_law(m, "torque", None, x, t=r.t[k], packed=pk[inv])
            dd = np.array([aux[f"delta_dot_des_{j}"] for j in range(1, 5)])
            err[inv] = np.linalg.norm(np.array([aux["l_r_x"], aux["l_r_y"], aux["l_r_z"]]) - D @ dd)
        assert err["sda"] <= err["sr"] + 1e-12, (r.t[k], err)
        n_strict += err["sda"] < 0.9 * err["sr"]
    assert n_strict > 10          # and strictly smaller near the singularity


# ------------------------------------------------------------------------------ the simulation API

def test_bad_laws_and_parameters_are_usage_errors(models):
    m = models["smallsat_mw"]
    x0 = m.initial_state()
    with pytest.raises(UsageError, match="unknown law"):
        sim.simulate(m, "warp_drive", None, x0, 1.0)
    with pytest.raises(UsageError, match="unknown law parameter 'kzero'"):
        sim.simulate(m, "lyapunov", dict(kzero=1.0), x0, 1.0)
    with pytest.raises(UsageError, match="inverse"):
        sim.simulate(models["smallsat_cmg"], "lyapunov", dict(inverse="magic"), models["smallsat_cmg"].initial_state(), 1.0)
    with pytest.raises(UsageError, match="t_man"):
        sim.simulate(m, "direct", None, x0, 1.0)
    with pytest.raises(UsageError, match="CMG"):
        sim.simulate(m, "torque", dict(l_r=[0, 0, 1]), x0, 1.0)
    with pytest.raises(UsageError, match="whole number of steps"):
        sim.simulate(m, "lyapunov", None, x0, 1.005, dt=0.01)
    with pytest.raises(UsageError, match="method"):
        sim.simulate(m, "lyapunov", None, x0, 1.0, method="euler")
    with pytest.raises(UsageError, match="x0"):
        sim.simulate(m, "lyapunov", None, x0[:-1], 1.0)
    # component forms fold into vectors
    p = sim.normalize_law_params({"q_f_0": 0.0, "q_f_3": 1.0, "K_delta_2": 5.0, "l_r_z": 1.0}, 3)
    assert p["l_r"][2] == 1.0 and np.isnan(p["l_r"][0]) and p["K_delta"][1] == 5.0


def test_progress_callback_and_abort(models):
    m = models["smallsat_mw"]
    x0 = m.initial_state(q=_rot([0, 0, 1], 10.0))
    seen = []
    r = sim.simulate(m, "lyapunov", dict(k0=1.0), x0, 10.0, dt=0.01, t_out=0.1, progress=lambda t, tf: seen.append(t),
                     progress_every=100)
    assert len(seen) >= 5 and r.t[-1] == pytest.approx(10.0)
    with pytest.raises(sim.SimulationError, match="aborted") as ei:
        sim.simulate(m, "lyapunov", dict(k0=1.0), x0, 10.0, dt=0.01, t_out=0.1, progress=lambda t, tf: t < 3.0,
                     progress_every=100)
    part = ei.value.result
    assert part is not None and 2.9 < part.t[-1] < 4.1 and np.all(np.isfinite(part.x))


def test_dp54_samples_at_requested_times(models):
    m = models["smallsat_cmg"]
    x0 = m.initial_state(q=_rot([1, 0, 0], 10.0))
    tout = np.array([0.0, 0.37, 1.0, 2.5, 5.0])
    r = sim.simulate(m, "lyapunov", dict(k0=5.0, K_delta=10.0), x0, 5.0, method="dp54", rtol=1e-10, atol=1e-12,
                     t_out=tout)
    assert np.array_equal(r.t, tout)
    rk = sim.simulate(m, "lyapunov", dict(k0=5.0, K_delta=10.0), x0, 5.0, dt=0.001, t_out=0.001)
    k = np.round(tout / 0.001).astype(int)
    assert np.allclose(r.x, rk.x[k], rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("name", SPACECRAFT)
def test_manifest_input_structure_holds_in_the_compiled_code(models, name):
    """The generation-time facts the fast path uses (manifest: inputs[i].adds_to_state,
    inputs[i].power_conjugate, velocities[k].from_state_derivative) hold for the compiled
    functions at random states: rhs(x, u) - rhs(x, 0) = B u, power(x, u) = sum u_i vbar_k,
    xdot_j(x, 0) = vbar_k."""
    m = models[name]
    rng = np.random.default_rng(7)
    B, conj = sim.input_state_map(m), sim.conjugate_map(m)
    src = [r["from_state_derivative"] for r in m.manifest["velocities"]]
    assert all(k >= 0 for k in B) and all(k >= 0 for k in conj)
    assert sum(j is not None for j in src) == len(m.gimballed) + sum(m.modes)
    for _ in range(3):
        x = m.initial_state(q=_rot(rng.normal(size=3), 40.0), omega=0.05 * rng.normal(size=3),
                            delta_dot=0.1 * rng.normal(size=len(m.gimballed)), nu=1e-2 * rng.normal(size=sum(m.modes)))
        u = rng.normal(size=m.nu)
        x0d, x1d, vb = m.rhs(x, np.zeros(m.nu)), m.rhs(x, u), m.velocities(x)
        Bu = np.zeros(m.nx)
        np.add.at(Bu, B, u)
        assert np.allclose(x1d - x0d, Bu, rtol=0, atol=1e-12 * (1 + np.abs(x1d).max()))
        assert abs(m.power(x, u) - float(u @ vb[conj])) < 1e-12 * (1 + np.abs(u * vb[conj]).sum())
        for k, j in enumerate(src):
            if j is not None:
                assert x0d[j] == pytest.approx(vb[k], rel=1e-12, abs=1e-15)


def test_sampled_law_diagnostics_are_computed(models):
    """The integration loop skips the law's diagnostics (the SVD of D: S, U); the samples must
    still carry them: aux S_1..S_3 at each sample equal a separate evaluation of the law there."""
    m = models["smallsat_cmg"]
    x0 = m.initial_state(q=_rot([1, 1, 0], 20.0))
    lp = dict(k0=1.0, K_delta=10.0, inverse="sr", alpha_mode="det", alpha0=0.5)   # (eq. 250: no SVD needed)
    r = sim.simulate(m, "lyapunov", lp, x0, 2.0, dt=0.01, t_out=0.5)
    S = np.column_stack([r.aux_(f"S_{i}") for i in (1, 2, 3)])
    assert np.all(S[:, 0] > 0.1)
    for k in range(len(r.t)):
        _, aux = sim.eval_law(m, "lyapunov", lp, r.x[k], t=r.t[k], x0=x0)
        assert np.allclose(S[k], [aux[f"S_{i}"] for i in (1, 2, 3)], rtol=1e-12, atol=0)


def test_tip_deflection_output_is_the_mode_shapes_at_the_tip(models):
    """Output w_tip_k of the generated code = sum_i psi_i(l) nu_k,i with psi_i(l) evaluated from
    the shapes of eq. 326 (flexmex.derive.modes.phi at xi = 1: +2, -2, ...), at a random state."""
    from flexmex.derive.modes import phi

    m = models["hubble"]
    rng = np.random.default_rng(3)
    nu = 0.05 * rng.normal(size=sum(m.modes))
    x = m.initial_state(nu=nu)
    y = m.outputs(x)
    for k, nk in enumerate(m.modes, start=1):
        nuk = [x[m.state_index(f"nu_{k}_{i}")] for i in range(1, nk + 1)]
        want = sum(phi(i, 1.0) * v for i, v in enumerate(nuk, start=1))
        assert abs(want) > 1e-3
        assert y[m.output_index(f"w_tip_{k}")] == pytest.approx(want, rel=1e-12, abs=1e-15)


def test_driver_slot_tables_are_checked_by_name(models, monkeypatch):
    """runtime/sim.py's IP/DP slot tables are compared with driver.c's own (fx_drv_slots) by
    name and offset, not by count: a shifted or swapped slot is caught."""
    lib = models["smallsat_mw"]._lib
    sim.check_slot_tables(lib)
    monkeypatch.setitem(sim.DP, "QF", sim.DP["QF"] + 1)
    with pytest.raises(RuntimeError, match="slot tables"):
        sim.check_slot_tables(lib)
    monkeypatch.undo()
    ip = dict(sim.IP)
    ip["K1MODE"], ip["K2MODE"] = ip["K2MODE"], ip["K1MODE"]
    monkeypatch.setattr(sim, "IP", ip)
    with pytest.raises(RuntimeError, match="slot tables"):
        sim.check_slot_tables(lib)


def test_no_sympy_during_a_simulation():
    code = (
        "import sys\n"
        "from runtime import model, sim, runs\n"
        "m = model.load('smallsat_mw')\n"
        "r = sim.simulate(m, 'lyapunov', {'k0': 1.0}, m.initial_state(q=[0.9, 0.1, 0, 0]), 2.0)\n"
        "s = runs.series(m, r)\n"
        "print('sympy' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_cli_simulate_errors_exit_2(tmp_path, capsys):
    assert main(["simulate", "smallsat_mw", "--law", "warp", "--quiet", "--out", str(tmp_path)]) == 2
    assert "unknown law" in capsys.readouterr().err
    assert main(["simulate", "smallsat_mw", "--law", "lyapunov", "--set", "nonsense=1", "--quiet",
                 "--out", str(tmp_path)]) == 2
    assert "nonsense" in capsys.readouterr().err
    assert main(["simulate", "no_such_craft", "--law", "lyapunov", "--quiet", "--out", str(tmp_path)]) == 2
