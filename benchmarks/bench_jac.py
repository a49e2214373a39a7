"""Per-evaluation time of the exact Jacobian of xdot = f(x, u, p), side by side:

* flexmex rhs_jac_prepared -- ``<name>_rhs_jac_prepared(x, u, pd)`` (generated/<name>/<name>_jac.c),
                              pd = ``<name>_prepare(p)`` once outside the loop (what an
                              integrator or an FMU calls: the parameters are constant in a run);
* flexmex rhs_jac          -- ``<name>_rhs_jac(x, u, p)``: prepare into work + the same program;
* CasADi C jacobian        -- CasADi's code generation (CodeGenerator / Function.generate) of
                              ``casadi.jacobian`` of the model's .casadi rhs in x and in u (one
                              function, outputs d xdot/dx and d xdot/du, sparse), from p;
* CasADi C jacobian (pd in) -- the same inputs as rhs_jac_prepared: ``casadi.jacobian`` in x
                              and u of flexmex's prepared program (x, u, pd -> xdot) given to
                              CasADi as SX (benchmarks/bench_rhs.py casadi_pd_function), pd an
                              input computed once;
* flexmex rhs_prepared     -- one rhs evaluation, for scale.

All C is compiled with the same compiler and flags, once per flag set (``--flags``,
repeatable; default ``-O2``, the portable build, and ``-O2 -march=native -ffp-contract=off``,
the runtime's host-ISA build; -std=c99 added), linked into one harness per variant and timed
by the same C loop in process CPU time;
the executables run in interleaved rounds so that machine load hits them alike; the table
reports medians and the ratio CasADi / row (> 1: faster than CasADi's generated C).  Compile
times are reported apart.  The flexmex Jacobians are checked against casadi.jacobian in
process (max relative error printed).  Each row gets its flop count (benchmarks/_machine.py:
``+ - * /`` of ``<name>_rhs_jac_core_`` / ``<name>_rhs_core_`` / CasADi's ``casadi_f0`` as
written) and its time as a multiple of the two-multiply-pipe bound (flops / 2 per cycle at the
clock measured in the same run); the load average is printed before and after.

    python benchmarks/bench_jac.py [--config smallsat_cmg] [--rounds 5] [--repeats 9] [--flags "-O2" ...]
                                   [--no-pd-in]
"""
from __future__ import annotations

import argparse
import json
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

from flexmex.derive.emit import casadi as casadi_emit  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parent))
import _machine                                        # noqa: E402

DEFAULT_FLAGS = ["-O2", "-O2 -march=native -ffp-contract=off"]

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
    int repeats = argc > 2 ? atoi(argv[2]) : 9, r, k, rc = 0;
    static double x[@nx@], out1[@n1@], out2[@n2@];
    double sink = 0.0;
@setup@
    for (k = 0; k < @nx@; ++k) x[k] = X[k];
@call@
    for (k = 0; k < @n1@; ++k) printf("%s%.17g", k ? " " : "", out1[k]);
    printf("\n");
    for (r = 0; r < repeats; ++r) {
        double t0 = now();
        for (i = 0; i < n; ++i) {
@call@
            sink += out1[0];
        }
        printf("%.9g\n", (now() - t0) / (double)n);
    }
    fprintf(stderr, "rc %d sink %g\n", rc, sink);
    (void)out2;
    return rc != 0;
}
"""


def _fmt(v):
    return ", ".join(repr(float(a)) for a in v)


def main(argv=None):
    import casadi as ca

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="smallsat_cmg", help="a model of generated/")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=9)
    ap.add_argument("--flags", action="append", default=None,
                    help=f"compiler flag set (repeatable; default {DEFAULT_FLAGS}); -std=c99 is added")
    ap.add_argument("--no-pd-in", action="store_true", help="skip the CasADi (pd in) row (needs derive + emit)")
    ap.add_argument("--cc", default=shutil.which("gcc") or "cc")
    args = ap.parse_args(argv)
    name = args.config
    NAME = name.upper()
    gen = ROOT / "generated" / name
    man = json.loads((gen / "manifest.json").read_text())
    nx, nu, np_ = (man["dimensions"][k] for k in ("nx", "nu", "np"))
    hdr = (gen / f"{name}.h").read_text()

    def macro(m):
        import re
        return int(re.search(rf"#define {NAME}_{m} (\d+)", hdr).group(1))

    nnzx, nnzu, npd, nwork = macro("JX_NNZ"), macro("JU_NNZ"), macro("NPD"), macro("NWORK")
    fns = casadi_emit.load(gen / f"{name}.casadi")
    p = np.array([q["default"] for q in man["parameters"]])
    rng = np.random.default_rng(0)
    xc = np.zeros(nx)
    for i, s in enumerate(man["states"]):
        xc[i] = (rng.uniform(-1, 1) if s["name"].startswith("delta_") else
                 0.01 * rng.standard_normal() if s["name"].startswith("nu_") else 0.0)
    q = rng.standard_normal(4)
    xc[[s["name"] for s in man["states"]].index("q_0"):][:4] = q / np.linalg.norm(q)
    vb = 0.05 * rng.standard_normal(man["dimensions"]["nv"])
    pbar = np.array(fns["phi"](xc, p)) @ vb + np.array(fns["p0"](xc, p)).ravel()
    x = xc.copy()
    for m in man["momenta"]:
        x[m["state_index"]] = pbar[m["index"]]
    u = 0.1 * rng.standard_normal(nu)

    X, U, Pp = ca.SX.sym("x", nx), ca.SX.sym("u", nu), ca.SX.sym("p", np_)
    f = fns["rhs"](X, U, Pp)
    jac = ca.Function(f"{name}_cjac", [X, U, Pp], [ca.jacobian(f, X), ca.jacobian(f, U)], ["x", "u", "p"], ["Jx", "Ju"])
    build = Path(tempfile.mkdtemp(prefix="bench_jac_"))
    cg = ca.CodeGenerator(f"{name}_cjac.c", {"with_header": True})
    cg.add(jac)
    cg.generate(str(build) + "/")
    cnx, cnu = jac.sparsity_out(0).nnz(), jac.sparsity_out(1).nnz()

    flag_sets = args.flags or DEFAULT_FLAGS
    pd_in = None
    if not args.no_pd_in:
        from bench_rhs import casadi_pd_function
        from flexmex.derive.emit import c as cemit
        from flexmex.derive.model import derive
        from flexmex.derive.spec import load_spacecraft

        sc = load_spacecraft(ROOT / "configs" / f"{name}.toml")
        model = derive(sc)
        ctx = cemit.build(model, f"configs/{name}.toml", sc.sha256)
        rhs_pd = casadi_pd_function(model, ctx)
        Xs, Us, PDs = (ca.SX.sym(k, n_) for k, n_ in (("x", nx), ("u", nu), ("pd", rhs_pd.size1_in(2))))
        fpd = rhs_pd(Xs, Us, PDs)
        pd_in = ca.Function(f"{name}_cjacpd", [Xs, Us, PDs], [ca.jacobian(fpd, Xs), ca.jacobian(fpd, Us)],
                            ["x", "u", "pd"], ["Jx", "Ju"])
        cg = ca.CodeGenerator(f"{name}_cjacpd.c", {"with_header": True})
        cg.add(pd_in)
        cg.generate(str(build) + "/")
    inc = f'#include "{name}.h"'
    variants = {
        "flexmex rhs_jac_prepared": (inc, f"    static double pd[{npd}], w[{nwork}];\n    rc |= {name}_prepare(P, pd);",
                                     f"            rc |= {name}_rhs_jac_prepared(x, U, pd, out1, out2, w);", nnzx, nnzu,
                                     [gen / f"{name}.c", gen / f"{name}_jac.c"]),
        "flexmex rhs_jac": (inc, f"    static double w[{nwork}];", f"            rc |= {name}_rhs_jac(x, U, P, out1, out2, w);",
                            nnzx, nnzu, [gen / f"{name}.c", gen / f"{name}_jac.c"]),
        "CasADi C jacobian": (f'#include "{name}_cjac.h"',
                              f"    casadi_int sa, sr, si, sw;\n    static const double *arg[8]; static double *res[8];\n"
                              f"    static casadi_int iw[100000]; static double cw[1000000];\n"
                              f"    {name}_cjac_work(&sa, &sr, &si, &sw);\n"
                              f"    if (si > 100000 || sw > 1000000 || sa > 8 || sr > 8) return 5;\n"
                              f"    arg[0] = x; arg[1] = U; arg[2] = P; res[0] = out1; res[1] = out2;",
                              f"            rc |= {name}_cjac(arg, res, iw, cw, 0);", cnx, cnu, [build / f"{name}_cjac.c"]),
        "flexmex rhs_prepared": (inc, f"    static double pd[{npd}], w[{nwork}];\n    rc |= {name}_prepare(P, pd);",
                                 f"            rc |= {name}_rhs_prepared(x, U, pd, out1, w);", nx, 1,
                                 [gen / f"{name}.c"]),
    }
    if pd_in is not None:
        variants["CasADi C jacobian (pd in)"] = (
            inc + f'\n#include "{name}_cjacpd.h"',
            f"    casadi_int sa, sr, si, sw;\n    static const double *arg[8]; static double *res[8];\n"
            f"    static casadi_int iw[100000]; static double cw[1000000]; static double pd[{npd}];\n"
            f"    rc |= {name}_prepare(P, pd);\n"
            f"    {name}_cjacpd_work(&sa, &sr, &si, &sw);\n"
            f"    if (si > 100000 || sw > 1000000 || sa > 8 || sr > 8) return 5;\n"
            f"    arg[0] = x; arg[1] = U; arg[2] = pd; res[0] = out1; res[1] = out2;",
            f"            rc |= {name}_cjacpd(arg, res, iw, cw, 0);", pd_in.sparsity_out(0).nnz(),
            pd_in.sparsity_out(1).nnz(), [build / f"{name}_cjacpd.c", gen / f"{name}.c"])
    jsrc_text = (gen / f"{name}_jac.c").read_text()
    rsrc_text = (gen / f"{name}.c").read_text()
    flops = {"flexmex rhs_jac_prepared": _machine.c_flops(jsrc_text, f"{name}_rhs_jac_core_")["flops"],
             "CasADi C jacobian": _machine.c_flops((build / f"{name}_cjac.c").read_text(), "casadi_f0")["flops"],
             "flexmex rhs_prepared": _machine.c_flops(rsrc_text, f"{name}_rhs_core_")["flops"]}
    flops["flexmex rhs_jac"] = flops["flexmex rhs_jac_prepared"] + _machine.c_flops(rsrc_text, f"{name}_prepare_")["flops"]
    if pd_in is not None:
        flops["CasADi C jacobian (pd in)"] = _machine.c_flops((build / f"{name}_cjacpd.c").read_text(),
                                                              "casadi_f0")["flops"]
    load_before = _machine.load()
    exes, compile_s = {}, {}
    objs: dict = {}
    for (label, (include, setup, call, n1, n2, srcs)), (fi, fl) in (
            (v, f) for f in enumerate(flag_sets) for v in variants.items()):
        flags = ["-std=c99", *fl.split()]
        stem = label.replace(" ", "_").replace("(", "").replace(")", "") + f"_{fi}"
        src = build / f"{stem}.c"
        src.write_text(HARNESS.replace("@include@", include).replace("@setup@", setup).replace("@call@", call)
                       .replace("@nx@", str(nx)).replace("@nu@", str(nu)).replace("@np@", str(np_))
                       .replace("@n1@", str(max(n1, 1))).replace("@n2@", str(max(n2, 1)))
                       .replace("@x@", _fmt(x)).replace("@u@", _fmt(u)).replace("@p@", _fmt(p)))
        ct = 0.0
        olist = []
        for s in srcs:
            if (s, fi) not in objs:
                t0 = time.perf_counter()
                o = build / (s.stem + f"_{fi}.o")
                subprocess.run([args.cc, *flags, f"-I{gen}", "-c", str(s), "-o", str(o)], check=True)
                objs[(s, fi)] = (o, time.perf_counter() - t0)
            olist.append(objs[(s, fi)][0])
            ct += objs[(s, fi)][1]
        compile_s[(label, fl)] = ct
        exe = build / stem
        subprocess.run([args.cc, *flags, f"-I{gen}", f"-I{build}", "-o", str(exe), str(src), *map(str, olist), "-lm"],
                       check=True)
        exes[(label, fl)] = exe

    # correctness: flexmex Jx vs casadi.jacobian in process
    import re
    ref = np.array(jac(x, u, p)[0])
    jsrc = (gen / f"{name}_jac.c").read_text()
    colptr = [int(t) for t in re.search(rf"{name}_jx_colptr\[[^\]]*\] = \{{([^}}]*)\}}", jsrc).group(1).split(",")]
    rowind = [int(t) for t in re.search(rf"{name}_jx_rowind\[[^\]]*\] = \{{([^}}]*)\}}", jsrc).group(1).split(",")]
    results: dict = {k: [] for k in exes}
    n = {}
    for key, exe in exes.items():                        # calibrate: a batch of ~20 ms
        label = key[0]
        k = 10
        while True:
            out = subprocess.run([str(exe), str(k), "1"], capture_output=True, text=True, check=True).stdout.splitlines()
            if float(out[1]) * k > 0.02 or k > 10 ** 7:
                break
            k *= 4
        n[key] = k
        if label.startswith("flexmex rhs_jac") or label == "CasADi C jacobian (pd in)":
            vals = np.array(out[0].split(), float)
            scale = np.maximum(np.abs(ref), 1e-3 * np.abs(ref).max())
            if label.startswith("flexmex"):
                D = np.zeros((nx, nx))
                for j in range(nx):
                    for kk in range(colptr[j], colptr[j + 1]):
                        D[rowind[kk], j] = vals[kk]
            else:   # CasADi's own sparsity (pd in)
                D = np.array(ca.DM(pd_in.sparsity_out(0), vals).full())
            print(f"{label} ({key[1]}): max relative error vs casadi.jacobian {np.max(np.abs(D - ref) / scale):.2e}")
    keys = list(exes)
    for r in range(args.rounds):
        for key in keys[r % len(keys):] + keys[: r % len(keys)]:
            out = subprocess.run([str(exes[key]), str(n[key]), str(args.repeats)], capture_output=True, text=True,
                                 check=True).stdout.splitlines()
            results[key] += [float(s) for s in out[1:]]
    hz, how = _machine.clock_hz(args.cc)
    med = {k: statistics.median(v) for k, v in results.items()}
    print(f"\n{name}: nx = {nx}, nu = {nu}; nonzeros Jx {nnzx} (flexmex) / {cnx} (CasADi), Ju {nnzu} / {cnu}; "
          f"{args.cc} -std=c99 + flags below; {args.rounds} rounds x {args.repeats} batches, interleaved")
    print(f"clock {hz / 1e9:.3f} GHz ({how}); load before {load_before}, after {_machine.load()}; "
          f"flops = + - * / as written; bound = flops / 2 per cycle")
    for fl in flag_sets:
        base = med[("CasADi C jacobian (pd in)" if pd_in is not None else "CasADi C jacobian", fl)]
        print(f"\nflags {fl}; ratio = CasADi{' (pd in)' if pd_in is not None else ''} / this\n")
        print("| variant | median per call (us) | ratio | flops | x bound | compile (s) |")
        print("|---|---:|---:|---:|---:|---:|")
        for label in variants:
            m_ = med[(label, fl)]
            print(f"| {label} | {m_ * 1e6:.2f} | {base / m_:.2f} | {flops[label]} | "
                  f"{m_ / _machine.bound_s(flops[label], hz):.2f} | {compile_s[(label, fl)]:.1f} |")
    shutil.rmtree(build, ignore_errors=True)


if __name__ == "__main__":
    main()
