/* Embedding a flexmex-generated model: the small flexible satellite with three momentum
 * wheels (configs/smallsat_mw.toml) performs a 10 s manoeuvre under constant wheel motor
 * torques, integrated with fixed-step RK4.  No external loads: the system angular momentum
 * |h| about the body origin is conserved (the linear momentum p starts, and stays, zero).
 *
 * Build: make [MODEL_DIR=../../generated/smallsat_mw]; run: ./embed
 * Output: "x0 <name> <value>" (initial state), "x <name> <value>" (final state),
 * "hnorm0 <|h| at t=0>", "hnorm <|h| at t_end>", all with 17 significant digits.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "smallsat_mw.h"

#define NX SMALLSAT_MW_NX
#define NU SMALLSAT_MW_NU
#define NP SMALLSAT_MW_NP
#define NV SMALLSAT_MW_NV

static const double T_END = 10.0;                        /* s */
static const int N_STEPS = 1000;                         /* dt = 0.01 s */
static const double OMEGA_SWR0 = 144.0;                  /* rad/s: h_swa0 = 7.2 = I_sw * 144 (Table 5) */
static const double WHEEL_TORQUE[3] = {0.02, -0.01, 0.015};  /* g_w_1..3, N m */

/* index of `name` in a model's name table, or -1 */
static int index_of(const char *const *names, int n, const char *name)
{
    int i;
    for (i = 0; i < n; ++i)
        if (strcmp(names[i], name) == 0) return i;
    return -1;
}

/* the state holding the momentum conjugate to velocity `v` (omega_x -> h_x, mu_1_2 -> h_nu_1_2, ...) */
static int momentum_index(const char *v)
{
    static const char *const rule[][2] = {
        {"omega_swr_", "h_swa_"}, {"omega_", "h_"}, {"v_", "p_"}, {"delta_dot_", "h_ga_"}, {"mu_", "h_nu_"}};
    char name[64];
    size_t k;
    for (k = 0; k < sizeof rule / sizeof rule[0]; ++k) {
        size_t n = strlen(rule[k][0]);
        if (strncmp(v, rule[k][0], n) == 0 && strlen(rule[k][1]) + strlen(v + n) < sizeof name) {
            strcpy(name, rule[k][1]);
            strcat(name, v + n);
            return index_of(smallsat_mw_state_names, NX, name);
        }
    }
    return -1;
}

static double hnorm(const double *x)
{
    return sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);       /* h_x, h_y, h_z come first */
}

static int rk4_step(double *x, const double *u, const double *p, double dt, double *work)
{
    double k1[NX], k2[NX], k3[NX], k4[NX], xt[NX];
    int i, rc;
    if ((rc = smallsat_mw_rhs(x, u, p, k1, work)) != 0) return rc;
    for (i = 0; i < NX; ++i) xt[i] = x[i] + 0.5 * dt * k1[i];
    if ((rc = smallsat_mw_rhs(xt, u, p, k2, work)) != 0) return rc;
    for (i = 0; i < NX; ++i) xt[i] = x[i] + 0.5 * dt * k2[i];
    if ((rc = smallsat_mw_rhs(xt, u, p, k3, work)) != 0) return rc;
    for (i = 0; i < NX; ++i) xt[i] = x[i] + dt * k3[i];
    if ((rc = smallsat_mw_rhs(xt, u, p, k4, work)) != 0) return rc;
    for (i = 0; i < NX; ++i) x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return 0;
}

int main(void)
{
    double p[NP], x[NX], u[NU], vbar[NV], Phi[NV * NV], work[SMALLSAT_MW_NWORK];
    double dt = T_END / N_STEPS;
    int i, j, k, rc;
    char wname[16];

    smallsat_mw_default_params(p);

    /* initial state: at rest, undeformed, q = identity, wheels at OMEGA_SWR0; the momenta
       follow from pbar = Phi(x) vbar (p0 = 0: no CMG), Phi at the configuration of x */
    for (i = 0; i < NX; ++i) x[i] = 0.0;
    x[index_of(smallsat_mw_state_names, NX, "q_0")] = 1.0;
    for (i = 0; i < NV; ++i)
        vbar[i] = strncmp(smallsat_mw_velocity_names[i], "omega_swr_", 10) == 0 ? OMEGA_SWR0 : 0.0;
    if ((rc = smallsat_mw_phi(x, p, Phi, work)) != 0) {
        fprintf(stderr, "smallsat_mw_phi: error %d\n", rc);
        return 1;
    }
    for (i = 0; i < NV; ++i) {
        double s = 0.0;
        int m = momentum_index(smallsat_mw_velocity_names[i]);
        if (m < 0) {
            fprintf(stderr, "no momentum state for %s\n", smallsat_mw_velocity_names[i]);
            return 1;
        }
        for (j = 0; j < NV; ++j) s += Phi[i * NV + j] * vbar[j];
        x[m] = s;
    }

    /* constant wheel torques, no external torque or force */
    for (i = 0; i < NU; ++i) u[i] = 0.0;
    for (j = 0; j < 3; ++j) {
        sprintf(wname, "g_w_%d", j + 1);
        if ((i = index_of(smallsat_mw_input_names, NU, wname)) < 0) {
            fprintf(stderr, "no input %s\n", wname);
            return 1;
        }
        u[i] = WHEEL_TORQUE[j];
    }

    for (i = 0; i < NX; ++i) printf("x0 %s %.17g\n", smallsat_mw_state_names[i], x[i]);
    printf("hnorm0 %.17g\n", hnorm(x));
    for (k = 0; k < N_STEPS; ++k) {
        if ((rc = rk4_step(x, u, p, dt, work)) != 0) {
            fprintf(stderr, "smallsat_mw_rhs: error %d at step %d\n", rc, k);
            return 1;
        }
    }
    for (i = 0; i < NX; ++i) printf("x %s %.17g\n", smallsat_mw_state_names[i], x[i]);
    printf("hnorm %.17g\n", hnorm(x));
    return 0;
}
