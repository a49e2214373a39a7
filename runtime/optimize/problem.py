"""Problem set-up for ``flexmex optimize``: the maneuver, the reduced model and its scaling.

The reduced model (exact elimination of the gimbal dynamics)
-----------------------------------------------------------
For a gimballed device (CMG, GMW) the full model's input is the gimbal motor torque g_g,
which drives the gimbal momentum h_ga (seed eq. 209: pbar = Phi vbar + p0).  The gimbal
inertia is small against the gyroscopic coupling of the spinning rotor, so g_g -> delta is
stiff (the nutation of gimbal and hub, eigenvalues to several rad/s on smallsat_cmg): a
transcription with g_g as its control must resolve that nutation.  Instead, the gimbal
motion is the control: the gimbal rate w = delta_dot is a state and the gimbal
acceleration a = delta_ddot the control (what the seed's gimbal servo, eq. 244, makes the
gimbal do when it tracks its commanded rate).  Given (delta, nu, the other momenta) and w,
the gimbal momenta follow EXACTLY from pbar = Phi vbar + p0 (seed eq. 209), solved
numerically on Phi's blocks (F: every velocity but delta_dot, G: delta_dot):

    v_F   = Phi_FF^-1 (pbar_F - p0_F - Phi_FG w)
    h_ga  = Phi_GF v_F + Phi_GG w + p0_G

computed without forming or inverting Phi: vbar_G (the generated ``velocities``, which solves
Phi by its blocks) is affine in h_ga, vbar_G = A h_ga + b with A = (Phi^-1)_GG its exact AD
Jacobian (n_g x n_g), so h_ga = A^-1 (w - b), a solve of n_g equations,

and every other state moves by the generated rhs at that full state (the gimbal torque only
adds to d h_ga/dt: the manifest's ``adds_to_state``).  The torque the motor must give is
then read off the full model:  g_g = d/dt h_ga(z, w) - rhs_{h_ga}(x, g_g = 0), exact by AD.
No equation is approximated: replaying g_g(t) in the full model reproduces the reduced
trajectory (runtime/optimize/replay.py measures how closely).

Conserved quantities by construction: the linear momentum p is 0 at the start and the
maneuver applies no external force, so p == 0 (eq. 209's p-rows stay 0); p is not a state of
the reduced model (no v = 0 constraint, which is redundant and made IPOPT infeasible).  The
quaternion's norm is conserved by the kinematics (seed eqs. 61-62): the final attitude is
constrained by the vector part of the error quaternion only (3 equations, not 4).

Momentum wheels (MW): the wheel torques g_w are the controls (not stiff); no elimination.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import UsageError
from ..model import LoadedModel

D2R = math.pi / 180.0


def quat_mul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return np.array([a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
                     a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
                     a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
                     a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0])


def quat_conj(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


def axis_angle_quat(axis, deg):
    ax = np.asarray(axis, float)
    ax = ax / np.linalg.norm(ax)
    h = 0.5 * deg * D2R
    return np.concatenate([[math.cos(h)], math.sin(h) * ax])


def parse_slew(text: str) -> tuple[np.ndarray, float]:
    """``AXIS:DEG``: AXIS one of x, y, z, -x, ... or three numbers 'ax,ay,az'; DEG in degrees."""
    s = str(text)
    axis_s, sep, deg_s = s.rpartition(":")
    if not sep:
        raise UsageError(f"--slew {s!r}: expected AXIS:DEG (e.g. z:30 or 1,1,0:20)")
    names = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
    a = axis_s.strip().lower()
    sign = -1.0 if a.startswith("-") else 1.0
    if a.lstrip("+-") in names:
        axis = sign * np.array(names[a.lstrip("+-")], float)
    else:
        try:
            axis = np.array([float(c) for c in a.split(",")])
        except ValueError:
            raise UsageError(f"--slew {s!r}: axis {axis_s!r} is not x, y, z or three numbers 'ax,ay,az'") from None
        if axis.size != 3 or not np.all(np.isfinite(axis)) or not np.linalg.norm(axis) > 0:
            raise UsageError(f"--slew {s!r}: the axis must be three finite numbers, not all zero")
    try:
        deg = float(deg_s)
    except ValueError:
        raise UsageError(f"--slew {s!r}: angle {deg_s!r} is not a number (degrees)") from None
    if not (math.isfinite(deg) and 0.0 < abs(deg) <= 180.0):
        raise UsageError(f"--slew {s!r}: the angle must be non-zero and at most 180 deg in magnitude")
    return axis / np.linalg.norm(axis), deg


def parse_quat(text: str) -> np.ndarray:
    try:
        q = np.array([float(c) for c in str(text).split(",")])
    except ValueError:
        raise UsageError(f"--to {text!r}: expected four numbers q0,q1,q2,q3 (scalar first)") from None
    if q.size != 4 or not np.all(np.isfinite(q)) or not np.linalg.norm(q) > 0:
        raise UsageError(f"--to {text!r}: expected four finite numbers q0,q1,q2,q3 (scalar first), not all zero")
    return q / np.linalg.norm(q)


@dataclass
class Limits:
    """Bounds (None: unbounded).  Rates in rad/s, torques in N m, sigma the eq. 280 measure."""
    gimbal_rate: float | None = None       # |delta_dot| <= , rad/s
    gimbal_torque: float | None = None     # |g_g| <=, N m
    wheel_speed: float | None = None       # |omega_swr| <= , rad/s (free-spin wheels)
    wheel_torque: float | None = None      # |g_w| <= , N m
    sigma_min: float | None = None         # sigma33 (eq. 280) >= (CMG clusters)


@dataclass
class Reduced:
    """The reduced model's index sets and CasADi functions (see the module docstring)."""
    model: LoadedModel
    z_idx: list            # full-state indices kept in z (no p, no h_ga)
    g_dev: list            # gimballed devices (DeviceInfo)
    w_idx_full: list       # full-state index of h_ga_j
    delta_idx: list        # full-state index of delta_j
    F: list                # velocity indices solved for
    G: list                # velocity indices of delta_dot_j
    ctrl_inputs: list      # full input indices that are NLP controls directly (g_w for free-spin)
    gg_inputs: list        # full input indices of g_g_j
    nz: int = 0
    nw: int = 0
    nc: int = 0
    fn: dict = field(default_factory=dict)

    @property
    def ns(self) -> int:          # NLP state: z, w
        return self.nz + self.nw

    @property
    def ncontrols(self) -> int:   # NLP control: a (gimbal accelerations), g_w
        return self.nw + self.nc


def build_reduced(model: LoadedModel) -> Reduced:
    """The reduced model of the module docstring, as CasADi functions of (s = [z; w], c = [a; g_w], p):

    * ``full(s) -> x``: the full state (p = 0, h_ga from eq. 209);
    * ``f(s, c) -> sdot``; ``gg(s, c) -> g_g`` (the motor torques the full model needs);
    * ``u_full(s, c) -> u``: the full model's inputs (g_g, g_w; external torque/force 0);

    at the model's current parameters ``model.params`` (numbers of this run, substituted).
    """
    import casadi as ca

    fns = model.casadi_functions(jacobians=False)
    for k in ("rhs", "phi", "p0"):
        if k not in fns:
            raise UsageError(f"{model.dir}: no CasADi function {k!r} in {model.name}.casadi (run 'flexmex generate')")
    st = model.states
    g_dev = list(model.gimballed)
    h_ga = [st.index(f"h_ga_{d.index}") for d in g_dev]
    p_idx = [st.index(f"p_{a}") for a in "xyz"]
    z_idx = [i for i in range(model.nx) if i not in h_ga and i not in p_idx]
    delta_idx = [st.index(f"delta_{d.index}") for d in g_dev]
    vn = model.velocity_names
    G = [vn.index(f"delta_dot_{d.index}") for d in g_dev]
    F = [k for k in range(model.nv) if k not in G]
    ins = model.inputs
    ctrl_inputs = [ins.index(f"g_w_{d.index}") for d in model.free_spin]
    gg_inputs = [ins.index(f"g_g_{d.index}") for d in g_dev]
    red = Reduced(model, z_idx, g_dev, h_ga, delta_idx, F, G, ctrl_inputs, gg_inputs,
                  nz=len(z_idx), nw=len(g_dev), nc=len(ctrl_inputs))

    s = ca.SX.sym("s", red.ns)
    c = ca.SX.sym("c", red.ncontrols)
    p = ca.SX.sym("p", model.np)
    def part(v, a, b):               # v[a:b], empty when a == b (CasADi indexing of empty ranges is not)
        return v[a:b] if b > a else ca.SX(0, 1)
    z, w = part(s, 0, red.nz), part(s, red.nz, red.ns)
    a, gw = part(c, 0, red.nw), part(c, red.nw, red.ncontrols)
    H = ca.SX.sym("H", red.nw)          # the gimbal momenta, eliminated below
    x = ca.SX.zeros(model.nx)
    for k, i in enumerate(z_idx):
        x[i] = z[k]
    for k, i in enumerate(h_ga):
        x[i] = H[k]
    if red.nw:
        # vbar_G is affine in the gimbal momenta H (vbar = Phi^-1 (pbar - p0), Phi independent of the
        # momenta): vbar_G = A H + b with A = (Phi^-1)_GG (n_g x n_g, the AD Jacobian of the generated
        # velocities function, which solves Phi by its blocks) and b = vbar_G(H = 0); delta_dot = w
        # gives H = A^-1 (w - b) -- an n_g x n_g solve, Phi itself is never inverted
        vG = fns["velocities"](x, p)[G]
        A = ca.jacobian(vG, H)
        b = ca.substitute(vG, H, ca.SX.zeros(red.nw))
        Hs = ca.solve(A, w - b)
        x = ca.substitute(x, H, Hs)
    u0 = ca.SX.zeros(model.nu)
    for k, i in enumerate(ctrl_inputs):
        u0[i] = gw[k]
    xdot = fns["rhs"](x, u0, p)
    zdot = xdot[z_idx]
    sdot = ca.vertcat(zdot, a)
    if red.nw:
        hga_of_s = ca.vertcat(*[x[i] for i in h_ga])
        dh = ca.jtimes(hga_of_s, s, sdot)             # d/dt h_ga along the motion (forward AD)
        gg = dh - xdot[h_ga]
    else:
        gg = ca.SX.zeros(0)
    u = ca.SX(u0)
    for k, i in enumerate(gg_inputs):
        u[i] = gg[k]
    # the parameters are numbers of this run (model.params): substituted, so that no derivative
    # with respect to them is ever formed
    _, V = fns["energy"](x, p)
    vbar = fns["velocities"](x, p)
    mu_idx = [k for k, n in enumerate(model.velocity_names) if n.startswith("mu_")]
    if mu_idx:      # residual vibration energy: strain + modal kinetic (runtime/optimize/objectives.py)
        Phi = fns["phi"](x, p)
        mu = vbar[mu_idx]
        E_res = V + 0.5 * ca.mtimes([mu.T, Phi[mu_idx, mu_idx], mu])
    else:
        E_res = ca.SX(0)
    pv = ca.DM(np.asarray(model.params, float))
    x, sdot, gg, u, V, vbar, E_res = (ca.substitute(e, p, pv) for e in (x, sdot, gg, u, V, vbar, E_res))
    red.fn = {"full": ca.Function("full", [s], [x]),
              "f": ca.Function("f", [s, c], [sdot]),
              "gg": ca.Function("gg", [s, c], [gg]),
              "u_full": ca.Function("u_full", [s, c], [u]),
              "V": ca.Function("V", [s], [V]),
              "vbar": ca.Function("vbar", [s], [vbar]),
              "E_res": ca.Function("E_res", [s], [E_res])}
    return red


def reduce_state(red: Reduced, x: np.ndarray, delta_dot: np.ndarray) -> np.ndarray:
    """The NLP state s = [z; w] of a full state x (w: its gimbal rates)."""
    return np.concatenate([np.asarray(x, float)[red.z_idx], np.asarray(delta_dot, float)])


@dataclass
class Maneuver:
    q0: np.ndarray
    qf: np.ndarray
    T: float
    free_time: bool
    x0: np.ndarray
    s0: np.ndarray
    label: str


def scales(red: Reduced, man: Maneuver, limits: Limits) -> tuple[np.ndarray, np.ndarray]:
    """Nominal magnitudes of the NLP states and controls, from the manifest's units and the
    spacecraft's sizes: momenta by the system's momentum scale (max of the cluster's |h| and
    J * slew rate), modal coordinates by the appendage length * 1e-3, modal momenta by the
    modal mass * that / T, quaternions and angles 1, gimbal rates by the rate limit or
    slew/T-sized, accelerations by rate / T, wheel torques by momentum / T."""
    m = red.model
    p = m.params
    x0 = man.x0
    J = float(np.max(np.linalg.eigvalsh(m.hub_inertia())))
    ang = 2.0 * math.acos(min(1.0, abs(float(np.dot(man.q0, man.qf)))))
    T = man.T
    h_scale = max(float(np.linalg.norm(x0[:3])), J * max(ang, 1e-3) / T, 1e-6)
    units = {e["name"]: e.get("unit", "") for e in m.manifest["states"]}
    ls = [p[m.param_index(f"l_{k}")] for k in range(1, m.n_appendages + 1)] or [1.0]
    lm = max(ls)
    rhos = [p[m.param_index(f"rho_{k}")] for k in range(1, m.n_appendages + 1)] or [1.0]
    nu_s = 1e-3 * lm
    sc = []
    for i in red.z_idx:
        n = m.states[i]
        u = units.get(n, "")
        if n.startswith("q_") or n.startswith("delta_"):
            sc.append(1.0)
        elif n.startswith("nu_"):
            sc.append(nu_s)
        elif n.startswith("h_nu_"):        # modal momentum: rigid coupling rho l^2 omega + vibration
            sc.append(max(rhos) * lm * lm * max(ang, 1e-3) / T + max(rhos) * lm * nu_s / T * 10.0)
        elif u == "N m s":
            sc.append(h_scale)
        else:
            sc.append(1.0)
    w_s = limits.gimbal_rate if limits.gimbal_rate else max(ang, 1e-2) / T * 5.0
    sc += [w_s] * red.nw
    cs = [w_s / T * 5.0] * red.nw + [h_scale / T] * red.nc
    return np.array(sc, float), np.array(cs, float)
