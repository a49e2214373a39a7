"""Kinematics in body-frame components: device axes and quaternion rates.

Seed references: gimbal rotation of the spin and transverse
axes (eqs. 23-30), quaternion kinematics (eqs. 61-62).
"""
from __future__ import annotations

import sympy as sp


def device_axes(a_s0: sp.Matrix, a_g: sp.Matrix, delta) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """Spin, transverse and gimbal axes at gimbal angle delta.

    A right-handed rotation by delta about a_g applied to the zero-angle axes, with the
    transverse axis a_t0 = a_s0 x a_g (seed Sec. 3.1): a_s = cos(delta) a_s0 - sin(delta) a_t0,
    a_t = cos(delta) a_t0 + sin(delta) a_s0.  Derived here from the rotation itself,
    R = cos d 1 + (1 - cos d) a_g a_g^T + sin d a_g^x, using a_g . a_s0 = 0.
    """
    a_t0 = a_s0.cross(a_g)
    c, s = sp.cos(delta), sp.sin(delta)
    # R a_s0 = c a_s0 + s a_g x a_s0 = c a_s0 - s a_t0, and, for unit a_g with a_g . a_s0 = 0,
    # R a_t0 = c a_t0 + s a_g x (a_s0 x a_g) = c a_t0 + s a_s0.
    a_t = c * a_t0 + s * a_s0
    a_s = c * a_s0 - s * a_t0
    return a_s, a_t, a_g


def quaternion_rate_matrix(q: sp.Matrix) -> sp.Matrix:
    """G(q) with q_dot = 1/2 G(q) omega, scalar-first q (seed eqs. 61-62).

    Derived from q_dot = 1/2 q (x) [0, omega] (body-frame angular velocity, Hamilton product).
    """
    q0, q1, q2, q3 = q
    w = sp.symbols("_w1:4")
    # Hamilton product q (x) (0, w)
    prod = sp.Matrix([
        -q1 * w[0] - q2 * w[1] - q3 * w[2],
        q0 * w[0] + q2 * w[2] - q3 * w[1],
        q0 * w[1] + q3 * w[0] - q1 * w[2],
        q0 * w[2] + q1 * w[1] - q2 * w[0],
    ])
    return prod.jacobian(sp.Matrix(w))
