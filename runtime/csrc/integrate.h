/*
 * flexmex runtime -- fixed-step RK4 and adaptive Dormand-Prince 5(4) with dense output.
 *
 * C99, no allocation, no mutable globals, <math.h> only.  Generic over the generated
 * model's right-hand side (docs/INTERFACES.md)
 *     int rhs(const double *x, const double *u, const double *p, double *xdot, double *work)
 * and a control callback evaluated by the integrator
 *     int law(void *ctx, double t, const double *x, double *u)
 * (laws.h: fx_loop_law is such a callback).  All buffers are caller-owned; sizes are
 * arguments and are checked.
 *
 * Where the control law is evaluated (zero-order hold):
 *  - RK4, FX_HOLD_STAGE: the law is evaluated at every stage (t_i, x_i), i.e. the closed
 *    loop u = law(t, x) is integrated as one smooth ODE; 4th order for smooth laws.
 *  - RK4, FX_HOLD_STEP: the law is evaluated once at the start of each step and u is held
 *    over the step (a sampled controller with sample time dt, zero-order hold); the
 *    integration is then exact-order for the held-input ODE, but the loop is a sampled one.
 *  - DP5 always evaluates the law at each of its stages, so the integrated ODE is the smooth
 *    closed loop and the error estimate is meaningful.  (The last stage doubles as the first
 *    stage of the next step, FSAL, with the law evaluated at the same (t, x).)
 * Laws with memory (fx_loop with FX_OMDOT_GIVEN) see stage times that are not monotone
 * across rejected steps; the law must tolerate that.
 *
 * Return codes: FX_INT_OK = 0 or a negative FX_INT_E*; the rhs / law codes of a failing call
 * are reported in fx_int_stats.rc_rhs / rc_law.
 */
#ifndef FLEXMEX_INTEGRATE_H
#define FLEXMEX_INTEGRATE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef int (*fx_rhs_fn)(const double *x, const double *u, const double *p, double *xdot, double *work);
typedef int (*fx_law_fn)(void *ctx, double t, const double *x, double *u);
/* u = law(t, x) and xdot = rhs(x, u) in one call (fx_system.law_deriv); returns 0, or the code of
 * the failing part with *law_failed = 1 (the law) or 0 (the rhs) */
typedef int (*fx_law_deriv_fn)(void *ctx, double t, const double *x, double *u, double *xdot, int *law_failed);

#define FX_INT_OK 0
#define FX_INT_EARG (-1)            /* bad sizes, tolerances, output times not increasing ... */
#define FX_INT_EWORK (-2)           /* work buffer too small */
#define FX_INT_EMAXSTEPS (-3)       /* max_steps reached before the last output time */
#define FX_INT_ESTEP (-4)           /* step size fell below hmin */
#define FX_INT_ERHS (-5)            /* rhs returned non-zero (code in stats.rc_rhs) */
#define FX_INT_ELAW (-6)            /* law returned non-zero (code in stats.rc_law) */
#define FX_INT_ENONFINITE (-7)      /* non-finite state (RK4) */

#define FX_HOLD_STAGE 0
#define FX_HOLD_STEP 1

typedef struct {
    int nx, nu;
    fx_rhs_fn rhs;
    const double *p;                /* model parameters passed to rhs */
    double *rhs_work;               /* rhs work buffer (NAME_NWORK doubles) */
    fx_law_fn law;                  /* NULL: u = u_const throughout */
    void *law_ctx;
    const double *u_const;          /* input when law == NULL (NULL: u = 0) */
    double *t_step;                 /* NULL, or receives the start time of the step whose stages
                                       the law is called for next (RK4: every step; DP5: every
                                       attempted step, and the output time before a dense-output
                                       law call), so that a law can tell a call at the step's
                                       start (t == *t_step) from one inside it (t > *t_step):
                                       e.g. the one-sided limits of a held input table */
    fx_law_deriv_fn law_deriv;          /* NULL, or law then rhs at the same (t, x) in one call, with
                                       the same results as law followed by rhs (ctx: law_ctx):
                                       used by RK4 wherever it evaluates both (a driver can then
                                       share work between them, e.g. runtime/csrc/driver.c's fast
                                       path); counted as one law and one rhs call */
} fx_system;

typedef struct {
    double rtol, atol;              /* error test |err_i| <= atol_i + rtol max(|x_i|, |x1_i|) */
    const double *atol_vec;         /* per-component atol (nx), overrides atol if non-NULL */
    double h0;                      /* initial step; <= 0: Hairer's starting-step estimate */
    double hmax;                    /* <= 0: no limit (|t_end - t0|) */
    double hmin;                    /* <= 0: 1e-14 max(|t|, 1) */
    long max_steps;                 /* <= 0: 100000 */
    double safety;                  /* 0.9 */
    double fac_min, fac_max;        /* step ratio limits, 0.2 and 10 */
    double beta;                    /* PI controller beta (0.04, Hairer); 0: standard controller */
} fx_dp5_opts;

typedef struct {
    long nsteps, naccept, nreject;
    long nrhs, nlaw;
    double t;                       /* time reached */
    double h_last;                  /* last accepted step (for restarts), or the proposed next */
    int rc_rhs, rc_law;
} fx_int_stats;

void fx_dp5_defaults(fx_dp5_opts *o);

/* number of doubles of work needed */
size_t fx_rk4_work_size(int nx, int nu);
size_t fx_dp5_work_size(int nx, int nu);

/* Fixed-step RK4 from t0 with nsteps steps of dt.  x: in x(t0), out x(t0 + nsteps dt).
 * every > 0: x (and u, if uout) are stored after every 'every' steps and at the start:
 * row k (k = 0 .. nsteps/every) of xout (nx per row), tout[k] = t0 + k every dt, uout[k]
 * the input at (tout[k], xout[k]) (for FX_HOLD_STEP the input held over the following step,
 * evaluated at the last step's end for the final row).  tout, xout, uout may be NULL. */
int fx_rk4(const fx_system *sys, int hold, double t0, double dt, long nsteps, double *x,
           long every, double *tout, double *xout, double *uout,
           double *work, size_t nwork, fx_int_stats *stats);

/* Adaptive Dormand-Prince 5(4) (Hairer, Norsett & Wanner, DOPRI5) from t0 forward to
 * tout[nt-1] (tout non-decreasing, tout[0] >= t0).  Error test: RMS over the components of
 * err_i / (atol_i + rtol max(|x_i|, |x1_i|)) <= 1.  The last step is clipped to land on
 * tout[nt-1] exactly (restart with stats.h_last as h0 to continue, e.g. across a law's
 * discontinuity such as the end of an open-loop maneuver).  xout[k*nx ..] = x(tout[k]) by the 4th-order continuous extension of
 * DOPRI5 (dense output); uout[k*nu ..] (may be NULL) the law at (tout[k], xout[k]).
 * x: in x(t0), out x(tout[nt-1]). */
int fx_dp5(const fx_system *sys, const fx_dp5_opts *opts, double t0, double *x,
           const double *tout, long nt, double *xout, double *uout,
           double *work, size_t nwork, fx_int_stats *stats);

/* sizeof of the public structs: 0 fx_system, 1 fx_dp5_opts, 2 fx_int_stats. */
size_t fx_integrate_sizeof(int which);

#ifdef __cplusplus
}
#endif
#endif /* FLEXMEX_INTEGRATE_H */
