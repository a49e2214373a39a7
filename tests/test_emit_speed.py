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
             (x,), (), (2 * x, 3 * y, -2 * x), (sp.Float(1.5) * x, sp.Float(2.5) * x),
             (2 * x * y, x * y), (x * y * z, 3 * x * y * z), (2 * x, x * y, -x), (sp.Float(2.0) * x * y, y * x),
             (x * y, x * z, y * z, 2 * x * y * z), (-x * y, x, y), (sp.sin(x) * y, 2 * sp.sin(x))]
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


def _poly_quadratic_form(T, local):
    """The reference: H read off sp.Poly(T, *local).terms() (what the derivation did before)."""
    H = sp.zeros(len(local), len(local))
    for monom, coeff in sp.Poly(T, *local).terms():
        assert sum(monom) == 2
        i, k = [i for i, n in enumerate(monom) for _ in range(n)]
        if i == k:
            H[i, i] += 2 * coeff
        else:
            H[i, k] += coeff
            H[k, i] += coeff
    return H


def test_quadratic_form_matrix_is_polys():
    """flexmex.derive.model._quadratic_form_matrix reads H off the expanded T term by term, in
    the coefficient domain Poly would choose: the same expressions as sp.Poly (srepr, so Float
    precision and 1.0 factors included) on a real beam body (Floats from the modal integrals),
    the hub (Rationals), products, and a T that is not a sum of monomials (Poly itself)."""
    from flexmex.derive import energy
    from flexmex.derive.model import _quadratic_form_matrix

    w = sp.Matrix(sp.symbols("w1:4", real=True))
    v = sp.Matrix(sp.symbols("v1:4", real=True))
    vec = lambda n: sp.Matrix(sp.symbols(f"{n}1:4", real=True))  # noqa: E731
    rho, ln, m = sp.symbols("rho l m", positive=True)
    nu = sp.Matrix(sp.symbols("nu1:3", real=True))
    mu = sp.Matrix(sp.symbols("mu1:3", real=True))
    bodies = [energy.beam_body(1, w, v, vec("b"), vec("r"), vec("n"), rho, ln, nu, mu),
              energy.hub_body(m, vec("c"), sp.Matrix(3, 3, sp.symbols("I1:10", real=True)), w, v)]
    x, y = sp.symbols("x y", real=True)
    a, b = sp.symbols("a b", real=True)
    cases = [(bd.T, bd.local) for bd in bodies]
    cases += [(sp.expand(a * x ** 2 / 2 + b * x * y + sp.Float(1.5) * y ** 2), [x, y]),
              ((a * x ** 2 + b * y ** 2) / 2, [x, y]), (a * x * y, [x, y])]
    for T, local in cases:
        got, ref = _quadratic_form_matrix(T, local), _poly_quadratic_form(T, local)
        assert [sp.srepr(e) for e in got] == [sp.srepr(e) for e in ref], T
    assert any(e.atoms(sp.Float) for e in _quadratic_form_matrix(*cases[0]))   # the Float domain was met
    with pytest.raises(ValueError, match="degree 3"):
        _quadratic_form_matrix(a * x ** 3 + b * x * y, [x, y])


def test_entrywise_jacobian_and_diff_are_sympys():
    from flexmex.derive.model import _jacobian, _mdiff

    x, y, z = sp.symbols("x y z", real=True)
    f = sp.Matrix([x * sp.cos(y) + z, sp.Integer(3), y ** 2 * z, sp.sin(x * z)])
    assert _jacobian(f, [x, y, z]) == f.jacobian([x, y, z])
    A = sp.Matrix([[x * y, 2], [sp.cos(z) * x, y]])
    for s in (x, y, z):
        assert _mdiff(A, s) == A.diff(s)
        assert _mdiff(f, s) == f.diff(s)


@pytest.mark.skipif(not __import__("shutil").which("gcc"), reason="gcc not found")
def test_split_program_is_bit_identical(tmp_path):
    """print_program's split (the functions <name>_prepare_ is cut into) computes the same
    doubles as the one-function program: the same statements, values handed on through wk."""
    import subprocess

    p = sp.symbols("p0:4", real=True)
    a = sp.symbols("a0:12", real=True)
    stmts = [cemit.Stmt(a[0], p[0] * p[1] + sp.Float(0.1, 17)), cemit.Stmt(a[1], p[2] + p[3], True),
             cemit.Stmt(a[2], a[0] * a[1] - p[0]), cemit.Stmt("pd[0]", a[2] + a[0]),
             cemit.Stmt(a[3], sp.cos(a[2]) * a[1]), cemit.Stmt(a[4], a[3] ** 2 + a[0] / a[1]),
             cemit.Stmt("pd[1]", a[4] * a[2] - a[3]), cemit.Stmt(a[5], a[4] + a[0] * p[3]),
             cemit.Stmt("pd[2]", a[5] * a[1] + a[2])]
    names = {s: f"p[{i}]" for i, s in enumerate(p)}
    whole = cemit.print_program(stmts, names, "a", defer_outputs=False)
    cut = cemit.print_program(stmts, names, "a", defer_outputs=False, split=2, split_args=["p", "pd"])
    assert not whole.parts and len(cut.parts) == 5 and cut.nkeep >= 2
    assert cut.lines == whole.lines
    src = ["#include <math.h>", "#include <stdio.h>",
           "static int whole(const double *restrict p, double *restrict pd)", "{"]
    src += ["    " + ln for ln in cemit.c_lines(whole, ["p"])] + ["    return 0;", "}"]
    for k, part in enumerate(cut.parts):
        src += [f"static int part{k}(const double *restrict p, double *restrict pd, double *restrict wk)", "{"]
        src += ["    " + ln for ln in part] + ["    return 0;", "}"]
    src += ["int main(void)", "{", "    double p[4], pd[3], pc[3], wk[%d];" % max(cut.nkeep, 1), "    int k, i;",
            "    for (k = 0; k < 50; ++k) {",
            "        for (i = 0; i < 4; ++i) p[i] = 0.37 * (k + 1) + 0.11 * i;",
            "        if (whole(p, pd)) return 3;"]
    src += [f"        if (part{k}(p, pc, wk)) return 3;" for k in range(len(cut.parts))]
    src += ["        for (i = 0; i < 3; ++i) printf(\"%a %a\\n\", pd[i], pc[i]);", "    }", "    return 0;", "}"]
    (tmp_path / "t.c").write_text("\n".join(src) + "\n")
    subprocess.run(["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "t.c", "-lm", "-o", "t"],
                   cwd=tmp_path, check=True)
    out = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True, check=True).stdout.split("\n")
    pairs = [ln.split() for ln in out if ln]
    assert len(pairs) == 150 and all(x == y for x, y in pairs)
