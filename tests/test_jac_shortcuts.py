"""Session 11's shortcuts of the Jacobian programs (flexmex.derive.emit.c, capi's Jacobian part)
give what the general code gives: the printer's direct products (``FAST_PRODUCTS``)."""
from __future__ import annotations

import random

import sympy as sp

from flexmex.derive.emit import c as cemit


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
