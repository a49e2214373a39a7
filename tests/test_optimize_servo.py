"""flexmex optimize (issue 11): the replay through the gimbal-rate servo of seed eq. 244
(runtime/optimize/replay.py, ``--replay servo``, the default for gimballed clusters).

pyramid4 (4 CMGs, no appendages) from delta = 0 on 12 intervals: 20 deg about x in 60 s at
minimum effort with the gimbal torque limited to 0.008 N m (0.8 of the unconstrained peak,
9.98e-3 N m observed) -- an optimum whose open-loop replay diverges (observed: 10.1 deg off,
3.56 rad/s gimbal rates at T) and which the servo replay verifies with a correction of 1.9e-5 of
the feed-forward torque, its motor clip at the limit never binding (the NLP bounds the torque
on the interpolated trajectory, runtime/optimize/transcription.py); and 10 deg about x
unconstrained, verified by both replays, which then agree."""
from __future__ import annotations

import json

import numpy as np
import pytest

DELTA0 = [arg for j in range(1, 5) for arg in ("--set", f"delta0_{j}=0")]
TORQUE_CASE = ["optimize", "pyramid4", "--slew", "x:20", "--time", "60", "--minimize", "effort", "--intervals", "12",
               "--gimbal-torque-max", "0.008", "--no-compare", "--quiet"] + DELTA0


def test_servo_verifies_what_open_replay_does_not(tmp_path, monkeypatch, capsys):
    """The gimbal-torque-limited case, run as the CLI runs it (one solve shared by the two runs):
    by default (servo) exit 0, summary.json says which replay ran, K_delta = 10 1/s and a small
    correction (observed peak |g_servo| / peak |g_ff| = 1.9e-5), the final gimbal rates within the
    unchanged tolerance, the applied torque within the limit and the motor's clip never binding
    (the NLP bounds the torque on the interpolated trajectory, transcription.py: observed peak
    demand 7.9968e-3 N m; before, bounded at the collocation points only, it exceeded the limit
    between them and the clip bound in 772 of 6000 steps); ``--replay open`` on the same
    optimum exits 5, not verified (the attitude check fails: observed 10.1 deg)."""
    from flexmex.runtime.cli import main
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import solve as solve_mod

    real, cache = solve_mod.solve, []

    def once(*a, **k):
        if not cache:
            cache.append(real(*a, **k))
        return cache[0]

    monkeypatch.setattr(solve_mod, "solve", once)
    assert main(TORQUE_CASE + ["--out", str(tmp_path / "servo")]) == 0
    s = json.loads((tmp_path / "servo" / "pyramid4_optimize" / "summary.json").read_text())
    v = s["replay"]
    assert s["verified"] is True and v["verified"] is True
    assert v["mode"] == "servo" and v["K_delta_1_s"] == 10.0
    assert 0 < v["servo_correction"] < 2e-3                                   # observed 1.9e-5
    assert v["torque_clipped"] is False and v["clipped_stages"] == 0 and v["peak_demanded_torque_Nm"] <= 0.008
    assert v["servo_correction"] == pytest.approx(v["peak_servo_torque_Nm"] / v["peak_feedforward_torque_Nm"])
    assert v["final_attitude_error_deg"] <= 0.01 and v["rates_ok"]
    tr = np.load(tmp_path / "servo" / "pyramid4_optimize" / "trajectory.npz")
    m = load("pyramid4")
    ig = [m.inputs.index(f"g_g_{j}") for j in range(1, 5)]
    assert np.abs(tr["u"][:, ig]).max() <= 0.008 * (1 + 2e-3)               # the limit, with the servo on top

    capsys.readouterr()
    rc = main(TORQUE_CASE + ["--replay", "open", "--out", str(tmp_path / "open")])
    assert rc == 5
    err = capsys.readouterr().err
    assert err.startswith("flexmex: error: pyramid4: the optimum was NOT verified by the open replay")
    assert "final attitude error" in err and err.count("\n") == 1
    o = json.loads((tmp_path / "open" / "pyramid4_optimize" / "summary.json").read_text())
    assert o["verified"] is False and o["replay"]["mode"] == "open" and o["replay"]["attitude_ok"] is False
    assert len(cache) == 1


def test_servo_replay_agrees_with_open_replay_when_both_verify(pyr10):
    """10 deg about x in 60 s, unconstrained: both replays verify, the servo's correction is tiny
    (observed 9e-6 of the feed-forward) and the two full-model trajectories agree: max |x_servo -
    x_open| over every state and sample <= 2e-6 (observed 1.6e-8), the final attitude errors both
    ~1e-8 deg, the applied torques within 3e-6 N m (observed 2.4e-8; peak 5.5e-3)."""
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize import replay as rp

    m, red, man, sol = pyr10
    q0, x0 = man.q0, man.x0
    ro, po = rp.replay(red, sol, man)
    rs, ps = rp.replay_servo(red, sol, man)
    vo, vs = rp.check(red, ro, po, man), rp.check(red, rs, ps, man)
    assert vo["verified"] and vs["verified"]
    assert np.allclose(ro.t, rs.t, rtol=0, atol=1e-9)
    assert np.abs(rs.x - ro.x).max() <= 2e-6
    assert np.abs(rs.u[:-1] - ro.u[:-1]).max() <= 3e-6
    assert abs(vs["final_attitude_error_deg"] - vo["final_attitude_error_deg"]) <= 5e-6
    st = rs.stats["servo"]
    assert st["mode"] == "servo" and 0 < st["servo_correction"] < 1e-3
    # the servo acts: a start off the optimum (gimbal 1 turning, its momentum h_ga_1 raised) is
    # pulled onto the optimum's gimbal rates, exp(-K_delta t)
    x1 = x0.copy()
    x1[m.state_index("h_ga_1")] += 1e-3 * m.param("I_sw_1")
    G = [m.velocity_index(f"delta_dot_{j}") for j in range(1, 5)]
    w0 = m.velocities(x1)[G] - m.velocities(x0)[G]
    rp1, _ = rp.replay_servo(red, sol, pb.Maneuver(q0, man.qf, 60.0, False, x1, man.s0, "x:10 perturbed"))
    def err(i):
        return np.abs(m.velocities(rp1.x[i])[G] - m.velocities(rs.x[i])[G]).max() / np.abs(w0).max()
    n1 = int(round(0.1 / rs.stats["dt"]))
    print("PERTURB", np.abs(w0).max(), err(n1), err(5 * n1), err(10 * n1), err(30 * n1), rp1.stats["servo"])
    assert np.abs(w0).max() > 1e-4
    assert 0.2 < err(n1) < 0.6               # exp(-K_delta t) = 0.37 at 0.1 s
    assert err(10 * n1) < 0.05               # 1 s: the transient gone, a P-servo's small steady offset left


@pytest.mark.parametrize("extra, msg", [
    (["smallsat_mw", "--replay", "servo"], "smallsat_mw has no gimballed devices"),
    (["pyramid4", "--replay", "open", "--servo-gain", "5"], "--servo-gain: only with --replay servo"),
    (["pyramid4", "--servo-gain", "-1"], "--servo-gain -1"),
])
def test_replay_options_bad_input(extra, msg, tmp_path, capsys):
    """Bad --replay / --servo-gain: one line, exit 2, nothing written (checked before solving)."""
    from flexmex.runtime.cli import main

    rc = main(["optimize"] + extra[:1] + ["--slew", "z:10", "--time", "20", "--out", str(tmp_path)] + extra[1:])
    err = capsys.readouterr().err
    assert rc == 2 and err.startswith("flexmex: error:") and msg in err and err.count("\n") == 1
    assert not any(tmp_path.iterdir())


@pytest.fixture(scope="module")
def pyr10(pyramid4_x10):
    """pyramid4, 10 deg about x in 60 s at minimum effort, unconstrained, 12 intervals
    (tests/conftest.py's pyramid4_x10, solved once)."""
    return pyramid4_x10


def test_servo_replay_clips_gimbal_torque_and_reports_it(pyr10):
    """--gimbal-torque-max in the servo replay: the motor torque applied at every RK4 stage is
    clipped at the limit and the clip is recorded.  A limit 10x above the optimum's peak never
    binds (torque_clipped false, 0 stages, the trajectory identical to the unlimited replay); a
    limit at half the unlimited replay's peak torque binds (observed: clipped over a large part of
    the steps), the applied torques stay within it, the demand before the clip exceeds it, and the
    replay, no longer the optimum, fails the verdict (it ends off target)."""
    from flexmex.runtime.optimize import replay as rp

    m, red, man, sol = pyr10
    gg = list(red.gg_inputs)
    r0, _ = rp.replay_servo(red, sol, man)
    peak = float(np.abs(r0.u[:, gg]).max())
    assert "torque_clipped" not in r0.stats["servo"]            # no limit: nothing to report
    r1, p1 = rp.replay_servo(red, sol, man, torque_max=10 * peak)
    s1 = r1.stats["servo"]
    assert s1["torque_clipped"] is False and s1["clipped_stages"] == 0 and s1["first_clip_t_s"] is None
    assert s1["peak_demanded_torque_Nm"] == pytest.approx(peak, rel=1e-6)
    assert np.array_equal(r1.x, r0.x)
    lim = 0.5 * peak
    r2, p2 = rp.replay_servo(red, sol, man, torque_max=lim)
    s2 = r2.stats["servo"]
    print("CLIP", peak, s2)
    assert s2["torque_clipped"] is True and s2["gimbal_torque_limit_Nm"] == lim
    assert 0 < s2["clipped_steps"] <= s2["clipped_stages"] <= 4 * r2.stats["steps"]
    assert s2["clipped_steps"] >= 0.05 * r2.stats["steps"]
    assert 0 <= s2["first_clip_t_s"] < man.T
    assert s2["peak_demanded_torque_Nm"] > lim and s2["peak_clip_excess_Nm"] > 0
    assert np.abs(r2.u[:, gg]).max() <= lim * (1 + 1e-12)
    v2 = rp.check(red, r2, p2, man)
    assert v2["verified"] is False and v2["attitude_ok"] is False


def test_optimize_reports_a_binding_clip(pyr10, tmp_path, monkeypatch, capsys):
    """The command, as a user runs it: the unconstrained optimum (the solver stubbed to return it)
    replayed with --gimbal-torque-max at half its peak torque: exit 5, one line that says the
    torque was clipped at the limit, summary.json replay.torque_clipped true."""
    from flexmex.runtime.cli import main
    from flexmex.runtime.optimize import replay as rp
    from flexmex.runtime.optimize import solve as solve_mod

    m, red, man, sol = pyr10
    t = np.linspace(0.0, man.T, 6001)
    lim = 0.5 * float(np.abs(rp.torque_table(red, sol, t)[:, list(red.gg_inputs)]).max())
    monkeypatch.setattr(solve_mod, "solve", lambda *a, **k: sol)
    rc = main(["optimize", "pyramid4", "--slew", "x:10", "--time", "60", "--minimize", "effort", "--intervals", "12",
               "--gimbal-torque-max", f"{lim!r}", "--no-compare", "--quiet", "--out", str(tmp_path)] + DELTA0)
    err = capsys.readouterr().err
    assert rc == 5 and err.count("\n") == 1
    assert err.startswith("flexmex: error: pyramid4: the optimum was NOT verified by the servo replay")
    assert f"gimbal torque was clipped at the limit {lim:g} N m" in err
    s = json.loads((tmp_path / "pyramid4_optimize" / "summary.json").read_text())
    assert s["verified"] is False and s["replay"]["torque_clipped"] is True
    assert s["replay"]["clipped_steps"] > 0 and s["warnings"] and "clipped" in s["warnings"][0]
