"""flexmex sweep: Monte Carlo campaigns and gain sweeps on Dask (runtime/sweep/).

Small studies of smallsat_mw (21 states) and smallsat_cmg over a few seconds of flight, run as a
user runs them (flexmex.runtime.cli.main, or the real ``dask scheduler`` / ``dask worker`` processes):
the same rows bit for bit with 1 and 2 workers, after an interruption and resume and on a
separate scheduler + worker; rule breaks are rejected rows, law failures failed rows; the
summary's percentiles agree with the Parquet file; bad study files are one line, exit 2, and
nothing written.
"""
from __future__ import annotations

import json
import math
import os
import shlex
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from flexmex.runtime import cli
from flexmex.runtime.sweep import sampling, study as studymod
from flexmex.runtime.sweep.store import result_columns

REPO = Path(__file__).resolve().parent.parent
needs_generated = pytest.mark.skipif(not (REPO / "generated" / "smallsat_mw" / "manifest.json").is_file(),
                                     reason="generated/smallsat_mw missing")

STUDY = """\
spacecraft = "smallsat_mw"
law = "lyapunov"
samples = 4
seed = 12
t_final = 4.0

[law_params]
t_r = 20.0
q_f = [1.0, 0.0, 0.0, 0.0]

[set]
dt = 0.01
t_out = 0.5

[grid]
k0 = [0.05, 0.5]

[[dispersions]]
group = "hub_inertia_rotation"
sigma_deg = 2.0

[[dispersions]]
group = "multivariate_normal"
names = ["EI_1", "rho_1"]
cov = [[0.01, 0.004], [0.004, 0.01]]
relative = true

[[dispersions]]
name = "EI_2"
dist = "truncnormal"
sigma = 0.1
low = -0.15
high = 0.2
relative = true

[[dispersions]]
group = "device_axes_rotation"
device = 2
sigma_deg = 1.0

[[dispersions]]
name = "omega0_x"
dist = "uniform"
low = -0.002
high = 0.002

[[dispersions]]
name = "I_sw_1"
dist = "normal"
sigma = 0.05
relative = true
"""


def write(tmp_path: Path, text: str, name: str = "study.toml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def sweep(capsys, *args) -> tuple[int, str, str]:
    rc = cli.main(["sweep", *map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def table(out: Path):
    return pq.read_table(out / "results.parquet")


def same_rows(a, b) -> None:
    cols = result_columns(a)
    assert cols == result_columns(b)
    assert a.select(cols).equals(b.select(cols))


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """The study run once on 1 worker (the reference the other tests compare with)."""
    d = tmp_path_factory.mktemp("sweep")
    s = write(d, STUDY)
    rc = cli.main(["sweep", str(s), "--workers", "1", "--batch", "3", "--out", str(d / "one"), "--quiet"])
    assert rc == 0
    return s, d / "one"


# ----------------------------------------------------------------------------- sampling (no model)

def test_draws_depend_only_on_seed_and_replicate(tmp_path):
    """SeedSequence((seed, replicate)): the same numbers whatever came before; the grid points
    of one replicate share them (common random numbers); the hub inertia keeps its principal
    moments under the rotation group and the truncated normal stays in its bounds."""
    st = studymod.load_study(write(tmp_path, STUDY.replace('spacecraft = "smallsat_mw"', 'spacecraft = "x"')))
    ax = "xyz"
    J = np.diag([86.215, 85.070, 113.565])
    nominal = {f"I_{ax[i]}{ax[j]}": float(J[i, j]) for i in range(3) for j in range(i, 3)}
    nominal.update({"EI_1": 2.0, "rho_1": 0.1, "EI_2": 3.0, "omega0_x": 0.0, "I_sw_1": 0.05,
                    **{f"a_s0_2_{a}": v for a, v in zip(ax, (0.0, 1.0, 0.0))},
                    **{f"a_g_2_{a}": v for a, v in zip(ax, (0.0, 0.0, 1.0))}})
    later = [sampling.draw(st, nominal, r) for r in (5, 3, 7)]
    again = sampling.draw(st, nominal, 3)
    assert again == later[1]
    assert sampling.sample_coords(st, 7) == (3, 1) and sampling.sample_coords(st, 6) == (3, 0)
    for values, extra in later:
        Jr = np.array([[values[f"I_{ax[min(i, j)]}{ax[max(i, j)]}"] for j in range(3)] for i in range(3)])
        assert np.allclose(np.linalg.eigvalsh(Jr), np.sort(np.diag(J)), rtol=1e-13)
        assert abs(Jr[0, 1]) > 0                           # the axes did tilt
        assert -0.15 <= values["EI_2"] / 3.0 - 1.0 <= 0.2
        a_s = np.array([values[f"a_s0_2_{a}"] for a in ax])
        a_g = np.array([values[f"a_g_2_{a}"] for a in ax])
        assert abs(np.linalg.norm(a_s) - 1) < 1e-14 and abs(a_s @ a_g) < 1e-14
    assert len({v["omega0_x"] for v, _ in later}) == 3


# ----------------------------------------------------------------------------- the campaign

@needs_generated
def test_one_and_two_workers_give_the_same_rows(base, capsys, tmp_path):
    s, one = base
    rc, out, err = sweep(capsys, s, "--workers", "2", "--batch", "1", "--out", tmp_path / "two")
    assert rc == 0, err
    assert "8 samples (8 run now)" in out
    assert "samples/s" in err and "ETA" in err               # the progress bar (stderr)
    a, b = table(one), table(tmp_path / "two")
    assert a.num_rows == 8 and a.column("sample").to_pylist() == list(range(8))
    same_rows(a, b)
    st = a.column("status").to_pylist()
    assert st == ["ok"] * 8
    # the two grid points of one replicate share the dispersed spacecraft, and differ in k0
    r = a.to_pylist()
    assert r[2]["EI_1"] == r[3]["EI_1"] and r[2]["k0"] == 0.05 and r[3]["k0"] == 0.5
    assert r[0]["EI_1"] != r[2]["EI_1"]
    assert len(list((one / "parts").glob("part-*.parquet"))) == 3          # 8 samples in batches of 3


@needs_generated
def test_interrupted_campaign_resumes_to_the_same_rows(base, capsys, tmp_path, monkeypatch):
    s, one = base
    out = tmp_path / "r"
    monkeypatch.setenv("FLEXMEX_SWEEP_STOP_AFTER", "2")
    rc, _, err = sweep(capsys, s, "--workers", "1", "--batch", "2", "--out", out, "--quiet")
    assert rc == 130 and "interrupted" in err
    parts = sorted((out / "parts").glob("part-*.parquet"))
    assert len(parts) == 2 and not (out / "results.parquet").exists()
    (out / "parts" / ".part-000000000006.parquet.x.tmp").write_bytes(b"PAR1 half a file")   # a write cut short
    monkeypatch.delenv("FLEXMEX_SWEEP_STOP_AFTER")
    rc, so, err = sweep(capsys, s, "--workers", "1", "--batch", "2", "--out", out, "--quiet")
    assert rc == 0, err
    assert "8 samples (4 run now)" in so                    # the finished ones were not redone
    same_rows(table(one), table(out))
    # more samples extend the campaign: the first 8 rows stay what they were
    rc, so, err = sweep(capsys, s, "--samples", "5", "--workers", "1", "--out", out, "--quiet")
    assert rc == 0 and "10 samples (2 run now)" in so
    t = table(out)
    assert t.num_rows == 10
    same_rows(table(one), t.slice(0, 8))


@needs_generated
def test_real_dask_scheduler_and_worker_processes(base, capsys, tmp_path):
    """`dask scheduler` and `dask worker` started as separate processes on localhost, the study
    run through --scheduler: the same rows as on the embedded cluster.  The scheduler binds a port
    the OS picks (``--port 0``) and writes its address into a scheduler file, which the worker and
    this test read: no port is chosen here and released before the scheduler binds it (a race
    with any other process on the machine)."""
    s, one = base
    dask_exe = Path(sys.executable).parent / "dask"
    if not dask_exe.is_file():
        pytest.skip("no dask command beside the interpreter")
    sched_file = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    procs = []
    try:
        procs.append(subprocess.Popen([str(dask_exe), "scheduler", "--host", "127.0.0.1", "--port", "0",
                                       "--scheduler-file", str(sched_file), "--no-dashboard"], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        deadline = time.monotonic() + 120
        addr = None
        while addr is None:
            assert procs[0].poll() is None, f"dask scheduler exited with {procs[0].returncode}"
            assert time.monotonic() < deadline, "dask scheduler wrote no scheduler file in 120 s"
            try:
                addr = json.loads(sched_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        assert addr.startswith("tcp://127.0.0.1:"), addr
        procs.append(subprocess.Popen([str(dask_exe), "worker", "--scheduler-file", str(sched_file),
                                       "--nworkers", "1", "--nthreads", "1", "--no-dashboard"], env=env,
                                      cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        rc, so, err = sweep(capsys, s, "--scheduler", addr, "--out", tmp_path / "remote", "--quiet")
        assert rc == 0, err
        same_rows(table(one), table(tmp_path / "remote"))
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@needs_generated
def test_summary_percentiles_agree_with_the_parquet_file(base):
    _, one = base
    summ = json.loads((one / "summary.json").read_text())
    t = table(one)
    ok = np.array([s == "ok" for s in t.column("status").to_pylist()])
    assert summ["status"] == {"ok": int(ok.sum()), "rejected": 0, "failed": 0}
    checked = 0
    for name, p in summ["percentiles"].items():
        v = np.asarray(t.column(name).to_numpy(zero_copy_only=False), float)[ok]
        v = v[np.isfinite(v)]
        assert p["n"] == v.size and p["missing"] == ok.sum() - v.size
        if v.size:
            for q in studymod_percentiles():
                assert p[f"p{q}"] == float(np.percentile(v, q)), (name, q)
            checked += 1
    assert checked > 20 and "peak_tip_deflection_m_3" in summ["percentiles"]
    assert "time_to_1deg_s" in summ["percentiles"] and "energy_balance_residual_rel" in summ["percentiles"]
    # the metrics simulate reports, with their physics: RK4 holds the energy balance
    assert np.nanmax(t.column("energy_balance_residual_rel").to_numpy()) < 1e-6
    md = (one / "summary.md").read_text()
    assert "## Worst cases" in md and "--only" in md and "flexmex simulate smallsat_mw" in md
    assert summ["plots"] and all((one / p).is_file() for p in summ["plots"])
    # the ranking: |Spearman rho| of each parameter column against the metric, largest first
    from scipy.stats import spearmanr

    rk = summ["influence"]["peak_omega_deg_s"]
    assert len(rk) >= 5 and [abs(d["spearman_rho"]) for d in rk] == sorted((abs(d["spearman_rho"]) for d in rk),
                                                                          reverse=True)
    for d in rk[:3]:
        x = np.asarray(t.column(d["parameter"]).to_numpy(), float)[ok]
        y = np.asarray(t.column("peak_omega_deg_s").to_numpy(), float)[ok]
        assert d["spearman_rho"] == pytest.approx(spearmanr(x, y).statistic, abs=1e-12)


def studymod_percentiles():
    from flexmex.runtime.sweep.summary import PERCENTILES

    return PERCENTILES


@needs_generated
def test_worst_case_replays_alone(base, capsys, tmp_path):
    """The replay commands of a worst case give that sample's numbers: `sweep --only` bit for
    bit, and the printed `flexmex simulate` command (the drawn values as --set) too."""
    s, one = base
    summ = json.loads((one / "summary.json").read_text())
    w = summ["worst"]["peak_tip_deflection_m_1"][0]
    row = table(one).to_pylist()[w["sample"]]
    assert w["value"] == row["peak_tip_deflection_m_1"]
    rc, so, err = sweep(capsys, s, "--only", w["sample"])
    assert rc == 0, err
    printed = dict(ln.split(None, 1) for ln in so.splitlines() if ln.startswith("  "))
    for k in ("peak_tip_deflection_m_1", "final_attitude_error_deg", "EI_1", "I_xy"):
        assert printed[k] == repr(row[k]), k
    argv = shlex.split(w["simulate"])
    assert argv[:2] == ["flexmex", "simulate"]
    rc = cli.main(argv[1:] + ["--out", str(tmp_path / "sim"), "--quiet"])
    assert rc == 0
    capsys.readouterr()
    m = json.loads((tmp_path / "sim" / "smallsat_mw_lyapunov" / "summary.json").read_text())["metrics"]
    for k in ("final_attitude_error_deg", "peak_omega_deg_s", "energy_balance_residual_J"):
        assert m[k] == row[k], k
    assert m["peak_tip_deflection_m"][0] == row["peak_tip_deflection_m_1"]


@needs_generated
def test_rule_breaking_dispersion_gives_rejected_rows(capsys, tmp_path):
    """A large spread of I_xx (-160 % .. +120 % of nominal): the samples whose hub inertia is
    not positive definite or breaks the triangle inequality (flexmex.derive.rules) are rejected with
    the rule; the rest fly."""
    text = STUDY.split("[[dispersions]]")[0].replace("samples = 4", "samples = 6").replace("t_final = 4.0",
                                                                                           "t_final = 1.0")
    text = text.replace("k0 = [0.05, 0.5]", "k0 = [0.05]") + """
[[dispersions]]
name = "I_xx"
dist = "uniform"
low = -1.6
high = 1.2
relative = true
"""
    rc, so, err = sweep(capsys, write(tmp_path, text), "--workers", "1", "--out", tmp_path / "o", "--quiet")
    assert rc == 0, err
    t = table(tmp_path / "o").to_pylist()
    st = [r["status"] for r in t]
    assert "rejected" in st and "ok" in st and "failed" not in st
    for r in t:
        rel = r["I_xx"] / 86.215 - 1.0
        bad = r["I_xx"] < 113.565 - 85.070         # triangle inequality I_xx + I_yy >= I_zz (or not positive)
        assert (r["status"] == "rejected") == bad, (rel, r["message"])
        if bad:
            assert "smallsat_mw: I_xx..I_zz: hub inertia" in r["message"]
            assert r["final_attitude_error_deg"] is None
    summ = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summ["status"]["rejected"] == st.count("rejected") and summ["rejected"][0]["message"]


@needs_generated
def test_law_failure_is_a_failed_row_with_its_message(capsys, tmp_path):
    """Three CMGs with the exact inverse (eq. 247), a grid over the first gimbal angle: at
    90 deg the cluster is singular and the law fails at t = 0 -- a failed row with simulate's
    message; the campaign goes on."""
    text = """\
spacecraft = "smallsat_cmg"
law = "lyapunov"
samples = 1
seed = 3
t_final = 1.0
[law_params]
k0 = 1.0
inverse = "exact"
[set]
t_out = 0.5
[grid]
delta0_1 = [0.0, 1.5707963267948966, 0.3]
"""
    rc, so, err = sweep(capsys, write(tmp_path, text), "--workers", "1", "--out", tmp_path / "o", "--quiet")
    assert rc == 0, err
    t = table(tmp_path / "o").to_pylist()
    assert [r["status"] for r in t] == ["ok", "failed", "ok"]
    msg = t[1]["message"]
    assert "smallsat_cmg/lyapunov: simulation stopped at t = 0 s" in msg and "singular" in msg
    assert "sigma33 = " in msg and "\n" not in msg
    summ = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summ["failed"] == [{"sample": 1, "message": msg}]


BAD = [
    ("unknown key", STUDY.replace("seed = 12", "seed = 12\nsedd = 1"), "sedd: unknown key"),
    ("no seed", STUDY.replace("seed = 12\n", ""), "seed: required"),
    ("bad dist", STUDY.replace('dist = "uniform"', 'dist = "gauss"'), "dispersions[4].dist: must be one of"),
    ("negative sigma", STUDY.replace("sigma = 0.05", "sigma = -0.05"), "dispersions[5].sigma: must be positive"),
    ("unknown name", STUDY.replace('name = "EI_2"', 'name = "EI_9"'), "dispersions[2].name: 'EI_9' is not a model"),
    ("relative zero", STUDY.replace("high = 0.002", "high = 0.002\nrelative = true"),
     "dispersions[4].relative: the nominal value of omega0_x is 0"),
    ("cov", STUDY.replace("[0.004, 0.01]]", "[0.005, 0.01]]"), "dispersions[1].cov: must be symmetric"),
    ("cov psd", STUDY.replace("cov = [[0.01, 0.004], [0.004, 0.01]]", "cov = [[0.01, 0.02], [0.02, 0.01]]"),
     "dispersions[1].cov: must be positive semi-definite"),
    ("syntax", STUDY.replace("seed = 12", "seed = = 12"), "(syntax): not valid TOML"),
    ("law nominal", STUDY.replace('name = "I_sw_1"', 'name = "k2"'), "law parameter k2: give its nominal value"),
    ("twice", STUDY.replace('name = "I_sw_1"', 'name = "EI_1"'), "EI_1 is already dispersed by dispersions[1]"),
    ("unknown law", STUDY.replace('law = "lyapunov"', 'law = "pid"'), "law: unknown law 'pid'"),
    ("spacecraft", STUDY.replace('"smallsat_mw"', '"nosuch"'), "spacecraft: unknown spacecraft 'nosuch'"),
    ("nominal rule", STUDY.replace("[set]", "[set]\nI_xx = -1.0"), "(nominal sample): the study's fixed"),
    ("grid", STUDY.replace("k0 = [0.05, 0.5]", "k0 = []"), "grid.k0: must be a non-empty list"),
]


@needs_generated
@pytest.mark.parametrize("label,text,fragment", BAD, ids=[b[0] for b in BAD])
def test_bad_study_file_is_one_line_exit_2_nothing_written(capsys, tmp_path, label, text, fragment):
    s = write(tmp_path, text)
    rc, so, err = sweep(capsys, s, "--out", tmp_path / "o")
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"flexmex: error: study file {s}: "), err
    assert fragment in lines[0], lines[0]
    assert "Traceback" not in err and not (tmp_path / "o").exists()


@needs_generated
def test_changed_study_in_the_same_out_is_an_error(base, capsys, tmp_path):
    s, one = base
    before = sorted(p.name for p in (one / "parts").iterdir())
    changed = write(tmp_path, STUDY.replace("seed = 12", "seed = 13"), "changed.toml")
    rc, so, err = sweep(capsys, changed, "--out", one)
    assert rc == 2
    assert err.startswith(f"flexmex: error: {one}: holds the results of a different study (seed differs")
    assert sorted(p.name for p in (one / "parts").iterdir()) == before


@needs_generated
def test_unreachable_scheduler_is_one_line_and_nothing_written(base, capsys, tmp_path):
    s, _ = base
    with socket.socket() as sk:
        sk.bind(("127.0.0.1", 0))
        port = sk.getsockname()[1]                 # closed again: nobody listens there
    rc, so, err = sweep(capsys, s, "--scheduler", f"tcp://127.0.0.1:{port}", "--out", tmp_path / "o")
    assert rc == 2
    assert err.startswith(f"flexmex: error: --scheduler tcp://127.0.0.1:{port}: cannot connect") and err.count("\n") == 1
    assert not (tmp_path / "o").exists()


def test_vectorized_series_helpers_equal_the_loops():
    """runs.series computes, per sample, the SVD-column continuity and the DCMs without a
    Python step per row (the per-sample cost of a sweep): the same numbers as the loops
    (continuity bit for bit, including zero and NaN rows; DCMs to rounding)."""
    from flexmex.runtime import laws_ref as lr
    from flexmex.runtime import runs

    def loop(U):
        U = U.copy()
        for k in range(1, len(U)):
            flip = np.einsum("ic,ic->c", U[k], U[k - 1]) < 0
            U[k][:, flip] *= -1.0
        return U

    rng = np.random.default_rng(0)
    for trial in range(100):
        n = int(rng.integers(1, 60))
        U = rng.standard_normal((n, 3, 3))
        if trial % 3 == 0:
            U[rng.integers(0, n, 3)] = 0.0
        if trial % 5 == 0:
            U[rng.integers(0, n), :, 1] = np.nan
        a, b = loop(U), runs.continuous_columns(U)
        assert np.array_equal(a, b, equal_nan=True) and np.array_equal(np.signbit(a), np.signbit(b))
    q = rng.standard_normal((50, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    assert np.allclose(runs._quat_dcms(q), np.array([lr.quat_dcm(x) for x in q]), rtol=0, atol=1e-15)
