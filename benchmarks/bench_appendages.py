"""Generation time and generated-code size with the issue-10 appendages (tip bodies, two
bending planes, stepped sections) against uniform one-plane beams with the same mode counts.

Each measurement runs in a fresh interpreter: the time of ``flexmex.derive.model.derive`` and of the
whole generation (derive + CasADi + C + equations.md + manifest, ``pipeline.render``, nothing
written), as CPU time of the child (``time.process_time``; the machine is shared, so wall
time is printed beside it), and the sizes of the generated files.

    python benchmarks/bench_appendages.py                 # modes per plane 1, 2, 4
    python benchmarks/bench_appendages.py --modes 4       # one column

``boomsat`` is configs/boomsat.toml with every plane at the given mode count; ``uniform twin``
is the same spacecraft with every appendage a uniform one-plane beam carrying as many modes
as the boomsat appendage has in both planes together (the same states, the same Phi size).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

CHILD = r"""
import json, sys, time, tomllib
from flexmex.derive.spec import spacecraft_from_dict
from flexmex.derive.model import derive
from flexmex.derive.emit import pipeline
arg = json.loads(sys.argv[1])
data = tomllib.loads(open(arg["config"]).read())
m = arg["modes"]
for a in data["appendages"]:
    if arg["twin"]:
        total = m + (m if ("modes_n" in a) else 0)
        segs = a.pop("segments", None)
        if segs:
            a["rho"] = sum(s["rho"] * s["length"] for s in segs) / a["length"]
            a["EI"] = segs[0]["EI"]
        for k in ("modes_n", "EI_n", "tip_mass", "tip_inertia"):
            a.pop(k, None)
        a["modes"] = total
    else:
        a["modes"] = m
        if "modes_n" in a:
            a["modes_n"] = m
sc = spacecraft_from_dict(data, arg["config"])
c0, w0 = time.process_time(), time.perf_counter()
model = derive(sc)
c1, w1 = time.process_time(), time.perf_counter()
files = pipeline.render(model, arg["config"], sc.sha256)
c2, w2 = time.process_time(), time.perf_counter()
sizes = {k: len(v) for k, v in files.items()}
print(json.dumps({"derive_cpu": c1 - c0, "gen_cpu": c2 - c0, "gen_wall": w2 - w0, "nx": len(model.states),
                  "sizes": sizes}))
"""


def measure(twin: bool, modes: int) -> dict:
    arg = {"config": "configs/boomsat.toml", "modes": modes, "twin": twin}
    out = subprocess.run([sys.executable, "-c", CHILD, json.dumps(arg)], cwd=REPO, check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--modes", type=int, nargs="*", default=[1, 2, 4])
    args = ap.parse_args()
    print("| spacecraft | modes/plane | nx | derive CPU (s) | generate CPU (s) | generate wall (s) "
          "| .c (kB) | .casadi (kB) | equations.md (kB) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in args.modes:
        for twin in (False, True):
            r = measure(twin, m)
            s = r["sizes"]
            c = next(v for k, v in s.items() if k.endswith(".c"))
            ca = next(v for k, v in s.items() if k.endswith(".casadi"))
            print(f"| {'uniform twin' if twin else 'boomsat'} | {m} | {r['nx']} | {r['derive_cpu']:.1f} | "
                  f"{r['gen_cpu']:.1f} | {r['gen_wall']:.1f} | {c / 1e3:.0f} | {ca / 1e3:.0f} | "
                  f"{s['equations.md'] / 1e3:.0f} |", flush=True)


if __name__ == "__main__":
    main()
