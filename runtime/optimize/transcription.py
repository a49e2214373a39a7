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
constraints (rates, torques, the singularity measure) hold at the collocation points.  The
replay (runtime/optimize/replay.py) evaluates the same polynomials between the points, which
is what the discretization implies.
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
    (k, j, s_kj, c_k, weight h*B_j) at the collocation points (for integrals and path
    constraints)."""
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
