"""Standalone C99 emitter: ``emit(model, source_path, sha256) -> {"<name>.h": ..., "<name>.c": ...}``.

The generated C evaluates the model of :mod:`derive.model` in three stages:

1. *stage 1* (``<name>_phi_blocks_``) -- the structurally nonzero entries of the momentum map
   Phi and the right-hand side b = pbar - p0, from (x, p), printed from the sympy expressions
   after common-subexpression elimination (``sympy.cse``, no optimizations: deterministic);
2. *stage 2* (``<name>_solve_``) -- Phi vbar = b, solved numerically with a square-root-free
   Cholesky factorization (LDL^T) in the elimination order "device and modal velocities first,
   then (omega, v)".  Phi = [[R, C], [C^T, D]] with D block-diagonal (one scalar per device
   velocity, one block per appendage), so eliminating D first factors D's blocks and leaves the
   Schur complement S = R - C D^-1 C^T (6x6) in the R slots, which is then factored; a pivot
   <= 0 or non-finite returns 2.  Every operation on a structural zero is skipped: the zero
   pattern (and its fill-in) is taken from the sympy expressions at generation time and the
   factorization is unrolled;
3. *stage 3* -- the function's own expressions (xdot, [T, V], power, outputs) of (x, u, p, vbar).

Nothing from the spacecraft file reaches the C except validated identifiers (names are
checked by :mod:`derive.spec`) and numbers; the free-text description and the source path go
only into comments, escaped by :func:`comment_text`.

Generation is deterministic: every collection is ordered explicitly, floats are printed with
``repr`` (parameter defaults) or 17 significant digits (sympy's C99 printer).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.c import C99CodePrinter

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"
HEADER_TEMPLATE = "model.h.j2"
SOURCE_TEMPLATE = "model.c.j2"
N_RIGID = 6                      # omega (3), v (3): the R block of Phi


def generator_version() -> str:
    try:
        from importlib.metadata import version

        return f"flexmex {version('flexmex')}"
    except Exception:            # pragma: no cover - not installed
        return "flexmex (unknown version)"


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


def solve_code(st: Structure, vel_names: list[str]) -> tuple[Code, int]:
    """Unrolled LDL^T factorization of the packed matrix L (= work) and the substitutions on
    v (= work + NSLOT), returning the code and the size of the temporary array t."""
    code = Code()
    L, n, order = "L", st.nv, st.order
    nd = n - N_RIGID
    ops = 0
    tmax = max((len(r) for r in st.rows), default=0)
    emit = code.lines.append
    emit("/* factorization Phi = L diag(d) L^T: L (unit lower) overwrites the off-diagonal slots, */")
    emit(f"/* 1/d the diagonal ones.  Pivots 0..{nd - 1} factor D's blocks and leave the Schur */" if nd else
         "/* 1/d the diagonal ones.  D is empty (no device or modal velocity): S = R. */")
    emit(f"/* complement S = R - C D^-1 C^T in the R slots; pivots {nd}..{n - 1} factor S. */")
    for k in range(n):
        if k == 0:
            emit("/* --- D: device and modal velocities --- */")
        if k == nd:
            emit("/* --- S = R - C D^-1 C^T: omega, v --- */")
        r = st.rows[k]
        emit(f"/* pivot {k}: {vel_names[order[k]]} ({len(r)} coupled) */")
        emit(f"d = {L}[{st.slot[(k, k)]}];")
        emit("if (!(d > 0.0) || !isfinite(d)) return 2;")
        emit("r = 1.0 / d;")
        emit(f"{L}[{st.slot[(k, k)]}] = r;")
        ops += 1
        for ii, i in enumerate(r):
            s = st.slot[(i, k)]
            emit(f"t[{ii}] = {L}[{s}]; {L}[{s}] = t[{ii}] * r;")
            ops += 1
        for jj, j in enumerate(r):
            for ii in range(jj, len(r)):
                i = r[ii]
                emit(f"{L}[{st.slot[(i, j)]}] -= {L}[{st.slot[(i, k)]}] * t[{jj}];")
                ops += 2
    emit("/* forward substitution L y = b, then z = diag(1/d) y */")
    for k in range(n):
        for i in st.rows[k]:
            emit(f"v[{order[i]}] -= {L}[{st.slot[(i, k)]}] * v[{order[k]}];")
            ops += 2
        emit(f"v[{order[k]}] *= {L}[{st.slot[(k, k)]}];")
        ops += 1
    emit("/* back substitution L^T vbar = z */")
    for k in reversed(range(n)):
        for i in st.rows[k]:
            emit(f"v[{order[k]}] -= {L}[{st.slot[(i, k)]}] * v[{order[i]}];")
            ops += 2
    code.ops = ops
    return code, max(tmax, 1)


# --------------------------------------------------------------------------------------- emit

def _vars_table(vars_):
    return [{"index": i, "name": v.name, "unit": comment_text(v.unit, quote=False),
             "meaning": comment_text(v.meaning, quote=False)} for i, v in enumerate(vars_)]


def build(model, source_path, sha256) -> dict:
    """Everything the templates need (also used by tests and benchmarks)."""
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
    # stage 1: Phi slots (structural zeros of the fill-in are set to 0) and b = pbar - p0
    slot_items = sorted(st.slot.items(), key=lambda kv: kv[1])
    exprs, targets = [], []
    for (a, b), s in slot_items:
        e = model.Phi[st.order[a], st.order[b]] if (a, b) in st.phi_nonzero else sp.Integer(0)
        exprs.append(e)
        targets.append(f"L[{s}]")
    for i in range(nv):
        exprs.append(model.pbar[i] - model.p0[i])
        targets.append(f"v[{i}]")
    check_args(exprs, {"x", "p"}, "Phi / pbar - p0")
    stage1 = _cse_code(exprs, targets, printer, "a", arg_of)
    solve, tsize = solve_code(st, [v.name for v in vels])

    # Phi output: dense, row-major, symmetric
    phi_copy = []
    for (a, b), s in slot_items:
        if (a, b) not in st.phi_nonzero:
            continue
        i, j = st.order[a], st.order[b]
        phi_copy.append(f"Phi[{i * nv + j}] = work[{s}];")
        if i != j:
            phi_copy.append(f"Phi[{j * nv + i}] = work[{s}];")

    out_exprs = [o[1] for o in model.outputs]
    stage3 = {}
    specs = {
        "rhs": (list(model.xdot), [f"xdot[{i}]" for i in range(nx)], {"x", "u", "p", "vb"}),
        "energy": ([model.T, model.V], ["TV[0]", "TV[1]"], {"x", "p", "vb"}),
        "power": ([model.power], ["P[0]"], {"x", "u", "p", "vb"}),
        "outputs": (out_exprs, [f"y[{i}]" for i in range(len(out_exprs))], {"x", "p", "vb"}),
    }
    for fname, (ex, tg, allowed) in specs.items():
        if len(ex) != len(tg):
            raise ValueError(f"{fname}: {len(ex)} expressions for {len(tg)} outputs")
        check_args(ex, allowed, fname)
        stage3[fname] = _cse_code(ex, tg, printer, "t", arg_of)

    nslot = len(st.slot)
    ops = {
        "phi": stage1.ops,
        "velocities": stage1.ops + solve.ops,
    }
    for fname, c in stage3.items():
        ops[fname] = stage1.ops + solve.ops + c.ops

    sc = model.spacecraft
    return {
        "name": name,
        "NAME": name.upper(),
        "generator": comment_text(generator_version()),
        "source": comment_text(source_path),
        "sha256": comment_text(sha256),
        "description": comment_text(getattr(sc, "description", "")),
        "nx": nx, "nu": nu_, "np": np_, "nv": nv, "ny": len(out_exprs),
        "nslot": nslot, "nwork": nslot + nv, "tsize": tsize,
        "states": _vars_table(states), "inputs": _vars_table(inputs), "params": _vars_table(params),
        "velocities": _vars_table(vels),
        "outputs": [{"index": i, "name": o[0], "unit": comment_text(o[2], quote=False),
                     "meaning": comment_text(o[3], quote=False)}
                    for i, o in enumerate(model.outputs)],
        "defaults": [repr(float(v.default)) for v in params],
        "stage1": stage1, "solve": solve, "stage3": stage3, "phi_copy": phi_copy,
        "ops": ops, "stage_ops": {"stage1": stage1.ops, "solve": solve.ops,
                                  **{k: c.ops for k, c in stage3.items()}},
        "structure": st,
        "block_labels": [comment_text(s, quote=False) for s in st.block_labels],
        "coupling": [(n, [vels[j].name for j in cols]) for n, cols in st.coupling],
        "n_fill": st.n_fill,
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
