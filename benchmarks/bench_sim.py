"""Simulation speed: the compiled inner loop and the seed reproduction.

    python benchmarks/bench_sim.py                  # everything (3 repeats, 1 whole reproduce)
    python benchmarks/bench_sim.py --quick          # inner loop only (no whole reproduce)
    python benchmarks/bench_sim.py --repeats 5 --reproduce-repeats 2
    python benchmarks/bench_sim.py --laws --against /path/to/base/checkout --repeats 7
        # closed-loop per-step medians (hubble Lyapunov/SDA, smallsat_mw SPM), this tree
        # against another checkout, runs interleaved in fresh processes
    python benchmarks/bench_sim.py --laws --against DIR --cc "gcc" --cc "gcc -falign-functions=64"
        # the same once per compiler command (CC of the children: the libraries are built, and
        # host-checked, with it): how much code placement alone moves a ratio

Measures (medians over the repeats, printed as Markdown tables):

* the 600 s small-satellite wheel maneuver of Figs. 9-11 (smallsat_mw: 3 wheels, 3 appendages x
  2 modes; RK4, dt = 0.01 s, 60 000 steps) for the SPM and direct laws, the Lyapunov law of
  Figs. 12-13, and with no law (rhs alone) -- target < 0.5 s;
* inner-loop steps/s of the closed-loop Lyapunov/SDA law on smallsat_cmg and hubble;
* the wall time of each reproduced scenario (simulation, and simulation + plots + files) and
  of the whole ``reproduce`` -- target < 2 min.

Libraries are compiled (or found in the cache) before timing; compile time is reported apart.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from flexmex.runtime import model as rmodel  # noqa: E402
from flexmex.runtime import runs, sim  # noqa: E402
from flexmex.runtime.reproduction import scenarios  # noqa: E402

TARGET_MW600_S = 0.5
TARGET_REPRODUCE_S = 120.0


def med(xs):
    return statistics.median(xs)


def bench_mw600(repeats: int) -> list[tuple]:
    m = rmodel.load("smallsat_mw")
    x0 = m.initial_state(q=runs.Q0_EQ336)
    rows = []
    cases = [("SPM (eq. 335)", "spm", dict(t_man=500.0)), ("direct (eq. 332)", "direct", dict(t_man=500.0)),
             ("Lyapunov + SPW (eqs. 234, 315)", "lyapunov", dict(k0=0.05, t_r=20.0, k2_mode="quat", k2=0.1)),
             ("no law (rhs only)", "none", {})]
    for label, law, lp in cases:
        walls, sps = [], []
        for _ in range(repeats):
            r = sim.simulate(m, law, lp, x0, 600.0, dt=0.01, t_out=0.5)
            walls.append(r.stats["wall_s"])
            sps.append(r.stats["steps_per_s"])
        rows.append((label, r.stats["steps"], med(walls), med(sps), r.stats["rhs_calls"], r.stats["law_calls"]))
    return rows


def bench_steps(repeats: int) -> list[tuple]:
    rows = []
    for name, lp, init in (
        ("smallsat_cmg", dict(k0=0.35, t_r=20.0, K_delta=10.0, inverse="sda", alpha0=0.5), {}),
        ("hubble", dict(scenarios._HUB), dict(delta=scenarios._deg([60, 60, 60, 60]))),
    ):
        m = rmodel.load(name)
        x0 = m.initial_state(q=runs.Q0_EQ336, **init)
        sps, walls = [], []
        for _ in range(repeats):
            r = sim.simulate(m, "lyapunov", lp, x0, 100.0, dt=0.01, t_out=0.5)
            sps.append(r.stats["steps_per_s"])
            walls.append(r.stats["wall_s"])
        rows.append((name, m.nx, r.stats["steps"], med(walls), med(sps), 1e6 / med(sps)))
    return rows


LAW_CASES = ("hubble Lyapunov/SDA (Figs. 19-20)", "smallsat_mw SPM (Figs. 9-11)")


# the child of bench_laws_ab: imports the runtime of the tree it is given, nothing of this file
_LAW_CHILD = """
import importlib, json, os, sys, time
tree = %r
sys.path.insert(0, tree)
# a tree from before the flexmex package (e.g. the base commit 0a1cbf3) has top-level runtime/;
# without this, "flexmex.runtime" would silently resolve to the installed (editable) checkout
pkg = "flexmex.runtime" if os.path.isdir(os.path.join(tree, "flexmex")) else "runtime"
rmodel, runs, sim = (importlib.import_module(pkg + "." + n) for n in ("model", "runs", "sim"))
scenarios = importlib.import_module(pkg + ".reproduction.scenarios")
for mod in (rmodel, sim):
    assert os.path.realpath(mod.__file__).startswith(os.path.realpath(tree) + os.sep), (mod.__file__, tree)
cases = {
    "hubble Lyapunov/SDA (Figs. 19-20)": ("hubble", "lyapunov", dict(scenarios._HUB),
                                          dict(delta=scenarios._deg([60, 60, 60, 60])), 100.0),
    "smallsat_mw SPM (Figs. 9-11)": ("smallsat_mw", "spm", dict(t_man=500.0), {}, 600.0),
}
res = {}
for label, (name, law, lp, init, tf) in cases.items():
    m = rmodel.load(name)
    x0 = m.initial_state(q=runs.Q0_EQ336, **init)
    c0 = time.process_time()
    r = sim.simulate(m, law, lp, x0, tf, dt=0.01, t_out=0.5)
    cpu = time.process_time() - c0
    res[label] = 1e6 * r.stats["wall_s"] / r.stats["steps"]
    res["cpu " + label] = 1e6 * cpu / r.stats["steps"]
print(json.dumps(res))
"""


def bench_laws_ab(repeats: int, against: Path | None, cc: str | None = None) -> None:
    """Per-step medians of LAW_CASES; with ``against``, that checkout's too, each repeat one
    fresh process per tree, alternating (A B A B ...), and the ratio base / this.  Printed twice:
    the wall time of the compiled run (stats wall_s) and the process CPU time of the whole
    sim.simulate call (time.process_time: the time the process ran, not the time it waited for
    a core -- the steadier of the two on a loaded machine)."""
    import json
    import subprocess
    trees = [("this", REPO)] + ([("base", Path(against).resolve())] if against else [])
    got: dict[str, dict[str, list[float]]] = {k: {} for k, _ in trees}
    for _ in range(repeats):
        for key, tree in trees:
            env = dict(os.environ, PYTHONPATH=str(tree))
            if cc is not None:
                env["CC"] = cc
            out = subprocess.run([sys.executable, "-c", _LAW_CHILD % str(tree)],
                                 env=env, cwd=str(tree), capture_output=True, text=True)
            if out.returncode:          # e.g. a --cc that cannot build the libraries: one line, exit 2
                last = (out.stderr.strip().splitlines() or ["(no message)"])[-1]
                print(f"bench_sim: error: {key} tree {tree}{f' with CC={cc!r}' if cc is not None else ''} "
                      f"failed: {' '.join(last.split())}", file=sys.stderr)
                raise SystemExit(2)
            for k, v in json.loads(out.stdout.strip().splitlines()[-1]).items():
                got[key].setdefault(k, []).append(v)
    print(f"## Closed loop per step (RK4 dt = 0.01 s), median of {repeats} interleaved runs\n")
    if against:
        print(f"base: {against}\n")
    if cc is not None:
        print(f"CC: {cc}\n")
    for what, pre in (("wall", ""), ("CPU", "cpu ")):
        if against:
            print(f"| scenario | base ({what} us/step) | this ({what} us/step) | speed-up |")
            print("|---|---|---|---|")
            for k in LAW_CASES:
                a, b = med(got["base"][pre + k]), med(got["this"][pre + k])
                print(f"| {k} | {a:.2f} | {b:.2f} | {a / b:.2f}x |")
        else:
            print(f"| scenario | {what} us/step |")
            print("|---|---|")
            for k in LAW_CASES:
                print(f"| {k} | {med(got['this'][pre + k]):.2f} |")
        print()


def bench_reproduce(repeats: int) -> tuple[dict, list[float]]:
    per: dict[str, list[tuple[float, float]]] = {}
    totals = []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory(prefix="flexmex-bench-") as d:
            t0 = time.perf_counter()
            summ = scenarios.reproduce(None, out=Path(d))
            totals.append(time.perf_counter() - t0)
        for n, s in summ.items():
            per.setdefault(n, []).append((s["simulation_wall_s"], s["wall_s"]))
    return per, totals


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--reproduce-repeats", type=int, default=1)
    ap.add_argument("--quick", action="store_true", help="skip the whole reproduce")
    ap.add_argument("--laws", action="store_true",
                    help="only the closed-loop per-step medians (hubble Lyapunov/SDA, smallsat_mw SPM)")
    ap.add_argument("--against", type=Path, default=None,
                    help="with --laws: another checkout (e.g. the base commit) measured interleaved")
    ap.add_argument("--cc", action="append", default=None, metavar="COMMAND",
                    help="with --laws: the children's CC (repeatable: the whole A/B once per command; "
                         "e.g. alignment flags, to see what code placement alone does)")
    a = ap.parse_args(argv)
    if a.laws:
        for cc in a.cc or [None]:      # (each child loads, i.e. builds, its models before timing)
            bench_laws_ab(a.repeats, a.against, cc)
        return 0

    t0 = time.perf_counter()
    compiled = [n for n in ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble") if rmodel.load(n).compiled_now]
    print(f"libraries ready in {time.perf_counter() - t0:.1f} s (compiled now: {', '.join(compiled) or 'none'})\n")

    rows = bench_mw600(a.repeats)
    print(f"## 600 s small-satellite wheel maneuver (smallsat_mw, RK4 dt = 0.01 s), median of {a.repeats}\n")
    print("| law | steps | wall (s) | steps/s | rhs calls | law calls | target |")
    print("|---|---|---|---|---|---|---|")
    for label, steps, wall, sps, nr, nl in rows:
        tgt = "" if label.startswith("no law") else (f"< {TARGET_MW600_S} s: {'met' if wall < TARGET_MW600_S else 'MISSED'}")
        print(f"| {label} | {steps} | {wall:.3f} | {sps:,.0f} | {nr} | {nl} | {tgt} |")
    print()

    rows = bench_steps(a.repeats)
    print(f"## Inner loop, closed-loop Lyapunov/SDA (100 s, RK4 dt = 0.01 s), median of {a.repeats}\n")
    print("| spacecraft | nx | steps | wall (s) | steps/s | us/step |")
    print("|---|---|---|---|---|---|")
    for name, nx, steps, wall, sps, us in rows:
        print(f"| {name} | {nx} | {steps} | {wall:.3f} | {sps:,.0f} | {us:.1f} |")
    print()

    if not a.quick:
        per, totals = bench_reproduce(a.reproduce_repeats)
        print(f"## Reproduce (all scenarios), median of {a.reproduce_repeats}\n")
        print("| scenario | simulation (s) | total incl. plots and files (s) |")
        print("|---|---|---|")
        for n, v in per.items():
            print(f"| {n} | {med([x[0] for x in v]):.2f} | {med([x[1] for x in v]):.2f} |")
        tot = med(totals)
        print(f"| **whole reproduce** | | **{tot:.1f}** (target < {TARGET_REPRODUCE_S:.0f} s: "
              f"{'met' if tot < TARGET_REPRODUCE_S else 'MISSED'}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
