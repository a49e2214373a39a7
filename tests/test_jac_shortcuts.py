"""Session 11's shortcuts of the Jacobian programs (flexmex.derive.emit.c, capi's Jacobian part)
give what the general code gives: the printer's direct products (``FAST_PRODUCTS``), the
column sums decided from their factor pairs (``DIRECT_SUM_KEYS``)."""
from __future__ import annotations

import random
from pathlib import Path

import pytest
import sympy as sp

from flexmex.derive.emit import c as cemit

ROOT = Path(__file__).resolve().parents[1]


def _print_both(exprs, names):
    out = {}
    for on in (False, True):
        saved = cemit.FAST_PRODUCTS
        cemit.FAST_PRODUCTS = on
        try:
            pr = cemit._FastC(names)
            texts = [pr.p(e) for e in exprs]
            out[on] = (texts, pr.ops, set(pr.printed))
        finally:
            cemit.FAST_PRODUCTS = saved
    return out


def test_fast_products_print_what_the_general_branch_prints():
    """Random sums and products of named and unnamed symbols, numbers (-1 among them), powers
    and sines: the same text, the same operation count and the same names printed with the
    direct products as without."""
    rnd = random.Random(11)
    xs = sp.symbols("a0:12")
    ts = [sp.Symbol(f"fmx_d{k}") for k in range(6)]       # unnamed: through sympy's printer
    names = {s: (f"x[{i}]" if i % 3 else f"t{i}") for i, s in enumerate(xs)}
    names[xs[5]] = "-odd"                                  # a name with a sign: parenthesised
    pool = list(xs) + ts
    nums = [sp.S.NegativeOne, sp.Integer(2), sp.Rational(-1, 3), sp.Float(-0.5), sp.Float(1.25)]

    def factor():
        r = rnd.random()
        if r < 0.75:
            return rnd.choice(pool)
        if r < 0.85:
            return rnd.choice(pool) ** rnd.choice([-1, 2, -2, 3])
        if r < 0.93:
            return sp.cos(rnd.choice(pool))
        return rnd.choice(pool) + rnd.choice(pool)

    def term():
        k = rnd.choice([1, 2, 2, 2, 3])
        fs = [factor() for _ in range(k)]
        r = rnd.random()
        if r < 0.4:
            fs.append(sp.S.NegativeOne)
        elif r < 0.5:
            fs.append(rnd.choice(nums))
        return sp.Mul(*fs)

    exprs = []
    for _ in range(400):
        n = rnd.choice([1, 1, 2, 3, 5])
        exprs.append(sp.Add(*[term() for _ in range(n)]))
    kinds = {(len(e.args), e.args[0] is sp.S.NegativeOne) for e in exprs if e.is_Mul}
    assert (2, False) in kinds and (3, True) in kinds      # both direct forms are met
    both = _print_both(exprs, names)
    assert both[True] == both[False]
    # the check can fail: a wrong sign or count in the direct form shows
    a, b = xs[1], xs[2]
    assert _print_both([-a * b, a * b], names)[True][0] == ["-x[1]*x[2]", "x[1]*x[2]"]


def test_direct_sum_keys_are_sympys_equality():
    """forward_jacobian's made keys (``_made_key``, ``_pairs_key``: DIRECT_SUM_KEYS): on random
    column sums ``sum g*ds`` of symbols, 1 and numbers, a key read off the pairs is the key of
    the sum sympy builds, that sum has one term per pair, and two sums have equal keys exactly
    when sympy's sums are equal (the made lookup is sympy's ==)."""
    rnd = random.Random(1311)
    s = sp.symbols("s0:5")
    one = sp.S.One
    atoms = list(s) * 3 + [one, one, sp.Integer(2), sp.S.NegativeOne, sp.Float(0.5)]
    sums, direct = [], 0
    for _ in range(1500):
        pl = [(rnd.choice(atoms), rnd.choice(atoms), None, None) for _ in range(rnd.choice([2, 2, 3, 4]))]
        ref = cemit._fadd(*[cemit._mul_atoms(g, ds) for g, ds, _, _ in pl])
        key = cemit._pairs_key(pl)
        if key is not None:
            direct += 1
            assert ref.is_Add and len(ref.args) == len(pl), (pl, ref)
            assert cemit._made_key(ref) == key, (pl, ref)
        sums.append((ref, key if key is not None else (cemit._made_key(ref) if ref.is_Add else ref)))
    assert direct > 200
    sums += [(sp.Add(s[0] * s[1], s[2]), None), (sp.Add(s[0] * s[1], 2 * s[2]), None),
             (sp.Add(s[0] ** 2, s[1]), None), (sp.Add(s[0], s[1], 1), None)]
    sums[-4:] = [(e, cemit._made_key(e)) for e, _ in sums[-4:]]
    by_value: dict = {}                    # sympy's == (as made's dict lookup was) -> keys
    by_key: dict = {}                      # key -> sympy values
    for e, k in sums:
        by_value.setdefault(e, set()).add(k)
        by_key.setdefault(k, set()).add(e)
    assert all(len(ks) == 1 for ks in by_value.values())
    assert all(len(es) == 1 for es in by_key.values())
    n_eq = sum(1 for e, _ in sums) - len(by_value)
    assert n_eq > 50                                       # equal sums met again


def test_direct_sum_keys_and_gradient_give_the_same_program(cmg_programs_direct):
    """Both of smallsat_cmg's Jacobian programs with the direct keys (DIRECT_SUM_KEYS) and the
    one-walk partials (GRADIENT) are the programs built with every column sum built and each
    partial by its own walk: the same statements (srepr, stored argument orders) and patterns;
    and the direct keys are used there (most renamed column sums)."""
    got, used = cmg_programs_direct
    assert got[True] == got[False]
    assert used > 500, used


def _tree(e):
    # the expression as stored: class and arguments in their stored order, leaves by srepr
    if not e.args:
        return sp.srepr(e)
    return (type(e).__name__,) + tuple(_tree(a) for a in e.args)


@pytest.fixture(scope="module")
def cmg_programs_direct():
    """smallsat_cmg's two Jacobian programs (the _jac_program calls of cemit.build) with
    DIRECT_SUM_KEYS and GRADIENT off and on: ({False: programs, True: programs}, pair keys
    used)."""
    from sympy.core.parameters import distribute

    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    model = derive(load_spacecraft(ROOT / "configs" / "smallsat_cmg.toml"))
    calls = []
    jp = cemit._jac_program
    cemit._jac_program = lambda *a: calls.append(a) or jp(*a)
    try:
        cemit.build(model, "configs/smallsat_cmg.toml", "0")
    finally:
        cemit._jac_program = jp
    assert len(calls) == 2
    used = [0]
    pk = cemit._pairs_key

    def counting(pl):
        k = pk(pl)
        used[0] += k is not None
        return k

    got = {}
    saved = cemit.DIRECT_SUM_KEYS, cemit.GRADIENT
    cemit._pairs_key = counting
    try:
        with distribute(False):              # as build runs it
            for on in (False, True):
                cemit.DIRECT_SUM_KEYS = cemit.GRADIENT = on
                got[on] = [([(str(nd.lhs), sp.srepr(nd.expr), _tree(nd.expr), nd.pivot) for nd in order], pats)
                           for order, pats in (jp(*a) for a in calls)]
    finally:
        cemit.DIRECT_SUM_KEYS, cemit.GRADIENT = saved
        cemit._pairs_key = pk
    return got, used[0]


def test_gradient_is_the_partials():
    """_gradient (GRADIENT: every partial of a statement from one walk) gives _partial's
    expression for each symbol, node for node (srepr and stored argument order), on random
    expressions of the planned programs' operations (sums, products with numbers, numeric
    powers, sin, cos, shared subexpressions) and a wanted set that leaves some symbols out."""
    rnd = random.Random(2026)
    xs = sp.symbols("q0:7", real=True)
    nums = [sp.S.NegativeOne, sp.Integer(2), sp.Rational(1, 3), sp.Float(-0.25), sp.Float(1.5)]

    def expr(depth):
        r = rnd.random()
        if depth == 0 or r < 0.3:
            return rnd.choice(xs) if rnd.random() < 0.85 else rnd.choice(nums)
        if r < 0.55:
            return sp.Add(*[expr(depth - 1) for _ in range(rnd.choice([2, 3]))])
        if r < 0.8:
            return sp.Mul(*[expr(depth - 1) for _ in range(rnd.choice([2, 3]))])
        if r < 0.9:
            return expr(depth - 1) ** rnd.choice([-1, 2, 3, -2, sp.Rational(1, 2)])
        return rnd.choice([sp.sin, sp.cos])(expr(depth - 1))

    n, checked = 0, 0
    while n < 250:
        e = expr(4)
        shared = expr(2)
        e = e * shared + shared if rnd.random() < 0.3 else e
        fs = sorted(e.free_symbols, key=sp.default_sort_key)
        if not fs:
            continue
        n += 1
        want = set(fs[::2]) | {fs[-1]}
        memo: dict = {}
        got = cemit._gradient(e, want, memo, {})
        assert set(got) == want
        for s in want:
            ref = cemit._partial(e, s, memo)
            assert sp.srepr(got[s]) == sp.srepr(ref) and _tree(got[s]) == _tree(ref), (e, s)
            checked += 1
    assert checked > 400


def test_symbol_keys_order_as_basic_compare():
    """_symbol_compare by per-symbol keys (SYMBOL_KEYS) answers Basic.compare on pairs of
    Symbols with names that share prefixes and differ in length or case, and with different
    assumption sets (which change the content's length); Dummy still by compare."""
    names = ["a", "b", "a0", "a1", "a10", "a2", "B", "fmx_d1", "fmx_d10", "fmx_d9", "x[1]", "pd_3", "pd_30"]
    kinds = [{}, {"real": True}, {"positive": True}, {"commutative": False}, {"integer": True}]
    syms = [sp.Symbol(n, **kw) for n in names for kw in kinds] + [sp.Dummy("a"), sp.Dummy("a")]
    cemit._SYMBOL_CMP.clear()
    for a in syms:
        for b in syms:
            assert cemit._symbol_compare(a, b) == sp.Basic.compare(a, b), (a, b)
