"""Per-evaluation time of the equations of motion xdot = f(x, u, p), four ways:

* flexmex C       -- the generated standalone C (derive.emit.c), timed by a C loop;
* CasADi C        -- CasADi's own code generation (Function.generate) of the SX rhs built by
                     derive.emit.casadi, same compiler and flags, timed by the same C loop;
* CasADi          -- the same SX Function called in-process from Python (its VM + call overhead);
* NumPy           -- derive.numeric.NumericModel.rhs (lambdify + numpy.linalg.solve).

Each repeat times a batch of evaluations in process CPU time (CLOCK_PROCESS_CPUTIME_ID in C,
time.process_time in Python: robust on a loaded machine); the table reports the median over
the repeats of the time per evaluation, and the ratio to flexmex C.  The four results are
checked to agree.

    python benchmarks/bench_rhs.py [--config hubble] [--modes N] [--repeats 15] [--cc gcc]
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from derive.emit import c as cemit                      # noqa: E402
from derive.emit import casadi as casadi_emit           # noqa: E402
from derive.model import derive                         # noqa: E402
from derive.spec import load_spacecraft                 # noqa: E402

CFLAGS = ["-std=c99", "-O2"]

HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
@include@

static const double X[@nx@] = {@x@};
static const double U[@nu@] = {@u@};
static const double P[@np@] = {@p@};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 1000, i;
    int repeats = argc > 2 ? atoi(argv[2]) : 15, r, k, rc = 0;
    double x[@nx@], xdot[@nx@], sink = 0.0;
@setup@
    for (k = 0; k < @nx@; ++k) x[k] = X[k];
    /* one call for the result, then the timed batches */
@call@
    for (k = 0; k < @nx@; ++k) printf("%s%.17g", k ? " " : "", xdot[k]);
    printf("\n");
    for (r = 0; r < repeats; ++r) {
        double t0 = now();
        for (i = 0; i < n; ++i) {
@call@
            sink += xdot[0];
        }
        printf("%.9g\n", (now() - t0) / (double)n);
    }
    fprintf(stderr, "rc %d sink %g\n", rc, sink);
    return rc != 0;
}
"""


def _fmt(v):
    return ", ".join(repr(float(a)) for a in v)


def _harness(include, setup, call, x, u, p):
    return (HARNESS.replace("@include@", include).replace("@setup@", setup).replace("@call@", call)
            .replace("@nx@", str(len(x))).replace("@nu@", str(len(u))).replace("@np@", str(len(p)))
            .replace("@x@", _fmt(x)).replace("@u@", _fmt(u)).replace("@p@", _fmt(p)))


def _compile(cc, out, sources, cwd):
    t = time.perf_counter()
    subprocess.run([cc, *CFLAGS, "-o", out, *sources, "-lm"], cwd=cwd, check=True)
    return time.perf_counter() - t


def _run_c(exe, n, repeats):
    out = subprocess.run([str(exe), str(n), str(repeats)], capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    return np.array(lines[0].split(), float), [float(s) for s in lines[1:]]


def _time_py(fn, repeats, target=0.2):
    fn()
    n, t = 1, 0.0
    while True:                                           # calibrate a batch of >= target/5 s
        t0 = time.process_time()
        for _ in range(n):
            fn()
        t = time.process_time() - t0
        if t > target / 5 or n > 1e6:
            break
        n *= 4
    times = []
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        times.append((time.process_time() - t0) / n)
    return times


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="hubble")
    ap.add_argument("--modes", type=int, default=None, help="assumed modes per appendage (default: the file's)")
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--cc", default=shutil.which("gcc") or "cc")
    ap.add_argument("--keep", action="store_true", help="keep the build directory")
    args = ap.parse_args(argv)

    sc = load_spacecraft(ROOT / "configs" / f"{args.config}.toml", modes_override=args.modes)
    model = derive(sc)
    name, NAME = model.name, model.name.upper()
    num = model.numeric()
    rng = np.random.default_rng(0)
    p = num.default_params()
    gim = [d for d in model.devices if d.gimballed]
    nmod = sum(len(a.nu) for a in model.appendages)
    x = num.state_from(p=p, q=rng.standard_normal(4), omega=0.01 * rng.standard_normal(3),
                       delta=rng.uniform(-1, 1, len(gim)), delta_dot=0.1 * rng.standard_normal(len(gim)),
                       nu=0.01 * rng.standard_normal(nmod), mu=0.01 * rng.standard_normal(nmod))
    u = 0.1 * rng.standard_normal(num.nu)

    build = Path(tempfile.mkdtemp(prefix="bench_rhs_"))
    try:
        # flexmex C
        for k, v in cemit.emit(model, f"configs/{args.config}.toml", sc.sha256).items():
            (build / k).write_bytes(v)
        (build / "bench_flexmex.c").write_text(_harness(
            f'#include "{name}.h"', f"    static double work[{NAME}_NWORK];",
            f"            rc |= {name}_rhs(x, U, P, xdot, work);", x, u, p))
        t_cc_fm = _compile(args.cc, "bench_flexmex", ["bench_flexmex.c", f"{name}.c"], build)

        # CasADi: SX function, its generated C
        rhs = casadi_emit.build(model).functions["rhs"]
        import casadi as ca

        cg = ca.CodeGenerator("casadi_rhs.c", {"with_header": True})
        cg.add(rhs)
        cg.generate(str(build) + "/")
        setup = ("    casadi_int sz_arg, sz_res, sz_iw, sz_w;\n"
                 "    const casadi_real **arg; casadi_real **res; casadi_int *iw; casadi_real *w;\n"
                 "    rhs_work(&sz_arg, &sz_res, &sz_iw, &sz_w);\n"
                 "    arg = malloc(sizeof(*arg) * (size_t)(sz_arg > 3 ? sz_arg : 3));\n"
                 "    res = malloc(sizeof(*res) * (size_t)(sz_res > 1 ? sz_res : 1));\n"
                 "    iw = malloc(sizeof(*iw) * (size_t)(sz_iw > 0 ? sz_iw : 1));\n"
                 "    w = malloc(sizeof(*w) * (size_t)(sz_w > 0 ? sz_w : 1));\n"
                 "    arg[0] = x; arg[1] = U; arg[2] = P; res[0] = xdot;\n")
        (build / "bench_casadi.c").write_text(_harness(
            '#include "casadi_rhs.h"', setup, "            rc |= rhs(arg, res, iw, w, 0);", x, u, p))
        t_cc_ca = _compile(args.cc, "bench_casadi", ["bench_casadi.c", "casadi_rhs.c"], build)

        n_c = 2000
        xd_fm, t_fm = _run_c(build / "bench_flexmex", n_c, args.repeats)
        xd_ca, t_ca = _run_c(build / "bench_casadi", n_c, args.repeats)
        xd_ref = num.rhs(x, u, p)
        xd_sx = np.array(rhs(x, u, p)).ravel()
        t_sx = _time_py(lambda: rhs(x, u, p), args.repeats)
        t_np = _time_py(lambda: num.rhs(x, u, p), args.repeats)

        scale = np.max(np.abs(xd_ref))
        agree = {k: float(np.max(np.abs(v - xd_ref)) / scale)
                 for k, v in (("flexmex C", xd_fm), ("CasADi C", xd_ca), ("CasADi", xd_sx))}

        print(f"{name}: nx={num.nx} nv={num.nv} np={num.np}; modes per appendage "
              f"{sorted({len(a.nu) for a in model.appendages}) or '-'}; {args.cc} {' '.join(CFLAGS)}; "
              f"median of {args.repeats} repeats")
        rows = [("flexmex C (generated)", t_fm, t_cc_fm), ("CasADi C (Function.generate)", t_ca, t_cc_ca),
                ("CasADi in-process (SX)", t_sx, None), ("NumPy reference", t_np, None)]
        base = statistics.median(t_fm)
        print(f"{'implementation':30s} {'median/eval':>14s} {'ratio':>9s} {'compile':>9s}")
        for label, ts, tc in rows:
            med = statistics.median(ts)
            print(f"{label:30s} {med * 1e6:11.3f} us {med / base:9.2f} "
                  f"{(f'{tc:7.2f} s' if tc is not None else ''):>9s}")
        print("max |xdot - numpy| / max|xdot|: " + ", ".join(f"{k} {v:.1e}" for k, v in agree.items()))
        if max(agree.values()) > 1e-10:
            print("WARNING: implementations disagree", file=sys.stderr)
            return 1
        return 0
    finally:
        if args.keep:
            print(f"build directory: {build}")
        else:
            shutil.rmtree(build, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
