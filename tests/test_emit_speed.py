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
