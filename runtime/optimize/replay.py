"""Verified, not believed: the optimum's controls drive the FULL model in the C runtime.

The solver's controls are the gimbal accelerations a (held on each interval) and the wheel
torques g_w (held); the full model's inputs are the motor torques g_g and g_w.  The
discretization implies the state between the collocation points (the collocation
polynomials, runtime/optimize/transcription.py), so the gimbal torques the full model needs
are evaluated on that trajectory, exactly (problem.py: g_g = d/dt h_ga - rhs_h_ga, AD), at the
midpoint of every replay step dt and handed to the compiled driver as a table held over each
step (runtime/inputs.py; the midpoint rule, O(dt^2); dt divides the intervals, so the jumps of
the held controls at their ends fall between steps; g_w alone, as solved, on held rows per
interval when the cluster has no gimbals).  The driver integrates the full
model (gimbal dynamics included) by RK4 at the fixed step dt, law 'none'.

The servo replay (``--replay servo``, the default for gimballed clusters; seed eq. 244)
---------------------------------------------------------------------------------------
Real CMGs are driven through a gimbal-rate loop, and the open-loop replay of g_g(t) can diverge
on CMG clusters (the full model linearized along a gimbal-torque-limited pyramid4 optimum has
eigenvalues to +0.63 1/s).  :func:`replay_servo` integrates the full model by RK4 at the same
fixed step dt in the C runtime (runtime/csrc/driver.c, the internal servo family: servo_add;
:func:`_replay_servo_py` is the Python reference loop a test compares it with) with, at
EVERY RK4 stage (t, x), the motor torques

    g_g = g_ff + g_servo,   g_servo = S(x) K_delta (delta_dot_opt(t) - delta_dot(x)),

g_ff the open replay's feed-forward torque (held over the step, midpoint, as above),
delta_dot_opt(t) the optimum's gimbal rates (the collocation polynomials at the stage time)
and K_delta (default 10 1/s, runtime/sim.py's eq. 244 gain).  The acceleration command
delta_ddot_cmd = delta_ddot_ff + K_delta (delta_dot_opt - delta_dot) of eq. 244 is turned into
torque EXACTLY as the full model needs at the current state: g_g only adds to d h_ga/dt
(manifest ``adds_to_state``) and vbar = Phi^-1 (pbar - p0) with Phi and p0 independent of the
momenta, so a torque increment dg changes the gimbal accelerations by (Phi^-1)_GG dg; its
inverse is the Schur complement S = Phi_GG - Phi_GF Phi_FF^-1 Phi_FG (the gimbal inertia the
motor sees, hub and rotor coupling included), formed by a numerical solve on Phi's F block
(Phi is never inverted).  Eq. 245's "I_g delta_ddot" is the same term with the coupling
neglected; eq. 245's gyroscopic terms are not added, they are in g_ff already (problem.py's
u_full).  So the servo adds exactly K_delta (delta_dot_opt - delta_dot) to the gimbal
accelerations the feed-forward produces: with the replay on the optimum the correction is 0,
off it the gimbal-rate error decays as exp(-K_delta t).  Wheel torques g_w: as solved (held).
With a gimbal-torque limit (``--gimbal-torque-max``; the spacecraft files give none) the motor
torque g_ff + g_servo is clipped at it at every stage, as a saturating motor would be; whether
the clip bound (stages, steps, first time, peak demand) is recorded in ``replay``
(``torque_clipped``, ...) and, when it bound, said by the command (a warning, or part of the
exit-5 message): the NLP keeps the feed-forward under the limit on the interpolated trajectory
with a headroom (transcription.py), so on an optimum the servo tracks the clip does not bind;
it does on a trajectory that asks for more (a lower limit than the one solved for, or a
servo correcting a large deviation).
``summary.json`` ``replay`` records ``mode``, ``K_delta_1_s`` and
``servo_correction`` = peak |g_servo| / peak |g_ff| (over all stages and gimbals): how much
feedback the verification needed.  The checks below are the same for both replays.

Checks (all must hold, else the command exits 5 with the numbers; every number is in
summary.json ``replay``):

* final attitude error <= ``ATT_TOL_DEG`` (0.01 deg);
* final rates: the body rates omega(T) against the target (rest, or the given spin) and the
  gimbal rates delta_dot(T) against 0 (the solver constrains both, solve.py), each component
  within ``rate_tolerance_rad_s`` = radians(ATT_TOL_DEG) / T: a rate that would carry the
  attitude (or a gimbal) no further than the attitude tolerance in one more maneuver time --
  the final attitude alone says nothing about whether the spacecraft stays there;
* peak tip deflection within ``REL_TOL`` (1 %) of the solver's prediction (the collocation
  polynomials on the same fine grid), a quantity of the maneuver's size;
* residual vibration energy E_res(T) (strain + modal kinetic, so it also bounds the modal
  rates mu(T) in the mass-matrix norm):
  - where the prediction is non-negligible (above the bound below: free modes), within
    ``REL_TOL`` (1 %) of it (``residual_energy_check: "relative"``);
  - where it is negligible -- with the modes constrained to rest at T (the default) the
    prediction is ~0 by construction (1e-31 J) and the replay's ~1e-14 J is RK4 error, so a
    relative match is meaningless and the old floor passed vacuously -- the REPLAY's energy
    must be <= ``REST_ENERGY_REL`` (1e-3) x a reference: the residual energy of the seed's
    best law flown for the same slew and time (the comparison; 100x stricter than the issue's
    "10x lower" goal), or, with ``--no-compare``, the replay's own peak strain energy during
    the maneuver (``residual_energy_check: "absolute"``, the reference named in
    ``residual_energy_reference``).  A replay that leaves vibration fails it.
"""
from __future__ import annotations

import math

import numpy as np

from .. import sim as simmod
from ..inputs import InputSchedule
from . import objectives as obj

ATT_TOL_DEG = 0.01
REL_TOL = 0.01
REST_ENERGY_REL = 1e-3
DT_TARGET = 0.01


def replay_step(T: float, N: int, dt_target: float = DT_TARGET) -> tuple[float, int]:
    """A fixed step dividing every interval h = T/N, no larger than dt_target."""
    h = T / N
    k = max(1, math.ceil(h / dt_target - 1e-9))
    return h / k, k


def predicted(red, sol, t: np.ndarray) -> dict:
    """The solver's predicted trajectory at times t: full states, tip deflections, energies."""
    m = red.model
    S = sol.state_at(t)
    full = red.fn["full"]
    X = np.array(full(S.T)).T if len(t) else np.zeros((0, m.nx))
    X = np.asarray(full.map(len(t))(S.T)).T
    itip = [m.output_index(f"w_tip_{k}") for k in range(1, m.n_appendages + 1)]
    tip = np.array([m.outputs(x)[itip] for x in X]) if itip else np.zeros((len(t), 0))
    E_res_f = float(red.fn["E_res"](S[-1]))
    return {"t": t, "s": S, "x": X, "tip": tip, "E_res_final": E_res_f}


def torque_table(red, sol, t: np.ndarray) -> np.ndarray:
    """The full model's inputs u(t) along the solver's trajectory (rows: t)."""
    S = sol.state_at(t)
    C = sol.control_at(np.minimum(t, sol.T * (1 - 1e-12)))
    U = np.asarray(red.fn["u_full"].map(len(t))(S.T, C.T)).T
    return U


def replay(red, sol, man, dt_target: float = DT_TARGET) -> tuple[simmod.SimResult, dict]:
    m = red.model
    dt, k = replay_step(sol.T, sol.N, dt_target)
    n = sol.N * k
    if red.nw:
        # the torques at the step midpoints, held over each step: the held gimbal accelerations jump
        # at the interval ends (on the step grid), and g_g with them; a linear table smeared each jump
        # over a step (a replay error of O(dt): 2.8e-6 rad/s in the final gimbal rates of pyramid4,
        # 20 deg about x in 60 s), the midpoint rule keeps it O(dt^2)
        tk = np.arange(n) * dt
        U = torque_table(red, sol, tk + 0.5 * dt)
        sched = InputSchedule(tk, U, "hold", "optimize (collocation trajectory, step midpoints)", tuple(m.inputs))
    else:                                  # wheel torques only: held per interval, exactly as solved
        tk = sol.t_nodes[:-1]
        Uk = np.asarray(red.fn["u_full"].map(sol.N)(sol.s_nodes[:, :-1], sol.c)).T
        sched = InputSchedule(tk, Uk, "hold", "optimize (held wheel torques)", tuple(m.inputs))
    r = simmod.simulate(m, "none", {}, man.x0, float(n * dt), dt=dt, t_out=dt, inputs=sched,
                        max_steps=max(simmod.DEFAULT_MAX_STEPS, n + 1))
    pred = predicted(red, sol, r.t)
    return r, pred


K_DELTA = 10.0            # 1/s, the default gimbal-rate servo gain (runtime/sim.py, seed eq. 244)


class _Bound:
    """The compiled model's rhs, power, velocities and phi on buffers bound once (ctypes
    pointers made once: per call they cost more than the C itself on these small models)."""

    def __init__(self, model):
        import ctypes

        dp = ctypes.POINTER(ctypes.c_double)
        self.m = model
        self.x = np.zeros(model.nx)
        self.u = np.zeros(model.nu)
        self.p = np.ascontiguousarray(model.params, float).copy()
        self.xdot = np.zeros(model.nx)
        self.pw = np.zeros(1)
        self.vb = np.zeros(model.nv)
        self.P = np.zeros(model.nv * model.nv)
        self.work = np.zeros_like(model._work)
        ptr = {k: getattr(self, k).ctypes.data_as(dp) for k in ("x", "u", "p", "xdot", "pw", "vb", "P", "work")}
        self._calls = {
            "rhs": (model._rhs, (ptr["x"], ptr["u"], ptr["p"], ptr["xdot"], ptr["work"])),
            "power": (model._power, (ptr["x"], ptr["u"], ptr["p"], ptr["pw"], ptr["work"])),
            "velocities": (model._vel, (ptr["x"], ptr["p"], ptr["vb"], ptr["work"])),
            "phi": (model._phi, (ptr["x"], ptr["p"], ptr["P"], ptr["work"]))}

    def __call__(self, name: str) -> None:
        fn, args = self._calls[name]
        rc = fn(*args)
        if rc != 0:                  # a replay that diverged: the verdict "not verified", not a traceback
            raise simmod.SimulationError(f"{self.m.name}_{name} returned {rc} in the servo replay")


def _servo_tables(red, sol, dt_target):
    """(dt, n, step times, feed-forward torques held over each step (midpoints), every RK4 stage
    time, the optimum's gimbal rates there (2n+1 rows))."""
    dt, k = replay_step(sol.T, sol.N, dt_target)
    n = sol.N * k
    tk = np.arange(n) * dt
    U = torque_table(red, sol, tk + 0.5 * dt)
    th = np.arange(2 * n + 1) * (0.5 * dt)
    W_opt = sol.state_at(np.minimum(th, sol.T))[:, red.nz:]
    return dt, n, tk, U, th, W_opt


def replay_servo(red, sol, man, dt_target: float = DT_TARGET,
                 K_delta: float = K_DELTA, torque_max: float | None = None) -> tuple[simmod.SimResult, dict]:
    """The optimum replayed in the full model through the gimbal-rate servo of seed eq. 244, IN
    THE C RUNTIME: runtime/csrc/driver.c's internal servo family (servo_add) at every RK4 stage,
    the feed-forward torque table of the open replay (held over each step) plus
    S(x) K_delta (delta_dot_opt(t) - delta_dot(x)), S the Schur complement of Phi's F block
    (a Cholesky factorisation in a fixed buffer), delta_dot_opt a second table of the optimum's
    gimbal rates at every stage time (2n+1 rows, linear), the clip at ``torque_max`` counted in
    the driver.  Same returns and ``stats['servo']`` as :func:`_replay_servo_py` (the Python
    reference, kept for tests/test_servo_c.py, which compares the two).  ``rs.u``: the torques
    applied at the step starts (servo and clip included)."""
    m = red.model
    if not red.nw:
        raise ValueError("replay_servo: the cluster has no gimballed devices")
    dt, n, tk, U, th, W_opt = _servo_tables(red, sol, dt_target)
    gg = np.asarray(red.gg_inputs, int)
    vn = m.velocity_names
    G = [vn.index(f"delta_dot_{d.index}") for d in red.g_dev]
    if G != list(range(G[0], G[0] + len(G))) or list(gg) != list(range(gg[0], gg[0] + len(gg))):
        raise ValueError(f"{m.name}: the driver's servo expects contiguous gimbal rates and torques in device order")
    sched = InputSchedule(tk, U, "hold", "optimize (collocation trajectory, step midpoints)", tuple(m.inputs))
    K = float(K_delta)
    lim = None if torque_max is None else float(torque_max)
    r = simmod.simulate(m, "none", {}, man.x0, float(n * dt), dt=dt, t_out=dt, inputs=sched,
                        max_steps=max(simmod.DEFAULT_MAX_STEPS, n + 1), progress_every=n,
                        _servo=(th, W_opt, K, lim))
    sc = r.stats.pop("servo_c")
    peak_ff = float(np.abs(U[:, gg]).max())
    peak_servo = sc["peak_servo_torque_Nm"]
    r.stats["servo"] = {"mode": "servo", "K_delta_1_s": K, "peak_servo_torque_Nm": peak_servo,
                        "peak_feedforward_torque_Nm": peak_ff,
                        "servo_correction": peak_servo / peak_ff if peak_ff > 0 else float("inf")}
    r.stats["steps"], r.stats["dt"] = n, dt
    if lim is not None:
        r.stats["servo"].update(gimbal_torque_limit_Nm=lim, torque_clipped=bool(sc["clipped_stages"]),
                                clipped_stages=sc["clipped_stages"], clipped_steps=sc["clipped_steps"],
                                first_clip_t_s=sc["first_clip_t_s"],
                                peak_demanded_torque_Nm=sc["peak_demanded_torque_Nm"],
                                peak_clip_excess_Nm=max(0.0, sc["peak_demanded_torque_Nm"] - lim))
    return r, predicted(red, sol, r.t)


def _replay_servo_py(red, sol, man, dt_target: float = DT_TARGET,
                     K_delta: float = K_DELTA, torque_max: float | None = None) -> tuple[simmod.SimResult, dict]:
    """The Python reference of :func:`replay_servo` (a test compares the two, tests/test_servo_c.py):
    the optimum replayed in the full model through the gimbal-rate servo of seed eq. 244
    (module docstring): RK4 at the step of :func:`replay_step`, the feed-forward torques of the
    open replay plus S(x) K_delta (delta_dot_opt(t) - delta_dot) at every stage.  Returns the
    SimResult (its ``u``: the torques applied at the step starts; ``stats['servo']``: the
    correction's size) and the prediction on its grid.

    ``torque_max`` (N m, the problem's gimbal-torque limit, ``--gimbal-torque-max``): the motor
    torque applied at every stage, g_ff + g_servo, is clipped to [-torque_max, torque_max] per
    gimbal, as a real motor saturates.  Whether the clip bound is recorded, never silent:
    ``stats['servo']`` ``gimbal_torque_limit_Nm``, ``torque_clipped`` (bool), ``clipped_stages``
    (RK4 stage evaluations with a gimbal clipped), ``clipped_steps``, ``first_clip_t_s``,
    ``peak_demanded_torque_Nm`` (before the clip) and ``peak_clip_excess_Nm`` (demand - limit)."""
    m = red.model
    if not red.nw:
        raise ValueError("replay_servo: the cluster has no gimballed devices")
    dt, n, tk, U, th, W_opt = _servo_tables(red, sol, dt_target)   # feed-forward held; rates at every stage
    gg = np.asarray(red.gg_inputs, int)
    vn = m.velocity_names
    G = [vn.index(f"delta_dot_{d.index}") for d in red.g_dev]
    F = [j for j in range(m.nv) if j not in G]
    iGG, iGF, iFG, iFF = (np.ravel_multi_index(np.ix_(a, b), (m.nv, m.nv)) for a, b in
                          ((G, G), (G, F), (F, G), (F, F)))
    K = float(K_delta)
    peak_servo = 0.0
    lim = None if torque_max is None else float(torque_max)
    clip = {"stages": 0, "steps": set(), "first_t": None, "peak_demand": 0.0}
    b = _Bound(m)

    def u_at(x, u_ff, w_opt):
        """g_ff + S(x) K (w_opt - delta_dot(x)) into b.u (b.x = x on return)."""
        nonlocal peak_servo
        if not np.all(np.isfinite(x)):
            raise simmod.SimulationError(f"{m.name}: the servo replay diverged (non-finite state) "
                                         f"at t = {i * dt:g} s")
        b.x[:] = x
        b("velocities")
        b("phi")
        P = b.P
        Sx = P[iGG] - P[iGF] @ np.linalg.solve(P[iFF], P[iFG])      # Schur complement, eq. 209's blocks
        g = Sx @ (K * (w_opt - b.vb[G]))
        peak_servo = max(peak_servo, float(np.abs(g).max()))
        b.u[:] = u_ff
        b.u[gg] += g
        if lim is not None:
            dem = b.u[gg]
            peak = float(np.abs(dem).max())
            clip["peak_demand"] = max(clip["peak_demand"], peak)
            if peak > lim:                      # the motor saturates: applied torque clipped, counted
                clip["stages"] += 1
                clip["steps"].add(i)
                if clip["first_t"] is None:
                    clip["first_t"] = i * dt
                b.u[gg] = np.clip(dem, -lim, lim)

    def f():
        b("rhs")
        b("power")
        return b.xdot.copy(), float(b.pw[0])

    X = np.empty((n + 1, m.nx))
    Uo = np.empty((n + 1, m.nu))
    Wk = np.zeros(n + 1)
    x = np.array(man.x0, float)
    X[0] = x
    i = 0
    for i in range(n):
        u_ff = U[i]
        u_at(x, u_ff, W_opt[2 * i])
        Uo[i] = b.u
        k1, p1 = f()
        x2 = x + 0.5 * dt * k1
        u_at(x2, u_ff, W_opt[2 * i + 1])
        k2, p2 = f()
        x3 = x + 0.5 * dt * k2
        u_at(x3, u_ff, W_opt[2 * i + 1])
        k3, p3 = f()
        x4 = x + dt * k3
        u_at(x4, u_ff, W_opt[2 * i + 2])
        k4, p4 = f()
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        Wk[i + 1] = Wk[i] + dt / 6.0 * (p1 + 2 * p2 + 2 * p3 + p4)
        X[i + 1] = x
    i = n
    u_at(x, U[-1], W_opt[-1])
    Uo[n] = b.u
    t = np.arange(n + 1) * dt
    Y = np.array([m.outputs(xx) for xx in X])
    TV = np.array([m.energy(xx) for xx in X])
    peak_ff = float(np.abs(U[:, gg]).max())
    stats = {"servo": {"mode": "servo", "K_delta_1_s": K, "peak_servo_torque_Nm": peak_servo,
                       "peak_feedforward_torque_Nm": peak_ff,
                       "servo_correction": peak_servo / peak_ff if peak_ff > 0 else float("inf")},
             "steps": n, "dt": dt}
    if lim is not None:
        stats["servo"].update(gimbal_torque_limit_Nm=lim, torque_clipped=bool(clip["stages"]),
                              clipped_stages=int(clip["stages"]), clipped_steps=len(clip["steps"]),
                              first_clip_t_s=clip["first_t"], peak_demanded_torque_Nm=clip["peak_demand"],
                              peak_clip_excess_Nm=max(0.0, clip["peak_demand"] - lim))
    # the driver's law internals (zero for law 'none'), delta_dot_des_j: the servo's command
    n_dev = len(m.devices)
    aux_names = simmod._aux_names(n_dev)
    aux = np.zeros((n + 1, len(aux_names)))
    for j, d in enumerate(red.g_dev):
        aux[:, aux_names.index(f"delta_dot_des_{d.index}")] = W_opt[::2, j]
    r = simmod.SimResult(m.name, "none", {}, t, X, Uo, Y, Wk, TV, aux,
                         {"states": list(m.states), "inputs": list(m.inputs), "outputs": list(m.output_names),
                          "velocities": list(m.velocity_names), "aux": aux_names}, stats)
    return r, predicted(red, sol, r.t)


def qerr_deg(q, qf) -> float:
    """The rotation angle of q_f^* (x) q, by atan2 (accurate near 0, unlike acos)."""
    from .problem import quat_conj, quat_mul

    q = np.asarray(q, float) / np.linalg.norm(q)
    e = quat_mul(quat_conj(np.asarray(qf, float)), q)
    return float(2.0 * math.degrees(math.atan2(float(np.linalg.norm(e[1:])), abs(float(e[0])))))


def rate_tolerance(T: float) -> float:
    """rad/s: the rate that drifts ATT_TOL_DEG in one more maneuver time T."""
    return math.radians(ATT_TOL_DEG) / T


def check(red, r: simmod.SimResult, pred: dict, man, energy_ref: tuple[float, str] | None = None,
          omega_f=(0.0, 0.0, 0.0)) -> dict:
    """The verdict of the replay (module docstring).  ``energy_ref``: (J, what) the reference of
    the absolute residual-energy bound, default the replay's peak strain energy."""
    m = red.model
    iq = [m.state_index(f"q_{i}") for i in range(4)]
    err = qerr_deg(r.x[-1, iq], man.qf)
    itip = [m.output_index(f"w_tip_{k}") for k in range(1, m.n_appendages + 1)]
    T = float(r.t[-1])
    out = {"final_attitude_error_deg": err, "attitude_tolerance_deg": ATT_TOL_DEG,
           "attitude_ok": bool(err <= ATT_TOL_DEG), "dt_s": float(r.t[1] - r.t[0]), "steps": int(len(r.t) - 1)}
    # final rates: body rates against the target, gimbal rates against rest
    vb = m.velocities(r.x[-1])
    vn = m.velocity_names
    om = np.array([vb[vn.index(f"omega_{a}")] for a in "xyz"])
    om_err = float(np.abs(om - np.asarray(omega_f, float)).max())
    wg = np.array([vb[vn.index(f"delta_dot_{d.index}")] for d in m.gimballed])
    wg_err = float(np.abs(wg).max()) if wg.size else 0.0
    rtol = rate_tolerance(T)
    out.update(final_body_rates_rad_s=om.tolist(), target_body_rates_rad_s=[float(v) for v in omega_f],
               final_body_rate_error_rad_s=om_err, final_gimbal_rates_rad_s=wg.tolist(),
               final_gimbal_rate_error_rad_s=wg_err, rate_tolerance_rad_s=rtol,
               rate_tolerance_rule="radians(attitude_tolerance_deg) / T: drifts at most the attitude "
                                   "tolerance in one more maneuver time",
               rates_ok=bool(om_err <= rtol and wg_err <= rtol))
    ok = out["attitude_ok"] and out["rates_ok"]
    if itip:
        imu = obj.modal_indices(m)
        out["final_modal_rates"] = [float(vb[k]) for k in imu]
        peak_r = float(np.abs(r.y[:, itip]).max())
        peak_p = float(np.abs(pred["tip"]).max())
        E_r = obj.residual_energy(m, r.x[-1])
        E_p = pred["E_res_final"]
        if energy_ref is None or not energy_ref[0] > 0:
            energy_ref = (float(np.max(r.TV[:, 1])), "peak strain energy of the replay")
        bound = REST_ENERGY_REL * energy_ref[0]
        p_dev = abs(peak_r - peak_p) / max(peak_p, 1e-300)
        out.update(peak_tip_deflection_replay_m=peak_r, peak_tip_deflection_predicted_m=peak_p,
                   peak_tip_deflection_rel_dev=p_dev, rel_tolerance=REL_TOL, deflection_ok=bool(p_dev <= REL_TOL),
                   residual_energy_replay_J=E_r, residual_energy_predicted_J=E_p,
                   residual_energy_reference_J=energy_ref[0], residual_energy_reference=energy_ref[1],
                   residual_energy_bound_J=bound)
        if E_p > bound:
            e_dev = abs(E_r - E_p) / E_p
            out.update(residual_energy_check="relative", residual_energy_rel_dev=e_dev,
                       energy_ok=bool(e_dev <= REL_TOL))
        else:
            out.update(residual_energy_check="absolute", residual_energy_rel_dev=None,
                       energy_ok=bool(E_r <= bound))
        ok = ok and out["deflection_ok"] and out["energy_ok"]
    out["verified"] = bool(ok)
    return out
