"""The generation shortcuts return exactly what sympy returns (same expression tree, same text):
the memoized derivative of the derivation (flexmex.derive.model._Diff), the sums over the bodies
(_sum0), T at vbar = 0 in equations.md (_at_zero), the free symbols over the DAG
(flexmex.derive.model.free_symbols), the C printer's doprint without sympy's replace walk, the
emitter's product through products (_fmul), the derivation's product of two factors
(flexmex.derive.energy._product) and the value numbering's renaming (_xreplace)."""
from __future__ import annotations

from functools import reduce
from pathlib import Path

import pytest
import sympy as sp
from sympy.printing.c import C99CodePrinter

from flexmex.derive import model as dmodel
from flexmex.derive.emit import c as cemit
from flexmex.derive.emit import equations_md
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cmg():
    return derive(load_spacecraft(REPO / "configs" / "smallsat_cmg.toml"))


def _synthetic():
    x, y, z = sp.symbols("x y z", real=True)
    w = sp.Symbol("w")
    f = sp.Float("0.12345678901234567", 17)
    return (x, y, z, w), [
        f * x ** 2 * y + sp.Rational(1, 3) * x * sp.sin(y) - 2 * x * z ** 3,
        (x + y) ** -2 * z + sp.cos(x * y) / (1 + x ** 2),
        x * y * z * (x - y) * f + x ** sp.Rational(3, 2) * w,
        f * x * (f * y + z) * (2.5 * x + 1) - f * y,
        sp.Integer(7) + w * x,
    ]


def test_diff_is_sympys(cmg):
    """_Diff(e, c) is e.diff(c), node for node (srepr), on smallsat_cmg's Phi entries and xdot in
    a gimbal angle and two modal amplitudes, on its T in two velocities, and on expressions with powers,
    rationals, floats and functions."""
    D = dmodel._Diff()
    config = [d.delta for d in cmg.devices if d.gimballed][:1] + [s for a in cmg.appendages for s in a.nu][:2]
    assert len(config) == 3
    exprs = [e for e in cmg.Phi if e != 0] + list(cmg.xdot)
    n = 0
    for c in config:
        for e in exprs:
            if c in e.free_symbols:
                assert sp.srepr(D(e, c)) == sp.srepr(e.diff(c)), (e, c)
                n += 1
    assert n > 20
    for s in list(cmg.vbar)[:2]:
        assert sp.srepr(D(cmg.T, s)) == sp.srepr(cmg.T.diff(s))
    syms, es = _synthetic()
    for e in es:
        for s in syms:
            assert sp.srepr(D(e, s)) == sp.srepr(e.diff(s)), (e, s)
    assert D(es[0], sp.Symbol("unused")) is sp.S.Zero


def test_sum0_is_the_left_fold():
    x, y, z = sp.symbols("x y z", real=True)
    f = [sp.Float(v, 17) for v in ("0.1", "0.2", "0.30000000000000004", "-0.6")]
    terms = [f[0] * x * y + z, f[1] * x * y - f[3] * z, x + f[2] * x * y, f[3] * x * y + 3, -x - 3]
    fold = reduce(lambda a, b: a + b, terms, sp.Integer(0))
    assert sp.srepr(dmodel._sum0(terms)) == sp.srepr(fold)
    assert dmodel._sum0([]) == 0


def test_at_zero_is_xreplace(cmg):
    vbar = list(cmg.vbar)
    zero = {s: 0 for s in vbar}
    assert sp.srepr(equations_md._at_zero(cmg.T, vbar)) == sp.srepr(cmg.T.xreplace(zero))
    # derive's T0 (at_zero with the memos of the bodies' ell, which equations.md prints) too
    assert cmg.T0 != 0 and _tree(cmg.T0) == _tree(cmg.T.xreplace(zero))
    # an infinity made by the substitution: 0 * zoo is nan, as xreplace gives it
    v, w, x = sp.symbols("v w x", real=True)
    for e in (v / w + x, x * v / w + x ** 2, x / v + v * x, sp.cos(v) * x + v * w * x):
        assert sp.srepr(equations_md._at_zero(e, [v, w])) == sp.srepr(e.xreplace({v: 0, w: 0})), e


def test_free_symbols_over_the_dag(cmg):
    memo: dict = {}
    for e in list(cmg.xdot) + [e for e in cmg.Phi if e != 0] + [cmg.T, sp.Integer(3), sp.Float(1.5)]:
        assert dmodel.free_symbols(e, memo) == e.free_symbols
    x = sp.Symbol("x")
    d = sp.Derivative(sp.Function("f")(x), x) * x      # a class with its own free_symbols
    assert dmodel.free_symbols(d, memo) == d.free_symbols


def test_printer_doprint_is_sympys(cmg):
    """_Printer.doprint gives C99CodePrinter.doprint's text, with and without its fallbacks (an
    re() node, a number constant to declare)."""
    names = {v.symbol: f"x[{i}]" for i, v in enumerate(cmg.states)}
    names.update({v.symbol: f"p[{i}]" for i, v in enumerate(cmg.params)})
    pr = cemit._Printer(names)
    syms, es = _synthetic()
    es = es + [e for e in cmg.xdot if cemit.count_ops(e) < 200] + [sp.pi * syms[1] + 1]
    for e in es:
        assert pr.doprint(e) == C99CodePrinter.doprint(pr, e), e
    zc = sp.Symbol("zc")                               # complex: re() stays, sympy's own path
    assert cemit._has_re(sp.cos(sp.re(zc) * syms[0]) + 1) and not cemit._has_re(es[0])


def test_fmul_through_products_is_sympys():
    """_fmul with products among its factors (sympy's flatten extends by their arguments;
    rational coefficients multiplied) is sympy's Mul node for node, with and without
    distribution, on the shapes where a direct build would go wrong: two or more numbers
    (rational: multiplied; a float: sympy's), a product 1 or 0, equal bases across the
    products, a number beside a single sum (sympy's 2-argument rule)."""
    from sympy.core.parameters import distribute

    x, y, z = sp.symbols("x y z", real=True)
    s, t = sp.symbols("fmx_t3 fmx_pd1")
    half, f = sp.Rational(1, 2), sp.Float("0.25", 17)
    cases = [(x, -y), (-x, -y), (t, -s), (2 * x, 3 * y), (half, 2 * y), (-x, -1), (x, -x),
             (x ** 2, -x), (f * x, 2 * y), (f * x, -y), (x, y * z), (2, -3 * x * y), (-1, x * y),
             (3, x * (y + z)), (-2 * x, y + z), (x, -y, -z, half), (x * sp.sin(y), -sp.cos(y)),
             (sp.sqrt(2) * x, -y), (0, -x), (-x,), (sp.exp(x) * y, -sp.exp(z)),
             (1, x, y), (x, 1, 1), (1, 1), (1, x), (1, 2, x + y), (1, f, x), (f, 1, 1, x), (1, -1, x * y),
             (-1, -x * y), (half, 2 * x * y), (-1, -x), (2, half * (x + y)), (1, x, x), (1, f * x, 2 * y)]
    for dist in (True, False):
        with distribute(dist):
            for fs in cases:
                fs = [sp.sympify(a) for a in fs]
                assert sp.srepr(cemit._fmul(*fs)) == sp.srepr(sp.Mul(*fs)), (dist, fs)


def _tree(e):
    """The expression as stored, node for node: class and arguments in their stored order (srepr
    prints a product's factors sorted, so it would not see a different order)."""
    if not e.args:
        return sp.srepr(e)
    return (type(e).__name__,) + tuple(_tree(a) for a in e.args)


def test_product_is_sympys(monkeypatch):
    """The derivation's two-factor product (flexmex.derive.energy._product, used by _matmul) is
    sympy's ``a * b`` node for node: on the shapes where a direct build would go wrong (a
    number, two numbers, a number beside a single sum, a float 1.0, equal bases across the
    factors, numeric bases, exp, I) with and without distribution, and on every product
    smallsat_cmg's derivation makes (recorded)."""
    from sympy.core.parameters import distribute

    from flexmex.derive import energy

    x, y, z = sp.symbols("x y z", real=True)
    w = sp.Symbol("w")
    half, f, one_f = sp.Rational(1, 2), sp.Float("0.25", 17), sp.Float("1.0", 17)
    cases = [(x, y), (x * y, z), (2 * x, y), (2 * x, y + z), (x, 2 * (y + z)), (2 * x, 3 * y), (f * x, y * z),
             (f * x, 2 * y), (one_f * x, y), (x * y, x), (x ** 2, x * y), (x * y, (x + y) ** -1),
             (x + y, (x + y) ** -2 * z), (sp.sqrt(2) * x, y), (x, sp.sqrt(3) * y), (sp.exp(x), y * sp.exp(z)),
             (sp.I * x, y), (sp.I * x, sp.I * y), (2, x + y), (x + y, half), (-x, y + z), (-x, -y), (-1 * x * y, z),
             (sp.sin(x) * y, sp.cos(x) * z), (sp.sin(x) * y, sp.sin(x) * z), (x, w), (w * x, w), (x + y, x + y),
             (x + y, y + z), (-(x + y), z), (0 * x + y, z), (x ** half, x ** -half * y), (f * (x + y), z),
             (x * y * z, w * (x + y)), (sp.S.One, x), (x, sp.S.One), (sp.S.Zero, x), (sp.sqrt(2) * x, sp.sqrt(3) * y),
             (2 ** x * y, 2 ** z), (sp.E * x, sp.exp(y) * z),
             # a base on both sides: exponents added (0, 1, 2, -1), what is left a number beside a sum or one factor
             (x / w, w * y), (f * x / w, w * y), (x * w, w * y), (x / w ** 2, w * y), (x ** 2 * y, x ** -2 * z),
             (2 / w, w * (x + y)), (f / w * x, w), (x / w, w), (x / w, w * (y + z)), (f * (x + y) / w, w * z),
             ((x + y) ** -1 * z, (x + y) * w), ((x + y) * z, (x + y) * w), ((one_f * x + 2.0 * y) * z, (one_f * x + 2.0 * y) * w),
             (sp.cos(x) ** 2 * y, sp.cos(x) ** -1 * z), (x ** half * y, x * z), (x ** w * y, x * z),
             (sp.Abs(x) * y, sp.Abs(x) * z), (x * sp.Abs(x), sp.Abs(x) * z)]
    for dist in (True, False):
        with distribute(dist):
            for a, b in cases:
                a, b = sp.sympify(a), sp.sympify(b)
                assert _tree(energy._product(a, b)) == _tree(a * b), (dist, a, b)
                assert _tree(energy._product(b, a)) == _tree(b * a), (dist, b, a)
    seen = []
    real = energy._product
    monkeypatch.setattr(energy, "_product", lambda a, b: seen.append((a, b)) or real(a, b))
    derive(load_spacecraft(REPO / "configs" / "smallsat_cmg.toml"))
    assert len(seen) > 500
    for a, b in seen:
        assert _tree(real(a, b)) == _tree(a * b), (a, b)


def _value_number_xreplace(stmts):
    """_value_number as it was written with sympy's xreplace (the reference)."""
    subs: dict = {}
    seen: dict = {}
    out = []
    for nd in stmts:
        e = nd.expr
        if subs and not subs.keys().isdisjoint(e.free_symbols):
            e = e.xreplace(subs)
        if isinstance(nd.lhs, str) or nd.pivot:
            out.append(cemit.Stmt(nd.lhs, e, nd.pivot))
            continue
        hit = seen.get(e)
        if hit is not None:
            subs[nd.lhs] = hit
            continue
        if e.is_Symbol or e.is_Number or (cemit.INLINE_NEGATIONS and cemit._is_negated_symbol(e)):
            subs[nd.lhs] = e
            continue
        seen[e] = nd.lhs
        out.append(cemit.Stmt(nd.lhs, e, nd.pivot))
    return out


def _srepr_program(stmts):
    # srepr for the Floats' precision and the names, _tree for the stored argument order (which
    # srepr does not show: it prints a product's factors sorted)
    return [(str(nd.lhs), sp.srepr(nd.expr), _tree(nd.expr), nd.pivot) for nd in stmts]


def test_value_number_is_the_xreplace_one(cmg, monkeypatch):
    """The value numbering's renaming over the DAG (_xreplace, memoized) gives the statements
    of the xreplace version node for node on smallsat_cmg's two Jacobian programs (their first
    sixths: sympy's xreplace is the slow part), and on a
    program that reads a temporary before the statement that renames it (the memo is
    dropped then: without that, the second read keeps the stale product)."""
    seen = []
    vn = cemit._value_number
    monkeypatch.setattr(cemit, "_value_number", lambda stmts: seen.append(list(stmts)) or vn(stmts))
    monkeypatch.setattr(cemit, "FUSED_VALUE_NUMBER", False)     # the pass after forward_jacobian
    cemit.build(cmg, "configs/smallsat_cmg.toml", "0")
    assert len(seen) == 2 and all(len(p) > 500 for p in seen)
    from sympy.core.parameters import distribute

    with distribute(False):              # as build runs it
        for prog in seen:                # (a prefix of a program is a program: 1/6 of each)
            prog = prog[:len(prog) // 6]
            assert _srepr_program(vn(prog)) == _srepr_program(_value_number_xreplace(prog))
        x, s0, s1 = sp.symbols("x s0 s1")
        t0, t2 = sp.symbols("fmx_t0 fmx_t2")
        prog = [cemit.Stmt(t0, s0), cemit.Stmt("y[0]", t2 * x + t0), cemit.Stmt(t2, -s1),
                cemit.Stmt("y[1]", t2 * x + t0 + 1)]
        got = vn(prog)
        assert _srepr_program(got) == _srepr_program(_value_number_xreplace(prog))
        assert got[-1].expr == -s1 * x + s0 + 1


def test_fused_value_numbering_is_the_pass_after(cmg, monkeypatch):
    """forward_jacobian(value_number=True) (derive/emit/c.py, FUSED_VALUE_NUMBER: the value
    numbering done as the derivative statements are made, renaming only those built from a
    substituted atom) gives the program of forward_jacobian followed by the _value_number pass,
    statement for statement (srepr: names, Floats; _tree: stored argument orders) and with the same nonzero
    patterns, on smallsat_cmg's two Jacobian programs (rhs: Jx, Ju; outputs: Jy) -- and the
    renaming matters there (the pass drops statements and renames more than 50 of those it keeps)."""
    calls = []
    jp = cemit._jac_program
    monkeypatch.setattr(cemit, "_jac_program", lambda *a: calls.append(a) or jp(*a))
    cemit.build(cmg, "configs/smallsat_cmg.toml", "0")
    assert len(calls) == 2
    from sympy.core.parameters import distribute

    with distribute(False):              # as build runs it
        for base, seeds, out_row, blocks in calls:
            got = {}
            for fused in (False, True):
                monkeypatch.setattr(cemit, "FUSED_VALUE_NUMBER", fused)
                order, pats = jp(base, seeds, out_row, blocks)
                got[fused] = (_srepr_program(order), pats)
            assert got[True] == got[False]
            stmts, rows = cemit.forward_jacobian(base, seeds, out_row)
            kept = {nd.lhs: nd.expr for nd in cemit._value_number(stmts)}
            renamed = sum(1 for nd in stmts if nd.lhs in kept and kept[nd.lhs] != nd.expr)
            assert renamed > 50 and len(kept) < len(stmts), (renamed, len(kept), len(stmts))


def test_beam_T_terms_are_sympys_expand():
    """The beams' T built term by term (flexmex.derive.energy._beam_T_terms, _stepped_T_terms) is
    sympy's expand of the Ritz sum node for node (srepr: Float precision, Rationals, argument
    order), for the seed's uniform beam with 0, 1 and 3 modes and for stepped / two-plane beams."""
    from flexmex.derive import energy
    from flexmex.derive.modes import segment_integrals

    W, U, B = (sp.Matrix(sp.symbols(f"{n}_1_1:4", real=True)) for n in "WUB")
    rho, ln = sp.symbols("rho_1 l_1", real=True)

    def amps(pre, a, b):
        return sp.Matrix(sp.symbols(f"{pre}_1_{a}:{b}", real=True)) if b > a else sp.zeros(0, 1)

    for m in (0, 1, 3):
        nu, mu = amps("nu", 1, m + 1), amps("mu", 1, m + 1)
        G = energy.gram_matrix(m)
        got = energy._beam_T_terms(W, U, B, rho, ln, nu, mu, G)
        assert got is not None
        assert sp.srepr(got) == sp.srepr(energy._beam_T_sympy(W, U, B, rho, ln, nu, mu, G)), m
    n = 0
    for mu_c, mn_c in ((2, 0), (2, 2), (1, 3)):
        nu_u, mu_u = amps("nu", 1, mu_c + 1), amps("mu", 1, mu_c + 1)
        nu_n, mu_n = amps("nu", mu_c + 1, mu_c + mn_c + 1), amps("mu", mu_c + 1, mu_c + mn_c + 1)
        k = max(mu_c, mn_c)
        secs, stepped = _beam_sections(rho, k)
        for sections in (secs, stepped):
            args = (W, U, B, ln, sections, nu_u, mu_u, nu_n, mu_n)
            got = energy._stepped_T_terms(*args)
            assert got is not None
            assert sp.srepr(got) == sp.srepr(energy._stepped_T_sympy(*args)), (mu_c, mn_c, len(sections))
            n += 1
    assert n == 6


def _beam_sections(rho, k):
    """A uniform beam's one section and a stepped beam's two (on [0, 0.4] and [0.4, 1]), k modes."""
    from flexmex.derive import energy
    from flexmex.derive.modes import segment_integrals

    secs = [energy.uniform_section(rho, sp.Symbol("EI"), sp.Symbol("EIn"), k)]
    stepped = []
    for s, (a, b) in enumerate(((0.0, 0.4), (0.4, 1.0)), start=1):
        si = segment_integrals(k, a, b)
        z = tuple(energy._const(float(t)) for t in (si.z0, si.z1, si.z2))
        stepped.append(energy.Section(sp.Symbol(f"rho_1_{s}", real=True), None, None, z,
                                      si.m1, si.m2, si.M3, si.K))
    return secs, stepped


def test_dag_substitutions_are_xreplace(cmg):
    """at_zero over Phi's entries with shared memos (J at nu = 0, ell at vbar = 0) and
    _xreplace_dag (H's b substitution) give Matrix.xreplace's entries node for node."""
    nus = [s for a in cmg.appendages for s in a.nu]
    assert nus
    memo: dict = {}
    changed = 0
    for e in (cmg.Phi[0, 0], cmg.Phi[0, 4], cmg.Phi[1, 2]):
        ref = e.xreplace({s: 0 for s in nus})
        assert sp.srepr(dmodel.at_zero(e, nus, memo)) == sp.srepr(ref)
        changed += ref != e
    assert changed
    x, y, z = sp.symbols("x y z", real=True)
    H = sp.Matrix([[x * y + sp.Float(0.5, 17) * x ** 2, y * (x + z)], [sp.cos(x) * y, 3 * y]])
    rule = {x: y - z, y: sp.Rational(1, 3) * z + 1}
    got, ref = dmodel._xreplace_dag(H, rule), H.xreplace(rule)
    assert [sp.srepr(e) for e in got] == [sp.srepr(e) for e in ref]


def test_body_rows_are_T():
    """The bodies' ``rows`` (flexmex.derive.energy.Body: T's terms split by monomial of the local
    velocities) give, through flexmex.derive.model.quadratic_form_rows, the H that
    _quadratic_form_matrix reads off the body's T, node for node: the hub, a device's gimbal
    frame and rotor, the seed's uniform beam with 0, 1 and 3 modes (Floats from the modal
    integrals), stepped and two-plane beams; and a hub whose inertia is not symmetric has no
    rows (T is read as before)."""
    from flexmex.derive import energy
    from flexmex.derive.model import _quadratic_form_matrix, quadratic_form_rows
    from flexmex.derive.modes import segment_integrals

    vec = lambda n: sp.Matrix(sp.symbols(f"{n}_x {n}_y {n}_z", real=True))  # noqa: E731
    w, v = vec("omega"), vec("v")
    m = sp.Symbol("m", real=True)
    Iv = {(i, j): sp.Symbol(f"I_{i}{j}", real=True) for i in range(3) for j in range(i, 3)}
    I_sym = sp.Matrix(3, 3, lambda i, j: Iv[(min(i, j), max(i, j))])
    bodies = [energy.hub_body(m, vec("c"), I_sym, w, v)]
    I = sp.symbols("I_sw I_tw I_sg I_gg I_tg", real=True)
    a_s, a_t, a_g = vec("a_s"), vec("a_t"), vec("a_g")
    bodies += energy.device_bodies(1, w, a_s, a_t, a_g, sp.Symbol("dd", real=True), sp.Symbol("ws", real=True), *I)
    rho, ln = sp.symbols("rho_1 l_1", real=True)
    amps = lambda pre, a, b: sp.Matrix(sp.symbols(f"{pre}_1_{a}:{b}", real=True)) if b > a else sp.zeros(0, 1)  # noqa: E731
    for k in (0, 1, 3):
        bodies.append(energy.beam_body(1, w, v, vec("b"), vec("r"), vec("n"), rho, ln,
                                       amps("nu", 1, k + 1), amps("mu", 1, k + 1)))
    for mu_c, mn_c in ((2, 0), (2, 2), (1, 3)):
        k = max(mu_c, mn_c)
        secs, stepped = _beam_sections(rho, k)
        for sections in (secs, stepped):
            bodies.append(energy.stepped_beam_body(
                1, w, v, vec("b"), vec("r"), vec("n"), ln, sections, amps("nu", 1, mu_c + 1),
                amps("mu", 1, mu_c + 1), amps("nu", mu_c + 1, mu_c + mn_c + 1),
                amps("mu", mu_c + 1, mu_c + mn_c + 1)))
    floats = 0
    for bd in bodies:
        assert bd.rows is not None, bd.name
        got = quadratic_form_rows(len(bd.local), bd.rows)
        ref = _quadratic_form_matrix(bd.T, bd.local)
        assert [_tree(e) for e in got] == [_tree(e) for e in ref], bd.name
        floats += any(e.atoms(sp.Float) for e in got)
    assert floats >= 8                              # the beams' Float domain was met
    skew = energy.hub_body(m, vec("c"), sp.Matrix(3, 3, sp.symbols("J1:10", real=True)), w, v)
    assert skew.rows is None and skew.T.is_Add


def test_monomial_is_sympys():
    """flexmex.derive.model._monomial(c, pws) (the bodies' H coefficients) is ``sp.Mul(c, *pws)``
    node for node: numbers 1, -1, Rationals, Floats at two precisions, 1.0, 0, 0.0, oo, nan
    times symbols with various assumptions and names, integer powers, and the shapes left to
    sympy (a repeated base, x**-1, sqrt(x), a power of a sum, a noncommutative symbol)."""
    import random

    from flexmex.derive.model import _monomial

    rng = random.Random(1997)
    syms = [sp.Symbol(n, real=True) for n in ("rho_1", "l_1", "B_1_2", "nu_1_1", "nu_1_2", "I_xx", "c_z")]
    syms += [sp.Symbol("m", positive=True), sp.Symbol("a"), sp.Symbol("Z", real=True)]
    nums = [sp.S.One, sp.S.NegativeOne, sp.Rational(1, 2), sp.Rational(-3, 4), sp.Integer(2),
            sp.Float("0.12345678901234567", 17), sp.Float("-2.5", 30), sp.Float(1.0), sp.Float(-1.0)]
    odd = [sp.S.Zero, sp.Float(0.0), sp.oo, sp.nan, sp.Float("inf")]
    x, y = syms[0], syms[1]
    left = [[x, x ** 2], [x ** -1, y], [sp.sqrt(x), y], [(x + y) ** 2, y], [sp.Symbol("A", commutative=False), x]]
    n = 0
    for _ in range(400):
        k = rng.randint(1, 5)
        pws = [s if rng.random() < 0.6 else s ** rng.randint(2, 4) for s in rng.sample(syms, k)]
        for c in (rng.choice(nums), rng.choice(nums + odd)):
            assert _tree(_monomial(c, pws)) == _tree(sp.Mul(c, *pws)), (c, pws)
            n += 1
    for pws in left:
        for c in nums + odd:
            got, ref = _monomial(c, list(pws)), sp.Mul(c, *pws)
            assert (_tree(got), got.is_commutative) == (_tree(ref), ref.is_commutative), (c, pws)
    assert n == 800


def test_mul_n_is_sympys(monkeypatch):
    """flexmex.derive.energy._mul_n(args) (the derivation's rebuilt products: at vbar = 0, H's b
    substitution, the product rule) is ``sp.Mul(*args)`` node for node: on every call of a
    smallsat_cmg derivation and on the shapes where a direct build would go wrong (numbers 0,
    0.0, 1, 1.0, oo, nan, zoo and two numbers, a number beside a single sum, products among
    the arguments, a base twice, rational and zero exponents, numeric bases, exp, I, a
    noncommutative symbol, powers of sums and functions, evaluate=False)."""
    from sympy.core.parameters import evaluate

    from flexmex.derive import energy

    real = energy._mul_n
    calls = []

    def rec(args):
        calls.append(tuple(args))
        return real(args)

    monkeypatch.setattr(dmodel, "_mul_n", rec)
    derive(load_spacecraft(REPO / "configs" / "smallsat_cmg.toml"))
    monkeypatch.undo()
    assert len(calls) > 300
    x, y, z = sp.symbols("x y z", real=True)
    A = sp.Symbol("A", commutative=False)
    f = sp.Float("0.12345678901234567", 17)
    s = x + 2 * y
    odd = [(sp.S.Zero, x, y), (sp.Float(0.0), x, y), (sp.S.One, x, y), (sp.Float(1.0), x, y), (sp.oo, x, y),
           (sp.nan, x, y), (sp.zoo, x, y), (sp.Float("inf"), x, y), (2, f, x, y), (2, s), (f, s), (s, x),
           (2, x * y), (3, 2 * x * y), (x * y, z), (f * x, y), (x, x ** 2, y), (x, y * x), (x ** sp.Rational(1, 2), y),
           (x ** 0.5, y), (sp.Pow(x, 0, evaluate=False), y), (sp.Pow(2, x), y), (sp.exp(x), y), (sp.I, x, y), (A, x),
           (s ** 2, x), (s ** -1, f, y), ((f * x + 2.5 * y) ** -1, z), (sp.sin(x) ** 2, sp.sin(x)), (sp.sin(x) ** 2, y, 3),
           (sp.cos(x), sp.sin(x), sp.Rational(-1, 2)), ((x * y) ** 2, z), (sp.Pow(x ** 2, 3, evaluate=False), y), (x,)]
    cases = [tuple(sp.sympify(a) for a in c) for c in odd] + calls
    direct = 0
    for args in cases:
        got, ref = real(list(args)), sp.Mul(*args)
        assert (_tree(got), got.is_commutative) == (_tree(ref), ref.is_commutative), args
        direct += got is not ref
    assert direct > 200                      # built here, not by sympy (whose results are cached)
    with evaluate(False):
        assert _tree(real([x, 2, y])) == _tree(sp.Mul(x, 2, y))
