"""Assemble and solve the NLP (CasADi Opti + IPOPT): reduced model, collocation, objectives,
constraints, scaling and the warm start from the seed's Lyapunov maneuver."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..errors import UsageError
from . import objectives as obj
from .problem import Limits, Maneuver, Reduced, quat_conj, scales
from .transcription import Grid, collocation_coefficients, evaluate, path_points, transcribe


TORQUE_HEADROOM = 1e-3   # the gimbal torque's samples stay this fraction under --gimbal-torque-max:
                         # room for the excess between samples and the servo's correction (transcription.py)


class SolverFailed(Exception):
    """IPOPT did not converge (exit 4)."""


@dataclass
class Solution:
    T: float
    N: int
    d: int
    tau: np.ndarray
    t_nodes: np.ndarray          # (N+1,)
    s_nodes: np.ndarray          # (ns, N+1)
    s_coll: np.ndarray           # (N, ns, d)
    c: np.ndarray                # (nc, N) piecewise constant
    status: str
    iterations: int
    objective: float
    terms: dict
    wall_s: float
    warm_start: dict

    def state_at(self, t: np.ndarray) -> np.ndarray:
        return evaluate(self.s_nodes, self.s_coll, self.tau, self.T, self.N, np.asarray(t, float))

    def control_at(self, t: np.ndarray) -> np.ndarray:
        h = self.T / self.N
        k = np.clip(np.floor(np.asarray(t, float) / h + 1e-9).astype(int), 0, self.N - 1)
        return self.c[:, k].T


WARM_SETTLE = 8.0     # omega_n T of the re-flown warm start (critically damped: settled to ~1e-3)
WARM_MISS = 0.1       # re-fly when the seed's gains end farther off than this fraction of the slew


def _fly_lyapunov(m, man, params):
    from .. import sim as simmod

    dt = 0.01
    Tw = math.ceil(man.T / dt - 1e-9) * dt
    info = {"law": "lyapunov", "law_params": dict(params), "ok": True}
    try:
        r = simmod.simulate(m, "lyapunov", dict(params, q_f=list(man.qf)), man.x0, Tw, dt=dt, t_out=dt)
        t, X, Y = r.t, r.x, r.y
    except simmod.SimulationError as e:
        info["ok"] = False
        info["message"] = str(e)
        if e.result is None or len(e.result.t) < 2:
            return None, info
        t, X, Y = e.result.t, e.result.x, e.result.y
    return (t, X, Y), info


def warm_start(red: Reduced, man: Maneuver, seed_params: dict, t_grid: np.ndarray):
    """The seed's Lyapunov maneuver of the same slew (flexmex.runtime.sim, compiled), sampled at the
    NLP's times: states s = [z; delta_dot]; controls: the gimbal accelerations of its rates
    (differences over the intervals) and its wheel torques.

    If the seed's gains (``seed_params``, the comparison's) end the maneuver farther off than
    ``WARM_MISS`` of the slew angle at T (hubble 20 deg / 300 s with k0 = 0.35 N m: 16.3 deg off,
    its attitude loop's period 2 pi sqrt(J_z/k0) ~ 27 min), the law is flown again with the gain
    of a loop that settles in T, k0 = J_max (WARM_SETTLE / T)^2 (eqs. 232-233, critically damped
    K1; hubble: 52.7 N m, 0.017 deg off at T), and the closer of the two is the warm start
    (``warm_start.refined_k0`` records it): a warm start that ends near the target starts IPOPT
    near feasibility (hubble, 150 intervals, modes free at T: 4 iterations).  The flights are
    remembered on ``red`` (one entry), so the stages of a staged solve fly them once."""
    from .replay import qerr_deg

    m = red.model
    key = (tuple(np.asarray(man.qf, float)), float(man.T), np.asarray(man.x0, float).tobytes(),
           tuple(sorted((k, repr(v)) for k, v in seed_params.items())))
    memo = red.__dict__.setdefault("_warm_memo", {})       # one entry: the staged solve's stages share it
    if key in memo:
        raw, info = memo[key]
        return _sample(red, raw, t_grid), raw, dict(info)
    raw, info = _fly_lyapunov(m, man, seed_params)
    iq = [m.state_index(f"q_{i}") for i in range(4)]
    ang = math.degrees(2.0 * math.acos(min(1.0, abs(float(np.dot(man.q0, man.qf))))))
    err = qerr_deg(raw[1][-1, iq], man.qf) if raw is not None else float("inf")
    info["final_error_deg"] = err
    if not (err <= WARM_MISS * ang):
        k0 = float(np.max(np.linalg.eigvalsh(m.hub_inertia()))) * (WARM_SETTLE / man.T) ** 2
        raw2, info2 = _fly_lyapunov(m, man, dict(seed_params, k0=k0))
        err2 = qerr_deg(raw2[1][-1, iq], man.qf) if raw2 is not None else float("inf")
        if err2 < err:
            raw, info = raw2, dict(info2, final_error_deg=err2, refined_k0=k0,
                                   seed_gains_final_error_deg=err)
    memo.clear()
    memo[key] = (raw, info)
    if raw is None:
        return None, None, dict(info)
    return _sample(red, raw, t_grid), raw, dict(info)


def _sample(red: Reduced, raw, t_grid):
    if raw is None:
        return None
    t, X, Y = raw
    m = red.model
    iw = [m.output_index(f"delta_dot_{dv.index}") for dv in red.g_dev]
    return np.stack([np.interp(t_grid, t, X[:, i]) for i in red.z_idx]
                    + [np.interp(t_grid, t, Y[:, i]) for i in iw], axis=0) if len(t) else None


PBH_TOL = 1e-9        # relative: sigma_min [A - lambda I, B] below this (scaled): lambda uncontrollable
ROW_TOL = 1e-8        # relative: directions of the modal end conditions the reachable states do not move


def controllable_modal_rows(red: Reduced, man: Maneuver, s_sc, inu, imu, nu_sc):
    """The modal end conditions r = [nu(T); mu(T) T / nu_sc] = 0 (2 n_modes equations) reduced to
    the directions the controls can move: ``(C, info)``, C (k x 2 n_modes, orthonormal rows) with
    C r = 0 imposed instead, or ``(None, info)`` when every direction is controllable (then r = 0
    is imposed as it is).

    Symmetric appendages (hubble: arrays 1-4 and 5-6 mirror images) have antisymmetric mode
    combinations the hub cannot excite: the linearization of the reduced model at the start
    (A, B: exact AD Jacobians of f in the NLP's scaling) has eigenvalues lambda with
    sigma_min [A - lambda I, B] ~ 1e-14 (Popov-Belevitch-Hautus test; hubble: 4 pairs, at 0.628,
    2.515, 3.938 and 15.754 rad/s; the controllable ones >= 3e-6).  Those combinations start at
    rest and stay there, so r = 0 constrains them twice: the constraint Jacobian of the NLP is
    rank deficient, IPOPT regularizes it and converges linearly (hubble 20 deg / 300 s: dual
    infeasibility -12 % per iteration, 45 iterations).  The uncontrollable left null vectors Y of
    the PBH test span the directions no control moves; r's Jacobian G on their orthogonal
    complement (the reachable directions) has a row space of dimension k; C is its orthonormal
    basis (SVD).  Nothing is dropped unchecked: the replay still checks the residual energy of
    ALL modes (runtime/optimize/replay.py)."""
    import casadi as ca

    f, vbar = red.fn["f"], red.fn["vbar"]
    s = ca.SX.sym("s", red.ns)
    c = ca.SX.sym("c", red.ncontrols)
    D = np.asarray(s_sc, float)
    sh = ca.SX.sym("sh", red.ns)                       # the NLP's scaled state
    fs = f(sh * ca.DM(D), c) / ca.DM(D)
    r = ca.vertcat(sh[inu], vbar(sh * ca.DM(D))[imu] * (man.T / nu_sc))
    fn = ca.Function("lin", [sh, c], [ca.jacobian(fs, sh), ca.jacobian(fs, c), ca.jacobian(r, sh)])
    A, B, G = (np.array(v) for v in fn(np.asarray(man.s0) / D, np.zeros(red.ncontrols)))
    n = A.shape[0]
    AB = np.hstack([A, B])
    scale = np.linalg.norm(AB, 2)
    ys = []
    for lam in np.linalg.eigvals(A):
        M = np.hstack([A - lam * np.eye(n), B])
        U, sv, _ = np.linalg.svd(M)
        for j in np.nonzero(sv < PBH_TOL * scale)[0]:
            ys += [U[:, j].real, U[:, j].imag]
    info = {"equations": int(G.shape[0])}
    if not ys:
        return None, dict(info, imposed=int(G.shape[0]), uncontrollable_directions=0)
    Y = np.stack(ys, axis=1)
    Uy, sy, _ = np.linalg.svd(Y, full_matrices=False)
    Y = Uy[:, sy > 1e-6 * sy[0]]                        # orthonormal basis of the uncontrollable directions
    Q = np.linalg.svd(np.eye(n) - Y @ Y.T)[0][:, :n - Y.shape[1]]   # the reachable directions
    Ug, sg, _ = np.linalg.svd(G @ Q, full_matrices=False)
    k = int(np.sum(sg > ROW_TOL * sg[0]))
    if k == G.shape[0]:
        return None, dict(info, imposed=k, uncontrollable_directions=int(Y.shape[1]))
    return Ug[:, :k].T, dict(info, imposed=k, uncontrollable_directions=int(Y.shape[1]))


def solve(red: Reduced, man: Maneuver, weights: dict, limits: Limits, N: int = 40, d: int = 3,
          omega_f=(0.0, 0.0, 0.0), hessian: str = "exact", max_iter: int = 1000, tol: float = 1e-8,
          seed_params: dict | None = None, T_bounds=(None, None), verbose: bool = False,
          modes_at_rest: bool = False, solver_options: dict | None = None, staged: bool | None = None,
          initial: Solution | None = None) -> Solution:
    """The NLP of the module docstring, solved.  ``initial``: a Solution on the same grid to start
    from instead of the warm start's trajectory (the scales and reference values stay the warm
    start's).  ``staged`` (None: when the modes are to be at rest at T and the warm start had to
    be re-flown, :func:`warm_start`): first the same problem with the modes free at T, then the
    modes-at-rest problem started from its optimum.  hubble 20 deg / 300 s (150 intervals), from
    the re-flown Lyapunov maneuver: modes free 4 iterations (Newton's quadratic convergence);
    modes at rest from the Lyapunov maneuver directly 37 iterations, wandering (constraint
    violation up to 4e2, backtracking line searches); staged: see README, flexmex optimize."""
    import casadi as ca

    m = red.model
    if staged is None:
        staged = False
        if modes_at_rest and initial is None and obj.modal_indices(m):
            probe = warm_start(red, man, seed_params or {}, np.zeros(1))[2]
            staged = "refined_k0" in probe
    if staged and modes_at_rest and initial is None:
        kw = dict(N=N, d=d, omega_f=omega_f, hessian=hessian, max_iter=max_iter, tol=tol, seed_params=seed_params,
                  T_bounds=T_bounds, verbose=verbose, solver_options=solver_options, staged=False)
        s1 = solve(red, man, weights, limits, modes_at_rest=False, **kw)
        s2 = solve(red, man, weights, limits, modes_at_rest=True, initial=s1, **kw)
        s2.warm_start = dict(s2.warm_start, staged={"modes_free_first": {"status": s1.status,
                                                                          "iterations": s1.iterations,
                                                                          "wall_s": s1.wall_s}})
        s2.wall_s += s1.wall_s
        return s2
    weights = obj.regularized(weights)        # residual / time alone: + a small effort term
    s_sc, c_sc = scales(red, man, limits)
    # --- warm start (the seed's Lyapunov maneuver); it also refines the state scales: a state the
    # warm start moves by more than its nominal size is scaled by that motion
    t_grid = np.linspace(0.0, man.T, N + 1)
    tau_ = collocation_coefficients(d)[0]
    tc = np.array([(k + tau_[j]) * man.T / N for k in range(N) for j in range(1, d + 1)])
    S, raw, winfo = warm_start(red, man, seed_params or {}, np.concatenate([t_grid, tc]))
    if S is not None:
        s_sc = np.maximum(s_sc, np.abs(S).max(axis=1))
    opti = ca.Opti()
    grid = Grid(opti, red.ns, red.ncontrols, N, d, s_sc, c_sc, man.free_time, man.T)
    T = grid.T
    pts = transcribe(opti, red, grid)
    full = red.fn["full"]
    # --- initial state (fixed) and final conditions
    opti.subject_to(grid.Xs[:, 0] == ca.DM(man.s0) / grid.s_scale)
    sN = grid.s(N)
    xN = full(sN)
    iq = [m.state_index(f"q_{i}") for i in range(4)]
    qN = ca.vertcat(*[xN[i] for i in iq])
    qfc = quat_conj(man.qf)
    # vector part of q_f^* (x) q(T)
    a0, a1, a2, a3 = (float(v) for v in qfc)
    b0, b1, b2, b3 = qN[0], qN[1], qN[2], qN[3]
    qerr_vec = ca.vertcat(a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
                          a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
                          a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)
    opti.subject_to(qerr_vec == 0)
    vN = red.fn["vbar"](sN)
    iom = [m.velocity_index(f"omega_{a}") for a in "xyz"]
    om_sc = max(2.0 * math.acos(min(1.0, abs(float(np.dot(man.q0, man.qf))))) / man.T,
                float(np.abs(np.asarray(omega_f, float)).max()), 1e-4)   # rest to spin: the target rate's size
    opti.subject_to((ca.vertcat(*[vN[i] for i in iom]) - ca.DM(omega_f)) / om_sc == 0)
    if red.nw:
        opti.subject_to(grid.Xs[red.nz:, N] == 0)
    imu = obj.modal_indices(m)
    modal_info = None
    if modes_at_rest and imu:
        # no residual vibration: nu(T) = 0 and mu(T) = 0 (then E_res(T) = 0 exactly); scaled by the
        # modal coordinates' scale and that over the maneuver time
        inu = [red.z_idx.index(m.state_index(n)) for n in m.states if n.startswith("nu_")]
        nu_sc = float(np.min(s_sc[inu]))
        Cm, modal_info = controllable_modal_rows(red, man, s_sc, inu, imu, nu_sc)
        if Cm is None:
            opti.subject_to(grid.Xs[inu, N] == 0)
            opti.subject_to(ca.vertcat(*[vN[i] for i in imu]) * (man.T / nu_sc) == 0)
        else:
            r_modal = ca.vertcat(grid.Xs[inu, N], ca.vertcat(*[vN[i] for i in imu]) * (man.T / nu_sc))
            opti.subject_to(ca.mtimes(ca.DM(Cm), r_modal) == 0)
    # --- objective
    terms_expr = {}
    # reference values: the warm start's (set below), else 1
    if "strain" in weights:
        terms_expr["strain"] = sum(wq * red.fn["V"](skj) for (_, _, skj, _, wq) in pts)
    if "residual" in weights:
        terms_expr["residual"] = red.fn["E_res"](sN)
    if "effort" in weights and red.ncontrols:
        terms_expr["effort"] = sum(wq * ca.sumsqr(ck / grid.c_scale) for (_, j, _, ck, wq) in pts) / T
    if "time" in weights:
        if not man.free_time:
            raise UsageError("--minimize time: needs a free final time (give --time-max instead of --time)")
        terms_expr["time"] = T
    # --- path constraints
    if limits.gimbal_rate is not None and red.nw:
        wl = limits.gimbal_rate / s_sc[red.nz:]
        for k in range(N + 1):
            opti.subject_to(opti.bounded(-wl, grid.Xs[red.nz:, k], wl))
        for k in range(N):
            opti.subject_to(opti.bounded(-ca.repmat(ca.DM(wl), 1, d), grid.Xc[k][red.nz:, :],
                                         ca.repmat(ca.DM(wl), 1, d)))
    if limits.wheel_torque is not None and red.nc:
        cl = limits.wheel_torque / c_sc[red.nw:]
        opti.subject_to(opti.bounded(-ca.repmat(ca.DM(cl), 1, N), grid.Us[red.nw:, :], ca.repmat(ca.DM(cl), 1, N)))
    # gimbal rate (linear on each interval) and wheel torque (held): bounded everywhere by the
    # above; gimbal torque and wheel speed: at the path points (transcription.py's docstring)
    gg = red.fn["gg"]
    ppts = path_points(grid) if (limits.gimbal_torque is not None and red.nw) or \
        (limits.wheel_speed is not None and m.free_spin) else []
    if limits.gimbal_torque is not None and red.nw:
        gl = limits.gimbal_torque * (1.0 - TORQUE_HEADROOM)
        for (_, _, sp, cp) in ppts:
            opti.subject_to(opti.bounded(-1, gg(sp, cp) / gl, 1))
    if limits.wheel_speed is not None and m.free_spin:
        isw = [m.velocity_index(f"omega_swr_{dv.index}") for dv in m.free_spin]
        for (_, _, skj, _) in ppts:
            vb = red.fn["vbar"](skj)
            opti.subject_to(opti.bounded(-1, ca.vertcat(*[vb[i] for i in isw]) / limits.wheel_speed, 1))
    if limits.sigma_min is not None:
        if not (m.devices and all(dv.kind == "cmg" for dv in m.devices)):
            raise UsageError("--sigma-min: a bound on the CMG singularity measure (eq. 280) needs a CMG cluster")
        idl = [red.z_idx.index(i) for i in red.delta_idx]
        for (_, _, skj, _, _) in pts:
            for e in obj.sigma_minor_exprs(m, [skj[i] for i in idl], limits.sigma_min):
                opti.subject_to(e >= 0)
    if man.free_time:
        lo, hi = T_bounds
        opti.subject_to(opti.bounded(lo if lo else 1e-3 * man.T, grid.Tvar, hi if hi else man.T))
    refs = {}
    if S is not None:
        Sn, Sc = S[:, :N + 1], S[:, N + 1:]
        opti.set_initial(grid.Xs, Sn / s_sc[:, None])
        for k in range(N):
            opti.set_initial(grid.Xc[k], Sc[:, k * d:(k + 1) * d] / s_sc[:, None])
        if red.ncontrols:
            C0 = np.zeros((red.ncontrols, N))
            if red.nw:
                C0[:red.nw] = np.diff(Sn[red.nz:], axis=1) / (man.T / N)
            # wheel torques: started at 0 (the states carry the warm start)
            opti.set_initial(grid.Us, C0 / c_sc[:, None])
    if initial is not None:                    # a previous solution on this grid (staged)
        opti.set_initial(grid.Xs, initial.s_nodes / s_sc[:, None])
        for k in range(N):
            opti.set_initial(grid.Xc[k], initial.s_coll[k] / s_sc[:, None])
        if red.ncontrols:
            opti.set_initial(grid.Us, initial.c / c_sc[:, None])
    if man.free_time:
        opti.set_initial(grid.Tvar, man.T if initial is None else initial.T)
    # reference values of the terms (so that weight 1 means about 1): the warm start's
    refs = {k: 1.0 for k in terms_expr}
    if S is not None and raw is not None:
        t_r, X_r, _ = raw
        xf = X_r[-1]
        if "residual" in terms_expr:
            refs["residual"] = max(obj.residual_energy(m, xf), 1e-12)
        if "strain" in terms_expr:
            V = np.array([m.energy(xx)[1] for xx in X_r[:: max(1, len(X_r) // 400)]])
            refs["strain"] = max(float(V.mean()) * man.T, 1e-12)
    if "time" in terms_expr:
        refs["time"] = man.T
    J = sum(weights[k] * terms_expr[k] / refs[k] for k in terms_expr)
    opti.minimize(J)
    opts = {"ipopt.max_iter": int(max_iter), "ipopt.tol": tol, "ipopt.print_level": 5 if verbose else 0,
            "print_time": bool(verbose), "ipopt.sb": "yes", "ipopt.hessian_approximation": hessian,
            "ipopt.mu_strategy": "adaptive", "ipopt.acceptable_tol": 1e-3, "ipopt.acceptable_iter": 5,
            # MUMPS' pivot tolerance: with its default (1e-6) the factorization of this KKT matrix
            # (Jacobian condition ~1e9: the modes' and momenta's scales) misreports the inertia, and
            # IPOPT then regularizes the Hessian by up to 1e8 every iteration (a dozen refactorizations
            # each, and a stall): smallsat_cmg 30 deg / 60 s / 150 intervals took 46 iterations and
            # 255 s; with 1e-3 it takes 5 iterations and no regularization (README, flexmex optimize)
            "ipopt.mumps_pivtol": 1e-3,
            # MUMPS' fill-reducing ordering: METIS (5) instead of its automatic choice (7), which on
            # these block-banded collocation KKT matrices picked an ordering with ~7x the
            # factorization work (hubble, 150 intervals, 24k variables: 26.6 s -> 3.9 s CPU for the
            # search directions of 2 iterations; README, flexmex optimize)
            "ipopt.mumps_pivot_order": 5}
    opts.update(solver_options or {})
    opti.solver("ipopt", opts)
    t0 = time.perf_counter()
    try:
        sol = opti.solve()
        ok = True
    except RuntimeError:
        sol = opti.debug
        ok = False
    wall = time.perf_counter() - t0
    stats = opti.stats()
    status = str(stats.get("return_status", "unknown"))
    iters = int(stats.get("iter_count", -1))
    if not ok:
        raise SolverFailed(f"IPOPT did not converge: {status} after {iters} iterations ({wall:.1f} s); "
                           f"try more intervals (--intervals), a longer --time, looser limits or --max-iter")
    Tv = float(sol.value(grid.Tvar)) if man.free_time else man.T
    s_nodes = np.asarray(sol.value(grid.Xs)).reshape(red.ns, N + 1) * s_sc[:, None]
    s_coll = np.stack([np.asarray(sol.value(grid.Xc[k])).reshape(red.ns, d) * s_sc[:, None] for k in range(N)])
    c = (np.asarray(sol.value(grid.Us)).reshape(red.ncontrols, N) * c_sc[:, None]) if red.ncontrols else np.zeros((0, N))
    terms = {k: float(sol.value(e)) for k, e in terms_expr.items()}
    if modal_info is not None:
        winfo = dict(winfo, modal_end_constraints=modal_info)
    return Solution(Tv, N, d, grid.tau, np.linspace(0, Tv, N + 1), s_nodes, s_coll, c, status, iters,
                    float(sol.value(J)), terms, wall, winfo)
