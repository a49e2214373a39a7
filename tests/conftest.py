"""Suite-wide test setup: how the tests are spread over pytest-xdist workers.

``bash scripts/test.sh`` (the README's test command) runs ``pytest -n auto --dist loadgroup``.
The hooks below make that parallel run do the work of a serial one, no more:

* ``-n auto`` is one worker per CPU this process may run on (``os.sched_getaffinity``; a
  container or ``taskset`` limit, not the machine's core count);
* every test carries an ``xdist_group``: by default its module, so a module's module-scoped
  fixtures (a derivation, a compiled driver, the full check) are built once, on one worker.
  A few heavy modules are split further along the parameter of their expensive module-scoped
  fixture (:data:`SPLIT_BY_PARAM`: each model's compiled driver is its own group) or per test
  (:data:`SOLO`: tests with no module-scoped fixture of their own), so that their parts can run
  side by side;
* the groups are queued heaviest first (:data:`WEIGHT`, seconds measured with ``--durations``),
  so no long group starts last and leaves the other worker idle.

Nothing here changes what a test runs or asserts, and no result depends on the worker count:
``-n 1`` or ``-n 0`` (serial) run the same tests in the same order.  Session-scoped fixtures
run once per worker (tests/test_laws.py's compiled laws library: a few seconds each).

One fixture is shared by several modules: :func:`pyramid4_x10`, the optimum that the servo
replay tests (tests/test_optimize_servo.py, tests/test_servo_c.py) replay.
"""
from __future__ import annotations

import os

import pytest

#: module -> the module-scoped fixture whose parameters split it into groups
SPLIT_BY_PARAM = {
    "test_emit_c": "built",          # one generated + compiled driver per (model, modes)
    "test_capi": "model",            # one compiled driver per small model (hubble: its own fixture)
}
#: module -> tests that form a group each (they use no module-scoped fixture of the module)
SOLO = {
    "test_laws": {"test_generated_model_if_present"},
    "test_emit_c": {"test_generation_is_deterministic", "test_hostile_description_and_path",
                    "test_structured_solve_with_coupled_blocks", "test_other_model_shapes"},
    "test_capi": {"test_sanitizers_clean_new_functions", "test_user_program_cmake_route",
                  "test_user_program_pkg_config_route", "test_embed_example"},
}
#: group (module, module(param) or module::test(id)) -> its seconds in a measured run (the sum of
#: its tests' --durations, 2 workers at load average 7, so about 4x the idle machine's; only the
#: order matters); groups not listed weigh nothing and keep the collection order after these
WEIGHT: dict[str, float] = {
    "test_emit_c(built3)": 366,
    "test_emit_c(built4)": 300,
    "test_check_full": 293,
    "test_generated": 225,
    "test_wheel": 218,
    "test_emit_casadi": 212,
    "test_physics": 201,
    "test_sweep": 160,
    "test_hostile_inputs": 151,
    "test_fmu": 143,
    "test_native_isa": 143,
    "test_appendage_features": 141,
    "test_laws": 135,
    "test_emit_c(built1)": 128,
    "test_optimize_servo": 117,
    "test_emit_c(built0)": 103,
    "test_capi": 102,
    "test_capi::test_sanitizers_clean_new_functions": 95,
    "test_optimize_checks": 95,
    "test_capi(model1)": 79,
    "test_simulate_cli": 78,
    "test_emit_c::test_hostile_description_and_path": 78,
    "test_laws::test_generated_model_if_present(smallsat_cmg)": 75,
    "test_emit_c(built2)": 67,
    "test_optimize": 65,
    "test_optimize_solver": 65,
    "test_capi(model0)": 65,
    "test_emit_speed": 64,
    "test_laws::test_generated_model_if_present(smallsat_mw)": 59,
    "test_param_rules": 55,
    "test_trust_numbers": 54,
    "test_check_ch34": 52,
    "test_emit_c::test_generation_is_deterministic": 49,
    "test_check_ch5": 39,
    "test_cvodes": 39,
    "test_scenarios": 38,
    "test_capi::test_embed_example(hubble)": 36,
    "test_reproduce_render": 35,
    "test_mechanics_crosscheck": 34,
    "test_laws::test_generated_model_if_present(pyramid4)": 32,
    "test_cli": 30,
    "test_independence": 30,
    "test_capi::test_embed_example(smallsat_mw)": 28,
    "test_emit_c::test_other_model_shapes(mixed)": 24,
    "test_runtime": 23,
}


def pytest_xdist_auto_num_workers(config):
    """``-n auto``: the CPUs this process may run on, not the machine's (a 2-core CI box, a
    taskset or cgroup limit)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _group(item) -> str:
    mod = item.module.__name__.rpartition(".")[2] if item.module else item.path.stem
    fn = getattr(item, "originalname", item.name)
    if fn in SOLO.get(mod, ()):
        return _safe(f"{mod}::{item.name}")
    fixture = SPLIT_BY_PARAM.get(mod)
    spec = getattr(item, "callspec", None)
    if fixture and spec is not None and fixture in spec.params:
        return _safe(f"{mod}({_param_id(spec, fixture)})")
    return mod


def _safe(name: str) -> str:
    """A group name xdist keeps: its loadgroup scheduler reads the group off ``<nodeid>@<group>``
    only when no ']' follows the '@' (else every test is a group of its own, and a module's
    fixtures get built on every worker), so brackets become parentheses and '@' goes."""
    return name.replace("[", "(").replace("]", ")").replace("@", "-")


def _param_id(spec, fixture) -> str:
    """The id of ``fixture``'s parameter in a callspec (its part of the test id)."""
    try:
        idx = spec.indices[fixture]
    except (AttributeError, KeyError):
        return str(spec.params[fixture])
    return f"{fixture}{idx}"


def pytest_configure(config):
    # the marker is xdist's; registered here too so that `-p no:xdist` runs stay warning-free
    config.addinivalue_line("markers", "xdist_group(name): the tests of one group run on one worker")


def _weight(group: str) -> float:
    return WEIGHT.get(group, 0.0)


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(session, config, items):
    groups = [_group(it) for it in items]
    for it, g in zip(items, groups):
        it.add_marker(pytest.mark.xdist_group(g))
    # heaviest group first; a group's tests keep their order, groups of equal weight too
    first = {}
    for i, g in enumerate(groups):
        first.setdefault(g, i)
    order = sorted(range(len(items)), key=lambda i: (-_weight(groups[i]), first[groups[i]], i))
    items[:] = [items[i] for i in order]


@pytest.fixture(scope="session")
def pyramid4_x10():
    """pyramid4 from delta = 0, 10 deg about x in 60 s at minimum effort, unconstrained, 12
    collocation intervals: ``(model, reduced model, maneuver, solution)``, solved once per worker."""
    import numpy as np

    from flexmex.runtime.model import load
    from flexmex.runtime.optimize import problem as pb
    from flexmex.runtime.optimize.solve import solve

    m = load("pyramid4")
    red = pb.build_reduced(m)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    x0 = m.initial_state(q=q0, delta=np.zeros(4))
    man = pb.Maneuver(q0, pb.axis_angle_quat([1, 0, 0], 10.0), 60.0, False, x0,
                      pb.reduce_state(red, x0, np.zeros(4)), "x:10")
    sol = solve(red, man, {"effort": 1.0}, pb.Limits(), N=12, d=3, hessian="exact",
                seed_params={"k0": 0.35 * (200 / 60.0) ** 2})
    return m, red, man, sol


@pytest.fixture(scope="session")
def emitter_variants(tmp_path_factory):
    """A builder ``build(config, switches, tag)``: the generated C of ``configs/<config>`` emitted
    twice, with the emitter's module switches ``switches`` (names of booleans of
    flexmex.derive.emit.c) all off, then all on (restored after each), each rendered, compiled
    (``-std=c99 -O1``) and loaded.  Returns ``(model, {False: v, True: v})`` with v a dict of
    ``lib`` (ctypes), ``ctx`` (the emitter's context, its op counts), ``c`` (the C source) and
    ``nwork``.  Used by the tests of the emitter's optional passes (an A/B of one pass)."""
    import ctypes
    import re
    import shutil
    import subprocess
    from pathlib import Path

    from flexmex.derive.emit import c as cemit
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    gcc = shutil.which("gcc") or shutil.which("cc")
    root = Path(__file__).resolve().parents[1]

    def build(config, switches, tag):
        if gcc is None:
            pytest.skip("no C compiler")
        sc = load_spacecraft(root / "configs" / config)
        model = derive(sc)
        name = model.name
        out = {}
        for on in (False, True):
            saved = {s: getattr(cemit, s) for s in switches}
            for s in switches:
                setattr(cemit, s, on)
            try:
                ctx = cemit.build(model, f"configs/{config}", sc.sha256)
                files = cemit.render(ctx)
            finally:
                for s, v in saved.items():
                    setattr(cemit, s, v)
            d = tmp_path_factory.mktemp(f"{tag}_{on}")
            for k, v in files.items():
                (d / k).write_bytes(v)
            subprocess.run([gcc, "-std=c99", "-O1", "-shared", "-fPIC", "-o", "lib.so", f"{name}.c", "-lm"],
                           cwd=d, check=True, capture_output=True)
            hdr = files[f"{name}.h"].decode()
            out[on] = {"lib": ctypes.CDLL(str(d / "lib.so")), "ctx": ctx, "c": files[f"{name}.c"].decode(),
                       "nwork": int(re.search(rf"#define {name.upper()}_NWORK (\d+)", hdr).group(1))}
        return model, out

    return build


@pytest.fixture(scope="session")
def jac_program_variants():
    """A builder ``build(model, switch)``: the model's rhs Jacobian program
    (rhs_jac_prepared's, ``_jac_program`` over the prepared rhs) planned with the emitter's module
    switch ``switch`` (a boolean of flexmex.derive.emit.c) off, then on (restored after each),
    and printed by the emitter's printer.  Returns ``({False: (code, patterns), True: ...}, nx,
    nu, npd)``.  Used by the tests of the Jacobian's optional passes (an A/B of one pass), with
    :func:`run_jac_program`."""
    from sympy.core.parameters import distribute

    from flexmex.derive.emit import c as cemit

    def build(model, switch):
        with distribute(False):
            st = cemit.analyse(model)
            sp_ = cemit.prepared_split(model, st)
        xs = [v.symbol for v in model.states]
        us = [v.symbol for v in model.inputs]
        nx, nu = len(xs), len(us)
        seeds = {s: j for j, s in enumerate(xs)}
        seeds.update({s: nx + j for j, s in enumerate(us)})
        names = {s: f"x[{i}]" for i, s in enumerate(xs)}
        names.update({s: f"u[{i}]" for i, s in enumerate(us)})
        names.update({sp_.hoister.placeholders[c]: f"pd[{k}]" for k, c in enumerate(sp_.pd)})

        def row(lhs):
            return int(lhs[len("xdot["):-1]) if lhs.startswith("xdot[") else None

        out = {}
        for on in (False, True):
            saved = getattr(cemit, switch)
            setattr(cemit, switch, on)
            try:
                order, pats = cemit._jac_program(sp_.rhs, seeds, row, [("Jx", nx, 0), ("Ju", nu, nx)])
            finally:
                setattr(cemit, switch, saved)
            out[on] = (cemit.print_jac_program(order, names, "t"), pats)
        return out, nx, nu, len(sp_.pd)

    return build


@pytest.fixture(scope="session")
def run_jac_program():
    """``run(code, x, u, pd, nnz)``: a printed Jacobian program run as Python ('const double t =
    e;' -> t = e; the pivot and finiteness checks skipped) -> (Jx, Ju) as numpy arrays."""
    import math

    import numpy as np

    def run(code, x, u, pd, nnz):
        env = {"x": list(x), "u": list(u), "pd": list(pd), "Jx": [0.0] * nnz[0], "Ju": [0.0] * nnz[1],
               "sin": math.sin, "cos": math.cos, "sqrt": math.sqrt, "isfinite": math.isfinite}
        src = "\n".join(ln.replace("const double ", "").rstrip(";")
                        for ln in code.lines if not ln.startswith("if "))
        exec(compile(src, "<jac>", "exec"), env)
        return np.array(env["Jx"]), np.array(env["Ju"])

    return run
