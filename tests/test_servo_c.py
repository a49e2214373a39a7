"""The servo replay in the C runtime (issue 11 part 2): runtime/csrc/driver.c's internal servo
family (servo_add, seed eq. 244) against the Python reference loop (replay._replay_servo_py) on
a pyramid4 optimum (10 deg about x in 60 s, minimum effort, 12 intervals; dt = 0.01 s, 6000 RK4
steps): the same full-model trajectory to rounding and the same clip counters."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def opt(pyramid4_x10):
    """tests/conftest.py's pyramid4_x10 (10 deg about x in 60 s, minimum effort, 12 intervals)."""
    from flexmex.runtime.optimize import problem as pb

    m, red, man, sol = pyramid4_x10
    return m, red, sol, man, pb


def _agree(m, rc, rq):
    """max |x_C - x_py| per state against the state's peak; the states that stay below 1e-6
    (SI units; rounding-level ones here, e.g. q_2, q_3 ~1e-17) absolutely."""
    assert np.array_equal(rc.t, rq.t) and rc.x.shape == rq.x.shape
    peak = np.abs(rq.x).max(axis=0)
    dx = np.abs(rc.x - rq.x).max(axis=0)
    big = peak > 1e-6
    rel = float((dx[big] / peak[big]).max())
    tiny = float(dx[~big].max()) if (~big).any() else 0.0
    print("C vs py: states below 1e-6 abs", tiny, [m.states[i] for i in np.nonzero(~big)[0]])
    du = float(np.abs(rc.u - rq.u).max())
    dW = float(np.abs(rc.W - rq.W).max() / max(np.abs(rq.W).max(), 1e-300))
    worst = [m.states[i] for i in np.nonzero(big)[0]][int(np.argmax(dx[big] / peak[big]))]
    print("C vs py: state rel", rel, worst, "peak", float(peak[m.states.index(worst)]), "u abs", du, "W rel", dW)
    assert rel <= 1e-10                       # observed 6.6e-15 (clip case), 3.6e-13 (perturbed: q_3, peak 4e-6)
    assert tiny <= 1e-14                      # observed 3.6e-17
    assert du <= 1e-12 * float(np.abs(rq.u).max())          # observed ~2e-17 N m (peak 5.5e-3)
    assert dW <= 1e-12                        # observed 7e-16
    # the law internals: delta_dot_des_j (the optimum's rates) equal
    for j in range(1, len(m.devices) + 1):
        k = rc.names["aux"].index(f"delta_dot_des_{j}")
        assert np.abs(rc.aux[:, k] - rq.aux[:, k]).max() <= 1e-15


def test_servo_c_matches_python_reference_clip_binding(opt):
    """A limit of 4e-3 N m (below the feed-forward's peak 5.5e-3): the clip binds; C and Python
    count the same clipped stages (observed 4856), steps (1215), first clip time (18.23 s) and
    agree on the peak demand and the trajectory."""
    from flexmex.runtime.optimize import replay as rp

    m, red, sol, man, _ = opt
    rc, _ = rp.replay_servo(red, sol, man, torque_max=4e-3)
    rq, _ = rp._replay_servo_py(red, sol, man, torque_max=4e-3)
    sc, sq = rc.stats["servo"], rq.stats["servo"]
    print("C", sc, "\npy", sq)
    assert sc["torque_clipped"] and sq["torque_clipped"]
    for k in ("clipped_stages", "clipped_steps", "first_clip_t_s"):
        assert sc[k] == sq[k], k
    assert sc["clipped_stages"] > 1000
    for k in ("peak_demanded_torque_Nm", "peak_servo_torque_Nm", "servo_correction"):
        assert sc[k] == pytest.approx(sq[k], rel=1e-10), k
    assert np.abs(rc.u[:, red.gg_inputs]).max() <= 4e-3          # applied: clipped
    _agree(m, rc, rq)


def test_servo_c_matches_python_reference_servo_acting(opt):
    """A start off the optimum (h_ga_1 raised: gimbal 1 turning), no limit: the servo acts
    (its correction is not small) and C and Python agree; the C run is the one the CLI uses."""
    from flexmex.runtime.optimize import replay as rp

    m, red, sol, man, pb = opt
    x1 = man.x0.copy()
    x1[m.state_index("h_ga_1")] += 1e-3 * m.param("I_sw_1")
    man1 = pb.Maneuver(man.q0, man.qf, 60.0, False, x1, man.s0, "x:10 perturbed")
    rc, _ = rp.replay_servo(red, sol, man1)
    rq, _ = rp._replay_servo_py(red, sol, man1)
    sc, sq = rc.stats["servo"], rq.stats["servo"]
    print("C", sc, "\npy", sq)
    assert "torque_clipped" not in sc
    assert sc["peak_servo_torque_Nm"] == pytest.approx(sq["peak_servo_torque_Nm"], rel=1e-10)
    assert sc["peak_servo_torque_Nm"] > 1e-6
    _agree(m, rc, rq)


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
int fx_drv_run(const double *p, const double *I_body, const double *clf, const int *ip, const double *dp,
               int method, double t0, double dt, long nsteps, long every, const double *dp5o,
               const double *tout, long nt, const double *x0,
               double *T, double *X, double *U, double *Y, double *TV, double *AUX, int naux,
               int (*progress)(double, long), long progress_every, double *stats, double *dwork, long ndwork);
long fx_drv_work_size(int run);
void fx_info(int *dims);
static double *rd(long n)
{
    double *a = malloc((size_t)(n > 0 ? n : 1) * sizeof(double));
    long i;
    for (i = 0; i < n; ++i)
        if (scanf("%lf", &a[i]) != 1)
            exit(3);
    return a;
}
int main(void)
{
    long np, ncl, nip, ndp, nsteps, i, nw;
    int dims[6], naux, *ip, rc;
    double dt, *p, *Ib, *cl, *dpv, *x0, *ipd, *T, *X, *U, *Y, *TV, *AUX, st[18], dp5o[6] = {0}, tout[1] = {0}, *w;
    if (scanf("%ld %ld %ld %ld %ld %lf %d", &np, &ncl, &nip, &ndp, &nsteps, &dt, &naux) != 7)
        return 3;
    fx_info(dims);
    p = rd(np); Ib = rd(9); cl = rd(ncl); ipd = rd(nip); dpv = rd(ndp); x0 = rd(dims[0]);
    ip = malloc((size_t)nip * sizeof(int));
    for (i = 0; i < nip; ++i)
        ip[i] = (int)ipd[i];
    T = calloc(2, sizeof(double)); X = calloc(2 * (size_t)(dims[0] + 1), sizeof(double));
    U = calloc(2 * (size_t)dims[1], sizeof(double)); Y = calloc(2 * (size_t)dims[4], sizeof(double));
    TV = calloc(4, sizeof(double)); AUX = calloc(2 * (size_t)naux, sizeof(double));
    nw = fx_drv_work_size(1);
    w = calloc((size_t)nw, sizeof(double));
    rc = fx_drv_run(p, Ib, cl, ip, dpv, 0, 0.0, dt, nsteps, nsteps, dp5o, tout, 0, x0, T, X, U, Y, TV, AUX, naux,
                    0, nsteps, st, w, nw);
    printf("%d\n", rc);
    for (i = 0; i < 18; ++i)
        printf("%.17g ", st[i]);
    printf("\n");
    for (i = 0; i < dims[0] + 1; ++i)
        printf("%.17g ", X[dims[0] + 1 + i]);
    printf("\n");
    free(p); free(Ib); free(cl); free(ipd); free(dpv); free(x0); free(ip); free(T); free(X); free(U); free(Y);
    free(TV); free(AUX); free(w);
    return 0;
}
"""


@pytest.mark.skipif(__import__("shutil").which("gcc") is None, reason="gcc not found")
def test_servo_c_under_sanitizers(opt, tmp_path):
    """The servo family's driver path (driver.c servo_setup / servo_add, Cholesky in the fixed
    buffers) built with -fsanitize=address,undefined (and -Werror) into a small C main fed the
    packed arrays of the clip-binding case: clean, and the same final state and counters as the
    library (ctypes) run."""
    import os
    import subprocess

    from flexmex.runtime import inputs as inmod
    from flexmex.runtime import model as mm
    from flexmex.runtime import sim as simmod
    from flexmex.runtime.inputs import InputSchedule
    from flexmex.runtime.optimize import replay as rp

    m, red, sol, man, _ = opt
    dt, n, tk, U, th, W = rp._servo_tables(red, sol, rp.DT_TARGET)
    sched = inmod.for_run(InputSchedule(tk, U, "hold", "test", tuple(m.inputs)), "rk4", dt, 0.0, n * dt, "stage")
    pk = simmod.pack_law(m, "none", {}, man.x0, inputs=sched, servo=(th, W, rp.K_DELTA, 4e-3))
    naux = simmod.AUX_BASE + 2 * len(m.devices)
    head = f"{m.params.size} {pk.cl.size} {pk.ip.size} {pk.dp.size} {n} {dt!r} {naux}"
    body = [np.asarray(a, float).reshape(-1) for a in (m.params, pk.I_body, pk.cl, pk.ip, pk.dp, man.x0)]
    text = head + "\n" + "\n".join(" ".join(repr(float(v)) for v in a) for a in body) + "\n"
    (tmp_path / "harness.c").write_text(HARNESS)
    gdir = REPO / "generated" / m.name
    srcs = [str(gdir / f"{m.name}.c")] + [str(mm.CSRC / f) for f in mm.RUNTIME_SOURCES]
    cmd = ["gcc", "-std=c99", "-O1", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
           "-fno-sanitize-recover=all", "-Wall", "-Wextra", "-Wpedantic", "-Werror", *mm._defines(m.name),
           f"-I{gdir}", f"-I{mm.CSRC}", "-o", "h", "harness.c", *srcs, "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0 and not r.stderr.strip(), r.stderr
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0", UBSAN_OPTIONS="print_stacktrace=1")
    r = subprocess.run([str(tmp_path / "h")], input=text, capture_output=True, text=True, cwd=tmp_path, env=env,
                       timeout=300)
    assert r.returncode == 0 and not r.stderr.strip(), r.stderr[-3000:]
    rc_line, st_line, x_line = r.stdout.splitlines()
    st = np.array(st_line.split(), float)
    xf = np.array(x_line.split(), float)
    assert int(rc_line) == 0
    rc, _ = rp.replay_servo(red, sol, man, torque_max=4e-3)
    sc = rc.stats["servo"]
    print("ASan run: stats", st[12:], "final |dx|", np.abs(xf[:m.nx] - rc.x[-1]).max())
    assert (int(st[12]), int(st[13]), float(st[14])) == (sc["clipped_stages"], sc["clipped_steps"], sc["first_clip_t_s"])
    assert np.abs(xf[:m.nx] - rc.x[-1]).max() <= 1e-12 * np.abs(rc.x[-1]).max()
