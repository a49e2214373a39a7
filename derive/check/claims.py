"""Check: the claims and inequalities of Chapters 5-6 and Appendices B-D, by counterexample search.

Every claim is attacked, never restated: random sampling (near and away from the special
sets) and then local optimisation (scipy.optimize) of the claim's margin, with the budget
stated in the finding's ``detail``.  ``agrees`` means no counterexample within that budget;
``disagrees`` comes with the counterexample in ``evidence`` and the corrected statement in
``corrected``.  Tables are checked for internal consistency (kind ``table``).

The dynamics used for counterexamples are those of :mod:`flexmex.derive.model` (through the plants of
:mod:`flexmex.derive.check.equations_ch5`); the printed forms come from :mod:`flexmex.derive.seed`.

``checks(ctx)``: ``ctx.samples`` (default 8) scales every budget, ``ctx.seed`` (default 1997).
"""
from __future__ import annotations

import math
import traceback
from pathlib import Path

import numpy as np

from .equations_ch5 import _Cfg, _axes_from, _beta_roots, _fe_cantilever, _pyramid_geometry, _rand_D, \
    _rand_unit_q, _skew, _unit, plant
from .finding import Finding
from ..seed import appendix as SA
from ..seed import ch5 as S5
from ..seed import ch6 as S6

ROOT = Path(__file__).resolve().parents[2]


def _printed(keys):
    out = []
    for k in keys:
        for mod in (S5, S6, SA):
            if k in mod.PRINTED:
                out.append(mod.PRINTED[k])
                break
    return "; ".join(out)


def _C(fid, what, ok, residual, detail, keys=(), corrected="", evidence=None, kind="claim", tol=None,
       margin_note="") -> Finding:
    """A claim's finding.  With ``tol``: ``residual`` (>= 0) measures how far the claim is from
    failing or holding and the verdict must be residual <= tol (checked here, so the recorded
    margin is the one the verdict rests on).  Without: ``margin_note`` says why the verdict does
    not rest on a residual near a threshold (a symbolic or integer fact, a structural
    counterexample, a judgment threshold on an exactly computed quantity)."""
    if tol is not None and ok != (residual is not None and residual <= tol):
        raise AssertionError(f"{fid}: verdict {ok} disagrees with residual {residual} vs tolerance {tol}")
    if tol is None and not margin_note:
        raise AssertionError(f"{fid}: a claim needs a tolerance or a margin_note")
    return Finding(fid, kind, what, "agrees" if ok else "disagrees", None if residual is None else float(residual),
                   detail, "" if ok else corrected, _printed(keys), evidence or {}, tolerance=tol,
                   margin_note=margin_note)


def _tolist(a):
    return np.asarray(a, float).tolist()


# ============================================================================ SR vs SDA (269-271)

def _errs(D, l, alpha):
    U, s, Vt = np.linalg.svd(D)
    e_sr = np.linalg.norm(l - D @ S5.eq_249(D, l, alpha))
    e_sda = np.linalg.norm(l - D @ S5.eq_262_263_sda(D, l, alpha))
    return s, e_sr, e_sda


def _margins(D, l, alpha):
    """Margins of eqs. 269-271 relative to ||l_r||, each shifted by the floating-point noise of
    evaluating the printed laws (the SR normal-equation solve has condition ~S11^2/(S33^2+alpha)),
    so that a negative value is a genuine violation."""
    return {k: v + noise for k, (v, noise) in _raw_margins(D, l, alpha).items()}


def _raw_margins(D, l, alpha):
    """(margin without the noise credit, the noise credit) of eqs. 269-271."""
    s, e_sr, e_sda = _errs(D, l, alpha)
    nl = np.linalg.norm(l)
    lo, hi = S5.eq_269(s, alpha)
    _, hi0 = S5.eq_270(s, alpha)
    noise = 1e-13 + 2e-15 * (s[0] ** 2 + alpha) / (s[2] ** 2 + alpha) + 2e-15 * s[0] / max(s[1], 1e-300)
    raw = {"271": (e_sr - e_sda) / nl, "269lo": e_sr / nl - lo, "269hi": hi - e_sr / nl, "270lo": e_sda / nl,
           "270hi": hi0 - e_sda / nl}
    return {k: (v, noise) for k, v in raw.items()}


def _c_269_271(cfg):
    from scipy.optimize import minimize

    rng = cfg.rng("claim271")
    n_rand = 30 * cfg.samples
    worst = {k: (np.inf, None) for k in ("271", "269lo", "269hi", "270lo", "270hi")}
    viol = {k: 0.0 for k in worst}     # max violation / (noise credit + 1e-12): the claim's residual

    def upd(D, l, a):
        for k, (raw, noise) in _raw_margins(D, l, a).items():
            v = raw + noise
            viol[k] = max(viol[k], max(0.0, -raw) / (noise + 1e-12))
            if v < worst[k][0]:
                worst[k] = (v, {"D": _tolist(D), "l_r": _tolist(l), "alpha": a})

    # random: generic, nearly singular, exactly singular, CMG pyramid Jacobians, l_r along special directions
    geo = _pyramid_geometry()
    a_s0 = np.column_stack([g[0] for g in geo])
    a_g = np.column_stack([g[1] for g in geo])
    for i in range(n_rand):
        kind = i % 4
        if kind == 3:
            d = rng.uniform(-math.pi, math.pi, 4)
            D = -_axes_from(a_s0, a_g, d)[1] * 1.8
        else:
            D = _rand_D(rng, near=(kind >= 1))
            if kind == 2:
                U, s, Vt = np.linalg.svd(D)
                s[2] = 0.0
                S = np.zeros(D.shape)
                S[:, :3] = np.diag(s)
                D = U @ S @ Vt
        U = np.linalg.svd(D)[0]
        l = rng.normal(size=3)
        if i % 5 == 0:
            l = U[:, 2] + 1e-3 * rng.normal(size=3)
        elif i % 5 == 1:
            l = U[:, 0]
        a = 10 ** rng.uniform(-6, 1)
        upd(D, l, a)
    # optimisation of each margin from the worst random points and fresh starts
    n_opt = max(1, cfg.samples // 4)
    for key in worst:
        for k in range(n_opt):
            if k == 0 and worst[key][1] is not None:
                ev = worst[key][1]
                x0 = np.concatenate([np.ravel(ev["D"])[:12] if np.size(ev["D"]) >= 12 else
                                     np.pad(np.ravel(ev["D"]), (0, 12 - np.size(ev["D"]))), ev["l_r"],
                                     [math.log10(ev["alpha"])]])
            else:
                x0 = np.concatenate([_rand_D(rng, N=4, near=bool(k % 2)).ravel(), rng.normal(size=3),
                                     [rng.uniform(-4, 0)]])

            def f(x, key=key):
                D = x[:12].reshape(3, 4)
                l = x[12:15]
                if np.linalg.norm(l) < 1e-9 or np.linalg.svd(D, compute_uv=False)[1] < 1e-9:
                    return 1.0
                return _margins(D, l, 10 ** np.clip(x[15], -8, 2))[key]

            res = minimize(f, x0, method="Nelder-Mead", options=dict(maxiter=40 * cfg.samples + 100,
                                                                    xatol=1e-12, fatol=1e-14))
            D = res.x[:12].reshape(3, 4)
            if np.linalg.svd(D, compute_uv=False)[1] > 1e-9 and np.linalg.norm(res.x[12:15]) > 1e-9:
                upd(D, res.x[12:15], float(10 ** np.clip(res.x[15], -8, 2)))
    tol = -1e-12
    budget = (f"{n_rand} random (D, l_r, alpha): generic, nearly singular (S_33 1e-9..1e-3), exactly singular, "
              f"pyramid CMG Jacobians; l_r generic / near the singular direction / along U_1; alpha 1e-6..10; then "
              f"{n_opt} Nelder-Mead minimisation(s) of each margin over (D in R^3x4, l_r, log alpha); margins "
              f"relative to ||l_r|| and credited with the floating-point noise of the printed laws "
              f"(1e-13 + 2e-15 (S11^2+alpha)/(S33^2+alpha)); a negative margin is a violation; residual: the "
              f"largest violation before the credit, in units of (credit + 1e-12); tol 1")
    out = []
    m = worst["271"]
    out.append(_C("claim-eq271", "SDA torque error never exceeds SR torque error at the same state and alpha",
                  m[0] >= tol, viol["271"], budget + f"; min margin ||e_SR|| - ||e_SDA|| = {m[0]:.3g} (0 is reached for "
                                           f"l_r along U_3, where both laws err equally)", ("eq271",),
                  evidence=m[1], tol=1.0))
    lo, hi = worst["269lo"], worst["269hi"]
    out.append(_C("claim-eq269", "SR relative error lies in [alpha/(S11^2+alpha), alpha/(S33^2+alpha)]",
                  min(lo[0], hi[0]) >= tol, max(viol["269lo"], viol["269hi"]),
                  budget + f"; min lower margin {lo[0]:.3g}, min upper margin {hi[0]:.3g}", ("eq269",),
                  evidence={"lower": lo[1], "upper": hi[1]}, tol=1.0))
    lo, hi = worst["270lo"], worst["270hi"]
    out.append(_C("claim-eq270", "SDA relative error lies in [0, alpha/(S33^2+alpha)]", min(lo[0], hi[0]) >= tol,
                  max(viol["270lo"], viol["270hi"]), budget + f"; min upper margin {hi[0]:.3g}", ("eq270",),
                  evidence={"upper": hi[1]}, tol=1.0))
    return out


# ============================================================================ avoidance parameter (272-282)

def _c_272_282(cfg):
    from scipy.optimize import minimize

    out = []
    rng = cfg.rng("claim279")
    n_geo = cfg.samples // 2 + 1
    worst = np.inf
    ev = {}
    best_pyr = 0.0
    best_orth = 0.0

    def sigma33(a_s0, a_g, d, h):
        A_t = _axes_from(a_s0, a_g, d)[1]
        s = np.linalg.svd(S5.eq_272(A_t, np.full(a_s0.shape[1], h)), compute_uv=False)
        return S5.eq_280(s[2], a_s0.shape[1], h), s

    geos = []
    geo = _pyramid_geometry()
    geos.append(("pyramid", np.column_stack([g[0] for g in geo]), np.column_stack([g[1] for g in geo])))
    geos.append(("orthogonal", SA.EQ401_A_s0.copy(), SA.EQ402_A_g.copy()))
    for _ in range(n_geo):
        N = int(rng.integers(3, 7))
        ag = np.column_stack([_unit(rng.normal(size=3)) for _ in range(N)])
        as0 = np.column_stack([_unit(np.cross(ag[:, j], rng.normal(size=3))) for j in range(N)])
        geos.append(("random", as0, ag))
    for name, as0, ag in geos:
        N = as0.shape[1]
        h = float(rng.uniform(0.5, 5.0))
        for k in range(2):
            d0 = rng.uniform(-math.pi, math.pi, N)
            res = minimize(lambda d: -sigma33(as0, ag, d, h)[0], d0, method="Nelder-Mead",
                           options=dict(maxiter=100 * N, xatol=1e-10, fatol=1e-13))
            sg, s = sigma33(as0, ag, res.x, h)
            margin = 1.0 - sg                      # eq. 281 upper, equivalently eq. 279
            if name == "pyramid":
                best_pyr = max(best_pyr, sg)
            if name == "orthogonal":
                best_orth = max(best_orth, sg)
            if margin < worst:
                worst, ev = margin, {"geometry": name, "N": N, "delta": _tolist(res.x), "sigma33": sg,
                                     "S": _tolist(s), "sum_S2_over_N_h2": float(np.sum(s ** 2) / (N * h * h))}
    out.append(_C("claim-eq279-281", "S_33 <= sqrt(N/3) h_swr, i.e. 0 <= sigma_33 <= 1 (D = -A_t diag(h_swr))",
                  worst >= -1e-12, max(0.0, -worst),
                  f"{len(geos)} cluster geometries (4-CMG pyramid, orthogonal 3-CMG, {n_geo} random with N = 3..6), "
                  f"2 Nelder-Mead maximisations of sigma_33 over the gimbal angles each; largest sigma_33 found "
                  f"{1 - worst:.6f} (pyramid {best_pyr:.6f}, orthogonal {best_orth:.6f}: the bound is attained "
                  f"where A_t diag(h_swr) has equal singular values); residual: excess of sigma_33 over 1",
                  ("eq279", "eq280", "eq281"), evidence=ev, tol=1e-12))
    # size independence of sigma_33 and the units of det(D D^T)
    D = -_axes_from(geos[0][1], geos[0][2], rng.uniform(-math.pi, math.pi, 4))[1] * 1.8
    lam = 10.0
    r_sig = abs(np.linalg.svd(lam * D, compute_uv=False)[2] / (lam * 1.8) - np.linalg.svd(D, compute_uv=False)[2] / 1.8)
    out.append(_C("claim-eq280-282-scale", "sigma_33 (and alpha of eq. 282 at fixed alpha_0) is independent of the "
                                           "cluster's momentum scale", r_sig < 1e-12, r_sig,
                  "scaling h_swr by 10 leaves S_33/h_swr unchanged (to the printed residual)", ("eq280", "eq282"),
                  tol=1e-12))
    det1, det2 = np.linalg.det(D @ D.T), np.linalg.det((lam * D) @ (lam * D).T)
    expo = math.log(det2 / det1) / math.log(lam)
    out.append(_C("claim-sec534-det-units", "'det(D D^T) has units of angular momentum squared' (Sec. 5.3.4)",
                  abs(expo - 2) < 1e-9, abs(expo - 2),
                  f"scaling D (units of angular momentum, N m s) by {lam:g} scales det(D D^T) by {lam:g}^{expo:.6f}: "
                  f"for the 3 x N steering matrix det(D D^T) = S_11^2 S_22^2 S_33^2 has units (N m s)^6. The "
                  f"conclusion drawn (eq. 250 depends on the physical size) stands", ("eq250", "eq259"),
                  corrected=r"\det(\mathbf{D}\mathbf{D}^T) = \prod_{i=1}^3 S_{ii}^2 \ \text{has units of (angular "
                            r"momentum)}^6", evidence={"scale": lam, "det_ratio": det2 / det1}, tol=1e-9))
    # "roughly seven orders of magnitude" between the two terms of D (Sec. 5.3.4), Table 1 data
    t1 = S6.TABLE1
    I_t = np.array(t1["I_tw"]) + np.array(t1["I_tg"])
    I_s = np.array(t1["I_sw"]) + np.array(t1["I_sg"])
    h = np.array(t1["h_swr"])
    q0, qf = np.array(S6.TABLE3["q0"]), np.array(S6.TABLE3["qf"])
    ang = 2 * math.acos(min(1.0, abs(float(q0 @ qf))))
    w_min = ang / S6.QUOTED["table3_maneuver_time_s"]
    ratios = []
    for _ in range(20 * cfg.samples):
        d = rng.uniform(-math.pi, math.pi, 4)
        A_s, A_t = _axes_from(geos[0][1], geos[0][2], d)
        w = _unit(rng.normal(size=3)) * w_min
        D1 = -A_t @ np.diag(h)
        D2 = S5.eq_242(A_s, A_t, h, w, np.zeros(3), I_t, I_s) - D1
        ratios.append(np.linalg.norm(D1) / np.linalg.norm(D2))
    rmax = float(np.max(ratios))
    w7 = w_min * rmax / 1e7
    out.append(_C("claim-sec534-seven-orders", "the first term of D (eq. 242) exceeds the second by roughly seven "
                                               "orders of magnitude for the Sec. 5.4 model and maneuvers",
                  math.log10(rmax) > 6.0, math.log10(rmax) - 7.0,
                  f"Table 1 inertias (I_t - I_s = {I_t[0] - I_s[0]:.3g} kg m^2), pyramid of Table 1. The Table 3 "
                  f"maneuver turns {math.degrees(ang):.1f} deg in about {S6.QUOTED['table3_maneuver_time_s']:g} s, "
                  f"so |omega| reaches at least {w_min:.4f} rad/s; there the Frobenius-norm ratio of the two terms is "
                  f"at most {rmax:.3g} over {20 * cfg.samples} random gimbal angles and rate directions (for the "
                  f"magic-angle pyramid it is independent of both: 3.6/(0.005 sqrt(8/3) |omega|)). Seven orders "
                  f"would need |omega| <= {w7:.2e} rad/s, i.e. more than {ang / w7 / 3600:.0f} h for that turn",
                  ("eq242", "eq272"),
                  corrected=r"\|\mathbf{A}_t\text{diag}(\mathbf{h}_{swr})\|_F / \|\tfrac12[\dots](\mathbf{I}_t-\mathbf{I}_s)"
                            r"\|_F \approx 441\,\text{s}^{-1}/\|\boldsymbol{\omega}+\boldsymbol{\omega}_f\| \approx 10^4 "
                            r"\text{ (four orders) at the rates of the Sec. 5.4 maneuvers}",
                  evidence={"omega_rad_s": w_min, "max_ratio": rmax}, margin_note="an order-of-magnitude claim decided in decades on exactly computed norms: the ratio is 10^4.0 against the claimed 10^7 (threshold 10^6); rounding cannot move a ratio of norms by a factor of 100"))
    return out


# ============================================================================ Lyapunov law: equilibria, K1 = 0

def _mw_closed_loop(P, K1, k0, q_f, k2=0.0):
    """Closed loop of the MW plant under law 234 (+ the eq. 315 term when k2 > 0); the map
    g_w -> d h_c/dt is measured once (it is constant for momentum wheels)."""
    x0 = P.state(np.random.default_rng(1), q=q_f, omega=np.zeros(3), wsr=np.array([144.0, 144.0, 144.0]))
    b = P.ddt(P.hc_print, x0, P.u(g_w=np.zeros(P.N)))
    M = np.column_stack([P.ddt(P.hc_print, x0, P.u(g_w=np.eye(P.N)[k])) - b for k in range(P.N)])
    Minv = np.linalg.inv(M)

    def field(x):
        w, q, hc = P.omega(x), P.q(x), P.hc_print(x)
        target = S5.eq_234(K1, w, k0, q_f, q, P.J_print(x), hc)
        if k2:
            target = target + S5.eq_315(k2, P.h(x), hc)
        return P.f(x, P.u(g_w=Minv @ target))

    return field, float(np.linalg.norm(b))


def _c_lyapunov(cfg):
    from scipy.integrate import solve_ivp
    from scipy.linalg import eig

    out = []
    P = plant("mw")
    k0 = 0.35
    q_f = _unit([0.9, 0.1, -0.3, 0.2])
    J0 = P.J_print(P.state(np.random.default_rng(0), q=q_f, omega=np.zeros(3)))
    K1 = S5.eq_233(J0, k0)
    field, b0 = _mw_closed_loop(P, K1, k0, q_f)
    # q = -q_f: an equilibrium of the closed loop with V = 4 k0
    x_m = P.state(np.random.default_rng(2), q=-q_f, omega=np.zeros(3), wsr=np.array([144.0, 100.0, -80.0]))
    fx = field(x_m)
    n = len(x_m)
    A = np.zeros((n, n))
    for k in range(n):
        e = np.zeros(n)
        e[k] = 1e-6
        A[:, k] = (field(x_m + e) - field(x_m - e)) / 2e-6
    lam = eig(A, right=False)
    lam_max = float(np.max(lam.real))
    e1 = P.q(x_m) - q_f
    V = k0 * float(e1 @ e1)
    gq = S5.G(q_f).T @ (-q_f)
    out.append(_C("claim-eq232-gas", "with law 232, V_dot = 0 only at q = q_f (or q = 0), so the closed loop is "
                                     "globally asymptotically stable", False, float(np.linalg.norm(fx)),
                  f"G^T(q_f) q = 0 for q = -q_f as well (|G^T(q_f)(-q_f)| = {np.linalg.norm(gq):.1e}). In the MW "
                  f"model under law 234 the state q = -q_f, omega = 0 is an equilibrium (|x_dot| = "
                  f"{np.linalg.norm(fx):.1e}) with V = {V:.3f} = 4 k0 > 0, the maximum of V; its linearisation has an "
                  f"eigenvalue with real part {lam_max:.3g} > 0 (unstable). The same physical attitude as q_f, so the "
                  f"attitude converges from almost every start, but not globally in quaternion space",
                  ("eq232", "eq234"),
                  corrected=r"\mathbf{G}^T(\mathbf{q}_f)\mathbf{q} = \mathbf{0} \iff \mathbf{q} = \pm\mathbf{q}_f; "
                            r"\mathbf{q} = -\mathbf{q}_f,\ \boldsymbol{\omega} = \mathbf{0} \text{ is a second (unstable) "
                            r"equilibrium: almost-global, not global, asymptotic stability}",
                  evidence={"q": _tolist(-q_f), "q_f": _tolist(q_f), "x_dot_norm": float(np.linalg.norm(fx)),
                            "V": V, "max_real_eig": lam_max}, margin_note="counterexample by construction: q = -q_f is an exact equilibrium (|x_dot| is rounding of an exact 0) with V = 4 k0 and an unstable eigenvalue of order 0.1; no threshold is involved"))
    # K1 = 0: "will drive q -> q_f ... generally causing an overshoot"
    field0, _ = _mw_closed_loop(P, np.zeros((3, 3)), 1.0, q_f)
    q0 = _unit([0.5, 0.5, 0.5, 0.5])
    x0 = P.state(np.random.default_rng(3), q=q0, omega=np.zeros(3), wsr=np.array([144.0, 144.0, 144.0]))
    T = 20.0 * max(1, cfg.samples // 4)
    sol = solve_ivp(lambda t, x: field0(x), (0, T), x0, rtol=1e-9, atol=1e-11, dense_output=True)
    ts = np.linspace(0, T, 400)
    Vs, dists = [], []
    for t in ts:
        x = sol.sol(t)
        e1 = P.q(x) - q_f
        e2 = P.omega(x)
        Vs.append(1.0 * float(e1 @ e1) + 0.5 * float(e2 @ P.J_print(x) @ e2))
        dists.append(float(np.linalg.norm(e1)))
    Vs = np.array(Vs)
    drift = float(np.max(np.abs(Vs - Vs[0])) / Vs[0])
    late = float(np.max(dists[len(dists) // 2:]))
    out.append(_C("claim-sec52-K1-zero", "with K1 = 0 and k0 != 0 the law drives q -> q_f (with overshoot)", late <= 1e-3,
                  late, f"MW model, law 234 with K1 = 0, k0 = 1, q0 = [0.5, 0.5, 0.5, 0.5], rest, integrated {T:g} s: "
                        f"V stays at {Vs[0]:.4f} (relative drift {drift:.1e}) -- V_dot = -e2^T K1 e2 = 0 -- and "
                        f"|q - q_f| still reaches {late:.3f} in the second half: the motion is an undamped "
                        f"oscillation, q never converges", ("eq232",),
                  corrected=r"\mathbf{K}_1 = \mathbf{0} \Rightarrow \dot V = 0: V \text{ is conserved and } \mathbf{q} "
                            r"\text{ oscillates about } \mathbf{q}_f \text{ without converging}",
                  evidence={"V0": float(Vs[0]), "V_drift": drift, "max_dist_second_half": late,
                            "min_dist": float(np.min(dists))}, tol=1e-3))
    return out


# ============================================================================ 236: all gimbal-rate terms on the left?

def _c_236(cfg):
    P = plant("cmg")
    rng = cfg.rng("claim236")
    worst = 0.0
    ev = {}
    for _ in range(cfg.samples):
        x = P.state(rng, w=0.05)
        A_s, A_t, A_g = P.axes(x)
        w = P.omega(x)
        J = P.J_print(x)

        def rhs_of(dd):
            hc = A_s @ P.h_swr + A_g @ (P.I_g * dd)
            return S5.eq_243(np.eye(3), w, np.zeros(3), 0.0, np.array([1.0, 0, 0, 0]), np.array([1.0, 0, 0, 0]), J,
                             np.zeros(3), hc)
        dd = P.delta_dot(x)
        Jac = np.column_stack([(rhs_of(dd + e) - rhs_of(dd - e)) / 2 for e in np.eye(P.N)])
        Dm = S5.eq_242(A_s, A_t, P.h_swr, w, np.zeros(3), P.I_t, P.I_s)
        D2 = Dm + A_t @ np.diag(P.h_swr)
        r = float(np.linalg.norm(Jac) / np.linalg.norm(D2))
        if r > worst:
            worst, ev = r, {"omega": _tolist(w), "dRHS_ddelta_dot": _tolist(Jac),
                            "minus_omega_x_A_g_I_g": _tolist(-_skew(w) @ A_g @ np.diag(P.I_g))}
    return [_C("claim-eq236-lhs", "eq. 236 has all gimbal-rate and gimbal-acceleration terms on the left side", worst <= 1e-3,
               worst, f"{cfg.samples} CMG states: the right side depends on delta_dot through h_c = A_s h_swr + "
                      f"A_g I_g delta_dot: d(rhs)/d(delta_dot) = -omega^x A_g I_g (evidence), as large as "
                      f"{worst:.2f} x the second (kept) term of D in eq. 242 for these inertias",
               ("eq236", "eq237", "eq242"),
               corrected=r"\mathbf{D}' = -\mathbf{A}_t\text{diag}(\mathbf{h}_{swr}) + \tfrac12[\dots](\mathbf{I}_t - "
                         r"\mathbf{I}_s) + \boldsymbol{\omega}^\times\mathbf{A}_g\mathbf{I}_g, \text{ with } "
                         r"\mathbf{h}_c \to \mathbf{A}_s\mathbf{h}_{swr} \text{ on the right of (237)}",
               evidence=ev, tol=1e-3)]


# ============================================================================ 320-324: SP-weighted stability

def _s_term(w, hc, J):
    """(omega^T h_c)(|J omega|^2 + 2 h_c^T J omega): -k2/|h_c|^2 times it is the extra V_dot of eq. 318."""
    Jw = J @ w
    return float(w @ hc) * float(Jw @ Jw + 2 * hc @ Jw)


def _c_320_324(cfg):
    from scipy.optimize import minimize

    out = []
    rng = cfg.rng("claim320")
    n = 150 * cfg.samples
    # (a) 323 => 320 PSD? search rank-one u v^T with u^T v >= 0 but a negative quadratic form
    worst_psd, ev_psd = np.inf, {}
    # (b) 324 => 323 ?
    worst_323 = np.inf
    # (c) 323/324 => the k2 term of V_dot has the stabilising sign?
    worst_s, ev_s = np.inf, {}
    Js = [np.diag(S6.TABLE1["I"])]
    for _ in range(n):
        if rng.random() < 0.5:
            J = Js[0]
        else:
            A = rng.normal(size=(3, 3))
            J = A @ A.T + np.eye(3) * rng.uniform(0.1, 3)
        hc = rng.normal(size=3) * rng.uniform(0.1, 10)
        w = rng.normal(size=3)
        w *= rng.uniform(0, 2) * np.linalg.norm(hc) / np.linalg.norm(J @ w)     # |J w| in [0, 2|h_c|]
        M = S5.eq_320(J, w, hc)
        ev_min = float(np.min(np.linalg.eigvalsh(0.5 * (M + M.T))))
        c323 = S5.eq_322_323(J, w, hc)
        scale = float(hc @ hc)
        if c323 >= 0 and ev_min / scale < worst_psd:
            worst_psd, ev_psd = ev_min / scale, {"J": _tolist(J), "omega": _tolist(w), "h_c": _tolist(hc),
                                                  "eq323": c323, "min_eig_sym": ev_min}
        if S5.eq_324(J, w, hc) >= 0:
            worst_323 = min(worst_323, c323 / scale)
            sv = _s_term(w, hc, J) / (np.linalg.norm(w) * np.linalg.norm(hc) * np.linalg.norm(J @ w) + 1e-300)
            if sv < worst_s:
                worst_s, ev_s = sv, {"J": _tolist(J), "omega": _tolist(w), "h_c": _tolist(hc),
                                     "s": _s_term(w, hc, J), "eq324_margin": S5.eq_324(J, w, hc)}
    # refine (b) by optimisation: minimise (J w + 2 h_c)^T h_c / |h_c|^2 subject to |J w| <= 2|h_c|
    J = Js[0]
    for _ in range(cfg.samples):
        hc = _unit(rng.normal(size=3)) * 5

        def f(z):
            w = z
            pen = max(0.0, np.linalg.norm(J @ w) - 2 * np.linalg.norm(hc))
            return S5.eq_322_323(J, w, hc) / float(hc @ hc) + 1e3 * pen
        res = minimize(f, rng.normal(size=3) * 0.05, method="Nelder-Mead", options=dict(maxiter=2000, fatol=1e-14))
        if S5.eq_324(J, res.x, hc) >= -1e-12:
            worst_323 = min(worst_323, S5.eq_322_323(J, res.x, hc) / float(hc @ hc))
    out.append(_C("claim-eq324-suff", "||J omega|| <= 2||h_c|| (324) implies (J omega + 2 h_c)^T h_c >= 0 (323)",
                  worst_323 >= -1e-12, max(0.0, -worst_323),
                  f"{n} random (J, h_c, omega) with |J omega| in [0, 2|h_c|] (half with the Table 1 inertia), plus "
                  f"{cfg.samples} constrained Nelder-Mead minimisations; min (J omega + 2h_c)^T h_c / |h_c|^2 = "
                  f"{worst_323:.3g} (0 at J omega = -2 h_c)", ("eq323", "eq324"), tol=1e-12))
    out.append(_C("claim-eq320-323", "(J omega + 2 h_c) h_c^T >= 0 (positive semidefinite) iff (J omega + 2 h_c)^T "
                                     "h_c >= 0", worst_psd >= -1e-12, max(0.0, -worst_psd),
                  f"{n} random samples: with eq. 323 satisfied, the symmetric part of the rank-one matrix u v^T has "
                  f"eigenvalue (u^T v - |u||v|)/2 < 0 unless u is a non-negative multiple of v; min found "
                  f"{worst_psd:.3g} |h_c|^2. Eigenvalues {{u^T v, 0, 0}} of a non-symmetric matrix say nothing about "
                  f"its quadratic form", ("eq320", "eq321", "eq322", "eq323"),
                  corrected=r"x^T(\mathbf{u}\mathbf{v}^T)x \geq 0\ \forall x \iff \mathbf{u} = c\,\mathbf{v},\ c \geq 0;"
                            r" \text{ what eq. 318 needs is } (\boldsymbol{\omega}^T\mathbf{h}_c)(\boldsymbol{\omega}^T"
                            r"\mathbf{J}^T\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c^T\mathbf{J}\boldsymbol{\omega})"
                            r" \geq 0", evidence=ev_psd, tol=1e-12))
    # (c) stability under 324: counterexample in the model (MW plant, its own J), V_dot > 0
    P = plant("mw")
    q_f = _unit([0.9, 0.1, -0.3, 0.2])
    x_ref = P.state(np.random.default_rng(0), q=q_f, omega=np.zeros(3))
    Jm = P.J_print(x_ref)
    k0 = 0.35
    K1 = S5.eq_233(Jm, k0)
    hmag = 7.2 * math.sqrt(3)                                   # Table 5 / 6 cluster norm
    # smallest k2 for which V_dot > 0 somewhere on (324): omega = r w_hat with r = r_max(w_hat) sigmoid(t),
    # r_max = 2|h_c|/|J w_hat|, so every candidate satisfies (324) strictly
    best = (np.inf, None)

    def unpack(z):
        wh, hh = _unit(z[:3]), _unit(z[3:6])
        r = 2 * hmag / np.linalg.norm(Jm @ wh) / (1 + math.exp(-np.clip(z[6], -30, 30)))
        return wh * r, hh * hmag

    def g(z):
        w, hc = unpack(z)
        s_ = _s_term(w, hc, Jm)
        if s_ >= 0:
            return 1e6 + s_
        return float(w @ K1 @ w) * hmag ** 2 / (-s_)          # k2 needed for V_dot > 0 at this state
    for _ in range(2 * cfg.samples):
        z0 = np.concatenate([rng.normal(size=6), [rng.normal() + 2]])
        res = minimize(g, z0, method="Nelder-Mead", options=dict(maxiter=1000, xatol=1e-10, fatol=1e-12))
        if res.fun < best[0]:
            best = (float(res.fun), res.x.copy())
    k2c, z = best
    w, hc = unpack(z)
    # verify in the model: state with this omega and h_c, law 316 (omega_f = 0) with k2 = 1.5 k2_crit
    k2 = 1.5 * k2c
    wsr = hc / P.I_sw - P.axes(x_ref)[0].T @ w                # h_swa = I_sw (a_s^T omega + omega_swr) = h_c
    x = P.state(np.random.default_rng(0), q=_unit(q_f + 0.05 * np.array([0.1, -0.2, 0.3, 0.1])), omega=w, wsr=wsr)
    field, _ = _mw_closed_loop(P, K1, k0, q_f, k2=k2)
    eps = 1e-5
    fx = field(x)

    def Vf(y):
        e1 = P.q(y) - q_f
        e2 = P.omega(y)
        return k0 * float(e1 @ e1) + 0.5 * float(e2 @ P.J_print(y) @ e2)
    vdot = (Vf(x + eps * fx) - Vf(x - eps * fx)) / (2 * eps)
    m324 = S5.eq_324(Jm, P.omega(x), P.hc_print(x))
    ok = not (vdot > 1e-8 and m324 >= 0)
    c_ang = math.degrees(math.acos(float(-_unit(w) @ _unit(hc))))
    k1j = 2 * float(np.min(np.diag(K1) / np.diag(Jm)))
    out.append(_C("claim-eq324-stability", "(324) guarantees closed-loop stability (V_dot <= 0) with the weighted law "
                                           "316 (any k2 >= 0)", ok, max(0.0, vdot) if m324 >= 0 else 0.0,
                  f"MW model (J = J_mw, Table 4 inertia), k0 = {k0}, K1 from eq. 233, |h_c| = {hmag:.2f} (Tables "
                  f"5-6). {2 * cfg.samples} Nelder-Mead searches over (omega, h_c) restricted to (324) for the "
                  f"smallest k2 giving V_dot > 0: k2_crit = {k2c:.4g} 1/s (close to 2 min K1_ii/J_ii = {k1j:.4g}), "
                  f"at |J omega| = {np.linalg.norm(Jm @ w) / hmag:.3f} |h_c|, omega at {c_ang:.1f} deg from -h_c. "
                  f"There, with k2 = {k2:.4g}, the law 316 applied in the model gives V_dot = {vdot:.4g} > 0 "
                  f"(central differences along rhs) while (324) holds with margin {m324:.3g} N m s. The k2-term "
                  f"is destabilising whenever (omega^T h_c)(|J omega|^2 + 2 h_c^T J omega) < 0, which (324) allows even "
                  f"for J proportional to 1 (omega at angle theta from -h_c with 2|h_c| cos(theta) < |J omega| <= "
                  f"2|h_c|); random sampling: normalised min {worst_s:.3g}. The seed's Case-3 gain k2 = 0.1(1 - q0) "
                  f"exceeds k2_crit when q0 < {1 - k2c / 0.1:.3f}",
                  ("eq316", "eq318", "eq319", "eq324"),
                  corrected=r"\dot V \le 0 \iff \boldsymbol{\omega}^T\mathbf{K}_1\boldsymbol{\omega} + \frac{k_2}"
                            r"{\mathbf{h}_c^T\mathbf{h}_c}(\boldsymbol{\omega}^T\mathbf{h}_c)(\mathbf{h}^T\mathbf{h} - "
                            r"\mathbf{h}_c^T\mathbf{h}_c) \ge 0; \ (324) \text{ does not ensure it; on (324) it holds "
                            r"for all states only if } k_2 \le k_{2,crit} \approx 2\min_i K_{1,ii}/J_{ii}",
                  evidence={"omega": _tolist(P.omega(x)), "h_c": _tolist(P.hc_print(x)), "k2": k2, "k2_crit": k2c,
                            "V_dot": vdot, "eq324_margin": m324, "random_sampling_worst": ev_s}, tol=1e-8))
    # 325
    qs = np.array([_rand_unit_q(rng) * rng.choice([-1, 1]) for _ in range(200 * cfg.samples)])
    k2s = np.array([S5.eq_325(0.1, q[0]) for q in qs])
    out.append(_C("claim-eq325", "k2 = k2_tilde (1 - q0) >= 0, and = 0 at q_f = [1, 0, 0, 0]", bool(k2s.min() >= 0)
                  and S5.eq_325(0.1, 1.0) == 0.0, max(0.0, -float(k2s.min())),
                  f"{len(qs)} random unit quaternions (both signs)", ("eq325",), tol=1e-15))
    return out


# ============================================================================ Appendix B

def _c_appB(cfg):
    """Search for a rest-to-rest eigenaxis rotation that keeps |h_c| = |h| exactly."""
    from scipy.optimize import minimize

    rng = cfg.rng("claimB")
    n_sc = max(2, cfg.samples // 2)
    best = (np.inf, None)
    taus = np.linspace(0, 1, 81)

    for _ in range(n_sc):
        A = rng.normal(size=(3, 3))
        J = A @ A.T + np.eye(3)
        a = _unit(rng.normal(size=3))
        Phi, T = rng.uniform(0.3, 3.0), 50.0
        hb0 = rng.normal(size=3)
        hb0 *= (Phi / T) * np.linalg.norm(J @ a) / np.linalg.norm(hb0) * rng.uniform(0.5, 5)

        def viol(c, J=J, a=a, Phi=Phi, T=T, hb0=hb0):
            c1, c2, c3 = c[:3]
            hscale = math.exp(np.clip(c[3], -5, 5))
            hb = hb0 * hscale
            p = 3 * taus ** 2 - 2 * taus ** 3 + taus ** 2 * (1 - taus) ** 2 * (c1 + c2 * taus + c3 * taus ** 2)
            dp = (6 * taus - 6 * taus ** 2 + (2 * taus * (1 - taus) ** 2 - 2 * taus ** 2 * (1 - taus))
                  * (c1 + c2 * taus + c3 * taus ** 2) + taus ** 2 * (1 - taus) ** 2 * (c2 + 2 * c3 * taus))
            phi, phid = Phi * p, Phi / T * dp
            c, sn = np.cos(phi)[:, None], np.sin(phi)[:, None]
            # inertially fixed h in body components while the body turns by phi about a (C of eq. 356,
            # applied in its Rodrigues form):  h(phi) = cos h0 + (1 - cos)(a.h0) a - sin (a x h0)
            h = c * hb + (1 - c) * (a @ hb) * a - sn * np.cross(a, hb)
            Jw = phid[:, None] * (J @ a)
            hc = h - Jw
            worst = float(np.max(np.abs(np.sum(hc * hc, 1) - np.sum(h * h, 1))))
            den = float(np.max(np.sum(Jw * Jw, 1) + 2 * np.linalg.norm(h, axis=1) * np.linalg.norm(Jw, axis=1)))
            return worst / den

        for k in range(2):
            res = minimize(viol, np.concatenate([rng.normal(size=3), [0.0]]), method="Nelder-Mead",
                           options=dict(maxiter=100 * max(2, cfg.samples // 2), fatol=1e-12))
            if res.fun < best[0]:
                best = (float(res.fun), {"J": _tolist(J), "axis": _tolist(a), "Phi": Phi, "shape": _tolist(res.x)})
    return [_C("claim-appB", "a rest-to-rest eigenaxis rotation cannot in general keep the stationary platform "
                             "condition (eq. 390 overdetermined)", best[0] > 1e-4, 1e-4 / max(best[0], 1e-300),
               f"{n_sc} random (J, eigenaxis, angle 0.3-3 rad, 50 s, inertial h) x 2 Nelder-Mead searches over a "
               f"3-parameter family of rest-to-rest profiles and the momentum scale, minimising max_t | |h_c|^2 - "
               f"|h|^2 | relative to its natural scale |J omega|^2 + 2|h||J omega|: smallest value found "
               f"{best[0]:.3g}. Exact analysis agrees and is stronger: with omega = phi_dot a, |h_c|^2 - |h|^2 = "
               f"phi_dot (phi_dot |J a|^2 - 2 h^T J a), so the condition forces phi_dot = 0 or phi_dot = 2 h^T J a / "
               f"|J a|^2, an autonomous ODE in phi whose rest points cannot be left: impossible for every nontrivial "
               f"rest-to-rest rotation", ("eq388", "eq389", "eq390"), evidence=best[1], tol=1.0)]


# ============================================================================ Appendix C

def _c_appC(cfg):
    from scipy.integrate import solve_ivp

    out = []
    rng = cfg.rng("claimC")
    n = 6 * cfg.samples
    ends = {}
    H1_lin = 0.0
    for l in (1.0, -1.0):
        for _ in range(n):
            d0 = rng.uniform(0, 2 * math.pi, 2)

            def f(t, d):
                return SA.eq_395(d[0], d[1], l)

            def ev(t, d):
                return SA.eq_396(d[0], d[1]) - 1e-8
            ev.terminal = True
            H0 = -math.cos(d0[0]) + math.sin(d0[1])
            sol = solve_ivp(f, (0, 10.0), d0, events=ev, rtol=1e-8, atol=1e-10)
            d_end = np.mod(sol.y[:, -1], 2 * math.pi)
            H_end = -math.cos(sol.y[0, -1]) + math.sin(sol.y[1, -1])
            t_end = sol.t[-1]
            H1_lin = max(H1_lin, abs(H_end - H0 - l * t_end))        # torque l is produced exactly along the flow
            dist = {p: math.hypot(*((d_end - np.array(p) + math.pi) % (2 * math.pi) - math.pi)) for p in SA.EQ397}
            p = min(dist, key=dist.get)
            key = (l, p if dist[p] < 1e-2 else None)
            ends[key] = ends.get(key, 0) + 1
    frac_pos = ends.get((1.0, (math.pi, math.pi / 2)), 0) / n
    frac_neg = ends.get((-1.0, (0.0, 3 * math.pi / 2)), 0) / n
    out.append(_C("claim-appC-attractor", "under the pseudoinverse flow (395) only the external singularity "
                                          "(pi, pi/2) attracts (l_r1 > 0); (0, 3 pi/2) for l_r1 < 0",
                  frac_pos == 1.0 and frac_neg == 1.0, 1.0 - min(frac_pos, frac_neg),
                  f"{n} random starts per sign of l_r1, integrated until m < 1e-8 (reached in finite time): fraction "
                  f"ending at (pi, pi/2) for l_r1 = +1: {frac_pos:.3f}, at (0, 3pi/2) for l_r1 = -1: {frac_neg:.3f}; "
                  f"ends: { {str(k): v for k, v in ends.items()} }. Along the flow H1 = -cos d1 + sin d2 grows at "
                  f"exactly l_r1 (max deviation {H1_lin:.1e}), so the flow must end where H1 is extremal",
                  ("eq395", "eq396", "eq397"), evidence={str(k): v for k, v in ends.items()}, margin_note="fractions of random starts that end at each singular point, counted exactly (integrations run until m < 1e-8); an integer outcome"))
    # local character of the four singular points (m_dot sign on small circles) and null-motion type
    kinds = {}
    types = {}
    for p in SA.EQ397:
        signs = set()
        for th in np.linspace(0, 2 * math.pi, 72, endpoint=False):
            d = np.array(p) + 1e-3 * np.array([math.cos(th), math.sin(th)])
            s = SA.eq_400(d[0], d[1], 1.0)
            if abs(s) > 1e-12:
                signs.add(np.sign(s))
        kinds[p] = "repelling" if signs == {1.0} else "attracting" if signs == {-1.0} else "saddle"
        # null motions are level sets of H1 = -cos d1 + sin d2: extremum -> elliptic, saddle -> hyperbolic
        Hs = np.array([[math.cos(p[0]), 0.0], [0.0, -math.sin(p[1])]])
        ev_ = np.linalg.eigvalsh(Hs)
        types[p] = "elliptic" if ev_[0] * ev_[1] > 0 else "hyperbolic"
    ok_k = all(kinds[p] == SA.APPC_FLOW[p] for p in SA.EQ397)
    ok_t = all(types[p] == SA.APPC_TYPE[p] for p in SA.EQ397)
    out.append(_C("claim-appC-local", "flow character at the four singular points: (0,3pi/2) repelling, (pi,pi/2) "
                                      "attracting, the other two saddles; first two elliptic, others hyperbolic "
                                      "(null motion along +-45 deg)", ok_k and ok_t, None,
                  f"sign of m_dot (eq. 400) on circles of radius 1e-3: { {str(k): v for k, v in kinds.items()} }; "
                  f"Hessian of H1: { {str(k): v for k, v in types.items()} }; at the saddles H1 ~ (x^2 - y^2)/2, "
                  f"level lines at +-45 deg", ("eq400",), evidence={"flow": {str(k): v for k, v in kinds.items()},
                                                                   "type": {str(k): v for k, v in types.items()}}, margin_note="signs of m_dot on circles of radius 1e-3 and of Hessian eigenvalues, all of order 1e-3..1 (qualitative: no residual near a threshold)"))
    return out


# ============================================================================ Appendix D and Sec. 6.1.4

def _radius(u, n=240):
    """Largest t with t u reachable by the orthogonal 3-CMG cluster, h = (c1 - s2, c2 - s3, c3 - s1):
    one gimbal angle is eliminated exactly (its unit circle must meet the line t u), the other two
    are gridded and the crossing curve is interpolated."""
    k = int(np.argmax(np.abs(u)))
    i1, i2 = k, (k + 1) % 3                       # h_k = c_k - s_{k+1} involves only these two angles
    g = np.linspace(-math.pi, math.pi, n, endpoint=False)
    D1, D2 = np.meshgrid(g, g, indexing="ij")
    cs = {i1: (np.cos(D1), np.sin(D1)), i2: (np.cos(D2), np.sin(D2))}
    H = []
    for comp in range(3):
        val = 0.0
        if comp in cs:
            val = val + cs[comp][0]
        if (comp + 1) % 3 in cs:
            val = val - cs[(comp + 1) % 3][1]
        H.append(val)
    t = H[k] / u[k]
    G = np.sqrt(sum((t * u[c] - H[c]) ** 2 for c in range(3))) - 1.0
    best = -np.inf
    for ax in (0, 1):
        G2, T2 = np.roll(G, -1, axis=ax), np.roll(t, -1, axis=ax)
        m = G * G2 < 0
        w = G[m] / (G[m] - G2[m])
        tt = t[m] + (T2[m] - t[m]) * w
        tt = tt[tt > 0]
        if tt.size:
            best = max(best, float(tt.max()))
    return best


def _c_appD(cfg):
    from scipy.optimize import least_squares, minimize, root

    out = []
    rng = cfg.rng("claimD")
    n = 4 * cfg.samples
    # max |h| and max component, by optimisation over the gimbal angles (eq. 405 verified separately)
    hmax, dmax = 0.0, None
    cmax = 0.0
    for _ in range(n):
        d0 = rng.uniform(-math.pi, math.pi, 3)
        r = minimize(lambda d: -float(SA.eq_405(d) @ SA.eq_405(d)), d0, method="BFGS")
        if -r.fun > hmax:
            hmax, dmax = -r.fun, r.x
        r = minimize(lambda d: -float(SA.eq_405(d)[0]), d0, method="BFGS")
        cmax = max(cmax, -r.fun)
    out.append(_C("claim-appD-max-norm", "the orthogonal 3-CMG envelope reaches max |h_c| = sqrt(6) h_swr (eq. 412, "
                                         "Sec. 6.1.4)", abs(math.sqrt(hmax) - math.sqrt(6)) < 1e-8,
                  abs(math.sqrt(hmax) - math.sqrt(6)),
                  f"{n} BFGS maximisations of |h|^2 from random gimbal angles: max |h|/h_swr = {math.sqrt(hmax):.10f} at "
                  f"{np.round(np.mod(dmax, 2 * math.pi) / math.pi, 4).tolist()} pi; printed argmax (3pi/4,3pi/4,3pi/4) "
                  f"gives {math.sqrt(SA.eq_406(np.array(SA.EQ412_ARGMAX))):.10f}", ("eq406", "eq412"), tol=1e-8))
    out.append(_C("claim-appD-max-component", "no component of h_c exceeds 2 h_swr (and 2 h_swr is reached)",
                  abs(cmax - 2.0) < 1e-8, abs(cmax - 2.0), f"{n} BFGS maximisations of h_1: max {cmax:.10f} h_swr "
                                                      f"(at d1 = 0, d2 = -pi/2)", ("eq405",), tol=1e-8))
    zmin = float(np.linalg.norm(SA.eq_405(np.array(SA.EQ412_ARGMIN))))
    out.append(_C("claim-appD-min", "the minimum |h_c| = 0 is reached at (pi/4, pi/4, pi/4)", zmin < 1e-12, zmin,
                  "eq. 405 at the printed point", ("eq412",), tol=1e-12))
    # maximum ON a principal axis (Sec. 6.1.4: h_swr)
    pa = []
    for k in range(3):
        for sgn in (1.0, -1.0):
            u = np.zeros(3)
            u[k] = sgn
            pa.append(_radius(u))
    # refine with SLSQP from the grid optimum neighbourhood: maximise h1 subject to h2 = h3 = 0
    best = -np.inf
    for _ in range(n):
        r = minimize(lambda d: -SA.eq_405(d)[0], rng.uniform(-math.pi, math.pi, 3), method="SLSQP",
                     constraints=[{"type": "eq", "fun": lambda d: SA.eq_405(d)[1:]}], options=dict(ftol=1e-14))
        if r.success and np.max(np.abs(SA.eq_405(r.x)[1:])) < 1e-9:
            best = max(best, -r.fun)
    ce = np.array([math.pi / 4, -math.pi / 4, math.pi / 4])
    hce = SA.eq_405(ce)
    printed = S6.QUOTED["ortho_cmg_max_on_principal_axis_over_hswr"]
    out.append(_C("claim-sec614-principal-axis", "the maximum cluster momentum ON a principal axis is h_swr "
                                                 "(orthogonal 3-CMG cluster, Sec. 6.1.4)",
                  abs(max(pa) - printed) < 1e-3 and abs(min(pa) - printed) < 1e-3, max(abs(max(pa) - printed), abs(min(pa) - printed)),
                  f"envelope radius along +-e1, +-e2, +-e3 (one gimbal angle eliminated exactly, grid 240^2): "
                  f"{np.round(pa, 6).tolist()} h_swr; {n} SLSQP maximisations of h_1 with h_2 = h_3 = 0: "
                  f"{best:.10f}. Counterexample: delta = (pi/4, -pi/4, pi/4) gives h = {np.round(hce, 12).tolist()} "
                  f"h_swr. (The argument in the text fixes two wheels along the axis; tilting all three does better.)",
                  (), corrected=r"\max_{\mathbf{h}_c \parallel \hat{\mathbf{b}}_i} \|\mathbf{h}_c\| = \sqrt{2}\,h_{swr},"
                                r"\ \text{e.g. } \boldsymbol{\delta} = (\pi/4, -\pi/4, \pi/4) \Rightarrow \mathbf{h}_c = "
                                r"\sqrt{2} h_{swr}\hat{\mathbf{b}}_1",
                  evidence={"delta": _tolist(ce), "h_over_hswr": _tolist(hce), "radii_principal": pa}, tol=1e-3))
    # inscribed radius of the envelope (what the SPM statement needs) and absence of holes inside it
    m = 15 * cfg.samples
    i = np.arange(m) + 0.5
    ph, th = np.arccos(1 - 2 * i / m), math.pi * (1 + 5 ** 0.5) * i
    U = np.stack([np.cos(th) * np.sin(ph), np.sin(th) * np.sin(ph), np.cos(ph)], 1)
    radii = np.array([_radius(u) for u in U] + pa)
    rmin = float(radii.min())
    holes = 0
    n_in = 3 * cfg.samples
    for _ in range(n_in):
        tgt = _unit(rng.normal(size=3)) * rng.uniform(0, 0.99) * math.sqrt(2)
        okk = False
        for _k in range(8):
            r = least_squares(lambda d: SA.eq_405(d) - tgt, rng.uniform(-math.pi, math.pi, 3), xtol=1e-14, ftol=1e-14)
            if np.max(np.abs(r.fun)) < 1e-9:
                okk = True
                break
        holes += (not okk)
    out.append(_C("claim-sec614-spm-limit", "a stationary platform maneuver with 3 orthogonal CMGs may not be possible "
                                            "when |h_c| > h_swr (i.e. every |h_c| <= h_swr is safe and h_swr is the "
                                            "threshold)", abs(rmin - 1.0) < 1e-3, abs(rmin - 1.0),
                  f"envelope radius over {len(radii)} directions (Fibonacci sphere + principal axes): min {rmin:.6f} "
                  f"h_swr (on the principal axes), max {radii.max():.6f}; {n_in} random targets with |h| < 0.99 "
                  f"sqrt(2) h_swr were all reached by least squares ({holes} not reached): the sphere of radius "
                  f"sqrt(2) h_swr lies inside the envelope, so the threshold is sqrt(2) h_swr, not h_swr",
                  (), corrected=r"\text{SPM always possible for } \|\mathbf{h}_c\| \le \sqrt{2}\,h_{swr}\ \text{(the "
                                r"inscribed radius of the envelope); may fail above}",
                  evidence={"r_min": rmin, "r_max": float(radii.max()), "unreached_inside": holes}, tol=1e-3))
    # eq. 408 => 409?
    sols = []
    for _ in range(8 * cfg.samples):
        r = root(SA.eq_408, rng.uniform(-math.pi, math.pi, 3), tol=1e-14)
        if r.success and np.max(np.abs(SA.eq_408(r.x))) < 1e-11:
            sols.append(np.mod(r.x, 2 * math.pi))
    bad = [s for s in sols if np.max(np.abs(SA.eq_409(s))) > 1e-6]

    def hess(d, e=1e-4):
        Hm = np.zeros((3, 3))
        for a in range(3):
            for b in range(3):
                ea, eb = np.eye(3)[a] * e, np.eye(3)[b] * e
                Hm[a, b] = (SA.eq_406(d + ea + eb) - SA.eq_406(d + ea - eb) - SA.eq_406(d - ea + eb)
                            + SA.eq_406(d - ea - eb)) / (4 * e * e)
        return np.linalg.eigvalsh(Hm)
    ex = bad[0] if bad else None
    ext_ok = all(np.max(np.abs(SA.eq_409(s))) < 1e-6 for s in sols if np.all(hess(s) > 1e-6) or np.all(hess(s) < -1e-6))
    out.append(_C("claim-eq408-409", "every solution of the stationarity conditions (408) has cos^2 delta_i = 1/2 (409)",
                  not bad, float(np.max(np.abs(SA.eq_409(ex)))) if ex is not None else 0.0,
                  f"{8 * cfg.samples} root searches of eq. 408 from random starts: {len(sols)} converged, {len(bad)} with "
                  f"cos^2 delta_i != 1/2, e.g. delta = {np.round(ex / math.pi, 6).tolist() if ex is not None else None} "
                  f"pi, h^2 = {SA.eq_406(ex) if ex is not None else float('nan'):.6f} h_swr^2, Hessian eigenvalues "
                  f"{np.round(hess(ex), 4).tolist() if ex is not None else None} (a saddle). All local maxima and "
                  f"minima found do satisfy 409: {ext_ok}; the extreme values 6 h_swr^2 and 0 are right",
                  ("eq407", "eq408", "eq409"),
                  corrected=r"(408) \text{ also has saddle solutions with } \cos^2\delta_i \in \{0, 1\}, \text{ e.g. } "
                            r"(\pi/2, 0, \pi/4),\ h^2 = (3 - 2\sqrt2)h_{swr}^2; \text{ only the extrema satisfy (409)}",
                  evidence={"delta": _tolist(ex) if ex is not None else None, "n_solutions": len(sols),
                            "n_violating": len(bad)}, margin_note="each converged root is classified by |cos^2 delta_i - 1/2| > 1e-6; the counterexample has 0.5 (a saddle with cos^2 in {0, 1}), the rest 1e-10 or less: no root near the threshold"))
    return out


# ============================================================================ stationary platform claims

def _c_sp(cfg):
    out = []
    rng = cfg.rng("claimSP")
    # 296: hyper-ellipsoid?  N = 3 non-coplanar: A_s0^T A_s0 > 0; N = 4 pyramid: a null direction
    geo = _pyramid_geometry()
    A4 = np.column_stack([g[1] for g in geo])          # 4 non-coplanar wheel axes (the pyramid's gimbal directions)
    nvec = np.linalg.svd(A4)[2][-1]
    x0 = np.linalg.lstsq(A4, np.array([3.0, -2.0, 5.0]), rcond=None)[0]
    vals = [S5.eq_296(x0 + t * nvec, A4) for t in (0.0, 1e3, 1e6)]
    A3 = np.eye(3)
    ev3 = np.linalg.eigvalsh(A3.T @ A3)
    out.append(_C("claim-eq296-ellipsoid", "the momentum-wheel stationary-platform set h_swa^T A_s0^T A_s0 h_swa = h^2 "
                                           "is a hyper-ellipsoid of dimension N in h_swa-space", False,
                  float(np.linalg.svd(A4.T @ A4, compute_uv=False)[-1]),
                  f"N = 4 wheels on non-coplanar axes (the pyramid gimbal directions): A_s0^T A_s0 is 4 x 4 of rank 3; "
                  f"along its null vector the quadratic form is constant: h^2 = {vals[0]:.6f}, {vals[1]:.6f}, "
                  f"{vals[2]:.6f} at distances 0, 1e3, 1e6 -- an unbounded elliptic cylinder, not an ellipsoid. "
                  f"For N = 3 non-coplanar wheels (eigenvalues {ev3.tolist()}) it is an ellipsoid, a surface of "
                  f"dimension N - 1 = 2", ("eq296",),
                  corrected=r"\{\mathbf{h}_{swa}: \|\mathbf{A}_{s0}\mathbf{h}_{swa}\| = h\} \text{ is an ellipsoid "
                            r"(dimension } N-1) \text{ only for } N = 3; \text{ for } N > 3 \text{ it is an elliptic "
                            r"cylinder, unbounded along null}(\mathbf{A}_{s0})",
                  evidence={"null_vector": _tolist(nvec), "h2_along_null": vals}, margin_note="rank deficiency by construction: N = 4 axes in 3-space make the 4 x 4 A_s0^T A_s0 of rank 3 (its smallest singular value is rounding of an exact 0)"))
    # 305: null space of dF/ddelta has dimension N - 1
    A_s0, A_g = SA.EQ401_A_s0, SA.EQ402_A_g
    A_t0 = np.column_stack([np.cross(A_s0[:, j], A_g[:, j]) for j in range(3)])
    dmax = np.array(SA.EQ412_ARGMAX)
    g = S5.eq_305(A_s0, A_t0, dmax)
    # a singular configuration of the pyramid with h_c along the singular direction
    a_s0p = np.column_stack([gg[0] for gg in geo])
    a_gp = np.column_stack([gg[1] for gg in geo])
    A_t0p = np.column_stack([np.cross(a_s0p[:, j], a_gp[:, j]) for j in range(4)])
    dz = np.zeros(4)                                   # delta = 0: h_c = 0 (spin axes cancel)
    gz = S5.eq_305(a_s0p, A_t0p, dz)
    out.append(_C("claim-eq305-nullity", "dF/ddelta is 1 x N with a null space of dimension N - 1 (so the SP set is a "
                                         "smooth (N-1)-surface)", False, float(np.linalg.norm(g)),
                  f"dF/ddelta = -h_c^T A_t / h_swr^2 vanishes wherever h_c is orthogonal to every a_tj: at the "
                  f"envelope maximum (3pi/4,3pi/4,3pi/4) of the orthogonal cluster |dF/ddelta| = "
                  f"{np.linalg.norm(g):.1e} (F = {S5.eq_302(A_s0, A_t0, dmax):.3f}, |h_c| = sqrt(6) h_swr) and at the "
                  f"pyramid's delta = 0 (h_c = 0) |dF/ddelta| = {np.linalg.norm(gz):.1e}: null space of dimension N "
                  f"there. Every external singular state (h_c along the singular direction) is such a point",
                  ("eq305",),
                  corrected=r"\text{nullity } N-1 \text{ iff } \mathbf{A}_t^T\mathbf{h}_c \neq \mathbf{0}; \text{ at "
                            r"singular states with } \mathbf{h}_c \perp \text{range}(\mathbf{A}_t) \text{ (incl. } "
                            r"\mathbf{h}_c = 0, \text{ envelope) the nullity is } N",
                  evidence={"delta": _tolist(dmax), "dF_ddelta": _tolist(g)}, margin_note="dF/ddelta vanishes identically at the exhibited points (h_c orthogonal to every a_tj; its norm is rounding of an exact 0): a structural counterexample"))
    # Sec. 5.5: |h_c| = |h| necessary, not sufficient, for omega = 0
    P = plant("gmw")
    x = P.state(rng, omega=np.zeros(3))
    nec = abs(np.linalg.norm(P.hc_print(x)) - np.linalg.norm(P.h(x))) / np.linalg.norm(P.h(x))
    # not sufficient: rotate the cluster momentum (via the wheel speeds) keeping its norm
    hc0 = P.hc_print(x)
    out.append(_C("claim-sec55-necessary", "|h_c| = |h| is necessary but not sufficient for omega = 0", nec < 1e-12, nec,
                  "GMW model at omega = 0: | |h_c| - |h| | / |h| = "
                  f"{nec:.1e}; not sufficient: any h_c = R h with R != 1 has the same norm and omega = J^-1 (h - h_c) != 0",
                  ("eq283", "eq295"), evidence={"h_c": _tolist(hc0)}, tol=1e-12))
    return out


# ============================================================================ Chapter 6 claims and tables

def _c_ch6(cfg):
    out = []
    # eq. 329 five digits
    try:
        from ..modes import clamped_free_eigenvalues

        lib = list(clamped_free_eigenvalues(4))
        src = "flexmex.derive.modes.clamped_free_eigenvalues"
    except Exception as e:  # noqa: BLE001
        lib, src = None, f"flexmex.derive.modes unavailable ({type(e).__name__})"
    own = _beta_roots(4)
    pr = S6.eq_329()
    rounded = [float(f"{b:.5g}") for b in own]
    ok = all(abs(a - b) < 1e-12 for a, b in zip(rounded, pr))
    agree_lib = lib is not None and max(abs(a - b) for a, b in zip(lib, own)) < 1e-10
    out.append(_C("claim-eq329", "lambda_i l = 1.8751, 4.6941, 7.8548, 10.996 (five significant digits)", ok and (lib is
                                                                                                     None or agree_lib),
                  max(abs(a - b) for a, b in zip(own, pr)),
                  f"roots of cos b cosh b + 1 = 0 by brentq: {[round(b, 10) for b in own]}; {src}: "
                  f"{[round(b, 10) for b in lib] if lib else None}; rounded to 5 significant digits: {rounded}",
                  ("eq328", "eq329"), margin_note="digits compared after rounding to five significant figures; the roots (1e-15) are at least 7e-6 from every rounding boundary, so the comparison cannot move"))
    # ratio of modal frequencies and quoted periods (finite elements, independent of eq. 330)
    w = _fe_cantilever(1.0, 1.0, 1.0)
    ratio = float(w[1] / w[0])
    out.append(_C("claim-sec612-ratio", "the second modal frequency is about six times the first", abs(ratio - 6) < 0.5,
                  ratio - 6.0, f"finite-element cantilever: omega_2/omega_1 = {ratio:.4f}", ("eq330",), margin_note="an 'about six times' claim judged at +-0.5 on a ratio computed to 1e-9 (finite elements): 6.27, the verdict cannot move with the machine; the threshold is a judgment"))
    t4 = S6.TABLE4
    T1 = 2 * math.pi / _fe_cantilever(t4["EI"][0], t4["rho"][0], t4["l"][0])[0]
    out.append(_C("claim-table4-period", "Table 4 beams: first-mode period approximately 10 s (0.1 Hz)",
                  abs(T1 - S6.QUOTED["table4_first_mode_period_s"]) < 0.05, abs(T1 - S6.QUOTED["table4_first_mode_period_s"]),
                  f"clamped-free beam, EI = {t4['EI'][0]}, rho = {t4['rho'][0]}, l = {t4['l'][0]}: period {T1:.5f} s, "
                  f"{1 / T1:.5f} Hz (finite elements)", ("eq330",), tol=0.05))
    t7 = S6.TABLE7
    fr = [float(_fe_cantilever(t7["EI"][k], t7["rho"][k], t7["l"][k])[0] / (2 * math.pi)) for k in range(6)]
    ok7 = all(abs(f - 0.1) < 0.005 for f in fr[:4]) and all(abs(f - 0.4) < 0.02 for f in fr[4:])
    out.append(_C("claim-table7-frequencies", "Table 7 beams: 0.1 Hz (appendages 1-4) and 0.4 Hz (5-6) first modes",
                  ok7, max(abs(f - 0.1) for f in fr[:4]) + max(abs(f - 0.4) for f in fr[4:]),
                  f"first clamped-free frequencies (finite elements): {[round(f, 5) for f in fr]} Hz", ("eq330",), margin_note="first frequencies 0.1 +- 5e-6 Hz and 0.4 +- 2e-5 Hz (finite elements, 1e-9 accurate) judged against 0.1 +- 0.005 and 0.4 +- 0.02 Hz: 200x and more inside"))
    # eq. 336 quaternion vs the quoted axis and angle
    q = np.array(S6.EQ336_Q0)
    ang = 2 * math.acos(q[0])
    ax = q[1:] / np.linalg.norm(q[1:])
    ax_pr = _unit(S6.QUOTED["spm_axis"])
    err = max(abs(ang - S6.QUOTED["spm_angle_rad"]), float(np.linalg.norm(ax - ax_pr)), abs(float(q @ q) - 1))
    out.append(_C("claim-eq336", "q0 of eq. 336 is a rotation of 2.856 rad about (1, -2, 3)", err < 5e-4, err,
                  f"angle 2 acos(q0) = {ang:.5f} rad, axis {np.round(ax, 5).tolist()} vs {np.round(ax_pr, 5).tolist()},"
                  f" |q|^2 = {q @ q:.6f} (4-digit print)", ("eq336",), margin_note="the quaternion is printed to 4 digits: the residual 4.7e-5 is the print's rounding (<= 5e-5 per component), judged at 5e-4; it depends on the printed digits, not on the machine"))
    # eq. 337 smoothing
    tr = 20.0
    k = lambda t: S6.eq_337(t, tr)  # noqa: E731
    e = 1e-6
    vals = [k(0.0), k(tr), (k(e) - k(0.0)) / e, (k(tr - 1e-9) - k(tr - 1e-9 - e)) / e, k(tr + 1e-9) - k(tr - 1e-9)]
    mono = all(k(a) <= k(b) + 1e-15 for a, b in zip(np.linspace(0, tr, 200)[:-1], np.linspace(0, tr, 200)[1:]))
    # each property in units of its allowance (values 1e-12, slopes 1e-5 for the 1e-6 one-sided step on a
    # cubic whose slope there is ~7.5e-9, jump 1e-8); monotone or not
    r337 = max(abs(vals[0]) / 1e-12, abs(vals[1] - 1) / 1e-12, abs(vals[2]) / 1e-5, abs(vals[3]) / 1e-5,
               abs(vals[4]) / 1e-8) if mono else math.inf
    ok = r337 <= 1.0
    out.append(_C("claim-eq337", "the cubic rises from 0 to 1 over [0, t_r] with zero slope at both ends, continuous "
                                 "at t_r", ok, r337,
                  f"k(0) = {vals[0]}, k(t_r) = {vals[1]}, slopes at the ends {vals[2]:.1e}, {vals[3]:.1e}, jump at t_r "
                  f"{vals[4]:.1e}, monotone: {mono}; second derivative jumps from -6/t_r^2 to 0 at t_r (C^1 only, "
                  f"as claimed); residual: the worst of these in units of its allowance", ("eq337",), tol=1.0))
    return out


def _c_tables(cfg):
    out = []
    # Table 2 against the pyramid geometry of configs/pyramid4.toml (or the standard pyramid)
    src = "standard pyramid (configs/pyramid4.toml not found)"
    geo = [(s, g) for s, g in _pyramid_geometry(S6.TABLE1["pyramid_angle_deg"])]
    cfgfile = ROOT / "configs" / "pyramid4.toml"
    if cfgfile.exists():
        try:
            from ..spec import load_spacecraft

            sc = load_spacecraft(cfgfile)
            geo = [(np.array(d.spin_axis), np.array(d.gimbal_axis)) for d in sc.devices]
            src = "configs/pyramid4.toml"
        except Exception as e:  # noqa: BLE001
            src = f"standard pyramid (configs/pyramid4.toml unreadable: {type(e).__name__})"
    a_s0 = np.column_stack([g[0] for g in geo])
    a_g = np.column_stack([g[1] for g in geo])
    t2 = S6.TABLE2
    d0 = np.radians(t2["delta0_deg"])
    dd0 = np.radians(t2["delta_dot0_deg_s"])
    h = np.array(S6.TABLE1["h_swr"])
    A_s, A_t = _axes_from(a_s0, a_g, d0)
    D = -A_t @ np.diag(h)                         # omega = omega_f = 0: the second term of eq. 242 vanishes
    U, s, Vt = np.linalg.svd(D)
    u3 = U[:, 2] * np.sign(U[:, 2] @ np.ones(3))
    ang = math.degrees(math.acos(min(1.0, float(u3 @ _unit([1, 1, 1])))))
    l_r = np.array(t2["l_r"])
    r_torque = float(np.linalg.norm(D @ dd0 - l_r) / np.linalg.norm(l_r))
    # tolerance from the print: delta_dot0 to 1e-3 deg/s and delta0 to 1e-3 deg
    # rounding of the print: delta_dot0 to 5e-4 deg/s (torque error <= sum h |d delta_dot|) and delta0 to
    # 5e-4 deg (D changes by <= h |d delta| per column); factor 2 margin
    tol_t = 2 * (np.sum(h) * math.radians(5e-4) + np.max(np.abs(dd0)) * np.sum(h) * math.radians(5e-4)) \
        / np.linalg.norm(l_r)
    sda = S5.eq_262_263_sda(D, l_r, t2["alpha0"])
    mn = Vt.T[:, :2] @ np.diag(1 / s[:2]) @ U[:, :2].T @ l_r
    sr_sing = np.linalg.norm(S5.eq_249(D, u3 * 0.5, t2["alpha0"]))
    r_mn = float(np.linalg.norm(mn - dd0) / np.linalg.norm(dd0))
    ok = r_torque <= max(tol_t, 1e-4) and s[2] / s[0] < 1e-4 and ang < 0.01
    out.append(Finding("table2", "table", "Table 2: delta0 singular in [1,1,1]; delta_dot0 produces l_r = D delta_dot0",
                       "agrees" if ok else "disagrees", r_torque,
                       f"geometry from {src}; at delta0 the singular values of D = -A_t diag(h_swr) are "
                       f"{np.round(s, 6).tolist()} (S33/S11 = {s[2] / s[0]:.1e}), the singular direction U_3 is "
                       f"{ang:.4f} deg from [1,1,1]/sqrt(3); |D delta_dot0 - l_r|/|l_r| = {r_torque:.1e} (print "
                       f"rounding allows ~{tol_t:.1e}); l_r is {math.degrees(math.acos(abs(float(_unit(l_r) @ u3)))):.3f} "
                       f"deg from U_3 (perpendicular as stated). delta_dot0 "
                       f"{'is' if r_mn < 1e-3 else 'is not'} the minimum-norm rate in the range of the first two "
                       f"singular directions ({np.round(np.degrees(mn), 3).tolist()} deg/s, relative difference "
                       f"{r_mn:.1e}), i.e. the SDA rate of eqs. 262-263 at alpha0 = {t2['alpha0']} "
                       f"({np.round(np.degrees(sda), 3).tolist()} deg/s). A torque request along [1,1,1] gives SR rates of norm "
                       f"{sr_sing:.1e} rad/s (no motion, as stated)", "", "Table 2 (p. 70)",
                       {"singular_values": _tolist(s), "U3": _tolist(u3), "D_delta_dot0": _tolist(D @ dd0)},
                       margin_note="Table 2 is printed to 1e-3 deg and deg/s: the torque residual is the print's "
                                   "rounding, judged against the allowance that rounding implies; it depends on the "
                                   "printed digits, not on the machine (S33/S11 and the U_3 angle are orders inside)"))
    # Table 8 list lengths vs 4 CMGs
    t8 = S6.TABLE8
    n_cmg = len(t8["a_s0"])
    bad = {k: len(t8[k]) for k in ("I_sw", "I_tw", "h_swr") if len(t8[k]) != n_cmg}
    orth = max(abs(float(np.dot(a, g))) for a, g in zip(t8["a_s0"], t8["a_g"]))
    unit = max(abs(np.linalg.norm(a) - 1) for a in t8["a_s0"] + t8["a_g"])
    out.append(Finding("table8", "table", "Table 8: one entry per CMG (4 spin and gimbal axes listed)",
                       "agrees" if not bad else "disagrees", float(len(bad)),
                       f"4 CMGs (a_s10..a_s40, a_g1..a_g4; axes unit to {unit:.1e}, a_s0 . a_g = {orth:.1e}) but "
                       f"I_sw, I_tw and h_swr are printed with 3 entries ({bad}) while I_sg, I_gg, I_tg has 4; I_tw also "
                       f"prints '4, 31' for 4.31. Reading: the same value for all four CMGs",
                       r"\mathbf{I}_{sw} = \text{diag}\{8.62 \times 4\},\ \mathbf{I}_{tw} = \text{diag}\{4.31 \times 4\},"
                       r"\ \mathbf{h}_{swr} = [3069, 3069, 3069, 3069]^T" if bad else "", "Table 8 (p. 109)",
                       {"lengths": bad},
                       margin_note="an integer count of list lengths: no rounding, the verdict cannot move"))
    # Tables 1/4: the same satellite (Sec. 6.1.1)
    same = S6.TABLE1["I"] == S6.TABLE4["I"] and S6.TABLE1["I_sw"][:3] == S6.TABLE4["I_sw"]
    t4 = S6.TABLE4
    geom = max(max(abs(float(np.dot(n, r))) for n, r in zip(t4["n"], t4["r0"])),
               max(abs(np.linalg.norm(r) - l) for r, l in zip(t4["r0"], t4["l"])))
    t7 = S6.TABLE7
    geom7 = max(max(abs(float(np.dot(n, r))) for n, r in zip(t7["n"], t7["r0"])),
                max(abs(np.linalg.norm(r) - l) for r, l in zip(t7["r0"], t7["l"])))
    I7 = np.array(t7["I"])
    lam = np.linalg.eigvalsh(I7)
    ok = same and geom < 1e-12 and geom7 < 1e-12 and lam[0] > 0 and lam[0] + lam[1] >= lam[2]
    out.append(Finding("table4-7", "table", "Tables 1/4/7: consistent inertias and appendage geometry (n.r0 = 0, |r0| = l)",
                       "agrees" if ok else "disagrees", max(geom, geom7),
                       f"Table 1 and Table 4 inertias identical: {same}; Table 4 and 7 n.r0 and |r0| - l: {geom:.1e}, "
                       f"{geom7:.1e}; Table 7 principal moments {np.round(lam, 2).tolist()} (positive, triangle "
                       f"inequality holds)", "", "Tables 1, 4, 7", {}, tolerance=1e-12))
    return out


# ============================================================================ entry point

_CHECKS = (_c_269_271, _c_272_282, _c_lyapunov, _c_236, _c_320_324, _c_appB, _c_appC, _c_appD, _c_sp, _c_ch6, _c_tables)


def checks(ctx=None) -> list[Finding]:
    cfg = _Cfg(ctx)
    out: list[Finding] = []
    for fn in _CHECKS:
        try:
            out.extend(fn(cfg))
        except Exception as e:  # a broken check is reported, never hidden
            out.append(Finding(f"check-error:{fn.__name__}", "claim", f"check {fn.__name__} failed to run",
                               "not-checked", None, f"{type(e).__name__}: {e}\n{traceback.format_exc(limit=4)}"))
    return out
