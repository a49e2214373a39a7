"""Optimal reorientations on the generated model (``flexmex optimize``, issue 11): rest to rest,
or rest to spin (``--final-rate``: the target attitude with omega(T) = w_f, :func:`parse_final_rate`).

Modules: :mod:`.problem` (maneuver, reduced model with the gimbal dynamics eliminated exactly,
scaling), :mod:`.transcription` (direct collocation), :mod:`.objectives` (terms and
constraints), :mod:`.solve` (CasADi Opti + IPOPT, Lyapunov warm start), :mod:`.replay` (the
full model in the C runtime), :mod:`.report` (comparison with the seed's laws, outputs).

Exit codes of ``flexmex optimize``: 0 solved and verified by the replay; 2 bad input; 4 the
solver failed (IPOPT did not converge; nothing but the message); 5 solved but the replay in
the full model did not confirm it: final attitude, final body and gimbal rates, peak tip
deflection, residual vibration energy (the rules in :mod:`.replay`; outputs written,
summary.json ``verified: false`` and the failed checks in the message).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import UsageError

EXIT_SOLVER_FAILED = 4
EXIT_NOT_VERIFIED = 5


class OptimizeFailed(Exception):
    """The optimization did not give a verified optimum; ``.code`` is the exit status."""

    def __init__(self, msg: str, code: int, out=None):
        super().__init__(msg)
        self.code = code
        self.out = out


#: the initial conditions ``--set`` may give: a rest-to-rest maneuver starts at rest (rates, modes 0)
REST_START_KEYS = ("delta0", "omega_swr0")


def start_state(model, q0, overrides) -> np.ndarray:
    """The maneuver's initial state: at rest at ``q0``, the gimbals at the file's delta0 and the
    rotors at its rates unless ``overrides`` sets ``delta0_I`` / ``omega_swr0_I`` (model parameters
    in ``overrides`` are set on ``model``); the checks and error messages of ``simulate``'s
    ``--set`` (runtime/runs.plan_run)."""
    from ..runkeys import INITIAL_KEYS
    from ..runs import plan_run

    overrides = dict(overrides or {})
    for k in overrides:
        base = k.rpartition("_")[0]
        if k.startswith("q0_") or (base in INITIAL_KEYS and base not in REST_START_KEYS):
            raise UsageError(f"optimize --set {k}: a rest-to-rest maneuver starts at rest at q = (1, 0, 0, 0); "
                             f"of the initial conditions only {', '.join(b + '_I' for b in REST_START_KEYS)} "
                             "can be set (the target: --slew / --to)")
        if k not in model._pidx and base not in INITIAL_KEYS:
            raise UsageError(f"optimize --set {k}: not a parameter of {model.name} nor one of "
                             f"{', '.join(b + '_I' for b in REST_START_KEYS)} "
                             f"('flexmex simulate {model.name} --list' lists the parameters)")
    for i, v in enumerate(q0):
        overrides[f"q0_{i}"] = float(v)
    return plan_run(model, "none", None, overrides).x0


def optimize(spacecraft, slew=None, to=None, time=None, time_max=None, minimize=None, intervals=150, degree=3,
             gimbal_rate_max=None, gimbal_torque_max=None, wheel_speed_max=None, wheel_torque_max=None,
             sigma_min=None, hessian="exact", max_iter=500, out="reports/optimize", seed_k0=None,
             replay_dt=0.01, compare=True, progress=None, free_modes=False, overrides=None, replay=None,
             servo_gain=None, final_rate=None) -> dict:
    """Solve, replay, compare and write ``out/<spacecraft>_optimize/``; returns the summary.
    ``final_rate`` (``--final-rate wx,wy,wz``, rad/s, body frame at T; None or zeros: rest to rest):
    rest to spin, the spacecraft ends at the target attitude with omega(T) = w_f (see
    :func:`parse_final_rate`).
    ``overrides`` (``--set``): model parameters and the rest state the maneuver starts from,
    ``delta0_I`` / ``omega_swr0_I`` (as for ``simulate``, checked by the same rules); the start is
    at rest, at q = (1, 0, 0, 0).  ``replay``: 'servo' (the default for gimballed clusters: through
    the gimbal-rate servo of seed eq. 244, gain ``servo_gain`` K_delta, default 10 1/s) or 'open'
    (the motor torques open loop; the default and the only one for wheels-only clusters), see
    :mod:`.replay`.
    Raises UsageError (bad input), OptimizeFailed (code 4: solver; 5: replay not verified)."""
    from ..fileio import claim_output_dir, output_dir_problem
    from .. import sim as simmod
    from ..model import load
    from ..runs import check_model_size
    from . import objectives as obj
    from . import problem as pb
    from . import replay as rp
    from . import report
    from .solve import SolverFailed, solve

    if (slew is None) == (to is None):
        raise UsageError("optimize: give exactly one of --slew AXIS:DEG or --to q0,q1,q2,q3")
    if (time is None) == (time_max is None):
        raise UsageError("optimize: give exactly one of --time T (fixed) or --time-max T (free final time)")
    T = float(time if time is not None else time_max)
    if not (math.isfinite(T) and T > 0):
        raise UsageError(f"optimize: --time {T:g}: the maneuver time must be a positive number of seconds")
    if not (isinstance(intervals, int) and 2 <= intervals <= 2000):
        raise UsageError(f"optimize: --intervals {intervals}: must be an integer in 2..2000")
    if degree not in (1, 2, 3, 4, 5):
        raise UsageError(f"optimize: --degree {degree}: must be 1..5")
    if hessian not in ("exact", "limited-memory"):
        raise UsageError(f"optimize: --hessian {hessian!r}: one of exact, limited-memory")
    for nm, v in (("--gimbal-rate-max", gimbal_rate_max), ("--gimbal-torque-max", gimbal_torque_max),
                  ("--wheel-speed-max", wheel_speed_max), ("--wheel-torque-max", wheel_torque_max),
                  ("--sigma-min", sigma_min), ("--replay-dt", replay_dt), ("--servo-gain", servo_gain)):
        if v is not None and not (math.isfinite(float(v)) and float(v) > 0):
            raise UsageError(f"optimize: {nm} {v}: must be a positive number")
    weights = obj.parse_objective(minimize)
    w_f = parse_final_rate(final_rate)
    spin = bool(np.any(w_f != 0.0))
    if spin and time_max is not None:
        raise UsageError("optimize: --final-rate with --time-max (free final time): not supported; a rest-to-spin "
                         "maneuver needs a fixed --time T")
    if "time" in weights and time_max is None:
        raise UsageError("optimize: --minimize time needs a free final time: give --time-max T instead of --time")
    if slew is not None:
        axis, deg = pb.parse_slew(slew)
        qf = pb.axis_angle_quat(axis, deg)
        label = f"slew {deg:g} deg about {np.round(axis, 4).tolist()}"
    else:
        qf = pb.parse_quat(to)
        label = f"to q = {np.round(qf, 6).tolist()}"
    if spin:
        label += f", to spin at {w_f.tolist()} rad/s"
    model = load(spacecraft)
    check_model_size(model)
    if sigma_min is not None and not (model.devices and all(d.kind == "cmg" for d in model.devices)):
        raise UsageError(f"optimize: --sigma-min: {model.name} has no CMG cluster (eq. 280 bounds CMG gimbal angles)")
    if gimbal_rate_max is not None and not model.gimballed:
        raise UsageError(f"optimize: --gimbal-rate-max: {model.name} has no gimballed devices")
    if replay not in (None, "open", "servo"):
        raise UsageError(f"optimize: --replay {replay!r}: one of open, servo")
    if replay is None:
        replay = "servo" if model.gimballed else "open"
    if replay == "servo" and not model.gimballed:
        raise UsageError(f"optimize: --replay servo: {model.name} has no gimballed devices (the servo of eq. 244 "
                         "drives gimbal rates); use --replay open")
    if servo_gain is not None and replay != "servo":
        raise UsageError("optimize: --servo-gain: only with --replay servo (the gimbal-rate servo, eq. 244)")
    K_delta = rp.K_DELTA if servo_gain is None else float(servo_gain)
    if (wheel_speed_max is not None or wheel_torque_max is not None) and not model.free_spin:
        raise UsageError(f"optimize: --wheel-*-max: {model.name} has no free-spin wheels")
    d = Path(out) / f"{model.name}_optimize"
    prob = output_dir_problem(d)
    if prob:
        raise UsageError(prob)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    x0 = start_state(model, q0, overrides)
    red = pb.build_reduced(model)
    s0 = pb.reduce_state(red, x0, np.zeros(red.nw))
    man = pb.Maneuver(q0, qf, T, time_max is not None, x0, s0, label)
    lim = pb.Limits(gimbal_rate_max, gimbal_torque_max, wheel_speed_max, wheel_torque_max, sigma_min)
    seed_params = {} if seed_k0 is None else {"k0": float(seed_k0)}
    if seed_k0 is None:
        seed_params = {"k0": default_k0(model, T)}
    try:
        sol = solve(red, man, weights, lim, N=intervals, d=degree, hessian=hessian, max_iter=max_iter,
                    seed_params=seed_params, modes_at_rest=not free_modes, omega_f=tuple(w_f))
    except SolverFailed as e:
        raise OptimizeFailed(str(e), EXIT_SOLVER_FAILED) from None
    if replay == "servo":
        try:
            r, pred = rp.replay_servo(red, sol, man, replay_dt, K_delta, torque_max=gimbal_torque_max)
        except simmod.SimulationError as e:
            raise OptimizeFailed(f"{model.name}: the optimum was NOT verified: {e} (try --replay open, a larger "
                                 "--servo-gain or more --intervals)", EXIT_NOT_VERIFIED) from None
        servo_rec = r.stats["servo"]
    else:
        r, pred = rp.replay(red, sol, man, replay_dt)
        servo_rec = {"mode": "open"}
    # the seed's Lyapunov law (eqs. 232-243) is rest to rest: it is not flown against a spin target
    seed = report.fly_seed(model, man, sol.T, seed_params) if compare and not spin else {}
    verdict = rp.check(red, r, pred, man, energy_ref=report.best_seed_energy(seed), omega_f=tuple(w_f))
    verdict.update(servo_rec)
    warnings = []
    if servo_rec.get("torque_clipped"):
        warnings.append(f"the servo replay's gimbal torque was clipped at the limit {servo_rec['gimbal_torque_limit_Nm']:g} "
                        f"N m in {servo_rec['clipped_steps']} of {r.stats['steps']} steps (first at t = "
                        f"{servo_rec['first_clip_t_s']:g} s; peak demand {servo_rec['peak_demanded_torque_Nm']:.4g} N m)")
    claim_output_dir(d)
    record = {"spacecraft": model.name, "maneuver": label, "q0": q0.tolist(), "q_f": qf.tolist(),
              "T_s": sol.T, "final_rate_rad_s": w_f.tolist(),
              "free_time": man.free_time, "objective": weights, "set": dict(overrides or {}),
              "limits": {k: v for k, v in vars(lim).items()},
              "method": {"transcription": "direct collocation (Legendre)", "intervals": sol.N, "degree": sol.d,
                         "controls": "gimbal accelerations (held), wheel torques (held)",
                         "model": "reduced: gimbal dynamics eliminated exactly (runtime/optimize/problem.py)",
                         "hessian": hessian},
              "solver": {"status": sol.status, "iterations": sol.iterations, "objective": sol.objective,
                         "terms": sol.terms, "wall_s": sol.wall_s},
              "modes_at_rest_at_T": (not free_modes) and model.n_appendages > 0,
              "warm_start": sol.warm_start, "seed_law_params": seed_params, "replay": verdict,
              "verified": verdict["verified"], "warnings": warnings, "out": str(d)}
    if spin and compare:
        record.setdefault("notes", []).append(
            "comparison with the seed's laws skipped: its Lyapunov law (eqs. 232-243) and Lyapunov + SPW "
            "(eq. 325) are rest-to-rest laws and do not fly a rest-to-spin maneuver; the replay's absolute "
            "residual-energy bound is then relative to its own peak strain energy (as with --no-compare)")
    if spin:
        record["warm_start_note"] = ("the warm start is the rest-to-rest Lyapunov maneuver to the target "
                                     "attitude; the final body rate w_f is reached by the NLP")
    report.write(d, model, man, sol, r, pred, verdict, seed, record)
    if not verdict["verified"]:
        why = []
        v = verdict
        if not v["attitude_ok"]:
            why.append(f"final attitude error {v['final_attitude_error_deg']:.3g} deg > {rp.ATT_TOL_DEG} deg")
        if not v["rates_ok"]:
            why.append(f"final body / gimbal rate error {v['final_body_rate_error_rad_s']:.3g} / "
                       f"{v['final_gimbal_rate_error_rad_s']:.3g} rad/s (tolerance {v['rate_tolerance_rad_s']:.3g})")
        if v.get("deflection_ok") is False:
            why.append(f"peak tip deflection off by {100 * v['peak_tip_deflection_rel_dev']:.3g} %")
        if v.get("energy_ok") is False and v["residual_energy_check"] == "relative":
            why.append(f"residual energy off by {100 * v['residual_energy_rel_dev']:.3g} %")
        elif v.get("energy_ok") is False:
            why.append(f"residual energy {v['residual_energy_replay_J']:.3g} J > {rp.REST_ENERGY_REL:g} x "
                       f"{v['residual_energy_reference']} ({v['residual_energy_reference_J']:.3g} J)")
        raise OptimizeFailed(f"{model.name}: the optimum was NOT verified by the {replay} replay in the full model: "
                             f"{'; '.join(why + warnings)} (try more --intervals); results in {d}", EXIT_NOT_VERIFIED, d)
    return record


def parse_final_rate(text) -> np.ndarray:
    """``--final-rate wx,wy,wz``: the body angular velocity omega(T) the maneuver ends with, rad/s,
    body frame at T (three finite numbers; None: 0 0 0, rest to rest).  Rest to spin: the
    spacecraft starts at rest, so its total angular momentum stays zero (no external torque,
    seed eq. 209 with the h-rows conserved) and the cluster ends holding H_c = -J w_f (J the
    locked inertia); the gimbal rates are 0 at T (a stationary spin held by the cluster)."""
    if text is None:
        return np.zeros(3)
    if isinstance(text, str):
        parts = [t for t in text.replace(" ", ",").split(",") if t != ""]
    else:
        parts = list(text)
    if len(parts) != 3:
        raise UsageError(f"optimize: --final-rate {text!r}: give three numbers wx,wy,wz (rad/s, body frame), "
                         f"got {len(parts)}")
    try:
        w = np.array([float(v) for v in parts], float)
    except ValueError:
        raise UsageError(f"optimize: --final-rate {text!r}: not a number (three numbers wx,wy,wz, rad/s)") from None
    if not np.all(np.isfinite(w)):
        raise UsageError(f"optimize: --final-rate {text!r}: the rates must be finite numbers (rad/s)")
    return w


def default_k0(model, T: float) -> float:
    """A Lyapunov gain (eq. 232) for the warm start and the comparison: the seed's 0.35 for its
    200-s CMG maneuvers (Sec. 6.1.4) scaled as 1/T^2 to the maneuver time (k0 ~ omega_n^2)."""
    return 0.35 * (200.0 / T) ** 2 if T < 200.0 else 0.35
