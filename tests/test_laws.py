"""Tests of the runtime control-law library (runtime/csrc/laws.c) and the integrators
(runtime/csrc/integrate.c) against the numpy reference (runtime/laws_ref.py), numpy / scipy,
and the first-principles model (flexmex.derive.model).

Seed: K. A. Ford (1997), Chapters 5-6.  The C is compiled here with
``gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror`` into a temporary shared library and bound
with ctypes.  Small C test plants (harmonic oscillator, rigid body, rigid spacecraft with MWs or
CMGs in the state layout of docs/INTERFACES.md) are compiled alongside; the rigid plants are
themselves checked against flexmex.derive.model.
"""
from __future__ import annotations

import ctypes as C
import math
import os
import re
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import laws_ref as R

ROOT = Path(__file__).resolve().parents[1]
CSRC = ROOT / "runtime" / "csrc"
CONFIGS = ROOT / "configs"
CFLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fPIC"]
NMAX = R.NMAX
D2R = math.pi / 180.0

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not available")

# ============================================================================ C test plants

PLANTS_C = r"""
#include <math.h>
#include "laws.h"
#include "integrate.h"

/* harmonic oscillator y'' = -y + u0 */
int ho_rhs(const double *x, const double *u, const double *p, double *xd, double *w)
{ (void)p; (void)w; xd[0] = x[1]; xd[1] = -x[0] + u[0]; return 0; }

/* scalar x' = u */
int int_rhs(const double *x, const double *u, const double *p, double *xd, double *w)
{ (void)x; (void)p; (void)w; xd[0] = u[0]; return 0; }

/* law u = -k x (ctx: double k) */
int lin_law(void *ctx, double t, const double *x, double *u)
{ (void)t; u[0] = -(*(const double *)ctx) * x[0]; return 0; }

static void solve3c(const double *M, const double *b, double *x)
{
    double d = M[0]*(M[4]*M[8]-M[5]*M[7]) - M[1]*(M[3]*M[8]-M[5]*M[6]) + M[2]*(M[3]*M[7]-M[4]*M[6]);
    int i, k;
    for (i = 0; i < 3; ++i) {
        double A[9];
        for (k = 0; k < 9; ++k) A[k] = M[k];
        for (k = 0; k < 3; ++k) A[3*k+i] = b[k];
        x[i] = (A[0]*(A[4]*A[8]-A[5]*A[7]) - A[1]*(A[3]*A[8]-A[5]*A[6]) + A[2]*(A[3]*A[7]-A[4]*A[6])) / d;
    }
}
static void crossc(const double *a, const double *b, double *c)
{ c[0] = a[1]*b[2]-a[2]*b[1]; c[1] = a[2]*b[0]-a[0]*b[2]; c[2] = a[0]*b[1]-a[1]*b[0]; }
static void qdot(const double *q, const double *w, double *qd)
{
    qd[0] = 0.5*(-q[1]*w[0] - q[2]*w[1] - q[3]*w[2]);
    qd[1] = 0.5*( q[0]*w[0] - q[3]*w[1] + q[2]*w[2]);
    qd[2] = 0.5*( q[3]*w[0] + q[0]*w[1] - q[1]*w[2]);
    qd[3] = 0.5*(-q[2]*w[0] + q[1]*w[1] + q[0]*w[2]);
}

/* rigid body: x = [omega(3), q(4)], p = I (9), u = torque: I w' = -w x I w + u */
int rb_rhs(const double *x, const double *u, const double *p, double *xd, double *w)
{
    double Iw[3], c[3], r[3]; int i; (void)w;
    for (i = 0; i < 3; ++i) Iw[i] = p[3*i]*x[0] + p[3*i+1]*x[1] + p[3*i+2]*x[2];
    crossc(x, Iw, c);
    for (i = 0; i < 3; ++i) r[i] = -c[i] + u[i];
    solve3c(p, r, xd);
    qdot(x + 3, x, xd + 3);
    return 0;
}

/* parameters of the rigid device plants:
   p = [N, m, I_body(9), per device: a_s0(3), a_g(3), I_sw, I_tw, I_sg, I_gg, I_tg, h_swr] */
static void cluster_from_p(const double *p, int kind, fx_cluster *cl)
{
    int j, i; const double *d = p + 11;
    cl->n = (int)p[0];
    for (j = 0; j < cl->n; ++j, d += 12) {
        cl->kind[j] = kind;
        for (i = 0; i < 3; ++i) { cl->a_s0[j][i] = d[i]; cl->a_g[j][i] = d[3+i]; }
        cl->I_sw[j] = d[6]; cl->I_tw[j] = d[7]; cl->I_sg[j] = d[8]; cl->I_gg[j] = d[9]; cl->I_tg[j] = d[10];
        cl->h_swr[j] = d[11]; cl->omega_swr[j] = d[6] > 0 ? d[11] / d[6] : 0.0; cl->delta0[j] = 0.0;
    }
    fx_cluster_finalize(cl);
}

/* rigid + MW (seed eqs. 77-82): x = [h, p, h_swa(N), q], vbar = [omega, v, omega_swr(N)],
   u = [g_e, f_e, g_w(N)] */
static void mw_omega(const double *x, const double *p, fx_cluster *cl, fx_law_state *st, double *w)
{
    int j, n; double r[3];
    cluster_from_p(p, FX_KIND_MW, cl); n = cl->n;
    for (j = 0; j < n; ++j) { st->delta[j] = 0.0; st->delta_dot[j] = 0.0; st->h_w[j] = x[6+j]; }
    for (j = 0; j < 3; ++j) st->omega[j] = 0.0;
    fx_state_complete(cl, p + 2, st);
    for (j = 0; j < 3; ++j) r[j] = x[j] - st->h_c[j];
    solve3c(st->J, r, w);
}
int mwrig_vel(const double *x, const double *p, double *vb, double *wk)
{
    fx_cluster cl; fx_law_state st; double w[3], as[3*FX_NMAX]; int j, n; (void)wk;
    mw_omega(x, p, &cl, &st, w); n = cl.n;
    fx_axes(&cl, st.delta, as, 0, 0);
    for (j = 0; j < 3; ++j) { vb[j] = w[j]; vb[3+j] = x[3+j] / p[1]; }
    for (j = 0; j < n; ++j)
        vb[6+j] = x[6+j] / cl.I_sw[j] - (as[j]*w[0] + as[n+j]*w[1] + as[2*n+j]*w[2]);
    return 0;
}
int mwrig_rhs(const double *x, const double *u, const double *p, double *xd, double *wk)
{
    fx_cluster cl; fx_law_state st; double w[3], c[3]; int j, n; (void)wk;
    mw_omega(x, p, &cl, &st, w); n = cl.n;
    crossc(w, x, c);     for (j = 0; j < 3; ++j) xd[j] = -c[j] + u[j];
    crossc(w, x+3, c);   for (j = 0; j < 3; ++j) xd[3+j] = -c[j] + u[3+j];
    for (j = 0; j < n; ++j) xd[6+j] = u[6+j];
    qdot(x + 6 + n, w, xd + 6 + n);
    return 0;
}

/* rigid + CMG (seed eqs. 85-90): x = [h, p, h_ga(N), delta(N), q], vbar = [omega, v, delta_dot(N)],
   u = [g_e, f_e, g_g(N)] */
static void cmg_vel(const double *x, const double *p, fx_cluster *cl, double *w, double *dd,
                    double *As, double *At)
{
    fx_law_state st; double M[9], r[3]; int j, i, n;
    cluster_from_p(p, FX_KIND_CMG, cl); n = cl->n;
    for (j = 0; j < n; ++j) { st.delta[j] = x[6+n+j]; st.delta_dot[j] = 0.0; st.h_w[j] = 0.0; }
    for (j = 0; j < 3; ++j) st.omega[j] = 0.0;
    fx_state_complete(cl, p + 2, &st);            /* J_cmg (eq. 219), h_c = A_s h_swr */
    for (i = 0; i < 9; ++i) M[i] = st.J[i];
    for (i = 0; i < 3; ++i) r[i] = x[i] - st.h_c[i];
    for (j = 0; j < n; ++j) {
        double Ig = cl->I_gg[j] + cl->I_tw[j];
        int a, b;
        for (a = 0; a < 3; ++a) {
            r[a] -= cl->a_g[j][a] * x[6+j];
            for (b = 0; b < 3; ++b) M[3*a+b] -= Ig * cl->a_g[j][a] * cl->a_g[j][b];
        }
    }
    solve3c(M, r, w);
    fx_axes(cl, st.delta, As, At, 0);
    for (j = 0; j < n; ++j) {
        double Ig = cl->I_gg[j] + cl->I_tw[j];
        dd[j] = x[6+j] / Ig - (cl->a_g[j][0]*w[0] + cl->a_g[j][1]*w[1] + cl->a_g[j][2]*w[2]);
    }
}
int cmgrig_vel(const double *x, const double *p, double *vb, double *wk)
{
    fx_cluster cl; double w[3], dd[FX_NMAX], As[3*FX_NMAX], At[3*FX_NMAX]; int j; (void)wk;
    cmg_vel(x, p, &cl, w, dd, As, At);
    for (j = 0; j < 3; ++j) { vb[j] = w[j]; vb[3+j] = x[3+j] / p[1]; }
    for (j = 0; j < cl.n; ++j) vb[6+j] = dd[j];
    return 0;
}
int cmgrig_rhs(const double *x, const double *u, const double *p, double *xd, double *wk)
{
    fx_cluster cl; double w[3], dd[FX_NMAX], As[3*FX_NMAX], At[3*FX_NMAX], c[3]; int j, n; (void)wk;
    cmg_vel(x, p, &cl, w, dd, As, At); n = cl.n;
    crossc(w, x, c);     for (j = 0; j < 3; ++j) xd[j] = -c[j] + u[j];
    crossc(w, x+3, c);   for (j = 0; j < 3; ++j) xd[3+j] = -c[j] + u[3+j];
    for (j = 0; j < n; ++j) {
        double asw = As[j]*w[0] + As[n+j]*w[1] + As[2*n+j]*w[2];
        double atw = At[j]*w[0] + At[n+j]*w[1] + At[2*n+j]*w[2];
        double It = cl.I_tw[j] + cl.I_tg[j], Is = cl.I_sw[j] + cl.I_sg[j];
        xd[6+j] = ((It - Is) * asw - cl.h_swr[j]) * atw + u[6+j];      /* eq. 87 */
        xd[6+n+j] = dd[j];
    }
    qdot(x + 6 + 2*n, w, xd + 6 + 2*n);
    return 0;
}
"""


# ============================================================================ ctypes structs

D3, D4, D9, DN, IN = C.c_double * 3, C.c_double * 4, C.c_double * 9, C.c_double * NMAX, C.c_int * NMAX
DN3 = (C.c_double * 3) * NMAX


class CCluster(C.Structure):
    _fields_ = [("n", C.c_int), ("kind", IN), ("a_s0", DN3), ("a_g", DN3), ("a_t0", DN3),
                ("I_sw", DN), ("I_tw", DN), ("I_sg", DN), ("I_gg", DN), ("I_tg", DN),
                ("h_swr", DN), ("omega_swr", DN), ("delta0", DN)]


class CState(C.Structure):
    _fields_ = [("t", C.c_double), ("omega", D3), ("q", D4), ("h_c", D3), ("J", D9),
                ("delta", DN), ("delta_dot", DN), ("h_w", DN), ("omega_dot", D3)]


class CLyap(C.Structure):
    _fields_ = [("k0", C.c_double), ("k1_mode", C.c_int), ("K1", D9), ("q_f", D4), ("omega_f", D3),
                ("omega_f_dot", D3), ("k2_mode", C.c_int), ("k2", C.c_double), ("h_sq", C.c_double),
                ("t_r", C.c_double), ("t_start", C.c_double)]


class COut(C.Structure):
    _fields_ = [("hc_dot", D3), ("l_r", D3), ("g_w", DN), ("g_g", DN), ("delta_dot_des", DN),
                ("delta_ddot", DN), ("omega_dot", D3), ("alpha", C.c_double), ("S", D3), ("U", D9),
                ("F", C.c_double), ("dF", C.c_double), ("k_sm", C.c_double), ("k2", C.c_double)]


class CMWP(C.Structure):
    _fields_ = [("lyap", CLyap), ("dist", C.c_int)]


class CSteer(C.Structure):
    _fields_ = [("inverse", C.c_int), ("alpha_mode", C.c_int), ("alpha0", C.c_double),
                ("k_sigma", C.c_double), ("d_mode", C.c_int), ("K_delta", DN), ("omdot_mode", C.c_int),
                ("spc", C.c_int), ("zeta", C.c_double), ("omega_n", C.c_double), ("h_sq", C.c_double),
                ("skip_diag", C.c_int)]


class CCMGP(C.Structure):
    _fields_ = [("lyap", CLyap), ("steer", CSteer)]


class COLP(C.Structure):
    _fields_ = [("kind", C.c_int), ("t_start", C.c_double), ("t_man", C.c_double), ("t_r", C.c_double),
                ("h_0", D3), ("h_final", D3), ("theta_spm", C.c_double), ("delta_0", DN),
                ("delta_final", DN), ("dist", C.c_int), ("steer", CSteer)]


PD = C.POINTER(C.c_double)


class CLoop(C.Structure):
    _fields_ = [("cl", C.c_void_p), ("family", C.c_int), ("params", C.c_void_p), ("velocities", C.c_void_p),
                ("p", PD), ("vwork", PD), ("vbar", PD), ("nu", C.c_int),
                ("x_hswa", C.c_int), ("x_delta", C.c_int), ("x_q", C.c_int), ("v_omega", C.c_int),
                ("v_ddot", C.c_int), ("u_gg", C.c_int), ("u_gw", C.c_int), ("I_body", D9),
                ("st", CState), ("out", COut), ("t_prev", C.c_double), ("omega_prev", D3),
                ("have_prev", C.c_int), ("rc", C.c_int), ("ncalls", C.c_long)]


class CSystem(C.Structure):
    _fields_ = [("nx", C.c_int), ("nu", C.c_int), ("rhs", C.c_void_p), ("p", PD), ("rhs_work", PD),
                ("law", C.c_void_p), ("law_ctx", C.c_void_p), ("u_const", PD), ("t_step", PD),
                ("law_deriv", C.c_void_p)]


class COpts(C.Structure):
    _fields_ = [("rtol", C.c_double), ("atol", C.c_double), ("atol_vec", PD), ("h0", C.c_double),
                ("hmax", C.c_double), ("hmin", C.c_double), ("max_steps", C.c_long), ("safety", C.c_double),
                ("fac_min", C.c_double), ("fac_max", C.c_double), ("beta", C.c_double)]


class CStats(C.Structure):
    _fields_ = [("nsteps", C.c_long), ("naccept", C.c_long), ("nreject", C.c_long), ("nrhs", C.c_long),
                ("nlaw", C.c_long), ("t", C.c_double), ("h_last", C.c_double), ("rc_rhs", C.c_int),
                ("rc_law", C.c_int)]


# ============================================================================ build + bind

def _compile(tmp: Path, sources, out: Path, extra=(), foreign=()):
    """Compile ``sources`` with CFLAGS (warning-free required) and ``foreign`` sources (generated
    code, not ours) with plain -std=c99 -O2 -fPIC, and link a shared library."""
    objs = []
    for k, src in enumerate([*sources, *foreign]):
        flags = CFLAGS if k < len(sources) else ["-std=c99", "-O2", "-fPIC"]
        obj = tmp / f"{Path(src).stem}_{k}.o"
        cmd = ["gcc", *flags, *extra, "-I", str(CSRC), "-c", str(src), "-o", str(obj)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stdout}\n{r.stderr}"
        if k < len(sources):
            assert r.stderr.strip() == "", r.stderr          # warning-free
        objs.append(str(obj))
    r = subprocess.run(["gcc", "-shared", "-o", str(out), *objs, "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="session")
def lib(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fxlaws")
    plants = tmp / "plants.c"
    plants.write_text(PLANTS_C)
    so = _compile(tmp, [CSRC / "laws.c", CSRC / "integrate.c", plants], tmp / "libfxlaws.so")
    L = C.CDLL(str(so))
    vp, ip, i, d = C.c_void_p, C.POINTER(C.c_int), C.c_int, C.c_double
    sig = {
        "fx_cluster_finalize": (i, [vp]),
        "fx_state_complete": (i, [vp, PD, vp]),
        "fx_axes": (None, [vp, PD, PD, PD, PD]),
        "fx_cluster_Jdot": (None, [vp, PD, PD, PD]),
        "fx_quat_dcm": (None, [PD, PD]),
        "fx_eig3_sym": (i, [PD, PD, PD]),
        "fx_svd3n": (i, [PD, i, PD, PD, PD, PD]),
        "fx_law_lyapunov": (i, [vp, vp, vp, PD]),
        "fx_mw_distribute": (i, [vp, PD, i, PD, PD]),
        "fx_law_mw": (i, [vp, vp, vp, vp]),
        "fx_cmg_BD": (i, [vp, PD, PD, i, PD, PD]),
        "fx_alpha": (d, [vp, i, d, d, PD, i, PD]),
        "fx_cmg_invert": (i, [PD, i, i, d, PD, PD, PD, PD]),
        "fx_spc_F": (d, [vp, PD, PD, PD, PD]),
        "fx_cmg_steer": (i, [vp, vp, vp, PD, PD, i, vp]),
        "fx_law_cmg": (i, [vp, vp, vp, vp]),
        "fx_h_final": (None, [PD, PD, PD, PD]),
        "fx_theta_spm": (d, [PD, PD]),
        "fx_smooth": (d, [d, d]),
        "fx_ol_profile": (d, [d, d, d]),
        "fx_law_openloop": (i, [vp, vp, vp, vp]),
        "fx_loop_law": (i, [vp, d, PD, PD]),
        "fx_laws_sizeof": (C.c_size_t, [i]),
        "fx_integrate_sizeof": (C.c_size_t, [i]),
        "fx_dp5_defaults": (None, [vp]),
        "fx_rk4_work_size": (C.c_size_t, [i, i]),
        "fx_dp5_work_size": (C.c_size_t, [i, i]),
        "fx_rk4": (i, [vp, i, d, d, C.c_long, PD, C.c_long, PD, PD, PD, PD, C.c_size_t, vp]),
        "fx_dp5": (i, [vp, vp, d, PD, PD, C.c_long, PD, PD, PD, C.c_size_t, vp]),
    }
    for name, (res, args) in sig.items():
        f = getattr(L, name)
        f.restype, f.argtypes = res, args
    L._tmp = tmp
    return L


def ptr(a: np.ndarray):
    assert a.dtype == np.float64 and a.flags.c_contiguous
    return a.ctypes.data_as(PD)


def ref(x):
    return C.byref(x)


def fn_addr(L, name):
    return C.cast(getattr(L, name), C.c_void_p).value


# ---------------------------------------------------------------------------- conversions

def c_cluster(L, cl: R.Cluster) -> CCluster:
    c = CCluster()
    c.n = cl.n
    for j in range(cl.n):
        c.kind[j] = int(cl.kind[j])
        for k in range(3):
            c.a_s0[j][k], c.a_g[j][k] = cl.a_s0[j, k], cl.a_g[j, k]
        for name in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg", "h_swr", "omega_swr", "delta0"):
            getattr(c, name)[j] = getattr(cl, name)[j]
    rc = L.fx_cluster_finalize(ref(c))
    assert rc == 0
    return c


def c_state(st: R.LawState, n) -> CState:
    c = CState()
    c.t = st.t
    c.omega[:], c.q[:], c.h_c[:] = list(st.omega), list(st.q), list(st.h_c)
    c.J[:] = list(np.asarray(st.J).ravel())
    c.delta[:n], c.delta_dot[:n], c.h_w[:n] = list(st.delta), list(st.delta_dot), list(st.h_w)
    c.omega_dot[:] = list(st.omega_dot)
    return c


def c_lyap(lp: R.LyapParams) -> CLyap:
    c = CLyap()
    c.k0, c.k1_mode = lp.k0, lp.k1_mode
    c.K1[:] = list(np.asarray(lp.K1, float).ravel())
    c.q_f[:], c.omega_f[:], c.omega_f_dot[:] = list(lp.q_f), list(lp.omega_f), list(lp.omega_f_dot)
    c.k2_mode, c.k2, c.h_sq, c.t_r, c.t_start = lp.k2_mode, lp.k2, lp.h_sq, lp.t_r, lp.t_start
    return c


def c_steer(sp: R.SteerParams) -> CSteer:
    c = CSteer()
    c.inverse, c.alpha_mode, c.alpha0, c.k_sigma, c.d_mode = (sp.inverse, sp.alpha_mode, sp.alpha0,
                                                              sp.k_sigma, sp.d_mode)
    K = np.zeros(NMAX)
    K[:len(sp.K_delta)] = sp.K_delta
    c.K_delta[:] = list(K[:NMAX])
    c.omdot_mode, c.spc, c.zeta, c.omega_n, c.h_sq = sp.omdot_mode, sp.spc, sp.zeta, sp.omega_n, sp.h_sq
    return c


def c_ol(op: R.OLParams) -> COLP:
    c = COLP()
    c.kind, c.t_start, c.t_man, c.t_r = op.kind, op.t_start, op.t_man, op.t_r
    c.h_0[:], c.h_final[:], c.theta_spm = list(op.h_0), list(op.h_final), op.theta_spm
    d0, df = np.zeros(NMAX), np.zeros(NMAX)
    d0[:len(op.delta_0)], df[:len(op.delta_final)] = op.delta_0, op.delta_final
    c.delta_0[:], c.delta_final[:] = list(d0), list(df)
    c.dist, c.steer = op.dist, c_steer(op.steer)
    return c


def out_arrays(o: COut, n):
    a = lambda f, k=None: np.array(getattr(o, f)[: (n if k is None else k)])  # noqa: E731
    return dict(hc_dot=a("hc_dot", 3), l_r=a("l_r", 3), g_w=a("g_w"), g_g=a("g_g"),
                delta_dot_des=a("delta_dot_des"), delta_ddot=a("delta_ddot"),
                omega_dot=a("omega_dot", 3), alpha=o.alpha, S=a("S", 3), F=o.F, dF=o.dF, k_sm=o.k_sm, k2=o.k2)


def rel(a, b):
    a, b = np.atleast_1d(np.asarray(a, float)), np.atleast_1d(np.asarray(b, float))
    scale = max(np.max(np.abs(a), initial=0.0), np.max(np.abs(b), initial=0.0), 1e-300)
    return float(np.max(np.abs(a - b), initial=0.0) / scale)


def assert_out_equal(oc: dict, orf: R.LawOut, tol=1e-12, keys=None, alpha0=0.0):
    """C = numpy to tol (max-norm relative).  alpha is compared relative to alpha0: eq. 250's
    alpha0 exp(-det(D D^T)) inherits det's rounding times det (|d alpha / alpha| = |d det|), which
    matters only where alpha << alpha0."""
    keys = keys or ("hc_dot", "l_r", "g_w", "g_g", "delta_dot_des", "delta_ddot", "omega_dot", "alpha", "S",
                    "F", "dF", "k_sm", "k2")
    for k in keys:
        if k == "alpha":
            r = abs(oc[k] - orf.alpha) / max(abs(oc[k]), abs(orf.alpha), alpha0, 1e-300)
        else:
            r = rel(oc[k], getattr(orf, k))
        assert r <= tol, f"{k}: C {oc[k]} vs ref {getattr(orf, k)} (rel {r:.2e})"


# ============================================================================ clusters

def load_cluster(name):
    from flexmex.derive.spec import load_spacecraft

    sc = load_spacecraft(CONFIGS / f"{name}.toml")
    return sc, R.Cluster.from_devices(sc.devices)


@pytest.fixture(scope="module")
def pyramid():
    return load_cluster("pyramid4")


@pytest.fixture(scope="module")
def smallsat_cmg():
    return load_cluster("smallsat_cmg")


@pytest.fixture(scope="module")
def smallsat_mw():
    return load_cluster("smallsat_mw")


def mw_pyramid4() -> R.Cluster:
    """A 4-wheel MW cluster (redundant, for eq. 235)."""
    b = 54.74 * D2R
    e = np.array([[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], float)
    a_s = np.array([math.sin(b) * ej + math.cos(b) * np.array([0, 0, 1.0]) for ej in e])
    a_g = np.array([np.cross(np.array([0, 0, 1.0]), ej) for ej in e])
    n = 4
    return R.Cluster(kind=np.full(n, R.KIND_MW), a_s0=a_s, a_g=a_g, I_sw=np.full(n, 0.05), I_tw=np.full(n, 0.03),
                     I_sg=np.full(n, 0.002), I_gg=np.full(n, 0.001), I_tg=np.full(n, 0.01), h_swr=np.full(n, 5.0),
                     omega_swr=np.full(n, 100.0), delta0=np.array([0.1, -0.2, 0.3, 0.0]))


def gmw_cluster() -> R.Cluster:
    _, cl = load_cluster("smallsat_cmg")
    cl = replace(cl, kind=np.full(3, R.KIND_GMW), I_sg=np.full(3, 0.004), I_gg=np.full(3, 0.002))
    return cl


def rand_q(rng):
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


def rand_state(rng, cl: R.Cluster, I_body, w=0.05, delta=None):
    n = cl.n
    st = R.LawState(t=float(rng.uniform(0, 30)), omega=rng.normal(size=3) * w, q=rand_q(rng),
                    delta=(rng.uniform(-math.pi, math.pi, n) if delta is None else np.asarray(delta, float)),
                    delta_dot=rng.normal(size=n) * 0.2, h_w=cl.h_swr + rng.normal(size=n),
                    omega_dot=rng.normal(size=3) * 0.01)
    if np.all(cl.kind == R.KIND_MW):
        st.delta = cl.delta0.copy()
        st.delta_dot = np.zeros(n)
    return R.state_complete(cl, I_body, st)


def rand_lyap(rng, k1_mode=None, k2_mode=None, smooth=None):
    A = rng.normal(size=(3, 3))
    lp = R.LyapParams(k0=float(rng.uniform(0.1, 2.0)),
                      k1_mode=int(rng.integers(0, 2)) if k1_mode is None else k1_mode,
                      K1=A @ A.T + np.eye(3), q_f=rand_q(rng), omega_f=rng.normal(size=3) * 0.02,
                      omega_f_dot=rng.normal(size=3) * 0.005,
                      k2_mode=int(rng.integers(0, 3)) if k2_mode is None else k2_mode,
                      k2=float(rng.uniform(0.01, 0.5)), h_sq=float(rng.choice([0.0, rng.uniform(1, 50)])),
                      t_r=float(rng.choice([0.0, 20.0])) if smooth is None else smooth, t_start=0.0)
    return lp


def I_hub(sc):
    return np.array(sc.hub.inertia, float)


# ============================================================================ build / hygiene

def test_struct_sizes(lib):
    for i, cls in enumerate([CCluster, CState, CLyap, COut, CMWP, CSteer, CCMGP, COLP, CLoop]):
        assert lib.fx_laws_sizeof(i) == C.sizeof(cls), cls.__name__
    for i, cls in enumerate([CSystem, COpts, CStats]):
        assert lib.fx_integrate_sizeof(i) == C.sizeof(cls), cls.__name__


def test_c99_warning_free_and_no_mutable_globals(tmp_path):
    """Each library file compiles alone with -std=c99 -Wall -Wextra -Wpedantic -Werror (at -O0,
    -O3, and with -Wshadow -Wconversion) and defines no writable global data (nm: no B/C/D/G/S
    symbols); only <math.h> (and <stddef.h> for size_t) is included."""
    for src in ("laws.c", "integrate.c"):
        for opt in ("-O0", "-O3", "-Wshadow -Wconversion"):
            obj = tmp_path / f"{src}{opt.split()[0]}.o"
            cmd = ["gcc", *[f for f in CFLAGS if not f.startswith("-O")], *opt.split(), "-c", str(CSRC / src),
                   "-o", str(obj)]
            r = subprocess.run(cmd, capture_output=True, text=True)
            assert r.returncode == 0 and r.stderr.strip() == "", r.stderr
        if shutil.which("nm"):
            syms = subprocess.run(["nm", str(obj)], capture_output=True, text=True).stdout
            writable = [ln for ln in syms.splitlines() if re.match(r"^\S*\s+[BbCDdGgSs]\s", ln)]
            assert writable == [], writable
            undefined = {ln.split()[-1] for ln in syms.splitlines() if re.match(r"^\s+U\s", ln)}
            libm = {"cos", "sin", "sqrt", "exp", "pow", "acos", "fabs"}
            emitted = {"memcpy", "memset", "sincos", "__stack_chk_fail"}   # introduced by gcc at -O3
            assert undefined <= libm | emitted, undefined - libm - emitted
    for f in ("laws.h", "integrate.h", "laws.c", "integrate.c"):
        text = (CSRC / f).read_text()
        assert set(re.findall(r"#include\s*<([^>]+)>", text)) <= {"stddef.h", "math.h"}, f


@pytest.mark.parametrize("name", ["pyramid4", "smallsat_mw"])
def test_driver_c99_strict_with_a_generated_model(tmp_path, name):
    """runtime/csrc/driver.c + laws.c + integrate.c + one generated model compile with
    -std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion, link into a shared library with no
    unresolved symbols but libm's, define no writable global data (nm of the objects, built
    without -fPIC so that const tables are .rodata: no B/C/D/G/S symbols of any binding), and
    the driver allocates nothing (only <math.h> and <stddef.h>; no malloc/free/mem*)."""
    gen = ROOT / "generated" / name
    if not (gen / f"{name}.c").is_file():
        pytest.skip(f"generated/{name} missing")
    strict = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wconversion"]
    defs = [f"-DFX_NAME={name}", f"-DFX_UPPER={name.upper()}", f'-DFX_HEADER="{name}.h"', f"-I{gen}", f"-I{CSRC}"]
    srcs = [gen / f"{name}.c", CSRC / "laws.c", CSRC / "integrate.c", CSRC / "driver.c"]
    objs = []
    for src in srcs:
        obj = tmp_path / f"{src.stem}.o"
        r = subprocess.run(["gcc", *strict, "-fno-pic", *defs, "-c", str(src), "-o", str(obj)],
                           capture_output=True, text=True)
        assert r.returncode == 0 and r.stderr.strip() == "", f"{src.name}:\n{r.stderr}"
        objs.append(obj)
    so = tmp_path / f"{name}.so"
    r = subprocess.run(["gcc", *strict, "-fPIC", "-shared", *defs, *map(str, srcs), "-o", str(so),
                        "-Wl,--no-undefined", "-lm"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr.strip() == "", r.stderr
    if shutil.which("nm"):
        for obj in objs:
            syms = subprocess.run(["nm", str(obj)], capture_output=True, text=True).stdout
            writable = [ln for ln in syms.splitlines() if re.match(r"^\S*\s+[BbCDdGgSs]\s", ln)]
            assert writable == [], (obj.name, writable)
        syms = subprocess.run(["nm", str(objs[-1])], capture_output=True, text=True).stdout
        undefined = {ln.split()[-1] for ln in syms.splitlines() if re.match(r"^\s+U\s", ln)}
        assert not undefined & {"malloc", "calloc", "realloc", "free"}, undefined
        defined = set(re.findall(r"\sT\s(\w+)", syms))
        assert {"fx_drv_run", "fx_drv_eval_law", "fx_drv_work_size", "fx_drv_layout"} <= defined
    text = (CSRC / "driver.c").read_text()
    assert set(re.findall(r"#include\s*<([^>]+)>", text)) <= {"stddef.h", "math.h"}
    assert not re.search(r"\b(malloc|calloc|realloc|free|memcpy|memcmp|memset)\s*\(", text)


# ============================================================================ geometry, linear algebra

def test_axes_eqs_29_30(lib, pyramid):
    sc, cl = pyramid
    ccl = c_cluster(lib, cl)
    rng = np.random.default_rng(1)
    for _ in range(20):
        d = rng.uniform(-4, 4, cl.n)
        A_s, A_t, A_g = (np.zeros(3 * cl.n) for _ in range(3))
        lib.fx_axes(ref(ccl), ptr(d), ptr(A_s), ptr(A_t), ptr(A_g))
        rs, rt, rg = R.axes(cl, d)
        assert rel(A_s, rs.ravel()) < 1e-15 and rel(A_t, rt.ravel()) < 1e-15 and rel(A_g, rg.ravel()) == 0
        # right-handed orthonormal triads (a_s, a_g, a_t = a_s x a_g), rotation about a_g (eq. 24)
        for j in range(cl.n):
            assert np.allclose(np.cross(rs[:, j], rg[:, j]), rt[:, j], atol=1e-14)
            ag = rg[:, j]
            K = R.cross_matrix(ag)
            Cj = np.cos(d[j]) * np.eye(3) + (1 - np.cos(d[j])) * np.outer(ag, ag) - np.sin(d[j]) * K  # eq. 23
            assert np.allclose(Cj.T @ cl.a_s0[j], rs[:, j], atol=1e-14)                             # eq. 24


@pytest.mark.parametrize("which", ["mw", "cmg", "gmw"])
def test_state_complete_and_Jdot(lib, which, pyramid, smallsat_mw):
    if which == "mw":
        sc, cl = smallsat_mw
        cl = mw_pyramid4()
    elif which == "cmg":
        sc, cl = pyramid
    else:
        sc, _ = pyramid
        cl = gmw_cluster()
    ccl = c_cluster(lib, cl)
    rng = np.random.default_rng(2)
    Ib = I_hub(sc)
    for _ in range(20):
        st = rand_state(rng, cl, Ib)
        cst = c_state(st, cl.n)
        assert lib.fx_state_complete(ref(ccl), ptr(Ib.ravel().copy()), ref(cst)) == 0
        assert rel(cst.J[:], st.J.ravel()) < 1e-14 and rel(cst.h_c[:], st.h_c) < 1e-14
        Jd = np.zeros(9)
        lib.fx_cluster_Jdot(ref(ccl), ptr(st.delta.copy()), ptr(st.delta_dot.copy()), ptr(Jd))
        Jr = R.cluster_Jdot(cl, st.delta, st.delta_dot)
        assert rel(Jd, Jr.ravel()) < 1e-13 or np.max(np.abs(Jr)) == 0
        # J_dot (eq. 240) = d/dt of J along delta_dot (central difference)
        e = 1e-6

        def Jof(dl):
            return R.state_complete(cl, Ib, replace(st, delta=dl)).J
        fd = (Jof(st.delta + e * st.delta_dot) - Jof(st.delta - e * st.delta_dot)) / (2 * e)
        assert np.max(np.abs(fd - Jr)) < 1e-7 * max(1.0, np.max(np.abs(st.J)))   # rounding of J / 1e-6


def test_quat_dcm_and_h_final_eq_331_336(lib):
    q0 = np.array([0.1423, 0.2645, -0.5291, 0.7936])      # eq. 336
    qf = np.array([1.0, 0, 0, 0])
    Cq = np.zeros(9)
    lib.fx_quat_dcm(ptr(q0), ptr(Cq))
    assert rel(Cq, R.quat_dcm(q0).ravel()) < 1e-15
    h0 = np.array([7.2, 7.2, 7.2])                        # Table 5
    hf = np.zeros(3)
    lib.fx_h_final(ptr(q0), ptr(qf), ptr(h0), ptr(hf))
    assert rel(hf, R.h_final(q0, qf, h0)) < 1e-15
    # Sec. 6.1.3: "reoriented about the (1, -2, 3) body axis through an angle of 2.856 rad"
    phi = 2 * math.acos(q0[0])
    axis = q0[1:] / np.linalg.norm(q0[1:])
    assert abs(phi - 2.856) < 2e-4
    assert np.allclose(axis, np.array([1, -2, 3]) / math.sqrt(14), atol=1e-4)
    # h_final is h_0 rotated (Rodrigues) about that axis; its norm is kept
    K = R.cross_matrix(axis)
    Rot = np.eye(3) + math.sin(phi) * K + (1 - math.cos(phi)) * K @ K
    assert np.allclose(hf, Rot @ h0 * (np.linalg.norm(q0) ** 2), atol=2e-3)
    assert abs(np.linalg.norm(hf) - np.linalg.norm(h0) * np.linalg.norm(q0) ** 2) < 1e-12
    th = lib.fx_theta_spm(ptr(h0), ptr(hf))
    assert abs(th - R.theta_spm(h0, hf)) < 1e-15 and 0 < th < math.pi


def test_eig3_sym_against_numpy(lib):
    rng = np.random.default_rng(3)
    for k in range(200):
        A = rng.normal(size=(3, 3))
        A = A @ A.T if k % 2 else A + A.T
        if k % 5 == 0:                                     # repeated eigenvalues
            Q = np.linalg.qr(rng.normal(size=(3, 3)))[0]
            A = Q @ np.diag([2.0, 2.0, -1e-9]) @ Q.T
        w, V = np.zeros(3), np.zeros(9)
        lib.fx_eig3_sym(ptr(A.ravel().copy()), ptr(w), ptr(V))
        V = V.reshape(3, 3)
        wn = np.linalg.eigvalsh(A)[::-1]
        assert np.max(np.abs(w - wn)) < 1e-14 * max(1, np.max(np.abs(wn)))
        assert np.allclose(V.T @ V, np.eye(3), atol=1e-14)
        assert np.max(np.abs(A @ V - V * w)) < 1e-14 * max(1, np.max(np.abs(wn)))


def _svd_check(lib, D):
    N = D.shape[1]
    U, S, Vt, Bt = np.zeros(9), np.zeros(3), np.zeros(3 * N), np.zeros(3 * N)
    assert lib.fx_svd3n(ptr(np.ascontiguousarray(D)), N, ptr(U), ptr(S), ptr(Vt), ptr(Bt)) == 0
    U, Vt, Bt = U.reshape(3, 3), Vt.reshape(N, 3), Bt.reshape(N, 3)
    Un, sn, Vn = np.linalg.svd(D)
    s1 = sn[0]
    s3 = np.concatenate([sn, np.zeros(3 - len(sn))])           # the implicit zero singular values
    assert np.max(np.abs(S[: len(sn)] - sn)) <= 4e-15 * s1, (S, sn)
    assert np.all(S[N:] == 0.0), S                      # N < 3: rank <= N, sigma33 = 0 exactly
    assert np.all(np.diff(S) <= 0)                                         # eq. 252
    assert np.allclose(U.T @ U, np.eye(3), atol=1e-14)
    assert np.max(np.abs(U @ np.diag(S) @ Vt.T - D)) <= 1e-14 * s1         # eq. 251 (truncated)
    assert np.max(np.abs(Bt - D.T @ U)) <= 1e-14 * s1
    for k in range(min(3, N)):
        gap = min(abs(s3[k] - s3[m]) for m in range(3) if m != k)
        if gap > 1e-6 * s1:                       # singular vectors defined up to sign
            assert abs(abs(U[:, k] @ Un[:, k]) - 1) < 1e-12 * (s1 / gap) ** 2 + 1e-13
            if S[k] > 1e-6 * s1:
                assert abs(abs(Vt[:, k] @ Vn[k]) - 1) < 1e-12 * (s1 / gap) ** 2 + 1e-13
    return S


def test_svd3n_against_numpy(lib, pyramid):
    rng = np.random.default_rng(4)
    for k in range(300):
        N = int(rng.integers(1, 9))
        D = rng.normal(size=(3, N))
        if k % 3 == 1 and N >= 3:           # near rank 2
            U, s, Vt = np.linalg.svd(D)
            s[2] *= 10 ** rng.uniform(-12, -4)
            D = U @ np.diag(s) @ Vt[:3]
        if k % 7 == 2 and N >= 2:           # exact rank 1
            D = np.outer(rng.normal(size=3), rng.normal(size=N))
        _svd_check(lib, D)
    # the pyramid D of eq. 272 near and at the Table 2 singular angles
    sc, cl = pyramid
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    for eps in (0.0, 1e-6, 1e-4, 1e-2, 0.3):
        d = d0 + eps * rng.normal(size=4)
        _, D = R.cmg_BD(cl, d, np.zeros(3), R.D_APPROX)
        S = _svd_check(lib, D)
        if eps == 0.0:
            assert S[2] / S[0] < 2e-5        # Table 2: singular (1.2e-5 / 1.6 by configs/pyramid4.toml)


# ============================================================================ laws: C = numpy reference

def test_lyapunov_law_eqs_232_316(lib, pyramid, smallsat_mw):
    rng = np.random.default_rng(5)
    for which, (sc, cl) in (("mw", smallsat_mw), ("cmg", pyramid), ("gmw", (pyramid[0], gmw_cluster()))):
        ccl = c_cluster(lib, cl)
        for i in range(60):
            st = rand_state(rng, cl, I_hub(sc))
            lp = rand_lyap(rng)
            v = np.zeros(3)
            rc = lib.fx_law_lyapunov(ref(ccl), ref(c_lyap(lp)), ref(c_state(st, cl.n)), ptr(v))
            assert rc == 0
            vr = R.law_lyapunov(cl, lp, st)
            assert rel(v, vr) < 1e-12, (which, i)
    # eq. 234 is eq. 232 for MW with omega_f = omega_f_dot = 0
    sc, cl = smallsat_mw
    st = rand_state(rng, cl, I_hub(sc))
    lp = R.LyapParams(k0=0.35, k1_mode=R.K1_CRITICAL)
    K1 = np.diag(np.sqrt(2 * np.diag(st.J) * 0.35))
    v234 = K1 @ st.omega + 0.35 * R.G(lp.q_f).T @ st.q - np.cross(st.omega, st.J @ st.omega + st.h_c)
    assert rel(R.law_lyapunov(cl, lp, st), v234) < 1e-15


def test_smoothing_eq_337(lib):
    for t_r in (0.0, 20.0):
        for tau in (-1.0, 0.0, 3.0, 10.0, 19.999, 20.0, 50.0):
            assert lib.fx_smooth(tau, t_r) == pytest.approx(R.smooth(tau, t_r), abs=1e-15)
    assert R.smooth(10.0, 20.0) == 0.5
    # slope 0 at both ends (eq. 337 text)
    e = 1e-6
    assert abs((R.smooth(e, 20) - R.smooth(0, 20)) / e) < 1e-6
    assert abs((R.smooth(20, 20) - R.smooth(20 - e, 20)) / e) < 1e-6
    # the open-loop profile integrates to t_man (end point kept)
    from scipy.integrate import quad

    for t_r in (0.0, 5.0, 50.0):
        I = quad(lambda t: lib.fx_ol_profile(t, 100.0, t_r), 0, 100, points=[t_r, 100 - t_r], limit=200)[0]
        assert abs(I - 100.0) < 1e-8


@pytest.mark.parametrize("dist", [R.DIST_EXACT, R.DIST_MINNORM])
def test_mw_law_eqs_217_235(lib, dist, smallsat_mw):
    sc, cl3 = smallsat_mw
    rng = np.random.default_rng(6)
    for cl in ([cl3] if dist == R.DIST_EXACT else [cl3, mw_pyramid4()]):
        ccl = c_cluster(lib, cl)
        for _ in range(40):
            st = rand_state(rng, cl, I_hub(sc))
            mp = R.MWParams(lyap=rand_lyap(rng), dist=dist)
            cmp_ = CMWP(lyap=c_lyap(mp.lyap), dist=dist)
            o = COut()
            assert lib.fx_law_mw(ref(ccl), ref(cmp_), ref(c_state(st, cl.n)), ref(o)) == 0
            orf = R.law_mw(cl, mp, st)
            assert_out_equal(out_arrays(o, cl.n), orf)
            A_s = R.axes(cl, st.delta)[0]
            assert np.allclose(A_s @ orf.g_w, orf.hc_dot, atol=1e-12 * np.abs(orf.hc_dot).max())   # eq. 217
            if cl.n > 3:   # eq. 235 is the minimum-norm solution
                assert np.allclose(orf.g_w, np.linalg.pinv(A_s) @ orf.hc_dot, atol=1e-12)
    # wrong kind / N
    ccl = c_cluster(lib, mw_pyramid4())
    o = COut()
    st = rand_state(rng, mw_pyramid4(), I_hub(sc))
    rc = lib.fx_law_mw(ref(ccl), ref(CMWP(lyap=c_lyap(rand_lyap(rng)), dist=R.DIST_EXACT)),
                       ref(c_state(st, 4)), ref(o))
    assert rc == R.EARG and all(v == 0 for v in o.g_w)


def rand_steer(rng, n, inverse=None, alpha_mode=None, d_mode=None, omdot=None, spc=None):
    return R.SteerParams(inverse=int(rng.integers(0, 4)) if inverse is None else inverse,
                         alpha_mode=int(rng.integers(0, 3)) if alpha_mode is None else alpha_mode,
                         alpha0=float(rng.uniform(0.05, 0.5)), k_sigma=float(rng.uniform(1, 20)),
                         d_mode=int(rng.integers(0, 2)) if d_mode is None else d_mode,
                         K_delta=rng.uniform(1, 100, n),
                         omdot_mode=int(rng.integers(0, 3)) if omdot is None else omdot,
                         spc=int(rng.integers(0, 3)) if spc is None else spc,
                         zeta=1.0, omega_n=float(rng.uniform(0.01, 0.5)), h_sq=float(rng.choice([0.0, 10.0])))


def _D_gap_ok(D):
    s = np.linalg.svd(D, compute_uv=False)
    return s.size >= 3 and (s[1] - s[2]) > 1e-3 * s[0]


def test_cmg_BD_alpha_invert(lib, pyramid, smallsat_cmg):
    rng = np.random.default_rng(7)
    for sc, cl in (pyramid, smallsat_cmg):
        ccl = c_cluster(lib, cl)
        n = cl.n
        for _ in range(60):
            d = rng.uniform(-math.pi, math.pi, n)
            w = rng.normal(size=3) * 0.3
            for d_mode in (R.D_FULL, R.D_APPROX):
                B, D = np.zeros(3 * n), np.zeros(3 * n)
                assert lib.fx_cmg_BD(ref(ccl), ptr(d), ptr(w), d_mode, ptr(B), ptr(D)) == 0
                Br, Dr = R.cmg_BD(cl, d, w, d_mode)
                assert rel(B, Br.ravel()) < 1e-15 and rel(D, Dr.ravel()) < 1e-14
                for am in (R.ALPHA_CONST, R.ALPHA_DET, R.ALPHA_SIGMA):
                    a = lib.fx_alpha(ref(ccl), am, 0.3, 10.0, ptr(D), n, None)
                    assert abs(a - R.alpha_of(cl, am, 0.3, 10.0, Dr)) < 1e-14
                l_r = rng.normal(size=3)
                for inv in (R.INV_EXACT, R.INV_PINV, R.INV_SR, R.INV_SDA):
                    if inv == R.INV_EXACT and n != 3:
                        continue
                    if inv == R.INV_SDA and not _D_gap_ok(Dr):
                        continue
                    dd = np.zeros(n)
                    assert lib.fx_cmg_invert(ptr(D), n, inv, 0.2, ptr(l_r), ptr(dd), None, None) == 0
                    ddr = R.cmg_invert(Dr, inv, 0.2, l_r)
                    assert rel(dd, ddr) < 1e-12, (inv, rel(dd, ddr))
                    if inv in (R.INV_EXACT, R.INV_PINV):
                        assert np.allclose(Dr @ ddr, l_r, atol=1e-10)
    # exact inverse for N = 4 is an argument error
    _, cl = pyramid
    D = np.ascontiguousarray(R.cmg_BD(cl, np.zeros(4), np.zeros(3), R.D_APPROX)[1])
    dd = np.ones(4)
    assert lib.fx_cmg_invert(ptr(D), 4, R.INV_EXACT, 0.0, ptr(np.ones(3)), ptr(dd), None, None) == R.EARG
    assert np.all(dd == 0)


def test_spc_F_gradient_hessian_eqs_302_308(lib, pyramid, smallsat_cmg):
    """F, dF/ddelta (eq. 305 as printed agrees) and d/dt(dF/ddelta) = (H delta_dot)^T: the printed
    eq. 308 does not (its signs), the corrected form does -- against central differences."""
    from flexmex.derive.seed import ch5 as S5

    rng = np.random.default_rng(8)
    for sc, cl in (pyramid, smallsat_cmg):
        ccl = c_cluster(lib, cl)
        n = cl.n
        A_s0, A_t0 = cl.a_s0.T, cl.a_t0.T
        worst_printed = 0.0
        for _ in range(30):
            d, dd = rng.uniform(-3, 3, n), rng.normal(size=n)
            g, Hd = np.zeros(n), np.zeros(n)
            F = lib.fx_spc_F(ref(ccl), ptr(d), ptr(dd), ptr(g), ptr(Hd))
            Fr, gr, Hr = R.spc_F(cl, d, dd)
            assert abs(F - Fr) < 1e-14 * max(1, Fr) and rel(g, gr) < 1e-13 and rel(Hd, Hr) < 1e-12
            assert abs(F - S5.eq_302(A_s0, A_t0, d)) < 1e-13                    # equal rotors: eq. 302
            assert rel(g, S5.eq_305(A_s0, A_t0, d)) < 1e-13                     # eq. 305
            e = 1e-5
            fd = (R.spc_F(cl, d + e * dd)[1] - R.spc_F(cl, d - e * dd)[1]) / (2 * e)
            assert rel(Hd, fd) < 1e-8
            worst_printed = max(worst_printed, rel(S5.eq_308(A_s0, A_t0, d, dd), fd))
        assert worst_printed > 0.1            # the printed eq. 308 is wrong


@pytest.mark.parametrize("inverse", [R.INV_EXACT, R.INV_PINV, R.INV_SR, R.INV_SDA])
def test_cmg_law_all_modes(lib, inverse, pyramid, smallsat_cmg):
    rng = np.random.default_rng(10 + inverse)
    for sc, cl in (pyramid, smallsat_cmg):
        if inverse == R.INV_EXACT and cl.n != 3:
            continue
        ccl = c_cluster(lib, cl)
        n = cl.n
        done = 0
        while done < 80:
            st = rand_state(rng, cl, I_hub(sc), w=0.1)
            cp = R.CMGParams(lyap=rand_lyap(rng), steer=rand_steer(rng, n, inverse=inverse))
            w = st.omega + cp.lyap.omega_f
            if inverse == R.INV_SDA and not _D_gap_ok(R.cmg_BD(cl, st.delta, w, cp.steer.d_mode)[1]):
                continue
            o = COut()
            rc = lib.fx_law_cmg(ref(ccl), ref(CCMGP(lyap=c_lyap(cp.lyap), steer=c_steer(cp.steer))),
                                ref(c_state(st, n)), ref(o))
            assert rc == 0
            orf = R.law_cmg(cl, cp, st)
            assert_out_equal(out_arrays(o, n), orf, alpha0=cp.steer.alpha0)
            done += 1


def test_cmg_law_kind_and_nonfinite(lib, pyramid):
    sc, cl = pyramid
    rng = np.random.default_rng(11)
    st = rand_state(rng, cl, I_hub(sc))
    cp = CCMGP(lyap=c_lyap(rand_lyap(rng)), steer=c_steer(rand_steer(rng, 4, inverse=R.INV_SDA)))
    cst = c_state(st, 4)
    cst.omega[1] = float("nan")
    o = COut()
    o.g_g[0] = 5.0
    assert lib.fx_law_cmg(ref(c_cluster(lib, cl)), ref(cp), ref(cst), ref(o)) == R.ENONFINITE
    assert all(math.isfinite(v) and v == 0 for v in o.g_g)
    mw = mw_pyramid4()
    assert lib.fx_law_cmg(ref(c_cluster(lib, mw)), ref(cp), ref(c_state(rand_state(rng, mw, I_hub(sc)), 4)),
                          ref(o)) == R.EKIND


# outputs that steer.skip_diag must leave untouched (everything but the diagnostics S, U)
_NON_DIAG = ("hc_dot", "l_r", "g_w", "g_g", "delta_dot_des", "delta_ddot", "omega_dot", "alpha", "F", "dF",
             "k_sm", "k2")


def _out_all(o: COut, n):
    d = out_arrays(o, n)
    d["U"] = np.array(o.U[:9])
    return d


def _assert_same(a: dict, b: dict, keys, what):
    for k in keys:
        assert np.array_equal(np.atleast_1d(a[k]), np.atleast_1d(b[k])), (what, k, a[k], b[k])


def test_cmg_skip_diag_changes_only_the_diagnostics(lib, pyramid, smallsat_cmg):
    """steer.skip_diag = 1 drops the SVD of D where the result does not need it (EXACT / PINV /
    SR with alpha const or eq. 250): every output except S, U is bit-identical to skip_diag = 0
    (and = numpy to 1e-12); S, U are then 0, and still the SVD of D whenever SDA or eq. 282 needs
    it.  The comparisons are of non-zero numbers (g_g, delta_dot_des checked non-trivial)."""
    rng = np.random.default_rng(31)
    seen = set()
    for sc, cl in (pyramid, smallsat_cmg):
        ccl = c_cluster(lib, cl)
        n = cl.n
        for inverse in (R.INV_EXACT, R.INV_PINV, R.INV_SR, R.INV_SDA):
            if inverse == R.INV_EXACT and n != 3:
                continue
            for alpha_mode in (R.ALPHA_CONST, R.ALPHA_DET, R.ALPHA_SIGMA):
                done = 0
                while done < 12:
                    st = rand_state(rng, cl, I_hub(sc), w=0.1)
                    cp = R.CMGParams(lyap=rand_lyap(rng, smooth=0.0),
                                     steer=rand_steer(rng, n, inverse=inverse, alpha_mode=alpha_mode))
                    w = st.omega + cp.lyap.omega_f
                    if inverse == R.INV_SDA and not _D_gap_ok(R.cmg_BD(cl, st.delta, w, cp.steer.d_mode)[1]):
                        continue
                    outs = []
                    for skip in (0, 1):
                        cs = c_steer(cp.steer)
                        cs.skip_diag = skip
                        o = COut()
                        rc = lib.fx_law_cmg(ref(ccl), ref(CCMGP(lyap=c_lyap(cp.lyap), steer=cs)),
                                            ref(c_state(st, n)), ref(o))
                        assert rc == 0
                        outs.append(_out_all(o, n))
                    on, off = outs
                    Dr = R.cmg_BD(cl, st.delta, w, cp.steer.d_mode)[1]
                    s_np = np.linalg.svd(Dr, compute_uv=False)
                    if s_np[2] > 1e-2 * s_np[0]:       # = numpy to 1e-12 away from near-singular D
                        orf = R.law_cmg(cl, cp, st)
                        assert_out_equal(off, orf, keys=_NON_DIAG, alpha0=cp.steer.alpha0)
                        assert_out_equal(on, orf, alpha0=cp.steer.alpha0)
                    _assert_same(on, off, _NON_DIAG, (inverse, alpha_mode))
                    assert np.linalg.norm(on["g_g"]) > 0 and np.linalg.norm(on["delta_dot_des"]) > 0
                    assert rel(on["S"], s_np) < 1e-12 and on["S"][0] > 0      # diagnostics on: the SVD
                    if inverse == R.INV_SDA or alpha_mode == R.ALPHA_SIGMA:
                        _assert_same(on, off, ("S", "U"), "needed SVD")
                    else:
                        assert np.all(off["S"] == 0) and np.all(off["U"] == 0)
                        seen.add((inverse, alpha_mode))
                    done += 1
    assert len(seen) == 6                   # the skipping path was exercised: {EXACT, PINV, SR} x {const, 250}


def test_cmg_skip_diag_openloop_and_invert(lib, pyramid):
    """The same for the open-loop CMG laws (eq. 338's SVD is diagnostics only; SPM through D of
    eq. 272) and for fx_cmg_invert with S = U = NULL (no SVD) vs S, U requested."""
    rng = np.random.default_rng(32)
    sc, cl = pyramid
    ccl = c_cluster(lib, cl)
    n = cl.n
    for kind in (R.OL_DIRECT_CMG, R.OL_SPM):
        for i in range(20):
            st = rand_state(rng, cl, I_hub(sc), w=0.05)
            st.t = float(rng.uniform(5, 90))
            h0 = st.h_c + rng.normal(size=3)
            hf = R.h_final(rand_q(rng), np.array([1.0, 0, 0, 0]), h0)
            op = R.OLParams(kind=kind, t_start=0.0, t_man=100.0, t_r=0.0, h_0=h0, h_final=hf,
                            theta_spm=R.theta_spm(h0, hf), delta_0=rng.uniform(-1, 1, n),
                            delta_final=rng.uniform(-1, 1, n), dist=R.DIST_MINNORM,
                            steer=rand_steer(rng, n, inverse=R.INV_SR if i % 2 else R.INV_PINV,
                                             alpha_mode=R.ALPHA_DET))
            outs = []
            for skip in (0, 1):
                co = c_ol(op)
                co.steer.skip_diag = skip
                o = COut()
                assert lib.fx_law_openloop(ref(ccl), ref(co), ref(c_state(st, n)), ref(o)) == 0
                outs.append(_out_all(o, n))
            on, off = outs
            assert_out_equal(on, R.law_openloop(cl, op, st), alpha0=op.steer.alpha0)
            _assert_same(on, off, _NON_DIAG, kind)
            assert np.linalg.norm(on["g_g"]) > 0 and on["S"][0] > 0
            assert np.all(off["S"] == 0) and np.all(off["U"] == 0)
    for _ in range(40):
        D = np.ascontiguousarray(R.cmg_BD(cl, rng.uniform(-3, 3, n), rng.normal(size=3) * 0.3, R.D_FULL)[1])
        l_r = rng.normal(size=3)
        for inv in (R.INV_PINV, R.INV_SR, R.INV_SDA):
            a, b, S, U = np.zeros(n), np.zeros(n), np.zeros(3), np.zeros(9)
            assert lib.fx_cmg_invert(ptr(D), n, inv, 0.2, ptr(l_r), ptr(a), None, None) == 0
            assert lib.fx_cmg_invert(ptr(D), n, inv, 0.2, ptr(l_r), ptr(b), ptr(S), ptr(U)) == 0
            assert np.array_equal(a, b) and np.linalg.norm(a) > 0
            assert rel(S, np.linalg.svd(D, compute_uv=False)) < 1e-12


def test_loop_law_axes_cache_equals_public_law(lib, model_pyramid):
    """fx_loop_law computes the gimbal axes once and hands them to state completion and the law:
    its outputs are bit-identical to the public fx_state_complete + fx_law_cmg (which compute the
    axes themselves), for every inverse, eq. 311 mode and omega_dot mode (J_dot, eqs. 302-308)."""
    sc, nm = model_pyramid
    cl = R.Cluster.from_devices(sc.devices)
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib, sc.hub.mass)
    n = cl.n
    rng = np.random.default_rng(33)
    for k in range(36):
        steer = rand_steer(rng, n, inverse=(R.INV_PINV, R.INV_SR, R.INV_SDA)[k % 3], spc=(k // 3) % 3,
                           omdot=(k // 9) % 3)
        cp = CCMGP(lyap=c_lyap(rand_lyap(rng, smooth=0.0)), steer=c_steer(steer))
        cp.steer.skip_diag = k % 2
        L = make_loop(lib, ccl, 1, cp, "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n,
                      x_q=6 + 2 * n, v_omega=0, v_ddot=6, u_gg=6)
        x = np.concatenate([rng.normal(size=6) * 0.5, rng.normal(size=n) * 0.01, rng.uniform(-3, 3, n),
                            rand_q(rng)])
        u = np.zeros(6 + n)
        rc = lib.fx_loop_law(ref(L), 1.5, ptr(x), ptr(u))
        if rc == R.ESINGULAR:
            continue
        assert rc == 0
        st = CState()
        C.memmove(C.byref(st), C.byref(L.st), C.sizeof(CState))
        st.J[:] = [0.0] * 9
        st.h_c[:] = [0.0] * 3
        assert lib.fx_state_complete(ref(ccl), ptr(np.ascontiguousarray(Ib).ravel().copy()), ref(st)) == 0
        assert bytes(st) == bytes(L.st)
        o = COut()
        assert lib.fx_law_cmg(ref(ccl), ref(cp), ref(st), ref(o)) == 0
        assert bytes(o) == bytes(L.out)
        assert np.array_equal(u[6:], np.array(o.g_g[:n])) and np.linalg.norm(u[6:]) > 0


@pytest.mark.parametrize("kind", [R.OL_DIRECT_MW, R.OL_SPM, R.OL_DIRECT_CMG])
def test_openloop_laws_eqs_332_338(lib, kind, pyramid, smallsat_mw, smallsat_cmg):
    rng = np.random.default_rng(20 + kind)
    cases = {R.OL_DIRECT_MW: [smallsat_mw, (smallsat_mw[0], mw_pyramid4())],
             R.OL_SPM: [smallsat_mw, (smallsat_mw[0], mw_pyramid4()), pyramid, smallsat_cmg],
             R.OL_DIRECT_CMG: [pyramid, smallsat_cmg]}[kind]
    for sc, cl in cases:
        ccl = c_cluster(lib, cl)
        n = cl.n
        for i in range(40):
            st = rand_state(rng, cl, I_hub(sc), w=0.05)
            st.t = float(rng.uniform(-10, 120))
            h0 = st.h_c + rng.normal(size=3)
            q0 = rand_q(rng)
            hf = R.h_final(q0, np.array([1.0, 0, 0, 0]), h0)
            op = R.OLParams(kind=kind, t_start=0.0, t_man=100.0, t_r=float(rng.choice([0.0, 20.0])), h_0=h0,
                            h_final=hf, theta_spm=R.theta_spm(h0, hf), delta_0=rng.uniform(-1, 1, n),
                            delta_final=rng.uniform(-1, 1, n),
                            dist=R.DIST_EXACT if n == 3 else R.DIST_MINNORM,
                            steer=rand_steer(rng, n, inverse=R.INV_EXACT if n == 3 else R.INV_SR))
            if np.all(cl.kind == R.KIND_CMG) and kind == R.OL_SPM and op.steer.inverse == R.INV_SDA:
                continue
            o = COut()
            rc = lib.fx_law_openloop(ref(ccl), ref(c_ol(op)), ref(c_state(st, n)), ref(o))
            assert rc == 0
            orf = R.law_openloop(cl, op, st)
            assert_out_equal(out_arrays(o, n), orf, alpha0=op.steer.alpha0)
            if kind == R.OL_SPM and orf.k_sm > 0:       # eq. 335 keeps |h_c| (stationary platform)
                assert abs(orf.hc_dot @ st.h_c) < 1e-12 * np.linalg.norm(orf.hc_dot) * np.linalg.norm(st.h_c)
                assert abs(np.linalg.norm(orf.hc_dot) - np.linalg.norm(st.h_c) * op.theta_spm / 100 * orf.k_sm) \
                    < 1e-12 * np.linalg.norm(st.h_c)


def _unit(v):
    return v / np.linalg.norm(v)


def _skewed_mw3(cl: R.Cluster) -> R.Cluster:
    """A 3-wheel cluster with a nearly dependent third axis (cond(A_s) ~ 1e4)."""
    a_s = np.array([_unit(np.array(v)) for v in ([1.0, 0, 0], [0, 1.0, 0], [1.0, 1.0, 1e-4])])
    a_g = np.array([_unit(np.cross(a, [0.3, -0.5, 0.8])) for a in a_s])
    return replace(cl, a_s0=a_s, a_g=a_g, delta0=np.zeros(3))


# eq. 334 at the ends of the double range: (|h_c|, |h_final|, theta or None (from the vectors),
# t_man, the C law's code), each regime's premise asserted in the test (_spm_premise)
SPM_EDGES = {
    "wxh_overflows": (1e160, 1e-7, None, 100.0, 0),      # e x h_c overflows, |e|^2 ~ 1e306 does not
    "k_overflows": (1.0, 1e-150, 1.0, 1e-160, 0),        # k = r theta / (t_man |e|) overflows, h_c_dot ~ 1e160 not
    "k_subnormal": (1e100, 1.0, 1e-216, 100.0, 0),       # k ~ 1e-318, h_c_dot ~ 1e-118 is normal
    "hcdot_overflows": (1e306, 1e-306, 1.0, 1e-3, 1),    # h_c_dot itself overflows: code 1 (a non-finite demand)
    "solve_overflows": (1.2e154, 1.0, None, 100.0, 0),   # e x h_c finite, the skewed cluster's solve for it not
    "wxh_underflows": (1e-170, 1e20, 1.0, 100.0, 0),     # e x h_c subnormal (|h_c|^2 |h_final| ~ 1e-320)
}


def _spm_premise(edge, cl, h_c, hf, theta, t_man):
    """That regime ``edge`` of SPM_EDGES holds for these vectors (numpy, r = 1)."""
    tiny = np.finfo(float).tiny
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        e = np.cross(h_c, hf)
        w = np.cross(e, h_c)
        k = theta / t_man / np.sqrt(e @ e)
        hcd = np.linalg.norm(h_c / np.max(np.abs(h_c))) * np.max(np.abs(h_c)) * theta / t_man
        fin_w = bool(np.all(np.isfinite(w)))
        return {"wxh_overflows": lambda: np.isfinite(e @ e) and not fin_w,
                "k_overflows": lambda: k == np.inf and np.isfinite(hcd),
                "k_subnormal": lambda: 0 < k < tiny and hcd > tiny,
                "hcdot_overflows": lambda: fin_w and hcd == np.inf,
                "solve_overflows": lambda: fin_w and not np.all(np.isfinite(np.linalg.solve(cl.a_s0.T, w))),
                "wxh_underflows": lambda: 0 < np.max(np.abs(w)) < tiny}[edge]()


@pytest.mark.parametrize("edge", sorted(SPM_EDGES))
def test_openloop_spm_at_the_ends_of_the_double_range(lib, smallsat_mw, edge):
    """Eq. 334 for a wheel cluster solves for the unnormalised e x h_c and scales the wheel
    torques by k after the solve; where that would overflow, underflow or fail (SPM_EDGES) it
    normalises e first, as the numpy reference does.  The law then agrees with the reference to
    1e-12 and keeps |h_c| (eq. 335), or, where the true h_c_dot overflows, returns code 1 with
    zeroed outputs.  Both wheel distributions (eq. 217 exact, eq. 235 minimum norm), and a
    skewed cluster for solve_overflows.  Each guard in laws.c is needed (checked, one at a
    time): without the solve's code solve_overflows fails, without k >= FX_SPM_TINY
    k_subnormal, without |e x h_c|_1 >= FX_SPM_TINY wxh_underflows (digits lost), without the
    finite check k_overflows and hcdot_overflows (infinite outputs with code 0)."""
    hc_mag, hf_mag, theta, t_man, code = SPM_EDGES[edge]
    rng = np.random.default_rng(77 + sorted(SPM_EDGES).index(edge))
    sc, cl3 = smallsat_mw
    clusters = [_skewed_mw3(cl3)] if edge == "solve_overflows" else [cl3, mw_pyramid4()]
    for cl in clusters:
        ccl = c_cluster(lib, cl)
        n = cl.n
        for i in range(6):
            st = rand_state(rng, cl, I_hub(sc))
            st.t = float(rng.uniform(0.01, 0.99)) * t_man
            st.h_c = _unit(rng.normal(size=3)) * hc_mag
            hf = _unit(rng.normal(size=3)) * hf_mag
            th = R.theta_spm(st.h_c / hc_mag, hf / hf_mag) if theta is None else theta   # (scale-free)
            if cl.n == 3 or edge != "solve_overflows":          # (its premise solves with a_s0^T)
                assert _spm_premise(edge, cl, st.h_c, hf, th, t_man), (edge, i)
            op = R.OLParams(kind=R.OL_SPM, t_start=0.0, t_man=t_man, t_r=0.0, h_0=st.h_c.copy(), h_final=hf,
                            theta_spm=th, dist=R.DIST_EXACT if n == 3 else R.DIST_MINNORM)
            o = COut()
            rc = lib.fx_law_openloop(ref(ccl), ref(c_ol(op)), ref(c_state(st, n)), ref(o))
            assert rc == code, (edge, i, rc)
            oc = out_arrays(o, n)
            if code:
                assert not np.any(oc["hc_dot"]) and not np.any(oc["g_w"][:n]) and not np.any(oc["l_r"])
                continue
            orf = R.law_openloop(cl, op, st)
            assert orf.k_sm == 1.0 and np.all(np.isfinite(orf.g_w[:n])) and np.any(orf.g_w[:n])
            assert_out_equal(oc, orf, keys=("hc_dot", "l_r", "g_w", "k_sm"))
            s = np.max(np.abs(oc["hc_dot"]))                     # |h_c_dot| = |h_c| theta / t_man
            assert abs(np.linalg.norm(oc["hc_dot"] / s) * s / hc_mag - th / t_man) < 1e-12 * th / t_man


def test_openloop_direct_mw_reaches_h_final(lib, smallsat_mw):
    """Integrating h_c_dot of eq. 332 (smoothed or not) over t_man lands on h_final (eq. 331)."""
    from scipy.integrate import quad

    sc, cl = smallsat_mw
    h0 = np.array([7.2, 7.2, 7.2])
    hf = R.h_final(np.array([0.1423, 0.2645, -0.5291, 0.7936]), np.array([1.0, 0, 0, 0]), h0)
    for t_r in (0.0, 20.0):
        op = R.OLParams(kind=R.OL_DIRECT_MW, t_man=500.0, t_r=t_r, h_0=h0, h_final=hf)
        st = R.LawState(delta=np.zeros(3), delta_dot=np.zeros(3), h_w=np.zeros(3))
        h = h0.copy()
        for k in range(3):
            def f(t):
                st.t = t
                return R.law_openloop(cl, op, st).hc_dot[k]
            h[k] += quad(f, -10, 600, points=[0, t_r, 500 - t_r, 500], limit=200)[0]
        assert np.allclose(h, hf, atol=1e-9)


# ============================================================================ SDA vs SR (eq. 271)

def test_sda_error_never_exceeds_sr_eq_271(lib, pyramid):
    """At random states near and away from the Table 2 singularity, with the same alpha (all three
    alpha laws), ||l_r - D delta_dot_SDA|| <= ||l_r - D delta_dot_SR|| (eq. 271), the bounds of
    eqs. 269-270 hold, and SDA is exact for l_r orthogonal to u_3 (Table 2's l_r at the singularity)."""
    sc, cl = pyramid
    ccl = c_cluster(lib, cl)
    rng = np.random.default_rng(30)
    d0 = np.array([13.455, -13.455, -54.343, 54.343]) * D2R
    n_near = n_far = 0
    margins = []
    for i in range(600):
        near = i % 2 == 0
        d = d0 + (10 ** rng.uniform(-7, -1) if near else 1.0) * rng.normal(size=4)
        st = rand_state(rng, cl, I_hub(sc), w=rng.choice([0.0, 0.05]), delta=d)
        sp_ = rand_steer(rng, 4, inverse=R.INV_SR, d_mode=int(rng.integers(0, 2)))
        w = st.omega
        Dr = R.cmg_BD(cl, d, w, sp_.d_mode)[1]
        D = np.ascontiguousarray(Dr)
        S = np.zeros(3)
        U = np.zeros(9)
        assert lib.fx_svd3n(ptr(D.ravel().copy()), 4, ptr(U), ptr(S), None, None) == 0
        alpha = lib.fx_alpha(ref(ccl), sp_.alpha_mode, sp_.alpha0, sp_.k_sigma, ptr(D.ravel().copy()), 4, None)
        l_r = rng.normal(size=3)
        if i % 5 == 0:
            l_r = np.array([0.0, -0.5, 0.5])                           # Table 2
        dsr, dsda = np.zeros(4), np.zeros(4)
        assert lib.fx_cmg_invert(ptr(D.ravel().copy()), 4, R.INV_SR, alpha, ptr(l_r), ptr(dsr), None, None) == 0
        rc = lib.fx_cmg_invert(ptr(D.ravel().copy()), 4, R.INV_SDA, alpha, ptr(l_r), ptr(dsda), None, None)
        assert rc == 0
        e_sr = np.linalg.norm(l_r - Dr @ dsr)
        e_sda = np.linalg.norm(l_r - Dr @ dsda)
        scale = np.linalg.norm(l_r)
        assert e_sda <= e_sr + 1e-9 * scale, (i, e_sda, e_sr)                           # eq. 271
        lo, hi = alpha / (S[0] ** 2 + alpha), alpha / (S[2] ** 2 + alpha)
        assert lo * scale * (1 - 1e-9) - 1e-12 <= e_sr <= hi * scale * (1 + 1e-9) + 1e-12   # eq. 269
        assert e_sda <= hi * scale * (1 + 1e-9) + 1e-12                                   # eq. 270
        u3 = U.reshape(3, 3)[:, 2]
        e268 = alpha / (S[2] ** 2 + alpha) * abs(u3 @ l_r)                               # eq. 268
        assert abs(e_sda - e268) <= 1e-8 * scale
        margins.append(e_sr - e_sda)
        n_near += near
        n_far += not near
    assert n_near >= 300 and n_far >= 300 and max(margins) > 0
    # Table 2 / Sec. 5.4.1: at delta_0 the requested l_r is orthogonal to the singular direction;
    # SDA produces it (error ~ 0), SR does not.
    Dr = R.cmg_BD(cl, d0, np.zeros(3), R.D_APPROX)[1]
    l_r = np.array([0.0, -0.5, 0.5])
    U, s, _ = np.linalg.svd(Dr)
    assert abs(U[:, 2] @ np.ones(3) / math.sqrt(3)) > 1 - 1e-8 and abs(U[:, 2] @ l_r) < 1e-4
    dsr = R.cmg_invert(Dr, R.INV_SR, 0.5, l_r)
    dsda = R.cmg_invert(Dr, R.INV_SDA, 0.5, l_r)
    assert np.linalg.norm(l_r - Dr @ dsda) < 1e-4 < 0.04 < np.linalg.norm(l_r - Dr @ dsr)
    # ... and the SDA rates at the Table 2 state are Table 2's delta_dot0 (deg/s) to the printed digits
    dsda_c = np.zeros(4)
    assert lib.fx_cmg_invert(ptr(np.ascontiguousarray(Dr).ravel().copy()), 4, R.INV_SDA, 0.5, ptr(l_r),
                             ptr(dsda_c), None, None) == 0
    assert np.max(np.abs(dsda_c / D2R - [5.541, 9.204, 10.820, -1.983])) < 5e-4


# ============================================================================ laws vs the first-principles model

@pytest.fixture(scope="module")
def model_pyramid():
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    sc = load_spacecraft(CONFIGS / "pyramid4.toml")
    return sc, derive(sc).numeric()


def _ddt(nm, f, x, u, e=1e-6):
    """d/dt f(x(t)) along the model's flow (central difference in the direction xdot)."""
    xd = nm.rhs(x, u)
    return (f(x + e * xd) - f(x - e * xd)) / (2 * e)


def test_cmg_gimbal_torque_eq_245_against_model(lib, model_pyramid):
    """With omega_dot from eq. 213 (OMDOT_RIGID) the gimbal torques of the corrected eq. 245 produce
    the commanded delta_ddot in the first-principles model (rigid pyramid), and omega_dot is the
    model's; the printed bracketing of eq. 245 does not."""
    sc, nm = model_pyramid
    cl = R.Cluster.from_devices(sc.devices)
    ccl = c_cluster(lib, cl)
    rng = np.random.default_rng(40)
    n = cl.n
    idd = slice(6, 6 + n)
    worst_printed = 0.0
    for _ in range(8):
        w, d, dd = rng.normal(size=3) * 0.3, rng.uniform(-2, 2, n), rng.normal(size=n) * 0.3
        x = nm.state_from(q=rand_q(rng), omega=w, delta=d, delta_dot=dd)
        st = R.state_complete(cl, I_hub(sc), R.LawState(omega=w, q=x[-4:], delta=d, delta_dot=dd,
                                                        h_w=np.zeros(n)))
        cp = R.CMGParams(lyap=R.LyapParams(k0=1.0, k1_mode=R.K1_CRITICAL, q_f=rand_q(rng)),
                         steer=rand_steer(rng, n, inverse=R.INV_SR, omdot=R.OMDOT_RIGID, spc=0))
        o = COut()
        assert lib.fx_law_cmg(ref(ccl), ref(CCMGP(lyap=c_lyap(cp.lyap), steer=c_steer(cp.steer))),
                              ref(c_state(st, n)), ref(o)) == 0
        oc = out_arrays(o, n)
        u = np.zeros(nm.nu)
        u[6:6 + n] = oc["g_g"]
        vdot = _ddt(nm, nm.velocities, x, u)
        assert rel(vdot[idd], oc["delta_ddot"]) < 1e-6
        assert rel(vdot[:3], oc["omega_dot"]) < 1e-6
        # J omega_dot + h_c_dot = -omega x h (eq. 213 / 220) with the model's numbers
        A_s, A_t, A_g = R.axes(cl, d)
        g_pr = (cl.I_g * oc["delta_ddot"] + cl.I_g * (A_g.T @ oc["omega_dot"])
                - ((cl.I_t - cl.I_s) * (A_s.T @ w) - cl.h_swr * (A_t.T @ w)))      # eq. 245 as printed
        u[6:6 + n] = g_pr
        worst_printed = max(worst_printed, rel(_ddt(nm, nm.velocities, x, u)[idd], oc["delta_ddot"]))
    assert worst_printed > 1e-4          # >= 100 x the difference-quotient tolerance above


@pytest.fixture(scope="module")
def model_mw_rigid():
    """smallsat_mw without its appendages (Table 4/5 hub and wheels)."""
    import tomllib

    from flexmex.derive.model import derive
    from flexmex.derive.spec import spacecraft_from_dict

    raw = tomllib.loads((CONFIGS / "smallsat_mw.toml").read_text())
    raw.pop("appendages", None)
    raw["name"] = "smallsat_mw_rigid"
    sc = spacecraft_from_dict(raw, CONFIGS / "smallsat_mw_rigid.toml")
    return sc, derive(sc).numeric()


def test_mw_lyapunov_Vdot_against_model(lib, model_mw_rigid):
    """Eq. 232/234 realised through eq. 217 in the first-principles model gives
    V_dot = -(w - w_f)^T K1 (w - w_f) (eq. 231), for the C law."""
    sc, nm = model_mw_rigid
    cl = R.Cluster.from_devices(sc.devices)
    ccl = c_cluster(lib, cl)
    rng = np.random.default_rng(41)
    for i in range(6):
        w = rng.normal(size=3) * 0.05
        wswr = cl.omega_swr + rng.normal(size=3) * 10
        x = nm.state_from(q=rand_q(rng), omega=w, omega_swr=wswr)
        h_w = x[6:9]
        st = R.state_complete(cl, I_hub(sc), R.LawState(omega=w, q=x[-4:], delta=cl.delta0.copy(),
                                                        delta_dot=np.zeros(3), h_w=h_w))
        lp = rand_lyap(rng, k2_mode=R.K2_OFF, smooth=0.0)
        lp.omega_f_dot = np.zeros(3)
        lp.omega_f = np.zeros(3)                       # q_f fixed (rest-to-rest)
        o = COut()
        assert lib.fx_law_mw(ref(ccl), ref(CMWP(lyap=c_lyap(lp), dist=R.DIST_EXACT)), ref(c_state(st, 3)),
                             ref(o)) == 0
        u = np.zeros(nm.nu)
        u[6:9] = out_arrays(o, 3)["g_w"]

        def V(y):
            v = nm.velocities(y)
            stv = R.state_complete(cl, I_hub(sc), R.LawState(omega=v[:3], delta=cl.delta0.copy(),
                                                             delta_dot=np.zeros(3), h_w=y[6:9]))
            e1 = y[-4:] - lp.q_f
            return lp.k0 * e1 @ e1 + 0.5 * v[:3] @ stv.J @ v[:3]
        K1 = lp.K1 if lp.k1_mode == R.K1_GIVEN else np.diag(np.sqrt(2 * np.diag(st.J) * lp.k0))
        vd = _ddt(nm, V, x, u)
        assert abs(vd - (-(w @ K1 @ w))) < 1e-6 * abs(w @ K1 @ w)


# ============================================================================ integrators

def make_system(lib, nx, nu, rhs, p=None, law=None, ctx=None, u_const=None):
    s = CSystem()
    s.nx, s.nu = nx, nu
    s.rhs = fn_addr(lib, rhs)
    s.p = ptr(p) if p is not None else None
    s.rhs_work = None
    s.law = fn_addr(lib, law) if law else None
    s.law_ctx = ctx
    s.u_const = ptr(u_const) if u_const is not None else None
    s._keep = (p, u_const, ctx)
    return s


def run_rk4(lib, s, x0, t0, dt, nsteps, every=0, hold=0):
    x = np.array(x0, float)
    nrow = nsteps // every + 1 if every else 0
    xo = np.zeros((max(nrow, 1), s.nx))
    to = np.zeros(max(nrow, 1))
    uo = np.zeros((max(nrow, 1), max(s.nu, 1)))
    work = np.zeros(lib.fx_rk4_work_size(s.nx, s.nu))
    st = CStats()
    rc = lib.fx_rk4(ref(s), hold, t0, dt, nsteps, ptr(x), every, ptr(to), ptr(xo), ptr(uo), ptr(work),
                    work.size, ref(st))
    return rc, x, to, xo, uo, st


def run_dp5(lib, s, x0, t0, tout, rtol=1e-8, atol=1e-10, beta=None, want_u=False, opts=None):
    o = COpts()
    lib.fx_dp5_defaults(ref(o))
    o.rtol, o.atol = rtol, atol
    if beta is not None:
        o.beta = beta
    if opts:
        for k, v in opts.items():
            setattr(o, k, v)
    x = np.array(x0, float)
    tout = np.ascontiguousarray(tout, float)
    xo = np.zeros((len(tout), s.nx))
    uo = np.zeros((len(tout), max(s.nu, 1))) if want_u else None
    work = np.zeros(lib.fx_dp5_work_size(s.nx, s.nu))
    st = CStats()
    rc = lib.fx_dp5(ref(s), ref(o), t0, ptr(x), ptr(tout), len(tout), ptr(xo), ptr(uo) if want_u else None,
                    ptr(work), work.size, ref(st))
    return rc, x, xo, uo, st


def test_rk4_fourth_order_harmonic(lib):
    s = make_system(lib, 2, 1, "ho_rhs", u_const=np.zeros(1))
    T = 10.0
    errs = []
    for n in (100, 200, 400, 800):
        rc, x, *_ = run_rk4(lib, s, [1.0, 0.0], 0.0, T / n, n)
        assert rc == 0
        errs.append(np.linalg.norm(x - [math.cos(T), -math.sin(T)]))
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(3)]
    assert all(3.9 < p < 4.1 for p in orders), orders
    # outputs every 10 steps, exact time stamps
    rc, x, to, xo, uo, st = run_rk4(lib, s, [1.0, 0.0], 0.0, 0.01, 1000, every=10)
    assert rc == 0 and to.size == 101 and np.allclose(to, np.linspace(0, 10, 101), atol=1e-12)
    assert np.allclose(xo[:, 0], np.cos(to), atol=1e-8) and np.allclose(xo[-1], x)
    assert st.nrhs == 4000


def test_rk4_closed_loop_hold_modes(lib):
    """x' = u, u = -k x: stage-wise law -> 4th order to exp(-k t); per-step hold -> exactly the
    sampled-data solution x_{n+1} = (1 - k dt) x_n (zero-order hold over the step)."""
    k = C.c_double(1.3)
    s = make_system(lib, 1, 1, "int_rhs", law="lin_law", ctx=C.cast(C.pointer(k), C.c_void_p))
    errs = []
    for n in (20, 40, 80):
        rc, x, *_ = run_rk4(lib, s, [1.0], 0.0, 2.0 / n, n, hold=0)
        assert rc == 0
        errs.append(abs(x[0] - math.exp(-1.3 * 2.0)))
    assert all(3.8 < math.log2(errs[i] / errs[i + 1]) < 4.2 for i in range(2))
    n, dt = 40, 0.05
    rc, x, to, xo, uo, st = run_rk4(lib, s, [1.0], 0.0, dt, n, every=1, hold=1)
    assert rc == 0
    assert np.allclose(xo[:, 0], (1 - 1.3 * dt) ** np.arange(n + 1), rtol=1e-13)
    assert np.allclose(uo[:-1, 0], -1.3 * xo[:-1, 0], rtol=1e-14)
    assert st.nlaw == n + 1


def rb_exact(I, tau, x0, T, **kw):
    from scipy.integrate import solve_ivp

    def f(t, y):
        w, q = y[:3], y[3:]
        return np.concatenate([np.linalg.solve(I, -np.cross(w, I @ w) + tau), 0.5 * R.G(q) @ w])
    return solve_ivp(f, (0, T), x0, method="DOP853", rtol=1e-13, atol=1e-15, **kw)


def test_rk4_rigid_body_constant_torque(lib):
    I = np.array([[86.215, 0.5, -0.2], [0.5, 85.07, 0.3], [-0.2, 0.3, 113.565]])
    tau = np.array([0.1, -0.2, 0.05])
    x0 = np.array([0.05, -0.02, 0.08, 1.0, 0, 0, 0])
    T = 60.0
    ref_sol = rb_exact(I, tau, x0, T).y[:, -1]
    s = make_system(lib, 7, 3, "rb_rhs", p=I.ravel().copy(), u_const=tau.copy())
    errs = []
    for n in (150, 300, 600):
        rc, x, *_ = run_rk4(lib, s, x0, 0.0, T / n, n)
        assert rc == 0
        errs.append(np.linalg.norm(x - ref_sol))
    assert all(3.8 < math.log2(errs[i] / errs[i + 1]) < 4.2 for i in range(2)), errs


def test_dp5_harmonic_tolerance_and_dense_output(lib):
    from scipy.integrate import solve_ivp

    s = make_system(lib, 2, 1, "ho_rhs", u_const=np.zeros(1))
    T = 20.0
    tout = np.sort(np.concatenate([[0.0], np.random.default_rng(50).uniform(0, T, 50), [T]]))
    prev = None
    for tol in (1e-5, 1e-7, 1e-9, 1e-11):
        for beta in (0.04, 0.0):
            rc, x, xo, _, st = run_dp5(lib, s, [1.0, 0.0], 0.0, tout, rtol=tol, atol=tol, beta=beta)
            assert rc == 0 and st.t == T
            exact = np.column_stack([np.cos(tout), -np.sin(tout)])
            err = np.max(np.abs(xo - exact))
            # global error over ~3 periods within a small multiple of the tolerance, dense output too
            assert err <= 20 * tol, (tol, beta, err)
            assert np.allclose(x, exact[-1], atol=20 * tol)
            sp = solve_ivp(lambda t, y: [y[1], -y[0]], (0, T), [1.0, 0.0], method="RK45", rtol=tol, atol=tol,
                           t_eval=tout)
            err_sp = np.max(np.abs(sp.y.T - exact))
            assert err <= 10 * err_sp + tol
            assert st.nrhs <= 2 * sp.nfev + 20
        if prev is not None:
            assert err < prev
        prev = err
    # rejection path: a far too large initial step
    rc, x, xo, _, st = run_dp5(lib, s, [1.0, 0.0], 0.0, [T], rtol=1e-9, atol=1e-9, opts={"h0": 5.0})
    assert rc == 0 and st.nreject >= 1 and abs(x[0] - math.cos(T)) < 2e-8


def test_dp5_rigid_body_against_scipy(lib):
    I = np.array([[86.215, 0.5, -0.2], [0.5, 85.07, 0.3], [-0.2, 0.3, 113.565]])
    tau = np.array([0.1, -0.2, 0.05])
    x0 = np.array([0.05, -0.02, 0.08, 1.0, 0, 0, 0])
    T = 120.0
    tout = np.linspace(0, T, 25)
    exact = rb_exact(I, tau, x0, T, t_eval=tout).y.T
    s = make_system(lib, 7, 3, "rb_rhs", p=I.ravel().copy(), u_const=tau.copy())
    for tol in (1e-6, 1e-9):
        rc, x, xo, _, st = run_dp5(lib, s, x0, 0.0, tout, rtol=tol, atol=tol)
        assert rc == 0
        err = np.max(np.abs(xo - exact))
        assert err <= 50 * tol * max(1.0, np.max(np.abs(exact))), (tol, err)


def test_dp5_closed_loop_and_errors(lib):
    k = C.c_double(0.7)
    s = make_system(lib, 1, 1, "int_rhs", law="lin_law", ctx=C.cast(C.pointer(k), C.c_void_p))
    tout = np.linspace(0, 5, 11)
    rc, x, xo, uo, st = run_dp5(lib, s, [2.0], 0.0, tout, rtol=1e-10, atol=1e-12, want_u=True)
    assert rc == 0
    assert np.allclose(xo[:, 0], 2 * np.exp(-0.7 * tout), rtol=1e-8, atol=1e-11)
    assert np.allclose(uo[:, 0], -0.7 * xo[:, 0], rtol=1e-15)
    # argument errors
    rc, *_ = run_dp5(lib, s, [2.0], 0.0, [1.0, 0.5])
    assert rc == -1
    rc, *_ = run_dp5(lib, s, [2.0], 0.0, [1.0], opts={"max_steps": 2, "h0": 1e-3})
    assert rc == -3
    o = COpts()
    lib.fx_dp5_defaults(ref(o))
    x = np.array([1.0])
    work = np.zeros(3)
    assert lib.fx_dp5(ref(s), ref(o), 0.0, ptr(x), ptr(np.array([1.0])), 1, ptr(np.zeros(1)), None, ptr(work),
                      work.size, None) == -2


# ============================================================================ closed-loop maneuvers

def plant_params(cl: R.Cluster, I_body, m=100.0):
    rows = [cl.n, m, *np.asarray(I_body, float).ravel()]
    for j in range(cl.n):
        rows += [*cl.a_s0[j], *cl.a_g[j], cl.I_sw[j], cl.I_tw[j], cl.I_sg[j], cl.I_gg[j], cl.I_tg[j], cl.h_swr[j]]
    return np.array(rows, float)


def make_loop(lib, ccl, family, params, vel, p, nv, nu, I_body, **offs):
    L = CLoop()
    L.cl = C.cast(C.pointer(ccl), C.c_void_p)
    L.family = family
    L.params = C.cast(C.pointer(params), C.c_void_p)
    L.velocities = fn_addr(lib, vel) if isinstance(vel, str) else vel
    L.p = ptr(p)
    L._vbar = np.zeros(nv)
    L._vwork = np.zeros(max(nv, 1) * 64)
    L.vbar, L.vwork = ptr(L._vbar), ptr(L._vwork)
    L.nu = nu
    for k in ("x_hswa", "x_delta", "x_q", "v_omega", "v_ddot", "u_gg", "u_gw"):
        setattr(L, k, offs.get(k, -1))
    L.I_body[:] = list(np.asarray(I_body, float).ravel())
    L._keep = (ccl, params, p)
    return L


def test_rigid_plants_match_the_model(lib, model_pyramid, model_mw_rigid):
    """The C test plants (eqs. 77-82 and 85-90) agree with flexmex.derive.model's rhs."""
    rng = np.random.default_rng(60)
    for (sc, nm), name in ((model_mw_rigid, "mwrig_rhs"), (model_pyramid, "cmgrig_rhs")):
        cl = R.Cluster.from_devices(sc.devices)
        p = plant_params(cl, I_hub(sc), sc.hub.mass)
        f = getattr(lib, name)
        f.restype, f.argtypes = C.c_int, [PD, PD, PD, PD, PD]
        for _ in range(5):
            kw = dict(q=rand_q(rng), omega=rng.normal(size=3) * 0.1, v=rng.normal(size=3) * 0.01)
            if cl.kind[0] == R.KIND_CMG:
                kw.update(delta=rng.uniform(-2, 2, cl.n), delta_dot=rng.normal(size=cl.n) * 0.3)
            else:
                kw.update(omega_swr=cl.omega_swr + rng.normal(size=cl.n) * 5)
            x = nm.state_from(**kw)
            u = rng.normal(size=nm.nu) * 0.1
            xd = np.zeros(nm.nx)
            assert f(ptr(x), ptr(u), ptr(p), ptr(xd), None) == 0
            assert rel(xd, nm.rhs(x, u)) < 1e-11


def Vlyap(k0, q, qf, w, J):
    e = q - qf
    return k0 * e @ e + 0.5 * w @ J @ w


def mw_maneuver(lib, smallsat_mw, lyap: R.LyapParams, T, tout):
    sc, cl = smallsat_mw
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib)
    mp = CMWP(lyap=c_lyap(lyap), dist=R.DIST_EXACT)
    L = make_loop(lib, ccl, 0, mp, "mwrig_vel", p, nv=9, nu=9, I_body=Ib, x_hswa=6, x_q=9, v_omega=0, u_gw=6)
    s = make_system(lib, 13, 9, "mwrig_rhs", p=p, law="fx_loop_law", ctx=C.cast(C.pointer(L), C.c_void_p))
    q0 = np.array([0.1423, 0.2645, -0.5291, 0.7936])               # eq. 336
    q0 = q0 / np.linalg.norm(q0)
    h_w = np.array([7.2, 7.2, 7.2])                                 # Table 5: at rest, h = h_c
    x0 = np.concatenate([h_w, np.zeros(3), h_w, q0])
    rc, x, xo, uo, st = run_dp5(lib, s, x0, 0.0, tout, rtol=1e-9, atol=1e-11, want_u=True)
    assert rc == 0, (rc, st.rc_law, st.rc_rhs, L.rc)
    return cl, Ib, x, xo, uo, st, L


def omega_of_mw(cl, Ib, x):
    stx = R.state_complete(cl, Ib, R.LawState(delta=cl.delta0.copy(), delta_dot=np.zeros(3), h_w=x[6:9]))
    return np.linalg.solve(stx.J, x[:3] - stx.h_c), stx.J


def test_lyapunov_mw_maneuver_rigid_smallsat(lib, smallsat_mw):
    """Sec. 6.1.3 / Table 4-5: rigid small satellite, 3 MWs on the principal axes, h_swa0 = 7.2;
    Lyapunov law (eqs. 234, 233, 217) from q0 of eq. 336 to q_f = [1, 0, 0, 0], k0 = 0.35, in C
    (plant, law, DP5).  Bounds: V non-increasing (eq. 231); after 600 s the attitude error angle
    2 asin(|q_vec|) < 1e-6 rad and |omega| < 1e-8 rad/s (measured 6e-9 rad, 2e-10 rad/s);
    |h| conserved (no external torque)."""
    k0 = 0.35
    lyap = R.LyapParams(k0=k0, k1_mode=R.K1_CRITICAL)
    T = 600.0
    tout = np.linspace(0, T, 601)
    cl, Ib, x, xo, uo, st, L = mw_maneuver(lib, smallsat_mw, lyap, T, tout)
    V = []
    for row in xo:
        w, J = omega_of_mw(cl, Ib, row)
        q = row[9:13]
        V.append(Vlyap(k0, q, lyap.q_f, w, J))
    V = np.array(V)
    assert np.all(np.diff(V) <= 1e-9 * V[0]), np.max(np.diff(V))
    q = x[9:13]
    w, _ = omega_of_mw(cl, Ib, x)
    err_angle = 2 * math.asin(min(1.0, np.linalg.norm(q[1:])))
    assert q[0] > 0 and err_angle < 1e-6, err_angle
    assert np.linalg.norm(w) < 1e-8
    assert abs(np.linalg.norm(x[:3]) - np.linalg.norm(xo[0, :3])) < 1e-9 * np.linalg.norm(xo[0, :3])
    # at rest at q_f the cluster holds the whole momentum, h_c = h_final of eq. 331
    hf = R.h_final(xo[0, 9:13], lyap.q_f, xo[0, :3])
    assert np.allclose(x[6:9], hf, atol=1e-4)
    # the loop adapter's torques are those of the numpy law at the same state
    row = xo[300]
    w, J = omega_of_mw(cl, Ib, row)
    stn = R.state_complete(cl, Ib, R.LawState(t=tout[300], omega=w, q=row[9:13], delta=cl.delta0.copy(),
                                              delta_dot=np.zeros(3), h_w=row[6:9]))
    assert rel(uo[300, 6:9], R.law_mw(cl, R.MWParams(lyap=lyap, dist=R.DIST_EXACT), stn).g_w) < 1e-10


def test_lyapunov_mw_maneuver_c_equals_numpy_loop(lib, smallsat_mw):
    """The same closed loop (with eq. 337 smoothing, t_r = 20 s, and the SP weighting of eq. 325)
    integrated in C and in Python (laws_ref + scipy) agrees along the trajectory."""
    from scipy.integrate import solve_ivp

    lyap = R.LyapParams(k0=0.35, k1_mode=R.K1_CRITICAL, k2_mode=R.K2_QUAT, k2=0.01, t_r=20.0)
    T = 200.0
    tout = np.linspace(0, T, 21)
    cl, Ib, x, xo, uo, st, L = mw_maneuver(lib, smallsat_mw, lyap, T, tout)
    mp = R.MWParams(lyap=lyap, dist=R.DIST_EXACT)

    def f(t, y):
        w, J = omega_of_mw(cl, Ib, y)
        s_ = R.state_complete(cl, Ib, R.LawState(t=t, omega=w, q=y[9:13], delta=cl.delta0.copy(),
                                                 delta_dot=np.zeros(3), h_w=y[6:9]))
        u = np.zeros(9)
        u[6:9] = R.law_mw(cl, mp, s_).g_w
        return R.rigid_rhs(cl, Ib, y, u)
    sol = solve_ivp(f, (0, T), xo[0], method="DOP853", rtol=1e-11, atol=1e-13, t_eval=tout)
    assert np.max(np.abs(sol.y.T - xo)) < 1e-6
    assert L.ncalls == st.nlaw


@pytest.mark.parametrize("inverse,alpha_mode,alpha0,omdot", [
    (R.INV_SDA, R.ALPHA_SIGMA, 0.5, R.OMDOT_RIGID),      # Table 3, Case 3
    (R.INV_SR, R.ALPHA_DET, 0.1, R.OMDOT_GIVEN),         # Case 1 (omega_dot: backward difference)
    (R.INV_SDA, R.ALPHA_SIGMA, 0.1, R.OMDOT_NEGLECT),    # Case 2
])
def test_lyapunov_cmg_maneuver_table3(lib, model_pyramid, inverse, alpha_mode, alpha0, omdot):
    """Sec. 5.4.2 / Table 3: rigid pyramid, k0 = 1, K_delta = 1, delta0 = [-90, 0, 90, 0] deg (a
    singular start), q0 = [.5, .5, .5, .5] -> q_f = [0, 0, 0, 1]; Case 1 SR + eq. 250, Cases 2-3
    SDA + eq. 282 (k_sigma = 10); K1 by eq. 233 (Table 3 gives none).  C plant + law + DP5.
    Bound: after 300 s the attitude error < 1e-5 rad (measured ~3e-7 rad)."""
    sc, nm = model_pyramid
    cl = R.Cluster.from_devices(sc.devices)
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib, sc.hub.mass)
    n = 4
    lyap = R.LyapParams(k0=1.0, k1_mode=R.K1_CRITICAL, q_f=np.array([0.0, 0, 0, 1.0]))
    steer = R.SteerParams(inverse=inverse, alpha_mode=alpha_mode, alpha0=alpha0, k_sigma=10.0, d_mode=R.D_FULL,
                          K_delta=np.ones(n), omdot_mode=omdot)
    cp = CCMGP(lyap=c_lyap(lyap), steer=c_steer(steer))
    L = make_loop(lib, ccl, 1, cp, "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n, x_q=6 + 2 * n,
                  v_omega=0, v_ddot=6, u_gg=6)
    s = make_system(lib, 6 + 2 * n + 4, 6 + n, "cmgrig_rhs", p=p, law="fx_loop_law",
                    ctx=C.cast(C.pointer(L), C.c_void_p))
    d0 = np.array([-90.0, 0, 90, 0]) * D2R
    x0 = nm.state_from(q=[0.5, 0.5, 0.5, 0.5], delta=d0)
    T = 300.0
    tout = np.linspace(0, T, 301)
    rc, x, xo, uo, st = run_dp5(lib, s, x0, 0.0, tout, rtol=1e-8, atol=1e-10)
    assert rc == 0, (rc, st.rc_law, L.rc)
    q = x[-4:]
    err = 2 * math.asin(min(1.0, np.linalg.norm(R.G(lyap.q_f).T @ q)))
    assert abs(q @ lyap.q_f) > 0 and err < 1e-5, err
    # |h| conserved (h_swr = 1.8 x 4 cluster; gimbal torques are internal)
    hn = np.linalg.norm(xo[:, :3], axis=1)
    assert np.max(np.abs(hn - hn[0])) < 1e-7 * max(hn[0], 1.0)
    # the start is singular (Table 3): S33 ~ 0 at delta0
    D = R.cmg_BD(cl, d0, np.zeros(3), R.D_APPROX)[1]
    assert np.linalg.svd(D, compute_uv=False)[2] < 1e-12


@pytest.fixture(scope="module")
def model_cmg_rigid():
    """smallsat_cmg without its appendages (Table 4/6 hub and CMGs)."""
    import tomllib

    from flexmex.derive.model import derive
    from flexmex.derive.spec import spacecraft_from_dict

    raw = tomllib.loads((CONFIGS / "smallsat_cmg.toml").read_text())
    raw.pop("appendages", None)
    raw["name"] = "smallsat_cmg_rigid"
    sc = spacecraft_from_dict(raw, CONFIGS / "smallsat_cmg_rigid.toml")
    return sc, derive(sc).numeric()


SEC614 = {   # Sec. 6.1.4, the four CMG cases (k0 = 0.35, t_r = 20 s); K_delta = 10 assumed (not printed)
    1: dict(inverse=R.INV_EXACT),
    2: dict(inverse=R.INV_SR, alpha_mode=R.ALPHA_DET, alpha0=0.1),
    3: dict(inverse=R.INV_EXACT, spc=R.SPC_ADD, zeta=1.0, omega_n=0.02 * math.pi),
    4: dict(inverse=R.INV_SDA, alpha_mode=R.ALPHA_SIGMA, alpha0=0.5, k_sigma=10.0),
}


def cmg3_run(lib, model, steer_kw, k2_mode, T, nout):
    sc, nm = model
    cl = R.Cluster.from_devices(sc.devices)
    Ib = I_hub(sc)
    ccl = c_cluster(lib, cl)
    p = plant_params(cl, Ib, sc.hub.mass)
    n = 3
    lyap = R.LyapParams(k0=0.35, k1_mode=R.K1_CRITICAL, t_r=20.0, k2_mode=k2_mode, k2=0.1)
    steer = R.SteerParams(d_mode=R.D_FULL, K_delta=np.full(n, 10.0), omdot_mode=R.OMDOT_RIGID, **steer_kw)
    cp = CCMGP(lyap=c_lyap(lyap), steer=c_steer(steer))
    L = make_loop(lib, ccl, 1, cp, "cmgrig_vel", p, nv=6 + n, nu=6 + n, I_body=Ib, x_delta=6 + n, x_q=6 + 2 * n,
                  v_omega=0, v_ddot=6, u_gg=6)
    s = make_system(lib, 6 + 2 * n + 4, 6 + n, "cmgrig_rhs", p=p, law="fx_loop_law",
                    ctx=C.cast(C.pointer(L), C.c_void_p))
    q0 = np.array([0.1423, 0.2645, -0.5291, 0.7936])
    x0 = nm.state_from(q=q0 / np.linalg.norm(q0), delta=np.zeros(3))
    tout = np.linspace(0, T, nout)
    rc, x, xo, uo, st = run_dp5(lib, s, x0, 0.0, tout, rtol=1e-8, atol=1e-10, opts={"max_steps": 400000})
    assert rc == 0, (rc, st.rc_law, L.rc, st.t)
    return cl, nm, x, xo


@pytest.mark.parametrize("case", [1, 2, 3, 4])
def test_lyapunov_cmg_cases_sec_6_1_4_rigid(lib, model_cmg_rigid, case):
    """Sec. 6.1.4's four laws on the rigid small satellite with 3 orthogonal CMGs (Table 6),
    from q0 of eq. 336 (assumed; the section prints none) with delta0 = 0, K_delta = 10 (assumed):
    1 exact inverse, 2 SR + eq. 250, 3 exact inverse + SP weighting (eq. 325, k2~ = 0.1) + the
    eq. 311 correction added (zeta = 1, omega_n = 0.02 pi), 4 SDA + eq. 282.  Bound: attitude error
    < 1e-6 rad after 600 s (measured ~2e-8 rad); |h| conserved; case 3 keeps S33 > 1."""
    cl, nm, x, xo = cmg3_run(lib, model_cmg_rigid, SEC614[case], R.K2_QUAT if case == 3 else R.K2_OFF, 600.0, 61)
    err = 2 * math.asin(min(1.0, np.linalg.norm(x[-3:])))
    assert err < 1e-6, err
    hn = np.linalg.norm(xo[:, :3], axis=1)
    assert np.max(np.abs(hn - hn[0])) < 1e-7 * hn[0]
    if case == 3:
        S3 = [np.linalg.svd(R.cmg_BD(cl, r[9:12], nm.velocities(r)[:3], R.D_APPROX)[1], compute_uv=False)[2]
              for r in xo]
        assert min(S3) > 1.0


def test_spc_project_holds_stationary_platform(lib, model_cmg_rigid):
    """With the eq. 311 correction as a hard constraint (SPC_PROJECT) the cluster stays on the
    stationary-platform surface: |Delta F| (eq. 309) < 1e-8 for 100 s of a Lyapunov maneuver (the
    maneuver itself then cannot finish: that reading removes the torque DOF the law needs)."""
    kw = dict(inverse=R.INV_EXACT, spc=R.SPC_PROJECT, zeta=1.0, omega_n=0.02 * math.pi)
    cl, nm, x, xo = cmg3_run(lib, model_cmg_rigid, kw, R.K2_QUAT, 100.0, 51)
    for r in xo:
        F = R.spc_F(cl, r[9:12])[0]
        dF = F - 0.5 * float(r[:3] @ r[:3]) / 7.2 ** 2
        assert abs(dF) < 1e-8, dF


GENERATED = {
    # name: (family, law parameters, q0, q_f, T, bound on the final attitude error (rad))
    "smallsat_mw": ("mw", dict(), [0.1423, 0.2645, -0.5291, 0.7936], [1.0, 0, 0, 0], 600.0, 1e-4),
    "pyramid4": ("cmg", dict(inverse=R.INV_SDA, alpha_mode=R.ALPHA_SIGMA, alpha0=0.5, k_sigma=10.0, k0=1.0, Kd=1.0,
                             delta0=[-90.0, 0, 90, 0]), [0.5, 0.5, 0.5, 0.5], [0.0, 0, 0, 1], 300.0, 1e-4),
    "smallsat_cmg": ("cmg", dict(inverse=R.INV_SDA, alpha_mode=R.ALPHA_SIGMA, alpha0=0.5, k_sigma=10.0, k0=0.35,
                                 Kd=10.0, t_r=20.0), [0.1423, 0.2645, -0.5291, 0.7936], [1.0, 0, 0, 0], 600.0, 1e-4),
}


@pytest.mark.parametrize("name", sorted(GENERATED))
def test_generated_model_if_present(lib, tmp_path, name):
    """If the emitter has produced generated/<name>, fly the seed's Lyapunov maneuver on it, all in
    C: the generated rhs / velocities (docs/INTERFACES.md ABI), fx_loop_law, fx_dp5.  smallsat_mw:
    Sec. 6.1.3 (eq. 234, k0 = 0.35, eq. 336 -> [1,0,0,0]); pyramid4: Table 3 Case 3 (SDA, eq. 282);
    smallsat_cmg: Sec. 6.1.4 Case 4 (SDA, t_r = 20 s).  The flexible appendages make eq. 213 (and so
    OMDOT_RIGID and the Lyapunov proof) approximate; the bound is on the final attitude error."""
    gdir = ROOT / "generated" / name
    csrc, hdr = gdir / f"{name}.c", gdir / f"{name}.h"
    if not (csrc.exists() and hdr.exists()):
        pytest.skip(f"generated/{name} not generated yet")
    family, kw, q0, qf, T, bound = GENERATED[name]
    up = name.upper()
    text = hdr.read_text()
    macro = {m.group(1): int(m.group(2)) for m in re.finditer(rf"#define\s+{up}_(N\w+)\s+\(?(\d+)", text)}
    nx, nu, npar, nv = macro["NX"], macro["NU"], macro["NP"], macro["NV"]
    nwork = max(macro.get("NWORK", 1), 1)
    so = _compile(tmp_path, [CSRC / "laws.c", CSRC / "integrate.c"], tmp_path / f"lib{name}.so",
                  extra=["-I", str(gdir)], foreign=[csrc])
    G = C.CDLL(str(so))
    for f in ("fx_loop_law", "fx_dp5", "fx_dp5_defaults", "fx_dp5_work_size", "fx_cluster_finalize"):
        getattr(G, f).restype = getattr(lib, f).restype
        getattr(G, f).argtypes = getattr(lib, f).argtypes
    getattr(G, f"{name}_default_params").argtypes = [PD]
    p = np.zeros(npar)
    getattr(G, f"{name}_default_params")(ptr(p))
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    sc = load_spacecraft(CONFIGS / f"{name}.toml")
    m = derive(sc)
    assert (m.numeric().nx, m.numeric().nu, m.numeric().nv) == (nx, nu, nv)
    cl = R.Cluster.from_devices(sc.devices)
    ccl = c_cluster(G, cl)
    Ib = I_hub(sc)
    names_u = [v.name for v in m.inputs]
    lyap = R.LyapParams(k0=kw.get("k0", 0.35), k1_mode=R.K1_CRITICAL, q_f=np.array(qf, float), t_r=kw.get("t_r", 0.0))
    if family == "mw":
        params = CMWP(lyap=c_lyap(lyap), dist=R.DIST_EXACT)
        offs = dict(x_hswa=m.index("h_swa_1"), x_q=m.index("q_0"), v_omega=0, u_gw=names_u.index("g_w_1"))
        fam = 0
    else:
        steer = R.SteerParams(inverse=kw["inverse"], alpha_mode=kw["alpha_mode"], alpha0=kw["alpha0"],
                              k_sigma=kw["k_sigma"], d_mode=R.D_FULL, K_delta=np.full(cl.n, kw["Kd"]),
                              omdot_mode=R.OMDOT_RIGID)
        params = CCMGP(lyap=c_lyap(lyap), steer=c_steer(steer))
        offs = dict(x_delta=m.index("delta_1"), x_q=m.index("q_0"), v_omega=0, v_ddot=6, u_gg=names_u.index("g_g_1"))
        fam = 1
    L = make_loop(G, ccl, fam, params, C.cast(getattr(G, f"{name}_velocities"), C.c_void_p).value, p, nv=nv, nu=nu,
                  I_body=Ib, **offs)
    L._vwork = np.zeros(nwork)
    L.vwork = ptr(L._vwork)
    rwork = np.zeros(nwork)
    s = make_system(G, nx, nu, f"{name}_rhs", p=p, law="fx_loop_law", ctx=C.cast(C.pointer(L), C.c_void_p))
    s.rhs_work = ptr(rwork)
    nm = m.numeric()
    delta0 = np.array(kw["delta0"]) * D2R if "delta0" in kw else None
    x0 = nm.state_from(q=q0, delta=delta0)
    rc, x, xo, _, st = run_dp5(G, s, x0, 0.0, np.array([T]), rtol=1e-7, atol=1e-9, opts={"max_steps": 400000})
    assert rc == 0, (rc, st.rc_law, st.rc_rhs, L.rc, st.t)
    iq = m.index("q_0")
    q = x[iq:iq + 4]
    err = 2 * math.asin(min(1.0, np.linalg.norm(R.G(np.array(qf, float)).T @ q)))
    print(f"{name}: final attitude error {err:.2e} rad after {T} s, {st.naccept} steps, {st.nrhs} rhs")
    assert err < bound, err


def test_numpy_constants_equal_laws_h():
    """runtime/laws_ref.py's mode and kind codes (used by runtime/sim.py to fill the driver's
    slots) are laws.h's #defines, name for name: every FX_<NAME> integer macro with a laws_ref
    twin <NAME> has its value, and every integer code of laws_ref has a macro."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "runtime" / "csrc" / "laws.h").read_text()
    macros = {m.group(1): int(m.group(2)) for m in re.finditer(r"#define\s+FX_(\w+)\s+(-?\d+)\b", text)}
    codes = {k: v for k, v in vars(R).items() if re.fullmatch(r"[A-Z][A-Z0-9_]*", k) and type(v) is int}
    assert len(codes) >= 30
    missing = sorted(set(codes) - set(macros))
    assert not missing, f"laws_ref codes without a laws.h macro: {missing}"
    differ = {k: (codes[k], macros[k]) for k in codes if codes[k] != macros[k]}
    assert not differ, differ
