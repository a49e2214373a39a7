"""CasADi functions (flexmex.derive.emit.casadi) against the numpy reference (flexmex.derive.numeric).

Every function at 20 random states and parameter perturbations for every shipped
spacecraft (1 assumed mode per appendage for the sweep, plus a check at the shipped mode
counts); the AD Jacobians of rhs against central finite differences; the structured
(Schur/Cholesky) solve on a random SPD matrix with coupled blocks; the converter; the
serialization round trip; and the compact generalized-force forms that equations.md prints.
"""
from __future__ import annotations

import re
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from flexmex.derive.emit import casadi as ce
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

REPO = Path(__file__).resolve().parent.parent
CONFIGS = sorted(p.stem for p in (REPO / "configs").glob("*.toml"))
RTOL = 1e-12
N_SAMPLES = 20

_CACHE: dict = {}


def _setup(name: str, modes):
    key = (name, modes)
    if key not in _CACHE:
        sc = load_spacecraft(REPO / "configs" / f"{name}.toml", modes_override=modes)
        model = derive(sc)
        _CACHE[key] = (model, model.numeric(), ce.build(model))
    return _CACHE[key]


def _group(name: str) -> str:
    """Variable family: h_ga_2 -> h_ga, omega_x -> omega, nu_1_2 -> nu, J_xy -> J."""
    return re.sub(r"(_([xyz]{1,2}|\d+))+$", "", name)


def _assert_close(got, ref, names=None, what=""):
    got = np.asarray(got, float).ravel()
    ref = np.asarray(ref, float).ravel()
    assert got.shape == ref.shape, what
    assert np.all(np.isfinite(got)), what
    floor = 1e-8 * max(np.abs(ref).max(initial=0.0), 1e-300)
    groups: dict[str, list[int]] = {}
    for i in range(len(ref)):
        groups.setdefault(_group(names[i]) if names else "", []).append(i)
    for g, idx in groups.items():
        err = np.abs(got[idx] - ref[idx]).max()
        scale = max(np.abs(ref[idx]).max(), floor)
        assert err <= RTOL * scale, f"{what} [{g}]: error {err:.3e} vs scale {scale:.3e} (rel {err / scale:.2e})"


def _random_point(model, nm, rng, perturb=True):
    gim = [d for d in model.devices if d.gimballed]
    spin = [d for d in model.devices if d.free_spin]
    nmod = sum(len(a.nu) for a in model.appendages)
    p = nm.default_params()
    if perturb:
        p = p * (1.0 + 0.05 * rng.standard_normal(len(p)))
        for i, v in enumerate(model.params):
            if v.name in ("c_x", "c_y", "c_z"):         # a small first moment (PD kept)
                p[i] += 1e-3 * p[model.index("m")] * rng.standard_normal()
    x = nm.state_from(p=p, q=rng.standard_normal(4), omega=0.05 * rng.standard_normal(3),
                      v=0.1 * rng.standard_normal(3), delta=rng.uniform(-np.pi, np.pi, len(gim)),
                      delta_dot=0.2 * rng.standard_normal(len(gim)),
                      omega_swr=list(100.0 * rng.standard_normal(len(spin))),
                      nu=0.05 * rng.standard_normal(nmod), mu=0.05 * rng.standard_normal(nmod))
    u = rng.standard_normal(nm.nu)
    return x, u, p


def _check_all(model, nm, fns, x, u, p):
    st = [v.name for v in model.states]
    ve = [v.name for v in model.velocities]
    outn = [o[0] for o in model.outputs]
    _assert_close(fns["rhs"](x, u, p), nm.rhs(x, u, p), st, "rhs")
    _assert_close(fns["phi"](x, p), nm.phi(x, p), None, "phi")
    _assert_close(fns["p0"](x, p), nm.p0(x, p), ve, "p0")
    _assert_close(fns["velocities"](x, p), nm.velocities(x, p), ve, "velocities")
    T, V = fns["energy"](x, p)
    Tn, Vn = nm.energy(x, p)
    _assert_close(T, Tn, None, "T")
    _assert_close(V, Vn, None, "V")
    _assert_close(fns["power"](x, u, p), nm.power(x, u, p), None, "power")
    _assert_close(fns["outputs"](x, p), nm.outputs(x, p), outn, "outputs")


@pytest.mark.parametrize("name", CONFIGS)
def test_random_sweep_one_mode(name):
    model, nm, cm = _setup(name, 1)
    rng = np.random.default_rng(1997 + CONFIGS.index(name))
    for _ in range(N_SAMPLES):
        _check_all(model, nm, cm.functions, *_random_point(model, nm, rng))


@pytest.mark.parametrize("name", CONFIGS)
def test_shipped_modes(name):
    model, nm, cm = _setup(name, None)
    rng = np.random.default_rng(7)
    _check_all(model, nm, cm.functions, *_random_point(model, nm, rng, perturb=False))
    _check_all(model, nm, cm.functions, *_random_point(model, nm, rng, perturb=True))
    # at rest (the file's initial condition) the velocities come back: omega = v = 0 to
    # round-off of the rotor momenta, the rotor rates exactly as put in
    x = nm.state_from()
    vb = np.asarray(cm.functions["velocities"](x, nm.default_params())).ravel()
    ref = nm.velocities(x)
    assert np.abs(vb - ref).max() <= 1e-12 * max(np.abs(ref).max(), 1.0)
    assert np.abs(vb[:6]).max() <= 1e-12 * max(np.abs(vb).max(), 1.0)
    assert np.array_equal(np.asarray(cm.functions["default_params"]()["p"]).ravel(), nm.default_params())


@pytest.mark.parametrize("name", CONFIGS)
def test_rhs_jacobian_vs_finite_differences(name):
    model, nm, cm = _setup(name, 1)
    rng = np.random.default_rng(11)
    x, u, p = _random_point(model, nm, rng)
    rhs = cm.functions["rhs"]
    A = np.asarray(cm.functions["rhs_jac_x"](x, u, p))
    B = np.asarray(cm.functions["rhs_jac_u"](x, u, p))
    f = lambda xx, uu: np.asarray(rhs(xx, uu, p)).ravel()
    for M, arg, n in ((A, 0, len(x)), (B, 1, len(u))):
        fd = np.zeros_like(M)
        for j in range(n):
            base = [x.copy(), u.copy()]
            h = 1e-6 * max(1.0, abs(base[arg][j]))
            plus, minus = [b.copy() for b in base], [b.copy() for b in base]
            plus[arg][j] += h
            minus[arg][j] -= h
            fd[:, j] = (f(*plus) - f(*minus)) / (2 * h)
        scale = np.abs(M).max()
        assert np.abs(M - fd).max() <= 1e-6 * scale, f"{name}: AD vs FD {np.abs(M - fd).max() / scale:.2e}"


def test_loaded_jacobians_equal_built():
    model, nm, cm = _setup("pyramid4", None)
    loaded = ce.deserialize(ce.serialize(cm.functions))
    assert list(loaded) == list(ce.FUNCTION_NAMES)
    x, u, p = _random_point(model, nm, np.random.default_rng(3))
    for n in ("rhs_jac_x", "rhs_jac_u"):
        assert np.array_equal(np.asarray(loaded[n](x, u, p)), np.asarray(cm.functions[n](x, u, p)))


@pytest.mark.parametrize("name", ["pyramid4", "smallsat_cmg"])
def test_serialization_deterministic_and_round_trip(name, tmp_path):
    model, nm, cm = _setup(name, 1)
    b1 = ce.serialize(cm.functions)
    b2 = ce.serialize(ce.build(model).functions)          # a fresh build, same process
    assert b1 == b2
    path = tmp_path / f"{name}.casadi"
    path.write_bytes(b1)
    via_file = {f.name(): f for f in ca.FileDeserializer(str(path)).unpack()}
    assert sorted(via_file) == sorted(ce.SERIALIZED)
    loaded = ce.load(path)
    x, u, p = _random_point(model, nm, np.random.default_rng(5))
    args = {"x": x, "u": u, "p": p}
    for fname, f in cm.functions.items():
        ins = {k: args[k] for k in f.name_in()}
        a, b = loaded[fname].call(ins), f.call(ins)
        for k in b:
            assert np.array_equal(np.asarray(a[k]), np.asarray(b[k])), (fname, k)


def test_functions_are_pure_sx_with_named_io():
    model, nm, cm = _setup("smallsat_mw", 1)
    f = cm.functions
    assert f["rhs"].name_in() == ["x", "u", "p"] and f["rhs"].name_out() == ["xdot"]
    assert f["phi"].name_in() == ["x", "p"] and f["phi"].name_out() == ["Phi"]
    assert f["velocities"].name_out() == ["vbar"]
    assert f["energy"].name_out() == ["T", "V"]
    assert f["power"].name_in() == ["x", "u", "p"] and f["power"].name_out() == ["P"]
    assert f["outputs"].name_out() == ["y"]
    for fn in f.values():
        assert fn.is_a("SXFunction") and not fn.has_free()
    assert f["phi"].size_out(0) == (len(model.velocities),) * 2


# ----------------------------------------------------------------------------- the solve

def test_structured_solve_with_coupled_blocks():
    """Dense Cholesky blocks inside D (the shipped configs all have diagonal D)."""
    rng = np.random.default_rng(42)
    n = 12
    blocks = [[6, 7, 8], [9], [10, 11]]
    pattern = np.zeros((n, n), bool)
    pattern[:6, :] = pattern[:, :6] = True
    for b in blocks:
        for i in b:
            for j in b:
                pattern[i, j] = True
    pattern[0, 9] = pattern[9, 0] = False                 # a structural zero in C
    M = rng.standard_normal((n, n)) * pattern
    A = M @ M.T * pattern + n * np.eye(n)                 # SPD with the block pattern
    A = (A + A.T) / 2
    s = ca.SX.sym("a", n, n)
    bs = ca.SX.sym("b", n)
    Phi = [[s[i, j] if pattern[i, j] else None for j in range(n)] for i in range(n)]
    sol = ce.structured_solve(Phi, pattern.tolist(), list(range(6)), blocks, [bs[i] for i in range(n)])
    f = ca.Function("solve", [s, bs], [ca.vertcat(*sol)])
    b = rng.standard_normal(n)
    got = np.asarray(f(A, b)).ravel()
    ref = np.linalg.solve(A, b)
    assert np.abs(got - ref).max() <= 1e-13 * np.abs(ref).max()
    # no symbolic inverse: nothing but arithmetic and sqrt in the graph
    ops = {f.instruction_id(k) for k in range(f.n_instructions())}
    allowed = {ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST, ca.OP_ADD, ca.OP_SUB, ca.OP_MUL, ca.OP_DIV,
               ca.OP_SQRT, ca.OP_SQ, ca.OP_NEG}
    assert ops <= allowed, ops - allowed


def test_block_structure_from_zero_pattern():
    model, _, cm = _setup("smallsat_cmg", None)
    st = cm.structure
    assert st["rigid"] == list(range(6))
    flat = [k for b in st["blocks"] for k in b]
    assert flat == list(range(6, len(model.velocities)))
    for b1 in st["blocks"]:
        for b2 in st["blocks"]:
            if b1 is not b2:
                assert all(model.Phi[i, j] == 0 for i in b1 for j in b2)


def test_not_positive_definite_gives_nan():
    model, nm, cm = _setup("pyramid4", None)
    p = nm.default_params()
    p[model.index("m")] = -1.0                            # Phi indefinite
    x = nm.state_from()
    v = np.asarray(cm.functions["velocities"](x, p)).ravel()
    assert np.isnan(v).any()


# ----------------------------------------------------------------------------- the converter

def test_converter_elementary():
    a, b = sp.symbols("a b", real=True)
    A, B = ca.SX.sym("A"), ca.SX.sym("B")
    conv = ce.SXConverter({a: A, b: B})
    exprs = [a + b / 3, a ** 2 * b ** -3, sp.sqrt(a) + 1 / sp.sqrt(b), sp.sin(a) * sp.cos(b) - sp.Rational(7, 9),
             sp.Float("0.78299175603962584", 17) * a ** 5, a ** sp.Rational(3, 2), sp.pi * a, sp.exp(-a) * sp.tan(b)]
    f = ca.Function("f", [A, B], [ca.vertcat(*[conv(e) for e in exprs])])
    va, vb = 0.7, 1.3
    got = np.asarray(f(va, vb)).ravel()
    ref = np.array([float(e.subs({a: va, b: vb})) for e in exprs])
    assert np.abs(got - ref).max() <= 1e-15 * np.abs(ref).max()
    assert float(ce.SXConverter({})(sp.Rational(1, 3))) == 1 / 3
    with pytest.raises(ce.ConversionError):
        conv(sp.Function("g")(a))
    with pytest.raises(ce.ConversionError):
        conv(sp.Symbol("unknown"))


# ----------------------------------------------------------------------------- equations.md claims

@pytest.mark.parametrize("name", ["pyramid4", "smallsat_mw", "smallsat_cmg"])
def test_compact_generalized_forces(name):
    """Q_delta = 1/2 v' dPhi/ddelta v + dp0/ddelta . v ; Q_nu = 1/2 v' dPhi/dnu v - dV/dnu."""
    model, nm, cm = _setup(name, 1)
    rng = np.random.default_rng(13)
    x, u, p = _random_point(model, nm, rng)
    vb = nm.velocities(x, p)
    gim = [d for d in model.devices if d.gimballed]
    coords = [(d.delta.name, "delta", i) for i, d in enumerate(gim)]
    coords += [(s.name, "nu", k) for k, s in enumerate(s for a in model.appendages for s in a.nu)]
    Qd, Qn = nm.Q_delta(x, vb, p), nm.Q_nu(x, vb, p)
    for cname, kind, k in coords:
        j = model.index(cname)
        h = 1e-6
        xp, xm = x.copy(), x.copy()
        xp[j] += h
        xm[j] -= h
        dPhi = (nm.phi(xp, p) - nm.phi(xm, p)) / (2 * h)
        dp0 = (nm.p0(xp, p) - nm.p0(xm, p)) / (2 * h)
        quad, lin = 0.5 * vb @ dPhi @ vb, dp0 @ vb
        compact = quad + lin
        if kind == "delta":
            ref = Qd[k]
        else:
            compact -= (nm.energy(xp, p)[1] - nm.energy(xm, p)[1]) / (2 * h)
            ref = Qn[k]
        scale = max(abs(ref), abs(quad), abs(lin), 1e-12)
        assert abs(compact - ref) <= 1e-6 * scale, (cname, compact, ref)


def test_direct_ops_are_casadis_operators():
    """The converter's ``SX.binary``/``SX.unary`` calls build the same nodes as CasADi's
    operators: a program mixing every operation (constants, 0/1 operands that CasADi
    simplifies, repeated bases, powers) serializes to the same bytes both ways, and the
    converter's unary table is the operator table's."""
    a, b, c = (ca.SX.sym(n) for n in "abc")
    one, zero, two = ca.SX(1.0), ca.SX(0.0), ca.SX(2.5)

    def program(add, sub, mul, div, sqrt, cpow, un):
        t = add(mul(a, b), div(c, a))
        t = sub(t, mul(one, sub(b, zero)))
        t = add(t, div(one, sqrt(add(mul(a, a), two))))
        t = mul(t, cpow(c, ca.SX(3.0)))
        t = add(t, div(one, cpow(b, ca.SX(-1.5))))
        for f in (sp.sin, sp.cos, sp.tan, sp.exp, sp.log, sp.atan, sp.sinh, sp.cosh, sp.tanh, sp.Abs):
            t = add(t, un(f, mul(t, two)))
        return ca.Function("f", [a, b, c], [t, sub(t, t), div(t, one)])

    ops = program(lambda x, y: x + y, lambda x, y: x - y, lambda x, y: x * y, lambda x, y: x / y,
                  ca.sqrt, lambda x, y: ca.constpow(x, float(y)), lambda f, x: ce._UNARY[f](x))
    direct = program(ce._add, ce._sub, ce._mul, ce._div, ce._sqrt,
                     lambda x, y: ce._binary(ca.OP_CONSTPOW, x, y),
                     lambda f, x: ce._unary(ce._UNARY_OP[f], x))
    assert direct.serialize() == ops.serialize()
    assert set(ce._UNARY_OP) == set(ce._UNARY)
    x = ca.SX.sym("x")
    for f, op in ce._UNARY_OP.items():
        assert str(ce._unary(op, x)) == str(ce._UNARY[f](x)), f
    s = ce.SXConverter({sp.Symbol("x"): x})
    X, Y = sp.Symbol("x"), sp.Symbol("y")
    y = ca.SX.sym("y")
    s.memo[Y] = y
    for e, ref in ((X ** -2, 1.0 / (x * x)), (1 / sp.sqrt(X), 1.0 / ca.sqrt(x)),
                   (X ** 3, ca.constpow(x, 3.0)), (X ** -5, 1.0 / ca.constpow(x, 5.0)),
                   (X ** sp.Rational(3, 2), ca.constpow(x, 1.5)), (X * Y / (X + Y), (x * y) / (x + y)),
                   (sp.cos(X) * Y ** -1, ca.cos(x) / y)):
        assert str(e.args) and ca.Function("g", [x, y], [s(e)]).serialize() == \
            ca.Function("g", [x, y], [ref]).serialize(), e
