"""CVODES through CasADi (``method='cvodes'``): agreement with the compiled integrators and the
conservation laws.

* Free motion (no law): one CVODES call over the sample grid on the generated CasADi rhs
  agrees with the compiled Dormand-Prince 5(4) at tight tolerances (two independent
  integrators, two independent codes of the same equations: CasADi SX vs the generated C), and
  conserves |h|, R(q) h and the energy.
* Closed loop: CVODES with the law sampled every dt and held is the same sampled-data system
  as RK4 with ``hold='step'`` at step dt; the two agree to RK4's truncation error, and the
  energy-work balance E(t) - E(0) = W(t) holds to CVODES's tolerance.
"""
from __future__ import annotations

import numpy as np
import pytest

from flexmex.runtime import model as rmodel
from flexmex.runtime import sim
from flexmex.runtime.cli import UsageError


@pytest.fixture(scope="module")
def models():
    return {n: rmodel.load(n) for n in ("smallsat_mw", "smallsat_cmg")}


def _quat_dcm(q):
    q = np.asarray(q, float) / np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _h(m, r):
    return np.column_stack([r.state(f"h_{a}") for a in "xyz"])


def _q(m, r):
    return np.column_stack([r.state(f"q_{i}") for i in range(4)])


def test_free_motion_agrees_with_dp54_and_conserves(models):
    m = models["smallsat_mw"]
    n_m = sum(m.modes)
    x0 = m.initial_state(omega=[0.02, -0.01, 0.015], nu=[1e-3 * (k + 1) for k in range(n_m)],
                         zero_linear_momentum=True)
    rc = sim.simulate(m, "none", {}, x0, 20.0, dt=0.01, t_out=0.5, method="cvodes", rtol=1e-11, atol=1e-13)
    rd = sim.simulate(m, "none", {}, x0, 20.0, method="dp54", rtol=1e-11, atol=1e-13, t_out=0.5)
    assert rc.stats["method"] == "cvodes" and rc.stats["rhs_calls"] > 0
    assert np.allclose(rc.t, rd.t, rtol=0, atol=1e-12)
    # the motion is not trivial: the modes and the attitude moved
    assert np.ptp(rc.state("nu_1_1")) > 1e-4 and np.ptp(_q(m, rc)[:, 0]) > 1e-3
    scale = np.maximum(1.0, np.abs(rd.x).max(axis=0))
    assert np.max(np.abs(rc.x - rd.x) / scale) < 1e-8
    # |h| and the inertial R(q) h are constants of the free motion; no input, no work
    h = _h(m, rc)
    hin = np.array([_quat_dcm(q) @ hh for q, hh in zip(_q(m, rc), h)])
    assert np.max(np.abs(np.linalg.norm(h, axis=1) - np.linalg.norm(h[0]))) < 1e-8 * np.linalg.norm(h[0])
    assert np.max(np.abs(hin - hin[0])) < 1e-8 * np.linalg.norm(h[0])
    E = rc.output("E")                   # the energy of seed eqs. 105-108 (derive/model.py)
    assert np.max(np.abs(E - E[0])) < 1e-11 * np.abs(rc.TV[:, 0]).max()
    assert np.max(np.abs(rc.W)) == 0.0


def test_closed_loop_equals_the_sampled_data_rk4(models):
    m = models["smallsat_cmg"]
    x0 = m.initial_state(q=[np.cos(0.1), np.sin(0.1), 0.0, 0.0])
    lp = dict(k0=5.0, K_delta=10.0, inverse="sr", alpha0=0.5)
    rc = sim.simulate(m, "lyapunov", lp, x0, 3.0, dt=0.01, t_out=0.1, method="cvodes", rtol=1e-10, atol=1e-12)
    rk = sim.simulate(m, "lyapunov", dict(lp, hold="step"), x0, 3.0, dt=0.01, t_out=0.1)
    assert rc.stats["law_calls"] >= 300
    # the maneuver is under way: the attitude moved and the gimbals turned
    assert abs(rc.state("q_1")[-1] - rc.state("q_1")[0]) > 1e-3
    assert np.ptp(rc.state("delta_1")) > 1e-3
    scale = np.maximum(1.0, np.abs(rk.x).max(axis=0))
    assert np.max(np.abs(rc.x - rk.x) / scale) < 1e-7     # (RK4 with the law at every stage: ~6e-4 off)
    # held inputs: the inputs recorded at the samples are the law's at those states
    assert np.allclose(rc.u, rk.u, rtol=1e-5, atol=1e-8)
    # the energy balance: E(t) - E(0) = W(t), to the integration tolerance
    E = rc.output("E")
    res = np.max(np.abs(E - E[0] - rc.W))
    assert np.max(np.abs(rc.W)) > 1e-6                      # the inputs did work
    assert res < 1e-10 * max(np.abs(rc.TV[:, 0]).max(), np.abs(rc.W).max()), res


def test_bad_arguments(models):
    m = models["smallsat_mw"]
    x0 = m.initial_state()
    with pytest.raises(UsageError, match="rtol and atol must be positive"):
        sim.simulate(m, "none", {}, x0, 1.0, method="cvodes", rtol=-1.0)
    with pytest.raises(UsageError, match="not a whole number of steps"):
        sim.simulate(m, "none", {}, x0, 1.0, dt=0.3, method="cvodes")
    with pytest.raises(UsageError, match="method must be"):
        sim.simulate(m, "none", {}, x0, 1.0, method="cvode")
    with pytest.raises(UsageError, match="hold"):
        sim.simulate(m, "lyapunov", dict(k0=1.0, hold="stage"), x0, 1.0, method="cvodes")


def test_limits_and_setup_errors(models):
    """max_steps bounds the CVODES steps of the whole run (-3, with the samples so far); a law
    the cluster cannot fly is refused at set-up with the law's own code, as with RK4."""
    m = models["smallsat_cmg"]
    x0 = m.initial_state(q=[np.cos(0.1), np.sin(0.1), 0.0, 0.0])
    lp = dict(k0=5.0, K_delta=10.0, inverse="sr", alpha0=0.5)
    with pytest.raises(sim.SimulationError, match="maximum number of steps") as ei:
        sim.simulate(m, "lyapunov", lp, x0, 3.0, dt=0.01, t_out=0.1, method="cvodes", rtol=1e-10, atol=1e-12,
                     max_steps=400)
    part = ei.value.result
    assert 0.1 <= part.t[-1] < 3.0 and part.stats["steps"] > 400
    # a slot the driver's set-up rejects (an unknown law family, past runtime/sim.py's checks):
    # both paths report the set-up's own code (2: bad argument)
    real = sim.pack_law

    def tampered(*a, **k):
        pk = real(*a, **k)
        pk.ip[sim.IP["FAMILY"]] = 7
        return pk

    msgs = []
    for meth in ("rk4", "cvodes"):
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(sim, "pack_law", tampered)
            with pytest.raises(sim.SimulationError, match="law set-up rejected") as ei:
                sim.simulate(m, "lyapunov", lp, x0, 1.0, method=meth)
        msgs.append(str(ei.value).split("law set-up rejected", 1)[1])
    assert msgs[0] == msgs[1] and "law code 2" in msgs[0], msgs


def test_cli_method(tmp_path):
    import json
    import subprocess
    import sys

    base = [sys.executable, "-m", "flexmex.runtime.cli", "simulate", "smallsat_mw", "--law", "lyapunov", "--quiet",
            "--t-final", "2", "--out", str(tmp_path)]
    p = subprocess.run(base + ["--method", "cvodes", "--set", "k0=1", "--set", "rtol=1e-9"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    s = json.loads((tmp_path / "smallsat_mw_lyapunov" / "summary.json").read_text())
    assert s["t_final_s"] == 2.0
    integ = s["integrator"]
    assert integ["method"] == "cvodes" and integ["rtol"] == 1e-9 and integ["dt"] == 0.01
    assert integ["law_calls"] == 201 and integ["rhs_calls"] > integ["steps"] > 0
    p = subprocess.run(base + ["--method", "dp54", "--set", "dt=0.1"], capture_output=True, text=True)
    assert p.returncode == 2 and "dt" in p.stderr
    p = subprocess.run(base + ["--set", "rtol=1e-9"], capture_output=True, text=True)
    assert p.returncode == 2 and "rtol" in p.stderr
