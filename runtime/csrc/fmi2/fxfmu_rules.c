/*
 * flexmex FMI 2.0 layer -- the spacecraft parameter rules at run time.
 *
 * The same rules as derive/rules.py (applied by derive.spec to a spacecraft file and by
 * runtime/model.py LoadedModel.validate_params to a parameter vector), on the FMU's parameter
 * vector: every parameter finite and |p| <= MAG_MAX; hub mass positive; hub inertia positive
 * definite with the triangle inequality; the mass-centre rule (the inertia about the mass
 * centre, I - (|c|^2 1 - c c^T)/m, positive definite and obeying the triangle inequality);
 * unit axes and normals, spin axis orthogonal to the gimbal axis, rotor inertias >= 0,
 * I_sw > 0, I_gg + I_tw > 0 for a gimballed device (seed eq. 22), beam rho, l, EI > 0,
 * |r0| = l, n . r0 = 0 (seed Sec. 4.1).  The table of rules (which parameters, named how) is
 * written per model by runtime/fmu from the same model information validate_params uses; the
 * tolerances are derive.rules' constants.
 */
#include <math.h>
#include <stdio.h>

#include "fxfmu.h"

/* ascending eigenvalues of a symmetric 3x3 matrix (cyclic Jacobi) */
static void fxf_eig3(double A[3][3], double lam[3])
{
    double a[3][3];
    int i, j, k, sweep;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            a[i][j] = 0.5 * (A[i][j] + A[j][i]);
    for (sweep = 0; sweep < 50; sweep++) {
        double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
        if (off == 0.0)
            break;
        for (i = 0; i < 2; i++) {
            for (j = i + 1; j < 3; j++) {
                double theta, t, c, s;
                if (a[i][j] == 0.0)
                    continue;
                theta = (a[j][j] - a[i][i]) / (2.0 * a[i][j]);
                t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (k = 0; k < 3; k++) {           /* columns i, j */
                    double aki = a[k][i], akj = a[k][j];
                    a[k][i] = c * aki - s * akj;
                    a[k][j] = s * aki + c * akj;
                }
                for (k = 0; k < 3; k++) {           /* rows i, j */
                    double aik = a[i][k], ajk = a[j][k];
                    a[i][k] = c * aik - s * ajk;
                    a[j][k] = s * aik + c * ajk;
                }
            }
        }
    }
    lam[0] = a[0][0];
    lam[1] = a[1][1];
    lam[2] = a[2][2];
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2 - i; j++)
            if (lam[j] > lam[j + 1]) {
                double t = lam[j];
                lam[j] = lam[j + 1];
                lam[j + 1] = t;
            }
}

static void fxf_inertia(const double *p, const int *ix, double I[3][3])
{
    I[0][0] = p[ix[0]]; I[0][1] = p[ix[1]]; I[0][2] = p[ix[2]];
    I[1][0] = p[ix[1]]; I[1][1] = p[ix[3]]; I[1][2] = p[ix[4]];
    I[2][0] = p[ix[2]]; I[2][1] = p[ix[4]]; I[2][2] = p[ix[5]];
}

static double fxf_norm3(const double *p, const int *ix)
{
    return sqrt(p[ix[0]] * p[ix[0]] + p[ix[1]] * p[ix[1]] + p[ix[2]] * p[ix[2]]);
}

static double fxf_dot3(const double *p, const int *ia, const int *ib)
{
    return p[ia[0]] * p[ib[0]] + p[ia[1]] * p[ib[1]] + p[ia[2]] * p[ib[2]];
}

static int fxf_principal(const fxf_model *m, const double lam[3], const char *what, const char *where,
                         char *msg, int nmsg)
{
    if (!(lam[0] > m->tol.tol_pd * fabs(lam[2]))) {
        snprintf(msg, (size_t)nmsg, "%s: %s must be positive definite (principal moments %.17g, %.17g, %.17g)",
                 where, what, lam[0], lam[1], lam[2]);
        return 1;
    }
    if (lam[0] + lam[1] < lam[2] * (1.0 - m->tol.tol_triangle)) {
        snprintf(msg, (size_t)nmsg, "%s: %s has principal moments %.17g, %.17g, %.17g breaking the "
                 "triangle inequality I1 + I2 >= I3", where, what, lam[0], lam[1], lam[2]);
        return 1;
    }
    return 0;
}

static int fxf_positive(const fxf_model *m, double x, const char *where, const char *what, char *msg, int nmsg)
{
    if (!(x > 0.0)) {
        snprintf(msg, (size_t)nmsg, "%s: %s must be positive, got %.17g", where, what, x);
        return 1;
    }
    if (x < m->tol.mag_min) {
        snprintf(msg, (size_t)nmsg, "%s: %s must be at least %g (got %.17g: so small a value makes the "
                 "equations lose every digit)", where, what, m->tol.mag_min, x);
        return 1;
    }
    return 0;
}

int fxf_check_params(const fxf_model *m, const double *p, char *msg, int nmsg)
{
    int k;
    msg[0] = '\0';
    for (k = 0; k < m->np; k++) {
        if (!isfinite(p[k])) {
            snprintf(msg, (size_t)nmsg, "%s: must be finite, got %g", m->param_names[k], p[k]);
            return 1;
        }
        if (fabs(p[k]) > m->tol.mag_max) {
            snprintf(msg, (size_t)nmsg, "%s: magnitude %.6g is beyond the limit %g (SI units: no spacecraft "
                     "is this large)", m->param_names[k], p[k], m->tol.mag_max);
            return 1;
        }
    }
    for (k = 0; k < m->nrules; k++) {
        const fxf_rule *r = &m->rules[k];
        const int *ix = r->idx;
        double I[3][3], lam[3];
        switch (r->kind) {
        case FXF_RULE_HUB_MASS:
            if (fxf_positive(m, p[ix[0]], r->where, "hub mass", msg, nmsg))
                return 1;
            break;
        case FXF_RULE_HUB_INERTIA:
            fxf_inertia(p, ix, I);
            fxf_eig3(I, lam);
            if (fxf_principal(m, lam, "hub inertia", r->where, msg, nmsg))
                return 1;
            break;
        case FXF_RULE_MASS_CENTRE: {
            double mass = p[ix[0]], c[3], cc, Ic[3][3], lamI[3], scale;
            int i, j;
            c[0] = p[ix[1]]; c[1] = p[ix[2]]; c[2] = p[ix[3]];
            cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
            fxf_inertia(p, ix + 4, I);
            for (i = 0; i < 3; i++)
                for (j = 0; j < 3; j++)
                    Ic[i][j] = I[i][j] - ((i == j ? cc : 0.0) - c[i] * c[j]) / mass;
            fxf_eig3(Ic, lam);
            fxf_eig3(I, lamI);
            scale = fabs(lamI[0]) > fabs(lamI[2]) ? fabs(lamI[0]) : fabs(lamI[2]);
            if (!(lam[0] > m->tol.tol_pd * scale)) {
                snprintf(msg, (size_t)nmsg, "%s: with this first moment c = (%.17g, %.17g, %.17g) the inertia "
                         "about the mass centre, I - (|c|^2 1 - c c^T)/m, is not positive definite (principal "
                         "moments %.17g, %.17g, %.17g) (set c, m and I together)",
                         r->where, c[0], c[1], c[2], lam[0], lam[1], lam[2]);
                return 1;
            }
            if (lam[0] + lam[1] < lam[2] * (1.0 - m->tol.tol_triangle)) {
                snprintf(msg, (size_t)nmsg, "%s: with this first moment c = (%.17g, %.17g, %.17g) the inertia "
                         "about the mass centre has principal moments %.17g, %.17g, %.17g breaking the triangle "
                         "inequality I1 + I2 >= I3 (set c, m and I together)",
                         r->where, c[0], c[1], c[2], lam[0], lam[1], lam[2]);
                return 1;
            }
            break;
        }
        case FXF_RULE_UNIT: {
            double n = fxf_norm3(p, ix);
            if (fabs(n - 1.0) > m->tol.tol_unit) {
                snprintf(msg, (size_t)nmsg, "%s: must be a unit vector (|a| = %.12g, tolerance %g); axes are "
                         "not re-normalised: set all three components", r->where, n, m->tol.tol_unit);
                return 1;
            }
            break;
        }
        case FXF_RULE_ORTHOGONAL: {
            double d = fxf_dot3(p, ix, ix + 3);
            if (fabs(d) > m->tol.tol_unit) {
                snprintf(msg, (size_t)nmsg, "%s: must be orthogonal to the spin axis (a_s0 . a_g = %.3g, "
                         "tolerance %g)", r->where, d, m->tol.tol_unit);
                return 1;
            }
            break;
        }
        case FXF_RULE_NONNEGATIVE:
            if (p[ix[0]] < 0.0) {
                snprintf(msg, (size_t)nmsg, "%s: must be non-negative, got %.17g", r->where, p[ix[0]]);
                return 1;
            }
            break;
        case FXF_RULE_POSITIVE:
            if (fxf_positive(m, p[ix[0]], r->where, "the value", msg, nmsg))
                return 1;
            break;
        case FXF_RULE_GIMBAL:
            if (!(p[ix[0]] + p[ix[1]] > 0.0)) {
                snprintf(msg, (size_t)nmsg, "%s: gimballed device needs positive gimbal-axis inertia I_gg + I_tw > 0 "
                         "(seed eq. 22), got I_gg = %.17g, I_tw = %.17g", r->where, p[ix[0]], p[ix[1]]);
                return 1;
            }
            break;
        case FXF_RULE_BEAM_LENGTH: {
            double n = fxf_norm3(p, ix), l = p[ix[3]];
            if (fabs(n - l) > m->tol.tol_rel * l) {
                snprintf(msg, (size_t)nmsg, "%s: length |r0| = %.12g must equal the beam length l = %.12g "
                         "(tolerance %g relative); set r0 and l together", r->where, n, l, m->tol.tol_rel);
                return 1;
            }
            break;
        }
        case FXF_RULE_BEAM_NORMAL: {
            double d = fxf_dot3(p, ix, ix + 3), n = fxf_norm3(p, ix + 3);
            if (fabs(d) > m->tol.tol_rel * n) {
                snprintf(msg, (size_t)nmsg, "%s: must be orthogonal to the beam direction r0 (n.r0 = %.3g; seed "
                         "Sec. 4.1 assumes n.r0 = 0)", r->where, d);
                return 1;
            }
            break;
        }
        default:
            snprintf(msg, (size_t)nmsg, "internal: unknown parameter rule %d", r->kind);
            return 1;
        }
    }
    return 0;
}
