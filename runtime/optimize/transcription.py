"""Direct collocation of the reduced model (runtime/optimize/problem.py) with CasADi Opti.

Why collocation and not multiple shooting: the states include the appendages' modes (periods
down to a few seconds on the reference spacecraft) and the hub/gimbal coupling; multiple
shooting puts an integrator (many nested rhs evaluations, dense sensitivities) inside every
constraint and, on smallsat_cmg, hit IPOPT's iteration limit (issue 11).  Collocation keeps
every rhs evaluation a separate, sparse constraint block, so IPOPT sees a large but very
sparse NLP whose Jacobian (and, with ``hessian='exact'``, Hessian) comes by AD from the
generated CasADi rhs; the Lyapunov warm start enters every variable, not just the controls.

Scheme: N equal intervals of length h = T/N; the control c (gimbal accelerations a, wheel
torques g_w) is constant on each interval; the state is a polynomial of degree d (Legendre
points, default d = 3, order 2d = 6 at the interval ends) through the interval's start and d
collocation points.  Integrals (strain energy, effort) use the collocation quadrature.  Path
constraints: see below.  The replay (runtime/optimize/replay.py) evaluates the same
polynomials between the points, which is what the discretization implies.

Path constraints must hold on the trajectory AS INTERPOLATED (what the replay applies), not
only at the collocation points; per limit (solve.py):

* wheel torque g_w: a control, constant on each interval -- bounding the N values bounds it
  everywhere (exact);
* gimbal rate w: its rows of the dynamics are w' = a, constant on the interval, so the
  collocation equations make w's degree-d polynomial's derivative (degree d-1) equal that
  constant at d points, i.e. constant: w is linear on each interval and its extremes are at the
  interval ends -- bounding w at the N+1 nodes bounds it everywhere (convex hull; the
  collocation points are bounded as well, redundantly);
* gimbal torque g_g(s, c) and wheel speed omega_swr(s) (seed eq. 209's velocities): nonlinear
  functions of the interpolated state, whose extremes fall anywhere in an interval.  Bounded
  at the collocation points only, the torque-limited optimum rode the limit there and exceeded
  it in between (pyramid4, 20 deg about x in 60 s, 12 intervals, 0.008 N m: by up to 0.06 %,
  at 619 of the replay's 6000 step midpoints, so the servo replay's motor clip bound).  Now
  they are bounded at :func:`path_points`, ``PATH_SAMPLES`` (5) equally spaced points of each
  interval, its two ends included (with the interval's held control: at a node where the
  control jumps both one-sided torques are bounded).  Between samples h/(M-1) apart a smooth
  function exceeds the larger one by at most (h/(M-1))^2/8 max|g''|: not zero, so solve.py
  bounds the torque's samples at (1 - ``TORQUE_HEADROOM``) (1e-3) of the motor's limit, room
  for that excess and for the servo's correction on top (runtime/optimize/replay.py).  The
  same case: peak feed-forward torque on the replay's grid 7.9968e-3 N m (samples at 7.992e-3,
  so 4.8e-6 between them), servo correction 1.9e-5, the clip does not bind.  (More samples
  shrink the excess as 1/(M-1)^2 but cost, on a shared machine at load ~7: that case solved in
  29 s (72 iterations) with 5, 61 s with 9, 414 s with 16 and the collocation points while
  another solve ran; 12 s at the collocation points alone.)  The wheel speed, which no motor clips,
  is bounded at the same samples without headroom.
* sigma33 (eq. 280) of the gimbal angles: still at the collocation points only (a singularity
  measure, not a motor limit the replay enforces).
"""
from __future__ import annotations

import numpy as np


def collocation_coefficients(d: int):
    """tau (d+1 points, tau_0 = 0), C (continuity/derivative), D (end), B (quadrature): the
    coefficients of the Lagrange polynomials on the Legendre points (the CasADi example)."""
    import casadi as ca

    tau = np.append(0.0, ca.collocation_points(d, "legendre"))
    C = np.zeros((d + 1, d + 1))
    D = np.zeros(d + 1)
    B = np.zeros(d + 1)
    for j in range(d + 1):
        p = np.poly1d([1.0])
        for r in range(d + 1):
            if r != j:
                p *= np.poly1d([1.0, -tau[r]]) / (tau[j] - tau[r])
        D[j] = p(1.0)
        dp = np.polyder(p)
        for r in range(d + 1):
            C[j, r] = dp(tau[r])
        B[j] = np.polyint(p)(1.0)
    return tau, C, D, B


def lagrange_basis(tau: np.ndarray, t: np.ndarray) -> np.ndarray:
    """L[i, j] = l_j(t_i), the Lagrange basis of the points tau at t (t in [0, 1])."""
    n = len(tau)
    L = np.ones((len(t), n))
    for j in range(n):
        for r in range(n):
            if r != j:
                L[:, j] *= (t - tau[r]) / (tau[j] - tau[r])
    return L


class Grid:
    """The NLP's variables in Opti (scaled), and how to read them back."""

    def __init__(self, opti, ns: int, nc: int, N: int, d: int, s_scale, c_scale, free_time: bool, T0: float):
        import casadi as ca

        self.N, self.d, self.ns, self.nc = N, d, ns, nc
        self.tau, self.C, self.D, self.B = collocation_coefficients(d)
        self.s_scale = ca.DM(s_scale)
        self.c_scale = ca.DM(c_scale)
        self.Xs = opti.variable(ns, N + 1)             # interval starts (scaled)
        self.Xc = [opti.variable(ns, d) for _ in range(N)]  # collocation points (scaled)
        self.Us = opti.variable(nc, N) if nc else None
        self.free_time = free_time
        self.Tvar = opti.variable() if free_time else None
        self.T0 = T0

    @property
    def T(self):
        return self.Tvar if self.free_time else self.T0

    def s(self, k, j=0):
        """The physical state at interval k, point j (0 = start)."""
        v = self.Xs[:, k] if j == 0 else self.Xc[k][:, j - 1]
        return v * self.s_scale

    def c(self, k):
        import casadi as ca

        return self.Us[:, k] * self.c_scale if self.nc else ca.DM.zeros(0)


def transcribe(opti, red, grid: Grid):
    """The collocation equations of the reduced dynamics f(s, c); returns the list of
    (k, j, s_kj, c_k, weight h*B_j) at the collocation points (for the integrals; the path
    constraints on functions of the state use :func:`path_points`)."""
    f = red.fn["f"]
    N, d = grid.N, grid.d
    h = grid.T / N
    pts = []
    for k in range(N):
        ck = grid.c(k)
        s_end = grid.D[0] * grid.Xs[:, k]
        for j in range(1, d + 1):
            xp = grid.C[0, j] * grid.Xs[:, k]
            for r in range(1, d + 1):
                xp = xp + grid.C[r, j] * grid.Xc[k][:, r - 1]
            skj = grid.s(k, j)
            fj = f(skj, ck)
            opti.subject_to(h * fj / grid.s_scale == xp)     # scaled collocation equation
            s_end = s_end + grid.D[j] * grid.Xc[k][:, j - 1]
            pts.append((k, j, skj, ck, h * grid.B[j]))
        opti.subject_to(grid.Xs[:, k + 1] == s_end)
    return pts


PATH_SAMPLES = 5        # equally spaced samples per interval for the path constraints (ends included)


def path_points(grid: Grid, M: int = PATH_SAMPLES):
    """The points where the path constraints on functions of the state are imposed (module
    docstring): per interval k, the M equally spaced local times tau in [0, 1] (ends included)
    and the collocation points, each as (k, tau, s(tau), c_k) with s the interval's collocation
    polynomial (the Lagrange interpolant of its start and collocation points, exactly what
    :func:`evaluate` and the replay use) and c_k its held control."""
    import casadi as ca

    taus = np.linspace(0.0, 1.0, int(M))
    L = lagrange_basis(grid.tau, taus)               # (len(taus), d+1)
    out = []
    for k in range(grid.N):
        P = ca.horzcat(grid.Xs[:, k], grid.Xc[k])    # scaled, ns x (d+1)
        ck = grid.c(k)
        for i, ti in enumerate(taus):
            if ti == 0.0:
                sk = grid.s(k)
            elif ti in grid.tau:
                sk = grid.s(k, int(np.nonzero(grid.tau == ti)[0][0]))
            else:
                sk = ca.mtimes(P, ca.DM(L[i])) * grid.s_scale
            out.append((k, float(ti), sk, ck))
    return out


def evaluate(sol_s_nodes: np.ndarray, sol_s_coll: np.ndarray, tau: np.ndarray, T: float, N: int,
             t: np.ndarray) -> np.ndarray:
    """The collocation polynomials at times t (the solver's predicted trajectory):
    ``sol_s_nodes`` (ns, N+1), ``sol_s_coll`` (N, ns, d)."""
    h = T / N
    k = np.clip(np.floor(t / h).astype(int), 0, N - 1)
    loc = t / h - k
    out = np.empty((len(t), sol_s_nodes.shape[0]))
    for kk in np.unique(k):
        sel = k == kk
        L = lagrange_basis(tau, loc[sel])
        P = np.concatenate([sol_s_nodes[:, kk:kk + 1], sol_s_coll[kk]], axis=1)   # ns x (d+1)
        out[sel] = L @ P.T
    return out
