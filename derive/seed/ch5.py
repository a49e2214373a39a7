"""Chapter 5 of the seed (Ford 1997), eqs. 210-325, transcribed as printed.

Spacecraft reorientations: cluster momentum as the control input (210-220), the Oh-Vadali
Lyapunov law (221-234), momentum-wheel torque distribution (235), the CMG steering
matrices B and D (236-246), SR / SVD / SDA steering (247-271), the singularity avoidance
parameter (272-282), stationary platform conditions (283-311) and Lyapunov control with
stationary-platform weighting (312-325).

Rules of this module
--------------------
* Every function is the *printed* form, in seed notation, numpy only.  Nothing here is
  derived; a reading decision (a dot, subscript or transpose the scan evidently lost) is
  stated in the docstring, and only such obvious losses are repaired -- a sign, a factor or
  a bracket is never changed.  The check (flexmex.derive.check.equations_ch5 / claims) compares
  these forms with independent computations.
* Shapes: body vectors are (3,), device columns are (N,), axis matrices A_s, A_t, A_g are
  (3, N), diagonal N x N inertia matrices (I_t, I_s, I_g, I_sw, ...) are passed as their
  diagonals, shape (N,).  Quaternions are scalar first, q = [q0, q1, q2, q3] (eq. 363).
* ``star(u, v)`` is the seed's term-by-term product (eq. 60).
"""
from __future__ import annotations

import numpy as np

# ----------------------------------------------------------------------------- notation

def _arr(v):
    """v as a float array -- or a complex one, so that the check's complex-step derivatives pass through."""
    v = np.asarray(v)
    return v.astype(np.result_type(v.dtype, float), copy=False)


def _x(v):
    """v^x of seed eq. 340 (used by the printed forms below)."""
    v = _arr(v)
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _G(q):
    """G(q) of seed eq. 62 (used by eqs. 225-234)."""
    q0, q1, q2, q3 = _arr(q)
    return np.array([[-q1, -q2, -q3],
                     [q0, -q3, q2],
                     [q3, q0, -q1],
                     [-q2, q1, q0]])


def star(u, v):
    """u * v term by term (seed eq. 60)."""
    return _arr(u) * _arr(v)


def _d(x):
    return np.diag(_arr(x))


PRINTED: dict[str, str] = {}


def _p(key: str, latex: str) -> None:
    PRINTED[key] = latex


# ----------------------------------------------------------------------------- 5.1

_p("eq210", r"\mathbf{h} = \mathbf{J}\boldsymbol{\omega} + \mathbf{h}_c")
_p("eq211", r"\mathbf{J}_{gmw} = \mathbf{I} + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T + \mathbf{A}_s \mathbf{I}_{sg} \mathbf{A}_s^T")
_p("eq212", r"\mathbf{h}_c = \mathbf{A}_s \mathbf{h}_{swa} + \mathbf{A}_g \mathbf{h}_{ga}")
_p("eq213", r"\dot{\boldsymbol{\omega}} = \mathbf{J}^{-1}(-\boldsymbol{\omega}^\times(\mathbf{J}\boldsymbol{\omega} + \mathbf{h}_c) - \dot{\mathbf{J}}\boldsymbol{\omega} - \dot{\mathbf{h}}_c)")
_p("eq214", r"\dot{\mathbf{h}}_c = \dot{\mathbf{A}}_s \mathbf{h}_{swa} + \mathbf{A}_s \dot{\mathbf{h}}_{swa} + \mathbf{A}_g \dot{\mathbf{h}}_{ga} = -\mathbf{A}_t \text{diag}(\dot{\delta}) \mathbf{h}_{swa} + \mathbf{A}_s \dot{\mathbf{h}}_{swa} + \mathbf{A}_g \dot{\mathbf{h}}_{ga}")
_p("eq215", r"\mathbf{A}_g \mathbf{h}_{ga} = \mathbf{A}_g \mathbf{h}_{gr} + \mathbf{A}_g \mathbf{I}_g \mathbf{A}_g^T \boldsymbol{\omega}")
_p("eq216", r"\mathbf{J}_{mw} = \mathbf{I} + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T + \mathbf{A}_s \mathbf{I}_{sg} \mathbf{A}_s^T + \mathbf{A}_g \mathbf{I}_g \mathbf{A}_g^T")
_p("eq217", r"\dot{\mathbf{h}}_c = \mathbf{A}_s \dot{\mathbf{h}}_{swa} = \mathbf{A}_s \mathbf{0} \mathbf{g}_w")
_p("eq218", r"\mathbf{A}_s \mathbf{h}_{swa} = \mathbf{A}_s \mathbf{h}_{swr} + \mathbf{A}_s \mathbf{I}_{sw} \mathbf{A}_s^T \boldsymbol{\omega}")
_p("eq219", r"\mathbf{J}_{cm,g} = \mathbf{I} + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T + \mathbf{A}_s \mathbf{I}_s \mathbf{A}_s^T + \mathbf{A}_g \mathbf{I}_g \mathbf{A}_g^T")
_p("eq220", r"\dot{\mathbf{h}}_c = -\mathbf{A}_t \text{diag}(\dot{\boldsymbol{\delta}}) \mathbf{h}_{swr} + \mathbf{A}_g \dot{\mathbf{h}}_{gr} = -\mathbf{A}_t \text{diag}(\mathbf{h}_{swr}) \dot{\boldsymbol{\delta}} + \mathbf{A}_g \mathbf{I}_g \ddot{\boldsymbol{\delta}}")


def eq_210(J, omega, h_c):
    r"""h = J omega + h_c  (eq. 210)."""
    return np.asarray(J) @ np.asarray(omega) + np.asarray(h_c)


def eq_211(I, A_t, I_t, A_s, I_sg):
    r"""J_gmw = I + A_t I_t A_t^T + A_s I_sg A_s^T  (eq. 211)."""
    return np.asarray(I) + A_t @ _d(I_t) @ A_t.T + A_s @ _d(I_sg) @ A_s.T


def eq_212(A_s, h_swa, A_g, h_ga):
    r"""h_c = A_s h_swa + A_g h_ga  (eq. 212)."""
    return A_s @ np.asarray(h_swa) + A_g @ np.asarray(h_ga)


def eq_213(J, J_dot, omega, h_c, h_c_dot):
    r"""omega_dot = J^{-1}(-omega^x (J omega + h_c) - J_dot omega - h_c_dot)  (eq. 213)."""
    J = np.asarray(J)
    return np.linalg.solve(J, -_x(omega) @ (J @ omega + h_c) - np.asarray(J_dot) @ omega - h_c_dot)


def eq_214(A_t, A_s, A_g, delta_dot, h_swa, h_swa_dot, h_ga_dot):
    r"""h_c_dot = -A_t diag(delta_dot) h_swa + A_s h_swa_dot + A_g h_ga_dot  (eq. 214, 2nd line).

    Reading: the scan prints diag(\dot\delta); the first line uses A_s_dot = -A_t diag(delta_dot)
    (eq. 31).
    """
    return -A_t @ _d(delta_dot) @ h_swa + A_s @ h_swa_dot + A_g @ h_ga_dot


def eq_215(A_g, h_gr, I_g, omega):
    r"""A_g h_ga = A_g h_gr + A_g I_g A_g^T omega  (eq. 215); returns the right side."""
    return A_g @ h_gr + A_g @ _d(I_g) @ A_g.T @ omega


def eq_216(I, A_t, I_t, A_s, I_sg, A_g, I_g):
    r"""J_mw = I + A_t I_t A_t^T + A_s I_sg A_s^T + A_g I_g A_g^T  (eq. 216)."""
    return np.asarray(I) + A_t @ _d(I_t) @ A_t.T + A_s @ _d(I_sg) @ A_s.T + A_g @ _d(I_g) @ A_g.T


def eq_217(A_s0, g_w):
    r"""h_c_dot = A_s h_swa_dot = A_{s0} g_w  (eq. 217).

    Reading: the scan prints "A_s 0 g_w"; read as A_{s0} g_w (for momentum wheels A_s = A_s0,
    eq. 82, and h_swa_dot = g_w, eq. 79).
    """
    return A_s0 @ np.asarray(g_w)


def eq_218(A_s, h_swr, I_sw, omega):
    r"""A_s h_swa = A_s h_swr + A_s I_sw A_s^T omega  (eq. 218); returns the right side."""
    return A_s @ h_swr + A_s @ _d(I_sw) @ A_s.T @ omega


def eq_219(I, A_t, I_t, A_s, I_s, A_g, I_g):
    r"""J_cmg = I + A_t I_t A_t^T + A_s I_s A_s^T + A_g I_g A_g^T  (eq. 219; printed "J_{cm,g}")."""
    return np.asarray(I) + A_t @ _d(I_t) @ A_t.T + A_s @ _d(I_s) @ A_s.T + A_g @ _d(I_g) @ A_g.T


def eq_220(A_t, h_swr, delta_dot, A_g, I_g, delta_ddot):
    r"""h_c_dot = -A_t diag(h_swr) delta_dot + A_g I_g delta_ddot  (eq. 220, 2nd line)."""
    return -A_t @ _d(h_swr) @ delta_dot + A_g @ _d(I_g) @ delta_ddot


def eq_220_line1(A_t, delta_dot, h_swr, A_g, h_gr_dot):
    r"""h_c_dot = -A_t diag(delta_dot) h_swr + A_g h_gr_dot  (eq. 220, 1st line)."""
    return -A_t @ _d(delta_dot) @ h_swr + A_g @ h_gr_dot


# ----------------------------------------------------------------------------- 5.2 Lyapunov law

_p("eq221", r"V = k_0 \mathbf{e}_1^T \mathbf{e}_1 + \frac{1}{2} \mathbf{e}_2^T \mathbf{J} \mathbf{e}_2")
_p("eq222", r"\mathbf{e}_1 = \mathbf{q} - \mathbf{q}_f")
_p("eq223", r"\mathbf{e}_2 = \boldsymbol{\omega} - \boldsymbol{\omega}_f")
_p("eq224", r"\dot{V} = 2k_0(\dot{\mathbf{q}} - \dot{\mathbf{q}}_f)^T(\mathbf{q} - \mathbf{q}_f) + (\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \mathbf{J}(\dot{\boldsymbol{\omega}} - \dot{\boldsymbol{\omega}}_f) + \frac{1}{2}(\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \dot{\mathbf{J}}(\boldsymbol{\omega} - \boldsymbol{\omega}_f)")
_p("eq225", r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}")
_p("eq226", r"\dot{\mathbf{q}}_f = \frac{1}{2} \mathbf{G}(\mathbf{q}_f) \boldsymbol{\omega}_f")
_p("eq227", r"\mathbf{G}^T(\mathbf{q})\mathbf{q} = \mathbf{G}^T(\mathbf{q}_f)\mathbf{q}_f = \mathbf{0}")
_p("eq228", r"\mathbf{G}^T(\mathbf{q}_f)\mathbf{q} = -\mathbf{G}^T(\mathbf{q})\mathbf{q}_f")
_p("eq229", r"\dot{V} = -(\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \left(-k_0 \mathbf{G}^T(\mathbf{q}_f)\mathbf{q} + \mathbf{J}\dot{\boldsymbol{\omega}}_f - \mathbf{J}\dot{\boldsymbol{\omega}} + \frac{1}{2}\dot{\mathbf{J}}\boldsymbol{\omega}_f - \frac{1}{2}\dot{\mathbf{J}}\boldsymbol{\omega} \right)")
_p("eq230", r"-k_0 \mathbf{G}^T(\mathbf{q}_f) \mathbf{q} + \mathbf{J} \dot{\boldsymbol{\omega}}_f - \mathbf{J} \dot{\boldsymbol{\omega}} - \frac{1}{2} \dot{\mathbf{J}} \boldsymbol{\omega} + \frac{1}{2} \dot{\mathbf{J}} \boldsymbol{\omega}_f = \mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f)")
_p("eq231", r"\dot{V} = -(\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f)")
_p("eq232", r"\dot{\mathbf{h}}_c = \mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f) + k_0 \mathbf{G}^T(\mathbf{q}_f) \mathbf{q} - \mathbf{J} \dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}^\times (\mathbf{J} \boldsymbol{\omega} + \mathbf{h}_c) - \frac{1}{2} \dot{\mathbf{J}} (\boldsymbol{\omega} + \boldsymbol{\omega}_f)")
_p("eq233", r"K_{1,ii} = \sqrt{2J_{ii}k_0}")
_p("eq232b", r"\dot{\mathbf{h}}_c = k_0 \mathbf{G}^T(\mathbf{q}_f) \mathbf{q} - \mathbf{J} \dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}_f^\times (\mathbf{J} \boldsymbol{\omega}_f + \mathbf{h}_c) - \dot{\mathbf{J}} \boldsymbol{\omega}_f \quad(\text{unnumbered, } \omega=\omega_f)")
_p("eq234", r"\dot{\mathbf{h}}_c = \mathbf{K}_1\boldsymbol{\omega} + k_0 \mathbf{G}^T(\mathbf{q}_f)\mathbf{q} - \boldsymbol{\omega}^\times(\mathbf{J}\boldsymbol{\omega} + \mathbf{h}_c)")
_p("eq235", r"\mathbf{g}_w = \mathbf{A}_s^T(\mathbf{A}_s\mathbf{A}_s^T)^{-1}\dot{\mathbf{h}}_c")


def G(q):
    """G(q), seed eq. 62 (the matrix of eqs. 225-234)."""
    return _G(q)


def eq_221(k0, e1, e2, J):
    r"""V = k0 e1^T e1 + 1/2 e2^T J e2  (eq. 221)."""
    return k0 * float(e1 @ e1) + 0.5 * float(e2 @ np.asarray(J) @ e2)


def eq_222_223(q, q_f, omega, omega_f):
    r"""e1 = q - q_f, e2 = omega - omega_f  (eqs. 222, 223)."""
    return np.asarray(q) - q_f, np.asarray(omega) - omega_f


def eq_224(k0, q, q_f, q_dot, q_f_dot, omega, omega_f, J, J_dot, omega_dot, omega_f_dot):
    r"""V_dot = 2k0 (q_dot - q_f_dot)^T (q - q_f) + e2^T J (omega_dot - omega_f_dot) + 1/2 e2^T J_dot e2  (eq. 224)."""
    e2 = np.asarray(omega) - omega_f
    return (2 * k0 * float((q_dot - q_f_dot) @ (q - q_f)) + float(e2 @ J @ (omega_dot - omega_f_dot))
            + 0.5 * float(e2 @ J_dot @ e2))


def eq_225_226(q, omega):
    r"""q_dot = 1/2 G(q) omega  (eq. 225; eq. 226 is the same map for q_f, omega_f)."""
    return 0.5 * _G(q) @ np.asarray(omega)


def eq_227(q):
    r"""G^T(q) q  -- printed to be 0 (eq. 227)."""
    return _G(q).T @ np.asarray(q)


def eq_228(q, q_f):
    r"""(G^T(q_f) q, -G^T(q) q_f) -- printed to be equal (eq. 228)."""
    return _G(q_f).T @ q, -_G(q).T @ q_f


def eq_229(k0, q, q_f, omega, omega_f, J, J_dot, omega_dot, omega_f_dot):
    r"""V_dot = -e2^T(-k0 G^T(q_f) q + J omega_f_dot - J omega_dot + 1/2 J_dot omega_f - 1/2 J_dot omega)  (eq. 229)."""
    e2 = np.asarray(omega) - omega_f
    bracket = (-k0 * _G(q_f).T @ q + J @ omega_f_dot - J @ omega_dot + 0.5 * J_dot @ omega_f
               - 0.5 * J_dot @ omega)
    return -float(e2 @ bracket)


def eq_230(k0, q, q_f, omega, omega_f, J, J_dot, omega_dot, omega_f_dot, K1):
    r"""(left side, right side) of eq. 230."""
    lhs = (-k0 * _G(q_f).T @ q + J @ omega_f_dot - J @ omega_dot - 0.5 * J_dot @ omega
           + 0.5 * J_dot @ omega_f)
    return lhs, np.asarray(K1) @ (omega - omega_f)


def eq_231(K1, omega, omega_f):
    r"""V_dot = -e2^T K1 e2  (eq. 231)."""
    e2 = np.asarray(omega) - omega_f
    return -float(e2 @ np.asarray(K1) @ e2)


def eq_232(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c, J_dot):
    r"""h_c_dot = K1 e2 + k0 G^T(q_f) q - J omega_f_dot - omega^x (J omega + h_c) - 1/2 J_dot (omega + omega_f)  (eq. 232)."""
    return (np.asarray(K1) @ (omega - omega_f) + k0 * _G(q_f).T @ q - J @ omega_f_dot
            - _x(omega) @ (J @ omega + h_c) - 0.5 * J_dot @ (omega + omega_f))


def eq_232b(k0, q_f, q, J, omega_f_dot, omega_f, h_c, J_dot):
    r"""Unnumbered equation after 233: h_c_dot at omega = omega_f."""
    return k0 * _G(q_f).T @ q - J @ omega_f_dot - _x(omega_f) @ (J @ omega_f + h_c) - J_dot @ omega_f


def eq_233(J, k0):
    r"""K_{1,ii} = sqrt(2 J_ii k0)  (eq. 233); returns diag(K1)."""
    return np.diag(np.sqrt(2.0 * np.diag(np.asarray(J)) * k0))


def eq_234(K1, omega, k0, q_f, q, J, h_c):
    r"""h_c_dot = K1 omega + k0 G^T(q_f) q - omega^x (J omega + h_c)  (eq. 234)."""
    return np.asarray(K1) @ omega + k0 * _G(q_f).T @ q - _x(omega) @ (J @ omega + h_c)


def eq_235(A_s, h_c_dot):
    r"""g_w = A_s^T (A_s A_s^T)^{-1} h_c_dot  (eq. 235)."""
    return A_s.T @ np.linalg.solve(A_s @ A_s.T, h_c_dot)


# ----------------------------------------------------------------------------- CMG: B, D

_p("eq236", r"\dot{\mathbf{h}}_c + \frac{1}{2}\dot{\mathbf{J}}_{cmg}(\boldsymbol{\omega} + \boldsymbol{\omega}_f) = \mathbf{K}_1(\boldsymbol{\omega} - \boldsymbol{\omega}_f) + k_0 \mathbf{G}^T(\mathbf{q}_f)\mathbf{q} - \mathbf{J}_{cmg}\dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}^\times(\mathbf{J}_{cmg}\boldsymbol{\omega} + \mathbf{h}_c)")
_p("eq237", r"\mathbf{B}\ddot{\boldsymbol{\delta}} + \mathbf{D}\dot{\boldsymbol{\delta}} = \mathbf{K}_1(\boldsymbol{\omega} - \boldsymbol{\omega}_f) + k_0\mathbf{G}^T(\mathbf{q}_f)\mathbf{q} - \mathbf{J}_{cmg}\dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}^\times(\mathbf{J}_{cmg}\boldsymbol{\omega} + \mathbf{h}_c)")
_p("eq238", r"\mathbf{B} = \mathbf{A}_g\mathbf{I}_g")
_p("eq239", r"\mathbf{D}\dot{\boldsymbol{\delta}} = \frac{1}{2}\dot{\mathbf{J}}_{cmg}(\boldsymbol{\omega} + \boldsymbol{\omega}_f) - \mathbf{A}_t\text{diag}(\mathbf{h}_{swr})\dot{\boldsymbol{\delta}}")
_p("eq240", r"\dot{\mathbf{J}}_{cmg} = \mathbf{A}_s\text{diag}\dot{\mathbf{I}}_t\mathbf{A}_t^T + \mathbf{A}_t\text{diag}\dot{\mathbf{I}}_t\mathbf{A}_s^T - \mathbf{A}_t\text{diag}\dot{\mathbf{I}}_s\mathbf{A}_s^T - \mathbf{A}_s\text{diag}\dot{\mathbf{I}}_s\mathbf{A}_t^T = \mathbf{A}_s\text{diag}\dot{\boldsymbol{\delta}}(\mathbf{I}_t - \mathbf{I}_s)\mathbf{A}_t^T + \mathbf{A}_t\text{diag}\dot{\boldsymbol{\delta}}(\mathbf{I}_t - \mathbf{I}_s)\mathbf{A}_s^T")
_p("eq241", r"\mathbf{A}_s\text{diag}\dot{\boldsymbol{\delta}}(\mathbf{I}_t - \mathbf{I}_s)\mathbf{A}_t^T(\boldsymbol{\omega} + \boldsymbol{\omega}_f) = \sum_{j=1}^N \mathbf{a}_{sj}\mathbf{a}_{tj}^T(\boldsymbol{\omega} + \boldsymbol{\omega}_f)(I_{tj} - I_{sj})\dot{\delta}_j = [\mathbf{a}_{s1}\mathbf{a}_{t1}^T(\boldsymbol{\omega} + \boldsymbol{\omega}_f) \cdots] (\mathbf{I}_t - \mathbf{I}_s)\dot{\boldsymbol{\delta}}")
_p("eq242", r"\mathbf{D} = -\mathbf{A}_t\text{diag}(\mathbf{h}_{swr}) + \frac{1}{2} \left[ (\mathbf{a}_{s1}\mathbf{a}_{t1}^T + \mathbf{a}_{t1}\mathbf{a}_{s1}^T)(\boldsymbol{\omega} + \boldsymbol{\omega}_f) \cdots (\mathbf{a}_{sN}\mathbf{a}_{tN}^T + \mathbf{a}_{tN}\mathbf{a}_{sN}^T)(\boldsymbol{\omega} + \boldsymbol{\omega}_f) \right] (\mathbf{I}_t - \mathbf{I}_s)")
_p("eq243", r"\mathbf{D}\dot{\boldsymbol{\delta}} = \mathbf{K}_1(\boldsymbol{\omega} - \boldsymbol{\omega}_f) + k_0\mathbf{G}^T(\mathbf{q}_f)\mathbf{q} - \mathbf{J}_{cmg}\dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}^\times(\mathbf{J}_{cmg}\boldsymbol{\omega} + \mathbf{h}_c)")
_p("eq244", r"\ddot{\boldsymbol{\delta}} = \mathbf{K}_\delta(\dot{\boldsymbol{\delta}}_{des} - \dot{\boldsymbol{\delta}})")
_p("eq245", r"\mathbf{g}_g = \mathbf{I}_g\ddot{\boldsymbol{\delta}} + \mathbf{I}_g\mathbf{A}_g^T\dot{\boldsymbol{\omega}} - ((\mathbf{I}_t - \mathbf{I}_s)\mathbf{A}_s^T\boldsymbol{\omega} - \mathbf{h}_{swr} \star (\mathbf{A}_t^T\boldsymbol{\omega}))")
_p("eq246", r"\dot{\boldsymbol{\delta}}_{des} = \mathbf{D}^\dagger\mathbf{l}_r")


def eq_236(h_c_dot, J_dot, omega, omega_f, K1, k0, q_f, q, J, omega_f_dot, h_c):
    r"""(left, right) of eq. 236."""
    lhs = h_c_dot + 0.5 * J_dot @ (omega + omega_f)
    rhs = (np.asarray(K1) @ (omega - omega_f) + k0 * _G(q_f).T @ q - J @ omega_f_dot
           - _x(omega) @ (J @ omega + h_c))
    return lhs, rhs


def eq_237(B, D, delta_ddot, delta_dot, K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c):
    r"""(left, right) of eq. 237: B delta_ddot + D delta_dot = l_r."""
    lhs = B @ delta_ddot + D @ delta_dot
    return lhs, eq_243(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c)


def eq_238(A_g, I_g):
    r"""B = A_g I_g  (eq. 238)."""
    return A_g @ _d(I_g)


def eq_239(J_dot, omega, omega_f, A_t, h_swr, delta_dot):
    r"""D delta_dot = 1/2 J_dot (omega + omega_f) - A_t diag(h_swr) delta_dot  (eq. 239)."""
    return 0.5 * J_dot @ (omega + omega_f) - A_t @ _d(h_swr) @ delta_dot


def eq_240(A_s, A_t, delta_dot, I_t, I_s):
    r"""J_dot_cmg = A_s diag(delta_dot)(I_t - I_s) A_t^T + A_t diag(delta_dot)(I_t - I_s) A_s^T  (eq. 240, 2nd line)."""
    M = _d(delta_dot) @ _d(np.asarray(I_t) - I_s)
    return A_s @ M @ A_t.T + A_t @ M @ A_s.T


def eq_240_line1(A_s, A_t, delta_dot, I_t, I_s):
    r"""First line of eq. 240.

    Reading: the scan prints "diag \dot I_t"; the inertias are constant, so it is read as
    diag(delta_dot) I_t (the dot belongs to delta, lost with it), likewise for I_s.
    """
    dd = _d(delta_dot)
    return (A_s @ dd @ _d(I_t) @ A_t.T + A_t @ dd @ _d(I_t) @ A_s.T
            - A_t @ dd @ _d(I_s) @ A_s.T - A_s @ dd @ _d(I_s) @ A_t.T)


def eq_241(A_s, A_t, delta_dot, I_t, I_s, w):
    r"""The three members of eq. 241 (w = omega + omega_f)."""
    a = A_s @ _d(delta_dot) @ _d(np.asarray(I_t) - I_s) @ A_t.T @ w
    N = A_s.shape[1]
    b = sum(A_s[:, j] * (A_t[:, j] @ w) * (I_t[j] - I_s[j]) * delta_dot[j] for j in range(N))
    M = np.column_stack([A_s[:, j] * (A_t[:, j] @ w) for j in range(N)])
    c = M @ _d(np.asarray(I_t) - I_s) @ delta_dot
    return a, b, c


def eq_242(A_s, A_t, h_swr, omega, omega_f, I_t, I_s):
    r"""D = -A_t diag(h_swr) + 1/2 [(a_sj a_tj^T + a_tj a_sj^T)(omega + omega_f)]_j (I_t - I_s)  (eq. 242)."""
    w = np.asarray(omega) + omega_f
    N = A_s.shape[1]
    M = np.column_stack([(np.outer(A_s[:, j], A_t[:, j]) + np.outer(A_t[:, j], A_s[:, j])) @ w
                         for j in range(N)])
    return -A_t @ _d(h_swr) + 0.5 * M @ _d(np.asarray(I_t) - I_s)


def eq_243(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c):
    r"""l_r = K1 e2 + k0 G^T(q_f) q - J omega_f_dot - omega^x (J omega + h_c)  (right side of eqs. 237, 243)."""
    return (np.asarray(K1) @ (omega - omega_f) + k0 * _G(q_f).T @ q - J @ omega_f_dot
            - _x(omega) @ (J @ omega + h_c))


def eq_244(K_delta, delta_dot_des, delta_dot):
    r"""delta_ddot = K_delta (delta_dot_des - delta_dot)  (eq. 244)."""
    return np.asarray(K_delta) @ (delta_dot_des - delta_dot)


def eq_245(I_g, delta_ddot, A_g, omega_dot, I_t, I_s, A_s, omega, h_swr, A_t):
    r"""g_g = I_g delta_ddot + I_g A_g^T omega_dot - ((I_t - I_s) A_s^T omega - h_swr * (A_t^T omega))  (eq. 245).

    As printed, with the usual precedence: the term-by-term product * binds h_swr and
    A_t^T omega only, so the first term inside the outer bracket is NOT multiplied by
    A_t^T omega (compare eq. 87, where the bracket closes before the star).
    """
    return (_d(I_g) @ delta_ddot + _d(I_g) @ A_g.T @ omega_dot
            - (_d(np.asarray(I_t) - I_s) @ A_s.T @ omega - star(h_swr, A_t.T @ omega)))


def eq_246(D, l_r):
    r"""delta_dot_des = D^dagger l_r  (eq. 246); the Moore-Penrose pseudoinverse."""
    return np.linalg.pinv(D) @ l_r


# ----------------------------------------------------------------------------- 5.3 SR, SVD, SDA

_p("eq247", r"\delta_{\text{des}} = \mathbf{D}^{-1}\mathbf{l}_r")
_p("eq248", r"\dot{\boldsymbol{\delta}}_{\text{des}} = \mathbf{D}^T(\mathbf{D}\mathbf{D}^T)^{-1}\mathbf{l}_r")
_p("eq249", r"\dot{\boldsymbol{\delta}}_{\text{des}} = \mathbf{D}^T(\mathbf{D}\mathbf{D}^T + \alpha\mathbf{1})^{-1}\mathbf{l}_r")
_p("eq250", r"\alpha = \alpha_o e^{-\det(\mathbf{D}\mathbf{D}^T)}")
_p("eq251", r"\mathbf{D} = \mathbf{USV}^T")
_p("eq252", r"S_{11} \geq S_{22} \geq \dots \geq S_{mm} \geq 0")
_p("eq253", r"\mathbf{D}^{-1} = \mathbf{VS}^{-1}\mathbf{U}^T")
_p("eq254", r"\mathbf{D}^\dagger = \mathbf{V}_t \mathbf{S}_t^{-1} \mathbf{U}^T")
_p("eq255", r"\mathbf{D}^T(\mathbf{DD}^T + \alpha\mathbf{1})^{-1} = \mathbf{VS}^T\mathbf{U}^T(\mathbf{USS}^T\mathbf{U}^T + \alpha\mathbf{UU}^T)^{-1} = \mathbf{V}\mathbf{S}^T(\mathbf{S}\mathbf{S}^T + \alpha\mathbf{1})^{-1}\mathbf{U}^T = \mathbf{V}_i\mathbf{S}_i(\mathbf{S}_i^2 + \alpha\mathbf{1})^{-1}\mathbf{U}^T")
_p("eq256", r"\mathbf{S}^T(\mathbf{S}\mathbf{S}^T + \alpha\mathbf{1})^{-1} = \text{diag} \left(\frac{S_{11}}{S_{11}^2 + \alpha}, \dots, \frac{S_{mm}}{S_{mm}^2 + \alpha} \right)")
_p("eq257", r"\equiv \mathbf{S}_{\text{SR}}^\dagger")
_p("eq258", r"\mathbf{D}\mathbf{D}^T = \mathbf{U}\mathbf{S}^T\mathbf{S}\mathbf{U}^T")
_p("eq259", r"\det(\mathbf{D}\mathbf{D}^T) = \det(\mathbf{U}) \cdot \det(\mathbf{S}^T\mathbf{S}) \cdot \det(\mathbf{U}^T) = \det(\mathbf{S}^T\mathbf{S}) = \prod_{i=1}^m S_{ii}^2")
_p("eq260", r"\mathbf{l}_r = \mathbf{U}\mathbf{S}\mathbf{V}^T\dot{\boldsymbol{\delta}}_{\text{des}}")
_p("eq261", r"\mathbf{U}^T\mathbf{l}_r = \mathbf{S}\mathbf{V}^T\dot{\boldsymbol{\delta}}_{\text{des}}")
_p("eq262", r"\dot{\boldsymbol{\delta}}_{\text{des}} = \mathbf{V}_t \mathbf{S}_{\text{SDA}}^\dagger \mathbf{U}^T \mathbf{l}_r")
_p("eq263", r"\mathbf{S}_{\text{SDA}}^\dagger = \text{diag} \left( \frac{1}{S_{11}}, \frac{1}{S_{22}}, \frac{S_{33}}{S_{33}^2 + \alpha} \right)")
_p("eq264", r"\mathbf{l}_p = \mathbf{D}\dot{\boldsymbol{\delta}} = \mathbf{U}\mathbf{S}\mathbf{V}^T\dot{\boldsymbol{\delta}} = \mathbf{U}\mathbf{S}_t\mathbf{V}_t^T\dot{\boldsymbol{\delta}}")
_p("eq265", r"\mathbf{l}_{pSR} = \mathbf{U} \mathbf{S}_t \mathbf{S}_{SR}^\dagger \mathbf{U}^T \mathbf{l}_r")
_p("eq266", r"\mathbf{l}_r - \mathbf{l}_{pSR} = \mathbf{U} (\mathbf{1} - \mathbf{S}_t \mathbf{S}_{SR}^\dagger) \mathbf{U}^T \mathbf{l}_r")
_p("eq267", r"\|\mathbf{l}_r - \mathbf{l}_{pSR}\| = \left\| \text{diag}\left(\frac{\alpha}{S_{11}^2 + \alpha}, \frac{\alpha}{S_{22}^2 + \alpha}, \frac{\alpha}{S_{33}^2 + \alpha}\right) \mathbf{U}^T \mathbf{l}_r \right\|")
_p("eq268", r"\|\mathbf{l}_r - \mathbf{l}_{pSDA}\| = \left\| \text{diag}\left(0, 0, \frac{\alpha}{S_{33}^2 + \alpha}\right) \mathbf{U}^T \mathbf{l}_r \right\|")
_p("eq269", r"\frac{\alpha}{S_{11}^2 + \alpha} \leq \frac{\|\mathbf{l}_r - \mathbf{l}_{pSR}\|}{\|\mathbf{l}_r\|} \leq \frac{\alpha}{S_{33}^2 + \alpha}")
_p("eq270", r"0 \leq \frac{\|\mathbf{l}_r - \mathbf{l}_{p_{SDA}}\|}{\|\mathbf{l}_r\|} \leq \frac{\alpha}{S_{33}^2 + \alpha}")
_p("eq271", r"\|\mathbf{l}_r - \mathbf{l}_{p_{SDA}}\| \leq \|\mathbf{l}_r - \mathbf{l}_{p_{SR}}\|")


def eq_247(D, l_r):
    r"""delta_dot_des = D^{-1} l_r  (eq. 247).  Reading: the scan lost the dot on delta."""
    return np.linalg.solve(D, l_r)


def eq_248(D, l_r):
    r"""delta_dot_des = D^T (D D^T)^{-1} l_r  (eq. 248)."""
    return D.T @ np.linalg.solve(D @ D.T, l_r)


def eq_249(D, l_r, alpha):
    r"""SR law: delta_dot_des = D^T (D D^T + alpha 1)^{-1} l_r  (eq. 249)."""
    return D.T @ np.linalg.solve(D @ D.T + alpha * np.eye(D.shape[0]), l_r)


def eq_250(alpha0, D):
    r"""alpha = alpha_0 exp(-det(D D^T))  (eq. 250)."""
    return alpha0 * np.exp(-np.linalg.det(D @ D.T))


def eq_251_252(D):
    r"""D = U S V^T with S (m x n) diagonal, S_11 >= ... >= S_mm >= 0  (eqs. 251, 252).

    Returns U (m x m), S (m x n), V (n x n).
    """
    U, s, Vt = np.linalg.svd(D)
    S = np.zeros(D.shape)
    S[: len(s), : len(s)] = np.diag(s)
    return U, S, Vt.T


def eq_253(V, S, U):
    r"""D^{-1} = V S^{-1} U^T  (eq. 253, square D)."""
    return V @ np.linalg.inv(S) @ U.T


def eq_254(V_t, S_t, U):
    r"""D^dagger = V_t S_t^{-1} U^T  (eq. 254); V_t = first m columns of V, S_t = m x m block."""
    return V_t @ np.linalg.inv(S_t) @ U.T


def eq_255(D, alpha, U, S, V):
    r"""The four members of eq. 255 (S is m x n).  Reading: the last member's subscript "i" is
    the truncation subscript "t" of eq. 254 (V_t, S_t)."""
    m = D.shape[0]
    one = np.eye(m)
    a = D.T @ np.linalg.inv(D @ D.T + alpha * one)
    b = V @ S.T @ U.T @ np.linalg.inv(U @ S @ S.T @ U.T + alpha * U @ U.T)
    c = V @ S.T @ np.linalg.inv(S @ S.T + alpha * one) @ U.T
    St = S[:, :m]
    d = V[:, :m] @ St @ np.linalg.inv(St @ St + alpha * one) @ U.T
    return a, b, c, d


def eq_256_257(s, alpha):
    r"""S_SR^dagger = diag(S_ii / (S_ii^2 + alpha))  (eqs. 256, 257); s = singular values."""
    s = np.asarray(s, float)
    return np.diag(s / (s ** 2 + alpha))


def eq_258(U, S):
    r"""D D^T = U S^T S U^T  (eq. 258) as printed; S is m x n, so S^T S is n x n and the
    product is conformable only when n = m."""
    return U @ (S.T @ S) @ U.T


def eq_259(U, S):
    r"""The members of eq. 259 as printed: det(U) det(S^T S) det(U^T), det(S^T S), prod S_ii^2."""
    StS = S.T @ S
    m = S.shape[0]
    return (np.linalg.det(U) * np.linalg.det(StS) * np.linalg.det(U.T), np.linalg.det(StS),
            float(np.prod(np.diag(S[:, :m]) ** 2)))


def eq_260_261(U, S, V, delta_dot):
    r"""l_r = U S V^T delta_dot (eq. 260) and U^T l_r = S V^T delta_dot (eq. 261)."""
    return U @ S @ V.T @ delta_dot, S @ V.T @ delta_dot


def eq_262_263_sda(D, l_r, alpha):
    r"""SDA law: delta_dot_des = V_t S_SDA^dagger U^T l_r with
    S_SDA^dagger = diag(1/S_11, 1/S_22, S_33/(S_33^2 + alpha))  (eqs. 262, 263; 3 x N D)."""
    U, s, Vt = np.linalg.svd(D)
    Sd = np.diag([1.0 / s[0], 1.0 / s[1], s[2] / (s[2] ** 2 + alpha)])
    return Vt.T[:, :3] @ Sd @ U.T @ l_r


def eq_264(U, S_t, V_t, delta_dot):
    r"""l_p = U S_t V_t^T delta_dot  (eq. 264, last member)."""
    return U @ S_t @ V_t.T @ delta_dot


def eq_265(U, S_t, S_SR, l_r):
    r"""l_pSR = U S_t S_SR^dagger U^T l_r  (eq. 265)."""
    return U @ S_t @ S_SR @ U.T @ l_r


def eq_266(U, S_t, S_SR, l_r):
    r"""l_r - l_pSR = U (1 - S_t S_SR^dagger) U^T l_r  (eq. 266)."""
    return U @ (np.eye(U.shape[0]) - S_t @ S_SR) @ U.T @ l_r


def eq_267(s, alpha, U, l_r):
    r"""||l_r - l_pSR|| = ||diag(alpha/(S_ii^2 + alpha)) U^T l_r||  (eq. 267)."""
    s = np.asarray(s, float)
    return float(np.linalg.norm(np.diag(alpha / (s ** 2 + alpha)) @ U.T @ l_r))


def eq_268(s, alpha, U, l_r):
    r"""||l_r - l_pSDA|| = ||diag(0, 0, alpha/(S_33^2 + alpha)) U^T l_r||  (eq. 268)."""
    return float(np.linalg.norm(np.diag([0.0, 0.0, alpha / (s[2] ** 2 + alpha)]) @ U.T @ l_r))


def eq_269(s, alpha):
    r"""(lower, upper) bounds of ||l_r - l_pSR|| / ||l_r||  (eq. 269)."""
    return alpha / (s[0] ** 2 + alpha), alpha / (s[2] ** 2 + alpha)


def eq_270(s, alpha):
    r"""(lower, upper) bounds of ||l_r - l_pSDA|| / ||l_r||  (eq. 270)."""
    return 0.0, alpha / (s[2] ** 2 + alpha)


def eq_271(err_sda, err_sr):
    r"""||l_r - l_pSDA|| <= ||l_r - l_pSR||  (eq. 271); returns the margin err_sr - err_sda (printed >= 0)."""
    return err_sr - err_sda


# ----------------------------------------------------------------------------- 5.3.4 avoidance parameter

_p("eq272", r"\mathbf{D} \approx -\mathbf{A}_t \text{diag}(\mathbf{h}_{swr})")
_p("eq273", r"\mathbf{D}^T \mathbf{D} = \mathbf{V} \mathbf{S}^T \mathbf{S} \mathbf{V}^T")
_p("eq274", r"\text{trace}(\mathbf{D}^T \mathbf{D}) = \text{trace}(\mathbf{S}^T \mathbf{S})")
_p("eq275", r"\mathbf{D}^T \mathbf{D} = \begin{bmatrix} \mathbf{a}_{t1}^T h_{swr1} \\ \vdots \\ \mathbf{a}_{tN}^T h_{swrN} \end{bmatrix} \begin{bmatrix} \mathbf{a}_{t1} h_{swr1} & \cdots & \mathbf{a}_{tN} h_{swrN} \end{bmatrix}")
_p("eq276", r"\text{trace}(\mathbf{D}^T \mathbf{D}) = h_{swr1}^2 + \cdots + h_{swrN}^2 = \mathbf{h}_{swr}^T \mathbf{h}_{swr} = \text{constant}")
_p("eq277", r"S_{11}^2 + S_{22}^2 + S_{33}^2 = \mathbf{h}_{swr}^T \mathbf{h}_{swr} = \text{constant}")
_p("eq278", r"\sum_{i=1}^3 S_{ii}^2 = N h_{swr}^2")
_p("eq279", r"S_{33} \leq \sqrt{\frac{N}{3}} h_{swr}")
_p("eq280", r"\sigma_{33} \equiv \sqrt{\frac{3}{N}} \left(\frac{S_{33}}{h_{swr}} \right)")
_p("eq281", r"0 \leq \sigma_{33} \leq 1")
_p("eq282", r"\alpha = \alpha_0 e^{-k_\sigma \sigma_{33}^2}")


def eq_272(A_t, h_swr):
    r"""D ~ -A_t diag(h_swr)  (eq. 272)."""
    return -A_t @ _d(h_swr)


def eq_273(V, S):
    r"""D^T D = V S^T S V^T  (eq. 273)."""
    return V @ S.T @ S @ V.T


def eq_274(S):
    r"""trace(S^T S)  (eq. 274, right side)."""
    return float(np.trace(S.T @ S))


def eq_275(A_t, h_swr):
    r"""D^T D as the product of the stacked rows a_tj^T h_swrj and columns a_tj h_swrj  (eq. 275)."""
    R = np.vstack([A_t[:, j] * h_swr[j] for j in range(A_t.shape[1])])
    return R @ R.T


def eq_276_277(h_swr):
    r"""trace(D^T D) = S_11^2 + S_22^2 + S_33^2 = h_swr^T h_swr  (eqs. 276, 277)."""
    h = np.asarray(h_swr, float)
    return float(h @ h)


def eq_278(N, h_swr):
    r"""sum S_ii^2 = N h_swr^2  (eq. 278, identical spin momenta)."""
    return N * h_swr ** 2


def eq_279(N, h_swr):
    r"""Upper bound sqrt(N/3) h_swr on S_33  (eq. 279)."""
    return np.sqrt(N / 3.0) * h_swr


def eq_280(S33, N, h_swr):
    r"""sigma_33 = sqrt(3/N) S_33 / h_swr  (eq. 280)."""
    return np.sqrt(3.0 / N) * S33 / h_swr


def eq_281():
    r"""Printed range of sigma_33: (0, 1)  (eq. 281)."""
    return 0.0, 1.0


def eq_282(alpha0, k_sigma, sigma33):
    r"""alpha = alpha_0 exp(-k_sigma sigma_33^2)  (eq. 282)."""
    return alpha0 * np.exp(-k_sigma * sigma33 ** 2)


# ----------------------------------------------------------------------------- 5.5 stationary platform

_p("eq283", r"\mathbf{h} = \mathbf{A}_s \mathbf{h}_{swa} + \mathbf{A}_g \mathbf{h}_{ga}")
_p("eq284", r"\dot{\mathbf{h}} = \mathbf{A}_s \dot{\mathbf{h}}_{swa} + \dot{\mathbf{A}}_s \mathbf{h}_{swa} + \mathbf{A}_g \dot{\mathbf{h}}_{ga} = \mathbf{0}")
_p("eq285", r"\mathbf{A}_s \mathbf{g}_w - \mathbf{A}_t \text{diag} \delta \mathbf{h}_{swa} + \mathbf{A}_g \mathbf{g}_g = \mathbf{0}")
_p("eq286", r"\mathbf{h} = \mathbf{A}_s \mathbf{h}_{swa}")
_p("eq287", r"\mathbf{h} = [\mathbf{A}_{s0} \Delta^c - \mathbf{A}_{t0} \Delta^s] \mathbf{h}_{swa}")
_p("eq288", r"\mathbf{H}_{swa} = \text{diag}(\mathbf{h}_{swa})")
_p("eq289", r"\mathbf{h} = \mathbf{A}_{s0}\mathbf{H}_{swa} \cos \delta - \mathbf{A}_{t0}\mathbf{H}_{swa} \sin \delta")
_p("eq290", r"\frac{\partial \mathbf{h}}{\partial \mathbf{h}_{swa}} = \mathbf{A}_{s0}\Delta^c - \mathbf{A}_{t0}\Delta^s")
_p("eq291", r"\frac{\partial \mathbf{h}}{\partial \delta} = -\mathbf{A}_{s0}\mathbf{H}_{swa}\Delta^s - \mathbf{A}_{t0}\mathbf{H}_{swa}\Delta^c = -(\mathbf{A}_{s0}\Delta^s + \mathbf{A}_{t0}\Delta^c)\mathbf{H}_{swa}")
_p("eq292", r"d\mathbf{h} = \frac{\partial \mathbf{h}}{\partial \mathbf{h}_{swa}}d\mathbf{h}_{swa} + \frac{\partial \mathbf{h}}{\partial \delta}d\delta")
_p("eq293", r"(\mathbf{A}_{s0}\Delta^c - \mathbf{A}_{t0}\Delta^s)d\mathbf{h}_{swa} = (\mathbf{A}_{s0}\Delta^s + \mathbf{A}_{t0}\Delta^c)\mathbf{H}_{swa}d\delta")
_p("eq294", r"\mathbf{h}^T \mathbf{h} = h^2 = \text{constant}")
_p("eq295", r"\mathbf{h}_c^T \mathbf{h}_c = h^2 = \text{constant}")
_p("eq296", r"h^2 = \text{constant} = \mathbf{h}_{swa}^T \mathbf{A}_{s0}^T \mathbf{A}_{s0} \mathbf{h}_{swa}")
_p("eq297", r"\mathbf{h}_{swa}^T \mathbf{A}_{s0}^T \mathbf{A}_{s0} \dot{\mathbf{h}}_{swa} = \mathbf{h}_{swa}^T \mathbf{A}_{s0}^T \mathbf{A}_{s0} \mathbf{g}_w = 0")
_p("eq298", r"(\mathbf{A}_{s0}\mathbf{g}_w)^T (\mathbf{A}_{s0}\mathbf{h}_{swa}) = 0")
_p("eq299", r"\mathbf{H}_{swa} = h_{swa}\mathbf{1}")
_p("eq300", r"\mathbf{h} = h_{swr}(\mathbf{A}_{s0} \cos \delta - \mathbf{A}_{t0} \sin \delta)")
_p("eq301", r"\cos \delta^T \mathbf{A}_{s0}^T \mathbf{A}_{s0} \cos \delta + \sin \delta^T \mathbf{A}_{t0}^T \mathbf{A}_{t0} \sin \delta - 2 \cos \delta^T \mathbf{A}_{s0}^T \mathbf{A}_{t0} \sin \delta = (h/h_{swr})^2 = \text{constant}")
_p("eq302", r"F \equiv \frac{1}{2} \cos \delta^T \mathbf{A}_{s0}^T \mathbf{A}_{s0} \cos \delta + \frac{1}{2} \sin \delta^T \mathbf{A}_{t0}^T \mathbf{A}_{t0} \sin \delta - \cos \delta^T \mathbf{A}_{s0}^T \mathbf{A}_{t0} \sin \delta")
_p("eq303", r"dF = \left(\frac{dF}{d\delta}\right) d\delta")
_p("eq304", r"\dot{F} = \left(\frac{dF}{d\delta}\right) \dot{\delta}")
_p("eq305", r"\left(\frac{dF}{d\delta}\right) = -\cos(\delta^T)\mathbf{A}_{s0}^T\mathbf{A}_{s0}\Delta^s + \sin(\delta^T)\mathbf{A}_{t0}^T\mathbf{A}_{t0}\Delta^c - \cos(\delta^T)\mathbf{A}_{s0}^T\mathbf{A}_{t0}\Delta^c + \sin(\delta^T)\mathbf{A}_{t0}^T\mathbf{A}_{s0}\Delta^s")
_p("eq306", r"\ddot{F} = \left(\frac{dF}{d\delta}\right)\dot{\delta} + \left(\frac{dF}{d\delta}\right)\ddot{\delta}")
_p("eq307", r"\left(\frac{dF}{d\delta}\right)\ddot{\delta} = -\left(\frac{dF}{d\delta}\right)\dot{\delta}")
_p("eq308", r"\left(\frac{dF}{d\delta}\right) = \dot{\delta}^T(\Delta^c\mathbf{A}_{t0} - \Delta^s\mathbf{A}_{s0})(\mathbf{A}_{s0}\Delta^s + \mathbf{A}_{t0}\Delta^c) + (\cos\delta^T\mathbf{A}_{s0} + \sin\delta^T\mathbf{A}_{t0})(\mathbf{A}_{s0}\Delta^c - \mathbf{A}_{t0}\Delta^s)\text{diag}\dot{\delta}")
_p("eq309", r"\Delta F = F - \frac{1}{2} \left( \frac{h}{h_{swr}} \right)^2")
_p("eq310", r"\ddot{F} + 2\zeta\omega_n\dot{F} + \omega_n^2\Delta F = 0")
_p("eq311", r"\left(\frac{\partial F}{\partial \delta} \right) \ddot{\delta} = - \left( \left(\frac{\partial \dot{F}}{\partial \delta} \right) + 2\zeta\omega_n \left(\frac{\partial F}{\partial \delta} \right) \right) \dot{\delta} - \omega_n^2 \left( F - \frac{1}{2} \left( \frac{h}{h_{swr}} \right)^2 \right)")


def eq_283_286(A_s, h_swa, A_g, h_ga):
    r"""Stationary platform: h = A_s h_swa + A_g h_ga (eq. 283); with h_ga = 0 it is eq. 286."""
    return A_s @ h_swa + A_g @ h_ga


def eq_284(A_s, h_swa_dot, A_s_dot, h_swa, A_g, h_ga_dot):
    r"""h_dot = A_s h_swa_dot + A_s_dot h_swa + A_g h_ga_dot (printed = 0)  (eq. 284)."""
    return A_s @ h_swa_dot + A_s_dot @ h_swa + A_g @ h_ga_dot


def eq_285(A_s, g_w, A_t, delta_dot, h_swa, A_g, g_g):
    r"""A_s g_w - A_t diag(delta_dot) h_swa + A_g g_g  (eq. 285; printed = 0).

    Reading: the scan prints "diag delta"; the dot is read from eq. 284 (A_s_dot = -A_t diag(delta_dot)).
    """
    return A_s @ g_w - A_t @ _d(delta_dot) @ h_swa + A_g @ g_g


def eq_287(A_s0, A_t0, delta, h_swa):
    r"""h = [A_s0 Delta^c - A_t0 Delta^s] h_swa  (eq. 287)."""
    return (A_s0 @ _d(np.cos(delta)) - A_t0 @ _d(np.sin(delta))) @ h_swa


def eq_288_289(A_s0, A_t0, delta, h_swa):
    r"""h = A_s0 H_swa cos(delta) - A_t0 H_swa sin(delta), H_swa = diag(h_swa)  (eqs. 288, 289)."""
    H = _d(h_swa)
    return A_s0 @ H @ np.cos(delta) - A_t0 @ H @ np.sin(delta)


def eq_290(A_s0, A_t0, delta):
    r"""dh/dh_swa = A_s0 Delta^c - A_t0 Delta^s  (eq. 290)."""
    return A_s0 @ _d(np.cos(delta)) - A_t0 @ _d(np.sin(delta))


def eq_291(A_s0, A_t0, delta, h_swa):
    r"""dh/ddelta = -(A_s0 Delta^s + A_t0 Delta^c) H_swa  (eq. 291; both printed members)."""
    H = _d(h_swa)
    a = -A_s0 @ H @ _d(np.sin(delta)) - A_t0 @ H @ _d(np.cos(delta))
    b = -(A_s0 @ _d(np.sin(delta)) + A_t0 @ _d(np.cos(delta))) @ H
    return a, b


def eq_293(A_s0, A_t0, delta, h_swa, dh_swa, ddelta):
    r"""(left, right) of eq. 293."""
    lhs = (A_s0 @ _d(np.cos(delta)) - A_t0 @ _d(np.sin(delta))) @ dh_swa
    rhs = (A_s0 @ _d(np.sin(delta)) + A_t0 @ _d(np.cos(delta))) @ _d(h_swa) @ ddelta
    return lhs, rhs


def eq_296(h_swa, A_s0):
    r"""h^2 = h_swa^T A_s0^T A_s0 h_swa  (eq. 296)."""
    return float(h_swa @ A_s0.T @ A_s0 @ h_swa)


def eq_297_298(h_swa, A_s0, g_w):
    r"""h_swa^T A_s0^T A_s0 g_w (eq. 297) = (A_s0 g_w)^T (A_s0 h_swa) (eq. 298); printed = 0."""
    return float(h_swa @ A_s0.T @ A_s0 @ g_w), float((A_s0 @ g_w) @ (A_s0 @ h_swa))


def eq_300(h_swr, A_s0, A_t0, delta):
    r"""h = h_swr (A_s0 cos(delta) - A_t0 sin(delta))  (eq. 300, identical h_swr, omega = 0)."""
    return h_swr * (A_s0 @ np.cos(delta) - A_t0 @ np.sin(delta))


def eq_301(A_s0, A_t0, delta):
    r"""Left side of eq. 301 (printed = (h/h_swr)^2)."""
    c, s = np.cos(delta), np.sin(delta)
    return float(c @ A_s0.T @ A_s0 @ c + s @ A_t0.T @ A_t0 @ s - 2 * c @ A_s0.T @ A_t0 @ s)


def eq_302(A_s0, A_t0, delta):
    r"""F = 1/2 c^T A_s0^T A_s0 c + 1/2 s^T A_t0^T A_t0 s - c^T A_s0^T A_t0 s  (eq. 302)."""
    c, s = np.cos(delta), np.sin(delta)
    return float(0.5 * c @ A_s0.T @ A_s0 @ c + 0.5 * s @ A_t0.T @ A_t0 @ s - c @ A_s0.T @ A_t0 @ s)


def eq_304(dF_ddelta, delta_dot):
    r"""F_dot = (dF/ddelta) delta_dot  (eq. 304)."""
    return float(np.asarray(dF_ddelta) @ delta_dot)


def eq_305(A_s0, A_t0, delta):
    r"""dF/ddelta (1 x N) as printed  (eq. 305)."""
    c, s = np.cos(delta), np.sin(delta)
    Dc, Ds = _d(c), _d(s)
    return (-c @ A_s0.T @ A_s0 @ Ds + s @ A_t0.T @ A_t0 @ Dc - c @ A_s0.T @ A_t0 @ Dc
            + s @ A_t0.T @ A_s0 @ Ds)


def eq_306(dF_ddelta_dot, dF_ddelta, delta_dot, delta_ddot):
    r"""F_ddot = d/dt(dF/ddelta) delta_dot + (dF/ddelta) delta_ddot  (eq. 306).

    Reading: the scan shows (dF/ddelta) in both terms; the first must carry the time
    derivative (overdot lost), otherwise the equation is not the derivative of eq. 304.
    """
    return float(dF_ddelta_dot @ delta_dot + dF_ddelta @ delta_ddot)


def eq_308(A_s0, A_t0, delta, delta_dot):
    r"""d/dt(dF/ddelta) as printed  (eq. 308).

    Reading decisions: the left side "(dF/ddelta)" is read with its lost overdot (it is the
    coefficient of delta_dot in eq. 307, although the text calls it "the coefficient of
    delta_ddot").  The transposes that the scan dropped are restored where conformability
    forces them: Delta^c A_t0 -> Delta^c A_t0^T, Delta^s A_s0 -> Delta^s A_s0^T,
    cos(delta)^T A_s0 -> cos(delta)^T A_s0^T, sin(delta)^T A_t0 -> sin(delta)^T A_t0^T.  Signs
    and grouping are as printed.
    """
    c, s = np.cos(delta), np.sin(delta)
    Dc, Ds = _d(c), _d(s)
    first = delta_dot @ (Dc @ A_t0.T - Ds @ A_s0.T) @ (A_s0 @ Ds + A_t0 @ Dc)
    second = (c @ A_s0.T + s @ A_t0.T) @ (A_s0 @ Dc - A_t0 @ Ds) @ _d(delta_dot)
    return first + second


def eq_309(F, h, h_swr):
    r"""Delta F = F - 1/2 (h/h_swr)^2  (eq. 309)."""
    return F - 0.5 * (h / h_swr) ** 2


def eq_310(F_ddot, F_dot, dF, zeta, omega_n):
    r"""F_ddot + 2 zeta omega_n F_dot + omega_n^2 Delta F  (eq. 310; printed = 0)."""
    return F_ddot + 2 * zeta * omega_n * F_dot + omega_n ** 2 * dF


def eq_311(dFdot_ddelta, dF_ddelta, delta_dot, F, h, h_swr, zeta, omega_n):
    r"""Right side of eq. 311: the value that (dF/ddelta) delta_ddot must take.

    dFdot_ddelta is the printed (dF_dot/ddelta), the partial derivative of F_dot = (dF/ddelta)
    delta_dot with respect to delta at fixed delta_dot.
    """
    return float(-(dFdot_ddelta + 2 * zeta * omega_n * dF_ddelta) @ delta_dot
                 - omega_n ** 2 * (F - 0.5 * (h / h_swr) ** 2))


# ----------------------------------------------------------------------------- 5.6 SP weighting

_p("eq312", r"V_h = \frac{1}{4} (\mathbf{h}_c^T \mathbf{h}_c - \mathbf{h}^T \mathbf{h})^2")
_p("eq313", r"\dot{V}_h = (\mathbf{h}_c^T \dot{\mathbf{h}}_c - \dot{\mathbf{h}}^T \mathbf{h}) \mathbf{h}_c^T \dot{\mathbf{h}}_c")
_p("eq314", r"\mathbf{h}_c^T \dot{\mathbf{h}}_c = k_2 (\mathbf{h}^T \mathbf{h} - \mathbf{h}_c^T \mathbf{h}_c), \quad k_2 \geq 0")
_p("eq315", r"\dot{\mathbf{h}}_c = k_2 (\mathbf{h}^T \mathbf{h} - \mathbf{h}_c^T \mathbf{h}_c) \frac{\mathbf{h}_c}{\mathbf{h}_c^T \mathbf{h}_c}")
_p("eq316", r"\dot{\mathbf{h}}_c = \mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f) + k_0 \mathbf{G}^T (\mathbf{q}_f) \mathbf{q} - \mathbf{J} \dot{\boldsymbol{\omega}}_f - \boldsymbol{\omega}^\times (\mathbf{J} \boldsymbol{\omega} + \mathbf{h}_c) - \frac{1}{2} \mathbf{J} (\boldsymbol{\omega} + \boldsymbol{\omega}_f) + k_2 (\mathbf{h}^T \mathbf{h} - \mathbf{h}_c^T \mathbf{h}_c) \frac{\mathbf{h}_c}{\mathbf{h}_c^T \mathbf{h}_c}")
_p("eq317", r"\mathbf{J} \dot{\boldsymbol{\omega}} = -\mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f) - k_0 \mathbf{G}^T (\mathbf{q}_f) \mathbf{q} + \mathbf{J} \dot{\boldsymbol{\omega}}_f + \frac{1}{2} \mathbf{J} (\boldsymbol{\omega}_f - \boldsymbol{\omega}) - k_2 (\mathbf{h}^T \mathbf{h} - \mathbf{h}_c^T \mathbf{h}_c) \frac{\mathbf{h}_c}{\mathbf{h}_c^T \mathbf{h}_c}")
_p("eq318", r"\dot{V} = -(\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \mathbf{K}_1 (\boldsymbol{\omega} - \boldsymbol{\omega}_f) - (\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \frac{k_2}{\mathbf{h}_c^T \mathbf{h}_c} (\mathbf{h}^T \mathbf{h} - \mathbf{h}_c^T \mathbf{h}_c) \mathbf{h}_c = \dots - (\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \frac{k_2}{\mathbf{h}_c^T \mathbf{h}_c} ((\mathbf{J} \boldsymbol{\omega} + \mathbf{h}_c)^T (\mathbf{J} \boldsymbol{\omega} + \mathbf{h}_c) - \mathbf{h}_c^T \mathbf{h}_c) \mathbf{h}_c = \dots - (\boldsymbol{\omega} - \boldsymbol{\omega}_f)^T \frac{k_2 \mathbf{h}_c}{\mathbf{h}_c^T \mathbf{h}_c} (\boldsymbol{\omega}^T \mathbf{J}^T \mathbf{J} \boldsymbol{\omega} + 2 \mathbf{h}_c^T \mathbf{J} \boldsymbol{\omega})")
_p("eq319", r"\dot{V} = -\boldsymbol{\omega}^T \mathbf{K}_1 \boldsymbol{\omega} - \boldsymbol{\omega}^T k_2 (\mathbf{h}_c \boldsymbol{\omega}^T \mathbf{J}^T + 2 \mathbf{h}_c \mathbf{h}_c^T) \mathbf{J} \boldsymbol{\omega}")
_p("eq320", r"(\mathbf{J}\boldsymbol{\omega})\mathbf{h}_c^T + 2\mathbf{h}_c\mathbf{h}_c^T = (\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c)\mathbf{h}_c^T \geq 0 \quad (\text{positive semidefinite})")
_p("eq321", r"\text{rank} \left((\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c)\mathbf{h}_c^T \right) = 1")
_p("eq322", r"\text{trace} \left((\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c)\mathbf{h}_c^T \right) = (\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c)^T \mathbf{h}_c")
_p("eq323", r"(\mathbf{J}\boldsymbol{\omega} + 2\mathbf{h}_c)^T \mathbf{h}_c \geq 0")
_p("eq324", r"\|\mathbf{J}\boldsymbol{\omega}\| \leq 2\|\mathbf{h}_c\|")
_p("eq325", r"k_2 = \tilde{k}_2(1 - q_0), \quad \tilde{k}_2 > 0")


def eq_312(h_c, h):
    r"""V_h = 1/4 (h_c^T h_c - h^T h)^2  (eq. 312)."""
    return 0.25 * (h_c @ h_c - h @ h) ** 2


def eq_313(h_c, h_c_dot, h, h_dot):
    r"""V_h_dot = (h_c^T h_c_dot - h_dot^T h) h_c^T h_c_dot  (eq. 313) as printed."""
    return float(h_c @ h_c_dot - h_dot @ h) * float(h_c @ h_c_dot)


def eq_314(k2, h, h_c):
    r"""Required value of h_c^T h_c_dot: k2 (h^T h - h_c^T h_c)  (eq. 314)."""
    return k2 * float(h @ h - h_c @ h_c)


def eq_315(k2, h, h_c):
    r"""h_c_dot = k2 (h^T h - h_c^T h_c) h_c / (h_c^T h_c)  (eq. 315)."""
    return k2 * float(h @ h - h_c @ h_c) * h_c / float(h_c @ h_c)


def eq_316(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c, J_dot, k2, h):
    r"""Lyapunov law with stationary-platform weighting  (eq. 316).

    Reading: the scan prints "-1/2 J (omega + omega_f)"; read as -1/2 J_dot (omega + omega_f),
    the term of eq. 232 the text says is kept (the overdot was lost).
    """
    return eq_232(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, h_c, J_dot) + eq_315(k2, h, h_c)


def eq_317(K1, omega, omega_f, k0, q_f, q, J, omega_f_dot, J_dot, k2, h, h_c):
    r"""J omega_dot implied by eq. 316 and eq. 213  (eq. 317; "J" of the 4th term read as J_dot as in 316)."""
    return (-np.asarray(K1) @ (omega - omega_f) - k0 * _G(q_f).T @ q + J @ omega_f_dot
            + 0.5 * J_dot @ (omega_f - omega) - eq_315(k2, h, h_c))


def eq_318(K1, omega, omega_f, k2, h_c, h, J):
    r"""The three members of eq. 318 (V_dot under the law 316)."""
    e2 = np.asarray(omega) - omega_f
    hc2 = float(h_c @ h_c)
    base = -float(e2 @ K1 @ e2)
    a = base - float(e2 @ h_c) * k2 / hc2 * float(h @ h - hc2)
    Jw = J @ omega
    b = base - float(e2 @ h_c) * k2 / hc2 * float((Jw + h_c) @ (Jw + h_c) - hc2)
    c = base - float(e2 @ (k2 * h_c / hc2)) * float(omega @ J.T @ J @ omega + 2 * h_c @ J @ omega)
    return a, b, c


def eq_319(K1, omega, k2, h_c, J):
    r"""V_dot = -omega^T K1 omega - omega^T k2 (h_c omega^T J^T + 2 h_c h_c^T) J omega  (eq. 319) as printed."""
    M = np.outer(h_c, J @ omega) + 2 * np.outer(h_c, h_c)
    return -float(omega @ K1 @ omega) - k2 * float(omega @ M @ J @ omega)


def eq_320(J, omega, h_c):
    r"""(J omega + 2 h_c) h_c^T  (eq. 320), printed to be positive semidefinite."""
    return np.outer(J @ omega + 2 * h_c, h_c)


def eq_322_323(J, omega, h_c):
    r"""trace((J omega + 2 h_c) h_c^T) = (J omega + 2 h_c)^T h_c  (eqs. 322, 323: printed iff >= 0)."""
    return float((J @ omega + 2 * h_c) @ h_c)


def eq_324(J, omega, h_c):
    r"""Margin of the printed sufficient condition ||J omega|| <= 2 ||h_c||  (eq. 324): 2||h_c|| - ||J omega||."""
    return 2 * float(np.linalg.norm(h_c)) - float(np.linalg.norm(J @ omega))


def eq_325(k2_tilde, q0):
    r"""k2 = k2_tilde (1 - q0)  (eq. 325)."""
    return k2_tilde * (1.0 - q0)
