"""The FMI 2.0 modelDescription.xml of a generated model.

One definition of the variables and their value references (:class:`Layout`): this module
writes them into the XML and into the model-specific C file (templates/fmu_model.c.j2, the
descriptor of runtime/csrc/fmi2/fxfmu.h), so the two cannot disagree.

Variables (structured names): the states ``x.<name>`` (continuous states, start = the state at
rest of the spacecraft file, seed eq. 209: pbar = p0 at zero velocities), their derivatives
``der(x.<name>)``, the inputs ``u.<name>`` (causality input), the parameters ``p.<name>``
(tunable, start = the spacecraft file's value), the outputs ``y.<name>`` (the manifest's
outputs), ``v.<name>`` (the velocities vbar, solving Phi vbar = pbar - p0, seed eq. 209), ``T``
and ``V`` (kinetic and strain energy), and the Co-Simulation solver settings ``fmu_solver``,
``fmu_step``, ``fmu_rtol``, ``fmu_atol``.  ``<ModelStructure>`` lists the dependencies from the
structural sparsity of the model's Jacobians (:mod:`flexmex.runtime.fmu.sparsity`).  Every string goes
through xml.etree, so it is escaped.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

#: SI base-unit exponents of the unit tokens the manifests use
_BASE = {
    "kg": {"kg": 1}, "m": {"m": 1}, "s": {"s": 1}, "rad": {"rad": 1},
    "N": {"kg": 1, "m": 1, "s": -2}, "J": {"kg": 1, "m": 2, "s": -2}, "W": {"kg": 1, "m": 2, "s": -3},
    "Hz": {"s": -1},
}

SOLVERS = {0: "rk4", 1: "dp5"}
SOLVER_DEFAULT = 1
STEP_DEFAULT = 1e-3          # s, the RK4 internal step
RTOL_DEFAULT = 1e-8
ATOL_DEFAULT = 1e-10


def unit_exponents(unit: str) -> dict[str, int] | None:
    """The SI base-unit exponents of a unit string such as ``kg m^2/s`` (None: not understood)."""
    unit = unit.strip()
    if unit in ("", "1"):
        return {}
    num, _, den = unit.partition("/")
    out: dict[str, int] = {}
    for part, sign in ((num, 1), (den, -1)):
        for tok in part.split():
            if tok == "1":
                continue
            mt = re.fullmatch(r"([A-Za-z]+)(?:\^(-?\d+))?", tok)
            if not mt or mt.group(1) not in _BASE:
                return None
            e = int(mt.group(2) or 1) * sign
            for b, k in _BASE[mt.group(1)].items():
                out[b] = out.get(b, 0) + k * e
    return {b: k for b, k in out.items() if k}


@dataclass
class Var:
    name: str
    vr: int
    description: str
    causality: str
    variability: str
    initial: str | None
    unit: str | None = None
    start: float | int | None = None
    derivative: int | None = None      # 1-based index of the state
    type: str = "Real"
    extra: dict = field(default_factory=dict)


class Layout:
    """Value references: Real x, der(x), u, p, y, vbar, T, V, fmu_step, fmu_rtol, fmu_atol,
    time; Integer fmu_solver = 0."""

    def __init__(self, nx: int, nu: int, np_: int, ny: int, nv: int):
        self.nx, self.nu, self.np, self.ny, self.nv = nx, nu, np_, ny, nv
        self.x = 0
        self.dx = self.x + nx
        self.u = self.dx + nx
        self.p = self.u + nu
        self.y = self.p + np_
        self.v = self.y + ny
        self.T = self.v + nv
        self.V = self.T + 1
        self.step = self.V + 1
        self.rtol = self.step + 1
        self.atol = self.rtol + 1
        self.time = self.atol + 1
        self.nreal = self.time + 1
        self.solver = 0


def variables(man: dict, x_start, lay: Layout) -> list[Var]:
    """The ScalarVariables in modelDescription order (index = position + 1)."""
    out: list[Var] = []
    states = man["states"]
    for i, s in enumerate(states):
        out.append(Var(f"x.{s['name']}", lay.x + i, s.get("meaning", ""), "local", "continuous", "exact",
                       s.get("unit"), float(x_start[i])))
    for i, s in enumerate(states):
        out.append(Var(f"der(x.{s['name']})", lay.dx + i, f"time derivative of {s['name']}", "local",
                       "continuous", "calculated", _der_unit(s.get("unit")), None, derivative=i + 1))
    for i, s in enumerate(man["inputs"]):
        out.append(Var(f"u.{s['name']}", lay.u + i, s.get("meaning", ""), "input", "continuous", None,
                       s.get("unit"), 0.0))
    for i, s in enumerate(man["parameters"]):
        out.append(Var(f"p.{s['name']}", lay.p + i, s.get("meaning", ""), "parameter", "tunable", "exact",
                       s.get("unit"), float(s["default"])))
    for i, s in enumerate(man["outputs"]):
        out.append(Var(f"y.{s['name']}", lay.y + i, s.get("meaning", ""), "output", "continuous", "calculated",
                       s.get("unit")))
    for i, s in enumerate(man["velocities"]):
        out.append(Var(f"v.{s['name']}", lay.v + i, s.get("meaning", ""), "output", "continuous", "calculated",
                       s.get("unit")))
    out.append(Var("T", lay.T, "kinetic energy", "output", "continuous", "calculated", "J"))
    out.append(Var("V", lay.V, "potential (strain) energy", "output", "continuous", "calculated", "J"))
    out.append(Var("fmu_step", lay.step, "Co-Simulation, fmu_solver = 0 (RK4): largest internal step; the "
                   "communication step is divided into equal steps no longer than this", "parameter", "tunable",
                   "exact", "s", STEP_DEFAULT))
    out.append(Var("fmu_rtol", lay.rtol, "Co-Simulation, fmu_solver = 1 (Dormand-Prince 5(4)): relative "
                   "tolerance", "parameter", "tunable", "exact", "1", RTOL_DEFAULT))
    out.append(Var("fmu_atol", lay.atol, "Co-Simulation, fmu_solver = 1 (Dormand-Prince 5(4)): absolute "
                   "tolerance", "parameter", "tunable", "exact", None, ATOL_DEFAULT))
    out.append(Var("time", lay.time, "simulation time", "independent", "continuous", None, "s"))
    out.append(Var("fmu_solver", lay.solver, "Co-Simulation integrator: 0 = RK4 at the internal step fmu_step, "
                   "1 = adaptive Dormand-Prince 5(4) at fmu_rtol, fmu_atol", "parameter", "tunable", "exact",
                   None, SOLVER_DEFAULT, type="Integer", extra={"min": "0", "max": "1"}))
    return out


def _der_unit(unit: str | None) -> str | None:
    """The unit of a time derivative: ``unit/s`` (an ``s`` of the numerator cancelled)."""
    if unit is None:
        return None
    if unit.strip() in ("", "1"):
        return "1/s"
    num, _, den = unit.partition("/")
    ntok = num.split()
    if "s" in ntok:
        ntok.remove("s")
        num = " ".join(ntok) or "1"
        return f"{num}/{den}" if den else num
    dtok = den.split()
    ns = 1 + sum(1 for t in dtok if t == "s") + sum(int(t[2:]) for t in dtok if t.startswith("s^"))
    rest = [t for t in dtok if t != "s" and not t.startswith("s^")]
    return f"{num.strip()}/{' '.join(rest + ['s' if ns == 1 else f's^{ns}'])}"


def _fmt(v: float) -> str:
    return repr(float(v))


def model_description(man: dict, *, guid: str, x_start, deps: dict, kinds: tuple[str, ...],
                      sources: list[str], generation_tool: str) -> bytes:
    """modelDescription.xml as bytes.  ``deps``: {'outputs': [[state indices 0-based], ...] for
    y, vbar, T, V; 'derivatives': [([x deps], [u deps]) per state]; 'initial_outputs' and
    'initial_derivatives': the same with the parameter dependencies added (see module doc)}."""
    d = man["dimensions"]
    lay = Layout(d["nx"], d["nu"], d["np"], d["ny"], d["nv"])
    vars_ = variables(man, x_start, lay)
    name = man["spacecraft"]["name"]
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0",
        "modelName": name,
        "guid": guid,
        "description": man["spacecraft"].get("description", ""),
        "generationTool": generation_tool,
        "variableNamingConvention": "structured",
        "numberOfEventIndicators": "0",
    })
    common = {"modelIdentifier": name, "providesDirectionalDerivative": "true",
              "canGetAndSetFMUstate": "true", "canSerializeFMUstate": "true",
              "canNotUseMemoryManagementFunctions": "false"}
    if "me" in kinds:
        me = ET.SubElement(root, "ModelExchange", dict(common))
        _sources(me, sources)
    if "cs" in kinds:
        cs = ET.SubElement(root, "CoSimulation", {
            **common, "canHandleVariableCommunicationStepSize": "true", "canInterpolateInputs": "false",
            "maxOutputDerivativeOrder": "0", "canRunAsynchronuously": "false"})
        _sources(cs, sources)
    units = sorted({v.unit for v in vars_ if v.unit})
    ud = ET.SubElement(root, "UnitDefinitions")
    for u in units:
        ue = ET.SubElement(ud, "Unit", {"name": u})
        exps = unit_exponents(u)
        if exps is not None:
            ET.SubElement(ue, "BaseUnit", {b: str(k) for b, k in sorted(exps.items())})
    lc = ET.SubElement(root, "LogCategories")
    ET.SubElement(lc, "Category", {"name": "logStatusError", "description": "errors: why a call failed"})
    ET.SubElement(lc, "Category", {"name": "logAll", "description": "every call (with fmi2SetDebugLogging on)"})
    ET.SubElement(root, "DefaultExperiment", {"startTime": "0", "stopTime": "10", "tolerance": _fmt(RTOL_DEFAULT)})
    mv = ET.SubElement(root, "ModelVariables")
    index = {}
    for k, v in enumerate(vars_, start=1):
        index[v.name] = k
        attrs = {"name": v.name, "valueReference": str(v.vr)}
        if v.description:
            attrs["description"] = v.description
        attrs["causality"] = v.causality
        attrs["variability"] = v.variability
        if v.initial:
            attrs["initial"] = v.initial
        sv = ET.SubElement(mv, "ScalarVariable", attrs)
        ta = dict(v.extra)
        if v.unit and v.type == "Real":
            ta["unit"] = v.unit
        if v.derivative is not None:
            ta["derivative"] = str(v.derivative)
        if v.start is not None:
            ta["start"] = _fmt(v.start) if v.type == "Real" else str(int(v.start))
        ET.SubElement(sv, v.type, ta)
    nx, nu, np_ = lay.nx, lay.nu, lay.np
    x_idx = [1 + i for i in range(nx)]                     # indices of the states
    u_idx = [1 + 2 * nx + i for i in range(nu)]
    p_idx = [1 + 2 * nx + nu + i for i in range(np_)]
    out_idx = [1 + 2 * nx + nu + np_ + i for i in range(lay.ny + lay.nv + 2)]
    dx_idx = [1 + nx + i for i in range(nx)]
    ms = ET.SubElement(root, "ModelStructure")
    oe = ET.SubElement(ms, "Outputs")
    for k, xs in zip(out_idx, deps["outputs"]):
        _unknown(oe, k, [x_idx[i] for i in xs])
    de = ET.SubElement(ms, "Derivatives")
    for k, (xs, us) in zip(dx_idx, deps["derivatives"]):
        _unknown(de, k, [x_idx[i] for i in xs] + [u_idx[i] for i in us])
    ie = ET.SubElement(ms, "InitialUnknowns")
    init = []
    for k, (xs, us, ps) in zip(dx_idx, deps["initial_derivatives"]):
        init.append((k, [x_idx[i] for i in xs] + [u_idx[i] for i in us] + [p_idx[i] for i in ps]))
    for k, (xs, ps) in zip(out_idx, deps["initial_outputs"]):
        init.append((k, [x_idx[i] for i in xs] + [p_idx[i] for i in ps]))
    for k, dl in sorted(init):
        _unknown(ie, k, dl)
    ET.indent(root, space="  ")
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def _sources(el, sources: list[str]) -> None:
    sf = ET.SubElement(el, "SourceFiles")
    for s in sources:
        if s.endswith(".c"):
            ET.SubElement(sf, "File", {"name": s})


def _unknown(parent, index: int, dep: list[int]) -> None:
    ET.SubElement(parent, "Unknown", {"index": str(index), "dependencies": " ".join(str(i) for i in sorted(set(dep)))})
