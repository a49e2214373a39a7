"""Generation time: ``flexmex generate`` (and gcc -O2 of its C) as a user runs it, this tree
against a baseline checkout, side by side.

Each measurement is a fresh ``python -m flexmex.runtime.cli generate CONFIG --out TMP`` (import, derive,
emit C, CasADi, equations.md, manifest) run with the checkout's directory first on the path;
the time is the child's CPU time (user + sys, from ``getrusage``), which a loaded machine
inflates less than wall time.  Runs of this tree and of the baseline alternate (A B A B ...), so
both see the same load; medians and their ratio are printed.

The series: 4 CMGs and n appendages of 2 modes each (n = 1, 2, 3, 6, 9, 12); the growth
exponent is the least-squares slope of log(time) against log(number of states).

    python benchmarks/bench_generate.py --baseline /tmp/base            # references + series
    python benchmarks/bench_generate.py --series-only --repeats 1       # this tree only

``--baseline`` is a checkout of an earlier commit, e.g. ``git archive b3b86ac | tar -x -C /tmp/base``.

Bytecode: by default the children inherit the environment as it is.  Where it sets
``PYTHONDONTWRITEBYTECODE`` (some sandboxes and CI images do), every run compiles the checkout's own
modules again, a fixed cost both sides pay that a user's installation does not (pip and Python's
first import write the ``__pycache__``).  ``--bytecode`` measures as on such an installation: both
checkouts' ``derive``/``runtime``/``flexmex`` are compiled once (``compileall``) before timing and
the children run without ``PYTHONDONTWRITEBYTECODE``.  Without it, where the environment sets
``PYTHONDONTWRITEBYTECODE``, the checkouts' ``__pycache__`` folders (a build product; a
``--bytecode`` run leaves them) are removed first, since Python still reads a valid one: so the
header line says what was measured.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BYTECODE = False       # --bytecode: the children read the checkouts' compiled bytecode (see the docstring)
PACKAGES = ("flexmex", "derive", "runtime")
sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_derive import synthetic  # noqa: E402


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _toml(d: dict) -> str:
    def val(v):
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, list):
            return "[" + ", ".join(val(x) for x in v) + "]"
        return repr(float(v)) if isinstance(v, float) else repr(v)

    lines = [f"{k} = {val(v)}" for k, v in d.items() if not isinstance(v, (dict, list)) or
             (isinstance(v, list) and v and not isinstance(v[0], dict))]
    for k, v in d.items():
        if isinstance(v, dict):
            lines += ["", f"[{k}]"] + [f"{a} = {val(b)}" for a, b in v.items()]
    for k, v in d.items():
        if isinstance(v, list) and v and isinstance(v[0], dict):
            for item in v:
                lines += ["", f"[[{k}]]"] + [f"{a} = {val(b)}" for a, b in item.items()]
    return "\n".join(lines) + "\n"


def generate(root: Path, config: Path, out: Path, compile_c: bool) -> tuple[float, float, int]:
    """(generate CPU s, gcc -O2 CPU s or nan, number of states) of one fresh run."""
    if out.exists():
        shutil.rmtree(out)
    env = dict(os.environ, PYTHONPATH=str(root))
    if BYTECODE:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
    c0 = _cpu()
    # a checkout from before the one import name (no flexmex/ folder, e.g. b3b86ac) has its CLI at
    # runtime.cli; "-m flexmex.runtime.cli" there would run the installed flexmex, not the checkout
    cli = "flexmex.runtime.cli" if (root / "flexmex" / "__init__.py").is_file() else "runtime.cli"
    subprocess.run([sys.executable, "-m", cli, "generate", str(config), "--out", str(out)],
                   cwd=root, env=env, check=True, capture_output=True)
    c1 = _cpu()
    (mdir,) = [p for p in out.iterdir() if not p.name.startswith(".")]
    nx = len(json.loads((mdir / "manifest.json").read_text())["states"])
    tc = math.nan
    if compile_c:
        subprocess.run(["gcc", "-std=c99", "-O2", "-c", str(mdir / f"{mdir.name}.c"), "-o", str(out / "m.o")],
                       check=True, capture_output=True)
        tc = _cpu() - c1
    return c1 - c0, tc, nx


def side_by_side(roots: list[tuple[str, Path]], config: Path, repeats: int, tmp: Path, compile_c: bool):
    """Medians per checkout; a baseline that refuses the config (exit 2: e.g. a field added
    after it) gets nan, and the row says so."""
    times = {k: ([], []) for k, _ in roots}
    nx = 0
    for _ in range(repeats):
        for key, root in roots:
            try:
                tg, tc, nx_k = generate(root, config, tmp / key, compile_c)
            except subprocess.CalledProcessError as e:
                if key == "this" or e.returncode != 2:
                    raise
                tg = tc = math.nan
            else:
                nx = nx_k
            times[key][0].append(tg)
            times[key][1].append(tc)
    return {k: (statistics.median(g), statistics.median(c)) for k, (g, c) in times.items()}, nx


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", type=Path, help="a checkout to compare against (side by side)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--series-only", action="store_true")
    ap.add_argument("--references", nargs="*", default=["smallsat_mw", "smallsat_cmg", "hubble"])
    ap.add_argument("--series", type=int, nargs="*", default=[1, 2, 3, 6, 9, 12])
    ap.add_argument("--bytecode", action="store_true",
                    help="compile both checkouts once and let the children read their bytecode")
    args = ap.parse_args()
    roots = [("this", REPO)] + ([("baseline", args.baseline.resolve())] if args.baseline else [])
    global BYTECODE
    BYTECODE = args.bytecode
    for _, root in roots:
        dirs = [root / d for d in PACKAGES if (root / d).is_dir()]
        if BYTECODE:
            subprocess.run([sys.executable, "-m", "compileall", "-q", *map(str, dirs)], check=True,
                           capture_output=True)
        elif os.environ.get("PYTHONDONTWRITEBYTECODE"):
            for d in dirs:
                for cache in sorted(d.rglob("__pycache__")):
                    shutil.rmtree(cache)
    how = ("compiled once before timing (--bytecode)" if BYTECODE else
           "as the environment has it" + (": PYTHONDONTWRITEBYTECODE is set, every run compiles the checkout's "
                                          "modules" if os.environ.get("PYTHONDONTWRITEBYTECODE") else ""))
    print(f"bytecode of the checkouts: {how}; load {os.getloadavg()[0]:.1f} (1 min) on {os.cpu_count()} cores\n")
    tmp = Path(tempfile.mkdtemp(prefix="bench_generate-"))
    try:
        if not args.series_only:
            print(f"## flexmex generate, CPU seconds (median of {args.repeats}, interleaved)\n")
            hdr = "| spacecraft | states | this |" + (" baseline | speed-up |" if args.baseline else "")
            print(hdr)
            print("|" + "---|" * (hdr.count("|") - 1))
            for name in args.references:
                med, nx = side_by_side(roots, REPO / "configs" / f"{name}.toml", args.repeats, tmp, False)
                row = f"| {name} | {nx} | {med['this'][0]:.2f} |"
                if args.baseline and math.isnan(med["baseline"][0]):
                    row += " n/a (the baseline refuses this config) | n/a |"
                elif args.baseline:
                    row += f" {med['baseline'][0]:.2f} | {med['baseline'][0] / med['this'][0]:.2f}x |"
                print(row, flush=True)
        print(f"\n## 4 CMGs + n appendages x 2 modes: generate and gcc -O2 -c, CPU seconds "
              f"(median of {args.repeats}, interleaved)\n")
        hdr = "| n | states | generate | gcc -O2 | total |"
        if args.baseline:
            hdr += " baseline generate | baseline gcc | baseline total | speed-up |"
        print(hdr)
        print("|" + "---|" * (hdr.count("|") - 1))
        pts = {k: [] for k, _ in roots}
        for n in args.series:
            cfg = tmp / f"series{n}.toml"
            d = synthetic(4, n, 2)
            d["name"] = "bench"
            cfg.write_text(_toml(d))
            med, nx = side_by_side(roots, cfg, args.repeats, tmp, True)
            row = f"| {n} | {nx} | {med['this'][0]:.2f} | {med['this'][1]:.2f} | {sum(med['this']):.2f} |"
            if args.baseline:
                b = med["baseline"]
                row += f" {b[0]:.2f} | {b[1]:.2f} | {sum(b):.2f} | {b[0] / med['this'][0]:.2f}x |"
            print(row, flush=True)
            for k in pts:
                pts[k].append((nx, med[k][0]))
        if len(args.series) >= 2:
            for k, p in pts.items():
                xs = [math.log(a) for a, _ in p]
                ys = [math.log(b) for _, b in p]
                mx, my = statistics.fmean(xs), statistics.fmean(ys)
                slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
                print(f"\n{k}: generate time ~ (states)^{slope:.2f}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
