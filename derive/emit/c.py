"""Standalone C99 emitter: ``emit(model, source_path, sha256) -> {"<name>.h": ..., "<name>.c": ...}``.

The equations of motion xdot = f(x, u, p) are evaluated as

1. *stage 1* -- the structurally nonzero entries of the momentum map Phi and b = pbar - p0;
2. *stage 2* -- Phi vbar = b by a square-root-free Cholesky factorization (LDL^T) in the
   elimination order "device and modal velocities first, then (omega, v)".  Phi = [[R, C],
   [C^T, D]] with D block-diagonal (one scalar per device velocity, one block per appendage),
   so eliminating D first factors D's blocks and leaves the Schur complement
   S = R - C D^-1 C^T (6x6), which is then factored; a pivot <= 0 or non-finite returns 2.
   The factorization and both substitutions are unrolled symbolically over the structural
   nonzeros (:func:`solve_values`; zero pattern and fill-in from the sympy expressions);
3. *stage 3* -- the function's own expressions (xdot, [T, V], power, outputs) of (x, u, p, vbar).

Parameter hoisting (:class:`Hoister`): every expression is brought into a normal form
sum_m c_m(p) * m over state monomials m with parameter-only coefficients c_m, and every value
of the symbolic solve whose operands are parameter-only is itself parameter-only.  With D's
pivots parameter-only (modes, CMG gimbals) the whole elimination of D -- and the
parameter-only part of the Schur update, summed as one number per entry of S -- moves out of
the per-call work.  ``<name>_prepare(p, pd)`` computes every coefficient and parameter-only
value the state programs read into pd; ``<name>_rhs_prepared(x, u, pd)`` and
``<name>_velocities_prepared(x, pd)`` are one straight-line body each (stage 1's state part,
the rest of the factorization, the substitutions and, for rhs, xdot), with one common-
subexpression elimination across all of it.  ``<name>_rhs(x, u, p)`` runs the same normal
form and solve with nothing hoisted (:func:`direct_rhs`: cheaper when parameter work is
redone on every call).  The emitted programs (:func:`plan`, :func:`print_program`) are
scheduled demand-driven (every temporary computed just before its first use: short live
ranges, few register spills), keep every value in a ``const double`` local, write their
outputs only after every check, and never multiply by a structural zero.  ``<name>_prepare_``
is cut into static functions of ``SPLIT["prepare"]`` statements (:func:`split_program`; values
read by a later part go through a local ``wk`` array): the same statements, bit-identical
results, and gcc -O2 compiles the parts much faster than one huge function.

Nothing from the spacecraft file reaches the C except validated identifiers (names are
checked by :mod:`flexmex.derive.spec`) and numbers; the free-text description and the source path go
only into comments, escaped by :func:`comment_text`.

Generation is deterministic: every collection is ordered explicitly (sympy's canonical
argument order, creation order, the pinned SymEngine's CSE (:func:`cse`), which does not
depend on Python's hash seed), statements are printed in sympy's canonical argument order,
floats with ``repr`` (parameter defaults) or 17 significant digits (sympy's C99 printer).
Operation counts (statistics) come from :func:`count_ops`, sympy's rules without rebuilding
expressions.
"""
from __future__ import annotations

import gc
import re
from contextlib import contextmanager
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import jinja2
import mpmath.libmp as _mlib
import sympy as sp
from sympy.core.add import _addsort
from sympy.core.mul import _mulsort
from sympy.functions.elementary.exponential import ExpBase
from sympy.core.parameters import global_parameters as _global_parameters
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import precedence

from . import conventions
from ..model import free_symbols
from .manifest import generator_version

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"
HEADER_TEMPLATE = "model.h.j2"
SOURCE_TEMPLATE = "model.c.j2"
JAC_TEMPLATE = "model_jac.c.j2"
CMAKE_TEMPLATE = "model.cmake.j2"
PKGCONFIG_TEMPLATE = "model.pc.j2"
N_RIGID = 6                      # omega (3), v (3): the R block of Phi
# statements per function of the programs cut into several (split_program; None: one function).
# Measured on the 12-appendage series (gcc -O2 CPU, interleaved, loaded machine): cutting
# <name>_prepare_ takes its C from ~23 s to ~16 s; cutting _rhs_direct_ or _phi_blocks_ too
# gave nothing measurable (17-19 s), so they stay one function (the templates print them whole)
SPLIT = {"prepare": 400}


# --------------------------------------------------------------------------------------- comments

def comment_text(s: object, limit: int = 400, quote: bool = True) -> str:
    """``s`` as a double-quoted, single-line, printable-ASCII string safe inside a C comment.

    Backslash, double quote, newlines and tabs are escaped C-style, other control and non-ASCII
    characters become ``\\uXXXX`` / ``\\UXXXXXXXX``; ``*/`` and ``/*`` are broken up (``*\\/``,
    ``/\\*``) and so are trigraph introducers (``??`` -> ``?\\?``), so the text can neither
    close the comment, open a nested one, nor splice lines.  Longer texts are cut at ``limit``
    characters (before escaping) and marked with ``...``.
    """
    s = str(s)
    cut = len(s) > limit
    if cut:
        s = s[:limit]
    out = []
    for ch in s:
        o = ord(ch)
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"':
            out.append('\\"')
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\r":
            out.append("\\r")
        elif ch == "\t":
            out.append("\\t")
        elif 0x20 <= o < 0x7F:
            out.append(ch)
        elif o <= 0xFFFF:
            out.append(f"\\u{o:04x}")
        else:
            out.append(f"\\U{o:08x}")
    text = "".join(out)
    # Break the comment delimiters and trigraph introducers; loop until stable ("*/*/" etc.).
    prev = None
    while prev != text:
        prev = text
        text = text.replace("*/", "*\\/").replace("/*", "/\\*").replace("??", "?\\?")
    text += "..." if cut else ""
    return f'"{text}"' if quote else text


# --------------------------------------------------------------------------------------- printing

# Sums print as balanced trees, (a + b) + (c + d), positive terms first, then "- (the negative
# terms' balanced sum)": the same n - 1 additions as the left-to-right chain a + b + c + d that
# C99 must evaluate in order (no reassociation without -ffast-math), but a dependency chain of
# depth ceil(log2 n) + 1 instead of n - 1.  The long sums of the prepared programs (an entry of
# the 6x6 Schur block with its 12 + 6 appendage terms, a substitution with 25 terms) lie on the
# critical path of the LDL^T solve, where the adder's latency, not its throughput, set the time.
BALANCED_SUMS = True


def _signed_sum(pos: list[str], neg: list[str]) -> str:
    """The printed terms pos - neg as balanced sums (see BALANCED_SUMS)."""
    if not neg:
        return _balanced(pos, "+").removeprefix("(").removesuffix(")") if len(pos) > 1 else pos[0]
    n = _balanced(neg, "+")
    if not pos:
        return f"-{n}"
    pp = _balanced(pos, "+")
    return f"{pp.removeprefix('(').removesuffix(')') if len(pos) > 1 else pp} - {n}"

class _Printer(C99CodePrinter):
    """sympy's C99 printer with the model's symbols mapped to array elements (x[3], p[12], ...)."""

    def __init__(self, names: dict):
        # no math_macros: M_PI, M_SQRT2, ... are POSIX, not C99 (number symbols become floats)
        # order "none": terms in sympy's canonical argument order (deterministic), not re-sorted
        super().__init__({"precision": 17, "math_macros": {}, "order": "none"})
        self._names = names
        self._fmemo: dict = {}           # expression -> its text (_fast; the names never change)

    def _print_Pow(self, expr):
        # small integer powers as products (pow(x, 3) would be a libm call)
        b, e = expr.as_base_exp()
        if e.is_Integer and 2 <= abs(int(e)) <= 3:
            base = self._print(b)
            if not (b.is_Atom or isinstance(b, sp.Function)):
                base = f"({base})"
            prod = "*".join([base] * abs(int(e)))
            return f"({prod})" if e > 0 else f"(1.0/({prod}))"
        return super()._print_Pow(expr)

    def _print_Symbol(self, expr):
        name = self._names.get(expr)
        return name if name is not None else super()._print_Symbol(expr)

    def doprint(self, expr, assign_to=None):
        """``CodePrinter.doprint(expr)``, the same text, without its per-statement
        ``expr.replace(re, ...)`` (a rebuild walk that only unwraps ``re(UnevaluatedExpr)``):
        taken when no ``re`` node is in ``expr`` and printing leaves nothing to declare or
        flag (no number constants, nothing unsupported); anything else through sympy's own."""
        if assign_to is not None or not isinstance(expr, sp.Basic) or _has_re(expr):
            return super().doprint(expr, assign_to)
        self._not_supported = set()
        self._number_symbols = set()
        text = self._fast(expr)
        clean = not self._not_supported and not self._number_symbols
        self._not_supported = set()
        self._number_symbols = set()
        if not clean or not self._settings["human"]:
            self._fmemo.clear()          # its entries may hold what sympy's doprint would flag
            return super().doprint(expr, assign_to)
        if _CHECK_PRINT:
            assert text == self._print(expr), (expr, text)
        lines = text.splitlines()
        if len(lines) == 1:
            # one line: sympy's indent_code leaves it at level 0 (a closing token would take
            # the level below 0: no indent either), only stripped of leading blanks
            out = lines[0].lstrip(" \t")
            if _CHECK_PRINT:
                assert out == "\n".join(self._format_code(lines)), (expr, text)
            return out
        return "\n".join(self._format_code(lines))

    # The same text as sympy's dispatch (self._print) -- the printer's term order, parentheses
    # and numbers --, in linear time over the expression's DAG: sums (_print_Add above),
    # commutative products (CodePrinter._print_Mul) and powers with a rational exponent
    # (_print_Pow above, then C89CodePrinter._print_Pow) are printed here, every other node
    # (symbols, numbers, functions) once per distinct node by sympy's dispatch.  What sympy's
    # precedence() asks of a product (could_extract_minus_sign: ``-self`` built and compared)
    # is read off its first argument.  FLEXMEX_CHECK_PRINT=1 compares every statement with
    # sympy's own printing (development check, as FLEXMEX_CHECK_FAST).

    def _fast(self, e) -> str:
        r = self._fmemo.get(e)
        if r is not None:
            return r
        if e.is_Add and BALANCED_SUMS:
            pos, neg = [], []
            for term in e.args:
                t = self._fast(term)
                if t.startswith("-") and not term.is_Add:
                    dest, t = neg, t[1:]
                else:
                    dest = pos
                dest.append(f"({t})" if term.is_Add or self._prec(term) < _PREC_ADD else t)
            r = _signed_sum(pos, neg)
        elif e.is_Mul and e.is_commutative:
            r = self._fast_mul(e)
        elif e.is_Pow and e.args[1].is_Rational and not e.args[0].is_Number:
            r = self._fast_pow(e)
        else:
            r = self._print(e)
        self._fmemo[e] = r
        return r

    @staticmethod
    def _prec(e) -> int:
        """sympy's ``precedence(e)``."""
        if e.is_Symbol:
            return _PREC_ATOM
        if e.is_Add:
            return _PREC_ADD
        if e.is_Pow:
            return _PREC_POW
        if e.is_Integer:
            return _PREC_ADD if e.p < 0 else _PREC_ATOM
        if e.is_Rational:
            return _PREC_ADD if e.p < 0 else _PREC_MUL
        if e.is_Float and e.is_finite:
            return _PREC_ADD if float(e) < 0 else _PREC_ATOM
        if e.is_Mul and _plain_mul(e):
            c = e.args[0]
            return _PREC_ADD if c.is_Number and _num_neg(c) else _PREC_MUL
        return precedence(e)

    def _paren(self, e, level) -> str:
        """``parenthesize(e, level)`` (not strict)."""
        t = self._fast(e)
        return f"({t})" if self._prec(e) <= level else t

    def _fast_mul(self, e) -> str:
        """CodePrinter._print_Mul (order "none")."""
        if not _plain_mul(e):
            return self._print(e)
        args = list(e.args)
        c = args[0]
        prec, sign = _PREC_MUL, ""
        if c.is_Number and _num_neg(c):              # as_coeff_Mul, _keep_coeff(-c, rest)
            prec, sign = _PREC_ADD, "-"
            if c is _NEG_ONE:
                args = args[1:]
            else:
                args[0] = -c
        a, b = [], []
        for item in args:
            if item.is_Pow and item.exp.is_Rational and item.exp.p < 0:
                if item.exp is _NEG_ONE:
                    base = item.base
                    if base.is_Mul:                  # sympy's pow_paren (#14160): sympy prints it
                        return self._print(e)
                    b.append(base)
                else:
                    b.append(sp.Pow(item.base, -item.exp, evaluate=False))
            else:
                a.append(item)
        a = a or [sp.S.One]
        if len(a) == 1 and sign == "-":
            a_str = [self._paren(a[0], 0.5 * (_PREC_POW + _PREC_MUL))]
        else:
            a_str = [self._paren(x, prec) for x in a]
        b_str = [self._paren(x, prec) for x in b]
        if not b:
            return sign + "*".join(a_str)
        if len(b) == 1:
            return sign + "*".join(a_str) + "/" + b_str[0]
        return sign + "*".join(a_str) + "/(%s)" % "*".join(b_str)

    def _fast_pow(self, e) -> str:
        """_print_Pow above, then C89CodePrinter._print_Pow, for a rational exponent and a
        base that is not a number (as_base_exp is then the arguments)."""
        b, k = e.args
        if k.is_Integer and 2 <= abs(int(k)) <= 3:
            base = self._fast(b)
            if not (b.is_Atom or isinstance(b, sp.Function)):
                base = f"({base})"
            prod = "*".join([base] * abs(int(k)))
            return f"({prod})" if k > 0 else f"(1.0/({prod}))"
        if k is _NEG_ONE:
            return "1.0/" + self._paren(b, _PREC_POW)
        if k is sp.S.Half:
            return f"sqrt({self._fast(b)})"
        return self._print(e)

    def _print_Add(self, expr, order=None):
        if not BALANCED_SUMS:
            return super()._print_Add(expr, order=order)
        from sympy.printing.precedence import precedence

        prec = precedence(expr)
        pos, neg = [], []
        for term in self._as_ordered_terms(expr, order=order):
            t = self._print(term)
            if t.startswith("-") and not term.is_Add:
                dest, t = neg, t[1:]
            else:
                dest = pos
            dest.append(f"({t})" if precedence(term) < prec or term.is_Add else t)
        return _signed_sum(pos, neg)


_PREC_ADD, _PREC_MUL, _PREC_POW, _PREC_ATOM = 40, 50, 60, 1000     # sympy.printing.precedence.PRECEDENCE
_NEG_ONE = sp.S.NegativeOne
_CHECK_PRINT = bool(__import__("os").environ.get("FLEXMEX_CHECK_PRINT"))   # development check


def _num_neg(c) -> bool:
    """A finite sympy number below zero (Integer, Rational, Float)."""
    if c.is_Rational:
        return c.p < 0
    return c.is_Float and float(c) < 0


def _plain_mul(e) -> bool:
    """A commutative product whose number (if any) is finite and which has no factor with a
    precedence attribute (so that sympy's precedence_Mul reads only its first argument)."""
    c = e.args[0]
    if c.is_Number and not (c.is_Rational or (c.is_Float and c.is_finite)):
        return False
    return e.is_commutative and not any(hasattr(a, "precedence") for a in e.args)


def _has_re(expr) -> bool:
    """True if ``re`` (sympy's real part) occurs in ``expr`` (walked over its DAG)."""
    seen, stack = set(), [expr]
    while stack:
        a = stack.pop()
        if isinstance(a, sp.re):
            return True
        for b in a.args:
            if b not in seen and b.args:
                seen.add(b)
                stack.append(b)
    return False


@dataclass
class Code:
    """Straight-line C (one statement per line, without indentation) and its operation count."""
    lines: list[str] = field(default_factory=list)
    ops: int = 0
    uses: set = field(default_factory=set)      # which argument arrays are referenced
    order: list = field(default_factory=list)   # the planned statements (programs only)
    parts: list = field(default_factory=list)   # ``lines`` split into functions (print_program's split)
    nkeep: int = 0                              # values the parts hand on through ``wk``
    cover: list | None = None                   # the outputs the output check sums (None: all; check_cover)
    cover_x: list | None = None                 # those print_program's cover_check sums


def _numbers_as_floats_all(exprs: list) -> list:
    """:func:`_numbers_as_floats` of every expression; one walk over their joint DAG first, and
    if it meets no number symbol (the usual case) the expressions are returned as they are."""
    seen, stack = set(), list(exprs)
    while stack:
        a = stack.pop()
        if not a.args:                # a leaf: tested, not remembered (no hash per leaf)
            if a.is_NumberSymbol:
                return [_numbers_as_floats(e) for e in exprs]
            continue
        if a in seen:
            continue
        seen.add(a)
        stack.extend(a.args)
    return list(exprs)


def _numbers_as_floats(e):
    """pi, E, ... as 17-digit floats (C99 <math.h> has no M_PI)."""
    found, seen, stack = set(), set(), [e]
    while stack:                     # over the DAG: shared subtrees once
        a = stack.pop()
        if a in seen:
            continue
        seen.add(a)
        if a.is_NumberSymbol:
            found.add(a)
        elif a.args:
            stack.extend(a.args)
    consts = sorted(found, key=sp.default_sort_key)
    return e.xreplace({c: sp.Float(c.evalf(30), 17) for c in consts}) if consts else e


def _coeff_neg(a) -> bool:
    """sympy's ``_coeff_isneg``: a negative number, or a product with a negative number first."""
    if a.is_Number:
        return _is_neg_number(a)
    return bool(a.is_Mul and a.args[0].is_Number and _is_neg_number(a.args[0]))


def _is_neg_number(c) -> bool:
    """``bool(c.is_extended_negative)`` of a sympy number, read off its value for the finite
    ones (Integer, Rational, Float) instead of through the assumption system."""
    if c.is_Rational:
        return c.p < 0
    if c.is_Float and c.is_finite:
        return float(c) < 0
    return bool(c.is_extended_negative)


def could_neg(e) -> bool:
    """``e.could_extract_minus_sign()`` (sympy 1.14's rules: a negative number; a product with a
    negative number first; a sum with more such terms than others, ties by sympy -- False
    with sympy's ``distribute`` off, as in :func:`build`), without building ``-e`` (which
    sympy's Mul and Add versions do) for the forms read off directly."""
    if e.is_Number:
        return _is_neg_number(e)
    if e.is_Mul:
        c = e.args[0]
        if not c.is_Number:
            return False
        if c.is_Rational or (c.is_Float and c.is_finite):
            return _is_neg_number(c)
        return e.could_extract_minus_sign()
    if e.is_Add:
        neg = sum(1 for a in e.args if could_neg(a))
        pos = len(e.args) - neg
        if pos != neg:
            return neg > pos
        if not _global_parameters.distribute:
            # the tie: sympy compares e.sort_key() with (-e).sort_key(); with distribute off
            # (as in build) -e is Mul(-1, e), whose key is e's but for its coefficient -1 in
            # place of 1 (Expr.sort_key: (class, args, exp, coeff) of e.as_coeff_Mul()), and
            # 1 < -1 is false -- so False, without the two keys (~0.5 ms per sum)
            if _CHECK_FAST:
                assert e.could_extract_minus_sign() is False, e
            return False
    return e.could_extract_minus_sign()


def count_ops(expr, memo: dict | None = None) -> int:
    """``int(sympy.count_ops(expr))`` for the expressions the emitter prints (sums, products,
    powers, functions of symbols and numbers), without rebuilding any expression, memoized per
    (subexpression, sign) so shared subtrees are counted without being walked again: the same
    rules (``-x`` one NEG, ``a - b`` one SUB, ``a/b`` one DIV, ``x**-1`` one DIV, ``x**k`` one
    POW plus the operations of k, a call one operation), read off the arguments.  Statistics
    only; tests/test_emit_c.py checks it against sympy's on every emitted statement.

    Without ``memo``, inside :func:`shared_count_memo` the counts share that block's memo."""
    if memo is None:
        memo = _COUNT_MEMO[-1] if _COUNT_MEMO else {}
    return _count(expr, False, memo)


_COUNT_MEMO: list = []          # the memos of the open shared_count_memo blocks (innermost last)


@contextmanager
def shared_count_memo():
    """A block in which :func:`count_ops` calls without a memo share one: the subexpressions
    that many counted expressions have in common (the model's Phi, xdot, forces) are counted
    once.  The counts are the same (a count depends on the subexpression only)."""
    _COUNT_MEMO.append({})
    try:
        yield
    finally:
        _COUNT_MEMO.pop()


def _count(a, neg: bool, memo: dict) -> int:
    """The operations of ``a`` (negated first if ``neg``) by :func:`count_ops`'s rules."""
    key = (a, neg)
    r = memo.get(key)
    if r is None:
        r = memo[key] = _count1(a, neg, memo)
    return r


def _count1(a, neg: bool, memo: dict) -> int:
    n = 0
    if a.is_Number:
        if neg:
            a = -a
        if a.is_Rational:
            if a is not _ONE:
                n += (a.p < 0) + (a.q != 1)
        return n
    if a.is_Symbol:
        return 0
    if a.is_Mul:
        args = list(a.args)
        if neg:                                  # -a, as sympy evaluates it
            c = args[0]
            if c == -1:
                args = args[1:]
            else:
                args[0] = -c
            if len(args) == 1:
                return _count(args[0], False, memo)
        if args[0].is_Number and _is_neg_number(args[0]):
            n += 1                               # NEG
            if args[0] == -1:
                args = args[1:]
            else:
                args[0] = -args[0]
        # fraction(): numerator and denominator factors
        num, den = [], []
        for f in args:
            if f.is_Rational:
                if f.p != 1:
                    num.append(sp.Integer(f.p))
                if f.q != 1:
                    den.append(sp.Integer(f.q))
            elif f.is_Pow and (_is_neg_number(f.args[1]) if f.args[1].is_Number else f.args[1].is_extended_negative):
                b, e = f.args
                den.append(b if e == -1 else sp.Pow(b, -e))
            else:
                num.append(f)
        num_int = all(f.is_Integer for f in num)
        if num_int or den:
            n += 1                               # DIV
            if num_int:
                if den:
                    n += _count(den[0] if len(den) == 1 else _fmul(*den), False, memo)
                return n
            d = den[0] if len(den) == 1 else _fmul(*den)       # _fmul: sympy's Mul, built directly
            if not d.is_Integer:
                n += _count(d, False, memo)
            return n + _count(num[0] if len(num) == 1 else _fmul(*num), False, memo)
        if len(args) > 1:
            n += len(args) - 1                   # MUL
            return n + sum(_count(f, False, memo) for f in args)
        f = args[0]                              # -f: f's own operation (an Add's is not counted)
        if f.is_Pow or f.is_Function:
            n += 1
        return n + sum(_count(t, False, memo) for t in f.args)
    if neg:
        if a.is_Add:
            return _count(sp.Add(*[-t for t in a.args]), False, memo)   # pragma: no cover (cse output)
        n += 1                                   # pragma: no cover
    if a.is_Add:
        terms = a.args
        negs = 0
        for t in terms:
            isn = _coeff_neg(t)
            negs += isn
            n += _count(t, isn, memo)
        n += len(terms) - 1
        if negs == len(terms):
            n += 1                               # -x - y: NEG + SUB
        return n
    if a.is_Pow:
        if a.args[1] == -1:
            return n + 1 + _count(a.args[0], False, memo)     # DIV
        n += 1
    elif a.is_Function:
        n += 1
    return n + sum(_count(t, False, memo) for t in a.args)


def _mul_args(factors):
    """The factors of ``Mul(*factors)`` with each commutative product among them replaced by
    its arguments, as ``Mul.flatten`` extends its sequence (``a * (-b)`` -> ``-1, a, b``), and
    two or more numbers multiplied into one: rationals exact (so in any order), Floats in
    ``Mul.flatten``'s order (the numbers among ``factors`` first, then those of each product
    among them, ``coeff *= o`` from 1: the same roundings and precision); None when their
    product is 0 or not a rational or Float, or a product is not commutative (then
    :func:`_fmul` leaves it to sympy)."""
    flat, nums, inner = [], [], []
    for f in factors:
        if f.is_Mul:
            if not f.is_commutative:
                return None
            for a in f.args:
                (inner if a.is_Number else flat).append(a)
        elif f.is_Number:
            nums.append(f)
        else:
            flat.append(f)
    nums += inner                      # flatten appends a product's arguments after the rest
    if len(nums) > 1:
        if all(n.is_Rational for n in nums):
            c = sp.S.One
            for n in nums:
                c *= n
            if c == 0:
                return None
            nums = [c] if c != 1 else []         # Mul.flatten drops a coefficient 1
        elif all(n.is_Rational or n.is_Float for n in nums):
            c = sp.S.One
            for n in nums:
                c *= n
            if not c.is_Float or not c._mpf_[1]:  # 0.0 (Mul.flatten returns it alone)
                return None
            nums = [c]                           # a Float 1.0 stays (it is not S.One)
        else:
            return None
    return nums + flat


def _fmul(*factors):
    """``sympy.Mul(*factors)``, built directly when sympy's flattening has nothing to do:
    commutative factors, at most one number (not 0 or 1, and not beside a single sum, which
    sympy may distribute), no product, every base distinct (no powers to merge), no numeric
    base and no exp.  Then sympy's result is the number (if any) followed by the other factors
    in its argument order (``_mulsort``) -- the same expression, without ``Mul.flatten``'s
    pairwise merging and assumption queries.  Anything else goes through ``sympy.Mul``."""
    if len(factors) == 1:
        return factors[0]
    given = factors
    if any(f is _ONE for f in factors):     # Mul(1, a, ...) is Mul(a, ...): flatten drops a factor 1
        factors = tuple(f for f in factors if f is not _ONE)
        if len(factors) <= 1:
            return factors[0] if factors else _ONE
    flat = factors
    if any(f.is_Mul for f in factors):
        flat = _mul_args(factors)
        if flat is None:
            return sp.Mul(*factors)
    coeff = None
    rest = []
    bases: dict = {}                # base -> its index in rest
    ek: list = []                   # rest's integer exponents of symbol bases (else None)
    merged = None                   # indices of rest whose powers were combined
    for f in flat:
        if f.is_Number:
            if coeff is not None:
                return sp.Mul(*factors)
            if f.is_Float:
                if not f._mpf_[1]:      # 0.0 or +-inf (f.is_zero / not f.is_finite, read off the value)
                    return sp.Mul(*factors)
            elif f == 1 or (f.p == 0 if f.is_Rational else (f.is_zero or not f.is_finite)):
                return sp.Mul(*factors)
            coeff = f
            continue
        if f.is_Mul or not f.is_commutative or isinstance(f, ExpBase):
            return sp.Mul(*factors)
        b = f
        k = 1 if f.is_Symbol else None
        if f.is_Pow:
            b = f.args[0]
            if b.is_Number or b.is_Mul or isinstance(b, ExpBase) or b is sp.S.Exp1:
                return sp.Mul(*factors)
            if b.is_Symbol and f.args[1].is_Integer:
                k = int(f.args[1])
        j = bases.get(b)
        if j is not None:
            # a repeated symbol with integer exponents (x/l * l): Mul.flatten adds the
            # exponents (x**0 dropped, x**1 the symbol, else Pow(x, k)); anything else to sympy
            if k is None or ek[j] is None:
                return sp.Mul(*factors)
            ek[j] += k
            merged = merged or set()
            merged.add(j)
            continue
        bases[b] = len(rest)
        rest.append(f)
        ek.append(k)
    if merged:
        new = []
        for j, f in enumerate(rest):
            if j in merged:
                b = f.args[0] if f.is_Pow else f
                k = ek[j]
                if k == 0:
                    continue
                f = b if k == 1 else sp.Pow(b, sp.Integer(k))
            new.append(f)
        rest = new
    if coeff is not None and len(rest) == 1 and rest[0].is_Add:
        return sp.Mul(*factors)
    if not rest:
        return sp.S.One if coeff is None else coeff
    _mulsort(rest)
    if coeff is not None:
        rest.insert(0, coeff)
    elif len(rest) == 1:
        return rest[0]
    r = sp.Mul._from_args(rest, True)
    if _CHECK_FAST:
        assert r == sp.Mul(*given) and r.args == sp.Mul(*given).args, (given, r)
    return r


def _finite_leaf(a) -> bool:
    """True if ``a.is_infinite`` is known not to be True without asking: a finite number, or a
    symbol whose (construction-time, fully deduced) assumptions do not say infinite."""
    if a.is_Number:
        return a.is_Rational or a.is_Float
    return a.is_Symbol and a._assumptions.get("infinite") is not True


_SIN_COS = (sp.sin, sp.cos)


def _never_infinite(a) -> bool:
    """True if ``a.is_infinite`` cannot be True, known without asking: a finite leaf
    (:func:`_finite_leaf`), sin or cos of anything (sympy's ``_eval_is_finite`` answers True or
    None, never False), a positive integer power of such (``Pow._eval_is_finite``: True or None
    for a nonnegative exponent), or a product or sum of such (``Mul._eval_is_infinite`` and
    ``Add._eval_is_infinite`` are True only when an argument's is_infinite is True)."""
    if _finite_leaf(a):
        return True
    t = type(a)
    if t is sp.Mul or t is sp.Add:
        return all(_never_infinite(f) for f in a.args)
    if t is sp.Pow:
        k = a.args[1]
        return k.is_Integer and k.p > 0 and _never_infinite(a.args[0])
    return t in _SIN_COS


def _fpow(b, k):
    """``sympy.Pow(b, k)``; built unevaluated when sympy's evaluation has nothing to do: a sum
    ``b`` of symbols (not a number) to an integer power other than 0 and 1.  Then
    ``Pow.__new__`` only asks ``Add._eval_power``, which returns None unless ``b`` has two
    terms one of which is infinite (its first test, ``any(t.is_infinite ...)``: a first
    assumption query on each new term, ~1 ms for a sum of two new temporaries) -- so a sum
    with two terms is built directly only if neither can be infinite (:func:`_never_infinite`)."""
    if (b.is_Add and k.is_Integer and k.p not in (0, 1) and not b.is_number
            and (len(b.args) != 2 or all(_never_infinite(a) for a in b.args))):
        r = sp.Pow(b, k, evaluate=False)
        if _CHECK_FAST:
            ref = sp.Pow(b, k)
            assert ref == r and ref.args == r.args and type(ref) is type(r), (b, k, ref, r)
        return r
    return sp.Pow(b, k)


_FZERO = _mlib.fzero
_FINF = (_mlib.finf, _mlib.fninf)


def _float_finite(f) -> bool:
    """``f.is_finite`` of a sympy Float, read off its value (sympy's ``_eval_is_finite``)
    without the assumption system's deductions (a first query on a new Float costs ~0.1 ms)."""
    return f._mpf_ not in _FINF


def _fadd(*terms):
    """``sympy.Add(*terms)``, built directly when sympy's flattening has nothing to do:
    commutative terms, no sum among them, at most one number (finite), and no two terms
    alike (``as_coeff_Mul`` rests distinct: nothing to collect).  Then sympy's result is the
    number (if not 0) followed by the terms in its argument order (``_addsort``).  Anything
    else goes through ``sympy.Add``."""
    if len(terms) == 1:
        return terms[0]
    coeff = None
    rest = []
    seen = set()
    for t in terms:
        if t.is_Number:
            if coeff is not None or not (_float_finite(t) if t.is_Float else t.is_finite):
                return sp.Add(*terms)
            coeff = t
            continue
        if t.is_Add or not t.is_commutative:
            return sp.Add(*terms)
        # the rest of t.as_coeff_Mul() (a product's arguments after its number, else t),
        # without building it: a product rest as its argument tuple, compared as sympy's Mul
        c, m = _ONE, t
        if t.is_Mul:
            args = t.args
            if args[0].is_Number:
                c = args[0]
                m = args[1] if len(args) == 2 else args[1:]
            else:
                m = args
        if m in seen or not (c.is_Rational or (_float_finite(c) if c.is_Float else c.is_finite)) \
                or (c.is_Float and c == 0):
            return sp.Add(*terms)
        seen.add(m)
        rest.append(t)
    if not rest:
        return sp.Add(*terms)
    _addsort(rest)
    if coeff is not None and not (coeff._mpf_ == _FZERO if coeff.is_Float else coeff.is_zero):
        rest.insert(0, coeff)
    if len(rest) == 1:
        return rest[0]
    r = sp.Add._from_args(rest, True)
    if _CHECK_FAST:
        assert r == sp.Add(*terms) and r.args == sp.Add(*terms).args, (terms, r)
    return r


_CHECK_FAST = bool(__import__("os").environ.get("FLEXMEX_CHECK_FAST"))   # development check


_SE_FUNCS = ("sin", "cos", "tan", "exp", "log", "asin", "acos", "atan", "sinh", "cosh", "tanh")


def cse(exprs: list, symbols) -> tuple[list, list]:
    """Common-subexpression elimination of sympy ``exprs`` by SymEngine's ``cse`` (which
    scales: sympy's own is quadratic in the program size): ``(replacements, reduced)`` as
    sympy's ``cse`` returns them, the temporaries named from ``symbols`` in SymEngine's
    (dependency) order.

    The expressions are translated node by node over their DAG (shared subtrees once) and
    back: every symbol of the input returns as itself (with its assumptions) and every Float
    crosses as a placeholder symbol (SymEngine would round it to a double), so the numbers
    printed are the numbers given.  The result depends only on the expressions (their
    canonical sympy form) and the pinned SymEngine: not on the hash seed or dict order.
    """
    import symengine as se

    fwd: dict = {}
    back: dict = {}                  # symengine symbol name -> sympy atom
    orig: dict = {}                  # symengine node -> the (first) sympy node it came from
    se_func = {name: getattr(se, name) for name in _SE_FUNCS}

    def to_se(e):
        r = fwd.get(e)
        if r is not None:
            return r
        if e.is_Float:
            r = se.RealDouble(float(e))
        elif e.is_Symbol:
            name = f"fmx_cse_in{len(back)}"
            back[name] = e
            r = se.Symbol(name)
        elif e.is_Integer:
            r = se.Integer(int(e))
        elif e.is_Rational:
            r = se.Rational(int(e.p), int(e.q))
        elif e.is_Add:
            r = se.Add(*[to_se(a) for a in e.args])
        elif e.is_Mul:
            r = se.Mul(*[to_se(a) for a in e.args])
        elif e.is_Pow:
            r = se.Pow(to_se(e.args[0]), to_se(e.args[1]))
        elif isinstance(e, sp.Function) and e.func.__name__ in se_func:
            r = se_func[e.func.__name__](*[to_se(a) for a in e.args])
        elif e.is_NumberSymbol:
            raise _NumberSymbolMet(f"cse: unsupported {e.func.__name__} in {e}")
        else:
            raise ValueError(f"cse: unsupported {e.func.__name__} in {e}")
        fwd[e] = r
        if e.args:
            orig.setdefault(r, e)
        return r

    sexprs = [to_se(sp.sympify(e)) for e in exprs]
    repl, reduced = se.cse(sexprs)
    from sympy.core.parameters import distribute
    with distribute(False):
        return _cse_back(repl, reduced, back, se_func, symbols, orig)


class _NumberSymbolMet(ValueError):
    """:func:`cse` met a number symbol (pi, E, ...), which SymEngine's side does not take."""


def _cse_floats(exprs: list, symbols, dist: bool | None = None) -> tuple[list, list]:
    """``cse(_numbers_as_floats_all(exprs), symbols)`` (the CSE run under sympy's
    ``distribute(dist)`` when ``dist`` is given, the numbers turned into floats under the
    caller's setting), without the walk over every expression that looks for number symbols
    first: :func:`cse`'s own translation meets every leaf and stops at the first number symbol
    (before it takes a temporary from ``symbols``); only then are the numbers turned into floats
    and the CSE run again.  Without a number symbol, ``_numbers_as_floats_all`` returns the
    expressions as they are, so the result is the same either way."""
    from sympy.core.parameters import distribute

    try:
        if dist is None:
            return cse(exprs, symbols)
        with distribute(dist):
            return cse(exprs, symbols)
    except _NumberSymbolMet:
        pass
    exprs = _numbers_as_floats_all(exprs)
    if dist is None:
        return cse(exprs, symbols)
    with distribute(dist):
        return cse(exprs, symbols)


def _tidy_sum(terms: list):
    """A sum from SymEngine (which distributes every number over a sum) with the forms sympy's
    cse keeps: a number common to all terms up to sign taken out ((a + b)/2, not a/2 + b/2)
    and a product with an all-negative sum factor written as minus the product with the
    positive sum (a*(-b - c) + d -> d - a*(b + c): the sign joins the outer sum)."""
    out = []
    for t in terms:
        if t.is_Mul:
            negsums = [f for f in t.args if f.is_Add and all(_coeff_neg(a) for a in f.args)]
            if len(negsums) == 1:
                f = negsums[0]
                pos = _fadd(*[-a for a in f.args])
                t = _fmul(sp.S.NegativeOne, *[pos if g is f else g for g in t.args])
        out.append(t)
    coefs = [t.as_coeff_Mul()[0] for t in out]
    c = abs(coefs[0])
    if c != 1 and c != 0 and all(abs(k) == c and (k.is_Float == c.is_Float) for k in coefs):
        return _fmul(c, _fadd(*[_fmul(k / c, t.as_coeff_Mul()[1]) for k, t in zip(coefs, out)]))
    return _fadd(*out)


def _tidy_sum_keeps(terms: list) -> bool:
    """True if :func:`_tidy_sum` leaves ``terms`` as they are (its result is then
    ``_fadd(*terms)``): no product with an all-negative sum factor, and no number common to
    all terms up to sign to take out (the tests of :func:`_tidy_sum`, in the same form)."""
    for t in terms:
        if t.is_Mul:
            if sum(1 for f in t.args if f.is_Add and all(_coeff_neg(a) for a in f.args)) == 1:
                return False
    coefs = [t.as_coeff_Mul()[0] for t in terms]
    c = abs(coefs[0])
    return not (c != 1 and c != 0 and all(abs(k) == c and (k.is_Float == c.is_Float) for k in coefs))


def _same_args(args: list, o, kind) -> bool:
    """True if the sympy node ``o`` is a ``kind`` (Add or Mul) whose arguments are ``args`` in
    some order, each once: then ``kind(*args)`` is ``o`` itself (sympy's canonical form is
    unique), and the sorted rebuild can be skipped."""
    if type(o) is not kind or len(o.args) != len(args):
        return False
    a = set(args)
    return len(a) == len(args) and a == set(o.args)


_SYMBOL = sp.Symbol


def _mul_symbols(args: list):
    """``_fmul(*args)`` when ``args`` are two or more distinct symbols of class ``Symbol``
    (commutative), after at most one number that :func:`_fmul` keeps as the coefficient (a
    Rational other than 0 and 1, a finite nonzero Float); None for anything else.  Most of the
    products SymEngine's ``cse`` hands back are of this form (hubble: ~6300 of ~9400 rebuilt
    products are two symbols).  The factors in sympy's argument order without ``Basic.compare``:
    for two ``Symbol`` objects it compares the lengths of their hashable contents (the name,
    then the assumptions as (key, value) pairs) and then the contents item by item, which is
    the order of the tuple ``(len(hc), hc)`` -- :func:`_symbol_key`, memoized per symbol."""
    coeff = None
    syms = []
    for a in args:
        if type(a) is _SYMBOL:
            syms.append(a)
        elif a.is_Number and coeff is None and (
                (a.is_Rational and a.p != 0 and not (a.p == 1 and a.q == 1))
                or (a.is_Float and a._mpf_[1])):
            coeff = a
        else:
            return None
    if len(syms) < (1 if coeff is not None else 2):
        return None
    ks = []
    for a in syms:
        if not a.is_commutative:
            return None
        ks.append(_symbol_key(a))
    if len(syms) == 2:
        if ks[0] == ks[1]:
            return None                  # a repeated factor: a power (to _fmul)
        if ks[1] < ks[0]:
            syms.reverse()
    elif len(syms) > 2:
        order = sorted(range(len(syms)), key=ks.__getitem__)
        if any(ks[order[i]] == ks[order[i + 1]] for i in range(len(order) - 1)):
            return None
        syms = [syms[i] for i in order]
    r = sp.Mul._from_args([coeff] + syms if coeff is not None else syms, True)
    if _CHECK_FAST:
        ref = _fmul(*args)
        assert ref == r and ref.args == r.args, (args, r, ref)
    return r


def _cse_back(repl, reduced, back, se_func, symbols, orig=None):
    """SymEngine's ``cse`` result back to sympy (see :func:`cse`): each SymEngine node once.
    Where a node's converted arguments are exactly those of the sympy node ``orig`` records
    for it (a subexpression the CSE left as it was, with no Float below it: Floats return
    through ``RealDouble`` with other digits), that sympy node is returned instead of an equal
    rebuild -- the same expression without the argument sort of ``_fadd``/``_fmul``."""
    rev: dict = {}
    orig = orig or {}

    def to_sp(e):
        r = rev.get(e)
        if r is not None:
            return r
        t = type(e).__name__
        o = None
        if e.is_Symbol:
            r = back[e.name]
        elif e.is_Number:
            r = sp.sympify(e._sympy_())
        elif t == "Add":
            args = [to_sp(a) for a in e.args]
            o = orig.get(e)
            if o is not None and _same_args(args, o, sp.Add) and _tidy_sum_keeps(args):
                r = o
            else:
                r = _tidy_sum(args)
        elif t == "Mul":
            args = [to_sp(a) for a in e.args]
            o = orig.get(e)
            if o is not None and _same_args(args, o, sp.Mul):
                r = o
            else:
                r = _mul_symbols(args)
                if r is None:
                    r = _fmul(*args)
        elif t == "Pow":
            args = [to_sp(a) for a in e.args]
            o = orig.get(e)
            r = o if o is not None and o.is_Pow and o.args == tuple(args) else _fpow(*args)
        elif t in se_func:
            args = [to_sp(a) for a in e.args]
            o = orig.get(e)
            r = o if o is not None and o.func.__name__ == t and o.args == tuple(args) else getattr(sp, t)(*args)
        else:
            raise ValueError(f"cse: unsupported {t} from SymEngine")  # pragma: no cover
        if _CHECK_FAST and o is not None and r is o:
            slow = {"Add": lambda: _tidy_sum(args), "Mul": lambda: _fmul(*args),
                    "Pow": lambda: sp.Pow(*args)}.get(t, lambda: getattr(sp, t)(*args))()
            assert slow == r and sp.srepr(slow) == sp.srepr(r), (slow, r)   # argument order and digits
        rev[e] = r
        return r

    out = []
    for tsym, val in repl:
        v = to_sp(val)
        name = next(symbols)
        if tsym.name in back:
            raise RuntimeError(f"cse: temporary {tsym} clashes with an input")   # pragma: no cover
        back[tsym.name] = name
        out.append((name, v))
    return out, [to_sp(e) for e in reduced]


def _cse_code(exprs, targets, printer: _Printer, tmp: str, arg_of: dict, fmemo: dict | None = None) -> Code:
    """CSE ``exprs`` and assign them to the C lvalues ``targets`` (temporaries ``const double``).
    ``fmemo``: a memo of :func:`free_symbols` that may already hold ``exprs`` (the arrays read
    are those of the expressions as given: turning numbers into floats adds no symbol)."""
    given = [sp.sympify(e) for e in exprs]
    repl, reduced = _cse_floats(given, sp.numbered_symbols(tmp))
    code = Code()
    for sym, val in repl:
        code.lines.append(f"const double {sym} = {printer.doprint(val)};")
        code.ops += count_ops(val)
    for tgt, val in zip(targets, reduced):
        code.lines.append(f"{tgt} = {printer.doprint(val)};")
        code.ops += count_ops(val)
    used = set()
    if fmemo is None:
        fmemo = {}
    for e in given:
        used |= {arg_of[s] for s in free_symbols(e, fmemo) if s in arg_of}
    code.uses = used
    return code


def _retarget(code: Code, targets) -> Code:
    """``code`` (from :func:`_cse_code`) with its outputs assigned to ``targets`` instead:
    the same lines as :func:`_cse_code` of the same expressions would give (its temporaries
    and texts depend only on the expressions and the printer's names; its last
    ``len(targets)`` lines are ``<target> = <text>;``), without a second CSE and printing."""
    n = len(targets)
    out = Code()
    head, tail = code.lines[:len(code.lines) - n], code.lines[len(code.lines) - n:]
    out.lines = list(head)
    for tgt, line in zip(targets, tail):
        old, sep, text = line.partition(" = ")
        assert sep and not old.startswith("const "), line
        out.lines.append(f"{tgt} = {text}")
    out.ops = code.ops
    out.uses = set(code.uses)
    return out


# --------------------------------------------------------------------------------------- structure

@dataclass
class Structure:
    nv: int
    order: list[int]                 # elimination order (original velocity indices)
    blocks: list[list[int]]          # D blocks (original indices), in elimination order
    block_labels: list[str]
    rows: list[list[int]]            # rows[k]: positions a > k with L[a, k] structurally nonzero
    slot: dict                       # (a, b) positions (a >= b) -> work index
    phi_nonzero: set                 # (a, b) positions structurally nonzero in Phi itself
    n_fill: int
    coupling: list[tuple[str, list[int]]]   # per D velocity: the R columns of C it touches


# Eliminate v before omega when that leaves v's pivots parameter-only (see rigid_order).
V_FIRST = True


def rigid_order(model, nz, blocks) -> list[int]:
    """The elimination order of the rigid 6-block R (after D): (v, omega) when the entries of Phi
    that v's pivots are made of -- Phi[v, v], Phi[v, D_v] and Phi[D_v, D_v], D_v the D blocks
    coupled to v -- depend on the parameters only, else (omega, v).

    In the (v, omega) order the Schur complement of v, S_vv = Phi_vv - C_v D^-1 C_v^T (m I
    minus the modal participation terms), is then a parameter-only 3x3
    matrix: its LDL^T -- 3 pivots, their reciprocals and checks, L_vv -- moves into prepare,
    and each call factors only omega's 3x3 S_ww - S_wv S_vv^-1 S_vw (the state-dependent
    inertia with the appendage terms).  In the (omega, v) order all six rigid pivots depend
    on the state as soon as the omega-v coupling does (the first moment of a flexing or
    gimballed appendage): six divisions on the solve's critical path instead of three."""
    if not V_FIRST or not hasattr(model, "params"):
        return list(range(N_RIGID))
    psyms = {v.symbol for v in model.params}
    vidx = [3, 4, 5]
    group = list(vidx)
    for blk in blocks:
        if any(nz[i][k] for i in vidx for k in blk):
            group += blk
    fmemo: dict = {}
    for a in group:
        for b in group:
            if nz[a][b] and not (free_symbols(sp.sympify(model.Phi[a, b]), fmemo) <= psyms):
                return list(range(N_RIGID))
    return vidx + [0, 1, 2]


def analyse(model) -> Structure:
    """Zero pattern of Phi, the D blocks (verified against the device / appendage grouping)
    and the symbolic LDL^T factorization (fill-in) in the order D first, then R (its order: :func:`rigid_order`)."""
    Phi = model.Phi
    nv = Phi.rows
    names = [v.name for v in model.velocities]
    rigid = [f"omega_{a}" for a in "xyz"] + [f"v_{a}" for a in "xyz"]
    if names[:N_RIGID] != rigid:
        raise ValueError(f"velocity order must start with {rigid}, got {names[:N_RIGID]}")
    nz = [[Phi[i, j] != 0 for j in range(nv)] for i in range(nv)]
    for i in range(nv):
        for j in range(i):
            if nz[i][j] != nz[j][i]:
                raise ValueError(f"Phi is not structurally symmetric at ({i}, {j})")
        if not nz[i][i]:
            raise ValueError(f"Phi has a structural zero on its diagonal ({names[i]}): not positive definite")

    # Expected grouping of the D velocities: every device velocity on its own, the modes of an
    # appendage together.
    group = {}
    for i in range(N_RIGID, nv):
        group[i] = ("velocity", names[i])
    for a in model.appendages:
        for s in a.mu:
            group[names.index(s.name)] = ("appendage", a.index)
    # Connected components of D's nonzero graph (union-find, deterministic).
    parent = {i: i for i in range(N_RIGID, nv)}

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(N_RIGID, nv):
        for j in range(N_RIGID, i):
            if nz[i][j]:
                ri, rj = find(i), find(j)
                parent[max(ri, rj)] = min(ri, rj)
    comps: dict[int, list[int]] = {}
    for i in range(N_RIGID, nv):
        comps.setdefault(find(i), []).append(i)
    blocks = [comps[r] for r in sorted(comps)]
    by_group: dict = {}
    for blk in blocks:
        gs = sorted({group[i] for i in blk})
        if len(gs) != 1:
            raise ValueError("Phi: the device/modal block D is not block-diagonal as expected: "
                             f"{[names[i] for i in blk]} are coupled")
        by_group.setdefault(gs[0], []).append(blk)
    labels = []
    for (kind, key), blks in sorted(by_group.items(), key=lambda kv: min(kv[1][0])):
        members = sorted(i for b in blks for i in b)
        cols = ", ".join(names[j] for j in range(N_RIGID) if any(nz[i][j] for i in members))
        if kind == "velocity":
            labels.append(f"{key}: scalar pivot; C couples it to {cols}")
        else:
            m = len(members)
            shape = ("diagonal: " + f"{m} scalar pivots" if all(len(b) == 1 for b in blks)
                     else "blocks of size " + ", ".join(str(len(b)) for b in blks))
            labels.append(f"appendage {key} ({', '.join(names[i] for i in members)}): {m}x{m} block, {shape};"
                          f" C couples it to {cols}")

    order = [i for blk in blocks for i in blk] + rigid_order(model, nz, blocks)
    pattern = set()
    for a in range(nv):
        for b in range(a + 1):
            if nz[order[a]][order[b]]:
                pattern.add((a, b))
    phi_nonzero = set(pattern)
    rows = []
    for k in range(nv):
        r = sorted(a for a in range(k + 1, nv) if (a, k) in pattern)
        rows.append(r)
        for ii, i in enumerate(r):
            for j in r[: ii + 1]:
                pattern.add((i, j))
    slot = {}
    for b in range(nv):
        slot[(b, b)] = len(slot)
        for a in rows[b]:
            slot[(a, b)] = len(slot)
    coupling = []
    for i in range(N_RIGID, nv):
        coupling.append((names[i], [j for j in range(N_RIGID) if nz[i][j]]))
    return Structure(nv, order, blocks, labels, rows, slot, phi_nonzero,
                     len(pattern) - len(phi_nonzero), coupling)


# --------------------------------------------------------------------------------------- normal form

_ONE = sp.S.One


def _neg(c):
    """-c without distributing a -1 factor over a sum (keeps shared sums shared)."""
    if c.is_Add:
        return _fadd(*[_neg(a) for a in c.args])
    return -c


class Hoister:
    """Parameter hoisting: every expression is written as a polynomial

        e = sum_m c_m(p) * m

    over *state monomials* m (products of state factors: x, u and velocity symbols, functions
    of state expressions such as cos(delta_1), and sums of state terms that multiply other
    state factors), with coefficients c_m that depend on the parameters only.  A polynomial is
    a dict monomial -> list of coefficient terms (summed lazily).  Parameter-only factors are
    distributed into sums (P (a + Q x) = P a + P Q x: never more state operations) and like
    monomials are merged, while state factors are never distributed (x (a + b y) stays a
    product: expanding it would multiply the state work).

    :meth:`to_expr` turns a polynomial into a sympy expression in which every coefficient that
    is not a plain number is a *placeholder* symbol: an entry of the prepared-parameter array
    pd, computed once by ``<name>_prepare``.  Coefficients equal up to sign share an entry and
    terms with a common coefficient are factored (Q m1 - Q m2 = Q (m1 - m2)).

    The symbolic solve (:func:`solve_values`) adds parameter-only values (``pdefs``, computed by
    prepare) and state values (``xdefs``, computed by the prepared functions).
    """

    def __init__(self, params):
        self.params = frozenset(params)
        self._memo: dict = {}
        self._isp: dict = {}
        self._texpr: dict = {}           # id of a memoized normal form -> (it, its to_expr)
        self.coef_index: dict = {}       # coefficient expression -> placeholder index
        self.coefs: list = []            # placeholder index -> coefficient expression
        self.placeholders: list = []     # placeholder index -> symbol
        self.ptemps: set = set()
        self.pdefs: list = []            # (symbol, parameter-only expression, is a pivot)
        self.xdefs: list = []            # (symbol, state expression, is a pivot)

    # ---- classification
    def is_p(self, e) -> bool:
        if e.is_Number:               # before the memo: Float.__hash__ converts the value each time
            return True
        r = self._isp.get(e)
        if r is None:
            if e.is_NumberSymbol:
                r = True
            elif e.is_Symbol:
                r = e in self.params or e in self.ptemps
            else:
                r = all(self.is_p(a) for a in e.args)
            self._isp[e] = r
        return r

    @staticmethod
    def coef(terms):
        return _fadd(*terms)

    # ---- normal form
    def norm(self, e) -> dict:
        r = self._memo.get(e)
        if r is None:
            r = self._norm(e)
            self._memo[e] = r
        return r

    def _norm(self, e) -> dict:
        if self.is_p(e):
            return {} if e == 0 else {_ONE: [e]}
        if e.is_Symbol:
            return {e: [_ONE]}
        if e.is_Add:
            acc: dict = {}
            for a in e.args:
                for m, ts in self.norm(a).items():
                    acc.setdefault(m, []).extend(ts)
            return acc
        if e.is_Mul:
            r = self._norm_monomial(e)
            if r is not None:
                return r
            coef, mono, multi = [], [], []
            for a in e.args:
                if self.is_p(a):
                    coef.append(a)
                    continue
                pa = self.norm(a)
                if not pa:
                    return {}
                if len(pa) == 1:
                    (m, ts), = pa.items()
                    coef.append(self.coef(ts))
                    if m != _ONE:
                        mono.append(m)
                else:
                    multi.append(pa)
            c = _fmul(*coef) if coef else _ONE
            if not multi:
                return {(_fmul(*mono) if mono else _ONE): [c]}
            if len(multi) == 1 and not mono:
                return {m: [_fmul(c, self.coef(ts))] for m, ts in multi[0].items()}
            mono += [self._factor_expr(pm) for pm in multi]
            return {_fmul(*mono): [c]}
        if e.is_Pow:
            b, k = e.args
            if not k.is_Number:
                raise ValueError(f"non-constant exponent in {e}")
            pb = self.norm(b)
            if len(pb) == 1 and k.is_Integer:
                (m, ts), = pb.items()
                return {m ** k: [self.coef(ts) ** k]}
            return {_fpow(self.to_expr(pb), k): [_ONE]}
        if isinstance(e, sp.Function) and len(e.args) == 1:
            return {e.func(self.to_expr(self.norm(e.args[0]))): [_ONE]}
        raise ValueError(f"unsupported operation {e.func.__name__} in a state expression")

    def _factor_expr(self, pm: dict):
        """:meth:`to_expr` of ``pm``, a normal form from :meth:`norm`'s memo (a sum factor of a
        product), once per normal form: the same sum is a factor of many products (hubble's
        direct program: 1550 such calls, 1180 of them repeats).  A repeat would find every
        coefficient's placeholder already made and build the same expression, so the memo
        changes nothing but the time.  Keyed by identity: the memo holds ``pm`` for the
        hoister's lifetime (checked by ``is``)."""
        hit = self._texpr.get(id(pm))
        if hit is not None and hit[0] is pm:
            return hit[1]
        r = self.to_expr(pm)
        self._texpr[id(pm)] = (pm, r)
        return r

    def _norm_monomial(self, e):
        """:meth:`_norm` of a product of numbers, symbols and integer powers of symbols (the
        common case), read off its arguments: the parameter factors (in their order) times the
        state factors (in theirs).  Sympy's order of a product's arguments is a total order,
        so each part is already sorted and is the product :func:`_fmul` would build (a
        canonical product has distinct bases and at most one number, which comes first) --
        without a normal form per argument and the sorts.  None if an argument is anything
        else (then the general rule)."""
        isp = self.is_p
        ps, xs = [], []
        for a in e.args:
            if a.is_Symbol or a.is_Number:
                (ps if isp(a) else xs).append(a)
            elif a.is_Pow and a.args[0].is_Symbol and a.args[1].is_Integer:
                (ps if isp(a) else xs).append(a)
            else:
                return None
        if not xs or not e.is_commutative:
            return None
        c = (ps[0] if len(ps) == 1 else sp.Mul._from_args(ps, True)) if ps else _ONE
        m = xs[0] if len(xs) == 1 else sp.Mul._from_args(xs, True)
        r = {m: [c]}
        if _CHECK_FAST:
            coef, mono = [], []
            for a in e.args:
                if isp(a):
                    coef.append(a)
                    continue
                (mm, ts), = self.norm(a).items()
                coef.append(self.coef(ts))
                if mm != _ONE:
                    mono.append(mm)
            slow = {(_fmul(*mono) if mono else _ONE): [_fmul(*coef) if coef else _ONE]}
            assert list(slow) == [m] and slow[m] == [c] and \
                [(sp.srepr(k), sp.srepr(v[0])) for k, v in slow.items()] == [(sp.srepr(m), sp.srepr(c))], (e, slow, r)
        return r

    # ---- placeholders
    def placeholder(self, c):
        """(key, sign): key a number or the placeholder symbol of +-c."""
        if c.is_Number:
            return (abs(c), -1 if c < 0 else 1)
        sign = 1
        if could_neg(c):
            c, sign = _neg(c), -1
        k = self.coef_index.get(c)
        if k is None:
            k = len(self.coefs)
            self.coef_index[c] = k
            self.coefs.append(c)
            self.placeholders.append(sp.Symbol(f"fmx_pd{k}"))
        return self.placeholders[k], sign

    def to_expr(self, poly: dict):
        groups: dict = {}
        for m, ts in poly.items():
            c = self.coef(ts)
            if c == 0:
                continue
            key, sign = self.placeholder(c)
            groups.setdefault(key, []).append(m if sign > 0 else -m)
        terms = []
        for key, ms in groups.items():
            inner = _fadd(*ms)
            terms.append(inner if key == 1 else _fmul(key, inner))
        return _fadd(*terms) if terms else sp.S.Zero

    # ---- values of the symbolic solve
    def value(self, poly: dict, pivot: bool = False, lhs=None) -> dict:
        """Materialize ``poly`` as one named value (returned as a one-term polynomial): a
        parameter-only temporary of prepare, or a state temporary of the prepared functions."""
        poly = {m: ts for m, ts in poly.items() if self.coef(ts) != 0}
        if lhs is None and not pivot and len(poly) <= 1:
            if not poly:
                return {}
            (m, ts), = poly.items()
            c = self.coef(ts)
            if (m == _ONE and (c.is_Symbol or c.is_Number)) or (c == 1 and m.is_Symbol):
                return {m: [c]}                             # already a plain value
        if lhs is None and set(poly) <= {_ONE}:
            s = sp.Symbol(f"fmx_s{len(self.pdefs)}")
            self.pdefs.append((s, self.coef(poly[_ONE]) if poly else sp.Integer(0), pivot))
            self.ptemps.add(s)
            return {_ONE: [s]}
        s = lhs if lhs is not None else sp.Symbol(f"fmx_w{len(self.xdefs)}")
        self.xdefs.append((s, self.to_expr(poly), pivot))
        return {s: [_ONE]}


def _mul(a: dict, b: dict) -> dict:
    """Product of two one-term polynomials (materialized values)."""
    if not a or not b:
        return {}
    (ma, ta), = a.items()
    (mb, tb), = b.items()
    return {_fmul(ma, mb): [_fmul(Hoister.coef(ta), Hoister.coef(tb))]}


def _sub_into(acc: dict, term: dict) -> None:
    for m, ts in term.items():
        acc.setdefault(m, []).extend(_neg(t) for t in ts)


def _recip(d: dict) -> dict:
    (m, ts), = d.items()
    return {m ** -1: [Hoister.coef(ts) ** -1]}


# The factorization's entries with each gimballed device's terms as a quadratic form in
# (cos d, sin d) with merged parameter coefficients (see trig_quadratic).
TRIG_QUADRATIC = True


# ---- trig_quadratic's polynomial arithmetic in (cos d, sin d) over the expression DAG
_TQ_NOT = "not"          # definitely not a quadratic form of one angle (a state symbol, two angles,
#                          C or S under a division): the monomial stays as it is
_TQ_SLOW = "slow"        # outside the fast arithmetic (a non-polynomial parameter factor, a float,
#                          a deep product): decided by the sympy Poly path
_TQ_CAP = 4              # highest (C, S) degree carried; beyond it the entry goes the sympy way


class _TrigPoly:
    """Exact polynomial arithmetic in (C, S) = (cos d, sin d) of one angle d with coefficients
    that are polynomials in the parameter symbols, over the expression DAG of the factorization
    (memoized per node, shared by all entries of :func:`solve_values`).  A value is
    ``(d or None, {(i, j, pmono): rational}, depth)``: C^i S^j times the parameter monomial
    ``pmono`` (a sorted tuple of symbol numbers, repeated by power), and the nesting depth of
    state values (``H.xdefs``) written out.  It gives :func:`trig_quadratic` the coefficients
    sympy's ``Poly(expand(e), C, S)`` gives -- the same exact polynomial, each coefficient built
    as the ring's ``as_expr`` builds it (Mul of the rational and the powers, Add of the terms;
    sympy's canonical form makes the two the same expression).

    One difference in form, never in value: sympy's ``xreplace`` (the reference path) cancels
    structurally identical terms while it rebuilds an entry -- two distinct state values with
    equal definitions, ``w0 - w1`` -- which can remove an angle or a state symbol before its
    verdict; the exact arithmetic here sees the operands first (two angles: not a form; an
    angle that cancels: a zero form).  The five shipped configs have no such entry (every
    generated file byte-identical to the reference path's, and FLEXMEX_CHECK_FAST=1 finds no
    difference); on another spacecraft the two may write such an entry differently, with the
    same value."""

    def __init__(self, H):
        self.H = H
        self.memo: dict = {}
        self.sym_id: dict = {}
        self.syms: list = []
        self.nx = 0                      # H.xdefs seen
        self.xdef: dict = {}
        self.back: dict = {}
        self.seen_state: set = set()     # symbols classified as state symbols (not xdefs)

    def sync(self):
        H = self.H
        new = H.xdefs[self.nx:]
        if new:
            for a, e, _ in new:
                if a in self.seen_state:      # a symbol that was a state symbol is now a value
                    self.memo.clear()
                    self.seen_state.clear()
                self.xdef[a] = e
            self.nx = len(H.xdefs)
        for ph, c in zip(H.placeholders[len(self.back):], H.coefs[len(self.back):]):
            self.back[ph] = c

    def gen(self, s):
        k = self.sym_id.get(s)
        if k is None:
            k = self.sym_id[s] = len(self.syms)
            self.syms.append(s)
        return k

    @staticmethod
    def number(e):
        if e.is_Integer:
            return int(e)
        if e.is_Rational:
            return Fraction(int(e.p), int(e.q))
        return None

    def walk(self, e, pmode=False):
        key = (e, pmode)
        r = self.memo.get(key)
        if r is None:
            r = self._walk(e, pmode)
            self.memo[key] = r
        return r

    def _walk(self, e, pmode):
        if e.is_Number:
            v = self.number(e)
            if v is None:
                return _TQ_SLOW
            return (None, {(0, 0, ()): v} if v != 0 else {}, 0)
        if e.is_Symbol:
            if not pmode:
                x = self.xdef.get(e)
                if x is not None:
                    r = self.walk(x)
                    if isinstance(r, str):
                        return r
                    return (r[0], r[1], r[2] + 1)
                c = self.back.get(e)
                if c is not None:
                    return self.walk(c, True)
            if e in self.H.params or e in self.H.ptemps:
                return (None, {(0, 0, (self.gen(e),)): 1}, 0)
            if pmode:
                return _TQ_SLOW
            self.seen_state.add(e)
            return _TQ_NOT
        if e.is_Add or e.is_Mul:
            parts = [self.walk(a, pmode) for a in e.args]
            if _TQ_NOT in parts:
                return _TQ_NOT
            if _TQ_SLOW in parts:
                return _TQ_SLOW
            arg = None
            for p in parts:
                if p[0] is not None:
                    if arg is None:
                        arg = p[0]
                    elif p[0] != arg:
                        return _TQ_NOT
            depth = max(p[2] for p in parts)
            if e.is_Add:
                acc: dict = {}
                for p in parts:
                    for k, v in p[1].items():
                        acc[k] = acc.get(k, 0) + v
                return (arg, {k: v for k, v in acc.items() if v != 0}, depth)
            acc = parts[0][1]
            for p in parts[1:]:
                acc = self.mul(acc, p[1])
                if acc is None:
                    return _TQ_SLOW
            return (arg, acc, depth)
        if e.is_Pow:
            b, k = e.args
            rb = self.walk(b, pmode)
            if isinstance(rb, str):
                return rb
            if k.is_Integer and k >= 0:
                acc = {(0, 0, ()): 1}
                for _ in range(int(k)):
                    acc = self.mul(acc, rb[1])
                    if acc is None:
                        return _TQ_SLOW
                return (rb[0], acc, rb[2])
            if any(i or j for i, j, _ in rb[1]):
                return _TQ_NOT                    # C or S under a division or a root
            return _TQ_SLOW
        if isinstance(e, (sp.cos, sp.sin)) and not pmode:
            a = e.args[0]
            if a.free_symbols & self.xdef.keys():
                return _TQ_SLOW
            return (a, {((1, 0) if isinstance(e, sp.cos) else (0, 1)) + ((),): 1}, 0)
        return _TQ_SLOW

    @staticmethod
    def mul(a: dict, b: dict):
        out: dict = {}
        for (i1, j1, p1), c1 in a.items():
            for (i2, j2, p2), c2 in b.items():
                i, j = i1 + i2, j1 + j2
                if i + j > _TQ_CAP:
                    return None
                k = (i, j, tuple(sorted(p1 + p2)) if p1 and p2 else p1 or p2)
                out[k] = out.get(k, 0) + c1 * c2
        return {k: v for k, v in out.items() if v != 0}

    def coefficient(self, terms: dict):
        """sympy expression of {pmono: rational}, built as PolyRing.as_expr builds it (sympy's
        Mul and Add of the same arguments, through :func:`_fmul` and :func:`_fadd`)."""
        res, facs = [], []
        for pm, v in terms.items():
            t = [sp.Rational(v.numerator, v.denominator) if isinstance(v, Fraction) else sp.Integer(v)]
            k = 0
            while k < len(pm):
                n = 1
                while k + n < len(pm) and pm[k + n] == pm[k]:
                    n += 1
                t.append(sp.Pow(self.syms[pm[k]], n))
                k += n
            res.append(_fmul(*t))
            facs.append(t)
        r = _fadd(*res)
        if _CHECK_FAST:
            ref = sp.Add(*[sp.Mul(*t) for t in facs])
            assert r == ref and sp.srepr(r) == sp.srepr(ref), (r, ref)
        return r

    def quadratic(self, m):
        """None (the sympy path decides), False (not a quadratic form: keep m) or
        (d, [((i, j), coefficient), ...]) sorted as ``sorted(Poly.terms())`` after sin^2 d = 1 - cos^2 d."""
        r = self.walk(m)
        if r is _TQ_NOT:
            return False
        if r is _TQ_SLOW:
            return None
        arg, poly, depth = r
        if depth > 8 or arg is None:      # values nested deeper than the sympy path writes out;
            return False                  # no angle at all
        by: dict = {}
        for (i, j, pm), v in poly.items():
            by.setdefault((i, j), {})[pm] = v
        if any(i + j > 2 for i, j in by):
            return False
        s2 = by.pop((0, 2), None)
        if s2:
            for ij, sgn in (((0, 0), 1), ((2, 0), -1)):
                d = by.setdefault(ij, {})
                for pm, v in s2.items():
                    d[pm] = d.get(pm, 0) + sgn * v
                by[ij] = {pm: v for pm, v in d.items() if v != 0}
        terms = [(ij, self.coefficient(t)) for ij, t in sorted(by.items()) if t]
        return arg, terms or [((0, 0), sp.S.Zero)]


def trig_quadratic(W: dict, H: "Hoister") -> dict:
    """``W`` (a polynomial of the factorization, :func:`solve_values`) with every monomial that
    is, once its state values are written out, a polynomial of degree <= 2 in (cos d, sin d)
    of one angle d with parameter-only coefficients -- a device's (pd_a cos d - pd_b sin d)^2
    of Phi_ww (seed eq. 71) and its Schur update L_ik U_jk -- expanded into the monomials
    cos^2 d, cos d sin d, sin^2 d, cos d, sin d, 1, so that like monomials of the same device
    merge (their coefficients summed in prepare); sin^2 d is written 1 - cos^2 d, so that a
    device's quadratic part is two terms, A cos^2 d + B cos d sin d, per entry.

    The polynomial in (C, S) comes from :class:`_TrigPoly` (memoized over the DAG); entries it
    leaves undecided (a non-polynomial parameter factor, ...) go the sympy way
    (:func:`_trig_quadratic_sympy`: ``Poly(expand(e), C, S)``), which gives the same terms."""
    tp = getattr(H, "_trigpoly", None)
    if tp is None:
        tp = H._trigpoly = _TrigPoly(H)
    tp.sync()
    out: dict = {}
    for m, ts in W.items():
        r = tp.quadratic(m)
        if _CHECK_FAST and r is not None:
            assert r == _trig_quadratic_sympy(m, H), (m, r, _trig_quadratic_sympy(m, H))
        if r is None:
            r = _trig_quadratic_sympy(m, H)
        if not r:
            out.setdefault(m, []).extend(ts)
            continue
        arg, terms = r
        c = H.coef(ts)
        cs, sn = sp.cos(arg), sp.sin(arg)
        for (i, j), k in terms:
            mono = _fmul(*([cs] * i + [sn] * j)) if i + j else _ONE
            out.setdefault(mono, []).append(_fmul(c, k))
    return out


def _trig_quadratic_sympy(m, H: "Hoister"):
    """:meth:`_TrigPoly.quadratic` of the monomial ``m`` with sympy's Poly (the reference)."""
    xdef = {a: e for a, e, _ in H.xdefs}
    back = {ph: c for ph, c in zip(H.placeholders, H.coefs)}
    e = m
    for _ in range(8):
        fs = [q for q in e.free_symbols if q in xdef]
        if not fs:
            break
        e = e.xreplace({q: xdef[q] for q in fs})
    trig = e.atoms(sp.cos, sp.sin)
    args = {t.args[0] for t in trig}
    if len(args) != 1:
        return False
    (arg,), C, S = args, sp.Dummy("C"), sp.Dummy("S")
    e2 = e.xreplace({sp.cos(arg): C, sp.sin(arg): S}).xreplace(back)
    if not all(H.is_p(q) for q in e2.free_symbols - {C, S}):
        return False
    if not e2.is_polynomial(C, S):        # a polynomial in (C, S): no C or S under a division
        return False                      # (a state-dependent pivot's reciprocal, 1 device)
    P = sp.Poly(sp.expand(e2), C, S)
    if P.total_degree() > 2:
        return False
    # sin^2 = 1 - cos^2: two monomials per device
    P = sp.Poly(sp.expand(P.as_expr().subs(S ** 2, 1 - C ** 2)), C, S)
    return arg, sorted(P.terms())


@dataclass
class SolveValues:
    d: list             # pivots, by elimination position (one-term polynomials)
    r: list             # 1/d
    vbar: list          # velocity symbols' values, by original index
    p_pivots: list      # elimination positions whose pivot depends on the parameters only


def solve_values(st: "Structure", A: dict, b: list, H: Hoister, vel_syms: list) -> SolveValues:
    """The LDL^T factorization of Phi and the two substitutions, unrolled symbolically over the
    structural nonzeros (elimination order of ``st``) into named values of ``H``.

    Left-looking: W_ij = A_ij - sum_k L_ik U_jk over the earlier pivots k coupled to both, d_j =
    W_jj, U_ij = W_ij, L_ij = U_ij / d_j; then y = L^-1 b and vbar = L^-T (y / d).  Every value
    whose operands depend on the parameters only is computed by prepare: with D's pivots
    parameter-only (the appendage modes, the CMG gimbals) the whole elimination of D -- L, 1/d
    and the Schur update sum_k L_ik U_jk -- moves there, and the prepared path is left with
    S = R(x) - P, the 6x6 factorization and the substitutions.  Each W is summed as one
    expression, so the parameter-only part of the Schur update is a single prepared number.
    """
    n = st.nv
    rows = [set(r) for r in st.rows]
    cols: list[list[int]] = [[] for _ in range(n)]        # cols[j]: k < j with L[j, k] != 0
    for k in range(n):
        for a in st.rows[k]:
            cols[a].append(k)
    L: dict = {}
    U: dict = {}
    d: list = [None] * n
    r: list = [None] * n
    p_piv = []
    for j in range(n):
        for i in [j] + st.rows[j]:
            W = {m: list(ts) for m, ts in A.get((i, j), {}).items()}
            for k in cols[j]:
                if i == j or i in rows[k]:
                    _sub_into(W, _mul(L[(i, k)], U[(j, k)]))
            if TRIG_QUADRATIC and H.params:
                W = trig_quadratic(W, H)
            if i == j:
                d[j] = H.value(W, pivot=True)
            else:
                U[(i, j)] = H.value(W)
        (m, _), = d[j].items()
        if m == _ONE:
            p_piv.append(j)
        r[j] = H.value(_recip(d[j]))
        for i in st.rows[j]:
            L[(i, j)] = H.value(_mul(U[(i, j)], r[j]))
    y: list = [None] * n
    for a in range(n):
        W = {m: list(ts) for m, ts in b[st.order[a]].items()}
        for k in cols[a]:
            _sub_into(W, _mul(L[(a, k)], y[k]))
        y[a] = H.value(W)
    vb: list = [None] * n
    for a in reversed(range(n)):
        W = _mul(y[a], r[a])
        W = {m: list(ts) for m, ts in W.items()}
        for k in st.rows[a]:
            _sub_into(W, _mul(L[(k, a)], vb[k]))
        vb[a] = H.value(W, lhs=vel_syms[st.order[a]])
    out = [None] * n
    for a in range(n):
        out[st.order[a]] = vb[a]
    return SolveValues(d, r, out, p_piv)


# --------------------------------------------------------------------------------------- programs

@dataclass
class Stmt:
    lhs: object          # a sympy Symbol (local) or a C lvalue string (an output)
    expr: object
    pivot: bool = False
    # the symbols of expr, each once (set by _schedule, which walks expr anyway; None: not known).
    # Not an init field: a Stmt made anew or by dataclasses.replace (another expr) starts unknown
    syms: frozenset | None = field(default=None, init=False, compare=False, repr=False)


def stmt_symbols(nd: Stmt):
    """The symbols ``nd.expr`` reads: ``nd.syms`` when :func:`_schedule` recorded them (the
    same set as ``nd.expr.free_symbols``, without another walk), else sympy's property."""
    return nd.syms if nd.syms is not None else nd.expr.free_symbols


def _nearest_roots(roots: list[int], deps: list[list[int]]) -> list[int]:
    """The roots reordered greedily: next, the one with the fewest dependencies (transitive)
    not yet computed (ties by position), so that roots sharing temporaries are computed
    together and the temporaries die early."""
    import heapq

    closure: dict = {}
    for r in roots:
        seen = {r}
        stack = [r]
        while stack:
            k = stack.pop()
            for j in deps[k]:
                if j not in seen:
                    seen.add(j)
                    stack.append(j)
        closure[r] = seen
    users: dict = {}
    for r in roots:
        for k in closure[r]:
            users.setdefault(k, []).append(r)
    left = {r: len(closure[r]) for r in roots}
    pos = {r: i for i, r in enumerate(roots)}
    heap = [(left[r], pos[r], r) for r in roots]
    heapq.heapify(heap)
    out, taken, done = [], set(), set()
    while heap:
        n, _, r = heapq.heappop(heap)
        if r in taken or n != left[r]:
            continue
        taken.add(r)
        out.append(r)
        for k in closure[r]:
            if k not in done:
                done.add(k)
                for r2 in users[k]:
                    if r2 not in taken:
                        left[r2] -= 1
                        heapq.heappush(heap, (left[r2], pos[r2], r2))
    return out


def _preorder_deps(e, defined: dict, syms: list | None = None) -> list:
    """``defined[s]`` for the symbols s of ``e`` that are in ``defined``, in the order
    ``sympy.preorder_traversal`` first meets them (each once); an explicit stack instead of
    sympy's generator.  ``syms``, if given, receives every symbol of ``e`` (each once: the
    set ``e.free_symbols``, for the expressions the emitter plans, which bind nothing)."""
    out, seen, stack = [], set(), [e]
    while stack:
        a = stack.pop()
        if a.is_Symbol:
            if a not in seen:
                seen.add(a)
                k = defined.get(a)
                if k is not None:
                    out.append(k)
        else:
            args = a.args
            if args:
                stack.extend(reversed(args))
    if syms is not None:
        syms.extend(seen)
    return out


def _schedule(nodes: list[Stmt], outputs_last: bool, nearest: bool = False) -> list[Stmt]:
    """Demand-driven order: for each root (output or pivot, in order) its missing dependencies
    depth first, then the root -- every temporary is computed just before its first use,
    which keeps live ranges (and register spills) short; only what the roots need is kept.
    With ``outputs_last`` the outputs (C lvalues) come after everything else, in order; with
    ``nearest`` the roots are taken in the order of :func:`_nearest_roots`."""
    defined = {nd.lhs: i for i, nd in enumerate(nodes) if not isinstance(nd.lhs, str)}
    deps = []
    for nd in nodes:
        syms: list = []
        deps.append(_preorder_deps(nd.expr, defined, syms))
        nd.syms = frozenset(syms)
        if _CHECK_FAST:
            assert nd.syms == nd.expr.free_symbols, nd
    is_out = [isinstance(nd.lhs, str) for nd in nodes]
    roots = [i for i, nd in enumerate(nodes) if is_out[i] or nd.pivot]
    if nearest:
        roots = _nearest_roots(roots, deps)
    done: set = set()
    order = []
    for root in roots:
        stack = [(root, iter(deps[root]))]
        while stack:
            i, it = stack[-1]
            j = next(it, None)
            if j is None:
                stack.pop()
                if i not in done:
                    done.add(i)
                    order.append(i)
            elif j not in done:
                stack.append((j, iter(deps[j])))
    if outputs_last:
        order = [i for i in order if not is_out[i]] + [i for i in order if is_out[i]]
    return [nodes[i] for i in order]


SHARE_SUMS = True


def share_sums(repl: list, reduced: list) -> tuple[list, list]:
    """A pass after :func:`cse`: a sum that is already some temporary's whole definition
    (``t14 = t12 + t13``) and reappears as a term or factor of a later expression
    (``t87*(t12 + t13)``, rebuilt so by SymEngine's distribution) is replaced by that temporary.
    Exact matches of the canonical sum only, so every value is the same floating-point
    operation as before (bit-identical results); the replaced sum's additions go."""
    sums: dict = {}
    out = []
    for s, v in repl:
        if sums and v not in sums and _has_sum_of(v, sums):
            v = v.xreplace(sums)
        out.append((s, v))
        if v.is_Add:
            sums.setdefault(v, s)
    if not sums:
        return out, reduced
    red = [e if e in sums or not _has_sum_of(e, sums) else e.xreplace(sums) for e in reduced]
    return out, red


def _has_sum_of(e, sums: dict) -> bool:
    """True if a sum below ``e`` (or ``e``) is a key of ``sums``: else ``e.xreplace(sums)``
    (whose keys are all sums) is ``e`` itself, and :func:`share_sums` skips it -- a walk that
    looks up the sums only, without xreplace's rebuild bookkeeping at every node."""
    stack = [e]
    while stack:
        a = stack.pop()
        args = a.args
        if args:
            if a.is_Add and a in sums:
                return True
            stack.extend(args)
    return False


def plan(stmts: list[Stmt], tmp: str, outputs_last: bool = True, nearest: bool = False) -> list[Stmt]:
    """Joint CSE of every statement's expression, then :func:`_schedule`."""
    exprs = [sp.sympify(s.expr) for s in stmts]
    gen = (sp.Symbol(f"fmx_{tmp}{i}") for i in range(10 ** 9))
    # sympy's own distribution on: cse's rebuilt -(a + b) becomes -a - b; optimizations="basic"
    # measured worse (more instructions) on the shipped models (number symbols as floats first:
    # _cse_floats)
    repl, reduced = _cse_floats(exprs, gen, dist=True)
    if SHARE_SUMS:
        repl, reduced = share_sums(repl, reduced)
    nodes = [Stmt(s, v) for s, v in repl] + [Stmt(st_.lhs, e, st_.pivot) for st_, e in zip(stmts, reduced)]
    return _schedule(nodes, outputs_last, nearest)


def propagates_nonfinite(order: list[Stmt]) -> bool:
    """True if every operation of the planned program carries a NaN or +-Inf operand into its
    result: +, -, *, positive integer powers, sin, cos, and 1/d only for checked pivots d.
    Then a non-finite entry of pd (each one is read, or it would not be in pd) makes an
    output non-finite or fails a pivot check, and the prepared functions need not scan pd
    on every call (they do so only when a check fails, to tell code 1 from 2)."""
    pivots = {nd.lhs for nd in order if nd.pivot}
    ok_funcs = (sp.sin, sp.cos)
    stack = [nd.expr for nd in order]
    while stack:
        e = stack.pop()
        if e.is_Symbol or (e.is_Number and e.is_finite):
            continue
        if e.is_Add or e.is_Mul:
            stack.extend(e.args)
        elif e.is_Pow:
            b, k = e.args
            if k.is_Integer and k > 0:
                stack.append(b)
            elif not (k == -1 and b in pivots):
                return False
        elif isinstance(e, ok_funcs):
            stack.extend(e.args)
        else:
            return False
    return True


# rhs_prepared scans x and u only when its program fails (see defer_input_check).
DEFER_INPUT_CHECK = True


def defer_input_check(order: list[Stmt], inputs: list) -> bool:
    """True if ``<name>_rhs_prepared`` need not scan x and u before it computes: every input
    symbol is read by the planned program (whose statements all feed an output or a pivot,
    :func:`_schedule`) and every operation carries NaN and +-Inf along
    (:func:`propagates_nonfinite`).  A non-finite x or u entry then makes an output non-finite
    (code 3 of the output check) or fails a pivot check (code 2), nothing is written, and the
    function scans x, u and pd only then, to return 1 -- the same codes and outputs as the scan
    up front, whose 2 (nx + nu) flops and loop leave the per-call path."""
    if not DEFER_INPUT_CHECK:
        return False
    read = set()
    for nd in order:
        read |= stmt_symbols(nd)
    return set(inputs) <= read and propagates_nonfinite(order)


def _balanced(terms: list[str], op: str) -> str:
    """``terms`` joined by ``op`` as a balanced tree (short dependency chains)."""
    while len(terms) > 1:
        terms = [f"({terms[i]} {op} {terms[i + 1]})" if i + 1 < len(terms) else terms[i]
                 for i in range(0, len(terms), 2)]
    return terms[0]


def split_program(lines_of: list[list[str]], defs: list, reads: list[list], args: list[str],
                  size: int) -> tuple[list[list[str]], int]:
    """Statements (``lines_of[i]``: the C lines of statement i, which defines the local
    ``defs[i]`` or None and reads the locals ``reads[i]``) cut into consecutive parts of
    ``size`` statements, each the body of its own function of ``args`` and ``wk``: a local
    defined in one part and read in a later one is stored into ``wk[k]`` after its definition
    and loaded (``const double <name> = wk[k];``) at the start of each later part that reads it.

    The statements and their order are unchanged; a double goes through memory unchanged, so
    the results are bit-identical to the one-function program.  What changes is the compile:
    gcc's register allocation and dead-store passes grow faster than linearly with a
    function's size (``-ftime-report`` on the 12-appendage series: LRA hard-register
    assignment, DSE, IRA), and a few-hundred-statement function is cheap to compile."""
    n = len(lines_of)
    part_of = [i // size for i in range(n)]
    def_part = {d: part_of[i] for i, d in enumerate(defs) if d is not None}
    keep: dict = {}                       # local name -> wk index, in the order of definition
    needed = set()
    for i in range(n):
        for r in reads[i]:
            if r in def_part and def_part[r] < part_of[i]:
                needed.add(r)
    for d in defs:
        if d in needed:
            keep[d] = len(keep)
    parts: list[list[str]] = []
    for c in range(part_of[-1] + 1 if n else 0):
        idx = [i for i in range(c * size, min(n, (c + 1) * size))]
        loads = sorted({r for i in idx for r in reads[i] if r in keep and def_part[r] < c}, key=keep.get)
        body = [f"const double {r} = wk[{keep[r]}];" for r in loads]
        used = {"wk"} if loads else set()
        for i in idx:
            body += lines_of[i]
            if defs[i] in keep:
                body.append(f"wk[{keep[defs[i]]}] = {defs[i]};")
                used.add("wk")
        text = "\n".join(body)
        words = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))
        parts.append([f"(void){a};" for a in args + ["wk"] if a not in words] + body)
    return parts, len(keep)


# The output check as one sum (n additions) instead of sum o_k*0.0 (2n - 1 flops).
SUM_CHECK = True


def _output_check(cond: str, outs: list[str]) -> str:
    """``if (cond) {s = o0 + o1 + ...; if (!(s - s == 0.0)) return 3;}``: s - s is 0 for a
    finite s and NaN when any output is NaN or +-Inf (their sum is then NaN or +-Inf).  A sum
    of finite outputs that overflows also gives code 3, which the callers treat as a
    non-finite result of finite inputs: recomputed without the check and written (the same
    outputs, one evaluation more), so the check is exact in effect, at n additions instead
    of the n multiplications and n - 1 additions of ``o0*0.0 + o1*0.0 + ... == 0.0``."""
    if not SUM_CHECK:
        zero = _balanced([f"{o}*0.0" for o in outs], "+")
        return f"if ({cond} && !({zero} == 0.0)) return 3;"
    return f"if ({cond}) {{ const double osum = {_balanced(list(outs), '+')}; if (!(osum - osum == 0.0)) return 3; }}"


# The output check sums only outputs whose dependency cones cover every input the program
# reads, when every operation carries NaN and Inf along (see check_cover).
COVER_CHECK = True


def check_cover(order: list[Stmt], inputs: set | None = None) -> list[int] | None:
    """The outputs (indices in program order among the statements with a C lvalue) whose
    output check suffices to catch a non-finite input (of ``inputs``, default every input the
    program reads; the others known finite), or None (all of them): when every
    operation carries NaN and +-Inf along (:func:`propagates_nonfinite`, divisions only by
    checked pivots), a non-finite input (an entry of x, u or pd the program reads) makes
    every statement that depends on it, directly or through locals, non-finite, or fails a
    pivot check first (code 2).  So the check of a set of outputs whose dependency cones
    together hold every input the program reads gives code 3 (or 2) for every non-finite
    input, as the check of all outputs does; chosen greedily (the output covering most inputs
    not yet covered, ties by position).  For finite inputs the check has no effect on what is
    returned: an output that overflowed is written with code 0 either way (the callers
    recompute without the check on code 3)."""
    if not COVER_CHECK or not propagates_nonfinite(order):
        return None
    local = {nd.lhs for nd in order if not isinstance(nd.lhs, str)}
    bit: dict = {}
    cone: dict = {}
    outs: list[int] = []
    for nd in order:
        c = 0
        for s in stmt_symbols(nd):
            if s in local:
                c |= cone[s]
            else:
                c |= 1 << bit.setdefault(s, len(bit))
        if isinstance(nd.lhs, str):
            outs.append(c)
        else:
            cone[nd.lhs] = c
    need = (1 << len(bit)) - 1 if inputs is None else sum(1 << b for s, b in bit.items() if s in inputs)
    have = 0
    for c in outs:
        have |= c
    if have & need != need:                   # an input read only by pivots: check all outputs
        return None
    chosen: list[int] = []
    have = 0
    while have != need:
        j = max(range(len(outs)), key=lambda i: (bin(outs[i] & need & ~have).count("1"), -i))
        chosen.append(j)
        have |= outs[j] & need
    return sorted(chosen)


# The state programs (rhs core, velocities core, rhs direct) test their pivots once, at the end
# (print_program's defer_pivots).
DEFER_PIVOTS = True


def print_program(order: list[Stmt], names: dict, tmp: str, fail: str = "return 2;",
                  output_check: str | None = None, defer_outputs: bool = True,
                  split: int | None = None, split_args: list[str] = (), cover: bool = False,
                  cover_check: tuple[str, set] | None = None, defer_pivots: bool = False) -> Code:
    """C statements of a planned program: locals ``const double <tmp><k>`` numbered in order,
    ``if (!(d > 0.0) || !isfinite(d)) return 2;`` after each pivot.

    With ``defer_pivots`` (and ``defer_outputs``, no ``split``) the pivots are tested once, after
    the last statement and before the output check and the stores: one branch-free
    ``if (!((d0 > 0.0) & (d0 < HUGE_VAL) & ...)) return 2;`` (0 < d < +Inf is exactly
    "d > 0 and finite").  The same codes and outputs: nothing is stored before the tests either
    way, a failed pivot gives 2 before the output check could give 3, and the statements
    computed after a failed pivot (from 1/d of a d <= 0, NaN or Inf) have no effect but their
    value; what goes is the branch after each pivot, which splits the body into basic blocks
    and makes gcc keep values on the stack across them (hubble ``rhs_core_`` at ``-O2``: 590
    stack accesses -> 322; benchmarks/bench_checks.py).

    With ``defer_outputs`` the outputs are computed into locals ``o<k>`` where the schedule
    puts them and stored at the end, after every check (nothing is written on failure).
    With ``output_check`` (a C condition, e.g. ``chk``) they are also checked, when the
    condition holds, to be finite before any is stored (:func:`_output_check`: code 3); with
    ``cover`` only those of :func:`check_cover` (``Code.cover``), when it proves that enough.
    ``cover_check`` = (condition, inputs): a second check, when that condition holds, of the
    outputs :func:`check_cover` names for those inputs (``Code.cover_x``; the others known
    finite), code 3 as well.

    With ``split`` (a number of statements) and more statements
    than that, ``Code.parts`` also holds the program cut into functions of ``split_args`` and
    ``wk`` (:func:`split_program`), ``Code.nkeep`` the size of ``wk``; ``Code.lines`` is the
    whole program as one body either way."""
    names = dict(names)
    k = 0
    for nd in order:
        if not isinstance(nd.lhs, str):
            names[nd.lhs] = f"{tmp}{k}"
            k += 1
    printer = _Printer(names)
    code = Code()
    stores = []
    splitting = split is not None and len(order) > split
    deferring = defer_pivots and defer_outputs and not splitting
    deferred: list[str] = []
    lines_of, defs, reads = [], [], []
    for nd in order:
        rhs = printer.doprint(nd.expr)
        code.ops += count_ops(nd.expr)
        start = len(code.lines)
        if isinstance(nd.lhs, str):
            if not defer_outputs:
                code.lines.append(f"{nd.lhs} = {rhs};")
            else:
                o = f"o{len(stores)}"
                code.lines.append(f"const double {o} = {rhs};")
                stores.append((nd.lhs, o))
            defs.append(o if defer_outputs else None)
        else:
            name = names[nd.lhs]
            code.lines.append(f"const double {name} = {rhs};")
            if nd.pivot and deferring:
                deferred.append(name)
            elif nd.pivot:
                code.lines.append(f"if (!({name} > 0.0) || !isfinite({name})) {fail}")
            defs.append(name)
        fs = stmt_symbols(nd)
        for s in fs:
            nm = names.get(s, "")
            if "[" in nm:
                code.uses.add(nm.split("[")[0])
        if splitting:
            lines_of.append(code.lines[start:])
            reads.append([names[s] for s in fs if s in names and "[" not in names[s]])
    if deferred:
        code.lines.append(f"if (!({' & '.join(f'({d} > 0.0) & ({d} < HUGE_VAL)' for d in deferred)})) {fail}")
    if stores:
        start = len(code.lines)
        if output_check is not None:
            sel = check_cover(order) if cover else None
            code.cover = sel
            chk_outs = [o for _, o in stores] if sel is None else [stores[j][1] for j in sel]
            code.lines.append(_output_check(output_check, chk_outs))
            if cover_check is not None:
                sel = check_cover(order, cover_check[1])
                code.cover_x = sel
                chk_outs = [o for _, o in stores] if sel is None else [stores[j][1] for j in sel]
                if chk_outs:
                    code.lines.append(_output_check(cover_check[0], chk_outs))
        code.lines += [f"{lhs} = {o};" for lhs, o in stores]
        if splitting:                   # the stores: the last part's last statement
            lines_of.append(code.lines[start:])
            defs.append(None)
            reads.append([o for _, o in stores])
    if splitting:
        code.parts, code.nkeep = split_program(lines_of, defs, reads, list(split_args), split)
    code.order = order
    return code


# --------------------------------------------------------------------------------------- emit

def _vars_table(vars_):
    return [{"index": i, "name": v.name, "unit": comment_text(v.unit, quote=False),
             "meaning": comment_text(v.meaning, quote=False)} for i, v in enumerate(vars_)]


@dataclass
class Prepared:
    """The prepared split of a model: prepare's program (p -> pd), the state programs of the
    prepared functions (x, u, pd -> xdot; x, pd -> vbar), and the layout of pd."""
    prepare: list          # planned Stmt list
    rhs: list
    velocities: list
    pd: list               # pd index -> placeholder index of Hoister.coefs
    pivots: list           # pd indices of 1/d of the parameter-only pivots (elimination order)
    groups: list           # sizes of the pd ranges read by both programs, rhs only, neither, velocities only
    hoister: Hoister
    solve: SolveValues


# Share the linear parts of Phi's entries that are equal up to sign (see share_linear_parts).
SHARE_LINEAR = True


def share_linear_parts(A: dict, H: Hoister) -> dict:
    """The entries of Phi whose linear parts in the state symbols (sum_m c_m(p) m over
    degree-1 monomials, three or more) are equal up to sign get that linear form once, as one
    state value f of ``H``, and each entry the term +-f in its place.

    What it finds: the omega-v block of Phi is the (skew) first moment of the flexible body,
    Phi_wv = K(p) + [m(q)x] with m(q) = m0 + sum_k Phi_k q_k (Phi = d^2 T / d vbar^2, seed
    eqs. 71, 184, 209, with the appendage kinematics of seed eq. 118): on hubble each
    off-diagonal entry carries the same 12-term linear form in the modal coordinates as its
    mirror with the opposite sign, and the solve's Schur updates (parameter-only on this
    block) would otherwise keep the six copies apart.  Three forms are then computed instead
    of six (hubble: 6 x 23 flops -> 3 x 23 + 6).  The values are the same sums, regrouped:
    results agree to rounding."""
    groups: dict = {}
    for key, P in A.items():
        ms = tuple(sorted((m for m in P if m.is_Symbol), key=sp.default_sort_key))
        if len(ms) >= 3:
            groups.setdefault(ms, []).append(key)
    out = dict(A)
    for ms, keys in groups.items():
        if len(keys) < 2:
            continue
        coefs = {k: [H.coef(A[k][m]) for m in ms] for k in keys}
        used = set()
        for i, k in enumerate(keys):
            if k in used or any(c == 0 for c in coefs[k]):
                continue
            matches = [(k, 1)]
            for k2 in keys[i + 1:]:
                if k2 in used:
                    continue
                if coefs[k2] == coefs[k]:
                    matches.append((k2, 1))
                elif all(sp.Add(a, b) == 0 for a, b in zip(coefs[k], coefs[k2])):
                    matches.append((k2, -1))
            if len(matches) < 2:
                continue
            (f, _), = H.value({m: list(A[k][m]) for m in ms}).items()
            for k2, sign in matches:
                used.add(k2)
                P = {m: ts for m, ts in out[k2].items() if m not in ms}
                P[f] = [sp.S.One if sign > 0 else sp.S.NegativeOne]
                out[k2] = P
    return out


def _state_programs(model, st: Structure, H: Hoister):
    """Stage-1 polynomials, the symbolic solve and xdot in ``H``'s normal form: (the solve's
    statements, xdot's expressions, the solve's values)."""
    vs = [v.symbol for v in model.velocities]
    keys = [(a, b) for (a, b) in sorted(st.slot, key=st.slot.get) if (a, b) in st.phi_nonzero]
    # the model's expressions as the C sees them (pi etc. as floats), one walk over their DAG
    es = _numbers_as_floats_all([sp.sympify(model.Phi[st.order[a], st.order[b]]) for a, b in keys]
                                + [sp.sympify(model.pbar[i] - model.p0[i]) for i in range(st.nv)]
                                + [sp.sympify(e) for e in model.xdot])
    A = {}
    for k, e in zip(keys, es):
        A[k] = H.norm(e)
    if SHARE_LINEAR and H.params:
        A = share_linear_parts(A, H)
    bpoly = [H.norm(e) for e in es[len(keys):len(keys) + st.nv]]
    sv = solve_values(st, A, bpoly, H, vs)
    xstmts = [Stmt(s, e, piv) for s, e, piv in H.xdefs]
    xdot = [H.to_expr(H.norm(e)) for e in es[len(keys) + st.nv:]]
    return xstmts, xdot, sv


def direct_rhs(model, st: Structure) -> list[Stmt]:
    """The planned program of ``<name>_rhs``: xdot from (x, u, p) in one body, nothing
    hoisted.  The same normal form (like terms merged, terms with a common coefficient
    factored) and the same symbolic solve as the prepared path, with every symbol of the model
    a variable: when the parameter-only work is redone on every call, distributing parameter
    factors into sums (which the prepared path does to take them out of the per-call work)
    would only add operations.  Agrees with rhs_prepared to rounding."""
    H = Hoister([])
    xstmts, xdot, _ = _state_programs(model, st, H)
    # constant values of the solve (if any) and their placeholders are plain locals here
    consts = [Stmt(s, e, piv) for s, e, piv in H.pdefs]
    consts += [Stmt(q, c) for q, c in zip(H.placeholders, H.coefs)]
    return plan(consts + xstmts + [Stmt(f"xdot[{i}]", e) for i, e in enumerate(xdot)], "t", outputs_last=False)


def prepared_split(model, st: Structure) -> Prepared:
    """Hoist the parameter-only work of rhs and velocities (see :class:`Hoister` and
    :func:`solve_values`) and plan the three programs.  Call with sympy's ``distribute``
    switched off (as :func:`build` does) so that shared sums stay shared."""
    H = Hoister([v.symbol for v in model.params])
    vs = [v.symbol for v in model.velocities]
    xstmts, xdot, sv = _state_programs(model, st, H)
    rhs = plan(xstmts + [Stmt(f"xdot[{i}]", e) for i, e in enumerate(xdot)], "t", outputs_last=False)
    vel = plan(xstmts + [Stmt(f"vbar[{i}]", v) for i, v in enumerate(vs)], "t", outputs_last=False)
    # pd layout: the placeholders both state programs read, then those only rhs reads, then
    # (if any) the 1/d that neither reads, then those only velocities reads (each group in
    # order of creation), so that each prepared function can scan the entries it does not
    # read as one range; 1/d of every parameter-only pivot is in pd (checked > 0)
    keys = []
    for j in sv.p_pivots:
        (_, ts), = sv.r[j].items()
        key, sign = H.placeholder(H.coef(ts))
        assert sign == 1
        keys.append(key)
    index = {s: k for k, s in enumerate(H.placeholders)}
    assert all(key in index for key in keys)
    reads = []
    for prog in (rhs, vel):
        r = set()
        for nd in prog:
            r |= {index[s] for s in stmt_symbols(nd) if s in index}
        reads.append(r)
    both = reads[0] & reads[1]
    neither = {index[s] for s in keys} - reads[0] - reads[1]    # (a 1/d read by none: scanned by both)
    groups = [sorted(both), sorted(reads[0] - both), sorted(neither), sorted(reads[1] - both)]
    pd = groups[0] + groups[1] + groups[2] + groups[3]
    pos = {c: k for k, c in enumerate(pd)}
    prep = [Stmt(s, e, piv) for s, e, piv in H.pdefs] + [Stmt(f"pd[{k}]", H.coefs[c]) for k, c in enumerate(pd)]
    prepare = plan(prep, "a", outputs_last=False, nearest=True)
    return Prepared(prepare, rhs, vel, pd, [pos[index[s]] for s in keys], [len(g) for g in groups], H, sv)


@contextmanager
def gc_paused():
    """Python's cyclic garbage collector off for the block (restored after it, as it was).
    The C build's many short-lived sympy objects are freed by reference counting; the
    collector's generation-2 passes over everything alive (sympy's caches, the model) find little
    and cost ~0.2 s of hubble's ~2.4 s build (in process).  Nothing the build returns depends on
    it; cyclic garbage waits until the build ends."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def build(model, source_path, sha256) -> dict:
    """Everything the templates need (also used by tests and benchmarks)."""
    from sympy.core.parameters import distribute

    with distribute(False), gc_paused():
        return _build(model, source_path, sha256)


def _build(model, source_path, sha256) -> dict:
    name = model.name
    states, inputs, params, vels = model.states, model.inputs, model.params, model.velocities
    nx, nu_, np_, nv = len(states), len(inputs), len(params), len(vels)
    xs = [v.symbol for v in states]
    us = [v.symbol for v in inputs]
    ps = [v.symbol for v in params]
    vs = [v.symbol for v in vels]
    names = {}
    arg_of = {}
    for arr, syms in (("x", xs), ("u", us), ("p", ps), ("vb", vs)):
        for i, s in enumerate(syms):
            if s in names:
                raise ValueError(f"symbol {s} appears twice in the model's vectors")
            names[s] = f"{arr}[{i}]"
            arg_of[s] = arr
    printer = _Printer(names)

    fmemo: dict = {}            # free symbols per subexpression, shared by the checks

    def check_args(exprs, allowed, what):
        for e in exprs:
            bad = sorted(str(s) for s in free_symbols(sp.sympify(e), fmemo) if arg_of.get(s) not in allowed)
            if bad:
                raise ValueError(f"{what} depends on {bad}, outside of {sorted(allowed)}")

    st = analyse(model)
    # Phi (for <name>_phi only): every stored slot from (x, p); structural zeros of the fill-in are 0
    slot_items = sorted(st.slot.items(), key=lambda kv: kv[1])
    exprs, targets = [], []
    for (a, b), s in slot_items:
        e = model.Phi[st.order[a], st.order[b]] if (a, b) in st.phi_nonzero else sp.Integer(0)
        exprs.append(e)
        targets.append(f"L[{s}]")
    check_args(exprs, {"x", "p"}, "Phi")
    check_args([model.pbar[i] - model.p0[i] for i in range(nv)], {"x", "p"}, "pbar - p0")
    phi_code = _cse_code(exprs, targets, printer, "a", arg_of, fmemo)

    phi_copy = []
    for (a, b), s in slot_items:
        if (a, b) not in st.phi_nonzero:
            continue
        i, j = st.order[a], st.order[b]
        phi_copy.append(f"Phi[{i * nv + j}] = L[{s}];")
        if i != j:
            phi_copy.append(f"Phi[{j * nv + i}] = L[{s}];")

    out_exprs = [o[1] for o in model.outputs]
    specs = {
        "rhs": (list(model.xdot), [f"xdot[{i}]" for i in range(nx)], {"x", "u", "p", "vb"}),
        "energy": ([model.T, model.V], ["TV[0]", "TV[1]"], {"x", "p", "vb"}),
        "power": ([model.power], ["P[0]"], {"x", "u", "p", "vb"}),
        "outputs": (out_exprs, [f"y[{i}]" for i in range(len(out_exprs))], {"x", "p", "vb"}),
    }
    stage3 = {}
    for fname, (ex, tg, allowed) in specs.items():
        if len(ex) != len(tg):
            raise ValueError(f"{fname}: {len(ex)} expressions for {len(tg)} outputs")
        check_args(ex, allowed, fname)
        if fname != "rhs":
            stage3[fname] = _cse_code(ex, tg, printer, "t", arg_of, fmemo)

    # the prepared split: pd = prepare(p); rhs and velocities from (x, u, pd)
    sp_ = prepared_split(model, st)
    H = sp_.hoister
    pd_of = {H.placeholders[c]: k for k, c in enumerate(sp_.pd)}
    placeholder_set = set(H.placeholders)
    xnames = {s: f"x[{i}]" for i, s in enumerate(xs)}
    xnames.update({s: f"u[{i}]" for i, s in enumerate(us)})
    xnames.update({H.placeholders[c]: f"pd[{k}]" for k, c in enumerate(sp_.pd)})
    pnames = {s: f"p[{i}]" for i, s in enumerate(ps)}
    prepare = print_program(sp_.prepare, pnames, "a", defer_outputs=False, split=SPLIT["prepare"],
                            split_args=["p", "pd"])
    direct = print_program(direct_rhs(model, st), {**xnames, **pnames}, "t", defer_pivots=DEFER_PIVOTS)
    assert direct.uses <= {"x", "u", "p"}, direct.uses
    rhs_core = print_program(sp_.rhs, xnames, "t", output_check="chk == 1", cover=True,
                             cover_check=("chk == 2", set(xs)), defer_pivots=DEFER_PIVOTS)
    vel_core = print_program(sp_.velocities, xnames, "t", output_check="chk", defer_pivots=DEFER_PIVOTS)
    for code, allowed in ((prepare, {"p"}), (rhs_core, {"x", "u", "pd"}), (vel_core, {"x", "pd"})):
        for nd in (sp_.prepare if code is prepare else sp_.rhs if code is rhs_core else sp_.velocities):
            for s in stmt_symbols(nd):
                if s in placeholder_set and s not in pd_of:
                    raise RuntimeError(f"placeholder {s} read but not in pd")   # pragma: no cover
        assert code.uses <= allowed, (code.uses, allowed)
    npd = len(sp_.pd)
    pd_scan = not (propagates_nonfinite(sp_.rhs) and propagates_nonfinite(sp_.velocities))
    xu_deferred = defer_input_check(sp_.rhs, [v.symbol for v in states] + [v.symbol for v in inputs])
    nslot = len(st.slot)
    ops = {
        "prepare": prepare.ops,
        "rhs_prepared": rhs_core.ops,
        "velocities_prepared": vel_core.ops,
        "rhs": direct.ops,
        "phi": phi_code.ops,
        "velocities": prepare.ops + vel_core.ops,
    }
    for fname, c in stage3.items():
        ops[fname] = prepare.ops + vel_core.ops + c.ops
    n_ppiv = len(sp_.solve.p_pivots)

    sc = model.spacecraft
    ctx = {
        "name": name,
        "NAME": name.upper(),
        "generator": comment_text(f"flexmex {generator_version()}"),
        "source": comment_text(source_path),
        "sha256": comment_text(sha256),
        "description": comment_text(getattr(sc, "description", "")),
        "pc_description": comment_text(getattr(sc, "description", ""), limit=200, quote=False).replace("$", "_"),
        "nx": nx, "nu": nu_, "np": np_, "nv": nv, "ny": len(out_exprs),
        "nslot": nslot, "npd": npd, "pd_scan": pd_scan, "xu_deferred": xu_deferred, "pd_groups": sp_.groups,
        "pd_pivots": sp_.pivots,
        "nwork": max(nslot, npd) + nv,
        "states": _vars_table(states), "inputs": _vars_table(inputs), "params": _vars_table(params),
        "velocities": _vars_table(vels),
        "outputs": [{"index": i, "name": o[0], "unit": comment_text(o[2], quote=False),
                     "meaning": comment_text(o[3], quote=False)}
                    for i, o in enumerate(model.outputs)],
        "defaults": [repr(float(v.default)) for v in params],
        "phi_code": phi_code, "phi_copy": phi_copy, "stage3": stage3,
        "prepare": prepare, "rhs_core": rhs_core, "vel_core": vel_core, "rhs_direct": direct,
        "ops": ops,
        "rhs_vbar": rhs_vbar(sp_.rhs, vs),
        "n_pivots": nv, "n_p_pivots": n_ppiv, "n_x_pivots": nv - n_ppiv,
        "structure": st,
        "block_labels": [comment_text(s, quote=False) for s in st.block_labels],
        "coupling": [(n, [vels[j].name for j in cols]) for n, cols in st.coupling],
        "n_fill": st.n_fill,
        "split": sp_,
        "conventions": conventions.header_lines(),
    }
    ctx.update(capi(model, st, sp_, prepare, xnames, pnames, ctx))
    ops["rhs_jac_prepared"] = ctx["rhs_jac"].ops
    ops["outputs_jac"] = prepare.ops + ctx["outputs_jac"].ops
    return ctx


def rhs_vbar(order: list[Stmt], vs: list, tmp: str = "t") -> list[dict]:
    """The velocities the rhs core computes on its way to xdot (issue 13, goal 4): every
    velocity vbar_k (the back substitution's values, :func:`solve_values`) that the program
    holds as a local, ascending in k, as ``{"k": k, "local": name}`` (the local as
    :func:`print_program` names it).  ``<name>_rhs_prepared_vbar`` hands these values out, so
    that the power sum_i u_i vbar_k (seed eqs. 105-108) needs no second solve: omega_swr (seed
    eq. 10) comes with the rhs's own a_s(delta).  They agree with ``<name>_velocities_prepared``
    to rounding (the two programs are CSE'd separately)."""
    index = {s: k for k, s in enumerate(vs)}
    found = {}
    k = 0
    for nd in order:
        if isinstance(nd.lhs, str):
            continue
        if nd.lhs in index:
            found[index[nd.lhs]] = f"{tmp}{k}"
        k += 1
    return [{"k": i, "local": found[i]} for i in sorted(found)]


def c_lines(code: Code, args) -> list[str]:
    """The statements of ``code``, preceded by ``(void)a;`` for each argument it does not use."""
    return [f"(void){a};" for a in args if a not in code.uses] + code.lines


class _TemplateCache(jinja2.FileSystemBytecodeCache):
    """jinja2's bytecode cache on disk, so that a generation does not compile the templates anew
    (a sixth of a small model's emission).  jinja2 keys an entry by the template's name and path
    and stores the checksum of its source with it: a changed template is compiled again and its
    entry replaced (written to a temporary file, then renamed).  What jinja2's key does not hold
    -- its own version (the entry's magic holds only the bytecode format and Python's version)
    and the Environment's syntax options (trim_blocks etc.), which change the compiled code --
    is in the directory's name (:func:`template_cache`).  The cache only saves time: an entry
    that cannot be read is compiled again, one that cannot be written is skipped."""

    def load_bytecode(self, bucket) -> None:
        try:
            super().load_bytecode(bucket)
        except Exception:                   # a damaged entry: compile, and overwrite it
            bucket.reset()

    def dump_bytecode(self, bucket) -> None:
        try:
            super().dump_bytecode(bucket)
        except OSError:                     # read-only or full cache directory
            pass


_ENV_OPTIONS = ("block_start_string", "block_end_string", "variable_start_string", "variable_end_string",
                "comment_start_string", "comment_end_string", "line_statement_prefix", "line_comment_prefix",
                "trim_blocks", "lstrip_blocks", "newline_sequence", "keep_trailing_newline", "autoescape",
                "optimized")


def template_cache(environment: jinja2.Environment) -> jinja2.BytecodeCache | None:
    """The bytecode cache for ``environment``'s templates: ``templates/<key>/`` under flexmex's
    cache directory, ``$FLEXMEX_CACHE`` or ``~/.cache/flexmex`` (the compiled-library cache's
    directory, runtime.model.cache_dir; the derivation may not import the runtime), where the
    key is a hash of jinja2's version, the environment's syntax options, its extensions and its
    undefined type; None (no cache) if that directory cannot be made."""
    import hashlib
    import os
    opts = [jinja2.__version__, *(repr(getattr(environment, o, None)) for o in _ENV_OPTIONS),
            *sorted(environment.extensions), environment.undefined.__name__]
    key = hashlib.sha256("\0".join(opts).encode()).hexdigest()[:16]
    try:
        env = os.environ.get("FLEXMEX_CACHE")
        d = (Path(env) if env else Path.home() / ".cache" / "flexmex") / "templates" / key
        os.makedirs(d, exist_ok=True)
    except (OSError, RuntimeError):         # RuntimeError: no home directory to be found
        return None
    return _TemplateCache(str(d), "%s.jinja")


_TRIG_CALL = re.compile(r"(?<![A-Za-z0-9_])(sin|cos)\(([A-Za-z_][A-Za-z0-9_]*(?:\[[0-9]+\])?)\)")


def own_trig(lines: list[str], name: str) -> list[str]:
    """``lines`` with each ``sin(a)`` / ``cos(a)`` of a variable or array element ``a`` read from
    ``<name>_sn<k>`` / ``<name>_cs<k>``, set by one ``<name>_sincos_(a, ...)`` (templates/sincos.c.j2,
    one argument reduction for the pair) just before the first statement that uses ``a``; any
    other argument keeps libm's function.  The state angles ``x[i]`` (two or more in a program)
    are instead set at its top by ``<name>_sincos4_``, four at a time (same bits, one vector chain).
    The statements are single-assignment (const temporaries, read-only x/p/u): an assignment to
    an argument after its call would make the later uses stale, so it is refused (ValueError: a
    generator defect, not bad input).  A call made inside a ``{ ... }`` block is used only
    within that block; after it closes, the next use gets its own call.  Comment lines are left
    alone."""
    seen: dict[str, tuple[int, int]] = {}       # argument -> (k, brace depth of its call)
    out = []
    depth = 0

    def _comment(line: str) -> bool:
        return line.lstrip().startswith(("/*", "//", "*"))
    # the state angles x[i] of the whole program go through <name>_sincos4_, four at a time
    # (one vector chain instead of four scalar ones), at its top: x is every program's argument
    xs = list(dict.fromkeys(a for line in lines if not _comment(line)
                            for _, a in _TRIG_CALL.findall(line) if a.startswith("x[")))
    if len(xs) >= 2:
        m = -(-len(xs) // 4) * 4
        args = ", ".join(xs + ["0.0"] * (m - len(xs)))
        out += [f"double {name}_sn[{m}], {name}_cs[{m}];",
                f"{{ const double {name}_angles[{m}] = {{{args}}};",
                *(f"  {name}_sincos4_({name}_angles + {j}, {name}_sn + {j}, {name}_cs + {j});" for j in range(0, m, 4)),
                "}"]
        for j, a in enumerate(xs):
            out += [f"const double {name}_sn{j} = {name}_sn[{j}], {name}_cs{j} = {name}_cs[{j}];"]
            seen[a] = (j, 0)
    n = len(seen)
    for line in lines:
        if _comment(line):
            out.append(line)
            continue
        for a in seen:
            if a in line and re.search(rf"(?<![A-Za-z0-9_]){re.escape(a)}\s*[-+*/]?=(?!=)", line):
                raise ValueError(f"own_trig: {a} is assigned after its sincos call: {line.strip()}")
        for _, a in _TRIG_CALL.findall(line):
            if a not in seen:
                seen[a] = (n, depth)
                out += [f"double {name}_sn{n}, {name}_cs{n};", f"{name}_sincos_({a}, &{name}_sn{n}, &{name}_cs{n});"]
                n += 1
        if seen:
            line = _TRIG_CALL.sub(lambda m: f"{name}_{'sn' if m[1] == 'sin' else 'cs'}{seen[m[2]][0]}", line)
        out.append(line)
        depth += line.count("{") - line.count("}")
        seen = {a: v for a, v in seen.items() if v[1] <= depth}
    return out


def _env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True, autoescape=False)
    env.bytecode_cache = template_cache(env)
    env.globals["c_lines"] = c_lines
    return env


def file_names(name: str) -> list[str]:
    """The files :func:`emit` writes for model ``name``."""
    return [f"{name}.h", f"{name}.c", f"{name}_jac.c", "CMakeLists.txt", f"{name}.pc"]


def render(ctx: dict) -> dict[str, bytes]:
    env = _env()
    name = ctx["name"]
    env.globals["c_lines"] = lambda code, args: own_trig(c_lines(code, args), name)
    env.globals["own_trig"] = lambda lines: own_trig(lines, name)
    out = {}
    for fname, tmpl in ((f"{name}.h", HEADER_TEMPLATE), (f"{name}.c", SOURCE_TEMPLATE),
                        (f"{name}_jac.c", JAC_TEMPLATE), ("CMakeLists.txt", CMAKE_TEMPLATE),
                        (f"{name}.pc", PKGCONFIG_TEMPLATE)):
        text = env.get_template(tmpl).render(template=tmpl, **ctx)
        data = text.encode("ascii")          # raises if anything non-ASCII slipped through
        out[fname] = data
    return out


def emit(model, source_path, sha256) -> dict[str, bytes]:
    """The generated C of ``model`` (pure ASCII): ``<name>.h``, ``<name>.c`` (everything but the
    Jacobians), ``<name>_jac.c`` (the Jacobians), and the build glue for embedders:
    ``CMakeLists.txt`` (target ``flexmex::<name>``) and ``<name>.pc`` (pkg-config)."""
    return render(build(model, source_path, sha256))


# --------------------------------------------------------------------------------------- C API completion
# (issue 9 sec. 1: exact Jacobians, momenta / p0 / initial state, index macros, ABI hash).
# Kept apart from the rhs emitter above: these functions only read its planned programs.

ABI_SLOTS = 2                    # pd[NPD-2], pd[NPD-1]: the ABI hash, as two 32-bit halves
ERR_ABI = 4                      # <NAME>_ERR_ABI: pd written by another model or version


# _FastC prints a product of two named symbols (with or without -1) directly (off: the general
# branch; the same text and operation count)
FAST_PRODUCTS = True


class _FastC:
    """A small C99 printer for the derivative programs (Symbol, numbers, +, *, numeric powers,
    sin, cos; anything else through :class:`_Printer`), linear time, with an operation count
    in the manner of count_ops.  Sympy's printer is correct but slow on the many statements
    of a Jacobian program."""

    def __init__(self, names: dict):
        self.names = names
        self.slow = _Printer(names)
        self.ops = 0
        self.printed: set = set()       # the names printed (print_jac_program's array uses)

    def _slow(self, e) -> str:
        # through sympy's printer: the names of e's symbols as printed
        for s in e.free_symbols:
            n = self.names.get(s)
            if n is not None:
                self.printed.add(n)
        return self.slow.doprint(e)

    def num(self, e) -> str:
        if e.is_Integer:
            return f"{int(e)}.0"
        if e.is_Rational:
            return f"({int(e.p)}.0/{int(e.q)}.0)"
        if e.is_Float:
            r = repr(float(e))
            return r if ("." in r or "e" in r or "n" in r) else r + ".0"
        return self._slow(e)

    @staticmethod
    def neg(c) -> bool:
        """``c.is_extended_negative`` of a sympy number, without the assumption system for
        Rationals and Floats."""
        if c.is_Rational:
            return c.p < 0
        if c.is_Float:
            return float(c) < 0
        return bool(c.is_extended_negative)

    def _product(self, args):
        """The text of the product ``Mul(*args)`` for the two forms that make up most of a
        Jacobian program (a derivative column's terms ``g*ds`` and ``-g*ds``): two named
        symbols, with or without a leading -1; None for anything else (then :meth:`p`'s general
        branch).  The same text and count as that branch: ``n0*n1`` (1 operation), ``-n0*n1``
        (2)."""
        n = len(args)
        if n == 2:
            neg = False
        elif n == 3 and args[0] is _NEG_ONE:
            neg, args = True, args[1:]
        else:
            return None
        a, b = args
        if not (a.is_Symbol and b.is_Symbol):
            return None
        names = self.names
        n0, n1 = names.get(a), names.get(b)
        if n0 is None or n1 is None or n0[:1] == "-" or n1[:1] == "-":
            return None
        self.printed.add(n0)
        self.printed.add(n1)
        if neg:
            self.ops += 2
            return f"-{n0}*{n1}"
        self.ops += 1
        return f"{n0}*{n1}"

    def atom(self, e) -> str:
        """e printed so that it can be a factor of a product."""
        t = self.p(e)
        if e.is_Add or (e.is_Number and self.neg(e)) or t.startswith("-"):
            return f"({t})"
        return t

    def p(self, e) -> str:
        if e.is_Symbol:
            n = self.names.get(e)
            if n is None:
                return self.slow.doprint(e)
            self.printed.add(n)
            return n
        if e.is_Number:
            return self.num(e)
        if e.is_Add and BALANCED_SUMS:
            self.ops += len(e.args) - 1
            pos, neg = [], []
            for a in e.args:
                t = self.p(a)
                if a.is_Add:
                    t = f"({t})"
                if t.startswith("-"):
                    neg.append(t[1:])
                else:
                    pos.append(t)
            return _signed_sum(pos, neg)
        if e.is_Add:
            self.ops += len(e.args) - 1
            out = ""
            for k, a in enumerate(e.args):
                t = self.p(a)
                if a.is_Add:
                    t = f"({t})"
                if k == 0:
                    out = t
                elif t.startswith("-"):
                    out += f" - {t[1:]}"
                else:
                    out += f" + {t}"
            return out
        if e.is_Mul:
            if FAST_PRODUCTS:
                t = self._product(e.args)
                if t is not None:
                    return t
            args = list(e.args)
            neg = False
            if args[0].is_Number and self.neg(args[0]):
                neg = True
                args[0] = -args[0]
                if args[0] == 1:
                    args = args[1:]
            num, den = [], []
            for a in args:
                if a.is_Pow and a.exp.is_Number and self.neg(a.exp):
                    den.append(a.base if a.exp is _NEG_ONE else a.base ** (-a.exp))   # b**1 is b
                else:
                    num.append(a)
            self.ops += max(len(num) - 1, 0) + len(den) + (1 if neg else 0)
            t = "*".join(self.atom(a) for a in num) if num else "1.0"
            for d in den:
                t += f"/{self.atom(d)}"
            return f"-{t}" if neg else t
        if e.is_Pow and e.exp.is_Number:
            b, k = e.args
            if k.is_Integer and 2 <= abs(int(k)) <= 3:
                self.ops += abs(int(k)) - 1 + (1 if k < 0 else 0)
                prod = "*".join([self.atom(b)] * abs(int(k)))
                return f"({prod})" if k > 0 else f"(1.0/({prod}))"
            if k == -1:
                self.ops += 1
                return f"(1.0/{self.atom(b)})"
            self.ops += 1
            return self._slow(e)
        if isinstance(e, (sp.sin, sp.cos)):
            self.ops += 1
            return f"{type(e).__name__}({self.p(e.args[0])})"
        self.ops += int(sp.count_ops(e))
        return self._slow(e)


def print_jac_program(order: list[Stmt], names: dict, tmp: str, output_check: str | None = None) -> Code:
    """:func:`print_program` (outputs deferred until after every check, pivots checked --
    with ``DEFER_PIVOTS`` in one branch-free test before the output check, as
    ``print_program(defer_pivots=True)`` --, ``output_check`` for code 3) with the fast
    printer :class:`_FastC`."""
    names = dict(names)
    k = 0
    for nd in order:
        if not isinstance(nd.lhs, str):
            names[nd.lhs] = f"{tmp}{k}"
            k += 1
    pr = _FastC(names)
    code = Code()
    stores = []
    deferred: list[str] = []
    for nd in order:
        rhs = pr.p(nd.expr)
        if isinstance(nd.lhs, str):
            o = f"o{len(stores)}"
            code.lines.append(f"const double {o} = {rhs};")
            stores.append((nd.lhs, o))
        else:
            name = names[nd.lhs]
            code.lines.append(f"const double {name} = {rhs};")
            if nd.pivot and DEFER_PIVOTS:
                deferred.append(name)
            elif nd.pivot:
                code.lines.append(f"if (!({name} > 0.0) || !isfinite({name})) return 2;")
    if deferred:            # as print_program(defer_pivots=True): one test before the output check
        code.lines.append(f"if (!({' & '.join(f'({d} > 0.0) & ({d} < HUGE_VAL)' for d in deferred)})) return 2;")
    if stores:
        if output_check is not None:
            zero = _balanced([f"{o}*0.0" for _, o in stores], "+")
            code.lines.append(f"if ({output_check} && !({zero} == 0.0)) return 3;")
        code.lines += [f"{lhs} = {o};" for lhs, o in stores]
    # the arrays read: from the names the printer wrote (every symbol of every statement is
    # printed), not a second walk over the statements' free symbols
    code.uses.update(nm.split("[")[0] for nm in pr.printed if "[" in nm)
    code.ops = pr.ops
    code.order = order
    return code


PREACC = True          # preaccumulation in forward_jacobian (off: plain forward mode)
PREACC_SLACK = 4


def _eliminate(nb: int, nu: int) -> bool:
    """Markowitz-style rule of :func:`forward_jacobian`: eliminate a temporary with ``nb``
    bases and ``nu`` readers when its worst-case fill (each reader gains every base: nb * nu
    terms per column) is at most what keeping it costs per column (nb terms to form its
    derivative, one per reader to use it) plus ``PREACC_SLACK`` (the readers usually share
    bases already: measured best at 4 on smallsat_mw, smallsat_cmg and hubble)."""
    return nb * nu <= nb + nu + PREACC_SLACK


def forward_jacobian(order: list[Stmt], seeds: dict, out_row, dtmp: str = "fmx_d", preacc: bool | None = None,
                     value_number: bool = False):
    """Forward-mode differentiation of a planned straight-line program (:func:`plan`).

    ``seeds`` maps the independent symbols to column indices; ``out_row(lhs)`` maps an output
    lvalue of the program (``"xdot[3]"``) to its row (or None: not differentiated).  Every
    statement ``t = f(s_1, ..., s_k)`` gets, per column c it depends on, the statement
    ``dt_c = sum_i (df/ds_i) ds_i_c`` with the partials df/ds_i as their own temporaries
    (sympy ``diff`` of the small CSE'd expression).  Only the columns a value really depends
    on are carried, so the result is the structural sparsity pattern of the Jacobian; a
    derivative that sympy reduces to 0 is dropped.

    Exactness through the solve: the program *is* the structured LDL^T factorization of Phi
    and its substitutions, so differentiating it gives d vbar = Phi^-1 (d b - dPhi vbar) with
    the same pivots and L; derivatives in the momenta meet only the substitutions (the
    factorization does not depend on them), and with the device/modal pivots in pd only the
    6x6 Schur part of the factorization is differentiated (by the configuration states).
    Pivot statements keep their checks (return 2).

    Preaccumulation (vertex elimination of the computational graph, with ``preacc``, default
    :data:`PREACC`): a temporary whose derivative is a combination of a few "base" values (the
    seeds and the temporaries that carry columns) and that few statements read
    (:func:`_eliminate`) gets no derivative columns; its readers take its local partials times
    their own, once per call (``dt/db = sum_i dt/ds_i * ds_i/db``), instead of once per
    column.  In a Jacobian of 24 dense columns the small linear forms of the solve's values
    (a modal momentum rate's factors, the sines and cosines of a gimbal angle, the
    substitutions' partial sums) then cost their few products once instead of per column;
    the same chain rule, re-associated (rounding differs).  ``preacc=False``: plain forward
    mode, every temporary with columns.

    Returns (statements: the original values the derivatives need plus the derivative
    statements, in order; rows: row -> {column: symbol or number}).

    ``value_number``: the statements come out as :func:`_value_number` would leave them
    (``_value_number(statements + outputs)``, the outputs read ``rows``), numbered as they
    are made instead of in a second pass: each statement is renamed by the substitutions
    found so far only when one of the atoms it is built from has been substituted -- the
    derivative statements are built from atoms in hand; a statement of ``order`` (and its
    partials) is renamed by :func:`_xreplace` (the same memo) only if its free symbols meet
    the substitutions; a column sum with a renamed term is sympy's sum of its renamed terms
    (:func:`_mul_renamed`: the same canonical expressions as the pass's rebuild) -- and
    ``rows`` is renamed likewise.  Every decision of the differentiation (zero partials,
    temporaries, ``made`` reuse, preaccumulation) is still taken on the expressions before
    renaming, as with the pass after it, so the program is the same statement for statement
    (tests/test_gen_exact.py: test_fused_value_numbering_is_the_pass_after)."""
    if preacc is None:
        preacc = PREACC
    deriv: dict = {s: {c: _ONE} for s, c in seeds.items()}
    lin: dict = {}                       # eliminated temporary -> {base: coefficient atom}
    uses: dict = {}                      # temporary -> number of statements reading it
    fsyms: dict = {}                     # free symbols per subexpression (sympy recomputes them)
    for nd in order:                     # (the same memo as the differentiation's: one walk)
        for s in _free(nd.expr, fsyms):
            uses[s] = uses.get(s, 0) + 1
    out: list[Stmt] = []
    rows: dict = {}
    counter = iter(range(10 ** 9))

    made: dict = {}                      # derivative expression -> its temporary (created once)

    vn = value_number
    rderiv: dict = {s: dd for s, dd in deriv.items()}     # deriv renamed (value_number)
    subs: dict = {}                      # value numbering (as _value_number): symbol -> its value
    seen: dict = {}                      # renamed expression -> the temporary holding it
    xmemo: dict = {}
    leaves: set = set()

    def emit(lhs, e, pivot=False):
        # _value_number's step for one statement whose expression e is already renamed
        if isinstance(lhs, str) or pivot:
            out.append(Stmt(lhs, e, pivot))
            return
        hit = seen.get(e)
        if hit is None and (e.is_Symbol or e.is_Number or (INLINE_NEGATIONS and _is_negated_symbol(e))):
            hit = e
        if hit is not None:
            if lhs in leaves:            # read before this definition: xmemo may be stale
                xmemo.clear()
                leaves.clear()
            subs[lhs] = hit
            return
        seen[e] = lhs
        out.append(Stmt(lhs, e, pivot))

    def renamed(e, *atoms):
        # _xreplace(e, subs) when e is built from ``atoms`` (and numbers): e itself if none
        # of them is substituted
        for a in atoms:
            if a in subs:
                return _xreplace(e, subs, xmemo, leaves)
        return e

    def temp(expr, rexpr=None, key=None):
        # a temporary for expr; one already made for an equal expression is reused (the
        # number is still consumed, so the names -- and sympy's argument orders -- are those
        # the value numbering of :func:`_jac_program` would leave).  rexpr: expr renamed
        # (value_number).  key: made's key of expr (value_number: :func:`_made_key`; given
        # for a column sum that is not built, expr None)
        k = next(counter)                # (the Symbol only when a statement is made)
        if key is None:
            key = _made_key(expr) if vn and expr.is_Add else expr
        hit = made.get(key)
        if hit is not None:
            return hit
        t = made[key] = sp.Symbol(f"{dtmp}{k}")
        if vn:
            emit(t, rexpr)
        else:
            out.append(Stmt(t, expr))
        return t

    for nd in order:
        e = nd.expr
        # value numbering: does e read a substituted symbol (then its partials may too)?
        ren_e = vn and bool(subs) and not subs.keys().isdisjoint(_free(e, fsyms))
        if not isinstance(nd.lhs, str):
            if vn:
                emit(nd.lhs, _xreplace(e, subs, xmemo, leaves) if ren_e else e, nd.pivot)
            else:
                out.append(Stmt(nd.lhs, e, nd.pivot))
        fs = sorted((s for s in _free(e, fsyms) if s in deriv or s in lin), key=_symbol_sort_key)
        parts = []                       # (base, local partial atom)
        grad = _gradient(e, set(fs), fsyms, {}) if GRADIENT and fs else None
        for s in fs:
            g = grad[s] if grad is not None else _partial(e, s, fsyms)
            if g == 0:
                continue
            if not (g.is_Symbol or g.is_Number):
                g = temp(g, _xreplace(g, subs, xmemo, leaves) if ren_e else g) if vn else temp(g)
            if s in lin:
                if vn:
                    parts += [(b, m, renamed(m, g, cb)) for b, cb in lin[s].items() for m in (_mul_atoms(g, cb),)]
                else:
                    parts += [(b, _mul_atoms(g, cb), None) for b, cb in lin[s].items()]
            else:
                parts.append((s, g, renamed(g, g) if vn else None))
        bases: dict = {}
        for b, g, rg in parts:
            bases.setdefault(b, []).append((g, rg))
        co: dict = {}                    # base -> d value / d base (one atom per base)
        for b in bases:
            gs = bases[b]
            if len(gs) == 1:
                v, rv = gs[0]
            else:
                v = _fadd(*[g for g, _ in gs])
                if vn:
                    rv = v if all(g is rg for g, rg in gs) else _xreplace(v, subs, xmemo, leaves)
            if v == 0:
                continue
            if not (v.is_Symbol or v.is_Number):
                v = temp(v, rv) if vn else temp(v)
            co[b] = v
        if co and not isinstance(nd.lhs, str) and preacc and _eliminate(len(co), uses.get(nd.lhs, 0)):
            lin[nd.lhs] = co
            continue
        acc: dict = {}
        dd: dict = {}
        if vn:
            # column -> its terms (g, ds, g renamed, ds renamed); the columns with a renamed term
            rcols: set = set()
            for b, g in co.items():
                rg = subs.get(g, g) if g.is_Symbol else g
                rdb = rderiv[b]
                for c, ds in deriv[b].items():
                    a = acc.get(c)
                    if a is None:
                        a = acc[c] = []
                    rds = rdb[c]
                    if rg is not g or rds is not ds:
                        rcols.add(c)
                    a.append((g, ds, rg, rds))
            for c in sorted(acc):
                pl = acc[c]
                if c in rcols:
                    # renamed: the sum of the renamed terms (sympy's canonical sum) is the
                    # statement; the sum before renaming only decides (0, an atom, made)
                    rterms = [_mul_atoms(g, ds) if rg is g and rds is ds else _mul_renamed(rg, rds)
                              for g, ds, rg, rds in pl]
                    key = _pairs_key(pl) if DIRECT_SUM_KEYS and len(pl) > 1 else None
                    if key is not None:  # an Add of those monomials: not 0, not an atom
                        if _CHECK_FAST:
                            ref = _fadd(*[_mul_atoms(g, ds) for g, ds, _, _ in pl])
                            assert ref.is_Add and _made_key(ref) == key, (pl, ref)
                        dd[c] = temp(None, _fadd(*rterms), key)
                        continue
                    v = _fadd(*[_mul_atoms(g, ds) for g, ds, _, _ in pl])
                    if v == 0:
                        continue
                    if not (v.is_Symbol or v.is_Number):
                        v = temp(v, _fadd(*rterms))
                else:
                    v = _fadd(*[_mul_atoms(g, ds) for g, ds, _, _ in pl])
                    if v == 0:
                        continue
                    if not (v.is_Symbol or v.is_Number):
                        v = temp(v, v)
                dd[c] = v
        else:
            for b, g in co.items():
                for c, ds in deriv[b].items():
                    acc.setdefault(c, []).append(_mul_atoms(g, ds))
            for c in sorted(acc):
                terms = acc[c]
                v = _fadd(*terms)
                if v == 0:
                    continue
                if not (v.is_Symbol or v.is_Number):
                    v = temp(v)
                dd[c] = v
        if isinstance(nd.lhs, str):
            r = out_row(nd.lhs)
            if r is not None:
                rows[r] = dd
        elif dd:
            deriv[nd.lhs] = dd
            if vn:
                rderiv[nd.lhs] = {c: subs.get(v, v) if v.is_Symbol else v for c, v in dd.items()}
    if vn:
        rows = {r: {c: subs.get(v, v) if v.is_Symbol else v for c, v in dd.items()} for r, dd in rows.items()}
    return out, rows


# forward_jacobian (value_number) decides a renamed column sum of products of two distinct
# symbols (or of one symbol) from its terms, without building the sum before renaming (off:
# built, as before; the same program)
DIRECT_SUM_KEYS = True


def _made_key(e):
    """forward_jacobian's ``made`` key of the sum ``e`` (value_number): when e is a commutative
    sum whose terms are all symbols and products of two distinct symbols (no number), the
    frozenset of its terms' identities (a symbol itself, a product the frozenset of its two
    symbols) -- two such sums are equal exactly when these sets are, since a canonical sum's
    terms are distinct and in sympy's order, and a product of two distinct symbols is
    determined by the pair; anything else is its own key.  So a column sum that is never
    built (:func:`_pairs_key`) meets an equal expression made otherwise."""
    if not e.is_commutative:
        return e
    ids = []
    for a in e.args:
        if a.is_Symbol:
            ids.append(a)
        elif a.is_Mul:
            args = a.args
            if len(args) != 2 or not (args[0].is_Symbol and args[1].is_Symbol):
                return e
            ids.append(frozenset(args))
        else:
            return e
    return frozenset(ids)


def _pairs_key(pl):
    """:func:`_made_key` of ``_fadd(*[_mul_atoms(g, ds) for g, ds, ...])`` read off the factor
    pairs, when that sum is a sum of that many distinct terms each a commutative symbol or a
    product of two distinct commutative symbols (``_mul_atoms`` with a factor 1, or of two
    distinct symbols); None otherwise (then the sum is built)."""
    ids = []
    for g, ds, _, _ in pl:
        if ds is _ONE:
            if not (g.is_Symbol and g.is_commutative):
                return None
            ids.append(g)
        elif g is _ONE:
            if not (ds.is_Symbol and ds.is_commutative):
                return None
            ids.append(ds)
        else:
            if not (g.is_Symbol and ds.is_Symbol and g.is_commutative and ds.is_commutative):
                return None
            f = frozenset((g, ds))
            if len(f) != 2:
                return None
            ids.append(f)
    key = frozenset(ids)
    return key if len(key) == len(ids) else None


def _free(e, memo: dict):
    """``e.free_symbols``, memoized in ``memo`` over the DAG (flexmex.derive.model.free_symbols:
    each distinct subexpression's set built once from its arguments'; sympy walks the whole
    tree on every call).  The sets are shared: not to be modified."""
    return free_symbols(e, memo)


# _symbol_compare of two Symbols by per-symbol keys (_symbol_key; off: Basic.compare memoized
# per pair); the same answers
SYMBOL_KEYS = True

_SORT_KEY: dict = {}            # Symbol -> sympy.default_sort_key(Symbol) (a pure function of it)


def _symbol_sort_key(s):
    """``sympy.default_sort_key(s)``, memoized per symbol."""
    k = _SORT_KEY.get(s)
    if k is None:
        k = _SORT_KEY[s] = sp.default_sort_key(s)
    return k


_SYMBOL_CMP: dict = {}          # (a, b) -> Basic.compare(a, b) of two Symbols (a pure function of them)
_SYMBOL_KEY: dict = {}          # Symbol -> (len, content) of its _hashable_content (a pure function of it)


def _symbol_key(s):
    """A key whose order is ``Basic.compare``'s between two objects of class Symbol: the same
    class, so compare decides on the length of ``_hashable_content()`` (the name and the
    assumption items), then its items one by one -- a string and (name, value) tuples, compared
    as Python compares them, which is what a tuple does; memoized per symbol."""
    k = _SYMBOL_KEY.get(s)
    if k is None:
        hc = s._hashable_content()
        k = _SYMBOL_KEY[s] = (len(hc), hc)
    return k


def _symbol_compare(a, b) -> int:
    if SYMBOL_KEYS and type(a) is _SYMBOL and type(b) is _SYMBOL:
        ka, kb = _symbol_key(a), _symbol_key(b)
        return (ka > kb) - (ka < kb)
    r = _SYMBOL_CMP.get((a, b))
    if r is None:
        r = _SYMBOL_CMP[(a, b)] = sp.Basic.compare(a, b)
    return r


def _mul_atoms(a, b):
    """``a * b`` for a, b Symbols or Numbers: sympy's product, built directly in the cases
    whose canonical form is known (a factor 1; two distinct Symbols, in sympy's argument
    order ``Basic.compare``) -- the same expression sympy's ``Mul`` returns, without its
    flattening and assumption queries; anything else through ``Mul``."""
    if b is _ONE:
        return a
    if a is _ONE:
        return b
    if a.is_Symbol and b.is_Symbol and a != b:
        return sp.Mul._from_args((a, b) if _symbol_compare(a, b) < 0 else (b, a), True)
    return a * b


def _mul_renamed(a, b):
    """``_xreplace(_mul_atoms(g, ds), subs)`` given g, ds renamed to a, b (each a Symbol, a
    Number or a negated Symbol: what the value numbering substitutes): sympy's product
    ``a * b``, built directly for two distinct symbols with their signs (``-1`` first, then
    the symbols in sympy's argument order), else :func:`_fmul`."""
    if b is _ONE:
        return a
    if a is _ONE:
        return b
    x, y, neg = a, b, False
    if x.is_Mul and _is_negated_symbol(x):
        neg, x = True, x.args[1]
    if y.is_Mul and _is_negated_symbol(y):
        neg, y = not neg, y.args[1]
    if x.is_Symbol and y.is_Symbol and x != y:
        xy = (x, y) if _symbol_compare(x, y) < 0 else (y, x)
        r = sp.Mul._from_args((sp.S.NegativeOne,) + xy if neg else xy, True)
        if _CHECK_FAST:
            assert r == sp.Mul(a, b) and r.args == sp.Mul(a, b).args, (a, b, r)
        return r
    return _fmul(a, b)


def _partial(e, s, memo: dict | None = None):
    """d e / d s for the operations of the planned programs (+, *, numeric powers, sin, cos;
    anything else by sympy's diff): linear in the size of e, without sympy's Derivative.
    ``memo`` caches free symbols (:func:`_free`).  A product's factor of derivative 1 is
    dropped by rebuilding the canonical product of the other factors directly (removing a
    factor keeps sympy's argument order; a number times a sum goes through ``Mul``)."""
    if memo is None:
        memo = {}
    if e == s:
        return _ONE
    if s not in _free(e, memo):
        return sp.S.Zero
    if e.is_Add:
        return _fadd(*[_partial(a, s, memo) for a in e.args if s in _free(a, memo)])
    if e.is_Mul:
        args = e.args
        terms = []
        for i, a in enumerate(args):
            if s in _free(a, memo):
                da = _partial(a, s, memo)
                rest = args[:i] + args[i + 1:]
                if da is _ONE and len(rest) == 1:
                    terms.append(rest[0])
                elif (da is _ONE and len(rest) > 1 and not any(r.is_Number for r in rest[1:])
                      and not (rest[0].is_Number and (len(rest) == 2 and rest[1].is_Add or rest[0] is _ONE))):
                    terms.append(sp.Mul._from_args(rest, e.is_commutative))
                else:
                    terms.append(_fmul(da, *rest))
        return _fadd(*terms)
    if e.is_Pow and e.exp.is_Number:
        b, k = e.args
        return k * b ** (k - 1) * _partial(b, s, memo)
    if isinstance(e, sp.sin):
        return sp.cos(e.args[0]) * _partial(e.args[0], s, memo)
    if isinstance(e, sp.cos):
        return -sp.sin(e.args[0]) * _partial(e.args[0], s, memo)
    return sp.diff(e, s)          # pragma: no cover - not produced by the emitter


# forward_jacobian takes a statement's partials from one walk of its expression (_gradient)
# instead of one walk per symbol (_partial); the same expressions
GRADIENT = True


def _gradient(e, want: set, memo: dict, gmemo: dict) -> dict:
    """``{s: _partial(e, s, memo)}`` for every s of ``want`` that e contains, from one walk of e
    (each distinct subexpression once, ``gmemo``; ``memo``: free symbols, :func:`_free`) instead
    of one walk per symbol: the same expressions, built from the same pieces in the same order
    -- a sum's terms and a product's product-rule terms in argument order, a product's factor
    of derivative 1 dropped as :func:`_partial` drops it, ``k*b**(k-1)`` of a power, the cosine
    (minus sine) of sin (cos) made once per node instead of once per symbol."""
    r = gmemo.get(e)
    if r is not None:
        return r
    if e.is_Symbol:
        r = {e: _ONE} if e in want else {}
    elif not e.args or want.isdisjoint(_free(e, memo)):
        r = {}
    elif e.is_Add:
        terms: dict = {}
        for a in e.args:
            for s, da in _gradient(a, want, memo, gmemo).items():
                terms.setdefault(s, []).append(da)
        r = {s: _fadd(*t) for s, t in terms.items()}
    elif e.is_Mul:
        args = e.args
        terms = {}
        for i, a in enumerate(args):
            ga = _gradient(a, want, memo, gmemo)
            if not ga:
                continue
            rest = args[:i] + args[i + 1:]
            if len(rest) == 1:
                direct = rest[0]
            elif (len(rest) > 1 and not any(q.is_Number for q in rest[1:])
                  and not (rest[0].is_Number and (len(rest) == 2 and rest[1].is_Add or rest[0] is _ONE))):
                direct = sp.Mul._from_args(rest, e.is_commutative)
            else:
                direct = None
            for s, da in ga.items():
                term = direct if (da is _ONE and direct is not None) else _fmul(da, *rest)
                terms.setdefault(s, []).append(term)
        r = {s: _fadd(*t) for s, t in terms.items()}
    elif e.is_Pow and e.exp.is_Number:
        b, k = e.args
        gb = _gradient(b, want, memo, gmemo)
        kb = k * b ** (k - 1)
        r = {s: kb * d for s, d in gb.items()}
    elif isinstance(e, (sp.sin, sp.cos)):
        ga = _gradient(e.args[0], want, memo, gmemo)
        f = sp.cos(e.args[0]) if isinstance(e, sp.sin) else -sp.sin(e.args[0])
        r = {s: f * d for s, d in ga.items()}
    else:                         # pragma: no cover - not produced by the emitter
        r = {s: sp.diff(e, s) for s in _free(e, memo) if s in want}
    gmemo[e] = r
    return r


# In the derivative program, a temporary that is only the negation of a symbol (t = -s: a
# partial such as -pd[k], -t) is not kept: its readers take -s.
INLINE_NEGATIONS = True


def _is_negated_symbol(e) -> bool:
    """``e`` is -s for a symbol s: in a reader's sum the sign becomes a subtraction
    (a + b*(-s) prints as a - b*s, bit-identical), so the negation and the temporary that would
    hold it (live across the program: a register or a spill) both go."""
    return e.is_Mul and len(e.args) == 2 and e.args[0] == -1 and e.args[1].is_Symbol


def _xreplace(e, rule: dict, memo: dict, leaves: set):
    """``e.xreplace(rule)``, the same expression, over the DAG: each distinct subexpression is
    rebuilt once (``memo``, valid while ``rule`` does not change for the atoms it was built
    from, which are added to ``leaves``), and products and sums through :func:`_fmul` /
    :func:`_fadd` (sympy's ``Mul`` / ``Add`` when flattening has something to do), as
    ``Basic._xreplace`` rebuilds with ``e.func(*args)``."""
    r = memo.get(e)
    if r is None:
        if e in rule:
            r = rule[e]
            leaves.add(e)
        elif not e.args:
            r = e
            leaves.add(e)
        else:
            args = [_xreplace(a, rule, memo, leaves) for a in e.args]
            if all(a is b for a, b in zip(args, e.args)):
                r = e
            elif e.is_Mul:
                r = _fmul(*args)
            elif e.is_Add:
                r = _fadd(*args)
            else:
                r = e.func(*args)
        memo[e] = r
    return r


def _value_number(stmts: list[Stmt]) -> list[Stmt]:
    """Statements whose expression repeats an earlier one's (after renaming) reuse its value
    (cheap global value numbering; the derivative program has many equal partials)."""
    subs: dict = {}
    seen: dict = {}
    out = []
    xmemo: dict = {}
    leaves: set = set()          # the atoms xmemo's entries were built from
    for nd in stmts:
        e = nd.expr
        if subs:
            e = _xreplace(e, subs, xmemo, leaves)
        if isinstance(nd.lhs, str) or nd.pivot:
            out.append(Stmt(nd.lhs, e, nd.pivot))
            continue
        hit = seen.get(e)
        if hit is None and (e.is_Symbol or e.is_Number or (INLINE_NEGATIONS and _is_negated_symbol(e))):
            hit = e
        if hit is not None:
            if nd.lhs in leaves:         # read before this definition: xmemo may be stale
                xmemo.clear()
                leaves.clear()
            subs[nd.lhs] = hit
            continue
        seen[e] = nd.lhs
        out.append(Stmt(nd.lhs, e, nd.pivot))
    return out


def ccs(rows: dict, ncols: int, col0: int = 0):
    """Compressed-column pattern of the entries rows[r][c] with col0 <= c < col0 + ncols:
    (colptr, rowind, [(row, col)] in CCS order)."""
    entries = sorted(((c - col0, r) for r, dd in rows.items() for c in dd if col0 <= c < col0 + ncols))
    colptr = [0] * (ncols + 1)
    for c, _ in entries:
        colptr[c + 1] += 1
    for c in range(ncols):
        colptr[c + 1] += colptr[c]
    return colptr, [r for _, r in entries], [(r, c + col0) for c, r in entries]


def _jac_program(base: list[Stmt], seeds: dict, out_row, blocks):
    """The planned program of a Jacobian: :func:`forward_jacobian` of ``base``, the nonzeros
    stored as ``<array>[k]`` in CCS order for each (array, ncols, col0) of ``blocks``, then the
    demand-driven schedule of :func:`plan` (which drops what no nonzero
    and no pivot check needs).  No second sympy CSE: the derivative statements are small
    already and a value-numbering pass merges the repeated ones.  Returns (planned statements, patterns per block)."""
    stmts, rows = forward_jacobian(base, seeds, out_row, value_number=FUSED_VALUE_NUMBER)
    pats = []
    outs = []
    for arr, ncols, col0 in blocks:
        colptr, rowind, entries = ccs(rows, ncols, col0)
        pats.append((colptr, rowind))
        outs += [Stmt(f"{arr}[{k}]", rows[r][c]) for k, (r, c) in enumerate(entries)]
    if FUSED_VALUE_NUMBER:           # numbered in forward_jacobian as the statements were made
        return _schedule(stmts + outs, outputs_last=False), pats
    return _schedule(_value_number(stmts + outs), outputs_last=False), pats


# value numbering of the Jacobian programs inside forward_jacobian (off: the _value_number pass
# after it; the same program)
FUSED_VALUE_NUMBER = True


def macro_ident(name: str) -> str:
    """A manifest name as the tail of a C macro: every character outside [A-Za-z0-9_] becomes
    '_', letters upper-case ("delta_2" -> "DELTA_2", "EI_3" -> "EI_3")."""
    import re

    return re.sub(r"[^A-Za-z0-9_]", "_", name).upper()


def index_macros(NAME: str, groups) -> list[tuple[str, int, str]]:
    """(macro, index, name) for every entry of ``groups`` = [(letter, names)]: <NAME>_<letter>_<NAME>;
    two names giving one macro are an emitter error (ValueError)."""
    seen: dict = {}
    out = []
    for letter, names in groups:
        for i, n in enumerate(names):
            m = f"{NAME}_{letter}_{macro_ident(n)}"
            if m in seen:
                raise ValueError(f"index macro {m} would name both {seen[m]} and {letter} {n!r}")
            seen[m] = f"{letter} {n!r}"
            out.append((m, i, n))
    return out


def version_number(v: str) -> int:
    """"major.minor.patch" -> major * 10000 + minor * 100 + patch (non-digits ignored)."""
    import re

    parts = [int(re.match(r"\d*", s).group() or 0) for s in (v.split(".") + ["0", "0"])[:3]]
    return parts[0] * 10000 + parts[1] * 100 + parts[2]


def abi_hash(layout: dict) -> str:
    """16 hex digits (64 bits) of the SHA-256 of the layout (names, order and sizes of x, u, p,
    pd, work; the statements that write pd): changes with any layout, not with the numbers."""
    import hashlib
    import json

    return hashlib.sha256(json.dumps(layout, sort_keys=True).encode()).hexdigest()[:16].upper()


def capi(model, st: Structure, sp_: Prepared, prepare: Code, xnames: dict, pnames: dict, ctx: dict) -> dict:
    """The template context of the C API completion (see :func:`build`)."""
    name, NAME = ctx["name"], ctx["NAME"]
    xs = [v.symbol for v in model.states]
    us = [v.symbol for v in model.inputs]
    ps = [v.symbol for v in model.params]
    vs = [v.symbol for v in model.velocities]
    nx, nu_, nv = len(xs), len(us), len(vs)

    # rhs Jacobian (x, u, pd) -> Jx (d xdot/dx), Ju (d xdot/du), CCS
    seeds = {s: j for j, s in enumerate(xs)}
    seeds.update({s: nx + j for j, s in enumerate(us)})

    def xdot_row(lhs):
        return int(lhs[len("xdot["):-1]) if lhs.startswith("xdot[") else None

    jac_order, (jx, ju) = _jac_program(sp_.rhs, seeds, xdot_row, [("Jx", nx, 0), ("Ju", nu_, nx)])
    rhs_jac = print_jac_program(jac_order, xnames, "t")
    assert rhs_jac.uses <= {"x", "u", "pd"}, rhs_jac.uses

    # output Jacobian (x, p, pd) -> Jy (d y/dx): the velocities program, then y(x, p, vbar)
    base = [nd for nd in sp_.velocities if not isinstance(nd.lhs, str)]
    base += [Stmt(f"y[{i}]", _numbers_as_floats(sp.sympify(o[1]))) for i, o in enumerate(model.outputs)]
    base = plan(base, "h", outputs_last=False)

    def y_row(lhs):
        return int(lhs[len("y["):-1]) if lhs.startswith("y[") else None

    yjac_order, (jy,) = _jac_program(base, {s: j for j, s in enumerate(xs)}, y_row,
                                     [("Jy", nx, 0)])
    out_jac = print_jac_program(yjac_order, {**xnames, **pnames}, "t")
    assert out_jac.uses <= {"x", "p", "pd"}, out_jac.uses

    # momenta pbar = Phi vbar + p0 (seed eq. 186) and p0, from (x, vbar, p)
    mnames = {**{s: f"x[{i}]" for i, s in enumerate(xs)}, **pnames,
              **{s: f"vbar[{i}]" for i, s in enumerate(vs)}}
    marg = {}
    for arr, syms in (("x", xs), ("p", ps), ("vbar", vs)):
        marg.update({s: arr for s in syms})
    # pbar_i = p0_i + sum_j Phi_ij vbar_j from the stored slots L of <name>_phi_blocks_ (the
    # structural nonzeros of Phi, each once: Phi is symmetric)
    terms: list = [[] for _ in range(nv)]
    for (a, b), k in sorted(st.slot.items(), key=lambda kv: kv[1]):
        if (a, b) not in st.phi_nonzero:
            continue
        i, j = st.order[a], st.order[b]
        terms[i].append(f"L[{k}]*vbar[{j}]")
        if i != j:
            terms[j].append(f"L[{k}]*vbar[{i}]")
    pbar_sums = [_balanced(t, "+") if t else "0.0" for t in terms]
    p0code = _cse_code(list(model.p0), [f"p0[{i}]" for i in range(nv)], _Printer(mnames), "t", marg)
    p0_into_pbar = _retarget(p0code, [f"pbar[{i}]" for i in range(nv)])
    mom_state = [model.index(s.name) for s in model.pbar]

    macros = index_macros(NAME, [("X", [v.name for v in model.states]), ("U", [v.name for v in model.inputs]),
                                 ("P", [v.name for v in model.params]), ("V", [v.name for v in model.velocities]),
                                 ("Y", [o[0] for o in model.outputs])])
    npd_core = ctx["npd"]
    npd = npd_core + ABI_SLOTS
    # work: max(packed Phi, pd) + vbar (energy, power, outputs), + NX for <name>_initial_state
    nwork = max(ctx["nslot"], npd) + nv + nx
    layout = {
        "name": name, "x": [v.name for v in model.states], "u": [v.name for v in model.inputs],
        "p": [v.name for v in model.params], "v": [v.name for v in model.velocities],
        "y": [o[0] for o in model.outputs], "npd": npd, "nwork": nwork, "nslot": ctx["nslot"],
        "pd_groups": list(ctx["pd_groups"]), "pd_pivots": list(ctx["pd_pivots"]),
        "prepare": prepare.lines, "jx": jx, "ju": ju, "jy": jy, "abi": 1,
    }
    h = abi_hash(layout)
    version = generator_version()
    return {
        "npd_core": npd_core, "npd": npd, "nwork": nwork,
        "abi_hash": h, "abi_hi": int(h[:8], 16), "abi_lo": int(h[8:], 16), "err_abi": ERR_ABI,
        "version": version, "version_num": version_number(version),
        "macros": macros,
        "jx": jx, "ju": ju, "jy": jy,
        "rhs_jac": rhs_jac, "outputs_jac": out_jac, "pbar_sums": pbar_sums, "p0code": p0code,
        "p0_into_pbar": p0_into_pbar,
        "mom_state": mom_state,
        "config_check": "(" + _balanced([f"x[{i}]*0.0" for i in range(nx) if i not in mom_state], "+") + ") == 0.0",
    }
