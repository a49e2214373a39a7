/* Embedding a flexmex-generated model -- any of them: the model is chosen at compile time
 * (make MODEL=hubble: -DMODEL=hubble -DMODEL_UPPER=HUBBLE -DMODEL_HEADER="hubble.h"; the
 * macros below paste the model's prefix onto every name of its API).
 *
 * The spacecraft starts from velocities -- a small body rate, a small translation of the body
 * origin, gimbal rates, wheel rates -- turned into the momentum state by
 * <name>_initial_state (pbar = Phi vbar + p0, seed eq. 186), and is integrated for 10 s with
 * fixed-step RK4 under constant internal motor torques (no external load).  The inertial
 * angular momentum about the inertial origin,
 *     H = R(q) h + r x R(q) p,      r' = R(q) v   (r: the body origin, integrated alongside),
 * is then conserved (d(R h)/dt = -R (v x p) is cancelled by d(r x R p)/dt = R (v x p)); its
 * drift |H(t) - H(0)| / |H(0)| is checked at every step.
 *
 * Output: "v0 <name> <value>" (the velocities), "x0 <name> <value>" (the initial state),
 * "x <name> <value>" (the final state), "H0 <Hx> <Hy> <Hz>", "drift <max relative drift>";
 * exit status 1 if the drift exceeds DRIFT_BOUND (or a model function fails).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef MODEL
#define MODEL smallsat_mw
#define MODEL_UPPER SMALLSAT_MW
#define MODEL_HEADER "smallsat_mw.h"
#endif
#include MODEL_HEADER

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define FN(f) CAT(CAT(MODEL, _), f)          /* FN(rhs_prepared) -> hubble_rhs_prepared */
#define DIM(d) CAT(CAT(MODEL_UPPER, _), d)   /* DIM(NX) -> HUBBLE_NX */

#define NX DIM(NX)
#define NU DIM(NU)
#define NP DIM(NP)
#define NV DIM(NV)
#define NPD DIM(NPD)
#define NWORK DIM(NWORK)
#define NZ (NX + 3)                         /* x, then the body origin r */

static const double T_END = 10.0;           /* s */
static const int N_STEPS = 1000;            /* dt = 0.01 s */
static const double DRIFT_BOUND = 1e-9;     /* relative */

/* v_I = R(q) v_B, q = (q0, q1, q2, q3) body relative to inertial, Hamilton, scalar first
 * (normalized here: the integrated q drifts off the unit sphere at the level of the steps) */
static void rotate(const double *q, const double *vb, double *vi)
{
    double n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    double w = q[0], a = q[1], b = q[2], c = q[3];
    double R[9];
    int i;
    R[0] = w * w + a * a - b * b - c * c; R[1] = 2 * (a * b - w * c);         R[2] = 2 * (a * c + w * b);
    R[3] = 2 * (a * b + w * c);         R[4] = w * w - a * a + b * b - c * c; R[5] = 2 * (b * c - w * a);
    R[6] = 2 * (a * c - w * b);         R[7] = 2 * (b * c + w * a);         R[8] = w * w - a * a - b * b + c * c;
    for (i = 0; i < 3; ++i) vi[i] = (R[3 * i] * vb[0] + R[3 * i + 1] * vb[1] + R[3 * i + 2] * vb[2]) / n;
}

/* H = R h + r x R p */
static void inertial_momentum(const double *z, double *H)
{
    const double *x = z, *r = z + NX;
    double Rh[3], Rp[3], h[3], p[3];
    h[0] = x[DIM(X_H_X)]; h[1] = x[DIM(X_H_Y)]; h[2] = x[DIM(X_H_Z)];
    p[0] = x[DIM(X_P_X)]; p[1] = x[DIM(X_P_Y)]; p[2] = x[DIM(X_P_Z)];
    rotate(x + DIM(X_Q_0), h, Rh);
    rotate(x + DIM(X_Q_0), p, Rp);
    H[0] = Rh[0] + r[1] * Rp[2] - r[2] * Rp[1];
    H[1] = Rh[1] + r[2] * Rp[0] - r[0] * Rp[2];
    H[2] = Rh[2] + r[0] * Rp[1] - r[1] * Rp[0];
}

/* zdot = (xdot, R(q) v) */
static int f(const double *z, const double *u, const double *pd, double *zd, double *work)
{
    double vb[NV];
    int rc = FN(rhs_prepared)(z, u, pd, zd, work);
    if (rc) return rc;
    if ((rc = FN(velocities_prepared)(z, pd, vb, work)) != 0) return rc;
    rotate(z + DIM(X_Q_0), vb + DIM(V_V_X), zd + NX);
    return 0;
}

static int rk4_step(double *z, const double *u, const double *pd, double dt, double *work)
{
    double k1[NZ], k2[NZ], k3[NZ], k4[NZ], zt[NZ];
    int i, rc;
    if ((rc = f(z, u, pd, k1, work)) != 0) return rc;
    for (i = 0; i < NZ; ++i) zt[i] = z[i] + 0.5 * dt * k1[i];
    if ((rc = f(zt, u, pd, k2, work)) != 0) return rc;
    for (i = 0; i < NZ; ++i) zt[i] = z[i] + 0.5 * dt * k2[i];
    if ((rc = f(zt, u, pd, k3, work)) != 0) return rc;
    for (i = 0; i < NZ; ++i) zt[i] = z[i] + dt * k3[i];
    if ((rc = f(zt, u, pd, k4, work)) != 0) return rc;
    for (i = 0; i < NZ; ++i) z[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return 0;
}

int main(void)
{
    double p[NP], xc[NX], z[NZ], u[NU], vbar[NV], pd[NPD], work[NWORK], H0[3], H[3];
    double dt = T_END / N_STEPS, h0, drift = 0.0;
    int i, k, rc;

    FN(default_params)(p);

    /* the configuration: q = identity, gimbals at 0, undeformed (momentum entries: ignored) */
    for (i = 0; i < NX; ++i) xc[i] = 0.0;
    xc[DIM(X_Q_0)] = 1.0;
    /* the velocities: by name prefix, so that this file fits any model */
    for (i = 0; i < NV; ++i) {
        const char *v = FN(velocity_names)[i];
        vbar[i] = strncmp(v, "omega_swr_", 10) == 0 ? 150.0          /* wheel rate, rad/s */
                : strncmp(v, "delta_dot_", 10) == 0 ? 0.01 * (i % 3 + 1)   /* gimbal rates, rad/s */
                : 0.0;                                                 /* modal rates mu: at rest */
    }
    vbar[DIM(V_OMEGA_X)] = 0.01; vbar[DIM(V_OMEGA_Y)] = -0.02; vbar[DIM(V_OMEGA_Z)] = 0.015;   /* rad/s */
    vbar[DIM(V_V_X)] = 0.002; vbar[DIM(V_V_Y)] = -0.001;                                    /* m/s */
    if ((rc = FN(initial_state)(xc, vbar, p, z, work)) != 0) {
        fprintf(stderr, "initial_state: error %d\n", rc);
        return 1;
    }
    for (i = 0; i < 3; ++i) z[NX + i] = 0.0;
    if ((rc = FN(prepare)(p, pd)) != 0) {
        fprintf(stderr, "prepare: error %d\n", rc);
        return 1;
    }

    /* constant internal motor torques (gimbal and wheel motors), no external torque or force */
    for (i = 0; i < NU; ++i) {
        const char *n = FN(input_names)[i];
        u[i] = (strncmp(n, "g_e_", 4) == 0 || strncmp(n, "f_e_", 4) == 0) ? 0.0 : 0.002 * ((i % 3) - 1.0) + 0.001;
    }

    for (i = 0; i < NV; ++i) printf("v0 %s %.17g\n", FN(velocity_names)[i], vbar[i]);
    for (i = 0; i < NX; ++i) printf("x0 %s %.17g\n", FN(state_names)[i], z[i]);
    inertial_momentum(z, H0);
    h0 = sqrt(H0[0] * H0[0] + H0[1] * H0[1] + H0[2] * H0[2]);
    printf("H0 %.17g %.17g %.17g\n", H0[0], H0[1], H0[2]);
    for (k = 0; k < N_STEPS; ++k) {
        double d;
        if ((rc = rk4_step(z, u, pd, dt, work)) != 0) {
            fprintf(stderr, "rhs: error %d at step %d\n", rc, k);
            return 1;
        }
        inertial_momentum(z, H);
        d = sqrt((H[0] - H0[0]) * (H[0] - H0[0]) + (H[1] - H0[1]) * (H[1] - H0[1]) + (H[2] - H0[2]) * (H[2] - H0[2])) / h0;
        if (d > drift) drift = d;
    }
    for (i = 0; i < NX; ++i) printf("x %s %.17g\n", FN(state_names)[i], z[i]);
    printf("drift %.3e\n", drift);
    if (!(drift <= DRIFT_BOUND)) {
        fprintf(stderr, "inertial angular momentum drifted by %.3e (bound %.1e)\n", drift, DRIFT_BOUND);
        return 1;
    }
    return 0;
}
