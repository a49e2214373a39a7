"""Chapter 3 of the seed (Ford 1997), *as printed*: rigid body with gimbaled momentum wheels.

Every function transcribes one numbered equation (or a tight group) of seed lines ~380-890 into
numpy, in the seed's own notation.  Nothing here is derived: each function evaluates what the
page says, including its apparent typos.  Where the scan lost a symbol (a dot, a transpose, a
``\\times`` superscript) the *reading decision* is stated in the docstring; nothing else is
changed.  The check (flexmex.derive.check.equations_ch34) compares these against the first-principles
model; this module is read by nothing else (see docs/INTERFACES.md, DESIGN one-way data flow).

Conventions (seed Sec. 3.1, App. A):

* ``A_s0, A_g`` are 3xN arrays whose columns are a_s0j, a_gj; ``A_t0`` has columns
  a_t0j = a_s0j x a_gj (the seed's definition a_tj = a_sj x a_gj, Sec. 3.1).
* ``I_sw, I_sg, I_s, I_g, I_t`` ... are N-vectors (the seed's diagonal N x N matrices, eq. 4);
  ``diag`` is applied inside.
* ``I`` (3x3), ``c`` (3), ``m`` are the system inertia about the body origin *including* the
  parallel-axis terms of the device masses (eq. 2), its first moment and its mass.
* single-device equations (33-58) take plain 3-vectors a_s, a_g, a_t and scalars.
"""
from __future__ import annotations

import numpy as np

# --------------------------------------------------------------------------------------------
# printed forms (LaTeX, as in the scan)
# --------------------------------------------------------------------------------------------
PRINTED: dict[str, str] = {
    "eq3": r"I_{sj} = I_{swj} + I_{sgj}",
    "eq6": r"\mathbf{p} = m\mathbf{v} + \boldsymbol{\omega}^\times \mathbf{c}",
    "eq8": r"\mathbf{h} = \mathbf{I}\boldsymbol{\omega} + \mathbf{c}^\times \mathbf{v} + \mathbf{A}_s \mathbf{h}_{sa} + \mathbf{A}_g \mathbf{h}_{ga} + \mathbf{A}_t \mathbf{h}_{ta}",
    "eq9": r"\mathbf{h}_{sa} = \mathbf{h}_{swa} + \mathbf{h}_{sga}",
    "eq10": r"\mathbf{h}_{swa} = \mathbf{I}_{sw} \mathbf{A}_s^T \boldsymbol{\omega} + \mathbf{h}_{swr}",
    "eq11": r"\mathbf{h}_{sga} = \mathbf{I}_{sg} \mathbf{A}_s^T \boldsymbol{\omega} + \mathbf{h}_{sgr}",
    "eq12": r"\mathbf{h}_{ga} = \mathbf{I}_g \mathbf{A}_g^T \boldsymbol{\omega} + \mathbf{h}_{gr}",
    "eq13": r"\mathbf{h}_{ta} = \mathbf{I}_t \mathbf{A}_t^T \boldsymbol{\omega} + \mathbf{h}_{tr}",
    "eq14": r"\mathbf{h}_{tr} = \mathbf{h}_{sgr} = \mathbf{0}",
    "eq15": r"\mathbf{h} = (\mathbf{I} + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T + \mathbf{A}_s \mathbf{I}_{sg} \mathbf{A}_s^T) \boldsymbol{\omega} + \mathbf{c}^\times \mathbf{v} + \mathbf{A}_s \mathbf{h}_{swa} + \mathbf{A}_g \mathbf{h}_{ga}",
    "eq18": r"\dot{\vec{p}} = -\boldsymbol{\omega}^\times \vec{p} + \vec{f}_e",
    "eq20": r"\dot{\vec{h}} = -\boldsymbol{\omega}^\times \vec{h} - \vec{v}^\times \vec{p} + \vec{g}_e",
    "eq21": r"\mathbf{h}_{gr} = \mathbf{h}_{ga} - \mathbf{I}_g \mathbf{A}_g^T \boldsymbol{\omega} = \mathbf{I}_g \boldsymbol{\omega}_{gr}",
    "eq22": r"\dot{\boldsymbol{\delta}} = \boldsymbol{\omega}_{gr} = \mathbf{I}_g^{-1} \mathbf{h}_{ga} - \mathbf{A}_g^T \boldsymbol{\omega}",
    "eq23": r"\mathbf{C} = \cos \delta \mathbf{1} + (1 - \cos \delta) \mathbf{a}_g \mathbf{a}_g^T - \sin \delta \mathbf{a}_g^\times",
    "eq24": r"\mathbf{a}_{sj} = \mathbf{C}_j^T \mathbf{a}_{sj_0} = \cos \delta_j \mathbf{a}_{sj_0} + (1 - \cos \delta_j) \mathbf{a}_{gj} \mathbf{a}_{gj}^T \mathbf{a}_{sj_0} + \sin \delta_j \mathbf{a}_{gj}^\times \mathbf{a}_{sj_0}",
    "eq25": r"\mathbf{a}_{sj} = \cos \delta_j \mathbf{a}_{sj_0} - \sin \delta_j \mathbf{a}_{tj_0}",
    "eq26": r"\mathbf{a}_{tj} = \cos \delta_j \mathbf{a}_{tj_0} + \sin \delta_j \mathbf{a}_{sj_0}",
    "eq27": r"\Delta^c = \text{diag}(\cos \boldsymbol{\delta})",
    "eq28": r"\Delta^s = \text{diag}(\sin \boldsymbol{\delta})",
    "eq29": r"\mathbf{A}_s = \mathbf{A}_{s0}\Delta^c - \mathbf{A}_{t0}\Delta^s",
    "eq30": r"\mathbf{A}_t = \mathbf{A}_{t0}\Delta^c + \mathbf{A}_{s0}\Delta^s",
    "eq31": r"\dot{\mathbf{A}}_s = -\mathbf{A}_t \text{diag}(\dot{\boldsymbol{\delta}})",
    "eq32": r"\dot{\mathbf{A}}_t = \mathbf{A}_s \text{diag}(\dot{\boldsymbol{\delta}})",
    "eq37": r"\dot{\vec{a}}_s = (\vec{\omega} + \delta\vec{a}_g) \times \vec{a}_s",
    "eq38": r"\vec{I}_w = I_{tw}\vec{1} + (I_{sw} - I_{tw})\vec{a}_s\vec{a}_s",
    "eq39": r"\dot{h}_{swa} = ((\vec{\omega} + \delta\vec{a}_g) \times \vec{a}_s) \cdot (I_{tw}\vec{1} + (I_{sw} - I_{tw})\vec{a}_s\vec{a}_s) \cdot \vec{\omega}_{wa} + g_w",
    "eq40": r"\vec{\omega}_{wa} = \vec{\omega}_{swr} + \vec{\omega}_{gwr} + \vec{\omega} = \omega_{swr} \vec{a}_s + \dot{\delta} \vec{a}_g + \vec{\omega}",
    "eq41": r"\dot{h}_{swa} = (\vec{\omega} \times \vec{a}_s - \dot{\delta} \vec{a}_t) \cdot (I_{tw} \dot{\delta} \vec{a}_g + I_{tw} \vec{\omega} + \omega_{swr} I_{sw} \vec{a}_s + (I_{sw} - I_{tw}) \vec{a}_s \vec{a}_s \cdot \vec{\omega}) + g_w",
    "eq42": r"\dot{h}_{swa} = (I_{tw} \dot{\delta} (\vec{\omega} \times \vec{a}_s) \cdot \vec{a}_g) - \dot{\delta} \vec{a}_t \cdot (I_{tw} \vec{\omega}) + g_w",
    "eq43": r"\dot{h}_{swa} = g_w",
    "eq44": r"\dot{\mathbf{h}}_{swa} = \mathbf{g}_w",
    "eq47": r"\dot{h}_{ga} = \dot{\vec{a}}_g \cdot \vec{h}_{\text{gmw}} + g_g",
    "eq48": r"\dot{h}_{ga} = (\vec{\omega} \times \vec{a}_g) \cdot \vec{h}_{\text{gmw}} + g_g = \vec{\omega} \cdot (\vec{a}_g \times \vec{h}_{\text{gmw}}) + g_g",
    "eq49": r"\vec{h}_{\text{gmw}} = \vec{I}_w \cdot \vec{\omega}_{wa} + \vec{I}_g \cdot \vec{\omega}_{ga}",
    "eq50": r"\vec{\omega}_{ga} = \vec{\omega}_{gr} + \vec{\omega} = \delta\vec{a}_g + \vec{\omega}",
    "eq51": r"\dot{h}_{ga} = \vec{\omega} \cdot (\vec{a}_g \times (\vec{I}_w \cdot (\omega_{swr}\vec{a}_s + \delta\vec{a}_g + \vec{\omega}) + \vec{I}_g \cdot (\delta\vec{a}_g + \vec{\omega}))) + g_g",
    "eq52": (r"\vec{\omega} \cdot (\vec{a}_g \times (I_{tw}\vec{I} + (I_{sw} - I_{tw})\vec{a}_s\vec{a}_s) \cdot (\omega_{swr}\vec{a}_s + \delta\vec{a}_g + \vec{\omega}))"
             r" = \vec{\omega} \cdot (\vec{a}_g \times (I_{tw}(\omega_{swr}\vec{a}_s + \vec{\omega}) + (\omega_{swr}(I_{sw} - I_{tw})\vec{a}_s + (I_{sw} - I_{tw})\vec{a}_s\vec{a}_s \cdot \vec{\omega})))"
             r" = \vec{\omega} \cdot (I_{tw}(\omega_{swr}\vec{a}_g \times \vec{a}_s + \vec{a}_g \times \vec{\omega}) + (\omega_{swr}(I_{sw} - I_{tw})\vec{a}_g \times \vec{a}_s + (I_{sw} - I_{tw})\vec{a}_g \times \vec{a}_s\vec{a}_s \cdot \vec{\omega}))"
             r" = \vec{\omega} \cdot (I_{tw}(-\omega_{swr}\vec{a}_t) + (-\omega_{swr}(I_{sw} - I_{tw})\vec{a}_t - (I_{sw} - I_{tw})\vec{a}_t\vec{a}_s \cdot \vec{\omega}))"
             r" = -\omega_{swr}I_{sw}\vec{\omega} \cdot \vec{a}_t - (I_{sw} - I_{tw})\vec{\omega} \cdot \vec{a}_t\vec{a}_s \cdot \vec{\omega}"),
    "eq53": r"\vec{I}_g = I_{sg}\vec{a}_s\vec{a}_s + I_{gg}\vec{a}_g\vec{a}_g + I_{tg}\vec{a}_t\vec{a}_t",
    "eq54": (r"\vec{\omega} \cdot (\vec{a}_g \times ((I_{sg}\vec{a}_s\vec{a}_s + I_{gg}\vec{a}_g\vec{a}_g + I_{tg}\vec{a}_t\vec{a}_t) \cdot (\dot{\delta}\vec{a}_g + \vec{\omega})))"
             r" = \vec{\omega} \cdot (I_{sg}\vec{a}_g \times \vec{a}_s\vec{a}_s + I_{tg}\vec{a}_g \times \vec{a}_t\vec{a}_t) \cdot \vec{\omega}"
             r" = \vec{\omega} \cdot (-I_{sg}\vec{a}_t\vec{a}_s + I_{tg}\vec{a}_s\vec{a}_t) \cdot \vec{\omega}"),
    "eq55": r"\dot{h}_{ga} = (I_{tw} + I_{tg} - I_{sw} - I_{sg})\vec{\omega} \cdot \vec{a}_s\vec{a}_t \cdot \vec{\omega} - I_{sw}\omega_{swr}\vec{\omega} \cdot \vec{a}_t + g_g",
    "eq56": r"\dot{h}_{ga} = (I_t - I_s)\mathbf{a}_s^T \boldsymbol{\omega} \mathbf{a}_t^T \boldsymbol{\omega} - I_{sw}\omega_{swr}\mathbf{a}_t^T \boldsymbol{\omega} + g_g",
    "eq57": r"h_{swa} = I_{sw} \mathbf{a}_s^T \boldsymbol{\omega} + I_{sw} \omega_{swr}",
    "eq58": r"\dot{h}_{ga} = ((I_t - I_{sg}) \mathbf{a}_s^T \boldsymbol{\omega} - h_{swa}) \mathbf{a}_t^T \boldsymbol{\omega} + g_g",
    "eq59": r"\dot{\mathbf{h}}_{ga} = ((\mathbf{I}_t - \mathbf{I}_{sg}) \mathbf{A}_s^T \boldsymbol{\omega} - \mathbf{h}_{swa}) \star (\mathbf{A}_t^T \boldsymbol{\omega}) + \mathbf{g}_g",
    "eq60": r"\mathbf{u} \star \mathbf{v} = \text{diag}(\mathbf{u})\mathbf{v} = \text{diag}(\mathbf{v})\mathbf{u}",
    "eq61": r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}",
    "eq62": r"\mathbf{G}(\mathbf{q}) = \begin{bmatrix} -q_1 & -q_2 & -q_3 \\ q_0 & -q_3 & q_2 \\ q_3 & q_0 & -q_1 \\ -q_2 & q_1 & q_0 \end{bmatrix}",
    "eq63": r"\dot{\mathbf{h}} = -\boldsymbol{\omega}^\times \mathbf{h} - \mathbf{v}^\times \mathbf{p} + \mathbf{g}_e",
    "eq64": r"\dot{\mathbf{p}} = -\boldsymbol{\omega}^\times \mathbf{p} + \mathbf{f}_e",
    "eq65": r"\dot{\mathbf{h}}_{swa} = \mathbf{g}_w",
    "eq66": r"\dot{\mathbf{h}}_{ga} = ((\mathbf{I}_t - \mathbf{I}_{sg})\mathbf{A}_s^T \boldsymbol{\omega} - \mathbf{h}_{swa}) \star (\mathbf{A}_t^T \boldsymbol{\omega}) + \mathbf{g}_g",
    "eq67": r"\dot{\boldsymbol{\delta}} = \mathbf{I}_g^{-1} \mathbf{h}_{ga} - \mathbf{A}_g^T \boldsymbol{\omega}",
    "eq68": r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}",
    "eq69": r"\mathbf{A}_s = \mathbf{A}_{s0} \boldsymbol{\Delta}^c - \mathbf{A}_{t0} \boldsymbol{\Delta}^s",
    "eq70": r"\mathbf{A}_t = \mathbf{A}_{t0} \boldsymbol{\Delta}^c + \mathbf{A}_{s0} \boldsymbol{\Delta}^s",
    "eq71": (r"\begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_{ga} \\ \mathbf{h}_{swa} \end{bmatrix} = "
             r"\begin{bmatrix} \mathbf{J} & \mathbf{c}^\times & \mathbf{A}_g \mathbf{I}_g & \mathbf{A}_s \mathbf{I}_{sw} \\ "
             r"-\mathbf{c}^\times & m\mathbf{1} & \mathbf{0}^{(3 \times N)} & \mathbf{0}^{(3 \times N)} \\ "
             r"\mathbf{I}_g \mathbf{A}_g^T & \mathbf{0}^{(N \times 3)} & \mathbf{I}_g & \mathbf{0}^{(N \times N)} \\ "
             r"\mathbf{I}_{sw} \mathbf{A}_s^T & \mathbf{0}^{(N \times 3)} & \mathbf{0}^{(N \times N)} & \mathbf{I}_{sw} \end{bmatrix} "
             r"\begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \boldsymbol{\delta} \\ \boldsymbol{\omega}_{swr} \end{bmatrix} = \Phi_{gmw} \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \boldsymbol{\delta} \\ \boldsymbol{\omega}_{swr} \end{bmatrix}"),
    "eq72": r"\mathbf{J} = \mathbf{I} + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T + \mathbf{A}_s \mathbf{I}_s \mathbf{A}_s^T + \mathbf{A}_g \mathbf{I}_g \mathbf{A}_g^T",
    "eq73": r"\bar{\mathbf{p}}_{gmw} = \begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_{ga} \\ \mathbf{h}_{swa} \end{bmatrix}",
    "eq74": r"\bar{\mathbf{v}}_{gmw} = \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \dot{\boldsymbol{\delta}} \\ \boldsymbol{\omega}_{swr} \end{bmatrix}",
    "eq75": r"\bar{\mathbf{p}}_{gmw} = \Phi_{gmw} \bar{\mathbf{v}}_{gmw}",
    "eq76": r"\mathbf{h}_{ga} = \mathbf{I}_g \mathbf{A}_g^T \boldsymbol{\omega}",
    "eq77": r"\dot{\mathbf{h}} = -\boldsymbol{\omega}^\times \mathbf{h} - \mathbf{v}^\times \mathbf{p} + \mathbf{g}_e",
    "eq78": r"\dot{\mathbf{p}} = -\boldsymbol{\omega}^\times \mathbf{p} + \mathbf{f}_e",
    "eq79": r"\dot{\mathbf{h}}_{swa} = \mathbf{g}_w",
    "eq80": r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}",
    "eq81": (r"\begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_{swa} \end{bmatrix} = "
             r"\begin{bmatrix} \mathbf{J} & \mathbf{c}^\times & \mathbf{A}_s \mathbf{I}_{sw} \\ -\mathbf{c}^\times & m\mathbf{1} & \mathbf{0}^{(3 \times N)} \\ "
             r"\mathbf{I}_{sw} \mathbf{A}_s^T & \mathbf{0}^{(N \times 3)} & \mathbf{I}_{sw} \end{bmatrix} \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \boldsymbol{\omega}_{swr} \end{bmatrix}"),
    "eq82": r"\mathbf{A}_s = \mathbf{A}_{s0}, \quad \mathbf{A}_t = \mathbf{A}_{t0}",
    "eq83": r"\mathbf{h}_{swa} = \mathbf{I}_{sw} \mathbf{A}_s^T \boldsymbol{\omega} + \mathbf{h}_{swr}",
    "eq84": r"\mathbf{h}_{swr} = \mathbf{I}_{sw} \boldsymbol{\omega}_{swr}",
    "eq85": r"\dot{\mathbf{h}} = -\boldsymbol{\omega}^\times \mathbf{h} - \mathbf{v}^\times \mathbf{p} + \mathbf{g}_e",
    "eq86": r"\dot{\mathbf{p}} = -\boldsymbol{\omega}^\times \mathbf{p} + \mathbf{f}_e",
    "eq87": r"\dot{\mathbf{h}}_{ga} = ((\mathbf{I}_t - \mathbf{I}_s) \mathbf{A}_s^T \boldsymbol{\omega} - \mathbf{h}_{swr}) \star (\mathbf{A}_t^T \boldsymbol{\omega}) + \mathbf{g}_g",
    "eq88": r"\dot{\boldsymbol{\delta}} = \mathbf{I}_g^{-1} \mathbf{h}_{ga} - \mathbf{A}_g^T \boldsymbol{\omega}",
    "eq89": r"\dot{\mathbf{q}} = \frac{1}{2} \mathbf{G}(\mathbf{q}) \boldsymbol{\omega}",
    "eq90": (r"\begin{bmatrix} \mathbf{h} \\ \mathbf{p} \\ \mathbf{h}_{ga} \end{bmatrix} = "
             r"\begin{bmatrix} \mathbf{J} & \mathbf{c}^\times & \mathbf{A}_g \mathbf{I}_g \\ -\mathbf{c}^\times & m\mathbf{1} & \mathbf{0}^{(3 \times N)} \\ "
             r"\mathbf{I}_g \mathbf{A}_g^T & \mathbf{0}^{(N \times 3)} & \mathbf{I}_g \end{bmatrix} \begin{bmatrix} \boldsymbol{\omega} \\ \mathbf{v} \\ \dot{\boldsymbol{\delta}} \end{bmatrix} + "
             r"\begin{bmatrix} \mathbf{A}_s \mathbf{h}_{swr} \\ \mathbf{0}^{(3 \times 1)} \\ \mathbf{0}^{(N \times 1)} \end{bmatrix}"),
    "eq97": r"T = \frac{1}{2} m (\vec{v} \cdot \vec{v}) + \vec{v} \cdot (\vec{\omega} \times \vec{c}) + \frac{1}{2} \vec{\omega} \cdot \vec{I} \cdot \vec{\omega} + \frac{1}{2} \vec{\omega}_{ga} \cdot \vec{I}_g \cdot \vec{\omega}_{ga} + \frac{1}{2} \vec{\omega}_{wa} \cdot \vec{I}_w \cdot \vec{\omega}_{wa}",
    "eq98": r"\vec{\omega}_{ga} = \delta \vec{a}_g + \vec{\omega}",
    "eq99": r"\vec{\omega}_{wa} = \omega_{swr} \vec{a}_s + \dot{\delta} \vec{a}_g + \vec{\omega}",
    "eq100": r"\vec{I}_g = I_{sg} \vec{a}_s \vec{a}_s + I_{tg} \vec{a}_t \vec{a}_t + I_{gg} \vec{a}_g \vec{a}_g",
    "eq101": r"\vec{I}_w = I_{tw} \vec{I} + (I_{sw} - I_{tw}) \vec{a}_s \vec{a}_s",
    "eq102": (r"T = \frac{1}{2} m (\vec{v} \cdot \vec{v}) + \vec{v} \cdot (\vec{\omega} \times \vec{c}) + \frac{1}{2} \vec{\omega} \cdot \vec{I} \cdot \vec{\omega}"
              r" + I_g \dot{\delta} \vec{a}_g \cdot \vec{\omega} + I_{sw} \omega_{swr} \vec{a}_s \cdot \vec{\omega} + \frac{1}{2} (I_g \dot{\delta}^2) + \frac{1}{2} (I_{sw} \omega_{swr}^2) + \frac{1}{2} \vec{\omega} \cdot \vec{I}_{gmw} \cdot \vec{\omega}"),
    "eq103": r"\vec{I}_{gmw} = I_s \vec{a}_s \vec{a}_s + I_t \vec{a}_t \vec{a}_t + I_g \vec{a}_g \vec{a}_g",
    "eq104": (r"T = \frac{1}{2} m \mathbf{v}^T \mathbf{v} + \mathbf{v}^T \boldsymbol{\omega} \times \mathbf{c} + \frac{1}{2} \boldsymbol{\omega}^T \mathbf{I} \boldsymbol{\omega}"
              r" + \frac{1}{2} \boldsymbol{\omega}^T (\mathbf{A}_s \mathbf{I}_s \mathbf{A}_s^T + \mathbf{A}_g \mathbf{I}_g \mathbf{A}_g^T + \mathbf{A}_t \mathbf{I}_t \mathbf{A}_t^T) \boldsymbol{\omega}"
              r" + \dot{\delta}^T \mathbf{I}_g \mathbf{A}_g^T \boldsymbol{\omega} + \omega_{swr}^T \mathbf{I}_{sw} \mathbf{A}_s^T \boldsymbol{\omega} + \frac{1}{2} \dot{\delta}^T \mathbf{I}_g \dot{\delta} + \frac{1}{2} \omega_{swr}^T \mathbf{I}_{sw} \omega_{swr}"),
    "eq105": r"T = \frac{1}{2} \bar{\mathbf{v}}_{gmw}^T \boldsymbol{\Phi}_{gmw} \bar{\mathbf{v}}_{gmw}",
    "eq106": r"\dot{T} = \mathbf{f}_e^T \mathbf{v} + \mathbf{g}_e^T \boldsymbol{\omega} + \mathbf{g}_g^T \dot{\boldsymbol{\delta}} + \mathbf{g}_w^T \boldsymbol{\omega}_{swr}",
    "eq107": r"\bar{\mathbf{g}}_{gmw} = \begin{bmatrix} \mathbf{g}_e \\ \mathbf{f}_e \\ \mathbf{g}_g \\ \mathbf{g}_w \end{bmatrix}",
    "eq108": r"\dot{T} = \bar{\mathbf{g}}_{gmw}^T \bar{\mathbf{v}}_{gmw}",
}


# --------------------------------------------------------------------------------------------
# notation (App. A eq. 340, eq. 60)
# --------------------------------------------------------------------------------------------
def skew(v) -> np.ndarray:
    """v^x of eq. 340: [[0, -v3, v2], [v3, 0, -v1], [-v2, v1, 0]]."""
    v = np.asarray(v, float)
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def star(u, v) -> np.ndarray:
    """Eq. 60: u * v = diag(u) v (term-by-term product)."""
    return np.diag(np.asarray(u, float)) @ np.asarray(v, float)


eq_60 = star


def transverse(A_s, A_g) -> np.ndarray:
    """Sec. 3.1: a_tj = a_sj x a_gj, column by column (3xN)."""
    A_s = np.asarray(A_s, float).reshape(3, -1)
    A_g = np.asarray(A_g, float).reshape(3, -1)
    return np.cross(A_s.T, A_g.T).T


def _d(x) -> np.ndarray:
    return np.diag(np.atleast_1d(np.asarray(x, float)))


def _col(x) -> np.ndarray:
    return np.atleast_1d(np.asarray(x, float))


# --------------------------------------------------------------------------------------------
# 3.1 kinematics and momenta (eqs. 3-32)
# --------------------------------------------------------------------------------------------
def eq_3(I_sw, I_sg):
    """Eq. 3: I_sj = I_swj + I_sgj (total spin-axis inertia of the GMW)."""
    return _col(I_sw) + _col(I_sg)


def eq_6(m, v, omega, c):
    """Eq. 6: p = m v + omega^x c."""
    return m * np.asarray(v, float) + skew(omega) @ np.asarray(c, float)


def eq_8(I, omega, c, v, A_s, A_g, A_t, h_sa, h_ga, h_ta):
    """Eq. 8: h = I omega + c^x v + A_s h_sa + A_g h_ga + A_t h_ta (body components)."""
    return (np.asarray(I, float) @ omega + skew(c) @ v + np.asarray(A_s) @ _col(h_sa)
            + np.asarray(A_g) @ _col(h_ga) + np.asarray(A_t) @ _col(h_ta))


def eq_9(h_swa, h_sga):
    """Eq. 9: h_sa = h_swa + h_sga."""
    return _col(h_swa) + _col(h_sga)


def eq_10(I_sw, A_s, omega, h_swr):
    """Eq. 10: h_swa = I_sw A_s^T omega + h_swr."""
    return _d(I_sw) @ np.asarray(A_s).T @ omega + _col(h_swr)


def eq_11(I_sg, A_s, omega, h_sgr):
    """Eq. 11: h_sga = I_sg A_s^T omega + h_sgr."""
    return _d(I_sg) @ np.asarray(A_s).T @ omega + _col(h_sgr)


def eq_12(I_g, A_g, omega, h_gr):
    """Eq. 12: h_ga = I_g A_g^T omega + h_gr."""
    return _d(I_g) @ np.asarray(A_g).T @ omega + _col(h_gr)


def eq_13(I_t, A_t, omega, h_tr):
    """Eq. 13: h_ta = I_t A_t^T omega + h_tr."""
    return _d(I_t) @ np.asarray(A_t).T @ omega + _col(h_tr)


def eq_14(N: int):
    """Eq. 14: h_tr = h_sgr = 0 (mechanical gimbals).  Returns (h_tr, h_sgr)."""
    return np.zeros(N), np.zeros(N)


def eq_15(I, I_t, I_sg, A_s, A_t, A_g, omega, c, v, h_swa, h_ga):
    """Eq. 15: h = (I + A_t I_t A_t^T + A_s I_sg A_s^T) omega + c^x v + A_s h_swa + A_g h_ga."""
    A_s, A_t, A_g = (np.asarray(a, float) for a in (A_s, A_t, A_g))
    M = np.asarray(I, float) + A_t @ _d(I_t) @ A_t.T + A_s @ _d(I_sg) @ A_s.T
    return M @ omega + skew(c) @ v + A_s @ _col(h_swa) + A_g @ _col(h_ga)


def eq_18(omega, p, f_e):
    """Eq. 18: p_dot = -omega^x p + f_e (printed with vector arrows; read as body components)."""
    return -skew(omega) @ p + f_e


def eq_20(omega, h, v, p, g_e):
    """Eq. 20: h_dot = -omega^x h - v^x p + g_e (printed with vector arrows; body components)."""
    return -skew(omega) @ h - skew(v) @ p + g_e


def eq_21_22(h_ga, I_g, A_g, omega):
    """Eqs. 21-22: h_gr = h_ga - I_g A_g^T omega = I_g omega_gr; delta_dot = omega_gr = I_g^{-1} h_ga - A_g^T omega.

    Returns (h_gr, omega_gr from eq. 21, delta_dot from eq. 22).
    """
    h_gr = _col(h_ga) - _d(I_g) @ np.asarray(A_g).T @ omega
    omega_gr = np.linalg.solve(_d(I_g), h_gr)
    delta_dot = np.linalg.solve(_d(I_g), _col(h_ga)) - np.asarray(A_g).T @ omega
    return h_gr, omega_gr, delta_dot


def eq_23(a_g, delta):
    """Eq. 23: C = cos(delta) 1 + (1 - cos(delta)) a_g a_g^T - sin(delta) a_g^x."""
    a_g = np.asarray(a_g, float)
    return np.cos(delta) * np.eye(3) + (1 - np.cos(delta)) * np.outer(a_g, a_g) - np.sin(delta) * skew(a_g)


def eq_24(a_g, a_s0, delta):
    """Eq. 24: a_s = C^T a_s0 = cos d a_s0 + (1 - cos d) a_g a_g^T a_s0 + sin d a_g^x a_s0.

    Returns (C^T a_s0 with C from eq. 23, the expanded right-hand side).
    """
    a_g, a_s0 = np.asarray(a_g, float), np.asarray(a_s0, float)
    lhs = eq_23(a_g, delta).T @ a_s0
    rhs = (np.cos(delta) * a_s0 + (1 - np.cos(delta)) * a_g * (a_g @ a_s0) + np.sin(delta) * skew(a_g) @ a_s0)
    return lhs, rhs


def eq_25_26(a_s0, a_t0, delta):
    """Eqs. 25-26: a_s = cos d a_s0 - sin d a_t0, a_t = cos d a_t0 + sin d a_s0."""
    a_s0, a_t0 = np.asarray(a_s0, float), np.asarray(a_t0, float)
    return np.cos(delta) * a_s0 - np.sin(delta) * a_t0, np.cos(delta) * a_t0 + np.sin(delta) * a_s0


def eq_27_28(delta):
    """Eqs. 27-28: Delta^c = diag(cos delta), Delta^s = diag(sin delta)."""
    delta = _col(delta)
    return np.diag(np.cos(delta)), np.diag(np.sin(delta))


def eq_29_30(A_s0, A_t0, delta):
    """Eqs. 29-30 (= 69-70): A_s = A_s0 Dc - A_t0 Ds, A_t = A_t0 Dc + A_s0 Ds."""
    Dc, Ds = eq_27_28(delta)
    A_s0, A_t0 = np.asarray(A_s0, float), np.asarray(A_t0, float)
    return A_s0 @ Dc - A_t0 @ Ds, A_t0 @ Dc + A_s0 @ Ds


eq_69_70 = eq_29_30


def eq_31_32(A_s, A_t, delta_dot):
    """Eqs. 31-32: A_s_dot = -A_t diag(delta_dot), A_t_dot = A_s diag(delta_dot) (rates in the body frame)."""
    return -np.asarray(A_t) @ _d(delta_dot), np.asarray(A_s) @ _d(delta_dot)


# --------------------------------------------------------------------------------------------
# 3.2.3 spin-axis momentum of one GMW (eqs. 33-44)
# --------------------------------------------------------------------------------------------
def eq_37(omega, delta_dot, a_s, a_g):
    """Eq. 37: a_s_dot = (omega + delta a_g) x a_s  (inertial derivative, body components).

    Reading: the printed "delta" (no dot) is read as delta_dot (a rate is required: the gimbal
    frame's angular velocity is omega + delta_dot a_g, as eqs. 40 and 50 say).
    """
    return np.cross(np.asarray(omega, float) + delta_dot * np.asarray(a_g, float), a_s)


def eq_38(I_tw, I_sw, a_s):
    """Eq. 38 (= 101): I_w = I_tw 1 + (I_sw - I_tw) a_s a_s (3x3)."""
    return I_tw * np.eye(3) + (I_sw - I_tw) * np.outer(a_s, a_s)


eq_101 = eq_38


def eq_40(omega_swr, a_s, delta_dot, a_g, omega):
    """Eq. 40 (= 99): omega_wa = omega_swr a_s + delta_dot a_g + omega."""
    return omega_swr * np.asarray(a_s, float) + delta_dot * np.asarray(a_g, float) + np.asarray(omega, float)


eq_99 = eq_40


def eq_39(omega, delta_dot, a_s, a_g, I_tw, I_sw, omega_wa, g_w):
    """Eq. 39: h_swa_dot = ((omega + delta a_g) x a_s) . I_w . omega_wa + g_w.

    Reading: "delta" without dot read as delta_dot (as in eq. 37).
    """
    return float(eq_37(omega, delta_dot, a_s, a_g) @ eq_38(I_tw, I_sw, a_s) @ omega_wa) + g_w


def eq_41(omega, a_s, a_t, a_g, delta_dot, I_tw, I_sw, omega_swr, g_w):
    """Eq. 41: (omega x a_s - delta_dot a_t) . (I_tw delta_dot a_g + I_tw omega + omega_swr I_sw a_s
    + (I_sw - I_tw) a_s a_s . omega) + g_w."""
    omega, a_s, a_t, a_g = (np.asarray(x, float) for x in (omega, a_s, a_t, a_g))
    left = np.cross(omega, a_s) - delta_dot * a_t
    right = I_tw * delta_dot * a_g + I_tw * omega + omega_swr * I_sw * a_s + (I_sw - I_tw) * a_s * (a_s @ omega)
    return float(left @ right) + g_w


def eq_42(omega, a_s, a_t, a_g, delta_dot, I_tw, g_w):
    """Eq. 42: (I_tw delta_dot (omega x a_s) . a_g) - delta_dot a_t . (I_tw omega) + g_w."""
    omega = np.asarray(omega, float)
    return float(I_tw * delta_dot * (np.cross(omega, a_s) @ a_g) - delta_dot * (np.asarray(a_t) @ (I_tw * omega))) + g_w


def eq_43_44(g_w):
    """Eqs. 43-44 (= 65, 79, 203): h_swa_dot = g_w."""
    return _col(g_w)


# --------------------------------------------------------------------------------------------
# 3.2.4 gimbal-axis momentum of one GMW (eqs. 45-60)
# --------------------------------------------------------------------------------------------
def eq_50(delta_dot, a_g, omega):
    """Eq. 50 (= 98): omega_ga = omega_gr + omega = delta a_g + omega.

    Reading: "delta" without dot read as delta_dot (an angular velocity).
    """
    return delta_dot * np.asarray(a_g, float) + np.asarray(omega, float)


eq_98 = eq_50


def eq_53(I_sg, I_gg, I_tg, a_s, a_g, a_t):
    """Eq. 53 (= 100): I_g = I_sg a_s a_s + I_gg a_g a_g + I_tg a_t a_t (gimbal frame, 3x3)."""
    return I_sg * np.outer(a_s, a_s) + I_gg * np.outer(a_g, a_g) + I_tg * np.outer(a_t, a_t)


eq_100 = eq_53


def eq_49(I_w, omega_wa, I_gdy, omega_ga):
    """Eq. 49: h_gmw = I_w . omega_wa + I_g . omega_ga."""
    return np.asarray(I_w) @ omega_wa + np.asarray(I_gdy) @ omega_ga


def eq_47_48(omega, a_g, h_gmw, g_g):
    """Eqs. 47-48: h_ga_dot = a_g_dot . h_gmw + g_g with a_g_dot = omega x a_g
    = omega . (a_g x h_gmw) + g_g.  Returns (eq. 47/first form of 48, second form of 48)."""
    omega, a_g, h_gmw = (np.asarray(x, float) for x in (omega, a_g, h_gmw))
    return float(np.cross(omega, a_g) @ h_gmw) + g_g, float(omega @ np.cross(a_g, h_gmw)) + g_g


def eq_51(omega, a_s, a_g, omega_swr, delta_dot, I_w, I_gdy, g_g):
    """Eq. 51: omega . (a_g x (I_w . (omega_swr a_s + delta a_g + omega) + I_g . (delta a_g + omega))) + g_g.

    Reading: "delta" without dot read as delta_dot (twice).
    """
    omega, a_s, a_g = (np.asarray(x, float) for x in (omega, a_s, a_g))
    inner = np.asarray(I_w) @ (omega_swr * a_s + delta_dot * a_g + omega) + np.asarray(I_gdy) @ (delta_dot * a_g + omega)
    return float(omega @ np.cross(a_g, inner)) + g_g


def eq_52(omega, a_s, a_g, a_t, omega_swr, delta_dot, I_tw, I_sw):
    """Eq. 52, the five members of the printed chain (first part of eq. 51), in order.

    [0] omega . (a_g x (I_tw 1 + (I_sw - I_tw) a_s a_s) . (omega_swr a_s + delta a_g + omega))
    [1] omega . (a_g x (I_tw (omega_swr a_s + omega) + (omega_swr (I_sw - I_tw) a_s + (I_sw - I_tw) a_s a_s . omega)))
    [2] omega . (I_tw (omega_swr a_g x a_s + a_g x omega) + (omega_swr (I_sw - I_tw) a_g x a_s + (I_sw - I_tw) a_g x a_s a_s . omega))
    [3] omega . (I_tw (-omega_swr a_t) + (-omega_swr (I_sw - I_tw) a_t - (I_sw - I_tw) a_t a_s . omega))
    [4] -omega_swr I_sw omega . a_t - (I_sw - I_tw) omega . a_t a_s . omega

    Reading: "delta" in [0] read as delta_dot; line [1] drops the delta_dot a_g term as printed.
    """
    w, a_s, a_g, a_t = (np.asarray(x, float) for x in (omega, a_s, a_g, a_t))
    Iw = I_tw * np.eye(3) + (I_sw - I_tw) * np.outer(a_s, a_s)
    d = I_sw - I_tw
    ws = a_s @ w
    l0 = w @ np.cross(a_g, Iw @ (omega_swr * a_s + delta_dot * a_g + w))
    l1 = w @ np.cross(a_g, I_tw * (omega_swr * a_s + w) + (omega_swr * d * a_s + d * a_s * ws))
    l2 = w @ (I_tw * (omega_swr * np.cross(a_g, a_s) + np.cross(a_g, w))
              + (omega_swr * d * np.cross(a_g, a_s) + d * np.cross(a_g, a_s) * ws))
    l3 = w @ (I_tw * (-omega_swr * a_t) + (-omega_swr * d * a_t - d * a_t * ws))
    l4 = -omega_swr * I_sw * (w @ a_t) - d * (w @ a_t) * ws
    return [float(l0), float(l1), float(l2), float(l3), float(l4)]


def eq_54(omega, a_s, a_g, a_t, delta_dot, I_sg, I_gg, I_tg):
    """Eq. 54, the three members of the printed chain (second part of eq. 51), in order.

    [0] omega . (a_g x ((I_sg a_s a_s + I_gg a_g a_g + I_tg a_t a_t) . (delta_dot a_g + omega)))
    [1] omega . (I_sg a_g x a_s a_s + I_tg a_g x a_t a_t) . omega
    [2] omega . (-I_sg a_t a_s + I_tg a_s a_t) . omega
    (dyads "x y" are outer products x y^T.)
    """
    w, a_s, a_g, a_t = (np.asarray(x, float) for x in (omega, a_s, a_g, a_t))
    Ig = eq_53(I_sg, I_gg, I_tg, a_s, a_g, a_t)
    l0 = w @ np.cross(a_g, Ig @ (delta_dot * a_g + w))
    D1 = I_sg * np.outer(np.cross(a_g, a_s), a_s) + I_tg * np.outer(np.cross(a_g, a_t), a_t)
    l1 = w @ D1 @ w
    D2 = -I_sg * np.outer(a_t, a_s) + I_tg * np.outer(a_s, a_t)
    l2 = w @ D2 @ w
    return [float(l0), float(l1), float(l2)]


def eq_55(I_tw, I_tg, I_sw, I_sg, omega, a_s, a_t, omega_swr, g_g):
    """Eq. 55: (I_tw + I_tg - I_sw - I_sg) omega . a_s a_t . omega - I_sw omega_swr omega . a_t + g_g."""
    w = np.asarray(omega, float)
    return float((I_tw + I_tg - I_sw - I_sg) * (w @ a_s) * (np.asarray(a_t) @ w) - I_sw * omega_swr * (w @ a_t)) + g_g


def eq_56(I_t, I_s, a_s, a_t, omega, I_sw, omega_swr, g_g):
    """Eq. 56: (I_t - I_s) a_s^T omega a_t^T omega - I_sw omega_swr a_t^T omega + g_g."""
    w = np.asarray(omega, float)
    return float((I_t - I_s) * (a_s @ w) * (a_t @ w) - I_sw * omega_swr * (a_t @ w)) + g_g


def eq_57(I_sw, a_s, omega, omega_swr):
    """Eq. 57: h_swa = I_sw a_s^T omega + I_sw omega_swr."""
    return float(I_sw * (np.asarray(a_s) @ omega) + I_sw * omega_swr)


def eq_58(I_t, I_sg, a_s, a_t, omega, h_swa, g_g):
    """Eq. 58: ((I_t - I_sg) a_s^T omega - h_swa) a_t^T omega + g_g."""
    w = np.asarray(omega, float)
    return float(((I_t - I_sg) * (a_s @ w) - h_swa) * (a_t @ w)) + g_g


def eq_59(I_t, I_sg, A_s, A_t, omega, h_swa, g_g):
    """Eq. 59 (= 66, 204): h_ga_dot = ((I_t - I_sg) A_s^T omega - h_swa) * (A_t^T omega) + g_g."""
    A_s, A_t = np.asarray(A_s, float), np.asarray(A_t, float)
    return star(_d(_col(I_t) - _col(I_sg)) @ A_s.T @ omega - _col(h_swa), A_t.T @ omega) + _col(g_g)


# --------------------------------------------------------------------------------------------
# 3.2.5 kinematics (eqs. 61-62)
# --------------------------------------------------------------------------------------------
def G(q) -> np.ndarray:
    """Eq. 62: G(q), scalar-first quaternion."""
    q0, q1, q2, q3 = np.asarray(q, float)
    return np.array([[-q1, -q2, -q3], [q0, -q3, q2], [q3, q0, -q1], [-q2, q1, q0]])


def eq_61_62(q, omega):
    """Eqs. 61-62 (= 68, 80, 89, 208): q_dot = 1/2 G(q) omega."""
    return 0.5 * G(q) @ np.asarray(omega, float)


# --------------------------------------------------------------------------------------------
# 3.2.6 GMW summary (eqs. 63-75)
# --------------------------------------------------------------------------------------------
def eq_72(I, A_t, I_t, A_s, I_s, A_g, I_g):
    """Eq. 72: J = I + A_t I_t A_t^T + A_s I_s A_s^T + A_g I_g A_g^T."""
    A_s, A_t, A_g = (np.asarray(a, float).reshape(3, -1) for a in (A_s, A_t, A_g))
    return np.asarray(I, float) + A_t @ _d(I_t) @ A_t.T + A_s @ _d(I_s) @ A_s.T + A_g @ _d(I_g) @ A_g.T


def eq_71_phi_gmw(J, c, m, A_g, A_s, I_g, I_sw):
    """Eq. 71: Phi_gmw = [[J, c^x, A_g I_g, A_s I_sw], [-c^x, m 1, 0, 0], [I_g A_g^T, 0, I_g, 0],
    [I_sw A_s^T, 0, 0, I_sw]] acting on (omega, v, delta, omega_swr).

    Reading: the third velocity block printed "delta" is read as delta_dot (as eq. 74 prints it).
    """
    A_g, A_s = np.asarray(A_g, float).reshape(3, -1), np.asarray(A_s, float).reshape(3, -1)
    N = A_g.shape[1]
    Ig, Isw = _d(I_g), _d(I_sw)
    Z3N, ZNN = np.zeros((3, N)), np.zeros((N, N))
    C = skew(c)
    return np.block([
        [np.asarray(J, float), C, A_g @ Ig, A_s @ Isw],
        [-C, m * np.eye(3), Z3N, Z3N],
        [Ig @ A_g.T, Z3N.T, Ig, ZNN],
        [Isw @ A_s.T, Z3N.T, ZNN, Isw],
    ])


def eq_73_75(Phi, pbar):
    """Eqs. 73-75: pbar_gmw = Phi_gmw vbar_gmw, solved for vbar_gmw = (omega, v, delta_dot, omega_swr)."""
    return np.linalg.solve(np.asarray(Phi, float), np.asarray(pbar, float))


def eq_63_68(h, p, h_swa, h_ga, q, omega, v, A_s, A_t, A_g, I_t, I_sg, I_g, g_e, f_e, g_w, g_g):
    """Eqs. 63-68 (GMW summary).  Returns the rates (h_dot, p_dot, h_swa_dot, h_ga_dot, delta_dot, q_dot).

    63 h_dot = -omega^x h - v^x p + g_e;   64 p_dot = -omega^x p + f_e;   65 h_swa_dot = g_w;
    66 h_ga_dot = ((I_t - I_sg) A_s^T omega - h_swa) * (A_t^T omega) + g_g;
    67 delta_dot = I_g^{-1} h_ga - A_g^T omega;   68 q_dot = 1/2 G(q) omega.
    """
    h_dot = -skew(omega) @ h - skew(v) @ p + g_e
    p_dot = -skew(omega) @ p + f_e
    h_swa_dot = _col(g_w).copy()
    h_ga_dot = eq_59(I_t, I_sg, A_s, A_t, omega, h_swa, g_g)
    delta_dot = np.linalg.solve(_d(I_g), _col(h_ga)) - np.asarray(A_g).T @ omega
    return h_dot, p_dot, h_swa_dot, h_ga_dot, delta_dot, eq_61_62(q, omega)


# --------------------------------------------------------------------------------------------
# 3.2.7 momentum wheels (eqs. 76-82)
# --------------------------------------------------------------------------------------------
def eq_76(I_g, A_g, omega):
    """Eq. 76: h_ga = I_g A_g^T omega (delta_dot = 0)."""
    return _d(I_g) @ np.asarray(A_g).T @ omega


def eq_77_80(h, p, q, omega, v, g_e, f_e, g_w):
    """Eqs. 77-80 (MW summary): rates (h_dot, p_dot, h_swa_dot, q_dot)."""
    return (-skew(omega) @ h - skew(v) @ p + g_e, -skew(omega) @ p + f_e, _col(g_w).copy(), eq_61_62(q, omega))


def eq_81_phi_mw(J, c, m, A_s, I_sw):
    """Eq. 81: Phi_mw = [[J, c^x, A_s I_sw], [-c^x, m 1, 0], [I_sw A_s^T, 0, I_sw]] on (omega, v, omega_swr).

    J is that of eq. 72 (the text says "where" and gives only A_s, A_t of eq. 82; J is read as eq. 72's,
    evaluated at the fixed axes).
    """
    A_s = np.asarray(A_s, float).reshape(3, -1)
    N = A_s.shape[1]
    Isw = _d(I_sw)
    C = skew(c)
    return np.block([
        [np.asarray(J, float), C, A_s @ Isw],
        [-C, m * np.eye(3), np.zeros((3, N))],
        [Isw @ A_s.T, np.zeros((N, 3)), Isw],
    ])


def eq_82(A_s0, A_t0):
    """Eq. 82: A_s = A_s0, A_t = A_t0 (gimbal angles constant, "set to zero without loss of generality").

    Reading: for a wheel locked at a nonzero angle delta0, A_s0/A_t0 here are the axes at delta0
    (the seed's "without loss of generality" re-zeroes the gimbal angle at the lock).
    """
    return np.asarray(A_s0, float), np.asarray(A_t0, float)


# --------------------------------------------------------------------------------------------
# 3.2.8 control moment gyros (eqs. 83-90)
# --------------------------------------------------------------------------------------------
def eq_83(I_sw, A_s, omega, h_swr):
    """Eq. 83: h_swa = I_sw A_s^T omega + h_swr (h_swr constant)."""
    return eq_10(I_sw, A_s, omega, h_swr)


def eq_84(I_sw, omega_swr):
    """Eq. 84: h_swr = I_sw omega_swr."""
    return _d(I_sw) @ _col(omega_swr)


def eq_85_89(h, p, h_ga, q, omega, v, A_s, A_t, A_g, I_t, I_s, I_g, h_swr, g_e, f_e, g_g):
    """Eqs. 85-89 (CMG summary): rates (h_dot, p_dot, h_ga_dot, delta_dot, q_dot).

    87 h_ga_dot = ((I_t - I_s) A_s^T omega - h_swr) * (A_t^T omega) + g_g;  88 delta_dot = I_g^{-1} h_ga - A_g^T omega.
    """
    A_s, A_t = np.asarray(A_s, float), np.asarray(A_t, float)
    h_ga_dot = star(_d(_col(I_t) - _col(I_s)) @ A_s.T @ omega - _col(h_swr), A_t.T @ omega) + _col(g_g)
    delta_dot = np.linalg.solve(_d(I_g), _col(h_ga)) - np.asarray(A_g).T @ omega
    return (-skew(omega) @ h - skew(v) @ p + g_e, -skew(omega) @ p + f_e, h_ga_dot, delta_dot, eq_61_62(q, omega))


def eq_90_phi_cmg(J, c, m, A_g, I_g, A_s, h_swr):
    """Eq. 90: [h; p; h_ga] = [[J, c^x, A_g I_g], [-c^x, m 1, 0], [I_g A_g^T, 0, I_g]] [omega; v; delta_dot]
    + [A_s h_swr; 0; 0].  Returns (Phi_cmg, offset)."""
    A_g, A_s = np.asarray(A_g, float).reshape(3, -1), np.asarray(A_s, float).reshape(3, -1)
    N = A_g.shape[1]
    Ig = _d(I_g)
    C = skew(c)
    Phi = np.block([
        [np.asarray(J, float), C, A_g @ Ig],
        [-C, m * np.eye(3), np.zeros((3, N))],
        [Ig @ A_g.T, np.zeros((N, 3)), Ig],
    ])
    off = np.concatenate([A_s @ _col(h_swr), np.zeros(3), np.zeros(N)])
    return Phi, off


# --------------------------------------------------------------------------------------------
# 3.3 energy (eqs. 97-108)
# --------------------------------------------------------------------------------------------
def eq_97_101(m, v, omega, c, I, a_s, a_g, a_t, delta_dot, omega_swr, I_sw, I_tw, I_sg, I_gg, I_tg):
    """Eq. 97 with eqs. 98-101, for one GMW:
    T = 1/2 m v.v + v.(omega x c) + 1/2 omega.I.omega + 1/2 omega_ga.I_g.omega_ga + 1/2 omega_wa.I_w.omega_wa.

    Reading: eq. 98's "delta" read as delta_dot.  For N devices the last two terms are summed
    over the devices (the text: "the total ... may then be formed by summing"); a_s ... I_tg may
    then be 3xN / N-arrays.
    """
    v, omega, c = (np.asarray(x, float) for x in (v, omega, c))
    T = 0.5 * m * v @ v + v @ np.cross(omega, c) + 0.5 * omega @ np.asarray(I, float) @ omega
    A_s, A_g, A_t = (np.asarray(x, float).reshape(3, -1) for x in (a_s, a_g, a_t))
    dd, ws = _col(delta_dot), _col(omega_swr)
    I_sw, I_tw, I_sg, I_gg, I_tg = (_col(x) for x in (I_sw, I_tw, I_sg, I_gg, I_tg))
    for j in range(A_s.shape[1]):
        w_ga = eq_98(dd[j], A_g[:, j], omega)
        w_wa = eq_99(ws[j], A_s[:, j], dd[j], A_g[:, j], omega)
        Ig = eq_100(I_sg[j], I_gg[j], I_tg[j], A_s[:, j], A_g[:, j], A_t[:, j])
        Iw = eq_101(I_tw[j], I_sw[j], A_s[:, j])
        T += 0.5 * w_ga @ Ig @ w_ga + 0.5 * w_wa @ Iw @ w_wa
    return float(T)


def eq_102_103(m, v, omega, c, I, a_s, a_g, a_t, delta_dot, omega_swr, I_sw, I_s, I_t, I_g):
    """Eqs. 102-103, for one GMW (summed over devices for N, as for eq. 97):
    T = 1/2 m v.v + v.(omega x c) + 1/2 omega.I.omega + I_g delta_dot a_g.omega + I_sw omega_swr a_s.omega
        + 1/2 I_g delta_dot^2 + 1/2 I_sw omega_swr^2 + 1/2 omega.I_gmw.omega,
    I_gmw = I_s a_s a_s + I_t a_t a_t + I_g a_g a_g."""
    v, omega, c = (np.asarray(x, float) for x in (v, omega, c))
    T = 0.5 * m * v @ v + v @ np.cross(omega, c) + 0.5 * omega @ np.asarray(I, float) @ omega
    A_s, A_g, A_t = (np.asarray(x, float).reshape(3, -1) for x in (a_s, a_g, a_t))
    dd, ws = _col(delta_dot), _col(omega_swr)
    I_sw, I_s, I_t, I_g = (_col(x) for x in (I_sw, I_s, I_t, I_g))
    for j in range(A_s.shape[1]):
        s, g, t = A_s[:, j], A_g[:, j], A_t[:, j]
        Igmw = I_s[j] * np.outer(s, s) + I_t[j] * np.outer(t, t) + I_g[j] * np.outer(g, g)
        T += (I_g[j] * dd[j] * (g @ omega) + I_sw[j] * ws[j] * (s @ omega) + 0.5 * I_g[j] * dd[j] ** 2
              + 0.5 * I_sw[j] * ws[j] ** 2 + 0.5 * omega @ Igmw @ omega)
    return float(T)


def eq_104(m, v, omega, c, I, A_s, A_g, A_t, I_s, I_g, I_t, I_sw, delta_dot, omega_swr):
    """Eq. 104: T = 1/2 m v^T v + v^T omega x c + 1/2 omega^T I omega
    + 1/2 omega^T (A_s I_s A_s^T + A_g I_g A_g^T + A_t I_t A_t^T) omega + delta_dot^T I_g A_g^T omega
    + omega_swr^T I_sw A_s^T omega + 1/2 delta_dot^T I_g delta_dot + 1/2 omega_swr^T I_sw omega_swr.

    Reading: "v^T omega x c" is v^T (omega^x c)."""
    v, omega, c = (np.asarray(x, float) for x in (v, omega, c))
    A_s, A_g, A_t = (np.asarray(x, float).reshape(3, -1) for x in (A_s, A_g, A_t))
    dd, ws = _col(delta_dot), _col(omega_swr)
    Is, Ig, It, Isw = _d(I_s), _d(I_g), _d(I_t), _d(I_sw)
    T = (0.5 * m * v @ v + v @ skew(omega) @ c + 0.5 * omega @ np.asarray(I, float) @ omega
         + 0.5 * omega @ (A_s @ Is @ A_s.T + A_g @ Ig @ A_g.T + A_t @ It @ A_t.T) @ omega
         + dd @ Ig @ A_g.T @ omega + ws @ Isw @ A_s.T @ omega + 0.5 * dd @ Ig @ dd + 0.5 * ws @ Isw @ ws)
    return float(T)


def eq_105(vbar, Phi):
    """Eq. 105 (= 199): T = 1/2 vbar^T Phi vbar."""
    vbar = np.asarray(vbar, float)
    return float(0.5 * vbar @ np.asarray(Phi, float) @ vbar)


def eq_106(f_e, v, g_e, omega, g_g, delta_dot, g_w, omega_swr):
    """Eq. 106: T_dot = f_e^T v + g_e^T omega + g_g^T delta_dot + g_w^T omega_swr."""
    return float(np.asarray(f_e) @ v + np.asarray(g_e) @ omega + _col(g_g) @ _col(delta_dot) + _col(g_w) @ _col(omega_swr))


def eq_107_108(g_e, f_e, g_g, g_w, vbar):
    """Eqs. 107-108: gbar = (g_e, f_e, g_g, g_w); T_dot = gbar^T vbar."""
    gbar = np.concatenate([_col(g_e), _col(f_e), _col(g_g), _col(g_w)])
    return float(gbar @ np.asarray(vbar, float))
