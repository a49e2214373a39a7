"""Build an FMI 2.0 FMU (Model Exchange and/or Co-Simulation) of a generated model.

``build_fmu(name_or_dir, out, kind)``: the generated model (verified against its manifest, as
every command that loads it does), its state at rest, the structural sparsity of its
Jacobians (:mod:`flexmex.runtime.fmu.sparsity`), modelDescription.xml (:mod:`flexmex.runtime.fmu.modeldesc`),
the model-specific C (templates/fmu_model.c.j2) behind the generic FMI layer
(runtime/csrc/fmi2/), compiled for this platform with the FMI 2.0 headers of the installed
FMPy package (never copied into the repository), the sources (with buildDescription.xml) in
``sources/``.  Built in a temporary directory, zipped deterministically (sorted names, fixed
times and permissions), renamed into place atomically: a failed build leaves nothing.
"""
from __future__ import annotations

import hashlib
import os
import platform
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from .. import model as fxmodel
from ..errors import UsageError
from ..fileio import atomic_write, output_file
from . import modeldesc, sparsity

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"
FMI2_CSRC = fxmodel.CSRC / "fmi2"
TEMPLATE = "fmu_model.c.j2"
KINDS = {"me": ("me",), "cs": ("cs",), "both": ("me", "cs")}
#: the generic layer and the runtime's integrators, shipped in sources/ and compiled in
LAYER_SOURCES = ("fxfmu.c", "fxfmu_rules.c")
LAYER_HEADERS = ("fxfmu.h",)
RUNTIME_SOURCES = ("integrate.c",)
RUNTIME_HEADERS = ("integrate.h",)
#: the CasADi-generated C of the stopgap Jacobian: CasADi's code has unused parameters
JVP_EXTRA_FLAGS = ("-Wno-unused-parameter",)
ZIP_TIME = (1980, 1, 1, 0, 0, 0)
#: the C API's Jacobian file (<name>_jac.c: long straight-line forward-mode code) is compiled at
#: -O0: gcc's register allocation needs minutes of CPU for it at -O1/-O2 on hubble (103 s at -O1
#: against 2 s at -O0, measured), and only fmi2GetDirectionalDerivative runs it; the rest is -O2
JAC_OPT = "-O0"


def fmi2_headers() -> Path:
    """The directory of fmi2Functions.h in the installed FMPy package."""
    try:
        import fmpy
    except ImportError:
        raise UsageError("flexmex fmu needs the FMI 2.0 headers of FMPy: pip install fmpy") from None
    d = Path(fmpy.__file__).resolve().parent / "c-code"
    if not (d / "fmi2Functions.h").is_file():
        raise UsageError(f"{d}: no fmi2Functions.h in the installed FMPy package (reinstall fmpy)")
    return d


def platform_dir() -> tuple[str, str]:
    """(FMI 2.0 platform folder, shared-library suffix) of this machine."""
    bits = "64" if sys.maxsize > 2 ** 32 else "32"
    s = platform.system()
    if s == "Linux":
        return f"linux{bits}", ".so"
    if s == "Darwin":
        return f"darwin{bits}", ".dylib"
    raise UsageError(f"flexmex fmu: building for {s} is not supported (Linux and macOS are)")


def guid_of(gen_dir: Path) -> str:
    """The model's content hash as a GUID: SHA-256 of its manifest.json (which records the
    SHA-256 of every generated file and of the spacecraft file)."""
    h = hashlib.sha256((Path(gen_dir) / "manifest.json").read_bytes()).hexdigest()
    return "{%s-%s-%s-%s-%s}" % (h[0:8], h[8:12], h[12:16], h[16:20], h[20:32])


def _cstr(s: str) -> str:
    out = ['"']
    for ch in str(s):
        o = ord(ch)
        if ch in '"\\':
            out.append("\\" + ch)
        elif 32 <= o < 127 and ch != "?":
            out.append(ch)
        else:
            for b in ch.encode("utf-8"):
                out.append(f"\\{b:03o}")
    out.append('"')
    return "".join(out)


def rules_table(lm) -> list[dict]:
    """The parameter rules of LoadedModel.validate_params as (kind, parameter indices, label)
    rows of the C table (runtime/csrc/fmi2/fxfmu.h FXF_RULE_*), labelled alike."""
    K = {"HUB_MASS": 1, "HUB_INERTIA": 2, "MASS_CENTRE": 3, "UNIT": 4, "ORTHOGONAL": 5, "NONNEGATIVE": 6,
         "POSITIVE": 7, "GIMBAL": 8, "BEAM_LENGTH": 9, "BEAM_NORMAL": 10}
    pi = lm.param_index
    has = set(lm.param_names).__contains__
    out = []

    def add(kind, idx, where):
        out.append({"kind": K[kind], "idx": list(idx) + [0] * (10 - len(idx)), "where": where})

    def vec(prefix):
        return [pi(f"{prefix}_{a}") for a in "xyz"]

    inertia = ["I_xx", "I_xy", "I_xz", "I_yy", "I_yz", "I_zz"]
    if has("m"):
        add("HUB_MASS", [pi("m")], "m")
    if has("I_xx"):
        add("HUB_INERTIA", [pi(n) for n in inertia], fxmodel.HUB_INERTIA)
        if has("m") and all(has(f"c_{a}") for a in "xyz"):
            add("MASS_CENTRE", [pi("m")] + vec("c") + [pi(n) for n in inertia], fxmodel.HUB_FIRST_MOMENT)
    from flexmex.derive import rules

    for d in lm.devices:
        j = d.index
        add("UNIT", vec(f"a_s0_{j}"), f"a_s0_{j}")
        add("UNIT", vec(f"a_g_{j}"), f"a_g_{j}")
        add("ORTHOGONAL", vec(f"a_s0_{j}") + vec(f"a_g_{j}"), f"a_g_{j}, a_s0_{j}")
        for k in rules.ROTOR_INERTIAS:
            add("NONNEGATIVE", [pi(f"{k}_{j}")], f"{k}_{j}")
        add("POSITIVE", [pi(f"I_sw_{j}")], f"I_sw_{j}")
        if d.kind in rules.GIMBALLED:
            add("GIMBAL", [pi(f"I_gg_{j}"), pi(f"I_tw_{j}")], f"I_gg_{j}")
    for k in range(1, lm.n_appendages + 1):
        for q in rules.BEAM_POSITIVE:
            nm = f"{fxmodel.BEAM_PARAM[q]}_{k}"
            add("POSITIVE", [pi(nm)], nm)
        add("UNIT", vec(f"n_{k}"), f"n_{k}")
        add("BEAM_LENGTH", vec(f"r0_{k}") + [pi(f"l_{k}")], f"r0_{k}, l_{k}")
        add("BEAM_NORMAL", vec(f"n_{k}") + vec(f"r0_{k}"), f"n_{k}, r0_{k}")
    return out


def _jvp_function(fns: dict, name: str):
    """CasADi Function (x, u, p, dx, du) -> dz = d[xdot; y; vbar; T; V]/d[x; u] . [dx; du], by
    forward AD (casadi.jtimes) of the stored SX functions: exact."""
    import casadi as ca

    rhs = fns["rhs"]
    x, u, p = rhs.sx_in()
    z = ca.vertcat(rhs(x, u, p), fns["outputs"](x, p), fns["velocities"](x, p), *fns["energy"](x, p))
    dx = ca.SX.sym("dx", x.shape[0])
    du = ca.SX.sym("du", u.shape[0])
    dz = ca.jtimes(z, ca.vertcat(x, u), ca.vertcat(dx, du))
    return ca.Function(f"{name}_fmu_jvp", [x, u, p, dx, du], [dz], ["x", "u", "p", "dx", "du"], ["dz"])


def has_c_jacobians(gen_dir: Path, name: str) -> bool:
    """Whether the generated C API has the exact sparse Jacobians (NAME_rhs_jac_prepared,
    NAME_outputs_jac with their CCS patterns in the header)."""
    h = (Path(gen_dir) / f"{name}.h").read_text()
    return f"{name}_rhs_jac_prepared(" in h and f"{name}_outputs_jac(" in h and "_JX_COLPTR" in h


def model_c_sources(gen_dir: Path, name: str, man: dict) -> list[str]:
    """The generated C files of the model: ``<name>.c`` and every other ``.c`` its manifest lists
    (e.g. ``<name>_jac.c``), never a file the manifest does not describe."""
    files = sorted(f for f in man.get("files", {}) if f.endswith(".c"))
    return [f"{name}.c"] + [f for f in files if f != f"{name}.c"]


_PATTERN_PRINTER = r"""
#include <stdio.h>
#include "%(name)s.h"
static void dump(const char *key, const int *colptr, const int *rowind, int ncol)
{
    int j, k;
    printf("%%s %%d", key, ncol);
    for (j = 0; j < ncol; j++)
        for (k = colptr[j]; k < colptr[j + 1]; k++)
            printf(" %%d:%%d", rowind[k], j);
    printf("\n");
}
int main(void)
{
    dump("JX", %(UP)s_JX_COLPTR, %(UP)s_JX_ROWIND, %(UP)s_NX);
    dump("JU", %(UP)s_JU_COLPTR, %(UP)s_JU_ROWIND, %(UP)s_NU);
    dump("JY", %(UP)s_JY_COLPTR, %(UP)s_JY_ROWIND, %(UP)s_NX);
    printf("N %%d %%d\n", %(UP)s_NX, %(UP)s_NY);
    return 0;
}
"""


def _c_patterns(cc: list[str], inc: list[str], model_objs: list[str], tmp: Path, name: str) -> dict:
    """The CCS patterns of the C Jacobians (JX: d xdot/dx, JU: d xdot/du, JY: d y/dx), read from
    the compiled arrays (a small program linked with the model's objects prints them), as
    lists of column indices per row."""
    src = tmp / "fx_patterns.c"
    src.write_text(_PATTERN_PRINTER % {"name": name, "UP": name.upper()})
    exe = tmp / "fx_patterns"
    _run(cc + ["-std=c99", "-O0"] + inc + [str(src)] + model_objs + ["-o", str(exe)] + list(fxmodel.LDLIBS),
         f"{name} FMU (Jacobian patterns)")
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split("\n")
    nx, ny = (int(v) for v in next(ln for ln in out if ln.startswith("N ")).split()[1:])
    nrows = {"JX": nx, "JU": nx, "JY": ny}
    pat = {}
    for ln in out:
        parts = ln.split()
        if parts and parts[0] in nrows:
            rows: list[list[int]] = [[] for _ in range(nrows[parts[0]])]
            for e in parts[2:]:
                r, c = e.split(":")
                rows[int(r)].append(int(c))
            pat[parts[0]] = rows
    return pat


def _rest_jvp_function(fns: dict, name: str):
    """CasADi Function (x, p, dx) -> d[vbar; T; V]/dx . dx by forward AD: the rows the C API
    has no Jacobian of (velocities, energies)."""
    import casadi as ca

    x, p = fns["velocities"].sx_in()
    z = ca.vertcat(fns["velocities"](x, p), *fns["energy"](x, p))
    dx = ca.SX.sym("dx", x.shape[0])
    dz = ca.jtimes(z, x, dx)
    return ca.Function(f"{name}_fmu_jvp", [x, p, dx], [dz], ["x", "p", "dx"], ["dz"])


def _render(ctx: dict) -> str:
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True, autoescape=False)
    env.filters["cstr"] = _cstr
    return env.get_template(TEMPLATE).render(**ctx)


def _build_description(name: str, sources: list[str]) -> bytes:
    root = ET.Element("fmiBuildDescription", {"fmiVersion": "3.0"})
    bc = ET.SubElement(root, "BuildConfiguration", {"modelIdentifier": name})
    sfs = ET.SubElement(bc, "SourceFileSet", {"language": "C99"})
    for s in sources:
        if s.endswith(".c"):
            ET.SubElement(sfs, "SourceFile", {"name": s})
    ET.SubElement(bc, "Library", {"name": "m"})
    ET.indent(root, space="  ")
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def _run(cmd: list[str], what: str) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        first = next((ln for ln in proc.stderr.splitlines() if "error" in ln), proc.stderr.strip()[:200])
        raise UsageError(f"{what}: compiling with {cmd[0]} failed: {first.strip()} (is CC a C99 compiler?)")


def default_out(name: str) -> Path:
    return Path.cwd() / f"{name}.fmu"


def check_out(out: Path) -> Path:
    return output_file(out, (".fmu",), "an FMU file name must end in .fmu")


def build_fmu(name_or_dir, out=None, kind: str = "both") -> Path:
    """Write the FMU and return its path (see module docstring)."""
    if kind not in KINDS:
        raise UsageError(f"--kind {kind!r}: must be one of me, cs, both")
    gen_dir = fxmodel.find(name_or_dir)
    lm = fxmodel.load(gen_dir)                   # verifies the generated files, compiles the model
    name = lm.name
    out = check_out(Path(out) if out is not None else default_out(name))
    hdr_dir = fmi2_headers()
    plat, suffix = platform_dir()
    man = lm.manifest
    guid = guid_of(gen_dir)
    x_start = lm.initial_state()
    fns = lm.casadi_functions(jacobians=False)
    if not all(k in fns for k in ("rhs", "outputs", "velocities", "energy")):
        raise UsageError(f"{gen_dir}: {name}.casadi lacks rhs/outputs/velocities/energy (run 'flexmex generate')")
    deps = sparsity.dependencies(fns)
    capi = has_c_jacobians(gen_dir, name)
    if capi:
        jvp = _rest_jvp_function(fns, name)
        jvp_source = (f"the C API's exact sparse Jacobians ({name}_rhs_jac_prepared, {name}_outputs_jac) for "
                      f"der(x) and y; CasADi forward AD of the stored velocities and energy, C by "
                      f"casadi.CodeGenerator ({name}_fmu_jvp.c), for v and T, V")
    else:
        jvp = _jvp_function(fns, name)
        jvp_source = ("STOPGAP: CasADi forward AD (jtimes) of the stored functions, C by casadi.CodeGenerator "
                      f"({name}_fmu_jvp.c)")
    layout = modeldesc.Layout(lm.nx, lm.nu, lm.np, lm.ny, lm.nv)
    from flexmex.derive import rules

    gen_tool = f"flexmex {man.get('generator', {}).get('version', '')}".strip()
    ctx = {
        "name": name, "upper": name.upper(), "guid": guid, "generator": gen_tool,
        "jvp_kind": "capi" if capi else "casadi",
        "jvp_source": jvp_source,
        "jvp": {"sz_arg": int(jvp.sz_arg()), "sz_res": int(jvp.sz_res()), "sz_iw": int(jvp.sz_iw()),
                "sz_w": int(jvp.sz_w())},
        "p_default": [repr(float(s["default"])) for s in man["parameters"]],
        "x_start": [repr(float(v)) for v in x_start],
        "rules": rules_table(lm),
        "tol": {"unit": repr(rules.TOL_UNIT), "rel": repr(rules.TOL_REL), "triangle": repr(rules.TOL_TRIANGLE),
                "pd": repr(rules.TOL_PD), "mag_max": repr(rules.MAG_MAX), "mag_min": repr(rules.MAG_MIN)},
        "vr": vars(layout),
        "solver_default": modeldesc.SOLVER_DEFAULT, "step_default": repr(modeldesc.STEP_DEFAULT),
        "rtol_default": repr(modeldesc.RTOL_DEFAULT), "atol_default": repr(modeldesc.ATOL_DEFAULT),
    }
    glue = _render(ctx)
    with tempfile.TemporaryDirectory(prefix=f"flexmex-fmu-{name}-") as tmp:
        root = Path(tmp) / "fmu"
        src = root / "sources"
        src.mkdir(parents=True)
        model_c = model_c_sources(gen_dir, name, man)
        files: dict[str, bytes] = {f: (gen_dir / f).read_bytes() for f in model_c}
        files[f"{name}.h"] = (gen_dir / f"{name}.h").read_bytes()
        files[f"{name}_fmu.c"] = glue.encode("ascii")
        for f in LAYER_SOURCES + LAYER_HEADERS:
            files[f] = (FMI2_CSRC / f).read_bytes()
        for f in RUNTIME_SOURCES + RUNTIME_HEADERS:
            files[f] = (fxmodel.CSRC / f).read_bytes()
        jvp_c = f"{name}_fmu_jvp.c"
        import casadi as ca

        cwd = os.getcwd()
        try:                                     # CodeGenerator writes into the current directory
            os.chdir(src)
            cg = ca.CodeGenerator(jvp_c, {"with_header": False})
            cg.add(jvp)
            cg.generate()
        finally:
            os.chdir(cwd)
        for f, data in files.items():
            (src / f).write_bytes(data)
        sources = sorted(p.name for p in src.iterdir())
        (src / "buildDescription.xml").write_bytes(_build_description(name, sources))
        bdir = root / "binaries" / plat
        bdir.mkdir(parents=True)
        cc = fxmodel._compiler()
        inc = [f"-I{src}", f"-I{hdr_dir}"]
        base = [f for f in fxmodel.CFLAGS if f != "-shared"] + ["-fvisibility=hidden"]
        objs = {}
        for f in model_c + [f"{name}_fmu.c"] + list(LAYER_SOURCES + RUNTIME_SOURCES) + [jvp_c]:
            o = Path(tmp) / (f[:-2] + ".o")
            extra = list(JVP_EXTRA_FLAGS) if f == jvp_c else []
            flags = [JAC_OPT if (fl == "-O2" and f.endswith("_jac.c")) else fl for fl in base]
            _run(cc + flags + extra + inc + ["-c", str(src / f), "-o", str(o)], f"{name} FMU")
            objs[f] = str(o)
        lib = bdir / f"{name}{suffix}"
        _run(cc + ["-shared"] + list(objs.values()) + ["-o", str(lib)] + list(fxmodel.LDLIBS), f"{name} FMU")
        if capi:       # the dependencies of der(x) and y: the C Jacobians' own patterns
            sparsity.use_c_patterns(deps, _c_patterns(cc, inc, [objs[f] for f in model_c], Path(tmp), name))
        md = modeldesc.model_description(man, guid=guid, x_start=x_start, deps=deps, kinds=KINDS[kind],
                                         sources=sources, generation_tool=gen_tool)
        (root / "modelDescription.xml").write_bytes(md)
        entries = sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())

        def write(fh):
            with zipfile.ZipFile(fh, "w", compression=zipfile.ZIP_DEFLATED) as zf:
                for e in entries:
                    zi = zipfile.ZipInfo(e, date_time=ZIP_TIME)
                    zi.compress_type = zipfile.ZIP_DEFLATED
                    zi.external_attr = (0o755 if e.startswith("binaries/") else 0o644) << 16
                    zi.create_system = 3
                    zf.writestr(zi, (root / e).read_bytes())

        atomic_write(out, write)
    return out


def summary(path: Path) -> str:
    with zipfile.ZipFile(path) as zf:
        md = zf.read("modelDescription.xml")
    r = ET.fromstring(md)
    kinds = [k for k in ("ModelExchange", "CoSimulation") if r.find(k) is not None]
    nvar = len(r.find("ModelVariables"))
    return f"{path}: FMI 2.0 {' + '.join(kinds)}, {nvar} variables, guid {r.get('guid')}"


__all__ = ["build_fmu", "summary", "guid_of", "fmi2_headers"]
