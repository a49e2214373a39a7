"""Kinetic and potential energy of every body, from the velocity of its mass elements.

Each body is described by a few *local velocity* symbols ell (components of its velocities
in a frame where its mass distribution is simple) and its kinetic energy
T_b = 1/2 int |velocity of the element|^2 dm written in them. The model then maps ell to the
system velocities vbar (ell = Y vbar + ell_0) and assembles Phi = sum Y^T H_b Y.  Nothing here
is copied from the seed's printed energies; each T_b is obtained by integrating the element
velocity:

* rigid hub: element at r moves with v + omega x r; the integrand is expanded in the
  components of r and each monomial replaced by its moment (int dm = m, int r dm = c,
  int r r^T dm = S = 1/2 tr(I) 1 - I, the inverse of I = tr(S) 1 - S);
* gimbal frame and rotor of a device: rigid bodies whose mass centre is fixed in the hub
  (its translational energy is carried by the hub's moments, seed eq. 2), with principal
  axes (a_s, a_t, a_g); the angular velocity components on those axes are
  (a_s.omega [+ omega_swr], a_t.omega, a_g.omega + delta_dot) because the axes are orthonormal;
* Euler-Bernoulli appendage (seed eq. 118 kinematics): in the orthonormal appendage frame
  (e_r = r0/l, e_n = n x r0/l, n) the element at xi = x/l sits at b + xi l e_r + w(xi) e_n,
  w = sum phi_i(xi) nu_i, and moves with u = v + omega x r + w_dot e_n. Writing
  u = sum_k f_k(xi) c_k over the basis f = (1, xi, phi_1..phi_m) gives
  int |u|^2 dm = rho l sum_kl G_kl c_k . c_l with the Gram matrix G_kl = int_0^1 f_k f_l dxi;
* strain energy 1/2 int_0^l EI (v'')^2 dx = 1/2 (EI/l^3) nu^T Khat nu (v'' = phi'' nu / l^2,
  dx = l dxi).
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import sympy as sp
from sympy.core.mul import _mulsort
from sympy.functions.elementary.exponential import ExpBase
from sympy.core.parameters import global_parameters as _global_parameters

from .modes import modal_integrals


class Body:
    """A body's kinetic energy in its local velocity symbols.

    ``T`` is a quadratic form in ``local``; ``local_of`` expresses each local symbol through the
    system velocities, parameters and configuration (linear in the velocities); ``aux``: the
    auxiliary symbols in T and their expressions (replaced after differentiation).

    ``rows`` (or None): T's terms split as the derivation takes them apart to read off H
    (:func:`flexmex.derive.model.quadratic_form_rows`: per monomial of ``local``, each term's
    number and other factors), for the bodies that build T from such terms.  The derivation
    reads H from them, so that T need not be built: it is then given as ``make_T``, a function
    of no arguments called when ``T`` is first asked for (tests, ``FLEXMEX_CHECK_FAST=1``).
    """
    __slots__ = ("name", "local", "local_of", "aux", "rows", "_T", "_make_T")

    def __init__(self, name: str, local: list, T, local_of: list, aux: dict | None = None,
                 rows: dict | None = None, make_T=None):
        self.name, self.local, self.local_of, self.aux, self.rows = name, local, local_of, aux, rows
        self._T, self._make_T = T, make_T

    @property
    def T(self) -> sp.Expr:
        if self._T is None and self._make_T is not None:
            self._T, self._make_T = self._make_T(), None
        return self._T


def _symbols_distinct(*exprs) -> bool:
    """Every argument a Symbol, no two the same (the bodies' ``rows`` are written for that)."""
    return all(isinstance(e, sp.Symbol) for e in exprs) and len(set(exprs)) == len(exprs)


_ONE = sp.S.One
_CHECK_PRODUCTS = bool(os.environ.get("FLEXMEX_CHECK_FAST"))   # development check (as in emit/c.py)


def _product(a, b):
    """``a * b`` (``sympy.Mul(a, b)``), built directly where ``Mul.flatten``'s work is plain:
    the factors of both (a product's arguments, else the expression itself) commutative, at
    most one number among them (not 0 or 1, finite), no numeric base and no exp.  A base
    that occurs on both sides with integer exponents is merged as ``Mul.flatten`` merges it
    (``_gather``: the exponents added; 0 drops the factor, 1 leaves the base, else
    ``Pow(base, e)``, kept only if sympy's Pow leaves it a power of that base); any other
    repeated base goes to sympy.  Then sympy's result is the number (if any) followed by the
    other factors in its argument order (``_mulsort``, as ``Mul.flatten`` ends), unless what
    is left is a number beside a single sum (sympy distributes it) or one factor -- those
    go to sympy too, as does everything else.  A factor 1 returns the other factor, as sympy
    does.  The same expression, without the flattening's pairwise merging and assumption
    queries (hubble's assembly of Phi, p0, T: 2296 products, the direct ones ~3.5x faster;
    tests/test_gen_exact.py ``test_product_is_sympys``, and ``FLEXMEX_CHECK_FAST=1`` checks
    every product against sympy's)."""
    if b is _ONE:                       # Mul(a, 1) is a, the same object (AssocOp drops the identity)
        return a
    if a is _ONE:
        return b
    if a.is_Number or b.is_Number:
        return a * b
    fa = a.args if a.is_Mul else (a,)
    fb = b.args if b.is_Mul else (b,)
    coeff = None
    rest = []
    where = {}                          # base -> its position in rest
    dropped = False
    for f in fa + fb:
        if f.is_Number:
            if coeff is not None or f == 1 or (f.p == 0 if f.is_Rational else (f.is_zero or not f.is_finite)):
                return a * b
            coeff = f
            continue
        if f.is_Mul or not f.is_commutative or isinstance(f, ExpBase) or f is sp.S.ImaginaryUnit:
            return a * b
        base, e = f, _ONE
        if f.is_Pow:
            base, e = f.args
            if base.is_Number or base.is_Mul or isinstance(base, ExpBase) or base is sp.S.Exp1:
                return a * b
        k = where.get(base)
        if k is None:
            where[base] = len(rest)
            rest.append(f)
            continue
        g = rest[k]                     # the same base twice (once from a, once from b)
        if g is None:
            return a * b
        e0 = g.args[1] if g.is_Pow else _ONE
        if not (e.is_Integer and e0.is_Integer):
            return a * b
        n = e + e0
        if n == 0:
            rest[k] = None
            dropped = True
        elif n == 1:
            rest[k] = base
        else:
            p = sp.Pow(base, n)
            if not (p.is_Pow and p.args[0] == base and p.args[1] == n):
                return a * b
            rest[k] = p
    if dropped:
        rest = [f for f in rest if f is not None]
    if len(rest) < 2 and (coeff is None or not rest or rest[0].is_Add):
        return a * b                    # one factor, none, or a number beside a single sum
    _mulsort(rest)
    if coeff is not None:
        rest.insert(0, coeff)
    r = sp.Mul._from_args(rest, True)
    if _CHECK_PRODUCTS:
        ref = a * b
        assert r == ref and r.args == ref.args, (a, b, r)
    return r


def _mul_n(args):
    """``sympy.Mul(*args)``, built directly where ``Mul.flatten``'s work is plain, as
    :func:`_product` for two factors: the factors of every argument (a commutative product's
    arguments, else the argument) commutative, at most one number among all of them (finite,
    not 0 or 1), no two with the same base, every power an integer power (not 0) of a symbol,
    a sum or a function (no numeric base, no exp, no power of a product or a power), and more
    than one factor beside the number.  Then flatten keeps every factor as it is and returns
    the number (if any) followed by the factors in ``_mulsort`` order.  Anything else goes to
    sympy.  Used where the derivation rebuilds a product with changed arguments (at vbar = 0,
    the b substitution of H, the derivatives' product rule); ``FLEXMEX_CHECK_FAST=1`` checks
    each against sympy's (tests/test_gen_exact.py ``test_mul_n_is_sympys``)."""
    coeff = None
    rest = []
    bases = set()
    if not _global_parameters.evaluate:
        return sp.Mul(*args)
    for a in args:
        for f in (a.args if a.is_Mul else (a,)):
            if f.is_Number:
                if coeff is not None:
                    return sp.Mul(*args)
                if f.is_Rational:
                    if f.p == 0 or f is _ONE:
                        return sp.Mul(*args)
                elif not (f.is_Float and f._mpf_[1]):     # mantissa 0: 0.0, inf, nan; oo, zoo
                    return sp.Mul(*args)
                coeff = f
                continue
            if f.is_Mul or not f.is_commutative or f.is_Order or isinstance(f, ExpBase) \
                    or f is sp.S.ImaginaryUnit or f is sp.S.ComplexInfinity:
                return sp.Mul(*args)
            b = f
            if f.is_Pow:
                b, e = f.args
                if not (e.is_Integer and e.p != 0) or b.is_Number or b.is_Mul or b.is_Pow \
                        or isinstance(b, ExpBase) or b is sp.S.Exp1 or not (b.is_Symbol or b.is_Add or b.is_Function):
                    return sp.Mul(*args)
            elif not (f.is_Symbol or f.is_Add or f.is_Function):
                return sp.Mul(*args)
            if b in bases:
                return sp.Mul(*args)
            bases.add(b)
            rest.append(f)
    if len(rest) < 2:
        return sp.Mul(*args)             # one factor or none (a number beside a single sum: distributed)
    _mulsort(rest)
    if coeff is not None:
        rest.insert(0, coeff)
    r = sp.Mul._from_args(rest, True)
    if _CHECK_PRODUCTS:
        ref = sp.Mul(*args)
        assert r == ref and r.args == ref.args, (args, r, ref)
    return r


def _matmul(A: sp.Matrix, B: sp.Matrix) -> sp.Matrix:
    """``A * B`` for the derivation's matrices, the same entries sympy's product gives: each
    entry ``Add(*[A_ik * B_kj])`` over the k where both are nonzero (k ascending), without
    sympy's checks for 0 * oo (``0 * A_ik`` per entry, an assumption query on every
    expression: the entries here are finite, built from real symbols and the spacecraft
    file's finite numbers).  Exact: no expansion, no reordering beyond sympy's own."""
    if A.shape[1] != B.shape[0]:
        raise sp.ShapeError(f"Matrix size mismatch: {A.shape} * {B.shape}.")
    o = B.shape[1]
    Brows = [[(j, b) for j, b in enumerate(row) if b != 0] for row in B.tolist()]
    out = []
    for row in A.tolist():
        acc: list = [[] for _ in range(o)]
        for k, a in enumerate(row):
            if a != 0:
                for j, b in Brows[k]:
                    acc[j].append(_product(a, b))
        out.append([sp.Add(*t) if t else sp.S.Zero for t in acc])
    return sp.Matrix(out) if out else sp.zeros(A.shape[0], o)


def _const(x: float):
    if x == 0.0:
        return sp.Integer(0)
    if x == 1.0:
        return sp.Integer(1)
    return sp.Float(repr(x), 17)


def _hub_T(mass, first_moment: sp.Matrix, inertia: sp.Matrix, W: sp.Matrix, U: sp.Matrix) -> sp.Expr:
    """The hub's T, expanded: 1/2 int |U + W x r|^2 dm by the moment expansion."""
    r = sp.Matrix(sp.symbols("_r1:4", real=True))
    u = U + W.cross(r)
    integrand = sp.expand(_matmul(u.T, u)[0] / 2)
    S = sp.Rational(1, 2) * inertia.trace() * sp.eye(3) - inertia
    T = sp.Integer(0)
    for monom, coeff in sp.Poly(integrand, *r).terms():
        order = sum(monom)
        if order == 0:
            moment = mass
        elif order == 1:
            moment = first_moment[monom.index(1)]
        else:
            idx = [i for i, k in enumerate(monom) for _ in range(k)]
            moment = S[idx[0], idx[1]]
        T += coeff * moment
    return sp.expand(T)


def _hub_rows(mass, first_moment: sp.Matrix, inertia: sp.Matrix):
    """The terms of :func:`_hub_T` by monomial of (W, U) (:class:`Body` ``rows``), when the mass,
    the first moments and a symmetric inertia's entries are distinct symbols (as the derivation
    gives them), else None: T = m |U|^2 / 2 + U . (W x c) + W^T I W / 2 expanded, i.e. m/2 U_i^2,
    +-c_k W_a U_b, I_ii/2 W_i^2 and I_ij W_i W_j (i < j)."""
    c = list(first_moment)
    if not (len(c) == 3 and inertia.shape == (3, 3)
            and all(inertia[i, j] is inertia[j, i] for i in range(3) for j in range(i))):
        return None
    ients = [inertia[i, j] for i in range(3) for j in range(i, 3)]
    if not _symbols_distinct(mass, *c, *ients):
        return None
    half, one, m1 = sp.Rational(1, 2), sp.S.One, sp.S.NegativeOne
    rows: dict = {}
    for i in range(3):
        rows[(3 + i, 3 + i)] = [(half, [mass])]
    for a, b, k in ((1, 0, 2), (2, 1, 0), (0, 2, 1)):        # U_b (W_a c_k - ...): W x c
        rows[(a, 3 + b)] = [(one, [c[k]])]                   # U1 W2 c3, U2 W3 c1, U3 W1 c2
        rows[(b, 3 + a)] = [(m1, [c[k]])]                    # -U2 W1 c3, -U3 W2 c1, -U1 W3 c2
    for i in range(3):
        rows[(i, i)] = [(half, [inertia[i, i]])]
        for j in range(i + 1, 3):
            rows[(i, j)] = [(one, [inertia[i, j]])]
    return rows


def hub_body(mass, first_moment: sp.Matrix, inertia: sp.Matrix, omega: sp.Matrix, v: sp.Matrix) -> Body:
    """Rigid hub: 1/2 int |v + omega x r|^2 dm by the moment expansion."""
    W = sp.Matrix(sp.symbols("W_hub1:4", real=True))
    U = sp.Matrix(sp.symbols("U_hub1:4", real=True))
    rows = _hub_rows(mass, first_moment, inertia)
    if rows is None:
        return Body("hub", list(W) + list(U), _hub_T(mass, first_moment, inertia, W, U), list(omega) + list(v))
    return Body("hub", list(W) + list(U), None, list(omega) + list(v), rows=rows,
                make_T=lambda: _hub_T(mass, first_moment, inertia, W, U))


def device_bodies(index: int, omega: sp.Matrix, a_s, a_t, a_g, delta_dot, omega_swr,
                  I_sw, I_tw, I_sg, I_gg, I_tg) -> list[Body]:
    """Gimbal frame and rotor of device ``index`` about their (common, fixed) mass centre.

    Gimbal frame angular velocity omega + delta_dot a_g; rotor omega + delta_dot a_g + omega_swr a_s.
    Inertias about the principal axes: frame (I_sg, I_tg, I_gg), rotor (I_sw, I_tw, I_tw).
    """
    ws, wt, wg = _matmul(a_s.T, omega)[0], _matmul(a_t.T, omega)[0], _matmul(a_g.T, omega)[0]
    Gs, Gt, Gg = sp.symbols(f"Gs_{index} Gt_{index} Gg_{index}", real=True)
    Rs, Rt, Rg = sp.symbols(f"Rs_{index} Rt_{index} Rg_{index}", real=True)
    half = sp.Rational(1, 2)
    if _symbols_distinct(I_sg, I_tg, I_gg) and _symbols_distinct(I_sw, I_tw):   # rows: I/2 per square
        frame = Body(f"gimbal_{index}", [Gs, Gt, Gg], None, [ws, wt, wg + delta_dot],
                     rows={(k, k): [(half, [I])] for k, I in enumerate((I_sg, I_tg, I_gg))},
                     make_T=lambda: (I_sg * Gs**2 + I_tg * Gt**2 + I_gg * Gg**2) / 2)
        rotor = Body(f"rotor_{index}", [Rs, Rt, Rg], None, [ws + omega_swr, wt, wg + delta_dot],
                     rows={(k, k): [(half, [I])] for k, I in enumerate((I_sw, I_tw, I_tw))},
                     make_T=lambda: (I_sw * Rs**2 + I_tw * Rt**2 + I_tw * Rg**2) / 2)
        return [frame, rotor]
    frame = Body(f"gimbal_{index}", [Gs, Gt, Gg], (I_sg * Gs**2 + I_tg * Gt**2 + I_gg * Gg**2) / 2,
                 [ws, wt, wg + delta_dot])
    rotor = Body(f"rotor_{index}", [Rs, Rt, Rg], (I_sw * Rs**2 + I_tw * Rt**2 + I_tw * Rg**2) / 2,
                 [ws + omega_swr, wt, wg + delta_dot])
    return [frame, rotor]


def gram_matrix(n_modes: int) -> sp.Matrix:
    """G_kl = int_0^1 f_k f_l dxi over the basis f = (1, xi, phi_1, ..., phi_m)."""
    mi = modal_integrals(n_modes)
    G = sp.zeros(2 + n_modes, 2 + n_modes)
    G[0, 0] = 1
    G[0, 1] = G[1, 0] = sp.Rational(1, 2)
    G[1, 1] = sp.Rational(1, 3)
    for i in range(n_modes):
        G[0, 2 + i] = G[2 + i, 0] = _const(mi.m1[i])
        G[1, 2 + i] = G[2 + i, 1] = _const(mi.m2[i])
        for j in range(n_modes):
            G[2 + i, 2 + j] = _const(mi.M3[i][j])
    return G


def appendage_frame(r0: sp.Matrix, n: sp.Matrix, length) -> sp.Matrix:
    """Columns e_r = r0/l, e_n = n x r0 / l, n (orthonormal when |r0| = l, |n| = 1, n . r0 = 0)."""
    e_r = r0 / length
    e_n = n.cross(r0) / length
    return sp.Matrix.hstack(e_r, e_n, n)


def _beam_T_sympy(W, U, B, rho, length, nu, mu, G) -> sp.Expr:
    """T of the seed's uniform beam as sympy expands it: sum_kl G_kl c_k . c_l over the Ritz basis
    (k <= l, off-diagonal pairs twice), times rho l / 2, expanded."""
    e1, e2 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
    coeffs = [U + W.cross(B), W.cross(length * e1)]
    coeffs += [nu[i] * W.cross(e2) + mu[i] * e2 for i in range(len(nu))]
    total = sp.Integer(0)
    for k in range(len(coeffs)):
        for l in range(k, len(coeffs)):
            if G[k, l] == 0:
                continue
            weight = G[k, l] if k == l else 2 * G[k, l]
            total += weight * sp.expand((coeffs[k].T * coeffs[l])[0])
    return sp.expand(rho * length * total / 2)


def _poly(*pairs) -> dict:
    """A polynomial {monomial: int} from (coefficient, symbol positions) pairs; a monomial is a
    sorted tuple of symbol positions (a power repeats its position); zero coefficients dropped."""
    d: dict = {}
    for c, mono in pairs:
        key = tuple(sorted(mono))
        d[key] = d.get(key, 0) + c
    return {k: c for k, c in d.items() if c}


def _pdot(a: list, b: list) -> dict:
    """a . b of two 3-vectors of :func:`_poly` polynomials, expanded."""
    out: dict = {}
    for pa, pb in zip(a, b):
        for ma, ca in pa.items():
            for mb, cb in pb.items():
                key = tuple(sorted(ma + mb))
                out[key] = out.get(key, 0) + ca * cb
    return {k: c for k, c in out.items() if c}


def _beam_T_terms(W, U, B, rho, length, nu, mu, G):
    """:func:`_beam_T_sympy`'s expression (seed eq. 118 kinematics), built term by term: the dot
    products c_k . c_l are expanded as integer polynomials, and each of their monomials c m
    becomes ``Mul(weight c / 2, rho, l, m)`` -- the product sympy's distribution forms (the numbers
    are exact either way: a Gram weight times an integer and 1/2) -- and T the ``Add`` of all of
    them, without building and re-expanding the nested sum.  ``None`` if two pairs (k, l) share a
    monomial (sympy's expand would then add their coefficients: left to it)."""
    got = _beam_T_items(W, U, B, rho, length, nu, mu, G)
    return None if got is None else _T_of_items(*got, length)


def _beam_T_items(W, U, B, rho, length, nu, mu, G):
    """The terms of :func:`_beam_T_terms` as ``(number, rho, monomial)`` (a monomial a sorted
    tuple of positions in ``syms``), with ``syms`` and the positions of the local velocities
    (W, U, mu) in ``syms``; ``None`` if two pairs share a monomial."""
    m = len(nu)
    syms = list(W) + list(U) + list(B) + [length] + list(nu) + list(mu)
    w1, w2, w3, u1, u2, u3, b1, b2, b3, L = range(10)
    NU = [10 + i for i in range(m)]
    MU = [10 + m + i for i in range(m)]
    # c_0 = U + W x B, c_1 = W x (l e1) = l (0, W3, -W2), c_(2+i) = nu_i W x e2 + mu_i e2
    coeffs = [[_poly((1, (u1,)), (1, (w2, b3)), (-1, (w3, b2))),
               _poly((1, (u2,)), (1, (w3, b1)), (-1, (w1, b3))),
               _poly((1, (u3,)), (1, (w1, b2)), (-1, (w2, b1)))],
              [{}, _poly((1, (w3, L))), _poly((-1, (w2, L)))]]
    coeffs += [[_poly((-1, (NU[i], w3))), _poly((1, (MU[i],))), _poly((1, (NU[i], w1)))] for i in range(m)]
    half = sp.Rational(1, 2)
    seen: set = set()
    items = []
    for k in range(len(coeffs)):
        for l in range(k, len(coeffs)):
            if G[k, l] == 0:
                continue
            weight = G[k, l] if k == l else 2 * G[k, l]
            for mono, c in _pdot(coeffs[k], coeffs[l]).items():
                if mono in seen:
                    return None
                seen.add(mono)
                items.append((weight * c * half, rho, mono))
    return items, syms, [w1, w2, w3, u1, u2, u3] + MU


def _factors(syms: list, mono: tuple, skip=()) -> list:
    """The symbols of a monomial (sorted positions), a repeated one as its power; ``skip``: positions left out."""
    return [syms[j] if mono.count(j) == 1 else sp.Pow(syms[j], mono.count(j))
            for j in sorted(set(mono)) if j not in skip]


def _T_of_items(items, syms, local_pos, length) -> sp.Expr:
    """T = Add of ``Mul(number, rho, l, *monomial)`` over the items (the beams' T)."""
    return sp.Add(*[sp.Mul(num, rho, length, *_factors(syms, mono)) for num, rho, mono in items])


def _rows_of_items(items, syms, local_pos, length) -> dict:
    """:class:`Body` ``rows`` of the T of :func:`_T_of_items`: the term ``Mul(number, rho, l,
    *monomial)`` stores its number (none if 1: ``S.One``), rho, l times the monomial's l
    (``l**2`` when the monomial holds l, as ``Mul`` merges them), the monomial's other
    symbols; the local velocities among them make the key."""
    L = syms.index(length)
    where = {p: k for k, p in enumerate(local_pos)}
    rows: dict = {}
    for num, rho, mono in items:
        key = tuple(sorted(where[j] for j in mono if j in where))
        nl = mono.count(L)
        pws = [rho, length if nl == 0 else sp.Pow(length, nl + 1)] + _factors(syms, mono, skip=(L, *where))
        rows.setdefault(key, []).append((num, pws))
    return rows


def beam_body(index: int, omega: sp.Matrix, v: sp.Matrix, b: sp.Matrix, r0: sp.Matrix, n: sp.Matrix,
              rho, length, nu: sp.Matrix, mu: sp.Matrix) -> Body:
    """1/2 int_0^l rho |v + omega x r(x) + w_dot(x) e_n|^2 dx in the appendage frame."""
    m = len(nu)
    R = appendage_frame(r0, n, length)
    W = sp.Matrix(sp.symbols(f"W_{index}_1:4", real=True))     # omega in the appendage frame
    U = sp.Matrix(sp.symbols(f"U_{index}_1:4", real=True))     # v in the appendage frame
    B = sp.Matrix(sp.symbols(f"B_{index}_1:4", real=True))     # b in the appendage frame
    G = gram_matrix(m)
    got = _beam_T_items(W, U, B, rho, length, nu, mu, G)
    b_local = _matmul(R.T, b)
    local_of = list(_matmul(R.T, omega)) + list(_matmul(R.T, v)) + list(mu)
    local, aux = list(W) + list(U) + list(mu), {B[i]: b_local[i] for i in range(3)}
    if got is None:                     # pragma: no cover -- two pairs share a monomial: sympy's expand
        return Body(f"appendage_{index}", local, _beam_T_sympy(W, U, B, rho, length, nu, mu, G), local_of, aux)
    return Body(f"appendage_{index}", local, None, local_of, aux, rows=_rows_of_items(*got, length),
                make_T=lambda: _T_of_items(*got, length))


def beam_potential(EI, length, nu: sp.Matrix) -> sp.Expr:
    """1/2 int_0^l EI (v'')^2 dx with v'' = phi''(xi) nu / l^2 and dx = l dxi."""
    mi = modal_integrals(len(nu))
    m = len(nu)
    Khat = sp.Matrix(m, m, lambda i, j: _const(mi.K[i][j]))
    return EI / length**3 * _matmul(_matmul(nu.T, Khat), nu)[0] / 2


# ------------------------------------------------------------------------------------------------
# Appendages as they are built (issue 10): stepped sections, a second bending plane, a tip body
# ------------------------------------------------------------------------------------------------
@dataclass
class Section:
    """One section of a beam for the Ritz sums: its run-time rho, EI, EI_n (symbols; EI_n None
    without a second plane) and the integrals of the shapes over it (``flexmex.derive.modes``: the
    :class:`~flexmex.derive.modes.ModalIntegrals` of the whole length for a uniform beam, exact
    z0, z1, z2 = 1, 1/2, 1/3; a :class:`~flexmex.derive.modes.SegmentIntegrals` for a section)."""
    rho: sp.Expr
    EI: sp.Expr
    EI_n: sp.Expr | None
    z: tuple                    # int 1, int xi, int xi^2 over the section
    m1: tuple
    m2: tuple
    M3: tuple
    K: tuple


def uniform_section(rho, EI, EI_n, n_shapes: int) -> Section:
    mi = modal_integrals(n_shapes)
    return Section(rho, EI, EI_n, (sp.Integer(1), sp.Rational(1, 2), sp.Rational(1, 3)), mi.m1, mi.m2, mi.M3, mi.K)


def _gram_entry(sec: Section, k: tuple, l: tuple):
    """int_section f_k f_l dxi for basis functions named ('1',), ('xi',), ('phi', i) (0-based i)."""
    kinds = sorted([k, l], key=lambda t: ("1", "xi", "phi").index(t[0]))
    a, b = kinds
    if a[0] == "1":
        return {"1": sec.z[0], "xi": sec.z[1]}.get(b[0]) if b[0] != "phi" else _c(sec.m1[b[1]])
    if a[0] == "xi":
        return sec.z[2] if b[0] == "xi" else _c(sec.m2[b[1]])
    return _c(sec.M3[a[1]][b[1]])


def _c(x):
    return x if isinstance(x, sp.Basic) else _const(float(x))


def _stepped_T_sympy(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n) -> sp.Expr:
    """T of a stepped / two-plane beam as sympy expands it: l/2 sum_kl (1 or 2) (sum_s rho_s
    G^s_kl) c_k . c_l over the Ritz basis (k <= l), expanded."""
    e1, e2, e3 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
    coeffs = [(("1",), U + W.cross(B)), (("xi",), W.cross(length * e1))]
    coeffs += [(("phi", i), nu_u[i] * W.cross(e2) + mu_u[i] * e2) for i in range(len(nu_u))]
    coeffs += [(("phi", j), nu_n[j] * W.cross(e3) + mu_n[j] * e3) for j in range(len(nu_n))]
    total = sp.Integer(0)
    for k in range(len(coeffs)):
        for l in range(k, len(coeffs)):
            dot = sp.expand((coeffs[k][1].T * coeffs[l][1])[0])
            if dot == 0:
                continue
            weight = sp.Add(*[sec.rho * _gram_entry(sec, coeffs[k][0], coeffs[l][0]) for sec in sections])
            if weight == 0:
                continue
            total += (1 if k == l else 2) * weight * dot
    return sp.expand(length * total / 2)


def _stepped_T_terms(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n):
    """:func:`_stepped_T_sympy`'s expression built term by term, as :func:`_beam_T_terms`: each
    monomial c m of an expanded dot product c_k . c_l and each section s whose Gram entry g_s is
    not 0 give ``Mul((1 or 2) g_s c / 2, rho_s, l, m)`` (exact numbers: g_s times an integer and
    a power of 2), T the ``Add`` of all of them.  ``None`` if two (pair, section) share a
    monomial and a rho (sympy's expand would add their coefficients: left to it)."""
    got = _stepped_T_items(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n)
    return None if got is None else _T_of_items(*got, length)


def _stepped_T_items(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n):
    """The terms of :func:`_stepped_T_terms` as :func:`_beam_T_items` gives them."""
    mu_count, mn_count = len(nu_u), len(nu_n)
    syms = (list(W) + list(U) + list(B) + [length] + list(nu_u) + list(mu_u) + list(nu_n)
            + list(mu_n))
    w1, w2, w3, u1, u2, u3, b1, b2, b3, L = range(10)
    NU = [10 + i for i in range(mu_count)]
    MU = [10 + mu_count + i for i in range(mu_count)]
    NN = [10 + 2 * mu_count + j for j in range(mn_count)]
    MN = [10 + 2 * mu_count + mn_count + j for j in range(mn_count)]
    # c_0 = U + W x B, c_1 = l (0, W3, -W2), u-plane nu_i W x e2 + mu_i e2 = (-nu_i W3, mu_i, nu_i W1),
    # n-plane nu_j W x e3 + mu_j e3 = (nu_j W2, -nu_j W1, mu_j)
    coeffs = [(("1",), [_poly((1, (u1,)), (1, (w2, b3)), (-1, (w3, b2))),
                        _poly((1, (u2,)), (1, (w3, b1)), (-1, (w1, b3))),
                        _poly((1, (u3,)), (1, (w1, b2)), (-1, (w2, b1)))]),
              (("xi",), [{}, _poly((1, (w3, L))), _poly((-1, (w2, L)))])]
    coeffs += [(("phi", i), [_poly((-1, (NU[i], w3))), _poly((1, (MU[i],))), _poly((1, (NU[i], w1)))])
               for i in range(mu_count)]
    coeffs += [(("phi", j), [_poly((1, (NN[j], w2))), _poly((-1, (NN[j], w1))), _poly((1, (MN[j],)))])
               for j in range(mn_count)]
    half = sp.Rational(1, 2)
    seen: set = set()
    items = []
    for k in range(len(coeffs)):
        for l in range(k, len(coeffs)):
            dot = _pdot(coeffs[k][1], coeffs[l][1])
            if not dot:
                continue
            ws = []
            for sec in sections:
                g = _gram_entry(sec, coeffs[k][0], coeffs[l][0])
                if g != 0:
                    ws.append((sec.rho, g if k == l else 2 * g))
            for mono, c in dot.items():
                for rho, g in ws:
                    if (mono, rho) in seen:
                        return None
                    seen.add((mono, rho))
                    items.append((g * c * half, rho, mono))
    return items, syms, [w1, w2, w3, u1, u2, u3] + MU + MN


def stepped_beam_body(index: int, omega: sp.Matrix, v: sp.Matrix, b: sp.Matrix, r0: sp.Matrix, n: sp.Matrix,
                      length, sections: list[Section], nu_u: sp.Matrix, mu_u: sp.Matrix,
                      nu_n: sp.Matrix, mu_n: sp.Matrix) -> Body:
    """1/2 int_0^l rho(x) |v + omega x r(x) + w_dot e_n + w_n_dot n|^2 dx, section by section.

    The element at xi = x/l sits at r = b + xi l e_r + w(xi) e_n + w_n(xi) n (appendage frame
    e_r = r0/l, e_n = n x r0/l, n), w = sum_i phi_i nu_u_i (the seed's plane, eq. 118) and
    w_n = sum_j phi_j nu_n_j (the second plane), so u = v + omega x r + w_dot e_n + w_n_dot n
    = sum_k f_k(xi) c_k over f = (1, xi, phi_1..phi_mu, phi_1..phi_mn) with
    c = (v + omega x b, omega x l e_r, nu_u_i omega x e_n + mu_u_i e_n, nu_n_j omega x n + mu_n_j n),
    and int |u|^2 dm = l sum_s rho_s sum_kl G^s_kl c_k . c_l, G^s_kl = int_section f_k f_l dxi.
    """
    W = sp.Matrix(sp.symbols(f"W_{index}_1:4", real=True))
    U = sp.Matrix(sp.symbols(f"U_{index}_1:4", real=True))
    B = sp.Matrix(sp.symbols(f"B_{index}_1:4", real=True))
    got = _stepped_T_items(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n)
    R = appendage_frame(r0, n, length)
    b_local = _matmul(R.T, b)
    local_of = list(_matmul(R.T, omega)) + list(_matmul(R.T, v)) + list(mu_u) + list(mu_n)
    local, aux = list(W) + list(U) + list(mu_u) + list(mu_n), {B[i]: b_local[i] for i in range(3)}
    if got is None:                     # pragma: no cover -- shared monomials: sympy's expand
        T = _stepped_T_sympy(W, U, B, length, sections, nu_u, mu_u, nu_n, mu_n)
        return Body(f"appendage_{index}", local, T, local_of, aux)
    return Body(f"appendage_{index}", local, None, local_of, aux, rows=_rows_of_items(*got, length),
                make_T=lambda: _T_of_items(*got, length))


def stepped_beam_potential(length, sections: list[Section], nu_u: sp.Matrix, nu_n: sp.Matrix) -> sp.Expr:
    """1/2 int_0^l (EI (w'')^2 + EI_n (w_n'')^2) dx = sum_s (1/(2 l^3)) (EI_s nu_u^T K^s nu_u
    + EI_n_s nu_n^T K^s nu_n), K^s_ij = int_section phi_i'' phi_j'' dxi (w'' = phi'' nu / l^2)."""
    V = sp.Integer(0)
    for sec in sections:
        for EI, nu in ((sec.EI, nu_u), (sec.EI_n, nu_n)):
            m = len(nu)
            if m == 0:
                continue
            K = sp.Matrix(m, m, lambda i, j: _c(sec.K[i][j]))
            V += EI * _matmul(_matmul(nu.T, K), nu)[0] / 2
    return V / length**3


def tip_body(index: int, omega: sp.Matrix, v: sp.Matrix, b: sp.Matrix, r0: sp.Matrix, n: sp.Matrix, length,
             m_tip, J_tip: sp.Matrix, tip_u, tip_n, rate_u, rate_n, srate_u, srate_n) -> Body:
    """A rigid body with its mass centre at the beam's tip (body-frame components).

    Its point moves with the tip: r_P = b + r0 + w(l) e_n + w_n(l) n, so
    v_P = v + omega x r_P + w_dot(l) e_n + w_n_dot(l) n; its angular velocity adds to the hub's
    the rate of the tip section's small rotation, theta = w'(l) n - w_n'(l) e_n (a slope w' of
    the displacement along e_n turns e_r towards e_n: a rotation about n; a slope w_n' along n
    turns e_r towards n: a rotation about -e_n), Omega = omega + theta_dot.
    T = 1/2 m |v_P|^2 + 1/2 Omega^T J Omega, J about the tip point in body axes.  Arguments:
    tip displacements ``tip_u``, ``tip_n`` (w(l), w_n(l)), their rates ``rate_*`` and the slope
    rates ``srate_*`` (w_dot'(l)), linear in the modal amplitudes and rates.  J is not turned by
    theta: like the beam's displacement field, the tip body's rotation is kept to first order
    in the amplitudes (T stays quadratic in them, as the beam's does).
    """
    e_n = n.cross(r0) / length
    r_P = b + r0 + tip_u * e_n + tip_n * n
    v_P = v + omega.cross(r_P) + rate_u * e_n + rate_n * n
    Om = omega + srate_u * n - srate_n * e_n
    P = sp.Matrix(sp.symbols(f"P_tip_{index}_1:4", real=True))
    O = sp.Matrix(sp.symbols(f"O_tip_{index}_1:4", real=True))
    T = sp.expand(m_tip * _matmul(P.T, P)[0] / 2 + _matmul(_matmul(O.T, J_tip), O)[0] / 2)
    return Body(f"tip_{index}", list(P) + list(O), T, list(v_P) + list(Om))
