"""Independent cross-check of flexmex against ``sympy.physics.mechanics`` (Kane's method).

The independent model is built here from scratch, with nothing taken from ``derive``:

* inertial frame N; body frame B oriented in N by body-fixed 3-2-1 angles (psi, theta, phi);
  the body origin O sits at (x, y, z) in N;
* a rigid hub of mass m_h whose mass centre is at r_h (B components) with a general
  (non-principal) central inertia -- so the hub's first moment about O is non-zero;
* two gimballed momentum wheels (GMW): device j has its (fixed) mass centre D_j at r_j in B;
  a frame G0_j fixed in B (body-fixed X-Y-Z angles alpha_j) whose axes are
  (x, y, z) = (a_s0, a_g, a_t0) -- a right-handed triad because a_s0 x a_g = a_t0 (seed
  Sec. 3.1); the gimbal frame G_j = G0_j turned right-handedly about a_g = G0_j.y by delta_j
  (seed eq. 23-25); the rotor frame W_j = G_j turned about a_s = G_j.x by theta_j (the rotor
  angle RELATIVE TO THE GIMBAL, so theta_j' = omega_swr_j as in flexmex);
* gimbal frame: mass m_g, central inertia I_sg a_s a_s + I_gg a_g a_g + I_tg a_t a_t
  (eq. 53); rotor: mass m_w, central inertia I_sw a_s a_s + I_tw (1 - a_s a_s) (eq. 38);
  all of I_sg, I_gg, I_tg, I_tw non-zero;
* generalized speeds u = (omega (B components), v_O (B components), delta_dot_1,
  delta_dot_2, theta_dot_1, theta_dot_2) -- exactly flexmex's vbar = (omega, v, delta_dot,
  omega_swr), so Kane's mass matrix must EQUAL flexmex's Phi (T = 1/2 u^T M u, p0 = 0);
* loads: external force f_e at O and torque g_e on B (both B components), gimbal motor
  torque g_g a_g on G_j with the reaction -g_g a_g on B, spin motor torque g_w a_s on W_j
  with the reaction on G_j.

flexmex lumps the device masses into the hub (seed eq. 2): its m, c, I (about O) are built
here from the parts (hub + device masses at r_j, parallel-axis theorem), so the device
masses also test that convention.

Route for the accelerations.  flexmex integrates momenta: x_dot gives pbar_dot, with
pbar = Phi(delta) vbar (no CMG, p0 = 0).  Differentiating, pbar_dot = Phi vbar_dot +
Phi_dot vbar with Phi_dot = sum_j (dPhi/ddelta_j) delta_dot_j (chain rule; dPhi/ddelta
by sympy differentiation of flexmex's own symbolic Phi -- no finite differences), so

    vbar_dot(flexmex) = Phi^-1 (pbar_dot - Phi_dot vbar)

which must equal Kane's u_dot = M^-1 F for the same state and loads.  The comparison is
made at random parameter sets x random states x random loads (12 samples), relative
tolerance 1e-9.  Besides the mass matrix and the accelerations the test compares the
kinetic energy and the momenta themselves with their physical definitions: h = angular
momentum of all bodies about O, p = linear momentum (body components), h_ga =
a_g . (angular momentum of gimbal + rotor about D_j) (seed eq. 46), h_swa = a_s . (rotor
angular momentum about D_j) (eq. 34).
"""
from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp
import sympy.physics.mechanics as me

from flexmex.derive.model import derive
from flexmex.derive.spec import spacecraft_from_dict

N_DEV = 2
RTOL = 1e-9


# --------------------------------------------------------------------------- the independent model

@functools.lru_cache(maxsize=None)
def mechanics_model():
    """Kane's equations of the hub + 2-GMW system, lambdified.

    Returns a dict of numeric functions of (q, u, par, loads) and the symbol orderings.
    """
    N = me.ReferenceFrame("N")
    q = me.dynamicsymbols("psi theta phi x y z d1 d2 th1 th2")
    qd = [s.diff(me.dynamicsymbols._t) for s in q]
    u = me.dynamicsymbols("u1:11")
    psi, theta, phi, X, Y, Z, d1, d2, th1, th2 = q
    delta, rot = (d1, d2), (th1, th2)

    # parameters
    m_h = sp.Symbol("m_h")
    r_h = sp.symbols("rh1:4")
    Ih = sp.symbols("Ih11 Ih12 Ih13 Ih22 Ih23 Ih33")
    dev = []
    for j in range(N_DEV):
        dev.append(dict(
            m_g=sp.Symbol(f"mg{j}"), m_w=sp.Symbol(f"mw{j}"), r=sp.symbols(f"r{j}_1:4"),
            alpha=sp.symbols(f"al{j}_1:4"),
            I_sw=sp.Symbol(f"Isw{j}"), I_tw=sp.Symbol(f"Itw{j}"), I_sg=sp.Symbol(f"Isg{j}"),
            I_gg=sp.Symbol(f"Igg{j}"), I_tg=sp.Symbol(f"Itg{j}")))
    par = [m_h, *r_h, *Ih]
    for d in dev:
        par += [d["m_g"], d["m_w"], *d["r"], *d["alpha"], d["I_sw"], d["I_tw"], d["I_sg"], d["I_gg"], d["I_tg"]]
    g_e = sp.symbols("ge1:4")
    f_e = sp.symbols("fe1:4")
    g_g = sp.symbols("gg1:3")
    g_w = sp.symbols("gw1:3")
    loads_sym = [*g_e, *f_e, *g_g, *g_w]

    # body frame and origin
    B = N.orientnew("B", "Body", (psi, theta, phi), "ZYX")
    Bk = N.orientnew("Bk", "Body", (psi, theta, phi), "ZYX")      # same orientation, q-derived rates
    B.set_ang_vel(N, u[0] * B.x + u[1] * B.y + u[2] * B.z)
    N0 = me.Point("N0")
    N0.set_vel(N, 0)
    O = N0.locatenew("O", X * N.x + Y * N.y + Z * N.z)
    O.set_vel(N, u[3] * B.x + u[4] * B.y + u[5] * B.z)
    w_k = Bk.ang_vel_in(N)
    v_k = qd[3] * N.x + qd[4] * N.y + qd[5] * N.z
    kd = [w_k.dot(Bk.x) - u[0], w_k.dot(Bk.y) - u[1], w_k.dot(Bk.z) - u[2],
          v_k.dot(Bk.x) - u[3], v_k.dot(Bk.y) - u[4], v_k.dot(Bk.z) - u[5],
          qd[6] - u[6], qd[7] - u[7], qd[8] - u[8], qd[9] - u[9]]

    # hub
    Ph = O.locatenew("Ph", r_h[0] * B.x + r_h[1] * B.y + r_h[2] * B.z)
    Ph.v2pt_theory(O, N, B)
    I11, I12, I13, I22, I23, I33 = Ih
    I_hub = me.inertia(B, I11, I22, I33, I12, I23, I13)
    bodies = [me.RigidBody("hub", Ph, B, m_h, (I_hub, Ph))]
    loads = [(O, f_e[0] * B.x + f_e[1] * B.y + f_e[2] * B.z)]
    T_B = g_e[0] * B.x + g_e[1] * B.y + g_e[2] * B.z
    gimbal_frames, rotor_frames, centres = [], [], []
    for j, d in enumerate(dev):
        G0 = B.orientnew(f"G0{j}", "Body", d["alpha"], "XYZ")      # (x, y, z) = (a_s0, a_g, a_t0)
        G = G0.orientnew(f"G{j}", "Axis", (delta[j], G0.y))          # right-handed about a_g
        G.set_ang_vel(G0, u[6 + j] * G0.y)
        W = G.orientnew(f"W{j}", "Axis", (rot[j], G.x))              # rotor about a_s
        W.set_ang_vel(G, u[8 + j] * G.x)
        D = O.locatenew(f"D{j}", d["r"][0] * B.x + d["r"][1] * B.y + d["r"][2] * B.z)
        D.v2pt_theory(O, N, B)
        I_frame = d["I_sg"] * me.outer(G.x, G.x) + d["I_gg"] * me.outer(G.y, G.y) + d["I_tg"] * me.outer(G.z, G.z)
        I_rotor = d["I_sw"] * me.outer(W.x, W.x) + d["I_tw"] * (me.outer(W.y, W.y) + me.outer(W.z, W.z))
        bodies.append(me.RigidBody(f"gimbal{j}", D, G, d["m_g"], (I_frame, D)))
        bodies.append(me.RigidBody(f"rotor{j}", D, W, d["m_w"], (I_rotor, D)))
        T_B = T_B - g_g[j] * G0.y
        loads.append((G, g_g[j] * G0.y - g_w[j] * G.x))
        loads.append((W, g_w[j] * G.x))
        gimbal_frames.append((G0, G))
        rotor_frames.append(W)
        centres.append(D)
    loads.append((B, T_B))

    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    M = kane.mass_matrix
    F = kane.forcing

    # physical momenta (B components) and the kinetic energy
    h_O = sum((b.angular_momentum(O, N) for b in bodies), me.Vector(0))
    p_lin = sum((b.linear_momentum(N) for b in bodies), me.Vector(0))
    mom = [h_O.dot(B.x), h_O.dot(B.y), h_O.dot(B.z), p_lin.dot(B.x), p_lin.dot(B.y), p_lin.dot(B.z)]
    for j in range(N_DEV):
        G0, G = gimbal_frames[j]
        D = centres[j]
        h_dev = bodies[1 + 2 * j].angular_momentum(D, N) + bodies[2 + 2 * j].angular_momentum(D, N)
        mom.append(h_dev.dot(G0.y))                                   # h_ga, seed eq. 46
    for j in range(N_DEV):
        mom.append(bodies[2 + 2 * j].angular_momentum(centres[j], N).dot(gimbal_frames[j][1].x))  # h_swa, eq. 34
    KE = sum(b.kinetic_energy(N) for b in bodies)
    # the device axes in B components, for building the flexmex spacecraft
    axes = []
    for j in range(N_DEV):
        G0 = gimbal_frames[j][0]
        axes.append(sp.Matrix([[G0.x.dot(B.x), G0.x.dot(B.y), G0.x.dot(B.z)],
                               [G0.y.dot(B.x), G0.y.dot(B.y), G0.y.dot(B.z)]]))

    qs, us = sp.symbols("qq0:10"), sp.symbols("uu0:10")
    sub = dict(zip(q, qs)) | dict(zip(u, us))

    def lam(expr, with_loads=False):
        expr = me.msubs(expr, sub)
        args = [qs, us, par] + ([loads_sym] if with_loads else [])
        return sp.lambdify(args, expr, modules="numpy", cse=True)

    return dict(
        M=lam(M), F=lam(F, True), KE=lam(KE), mom=lam(sp.Matrix(mom)),
        axes=sp.lambdify([par], sp.Matrix.vstack(*axes), modules="numpy"),
        par=par, dev=dev,
    )


# --------------------------------------------------------------------------- random parameter sets

def random_parts(rng):
    """Physical parts: hub (central inertia from a random second moment, so the triangle
    inequality holds), two devices with masses, positions and gimbal-frame orientations."""
    L = rng.normal(size=(3, 3))
    S = L @ L.T + 0.3 * np.eye(3)
    I_c = 40.0 * (np.trace(S) * np.eye(3) - S)                     # general, non-principal
    parts = dict(m_h=rng.uniform(50, 150), r_h=rng.uniform(-0.3, 0.3, 3), I_h=I_c, dev=[])
    for _ in range(N_DEV):
        parts["dev"].append(dict(
            m_g=rng.uniform(1, 3), m_w=rng.uniform(2, 5), r=rng.uniform(-0.8, 0.8, 3),
            alpha=rng.uniform(-np.pi, np.pi, 3),
            I_sw=rng.uniform(0.04, 0.1), I_tw=rng.uniform(0.02, 0.06), I_sg=rng.uniform(0.005, 0.02),
            I_gg=rng.uniform(0.005, 0.02), I_tg=rng.uniform(0.005, 0.02),
            omega_swr=rng.uniform(50, 150), delta0=rng.uniform(-1, 1)))
    return parts


def mech_par_vector(parts):
    I = parts["I_h"]
    vals = [parts["m_h"], *parts["r_h"], I[0, 0], I[0, 1], I[0, 2], I[1, 1], I[1, 2], I[2, 2]]
    for d in parts["dev"]:
        vals += [d["m_g"], d["m_w"], *d["r"], *d["alpha"], d["I_sw"], d["I_tw"], d["I_sg"], d["I_gg"], d["I_tg"]]
    return np.array(vals, float)


def lumped_hub(parts):
    """Seed eq. 2: hub + translational contribution of the device masses, about O."""
    def pa(m, r):
        return m * (r @ r * np.eye(3) - np.outer(r, r))
    m = parts["m_h"]
    c = parts["m_h"] * parts["r_h"]
    I = parts["I_h"] + pa(parts["m_h"], parts["r_h"])
    for d in parts["dev"]:
        md = d["m_g"] + d["m_w"]
        m += md
        c = c + md * d["r"]
        I = I + pa(md, d["r"])
    return m, c, I


def flexmex_dict(parts, axes):
    m, c, I = lumped_hub(parts)
    devices = []
    for j, d in enumerate(parts["dev"]):
        a_s0, a_g = axes[2 * j], axes[2 * j + 1]
        devices.append(dict(
            name=f"gmw{j + 1}", kind="gmw", spin_axis=[float(x) for x in a_s0],
            gimbal_axis=[float(x) for x in a_g], I_sw=d["I_sw"], I_tw=d["I_tw"], I_sg=d["I_sg"],
            I_gg=d["I_gg"], I_tg=d["I_tg"], omega_swr=d["omega_swr"], delta0_deg=float(np.degrees(d["delta0"]))))
    return dict(name="xcheck", hub=dict(mass=m, inertia=I.tolist(), first_moment=c.tolist()), devices=devices)


def flexmex_param_vector(nm, parts, axes):
    """flexmex's run-time parameter vector for a parameter set (by name)."""
    m, c, I = lumped_hub(parts)
    p = nm.default_params().copy()
    vals = {"m": m}
    for i, a in enumerate("xyz"):
        vals[f"c_{a}"] = c[i]
    for (i, k) in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)):
        vals[f"I_{'xyz'[i]}{'xyz'[k]}"] = I[i, k]
    for j, d in enumerate(parts["dev"], start=1):
        for i, a in enumerate("xyz"):
            vals[f"a_s0_{j}_{a}"] = axes[2 * j - 2][i]
            vals[f"a_g_{j}_{a}"] = axes[2 * j - 1][i]
        for k in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg"):
            vals[f"{k}_{j}"] = d[k]
    names = [v.name for v in nm.model.params]
    assert set(vals) == set(names), set(names) ^ set(vals)
    for k, v in vals.items():
        p[names.index(k)] = v
    return p


@functools.lru_cache(maxsize=None)
def setup():
    mech = mechanics_model()
    rng = np.random.default_rng(20240611)
    sets = [random_parts(rng) for _ in range(4)]
    axes = [np.asarray(mech["axes"](mech_par_vector(s)), float) for s in sets]
    sc = spacecraft_from_dict(flexmex_dict(sets[0], axes[0]), "xcheck.toml")
    model = derive(sc)
    nm = model.numeric()
    # dPhi/ddelta_j, by differentiating flexmex's own symbolic Phi (chain rule for Phi_dot)
    deltas = [d.delta for d in model.devices]
    dPhi = sp.lambdify(nm._args, [model.Phi.diff(s) for s in deltas], modules="numpy", cse=True)
    samples = []
    for k in range(12):
        s = k % len(sets)
        samples.append(dict(
            set=s, angles=np.array([rng.uniform(-3, 3), rng.uniform(-1.2, 1.2), rng.uniform(-3, 3)]),
            pos=rng.normal(size=3) * 10, delta=rng.uniform(-np.pi, np.pi, N_DEV),
            theta=rng.uniform(-np.pi, np.pi, N_DEV),
            omega=rng.normal(size=3) * 0.3, v=rng.normal(size=3), delta_dot=rng.normal(size=N_DEV),
            omega_swr=rng.uniform(-150, 150, N_DEV), loads=rng.normal(size=10),
            quat=rng.normal(size=4)))
    return mech, sets, axes, model, nm, dPhi, samples


def sample_vectors(mech, sets, axes, nm, smp):
    parts = sets[smp["set"]]
    pm = mech_par_vector(parts)
    pf = flexmex_param_vector(nm, parts, axes[smp["set"]])
    qv = np.concatenate([smp["angles"], smp["pos"], smp["delta"], smp["theta"]])
    uv = np.concatenate([smp["omega"], smp["v"], smp["delta_dot"], smp["omega_swr"]])
    # the attitude (random quaternion) does not enter the dynamics
    x = nm.state_from(p=pf, q=smp["quat"], omega=smp["omega"], v=smp["v"], delta=smp["delta"],
                      delta_dot=smp["delta_dot"], omega_swr=smp["omega_swr"])
    return pm, pf, qv, uv, x


def mismatch(actual, expected, floor=1e-12):
    """Largest ELEMENTWISE error |a - b| / (|b| + floor * max|b|): a per-entry relative error
    (small device entries are held to the same 1e-9 as the large hub entries); the floor only
    serves the structural zeros."""
    a, b = np.asarray(actual, float), np.asarray(expected, float)
    scale = np.abs(b) + floor * max(float(np.max(np.abs(b))), 1e-300)
    return float(np.max(np.abs(a - b) / scale))


# --------------------------------------------------------------------------- tests

def test_spec_roundtrip_parameters():
    """The spacecraft built from the parts yields exactly the run-time parameter vector used below."""
    mech, sets, axes, model, nm, dPhi, samples = setup()
    np.testing.assert_allclose(nm.default_params(), flexmex_param_vector(nm, sets[0], axes[0]), rtol=1e-14, atol=1e-14)
    assert [v.name for v in model.velocities] == ["omega_x", "omega_y", "omega_z", "v_x", "v_y", "v_z",
                                                  "delta_dot_1", "delta_dot_2", "omega_swr_1", "omega_swr_2"]
    # the independent gimbal frames are right-handed rotations of (a_s0, a_g, a_t0): a_t0 = a_s0 x a_g
    for ax in axes:
        for j in range(N_DEV):
            a_s0, a_g = ax[2 * j], ax[2 * j + 1]
            assert abs(a_s0 @ a_g) < 1e-14 and abs(np.linalg.norm(a_s0) - 1) < 1e-14


def test_mass_matrix_equals_phi():
    mech, sets, axes, model, nm, dPhi, samples = setup()
    for smp in samples:
        pm, pf, qv, uv, x = sample_vectors(mech, sets, axes, nm, smp)
        M = np.asarray(mech["M"](qv, uv, pm), float)
        Phi = nm.phi(x, pf)
        assert mismatch(Phi, M) < RTOL, (smp["set"], mismatch(Phi, M))
        np.testing.assert_allclose(nm.p0(x, pf), 0.0, atol=1e-12)     # no CMG: no constant momenta


def test_kinetic_energy_and_momenta():
    mech, sets, axes, model, nm, dPhi, samples = setup()
    for smp in samples:
        pm, pf, qv, uv, x = sample_vectors(mech, sets, axes, nm, smp)
        T_mech = float(mech["KE"](qv, uv, pm))
        T_flex = nm.kinetic_from_velocities(x, uv, pf)
        assert abs(T_flex - T_mech) < RTOL * abs(T_mech)
        T_state, _ = nm.energy(x, pf)
        assert abs(T_state - T_mech) < RTOL * abs(T_mech)
        # momenta: physical definitions (mechanics) vs the state built by flexmex
        mom = np.asarray(mech["mom"](qv, uv, pm), float).ravel()
        pbar = np.array([x[nm.index(s.name)] for s in model.pbar])
        assert mismatch(pbar, mom) < RTOL, (mismatch(pbar, mom), pbar, mom)
        # ... and the velocities recovered from those momenta are the mechanics speeds
        assert mismatch(nm.velocities(x, pf), uv) < RTOL


def flexmex_vbar_dot(model, nm, dPhi, x, loads, pf):
    """vbar_dot = Phi^-1 (pbar_dot - Phi_dot vbar), Phi_dot = sum_j dPhi/ddelta_j delta_dot_j."""
    xdot = nm.rhs(x, loads, pf)
    pbar_dot = xdot[[nm.index(s.name) for s in model.pbar]]
    vbar = nm.velocities(x, pf)
    dP = dPhi(*x, *loads, *pf, *vbar)
    Phi_dot = sum(np.asarray(dP[j], float) * vbar[6 + j] for j in range(N_DEV))
    return np.linalg.solve(nm.phi(x, pf), pbar_dot - Phi_dot @ vbar), xdot


def kane_udot(mech, qv, uv, pm, loads):
    M = np.asarray(mech["M"](qv, uv, pm), float)
    F = np.asarray(mech["F"](qv, uv, pm, loads), float).ravel()
    return np.linalg.solve(M, F)


def test_accelerations_match_kane():
    mech, sets, axes, model, nm, dPhi, samples = setup()
    # flexmex inputs in manifest order g_e(3) f_e(3) g_g_j g_w_j -- the order of `loads` here
    assert [v.name for v in model.inputs] == ["g_e_x", "g_e_y", "g_e_z", "f_e_x", "f_e_y", "f_e_z",
                                              "g_g_1", "g_g_2", "g_w_1", "g_w_2"]
    for smp in samples:
        pm, pf, qv, uv, x = sample_vectors(mech, sets, axes, nm, smp)
        udot = kane_udot(mech, qv, uv, pm, smp["loads"])
        vbar_dot, xdot = flexmex_vbar_dot(model, nm, dPhi, x, smp["loads"], pf)
        assert mismatch(vbar_dot, udot) < RTOL, (mismatch(vbar_dot, udot), vbar_dot, udot)
        # the gimbal-angle kinematics: delta state rate = the gimbal speed
        for j in range(N_DEV):
            assert xdot[nm.index(f"delta_{j + 1}")] == pytest.approx(uv[6 + j], rel=1e-12)
    # the loads matter: with zero loads the accelerations differ (g, f, motor torques all enter)
    smp = samples[1]
    pm, pf, qv, uv, x = sample_vectors(mech, sets, axes, nm, smp)
    for k in range(10):
        loads = smp["loads"].copy()
        loads[k] = 0.0
        assert mismatch(kane_udot(mech, qv, uv, pm, loads), kane_udot(mech, qv, uv, pm, smp["loads"])) > 1e-6
        assert mismatch(flexmex_vbar_dot(model, nm, dPhi, x, loads, pf)[0],
                        kane_udot(mech, qv, uv, pm, loads)) < RTOL


def test_crosscheck_is_sensitive():
    """The comparison is not vacuous: a 0.1 % error in one gimbal-frame inertia, a reversed
    gimbal rotation sense (delta -> -delta) or a sign-flipped gimbal torque in flexmex are all
    detected far above the tolerance."""
    mech, sets, axes, model, nm, dPhi, samples = setup()
    smp = samples[0]
    pm, pf, qv, uv, x = sample_vectors(mech, sets, axes, nm, smp)
    M = np.asarray(mech["M"](qv, uv, pm), float)
    pf2 = pf.copy()
    pf2[nm.index("I_tg_1")] *= 1.001
    assert mismatch(nm.phi(x, pf2), M) > 100 * RTOL        # I_tg enters only the omega block
    x2 = x.copy()
    x2[nm.index("delta_1")] *= -1
    assert mismatch(nm.phi(x2, pf), M) > 1e3 * RTOL
    loads = smp["loads"].copy()
    udot = kane_udot(mech, qv, uv, pm, loads)
    loads[6] = -loads[6]
    assert mismatch(flexmex_vbar_dot(model, nm, dPhi, x, loads, pf)[0], udot) > 1e3 * RTOL
