"""Appendages as they are built (issue 10, sec. 4): tip bodies, two bending planes, stepped
sections -- each checked against a reference that shares no code with the derivation.

* the clamped-free beam with a tip mass and tip rotary inertia against its classical frequency
  equation (the 2x2 boundary-condition determinant of the Euler-Bernoulli solution
  W = A (cosh - cos) + B (sinh - sin), roots by scipy's brentq);
* the stepped and the two-plane beam (with a tip body whose inertia couples the planes)
  against a finite-element model written here (Hermite cubic beam elements, numpy only);
* the frequencies of the derivation's assumed-modes (Ritz) model converge to those from above
  as modes are added (nested bases: Cauchy interlacing);
* a nonlinear run with every new feature present holds the energy balance and the inertial
  angular momentum (the runtime's own residuals in simulate's summary);
* an old file's generated output is unchanged by a byte (smallsat_mw; test_generated diffs all four).

The clamped-hub ("cantilever") frequencies of the derivation are read off the model itself:
the modal block of Phi at rest (the mass matrix with the hub held, omega = v = 0) and the Hessian
of V in the modal amplitudes.
"""
from __future__ import annotations

import filecmp
import json
import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from scipy.optimize import brentq

from flexmex.derive.model import derive
from flexmex.derive.spec import SpecError, spacecraft_from_dict

REPO = Path(__file__).resolve().parents[1]

HUB = {"mass": 50.0, "inertia": [[10.0, 0, 0], [0, 12.0, 0], [0, 0, 14.0]], "first_moment": [0.0, 0.0, 0.0]}


def _sc(app: dict, devices=None, name="apptest"):
    base = {"name": "beam", "attach": [0.3, 0.0, 0.0], "direction": [1.2, 0.0, 0.0], "normal": [0.0, 0.0, 1.0],
            "length": 1.2, "modes": 2}
    base.update(app)
    data = {"name": name, "hub": HUB, "appendages": [base]}
    if devices:
        data["devices"] = devices
    return spacecraft_from_dict(data, "<test>")


def cantilever_frequencies(model) -> np.ndarray:
    """omega_k (rad/s) of the derivation with the hub held: K x = omega^2 M x, M the modal
    block of Phi at rest and K = d^2 V / d nu^2 (one appendage)."""
    a = model.appendages[0]
    idx = [model.index(s.name, "velocities") for s in a.mu]
    subs = {v.symbol: v.default for v in model.params}
    subs.update({s: 0 for s in a.nu})
    M = np.array(model.Phi.extract(idx, idx).xreplace(subs).evalf(17), dtype=float)
    K = np.array(sp.hessian(model.V, list(a.nu)).xreplace(subs).evalf(17), dtype=float)
    return M, K


def ritz(M, K, n_u, n_n, m_u, m_n):
    """Frequencies of the nested Ritz basis: the first n_u of m_u u-plane shapes and n_n of m_n."""
    keep = list(range(n_u)) + list(range(m_u, m_u + n_n))
    w2 = scipy.linalg.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)], eigvals_only=True)
    return np.sqrt(w2)


# ------------------------------------------------------------------------- independent references

def tip_mass_equation_roots(mu_m: float, j: float, count: int) -> np.ndarray:
    """beta_k = lambda_k l of a clamped-free beam with a tip mass (mu_m = M/(rho l)) and rotary
    inertia (j = J/(rho l^3)): W = A (cosh bx - cos bx) + B (sinh bx - sin bx) (clamped at 0);
    at the tip W''(1) = j b^4 W'(1) (moment of the rotary inertia) and W'''(1) = -mu_m b^4 W(1)
    (shear of the mass).  The 2x2 determinant, scaled by 1/cosh b, is bracketed on a grid."""
    def det(b):
        ch, sh, c, s = math.cosh(b), math.sinh(b), math.cos(b), math.sin(b)
        # columns: A, B; W, W', W'', W''' at xi = 1 (b-derivatives)
        W = (ch - c, sh - s)
        W1 = (b * (sh + s), b * (ch - c))
        W2 = (b**2 * (ch + c), b**2 * (sh + s))
        W3 = (b**3 * (sh - s), b**3 * (ch + c))
        r1 = [W2[k] - j * b**4 * W1[k] for k in range(2)]
        r2 = [W3[k] + mu_m * b**4 * W[k] for k in range(2)]
        return (r1[0] * r2[1] - r1[1] * r2[0]) / (ch * ch)

    grid = np.linspace(0.05, 4.0 * count + 4, 40000)
    vals = [det(b) for b in grid]
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if fa == 0 or fa * fb < 0:
            roots.append(brentq(det, a, b, xtol=1e-15, rtol=1e-15))
        if len(roots) == count:
            break
    return np.array(roots)


def fe_cantilever(sections, n_el_per_section, m_tip=0.0, J_uu=0.0, J_nn=0.0, J_un=0.0):
    """Finite elements (Hermite cubics) of a clamped-free beam bending in two planes.

    ``sections``: [(length, rho, EI, EI_n)], EI_n None for one plane.  Node dofs
    (w, w', w_n, w_n'); the tip body adds m_tip to both tip displacements and its rotary
    inertia to the tip rotations theta = (-w_n' about e_u, w' about n): J_uu = e_u.J.e_u,
    J_nn = n.J.n, J_un = e_u.J.n.  Returns the natural frequencies (rad/s), sorted."""
    two = sections[0][3] is not None
    dof = 4 if two else 2
    els = []
    for (L, rho, EI, EIn) in sections:
        h = L / n_el_per_section
        els += [(h, rho, EI, EIn)] * n_el_per_section
    nn = len(els) + 1
    N = nn * dof
    M = np.zeros((N, N))
    K = np.zeros((N, N))
    for e, (h, rho, EI, EIn) in enumerate(els):
        me = rho * h / 420 * np.array([[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                       [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
        kb = np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                       [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]]) / h**3
        planes = [(0, EI)] + ([(2, EIn)] if two else [])
        for off, stiff in planes:
            ids = [e * dof + off, e * dof + off + 1, (e + 1) * dof + off, (e + 1) * dof + off + 1]
            M[np.ix_(ids, ids)] += me
            K[np.ix_(ids, ids)] += stiff * kb
    t = (nn - 1) * dof
    M[t, t] += m_tip
    M[t + 1, t + 1] += J_nn                    # w' is the rotation about n
    if two:
        M[t + 2, t + 2] += m_tip
        M[t + 3, t + 3] += J_uu                # -w_n' is the rotation about e_u
        M[t + 1, t + 3] -= J_un
        M[t + 3, t + 1] -= J_un
    free = list(range(dof, N))                 # clamped root node
    w2 = scipy.linalg.eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True)
    return np.sqrt(np.sort(w2))


# ------------------------------------------------------------------------- the spacecraft file

def test_new_fields_parse_and_old_appendage_is_unchanged():
    sc = _sc({"rho": 0.2, "EI": 3.0})
    a = sc.appendages[0]
    assert a.plain and a.tip_mass is None and a.modes_n == 0 and a.segments == ()
    sc = _sc({"segments": [{"length": 0.5, "rho": 0.4, "EI": 5.0, "EI_n": 6.0},
                           {"length": 0.7, "rho": 0.2, "EI": 2.0, "EI_n": 3.0}],
              "modes_n": 3, "tip_mass": 0.5, "tip_inertia": [[1e-3, 0, 0], [0, 2e-3, 0], [0, 0, 2e-3]]})
    a = sc.appendages[0]
    assert (a.rho, a.EI, a.modes, a.modes_n, len(a.segments), a.tip_mass) == (None, None, 2, 3, 2, 0.5)
    assert not a.plain


@pytest.mark.parametrize("app, field, words", [
    ({"rho": 0.2, "EI": 3.0, "tip_mass": 0.0}, "appendages[0].tip_mass", "positive"),
    ({"rho": 0.2, "EI": 3.0, "tip_mass": 1.0, "tip_inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 3]]},
     "appendages[0].tip_inertia", "triangle"),
    ({"rho": 0.2, "EI": 3.0, "tip_mass": 1.0, "tip_inertia": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]},
     "appendages[0].tip_inertia", "semi-definite"),
    ({"rho": 0.2, "EI": 3.0, "tip_mass": 1.0, "tip_inertia": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]},
     "appendages[0].tip_inertia", "symmetric"),
    ({"rho": 0.2, "EI": 3.0, "tip_inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}, "appendages[0].tip_mass", "needs"),
    ({"rho": 0.2, "EI": 3.0, "EI_n": 2.0}, "appendages[0].modes_n", "modes_n"),
    ({"rho": 0.2, "EI": 3.0, "modes_n": 2}, "appendages[0].EI_n", "EI_n"),
    ({"rho": 0.2, "EI": 3.0, "EI_n": -2.0, "modes_n": 2}, "appendages[0].EI_n", "positive"),
    ({"segments": [{"length": 0.5, "rho": 0.4, "EI": 5.0}, {"length": 0.6, "rho": 0.2, "EI": 2.0}]},
     "appendages[0].segments", "add up"),
    ({"segments": [{"length": 0.5, "rho": 0.4, "EI": 5.0, "EI_n": 1.0}, {"length": 0.7, "rho": 0.2, "EI": 2.0}],
      "modes_n": 2}, "appendages[0].segments[1].EI_n", "every segment"),
    ({"segments": [{"length": 1.2, "rho": 0.4, "EI": 5.0}], "rho": 0.3}, "appendages[0].rho", "per segment"),
    ({"segments": [{"length": 1.2, "rho": 0.4, "EI": -5.0}]}, "appendages[0].segments[0].EI", "positive"),
    ({"segments": []}, "appendages[0].segments", "non-empty"),
])
def test_bad_new_fields_name_file_field_rule(app, field, words):
    with pytest.raises(SpecError) as e:
        _sc(app)
    assert e.value.field == field and words in e.value.rule
    assert str(e.value).startswith(f"<test>: {field}: ")


# ------------------------------------------------------------------------- frequencies

N_MODES = 8


TIP = {"rho": 0.5, "EI": 20.0, "modes": N_MODES, "tip_mass": 0.4}
J_TIP = [[0.01, 0.002, 0], [0.002, 0.012, 0], [0, 0, 0.02]]


@pytest.fixture(scope="module")
def point_tip_model():
    return derive(_sc(TIP))                             # tip_inertia omitted: a point mass


@pytest.fixture(scope="module")
def tip_model():
    # uniform beam along x bending along u = n x r0/l = y (n = z); the rotary inertia that the
    # u-plane sees is n.J.n = J_zz; J_xy does not enter a one-plane beam
    return derive(_sc(dict(TIP, tip_inertia=J_TIP)))


def _tip_exact(J, count):
    rho, l, EI, Mt = 0.5, 1.2, 20.0, 0.4
    beta = tip_mass_equation_roots(Mt / (rho * l), J / (rho * l**3), count)
    return (beta / l) ** 2 * math.sqrt(EI / rho)


def test_tip_mass_against_the_frequency_equation(point_tip_model):
    exact = _tip_exact(0.0, 4)
    M, K = cantilever_frequencies(point_tip_model)
    rel = (ritz(M, K, N_MODES, 0, N_MODES, 0)[:4] - exact) / exact
    # from above (Ritz) and close: 8 modes, observed rel. errors 2.2e-5, 2.9e-4, 1.1e-3, 2.4e-3
    # (the basis has phi'''(1) = 0 where the true mode has W'''(1) = -mu b^4 W(1): algebraic
    # convergence, ~ n^-3 here)
    assert np.all(rel > -1e-12), rel
    assert rel[0] < 2e-3 and rel[1] < 3e-2, rel
    # the frequency equation itself against the FE model (checks the reference's signs;
    # observed agreement 6e-7)
    fe = fe_cantilever([(1.2, 0.5, 20.0, None)], 60, m_tip=0.4)[:4]
    assert np.allclose(fe, exact, rtol=1e-4)
    # without the tip body the classical clamped-free roots (1.8751, 4.6941, ...)
    assert np.allclose(tip_mass_equation_roots(0.0, 0.0, 2), [1.8751040687119611, 4.694091132974175], rtol=1e-12)


def test_tip_rotary_inertia_against_the_frequency_equation(tip_model):
    J = J_TIP[2][2]
    exact = _tip_exact(J, 4)
    M, K = cantilever_frequencies(tip_model)
    rel = (ritz(M, K, N_MODES, 0, N_MODES, 0)[:4] - exact) / exact
    # observed with 8 modes: 1.9e-4, 4.4e-2, 1.3e-1, 1.3e-1 -- a large rotary inertia
    # (J/(rho l^3) = 0.023) makes W''(1) = j b^4 W'(1) != 0 while every basis shape has
    # phi''(1) = 0: the first frequency is good, the higher ones converge slowly (about 1/n)
    assert np.all(rel > -1e-12), rel
    assert rel[0] < 2e-2, rel
    fe = fe_cantilever([(1.2, 0.5, 20.0, None)], 60, m_tip=0.4, J_nn=J)[:4]
    assert np.allclose(fe, exact, rtol=1e-4)
    # the rotary inertia lowers every frequency (the equation, and the model, both)
    assert np.all(exact < _tip_exact(0.0, 4))


@pytest.mark.parametrize("which", ["point", "rotary"])
def test_frequencies_converge_from_above_as_modes_are_added(which, point_tip_model, tip_model):
    model, J = (point_tip_model, 0.0) if which == "point" else (tip_model, J_TIP[2][2])
    M, K = cantilever_frequencies(model)
    exact = _tip_exact(J, 3)
    prev = None
    for n in range(3, N_MODES + 1):
        w = ritz(M, K, n, 0, N_MODES, 0)[:3]
        assert np.all(w >= exact * (1 - 1e-12))
        if prev is not None:
            assert np.all(w <= prev * (1 + 1e-12)) and w[0] < prev[0]
        prev = w


N_STEP = 4
STEPS = [(0.5, 0.8, 40.0, 25.0), (0.4, 0.5, 20.0, 12.0), (0.3, 0.3, 8.0, 5.0)]
J_BODY = [[0.004, 0.0, 0.0], [0.0, 0.006, 0.0015], [0.0, 0.0015, 0.005]]


@pytest.fixture(scope="module")
def stepped_model():
    """Everything at once: three sections, two planes of different stiffness, a tip body whose
    inertia couples the planes (beam along x, u = y, n = z: J_yz couples them)."""
    segs = [{"length": L, "rho": r, "EI": e, "EI_n": en} for (L, r, e, en) in STEPS]
    return derive(_sc({"segments": segs, "modes": N_STEP, "modes_n": N_STEP, "tip_mass": 0.3,
                       "tip_inertia": J_BODY}))


def test_stepped_two_plane_beam_with_tip_body_against_finite_elements(stepped_model):
    M, K = cantilever_frequencies(stepped_model)
    # rotations: about n = z is w', about e_u = y is -w_n'
    fe = fe_cantilever(STEPS, 40, m_tip=0.3, J_uu=J_BODY[1][1], J_nn=J_BODY[2][2], J_un=J_BODY[1][2])
    fe_coarse = fe_cantilever(STEPS, 20, m_tip=0.3, J_uu=J_BODY[1][1], J_nn=J_BODY[2][2], J_un=J_BODY[1][2])
    assert np.allclose(fe[:6], fe_coarse[:6], rtol=2e-5)          # converged (observed 3e-7)
    prev = None
    for n in range(2, N_STEP + 1):
        w = ritz(M, K, n, n, N_STEP, N_STEP)[:4]
        rel = (w - fe[:4]) / fe[:4]
        assert np.all(rel > -1e-9), (n, rel)                      # from above
        if prev is not None:
            assert np.all(rel <= prev + 1e-12), (n, rel, prev)    # and down, as modes are added
        prev = rel
        if n == 2:
            first = rel
    # N_STEP modes per plane: w'' jumps at every step and W''(1) != 0 under the tip's rotary
    # inertia, which the smooth clamped-free basis (phi'' continuous, phi''(1) = 0) approaches
    # only algebraically (observed with 4 modes: 1.7e-2, 1.6e-2, 0.16, 0.13; with 2: 4.1e-2, 3.8e-2,
    # 0.36, 0.29; with 6: 7.8e-3, 7.3e-3, 7.9e-2, 6.0e-2)
    print("stepped two-plane tip: rel. errors", first, "->", prev)
    assert np.all(prev < first / 2), (prev, first)
    assert prev[0] < 5e-2, prev


def test_two_plane_uniform_beam_planes_separate():
    """A uniform two-plane beam without a tip body: each plane is its own clamped-free beam,
    beta_i^2 sqrt(EI/rho) / l^2 with its own EI (the planes do not couple), and against FE."""
    m = derive(_sc({"rho": 0.5, "EI": 20.0, "EI_n": 5.0, "modes": 3, "modes_n": 2}))
    M, K = cantilever_frequencies(m)
    assert np.count_nonzero(M[:3, 3:]) == 0 and np.count_nonzero(K[:3, 3:]) == 0
    w_u = np.sort(ritz(M, K, 3, 0, 3, 2))
    w_n = np.sort(np.sqrt(np.linalg.eigvalsh(np.linalg.solve(M[3:, 3:], K[3:, 3:]))))
    fe = fe_cantilever([(1.2, 0.5, 20.0, 5.0)], 40)
    both = np.sort(np.concatenate([w_u, w_n]))
    assert np.allclose(both[:3], fe[:3], rtol=2e-5)    # observed 1.3e-7
    beta = np.array([1.8751040687119611, 4.694091132974175])
    assert np.allclose(w_n, (beta / 1.2) ** 2 * math.sqrt(5.0 / 0.5), rtol=1e-12)



def _clamped_free_slope_tip(k: int) -> float:
    """phi_k'(1) of seed eq. 326 computed here (numpy, brentq on cos b cosh b + 1)."""
    b = brentq(lambda x: math.cos(x) * math.cosh(x) + 1, (k - 1) * math.pi + 0.1, k * math.pi)
    sig = (math.cosh(b) + math.cos(b)) / (math.sinh(b) + math.sin(b))
    return b * (math.sinh(b) + math.sin(b) - sig * (math.cosh(b) - math.cos(b)))


def test_tip_body_turns_with_the_tip_tangent():
    """The tip body's angular velocity adds the rotation rate of the tip tangent
    t = e_r + w' e_u + w_n' n: t x t_dot = w_dot' n - w_n_dot' e_u (small slopes).  The clamped
    frequencies cannot see the sign of the second plane's rotation (nu_n -> -nu_n), the coupling
    with the hub can: d^2 T / d omega d mu of an isotropic tip inertia j 1 is j times that rate."""
    base = {"rho": 0.4, "EI": 9.0, "EI_n": 4.0, "modes": 2, "modes_n": 2, "tip_mass": 0.3,
            "direction": [0.0, 0.9, 1.2], "length": 1.5, "normal": [1.0, 0.0, 0.0], "attach": [0.1, 0.2, 0.3]}
    j = 0.05
    with_j = derive(_sc(dict(base, tip_inertia=[[j, 0, 0], [0, j, 0], [0, 0, j]])))
    without = derive(_sc(base))
    idx = [with_j.index(s.name, "velocities") for s in with_j.appendages[0].mu]

    def block(m):                      # Phi[omega, mu] at rest with m's own defaults (J = 0 without)
        subs = {v.symbol: v.default for v in m.params}
        subs.update({s: 0 for s in m.appendages[0].nu})
        return np.array(m.Phi.extract([0, 1, 2], idx).xreplace(subs).evalf(17), dtype=float)

    d = block(with_j) - block(without)
    r0, n = np.array([0.0, 0.9, 1.2]), np.array([1.0, 0.0, 0.0])
    e_u = np.cross(n, r0) / 1.5
    want = np.column_stack([j * _clamped_free_slope_tip(k) / 1.5 * n for k in (1, 2)]
                           + [-j * _clamped_free_slope_tip(k) / 1.5 * e_u for k in (1, 2)])
    assert np.allclose(d, want, rtol=1e-12, atol=1e-15), (d, want)


# ------------------------------------------------------------------------- nonlinear run, old files

ALL_FEATURES = """
name = "allfeat"
[hub]
mass = 40.0
inertia = [[8.0, 0.0, 0.0], [0.0, 9.0, 0.0], [0.0, 0.0, 11.0]]
first_moment = [0.0, 0.0, 0.0]
[[devices]]
name = "mw1"
kind = "mw"
spin_axis = [0.0, 0.0, 1.0]
gimbal_axis = [1.0, 0.0, 0.0]
I_sw = 0.02
I_tw = 0.01
I_sg = 0.0
I_gg = 0.0
I_tg = 0.0
h_swr = 0.5
[[appendages]]
name = "boom"
attach = [0.3, 0.1, 0.0]
direction = [0.0, 1.0, 1.0]
normal = [1.0, 0.0, 0.0]
length = 1.4142135623730951
modes = 2
modes_n = 1
tip_mass = 0.6
tip_inertia = [[0.004, 0.001, -0.0005], [0.001, 0.005, 0.0008], [-0.0005, 0.0008, 0.006]]
segments = [{ length = 0.6, rho = 0.6, EI = 12.0, EI_n = 20.0 },
            { length = 0.8142135623730951, rho = 0.3, EI = 5.0, EI_n = 9.0 }]
"""


@pytest.fixture(scope="module")
def all_features_dir(tmp_path_factory):
    from flexmex.derive.emit import pipeline

    root = tmp_path_factory.mktemp("allfeat")
    cfg = root / "allfeat.toml"
    cfg.write_text(ALL_FEATURES)
    pipeline.generate([cfg], root / "gen")
    return root / "gen" / "allfeat"


def test_nonlinear_run_with_every_feature_holds_energy_and_momentum(all_features_dir, tmp_path):
    """Free tumbling with the boom deflected in both planes and the wheel driven (an internal
    torque): the runtime's energy balance E(t) - E(0) - int P dt and the drift of the inertial
    angular momentum stay at the integrator's error (RK4, dt = 1 ms), and the boom moves."""
    from flexmex.runtime import runs

    man = json.loads((all_features_dir / "manifest.json").read_text())
    app = man["structure"]["appendages"][0]
    assert (app["modes"], app["modes_u"], app["modes_n"], app["tip_body"]) == (3, 2, 1, True)
    assert [p["name"] for p in man["parameters"] if p["name"].startswith(("rho_1", "EI_", "m_tip", "J_tip_1_xy"))] \
        == ["rho_1_1", "EI_1_1", "EI_n_1_1", "rho_1_2", "EI_1_2", "EI_n_1_2", "m_tip_1", "J_tip_1_xy"]
    from flexmex.runtime import sim
    from flexmex.runtime.inputs import InputSchedule
    from flexmex.runtime.model import load

    mdl = load(str(all_features_dir))
    # the mass centre at rest (p = 0): then p_dot = -omega x p keeps p = 0 and the angular
    # momentum about the body origin, R(q) h, is the conserved inertial one
    x0 = mdl.initial_state(q=runs.Q0_EQ336, omega=[0.05, -0.03, 0.08], nu=[0.02, 0.0, -0.015],
                           mu=[0.0, 0.01, 0.0], zero_linear_momentum=True)
    u = np.zeros((1, mdl.nu))
    u[0, mdl.inputs.index("g_w_1")] = 0.002                  # the wheel motor: an internal torque
    r = sim.simulate(mdl, "none", {}, x0, 4.0, dt=0.001, t_out=0.01, inputs=InputSchedule(np.zeros(1), u))
    m = runs.metrics(mdl, r, runs.series(mdl, r))
    # observed: energy residual 2.5e-11 relative, inertial momentum drift 3.5e-15 relative
    print("all features:", m["energy_balance_residual_rel"], m["inertial_momentum_drift_rel"], m["work_J"])
    assert m["energy_balance_residual_rel"] < 3e-9, m["energy_balance_residual_rel"]
    assert m["inertial_momentum_drift_rel"] < 1e-12, m["inertial_momentum_drift_rel"]
    assert abs(m["work_J"]) > 1e-4                      # the wheel did work, the balance counted it
    assert max(m["peak_tip_deflection_m"]) > 0.01


def test_run_time_rules_for_the_new_parameters(all_features_dir):
    from flexmex.runtime.errors import UsageError
    from flexmex.runtime.model import load

    mdl = load(str(all_features_dir))
    for name, value, words in (("m_tip_1", -1.0, "positive"), ("EI_n_1_2", 0.0, "positive"),
                               ("rho_1_1", -0.1, "positive"), ("J_tip_1_zz", 0.02, "triangle"),
                               ("J_tip_1_xx", -0.01, "semi-definite")):
        with pytest.raises(UsageError) as e:
            mdl.set_params({name: value})
        assert words in str(e.value) and name.rsplit("_", 1)[0] in str(e.value), str(e.value)
    mdl.set_params({"J_tip_1_zz": 0.008, "m_tip_1": 1.0, "EI_1_2": 6.0})     # physical: accepted


@pytest.mark.parametrize("fn", ["tip_mass_problem", "tip_inertia_problem", "segment_lengths_problem"])
def test_new_rule_functions_are_used_by_both_paths(all_features_dir, monkeypatch, fn):
    """One definition (flexmex.derive.rules) for the file and the run-time check: a probe rule that refuses
    everything is reported by both (the segment lengths are structure: the file only)."""
    import tomllib

    from flexmex.derive import rules
    from flexmex.runtime.errors import UsageError
    from flexmex.runtime.model import load

    mdl = load(str(all_features_dir))
    sentinel = f"<probe rule {fn}>"
    monkeypatch.setattr(rules, fn, lambda *a, **k: sentinel)
    with pytest.raises(SpecError, match=sentinel):
        spacecraft_from_dict(tomllib.loads(ALL_FEATURES), "<probe>")
    if fn == "segment_lengths_problem":
        mdl.validate_params()
    else:
        with pytest.raises(UsageError, match=sentinel):
            mdl.validate_params()


def test_old_file_output_is_bit_identical(tmp_path):
    """smallsat_mw (uniform one-plane beams only) generates exactly the committed files."""
    from flexmex.derive.emit import pipeline

    pipeline.generate([REPO / "configs" / "smallsat_mw.toml"], tmp_path)
    new, old = tmp_path / "smallsat_mw", REPO / "generated" / "smallsat_mw"
    names = sorted(p.name for p in old.iterdir())
    assert sorted(p.name for p in new.iterdir()) == names
    _, mismatch, errors = filecmp.cmpfiles(old, new, names, shallow=False)
    assert mismatch == [] and errors == []


# ------------------------------------------------------------------ flexmex modes boomsat

def ritz_cantilever(a, n_gauss=24) -> np.ndarray:
    """The clamped-hub frequencies (Hz) of a spacecraft-file appendage in the manifest's basis,
    built here from the file and flexmex.derive.modes' shape functions alone (not from the derivation):
    deflection w_p(x) = sum_k phi_k(x/l) nu_{p,k} in each plane p (u first, then n),
    T = 1/2 int rho |w_dot|^2 dx + 1/2 m_tip |w_dot(l)|^2 + 1/2 theta_dot.J.theta_dot with the tip
    section's rotation theta = w_u'(l) n - w_n'(l) u, V = 1/2 int EI_p (w_p'')^2 dx; Gauss-Legendre
    quadrature per section (exact to rounding for these smooth shapes)."""
    from flexmex.derive.modes import phi, phi_d, phi_dd

    L = a.length
    secs = [(s.length, s.rho, s.EI, s.EI_n) for s in a.segments] or [(L, a.rho, a.EI, a.EI_n)]
    planes = [(0, a.modes)] + ([(1, a.modes_n)] if a.modes_n else [])
    idx = [(p, k) for p, m in planes for k in range(1, m + 1)]
    n = len(idx)
    M, K = np.zeros((n, n)), np.zeros((n, n))
    g, wg = np.polynomial.legendre.leggauss(n_gauss)
    x0 = 0.0
    for length, rho, ei, ei_n in secs:
        xa, xb = x0 / L, (x0 + length) / L
        xi = 0.5 * (xb - xa) * g + 0.5 * (xa + xb)
        w = 0.5 * (xb - xa) * wg
        for r, (p, i) in enumerate(idx):
            for c, (q, j) in enumerate(idx):
                if p != q:
                    continue
                M[r, c] += rho * L * np.sum(w * phi(i, xi) * phi(j, xi))
                K[r, c] += (ei if p == 0 else ei_n) / L**3 * np.sum(w * phi_dd(i, xi) * phi_dd(j, xi))
        x0 += length
    if a.tip_mass is not None:
        e = np.array(a.direction) / L
        nn = np.array(a.normal)
        u = np.cross(nn, e)
        J = np.array(a.tip_inertia)
        rot = {0: nn, 1: -u}                   # d theta / d w_p'
        for r, (p, i) in enumerate(idx):
            for c, (q, j) in enumerate(idx):
                M[r, c] += (a.tip_mass * phi(i, 1.0) * phi(j, 1.0) if p == q else 0.0) + \
                    rot[p] @ J @ rot[q] * phi_d(i, 1.0) * phi_d(j, 1.0) / L**2
    return np.sqrt(np.sort(scipy.linalg.eigh(K, M, eigvals_only=True))) / (2 * math.pi)


@pytest.fixture(scope="module")
def boomsat():
    from flexmex.derive.spec import load_spacecraft
    from flexmex.runtime.linear import access

    return access.open_model("boomsat"), load_spacecraft(REPO / "configs" / "boomsat.toml")


def test_boomsat_modes_clamped_hub_and_free_floating(boomsat):
    """flexmex modes on the generated boomsat (tip body, two planes, stepped sections):

    * its clamped-hub frequencies are the appendage-only Ritz problem built here from the file
      (ritz_cantilever) and lie above the finite elements (a Ritz basis bounds from above:
      0.14 % for the tip-loaded mag_boom, 1.3 % and 5.3 % for the stepped antenna_boom);
    * with the rotors stopped (no gyroscopic coupling), the free-floating flexible frequencies
      lie above the clamped-hub ones (clamping the hub and the gimbals adds constraints: f_k >=
      c_k, Rayleigh's constraint theorem, all appendages pooled) and tend to them as the hub's
      mass and inertia grow;
    * every mode's strain shares sum to 1 and a two-plane appendage's planes to its share."""
    from flexmex.runtime.linear import equilibrium, modal

    gm, sc = boomsat
    res = modal.analyse(gm, equilibrium.default_state(gm))
    for c, a in zip(res["clamped_hub"], sc.appendages):
        ref = ritz_cantilever(a)
        np.testing.assert_allclose(c["frequencies_hz"], ref, rtol=1e-9, err_msg=a.name)
        secs = [(s.length, s.rho, s.EI, s.EI_n) for s in a.segments] or [(a.length, a.rho, a.EI, a.EI_n)]
        e, nn = np.array(a.direction) / a.length, np.array(a.normal)
        R = np.column_stack([e, np.cross(nn, e), nn])
        J = R.T @ np.array(a.tip_inertia if a.tip_inertia else np.zeros((3, 3))) @ R
        fe = fe_cantilever(secs, 30, m_tip=a.tip_mass or 0.0, J_uu=J[1, 1], J_nn=J[2, 2], J_un=J[1, 2])
        # from above; the uniform array_mast's basis is its exact eigenfunctions, equal to the
        # finite elements within their own error (4e-7 observed with 30 elements per section)
        assert np.all(ref >= fe[:len(ref)] / (2 * math.pi) * (1 - 4e-5)), a.name
    for m in res["modes"]:
        assert abs(sum(m["shares"].values()) - 1.0) < 1e-12
        assert set(m["plane_shares"]) == {"mag_boom", "array_mast"}
        for g, d in m["plane_shares"].items():
            assert list(d) == ["u", "n"] and abs(sum(d.values()) - m["shares"][g]) < 1e-12
    n_elastic = sum(len(a["states"]) for a in gm.appendages())
    assert len(res["modes"]) == n_elastic + 3           # + the three CMGs' gyroscopic modes (h_swr = 7.2)

    names = gm.names("parameters")
    p = gm.default_params()
    p[[names.index(f"omega_swr_{j}") for j in (1, 2, 3)]] = 0.0
    clamped = np.sort([f for c in res["clamped_hub"] for f in c["frequencies_hz"]])
    for scale, rtol in ((1.0, None), (1e6, 1e-5)):
        q = p.copy()
        q[[names.index(k) for k in ("m", "I_xx", "I_yy", "I_zz")]] *= scale
        r = modal.analyse(gm, equilibrium.default_state(gm, q), q)
        f = np.array([m["frequency_hz"] for m in r["modes"]])
        assert len(f) == n_elastic and not r["unstable"]
        assert np.all(f >= clamped * (1 - 1e-9)), (scale, f, clamped)
        if rtol:
            np.testing.assert_allclose(f, clamped, rtol=rtol)
        else:
            assert f[0] > clamped[0] * 1.01                # the light hub swings: visibly above


def test_boomsat_modes_cli_plots_each_plane(boomsat, tmp_path, capsys):
    """``flexmex modes boomsat --out D`` as a user runs it: exit 0, the table with the per-plane
    strain, modes.json, and the plot with one panel per appendage and bending plane whose
    coordinates are the manifest's planes (the n-plane's nu_a_3, nu_a_4 are shapes 1, 2 of
    that plane, not shapes 3, 4 of one plane); an older manifest without ``planes`` reads the same."""
    from flexmex.runtime import cli
    from flexmex.runtime.linear import access, writers

    gm, _ = boomsat
    out = tmp_path / "modes"
    assert cli.main(["modes", "boomsat", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| mag_boom strain % (u, n) | array_mast strain % (u, n) | antenna_boom strain % |" in text
    assert "Clamped-hub (cantilever) frequencies" in text
    js = json.loads((out / "modes.json").read_text())
    assert len(js["modes"]) == 13 and "plane_shares" in js["modes"][0]
    png = (out / "mode_shapes.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    panels = [(a["name"], pl["plane"], pl["states"], pl["shapes"]) for a, pl in writers._panels(gm.appendages())]
    assert panels == [("mag_boom", "u", ["nu_1_1", "nu_1_2"], [1, 2]), ("mag_boom", "n", ["nu_1_3", "nu_1_4"], [1, 2]),
                      ("array_mast", "u", ["nu_2_1", "nu_2_2"], [1, 2]), ("array_mast", "n", ["nu_2_3", "nu_2_4"], [1, 2]),
                      ("antenna_boom", "u", ["nu_3_1", "nu_3_2"], [1, 2])]
    for a in gm.appendages():
        old = {k: v for k, v in a["row"].items() if k not in ("planes", "basis")}
        assert access._planes(old, a["states"], a["velocities"]) == access._planes(a["row"], a["states"], a["velocities"])


def boomsat_cantilever_table() -> str:
    """The clamped-hub frequencies (Hz) of configs/boomsat.toml's appendages: the derivation's
    (the file's modes) beside the finite-element model above (README's table; not a test:
    ``python tests/test_appendage_features.py``)."""
    from flexmex.derive.spec import load_spacecraft

    sc = load_spacecraft(REPO / "configs" / "boomsat.toml")
    model = derive(sc)
    lines = ["| appendage | features | derivation (Hz), file's modes | finite elements (Hz) |", "|---|---|---|---|"]
    for k, (a, asym) in enumerate(zip(sc.appendages, model.appendages)):
        idx = [model.index(s.name, "velocities") for s in asym.mu]
        subs = {v.symbol: v.default for v in model.params}
        subs.update({s: 0 for s in asym.nu})
        M = np.array(model.Phi.extract(idx, idx).xreplace(subs).evalf(17), dtype=float)
        K = np.array(sp.hessian(model.V_appendages[k], list(asym.nu)).xreplace(subs).evalf(17), dtype=float)
        w = np.sort(np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)))
        secs = [(s.length, s.rho, s.EI, s.EI_n) for s in a.segments] or [(a.length, a.rho, a.EI, a.EI_n)]
        R = np.column_stack([np.array(a.direction) / a.length, np.cross(a.normal, a.direction) / a.length, a.normal])
        J = R.T @ np.array(a.tip_inertia if a.tip_inertia else np.zeros((3, 3))) @ R
        fe = fe_cantilever(secs, 40, m_tip=a.tip_mass or 0.0, J_uu=J[1, 1], J_nn=J[2, 2], J_un=J[1, 2])
        feats = ", ".join(f for f, on in (("tip body", a.tip_mass), ("two planes", a.modes_n),
                                          (f"{len(a.segments)} sections", a.segments)) if on)
        lines.append(f"| {a.name} | {feats} | {', '.join(f'{x / (2 * math.pi):.3f}' for x in w)} | "
                     f"{', '.join(f'{x / (2 * math.pi):.3f}' for x in fe[:len(w)])} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(boomsat_cantilever_table())
