"""FMI 2.0 FMUs (issue 9 sec. 2): ``flexmex fmu`` builds an FMU that FMPy validates, simulates
(Model Exchange with CVode, Co-Simulation with the runtime's DP5 and RK4) in agreement with the
CasADi functions integrated at tight tolerance, whose directional derivatives are CasADi's
Jacobian, whose state round-trips bit for bit, and that refuses a bad parameter with fmi2Error
and a logger message naming it.

The FMUs of smallsat_cmg and hubble are built once per module through the CLI (the compile
is most of this file's run time)."""
from __future__ import annotations

import ctypes
import json
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Model, FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from flexmex.runtime import cli  # noqa: E402
from flexmex.runtime.fmu import modeldesc  # noqa: E402
from flexmex.runtime.fmu.build import guid_of  # noqa: E402
from flexmex.runtime.model import find, load  # noqa: E402

MODELS = ("smallsat_cmg", "hubble")
T_FINAL = 2.0
DT_OUT = 0.1
#: agreement of the FMU runs with the reference, relative to each variable's largest value
#: (issue 9: 1e-8; observed: ME/CVode 7.5e-11 (hubble, nu_5_2), CS DP5 1.7e-11, CS RK4 4.1e-11)
REL_SIM = 1e-8


# ----------------------------------------------------------------------------- fixtures

class Built:
    def __init__(self, name, path, unzip):
        self.name, self.path, self.unzip = name, path, unzip
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.lm = load(name)
        self.fns = self.lm.casadi_functions(jacobians=False)
        lm = self.lm
        ng = len(lm.gimballed)
        self.x0 = lm.initial_state(omega=(0.01, -0.02, 0.015), delta_dot=[0.02 * (-1) ** k for k in range(ng)],
                                   mu=0.01 * np.ones(sum(lm.modes)))
        u = np.zeros(lm.nu)
        u[:3] = [0.01, 0.0, -0.005]
        for i, n in enumerate(lm.inputs):
            if n.startswith("g_g"):
                u[i] = 1e-3 * (i % 3 - 1)
        self.u = u
        self._ref = None

    def vrs(self, prefix, names):
        return [self.vr[f"{prefix}{n}"] for n in names]

    def start_values(self):
        sv = {f"x.{n}": float(v) for n, v in zip(self.lm.states, self.x0)}
        sv.update({f"u.{n}": float(v) for n, v in zip(self.lm.inputs, self.u)})
        return sv

    def reference(self):
        """The stored CasADi rhs integrated by scipy's DOP853 at rtol 1e-13 (the yardstick)."""
        if self._ref is None:
            rhs, p, u = self.fns["rhs"], self.lm.default_params, self.u
            tt = np.linspace(0.0, T_FINAL, int(round(T_FINAL / DT_OUT)) + 1)
            sol = solve_ivp(lambda t, x: np.array(rhs(x, u, p)).ravel(), (0.0, T_FINAL), self.x0,
                            method="DOP853", rtol=1e-13, atol=1e-15, t_eval=tt)
            assert sol.success
            self._ref = (tt, sol.y.T)
        return self._ref

    def instance(self, kind, log):
        """An FMPy FMU2Model / FMU2Slave with a logger that appends (status, message) to log."""
        cls = FMU2Model if kind == "me" else FMU2Slave
        fmu = cls(guid=self.md.guid, unzipDirectory=str(self.unzip), modelIdentifier=self.name, instanceName="t")

        def logger(env, name, status, category, message):
            log.append((status, message.decode()))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = defaultCallbacks.allocateMemory
        cb.freeMemory = defaultCallbacks.freeMemory
        fmu._test_callbacks = cb                  # keep the callbacks alive
        fmu.instantiate(callbacks=cb)
        fmu.setupExperiment(startTime=0.0)
        return fmu


_BUILT: dict[str, Built] = {}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    def get(name):
        if name not in _BUILT:
            d = tmp_path_factory.mktemp(f"fmu-{name}")
            path = d / f"{name}.fmu"
            assert cli.main(["fmu", name, "--out", str(path)]) == 0
            _BUILT[name] = Built(name, path, extract(str(path), str(d / "unzip")))
        return _BUILT[name]
    yield get
    _BUILT.clear()


# ----------------------------------------------------------------------------- the file

@pytest.mark.parametrize("name", MODELS)
def test_fmu_validates_and_describes_the_model(built, name):
    b = built(name)
    assert validate_fmu(str(b.path)) == []
    with zipfile.ZipFile(b.path) as zf:
        names = set(zf.namelist())
        root = ET.fromstring(zf.read("modelDescription.xml"))
    assert {f"binaries/linux64/{name}.so", f"sources/{name}.c", f"sources/{name}.h", f"sources/{name}_fmu.c",
            "sources/fxfmu.c", "sources/buildDescription.xml", "modelDescription.xml"} <= names
    assert not any(n.endswith("fmi2Functions.h") for n in names)     # the importer's headers, not ours
    from fmpy.model_description import read_build_description

    build = read_build_description(str(b.path), validate=True)     # FMI's buildDescription schema
    assert build[0].modelIdentifier == name and f"{name}.c" in build[0].sourceFileSets[0].sourceFiles
    assert root.get("guid") == guid_of(b.lm.dir)
    with zipfile.ZipFile(b.path) as zf:                 # the C API's exact Jacobians, where the C has them
        glue = zf.read(f"sources/{name}_fmu.c").decode()
    if f"{name}_rhs_jac_prepared(" in (b.lm.dir / f"{name}.h").read_text():
        assert f"{name}_rhs_jac_prepared(x, u, pd, Jx, Ju, work)" in glue and f"sources/{name}_jac.c" in names
    for k in ("ModelExchange", "CoSimulation"):
        el = root.find(k)
        assert el.get("providesDirectionalDerivative") == "true"
        assert el.get("canGetAndSetFMUstate") == "true" and el.get("canSerializeFMUstate") == "true"
    man = b.lm.manifest
    md = b.md
    var = {v.name: v for v in md.modelVariables}
    for prm in man["parameters"]:
        v = var[f"p.{prm['name']}"]
        assert (v.causality, v.variability) == ("parameter", "tunable")
        assert float(v.start) == prm["default"] and v.unit == prm["unit"]
        assert v.description == prm["meaning"]
    assert len(md.derivatives) == b.lm.nx
    assert [d.variable.derivative.name for d in md.derivatives] == [f"x.{n}" for n in b.lm.states]
    assert [v.name for v in md.modelVariables if v.causality == "input"] == [f"u.{n}" for n in b.lm.inputs]
    outs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outs == ([f"y.{n}" for n in b.lm.output_names] + [f"v.{n}" for n in b.lm.velocity_names] + ["T", "V"])
    units = {u.name for u in md.unitDefinitions}
    assert {"N m s", "rad/s", "kg m^2", "J"} <= units


@pytest.mark.parametrize("name", MODELS)
def test_model_structure_is_the_real_sparsity(built, name):
    """Dependencies are the Jacobians' pattern (here recomputed by casadi.jacobian of the stored
    expressions, another route than the builder's jac_sparsity), not 'everything'."""
    import casadi as ca

    b = built(name)
    lm, fns = b.lm, b.fns
    x, u, p = fns["rhs"].sx_in()
    Jx = ca.jacobian(fns["rhs"](x, u, p), x).sparsity()
    Ju = ca.jacobian(fns["rhs"](x, u, p), u).sparsity()
    idx = {v.name: k + 1 for k, v in enumerate(b.md.modelVariables)}
    xs = [idx[f"x.{n}"] for n in lm.states]
    us = [idx[f"u.{n}"] for n in lm.inputs]
    total = 0
    for i, d in enumerate(b.md.derivatives):
        got = {idx[v.name] for v in d.dependencies}
        want = {xs[c] for r, c in zip(*Jx.get_triplet()) if r == i} | {us[c] for r, c in zip(*Ju.get_triplet()) if r == i}
        assert got == want, lm.states[i]
        total += len(got)
    assert total < 0.8 * lm.nx * (lm.nx + lm.nu)
    # the quaternion rate does not depend on its own component; the strain energy only on nu
    q0 = lm.states.index("q_0")
    assert idx["x.q_0"] not in {idx[v.name] for v in b.md.derivatives[q0].dependencies}
    vdeps = next(o for o in b.md.outputs if o.variable.name == "V").dependencies
    assert {v.name for v in vdeps} == {f"x.{n}" for n in lm.states if n.startswith("nu_")}


def test_cli_bad_input_is_one_line(tmp_path, capsys):
    assert cli.main(["fmu", "no_such_model", "--out", str(tmp_path / "a.fmu")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("flexmex: error: ") and "no_such_model" in err[0]
    assert cli.main(["fmu", "smallsat_cmg", "--out", str(tmp_path / "a.zip")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out" in err[0] and ".fmu" in err[0]
    assert list(tmp_path.iterdir()) == []


def test_xml_strings_are_escaped(tmp_path):
    """Every string goes through the XML writer: & < > " in a description survive a parse."""
    man = json.loads((find("smallsat_mw") / "manifest.json").read_text())     # no compile
    nasty = 'a & b < c > d "e" \'f\''
    man["spacecraft"]["description"] = nasty
    man["parameters"][0]["meaning"] = nasty
    man["states"][0]["meaning"] = nasty + " <state>"
    nx, nu = man["dimensions"]["nx"], man["dimensions"]["nu"]
    nout = man["dimensions"]["ny"] + man["dimensions"]["nv"] + 2
    deps = {"outputs": [[]] * nout, "derivatives": [([], [])] * nx,
            "initial_outputs": [([], [])] * nout, "initial_derivatives": [([], [], [])] * nx}
    xml = modeldesc.model_description(man, guid="{g&<>}", x_start=np.zeros(nx), deps=deps, kinds=("me", "cs"),
                                      sources=["a.c"], generation_tool='flexmex "x" & <y>')
    assert b"&amp;" in xml and b"&lt;" in xml and nasty.encode() not in xml
    root = ET.fromstring(xml)
    assert root.get("description") == nasty and root.get("guid") == "{g&<>}"
    assert root.get("generationTool") == 'flexmex "x" & <y>'
    sv = root.find("ModelVariables")
    assert sv[0].get("description") == nasty + " <state>"
    assert sv[2 * nx + nu].get("description") == nasty
    (tmp_path / "modelDescription.xml").write_bytes(xml)
    read_model_description(str(tmp_path / "modelDescription.xml"), validate=True)   # the FMI 2.0 schema


# ----------------------------------------------------------------------------- simulation

def _compare(b, res, label):
    tt, X = b.reference()
    t = np.asarray(res["time"])
    rows = [int(np.argmin(np.abs(t - s))) for s in tt]
    assert np.max(np.abs(t[rows] - tt)) < 1e-9
    got = np.array([res[f"x.{n}"] for n in b.lm.states]).T[rows]
    scale = np.abs(X).max(axis=0)
    rel = np.abs(got - X).max(axis=0) / np.where(scale > 0, scale, 1.0)
    k = int(np.argmax(rel))
    assert rel[k] < REL_SIM, f"{label}: state {b.lm.states[k]} off by {rel[k]:.3g} relative"
    # outputs, velocities and energies against the stored CasADi functions at the reference states
    p = b.lm.default_params
    Y = np.array([np.concatenate([np.array(b.fns["outputs"](x, p)).ravel(), np.array(b.fns["velocities"](x, p)).ravel(),
                                  np.array([float(e) for e in b.fns["energy"](x, p)])]) for x in X])
    names = ([f"y.{n}" for n in b.lm.output_names] + [f"v.{n}" for n in b.lm.velocity_names] + ["T", "V"])
    got = np.array([res[n] for n in names]).T[rows]
    scale = np.abs(Y).max(axis=0)
    rel = np.abs(got - Y).max(axis=0) / np.where(scale > 0, scale, 1.0)
    k = int(np.argmax(rel))
    assert rel[k] < REL_SIM, f"{label}: output {names[k]} off by {rel[k]:.3g} relative"
    return float(rel.max())


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("how", ["me-cvode", "cs-dp5", "cs-rk4"])
def test_simulation_agrees_with_casadi(built, name, how):
    b = built(name)
    outs = [f"x.{n}" for n in b.lm.states] + [v.name for v in b.md.modelVariables if v.causality == "output"]
    sv = b.start_values()
    if how == "me-cvode":
        kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-15)
    elif how == "cs-dp5":
        kw = dict(fmi_type="CoSimulation")
        sv.update({"fmu_solver": 1, "fmu_rtol": 1e-12, "fmu_atol": 1e-14})
    else:
        kw = dict(fmi_type="CoSimulation")
        sv.update({"fmu_solver": 0, "fmu_step": 2.5e-4})
    res = simulate_fmu(str(b.path), stop_time=T_FINAL, output_interval=DT_OUT, start_values=sv, output=outs, **kw)
    _compare(b, res, f"{name} {how}")


def test_broken_fmu_fails_the_comparison(built):
    """The comparison can fail: the same run with a perturbed parameter is far off."""
    b = built("smallsat_cmg")
    outs = [f"x.{n}" for n in b.lm.states] + [v.name for v in b.md.modelVariables if v.causality == "output"]
    sv = b.start_values()
    sv.update({"fmu_solver": 1, "fmu_rtol": 1e-12, "fmu_atol": 1e-14, "p.EI_1": b.lm.param("EI_1") * (1 + 1e-6)})
    res = simulate_fmu(str(b.path), fmi_type="CoSimulation", stop_time=T_FINAL, output_interval=DT_OUT,
                       start_values=sv, output=outs)
    with pytest.raises(AssertionError):
        _compare(b, res, "perturbed")


def test_parameters_set_between_steps_are_honoured(built):
    b = built("smallsat_cmg")
    lm = b.lm
    log: list = []
    fmu = b.instance("cs", log)
    fmu.setReal(b.vrs("x.", lm.states), list(b.x0))
    fmu.setReal(b.vrs("u.", lm.inputs), list(b.u))
    fmu.setReal([b.vr["fmu_rtol"], b.vr["fmu_atol"]], [1e-12, 1e-14])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.5)
    x1 = np.array(fmu.getReal(b.vrs("x.", lm.states)))
    p = lm.default_params.copy()
    k = lm.param_index("I_zz")
    p[k] *= 1.5
    fmu.setReal([b.vr["p.I_zz"]], [p[k]])
    xdot = np.array(fmu.getReal(b.vrs("der(x.", [n + ")" for n in lm.states])))
    want = np.array(b.fns["rhs"](x1, b.u, p)).ravel()
    assert np.max(np.abs(xdot - want)) <= 1e-12 * np.max(np.abs(want))
    fmu.doStep(0.5, 0.5)
    x2 = np.array(fmu.getReal(b.vrs("x.", lm.states)))
    sol = solve_ivp(lambda t, x: np.array(b.fns["rhs"](x, b.u, p)).ravel(), (0.5, 1.0), x1, method="DOP853",
                    rtol=1e-13, atol=1e-15)
    ref = sol.y[:, -1]
    scale = np.maximum(np.abs(ref), 1e-12)
    old = solve_ivp(lambda t, x: np.array(b.fns["rhs"](x, b.u, lm.default_params)).ravel(), (0.5, 1.0), x1,
                    method="DOP853", rtol=1e-13, atol=1e-15).y[:, -1]
    assert np.max(np.abs(x2 - ref) / np.abs(ref).max()) < 1e-9
    assert np.max(np.abs(old - ref) / np.abs(ref).max()) > 1e-6         # the change matters
    assert scale.size == lm.nx
    fmu.terminate()
    fmu.freeInstance()


# ----------------------------------------------------------------------------- derivatives

def _casadi_jacobian(b, x, u, p):
    import casadi as ca

    fns = b.fns
    xs, us, ps = fns["rhs"].sx_in()
    z = ca.vertcat(fns["rhs"](xs, us, ps), fns["outputs"](xs, ps), fns["velocities"](xs, ps), *fns["energy"](xs, ps))
    J = ca.Function("J", [xs, us, ps], [ca.jacobian(z, ca.vertcat(xs, us))])
    return np.array(J(x, u, p))


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("kind", ["me", "cs"])
def test_directional_derivatives_are_the_exact_jacobian(built, name, kind):
    b = built(name)
    lm = b.lm
    log: list = []
    fmu = b.instance(kind, log)
    fmu.setReal(b.vrs("x.", lm.states), list(b.x0))
    fmu.setReal(b.vrs("u.", lm.inputs), list(b.u))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    unknowns = b.vrs("der(x.", [n + ")" for n in lm.states]) + \
        [v.valueReference for v in b.md.modelVariables if v.causality == "output"]
    knowns = b.vrs("x.", lm.states) + b.vrs("u.", lm.inputs)
    J = np.array([fmu.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
    Jc = _casadi_jacobian(b, b.x0, b.u, lm.default_params)
    row = np.maximum(np.abs(Jc).max(axis=1, keepdims=True), 1e-300)
    assert np.max(np.abs(J - Jc) / row) < 1e-12
    # a seed combining several knowns is the same linear combination
    w = np.linspace(-1.0, 1.0, len(knowns))
    comb = np.array(fmu.getDirectionalDerivative(unknowns, knowns, list(w)))
    assert np.max(np.abs(comb - J @ w) / np.maximum(np.abs(J @ w).max(), 1e-300)) < 1e-12
    # the non-zeros lie inside the declared dependencies
    idx = {v.name: k + 1 for k, v in enumerate(b.md.modelVariables)}
    kidx = [idx[f"x.{n}"] for n in lm.states] + [idx[f"u.{n}"] for n in lm.inputs]
    structure = [{idx[v.name] for v in d.dependencies} for d in b.md.derivatives]
    for i in range(lm.nx):
        nz = {kidx[j] for j in np.nonzero(J[i])[0]}
        assert nz <= structure[i]
    if kind == "me":                         # central differences of the FMU's own evaluations
        fmu.enterContinuousTimeMode()
        nu_ = lm.nu
        nz_ = len(unknowns) - lm.nx

        def evaluate(x, u):
            fmu.setContinuousStates((ctypes.c_double * lm.nx)(*x), lm.nx)
            fmu.setReal(b.vrs("u.", lm.inputs), list(u))
            dx = (ctypes.c_double * lm.nx)()
            fmu.getDerivatives(dx, lm.nx)
            return np.concatenate([np.array(dx), fmu.getReal(unknowns[lm.nx:])])

        Jfd = np.zeros_like(J)
        v0 = np.concatenate([b.x0, b.u])
        for j in range(lm.nx + nu_):          # the 5-point central difference: error O(h^4), so h
            # can be large enough that the rounding of |f| (T of the CMG rotors) is small
            h = 1e-2 * max(abs(v0[j]), 1.0)
            f = []
            for k in (2, 1, -1, -2):
                v = v0.copy()
                v[j] += k * h
                f.append(evaluate(v[:lm.nx], v[lm.nx:]))
            Jfd[:, j] = (-f[0] + 8 * f[1] - 8 * f[2] + f[3]) / (12 * h)
        assert Jfd.shape[0] == lm.nx + nz_
        # relative to each row's largest entry (observed <= 5.4e-9: hubble, smallsat_cmg); a row that is zero
        # (e.g. J_xx of a cluster whose inertia does not change) holds only the differences' rounding,
        # ~eps |f| / h (observed <= 0.3 of it; bound 1000 of it)
        nonzero = np.abs(Jc).max(axis=1) > 0
        err = np.abs(J - Jfd)[nonzero] / row[nonzero]
        assert err.max() < 1e-6
        f0 = np.abs(evaluate(b.x0, b.u))[~nonzero]
        hmin = 1e-2 * np.maximum(np.abs(v0), 1.0).min()
        assert np.all(np.abs(Jfd[~nonzero]) <= 1000 * np.finfo(float).eps * np.maximum(f0, 1.0)[:, None] / hmin)
    fmu.terminate()
    fmu.freeInstance()
    assert not [m for s, m in log if s >= 3]


# ----------------------------------------------------------------------------- state, rules

@pytest.mark.parametrize("kind", ["me", "cs"])
def test_fmu_state_round_trips_bit_for_bit(built, kind):
    b = built("smallsat_cmg")
    lm = b.lm
    log: list = []
    fmu = b.instance(kind, log)
    fmu.setReal(b.vrs("x.", lm.states), list(b.x0))
    fmu.setReal(b.vrs("u.", lm.inputs), list(b.u))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    allvr = [v.valueReference for v in b.md.modelVariables if v.type == "Real"]

    def advance(t):
        if kind == "cs":
            for _ in range(3):
                fmu.doStep(t, 0.1)
                t += 0.1
        else:
            fmu.enterContinuousTimeMode()
            x = np.array(fmu.getReal(b.vrs("x.", lm.states)))
            for _ in range(3):                     # explicit Euler through the FMU
                dx = (ctypes.c_double * lm.nx)()
                fmu.getDerivatives(dx, lm.nx)
                x = x + 0.01 * np.array(dx)
                t += 0.01
                fmu.setTime(t)
                fmu.setContinuousStates((ctypes.c_double * lm.nx)(*x), lm.nx)
            fmu.enterEventMode()
        return t

    t = advance(0.0)
    before = np.array(fmu.getReal(allvr))
    st = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(st)
    t_end = advance(t)
    after1 = np.array(fmu.getReal(allvr))
    fmu.setFMUstate(st)
    assert np.array_equal(np.array(fmu.getReal(allvr)).view(np.uint64), before.view(np.uint64))
    st2 = fmu.deSerializeFMUstate(blob)
    assert fmu.serializeFMUstate(st2) == blob
    fmu.setFMUstate(st2)
    assert advance(t) == t_end
    after2 = np.array(fmu.getReal(allvr))
    assert np.array_equal(after1.view(np.uint64), after2.view(np.uint64))
    assert not np.array_equal(after1, before)
    fmu.freeFMUstate(st)
    fmu.freeFMUstate(st2)
    with pytest.raises(FMICallException):                # a blob of another size is refused
        fmu.deSerializeFMUstate(blob[:-8])
    assert any("fmi2DeSerializeFMUstate" in m for s, m in log if s == 3)
    fmu.freeInstance()


def _errors(log):
    return [m for s, m in log if s == 3]


def test_bad_parameter_is_fmi2error_naming_it(built):
    b = built("smallsat_cmg")
    log: list = []
    fmu = b.instance("me", log)
    fmu.setReal([b.vr["p.m"]], [-1.0])
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException, match="status 3"):
        fmu.exitInitializationMode()
    assert len(_errors(log)) == 1 and "fmi2ExitInitializationMode" in _errors(log)[0]
    assert "parameter m: hub mass must be positive" in _errors(log)[0]
    fmu.freeInstance()

    # after initialization: the mass-centre rule, checked at the next step
    log.clear()
    fmu = b.instance("cs", log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.1)
    fmu.setReal([b.vr["p.c_x"]], [100.0 * b.lm.param("m")])
    with pytest.raises(FMICallException, match="status 3"):
        fmu.doStep(0.1, 0.1)
    msg = _errors(log)[0]
    assert msg.startswith("fmi2DoStep: parameter c_x..c_z:") and "mass centre" in msg
    with pytest.raises(FMICallException):                 # the instance is in the error state now
        fmu.doStep(0.1, 0.1)
    assert "not allowed in state 'error'" in _errors(log)[-1]
    fmu.freeInstance()

    # a gimbal axis that is not a unit vector, a negative rotor inertia
    for pname, value, where in (("a_g_2_x", 0.5, "a_g_2"), ("I_tw_3", -1.0, "I_tw_3"), ("EI_2", 0.0, "EI_2")):
        log.clear()
        fmu = b.instance("cs", log)
        fmu.setReal([b.vr[f"p.{pname}"]], [value])
        fmu.enterInitializationMode()
        with pytest.raises(FMICallException):
            fmu.exitInitializationMode()
        assert f"parameter {where}:" in _errors(log)[0], _errors(log)
        fmu.freeInstance()


def test_state_machine_refuses_calls_out_of_order(built):
    b = built("smallsat_cmg")
    log: list = []
    fmu = b.instance("cs", log)
    with pytest.raises(FMICallException):
        fmu.doStep(0.0, 0.1)
    assert "fmi2DoStep: not allowed in state 'instantiated'" in _errors(log)[0]
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setReal([b.vr["x.h_x"]], [1.0])
    assert "x.h_x" not in _errors(log)[-1] and "h_x" in _errors(log)[-1]
    with pytest.raises(FMICallException):
        fmu.setReal([b.vr["T"]], [1.0])
    fmu.doStep(0.0, 0.1)
    fmu.terminate()
    fmu.freeInstance()
