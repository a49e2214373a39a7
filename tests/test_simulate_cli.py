"""The simulate command a new user can drive (issue 8, sec. 5).

* ``flexmex simulate --help`` and ``flexmex simulate SPACECRAFT --list`` name every law and every
  kind of ``--set`` key with units and defaults (a model parameter such as I_tw_2 from the
  manifest), and the default start; an unknown key gets the key kinds and the nearest keys.
* Open-loop inputs: a constant ``--input`` and a CSV table (``--inputs``, held or linear) drive
  the compiled driver; the trajectories agree with the same inputs integrated by the generated
  CasADi functions under CVODES; a bad table is one line and exit 2, with nothing written.
* The printed summary warns of a near-singular interval; plots name devices and appendages.
* The frame conventions are in the manifest and the .h, and say what the model does.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import inputs as inmod
from flexmex.runtime import model as rmodel
from flexmex.runtime import runs, sim
from flexmex.runtime.cli import main

REPO = Path(__file__).resolve().parent.parent
PY = [sys.executable, "-m", "flexmex.runtime.cli"]


def _run(args, cwd=REPO):
    return subprocess.run(PY + list(args), cwd=cwd, capture_output=True, text=True)


def _one_error_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("flexmex: error: "), err
    assert "Traceback" not in err
    return lines[0]


@pytest.fixture(scope="module")
def mw():
    return rmodel.load("smallsat_mw")


# ============================================================================ --help, --list, unknown keys

def test_help_lists_every_law_and_key_kind():
    proc = _run(["simulate", "--help"])
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    for law in sim.LAWS:
        assert f"\n  {law} " in out, law
    for name in sim.LAW_PARAM_NAMES:                         # every law parameter, by name
        assert f"\n  {name} " in out, name
    for base in runs.INITIAL_KEYS:                      # every initial condition
        assert f"\n  {base}_* " in out, base
    for k in runs.RUN_KEYS:
        assert f"\n  {k} " in out, k
    assert "I_tw_2 [kg m^2]" in out and "--list" in out      # model parameters: where to find them
    assert "default start" in out and "eq. 336" in out and "0.1423" in out
    assert "--input NAME=VALUE" in out and "--inputs FILE.csv" in out and "--linear" in out
    # units and defaults of the law parameters are printed, e.g. k0 [N m] = 1.0, K_delta [1/s] = 10
    assert any(ln.split()[:3] == ["k0", "N", "m"] and "1.0" in ln for ln in out.splitlines())
    assert any(ln.split()[:3] == ["K_delta", "1/s", "10"] for ln in out.splitlines())


def test_law_parameter_table_is_complete():
    assert set(sim.LAW_PARAM_DOC) == set(sim.LAW_PARAM_NAMES)
    for name, (unit, default, laws, meaning) in sim.LAW_PARAM_DOC.items():
        assert unit and default and meaning, name
        assert set(laws) <= set(sim.LAWS), name
    assert set(sim.LAW_DOC) == set(sim.LAWS)
    assert set(runs.INITIAL_DOC) == set(runs.INITIAL_KEYS)
    assert set(runs.RUN_DOC) == set(runs.RUN_KEYS)


def test_list_gives_each_law_the_parameters_it_reads_on_this_cluster():
    """--list knows the cluster: on momentum wheels the Lyapunov law reads no CMG steering
    parameter and the torque law does not fly (sim.LAW_PARAMS, the rule simulate enforces)."""
    proc = _run(["simulate", "smallsat_mw", "--list"])
    assert proc.returncode == 0, proc.stderr
    by_law = {}
    lines = proc.stdout.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith("Law parameters"))
    for ln in lines[start + 1:]:
        if ln.startswith("  name "):
            break
        head = ln.split()
        if ln.startswith("  ") and head and head[0] in sim.LAWS and not ln.startswith("   "):
            law, words = head[0], head[1:]
            by_law[law] = set(words)
        elif head:
            by_law[law] |= set(head)
    assert by_law["lyapunov"] == set(sim.LAW_PARAMS["lyapunov"]["mw"]), by_law["lyapunov"]
    assert "inverse" not in by_law["lyapunov"] and "dist" in by_law["lyapunov"]
    assert by_law["torque"] == {"(does", "not", "fly", "this", "cluster)"}


def test_list_shows_every_key_of_the_spacecraft_with_units():
    proc = _run(["simulate", "smallsat_cmg", "--list"])        # no --law needed
    assert proc.returncode == 0, proc.stderr
    rows = {ln.split()[0]: ln for ln in proc.stdout.splitlines() if ln.startswith("  ") and ln.split()}
    man = json.loads((REPO / "generated" / "smallsat_cmg" / "manifest.json").read_text())
    for p in man["parameters"]:                                # every model parameter, unit and default
        assert p["name"] in rows, p["name"]
        assert f"  {p['unit']}  " in rows[p["name"]] and f"{p['default']:g}" in rows[p["name"]], p["name"]
    assert rows["I_tw_2"].split()[1:4] == ["kg", "m^2", "0.03"]
    assert rows["EI_1"].split()[1:3] == ["N", "m^2"]
    for k in ("q0_0", "q0_3", "omega0_z", "delta0_1", "delta0_3", "delta_dot0_2", "nu0_5", "mu0_0"):
        assert k in rows, k
    assert "cmg1" in rows["delta0_1"] and "beam3, mode 2" in rows["nu0_5"]
    for i in man["inputs"]:
        assert i["name"] in rows and i["unit"] in rows[i["name"]]
    on_cmgs = {n for law in sim.LAWS for n in (sim.law_param_names(law, {"cmg"}) or ())}
    for name in on_cmgs:                                       # every law parameter this cluster's laws read
        assert name in rows, name
    assert "dist" not in rows and "dist" in sim.LAW_PARAM_NAMES      # a wheel-only parameter is not listed
    for k in runs.RUN_KEYS:
        assert k in rows
    assert "default start" in proc.stdout


def test_simulate_without_law_is_a_usage_error(capsys, tmp_path):
    assert main(["simulate", "smallsat_mw", "--out", str(tmp_path / "o"), "--quiet"]) == 2
    line = _one_error_line(capsys.readouterr().err)
    assert "--law is required" in line and "--list" in line
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("key, nearest", [("I_tw2", "I_tw_2"), ("k00", "k0"), ("omega0_q", None), ("delta0_1", None),
                                          ("nu0_9", None)])
def test_unknown_key_names_the_kinds_and_the_nearest(capsys, tmp_path, key, nearest):
    out = tmp_path / "o"
    assert main(["simulate", "smallsat_mw", "--law", "none", "--set", f"{key}=1", "--out", str(out), "--quiet"]) == 2
    line = _one_error_line(capsys.readouterr().err)
    if key == "omega0_q":          # an initial-condition key with a bad index has its own message
        assert "initial condition 'omega0_q'" in line and "omega0 keys: omega0_x..omega0_z" in line
    elif key == "delta0_1":        # smallsat_mw's wheels have no gimbal angle state
        assert "initial condition 'delta0_1'" in line and "has no gimballed devices" in line
    elif key == "nu0_9":           # 3 beams x 2 modes: nu0_0..nu0_5
        assert "initial condition 'nu0_9'" in line and "nu0 keys: nu0_0..nu0_5" in line
    else:
        assert f"unknown --set key {key!r}" in line and f"nearest: {nearest}" in line
        for kind in ("law parameters", "initial conditions", "run keys", "model parameters"):
            assert kind in line
        assert "flexmex simulate smallsat_mw --list" in line
    assert not out.exists()


# ============================================================================ constant inputs

def _npz(out: Path, name: str):
    d = np.load(out / name / "trajectory.npz")
    return d, list(d["state_names"]), list(d["input_names"])


def test_constant_spin_torque_changes_the_rotor_momentum_by_torque_times_time(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["simulate", "smallsat_mw", "--law", "none", "--input", "g_w_1=0.01", "--t-final", "2",
                 "--out", str(out), "--quiet"]) == 0
    d, sn, un = _npz(out, "smallsat_mw_none")
    h1, h2 = d["x"][:, sn.index("h_swa_1")], d["x"][:, sn.index("h_swa_2")]
    # h_swa_dot = g_w (the absolute spin momentum of a wheel changes by its motor torque only)
    assert abs((h1[-1] - h1[0]) - 0.01 * 2.0) < 1e-12
    assert np.allclose(h1 - h1[0], 0.01 * d["t"], rtol=0, atol=1e-12)
    assert np.all(h2 == h2[0])
    assert np.all(d["u"][:, un.index("g_w_1")] == 0.01) and np.all(d["u"][:, un.index("g_w_2")] == 0.0)
    # the motor's work is in the energy balance: E(t) - E(0) = W(t)
    summ = json.loads((out / "smallsat_mw_none" / "summary.json").read_text())
    assert summ["inputs"]["constant"] and summ["inputs"]["columns"] == ["g_w_1"]
    assert summ["metrics"]["work_J"] > 0 and summ["metrics"]["energy_balance_residual_rel"] < 1e-9


# ============================================================================ schedules vs CasADi

T_ROWS = np.array([0.0, 0.55, 1.25, 2.05, 2.75])         # between the samples (t_out = 0.1)
COLS = {"g_w_1": [0.05, -0.03, 0.0, 0.02, 0.0], "g_e_y": [0.0, 0.01, 0.02, -0.01, 0.0],
        "g_w_3": [0.01, 0.01, -0.04, 0.0, 0.03]}
T_FINAL = 3.0


def _write_csv(path: Path) -> bytes:
    lines = ["# a torque history from another tool", "t, " + ", ".join(COLS)]
    lines += [", ".join([repr(float(t))] + [repr(float(COLS[c][k])) for c in COLS]) for k, t in enumerate(T_ROWS)]
    data = ("\n".join(lines) + "\n").encode()
    path.write_bytes(data)
    return data


def _table(model) -> np.ndarray:
    U = np.zeros((T_ROWS.size, model.nu))
    for c, v in COLS.items():
        U[:, model.input_index(c)] = v
    return U


def _casadi_reference(model, x0, times, interp):
    """The same inputs integrated by the generated CasADi rhs under CVODES (rtol 1e-12),
    interval by interval between the table's rows and the sample times: held -> u constant on
    each interval; linear -> a CasADi 'linear' interpolant of t inside the ODE."""
    import casadi as ca

    f = model.casadi_functions(jacobians=False)["rhs"]
    U = _table(model)
    x = ca.SX.sym("x", model.nx)
    u = ca.SX.sym("u", model.nu)
    p = ca.SX.sym("p", model.np)
    t = ca.SX.sym("t")
    opts = {"abstol": 1e-13, "reltol": 1e-12}
    if interp == "hold":
        dae = {"x": x, "p": ca.vertcat(u, p), "ode": f(x, u, p)}
    else:
        tc = ca.fmin(ca.fmax(t, T_ROWS[0]), T_ROWS[-1])
        ue = ca.vertcat(*[ca.interpolant(f"u{i}", "linear", [T_ROWS], U[:, i])(tc) for i in range(model.nu)])
        dae = {"t": t, "x": x, "p": p, "ode": f(x, ue, p)}
    pts = np.union1d(times, T_ROWS[T_ROWS < times[-1]])
    z = np.array(x0, float)
    at = {float(pts[0]): z.copy()}
    for a, b in zip(pts[:-1], pts[1:]):
        if interp == "hold":
            k = int(np.searchsorted(T_ROWS, a, side="right")) - 1
            I = ca.integrator("ref", "cvodes", dae, 0.0, float(b - a), opts)
            z = np.asarray(I(x0=z, p=np.concatenate([U[k], model.params]))["xf"]).ravel()
        else:
            I = ca.integrator("ref", "cvodes", dae, float(a), [float(b)], opts)
            z = np.asarray(I(x0=z, p=model.params)["xf"]).ravel()
        at[float(b)] = z.copy()
    return np.array([at[float(tt)] for tt in times])


def _compare(model, d, x0, interp):
    ref = _casadi_reference(model, x0, d["t"], interp)
    scale = np.maximum(1.0, np.abs(ref).max(axis=0))
    return float(np.max(np.abs(d["x"] - ref) / scale))


@pytest.mark.parametrize("interp", ["hold", "linear"])
def test_csv_schedule_drives_the_run_as_casadi_integrates_it(mw, tmp_path, capsys, interp):
    csv = tmp_path / "torques.csv"
    data = _write_csv(csv)
    out = tmp_path / "o"
    args = ["simulate", "smallsat_mw", "--law", "none", "--inputs", str(csv), f"--{interp}",
            "--t-final", str(T_FINAL), "--set", "omega0_x=0.01", "--set", "omega0_z=0.005",
            "--set", "dt=0.01", "--set", "t_out=0.1", "--out", str(out), "--quiet"]
    assert main(args) == 0
    assert csv.read_bytes() == data                                   # the user's file untouched
    d, sn, un = _npz(out, "smallsat_mw_none")
    x0 = mw.initial_state(q=runs.Q0_EQ336, omega=[0.01, 0.0, 0.005])
    assert np.allclose(d["x"][0], x0, rtol=0, atol=1e-15)
    # the recorded inputs are the table's (held: the row in force; linear: interpolated)
    sched = inmod.InputSchedule(T_ROWS, _table(mw), interp)
    assert np.allclose(d["u"], np.array([sched.at(t) for t in d["t"]]), rtol=0, atol=1e-15)
    # the rotors and the attitude moved
    assert np.ptp(d["x"][:, sn.index("h_swa_1")]) > 1e-2 and np.ptp(d["x"][:, sn.index("q_1")]) > 1e-4
    err = _compare(mw, d, x0, interp)
    # observed ~5e-11 (RK4 at dt = 0.01 and CVODES at 1e-12); a held row evaluated at the wrong side of
    # its breakpoint in the step that ends there (the bug this guards) gives ~2e-5
    assert err < 1e-8, err
    summ = json.loads((out / "smallsat_mw_none" / "summary.json").read_text())
    assert summ["inputs"]["rows"] == 5 and summ["inputs"]["interpolation"] == interp
    assert summ["inputs"]["sha256"] and len(summ["notes"]) == 1 and "ends at t = 2.75 s" in summ["notes"][0]


@pytest.mark.parametrize("method", ["dp54", "cvodes"])
def test_held_schedule_with_the_other_integrators(mw, method):
    """DP5 restarts at each row, so no step straddles a jump (without the restarts, at
    rtol = 1e-6: error 7.5e-7 and 43 rejected steps); CVODES samples the table every dt."""
    x0 = mw.initial_state(q=runs.Q0_EQ336, omega=[0.01, 0.0, 0.005])
    sched = inmod.InputSchedule(T_ROWS, _table(mw), "hold")
    if method == "dp54":
        kw, bound = dict(rtol=1e-6, atol=1e-8, t_out=0.1), 1e-7       # observed 6.3e-10
    else:
        kw, bound = dict(rtol=1e-11, atol=1e-13, t_out=0.1, dt=0.01), 1e-8
    r = sim.simulate(mw, "none", {}, x0, T_FINAL, method=method, inputs=sched, **kw)
    err = _compare(mw, {"t": r.t, "x": r.x}, x0, "hold")
    assert err < bound, err
    if method == "dp54":
        assert r.stats["rejected"] <= 5, r.stats


def test_table_in_the_driver_equals_the_reference_at_the_breakpoints(mw):
    """fx_sched_add (laws.c) through fx_drv_eval_law: at a row's time the row itself (a call at
    a step's start takes the value after the jump), between rows held or interpolated."""
    x0 = mw.initial_state()
    for interp in ("hold", "linear"):
        sched = inmod.InputSchedule(T_ROWS, _table(mw), interp)
        pk = sim.pack_law(mw, "none", {}, x0, inputs=sched)
        for t in [0.0, 0.25, 0.5, 0.5 + 1e-12, 1.2 - 1e-6, 1.2, 2.35, 2.7, 5.0]:
            u, _ = sim.eval_law(mw, "none", {}, x0, t=t, packed=pk)
            assert np.array_equal(u, sched.at(t)) if interp == "hold" else np.allclose(u, sched.at(t), rtol=0,
                                                                                        atol=1e-17), (interp, t)
            if interp == "hold":
                k = int(np.searchsorted(T_ROWS, t + 1e-9, side="right")) - 1
                assert np.array_equal(u, _table(mw)[k]), t


def test_a_short_table_holds_its_last_row_and_says_so(tmp_path, capsys):
    csv = tmp_path / "short.csv"
    csv.write_text("t,g_w_2\n0,0.02\n0.5,0.01\n")
    out = tmp_path / "o"
    assert main(["simulate", "smallsat_mw", "--law", "none", "--inputs", str(csv), "--t-final", "1.5",
                 "--out", str(out), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "note: inputs:" in text and "ends at t = 0.5 s" in text and "held to t_final = 1.5 s" in text
    d, sn, un = _npz(out, "smallsat_mw_none")
    h = d["x"][:, sn.index("h_swa_2")]
    assert abs((h[-1] - h[0]) - (0.02 * 0.5 + 0.01 * 1.0)) < 1e-12


# ============================================================================ bad tables, bad inputs

BAD = {
    "unknown column": ("t, g_w_1, g_q_7\n0, 0, 0\n", ["column 'g_q_7'", "not an input of smallsat_mw", "line 1"]),
    "nearest input": ("t, g_w1\n0, 0\n", ["column 'g_w1'", "nearest: g_w_1"]),
    "no time column": ("time, g_w_1\n0, 0\n", ["no time column 't'"]),
    "repeated column": ("t, g_w_1, g_w_1\n0, 0, 0\n", ["'g_w_1' appears twice"]),
    "time not increasing": ("t, g_w_1\n0, 0\n1, 0\n1, 1\n", ["line 4", "does not increase"]),
    "time decreasing": ("t, g_w_1\n0, 0\n2, 0\n1, 1\n", ["line 4", "t = 1 s does not increase"]),
    "nan": ("t, g_w_1\n0, 0\n1, nan\n", ["line 3", "column 'g_w_1'", "not finite"]),
    "inf time": ("t, g_w_1\n0, 0\ninf, 1\n", ["line 3", "column 't'", "not finite"]),
    "not a number": ("t, g_w_1\n0, 0\n1, 1e-3x\n", ["line 3", "'1e-3x' is not a number"]),
    "empty value": ("t, g_w_1\n0, \n", ["line 2", "empty value"]),
    "field count": ("t, g_w_1\n0, 0, 3\n", ["line 2", "3 fields, the header has 2"]),
    "empty file": ("# nothing\n\n", ["empty"]),
    "no rows": ("t, g_w_1\n", ["no rows after the header"]),
    "starts late": ("t, g_w_1\n0.5, 0\n1, 1\n", ["first row is at t = 0.5 s", "add a row at t = 0"]),
    "off the step grid": ("t, g_w_1\n0, 0\n0.125, 1\n", ["row 2", "not on the step grid of dt = 0.01 s"]),
    "not utf-8": (b"t, g_w_1\n0, \xff\n", ["not UTF-8"]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_table_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, case):
    text, wants = BAD[case]
    csv = tmp_path / "in.csv"
    csv.write_bytes(text if isinstance(text, bytes) else text.encode())
    before = csv.read_bytes()
    out = tmp_path / "o"
    rc = main(["simulate", "smallsat_mw", "--law", "none", "--inputs", str(csv), "--t-final", "1",
               "--out", str(out), "--quiet"])
    line = _one_error_line(capsys.readouterr().err)
    assert rc == 2
    assert str(csv) in line
    for w in wants:
        assert w in line, (w, line)
    assert csv.read_bytes() == before and not out.exists()


@pytest.mark.parametrize("args, wants", [
    (["--input", "g_w_9=1"], ["--input g_w_9", "not an input of smallsat_mw"]),
    (["--input", "g_w_1"], ["expected NAME=VALUE"]),
    (["--input", "g_w_1=fast"], ["--input g_w_1", "'fast' is not a number"]),
    (["--input", "g_w_1=inf"], ["--input g_w_1", "not finite"]),
    (["--input", "g_w_1=1", "--input", "g_w_1=2"], ["given twice"]),
    (["--linear"], ["--linear", "--inputs FILE.csv"]),
    (["--inputs", "{csv}", "--linear", "--method", "cvodes"], ["linear inputs with --method cvodes"]),
    (["--inputs", "{csv}", "--input", "g_w_1=1"], ["--input g_w_1", "a column 'g_w_1' too"]),
    (["--inputs", "{missing}"], ["no such file"]),
    (["--inputs", "{dir}"], ["not a regular file"]),
])
def test_bad_inputs_are_one_line_exit_2(tmp_path, capsys, args, wants):
    csv = tmp_path / "ok.csv"
    csv.write_text("t, g_w_1\n0, 0\n0.5, 1\n")
    sub = {"{csv}": str(csv), "{missing}": str(tmp_path / "nope.csv"), "{dir}": str(tmp_path)}
    args = [sub.get(a, a) for a in args]
    out = tmp_path / "o"
    rc = main(["simulate", "smallsat_mw", "--law", "none", "--t-final", "1", "--out", str(out), "--quiet"] + args)
    line = _one_error_line(capsys.readouterr().err)
    assert rc == 2
    for w in wants:
        assert w in line, (w, line)
    assert not out.exists()


# ============================================================================ near-singular warning

@pytest.mark.parametrize("t_final, warned", [("3", True), ("1", False)])
def test_summary_warns_of_a_near_singular_interval(tmp_path, t_final, warned):
    """pyramid4 from delta_1 = 1.2 rad (the other gimbals at Table 2's angles) with a constant
    gimbal torque: gimbal 1 turns through the singular configuration of Table 2 at ~2.1 s."""
    out = tmp_path / "o"
    proc = _run(["simulate", "pyramid4", "--law", "none", "--set", "delta0_1=1.2", "--input", "g_g_1=-0.02",
                 "--t-final", t_final, "--out", str(out), "--quiet"])
    assert proc.returncode == 0, proc.stderr
    summ = json.loads((out / "pyramid4_none" / "summary.json").read_text())
    m = summ["metrics"]
    warn = [ln for ln in proc.stdout.splitlines() if ln.startswith("warning: near-singular")]
    if warned:
        assert m["min_sigma33"] < runs.NEAR_SINGULAR and m["near_singular_intervals_s"]
        a, b = m["near_singular_intervals_s"][0]
        assert 0 < a < b < float(t_final)                    # entered and left during the run
        assert len(warn) == 1 and f"sigma33 (eq. 280) < {runs.NEAR_SINGULAR}" in warn[0]
        assert f"{a:g}-{b:g} s" in warn[0] and summ["warnings"] == [warn[0][len("warning: "):]]
    else:
        assert m["min_sigma33"] > runs.NEAR_SINGULAR and not m["near_singular_intervals_s"]
        assert warn == [] and summ["warnings"] == []


# ============================================================================ plots by name

def test_plots_label_devices_and_appendages_by_their_names(tmp_path, monkeypatch):
    from flexmex.runtime import plots

    texts: list[str] = []
    save = plots._save

    def record(fig, path):
        for ax in fig.axes:
            texts.append(ax.get_title())
            leg = ax.get_legend()
            if leg is not None:
                texts.extend(t.get_text() for t in leg.get_texts())
        return save(fig, path)

    monkeypatch.setattr(plots, "_save", record)
    runs.simulate("smallsat_mw", "lyapunov", t_final=1.0, out=tmp_path, progress=False)
    m = rmodel.load("smallsat_mw")
    for d in m.devices:                                       # mw1, mw2, mw3
        assert any(t.endswith(f" {d.name}") for t in texts), (d.name, texts)
    for a in m.appendage_names:                               # beam1, beam2, beam3
        assert any(t.startswith(f"{a} ") for t in texts), (a, texts)


# ============================================================================ conventions

def _hamilton(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return np.array([a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3, a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
                     a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1, a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0])


@pytest.mark.parametrize("name", ["pyramid4", "smallsat_mw", "smallsat_cmg", "hubble"])
def test_conventions_are_in_the_manifest_and_the_header(name):
    d = REPO / "generated" / name
    conv = json.loads((d / "manifest.json").read_text())["conventions"]
    h = (d / f"{name}.h").read_text()
    assert set(conv) == {"frames", "quaternion", "gimbal", "hub"}
    flat = " ".join(h.replace("\n *  ", " ").split())
    for text in conv.values():                               # the header says the same, word for word
        assert " ".join(text.split()) in flat
    q, g, hub = conv["quaternion"], conv["gimbal"], conv["hub"]
    assert "scalar first" in q and "Hamilton" in q and "body frame relative to the inertial frame" in q
    assert "q_dot = 1/2 q (x) (0, omega)" in q
    assert "a_s = cos(delta) a_s0 - sin(delta) a_t0" in g and "a_t0 = a_s0 x a_g" in g
    assert "appendages' rigid mass and inertia are not in them" in hub


def test_conventions_say_what_the_model_does():
    """The statements checked against the compiled model: q_dot = 1/2 q (x) (0, omega) at a
    random state; the gimbal sign in the cluster momentum; the hub excludes the appendages
    (Phi's (v, v) block is the hub mass plus every beam's rho l)."""
    rng = np.random.default_rng(8)
    m = rmodel.load("smallsat_cmg")
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w = rng.normal(size=3) * 0.1
    delta = rng.uniform(-1, 1, size=len(m.gimballed))
    x = m.initial_state(q=q, omega=w, delta=delta)
    xd = m.rhs(x)
    qd = np.array([xd[m.state_index(f"q_{i}")] for i in range(4)])
    assert np.allclose(qd, 0.5 * _hamilton(q, np.r_[0.0, w]), rtol=0, atol=1e-15)
    # gimbal sign: at rest (omega = 0, delta_dot = 0) the cluster momentum is sum a_s(delta) h_swr
    x0 = m.initial_state(delta=delta)
    y = m.outputs(x0)
    hc = np.array([y[m.output_index(f"h_c_{a}")] for a in "xyz"])
    want = np.zeros(3)
    for dv, dl in zip(m.devices, delta):
        a_s0, a_g = m.vector_param(f"a_s0_{dv.index}"), m.vector_param(f"a_g_{dv.index}")
        a_t0 = np.cross(a_s0, a_g)
        want += (np.cos(dl) * a_s0 - np.sin(dl) * a_t0) * m.param(f"I_sw_{dv.index}") * m.param(f"omega_swr_{dv.index}")
    assert np.allclose(hc, want, rtol=1e-12, atol=1e-12)
    # the hub mass excludes the appendages' rigid mass: Phi_vv = (m + sum rho_a l_a) 1
    Pvv = m.phi(x0)[3:6, 3:6]
    total = m.param("m") + sum(m.param(f"rho_{a}") * m.param(f"l_{a}") for a in range(1, m.n_appendages + 1))
    assert np.allclose(Pvv, total * np.eye(3), rtol=1e-14, atol=1e-12)
    assert total > m.param("m")


def test_a_run_that_breaks_the_energy_balance_is_flagged(tmp_path):
    """A run the integrator could not follow (a huge external torque at the default dt) exits 0
    but its summary says the integration is not to be trusted; a sound run says nothing of it."""
    bad = runs.simulate("smallsat_mw", "none", t_final=10.0, out=tmp_path / "bad", progress=False,
                        inputs=["g_e_x=1e11"])
    assert bad["metrics"]["energy_balance_residual_rel"] > runs.ENERGY_RESIDUAL_WARN
    assert any("not to be trusted" in w and "energy-balance residual" in w for w in bad["warnings"]), bad["warnings"]
    assert "warning: the integration is not to be trusted" in str(bad)
    good = runs.simulate("smallsat_mw", "none", t_final=10.0, out=tmp_path / "good", progress=False,
                         inputs=["g_e_x=0.01"])
    assert good["metrics"]["energy_balance_residual_rel"] < 1e-8 and good["metrics"]["quaternion_norm_drift"] < 1e-10
    assert not any("not to be trusted" in w for w in good["warnings"])


def test_dp54_default_samples_do_not_depend_on_a_step(tmp_path):
    """dp54 takes no dt: its default sample interval is t_final / 2000 however long the run."""
    s = runs.simulate("smallsat_mw", "none", t_final=100000.0, out=tmp_path, progress=False, method="dp54")
    with np.load(Path(s["out"]) / "trajectory.npz") as z:
        t = z["t"]
    assert len(t) == 2001 and abs(t[1] - t[0] - 50.0) < 1e-9
