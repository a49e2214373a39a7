/*
 * flexmex simulation driver: one generated model (FX_NAME) + the control laws (laws.h) + the
 * integrators (integrate.h), run to the end in one call with the samples stored into
 * caller-owned arrays.  Compiled by runtime/model.py together with <name>.c, laws.c and
 * integrate.c, with -DFX_NAME=<name> -DFX_UPPER=<NAME> -DFX_HEADER="<name>.h".
 *
 * The integrated state is the model's x with one extra component, the input work
 * W(t) = int_0^t power(x, u) dt (seed eqs. 105-108: dE/dt = power), integrated by the same
 * stages as x, so that E(t) - E(0) - W(t) measures the integration error alone.
 *
 * The parameters are prepared once per run (<name>_prepare) and every stage calls
 * <name>_rhs_prepared / <name>_velocities_prepared; power (when an input has no conjugate
 * velocity), outputs and energy at the samples take the raw p.  Per stage: the fast path (one
 * rhs per stage, fast_path_ok) with RK4 evaluates law and rhs in one call (drv_law_deriv,
 * fx_system.law_deriv); a run with no law and constant inputs holds u in the integrator and
 * calls aug_rhs_const or aug_rhs_const_vbar (cst_setup: the model's rhs_prepared_vbar, when it
 * has one, gives xdot and the power's velocities in one call); otherwise the law callback
 * drv_law_cb and aug_rhs.
 *
 * The law and its parameters arrive as flat arrays whose slots are the X-macro lists below;
 * the Python side (runtime/sim.py) mirrors them and checks them by name with fx_drv_slots()
 * (sizes with fx_drv_layout()).  fx_drv_law_setup / fx_drv_law_next run the law alone with its
 * memory kept between calls (runtime/sim.py's CVODES loop); fx_drv_eval_law is one fresh call.
 *
 * No allocation: all memory is the caller's.  fx_drv_work_size(run) gives the number of
 * doubles of the work buffer fx_drv_run (run = 1) or the law alone (run = 0) needs.
 */
#include <math.h>
#include <stddef.h>

#include "integrate.h"
#include "laws.h"
#include FX_HEADER

#define FX_CAT_(a, b) a##b
#define FX_CAT(a, b) FX_CAT_(a, b)
#define FX_FN(f) FX_CAT(FX_CAT(FX_NAME, _), f)
#define FX_DIM(d) FX_CAT(FX_CAT(FX_UPPER, _), d)

#define NX FX_DIM(NX)
#define NU FX_DIM(NU)
#define NP FX_DIM(NP)
#define NV FX_DIM(NV)
#define NY FX_DIM(NY)
#define NWORK FX_DIM(NWORK)
#define NPD FX_DIM(NPD)
#define NXA (NX + 1) /* x and the work integral W */

/* ---------------------------------------------------------------- flat layout */
/* The slots are listed once here (X-macros): the enums, and the names and offsets that
 * fx_drv_slots() hands to runtime/sim.py, which checks its own tables against them by name. */
#define FX_IP_SLOTS(X)                                                                              \
    X(FAMILY) X(K1MODE) X(K2MODE) X(DIST) X(INVERSE) X(ALPHAMODE) X(DMODE) X(OMDOT) X(SPC) X(OLKIND) \
    X(X_HSWA) X(X_DELTA) X(X_Q) X(V_OMEGA) X(V_DDOT) X(U_GG) X(U_GW) X(HOLD) X(POWER) X(FAST)     \
    X(SCHED_N) X(SCHED_INTERP) X(SERVO_N)
#define FX_IP_ENUM(n) IP_##n,
enum { FX_IP_SLOTS(FX_IP_ENUM) IP_N };
/* ip[IP_N + i], i < NU: the velocity conjugate to input i (power = sum u_i vbar_k), -1: none;
 * ip[IP_N + NU + i], i < NU: the state whose derivative input i adds to (xdot = f(x) + B u), -1: none;
 * ip[IP_N + 2 NU + k], k < NV: where velocity k is read from rhs(x, 0): >= 0 the xdot index
 * (delta_dot = d delta/dt, mu = d nu/dt), -2 omega (from q_dot = 1/2 G(q) omega), -3 omega_swr
 * (seed eq. 10: omega_swr = h_swa / I_sw - a_s . omega), -1 not recoverable (v). */
#define VSRC_OMEGA (-2)
#define VSRC_OMEGA_SWR (-3)
/* dp: (name, length); each slot starts where the previous one ends */
#define FX_DP_SLOTS(X)                                                                              \
    X(K0, 1) X(K1, 9) X(QF, 4) X(OMF, 3) X(OMFD, 3) X(K2, 1) X(LHSQ, 1) X(TR, 1) X(TSTART, 1)         \
    X(ALPHA0, 1) X(KSIGMA, 1) X(ZETA, 1) X(OMN, 1) X(SHSQ, 1) X(TMAN, 1) X(OLTR, 1) X(OLTSTART, 1)  \
    X(H0, 3) X(HF, 3) X(THETA, 1) X(LR, 3) X(KDELTA, FX_NMAX) X(DELTA0, FX_NMAX) X(DELTAF, FX_NMAX) X(TMAX, 1)
#define FX_DP_ENUM(n, len) DP_##n, DP_##n##_END_ = DP_##n + (len) - 1,
enum { FX_DP_SLOTS(FX_DP_ENUM) DP_N };
/* The open-loop input table (laws.h fx_sched), added to the law's u: ip[IP_SCHED_N] = m rows
 * (0: none), ip[IP_SCHED_INTERP] = FX_SCHED_HOLD | FX_SCHED_LINEAR; the rows follow the fixed
 * slots, dp[DP_N .. DP_N + m) the times, then dp[DP_N + m ..] the m x NU values.  The table is
 * read in place: dp must stay valid while the run (or the law set up by fx_drv_law_setup) is
 * in use.
 * The servo replay (family FX_FAM_SERVO, internal: runtime/optimize/replay.py): ip[IP_SERVO_N] = ms
 * rows of the optimum's gimbal rates after the input table, dp[DP_N + m (1 + NU) ..] the ms
 * times, then the ms x ng rates (ng gimballed devices, linear between rows); the gains
 * dp[DP_KDELTA + j] by device, the motor torque limit dp[DP_TMAX] (<= 0 or not finite: none). */
#define CL_STRIDE 15     /* kind, a_s0[3], a_g[3], I_sw, I_tw, I_sg, I_gg, I_tg, omega_swr, h_swr, delta0 */
#define AUX_BASE 27      /* l_r[3] hc_dot[3] S[3] U[9] alpha k_sm k2 F dF l_p[3] rc, then dd_des[n] dd[n] */

#define FAM_NONE (-1)
#define FAM_TORQUE 3     /* constant required torque l_r through the CMG steering (Sec. 5.4.1) */
#define FX_FAM_SERVO 4      /* internal: the input table + the gimbal-rate servo of seed eq. 244 (servo_add) */

#define DRV_EABORT (-100)
#define DRV_ESETUP (-101)
#define DRV_EALLOC (-102)   /* work buffer too small */

typedef int (*fx_progress_fn)(double t, long steps);

/* velocities read off rhs(x, 0) (vbar_from_xdot): the slots read off an xdot entry (vr_k <-
 * vr_src), off omega (vw_k <- component vw_m), set to 0 (vz_k), and the free-spin rotors'
 * omega_swr (slot vs_k, device vs_j, x index of delta vs_xd (-1: locked) and of h_swa vs_hs) */
typedef struct {
    int vr_n, vw_n, vz_n, vs_n;
    int vr_k[NV], vr_src[NV], vw_k[NV], vw_m[NV], vz_k[NV];
    int vs_k[FX_NMAX], vs_j[FX_NMAX], vs_xd[FX_NMAX], vs_hs[FX_NMAX];
} drv_vlist;

/* one term u_i vbar_k of the power in the constant-input path (aug_rhs_const) */
typedef struct {
    int u;                          /* the input i */
    int kind;                       /* FX_PW_XDOT, FX_PW_OMEGA, FX_PW_SWR, FX_PW_VBAR */
    int idx;                        /* FX_PW_XDOT: the xdot index; FX_PW_OMEGA: the omega component;
                                       FX_PW_SWR: the x index of delta (-1: a locked gimbal);
                                       FX_PW_VBAR: the velocity slot the rhs hands out */
    int hs;                         /* FX_PW_SWR: the x index of h_swa */
    double rI_sw;                   /* FX_PW_SWR: 1 / the rotor's spin inertia (drv_ctx.rI_sw) */
    const double *as0, *at0;        /* FX_PW_SWR: a_s0, a_t0 (gimballed) or a_s at delta0 (locked), in the context */
} fx_pw;

typedef struct {
    fx_cluster cl;
    fx_mw_params mw;
    fx_cmg_params cmg;
    fx_ol_params ol;
    fx_steer_params steer;
    double l_r[3];
    double omega_f[3];
    int family;
    fx_sched sched;                 /* the open-loop input table (sched.m = 0: none) */
    double t_step;                  /* start of the integrator step being evaluated (fx_system.t_step) */
    int power_conj;                 /* 1: power = u . vbar(conjugate) with the law's vbar */
    int pmap[NU > 0 ? NU : 1];
    /* fast path: one rhs per stage.  The law's velocities are read off rhs(x, 0) (the
     * kinematic rows do not depend on u) and xdot = rhs(x, 0) + B u (the inputs enter the
     * momentum rows additively, derive/model.py); both are verified at set-up. */
    int fast;
    int bmap[NU > 0 ? NU : 1];
    int fast_in[NU > 0 ? NU : 1];   /* 1: input i adds to a state (bmap) and its power is u . vbar (pmap, vsrc) */
    double u0[NU > 0 ? NU : 1];     /* zeros: the input of rhs(x, 0) */
    int vsrc[NV];
    /* vsrc sorted out once (setup, vbar_lists): every recoverable velocity (vl_all), and only
     * those the fused fast path reads (vl_lean: the law's omega and delta_dot, the power's
     * velocities of the inputs the law or the table can set, lu_idx) */
    drv_vlist vl_all, vl_lean;
    /* the inputs that can be non-zero after law_eval (ascending): those the law writes (u_gg,
     * u_gw of the devices; the law zeroes the rest) or, with an input table, all */
    int lu_n;
    int lu_idx[NU > 0 ? NU : 1];
    /* the x entries the laws read (fill_state, fx_loop_law_cached: q, delta, h_swa), for law_x_fast */
    int lx_n;
    int lx_idx[2 * FX_NMAX];
    double xd0[NX];                 /* rhs(vx, 0) */
    int xd_valid;
    double as_lock[FX_NMAX][3];     /* a_s of the locked (MW) gimbals, set up once */
    double rI_sw[FX_NMAX];          /* 1 / I_sw per device, set up once (vbar_from_xdot multiplies) */
    int swr_slot[FX_NMAX];          /* velocity slot of omega_swr of the s-th free-spin device */
    /* constant inputs and no law (fx_drv_run: FAM_NONE, a one-row input table, the fast path's
     * facts verified): u = ucst throughout, the integrator holds it (fx_system.u_const), each
     * stage is rhs(x, u) and the power sum_i u_i vbar_k over the inputs that are not 0, with
     * only those velocities read off xdot (see aug_rhs_const) */
    int cst;
    double ucst[NU > 0 ? NU : 1];
    int npw;                        /* power terms u_i vbar_k, in input order */
    fx_pw pw[NU > 0 ? NU : 1];
    int pw_w;                       /* 1: some term needs omega */
    int cst_vbar;                   /* 1: each stage calls NAME_rhs_prepared_vbar ((ucst, pd) checked
                                       once by NAME_rhs_vbar_check), else NAME_rhs_prepared */
    int pw_vbar;                    /* 1: every term is FX_PW_VBAR (aug_rhs_const_vbar): P = sum_k pw_uv[k] vb[pw_k[k]] */
    double pw_uv[NU > 0 ? NU : 1];  /* ... the input values (ucst), in input order */
    int pw_k[NU > 0 ? NU : 1];      /* ... and the velocity slots */
    fx_loop loop;
    fx_loop_cache lcache;           /* the law's run constants (zeroed with the context) */
    double vbar[NV];
    double vx[NX];                  /* the state vbar belongs to */
    double xl[NX];                  /* the state as the law sees it (q normalised) */
    int v_valid;                    /* vbar = velocities(vx) exactly (not a fast-path reconstruction) */
    double vwork[NWORK > 0 ? NWORK : 1];
    /* the prepared parameters of p (FX_NAME_prepare, once per run): every rhs and velocities
     * evaluation of the run goes through the _prepared functions (p is constant in a run) */
    double pd[NPD > 0 ? NPD : 1];
    /* the servo replay (FX_FAM_SERVO, servo_add): the optimum's gimbal rates (nu = ng, linear), the
     * gains by gimbal, the torque limit, the F (non-gimbal) velocity slots, Phi and the Cholesky
     * factor of its F block (fixed NV^2 buffers), and the run's counters */
    fx_sched servo;
    int ng, nf;
    int sv_dev[FX_NMAX];            /* the device of the g-th gimbal */
    int sv_F[NV];
    double sv_K[FX_NMAX];
    double sv_tmax;                 /* > 0: the clip */
    double sv_p[NP > 0 ? NP : 1];   /* the raw parameters (FX_NAME_phi takes p) */
    double sv_P[NV * NV], sv_L[NV * NV], sv_b[NV];
    double sv_stages, sv_steps, sv_first, sv_tlast, sv_peak, sv_peak_dem, sv_evals;
} drv_ctx;

/* the rhs work buffer handed to the integrator: the model's work and a back pointer */
typedef struct {
    double mwork[NWORK > 0 ? NWORK : 1];
    drv_ctx *c;
} drv_work;

/* doubles needed to hold n bytes */
#define FX_NDBL(n) ((long)(((n) + sizeof(double) - 1) / sizeof(double)))
#define CTX_D FX_NDBL(sizeof(drv_ctx))
#define DWORK_D FX_NDBL(sizeof(drv_work))
#define YWORK_D ((long)(NWORK > 0 ? NWORK : 1))

static long int_work_size(void)
{
    size_t a = fx_rk4_work_size(NXA, NU), b = fx_dp5_work_size(NXA, NU);
    return (long)(a > b ? a : b);
}

/* doubles of caller-owned work: fx_drv_run (run != 0) or fx_drv_eval_law (run == 0) */
long fx_drv_work_size(int run)
{
    return run ? 2 * CTX_D + DWORK_D + YWORK_D + int_work_size() : CTX_D;
}

static void zero_bytes(void *dst, size_t n)
{
    unsigned char *d = (unsigned char *)dst;
    size_t i;
    for (i = 0; i < n; ++i)
        d[i] = 0;
}

static void copy_x(double *dst, const double *src)
{
    int i;
    for (i = 0; i < NX; ++i)
        dst[i] = src[i];
}

static int same_x(const double *a, const double *b)
{
    int i;
    for (i = 0; i < NX; ++i)
        if (!(a[i] == b[i]))
            return 0;
    return 1;
}

void fx_info(int *dims)
{
    dims[0] = NX;
    dims[1] = NU;
    dims[2] = NP;
    dims[3] = NV;
    dims[4] = NY;
    dims[5] = NWORK;
}

#define FX_IP_NAME(n) #n " "
#define FX_DP_NAME(n, len) #n " "
#define FX_DP_OFF(n, len) DP_##n,
static const int dp_offsets[] = {FX_DP_SLOTS(FX_DP_OFF) DP_N};

/* The slot tables: table 0 the ip names in order (offset = position), table 1 the dp names,
 * whose offsets go to off[] (one per name, then DP_N) if off holds noff >= that many ints;
 * *count (may be 0) receives that number.  Returns 0 for an unknown table. */
const char *fx_drv_slots(int table, int *off, int noff, int *count)
{
    const int n = (int)(sizeof dp_offsets / sizeof dp_offsets[0]);
    if (count)
        *count = table == 0 ? IP_N : n;
    if (table == 0)
        return FX_IP_SLOTS(FX_IP_NAME);
    if (table != 1)
        return 0;
    if (off && noff >= n) {
        int i;
        for (i = 0; i < n; ++i)
            off[i] = dp_offsets[i];
    }
    return FX_DP_SLOTS(FX_DP_NAME);
}

void fx_drv_layout(int *v)
{
    v[0] = IP_N;
    v[1] = DP_N;
    v[2] = CL_STRIDE;
    v[3] = AUX_BASE;
    v[4] = FX_NMAX;
    v[5] = NXA;
}

/* omega = 2 G(q)^T q_dot / |q|^2 (G of seed eq. 62), one division for the three, as both
 * readers of the kinematic rows use it (vbar_from_xdot, aug_rhs_const).  Every term is added with
 * its sign on the factor ((-a) * b: the same value as a - b * c's), so that no two lanes gcc
 * pairs subtract in one and add in the other: GCC 12 contracts such a pair into an FMSUBADD
 * under -march=native even with -ffp-contract=off (tests/test_native_isa.py). */
static inline void omega_from_qdot(const double *q, const double *qd, double w[3])
{
    const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
    const double d0 = qd[0], d1 = qd[1], d2 = qd[2], d3 = qd[3];
    const double m1 = -q1, m2 = -q2, m3 = -q3;
    const double s2 = 2.0 / (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
    w[0] = s2 * (m1 * d0 + q0 * d1 + q3 * d2 + m2 * d3);
    w[1] = s2 * (m2 * d0 + m3 * d1 + q0 * d2 + q1 * d3);
    w[2] = s2 * (m3 * d0 + q2 * d1 + m1 * d2 + q0 * d3);
}

/* vbar from xdot0 = rhs(x, 0) (see vsrc, sorted out by vbar_lists); entries that cannot be
 * recovered are set to 0 */
static void vbar_from_xdot(const drv_ctx *c, const drv_vlist *L, const double *x, const double *xd, double *vb)
{
    const int xq = c->loop.x_q;
    double w[3];
    int k;
    if (xq >= 0) {
        omega_from_qdot(x + xq, xd + xq, w);
    } else {
        w[0] = w[1] = w[2] = 0.0;
    }
    for (k = 0; k < L->vr_n; ++k)
        vb[L->vr_k[k]] = xd[L->vr_src[k]];
    for (k = 0; k < L->vw_n; ++k)
        vb[L->vw_k[k]] = w[L->vw_m[k]];
    for (k = 0; k < L->vz_n; ++k)
        vb[L->vz_k[k]] = 0.0;
    /* omega_swr of the free-spin devices (seed eq. 10) */
    for (k = 0; k < L->vs_n; ++k) {
        const int j = L->vs_j[k];
        double as_w = 0.0;
        int m;
        if (L->vs_xd[k] >= 0) {
            double d = x[L->vs_xd[k]], cs = cos(d), sn = sin(d);
            for (m = 0; m < 3; ++m)
                as_w += (cs * c->cl.a_s0[j][m] - sn * c->cl.a_t0[j][m]) * w[m];
        } else {
            for (m = 0; m < 3; ++m)
                as_w += c->as_lock[j][m] * w[m];
        }
        vb[L->vs_k[k]] = x[L->vs_hs[k]] * c->rI_sw[j] - as_w;
    }
}

/* vsrc sorted into the lists vbar_from_xdot reads (all, and the lean ones: need[k] != 0), the
 * x entries the laws read (law_x_fast) and the inputs the law can set (lu_idx), once per
 * set-up; the same entries, values and order of operations as reading vsrc at every call */
static void vbar_list(const drv_ctx *c, const int *need, drv_vlist *L)
{
    int k, i = 0, j, s = 0, g = 0;
    L->vr_n = L->vw_n = L->vz_n = L->vs_n = 0;
    for (k = 0; k < NV; ++k) {
        int m = 0;
        if (c->vsrc[k] == VSRC_OMEGA)
            m = i < 3 ? i++ : 2;
        if (need && !need[k])
            continue;
        if (c->vsrc[k] >= 0) {
            L->vr_k[L->vr_n] = k;
            L->vr_src[L->vr_n++] = c->vsrc[k];
        } else if (c->vsrc[k] == VSRC_OMEGA) {
            L->vw_k[L->vw_n] = k;
            L->vw_m[L->vw_n++] = m;
        } else {
            L->vz_k[L->vz_n++] = k;    /* -1, and omega_swr until the rotor pass below */
        }
    }
    for (j = 0; j < c->cl.n; ++j) {
        int gim = (c->cl.kind[j] == FX_KIND_CMG || c->cl.kind[j] == FX_KIND_GMW);
        int spin = (c->cl.kind[j] == FX_KIND_MW || c->cl.kind[j] == FX_KIND_GMW);
        if (spin) {
            if (c->swr_slot[s] >= 0 && (!need || need[c->swr_slot[s]])) {
                L->vs_k[L->vs_n] = c->swr_slot[s];
                L->vs_j[L->vs_n] = j;
                L->vs_xd[L->vs_n] = gim ? c->loop.x_delta + g : -1;
                L->vs_hs[L->vs_n++] = c->loop.x_hswa + s;
            }
            ++s;
        }
        g += gim;
    }
}

static void vbar_lists(drv_ctx *c)
{
    int need[NV], k, i, j, s = 0, g = 0, law_u[NU > 0 ? NU : 1];
    c->lx_n = 0;
    for (i = 0; i < NU; ++i)
        law_u[i] = c->sched.m > 0;
    for (j = 0; j < c->cl.n; ++j) {
        int gim = (c->cl.kind[j] == FX_KIND_CMG || c->cl.kind[j] == FX_KIND_GMW);
        int spin = (c->cl.kind[j] == FX_KIND_MW || c->cl.kind[j] == FX_KIND_GMW);
        if (gim && c->loop.x_delta >= 0)
            c->lx_idx[c->lx_n++] = c->loop.x_delta + g;
        if (spin && c->loop.x_hswa >= 0)
            c->lx_idx[c->lx_n++] = c->loop.x_hswa + s;
        if (gim && c->loop.u_gg >= 0 && c->loop.u_gg + g < NU)
            law_u[c->loop.u_gg + g] = 1;
        if (spin && c->loop.u_gw >= 0 && c->loop.u_gw + s < NU)
            law_u[c->loop.u_gw + s] = 1;
        g += gim;
        s += spin;
    }
    c->lu_n = 0;
    for (i = 0; i < NU; ++i)
        if (law_u[i])
            c->lu_idx[c->lu_n++] = i;
    for (k = 0; k < NV; ++k)
        need[k] = 0;
    if (c->loop.v_omega >= 0)
        for (k = c->loop.v_omega; k < c->loop.v_omega + 3 && k < NV; ++k)
            need[k] = 1;
    if (c->loop.v_ddot >= 0)
        for (k = c->loop.v_ddot; k < c->loop.v_ddot + g && k < NV; ++k)
            need[k] = 1;
    for (i = 0; i < c->lu_n; ++i)
        if (c->pmap[c->lu_idx[i]] >= 0)
            need[c->pmap[c->lu_idx[i]]] = 1;
    vbar_list(c, 0, &c->vl_all);
    vbar_list(c, need, &c->vl_lean);
}

/* the velocities() handed to the law in the fast path: the vbar reconstructed for this x */
static int fake_velocities(const double *x, const double *p, double *vbar, double *work)
{
    const drv_ctx *c = (const drv_ctx *)(const void *)work;
    (void)x;
    (void)p;
    if (vbar != c->vbar) {
        int k;
        for (k = 0; k < NV; ++k)
            vbar[k] = c->vbar[k];
    }
    return 0;
}

/* aug_rhs's general way with power_conj: rhs(x, u) and the power u . vbar over the conjugate
 * pairs from velocities(x) (computed only if an input that is not 0 does work) */
static int aug_rhs_conj(drv_ctx *c, const double *x, const double *u, double *xdot, double *mwork)
{
    double P = 0.0;
    int i, any = 0, rc = FX_FN(rhs_prepared)(x, u, c->pd, xdot, mwork);
    if (rc)
        return rc;
    for (i = 0; i < NU; ++i)
        if (u[i] != 0.0 && c->pmap[i] >= 0)
            any = 1;
    if (!any) {                      /* no input does work: skip the velocities */
        xdot[NX] = 0.0;
        return 0;
    }
    if (!c->v_valid || !same_x(c->vx, x)) {
        rc = FX_FN(velocities_prepared)(x, c->pd, c->vbar, c->vwork);
        if (rc)
            return rc;
        copy_x(c->vx, x);
        c->v_valid = 1;
    }
    for (i = 0; i < NU; ++i)
        if (c->pmap[i] >= 0)
            P += u[i] * c->vbar[c->pmap[i]];
    xdot[NX] = P;
    return 0;
}

/* x' = rhs(x, u), W' = power(x, u).  With power_conj the power is u . vbar over the
 * conjugate pairs (g_e.omega + f_e.v + g_g.delta_dot + g_w.omega_swr, derive/model.py), from
 * the velocities the law has just computed at the same x (else computed here). */
static int aug_rhs(const double *x, const double *u, const double *p, double *xdot, double *work)
{
    drv_work *w = (drv_work *)work;
    drv_ctx *c = w->c;
    double P = 0.0;
    int rc;
    if (c->fast && c->xd_valid && same_x(c->vx, x)) {
        int i, ok = 1;
        for (i = 0; i < NX; ++i)
            xdot[i] = c->xd0[i];
        for (i = 0; i < NU; ++i) {
            if (u[i] == 0.0)
                continue;
            if (!c->fast_in[i] || !isfinite(u[i])) {
                ok = 0;
                break;
            }
            xdot[c->bmap[i]] += u[i];
            P += u[i] * c->vbar[c->pmap[i]];
        }
        if (ok) {
            xdot[NX] = P;
            return 0;
        }
        P = 0.0;                      /* an input the fast path cannot take: the full way */
    }
    if (c->power_conj)
        return aug_rhs_conj(c, x, u, xdot, w->mwork);
    rc = FX_FN(rhs_prepared)(x, u, c->pd, xdot, w->mwork);
    if (rc)
        return rc;
    rc = FX_FN(power)(x, u, p, &P, w->mwork);
    if (rc)
        return rc;
    xdot[NX] = P;
    return 0;
}

#define FX_PW_XDOT 0
#define FX_PW_OMEGA 1
#define FX_PW_SWR 2
#define FX_PW_VBAR 3
/* 1: the model has NAME_rhs_vbar_check / NAME_rhs_prepared_vbar (its header defines NAME_RHS_VBAR;
 * an undefined name is 0 in #if: a model generated before them takes NAME_rhs_prepared) */
#if FX_DIM(RHS_VBAR)
#define DRV_VBAR 1
#else
#define DRV_VBAR 0
#endif

/* x' = rhs(x, u), W' = power(x, u) with u = ucst (the constant-input path, cst_setup): one
 * rhs(x, u) per stage and the power sum_i u_i vbar_k over the inputs that are not 0 (seed eqs.
 * 105-108: dE/dt = power), in input order.  The velocities: those the rhs computes on its way
 * to xdot, handed out by NAME_rhs_prepared_vbar (FX_PW_VBAR: the same solve as xdot's, equal
 * to velocities()' to rounding; per stage only x is checked, (u, pd) were checked once by
 * NAME_rhs_vbar_check); else read off this xdot exactly as vbar_from_xdot reads them off
 * rhs(x, 0) (the kinematic rows do not depend on u, verified by fast_path_ok): delta_dot =
 * d delta/dt, omega = 2 G(q)^T q_dot / |q|^2 (seed eq. 62), omega_swr = h_swa / I_sw -
 * a_s(delta) . omega (seed eq. 10; h_swa times 1/I_sw, set up once, as there), computed only
 * when an input does work on them. */
static int aug_rhs_const(const double *x, const double *u, const double *p, double *xdot, double *work)
{
    drv_work *dw = (drv_work *)work;
    const drv_ctx *c = dw->c;
    const int npw = c->npw;
    double P = 0.0, w[3] = {0.0, 0.0, 0.0};
    int rc, k;
#if DRV_VBAR
    double vb[NV];
    (void)p;
    rc = c->cst_vbar ? FX_FN(rhs_prepared_vbar)(x, u, c->pd, xdot, vb)
                     : FX_FN(rhs_prepared)(x, u, c->pd, xdot, dw->mwork);
#else
    (void)p;
    rc = FX_FN(rhs_prepared)(x, u, c->pd, xdot, dw->mwork);
#endif
    if (rc)
        return rc;
    if (c->pw_w)
        omega_from_qdot(x + c->loop.x_q, xdot + c->loop.x_q, w);
    for (k = 0; k < npw; ++k) {
        const fx_pw *t = &c->pw[k];
        double v;
#if DRV_VBAR
        if (t->kind == FX_PW_VBAR) {
            P += u[t->u] * vb[t->idx];
            continue;
        }
#endif
        if (t->kind == FX_PW_XDOT) {
            v = xdot[t->idx];
        } else if (t->kind == FX_PW_OMEGA) {
            v = w[t->idx];
        } else {
            double as_w;
            if (t->idx >= 0) {
                const double d = x[t->idx], cs = cos(d), sn = sin(d);
                as_w = (cs * t->as0[0] - sn * t->at0[0]) * w[0];
                as_w += (cs * t->as0[1] - sn * t->at0[1]) * w[1];
                as_w += (cs * t->as0[2] - sn * t->at0[2]) * w[2];
            } else {
                as_w = t->as0[0] * w[0];
                as_w += t->as0[1] * w[1];
                as_w += t->as0[2] * w[2];
            }
            v = x[t->hs] * t->rI_sw - as_w;
        }
        P += u[t->u] * v;
    }
    xdot[NX] = P;
    return 0;
}

#if DRV_VBAR
/* aug_rhs_const when every power term is a velocity the rhs hands out (c->pw_vbar): the same
 * calls, products and sums, without the general loop's dispatch */
static int aug_rhs_const_vbar(const double *x, const double *u, const double *p, double *xdot, double *work)
{
    const drv_ctx *c = ((drv_work *)work)->c;
    const int npw = c->npw;
    double vb[NV], P = 0.0;
    int k, rc;
    (void)p;
    rc = FX_FN(rhs_prepared_vbar)(x, u, c->pd, xdot, vb);
    if (rc)
        return rc;
    for (k = 0; k + 4 <= npw; k += 4) {      /* in order: ((P + t0) + t1) + ... */
        P += c->pw_uv[k] * vb[c->pw_k[k]];
        P += c->pw_uv[k + 1] * vb[c->pw_k[k + 1]];
        P += c->pw_uv[k + 2] * vb[c->pw_k[k + 2]];
        P += c->pw_uv[k + 3] * vb[c->pw_k[k + 3]];
    }
    for (; k < npw; ++k)
        P += c->pw_uv[k] * vb[c->pw_k[k]];
    xdot[NX] = P;
    return 0;
}
#endif

/* The constant-input path (aug_rhs_const) for a run with no law and a one-row input table, if the
 * fast path's facts hold (c->fast, checked by fast_path_ok) and every input that is not 0 does
 * work on a velocity that can be read off xdot; else c->cst stays 0 (the law-callback path). */
static void cst_setup(drv_ctx *c)
{
    int i, k, j, s, g, vbar_in[NV];
    c->cst = c->cst_vbar = c->pw_vbar = 0;
    c->npw = c->pw_w = 0;
    if (!c->fast || c->family != FAM_NONE || c->sched.m != 1 || !c->power_conj)
        return;
    for (k = 0; k < NV; ++k)
        vbar_in[k] = 0;
#if DRV_VBAR
    /* (u, pd) as rhs_prepared checks them on every call, once: both are the run's constants */
    c->cst_vbar = FX_FN(rhs_vbar_check)(c->sched.u, c->pd) == 0;
    for (k = 0; c->cst_vbar && k < FX_DIM(RHS_NVBAR); ++k)
        vbar_in[FX_FN(rhs_vbar_slot)[k]] = 1;
#endif
    for (i = 0; i < NU; ++i) {
        double ui = c->sched.u[i];
        int kk, src, n = c->npw;
        c->ucst[i] = ui;
        if (ui == 0.0)
            continue;
        if (!isfinite(ui) || c->pmap[i] < 0)
            return;
        kk = c->pmap[i];
        src = c->vsrc[kk];
        c->pw[n].u = i;
        if (vbar_in[kk] && src != -1) {   /* the rhs hands this velocity out (v, which xdot does
                                             not give, keeps the law-callback path as before) */
            c->pw[n].kind = FX_PW_VBAR;
            c->pw[n].idx = kk;
        } else if (src >= 0) {
            c->pw[n].kind = FX_PW_XDOT;
            c->pw[n].idx = src;
        } else if (src == VSRC_OMEGA) {
            int m = 0;
            for (k = 0; k < kk; ++k)      /* the omega slots in order, as vbar_from_xdot */
                m += c->vsrc[k] == VSRC_OMEGA;
            c->pw[n].kind = FX_PW_OMEGA;
            c->pw[n].idx = m < 3 ? m : 2;
            c->pw_w = 1;
        } else if (src == VSRC_OMEGA_SWR) {
            int found = 0;
            for (j = 0, s = 0, g = 0; j < c->cl.n && !found; ++j) {
                int gim = (c->cl.kind[j] == FX_KIND_CMG || c->cl.kind[j] == FX_KIND_GMW);
                int spin = (c->cl.kind[j] == FX_KIND_MW || c->cl.kind[j] == FX_KIND_GMW);
                if (spin) {
                    if (c->swr_slot[s] == kk) {
                        if (gim && c->loop.x_delta < 0)
                            return;
                        c->pw[n].kind = FX_PW_SWR;
                        c->pw[n].idx = gim ? c->loop.x_delta + g : -1;
                        c->pw[n].hs = c->loop.x_hswa + s;
                        c->pw[n].rI_sw = c->rI_sw[j];
                        c->pw[n].as0 = gim ? c->cl.a_s0[j] : c->as_lock[j];
                        c->pw[n].at0 = c->cl.a_t0[j];
                        found = 1;
                    }
                    ++s;
                }
                g += gim;
            }
            if (!found || c->loop.x_hswa < 0)
                return;
            c->pw_w = 1;
        } else {
            return;                       /* v (f_e's conjugate) is not read off xdot */
        }
        c->npw = n + 1;
    }
    if (c->pw_w && c->loop.x_q < 0)
        return;
    c->cst = 1;
    c->pw_vbar = c->cst_vbar;
    for (k = 0; k < c->npw; ++k) {
        c->pw_uv[k] = c->ucst[c->pw[k].u];
        c->pw_k[k] = c->pw[k].idx;
        if (c->pw[k].kind != FX_PW_VBAR)
            c->pw_vbar = 0;
    }
}

/* The servo replay's set-up (FX_FAM_SERVO): the gimbals (the g-th gimballed device has velocity
 * slot ip[IP_V_DDOT] + g and input ip[IP_U_GG] + g), the other velocity slots F, the gains, the
 * limit, the rate table after the input table, a copy of p; the fast path off (servo_add reads
 * Phi and the exact velocities at every stage). */
static int servo_setup(drv_ctx *c, const double *p, const int *ip, const double *dp)
{
    const int vg = ip[IP_V_DDOT];
    int j, k, g = 0;
    for (j = 0; j < c->cl.n; ++j)
        if (c->cl.kind[j] == FX_KIND_CMG || c->cl.kind[j] == FX_KIND_GMW) {
            c->sv_dev[g] = j;
            c->sv_K[g] = dp[DP_KDELTA + j];
            if (!isfinite(c->sv_K[g]))
                return FX_EARG;
            ++g;
        }
    c->ng = g;
    if (g == 0 || vg < 0 || vg + g > NV || ip[IP_U_GG] < 0 || ip[IP_U_GG] + g > NU || ip[IP_SERVO_N] < 1)
        return FX_EARG;
    for (k = 0, c->nf = 0; k < NV; ++k)
        if (k < vg || k >= vg + g)
            c->sv_F[c->nf++] = k;
    c->sv_tmax = (isfinite(dp[DP_TMAX]) && dp[DP_TMAX] > 0.0) ? dp[DP_TMAX] : 0.0;
    c->servo.m = ip[IP_SERVO_N];
    c->servo.nu = g;
    c->servo.interp = FX_SCHED_LINEAR;
    c->servo.t = dp + DP_N + (long)c->sched.m * (1 + NU);
    c->servo.u = c->servo.t + c->servo.m;
    for (k = 0; k < NP; ++k)
        c->sv_p[k] = p[k];
    c->fast = 0;
    c->sv_stages = c->sv_steps = c->sv_peak = c->sv_peak_dem = c->sv_evals = 0.0;
    c->sv_first = c->sv_tlast = NAN;
    return FX_OK;
}

static int setup(drv_ctx *c, const double *p, const double *I_body, const double *clf, const int *ip,
                 const double *dp)
{
    int j, i, n = (int)clf[0];
    fx_lyap_params ly;
    fx_steer_params *s = &c->steer;
    zero_bytes(c, sizeof(*c));
    if (n < 0 || n > FX_NMAX)
        return FX_EARG;
    c->family = ip[IP_FAMILY];
    c->sched.m = ip[IP_SCHED_N];
    c->sched.nu = NU;
    c->sched.interp = ip[IP_SCHED_INTERP];
    if (c->sched.m < 0 || (c->sched.m > 0 && c->sched.interp != FX_SCHED_HOLD
                           && c->sched.interp != FX_SCHED_LINEAR))
        return FX_EARG;
    if (c->sched.m > 0) {
        c->sched.t = dp + DP_N;
        c->sched.u = dp + DP_N + c->sched.m;
    }
    c->power_conj = ip[IP_POWER] != 0;
    for (i = 0; i < NU; ++i) {
        c->pmap[i] = ip[IP_N + i];
        if (c->pmap[i] < -1 || c->pmap[i] >= NV)
            return FX_EARG;
    }
    c->fast = ip[IP_FAST] != 0;
    for (i = 0; i < NU; ++i) {
        c->bmap[i] = ip[IP_N + NU + i];
        if (c->bmap[i] < -1 || c->bmap[i] >= NX)
            return FX_EARG;
    }
    for (i = 0; i < FX_NMAX; ++i)
        c->swr_slot[i] = -1;
    for (i = 0, j = 0; i < NV; ++i) {
        c->vsrc[i] = ip[IP_N + 2 * NU + i];
        if (c->vsrc[i] < VSRC_OMEGA_SWR || c->vsrc[i] >= NX)
            return FX_EARG;
        if (c->vsrc[i] == VSRC_OMEGA_SWR && j < FX_NMAX)
            c->swr_slot[j++] = i;
    }
    for (i = 0; i < NU; ++i)
        c->fast_in[i] = c->bmap[i] >= 0 && c->pmap[i] >= 0 && c->vsrc[c->pmap[i]] != -1;
    c->cl.n = n;
    for (j = 0; j < n; ++j) {
        const double *d = clf + 1 + CL_STRIDE * j;
        c->cl.kind[j] = (int)d[0];
        for (i = 0; i < 3; ++i) {
            c->cl.a_s0[j][i] = d[1 + i];
            c->cl.a_g[j][i] = d[4 + i];
        }
        c->cl.I_sw[j] = d[7];
        c->cl.I_tw[j] = d[8];
        c->cl.I_sg[j] = d[9];
        c->cl.I_gg[j] = d[10];
        c->cl.I_tg[j] = d[11];
        c->cl.omega_swr[j] = d[12];
        c->cl.h_swr[j] = d[13];
        c->cl.delta0[j] = d[14];
    }
    if (n > 0) {
        int rc = fx_cluster_finalize(&c->cl);
        if (rc)
            return rc;
        for (j = 0; j < n; ++j) {
            for (i = 0; i < 3; ++i)
                c->as_lock[j][i] = cos(c->cl.delta0[j]) * c->cl.a_s0[j][i] - sin(c->cl.delta0[j]) * c->cl.a_t0[j][i];
            c->rI_sw[j] = 1.0 / c->cl.I_sw[j];
        }
    } else if (c->family != FAM_NONE) {
        return FX_EKIND;
    }
    zero_bytes(&ly, sizeof(ly));
    ly.k0 = dp[DP_K0];
    ly.k1_mode = ip[IP_K1MODE];
    for (i = 0; i < 9; ++i)
        ly.K1[i] = dp[DP_K1 + i];
    for (i = 0; i < 4; ++i)
        ly.q_f[i] = dp[DP_QF + i];
    for (i = 0; i < 3; ++i) {
        ly.omega_f[i] = dp[DP_OMF + i];
        ly.omega_f_dot[i] = dp[DP_OMFD + i];
        c->omega_f[i] = dp[DP_OMF + i];
    }
    ly.k2_mode = ip[IP_K2MODE];
    ly.k2 = dp[DP_K2];
    ly.h_sq = dp[DP_LHSQ];
    ly.t_r = dp[DP_TR];
    ly.t_start = dp[DP_TSTART];

    s->inverse = ip[IP_INVERSE];
    s->alpha_mode = ip[IP_ALPHAMODE];
    s->alpha0 = dp[DP_ALPHA0];
    s->k_sigma = dp[DP_KSIGMA];
    s->d_mode = ip[IP_DMODE];
    for (j = 0; j < FX_NMAX; ++j)
        s->K_delta[j] = dp[DP_KDELTA + j];
    s->omdot_mode = ip[IP_OMDOT];
    s->spc = ip[IP_SPC];
    s->zeta = dp[DP_ZETA];
    s->omega_n = dp[DP_OMN];
    s->h_sq = dp[DP_SHSQ];

    c->mw.lyap = ly;
    c->mw.dist = ip[IP_DIST];
    c->cmg.lyap = ly;
    c->cmg.steer = *s;
    c->ol.kind = ip[IP_OLKIND];
    c->ol.t_start = dp[DP_OLTSTART];
    c->ol.t_man = dp[DP_TMAN];
    c->ol.t_r = dp[DP_OLTR];
    for (i = 0; i < 3; ++i) {
        c->ol.h_0[i] = dp[DP_H0 + i];
        c->ol.h_final[i] = dp[DP_HF + i];
        c->l_r[i] = dp[DP_LR + i];
    }
    c->ol.theta_spm = dp[DP_THETA];
    for (j = 0; j < FX_NMAX; ++j) {
        c->ol.delta_0[j] = dp[DP_DELTA0 + j];
        c->ol.delta_final[j] = dp[DP_DELTAF + j];
    }
    c->ol.dist = ip[IP_DIST];
    c->ol.steer = *s;

    c->loop.cl = &c->cl;
    switch (c->family) {
    case FX_FAM_MW:
        c->loop.params = &c->mw;
        break;
    case FX_FAM_CMG:
        c->loop.params = &c->cmg;
        break;
    case FX_FAM_OPENLOOP:
        c->loop.params = &c->ol;
        break;
    case FAM_TORQUE:
    case FAM_NONE:
    case FX_FAM_SERVO:
        c->loop.params = 0;
        break;
    default:
        return FX_EARG;
    }
    if (c->family == FX_FAM_SERVO) {
        int rc = servo_setup(c, p, ip, dp);
        if (rc)
            return rc;
    }
    c->loop.family = (c->family >= 0 && c->family <= 2) ? c->family : 0;
    if (FX_FN(prepare)(p, c->pd))
        return FX_EMODEL;
    c->loop.velocities = FX_FN(velocities_prepared);
    c->loop.p = c->pd;
    c->loop.vwork = c->vwork;
    c->loop.vbar = c->vbar;
    c->loop.nu = NU;
    c->loop.x_hswa = ip[IP_X_HSWA];
    c->loop.x_delta = ip[IP_X_DELTA];
    c->loop.x_q = ip[IP_X_Q];
    c->loop.v_omega = ip[IP_V_OMEGA];
    c->loop.v_ddot = ip[IP_V_DDOT];
    c->loop.u_gg = ip[IP_U_GG];
    c->loop.u_gw = ip[IP_U_GW];
    for (i = 0; i < 9; ++i)
        c->loop.I_body[i] = I_body[i];
    vbar_lists(c);
    return FX_OK;
}

/* the law state of (t, x), as fx_loop_law reads it (omega_dot = 0) */
static int fill_state(drv_ctx *c, double t, const double *x)
{
    fx_loop *L = &c->loop;
    fx_law_state *st = &L->st;
    const fx_cluster *cl = &c->cl;
    int j, i, g = 0, s = 0, rc;
    rc = L->velocities(x, L->p, L->vbar, L->vwork);
    if (rc)
        return FX_EMODEL;
    zero_bytes(st, sizeof(*st));
    st->t = t;
    for (i = 0; i < 3; ++i)
        st->omega[i] = L->vbar[L->v_omega + i];
    for (i = 0; i < 4; ++i)
        st->q[i] = (L->x_q >= 0) ? x[L->x_q + i] : (i == 0 ? 1.0 : 0.0);
    for (j = 0; j < cl->n; ++j) {
        int gim = (cl->kind[j] == FX_KIND_CMG || cl->kind[j] == FX_KIND_GMW);
        int spin = (cl->kind[j] == FX_KIND_MW || cl->kind[j] == FX_KIND_GMW);
        if (gim) {
            st->delta[j] = x[L->x_delta + g];
            st->delta_dot[j] = L->vbar[L->v_ddot + g];
        } else {
            st->delta[j] = cl->delta0[j];
        }
        st->h_w[j] = spin ? x[L->x_hswa + s] : 0.0;
        g += gim;
        s += spin;
    }
    return fx_state_complete(cl, L->I_body, st);
}

static void write_u(drv_ctx *c, double *u)
{
    const fx_cluster *cl = &c->cl;
    int j, g = 0, s = 0;
    for (j = 0; j < NU; ++j)
        u[j] = 0.0;
    for (j = 0; j < cl->n; ++j) {
        int gim = (cl->kind[j] == FX_KIND_CMG || cl->kind[j] == FX_KIND_GMW);
        int spin = (cl->kind[j] == FX_KIND_MW || cl->kind[j] == FX_KIND_GMW);
        if (gim && c->loop.u_gg >= 0)
            u[c->loop.u_gg + g] = c->loop.out.g_g[j];
        if (spin && c->loop.u_gw >= 0)
            u[c->loop.u_gw + s] = c->loop.out.g_w[j];
        g += gim;
        s += spin;
    }
}

/* constant required torque through the CMG steering chain (Sec. 5.4.1, Table 2) */
static int torque_law(void *ctx, double t, const double *x, double *u)
{
    drv_ctx *c = (drv_ctx *)ctx;
    int rc = fill_state(c, t, x);
    if (!rc)
        rc = fx_cmg_steer(&c->cl, &c->steer, &c->loop.st, c->omega_f, c->l_r, -1, &c->loop.out);
    c->loop.rc = rc;
    c->loop.ncalls++;
    if (rc) {
        int j;
        for (j = 0; j < NU; ++j)
            u[j] = 0.0;
        return rc;
    }
    for (rc = 0; rc < 3; ++rc)
        c->loop.out.l_r[rc] = c->l_r[rc];
    write_u(c, u);
    return FX_OK;
}

static int law_eval_family(drv_ctx *c, double t, const double *x, double *u)
{
    int j;
    if (c->family == FAM_NONE || c->family == FX_FAM_SERVO) {
        for (j = 0; j < NU; ++j)
            u[j] = 0.0;
        /* in the fast path the velocities are the reconstruction from rhs(x, 0) (which has
         * just succeeded): fill_state cannot fail and its state is not read, so it is skipped */
        if (c->fast && c->loop.velocities == fake_velocities)
            return FX_OK;
        return fill_state(c, t, x) == FX_EMODEL ? FX_EMODEL : FX_OK;
    }
    if (c->family == FAM_TORQUE)
        return torque_law(c, t, x, u);
    return fx_loop_law_cached(&c->loop, &c->lcache, t, x, u);
}

/* The gimbal-rate servo of seed eq. 244 added to u (= the feed-forward table at t): at the state
 * x (c->vbar = velocities(x), fill_state), with e = K_delta (delta_dot_opt(t) - delta_dot),
 *   g_g += S e,   S = Phi_GG - Phi_GF Phi_FF^-1 Phi_FG,
 * the Schur complement of Phi's F block (the gimbal inertia the motor sees), applied as
 * Phi_GG e - Phi_GF z with Phi_FF z = Phi_FG e solved by a Cholesky factorisation of Phi_FF in the
 * context's fixed buffer (Phi is never inverted); then the motor clip at sv_tmax, counted. */
static int servo_add(drv_ctx *c, double t, const double *x, double *u)
{
    const int ng = c->ng, nf = c->nf, vg = c->loop.v_ddot, ug = c->loop.u_gg;
    const double *P = c->sv_P;
    double *L = c->sv_L, *b = c->sv_b;
    double w[FX_NMAX], e[FX_NMAX], dem = 0.0;
    int g, h, a, k, rc;
    for (g = 0; g < ng; ++g)
        w[g] = 0.0;
    rc = fx_sched_add(&c->servo, t, 1, w);
    if (rc)
        return rc;
    if (FX_FN(phi)(x, c->sv_p, c->sv_P, c->vwork))
        return FX_EMODEL;
    for (g = 0; g < ng; ++g) {
        e[g] = c->sv_K[g] * (w[g] - c->vbar[vg + g]);
        c->loop.out.delta_dot_des[c->sv_dev[g]] = w[g];
    }
    for (a = 0; a < nf; ++a) {                  /* b = Phi_FG e */
        double s = 0.0;
        for (g = 0; g < ng; ++g)
            s += P[c->sv_F[a] * NV + vg + g] * e[g];
        b[a] = s;
    }
    for (a = 0; a < nf; ++a)                    /* Phi_FF = L L^T (row-major, lower) */
        for (h = 0; h <= a; ++h) {
            double s = P[c->sv_F[a] * NV + c->sv_F[h]];
            for (k = 0; k < h; ++k)
                s -= L[a * nf + k] * L[h * nf + k];
            if (a == h) {
                if (!(s > 0.0))
                    return FX_EMODEL;
                L[a * nf + a] = sqrt(s);
            } else {
                L[a * nf + h] = s / L[h * nf + h];
            }
        }
    for (a = 0; a < nf; ++a) {                  /* L y = b */
        double s = b[a];
        for (k = 0; k < a; ++k)
            s -= L[a * nf + k] * b[k];
        b[a] = s / L[a * nf + a];
    }
    for (a = nf - 1; a >= 0; --a) {             /* L^T z = y */
        double s = b[a];
        for (k = a + 1; k < nf; ++k)
            s -= L[k * nf + a] * b[k];
        b[a] = s / L[a * nf + a];
    }
    c->sv_evals += 1.0;
    for (g = 0; g < ng; ++g) {
        double s = 0.0;
        for (h = 0; h < ng; ++h)
            s += P[(vg + g) * NV + vg + h] * e[h];
        for (a = 0; a < nf; ++a)
            s -= P[(vg + g) * NV + c->sv_F[a]] * b[a];
        if (fabs(s) > c->sv_peak)
            c->sv_peak = fabs(s);
        u[ug + g] += s;
        if (fabs(u[ug + g]) > dem)
            dem = fabs(u[ug + g]);
    }
    if (!isfinite(dem))
        return FX_ENONFINITE;
    if (dem > c->sv_peak_dem)
        c->sv_peak_dem = dem;
    if (c->sv_tmax > 0.0 && dem > c->sv_tmax) {  /* the motor saturates: clipped, counted */
        const double lim = c->sv_tmax;
        c->sv_stages += 1.0;
        if (!(c->sv_tlast == c->t_step)) {
            c->sv_steps += 1.0;
            c->sv_tlast = c->t_step;
        }
        if (isnan(c->sv_first))
            c->sv_first = c->t_step;
        for (g = 0; g < ng; ++g)
            u[ug + g] = u[ug + g] > lim ? lim : (u[ug + g] < -lim ? -lim : u[ug + g]);
    }
    return FX_OK;
}

/* u = the law's inputs + the open-loop input table at t: at a breakpoint of a held table the
 * value after it at the step's start (t == t_step) and the value before it inside the step */
static int law_eval(drv_ctx *c, double t, const double *x, double *u)
{
    int rc = law_eval_family(c, t, x, u);
    if (rc == FX_OK && c->sched.m > 0)
        rc = fx_sched_add(&c->sched, t, t > c->t_step ? -1 : 1, u);
    if (rc == FX_OK && c->family == FX_FAM_SERVO)
        rc = servo_add(c, t, x, u);
    return rc;
}

/* law internals of the last evaluation into aux (naux = AUX_BASE + 2 n) */
static void write_aux(drv_ctx *c, int rc, double *aux, int naux)
{
    const fx_law_out *o = &c->loop.out;
    const fx_law_state *st = &c->loop.st;
    const fx_cluster *cl = &c->cl;
    int i, j, n = cl->n, cmg = n > 0;
    double D[3 * FX_NMAX], w[3];
    for (i = 0; i < naux; ++i)
        aux[i] = 0.0;
    if (naux < AUX_BASE)
        return;
    for (i = 0; i < 3; ++i) {
        aux[i] = o->l_r[i];
        aux[3 + i] = o->hc_dot[i];
        aux[6 + i] = o->S[i];
    }
    for (i = 0; i < 9; ++i)
        aux[9 + i] = o->U[i];
    aux[18] = o->alpha;
    aux[19] = o->k_sm;
    aux[20] = o->k2;
    aux[21] = o->F;
    aux[22] = o->dF;
    aux[26] = (double)rc;
    for (j = 0; j < n; ++j)
        if (cl->kind[j] != FX_KIND_CMG)
            cmg = 0;
    if (cmg) {                                                   /* l_p = D delta_dot (eq. 264) */
        for (i = 0; i < 3; ++i)
            w[i] = st->omega[i] + c->omega_f[i];
        if (fx_cmg_BD(cl, st->delta, w, c->steer.d_mode, 0, D) == FX_OK)
            for (i = 0; i < 3; ++i) {
                double s = 0.0;
                for (j = 0; j < n; ++j)
                    s += D[i * n + j] * st->delta_dot[j];
                aux[23 + i] = s;
            }
    } else {
        for (i = 0; i < 3; ++i)
            aux[23 + i] = o->hc_dot[i];
    }
    for (j = 0; j < n && AUX_BASE + n + j < naux; ++j) {
        aux[AUX_BASE + j] = o->delta_dot_des[j];
        aux[AUX_BASE + n + j] = o->delta_ddot[j];
    }
}

/* The law sees the attitude normalised (|q| = 1: RK4 lets |q| drift by O(dt^4) per step, and
 * e.g. eq. 325's k2 = k2~(1 - q_f.q) must not turn negative); velocities do not depend on q. */
/* xl's quaternion (at xq) = x's, divided by its norm unless that is 0 (shared by law_x and law_x_fast) */
static void law_x_q_unit(double *xl, const double *x, int xq)
{
    int i;
    double n2 = 0.0;
    for (i = 0; i < 4; ++i) {
        xl[xq + i] = x[xq + i];
        n2 += x[xq + i] * x[xq + i];
    }
    if (n2 > 0.0) {
        /* 1 / |q|; for | |q|^2 - 1 | <= 1e-6 (RK4's stages keep q near unit length) by the series
         * 1 - d/2 + 3 d^2/8 in d = |q|^2 - 1 (omitted terms below 4e-19): the same number to
         * rounding (not bits) without the dependent sqrt and division */
        const double d = n2 - 1.0;
        double s = (fabs(d) <= 1e-6) ? 1.0 - d * (0.5 - 0.375 * d) : 1.0 / sqrt(n2);
        for (i = 0; i < 4; ++i)
            xl[xq + i] *= s;
    }
}

static const double *law_x(drv_ctx *c, const double *x)
{
    int xq = c->loop.x_q;
    if (xq < 0)
        return x;
    copy_x(c->xl, x);
    law_x_q_unit(c->xl, x, xq);
    return c->xl;
}

/* law_x for the fast path, where the law's velocities do not come from x (fake_velocities): only
 * the entries the laws read (q, delta, h_swa: lx_idx) are copied, q normalised as law_x does */
static const double *law_x_fast(drv_ctx *c, const double *x)
{
    int i, xq = c->loop.x_q;
    if (xq < 0)
        return x;
    for (i = 0; i < c->lx_n; ++i)
        c->xl[c->lx_idx[i]] = x[c->lx_idx[i]];
    law_x_q_unit(c->xl, x, xq);
    return c->xl;
}

static int drv_law_cb(void *ctx, double t, const double *x, double *u)
{
    drv_ctx *c = (drv_ctx *)ctx;
    int rc;
    if (c->fast) {
        c->xd_valid = c->v_valid = 0;
        rc = FX_FN(rhs_prepared)(x, c->u0, c->pd, c->xd0, c->vwork);
        if (rc)
            return FX_EMODEL;
        vbar_from_xdot(c, &c->vl_all, x, c->xd0, c->vbar);
        copy_x(c->vx, x);
        c->xd_valid = 1;
    }
    /* no law (inputs alone): the law does not read x, no normalised copy is needed */
    rc = law_eval(c, t, (c->family == FAM_NONE && c->fast) ? x : law_x(c, x), u);
    if (rc == FX_OK) {               /* the law's velocities belong to this x */
        if (!c->fast)                /* (the fast path copied x above) */
            copy_x(c->vx, x);
        /* in the fast path c->vbar is the reconstruction from rhs(x, 0), with the
         * unrecoverable entries (v) set to 0: not valid for the power f_e . v */
        c->v_valid = c->fast ? 0 : 1;
    } else {
        c->v_valid = c->xd_valid = 0;
    }
    return rc;
}

/* fx_system.law_deriv of the fast path (RK4): drv_law_cb followed by aug_rhs at the same (t, x)
 * in one call, with the same arithmetic -- rhs(x, 0) straight into xdot, the law's velocities
 * read off it, the law, then xdot += B u and the power u . vbar -- but without the copies of
 * x and of rhs(x, 0) and the same-state test between the two calls. */
static int drv_law_deriv(void *ctx, double t, const double *x, double *u, double *xdot, int *law_failed)
{
    drv_ctx *c = (drv_ctx *)ctx;
    double P = 0.0;
    int rc, k;
    *law_failed = 1;
    c->xd_valid = c->v_valid = 0;     /* xd0 / vx are not filled here */
    rc = FX_FN(rhs_prepared)(x, c->u0, c->pd, xdot, c->vwork);
    if (rc)
        return FX_EMODEL;
    vbar_from_xdot(c, &c->vl_lean, x, xdot, c->vbar);
    rc = law_eval(c, t, c->family == FAM_NONE ? x : law_x_fast(c, x), u);
    if (rc)
        return rc;
    *law_failed = 0;
    for (k = 0; k < c->lu_n; ++k) {
        const int i = c->lu_idx[k];
        if (u[i] == 0.0)
            continue;
        if (!c->fast_in[i] || !isfinite(u[i]))      /* an input the fast path cannot take */
            return aug_rhs_conj(c, x, u, xdot, c->vwork);
        xdot[c->bmap[i]] += u[i];
        P += u[i] * c->vbar[c->pmap[i]];
    }
    xdot[NX] = P;
    return 0;
}

/* Check the two structural facts of the fast path at a few states near x0: rhs(x, u) =
 * rhs(x, 0) + B u, and the velocities read off rhs(x, 0) equal velocities(x).  Returns 1 if
 * they hold (to 1e-9 relative), else 0 (the driver then uses the general path). */
static int fast_path_ok(drv_ctx *c, const double *x0)
{
    double x[NX], xd0[NX], xd1[NX], ut[NU > 0 ? NU : 1], u0[NU > 0 ? NU : 1], vb[NV], vr[NV];
    int trial, i, k;
    for (trial = 0; trial < 3; ++trial) {
        for (i = 0; i < NX; ++i)
            x[i] = x0[i] + (trial ? 1e-2 * (1.0 + fabs(x0[i])) * sin(1.7 * i + 0.9 * trial) : 0.0);
        for (i = 0; i < NU; ++i) {
            u0[i] = 0.0;
            ut[i] = 0.3 + 0.1 * i;
        }
        if (FX_FN(rhs_prepared)(x, u0, c->pd, xd0, c->vwork) || FX_FN(rhs_prepared)(x, ut, c->pd, xd1, c->vwork)
            || FX_FN(velocities_prepared)(x, c->pd, vb, c->vwork))
            return 0;
        for (i = 0; i < NX; ++i) {
            double b = 0.0;
            for (k = 0; k < NU; ++k)
                if (c->bmap[k] == i)
                    b += ut[k];
            if (fabs(xd1[i] - xd0[i] - b) > 1e-9 * (1.0 + fabs(xd1[i]) + fabs(b)))
                return 0;
        }
        vbar_from_xdot(c, &c->vl_all, x, xd0, vr);
        for (k = 0; k < NV; ++k)
            if (c->vsrc[k] != -1 && fabs(vr[k] - vb[k]) > 1e-9 * (1e-6 + fabs(vb[k])))
                return 0;
    }
    return 1;
}

/* One evaluation of the law at (t, x) (x: NX entries): u (NU) and aux (naux).  Returns the
 * law's code (also stored in aux[26]). */
int fx_drv_eval_law(const double *p, const double *I_body, const double *clf, const int *ip, const double *dp,
                    double t, const double *x, double *u, double *aux, int naux, double *work, long nwork)
{
    drv_ctx *c = (drv_ctx *)(void *)work;
    int rc;
    if (!work || nwork < fx_drv_work_size(0))
        return DRV_EALLOC;
    rc = setup(c, p, I_body, clf, ip, dp);
    if (rc)
        return DRV_ESETUP;
    c->t_step = t;
    rc = law_eval(c, t, law_x(c, x), u);
    if (aux)
        write_aux(c, rc, aux, naux);
    return rc;
}

/* The law alone with its memory kept between calls (runtime/sim.py's sampled-data loop around
 * an external integrator, e.g. CVODES through CasADi): fx_drv_law_setup once into work
 * (fx_drv_work_size(0) doubles), then fx_drv_law_next at each control time, in increasing t.
 * The work buffer holds the whole law context: no pointer to the caller's p is kept, but the
 * open-loop input table is read from dp in place (keep dp until the last fx_drv_law_next).
 * Each fx_drv_law_next call is the start of a control interval (held tables: the value from t on). */
int fx_drv_law_setup(const double *p, const double *I_body, const double *clf, const int *ip, const double *dp,
                     double *work, long nwork, int *setup_rc)
{
    drv_ctx *c = (drv_ctx *)(void *)work;
    int rc;
    if (setup_rc)
        *setup_rc = 0;
    if (!work || nwork < fx_drv_work_size(0))
        return DRV_EALLOC;
    rc = setup(c, p, I_body, clf, ip, dp);
    if (rc) {
        if (setup_rc)
            *setup_rc = rc;            /* the law's / model's own code, as stats[9] of fx_drv_run */
        return DRV_ESETUP;
    }
    c->fast = 0;
    return FX_OK;
}

int fx_drv_law_next(double t, const double *x, double *u, double *aux, int naux, double *work)
{
    drv_ctx *c = (drv_ctx *)(void *)work;
    int rc;
    c->t_step = t;
    rc = law_eval(c, t, law_x(c, x), u);
    if (aux)
        write_aux(c, rc, aux, naux);
    return rc;
}

static void add_stats(double *acc, const fx_int_stats *s)
{
    acc[0] += (double)s->nsteps;
    acc[1] += (double)s->naccept;
    acc[2] += (double)s->nreject;
    acc[3] += (double)s->nrhs;
    acc[4] += (double)s->nlaw;
    acc[5] = s->t;
    if (s->rc_rhs)
        acc[6] = (double)s->rc_rhs;
    if (s->rc_law)
        acc[7] = (double)s->rc_law;
}

/*
 * The simulation.  method 0: RK4 with nsteps steps of dt from t0, sampled every 'every' steps
 * (nsteps a multiple of every; rows = nsteps/every + 1); method 1: DP5 at the nt output times
 * tout (tout[0] >= t0), dp5o = [rtol, atol, h0, hmax, hmin, max_steps].
 * Outputs (rows x ...): T (rows), X (NXA: x and W), U (NU), Y (NY), TV (2), AUX (naux).
 * progress(t, steps) is called every progress_every steps (RK4) or output times (DP5); a
 * non-zero return aborts (DRV_EABORT).  stats = [nsteps, naccept, nreject, nrhs, nlaw,
 * t_reached, rc_rhs, rc_law, rows_done, setup_rc, fast_path, stop_row] (12 doubles; stop_row = 1:
 * a run that stopped early left the state it reached in row rows_done of T, X); with the servo
 * family (FX_FAM_SERVO) 18 doubles: then also [clipped_stages, clipped_steps, first_clip_t (NaN:
 * none), peak |g_servo|, peak |g_g| demanded before the clip, servo evaluations].  work: nwork >=
 * fx_drv_work_size(1) doubles (else DRV_EALLOC).
 */
int fx_drv_run(const double *p, const double *I_body, const double *clf, const int *ip, const double *dp,
               int method, double t0, double dt, long nsteps, long every, const double *dp5o,
               const double *tout, long nt, const double *x0,
               double *T, double *X, double *U, double *Y, double *TV, double *AUX, int naux,
               fx_progress_fn progress, long progress_every, double *stats, double *dwork, long ndwork)
{
    drv_ctx *c, *cc;
    drv_work *mwork;
    fx_system sys;
    fx_int_stats st;
    double *work, *ywork, x[NXA];
    size_t nwork;
    long rows = 0, k;
    int rc = 0, i;
    for (i = 0; i < 11; ++i)
        stats[i] = 0.0;
    if (!dwork || ndwork < fx_drv_work_size(1))
        return DRV_EALLOC;
    /* carve the caller's buffer: ctx, ctx copy, model work, sample work, integrator work */
    c = (drv_ctx *)(void *)dwork;
    cc = (drv_ctx *)(void *)(dwork + CTX_D);
    mwork = (drv_work *)(void *)(dwork + 2 * CTX_D);
    ywork = dwork + 2 * CTX_D + DWORK_D;
    work = ywork + YWORK_D;
    nwork = (size_t)int_work_size();
    rc = setup(c, p, I_body, clf, ip, dp);
    if (rc) {
        stats[9] = (double)rc;
        return DRV_ESETUP;
    }
    /* in the integration loop the law's diagnostics (S, U: an SVD) are not needed */
    c->steer.skip_diag = c->cmg.steer.skip_diag = c->ol.steer.skip_diag = 1;
    if (c->fast)
        c->fast = fast_path_ok(c, x0);
    if (c->fast) {
        c->loop.velocities = fake_velocities;
        c->loop.vwork = (double *)(void *)c;
    }
    cst_setup(c);
    stats[10] = c->fast ? 1.0 : 0.0;
    {
        /* mwork: the model's own work buffer for rhs/power, with the back pointer */
        for (i = 0; i < NX; ++i)
            x[i] = x0[i];
        x[NX] = 0.0;
        sys.nx = NXA;
        sys.nu = NU;
        sys.rhs = aug_rhs;
        sys.p = p;
        mwork->c = c;
        c->v_valid = 0;
        sys.rhs_work = (double *)mwork;
        sys.law = (c->family == FAM_NONE && c->sched.m == 0) ? 0 : drv_law_cb;
        sys.law_ctx = c;
        sys.u_const = 0;
        sys.law_deriv = (c->fast && sys.law) ? drv_law_deriv : 0;
        if (c->cst) {                 /* constant inputs, no law: u held by the integrator */
            sys.rhs = aug_rhs_const;
#if DRV_VBAR
            if (c->pw_vbar)
                sys.rhs = aug_rhs_const_vbar;
#endif
            sys.law = 0;
            sys.law_deriv = 0;
            sys.u_const = c->ucst;
        }
        sys.t_step = &c->t_step;
        c->t_step = t0;

        if (method == 0) {
            long chunk, done = 0;
            if (every <= 0 || nsteps < 0 || nsteps % every != 0) {
                rc = FX_INT_EARG;
            } else {
                chunk = progress_every > 0 ? progress_every : nsteps;
                if (chunk < every)
                    chunk = every;
                chunk = (chunk / every) * every;
                if (chunk <= 0)
                    chunk = every;
                if (nsteps == 0) {
                    rc = fx_rk4(&sys, ip[IP_HOLD], t0, dt, 0, x, every, T, X, U, work, nwork, &st);
                    add_stats(stats, &st);
                    rows = rc ? 0 : 1;
                }
                while (done < nsteps) {
                    long n = nsteps - done < chunk ? nsteps - done : chunk;
                    long row0 = done / every;
                    rc = fx_rk4(&sys, ip[IP_HOLD], t0 + (double)done * dt, dt, n, x, every, T + row0,
                                X + (size_t)row0 * NXA, U + (size_t)row0 * NU, work, nwork, &st);
                    add_stats(stats, &st);
                    if (rc) {
                        long ok = st.nsteps;      /* steps completed in this chunk */
                        rows = row0 + ok / every + 1;
                        if (rows > nsteps / every + 1)
                            rows = nsteps / every + 1;
                        break;
                    }
                    done += n;
                    rows = done / every + 1;
                    if (progress && done < nsteps && progress(t0 + (double)done * dt, done)) {
                        rc = DRV_EABORT;
                        break;
                    }
                }
            }
        } else {
            fx_dp5_opts o;
            long chunk, k0 = 0;
            double tcur = t0;
            fx_dp5_defaults(&o);
            o.rtol = dp5o[0];
            o.atol = dp5o[1];
            o.h0 = dp5o[2];
            o.hmax = dp5o[3];
            o.hmin = dp5o[4];
            o.max_steps = (long)dp5o[5];
            chunk = progress_every > 0 ? progress_every : nt;
            while (k0 < nt) {
                long n = nt - k0 < chunk ? nt - k0 : chunk;
                long steps_before = (long)stats[0];
                /* no step crosses a row of the input table: DP5 restarts at each (the jump of a
                 * held table or the kink of a linear one is not inside any step) */
                double tb = c->sched.m > 1 ? fx_sched_next(&c->sched, tcur) : HUGE_VAL;
                double xb[NXA];
                int to_row = 0;
                if (tb < tout[k0 + n - 1]) {
                    long m = 0;
                    while (m < n && tout[k0 + m] <= tb + FX_SCHED_TTOL * (1.0 + fabs(tb)))
                        ++m;
                    if (m == 0)
                        to_row = 1;      /* to the row's time without an output */
                    else
                        n = m;
                }
                if (o.max_steps > 0) {
                    long left = (long)dp5o[5] - steps_before;
                    if (left <= 0) {
                        rc = FX_INT_EMAXSTEPS;
                        break;
                    }
                    o.max_steps = left;
                }
                if (to_row) {
                    rc = fx_dp5(&sys, &o, tcur, x, &tb, 1, xb, 0, work, nwork, &st);
                    add_stats(stats, &st);
                    if (rc)
                        break;
                    tcur = tb;
                    if (st.h_last > 0.0)
                        o.h0 = st.h_last;
                    continue;
                }
                rc = fx_dp5(&sys, &o, tcur, x, tout + k0, n, X + (size_t)k0 * NXA, U + (size_t)k0 * NU,
                            work, nwork, &st);
                add_stats(stats, &st);
                if (rc)
                    break;
                for (k = k0; k < k0 + n; ++k)
                    T[k] = tout[k];
                k0 += n;
                rows = k0;
                tcur = tout[k0 - 1];
                if (st.h_last > 0.0)
                    o.h0 = st.h_last;
                if (progress && k0 < nt && progress(tcur, (long)stats[0])) {
                    rc = DRV_EABORT;
                    break;
                }
            }
        }
    }
    /* outputs, energies and the law internals at the samples (on a copy of the law) */
    {
        double u[NU > 0 ? NU : 1];
        {
            *cc = *c;
            cc->fast = 0;
            cc->steer.skip_diag = cc->cmg.steer.skip_diag = cc->ol.steer.skip_diag = 0;  /* samples: S, U for aux */
            cc->loop.velocities = FX_FN(velocities_prepared);
            cc->loop.p = cc->pd;
            cc->loop.cl = &cc->cl;
            cc->loop.vwork = cc->vwork;
            cc->loop.vbar = cc->vbar;
            switch (cc->family) {
            case FX_FAM_MW:
                cc->loop.params = &cc->mw;
                break;
            case FX_FAM_CMG:
                cc->loop.params = &cc->cmg;
                break;
            case FX_FAM_OPENLOOP:
                cc->loop.params = &cc->ol;
                break;
            default:
                cc->loop.params = 0;
            }
            cc->loop.have_prev = 0;
            cc->lcache.cold = 1;        /* samples: the SVD from scratch, as a single evaluation */
            for (k = 0; k < rows; ++k) {
                const double *xk = X + (size_t)k * NXA;
                int r1 = FX_FN(outputs)(xk, p, Y + (size_t)k * NY, ywork);
                int r2 = FX_FN(energy)(xk, p, TV + 2 * k, ywork);
                int r3;
                cc->t_step = T[k];
                r3 = law_eval(cc, T[k], law_x(cc, xk), u);
                if (r1)
                    for (i = 0; i < NY; ++i)
                        Y[(size_t)k * NY + (size_t)i] = NAN;
                if (r2)
                    TV[2 * k] = TV[2 * k + 1] = NAN;
                if (AUX)
                    write_aux(cc, r3, AUX + (size_t)k * (size_t)naux, naux);
            }
        }
    }
    stats[8] = (double)rows;
    if (c->family == FX_FAM_SERVO) {     /* the servo replay's counters (stats has 18 doubles then) */
        stats[12] = c->sv_stages;
        stats[13] = c->sv_steps;
        stats[14] = c->sv_first;
        stats[15] = c->sv_peak;
        stats[16] = c->sv_peak_dem;
        stats[17] = c->sv_evals;
    }
    /* a run that stopped early: the state it reached (RK4: the start of the failing step; DP5:
     * the last accepted step), at t = stats[5], in the row after the last sample if there is
     * one (stats[11] = 1; outputs, energies and aux of that row are not written) */
    stats[11] = 0.0;
    if (rc != 0 && rc != DRV_EABORT && rows >= 0 && rows < (method == 0 ? (every > 0 ? nsteps / every + 1 : 0) : nt)) {
        for (i = 0; i < NXA; ++i)
            X[(size_t)rows * NXA + (size_t)i] = x[i];
        T[rows] = stats[5];
        stats[11] = 1.0;
    }
    return rc;
}
