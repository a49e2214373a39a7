/* boomsat.h -- equations of motion of the flexible spacecraft model "boomsat" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.h.j2
 * source:      "configs/boomsat.toml"
 * sha256:      "ad52e619961da436cf995c8f9b5a1086834ecf9f23f8c049bcf42343a63c3a41"
 * description: "Small satellite, 3 orthogonal single-gimbal CMGs (as smallsat_cmg), a 2 m magnetometer boom with a 0.5 kg tip body (two planes), a two-plane solar-array mast and a stepped antenna boom (flexmex issue 10 reference)"
 *
 * Model: K. A. Ford (AFIT 1997) derived from first principles by flexmex (derive.model).
 * Free of allocation and of mutable globals; needs only <math.h>.  All memory is the
 * caller's: every function takes a scratch array `work` of BOOMSAT_NWORK doubles.
 * The arrays passed to one call must not overlap (the definitions qualify them restrict);
 * functions are reentrant, so concurrent calls need only separate work and output arrays.
 *
 * Conventions (also the manifest's "conventions"):
 *   frames: Every vector and matrix is in body-frame components (the hub frame F_b), SI units;
 *     moments and angular momenta are about the body origin (not necessarily the mass centre).
 *   quaternion: q = (q_0, q_1, q_2, q_3), scalar first, Hamilton product (i j = k): the attitude
 *     of the body frame relative to the inertial frame, v_inertial = R(q) v_body with R(q) =
 *     (q_0^2 - e.e) 1 + 2 e e^T + 2 q_0 e^x, e = (q_1, q_2, q_3); kinematics q_dot = 1/2 q (x)
 *     (0, omega), omega the body angular velocity in body components (seed eqs. 61-62). C_bi(q)
 *     of seed eq. 366 is R(q)^T. The model does not normalise q: |q| drifts with the integration
 *     error.
 *   gimbal: Device axes at gimbal angle delta: a_s = cos(delta) a_s0 - sin(delta) a_t0, a_t =
 *     cos(delta) a_t0 + sin(delta) a_s0, a_g fixed, with a_t0 = a_s0 x a_g: a right-handed
 *     rotation by delta about a_g (seed eqs. 25-30). a_s0, a_g are the spacecraft file's
 *     spin_axis, gimbal_axis.
 *   hub: The hub's mass m, first moment c and inertia I (about the body origin) include the
 *     translational (parallel-axis) contribution of the device masses (seed eq. 2) and nothing
 *     else: the devices' own inertias (I_sw, I_tw, I_sg, I_gg, I_tg, about their mass centres)
 *     and the appendages' rigid mass and inertia are not in them; they are added by the
 *     derivation (each device and each appendage is a body of its own; an appendage's kinetic
 *     energy is the integral over its mass elements, rigid motion included).
 *
 * Prepared parameters: the parameters are constant during a simulation, so
 * boomsat_prepare(p, pd) computes once every parameter-only quantity of the equations of
 * motion into pd (BOOMSAT_NPD doubles, caller-owned; contents private to this version of
 * this file) and boomsat_rhs_prepared / boomsat_velocities_prepared evaluate from
 * (x, u, pd) only the state-dependent part.  boomsat_rhs(x, u, p, ...) evaluates the same
 * equations (same factorization, same checks) from p in one pass, with nothing hoisted: the
 * two agree to rounding (not bit for bit).  boomsat_velocities is boomsat_prepare into
 * work followed by boomsat_velocities_prepared (bit-identical).
 *
 * Return codes (every int function):
 *   0  ok
 *   1  non-finite input: an element of x, u or p is NaN or +-Inf -- for the prepared
 *      functions: of x, u or pd (nothing is written)
 *   2  Phi (the momentum map, pbar = Phi vbar + p0) is not positive definite at this
 *      state and these parameters: a pivot <= 0 or non-finite in its structured
 *      Cholesky (LDL^T) factorization (the outputs are not written)
 *   3  non-finite result (boomsat_phi, boomsat_momenta, boomsat_initial_state): x and p are finite but an entry of Phi
 *      would be NaN or +-Inf (an overflow, e.g. from a huge parameter); nothing is written
 *   4  (BOOMSAT_ERR_ABI, the _prepared functions) pd does not carry this file's
 *      BOOMSAT_ABI_HASH: it was written by another model or another version (nothing is written)
 * boomsat_phi does not factor Phi and returns 0, 1 or 3.  boomsat_prepare returns 1 or 2
 * when p is non-finite or a parameter-only pivot fails, and then fills pd so that the
 * prepared functions return the same code.
 *
 * Solve Phi vbar = pbar - p0: Phi = [[R, C], [C^T, D]], R the 6x6 (omega, v) block; D is
 * block-diagonal (from the sympy zero pattern of Phi):
 *   delta_dot_1: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_2: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_3: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   appendage 1 (mu_1_1, mu_1_2, mu_1_3, mu_1_4): 4x4 block, blocks of size 4; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 2 (mu_2_1, mu_2_2, mu_2_3, mu_2_4): 4x4 block, diagonal: 4 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 3 (mu_3_1, mu_3_2): 2x2 block, blocks of size 2; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 * D's blocks are factored first, then the Schur complement S = R - C D^-1 C^T (6x6),
 * unrolled over the structural nonzeros only (110 stored entries, 0 of them fill-in).
 * 16 of the 19 pivots depend on the parameters only and are factored by
 * boomsat_prepare (with the parameter-only part of the Schur update); 3 are factored per call.
 *
 * Operation counts (sympy count_ops of the emitted, CSE'd statements; +, -, *, /, sqrt, sin, ...):
 *   boomsat_prepare              3437
 *   boomsat_rhs_prepared         2206
 *   boomsat_velocities_prepared  1375
 *   boomsat_rhs                  4006  (from p: nothing hoisted)
 *   boomsat_phi                  2088
 *   boomsat_velocities           4812  (prepare + velocities_prepared)
 *   boomsat_energy               6286
 *   boomsat_power                4829
 *   boomsat_outputs              6908
 *   boomsat_rhs_jac_prepared     27359  (forward mode through the solve)
 *   boomsat_outputs_jac          22983  (prepare + forward mode)
 */
#ifndef BOOMSAT_H
#define BOOMSAT_H

#define BOOMSAT_NX 36       /* states x */
#define BOOMSAT_NU 9       /* inputs u */
#define BOOMSAT_NP 95       /* parameters p */
#define BOOMSAT_NV 19       /* velocities vbar */
#define BOOMSAT_NY 34       /* outputs y */
#define BOOMSAT_NPD 594     /* prepared parameters pd (boomsat_prepare), the ABI hash in the last two */
#define BOOMSAT_NWORK 649 /* doubles of scratch memory every function needs */
#define BOOMSAT_NWORK_JAC BOOMSAT_NWORK   /* ... the Jacobian functions included */

#define BOOMSAT_OK 0
#define BOOMSAT_ERR_NONFINITE 1
#define BOOMSAT_ERR_NOT_PD 2
#define BOOMSAT_ERR_NONFINITE_RESULT 3
/* pd was not written by this file's boomsat_prepare (the _prepared functions) */
#define BOOMSAT_ERR_ABI 4

/* the flexmex that generated this file, and the hash of the layout of x, u, p, pd and work
 * (names, order, sizes, what boomsat_prepare writes where): it changes when a layout
 * changes, not when only numbers do; boomsat_prepare writes it into pd (as two 32-bit
 * halves, pd[BOOMSAT_NPD-2] = HI, pd[BOOMSAT_NPD-1] = LO) and every _prepared function checks it */
#define BOOMSAT_FLEXMEX_VERSION "0.1.0"
#define BOOMSAT_FLEXMEX_VERSION_NUM 100   /* major*10000 + minor*100 + patch */
#define BOOMSAT_ABI_HASH 0xC68B2A26B3961008ULL
#define BOOMSAT_ABI_HASH_HI 3331009062UL
#define BOOMSAT_ABI_HASH_LO 3012956168UL

/* Exact Jacobians, compressed-column (CCS) sparse: the nonzeros of column j are values
 * [COLPTR[j], COLPTR[j+1]) with rows ROWIND[k] (ascending); the pattern is structural (every
 * entry the equations can make nonzero, none they cannot) */
#define BOOMSAT_JX_NNZ 1164   /* d xdot / d x: NX x NX */
#define BOOMSAT_JU_NNZ 9   /* d xdot / d u: NX x NU */
#define BOOMSAT_JY_NNZ 678   /* d y / d x: NY x NX */

/* Index macros: x[BOOMSAT_X_Q_0], u[BOOMSAT_U_G_E_X], p[...], vbar[BOOMSAT_V_...], y[BOOMSAT_Y_...] */
#define BOOMSAT_X_H_X 0
#define BOOMSAT_X_H_Y 1
#define BOOMSAT_X_H_Z 2
#define BOOMSAT_X_P_X 3
#define BOOMSAT_X_P_Y 4
#define BOOMSAT_X_P_Z 5
#define BOOMSAT_X_H_GA_1 6
#define BOOMSAT_X_H_GA_2 7
#define BOOMSAT_X_H_GA_3 8
#define BOOMSAT_X_DELTA_1 9
#define BOOMSAT_X_DELTA_2 10
#define BOOMSAT_X_DELTA_3 11
#define BOOMSAT_X_H_NU_1_1 12
#define BOOMSAT_X_H_NU_1_2 13
#define BOOMSAT_X_H_NU_1_3 14
#define BOOMSAT_X_H_NU_1_4 15
#define BOOMSAT_X_H_NU_2_1 16
#define BOOMSAT_X_H_NU_2_2 17
#define BOOMSAT_X_H_NU_2_3 18
#define BOOMSAT_X_H_NU_2_4 19
#define BOOMSAT_X_H_NU_3_1 20
#define BOOMSAT_X_H_NU_3_2 21
#define BOOMSAT_X_NU_1_1 22
#define BOOMSAT_X_NU_1_2 23
#define BOOMSAT_X_NU_1_3 24
#define BOOMSAT_X_NU_1_4 25
#define BOOMSAT_X_NU_2_1 26
#define BOOMSAT_X_NU_2_2 27
#define BOOMSAT_X_NU_2_3 28
#define BOOMSAT_X_NU_2_4 29
#define BOOMSAT_X_NU_3_1 30
#define BOOMSAT_X_NU_3_2 31
#define BOOMSAT_X_Q_0 32
#define BOOMSAT_X_Q_1 33
#define BOOMSAT_X_Q_2 34
#define BOOMSAT_X_Q_3 35
#define BOOMSAT_U_G_E_X 0
#define BOOMSAT_U_G_E_Y 1
#define BOOMSAT_U_G_E_Z 2
#define BOOMSAT_U_F_E_X 3
#define BOOMSAT_U_F_E_Y 4
#define BOOMSAT_U_F_E_Z 5
#define BOOMSAT_U_G_G_1 6
#define BOOMSAT_U_G_G_2 7
#define BOOMSAT_U_G_G_3 8
#define BOOMSAT_P_M 0
#define BOOMSAT_P_C_X 1
#define BOOMSAT_P_C_Y 2
#define BOOMSAT_P_C_Z 3
#define BOOMSAT_P_I_XX 4
#define BOOMSAT_P_I_XY 5
#define BOOMSAT_P_I_XZ 6
#define BOOMSAT_P_I_YY 7
#define BOOMSAT_P_I_YZ 8
#define BOOMSAT_P_I_ZZ 9
#define BOOMSAT_P_A_S0_1_X 10
#define BOOMSAT_P_A_S0_1_Y 11
#define BOOMSAT_P_A_S0_1_Z 12
#define BOOMSAT_P_A_G_1_X 13
#define BOOMSAT_P_A_G_1_Y 14
#define BOOMSAT_P_A_G_1_Z 15
#define BOOMSAT_P_I_SW_1 16
#define BOOMSAT_P_I_TW_1 17
#define BOOMSAT_P_I_SG_1 18
#define BOOMSAT_P_I_GG_1 19
#define BOOMSAT_P_I_TG_1 20
#define BOOMSAT_P_OMEGA_SWR_1 21
#define BOOMSAT_P_A_S0_2_X 22
#define BOOMSAT_P_A_S0_2_Y 23
#define BOOMSAT_P_A_S0_2_Z 24
#define BOOMSAT_P_A_G_2_X 25
#define BOOMSAT_P_A_G_2_Y 26
#define BOOMSAT_P_A_G_2_Z 27
#define BOOMSAT_P_I_SW_2 28
#define BOOMSAT_P_I_TW_2 29
#define BOOMSAT_P_I_SG_2 30
#define BOOMSAT_P_I_GG_2 31
#define BOOMSAT_P_I_TG_2 32
#define BOOMSAT_P_OMEGA_SWR_2 33
#define BOOMSAT_P_A_S0_3_X 34
#define BOOMSAT_P_A_S0_3_Y 35
#define BOOMSAT_P_A_S0_3_Z 36
#define BOOMSAT_P_A_G_3_X 37
#define BOOMSAT_P_A_G_3_Y 38
#define BOOMSAT_P_A_G_3_Z 39
#define BOOMSAT_P_I_SW_3 40
#define BOOMSAT_P_I_TW_3 41
#define BOOMSAT_P_I_SG_3 42
#define BOOMSAT_P_I_GG_3 43
#define BOOMSAT_P_I_TG_3 44
#define BOOMSAT_P_OMEGA_SWR_3 45
#define BOOMSAT_P_B_1_X 46
#define BOOMSAT_P_B_1_Y 47
#define BOOMSAT_P_B_1_Z 48
#define BOOMSAT_P_R0_1_X 49
#define BOOMSAT_P_R0_1_Y 50
#define BOOMSAT_P_R0_1_Z 51
#define BOOMSAT_P_N_1_X 52
#define BOOMSAT_P_N_1_Y 53
#define BOOMSAT_P_N_1_Z 54
#define BOOMSAT_P_RHO_1 55
#define BOOMSAT_P_L_1 56
#define BOOMSAT_P_EI_1 57
#define BOOMSAT_P_EI_N_1 58
#define BOOMSAT_P_M_TIP_1 59
#define BOOMSAT_P_J_TIP_1_XX 60
#define BOOMSAT_P_J_TIP_1_XY 61
#define BOOMSAT_P_J_TIP_1_XZ 62
#define BOOMSAT_P_J_TIP_1_YY 63
#define BOOMSAT_P_J_TIP_1_YZ 64
#define BOOMSAT_P_J_TIP_1_ZZ 65
#define BOOMSAT_P_B_2_X 66
#define BOOMSAT_P_B_2_Y 67
#define BOOMSAT_P_B_2_Z 68
#define BOOMSAT_P_R0_2_X 69
#define BOOMSAT_P_R0_2_Y 70
#define BOOMSAT_P_R0_2_Z 71
#define BOOMSAT_P_N_2_X 72
#define BOOMSAT_P_N_2_Y 73
#define BOOMSAT_P_N_2_Z 74
#define BOOMSAT_P_RHO_2 75
#define BOOMSAT_P_L_2 76
#define BOOMSAT_P_EI_2 77
#define BOOMSAT_P_EI_N_2 78
#define BOOMSAT_P_B_3_X 79
#define BOOMSAT_P_B_3_Y 80
#define BOOMSAT_P_B_3_Z 81
#define BOOMSAT_P_R0_3_X 82
#define BOOMSAT_P_R0_3_Y 83
#define BOOMSAT_P_R0_3_Z 84
#define BOOMSAT_P_N_3_X 85
#define BOOMSAT_P_N_3_Y 86
#define BOOMSAT_P_N_3_Z 87
#define BOOMSAT_P_L_3 88
#define BOOMSAT_P_RHO_3_1 89
#define BOOMSAT_P_EI_3_1 90
#define BOOMSAT_P_RHO_3_2 91
#define BOOMSAT_P_EI_3_2 92
#define BOOMSAT_P_RHO_3_3 93
#define BOOMSAT_P_EI_3_3 94
#define BOOMSAT_V_OMEGA_X 0
#define BOOMSAT_V_OMEGA_Y 1
#define BOOMSAT_V_OMEGA_Z 2
#define BOOMSAT_V_V_X 3
#define BOOMSAT_V_V_Y 4
#define BOOMSAT_V_V_Z 5
#define BOOMSAT_V_DELTA_DOT_1 6
#define BOOMSAT_V_DELTA_DOT_2 7
#define BOOMSAT_V_DELTA_DOT_3 8
#define BOOMSAT_V_MU_1_1 9
#define BOOMSAT_V_MU_1_2 10
#define BOOMSAT_V_MU_1_3 11
#define BOOMSAT_V_MU_1_4 12
#define BOOMSAT_V_MU_2_1 13
#define BOOMSAT_V_MU_2_2 14
#define BOOMSAT_V_MU_2_3 15
#define BOOMSAT_V_MU_2_4 16
#define BOOMSAT_V_MU_3_1 17
#define BOOMSAT_V_MU_3_2 18
#define BOOMSAT_Y_OMEGA_X 0
#define BOOMSAT_Y_OMEGA_Y 1
#define BOOMSAT_Y_OMEGA_Z 2
#define BOOMSAT_Y_DELTA_DOT_1 3
#define BOOMSAT_Y_DELTA_DOT_2 4
#define BOOMSAT_Y_DELTA_DOT_3 5
#define BOOMSAT_Y_MU_1_1 6
#define BOOMSAT_Y_MU_1_2 7
#define BOOMSAT_Y_MU_1_3 8
#define BOOMSAT_Y_MU_1_4 9
#define BOOMSAT_Y_MU_2_1 10
#define BOOMSAT_Y_MU_2_2 11
#define BOOMSAT_Y_MU_2_3 12
#define BOOMSAT_Y_MU_2_4 13
#define BOOMSAT_Y_MU_3_1 14
#define BOOMSAT_Y_MU_3_2 15
#define BOOMSAT_Y_H_C_X 16
#define BOOMSAT_Y_H_C_Y 17
#define BOOMSAT_Y_H_C_Z 18
#define BOOMSAT_Y_J_XX 19
#define BOOMSAT_Y_J_XY 20
#define BOOMSAT_Y_J_XZ 21
#define BOOMSAT_Y_J_YY 22
#define BOOMSAT_Y_J_YZ 23
#define BOOMSAT_Y_J_ZZ 24
#define BOOMSAT_Y_V_APP_1 25
#define BOOMSAT_Y_V_APP_2 26
#define BOOMSAT_Y_V_APP_3 27
#define BOOMSAT_Y_W_TIP_1 28
#define BOOMSAT_Y_W_TIP_2 29
#define BOOMSAT_Y_W_TIP_3 30
#define BOOMSAT_Y_W_TIP_N_1 31
#define BOOMSAT_Y_W_TIP_N_2 32
#define BOOMSAT_Y_E 33

#ifdef __cplusplus
extern "C" {
#endif

/* pd = the parameter-only quantities of p (BOOMSAT_NPD doubles), for the _prepared functions */
int boomsat_prepare(const double *p, double *pd);
/* xdot = f(x, u, p), from pd = boomsat_prepare(p) */
int boomsat_rhs_prepared(const double *x, const double *u, const double *pd, double *xdot, double *work);
/* the rhs for a caller that checked (u, pd) once (issue 13): boomsat_rhs_vbar_check(u, pd) = 0
 * (else the code boomsat_rhs_prepared would return), then boomsat_rhs_prepared_vbar gives
 * boomsat_rhs_prepared's code and xdot checking only x, and the velocities the rhs computes on
 * the way, vbar[boomsat_rhs_vbar_slot[j]], j < BOOMSAT_RHS_NVBAR (equal to
 * boomsat_velocities_prepared's to rounding) */
#define BOOMSAT_RHS_VBAR 1   /* these entries exist (runtime/csrc/driver.c tests it with #if) */
#define BOOMSAT_RHS_NVBAR 19
extern const int boomsat_rhs_vbar_slot[BOOMSAT_RHS_NVBAR + 1];   /* then -1 */
int boomsat_rhs_vbar_check(const double *u, const double *pd);
int boomsat_rhs_prepared_vbar(const double *x, const double *u, const double *pd, double *xdot, double *vbar);
/* vbar solving Phi vbar = pbar - p0, from pd = boomsat_prepare(p) */
int boomsat_velocities_prepared(const double *x, const double *pd, double *vbar, double *work);
/* xdot = f(x, u, p) */
int boomsat_rhs(const double *x, const double *u, const double *p, double *xdot, double *work);
/* Phi(x, p): BOOMSAT_NV x BOOMSAT_NV, row-major (symmetric); 0, 1, or 3 if an entry would be non-finite */
int boomsat_phi(const double *x, const double *p, double *Phi, double *work);
/* vbar solving Phi vbar = pbar - p0 */
int boomsat_velocities(const double *x, const double *p, double *vbar, double *work);
/* TV = [T, V]: kinetic and potential (strain) energy */
int boomsat_energy(const double *x, const double *p, double *TV, double *work);
/* P: power of the external loads and of the motors, dE/dt */
int boomsat_power(const double *x, const double *u, const double *p, double *P, double *work);
/* y, ordered as boomsat_output_names */
int boomsat_outputs(const double *x, const double *p, double *y, double *work);
/* p = the parameters of the spacecraft file */
void boomsat_default_params(double *p);

/* pbar = Phi(x) vbar + p0(x) (seed eq. 186): the generalized momenta, BOOMSAT_NV doubles ordered
 * like vbar, at the configuration of x (its momentum entries are not read); 0, 1 or 3 */
int boomsat_momenta(const double *x, const double *vbar, const double *p, double *pbar, double *work);
/* p0(x) = dT/dvbar at vbar = 0 (the CMG rotors' momenta), BOOMSAT_NV doubles; 0 or 1 */
int boomsat_p0(const double *x, const double *p, double *p0, double *work);
/* x = x_config with its momentum entries set from the velocities: pbar = Phi vbar + p0 at the
 * configuration (q, delta, nu) of x_config, whose momentum entries are ignored; 0, 1 or 3 */
int boomsat_initial_state(const double *x_config, const double *vbar, const double *p, double *x, double *work);
/* Jx = d xdot/d x (BOOMSAT_JX_NNZ values), Ju = d xdot/d u (BOOMSAT_JU_NNZ), CCS; codes as boomsat_rhs */
int boomsat_rhs_jac(const double *x, const double *u, const double *p, double *Jx, double *Ju, double *work);
/* the same from pd = boomsat_prepare(p) (bit-identical to boomsat_rhs_jac); codes as boomsat_rhs_prepared */
int boomsat_rhs_jac_prepared(const double *x, const double *u, const double *pd, double *Jx, double *Ju, double *work);
/* Jy = d y/d x (BOOMSAT_JY_NNZ values), CCS; codes as boomsat_outputs */
int boomsat_outputs_jac(const double *x, const double *p, double *Jy, double *work);

/* the CCS patterns of the Jacobians (row indices ascending within each column), in boomsat_jac.c */
extern const int boomsat_jx_colptr[BOOMSAT_NX + 1];
extern const int boomsat_jx_rowind[BOOMSAT_JX_NNZ > 0 ? BOOMSAT_JX_NNZ : 1];
extern const int boomsat_ju_colptr[BOOMSAT_NU + 1];
extern const int boomsat_ju_rowind[BOOMSAT_JU_NNZ > 0 ? BOOMSAT_JU_NNZ : 1];
extern const int boomsat_jy_colptr[BOOMSAT_NX + 1];
extern const int boomsat_jy_rowind[BOOMSAT_JY_NNZ > 0 ? BOOMSAT_JY_NNZ : 1];
/* the state holding the momentum conjugate to velocity k: x[BOOMSAT_MOMENTUM_STATE[k]] = pbar[k] */
extern const int boomsat_momentum_state[BOOMSAT_NV];
#define BOOMSAT_JX_COLPTR boomsat_jx_colptr
#define BOOMSAT_JX_ROWIND boomsat_jx_rowind
#define BOOMSAT_JU_COLPTR boomsat_ju_colptr
#define BOOMSAT_JU_ROWIND boomsat_ju_rowind
#define BOOMSAT_JY_COLPTR boomsat_jy_colptr
#define BOOMSAT_JY_ROWIND boomsat_jy_rowind
#define BOOMSAT_MOMENTUM_STATE boomsat_momentum_state

extern const char *const boomsat_state_names[BOOMSAT_NX];
extern const char *const boomsat_input_names[BOOMSAT_NU];
extern const char *const boomsat_param_names[BOOMSAT_NP];
extern const char *const boomsat_velocity_names[BOOMSAT_NV];
extern const char *const boomsat_output_names[BOOMSAT_NY];

#ifdef __cplusplus
}
#endif

/* States x:
 *     0  h_x  [N m s]  system angular momentum about the body origin, x
 *     1  h_y  [N m s]  system angular momentum about the body origin, y
 *     2  h_z  [N m s]  system angular momentum about the body origin, z
 *     3  p_x  [N s]  system linear momentum, x
 *     4  p_y  [N s]  system linear momentum, y
 *     5  p_z  [N s]  system linear momentum, z
 *     6  h_ga_1  [N m s]  absolute gimbal-axis momentum of device 1
 *     7  h_ga_2  [N m s]  absolute gimbal-axis momentum of device 2
 *     8  h_ga_3  [N m s]  absolute gimbal-axis momentum of device 3
 *     9  delta_1  [rad]  gimbal angle of device 1
 *    10  delta_2  [rad]  gimbal angle of device 2
 *    11  delta_3  [rad]  gimbal angle of device 3
 *    12  h_nu_1_1  [kg m^2/s]  modal momentum, appendage 1 mode 1 (plane u, shape 1)
 *    13  h_nu_1_2  [kg m^2/s]  modal momentum, appendage 1 mode 2 (plane u, shape 2)
 *    14  h_nu_1_3  [kg m^2/s]  modal momentum, appendage 1 mode 3 (plane n, shape 1)
 *    15  h_nu_1_4  [kg m^2/s]  modal momentum, appendage 1 mode 4 (plane n, shape 2)
 *    16  h_nu_2_1  [kg m^2/s]  modal momentum, appendage 2 mode 1 (plane u, shape 1)
 *    17  h_nu_2_2  [kg m^2/s]  modal momentum, appendage 2 mode 2 (plane u, shape 2)
 *    18  h_nu_2_3  [kg m^2/s]  modal momentum, appendage 2 mode 3 (plane n, shape 1)
 *    19  h_nu_2_4  [kg m^2/s]  modal momentum, appendage 2 mode 4 (plane n, shape 2)
 *    20  h_nu_3_1  [kg m^2/s]  modal momentum, appendage 3 mode 1
 *    21  h_nu_3_2  [kg m^2/s]  modal momentum, appendage 3 mode 2
 *    22  nu_1_1  [m]  modal amplitude, appendage 1 mode 1 (plane u, shape 1)
 *    23  nu_1_2  [m]  modal amplitude, appendage 1 mode 2 (plane u, shape 2)
 *    24  nu_1_3  [m]  modal amplitude, appendage 1 mode 3 (plane n, shape 1)
 *    25  nu_1_4  [m]  modal amplitude, appendage 1 mode 4 (plane n, shape 2)
 *    26  nu_2_1  [m]  modal amplitude, appendage 2 mode 1 (plane u, shape 1)
 *    27  nu_2_2  [m]  modal amplitude, appendage 2 mode 2 (plane u, shape 2)
 *    28  nu_2_3  [m]  modal amplitude, appendage 2 mode 3 (plane n, shape 1)
 *    29  nu_2_4  [m]  modal amplitude, appendage 2 mode 4 (plane n, shape 2)
 *    30  nu_3_1  [m]  modal amplitude, appendage 3 mode 1
 *    31  nu_3_2  [m]  modal amplitude, appendage 3 mode 2
 *    32  q_0  [1]  attitude quaternion, scalar first
 *    33  q_1  [1]  attitude quaternion, vector 1
 *    34  q_2  [1]  attitude quaternion, vector 2
 *    35  q_3  [1]  attitude quaternion, vector 3
 * Inputs u:
 *     0  g_e_x  [N m]  external torque about the body origin, x
 *     1  g_e_y  [N m]  external torque about the body origin, y
 *     2  g_e_z  [N m]  external torque about the body origin, z
 *     3  f_e_x  [N]  external force, x
 *     4  f_e_y  [N]  external force, y
 *     5  f_e_z  [N]  external force, z
 *     6  g_g_1  [N m]  gimbal motor torque, device 1
 *     7  g_g_2  [N m]  gimbal motor torque, device 2
 *     8  g_g_3  [N m]  gimbal motor torque, device 3
 * Velocities vbar:
 *     0  omega_x  [rad/s]  body angular velocity, x
 *     1  omega_y  [rad/s]  body angular velocity, y
 *     2  omega_z  [rad/s]  body angular velocity, z
 *     3  v_x  [m/s]  velocity of the body origin, x
 *     4  v_y  [m/s]  velocity of the body origin, y
 *     5  v_z  [m/s]  velocity of the body origin, z
 *     6  delta_dot_1  [rad/s]  gimbal rate, device 1
 *     7  delta_dot_2  [rad/s]  gimbal rate, device 2
 *     8  delta_dot_3  [rad/s]  gimbal rate, device 3
 *     9  mu_1_1  [m/s]  modal rate, appendage 1 mode 1 (plane u, shape 1)
 *    10  mu_1_2  [m/s]  modal rate, appendage 1 mode 2 (plane u, shape 2)
 *    11  mu_1_3  [m/s]  modal rate, appendage 1 mode 3 (plane n, shape 1)
 *    12  mu_1_4  [m/s]  modal rate, appendage 1 mode 4 (plane n, shape 2)
 *    13  mu_2_1  [m/s]  modal rate, appendage 2 mode 1 (plane u, shape 1)
 *    14  mu_2_2  [m/s]  modal rate, appendage 2 mode 2 (plane u, shape 2)
 *    15  mu_2_3  [m/s]  modal rate, appendage 2 mode 3 (plane n, shape 1)
 *    16  mu_2_4  [m/s]  modal rate, appendage 2 mode 4 (plane n, shape 2)
 *    17  mu_3_1  [m/s]  modal rate, appendage 3 mode 1
 *    18  mu_3_2  [m/s]  modal rate, appendage 3 mode 2
 * Outputs y:
 *     0  omega_x  [rad/s]  body angular velocity
 *     1  omega_y  [rad/s]  body angular velocity
 *     2  omega_z  [rad/s]  body angular velocity
 *     3  delta_dot_1  [rad/s]  gimbal rate
 *     4  delta_dot_2  [rad/s]  gimbal rate
 *     5  delta_dot_3  [rad/s]  gimbal rate
 *     6  mu_1_1  [m/s]  modal rate
 *     7  mu_1_2  [m/s]  modal rate
 *     8  mu_1_3  [m/s]  modal rate
 *     9  mu_1_4  [m/s]  modal rate
 *    10  mu_2_1  [m/s]  modal rate
 *    11  mu_2_2  [m/s]  modal rate
 *    12  mu_2_3  [m/s]  modal rate
 *    13  mu_2_4  [m/s]  modal rate
 *    14  mu_3_1  [m/s]  modal rate
 *    15  mu_3_2  [m/s]  modal rate
 *    16  h_c_x  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    17  h_c_y  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    18  h_c_z  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    19  J_xx  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    20  J_xy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    21  J_xz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    22  J_yy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    23  J_yz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    24  J_zz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    25  V_app_1  [J]  strain energy of the appendage
 *    26  V_app_2  [J]  strain energy of the appendage
 *    27  V_app_3  [J]  strain energy of the appendage
 *    28  w_tip_1  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    29  w_tip_2  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    30  w_tip_3  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    31  w_tip_n_1  [m]  tip deflection of the appendage along n (second plane), sum_j psi_j(l) nu_n_j
 *    32  w_tip_n_2  [m]  tip deflection of the appendage along n (second plane), sum_j psi_j(l) nu_n_j
 *    33  E  [J]  balanced energy T + V - sum_cmg omega_swr h_swa (dE/dt = power)
 * Parameters p (defaults from the source file):
 *     0  m = 100.0  [kg]  hub mass (devices' masses included, seed eq. 2)
 *     1  c_x = 0.0  [kg m]  hub first mass moment about the body origin, x component
 *     2  c_y = 0.0  [kg m]  hub first mass moment about the body origin, y component
 *     3  c_z = 0.0  [kg m]  hub first mass moment about the body origin, z component
 *     4  I_xx = 86.215  [kg m^2]  hub inertia about the body origin, xx
 *     5  I_xy = 0.0  [kg m^2]  hub inertia about the body origin, xy
 *     6  I_xz = 0.0  [kg m^2]  hub inertia about the body origin, xz
 *     7  I_yy = 85.07  [kg m^2]  hub inertia about the body origin, yy
 *     8  I_yz = 0.0  [kg m^2]  hub inertia about the body origin, yz
 *     9  I_zz = 113.565  [kg m^2]  hub inertia about the body origin, zz
 *    10  a_s0_1_x = 1.0  [1]  spin axis of device 1 at zero gimbal angle, x component
 *    11  a_s0_1_y = 0.0  [1]  spin axis of device 1 at zero gimbal angle, y component
 *    12  a_s0_1_z = 0.0  [1]  spin axis of device 1 at zero gimbal angle, z component
 *    13  a_g_1_x = 0.0  [1]  gimbal axis of device 1, x component
 *    14  a_g_1_y = 1.0  [1]  gimbal axis of device 1, y component
 *    15  a_g_1_z = 0.0  [1]  gimbal axis of device 1, z component
 *    16  I_sw_1 = 0.05  [kg m^2]  rotor spin-axis inertia, device 1
 *    17  I_tw_1 = 0.03  [kg m^2]  rotor transverse inertia, device 1
 *    18  I_sg_1 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 1
 *    19  I_gg_1 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 1
 *    20  I_tg_1 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 1
 *    21  omega_swr_1 = 144.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 1
 *    22  a_s0_2_x = 0.0  [1]  spin axis of device 2 at zero gimbal angle, x component
 *    23  a_s0_2_y = 1.0  [1]  spin axis of device 2 at zero gimbal angle, y component
 *    24  a_s0_2_z = 0.0  [1]  spin axis of device 2 at zero gimbal angle, z component
 *    25  a_g_2_x = 0.0  [1]  gimbal axis of device 2, x component
 *    26  a_g_2_y = 0.0  [1]  gimbal axis of device 2, y component
 *    27  a_g_2_z = 1.0  [1]  gimbal axis of device 2, z component
 *    28  I_sw_2 = 0.05  [kg m^2]  rotor spin-axis inertia, device 2
 *    29  I_tw_2 = 0.03  [kg m^2]  rotor transverse inertia, device 2
 *    30  I_sg_2 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 2
 *    31  I_gg_2 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 2
 *    32  I_tg_2 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 2
 *    33  omega_swr_2 = 144.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 2
 *    34  a_s0_3_x = 0.0  [1]  spin axis of device 3 at zero gimbal angle, x component
 *    35  a_s0_3_y = 0.0  [1]  spin axis of device 3 at zero gimbal angle, y component
 *    36  a_s0_3_z = 1.0  [1]  spin axis of device 3 at zero gimbal angle, z component
 *    37  a_g_3_x = 1.0  [1]  gimbal axis of device 3, x component
 *    38  a_g_3_y = 0.0  [1]  gimbal axis of device 3, y component
 *    39  a_g_3_z = 0.0  [1]  gimbal axis of device 3, z component
 *    40  I_sw_3 = 0.05  [kg m^2]  rotor spin-axis inertia, device 3
 *    41  I_tw_3 = 0.03  [kg m^2]  rotor transverse inertia, device 3
 *    42  I_sg_3 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 3
 *    43  I_gg_3 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 3
 *    44  I_tg_3 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 3
 *    45  omega_swr_3 = 144.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 3
 *    46  b_1_x = 0.0  [m]  attach point of appendage 1, x component
 *    47  b_1_y = 0.0  [m]  attach point of appendage 1, y component
 *    48  b_1_z = 0.5  [m]  attach point of appendage 1, z component
 *    49  r0_1_x = 0.0  [m]  undeformed direction of appendage 1 (|r0| = l), x component
 *    50  r0_1_y = 0.0  [m]  undeformed direction of appendage 1 (|r0| = l), y component
 *    51  r0_1_z = 2.0  [m]  undeformed direction of appendage 1 (|r0| = l), z component
 *    52  n_1_x = 1.0  [1]  flexure-plane normal of appendage 1, x component
 *    53  n_1_y = 0.0  [1]  flexure-plane normal of appendage 1, y component
 *    54  n_1_z = 0.0  [1]  flexure-plane normal of appendage 1, z component
 *    55  rho_1 = 0.3  [kg/m]  mass per length of appendage 1
 *    56  l_1 = 2.0  [m]  length of appendage 1
 *    57  EI_1 = 200.0  [N m^2]  bending stiffness of appendage 1
 *    58  EI_n_1 = 200.0  [N m^2]  bending stiffness along n of appendage 1
 *    59  m_tip_1 = 0.5  [kg]  mass of the tip body of appendage 1 (centre at the tip)
 *    60  J_tip_1_xx = 0.0002  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, xx
 *    61  J_tip_1_xy = 0.0  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, xy
 *    62  J_tip_1_xz = 0.0  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, xz
 *    63  J_tip_1_yy = 0.0002  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, yy
 *    64  J_tip_1_yz = 0.0  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, yz
 *    65  J_tip_1_zz = 0.00015  [kg m^2]  inertia of the tip body of appendage 1 about the tip point, body axes, zz
 *    66  b_2_x = 0.0  [m]  attach point of appendage 2, x component
 *    67  b_2_y = -0.5  [m]  attach point of appendage 2, y component
 *    68  b_2_z = 0.0  [m]  attach point of appendage 2, z component
 *    69  r0_2_x = 0.0  [m]  undeformed direction of appendage 2 (|r0| = l), x component
 *    70  r0_2_y = -1.5  [m]  undeformed direction of appendage 2 (|r0| = l), y component
 *    71  r0_2_z = 0.0  [m]  undeformed direction of appendage 2 (|r0| = l), z component
 *    72  n_2_x = 1.0  [1]  flexure-plane normal of appendage 2, x component
 *    73  n_2_y = 0.0  [1]  flexure-plane normal of appendage 2, y component
 *    74  n_2_z = 0.0  [1]  flexure-plane normal of appendage 2, z component
 *    75  rho_2 = 1.2  [kg/m]  mass per length of appendage 2
 *    76  l_2 = 1.5  [m]  length of appendage 2
 *    77  EI_2 = 30.0  [N m^2]  bending stiffness of appendage 2
 *    78  EI_n_2 = 120.0  [N m^2]  bending stiffness along n of appendage 2
 *    79  b_3_x = 0.5  [m]  attach point of appendage 3, x component
 *    80  b_3_y = 0.0  [m]  attach point of appendage 3, y component
 *    81  b_3_z = 0.0  [m]  attach point of appendage 3, z component
 *    82  r0_3_x = 1.5  [m]  undeformed direction of appendage 3 (|r0| = l), x component
 *    83  r0_3_y = 0.0  [m]  undeformed direction of appendage 3 (|r0| = l), y component
 *    84  r0_3_z = 0.0  [m]  undeformed direction of appendage 3 (|r0| = l), z component
 *    85  n_3_x = 0.0  [1]  flexure-plane normal of appendage 3, x component
 *    86  n_3_y = 0.0  [1]  flexure-plane normal of appendage 3, y component
 *    87  n_3_z = 1.0  [1]  flexure-plane normal of appendage 3, z component
 *    88  l_3 = 1.5  [m]  length of appendage 3
 *    89  rho_3_1 = 0.8  [kg/m]  mass per length of appendage 3, section 1 (xi 0..0.4)
 *    90  EI_3_1 = 80.0  [N m^2]  bending stiffness (along u) of appendage 3, section 1
 *    91  rho_3_2 = 0.5  [kg/m]  mass per length of appendage 3, section 2 (xi 0.4..0.733333)
 *    92  EI_3_2 = 40.0  [N m^2]  bending stiffness (along u) of appendage 3, section 2
 *    93  rho_3_3 = 0.3  [kg/m]  mass per length of appendage 3, section 3 (xi 0.733333..1)
 *    94  EI_3_3 = 15.0  [N m^2]  bending stiffness (along u) of appendage 3, section 3
 */

#endif /* BOOMSAT_H */
