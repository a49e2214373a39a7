"""Kinetic and potential energy of every body, from the velocity of its mass elements.

Each body is described by a few *local velocity* symbols ell (components of its velocities
in a frame where its mass distribution is simple) and its kinetic energy
T_b = 1/2 int |velocity of the element|^2 dm written in them. The model then maps ell to the
system velocities vbar (ell = Y vbar + ell_0) and assembles Phi = sum Y^T H_b Y.  Nothing here
is copied from the seed's printed energies; each T_b is obtained by integrating the element
velocity:

* rigid hub: element at r moves with v + omega x r; the integrand is expanded in the
  components of r and each monomial replaced by its moment (int dm = m, int r dm = c,
  int r r^T dm = S = 1/2 tr(I) 1 - I, the inverse of I = tr(S) 1 - S);
* gimbal frame and rotor of a device: rigid bodies whose mass centre is fixed in the hub
  (its translational energy is carried by the hub's moments, seed eq. 2), with principal
  axes (a_s, a_t, a_g); the angular velocity components on those axes are
  (a_s.omega [+ omega_swr], a_t.omega, a_g.omega + delta_dot) because the axes are orthonormal;
* Euler-Bernoulli appendage (seed eq. 118 kinematics): in the orthonormal appendage frame
  (e_r = r0/l, e_n = n x r0/l, n) the element at xi = x/l sits at b + xi l e_r + w(xi) e_n,
  w = sum phi_i(xi) nu_i, and moves with u = v + omega x r + w_dot e_n. Writing
  u = sum_k f_k(xi) c_k over the basis f = (1, xi, phi_1..phi_m) gives
  int |u|^2 dm = rho l sum_kl G_kl c_k . c_l with the Gram matrix G_kl = int_0^1 f_k f_l dxi;
* strain energy 1/2 int_0^l EI (v'')^2 dx = 1/2 (EI/l^3) nu^T Khat nu (v'' = phi'' nu / l^2,
  dx = l dxi).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .modes import modal_integrals


@dataclass
class Body:
    """A body's kinetic energy in its local velocity symbols.

    ``T`` is a quadratic form in ``local``; ``local_of`` expresses each local symbol through the
    system velocities, parameters and configuration (linear in the velocities).
    """
    name: str
    local: list[sp.Symbol]
    T: sp.Expr
    local_of: list[sp.Expr]
    aux: dict = None            # auxiliary symbols in T and their expressions (replaced after differentiation)


def _const(x: float):
    if x == 0.0:
        return sp.Integer(0)
    if x == 1.0:
        return sp.Integer(1)
    return sp.Float(repr(x), 17)


def hub_body(mass, first_moment: sp.Matrix, inertia: sp.Matrix, omega: sp.Matrix, v: sp.Matrix) -> Body:
    """Rigid hub: 1/2 int |v + omega x r|^2 dm by the moment expansion."""
    W = sp.Matrix(sp.symbols("W_hub1:4", real=True))
    U = sp.Matrix(sp.symbols("U_hub1:4", real=True))
    r = sp.Matrix(sp.symbols("_r1:4", real=True))
    u = U + W.cross(r)
    integrand = sp.expand((u.T * u)[0] / 2)
    S = sp.Rational(1, 2) * inertia.trace() * sp.eye(3) - inertia
    T = sp.Integer(0)
    for monom, coeff in sp.Poly(integrand, *r).terms():
        order = sum(monom)
        if order == 0:
            moment = mass
        elif order == 1:
            moment = first_moment[monom.index(1)]
        else:
            idx = [i for i, k in enumerate(monom) for _ in range(k)]
            moment = S[idx[0], idx[1]]
        T += coeff * moment
    return Body("hub", list(W) + list(U), sp.expand(T), list(omega) + list(v))


def device_bodies(index: int, omega: sp.Matrix, a_s, a_t, a_g, delta_dot, omega_swr,
                  I_sw, I_tw, I_sg, I_gg, I_tg) -> list[Body]:
    """Gimbal frame and rotor of device ``index`` about their (common, fixed) mass centre.

    Gimbal frame angular velocity omega + delta_dot a_g; rotor omega + delta_dot a_g + omega_swr a_s.
    Inertias about the principal axes: frame (I_sg, I_tg, I_gg), rotor (I_sw, I_tw, I_tw).
    """
    ws, wt, wg = (a_s.T * omega)[0], (a_t.T * omega)[0], (a_g.T * omega)[0]
    Gs, Gt, Gg = sp.symbols(f"Gs_{index} Gt_{index} Gg_{index}", real=True)
    Rs, Rt, Rg = sp.symbols(f"Rs_{index} Rt_{index} Rg_{index}", real=True)
    frame = Body(f"gimbal_{index}", [Gs, Gt, Gg], (I_sg * Gs**2 + I_tg * Gt**2 + I_gg * Gg**2) / 2,
                 [ws, wt, wg + delta_dot])
    rotor = Body(f"rotor_{index}", [Rs, Rt, Rg], (I_sw * Rs**2 + I_tw * Rt**2 + I_tw * Rg**2) / 2,
                 [ws + omega_swr, wt, wg + delta_dot])
    return [frame, rotor]


def gram_matrix(n_modes: int) -> sp.Matrix:
    """G_kl = int_0^1 f_k f_l dxi over the basis f = (1, xi, phi_1, ..., phi_m)."""
    mi = modal_integrals(n_modes)
    G = sp.zeros(2 + n_modes, 2 + n_modes)
    G[0, 0] = 1
    G[0, 1] = G[1, 0] = sp.Rational(1, 2)
    G[1, 1] = sp.Rational(1, 3)
    for i in range(n_modes):
        G[0, 2 + i] = G[2 + i, 0] = _const(mi.m1[i])
        G[1, 2 + i] = G[2 + i, 1] = _const(mi.m2[i])
        for j in range(n_modes):
            G[2 + i, 2 + j] = _const(mi.M3[i][j])
    return G


def appendage_frame(r0: sp.Matrix, n: sp.Matrix, length) -> sp.Matrix:
    """Columns e_r = r0/l, e_n = n x r0 / l, n (orthonormal when |r0| = l, |n| = 1, n . r0 = 0)."""
    e_r = r0 / length
    e_n = n.cross(r0) / length
    return sp.Matrix.hstack(e_r, e_n, n)


def beam_body(index: int, omega: sp.Matrix, v: sp.Matrix, b: sp.Matrix, r0: sp.Matrix, n: sp.Matrix,
              rho, length, nu: sp.Matrix, mu: sp.Matrix) -> Body:
    """1/2 int_0^l rho |v + omega x r(x) + w_dot(x) e_n|^2 dx in the appendage frame."""
    m = len(nu)
    R = appendage_frame(r0, n, length)
    W = sp.Matrix(sp.symbols(f"W_{index}_1:4", real=True))     # omega in the appendage frame
    U = sp.Matrix(sp.symbols(f"U_{index}_1:4", real=True))     # v in the appendage frame
    B = sp.Matrix(sp.symbols(f"B_{index}_1:4", real=True))     # b in the appendage frame
    e1, e2 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
    coeffs = [U + W.cross(B), W.cross(length * e1)]
    coeffs += [nu[i] * W.cross(e2) + mu[i] * e2 for i in range(m)]
    G = gram_matrix(m)
    total = sp.Integer(0)
    for k in range(len(coeffs)):
        for l in range(k, len(coeffs)):
            if G[k, l] == 0:
                continue
            weight = G[k, l] if k == l else 2 * G[k, l]
            total += weight * sp.expand((coeffs[k].T * coeffs[l])[0])
    T = sp.expand(rho * length * total / 2)
    b_local = R.T * b
    local_of = list(R.T * omega) + list(R.T * v) + list(mu)
    return Body(f"appendage_{index}", list(W) + list(U) + list(mu), T, local_of,
                {B[i]: b_local[i] for i in range(3)})


def beam_potential(EI, length, nu: sp.Matrix) -> sp.Expr:
    """1/2 int_0^l EI (v'')^2 dx with v'' = phi''(xi) nu / l^2 and dx = l dxi."""
    mi = modal_integrals(len(nu))
    m = len(nu)
    Khat = sp.Matrix(m, m, lambda i, j: _const(mi.K[i][j]))
    return EI / length**3 * (nu.T * Khat * nu)[0] / 2
