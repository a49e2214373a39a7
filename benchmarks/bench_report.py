"""Report time: the whole ``flexmex reproduce`` (every scenario) of this tree against a base tree,
side by side in one run.

Each measurement is a fresh interpreter running ``flexmex reproduce --quiet --out DIR`` (the
command a user types; in the base tree ``python -m runtime.cli`` or ``python -m
flexmex.runtime.cli``, whichever it has), in the tree's own directory with only that tree on
``PYTHONPATH``.  Three variants alternate within every round: ``base`` (e.g. commit 0a1cbf3^1:
``tight_layout``, one process), ``now`` (this tree: fixed layout, the figures drawn in a pool of
one worker per CPU while the next scenarios fly, the Figs. 5-6 group drawn once) and ``now
--workers 1`` (this tree, every figure drawn in the main process: what the changes other than
the pool give).  Wall time (``time.perf_counter`` around the child) and CPU time (user + sys of
the child and of its workers, ``RUSAGE_CHILDREN``) are reported as medians over the rounds, and
their ratios base / variant.  A first, untimed round fills the compiled-library cache of both
trees.  The load average (1 min) before each child is printed: the machine is shared.  After
the rounds the PNGs of ``now`` and ``now --workers 1`` are compared byte for byte.

    python benchmarks/bench_report.py --base /tmp/rep_base                 # 3 rounds, all scenarios
    python benchmarks/bench_report.py --base /tmp/rep_base --repeats 5 --scenarios fig4_sda_vs_sr

(``git -C REPO archive 0a1cbf3^1 | tar -x -C /tmp/rep_base`` makes the base tree.)
"""
from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _cli(tree: Path) -> list[str]:
    mod = "flexmex.runtime.cli" if (tree / "flexmex" / "__init__.py").is_file() else "runtime.cli"
    return [sys.executable, "-m", mod, "reproduce", "--quiet"]


def _run(tree: Path, extra: list[str], out: Path, scenarios: list[str]) -> tuple[float, float, float]:
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ, PYTHONPATH=str(tree))
    load = os.getloadavg()[0]
    c0, t0 = _cpu(), time.perf_counter()
    subprocess.run(_cli(tree) + extra + [*scenarios, "--out", str(out)], cwd=tree, env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return time.perf_counter() - t0, _cpu() - c0, load


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", required=True, help="the base tree (a git archive of the base commit)")
    ap.add_argument("--scenarios", nargs="*", default=[], help="default: every scenario")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--workers", type=int, default=None, help="the pool size of 'now' (default: one per CPU)")
    args = ap.parse_args()
    base = Path(args.base).resolve()
    variants = {"base": (base, []),
                "now": (REPO, [] if args.workers is None else ["--workers", str(args.workers)]),
                "now --workers 1": (REPO, ["--workers", "1"])}
    tmp = Path(tempfile.mkdtemp(prefix="bench_report-"))
    res: dict[str, list[tuple[float, float, float]]] = {k: [] for k in variants}
    try:
        for k, (tree, extra) in variants.items():          # untimed: compiled-library caches filled
            _run(tree, extra, tmp / "warm", args.scenarios)
        for r in range(args.repeats):
            for k, (tree, extra) in variants.items():
                w, c, load = _run(tree, extra, tmp / k.replace(" ", "_"), args.scenarios)
                res[k].append((w, c, load))
                print(f"round {r + 1}: {k:16s} wall {w:6.2f} s  CPU {c:6.2f} s  (load {load:.2f})", flush=True)
        a, b = tmp / "now", tmp / "now_--workers_1"
        pngs = sorted(p.relative_to(a) for p in a.rglob("*.png"))
        same = pngs == sorted(p.relative_to(b) for p in b.rglob("*.png")) and all(
            (a / p).read_bytes() == (b / p).read_bytes() for p in pngs)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    what = " ".join(args.scenarios) or "(all scenarios)"
    loads = [x[2] for v in res.values() for x in v]
    print(f"\nflexmex reproduce {what}: medians of {args.repeats} interleaved rounds, "
          f"{os.cpu_count()} CPUs, load average (1 min) {min(loads):.2f}-{max(loads):.2f}")
    med = {k: (statistics.median(x[0] for x in v), statistics.median(x[1] for x in v)) for k, v in res.items()}
    print("| tree | wall (s) | CPU (s) | wall: base / this | CPU: base / this |\n|---|---|---|---|---|")
    for k, (w, c) in med.items():
        print(f"| {k} | {w:.2f} | {c:.2f} | {med['base'][0] / w:.2f}x | {med['base'][1] / c:.2f}x |")
    print(f"PNGs of 'now' and 'now --workers 1' byte-identical: {'yes' if same else 'NO'} ({len(pngs)} files)")


if __name__ == "__main__":
    main()
