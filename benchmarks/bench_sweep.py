"""Monte Carlo throughput on Dask (flexmex sweep) against the bare C driver.

    python benchmarks/bench_sweep.py                       # 1000 samples (the issue's goals)
    python benchmarks/bench_sweep.py --samples 200 --remote-samples 50

The campaign: the smallsat_mw 600 s SPM maneuver of Figs. 9-11 (RK4, dt = 0.01 s, 60 000 steps,
samples every 0.5 s) with the hub inertia axes tilted (0.5 deg), EI and rho of the three beams
dispersed (5 %, 3 %).  Measured side by side in one run, all on this machine's cores
(``os.cpu_count()``, printed with the load average, since others may use them):

1. bare C driver: ``flexmex.runtime.sim.simulate`` of the nominal maneuver looped in one plain process
   per core (concurrent.futures, spawn) and in one process -- the reference throughput;
2. the same per-sample work as the sweep (draw, rule checks, flight, every metric:
   ``flexmex.runtime.sweep.worker.run_sample``) in one plain process per core -- what Dask adds is the
   difference between this and 3;
3. ``flexmex sweep`` on the embedded LocalCluster with one worker per core, and with 1 worker
   (speed-up 1 -> 2), from submission to the last part file written (cluster start-up apart);
4. the same through a real ``dask scheduler`` + ``dask worker`` (1 process) on localhost: the
   per-sample overhead of a remote worker = (wall per sample remote - embedded 1 worker).

``--overhead-only`` measures just the per-sample overhead with short flights (2 s of the same
maneuver, ~10 ms of work each, so that the load of a shared machine hides less of it): the
same samples in this process (worker.run_sample in a loop), on the embedded 1-worker cluster
and through a real scheduler + worker.

Goals (issue 12): 3 within 20 % of 1 (throughput), speed-up 1 -> 2 workers >= 1.8x.
"""
from __future__ import annotations

import argparse
import os
import socket
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

STUDY = """\
spacecraft = "smallsat_mw"
law = "spm"
samples = {n}
seed = 2026
t_final = 600.0
batch = {batch}

[law_params]
t_man = 500.0
q_f = [1.0, 0.0, 0.0, 0.0]

[set]
dt = 0.01
t_out = 0.5

[[dispersions]]
group = "hub_inertia_rotation"
sigma_deg = 0.5
""" + "".join(f"""
[[dispersions]]
name = "EI_{k}"
dist = "normal"
sigma = 0.05
relative = true

[[dispersions]]
name = "rho_{k}"
dist = "normal"
sigma = 0.03
relative = true
""" for k in (1, 2, 3))


def _bare_loop(n: int) -> tuple[float, int]:
    """n nominal flights through the C driver in this process; (wall of the loop, steps)."""
    from flexmex.runtime import model as rmodel
    from flexmex.runtime import runs, sim

    m = rmodel.load("smallsat_mw")
    pl = runs.plan_run(m, "spm", 600.0, {"t_man": 500.0, "q_f": [1.0, 0.0, 0.0, 0.0], "t_out": 0.5})
    sim.simulate(m, "spm", pl.lparams, pl.x0, 2.0, dt=pl.dt, t_out=pl.t_out)         # bind, warm
    t = time.perf_counter()
    for _ in range(n):
        r = sim.simulate(m, "spm", pl.lparams, pl.x0, pl.t_final, dt=pl.dt, t_out=pl.t_out)
    return time.perf_counter() - t, r.stats["steps"]


def _sample_loop(study_path: str, indices: list[int]) -> float:
    """The sweep's per-sample work (worker.run_sample) on ``indices`` in this process."""
    from flexmex.runtime.sweep import campaign, worker

    study, model, nominal, _, _ = campaign.prepare(study_path)
    t = time.perf_counter()
    for i in indices:
        worker.run_sample(study, model, nominal, i)
    return time.perf_counter() - t


def pool(fn, args_per_proc) -> float:
    """Run fn(*args) in one spawned process each, concurrently; the wall of the slowest loop."""
    with ProcessPoolExecutor(max_workers=len(args_per_proc), mp_context=get_context("spawn")) as ex:
        futs = [ex.submit(fn, *a) for a in args_per_proc]
        res = [f.result() for f in futs]
    return max(r[0] if isinstance(r, tuple) else r for r in res)


def split(n: int, k: int) -> list[int]:
    return [n // k + (1 if j < n % k else 0) for j in range(k)]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def sweep(study: Path, out: Path, **kw) -> dict:
    from flexmex.runtime.sweep import campaign

    s = campaign.run(study, out=out, quiet=True, plots=False, **kw)
    assert s["status"]["ok"] == s["rows"], s["status"]
    return s["timing"]


def remote_sweep(study: Path, out: Path) -> dict:
    dask_exe = Path(sys.executable).parent / "dask"
    port = free_port()
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    procs = []
    try:
        procs.append(subprocess.Popen([str(dask_exe), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                       "--no-dashboard"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        procs.append(subprocess.Popen([str(dask_exe), "worker", f"tcp://127.0.0.1:{port}", "--nworkers", "1",
                                       "--nthreads", "1", "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        return sweep(study, out, scheduler=f"tcp://127.0.0.1:{port}")
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def overhead(n: int, batch: int) -> None:
    from flexmex.runtime.sweep import campaign

    with tempfile.TemporaryDirectory(prefix="flexmex-bench-sweep-") as d:
        d = Path(d)
        st = d / "short.toml"
        st.write_text(STUDY.format(n=n, batch=batch).replace("t_final = 600.0", "t_final = 2.0")
                      .replace("t_man = 500.0", "t_man = 1.5"))
        campaign.prepare(st)
        w_loop = _sample_loop(str(st), list(range(n)))
        t_l = sweep(st, d / "l")["samples_s"]
        t_r = remote_sweep(st, d / "r")["samples_s"]
    print(f"\nper-sample overhead, {n} samples of a 2 s flight, batches of {batch}, 1 worker; load average "
          f"{os.getloadavg()[0]:.2f}:")
    print("| run | wall s | ms per sample | overhead vs the loop, ms per sample |")
    print("|---|---:|---:|---:|")
    for label, w in (("worker.run_sample looped in one process", w_loop), ("embedded LocalCluster, 1 worker", t_l),
                     ("dask scheduler + dask worker on localhost", t_r)):
        print(f"| {label} | {w:.2f} | {1e3 * w / n:.2f} | {1e3 * (w - w_loop) / n:.2f} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--remote-samples", type=int, default=200,
                    help="samples of the remote-worker and the 1-worker embedded comparison of it")
    ap.add_argument("--batch", type=int, default=25)
    ap.add_argument("--overhead-only", action="store_true", help="only the per-sample overhead (short flights)")
    ap.add_argument("--overhead-samples", type=int, default=400)
    a = ap.parse_args()
    if a.overhead_only:
        overhead(a.overhead_samples, a.batch)
        return 0
    ncore = os.cpu_count() or 1
    N, NR = a.samples, a.remote_samples
    print(f"# bench_sweep: {N} samples of the smallsat_mw 600 s SPM maneuver; {ncore} cores; "
          f"load average at start {os.getloadavg()[0]:.2f}", flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="flexmex-bench-sweep-") as d:
        d = Path(d)
        study = d / "bench.toml"
        study.write_text(STUDY.format(n=N, batch=a.batch))
        study_r = d / "bench_remote.toml"
        study_r.write_text(STUDY.format(n=NR, batch=a.batch))
        from flexmex.runtime.sweep import campaign

        campaign.prepare(study)          # compile / cache the model before any timing

        w = pool(_bare_loop, [(k,) for k in split(N, ncore)])
        rows.append(("bare C driver, 1 process per core", ncore, N, w))
        print(f"bare driver x{ncore}: {w:.1f} s", flush=True)
        chunks = [list(range(N))[j::ncore] for j in range(ncore)]
        w = pool(_sample_loop, [(str(study), c) for c in chunks])
        rows.append(("sweep's per-sample work (draw + rules + flight + metrics), plain processes", ncore, N, w))
        print(f"per-sample work x{ncore}: {w:.1f} s", flush=True)
        t = sweep(study, d / "o2", workers=ncore)
        rows.append((f"flexmex sweep, embedded LocalCluster, {ncore} workers", ncore, N, t["samples_s"]))
        start2 = t["cluster_start_s"]
        print(f"sweep {ncore} workers: {t}", flush=True)
        t = sweep(study, d / "o1", workers=1)
        rows.append(("flexmex sweep, embedded LocalCluster, 1 worker", 1, N, t["samples_s"]))
        print(f"sweep 1 worker: {t}", flush=True)
        w = pool(_bare_loop, [(N,)]) if ncore > 1 else rows[0][3]
        rows.append(("bare C driver, 1 process", 1, N, w))
        print(f"bare driver x1: {w:.1f} s", flush=True)
        t = sweep(study_r, d / "l1", workers=1)
        rows.append(("flexmex sweep, embedded LocalCluster, 1 worker (remote comparison)", 1, NR, t["samples_s"]))
        t = remote_sweep(study_r, d / "r1")
        rows.append(("flexmex sweep --scheduler (dask scheduler + dask worker, localhost)", 1, NR, t["samples_s"]))
    print(f"\nload average at end {os.getloadavg()[0]:.2f}; embedded cluster start-up {start2:.1f} s (not counted)\n")
    print("| run | processes | samples | wall s | samples/s | s per sample per process |")
    print("|---|---:|---:|---:|---:|---:|")
    for label, k, n, w in rows:
        print(f"| {label} | {k} | {n} | {w:.1f} | {n / w:.2f} | {w * k / n:.3f} |")
    thr = {label: n / w for label, k, n, w in rows}
    bare2, work2, sw2, sw1, bare1, l1, r1 = (rows[i][2] / rows[i][3] for i in range(7))
    print()
    print(f"- sweep ({ncore} workers) / bare driver ({ncore} processes): {sw2 / bare2:.3f} "
          f"(goal >= 0.80); / the same per-sample work without Dask: {sw2 / work2:.3f}")
    print(f"- speed-up 1 -> {ncore} workers: sweep {sw2 / sw1:.2f}x (goal >= 1.8x); bare driver "
          f"{bare2 / bare1:.2f}x (what the machine gave)")
    print(f"- remote worker overhead per sample: {(1 / r1 - 1 / l1) * 1e3:.1f} ms "
          f"({1 / r1:.3f} s vs {1 / l1:.3f} s per sample, {NR} samples, 1 worker)")
    del thr
    return 0


if __name__ == "__main__":
    sys.exit(main())
