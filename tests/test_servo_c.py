"""The servo replay in the C runtime (issue 11 part 2): runtime/csrc/driver.c's internal servo
family (servo_add, seed eq. 244) against the Python reference loop (replay._replay_servo_py) on
a pyramid4 optimum (10 deg about x in 60 s, minimum effort, 12 intervals; dt = 0.01 s, 6000 RK4
steps): the same full-model trajectory to rounding and the same clip counters."""
from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="module")
def opt():
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize.solve import solve

    m = load("pyramid4")
    red = pb.build_reduced(m)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    x0 = m.initial_state(q=q0, delta=np.zeros(4))
    man = pb.Maneuver(q0, pb.axis_angle_quat([1, 0, 0], 10.0), 60.0, False, x0,
                      pb.reduce_state(red, x0, np.zeros(4)), "x:10")
    sol = solve(red, man, {"effort": 1.0}, pb.Limits(), N=12, d=3, hessian="exact",
                seed_params={"k0": 0.35 * (200 / 60.0) ** 2})
    return m, red, sol, man, pb


def _agree(m, rc, rq):
    """max |x_C - x_py| per state against the state's peak; the states that stay below 1e-6
    (SI units; rounding-level ones here, e.g. q_2, q_3 ~1e-17) absolutely."""
    assert np.array_equal(rc.t, rq.t) and rc.x.shape == rq.x.shape
    peak = np.abs(rq.x).max(axis=0)
    dx = np.abs(rc.x - rq.x).max(axis=0)
    big = peak > 1e-6
    rel = float((dx[big] / peak[big]).max())
    tiny = float(dx[~big].max()) if (~big).any() else 0.0
    print("C vs py: states below 1e-6 abs", tiny, [m.states[i] for i in np.nonzero(~big)[0]])
    du = float(np.abs(rc.u - rq.u).max())
    dW = float(np.abs(rc.W - rq.W).max() / max(np.abs(rq.W).max(), 1e-300))
    worst = [m.states[i] for i in np.nonzero(big)[0]][int(np.argmax(dx[big] / peak[big]))]
    print("C vs py: state rel", rel, worst, "peak", float(peak[m.states.index(worst)]), "u abs", du, "W rel", dW)
    assert rel <= 1e-10                       # observed 6.6e-15 (clip case), 3.6e-13 (perturbed: q_3, peak 4e-6)
    assert tiny <= 1e-14                      # observed 3.6e-17
    assert du <= 1e-12 * float(np.abs(rq.u).max())          # observed ~2e-17 N m (peak 5.5e-3)
    assert dW <= 1e-12                        # observed 7e-16
    # the law internals: delta_dot_des_j (the optimum's rates) equal
    for j in range(1, len(m.devices) + 1):
        k = rc.names["aux"].index(f"delta_dot_des_{j}")
        assert np.abs(rc.aux[:, k] - rq.aux[:, k]).max() <= 1e-15


def test_servo_c_matches_python_reference_clip_binding(opt):
    """A limit of 4e-3 N m (below the feed-forward's peak 5.5e-3): the clip binds; C and Python
    count the same clipped stages (observed 4856), steps (1215), first clip time (18.23 s) and
    agree on the peak demand and the trajectory."""
    from flexmex.runtime.optimize import replay as rp

    m, red, sol, man, _ = opt
    rc, _ = rp.replay_servo(red, sol, man, torque_max=4e-3)
    rq, _ = rp._replay_servo_py(red, sol, man, torque_max=4e-3)
    sc, sq = rc.stats["servo"], rq.stats["servo"]
    print("C", sc, "\npy", sq)
    assert sc["torque_clipped"] and sq["torque_clipped"]
    for k in ("clipped_stages", "clipped_steps", "first_clip_t_s"):
        assert sc[k] == sq[k], k
    assert sc["clipped_stages"] > 1000
    for k in ("peak_demanded_torque_Nm", "peak_servo_torque_Nm", "servo_correction"):
        assert sc[k] == pytest.approx(sq[k], rel=1e-10), k
    assert np.abs(rc.u[:, red.gg_inputs]).max() <= 4e-3          # applied: clipped
    _agree(m, rc, rq)


def test_servo_c_matches_python_reference_servo_acting(opt):
    """A start off the optimum (h_ga_1 raised: gimbal 1 turning), no limit: the servo acts
    (its correction is not small) and C and Python agree; the C run is the one the CLI uses."""
    from flexmex.runtime.optimize import replay as rp

    m, red, sol, man, pb = opt
    x1 = man.x0.copy()
    x1[m.state_index("h_ga_1")] += 1e-3 * m.param("I_sw_1")
    man1 = pb.Maneuver(man.q0, man.qf, 60.0, False, x1, man.s0, "x:10 perturbed")
    rc, _ = rp.replay_servo(red, sol, man1)
    rq, _ = rp._replay_servo_py(red, sol, man1)
    sc, sq = rc.stats["servo"], rq.stats["servo"]
    print("C", sc, "\npy", sq)
    assert "torque_clipped" not in sc
    assert sc["peak_servo_torque_Nm"] == pytest.approx(sq["peak_servo_torque_Nm"], rel=1e-10)
    assert sc["peak_servo_torque_Nm"] > 1e-6
    _agree(m, rc, rq)
