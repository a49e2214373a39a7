"""``manifest.json``: what was generated, from what, by what, and the variable layout.

Deterministic: ``json.dumps(sort_keys=True, indent=2)`` plus a trailing newline; no
timestamps, no absolute paths, no host information.  Floats are written with Python's
shortest round-trip repr.
"""
from __future__ import annotations

import json
import re
import os
import re
import sys

from .. import integrity
from . import conventions

FORMAT = "flexmex-manifest"
FORMAT_VERSION = 1

DEPENDENCIES = ("casadi", "jinja2", "numpy", "sympy")

# The generated C ABI (docs/INTERFACES.md).
C_RETURN_CODES = (             # (code, macro suffix: <NAME>_<suffix> in <name>.h, meaning)
    (0, "OK", "success"),
    (1, "ERR_NONFINITE", "non-finite input: an element of x, u or p is NaN or +-Inf"),
    (2, "ERR_NOT_PD", "Phi is not positive definite at this state and these parameters"),
    (3, "ERR_NONFINITE_RESULT", "non-finite result: x and p are finite but an entry of Phi would be NaN "
                                "or +-Inf (overflow); returned by <name>_phi, which then writes nothing"),
    (4, "ERR_ABI", "pd was not written by this file's <name>_prepare (its ABI hash differs: another "
                   "model or version); returned by the _prepared functions, which then write nothing"),
)
C_FUNCTIONS = (
    ("rhs", ("x", "u", "p"), ("xdot",)),
    ("phi", ("x", "p"), ("Phi",)),
    ("velocities", ("x", "p"), ("vbar",)),
    ("energy", ("x", "p"), ("TV",)),
    ("power", ("x", "u", "p"), ("P",)),
    ("outputs", ("x", "p"), ("y",)),
    ("default_params", (), ("p",)),
    ("prepare", ("p",), ("pd",)),
    ("rhs_prepared", ("x", "u", "pd"), ("xdot",)),
    ("velocities_prepared", ("x", "pd"), ("vbar",)),
    ("momenta", ("x", "vbar", "p"), ("pbar",)),
    ("p0", ("x", "p"), ("p0",)),
    ("initial_state", ("x_config", "vbar", "p"), ("x",)),
    ("rhs_jac", ("x", "u", "p"), ("Jx", "Ju")),                 # in <name>_jac.c, CCS
    ("rhs_jac_prepared", ("x", "u", "pd"), ("Jx", "Ju")),
    ("outputs_jac", ("x", "p"), ("Jy",)),
)


def generator_version() -> str:
    """flexmex's version, from its one source ``flexmex.derive.__version__`` (pyproject.toml reads
    it too): the manifest's generator.version and, as "flexmex <version>", every banner."""
    import flexmex.derive
    return str(flexmex.derive.__version__)


def dependency_versions() -> dict[str, str]:
    out = {}
    for name in DEPENDENCIES:
        v = dist_version(name)
        if v is None:                           # not the plain case: importlib.metadata decides
            from importlib import metadata
            try:
                v = metadata.version(name)
            except metadata.PackageNotFoundError:   # pragma: no cover
                v = "missing"
        out[name] = v
    return out


def _normalize(name: str) -> str:
    """importlib.metadata's name normalization (``Prepared.normalize``: PEP 503, dashes as underscores)."""
    return re.sub(r"[-_.]+", "-", name).lower().replace("-", "_")


def dist_version(name: str) -> str | None:
    """``importlib.metadata.version(name)`` in its plain case, without importing
    importlib.metadata (its email/zipfile/csv imports are ~30 ms of every ``generate``):
    the first directory of ``sys.path`` holding a ``*.dist-info``/``*.egg-info`` of that
    (normalized) name -- importlib.metadata's ``MetadataPathFinder`` search -- holds exactly
    one, a ``.dist-info`` whose non-empty METADATA has one unfolded ``Version:`` header.
    Anything else (another finder of distributions on ``sys.meta_path``, a zip or .egg on
    the path, two candidates, an egg-info, a folded or missing header): None, and the caller
    asks importlib.metadata."""
    from importlib.machinery import PathFinder

    if any(f is not PathFinder and hasattr(f, "find_distributions") for f in sys.meta_path):
        return None
    want = _normalize(name)
    for root in sys.path:
        try:
            children = os.listdir(root or ".")
        except OSError:
            if os.path.exists(root):            # a zip file (importlib reads its members)
                return None
            continue
        if os.path.basename(root).lower().endswith(".egg"):
            return None
        hits = [c for c in children if c.lower().endswith((".dist-info", ".egg-info"))
                and _normalize(c.lower().rpartition(".")[0].partition("-")[0]) == want]
        if not hits:
            continue
        if len(hits) != 1 or not hits[0].lower().endswith(".dist-info"):
            return None
        try:
            with open(os.path.join(root or ".", hits[0], "METADATA"), encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError):
            return None
        found = None
        lines = text.splitlines()
        for i, line in enumerate(lines):
            if not line.strip():
                break                            # end of the header
            if line[:8].lower() == "version:":
                value = line[8:].strip()
                folded = i + 1 < len(lines) and lines[i + 1][:1] in (" ", "\t")
                if found is not None or folded or not value or line[8:].rstrip() != line[8:]:
                    return None
                found = value
        return found
    return None


def _vars(vars_, with_default=False) -> list[dict]:
    rows = []
    for i, v in enumerate(vars_):
        row = {"index": i, "name": v.name, "unit": v.unit, "meaning": v.meaning}
        if with_default:
            row["default"] = float(v.default)
        rows.append(row)
    return rows


def input_structure(model) -> list[dict]:
    """Per input, two structural facts of the equations, read off the symbolic model:

    * ``adds_to_state``: the state k with xdot = f(x, vbar) + e_k u_i (the input enters one
      momentum row with coefficient 1 and nowhere else; derive/model.py), or None;
    * ``power_conjugate``: the velocity k with d power / d u_i = vbar_k (power = sum u_i vbar_k,
      seed eqs. 105-108), or None.

    The runtime's one-rhs-per-stage path (runtime/csrc/driver.c) relies on them."""
    import sympy as sp

    vel = {v.symbol: k for k, v in enumerate(model.velocities)}
    power = sp.sympify(model.power)
    # the driver computes power = sum u_i vbar_k: only if nothing of it is free of u
    power_is_conjugate_sum = sp.expand(power.subs({u.symbol: 0 for u in model.inputs})) == 0
    from ..model import _Diff

    D = _Diff()                 # sympy's diff over the DAG, free symbols and derivatives shared by the inputs
    out = []
    for u in model.inputs:
        # xdot.diff(u) entry by entry (what sympy's Matrix.diff ends in), 0 where u is absent
        col = [D(e, u.symbol) for e in model.xdot]
        nz = [k for k in range(len(col)) if col[k] != 0]
        adds = nz[0] if (len(nz) == 1 and sp.simplify(col[nz[0]] - 1) == 0) else None
        dP = D(power, u.symbol)
        conj = vel.get(dP) if (power_is_conjugate_sum and dP in vel) else None
        out.append({"adds_to_state": adds, "power_conjugate": conj})
    return out


def velocity_sources(model) -> list[int | None]:
    """Per velocity k, the state j with xdot_j = vbar_k exactly (delta_dot_j = d delta_j/dt,
    mu = d nu/dt), or None (omega enters q_dot through G(q), eq. 62; omega_swr, v: none)."""
    xs = [sp_ for sp_ in model.xdot]
    out = []
    for v in model.velocities:
        hit = [j for j, e in enumerate(xs) if e == v.symbol]
        out.append(hit[0] if len(hit) == 1 else None)
    return out


def appendage_features(a) -> dict:
    """The issue-10 structure of an appendage (nothing for the seed's uniform one-plane beam):
    modes per plane (the states nu_k_1.. are the u-plane's, then the n-plane's), the section
    boundaries as fractions of l (structure), whether it carries a tip body; and what a mode
    shape needs (flexmex.runtime.linear's plot): the ``basis`` -- ``clamped_free_uniform``, the uniform
    clamped-free eigenfunctions phi_k(x/l) of flexmex.derive.modes (seed eq. 326) over the whole length,
    in every plane and section -- and the ``planes``, each with its coordinates by manifest name
    and the basis function number k of each (deflection along the plane's direction
    w(xi) = sum_k phi_k(xi) nu_k; u = n x r0 / l, then n)."""
    out: dict = {}
    if a.modes_n or a.sections is not None or a.m_tip is not None:
        out["modes_u"], out["modes_n"] = a.modes_u, a.modes_n
        out["basis"] = "clamped_free_uniform"
        planes = [("u", "n x r0 / l", 0, a.modes_u), ("n", "n", a.modes_u, a.modes_n)]
        out["planes"] = [{"plane": pl, "direction": d, "shapes": list(range(1, m + 1)),
                          "states": [str(s) for s in a.nu[o:o + m]],
                          "velocities": [str(s) for s in a.mu[o:o + m]]}
                         for pl, d, o, m in planes if m]
        sc_a = a.sections if a.rho is None else None
        if sc_a is not None:
            xi, edges = 0.0, [0.0]
            for sec in sc_a:
                xi += float(sec.z[0])
                edges.append(xi)
            edges[-1] = 1.0
            out["section_edges_xi"] = edges
        out["tip_body"] = a.m_tip is not None
    return out


def build(model, source: str, sha256: str, files: dict[str, bytes] | None = None,
          casadi_functions: dict | None = None) -> dict:
    """The manifest as a plain dict.

    ``source`` is the spacecraft file's repo-relative path, ``files`` the other generated
    files (name -> bytes; their SHA-256 are recorded), ``casadi_functions`` name -> Function
    (their input/output names and shapes are recorded).
    """
    sc = model.spacecraft
    name = model.name
    devs = [{"index": d.index, "name": d.name, "kind": d.kind,
             "gimballed": d.gimballed, "free_spin": d.free_spin} for d in model.devices]
    apps = [{"index": a.index, "name": a.name, "modes": len(a.nu), **appendage_features(a)}
            for a in model.appendages]
    for row, a in zip(apps, model.appendages):     # the appendage's own coordinates, by manifest name
        row["states"] = [str(s) for s in a.nu]             # modal amplitudes (configuration)
        row["momenta"] = [str(s) for s in a.h_nu]          # their conjugate momentum states
        row["velocities"] = [str(s) for s in a.mu]         # modal rates (velocity vector vbar)
    # initial conditions of the spacecraft file (read by flexmex.runtime.model.initial_state)
    initial = {"devices": [{"index": j, "name": d.name, "kind": d.kind, "delta0": float(d.delta0),
                            "omega_swr": float(d.omega_swr)} for j, d in enumerate(sc.devices, 1)],
               "units": {"delta0": "rad", "omega_swr": "rad/s"}}
    outputs = [{"index": i, "name": o[0], "unit": o[2], "meaning": o[3]}
               for i, o in enumerate(model.outputs)]
    man = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "generator": {"name": "flexmex", "version": generator_version(),
                      "dependencies": dependency_versions()},
        "spacecraft": {"name": name, "description": sc.description, "source": source, "sha256": sha256},
        "structure": {"devices": devs, "appendages": apps},
        "dimensions": {"nx": len(model.states), "nu": len(model.inputs), "np": len(model.params),
                       "nv": len(model.velocities), "ny": len(model.outputs)},
        "states": _vars(model.states),
        "inputs": [dict(row, **facts) for row, facts in zip(_vars(model.inputs), input_structure(model))],
        "parameters": _vars(model.params, with_default=True),
        "velocities": [dict(row, from_state_derivative=j)
                       for row, j in zip(_vars(model.velocities), velocity_sources(model))],
        # pbar = Phi vbar + p0: the momentum states conjugate to the velocities, in vbar order
        "momenta": [{"index": i, "name": s.name, "state_index": model.index(s.name),
                     "velocity": v.name} for i, (s, v) in enumerate(zip(model.pbar, model.velocities))],
        "outputs": outputs,
        "initial": initial,
        "conventions": conventions.manifest_section(),   # frames, quaternion, gimbal sign, hub data
        "c": {
            "header": f"{name}.h",
            "source": f"{name}.c",
            "return_codes": [{"code": c, "macro": f"{name.upper()}_{n}", "meaning": m.replace("<name>", name)}
                             for c, n, m in C_RETURN_CODES],
            "functions": [{"name": f"{name}_{fn}", "inputs": list(i), "outputs": list(o)}
                          for fn, i, o in C_FUNCTIONS],
            "jac_source": f"{name}_jac.c",
            "layout": "Phi is written row-major (NV*NV); TV = [T, V]; Jacobians compressed-column",
        },
    }
    header = (files or {}).get(f"{name}.h")
    if header is not None:
        m = re.search(rb"#define\s+" + name.upper().encode() + rb"_NWORK\s+(\d+)", header)
        if m:
            man["c"]["nwork"] = int(m.group(1))
        m = re.search(rb"#define\s+" + name.upper().encode() + rb"_ABI_HASH\s+(0x[0-9A-F]+)ULL", header)
        if m:
            man["c"]["abi_hash"] = m.group(1).decode()
        nnz = {k: re.search(rb"#define\s+" + name.upper().encode() + rb"_" + k.encode() + rb"_NNZ\s+(\d+)", header)
               for k in ("JX", "JU", "JY")}
        if all(nnz.values()):
            man["c"]["jacobians"] = {
                "source": f"{name}_jac.c", "format": "compressed column (CCS); patterns <NAME>_J?_COLPTR/ROWIND",
                "nnz": {k.lower(): int(v.group(1)) for k, v in nnz.items()}}
    else:
        man["c"]["generated"] = False
    if casadi_functions is not None:
        from . import casadi as ce

        fns = []
        for fname, f in casadi_functions.items():
            fns.append({
                "name": fname,
                "inputs": [{"name": f.name_in(i), "shape": list(f.size_in(i))} for i in range(f.n_in())],
                "outputs": [{"name": f.name_out(i), "shape": list(f.size_out(i))} for i in range(f.n_out())],
                "stored": fname in ce.SERIALIZED,
            })
        man["casadi"] = {
            "file": f"{name}.casadi",
            "format": "casadi.StringSerializer encoding of one list of Functions "
                      "(= casadi.FileSerializer; read with casadi.FileDeserializer(path).unpack() "
                      "or flexmex.derive.emit.casadi.load); rhs_jac_x, rhs_jac_u: CasADi AD of rhs; "
                      "functions with stored=false are rebuilt by AD from rhs on load",
            "functions": fns,
        }
    if files is not None:
        # what flexmex.derive.integrity (the runtime's loader, 'generate --check') verifies
        man["files"] = {k: integrity.file_record(v) for k, v in sorted(files.items())}
    return man


def render(man: dict) -> bytes:
    return (json.dumps(man, sort_keys=True, indent=2, ensure_ascii=False) + "\n").encode("utf-8")
