"""``equations.md``: the generated equations in readable form (Markdown + LaTeX).

Everything comes from the :class:`flexmex.derive.model.Model` and is printed with ``sympy.latex``'s
printer (one instance remembering its subexpressions' text, :class:`_MemoLatex`).
Expressions above ``MAX_OPS`` sympy operations are summarised by their operation count
instead of printed (the Hubble Phi's rigid block alone has ~4000 operations per entry),
which keeps the file to a few hundred kilobytes.  The generalized forces are written
compactly through Phi and p0 -- exact, since T is quadratic in the velocities:
T = 1/2 vbar^T Phi vbar + p0^T vbar + T0, so dT/dq = 1/2 vbar^T (dPhi/dq) vbar + (dp0/dq)^T vbar
+ dT0/dq (T0 = T at vbar = 0; tests/test_emit_casadi.py checks the identities numerically).
"""
from __future__ import annotations

import re
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.latex import LatexPrinter

from .manifest import generator_version
from ..model import _Diff, at_zero, free_symbols
from .c import count_ops, shared_count_memo, template_cache

MAX_OPS = 120
TEMPLATE = "equations.md.j2"
TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"

_GREEK = {"alpha", "beta", "gamma", "delta", "epsilon", "theta", "lambda", "mu", "nu", "xi",
          "rho", "sigma", "tau", "phi", "psi", "omega"}


def tex_name(name: str) -> str:
    """LaTeX for a flexmex variable name: omega_swr_1 -> \\omega_{\\mathrm{swr},1}, ..."""
    parts = name.split("_")
    head, subs = parts[0], [s for s in parts[1:] if s]
    dot = "dot" in subs
    if dot:
        subs.remove("dot")
    m = re.fullmatch(r"([A-Za-z]+?)(\d+)", head)
    if m:
        head, subs = m.group(1), [m.group(2)] + subs
    h = "\\" + head if head in _GREEK else head
    if dot:
        h = f"\\dot{{{h}}}"

    def sub(s: str) -> str:
        if s in _GREEK:
            return "\\" + s
        if s.isdigit() or len(s) == 1 or set(s) <= set("xyz"):
            return s
        return f"\\mathrm{{{s}}}"

    return h + ("_{" + ",".join(sub(s) for s in subs) + "}" if subs else "")


_CHECK_PRINT = bool(__import__("os").environ.get("FLEXMEX_CHECK_PRINT"))   # development check


class _MemoLatex(LatexPrinter):
    """sympy's LaTeX printer, one instance for the whole file, remembering the text of every
    subexpression it prints (by structural equality: equal expressions print equal text, and
    sympy's LaTeX printer keeps no state between its calls of ``_print`` that the text could
    depend on).  The model's expressions are DAGs whose subexpressions recur within and
    across the printed entries (sin/cos of the gimbal angles, products of the inertia
    parameters, V_app in Q_nu), so each is printed once.  A call with options (a function
    raised to a power, ``_print(f, exp=...)``) is printed as sympy prints it, unremembered.
    ``FLEXMEX_CHECK_PRINT=1`` compares every printed expression with ``sympy.latex``."""

    def __init__(self, settings):
        super().__init__(settings)
        self.memo: dict = {}

    def _print(self, expr, **kwargs) -> str:
        if kwargs:
            return super()._print(expr, **kwargs)
        memo = self.memo
        try:
            return memo[expr]
        except KeyError:
            text = memo[expr] = super()._print(expr)
            return text
        except TypeError:            # unhashable (not a sympy expression): not remembered
            return super()._print(expr)


class _Tex:
    def __init__(self, model):
        syms = {}
        for group in (model.states, model.inputs, model.params, model.velocities):
            for v in group:
                syms[v.symbol] = tex_name(v.name)
        self.names = syms
        self.memo: dict = {}             # id(expression) -> (expression, its text): V_app recurs
        self.printer = _MemoLatex({"symbol_names": syms})

    def __call__(self, expr) -> str:
        expr = sp.sympify(expr)
        hit = self.memo.get(id(expr))
        if hit is None:                  # by identity: the same object prints the same text
            text = self.printer.doprint(expr)
            if _CHECK_PRINT:
                ref = sp.latex(expr, symbol_names=self.names)
                assert text == ref, f"equations.md printer: {text!r} != sympy's {ref!r} for {expr!r}"
            hit = self.memo[id(expr)] = (expr, text.replace("|", "\\vert "))
        return hit[1]

    def sym(self, var) -> str:
        return self.names[var.symbol]


def _dot(t: str) -> str:
    """\\dot over the head of a subscripted LaTeX name: h_{x} -> \\dot{h}_{x}."""
    if t.startswith("\\dot{"):
        return f"\\frac{{d}}{{dt}}{t}"
    head, sep, rest = t.partition("_{")
    return f"\\dot{{{head}}}{sep}{rest}"


def _ops(expr) -> int:
    """sympy's count_ops of ``expr`` (computed without rebuilding it: flexmex.derive.emit.c.count_ops)."""
    return count_ops(sp.sympify(expr))


def _entry(tex: _Tex, expr) -> dict:
    n = _ops(expr)
    return {"ops": n, "tex": tex(expr) if n <= MAX_OPS else None}


def _at_zero(expr, syms) -> sp.Expr:
    """``expr.xreplace({s: 0 for s in syms})``, the same expression, over the DAG
    (:func:`flexmex.derive.model.at_zero`)."""
    return at_zero(expr, syms)


def context(model, source: str, sha256: str) -> dict:
    """The template's data (plain dicts/lists/strings); the operation counts share one memo
    (:func:`flexmex.derive.emit.c.shared_count_memo`: the expressions' common subexpressions
    counted once)."""
    with shared_count_memo():
        return _context(model, source, sha256)


def _context(model, source: str, sha256: str) -> dict:
    tex = _Tex(model)
    sc = model.spacecraft
    vel = model.velocities
    nv = len(vel)
    vbar = list(model.vbar)

    def var_rows(vars_, with_default=False):
        return [{"index": i, "name": v.name, "tex": tex.sym(v), "unit": v.unit, "meaning": v.meaning,
                 "default": repr(float(v.default)) if with_default else None}
                for i, v in enumerate(vars_)]

    # ---- energy ---------------------------------------------------------------------------
    T0 = model.T0 if model.T0 is not None else _at_zero(model.T, vbar)      # derive's (its memos)
    fmemo: dict = {}                     # free symbols over the DAG: has(Symbol) is membership in them
    D = _Diff()                          # sympy's diff, memoized (flexmex.derive.model._Diff)
    energy = {
        "T_ops": _ops(model.T),
        "T0": _entry(tex, T0),
        "V": [{"name": a.name, "index": a.index, **_entry(tex, Va)}
              for a, Va in zip(model.appendages, model.V_appendages)],
        "E_ops": _ops(model.E),
        # the compact generalized forces below omit dT0/dq: say so only when it is true
        "T0_const": not any(c in free_symbols(T0, fmemo) for c in [d.delta for d in model.devices if d.gimballed]
                            + [s for a in model.appendages for s in a.nu]),
    }

    # ---- Phi -----------------------------------------------------------------------------------
    from .casadi import block_structure

    st = block_structure(model.Phi)
    pattern = st["pattern"]
    pat_lines = []
    for i in range(nv):
        pat_lines.append("".join("X" if pattern[i][j] else "." for j in range(nv)) + f"  {i:2d} {vel[i].name}")
    entries = []
    for i in range(nv):
        for j in range(i, nv):
            if pattern[i][j]:
                entries.append({"i": i, "j": j, "row": tex.sym(vel[i]), "col": tex.sym(vel[j]),
                                **_entry(tex, model.Phi[i, j])})
    p0 = [{"i": i, "row": tex.sym(vel[i]), **_entry(tex, model.p0[i])}
          for i in range(nv) if model.p0[i] != 0]
    blocks = [{"indices": b, "names": [vel[k].name for k in b]} for b in st["blocks"]]
    phi = {"pattern": pat_lines, "entries": entries, "p0": p0, "blocks": blocks,
           "rigid": [vel[k].name for k in st["rigid"]], "nnz": sum(map(sum, pattern)),
           "ops": sum(e["ops"] for e in entries)}

    # ---- generalized forces --------------------------------------------------------------------
    phi_syms = {(i, j): free_symbols(model.Phi[i, j], fmemo) for i in range(nv) for j in range(i, nv)
                if pattern[i][j]}

    def depends(c):          # c a Symbol: has(c) is membership in the free symbols
        return [f"({i},{j})" for (i, j), fs in phi_syms.items() if c in fs]

    gim = [d for d in model.devices if d.gimballed]
    forces = []
    for d, Q in zip(gim, model.Q_delta):
        dp0 = [vel[i].name for i in range(nv) if d.delta in free_symbols(model.p0[i], fmemo)]
        forces.append({"kind": "delta", "name": f"Q_delta_{d.index}", "q": tex_name(d.delta.name),
                       "ops": _ops(Q), "phi_entries": depends(d.delta), "p0_entries": dp0,
                       "minus_dV": None})
    k = 0
    for a in model.appendages:
        Va = model.V_appendages[a.index - 1]
        for s in a.nu:
            Q = model.Q_nu[k]
            k += 1
            forces.append({"kind": "nu", "name": f"Q_{s.name}", "q": tex_name(s.name), "ops": _ops(Q),
                           "phi_entries": depends(s), "p0_entries": [v.name for i, v in enumerate(vel)
                                                                   if s in free_symbols(model.p0[i], fmemo)],
                           "minus_dV": tex(-D(Va, s))})

    # ---- first-order equations -----------------------------------------------------------------
    gg = {d.index: s for d, s in zip(gim, [v.symbol for v in model.inputs if v.name.startswith("g_g_")])}
    q_of_state = {}
    for i, d in enumerate(gim):
        q_of_state[f"h_ga_{d.index}"] = (i, "delta", d)
    k = 0
    for a in model.appendages:
        for s in a.h_nu:
            q_of_state[s.name] = (k, "nu", s)
            k += 1
    rows = []
    for var, expr in zip(model.states, model.xdot):
        lhs = _dot(tex.sym(var))
        compact = None
        if var.name in q_of_state:
            idx, kind, obj = q_of_state[var.name]
            if kind == "delta":
                g = gg[obj.index]
                if expr - g == model.Q_delta[idx] or sp.expand(expr - g - model.Q_delta[idx]) == 0:
                    compact = f"Q_{{{tex_name(obj.delta.name)}}} + {tex(g)}"
            else:
                if expr == model.Q_nu[idx]:
                    compact = f"Q_{{{tex_name(obj.name.replace('h_nu', 'nu'))}}}"
        n = _ops(expr)
        rows.append({"name": var.name, "lhs": lhs, "compact": compact, "ops": n,
                     "tex": tex(expr) if (compact is None and n <= MAX_OPS) else None})

    outputs = [{"index": i, "name": o[0], "tex": tex_name(o[0]), "unit": o[2], "meaning": o[3],
                **_entry(tex, o[1])} for i, o in enumerate(model.outputs)]

    return {
        "name": model.name,
        "description": sc.description,
        "source": source,
        "sha256": sha256,
        "version": generator_version(),
        "max_ops": MAX_OPS,
        "devices": [{"index": d.index, "name": d.name, "kind": d.kind} for d in model.devices],
        "appendages": [{"index": a.index, "name": a.name, "modes": len(a.nu)} for a in model.appendages],
        "states": var_rows(model.states),
        "inputs": var_rows(model.inputs),
        "params": var_rows(model.params, with_default=True),
        "velocities": var_rows(model.velocities),
        "vbar_tex": ", ".join(tex.sym(v) for v in vel),
        "energy": energy,
        "phi": phi,
        "forces": forces,
        "rows": rows,
        "power": _entry(tex, model.power),
        "outputs": outputs,
        "has_cmg": any(d.kind == "cmg" for d in model.devices),
        "features": _features(model),
    }


def _features(model) -> list[dict]:
    """Rows of the issue-10 appendage table (empty for the seed's uniform one-plane beams)."""
    from .manifest import appendage_features

    rows = []
    for a in model.appendages:
        f = appendage_features(a)
        if not f:
            continue
        k = a.index
        names = [v.name for v in model.params]
        own = [nm for nm in names if nm in (f"rho_{k}", f"EI_{k}", f"EI_n_{k}", f"m_tip_{k}")
               or nm.startswith((f"rho_{k}_", f"EI_{k}_", f"EI_n_{k}_", f"J_tip_{k}_"))]
        edges = f.get("section_edges_xi")
        rows.append({"index": k, "name": a.name, "modes_u": f["modes_u"], "modes_n": f["modes_n"],
                     "edges": ", ".join(f"{e:.6g}" for e in edges) if edges else "uniform",
                     "tip": "yes" if f["tip_body"] else "no",
                     "params": ", ".join(f"`{nm}`" for nm in own)})
    return rows


def environment(template_dir: Path | None = None) -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir or TEMPLATE_DIR)),
                             undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                             trim_blocks=True, lstrip_blocks=True, autoescape=False)
    env.bytecode_cache = template_cache(env)
    return env


def render(model, source: str, sha256: str, template_dir: Path | None = None) -> bytes:
    text = environment(template_dir).get_template(TEMPLATE).render(**context(model, source, sha256))
    if not text.endswith("\n"):
        text += "\n"
    return text.encode("utf-8")


def emit(model, source: str, sha256: str) -> dict[str, bytes]:
    return {"equations.md": render(model, source, sha256)}
