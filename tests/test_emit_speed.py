"""The fast paths of the C emitter: SymEngine's CSE translated to and from sympy, and the op
counter that stands in for sympy's count_ops (the statistics in <name>.h and equations.md)."""
from __future__ import annotations

import math
import random
from pathlib import Path

import pytest
import sympy as sp

from flexmex.derive.emit import c as cemit
from flexmex.derive.emit import equations_md
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

REPO = Path(__file__).resolve().parents[1]


def test_cse_round_trip_keeps_symbols_numbers_and_values():
    a, b = sp.symbols("a b", real=True)
    c = sp.Symbol("c")
    x0 = sp.Symbol("x0")                               # SymEngine's own temporary names
    third = sp.Float("0.33333333333333331483", 17)
    exprs = [third * (a + b) ** 2 + sp.sin(a + b) * c - sp.Rational(1, 3) * x0,
             sp.cos(a + b) * (a + b) ** 2 / (c + 2) + sp.pi * x0,
             (-a - b) * c + sp.Rational(5, 2) * (x0 + c)]
    exprs_f = [cemit._numbers_as_floats(e) for e in exprs]
    repl, reduced = cemit.cse(exprs_f, sp.numbered_symbols("tt"))
    assert repl, "nothing common was found"
    syms = set().union(*(e.free_symbols for e in reduced), *(v.free_symbols for _, v in repl))
    temps = {s for s, _ in repl}
    assert syms - temps <= {a, b, c, x0}                 # the inputs' own symbols (with assumptions)
    assert all(s.name.startswith("tt") for s in temps)
    floats = set().union(*(e.atoms(sp.Float) for e in reduced), *(v.atoms(sp.Float) for _, v in repl))
    assert {float(f) for f in floats} <= {float(third), float(sp.pi)}
    rng = random.Random(1)
    for _ in range(5):
        env = {a: rng.uniform(-2, 2), b: rng.uniform(-2, 2), c: rng.uniform(-2, 2), x0: rng.uniform(-2, 2)}
        for s, v in repl:
            env[s] = float(v.xreplace(env))
        for e, r in zip(exprs, reduced):
            assert math.isclose(float(r.xreplace(env)), float(e.xreplace(env)), rel_tol=1e-14, abs_tol=1e-14)


def test_cse_is_repeatable():
    xs = sp.symbols("x:6", real=True)
    exprs = [sum(xs[i] * xs[(i + k) % 6] for i in range(6)) * sp.cos(xs[k]) for k in range(6)]
    first = cemit.cse(exprs, sp.numbered_symbols("t"))
    for _ in range(2):
        assert cemit.cse(list(exprs), sp.numbered_symbols("t")) == first


@pytest.fixture(scope="module")
def smallsat_mw():
    return derive(load_spacecraft(REPO / "configs" / "smallsat_mw.toml"))


def test_count_ops_is_sympys_on_every_statement(smallsat_mw, monkeypatch):
    """Every statement the emitter counts, and every expression equations.md counts: the fast
    counter gives sympy's count_ops exactly."""
    seen = []
    fast = cemit.count_ops

    def both(e):
        n = fast(e)
        seen.append((n, int(sp.count_ops(e)), e))
        return n

    monkeypatch.setattr(cemit, "count_ops", both)
    monkeypatch.setattr(equations_md, "count_ops", both)
    cemit.build(smallsat_mw, "configs/smallsat_mw.toml", "0")
    equations_md.context(smallsat_mw, "configs/smallsat_mw.toml", "0")
    assert len(seen) > 1000
    bad = [(n, m, e) for n, m, e in seen if n != m]
    assert not bad, bad[:3]
    # the shapes where the rules differ from a naive count are exercised
    x, y, z = sp.symbols("x y z")
    for e in (-(x + y), -(x * y + z) * 2, x / y, -x / (2 * y), (x - y) ** -2, -x - y, 3 * x / (2 * y),
              sp.sqrt(x + y), -sp.sin(x) / 3, sp.Mul(-1, sp.Add(x * y, x * z), evaluate=False)):
        assert fast(e) == int(sp.count_ops(e)), e


def _same(a, b):
    """Structurally the same sympy expression: equal, same type, same argument order."""
    return a == b and type(a) is type(b) and a.args == b.args


def test_fast_product_and_sum_are_sympys():
    """_fmul/_fadd build sympy's canonical Mul/Add directly where its flattening has nothing to
    do (and defer to sympy elsewhere): the result is sympy's, argument order included, on the
    shapes where a direct build would go wrong (numbers, 1, 0, equal bases, nested products and
    sums, a number beside one sum, like terms, floats)."""
    x, y, z = sp.symbols("x y z", real=True)
    t0, t1, t10 = sp.symbols("fmx_t0 fmx_t1 fmx_t10")
    half, f = sp.Rational(1, 2), sp.Float(2.5)
    factors = [(x, y), (y, x), (t10, t1, t0), (-1, x), (2, x, y), (half, x + y), (2, x + y, z),
               (x, x), (x, x ** 2), (x, sp.sin(y), y ** -1), (x, 2 * y), (1, x), (0, x), (f, x),
               (sp.Float(1.0), x), (2, 3), (sp.sqrt(2), x), (sp.exp(x), sp.exp(y)), (x,), (),
               (x + 1, x + 1), (sp.cos(x), sp.sin(x), -3, t1), (sp.Integer(-1), x + y)]
    for fs in factors:
        fs = [sp.sympify(a) for a in fs]
        assert _same(cemit._fmul(*fs), sp.Mul(*fs)), fs
    terms = [(x, y), (y, x, 1), (x, x), (x, 2 * x), (x * y, -x * y), (x, 0), (1, 2, x), (x, y + z),
             (f, x), (sp.Float(0.0), x), (x * y, t1, -t0 * x, half), (sp.sin(x), sp.cos(x), x ** 2),
             (x,), (), (2 * x, 3 * y, -2 * x), (sp.Float(1.5) * x, sp.Float(2.5) * x)]
    for ts in terms:
        ts = [sp.sympify(a) for a in ts]
        assert _same(cemit._fadd(*ts), sp.Add(*ts)), ts


def test_fast_paths_agree_with_sympy_on_a_whole_model(smallsat_mw, monkeypatch):
    """Every product and sum the emitter builds directly (SymEngine's results back in sympy,
    the normal form, the solve, the forward Jacobian) is checked against sympy's own while
    smallsat_mw's C is built; and the build is the same as without the check."""
    plain = cemit.build(smallsat_mw, "configs/smallsat_mw.toml", "0")
    monkeypatch.setattr(cemit, "_CHECK_FAST", True)
    calls = []
    fm, fa = cemit._fmul, cemit._fadd
    monkeypatch.setattr(cemit, "_fmul", lambda *a: calls.append(1) or fm(*a))
    monkeypatch.setattr(cemit, "_fadd", lambda *a: calls.append(1) or fa(*a))
    checked = cemit.build(smallsat_mw, "configs/smallsat_mw.toml", "0")
    assert len(calls) > 1000
    assert cemit.render(checked) == cemit.render(plain)


def test_derivation_products_are_sympys():
    """flexmex.derive.model._matmul (the bodies' quadratic forms without sympy's 0*oo checks)
    gives sympy's matrix product entry for entry, argument order included."""
    from flexmex.derive.model import _matmul

    x, y, z = sp.symbols("x y z", real=True)
    A = sp.Matrix([[x, 0, sp.cos(y)], [0, 0, 0], [sp.Rational(1, 2), x * y + 1, sp.Float(0.25)]])
    B = sp.Matrix([[y, 0], [z - x, 2], [0, sp.sin(x) * z]])
    for P, Q in ((A, B), (A, A), (A.T, A), (B.T, A), (B.T, B), (sp.zeros(2, 3), B), (A[:, :0], B[:0, :])):
        R, S = _matmul(P, Q), P * Q
        assert R.shape == S.shape
        assert all(_same(r, s) for r, s in zip(R, S)), (P, Q)
    with pytest.raises(sp.ShapeError):
        _matmul(A, B.T)
