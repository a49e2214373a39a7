"""Physics of the derived equations: momentum map, energies, conservation laws, vibration.

Seed: K. A. Ford (AFIT 1997), Ch. 3-4.  flexmex writes everything in body-frame components:
h = system angular momentum about the body origin O, p = linear momentum, omega and v
(velocity of O) body components; q is the attitude quaternion, scalar first, with
q_dot = 1/2 G(q) omega (eqs. 61-62) -- the Hamilton product q_dot = 1/2 q (x) (0, omega),
for which R(q) (below) maps body components to inertial ones (verified by
test_quaternion_convention).

Conservation checks integrate the model with scipy's DOP853 (rtol 1e-11) and compare, at
~80 instants of each run, against TOL = 1e-9 (100 x the integrator's rtol) times a physical
scale.  The inertial angular momentum is taken about the inertial origin,
H = R h + r_O x R p, with r_O integrated alongside (r_O_dot = R v); the supplied work is
integrated alongside as well (W_dot = NumericModel.power).  test_mutations_are_caught
shows each check failing by orders of magnitude when one sign in the right-hand side is
flipped.
"""
from __future__ import annotations

import functools
import zlib
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flexmex.derive.model import derive
from flexmex.derive.modes import clamped_free_eigenvalues, modal_frequency, modal_integrals, phi, phi_dd
from flexmex.derive.spec import load_spacecraft, spacecraft_from_dict

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
NAMES = ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble")
MIXED = ("mixed_a", "mixed_b")
RTOL_INT = 1e-11
TOL = 1e-9


# ----------------------------------------------------------------------------- models

def random_spacecraft_dict(seed: int, kinds, modes) -> dict:
    """A random, physically consistent spacecraft: general hub (non-principal, c != 0),
    devices of the given kinds with random axes, appendages with the given mode counts."""
    rng = np.random.default_rng(seed)
    L = rng.normal(size=(3, 3))
    S = L @ L.T + 0.2 * np.eye(3)
    m = rng.uniform(50, 200)
    r_cm = rng.uniform(-0.2, 0.2, 3)
    I = 20 * (np.trace(S) * np.eye(3) - S) + m * (r_cm @ r_cm * np.eye(3) - np.outer(r_cm, r_cm))
    devices = []
    for j, kind in enumerate(kinds):
        a_s = rng.normal(size=3)
        a_s /= np.linalg.norm(a_s)
        a_g = np.cross(a_s, rng.normal(size=3))
        a_g /= np.linalg.norm(a_g)
        devices.append(dict(
            name=f"{kind}{j + 1}", kind=kind, spin_axis=a_s.tolist(), gimbal_axis=a_g.tolist(),
            I_sw=rng.uniform(0.03, 0.1), I_tw=rng.uniform(0.01, 0.05), I_sg=rng.uniform(0.0, 0.02),
            I_gg=rng.uniform(0.0, 0.02), I_tg=rng.uniform(0.0, 0.02),
            omega_swr=float(rng.choice([-1, 1]) * rng.uniform(30, 150)), delta0_deg=rng.uniform(-90, 90)))
    apps = []
    for k, n_modes in enumerate(modes):
        e = rng.normal(size=3)
        e /= np.linalg.norm(e)
        n = np.cross(e, rng.normal(size=3))
        n /= np.linalg.norm(n)
        length = rng.uniform(0.5, 3.0)
        rho = rng.uniform(0.1, 1.0)
        w1 = rng.uniform(0.3, 1.0)                       # first-mode frequency, rad/s
        EI = rho * (w1 * length**2 / clamped_free_eigenvalues(1)[0] ** 2) ** 2
        apps.append(dict(name=f"app{k + 1}", attach=rng.uniform(-1, 1, 3).tolist(),
                         direction=(length * e).tolist(), normal=n.tolist(), rho=rho, length=length,
                         EI=EI, modes=n_modes))
    return dict(name=f"mixed{seed}", hub=dict(mass=m, inertia=I.tolist(), first_moment=(m * r_cm).tolist()),
                devices=devices, appendages=apps)


MIXED_SPECS = {"mixed_a": (11, ("gmw", "mw", "cmg"), (3,)),
               "mixed_b": (12, ("gmw", "mw", "gmw"), (1, 2))}          # no CMG: seed eq. 200 applies


@functools.lru_cache(maxsize=None)
def get(key):
    if key in MIXED_SPECS:
        seed, kinds, modes = MIXED_SPECS[key]
        sc = spacecraft_from_dict(random_spacecraft_dict(seed, kinds, modes), f"{key}.toml")
    else:
        sc = load_spacecraft(CONFIGS / f"{key}.toml")
    model = derive(sc)
    return model, model.numeric()


def gimballed(model):
    return [d for d in model.devices if d.gimballed]


def free_spin(model):
    return [d for d in model.devices if d.free_spin]


def n_modes(model):
    return sum(len(a.nu) for a in model.appendages)


def random_state(model, nm, rng, p=None):
    """A random physical state (momenta through Phi)."""
    sc = model.spacecraft
    lengths = np.concatenate([[a.length] * a.modes for a in sc.appendages]) if sc.appendages else np.zeros(0)
    spin = free_spin(model)
    dev = {i + 1: d for i, d in enumerate(sc.devices)}
    return nm.state_from(
        p=p, q=rng.normal(size=4), omega=rng.normal(size=3) * 0.05, v=rng.normal(size=3) * 0.2,
        delta=rng.uniform(-np.pi, np.pi, len(gimballed(model))),
        delta_dot=rng.normal(size=len(gimballed(model))) * 0.1,
        omega_swr=[dev[d.index].omega_swr * rng.uniform(0.5, 1.5) for d in spin],
        nu=rng.normal(size=n_modes(model)) * 0.03 * lengths, mu=rng.normal(size=n_modes(model)) * 0.02)


def pbar_of(model, nm, x):
    return np.array([x[nm.index(s.name)] for s in model.pbar])


# ----------------------------------------------------------------------------- kinematics

def rot(q):
    """Body -> inertial rotation of the scalar-first unit quaternion q (Hamilton convention)."""
    q0, qv = q[0], np.asarray(q[1:4], float)
    return (q0 * q0 - qv @ qv) * np.eye(3) + 2 * np.outer(qv, qv) + 2 * q0 * skew(qv)


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def test_quaternion_convention():
    """q_dot from the model's right-hand side makes R(q) a body->inertial rotation:
    R^T R_dot = omega^x (body angular velocity); the transposed convention fails this."""
    model, nm = get("pyramid4")
    iq = [nm.index(f"q_{k}") for k in range(4)]
    rng = np.random.default_rng(5)
    # scalar first: identity, and a rotation by +a about e
    np.testing.assert_allclose(rot([1.0, 0, 0, 0]), np.eye(3), atol=0)
    e, a = np.array([0.0, 0.0, 1.0]), 0.7
    np.testing.assert_allclose(rot([np.cos(a / 2), *(np.sin(a / 2) * e)]) @ [1.0, 0, 0],
                               [np.cos(a), np.sin(a), 0.0], atol=1e-15)
    for _ in range(5):
        omega = rng.normal(size=3)
        x = nm.state_from(q=rng.normal(size=4), omega=omega)
        q = x[iq]
        qdot = nm.rhs(x)[iq]
        np.testing.assert_allclose(nm.velocities(x)[:3], omega, rtol=1e-12, atol=1e-14)
        assert abs(q @ qdot) < 1e-14 * np.linalg.norm(omega)           # |q| is preserved
        eps = 1e-3                                                     # R is quadratic in q: exact
        Rdot = (rot(q + eps * qdot) - rot(q - eps * qdot)) / (2 * eps)
        R = rot(q)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(R.T @ Rdot, skew(omega), atol=1e-12 * np.linalg.norm(omega))
        assert np.max(np.abs(R @ Rdot.T - skew(omega))) > 0.1 * np.linalg.norm(omega)


# ----------------------------------------------------------------------------- momentum map and energy

@pytest.mark.parametrize("key", NAMES + MIXED)
def test_phi_symmetric_positive_definite_and_T(key):
    """Phi symmetric positive definite; T = 1/2 vbar^T Phi vbar + p0^T vbar + T0 with
    T0 = 1/2 sum_cmg I_sw omega_swr^2 (the CMG rotors spinning on a body at rest); with no CMG
    p0 = 0 and T = 1/2 vbar^T pbar (seed eq. 200); E = T + V - sum_cmg omega_swr h_swa."""
    model, nm = get(key)
    p = nm.default_params()
    rng = np.random.default_rng(zlib.crc32(key.encode()))
    cmgs = [d for d in model.devices if d.kind == "cmg"]
    T0 = sum(0.5 * p[nm.index(d.I_sw.name)] * p[nm.index(d.omega_swr.name)] ** 2 for d in cmgs)
    for _ in range(6):
        x = random_state(model, nm, rng, p)
        Phi = nm.phi(x, p)
        assert Phi.shape == (nm.nv, nm.nv)
        np.testing.assert_allclose(Phi, Phi.T, rtol=0, atol=1e-13 * np.max(np.abs(Phi)))
        lam = np.linalg.eigvalsh(Phi)
        assert lam[0] > 1e-9 * lam[-1], lam
        np.linalg.cholesky(Phi)
        p0 = nm.p0(x, p)
        vbar = nm.velocities(x, p)
        pbar = pbar_of(model, nm, x)
        np.testing.assert_allclose(Phi @ vbar + p0, pbar, rtol=1e-10, atol=1e-12 * np.max(np.abs(pbar)))
        T, V = nm.energy(x, p)
        w = rng.normal(size=nm.nv)                                    # T at an arbitrary vbar
        for vb in (vbar, w):
            T_vb = nm.kinetic_from_velocities(x, vb, p)
            T_q = 0.5 * vb @ Phi @ vb + p0 @ vb + T0
            assert abs(T_vb - T_q) < 1e-11 * max(abs(T_q), 0.5 * vb @ Phi @ vb)
        assert nm.kinetic_from_velocities(x, np.zeros(nm.nv), p) == pytest.approx(T0, rel=1e-12, abs=1e-14)
        assert T == pytest.approx(nm.kinetic_from_velocities(x, vbar, p), rel=1e-13)
        assert V >= 0
        E = nm.output("E", x, p)
        h_swa = [p[nm.index(d.I_sw.name)] * (a_s(model, x, p, d) @ vbar[:3] + p[nm.index(d.omega_swr.name)])
                 for d in cmgs]
        E_expected = T + V - sum(p[nm.index(d.omega_swr.name)] * h for d, h in zip(cmgs, h_swa))
        assert E == pytest.approx(E_expected, rel=1e-12, abs=1e-12 * T)
        if not cmgs:
            np.testing.assert_allclose(p0, 0.0, atol=0)
            assert T == pytest.approx(0.5 * vbar @ pbar, rel=1e-11)
            assert E == pytest.approx(T + V, rel=1e-13)


@pytest.mark.parametrize("key", NAMES + MIXED)
def test_cluster_momentum_decomposition(key):
    """At nu = mu = 0 the system momentum splits as h = J omega + c_sys x v + h_c (seed eqs. 15,
    211-220): the J and h_c outputs against the state's h and Phi's omega-v block."""
    model, nm = get(key)
    p = nm.default_params()
    rng = np.random.default_rng(31)
    names = nm.output_names
    k0 = 6 + len(gimballed(model)) + len(free_spin(model))
    for _ in range(3):
        x = random_state(model, nm, rng, p)
        for a in model.appendages:
            for s in a.nu:
                x[nm.index(s.name)] = 0.0
        vbar = nm.velocities(x, p)
        vbar[k0:] = 0.0
        for var, val in zip(model.pbar, nm.momenta_from_velocities(x, vbar, p)):
            x[nm.index(var.name)] = val
        y = nm.outputs(x, p)
        J = np.array([[y[names.index(f"J_{min(a, b)}{max(a, b)}")] for b in "xyz"] for a in "xyz"])
        h_c = np.array([y[names.index(f"h_c_{a}")] for a in "xyz"])
        h = x[[nm.index(f"h_{a}") for a in "xyz"]]
        Phi = nm.phi(x, p)
        np.testing.assert_allclose(Phi[:3, 3:6], -Phi[:3, 3:6].T, atol=1e-13 * np.max(np.abs(Phi)))  # c_sys^x
        np.testing.assert_allclose(J @ vbar[:3] + Phi[:3, 3:6] @ vbar[3:6] + h_c, h,
                                   rtol=0, atol=1e-12 * np.max(np.abs(h)))
        assert np.all(np.linalg.eigvalsh(0.5 * (J + J.T)) > 0)


def a_s(model, x, p, d):
    """Spin axis of device d at its current gimbal angle (seed eq. 25), body components."""
    a_s0 = np.array([p[model.index(f"a_s0_{d.index}_{c}")] for c in "xyz"])
    a_g = np.array([p[model.index(f"a_g_{d.index}_{c}")] for c in "xyz"])
    name = d.delta.name
    delta = x[model.index(name)] if d.gimballed else p[model.index(name)]
    return np.cos(delta) * a_s0 - np.sin(delta) * np.cross(a_s0, a_g)


def kinetic_by_quadrature(model, nm, x, p):
    """T and V from the mass elements, independently of flexmex.derive.energy: hub (seed eq. 92), gimbal
    frames and rotors (eqs. 97-101), beams by Gauss-Legendre quadrature of
    1/2 int rho |v + omega x r + w_dot e_n|^2 dx with r = b + x e_r + w e_n, e_r = r0/l,
    e_n = n x r0 / l (eq. 118), w = sum phi_i(x/l) nu_i; V = 1/2 int EI (w'')^2 dx."""
    sc = model.spacecraft
    vbar = nm.velocities(x, p)
    omega, v = vbar[:3], vbar[3:6]
    hub = sc.hub
    I = np.array(hub.inertia)
    c = np.array(hub.first_moment)
    T = 0.5 * hub.mass * v @ v + v @ np.cross(omega, c) + 0.5 * omega @ I @ omega
    gim = gimballed(model)
    spin = free_spin(model)
    for j, dev in enumerate(sc.devices, start=1):
        d = model.devices[j - 1]
        a_s0, a_g = np.array(dev.spin_axis), np.array(dev.gimbal_axis)
        a_t0 = np.cross(a_s0, a_g)
        if d.gimballed:
            delta = x[nm.index(d.delta.name)]
            ddot = vbar[6 + gim.index(d)]
        else:
            delta, ddot = dev.delta0, 0.0
        w_sr = vbar[6 + len(gim) + spin.index(d)] if d.free_spin else dev.omega_swr
        s_ = np.cos(delta) * a_s0 - np.sin(delta) * a_t0
        t_ = np.cos(delta) * a_t0 + np.sin(delta) * a_s0
        ws, wt, wg = s_ @ omega, t_ @ omega, a_g @ omega + ddot
        T += 0.5 * (dev.I_sg * ws**2 + dev.I_tg * wt**2 + dev.I_gg * wg**2)
        T += 0.5 * (dev.I_sw * (ws + w_sr) ** 2 + dev.I_tw * (wt**2 + wg**2))
    V = 0.0
    xi, wq = np.polynomial.legendre.leggauss(60)
    xi, wq = 0.5 * (xi + 1), 0.5 * wq
    k0 = 6 + len(gim) + len(spin)
    for a, ap in zip(sc.appendages, model.appendages):
        idx = [nm.index(s.name) for s in ap.nu]
        nu = x[idx]
        mu = vbar[k0:k0 + a.modes]
        k0 += a.modes
        l = a.length
        e_r = np.array(a.direction) / l
        e_n = np.cross(a.normal, a.direction) / l
        shapes = np.array([phi(i + 1, xi) for i in range(a.modes)])       # (modes, nq)
        curv = np.array([phi_dd(i + 1, xi) for i in range(a.modes)])
        w, wdot, wdd = nu @ shapes, mu @ shapes, (nu @ curv) / l**2
        r = np.array(a.attach)[None, :] + (l * xi)[:, None] * e_r + w[:, None] * e_n
        u = v[None, :] + np.cross(omega[None, :], r) + wdot[:, None] * e_n
        T += 0.5 * a.rho * l * np.sum(wq * np.sum(u * u, axis=1))
        V += 0.5 * a.EI * l * np.sum(wq * wdd**2)
    return T, V


@pytest.mark.parametrize("key", NAMES + MIXED)
def test_energy_by_quadrature(key):
    model, nm = get(key)
    p = nm.default_params()
    rng = np.random.default_rng(77)
    for _ in range(3):
        x = random_state(model, nm, rng, p)
        T, V = nm.energy(x, p)
        Tq, Vq = kinetic_by_quadrature(model, nm, x, p)
        assert T == pytest.approx(Tq, rel=1e-10)
        assert V == pytest.approx(Vq, rel=1e-10, abs=1e-14)
        if model.appendages:
            assert V > 0


# ----------------------------------------------------------------------------- integration

def fast_rhs(nm, x, u, p):
    """x_dot, vbar and the power with ONE solve of Phi vbar = pbar - p0 (NumericModel.rhs and
    .power each solve again; test_fast_rhs_matches_public_api ties this to them)."""
    vbar = nm.velocities(x, p)
    return nm._call(nm._xdot, x, u, p, vbar), vbar, float(nm._call(nm._power, x, u, p, vbar))


@pytest.mark.parametrize("key", ("smallsat_cmg", "mixed_a"))
def test_fast_rhs_matches_public_api(key):
    model, nm = get(key)
    p = nm.default_params()
    rng = np.random.default_rng(3)
    for _ in range(3):
        x = random_state(model, nm, rng, p)
        u = rng.normal(size=nm.nu)
        xd, vbar, pw = fast_rhs(nm, x, u, p)
        np.testing.assert_array_equal(xd, nm.rhs(x, u, p))
        np.testing.assert_array_equal(vbar, nm.velocities(x, p))
        assert pw == nm.power(x, u, p)
        # power = g_e.omega + f_e.v + g_g.delta_dot + g_w.omega_swr (inputs and velocities share order)
        ng, ns = len(gimballed(model)), len(free_spin(model))
        assert pw == pytest.approx(u[:6 + ng + ns] @ vbar[:6 + ng + ns], rel=1e-12)


def device_inputs(model, nm, p):
    """Smooth device torques g_g(t), g_w(t) (sinusoids), only for the inputs that exist."""
    names = [v.name for v in model.inputs]
    ig, amp_g, iw, amp_w = [], [], [], []
    for d in gimballed(model):
        assert f"g_g_{d.index}" in names
        ig.append(names.index(f"g_g_{d.index}"))
        amp_g.append(0.1 * (p[nm.index(d.I_gg.name)] + p[nm.index(d.I_tw.name)]))
    for d in free_spin(model):
        assert f"g_w_{d.index}" in names
        iw.append(names.index(f"g_w_{d.index}"))
        amp_w.append(0.05 * p[nm.index(d.I_sw.name)])
    for d in model.devices:                      # inputs exist only for the kinds that have them
        assert (f"g_g_{d.index}" in names) == d.gimballed
        assert (f"g_w_{d.index}" in names) == d.free_spin
    ig, iw = np.array(ig, int), np.array(iw, int)
    amp_g, amp_w = np.array(amp_g), np.array(amp_w)

    def u_of(t):
        u = np.zeros(nm.nu)
        u[ig] = amp_g * np.sin(0.4 * t + 1.3 * np.arange(len(ig)))
        u[iw] = amp_w * np.sin(0.25 * t + 0.7 * np.arange(len(iw)) + 0.5)
        return u
    return u_of


def initial_state(model, nm, p):
    sc = model.spacecraft
    rng = np.random.default_rng(2024)
    lengths = np.concatenate([[a.length] * a.modes for a in sc.appendages]) if sc.appendages else np.zeros(0)
    return nm.state_from(p=p, q=rng.normal(size=4), omega=(0.02, -0.015, 0.01), v=(0.1, -0.05, 0.08),
                         delta_dot=0.03 * np.ones(len(gimballed(model))),
                         nu=0.01 * lengths, mu=0.002 * np.ones(n_modes(model)))


MUTATIONS = {
    # name: (description, check that must fail)
    "h_dot: -v x p -> +v x p": "H",
    "p_dot: -omega x p -> +omega x p": "P",
    "h_ga_1_dot: Q_delta_1 -> -Q_delta_1": "E",
    "h_nu_1_dot: dT/dnu_1 -> -dT/dnu_1": "E",
    "q_dot -> -q_dot": "P",
}


def simulate(key, t_end, u_of=None, mutation=None, extra=None):
    """Integrate y = (x, r_O, W[, extra]) with r_O_dot = R v, W_dot = power (+ extra(t, x, vbar, R, r_O))."""
    model, nm = get(key)
    p = nm.default_params()
    u_of = u_of or device_inputs(model, nm, p)
    x0 = initial_state(model, nm, p)
    nx = nm.nx
    iq = [nm.index(f"q_{k}") for k in range(4)]
    ih = [nm.index(f"h_{c}") for c in "xyz"]
    ip = [nm.index(f"p_{c}") for c in "xyz"]
    if mutation is not None and mutation.startswith("h_nu_1_dot"):
        a = model.spacecraft.appendages[0]
        Khat = np.array(modal_integrals(a.modes).K)
        inu = [nm.index(s.name) for s in model.appendages[0].nu]
        ihnu = nm.index(model.appendages[0].h_nu[0].name)

    def f(t, y):
        x = y[:nx]
        u = u_of(t)
        xd, vbar, pw = fast_rhs(nm, x, u, p)
        if mutation == "h_dot: -v x p -> +v x p":
            xd[ih] += 2 * np.cross(vbar[3:6], x[ip])
        elif mutation == "p_dot: -omega x p -> +omega x p":
            xd[ip] += 2 * np.cross(vbar[:3], x[ip])
        elif mutation == "h_ga_1_dot: Q_delta_1 -> -Q_delta_1":
            xd[nm.index("h_ga_1")] -= 2 * nm.Q_delta(x, vbar, p)[0]
        elif mutation == "h_nu_1_dot: dT/dnu_1 -> -dT/dnu_1":
            dV = a.EI / a.length**3 * (Khat @ x[inu])[0]          # Q_nu = dT/dnu - dV/dnu
            xd[ihnu] -= 2 * (nm.Q_nu(x, vbar, p)[0] + dV)
        elif mutation == "q_dot -> -q_dot":
            xd[iq] *= -1
        elif mutation is not None:
            raise KeyError(mutation)
        R = rot(x[iq])
        out = [xd, R @ vbar[3:6], [pw]]
        if extra is not None:
            out.append(extra(t, x, vbar, R, y[nx:nx + 3]))
        return np.concatenate(out)

    r0 = np.array([3.0, -2.0, 5.0])
    n_extra = 0 if extra is None else len(extra(0.0, x0, nm.velocities(x0, p), rot(x0[iq]), r0))
    y0 = np.concatenate([x0, r0, [0.0], np.zeros(n_extra)])
    atol = 1e-13 * np.maximum(np.abs(y0), 1.0)
    sol = solve_ivp(f, (0.0, t_end), y0, method="DOP853", rtol=RTOL_INT, atol=atol)
    assert sol.status == 0, sol.message
    return model, nm, p, sol, dict(iq=iq, ih=ih, ip=ip, nx=nx)


def residuals(model, nm, p, sol, idx, transpose_R=False):
    """Normalised conservation residuals over ~80 instants of the run."""
    nx = idx["nx"]
    ks = np.unique(np.linspace(0, sol.y.shape[1] - 1, 80).astype(int))
    P, H, E, W, Evar, qn = [], [], [], [], [], []
    for k in ks:
        y = sol.y[:, k]
        x = y[:nx]
        R = rot(x[idx["iq"]])
        if transpose_R:
            R = R.T
        P.append(R @ x[idx["ip"]])
        H.append(R @ x[idx["ih"]] + np.cross(y[nx:nx + 3], R @ x[idx["ip"]]))
        E.append(nm.output("E", x, p))
        W.append(y[nx + 3])
        vbar = nm.velocities(x, p)
        Evar.append(0.5 * vbar @ nm.phi(x, p) @ vbar + nm.energy(x, p)[1])   # motion energy scale
        qn.append(np.linalg.norm(x[idx["iq"]]))
    P, H, E, W = map(np.array, (P, H, E, W))
    x0 = sol.y[:nx, 0]
    p_scale = np.linalg.norm(x0[idx["ip"]])
    h_scale = np.linalg.norm(x0[idx["ih"]]) + np.linalg.norm(sol.y[nx:nx + 3, 0]) * p_scale
    e_scale = max(Evar) + np.max(np.abs(W))
    return dict(P=np.max(np.abs(P - P[0])) / p_scale, H=np.max(np.abs(H - H[0])) / h_scale,
                E=np.max(np.abs(E - E[0] - W)) / e_scale, q=np.max(np.abs(np.array(qn) - 1)),
                W=np.max(np.abs(W)) / e_scale)


T_END = {"pyramid4": 30.0, "smallsat_mw": 30.0, "smallsat_cmg": 30.0, "hubble": 20.0, "mixed_a": 30.0}


@pytest.mark.parametrize("key", tuple(T_END))
def test_conservation_with_device_torques(key):
    """Zero external load, sinusoidal gimbal and spin motor torques: (a) R p and (b) R h + r_O x R p
    constant, (c) E(t) - E(0) = int power dt, (d) |q| = 1."""
    model, nm, p, sol, idx = simulate(key, T_END[key])
    res = residuals(model, nm, p, sol, idx)
    assert res["P"] < TOL, res
    assert res["H"] < TOL, res
    assert res["E"] < TOL, res
    assert res["q"] < 1e-9, res
    # not vacuous: the motors did work, the gimbals and the beams moved, the body turned
    assert res["W"] > 1e4 * TOL, res
    x0, x1 = sol.y[:idx["nx"], 0], sol.y[:idx["nx"], -1]
    for d in gimballed(model):
        assert abs(x1[nm.index(d.delta.name)] - x0[nm.index(d.delta.name)]) > 1e-2
    for a in model.appendages:
        i = nm.index(a.nu[0].name)
        assert np.ptp(sol.y[i]) > 1e-3 * a_length(model, a)
    # the check pins the attitude convention: with R^T in place of R, R p is not constant
    assert residuals(model, nm, p, sol, idx, transpose_R=True)["P"] > 1e4 * TOL


def a_length(model, a):
    return model.spacecraft.appendages[a.index - 1].length


@pytest.mark.parametrize("mutation", tuple(MUTATIONS))
def test_mutations_are_caught(mutation):
    """A sign flipped in one term of the right-hand side breaks the check it should break
    by orders of magnitude (smallsat_cmg: CMGs + beams, c_sys != 0 so p is not parallel to v)."""
    model, nm, p, sol, idx = simulate("smallsat_cmg", 5.0, mutation=mutation)
    res = residuals(model, nm, p, sol, idx)
    assert res[MUTATIONS[mutation]] > 1e3 * TOL, res


def test_external_wrench_changes_inertial_momenta():
    """Device torques zero, constant body-frame g_e and f_e: dH/dt = R g_e + r_O x R f_e about
    the inertial origin and dP/dt = R f_e (both integrated alongside); the energy balance
    includes g_e.omega + f_e.v."""
    key = "smallsat_mw"
    model, nm = get(key)
    g_e, f_e = np.array([0.02, -0.03, 0.015]), np.array([0.05, 0.04, -0.06])

    def u_of(t):
        u = np.zeros(nm.nu)
        u[:3], u[3:6] = g_e, f_e
        return u

    def extra(t, x, vbar, R, r_O):
        return np.concatenate([R @ g_e + np.cross(r_O, R @ f_e), R @ f_e])

    model, nm, p, sol, idx = simulate(key, 8.0, u_of=u_of, extra=extra)
    nx = idx["nx"]
    iq, ih, ip = idx["iq"], idx["ih"], idx["ip"]
    ks = np.unique(np.linspace(0, sol.y.shape[1] - 1, 40).astype(int))
    y0 = sol.y[:, 0]
    R0 = rot(y0[iq])
    H0 = R0 @ y0[ih] + np.cross(y0[nx:nx + 3], R0 @ y0[ip])
    P0 = R0 @ y0[ip]
    h_scale = np.linalg.norm(y0[ih]) + np.linalg.norm(y0[nx:nx + 3]) * np.linalg.norm(y0[ip])
    E0 = nm.output("E", y0[:nx], p)
    for k in ks:
        y = sol.y[:, k]
        R = rot(y[iq])
        H = R @ y[ih] + np.cross(y[nx:nx + 3], R @ y[ip])
        np.testing.assert_allclose(H - H0, y[nx + 4:nx + 7], rtol=0, atol=TOL * h_scale)
        np.testing.assert_allclose(R @ y[ip] - P0, y[nx + 7:nx + 10], rtol=0, atol=TOL * np.linalg.norm(P0))
        assert abs(nm.output("E", y[:nx], p) - E0 - y[nx + 3]) < TOL * abs(E0)
    # the load changed the momenta far beyond the tolerance (a sign error would be seen)
    assert np.linalg.norm(sol.y[nx + 4:nx + 7, -1]) > 1e5 * TOL * h_scale
    assert np.linalg.norm(sol.y[nx + 7:nx + 10, -1]) > 1e5 * TOL * np.linalg.norm(P0)


# ----------------------------------------------------------------------------- vibration

@functools.lru_cache(maxsize=None)
def massive_hub_model():
    """A (nearly) clamped beam: hub mass and inertia 1e7 times the beam's, general geometry."""
    e = np.array([0.6, 0.8, 0.0])
    d = dict(name="clamped", hub=dict(mass=1e7, inertia=[[1e7, 0, 0], [0, 1e7, 0], [0, 0, 1e7]],
                                       first_moment=[0.0, 0.0, 0.0]),
             appendages=[dict(name="beam", attach=[0.3, -0.2, 0.4], direction=(1.5 * e).tolist(),
                              normal=[0.0, 0.0, 1.0], rho=0.2, length=1.5, EI=0.02, modes=2)])
    model = derive(spacecraft_from_dict(d, "clamped.toml"))
    return model, model.numeric()


@pytest.mark.parametrize("mode", (1, 2))
def test_free_vibration_frequency(mode):
    """omega = v = 0, small nu along one assumed mode: the modal amplitude oscillates at the
    clamped-free eigenfrequency (beta_i / l)^2 sqrt(EI / rho) (seed eqs. 328-330), measured from
    20 periods of zero crossings; the other mode stays unexcited (M3hat = 1, Khat diagonal)."""
    model, nm = massive_hub_model()
    a = model.spacecraft.appendages[0]
    beta = clamped_free_eigenvalues(2)
    w_expected = modal_frequency(beta[mode - 1], a.EI, a.rho, a.length)
    nu0 = np.zeros(2)
    nu0[mode - 1] = 1e-3 * a.length
    x0 = nm.state_from(nu=nu0)
    i_nu = nm.index(model.appendages[0].nu[mode - 1].name)
    i_other = nm.index(model.appendages[0].nu[2 - mode].name)
    u0 = np.zeros(nm.nu)

    def f(t, x):
        return nm.rhs(x, u0)

    def crossing(t, x):
        return x[i_nu]

    period = 2 * np.pi / w_expected
    sol = solve_ivp(f, (0.0, 20.1 * period), x0, method="DOP853", rtol=RTOL_INT,
                    atol=1e-16, events=crossing)
    assert sol.status == 0
    tc = sol.t_events[0]
    assert len(tc) == 40
    slope = np.polyfit(np.arange(len(tc)), tc, 1)[0]              # half period
    w_measured = np.pi / slope
    assert w_measured == pytest.approx(w_expected, rel=1e-6)
    assert np.max(np.abs(np.diff(tc) - slope)) < 1e-6 * slope        # strictly periodic
    assert np.max(np.abs(sol.y[i_other])) < 1e-6 * nu0[mode - 1]
    # the other mode's frequency is far away: the measurement distinguishes the modes
    ratio = modal_frequency(beta[2 - mode], a.EI, a.rho, a.length) / w_expected
    assert max(ratio, 1 / ratio) > 6
