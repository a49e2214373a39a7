/*
 * flexmex runtime -- control-law library.  See laws.h for the API and the notation.
 *
 * Seed: K. A. Ford, "Reorientations of Flexible Spacecraft Using Momentum Exchange Devices",
 * AFIT 1997.  Where a printed equation was found wrong (by derivation here, and by
 * derive/check/equations_ch5.py against the first-principles model), the corrected form is
 * implemented and the comment says so:
 *
 *  - eq. 245 (gimbal torque): printed "- ((I_t - I_s) A_s^T w - h_swr * (A_t^T w))", in which
 *    the first term is a momentum, not a torque.  Eq. 87 (h_ga_dot = ((I_t - I_s) A_s^T w -
 *    h_swr) * (A_t^T w) + g_g) with h_ga = I_g (A_g^T w + delta_dot) gives
 *        g_g = I_g dd + I_g A_g^T w_dot - ((I_t - I_s) A_s^T w - h_swr) * (A_t^T w),
 *    the star closing after the bracket.  Implemented (cmg_finish).
 *  - eq. 308 (d/dt of dF/ddelta): both printed terms have wrong signs.  From F =
 *    |A_s 1|^2 / 2:  dF/ddelta = -(A_s 1)^T A_t and its Hessian H = A_t^T A_t - diag(A_s^T A_s 1),
 *    d/dt(dF/ddelta) = delta_dot^T H.  Implemented (fx_spc_F), generalised to unequal rotors.
 *  - eq. 217: the scan's "A_s 0 g_w" is read A_s0 g_w (a reading, not a correction).
 *  - eq. 316: "-1/2 J (w + w_f)" is read -1/2 J_dot (w + w_f) (lost overdot; the term of eq. 232).
 *  - eq. 247: "delta_des" read delta_dot_des (lost overdot).
 * Everything else used here agrees with the derivation: eqs. 29-30, 213, 220, 232-235,
 * 238-244, 248-250, 255-257, 262-263, 267-271, 280-282, 302, 305, 309-311, 315, 325,
 * 331-335, 337, 338.
 */
#include "laws.h"

#include <math.h>

#define FX_TOL_GEOM 1e-9

/* forced inlining of the small helpers and of the SVD bodies (compiled once per cluster size);
 * the closed loop's CMG paths kept out of fx_loop_law_cached (its frame stays that of the wheels) */
#if defined(__GNUC__)
#define FX_SVD_INLINE static inline __attribute__((always_inline))
#define FX_NOINLINE static __attribute__((noinline))
#else
#define FX_SVD_INLINE static inline
#define FX_NOINLINE static
#endif

/* ------------------------------------------------------------------ small helpers */

/* 1 if a[0..n-1] are all finite: a[i] * 0 is (+-)0 for a finite a[i] and NaN for an
 * infinite or NaN one, and a NaN stays in the sum (no branch per entry; no overflow) */
static int finite_n(const double *a, int n)
{
    double z = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        z += a[i] * 0.0;
    return z == 0.0;
}

static void memcpy_d(double *dst, const double *src, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        dst[i] = src[i];
}

static void zero_n(double *a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        a[i] = 0.0;
}

FX_SVD_INLINE double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

FX_SVD_INLINE void cross3(const double *a, const double *b, double *c)
{
    double c0 = a[1] * b[2] - a[2] * b[1];
    double c1 = a[2] * b[0] - a[0] * b[2];
    double c2 = a[0] * b[1] - a[1] * b[0];
    c[0] = c0;
    c[1] = c1;
    c[2] = c2;
}

FX_SVD_INLINE void matvec3(const double *M, const double *x, double *y)
{
    double y0 = M[0] * x[0] + M[1] * x[1] + M[2] * x[2];
    double y1 = M[3] * x[0] + M[4] * x[1] + M[5] * x[2];
    double y2 = M[6] * x[0] + M[7] * x[1] + M[8] * x[2];
    y[0] = y0;
    y[1] = y1;
    y[2] = y2;
}

/* Solve M x = b (3x3) by Gaussian elimination with partial pivoting (LAPACK getrf's pivot
 * choice; the back substitution multiplies by the pivots' reciprocals, as lu3_solve does).
 * Returns FX_ESINGULAR if a pivot is zero or below 1e-300 or the solution is non-finite. */
static int solve3(const double *M, const double *b, double *x)
{
    double a[3][4];
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j)
            a[i][j] = M[3 * i + j];
        a[i][3] = b[i];
    }
    for (k = 0; k < 3; ++k) {
        int piv = k;
        double best = fabs(a[k][k]);
        for (i = k + 1; i < 3; ++i)
            if (fabs(a[i][k]) > best) {
                best = fabs(a[i][k]);
                piv = i;
            }
        if (!(best > 1e-300))
            return FX_ESINGULAR;
        if (piv != k)
            for (j = 0; j < 4; ++j) {
                double t = a[k][j];
                a[k][j] = a[piv][j];
                a[piv][j] = t;
            }
        for (i = k + 1; i < 3; ++i) {
            double f = a[i][k] / a[k][k];
            for (j = k; j < 4; ++j)
                a[i][j] -= f * a[k][j];
        }
    }
    for (i = 2; i >= 0; --i) {
        double s = a[i][3];
        for (j = i + 1; j < 3; ++j)
            s -= a[i][j] * x[j];
        x[i] = s * (1.0 / a[i][i]);   /* by the pivot's reciprocal, as lu3_solve (which has it stored) */
    }
    return finite_n(x, 3) ? FX_OK : FX_ESINGULAR;
}

/* solve3 split in two: lu3_factor records the elimination of M (pivots, multipliers) and
 * lu3_solve replays it on b in solve3's order of operations, so lu3_solve(lu3_factor(M), b)
 * is bit-identical to solve3(M, b) -- for a constant M, factored once per run. */
static void lu3_factor(const double *M, fx_lu3 *lu)
{
    double (*a)[3] = lu->a;
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            a[i][j] = M[3 * i + j];
            lu->f[i][j] = 0.0;
        }
    lu->rc = FX_OK;
    for (k = 0; k < 3; ++k) {
        int piv = k;
        double best = fabs(a[k][k]);
        for (i = k + 1; i < 3; ++i)
            if (fabs(a[i][k]) > best) {
                best = fabs(a[i][k]);
                piv = i;
            }
        lu->piv[k] = piv;
        if (!(best > 1e-300)) {
            lu->rc = FX_ESINGULAR;
            return;
        }
        if (piv != k)
            for (j = 0; j < 3; ++j) {
                double t = a[k][j];
                a[k][j] = a[piv][j];
                a[piv][j] = t;
            }
        for (i = k + 1; i < 3; ++i) {
            double f = a[i][k] / a[k][k];
            lu->f[i][k] = f;
            for (j = k; j < 3; ++j)
                a[i][j] -= f * a[k][j];
        }
    }
    for (k = 0; k < 3; ++k)
        lu->r[k] = 1.0 / a[k][k];   /* the back substitution multiplies: no division per solve */
}

static int lu3_solve(const fx_lu3 *lu, const double *b, double *x)
{
    /* solve3's loops written out (the same operations in the same order) */
    double y0 = b[0], y1 = b[1], y2 = b[2], t, x0, x1, x2;
    if (lu->rc)
        return lu->rc;
    if (lu->piv[0] == 1) {
        t = y0;
        y0 = y1;
        y1 = t;
    } else if (lu->piv[0] == 2) {
        t = y0;
        y0 = y2;
        y2 = t;
    }
    y1 -= lu->f[1][0] * y0;
    y2 -= lu->f[2][0] * y0;
    if (lu->piv[1] == 2) {
        t = y1;
        y1 = y2;
        y2 = t;
    }
    y2 -= lu->f[2][1] * y1;
    x2 = y2 * lu->r[2];
    x1 = (y1 - lu->a[1][2] * x2) * lu->r[1];
    x0 = ((y0 - lu->a[0][1] * x1) - lu->a[0][2] * x2) * lu->r[0];
    x[0] = x0;
    x[1] = x1;
    x[2] = x2;
    return (x0 * 0.0 + x1 * 0.0 + x2 * 0.0 == 0.0) ? FX_OK : FX_ESINGULAR;
}

static double det3(const double *M)
{
    return M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6])
         + M[2] * (M[3] * M[7] - M[4] * M[6]);
}

/* 1 if the 3x3 M is singular to working precision: |det M| <= tol |M|_F^3 (det M = s1 s2 s3 for
 * the singular values; |M|_F >= s1), so that no solve returns rounding noise amplified by 1e16
 * as a finite answer. */
static int singular3(const double *M, double tol)
{
    double f = 0.0;
    int i;
    for (i = 0; i < 9; ++i)
        f += M[i] * M[i];
    f = sqrt(f);
    return !(fabs(det3(M)) > tol * (f * f * f));
}

/* G(q)^T v for v in R^4 (G of eq. 62). */
static void GT_times(const double *qf, const double *v, double *out)
{
    const double f0 = qf[0], f1 = qf[1], f2 = qf[2], f3 = qf[3];
    /* G = [[-f1,-f2,-f3],[f0,-f3,f2],[f3,f0,-f1],[-f2,f1,f0]] */
    out[0] = -f1 * v[0] + f0 * v[1] + f3 * v[2] - f2 * v[3];
    out[1] = -f2 * v[0] - f3 * v[1] + f0 * v[2] + f1 * v[3];
    out[2] = -f3 * v[0] + f2 * v[1] - f1 * v[2] + f0 * v[3];
}

static double I_s_of(const fx_cluster *cl, int j) { return cl->I_sw[j] + cl->I_sg[j]; }
static double I_t_of(const fx_cluster *cl, int j) { return cl->I_tw[j] + cl->I_tg[j]; }
static double I_g_of(const fx_cluster *cl, int j) { return cl->I_gg[j] + cl->I_tw[j]; }

static int cluster_ok(const fx_cluster *cl)
{
    return cl != 0 && cl->n >= 1 && cl->n <= FX_NMAX;
}

static int all_kind(const fx_cluster *cl, int kind)
{
    int j;
    for (j = 0; j < cl->n; ++j)
        if (cl->kind[j] != kind)
            return 0;
    return 1;
}

/* every entry of the law state finite: one sum of the entries times 0 (as finite_n) */
static int state_finite(const fx_cluster *cl, const fx_law_state *st)
{
    const int n = cl->n;
    double z = st->t * 0.0;
    int i;
    for (i = 0; i < 3; ++i)
        z += st->omega[i] * 0.0 + st->h_c[i] * 0.0 + st->omega_dot[i] * 0.0;
    for (i = 0; i < 4; ++i)
        z += st->q[i] * 0.0;
    for (i = 0; i < 9; ++i)
        z += st->J[i] * 0.0;
    for (i = 0; i < n; ++i)
        z += st->delta[i] * 0.0 + st->delta_dot[i] * 0.0 + st->h_w[i] * 0.0;
    return z == 0.0;
}

/* zero the outputs; the per-device arrays up to index nz (FX_NMAX: all; the closed loop passes
 * n once the entries >= n are known to be zero, see fx_loop_cache.out_clean) */
static void out_zero_n(fx_law_out *o, int nz)
{
    zero_n(o->hc_dot, 3);
    zero_n(o->l_r, 3);
    zero_n(o->g_w, nz);
    zero_n(o->g_g, nz);
    zero_n(o->delta_dot_des, nz);
    zero_n(o->delta_ddot, nz);
    zero_n(o->omega_dot, 3);
    o->alpha = 0.0;
    zero_n(o->S, 3);
    zero_n(o->U, 9);
    o->F = 0.0;
    o->dF = 0.0;
    o->k_sm = 0.0;
    o->k2 = 0.0;
}

static void out_zero(fx_law_out *o)
{
    out_zero_n(o, FX_NMAX);
}

static int fail(fx_law_out *o, int rc)
{
    if (o)
        out_zero(o);
    return rc;
}

/* ------------------------------------------------------------------ cluster, axes */

int fx_cluster_finalize(fx_cluster *cl)
{
    int j;
    if (!cluster_ok(cl))
        return FX_EARG;
    for (j = 0; j < cl->n; ++j) {
        const double *s = cl->a_s0[j], *g = cl->a_g[j];
        if (!finite_n(s, 3) || !finite_n(g, 3))
            return FX_ENONFINITE;
        if (fabs(dot3(s, s) - 1.0) > FX_TOL_GEOM || fabs(dot3(g, g) - 1.0) > FX_TOL_GEOM
            || fabs(dot3(s, g)) > FX_TOL_GEOM)
            return FX_EGEOM;
        if (cl->kind[j] != FX_KIND_GMW && cl->kind[j] != FX_KIND_MW && cl->kind[j] != FX_KIND_CMG)
            return FX_EARG;
        cross3(s, g, cl->a_t0[j]);
        if (cl->h_swr[j] == 0.0 && cl->omega_swr[j] != 0.0)
            cl->h_swr[j] = cl->I_sw[j] * cl->omega_swr[j];
        else if (cl->omega_swr[j] == 0.0 && cl->h_swr[j] != 0.0 && cl->I_sw[j] > 0.0)
            cl->omega_swr[j] = cl->h_swr[j] / cl->I_sw[j];
    }
    return FX_OK;
}

/* device j's columns of A_s and A_t (seed eqs. 25-26 / 29-30) from c = cos delta_j, s = sin delta_j */
FX_SVD_INLINE void axes_st_col(const fx_cluster *cl, int j, double c, double s, double *A_s, double *A_t, int n)
{
    const double *s0 = cl->a_s0[j], *t0 = cl->a_t0[j];
    A_s[j] = s0[0] * c - t0[0] * s;
    A_s[n + j] = s0[1] * c - t0[1] * s;
    A_s[2 * n + j] = s0[2] * c - t0[2] * s;
    A_t[j] = t0[0] * c + s0[0] * s;
    A_t[n + j] = t0[1] * c + s0[1] * s;
    A_t[2 * n + j] = t0[2] * c + s0[2] * s;
}

/* eqs. 25-26 / 29-30 into both 3 x n matrices (fx_axes with A_s, A_t given, A_g not) */
FX_SVD_INLINE void axes_st(const fx_cluster *cl, const double *delta, double *A_s, double *A_t)
{
    const int n = cl->n;
    int j;
    for (j = 0; j < n; ++j)
        axes_st_col(cl, j, cos(delta[j]), sin(delta[j]), A_s, A_t, n);
}

/* the angle-sum series of axes_st_warm for one device (|e| <= 5e-2 from the anchor c_a, s_a) */
FX_SVD_INLINE void sc_series(double e, double c_a, double s_a, double *c, double *s)
{
    /* the coefficients as products by constants (1.0 / 6.0 is folded: no division),
     * evaluated Estrin-wise in e^2, e^4, e^6 (shorter dependency chains than Horner's) */
    const double e2 = e * e, e4 = e2 * e2, e6 = e4 * e2;
    const double se = e * ((1.0 - e2 * (1.0 / 6.0)) + e4 * ((1.0 / 120.0) - e2 * (1.0 / 5040.0)));
    const double cm = e2 * (-0.5 + e2 * (1.0 / 24.0)) + e6 * (-(1.0 / 720.0) + e2 * (1.0 / 40320.0));
    const double ns = -s_a;             /* c x + (-s) y: see sym3_rot */
    *c = c_a + (c_a * cm + ns * se);
    *s = s_a + (s_a * cm + c_a * se);
}

/* axes_st in the warm all-CMG loop (K not cold): cos and sin of delta_j from the last libm
 * evaluation (delta_a, cos delta_a, sin delta_a) kept in K while |e| = |delta_j - delta_a| <=
 * 5e-2 (the gimbals move little per RK4 stage), by the angle sum with the series of sin e and
 * cos e - 1 (omitted terms < 6e-18 absolute): libm's cos/sin to rounding (not bits), without
 * the sincos call; the anchor is always a libm value, so no error accumulates.  Otherwise (and
 * for a non-finite delta, which makes the anchor non-finite too) libm's cos/sin, kept as the
 * new anchor. */
FX_SVD_INLINE void axes_st_warm(const fx_cluster *cl, fx_loop_cache *K, const double *delta, double *A_s,
                                double *A_t, const int n)
{
    double cj[FX_NMAX], sj[FX_NMAX], ej[FX_NMAX];
    int j, near = K->have_sc;
    for (j = 0; j < n; ++j) {
        ej[j] = delta[j] - K->sc_delta[j];
        near &= fabs(ej[j]) <= 5e-2;
    }
    if (near) {                         /* every device from its anchor: one branch-free loop */
        for (j = 0; j < n; ++j)
            sc_series(ej[j], K->sc_c[j], K->sc_s[j], &cj[j], &sj[j]);
    } else {                            /* device by device: the series where near, else libm */
        for (j = 0; j < n; ++j) {
            if (K->have_sc && fabs(ej[j]) <= 5e-2) {
                sc_series(ej[j], K->sc_c[j], K->sc_s[j], &cj[j], &sj[j]);
            } else {
                cj[j] = cos(delta[j]);
                sj[j] = sin(delta[j]);
                K->sc_delta[j] = delta[j];
                K->sc_c[j] = cj[j];
                K->sc_s[j] = sj[j];
            }
        }
    }
    for (j = 0; j < n; ++j)
        axes_st_col(cl, j, cj[j], sj[j], A_s, A_t, n);
    K->have_sc = 1;
}

/* eqs. 25-26 / 29-30: a_s = a_s0 cos(delta) - a_t0 sin(delta), a_t = a_t0 cos(delta) + a_s0 sin(delta),
 * written straight into the 3 x n matrices */
void fx_axes(const fx_cluster *cl, const double *delta, double *A_s, double *A_t, double *A_g)
{
    int j, i, n = cl->n;
    for (j = 0; j < n; ++j) {
        const double c = cos(delta[j]), s = sin(delta[j]);
        const double *s0 = cl->a_s0[j], *t0 = cl->a_t0[j];
        if (A_s) {
            A_s[j] = s0[0] * c - t0[0] * s;
            A_s[n + j] = s0[1] * c - t0[1] * s;
            A_s[2 * n + j] = s0[2] * c - t0[2] * s;
        }
        if (A_t) {
            A_t[j] = t0[0] * c + s0[0] * s;
            A_t[n + j] = t0[1] * c + s0[1] * s;
            A_t[2 * n + j] = t0[2] * c + s0[2] * s;
        }
        if (A_g)
            for (i = 0; i < 3; ++i)
                A_g[i * n + j] = cl->a_g[j][i];
    }
}

/* col(M, j) of a 3 x n row-major matrix */
static void col3(const double *M, int n, int j, double *c)
{
    c[0] = M[j];
    c[1] = M[n + j];
    c[2] = M[2 * n + j];
}

/* The gimbal-angle trigonometry of one law evaluation: A_s, A_t (3 x n) at st->delta, computed
 * once (by fx_axes, so bit-identical to a fresh evaluation) and handed to every internal user --
 * state completion, B/D, the torque distribution, eq. 245, eqs. 302-308, J_dot -- instead of
 * each re-evaluating cos/sin.  Internal functions taking "const fx_axes_cache *ax" accept NULL
 * and then compute the axes themselves (the public entry points pass NULL). */

static const fx_axes_cache *axes_get(const fx_cluster *cl, const double *delta, const fx_axes_cache *ax,
                                     fx_axes_cache *local)
{
    if (ax)
        return ax;
    fx_axes(cl, delta, local->A_s, local->A_t, 0);
    return local;
}

/* J += w a b^T; (w a_i) b_k, the product order of w * a[i] * b[k]: bit-identical to it (C99, no
 * contraction), written out so that the twelve calls of a CMG state completion inline */
static inline void add_outer(double *J, double w, const double *a, const double *b)
{
    const double w0 = w * a[0], w1 = w * a[1], w2 = w * a[2];
    J[0] += w0 * b[0];
    J[1] += w0 * b[1];
    J[2] += w0 * b[2];
    J[3] += w1 * b[0];
    J[4] += w1 * b[1];
    J[5] += w1 * b[2];
    J[6] += w2 * b[0];
    J[7] += w2 * b[1];
    J[8] += w2 * b[2];
}

static int state_complete_ax(const fx_cluster *cl, const double I_body[9], fx_law_state *st,
                             const fx_axes_cache *ax)
{
    fx_axes_cache axl;
    double J[9], h_c[3];            /* summed in registers, stored at the end */
    int j, i, n;
    if (!cluster_ok(cl) || !st || !I_body)
        return FX_EARG;
    n = cl->n;
    ax = axes_get(cl, st->delta, ax, &axl);
    for (i = 0; i < 9; ++i)
        J[i] = I_body[i];
    zero_n(h_c, 3);
    for (j = 0; j < cl->n; ++j) {
        double as[3], at[3];
        const double *ag = cl->a_g[j];
        double Is = I_s_of(cl, j), It = I_t_of(cl, j), Ig = I_g_of(cl, j);
        col3(ax->A_s, n, j, as);
        col3(ax->A_t, n, j, at);
        add_outer(J, It, at, at);
        switch (cl->kind[j]) {
        case FX_KIND_MW:       /* eq. 216, h_c = A_s h_swa (eq. 217) */
            add_outer(J, cl->I_sg[j], as, as);
            add_outer(J, Ig, ag, ag);
            for (i = 0; i < 3; ++i)
                h_c[i] += as[i] * st->h_w[j];
            break;
        case FX_KIND_CMG:      /* eq. 219, h_c = A_s h_swr + A_g I_g delta_dot (eq. 90) */
            add_outer(J, Is, as, as);
            add_outer(J, Ig, ag, ag);
            for (i = 0; i < 3; ++i)
                h_c[i] += as[i] * cl->h_swr[j] + ag[i] * Ig * st->delta_dot[j];
            break;
        case FX_KIND_GMW: {    /* eq. 211, h_c = A_s h_swa + A_g h_ga (eq. 212) */
            double hga = Ig * (dot3(ag, st->omega) + st->delta_dot[j]);
            add_outer(J, cl->I_sg[j], as, as);
            for (i = 0; i < 3; ++i)
                h_c[i] += as[i] * st->h_w[j] + ag[i] * hga;
            break;
        }
        default:
            for (i = 0; i < 9; ++i)
                st->J[i] = J[i];
            for (i = 0; i < 3; ++i)
                st->h_c[i] = h_c[i];
            return FX_EKIND;
        }
    }
    for (i = 0; i < 9; ++i)
        st->J[i] = J[i];
    for (i = 0; i < 3; ++i)
        st->h_c[i] = h_c[i];
    return FX_OK;
}

int fx_state_complete(const fx_cluster *cl, const double I_body[9], fx_law_state *st)
{
    return state_complete_ax(cl, I_body, st, 0);
}

static void Jdot_ax(const fx_cluster *cl, const double *delta, const fx_axes_cache *ax,
                    const double *delta_dot, double Jdot[9])
{
    fx_axes_cache axl;
    int j, n = cl->n;
    zero_n(Jdot, 9);
    ax = axes_get(cl, delta, ax, &axl);
    for (j = 0; j < cl->n; ++j) {
        double as[3], at[3], w;
        if (cl->kind[j] == FX_KIND_CMG)
            w = (I_t_of(cl, j) - I_s_of(cl, j)) * delta_dot[j];          /* eq. 240 */
        else if (cl->kind[j] == FX_KIND_GMW)
            w = (I_t_of(cl, j) - cl->I_sg[j]) * delta_dot[j];            /* d/dt of eq. 211 */
        else
            continue;                                                    /* MW: J_dot = 0 */
        col3(ax->A_s, n, j, as);
        col3(ax->A_t, n, j, at);
        add_outer(Jdot, w, as, at);
        add_outer(Jdot, w, at, as);
    }
}

void fx_cluster_Jdot(const fx_cluster *cl, const double *delta, const double *delta_dot, double Jdot[9])
{
    Jdot_ax(cl, delta, 0, delta_dot, Jdot);
}

void fx_quat_dcm(const double q[4], double C[9])
{
    /* eq. 366: C = (q0^2 - e.e) 1 + 2 e e^T - 2 q0 e^x */
    const double q0 = q[0], e1 = q[1], e2 = q[2], e3 = q[3];
    const double s = q0 * q0 - (e1 * e1 + e2 * e2 + e3 * e3);
    C[0] = s + 2 * e1 * e1;
    C[1] = 2 * e1 * e2 + 2 * q0 * e3;
    C[2] = 2 * e1 * e3 - 2 * q0 * e2;
    C[3] = 2 * e2 * e1 - 2 * q0 * e3;
    C[4] = s + 2 * e2 * e2;
    C[5] = 2 * e2 * e3 + 2 * q0 * e1;
    C[6] = 2 * e3 * e1 + 2 * q0 * e2;
    C[7] = 2 * e3 * e2 - 2 * q0 * e1;
    C[8] = s + 2 * e3 * e3;
}

/* ------------------------------------------------------------------ Jacobi eigen / SVD */

/* the Jacobi rotation t = tan(phi) annihilating the off-diagonal term of a symmetric 2x2
 * block [[a, g], [g, b]] with the rotation x_p' = c x_p - s x_q, x_q' = s x_p + c x_q */
static double jacobi_t(double a, double b, double g)
{
    double zeta = (b - a) / (2.0 * g);
    double az = fabs(zeta);
    /* az > 2^27: 1 + zeta^2 rounds to zeta^2, whose sqrt is az exactly, so 0.5 / az is the
     * same number as 1 / (az + sqrt(1 + zeta^2)) (and cannot overflow) */
    double t = (az > 1.5e8) ? 0.5 / az : 1.0 / (az + sqrt(1.0 + zeta * zeta));
    return zeta >= 0.0 ? t : -t;
}

int fx_eig3_sym(const double A[9], double w[3], double V[9])
{
    double a[3][3];
    int i, k, sweep;
    static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
    for (i = 0; i < 3; ++i)
        for (k = 0; k < 3; ++k) {
            a[i][k] = 0.5 * (A[3 * i + k] + A[3 * k + i]);
            V[3 * i + k] = (i == k) ? 1.0 : 0.0;
        }
    for (sweep = 0; sweep < 60; ++sweep) {
        int r, rotated = 0;
        for (r = 0; r < 3; ++r) {
            int p = P[r], q = Q[r];
            double g = a[p][q], t, c, s;
            if (g == 0.0)
                continue;
            if (fabs(a[p][p]) + 1e3 * fabs(g) == fabs(a[p][p])
                && fabs(a[q][q]) + 1e3 * fabs(g) == fabs(a[q][q])) {
                a[p][q] = a[q][p] = 0.0;          /* negligible at machine precision */
                continue;
            }
            rotated = 1;
            t = jacobi_t(a[p][p], a[q][q], g);
            c = 1.0 / sqrt(1.0 + t * t);
            s = c * t;
            for (k = 0; k < 3; ++k) {           /* A J */
                double akp = a[k][p], akq = a[k][q];
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for (k = 0; k < 3; ++k) {           /* J^T (A J) */
                double apk = a[p][k], aqk = a[q][k];
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
            a[p][q] = a[q][p] = 0.0;
            for (k = 0; k < 3; ++k) {           /* V J */
                double vkp = V[3 * k + p], vkq = V[3 * k + q];
                V[3 * k + p] = c * vkp - s * vkq;
                V[3 * k + q] = s * vkp + c * vkq;
            }
        }
        if (!rotated)
            break;
    }
    for (i = 0; i < 3; ++i)
        w[i] = a[i][i];
    /* sort descending */
    for (i = 0; i < 2; ++i) {
        int m = i;
        for (k = i + 1; k < 3; ++k)
            if (w[k] > w[m])
                m = k;
        if (m != i) {
            double t = w[i];
            w[i] = w[m];
            w[m] = t;
            for (k = 0; k < 3; ++k) {
                t = V[3 * k + i];
                V[3 * k + i] = V[3 * k + m];
                V[3 * k + m] = t;
            }
        }
    }
    return sweep;
}

/* U = the columns of U0 orthonormalised by modified Gram-Schmidt; 0 if a column has norm
 * < 0.5 before or after the projections (then U is not written) */
static int orth3(const double U0[9], double U[9])
{
    double c[3][3];
    int k, l, i;
    for (k = 0; k < 3; ++k) {
        double nn;
        for (i = 0; i < 3; ++i)
            c[k][i] = U0[3 * i + k];
        if (!(sqrt(dot3(c[k], c[k])) >= 0.5))
            return 0;
        for (l = 0; l < k; ++l) {
            double d = dot3(c[l], c[k]);
            for (i = 0; i < 3; ++i)
                c[k][i] -= d * c[l][i];
        }
        nn = sqrt(dot3(c[k], c[k]));
        if (!(nn >= 0.5))
            return 0;
        for (i = 0; i < 3; ++i)
            c[k][i] /= nn;
    }
    for (k = 0; k < 3; ++k)
        for (i = 0; i < 3; ++i)
            U[3 * i + k] = c[k][i];
    return 1;
}

int fx_svd3n(const double *D, int N, double U[9], double S[3], double *V_t, double *Bt)
{
    return fx_svd3n_from(D, N, 0, U, S, V_t, Bt);
}

/* The body of fx_svd3n_from for N >= 1 (checked by the caller).  Inlined there once with N a
 * constant for the common cluster sizes (3 and 4 devices: the loops over N unrolled) and once
 * with N variable: the same operations in the same order, so the same bits for every N. */
FX_SVD_INLINE int svd3n_finish(double R[3][FX_NMAX], const int N, double U[9], double S[3], double *V_t,
                               double *Bt, const double *s2in);
FX_SVD_INLINE int svd3n_core(const double *D, const int N, const double U0[9], double U[9], double S[3],
                             double *V_t, double *Bt)
{
    double R[3][FX_NMAX];
    int i, j, k, sweep;
    static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
    if (U0 && orth3(U0, U)) {                  /* R = U^T D */
        for (i = 0; i < 3; ++i)
            for (j = 0; j < N; ++j)
                R[i][j] = U[i] * D[j] + U[3 + i] * D[N + j] + U[6 + i] * D[2 * N + j];
    } else {
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < N; ++j)
                R[i][j] = D[i * N + j];
            for (k = 0; k < 3; ++k)
                U[3 * i + k] = (i == k) ? 1.0 : 0.0;
        }
    }
    /* One-sided Jacobi: rotate the rows of R = U^T D until they are mutually orthogonal.
     * Each rotation is the Jacobi rotation of the 2x2 block of the Gram matrix D D^T. */
    for (sweep = 0; sweep < 60; ++sweep) {
        int r, rotated = 0;
        for (r = 0; r < 3; ++r) {
            int p = P[r], q = Q[r];
            double a = 0.0, b = 0.0, g = 0.0, t, c, s;
            for (j = 0; j < N; ++j) {
                a += R[p][j] * R[p][j];
                b += R[q][j] * R[q][j];
                g += R[p][j] * R[q][j];
            }
            if (g == 0.0 || fabs(g) <= 2.2e-16 * sqrt(a * b))
                continue;
            rotated = 1;
            t = jacobi_t(a, b, g);
            c = 1.0 / sqrt(1.0 + t * t);
            s = c * t;
            for (j = 0; j < N; ++j) {
                double rp = R[p][j], rq = R[q][j];
                R[p][j] = c * rp - s * rq;
                R[q][j] = s * rp + c * rq;
            }
            for (k = 0; k < 3; ++k) {
                double up = U[3 * k + p], uq = U[3 * k + q];
                U[3 * k + p] = c * up - s * uq;
                U[3 * k + q] = s * up + c * uq;
            }
        }
        if (!rotated)
            break;
    }
    return svd3n_finish(R, N, U, S, V_t, Bt, 0);
}

/* The end of the one-sided Jacobi SVDs: S_k = |row k of R|, sorted descending (the rows of R
 * and the columns of U permuted alike), S_k = 0 for k >= N, Bt = R^T, V_t = R^T / S.  s2: the
 * squared row norms when the caller has them (summed in this order), else NULL. */
FX_SVD_INLINE int svd3n_finish(double R[3][FX_NMAX], const int N, double U[9], double S[3], double *V_t,
                               double *Bt, const double *s2in)
{
    int i, j, k;
    for (k = 0; k < 3; ++k) {
        double s2 = 0.0;
        if (s2in)
            s2 = s2in[k];
        else
            for (j = 0; j < N; ++j)
                s2 += R[k][j] * R[k][j];
        S[k] = sqrt(s2);
    }
    /* sort descending, permuting the rows of R and the columns of U */
    for (i = 0; i < 2; ++i) {
        int m = i;
        for (k = i + 1; k < 3; ++k)
            if (S[k] > S[m])
                m = k;
        if (m != i) {
            double t = S[i];
            S[i] = S[m];
            S[m] = t;
            for (j = 0; j < N; ++j) {
                t = R[i][j];
                R[i][j] = R[m][j];
                R[m][j] = t;
            }
            for (k = 0; k < 3; ++k) {
                t = U[3 * k + i];
                U[3 * k + i] = U[3 * k + m];
                U[3 * k + m] = t;
            }
        }
    }
    /* a 3 x N matrix with N < 3 has rank <= N: its 3 - N smallest singular values are 0
     * exactly (the rotations leave rounding-level rows there, which are not singular values) */
    for (k = N; k < 3; ++k) {
        S[k] = 0.0;
        for (j = 0; j < N; ++j)
            R[k][j] = 0.0;
    }
    if (Bt)
        for (j = 0; j < N; ++j) {
            Bt[3 * j] = R[0][j];
            Bt[3 * j + 1] = R[1][j];
            Bt[3 * j + 2] = R[2][j];
        }
    if (V_t)
        for (j = 0; j < N; ++j)
            for (k = 0; k < 3; ++k)
                V_t[3 * j + k] = (S[k] > 0.0) ? R[k][j] / S[k] : 0.0;
    return FX_OK;
}

int fx_svd3n_from(const double *D, int N, const double U0[9], double U[9], double S[3], double *V_t,
                  double *Bt)
{
    if (N < 1 || N > FX_NMAX || !D)
        return FX_EARG;
    if (N == 4)
        return svd3n_core(D, 4, U0, U, S, V_t, Bt);
    if (N == 3)
        return svd3n_core(D, 3, U0, U, S, V_t, Bt);
    return svd3n_core(D, N, U0, U, S, V_t, Bt);
}

/* ------------------------------------------------------------------ SVD started from the Gram matrix */

/* 1 / sqrt(v) for v >= 0.25; for |v - 1| <= 1e-6 (the previous call's U, orthonormal to
 * rounding) by the series 1 - d/2 + 3 d^2/8 in d = v - 1 (omitted terms below 4e-19): the
 * same number to rounding (not bits) without the dependent sqrt and division */
FX_SVD_INLINE double inv_sqrt_near1(double v)
{
    const double d = v - 1.0;
    if (fabs(d) <= 1e-6)
        return 1.0 - d * (0.5 - 0.375 * d);
    return 1.0 / sqrt(v);
}

/* Q = an orthonormal basis from the first two columns of U0: u1 = c1/|c1|, u2 = c2 - (u1.c2) u1
 * normalised, u3 = u1 x u2 (U0's third column and handedness are not kept: the SVD does not
 * depend on them).  0 (Q not written) if |c1| or |u2| before normalisation is < 0.5 or not
 * finite. */
FX_SVD_INLINE int orth3_cross(const double U0[9], double Q[9])
{
    double a[3], b[3], c[3], na, nb, d;
    int i;
    for (i = 0; i < 3; ++i) {
        a[i] = U0[3 * i];
        b[i] = U0[3 * i + 1];
    }
    na = dot3(a, a);
    if (!(na >= 0.25))
        return 0;
    na = inv_sqrt_near1(na);
    for (i = 0; i < 3; ++i)
        a[i] *= na;
    d = dot3(a, b);
    for (i = 0; i < 3; ++i)
        b[i] -= d * a[i];
    nb = dot3(b, b);
    if (!(nb >= 0.25))
        return 0;
    nb = inv_sqrt_near1(nb);
    for (i = 0; i < 3; ++i)
        b[i] *= nb;
    cross3(a, b, c);
    for (i = 0; i < 3; ++i) {
        Q[3 * i] = a[i];
        Q[3 * i + 1] = b[i];
        Q[3 * i + 2] = c[i];
    }
    return 1;
}

/* Q = U0 (1.5 I - 0.5 U0^T U0), one Newton-Schulz (Bjorck) step towards the nearest orthogonal
 * matrix, when U0 is orthonormal to |U0^T U0 - I| <= 1e-8 entrywise (the previous call's U,
 * orthonormal to rounding): Q^T Q - I is then ~ 3/4 E^2 <= 1e-16 for E = U0^T U0 - I, i.e.
 * rounding.  Every entry of Q is an independent short sum, where orth3_cross is one long chain
 * (two normalisations, a projection and a cross product, each waiting for the one before);
 * U0's handedness is kept (the SVD does not depend on it).  0 (Q not written) otherwise. */
FX_SVD_INLINE int orth3_near(const double U0[9], double Q[9])
{
    /* written out (scalars, no loops over a local matrix: GCC keeps those in memory) */
    const double u00 = U0[0], u01 = U0[1], u02 = U0[2], u10 = U0[3], u11 = U0[4], u12 = U0[5];
    const double u20 = U0[6], u21 = U0[7], u22 = U0[8];
    const double e00 = (u00 * u00 + u10 * u10 + u20 * u20) - 1.0;
    const double e11 = (u01 * u01 + u11 * u11 + u21 * u21) - 1.0;
    const double e22 = (u02 * u02 + u12 * u12 + u22 * u22) - 1.0;
    const double e01 = u00 * u01 + u10 * u11 + u20 * u21;
    const double e02 = u00 * u02 + u10 * u12 + u20 * u22;
    const double e12 = u01 * u02 + u11 * u12 + u21 * u22;
    if (!((fabs(e00) <= 1e-8) & (fabs(e11) <= 1e-8) & (fabs(e22) <= 1e-8) & (fabs(e01) <= 1e-8)
          & (fabs(e02) <= 1e-8) & (fabs(e12) <= 1e-8)))         /* false for NaN */
        return 0;
    Q[0] = u00 - 0.5 * ((u00 * e00 + u01 * e01) + u02 * e02);
    Q[1] = u01 - 0.5 * ((u00 * e01 + u01 * e11) + u02 * e12);
    Q[2] = u02 - 0.5 * ((u00 * e02 + u01 * e12) + u02 * e22);
    Q[3] = u10 - 0.5 * ((u10 * e00 + u11 * e01) + u12 * e02);
    Q[4] = u11 - 0.5 * ((u10 * e01 + u11 * e11) + u12 * e12);
    Q[5] = u12 - 0.5 * ((u10 * e02 + u11 * e12) + u12 * e22);
    Q[6] = u20 - 0.5 * ((u20 * e00 + u21 * e01) + u22 * e02);
    Q[7] = u21 - 0.5 * ((u20 * e01 + u21 * e11) + u22 * e12);
    Q[8] = u22 - 0.5 * ((u20 * e02 + u21 * e12) + u22 * e22);
    return 1;
}

/* One Jacobi rotation of the symmetric 3x3 (a_pp, a_qq, a_pq; a_po, a_qo with the third index o)
 * annihilating a_pq, accumulated into the columns p, q of Q (the rotation of fx_eig3_sym), if
 * |a_pq| > 1e-16 (|a_pp| + |a_qq|), i.e. above the rounding of M itself.  Returns 1 if rotated. */
FX_SVD_INLINE int sym3_rot(double *app, double *aqq, double *apq, double *apo, double *aqo, double Q[9],
                           const int p, const int q)
{
    const double g = *apq;
    double t, c, s, ns, x, y;
    int k;
    if (!(fabs(g) > 1e-16 * (fabs(*app) + fabs(*aqq))))
        return 0;
    if (fabs(g) < 4e-3 * fabs(*aqq - *app)) {
        /* a small rotation (the warm start's usual case): with r = g / (a_qq - a_pp),
         * t = 2 r / (1 + sqrt(1 + 4 r^2)) = r (1 - r^2 + 2 r^4 - 5 r^6 + 14 r^8 ...) (Catalan
         * numbers) and c = 1 / sqrt(1 + t^2), s = c t: jacobi_t's t, c, s to rounding (not bits),
         * with one division and no sqrt */
        /* t, c and s = c t each as its own series in x = r^2 (c = sqrt((1 + 1/sqrt(1 + 4x)) / 2)),
         * to x^4 (r2, r4, r8 = x, x^2, x^4), evaluated Estrin-wise so that the three chains run
         * side by side after the division (a shorter dependency chain than t, then c from t^2,
         * then s = c t): omitted terms below 2e-22 relative for |r| < 4e-3, exact binary
         * coefficients */
        const double r = g / (*aqq - *app), r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
        t = r * (((1.0 - r2) + r4 * (2.0 - 5.0 * r2)) + r8 * 14.0);
        c = ((1.0 - 0.5 * r2) + r4 * (1.375 - 4.3125 * r2)) + r8 * 14.3984375;
        s = r * (((1.0 - 1.5 * r2) + r4 * (3.875 - 11.6875 * r2)) + r8 * 37.9609375);
    } else if ((t = jacobi_t(*app, *aqq, g)), fabs(t) < 7.4e-9) {  /* < 2^-27: c = 1, s = t exactly */
        c = 1.0;
        s = t;
    } else {
        c = 1.0 / sqrt(1.0 + t * t);
        s = c * t;
    }
    /* c x - s y written c x + (-s) y (the same number): GCC 12 fuses the vectorised pair
     * (c x - s y, s x + c y) into an FMADDSUB under -march=native even with -ffp-contract=off,
     * which would make the native build differ from the portable one */
    ns = -s;
    *app -= t * g;
    *aqq += t * g;
    *apq = 0.0;
    x = *apo;
    y = *aqo;
    *apo = c * x + ns * y;
    *aqo = s * x + c * y;
    for (k = 0; k < 3; ++k) {
        x = Q[3 * k + p];
        y = Q[3 * k + q];
        Q[3 * k + p] = c * x + ns * y;
        Q[3 * k + q] = s * x + c * y;
    }
    return 1;
}

/* The test of svd3n_core's one-sided rotation: rows of squared norms a, b and inner product g
 * are orthogonal to rounding (no rotation), |g| <= 2.2e-16 sqrt(a b) -- squared, g^2 <=
 * 4.84e-32 a b, without the sqrt's latency where a b is far from under- and overflow (the
 * same decision up to the rounding of the bound; NaN: not quiet, as before) */
FX_SVD_INLINE int row_quiet(double a, double b, double g)
{
    const double ab = a * b;
    if (ab >= 0x1p-900 && ab <= 0x1p900)
        return g * g <= 4.84e-32 * ab;
    return g == 0.0 || fabs(g) <= 2.2e-16 * sqrt(ab);
}

/* A whole sweep of sym3_rot at once when every off-diagonal entry is tiny against its diagonal
 * gap, |a_pq| <= 1e-9 |a_qq - a_pp| (the warm start's last sweep): each rotation is then
 * t = a_pq / (a_qq - a_pp), c = 1, s = t to rounding (t^2 / 2 <= 5e-19), and what one rotation
 * does to the other pairs' entries (a_po -= t a_qo) is at most 1e-18 times the larger of the two
 * gaps involved, so the three rotations are computed side by side from the same entries (three
 * independent divisions instead of a chain of three) and no confirming sweep follows (pairs
 * below sym3_rot's threshold are not rotated, as there).  The sweep leaves a diagonal only to
 * that size: where one eigenvalue dominates the other two (e.g. 1e-8, 2e-8 and 1), an entry of
 * 1e-18 can remain above sym3_rot's threshold 1e-16 (|a_pp| + |a_qq|) -- a rotation of U by
 * about 1e-10 in that plane, far below the Gram method's own error there (eps |M| / gap), and the
 * one-sided sweep that follows (row_quiet / row_rot) corrects it.  Returns 1 if done (or
 * nothing to do: converged), 0 (nothing changed) otherwise. */
FX_SVD_INLINE int sym3_tiny(double *a00, double *a11, double *a22, double *a01, double *a02, double *a12,
                            double Q[9])
{
    const double d01 = *a11 - *a00, d02 = *a22 - *a00, d12 = *a22 - *a11;
    /* sym3_rot's test per pair; a rotated pair has a_pq != 0, hence a_qq - a_pp != 0 */
    const int r01 = fabs(*a01) > 1e-16 * (fabs(*a00) + fabs(*a11));
    const int r02 = fabs(*a02) > 1e-16 * (fabs(*a00) + fabs(*a22));
    const int r12 = fabs(*a12) > 1e-16 * (fabs(*a11) + fabs(*a22));
    double t01, t02, t12, x, y;
    int k;
    if (!(r01 | r02 | r12))
        return 1;                   /* converged: sym3_rot would not rotate either */
    if (!((fabs(*a01) <= 1e-9 * fabs(d01)) & (fabs(*a02) <= 1e-9 * fabs(d02))
          & (fabs(*a12) <= 1e-9 * fabs(d12))))
        return 0;
    t01 = r01 ? *a01 / d01 : 0.0;
    t02 = r02 ? *a02 / d02 : 0.0;
    t12 = r12 ? *a12 / d12 : 0.0;
    *a00 -= t01 * *a01;             /* the diagonal updates in sym3_rot's order */
    *a11 += t01 * *a01;
    *a00 -= t02 * *a02;
    *a22 += t02 * *a02;
    *a11 -= t12 * *a12;
    *a22 += t12 * *a12;
    *a01 = 0.0;
    *a02 = 0.0;
    *a12 = 0.0;
    for (k = 0; k < 3; ++k) {       /* the columns as sym3_rot rotates them, with c = 1, s = t */
        x = Q[3 * k];
        y = Q[3 * k + 1];
        Q[3 * k] = x + (-t01) * y;
        Q[3 * k + 1] = t01 * x + y;
        x = Q[3 * k];
        y = Q[3 * k + 2];
        Q[3 * k] = x + (-t02) * y;
        Q[3 * k + 2] = t02 * x + y;
        x = Q[3 * k + 1];
        y = Q[3 * k + 2];
        Q[3 * k + 1] = x + (-t12) * y;
        Q[3 * k + 2] = t12 * x + y;
    }
    return 1;
}

/* The one-sided Jacobi rotation of svd3n_core for the rows p, q of R (and the columns of U),
 * with its test.  Returns 1 if rotated. */
FX_SVD_INLINE int row_rot(double *Rp, double *Rq, const int N, double U[9], const int p, const int q)
{
    double a = 0.0, b = 0.0, g = 0.0, t, c, s, ns;
    int j, k;
    for (j = 0; j < N; ++j) {
        a += Rp[j] * Rp[j];
        b += Rq[j] * Rq[j];
        g += Rp[j] * Rq[j];
    }
    if (row_quiet(a, b, g))
        return 0;
    t = jacobi_t(a, b, g);
    if (fabs(t) < 7.4e-9) {         /* as in sym3_rot */
        c = 1.0;
        s = t;
    } else {
        c = 1.0 / sqrt(1.0 + t * t);
        s = c * t;
    }
    ns = -s;                        /* c x + (-s) y: see sym3_rot */
    for (j = 0; j < N; ++j) {
        double rp = Rp[j], rq = Rq[j];
        Rp[j] = c * rp + ns * rq;
        Rq[j] = s * rp + c * rq;
    }
    for (k = 0; k < 3; ++k) {
        double up = U[3 * k + p], uq = U[3 * k + q];
        U[3 * k + p] = c * up + ns * uq;
        U[3 * k + q] = s * up + c * uq;
    }
    return 1;
}

/* fx_svd3n_gram's body (N >= 1; inlined per cluster size as svd3n_core).  The eigenvectors
 * of M = D D^T by cyclic Jacobi on the symmetric 3x3 (from U0), then R = U^T D and ONE sweep
 * of svd3n_core's one-sided rotations and test on the rows of R: a U from M alone is accurate
 * only to about eps |M| / gap, and the rows of U^T D recomputed from it carry that error into
 * the directions of the small singular values (which SDA divides by ~S_33^2 + alpha); the
 * sweep rotates it out, as svd3n_core's last sweeps do. */
FX_SVD_INLINE int svd3n_gram_core(const double *D, const int N, const double U0[9], double U[9], double S[3],
                                  double *V_t, double *Bt)
{
    double m00 = 0.0, m01 = 0.0, m02 = 0.0, m11 = 0.0, m12 = 0.0, m22 = 0.0, R[3][FX_NMAX];
    double a00, a01, a02, a11, a12, a22;
    const double *d0 = D, *d1 = D + N, *d2 = D + 2 * N;
    int i, j, sweep;
    for (j = 0; j < N; ++j) {                                   /* M = D D^T */
        m00 += d0[j] * d0[j];
        m01 += d0[j] * d1[j];
        m02 += d0[j] * d2[j];
        m11 += d1[j] * d1[j];
        m12 += d1[j] * d2[j];
        m22 += d2[j] * d2[j];
    }
    if (U0 && (orth3_near(U0, U) || orth3_cross(U0, U))) {      /* a = U^T M U */
        double t0[3], t1[3], t2[3];                             /* M u_k */
        for (i = 0; i < 3; ++i) {
            const double u0 = U[i], u1 = U[3 + i], u2 = U[6 + i];
            const double v0 = m00 * u0 + m01 * u1 + m02 * u2;
            const double v1 = m01 * u0 + m11 * u1 + m12 * u2;
            const double v2 = m02 * u0 + m12 * u1 + m22 * u2;
            t0[i] = v0;
            t1[i] = v1;
            t2[i] = v2;
        }
        a00 = U[0] * t0[0] + U[3] * t1[0] + U[6] * t2[0];
        a11 = U[1] * t0[1] + U[4] * t1[1] + U[7] * t2[1];
        a22 = U[2] * t0[2] + U[5] * t1[2] + U[8] * t2[2];
        a01 = U[0] * t0[1] + U[3] * t1[1] + U[6] * t2[1];
        a02 = U[0] * t0[2] + U[3] * t1[2] + U[6] * t2[2];
        a12 = U[1] * t0[2] + U[4] * t1[2] + U[7] * t2[2];
    } else {
        for (i = 0; i < 9; ++i)
            U[i] = (i % 4 == 0) ? 1.0 : 0.0;
        a00 = m00;
        a01 = m01;
        a02 = m02;
        a11 = m11;
        a12 = m12;
        a22 = m22;
    }
    for (sweep = 0; sweep < 40; ++sweep) {
        int rot;
        if (sym3_tiny(&a00, &a11, &a22, &a01, &a02, &a12, U))
            break;
        rot = sym3_rot(&a00, &a11, &a01, &a02, &a12, U, 0, 1);
        rot |= sym3_rot(&a00, &a22, &a02, &a01, &a12, U, 0, 2);
        rot |= sym3_rot(&a11, &a22, &a12, &a01, &a02, U, 1, 2);
        if (!rot)
            break;
    }
    for (i = 0; i < 3; ++i) {                                   /* R = U^T D */
        const double u0 = U[i], u1 = U[3 + i], u2 = U[6 + i];
        for (j = 0; j < N; ++j)
            R[i][j] = u0 * d0[j] + u1 * d1[j] + u2 * d2[j];
    }
    {
        /* the sweep's three tests side by side from R's row sums (row_rot's sums, in its
         * order): when none rotates -- the usual case -- the rows are untouched and these are
         * the sums the sweep and svd3n_finish would form one after the other (the same bits) */
        double s2[3] = {0.0, 0.0, 0.0}, g01 = 0.0, g02 = 0.0, g12 = 0.0;
        for (j = 0; j < N; ++j) {
            s2[0] += R[0][j] * R[0][j];
            s2[1] += R[1][j] * R[1][j];
            s2[2] += R[2][j] * R[2][j];
            g01 += R[0][j] * R[1][j];
            g02 += R[0][j] * R[2][j];
            g12 += R[1][j] * R[2][j];
        }
        if (row_quiet(s2[0], s2[1], g01) & row_quiet(s2[0], s2[2], g02) & row_quiet(s2[1], s2[2], g12))
            return svd3n_finish(R, N, U, S, V_t, Bt, s2);
    }
    row_rot(R[0], R[1], N, U, 0, 1);                            /* one sweep of svd3n_core's */
    row_rot(R[0], R[2], N, U, 0, 2);
    row_rot(R[1], R[2], N, U, 1, 2);
    return svd3n_finish(R, N, U, S, V_t, Bt, 0);
}

int fx_svd3n_gram(const double *D, int N, const double U0[9], double U[9], double S[3], double *V_t,
                  double *Bt)
{
    if (N < 1 || N > FX_NMAX || !D)
        return FX_EARG;
    if (N == 4)
        return svd3n_gram_core(D, 4, U0, U, S, V_t, Bt);
    if (N == 3)
        return svd3n_gram_core(D, 3, U0, U, S, V_t, Bt);
    return svd3n_gram_core(D, N, U0, U, S, V_t, Bt);
}

/* ------------------------------------------------------------------ Lyapunov law */

double fx_smooth(double tau, double t_r)
{
    double s;
    if (!(t_r > 0.0))
        return 1.0;
    if (tau <= 0.0)
        return 0.0;
    if (tau >= t_r)
        return 1.0;
    s = tau / t_r;
    return 3.0 * s * s - 2.0 * s * s * s;                   /* eq. 337 */
}

/* The bracket of eqs. 232 / 243 / 316 (times k_sm).  with_Jdot: include -1/2 J_dot (w + w_f)
 * (eq. 232; for the CMG split of eq. 236 the term lives in D instead). */
static int lyap_core(const fx_cluster *cl, const fx_lyap_params *pp, const fx_law_state *st,
                     const fx_axes_cache *ax, int with_Jdot, int p_checked, double *v, double *k_sm_out,
                     double *k2_out)
{
    double e2[3], K1c[9], Jw[3], h[3], gq[3], tmp[3], Jwfd[3];
    const double *K1 = K1c;
    double k_sm, k2 = 0.0;
    int i;
    /* p_checked: pp passed these checks at an earlier call of the run (fx_loop_cache.lyap_ok;
     * the parameters are constant in a run) */
    if (!p_checked && (!isfinite(pp->k0) || !finite_n(pp->q_f, 4) || !finite_n(pp->omega_f, 3)
        || !finite_n(pp->omega_f_dot, 3) || !finite_n(pp->K1, 9) || !isfinite(pp->k2)
        || !isfinite(pp->h_sq) || !isfinite(pp->t_r) || !isfinite(pp->t_start)))
        return FX_ENONFINITE;
    for (i = 0; i < 3; ++i)
        e2[i] = st->omega[i] - pp->omega_f[i];                          /* eq. 223 */
    if (pp->k1_mode == FX_K1_GIVEN) {
        K1 = pp->K1;
    } else if (pp->k1_mode == FX_K1_CRITICAL) {                        /* eq. 233 */
        zero_n(K1c, 9);
        for (i = 0; i < 3; ++i) {
            double a = 2.0 * st->J[4 * i] * pp->k0;
            if (a < 0.0)
                return FX_EARG;
            K1c[4 * i] = sqrt(a);
        }
    } else {
        return FX_EARG;
    }
    matvec3(K1, e2, v);                                                /* K1 (w - w_f) */
    GT_times(pp->q_f, st->q, gq);                                      /* G^T(q_f) q */
    matvec3(st->J, st->omega, Jw);
    for (i = 0; i < 3; ++i)
        h[i] = Jw[i] + st->h_c[i];                                     /* h = J w + h_c (eq. 210) */
    cross3(st->omega, h, tmp);                                         /* w^x (J w + h_c) */
    matvec3(st->J, pp->omega_f_dot, Jwfd);
    for (i = 0; i < 3; ++i)
        v[i] += pp->k0 * gq[i] - Jwfd[i] - tmp[i];
    if (with_Jdot) {
        double Jd[9], w2[3], Jdw[3];
        Jdot_ax(cl, st->delta, ax, st->delta_dot, Jd);
        for (i = 0; i < 3; ++i)
            w2[i] = st->omega[i] + pp->omega_f[i];
        matvec3(Jd, w2, Jdw);
        for (i = 0; i < 3; ++i)
            v[i] -= 0.5 * Jdw[i];                                      /* eq. 232, last term */
    }
    if (pp->k2_mode != FX_K2_OFF) {                                    /* eqs. 315, 316, 325 */
        double hc2 = dot3(st->h_c, st->h_c), hh;
        if (pp->k2_mode == FX_K2_CONST)
            k2 = pp->k2;
        else if (pp->k2_mode == FX_K2_QUAT)
            k2 = pp->k2 * (1.0 - (pp->q_f[0] * st->q[0] + pp->q_f[1] * st->q[1]
                                  + pp->q_f[2] * st->q[2] + pp->q_f[3] * st->q[3]));
        else
            return FX_EARG;
        if (k2 < 0.0) {
            if (pp->k2_mode == FX_K2_CONST)
                return FX_EARG;
            k2 = 0.0;          /* eq. 325: 1 - q_f.q < 0 only by round-off / |q| drift above 1 */
        }
        if (!(hc2 > 0.0))
            return FX_ESINGULAR;
        hh = (pp->h_sq > 0.0) ? pp->h_sq : dot3(h, h);
        for (i = 0; i < 3; ++i)
            v[i] += k2 * (hh - hc2) * st->h_c[i] / hc2;
    }
    k_sm = (pp->t_r > 0.0) ? fx_smooth(st->t - pp->t_start, pp->t_r) : 1.0;   /* eq. 337 */
    for (i = 0; i < 3; ++i)
        v[i] *= k_sm;
    if (k_sm_out)
        *k_sm_out = k_sm;
    if (k2_out)
        *k2_out = k2;
    return finite_n(v, 3) ? FX_OK : FX_ENONFINITE;
}

int fx_law_lyapunov(const fx_cluster *cl, const fx_lyap_params *pp, const fx_law_state *st,
                    double hc_dot[3])
{
    int rc;
    if (!cluster_ok(cl) || !pp || !st || !hc_dot) {
        if (hc_dot)
            zero_n(hc_dot, 3);
        return FX_EARG;
    }
    if (!state_finite(cl, st)) {
        zero_n(hc_dot, 3);
        return FX_ENONFINITE;
    }
    rc = lyap_core(cl, pp, st, 0, 1, 0, hc_dot, 0, 0);
    if (rc)
        zero_n(hc_dot, 3);
    return rc;
}

/* ------------------------------------------------------------------ MW */

/* M = A_s A_s^T (eq. 235) */
static void mw_gram(const double *A_s, int n, double M[9])
{
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            double s = 0.0;
            for (k = 0; k < n; ++k)
                s += A_s[i * n + k] * A_s[j * n + k];
            M[3 * i + j] = s;
        }
}

/* lu (may be NULL): the factorisation of the matrix of eq. 217 (A_s) / eq. 235 (A_s A_s^T) for
 * this dist, from lu3_factor (fx_loop_cache, all-MW clusters) */
static int mw_distribute_ax(const fx_cluster *cl, const double *delta, const fx_axes_cache *ax, int dist,
                            const double hc_dot[3], double *g_w, const fx_lu3 *lu)
{
    double A_s_l[3 * FX_NMAX];
    const double *A_s;
    int n, j, rc;
    if (!cluster_ok(cl) || !g_w)
        return FX_EARG;
    n = cl->n;
    zero_n(g_w, n);
    if (!finite_n(hc_dot, 3) || !finite_n(delta, n))
        return FX_ENONFINITE;
    if (ax) {
        A_s = ax->A_s;
    } else {
        fx_axes(cl, delta, A_s_l, 0, 0);
        A_s = A_s_l;
    }
    if (dist == FX_DIST_EXACT) {                                        /* eq. 217 */
        if (n != 3)
            return FX_EARG;
        rc = lu ? lu3_solve(lu, hc_dot, g_w) : solve3(A_s, hc_dot, g_w);
        if (rc)
            zero_n(g_w, n);
        return rc;
    }
    if (dist == FX_DIST_MINNORM) {                                      /* eq. 235 */
        double M[9], y[3];
        if (lu) {
            rc = lu3_solve(lu, hc_dot, y);
        } else {
            mw_gram(A_s, n, M);
            rc = solve3(M, hc_dot, y);
        }
        if (rc)
            return rc;
        for (j = 0; j < n; ++j)
            g_w[j] = A_s[j] * y[0] + A_s[n + j] * y[1] + A_s[2 * n + j] * y[2];
        return FX_OK;
    }
    return FX_EARG;
}

int fx_mw_distribute(const fx_cluster *cl, const double *delta, int dist, const double hc_dot[3],
                     double *g_w)
{
    return mw_distribute_ax(cl, delta, 0, dist, hc_dot, g_w, 0);
}

/* st_checked: the caller has checked state_finite(cl, st) (fx_loop_law_cached's wheel path:
 * the run constants J, delta, delta_dot once, the rest per call) */
static int law_mw_ax(const fx_cluster *cl, const fx_mw_params *pp, const fx_law_state *st,
                     const fx_axes_cache *ax, const fx_lu3 *lu, int nz, int p_checked, int st_checked,
                     fx_law_out *out)
{
    fx_axes_cache axl;
    int rc;
    if (!out)
        return FX_EARG;
    out_zero_n(out, nz);
    if (!cluster_ok(cl) || !pp || !st)
        return FX_EARG;
    if (!all_kind(cl, FX_KIND_MW))
        return FX_EKIND;
    if (!st_checked && !state_finite(cl, st))
        return FX_ENONFINITE;
    ax = axes_get(cl, st->delta, ax, &axl);
    rc = lyap_core(cl, &pp->lyap, st, ax, 1, p_checked, out->hc_dot, &out->k_sm, &out->k2);
    if (rc)
        return fail(out, rc);
    rc = mw_distribute_ax(cl, st->delta, ax, pp->dist, out->hc_dot, out->g_w, lu);
    if (rc)
        return fail(out, rc);
    out->l_r[0] = out->hc_dot[0];
    out->l_r[1] = out->hc_dot[1];
    out->l_r[2] = out->hc_dot[2];
    return FX_OK;
}

int fx_law_mw(const fx_cluster *cl, const fx_mw_params *pp, const fx_law_state *st, fx_law_out *out)
{
    return law_mw_ax(cl, pp, st, 0, 0, FX_NMAX, 0, 0, out);
}

/* ------------------------------------------------------------------ CMG steering */

static int cmg_BD_ax(const fx_cluster *cl, const double *delta, const fx_axes_cache *ax, const double w[3],
                     int d_mode, double *B, double *D)
{
    fx_axes_cache axl;
    int j, i, n;
    if (!cluster_ok(cl) || !D)
        return FX_EARG;
    if (d_mode != FX_D_FULL && d_mode != FX_D_APPROX)
        return FX_EARG;
    n = cl->n;
    ax = axes_get(cl, delta, ax, &axl);
    if (B)
        for (j = 0; j < n; ++j)
            for (i = 0; i < 3; ++i)
                B[i * n + j] = cl->a_g[j][i] * I_g_of(cl, j);            /* eq. 238 */
    for (j = 0; j < n; ++j) {
        const double h = cl->h_swr[j];
        double as[3], at[3];
        col3(ax->A_s, n, j, as);
        col3(ax->A_t, n, j, at);
        if (d_mode == FX_D_FULL) {                                       /* eq. 242 */
            const double f = 0.5 * (I_t_of(cl, j) - I_s_of(cl, j));
            const double atw = dot3(at, w), asw = dot3(as, w);
            for (i = 0; i < 3; ++i)
                D[i * n + j] = -at[i] * h + f * (as[i] * atw + at[i] * asw);
        } else {                                                         /* eq. 272 */
            for (i = 0; i < 3; ++i)
                D[i * n + j] = -at[i] * h;
        }
    }
    return FX_OK;
}

int fx_cmg_BD(const fx_cluster *cl, const double *delta, const double w[3], int d_mode,
              double *B, double *D)
{
    return cmg_BD_ax(cl, delta, 0, w, d_mode, B, D);
}

/* the Gram matrix M = D D^T (3 x 3) of a 3 x N matrix D */
static void gram3(const double *D, int N, double M[9])
{
    int i, j, k;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            double s = 0.0;
            for (k = 0; k < N; ++k)
                s += D[i * N + k] * D[j * N + k];
            M[3 * i + j] = s;
        }
}

static double hswr_sq_sum(const fx_cluster *cl)
{
    double s = 0.0;
    int j;
    for (j = 0; j < cl->n; ++j)
        s += cl->h_swr[j] * cl->h_swr[j];
    return s;
}

/* fx_alpha with an optional precomputed Gram matrix M = D D^T (NULL: computed here) */
static double alpha_core(const fx_cluster *cl, int alpha_mode, double alpha0, double k_sigma, const double *D,
                         int N, const double *S, const double *Mg)
{
    if (alpha_mode == FX_ALPHA_CONST)
        return alpha0;
    if (alpha_mode == FX_ALPHA_DET) {                                   /* eq. 250 */
        double M[9];
        if (!Mg) {
            gram3(D, N, M);
            Mg = M;
        }
        return alpha0 * exp(-det3(Mg));
    }
    if (alpha_mode == FX_ALPHA_SIGMA) {                                 /* eqs. 277-282 */
        double Sl[3], Ul[9], s33, hh = hswr_sq_sum(cl), sig2;
        if (S) {
            s33 = S[2];
        } else {
            if (fx_svd3n(D, N, Ul, Sl, 0, 0) != FX_OK)
                return NAN;
            s33 = Sl[2];
        }
        /* sigma33^2 = 3 S33^2 / (h_swr^T h_swr); = (3/N)(S33/h_swr)^2 for equal rotors (eq. 280) */
        if (!(hh > 0.0))
            return NAN;
        sig2 = 3.0 * s33 * s33 / hh;
        return alpha0 * exp(-k_sigma * sig2);
    }
    return NAN;
}

double fx_alpha(const fx_cluster *cl, int alpha_mode, double alpha0, double k_sigma, const double *D,
                int N, const double *S)
{
    return alpha_core(cl, alpha_mode, alpha0, k_sigma, D, N, S, 0);
}

/* The inversion proper (fx_cmg_invert after its argument checks).  Mg: D D^T or NULL (then
 * computed here for PINV / SR).  Sl, Ul, Bt: the SVD of D (fx_svd3n, Bt = D^T U), read by SDA
 * only (may be NULL otherwise).  PINV and SR are direct 3x3 solves: no SVD needed. */
static int invert_core(const double *D, int N, int inverse, double alpha, const double l_r[3],
                       double *delta_dot_des, const double *Mg, const double *Sl, const double *Ul,
                       const double *Bt)
{
    int i, j, k, rc;
    switch (inverse) {
    case FX_INV_EXACT:                                                  /* eq. 247 */
        if (N != 3)
            return FX_EARG;
        if (singular3(D, FX_TOL_SINGULAR))
            return FX_ESINGULAR;
        rc = solve3(D, l_r, delta_dot_des);
        if (rc)
            zero_n(delta_dot_des, N);
        return rc;
    case FX_INV_PINV:                                                   /* eq. 248 */
    case FX_INV_SR: {                                                   /* eq. 249 */
        double M[9], y[3];
        if (inverse == FX_INV_SR && alpha < 0.0)
            return FX_EARG;
        if (Mg) {
            for (i = 0; i < 9; ++i)
                M[i] = Mg[i];
        } else {
            gram3(D, N, M);
        }
        if (inverse == FX_INV_SR)
            for (i = 0; i < 3; ++i)
                M[4 * i] += alpha;
        if (inverse == FX_INV_PINV && singular3(M, FX_TOL_SINGULAR * FX_TOL_SINGULAR))   /* M = D D^T */
            return FX_ESINGULAR;
        rc = solve3(M, l_r, y);
        if (rc)
            return rc;
        for (j = 0; j < N; ++j)
            delta_dot_des[j] = D[j] * y[0] + D[N + j] * y[1] + D[2 * N + j] * y[2];
        return FX_OK;
    }
    case FX_INV_SDA: {                                                  /* eqs. 262-263 */
        /* V_t S_SDA^+ U^T l_r = sum_k (D^T u_k) w_k (u_k^T l_r), w = 1/S11^2, 1/S22^2,
         * (S33/(S33^2 + alpha))/S33 = 1/(S33^2 + alpha): no division by S33. */
        double wgt[3];
        if (alpha < 0.0)
            return FX_EARG;
        if (!Sl || !Ul || !Bt)
            return FX_EARG;
        if (!(Sl[1] > 0.0) || !(Sl[1] * Sl[1] > 1e-300))
            return FX_ESINGULAR;
        wgt[0] = 1.0 / (Sl[0] * Sl[0]);
        wgt[1] = 1.0 / (Sl[1] * Sl[1]);
        if (!(Sl[2] * Sl[2] + alpha > 0.0))
            return FX_ESINGULAR;
        wgt[2] = 1.0 / (Sl[2] * Sl[2] + alpha);
        for (k = 0; k < 3; ++k) {
            double c = wgt[k] * (Ul[k] * l_r[0] + Ul[3 + k] * l_r[1] + Ul[6 + k] * l_r[2]);
            for (j = 0; j < N; ++j)
                delta_dot_des[j] += Bt[3 * j + k] * c;
        }
        return finite_n(delta_dot_des, N) ? FX_OK : FX_ESINGULAR;
    }
    default:
        return FX_EARG;
    }
}

int fx_cmg_invert(const double *D, int N, int inverse, double alpha, const double l_r[3],
                  double *delta_dot_des, double S[3], double U[9])
{
    double Ul[9], Sl[3], Bt[3 * FX_NMAX];
    int i, rc, sda;
    if (N < 1 || N > FX_NMAX || !delta_dot_des)
        return FX_EARG;
    zero_n(delta_dot_des, N);
    if (!finite_n(D, 3 * N) || !finite_n(l_r, 3) || !isfinite(alpha))
        return FX_ENONFINITE;
    sda = (inverse == FX_INV_SDA);
    if (sda || S || U) {
        rc = fx_svd3n(D, N, Ul, Sl, 0, sda ? Bt : 0);
        if (rc)
            return rc;
        if (S)
            for (i = 0; i < 3; ++i)
                S[i] = Sl[i];
        if (U)
            for (i = 0; i < 9; ++i)
                U[i] = Ul[i];
    }
    return invert_core(D, N, inverse, alpha, l_r, delta_dot_des, 0, sda ? Sl : 0, sda ? Ul : 0, sda ? Bt : 0);
}

static double spc_F_ax(const fx_cluster *cl, const double *delta, const fx_axes_cache *ax,
                       const double *delta_dot, double *grad, double *Hdd)
{
    fx_axes_cache axl;
    const double *A_s, *A_t;
    double hs[3] = {0.0, 0.0, 0.0}, href2, m[3] = {0.0, 0.0, 0.0};
    int n = cl->n, i, j;
    ax = axes_get(cl, delta, ax, &axl);
    A_s = ax->A_s;
    A_t = ax->A_t;
    href2 = hswr_sq_sum(cl) / n;
    for (j = 0; j < n; ++j)
        for (i = 0; i < 3; ++i)
            hs[i] += A_s[i * n + j] * cl->h_swr[j];                     /* A_s h_swr (eq. 300) */
    if (grad)
        for (j = 0; j < n; ++j) {                                       /* eq. 305 */
            double atj[3];
            col3(A_t, n, j, atj);
            grad[j] = -dot3(hs, atj) * cl->h_swr[j] / href2;
        }
    if (Hdd && delta_dot) {                                             /* corrected eq. 308 */
        for (j = 0; j < n; ++j)
            for (i = 0; i < 3; ++i)
                m[i] += A_t[i * n + j] * cl->h_swr[j] * delta_dot[j];   /* sum_j w_j dd_j a_tj */
        for (j = 0; j < n; ++j) {
            double atj[3], asj[3];
            col3(A_t, n, j, atj);
            col3(A_s, n, j, asj);
            Hdd[j] = (cl->h_swr[j] * dot3(atj, m) - cl->h_swr[j] * dot3(hs, asj) * delta_dot[j]) / href2;
        }
    }
    return 0.5 * dot3(hs, hs) / href2;                                  /* eq. 302 */
}

double fx_spc_F(const fx_cluster *cl, const double *delta, const double *delta_dot, double *grad,
                double *Hdd)
{
    return spc_F_ax(cl, delta, 0, delta_dot, grad, Hdd);
}

/* delta_ddot (eq. 244 [+ 311]), omega_dot, g_g (corrected eq. 245) from out->delta_dot_des. */
static int cmg_finish(const fx_cluster *cl, const fx_steer_params *sp, const fx_law_state *st,
                      const fx_axes_cache *ax, fx_law_out *out)
{
    const double *A_s = ax->A_s, *A_t = ax->A_t;
    int n = cl->n, i, j;
    for (j = 0; j < n; ++j)                                             /* eq. 244 */
        out->delta_ddot[j] = sp->K_delta[j] * (out->delta_dot_des[j] - st->delta_dot[j]);
    if (sp->spc) {                                                      /* eqs. 309-311 */
        double grad[FX_NMAX], Hdd[FX_NMAX], gg = 0.0, gdd = 0.0, gd = 0.0, dHd = 0.0, r, hh;
        double Jw[3], h[3];
        if (!isfinite(sp->zeta) || !isfinite(sp->omega_n) || !isfinite(sp->h_sq))
            return FX_ENONFINITE;
        out->F = spc_F_ax(cl, st->delta, ax, st->delta_dot, grad, Hdd);
        matvec3(st->J, st->omega, Jw);
        for (i = 0; i < 3; ++i)
            h[i] = Jw[i] + st->h_c[i];
        hh = (sp->h_sq > 0.0) ? sp->h_sq : dot3(h, h);
        out->dF = out->F - 0.5 * hh / (hswr_sq_sum(cl) / n);            /* eq. 309 */
        for (j = 0; j < n; ++j) {
            gg += grad[j] * grad[j];
            gdd += grad[j] * out->delta_ddot[j];
            gd += grad[j] * st->delta_dot[j];
            dHd += st->delta_dot[j] * Hdd[j];
        }
        /* eq. 311: (dF/dd) dd = -((dFdot/dd) + 2 zeta wn (dF/dd)) delta_dot - wn^2 Delta F,
         * (dFdot/dd) delta_dot = delta_dot^T H delta_dot.
         * PROJECT: the servo command is replaced by the nearest delta_ddot satisfying it;
         * ADD: the minimum-norm solution of eq. 311 is added to the servo command. */
        r = -(dHd + 2.0 * sp->zeta * sp->omega_n * gd) - sp->omega_n * sp->omega_n * out->dF;
        if (sp->spc == FX_SPC_ADD)
            gdd = 0.0;
        else if (sp->spc != FX_SPC_PROJECT)
            return FX_EARG;
        if (gg > 0.0)
            for (j = 0; j < n; ++j)
                out->delta_ddot[j] += grad[j] * (r - gdd) / gg;
    }
    if (sp->omdot_mode == FX_OMDOT_NEGLECT) {
        zero_n(out->omega_dot, 3);
    } else if (sp->omdot_mode == FX_OMDOT_GIVEN) {
        for (i = 0; i < 3; ++i)
            out->omega_dot[i] = st->omega_dot[i];
    } else if (sp->omdot_mode == FX_OMDOT_RIGID) {
        /* eq. 213: J w_dot = -w^x (J w + h_c) - J_dot w - h_c_dot, with
         * h_c_dot = -A_t diag(h_swr) delta_dot + A_g I_g delta_ddot (eq. 220). */
        double Jd[9], Jw[3], h[3], rhs[3], t1[3], Jdw[3];
        int rc;
        Jdot_ax(cl, st->delta, ax, st->delta_dot, Jd);
        matvec3(st->J, st->omega, Jw);
        for (i = 0; i < 3; ++i)
            h[i] = Jw[i] + st->h_c[i];
        cross3(st->omega, h, t1);
        matvec3(Jd, st->omega, Jdw);
        for (i = 0; i < 3; ++i) {
            double hcd = 0.0;
            for (j = 0; j < n; ++j)
                hcd += -A_t[i * n + j] * cl->h_swr[j] * st->delta_dot[j]
                     + cl->a_g[j][i] * I_g_of(cl, j) * out->delta_ddot[j];
            rhs[i] = -t1[i] - Jdw[i] - hcd;
        }
        rc = solve3(st->J, rhs, out->omega_dot);
        if (rc)
            return rc;
    } else {
        return FX_EARG;
    }
    for (j = 0; j < n; ++j) {                                           /* eq. 245, corrected */
        double as[3], at[3], Ig = I_g_of(cl, j);
        col3(A_s, n, j, as);
        col3(A_t, n, j, at);
        out->g_g[j] = Ig * out->delta_ddot[j] + Ig * dot3(cl->a_g[j], out->omega_dot)
                    - ((I_t_of(cl, j) - I_s_of(cl, j)) * dot3(as, st->omega) - cl->h_swr[j])
                      * dot3(at, st->omega);
    }
    return (finite_n(out->g_g, n) && finite_n(out->delta_ddot, n)) ? FX_OK : FX_ENONFINITE;
}

static int steer_ok(const fx_steer_params *sp, int n)
{
    return isfinite(sp->alpha0) && isfinite(sp->k_sigma) && finite_n(sp->K_delta, n);
}

/* K (may be NULL): the closed loop's cache; its U_prev starts the SVD (fx_svd3n_from) */
static int cmg_steer_ax(const fx_cluster *cl, const fx_steer_params *sp, const fx_law_state *st,
                        const fx_axes_cache *ax, const double omega_f[3], const double l_r[3],
                        int d_mode_override, int st_checked, fx_law_out *out, fx_loop_cache *K)
{
    fx_axes_cache axl;
    double D[3 * FX_NMAX], w[3], M[9], Bt[3 * FX_NMAX];
    int n, i, rc, d_mode, sda, need_svd, need_gram;
    if (!out)
        return FX_EARG;
    if (!cluster_ok(cl) || !sp || !st || !l_r)
        return fail(out, FX_EARG);
    if (!all_kind(cl, FX_KIND_CMG))
        return fail(out, FX_EKIND);
    n = cl->n;
    /* st_checked: the caller has just checked state_finite(cl, st) (law_cmg_ax, law_openloop_ax) */
    if ((!st_checked && !state_finite(cl, st)) || !finite_n(l_r, 3) || !steer_ok(sp, n)
        || (omega_f && !finite_n(omega_f, 3)))
        return fail(out, FX_ENONFINITE);
    for (i = 0; i < 3; ++i) {
        w[i] = st->omega[i] + (omega_f ? omega_f[i] : 0.0);
        out->l_r[i] = l_r[i];
    }
    d_mode = (d_mode_override >= 0) ? d_mode_override : sp->d_mode;
    ax = axes_get(cl, st->delta, ax, &axl);
    rc = cmg_BD_ax(cl, st->delta, ax, w, d_mode, 0, D);
    if (rc)
        return fail(out, rc);
    /* One SVD of D (S, U, Bt = D^T U), shared by alpha (eq. 282), SDA (eqs. 262-263) and the
     * diagnostics out->S / out->U; skipped when none of them needs it (sp->skip_diag with
     * PINV / SR / EXACT and alpha of eq. 250 or constant).  One Gram matrix D D^T, shared by
     * eq. 250 and PINV / SR. */
    sda = (sp->inverse == FX_INV_SDA);
    need_svd = !sp->skip_diag || sda || sp->alpha_mode == FX_ALPHA_SIGMA;
    need_gram = sp->alpha_mode == FX_ALPHA_DET || sp->inverse == FX_INV_PINV || sp->inverse == FX_INV_SR;
    if (need_svd) {
        /* the closed loop (K, not cold): from the eigenvectors of D D^T started at the previous
         * call's U (fx_svd3n_gram); otherwise the one-sided SVD from the identity */
        const int warm = K && !K->cold;
        const double *U0 = (warm && K->have_U) ? K->U_prev : 0;
        if (K)
            K->have_U = 0;
        rc = warm ? fx_svd3n_gram(D, n, U0, out->U, out->S, 0, sda ? Bt : 0)
                  : fx_svd3n_from(D, n, 0, out->U, out->S, 0, sda ? Bt : 0);
        if (rc)
            return fail(out, rc);
        if (K && finite_n(out->U, 9)) {
            memcpy_d(K->U_prev, out->U, 9);
            K->have_U = 1;
        }
    } else {
        zero_n(out->S, 3);                     /* skipped diagnostics read 0, not a stale value */
        zero_n(out->U, 9);
    }
    if (need_gram)
        gram3(D, n, M);
    out->alpha = alpha_core(cl, sp->alpha_mode, sp->alpha0, sp->k_sigma, D, n, need_svd ? out->S : 0,
                            need_gram ? M : 0);
    if (!isfinite(out->alpha))
        return fail(out, FX_EARG);
    zero_n(out->delta_dot_des, n);
    if (!finite_n(D, 3 * n) || !finite_n(l_r, 3))
        return fail(out, FX_ENONFINITE);
    rc = invert_core(D, n, sp->inverse, out->alpha, l_r, out->delta_dot_des, need_gram ? M : 0,
                     sda ? out->S : 0, sda ? out->U : 0, sda ? Bt : 0);
    if (rc)
        return fail(out, rc);
    rc = cmg_finish(cl, sp, st, ax, out);
    if (rc)
        return fail(out, rc);
    return FX_OK;
}

int fx_cmg_steer(const fx_cluster *cl, const fx_steer_params *sp, const fx_law_state *st,
                 const double omega_f[3], const double l_r[3], int d_mode_override, fx_law_out *out)
{
    return cmg_steer_ax(cl, sp, st, 0, omega_f, l_r, d_mode_override, 0, out, 0);
}

static int law_cmg_ax(const fx_cluster *cl, const fx_cmg_params *pp, const fx_law_state *st,
                      const fx_axes_cache *ax, int nz, int p_checked, fx_law_out *out, fx_loop_cache *K)
{
    fx_axes_cache axl;
    double l_r[3], k_sm, k2;
    int rc;
    if (!out)
        return FX_EARG;
    out_zero_n(out, nz);
    if (!cluster_ok(cl) || !pp || !st)
        return FX_EARG;
    if (!all_kind(cl, FX_KIND_CMG))
        return FX_EKIND;
    if (!state_finite(cl, st))
        return FX_ENONFINITE;
    ax = axes_get(cl, st->delta, ax, &axl);
    rc = lyap_core(cl, &pp->lyap, st, ax, 0, p_checked, l_r, &k_sm, &k2);          /* eq. 243 (+315) */
    if (rc)
        return fail(out, rc);
    rc = cmg_steer_ax(cl, &pp->steer, st, ax, pp->lyap.omega_f, l_r, -1, 1, out, K);
    if (rc)
        return rc;
    out->k_sm = k_sm;
    out->k2 = k2;
    return FX_OK;
}

int fx_law_cmg(const fx_cluster *cl, const fx_cmg_params *pp, const fx_law_state *st, fx_law_out *out)
{
    return law_cmg_ax(cl, pp, st, 0, FX_NMAX, 0, out, 0);
}

/* ------------------------------------------------------------------ open loop */

void fx_h_final(const double q0[4], const double qf[4], const double h0[3], double hf[3])
{
    double C0[9], Cf[9], hi[3];
    int i;
    fx_quat_dcm(q0, C0);
    fx_quat_dcm(qf, Cf);
    for (i = 0; i < 3; ++i)                                             /* h_i = C_0^T h_0 */
        hi[i] = C0[i] * h0[0] + C0[3 + i] * h0[1] + C0[6 + i] * h0[2];
    matvec3(Cf, hi, hf);                                                /* eq. 331 */
}

/* eq. 334's scaled wheel path (law_openloop_ax) is taken only where k and |e x h_c|_1 are
 * at least this (~2^-830), 58 decades above the subnormals: the largest of the solve's values
 * is then normal too (A_s has unit columns, so it is at least |e x h_c|_2 / N), and a product
 * with k can fall among the subnormals only where that output (h_c_dot or g_w) itself does */
#define FX_SPM_TINY 1e-250

double fx_theta_spm(const double h0[3], const double hf[3])
{
    double c = dot3(h0, hf) / (sqrt(dot3(h0, h0)) * sqrt(dot3(hf, hf)));
    if (c > 1.0)
        c = 1.0;
    if (c < -1.0)
        c = -1.0;
    return acos(c);                                                     /* eq. 333 */
}

double fx_ol_profile(double tau, double t_man, double t_r)
{
    if (!(t_man > 0.0) || tau < 0.0 || tau >= t_man)
        return 0.0;
    if (!(t_r > 0.0))
        return 1.0;
    return fx_smooth(tau, t_r) * fx_smooth(t_man - tau, t_r) * t_man / (t_man - t_r);
}

/* st_checked: as in law_mw_ax */
static int law_openloop_ax(const fx_cluster *cl, const fx_ol_params *pp, const fx_law_state *st,
                           const fx_axes_cache *ax, const fx_lu3 *lu, int nz, int st_checked,
                           fx_law_out *out, fx_loop_cache *K)
{
    fx_axes_cache axl;
    double r;
    int n, i, j, rc;
    if (!out)
        return FX_EARG;
    out_zero_n(out, nz);
    if (!cluster_ok(cl) || !pp || !st)
        return FX_EARG;
    n = cl->n;
    if ((!st_checked && !state_finite(cl, st)) || !isfinite(pp->t_start) || !isfinite(pp->t_man) || !isfinite(pp->t_r))
        return FX_ENONFINITE;
    if (!(pp->t_man > 0.0) || (pp->t_r > 0.0 && pp->t_r > 0.5 * pp->t_man))
        return FX_EARG;
    r = fx_ol_profile(st->t - pp->t_start, pp->t_man, pp->t_r);
    out->k_sm = r;
    ax = axes_get(cl, st->delta, ax, &axl);
    switch (pp->kind) {
    case FX_OL_DIRECT_MW:                                               /* eq. 332 */
        if (!all_kind(cl, FX_KIND_MW))
            return FX_EKIND;
        if (!finite_n(pp->h_0, 3) || !finite_n(pp->h_final, 3))
            return FX_ENONFINITE;
        for (i = 0; i < 3; ++i)
            out->hc_dot[i] = out->l_r[i] = r * (pp->h_final[i] - pp->h_0[i]) / pp->t_man;
        rc = mw_distribute_ax(cl, st->delta, ax, pp->dist, out->hc_dot, out->g_w, lu);
        return rc ? fail(out, rc) : FX_OK;
    case FX_OL_SPM: {                                                   /* eqs. 334-335 */
        double e[3], ne, hcd[3];
        if (!finite_n(pp->h_final, 3) || !isfinite(pp->theta_spm))
            return FX_ENONFINITE;
        cross3(st->h_c, pp->h_final, e);
        ne = sqrt(dot3(e, e));
        if (ne > 0.0 && r != 0.0) {
            const double sc = r * pp->theta_spm / pp->t_man, rne = 1.0 / ne;
            if (all_kind(cl, FX_KIND_MW)) {
                /* h_c_dot = k (e x h_c), k = r theta / (t_man |e|): the wheels' distribution
                 * (eq. 217 or 235) is linear, so a wheel cluster solves for the unnormalised
                 * e x h_c and scales the wheel torques by k after the solve -- the square root
                 * and the division then run beside the solve instead of before it.  Taken only
                 * where that is as accurate as normalising first: the solve succeeds, k and
                 * e x h_c are far from underflow (FX_SPM_TINY) and every scaled value is finite.
                 * Anywhere else (magnitudes near the ends of the double range, e.g. |h_c| ~ 1e160
                 * with |h_final| ~ 1e-7, where e x h_c overflows) the normalised path below runs
                 * as if this had not been tried (mw_distribute_ax zeroes g_w first), and gives
                 * the bits it gave before.  A CMG cluster always takes that path.  The one
                 * difference in codes goes the other way: where |h_c_dot| is within a few ulps of
                 * DBL_MAX, or ~1e299 and more with an ill-conditioned minimum-norm cluster, the
                 * normalised demand's solve overflows (code 1 or 3) and this one may not: it then
                 * returns the finite result (code 0). */
                double w[3];
                const double k = sc * rne;
                cross3(e, st->h_c, w);
                rc = mw_distribute_ax(cl, st->delta, ax, pp->dist, w, out->g_w, lu);
                if (rc == FX_OK && fabs(k) >= FX_SPM_TINY && fabs(w[0]) + fabs(w[1]) + fabs(w[2]) >= FX_SPM_TINY) {
                    for (i = 0; i < 3; ++i)
                        hcd[i] = w[i] * k;
                    for (j = 0; j < n; ++j)
                        out->g_w[j] *= k;
                    if (finite_n(hcd, 3) && finite_n(out->g_w, n)) {
                        for (i = 0; i < 3; ++i)
                            out->hc_dot[i] = out->l_r[i] = hcd[i];
                        return FX_OK;
                    }
                }
            }
            for (i = 0; i < 3; ++i)
                e[i] *= rne;
            cross3(e, st->h_c, hcd);
            for (i = 0; i < 3; ++i)
                hcd[i] *= sc;
        } else {
            /* h_c parallel to h_final: e_spm undefined.  Arrived (same sense): no rate.
             * Antiparallel while the maneuver runs: the plane of eq. 334 is undefined. */
            if (r != 0.0 && pp->theta_spm != 0.0 && dot3(st->h_c, pp->h_final) < 0.0)
                return FX_ESINGULAR;
            zero_n(hcd, 3);
        }
        for (i = 0; i < 3; ++i)
            out->hc_dot[i] = hcd[i];
        if (all_kind(cl, FX_KIND_MW)) {
            rc = mw_distribute_ax(cl, st->delta, ax, pp->dist, hcd, out->g_w, lu);
            for (i = 0; i < 3; ++i)
                out->l_r[i] = hcd[i];
            return rc ? fail(out, rc) : FX_OK;
        }
        if (all_kind(cl, FX_KIND_CMG)) {
            /* h_c_dot = -A_t diag(h_swr) delta_dot + B delta_ddot (eq. 220): the demand is
             * met through D of eq. 272 (B delta_ddot tolerated, as in Sec. 5.2). */
            double k_sm = out->k_sm;
            rc = cmg_steer_ax(cl, &pp->steer, st, ax, 0, hcd, FX_D_APPROX, 1, out, K);
            if (rc)
                return rc;
            for (i = 0; i < 3; ++i)
                out->hc_dot[i] = hcd[i];
            out->k_sm = k_sm;
            return FX_OK;
        }
        return FX_EKIND;
    }
    case FX_OL_DIRECT_CMG: {                                            /* eq. 338 */
        double D[3 * FX_NMAX], w[3];
        if (!all_kind(cl, FX_KIND_CMG))
            return FX_EKIND;
        if (!finite_n(pp->delta_0, n) || !finite_n(pp->delta_final, n) || !steer_ok(&pp->steer, n))
            return FX_ENONFINITE;
        for (j = 0; j < n; ++j)
            out->delta_dot_des[j] = r * (pp->delta_final[j] - pp->delta_0[j]) / pp->t_man;
        for (i = 0; i < 3; ++i)
            w[i] = st->omega[i];
        rc = cmg_BD_ax(cl, st->delta, ax, w, FX_D_APPROX, 0, D);
        if (!rc && !pp->steer.skip_diag)
            rc = fx_svd3n(D, n, out->U, out->S, 0, 0);                  /* diagnostics only */
        else if (!rc) {
            zero_n(out->S, 3);
            zero_n(out->U, 9);
        }
        if (!rc)
            rc = cmg_finish(cl, &pp->steer, st, ax, out);
        if (rc)
            return fail(out, rc);
        for (i = 0; i < 3; ++i) {                                       /* h_c_dot of eq. 220 */
            double s = 0.0;
            for (j = 0; j < n; ++j)
                s += D[i * n + j] * st->delta_dot[j] + cl->a_g[j][i] * I_g_of(cl, j) * out->delta_ddot[j];
            out->hc_dot[i] = s;
        }
        return FX_OK;
    }
    default:
        return FX_EARG;
    }
}

int fx_law_openloop(const fx_cluster *cl, const fx_ol_params *pp, const fx_law_state *st, fx_law_out *out)
{
    return law_openloop_ax(cl, pp, st, 0, 0, FX_NMAX, 0, out, 0);
}

/* ------------------------------------------------------------------ open-loop input table */

static int sched_ok(const fx_sched *s)
{
    return s && s->m >= 1 && s->nu >= 0 && s->t && (s->nu == 0 || s->u)
           && (s->interp == FX_SCHED_HOLD || s->interp == FX_SCHED_LINEAR);
}

/* the last row k with t_k <= t, -1 if t < t_0 (bisection) */
static long sched_row(const fx_sched *s, double t)
{
    long lo = 0, hi = s->m - 1;
    if (!(t >= s->t[0]))
        return -1;
    if (t >= s->t[hi])
        return hi;
    while (hi - lo > 1) {          /* t_lo <= t < t_hi */
        long mid = lo + (hi - lo) / 2;
        if (s->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

int fx_sched_add(const fx_sched *s, double t, int side, double *u)
{
    long k;
    int i;
    if (!sched_ok(s) || (s->nu > 0 && !u))
        return FX_EARG;
    if (!isfinite(t))
        return FX_ENONFINITE;
    if (s->interp == FX_SCHED_HOLD) {
        double tol = FX_SCHED_TTOL * (1.0 + fabs(t));
        k = sched_row(s, side < 0 ? t - tol : t + tol);
        if (k < 0)
            k = 0;
        for (i = 0; i < s->nu; ++i)
            u[i] += s->u[k * s->nu + i];
        return FX_OK;
    }
    k = sched_row(s, t);
    if (k < 0 || k >= s->m - 1) {
        k = k < 0 ? 0 : s->m - 1;
        for (i = 0; i < s->nu; ++i)
            u[i] += s->u[k * s->nu + i];
    } else {
        double w = (t - s->t[k]) / (s->t[k + 1] - s->t[k]);
        const double *a = s->u + k * s->nu, *b = a + s->nu;
        for (i = 0; i < s->nu; ++i)
            u[i] += a[i] + w * (b[i] - a[i]);
    }
    return FX_OK;
}

double fx_sched_next(const fx_sched *s, double t)
{
    long k;
    if (!sched_ok(s) || !isfinite(t))
        return HUGE_VAL;
    k = sched_row(s, t + FX_SCHED_TTOL * (1.0 + fabs(t)));
    return k + 1 < s->m ? s->t[k + 1] : HUGE_VAL;
}

/* ------------------------------------------------------------------ closed-loop adapter */

/* The MW distribution mode of the loop's law (-1: none). */
static int loop_dist(const fx_loop *L)
{
    if (!L->params)
        return -1;
    if (L->family == FX_FAM_MW)
        return ((const fx_mw_params *)L->params)->dist;
    if (L->family == FX_FAM_OPENLOOP)
        return ((const fx_ol_params *)L->params)->dist;
    return -1;
}

/* The all-MW run constants (fx_loop_cache): the axes at delta0, J of eq. 216 exactly as
 * state_complete_ax sums it, and the factorisation of the distribution matrix. */
static void loop_cache_mw(const fx_loop *L, const fx_axes_cache *ax, const fx_law_state *st,
                          fx_loop_cache *K)
{
    const fx_cluster *cl = L->cl;
    double M[9];
    int dist = loop_dist(L);
    K->ax = *ax;
    memcpy_d(K->J, st->J, 9);
    K->lu_dist = dist;
    if (dist == FX_DIST_EXACT && cl->n == 3) {
        lu3_factor(ax->A_s, &K->lu);
    } else if (dist == FX_DIST_MINNORM) {
        mw_gram(ax->A_s, cl->n, M);
        lu3_factor(M, &K->lu);
    } else {
        K->lu_dist = -1;
    }
    K->have_mw = 1;
}

/* The all-CMG run constants of fx_loop_cache (eq. 219 split by the gimbal angle): with
 * a_s = a_s0 c - a_t0 s, a_t = a_t0 c + a_s0 s and c^2 + s^2 = 1,
 *   I_t a_t a_t^T + I_s a_s a_s^T = I_s (a_s0 a_s0^T + a_t0 a_t0^T) + (I_t - I_s) a_t a_t^T,
 * so J = Jc + sum_j (I_t - I_s)_j a_tj a_tj^T with the constant
 *   Jc = I_body + sum_j [I_s (a_s0 a_s0^T + a_t0 a_t0^T) + I_g a_g a_g^T].
 * 0 (nothing cached) unless every device is a CMG. */
FX_NOINLINE int loop_cache_cmg(const fx_loop *L, fx_loop_cache *K)
{
    const fx_cluster *cl = L->cl;
    int i, j;
    if (!all_kind(cl, FX_KIND_CMG))
        return 0;
    for (i = 0; i < 9; ++i)
        K->Jc[i] = L->I_body[i];
    for (j = 0; j < cl->n; ++j) {
        const double Is = I_s_of(cl, j);
        add_outer(K->Jc, Is, cl->a_s0[j], cl->a_s0[j]);
        add_outer(K->Jc, Is, cl->a_t0[j], cl->a_t0[j]);
        add_outer(K->Jc, I_g_of(cl, j), cl->a_g[j], cl->a_g[j]);
        K->dI[j] = I_t_of(cl, j) - Is;
        K->Ig[j] = I_g_of(cl, j);
    }
    K->hh = hswr_sq_sum(cl);
    K->have_cmg = 1;
    return 1;
}

/* state_complete_ax for an all-CMG cluster from the run constants of loop_cache_cmg: J of
 * eq. 219 as Jc + sum_j (I_t - I_s) a_t a_t^T (symmetric, 6 entries per device; equal to
 * state_complete_ax's J to rounding), h_c of eq. 90 summed exactly as state_complete_ax does. */
FX_SVD_INLINE void state_complete_cmg_n(const fx_cluster *cl, const fx_loop_cache *K, fx_law_state *st,
                                        const fx_axes_cache *ax, const int n)
{
    double j00 = K->Jc[0], j01 = K->Jc[1], j02 = K->Jc[2], j11 = K->Jc[4], j12 = K->Jc[5], j22 = K->Jc[8];
    double h0 = 0.0, h1 = 0.0, h2 = 0.0;
    int j;
    for (j = 0; j < n; ++j) {
        const double at0 = ax->A_t[j], at1 = ax->A_t[n + j], at2 = ax->A_t[2 * n + j];
        const double w0 = K->dI[j] * at0, w1 = K->dI[j] * at1, w2 = K->dI[j] * at2;
        const double *ag = cl->a_g[j];
        const double Ig = K->Ig[j], hs = cl->h_swr[j], dd = st->delta_dot[j];
        j00 += w0 * at0;
        j01 += w0 * at1;
        j02 += w0 * at2;
        j11 += w1 * at1;
        j12 += w1 * at2;
        j22 += w2 * at2;
        h0 += ax->A_s[j] * hs + ag[0] * Ig * dd;
        h1 += ax->A_s[n + j] * hs + ag[1] * Ig * dd;
        h2 += ax->A_s[2 * n + j] * hs + ag[2] * Ig * dd;
    }
    st->J[0] = j00;
    st->J[1] = st->J[3] = j01;
    st->J[2] = st->J[6] = j02;
    st->J[4] = j11;
    st->J[5] = st->J[7] = j12;
    st->J[8] = j22;
    st->h_c[0] = h0;
    st->h_c[1] = h1;
    st->h_c[2] = h2;
}

FX_NOINLINE void state_complete_cmg(const fx_cluster *cl, const fx_loop_cache *K, fx_law_state *st,
                                    const fx_axes_cache *ax)
{
    state_complete_cmg_n(cl, K, st, ax, cl->n);
}

/* The closed loop's CMG Lyapunov law with SDA (eqs. 243, 262-263), eq. 311 off and omega_dot
 * neglected or given, in a warm run (K not cold, the all-CMG run constants cached, the Lyapunov
 * and steering parameters passed their checks at an earlier call): the chain law_cmg_ax ->
 * cmg_steer_ax -> cmg_BD_ax -> fx_svd3n_gram -> alpha_core -> invert_core -> cmg_finish written
 * out for this case, the same arithmetic in the same order (bit-identical outputs, tested)
 * without the argument checks and dispatch of every call.  Returns FX_OK, or non-zero when
 * anything is not in order (a non-finite state or intermediate, a singular S_22, a law error):
 * the caller then evaluates the general law, which reports it. */
FX_SVD_INLINE int law_cmg_fast(const fx_loop *L, fx_loop_cache *K, const fx_law_state *st, const fx_axes_cache *ax,
                               fx_law_out *out, const int n)
{
    const fx_cluster *cl = L->cl;
    const fx_cmg_params *pp = (const fx_cmg_params *)L->params;
    const fx_steer_params *sp = &pp->steer;
    const double *A_s = ax->A_s, *A_t = ax->A_t;
    double l_r[3], w[3], D[3 * FX_NMAX], Bt[3 * FX_NMAX], wgt[3], k_sm, k2, alpha;
    const double *U0 = K->have_U ? K->U_prev : 0;
    int i, j, k;
    /* the state's per-call entries (J, h_c follow from them) finite: x * 0 summed in four
     * partial sums (short chains; NaN for any non-finite entry in any order) */
    double z = st->t * 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
    for (i = 0; i < 3; ++i) {
        z += st->omega[i] * 0.0;
        z1 += st->omega_dot[i] * 0.0;
    }
    for (i = 0; i < 4; ++i)
        z2 += st->q[i] * 0.0;
    for (j = 0; j < n; ++j) {
        z1 += st->delta[j] * 0.0;
        z3 += st->delta_dot[j] * 0.0;
    }
    z = (z + z1) + (z2 + z3);
    if (!(z == 0.0) || lyap_core(cl, &pp->lyap, st, ax, 0, 1, l_r, &k_sm, &k2) != FX_OK)
        return -1;
    for (i = 0; i < 3; ++i)
        w[i] = st->omega[i] + pp->lyap.omega_f[i];
    if (sp->d_mode == FX_D_FULL) {                                      /* cmg_BD_ax, eq. 242 */
        for (j = 0; j < n; ++j) {
            const double h = cl->h_swr[j];
            const double as0 = A_s[j], as1 = A_s[n + j], as2 = A_s[2 * n + j];
            const double at0 = A_t[j], at1 = A_t[n + j], at2 = A_t[2 * n + j];
            const double f = 0.5 * K->dI[j];
            const double atw = at0 * w[0] + at1 * w[1] + at2 * w[2];
            const double asw = as0 * w[0] + as1 * w[1] + as2 * w[2];
            D[j] = -at0 * h + f * (as0 * atw + at0 * asw);
            D[n + j] = -at1 * h + f * (as1 * atw + at1 * asw);
            D[2 * n + j] = -at2 * h + f * (as2 * atw + at2 * asw);
        }
    } else {                                                            /* eq. 272 */
        for (j = 0; j < n; ++j) {
            const double h = cl->h_swr[j];
            D[j] = -A_t[j] * h;
            D[n + j] = -A_t[n + j] * h;
            D[2 * n + j] = -A_t[2 * n + j] * h;
        }
    }
    /* cmg_steer_ax's SVD; a non-finite U is kept too: the next call's orth3_cross rejects it
     * and starts from the identity, as cmg_steer_ax's have_U = 0 does */
    fx_svd3n_gram(D, n, U0, out->U, out->S, 0, Bt);
    memcpy_d(K->U_prev, out->U, 9);
    K->have_U = 1;
    if (sp->alpha_mode == FX_ALPHA_SIGMA && K->hh > 0.0)                /* alpha_core's eq. 282 */
        alpha = sp->alpha0 * exp(-sp->k_sigma * (3.0 * out->S[2] * out->S[2] / K->hh));
    else
        alpha = alpha_core(cl, sp->alpha_mode, sp->alpha0, sp->k_sigma, D, n, out->S, 0);
    if (!isfinite(alpha) || alpha < 0.0)
        return -1;
    if (!(out->S[1] > 0.0) || !(out->S[1] * out->S[1] > 1e-300))       /* invert_core's SDA */
        return -1;
    wgt[0] = 1.0 / (out->S[0] * out->S[0]);
    wgt[1] = 1.0 / (out->S[1] * out->S[1]);
    if (!(out->S[2] * out->S[2] + alpha > 0.0))
        return -1;
    wgt[2] = 1.0 / (out->S[2] * out->S[2] + alpha);
    for (k = 0; k < 3; ++k)
        wgt[k] *= out->U[k] * l_r[0] + out->U[3 + k] * l_r[1] + out->U[6 + k] * l_r[2];
    for (j = 0; j < n; ++j)         /* from 0 + (as invert_core's zeroed sum; -0 stays +0) */
        out->delta_dot_des[j] = ((0.0 + Bt[3 * j] * wgt[0]) + Bt[3 * j + 1] * wgt[1]) + Bt[3 * j + 2] * wgt[2];
    if (sp->omdot_mode == FX_OMDOT_NEGLECT)                             /* cmg_finish */
        zero_n(out->omega_dot, 3);
    else
        for (i = 0; i < 3; ++i)
            out->omega_dot[i] = st->omega_dot[i];
    for (j = 0; j < n; ++j) {
        const double Ig = K->Ig[j], *ag = cl->a_g[j], *om = st->omega, *od = out->omega_dot;
        const double asw = A_s[j] * om[0] + A_s[n + j] * om[1] + A_s[2 * n + j] * om[2];
        const double atw = A_t[j] * om[0] + A_t[n + j] * om[1] + A_t[2 * n + j] * om[2];
        out->delta_ddot[j] = sp->K_delta[j] * (out->delta_dot_des[j] - st->delta_dot[j]);   /* eq. 244 */
        out->g_g[j] = Ig * out->delta_ddot[j] + Ig * (ag[0] * od[0] + ag[1] * od[1] + ag[2] * od[2])
                    - (K->dI[j] * asw - cl->h_swr[j]) * atw;                                /* eq. 245 */
    }
    /* delta_dot_des, g_g, delta_ddot finite.  D needs no check of its own here: it is made of
     * the finite axes, w (omega checked above, omega_f at the run's first call) and the run's
     * constants, and |D| <~ |J| |omega|, which lyap_core has just found finite (a non-finite D
     * would anyway leave S, U and so delta_dot_des non-finite) */
    z = 0.0;
    z1 = 0.0;
    z2 = 0.0;
    for (j = 0; j < n; ++j) {       /* as above, three partial sums */
        z += out->delta_dot_des[j] * 0.0;
        z1 += out->g_g[j] * 0.0;
        z2 += out->delta_ddot[j] * 0.0;
    }
    if (!((z + z1) + z2 == 0.0))
        return -1;
    zero_n(out->hc_dot, 3);
    zero_n(out->g_w, n);
    for (i = 0; i < 3; ++i)
        out->l_r[i] = l_r[i];
    out->alpha = alpha;
    out->F = 0.0;
    out->dF = 0.0;
    out->k_sm = k_sm;
    out->k2 = k2;
    return FX_OK;
}

/* law_cmg_fast applies: CMG family, SDA, eq. 311 off, omega_dot neglected or given, D of eq.
 * 242 or 272, the all-CMG run constants cached in a warm run whose parameters passed their
 * checks (K->lyap_ok), and K->general not set */
static int cmg_fast_ok(const fx_loop *L, const fx_loop_cache *K)
{
    const fx_steer_params *sp;
    if (!K || K->cold || K->general || !K->have_cmg || !K->lyap_ok || !K->out_clean || L->family != FX_FAM_CMG
        || !L->params)
        return 0;
    sp = &((const fx_cmg_params *)L->params)->steer;
    return sp->inverse == FX_INV_SDA && sp->spc == FX_SPC_OFF
           && (sp->omdot_mode == FX_OMDOT_NEGLECT || sp->omdot_mode == FX_OMDOT_GIVEN)
           && (sp->d_mode == FX_D_FULL || sp->d_mode == FX_D_APPROX);
}

/* The closed loop's omega_dot for FX_OMDOT_GIVEN: the backward difference of omega between the
 * last two law calls at distinct times (a lagged estimate; the first call: 0), and the time and
 * omega of this call kept for the next.  One division per call, not three; a step so short
 * that 1/dt overflows (dt < 2^-1024) divides, as dt's reciprocal would turn a zero difference
 * into NaN. */
FX_SVD_INLINE void loop_omega_dot(fx_loop *L, fx_law_state *st, double t)
{
    int i;
    if (L->have_prev && t > L->t_prev) {
        const double dt = t - L->t_prev, rdt = 1.0 / dt;
        if (rdt < HUGE_VAL)
            for (i = 0; i < 3; ++i)
                st->omega_dot[i] = (st->omega[i] - L->omega_prev[i]) * rdt;
        else
            for (i = 0; i < 3; ++i)
                st->omega_dot[i] = (st->omega[i] - L->omega_prev[i]) / dt;
    } else if (!L->have_prev) {
        zero_n(st->omega_dot, 3);
    }
    if (!L->have_prev || t != L->t_prev) {
        L->t_prev = t;
        for (i = 0; i < 3; ++i)
            L->omega_prev[i] = st->omega[i];
        L->have_prev = 1;
    }
}

/* fx_loop_law_cached for an all-CMG cluster once its run constants are cached (K->have_cmg,
 * not cold; called after fx_loop_law_cached's argument checks): the same steps in the same
 * order -- the state from x and velocities(), the backward-difference omega_dot, the axes, J
 * from Jc, the law (law_cmg_fast where it applies), the gimbal torques into u -- with device
 * j the j-th gimbal (no per-device kind dispatch), kept out of fx_loop_law_cached so that the
 * wheels' path there stays as it was. */
FX_SVD_INLINE int loop_law_cmg_n(fx_loop *L, fx_loop_cache *K, double t, const double *x, double *u, const int n)
{
    const fx_cluster *cl = L->cl;
    fx_law_state *st = &L->st;
    fx_axes_cache axl;
    int rc, j, i, nz = K->out_clean ? n : FX_NMAX, called = 1;
    zero_n(u, L->nu);
    L->ncalls++;
    rc = L->velocities(x, L->p, L->vbar, L->vwork);
    if (rc) {
        L->rc = FX_EMODEL;
        return FX_EMODEL;
    }
    st->t = t;
    for (i = 0; i < 3; ++i)
        st->omega[i] = L->vbar[L->v_omega + i];
    for (i = 0; i < 4; ++i)
        st->q[i] = (L->x_q >= 0) ? x[L->x_q + i] : (i == 0 ? 1.0 : 0.0);
    for (j = 0; j < n; ++j) {
        st->delta[j] = x[L->x_delta + j];
        st->delta_dot[j] = L->vbar[L->v_ddot + j];
        st->h_w[j] = 0.0;
    }
    loop_omega_dot(L, st, t);
    axes_st_warm(cl, K, st->delta, axl.A_s, axl.A_t, n);
    state_complete_cmg_n(cl, K, st, &axl, n);
    switch (L->family) {
    case FX_FAM_MW:
        rc = law_mw_ax(cl, (const fx_mw_params *)L->params, st, &axl, 0, nz, K->lyap_ok, 0, &L->out);
        break;
    case FX_FAM_CMG:
        if (cmg_fast_ok(L, K) && law_cmg_fast(L, K, st, &axl, &L->out, n) == FX_OK)
            rc = FX_OK;
        else
            rc = law_cmg_ax(cl, (const fx_cmg_params *)L->params, st, &axl, nz, K->lyap_ok, &L->out, K);
        break;
    case FX_FAM_OPENLOOP:
        rc = law_openloop_ax(cl, (const fx_ol_params *)L->params, st, &axl, 0, nz, 0, &L->out, K);
        break;
    default:
        rc = FX_EARG;
        called = 0;
    }
    L->rc = rc;
    if (called)
        K->out_clean = 1;
    if (rc == FX_OK && (L->family == FX_FAM_MW || L->family == FX_FAM_CMG))
        K->lyap_ok = 1;
    if (rc)
        return rc;
    if (L->u_gg >= 0)
        for (j = 0; j < n; ++j)
            u[L->u_gg + j] = L->out.g_g[j];
    return FX_OK;
}

/* loop_law_cmg_n compiled once for the common cluster size (4: the pyramids, hubble; loops
 * unrolled, the same operations in the same order) and once for any n */
FX_NOINLINE int loop_law_cmg(fx_loop *L, fx_loop_cache *K, double t, const double *x, double *u)
{
    if (L->cl->n == 4)
        return loop_law_cmg_n(L, K, t, x, u, 4);
    return loop_law_cmg_n(L, K, t, x, u, L->cl->n);
}

int fx_loop_law(void *ctx, double t, const double *x, double *u)
{
    return fx_loop_law_cached(ctx, 0, t, x, u);
}

int fx_loop_law_cached(void *ctx, fx_loop_cache *K, double t, const double *x, double *u)
{
    fx_loop *L = (fx_loop *)ctx;
    const fx_cluster *cl;
    fx_law_state *st;
    fx_axes_cache axl;             /* the axes at st->delta: once for state completion and law */
    const fx_axes_cache *ax = &axl;
    const fx_lu3 *lu = 0;
    int rc, j, i, g = 0, s = 0, nz = FX_NMAX, called = 1, st_ok = 0, wheels;
    if (!L || !L->cl || !cluster_ok(L->cl) || !L->velocities || !u || L->nu < 0)
        return FX_EARG;
    if (K && K->have_cmg && !K->cold)
        return loop_law_cmg(L, K, t, x, u);
    cl = L->cl;
    st = &L->st;
    zero_n(u, L->nu);
    L->ncalls++;
    rc = L->velocities(x, L->p, L->vbar, L->vwork);
    if (rc) {
        L->rc = FX_EMODEL;
        return FX_EMODEL;
    }
    st->t = t;
    for (i = 0; i < 3; ++i)
        st->omega[i] = L->vbar[L->v_omega + i];
    for (i = 0; i < 4; ++i)
        st->q[i] = (L->x_q >= 0) ? x[L->x_q + i] : (i == 0 ? 1.0 : 0.0);
    /* all wheels with the run constants cached (K->st_const_ok): delta = delta0, delta_dot = 0
     * and J stand in st from the call that cached them; only h_w is read from x */
    wheels = K && K->have_mw && K->st_const_ok;
    if (wheels)
        for (j = 0; j < cl->n; ++j)
            st->h_w[j] = x[L->x_hswa + j];
    for (j = 0; !wheels && j < cl->n; ++j) {
        int gimballed = (cl->kind[j] == FX_KIND_CMG || cl->kind[j] == FX_KIND_GMW);
        int spin = (cl->kind[j] == FX_KIND_MW || cl->kind[j] == FX_KIND_GMW);
        if (gimballed) {
            st->delta[j] = x[L->x_delta + g];
            st->delta_dot[j] = L->vbar[L->v_ddot + g];
        } else {
            st->delta[j] = cl->delta0[j];
            st->delta_dot[j] = 0.0;
        }
        st->h_w[j] = spin ? x[L->x_hswa + s] : 0.0;
        g += gimballed;
        s += spin;
    }
    loop_omega_dot(L, st, t);
    if (K && K->have_mw) {
        /* all MW: delta = delta0 in every call, so the axes and J are the run's constants;
         * h_c = A_s h_swa (eq. 217) summed as state_complete_ax does */
        ax = &K->ax;
        if (!wheels)
            memcpy_d(st->J, K->J, 9);
        {
            /* in registers (st->h_c and st->h_w may alias for the compiler), same sums */
            const int n = cl->n;
            double h0 = 0.0, h1 = 0.0, h2 = 0.0;
            for (j = 0; j < n; ++j) {
                const double hw = st->h_w[j];
                h0 += ax->A_s[j] * hw;
                h1 += ax->A_s[n + j] * hw;
                h2 += ax->A_s[2 * n + j] * hw;
            }
            st->h_c[0] = h0;
            st->h_c[1] = h1;
            st->h_c[2] = h2;
        }
        /* the per-call part of state_finite (J, delta, delta_dot: checked when cached); not
         * finite: the law makes the full check and reports it as without the cache */
        st_ok = wheels && isfinite(st->t) && finite_n(st->omega, 3) && finite_n(st->q, 4)
                && finite_n(st->h_c, 3) && finite_n(st->h_w, cl->n) && finite_n(st->omega_dot, 3);
        if (K->lu_dist >= 0 && K->lu_dist == loop_dist(L))
            lu = &K->lu;
        rc = FX_OK;
    } else if (K && !K->cold && (K->have_cmg || loop_cache_cmg(L, K))) {
        axes_st(cl, st->delta, axl.A_s, axl.A_t);            /* all CMG: J from the run's Jc */
        state_complete_cmg(cl, K, st, &axl);
        rc = FX_OK;
    } else {
        fx_axes(cl, st->delta, axl.A_s, axl.A_t, 0);
        rc = state_complete_ax(cl, L->I_body, st, &axl);
        if (!rc && K && all_kind(cl, FX_KIND_MW))
            loop_cache_mw(L, &axl, st, K);
    }
    if (K && K->out_clean)
        nz = cl->n;
    if (!rc) {
        switch (L->family) {
        case FX_FAM_MW:
            rc = law_mw_ax(cl, (const fx_mw_params *)L->params, st, ax, lu, nz, K && K->lyap_ok, st_ok, &L->out);
            break;
        case FX_FAM_CMG:
            rc = law_cmg_ax(cl, (const fx_cmg_params *)L->params, st, ax, nz, K && K->lyap_ok, &L->out, K);
            break;
        case FX_FAM_OPENLOOP:
            rc = law_openloop_ax(cl, (const fx_ol_params *)L->params, st, ax, lu, nz, st_ok, &L->out, K);
            break;
        default:
            rc = FX_EARG;
            called = 0;
        }
    } else {
        called = 0;
    }
    L->rc = rc;
    if (K && called)
        K->out_clean = 1;
    if (K && rc == FX_OK && (L->family == FX_FAM_MW || L->family == FX_FAM_CMG))
        K->lyap_ok = 1;        /* the Lyapunov parameters passed lyap_core's checks (constant in a run) */
    if (K && K->have_mw && !K->st_const_ok && finite_n(st->J, 9) && finite_n(st->delta, cl->n)
        && finite_n(st->delta_dot, cl->n))
        K->st_const_ok = 1;    /* st's run constants are finite, and stay in st from now on */      /* the law zeroed all of L->out (at its start or on an error path) */
    if (rc)
        return rc;
    if (wheels) {                       /* all MW: device j is the j-th spin input */
        if (L->u_gw >= 0)
            for (j = 0; j < cl->n; ++j)
                u[L->u_gw + j] = L->out.g_w[j];
        return FX_OK;
    }
    g = s = 0;
    for (j = 0; j < cl->n; ++j) {
        int gimballed = (cl->kind[j] == FX_KIND_CMG || cl->kind[j] == FX_KIND_GMW);
        int spin = (cl->kind[j] == FX_KIND_MW || cl->kind[j] == FX_KIND_GMW);
        if (gimballed && L->u_gg >= 0)
            u[L->u_gg + g] = L->out.g_g[j];
        if (spin && L->u_gw >= 0)
            u[L->u_gw + s] = L->out.g_w[j];
        g += gimballed;
        s += spin;
    }
    return FX_OK;
}

size_t fx_laws_sizeof(int which)
{
    switch (which) {
    case 0: return sizeof(fx_cluster);
    case 1: return sizeof(fx_law_state);
    case 2: return sizeof(fx_lyap_params);
    case 3: return sizeof(fx_law_out);
    case 4: return sizeof(fx_mw_params);
    case 5: return sizeof(fx_steer_params);
    case 6: return sizeof(fx_cmg_params);
    case 7: return sizeof(fx_ol_params);
    case 8: return sizeof(fx_loop);
    case 9: return sizeof(fx_loop_cache);
    default: return 0;
    }
}
