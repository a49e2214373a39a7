"""Control laws of K. A. Ford (AFIT 1997), Chapters 5-6, in numpy: the reference for the C
library ``runtime/csrc/laws.c`` and its documentation.

Every function here mirrors one of the C API (same names without the ``fx_`` prefix, same
modes and the same corrections of the print); ``tests/test_laws.py`` checks C = numpy to
1e-12 at random states.  Readable first: shapes are numpy's, device columns are the columns
of 3 x N matrices, quaternions are scalar first, q = [q0, q1, q2, q3] (eq. 363).

Notation (seed Sec. 3.1): a_t0 = a_s0 x a_g; A_s = A_s0 cos d - A_t0 sin d (eq. 29),
A_t = A_t0 cos d + A_s0 sin d (eq. 30); I_s = I_sw + I_sg, I_t = I_tw + I_tg, I_g = I_gg + I_tw;
h_swr = I_sw omega_swr (eq. 84).

Corrections of the printed equations (the C code carries the same):

* eq. 245, gimbal torque.  Printed ``g_g = I_g dd + I_g A_g^T w_dot - ((I_t - I_s) A_s^T w -
  h_swr * (A_t^T w))`` - the star binds only h_swr, leaving a momentum inside a torque.  From
  eq. 87 (h_ga_dot = ((I_t - I_s) A_s^T w - h_swr) * (A_t^T w) + g_g) and h_ga = I_g (A_g^T w +
  delta_dot):  ``g_g = I_g dd + I_g A_g^T w_dot - ((I_t - I_s) A_s^T w - h_swr) * (A_t^T w)``.
  derive/check/equations_ch5.py (finding eq245) confirms against the first-principles model.
* eq. 308, d/dt(dF/ddelta): both printed terms have wrong signs.  F = |A_s 1|^2/2 gives
  dF/ddelta = -(A_s 1)^T A_t (= eq. 305) and the Hessian H = A_t^T A_t - diag(A_s^T A_s 1), so
  d/dt(dF/ddelta) = delta_dot^T H (finding eq306-308 agrees).  Eq. 311 itself is right when
  (dF_dot/ddelta) delta_dot is read as delta_dot^T H delta_dot.
* Readings of lost marks (not corrections): eq. 217 "A_s 0 g_w" = A_s0 g_w; eq. 247
  "delta_des" = delta_dot_des; eq. 316 "-1/2 J (w + w_f)" = -1/2 J_dot (w + w_f).

Choices where the seed is silent (documented in laws.h as well):

* eq. 245 needs omega_dot: neglected (OMDOT_NEGLECT), supplied (OMDOT_GIVEN, e.g. the previous
  step's), or computed from eq. 213 with the commanded delta_ddot (OMDOT_RIGID; exact for a
  rigid spacecraft without external torque, which the tests confirm on the model).
* eq. 282 for unequal rotors: sigma33^2 = 3 S33^2 / (h_swr^T h_swr) (eq. 277), which is the
  printed (3/N)(S33/h_swr)^2 for equal h_swr.  F of eq. 302 likewise: |A_s h_swr|^2 / (2 h_ref^2),
  h_ref^2 = mean(h_swr^2).
* eq. 311 has two readings, both provided: SPC_PROJECT replaces the servo command of eq. 244 by
  the nearest delta_ddot (2-norm) that satisfies eq. 311, so eq. 310 holds exactly (a hard
  constraint: with 3 CMGs it removes the torque direction the Lyapunov law needs, and a Lyapunov
  maneuver stalls on the stationary-platform surface); SPC_ADD adds the minimum-norm solution of
  eq. 311 to the servo command - "Addition of the gimbal acceleration corrections given by
  Equation (311)" (Sec. 6.1.4) - a restoring action on Delta F that the servo can override.
* eq. 325 for a general target: k2 = k2~ (1 - q_f^T q) (the scalar part of the error
  quaternion), = k2~ (1 - q0) for q_f = [1, 0, 0, 0].
* The SPM with CMGs meets the h_c_dot demand through D of eq. 272 (h_c_dot = -A_t diag(h_swr)
  delta_dot + B delta_ddot, eq. 220, with B delta_ddot tolerated).
* Open-loop smoothing (eq. 337 is printed for the Lyapunov law, where it multiplies the command):
  for the open-loop profiles the rate is multiplied by k_sm(tau) k_sm(t_man - tau) and scaled by
  t_man / (t_man - t_r), so the end point (h_final, delta_final, theta_spm) is still reached at
  t_man with zero rate at both ends (t_r <= t_man / 2).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from flexmex.derive import rules as _rules

NMAX = _rules.MAX_DEVICES  # FX_NMAX of laws.h (fx_drv_layout is compared with it when the driver is bound)
TOL_SINGULAR = 1e-12      # FX_TOL_SINGULAR of laws.h

# return codes
OK, ENONFINITE, EARG, ESINGULAR, EKIND, EGEOM, EMODEL = 0, 1, 2, 3, 4, 5, 6
# device kinds
KIND_GMW, KIND_MW, KIND_CMG = 0, 1, 2
KIND_OF = {"gmw": KIND_GMW, "mw": KIND_MW, "cmg": KIND_CMG}
# modes
K1_GIVEN, K1_CRITICAL = 0, 1
K2_OFF, K2_CONST, K2_QUAT = 0, 1, 2
DIST_EXACT, DIST_MINNORM = 0, 1
INV_EXACT, INV_PINV, INV_SR, INV_SDA = 0, 1, 2, 3
ALPHA_CONST, ALPHA_DET, ALPHA_SIGMA = 0, 1, 2
D_FULL, D_APPROX = 0, 1
OMDOT_NEGLECT, OMDOT_GIVEN, OMDOT_RIGID = 0, 1, 2
SPC_OFF, SPC_PROJECT, SPC_ADD = 0, 1, 2
OL_DIRECT_MW, OL_SPM, OL_DIRECT_CMG = 0, 1, 2
SCHED_HOLD, SCHED_LINEAR = 0, 1          # the open-loop input table (laws.h fx_sched)


class LawError(Exception):
    """A law could not be evaluated; .code is the C return code."""

    def __init__(self, code: int, msg: str = ""):
        super().__init__(f"code {code}: {msg}")
        self.code = code


# ============================================================================ data

@dataclass
class Cluster:
    kind: np.ndarray            # (N,) int
    a_s0: np.ndarray            # (N, 3)
    a_g: np.ndarray             # (N, 3)
    I_sw: np.ndarray
    I_tw: np.ndarray
    I_sg: np.ndarray
    I_gg: np.ndarray
    I_tg: np.ndarray
    h_swr: np.ndarray
    omega_swr: np.ndarray
    delta0: np.ndarray

    @property
    def n(self) -> int:
        return len(self.kind)

    @property
    def a_t0(self) -> np.ndarray:
        return np.cross(self.a_s0, self.a_g)

    @property
    def I_s(self):
        return self.I_sw + self.I_sg

    @property
    def I_t(self):
        return self.I_tw + self.I_tg

    @property
    def I_g(self):
        return self.I_gg + self.I_tw

    @classmethod
    def from_devices(cls, devices) -> "Cluster":
        """From objects with the attributes of flexmex.derive.spec.Device (duck-typed)."""
        d = list(devices)
        arr = lambda name: np.array([float(getattr(x, name)) for x in d])  # noqa: E731
        I_sw, w = arr("I_sw"), arr("omega_swr")
        return cls(kind=np.array([KIND_OF[x.kind] for x in d]), a_s0=np.array([x.spin_axis for x in d], float),
                   a_g=np.array([x.gimbal_axis for x in d], float), I_sw=I_sw, I_tw=arr("I_tw"),
                   I_sg=arr("I_sg"), I_gg=arr("I_gg"), I_tg=arr("I_tg"), h_swr=I_sw * w, omega_swr=w,
                   delta0=arr("delta0"))


@dataclass
class LawState:
    t: float = 0.0
    omega: np.ndarray = field(default_factory=lambda: np.zeros(3))
    q: np.ndarray = field(default_factory=lambda: np.array([1.0, 0, 0, 0]))
    h_c: np.ndarray = field(default_factory=lambda: np.zeros(3))
    J: np.ndarray = field(default_factory=lambda: np.eye(3))
    delta: np.ndarray = None
    delta_dot: np.ndarray = None
    h_w: np.ndarray = None
    omega_dot: np.ndarray = field(default_factory=lambda: np.zeros(3))


@dataclass
class LyapParams:
    k0: float = 0.0
    k1_mode: int = K1_GIVEN
    K1: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    q_f: np.ndarray = field(default_factory=lambda: np.array([1.0, 0, 0, 0]))
    omega_f: np.ndarray = field(default_factory=lambda: np.zeros(3))
    omega_f_dot: np.ndarray = field(default_factory=lambda: np.zeros(3))
    k2_mode: int = K2_OFF
    k2: float = 0.0
    h_sq: float = 0.0
    t_r: float = 0.0
    t_start: float = 0.0


@dataclass
class SteerParams:
    inverse: int = INV_SDA
    alpha_mode: int = ALPHA_CONST
    alpha0: float = 0.0
    k_sigma: float = 0.0
    d_mode: int = D_FULL
    K_delta: np.ndarray = field(default_factory=lambda: np.zeros(NMAX))
    omdot_mode: int = OMDOT_NEGLECT
    spc: int = 0
    zeta: float = 1.0
    omega_n: float = 0.0
    h_sq: float = 0.0


@dataclass
class MWParams:
    lyap: LyapParams = field(default_factory=LyapParams)
    dist: int = DIST_EXACT


@dataclass
class CMGParams:
    lyap: LyapParams = field(default_factory=LyapParams)
    steer: SteerParams = field(default_factory=SteerParams)


@dataclass
class OLParams:
    kind: int = OL_DIRECT_MW
    t_start: float = 0.0
    t_man: float = 1.0
    t_r: float = 0.0
    h_0: np.ndarray = field(default_factory=lambda: np.zeros(3))
    h_final: np.ndarray = field(default_factory=lambda: np.zeros(3))
    theta_spm: float = 0.0
    delta_0: np.ndarray = field(default_factory=lambda: np.zeros(NMAX))
    delta_final: np.ndarray = field(default_factory=lambda: np.zeros(NMAX))
    dist: int = DIST_EXACT
    steer: SteerParams = field(default_factory=SteerParams)


@dataclass
class LawOut:
    n: int
    hc_dot: np.ndarray = field(default_factory=lambda: np.zeros(3))
    l_r: np.ndarray = field(default_factory=lambda: np.zeros(3))
    g_w: np.ndarray = None
    g_g: np.ndarray = None
    delta_dot_des: np.ndarray = None
    delta_ddot: np.ndarray = None
    omega_dot: np.ndarray = field(default_factory=lambda: np.zeros(3))
    alpha: float = 0.0
    S: np.ndarray = field(default_factory=lambda: np.zeros(3))
    F: float = 0.0
    dF: float = 0.0
    k_sm: float = 0.0
    k2: float = 0.0

    def __post_init__(self):
        for name in ("g_w", "g_g", "delta_dot_des", "delta_ddot"):
            if getattr(self, name) is None:
                setattr(self, name, np.zeros(self.n))


# ============================================================================ geometry

def cross_matrix(v):
    """v^x (eq. 340)."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def G(q):
    """G(q) of eq. 62: q_dot = 1/2 G(q) omega."""
    q0, q1, q2, q3 = q
    return np.array([[-q1, -q2, -q3], [q0, -q3, q2], [q3, q0, -q1], [-q2, q1, q0]])


def quat_dcm(q):
    """C_bi(q) of eq. 366: (q0^2 - e.e) 1 + 2 e e^T - 2 q0 e^x."""
    q0, e = q[0], np.asarray(q[1:], float)
    return (q0 ** 2 - e @ e) * np.eye(3) + 2 * np.outer(e, e) - 2 * q0 * cross_matrix(e)


def axes(cl: Cluster, delta):
    """A_s, A_t (eqs. 29-30) and A_g, each 3 x N."""
    c, s = np.cos(delta), np.sin(delta)
    A_s0, A_t0 = cl.a_s0.T, cl.a_t0.T
    return A_s0 * c - A_t0 * s, A_t0 * c + A_s0 * s, cl.a_g.T.copy()


def state_complete(cl: Cluster, I_body, st: LawState) -> LawState:
    """J and h_c of the state (eqs. 211/212, 216/217, 219/90), per device kind."""
    A_s, A_t, A_g = axes(cl, st.delta)
    J = np.array(I_body, float).copy()
    h_c = np.zeros(3)
    for j in range(cl.n):
        a_s, a_t, a_g = A_s[:, j], A_t[:, j], A_g[:, j]
        J += cl.I_t[j] * np.outer(a_t, a_t)
        if cl.kind[j] == KIND_MW:
            J += cl.I_sg[j] * np.outer(a_s, a_s) + cl.I_g[j] * np.outer(a_g, a_g)
            h_c += a_s * st.h_w[j]
        elif cl.kind[j] == KIND_CMG:
            J += cl.I_s[j] * np.outer(a_s, a_s) + cl.I_g[j] * np.outer(a_g, a_g)
            h_c += a_s * cl.h_swr[j] + a_g * cl.I_g[j] * st.delta_dot[j]
        else:
            J += cl.I_sg[j] * np.outer(a_s, a_s)
            h_c += a_s * st.h_w[j] + a_g * cl.I_g[j] * (a_g @ st.omega + st.delta_dot[j])
    st.J, st.h_c = J, h_c
    return st


def cluster_Jdot(cl: Cluster, delta, delta_dot):
    """J_dot (eq. 240; GMW: d/dt of eq. 211; MW: 0)."""
    A_s, A_t, _ = axes(cl, delta)
    w = np.where(cl.kind == KIND_CMG, cl.I_t - cl.I_s, np.where(cl.kind == KIND_GMW, cl.I_t - cl.I_sg, 0.0))
    M = np.diag(w * np.asarray(delta_dot))
    return A_s @ M @ A_t.T + A_t @ M @ A_s.T


# ============================================================================ Lyapunov

def smooth(tau, t_r):
    """k_sm of eq. 337."""
    if not t_r > 0:
        return 1.0
    if tau <= 0:
        return 0.0
    if tau >= t_r:
        return 1.0
    s = tau / t_r
    return 3 * s ** 2 - 2 * s ** 3


def lyapunov(cl: Cluster, lp: LyapParams, st: LawState, with_Jdot: bool = True):
    """The Lyapunov command (eqs. 232, 316 with 233, 325, 337); returns (v, k_sm, k2).

    v = k_sm [K1 (w - w_f) + k0 G^T(q_f) q - J w_f_dot - w^x (J w + h_c) - 1/2 J_dot (w + w_f)
              + k2 (h^T h - h_c^T h_c) h_c / (h_c^T h_c)]
    with_Jdot=False drops the J_dot term: the right side of eq. 243 (CMG split of eq. 236).
    """
    J, w = st.J, st.omega
    if lp.k1_mode == K1_GIVEN:
        K1 = np.asarray(lp.K1, float)
    elif lp.k1_mode == K1_CRITICAL:
        K1 = np.diag(np.sqrt(2.0 * np.diag(J) * lp.k0))        # eq. 233
    else:
        raise LawError(EARG, "k1_mode")
    h = J @ w + st.h_c
    v = K1 @ (w - lp.omega_f) + lp.k0 * G(lp.q_f).T @ st.q - J @ lp.omega_f_dot - np.cross(w, h)
    if with_Jdot:
        v = v - 0.5 * cluster_Jdot(cl, st.delta, st.delta_dot) @ (w + lp.omega_f)
    k2 = 0.0
    if lp.k2_mode != K2_OFF:
        if lp.k2_mode == K2_CONST:
            k2 = lp.k2
        elif lp.k2_mode == K2_QUAT:
            # eq. 325 generalised; clamped at 0 (1 - q_f.q < 0 only through |q| drift above 1)
            k2 = max(0.0, lp.k2 * (1.0 - float(np.asarray(lp.q_f) @ st.q)))
        else:
            raise LawError(EARG, "k2_mode")
        hc2 = float(st.h_c @ st.h_c)
        if not hc2 > 0:
            raise LawError(ESINGULAR, "h_c = 0 with stationary-platform weighting")
        hh = lp.h_sq if lp.h_sq > 0 else float(h @ h)
        v = v + k2 * (hh - hc2) * st.h_c / hc2                         # eq. 315
    k_sm = smooth(st.t - lp.t_start, lp.t_r) if lp.t_r > 0 else 1.0
    return k_sm * v, k_sm, k2


def law_lyapunov(cl, lp, st):
    return lyapunov(cl, lp, st, True)[0]


# ============================================================================ MW

def mw_distribute(cl: Cluster, delta, dist: int, hc_dot):
    """g_w from h_c_dot = A_s g_w: exact (eq. 217, N = 3) or minimum norm (eq. 235)."""
    A_s, _, _ = axes(cl, delta)
    if dist == DIST_EXACT:
        if cl.n != 3:
            raise LawError(EARG, "exact distribution needs N = 3")
        return np.linalg.solve(A_s, hc_dot)
    if dist == DIST_MINNORM:
        return A_s.T @ np.linalg.solve(A_s @ A_s.T, hc_dot)
    raise LawError(EARG, "dist")


def law_mw(cl: Cluster, mp: MWParams, st: LawState) -> LawOut:
    out = LawOut(cl.n)
    out.hc_dot, out.k_sm, out.k2 = lyapunov(cl, mp.lyap, st, True)
    out.g_w = mw_distribute(cl, st.delta, mp.dist, out.hc_dot)
    out.l_r = out.hc_dot.copy()
    return out


# ============================================================================ CMG

def cmg_BD(cl: Cluster, delta, w, d_mode=D_FULL):
    """B = A_g I_g (eq. 238) and D (eq. 242, or eq. 272), both 3 x N; w = omega + omega_f."""
    A_s, A_t, A_g = axes(cl, delta)
    B = A_g * cl.I_g
    D = -A_t * cl.h_swr
    if d_mode == D_FULL:
        M = np.column_stack([(np.outer(A_s[:, j], A_t[:, j]) + np.outer(A_t[:, j], A_s[:, j])) @ w
                             for j in range(cl.n)])
        D = D + 0.5 * M * (cl.I_t - cl.I_s)
    return B, D


def singular_values3(D):
    """The three singular values S11 >= S22 >= S33 of the 3 x N matrix D (eq. 252); for N < 3
    the rank is at most N and the 3 - N smallest are 0 (numpy returns only min(3, N))."""
    s = np.linalg.svd(np.asarray(D, float), compute_uv=False)
    return np.concatenate([s, np.zeros(3 - s.size)]) if s.size < 3 else s


def alpha_of(cl: Cluster, mode, alpha0, k_sigma, D, S=None):
    """alpha: constant, eq. 250, or eq. 282 with sigma33^2 = 3 S33^2 / (h_swr^T h_swr)."""
    if mode == ALPHA_CONST:
        return alpha0
    if mode == ALPHA_DET:
        return alpha0 * np.exp(-np.linalg.det(D @ D.T))
    if mode == ALPHA_SIGMA:
        if S is None:
            S = singular_values3(D)
        return alpha0 * np.exp(-k_sigma * 3.0 * S[2] ** 2 / float(cl.h_swr @ cl.h_swr))
    raise LawError(EARG, "alpha_mode")


def singular3(M, tol) -> bool:
    """laws.c's test: |det M| <= tol |M|_F^3 (singular to working precision)."""
    M = np.asarray(M, float)
    return not abs(np.linalg.det(M)) > tol * float(np.linalg.norm(M)) ** 3


def cmg_invert(D, inverse, alpha, l_r):
    """delta_dot_des: exact (247), pseudoinverse (248), SR (249), SDA (262-263)."""
    if inverse == INV_EXACT:
        if D.shape[1] != 3:
            raise LawError(EARG, "exact inverse needs N = 3")
        if singular3(D, TOL_SINGULAR):
            raise LawError(ESINGULAR, "D is singular (exact inverse, eq. 247)")
        return np.linalg.solve(D, l_r)
    if inverse == INV_PINV:
        if singular3(D @ D.T, TOL_SINGULAR ** 2):
            raise LawError(ESINGULAR, "D D^T is singular (pseudoinverse, eq. 248)")
        return D.T @ np.linalg.solve(D @ D.T, l_r)
    if inverse == INV_SR:
        return D.T @ np.linalg.solve(D @ D.T + alpha * np.eye(3), l_r)
    if inverse == INV_SDA:
        U, s, Vt = np.linalg.svd(D)
        V = Vt.T[:, :3]
        if s.size < 3:                   # N < 3: S33 (and S22 for N = 1) are 0, V_t has zero columns
            s = np.concatenate([s, np.zeros(3 - s.size)])
            V = np.hstack([V, np.zeros((V.shape[0], 3 - V.shape[1]))])
        if not s[1] > 0:
            raise LawError(ESINGULAR, "SDA needs S22 > 0")
        S_sda = np.diag([1.0 / s[0], 1.0 / s[1], s[2] / (s[2] ** 2 + alpha)])   # eq. 263
        return V @ S_sda @ U.T @ l_r                                             # eq. 262
    raise LawError(EARG, "inverse")


def spc_F(cl: Cluster, delta, delta_dot=None):
    """F (eq. 302, generalised), dF/ddelta (eq. 305) and H delta_dot (corrected eq. 308)."""
    A_s, A_t, _ = axes(cl, delta)
    w = cl.h_swr
    href2 = float(w @ w) / cl.n
    hs = A_s @ w
    F = 0.5 * float(hs @ hs) / href2
    grad = -(hs @ A_t) * w / href2
    Hdd = None
    if delta_dot is not None:
        H = (np.outer(w, w) * (A_t.T @ A_t) - np.diag(w * (hs @ A_s))) / href2
        Hdd = H @ delta_dot
    return F, grad, Hdd


def cmg_finish(cl: Cluster, sp: SteerParams, st: LawState, out: LawOut) -> LawOut:
    """delta_ddot (eq. 244 [+ 311]), omega_dot, g_g (eq. 245 corrected)."""
    A_s, A_t, A_g = axes(cl, st.delta)
    n = cl.n
    K = np.asarray(sp.K_delta, float)[:n]
    dd = K * (out.delta_dot_des - st.delta_dot)                        # eq. 244
    if sp.spc:
        F, grad, Hdd = spc_F(cl, st.delta, st.delta_dot)
        h = st.J @ st.omega + st.h_c
        hh = sp.h_sq if sp.h_sq > 0 else float(h @ h)
        dF = F - 0.5 * hh / (float(cl.h_swr @ cl.h_swr) / n)          # eq. 309
        r = -(st.delta_dot @ Hdd + 2 * sp.zeta * sp.omega_n * grad @ st.delta_dot) - sp.omega_n ** 2 * dF
        gg = float(grad @ grad)
        if sp.spc not in (SPC_PROJECT, SPC_ADD):
            raise LawError(EARG, "spc")
        if gg > 0:
            if sp.spc == SPC_PROJECT:
                dd = dd + grad * (r - grad @ dd) / gg                  # nearest dd satisfying eq. 311
            else:
                dd = dd + grad * r / gg                                # + min-norm solution of eq. 311
        out.F, out.dF = F, dF
    out.delta_ddot = dd
    if sp.omdot_mode == OMDOT_NEGLECT:
        wd = np.zeros(3)
    elif sp.omdot_mode == OMDOT_GIVEN:
        wd = np.asarray(st.omega_dot, float)
    elif sp.omdot_mode == OMDOT_RIGID:                                 # eq. 213 with eq. 220
        Jd = cluster_Jdot(cl, st.delta, st.delta_dot)
        hcd = -A_t @ (cl.h_swr * st.delta_dot) + A_g @ (cl.I_g * dd)
        wd = np.linalg.solve(st.J, -np.cross(st.omega, st.J @ st.omega + st.h_c) - Jd @ st.omega - hcd)
    else:
        raise LawError(EARG, "omdot_mode")
    out.omega_dot = wd
    w = st.omega
    out.g_g = (cl.I_g * dd + cl.I_g * (A_g.T @ wd)
               - ((cl.I_t - cl.I_s) * (A_s.T @ w) - cl.h_swr) * (A_t.T @ w))   # eq. 245 corrected
    return out


def cmg_steer(cl: Cluster, sp: SteerParams, st: LawState, omega_f, l_r, d_mode=None) -> LawOut:
    out = LawOut(cl.n)
    w = st.omega + (np.zeros(3) if omega_f is None else np.asarray(omega_f, float))
    _, D = cmg_BD(cl, st.delta, w, sp.d_mode if d_mode is None else d_mode)
    out.S = singular_values3(D)
    out.alpha = alpha_of(cl, sp.alpha_mode, sp.alpha0, sp.k_sigma, D, out.S)
    out.l_r = np.asarray(l_r, float).copy()
    out.delta_dot_des = cmg_invert(D, sp.inverse, out.alpha, out.l_r)
    return cmg_finish(cl, sp, st, out)


def law_cmg(cl: Cluster, cp: CMGParams, st: LawState) -> LawOut:
    l_r, k_sm, k2 = lyapunov(cl, cp.lyap, st, False)                   # eq. 243 (+315, x k_sm)
    out = cmg_steer(cl, cp.steer, st, cp.lyap.omega_f, l_r)
    out.k_sm, out.k2 = k_sm, k2
    return out


# ============================================================================ open loop

def h_final(q0, qf, h0):
    """eq. 331: h_final = C(q_f) C(q_0)^T h_0."""
    return quat_dcm(qf) @ quat_dcm(q0).T @ np.asarray(h0, float)


def theta_spm(h0, hf):
    """eq. 333."""
    c = float(h0 @ hf) / (np.linalg.norm(h0) * np.linalg.norm(hf))
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


def ol_profile(tau, t_man, t_r):
    """Rate factor of the open-loop maneuvers (see module docstring)."""
    if not t_man > 0 or tau < 0 or tau >= t_man:
        return 0.0
    if not t_r > 0:
        return 1.0
    return smooth(tau, t_r) * smooth(t_man - tau, t_r) * t_man / (t_man - t_r)


def law_openloop(cl: Cluster, op: OLParams, st: LawState) -> LawOut:
    out = LawOut(cl.n)
    if not op.t_man > 0 or (op.t_r > 0 and op.t_r > 0.5 * op.t_man):
        raise LawError(EARG, "t_man / t_r")
    r = ol_profile(st.t - op.t_start, op.t_man, op.t_r)
    out.k_sm = r
    n = cl.n
    if op.kind == OL_DIRECT_MW:                                        # eq. 332
        out.hc_dot = r * (np.asarray(op.h_final) - op.h_0) / op.t_man
        out.l_r = out.hc_dot.copy()
        out.g_w = mw_distribute(cl, st.delta, op.dist, out.hc_dot)
        return out
    if op.kind == OL_SPM:                                              # eqs. 334-335
        e = np.cross(st.h_c, op.h_final)
        ne = np.linalg.norm(e)
        if ne > 0 and r != 0:
            hcd = np.cross(e / ne, st.h_c) * r * op.theta_spm / op.t_man
        else:
            if r != 0 and op.theta_spm != 0 and st.h_c @ op.h_final < 0:
                raise LawError(ESINGULAR, "h_c antiparallel to h_final")
            hcd = np.zeros(3)
        if np.all(cl.kind == KIND_MW):
            out.hc_dot, out.l_r = hcd, hcd.copy()
            out.g_w = mw_distribute(cl, st.delta, op.dist, hcd)
            return out
        if np.all(cl.kind == KIND_CMG):
            out = cmg_steer(cl, op.steer, st, None, hcd, D_APPROX)
            out.hc_dot, out.k_sm = hcd, r
            return out
        raise LawError(EKIND, "mixed cluster")
    if op.kind == OL_DIRECT_CMG:                                       # eq. 338
        out.delta_dot_des = r * (np.asarray(op.delta_final)[:n] - np.asarray(op.delta_0)[:n]) / op.t_man
        _, D = cmg_BD(cl, st.delta, st.omega, D_APPROX)
        out.S = singular_values3(D)
        out = cmg_finish(cl, op.steer, st, out)
        _, _, A_g = axes(cl, st.delta)
        out.hc_dot = D @ st.delta_dot + A_g @ (cl.I_g * out.delta_ddot)
        out.k_sm = r
        return out
    raise LawError(EARG, "kind")


# ============================================================================ a rigid plant (tests, examples)

def rigid_rhs(cl: Cluster, I_body, x, u):
    """Rigid spacecraft with momentum wheels (seed eqs. 77-82), c = 0, no external torque.

    x = [h (3), p (3), h_swa (N), q (4)] (the state order of docs/INTERFACES.md),
    u = [g_e (3), f_e (3), g_w (N)].  omega = J_mw^{-1} (h - A_s h_swa) (eqs. 81, 216).
    """
    n = cl.n
    h, p, hw, q = x[:3], x[3:6], x[6:6 + n], x[6 + n:10 + n]
    st = state_complete(cl, I_body, LawState(delta=cl.delta0.copy(), delta_dot=np.zeros(n), h_w=hw))
    w = np.linalg.solve(st.J, h - st.h_c)
    xd = np.zeros_like(x)
    xd[:3] = -np.cross(w, h) + u[:3]
    xd[3:6] = -np.cross(w, p) + u[3:6]
    xd[6:6 + n] = u[6:6 + n]
    xd[6 + n:10 + n] = 0.5 * G(q) @ w
    return xd
