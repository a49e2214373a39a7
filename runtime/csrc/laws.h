/*
 * flexmex runtime -- control-law library (K. A. Ford, AFIT 1997, Chapters 5 and 6).
 *
 * C99, no allocation, no mutable globals, <math.h> only.  Every function is re-entrant:
 * all state lives in caller-owned structs.  Matrices are row-major double arrays; a 3 x N
 * matrix M is stored as M[3*N] with M[i*N + j] (the same layout as numpy's C order);
 * device columns a_j are stored per device (a[j][0..2]).
 *
 * Notation (seed Sec. 3.1): for device j, a_s0 spin axis at delta = 0, a_g gimbal axis,
 * a_t0 = a_s0 x a_g;  A_s(delta) = A_s0 cos(delta) - A_t0 sin(delta)  (eq. 29),
 * A_t(delta) = A_t0 cos(delta) + A_s0 sin(delta)  (eq. 30).  Device inertias:
 * I_s = I_sw + I_sg, I_t = I_tw + I_tg, I_g = I_gg + I_tw (the wheel is symmetric, so its
 * inertia about the gimbal axis is I_tw), h_swr = I_sw omega_swr (eq. 84).
 * Quaternions are scalar first, q = [q0, q1, q2, q3] (eq. 363), q_dot = 1/2 G(q) omega
 * (eqs. 61-62), C_bi(q) of eq. 366.
 *
 * Return codes of every law function (int): FX_OK = 0, or one of the FX_E* below.  On an
 * error the outputs are set to zero (never left non-finite).
 */
#ifndef FLEXMEX_LAWS_H
#define FLEXMEX_LAWS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FX_NMAX 16                  /* maximum number of devices in a cluster */
#define FX_TOL_SINGULAR 1e-12       /* exact inverse: D singular if |det D| <= tol |D|_F^3 (pinv: tol^2 on D D^T) */

/* ---------------------------------------------------------------- return codes */
#define FX_OK 0
#define FX_ENONFINITE 1             /* a non-finite number in the inputs */
#define FX_EARG 2                   /* bad argument: N out of range, unknown mode, bad t_man ... */
#define FX_ESINGULAR 3              /* a matrix to be inverted is singular (outputs zeroed) */
#define FX_EKIND 4                  /* device kind not handled by this law family */
#define FX_EGEOM 5                  /* axes not unit / not orthogonal (fx_cluster_finalize) */
#define FX_EMODEL 6                 /* the model's velocities() returned non-zero (fx_loop_law) */

/* ---------------------------------------------------------------- device kinds */
#define FX_KIND_GMW 0               /* gimballed momentum wheel: delta and spin DOFs */
#define FX_KIND_MW 1                /* momentum wheel: gimbal locked at delta0 */
#define FX_KIND_CMG 2               /* control moment gyro: omega_swr constant */

/* ---------------------------------------------------------------- the cluster */
typedef struct {
    int n;                          /* number of devices, 1..FX_NMAX */
    int kind[FX_NMAX];              /* FX_KIND_* */
    double a_s0[FX_NMAX][3];        /* spin axis at delta = 0 (body frame, unit) */
    double a_g[FX_NMAX][3];         /* gimbal axis (unit, orthogonal to a_s0) */
    double a_t0[FX_NMAX][3];        /* a_s0 x a_g  (set by fx_cluster_finalize) */
    double I_sw[FX_NMAX], I_tw[FX_NMAX], I_sg[FX_NMAX], I_gg[FX_NMAX], I_tg[FX_NMAX];
    double h_swr[FX_NMAX];          /* I_sw omega_swr: the constant CMG rotor momentum */
    double omega_swr[FX_NMAX];      /* rotor rate relative to the gimbal (rad/s) */
    double delta0[FX_NMAX];         /* MW lock angle (rad); for CMG/GMW the initial angle */
} fx_cluster;

/* Sets a_t0 = a_s0 x a_g and completes h_swr <-> omega_swr (whichever is zero is computed
 * from the other).  Returns FX_EGEOM if an axis is not unit or a_s0.a_g != 0 (tol 1e-9). */
int fx_cluster_finalize(fx_cluster *cl);

/* ---------------------------------------------------------------- law state */
typedef struct {
    double t;                       /* time (s) */
    double omega[3];                /* body angular velocity (rad/s) */
    double q[4];                    /* attitude quaternion, scalar first */
    double h_c[3];                  /* cluster momentum (eq. 212 / 218 / 90), body frame */
    double J[9];                    /* the inertia-like matrix of eq. 210 (eqs. 211, 216, 219) */
    double delta[FX_NMAX];          /* gimbal angles (MW: the lock angle) */
    double delta_dot[FX_NMAX];      /* gimbal rates (MW: 0) */
    double h_w[FX_NMAX];            /* absolute wheel spin momenta h_swa (MW/GMW) */
    double omega_dot[3];            /* omega_dot, read only with FX_OMDOT_GIVEN */
} fx_law_state;

/* J and h_c of the state from the cluster and the body inertia I_body (3x3, everything but
 * the device rotational inertias: hub incl. device masses, rigid appendages).  Per device:
 *   MW  (eq. 216): J += a_t I_t a_t^T + a_s I_sg a_s^T + a_g I_g a_g^T,  h_c += a_s h_swa
 *   CMG (eq. 219): J += a_t I_t a_t^T + a_s I_s a_s^T + a_g I_g a_g^T,   h_c += a_s h_swr + a_g I_g delta_dot
 *   GMW (eq. 211): J += a_t I_t a_t^T + a_s I_sg a_s^T,                  h_c += a_s h_swa + a_g I_g (a_g^T omega + delta_dot)
 * (the GMW h_ga = I_g (a_g^T omega + delta_dot), eq. 12/21). */
int fx_state_complete(const fx_cluster *cl, const double I_body[9], fx_law_state *st);

/* ---------------------------------------------------------------- geometry, small linear algebra */
/* A_s, A_t (3 x N, row-major) at the angles delta (eqs. 29-30); A_g (3 x N) optional (NULL ok). */
void fx_axes(const fx_cluster *cl, const double *delta, double *A_s, double *A_t, double *A_g);
/* J_dot of eq. 240 (CMG: I_t - I_s; GMW: I_t - I_sg, the derivative of eq. 211; MW: 0). */
void fx_cluster_Jdot(const fx_cluster *cl, const double *delta, const double *delta_dot, double Jdot[9]);
/* C_bi(q) of eq. 366. */
void fx_quat_dcm(const double q[4], double C[9]);
/* Symmetric 3x3 eigen-decomposition by cyclic Jacobi: A = V diag(w) V^T, w descending, the
 * columns of V (row-major, V[i*3+k] = component i of vector k) orthonormal.  Returns sweeps used. */
int fx_eig3_sym(const double A[9], double w[3], double V[9]);
/* SVD of a 3 x N matrix D (N >= 1) by one-sided Jacobi on the rows of D, i.e. the implicit
 * Jacobi diagonalisation of D D^T (no LAPACK):  D = U diag(S) V_t^T, S descending (eq. 252),
 * U 3x3 orthogonal, V_t N x 3 (row-major, V_t[j*3+k]) with orthonormal columns for S_k > 0
 * (zero columns for S_k = 0).  Additionally Bt (N x 3, may be NULL) = D^T U = V_t diag(S),
 * which is what the steering laws use (no division by a small S).  For N < 3, S_k = 0 exactly
 * for k >= N (the rank of D is at most N; sigma33 of eq. 280 is 0).  Returns FX_OK or FX_EARG. */
int fx_svd3n(const double *D, int N, double U[9], double S[3], double *V_t, double *Bt);
/* fx_svd3n started from the basis U0 (3x3, e.g. the U of a nearby D) instead of the identity:
 * the rows of U0^T D are rotated, so a good U0 leaves one or two Jacobi sweeps instead of four
 * or five.  U0's columns are first re-orthonormalised (modified Gram-Schmidt, so errors do not
 * accumulate from call to call); U0 = NULL, or a U0 with a column of norm < 0.5 or dependent
 * columns, starts from the identity (= fx_svd3n, bit-identical).  Same outputs and accuracy
 * as fx_svd3n; S, Bt and the subspaces agree with it to rounding, the signs and the order of
 * U's columns for equal S_k may differ. */
int fx_svd3n_from(const double *D, int N, const double U0[9], double U[9], double S[3], double *V_t,
                  double *Bt);

/* fx_svd3n_from's outputs by a cheaper route, for the closed loop (fx_loop_cache): the
 * eigenvectors of the symmetric 3x3 M = D D^T by cyclic Jacobi started from U0 (NULL or
 * unusable: the identity; only U0's first two columns are used, re-orthonormalised), then
 * R = U^T D and one sweep of fx_svd3n's one-sided rotations on R's rows (which removes the
 * error ~eps |M| / gap that a U from M alone leaves in the small singular directions).
 * S from R's rows as in fx_svd3n; S, Bt and the subspaces agree with fx_svd3n to rounding. */
int fx_svd3n_gram(const double *D, int N, const double U0[9], double U[9], double S[3], double *V_t,
                  double *Bt);

/* ---------------------------------------------------------------- Lyapunov law (5.2, 5.6, eq. 337) */
#define FX_K1_GIVEN 0               /* K1 = params.K1 (3x3, positive definite) */
#define FX_K1_CRITICAL 1            /* K1 = diag(sqrt(2 J_ii k0)) (eq. 233), J_ii of the state */
#define FX_K2_OFF 0                 /* no stationary-platform weighting */
#define FX_K2_CONST 1               /* k2 = params.k2 (eq. 315) */
#define FX_K2_QUAT 2                /* k2 = params.k2 (1 - q_f^T q) (eq. 325, = k2~(1 - q0) for q_f = [1,0,0,0]) */

typedef struct {
    double k0;
    int k1_mode;
    double K1[9];
    double q_f[4];                  /* target quaternion */
    double omega_f[3];              /* target angular velocity (0 for rest-to-rest) */
    double omega_f_dot[3];
    int k2_mode;
    double k2;                      /* k2 (FX_K2_CONST) or k2~ (FX_K2_QUAT) */
    double h_sq;                    /* h^T h of eq. 315; <= 0: from the state, |J omega + h_c|^2 */
    double t_r;                     /* eq. 337 smoothing ramp (s); <= 0: off */
    double t_start;                 /* time origin of the ramp */
} fx_lyap_params;

/* Commanded cluster momentum rate
 *   h_c_dot = k_sm(t) [ K1 (omega - omega_f) + k0 G^T(q_f) q - J omega_f_dot
 *                       - omega^x (J omega + h_c) - 1/2 J_dot (omega + omega_f)
 *                       + k2 (h^T h - h_c^T h_c) h_c / (h_c^T h_c) ]          (eqs. 232, 316, 337)
 * (eq. 234 is the special case MW, omega_f = omega_f_dot = 0).  J_dot from fx_cluster_Jdot. */
int fx_law_lyapunov(const fx_cluster *cl, const fx_lyap_params *pp, const fx_law_state *st,
                    double hc_dot[3]);

/* ---------------------------------------------------------------- outputs */
typedef struct {
    double hc_dot[3];               /* commanded cluster momentum rate (MW / open loop) */
    double l_r[3];                  /* required torque of eq. 243 (CMG), or the h_c_dot demand */
    double g_w[FX_NMAX];            /* spin-axis torques, by device index (MW) */
    double g_g[FX_NMAX];            /* gimbal torques, by device index (CMG) */
    double delta_dot_des[FX_NMAX];
    double delta_ddot[FX_NMAX];     /* commanded gimbal acceleration (eq. 244 [+ eq. 311]) */
    double omega_dot[3];            /* the omega_dot used in eq. 245 */
    double alpha;                   /* singularity-avoidance parameter used */
    double S[3];                    /* singular values of D */
    double U[9];                    /* left singular vectors of D (columns) */
    double F, dF;                   /* eq. 302 and Delta F of eq. 309 (when spc is on) */
    double k_sm;                    /* smoothing factor used (eq. 337) */
    double k2;                      /* stationary-platform weight used */
} fx_law_out;

/* ---------------------------------------------------------------- MW torque distribution */
#define FX_DIST_EXACT 0             /* g_w = A_s^{-1} h_c_dot (eq. 217, N = 3) */
#define FX_DIST_MINNORM 1           /* g_w = A_s^T (A_s A_s^T)^{-1} h_c_dot (eq. 235) */

/* g_w (N) from h_c_dot = A_s g_w (eq. 217, read as A_s0 g_w: the scan's "A_s 0 g_w"). */
int fx_mw_distribute(const fx_cluster *cl, const double *delta, int dist, const double hc_dot[3],
                     double *g_w);

typedef struct {
    fx_lyap_params lyap;
    int dist;
} fx_mw_params;

/* MW Lyapunov family: h_c_dot by fx_law_lyapunov, g_w by fx_mw_distribute.  All devices MW. */
int fx_law_mw(const fx_cluster *cl, const fx_mw_params *pp, const fx_law_state *st, fx_law_out *out);

/* ---------------------------------------------------------------- CMG steering (5.2 - 5.5) */
#define FX_INV_EXACT 0              /* delta_dot_des = D^{-1} l_r (eq. 247, N = 3) */
#define FX_INV_PINV 1               /* D^T (D D^T)^{-1} l_r (eq. 248) */
#define FX_INV_SR 2                 /* D^T (D D^T + alpha 1)^{-1} l_r (eq. 249) */
#define FX_INV_SDA 3                /* V_t S_SDA^+ U^T l_r (eqs. 262-263) */
#define FX_ALPHA_CONST 0            /* alpha = alpha0 */
#define FX_ALPHA_DET 1              /* alpha = alpha0 exp(-det(D D^T)) (eq. 250) */
#define FX_ALPHA_SIGMA 2            /* alpha = alpha0 exp(-k_sigma sigma33^2) (eqs. 280, 282) */
#define FX_D_FULL 0                 /* D of eq. 242 */
#define FX_D_APPROX 1               /* D = -A_t diag(h_swr) (eq. 272) */
#define FX_OMDOT_NEGLECT 0          /* eq. 245 without the I_g A_g^T omega_dot term */
#define FX_OMDOT_GIVEN 1            /* omega_dot = state.omega_dot (e.g. the previous step's) */
#define FX_OMDOT_RIGID 2            /* omega_dot from eq. 213 with the commanded delta_ddot */
#define FX_SPC_OFF 0                /* no eq. 311 correction */
#define FX_SPC_PROJECT 1            /* delta_ddot = the servo command moved to the nearest (2-norm)
                                       delta_ddot that satisfies eq. 311 (eq. 310 holds exactly) */
#define FX_SPC_ADD 2                /* delta_ddot = servo + minimum-norm solution of eq. 311, the
                                       "addition of the gimbal acceleration corrections" of
                                       Sec. 6.1.4 (a restoring action on Delta F, not a constraint) */

typedef struct {
    int inverse;                    /* FX_INV_* */
    int alpha_mode;                 /* FX_ALPHA_* */
    double alpha0;
    double k_sigma;
    int d_mode;                     /* FX_D_* */
    double K_delta[FX_NMAX];        /* diagonal of K_delta (eq. 244), by device index */
    int omdot_mode;                 /* FX_OMDOT_* */
    int spc;                        /* FX_SPC_*: stationary-platform correction of eq. 311 */
    double zeta, omega_n;           /* eq. 310 */
    double h_sq;                    /* h^2 of eq. 309; <= 0: from the state, |J omega + h_c|^2 */
    int skip_diag;                  /* 0 (default, zero-initialised): always compute the SVD of D
                                       for the diagnostics fx_law_out.S / .U.  Non-zero: compute it
                                       only where the result needs it (FX_INV_SDA, FX_ALPHA_SIGMA);
                                       otherwise S, U are left 0.  Every other output (delta_dot_des,
                                       delta_ddot, g_g, alpha, omega_dot, F, dF, ...) is bit-identical
                                       either way.  For integration steps whose S / U are not read. */
} fx_steer_params;

/* The matrices of eq. 237: B = A_g I_g (eq. 238), D of eq. 242 (or 272), 3 x N row-major.
 * w = omega + omega_f.  B may be NULL. */
int fx_cmg_BD(const fx_cluster *cl, const double *delta, const double w[3], int d_mode,
              double *B, double *D);
/* alpha of eq. 250 / 282 for the 3 x N matrix D (S from fx_svd3n may be passed, or NULL). */
double fx_alpha(const fx_cluster *cl, int alpha_mode, double alpha0, double k_sigma, const double *D,
                int N, const double *S);
/* delta_dot_des = (inverse of D) l_r; alpha is used by SR and SDA.  S, U (may be NULL) receive
 * the singular values / vectors of D (for every mode).  The SVD is computed only for SDA or when
 * S or U is non-NULL: EXACT, PINV and SR themselves are direct 3x3 solves. */
int fx_cmg_invert(const double *D, int N, int inverse, double alpha, const double l_r[3],
                  double *delta_dot_des, double S[3], double U[9]);
/* Stationary-platform function of eq. 302 generalised to unequal rotors,
 * F = |A_s h_swr|^2 / (2 h_ref^2), h_ref^2 = mean(h_swr^2) (= eq. 302 for equal h_swr);
 * grad = dF/ddelta (eq. 305), Hdd = H delta_dot with H the Hessian of F, so that
 * d/dt(dF/ddelta) = (H delta_dot)^T  (the corrected eq. 308).  grad, Hdd may be NULL. */
double fx_spc_F(const fx_cluster *cl, const double *delta, const double *delta_dot, double *grad,
                double *Hdd);
/* The full steering chain for a required torque l_r:  D (eq. 242/272), alpha (250/282),
 * delta_dot_des (247/248/249/262), delta_ddot = K_delta (delta_dot_des - delta_dot) (eq. 244),
 * optional eq. 311 correction (FX_SPC_*), omega_dot (neglect/given/rigid), g_g (eq. 245, corrected
 * bracketing: g_g = I_g dd + I_g A_g^T omega_dot - ((I_t - I_s) A_s^T omega - h_swr) * (A_t^T omega)).
 * omega_f enters D (eq. 242).  All devices CMG. */
int fx_cmg_steer(const fx_cluster *cl, const fx_steer_params *sp, const fx_law_state *st,
                 const double omega_f[3], const double l_r[3], int d_mode_override, fx_law_out *out);

typedef struct {
    fx_lyap_params lyap;
    fx_steer_params steer;
} fx_cmg_params;

/* CMG Lyapunov family: l_r of eq. 243 (+ eq. 315 weighting, x k_sm of eq. 337), then
 * fx_cmg_steer.  All devices CMG. */
int fx_law_cmg(const fx_cluster *cl, const fx_cmg_params *pp, const fx_law_state *st, fx_law_out *out);

/* ---------------------------------------------------------------- open-loop maneuvers (6.1) */
#define FX_OL_DIRECT_MW 0           /* h_c_dot = (h_final - h_0) / t_man (eq. 332) -> g_w */
#define FX_OL_SPM 1                 /* h_c_dot = e_spm x h_c theta_spm / t_man (eqs. 333-335) -> MW or CMG */
#define FX_OL_DIRECT_CMG 2          /* delta_dot_des = (delta_final - delta_0) / t_man (eq. 338) -> g_g */

typedef struct {
    int kind;                       /* FX_OL_* */
    double t_start, t_man;          /* maneuver on t_start <= t < t_start + t_man, zero rate outside */
    double t_r;                     /* > 0: smoothed profile (see fx_ol_profile); <= 0: constant rate */
    double h_0[3], h_final[3];      /* eq. 331 (fx_h_final) */
    double theta_spm;               /* eq. 333 (fx_theta_spm) */
    double delta_0[FX_NMAX], delta_final[FX_NMAX];
    int dist;                       /* MW distribution (FX_DIST_*) */
    fx_steer_params steer;          /* CMG: inverse, servo, eq. 311, g_g (SPM uses D of eq. 272) */
} fx_ol_params;

/* h_final = C_bi(q_final) C_bi(q_0)^T h_0 (eq. 331). */
void fx_h_final(const double q0[4], const double qf[4], const double h0[3], double hf[3]);
/* theta_spm = arccos(h_0.h_final / (|h_0||h_final|)) (eq. 333). */
double fx_theta_spm(const double h0[3], const double hf[3]);
/* k_sm of eq. 337: 3 s^2 - 2 s^3, s = tau/t_r, for 0 <= tau < t_r; 1 for tau >= t_r; 0 for tau < 0. */
double fx_smooth(double tau, double t_r);
/* Rate factor of the open-loop profiles: 1 on [0, t_man) without smoothing; with t_r > 0
 * (t_r <= t_man/2) k_sm(tau) k_sm(t_man - tau) t_man / (t_man - t_r), whose integral over
 * the maneuver is t_man, so h_final / delta_final / theta_spm are still reached at t_man. */
double fx_ol_profile(double tau, double t_man, double t_r);
int fx_law_openloop(const fx_cluster *cl, const fx_ol_params *pp, const fx_law_state *st, fx_law_out *out);

/* ---------------------------------------------------------------- open-loop input table */
/* Inputs against time, read in place from caller-owned memory (runtime/csrc/driver.c keeps it
 * in the law's parameter array dp): m rows (t_k, u_k), t strictly increasing (t: m doubles,
 * u: m x nu row-major).  FX_SCHED_HOLD: u(t) = u_k on t_k <= t < t_{k+1} (zero-order hold);
 * FX_SCHED_LINEAR: linear between consecutive rows.  Before t_0 the first row and after
 * t_{m-1} the last row are held.  At a breakpoint of a held table, side > 0 takes the value
 * after it (right limit) and side < 0 the value before it (left limit); a time within
 * FX_SCHED_TTOL (1 + |t|) seconds of a breakpoint counts as at it.  An integrator step that
 * starts at a breakpoint and ends at the next one thus sees one row at all of its stages. */
#define FX_SCHED_HOLD 0
#define FX_SCHED_LINEAR 1
#define FX_SCHED_TTOL 1e-9

typedef struct {
    int m;                          /* rows (>= 1) */
    int nu;                         /* columns: the model's inputs */
    int interp;                     /* FX_SCHED_* */
    const double *t;                /* m times (s), strictly increasing */
    const double *u;                /* m x nu values */
} fx_sched;

/* u[i] += the table's input i at time t (i < nu).  Returns FX_OK, FX_ENONFINITE (t not
 * finite) or FX_EARG (m < 1, nu < 0, missing arrays, unknown interp); u unchanged on error. */
int fx_sched_add(const fx_sched *s, double t, int side, double *u);
/* The first breakpoint t_k later than t (by more than the tolerance), or HUGE_VAL if none. */
double fx_sched_next(const fx_sched *s, double t);

/* ---------------------------------------------------------------- closed loop on a generated model */
/* The generated model's velocities() (docs/INTERFACES.md). */
typedef int (*fx_vel_fn)(const double *x, const double *p, double *vbar, double *work);

#define FX_FAM_MW 0                 /* params: const fx_mw_params * */
#define FX_FAM_CMG 1                /* params: const fx_cmg_params * */
#define FX_FAM_OPENLOOP 2           /* params: const fx_ol_params * */

/* Adapter with the integrator's law signature (integrate.h, fx_law_fn): reads omega,
 * delta_dot from velocities(), delta, h_swa, q from x (offsets below, state order of
 * docs/INTERFACES.md: gimballed devices in cluster order for delta / delta_dot / g_g, free-spin
 * devices in cluster order for h_swa / g_w), completes J and h_c with fx_state_complete,
 * evaluates the law family and writes the device torques into u (all other inputs 0). */
typedef struct {
    const fx_cluster *cl;
    int family;
    const void *params;
    fx_vel_fn velocities;
    const double *p;                /* model parameters */
    double *vwork;                  /* work buffer of velocities() (NAME_NWORK doubles) */
    double *vbar;                   /* caller buffer, nv doubles */
    int nu;                         /* length of u */
    int x_hswa, x_delta, x_q;       /* offsets in x (-1 when absent) */
    int v_omega, v_ddot;            /* offsets in vbar */
    int u_gg, u_gw;                 /* offsets in u (-1 when absent) */
    double I_body[9];
    /* written by fx_loop_law: */
    fx_law_state st;
    fx_law_out out;
    double t_prev, omega_prev[3];   /* for FX_OMDOT_GIVEN: backward-difference omega_dot */
    int have_prev;
    int rc;                         /* last law return code */
    long ncalls;
} fx_loop;

/* The gimbal-axis matrices A_s, A_t (3 x N, row-major) at one set of angles. */
typedef struct {
    double A_s[3 * FX_NMAX], A_t[3 * FX_NMAX];
} fx_axes_cache;

/* A 3x3 Gaussian elimination with partial pivoting, recorded so that solving with it repeats
 * solve-from-scratch's arithmetic exactly (bit-identical results). */
typedef struct {
    double a[3][3];                 /* the eliminated (upper-triangular) matrix */
    double f[3][3];                 /* multipliers f[i][k], i > k */
    double r[3];                    /* 1 / a[k][k], the reciprocals of the pivots (set when rc = FX_OK) */
    int piv[3];
    int rc;                         /* FX_OK or FX_ESINGULAR (then solving returns it) */
} fx_lu3;

/* Run constants of fx_loop_law_cached, caller-owned (zero-initialise it; zero it again
 * whenever the loop's cluster, I_body, the law's parameters or the MW distribution mode
 * change).  For a cluster of momentum wheels only (all gimbals locked at delta0) the axes, J
 * (eq. 216) and the factorisation of the eq. 217 / 235 matrix are constant in a run: they are
 * computed at the first call and reused, with bit-identical results; the Lyapunov parameters'
 * finiteness checks (lyap_core) are made until a call succeeds, then skipped.  Wheels only:
 * once st's J, delta0 and delta_dot = 0 are in the loop's st and finite (st_const_ok), later
 * calls leave them there and check only st's other entries (so do not write to the loop's st
 * between calls).  All CMG (not cold): J's constant part (have_cmg) and the previous call's U
 * of D (have_U) likewise. */
typedef struct {
    int have_mw;                    /* 1: ax, J, lu below hold the all-MW constants */
    int lu_dist;                    /* the FX_DIST_* lu was factored for */
    int out_clean;                  /* 1: the law output's entries >= n are zero already */
    int have_U;                     /* 1: U_prev is the previous call's U of D (CMG steering) */
    int cold;                       /* 1: never start the SVD from U_prev (e.g. output samples) */
    int lyap_ok;                    /* 1: the Lyapunov parameters passed their finiteness checks */
    int st_const_ok;                /* 1 (all MW): st's J, delta, delta_dot are the run's finite
                                     * constants (then only the rest is filled and checked per call) */
    int have_cmg;                   /* 1 (all CMG, not cold): Jc, dI below hold the run's J constants */
    int general;                    /* 1: never the CMG/SDA fast path (the general chain of calls;
                                     * the two give the same bytes, tests compare them) */
    double U_prev[9];               /* fx_svd3n_gram starts there: D moves little per call */
    double Jc[9];                   /* all CMG: J of eq. 219 = Jc + sum_j dI_j a_tj a_tj^T */
    double dI[FX_NMAX];             /* all CMG: I_t - I_s per device */
    double Ig[FX_NMAX];             /* all CMG: I_g per device */
    double hh;                      /* all CMG: h_swr^T h_swr (eq. 280) */
    fx_axes_cache ax;
    double J[9];
    fx_lu3 lu;
    int have_sc;                    /* 1 (all CMG, not cold): sc_* hold a libm cos/sin per device */
    double sc_delta[FX_NMAX];       /* the gimbal angle of that evaluation, and its cos and sin */
    double sc_c[FX_NMAX];
    double sc_s[FX_NMAX];
} fx_loop_cache;

/* fx_loop_law with the caller-owned run constants K (NULL: as fx_loop_law).  Same results;
 * bit-identical for wheels; with gimbals (K not cold) they agree to rounding: the CMG steering's
 * SVD of D comes from fx_svd3n_gram started at the previous call's U, an all-CMG cluster's J of
 * eq. 219 from the run's constant part (Jc, dI), and a CMG Lyapunov/SDA law with eq. 311 off and
 * omega_dot neglected or given runs as one written-out chain (the same bytes as the general
 * chain of calls with these inputs; any error is reported by the general chain).  K->cold = 1
 * (the driver's output samples): none of this, the single evaluation of fx_loop_law. */
int fx_loop_law_cached(void *ctx, fx_loop_cache *K, double t, const double *x, double *u);

/* Zero-initialise the struct, then set the fields above "written by fx_loop_law".
 * Returns 0 or the law's / model's error code (FX_EMODEL when velocities() fails).
 * FX_OMDOT_GIVEN inside the loop uses the backward difference of omega between the last two
 * law calls at distinct times (a lagged estimate; FX_OMDOT_RIGID is exact for a rigid plant). */
int fx_loop_law(void *ctx, double t, const double *x, double *u);

/* sizeof of the public structs, for binding checks: which = 0 fx_cluster, 1 fx_law_state,
 * 2 fx_lyap_params, 3 fx_law_out, 4 fx_mw_params, 5 fx_steer_params, 6 fx_cmg_params,
 * 7 fx_ol_params, 8 fx_loop, 9 fx_loop_cache.  Returns 0 for an unknown index. */
size_t fx_laws_sizeof(int which);

#ifdef __cplusplus
}
#endif
#endif /* FLEXMEX_LAWS_H */
