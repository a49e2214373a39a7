"""fmi2DoStep per step vs the C driver per step (issue 9: goal within 1.5x).

    python benchmarks/bench_fmu.py                 # smallsat_cmg and hubble, 7 repeats
    python benchmarks/bench_fmu.py --repeats 11 --models smallsat_cmg

Both integrate the same model with the same RK4 step (dt = 0.01 s, inputs constant, no control
law) from the same state:

* **C driver**: ``flexmex.runtime.sim.simulate(model, 'none', ...)`` -- one call into
  runtime/csrc/driver.c (``NAME_rhs_prepared`` per stage), samples every 10 s only;
  per step = wall / steps.
* **fmi2DoStep, H = dt**: the FMU's Co-Simulation (fmu_solver = 0, fmu_step = dt), one
  fmi2DoStep per RK4 step, called from a small C program (dlopen of binaries/linux64/NAME.so;
  so no Python is timed); per step = loop time / calls.
* **fmi2DoStep, H = 100 dt**: the same, 100 RK4 steps per fmi2DoStep.
* **fmi2DoStep from FMPy**: H = dt, from Python through FMPy's ctypes binding (what a Python
  co-simulation pays per call).

Runs are interleaved (driver, FMU, FMU, ...) within each repeat, medians over the repeats,
printed side by side with the ratio FMU / driver.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from flexmex.runtime import model as rmodel  # noqa: E402
from flexmex.runtime import sim  # noqa: E402
from flexmex.runtime.fmu import build_fmu  # noqa: E402
from flexmex.runtime.fmu.build import fmi2_headers  # noqa: E402

DT = 0.01
GOAL = 1.5

HARNESS = r"""
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "fmi2Functions.h"

static void logger(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c, fmi2String m, ...)
{
    (void)e; (void)n; (void)s; (void)c;
    fprintf(stderr, "%s\n", m);
}

#define SYM(T, f) T *f = (T *)dlsym(h, #f); if (!f) { fprintf(stderr, "no %s\n", #f); return 2; }

int main(int argc, char **argv)
{
    /* so guid H nsteps_total dt nx vr_x0 x0... */
    void *h = argc > 8 ? dlopen(argv[1], RTLD_NOW) : NULL;
    const char *guid = argv[2];
    double H = atof(argv[3]), dt = atof(argv[5]), t = 0.0, x;
    long n = atol(argv[4]), k;
    int nx = atoi(argv[6]), i;
    fmi2ValueReference vr_x0 = (fmi2ValueReference)atol(argv[7]), vr;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    struct timespec a, b;
    fmi2Component c;
    fmi2ValueReference vs = 0, vstep;
    fmi2Integer rk4 = 0;
    if (!h) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    {
        SYM(fmi2InstantiateTYPE, fmi2Instantiate)
        SYM(fmi2SetupExperimentTYPE, fmi2SetupExperiment)
        SYM(fmi2EnterInitializationModeTYPE, fmi2EnterInitializationMode)
        SYM(fmi2ExitInitializationModeTYPE, fmi2ExitInitializationMode)
        SYM(fmi2SetRealTYPE, fmi2SetReal)
        SYM(fmi2SetIntegerTYPE, fmi2SetInteger)
        SYM(fmi2DoStepTYPE, fmi2DoStep)
        SYM(fmi2FreeInstanceTYPE, fmi2FreeInstance)
        c = fmi2Instantiate("bench", fmi2CoSimulation, guid, "", &cb, fmi2False, fmi2False);
        if (!c) return 2;
        fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        fmi2SetInteger(c, &vs, 1, &rk4);
        vstep = (fmi2ValueReference)atol(argv[8 + nx]);
        fmi2SetReal(c, &vstep, 1, &dt);
        for (i = 0; i < nx; i++) {
            vr = vr_x0 + (fmi2ValueReference)i;
            x = atof(argv[8 + i]);
            fmi2SetReal(c, &vr, 1, &x);
        }
        fmi2EnterInitializationMode(c);
        if (fmi2ExitInitializationMode(c) != fmi2OK) return 3;
        clock_gettime(CLOCK_MONOTONIC, &a);
        for (k = 0; k < n; k++) {
            if (fmi2DoStep(c, t, H, fmi2True) != fmi2OK) return 3;
            t += H;
        }
        clock_gettime(CLOCK_MONOTONIC, &b);
        printf("%.9g\n", (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec));
        fmi2FreeInstance(c);
    }
    return 0;
}
"""


def build_harness(d: Path) -> Path:
    src = d / "harness.c"
    src.write_text(HARNESS)
    exe = d / "harness"
    cc = rmodel._compiler()
    subprocess.run(cc + ["-std=c99", "-O2", "-Wall", "-Wextra", f"-I{fmi2_headers()}", str(src), "-o", str(exe),
                         "-ldl"], check=True)
    return exe


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--models", nargs="+", default=["smallsat_cmg", "hubble"])
    ap.add_argument("--t-final", type=float, default=100.0, help="simulated seconds per run (dt = 0.01 s)")
    args = ap.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory(prefix="flexmex-bench-fmu-") as tmp:
        d = Path(tmp)
        exe = build_harness(d)
        for name in args.models:
            m = rmodel.load(name)
            t0 = time.perf_counter()
            fmu = build_fmu(name, d / f"{name}.fmu")
            t_build = time.perf_counter() - t0
            unz = d / name
            import zipfile

            from fmpy import read_model_description

            with zipfile.ZipFile(fmu) as zf:
                zf.extractall(unz)
            md = read_model_description(str(fmu))
            vr = {v.name: v.valueReference for v in md.modelVariables}
            so = unz / "binaries" / "linux64" / f"{name}.so"
            ng = len(m.gimballed)
            x0 = m.initial_state(omega=(0.01, -0.02, 0.015), delta_dot=[0.02] * ng)
            nsteps = int(round(args.t_final / DT))

            def fmu_c(H, ncalls):
                cmd = [str(exe), str(so), md.guid, repr(H), str(ncalls), repr(DT), str(m.nx), str(vr[f"x.{m.states[0]}"])]
                cmd += [repr(float(v)) for v in x0] + [str(vr["fmu_step"])]
                out = subprocess.run(cmd, capture_output=True, text=True, check=True)
                return float(out.stdout.strip())

            from fmpy.fmi2 import FMU2Slave

            def fmu_py(ncalls):
                s = FMU2Slave(guid=md.guid, unzipDirectory=str(unz), modelIdentifier=name, instanceName="py")
                s.instantiate()
                s.setupExperiment(startTime=0.0)
                s.setInteger([vr["fmu_solver"]], [0])
                s.setReal([vr["fmu_step"]], [DT])
                s.setReal([vr[f"x.{n}"] for n in m.states], list(x0))
                s.enterInitializationMode()
                s.exitInitializationMode()
                t, t1 = 0.0, time.perf_counter()
                for _ in range(ncalls):
                    s.doStep(t, DT)
                    t += DT
                wall = time.perf_counter() - t1
                s.freeInstance()
                return wall

            drv, f1, f100, fpy = [], [], [], []
            for _ in range(args.repeats):
                r = sim.simulate(m, "none", {}, x0, args.t_final, dt=DT, t_out=10.0)
                drv.append(r.stats["wall_s"] / r.stats["steps"])
                f1.append(fmu_c(DT, nsteps) / nsteps)
                f100.append(fmu_c(100 * DT, nsteps // 100) / (nsteps // 100 * 100))
                fpy.append(fmu_py(min(nsteps, 5000)) / min(nsteps, 5000))
            md_ = statistics.median
            rows.append((name, m.nx, md_(drv), md_(f1), md_(f100), md_(fpy), t_build))
    print(f"RK4, dt = {DT} s, {args.t_final:g} s simulated per run, medians of {args.repeats} interleaved repeats "
          f"(host load: {os.getloadavg()[0]:.2f})\n")
    print("| model | nx | C driver us/step | fmi2DoStep (H = dt) us/step | ratio | fmi2DoStep (H = 100 dt) "
          "us/step | ratio | fmi2DoStep from FMPy us/step | FMU build s |")
    print("|---|---|---|---|---|---|---|---|---|")
    ok = True
    for name, nx, drv, f1, f100, fpy, tb in rows:
        print(f"| {name} | {nx} | {drv * 1e6:.2f} | {f1 * 1e6:.2f} | {f1 / drv:.2f} | {f100 * 1e6:.2f} | "
              f"{f100 / drv:.2f} | {fpy * 1e6:.2f} | {tb:.1f} |")
        ok &= f1 / drv <= GOAL
    print(f"\ngoal fmi2DoStep (H = dt) within {GOAL}x of the driver: {'met' if ok else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
