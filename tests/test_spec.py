"""Tests for flexmex.derive.spec: the reference configs and every validation rule.

Seed: K. A. Ford (1997).  Geometry conventions: a_t0 = a_s0 x a_g (Sec. 3.1),
A_t = A_t0 cos(delta) + A_s0 sin(delta) (eqs. 26, 30), D = -A_t diag(h_swr) at
omega = 0 (eq. 242), Table 2 (p. 70) for the singular start of Sec. 5.4.1.
"""
from __future__ import annotations

import copy
import dataclasses
import hashlib
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive.spec import SpecError, load_spacecraft, spacecraft_from_dict, validate_file

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
NAMES = ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble")
BAD = "bad_variant.toml"          # the path reported in every error below


def raw(name: str) -> dict:
    with open(CONFIGS / f"{name}.toml", "rb") as f:
        return tomllib.load(f)


def build(data: dict, path: str = BAD):
    return spacecraft_from_dict(data, path)


# ----------------------------------------------------------------------------- configs

@pytest.mark.parametrize("name", NAMES)
def test_config_loads(name):
    path = CONFIGS / f"{name}.toml"
    sc = load_spacecraft(path)
    assert sc.name == name
    assert sc.source == str(path)
    assert sc.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert validate_file(path) == sc


def test_config_contents():
    p4 = load_spacecraft(CONFIGS / "pyramid4.toml")
    assert (len(p4.devices), len(p4.appendages), p4.hub.mass) == (4, 0, 100.0)
    assert all(d.kind == "cmg" and d.omega_swr == pytest.approx(36.0) for d in p4.devices)
    assert [math.degrees(d.delta0) for d in p4.devices] == pytest.approx([13.455, -13.455, -54.343, 54.343])

    mw = load_spacecraft(CONFIGS / "smallsat_mw.toml")
    assert [d.kind for d in mw.devices] == ["mw"] * 3
    assert np.allclose([d.spin_axis for d in mw.devices], np.eye(3))
    assert all(d.I_sw * d.omega_swr == pytest.approx(7.2) for d in mw.devices)

    cmg = load_spacecraft(CONFIGS / "smallsat_cmg.toml")
    assert [d.name for d in cmg.devices] == ["cmg1", "cmg2", "cmg3"]
    assert np.allclose([d.gimbal_axis for d in cmg.devices], [[0, 1, 0], [0, 0, 1], [1, 0, 0]])
    # same hardware in both small-satellite files, and the same hub and beams
    assert [(d.I_sw, d.I_tw, d.I_sg, d.I_gg, d.I_tg) for d in mw.devices] == \
           [(d.I_sw, d.I_tw, d.I_sg, d.I_gg, d.I_tg) for d in cmg.devices]
    assert mw.hub == cmg.hub == p4.hub
    assert mw.appendages == cmg.appendages

    hst = load_spacecraft(CONFIGS / "hubble.toml")
    assert (len(hst.devices), len(hst.appendages)) == (4, 6)
    assert all(d.I_sw == 8.62 and d.I_tw == 4.31 and d.I_sw * d.omega_swr == pytest.approx(3069.0)
               for d in hst.devices)
    assert hst.hub.inertia[0][2] == hst.hub.inertia[2][0] == -1283.81


def test_beam_first_mode_frequencies():
    """Sec. 6.1.1 (10 s period) and Sec. 6.2 (0.1 Hz / 0.4 Hz), eq. 330 with beta_1 = 1.8751."""
    f = lambda a: 1.8751**2 / a.length**2 * math.sqrt(a.EI / a.rho) / (2 * math.pi)
    for a in load_spacecraft(CONFIGS / "smallsat_mw.toml").appendages:
        assert 1 / f(a) == pytest.approx(10.0, rel=1e-3)
    hst = load_spacecraft(CONFIGS / "hubble.toml").appendages
    assert [f(a) for a in hst] == pytest.approx([0.1] * 4 + [0.4] * 2, rel=1e-3)


def _A_t(sc):
    a_s0 = np.array([d.spin_axis for d in sc.devices]).T
    a_g = np.array([d.gimbal_axis for d in sc.devices]).T
    a_t0 = np.cross(a_s0.T, a_g.T).T                      # a_t0 = a_s0 x a_g (Sec. 3.1)
    delta = np.array([d.delta0 for d in sc.devices])
    return a_t0 * np.cos(delta) + a_s0 * np.sin(delta)    # eq. 30


def test_pyramid4_table2_singular_direction():
    """Sec. 5.4.1: delta0 of Table 2 is singular, no torque along [1,1,1].

    Tolerances: delta0 is printed to 1e-3 deg (rounding <= 8.7e-6 rad per gimbal), which
    perturbs A_t (four unit columns) by <= 2 * 8.7e-6 = 1.7e-5 in Frobenius norm: at most
    1.1e-5 relative to sigma_max = 1.6 and a null-vector tilt <= 1.7e-5/sigma_2 = 1.5e-5 rad.
    We allow ~10x: sigma_min/sigma_max < 1e-4 and tilt < 1e-4 rad (measured 7.6e-6 and
    1.8e-6 rad).  A generic (non-singular) start has sigma_min/sigma_max ~ 0.1.
    """
    sc = load_spacecraft(CONFIGS / "pyramid4.toml")
    U, S, _ = np.linalg.svd(_A_t(sc))
    assert S[2] / S[0] < 1e-4
    assert S[1] / S[0] > 0.5                               # rank exactly 2, not less
    cosang = abs(U[:, 2] @ np.ones(3)) / math.sqrt(3)
    assert math.acos(min(cosang, 1.0)) < 1e-4

    # and away from Table 2's angles the same cluster is not singular
    moved = dataclasses.replace(sc, devices=tuple(dataclasses.replace(d, delta0=0.0) for d in sc.devices))
    s0 = np.linalg.svd(_A_t(moved), compute_uv=False)
    assert s0[2] / s0[0] > 0.1


def test_pyramid4_table2_initial_rates_give_requested_torque():
    """Table 2: delta_dot0 'provides the desired torque' l_r = [0, -0.5, 0.5] N m
    (D delta_dot = l_r, D = -A_t diag(h_swr) at omega = 0, eqs. 242-243).  delta_dot0 is
    printed to 1e-3 deg/s: |error| <= 1.8 * 2 * 8.7e-6 = 3.1e-5 N m; allow 1e-4 N m."""
    sc = load_spacecraft(CONFIGS / "pyramid4.toml")
    h = np.array([d.I_sw * d.omega_swr for d in sc.devices])
    ddelta = np.radians([5.541, 9.204, 10.820, -1.983])
    l_r = -_A_t(sc) @ (h * ddelta)
    assert np.abs(l_r - [0.0, -0.5, 0.5]).max() < 1e-4


def test_hubble_axes_orthogonal_as_printed():
    for d in load_spacecraft(CONFIGS / "hubble.toml").devices:
        assert abs(np.dot(d.spin_axis, d.gimbal_axis)) < 1e-15


# ----------------------------------------------------------------------------- API

def test_h_swr_and_omega_swr_forms_agree():
    a = raw("pyramid4")
    b = copy.deepcopy(a)
    for d in b["devices"]:
        d["omega_swr"] = d.pop("h_swr") / d["I_sw"]
    assert build(a).devices == build(b).devices
    assert build(a).devices[0].omega_swr == 36.0


def test_compact_cluster_equals_device_tables():
    a = raw("pyramid4")
    devs = a.pop("devices")
    keys = {"names": "name", "kind": "kind", "spin_axes": "spin_axis", "gimbal_axes": "gimbal_axis",
            **{k: k for k in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg", "h_swr", "delta0_deg")}}
    a["cluster"] = {ck: [d[dk] for d in devs] for ck, dk in keys.items()}
    assert build(a).devices == load_spacecraft(CONFIGS / "pyramid4.toml").devices


def test_cluster_default_names():
    c = raw("smallsat_cmg")
    del c["cluster"]["names"]
    assert [d.name for d in build(c).devices] == ["cmg1", "cmg2", "cmg3"]


def test_modes_override_and_with_modes():
    sc = load_spacecraft(CONFIGS / "hubble.toml", modes_override=4)
    assert {a.modes for a in sc.appendages} == {4}
    assert {a.modes for a in sc.with_modes(1).appendages} == {1}
    with pytest.raises(dataclasses.FrozenInstanceError):
        sc.name = "other"  # type: ignore[misc]
    for bad in (0, -1, 2.0, True):
        with pytest.raises(SpecError, match="modes"):
            sc.with_modes(bad)
        with pytest.raises(SpecError, match="modes_override"):
            load_spacecraft(CONFIGS / "hubble.toml", modes_override=bad)


def test_validate_file_is_silent(capsys):
    validate_file(CONFIGS / "smallsat_mw.toml")
    assert capsys.readouterr() == ("", "")


def test_error_str_format():
    e = SpecError("f.toml", "hub.mass", "must be positive")
    assert (str(e), e.path, e.field, e.rule) == ("f.toml: hub.mass: must be positive", "f.toml", "hub.mass",
                                                 "must be positive")


def test_file_level_errors(tmp_path):
    p = tmp_path / "broken.toml"
    p.write_text("name = \n")
    with pytest.raises(SpecError, match=r"broken\.toml.*invalid TOML"):
        load_spacecraft(p)
    with pytest.raises(SpecError, match=r"missing\.toml.*cannot read"):
        load_spacecraft(tmp_path / "missing.toml")


def test_ints_accepted_for_floats_and_tolerances():
    d = raw("smallsat_mw")
    d["hub"]["mass"] = 100
    d["hub"]["inertia"] = [[86, 0, 0], [0, 85, 0], [0, 0, 113]]
    d["devices"][0]["I_tg"] = 0
    eps = 1e-10                                            # inside every 1e-9 tolerance
    d["devices"][0]["spin_axis"] = [1 + eps, 0.0, 0.0]
    d["devices"][0]["gimbal_axis"] = [eps, 1.0, 0.0]
    d["appendages"][0]["direction"] = [1 + eps, 0.0, eps]
    d["hub"]["inertia"][0][1] = 85 * eps                   # symmetric within 1e-9 rel
    sc = build(d)
    assert isinstance(sc.hub.mass, float) and sc.hub.mass == 100.0
    tri = raw("smallsat_mw")                                # triangle inequality with equality is fine
    tri["hub"]["inertia"] = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]
    build(tri)
    locked = raw("smallsat_mw")                             # a locked wheel needs no gimbal inertia
    locked["devices"][0]["I_tw"] = 0.0
    build(locked)


# ----------------------------------------------------------------------------- validation rules

def _set(path, value):
    def f(d):
        obj = d
        for k in path[:-1]:
            obj = obj[k]
        obj[path[-1]] = value
    return f


def _del(path):
    def f(d):
        obj = d
        for k in path[:-1]:
            obj = obj[k]
        del obj[path[-1]]
    return f


def _both(*fs):
    def f(d):
        for g in fs:
            g(d)
    return f


def _mismatched_cluster(d):
    """4 devices (pyramid4) given compactly with only 3 wheel inertias."""
    devs = d.pop("devices")
    d["cluster"] = {"names": [x["name"] for x in devs], "kind": [x["kind"] for x in devs],
                    "spin_axes": [x["spin_axis"] for x in devs], "gimbal_axes": [x["gimbal_axis"] for x in devs],
                    **{k: [x[k] for x in devs] for k in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg", "h_swr")}}
    d["cluster"]["I_sw"] = d["cluster"]["I_sw"][:3]


INF, NAN = float("inf"), float("nan")

# (case id, base config, mutation, field expected in the message, rule word expected)
CASES = [
    # types
    ("mass-str", "pyramid4", _set(["hub", "mass"], "100"), "hub.mass", "number"),
    ("mass-bool", "pyramid4", _set(["hub", "mass"], True), "hub.mass", "boolean"),
    ("axis-bool", "pyramid4", _set(["devices", 1, "spin_axis"], [True, 0, 0]), "devices[1].spin_axis[0]", "boolean"),
    ("name-type", "pyramid4", _set(["name"], 4), "name", "string"),
    ("desc-type", "pyramid4", _set(["description"], ["x"]), "description", "string"),
    ("delta0-type", "pyramid4", _set(["devices", 3, "delta0_deg"], "54"), "devices[3].delta0_deg", "number"),
    ("devices-not-array", "pyramid4", _set(["devices"], {"name": "x"}), "devices", "array"),
    ("hub-not-table", "pyramid4", _set(["hub"], 3), "hub", "table"),
    ("modes-float", "smallsat_mw", _set(["appendages", 0, "modes"], 2.0), "appendages[0].modes", "integer"),
    ("modes-bool", "smallsat_mw", _set(["appendages", 0, "modes"], True), "appendages[0].modes", "integer"),
    ("modes-zero", "smallsat_mw", _set(["appendages", 2, "modes"], 0), "appendages[2].modes", ">= 1"),
    # missing / unknown fields
    ("missing-I_tw", "pyramid4", _del(["devices", 1, "I_tw"]), "devices[1].I_tw", "missing"),
    ("missing-hub", "pyramid4", _del(["hub"]), "hub", "missing"),
    ("missing-first-moment", "pyramid4", _del(["hub", "first_moment"]), "hub.first_moment", "missing"),
    ("missing-EI", "hubble", _del(["appendages", 5, "EI"]), "appendages[5].EI", "missing"),
    ("missing-spin", "smallsat_cmg", _del(["cluster", "spin_axes"]), "cluster.spin_axes", "missing"),
    ("unknown-top", "pyramid4", _set(["defaults"], {"modes": 2}), "defaults", "unknown"),
    ("unknown-device", "pyramid4", _set(["devices", 2, "I_ss"], 1.0), "devices[2].I_ss", "unknown"),
    ("unknown-hub", "pyramid4", _set(["hub", "centre"], [0, 0, 0]), "hub.centre", "unknown"),
    ("unknown-appendage", "hubble", _set(["appendages", 1, "damping"], 0.01), "appendages[1].damping", "unknown"),
    ("unknown-cluster", "smallsat_cmg", _set(["cluster", "axes"], []), "cluster.axes", "unknown"),
    # non-finite
    ("inf-inertia", "pyramid4", _set(["hub", "inertia", 0, 0], INF), "hub.inertia[0][0]", "finite"),
    ("nan-rho", "hubble", _set(["appendages", 3, "rho"], NAN), "appendages[3].rho", "finite"),
    ("inf-h", "pyramid4", _set(["devices", 0, "h_swr"], INF), "devices[0].h_swr", "finite"),
    ("nan-cluster", "smallsat_cmg", _set(["cluster", "I_tg", 1], NAN), "cluster.I_tg[1]", "finite"),
    # vector shapes
    ("vec-len2", "pyramid4", _set(["devices", 0, "spin_axis"], [0.0, 1.0]), "devices[0].spin_axis", "length 3"),
    ("vec-len4", "smallsat_mw", _set(["appendages", 1, "attach"], [0, 1, 0, 0]), "appendages[1].attach", "length 3"),
    ("vec-scalar", "smallsat_mw", _set(["hub", "first_moment"], 0.0), "hub.first_moment", "length 3"),
    # the inertia about the mass centre (parallel-axis theorem) must be physical too
    ("first-moment-unphysical", "pyramid4", _set(["hub", "first_moment"], [100.0, 0.0, 0.0]), "hub.first_moment",
     "mass centre"),
    ("inertia-2x2", "pyramid4", _set(["hub", "inertia"], [[1.0, 0.0], [0.0, 1.0]]), "hub.inertia", "3x3"),
    ("inertia-row", "pyramid4", _set(["hub", "inertia", 2], [0.0, 113.565]), "hub.inertia[2]", "length 3"),
    # unit axes (1e-9)
    ("spin-nonunit", "pyramid4", _set(["devices", 1, "spin_axis"], [-1.0 - 1e-8, 0.0, 0.0]), "devices[1].spin_axis",
     "unit"),
    ("gimbal-nonunit", "pyramid4", _set(["devices", 2, "gimbal_axis"], [-0.8165, 0.0, 0.5773]),
     "devices[2].gimbal_axis", "unit"),
    ("normal-nonunit", "smallsat_mw", _set(["appendages", 0, "normal"], [0.0, 0.0, 2.0]), "appendages[0].normal",
     "unit"),
    # orthogonality
    ("spin-not-perp-gimbal", "pyramid4", _set(["devices", 2, "spin_axis"], [0.0, 0.0, 1.0]),
     "devices[2].gimbal_axis", "orthogonal"),
    ("spin-slightly-off", "smallsat_mw",
     _set(["devices", 0, "spin_axis"], [math.sqrt(1 - 1e-16), 1e-8, 0.0]), "devices[0].gimbal_axis", "orthogonal"),
    ("normal-not-perp", "smallsat_mw", _set(["appendages", 0, "normal"], [1.0, 0.0, 0.0]), "appendages[0].normal",
     "orthogonal"),
    # |direction| = length
    ("direction-length", "hubble", _set(["appendages", 4, "direction"], [0.0, 2.1, 0.0]), "appendages[4].direction",
     "length"),
    ("direction-length-rel", "smallsat_mw", _set(["appendages", 1, "length"], 1.0 + 1e-8), "appendages[1].direction",
     "length"),
    # positivity
    ("mass-zero", "pyramid4", _set(["hub", "mass"], 0.0), "hub.mass", "positive"),
    ("mass-neg", "hubble", _set(["hub", "mass"], -10788), "hub.mass", "positive"),
    ("rho-zero", "smallsat_mw", _set(["appendages", 0, "rho"], 0), "appendages[0].rho", "positive"),
    ("length-neg", "smallsat_mw", _set(["appendages", 2, "length"], -1.0), "appendages[2].length", "positive"),
    ("EI-zero", "hubble", _set(["appendages", 0, "EI"], 0.0), "appendages[0].EI", "positive"),
    ("I_tg-neg", "pyramid4", _set(["devices", 3, "I_tg"], -0.01), "devices[3].I_tg", "non-negative"),
    ("I_sg-neg", "smallsat_cmg", _set(["cluster", "I_sg", 2], -1e-6), "cluster.I_sg[2]", "non-negative"),
    ("I_sw-zero", "smallsat_mw", _set(["devices", 1, "I_sw"], 0.0), "devices[1].I_sw", "positive"),
    ("cmg-no-gimbal-inertia", "pyramid4",
     _both(_set(["devices", 0, "I_tw"], 0.0), _set(["devices", 0, "I_gg"], 0.0)), "devices[0].I_gg", "gimbal"),
    ("gmw-no-gimbal-inertia", "smallsat_mw",
     _both(_set(["devices", 2, "kind"], "gmw"), _set(["devices", 2, "I_tw"], 0.0)), "devices[2].I_gg", "gimbal"),
    # hub inertia
    ("inertia-asym", "hubble", _set(["hub", "inertia", 0, 1], 37.16), "hub.inertia", "symmetric"),
    ("inertia-not-pd", "pyramid4", _set(["hub", "inertia"], [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
     "hub.inertia", "positive definite"),
    ("inertia-neg", "pyramid4", _set(["hub", "inertia", 2, 2], -113.565), "hub.inertia", "positive definite"),
    ("inertia-triangle", "pyramid4", _set(["hub", "inertia", 2, 2], 171.3), "hub.inertia", "triangle"),
    # spin-rate forms
    ("both-rates", "pyramid4", _set(["devices", 0, "omega_swr"], 36.0), "devices[0].h_swr", "exactly one"),
    ("no-rate", "pyramid4", _del(["devices", 1, "h_swr"]), "devices[1].omega_swr", "exactly one"),
    ("cluster-no-rate", "smallsat_cmg", _del(["cluster", "h_swr"]), "cluster.omega_swr[0]", "exactly one"),
    # kinds and names
    ("bad-kind", "pyramid4", _set(["devices", 2, "kind"], "rw"), "devices[2].kind", "kind"),
    ("name-upper", "pyramid4", _set(["name"], "Pyramid4"), "name", "identifier"),
    ("name-digit", "pyramid4", _set(["name"], "4pyramid"), "name", "identifier"),
    ("name-keyword", "pyramid4", _set(["name"], "static"), "name", "keyword"),
    ("name-long", "pyramid4", _set(["name"], "p" * 33), "name", "long"),
    ("device-name", "pyramid4", _set(["devices", 1, "name"], "cmg-2"), "devices[1].name", "identifier"),
    ("appendage-name", "hubble", _set(["appendages", 2, "name"], "double"), "appendages[2].name", "keyword"),
    ("cluster-name", "smallsat_cmg", _set(["cluster", "names", 2], "CMG3"), "cluster.names[2]", "identifier"),
    ("dup-device", "pyramid4", _set(["devices", 3, "name"], "cmg1"), "devices[3].name", "duplicate"),
    ("dup-across", "smallsat_mw", _set(["appendages", 1, "name"], "mw3"), "appendages[1].name", "duplicate"),
    ("dup-cluster", "smallsat_cmg", _set(["cluster", "names", 1], "cmg1"), "cluster.names[1]", "duplicate"),
    # compact cluster form
    ("cluster-mismatch-4v3", "pyramid4", _mismatched_cluster, "cluster.I_sw", "length"),
    ("cluster-mismatch-names", "smallsat_cmg", _set(["cluster", "names"], ["a", "b"]), "cluster.names", "length"),
    ("cluster-mismatch-axes", "smallsat_cmg", _set(["cluster", "gimbal_axes"], [[0.0, 1.0, 0.0]] * 4),
     "cluster.gimbal_axes", "length"),
    ("cluster-not-list", "smallsat_cmg", _set(["cluster", "I_tw"], 0.03), "cluster.I_tw", "list"),
    ("cluster-empty", "smallsat_cmg", lambda d: d.update(cluster={k: [] for k in d["cluster"]}), "cluster.kind",
     "at least one"),
    ("cluster-and-devices", "smallsat_cmg", _set(["devices"], raw("smallsat_mw")["devices"]), "cluster", "either"),
]


@pytest.mark.parametrize("base,mutate,field,word", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_validation_rule(base, mutate, field, word):
    data = raw(base)
    build(data)                                            # the unmodified base is valid
    mutate(data)
    with pytest.raises(SpecError) as ei:
        build(data)
    e = ei.value
    msg = str(e)
    assert e.path == BAD and msg.startswith(BAD + ": ")
    assert e.field == field, msg
    assert f": {field}: " in msg
    assert word.lower() in e.rule.lower(), msg


def test_first_moment_rule_matches_phi_definiteness():
    """The mass-centre rule is exactly what keeps Phi positive definite at rest (seed eqs 5-8)."""
    import numpy as np

    from flexmex.derive.model import derive
    from flexmex.derive.spec import mass_centre_inertia_problem

    data = {"name": "probe", "hub": {"mass": 100.0, "inertia": [[86.215, 0, 0], [0, 85.07, 0], [0, 0, 113.565]],
                                     "first_moment": [0.0, 0.0, 0.0]}}
    sc = spacecraft_from_dict(data, "<probe>")
    num = derive(sc).numeric()
    p = num.default_params()
    x = num.state_from()
    for cx in (50.0, 90.0, 92.0, 95.0, 100.0):
        p[num.index("c_x", "params")] = cx
        pd = bool(np.linalg.eigvalsh(num.phi(x, p)).min() > 0)
        ok = mass_centre_inertia_problem(100.0, [[86.215, 0, 0], [0, 85.07, 0], [0, 0, 113.565]],
                                         [cx, 0.0, 0.0]) is None
        if ok:
            assert pd, cx
    # the rule is not vacuous: it refuses the largest first moments
    assert mass_centre_inertia_problem(100.0, np.diag([86.215, 85.07, 113.565]), [100.0, 0, 0]) is not None
