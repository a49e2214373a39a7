"""The symbolic model: T, V, the momentum map Phi, momenta and the first-order equations.

From the energies of :mod:`flexmex.derive.energy` (every mass element's velocity), with the
quasi-velocities omega, v of the body frame and the true coordinates delta (gimbal angles),
theta (cyclic wheel angles) and nu (modal amplitudes):

* Phi = d^2 T / d vbar^2 (seed eqs. 71, 184, 209) and p0 = dT/dvbar at vbar = 0, so that the
  generalized momenta are pbar = dT/dvbar = Phi vbar + p0 (p0 carries the constant rotor
  momenta of CMGs, seed eq. 90);
* Boltzmann-Hamel equations for the quasi-velocities (L independent of attitude and
  position): d/dt(dL/dv) + omega x dL/dv = f_e, d/dt(dL/domega) + omega x dL/domega
  + v x dL/dv = g_e, i.e. h_dot = -omega x h - v x p + g_e, p_dot = -omega x p + f_e;
* Lagrange's equations for the true coordinates: h_ga_dot = dL/ddelta + g_g,
  h_swa_dot = dL/dtheta + g_w = g_w (theta cyclic), h_nu_dot = dL/dnu;
* kinematics delta_dot, nu_dot = mu, q_dot = 1/2 G(q) omega.

Device kinds (per device): ``gmw`` keeps both the gimbal and the spin degrees of freedom;
``mw`` locks the gimbal at the run-time parameter delta_lock (no delta, h_ga states, no g_g);
``cmg`` holds the rotor rate relative to the gimbal at the run-time parameter omega_swr
(no h_swa state, no g_w input; the motor torque that holds it does work omega_swr*h_swa_dot).

Energy balance: with E = T + V - sum_cmg omega_swr h_swa (the Jacobi integral, equal to
T + V when the cluster has no CMG), dE/dt = g_e.omega + f_e.v + g_g.delta_dot + g_w.omega_swr
(seed eqs. 105-108 extended with V and with the CMG constraint).

Phi is never inverted symbolically: the numeric side solves Phi vbar = pbar - p0.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp
from sympy.core.mul import _mulsort

from . import energy
from .energy import _matmul, _mul_n
from .kinematics import device_axes, quaternion_rate_matrix
from .modes import phi_slope_tip, segment_integrals

if TYPE_CHECKING:                      # the annotation of Model.numeric only
    from .numeric import NumericModel

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Var:
    name: str
    symbol: sp.Symbol
    unit: str
    meaning: str
    default: float | None = None


@dataclass
class DeviceSymbols:
    name: str
    kind: str
    index: int                    # 1-based
    a_s0: sp.Matrix
    a_g: sp.Matrix
    I_sw: sp.Symbol
    I_tw: sp.Symbol
    I_sg: sp.Symbol
    I_gg: sp.Symbol
    I_tg: sp.Symbol
    delta: sp.Expr                # state symbol (gmw, cmg) or parameter delta_lock (mw)
    delta_dot: sp.Expr            # velocity symbol or 0
    omega_swr: sp.Expr            # velocity symbol (gmw, mw) or parameter (cmg)
    a_s: sp.Matrix = None
    a_t: sp.Matrix = None

    @property
    def gimballed(self) -> bool:
        return self.kind in ("gmw", "cmg")

    @property
    def free_spin(self) -> bool:
        return self.kind in ("gmw", "mw")

    @property
    def I_s(self):
        return self.I_sw + self.I_sg

    @property
    def I_t(self):
        return self.I_tw + self.I_tg

    @property
    def I_g(self):
        return self.I_gg + self.I_tw


@dataclass
class AppendageSymbols:
    name: str
    index: int
    b: sp.Matrix
    r0: sp.Matrix
    n: sp.Matrix
    rho: sp.Symbol
    l: sp.Symbol
    EI: sp.Symbol
    nu: sp.Matrix                 # every modal amplitude: the u-plane's, then the n-plane's
    mu: sp.Matrix
    h_nu: sp.Matrix
    modes_u: int = 0              # modes bending along u = n x r0 / l (the seed's plane)
    modes_n: int = 0              # modes bending along n (second plane, issue 10)
    sections: list = None         # energy.Section per stepped section (None: the seed's uniform beam)
    m_tip: sp.Symbol = None       # tip body (issue 10) or None
    J_tip: sp.Matrix = None

    @property
    def nu_u(self) -> sp.Matrix:
        return self.nu[:self.modes_u, :]

    @property
    def nu_n(self) -> sp.Matrix:
        return self.nu[self.modes_u:, :]


@dataclass
class Model:
    spacecraft: object
    states: list[Var]
    inputs: list[Var]
    params: list[Var]
    velocities: list[Var]
    devices: list[DeviceSymbols]
    appendages: list[AppendageSymbols]
    omega: sp.Matrix
    v: sp.Matrix
    h: sp.Matrix
    p: sp.Matrix
    q: sp.Matrix
    T: sp.Expr
    V: sp.Expr
    V_appendages: list[sp.Expr]
    Phi: sp.Matrix
    p0: sp.Matrix
    pbar: sp.Matrix
    Q_delta: sp.Matrix            # dL/ddelta for gimballed devices (at fixed velocities)
    Q_nu: sp.Matrix               # dL/dnu for every mode
    xdot: sp.Matrix               # in terms of x, u, p and the velocity symbols vbar
    power: sp.Expr                # in terms of u and vbar
    E: sp.Expr                    # balanced energy T + V - sum_cmg omega_swr h_swa
    h_c: sp.Matrix                # cluster momentum (seed eqs. 212, 217, 218-220 by kind)
    J: sp.Matrix                  # inertia-like matrix of h = J omega + h_c (eqs. 211, 216, 219)
    outputs: list[tuple[str, sp.Expr, str, str]] = field(default_factory=list)
    T0: sp.Expr | None = None     # T at vbar = 0 (T = 1/2 vbar^T Phi vbar + p0^T vbar + T0)

    # --- vectors of symbols -------------------------------------------------------
    @property
    def x(self) -> sp.Matrix:
        return sp.Matrix([s.symbol for s in self.states])

    @property
    def u(self) -> sp.Matrix:
        return sp.Matrix([s.symbol for s in self.inputs])

    @property
    def p_sym(self) -> sp.Matrix:
        return sp.Matrix([s.symbol for s in self.params])

    @property
    def vbar(self) -> sp.Matrix:
        return sp.Matrix([s.symbol for s in self.velocities])

    @property
    def name(self) -> str:
        return self.spacecraft.name

    def index(self, name: str, group: str | None = None) -> int:
        """Position of ``name`` within its group (states, inputs, params, velocities).

        Names are unique within a group; a name found in two groups needs ``group``.
        """
        groups = {"states": self.states, "inputs": self.inputs, "params": self.params,
                  "velocities": self.velocities}
        if group is not None:
            groups = {group: groups[group]}
        hits = [(g, i) for g, vars_ in groups.items() for i, var in enumerate(vars_) if var.name == name]
        if not hits:
            raise KeyError(name)
        if len(hits) > 1:
            raise KeyError(f"{name} is in several groups {[g for g, _ in hits]}: pass group=")
        return hits[0][1]

    def default_params(self) -> np.ndarray:
        return np.array([v.default for v in self.params], dtype=float)

    def numeric(self) -> "NumericModel":
        from .numeric import NumericModel

        return NumericModel(self)


_CHECK_FAST = bool(os.environ.get("FLEXMEX_CHECK_FAST"))   # development check (as in emit/c.py)


def _stored(e):
    """The expression as stored, node for node (class and arguments in their stored order)."""
    return sp.srepr(e) if not e.args else (type(e).__name__,) + tuple(_stored(a) for a in e.args)


def _sym(name: str) -> sp.Symbol:
    return sp.Symbol(name, real=True)


def _quadratic_form_matrix(T: sp.Expr, local: list[sp.Symbol]) -> sp.Matrix:
    """H with T = 1/2 ell^T H ell (the Hessian of T in ell), read off the polynomial's coefficients.

    The expanded T (a sum of monomials, as the energies build it) is split term by term into
    its power product of ``local`` and the cofactor; the cofactors are brought into one
    coefficient domain as ``sp.Poly(T, *local)`` does (``construct_domain``: e.g. every number
    a Float of the widest precision once T holds a Float) and summed there per monomial, so H's
    entries are the expressions ``Poly(...).terms()`` gives, without Poly's re-expansion of T.
    Anything else (T not a sum of such terms) goes through ``sp.Poly`` itself.

    Raises if T is not a homogeneous quadratic form in ``local`` (a derivation error).
    """
    from sympy.polys.constructor import construct_domain

    n = len(local)
    pos = {s: i for i, s in enumerate(local)}
    monos: dict[tuple, list] = {}
    terms = sp.Add.make_args(T) if T.is_Add else None
    for t in terms or ():
        idx, rest = [], []
        for f in sp.Mul.make_args(t):
            b, e = f.as_base_exp()
            if b in pos and e.is_Integer and e > 0:
                idx += [pos[b]] * int(e)
            elif not pos.keys().isdisjoint(f.free_symbols):
                terms = None            # not a power product in ell: Poly decides
                break
            else:
                rest.append(f)
        if terms is None:
            break
        monos.setdefault(tuple(sorted(idx)), []).append(sp.Mul(*rest))
    if terms is None:
        items = []
        for monom, coeff in sp.Poly(T, *local).terms():
            items.append(([i for i, k in enumerate(monom) for _ in range(k)], coeff))
    elif (items := _monomial_cofactors(monos)) is not None:
        pass
    else:
        keys = list(monos)
        K, conv = construct_domain([c for k in keys for c in monos[k]])
        it = iter(conv)
        items = []
        for key in keys:
            tot = K.zero
            for _ in monos[key]:
                tot += next(it)
            items.append((list(key), K.to_sympy(tot)))
    return _assemble_H(n, items)


def _assemble_H(n: int, items) -> sp.Matrix:
    """H from the (local positions, coefficient) items of the quadratic form's monomials."""
    H = sp.zeros(n, n)
    for idx, coeff in items:
        if len(idx) != 2:
            raise ValueError(f"kinetic energy term of degree {len(idx)} in the local velocities")
        i, k = idx
        if i == k:
            H[i, i] += 2 * coeff
        else:
            H[i, k] += coeff
            H[k, i] += coeff
    return H


def quadratic_form_rows(n: int, rows: dict) -> sp.Matrix:
    """:func:`_quadratic_form_matrix` of the T whose terms ``rows`` lists, without building T:
    ``rows`` maps each monomial of the local velocities (a sorted tuple of their positions) to
    the list of its terms' ``(number, [other factors])`` -- each term of T being ``number *
    factors * monomial``, its number and factors as ``Mul`` stores them (a number 1 as
    ``S.One``), the factors symbols or positive integer powers of symbols, the monomials of T
    distinct.  These are what :func:`_quadratic_form_matrix` splits T's terms into (its
    ``_monomial_cofactors`` case), and the same coefficient domain and sums follow
    (:func:`_cofactor_items`).  The bodies of :mod:`flexmex.derive.energy` that know their terms
    give them so (``Body.rows``): T's terms are built and taken apart again otherwise.
    ``FLEXMEX_CHECK_FAST=1`` compares with the H read off T (derive), as
    tests/test_gen_exact.py ``test_body_rows_are_T`` does."""
    return _assemble_H(n, _cofactor_items(rows))


def _monomial_cofactors(monos: dict):
    """The (key, coefficient) items of :func:`_quadratic_form_matrix` when every cofactor is a
    monomial ``number * symbol**k * ...`` (positive integer powers of symbols), else ``None``.

    ``construct_domain`` then picks ZZ, QQ or RealField(prec = the widest Float's) -- the ground
    domain of the polynomial ring over the cofactors' symbols, or the domain itself when they are
    numbers -- by the same rule for both; the ring element of a key is the sum of its cofactors,
    whose symbol monomials are distinct (T's terms are collected), and ``to_sympy`` returns
    ``Add(*[Mul(number in the domain, *powers)])``.  Built here directly: each number through
    the domain's ``from_sympy``/``to_sympy`` (so a Rational becomes the Float RR gives, and 1 a
    ``1.0`` factor), without ``construct_domain``'s expansion and dictionaries of every cofactor."""
    split = {}
    for key, cofs in monos.items():
        rows = []
        for c in cofs:
            num, pws = sp.S.One, []
            for f in sp.Mul.make_args(c):
                if f.is_Number:
                    if num is not sp.S.One:
                        return None
                    num = f
                elif f.is_Symbol or (f.is_Pow and f.base.is_Symbol and f.exp.is_Integer and f.exp > 0):
                    pws.append(f)
                else:
                    return None
            if not (num.is_Float or num.is_Rational):
                return None
            rows.append((num, pws))
        split[key] = rows
    return _cofactor_items(split)


def _cofactor_items(split: dict) -> list:
    """The items of :func:`_monomial_cofactors` from its split cofactors: key -> [(number,
    [symbol powers])], each number a Float or a Rational."""
    from sympy.polys.domains import QQ, ZZ, RealField

    rationals = False
    precs = []
    for rows in split.values():
        for num, _ in rows:
            if num.is_Float:
                precs.append(num._prec)
            else:
                rationals = rationals or not num.is_Integer
    K = RealField(prec=max(precs)) if precs else (QQ if rationals else ZZ)
    conv: dict = {}
    items = []
    for key, rows in split.items():
        terms = []
        for num, pws in rows:
            c = conv.get(num)
            if c is None:
                c = conv[num] = K.to_sympy(K.from_sympy(num))
            terms.append(_monomial(c, pws))
        items.append((list(key), sp.Add(*terms)))
    return items


def _monomial(c, pws: list):
    """``sp.Mul(c, *pws)`` for a number ``c`` and symbols or powers of symbols ``pws``, built
    directly when ``Mul.flatten``'s work is plain: ``c`` a finite nonzero number, the factors
    commutative symbols or integer powers (> 1) of them with distinct bases.  Flatten then
    keeps every factor (no two merge, none is a number) and returns ``c`` (if not 1) followed
    by the factors in ``_mulsort`` order; anything else goes to sympy.  ``FLEXMEX_CHECK_FAST=1``
    compares each with sympy's (tests/test_gen_exact.py ``test_monomial_is_sympys``)."""
    if c.is_Rational:
        plain = c.p != 0
    else:
        plain = c.is_Float and c._mpf_[1] != 0           # mantissa 0: 0.0, inf or nan
    if plain:
        bases = set()
        for f in pws:
            b = f
            if f.is_Pow:
                b, e = f.args
                if not (e.is_Integer and e > 1):
                    plain = False
                    break
            if not (b.is_Symbol and b.is_commutative) or b in bases:
                plain = False
                break
            bases.add(b)
    if not plain or not pws:
        return sp.Mul(c, *pws)
    rest = list(pws)
    _mulsort(rest)
    if c is not sp.S.One:
        rest.insert(0, c)
    r = rest[0] if len(rest) == 1 else sp.Mul._from_args(rest, True)
    if _CHECK_FAST:
        ref = sp.Mul(c, *pws)
        assert _stored(r) == _stored(ref), (c, pws, r, ref)
    return r


_NONFINITE = (sp.S.Infinity, sp.S.NegativeInfinity, sp.S.ComplexInfinity, sp.S.NaN)
_BASIC_FREE = sp.Basic.free_symbols


def free_symbols(e, memo: dict) -> set:
    """``e.free_symbols`` over the expression's DAG: ``memo`` (subexpression -> its set, shared
    between calls) walks each distinct subexpression once, where sympy's property walks the
    whole tree on every call.  Classes that define their own ``free_symbols`` (Derivative,
    Lambda, ...) are asked for it.  The sets in ``memo`` are shared: do not modify them."""
    r = memo.get(e)
    if r is None:
        if e.is_Symbol:
            r = {e}
        elif not e.args:
            r = e.free_symbols
        elif type(e).free_symbols is _BASIC_FREE:
            r = set().union(*[free_symbols(a, memo) for a in e.args])
        else:
            r = e.free_symbols
        memo[e] = r
    return r


def at_zero(expr, syms, memo: dict | None = None, safe: dict | None = None) -> sp.Expr:
    """``expr.xreplace({s: 0 for s in syms})``, the same expression, computed over the DAG:
    each distinct subexpression once (sympy's xreplace walks the tree, shared subtrees again),
    and a product that gains a factor 0 is 0 without being rebuilt -- what ``Mul`` returns
    after asking every other factor ``is_finite`` (an assumption query on each whole sum), as
    long as no atom below it is infinite or NaN (then the factor cannot be infinite: the
    symbols are real, and an infinity that the substitution could create, 1/0, is an atom
    ``zoo`` of the rebuilt factor).  Otherwise through ``func(*args)`` as xreplace does.
    ``memo``/``safe``: share them between calls with the same ``syms``."""
    zero = sp.S.Zero
    if memo is None:
        memo = {}
    if safe is None:
        safe = {}                        # subexpression -> no non-finite atom below it
    for s in syms:
        memo[s] = zero

    def finite(e) -> bool:
        r = safe.get(e)
        if r is None:
            if e.args:
                r = all(finite(a) for a in e.args)
            else:
                r = e not in _NONFINITE and e.is_finite is not False
            safe[e] = r
        return r

    def walk(e):
        r = memo.get(e)
        if r is not None:
            return r
        if not e.args:
            r = e
        else:
            args = [walk(a) for a in e.args]
            if all(a is b for a, b in zip(args, e.args)):
                r = e
            elif e.is_Mul and any(a is zero for a in args) and all(finite(a) for a in args):
                r = zero
            else:
                r = _mul_n(args) if e.is_Mul else e.func(*args)
        memo[e] = r
        return r

    return walk(sp.sympify(expr))


def _xreplace_dag(A: sp.Matrix, rule: dict) -> sp.Matrix:
    """``A.xreplace(rule)``, the same entries (sympy's ``_xreplace``: a node in ``rule`` is
    replaced, a node with a changed argument rebuilt by ``func(*args)``), each distinct
    subexpression of all the entries once."""
    memo: dict = dict(rule)

    def walk(e):
        r = memo.get(e)
        if r is not None:
            return r
        if not e.args:
            r = e
        else:
            args = [walk(a) for a in e.args]
            r = e if all(a is b for a, b in zip(args, e.args)) else (_mul_n(args) if e.is_Mul else e.func(*args))
        memo[e] = r
        return r

    return A.applyfunc(walk)


class _Diff:
    """``e.diff(c)`` for the derivation's expressions, the same expressions sympy's ``diff``
    returns, over the DAG: each (subexpression, variable) once, with the free symbols of every
    subexpression memoized.  Sympy's ``Derivative`` walks the whole subtree for its free
    symbols (twice) and for leftover ``Derivative`` nodes at every level of the recursion.

    The rules are sympy's own, applied with sympy's constructors in sympy's order: 0 if ``c``
    is not a free symbol, 1 for ``c`` itself; a sum ``Add(*[d(a)])`` (``Add._eval_derivative``);
    a product by the general Leibniz rule with ``multinomial_coefficients_iterator(m, 1)``
    (``Mul._eval_derivative_n_times``); a power ``e * (d(k) log(b) + d(b) k / b)``
    (``Pow._eval_derivative``).  A product that gets a factor 0 is 0 without ``Mul``'s
    ``is_finite`` query of every other factor when no atom below them is infinite or NaN (the
    symbols are real, so the query cannot answer False).  Anything else (functions, ...)
    goes through ``e.diff(c)`` itself."""

    def __init__(self):
        self.fs: dict = {}
        self.safe: dict = {}
        self.memo: dict = {}

    def free(self, e) -> set:
        return free_symbols(e, self.fs)

    def finite(self, e) -> bool:
        r = self.safe.get(e)
        if r is None:
            if e.args:
                r = all(self.finite(a) for a in e.args)
            else:
                r = e not in _NONFINITE and e.is_finite is not False
            self.safe[e] = r
        return r

    def __call__(self, e, c):
        if c not in self.free(e):
            return sp.S.Zero
        key = (e, c)
        r = self.memo.get(key)
        if r is None:
            r = self.memo[key] = self._d(e, c)
        return r

    def _d(self, e, c):
        if e == c:
            return sp.S.One
        if not isinstance(c, sp.Symbol):
            return e.diff(c)
        if e.is_Add:
            return sp.Add(*[self(a, c) for a in e.args])
        if e.is_Mul:
            from sympy.ntheory.multinomial import multinomial_coefficients_iterator

            args = e.args
            terms = []
            for kvals, k in multinomial_coefficients_iterator(len(args), 1):
                if k != 1:
                    return e.diff(c)                # pragma: no cover (n = 1: every coefficient is 1)
                fs = [self(a, c) if kv else a for kv, a in zip(kvals, args)]
                if any(f is sp.S.Zero for f in fs) and all(self.finite(f) for f in fs):
                    continue                        # Mul(..., 0, ...) is 0
                terms.append(_mul_n(fs))
            return sp.Add(*terms)
        if e.is_Pow:
            from sympy.functions.elementary.exponential import log

            b, k = e.args
            return e * (self(k, c) * log(b) + self(b, c) * k / b)
        return e.diff(c)

    def matrix(self, A: sp.Matrix, c) -> sp.Matrix:
        return A.applyfunc(lambda e: self(e, c))


def _mdiff(A: sp.Matrix, c: sp.Symbol, D: _Diff | None = None) -> sp.Matrix:
    """``A.diff(c)``, the same entries (sympy's ``Matrix.diff`` ends in ``applyfunc(lambda e:
    e.diff(c))`` after its array-derivative dispatch), without that dispatch, by :class:`_Diff`
    (``D``: shared memos); an entry that does not contain ``c`` is 0."""
    return (D or _Diff()).matrix(A, c)


def _jacobian(f: sp.Matrix, xs: list, D: _Diff | None = None) -> sp.Matrix:
    """``f.jacobian(xs)`` of a column ``f``, the same entries (sympy's is ``f[j].diff(xs[i])``
    entry by entry), by :class:`_Diff`; an entry whose expression does not contain the variable is 0."""
    D = D or _Diff()
    rows = [[D(e, x) for x in xs] for e in f]
    return sp.Matrix(rows) if rows else sp.zeros(0, len(xs))


def _sum0(terms: list) -> sp.Expr:
    """``0 + t_1 + t_2 + ...`` (Python's left fold from sympy's 0) as one ``sp.Add``: the same
    expression -- Add flattens nested sums and collects like terms in argument order, so the
    coefficients are summed in the same order -- without rebuilding every partial sum."""
    return sp.Add(sp.Integer(0), *terms)


def _tip_value(i: int) -> sp.Integer:
    """psi_i(l) of the assumed mode i (seed eq. 326): 2 (-1)^(i+1) exactly (flexmex.derive.modes.phi_tip,
    computed there from the shape to double precision)."""
    from .modes import phi_tip

    v = phi_tip(i)
    k = int(round(v))
    if abs(v - k) > 1e-9:                   # pragma: no cover -- the shapes of eq. 326 end at +-2
        raise ValueError(f"tip value of mode {i} is {v!r}, not an integer")
    return sp.Integer(k)


def _fconst(x: float):
    return energy._const(float(x))


def derive(sc) -> Model:
    """Build the first-principles model of a spacecraft (:class:`flexmex.derive.spec.Spacecraft`)."""
    params: list[Var] = []

    def param(name, unit, meaning, default) -> sp.Symbol:
        s = _sym(name)
        params.append(Var(name, s, unit, meaning, float(default)))
        return s

    def param_vec(prefix, unit, meaning, values) -> sp.Matrix:
        return sp.Matrix([param(f"{prefix}_{a}", unit, f"{meaning}, {a} component", val)
                          for a, val in zip(AXES, values)])

    # ---- hub ---------------------------------------------------------------------------
    hub = sc.hub
    m_hub = param("m", "kg", "hub mass (devices' masses included, seed eq. 2)", hub.mass)
    c_hub = param_vec("c", "kg m", "hub first mass moment about the body origin", hub.first_moment)
    Iv = {}
    for (i, j) in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)):
        nm = f"I_{AXES[i]}{AXES[j]}"
        Iv[(i, j)] = param(nm, "kg m^2", f"hub inertia about the body origin, {AXES[i]}{AXES[j]}",
                           hub.inertia[i][j])
    I_hub = sp.Matrix(3, 3, lambda i, j: Iv[(min(i, j), max(i, j))])

    omega = sp.Matrix([_sym(f"omega_{a}") for a in AXES])
    v = sp.Matrix([_sym(f"v_{a}") for a in AXES])
    h = sp.Matrix([_sym(f"h_{a}") for a in AXES])
    pm = sp.Matrix([_sym(f"p_{a}") for a in AXES])
    q = sp.Matrix([_sym(f"q_{k}") for k in range(4)])

    # ---- devices ------------------------------------------------------------------------
    devices: list[DeviceSymbols] = []
    for j, d in enumerate(sc.devices, start=1):
        a_s0 = param_vec(f"a_s0_{j}", "1", f"spin axis of device {j} at zero gimbal angle", d.spin_axis)
        a_g = param_vec(f"a_g_{j}", "1", f"gimbal axis of device {j}", d.gimbal_axis)
        I_sw = param(f"I_sw_{j}", "kg m^2", f"rotor spin-axis inertia, device {j}", d.I_sw)
        I_tw = param(f"I_tw_{j}", "kg m^2", f"rotor transverse inertia, device {j}", d.I_tw)
        I_sg = param(f"I_sg_{j}", "kg m^2", f"gimbal-frame spin-axis inertia, device {j}", d.I_sg)
        I_gg = param(f"I_gg_{j}", "kg m^2", f"gimbal-frame gimbal-axis inertia, device {j}", d.I_gg)
        I_tg = param(f"I_tg_{j}", "kg m^2", f"gimbal-frame transverse inertia, device {j}", d.I_tg)
        if d.kind == "mw":
            delta = param(f"delta_lock_{j}", "rad", f"locked gimbal angle of momentum wheel {j}", d.delta0)
            delta_dot = sp.Integer(0)
        else:
            delta = _sym(f"delta_{j}")
            delta_dot = _sym(f"delta_dot_{j}")
        if d.kind == "cmg":
            omega_swr = param(f"omega_swr_{j}", "rad/s", f"constant rotor rate relative to the gimbal, CMG {j}",
                              d.omega_swr)
        else:
            omega_swr = _sym(f"omega_swr_{j}")
        ds = DeviceSymbols(d.name, d.kind, j, a_s0, a_g, I_sw, I_tw, I_sg, I_gg, I_tg, delta, delta_dot, omega_swr)
        ds.a_s, ds.a_t, _ = device_axes(a_s0, a_g, delta)
        devices.append(ds)

    # ---- appendages ---------------------------------------------------------------------
    apps: list[AppendageSymbols] = []
    for a_idx, a in enumerate(sc.appendages, start=1):
        b = param_vec(f"b_{a_idx}", "m", f"attach point of appendage {a_idx}", a.attach)
        r0 = param_vec(f"r0_{a_idx}", "m", f"undeformed direction of appendage {a_idx} (|r0| = l)", a.direction)
        n = param_vec(f"n_{a_idx}", "1", f"flexure-plane normal of appendage {a_idx}", a.normal)
        segs = getattr(a, "segments", ())
        modes_n = getattr(a, "modes_n", 0)
        if not segs:
            rho = param(f"rho_{a_idx}", "kg/m", f"mass per length of appendage {a_idx}", a.rho)
        ln = param(f"l_{a_idx}", "m", f"length of appendage {a_idx}", a.length)
        if not segs:
            EI = param(f"EI_{a_idx}", "N m^2", f"bending stiffness of appendage {a_idx}", a.EI)
        nm = a.modes + modes_n
        nu = sp.Matrix([_sym(f"nu_{a_idx}_{k}") for k in range(1, nm + 1)])
        mu = sp.Matrix([_sym(f"mu_{a_idx}_{k}") for k in range(1, nm + 1)])
        h_nu = sp.Matrix([_sym(f"h_nu_{a_idx}_{k}") for k in range(1, nm + 1)])
        if segs:
            # stepped sections (issue 10): rho, EI (and EI_n) per section; the section
            # boundaries xi_s (fractions of l) are structure, see flexmex.derive.spec
            sections, start, acc = [], 0.0, 0.0
            n_sh = max(a.modes, modes_n)
            for s_idx, sg in enumerate(segs, start=1):
                acc += sg.length
                end = 1.0 if s_idx == len(segs) else acc / a.length
                rho_s = param(f"rho_{a_idx}_{s_idx}", "kg/m",
                              f"mass per length of appendage {a_idx}, section {s_idx} (xi {start:.6g}..{end:.6g})",
                              sg.rho)
                EI_s = param(f"EI_{a_idx}_{s_idx}", "N m^2", f"bending stiffness (along u) of appendage {a_idx}, "
                                                             f"section {s_idx}", sg.EI)
                EIn_s = (param(f"EI_n_{a_idx}_{s_idx}", "N m^2", f"bending stiffness along n of appendage {a_idx}, "
                                                                  f"section {s_idx}", sg.EI_n)
                         if sg.EI_n is not None else None)
                si = segment_integrals(n_sh, start, end)
                sections.append(energy.Section(rho_s, EI_s, EIn_s, (_fconst(si.z0), _fconst(si.z1), _fconst(si.z2)),
                                               si.m1, si.m2, si.M3, si.K))
                start = end
            rho = EI = None
        else:
            sections = None
        if modes_n and not segs:
            EI_n = param(f"EI_n_{a_idx}", "N m^2", f"bending stiffness along n of appendage {a_idx}", a.EI_n)
            sections = [energy.uniform_section(rho, EI, EI_n, max(a.modes, modes_n))]
        m_tip = J_tip = None
        if getattr(a, "tip_mass", None) is not None:
            m_tip = param(f"m_tip_{a_idx}", "kg", f"mass of the tip body of appendage {a_idx} (centre at the tip)",
                          a.tip_mass)
            Jv = {}
            for (i, j) in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)):
                Jv[(i, j)] = param(f"J_tip_{a_idx}_{AXES[i]}{AXES[j]}", "kg m^2",
                                   f"inertia of the tip body of appendage {a_idx} about the tip point, "
                                   f"body axes, {AXES[i]}{AXES[j]}", a.tip_inertia[i][j])
            J_tip = sp.Matrix(3, 3, lambda i, j: Jv[(min(i, j), max(i, j))])
        apps.append(AppendageSymbols(a.name, a_idx, b, r0, n, rho, ln, EI, nu, mu, h_nu,
                                     a.modes, modes_n, sections, m_tip, J_tip))

    gim = [d for d in devices if d.gimballed]
    spin = [d for d in devices if d.free_spin]

    # ---- energies (first principles) and the momentum map ---------------------------------
    bodies = [energy.hub_body(m_hub, c_hub, I_hub, omega, v)]
    for d in devices:
        bodies += energy.device_bodies(d.index, omega, d.a_s, d.a_t, d.a_g, d.delta_dot, d.omega_swr,
                                       d.I_sw, d.I_tw, d.I_sg, d.I_gg, d.I_tg)
    V_apps = []
    for a in apps:
        if a.sections is None:          # the seed's uniform one-plane beam (eq. 118)
            bodies.append(energy.beam_body(a.index, omega, v, a.b, a.r0, a.n, a.rho, a.l, a.nu, a.mu))
            V_a = energy.beam_potential(a.EI, a.l, a.nu)
        else:                           # stepped and/or two-plane (issue 10)
            bodies.append(energy.stepped_beam_body(a.index, omega, v, a.b, a.r0, a.n, a.l, a.sections,
                                                   a.nu_u, a.mu[:a.modes_u, :], a.nu_n, a.mu[a.modes_u:, :]))
            V_a = energy.stepped_beam_potential(a.l, a.sections, a.nu_u, a.nu_n)
        if a.m_tip is not None:         # tip body: the tip's velocity, the tip section's rotation rate
            mu_u, mu_n = a.mu[:a.modes_u, :], a.mu[a.modes_u:, :]
            tv = [_tip_value(k) for k in range(1, a.modes_u + 1)]
            tvn = [_tip_value(k) for k in range(1, a.modes_n + 1)]
            sl = [_fconst(phi_slope_tip(k)) for k in range(1, a.modes_u + 1)]
            sln = [_fconst(phi_slope_tip(k)) for k in range(1, a.modes_n + 1)]
            dot = lambda c, x: sum((ci * xi for ci, xi in zip(c, x)), sp.Integer(0))  # noqa: E731
            bodies.append(energy.tip_body(a.index, omega, v, a.b, a.r0, a.n, a.l, a.m_tip, a.J_tip,
                                          dot(tv, a.nu_u), dot(tvn, a.nu_n), dot(tv, mu_u), dot(tvn, mu_n),
                                          dot(sl, mu_u) / a.l, dot(sln, mu_n) / a.l))
        V_apps.append(V_a)
    V = sum(V_apps, sp.Integer(0))

    vel_syms = list(omega) + list(v) + [d.delta_dot for d in gim] + [d.omega_swr for d in spin]
    for a in apps:
        vel_syms += list(a.mu)
    nv = len(vel_syms)
    config = [d.delta for d in gim] + [s for a in apps for s in a.nu]

    # the sums over the bodies are collected as term lists and built once (sp.Add of all the
    # terms: the same sum as adding body by body, whose every step re-flattens the partial sum)
    D = _Diff()                  # derivatives (and free symbols) memoized over the bodies
    z_memo: dict = {}            # at_zero(., vel_syms) over the bodies
    z_safe: dict = {}
    Phi_t: dict = {}
    p0_t: dict = {}
    T_t: list = []
    dT_t: dict = {c: [] for c in config}
    for body in bodies:
        ell_of = sp.Matrix(body.local_of)
        aux = body.aux or {}
        if body.rows is None:
            H = _quadratic_form_matrix(body.T, body.local)
        else:                           # H from T's terms, T not built (energy.Body)
            H = quadratic_form_rows(len(body.local), body.rows)
            if _CHECK_FAST:
                ref = _quadratic_form_matrix(body.T, body.local)
                assert [_stored(e) for e in H] == [_stored(e) for e in ref], body.name
        H = _xreplace_dag(H, aux)
        Y = _jacobian(ell_of, vel_syms, D)            # ell = Y vbar + ell_0 (linear in vbar)
        ell0 = ell_of.applyfunc(lambda e: at_zero(e, vel_syms, z_memo, z_safe))
        active = [k for k in range(nv) if any(Y[i, k] != 0 for i in range(Y.rows))]
        Ya = Y[:, active]
        YtH = _matmul(Ya.T, H)
        Phi_a = _matmul(YtH, Ya)
        p0_a = _matmul(YtH, ell0)
        for ii, i in enumerate(active):
            p0_t.setdefault(i, []).append(p0_a[ii])
            for kk, k in enumerate(active):
                Phi_t.setdefault((i, k), []).append(Phi_a[ii, kk])
        # T_b = 1/2 ell^T H ell exactly (quadratic form), so dT_b/dell = H ell.
        H_ell = _matmul(H, ell_of)
        T_t.append(_matmul(ell_of.T, H_ell)[0] / 2)
        H_syms, ell_syms = H.free_symbols, ell_of.free_symbols
        for c in config:
            # a coordinate the body's H (ell) does not contain has dH (dl) = 0: no diff needed
            dH = _mdiff(H, c, D) if c in H_syms else None         # explicit dependence (modal amplitudes)
            dl = _mdiff(ell_of, c, D) if c in ell_syms else None  # through the local velocities (gimbal angles)
            if dH is None and dl is None:
                continue
            term = sp.Integer(0)
            if dH is not None and dH != sp.zeros(*dH.shape):
                term += _matmul(_matmul(ell_of.T, dH), ell_of)[0] / 2
            if dl is not None and dl != sp.zeros(*dl.shape):
                term += _matmul(H_ell.T, dl)[0]
            dT_t[c].append(term)
    Phi = sp.zeros(nv, nv)
    p0 = sp.zeros(nv, 1)
    for (i, k), ts in Phi_t.items():
        Phi[i, k] = _sum0(ts)
    for i, ts in p0_t.items():
        p0[i] = _sum0(ts)
    T = _sum0(T_t)
    # T at rest, T.xreplace({vbar: 0}) over the DAG with the memos of the bodies' ell at vbar = 0
    # (T's velocity-dependent parts are products of those ell): equations.md prints it
    T0 = at_zero(T, vel_syms, z_memo, z_safe)
    dT_dconfig = {c: _sum0(ts) for c, ts in dT_t.items()}

    h_ga = sp.Matrix([_sym(f"h_ga_{d.index}") for d in gim])
    h_swa = sp.Matrix([_sym(f"h_swa_{d.index}") for d in spin])
    pbar_list = list(h) + list(pm) + list(h_ga) + list(h_swa)
    for a in apps:
        pbar_list += list(a.h_nu)
    pbar = sp.Matrix(pbar_list)

    # ---- equations of motion --------------------------------------------------------------
    g_e = sp.Matrix([_sym(f"g_e_{a}") for a in AXES])
    f_e = sp.Matrix([_sym(f"f_e_{a}") for a in AXES])
    g_g = sp.Matrix([_sym(f"g_g_{d.index}") for d in gim])
    g_w = sp.Matrix([_sym(f"g_w_{d.index}") for d in spin])
    Q_delta = sp.Matrix([dT_dconfig[d.delta] for d in gim])
    Q_nu = sp.Matrix([dT_dconfig[s] - D(V, s) for a in apps for s in a.nu])

    h_dot = -omega.cross(h) - v.cross(pm) + g_e
    p_dot = -omega.cross(pm) + f_e
    xdot = list(h_dot) + list(p_dot)
    xdot += [Q_delta[i] + g_g[i] for i in range(len(gim))]
    xdot += list(g_w)
    xdot += [d.delta_dot for d in gim]
    xdot += list(Q_nu)
    xdot += [s for a in apps for s in a.mu]
    xdot += list(_matmul(quaternion_rate_matrix(q), omega) / 2)
    xdot = sp.Matrix(xdot)

    power = _matmul(g_e.T, omega)[0] + _matmul(f_e.T, v)[0]
    power += sum((g_g[i] * gim[i].delta_dot for i in range(len(gim))), sp.Integer(0))
    power += sum((g_w[i] * spin[i].omega_swr for i in range(len(spin))), sp.Integer(0))

    E = T + V
    for d in devices:
        if d.kind == "cmg":
            E -= d.omega_swr * d.I_sw * (_matmul(d.a_s.T, omega)[0] + d.omega_swr)   # omega_swr * h_swa

    # ---- cluster momentum and J (seed eqs. 210-220) -----------------------------------------
    nus = [s for a in apps for s in a.nu]
    j_memo: dict = {}
    J = sp.Matrix(Phi[:3, :3]).applyfunc(lambda e: at_zero(e, nus, j_memo))
    h_c = sp.zeros(3, 1)
    for d in devices:
        h_swa_d = d.I_sw * (_matmul(d.a_s.T, omega)[0] + d.omega_swr)
        h_ga_d = d.I_g * (_matmul(d.a_g.T, omega)[0] + d.delta_dot)
        if d.kind == "gmw":      # eqs. 211-212: J = I + A_t I_t A_t^T + A_s I_sg A_s^T
            h_c += d.a_s * h_swa_d + d.a_g * h_ga_d
            J -= _matmul(d.a_s, d.a_s.T) * d.I_sw + _matmul(d.a_g, d.a_g.T) * d.I_g
        elif d.kind == "mw":     # eqs. 215-217: gimbal inertia lumped into J
            h_c += d.a_s * h_swa_d
            J -= _matmul(d.a_s, d.a_s.T) * d.I_sw
        else:                    # eqs. 218-220: relative momenta
            h_c += d.a_s * d.I_sw * d.omega_swr + d.a_g * d.I_g * d.delta_dot

    # ---- variables -------------------------------------------------------------------------
    states: list[Var] = []
    for a_, s in zip(AXES, h):
        states.append(Var(s.name, s, "N m s", f"system angular momentum about the body origin, {a_}"))
    for a_, s in zip(AXES, pm):
        states.append(Var(s.name, s, "N s", f"system linear momentum, {a_}"))
    for d, s in zip(gim, h_ga):
        states.append(Var(s.name, s, "N m s", f"absolute gimbal-axis momentum of device {d.index}"))
    for d, s in zip(spin, h_swa):
        states.append(Var(s.name, s, "N m s", f"absolute spin-axis momentum of rotor {d.index}"))
    for d in gim:
        states.append(Var(d.delta.name, d.delta, "rad", f"gimbal angle of device {d.index}"))
    def mode_label(a, k):
        if not a.modes_n:
            return f"appendage {a.index} mode {k}"
        return (f"appendage {a.index} mode {k} (plane u, shape {k})" if k <= a.modes_u
                else f"appendage {a.index} mode {k} (plane n, shape {k - a.modes_u})")

    for a in apps:
        for k, s in enumerate(a.h_nu, start=1):
            states.append(Var(s.name, s, "kg m^2/s", f"modal momentum, {mode_label(a, k)}"))
    for a in apps:
        for k, s in enumerate(a.nu, start=1):
            states.append(Var(s.name, s, "m", f"modal amplitude, {mode_label(a, k)}"))
    for k, s in enumerate(q):
        states.append(Var(s.name, s, "1", "attitude quaternion, scalar first" if k == 0 else f"attitude quaternion, vector {k}"))

    inputs = [Var(s.name, s, "N m", f"external torque about the body origin, {a_}") for a_, s in zip(AXES, g_e)]
    inputs += [Var(s.name, s, "N", f"external force, {a_}") for a_, s in zip(AXES, f_e)]
    inputs += [Var(s.name, s, "N m", f"gimbal motor torque, device {d.index}") for d, s in zip(gim, g_g)]
    inputs += [Var(s.name, s, "N m", f"rotor spin motor torque, device {d.index}") for d, s in zip(spin, g_w)]

    velocities = [Var(s.name, s, "rad/s", f"body angular velocity, {a_}") for a_, s in zip(AXES, omega)]
    velocities += [Var(s.name, s, "m/s", f"velocity of the body origin, {a_}") for a_, s in zip(AXES, v)]
    velocities += [Var(d.delta_dot.name, d.delta_dot, "rad/s", f"gimbal rate, device {d.index}") for d in gim]
    velocities += [Var(d.omega_swr.name, d.omega_swr, "rad/s", f"rotor rate relative to its gimbal, device {d.index}")
                   for d in spin]
    for a in apps:
        velocities += [Var(s.name, s, "m/s", f"modal rate, {mode_label(a, k)}")
                       for k, s in enumerate(a.mu, start=1)]

    model = Model(sc, states, inputs, params, velocities, devices, apps, omega, v, h, pm, q,
                  T, V, V_apps, Phi, p0, pbar, Q_delta, Q_nu, xdot, power, E, h_c, J)
    outs = [(f"omega_{a_}", omega[i], "rad/s", "body angular velocity") for i, a_ in enumerate(AXES)]
    outs += [(d.delta_dot.name, d.delta_dot, "rad/s", "gimbal rate") for d in gim]
    outs += [(d.omega_swr.name, d.omega_swr, "rad/s", "rotor rate relative to gimbal") for d in spin]
    outs += [(s.name, s, "m/s", "modal rate") for a in apps for s in a.mu]
    outs += [(f"h_c_{a_}", h_c[i], "N m s", "cluster momentum (seed eqs. 212/217/220)") for i, a_ in enumerate(AXES)]
    outs += [(f"J_{AXES[i]}{AXES[k]}", J[i, k], "kg m^2", "inertia-like matrix of h = J omega + h_c")
             for i, k in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
    outs += [(f"V_app_{a.index}", V_apps[a.index - 1], "J", "strain energy of the appendage") for a in apps]
    outs += [(f"w_tip_{a.index}", sum((_tip_value(k) * nu for k, nu in enumerate(a.nu_u, start=1)), sp.Integer(0)),
              "m", "tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)")
             for a in apps]
    outs += [(f"w_tip_n_{a.index}", sum((_tip_value(k) * nu for k, nu in enumerate(a.nu_n, start=1)), sp.Integer(0)),
              "m", "tip deflection of the appendage along n (second plane), sum_j psi_j(l) nu_n_j")
             for a in apps if a.modes_n]
    outs += [("E", E, "J", "balanced energy T + V - sum_cmg omega_swr h_swa (dE/dt = power)")]
    model.outputs = outs
    model.T0 = T0
    return model
