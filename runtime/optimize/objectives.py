"""Objective terms and constraints of ``flexmex optimize`` (weights combine the terms).

Terms (each divided by a reference value so that weight 1 means "about 1"):

* ``strain``   -- int_0^T V dt, V the appendages' strain energy (the model's potential energy,
                  ``energy`` of the generated functions; the sum of the outputs V_app_k);
* ``residual`` -- the vibration energy left at t_f: E_res = V(x_f) + 1/2 mu_f^T M_mu mu_f, the
                  strain plus the modal kinetic energy, M_mu the modal block of Phi (seed eq.
                  209's mass matrix) and mu_f the modal rates;
* ``effort``   -- int_0^T sum_i (c_i / c_ref_i)^2 dt / T, the scaled controls (gimbal
                  accelerations, wheel torques); for one wheel about one axis this is
                  int g_w^2 dt (the classic minimum-effort slew);
* ``time``     -- T (free final time).

Constraints: |delta_dot| <= rate limit (bounds), |g_g| <= torque limit and |g_w| <= limit,
|omega_swr| <= wheel-speed limit, sigma33 (seed eq. 280, sqrt(3/N) S33 / h_swr of
A_t diag(h_swr)) >= bound (CMG clusters) -- written exactly and smoothly as the positive
definiteness of A_t diag(h_swr)^2 A_t^T - s^2 I by its leading principal minors (Sylvester),
no singular-value derivative; final attitude (vector part of q_f^* (x) q(T), 3 equations),
final body rates omega(T) = 0 (or the given spin) and gimbal rates w(T) = 0.
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import UsageError

TERMS = ("strain", "residual", "effort", "time")


def parse_objective(text: str | None) -> dict[str, float]:
    """``residual``, ``strain:1,effort:1e-3`` ... -> {term: weight}."""
    if text is None or not str(text).strip():
        return {"effort": 1.0}          # with the modes at rest at T (the default): no residual vibration
    out = {}
    for part in str(text).split(","):
        name, sep, wt = part.strip().partition(":")
        name = name.strip()
        if name not in TERMS:
            raise UsageError(f"--minimize {text!r}: unknown term {name!r} (terms: {', '.join(TERMS)}, "
                             f"combined as TERM:WEIGHT,...)")
        try:
            w = float(wt) if sep else 1.0
        except ValueError:
            raise UsageError(f"--minimize {text!r}: weight {wt!r} of {name!r} is not a number") from None
        if not (math.isfinite(w) and w >= 0):
            raise UsageError(f"--minimize {text!r}: weight of {name!r} must be a finite number >= 0")
        if name in out:
            raise UsageError(f"--minimize {text!r}: term {name!r} given twice")
        out[name] = w
    if not any(w > 0 for w in out.values()):
        raise UsageError(f"--minimize {text!r}: at least one weight must be positive")
    return out


EFFORT_REGULARIZATION = 1e-4


def regularized(weights: dict[str, float]) -> dict[str, float]:
    """The weights IPOPT is given: ``residual`` (and ``time``) alone have no isolated minimum --
    E_res(T) depends on the 2 n_modes modal coordinates and rates at T only, so every control
    history that ends with the modes at rest is optimal (a manifold of optima; IPOPT stalls on
    the singular reduced Hessian, or stops on a jagged member of it that the replay in the full
    model does not reproduce to 1 %).  Then an effort term of weight ``EFFORT_REGULARIZATION``
    (1e-4 of the reference value) is added, unless the effort is given (``effort:0`` opts out):
    it selects the smoothest of the optima and changes the residual the optimum reaches by
    nothing measurable (smallsat_mw 30 deg / 60 s: 1.5e-18 J predicted, 2.5e-13 J replayed;
    README, flexmex optimize)."""
    pos = {k for k, w in weights.items() if w > 0}
    if pos and pos <= {"residual", "time"} and "effort" not in weights:
        return dict(weights, effort=EFFORT_REGULARIZATION)
    return dict(weights)


def modal_indices(model):
    vn = model.velocity_names
    return [k for k, n in enumerate(vn) if n.startswith("mu_")]


def residual_energy_expr(fns, x, p, mu_idx):
    """E_res = V(x) + 1/2 mu^T Phi_mu,mu mu (CasADi)."""
    import casadi as ca

    if not mu_idx:
        return ca.MX(0)
    _, V = fns["energy"](x, p)
    vbar = fns["velocities"](x, p)
    Phi = fns["phi"](x, p)
    mu = vbar[mu_idx]
    return V + 0.5 * ca.mtimes([mu.T, Phi[mu_idx, mu_idx], mu])


def residual_energy(model, x) -> float:
    """The same in numbers, from the compiled C (for the replay and the seed's laws)."""
    mu_idx = modal_indices(model)
    if not mu_idx:
        return 0.0
    V = float(model.energy(x)[1])
    vb = model.velocities(x)
    Phi = model.phi(x)
    mu = vb[mu_idx]
    return V + 0.5 * float(mu @ Phi[np.ix_(mu_idx, mu_idx)] @ mu)


def cmg_sigma_parts(model):
    """(rows of a_t0, a_s0, h_swr) per CMG, from the parameters (conventions of the manifest:
    a_t = cos(delta) a_t0 + sin(delta) a_s0, a_t0 = a_s0 x a_g)."""
    out = []
    for d in model.devices:
        j = d.index
        a_s0 = model.vector_param(f"a_s0_{j}")
        a_g = model.vector_param(f"a_g_{j}")
        hs = model.param(f"I_sw_{j}") * model.param(f"omega_swr_{j}")
        out.append((np.cross(a_s0, a_g), a_s0, hs))
    return out


def sigma_minor_exprs(model, deltas, bound: float):
    """Leading principal minors of M M^T - s^2 I (M = A_t diag(h_swr)), s the S33 that
    sigma33 = bound means (eq. 280: S33 = bound * |h_swr| / sqrt(3))."""
    import casadi as ca

    parts = cmg_sigma_parts(model)
    hr = math.sqrt(sum(hs * hs for _, _, hs in parts))
    s = bound * hr / math.sqrt(3.0)
    cols = [(ca.cos(dl) * ca.DM(at0) + ca.sin(dl) * ca.DM(as0)) * hs for (at0, as0, hs), dl in zip(parts, deltas)]
    M = ca.horzcat(*cols)
    A = ca.mtimes(M, M.T) - s * s * ca.DM.eye(3)
    ref = hr ** 2
    return [A[0, 0] / ref, (A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]) / ref ** 2, ca.det(A) / ref ** 3]


def sigma33(model, deltas: np.ndarray) -> np.ndarray:
    """sigma33 (eq. 280) for gimbal-angle rows ``deltas`` (n, N_cmg)."""
    parts = cmg_sigma_parts(model)
    hr = math.sqrt(sum(hs * hs for _, _, hs in parts))
    out = []
    for dl in np.atleast_2d(deltas):
        M = np.stack([(math.cos(a) * at0 + math.sin(a) * as0) * hs for (at0, as0, hs), a in zip(parts, dl)], axis=1)
        S = np.linalg.svd(M, compute_uv=False)
        S = np.pad(S, (0, 3 - S.size)) if S.size < 3 else S
        out.append(math.sqrt(3.0) * S[2] / hr)
    return np.array(out)
