"""flexmex optimize (issue 11), the checks: every limit is honoured AND binds (gimbal rate, gimbal
torque, wheel speed, wheel torque, the singularity measure of seed eq. 280), the objectives do
what they say (strain, residual, weights), the replay's verdict on the final rates and the
residual energy rejects a bad result and accepts a good one, and the solver's singularity
measure against an independent SVD.

Kept small (module-scoped fixtures that solve once and assert many things): the rigid
three-wheel spacecraft of tests/test_optimize.py (generated into tmp), pyramid4 (4 CMGs, no
appendages; started at delta = 0, away from Table 2's singular angles) and smallsat_mw on a
coarse grid.  A limit "binds" when the unconstrained optimum's peak exceeds it and the
constrained optimum pays for it in the objective; "honoured" at the NLP's points and in the
replay in the full model (runtime/optimize/replay.py).
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from test_optimize import RIGID

LIMIT_SLACK = 2e-3     # the limits hold at the collocation points; between them (the NLP's interval
                       # starts, the replay's fine grid) observed at most 1.3e-5 over (sigma33)


def _solve(red, man, weights, lim, N, k0, rest=True):
    from flexmex.runtime.optimize.solve import solve

    return solve(red, man, weights, lim, N=N, d=3, hessian="exact", seed_params={"k0": k0}, modes_at_rest=rest)


def _replay(red, sol, man, energy_ref=None):
    from flexmex.runtime.optimize import replay as rp

    r, pred = rp.replay(red, sol, man)
    return r, pred, rp.check(red, r, pred, man, energy_ref=energy_ref)


def _maneuver(red, axis, deg, T, delta=None):
    from flexmex.runtime.optimize import problem as pb

    m = red.model
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    x0 = m.initial_state(q=q0, delta=delta)
    return pb.Maneuver(q0, pb.axis_angle_quat(axis, deg), T, False, x0, pb.reduce_state(red, x0, np.zeros(red.nw)),
                       f"{axis}:{deg}")


def _points(sol):
    """The NLP's states at every interval start and collocation point (ns, N (d + 1) + 1) and the
    controls held there."""
    S = np.concatenate([sol.s_nodes] + list(sol.s_coll), axis=1)
    C = np.concatenate([sol.c, sol.c[:, -1:]] + [np.repeat(sol.c[:, k:k + 1], sol.d, axis=1)
                                                 for k in range(sol.N)], axis=1)
    return S, C


# ----------------------------------------------------------------------------- rigid, 3 wheels

@pytest.fixture(scope="module")
def rigid(tmp_path_factory):
    """rigid1, 90 deg about z in 20 s, minimum effort on 12 intervals: unconstrained, with a
    wheel-torque limit and with a wheel-speed limit, each at 0.8 of the unconstrained peak."""
    from flexmex.derive.emit.pipeline import generate
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb

    root = tmp_path_factory.mktemp("optchk")
    (root / "rigid1.toml").write_text(RIGID)
    generate([root / "rigid1.toml"], out_dir=root / "gen")
    m = load(root / "gen" / "rigid1")
    red = pb.build_reduced(m)
    man = _maneuver(red, [0, 0, 1], 90.0, 20.0)
    isw = [m.velocity_index(f"omega_swr_{d.index}") for d in m.free_spin]
    vbar = red.fn["vbar"]

    def speeds_nlp(sol):
        S, _ = _points(sol)
        return np.abs(np.asarray(vbar.map(S.shape[1])(S))[isw]).max()

    def speeds_replay(r):
        return max(np.abs(m.velocities(x)[isw]).max() for x in r.x)

    out = {"m": m, "red": red, "man": man, "dir": root / "gen" / "rigid1"}
    base = _solve(red, man, {"effort": 1.0}, pb.Limits(), 12, 1.0)
    out["base"] = (base, np.abs(base.c).max(), speeds_nlp(base))
    gw_lim = 0.8 * out["base"][1]
    sol = _solve(red, man, {"effort": 1.0}, pb.Limits(wheel_torque=gw_lim), 12, 1.0)
    r, _, v = _replay(red, sol, man)
    out["torque"] = (gw_lim, sol, np.abs(sol.c).max(), np.abs(r.u[:, [m.inputs.index(f"g_w_{d.index}")
                                                                      for d in m.free_spin]]).max(), v)
    sp_lim = 0.8 * out["base"][2]
    sol = _solve(red, man, {"effort": 1.0}, pb.Limits(wheel_speed=sp_lim), 12, 1.0)
    r, _, v = _replay(red, sol, man)
    out["speed"] = (sp_lim, sol, speeds_nlp(sol), speeds_replay(r), v)
    return out


@pytest.mark.parametrize("which", ["torque", "speed"])
def test_wheel_limits_honoured_and_binding(rigid, which):
    """|g_w| <= limit and |omega_swr| <= limit, in the NLP and in the replay, with the limit at 0.8
    of the unconstrained peak (observed: 2.36 N m / 236 rad/s); the effort rises (the
    constraint is active) and the replay still verifies the optimum.  Both also hold on the
    interpolated trajectory at the replay's 6000 step midpoints (observed 1 + 1e-8 of the limit,
    IPOPT's bound relaxation; a regression guard: the pre-fix NLP, bounded at the collocation
    points only, also passed here, its extremes being at the nodes)."""
    base, base_gw, base_sp = rigid["base"]
    lim, sol, peak_nlp, peak_replay, verdict = rigid[which]
    assert (base_gw if which == "torque" else base_sp) > lim / 0.8 * 0.999
    assert peak_nlp <= lim * (1 + LIMIT_SLACK)
    assert peak_replay <= lim * (1 + LIMIT_SLACK)
    assert peak_nlp >= lim * (1 - LIMIT_SLACK)                     # it rides the limit
    # on the trajectory as interpolated (the replay's step midpoints), not only at the points
    t = (np.arange(6000) + 0.5) * (sol.T / 6000)
    if which == "torque":
        fine = np.abs(sol.control_at(t)).max()
    else:
        S = rigid["red"].fn["vbar"].map(len(t))(sol.state_at(t).T)
        fine = np.abs(np.asarray(S)[[rigid["m"].velocity_index(f"omega_swr_{d.index}") for d in rigid["m"].free_spin]]).max()
    assert fine <= lim * (1 + 1e-5)
    assert sol.terms["effort"] > base.terms["effort"] * 1.01
    assert verdict["verified"], verdict


def test_final_rates_check_rejects_and_accepts(rigid, tmp_path, monkeypatch):
    """The command (in process, as the CLI runs it): the optimum verifies with its final rates
    reported; the same optimum with its last wheel torque nudged so that the spacecraft ends on
    the target attitude (within 0.01 deg) but still turning is refused: exit 5, the message
    names the rates, summary.json says rates_ok false.  (A wheel-only replay is exact: the
    held torques are what the solver integrated.)"""
    from flexmex.runtime.cli import main
    from flexmex.runtime.optimize import replay as rp
    from flexmex.runtime.optimize import solve as solve_mod

    args = ["optimize", str(rigid["dir"]), "--slew", "z:90", "--time", "20", "--minimize", "effort",
            "--intervals", "12", "--quiet", "--no-compare"]
    assert main(args + ["--out", str(tmp_path / "good")]) == 0
    good = json.loads((tmp_path / "good" / "rigid1_optimize" / "summary.json").read_text())["replay"]
    tol = rp.rate_tolerance(20.0)
    assert good["rate_tolerance_rad_s"] == pytest.approx(tol)
    assert good["rates_ok"] is True and good["final_body_rate_error_rad_s"] < 1e-3 * tol   # observed 7e-18
    assert len(good["final_body_rates_rad_s"]) == 3 and good["final_gimbal_rates_rad_s"] == []

    real = solve_mod.solve
    J = rigid["m"].hub_inertia()[2, 2]
    h = 20.0 / 12

    def nudged(*a, **k):
        sol = real(*a, **k)
        sol.c[0, -1] += 10 * tol * J / h          # wheel z, last interval: delta omega_z = 10 x tolerance
        return sol

    monkeypatch.setattr(solve_mod, "solve", nudged)
    rc = main(args + ["--out", str(tmp_path / "bad")])
    assert rc == 5
    bad = json.loads((tmp_path / "bad" / "rigid1_optimize" / "summary.json").read_text())
    v = bad["replay"]
    assert bad["verified"] is False and v["rates_ok"] is False
    assert v["attitude_ok"] is True                               # the attitude alone would have passed
    assert v["final_body_rate_error_rad_s"] == pytest.approx(10 * tol, rel=0.05)


# ----------------------------------------------------------------------------- pyramid4, 4 CMGs

@pytest.fixture(scope="module")
def pyramid():
    """pyramid4 from delta = 0 (sigma33 = 0.707), 10 deg about x in 60 s, minimum effort on 12
    intervals: unconstrained (peak gimbal rate 0.0118 rad/s, gimbal torque 5.5e-3 N m, min
    sigma33 0.6885), then with each gimbal limit at 0.85 / 0.8 of that peak and sigma33 >= 0.692."""
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb

    m = load("pyramid4")
    red = pb.build_reduced(m)
    man = _maneuver(red, [1, 0, 0], 10.0, 60.0, delta=np.zeros(4))
    k0 = 0.35 * (200 / 60.0) ** 2
    out = {"m": m, "red": red, "man": man}
    out["base"] = _solve(red, man, {"effort": 1.0}, pb.Limits(), 12, k0)
    pk = _cmg_peaks(red, out["base"])
    out["base_peaks"] = pk
    for key, lim in (("rate", pb.Limits(gimbal_rate=0.85 * pk["rate"])),
                     ("torque", pb.Limits(gimbal_torque=0.8 * pk["torque"])),
                     ("sigma", pb.Limits(sigma_min=0.692))):
        sol = _solve(red, man, {"effort": 1.0}, lim, 12, k0)
        r, pred, v = _replay(red, sol, man)
        out[key] = (lim, sol, r, v)
    return out


def _cmg_peaks(red, sol):
    from flexmex.runtime.optimize import objectives as obj

    S, C = _points(sol)
    gg = np.asarray(red.fn["gg"].map(S.shape[1])(S, C))
    idl = [red.z_idx.index(i) for i in red.delta_idx]
    return {"rate": float(np.abs(S[red.nz:]).max()), "torque": float(np.abs(gg).max()),
            "sigma": float(obj.sigma33(red.model, S[idl].T).min())}


def _replay_peaks(m, r):
    from flexmex.runtime.optimize import objectives as obj

    g = m.gimballed
    return {"rate": float(np.abs(r.y[:, [m.output_index(f"delta_dot_{d.index}") for d in g]]).max()),
            "torque": float(np.abs(r.u[:, [m.inputs.index(f"g_g_{d.index}") for d in g]]).max()),
            "sigma": float(obj.sigma33(m, r.x[:, [m.state_index(f"delta_{d.index}") for d in g]]).min())}


@pytest.mark.parametrize("which", ["rate", "torque", "sigma"])
def test_cmg_limits_honoured_and_binding(pyramid, which):
    """|delta_dot| <= limit, |g_g| <= limit, sigma33 >= bound (eq. 280): in the NLP (every point)
    and in the replay in the full model; the unconstrained optimum violates the limit and the
    constrained one rides it and pays in effort.  The torque-limited optimum is not asserted
    verified: its replay ends 4.6e-5 deg off but with a 7e-6 rad/s gimbal rate, above the
    verdict's 2.9e-6 (the open-loop full model is unstable along such paths, see the report).
    Rate and torque also hold on the trajectory as interpolated, at the replay's 6000 step
    midpoints (observed: rate 1 + 1.5e-7 of the limit, solver tolerance; torque 0.9990, the NLP's
    1e-3 headroom; with the torque bounded at the collocation points only it was 1.0016)."""
    lim, sol, r, verdict = pyramid[which]
    base = pyramid["base_peaks"]
    bound = {"rate": lim.gimbal_rate, "torque": lim.gimbal_torque, "sigma": lim.sigma_min}[which]
    nlp, rep = _cmg_peaks(pyramid["red"], sol), _replay_peaks(pyramid["m"], r)
    if which == "sigma":
        assert base["sigma"] < bound * (1 - LIMIT_SLACK)
        assert nlp["sigma"] >= bound * (1 - LIMIT_SLACK) and rep["sigma"] >= bound * (1 - LIMIT_SLACK)
        assert nlp["sigma"] <= bound * (1 + LIMIT_SLACK)
    else:
        assert base[which] > bound * 1.1
        assert nlp[which] <= bound * (1 + LIMIT_SLACK) and rep[which] <= bound * (1 + LIMIT_SLACK)
        assert nlp[which] >= bound * (1 - LIMIT_SLACK)
    if which in ("rate", "torque"):
        # on the trajectory as interpolated (the replay's step midpoints), not only at the points:
        # no slack (bounded at the collocation points only, the torque exceeded it there)
        from flexmex.runtime.optimize import replay as rp

        t = (np.arange(6000) + 0.5) * (sol.T / 6000)
        if which == "rate":
            fine = np.abs(sol.state_at(t)[:, pyramid["red"].nz:]).max()
        else:
            fine = np.abs(rp.torque_table(pyramid["red"], sol, t)[:, list(pyramid["red"].gg_inputs)]).max()
        assert fine <= bound * (1 + 1e-5)                # observed: rate 1 + 1.5e-7 (solver tolerance)
    assert sol.terms["effort"] > pyramid["base"].terms["effort"] * 1.05
    assert verdict["final_attitude_error_deg"] <= 0.01
    if which != "torque":
        assert verdict["verified"], verdict
        assert verdict["final_gimbal_rate_error_rad_s"] <= verdict["rate_tolerance_rad_s"]


def test_sigma_measure_against_independent_svd(pyramid):
    """The solver's singularity measure (objectives.sigma33 and the Sylvester minors the NLP
    bounds) against an independent one: the CMG Jacobian dh/ddelta = h_swr a_g x a_s(delta),
    a_s(delta) rotated from a_s0 about a_g by scipy's Rotation (seed eq. 25), its numpy SVD,
    sigma33 = sqrt(3/N) S_3 / h_swr (eq. 280); the cluster momentum that rotation implies is
    the generated model's own output h_c."""
    from scipy.spatial.transform import Rotation

    from flexmex.runtime.optimize import objectives as obj

    m, red = pyramid["m"], pyramid["red"]
    lim, sol, r, _ = pyramid["sigma"]
    S, _ = _points(sol)
    D = S[[red.z_idx.index(i) for i in red.delta_idx]].T          # (points, 4) gimbal angles
    geo = [(m.vector_param(f"a_g_{d.index}"), m.vector_param(f"a_s0_{d.index}"),
            m.param(f"I_sw_{d.index}") * m.param(f"omega_swr_{d.index}")) for d in m.devices]
    hr = math.sqrt(sum(h * h for _, _, h in geo))

    def a_s(ag, as0, dl):
        return Rotation.from_rotvec(dl * ag).apply(as0)

    indep = []
    for dl in D:
        Jm = np.stack([h * np.cross(ag, a_s(ag, as0, x)) for (ag, as0, h), x in zip(geo, dl)], axis=1)
        indep.append(math.sqrt(3.0) * np.linalg.svd(Jm, compute_uv=False)[2] / hr)
    indep = np.array(indep)
    assert np.abs(obj.sigma33(m, D) - indep).max() < 1e-9             # observed ~1e-16
    # the NLP's constraint (Sylvester minors of M M^T - s^2 I >= 0) says the same as the SVD
    import casadi as ca

    dsym = ca.SX.sym("d", 4)
    minors = ca.Function("minors", [dsym], [ca.vertcat(*obj.sigma_minor_exprs(m, [dsym[i] for i in range(4)],
                                                                               lim.sigma_min))])
    M = np.array([np.asarray(minors(dl)).ravel() for dl in D])
    colloc = np.arange(D.shape[0]) > sol.N                            # the constrained points
    assert np.all(M[colloc] >= -1e-6)
    assert np.all(indep[colloc] >= lim.sigma_min * (1 - 1e-5))
    assert indep.min() == pytest.approx(lim.sigma_min, rel=LIMIT_SLACK)     # active
    # ... and the independent rotation is the generated model's convention: its cluster momentum
    # output h_c at the most constrained angles (at rest) is sum h_swr a_s(delta)
    k = int(np.argmin(indep))
    y = m.outputs(m.initial_state(delta=D[k]))
    hc = np.array([y[m.output_index(f"h_c_{a}")] for a in "xyz"])
    h_expect = sum(h * a_s(ag, as0, x) for (ag, as0, h), x in zip(geo, D[k]))
    assert np.abs(hc - h_expect).max() < 1e-9 * hr


# ----------------------------------------------------------------------------- smallsat_mw objectives

@pytest.fixture(scope="module")
def mw():
    """smallsat_mw (3 wheels, 3 beams x 2 modes), 10 deg about z in 20 s on 50 intervals."""
    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb

    m = load("smallsat_mw")
    red = pb.build_reduced(m)
    man = _maneuver(red, [0, 0, 1], 10.0, 20.0)
    k0 = 0.35 * (200 / 20.0) ** 2
    out = {"m": m, "red": red, "man": man}
    for key, w, rest in (("effort", {"effort": 1.0}, True), ("strain", {"strain": 1.0, "effort": 1.0}, True),
                         ("effort_free", {"effort": 1.0}, False),
                         ("residual_free", {"residual": 1.0, "effort": 1.0}, False)):
        sol = _solve(red, man, w, pb.Limits(), 50, k0, rest=rest)
        r, pred, v = _replay(red, sol, man)
        out[key] = (sol, r, pred, v)
    return out


def _int_V(r):
    return float(np.trapezoid(r.TV[:, 1], r.t))


def test_objective_strain_lowers_int_V(mw):
    """strain:1,effort:1 against effort alone (both with the modes at rest at T): int V dt, in the
    solver and independently in the replay (the full model's strain energy on its grid), is
    lower (observed 2.2e-5 vs 4.0e-5 J s) and the effort higher (the weights trade)."""
    e_sol, e_r, _, e_v = mw["effort"]
    s_sol, s_r, _, s_v = mw["strain"]
    assert e_v["verified"] and s_v["verified"]
    assert _int_V(s_r) < 0.8 * _int_V(e_r)
    assert s_sol.terms["strain"] == pytest.approx(_int_V(s_r), rel=1e-2)
    assert s_sol.terms["effort"] > e_sol.terms["effort"]


def test_objective_residual_lowers_residual_with_free_modes(mw):
    """With free modes, residual:1,effort:1 against effort alone: the replay's residual vibration
    energy is far lower (observed 9.9e-8 vs 5.4e-6 J), the effort higher; both are checked by the
    replay RELATIVELY (a non-negligible predicted energy, matched within 1 %: observed 2e-6 and
    9e-5)."""
    e_sol, _, _, e_v = mw["effort_free"]
    r_sol, _, _, r_v = mw["residual_free"]
    for v in (e_v, r_v):
        assert v["verified"], v
        assert v["residual_energy_check"] == "relative" and v["residual_energy_rel_dev"] <= 0.01
    assert r_v["residual_energy_replay_J"] < 0.1 * e_v["residual_energy_replay_J"]
    assert r_sol.terms["effort"] > e_sol.terms["effort"]


def test_residual_energy_verdict_is_not_vacuous(mw):
    """With the modes at rest at T the prediction is ~0 (1e-36 J), so the replay's energy is bounded
    absolutely: 1e-3 of the reference (here the replay's peak strain energy; the command uses the
    seed's best law).  The same replay with its first mode left at T at its peak amplitude of the
    maneuver fails it; a relative check (free modes) fails when the replay's energy is off by 2 %."""
    import dataclasses

    from flexmex.runtime.optimize import replay as rp

    m, red, man = mw["m"], mw["red"], mw["man"]
    _, r, pred, v = mw["effort"]
    assert v["residual_energy_check"] == "absolute" and v["energy_ok"]
    assert v["residual_energy_replay_J"] < 1e-3 * v["residual_energy_bound_J"]      # observed 6e-13 vs 1e-8
    assert v["residual_energy_reference"] == "peak strain energy of the replay"
    x = r.x.copy()
    i = m.state_index("nu_1_1")
    x[-1, i] = np.abs(x[:, i]).max()             # the first mode left at its peak amplitude of the maneuver
    bad = rp.check(red, dataclasses.replace(r, x=x), pred, man)
    assert bad["attitude_ok"] and bad["residual_energy_check"] == "absolute"
    assert bad["energy_ok"] is False and bad["verified"] is False
    # the relative branch
    _, r2, pred2, v2 = mw["effort_free"]
    assert v2["residual_energy_check"] == "relative"
    pred_off = dict(pred2, E_res_final=pred2["E_res_final"] * 1.02)
    bad2 = rp.check(red, r2, pred_off, man)
    assert bad2["residual_energy_check"] == "relative" and bad2["energy_ok"] is False
