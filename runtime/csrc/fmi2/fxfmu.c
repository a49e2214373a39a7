/*
 * flexmex FMI 2.0 layer -- every fmi2 function of Model Exchange and Co-Simulation, generic over
 * the generated model (fxfmu.h; the model-specific <name>_fmu.c supplies the descriptor).
 *
 * - State machine: each function checks the instance's state against the states the FMI 2.0
 *   standard allows for it (FXF_ALLOW) and otherwise returns fmi2Error and logs why.
 * - Memory: only through the importer's allocateMemory/freeMemory callbacks (at
 *   fmi2Instantiate, fmi2GetFMUstate and fmi2FreeInstance); the generated model never
 *   allocates.  The FMU state is fixed-size: time, x, u, p, the solver settings, the last DP5
 *   step and the state-machine state (FXF_S_*), NS doubles, copied bit for bit by
 *   fmi2GetFMUstate / fmi2SetFMUstate and (with a header: magic, NS, a hash of the GUID) by
 *   fmi2SerializeFMUstate / fmi2DeSerializeFMUstate.
 * - Parameters: set any time the standard allows a tunable parameter to change; they are
 *   checked against the spacecraft rules (fxfmu_rules.c) and prepared (NAME_prepare, pd)
 *   before they are next used (fmi2ExitInitializationMode, fmi2NewDiscreteStates,
 *   fmi2EnterContinuousTimeMode, fmi2DoStep, fmi2GetDerivatives, fmi2GetReal of a computed
 *   variable, fmi2GetDirectionalDerivative): a broken rule or a Phi that NAME_prepare finds
 *   not positive definite is fmi2Error with a logger message naming the parameter.
 * - Co-Simulation: fmi2DoStep integrates with the runtime's integrators (integrate.c): RK4 at
 *   the internal step fmu_step (the communication step divided into equal steps no longer
 *   than fmu_step) or the adaptive Dormand-Prince 5(4) at fmu_rtol / fmu_atol (its last step
 *   carried to the next communication step), inputs held over the step.
 * - Directional derivatives: exact, from the model's Jacobians (fxf_model.jvp), for ME and CS.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fxfmu.h"
#include "integrate.h"

/* ------------------------------------------------------------------ states of an instance */
#define FXF_S_INSTANTIATED   (1u << 0)
#define FXF_S_INIT           (1u << 1)
#define FXF_S_EVENT          (1u << 2)
#define FXF_S_CONT           (1u << 3)
#define FXF_S_STEP_COMPLETE  (1u << 4)
#define FXF_S_STEP_FAILED    (1u << 5)
#define FXF_S_STEP_CANCELED  (1u << 6)
#define FXF_S_TERMINATED     (1u << 7)
#define FXF_S_ERROR          (1u << 8)
#define FXF_S_FATAL          (1u << 9)

#define FXF_ANY_ALIVE (FXF_S_INSTANTIATED | FXF_S_INIT | FXF_S_EVENT | FXF_S_CONT | FXF_S_STEP_COMPLETE | \
                       FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED | FXF_S_ERROR)
#define FXF_GETTABLE (FXF_S_INIT | FXF_S_EVENT | FXF_S_CONT | FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | \
                      FXF_S_STEP_CANCELED | FXF_S_TERMINATED | FXF_S_ERROR)
#define FXF_SETTABLE (FXF_S_INSTANTIATED | FXF_S_INIT | FXF_S_EVENT | FXF_S_CONT | FXF_S_STEP_COMPLETE)

/* the serialized state: doubles, in this order */
#define FXF_SERIAL_MAGIC 0x46584d5532763031ULL   /* "FXMU2v01" */

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    fmi2Type type;
    int logging;
    const fxf_model *m;
    double *blk;                    /* everything below, one allocation */
    size_t ns;                      /* doubles of the state part (serialized) */
    /* the state part */
    double *t, *x, *u, *p, *step, *rtol, *atol, *solver, *h_last, *fsm;
    /* scratch */
    double *pd, *work, *xdot, *z, *dx, *du, *dz, *jwork, *iwork, *xout;
    size_t niwork;
    int pd_valid, xdot_valid, z_valid;
} fxf_inst;

typedef struct {
    size_t ns;
    double s[1];
} fxf_saved;

static const char *fxf_state_name(unsigned s)
{
    switch (s) {
    case FXF_S_INSTANTIATED: return "instantiated";
    case FXF_S_INIT: return "initialization mode";
    case FXF_S_EVENT: return "event mode";
    case FXF_S_CONT: return "continuous-time mode";
    case FXF_S_STEP_COMPLETE: return "step complete";
    case FXF_S_STEP_FAILED: return "step failed";
    case FXF_S_STEP_CANCELED: return "step canceled";
    case FXF_S_TERMINATED: return "terminated";
    case FXF_S_ERROR: return "error";
    case FXF_S_FATAL: return "fatal";
    default: return "unknown";
    }
}

static unsigned fxf_fsm(const fxf_inst *s) { return (unsigned)*s->fsm; }
static void fxf_set_fsm(fxf_inst *s, unsigned st) { *s->fsm = (double)st; }

/* the message goes to the logger with every '%' doubled: it is passed as the format */
static void fxf_log(const fxf_inst *s, fmi2Status status, const char *category, const char *fmt, ...)
{
    char buf[1024], out[2048];
    size_t i, j;
    va_list ap;
    if (!s || !s->cb.logger)
        return;
    if (status == fmi2OK && !s->logging)
        return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    for (i = 0, j = 0; buf[i] && j + 2 < sizeof out; i++) {
        out[j++] = buf[i];
        if (buf[i] == '%')
            out[j++] = '%';
    }
    out[j] = '\0';
    s->cb.logger(s->cb.componentEnvironment, s->name ? s->name : "?", status, category, out);
}

#define FXF_ERR(s, ...) fxf_log((s), fmi2Error, "logStatusError", __VA_ARGS__)

/* the state-machine check of every call */
static int fxf_allow(fxf_inst *s, const char *fn, unsigned mask)
{
    if (!s)
        return 0;
    if (!(fxf_fsm(s) & mask)) {
        FXF_ERR(s, "%s: not allowed in state '%s' (FMI 2.0 state machine)", fn, fxf_state_name(fxf_fsm(s)));
        return 0;
    }
    fxf_log(s, fmi2OK, "logAll", "%s", fn);
    return 1;
}

#define FXF_ALLOW(fn, mask) \
    fxf_inst *s = (fxf_inst *)c; \
    if (!fxf_allow(s, fn, (mask))) \
        return fmi2Error

static fmi2Status fxf_fail(fxf_inst *s)
{
    fxf_set_fsm(s, FXF_S_ERROR);
    return fmi2Error;
}

/* ------------------------------------------------------------------ memory */
static void *fxf_alloc(const fmi2CallbackFunctions *cb, size_t n, size_t size)
{
    return cb->allocateMemory(n, size);      /* calloc semantics (FMI 2.0): zeroed */
}

static void fxf_reset_state(fxf_inst *s)
{
    const fxf_model *m = s->m;
    int i;
    *s->t = 0.0;
    for (i = 0; i < m->nx; i++)
        s->x[i] = m->x_start[i];
    for (i = 0; i < m->nu; i++)
        s->u[i] = 0.0;
    for (i = 0; i < m->np; i++)
        s->p[i] = m->p_default[i];
    *s->step = m->step_default;
    *s->rtol = m->rtol_default;
    *s->atol = m->atol_default;
    *s->solver = (double)m->solver_default;
    *s->h_last = 0.0;
    fxf_set_fsm(s, FXF_S_INSTANTIATED);
    s->pd_valid = s->xdot_valid = s->z_valid = 0;
}

static void fxf_invalidate(fxf_inst *s)
{
    s->xdot_valid = s->z_valid = 0;
}

/* ------------------------------------------------------------------ model evaluations */
static const char *fxf_rc_text(int rc)
{
    switch (rc) {
    case 1: return "non-finite input (an element of x, u or the parameters is NaN or Inf)";
    case 2: return "Phi (the momentum map) is not positive definite";
    case 3: return "non-finite result at finite inputs (overflow)";
    case 4: return "pd was not written by this model's prepare (ABI hash mismatch)";
    default: return "error";
    }
}

/* the parameter rules and NAME_prepare, once per parameter change */
static fmi2Status fxf_ensure_pd(fxf_inst *s, const char *fn)
{
    char msg[900];
    int rc;
    if (s->pd_valid)
        return fmi2OK;
    if (fxf_check_params(s->m, s->p, msg, (int)sizeof msg)) {
        FXF_ERR(s, "%s: parameter %s", fn, msg);
        return fxf_fail(s);
    }
    rc = s->m->prepare(s->p, s->pd);
    if (rc != 0) {
        FXF_ERR(s, "%s: parameters rejected by %s_prepare (code %d: %s%s)", fn, s->m->name, rc, fxf_rc_text(rc),
                rc == 2 ? " at the parameter-only pivots of its factorization: check the inertias and masses" : "");
        return fxf_fail(s);
    }
    s->pd_valid = 1;
    return fmi2OK;
}

static fmi2Status fxf_derivatives(fxf_inst *s, const char *fn)
{
    int rc;
    if (s->xdot_valid)
        return fmi2OK;
    if (fxf_ensure_pd(s, fn) != fmi2OK)
        return fmi2Error;
    rc = s->m->rhs_prepared(s->x, s->u, s->pd, s->xdot, s->work);
    if (rc != 0) {
        FXF_ERR(s, "%s: %s_rhs_prepared failed at t = %.17g (code %d: %s)", fn, s->m->name, *s->t, rc, fxf_rc_text(rc));
        return fxf_fail(s);
    }
    s->xdot_valid = 1;
    return fmi2OK;
}

/* z = [y; vbar; T; V] */
static fmi2Status fxf_outputs(fxf_inst *s, const char *fn)
{
    const fxf_model *m = s->m;
    int rc;
    if (s->z_valid)
        return fmi2OK;
    if (fxf_ensure_pd(s, fn) != fmi2OK)
        return fmi2Error;
    rc = m->outputs(s->x, s->p, s->z, s->work);
    if (rc == 0)
        rc = m->velocities_prepared(s->x, s->pd, s->z + m->ny, s->work);
    if (rc == 0)
        rc = m->energy(s->x, s->p, s->z + m->ny + m->nv, s->work);
    if (rc != 0) {
        FXF_ERR(s, "%s: the outputs failed at t = %.17g (code %d: %s)", fn, *s->t, rc, fxf_rc_text(rc));
        return fxf_fail(s);
    }
    s->z_valid = 1;
    return fmi2OK;
}

/* ------------------------------------------------------------------ common functions */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    FXF_ALLOW("fmi2SetDebugLogging", FXF_ANY_ALIVE);
    (void)nCategories;
    (void)categories;
    s->logging = loggingOn ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    const fxf_model *m = fxf_the_model();
    fxf_inst *s;
    size_t n, ndp5, nrk4, nz, len;
    double *b;
    (void)fmuResourceLocation;
    (void)visible;
    if (!functions || !functions->allocateMemory || !functions->freeMemory)
        return NULL;
    if (!instanceName)
        instanceName = "";
    if (!fmuGUID || strcmp(fmuGUID, m->guid) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: GUID mismatch: this binary is model %s with GUID %s, "
                              "the modelDescription.xml used has another", m->name, m->guid);
        return NULL;
    }
    if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: unknown fmuType");
        return NULL;
    }
    s = (fxf_inst *)fxf_alloc(functions, 1, sizeof(fxf_inst));
    if (!s)
        return NULL;
    s->cb = *functions;
    s->m = m;
    s->type = fmuType;
    s->logging = loggingOn ? 1 : 0;
    len = strlen(instanceName);
    s->name = (char *)fxf_alloc(functions, len + 1, 1);
    if (!s->name) {
        functions->freeMemory(s);
        return NULL;
    }
    memcpy(s->name, instanceName, len + 1);
    ndp5 = fx_dp5_work_size(m->nx, m->nu);
    nrk4 = fx_rk4_work_size(m->nx, m->nu);
    s->niwork = ndp5 > nrk4 ? ndp5 : nrk4;
    nz = (size_t)(m->ny + m->nv + 2);
    s->ns = (size_t)(1 + m->nx + m->nu + m->np + 6);
    n = s->ns + (size_t)m->npd + (size_t)m->nwork + (size_t)m->nx + nz + (size_t)m->nx + (size_t)m->nu +
        ((size_t)m->nx + nz) + (size_t)m->njwork + s->niwork + (size_t)m->nx;
    s->blk = (double *)fxf_alloc(functions, n, sizeof(double));
    if (!s->blk) {
        functions->freeMemory(s->name);
        functions->freeMemory(s);
        return NULL;
    }
    b = s->blk;
    s->t = b; b += 1;
    s->x = b; b += m->nx;
    s->u = b; b += m->nu;
    s->p = b; b += m->np;
    s->step = b++; s->rtol = b++; s->atol = b++; s->solver = b++; s->h_last = b++; s->fsm = b++;
    s->pd = b; b += m->npd;
    s->work = b; b += m->nwork;
    s->xdot = b; b += m->nx;
    s->z = b; b += nz;
    s->dx = b; b += m->nx;
    s->du = b; b += m->nu;
    s->dz = b; b += (size_t)m->nx + nz;
    s->jwork = b; b += m->njwork;
    s->iwork = b; b += s->niwork;
    s->xout = b;
    fxf_reset_state(s);
    fxf_log(s, fmi2OK, "logAll", "fmi2Instantiate: %s (%s), directional derivatives from %s", m->name,
            fmuType == fmi2ModelExchange ? "Model Exchange" : "Co-Simulation", m->jvp_source);
    return s;
}

void fmi2FreeInstance(fmi2Component c)
{
    fxf_inst *s = (fxf_inst *)c;
    fmi2CallbackFreeMemory fr;
    if (!s)
        return;
    fr = s->cb.freeMemory;
    fr(s->blk);
    fr(s->name);
    fr(s);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    FXF_ALLOW("fmi2SetupExperiment", FXF_S_INSTANTIATED);
    (void)stopTimeDefined;
    (void)stopTime;
    if (!isfinite(startTime)) {
        FXF_ERR(s, "fmi2SetupExperiment: startTime must be finite");
        return fmi2Error;
    }
    *s->t = startTime;
    if (toleranceDefined && s->type == fmi2CoSimulation) {
        if (!(tolerance > 0.0 && tolerance < 1.0)) {
            FXF_ERR(s, "fmi2SetupExperiment: tolerance %g must be in (0, 1)", tolerance);
            return fmi2Error;
        }
        *s->rtol = tolerance;                 /* the DP5 tolerance (fmu_rtol set later wins) */
    }
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    FXF_ALLOW("fmi2EnterInitializationMode", FXF_S_INSTANTIATED);
    fxf_set_fsm(s, FXF_S_INIT);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    FXF_ALLOW("fmi2ExitInitializationMode", FXF_S_INIT);
    s->pd_valid = 0;                          /* always re-check the rules here */
    fxf_invalidate(s);
    if (fxf_derivatives(s, "fmi2ExitInitializationMode") != fmi2OK)
        return fmi2Error;
    fxf_set_fsm(s, s->type == fmi2ModelExchange ? FXF_S_EVENT : FXF_S_STEP_COMPLETE);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    FXF_ALLOW("fmi2Terminate", FXF_S_EVENT | FXF_S_CONT | FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED);
    fxf_set_fsm(s, FXF_S_TERMINATED);
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    FXF_ALLOW("fmi2Reset", FXF_ANY_ALIVE);
    fxf_reset_state(s);
    return fmi2OK;
}

/* ------------------------------------------------------------------ get / set */
enum { FXF_V_X, FXF_V_DX, FXF_V_U, FXF_V_P, FXF_V_Z, FXF_V_STEP, FXF_V_RTOL, FXF_V_ATOL, FXF_V_TIME, FXF_V_BAD };

static int fxf_classify(const fxf_model *m, fmi2ValueReference vr, int *k)
{
    unsigned nz = (unsigned)(m->ny + m->nv + 2);
    if (vr >= m->vr_x && vr < m->vr_x + (unsigned)m->nx) { *k = (int)(vr - m->vr_x); return FXF_V_X; }
    if (vr >= m->vr_dx && vr < m->vr_dx + (unsigned)m->nx) { *k = (int)(vr - m->vr_dx); return FXF_V_DX; }
    if (vr >= m->vr_u && vr < m->vr_u + (unsigned)m->nu) { *k = (int)(vr - m->vr_u); return FXF_V_U; }
    if (vr >= m->vr_p && vr < m->vr_p + (unsigned)m->np) { *k = (int)(vr - m->vr_p); return FXF_V_P; }
    if (vr >= m->vr_y && vr < m->vr_y + nz) { *k = (int)(vr - m->vr_y); return FXF_V_Z; }
    *k = 0;
    if (vr == m->vr_step) return FXF_V_STEP;
    if (vr == m->vr_rtol) return FXF_V_RTOL;
    if (vr == m->vr_atol) return FXF_V_ATOL;
    if (vr == m->vr_time) return FXF_V_TIME;
    return FXF_V_BAD;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    size_t i;
    int k;
    FXF_ALLOW("fmi2GetReal", FXF_GETTABLE);
    if (nvr > 0 && (!vr || !value)) {
        FXF_ERR(s, "fmi2GetReal: NULL argument");
        return fmi2Error;
    }
    for (i = 0; i < nvr; i++) {
        switch (fxf_classify(s->m, vr[i], &k)) {
        case FXF_V_X: value[i] = s->x[k]; break;
        case FXF_V_U: value[i] = s->u[k]; break;
        case FXF_V_P: value[i] = s->p[k]; break;
        case FXF_V_STEP: value[i] = *s->step; break;
        case FXF_V_RTOL: value[i] = *s->rtol; break;
        case FXF_V_ATOL: value[i] = *s->atol; break;
        case FXF_V_TIME: value[i] = *s->t; break;
        case FXF_V_DX:
            if (fxf_derivatives(s, "fmi2GetReal") != fmi2OK)
                return fmi2Error;
            value[i] = s->xdot[k];
            break;
        case FXF_V_Z:
            if (fxf_outputs(s, "fmi2GetReal") != fmi2OK)
                return fmi2Error;
            value[i] = s->z[k];
            break;
        default:
            FXF_ERR(s, "fmi2GetReal: unknown value reference %u", (unsigned)vr[i]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    size_t i;
    int k;
    unsigned st;
    FXF_ALLOW("fmi2SetReal", FXF_SETTABLE);
    st = fxf_fsm(s);
    if (nvr > 0 && (!vr || !value)) {
        FXF_ERR(s, "fmi2SetReal: NULL argument");
        return fmi2Error;
    }
    for (i = 0; i < nvr; i++) {
        int cls = fxf_classify(s->m, vr[i], &k);
        const unsigned before_init = FXF_S_INSTANTIATED | FXF_S_INIT;
        const unsigned tunable = FXF_S_INSTANTIATED | FXF_S_INIT | FXF_S_EVENT | FXF_S_STEP_COMPLETE;
        switch (cls) {
        case FXF_V_X:
            if (!(st & before_init)) {
                FXF_ERR(s, "fmi2SetReal: state %s can be set only before the end of initialization "
                        "(use fmi2SetContinuousStates or fmi2SetFMUstate)", s->m->state_names[k]);
                return fmi2Error;
            }
            s->x[k] = value[i];
            break;
        case FXF_V_U:
            s->u[k] = value[i];
            break;
        case FXF_V_P:
            if (!(st & tunable)) {
                FXF_ERR(s, "fmi2SetReal: parameter %s cannot change in state '%s'", s->m->param_names[k],
                        fxf_state_name(st));
                return fmi2Error;
            }
            s->p[k] = value[i];
            s->pd_valid = 0;              /* checked and prepared before the next use */
            break;
        case FXF_V_STEP: case FXF_V_RTOL: case FXF_V_ATOL: {
            const char *nm = cls == FXF_V_STEP ? "fmu_step" : cls == FXF_V_RTOL ? "fmu_rtol" : "fmu_atol";
            double v = value[i];
            if (!(st & tunable)) {
                FXF_ERR(s, "fmi2SetReal: parameter %s cannot change in state '%s'", nm, fxf_state_name(st));
                return fmi2Error;
            }
            if (!(isfinite(v) && v > 0.0) || (cls == FXF_V_RTOL && !(v < 1.0))) {
                FXF_ERR(s, "fmi2SetReal: parameter %s must be %s, got %g", nm,
                        cls == FXF_V_RTOL ? "in (0, 1)" : "positive and finite", v);
                return fmi2Error;
            }
            if (cls == FXF_V_STEP) *s->step = v;
            else if (cls == FXF_V_RTOL) *s->rtol = v;
            else *s->atol = v;
            break;
        }
        case FXF_V_DX: case FXF_V_Z: case FXF_V_TIME:
            FXF_ERR(s, "fmi2SetReal: value reference %u is a calculated variable and cannot be set",
                    (unsigned)vr[i]);
            return fmi2Error;
        default:
            FXF_ERR(s, "fmi2SetReal: unknown value reference %u", (unsigned)vr[i]);
            return fmi2Error;
        }
    }
    fxf_invalidate(s);
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    size_t i;
    FXF_ALLOW("fmi2GetInteger", FXF_GETTABLE);
    for (i = 0; i < nvr; i++) {
        if (vr[i] != s->m->vr_solver) {
            FXF_ERR(s, "fmi2GetInteger: unknown value reference %u", (unsigned)vr[i]);
            return fmi2Error;
        }
        value[i] = (fmi2Integer)*s->solver;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    size_t i;
    FXF_ALLOW("fmi2SetInteger", FXF_S_INSTANTIATED | FXF_S_INIT | FXF_S_EVENT | FXF_S_STEP_COMPLETE);
    for (i = 0; i < nvr; i++) {
        if (vr[i] != s->m->vr_solver) {
            FXF_ERR(s, "fmi2SetInteger: unknown value reference %u", (unsigned)vr[i]);
            return fmi2Error;
        }
        if (value[i] != FXF_SOLVER_RK4 && value[i] != FXF_SOLVER_DP5) {
            FXF_ERR(s, "fmi2SetInteger: parameter fmu_solver must be 0 (RK4) or 1 (Dormand-Prince 5(4)), got %d",
                    (int)value[i]);
            return fmi2Error;
        }
        *s->solver = (double)value[i];
        *s->h_last = 0.0;
    }
    return fmi2OK;
}

static fmi2Status fxf_no_vars(fxf_inst *s, const char *fn, size_t nvr, const fmi2ValueReference vr[])
{
    if (nvr == 0)
        return fmi2OK;
    FXF_ERR(s, "%s: unknown value reference %u (the model has no variables of this type)", fn, (unsigned)vr[0]);
    return fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    FXF_ALLOW("fmi2GetBoolean", FXF_GETTABLE);
    (void)value;
    return fxf_no_vars(s, "fmi2GetBoolean", nvr, vr);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    FXF_ALLOW("fmi2SetBoolean", FXF_SETTABLE);
    (void)value;
    return fxf_no_vars(s, "fmi2SetBoolean", nvr, vr);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    FXF_ALLOW("fmi2GetString", FXF_GETTABLE);
    (void)value;
    return fxf_no_vars(s, "fmi2GetString", nvr, vr);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    FXF_ALLOW("fmi2SetString", FXF_SETTABLE);
    (void)value;
    return fxf_no_vars(s, "fmi2SetString", nvr, vr);
}

/* ------------------------------------------------------------------ FMU state */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fxf_saved *sv;
    FXF_ALLOW("fmi2GetFMUstate", FXF_ANY_ALIVE);
    if (!FMUstate) {
        FXF_ERR(s, "fmi2GetFMUstate: NULL argument");
        return fmi2Error;
    }
    sv = (fxf_saved *)*FMUstate;
    if (sv && sv->ns != s->ns) {
        FXF_ERR(s, "fmi2GetFMUstate: the state given is not one of this model");
        return fmi2Error;
    }
    if (!sv) {
        sv = (fxf_saved *)fxf_alloc(&s->cb, 1, sizeof(fxf_saved) + (s->ns - 1) * sizeof(double));
        if (!sv) {
            FXF_ERR(s, "fmi2GetFMUstate: allocateMemory failed");
            return fmi2Error;
        }
        sv->ns = s->ns;
    }
    memcpy(sv->s, s->blk, s->ns * sizeof(double));
    *FMUstate = sv;
    return fmi2OK;
}

static void fxf_restore(fxf_inst *s, const double *state)
{
    memcpy(s->blk, state, s->ns * sizeof(double));
    s->pd_valid = 0;
    fxf_invalidate(s);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    const fxf_saved *sv = (const fxf_saved *)FMUstate;
    FXF_ALLOW("fmi2SetFMUstate", FXF_ANY_ALIVE);
    if (!sv || sv->ns != s->ns) {
        FXF_ERR(s, "fmi2SetFMUstate: not a state of this model");
        return fmi2Error;
    }
    fxf_restore(s, sv->s);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    FXF_ALLOW("fmi2FreeFMUstate", FXF_ANY_ALIVE);
    if (FMUstate && *FMUstate) {
        s->cb.freeMemory(*FMUstate);
        *FMUstate = NULL;
    }
    return fmi2OK;
}

static unsigned long long fxf_guid_hash(const char *g)
{
    unsigned long long h = 1469598103934665603ULL;   /* FNV-1a */
    for (; *g; g++) {
        h ^= (unsigned char)*g;
        h *= 1099511628211ULL;
    }
    return h;
}

#define FXF_HEADER 24u     /* magic, ns, hash of the GUID (8 bytes each) */

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    FXF_ALLOW("fmi2SerializedFMUstateSize", FXF_ANY_ALIVE);
    (void)FMUstate;
    if (!size)
        return fmi2Error;
    *size = FXF_HEADER + s->ns * sizeof(double);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    const fxf_saved *sv = (const fxf_saved *)FMUstate;
    unsigned long long hdr[3];
    FXF_ALLOW("fmi2SerializeFMUstate", FXF_ANY_ALIVE);
    if (!sv || sv->ns != s->ns || !serializedState || size < FXF_HEADER + s->ns * sizeof(double)) {
        FXF_ERR(s, "fmi2SerializeFMUstate: bad state or buffer (need %u bytes)",
                (unsigned)(FXF_HEADER + s->ns * sizeof(double)));
        return fmi2Error;
    }
    hdr[0] = FXF_SERIAL_MAGIC;
    hdr[1] = (unsigned long long)s->ns;
    hdr[2] = fxf_guid_hash(s->m->guid);
    memcpy(serializedState, hdr, sizeof hdr);
    memcpy(serializedState + FXF_HEADER, sv->s, s->ns * sizeof(double));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    unsigned long long hdr[3];
    fxf_saved *sv;
    FXF_ALLOW("fmi2DeSerializeFMUstate", FXF_ANY_ALIVE);
    if (!serializedState || !FMUstate || size != FXF_HEADER + s->ns * sizeof(double)) {
        FXF_ERR(s, "fmi2DeSerializeFMUstate: %u bytes given, a state of this model has %u",
                (unsigned)size, (unsigned)(FXF_HEADER + s->ns * sizeof(double)));
        return fmi2Error;
    }
    memcpy(hdr, serializedState, sizeof hdr);
    if (hdr[0] != FXF_SERIAL_MAGIC || hdr[1] != (unsigned long long)s->ns || hdr[2] != fxf_guid_hash(s->m->guid)) {
        FXF_ERR(s, "fmi2DeSerializeFMUstate: not a serialized state of model %s (GUID %s)", s->m->name, s->m->guid);
        return fmi2Error;
    }
    sv = (fxf_saved *)*FMUstate;
    if (sv && sv->ns != s->ns) {
        FXF_ERR(s, "fmi2DeSerializeFMUstate: the state given is not one of this model");
        return fmi2Error;
    }
    if (!sv) {
        sv = (fxf_saved *)fxf_alloc(&s->cb, 1, sizeof(fxf_saved) + (s->ns - 1) * sizeof(double));
        if (!sv) {
            FXF_ERR(s, "fmi2DeSerializeFMUstate: allocateMemory failed");
            return fmi2Error;
        }
        sv->ns = s->ns;
    }
    memcpy(sv->s, serializedState + FXF_HEADER, s->ns * sizeof(double));
    *FMUstate = sv;
    return fmi2OK;
}

/* ------------------------------------------------------------------ directional derivatives */
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    const fxf_model *m;
    size_t i;
    int k, rc;
    FXF_ALLOW("fmi2GetDirectionalDerivative", FXF_GETTABLE);
    m = s->m;
    if ((nKnown > 0 && (!vKnown_ref || !dvKnown)) || (nUnknown > 0 && (!vUnknown_ref || !dvUnknown))) {
        FXF_ERR(s, "fmi2GetDirectionalDerivative: NULL argument");
        return fmi2Error;
    }
    for (k = 0; k < m->nx; k++)
        s->dx[k] = 0.0;
    for (k = 0; k < m->nu; k++)
        s->du[k] = 0.0;
    for (i = 0; i < nKnown; i++) {
        int cls = fxf_classify(m, vKnown_ref[i], &k);
        if (cls == FXF_V_X)
            s->dx[k] += dvKnown[i];
        else if (cls == FXF_V_U)
            s->du[k] += dvKnown[i];
        else {
            FXF_ERR(s, "fmi2GetDirectionalDerivative: known %u is not a state or an input", (unsigned)vKnown_ref[i]);
            return fmi2Error;
        }
    }
    for (i = 0; i < nUnknown; i++) {
        int cls = fxf_classify(m, vUnknown_ref[i], &k);
        if (cls != FXF_V_DX && cls != FXF_V_Z) {
            FXF_ERR(s, "fmi2GetDirectionalDerivative: unknown %u is not a derivative or an output",
                    (unsigned)vUnknown_ref[i]);
            return fmi2Error;
        }
    }
    if (fxf_ensure_pd(s, "fmi2GetDirectionalDerivative") != fmi2OK)
        return fmi2Error;
    rc = m->jvp(s->x, s->u, s->p, s->pd, s->dx, s->du, s->dz, s->jwork);
    if (rc != 0) {
        FXF_ERR(s, "fmi2GetDirectionalDerivative: the Jacobian failed (code %d: %s)", rc, fxf_rc_text(rc));
        return fxf_fail(s);
    }
    for (i = 0; i < nUnknown; i++) {
        int cls = fxf_classify(m, vUnknown_ref[i], &k);
        dvUnknown[i] = cls == FXF_V_DX ? s->dz[k] : s->dz[m->nx + k];
    }
    return fmi2OK;
}

/* ------------------------------------------------------------------ Model Exchange */
static int fxf_is(fxf_inst *s, fmi2Type t, const char *fn)
{
    if (s->type != t) {
        FXF_ERR(s, "%s: only for a %s instance", fn, t == fmi2ModelExchange ? "Model Exchange" : "Co-Simulation");
        return 0;
    }
    return 1;
}

#define FXF_ME(fn) if (!fxf_is(s, fmi2ModelExchange, fn)) return fmi2Error
#define FXF_CS(fn) if (!fxf_is(s, fmi2CoSimulation, fn)) return fmi2Error

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    FXF_ALLOW("fmi2EnterEventMode", FXF_S_EVENT | FXF_S_CONT);
    FXF_ME("fmi2EnterEventMode");
    fxf_set_fsm(s, FXF_S_EVENT);
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *eventInfo)
{
    FXF_ALLOW("fmi2NewDiscreteStates", FXF_S_EVENT);
    FXF_ME("fmi2NewDiscreteStates");
    if (!eventInfo)
        return fmi2Error;
    if (fxf_ensure_pd(s, "fmi2NewDiscreteStates") != fmi2OK)
        return fmi2Error;
    eventInfo->newDiscreteStatesNeeded = fmi2False;
    eventInfo->terminateSimulation = fmi2False;
    eventInfo->nominalsOfContinuousStatesChanged = fmi2False;
    eventInfo->valuesOfContinuousStatesChanged = fmi2False;
    eventInfo->nextEventTimeDefined = fmi2False;
    eventInfo->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    FXF_ALLOW("fmi2EnterContinuousTimeMode", FXF_S_EVENT);
    FXF_ME("fmi2EnterContinuousTimeMode");
    if (fxf_ensure_pd(s, "fmi2EnterContinuousTimeMode") != fmi2OK)
        return fmi2Error;
    fxf_set_fsm(s, FXF_S_CONT);
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    FXF_ALLOW("fmi2CompletedIntegratorStep", FXF_S_CONT);
    FXF_ME("fmi2CompletedIntegratorStep");
    (void)noSetFMUStatePriorToCurrentPoint;
    if (enterEventMode)
        *enterEventMode = fmi2False;
    if (terminateSimulation)
        *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    FXF_ALLOW("fmi2SetTime", FXF_S_EVENT | FXF_S_CONT);
    FXF_ME("fmi2SetTime");
    if (!isfinite(time)) {
        FXF_ERR(s, "fmi2SetTime: time must be finite");
        return fmi2Error;
    }
    *s->t = time;                              /* the model is autonomous: no cache depends on t */
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    FXF_ALLOW("fmi2SetContinuousStates", FXF_S_EVENT | FXF_S_CONT);
    FXF_ME("fmi2SetContinuousStates");
    if (!x || nx != (size_t)s->m->nx) {
        FXF_ERR(s, "fmi2SetContinuousStates: nx = %u, the model has %d states", (unsigned)nx, s->m->nx);
        return fmi2Error;
    }
    memcpy(s->x, x, nx * sizeof(double));
    fxf_invalidate(s);
    return fmi2OK;
}

#define FXF_ME_GET (FXF_S_INIT | FXF_S_EVENT | FXF_S_CONT | FXF_S_TERMINATED | FXF_S_ERROR)

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    FXF_ALLOW("fmi2GetDerivatives", FXF_ME_GET);
    FXF_ME("fmi2GetDerivatives");
    if (!derivatives || nx != (size_t)s->m->nx) {
        FXF_ERR(s, "fmi2GetDerivatives: nx = %u, the model has %d states", (unsigned)nx, s->m->nx);
        return fmi2Error;
    }
    if (fxf_derivatives(s, "fmi2GetDerivatives") != fmi2OK)
        return fmi2Error;
    memcpy(derivatives, s->xdot, nx * sizeof(double));
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    FXF_ALLOW("fmi2GetEventIndicators", FXF_ME_GET);
    FXF_ME("fmi2GetEventIndicators");
    (void)eventIndicators;
    if (ni != 0) {
        FXF_ERR(s, "fmi2GetEventIndicators: ni = %u, the model has no event indicators", (unsigned)ni);
        return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    FXF_ALLOW("fmi2GetContinuousStates", FXF_ME_GET);
    FXF_ME("fmi2GetContinuousStates");
    if (!x || nx != (size_t)s->m->nx) {
        FXF_ERR(s, "fmi2GetContinuousStates: nx = %u, the model has %d states", (unsigned)nx, s->m->nx);
        return fmi2Error;
    }
    memcpy(x, s->x, nx * sizeof(double));
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    size_t i;
    FXF_ALLOW("fmi2GetNominalsOfContinuousStates", FXF_ME_GET | FXF_S_INSTANTIATED);
    FXF_ME("fmi2GetNominalsOfContinuousStates");
    if (!x_nominal || nx != (size_t)s->m->nx) {
        FXF_ERR(s, "fmi2GetNominalsOfContinuousStates: nx = %u, the model has %d states", (unsigned)nx, s->m->nx);
        return fmi2Error;
    }
    for (i = 0; i < nx; i++)
        x_nominal[i] = 1.0;
    return fmi2OK;
}

/* ------------------------------------------------------------------ Co-Simulation */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    FXF_ALLOW("fmi2SetRealInputDerivatives", FXF_SETTABLE);
    (void)vr; (void)order; (void)value;
    if (nvr == 0)
        return fmi2OK;
    FXF_ERR(s, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs = false: inputs are held over a step)");
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    FXF_ALLOW("fmi2GetRealOutputDerivatives", FXF_GETTABLE);
    (void)vr; (void)order; (void)value;
    if (nvr == 0)
        return fmi2OK;
    FXF_ERR(s, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0)");
    return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    const fxf_model *m;
    fx_system sys;
    fx_int_stats st;
    double t0, h, tend;
    int rc;
    FXF_ALLOW("fmi2DoStep", FXF_S_STEP_COMPLETE);
    FXF_CS("fmi2DoStep");
    (void)noSetFMUStatePriorToCurrentPoint;
    m = s->m;
    t0 = *s->t;
    h = communicationStepSize;
    if (!isfinite(currentCommunicationPoint) || !isfinite(h) || h < 0.0) {
        FXF_ERR(s, "fmi2DoStep: communicationStepSize %g must be finite and >= 0", h);
        return fmi2Error;
    }
    if (fabs(currentCommunicationPoint - t0) > 1e-12 * (fabs(t0) > 1.0 ? fabs(t0) : 1.0)) {
        FXF_ERR(s, "fmi2DoStep: currentCommunicationPoint %.17g is not the FMU's time %.17g",
                currentCommunicationPoint, t0);
        return fmi2Error;
    }
    if (fxf_ensure_pd(s, "fmi2DoStep") != fmi2OK)
        return fmi2Error;
    if (h == 0.0)
        return fmi2OK;
    memset(&sys, 0, sizeof sys);
    sys.nx = m->nx;
    sys.nu = m->nu;
    sys.rhs = m->rhs_prepared;
    sys.p = s->pd;
    sys.rhs_work = s->work;
    sys.law = NULL;
    sys.u_const = s->u;
    memset(&st, 0, sizeof st);
    tend = currentCommunicationPoint + h;
    if ((int)*s->solver == FXF_SOLVER_RK4) {
        double n = ceil(h / *s->step * (1.0 - 1e-12));
        long nsteps;
        if (!(n >= 1.0))
            n = 1.0;
        if (n > 1e9) {
            FXF_ERR(s, "fmi2DoStep: %g RK4 steps of fmu_step = %g in a step of %g: too many", n, *s->step, h);
            return fxf_fail(s);
        }
        nsteps = (long)n;
        rc = fx_rk4(&sys, FX_HOLD_STEP, t0, h / (double)nsteps, nsteps, s->x, 0, NULL, NULL, NULL,
                    s->iwork, s->niwork, &st);
    } else {
        fx_dp5_opts o;
        fx_dp5_defaults(&o);
        o.rtol = *s->rtol;
        o.atol = *s->atol;
        o.h0 = *s->h_last > 0.0 && *s->h_last <= h ? *s->h_last : 0.0;
        o.max_steps = 10000000;
        rc = fx_dp5(&sys, &o, t0, s->x, &tend, 1, s->xout, NULL, s->iwork, s->niwork, &st);
        if (rc == FX_INT_OK)
            *s->h_last = st.h_last;
    }
    fxf_invalidate(s);
    if (rc != FX_INT_OK) {
        FXF_ERR(s, "fmi2DoStep: the %s integration from t = %.17g failed (integrator code %d%s%s)",
                (int)*s->solver == FXF_SOLVER_RK4 ? "RK4" : "DP5", t0, rc,
                rc == FX_INT_ERHS ? ", rhs: " : "", rc == FX_INT_ERHS ? fxf_rc_text(st.rc_rhs) : "");
        return fxf_fail(s);
    }
    *s->t = tend;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    FXF_ALLOW("fmi2CancelStep", FXF_ANY_ALIVE);
    FXF_ERR(s, "fmi2CancelStep: fmi2DoStep never returns fmi2Pending: there is no step to cancel");
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *value)
{
    FXF_ALLOW("fmi2GetStatus", FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED);
    (void)k;
    (void)value;
    fxf_log(s, fmi2Discard, "logStatusError", "fmi2GetStatus: no asynchronous step (fmi2DoStep never returns "
            "fmi2Pending)");
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *value)
{
    FXF_ALLOW("fmi2GetRealStatus", FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED);
    if (k == fmi2LastSuccessfulTime && value) {
        *value = *s->t;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *value)
{
    FXF_ALLOW("fmi2GetIntegerStatus", FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED);
    (void)k;
    (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *value)
{
    FXF_ALLOW("fmi2GetBooleanStatus", FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED);
    if (k == fmi2Terminated && value) {
        *value = fmi2False;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *value)
{
    FXF_ALLOW("fmi2GetStringStatus", FXF_S_STEP_COMPLETE | FXF_S_STEP_FAILED | FXF_S_STEP_CANCELED | FXF_S_TERMINATED);
    (void)k;
    (void)value;
    return fmi2Discard;
}
