/*
 * flexmex runtime -- RK4 and Dormand-Prince 5(4).  See integrate.h.
 *
 * DP5 tableau, error weights and dense-output coefficients: J. R. Dormand, P. J. Prince,
 * J. Comput. Appl. Math. 6 (1980); E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, 2nd ed., Sec. II.4-II.6 (code DOPRI5): PI step-size control
 * (II.4, beta = 0.04), starting step (II.4), continuous extension of order 4 (II.6).
 */
#include "integrate.h"

#include <math.h>

/* ------------------------------------------------------------------ helpers */

/* 1 if every a[i] is finite: a*0.0 is 0 for finite a, NaN for NaN and +-Inf (branch-free, four
 * independent sums that the compiler can keep in one vector register) */
static int finite_n(const double *restrict a, int n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int i;
    for (i = 0; i + 4 <= n; i += 4) {
        s0 += a[i] * 0.0;
        s1 += a[i + 1] * 0.0;
        s2 += a[i + 2] * 0.0;
        s3 += a[i + 3] * 0.0;
    }
    for (; i < n; ++i)
        s0 += a[i] * 0.0;
    return (s0 + s1) + (s2 + s3) == 0.0;
}

static void copy_n(double *dst, const double *src, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        dst[i] = src[i];
}

static int sys_ok(const fx_system *s)
{
    return s && s->nx > 0 && s->nu >= 0 && s->rhs;
}

/* tell the law where the step whose stages follow starts (fx_system.t_step) */
static void mark_step(const fx_system *s, double t)
{
    if (s->t_step)
        *s->t_step = t;
}

/* u = law(t, x) (or the constant input) */
static int eval_u(const fx_system *s, double t, const double *x, double *u, fx_int_stats *st)
{
    int i, rc;
    if (!s->law) {
        for (i = 0; i < s->nu; ++i)
            u[i] = s->u_const ? s->u_const[i] : 0.0;
        return 0;
    }
    st->nlaw++;
    rc = s->law(s->law_ctx, t, x, u);
    if (rc) {
        st->rc_law = rc;
        return FX_INT_ELAW;
    }
    return 0;
}

static int eval_f(const fx_system *s, const double *x, const double *u, double *f, fx_int_stats *st)
{
    int rc;
    st->nrhs++;
    rc = s->rhs(x, u, s->p, f, s->rhs_work);
    if (rc) {
        st->rc_rhs = rc;
        return FX_INT_ERHS;
    }
    return 0;
}

/* u = law(t, x), f = rhs(x, u) through the fused callback (fx_system.law_deriv, s->law set) */
static int eval_lr(const fx_system *s, double t, const double *x, double *u, double *f, fx_int_stats *st)
{
    int rc, law_failed = 0;
    st->nlaw++;
    st->nrhs++;
    rc = s->law_deriv(s->law_ctx, t, x, u, f, &law_failed);
    if (rc) {
        if (law_failed) {
            st->nrhs--;                 /* as eval_cl: the rhs was not reached */
            st->rc_law = rc;
            return FX_INT_ELAW;
        }
        st->rc_rhs = rc;
        return FX_INT_ERHS;
    }
    return 0;
}

/* closed-loop derivative: u = law(t, x), f = rhs(x, u) */
static int eval_cl(const fx_system *s, double t, const double *x, double *u, double *f, fx_int_stats *st)
{
    int rc = eval_u(s, t, x, u, st);
    if (rc)
        return rc;
    return eval_f(s, x, u, f, st);
}

static void stats_init(fx_int_stats *st)
{
    st->nsteps = st->naccept = st->nreject = st->nrhs = st->nlaw = 0;
    st->t = 0.0;
    st->h_last = 0.0;
    st->rc_rhs = st->rc_law = 0;
}

/* ------------------------------------------------------------------ RK4 */

/* xt = x + a k, element by element (a = dt/2 or dt: the same products and sums as
 * x[i] + 0.5 * dt * k[i]), four at a time so that the compiler's straight-line vectorizer
 * turns each group into one vector operation (the same IEEE operations per element) */
static void rk4_stage_x(double *restrict xt, const double *restrict x, double a, const double *restrict k, int n)
{
    int i;
    for (i = 0; i + 4 <= n; i += 4) {
        xt[i] = x[i] + a * k[i];
        xt[i + 1] = x[i + 1] + a * k[i + 1];
        xt[i + 2] = x[i + 2] + a * k[i + 2];
        xt[i + 3] = x[i + 3] + a * k[i + 3];
    }
    for (; i < n; ++i)
        xt[i] = x[i] + a * k[i];
}

/* x += h6 (k1 + 2 k2 + 2 k3 + k4), h6 = dt / 6, in that order of operations, four at a time;
 * returns finite_n of the new x (the same test, in the same pass) */
#define RK4_X(i, s) x[i] += h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]), s += x[i] * 0.0
static int rk4_step_x(double *restrict x, double h6, const double *restrict k1, const double *restrict k2,
                      const double *restrict k3, const double *restrict k4, int n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int i;
    for (i = 0; i + 4 <= n; i += 4) {
        RK4_X(i, s0);
        RK4_X(i + 1, s1);
        RK4_X(i + 2, s2);
        RK4_X(i + 3, s3);
    }
    for (; i < n; ++i)
        RK4_X(i, s0);
    return (s0 + s1) + (s2 + s3) == 0.0;
}
#undef RK4_X

size_t fx_rk4_work_size(int nx, int nu)
{
    return (size_t)(5 * (nx > 0 ? nx : 0) + (nu > 0 ? nu : 0));
}

int fx_rk4(const fx_system *sys, int hold, double t0, double dt, long nsteps, double *x,
           long every, double *tout, double *xout, double *uout,
           double *work, size_t nwork, fx_int_stats *stats)
{
    fx_int_stats local;
    fx_int_stats *st = stats ? stats : &local;
    double *k1, *k2, *k3, *k4, *xt, *u;
    long n, row = 0;
    int nx, nu, rc, rc1, law, fused, fin;
    stats_init(st);
    st->t = t0;
    if (!sys_ok(sys) || !x || nsteps < 0 || !isfinite(t0) || !isfinite(dt)
        || (hold != FX_HOLD_STAGE && hold != FX_HOLD_STEP))
        return FX_INT_EARG;
    nx = sys->nx;
    nu = sys->nu;
    if (!work || nwork < fx_rk4_work_size(nx, nu))
        return FX_INT_EWORK;
    k1 = work;
    k2 = k1 + nx;
    k3 = k2 + nx;
    k4 = k3 + nx;
    xt = k4 + nx;
    u = xt + nx;             /* nu doubles */
    if (!finite_n(x, nx))
        return FX_INT_ENONFINITE;
    /* with no law u is the constant input, set once (the rhs does not write it) and the same at
     * every step and stage */
    law = sys->law != 0;
    fused = law && sys->law_deriv != 0;
    for (n = 0; n <= nsteps; ++n) {
        double t = t0 + (double)n * dt;
        int store = (every > 0) && (n % every == 0);
        if (n == nsteps && !store)
            break;
        /* the input at (t, x): needed for the stage-1 derivative and for output (with
         * law_deriv: both in one call) */
        mark_step(sys, t);
        rc1 = 0;
        if (n < nsteps && fused) {
            rc1 = eval_lr(sys, t, x, u, k1, st);
            if (rc1 == FX_INT_ELAW)
                return rc1;             /* (an rhs failure returns below, the row stored as without law_deriv) */
        } else if (law ? (n < nsteps || (store && uout)) : n == 0) {
            rc = eval_u(sys, t, x, u, st);
            if (rc)
                return rc;
        }
        if (store) {
            if (tout)
                tout[row] = t;
            if (xout)
                copy_n(xout + (size_t)row * (size_t)nx, x, nx);
            if (uout)
                copy_n(uout + (size_t)row * (size_t)nu, u, nu);
            ++row;
        }
        if (n == nsteps)
            break;
        /* stage 1 */
        rc = fused ? rc1 : eval_f(sys, x, u, k1, st);
        if (rc)
            return rc;
        rk4_stage_x(xt, x, 0.5 * dt, k1, nx);
        /* stage 2 */
        if (hold == FX_HOLD_STAGE && fused)
            rc = eval_lr(sys, t + 0.5 * dt, xt, u, k2, st);
        else if (hold == FX_HOLD_STAGE && law)
            rc = eval_cl(sys, t + 0.5 * dt, xt, u, k2, st);
        else
            rc = eval_f(sys, xt, u, k2, st);
        if (rc)
            return rc;
        rk4_stage_x(xt, x, 0.5 * dt, k2, nx);
        /* stage 3 */
        if (hold == FX_HOLD_STAGE && fused)
            rc = eval_lr(sys, t + 0.5 * dt, xt, u, k3, st);
        else if (hold == FX_HOLD_STAGE && law)
            rc = eval_cl(sys, t + 0.5 * dt, xt, u, k3, st);
        else
            rc = eval_f(sys, xt, u, k3, st);
        if (rc)
            return rc;
        rk4_stage_x(xt, x, dt, k3, nx);
        /* stage 4 */
        if (hold == FX_HOLD_STAGE && fused)
            rc = eval_lr(sys, t + dt, xt, u, k4, st);
        else if (hold == FX_HOLD_STAGE && law)
            rc = eval_cl(sys, t + dt, xt, u, k4, st);
        else
            rc = eval_f(sys, xt, u, k4, st);
        if (rc)
            return rc;
        fin = rk4_step_x(x, dt / 6.0, k1, k2, k3, k4, nx);
        st->nsteps++;
        st->naccept++;
        st->t = t + dt;
        if (!fin)
            return FX_INT_ENONFINITE;
    }
    st->t = t0 + (double)nsteps * dt;
    st->h_last = dt;
    return FX_INT_OK;
}

/* ------------------------------------------------------------------ DP5 */

/* Dormand-Prince 5(4) coefficients */
static const double C2 = 1.0 / 5.0, C3 = 3.0 / 10.0, C4 = 4.0 / 5.0, C5 = 8.0 / 9.0;
static const double A21 = 1.0 / 5.0;
static const double A31 = 3.0 / 40.0, A32 = 9.0 / 40.0;
static const double A41 = 44.0 / 45.0, A42 = -56.0 / 15.0, A43 = 32.0 / 9.0;
static const double A51 = 19372.0 / 6561.0, A52 = -25360.0 / 2187.0, A53 = 64448.0 / 6561.0,
                    A54 = -212.0 / 729.0;
static const double A61 = 9017.0 / 3168.0, A62 = -355.0 / 33.0, A63 = 46732.0 / 5247.0,
                    A64 = 49.0 / 176.0, A65 = -5103.0 / 18656.0;
static const double A71 = 35.0 / 384.0, A73 = 500.0 / 1113.0, A74 = 125.0 / 192.0,
                    A75 = -2187.0 / 6784.0, A76 = 11.0 / 84.0;
/* error: b - b_hat */
static const double E1 = 71.0 / 57600.0, E3 = -71.0 / 16695.0, E4 = 71.0 / 1920.0,
                    E5 = -17253.0 / 339200.0, E6 = 22.0 / 525.0, E7 = -1.0 / 40.0;
/* dense output (Hairer's DOPRI5 contd5) */
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;

void fx_dp5_defaults(fx_dp5_opts *o)
{
    o->rtol = 1e-6;
    o->atol = 1e-9;
    o->atol_vec = 0;
    o->h0 = 0.0;
    o->hmax = 0.0;
    o->hmin = 0.0;
    o->max_steps = 100000;
    o->safety = 0.9;
    o->fac_min = 0.2;
    o->fac_max = 10.0;
    o->beta = 0.04;
}

size_t fx_dp5_work_size(int nx, int nu)
{
    return (size_t)(11 * (nx > 0 ? nx : 0) + (nu > 0 ? nu : 0));
}

static double sk_of(const fx_dp5_opts *o, int i, double a, double b)
{
    double at = o->atol_vec ? o->atol_vec[i] : o->atol;
    double m = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    return at + o->rtol * m;
}

/* Hairer's starting step (II.4): f0 = f(t0, x0) given; uses y1, f1 as scratch */
static int dp5_hinit(const fx_system *s, const fx_dp5_opts *o, double t0, const double *x,
                     const double *f0, double hmax, double *y1, double *f1, double *u,
                     fx_int_stats *st, double *h_out)
{
    int nx = s->nx, i, rc;
    double dnf = 0.0, dny = 0.0, h, der2 = 0.0, der12, h1;
    for (i = 0; i < nx; ++i) {
        double sk = sk_of(o, i, x[i], x[i]);
        dnf += (f0[i] / sk) * (f0[i] / sk);
        dny += (x[i] / sk) * (x[i] / sk);
    }
    if (dnf <= 1e-10 || dny <= 1e-10)
        h = 1e-6;
    else
        h = 0.01 * sqrt(dny / dnf);
    if (h > hmax)
        h = hmax;
    for (i = 0; i < nx; ++i)
        y1[i] = x[i] + h * f0[i];
    rc = eval_cl(s, t0 + h, y1, u, f1, st);
    if (rc)
        return rc;
    for (i = 0; i < nx; ++i) {
        double sk = sk_of(o, i, x[i], x[i]);
        double d = (f1[i] - f0[i]) / sk;
        der2 += d * d;
    }
    der2 = sqrt(der2 / nx) / h;
    der12 = der2 > sqrt(dnf / nx) ? der2 : sqrt(dnf / nx);
    if (der12 <= 1e-15) {
        h1 = h * 1e-3;
        if (h1 < 1e-6)
            h1 = 1e-6;
    } else {
        h1 = pow(0.01 / der12, 1.0 / 5.0);
    }
    h = (100.0 * h < h1) ? 100.0 * h : h1;
    if (h > hmax)
        h = hmax;
    *h_out = h;
    return 0;
}

int fx_dp5(const fx_system *sys, const fx_dp5_opts *opts, double t0, double *x,
           const double *tout, long nt, double *xout, double *uout,
           double *work, size_t nwork, fx_int_stats *stats)
{
    fx_int_stats local;
    fx_int_stats *st = stats ? stats : &local;
    fx_dp5_opts o;
    double *k1, *k2, *k3, *k4, *k5, *k6, *k7, *yt, *y1, *r5, *ye, *u;
    double t, t_end, h, hmax, facold = 1e-4, expo1;
    long k, iout = 0;
    int nx, nu, i, rc, reject = 0, last = 0;
    stats_init(st);
    st->t = t0;
    if (!sys_ok(sys) || !x || !tout || nt < 1 || !isfinite(t0))
        return FX_INT_EARG;
    if (opts)
        o = *opts;
    else
        fx_dp5_defaults(&o);
    nx = sys->nx;
    nu = sys->nu;
    if (!(o.rtol >= 0.0) || !(o.atol >= 0.0) || (o.rtol == 0.0 && o.atol == 0.0 && !o.atol_vec))
        return FX_INT_EARG;
    if (o.atol_vec)
        for (i = 0; i < nx; ++i)
            if (!(o.atol_vec[i] >= 0.0) || (o.atol_vec[i] == 0.0 && o.rtol == 0.0))
                return FX_INT_EARG;
    if (o.max_steps <= 0)
        o.max_steps = 100000;
    if (!(o.safety > 0.0 && o.safety < 1.0))
        o.safety = 0.9;
    if (!(o.fac_min > 0.0 && o.fac_min <= 1.0))
        o.fac_min = 0.2;
    if (!(o.fac_max >= 1.0))
        o.fac_max = 10.0;
    if (!(o.beta >= 0.0 && o.beta <= 0.2))
        o.beta = 0.04;
    for (k = 0; k < nt; ++k)
        if (!isfinite(tout[k]) || tout[k] < t0 || (k > 0 && tout[k] < tout[k - 1]))
            return FX_INT_EARG;
    if (!work || nwork < fx_dp5_work_size(nx, nu))
        return FX_INT_EWORK;
    if (!finite_n(x, nx))
        return FX_INT_EARG;
    k1 = work;
    k2 = k1 + nx;
    k3 = k2 + nx;
    k4 = k3 + nx;
    k5 = k4 + nx;
    k6 = k5 + nx;
    k7 = k6 + nx;
    yt = k7 + nx;
    y1 = yt + nx;
    r5 = y1 + nx;
    ye = r5 + nx;
    u = ye + nx;
    t = t0;
    t_end = tout[nt - 1];
    hmax = (o.hmax > 0.0) ? o.hmax : (t_end - t0);
    expo1 = 0.2 - o.beta * 0.75;

    /* outputs at t0 */
    mark_step(sys, t0);
    while (iout < nt && tout[iout] == t0) {
        if (xout)
            copy_n(xout + (size_t)iout * (size_t)nx, x, nx);
        if (uout) {
            rc = eval_u(sys, t0, x, uout + (size_t)iout * (size_t)nu, st);
            if (rc)
                return rc;
        }
        ++iout;
    }
    if (t_end == t0) {
        st->t = t0;
        return FX_INT_OK;
    }
    rc = eval_cl(sys, t, x, u, k1, st);
    if (rc)
        return rc;
    if (o.h0 > 0.0) {
        h = o.h0;
    } else {
        rc = dp5_hinit(sys, &o, t, x, k1, hmax, y1, k2, u, st, &h);
        if (rc)
            return rc;
    }
    if (h > hmax)
        h = hmax;

    for (;;) {
        double err = 0.0, fac11, fac, hnew, hmin;
        if (st->nsteps >= o.max_steps) {
            st->t = t;
            st->h_last = h;
            return FX_INT_EMAXSTEPS;
        }
        hmin = (o.hmin > 0.0) ? o.hmin : 1e-14 * (fabs(t) > 1.0 ? fabs(t) : 1.0);
        if (h < hmin) {
            st->t = t;
            st->h_last = h;
            return FX_INT_ESTEP;
        }
        if (t + 1.01 * h >= t_end) {     /* clip to land on t_end */
            h = t_end - t;
            last = 1;
        } else {
            last = 0;
        }
        st->nsteps++;
        mark_step(sys, t);
        /* stages 2..7, the law evaluated at each */
        for (i = 0; i < nx; ++i)
            yt[i] = x[i] + h * A21 * k1[i];
        if ((rc = eval_cl(sys, t + C2 * h, yt, u, k2, st)))
            return rc;
        for (i = 0; i < nx; ++i)
            yt[i] = x[i] + h * (A31 * k1[i] + A32 * k2[i]);
        if ((rc = eval_cl(sys, t + C3 * h, yt, u, k3, st)))
            return rc;
        for (i = 0; i < nx; ++i)
            yt[i] = x[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        if ((rc = eval_cl(sys, t + C4 * h, yt, u, k4, st)))
            return rc;
        for (i = 0; i < nx; ++i)
            yt[i] = x[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        if ((rc = eval_cl(sys, t + C5 * h, yt, u, k5, st)))
            return rc;
        for (i = 0; i < nx; ++i)
            yt[i] = x[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        if ((rc = eval_cl(sys, t + h, yt, u, k6, st)))
            return rc;
        for (i = 0; i < nx; ++i)
            y1[i] = x[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        if ((rc = eval_cl(sys, t + h, y1, u, k7, st)))
            return rc;
        for (i = 0; i < nx; ++i) {
            double e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            double sk = sk_of(&o, i, x[i], y1[i]);
            err += (e / sk) * (e / sk);
        }
        err = sqrt(err / nx);
        if (!isfinite(err)) {            /* treat as a (severe) rejection */
            st->nreject++;
            h *= 0.1;
            reject = 1;
            continue;
        }
        /* step-size ratio: PI controller (Hairer II.4; beta = 0 gives the standard one) */
        fac11 = pow(err, expo1);
        fac = fac11 / pow(facold, o.beta);
        fac = fac / o.safety;
        if (fac < 1.0 / o.fac_max)
            fac = 1.0 / o.fac_max;
        if (fac > 1.0 / o.fac_min)
            fac = 1.0 / o.fac_min;
        hnew = h / fac;
        if (err <= 1.0) {
            /* accepted: dense output for the tout in (t, t + h] */
            double tn = last ? t_end : t + h;
            int have_r5 = 0;
            facold = err > 1e-4 ? err : 1e-4;
            st->naccept++;
            while (iout < nt && tout[iout] <= tn) {
                double *xo = xout ? xout + (size_t)iout * (size_t)nx : ye;
                if (tout[iout] == tn) {
                    copy_n(xo, y1, nx);
                } else {
                    double th = (tout[iout] - t) / h, th1 = 1.0 - th;
                    if (!have_r5) {
                        for (i = 0; i < nx; ++i)
                            r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i]
                                         + D6 * k6[i] + D7 * k7[i]);
                        have_r5 = 1;
                    }
                    for (i = 0; i < nx; ++i) {
                        double ydiff = y1[i] - x[i];
                        double bspl = h * k1[i] - ydiff;
                        double r4 = ydiff - h * k7[i] - bspl;
                        xo[i] = x[i] + th * (ydiff + th1 * (bspl + th * (r4 + th1 * r5[i])));
                    }
                }
                if (uout) {
                    mark_step(sys, tout[iout]);
                    rc = eval_u(sys, tout[iout], xo, uout + (size_t)iout * (size_t)nu, st);
                    if (rc)
                        return rc;
                }
                ++iout;
            }
            copy_n(k1, k7, nx);          /* FSAL */
            copy_n(x, y1, nx);
            t = tn;
            if (fabs(hnew) > hmax)
                hnew = hmax;
            if (reject && hnew > h)
                hnew = h;
            reject = 0;
            st->t = t;
            st->h_last = h;
            if (last || iout >= nt) {
                st->h_last = hnew;
                return FX_INT_OK;
            }
            h = hnew;
        } else {
            /* rejected */
            double f2 = fac11 / o.safety;
            if (f2 > 1.0 / o.fac_min)    /* shrink at most by fac_min */
                f2 = 1.0 / o.fac_min;
            hnew = h / f2;
            reject = 1;
            st->nreject++;
            h = hnew;
        }
    }
}

size_t fx_integrate_sizeof(int which)
{
    switch (which) {
    case 0: return sizeof(fx_system);
    case 1: return sizeof(fx_dp5_opts);
    case 2: return sizeof(fx_int_stats);
    default: return 0;
    }
}
