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
outputs only after every check, and never multiply by a structural zero.

Nothing from the spacecraft file reaches the C except validated identifiers (names are
checked by :mod:`flexmex.derive.spec`) and numbers; the free-text description and the source path go
only into comments, escaped by :func:`comment_text`.

Generation is deterministic: every collection is ordered explicitly (sympy's canonical
argument order, creation order, ``sympy.cse(order="canonical")``), floats are printed with
``repr`` (parameter defaults) or 17 significant digits (sympy's C99 printer).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.c import C99CodePrinter

from . import conventions
from .manifest import generator_version

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"
HEADER_TEMPLATE = "model.h.j2"
SOURCE_TEMPLATE = "model.c.j2"
N_RIGID = 6                      # omega (3), v (3): the R block of Phi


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

class _Printer(C99CodePrinter):
    """sympy's C99 printer with the model's symbols mapped to array elements (x[3], p[12], ...)."""

    def __init__(self, names: dict):
        # no math_macros: M_PI, M_SQRT2, ... are POSIX, not C99 (number symbols become floats)
        super().__init__({"precision": 17, "math_macros": {}})
        self._names = names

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


@dataclass
class Code:
    """Straight-line C (one statement per line, without indentation) and its operation count."""
    lines: list[str] = field(default_factory=list)
    ops: int = 0
    uses: set = field(default_factory=set)      # which argument arrays are referenced
    order: list = field(default_factory=list)   # the planned statements (programs only)


def _numbers_as_floats(e):
    """pi, E, ... as 17-digit floats (C99 <math.h> has no M_PI)."""
    consts = sorted(e.atoms(sp.NumberSymbol), key=sp.default_sort_key)
    return e.xreplace({c: sp.Float(c.evalf(30), 17) for c in consts}) if consts else e


def _cse_code(exprs, targets, printer: _Printer, tmp: str, arg_of: dict) -> Code:
    """CSE ``exprs`` and assign them to the C lvalues ``targets`` (temporaries ``const double``)."""
    exprs = [_numbers_as_floats(sp.sympify(e)) for e in exprs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(tmp), optimizations=None, order="canonical")
    code = Code()
    for sym, val in repl:
        code.lines.append(f"const double {sym} = {printer.doprint(val)};")
        code.ops += int(sp.count_ops(val))
    for tgt, val in zip(targets, reduced):
        code.lines.append(f"{tgt} = {printer.doprint(val)};")
        code.ops += int(sp.count_ops(val))
    used = set()
    for e in exprs:
        used |= {arg_of[s] for s in e.free_symbols if s in arg_of}
    code.uses = used
    return code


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


def analyse(model) -> Structure:
    """Zero pattern of Phi, the D blocks (verified against the device / appendage grouping)
    and the symbolic LDL^T factorization (fill-in) in the order D first, then R."""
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

    order = [i for blk in blocks for i in blk] + list(range(N_RIGID))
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
        return sp.Add(*[_neg(a) for a in c.args])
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
        self.coef_index: dict = {}       # coefficient expression -> placeholder index
        self.coefs: list = []            # placeholder index -> coefficient expression
        self.placeholders: list = []     # placeholder index -> symbol
        self.ptemps: set = set()
        self.pdefs: list = []            # (symbol, parameter-only expression, is a pivot)
        self.xdefs: list = []            # (symbol, state expression, is a pivot)

    # ---- classification
    def is_p(self, e) -> bool:
        r = self._isp.get(e)
        if r is None:
            if e.is_Number or e.is_NumberSymbol:
                r = True
            elif e.is_Symbol:
                r = e in self.params or e in self.ptemps
            else:
                r = all(self.is_p(a) for a in e.args)
            self._isp[e] = r
        return r

    @staticmethod
    def coef(terms):
        return terms[0] if len(terms) == 1 else sp.Add(*terms)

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
            c = sp.Mul(*coef)
            if not multi:
                return {sp.Mul(*mono): [c]}
            if len(multi) == 1 and not mono:
                return {m: [c * self.coef(ts)] for m, ts in multi[0].items()}
            mono += [self.to_expr(pm) for pm in multi]
            return {sp.Mul(*mono): [c]}
        if e.is_Pow:
            b, k = e.args
            if not k.is_Number:
                raise ValueError(f"non-constant exponent in {e}")
            pb = self.norm(b)
            if len(pb) == 1 and k.is_Integer:
                (m, ts), = pb.items()
                return {m ** k: [self.coef(ts) ** k]}
            return {sp.Pow(self.to_expr(pb), k): [_ONE]}
        if isinstance(e, sp.Function) and len(e.args) == 1:
            return {e.func(self.to_expr(self.norm(e.args[0]))): [_ONE]}
        raise ValueError(f"unsupported operation {e.func.__name__} in a state expression")

    # ---- placeholders
    def placeholder(self, c):
        """(key, sign): key a number or the placeholder symbol of +-c."""
        if c.is_Number:
            return (abs(c), -1 if c < 0 else 1)
        sign = 1
        if c.could_extract_minus_sign():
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
            inner = sp.Add(*ms)
            terms.append(inner if key == 1 else sp.Mul(key, inner))
        return sp.Add(*terms)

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
    return {ma * mb: [Hoister.coef(ta) * Hoister.coef(tb)]}


def _sub_into(acc: dict, term: dict) -> None:
    for m, ts in term.items():
        acc.setdefault(m, []).extend(_neg(t) for t in ts)


def _recip(d: dict) -> dict:
    (m, ts), = d.items()
    return {m ** -1: [Hoister.coef(ts) ** -1]}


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


def _schedule(nodes: list[Stmt], outputs_last: bool, nearest: bool = False) -> list[Stmt]:
    """Demand-driven order: for each root (output or pivot, in order) its missing dependencies
    depth first, then the root -- every temporary is computed just before its first use,
    which keeps live ranges (and register spills) short; only what the roots need is kept.
    With ``outputs_last`` the outputs (C lvalues) come after everything else, in order; with
    ``nearest`` the roots are taken in the order of :func:`_nearest_roots`."""
    defined = {nd.lhs: i for i, nd in enumerate(nodes) if not isinstance(nd.lhs, str)}
    deps = []
    for nd in nodes:
        seen, ds = set(), []
        for s in sp.preorder_traversal(nd.expr):
            if s.is_Symbol and s in defined and s not in seen:
                seen.add(s)
                ds.append(defined[s])
        deps.append(ds)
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


def plan(stmts: list[Stmt], tmp: str, outputs_last: bool = True, nearest: bool = False) -> list[Stmt]:
    """Joint CSE of every statement's expression, then :func:`_schedule`."""
    exprs = [_numbers_as_floats(sp.sympify(s.expr)) for s in stmts]
    gen = (sp.Symbol(f"fmx_{tmp}{i}") for i in range(10 ** 9))
    from sympy.core.parameters import distribute

    # sympy's own distribution on: cse's rebuilt -(a + b) becomes -a - b; optimizations="basic"
    # measured worse (more instructions) on the shipped models
    with distribute(True):
        repl, reduced = sp.cse(exprs, symbols=gen, optimizations=None, order="canonical")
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


def _balanced(terms: list[str], op: str) -> str:
    """``terms`` joined by ``op`` as a balanced tree (short dependency chains)."""
    while len(terms) > 1:
        terms = [f"({terms[i]} {op} {terms[i + 1]})" if i + 1 < len(terms) else terms[i]
                 for i in range(0, len(terms), 2)]
    return terms[0]


def print_program(order: list[Stmt], names: dict, tmp: str, fail: str = "return 2;",
                  output_check: str | None = None, defer_outputs: bool = True) -> Code:
    """C statements of a planned program: locals ``const double <tmp><k>`` numbered in order,
    ``if (!(d > 0.0) || !isfinite(d)) return 2;`` after each pivot.

    With ``defer_outputs`` the outputs are computed into locals ``o<k>`` where the schedule
    puts them and stored at the end, after every check (nothing is written on failure).
    With ``output_check`` (a C condition, e.g. ``chk``) they are also checked, when the
    condition holds, to be finite before any is stored: ``if (chk && !(o0*0.0 + o1*0.0 + ...
    == 0.0)) return 3;`` (x*0.0 is 0 for finite x, NaN for NaN and +-Inf; exact, branch-free)."""
    names = dict(names)
    k = 0
    for nd in order:
        if not isinstance(nd.lhs, str):
            names[nd.lhs] = f"{tmp}{k}"
            k += 1
    printer = _Printer(names)
    code = Code()
    stores = []
    for nd in order:
        rhs = printer.doprint(nd.expr)
        code.ops += int(sp.count_ops(nd.expr))
        if isinstance(nd.lhs, str):
            if not defer_outputs:
                code.lines.append(f"{nd.lhs} = {rhs};")
            else:
                o = f"o{len(stores)}"
                code.lines.append(f"const double {o} = {rhs};")
                stores.append((nd.lhs, o))
        else:
            name = names[nd.lhs]
            code.lines.append(f"const double {name} = {rhs};")
            if nd.pivot:
                code.lines.append(f"if (!({name} > 0.0) || !isfinite({name})) {fail}")
        for s in nd.expr.free_symbols:
            nm = names.get(s, "")
            if "[" in nm:
                code.uses.add(nm.split("[")[0])
    if stores:
        if output_check is not None:
            zero = _balanced([f"{o}*0.0" for _, o in stores], "+")
            code.lines.append(f"if ({output_check} && !({zero} == 0.0)) return 3;")
        code.lines += [f"{lhs} = {o};" for lhs, o in stores]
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


def _state_programs(model, st: Structure, H: Hoister):
    """Stage-1 polynomials, the symbolic solve and xdot in ``H``'s normal form: (the solve's
    statements, xdot's expressions, the solve's values)."""
    vs = [v.symbol for v in model.velocities]
    A = {}
    for (a, b) in sorted(st.slot, key=st.slot.get):
        if (a, b) in st.phi_nonzero:
            A[(a, b)] = H.norm(_numbers_as_floats(sp.sympify(model.Phi[st.order[a], st.order[b]])))
    bpoly = [H.norm(_numbers_as_floats(sp.sympify(model.pbar[i] - model.p0[i]))) for i in range(st.nv)]
    sv = solve_values(st, A, bpoly, H, vs)
    xstmts = [Stmt(s, e, piv) for s, e, piv in H.xdefs]
    xdot = [H.to_expr(H.norm(_numbers_as_floats(sp.sympify(e)))) for e in model.xdot]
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
        assert sign == 1 and key in H.placeholders
        keys.append(key)
    index = {s: k for k, s in enumerate(H.placeholders)}
    reads = []
    for prog in (rhs, vel):
        r = set()
        for nd in prog:
            r |= {index[s] for s in nd.expr.free_symbols if s in index}
        reads.append(r)
    both = reads[0] & reads[1]
    neither = {index[s] for s in keys} - reads[0] - reads[1]    # (a 1/d read by none: scanned by both)
    groups = [sorted(both), sorted(reads[0] - both), sorted(neither), sorted(reads[1] - both)]
    pd = groups[0] + groups[1] + groups[2] + groups[3]
    pos = {c: k for k, c in enumerate(pd)}
    prep = [Stmt(s, e, piv) for s, e, piv in H.pdefs] + [Stmt(f"pd[{k}]", H.coefs[c]) for k, c in enumerate(pd)]
    prepare = plan(prep, "a", outputs_last=False, nearest=True)
    return Prepared(prepare, rhs, vel, pd, [pos[index[s]] for s in keys], [len(g) for g in groups], H, sv)


def build(model, source_path, sha256) -> dict:
    """Everything the templates need (also used by tests and benchmarks)."""
    from sympy.core.parameters import distribute

    with distribute(False):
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

    def check_args(exprs, allowed, what):
        for e in exprs:
            bad = sorted(str(s) for s in sp.sympify(e).free_symbols if arg_of.get(s) not in allowed)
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
    phi_code = _cse_code(exprs, targets, printer, "a", arg_of)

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
            stage3[fname] = _cse_code(ex, tg, printer, "t", arg_of)

    # the prepared split: pd = prepare(p); rhs and velocities from (x, u, pd)
    sp_ = prepared_split(model, st)
    H = sp_.hoister
    pd_of = {H.placeholders[c]: k for k, c in enumerate(sp_.pd)}
    xnames = {s: f"x[{i}]" for i, s in enumerate(xs)}
    xnames.update({s: f"u[{i}]" for i, s in enumerate(us)})
    xnames.update({H.placeholders[c]: f"pd[{k}]" for k, c in enumerate(sp_.pd)})
    pnames = {s: f"p[{i}]" for i, s in enumerate(ps)}
    prepare = print_program(sp_.prepare, pnames, "a", defer_outputs=False)
    direct = print_program(direct_rhs(model, st), {**xnames, **pnames}, "t")
    assert direct.uses <= {"x", "u", "p"}, direct.uses
    rhs_core = print_program(sp_.rhs, xnames, "t", output_check="chk")
    vel_core = print_program(sp_.velocities, xnames, "t", output_check="chk")
    for code, allowed in ((prepare, {"p"}), (rhs_core, {"x", "u", "pd"}), (vel_core, {"x", "pd"})):
        for nd in (sp_.prepare if code is prepare else sp_.rhs if code is rhs_core else sp_.velocities):
            for s in nd.expr.free_symbols:
                if s in H.placeholders and s not in pd_of:
                    raise RuntimeError(f"placeholder {s} read but not in pd")   # pragma: no cover
        assert code.uses <= allowed, (code.uses, allowed)
    npd = len(sp_.pd)
    pd_scan = not (propagates_nonfinite(sp_.rhs) and propagates_nonfinite(sp_.velocities))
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
    return {
        "name": name,
        "NAME": name.upper(),
        "generator": comment_text(f"flexmex {generator_version()}"),
        "source": comment_text(source_path),
        "sha256": comment_text(sha256),
        "description": comment_text(getattr(sc, "description", "")),
        "nx": nx, "nu": nu_, "np": np_, "nv": nv, "ny": len(out_exprs),
        "nslot": nslot, "npd": npd, "pd_scan": pd_scan, "pd_groups": sp_.groups,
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
        "n_pivots": nv, "n_p_pivots": n_ppiv, "n_x_pivots": nv - n_ppiv,
        "structure": st,
        "block_labels": [comment_text(s, quote=False) for s in st.block_labels],
        "coupling": [(n, [vels[j].name for j in cols]) for n, cols in st.coupling],
        "n_fill": st.n_fill,
        "split": sp_,
        "conventions": conventions.header_lines(),
    }


def c_lines(code: Code, args) -> list[str]:
    """The statements of ``code``, preceded by ``(void)a;`` for each argument it does not use."""
    return [f"(void){a};" for a in args if a not in code.uses] + code.lines


def _env() -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True, autoescape=False)
    env.globals["c_lines"] = c_lines
    return env


def render(ctx: dict) -> dict[str, bytes]:
    env = _env()
    name = ctx["name"]
    out = {}
    for fname, tmpl in ((f"{name}.h", HEADER_TEMPLATE), (f"{name}.c", SOURCE_TEMPLATE)):
        text = env.get_template(tmpl).render(template=tmpl, **ctx)
        data = text.encode("ascii")          # raises if anything non-ASCII slipped through
        out[fname] = data
    return out


def emit(model, source_path, sha256) -> dict[str, bytes]:
    """The generated C of ``model``: ``{"<name>.h": bytes, "<name>.c": bytes}`` (pure ASCII)."""
    return render(build(model, source_path, sha256))
