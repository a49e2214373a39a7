"""Symbolic model (sympy) -> CasADi SX functions, serialized into ``<name>.casadi``.

The converter is a small explicit walk of the sympy tree (:class:`SXConverter`): Add, Mul,
Pow (integer powers as ``sq``/casadi ``constpow``, 1/2 powers as ``sqrt``), sin, cos and
the other elementary functions listed in ``_UNARY``, Integer/Rational/Float constants (each
rounded once to the nearest double) and Symbols (looked up in a symbol map).  Identical
sympy sub-trees are converted once, so the SX graph shares them.

Phi is never inverted symbolically.  The velocities vbar solve Phi vbar = pbar - p0
numerically, with the block structure read from the sympy zero pattern
(:func:`structured_solve`):

* vbar = (w, z) with w = (omega, v) (the rigid 6-block R) and z the device and modal
  velocities (block D, split into the connected components of its nonzero pattern:
  a device's rate, an appendage's modes, ...), C = Phi[w, z];
* every component of D is factored by a dense Cholesky written as SX operations
  (1x1 components are plain divisions), giving Y = D^-1 C^T and z0 = D^-1 b_z;
* the 6x6 Schur complement S = R - C Y is Cholesky-factored and w = S^-1 (b_w - C z0);
  then z = z0 - Y w.

These are run-time algorithms on the numbers of each call, not symbolic inverses.

Functions (named inputs ``x``, ``u``, ``p``; outputs named as below):

========================  ======================================================
``rhs(x,u,p)``            ``xdot``   first-order equations of motion
``rhs_jac_x(x,u,p)``      ``A``      d xdot / d x   (CasADi AD through the solve)
``rhs_jac_u(x,u,p)``      ``B``      d xdot / d u
``phi(x,p)``              ``Phi``    nv x nv (dense)
``p0(x,p)``               ``p0``     momenta at zero velocities (pbar = Phi vbar + p0)
``velocities(x,p)``       ``vbar``
``energy(x,p)``           ``T``, ``V``
``power(x,u,p)``          ``P``      input power (dE/dt, E the balanced energy output)
``outputs(x,p)``          ``y``
``default_params()``      ``p``
========================  ======================================================

File format: the functions of ``SERIALIZED`` (all of the above, the two Jacobians included),
in that order, packed as ONE list of Functions by ``casadi.StringSerializer`` and written
as its (ASCII) encoding; that is exactly what ``casadi.FileSerializer`` writes, so
``casadi.FileDeserializer(path).unpack()`` returns the list.  The Jacobians ``rhs_jac_x``
(A) and ``rhs_jac_u`` (B) are stored, built by CasADi AD through the structured solve
(:func:`_jacobians`): they are ~70 % of the file (hubble, 2 modes: 4.8 MB of 6.7 MB) but a
reader (``flexmex linearize``, a controller designer's script) gets the exact A, B without
re-running AD.  An older file without them still loads: :func:`load` then rebuilds them from
``rhs`` (identical graphs).  The output Jacobian dy/dx is NOT stored (hubble: 5.9 MB more,
while AD builds it from ``outputs`` in ~0.1 s): runtime/linear builds it on load.  The
encoding is deterministic: the same model gives the same bytes in every process and under
any PYTHONHASHSEED (tests/test_generated.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import sympy as sp

FUNCTION_NAMES = ("rhs", "rhs_jac_x", "rhs_jac_u", "phi", "p0", "velocities", "energy", "power",
                  "outputs", "default_params")

SERIALIZED = FUNCTION_NAMES      # everything, the Jacobians included (module docstring)

N_RIGID = 6      # omega (3) and v (3) lead the velocity vector


class ConversionError(ValueError):
    pass


_UNARY = {
    sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.exp: ca.exp, sp.log: ca.log,
    sp.asin: ca.asin, sp.acos: ca.acos, sp.atan: ca.atan, sp.sinh: ca.sinh, sp.cosh: ca.cosh,
    sp.tanh: ca.tanh, sp.Abs: ca.fabs,
}

# The scalar SX operations, called as ``SX.binary(op, x, y)`` / ``SX.unary(op, x)``: the same
# CasADi node constructors (SXElem::binary/unary, with their simplifications) that ``x * y``,
# ``ca.sqrt(x)`` ... reach, without the overload resolution of ``casadi.times`` & co., which
# tries the DM typemaps first and asks each operand for its ``shape`` (~18 us per operation
# against ~2.3 us; hubble's build makes ~9000 of them).  The graph, and so the serialized
# bytes, are the same (tests/test_emit_casadi.py ``test_direct_ops_are_casadis_operators``).
_binary = ca.SX.binary
_unary = ca.SX.unary
_ADD, _SUB, _MUL, _DIV = ca.OP_ADD, ca.OP_SUB, ca.OP_MUL, ca.OP_DIV
_ONE = ca.SX(1.0)
_UNARY_OP = {
    sp.sin: ca.OP_SIN, sp.cos: ca.OP_COS, sp.tan: ca.OP_TAN, sp.exp: ca.OP_EXP, sp.log: ca.OP_LOG,
    sp.asin: ca.OP_ASIN, sp.acos: ca.OP_ACOS, sp.atan: ca.OP_ATAN, sp.sinh: ca.OP_SINH,
    sp.cosh: ca.OP_COSH, sp.tanh: ca.OP_TANH, sp.Abs: ca.OP_FABS,
}


def _add(a, b):
    return _binary(_ADD, a, b)


def _sub(a, b):
    return _binary(_SUB, a, b)


def _mul(a, b):
    return _binary(_MUL, a, b)


def _div(a, b):
    return _binary(_DIV, a, b)


def _sqrt(a):
    return _unary(ca.OP_SQRT, a)


def _pow(base: ca.SX, e: sp.Expr) -> ca.SX:
    if e.is_Integer:
        n = int(e)
        if n == 0:
            return ca.SX(1.0)
        if n == 1:
            return base
        if n == -1:
            return _div(_ONE, base)
        mag = abs(n)
        pw = _mul(base, base) if mag == 2 else _binary(ca.OP_CONSTPOW, base, ca.SX(float(mag)))
        return pw if n > 0 else _div(_ONE, pw)
    if e.is_Rational and e.q == 2:
        if e.p == 1:
            return _sqrt(base)
        if e.p == -1:
            return _div(_ONE, _sqrt(base))
    if e.is_Number:
        return _binary(ca.OP_CONSTPOW, base, ca.SX(float(e)))
    raise ConversionError(f"non-constant exponent {e}")


class SXConverter:
    """Convert sympy expressions to SX with a symbol map; shares identical sub-trees."""

    def __init__(self, symbols: dict):
        self.memo: dict = dict(symbols)

    def __call__(self, expr) -> ca.SX:
        expr = sp.sympify(expr)
        memo = self.memo
        if expr in memo:
            return memo[expr]
        # iterative post-order walk (expressions can be deep)
        stack = [(expr, False)]
        while stack:
            node, ready = stack.pop()
            if node in memo:
                continue
            if not ready:
                if node.is_Atom:
                    memo[node] = self._atom(node)
                    continue
                stack.append((node, True))
                for a in reversed(node.args):
                    if a not in memo:
                        stack.append((a, False))
                continue
            memo[node] = self._compound(node)
        return memo[expr]

    def _atom(self, node) -> ca.SX:
        if node.is_Symbol:
            raise ConversionError(f"unknown symbol {node}")
        if node.is_Number or node.is_NumberSymbol:
            val = float(node)
            return ca.SX(val)
        raise ConversionError(f"unsupported atom {node!r} ({type(node).__name__})")

    def _compound(self, node) -> ca.SX:
        memo = self.memo
        if node.is_Add:
            acc = None
            for a in node.args:
                acc = memo[a] if acc is None else _add(acc, memo[a])
            return acc
        if node.is_Mul:
            num, den = None, None
            for a in node.args:
                if a.is_Pow and a.exp.is_Integer and int(a.exp) < 0:
                    f = memo[a.base] if int(a.exp) == -1 else _pow(memo[a.base], -a.exp)
                    den = f if den is None else _mul(den, f)
                else:
                    num = memo[a] if num is None else _mul(num, memo[a])
            if num is None:
                num = ca.SX(1.0)
            return num if den is None else _div(num, den)
        if node.is_Pow:
            return _pow(memo[node.base], node.exp)
        op = _UNARY_OP.get(node.func)
        if op is not None and len(node.args) == 1:
            return _unary(op, memo[node.args[0]])
        raise ConversionError(f"unsupported operation {node.func.__name__}")

    def matrix(self, M) -> list[list]:
        return [[self(M[i, j]) for j in range(M.cols)] for i in range(M.rows)]


# ----------------------------------------------------------------------------- the solve

def _components(pattern: list[list[bool]], idx: list[int]) -> list[list[int]]:
    """Connected components of the nonzero pattern restricted to idx (sorted, in order)."""
    parent = {i: i for i in idx}

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a in idx:
        for b in idx:
            if a < b and (pattern[a][b] or pattern[b][a]):
                ra, rb = find(a), find(b)
                if ra != rb:
                    parent[max(ra, rb)] = min(ra, rb)
    groups: dict[int, list[int]] = {}
    for i in idx:
        groups.setdefault(find(i), []).append(i)
    return sorted(groups.values(), key=lambda g: g[0])


def block_structure(Phi: sp.Matrix, n_rigid: int = N_RIGID) -> dict:
    """The solve's structure from the sympy zero pattern of Phi."""
    nv = Phi.rows
    pattern = [[Phi[i, j] != 0 for j in range(nv)] for i in range(nv)]
    rigid = list(range(min(n_rigid, nv)))
    blocks = _components(pattern, list(range(len(rigid), nv)))
    return {"pattern": pattern, "rigid": rigid, "blocks": blocks}


def _cholesky(A: list[list]) -> list[list]:
    """Dense lower Cholesky factor of a symmetric SX matrix given as nested lists (lower used)."""
    n = len(A)
    L = [[None] * n for _ in range(n)]
    for j in range(n):
        s = A[j][j]
        for k in range(j):
            s = _sub(s, _mul(L[j][k], L[j][k]))
        L[j][j] = _sqrt(s)
        for i in range(j + 1, n):
            s = A[i][j]
            for k in range(j):
                s = _sub(s, _mul(L[i][k], L[j][k]))
            L[i][j] = _div(s, L[j][j])
    return L


def _chol_solve(L: list[list], b: list) -> list:
    n = len(L)
    y = [None] * n
    for i in range(n):
        s = b[i]
        for k in range(i):
            s = _sub(s, _mul(L[i][k], y[k]))
        y[i] = _div(s, L[i][i])
    x = [None] * n
    for i in reversed(range(n)):
        s = y[i]
        for k in range(i + 1, n):
            s = _sub(s, _mul(L[k][i], x[k]))
        x[i] = _div(s, L[i][i])
    return x


def structured_solve(Phi: list[list], pattern: list[list[bool]], rigid: list[int],
                     blocks: list[list[int]], b: list) -> list:
    """Solve Phi vbar = b (Phi symmetric positive definite, SX entries) on the block structure.

    ``pattern[i][j]`` is False where Phi is structurally zero; ``blocks`` partition the
    non-rigid indices into the diagonal blocks of D (no coupling between blocks).
    """
    nv = len(b)
    zero = ca.SX(0.0)

    def ent(i, j):
        return Phi[i][j] if pattern[i][j] else None

    # D^-1 [C^T | b_z], block by block
    Y = {}        # (block index k, rigid r) -> SX    (Y = D^-1 C^T)
    z0 = {}
    for blk in blocks:
        rhs_cols = []
        for r in rigid:
            col = [ent(k, r) for k in blk]
            rhs_cols.append(col if any(c is not None for c in col) else None)
        rb = [b[k] for k in blk]
        if len(blk) == 1:
            d = Phi[blk[0]][blk[0]]
            z0[blk[0]] = _div(rb[0], d)
            for r, col in zip(rigid, rhs_cols):
                if col is not None:
                    Y[(blk[0], r)] = _div(col[0], d)
            continue
        Db = [[ent(i, j) if ent(i, j) is not None else zero for j in blk] for i in blk]
        L = _cholesky(Db)
        for k, val in zip(blk, _chol_solve(L, rb)):
            z0[k] = val
        for r, col in zip(rigid, rhs_cols):
            if col is None:
                continue
            sol = _chol_solve(L, [c if c is not None else zero for c in col])
            for k, val in zip(blk, sol):
                Y[(k, r)] = val

    nonrigid = [k for blk in blocks for k in blk]
    # S = R - C Y (symmetric: lower triangle), a = b_w - C z0
    nr = len(rigid)
    S = [[None] * nr for _ in range(nr)]
    a = []
    for ii, i in enumerate(rigid):
        s = b[i]
        for k in nonrigid:
            if pattern[i][k]:
                s = _sub(s, _mul(Phi[i][k], z0[k]))
        a.append(s)
        for jj in range(ii + 1):
            j = rigid[jj]
            s = Phi[i][j] if pattern[i][j] else zero
            for k in nonrigid:
                if pattern[i][k] and (k, j) in Y:
                    s = _sub(s, _mul(Phi[i][k], Y[(k, j)]))
            S[ii][jj] = s
    for ii in range(nr):
        for jj in range(ii + 1, nr):
            S[ii][jj] = S[jj][ii]
    w = _chol_solve(_cholesky(S), a) if nr else []
    out = [None] * nv
    for ii, i in enumerate(rigid):
        out[i] = w[ii]
    for k in nonrigid:
        s = z0[k]
        for jj, j in enumerate(rigid):
            if (k, j) in Y:
                s = _sub(s, _mul(Y[(k, j)], w[jj]))
        out[k] = s
    return out


# ----------------------------------------------------------------------------- functions

@dataclass
class CasadiModel:
    functions: dict           # name -> casadi.Function, in FUNCTION_NAMES order
    structure: dict           # block_structure(Phi)


def build(model) -> CasadiModel:
    """All CasADi functions of a :class:`flexmex.derive.model.Model`."""
    def syms(vars_):
        return [ca.SX.sym(v.name) for v in vars_]

    xs, us, ps = syms(model.states), syms(model.inputs), syms(model.params)
    x, u, p = ca.vertcat(*xs), ca.vertcat(*us), ca.vertcat(*ps)
    base = {}
    for group, sx in ((model.states, xs), (model.inputs, us), (model.params, ps)):
        for v, s in zip(group, sx):
            base[v.symbol] = s

    # configuration-only conversion (Phi, p0, pbar)
    cfg = SXConverter(base)
    nv = model.Phi.rows
    struct = block_structure(model.Phi)
    pattern = struct["pattern"]
    Phi = [[cfg(model.Phi[i, j]) if pattern[i][j] else None for j in range(nv)] for i in range(nv)]
    p0 = [cfg(e) for e in model.p0]
    pbar = [cfg(e) for e in model.pbar]
    rhs_b = [_sub(pbar[i], p0[i]) for i in range(nv)]
    vbar = structured_solve(Phi, pattern, struct["rigid"], struct["blocks"], rhs_b)

    full = SXConverter({**base, **{v.symbol: vb for v, vb in zip(model.velocities, vbar)}})
    full.memo.update({k: val for k, val in cfg.memo.items() if k not in full.memo})

    def vec(exprs):
        return ca.vertcat(*[full(e) for e in exprs]) if len(exprs) else ca.SX(0, 1)

    Phi_sx = ca.SX(nv, nv)
    for i in range(nv):
        for j in range(nv):
            if pattern[i][j]:
                Phi_sx[i, j] = Phi[i][j]
    Phi_sx = ca.densify(Phi_sx)
    xdot = vec(list(model.xdot))
    vb = ca.vertcat(*vbar)
    T, V = full(model.T), full(model.V)
    P = full(model.power)
    y = vec([o[1] for o in model.outputs])
    defaults = ca.DM([float(v.default) for v in model.params])

    F = ca.Function
    xup = [x, u, p]
    rhs = F("rhs", xup, [xdot], ["x", "u", "p"], ["xdot"])
    jx, ju = _jacobians(rhs)
    fns = {
        "rhs": rhs,
        "rhs_jac_x": jx,
        "rhs_jac_u": ju,
        "phi": F("phi", [x, p], [Phi_sx], ["x", "p"], ["Phi"]),
        "p0": F("p0", [x, p], [ca.vertcat(*p0)], ["x", "p"], ["p0"]),
        "velocities": F("velocities", [x, p], [vb], ["x", "p"], ["vbar"]),
        "energy": F("energy", [x, p], [T, V], ["x", "p"], ["T", "V"]),
        "power": F("power", xup, [P], ["x", "u", "p"], ["P"]),
        "outputs": F("outputs", [x, p], [y], ["x", "p"], ["y"]),
        "default_params": F("default_params", [], [ca.SX(defaults)], [], ["p"]),
    }
    assert tuple(fns) == FUNCTION_NAMES
    for f in fns.values():
        if f.has_free():
            raise ConversionError(f"function {f.name()} has free variables {f.get_free()}")
    return CasadiModel(fns, struct)


def _jacobians(rhs: ca.Function) -> tuple[ca.Function, ca.Function]:
    """rhs_jac_x, rhs_jac_u by CasADi AD (forward/reverse through the structured solve)."""
    x, u, p = rhs.sx_in()
    xdot = rhs(x, u, p)
    names = ["x", "u", "p"]
    jx = ca.Function("rhs_jac_x", [x, u, p], [ca.densify(ca.jacobian(xdot, x))], names, ["A"])
    ju = ca.Function("rhs_jac_u", [x, u, p], [ca.densify(ca.jacobian(xdot, u))], names, ["B"])
    return jx, ju


def serialize(functions: dict, names=SERIALIZED) -> bytes:
    """The ``<name>.casadi`` bytes: one packed list of the Functions ``names`` (in order)."""
    s = ca.StringSerializer()
    s.pack([functions[n] for n in names if n in functions])
    return s.encode().encode("ascii")


def deserialize(data: bytes) -> dict:
    fns = {f.name(): f for f in ca.StringDeserializer(data.decode("ascii")).unpack()}
    if "rhs" in fns and "rhs_jac_x" not in fns:
        fns["rhs_jac_x"], fns["rhs_jac_u"] = _jacobians(fns["rhs"])
    return {n: fns[n] for n in FUNCTION_NAMES if n in fns} | {n: f for n, f in fns.items()
                                                             if n not in FUNCTION_NAMES}


def load(path) -> dict:
    """Read a ``<name>.casadi`` file: name -> casadi.Function."""
    return deserialize(Path(path).read_bytes())


def emit(model) -> dict[str, bytes]:
    """{"<name>.casadi": bytes}."""
    return {f"{model.name}.casadi": serialize(build(model).functions)}
