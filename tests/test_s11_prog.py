"""Session 11 (branch s11prog, derive/emit/c.py): shortcuts in the state programs' CSE round trip
and planning give what sympy gives -- products of plain symbols rebuilt without ``_fmul``
(c._mul_symbols), each planned statement's symbols recorded by the scheduler's walk
(Stmt.syms, c.stmt_symbols) instead of sympy's ``free_symbols``, a two-term sum's power built
unevaluated when no term can be infinite (c._never_infinite in c._fpow), and _TrigPoly's
coefficients through _fmul/_fadd."""
from __future__ import annotations

import dataclasses
import random

import pytest
import sympy as sp
from sympy.core.parameters import distribute

from flexmex.derive.emit import c


def _symbols():
    """Symbols whose names and assumptions order differently: equal-length and prefix names,
    digits past 9, assumption tuples of different lengths (the length is compared first)."""
    out = list(sp.symbols("x0:12")) + list(sp.symbols("fmx_t0:12")) + list(sp.symbols("a b ab ba"))
    out += [sp.Symbol("delta_1", real=True), sp.Symbol("delta_2", real=True),
            sp.Symbol("m", positive=True), sp.Symbol("x3", real=True), sp.Symbol("b", nonnegative=True)]
    return out


def test_mul_symbols_is_sympys_product():
    """On random lists of distinct symbols (with and without a leading or trailing number) the
    direct product equals sympy's Mul -- the same arguments in the same order -- and defers
    (None) whatever it does not build: a repeated symbol, a 0 or 1 factor, a non-symbol."""
    rnd = random.Random(11)
    syms = _symbols()
    numbers = [sp.Integer(-1), sp.Integer(2), sp.Rational(-1, 2), sp.Float(0.5), sp.Float(-2.25),
               sp.Float(1.0)]
    built = 0
    for _ in range(600):
        k = rnd.randint(1, 4)
        args = rnd.sample(syms, k)
        if rnd.random() < 0.5:
            args.insert(rnd.randint(0, len(args)), rnd.choice(numbers))
        with distribute(False):
            r = c._mul_symbols(list(args))
            ref = sp.Mul(*args)
        if r is None:
            assert len(args) == 1 and type(args[0]) is sp.Symbol, args    # a lone symbol: _fmul's
            continue
        built += 1
        assert r == ref and r.args == ref.args, (args, r, ref)
    assert built > 500
    x, y = sp.symbols("x y")
    for args in ([x, x], [x, y, x], [sp.S.Zero, x, y], [sp.S.One, x], [x, y ** 2], [x, sp.sin(y)],
                 [sp.Integer(2), sp.Integer(3), x], [sp.Dummy("d"), x], [sp.Symbol("nc", commutative=False), x],
                 [x]):
        assert c._mul_symbols(list(args)) is None, args


def test_mul_symbols_order_key_ties_break_like_compare():
    """The key (len(hc), hc) orders two Symbols as Basic.compare does, including symbols with
    the same name and different assumptions (compared by the length of the content first)."""
    syms = _symbols()
    for a in syms:
        for b in syms:
            if a == b:
                continue
            r = c._mul_symbols([a, b])
            want = (a, b) if a.compare(b) < 0 else (b, a)
            assert r.args == want, (a, b, r.args)


@pytest.fixture(scope="module")
def cmg():
    from flexmex.derive.emit.pipeline import CONFIG_DIR
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    return derive(load_spacecraft(CONFIG_DIR / "smallsat_cmg.toml"))


def test_planned_symbols_are_free_symbols(cmg):
    """Every statement of the four planned state programs of smallsat_cmg carries its symbols,
    and they are sympy's free_symbols of its expression; a Stmt not from the scheduler falls back
    to sympy's property."""
    st = c.analyse(cmg)
    with distribute(False):
        sp_ = c.prepared_split(cmg, st)
        direct = c.direct_rhs(cmg, st)
    n = 0
    for prog in (sp_.prepare, sp_.rhs, sp_.velocities, direct):
        for nd in prog:
            assert nd.syms is not None
            assert set(nd.syms) == nd.expr.free_symbols, nd
            assert c.stmt_symbols(nd) == nd.expr.free_symbols
            n += 1
    assert n > 500
    x, y, z, w = sp.symbols("x y z w")
    loose = c.Stmt("y[0]", x * y + 1)
    assert loose.syms is None and c.stmt_symbols(loose) == {x, y}
    recorded = c.Stmt(x, y)
    recorded.syms = frozenset({y})
    assert c.Stmt(x, y) == recorded                                 # syms is not part of equality
    # a statement remade with another expression does not carry the old record along
    assert c.stmt_symbols(dataclasses.replace(recorded, expr=z * w)) == {z, w}


def test_fpow_of_two_terms_is_sympys_power():
    """_fpow of random two-term sums whose terms are products and sums of symbols, numbers,
    sin and cos (the forms _never_infinite accepts) equals sympy's Pow, type and arguments; a
    term that may be infinite (a power with a negative exponent, exp, an infinite symbol) goes
    to sympy, which may evaluate it."""
    rnd = random.Random(5)
    x, y, z = sp.symbols("x y z")
    d = sp.Symbol("d", real=True)
    leaves = [x, y, z, d, sp.Integer(3), sp.Float(0.25), sp.Rational(-2, 3)]

    def term(depth=0):
        r = rnd.random()
        if depth > 1 or r < 0.3:
            return rnd.choice([x, y, z, d])
        if r < 0.5:
            return rnd.choice([sp.sin, sp.cos])(rnd.choice([x, d, x + y]))
        if r < 0.7:
            return sp.Mul(rnd.choice(leaves), term(depth + 1), term(depth + 1))
        if r < 0.8:
            return sp.Pow(term(depth + 1), rnd.choice([2, 3]))
        return sp.Add(term(depth + 1), term(depth + 1))

    done = 0
    with distribute(False):
        for _ in range(300):
            b = sp.Add(term(), term())
            if not (b.is_Add and len(b.args) == 2) or b.is_number:
                continue
            assert all(c._never_infinite(a) for a in b.args), b
            for k in (sp.Integer(2), sp.Integer(3), sp.Integer(-1), sp.Integer(-2)):
                r = c._fpow(b, k)
                ref = sp.Pow(b, k)
                assert type(r) is type(ref) and r == ref and r.args == ref.args, (b, k)
            done += 1
    assert done > 150
    inf = sp.Symbol("w", infinite=True)
    for t in (x ** -1, sp.exp(x), inf, sp.oo * x, sp.zoo, (x + y) ** -2, x ** sp.Rational(1, 2)):
        assert not c._never_infinite(t), t
    assert not c._never_infinite(sp.Mul(2, x ** -1, evaluate=False))
    assert c._fpow(inf + x, sp.Integer(2)) == sp.Pow(inf + x, 2)
    # a sum sympy evaluates: real + I*infinite squared is zoo (Add._eval_power's first test)
    w = sp.Symbol("w", extended_real=True, infinite=True)
    with distribute(False):
        b = d + sp.I * w
        assert sp.Pow(b, 2) is sp.zoo
        assert c._fpow(b, sp.Integer(2)) is sp.zoo


def test_trigpoly_coefficient_is_sympys():
    """_TrigPoly.coefficient (through _fmul/_fadd) equals sympy's Add of Mul of the rationals and
    powers (PolyRing.as_expr's form) on random parameter polynomials."""
    rnd = random.Random(3)
    params = list(sp.symbols("p0:6"))
    H = c.Hoister(params)
    tp = c._TrigPoly(H)
    for p in params:
        tp.gen(p)
    from fractions import Fraction

    with distribute(False):
        for _ in range(300):
            terms = {}
            for _ in range(rnd.randint(1, 4)):
                pm = tuple(sorted(rnd.randrange(len(params)) for _ in range(rnd.randint(0, 3))))
                terms[pm] = rnd.choice([1, -1, 2, -3, Fraction(1, 2), Fraction(-5, 3)])
            got = tp.coefficient(terms)
            ref = []
            for pm, v in terms.items():
                t = [sp.Rational(v.numerator, v.denominator) if isinstance(v, Fraction) else sp.Integer(v)]
                for s in sorted(set(pm)):
                    t.append(sp.Pow(tp.syms[s], pm.count(s)))
                ref.append(sp.Mul(*t))
            ref = sp.Add(*ref)
            assert got == ref and sp.srepr(got) == sp.srepr(ref), (terms, got, ref)


def test_cse_floats_is_cse_of_floats():
    """_cse_floats (plan and _cse_code: no walk for number symbols before the CSE) gives what
    cse of _numbers_as_floats_all gives -- with pi and E in the expressions (caught in cse's
    translation, converted, run again with the temporaries numbered from the start) and
    without -- under both distribute settings; other unsupported nodes still raise ValueError."""
    x, y, z = sp.symbols("x y z")
    with_pi = [sp.pi * x * y + sp.cos(x * y) * z, sp.E * (x * y + 2) + sp.pi / 2, x * y * sp.sin(z)]
    plain = [x * y + sp.cos(x * y) * z, 2 * (x * y + 3) + z, x * y * sp.sin(z)]
    for exprs in (with_pi, plain):
        for dist in (None, True, False):
            def gen():
                return (sp.Symbol(f"fmx_q{i}") for i in range(1000))

            with distribute(False):
                conv = c._numbers_as_floats_all([sp.sympify(e) for e in exprs])
                if dist is None:
                    ref = c.cse(conv, gen())
                else:
                    with distribute(dist):
                        ref = c.cse(conv, gen())
                got = c._cse_floats([sp.sympify(e) for e in exprs], gen(), dist=dist)
            assert sp.srepr(got) == sp.srepr(ref), (exprs, dist)
            assert got[0] and got[0][0][0] == sp.Symbol("fmx_q0")
            assert not any(a.is_NumberSymbol for e in got[1] for a in sp.preorder_traversal(e))
    with pytest.raises(ValueError, match="unsupported"):
        c._cse_floats([sp.pi * sp.Abs(x)], (sp.Symbol(f"fmx_q{i}") for i in range(9)))


def _share_sums_xreplace_all(repl, reduced):
    """share_sums as it was: every later expression through xreplace."""
    sums, out = {}, []
    for s, v in repl:
        if sums and v not in sums:
            v = v.xreplace(sums)
        out.append((s, v))
        if v.is_Add:
            sums.setdefault(v, s)
    if not sums:
        return out, reduced
    return out, [e if e in sums else e.xreplace(sums) for e in reduced]


def test_share_sums_skips_only_what_xreplace_leaves():
    """share_sums (xreplace only where _has_sum_of finds a sum to share) gives what xreplace of
    every expression gives, on random programs in which some definitions reappear as terms or
    factors (replaced) and most do not."""
    rnd = random.Random(7)
    xs = sp.symbols("x0:8")
    ts = sp.symbols("t0:40")
    replaced = 0
    with distribute(False):
        for _ in range(60):
            repl, defs = [], []
            for k in range(rnd.randint(3, 12)):
                pool = list(xs) + [t for t, _ in repl]
                a, b, c_ = rnd.sample(pool, 3)
                v = rnd.choice([a + b, a * b + c_, a * (b + c_), sp.sin(a) * b, a - b * c_, a * b + b * c_])
                if defs and rnd.random() < 0.3:
                    v = v * rnd.choice(defs) + rnd.choice(xs)        # an earlier sum, written out
                repl.append((ts[k], v))
                if v.is_Add:
                    defs.append(v)
            reduced = [rnd.choice(defs) * xs[0] if defs and rnd.random() < 0.5 else xs[1] * ts[0]
                       for _ in range(3)]
            got = c.share_sums(list(repl), list(reduced))
            ref = _share_sums_xreplace_all(list(repl), list(reduced))
            assert sp.srepr(got) == sp.srepr(ref)
            replaced += sum(1 for (_, v), (_, w) in zip(repl, got[0]) if v != w)
            replaced += sum(1 for e, f in zip(reduced, got[1]) if e != f)
    assert replaced > 20                       # the sharing happens, and matches


def test_exponential_products_go_to_sympy():
    """Products whose factors sympy's Mul merges through their exponent (exp and its sibling
    exp_polar, both ExpBase) are not built directly by the shortcuts: _fmul, energy._product and
    energy._mul_n give sympy's Mul, argument for argument (exp_polar(x)*exp_polar(2x) is
    exp_polar(3x); found by review, a shortcut had kept both factors)."""
    from flexmex.derive import energy
    x, y, z = sp.symbols("x y z")
    for f in (sp.exp, sp.exp_polar):
        a, b = f(x), f(2 * x)
        want = sp.Mul(a, b, z)
        assert c._fmul(a, b, z) == want and c._fmul(a, b, z).args == want.args
        assert energy._mul_n([a, b, z]).args == want.args
        two = sp.Mul(a, b * z)
        assert energy._product(a, b * z).args == two.args
        assert energy._product(y * a, b).args == sp.Mul(y * a, b).args
