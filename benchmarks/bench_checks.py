"""What flexmex's checks cost in ``<name>_rhs_prepared`` (benchmarks only: the variants are
measurement builds, never shipped): the generated ``<name>.c`` with one kind of check
removed from its text, compiled with the same flags and timed side by side in interleaved
runs (the harness, the static counts and the instruction counts of bench_order.py).

Variants (each a text edit of the rendered C; the results are the same at valid inputs,
checked with ``%a`` at 16 random states against the shipped file):

* ``shipped``    -- as generated;
* ``no-abi``     -- without the ABI word test of pd;
* ``no-pd``      -- without ``<name>_check_pd_`` (the parameter-only pivots' 1/d > 0 and the
                    scan of the entries no function reads);
* ``no-pivots``  -- without the state-dependent pivot tests in ``<name>_rhs_core_``
                    (``if (!(d > 0.0) || !isfinite(d)) return 2;``);
* ``no-output``  -- without the output check (the one-sum finite test of xdot);
* ``none``       -- all four removed: the program alone, as SymForce's C++ has it;
* ``defer-pivots`` -- (a file with the pivot tests in place) the tests moved to one
                    branch-free test before the output check, as the generator now emits them
                    (derive/emit/c.py ``DEFER_PIVOTS``); ``cheap-pivots`` the same test in place;
* ``pd-and``     -- the parameter-only pivots' tests as one ``&`` of the comparisons;
* ``pd-noscan``  -- without the scan of the pd entries no function reads (hubble: only the ABI
                    words, which the ABI test has compared with finite constants already);
* ``all-three``, ``defer-noscan`` -- combinations;
* ``baseline``   -- with ``--baseline DIR``: DIR's ``<name>.c`` as it is (another commit's
                    generated/<name>), timed in the same rounds.

``--entry rhs_prepared_vbar`` times that function instead (after ``<name>_rhs_vbar_check``);
``--source DIR`` takes the file from DIR instead of generating it; ``--config`` also takes a
path to a spacecraft file (bench_basilisk.py's gmw4).

    python benchmarks/bench_checks.py [--config hubble] [--source DIR] [--baseline DIR] [--rounds 40]
                                      [--flags "-O2"] [--callgrind] [--only VARIANT ...]
"""
from __future__ import annotations

import argparse
import re
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_order import HARNESS, compile_variant, print_rows, time_interleaved  # noqa: E402
from flexmex.derive.emit import c as cemit                      # noqa: E402
from flexmex.derive.model import derive                         # noqa: E402
from flexmex.derive.spec import load_spacecraft                 # noqa: E402


def _sub(pattern, repl, src, count=0, flags=0):
    out, n = re.subn(pattern, repl, src, count=count, flags=flags)
    if not n:
        raise SystemExit(f"bench_checks: pattern not found: {pattern}")
    return out


def _core(src: str, name: str) -> str:
    """The text of ``<name>_rhs_core_``."""
    core = src.index(f"static int {name}_rhs_core_(")
    return src[core:src.index("\n}\n", core)]


def strip(src: str, name: str, NAME: str, what: set) -> str:
    if "abi" in what:
        f0 = src.index(f"int {name}_rhs_prepared(")
        src = src[:f0] + _sub(rf"\n    if \(!{name}_abi_ok_\(pd\)\) return {NAME}_ERR_ABI;", "", src[f0:], count=1)
    if "pd" in what:
        src = _sub(rf"rc = {name}_check_pd_\(pd, {NAME}_PD_NONE_, {NAME}_NPD( - 2)?\);", "rc = 0;", src, count=1)
    if "pivots" in what:
        core = src.index(f"static int {name}_rhs_core_(")
        end = src.index("\n}\n", core)
        body = re.sub(r"\n    if \(!\(t\d+ > 0\.0\) \|\| !isfinite\(t\d+\)\) return 2;", "", src[core:end])
        body = re.sub(r"\n    if \(!\(\(t\d+ > 0\.0\) & [^\n]*\)\) return 2;", "", body)   # deferred
        if body == src[core:end]:
            raise SystemExit("bench_checks: no pivot test in the rhs core")
        src = src[:core] + body + src[end:]
    if "defer" in what:
        core = src.index(f"static int {name}_rhs_core_(")
        end = src.index("\n}\n", core)
        body = src[core:end]
        piv = re.findall(r"\n    if \(!\((t\d+) > 0\.0\) \|\| !isfinite\(t\d+\)\) return 2;", body)
        body = re.sub(r"\n    if \(!\(t\d+ > 0\.0\) \|\| !isfinite\(t\d+\)\) return 2;", "", body)
        if not piv:
            raise SystemExit("bench_checks: the rhs core has no inline pivot test to defer (the file already "
                             "defers them: DEFER_PIVOTS; take --source of an earlier generated/<name>)")
        test = " & ".join(f"({t} > 0.0) & ({t} < HUGE_VAL)" for t in piv)
        body = _sub(r"\n    if \(chk == 1\)", f"\n    if (!({test})) return 2;\n    if (chk == 1)", body, count=1)
        src = src[:core] + body + src[end:]
    if "cheap" in what:        # the pivot tests in place, branch-free within each: 0 < d < +Inf
        core = src.index(f"static int {name}_rhs_core_(")
        end = src.index("\n}\n", core)
        body = re.sub(r"\n    if \(!\((t\d+) > 0\.0\) \|\| !isfinite\(\1\)\) return 2;",
                      r"\n    if (!((\1 > 0.0) & (\1 < HUGE_VAL))) return 2;", src[core:end])
        if body == src[core:end]:
            raise SystemExit("bench_checks: no pivot test in the rhs core")
        src = src[:core] + body + src[end:]
    if "pdand" in what:
        f0 = src.index(f"static int {name}_check_pd_(")
        end = src.index("\n}\n", f0)
        body = src[f0:end]
        ks = re.findall(r"!\(pd\[(\d+)\] > 0\.0\)", body)
        new = "    if (!(" + " & ".join(f"(pd[{k}] > 0.0)" for k in ks) + "))\n"
        body = _sub(r"    if \(!\(pd\[\d+\] > 0\.0\)( \|\|\n        !\(pd\[\d+\] > 0\.0\))*\)\n", new, body, count=1)
        src = src[:f0] + body + src[end:]
    if "noscan" in what:
        src = _sub(rf"\n    if \(!{name}_finite_\(pd \+ from, to - from\)\) return 1;", "\n    (void)from; (void)to;", src, count=1)
    if "output" in what:
        src = _sub(r"\n    if \(chk == 1\) \{ const double osum = [^\n]*", "", src, count=1)
    return src


VARIANTS = {"shipped": set(), "no-abi": {"abi"}, "no-pd": {"pd"}, "no-pivots": {"pivots"},
            "no-output": {"output"}, "none": {"abi", "pd", "pivots", "output"},
            "defer-pivots": {"defer"}, "pd-and": {"pdand"}, "pd-noscan": {"noscan"},
            "all-three": {"defer", "pdand", "noscan"}, "defer-noscan": {"defer", "noscan"},
            "cheap-pivots": {"cheap"}}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="hubble")
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--calls", type=int, default=100000, help="calls per timed run")
    ap.add_argument("--flags", default="-O2")
    ap.add_argument("--cc", default=shutil.which("gcc") or "cc")
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--only", action="append", default=None, help="a subset of the variants")
    ap.add_argument("--source", default=None, metavar="DIR",
                    help="take <name>.c/.h from DIR (e.g. generated/<name>) instead of generating them")
    ap.add_argument("--entry", default="rhs_prepared", choices=["rhs_prepared", "rhs_prepared_vbar"],
                    help="the function timed (rhs_prepared_vbar: after rhs_vbar_check, vbar handed out)")
    ap.add_argument("--baseline", default=None, metavar="DIR",
                    help="also time <name>.c/.h of DIR as the variant 'baseline' (e.g. another commit's generated/<name>)")
    args = ap.parse_args(argv)
    sc = load_spacecraft(Path(args.config) if args.config.endswith(".toml") else ROOT / "configs" / f"{args.config}.toml")
    model = derive(sc) if args.source is None else None
    name = sc.name if model is None else model.name
    NAME = name.upper()
    build = Path(tempfile.mkdtemp(prefix="bench_checks_"))
    names = (args.only or list(VARIANTS)) + (["baseline"] if args.baseline else [])
    rows = {}
    try:
        if args.source is None:
            files = cemit.render(cemit.build(model, f"configs/{args.config}.toml", sc.sha256))
        else:
            files = {k: (Path(args.source) / k).read_bytes() for k in (f"{name}.c", f"{name}.h")}
        if args.only is None and "isfinite" not in _core(files[f"{name}.c"].decode(), name):
            # a file with its pivot tests deferred already (the generator's default): the variants
            # that move inline tests do not apply
            skip = [v for v, w in VARIANTS.items() if w & {"defer", "cheap"}]
            names = [v for v in names if v not in skip]
            print(f"bench_checks: the pivot tests are deferred in this file; not timed: {', '.join(skip)}")
        harness = HARNESS.replace("NAME", name).replace("UP_", f"{NAME}_")
        if args.entry == "rhs_prepared_vbar":
            harness = harness.replace("xdot[UP_NX];".replace("UP_", f"{NAME}_"),
                                      f"xdot[{NAME}_NX], vb[{NAME}_NV];")
            harness = harness.replace(f"if ({name}_prepare(p, pd)) return 1;",
                                      f"if ({name}_prepare(p, pd) || {name}_rhs_vbar_check(u, pd)) return 1;")
            harness = harness.replace(f"{name}_rhs_prepared(xs[k], u, pd, xdot, work)",
                                      f"{name}_rhs_prepared_vbar(xs[k], u, pd, xdot, vb)")
            harness = harness.replace(f"{name}_rhs_prepared(xs[r & 15], u, pd, xdot, work)",
                                      f"{name}_rhs_prepared_vbar(xs[r & 15], u, pd, xdot, vb)")
            assert harness.count("_rhs_prepared_vbar(") == 2, harness
        for v in names:
            d = build / v
            d.mkdir()
            fv = files if v != "baseline" else {k: (Path(args.baseline) / k).read_bytes() for k in files}
            for k, b in fv.items():
                (d / k).write_bytes(b)
            src = fv[f"{name}.c"].decode()
            (d / f"{name}.c").write_text(strip(src, name, NAME, VARIANTS.get(v, set())))
            (d / "main.c").write_text(harness)
            rows[v] = compile_variant(d, args.cc, args.flags.split(), name)
        time_interleaved(build, names, rows, args.rounds, args.calls)
        print(f"{name}: {args.cc} -std=c99 {args.flags}; median of {args.rounds} interleaved runs of "
              f"{args.calls} calls of {name}_{args.entry}; asm counts of {name}_rhs_core_ (objdump)")
        print("| variant | median/call | min | vs first | instr/call | insns | (%rsp) | xmm copies | same results |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
        print_rows(names, rows, build, args.callgrind, ["insns", "rsp", "copies"])
    finally:
        shutil.rmtree(build, ignore_errors=True)


if __name__ == "__main__":
    main()
