"""``flexmex modes`` time (goal: hubble with 4 modes per appendage under 5 s).

Each measurement is a fresh ``python -m flexmex.runtime.cli modes MODEL`` (wall and CPU time of the
whole command: interpreter start, imports, reading the .casadi file, A, the eigenvalues, the
shares, the table), median of the repeats; the phases are timed in one more fresh process.
The models are the shipped generated/hubble (2 modes per appendage) and, with ``--modes4``,
hubble generated with 4 modes per appendage into a temporary directory first (the generation,
~1 min on this machine, is not timed).  Prints a Markdown table.

    python benchmarks/bench_modes.py [--repeats 3] [--modes4] [--out-dir]
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

PHASES = r"""
import sys, time
t0 = time.perf_counter()
from flexmex.runtime.linear import access, equilibrium, linearization, modal, writers
t1 = time.perf_counter()
gm = access.open_model(sys.argv[1])
t2 = time.perf_counter()
x0 = equilibrium.default_state(gm)
ss = linearization.linearize(gm, x0)
t3 = time.perf_counter()
res = modal.analyse(gm, x0, ss=ss)
writers.modes_table(res)
t4 = time.perf_counter()
print(f"{t1-t0:.3f} {t2-t1:.3f} {t3-t2:.3f} {t4-t3:.3f} {len(ss.states)} {len(res['modes'])}")
"""


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = str(REPO) + (os.pathsep + e["PYTHONPATH"] if e.get("PYTHONPATH") else "")
    return e


def wall(model: str, repeats: int, extra=()) -> tuple[list[float], list[float]]:
    """Wall and CPU (user + sys of the child) seconds of each run: the machine is shared, so
    the CPU time is the figure that does not depend on the load."""
    out, cpu = [], []
    for _ in range(repeats):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", "modes", model, *extra], cwd=REPO, env=env(),
                       check=True, capture_output=True)
        out.append(time.perf_counter() - t0)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime)
    return out, cpu


def phases(model: str) -> list[str]:
    p = subprocess.run([sys.executable, "-c", PHASES, model], cwd=REPO, env=env(), check=True,
                       capture_output=True, text=True)
    return p.stdout.split()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--modes4", action="store_true", help="also hubble with 4 modes (generated into a temp dir)")
    a = ap.parse_args()
    rows = [("hubble (shipped, 2 modes)", "hubble")]
    tmp = None
    if a.modes4:
        tmp = tempfile.TemporaryDirectory(prefix="flexmex-bench-modes-")
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", "generate", "configs/hubble.toml", "--modes", "4",
                        "--out", tmp.name], cwd=REPO, env=env(), check=True, capture_output=True)
        print(f"(generated hubble with 4 modes in {time.perf_counter() - t0:.1f} s, not timed below)")
        rows.append(("hubble (4 modes)", str(Path(tmp.name) / "hubble")))
    print("| model | nx | modes found | `flexmex modes` wall, median (s) | CPU, median (s) | wall runs (s) | "
          "phases, wall: imports / read .casadi / A,B,C / modes (s) |")
    print("|---|---|---|---|---|---|---|")
    for label, model in rows:
        ts, cpu = wall(model, a.repeats)
        ph = phases(model)
        print(f"| {label} | {ph[4]} | {ph[5]} | {statistics.median(ts):.2f} | {statistics.median(cpu):.2f} | "
              f"{', '.join(f'{t:.2f}' for t in ts)} | {' / '.join(ph[:4])} |")
    if tmp is not None:
        tmp.cleanup()


if __name__ == "__main__":
    main()
