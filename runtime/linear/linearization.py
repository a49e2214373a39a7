"""A, B, C, D at a state, and the reduced model without the conserved rigid-body coordinates.

Full model: xdot = f(x, u) (the generated rhs), y = g(x) (the generated outputs);
A = df/dx and B = df/du are the stored Jacobians ``rhs_jac_x`` / ``rhs_jac_u`` of
``<name>.casadi`` (CasADi AD through the structured solve of Phi vbar = pbar - p0),
C = dg/dx by CasADi AD of ``outputs``, D = 0 (no output reads an input).  The states, inputs
and outputs keep the manifest's names and order.

Reduced model (``reduce``).  Without external torque and force (g_e = f_e = 0) the free-floating
spacecraft conserves its inertial angular momentum H = R(q) h and linear momentum P = R(q) p
(seed eqs. 63-64: hdot = h^x omega + v^x p + g_e, pdot = p^x omega + f_e, so
d(R h)/dt = R (v^x p + g_e), d(R p)/dt = R f_e; v^x p is of second order about rest, p = 0), and
the kinematics qdot = 1/2 q (x) (0, omega) (seed eq. 62) conserve |q|^2.  Each such c(x) gives a
row w = dc/dx(x0) with w A = 0 exactly at an equilibrium (d/dt c = c'(x) f(x) = 0 for all x;
differentiate and use f(x0) = 0).  These 7 rows are computed exactly (CasADi AD of R(q) h,
R(q) p, |q|^2; R of the manifest's conventions: Hamilton, scalar first, body to inertial).

The reduced model lives on the level set of the 7 conserved quantities: its states are the
full states less h_x, h_y, h_z, p_x, p_y, p_z and the quaternion component q_k of largest
|q_k| (q_0 at the default attitude); these are solved from W dx = 0,
dx_E = -W_E^-1 W_K dx_K, so dx = T dx_K, and A_r = S A T, C_r = C T (S picks the kept rows).
The kept states keep their manifest names; the attitude stays (three components of q, the
controller's attitude error).  Only the inputs that conserve H and P are kept (w B = 0:
gimbal and wheel torques; g_e and f_e are dropped and listed).  The eigenvalues of A_r are those
of A less the 7 zero eigenvalues of the conserved directions, so its frequencies are exactly
the ones ``flexmex modes`` reports (it computes them from A_r).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .access import Generated
from .equilibrium import residual

#: relative size of w A and w B below which a row is conserved / an input conserves it
CONSERVED_TOL = 1e-9


@dataclass
class StateSpace:
    name: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    x0: np.ndarray               # the full state linearized at
    xdot0: np.ndarray            # rhs(x0, 0): zero at an equilibrium
    reduced: bool = False
    notes: dict = field(default_factory=dict)
    T: np.ndarray | None = None  # reduced: full dx = T dx_reduced

    def as_dict(self) -> dict:
        return {"A": self.A, "B": self.B, "C": self.C, "D": self.D, "x0": self.x0, "xdot0": self.xdot0,
                "states": self.states, "inputs": self.inputs, "outputs": self.outputs}


def output_jacobian(gm: Generated):
    """dy/dx of the generated ``outputs`` by CasADi AD (not stored in the file: see
    derive/emit/casadi.py), cached on the model."""
    import casadi as ca

    if "outputs_jac_x" not in gm.functions:
        f = gm.functions["outputs"]
        x, p = f.sx_in()
        gm.functions["outputs_jac_x"] = ca.Function("outputs_jac_x", [x, p], [ca.densify(ca.jacobian(f(x, p), x))],
                                                    ["x", "p"], ["C"])
    return gm.functions["outputs_jac_x"]


def linearize(gm: Generated, x0, p=None, outputs: bool = True) -> StateSpace:
    """A, B (and C, D with ``outputs``; else C, D have no rows) at x0, u = 0."""
    p = gm.default_params() if p is None else np.asarray(p, float)
    x0 = np.asarray(x0, float)
    u0 = np.zeros(len(gm.inputs))
    A = np.asarray(gm.functions["rhs_jac_x"](x0, u0, p))
    B = np.asarray(gm.functions["rhs_jac_u"](x0, u0, p))
    C = np.asarray(output_jacobian(gm)(x0, p)) if outputs else np.zeros((0, A.shape[0]))
    D = np.zeros((C.shape[0], B.shape[1]))
    return StateSpace(gm.name, A, B, C, D, gm.states, gm.inputs, gm.outputs if outputs else [], x0,
                      residual(gm, x0, p))


def conserved_rows(gm: Generated, x0) -> tuple[np.ndarray, list[str]]:
    """W (7 x nx): the gradients of R(q) h, R(q) p and |q|^2 at x0 (module docstring)."""
    import casadi as ca

    states = gm.states
    n = len(states)
    x = ca.SX.sym("x", n)
    ix = {s: i for i, s in enumerate(states)}
    q0, q1, q2, q3 = (x[ix[f"q_{i}"]] for i in range(4))
    R = ca.vertcat(                                   # body -> inertial, Hamilton, scalar first
        ca.horzcat(q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)),
        ca.horzcat(2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q2 * q3 - q0 * q1)),
        ca.horzcat(2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2))
    h = ca.vertcat(*[x[ix[f"h_{a}"]] for a in "xyz"])
    pl = ca.vertcat(*[x[ix[f"p_{a}"]] for a in "xyz"])
    c = ca.vertcat(R @ h, R @ pl, q0**2 + q1**2 + q2**2 + q3**2)
    W = np.asarray(ca.Function("w", [x], [ca.jacobian(c, x)])(x0))
    return W, ["H_x", "H_y", "H_z", "P_x", "P_y", "P_z", "|q|^2"]


def reduce(gm: Generated, ss: StateSpace) -> StateSpace:
    """The model on the level set of the conserved momenta (module docstring)."""
    states = ss.states
    W, what = conserved_rows(gm, ss.x0)
    scale = max(np.abs(ss.A).max(), 1e-300)
    wa = np.abs(W @ ss.A).max(axis=1) / (scale * np.abs(W).max(axis=1))
    iq = [states.index(f"q_{i}") for i in range(4)]
    kq = iq[int(np.argmax(np.abs(ss.x0[iq])))]
    elim = [states.index(f"{g}_{a}") for g in "hp" for a in "xyz"] + [kq]
    keep = [i for i in range(len(states)) if i not in elim]
    WE, WK = W[:, elim], W[:, keep]
    T = np.zeros((len(states), len(keep)))
    T[keep, np.arange(len(keep))] = 1.0
    T[elim, :] = -np.linalg.solve(WE, WK)
    wb = np.abs(W @ ss.B).max(axis=0) / max(np.abs(ss.B).max(), 1e-300)
    ukeep = [j for j in range(len(ss.inputs)) if wb[j] <= CONSERVED_TOL]
    udrop = [ss.inputs[j] for j in range(len(ss.inputs)) if j not in ukeep]
    A_r = ss.A[keep, :] @ T
    B_r = ss.B[np.ix_(keep, ukeep)]
    C_r = ss.C @ T
    D_r = ss.D[:, ukeep]
    notes = {"full_states": list(states), "eliminated_states": [states[i] for i in elim],
             "dropped_inputs": udrop,
             "conserved": what,
             "conserved_residual": {w: float(r) for w, r in zip(what, wa)},
             "method": "restriction to the level set of the conserved inertial angular and linear momentum "
                       "and |q|^2: the eliminated states are solved from W dx = 0 (W = their gradients); "
                       "inputs that change the momenta (external torque and force) are dropped"}
    return StateSpace(ss.name, A_r, B_r, C_r, D_r, [states[i] for i in keep], [ss.inputs[j] for j in ukeep],
                      ss.outputs, ss.x0, ss.xdot0, reduced=True, notes=notes, T=T)
