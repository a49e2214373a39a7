"""equations.md's LaTeX printer (flexmex.derive.emit.equations_md._MemoLatex: one sympy
LatexPrinter for the file, remembering each subexpression's text) prints exactly what
``sympy.latex`` prints: on every expression equations.md prints for smallsat_cmg, in two
orders, and on random small expressions (powers of functions, which sympy prints with an
option, roots, quotients, signs, Floats of two precisions, a Float equal in hash to an Integer)."""
from __future__ import annotations

import random
from pathlib import Path

import pytest
import sympy as sp

from flexmex.derive.emit import equations_md
from flexmex.derive.model import _Diff, derive
from flexmex.derive.spec import load_spacecraft

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cmg():
    return derive(load_spacecraft(REPO / "configs" / "smallsat_cmg.toml"))


def _printed(model) -> list:
    """The expressions equations.md prints (those up to MAX_OPS and the larger ones too)."""
    nv = len(model.velocities)
    ex = [equations_md._at_zero(model.T, list(model.vbar)), model.power]
    ex += list(model.V_appendages)
    ex += [model.Phi[i, j] for i in range(nv) for j in range(i, nv) if model.Phi[i, j] != 0]
    ex += [model.p0[i] for i in range(nv) if model.p0[i] != 0]
    D = _Diff()
    for a in model.appendages:
        ex += [-D(model.V_appendages[a.index - 1], s) for s in a.nu]
    ex += list(model.xdot) + [o[1] for o in model.outputs]
    return [e for e in ex if equations_md._ops(e) <= 4 * equations_md.MAX_OPS]


def test_memo_printer_is_sympys_latex_on_smallsat_cmg(cmg):
    exprs = _printed(cmg)
    assert len(exprs) > 60
    for order in (exprs, exprs[::-1]):
        tex = equations_md._Tex(cmg)
        for e in order:
            assert tex(e) == sp.latex(e, symbol_names=tex.names).replace("|", "\\vert "), e
        assert len(tex.printer.memo) > len(order)        # subexpressions remembered


def _random_expr(rng, syms, depth):
    if depth == 0 or rng.random() < 0.2:
        k = rng.randrange(6)
        if k == 0:
            return sp.Rational(rng.choice([-3, -1, 1, 2, 5]), rng.choice([1, 2, 3]))
        if k == 1:
            return sp.Float(rng.choice(["0.1", "2.5", "-1.25"]), rng.choice([15, 40]))
        return rng.choice(syms)
    k = rng.randrange(6)
    a = _random_expr(rng, syms, depth - 1)
    if k == 0:
        return a + _random_expr(rng, syms, depth - 1)
    if k == 1:
        return a * _random_expr(rng, syms, depth - 1)
    if k == 2:
        return a ** rng.choice([2, 3, -1, -2, sp.Rational(1, 2), sp.Rational(-1, 2), sp.Rational(3, 2)])
    if k == 3:
        return rng.choice([sp.sin, sp.cos])(a)
    if k == 4:
        return -a / _random_expr(rng, syms, depth - 1)
    return sp.Abs(a) if rng.random() < 0.3 else a - _random_expr(rng, syms, depth - 1)


def test_memo_printer_is_sympys_latex_on_random_expressions():
    x, y, z = syms = sp.symbols("x y z")
    names = {x: r"\delta_{1}", y: r"\omega_{x}", z: "z"}
    rng = random.Random(20261218)
    exprs = [sp.sin(x) ** 2, sp.sin(x), sp.cos(y) ** -1, sp.cos(y), sp.sqrt(x), 1 / sp.sqrt(x),
             sp.Float("0.1", 15) * x, sp.Float("0.1", 40) * x, 2 * x, sp.Float(2) * x]
    exprs += [_random_expr(rng, syms, 4) for _ in range(300)]
    printer = equations_md._MemoLatex({"symbol_names": names})
    for e in exprs:
        assert printer.doprint(e) == sp.latex(e, symbol_names=names), e
