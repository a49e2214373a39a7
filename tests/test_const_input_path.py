"""The driver's constant-input path (issue 13, goal 4: ``flexmex simulate --law none --input ...``).

With no law and a one-row input table (constant inputs), runtime/csrc/driver.c hands the
integrator the constant u (fx_system.u_const: no law callback per stage) and evaluates at
each stage rhs(x, u) and the power sum_i u_i vbar_k (seed eqs. 105-108) from only the
velocities the non-zero inputs do work on, read off that xdot (delta_dot = d delta/dt, omega
from q_dot, seed eq. 62, omega_swr = h_swa / I_sw - a_s(delta) . omega, seed eq. 10).  The run
must be the general path's (velocities() and rhs(x, u) per stage, ``fast=False``): the same
states bit for bit (the same rhs calls), the same work integral to rounding, the same inputs,
outputs and energies.  An input whose conjugate velocity cannot be read off xdot (f_e: v) keeps
the law-callback path.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import inputs as inmod
from flexmex.runtime import model as rmodel
from flexmex.runtime import runs, sim
from flexmex.runtime.cli import main

REPO = Path(__file__).resolve().parent.parent


def _both(m, cols, x0, t_final=2.0, dt=0.01):
    s = inmod.for_run(inmod.build(m.name, m.input_names, cols), "rk4", dt, 0.0, t_final, "stage")
    a = sim.simulate(m, "none", None, x0, t_final, dt=dt, t_out=0.1, inputs=s)
    b = sim.simulate(m, "none", None, x0, t_final, dt=dt, t_out=0.1, inputs=s, fast=False)
    return a, b


def _same_run(a, b, balance=True):
    assert a.stats["fast_path"] and not b.stats["fast_path"]
    np.testing.assert_array_equal(a.t, b.t)
    np.testing.assert_array_equal(a.x, b.x)            # the same rhs(x, u) calls: bit for bit
    np.testing.assert_array_equal(a.u, b.u)
    np.testing.assert_array_equal(a.y, b.y)
    np.testing.assert_array_equal(a.TV, b.TV)
    # W: vbar read off xdot here, from velocities() there (observed <= 2.3e-16 apart)
    scale = np.abs(b.W).max()
    assert scale > 0
    assert np.abs(a.W - b.W).max() <= 1e-12 * scale, np.abs(a.W - b.W).max()
    # and the work is the energy's change (E = T + V): the integration error alone (not with
    # CMGs: their rotors are held at constant speed by work that is not an input's)
    E = a.TV.sum(axis=1)
    assert not balance or np.abs(E - E[0] - a.W).max() < 1e-8 * max(abs(E[0]), scale)


@pytest.mark.parametrize("name,cols", [
    ("smallsat_mw", {"g_w_1": 0.01, "g_w_3": -0.02, "g_e_y": 0.003}),     # omega_swr (locked), omega
    ("smallsat_cmg", {"g_g_1": 0.02, "g_g_3": -0.01, "g_e_x": 0.004}),    # delta_dot, omega
])
def test_constant_inputs_take_the_constant_path_and_equal_the_general_path(name, cols):
    m = rmodel.load(name)
    x0 = m.initial_state(q=runs.Q0_EQ336, omega=[0.01, -0.005, 0.002])
    a, b = _both(m, cols, x0)
    # no law callback at all (the integrator holds u); the general path calls it per stage
    assert a.stats["law_calls"] == 0 and b.stats["law_calls"] >= 4 * b.stats["steps"]
    _same_run(a, b, balance=name != "smallsat_cmg")


def test_an_input_doing_work_on_v_keeps_the_law_callback_path():
    m = rmodel.load("smallsat_mw")
    if "f_e_x" not in m.input_names:
        pytest.skip("smallsat_mw has no f_e input")
    x0 = m.initial_state(q=runs.Q0_EQ336)
    a, b = _both(m, {"f_e_x": 0.01, "g_w_2": 0.005}, x0)
    assert a.stats["law_calls"] >= 4 * a.stats["steps"]
    assert np.allclose(a.x, b.x, rtol=1e-10, atol=1e-12)
    assert np.abs(a.W - b.W).max() <= 1e-9 * np.abs(b.W).max()


@pytest.fixture(scope="module")
def gmw4(tmp_path_factory):
    """configs/pyramid4.toml with its CMGs made gimballed momentum wheels (as bench_basilisk.py)."""
    d = tmp_path_factory.mktemp("gmw4")
    text = (REPO / "configs" / "pyramid4.toml").read_text()
    text, n = re.subn(r'(?m)^kind = "cmg"(\s*#.*)?$', 'kind = "gmw"', text)
    text, k = re.subn(r'(?m)^name = "pyramid4"$', 'name = "gmw4"', text)
    assert n == 4 and k == 1
    (d / "gmw4.toml").write_text(text)
    assert main(["generate", str(d / "gmw4.toml"), "--out", str(d / "gen")]) == 0
    return rmodel.load(d / "gen" / "gmw4")


def test_gimballed_wheels_under_constant_torques_equal_the_general_path(gmw4):
    """omega_swr of a gimballed rotor needs a_s(delta): the term bench_basilisk.py exercises."""
    cols = {f"g_g_{i + 1}": v for i, v in enumerate((0.01, -0.005, 0.002, 0.004))}
    cols |= {f"g_w_{i + 1}": v for i, v in enumerate((0.001, 0.002, -0.001, 0.0005))}
    x0 = gmw4.initial_state(q=runs.Q0_EQ336)
    a, b = _both(gmw4, cols, x0, t_final=1.0, dt=1e-3)
    assert a.stats["law_calls"] == 0
    _same_run(a, b)
