"""Session 10 (branch s10norm) shortcuts of the C build's normal form and CSE conversion
(derive/emit/c.py): each must build exactly the expression sympy's constructors (or the
general rule it shortcuts) build -- compared by ``srepr`` (argument order and number
precision included: ``srepr`` of every atom; ``srepr`` alone re-sorts a sum's or a
product's arguments), since the printed C follows from it."""
import sympy as sp
from sympy.core.parameters import distribute

from flexmex.derive.emit import c

x, y, l, r, a, b = sp.symbols("x y l r a b", real=True)
t1, t2 = sp.symbols("t1 t2")                  # no assumptions, like the CSE temporaries
inf_sym = sp.Symbol("w", infinite=True)


def tree(e):
    """The expression with its arguments in their stored order (atoms by ``srepr``)."""
    if isinstance(e, (list, tuple)):
        return [tree(a) for a in e]
    if not e.args:
        return sp.srepr(e)
    return (type(e).__name__, [tree(a) for a in e.args])


def _same(got, want):
    assert tree(got) == tree(want), (got, want)


def test_fmul_is_sympys_mul():
    F = sp.Float
    cases = [
        # repeated symbols with integer exponents: combined as Mul.flatten does
        (x / l, F(1.0) * l * r * (a + b)), (x / l, l), (x ** 2, x ** -2), (x, x, l), (2 * x, 1 / x),
        (x / l, F(1.0) * l * (a + b)), (1 / l, 1 / l, a), (l ** 3, l ** -1, x), (x, x),
        # ... and what still goes to sympy: non-integer exponents, non-symbol bases
        (sp.sqrt(x), sp.sqrt(x)), ((a + b), (a + b) ** -1, x), (sp.cos(x), sp.cos(x)),
        # Floats among the numbers: multiplied in Mul.flatten's order (direct numbers first,
        # then a product's), which matters for rounding: 0.1*0.3*0.2 != 0.1*0.2*0.3
        (F(0.1), F(0.2) * x, F(0.3)), (F(0.1), F(0.2) * x, F(0.3), sp.Rational(1, 3) * y),
        (F(0.5688257437099108), l ** 2 * r), (F(1.0), l * r), (F(2.5), F(0.4) * x),
        (F(0.0), x), (F(0.0) * x, F(2.0) * y), (F(-1.5), -x * y),
        (F(1.0), a + b), (F(0.3), F(2.0) * (a + b)),
    ]
    for dist in (False, True):
        with distribute(dist):
            for fs in cases:
                _same(c._fmul(*fs), sp.Mul(*fs))


def test_fadd_float_checks_are_sympys():
    F = sp.Float
    cases = [(F(0.0), x), (F(0.0), F(1.5) * x, y), (F(2.5), x, y), (F(0.0) * x, y), (x, F(-0.0)),
             (F(1e-300) * x, F(3.0), y)]
    for ts in cases:
        _same(c._fadd(*ts), sp.Add(*ts))


def test_fpow_is_sympys_pow():
    cases = [(t1 + t2, 2), (x + y, 2), (x + y, -1), (x + y, -2), (x + y + a, 3), (x + 1, 2),
             (t1 * x + t2, 2), (x + inf_sym, 2), (x + y, 1), (x + y, 0), (sp.Integer(2) + sp.sqrt(3), 2),
             (x, 2), (sp.Float(1.5) + x, 2)]
    for base, k in cases:
        _same(c._fpow(base, sp.Integer(k)), sp.Pow(base, sp.Integer(k)))
    assert c._fpow(x + inf_sym, sp.Integer(2)) == sp.Pow(x + inf_sym, 2)


def _general(H, e):
    """Hoister._norm by the general rule (the monomial shortcut switched off)."""
    H._norm_monomial = lambda e: None
    try:
        return H._norm(e)
    finally:
        del H._norm_monomial


def test_norm_monomial_is_the_general_rule():
    F = sp.Float
    exprs = [F(0.5) * a * x * y, 2 * a * b * x, a * x ** 2 / l, x * y, -x, a * b * x ** -2 * y ** 3,
             F(1.0) * l * r * x, sp.Rational(3, 4) * a ** 2 * x, a * x * (y + 1), a * sp.cos(x)]
    for params in ([a, b, l, r], []):
        for e in exprs:
            H = c.Hoister(params)
            got = H._norm(e)
            want = _general(c.Hoister(params), e)
            assert [(tree(m), tree(ts)) for m, ts in got.items()] == \
                [(tree(m), tree(ts)) for m, ts in want.items()], (params, e, got, want)


def test_cse_back_reuses_unchanged_nodes():
    """The CSE's conversion with the original nodes recorded equals the conversion without
    them (every node rebuilt), and reuses the originals where nothing changed."""
    import symengine as se

    F = sp.Float
    s = sp.Symbol("s", real=True)
    f17 = sp.Float(0.7829917560396258, 17)    # as the model's numbers: not a double's 15 digits
    exprs = [a * x * y + b * x * y + a * b, F(0.7829917560396258) * x * y + a * x * y, f17 * l * r + y,
             f17 * x * y + a * x * y,
             (a * x * (-y - s) + b) ** 2, F(2.0) * x + F(2.0) * y, x / 2 + y / 2, sp.cos(a * x) * a * x,
             (a + b) ** -1 * x * y, a * b * x]
    fwd, back, orig = {}, {}, {}

    def to_se(e):                     # as c.cse converts (Floats as RealDouble)
        if e in fwd:
            return fwd[e]
        if e.is_Float:
            q = se.RealDouble(float(e))
        elif e.is_Symbol:
            back[f"in{len(back)}"] = e
            q = se.Symbol(f"in{len(back) - 1}")
        elif e.is_Rational:
            q = se.Rational(int(e.p), int(e.q))
        elif e.is_Add:
            q = se.Add(*[to_se(t) for t in e.args])
        elif e.is_Mul:
            q = se.Mul(*[to_se(t) for t in e.args])
        elif e.is_Pow:
            q = se.Pow(to_se(e.args[0]), to_se(e.args[1]))
        else:
            q = getattr(se, e.func.__name__)(*[to_se(t) for t in e.args])
        fwd[e] = q
        if e.args:
            orig.setdefault(q, e)
        return q

    sexprs = [to_se(e) for e in exprs]
    repl, reduced = se.cse(sexprs)
    se_func = {n: getattr(se, n) for n in c._SE_FUNCS}
    with distribute(False):
        fast = c._cse_back(repl, reduced, dict(back), se_func, sp.numbered_symbols("u"), orig)
        slow = c._cse_back(repl, reduced, dict(back), se_func, sp.numbered_symbols("u"), {})
    assert tree([list(p) for p in fast[0]] + list(fast[1])) == tree([list(p) for p in slow[0]] + list(slow[1]))
    nodes = set()
    for e in exprs:
        nodes |= set(sp.preorder_traversal(e))
    got = [v for _, v in fast[0]] + list(fast[1])
    reused = {id(q) for e in got for q in sp.preorder_traversal(e) if q.args} & {id(q) for q in nodes}
    assert reused                     # at least one original node came back as itself


def test_cse_matches_without_reuse_on_a_model():
    """smallsat_cmg's rhs as the C build CSEs it: the same result with and without the
    original nodes (``_cse_back``'s ``orig`` emptied)."""
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft
    from flexmex.derive.emit.pipeline import CONFIG_DIR

    m = derive(load_spacecraft(CONFIG_DIR / "smallsat_cmg.toml"))
    exprs = list(m.xdot) + [m.T, m.V]
    orig_back = c._cse_back
    with distribute(False):
        fast = c.cse(exprs, sp.numbered_symbols("t"))
        try:
            c._cse_back = lambda *args: orig_back(*args[:5], {})
            slow = c.cse(exprs, sp.numbered_symbols("t"))
        finally:
            c._cse_back = orig_back
    assert tree([list(p) for p in fast[0]] + list(fast[1])) == tree([list(p) for p in slow[0]] + list(slow[1]))


def test_factor_expr_memo_is_to_expr():
    """Hoister's memo of a sum factor's to_expr (_factor_expr) against to_expr on every call:
    the same normal forms, placeholders and coefficients, for smallsat_cmg's Phi entries, pbar -
    p0 and xdot, with the parameters hoisted and without (direct_rhs's hoister)."""
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft
    from flexmex.derive.emit.pipeline import CONFIG_DIR

    m = derive(load_spacecraft(CONFIG_DIR / "smallsat_cmg.toml"))
    nv = len(m.velocities)
    exprs = [m.Phi[i, j] for i in range(nv) for j in range(i, nv) if m.Phi[i, j] != 0]
    exprs += [m.pbar[i] - m.p0[i] for i in range(nv)] + list(m.xdot)
    with distribute(False):
        for params in ([v.symbol for v in m.params], []):
            fast, slow = c.Hoister(params), c.Hoister(params)
            slow._factor_expr = slow.to_expr
            got = [fast.to_expr(fast.norm(e)) for e in exprs]
            want = [slow.to_expr(slow.norm(e)) for e in exprs]
            assert tree(got) == tree(want)
            assert tree(fast.coefs) == tree(slow.coefs) and fast.placeholders == slow.placeholders
            assert len(fast._texpr) > 0
