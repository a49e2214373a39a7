"""The seed's examples as scenarios: definitions, custom runs, reproduction on disk, the report."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import mainjob, runs, sim
from flexmex.runtime.reproduction import report, scenarios
from flexmex.runtime.cli import UsageError, main
from flexmex.runtime.model import load

REPO = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.skipif(not (REPO / "generated" / "pyramid4" / "manifest.json").is_file(),
                                reason="generated/ not present (run 'flexmex generate')")

EXPECTED = {"fig4_sda_vs_sr", "fig5_6_avoidance_case1", "fig5_6_avoidance_case2", "fig5_6_avoidance_case3",
            "fig9_11_mw_spm_vs_direct", "fig12_13_mw_lyapunov_spw", "fig14_15_cmg_spm_vs_direct",
            "fig16_18_cmg_four_laws", "fig19_20_hubble_lyapunov_spw"}
SUMMARY_KEYS = {"final_attitude_error_deg", "peak_omega_deg_s", "peak_gimbal_rate_deg_s", "min_sigma33",
                "near_singular_intervals_s", "cluster_norm_deviation_Nms", "energy_balance_residual_J",
                "energy_balance_residual_rel", "inertial_momentum_drift_rel"}


def test_every_seed_example_is_a_scenario():
    assert set(scenarios.SCENARIOS) == EXPECTED
    for name, s in scenarios.SCENARIOS.items():
        assert s.title and s.figures and s.runs and s.claims, name
        assert all(src for _, _, src in s.parameters), name          # every number has a source
        assert len({r.label for r in s.runs}) == len(s.runs)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_run_packs(name):
    """Each run's law and parameters are accepted by the driver set-up (no simulation)."""
    s = scenarios.SCENARIOS[name]
    m = load(s.spacecraft)
    x0 = scenarios.initial_state(m, s)
    for run in s.runs:
        pk = sim.pack_law(m, run.law, run.law_params, x0)
        u, aux = sim.eval_law(m, run.law, None, x0, packed=pk)
        assert aux["rc"] == 0 and np.all(np.isfinite(u)), (name, run.label, aux["rc"])


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_scenario_conserves_momentum_and_balances_energy(name):
    """No scenario applies an external load (the laws act through the devices' internal
    torques): the inertial angular momentum R(q) h stays constant and E(t) - E(0) equals the
    work of the inputs, int power dt (seed eqs. 105-108), to the integrator's accuracy, in
    every run of every scenario."""
    scen, model, data = scenarios.run_scenario(name)
    assert set(data) == {r.label for r in scen.runs}
    for label, rd in data.items():
        ext = [model.input_index(f"{f}_{a}") for f in ("g_e", "f_e") for a in "xyz"]
        assert np.all(rd.result.u[:, ext] == 0.0), label                   # no external torque or force
        m = rd.m
        assert m["inertial_momentum_drift_rel"] < 1e-12, (label, m["inertial_momentum_drift_rel"])
        assert m["energy_balance_residual_rel"] < 1e-9, (label, m["energy_balance_residual_rel"])
        assert np.ptp(rd.result.W) > 0.0, label                  # the inputs did work


def test_table_values_reach_the_runs():
    s = scenarios.SCENARIOS["fig4_sda_vs_sr"]
    for run in s.runs:
        assert run.law_params["l_r"] == [0.0, -0.5, 0.5] and run.law_params["K_delta"] == 100.0   # Table 2
        assert run.law_params["alpha0"] == 0.5
    c3 = scenarios.SCENARIOS["fig5_6_avoidance_case3"].runs[0].law_params
    assert c3["alpha0"] == 0.5 and c3["k0"] == 1.0 and c3["q_f"] == [0.0, 0.0, 0.0, 1.0]        # Table 3
    four = {r.label: r.law_params for r in scenarios.SCENARIOS["fig16_18_cmg_four_laws"].runs}
    assert all(p["k0"] == 0.35 and p["t_r"] == 20.0 for p in four.values())                      # Sec. 6.1.4
    assert four["case 2"]["alpha0"] == 0.1 and four["case 4"]["k_sigma"] == 10.0
    assert four["case 3"]["omega_n"] == pytest.approx(0.02 * np.pi)


def test_reproduce_writes_everything(tmp_path):
    out = tmp_path / "out"
    summ = scenarios.reproduce(["fig4_sda_vs_sr"], out=out)
    d = out / "fig4_sda_vs_sr"
    names = sorted(p.name for p in d.iterdir())
    assert {"summary.json", "sr.npz", "sda.npz", "fig4_torques.png"} <= set(names)
    assert not [n for n in names if n.endswith(".tmp")]
    js = json.loads((d / "summary.json").read_text())
    assert js["scenario"] == "fig4_sda_vs_sr"
    assert js["runs"].keys() == summ["fig4_sda_vs_sr"]["runs"].keys()
    for lab, r in js["runs"].items():
        assert SUMMARY_KEYS <= set(r["metrics"]), lab
        assert r["metrics"]["energy_balance_residual_rel"] < 1e-9
        assert r["metrics"]["inertial_momentum_drift_rel"] < 1e-9
    assert {c["verdict"] for c in js["claims"]} <= {"agrees", "partly", "differs", "n/a"}
    assert all(c["verdict"] == "agrees" for c in js["claims"])      # Sec. 5.4.1 reproduces
    z = np.load(d / "sda.npz")
    m = load("pyramid4")
    assert list(z["state_names"]) == m.states and list(z["output_names"]) == m.output_names
    assert z["x"].shape == (len(z["t"]), m.nx) and z["t"][-1] == pytest.approx(5.0)
    rep = (out / "REPORT.md").read_text()
    assert "fig4_sda_vs_sr" in rep and "the SDA law produces zero error in the plane" in rep
    assert "fig4_sda_vs_sr/fig4_torques.png" in rep


def test_unknown_scenario_is_a_usage_error(tmp_path):
    with pytest.raises(UsageError, match="unknown scenario"):
        scenarios.reproduce(["fig99"], out=tmp_path)
    assert main(["reproduce", "fig99", "--out", str(tmp_path), "--quiet"]) == 2


def test_custom_run(tmp_path):
    s = runs.simulate("smallsat_cmg", "lyapunov", t_final=20.0,
                           overrides={"k0": 2.0, "K_delta": 10.0, "EI_1": 0.004, "q0_0": 0.95, "dt": 0.02},
                           out=tmp_path)
    d = tmp_path / "smallsat_cmg_lyapunov"
    assert (d / "trajectory.npz").is_file() and (d / "summary.json").is_file() and (d / "reorientation.png").is_file()
    assert s["model_overrides"] == {"EI_1": 0.004} and s["law_params"]["k0"] == 2.0
    assert "peak_omega_deg_s" in str(s)
    with pytest.raises(UsageError, match="unknown --set key 'bogus'"):
        runs.simulate("smallsat_cmg", "lyapunov", 1.0, {"bogus": 1.0}, tmp_path)
    with pytest.raises(UsageError, match="unit vector"):
        runs.simulate("smallsat_cmg", "lyapunov", 1.0, {"a_g_1_x": 0.5}, tmp_path)
    with pytest.raises(UsageError, match="unknown law"):
        runs.simulate("smallsat_cmg", "fly", 1.0, {}, tmp_path)
    assert main(["simulate", "smallsat_mw", "--law", "spm", "--t-final", "12", "--set", "dt=0.02",
                 "--out", str(tmp_path), "--quiet"]) == 0


def test_report_without_results(tmp_path):
    text = report.render(tmp_path, notes=["a note"])
    assert "a note" in text and "No scenario" in text


def test_mainjob_run_writes_the_report(tmp_path, monkeypatch):
    monkeypatch.setattr(mainjob, "step_check", lambda out, notes: notes.append("check: stubbed"))
    monkeypatch.setattr(mainjob, "step_generated", lambda notes, out=None: notes.append("generated: stubbed"))
    monkeypatch.setattr(mainjob, "MAIN_SCENARIO", "fig4_sda_vs_sr")
    path = mainjob.run(tmp_path)
    text = path.read_text()
    assert path == tmp_path / "REPORT.md" and "check: stubbed" in text and "fig4_sda_vs_sr" in text
