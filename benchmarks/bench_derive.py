"""Derivation time: the four reference spacecraft and scaling series.

Each measurement runs in a fresh interpreter (sympy's cache would otherwise make repeats
cheaper than a user's first run); the time is that of ``flexmex.derive.model.derive`` alone (import
and file parsing excluded). Prints Markdown tables of medians.

    python benchmarks/bench_derive.py                # references (3 repeats) + scaling series
    python benchmarks/bench_derive.py --quick        # references only
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, sys, time
from flexmex.derive.spec import load_spacecraft, spacecraft_from_dict
from flexmex.derive.model import derive
arg = json.loads(sys.argv[1])
if "config" in arg:
    sc = load_spacecraft(arg["config"], modes_override=arg.get("modes"))
else:
    sc = spacecraft_from_dict(arg["data"], "<bench>")
t0 = time.perf_counter()
derive(sc)
print(time.perf_counter() - t0)
"""


def measure(arg: dict, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        out = subprocess.run([sys.executable, "-c", CHILD, json.dumps(arg)], cwd=REPO, check=True,
                             capture_output=True, text=True)
        times.append(float(out.stdout.strip().splitlines()[-1]))
    return statistics.median(times)


def synthetic(n_devices: int, n_appendages: int, modes: int, kind: str = "cmg") -> dict:
    """A spacecraft with n devices (alternating axes) and n appendages spread around the hub."""
    import math

    devices = []
    for j in range(n_devices):
        th = 2 * math.pi * j / n_devices
        g = [math.cos(th) * 0.6, math.sin(th) * 0.6, 0.8]
        s = [-math.sin(th), math.cos(th), 0.0]
        devices.append(dict(name=f"d{j + 1}", kind=kind, spin_axis=s, gimbal_axis=g, I_sw=0.05, I_tw=0.03,
                            I_sg=0.0, I_gg=0.0, I_tg=0.01, h_swr=1.0))
    apps = []
    for a in range(n_appendages):
        th = 2 * math.pi * a / max(n_appendages, 1)
        d = [math.cos(th), math.sin(th), 0.0]
        apps.append(dict(name=f"a{a + 1}", attach=d, direction=d, normal=[0.0, 0.0, 1.0], rho=0.1, length=1.0,
                         EI=0.0031935, modes=modes))
    return dict(name="bench", hub=dict(mass=100.0, inertia=[[86.215, 0, 0], [0, 85.07, 0], [0, 0, 113.565]],
                                       first_moment=[0.0, 0.0, 0.0]),
                devices=devices, appendages=apps)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    print("## Reference spacecraft (median of %d fresh runs, seconds)\n" % args.repeats)
    print("| spacecraft | modes/appendage | derive (s) |")
    print("|---|---|---|")
    for name, modes in (("pyramid4", None), ("smallsat_mw", None), ("smallsat_cmg", None), ("hubble", None),
                        ("hubble", 4)):
        t = measure({"config": f"configs/{name}.toml", "modes": modes}, args.repeats)
        print(f"| {name} | {modes or 'file (2)' if name != 'pyramid4' else '—'} | {t:.2f} |", flush=True)
    if args.quick:
        return

    print("\n## Appendages x modes (4 CMGs, one fresh run each, seconds)\n")
    mode_list = [1, 2, 4, 6]
    print("| appendages | " + " | ".join(f"{m} modes" for m in mode_list) + " |")
    print("|---|" + "---|" * len(mode_list))
    for n_app in (1, 2, 3, 6, 9, 12):
        row = [measure({"data": synthetic(4, n_app, m)}, 1) for m in mode_list]
        print(f"| {n_app} | " + " | ".join(f"{t:.2f}" for t in row) + " |", flush=True)

    print("\n## Devices (CMGs, 3 appendages x 2 modes, one fresh run each, seconds)\n")
    print("| devices | derive (s) |")
    print("|---|---|")
    for n_dev in range(3, 9):
        print(f"| {n_dev} | {measure({'data': synthetic(n_dev, 3, 2)}, 1):.2f} |", flush=True)


if __name__ == "__main__":
    main()
