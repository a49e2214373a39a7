"""Optimal maneuvers (issue 11): solve, verify by replay, compare with the seed's laws.

    python benchmarks/bench_optimize.py                 # smallsat_cmg and hubble
    python benchmarks/bench_optimize.py --only smallsat_cmg --intervals 150

Cases (goals of issue 11):

* smallsat_cmg, 30 deg about z, rest to rest in 60 s, minimum residual vibration: solved and
  verified in < 60 s;
* hubble, 20 deg about z in 300 s: < 5 min, from the gimbal angles of the Figs. 19-20 scenario
  (delta0 = 60 deg each, sigma33 = 0.42; at the file's delta0 = 0 the cluster is singular about z);
* both: the replayed residual vibration energy >= 10x lower than the seed's best law
  (Lyapunov, Lyapunov + SPW) for the same slew and time, with the peak gimbal rate no higher
  than the seed's laws' peak on the same maneuver.

Prints one Markdown table: wall time (solve + replay + the seed's runs; with this process's CPU
time and the 1-minute load average before and after), IPOPT status and
iterations, verified, residual energies and their ratio, peak gimbal rates.  The machine is
shared: the wall times are what this run measured, not a property of the code alone.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from flexmex.runtime.optimize import OptimizeFailed, optimize  # noqa: E402

# hubble on 100 intervals (3 s): its excited modes are the arrays' slowest (0.63 rad/s, 10-s period,
# ~13 collocation points per period); on 50 (6 s) the replay fails (peak tip deflection 7.8 % off,
# residual energy 1e3x the bound), on 100 it verifies (README, flexmex optimize)
CASES = {"smallsat_cmg": dict(slew="z:30", time=60.0, goal_s=60.0),
         "hubble": dict(slew="z:20", time=300.0, goal_s=300.0, intervals=100,
                        set={f"delta0_{i}": math.radians(60.0) for i in range(1, 5)})}


def _load() -> str:
    """The 1-minute load average (the machine is shared: wall time is read against it)."""
    try:
        return f"{os.getloadavg()[0]:.1f}"
    except OSError:
        return "?"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", choices=sorted(CASES), action="append")
    ap.add_argument("--intervals", type=int, default=None)
    a = ap.parse_args(argv)
    rows = []
    for name in a.only or list(CASES):
        c = CASES[name]
        N = a.intervals or c.get("intervals", 150)
        with tempfile.TemporaryDirectory() as tmp:
            load0 = _load()
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                rec = optimize(name, slew=c["slew"], time=c["time"], intervals=N, out=tmp, overrides=c.get("set"))
                status = "verified"
            except OptimizeFailed as e:
                rec, status = None, f"exit {e.code}: {e}"
            wall = time.perf_counter() - t0
            cpu = time.process_time() - c0
            load1 = _load()
        if rec is None:
            rows.append(f"| {name} {c['slew']} in {c['time']:g} s | {N} | {wall:.1f} ({cpu:.1f} CPU; load {load0}-{load1}) | "
                        f"{status} | | | | |")
            continue
        cmp = rec["comparison"]
        opt = cmp["optimal (replayed)"]
        seeds = {k: v for k, v in cmp.items() if k != "optimal (replayed)" and "failed" not in v}
        best = min(seeds.items(), key=lambda kv: kv[1]["residual_energy_J"]) if seeds else None
        ratio = best[1]["residual_energy_J"] / max(opt["residual_energy_J"], 1e-300) if best else float("nan")
        seed_rate = max((v.get("peak_gimbal_rate_deg_s") or 0.0) for v in seeds.values()) if seeds else float("nan")
        rows.append(f"| {name} {c['slew']} in {c['time']:g} s | {N} | {wall:.1f} (goal < {c['goal_s']:g}; "
                    f"{cpu:.1f} CPU; load {load0}-{load1}) | "
                    f"{rec['solver']['status']} / {rec['solver']['iterations']} it / {status} | "
                    f"{opt['residual_energy_J']:.3g} | {best[0] if best else '-'}: "
                    f"{best[1]['residual_energy_J'] if best else float('nan'):.3g} | {ratio:.3g} (goal >= 10) | "
                    f"{opt['peak_gimbal_rate_deg_s']:.3g} vs {seed_rate:.3g} |")
    print("| case | intervals | wall s | IPOPT / verified | E_res optimal [J] | best seed law E_res [J] | "
          "ratio | peak gimbal rate deg/s (opt vs seed) |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
