"""The physical parameter rules are stated once (flexmex.derive.rules) and enforced in both places
that accept spacecraft numbers: the spacecraft file (flexmex.derive.spec, SpecError naming the field)
and the run-time parameter vector (flexmex.runtime.model.LoadedModel.validate_params, UsageError
naming the parameter).  For every rule the same bad value is refused by both, with the same
rule text; the good defaults pass both; flexmex.runtime.model stays free of sympy.
"""
from __future__ import annotations

import ast
import copy
import json
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive import rules
from flexmex.derive.spec import SpecError, spacecraft_from_dict
from flexmex.runtime import model as rmodel
from flexmex.runtime.errors import UsageError

REPO = Path(__file__).resolve().parent.parent
CONFIGS = REPO / "configs"
SPACECRAFT = ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble")
BAD = "bad_variant.toml"

needs_generated = pytest.mark.skipif(not (REPO / "generated" / "hubble" / "manifest.json").is_file(),
                                     reason="generated/ not present (run 'flexmex generate')")


def raw(name: str) -> dict:
    with open(CONFIGS / f"{name}.toml", "rb") as f:
        return tomllib.load(f)


@pytest.fixture(scope="module")
def models():
    return {n: rmodel.load(n) for n in SPACECRAFT}


# ------------------------------------------------------------------------------ leaf module

def _imported_after(stmt: str) -> list[str]:
    code = f"import sys, json\n{stmt}\nprint(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, check=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("stmt", ["import flexmex.runtime.model", "import flexmex.derive.rules"])
def test_runtime_model_imports_no_sympy_and_only_derive_rules(stmt):
    mods = _imported_after(stmt)
    assert not [m for m in mods if m == "sympy" or m.startswith("sympy.")], stmt
    # the leaves the runtime may read: the rules (numpy), the manifest check and the output-directory
    # rules (standard library only; see test_leaves_import_the_standard_library_only)
    assert {m for m in mods if m == "flexmex.derive" or m.startswith("flexmex.derive.")} <= {"flexmex.derive", *LEAVES}, stmt
    assert "flexmex.derive.rules" in mods


LEAVES = ("flexmex.derive.rules", "flexmex.derive.integrity", "flexmex.derive.outdirs")


@pytest.mark.parametrize("leaf", ["integrity", "outdirs"])
def test_leaves_import_the_standard_library_only(leaf):
    import sys

    tree = ast.parse((REPO / "derive" / f"{leaf}.py").read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            assert node.level == 0 or node.module in ("integrity",), (leaf, node.module)
            if node.level == 0:
                assert node.module.split(".")[0] in sys.stdlib_module_names | {"__future__"}, (leaf, node.module)
        elif isinstance(node, ast.Import):
            assert all(a.name.split(".")[0] in sys.stdlib_module_names for a in node.names), leaf


def test_rules_module_imports_numpy_only():
    tree = ast.parse((REPO / "derive" / "rules.py").read_text())
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, "flexmex.derive.rules must not import other derive modules"
            imported.add(node.module.split(".")[0])
    assert imported <= {"__future__", "math", "numpy"}, imported


def test_tolerances_defined_once():
    import flexmex.derive.spec as spec

    assert (spec.TOL_UNIT, spec.TOL_REL) == (rules.TOL_UNIT, rules.TOL_REL) == (rmodel.TOL_UNIT, rmodel.TOL_REL)
    for mod in ("derive/spec.py", "runtime/model.py"):
        src = (REPO / mod).read_text()
        assert "TOL_UNIT =" not in src and "TOL_REL =" not in src, mod


# ------------------------------------------------------------------------------ same bad value, both paths
#
# Each case: (id, config, file mutation, run-time parameter values, file field, run-time location,
# rule word).  Devices and appendages are 0-based in the file and 1-based in the parameter names.

def _hub_I(d):
    return np.array(d["hub"]["inertia"], float)


def _mass_centre_breaker(d):
    """A first moment along x large enough that the inertia about the mass centre is not PD."""
    m, I = d["hub"]["mass"], _hub_I(d)
    return [math.sqrt(1.01 * m * float(np.max(np.diag(I)))), 0.0, 0.0]


def _triangle_breaker(d):
    I = _hub_I(d)
    return float(I[0, 0] + I[1, 1] + 0.5 * (I[0, 0] + I[1, 1]))


def _scaled(v, s):
    return [float(x) * s for x in v]


def _unit(v):
    v = np.asarray(v, float)
    return (v / np.linalg.norm(v)).tolist()


def case(cid, base, file_edit, run_values, field, where, word):
    return pytest.param(base, file_edit, run_values, field, where, word, id=cid)


CASES = [
    case("hub-mass", "hubble", lambda d: {"hub.mass": 0.0}, lambda d: {"m": 0.0}, "hub.mass", "m", "hub mass"),
    case("hub-inertia-pd", "hubble", lambda d: {"hub.inertia[0][1]": 1e5, "hub.inertia[1][0]": 1e5},
         lambda d: {"I_xy": 1e5}, "hub.inertia", "I_xx..I_zz", "positive definite"),
    case("hub-inertia-neg", "pyramid4", lambda d: {"hub.inertia[2][2]": -113.565},
         lambda d: {"I_zz": -113.565}, "hub.inertia", "I_xx..I_zz", "positive definite"),
    case("hub-inertia-triangle", "hubble", lambda d: {"hub.inertia[2][2]": _triangle_breaker(d)},
         lambda d: {"I_zz": _triangle_breaker(d)}, "hub.inertia", "I_xx..I_zz", "triangle"),
    case("mass-centre", "hubble", lambda d: {"hub.first_moment": _mass_centre_breaker(d)},
         lambda d: {"c": _mass_centre_breaker(d)}, "hub.first_moment", "c_x..c_z", "mass centre"),
    case("mass-centre-small", "pyramid4", lambda d: {"hub.first_moment": [100.0, 0.0, 0.0]},
         lambda d: {"c": [100.0, 0.0, 0.0]}, "hub.first_moment", "c_x..c_z", "mass centre"),
    case("mass-centre-via-mass", "pyramid4",
         lambda d: {"hub.first_moment": [50.0, 0.0, 0.0], "hub.mass": 25.0},
         lambda d: {"c": [50.0, 0.0, 0.0], "m": 25.0}, "hub.first_moment", "c_x..c_z", "mass centre"),
    case("spin-axis-unit", "hubble", lambda d: {"devices[1].spin_axis": _scaled(d["devices"][1]["spin_axis"], 1.001)},
         lambda d: {"a_s0_2": _scaled(d["devices"][1]["spin_axis"], 1.001)}, "devices[1].spin_axis", "a_s0_2", "unit"),
    case("gimbal-axis-unit", "pyramid4",
         lambda d: {"devices[2].gimbal_axis": _scaled(d["devices"][2]["gimbal_axis"], 1 + 1e-8)},
         lambda d: {"a_g_3": _scaled(d["devices"][2]["gimbal_axis"], 1 + 1e-8)}, "devices[2].gimbal_axis", "a_g_3",
         "unit"),
    case("spin-gimbal-orthogonal", "hubble", lambda d: {"devices[0].gimbal_axis": d["devices"][0]["spin_axis"]},
         lambda d: {"a_g_1": d["devices"][0]["spin_axis"]}, "devices[0].gimbal_axis", "a_g_1, a_s0_1", "orthogonal"),
    case("mw-orthogonal", "smallsat_mw", lambda d: {"devices[2].gimbal_axis": d["devices"][2]["spin_axis"]},
         lambda d: {"a_g_3": d["devices"][2]["spin_axis"]}, "devices[2].gimbal_axis", "a_g_3, a_s0_3", "orthogonal"),
    *[case(f"{k}-negative", "hubble", lambda d, k=k: {f"devices[3].{k}": -0.01}, lambda d, k=k: {f"{k}_4": -0.01},
           f"devices[3].{k}", f"{k}_4", "non-negative") for k in rules.ROTOR_INERTIAS],
    case("I_sw-zero", "hubble", lambda d: {"devices[1].I_sw": 0.0}, lambda d: {"I_sw_2": 0.0}, "devices[1].I_sw",
         "I_sw_2", "wheel spin inertia"),
    case("I_sw-zero-mw", "smallsat_mw", lambda d: {"devices[0].I_sw": 0.0}, lambda d: {"I_sw_1": 0.0},
         "devices[0].I_sw", "I_sw_1", "wheel spin inertia"),
    case("cmg-gimbal-inertia", "hubble", lambda d: {"devices[0].I_gg": 0.0, "devices[0].I_tw": 0.0},
         lambda d: {"I_gg_1": 0.0, "I_tw_1": 0.0}, "devices[0].I_gg", "I_gg_1", "gimbal-axis inertia"),
    *[case(f"{key}-positive", "hubble", lambda d, key=key: {f"appendages[2].{key}": 0.0},
           lambda d, p=p: {f"{p}_3": 0.0}, f"appendages[2].{key}", f"{p}_3", "positive")
      for key, p in rmodel.BEAM_PARAM.items()],
    case("EI-negative", "smallsat_mw", lambda d: {"appendages[0].EI": -1.0}, lambda d: {"EI_1": -1.0},
         "appendages[0].EI", "EI_1", "positive"),
    case("normal-unit", "hubble", lambda d: {"appendages[0].normal": _scaled(d["appendages"][0]["normal"], 2.0)},
         lambda d: {"n_1": _scaled(d["appendages"][0]["normal"], 2.0)}, "appendages[0].normal", "n_1", "unit"),
    case("beam-length", "hubble",
         lambda d: {"appendages[4].direction": _scaled(d["appendages"][4]["direction"], 1.05)},
         lambda d: {"r0_5": _scaled(d["appendages"][4]["direction"], 1.05)}, "appendages[4].direction",
         "r0_5, l_5", "length"),
    case("beam-length-via-l", "smallsat_mw", lambda d: {"appendages[1].length": 1.0 + 1e-8},
         lambda d: {"l_2": 1.0 + 1e-8}, "appendages[1].direction", "r0_2, l_2", "length"),
    case("normal-orthogonal", "hubble",
         lambda d: {"appendages[5].normal": _unit(d["appendages"][5]["direction"])},
         lambda d: {"n_6": _unit(d["appendages"][5]["direction"])}, "appendages[5].normal", "n_6, r0_6",
         "orthogonal"),
]


def _apply(data: dict, edits: dict) -> None:
    """Apply ``{"devices[1].I_sw": v, "hub.inertia[0][1]": v, ...}`` to parsed TOML."""
    for path, value in edits.items():
        keys: list = []
        for part in path.split("."):
            name, *idx = part.replace("]", "").split("[")
            keys += [name, *map(int, idx)]
        obj = data
        for k in keys[:-1]:
            obj = obj[k]
        assert keys[-1] in obj if isinstance(obj, dict) else keys[-1] < len(obj), path
        obj[keys[-1]] = value


@needs_generated
@pytest.mark.parametrize("base,file_edit,run_values,field,where,word", CASES)
def test_file_and_runtime_reject_the_same_value(models, base, file_edit, run_values, field, where, word):
    data = raw(base)
    spacecraft_from_dict(copy.deepcopy(data), BAD)           # the base is valid
    m = models[base]
    m.validate_params(m.default_params)

    bad = copy.deepcopy(data)
    _apply(bad, file_edit(data))
    with pytest.raises(SpecError) as se:
        spacecraft_from_dict(bad, BAD)
    assert se.value.field == field, str(se.value)
    assert word.lower() in se.value.rule.lower(), str(se.value)

    before = m.params.copy()
    with pytest.raises(UsageError) as ue:
        m.set_params(run_values(data))
    msg = str(ue.value)
    assert msg.startswith(f"{m.name}: {where}: "), msg
    assert word.lower() in msg.lower(), msg
    # one rule, one text: the run-time message carries the file's rule verbatim (it may add a hint)
    assert se.value.rule in msg, (se.value.rule, msg)
    assert np.array_equal(m.params, before)                 # all or nothing

    p = m.default_params.copy()                             # validate_params on a vector, too
    for name, value in run_values(data).items():
        if name in m.param_names:
            p[m.param_index(name)] = value
        else:
            for a, v in zip("xyz", value):
                p[m.param_index(f"{name}_{a}")] = v
    with pytest.raises(UsageError, match=word):
        m.validate_params(p)


@needs_generated
def test_first_moment_is_a_runtime_parameter_and_checked(models):
    """The hub first moment c is in every manifest; the mass-centre rule applies at run time."""
    for name, m in models.items():
        assert {"m", "c_x", "c_y", "c_z"} <= set(m.param_names), name
    m = models["pyramid4"]
    m.set_param("c", [50.0, 0.0, 0.0])                      # physical: I_c still PD and triangle
    with pytest.raises(UsageError, match="mass centre"):
        m.set_param("c", [100.0, 0.0, 0.0])
    with pytest.raises(UsageError, match="mass centre"):     # same c, lighter hub: now unphysical
        m.set_param("m", 25.0)
    m.reset_params()


# ------------------------------------------------------------------------------ good values pass

@needs_generated
@pytest.mark.parametrize("name", SPACECRAFT)
def test_defaults_pass_both(models, name):
    sc = spacecraft_from_dict(raw(name), BAD)
    m = models[name]
    m.validate_params()
    m.validate_params(m.default_params)
    # the run-time defaults are the file's numbers, so the rules see the same values
    assert m.param("m") == sc.hub.mass
    assert np.array_equal(m.vector_param("c"), sc.hub.first_moment)
    assert np.array_equal(m.hub_inertia(), np.array(sc.hub.inertia))


def test_rules_accept_edges_and_refuse_beyond():
    eps = 1e-10
    assert rules.unit_vector_problem([1 + eps, 0, 0]) is None
    assert rules.unit_vector_problem([1 + 1e-8, 0, 0]) is not None
    assert rules.spin_gimbal_orthogonal_problem([1, 0, 0], [eps, 1, 0]) is None
    assert rules.spin_gimbal_orthogonal_problem([1, 0, 0], [1e-8, 1, 0]) is not None
    assert rules.hub_inertia_problem(np.diag([1.0, 2.0, 3.0])) is None            # triangle equality
    assert rules.hub_inertia_problem(np.diag([1.0, 2.0, 3.1])) is not None
    assert "symmetric" in rules.hub_inertia_problem([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]])
    assert rules.gimbal_inertia_problem("mw", 0.0, 0.0) is None                 # a locked wheel
    assert rules.gimbal_inertia_problem("gmw", 0.0, 0.0) is not None
    assert rules.beam_length_problem([1 + eps, 0, 0], 1.0) is None
    assert rules.beam_length_problem([1 + 1e-8, 0, 0], 1.0) is not None
    assert rules.beam_normal_problem([0, 1, 0], [2.0, 2e-10, 0]) is None
    assert rules.beam_normal_problem([0, 1, 0], [2.0, 1e-8, 0]) is not None
    assert rules.finite_problem(float("nan")) and rules.finite_problem(float("inf"))
    assert rules.positive_problem(0.0) and rules.nonnegative_problem(-1e-300)
    assert rules.positive_problem(rules.MAG_MIN) is None and rules.nonnegative_problem(0.0) is None
    assert "at least" in rules.positive_problem(1e-300) and rules.hub_mass_problem(5e-324)   # issue 8 sec. 4
    assert rules.magnitude_problem(rules.MAG_MAX) is None and rules.magnitude_problem(-1e308)
    assert "too large for a double" in rules.finite_problem(10 ** 400)


# ------------------------------------------------------------------------------ one source

RULE_FUNCTIONS = [n for n in rules.__all__ if n.endswith("_problem")]


@needs_generated
@pytest.mark.parametrize("fn", RULE_FUNCTIONS)
def test_each_rule_function_is_used_by_both_paths(models, monkeypatch, fn):
    """Make one rule of flexmex.derive.rules refuse everything: both the file check and the run-time
    check must then refuse the good defaults, with that rule's text (neither has its own copy)."""
    sentinel = f"<probe rule {fn}>"
    monkeypatch.setattr(rules, fn, lambda *a, **k: sentinel)
    with pytest.raises(SpecError, match=sentinel):
        spacecraft_from_dict(raw("hubble"), BAD)
    m = models["hubble"]
    with pytest.raises(UsageError) as ue:
        m.validate_params()
    if fn == "finite_problem":
        assert "must be finite" in str(ue.value)
    else:
        assert sentinel in str(ue.value)
