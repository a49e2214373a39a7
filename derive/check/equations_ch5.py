"""Check: the printed equations of Chapters 5-6 and the appendices (seed eqs. 210-412).

Every printed form (``flexmex.derive.seed.ch5``, ``ch6``, ``appendix``) is compared with an
independent computation:

* the first-principles model :mod:`flexmex.derive.model` (its ``rhs`` and ``velocities``), for the
  equations that describe the dynamics (210-220, 224-245, 283-298, 312-319).  Time
  derivatives along the model's trajectories are complex-step derivatives of the model's own
  quantities along ``rhs`` (:func:`complex_step`: exact to rounding, no subtraction), never
  the printed derivative;
* ``scipy.spatial.transform.Rotation`` (its rates by a 4th-order stencil: scipy has no
  derivatives), for the rotation and quaternion formulas (225-228, 331, 340-371); exact
  particle kinematics for eqs. 372-383; sympy and mpmath at 50 digits for eqs. 326-328;
* numpy linear algebra (SVD, lstsq, pinv), numerical gradients and ODE integration, for
  the steering, stationary-platform and envelope formulas.

Nothing here reads the printed forms into the reference side.  Three rigid spacecraft are
derived once per process (cached): a generic 4-GMW cluster, a 3-wheel principal-axis MW
cluster and the 4-CMG pyramid of Table 1 (with non-zero I_sg, I_gg set through the runtime
parameters so that every inertia term is exercised).

``checks(ctx)``: ``ctx.samples`` (default 8) sets the number of random states per check,
``ctx.seed`` (default 1997) the seed; every check draws from its own generator seeded from
(seed, check name), so results do not depend on the order of the checks.
"""
from __future__ import annotations

import math
import traceback
import zlib
from typing import Callable

import numpy as np

from .finding import Finding, rel_residual, verdict
from ..seed import appendix as SA
from ..seed import ch5 as S5
from ..seed import ch6 as S6

TOL_ALG = 1e-9          # algebraic identities (relative)
TOL_RATE = 1e-9         # rates along the model (complex-step derivatives, exact to rounding; relative)


# ============================================================================ configuration

class _Cfg:
    def __init__(self, ctx):
        self.samples = int(getattr(ctx, "samples", 8) or 8) if ctx is not None else 8
        self.seed = int(getattr(ctx, "seed", 1997)) if ctx is not None else 1997

    def rng(self, tag: str) -> np.random.Generator:
        return np.random.default_rng([self.seed, zlib.crc32(tag.encode())])


def _printed(key: str) -> str:
    for mod in (S5, S6, SA):
        if key in mod.PRINTED:
            return mod.PRINTED[key]
    return ""


def _F(fid, what, res, tol, detail, printed_keys=(), corrected="", evidence=None, kind="equation",
       status=None, margin_note="") -> Finding:
    if status is None:
        status = verdict(res, tol)
    printed = "; ".join(_printed(k) for k in printed_keys if _printed(k))
    return Finding(fid, kind, what, status, None if res is None else float(res), detail, corrected, printed,
                   evidence or {}, tolerance=tol, margin_note=margin_note)


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _skew(v):
    """Cross-product matrix, built from numpy's cross product (independent of eq. 340)."""
    return np.column_stack([np.cross(v, e) for e in np.eye(3)])


def _rodrigues(axis, angle):
    """Active right-handed rotation by ``angle`` about unit ``axis`` (Rodrigues' formula; its
    agreement with scipy's Rotation is part of the eq355-356 check)."""
    a = np.asarray(axis, float)
    c, s = math.cos(angle), math.sin(angle)
    return c * np.eye(3) + s * _skew(a) + (1 - c) * np.outer(a, a)


def _cross_cols(a, b):
    """Column-wise cross products of two 3 x N arrays (explicit components; numpy.cross is slow here)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _rotate_cols(a_s0, a_g, d):
    """Columns a_s0[:, j] rotated right-handedly by d[j] about a_g[:, j] (vectorised Rodrigues)."""
    c, s = np.cos(d), np.sin(d)
    return a_s0 * c + _cross_cols(a_g, a_s0) * s + a_g * (np.sum(a_g * a_s0, 0) * (1 - c))


def _rand_unit_q(rng):
    q = rng.normal(size=4)
    q = q / np.linalg.norm(q)
    return q if q[0] > 0 else -q


# ============================================================================ the model plants

def _gmw_data():
    rng = np.random.default_rng(5)
    devs = []
    for j in range(4):
        g = _unit(rng.normal(size=3))
        s = _unit(np.cross(g, rng.normal(size=3)))
        devs.append(dict(name=f"w{j + 1}", kind="gmw", spin_axis=[float(a) for a in s],
                         gimbal_axis=[float(a) for a in g], I_sw=0.05 + 0.01 * j, I_tw=0.03 + 0.002 * j,
                         I_sg=0.004, I_gg=0.006, I_tg=0.012, omega_swr=50.0 + 5 * j, delta0_deg=10.0 * j))
    return dict(name="check_gmw4", hub=dict(mass=100.0, inertia=[[86.2, 1.2, -0.8], [1.2, 85.07, 0.5],
                                                                  [-0.8, 0.5, 113.565]],
                                             first_moment=[0.0, 0.0, 0.0]), devices=devs)


def _mw_data():
    axes = [([1.0, 0, 0], [0, 1.0, 0]), ([0, 1.0, 0], [0, 0, 1.0]), ([0, 0, 1.0], [1.0, 0, 0])]
    devs = [dict(name=f"m{j + 1}", kind="mw", spin_axis=s, gimbal_axis=g, I_sw=0.05, I_tw=0.03, I_sg=0.004,
                 I_gg=0.006, I_tg=0.01, h_swr=7.2) for j, (s, g) in enumerate(axes)]
    return dict(name="check_mw3", hub=dict(mass=100.0, inertia=[[86.215, 0, 0], [0, 85.070, 0], [0, 0, 113.565]],
                                            first_moment=[0.0, 0.0, 0.0]), devices=devs)


def _pyramid_geometry(beta_deg=54.74):
    """The standard (Kurokawa / Oh-Vadali) pyramid: face normals +x,+y,-x,-y, gimbal axes tilted
    beta from body z, spin axes z x e_j (as configs/pyramid4.toml)."""
    b = math.radians(beta_deg)
    es = [np.array(e, float) for e in ([1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0])]
    z = np.array([0.0, 0.0, 1.0])
    return [(np.cross(z, e), math.sin(b) * e + math.cos(b) * z) for e in es]


def _cmg_data():
    devs = [dict(name=f"c{j + 1}", kind="cmg", spin_axis=[float(a) for a in s], gimbal_axis=[float(a) for a in g],
                 I_sw=0.05, I_tw=0.03, I_sg=0.0, I_gg=0.0, I_tg=0.01, h_swr=1.8)
            for j, (s, g) in enumerate(_pyramid_geometry())]
    return dict(name="check_cmg4", hub=dict(mass=100.0, inertia=[[86.215, 0, 0], [0, 85.070, 0], [0, 0, 113.565]],
                                             first_moment=[0.0, 0.0, 0.0]), devices=devs)


from .calculus import CS_H, complex_step  # noqa: E402,F401  (shared with equations_ch34)


class _Plant:
    """A rigid spacecraft of flexmex.derive.model with the quantities the checks need."""

    def __init__(self, kind: str):
        from ..model import derive
        from ..spec import spacecraft_from_dict

        data = {"gmw": _gmw_data, "mw": _mw_data, "cmg": _cmg_data}[kind]()
        self.kind = kind
        self.sc = spacecraft_from_dict(data, f"<check:{kind}>")
        self.model = derive(self.sc)
        self.nm = self.model.numeric()
        nm = self.nm
        p = nm.default_params()
        self.N = N = len(self.sc.devices)
        if kind == "cmg":            # exercise I_sg and I_gg (Table 1 has them zero)
            for j in range(1, N + 1):
                p[nm.index(f"I_sg_{j}")] = 0.004
                p[nm.index(f"I_gg_{j}")] = 0.006
        self.p = p
        P = lambda n: p[nm.index(n)]  # noqa: E731
        ax = "xyz"
        self.I_hub = np.array([[P(f"I_{ax[min(i, k)]}{ax[max(i, k)]}") for k in range(3)] for i in range(3)])
        self.a_s0 = np.array([[P(f"a_s0_{j}_{a}") for a in ax] for j in range(1, N + 1)]).T
        self.a_g = np.array([[P(f"a_g_{j}_{a}") for a in ax] for j in range(1, N + 1)]).T
        g = lambda n: np.array([P(f"{n}_{j}") for j in range(1, N + 1)])  # noqa: E731
        self.I_sw, self.I_tw, self.I_sg, self.I_gg, self.I_tg = g("I_sw"), g("I_tw"), g("I_sg"), g("I_gg"), g("I_tg")
        # total inertias of wheel + gimbal frame about the device axes (seed Sec. 3.1)
        self.I_s = self.I_sw + self.I_sg
        self.I_t = self.I_tw + self.I_tg
        self.I_g = self.I_gg + self.I_tw
        self.omega_swr_par = g("omega_swr") if kind == "cmg" else None
        self.delta_lock = g("delta_lock") if kind == "mw" else None
        self.h_swr = self.I_sw * self.omega_swr_par if kind == "cmg" else None
        st = [v.name for v in self.model.states]
        self.ih = [st.index(f"h_{a}") for a in ax]
        self.ip = [st.index(f"p_{a}") for a in ax]
        self.ihga = [st.index(f"h_ga_{j}") for j in range(1, N + 1)] if kind != "mw" else []
        self.ihswa = [st.index(f"h_swa_{j}") for j in range(1, N + 1)] if kind != "cmg" else []
        self.idelta = [st.index(f"delta_{j}") for j in range(1, N + 1)] if kind != "mw" else []
        self.iq = [st.index(f"q_{k}") for k in range(4)]
        ins = [v.name for v in self.model.inputs]
        self.igg = [ins.index(f"g_g_{j}") for j in range(1, N + 1)] if kind != "mw" else []
        self.igw = [ins.index(f"g_w_{j}") for j in range(1, N + 1)] if kind != "cmg" else []
        vs = [v.name for v in self.model.velocities]
        self.idd = [vs.index(f"delta_dot_{j}") for j in range(1, N + 1)] if kind != "mw" else []
        self.iws = [vs.index(f"omega_swr_{j}") for j in range(1, N + 1)] if kind != "cmg" else []

    # --- states and inputs ---------------------------------------------------------------
    def state(self, rng, w=0.05, dd=0.3, q=None, omega=None, delta=None, delta_dot=None, wsr=None):
        N = self.N
        if q is None:
            q = _rand_unit_q(rng)
        if omega is None:
            omega = rng.normal(size=3) * w
        kw = dict(p=self.p, q=q, omega=omega)
        if self.kind != "mw":
            kw["delta"] = rng.uniform(-math.pi, math.pi, N) if delta is None else delta
            kw["delta_dot"] = rng.normal(size=N) * dd if delta_dot is None else delta_dot
        if self.kind != "cmg":
            kw["omega_swr"] = (rng.uniform(20, 150, N) * rng.choice([-1, 1], N)) if wsr is None else wsr
        return self.nm.state_from(**kw)

    def u(self, g_g=None, g_w=None):
        u = np.zeros(self.nm.nu)
        if g_g is not None:
            u[self.igg] = g_g
        if g_w is not None:
            u[self.igw] = g_w
        return u

    def rand_u(self, rng, scale=0.2):
        return self.u(g_g=rng.normal(size=self.N) * scale * 0.2 if self.igg else None,
                      g_w=rng.normal(size=self.N) * scale if self.igw else None)

    def control_cols(self):
        return self.igw if self.kind != "cmg" else self.igg

    # --- derived quantities (physics, not the print) ----------------------------------------
    def vel(self, x):
        return self.nm.velocities(x, self.p)

    def omega(self, x):
        return self.vel(x)[:3]

    def delta_dot(self, x):
        return self.vel(x)[self.idd] if self.idd else np.zeros(self.N)

    def delta(self, x):
        return np.asarray(x)[self.idelta] if self.idelta else self.delta_lock

    def axes(self, x):
        """A_s, A_t, A_g: a_s = right-handed rotation of a_s0 by delta about a_g, a_t = a_s x a_g."""
        A_s = _rotate_cols(self.a_s0, self.a_g, self.delta(x))
        A_t = _cross_cols(A_s, self.a_g)
        return A_s, A_t, self.a_g.copy()

    def axes0(self):
        A_t0 = np.column_stack([np.cross(self.a_s0[:, j], self.a_g[:, j]) for j in range(self.N)])
        return self.a_s0.copy(), A_t0

    def h(self, x):
        return np.asarray(x)[self.ih]

    def h_swa(self, x):
        if self.kind != "cmg":
            return np.asarray(x)[self.ihswa]
        A_s = self.axes(x)[0]
        return self.I_sw * (A_s.T @ self.omega(x) + self.omega_swr_par)    # absolute spin momentum

    def h_ga(self, x):
        return np.asarray(x)[self.ihga] if self.ihga else None

    def q(self, x):
        return np.asarray(x)[self.iq]

    def f(self, x, u=None):
        return self.nm.rhs(x, self.u() if u is None else u, self.p)

    def ddt(self, fun: Callable, x, u=None):
        """d/dt fun(x(t)) along rhs, exact to rounding: the complex step (seed-independent).

        fun(x + i h f(x)) = fun(x) + i h (dfun/dx) f(x) + O(h^2) with no subtraction, so with
        h = 1e-100 the imaginary part / h is the derivative to the last bit (the check's time
        derivatives used central differences before, whose noise moved with the machine)."""
        return complex_step(fun, x, self.f(x, u))

    # --- the printed J and h_c of this device kind (eqs. 211-212, 216-217, 218-220) ----------
    def J_print(self, x):
        A_s, A_t, A_g = self.axes(x)
        if self.kind == "gmw":
            return S5.eq_211(self.I_hub, A_t, self.I_t, A_s, self.I_sg)
        if self.kind == "mw":
            return S5.eq_216(self.I_hub, A_t, self.I_t, A_s, self.I_sg, A_g, self.I_g)
        return S5.eq_219(self.I_hub, A_t, self.I_t, A_s, self.I_s, A_g, self.I_g)

    def hc_print(self, x):
        A_s, A_t, A_g = self.axes(x)
        if self.kind == "gmw":
            return S5.eq_212(A_s, self.h_swa(x), A_g, self.h_ga(x))
        if self.kind == "mw":
            return A_s @ self.h_swa(x)
        return A_s @ self.h_swr + A_g @ (self.I_g * self.delta_dot(x))     # eq. 218 + h_gr of eq. 220

    def J_dot(self, x, u=None):
        """d/dt of the printed J along rhs (the constant hub inertia is removed before differencing)."""
        return self.ddt(lambda y: self.J_print(y) - self.I_hub, x, u)

    def realize(self, x, hc_dot_target, u0=None):
        """Inputs u (spin torques for GMW/MW, gimbal torques for CMG) that make the actual
        d/dt of the printed h_c equal the target; the map u -> d h_c/dt is affine and is
        measured by finite differences along rhs."""
        u0 = self.u() if u0 is None else u0
        b = self.ddt(self.hc_print, x, u0)
        cols = self.control_cols()
        M = np.zeros((3, len(cols)))
        for k, c in enumerate(cols):
            uk = u0.copy()
            uk[c] += 1.0
            M[:, k] = self.ddt(self.hc_print, x, uk) - b
        sol = np.linalg.lstsq(M, hc_dot_target - b, rcond=None)[0]
        u = u0.copy()
        u[cols] += sol
        return u


_PLANTS: dict[str, _Plant] = {}


def plant(kind: str) -> _Plant:
    if kind not in _PLANTS:
        _PLANTS[kind] = _Plant(kind)
    return _PLANTS[kind]


# ============================================================================ 5.1 cluster momentum

def _c_210_220(cfg):
    out = []
    # eq. 210-212 (GMW), 216 (MW), 218-219 (CMG): h of the model = J omega + h_c of the print
    for kind, fid, keys in (("gmw", "eq210-212", ("eq210", "eq211", "eq212")), ("mw", "eq216", ("eq216",)),
                            ("cmg", "eq218-219", ("eq218", "eq219"))):
        P, rng = plant(kind), cfg.rng(fid)
        res = 0.0
        for _ in range(cfg.samples):
            x = P.state(rng)
            res = max(res, rel_residual(S5.eq_210(P.J_print(x), P.omega(x), P.hc_print(x)), P.h(x)))
        out.append(_F(fid, f"h = J omega + h_c with the printed J, h_c ({kind.upper()}) vs the model's h", res, TOL_ALG,
                      f"{cfg.samples} random states of the rigid {kind.upper()} plant; h is the model state "
                      f"(dT/domega); tol {TOL_ALG:g}", keys))
    # eq. 215 (GMW identity with h_gr = I_g delta_dot)
    P, rng = plant("gmw"), cfg.rng("eq215")
    res = 0.0
    for _ in range(cfg.samples):
        x = P.state(rng)
        A_s, A_t, A_g = P.axes(x)
        res = max(res, rel_residual(S5.eq_215(A_g, P.I_g * P.delta_dot(x), P.I_g, P.omega(x)), A_g @ P.h_ga(x)))
    out.append(_F("eq215", "A_g h_ga = A_g h_gr + A_g I_g A_g^T omega (GMW model)", res, TOL_ALG,
                  f"{cfg.samples} states; h_ga model state, h_gr = I_g delta_dot (eq. 21)", ("eq215",)))
    # eq. 213: omega_dot along the model vs the printed formula, all three kinds
    res = 0.0
    rng = cfg.rng("eq213")
    for kind in ("gmw", "mw", "cmg"):
        P = plant(kind)
        for _ in range(cfg.samples):
            x, u = P.state(rng), P.rand_u(rng)
            wdot = P.ddt(P.omega, x, u)
            Jd = P.J_dot(x, u)
            hcd = P.ddt(P.hc_print, x, u)
            res = max(res, rel_residual(S5.eq_213(P.J_print(x), Jd, P.omega(x), P.hc_print(x), hcd), wdot))
    out.append(_F("eq213", "omega_dot = J^-1(-omega x (J omega + h_c) - J_dot omega - h_c_dot) vs the model", res,
                  TOL_RATE, f"{3 * cfg.samples} states x random torques (GMW, MW, CMG); omega_dot, J_dot, h_c_dot "
                          f"by the complex step along rhs (exact to rounding); tol {TOL_RATE:g}", ("eq213",)))
    # eq. 214 (GMW)
    P, rng = plant("gmw"), cfg.rng("eq214")
    res = 0.0
    for _ in range(cfg.samples):
        x, u = P.state(rng), P.rand_u(rng)
        A_s, A_t, A_g = P.axes(x)
        fx = P.f(x, u)
        lhs = P.ddt(P.hc_print, x, u)
        res = max(res, rel_residual(S5.eq_214(A_t, A_s, A_g, P.delta_dot(x), P.h_swa(x), fx[P.ihswa], fx[P.ihga]),
                                    lhs))
    out.append(_F("eq214", "h_c_dot = -A_t diag(delta_dot) h_swa + A_s h_swa_dot + A_g h_ga_dot (GMW)", res, TOL_RATE,
                  f"{cfg.samples} states x random g_w, g_g; left side = d/dt of eq. 212 along rhs; h_swa_dot, "
                  f"h_ga_dot from rhs; tol {TOL_RATE:g}", ("eq214",)))
    # eq. 217 (MW)
    P, rng = plant("mw"), cfg.rng("eq217")
    res = 0.0
    for _ in range(cfg.samples):
        x, u = P.state(rng), P.rand_u(rng)
        res = max(res, rel_residual(S5.eq_217(P.a_s0, u[P.igw]), P.ddt(P.hc_print, x, u)))
    out.append(_F("eq217", "h_c_dot = A_s0 g_w (MW)", res, TOL_RATE,
                  f"{cfg.samples} states x random g_w; reading 'A_s 0 g_w' = A_s0 g_w; tol {TOL_RATE:g}", ("eq217",)))
    # eq. 220 (CMG) both lines
    P, rng = plant("cmg"), cfg.rng("eq220")
    res = 0.0
    for _ in range(cfg.samples):
        x, u = P.state(rng), P.rand_u(rng)
        A_s, A_t, A_g = P.axes(x)
        dd = P.delta_dot(x)
        ddd = P.ddt(P.delta_dot, x, u)
        lhs = P.ddt(P.hc_print, x, u)
        r1 = rel_residual(S5.eq_220(A_t, P.h_swr, dd, A_g, P.I_g, ddd), lhs)
        r2 = rel_residual(S5.eq_220_line1(A_t, dd, P.h_swr, A_g, P.I_g * ddd), lhs)
        res = max(res, r1, r2)
    out.append(_F("eq220", "h_c_dot = -A_t diag(h_swr) delta_dot + A_g I_g delta_ddot (CMG)", res, TOL_RATE,
                  f"{cfg.samples} states x random g_g; delta_ddot and h_c_dot by differences along rhs; "
                  f"both printed lines; tol {TOL_RATE:g}", ("eq220",)))
    return out


# ============================================================================ 5.2 Lyapunov law

def _qf_path(q_f0, qf_dot):
    def qf(t):
        v = q_f0 + t * qf_dot
        return v / np.linalg.norm(v)
    return qf


def _V(P, x, t, k0, qf, wf):
    e1 = P.q(x) - qf(t)
    e2 = P.omega(x) - wf(t)
    return k0 * (e1 @ e1) + 0.5 * (e2 @ P.J_print(x) @ e2)


def _Vdot_fd(P, x, u, k0, qf, wf):
    """d/dt of eq. 221 along rhs (x and t advance together), by the complex step."""
    fx = P.f(x, u)
    xa = np.append(np.asarray(x, float), 0.0)
    return float(complex_step(lambda y: _V(P, y[:-1], y[-1], k0, qf, wf), xa, np.append(fx, 1.0)))


def _c_221_235(cfg):
    out = []
    # eq. 224 and 229: V_dot formulas vs the difference quotient of eq. 221 along the model
    rng = cfg.rng("eq224")
    r224 = r229 = 0.0
    for kind in ("gmw", "cmg"):
        P = plant(kind)
        for _ in range(cfg.samples):
            x, u = P.state(rng), P.rand_u(rng)
            k0 = rng.uniform(0.1, 2.0)
            q_f0 = _rand_unit_q(rng)
            w_f0, wf_dot = rng.normal(size=3) * 0.03, rng.normal(size=3) * 0.01
            wf = lambda t, a=w_f0, b=wf_dot: a + t * b  # noqa: E731
            # 224 holds for any path q_f(t); 229 needs q_f_dot = 1/2 G(q_f) omega_f (eq. 226)
            arb = rng.normal(size=4) * 0.1
            arb -= (arb @ q_f0) * q_f0
            for which in ("224", "229"):
                qfd = arb if which == "224" else S5.eq_225_226(q_f0, w_f0)
                qf = _qf_path(q_f0, qfd)
                vd = _Vdot_fd(P, x, u, k0, qf, wf)
                q, w = P.q(x), P.omega(x)
                J, Jd = P.J_print(x), P.J_dot(x, u)
                wdot = P.ddt(P.omega, x, u)
                if which == "224":
                    qdot = P.f(x, u)[P.iq]
                    pr = S5.eq_224(k0, q, q_f0, qdot, qfd, w, w_f0, J, Jd, wdot, wf_dot)
                    r224 = max(r224, abs(pr - vd) / max(abs(vd), 1e-12))
                else:
                    pr = S5.eq_229(k0, q, q_f0, w, w_f0, J, Jd, wdot, wf_dot)
                    r229 = max(r229, abs(pr - vd) / max(abs(vd), 1e-12))
    det = (f"{2 * cfg.samples} states (GMW, CMG) x random torques, omega_f(t) = omega_f0 + t omega_f_dot; "
           f"V_dot by central differences of eq. 221 along rhs; tol {TOL_RATE:g}")
    out.append(_F("eq224", "V_dot of the Lyapunov function (eq. 221) vs the printed eq. 224", r224, TOL_RATE,
                  det + "; arbitrary unit-norm path q_f(t)", ("eq221", "eq224")))
    out.append(_F("eq229", "V_dot in the form of eq. 229 (via eqs. 225-228) vs the difference quotient", r229, TOL_RATE,
                  det + "; q_f(t) moving by eq. 226", ("eq229",)))
    # eq. 227, 228
    rng = cfg.rng("eq227")
    r7 = r8 = 0.0
    for _ in range(50 * cfg.samples):
        q, qf = _rand_unit_q(rng), _rand_unit_q(rng)
        r7 = max(r7, float(np.max(np.abs(S5.eq_227(q)))))
        a, b = S5.eq_228(q, qf)
        r8 = max(r8, rel_residual(a, b))
    out.append(_F("eq227", "G^T(q) q = 0 for unit q", r7, TOL_ALG, f"{50 * cfg.samples} random unit quaternions",
                  ("eq227",)))
    out.append(_F("eq228", "G^T(q_f) q = -G^T(q) q_f", r8, TOL_ALG, f"{50 * cfg.samples} random pairs", ("eq228",)))
    # eq. 230-232 (+234): the law applied through the model's torques gives V_dot = -e2^T K1 e2
    rng = cfg.rng("eq232")
    r232 = r234 = r232b = 0.0
    ev = {}
    for kind in ("gmw", "mw", "cmg"):
        P = plant(kind)
        for i in range(cfg.samples):
            x = P.state(rng)
            k0 = rng.uniform(0.1, 2.0)
            A = rng.normal(size=(3, 3))
            K1 = A @ A.T + np.eye(3) * rng.uniform(0.5, 5)
            q_f0 = _rand_unit_q(rng)
            rest = (i % 2 == 0)
            w_f0 = np.zeros(3) if rest else rng.normal(size=3) * 0.03
            wf_dot = np.zeros(3) if rest else rng.normal(size=3) * 0.01
            wf = lambda t, a=w_f0, b=wf_dot: a + t * b  # noqa: E731
            qf = _qf_path(q_f0, S5.eq_225_226(q_f0, w_f0))
            q, w = P.q(x), P.omega(x)
            J, hc = P.J_print(x), P.hc_print(x)
            Jd = P.J_dot(x)               # J depends on delta only: input-independent
            target = S5.eq_232(K1, w, w_f0, k0, q_f0, q, J, wf_dot, hc, Jd)
            if kind == "mw" and rest:
                t234 = S5.eq_234(K1, w, k0, q_f0, q, J, hc)
                r234 = max(r234, rel_residual(t234, target))
            r232b = max(r232b, rel_residual(S5.eq_232b(k0, q_f0, q, J, wf_dot, w, hc, Jd),
                                            S5.eq_232(K1, w, w, k0, q_f0, q, J, wf_dot, hc, Jd)))
            u0 = P.rand_u(rng) if kind == "gmw" else None
            u = P.realize(x, target, u0)
            vd = _Vdot_fd(P, x, u, k0, qf, wf)
            pr = S5.eq_231(K1, w, w_f0)
            r = abs(vd - pr) / max(abs(pr), 1e-12)
            if r > r232:
                r232 = r
                ev = {"plant": kind, "V_dot_fd": vd, "eq231": pr}
    out.append(_F("eq232", "law eq. 232 applied in the model (torques solved) gives V_dot = -e2^T K1 e2 (eq. 231)",
                  r232, TOL_RATE,
                  f"{3 * cfg.samples} states (GMW via spin torques, MW, CMG via gimbal torques), random SPD K1, "
                  f"k0, q_f, omega_f (half rest-to-rest, half moving target with q_f by eq. 226); the torques that "
                  f"realise h_c_dot are solved from the measured affine map u -> d h_c/dt; J_dot measured; "
                  f"tol {TOL_RATE:g}", ("eq230", "eq231", "eq232"), evidence=ev))
    out.append(_F("eq234", "eq. 234 = eq. 232 with J_dot = 0, omega_f = 0 (MW)", r234, TOL_ALG,
                  "MW rest-to-rest samples of the eq232 check", ("eq234",)))
    out.append(_F("eq232b", "the unnumbered h_c_dot at omega = omega_f (after eq. 233) = eq. 232 there", r232b, TOL_ALG,
                  "all samples of the eq232 check, with omega_f set to the current omega", ("eq232b",)))
    # eq. 233: critical damping of the linearised closed loop (MW, principal axes, J diagonal)
    out.append(_c_233(cfg))
    # eq. 235
    rng = cfg.rng("eq235")
    res = 0.0
    for _ in range(20 * cfg.samples):
        N = int(rng.integers(3, 7))
        A = rng.normal(size=(3, N))
        hd = rng.normal(size=3)
        g = S5.eq_235(A, hd)
        res = max(res, rel_residual(A @ g, hd), rel_residual(g, np.linalg.lstsq(A, hd, rcond=None)[0]))
    out.append(_F("eq235", "g_w = A_s^T (A_s A_s^T)^-1 h_c_dot solves A_s g_w = h_c_dot with minimum norm", res,
                  TOL_ALG, f"{20 * cfg.samples} random A_s (N = 3..6); compared with numpy lstsq (minimum-norm)",
                  ("eq235",)))
    return out


def _c_233(cfg):
    from scipy.linalg import eig

    P = plant("mw")
    k0 = 0.35
    q_f = _unit([0.9, 0.1, -0.3, 0.2])
    x0 = P.state(np.random.default_rng(0), q=q_f, omega=np.zeros(3), wsr=np.array([144.0, 100.0, -80.0]))
    J = P.J_print(x0)
    offdiag = float(np.max(np.abs(J - np.diag(np.diag(J)))))
    K1 = S5.eq_233(J, k0)

    def field(x):
        w, q = P.omega(x), P.q(x)
        hc = P.hc_print(x)
        target = S5.eq_234(K1, w, k0, q_f, q, P.J_print(x), hc)
        return P.f(x, P.realize(x, target))

    n = len(x0)
    A = np.zeros((n, n))
    h = 1e-3            # 4th-order central stencil: truncation ~h^4, rounding ~1e-16/h (the field
    for k in range(n):  # already holds a complex step, so a second one cannot nest)
        e = np.zeros(n)
        e[k] = h
        A[:, k] = (field(x0 - 2 * e) - 8 * field(x0 - e) + 8 * field(x0 + e) - field(x0 + 2 * e)) / (12 * h)
    lam = eig(A, right=False)
    lam = lam[np.abs(lam) > 1e-4]
    pred = np.sort(np.repeat(-np.sqrt(k0 / (2 * np.diag(J))), 2))
    got = np.sort(lam.real)
    res = float(np.max(np.abs(got - pred)) / np.max(np.abs(pred))) if len(got) == 6 else 1.0
    imag = float(np.max(np.abs(lam.imag))) if len(lam) else 0.0
    return _F("eq233", "K1_ii = sqrt(2 J_ii k0) makes the linearised closed loop critically damped", res, 2e-3,
              f"MW plant with principal-axis wheels (J_mw diagonal, max off-diagonal {offdiag:.1e}), law 234 "
              f"realised in the model, k0 = {k0}; Jacobian of the closed loop at (q_f, omega = 0) by the "
              f"4th-order central stencil (h = 1e-3); its 6 non-zero eigenvalues vs the double roots -sqrt(k0/(2 J_ii)) of a critically "
              f"damped axis; max |Im| = {imag:.1e} (double roots split ~sqrt(fd error)); tol 2e-3",
              ("eq233",), evidence={"eigenvalues": [complex(z).real for z in lam], "predicted": pred.tolist()})


# ============================================================================ CMG: B, D, 245

def _c_236_246(cfg):
    out = []
    P, rng = plant("cmg"), cfg.rng("eq240")
    r240 = r240a = r241 = r242 = r237 = 0.0
    for _ in range(cfg.samples):
        x, u = P.state(rng, w=0.1), P.rand_u(rng)
        A_s, A_t, A_g = P.axes(x)
        w, dd = P.omega(x), P.delta_dot(x)
        wf = rng.normal(size=3) * 0.05
        Jd = P.J_dot(x, u)
        r240 = max(r240, rel_residual(S5.eq_240(A_s, A_t, dd, P.I_t, P.I_s), Jd))
        r240a = max(r240a, rel_residual(S5.eq_240_line1(A_s, A_t, dd, P.I_t, P.I_s), Jd))
        a, b, c = S5.eq_241(A_s, A_t, dd, P.I_t, P.I_s, w + wf)
        r241 = max(r241, rel_residual(a, b), rel_residual(a, c))
        D = S5.eq_242(A_s, A_t, P.h_swr, w, wf, P.I_t, P.I_s)
        ref = 0.5 * Jd @ (w + wf) - A_t @ np.diag(P.h_swr) @ dd
        r242 = max(r242, rel_residual(D @ dd, ref), rel_residual(S5.eq_239(Jd, w, wf, A_t, P.h_swr, dd), ref))
        # eq. 236-238: B delta_ddot + D delta_dot equals the measured h_c_dot + 1/2 J_dot (omega + omega_f)
        ddd = P.ddt(P.delta_dot, x, u)
        lhs236 = P.ddt(P.hc_print, x, u) + 0.5 * Jd @ (w + wf)
        r237 = max(r237, rel_residual(S5.eq_238(A_g, P.I_g) @ ddd + D @ dd, lhs236))
    det = f"{cfg.samples} CMG states x random g_g; J_dot, h_c_dot, delta_ddot by differences along rhs"
    out.append(_F("eq240", "J_dot_cmg (2nd line of eq. 240) vs d/dt of eq. 219 along the model", r240, TOL_RATE,
                  det, ("eq240",)))
    out.append(_F("eq240-line1", "first line of eq. 240 (reading diag I_t_dot = diag(delta_dot) I_t)", r240a, TOL_RATE,
                  det, ("eq240",)))
    out.append(_F("eq241", "the three members of eq. 241", r241, TOL_ALG, det, ("eq241",)))
    out.append(_F("eq239-242", "D delta_dot (eq. 242) = 1/2 J_dot (omega+omega_f) - A_t diag(h_swr) delta_dot (eq. 239)",
                  r242, TOL_RATE, det + "; random omega_f", ("eq239", "eq242")))
    out.append(_F("eq236-238", "B delta_ddot + D delta_dot (B = A_g I_g) = h_c_dot + 1/2 J_dot (omega + omega_f)",
                  r237, TOL_RATE, det + "; left side of eq. 236 measured", ("eq236", "eq237", "eq238")))
    # eq. 245: the gimbal torque that produces a given delta_ddot
    rng = cfg.rng("eq245")
    rp = rc = 0.0
    ev = {}
    for _ in range(cfg.samples):
        x = P.state(rng, w=0.2)
        g_true = rng.normal(size=P.N) * 0.05
        u = P.u(g_g=g_true)
        A_s, A_t, A_g = P.axes(x)
        w = P.omega(x)
        ddd, wd = P.ddt(P.delta_dot, x, u), P.ddt(P.omega, x, u)
        g_pr = S5.eq_245(P.I_g, ddd, A_g, wd, P.I_t, P.I_s, A_s, w, P.h_swr, A_t)
        g_co = (P.I_g * ddd + P.I_g * (A_g.T @ wd)
                - ((P.I_t - P.I_s) * (A_s.T @ w) - P.h_swr) * (A_t.T @ w))
        r = rel_residual(g_pr, g_true)
        rc = max(rc, rel_residual(g_co, g_true))
        if r > rp:
            rp, ev = r, {"g_g_true": g_true.tolist(), "g_g_eq245": g_pr.tolist(), "g_g_corrected": g_co.tolist(),
                         "omega": w.tolist()}
    out.append(_F("eq245", "gimbal torque g_g for a given delta_ddot (eq. 245) vs the model's input", rp, TOL_RATE,
                  f"{cfg.samples} CMG states, random g_g applied, delta_ddot and omega_dot measured along rhs, "
                  f"g_g recomputed by eq. 245 as printed (star binds h_swr and A_t^T omega only). "
                  f"The corrected bracketing, as in eq. 87, reproduces g_g to {rc:.1e}",
                  ("eq245",), corrected=r"\mathbf{g}_g = \mathbf{I}_g\ddot{\boldsymbol{\delta}} + \mathbf{I}_g\mathbf{A}_g^T"
                  r"\dot{\boldsymbol{\omega}} - ((\mathbf{I}_t - \mathbf{I}_s)\mathbf{A}_s^T\boldsymbol{\omega} - "
                  r"\mathbf{h}_{swr}) \star (\mathbf{A}_t^T\boldsymbol{\omega})", evidence=ev))
    return out


# ============================================================================ 5.3 steering, SVD, SDA

def _rand_D(rng, N=None, near=False):
    N = int(rng.integers(3, 7)) if N is None else N
    U = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    V = np.linalg.qr(rng.normal(size=(N, N)))[0]
    s = np.sort(rng.uniform(0.2, 3.0, 3))[::-1]
    if near:
        s[2] = 10 ** rng.uniform(-9, -3)
    S = np.zeros((3, N))
    S[:, :3] = np.diag(s)
    return U @ S @ V.T


def _c_247_271(cfg):
    out = []
    rng = cfg.rng("eq247")
    n = 20 * cfg.samples
    r247 = r248 = r253 = r254 = r255 = r256 = r260 = r264 = r265 = r266 = r267 = r268 = 0.0
    r258_3 = 0.0
    for i in range(n):
        D = _rand_D(rng, near=(i % 3 == 0))
        N = D.shape[1]
        l = rng.normal(size=3)
        alpha = 10 ** rng.uniform(-4, 0)
        U, S, V = S5.eq_251_252(D)
        s = np.diag(S[:, :3])
        if i % 3 != 0:
            r248 = max(r248, rel_residual(S5.eq_248(D, l), np.linalg.pinv(D) @ l))
            r254 = max(r254, rel_residual(S5.eq_254(V[:, :3], S[:, :3], U), np.linalg.pinv(D)))
            D3 = _rand_D(rng, N=3)
            U3, S3, V3 = S5.eq_251_252(D3)
            r247 = max(r247, rel_residual(D3 @ S5.eq_247(D3, l), l))
            r253 = max(r253, rel_residual(S5.eq_253(V3, S3, U3), np.linalg.inv(D3)))
            r258_3 = max(r258_3, rel_residual(S5.eq_258(U3, S3), D3 @ D3.T))
        ref = D.T @ np.linalg.inv(D @ D.T + alpha * np.eye(3))
        r255 = max(r255, *(rel_residual(m, ref) for m in S5.eq_255(D, alpha, U, S, V)))
        r256 = max(r256, rel_residual(S5.eq_256_257(s, alpha), (S.T @ np.linalg.inv(S @ S.T + alpha * np.eye(3)))[:3]))
        dd = rng.normal(size=N)
        a, b = S5.eq_260_261(U, S, V, dd)
        r260 = max(r260, rel_residual(a, D @ dd), rel_residual(b, U.T @ D @ dd))
        r264 = max(r264, rel_residual(S5.eq_264(U, S[:, :3], V[:, :3], dd), D @ dd))
        # actual errors of SR and SDA
        e_sr = l - D @ S5.eq_249(D, l, alpha)
        e_sda = l - D @ S5.eq_262_263_sda(D, l, alpha)
        SSR = S5.eq_256_257(s, alpha)
        r265 = max(r265, rel_residual(S5.eq_265(U, S[:, :3], SSR, l), D @ S5.eq_249(D, l, alpha)))
        r266 = max(r266, rel_residual(S5.eq_266(U, S[:, :3], SSR, l), e_sr))
        r267 = max(r267, abs(S5.eq_267(s, alpha, U, l) - np.linalg.norm(e_sr)) / np.linalg.norm(l))
        r268 = max(r268, abs(S5.eq_268(s, alpha, U, l) - np.linalg.norm(e_sda)) / np.linalg.norm(l))
    det = f"{n} random 3 x N D (N = 3..6, one third nearly singular, S_33 in 1e-9..1e-3), alpha in 1e-4..1"
    out.append(_F("eq247-248", "D^-1 l_r (N = 3) solves D delta_dot = l_r; D^T (D D^T)^-1 l_r = pinv(D) l_r",
                  max(r247, r248), 1e-7, det + "; well-conditioned samples", ("eq247", "eq248")))
    out.append(_F("eq253-254", "D^-1 = V S^-1 U^T (square); D^dagger = V_t S_t^-1 U^T = pinv(D)", max(r253, r254),
                  1e-8, det + "; well-conditioned samples", ("eq253", "eq254")))
    out.append(_F("eq255-257", "SR inverse D^T(D D^T + alpha 1)^-1 in its SVD forms (255) and S_SR (256-257)",
                  max(r255, r256), 1e-8, det, ("eq249", "eq255", "eq256", "eq257")))
    out.append(_F("eq260-261", "l_r = U S V^T delta_dot and U^T l_r = S V^T delta_dot", r260, TOL_ALG, det,
                  ("eq260", "eq261")))
    out.append(_F("eq264", "l_p = U S_t V_t^T delta_dot", r264, TOL_ALG, det, ("eq264",)))
    out.append(_F("eq265-266", "SR torque produced and its error in SVD form", max(r265, r266), 1e-8, det,
                  ("eq265", "eq266")))
    out.append(_F("eq267", "||l_r - l_pSR|| = ||diag(alpha/(S_ii^2+alpha)) U^T l_r||", r267, 1e-8, det, ("eq267",)))
    out.append(_F("eq268", "||l_r - l_pSDA|| = ||diag(0, 0, alpha/(S_33^2+alpha)) U^T l_r||", r268, 1e-8,
                  det + "; SDA rates from eqs. 262-263", ("eq262", "eq263", "eq268")))
    # eq. 258, 259: U S^T S U^T and det(S^T S) with a rectangular S
    D4 = _rand_D(rng, N=4)
    U, S, V = S5.eq_251_252(D4)
    try:
        S5.eq_258(U, S)
        conform = True
    except ValueError:
        conform = False
    corr = U @ S @ S.T @ U.T
    out.append(_F("eq258", "D D^T = U S^T S U^T", None if not conform else rel_residual(S5.eq_258(U, S), D4 @ D4.T),
                  TOL_ALG, f"for N = 3 the printed form agrees ({r258_3:.1e}); for N > 3 S is 3 x N, S^T S is N x N "
                           f"and U S^T S U^T is not conformable (numpy raises); U S S^T U^T reproduces D D^T to "
                           f"{rel_residual(corr, D4 @ D4.T):.1e}",
                  ("eq258",), corrected=r"\mathbf{D}\mathbf{D}^T = \mathbf{U}\mathbf{S}\mathbf{S}^T\mathbf{U}^T",
                  status=None if conform else "disagrees",
                  margin_note="" if conform else "the printed product U S^T S U^T is not conformable for N > 3 "
                                                 "(numpy raises): a shape error, not a residual",
                  evidence={"N": 4, "shape_S": list(S.shape), "shape_StS": [4, 4], "shape_U": [3, 3]}))
    a, b, c = S5.eq_259(U, S)
    dd = float(np.linalg.det(D4 @ D4.T))
    out.append(_F("eq259", "det(D D^T) = det(U) det(S^T S) det(U^T) = det(S^T S) = prod S_ii^2",
                  max(abs(a - dd), abs(b - dd)) / abs(dd), TOL_ALG,
                  f"N = 4 example: det(D D^T) = {dd:.6g}, prod S_ii^2 = {c:.6g} (final member agrees), but "
                  f"det(S^T S) = {b:.3g}: S^T S is 4 x 4 of rank 3. Correct middle members use S S^T (3 x 3); "
                  f"for N = 3 all members agree",
                  ("eq259",), corrected=r"\det(\mathbf{D}\mathbf{D}^T) = \det(\mathbf{S}\mathbf{S}^T) = "
                                        r"\prod_{i=1}^3 S_{ii}^2",
                  evidence={"det_DDT": dd, "det_StS": b, "prod_S2": c}))
    # eq. 272-278 on CMG Jacobians D = -A_t diag(h_swr)
    P = plant("cmg")
    rng = cfg.rng("eq273")
    r = 0.0
    for _ in range(10 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, P.N)
        A_s, A_t = _axes_from(P.a_s0, P.a_g, d)
        h = rng.uniform(0.5, 3.0, P.N)
        D = S5.eq_272(A_t, h)
        U, S, V = S5.eq_251_252(D)
        r = max(r, rel_residual(S5.eq_273(V, S), D.T @ D), abs(S5.eq_274(S) - np.trace(D.T @ D)) / (h @ h),
                rel_residual(S5.eq_275(A_t, h), D.T @ D), abs(S5.eq_276_277(h) - np.sum(np.diag(S) ** 2)) / (h @ h),
                abs(S5.eq_278(P.N, 1.8) - np.sum(np.diag(S5.eq_251_252(S5.eq_272(A_t, np.full(P.N, 1.8)))[1]) ** 2))
                / (P.N * 1.8 ** 2))
    out.append(_F("eq273-278", "D^T D = V S^T S V^T, trace(D^T D) = sum S_ii^2 = h_swr^T h_swr (= N h_swr^2)", r,
                  TOL_ALG, f"{10 * cfg.samples} random gimbal angles of the pyramid, random unequal h_swr; "
                           f"D = -A_t diag(h_swr) (eq. 272)", ("eq273", "eq274", "eq275", "eq276", "eq277", "eq278")))
    return out


# ============================================================================ 5.5 stationary platform

def _axes_from(a_s0, a_g, d):
    """A_s (a_s0 rotated by delta about a_g) and A_t = a_s x a_g, column by column."""
    A_s = _rotate_cols(a_s0, a_g, np.asarray(d, float))
    return A_s, _cross_cols(A_s, a_g)


def _c_283_311(cfg):
    out = []
    P, rng = plant("gmw"), cfg.rng("eq283")
    r283 = r284 = r285 = 0.0
    for _ in range(cfg.samples):
        x = P.state(rng, omega=np.zeros(3))
        A_s, A_t, A_g = P.axes(x)
        r283 = max(r283, rel_residual(S5.eq_283_286(A_s, P.h_swa(x), A_g, P.h_ga(x)), P.h(x)))
        g_g = rng.normal(size=P.N) * 0.05
        dd = P.delta_dot(x)
        # eq. 285 solved for g_w (minimum norm), then omega must stay zero in the model
        g_w = np.linalg.lstsq(A_s, A_t @ np.diag(dd) @ P.h_swa(x) - A_g @ g_g, rcond=None)[0]
        u = P.u(g_g=g_g, g_w=g_w)
        wd = P.ddt(P.omega, x, u)
        scale = np.linalg.norm(P.ddt(P.omega, x, P.u(g_g=g_g)))
        r285 = max(r285, float(np.linalg.norm(wd)) / scale)
        fx = P.f(x, u)
        hd = S5.eq_284(A_s, fx[P.ihswa], -A_t @ np.diag(dd), P.h_swa(x), A_g, fx[P.ihga])
        r284 = max(r284, float(np.linalg.norm(hd)) / float(np.linalg.norm(A_s @ fx[P.ihswa])))
    det = f"{cfg.samples} GMW states with omega = 0 and non-zero gimbal rates"
    out.append(_F("eq283-286", "omega = 0: h = A_s h_swa + A_g h_ga (model's h)", r283, TOL_ALG, det,
                  ("eq283", "eq286")))
    out.append(_F("eq284-285", "torques satisfying eq. 285 keep omega = 0 (omega_dot of the model = 0) and eq. 284 = 0",
                  max(r284, r285), TOL_RATE, det + "; g_g random, g_w from eq. 285 (reading diag(delta_dot)); "
                                                 "|omega_dot| relative to omega_dot with g_w = 0", ("eq284", "eq285")))
    # eq. 287-293 algebra against the rotated axes
    rng = cfg.rng("eq287")
    r = 0.0
    A_s0, A_t0 = P.axes0()
    for _ in range(10 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, P.N)
        hs = rng.normal(size=P.N)
        A_s, A_t = _axes_from(P.a_s0, P.a_g, d)
        r = max(r, rel_residual(S5.eq_287(A_s0, A_t0, d, hs), A_s @ hs),
                rel_residual(S5.eq_288_289(A_s0, A_t0, d, hs), A_s @ hs),
                rel_residual(S5.eq_290(A_s0, A_t0, d), A_s))
        Jn = np.zeros((3, P.N))
        for k in range(P.N):
            e = np.zeros(P.N)
            e[k] = 1e-6
            Jn[:, k] = (_axes_from(P.a_s0, P.a_g, d + e)[0] @ hs - _axes_from(P.a_s0, P.a_g, d - e)[0] @ hs) / 2e-6
        a, b = S5.eq_291(A_s0, A_t0, d, hs)
        r = max(r, rel_residual(a, Jn) * 1e-3, rel_residual(b, Jn) * 1e-3)   # fd accuracy ~1e-9
        dd = rng.normal(size=P.N)
        dh = np.linalg.lstsq(A_s, -Jn @ dd, rcond=None)[0]          # a variation keeping h fixed
        lhs, rhs = S5.eq_293(A_s0, A_t0, d, hs, dh, dd)
        r = max(r, rel_residual(lhs, rhs) * 1e-3)
    out.append(_F("eq287-293", "h(h_swa, delta) at rest and its partial derivatives (287-293)", r, TOL_ALG,
                  f"{10 * cfg.samples} random delta, h_swa on the GMW geometry; axes by rotating a_s0 about a_g; "
                  f"dh/ddelta by central differences (scaled by 1e-3 for their 1e-9 accuracy)",
                  ("eq287", "eq289", "eq290", "eq291", "eq293")))
    # eq. 294: |h| constant under internal torques
    rng = cfg.rng("eq294")
    r = 0.0
    for kind in ("gmw", "cmg"):
        Pk = plant(kind)
        for _ in range(cfg.samples):
            x, u = Pk.state(rng, w=0.2), Pk.rand_u(rng)
            hh = Pk.ddt(lambda y: Pk.h(y) @ Pk.h(y), x, u)
            r = max(r, abs(float(hh)) / float(Pk.h(x) @ Pk.h(x)))
    out.append(_F("eq294", "h^T h constant without external torque (model)", r, TOL_RATE,
                  f"{2 * cfg.samples} GMW/CMG states x random internal torques", ("eq294",)))
    # eq. 296-298 (MW)
    Pm, rng = plant("mw"), cfg.rng("eq296")
    r = 0.0
    for _ in range(cfg.samples):
        x, u = Pm.state(rng, w=0.1), Pm.rand_u(rng)
        hc = Pm.hc_print(x)
        r = max(r, abs(S5.eq_296(Pm.h_swa(x), Pm.a_s0) - hc @ hc) / (hc @ hc))
        d = Pm.ddt(lambda y: 0.5 * Pm.hc_print(y) @ Pm.hc_print(y), x, u)
        a, b = S5.eq_297_298(Pm.h_swa(x), Pm.a_s0, u[Pm.igw])
        r = max(r, abs(a - d) / (abs(d) + 1e-12), abs(b - d) / (abs(d) + 1e-12))
    out.append(_F("eq296-298", "MW: h_c^T h_c = h_swa^T A_s0^T A_s0 h_swa and its rate h_swa^T A_s0^T A_s0 g_w", r,
                  TOL_RATE, f"{cfg.samples} MW states x random g_w; rate of |h_c|^2/2 measured along rhs",
                  ("eq296", "eq297", "eq298")))
    # eq. 300-305 (CMG, identical h_swr) on the pyramid
    Pc, rng = plant("cmg"), cfg.rng("eq300")
    A_s0, A_t0 = Pc.axes0()
    r300 = r305 = 0.0

    def Ftrue(d):
        A_s, _ = _axes_from(Pc.a_s0, Pc.a_g, d)
        hc = A_s @ np.ones(Pc.N)
        return 0.5 * float(hc @ hc)

    for _ in range(10 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, Pc.N)
        A_s, _ = _axes_from(Pc.a_s0, Pc.a_g, d)
        hc = 1.8 * A_s @ np.ones(Pc.N)
        r300 = max(r300, rel_residual(S5.eq_300(1.8, A_s0, A_t0, d), hc),
                   abs(S5.eq_301(A_s0, A_t0, d) - hc @ hc / 1.8 ** 2) / Pc.N ** 2,
                   abs(S5.eq_302(A_s0, A_t0, d) - Ftrue(d)) / Pc.N ** 2)
        g = np.array([(Ftrue(d + e) - Ftrue(d - e)) / 2e-6 for e in np.eye(Pc.N) * 1e-6])
        r305 = max(r305, float(np.max(np.abs(S5.eq_305(A_s0, A_t0, d) - g))) / Pc.N)
    out.append(_F("eq300-302", "h = h_swr(A_s0 cos d - A_t0 sin d), |h/h_swr|^2 (301) and F (302) on the pyramid", r300,
                  TOL_ALG, f"{10 * cfg.samples} random delta; F from the rotated axes", ("eq300", "eq301", "eq302")))
    out.append(_F("eq305", "dF/ddelta (eq. 305) vs central differences of F", r305, 1e-7,
                  f"{10 * cfg.samples} random delta on the pyramid", ("eq303", "eq304", "eq305")))
    # eq. 306-308: d/dt (dF/ddelta)
    r308 = rcor = 0.0
    ev = {}
    for _ in range(10 * cfg.samples):
        d, dd = rng.uniform(-math.pi, math.pi, Pc.N), rng.normal(size=Pc.N)
        t = 1e-5
        ref = (S5.eq_305(A_s0, A_t0, d + t * dd) - S5.eq_305(A_s0, A_t0, d - t * dd)) / (2 * t)
        pr = S5.eq_308(A_s0, A_t0, d, dd)
        c, s = np.cos(d), np.sin(d)
        A_s, A_t = A_s0 @ np.diag(c) - A_t0 @ np.diag(s), A_t0 @ np.diag(c) + A_s0 @ np.diag(s)
        cor = dd @ A_t.T @ A_t - (c @ A_s0.T - s @ A_t0.T) @ A_s @ np.diag(dd)
        rr = rel_residual(pr, ref)
        rcor = max(rcor, rel_residual(cor, ref))
        if rr > r308:
            r308, ev = rr, {"delta": d.tolist(), "delta_dot": dd.tolist(), "eq308": pr.tolist(), "d_dt_dFddelta": ref.tolist()}
    out.append(_F("eq306-308", "d/dt(dF/ddelta), the delta_dot coefficient of F_ddot (eq. 308) vs differences of eq. 305",
                  r308, 1e-7, f"{10 * cfg.samples} random (delta, delta_dot) on the pyramid; reading: lost overdot on "
                              f"the left side and lost transposes restored (see flexmex.derive.seed.ch5.eq_308). The printed "
                              f"signs are wrong in both terms; the corrected form reproduces the difference quotient "
                              f"to {rcor:.1e}", ("eq306", "eq307", "eq308"),
                  corrected=r"\frac{d}{dt}\left(\frac{\partial F}{\partial\delta}\right) = \dot{\delta}^T(\Delta^c"
                            r"\mathbf{A}_{t0}^T + \Delta^s\mathbf{A}_{s0}^T)(\mathbf{A}_{s0}\Delta^s + \mathbf{A}_{t0}"
                            r"\Delta^c) - (\cos\delta^T\mathbf{A}_{s0}^T - \sin\delta^T\mathbf{A}_{t0}^T)(\mathbf{A}_{s0}"
                            r"\Delta^c - \mathbf{A}_{t0}\Delta^s)\,\text{diag}\,\dot{\delta}", evidence=ev))
    out.append(_c_311(cfg, Pc, A_s0, A_t0))
    return out


def _c_311(cfg, Pc, A_s0, A_t0):
    """Integrate the gimbal kinematics with delta_ddot from eq. 311 (minimum norm) and compare
    Delta F(t) with the critically damped solution of eq. 310."""
    from scipy.integrate import solve_ivp

    rng = cfg.rng("eq311")
    zeta, wn = 1.0, 0.2
    h, h_swr = 1.2, 1.0
    worst = 0.0
    runs = max(2, cfg.samples // 2)
    for _ in range(runs):
        d0 = rng.uniform(-1.5, 1.5, Pc.N)
        dd0 = rng.normal(size=Pc.N) * 0.05

        def rhs(t, y):
            d, dd = y[:Pc.N], y[Pc.N:]
            g = S5.eq_305(A_s0, A_t0, d)
            # (dF_dot/ddelta) = partial of g(delta) . dd wrt delta at fixed dd, central differences
            gd = np.array([(S5.eq_305(A_s0, A_t0, d + e) @ dd - S5.eq_305(A_s0, A_t0, d - e) @ dd) / 2e-6
                           for e in np.eye(Pc.N) * 1e-6])
            F = S5.eq_302(A_s0, A_t0, d)
            r = S5.eq_311(gd, g, dd, F, h, h_swr, zeta, wn)
            return np.concatenate([dd, g * r / (g @ g)])

        T = 20.0
        sol = solve_ivp(rhs, (0, T), np.concatenate([d0, dd0]), rtol=1e-10, atol=1e-12, dense_output=True)
        ts = np.linspace(0, T, 41)
        dF = np.array([S5.eq_309(S5.eq_302(A_s0, A_t0, sol.sol(t)[:Pc.N]), h, h_swr) for t in ts])
        F0 = dF[0]
        Fd0 = float(S5.eq_305(A_s0, A_t0, d0) @ dd0)
        exact = (F0 + (Fd0 + wn * F0) * ts) * np.exp(-wn * ts)
        worst = max(worst, float(np.max(np.abs(dF - exact))) / max(abs(F0), abs(Fd0) / wn))
    return _F("eq309-311", "delta_ddot from eq. 311 drives Delta F by eq. 310 (critically damped return to the surface)",
              worst, 1e-6, f"{runs} runs of the pyramid gimbal kinematics (delta_ddot is the input), minimum-norm "
                           f"delta_ddot from eq. 311, zeta = 1, omega_n = {wn}, h/h_swr = {h}, 20 s, solve_ivp rtol "
                           f"1e-10; Delta F(t) vs (dF0 + (dF0_dot + wn dF0) t) exp(-wn t)",
              ("eq309", "eq310", "eq311"))


# ============================================================================ 5.6 SP weighting

def _c_312_319(cfg):
    out = []
    Pm, rng = plant("mw"), cfg.rng("eq313")
    rp = rc = 0.0
    ev = {}
    for _ in range(cfg.samples):
        x, u = Pm.state(rng, w=0.1), Pm.rand_u(rng)
        hc, h = Pm.hc_print(x), Pm.h(x)
        Vh = lambda y: S5.eq_312(Pm.hc_print(y), Pm.h(y))  # noqa: E731
        vd = float(Pm.ddt(Vh, x, u))
        hcd, hd = Pm.ddt(Pm.hc_print, x, u), Pm.ddt(Pm.h, x, u)
        pr = S5.eq_313(hc, hcd, h, hd)
        co = float(hc @ hc - h @ h) * float(hc @ hcd - h @ hd)
        scale = max(abs(vd), 1e-12)
        rc = max(rc, abs(co - vd) / scale)
        if abs(pr - vd) / scale > rp:
            rp, ev = abs(pr - vd) / scale, {"V_h_dot_fd": vd, "eq313": pr, "corrected": co}
    out.append(_F("eq313", "rate of V_h (eq. 312) along the model vs the printed eq. 313", rp, TOL_RATE,
                  f"{cfg.samples} MW states (omega != 0) x random g_w; V_h_dot by differences along rhs; the corrected "
                  f"form reproduces it to {rc:.1e}. With the printed first factor V_h_dot would be (h_c^T h_c_dot)^2 "
                  f">= 0 and eq. 314 could not make it negative", ("eq312", "eq313"),
                  corrected=r"\dot{V}_h = (\mathbf{h}_c^T \mathbf{h}_c - \mathbf{h}^T \mathbf{h})(\mathbf{h}_c^T "
                            r"\dot{\mathbf{h}}_c - \mathbf{h}^T\dot{\mathbf{h}}) = (\mathbf{h}_c^T \mathbf{h}_c - "
                            r"\mathbf{h}^T \mathbf{h})\,\mathbf{h}_c^T \dot{\mathbf{h}}_c \ (\mathbf{g}_e = 0)",
                  evidence=ev))
    # eq. 314-315
    rng = cfg.rng("eq315")
    r = 0.0
    for _ in range(20 * cfg.samples):
        hc, h = rng.normal(size=3) * 5, rng.normal(size=3) * 5
        k2 = rng.uniform(0, 1)
        v = S5.eq_315(k2, h, hc)
        r = max(r, abs(hc @ v - S5.eq_314(k2, h, hc)) / (k2 * abs(h @ h - hc @ hc) + 1e-300),
                rel_residual(v, np.linalg.lstsq(hc[None, :], [S5.eq_314(k2, h, hc)], rcond=None)[0]))
    out.append(_F("eq314-315", "eq. 315 solves eq. 314 with minimum norm", r, TOL_ALG,
                  f"{20 * cfg.samples} random (h, h_c, k2); compared with lstsq", ("eq314", "eq315")))
    # eq. 316-319: the weighted law applied in the GMW model
    P, rng = plant("gmw"), cfg.rng("eq316")
    r317 = r318 = 0.0
    r319 = r319c = 0.0
    ev319 = {}
    for i in range(cfg.samples):
        x = P.state(rng, w=0.1)
        k0, k2 = rng.uniform(0.1, 2.0), rng.uniform(0.05, 1.0)
        A = rng.normal(size=(3, 3))
        K1 = A @ A.T + np.eye(3)
        q_f0 = _rand_unit_q(rng)
        rest = (i % 2 == 0)
        w_f0 = np.zeros(3) if rest else rng.normal(size=3) * 0.03
        wf_dot = np.zeros(3) if rest else rng.normal(size=3) * 0.01
        wf = lambda t, a=w_f0, b=wf_dot: a + t * b  # noqa: E731
        qf = _qf_path(q_f0, S5.eq_225_226(q_f0, w_f0))
        q, w, J, hc, h = P.q(x), P.omega(x), P.J_print(x), P.hc_print(x), P.h(x)
        Jd = P.J_dot(x)
        target = S5.eq_316(K1, w, w_f0, k0, q_f0, q, J, wf_dot, hc, Jd, k2, h)
        u = P.realize(x, target, P.rand_u(rng))
        vd = _Vdot_fd(P, x, u, k0, qf, wf)
        members = S5.eq_318(K1, w, w_f0, k2, hc, h, J)
        r318 = max(r318, *(abs(m - vd) / abs(vd) for m in members))
        Jwd = J @ P.ddt(P.omega, x, u)
        r317 = max(r317, rel_residual(S5.eq_317(K1, w, w_f0, k0, q_f0, q, J, wf_dot, Jd, k2, h, hc), Jwd))
        if rest:
            pr = S5.eq_319(K1, w, k2, hc, J)
            co = -float(w @ K1 @ w) - k2 / float(hc @ hc) * float(w @ (np.outer(hc, J @ w) + 2 * np.outer(hc, hc))
                                                                  @ J @ w)
            r319c = max(r319c, abs(co - vd) / abs(vd))
            rr = abs(pr - vd) / abs(vd)
            if rr > r319:
                r319, ev319 = rr, {"V_dot_fd": vd, "eq319": pr, "corrected": co, "h_c^T h_c": float(hc @ hc)}
    det = (f"{cfg.samples} GMW states, law 316 realised through the model's spin torques (reading J -> J_dot in the "
           f"4th term), random SPD K1, k0, k2, half with moving targets; V_dot by differences along rhs")
    out.append(_F("eq316-317", "J omega_dot under the weighted law (eq. 317) vs the model", r317, TOL_RATE, det,
                  ("eq316", "eq317")))
    out.append(_F("eq318", "V_dot under the weighted law, the three members of eq. 318, vs the model", r318, TOL_RATE, det,
                  ("eq318",)))
    out.append(_F("eq319", "V_dot for omega_f = 0 as printed in eq. 319 vs the model", r319, TOL_RATE,
                  det + "; rest-to-rest samples. The printed form lacks the factor 1/(h_c^T h_c) of eq. 318 "
                        f"(positive, so the sign argument is unaffected); with it the model is reproduced to "
                        f"{r319c:.1e}", ("eq319",),
                  corrected=r"\dot{V} = -\boldsymbol{\omega}^T \mathbf{K}_1 \boldsymbol{\omega} - \frac{k_2}{\mathbf{h}_c^T"
                            r"\mathbf{h}_c}\boldsymbol{\omega}^T (\mathbf{h}_c \boldsymbol{\omega}^T \mathbf{J}^T + 2 "
                            r"\mathbf{h}_c \mathbf{h}_c^T) \mathbf{J} \boldsymbol{\omega}", evidence=ev319))
    return out


# ============================================================================ Chapter 6

def _fe_cantilever(EI, rho, l, n_el=40, k=2):
    """First k natural frequencies (rad/s) of a clamped-free beam by Hermite-cubic finite elements."""
    from scipy.linalg import eigh

    le = l / n_el
    ke = EI / le ** 3 * np.array([[12, 6 * le, -12, 6 * le], [6 * le, 4 * le ** 2, -6 * le, 2 * le ** 2],
                                  [-12, -6 * le, 12, -6 * le], [6 * le, 2 * le ** 2, -6 * le, 4 * le ** 2]])
    me = rho * le / 420 * np.array([[156, 22 * le, 54, -13 * le], [22 * le, 4 * le ** 2, 13 * le, -3 * le ** 2],
                                    [54, 13 * le, 156, -22 * le], [-13 * le, -3 * le ** 2, -22 * le, 4 * le ** 2]])
    nd = 2 * (n_el + 1)
    K, M = np.zeros((nd, nd)), np.zeros((nd, nd))
    for e in range(n_el):
        sl = slice(2 * e, 2 * e + 4)
        K[sl, sl] += ke
        M[sl, sl] += me
    lam = eigh(K[2:, 2:], M[2:, 2:], eigvals_only=True)
    return np.sqrt(lam[:k])


def _beta_roots(n):
    from scipy.optimize import brentq

    f = lambda b: math.cos(b) * math.cosh(b) + 1  # noqa: E731
    return [brentq(f, 1.0 if i == 0 else (i + 0.5) * math.pi - 0.5, 2.5 if i == 0 else (i + 0.5) * math.pi + 0.5,
                   xtol=1e-15) for i in range(n)]


def _c_ch6(cfg):
    out = []
    # eq. 326-328: mode shapes satisfy the clamped-free boundary conditions (eq. 165).  The printed
    # psi (eq. 326) is built as a sympy expression and differentiated exactly; roots of the printed
    # eq. 328 and c of eq. 327 are taken at 50 digits (mpmath), so the residuals are at the 50-digit
    # rounding level whatever the machine's libm (the former finite-difference stencils amplified
    # double rounding by 1/h^3 and sat next to their tolerance).
    import mpmath
    import sympy as sp

    X = sp.Symbol("x")
    L = 1
    DPS = 50
    TOL_326 = 1e-30
    r = 0.0
    with mpmath.workdps(DPS):
        for i in range(4):
            beta = mpmath.findroot(lambda b: S6.eq_328(b, fn=mpmath), mpmath.mpf(_beta_roots(4)[i]))
            c = S6.eq_327(beta, L, fn=mpmath)
            bs, cs = sp.Float(str(beta), DPS), sp.Float(str(c), DPS)
            psi = S6.eq_326(X, bs, cs, fn=sp)
            vals = [psi.subs(X, 0), sp.diff(psi, X).subs(X, 0) / bs, sp.diff(psi, X, 2).subs(X, L) / bs ** 2 / 2,
                    sp.diff(psi, X, 3).subs(X, L) / bs ** 3 / 2]
            r = max(r, max(abs(float(sp.N(v, DPS))) for v in vals), abs(float(S6.eq_328(beta, fn=mpmath))))
    out.append(_F("eq326-328", "psi_i with c_i (327) and lambda_i l roots of (328) satisfy psi(0)=psi'(0)=psi''(l)="
                               "psi'''(l)=0", r, TOL_326,
                  f"first 4 roots of the printed eq. 328 (mpmath.findroot at {DPS} digits); psi of eq. 326 "
                  f"differentiated exactly (sympy) and evaluated at {DPS} digits; residuals scaled by beta^k; "
                  f"tol {TOL_326:g} (50-digit rounding ~1e-48)", ("eq326", "eq327", "eq328")))
    # eq. 330 vs finite elements
    r = 0.0
    for EI, rho, l in ((0.0031935, 0.1, 1.0), (25.037, 3.0625, 4.0), (50.074, 6.125, 2.0), (3.0, 1.7, 2.5)):
        # Richardson on 20 and 40 elements (frequency error ~h^4): error ~1e-9, the rounding level of the
        # FE eigenproblem (a plain 40-element model errs by 1.3e-7; finer meshes lose more to rounding)
        fe = (16 * _fe_cantilever(EI, rho, l, n_el=40) - _fe_cantilever(EI, rho, l, n_el=20)) / 15
        pr = [S6.eq_330(b, l, EI, rho) for b in _beta_roots(2)]
        r = max(r, rel_residual(pr, fe))
    out.append(_F("eq330", "omega_i = (lambda_i l)^2 / l^2 sqrt(EI/rho) vs a finite-element cantilever", r, 1e-6,
                  "Hermite-cubic elements, Richardson-extrapolated from 20 and 40 (error ~(1/n)^4: 1.3e-7 with "
                  "40 alone), first two modes, Table 4 / Table 7 beams and one arbitrary beam",
                  ("eq330",)))
    # eq. 331 with scipy
    from scipy.spatial.transform import Rotation

    rng = cfg.rng("eq331")
    r = 0.0
    for _ in range(10 * cfg.samples):
        R0, Rf = Rotation.random(random_state=rng), Rotation.random(random_state=rng)
        h_i = rng.normal(size=3)
        h0 = R0.as_matrix().T @ h_i                     # body components at the start
        hf_true = Rf.as_matrix().T @ h_i
        r = max(r, rel_residual(S6.eq_331(Rf.as_matrix().T, R0.as_matrix().T, h0), hf_true))
    out.append(_F("eq331", "h_final = C_final C_0^T h_0 (inertially fixed h)", r, TOL_ALG,
                  f"{10 * cfg.samples} random attitudes (scipy), C = R^T", ("eq331",)))
    # eq. 333-335: the rotation of h_0 about e = h_0 x h_final by the angle between them, at the
    # constant rate theta / t_man, keeps |h_c| and ends at h_final (by construction: the check's
    # own Rodrigues rotation, not eq. 334).  The printed field eq. 335 must equal that curve's exact
    # rate (theta / t_man) e x h(t) at every time before t_man (h x h_final = 0 at t_man): then the
    # curve is the solution of eq. 335 (unique: the field is smooth there), with no integration error.
    rng = cfg.rng("eq335")
    rn = rf = 0.0
    n335 = 0
    for _ in range(max(3, cfg.samples)):
        h0 = rng.normal(size=3) * 5
        hf = Rotation.random(random_state=rng).as_matrix() @ h0
        th = S6.eq_333(h0, hf)
        if th > 3.1:
            continue
        n335 += 1
        tm = 100.0
        e = _unit(np.cross(h0, hf))
        for t in np.linspace(0.0, tm, 21)[:-1]:
            ht = _rodrigues(e, th * t / tm) @ h0
            rn = max(rn, rel_residual(S6.eq_335(ht, hf, th, tm), th / tm * np.cross(e, ht)))
        rf = max(rf, rel_residual(_rodrigues(e, th) @ h0, hf))
    out.append(_F("eq333-335", "eq. 335 keeps |h_c| and carries h_0 to h_final in t_man", max(rn, rf), TOL_ALG,
                  f"{n335} random rotations (angle < 3.1 rad), t_man = 100 s: the printed field vs the exact rate of "
                  f"the rotation of h_0 about h_0 x h_final at theta_spm (eq. 333) / t_man, 20 times in [0, t_man); "
                  f"field residual {rn:.1e}, end-point residual {rf:.1e}", ("eq333", "eq334", "eq335")))
    return out


# ============================================================================ Appendix A

def _c_appA(cfg):
    from scipy.spatial.transform import Rotation

    out = []
    rng = cfg.rng("appA")
    n = 20 * cfg.samples
    r340 = r347 = r351 = r356 = r357 = r366 = r368 = r_rod = 0.0
    for _ in range(n):
        u, v = rng.normal(size=3), rng.normal(size=3)
        a, b = SA.eq_341(u, v)
        c, d = SA.eq_342(v)
        r340 = max(r340, rel_residual(SA.eq_340(u) @ v, np.cross(u, v)), rel_residual(a, b), rel_residual(c, d))
        R = Rotation.random(random_state=rng)
        Rm = R.as_matrix()                          # body axes b_j = R e_j (columns of R in F_i)
        E = np.eye(3)
        B = Rm.T                                    # row i = b_i in F_i components
        C = SA.eq_345_346(B)
        r347 = max(r347, rel_residual(SA.eq_347(E, [Rm[:, j] for j in range(3)]), C))
        beta = rng.normal(size=3)                   # body coordinates of some vector
        alpha = Rm @ beta                           # its inertial coordinates
        r351 = max(r351, rel_residual(SA.eq_351(C, beta), alpha), rel_residual(SA.eq_353(C, alpha), beta),
                   rel_residual(C.T, np.linalg.inv(C)))
        rv = R.as_rotvec()
        phi = float(np.linalg.norm(rv))
        ax = rv / phi
        r356 = max(r356, rel_residual(SA.eq_356(ax, phi), Rm.T), rel_residual(SA.eq_356(ax, phi) @ ax, ax))
        r_rod = max(r_rod, rel_residual(_rodrigues(ax, phi), Rm))      # the check's own rotation helper
        r357 = max(r357, abs(SA.eq_357(Rm.T) - phi), rel_residual(SA.eq_358(Rm.T, phi), ax))
        qs = R.as_quat()                            # scipy: scalar last, active
        q = np.concatenate([[qs[3]], qs[:3]])
        r366 = max(r366, rel_residual(SA.eq_364(ax, phi), q if q[0] * math.cos(phi / 2) >= 0 else -q),
                   rel_residual(SA.eq_366(q), Rm.T), abs(SA.eq_365(q) - 1))
        q_pr = SA.eq_367_368(Rm.T, sign=1.0 if q[0] > 0 else -1.0)
        # eq. 368 divides by 4 q0: its rounding error is ~eps / |q0|, so the residual is weighted by |q0|
        r368 = max(r368, rel_residual(q_pr, q) * abs(q[0]))
    det = f"{n} random rotations (scipy Rotation), C_bi = R^T for body axes b_j = R e_j"
    out.append(_F("eq340-343", "cross matrix and its identities vs numpy.cross", r340, TOL_ALG, det,
                  ("eq340", "eq341", "eq342")))
    out.append(_F("eq347", "direction cosines c_ij = e_i . b_j vs the c_ij defined by eq. 345", r347, TOL_ALG,
                  det + "; eq. 345 gives c_ij = b_i . e_j, the printed eq. 347 is its transpose (the angle is "
                        "between b_i and e_j)", ("eq345", "eq347"),
                  corrected=r"c_{ij} = \hat{\mathbf{b}}_i \cdot \hat{\mathbf{e}}_j = \cos \gamma_{ij},\ \gamma_{ij} = "
                            r"\angle(\hat{\mathbf{b}}_i, \hat{\mathbf{e}}_j)"))
    out.append(_F("eq351-353", "coordinate transformations alpha = C^T beta, beta = C alpha, C^T = C^-1", r351, TOL_ALG,
                  det, ("eq348", "eq349", "eq350", "eq351", "eq352", "eq353")))
    out.append(_F("eq355-356", "C(a, phi) of eq. 356 vs scipy (right-handed body rotation phi about a)", r356, TOL_ALG,
                  det + f"; the check's own Rodrigues helper matches scipy to {r_rod:.1e}", ("eq355", "eq356")))
    out.append(_F("eq357-358", "phi and a recovered from C", r357, 1e-7, det + " (phi < pi)", ("eq357", "eq358")))
    out.append(_F("eq364-366", "quaternion of (a, phi) and C(q) of eq. 366 vs scipy", r366, TOL_ALG, det,
                  ("eq364", "eq365", "eq366")))
    out.append(_F("eq367-368", "q from C (eqs. 367-368) vs scipy", r368, 1e-8,
                  det + "; residual weighted by |q0| (eq. 368 divides by 4 q0: rounding ~eps/|q0|)",
                  ("eq367", "eq368")))
    # kinematics: 354, 225/369-371, 359-362 along scipy rotations R(t) = R0 exp(omega^x t).  scipy's
    # Rotation has no derivatives, so the rates are differenced with the 4th-order central stencil
    # (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h, h = 1e-3: truncation ~h^4 |omega|^5 ~ 1e-14 and
    # rounding ~1e-16 / h ~ 1e-13, both >= 10^4 below the tolerances (the 2nd-order stencil with
    # h = 1e-5 had rounding 1e-11 and a margin under 100).
    r354 = r369 = r371 = r359 = r362 = r225 = 0.0
    dt = 1e-3

    def d4(fun):
        return (fun(-2) - 8 * fun(-1) + 8 * fun(1) - fun(2)) / (12 * dt)

    def qof(R, ref):
        s = R.as_quat()
        q = np.concatenate([[s[3]], s[:3]])
        return q if q @ ref >= 0 else -q

    def axang(R):
        rv = R.as_rotvec()
        ph = float(np.linalg.norm(rv))
        return rv / ph, ph

    for _ in range(5 * cfg.samples):
        R0 = Rotation.random(random_state=rng)
        w = rng.normal(size=3) * 0.5
        Rt = lambda k, R0=R0, w=w: R0 * Rotation.from_rotvec(w * (k * dt))  # noqa: E731
        Cd = d4(lambda k: Rt(k).as_matrix().T)
        r354 = max(r354, rel_residual(SA.eq_354(w, R0.as_matrix().T), Cd))
        q0 = qof(R0, np.array([1.0, 0, 0, 0]))
        qd = d4(lambda k: qof(Rt(k), q0))
        r369 = max(r369, rel_residual(SA.eq_369_370(q0, w), qd))
        r225 = max(r225, rel_residual(S5.eq_225_226(q0, w), qd))
        r371 = max(r371, rel_residual(SA.eq_371(q0, qd[1:]), w))
        # eigenaxis parameters along the same motion
        a0, p0 = axang(R0)
        ad, pd = d4(lambda k: axang(Rt(k))[0]), d4(lambda k: axang(Rt(k))[1])
        r359 = max(r359, rel_residual(SA.eq_359(a0, ad, p0, pd), w))
        phd, adot = SA.eq_361_362(a0, p0, w)
        r362 = max(r362, abs(phd - pd) / np.linalg.norm(w), rel_residual(adot, ad))
    det = (f"{5 * cfg.samples} random attitudes and rates; R(t) = R0 exp(omega^x t), rates by the 4th-order "
           f"central stencil, h = {dt:g}")
    out.append(_F("eq354", "C_dot = -omega^x C (omega in body components)", r354, 1e-8, det, ("eq354",)))
    out.append(_F("eq225-226", "q_dot = 1/2 G(q) omega (eq. 62 matrix) vs scipy kinematics", r225, 1e-8, det,
                  ("eq225", "eq226")))
    out.append(_F("eq369-371", "quaternion rates (369-370) and their inverse (371) vs scipy kinematics",
                  max(r369, r371), 1e-8, det, ("eq369", "eq370", "eq371")))
    out.append(_F("eq359-360", "omega from eigenaxis rates (eq. 359, reading sin(phi) a_dot)", r359, 1e-7, det,
                  ("eq359", "eq360")))
    out.append(_F("eq361-362", "eigenaxis rates from omega (eqs. 361-362)", r362, 1e-7, det, ("eq361", "eq362")))
    out.extend(_c_appA5(cfg))
    return out


def _c_appA5(cfg):
    """Point-mass rigid bodies: eqs. 372-383.

    The motion is R(t) = R0 exp(th1(t) k1^x) exp(th2(t) k2^x) (two rotations about fixed,
    different axes with quadratic angles: omega and omega_dot not parallel) and a quadratic
    origin path, so every velocity and acceleration is exact (product rule on the two
    exponentials, no differencing); particle sums give the reference p, h, their rates and T."""
    from scipy.linalg import expm
    from scipy.spatial.transform import Rotation

    out = []
    rng = cfg.rng("appA5")
    r374 = r377 = r380 = r381 = r383 = r380h = 0.0
    ev380 = {}
    vee = lambda W: np.array([W[2, 1], W[0, 2], W[1, 0]])  # noqa: E731
    for _ in range(5 * cfg.samples):
        K = 6
        m = rng.uniform(0.5, 2, K)
        rho0 = rng.normal(size=(K, 3))              # positions in the body frame, origin O (not the mass centre)
        k1, k2 = _unit(rng.normal(size=3)), _unit(rng.normal(size=3))
        th = rng.normal(size=2)                     # angles at t = 0
        thd, thdd = rng.normal(size=2) * 0.4, rng.normal(size=2) * 0.2
        rO, vO, aO = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3) * 0.3
        R0 = Rotation.random(random_state=rng).as_matrix()
        K1, K2 = _skew(k1), _skew(k2)
        E1, E2 = expm(th[0] * K1), expm(th[1] * K2)
        # R = R0 E1 E2, E_i' = th_i' K_i E_i, E_i'' = (th_i'' K_i + th_i'^2 K_i^2) E_i
        E1d, E2d = thd[0] * K1 @ E1, thd[1] * K2 @ E2
        E1dd, E2dd = (thdd[0] * K1 + thd[0] ** 2 * K1 @ K1) @ E1, (thdd[1] * K2 + thd[1] ** 2 * K2 @ K2) @ E2
        Rm = R0 @ E1 @ E2
        Rd = R0 @ (E1d @ E2 + E1 @ E2d)
        Rdd = R0 @ (E1dd @ E2 + 2 * E1d @ E2d + E1 @ E2dd)
        w_b = vee(Rm.T @ Rd)                        # body rate: R^T R_dot = omega^x
        pos, vel, acc = rO + rho0 @ Rm.T, vO + rho0 @ Rd.T, aO + rho0 @ Rdd.T
        c_b, J_b = SA.eq_372_373(m, rho0)
        M = m.sum()
        p_true = (m[:, None] * vel).sum(0)
        h_true = (m[:, None] * np.cross(pos - rO, vel)).sum(0)
        p_pr, h_pr = SA.eq_374_375(M, Rm.T @ vO, w_b, c_b, J_b)
        r374 = max(r374, rel_residual(p_pr, Rm.T @ p_true), rel_residual(h_pr, Rm.T @ h_true))
        # forces on each particle f_k = m_k a_k
        f_tot = (m[:, None] * acc).sum(0)
        g_O = (np.cross(pos - rO, m[:, None] * acc)).sum(0)
        hdot = (m[:, None] * (np.cross(vel - vO, vel) + np.cross(pos - rO, acc))).sum(0)
        r377 = max(r377, rel_residual(SA.eq_377(vO, p_true, g_O), hdot))
        # body-frame component rates (381, 382): d/dt (R^T a) = R_dot^T a + R^T a_dot
        pbdot = Rd.T @ p_true + Rm.T @ f_tot
        hbdot = Rd.T @ h_true + Rm.T @ hdot
        r381 = max(r381, rel_residual(SA.eq_381(w_b, Rm.T @ p_true, Rm.T @ f_tot), pbdot),
                   rel_residual(SA.eq_382(w_b, Rm.T @ h_true, Rm.T @ vO, Rm.T @ p_true, Rm.T @ g_O), hbdot))
        # mass centre: d h_c/dt = g_c, while dp/dt = f (eq. 380 prints p_dot = g_c)
        rc = (m[:, None] * pos).sum(0) / M
        vc = p_true / M
        hcdot = (m[:, None] * (np.cross(vel - vc, vel) + np.cross(pos - rc, acc))).sum(0)
        g_c = (np.cross(pos - rc, m[:, None] * acc)).sum(0)
        rr = rel_residual(f_tot, SA.eq_380(g_c))
        r380h = max(r380h, rel_residual(hcdot, g_c))
        if rr > r380:
            r380, ev380 = rr, {"p_dot": f_tot.tolist(), "g_c": g_c.tolist(), "h_c_dot": hcdot.tolist()}
        # kinetic energy
        T_true = 0.5 * float((m * (vel ** 2).sum(1)).sum())
        r383 = max(r383, abs(SA.eq_383(w_b, J_b, M, Rm.T @ vO, c_b) - T_true) / T_true)
    det = (f"{5 * cfg.samples} random 6-particle bodies in general motion (origin O not at the mass centre), "
           f"velocities and accelerations exact")
    out.append(_F("eq372-375", "c, J, p = m v0 + omega x c, h0 = c x v0 + J omega vs particle sums", r374, 1e-8, det,
                  ("eq372", "eq373", "eq374", "eq375")))
    out.append(_F("eq376-377", "h0_dot = -v0 x p + g0 vs the rate of the particle angular momentum", r377, 1e-6, det,
                  ("eq376", "eq377")))
    out.append(_F("eq380", "mass-centre form of eq. 377", r380, 1e-6,
                  det + f"; the printed left side p_dot equals f, not g_c; h_c_dot = g_c holds to {r380h:.1e}",
                  ("eq380",), corrected=r"\dot{\vec{h}}_c = \vec{g}_c", evidence=ev380))
    out.append(_F("eq381-382", "body-frame component rates of p and h0", r381, 1e-6, det, ("eq381", "eq382")))
    out.append(_F("eq383", "T = 1/2 omega^T I omega + 1/2 m v^T v + omega^T c^x v vs particle sum", r383, 1e-8, det,
                  ("eq383",)))
    return out


# ============================================================================ Appendices B-D (equations)

def _c_appBCD(cfg):
    from scipy.integrate import solve_ivp

    out = []
    rng = cfg.rng("appB")
    r387 = r388 = 0.0
    Pm = plant("mw")                      # constant J (eq. 387 assumes it)
    for _ in range(cfg.samples):
        x, u = Pm.state(rng, w=0.2), Pm.rand_u(rng)
        J, w, hc = Pm.J_print(x), Pm.omega(x), Pm.hc_print(x)
        wd, hcd = Pm.ddt(Pm.omega, x, u), Pm.ddt(Pm.hc_print, x, u)
        r387 = max(r387, float(np.linalg.norm(SA.eq_387(J, w, wd, hc, hcd))) / float(np.linalg.norm(J @ wd)))
        a = _unit(rng.normal(size=3))
        pd, pdd = rng.normal(), rng.normal()
        A = rng.normal(size=(3, 3))
        Jr = A @ A.T + 3 * np.eye(3)
        # 387 with omega = phi_dot a, omega_dot = phi_ddot a (eqs. 384-385), solved for h_c_dot
        hcd = -Jr @ (pdd * a) - np.cross(pd * a, Jr @ (pd * a) + hc)
        r388 = max(r388, rel_residual(SA.eq_388(a, pd, pdd, Jr, hc), hcd),
                   rel_residual(SA.eq_390(a, pd, pdd, Jr, hc), hcd))
        v = rng.normal(size=3)
        m1, m2 = SA.eq_389(hc, v)
        r388 = max(r388, rel_residual(m1, m2), abs(float(m1 @ hc)) / (np.linalg.norm(m1) * np.linalg.norm(hc)))
    out.append(_F("eq384-390", "eigenaxis rotation: cluster rate needed (387-390)", max(r387, r388), TOL_RATE,
                  f"eq. 387 on {cfg.samples} MW-model states x random g_w (constant J; omega_dot, h_c_dot measured "
                  f"along rhs); 388-390 by substituting 384-385 for random J, h_c, axis, rates",
                  ("eq386", "eq387", "eq388", "eq389", "eq390")))
    # Appendix C: 392-393 geometry, 395 min norm, 399-400 vs differences along the flow
    rng = cfg.rng("appC")
    # geometry realising eq. 393: columns of -A_t(delta) = [s1, c1, 0], [c2, 0, s2], [0, s3, c3]
    a_s0 = np.array([[-1.0, 0, 0], [0, 0, -1.0], [0, -1.0, 0]]).T
    a_t0 = np.array([[0, -1.0, 0], [-1.0, 0, 0], [0, 0, -1.0]]).T
    a_g = np.column_stack([np.cross(a_t0[:, j], a_s0[:, j]) for j in range(3)])
    r393 = 0.0
    for _ in range(10 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, 3)
        A_s, A_t = _axes_from(a_s0, a_g, d)
        r393 = max(r393, rel_residual(SA.eq_393(d), -A_t), rel_residual(SA.eq_392(a_t0, a_s0, d), -A_t))
    out.append(_F("eq392-393", "a 3-CMG geometry with D = -A_t equal to eq. 393 exists", r393, TOL_ALG,
                  "a_s0 = (-e1, -e3, -e2), a_t0 = (-e2, -e1, -e3), a_g = a_t0 x a_s0 = (-e3, -e2, -e1); axes rotated "
                  f"about a_g; {10 * cfg.samples} random delta", ("eq392", "eq393")))
    r395 = r400 = 0.0
    for _ in range(20 * cfg.samples):
        d1, d2, l = rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi, math.pi), rng.normal()
        dd = SA.eq_395(d1, d2, l)
        dvec = np.array([math.sin(d1), math.cos(d2)])
        r395 = max(r395, rel_residual(dd, np.linalg.pinv(dvec[None, :]) @ [l]))
        mdot = float(complex_step(lambda y: SA.eq_396(y[0], y[1]), [d1, d2], dd))   # exact rate along the flow
        r400 = max(r400, abs(SA.eq_399(d1, d2, l) - mdot) / (abs(mdot) + abs(l)),
                   abs(SA.eq_400(d1, d2, l) - mdot) / (abs(mdot) + abs(l)))
    out.append(_F("eq394-395", "minimum-norm rates of the 1 x 2 problem", r395, TOL_ALG, f"{20 * cfg.samples} samples",
                  ("eq394", "eq395")))
    out.append(_F("eq396-400", "m_dot along the pseudoinverse flow (399, 400) vs differences of m (396)", r400, 1e-7,
                  f"{20 * cfg.samples} samples", ("eq396", "eq398", "eq399", "eq400")))
    # the set 397 is the zero set of m
    z = max(SA.eq_396(a, b) for a, b in SA.EQ397)
    out.append(_F("eq397", "the four printed points are zeros of m (and m = 0 only there, mod 2 pi)", z, 1e-15,
                  "m = sin^2 d1 + cos^2 d2 = 0 iff sin d1 = 0 and cos d2 = 0", ("eq397",)))
    # Appendix D: 401-408
    a_s0 = SA.EQ401_A_s0
    a_g = SA.EQ402_A_g
    a_t0 = np.column_stack([np.cross(a_s0[:, j], a_g[:, j]) for j in range(3)])
    rd = rel_residual(SA.EQ403_A_t0, a_t0)
    for _ in range(10 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, 3)
        A_s, _ = _axes_from(a_s0, a_g, d)
        hc = A_s @ np.ones(3)
        rd = max(rd, rel_residual(SA.eq_405(d), hc), rel_residual(SA.eq_404(A_s, np.ones(3)), hc),
                 abs(SA.eq_406(d) - hc @ hc) / 3)
        g = np.array([(SA.eq_406(d + e) - SA.eq_406(d - e)) / 2e-6 for e in np.eye(3) * 1e-6])
        # eq. 408 residuals (left - right) are 1/2 dh^2/ddelta_i (same zero set)
        rd = max(rd, float(np.max(np.abs(2 * SA.eq_408(d) - g))) / 4)
    out.append(_F("eq401-408", "orthogonal 3-CMG cluster: A_t0 (403), h (404-405), h^2 (406), stationarity (408)", rd,
                  1e-7, f"A_t0 = A_s0 x A_g column by column; {10 * cfg.samples} random delta; eq. 408 residual "
                        f"(left - right) = 1/2 dh^2/ddelta_i", ("eq401", "eq402", "eq403", "eq405", "eq406", "eq408")))
    return out


# ============================================================================ entry point

_CHECKS = (_c_210_220, _c_221_235, _c_236_246, _c_247_271, _c_283_311, _c_312_319, _c_ch6, _c_appA, _c_appBCD)


def checks(ctx=None) -> list[Finding]:
    cfg = _Cfg(ctx)
    out: list[Finding] = []
    for fn in _CHECKS:
        try:
            out.extend(fn(cfg))
        except Exception as e:  # a broken check is reported, never hidden
            out.append(Finding(f"check-error:{fn.__name__}", "equation", f"check {fn.__name__} failed to run",
                               "not-checked", None, f"{type(e).__name__}: {e}\n{traceback.format_exc(limit=3)}"))
    return out
