"""flexmex optimize (runtime/optimize, issue 11): a rigid-body slew with a known optimum, the
energy-work balance of the solver's trajectory, the replay check, and bad options.

Kept small: a purpose-built rigid spacecraft (hub + three orthogonal momentum wheels, generated into
tmp_path in a few seconds) and coarse grids."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent

RIGID = """name = "rigid1"
description = "rigid hub, three momentum wheels, the first about z (tests/test_optimize.py)"
[hub]
mass = 100.0
inertia = [[80.0, 0.0, 0.0], [0.0, 90.0, 0.0], [0.0, 0.0, 100.0]]
first_moment = [0.0, 0.0, 0.0]
[[devices]]
name = "wz"
kind = "mw"
spin_axis = [0.0, 0.0, 1.0]
gimbal_axis = [1.0, 0.0, 0.0]
I_sw = 0.05
I_tw = 0.03
I_sg = 0.0
I_gg = 0.0
I_tg = 0.01
h_swr = 0.0
delta0_deg = 0.0
[[devices]]
name = "wx"
kind = "mw"
spin_axis = [1.0, 0.0, 0.0]
gimbal_axis = [0.0, 1.0, 0.0]
I_sw = 0.05
I_tw = 0.03
I_sg = 0.0
I_gg = 0.0
I_tg = 0.01
h_swr = 0.0
delta0_deg = 0.0
[[devices]]
name = "wy"
kind = "mw"
spin_axis = [0.0, 1.0, 0.0]
gimbal_axis = [0.0, 0.0, 1.0]
I_sw = 0.05
I_tw = 0.03
I_sg = 0.0
I_gg = 0.0
I_tg = 0.01
h_swr = 0.0
delta0_deg = 0.0
"""


@pytest.fixture(scope="module")
def rigid_dir(tmp_path_factory):
    from flexmex.derive.emit.pipeline import generate

    root = tmp_path_factory.mktemp("opt")
    cfg = root / "rigid1.toml"
    cfg.write_text(RIGID)
    generate([cfg], out_dir=root / "gen")
    return root / "gen" / "rigid1"


def _solve_rigid(rigid_dir, N=12, T=60.0, deg=30.0):
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize.solve import solve

    m = load(rigid_dir)
    red = pb.build_reduced(m)
    x0 = m.initial_state(q=[1, 0, 0, 0])
    man = pb.Maneuver(np.array([1.0, 0, 0, 0]), pb.axis_angle_quat([0, 0, 1], deg), T, False, x0,
                      pb.reduce_state(red, x0, np.zeros(0)), f"z:{deg}")
    sol = solve(red, man, {"effort": 1.0}, pb.Limits(), N=N, d=3, hessian="exact", seed_params={"k0": 1.0})
    return m, red, man, sol


def _cubic_errors(rigid_dir, N):
    m, red, man, sol = _solve_rigid(rigid_dir, N=N)
    t = np.linspace(0, sol.T, 241)
    X = np.asarray(red.fn["full"].map(len(t))(sol.state_at(t).T)).T
    theta = 2 * np.arctan2(X[:, m.state_index("q_3")], X[:, m.state_index("q_0")])
    tau = t / sol.T
    th_f = math.radians(30.0)
    e_theta = np.abs(theta - th_f * (3 * tau ** 2 - 2 * tau ** 3)).max() / th_f
    # the wheel's reaction is the only torque on the hub: theta_ddot = -g_w / (J_z - I_sw), J_z the
    # whole body's inertia about z (hub I_zz + the wheel's I_sw + the frame's I_sg)
    Jeff = m.hub_inertia()[2, 2] + m.param("I_sg_1")
    tm = (np.arange(sol.N) + 0.5) / sol.N
    g_exact = -Jeff * 6 * th_f / sol.T ** 2 * (1 - 2 * tm)        # the linear torque, interval midpoints
    e_g = np.abs(sol.c[0] - g_exact).max() / np.abs(g_exact).max()
    return e_theta, e_g


def test_rigid_minimum_effort_slew_is_the_cubic(rigid_dir):
    """Rest-to-rest minimum int g_w^2 about a principal axis: the analytic optimum is the cubic
    angle theta(t) = theta_f (3 tau^2 - 2 tau^3) with the torque linear in t.  The held torques of
    the transcription converge to it (observed, angle / torque: 7.2e-4 / 7.7e-3 at 12 intervals,
    1.7e-4 / 2.4e-3 at 24)."""
    e12, g12 = _cubic_errors(rigid_dir, 12)
    e24, g24 = _cubic_errors(rigid_dir, 24)
    assert e12 < 0.07 and g12 < 0.7                    # 100x the observed
    assert e24 < e12 / 3.0 and g24 < g12 / 1.5          # O(h^2) convergence to the analytic optimum


def test_solver_trajectory_energy_work_balance(rigid_dir):
    """E(t_k) - E(0) = int_0^t_k P dt along the solver's trajectory (the collocation polynomials,
    P the model's input power, each interval integrated on its own: the held torque jumps at the
    interval ends)."""
    import casadi as ca

    m, red, man, sol = _solve_rigid(rigid_dir, N=24)
    fns = m.casadi_functions(jacobians=False)
    p = ca.DM(m.params)
    full, ufull = red.fn["full"].map(401), red.fn["u_full"].map(401)
    h = sol.T / sol.N
    E, W = [], [0.0]
    for k in range(sol.N):
        t = np.linspace(k * h, (k + 1) * h, 401)
        S = sol.state_at(np.clip(t, k * h, (k + 1) * h * (1 - 1e-12)))
        X = np.asarray(full(S.T)).T
        U = np.asarray(ufull(S.T, np.repeat(sol.c[:, k:k + 1], 401, axis=1))).T
        P = np.array([float(fns["power"](x, u, p)) for x, u in zip(X, U)])
        if k == 0:
            E.append(float(sum(fns["energy"](X[0], p))))
        E.append(float(sum(fns["energy"](X[-1], p))))
        W.append(W[-1] + float(np.trapezoid(P, t)))
    E, W = np.array(E), np.array(W)
    scale = np.abs(W).max()
    assert scale > 1e-3
    res = np.abs(E - E[0] - W).max()
    assert res < 1e-9 * scale, (res, scale)           # observed 2.3e-12
    # the balance must be able to fail: with the torque's sign flipped it does not hold
    assert np.abs(E - E[0] + W).max() > 0.1 * scale


def _cli(args, env=None):
    return subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", "optimize", *args], capture_output=True, text=True,
                          cwd=REPO, env=env)


def test_cli_rigid_verified_and_coarse_not(rigid_dir, tmp_path):
    """The command solves, replays and writes; a deliberately coarse discretization (2 intervals,
    degree 1) is refused by the replay with exit 5 -- never a silent optimum."""
    from flexmex.runtime.cli import main

    out = tmp_path / "ok"
    rc = main(["optimize", str(rigid_dir), "--slew", "z:90", "--time", "20", "--minimize", "effort",
               "--intervals", "12", "--hessian", "exact", "--out", str(out), "--quiet", "--no-compare"])
    assert rc == 0
    d = out / "rigid1_optimize"
    summ = json.loads((d / "summary.json").read_text())
    assert summ["verified"] is True
    assert summ["replay"]["final_attitude_error_deg"] <= 0.01
    z = np.load(d / "trajectory.npz")
    assert list(z["state_names"])[:3] == ["h_x", "h_y", "h_z"]
    assert (d / "comparison.md").is_file()
    out2 = tmp_path / "coarse"
    rc = main(["optimize", str(rigid_dir), "--slew", "z:90", "--time", "20", "--minimize", "effort",
               "--intervals", "8", "--degree", "1", "--hessian", "exact", "--out", str(out2), "--quiet",
               "--no-compare"])      # observed: 0.13 deg off in the replay (the midpoint rule on 2.5-s steps)
    assert rc == 5
    summ = json.loads((out2 / "rigid1_optimize" / "summary.json").read_text())
    assert summ["verified"] is False and summ["replay"]["attitude_ok"] is False


def test_flexible_beats_the_seed_laws_on_residual_vibration(tmp_path):
    """smallsat_mw (3 wheels, 3 beams x 2 modes), 10 deg about z in 20 s: the optimum (modes at rest
    at T), replayed in the full model, leaves far less vibration than the seed's Lyapunov law and
    Lyapunov + SPW flown for the same slew and time (observed: 6e-13 J vs 8.6e-5 J)."""
    from flexmex.runtime.cli import main

    rc = main(["optimize", "smallsat_mw", "--slew", "z:10", "--time", "20", "--intervals", "50",
               "--out", str(tmp_path), "--quiet"])
    assert rc == 0
    summ = json.loads((tmp_path / "smallsat_mw_optimize" / "summary.json").read_text())
    assert summ["verified"] is True
    cmp = summ["comparison"]
    opt = cmp["optimal (replayed)"]
    seeds = [cmp[k] for k in ("Lyapunov", "Lyapunov + SPW")]
    assert all("failed" not in s for s in seeds)
    best = min(s["residual_energy_J"] for s in seeds)
    assert best > 1e-7                                   # the seed's laws do leave vibration
    assert opt["residual_energy_J"] < 1e-3 * best
    assert max(opt["peak_tip_deflection_m"], 0) < min(s["peak_tip_deflection_m"] for s in seeds)
    assert summ["replay"]["final_attitude_error_deg"] <= 0.01


@pytest.mark.parametrize("args, words", [
    (["smallsat_cmg", "--time", "60"], "exactly one of --slew"),
    (["smallsat_cmg", "--slew", "q:30", "--time", "60"], "axis"),
    (["smallsat_cmg", "--slew", "z:abc", "--time", "60"], "not a number"),
    (["smallsat_cmg", "--slew", "z:30"], "exactly one of --time"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "-5"], "positive"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--minimize", "wiggle"], "unknown term"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--minimize", "time"], "free final time"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--intervals", "1"], "--intervals"),
    (["smallsat_mw", "--slew", "z:30", "--time", "60", "--sigma-min", "0.3"], "no CMG cluster"),
    (["nosuchcraft", "--slew", "z:30", "--time", "60"], "unknown spacecraft"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--set", "omega0_x=0.1"], "starts at rest"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--set", "q0_1=0.3"], "starts at rest"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--set", "wiggle=1"], "not a parameter of smallsat_cmg"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--set", "delta0_9=1"], "no such key"),
    (["smallsat_cmg", "--slew", "z:30", "--time", "60", "--set", "delta0_1=inf"], "finite"),
])
def test_bad_options_exit_2(args, words, tmp_path, capsys):
    from flexmex.runtime.cli import main

    rc = main(["optimize", *args, "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("flexmex: error: ") and words in lines[0], err
    assert not any(tmp_path.iterdir())                       # nothing written


def test_start_state_sets_the_rest_state_it_is_given():
    """``optimize --set delta0_I=...``: the maneuver starts at rest at q = 1 with those gimbal angles,
    its momenta those of the model's own initial_state (pbar = Phi vbar + p0, seed eq. 209)."""
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import start_state

    m = load("smallsat_cmg")
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    delta = m.default_delta().copy()
    delta[1] = 0.7
    x = start_state(m, q0, {"delta0_2": 0.7})
    assert np.array_equal(x, m.initial_state(q=q0, delta=delta))
    assert not np.array_equal(x, start_state(m, q0, {}))
    assert np.array_equal(start_state(m, q0, {}), m.initial_state(q=q0))
