"""Chapters 3 and 4 of the seed: every transcribed printed equation against the first-principles model.

``checks(ctx) -> list[Finding]``.  The printed forms come from :mod:`flexmex.derive.seed.ch3` and
:mod:`flexmex.derive.seed.ch4` (transcriptions, never fed to the derivation); the reference is
:func:`flexmex.derive.model.derive` evaluated through ``Model.numeric()``.  Nothing here is bent to agree:
a printed form that does not match the model is reported with a sample state and, where one
exists, a corrected form that is itself verified against the model to the same tolerance.

Sampling.  Random spacecraft are built from TOML-like dicts through
``flexmex.derive.spec.spacecraft_from_dict(d, "<random>")``: random proper hub inertias (random principal
moments obeying the triangle inequality, random orientation), random first moments, random unit
spin axes a_s0 with random unit gimbal axes a_g orthogonal to them, random device inertias,
random b, r0 (|r0| = l), n orthogonal to r0, rho, l, EI.  One model is derived per *structure*
(device kinds and mode counts are structural, fixed at derivation); every sample draws a fresh
random spacecraft of that structure, whose numbers enter as the model's run-time parameters
(checked once per structure against ``Model.default_params``), a random configuration
(gimbal angles, modal amplitudes, unit quaternion), random velocities (body rates, origin
velocity, gimbal rates, wheel rates, modal rates; momenta from the model's Phi) and random
inputs.  Structures: hub only; 1 GMW; 3 GMWs; 3 MWs; 3 CMGs; one appendage with 3 modes; two
appendages with 1 and 2 modes; 2 GMWs + one appendage (2 modes); GMW + MW + CMG + two appendages
(2 and 1 modes).

Readings used to evaluate the seed's notation (definitions, not fitted): I_s = I_sw + I_sg
(eq. 3); I_t = I_tw + I_tg (text after eq. 55); I_g = I_gg + I_tw (the total gimbal-axis inertia
of wheel plus frame, Sec. 3.1 "including the gimbal frame"; the wheel is axisymmetric, eq. 38);
h_swr = I_sw omega_swr (eq. 84); dimensional modal integrals m1 = rho m1hat, m2 = rho m2hat,
M3 = (rho/l) M3hat, K = (EI/l^3) Khat from flexmex.derive.modes.modal_integrals (eqs. 170-173);
I_sys, c_sys, m_sys = hub plus every undeformed beam.  "Derivation-step" equations (33-59, 83,
143-183) are fed the model's velocities; the seed's *systems* (63-68, 77-80, 85-89, 195-198,
201-208) are run end to end: the seed's own Phi (71, 81, 90, 184-194, 209) is solved for the
velocities and the printed right-hand sides are compared with ``NumericModel.rhs``.

Tolerance: a printed form agrees when its relative residual max|a - b| / max(|a|, |b|) is
<= 1e-9 at every sample.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from scipy.linalg import expm

from flexmex.derive.check.calculus import complex_step
from flexmex.derive.check.finding import Finding
from flexmex.derive.seed import ch3, ch4
from flexmex.derive.seed.ch3 import skew

TOL = 1e-9
DEFAULT_SAMPLES = 24
DEFAULT_SEED = 19970905

# structure key -> (device kinds, mode counts of the appendages)
STRUCTURES: dict[str, tuple[tuple[str, ...], tuple[int, ...]]] = {
    "hub": ((), ()),
    "gmw1": (("gmw",), ()),
    "gmw3": (("gmw", "gmw", "gmw"), ()),
    "mw3": (("mw", "mw", "mw"), ()),
    "cmg3": (("cmg", "cmg", "cmg"), ()),
    "app3": ((), (3,)),
    "app12": ((), (1, 2)),
    "gmwapp": (("gmw", "gmw"), (2,)),
    "mixed": (("gmw", "mw", "cmg"), (2, 1)),
}
RIGID = ("hub", "gmw1", "gmw3", "mw3", "cmg3")
APPS = ("app3", "app12")
GMWS = ("gmw1", "gmw3")


# =============================================================================================
# random spacecraft
# =============================================================================================
def _unit(rng) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def _perp_unit(rng, a) -> np.ndarray:
    v = rng.normal(size=3)
    v = v - (v @ a) * a
    return v / np.linalg.norm(v)


def _rotation(rng) -> np.ndarray:
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q @ np.diag(np.sign(np.diag(R)))
    if np.linalg.det(Q) < 0:
        Q[:, 0] = -Q[:, 0]
    return Q


def random_spec(rng, kinds, modes) -> dict:
    """A random spacecraft dict in the spec's TOML format (see derive/spec.py).

    The hub is a physical body: the random principal moments (triangle inequality) are its
    inertia about its own mass centre, moved to the body origin by the parallel-axis theorem,
    I = I_c + (|c|^2 1 - c c^T)/m, so that the file passes flexmex.derive.rules' mass-centre rule."""
    I1, I2 = rng.uniform(5.0, 60.0, size=2)
    I3 = rng.uniform(abs(I1 - I2) + 0.5, I1 + I2 - 0.5)
    Rm = _rotation(rng)
    Ic = Rm @ np.diag([I1, I2, I3]) @ Rm.T
    mass = float(rng.uniform(20.0, 200.0))
    c = rng.uniform(-1, 1, size=3) * 0.05 * mass
    Ihub = Ic + (float(c @ c) * np.eye(3) - np.outer(c, c)) / mass
    Ihub = 0.5 * (Ihub + Ihub.T)
    d = {
        "name": "rnd",
        "hub": {"mass": mass, "inertia": Ihub.tolist(), "first_moment": c.tolist()},
    }
    devs = []
    for j, kind in enumerate(kinds, start=1):
        a_s0 = _unit(rng)
        a_g = _perp_unit(rng, a_s0)
        devs.append({
            "name": f"dev{j}", "kind": kind, "spin_axis": a_s0.tolist(), "gimbal_axis": a_g.tolist(),
            "I_sw": float(rng.uniform(0.02, 0.2)), "I_tw": float(rng.uniform(0.01, 0.1)),
            "I_sg": float(rng.uniform(0.005, 0.05)), "I_gg": float(rng.uniform(0.005, 0.05)),
            "I_tg": float(rng.uniform(0.005, 0.05)), "omega_swr": float(rng.uniform(-120.0, 120.0)),
            "delta0_deg": float(rng.uniform(-180.0, 180.0)),
        })
    if devs:
        d["devices"] = devs
    apps = []
    for k, nm in enumerate(modes, start=1):
        length = float(rng.uniform(0.5, 3.0))
        r0 = _unit(rng) * length
        n = _perp_unit(rng, r0 / length)
        apps.append({
            "name": f"beam{k}", "attach": (_unit(rng) * rng.uniform(0.3, 2.0)).tolist(), "direction": r0.tolist(),
            "normal": n.tolist(), "rho": float(rng.uniform(0.05, 2.0)), "length": length,
            "EI": float(rng.uniform(0.001, 10.0)), "modes": int(nm),
        })
    if apps:
        d["appendages"] = apps
    return d


def param_values(sc) -> dict[str, float]:
    """The spacecraft's numbers keyed by the model's parameter names (Model.params)."""
    h = sc.hub
    ax = "xyz"
    out = {"m": h.mass}
    for i in range(3):
        out[f"c_{ax[i]}"] = h.first_moment[i]
        for k in range(i, 3):
            out[f"I_{ax[i]}{ax[k]}"] = h.inertia[i][k]
    for j, dv in enumerate(sc.devices, start=1):
        for i in range(3):
            out[f"a_s0_{j}_{ax[i]}"] = dv.spin_axis[i]
            out[f"a_g_{j}_{ax[i]}"] = dv.gimbal_axis[i]
        for nm in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg"):
            out[f"{nm}_{j}"] = getattr(dv, nm)
        out[f"delta_lock_{j}"] = dv.delta0
        out[f"omega_swr_{j}"] = dv.omega_swr
    for k, a in enumerate(sc.appendages, start=1):
        for i in range(3):
            out[f"b_{k}_{ax[i]}"] = a.attach[i]
            out[f"r0_{k}_{ax[i]}"] = a.direction[i]
            out[f"n_{k}_{ax[i]}"] = a.normal[i]
        out[f"rho_{k}"], out[f"l_{k}"], out[f"EI_{k}"] = a.rho, a.length, a.EI
    return out


def param_vector(model, sc) -> np.ndarray:
    vals = param_values(sc)
    return np.array([vals[v.name] for v in model.params], dtype=float)


_MODELS: dict[str, tuple] = {}


def model_for(key: str):
    """(Model, NumericModel, axes function) for a structure, derived once per process."""
    if key in _MODELS:
        return _MODELS[key]
    from flexmex.derive.model import derive
    from flexmex.derive.spec import spacecraft_from_dict

    kinds, modes = STRUCTURES[key]
    sc = spacecraft_from_dict(random_spec(np.random.default_rng(12345), kinds, modes), "<random>")
    model = derive(sc)
    nm = model.numeric()
    p_ref = param_vector(model, sc)
    if not np.allclose(p_ref, model.default_params(), rtol=0, atol=0):
        raise RuntimeError(f"parameter mapping mismatch for structure {key}")
    args = list(model.x) + list(model.p_sym)
    axes = []
    for d in model.devices:
        dd = d.delta if d.gimballed else None
        f = sp.lambdify(args, sp.Matrix.hstack(d.a_s, d.a_t), modules="numpy")
        fd = sp.lambdify(args, sp.Matrix.hstack(d.a_s.diff(dd), d.a_t.diff(dd)), modules="numpy") if dd is not None else None
        axes.append((f, fd))
    _MODELS[key] = (model, nm, axes)
    return _MODELS[key]


# =============================================================================================
# a sample: model state and the seed's quantities at that state
# =============================================================================================
@dataclass
class Sample:
    key: str
    k: int
    sc: object
    model: object
    nm: object
    p: np.ndarray
    x: np.ndarray
    u: np.ndarray
    vbar: np.ndarray                 # the model's velocities at x
    hub: dict
    devs: list
    apps: list
    omega: np.ndarray
    vel: np.ndarray
    h: np.ndarray
    pm: np.ndarray
    q: np.ndarray
    g_e: np.ndarray
    f_e: np.ndarray
    sys: dict = field(default_factory=dict)

    @property
    def gim(self):
        return [d for d in self.devs if d["kind"] in ("gmw", "cmg")]

    @property
    def spin(self):
        return [d for d in self.devs if d["kind"] in ("gmw", "mw")]

    def xi(self, name):
        return self.x[self.nm.index(name)]

    def rhs(self, u=None):
        return self.nm.rhs(self.x, self.u if u is None else u, self.p)

    def named(self):
        m = self.model
        return {"structure": self.key, "sample": self.k,
                "x": {v.name: float(val) for v, val in zip(m.states, self.x)},
                "u": {v.name: float(val) for v, val in zip(m.inputs, self.u)},
                "p": {v.name: float(val) for v, val in zip(m.params, self.p)},
                "vbar": {v.name: float(val) for v, val in zip(m.velocities, self.vbar)}}


def _mats(devs, key):
    return np.array([d[key] for d in devs]).T.reshape(3, len(devs)) if devs else np.zeros((3, 0))


def _vecs(devs, key):
    return np.array([d[key] for d in devs], dtype=float)


def _fields(nu, mu, l, EI, betas):
    from flexmex.derive.modes import phi, phi_dd, phi_ddd

    idx = range(1, len(nu) + 1)
    nu, mu = np.asarray(nu, float), np.asarray(mu, float)

    def P(x, f=phi):
        return np.array([f(i, np.asarray(x) / l) for i in idx]).reshape(len(nu), -1)
    return {
        "psi": lambda x: P(x),
        "psi_dd": lambda x: P(x, phi_dd) / l**2,
        "v": lambda x: nu @ P(x),
        "vdot": lambda x: mu @ P(x),
        "vdd": lambda x: nu @ P(x, phi_dd) / l**2,
        "vddd": lambda x: nu @ P(x, phi_ddd) / l**3,
        "stiff4": lambda x: EI * (nu * (np.asarray(betas) / l) ** 4) @ P(x),
    }


def make_sample(key: str, k: int, rng) -> Sample:
    from flexmex.derive.modes import clamped_free_eigenvalues, modal_integrals
    from flexmex.derive.spec import spacecraft_from_dict

    kinds, modes = STRUCTURES[key]
    model, nm, axes = model_for(key)
    sc = spacecraft_from_dict(random_spec(rng, kinds, modes), "<random>")
    p = param_vector(model, sc)
    gim_n = sum(1 for kd in kinds if kd in ("gmw", "cmg"))
    spin_n = sum(1 for kd in kinds if kd in ("gmw", "mw"))
    nmodes = sum(modes)
    delta = rng.uniform(-math.pi, math.pi, size=gim_n)
    delta_dot = rng.normal(0, 1.0, size=gim_n)
    omega_swr = rng.uniform(-120, 120, size=spin_n)
    nu = np.concatenate([rng.normal(0, 0.08 * a.length, size=a.modes) for a in sc.appendages]) if nmodes else np.zeros(0)
    mu = rng.normal(0, 0.3, size=nmodes)
    x = nm.state_from(p=p, q=rng.normal(size=4), omega=rng.normal(0, 0.6, size=3), v=rng.normal(0, 0.5, size=3),
                      delta=delta, delta_dot=delta_dot, omega_swr=omega_swr, nu=nu, mu=mu)
    u = rng.normal(0, 1.0, size=nm.nu)
    vbar = nm.velocities(x, p)
    ix = nm.index

    hub = {"m": sc.hub.mass, "c": np.array(sc.hub.first_moment, float), "I": np.array(sc.hub.inertia, float)}
    devs = []
    gi = si = 0
    for j, (dv, (fax, fdax)) in enumerate(zip(sc.devices, axes), start=1):
        a_s0, a_g = np.array(dv.spin_axis, float), np.array(dv.gimbal_axis, float)
        ax = np.asarray(fax(*x, *p), float)
        d = {"j": j, "kind": dv.kind, "a_s0": a_s0, "a_g": a_g, "a_t0": np.cross(a_s0, a_g),
             "I_sw": dv.I_sw, "I_tw": dv.I_tw, "I_sg": dv.I_sg, "I_gg": dv.I_gg, "I_tg": dv.I_tg,
             "I_s": dv.I_sw + dv.I_sg, "I_t": dv.I_tw + dv.I_tg, "I_g": dv.I_gg + dv.I_tw,
             "model_a_s": ax[:, 0], "model_a_t": ax[:, 1]}
        if dv.kind in ("gmw", "cmg"):
            d["delta"] = x[ix(f"delta_{j}")]
            d["delta_dot"] = vbar[6 + gi]
            d["h_ga"] = x[ix(f"h_ga_{j}")]
            d["g_g"] = u[ix(f"g_g_{j}")]
            d["model_da"] = np.asarray(fdax(*x, *p), float)
            gi += 1
        else:
            d["delta"] = dv.delta0
            d["delta_dot"] = 0.0
            d["g_g"] = 0.0
        if dv.kind in ("gmw", "mw"):
            d["omega_swr"] = vbar[6 + gim_n + si]
            d["h_swa"] = x[ix(f"h_swa_{j}")]
            d["g_w"] = u[ix(f"g_w_{j}")]
            si += 1
        else:
            d["omega_swr"] = dv.omega_swr
        d["h_swr"] = d["I_sw"] * d["omega_swr"]                # eq. 84
        a_s, a_t = ch3.eq_25_26(a_s0, d["a_t0"], d["delta"])   # eqs. 25-26 (= 69-70 column j)
        d["a_s"], d["a_t"] = a_s, a_t
        devs.append(d)

    apps = []
    off = 6 + gim_n + spin_n
    for kk, a in enumerate(sc.appendages, start=1):
        mi = modal_integrals(a.modes)
        betas = clamped_free_eigenvalues(a.modes)
        nu_k = np.array([x[ix(f"nu_{kk}_{i}")] for i in range(1, a.modes + 1)])
        mu_k = vbar[off:off + a.modes]
        off += a.modes
        rho, l, EI = a.rho, a.length, a.EI
        ap = {"k": kk, "b": np.array(a.attach, float), "r0": np.array(a.direction, float), "n": np.array(a.normal, float),
              "rho": rho, "l": l, "EI": EI, "modes": a.modes, "betas": betas,
              "m1": rho * np.array(mi.m1), "m2": rho * np.array(mi.m2), "M3": rho / l * np.array(mi.M3),
              "K": EI / l**3 * np.array(mi.K), "nu": nu_k, "mu": mu_k,
              "h_nu": np.array([x[ix(f"h_nu_{kk}_{i}")] for i in range(1, a.modes + 1)])}
        ap.update(_fields(nu_k, mu_k, l, EI, betas))
        apps.append(ap)

    s = Sample(key, k, sc, model, nm, p, x, u, vbar, hub, devs, apps,
               omega=vbar[:3].copy(), vel=vbar[3:6].copy(),
               h=np.array([x[ix(f"h_{a}")] for a in "xyz"]), pm=np.array([x[ix(f"p_{a}")] for a in "xyz"]),
               q=np.array([x[ix(f"q_{i}")] for i in range(4)]),
               g_e=u[:3].copy(), f_e=u[3:6].copy())
    # system (hub + undeformed beams) quantities
    m_sys, c_sys, I_sys = hub["m"], hub["c"].copy(), hub["I"].copy()
    for ap in apps:
        mb, cb, Ib = ch4.beam_rigid_moments(ap["b"], ap["r0"], ap["rho"], ap["l"])
        ap["m_beam"], ap["c_b0"], ap["I_b0"] = mb, cb, Ib
        m_sys, c_sys, I_sys = m_sys + mb, c_sys + cb, I_sys + Ib
    s.sys = {"m": m_sys, "c": c_sys, "I": I_sys}
    return s


# =============================================================================================
# the seed's own momentum map and pipeline
# =============================================================================================
def seed_phi(s: Sample) -> tuple[np.ndarray, np.ndarray, str]:
    """The printed Phi for the sample's structure (+ offset) and the equation it comes from."""
    devs, apps = s.devs, s.apps
    kinds = {d["kind"] for d in devs}
    if not apps and devs and len(kinds) == 1:
        A_s, A_g, A_t = _mats(devs, "a_s"), _mats(devs, "a_g"), _mats(devs, "a_t")
        J = ch3.eq_72(s.hub["I"], A_t, _vecs(devs, "I_t"), A_s, _vecs(devs, "I_s"), A_g, _vecs(devs, "I_g"))
        if kinds == {"gmw"}:
            Phi = ch3.eq_71_phi_gmw(J, s.hub["c"], s.hub["m"], A_g, A_s, _vecs(devs, "I_g"), _vecs(devs, "I_sw"))
            return Phi, np.zeros(Phi.shape[0]), "71"
        if kinds == {"mw"}:
            Phi = ch3.eq_81_phi_mw(J, s.hub["c"], s.hub["m"], A_s, _vecs(devs, "I_sw"))
            return Phi, np.zeros(Phi.shape[0]), "81"
        Phi, off = ch3.eq_90_phi_cmg(J, s.hub["c"], s.hub["m"], A_g, _vecs(devs, "I_g"), A_s, _vecs(devs, "h_swr"))
        return Phi, off, "90"
    if not devs:
        Phi = ch4.eq_184_194_phi(s.sys["I"], s.sys["c"], s.sys["m"], apps)
        return Phi, np.zeros(Phi.shape[0]), "184-194"
    Phi, off = ch4.eq_209_phi_sys(s.sys["I"], s.sys["c"], s.sys["m"], devs, apps)
    return Phi, off, "209"


def seed_velocities(s: Sample) -> np.ndarray:
    Phi, off, _ = seed_phi(s)
    pbar = s.nm._call(s.nm._pbar, s.x, p=s.p)
    return np.linalg.solve(Phi, pbar - off)


def split_v(s: Sample, vbar):
    ng, ns = len(s.gim), len(s.spin)
    return vbar[:3], vbar[3:6], vbar[6:6 + ng], vbar[6 + ng:6 + ng + ns], vbar[6 + ng + ns:]


def rhs_blocks(s: Sample, xdot) -> dict:
    ix = s.nm.index
    out = {"h": xdot[0:3], "p": xdot[3:6], "q": xdot[[ix(f"q_{i}") for i in range(4)]]}
    out["h_ga"] = np.array([xdot[ix(f"h_ga_{d['j']}")] for d in s.gim])
    out["h_swa"] = np.array([xdot[ix(f"h_swa_{d['j']}")] for d in s.spin])
    out["delta"] = np.array([xdot[ix(f"delta_{d['j']}")] for d in s.gim])
    out["h_nu"] = [np.array([xdot[ix(f"h_nu_{a['k']}_{i}")] for i in range(1, a["modes"] + 1)]) for a in s.apps]
    out["nu"] = [np.array([xdot[ix(f"nu_{a['k']}_{i}")] for i in range(1, a["modes"] + 1)]) for a in s.apps]
    return out


def with_velocities(s: Sample, omega=None, vel=None, mu_scale=1.0, nu_zero=False):
    """(x, vbar) with some velocity blocks replaced (for isolating terms of T)."""
    vb = s.vbar.copy()
    if omega is not None:
        vb[:3] = omega
    if vel is not None:
        vb[3:6] = vel
    ng, ns = len(s.gim), len(s.spin)
    vb[6 + ng + ns:] *= mu_scale
    x = s.x.copy()
    if nu_zero:
        for a in s.apps:
            for i in range(1, a["modes"] + 1):
                x[s.nm.index(f"nu_{a['k']}_{i}")] = 0.0
    return x, vb


# =============================================================================================
# residual accumulation
# =============================================================================================
def _res(a, b, scale=0.0) -> float:
    a = np.atleast_1d(np.asarray(a, float)).ravel()
    b = np.atleast_1d(np.asarray(b, float)).ravel()
    if a.shape != b.shape:
        return float("inf")
    den = max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)), scale, 1e-300)
    return float(np.max(np.abs(a - b), initial=0.0) / den)


def _jsonable(v):
    a = np.asarray(v, float)
    return float(a) if a.ndim == 0 else a.tolist()


class Acc:
    """Residuals of one printed form against the model over the samples."""

    def __init__(self):
        self.r = 0.0
        self.n = 0
        self.rc = 0.0
        self.has_c = False
        self.ev = None
        self.structures: set[str] = set()

    def add(self, s, printed, model, corrected=None, scale=0.0, note=""):
        r = _res(printed, model, scale)
        self.n += 1
        if s is not None:
            self.structures.add(s.key)
        if corrected is not None:
            self.has_c = True
            self.rc = max(self.rc, _res(corrected, model, scale))
        if r > self.r or self.ev is None:
            self.r = max(self.r, r)
            ev = {"printed": _jsonable(printed), "model": _jsonable(model), "residual": r}
            if corrected is not None:
                ev["corrected"] = _jsonable(corrected)
            if note:
                ev["note"] = note
            if s is not None:
                ev.update(s.named())
            self.ev = ev
        return r


def _printed(ids) -> str:
    out = []
    for i in ids:
        t = ch3.PRINTED.get(i) or ch4.PRINTED.get(i)
        if t:
            out.append(t)
    return " \\quad ".join(out)


def _finding(fid, what, acc: Acc, detail, printed_ids=None, corrected="", kind="equation", extra_r=None):
    r = acc.r if not extra_r else max(acc.r, extra_r)
    status = "agrees" if r <= TOL else "disagrees"
    det = f"{acc.n} comparisons over structures {sorted(acc.structures)}; {detail}; max relative residual {r:.2e} (tol {TOL:g})"
    ev = {}
    if status == "disagrees":
        ev = acc.ev or {}
        if acc.has_c:
            det += f"; corrected form residual {acc.rc:.2e}"
            if acc.rc > TOL:
                det += " (WARNING: corrected form does not reach tolerance)"
    pid = printed_ids if printed_ids is not None else [fid]
    return Finding(id=fid, kind=kind, what=what, status=status, residual=r, detail=det,
                   corrected=corrected if status == "disagrees" else "", printed=_printed(pid), evidence=ev,
                   tolerance=TOL)


def _not_checked(fid, what, why, printed_ids=None):
    pid = printed_ids if printed_ids is not None else [fid]
    return Finding(id=fid, kind="equation", what=what, status="not-checked", residual=None, detail=why,
                   printed=_printed(pid))


# =============================================================================================
# Chapter 3
# =============================================================================================
def _ch3_momenta(S) -> list[Finding]:
    F = []
    a6, a8, a10, a11, a13, a12, a15, a21, a57, a76, a83 = (Acc() for _ in range(11))
    for s in (s for key in RIGID for s in S[key]):
        a6.add(s, ch3.eq_6(s.hub["m"], s.vel, s.omega, s.hub["c"]), s.pm)
    for s in (s for key in GMWS for s in S[key]):
        devs = s.devs
        A_s, A_g, A_t = _mats(devs, "a_s"), _mats(devs, "a_g"), _mats(devs, "a_t")
        N = len(devs)
        h_tr, h_sgr = ch3.eq_14(N)
        h_sga = ch3.eq_11(_vecs(devs, "I_sg"), A_s, s.omega, h_sgr)
        h_sa = ch3.eq_9(_vecs(devs, "h_swa"), h_sga)
        h_ta = ch3.eq_13(_vecs(devs, "I_t"), A_t, s.omega, h_tr)
        a8.add(s, ch3.eq_8(s.hub["I"], s.omega, s.hub["c"], s.vel, A_s, A_g, A_t, h_sa, _vecs(devs, "h_ga"), h_ta), s.h)
        a15.add(s, ch3.eq_15(s.hub["I"], _vecs(devs, "I_t"), _vecs(devs, "I_sg"), A_s, A_t, A_g, s.omega, s.hub["c"], s.vel,
                             _vecs(devs, "h_swa"), _vecs(devs, "h_ga")), s.h)
        if N == 1:
            d = devs[0]
            resid = (s.h - s.hub["I"] @ s.omega - skew(s.hub["c"]) @ s.vel - d["a_s"] * d["h_swa"] - d["a_g"] * d["h_ga"])
            # extracted from h by cancellation: compared on the scale 1e-4 |h| (a discrepancy above 1e-13 |h| still
            # shows; on 1e-6 |h| the cancellation's rounding sat within 120x of the tolerance)
            a11.add(s, h_sga, [d["a_s"] @ resid], scale=1e-4 * np.linalg.norm(s.h))
            a13.add(s, h_ta, [d["a_t"] @ resid], scale=1e-4 * np.linalg.norm(s.h))
            a57.add(s, ch3.eq_57(d["I_sw"], d["a_s"], s.omega, d["omega_swr"]), d["h_swa"])
    for s in (s for key in ("gmw1", "gmw3", "mw3") for s in S[key]):
        sp_ = s.spin
        a10.add(s, ch3.eq_10(_vecs(sp_, "I_sw"), _mats(sp_, "a_s"), s.omega, ch3.eq_84(_vecs(sp_, "I_sw"), _vecs(sp_, "omega_swr"))),
                _vecs(sp_, "h_swa"))
    for s in (s for key in ("gmw1", "gmw3", "cmg3", "gmwapp", "mixed") for s in S[key]):
        g = s.gim
        _, omega_gr, dd = ch3.eq_21_22(_vecs(g, "h_ga"), _vecs(g, "I_g"), _mats(g, "a_g"), s.omega)
        model_dd = _vecs(g, "delta_dot")
        a21.add(s, np.concatenate([omega_gr, dd]), np.concatenate([model_dd, model_dd]))
        a12.add(s, ch3.eq_12(_vecs(g, "I_g"), _mats(g, "a_g"), s.omega, _vecs(g, "I_g") * model_dd), _vecs(g, "h_ga"))
    for s in S["mw3"]:
        d = s.devs
        A_s, A_g, A_t = _mats(d, "a_s"), _mats(d, "a_g"), _mats(d, "a_t")
        h_ga = ch3.eq_76(_vecs(d, "I_g"), A_g, s.omega)
        a76.add(s, ch3.eq_15(s.hub["I"], _vecs(d, "I_t"), _vecs(d, "I_sg"), A_s, A_t, A_g, s.omega, s.hub["c"], s.vel,
                             _vecs(d, "h_swa"), h_ga), s.h)
    for s in S["cmg3"]:
        d = s.devs
        A_s, A_g, A_t = _mats(d, "a_s"), _mats(d, "a_g"), _mats(d, "a_t")
        h_swa = ch3.eq_83(_vecs(d, "I_sw"), A_s, s.omega, _vecs(d, "h_swr"))
        a83.add(s, ch3.eq_15(s.hub["I"], _vecs(d, "I_t"), _vecs(d, "I_sg"), A_s, A_t, A_g, s.omega, s.hub["c"], s.vel,
                             h_swa, _vecs(d, "h_ga")), s.h)
    F.append(_finding("eq6", "linear momentum p = m v + omega^x c vs the model's p state", a6,
                      "eq. 6 at the model's velocities vs the momentum state p (= dT/dv)"))
    F.append(_finding("eq8", "h from spin/gimbal/transverse components (eqs. 8, 9, 11, 13 with 14) vs the model's h", a8,
                      "h_sa = h_swa + I_sg A_s^T omega, h_ta = I_t A_t^T omega (h_sgr = h_tr = 0), h_ga, h_swa from the state",
                      printed_ids=["eq8", "eq9", "eq14"]))
    F.append(_finding("eq10", "h_swa = I_sw A_s^T omega + h_swr vs the model's h_swa state", a10,
                      "h_swr = I_sw omega_swr (eq. 84), model velocities"))
    F.append(_finding("eq11", "gimbal-frame spin momentum h_sga = I_sg a_s^T omega (h_sgr = 0, eq. 14)", a11,
                      "single GMW: a_s . (h - I omega - c^x v - a_s h_swa - a_g h_ga) from the model's h vs eq. 11",
                      printed_ids=["eq11", "eq14"]))
    F.append(_finding("eq12", "h_ga = I_g A_g^T omega + h_gr (h_gr = I_g delta_dot, eq. 21) vs the model's h_ga state", a12,
                      "model gimbal rates"))
    F.append(_finding("eq13", "transverse momentum h_ta = I_t a_t^T omega (h_tr = 0, eq. 14)", a13,
                      "single GMW: a_t . (h - I omega - c^x v - a_s h_swa - a_g h_ga) from the model's h vs eq. 13",
                      printed_ids=["eq13", "eq14"]))
    F.append(_finding("eq15", "h = (I + A_t I_t A_t^T + A_s I_sg A_s^T) omega + c^x v + A_s h_swa + A_g h_ga vs the model's h", a15,
                      "h_swa, h_ga from the state; consistent with J of eq. 72 (row 1 of eq. 71)"))
    F.append(_finding("eq21-22", "gimbal rate from h_ga (omega_gr of eq. 21 and delta_dot of eq. 22) vs the model's delta_dot", a21,
                      "I_g = I_gg + I_tw", printed_ids=["eq21", "eq22"]))
    F.append(_finding("eq57", "single-GMW h_swa = I_sw a_s^T omega + I_sw omega_swr vs the model's h_swa", a57, "model velocities"))
    F.append(_finding("eq76", "MW: h_ga = I_g A_g^T omega substituted in eq. 15 vs the model's h", a76, "locked gimbals"))
    F.append(_finding("eq83", "CMG: h_swa = I_sw A_s^T omega + h_swr substituted in eq. 15 vs the model's h", a83,
                      "h_swr = I_sw omega_swr constant"))
    return F


def _ch3_axes(S) -> list[Finding]:
    a23, a25, a29, a31, a37 = (Acc() for _ in range(5))
    rot_r = 0.0
    for s in (s for key in ("gmw1", "gmw3", "mw3", "cmg3", "mixed") for s in S[key]):
        for d in s.devs:
            lhs, rhs = ch3.eq_24(d["a_g"], d["a_s0"], d["delta"])
            a23.add(s, np.concatenate([lhs, rhs]), np.concatenate([d["model_a_s"], d["model_a_s"]]))
            R = expm(d["delta"] * skew(d["a_g"]))       # right-hand rotation by delta about a_g
            rot_r = max(rot_r, _res(ch3.eq_23(d["a_g"], d["delta"]).T, R))
            a_s, a_t = ch3.eq_25_26(d["a_s0"], d["a_t0"], d["delta"])
            a25.add(s, np.concatenate([a_s, a_t]), np.concatenate([d["model_a_s"], d["model_a_t"]]))
        A_s, A_t = ch3.eq_29_30(_mats(s.devs, "a_s0"), _mats(s.devs, "a_t0"), _vecs(s.devs, "delta"))
        a29.add(s, np.concatenate([A_s, A_t]), np.concatenate([_mats(s.devs, "model_a_s"), _mats(s.devs, "model_a_t")]))
        g = s.gim
        if g:
            dA_s, dA_t = ch3.eq_31_32(_mats(g, "a_s"), _mats(g, "a_t"), _vecs(g, "delta_dot"))
            mdA_s = np.array([d["model_da"][:, 0] * d["delta_dot"] for d in g]).T
            mdA_t = np.array([d["model_da"][:, 1] * d["delta_dot"] for d in g]).T
            a31.add(s, np.concatenate([dA_s, dA_t]), np.concatenate([mdA_s, mdA_t]))
            for d, col in zip(g, mdA_s.T):
                a37.add(s, ch3.eq_37(s.omega, d["delta_dot"], d["a_s"], d["a_g"]), np.cross(s.omega, d["model_a_s"]) + col)
    F = [
        _finding("eq23-24", "gimbal rotation C (eq. 23) and a_s = C^T a_s0 (eq. 24) vs the model's spin axis", a23,
                 f"both members of eq. 24 vs the model's a_s(delta); C^T also vs expm(delta a_g^x) (max residual {rot_r:.1e})",
                 printed_ids=["eq23", "eq24"], extra_r=rot_r),
        _finding("eq25-26", "a_s = cos d a_s0 - sin d a_t0, a_t = cos d a_t0 + sin d a_s0 vs the model's axes", a25,
                 "a_t0 = a_s0 x a_g", printed_ids=["eq25", "eq26"]),
        _finding("eq29-30", "A_s = A_s0 D^c - A_t0 D^s, A_t = A_t0 D^c + A_s0 D^s (with eqs. 27-28) vs the model's axes", a29,
                 "all devices incl. locked MWs", printed_ids=["eq27", "eq28", "eq29", "eq30"]),
        _finding("eq69-70", "A_s, A_t of the GMW summary (identical to eqs. 29-30) vs the model's axes", a29,
                 "same comparison as eqs. 29-30", printed_ids=["eq69", "eq70"]),
        _finding("eq31-32", "A_s_dot = -A_t diag(delta_dot), A_t_dot = A_s diag(delta_dot) vs d/dt of the model's axes", a31,
                 "model axes differentiated symbolically in delta, times the model's gimbal rates", printed_ids=["eq31", "eq32"]),
        _finding("eq37", "inertial rate of the spin axis (omega + delta_dot a_g) x a_s vs omega x a_s + d a_s/dt|_body (model)", a37,
                 "reading: printed 'delta' read as delta_dot"),
    ]
    return F


def _single_gmw_iter(S, keys=GMWS):
    for key in keys:
        for s in S[key]:
            for d in s.devs:
                if d["kind"] == "gmw":
                    yield s, d


def _ch3_spin_gimbal(S) -> list[Finding]:
    a39, a41, a42, a43 = (Acc() for _ in range(4))
    a47, a51, a52, a54, a55, a56, a58, a59 = (Acc() for _ in range(8))
    lines52 = np.zeros(5)
    lines54 = np.zeros(3)
    cache = {}
    for s, d in _single_gmw_iter(S):
        if id(s) not in cache:
            cache[id(s)] = rhs_blocks(s, s.rhs())
        rb = cache[id(s)]
        gi = [e["j"] for e in s.gim].index(d["j"])
        si = [e["j"] for e in s.spin].index(d["j"])
        m_hswa, m_hga = rb["h_swa"][si], rb["h_ga"][gi]
        w, a_s, a_g, a_t = s.omega, d["a_s"], d["a_g"], d["a_t"]
        dd, ws = d["delta_dot"], d["omega_swr"]
        Iw = ch3.eq_38(d["I_tw"], d["I_sw"], a_s)
        w_wa = ch3.eq_40(ws, a_s, dd, a_g, w)
        a39.add(s, ch3.eq_39(w, dd, a_s, a_g, d["I_tw"], d["I_sw"], w_wa, d["g_w"]), m_hswa)
        a41.add(s, ch3.eq_41(w, a_s, a_t, a_g, dd, d["I_tw"], d["I_sw"], ws, d["g_w"]), m_hswa)
        a42.add(s, ch3.eq_42(w, a_s, a_t, a_g, dd, d["I_tw"], d["g_w"]), m_hswa)
        a43.add(s, ch3.eq_43_44(d["g_w"]), [m_hswa])
        Igd = ch3.eq_53(d["I_sg"], d["I_gg"], d["I_tg"], a_s, a_g, a_t)
        w_ga = ch3.eq_50(dd, a_g, w)
        h_gmw = ch3.eq_49(Iw, w_wa, Igd, w_ga)
        f47, f48 = ch3.eq_47_48(w, a_g, h_gmw, d["g_g"])
        a47.add(s, [f47, f48], [m_hga, m_hga])
        a51.add(s, ch3.eq_51(w, a_s, a_g, ws, dd, Iw, Igd, d["g_g"]), m_hga)
        l52 = ch3.eq_52(w, a_s, a_g, a_t, ws, dd, d["I_tw"], d["I_sw"])
        l54 = ch3.eq_54(w, a_s, a_g, a_t, dd, d["I_sg"], d["I_gg"], d["I_tg"])
        for i, v in enumerate(l52):
            lines52[i] = max(lines52[i], _res(v + l54[-1] + d["g_g"], m_hga))
        for i, v in enumerate(l54):
            lines54[i] = max(lines54[i], _res(l52[-1] + v + d["g_g"], m_hga))
        a52.add(s, [v + l54[-1] + d["g_g"] for v in l52], [m_hga] * 5)
        a54.add(s, [l52[-1] + v + d["g_g"] for v in l54], [m_hga] * 3)
        a55.add(s, ch3.eq_55(d["I_tw"], d["I_tg"], d["I_sw"], d["I_sg"], w, a_s, a_t, ws, d["g_g"]), m_hga)
        a56.add(s, ch3.eq_56(d["I_t"], d["I_s"], a_s, a_t, w, d["I_sw"], ws, d["g_g"]), m_hga)
        a58.add(s, ch3.eq_58(d["I_t"], d["I_sg"], a_s, a_t, w, d["h_swa"], d["g_g"]), m_hga)
    for s in (s for key in GMWS for s in S[key]):
        rb = cache[id(s)]
        g = s.devs
        a59.add(s, ch3.eq_59(_vecs(g, "I_t"), _vecs(g, "I_sg"), _mats(g, "a_s"), _mats(g, "a_t"), s.omega, _vecs(g, "h_swa"),
                             _vecs(g, "g_g")), rb["h_ga"])
    hs = "vs the model's h_swa rate (= dL/dtheta + g_w), model velocities"
    hg = "vs the model's h_ga rate (dL/ddelta + g_g), model velocities"
    return [
        _finding("eq39", "spin-axis momentum rate (eq. 39 with eqs. 37, 38, 40)", a39, hs + "; reading delta -> delta_dot",
                 printed_ids=["eq37", "eq38", "eq39", "eq40"]),
        _finding("eq38", "axisymmetric wheel inertia dyadic I_w (used in eqs. 39, 49, 97)", a39,
                 "checked through eq. 39 (same comparison)"),
        _finding("eq40", "wheel angular velocity omega_wa = omega_swr a_s + delta_dot a_g + omega (used in eqs. 39, 49, 97)", a39,
                 "checked through eq. 39 (same comparison)"),
        _finding("eq41", "spin-axis momentum rate, expanded (eq. 41)", a41, hs),
        _finding("eq42", "spin-axis momentum rate after orthogonality (eq. 42)", a42, hs),
        _finding("eq43-44", "h_swa_dot = g_w (eqs. 43-44)", a43, hs, printed_ids=["eq43", "eq44"]),
        _finding("eq47-50", "h_ga_dot = (omega x a_g) . h_gmw + g_g with h_gmw = I_w omega_wa + I_g omega_ga", a47,
                 hg + "; both forms of eq. 48; reading delta -> delta_dot in eq. 50", printed_ids=["eq47", "eq48", "eq49", "eq50"]),
        _finding("eq51", "h_ga_dot, the 'apparently involved expression' (eq. 51)", a51, hg + "; reading delta -> delta_dot"),
        _finding("eq52", "the five members of the eq. 52 chain (wheel part of eq. 51)", a52,
                 hg + "; each member + final member of eq. 54 + g_g; per-member max residual "
                 + ", ".join(f"{r:.1e}" for r in lines52)),
        _finding("eq53-54", "gimbal inertia dyadic (eq. 53) and the three members of the eq. 54 chain (frame part of eq. 51)", a54,
                 hg + "; final member of eq. 52 + each member + g_g; per-member max residual "
                 + ", ".join(f"{r:.1e}" for r in lines54), printed_ids=["eq53", "eq54"]),
        _finding("eq55", "h_ga_dot = (I_tw + I_tg - I_sw - I_sg) w.a_s a_t.w - I_sw omega_swr w.a_t + g_g", a55, hg),
        _finding("eq56", "h_ga_dot = (I_t - I_s) a_s^T w a_t^T w - I_sw omega_swr a_t^T w + g_g", a56, hg),
        _finding("eq58", "h_ga_dot = ((I_t - I_sg) a_s^T w - h_swa) a_t^T w + g_g", a58, hg + "; h_swa from the state"),
        _finding("eq59", "h_ga_dot for N GMWs, term-by-term product form", a59, hg + "; h_swa from the state",
                 printed_ids=["eq59", "eq60"]),
    ]


def _rates_acc(accs, s, name, printed, model):
    accs.setdefault(name, Acc()).add(s, printed, model)


def _ch3_summaries(S) -> list[Finding]:
    A: dict[str, Acc] = {}
    for key in RIGID:
        for s in S[key]:
            rb = rhs_blocks(s, s.rhs())
            _rates_acc(A, s, "eq18", ch3.eq_18(s.omega, s.pm, s.f_e), rb["p"])
            _rates_acc(A, s, "eq20", ch3.eq_20(s.omega, s.h, s.vel, s.pm, s.g_e), rb["h"])
            _rates_acc(A, s, "eq61-62", ch3.eq_61_62(s.q, s.omega), rb["q"])
            if key == "hub":
                continue
            vb = seed_velocities(s)
            if key in GMWS:
                _rates_acc(A, s, "eq73-75", vb, s.vbar)
            w, v, dd, ws, _ = split_v(s, vb)
            d = s.devs
            A_s, A_g, A_t = _mats(d, "a_s"), _mats(d, "a_g"), _mats(d, "a_t")
            if key in GMWS:
                r = ch3.eq_63_68(s.h, s.pm, _vecs(d, "h_swa"), _vecs(d, "h_ga"), s.q, w, v, A_s, A_t, A_g, _vecs(d, "I_t"),
                                 _vecs(d, "I_sg"), _vecs(d, "I_g"), s.g_e, s.f_e, _vecs(d, "g_w"), _vecs(d, "g_g"))
                for nm_, val, ref in zip(("eq63", "eq64", "eq65", "eq66", "eq67", "eq68"), r,
                                         (rb["h"], rb["p"], rb["h_swa"], rb["h_ga"], rb["delta"], rb["q"])):
                    _rates_acc(A, s, nm_, val, ref)
            elif key == "mw3":
                r = ch3.eq_77_80(s.h, s.pm, s.q, w, v, s.g_e, s.f_e, _vecs(d, "g_w"))
                for nm_, val, ref in zip(("eq77", "eq78", "eq79", "eq80"), r, (rb["h"], rb["p"], rb["h_swa"], rb["q"])):
                    _rates_acc(A, s, nm_, val, ref)
            else:
                r = ch3.eq_85_89(s.h, s.pm, _vecs(d, "h_ga"), s.q, w, v, A_s, A_t, A_g, _vecs(d, "I_t"), _vecs(d, "I_s"),
                                 _vecs(d, "I_g"), _vecs(d, "h_swr"), s.g_e, s.f_e, _vecs(d, "g_g"))
                for nm_, val, ref in zip(("eq85", "eq86", "eq87", "eq88", "eq89"), r,
                                         (rb["h"], rb["p"], rb["h_ga"], rb["delta"], rb["q"])):
                    _rates_acc(A, s, nm_, val, ref)
    # attitude consistency of eq. 61-62: with C(q) of App. A eq. 366, C_dot must be -omega^x C (eq. 354)
    att = 0.0
    for s in (s for key in RIGID for s in S[key]):
        def C(q):
            q0, qv = q[0], q[1:]
            qx = np.array([[0, -qv[2], qv[1]], [qv[2], 0, -qv[0]], [-qv[1], qv[0], 0]])   # complex-safe cross matrix
            return (q0**2 - qv @ qv) * np.eye(3) + 2 * np.outer(qv, qv) - 2 * q0 * qx
        qd = ch3.eq_61_62(s.q, s.omega)
        Cd = _ddt(lambda qq: C(qq), s.q, qd)
        att = max(att, _res(Cd, -skew(s.omega) @ C(s.q)))
    A["eq61-62"].rc = att
    sysd = "seed pipeline: the printed Phi solved for the velocities, then the printed right-hand side, vs NumericModel.rhs"
    desc = {
        "eq18": ("linear momentum rate p_dot = -omega^x p + f_e", "model velocities, random inputs"),
        "eq20": ("angular momentum rate h_dot = -omega^x h - v^x p + g_e", "model velocities, random inputs"),
        "eq61-62": ("quaternion kinematics q_dot = 1/2 G(q) omega",
                    "model velocities, all rigid structures; also C_dot = -omega^x C (eq. 354) for C(q) of eq. 366 along "
                    "eq. 61-62 (complex-step derivative): max {att:.1e}"),
        "eq73-75": ("velocities from pbar_gmw = Phi_gmw vbar_gmw vs the model's velocities", "Phi of eqs. 71-72"),
        "eq63": ("GMW summary: h_dot", sysd), "eq64": ("GMW summary: p_dot", sysd),
        "eq65": ("GMW summary: h_swa_dot = g_w", sysd), "eq66": ("GMW summary: h_ga_dot", sysd),
        "eq67": ("GMW summary: delta_dot = I_g^-1 h_ga - A_g^T omega", sysd), "eq68": ("GMW summary: q_dot", sysd),
        "eq77": ("MW summary: h_dot", sysd + " (Phi of eq. 81)"), "eq78": ("MW summary: p_dot", sysd),
        "eq79": ("MW summary: h_swa_dot = g_w", sysd), "eq80": ("MW summary: q_dot", sysd),
        "eq85": ("CMG summary: h_dot", sysd + " (Phi and offset of eq. 90)"), "eq86": ("CMG summary: p_dot", sysd),
        "eq87": ("CMG summary: h_ga_dot = ((I_t - I_s) A_s^T w - h_swr) * (A_t^T w) + g_g", sysd),
        "eq88": ("CMG summary: delta_dot", sysd), "eq89": ("CMG summary: q_dot", sysd),
    }
    F = []
    desc["eq61-62"] = (desc["eq61-62"][0], desc["eq61-62"][1].format(att=att))
    for fid, (what, det) in desc.items():
        pids = ["eq61", "eq62"] if fid == "eq61-62" else (["eq73", "eq74", "eq75"] if fid == "eq73-75" else None)
        F.append(_finding(fid, what, A[fid], det, printed_ids=pids))
    return F, A


def _sym_rational_frames():
    """Rational orthonormal pairs (a_s0, a_g) for symbolic checks."""
    R1 = sp.Matrix([[2, 2, 1], [-2, 1, 2], [1, -2, 2]]) / 3
    R2 = sp.Matrix([[3, 4, 0], [-4, 3, 0], [0, 0, 5]]) / 5
    R3 = sp.Matrix([[2, -1, 2], [2, 2, -1], [-1, 2, 2]]) / 3
    return [(R1[:, 0], R1[:, 1]), (R2[:, 2], R2[:, 0]), (R3[:, 1], R3[:, 2])]


def _symbolic_phi(model) -> tuple[int, int, float]:
    """simplify(Phi_model - Phi_printed) entry by entry for a rigid one-kind cluster (eqs. 69-72 and
    71, 81 or 90 restated in sympy with the model's *input* symbols).  Returns (n_entries, n_nonzero, secs)."""
    import time

    t0 = time.time()
    P = {v.name: v.symbol for v in model.params}
    I = sp.Matrix(3, 3, lambda i, k: P["I_" + "xyz"[min(i, k)] + "xyz"[max(i, k)]])
    c = sp.Matrix([P["c_x"], P["c_y"], P["c_z"]])
    m = P["m"]
    frames = _sym_rational_frames()
    subs = {}
    J = I.copy()
    cols = []
    kinds = {d.kind for d in model.devices}
    for d, (s0, g) in zip(model.devices, frames):
        for i in range(3):
            subs[d.a_s0[i]] = s0[i]
            subs[d.a_g[i]] = g[i]
        t0v = s0.cross(g)
        a_s = s0 * sp.cos(d.delta) - t0v * sp.sin(d.delta)      # eq. 69
        a_t = t0v * sp.cos(d.delta) + s0 * sp.sin(d.delta)      # eq. 70
        I_s, I_t, I_g = d.I_sw + d.I_sg, d.I_tw + d.I_tg, d.I_gg + d.I_tw
        J += a_t * a_t.T * I_t + a_s * a_s.T * I_s + g * g.T * I_g   # eq. 72
        cols.append((a_s, g, I_g, d.I_sw, d.omega_swr))
    N = len(cols)
    cx = sp.Matrix([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
    if kinds == {"gmw"}:
        n = 6 + 2 * N
    elif kinds == {"mw"}:
        n = 6 + N
    else:
        n = 6 + N
    Phi = sp.zeros(n, n)
    Phi[:3, :3] = J
    Phi[:3, 3:6] = cx
    Phi[3:6, :3] = -cx
    Phi[3:6, 3:6] = m * sp.eye(3)
    off = sp.zeros(n, 1)
    for j, (a_s, g, I_g, I_sw, w_swr) in enumerate(cols):
        if kinds == {"gmw"} or kinds == {"cmg"}:
            Phi[:3, 6 + j] = g * I_g
            Phi[6 + j, :3] = (g * I_g).T
            Phi[6 + j, 6 + j] = I_g
        if kinds == {"gmw"} or kinds == {"mw"}:
            k = 6 + (N if kinds == {"gmw"} else 0) + j
            Phi[:3, k] = a_s * I_sw
            Phi[k, :3] = (a_s * I_sw).T
            Phi[k, k] = I_sw
        if kinds == {"cmg"}:
            off[:3, 0] += a_s * I_sw * w_swr
    D = list(model.Phi.subs(subs) - Phi) + list(model.p0.subs(subs) - off)
    nz = sum(1 for e in D if sp.simplify(sp.expand(e)) != 0)
    return len(D), nz, time.time() - t0


def _ch3_phi_energy(S) -> list[Finding]:
    a71, a72, a81, a90, a84, a97, a102, a104, a105, a106, a108, a116, afd = (Acc() for _ in range(13))
    for key in ("gmw1", "gmw3", "mw3", "cmg3"):
        for s in S[key]:
            Phi_m, p0_m = s.nm.phi(s.x, s.p), s.nm.p0(s.x, s.p)
            Phi, off, src = seed_phi(s)
            a72.add(s, Phi[:3, :3], Phi_m[:3, :3])
            {"71": a71, "81": a81, "90": a90}[src].add(s, np.concatenate([Phi.ravel(), off]), np.concatenate([Phi_m.ravel(), p0_m]))
            if src == "90":
                d = s.devs
                a84.add(s, _mats(d, "a_s") @ ch3.eq_84(_vecs(d, "I_sw"), _vecs(d, "omega_swr")), p0_m[:3])
            d = s.devs
            T_m = s.nm.energy(s.x, s.p)[0]
            args = (s.hub["m"], s.vel, s.omega, s.hub["c"], s.hub["I"], _mats(d, "a_s"), _mats(d, "a_g"), _mats(d, "a_t"))
            dd, ws = _vecs(d, "delta_dot"), _vecs(d, "omega_swr")
            a97.add(s, ch3.eq_97_101(*args, dd, ws, _vecs(d, "I_sw"), _vecs(d, "I_tw"), _vecs(d, "I_sg"), _vecs(d, "I_gg"),
                                     _vecs(d, "I_tg")), T_m)
            a102.add(s, ch3.eq_102_103(*args, dd, ws, _vecs(d, "I_sw"), _vecs(d, "I_s"), _vecs(d, "I_t"), _vecs(d, "I_g")), T_m)
            a104.add(s, ch3.eq_104(s.hub["m"], s.vel, s.omega, s.hub["c"], s.hub["I"], _mats(d, "a_s"), _mats(d, "a_g"),
                                   _mats(d, "a_t"), _vecs(d, "I_s"), _vecs(d, "I_g"), _vecs(d, "I_t"), _vecs(d, "I_sw"), dd, ws), T_m)
            if key in GMWS:
                a105.add(s, ch3.eq_105(s.vbar, Phi), T_m)
            if key != "cmg3":
                _power(s, a106, a108, afd)
    for s in S["hub"]:
        a116.add(s, ch4.eq_116(s.hub["m"], s.vel, s.omega, s.hub["I"], s.hub["c"]), s.nm.energy(s.x, s.p)[0])
        _power(s, a106, a108, afd)

    sym = {}
    for key in ("gmw1", "mw3", "cmg3"):
        model = model_for(key)[0]
        sym[key] = _symbolic_phi(model)
    sym_r = {k: (0.0 if v[1] == 0 else 1.0) for k, v in sym.items()}

    fdd = ("rigid hub/GMW/MW (no CMG: its wheel-holding torque is not an input); vs NumericModel.power, and vs dT/dt "
           f"along NumericModel.rhs by the complex step: max {afd.r:.1e} relative to "
           f"max(|P|, 1e-3 T) (tolerance {FD_TOL:g})")

    def sd(k):
        n, nz, t = sym[k]
        return f"symbolic ({STRUCTURES[k][0]}, rational orthonormal axes, all inertias/angles symbolic): {nz} of {n} entries of Phi_model - Phi_printed (incl. p0) fail simplify(...) == 0"
    return [
        _finding("eq71", "Phi_gmw (eq. 71 with J of eq. 72) vs the model's Phi = d2T/dvbar2", a71,
                 "numeric, all entries; " + sd("gmw1") + "; reading: velocity 'delta' read as delta_dot", extra_r=sym_r["gmw1"]),
        _finding("eq72", "J = I + A_t I_t A_t^T + A_s I_s A_s^T + A_g I_g A_g^T vs the model's Phi_11 (rigid clusters)", a72,
                 "all three kinds"),
        _finding("eq81-82", "Phi_mw (eq. 81, axes fixed at the lock, eq. 82) vs the model's Phi", a81,
                 "numeric; " + sd("mw3") + "; reading: eq. 82's A_s0 = the axes at the locked angle", printed_ids=["eq81", "eq82"],
                 extra_r=sym_r["mw3"]),
        _finding("eq90", "Phi_cmg and the offset A_s h_swr (eq. 90) vs the model's Phi and p0", a90, "numeric; " + sd("cmg3"),
                 extra_r=sym_r["cmg3"]),
        _finding("eq84", "h_swr = I_sw omega_swr, through the CMG offset A_s h_swr vs the model's p0", a84, "h part of p0"),
        _finding("eq97-101", "T of body + GMWs from dyadics and absolute rates (eqs. 97-101) vs the model's T", a97,
                 "GMW/MW/CMG clusters (MW: delta_dot = 0; CMG: omega_swr a parameter); reading: eq. 98's delta -> delta_dot; "
                 "per-device terms summed over the cluster", printed_ids=["eq97", "eq98", "eq99", "eq100", "eq101"]),
        _finding("eq102-103", "T in current axes (eqs. 102-103, summed over devices) vs the model's T", a102, "as eq. 97",
                 printed_ids=["eq102", "eq103"]),
        _finding("eq104", "T in matrix form for N GMWs vs the model's T", a104, "as eq. 97"),
        _finding("eq105", "T = 1/2 vbar^T Phi_gmw vbar vs the model's T", a105, "GMW clusters, printed Phi_gmw"),
        _finding("eq106", "T_dot = f_e^T v + g_e^T w + g_g^T delta_dot + g_w^T omega_swr", a106, fdd,
                 extra_r=(afd.r if afd.r > FD_TOL else None)),
        _finding("eq107-108", "T_dot = gbar^T vbar", a108, fdd, printed_ids=["eq107", "eq108"],
                 extra_r=(afd.r if afd.r > FD_TOL else None)),
        _finding("eq116", "hub kinetic energy T_B vs the model's T (hub only)", a116, "rigid hub without devices or appendages"),
    ]


def _ddt(fun, x, f):
    """d/dt fun(x(t)) along xdot = f, exact to rounding (the complex step, flexmex.derive.check.calculus)."""
    return complex_step(fun, x, f)


FD_TOL = 1e-9   # d/dt by the complex step (exact to rounding): the rate's own tolerance


def _power(s, a106, a108, fd):
    g = s.gim
    sp_ = s.spin
    P = ch3.eq_106(s.f_e, s.vel, s.g_e, s.omega, _vecs(g, "g_g"), _vecs(g, "delta_dot"), _vecs(sp_, "g_w"), _vecs(sp_, "omega_swr"))
    P2 = ch3.eq_107_108(s.g_e, s.f_e, _vecs(g, "g_g"), _vecs(sp_, "g_w"), s.vbar[:6 + len(g) + len(sp_)])
    Pm = s.nm.power(s.x, s.u, s.p)
    a106.add(s, P, Pm)
    a108.add(s, P2, Pm)
    E = sum(s.nm.energy(s.x, s.p))
    dE = _ddt(lambda y: sum(s.nm.energy(y, s.p)), s.x, s.rhs())
    fd.add(s, P, dE, scale=1e-3 * abs(E))


# =============================================================================================
# Chapter 4
# =============================================================================================
def _corrected_121(vel, omega, b, r0, n, rho, l, v, vdot):
    """Eq. 121 with the fifth term int (v_dot/l) v^T n^x r0 dm."""
    wrong = ch4.eq_121(vel, omega, b, r0, n, rho, l, v, vdot)
    t5p = ch4.integrate(lambda x: rho * vdot(x) / l, l) * (np.asarray(vel) @ np.asarray(r0))
    t5c = ch4.integrate(lambda x: rho * vdot(x) / l, l) * (np.asarray(vel) @ skew(n) @ np.asarray(r0))
    return wrong - t5p + t5c


def _ch4_energies(S) -> list[Finding]:
    A = {k: Acc() for k in ("117", "120", "121", "122", "123", "124", "125", "126", "127", "139", "169", "174", "175", "199",
                            "200", "121t5")}
    for key in APPS:
        for s in S[key]:
            nm, x, p = s.nm, s.x, s.p
            T_m, V_m = nm.energy(x, p)
            TB = ch4.eq_116(s.hub["m"], s.vel, s.omega, s.hub["I"], s.hub["c"])
            A["117"].add(s, sum(ch4.eq_117(a["EI"], a["l"], a["vdd"]) for a in s.apps), V_m)
            A["174"].add(s, sum(ch4.eq_174(a["K"], a["nu"]) for a in s.apps), V_m)
            A["120"].add(s, TB + sum(ch4.eq_120(s.vel, s.omega, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"], a["vdot"])
                                     for a in s.apps), T_m)
            A["121"].add(s, TB + sum(ch4.eq_121(s.vel, s.omega, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"], a["vdot"])
                                     for a in s.apps), T_m,
                         corrected=TB + sum(_corrected_121(s.vel, s.omega, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"],
                                                           a["vdot"]) for a in s.apps))
            T126 = T169 = T169c = TB
            for a in s.apps:
                aa = ch4.eq_129_133(s.omega, s.vel, a["b"], a["r0"], a["n"])
                rigid = ch4.eq_126(a["m_beam"], s.vel, s.omega, a["I_b0"], a["c_b0"], 0.0)
                T126 += rigid + ch4.eq_127(aa, a["rho"], a["l"], a["v"], a["vdot"])
                T169 += rigid + ch4.eq_169(aa, a["m1"], a["m2"], a["M3"], a["nu"], a["mu"])
                T169c += rigid + ch4.eq_169(aa, a["m1"], a["m2"], a["M3"], a["nu"], a["mu"]) + \
                    0.5 * (a["l"] ** 2 - 1) * a["mu"] @ a["M3"] @ a["mu"]
            A["126"].add(s, T126, T_m)
            A["127"].add(s, T126 - TB - sum(ch4.eq_126(a["m_beam"], s.vel, s.omega, a["I_b0"], a["c_b0"], 0.0) for a in s.apps),
                         T_m - TB - sum(ch4.eq_126(a["m_beam"], s.vel, s.omega, a["I_b0"], a["c_b0"], 0.0) for a in s.apps),
                         scale=1e-12 * abs(T_m))
            A["169"].add(s, T169, T_m, corrected=T169c)
            beams = [dict(a) for a in s.apps]
            A["139"].add(s, ch4.eq_139(s.sys["m"], s.sys["I"], s.sys["c"], s.vel, s.omega, beams), T_m - V_m)
            A["175"].add(s, ch4.eq_175(s.sys["m"], s.sys["I"], s.sys["c"], s.vel, s.omega, s.apps), T_m - V_m)
            Phi = ch4.eq_184_194_phi(s.sys["I"], s.sys["c"], s.sys["m"], s.apps)
            A["199"].add(s, ch4.eq_199(s.vbar, Phi), T_m)
            pbar = nm._call(nm._pbar, x, p=p)
            A["200"].add(s, ch4.eq_200(s.vbar, pbar), T_m)
            # isolating terms of the model's T by its velocity blocks (T is quadratic in vbar)
            z3 = np.zeros(3)
            Tk = nm.kinetic_from_velocities

            def T(omega, vel, mus, nu0=False):
                xx, vb = with_velocities(s, omega, vel, mus, nu0)
                return Tk(xx, vb, p)
            w, v = s.omega, s.vel
            hubw = 0.5 * w @ s.hub["I"] @ w
            # eq 122: rotation of the undeformed beams
            lhs122 = sum(ch4.eq_122(w, a["b"], a["r0"], a["rho"], a["l"])[0] for a in s.apps)
            rhs122 = sum(ch4.eq_122(w, a["b"], a["r0"], a["rho"], a["l"])[1] for a in s.apps)
            A["122"].add(s, [lhs122, rhs122], [T(w, z3, 0.0, True) - hubw] * 2)
            A["123"].add(s, sum(ch4.eq_123(w, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"])[1] for a in s.apps),
                         T(w, z3, 0.0) - hubw)
            cross_wv = T(w, v, 0.0) - T(w, z3, 0.0) - T(z3, v, 0.0)
            hub_wv = v @ np.cross(w, s.hub["c"])
            p124 = hub_wv + sum(ch4.eq_124(v, w, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"])[1] for a in s.apps)
            c124 = hub_wv + sum(v @ skew(w) @ a["c_b0"] + v @ skew(w) @ skew(a["n"]) @ a["r0"]
                                * ch4.integrate(lambda xx, a=a: a["rho"] * a["v"](xx) / a["l"], a["l"]) for a in s.apps)
            A["124"].add(s, p124, cross_wv, corrected=c124, scale=1e-12 * abs(T_m))
            cross_vmu = T(z3, v, 1.0) - T(z3, v, 0.0) - T(z3, z3, 1.0)
            t5 = [ch4.integrate(lambda xx, a=a: a["rho"] * a["vdot"](xx) / a["l"], a["l"]) for a in s.apps]
            A["121t5"].add(s, sum(t * (v @ a["r0"]) for t, a in zip(t5, s.apps)), cross_vmu,
                           corrected=sum(t * (v @ skew(a["n"]) @ a["r0"]) for t, a in zip(t5, s.apps)), scale=1e-12 * abs(T_m))
            cross_wmu = T(w, z3, 1.0) - T(w, z3, 0.0) - T(z3, z3, 1.0)
            A["125"].add(s, sum(ch4.eq_125(w, a["b"], a["r0"], a["n"], a["rho"], a["l"], a["v"], a["vdot"])[1] for a in s.apps),
                         cross_wmu, scale=1e-12 * abs(T_m))
    F = [
        _finding("eq117", "beam strain energy 1/2 int EI v''^2 dx vs the model's V", A["117"], "assumed-mode fields, quadrature"),
        _finding("eq118-120", "T of hub + beams from the beam velocity field (eqs. 118-120) vs the model's T", A["120"],
                 "eq. 116 + sum of eq. 120 by quadrature on assumed-mode fields", printed_ids=["eq118", "eq119", "eq120"]),
        _finding("eq121", "expanded beam kinetic energy (eq. 121) vs the model's T", A["121"],
                 "eq. 116 + sum of eq. 121 (quadrature); reading r0^T n -> r0^T n^x in the last term; the fifth term "
                 "int (v_dot/l) v^T r0 dm is kept as printed: the v-mu cross term of T needs v^T n^x r0 (the velocity of "
                 "deflection is v_dot n^x r0 / l, eq. 119); that term alone vs the v-mu cross term of the model's T "
                 f"(T(0,v,mu) - T(0,v,0) - T(0,0,mu)): printed residual {A['121t5'].r:.1e}, with n^x {A['121t5'].rc:.1e}"),
        _finding("eq122", "rotational energy of the undeformed beam 1/2 w^T I_b0 w", A["122"],
                 "both members vs T_model(w, v=0, mu=0, nu=0) - 1/2 w^T I_hub w"),
        _finding("eq123", "rotational energy of the deformed beam (eq. 123)", A["123"],
                 "vs T_model(w, v=0, mu=0) - 1/2 w^T I_hub w at the sample's nu"),
        _finding("eq124", "v-omega cross term int v^T w^x r dm (eq. 124)", A["124"],
                 "vs the w-v cross term of the model's T (T(w,v) - T(w,0) - T(0,v), mu = 0) minus the hub's v^T w^x c; "
                 "c_b0 is 'the first moment of inertia of the undeformed beam' = int r dm (text), as in eq. 126"),
        _finding("eq125", "omega-mu cross term (eq. 125)", A["125"], "vs the w-mu cross term of the model's T (v = 0)"),
        _finding("eq126", "T_beam = rigid terms + T_flex (eq. 126 with eq. 127)", A["126"],
                 "eq. 116 + sum of eq. 126, T_flex from eq. 127 (quadrature) with a_i of eqs. 129-133"),
        _finding("eq127", "T_flex in integral form (eq. 127, with dm = rho dx, eq. 128)", A["127"],
                 "vs the model's T minus hub and rigid-beam terms", printed_ids=["eq127", "eq128"]),
        _finding("eq169", "assumed-modes T_flex (eq. 169) vs the model's T", A["169"],
                 "eq. 116 + rigid beam terms of eq. 126 + eq. 169; the modal kinetic term 1/2 int rho v_dot^2 dx = "
                 "1/2 mu^T (l^2 M3) mu with M3 = (1/l^2) int rho psi psi^T (eq. 172), as eqs. 175, 177, 194 print it",
                 corrected=r"T_{flex} = a_1 \mathbf{m}_1^T \boldsymbol{\nu} + a_2 \mathbf{m}_2^T \boldsymbol{\nu} + a_3 \boldsymbol{\nu}^T \mathbf{M}_3 \boldsymbol{\nu} + a_4 \mathbf{m}_1^T \dot{\boldsymbol{\nu}} + a_5 \mathbf{m}_2^T \dot{\boldsymbol{\nu}} + \frac{l^2}{2} \dot{\boldsymbol{\nu}}^T \mathbf{M}_3 \dot{\boldsymbol{\nu}}"),
        _finding("eq174", "V_flex = 1/2 nu^T K nu vs the model's V", A["174"], "K = (EI/l^3) Khat"),
        _finding("eq139-141", "total Lagrangian in hybrid form (eqs. 139-141, L_B = 0) vs the model's T - V", A["139"],
                 "quadrature on assumed-mode fields, a_i of eqs. 129-133, one integral per appendage",
                 printed_ids=["eq139", "eq140", "eq141"]),
        _finding("eq175", "assumed-modes Lagrangian L_asm vs the model's T - V", A["175"], "flexure terms summed over appendages"),
        _finding("eq199", "T = 1/2 vbar^T Phi vbar with the printed Phi (184-194)", A["199"], "appendage structures"),
        _finding("eq200", "T = 1/2 vbar^T pbar vs the model's T", A["200"], "model momenta and velocities"),
    ]
    # corrected forms for the disagreements
    for f_ in list(F):
        if f_.id == "eq121" and f_.status == "disagrees":
            F[F.index(f_)] = _with_corrected(f_, r"T_{beam} = \frac{1}{2} m_{beam} \mathbf{v}^T \mathbf{v} + \frac{1}{2} \int_0^l (\boldsymbol{\omega}^\times \mathbf{r})^T (\boldsymbol{\omega}^\times \mathbf{r}) dm + \frac{1}{2} \int_0^l \dot{v}^2 dm + \int_0^l \mathbf{v}^T \boldsymbol{\omega}^\times \mathbf{r} dm + \int_0^l \frac{\dot{v}}{l} \mathbf{v}^T \hat{\mathbf{n}}^\times \mathbf{r}_0 dm - \int_0^l \frac{\dot{v}}{l} \mathbf{r}_0^T \hat{\mathbf{n}}^\times \boldsymbol{\omega}^\times \mathbf{r} dm")
        if f_.id == "eq124" and f_.status == "disagrees":
            F[F.index(f_)] = _with_corrected(f_, r"\int_0^l \mathbf{v}^\top \boldsymbol{\omega}^\times \mathbf{r} dm = \mathbf{v}^\top \boldsymbol{\omega}^\times \mathbf{c}_{b0} + \mathbf{v}^\top \boldsymbol{\omega}^\times \hat{\mathbf{n}}^\times \mathbf{r}_0 \int_0^l \frac{v}{l} dm, \quad \mathbf{c}_{b0} = \int_0^l \left(\mathbf{b} + \frac{x}{l}\mathbf{r}_0\right) dm")
    return F


def _with_corrected(f: Finding, tex: str) -> Finding:
    from dataclasses import replace

    return replace(f, corrected=tex)


NU_PROBE = 30.0        # size of the modal probe in _model_a, in beam lengths (T is exactly quadratic in nu)


def _model_a(s: Sample, a_idx: int, omega, vel):
    """The model's a-coefficients for appendage a_idx at (omega, v), read off its T:
    dT/dnu at nu = mu = 0 gives a1 m1 + a2 m2; dT/dmu at mu = 0 gives a4 m1 + a5 m2 (least squares on
    the modal integrals, >= 2 modes); the nu-quadratic part of T gives a3 nu^T M3 nu.
    Returns (a1..a5, least-squares consistency residual)."""
    ap = s.apps[a_idx]
    nm, p = s.nm, s.p
    x0, vb0 = with_velocities(s, omega, vel, 0.0, nu_zero=True)
    ng, ns = len(s.gim), len(s.spin)
    qoff = sum(a["modes"] for a in s.apps[:a_idx])
    g_nu = nm.Q_nu(x0, vb0, p)[qoff:qoff + ap["modes"]]          # dT/dnu at nu = 0 (V'(0) = 0)
    hnu = nm.momenta_from_velocities(x0, vb0, p)[6 + ng + ns + qoff:6 + ng + ns + qoff + ap["modes"]]
    M = np.column_stack([ap["m1"], ap["m2"]])
    a12, *_ = np.linalg.lstsq(M, g_nu, rcond=None)
    a45, *_ = np.linalg.lstsq(M, hnu, rcond=None)
    lsr = max(_res(M @ a12, g_nu), _res(M @ a45, hnu))
    # nu-quadratic part: T(+nu) + T(-nu) - 2 T(0) = 2 a3 nu^T M3 nu, only this appendage deflected.  T is
    # exactly quadratic in nu, so the probe's size is free: |nu| ~ NU_PROBE l makes the quadratic part
    # dominate T(0) and keeps the cancellation's rounding far below the tolerance
    nu = np.linspace(1.0, 0.5, ap["modes"]) * ap["l"] * NU_PROBE

    def T_at(scale):
        xx = x0.copy()
        for i in range(ap["modes"]):
            xx[nm.index(f"nu_{ap['k']}_{i + 1}")] = scale * nu[i]
        return nm.kinetic_from_velocities(xx, vb0, p)
    a3 = (T_at(1.0) + T_at(-1.0) - 2 * T_at(0.0)) / (2 * nu @ ap["M3"] @ nu)
    return np.array([a12[0], a12[1], a3, a45[0], a45[1]]), lsr


def _ch4_coefficients(S) -> list[Finding]:
    A = {i: Acc() for i in range(129, 139)}
    G = {k: Acc() for k in ("a1w", "a2w", "a3w", "a4w", "a5w", "a1v", "a2v", "a3v", "a4v", "a5v")}
    mutual = np.zeros(5)
    gint = 0.0
    lsr = 0.0
    for key in ("app3", "app12", "gmwapp", "mixed"):
        for s in S[key]:
            for ia, ap in enumerate(s.apps):
                if ap["modes"] < 2:
                    continue
                am, r_ls = _model_a(s, ia, s.omega, s.vel)
                lsr = max(lsr, r_ls)
                pa = ch4.eq_129_133(s.omega, s.vel, ap["b"], ap["r0"], ap["n"])
                pb = ch4.eq_134_138(s.omega, s.vel, ap["b"], ap["r0"], ap["n"])
                # residuals relative to the size of the coefficients' terms, (|omega|^2 + |v|^2) l^2: a_2 is a
                # small difference of such terms at some samples, and relative to itself its rounding sat
                # within 100x of the tolerance (the two printed forms 130 and 135 differed by 1e-11)
                scale = (np.linalg.norm(s.omega) ** 2 + np.linalg.norm(s.vel) ** 2) * ap["l"] ** 2
                for i in range(5):
                    A[129 + i].add(s, pa[i], am[i], scale=scale)
                    A[134 + i].add(s, pb[i], am[i], scale=scale)
                    mutual[i] = max(mutual[i], _res(pa[i], pb[i], scale))
                # gradients: central differences of the model's a_i (exact for quadratics)
                gp = ch4.eq_145_156(s.omega, s.vel, ap["b"], ap["r0"], ap["n"])
                hstep = 0.5
                gw = np.zeros((5, 3))
                gv = np.zeros((5, 3))
                gw_p = np.zeros((5, 3))
                for k in range(3):
                    e = np.zeros(3)
                    e[k] = hstep
                    gw[:, k] = (_model_a(s, ia, s.omega + e, s.vel)[0] - _model_a(s, ia, s.omega - e, s.vel)[0]) / (2 * hstep)
                    gv[:, k] = (_model_a(s, ia, s.omega, s.vel + e)[0] - _model_a(s, ia, s.omega, s.vel - e)[0]) / (2 * hstep)
                    gw_p[:, k] = (np.array(ch4.eq_129_133(s.omega + e, s.vel, ap["b"], ap["r0"], ap["n"]))
                                  - np.array(ch4.eq_129_133(s.omega - e, s.vel, ap["b"], ap["r0"], ap["n"]))) / (2 * hstep)
                # scale of the comparison: the largest gradient at this sample (the printed zeros of eqs.
                # 153, 154, 156 are compared against it, not against their own round-off)
                gsc = max(float(np.max(np.abs(gw))), float(np.max(np.abs(gv))))
                for i in range(5):
                    G[f"a{i + 1}w"].add(s, gp[f"a{i + 1}w"], gw[i], scale=gsc)
                    G[f"a{i + 1}v"].add(s, gp[f"a{i + 1}v"], gv[i], scale=gsc)
                    gint = max(gint, _res(gp[f"a{i + 1}w"], gw_p[i], gsc))
    names = ["a_1", "a_2", "a_3", "a_4", "a_5"]
    F = []
    for i in range(5):
        md = (f"model a-coefficient read off the model's T (least-squares consistency {lsr:.1e}); "
              f"eqs. {129 + i} and {134 + i} differ from each other by at most {mutual[i]:.1e}")
        F.append(_finding(f"eq{129 + i}", f"{names[i]} in the form of eq. {129 + i} vs the model", A[129 + i], md))
        F.append(_finding(f"eq{134 + i}", f"{names[i]} in the form of eq. {134 + i} vs the model", A[134 + i], md))
    F.sort(key=lambda f: int(f.id[2:]))
    gids = {"a1w": 147, "a2w": 148, "a3w": 149, "a4w": 150, "a5w": 151, "a1v": 152, "a2v": 153, "a3v": 154, "a4v": 155,
            "a5v": 156}
    for k, eqn in gids.items():
        F.append(_finding(f"eq{eqn}", f"gradient {k[:2]},{'omega' if k[2] == 'w' else 'v'} vs the gradient of the model's a-coefficient",
                          G[k], f"central differences of the model's a_i (exact for quadratics); printed gradients vs "
                          f"gradients of printed eq. 129-133: max {gint:.1e}"))
    return F


def _ch4_dynamics(S) -> list[Finding]:
    A = {k: Acc() for k in ("143", "144", "157", "158", "159", "176", "177", "178", "179", "180", "181", "184", "186", "187",
                            "188", "189", "190", "191", "194", "195", "196", "197", "198", "spd")}
    for key in APPS:
        for s in S[key]:
            nm, x, p = s.nm, s.x, s.p
            xd = s.rhs()
            rb = rhs_blocks(s, xd)
            hnu_m = np.concatenate([a["h_nu"] for a in s.apps])
            hnud_m = np.concatenate(rb["h_nu"])
            # quasi-coordinate equations 143-144 with the model's momenta
            pd, hd = ch4.eq_143_144(s.pm, s.h, s.omega, s.vel, s.f_e, s.g_e)
            A["143"].add(s, pd, rb["p"])
            hd_c = s.g_e - skew(s.omega) @ s.h - skew(s.vel) @ s.pm
            A["144"].add(s, hd, rb["h"], corrected=hd_c)
            # hybrid equations 157-159 on assumed-mode fields
            beams = [dict(a) for a in s.apps]
            pb, hb = ch4.eq_157_158(s.sys["m"], s.sys["c"], s.sys["I"], s.omega, s.vel, beams)
            pdb, hdb = ch4.eq_157_158_rates(pb, hb, s.omega, s.vel, s.f_e, s.g_e)
            A["157"].add(s, np.concatenate([pb, pdb]), np.concatenate([s.pm, rb["p"]]))
            A["158"].add(s, np.concatenate([hb, hdb]), np.concatenate([s.h, rb["h"]]))
            Pp, Fp = [], []
            for a in s.apps:
                aa = ch4.eq_129_133(s.omega, s.vel, a["b"], a["r0"], a["n"])
                Pp.append(ch4.integrate(lambda xx, a=a, aa=aa: a["psi"](xx) * ch4.eq_159(xx, aa, a["rho"], a["l"], a["v"], a["vdot"],
                                                                                         a["stiff4"])[0], a["l"]))
                Fp.append(ch4.integrate(lambda xx, a=a, aa=aa: a["psi"](xx) * ch4.eq_159(xx, aa, a["rho"], a["l"], a["v"], a["vdot"],
                                                                                         a["stiff4"])[1], a["l"]))
            A["159"].add(s, np.concatenate(Pp + Fp), np.concatenate([hnu_m, hnud_m]))
            # assumed modes 176-183
            vb = s.vbar
            Qnu = nm.Q_nu(x, vb, p)
            p176 = np.concatenate([ch4.eq_176(ch4.eq_129_133(s.omega, s.vel, a["b"], a["r0"], a["n"]), a["m1"], a["m2"], a["M3"],
                                              a["K"], a["nu"]) for a in s.apps])
            A["176"].add(s, p176, Qnu)
            p177 = np.concatenate([ch4.eq_177(ch4.eq_129_133(s.omega, s.vel, a["b"], a["r0"], a["n"]), a["m1"], a["m2"], a["M3"],
                                              a["l"], a["mu"]) for a in s.apps])
            A["177"].add(s, p177, hnu_m)
            pp, hh, hn, hnd = ch4.eq_178_180(s.sys["m"], s.sys["c"], s.sys["I"], s.omega, s.vel, s.apps)
            p178, h179 = ch4.eq_157_158_rates(pp, hh, s.omega, s.vel, s.f_e, s.g_e)
            A["178"].add(s, np.concatenate([pp, p178]), np.concatenate([s.pm, rb["p"]]))
            A["179"].add(s, np.concatenate([hh, h179]), np.concatenate([s.h, rb["h"]]))
            A["180"].add(s, np.concatenate(hn + hnd), np.concatenate([hnu_m, hnud_m]))
            # 181-182: gradients of the printed L_asm (quadratic in the velocities: central differences exact)
            gradw, gradv = np.zeros(3), np.zeros(3)
            for k in range(3):
                e = np.zeros(3)
                e[k] = 0.5
                L = lambda w_, v_: ch4.eq_175(s.sys["m"], s.sys["I"], s.sys["c"], v_, w_, s.apps)  # noqa: E731
                gradw[k] = (L(s.omega + e, s.vel) - L(s.omega - e, s.vel)) / 1.0
                gradv[k] = (L(s.omega, s.vel + e) - L(s.omega, s.vel - e)) / 1.0
            A["181"].add(s, np.concatenate([gradw, gradv]), np.concatenate([s.h, s.pm]))
            # Phi blocks 184-194
            Phi = ch4.eq_184_194_phi(s.sys["I"], s.sys["c"], s.sys["m"], s.apps)
            Pm = nm.phi(x, p)
            A["184"].add(s, Phi, Pm)
            A["186"].add(s, Phi[:3, :3], Pm[:3, :3])
            A["187"].add(s, Phi[:3, 3:6], Pm[:3, 3:6])
            A["188"].add(s, Phi[:3, 6:], Pm[:3, 6:])
            A["189"].add(s, np.concatenate([Phi[3:6, :3].ravel(), Phi[6:, :3].ravel(), Phi[6:, 3:6].ravel()]),
                         np.concatenate([Pm[:3, 3:6].T.ravel(), Pm[:3, 6:].T.ravel(), Pm[3:6, 6:].T.ravel()]))
            A["190"].add(s, Phi[3:6, 3:6], Pm[3:6, 3:6])
            A["191"].add(s, Phi[3:6, 6:], Pm[3:6, 6:])
            A["194"].add(s, Phi[6:, 6:], Pm[6:, 6:])
            ev = np.linalg.eigvalsh(0.5 * (Pm + Pm.T))
            A["spd"].add(s, [float(np.min(ev) > 0), _res(Pm, Pm.T)], [1.0, 0.0])
            # 195-198: seed pipeline, no loads (as printed)
            u0 = np.zeros_like(s.u)
            rb0 = rhs_blocks(s, s.rhs(u0))
            vbs = seed_velocities(s)
            w, v, _, _, mus = split_v(s, vbs)
            apps_s = []
            off = 0
            for a in s.apps:
                b = dict(a)
                b["mu"] = mus[off:off + a["modes"]]
                off += a["modes"]
                apps_s.append(b)
            hdot, pdot, hnd_s, nud_s = ch4.eq_195_198(s.h, s.pm, w, v, apps_s)
            A["195"].add(s, hdot, rb0["h"])
            A["196"].add(s, pdot, rb0["p"])
            A["197"].add(s, np.concatenate(hnd_s), np.concatenate(rb0["h_nu"]))
            A["198"].add(s, np.concatenate(nud_s), np.concatenate(rb0["nu"]))
    hyb = "hybrid form evaluated on the assumed-mode fields v = psi^T nu (quadrature)"
    F = [
        _finding("eq143", "quasi-coordinate Lagrange equation for v: d/dt(dL/dv) + w^x dL/dv = f_e", A["143"],
                 "rate implied for the model's p vs the model's p_dot"),
        _finding("eq144", "quasi-coordinate Lagrange equation for omega, as printed (v^x dL/domega)", A["144"],
                 "rate implied for the model's h vs the model's h_dot; the printed third term v^x (dL/domega) must be "
                 "v^x (dL/dv) = v^x p (cf. eqs. 20, 63, 158, 179 and App. A eq. 382)",
                 corrected=r"\frac{d}{dt} \left( \frac{\partial L}{\partial \boldsymbol{\omega}} \right) + \boldsymbol{\omega}^\times \left( \frac{\partial L}{\partial \boldsymbol{\omega}} \right) + \mathbf{v}^\times \left( \frac{\partial L}{\partial \mathbf{v}} \right) = \mathbf{g}_e"),
        _finding("eq157", "hybrid linear-momentum equation: bracketed p and its implied rate", A["157"],
                 hyb + "; gradients of eqs. 152-156"),
        _finding("eq158", "hybrid angular-momentum equation: bracketed h and its implied rate", A["158"],
                 hyb + "; gradients of eqs. 147-151"),
        _finding("eq159", "hybrid beam equation, Galerkin-projected on the mode shapes", A["159"],
                 hyb + "; int psi_i (rho a4/l + rho a5 x/l^2 + rho v_dot) dx vs the model's h_nu and int psi_i (force) dx vs "
                 "the model's h_nu_dot; d2/dx2(EI v'') = EI (beta_i/l)^4 psi_i nu_i for the clamped-free shapes"),
        _finding("eq176", "dL_asm/dnu = a1 m1 + a2 m2 + 2 a3 M3 nu - K nu vs the model's dL/dnu", A["176"], "model velocities"),
        _finding("eq177", "h_nu = dL_asm/dnu_dot = a4 m1 + a5 m2 + l^2 M3 nu_dot vs the model's h_nu state", A["177"],
                 "model velocities", printed_ids=["eq177", "eq183"]),
        _finding("eq183", "generalized flexure momentum h_nu (eq. 183, identical to eq. 177)", A["177"], "same comparison as eq. 177"),
        _finding("eq178", "assumed-modes linear-momentum equation: bracketed p and implied rate", A["178"], "model velocities"),
        _finding("eq179", "assumed-modes angular-momentum equation: bracketed h and implied rate", A["179"], "model velocities"),
        _finding("eq180", "assumed-modes modal equation: bracketed h_nu and the rate a1 m1 + ... - K nu", A["180"],
                 "model velocities; rate vs the model's h_nu_dot"),
        _finding("eq181-182", "h = dL/domega, p = dL/dv with L = L_asm of eq. 175", A["181"],
                 "central differences of the printed L_asm (exact, quadratic) vs the model's h, p",
                 printed_ids=["eq181", "eq182"]),
        _finding("eq184-194", "Phi for hub + appendages (eqs. 184-194) vs the model's Phi", A["184"],
                 "all blocks; reading nu M3 nu -> nu^T M3 nu", printed_ids=["eq184", "eq185"]),
        _finding("eq186", "Phi_11 (deformed second moment) vs the model", A["186"], "reading nu M3 nu -> nu^T M3 nu"),
        _finding("eq187", "Phi_12 vs the model", A["187"], ""),
        _finding("eq188", "Phi_13 vs the model", A["188"], ""),
        _finding("eq189-193", "Phi_21, Phi_31, Phi_32 = transposes (eqs. 189, 192, 193) vs the model", A["189"], "",
                 printed_ids=["eq189", "eq192", "eq193"]),
        _finding("eq190", "Phi_22 = m_sys 1 vs the model", A["190"], ""),
        _finding("eq191", "Phi_23 vs the model", A["191"], ""),
        _finding("eq194", "Phi_33 = l^2 M3 vs the model", A["194"], ""),
        _finding("claim-eq184-spd", "'the symmetric positive definite matrix Phi' (text before eq. 186)", A["spd"],
                 "symmetry and smallest eigenvalue of the model's Phi", kind="claim", printed_ids=[]),
        _finding("eq195", "appendage summary: h_dot = -w^x h - v^x p (no loads)", A["195"],
                 "seed pipeline (printed Phi of 184-194 solved), inputs zero as printed"),
        _finding("eq196", "appendage summary: p_dot = -w^x p", A["196"], "seed pipeline, inputs zero"),
        _finding("eq197", "appendage summary: h_nu_dot", A["197"], "seed pipeline, inputs zero"),
        _finding("eq198", "appendage summary: nu_dot = mu", A["198"], "seed pipeline, inputs zero"),
    ]
    return F


def _ch4_full(S) -> list[Finding]:
    A = {k: Acc() for k in ("201", "202", "203", "204", "205", "206", "207", "208", "209", "209v", "199s", "87m")}
    for key in ("gmwapp", "mixed"):
        for s in S[key]:
            rb = rhs_blocks(s, s.rhs())
            Phi, off, _ = seed_phi(s)
            A["209"].add(s, np.concatenate([Phi.ravel(), off]), np.concatenate([s.nm.phi(s.x, s.p).ravel(), s.nm.p0(s.x, s.p)]))
            vbs = seed_velocities(s)
            A["209v"].add(s, vbs, s.vbar)
            w, v, dd, ws, mus = split_v(s, vbs)
            gmw = [d for d in s.devs if d["kind"] == "gmw"]
            cmg = [d for d in s.devs if d["kind"] == "cmg"]
            apps_s, o = [], 0
            for a in s.apps:
                b = dict(a)
                b["mu"] = mus[o:o + a["modes"]]
                o += a["modes"]
                apps_s.append(b)
            spin = s.spin
            gim = s.gim
            sw = {d["j"]: d for d in spin}
            hswa_g = np.array([sw[d["j"]]["h_swa"] for d in gmw])
            r = ch4.eq_201_208(s.h, s.pm, hswa_g, _vecs(gmw, "h_ga"), s.q, w, v, _mats(gmw, "a_s"),
                               _mats(gmw, "a_t"), _mats(gmw, "a_g"), _vecs(gmw, "I_t"), _vecs(gmw, "I_sg"), _vecs(gmw, "I_g"),
                               s.g_e, s.f_e, _vecs(spin, "g_w"), _vecs(gmw, "g_g"), apps_s)
            h_dot, p_dot, hswa_dot, hga_dot, ddot, hnd, nud, qd = r
            gidx = {d["j"]: i for i, d in enumerate(gim)}
            A["201"].add(s, h_dot, rb["h"])
            A["202"].add(s, p_dot, rb["p"])
            A["203"].add(s, hswa_dot, rb["h_swa"])
            hga_g = ch3.eq_59(_vecs(gmw, "I_t"), _vecs(gmw, "I_sg"), _mats(gmw, "a_s"), _mats(gmw, "a_t"), w, hswa_g,
                              _vecs(gmw, "g_g"))
            A["204"].add(s, hga_g, np.array([rb["h_ga"][gidx[d["j"]]] for d in gmw]))
            # delta_dot (eq. 205) for every gimballed device
            A["205"].add(s, _vecs(gim, "h_ga") / _vecs(gim, "I_g") - _mats(gim, "a_g").T @ w, rb["delta"])
            A["206"].add(s, np.concatenate(hnd), np.concatenate(rb["h_nu"]))
            A["207"].add(s, np.concatenate(nud), np.concatenate(rb["nu"]))
            A["208"].add(s, qd, rb["q"])
            if cmg:
                cg = ch3.eq_85_89(s.h, s.pm, _vecs(cmg, "h_ga"), s.q, w, v, _mats(cmg, "a_s"), _mats(cmg, "a_t"),
                                  _mats(cmg, "a_g"), _vecs(cmg, "I_t"), _vecs(cmg, "I_s"), _vecs(cmg, "I_g"), _vecs(cmg, "h_swr"),
                                  s.g_e, s.f_e, _vecs(cmg, "g_g"))[2]
                A["87m"].add(s, cg, np.array([rb["h_ga"][gidx[d["j"]]] for d in cmg]))
            if not cmg:
                A["199s"].add(s, ch4.eq_199(s.vbar, Phi), s.nm.energy(s.x, s.p)[0])
    pipe = ("seed pipeline with the assembled Phi_sys (eq. 209) solved for the velocities; GMW + appendages and a mixed "
            "GMW/MW/CMG cluster + appendages (per device kind: MW no gimbal rows, CMG eq. 87 and offset of eq. 90)")
    F = [
        _finding("eq201", "full system: h_dot", A["201"], pipe),
        _finding("eq202", "full system: p_dot", A["202"], pipe),
        _finding("eq203", "full system: h_swa_dot = g_w", A["203"], pipe),
        _finding("eq204", "full system: h_ga_dot of the GMWs", A["204"], pipe),
        _finding("eq205", "full system: delta_dot = I_g^-1 h_ga - A_g^T w", A["205"], pipe),
        _finding("eq206", "full system: h_nu_dot", A["206"], pipe),
        _finding("eq207", "full system: nu_dot = mu", A["207"], pipe),
        _finding("eq208", "full system: q_dot", A["208"], pipe),
        _finding("eq209", "Phi_sys (assembled as the text describes) and CMG offset vs the model's Phi and p0", A["209"],
                 "GMW + appendages and mixed cluster + appendages; velocities solved from it match the model's to "
                 f"{A['209v'].r:.1e}", extra_r=A["209v"].r),
        _finding("eq87-mixed", "CMG gimbal equation (eq. 87) inside a mixed cluster with appendages", A["87m"], pipe,
                 printed_ids=["eq87"]),
        _finding("eq199-sys", "T = 1/2 vbar^T Phi_sys vbar for GMWs + appendages", A["199s"], "no CMG (T is then not a form in vbar)",
                 printed_ids=["eq199"]),
    ]
    return F


def _ch4_beam_bcs(S) -> list[Finding]:
    from flexmex.derive.modes import clamped_free_eigenvalues, modal_integrals, phi, phi_d, phi_dd, phi_ddd

    F = []
    # eq 165 and 160-161 on the shapes
    r165 = 0.0
    for i in range(1, 4):
        b = clamped_free_eigenvalues(i)[-1]
        vals = ch4.eq_165(phi(i, 0.0), phi_d(i, 0.0) / b, phi_dd(i, 1.0) / b**2, phi_ddd(i, 1.0) / b**3)
        scale = max(abs(phi(i, xx)) for xx in np.linspace(0, 1, 101))
        r165 = max(r165, float(np.max(np.abs(vals))) / scale)
    F.append(Finding("eq165", "equation", "comparison-function BCs psi(0) = psi'(0) = psi''(l) = psi'''(l) = 0 on flexmex.derive.modes shapes",
                     "agrees" if r165 <= TOL else "disagrees", r165,
                     f"modes 1-3, k-th derivative scaled by beta^k and by max|psi|; max {r165:.1e}", printed=_printed(["eq165"]),
                     tolerance=TOL))
    a160 = Acc()
    a162 = Acc()
    a170 = Acc()
    for key in APPS:
        for s in S[key]:
            for a in s.apps:
                l, EI = a["l"], a["EI"]
                sc = EI * max(float(np.max(np.abs(a["vdd"](np.linspace(0, l, 201))))), 1e-300)
                t1, t2 = ch4.eq_160_161(EI, a["vdd"](np.array([l]))[0], a["vddd"](np.array([l]))[0] * l)
                a160.add(s, [t1 / sc, t2 / sc], [0.0, 0.0], scale=1.0)
                mi = modal_integrals(a["modes"])
                m1, m2, M3, K = ch4.eq_170_173(a["psi"], a["psi_dd"], a["rho"], EI, l)
                a170.add(s, np.concatenate([m1, m2, M3.ravel(), K.ravel()]),
                         np.concatenate([a["rho"] * np.array(mi.m1), a["rho"] * np.array(mi.m2), (a["rho"] / l * np.array(mi.M3)).ravel(),
                                         (EI / l**3 * np.array(mi.K)).ravel()]))
            # eq 162: omega = v = 0 -> cantilever
            nm = s.nm
            nu = np.concatenate([a["nu"] for a in s.apps])
            mu = np.concatenate([a["mu"] for a in s.apps])
            x0 = nm.state_from(p=s.p, q=s.q, omega=(0, 0, 0), v=(0, 0, 0), nu=nu, mu=mu)
            rb = rhs_blocks(s, nm.rhs(x0, np.zeros(nm.nu), s.p))
            proj = [ch4.integrate(lambda xx, a=a: -a["psi"](xx) * a["stiff4"](xx), a["l"]) for a in s.apps]
            a162.add(s, np.concatenate(proj), np.concatenate(rb["h_nu"]))
    F.append(_finding("eq160-161", "natural BCs (EI v'')'(l) = 0, EI v''(l) = 0 on assumed-mode fields", a160,
                      "fields v = psi^T nu with flexmex.derive.modes shapes; values relative to EI max|v''| (third derivative times l)",
                      printed_ids=["eq160", "eq161"]))
    F.append(_finding("eq162", "cantilever equation at omega = v = 0, Galerkin-projected, vs the model's h_nu_dot", a162,
                      "state with omega = v = 0 (momenta through the model's Phi), no loads; -int psi (EI v'')'' dx"))
    F.append(_finding("eq170-173", "dimensional modal integrals m1, m2, M3, K by quadrature of the shapes vs rho m1hat, "
                      "rho m2hat, (rho/l) M3hat, (EI/l^3) Khat", a170, "flexmex.derive.modes shapes and modal_integrals",
                      printed_ids=["eq170", "eq171", "eq172", "eq173"]))
    return F


def _ch4_symbolic_113() -> list[Finding]:
    """Eq. 113 applied to L_hat of eq. 141 vs sympy's Euler-Lagrange operator, and vs eq. 159."""
    t, x = sp.symbols("t x", real=True)
    rho, l, EI = sp.symbols("rho l EI", positive=True)
    v = sp.Function("v")(t, x)
    a = [sp.Function(f"a{i}")(t) for i in range(1, 6)]
    vt, vx, vxx = v.diff(t), v.diff(x), v.diff(x, 2)
    Lh = rho * (a[0] * v / l + a[1] * v * x / l**2 + a[2] * v**2 / l**2 + a[3] * vt / l + a[4] * vt * x / l**2 + vt**2 / 2) \
        - EI * vxx**2 / 2                                                       # eq. 141
    W, Wt, Wx, Wxx = sp.symbols("W W_t W_x W_xx")
    Ls = Lh.subs({vxx: Wxx}).subs({vt: Wt}).subs({vx: Wx}).subs({v: W})
    back = {W: v, Wt: vt, Wx: vx, Wxx: vxx}

    def d(sym):
        return Ls.diff(sym).subs(back)
    eq113 = d(Wt).diff(t) - d(W) + d(Wx).diff(x) - d(Wxx).diff(x, 2)           # left side of eq. 113
    EL = sp.euler_equations(Lh, [v], [t, x])[0].lhs                              # sympy: dL/dv - ... = 0
    eq159 = (rho * a[3] / l + rho * a[4] * x / l**2 + rho * vt).diff(t) - (rho * a[0] / l + rho * a[1] * x / l**2
                                                                            + 2 * rho * a[2] * v / l**2) + (EI * vxx).diff(x, 2)
    r1 = sp.simplify(sp.expand(eq113 + EL))
    r2 = sp.simplify(sp.expand(eq113 - eq159))
    ok = (r1 == 0) and (r2 == 0)
    return [Finding("eq113", "equation", "hybrid field equation (eq. 113) applied to L_hat (eq. 141) vs sympy's Euler-Lagrange "
                    "operator, and vs eq. 159", "agrees" if ok else "disagrees", 0.0 if ok else 1.0,
                    f"symbolic: eq113 + euler_equations(L_hat) -> {r1}; eq113 - eq159 -> {r2}",
                    margin_note="symbolic identity (sympy simplify to 0): no rounding, the verdict cannot move",
                    printed=_printed(["eq113"]) or r"\frac{d}{dt} \left( \frac{\partial \hat{L}}{\partial \dot{\mathbf{w}}} \right) - \frac{\partial \hat{L}}{\partial \mathbf{w}} + \frac{\partial}{\partial x} \left( \frac{\partial \hat{L}}{\partial \mathbf{w}'} \right) - \frac{\partial^2}{\partial x^2} \left( \frac{\partial \hat{L}}{\partial \mathbf{w}''} \right) = \hat{\mathbf{f}}")]


def _claims(S) -> list[Finding]:
    F = []
    rows = []
    for key, formula, name in (("gmw3", lambda N, m, p: 3 * N + 10, "3N + 10 (Sec. 3.2.6)"),
                               ("gmwapp", lambda N, m, p: 10 + 3 * N + 2 * m * p, "10 + 3N + 2mp (Sec. 4.4)"),
                               ("mw3", lambda N, m, p: 10 + N, "10 + N + 2mp with p = 0 (Sec. 4.4)"),
                               ("cmg3", lambda N, m, p: 10 + 2 * N, "10 + 2N + 2mp with p = 0 (Sec. 4.4)"),
                               ("app3", lambda N, m, p: 6 + 2 * m + 4, "6 + 2m order system (+ 4 quaternions) (Sec. 4.3)")):
        model = model_for(key)[0]
        kinds, modes = STRUCTURES[key]
        N = len(kinds)
        m = modes[0] if modes else 0
        pp = len(modes)
        rows.append((name, key, formula(N, m, pp), len(model.states)))
    ok = all(a == b for _, _, a, b in rows)
    det = "; ".join(f"{n}: printed {a}, model {b} ({k})" for n, k, a, b in rows)
    det += "; worked example 3 GMWs + 3 one-mode appendages = 10 + 9 + 6 = 25 (arithmetic of the verified formula)"
    F.append(Finding("claim-order-ch34", "claim", "orders of the first-order systems (Secs. 3.2.6, 4.3, 4.4)",
                     "agrees" if ok else "disagrees", 0.0 if ok else 1.0, det,
                     margin_note="integer counts compared exactly: no rounding, the verdict cannot move"))
    return F


def _not_checked_list() -> list[Finding]:
    nc = []
    nc.append(_not_checked("eq3", "I_s = I_sw + I_sg", "definition (the split of the spin-axis inertia); used as such throughout"))
    nc.append(_not_checked("eq60", "term-by-term product", "notation (used in eqs. 59, 66, 87, 204)"))
    nc.append(_not_checked("eq1-2", "A_s as a matrix of columns; system inertia with the devices' parallel-axis terms",
                           "definitions; eq. 2 is the input convention of the spacecraft files (hub inertia includes the "
                           "device masses), used as such", []))
    nc.append(_not_checked("eq4-5", "diagonal inertia matrices; frame-free linear momentum",
                           "notation / frame-free form of eq. 6 (eq. 6 is checked)", []))
    nc.append(_not_checked("eq7", "frame-free angular momentum", "frame-free form of eq. 8 (eq. 8 is checked)", []))
    nc.append(_not_checked("eq16-17", "transport theorem; Newton's law", "general principles (eqs. 18, 20 are checked)", []))
    nc.append(_not_checked("eq19", "inertial angular momentum rate about a moving point",
                           "frame-free form; its body-frame form eq. 20 is checked", []))
    nc.append(_not_checked("eq33-36", "spin-axis torque and momentum definitions, transport of h_swa",
                           "definitions and a derivation step; eq. 36 with eq. 37 is what eq. 39 evaluates (checked)", []))
    nc.append(_not_checked("eq45-46", "gimbal-axis torque and momentum definitions", "definitions (eqs. 47-59 are checked)", []))
    nc.append(_not_checked("eq91-96", "kinetic energy of a rigid body, a wheel and a gimbal frame about the body origin",
                           "frame-free integrals and intermediate expansions; their sum eq. 97 is checked", []))
    nc.append(_not_checked("eq109-112", "Lagrangian, Lagrange's equations, Lagrangian split",
                           "general principles cited from Junkins & Kim [25] and [36]; the model uses the same principle "
                           "(Boltzmann-Hamel for omega, v; Lagrange for delta, nu)", ["eq109", "eq110", "eq111", "eq112"]))
    nc.append(_not_checked("eq114-115", "boundary-term equations of the hybrid variational principle",
                           "general variational identities (cited); their consequences for the beam, eqs. 160-161, are checked",
                           ["eq114", "eq115"]))
    nc.append(_not_checked("eq142", "L_B = 0", "modelling assumption (no tip body); the model has no tip body either"))
    nc.append(Finding("eq145-146", "equation", "notation a_{i,omega}, a_{i,v}", "not-checked", None, "definitions (gradients)"))
    nc.append(Finding("eq163-168", "equation", "assumed-modes expansion v = psi^T nu and its rates", "not-checked", None,
                      "definition of the discretisation, used to build every modal field in this check"))
    return nc


# =============================================================================================
# entry point
# =============================================================================================
def _ctx_get(ctx, name, default):
    if ctx is None:
        return default
    if isinstance(ctx, dict):
        return ctx.get(name, default)
    return getattr(ctx, name, default)


def samples(ctx=None) -> dict[str, list[Sample]]:
    n = int(_ctx_get(ctx, "samples", DEFAULT_SAMPLES) or DEFAULT_SAMPLES)
    seed = int(_ctx_get(ctx, "seed", DEFAULT_SEED) or DEFAULT_SEED)
    rng = np.random.default_rng(seed)
    return {key: [make_sample(key, k, rng) for k in range(n)] for key in STRUCTURES}


def checks(ctx=None) -> list[Finding]:
    """All Chapter 3 and 4 findings.  ctx: optional dict/object with ``samples`` (per structure,
    default 24) and ``seed``."""
    S = samples(ctx)
    F: list[Finding] = []
    F += _ch3_momenta(S)
    F += _ch3_axes(S)
    F += _ch3_spin_gimbal(S)
    fs, _ = _ch3_summaries(S)
    F += fs
    F += _ch3_phi_energy(S)
    F += _ch4_energies(S)
    F += _ch4_coefficients(S)
    F += _ch4_dynamics(S)
    F += _ch4_full(S)
    F += _ch4_beam_bcs(S)
    F += _ch4_symbolic_113()
    F += _claims(S)
    F += _not_checked_list()
    return sorted(F, key=_order)


def _order(f: Finding):
    import re

    m = re.match(r"eq(\d+)", f.id)
    return (0, int(m.group(1)), f.id) if m else (1, 0, f.id)
