"""The C printer's linear-time path (flexmex.derive.emit.c._Printer._fast) prints exactly what sympy's
own dispatch (C99CodePrinter with the emitter's overrides) prints: term order, parentheses, signs and
numbers, on the forms the emitter meets and on the corner cases of sympy's _print_Mul / _print_Pow."""
from __future__ import annotations

import pytest
import sympy as sp

from flexmex.derive.emit import c as c_emit

x, y, z, w = sp.symbols("x y z w")
q = sp.Symbol("q_in")
NAMES = {x: "x[0]", y: "x[1]", z: "p[3]", w: "p[4]"}

CASES = [
    x + y, x - y, -x - y, 2 * x - 3 * y * z + 5, -x, -2 * x, -x * y, -sp.Rational(1, 2) * x,
    sp.Rational(1, 2) * x * y, sp.Rational(-3, 7) * x / y, sp.Float(-1.0) * x * y, sp.Float(2.5) * x,
    sp.Float(-0.1) * x + sp.Float(1e-20), sp.Float(1.0, 30) * x, sp.Float("1.2345678901234567890123", 25) * y,
    x / y, x / (y * z), 1 / x, -1 / x, 1 / (x + y), x / (y + z), x ** 2, x ** -2, x ** 3 * y ** -3,
    (x + y) ** 2, (x + y) ** -3, (x * y) ** -1, x / (y * z) ** 2, sp.sqrt(x), 1 / sp.sqrt(x + y), x ** 4,
    x ** sp.Rational(3, 2), x ** sp.Rational(1, 3), x ** y, x ** sp.Float(0.5),
    sp.sin(x) * sp.cos(y) - sp.sin(y) * sp.cos(x), -sp.sin(x + y), 2 * sp.cos(x) ** 2 - 1,
    sp.Mul(-2, x + y, evaluate=False), -2 * (x + y) * z, (x + y) * (z - w), -(x - y) * (z + w) / (x + 1),
    q * x - q ** 2 / 3, x + (y + z) * w, sp.Integer(3), sp.Integer(-3), sp.Rational(-1, 3), sp.Float(-2.0),
    sp.exp(x) * y, sp.Abs(x) - y, x * sp.atan2(y, z),
]


@pytest.mark.parametrize("expr", CASES, ids=[str(i) for i in range(len(CASES))])
def test_fast_path_prints_what_sympy_prints(expr):
    pr = c_emit._Printer(NAMES)
    slow = pr._print(expr)            # sympy's dispatch with the emitter's overrides
    pr._fmemo.clear()
    assert pr._fast(expr) == slow
    assert pr.doprint(expr) == sp.printing.c.C99CodePrinter.doprint(c_emit._Printer(NAMES), expr)


def test_shared_printer_memo_gives_the_same_text():
    """One printer over many statements (as print_program uses it): the memo of earlier statements
    does not change the text of later ones."""
    pr = c_emit._Printer(NAMES)
    texts = [pr.doprint(e) for e in CASES]
    assert texts == [c_emit._Printer(NAMES).doprint(e) for e in CASES]


def test_number_symbols_still_go_through_sympy():
    """pi is flagged by sympy's doprint (a number constant): the fast text is not used."""
    pr = c_emit._Printer(NAMES)
    assert pr.doprint(sp.pi * x + y) == sp.printing.c.C99CodePrinter.doprint(c_emit._Printer(NAMES), sp.pi * x + y)
    assert pr.doprint(2 * x) == "2*x[0]"


def test_could_neg_is_sympys_could_extract_minus_sign():
    """c.could_neg (the hoister's sign of a coefficient) gives sympy's could_extract_minus_sign,
    ties of a sum (as many negative terms as others) included."""
    a, b = sp.symbols("fmx_pd1 fmx_pd2")
    es = CASES + [x - y, y - x, -x + 1, 1 - x, x - 1, -x - y + z, -x - y + z + w, a - b, b - a,
                  -a * b + x, sp.Float(-0.5) * a, sp.Float(0.0) * a + b, -sp.Rational(3, 2) * a * b - 1,
                  sp.Float(-0.0), sp.Integer(0), -sp.sqrt(2) * x, sp.sqrt(2) - 3, 3 - sp.sqrt(2),
                  sp.Add(-x, -y, evaluate=False), (x - y) * (y - x)]
    for e in es:
        assert c_emit.could_neg(e) == e.could_extract_minus_sign(), e
