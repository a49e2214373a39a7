"""flexmex optimize --final-rate (issue 11): rest-to-spin reorientations.

The rigid spacecraft of tests/test_optimize.py (hub + three orthogonal momentum wheels), a slew
about its principal z axis that ends spinning about z: verified by the replay in the full model,
the final rate on target, the cluster holding the spin's momentum (total angular momentum
conserved at zero), and the known minimum-effort optimum (a cubic Hermite angle); bad input."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from test_optimize import rigid_dir  # noqa: F401  (the generated rigid1 model, a fixture)

W_F = 0.02          # rad/s about z at T
DEG = 30.0
T = 20.0


@pytest.fixture(scope="module")
def spun(rigid_dir, tmp_path_factory):
    """One run of the command, as a user would: rigid1 30 deg about z in 20 s, ending at 0.02 rad/s about z."""
    from flexmex.runtime.cli import main

    out = tmp_path_factory.mktemp("spin") / "out"
    rc = main(["optimize", str(rigid_dir), "--slew", f"z:{DEG:g}", "--time", f"{T:g}",
               "--final-rate", f"0,0,{W_F:g}", "--minimize", "effort", "--intervals", "12",
               "--out", str(out), "--quiet"])
    d = out / "rigid1_optimize"
    return rc, d


def test_rest_to_spin_verified_by_the_replay(spun):
    rc, d = spun
    assert rc == 0
    s = json.loads((d / "summary.json").read_text())
    assert s["verified"] is True
    assert s["final_rate_rad_s"] == [0.0, 0.0, W_F]
    r = s["replay"]
    assert r["target_body_rates_rad_s"] == [0.0, 0.0, W_F]
    assert r["final_attitude_error_deg"] <= 0.01
    om = np.array(r["final_body_rates_rad_s"])
    assert np.abs(om - [0.0, 0.0, W_F]).max() <= r["rate_tolerance_rad_s"]     # observed 1e-16
    assert abs(om[2]) > 100 * r["rate_tolerance_rad_s"]          # it spins: a rest-to-rest check would fail
    # the seed's (rest-to-rest) laws are not flown against a spin target, and the summary says so
    assert list(s["comparison"]) == ["optimal (replayed)"]
    assert any("skipped" in n for n in s["notes"])


def test_cluster_holds_the_spin_momentum(spun):
    """Total angular momentum is conserved from rest (no external torque): at T the wheels' cluster
    momentum h_c = -J omega(T) = -J w_f (J the locked inertia, the model's outputs), to 1e-9
    relative (observed 2e-16), the system momentum states h stay 0; and the rigid minimum-effort
    rest-to-spin optimum about a principal axis is the cubic Hermite angle
    theta = theta_f (3 tau^2 - 2 tau^3) + w_f T (tau^3 - tau^2) (replay, 12 intervals: observed 4.5e-4
    of theta_f)."""
    _, d = spun
    z = np.load(d / "trajectory.npz")
    on, sn = list(z["output_names"]), list(z["state_names"])
    y, x = z["y"][-1], z["x"]
    om = np.array([y[on.index(f"omega_{a}")] for a in "xyz"])
    hc = np.array([y[on.index(f"h_c_{a}")] for a in "xyz"])
    j = [y[on.index(n)] for n in ("J_xx", "J_xy", "J_xz", "J_yy", "J_yz", "J_zz")]
    J = np.array([[j[0], j[1], j[2]], [j[1], j[3], j[4]], [j[2], j[4], j[5]]])
    wf = np.array([0.0, 0.0, W_F])
    Hs = np.linalg.norm(J @ wf)
    assert np.linalg.norm(J @ om + hc) <= 1e-9 * Hs
    assert np.linalg.norm(hc + J @ wf) <= 1e-3 * Hs              # rate on target (tolerance 8.7e-6 / 0.02)
    assert np.linalg.norm(hc) > 0.9 * Hs                          # the cluster does hold it
    assert np.abs(x[-1, [sn.index(f"h_{a}") for a in "xyz"]]).max() <= 1e-12 * Hs
    t = z["t"]
    tau = t / t[-1]
    th = 2 * np.arctan2(x[:, sn.index("q_3")], x[:, sn.index("q_0")])
    th_f = math.radians(DEG)
    ref = th_f * (3 * tau ** 2 - 2 * tau ** 3) + W_F * T * (tau ** 3 - tau ** 2)
    assert np.abs(th - ref).max() < 0.045 * th_f                  # 100x the observed
    rest = th_f * (3 * tau ** 2 - 2 * tau ** 3)                   # the rest-to-rest cubic is not it
    assert np.abs(th - rest).max() > 0.1 * th_f


@pytest.mark.parametrize("rate, extra, words", [
    ("0,0", [], "three numbers"),
    ("0,0,0.1,0", [], "three numbers"),
    ("0,0,nan", [], "finite"),
    ("0,0,x", [], "not a number"),
    ("0,0,0.01", ["--time-max", "60", "--minimize", "time"], "not supported"),
])
def test_bad_final_rate_exit_2(rate, extra, words, tmp_path, capsys):
    from flexmex.runtime.cli import main

    tm = [] if extra else ["--time", "60"]
    rc = main(["optimize", "smallsat_mw", "--slew", "z:30", *tm, *extra, "--final-rate", rate, "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("flexmex: error: ") and "--final-rate" in lines[0] \
        and words in lines[0], err
    assert not any(tmp_path.iterdir())
