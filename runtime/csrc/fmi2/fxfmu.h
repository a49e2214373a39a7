/*
 * flexmex FMI 2.0 layer -- the contract between the generic FMU code (fxfmu.c, fxfmu_rules.c)
 * and the ONE model-specific file generated per model (templates/fmu_model.c.j2 ->
 * <name>_fmu.c), which fills an fxf_model descriptor from the generated C API
 * (docs/INTERFACES.md).  The generic layer implements every fmi2 function (Model Exchange and
 * Co-Simulation), their state machine, the memory (through the importer's callbacks only), the
 * parameter rules and the Co-Simulation integrators (runtime/csrc/integrate.c).
 *
 * C99.  The value references of the Real variables are laid out by runtime/fmu (Python, which
 * writes modelDescription.xml) and passed in the descriptor, so there is one definition.
 */
#ifndef FLEXMEX_FXFMU_H
#define FLEXMEX_FXFMU_H

#ifdef __cplusplus
extern "C" {
#endif

/* the generated model functions (docs/INTERFACES.md) */
typedef int (*fxf_prepare_fn)(const double *p, double *pd);
typedef int (*fxf_rhs_fn)(const double *x, const double *u, const double *pd, double *xdot, double *work);
typedef int (*fxf_xp_fn)(const double *x, const double *p, double *out, double *work);
/* dz = d[xdot; y; vbar; T; V] / d[x; u] . [dx; du]  (exact: from the model's Jacobians) */
typedef int (*fxf_jvp_fn)(const double *x, const double *u, const double *p, const double *pd,
                          const double *dx, const double *du, double *dz, double *work);

/* parameter rules (derive/rules.py; runtime/model.py LoadedModel.validate_params) */
enum {
    FXF_RULE_HUB_MASS = 1,      /* idx: m */
    FXF_RULE_HUB_INERTIA,       /* idx: I_xx I_xy I_xz I_yy I_yz I_zz */
    FXF_RULE_MASS_CENTRE,       /* idx: m c_x c_y c_z, then I_xx I_xy I_xz I_yy I_yz I_zz */
    FXF_RULE_UNIT,              /* idx: a_x a_y a_z */
    FXF_RULE_ORTHOGONAL,        /* idx: a_s0 (3), a_g (3) */
    FXF_RULE_NONNEGATIVE,       /* idx: one parameter */
    FXF_RULE_POSITIVE,          /* idx: one parameter (>= MAG_MIN) */
    FXF_RULE_GIMBAL,            /* idx: I_gg I_tw : I_gg + I_tw > 0 */
    FXF_RULE_BEAM_LENGTH,       /* idx: r0 (3), l */
    FXF_RULE_BEAM_NORMAL        /* idx: n (3), r0 (3) */
};

typedef struct {
    int kind;
    int idx[10];
    const char *where;          /* the parameter(s) named in the message */
} fxf_rule;

typedef struct {
    double tol_unit, tol_rel, tol_triangle, tol_pd, mag_max, mag_min;
} fxf_tolerances;

typedef struct {
    const char *name;           /* modelIdentifier */
    const char *guid;           /* the manifest's content hash */
    int nx, nu, np, ny, nv, npd, nwork, njwork;
    const double *p_default;    /* NP: the spacecraft file's parameters */
    const double *x_start;      /* NX: the start values of the states in modelDescription.xml */
    const char *const *param_names;
    const char *const *state_names;
    fxf_prepare_fn prepare;
    fxf_rhs_fn rhs_prepared;
    fxf_xp_fn outputs;          /* y(x, p) */
    fxf_xp_fn velocities_prepared; /* vbar(x, pd) */
    fxf_xp_fn energy;           /* [T, V](x, p) */
    fxf_jvp_fn jvp;
    const char *jvp_source;     /* where the Jacobian comes from (logged) */
    const fxf_rule *rules;
    int nrules;
    fxf_tolerances tol;
    /* value references of the Real variables (first of each block) */
    unsigned vr_x, vr_dx, vr_u, vr_p, vr_y, vr_v, vr_T, vr_V, vr_step, vr_rtol, vr_atol, vr_time, nreal;
    unsigned vr_solver;         /* Integer */
    int solver_default;         /* FXF_SOLVER_* */
    double step_default, rtol_default, atol_default;
} fxf_model;

#define FXF_SOLVER_RK4 0
#define FXF_SOLVER_DP5 1

/* defined by the model-specific file <name>_fmu.c */
const fxf_model *fxf_the_model(void);

/* fxfmu_rules.c: 0 if p obeys every rule, else 1 with a message naming the parameter(s) */
int fxf_check_params(const fxf_model *m, const double *p, char *msg, int nmsg);

#ifdef __cplusplus
}
#endif
#endif /* FLEXMEX_FXFMU_H */
