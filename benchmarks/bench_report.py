"""Report time: ``flexmex reproduce`` of a few scenarios with the fixed figure layout
(runtime/plots.py ``_finish``) against matplotlib's ``tight_layout`` (the earlier layout),
side by side in one run.

Each measurement is a fresh interpreter running ``flexmex.runtime.cli.main(["reproduce", ...])``; for
the "tight" runs ``flexmex.runtime.plots._finish`` is replaced by ``fig.tight_layout(rect=(0, 0, 1,
0.96))``.  Runs alternate (fixed, tight, fixed, ...); the child's CPU time (user + sys) is
reported, medians and their ratio.

    python benchmarks/bench_report.py                      # fig4 and fig16-18, 3 rounds
    python benchmarks/bench_report.py --scenarios fig9_11_mw_spm_vs_direct --repeats 5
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
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

CHILD = r"""
import sys
from flexmex.runtime import plots
from flexmex.runtime.cli import main
if sys.argv[1] == "tight":
    plots._finish = lambda fig: fig.tight_layout(rect=(0, 0, 1, 0.96))
sys.exit(main(["reproduce", *sys.argv[3:], "--out", sys.argv[2]]))
"""


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenarios", nargs="*", default=["fig4_sda_vs_sr", "fig16_18_cmg_four_laws"])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="bench_report-"))
    env = dict(os.environ, PYTHONPATH=str(REPO))
    times = {"fixed": [], "tight": []}
    try:
        for _ in range(args.repeats):
            for mode in times:
                out = tmp / mode
                shutil.rmtree(out, ignore_errors=True)
                c0 = _cpu()
                subprocess.run([sys.executable, "-c", CHILD, mode, str(out), *args.scenarios], cwd=REPO, env=env,
                               check=True, capture_output=True)
                times[mode].append(_cpu() - c0)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"reproduce {' '.join(args.scenarios)}: CPU s, median of {args.repeats} interleaved rounds")
    print("| layout | CPU (s) |\n|---|---|")
    for k, v in med.items():
        print(f"| {k} | {v:.2f} |")
    print(f"tight / fixed = {med['tight'] / med['fixed']:.2f}x")


if __name__ == "__main__":
    main()
