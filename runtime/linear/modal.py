"""Natural frequencies of the free-floating spacecraft, their shares per appendage, and the
clamped-hub (cantilever) frequencies of each appendage.

The gyroscopic system.  With spinning rotors (a CMG's h_swr, a wheel's omega_swr) the linear
equations about rest have gyroscopic (skew) coupling, so there is no real symmetric M, K
eigenproblem: the frequencies are taken from the eigenvalues of the first-order matrix A_r of
the reduced model (flexmex.runtime.linear.linearization.reduce: the conserved inertial momenta and
|q|^2 removed).  The model has no damping and is conservative, so at a stable equilibrium the
eigenvalues are imaginary pairs lambda = +-i omega (Re lambda at rounding level; reported as
``max_abs_real``); each pair is one mode with frequency |Im lambda| / 2 pi.  Eigenvalues with
|lambda| <= the threshold of :func:`classify` are the rigid (zero-frequency) motions -- the attitude,
gimbal angles and wheel momenta that any constant value of which is again an equilibrium --
and are counted, not listed.  Real pairs (an unstable equilibrium, e.g. spin about the
intermediate axis) are listed separately as ``unstable``.  Without spinning rotors the same
eigenvalues are those of the undamped M, K problem.

Shares.  A mode's eigenvector dx (full state: dx = T dx_r) gives the velocity perturbation
dvbar = (d vbar / dx) dx (CasADi AD of ``velocities``).  The momenta h, p of the state are the
whole spacecraft's, so the rows of Phi do not split the kinetic energy by body; the shares
are therefore taken in the appendages' own coordinates (listed by the manifest):

* ``shares[a]``: the strain-energy fraction V_a / V of appendage a, V_a = 1/2 Re(dx_a^* (K dx)_a),
  K the Hessian of the strain energy (AD of ``energy``): where the mode stores its elastic
  energy (the shares add up to 1);
* ``plane_shares[a][plane]`` (appendages that bend in two planes): the same fraction split by
  the plane's own coordinates (the manifest's ``planes``): they add up to the appendage's share,
  and since V has no u-n coupling (each plane's curvature with its own EI) each is the plane's
  own strain energy;
* ``kinetic_hub``: the hub's own kinetic energy, 1/2 m |dv|^2 + Re(dv^* (domega x c)) +
  1/2 domega^* I domega (the hub parameters m, c, I of the manifest: the hub alone, seed eq. 2),
  over the mode's kinetic energy 1/2 dvbar^* Phi dvbar: how much the hub swings in the mode;
* ``kinetic_elastic[a]``: 1/2 dmu_a^* Phi_aa dmu_a over the same, the appendage's motion relative
  to the hub.

Clamped hub.  With the hub held fixed (omega = v = 0, the gimbals locked), appendage a moves in
its own coordinates only: M_a = Phi[mu_a, mu_a] (its modal-rate block of Phi), K_a = K[nu_a, nu_a],
and its cantilever frequencies are sqrt(eig(K_a, M_a)) / 2 pi -- for the uniform beam with
the exact clamped-free shapes exactly beta_i^2 sqrt(EI / (rho l^4)) / 2 pi (seed eq. 329).
For the issue-10 appendages the same blocks hold the tip body and the sections (the Ritz
problem of the clamped-free beam in the manifest's basis, both planes together).
"""
from __future__ import annotations

import math

import numpy as np

from .access import Generated
from .linearization import StateSpace, linearize, reduce

ZERO_REL = 1e-4


def classify(lam, A=None):
    """Masks (zero, oscillatory with Im > 0, unstable with Re > 0 and Im >= 0) and the zero
    threshold |lambda| <= ZERO_REL rho(A).  The rigid motions form Jordan chains (a gimbal angle
    under its rate, the attitude), whose zero eigenvalues rounding splits into small pairs
    ~(eps)^(1/k) rho: observed 5e-6 rho for pyramid4 at its singular start (delta = 0),
    <= 1e-8 rho for hubble; the slowest flexible mode sits at 7e-3 rho for hubble with 4 modes
    per appendage (0.63 rad/s, rho = 86 rad/s).  So ZERO_REL = 1e-4 is 20x above the one and
    70x below the other; a model whose modes span more than ~4 decades would need a finer test
    (``largest_zero_eigenvalue`` and ``zero_threshold`` are reported)."""
    rho = max(float(np.abs(lam).max()), 1e-300) if len(lam) else 1.0
    thr = ZERO_REL * rho
    zero = np.abs(lam) <= thr
    osc = (~zero) & (lam.imag > 1e-6 * np.abs(lam))       # one per conjugate pair; Re in max_abs_real
    unstable = (~zero) & (lam.real > 1e-6 * np.abs(lam)) & (lam.imag >= 0)
    return zero, osc, unstable, thr


def _hessian_V(gm: Generated, x0, p) -> np.ndarray:
    import casadi as ca

    f = gm.functions["energy"]
    x, ps = f.sx_in()
    V = f(x, ps)[1]
    return np.asarray(ca.Function("hV", [x, ps], [ca.densify(ca.hessian(V, x)[0])])(x0, p))


def _velocity_jacobian(gm: Generated, x0, p) -> np.ndarray:
    import casadi as ca

    f = gm.functions["velocities"]
    x, ps = f.sx_in()
    return np.asarray(ca.Function("Jv", [x, ps], [ca.densify(ca.jacobian(f(x, ps), x))])(x0, p))


def groups(gm: Generated) -> list[dict]:
    """The coordinate groups of the shares: the hub, the devices, every appendage."""
    vels = gm.velocities
    apps = gm.appendages()
    in_app = {k for a in apps for k in a["velocity_idx"]}
    hub = [k for k, n in enumerate(vels) if n in ("omega_x", "omega_y", "omega_z", "v_x", "v_y", "v_z")]
    dev = [k for k in range(len(vels)) if k not in in_app and k not in hub]
    out = [{"name": "hub", "kind": "hub", "velocity_idx": hub, "state_idx": []}]
    if dev:
        out.append({"name": "devices", "kind": "devices", "velocity_idx": dev, "state_idx": []})
    for a in apps:
        out.append({"name": a["name"], "kind": "appendage", "index": a["index"],
                    "velocity_idx": a["velocity_idx"], "state_idx": a["state_idx"], "planes": a["planes"]})
    return out


def cantilever(gm: Generated, x0, p, Phi=None, K=None) -> list[dict]:
    Phi = np.asarray(gm.functions["phi"](x0, p)) if Phi is None else Phi
    K = _hessian_V(gm, x0, p) if K is None else K
    out = []
    for a in gm.appendages():
        Ma = Phi[np.ix_(a["velocity_idx"], a["velocity_idx"])]
        Ka = K[np.ix_(a["state_idx"], a["state_idx"])]
        Lc = np.linalg.cholesky(Ma)                    # K x = w^2 M x  ->  (L^-1 K L^-T) y = w^2 y
        Li = np.linalg.inv(Lc)
        w2 = np.linalg.eigvalsh(Li @ Ka @ Li.T)     # numpy only: importing scipy.linalg costs ~1 s
        out.append({"appendage": a["name"], "index": a["index"],
                    "frequencies_hz": [math.sqrt(max(v, 0.0)) / (2 * math.pi) for v in w2]})
    return out


def analyse(gm: Generated, x0, p=None, ss: StateSpace | None = None) -> dict:
    """Everything ``flexmex modes`` reports (module docstring), as plain data (JSON-ready
    but for the numpy mode vectors under ``_vectors``)."""
    p = gm.default_params() if p is None else np.asarray(p, float)
    ss = linearize(gm, x0, p, outputs=False) if ss is None else ss     # modes need no C
    red = reduce(gm, ss)
    lam, vec = np.linalg.eig(red.A)
    zero, osc, unstable, thr = classify(lam, red.A)
    Phi = np.asarray(gm.functions["phi"](x0, p))
    K = _hessian_V(gm, x0, p)
    Jv = _velocity_jacobian(gm, x0, p)
    grp = groups(gm)
    modes, vectors = [], []
    vidx = {n: i for i, n in enumerate(gm.velocities)}
    m_h = gm.param("m", p)
    c_h = np.array([gm.param(f"c_{a}", p) for a in "xyz"])
    I_h = np.array([[gm.param("I_" + "".join(sorted(a + b)), p) for b in "xyz"] for a in "xyz"])
    order = np.argsort(lam.imag[osc])
    for k in np.flatnonzero(osc)[order]:
        dx = red.T @ vec[:, k]
        dv = Jv @ dx
        Kx = K @ dx
        Vg = {g["name"]: 0.5 * float(np.real(np.vdot(dx[g["state_idx"]], Kx[g["state_idx"]])))
              for g in grp if g["kind"] == "appendage"}
        Vt = sum(Vg.values())
        Vp = {g["name"]: {pl["plane"]: 0.5 * float(np.real(np.vdot(dx[pl["state_idx"]], Kx[pl["state_idx"]])))
                          for pl in g["planes"]}
              for g in grp if g["kind"] == "appendage" and len(g["planes"]) > 1}
        Tt = 0.5 * float(np.real(np.vdot(dv, Phi @ dv)))
        w, vl = dv[[vidx[f"omega_{a}"] for a in "xyz"]], dv[[vidx[f"v_{a}"] for a in "xyz"]]
        Th = 0.5 * m_h * float(np.real(np.vdot(vl, vl))) + float(np.real(np.vdot(vl, np.cross(w, c_h)))) \
            + 0.5 * float(np.real(np.vdot(w, I_h @ w)))
        Te = {g["name"]: 0.5 * float(np.real(np.vdot(dv[g["velocity_idx"]],
                                                     Phi[np.ix_(g["velocity_idx"], g["velocity_idx"])]
                                                     @ dv[g["velocity_idx"]])))
              for g in grp if g["kind"] == "appendage"}
        om = float(lam[k].imag)
        modes.append({"frequency_hz": om / (2 * math.pi), "period_s": 2 * math.pi / om,
                      "eigenvalue": [float(lam[k].real), om],
                      "shares": {n: (v / Vt if Vt > 0 else 0.0) for n, v in Vg.items()},
                      **({"plane_shares": {n: {pl: (v / Vt if Vt > 0 else 0.0) for pl, v in d.items()}
                                           for n, d in Vp.items()}} if Vp else {}),
                      "kinetic_hub": Th / Tt if Tt > 0 else 0.0,
                      "kinetic_elastic": {n: (v / Tt if Tt > 0 else 0.0) for n, v in Te.items()}})
        vectors.append(dx)
    cant = cantilever(gm, x0, p, Phi, K)
    app_names = [g["name"] for g in grp if g["kind"] == "appendage"]
    for m in modes:       # the dominant appendage and its nearest clamped-hub frequency
        if app_names:
            dom = max(app_names, key=lambda n: m["shares"][n])
            fc = next(c["frequencies_hz"] for c in cant if c["appendage"] == dom)
            m["dominant_appendage"] = dom
            m["nearest_clamped_hz"] = min(fc, key=lambda f: abs(f - m["frequency_hz"])) if fc else None
    return {
        "spacecraft": gm.name,
        "method": "eigenvalues of the reduced first-order A (conserved inertial momenta and |q|^2 removed); "
                  "frequency = |Im lambda| / 2 pi, one per conjugate pair (gyroscopic coupling of spinning "
                  "rotors included)",
        "equilibrium_residual": float(np.abs(ss.xdot0).max()),
        "x0": {n: float(v) for n, v in zip(ss.states, ss.x0)},
        "modes": modes,
        "rigid_zero_eigenvalues": int(zero.sum()),
        "zero_threshold": thr,
        "largest_zero_eigenvalue": float(np.abs(lam[zero]).max()) if zero.any() else 0.0,
        "unstable": [{"eigenvalue": [float(lam[k].real), float(lam[k].imag)]} for k in np.flatnonzero(unstable)],
        "max_abs_real": float(np.abs(lam[~zero].real).max()) if (~zero).any() else 0.0,
        "clamped_hub": cant,
        "groups": [g["name"] for g in grp],
        "reduced": red.notes,
        "_vectors": vectors,
    }
