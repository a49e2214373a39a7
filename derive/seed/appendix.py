"""Appendices A-D of the seed (Ford 1997), eqs. 339-412, transcribed as printed.

A: notation (339-343), transformation matrices (344-354), eigenaxis rotations (355-362),
quaternions (363-371), rigid-body equations (372-383).  B: simultaneous eigenaxis and
stationary-platform rotations (384-390).  C: singularity attraction of pseudoinverse steering
(391-400).  D: the orthogonal three-CMG momentum envelope (401-412).

Printed forms only (numpy), reading decisions stated in docstrings; the check compares them
with independent computations (scipy.spatial.transform.Rotation, finite differences, ...).
Rotation matrices are C = C_bi: components in F_i -> components in F_b (eq. 353).
Quaternions are scalar first (eq. 363).
"""
from __future__ import annotations

import math

import numpy as np

PRINTED: dict[str, str] = {
    "eq339": r"\mathbf{v} = \begin{bmatrix} v_1 \\ v_2 \\ v_3 \end{bmatrix}",
    "eq344": r"\mathcal{F}_i \equiv [\hat{\mathbf{e}}_1\ \hat{\mathbf{e}}_2\ \hat{\mathbf{e}}_3]^T, \quad \mathcal{F}_b \equiv [\hat{\mathbf{b}}_1\ \hat{\mathbf{b}}_2\ \hat{\mathbf{b}}_3]^T",
    "eq348": r"\vec{v} = \beta_1 \hat{b}_1 + \beta_2 \hat{b}_2 + \beta_3 \hat{b}_3 = \alpha_1 \hat{e}_1 + \alpha_2 \hat{e}_2 + \alpha_3 \hat{e}_3",
    "eq349": r"[\beta_1\ \beta_2\ \beta_3] \mathcal{F}_b = [\alpha_1\ \alpha_2\ \alpha_3] \mathcal{F}_i",
    "eq350": r"[\beta_1\ \beta_2\ \beta_3] \mathbf{C}_{bi} \mathcal{F}_i = [\alpha_1\ \alpha_2\ \alpha_3] \mathcal{F}_i",
    "eq363": r"\mathbf{q} = [q_0\ q_1\ q_2\ q_3]^T = [q_0\ \tilde{\mathbf{q}}^T]^T \in \mathfrak{R}^4",
    "eq340": r"\mathbf{v}^\times = \begin{bmatrix} 0 & -v_3 & v_2 \\ v_3 & 0 & -v_1 \\ -v_2 & v_1 & 0 \end{bmatrix}",
    "eq341": r"\mathbf{u}^\times \mathbf{v} = -\mathbf{v}^\times \mathbf{u} = \mathbf{w}",
    "eq342": r"[\mathbf{v}^\times]^T = -\mathbf{v}^\times",
    "eq343": r"\mathbf{u}^T \mathbf{v} = \mathbf{v}^T \mathbf{u} = w",
    "eq345": r"\hat{\mathbf{b}}_i = c_{i1}\hat{\mathbf{e}}_1 + c_{i2}\hat{\mathbf{e}}_2 + c_{i3}\hat{\mathbf{e}}_3",
    "eq346": r"\mathcal{F}_b = \mathbf{C}_{bi} \mathcal{F}_i",
    "eq347": r"c_{ij} = \hat{\mathbf{e}}_i \cdot \hat{\mathbf{b}}_j = \cos \gamma_{ij}",
    "eq351": r"\mathbf{C}_{bi}^T \boldsymbol{\beta} = \boldsymbol{\alpha}",
    "eq352": r"\mathbf{C}_{bi}^T = \mathbf{C}_{bi}^{-1}",
    "eq353": r"\boldsymbol{\beta} = \mathbf{C}_{bi} \boldsymbol{\alpha}",
    "eq354": r"\dot{C}_{bi} = -\omega^\times C_{bi}",
    "eq355": r"C\hat{a} = \hat{a}",
    "eq356": r"C = \cos \phi \mathbf{1} + (1 - \cos \phi) \hat{a} \hat{a}^T - \sin \phi \hat{a}^\times",
    "eq357": r"\phi = \arccos\left(\frac{\text{trace}(\mathbf{C}) - 1}{2}\right)",
    "eq358": r"\hat{\mathbf{a}}^\times = \frac{1}{2 \sin \phi} (\mathbf{C}^T - \mathbf{C})",
    "eq359": r"\boldsymbol{\omega} = \dot{\phi} \hat{\mathbf{a}} - (1 - \cos \phi) \hat{\mathbf{a}}^\times \dot{\hat{\mathbf{a}}} + \sin \phi \dot{\hat{\mathbf{a}}}^\times",
    "eq360": r"\boldsymbol{\omega} = \dot{\phi} \hat{\mathbf{a}}",
    "eq361": r"\dot{\phi} = \hat{\mathbf{a}}^T \boldsymbol{\omega}",
    "eq362": r"\dot{\hat{\mathbf{a}}} = \frac{1}{2} \left(\hat{\mathbf{a}}^\times - \cot \frac{\phi}{2} \hat{\mathbf{a}}^\times \hat{\mathbf{a}}^\times \right) \boldsymbol{\omega}",
    "eq364": r"q_0 = \cos\left(\frac{\phi}{2}\right), \quad \tilde{\mathbf{q}} = \hat{\mathbf{a}} \sin\left(\frac{\phi}{2}\right)",
    "eq365": r"q_0^2 + \tilde{\mathbf{q}}^T \tilde{\mathbf{q}} = 1",
    "eq366": r"\mathbf{C} = (q_0^2 - \tilde{\mathbf{q}}^T \tilde{\mathbf{q}})\mathbf{1} + 2\tilde{\mathbf{q}}\tilde{\mathbf{q}}^T - 2q_0\tilde{\mathbf{q}}^\times",
    "eq367": r"q_0 = \pm \frac{1}{2} \sqrt{(1 + \text{trace}(\mathbf{C}))}",
    "eq368": r"\tilde{\mathbf{q}} = \frac{1}{4q_0} \begin{bmatrix} c_{23} - c_{32} \\ c_{31} - c_{13} \\ c_{12} - c_{21} \end{bmatrix}",
    "eq369": r"\dot{q}_0 = -\frac{1}{2}\tilde{\mathbf{q}}^T\boldsymbol{\omega}",
    "eq370": r"\dot{\tilde{\mathbf{q}}} = \frac{1}{2}(\tilde{\mathbf{q}}^\times + q_0\mathbf{1})\boldsymbol{\omega}",
    "eq371": r"\boldsymbol{\omega} = \frac{2}{q_0} (q_0^2\mathbf{1} - q_0\tilde{\mathbf{q}}^\times + \tilde{\mathbf{q}}\tilde{\mathbf{q}}^T)\dot{\tilde{\mathbf{q}}}",
    "eq372": r"\vec{c} \equiv \int_B \vec{r} \sigma(\vec{r}) dV",
    "eq373": r"\vec{J} \equiv \int_B (r^2 \vec{1} - \vec{r} \vec{r}^T) \sigma(\vec{r}) dV",
    "eq374": r"\vec{p} = m \vec{v}_0 + \vec{\omega} \times \vec{c}",
    "eq375": r"\vec{h}_0 = \vec{c} \times \vec{v}_0 + \vec{J} \cdot \vec{\omega}",
    "eq376": r"\dot{\vec{p}} = \vec{f}",
    "eq377": r"\dot{\vec{h}}_0 = -\vec{v}_0 \times \vec{p} + \vec{g}_0",
    "eq378": r"\vec{p} = m \vec{v}_c",
    "eq379": r"\vec{h}_c = \vec{J}_c \cdot \vec{\omega}",
    "eq380": r"\dot{\vec{p}} = \vec{g}_c",
    "eq381": r"\dot{\mathbf{p}} + \omega^\times \mathbf{p} = \mathbf{f}",
    "eq382": r"\dot{\mathbf{h}}_0 + \omega^\times \mathbf{h}_0 = -\mathbf{v}_0 \times \mathbf{p} + \mathbf{g}_0",
    "eq383": r"T = \frac{1}{2} \omega^T \mathbf{I} \omega + \frac{1}{2} m \mathbf{v}^T \mathbf{v} + \omega^T \mathbf{c}^\times \mathbf{v}",
    "eq384": r"\boldsymbol{\omega} = \dot{\phi}\hat{\mathbf{a}}",
    "eq385": r"\dot{\boldsymbol{\omega}} = \ddot{\phi}\hat{\mathbf{a}}",
    "eq386": r"\mathbf{h} = \mathbf{J}\boldsymbol{\omega} + \mathbf{h}_c",
    "eq387": r"\mathbf{J}\dot{\boldsymbol{\omega}} + \dot{\mathbf{h}}_c + \boldsymbol{\omega} \times \mathbf{J}\boldsymbol{\omega} + \boldsymbol{\omega} \times \mathbf{h}_c = \mathbf{0}",
    "eq388": r"\dot{\mathbf{h}}_c = -\dot{\phi}^2 \hat{\mathbf{a}} \times \mathbf{J}\hat{\mathbf{a}} - \dot{\phi} \hat{\mathbf{a}} \times \mathbf{h}_c - \ddot{\phi} \mathbf{J}\hat{\mathbf{a}}",
    "eq389": r"\dot{\mathbf{h}}_c = -\mathbf{v} \times \mathbf{h}_c = \mathbf{h}_c \times \mathbf{v}",
    "eq390": r"\mathbf{h}_c \times \mathbf{v} = -(\dot{\phi}\hat{\mathbf{a}}) \times (\dot{\phi}\mathbf{J}\hat{\mathbf{a}} + \mathbf{h}_c) - \ddot{\phi}\mathbf{J}\hat{\mathbf{a}}",
    "eq391": r"\mathbf{D}\dot{\boldsymbol{\delta}} = \mathbf{l}_r",
    "eq392": r"\mathbf{D} = -\mathbf{A}_t = -\mathbf{A}_{t0}\boldsymbol{\Delta}^c - \mathbf{A}_{s0}\boldsymbol{\Delta}^s",
    "eq393": r"\mathbf{D} = \begin{bmatrix} \sin \delta_1 & \cos \delta_2 & 0 \\ \cos \delta_1 & 0 & \sin \delta_3 \\ 0 & \sin \delta_2 & \cos \delta_3 \end{bmatrix}",
    "eq394": r"\begin{bmatrix} \sin \delta_1 & \cos \delta_2 \end{bmatrix} \begin{bmatrix} \dot{\delta}_1 \\ \dot{\delta}_2 \end{bmatrix} = \mathbf{d} \dot{\boldsymbol{\delta}} = l_{r1}",
    "eq395": r"\begin{bmatrix} \dot{\delta}_1 \\ \dot{\delta}_2 \end{bmatrix} = \frac{1}{\sin^2 \delta_1 + \cos^2 \delta_2} \begin{bmatrix} \sin \delta_1 \\ \cos \delta_2 \end{bmatrix} l_{r1}",
    "eq396": r"m \equiv \sin^2 \delta_1 + \cos^2 \delta_2 = 0",
    "eq397": r"(\delta_1, \delta_2) \in \{(0, \pi/2), (0, 3\pi/2), (\pi, \pi/2), (\pi, 3\pi/2)\}",
    "eq398": r"\dot{m} = \frac{dm}{d\delta} \dot{\delta}",
    "eq399": r"\dot{m} = 2 \begin{bmatrix} \sin \delta_1 \cos \delta_1 & -\sin \delta_2 \cos \delta_2 \end{bmatrix} \begin{bmatrix} \sin \delta_1 \\ \cos \delta_2 \end{bmatrix} \frac{l_{r1}}{\sin^2 \delta_1 + \cos^2 \delta_2}",
    "eq400": r"\dot{m} = \frac{2(\sin^2 \delta_1 \cos \delta_1 - \cos^2 \delta_2 \sin \delta_2)}{\sin^2 \delta_1 + \cos^2 \delta_2} l_{r1}",
    "eq401": r"\mathbf{A}_{s0} = \mathbf{1}_{3\times 3}",
    "eq402": r"\mathbf{A}_g = \begin{bmatrix} 0 & 0 & 1 \\ 1 & 0 & 0 \\ 0 & 1 & 0 \end{bmatrix}",
    "eq403": r"\mathbf{A}_{t0} = \begin{bmatrix} 0 & 1 & 0 \\ 0 & 0 & 1 \\ 1 & 0 & 0 \end{bmatrix}",
    "eq404": r"\mathbf{h}_c = \mathbf{A}_s \mathbf{h}_{swr}",
    "eq405": r"h_{swr}(\cos \delta_1 - \sin \delta_2) = h_1,\ h_{swr}(\cos \delta_2 - \sin \delta_3) = h_2,\ h_{swr}(\cos \delta_3 - \sin \delta_1) = h_3",
    "eq406": r"h^2 = h_{swr}^2 (3 - 2(\cos \delta_1 \sin \delta_2 + \cos \delta_2 \sin \delta_3 + \cos \delta_3 \sin \delta_1))",
    "eq407": r"\frac{\partial h^2}{\partial \delta_1} = \frac{\partial h^2}{\partial \delta_2} = \frac{\partial h^2}{\partial \delta_3} = 0",
    "eq408": r"\sin \delta_1 \sin \delta_2 = \cos \delta_3 \cos \delta_1,\ \sin \delta_2 \sin \delta_3 = \cos \delta_1 \cos \delta_2,\ \sin \delta_3 \sin \delta_1 = \cos \delta_2 \cos \delta_3",
    "eq409": r"\cos^2 \delta_1 = \cos^2 \delta_2 = \cos^2 \delta_3 = \frac{1}{2}",
    "eq410": r"\cos \delta_i = \pm \frac{1}{\sqrt{2}}",
    "eq411": r"\sin \delta_i = \pm \frac{1}{\sqrt{2}}",
    "eq412": r"h^2 = h_{swr}^2 \left(3 - 2 \left(-\frac{1}{2} - \frac{1}{2} - \frac{1}{2} \right) \right) = 6h_{swr}^2",
}


# ----------------------------------------------------------------------------- A.1 notation

def eq_340(v):
    r"""v^x  (eq. 340)."""
    v = np.asarray(v, float)
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def eq_341(u, v):
    r"""(u^x v, -v^x u)  (eq. 341; printed equal, = u x v)."""
    return eq_340(u) @ v, -eq_340(v) @ u


def eq_342(v):
    r"""([v^x]^T, -v^x)  (eq. 342)."""
    return eq_340(v).T, -eq_340(v)


# ----------------------------------------------------------------------------- A.2 transformations

def eq_345_346(b_in_e):
    r"""C_bi from b_i = sum_j c_ij e_j (eqs. 345-346): row i of C_bi holds the inertial
    components of b_i.  ``b_in_e`` is a 3 x 3 array whose ROW i is b_i in F_i components."""
    return np.asarray(b_in_e, float).copy()


def eq_347(e_vecs, b_vecs):
    r"""c_ij = e_i . b_j  (eq. 347) as printed; e_vecs[i], b_vecs[j] are the unit vectors in a
    common frame."""
    return np.array([[float(np.dot(e_vecs[i], b_vecs[j])) for j in range(3)] for i in range(3)])


def eq_351(C_bi, beta):
    r"""alpha = C_bi^T beta  (eq. 351): body coordinates -> inertial coordinates."""
    return C_bi.T @ beta


def eq_353(C_bi, alpha):
    r"""beta = C_bi alpha  (eq. 353)."""
    return C_bi @ alpha


def eq_354(omega, C_bi):
    r"""C_bi_dot = -omega^x C_bi  (eq. 354, omega in body components)."""
    return -eq_340(omega) @ C_bi


# ----------------------------------------------------------------------------- A.3 eigenaxis

def eq_356(a, phi):
    r"""C = cos(phi) 1 + (1 - cos(phi)) a a^T - sin(phi) a^x  (eq. 356)."""
    a = np.asarray(a, float)
    return math.cos(phi) * np.eye(3) + (1 - math.cos(phi)) * np.outer(a, a) - math.sin(phi) * eq_340(a)


def eq_357(C):
    r"""phi = arccos((trace C - 1)/2)  (eq. 357)."""
    return math.acos(float(np.clip((np.trace(C) - 1) / 2, -1, 1)))


def eq_358(C, phi):
    r"""a^x = (C^T - C) / (2 sin phi)  (eq. 358); returns a extracted from the skew matrix."""
    A = (C.T - C) / (2 * math.sin(phi))
    return np.array([A[2, 1], A[0, 2], A[1, 0]])


def eq_359(a, a_dot, phi, phi_dot):
    r"""omega = phi_dot a - (1 - cos phi) a^x a_dot + sin(phi) a_dot  (eq. 359).

    Reading: the scan prints the last term as "sin(phi) \dot{a}^\times" with nothing for the
    skew matrix to act on; read as sin(phi) a_dot (Hughes' form).
    """
    return phi_dot * a - (1 - math.cos(phi)) * eq_340(a) @ a_dot + math.sin(phi) * a_dot


def eq_360(a, phi_dot):
    r"""omega = phi_dot a  (eq. 360, fixed axis)."""
    return phi_dot * np.asarray(a, float)


def eq_361_362(a, phi, omega):
    r"""phi_dot = a^T omega (eq. 361), a_dot = 1/2 (a^x - cot(phi/2) a^x a^x) omega (eq. 362)."""
    ax = eq_340(a)
    return float(a @ omega), 0.5 * (ax - (1 / math.tan(phi / 2)) * ax @ ax) @ omega


# ----------------------------------------------------------------------------- A.4 quaternions

def eq_364(a, phi):
    r"""q = [cos(phi/2), a sin(phi/2)]  (eqs. 363, 364)."""
    return np.concatenate([[math.cos(phi / 2)], np.asarray(a, float) * math.sin(phi / 2)])


def eq_365(q):
    r"""q0^2 + q~^T q~  (eq. 365; printed = 1)."""
    return float(np.asarray(q) @ q)


def eq_366(q):
    r"""C = (q0^2 - q~^T q~) 1 + 2 q~ q~^T - 2 q0 q~^x  (eq. 366)."""
    q0, qv = float(q[0]), np.asarray(q[1:], float)
    return (q0 ** 2 - qv @ qv) * np.eye(3) + 2 * np.outer(qv, qv) - 2 * q0 * eq_340(qv)


def eq_367_368(C, sign=1.0):
    r"""q0 = +-1/2 sqrt(1 + trace C) (eq. 367), q~ = [c23 - c32, c31 - c13, c12 - c21]/(4 q0) (eq. 368).

    c_ij is row i, column j (1-based) of C.
    """
    q0 = sign * 0.5 * math.sqrt(1 + np.trace(C))
    qv = np.array([C[1, 2] - C[2, 1], C[2, 0] - C[0, 2], C[0, 1] - C[1, 0]]) / (4 * q0)
    return np.concatenate([[q0], qv])


def eq_369_370(q, omega):
    r"""q0_dot = -1/2 q~^T omega (eq. 369), q~_dot = 1/2 (q~^x + q0 1) omega (eq. 370)."""
    q0, qv = float(q[0]), np.asarray(q[1:], float)
    return np.concatenate([[-0.5 * qv @ omega], 0.5 * (eq_340(qv) + q0 * np.eye(3)) @ omega])


def eq_371(q, qv_dot):
    r"""omega = (2/q0) (q0^2 1 - q0 q~^x + q~ q~^T) q~_dot  (eq. 371)."""
    q0, qv = float(q[0]), np.asarray(q[1:], float)
    return (2 / q0) * (q0 ** 2 * np.eye(3) - q0 * eq_340(qv) + np.outer(qv, qv)) @ qv_dot


# ----------------------------------------------------------------------------- A.5 rigid body

def eq_372_373(masses, r):
    r"""c = sum m r (eq. 372), J = sum m (r^2 1 - r r^T) (eq. 373) for point masses."""
    m = np.asarray(masses, float)
    r = np.asarray(r, float)
    c = (m[:, None] * r).sum(0)
    J = sum(mk * (rk @ rk * np.eye(3) - np.outer(rk, rk)) for mk, rk in zip(m, r))
    return c, J


def eq_374_375(m, v0, omega, c, J):
    r"""p = m v0 + omega x c (eq. 374), h0 = c x v0 + J omega (eq. 375)."""
    return m * np.asarray(v0) + np.cross(omega, c), np.cross(c, v0) + J @ omega


def eq_377(v0, p, g0):
    r"""h0_dot = -v0 x p + g0  (eq. 377, inertial derivative)."""
    return -np.cross(v0, p) + g0


def eq_380(g_c):
    r"""The printed mass-centre form "p_dot = g_c" (eq. 380): returns the quantity printed
    as the derivative of p, i.e. g_c."""
    return np.asarray(g_c, float)


def eq_381(omega, p, f):
    r"""p_dot (body-frame component rate) from p_dot + omega^x p = f  (eq. 381)."""
    return f - eq_340(omega) @ p


def eq_382(omega, h0, v0, p, g0):
    r"""h0_dot (body-frame component rate) from h0_dot + omega^x h0 = -v0 x p + g0  (eq. 382)."""
    return -eq_340(omega) @ h0 - np.cross(v0, p) + g0


def eq_383(omega, I, m, v, c):
    r"""T = 1/2 omega^T I omega + 1/2 m v^T v + omega^T c^x v  (eq. 383)."""
    return 0.5 * omega @ I @ omega + 0.5 * m * v @ v + omega @ eq_340(c) @ v


# ----------------------------------------------------------------------------- B

def eq_387(J, omega, omega_dot, h_c, h_c_dot):
    r"""J omega_dot + h_c_dot + omega x J omega + omega x h_c  (eq. 387; printed = 0)."""
    return J @ omega_dot + h_c_dot + np.cross(omega, J @ omega) + np.cross(omega, h_c)


def eq_388(a, phi_dot, phi_ddot, J, h_c):
    r"""h_c_dot = -phi_dot^2 a x J a - phi_dot a x h_c - phi_ddot J a  (eq. 388)."""
    return -phi_dot ** 2 * np.cross(a, J @ a) - phi_dot * np.cross(a, h_c) - phi_ddot * J @ a


def eq_389(h_c, v):
    r"""h_c_dot = -v x h_c = h_c x v  (eq. 389); returns both members."""
    return -np.cross(v, h_c), np.cross(h_c, v)


def eq_390(a, phi_dot, phi_ddot, J, h_c):
    r"""Right side of eq. 390 (the value h_c x v must take)."""
    return -np.cross(phi_dot * a, phi_dot * J @ a + h_c) - phi_ddot * J @ a


# ----------------------------------------------------------------------------- C

def eq_392(A_t0, A_s0, delta):
    r"""D = -A_t = -A_t0 Delta^c - A_s0 Delta^s  (eq. 392, unit spin momenta)."""
    return -A_t0 @ np.diag(np.cos(delta)) - A_s0 @ np.diag(np.sin(delta))


def eq_393(delta):
    r"""The 3-CMG Jacobian of eq. 393."""
    s, c = np.sin(delta), np.cos(delta)
    return np.array([[s[0], c[1], 0.0], [c[0], 0.0, s[2]], [0.0, s[1], c[2]]])


def eq_395(d1, d2, l_r1):
    r"""Minimum-norm rates [d1_dot, d2_dot] = [sin d1, cos d2] l_r1 / (sin^2 d1 + cos^2 d2)  (eq. 395)."""
    v = np.array([math.sin(d1), math.cos(d2)])
    return v * l_r1 / (v @ v)


def eq_396(d1, d2):
    r"""Singularity measure m = sin^2 d1 + cos^2 d2  (eq. 396)."""
    return np.sin(d1) ** 2 + np.cos(d2) ** 2


EQ397 = ((0.0, math.pi / 2), (0.0, 3 * math.pi / 2), (math.pi, math.pi / 2), (math.pi, 3 * math.pi / 2))


def eq_399(d1, d2, l_r1):
    r"""m_dot = 2 [sin d1 cos d1, -sin d2 cos d2] [sin d1, cos d2]^T l_r1 / m  (eq. 399)."""
    g = 2 * np.array([math.sin(d1) * math.cos(d1), -math.sin(d2) * math.cos(d2)])
    v = np.array([math.sin(d1), math.cos(d2)])
    return float(g @ v * l_r1 / (v @ v))


def eq_400(d1, d2, l_r1):
    r"""m_dot = 2 (sin^2 d1 cos d1 - cos^2 d2 sin d2) / (sin^2 d1 + cos^2 d2) l_r1  (eq. 400)."""
    num = 2 * (math.sin(d1) ** 2 * math.cos(d1) - math.cos(d2) ** 2 * math.sin(d2))
    return num / (math.sin(d1) ** 2 + math.cos(d2) ** 2) * l_r1


# Appendix C text: flow classification of the four singular points for l_r1 > 0
APPC_FLOW = {(0.0, 3 * math.pi / 2): "repelling", (math.pi, math.pi / 2): "attracting",
             (0.0, math.pi / 2): "saddle", (math.pi, 3 * math.pi / 2): "saddle"}
APPC_TYPE = {(0.0, 3 * math.pi / 2): "elliptic", (math.pi, math.pi / 2): "elliptic",
             (0.0, math.pi / 2): "hyperbolic", (math.pi, 3 * math.pi / 2): "hyperbolic"}


# ----------------------------------------------------------------------------- D

EQ401_A_s0 = np.eye(3)
EQ402_A_g = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
EQ403_A_t0 = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])


def eq_404(A_s, h_swr):
    r"""h_c = A_s h_swr  (eq. 404)."""
    return A_s @ h_swr


def eq_405(delta, h_swr=1.0):
    r"""[h1, h2, h3] = h_swr [cos d1 - sin d2, cos d2 - sin d3, cos d3 - sin d1]  (eq. 405)."""
    c, s = np.cos(delta), np.sin(delta)
    return h_swr * np.array([c[0] - s[1], c[1] - s[2], c[2] - s[0]])


def eq_406(delta, h_swr=1.0):
    r"""h^2 = h_swr^2 (3 - 2 (c1 s2 + c2 s3 + c3 s1))  (eq. 406)."""
    c, s = np.cos(delta), np.sin(delta)
    return h_swr ** 2 * (3 - 2 * (c[0] * s[1] + c[1] * s[2] + c[2] * s[0]))


def eq_408(delta):
    r"""Residuals of the three stationarity conditions of eq. 408 (left minus right)."""
    c, s = np.cos(delta), np.sin(delta)
    return np.array([s[0] * s[1] - c[2] * c[0], s[1] * s[2] - c[0] * c[1], s[2] * s[0] - c[1] * c[2]])


def eq_409(delta):
    r"""cos^2 d_i - 1/2  (eq. 409: printed = 0 at every solution of eq. 408)."""
    return np.cos(delta) ** 2 - 0.5


def eq_412(h_swr=1.0):
    r"""Printed maximum h^2 = 6 h_swr^2 (eq. 412), attained e.g. at (3pi/4, 3pi/4, 3pi/4); the
    printed minimum 0 is attained e.g. at (pi/4, pi/4, pi/4)."""
    return 6 * h_swr ** 2


EQ412_ARGMAX = (3 * math.pi / 4,) * 3
EQ412_ARGMIN = (math.pi / 4,) * 3
