/* hubble.h -- equations of motion of the flexible spacecraft model "hubble" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.h.j2
 * source:      "configs/hubble.toml"
 * sha256:      "92326f0229a7a62d7066edd97d933b50c7d4ab806c51c419a5980587c9ad4814"
 * description: "Flexible Hubble Space Telescope model: 4 CMGs on the reaction-wheel spin axes, 2 solar arrays as 6 Euler-Bernoulli beams (Ford 1997, Tables 7 and 8, Sec. 6.2)"
 *
 * Model: K. A. Ford (AFIT 1997) derived from first principles by flexmex (derive.model).
 * Free of allocation and of mutable globals; needs only <math.h>.  All memory is the
 * caller's: every function takes a scratch array `work` of HUBBLE_NWORK doubles.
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
 * hubble_prepare(p, pd) computes once every parameter-only quantity of the equations of
 * motion into pd (HUBBLE_NPD doubles, caller-owned; contents private to this version of
 * this file) and hubble_rhs_prepared / hubble_velocities_prepared evaluate from
 * (x, u, pd) only the state-dependent part.  hubble_rhs(x, u, p, ...) evaluates the same
 * equations (same factorization, same checks) from p in one pass, with nothing hoisted: the
 * two agree to rounding (not bit for bit).  hubble_velocities is hubble_prepare into
 * work followed by hubble_velocities_prepared (bit-identical).
 *
 * Return codes (every int function):
 *   0  ok
 *   1  non-finite input: an element of x, u or p is NaN or +-Inf -- for the prepared
 *      functions: of x, u or pd (nothing is written)
 *   2  Phi (the momentum map, pbar = Phi vbar + p0) is not positive definite at this
 *      state and these parameters: a pivot <= 0 or non-finite in its structured
 *      Cholesky (LDL^T) factorization (the outputs are not written)
 *   3  non-finite result (hubble_phi, hubble_momenta, hubble_initial_state): x and p are finite but an entry of Phi
 *      would be NaN or +-Inf (an overflow, e.g. from a huge parameter); nothing is written
 *   4  (HUBBLE_ERR_ABI, the _prepared functions) pd does not carry this file's
 *      HUBBLE_ABI_HASH: it was written by another model or another version (nothing is written)
 * hubble_phi does not factor Phi and returns 0, 1 or 3.  hubble_prepare returns 1 or 2
 * when p is non-finite or a parameter-only pivot fails, and then fills pd so that the
 * prepared functions return the same code.
 *
 * Solve Phi vbar = pbar - p0: Phi = [[R, C], [C^T, D]], R the 6x6 (omega, v) block; D is
 * block-diagonal (from the sympy zero pattern of Phi):
 *   delta_dot_1: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_2: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_3: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_4: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   appendage 1 (mu_1_1, mu_1_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 2 (mu_2_1, mu_2_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 3 (mu_3_1, mu_3_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 4 (mu_4_1, mu_4_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 5 (mu_5_1, mu_5_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 *   appendage 6 (mu_6_1, mu_6_2): 2x2 block, diagonal: 2 scalar pivots; C couples it to omega_x, omega_y, omega_z, v_x, v_y, v_z
 * D's blocks are factored first, then the Schur complement S = R - C D^-1 C^T (6x6),
 * unrolled over the structural nonzeros only (121 stored entries, 0 of them fill-in).
 * 19 of the 22 pivots depend on the parameters only and are factored by
 * hubble_prepare (with the parameter-only part of the Schur update); 3 are factored per call.
 *
 * Operation counts (sympy count_ops of the emitted, CSE'd statements; +, -, *, /, sqrt, sin, ...):
 *   hubble_prepare              4451
 *   hubble_rhs_prepared         1890
 *   hubble_velocities_prepared  957
 *   hubble_rhs                  4563  (from p: nothing hoisted)
 *   hubble_phi                  2623
 *   hubble_velocities           5408  (prepare + velocities_prepared)
 *   hubble_energy               7158
 *   hubble_power                5427
 *   hubble_outputs              8113
 *   hubble_rhs_jac_prepared     24526  (forward mode through the solve)
 *   hubble_outputs_jac          25187  (prepare + forward mode)
 */
#ifndef HUBBLE_H
#define HUBBLE_H

#define HUBBLE_NX 42       /* states x */
#define HUBBLE_NU 10       /* inputs u */
#define HUBBLE_NP 130       /* parameters p */
#define HUBBLE_NV 22       /* velocities vbar */
#define HUBBLE_NY 41       /* outputs y */
#define HUBBLE_NPD 659     /* prepared parameters pd (hubble_prepare), the ABI hash in the last two */
#define HUBBLE_NWORK 723 /* doubles of scratch memory every function needs */
#define HUBBLE_NWORK_JAC HUBBLE_NWORK   /* ... the Jacobian functions included */

#define HUBBLE_OK 0
#define HUBBLE_ERR_NONFINITE 1
#define HUBBLE_ERR_NOT_PD 2
#define HUBBLE_ERR_NONFINITE_RESULT 3
/* pd was not written by this file's hubble_prepare (the _prepared functions) */
#define HUBBLE_ERR_ABI 4

/* the flexmex that generated this file, and the hash of the layout of x, u, p, pd and work
 * (names, order, sizes, what hubble_prepare writes where): it changes when a layout
 * changes, not when only numbers do; hubble_prepare writes it into pd (as two 32-bit
 * halves, pd[HUBBLE_NPD-2] = HI, pd[HUBBLE_NPD-1] = LO) and every _prepared function checks it */
#define HUBBLE_FLEXMEX_VERSION "0.1.0"
#define HUBBLE_FLEXMEX_VERSION_NUM 100   /* major*10000 + minor*100 + patch */
#define HUBBLE_ABI_HASH 0x23DCD99BE05FF1E8ULL
#define HUBBLE_ABI_HASH_HI 601676187UL
#define HUBBLE_ABI_HASH_LO 3764384232UL

/* Exact Jacobians, compressed-column (CCS) sparse: the nonzeros of column j are values
 * [COLPTR[j], COLPTR[j+1]) with rows ROWIND[k] (ascending); the pattern is structural (every
 * entry the equations can make nonzero, none they cannot) */
#define HUBBLE_JX_NNZ 1608   /* d xdot / d x: NX x NX */
#define HUBBLE_JU_NNZ 10   /* d xdot / d u: NX x NU */
#define HUBBLE_JY_NNZ 922   /* d y / d x: NY x NX */

/* Index macros: x[HUBBLE_X_Q_0], u[HUBBLE_U_G_E_X], p[...], vbar[HUBBLE_V_...], y[HUBBLE_Y_...] */
#define HUBBLE_X_H_X 0
#define HUBBLE_X_H_Y 1
#define HUBBLE_X_H_Z 2
#define HUBBLE_X_P_X 3
#define HUBBLE_X_P_Y 4
#define HUBBLE_X_P_Z 5
#define HUBBLE_X_H_GA_1 6
#define HUBBLE_X_H_GA_2 7
#define HUBBLE_X_H_GA_3 8
#define HUBBLE_X_H_GA_4 9
#define HUBBLE_X_DELTA_1 10
#define HUBBLE_X_DELTA_2 11
#define HUBBLE_X_DELTA_3 12
#define HUBBLE_X_DELTA_4 13
#define HUBBLE_X_H_NU_1_1 14
#define HUBBLE_X_H_NU_1_2 15
#define HUBBLE_X_H_NU_2_1 16
#define HUBBLE_X_H_NU_2_2 17
#define HUBBLE_X_H_NU_3_1 18
#define HUBBLE_X_H_NU_3_2 19
#define HUBBLE_X_H_NU_4_1 20
#define HUBBLE_X_H_NU_4_2 21
#define HUBBLE_X_H_NU_5_1 22
#define HUBBLE_X_H_NU_5_2 23
#define HUBBLE_X_H_NU_6_1 24
#define HUBBLE_X_H_NU_6_2 25
#define HUBBLE_X_NU_1_1 26
#define HUBBLE_X_NU_1_2 27
#define HUBBLE_X_NU_2_1 28
#define HUBBLE_X_NU_2_2 29
#define HUBBLE_X_NU_3_1 30
#define HUBBLE_X_NU_3_2 31
#define HUBBLE_X_NU_4_1 32
#define HUBBLE_X_NU_4_2 33
#define HUBBLE_X_NU_5_1 34
#define HUBBLE_X_NU_5_2 35
#define HUBBLE_X_NU_6_1 36
#define HUBBLE_X_NU_6_2 37
#define HUBBLE_X_Q_0 38
#define HUBBLE_X_Q_1 39
#define HUBBLE_X_Q_2 40
#define HUBBLE_X_Q_3 41
#define HUBBLE_U_G_E_X 0
#define HUBBLE_U_G_E_Y 1
#define HUBBLE_U_G_E_Z 2
#define HUBBLE_U_F_E_X 3
#define HUBBLE_U_F_E_Y 4
#define HUBBLE_U_F_E_Z 5
#define HUBBLE_U_G_G_1 6
#define HUBBLE_U_G_G_2 7
#define HUBBLE_U_G_G_3 8
#define HUBBLE_U_G_G_4 9
#define HUBBLE_P_M 0
#define HUBBLE_P_C_X 1
#define HUBBLE_P_C_Y 2
#define HUBBLE_P_C_Z 3
#define HUBBLE_P_I_XX 4
#define HUBBLE_P_I_XY 5
#define HUBBLE_P_I_XZ 6
#define HUBBLE_P_I_YY 7
#define HUBBLE_P_I_YZ 8
#define HUBBLE_P_I_ZZ 9
#define HUBBLE_P_A_S0_1_X 10
#define HUBBLE_P_A_S0_1_Y 11
#define HUBBLE_P_A_S0_1_Z 12
#define HUBBLE_P_A_G_1_X 13
#define HUBBLE_P_A_G_1_Y 14
#define HUBBLE_P_A_G_1_Z 15
#define HUBBLE_P_I_SW_1 16
#define HUBBLE_P_I_TW_1 17
#define HUBBLE_P_I_SG_1 18
#define HUBBLE_P_I_GG_1 19
#define HUBBLE_P_I_TG_1 20
#define HUBBLE_P_OMEGA_SWR_1 21
#define HUBBLE_P_A_S0_2_X 22
#define HUBBLE_P_A_S0_2_Y 23
#define HUBBLE_P_A_S0_2_Z 24
#define HUBBLE_P_A_G_2_X 25
#define HUBBLE_P_A_G_2_Y 26
#define HUBBLE_P_A_G_2_Z 27
#define HUBBLE_P_I_SW_2 28
#define HUBBLE_P_I_TW_2 29
#define HUBBLE_P_I_SG_2 30
#define HUBBLE_P_I_GG_2 31
#define HUBBLE_P_I_TG_2 32
#define HUBBLE_P_OMEGA_SWR_2 33
#define HUBBLE_P_A_S0_3_X 34
#define HUBBLE_P_A_S0_3_Y 35
#define HUBBLE_P_A_S0_3_Z 36
#define HUBBLE_P_A_G_3_X 37
#define HUBBLE_P_A_G_3_Y 38
#define HUBBLE_P_A_G_3_Z 39
#define HUBBLE_P_I_SW_3 40
#define HUBBLE_P_I_TW_3 41
#define HUBBLE_P_I_SG_3 42
#define HUBBLE_P_I_GG_3 43
#define HUBBLE_P_I_TG_3 44
#define HUBBLE_P_OMEGA_SWR_3 45
#define HUBBLE_P_A_S0_4_X 46
#define HUBBLE_P_A_S0_4_Y 47
#define HUBBLE_P_A_S0_4_Z 48
#define HUBBLE_P_A_G_4_X 49
#define HUBBLE_P_A_G_4_Y 50
#define HUBBLE_P_A_G_4_Z 51
#define HUBBLE_P_I_SW_4 52
#define HUBBLE_P_I_TW_4 53
#define HUBBLE_P_I_SG_4 54
#define HUBBLE_P_I_GG_4 55
#define HUBBLE_P_I_TG_4 56
#define HUBBLE_P_OMEGA_SWR_4 57
#define HUBBLE_P_B_1_X 58
#define HUBBLE_P_B_1_Y 59
#define HUBBLE_P_B_1_Z 60
#define HUBBLE_P_R0_1_X 61
#define HUBBLE_P_R0_1_Y 62
#define HUBBLE_P_R0_1_Z 63
#define HUBBLE_P_N_1_X 64
#define HUBBLE_P_N_1_Y 65
#define HUBBLE_P_N_1_Z 66
#define HUBBLE_P_RHO_1 67
#define HUBBLE_P_L_1 68
#define HUBBLE_P_EI_1 69
#define HUBBLE_P_B_2_X 70
#define HUBBLE_P_B_2_Y 71
#define HUBBLE_P_B_2_Z 72
#define HUBBLE_P_R0_2_X 73
#define HUBBLE_P_R0_2_Y 74
#define HUBBLE_P_R0_2_Z 75
#define HUBBLE_P_N_2_X 76
#define HUBBLE_P_N_2_Y 77
#define HUBBLE_P_N_2_Z 78
#define HUBBLE_P_RHO_2 79
#define HUBBLE_P_L_2 80
#define HUBBLE_P_EI_2 81
#define HUBBLE_P_B_3_X 82
#define HUBBLE_P_B_3_Y 83
#define HUBBLE_P_B_3_Z 84
#define HUBBLE_P_R0_3_X 85
#define HUBBLE_P_R0_3_Y 86
#define HUBBLE_P_R0_3_Z 87
#define HUBBLE_P_N_3_X 88
#define HUBBLE_P_N_3_Y 89
#define HUBBLE_P_N_3_Z 90
#define HUBBLE_P_RHO_3 91
#define HUBBLE_P_L_3 92
#define HUBBLE_P_EI_3 93
#define HUBBLE_P_B_4_X 94
#define HUBBLE_P_B_4_Y 95
#define HUBBLE_P_B_4_Z 96
#define HUBBLE_P_R0_4_X 97
#define HUBBLE_P_R0_4_Y 98
#define HUBBLE_P_R0_4_Z 99
#define HUBBLE_P_N_4_X 100
#define HUBBLE_P_N_4_Y 101
#define HUBBLE_P_N_4_Z 102
#define HUBBLE_P_RHO_4 103
#define HUBBLE_P_L_4 104
#define HUBBLE_P_EI_4 105
#define HUBBLE_P_B_5_X 106
#define HUBBLE_P_B_5_Y 107
#define HUBBLE_P_B_5_Z 108
#define HUBBLE_P_R0_5_X 109
#define HUBBLE_P_R0_5_Y 110
#define HUBBLE_P_R0_5_Z 111
#define HUBBLE_P_N_5_X 112
#define HUBBLE_P_N_5_Y 113
#define HUBBLE_P_N_5_Z 114
#define HUBBLE_P_RHO_5 115
#define HUBBLE_P_L_5 116
#define HUBBLE_P_EI_5 117
#define HUBBLE_P_B_6_X 118
#define HUBBLE_P_B_6_Y 119
#define HUBBLE_P_B_6_Z 120
#define HUBBLE_P_R0_6_X 121
#define HUBBLE_P_R0_6_Y 122
#define HUBBLE_P_R0_6_Z 123
#define HUBBLE_P_N_6_X 124
#define HUBBLE_P_N_6_Y 125
#define HUBBLE_P_N_6_Z 126
#define HUBBLE_P_RHO_6 127
#define HUBBLE_P_L_6 128
#define HUBBLE_P_EI_6 129
#define HUBBLE_V_OMEGA_X 0
#define HUBBLE_V_OMEGA_Y 1
#define HUBBLE_V_OMEGA_Z 2
#define HUBBLE_V_V_X 3
#define HUBBLE_V_V_Y 4
#define HUBBLE_V_V_Z 5
#define HUBBLE_V_DELTA_DOT_1 6
#define HUBBLE_V_DELTA_DOT_2 7
#define HUBBLE_V_DELTA_DOT_3 8
#define HUBBLE_V_DELTA_DOT_4 9
#define HUBBLE_V_MU_1_1 10
#define HUBBLE_V_MU_1_2 11
#define HUBBLE_V_MU_2_1 12
#define HUBBLE_V_MU_2_2 13
#define HUBBLE_V_MU_3_1 14
#define HUBBLE_V_MU_3_2 15
#define HUBBLE_V_MU_4_1 16
#define HUBBLE_V_MU_4_2 17
#define HUBBLE_V_MU_5_1 18
#define HUBBLE_V_MU_5_2 19
#define HUBBLE_V_MU_6_1 20
#define HUBBLE_V_MU_6_2 21
#define HUBBLE_Y_OMEGA_X 0
#define HUBBLE_Y_OMEGA_Y 1
#define HUBBLE_Y_OMEGA_Z 2
#define HUBBLE_Y_DELTA_DOT_1 3
#define HUBBLE_Y_DELTA_DOT_2 4
#define HUBBLE_Y_DELTA_DOT_3 5
#define HUBBLE_Y_DELTA_DOT_4 6
#define HUBBLE_Y_MU_1_1 7
#define HUBBLE_Y_MU_1_2 8
#define HUBBLE_Y_MU_2_1 9
#define HUBBLE_Y_MU_2_2 10
#define HUBBLE_Y_MU_3_1 11
#define HUBBLE_Y_MU_3_2 12
#define HUBBLE_Y_MU_4_1 13
#define HUBBLE_Y_MU_4_2 14
#define HUBBLE_Y_MU_5_1 15
#define HUBBLE_Y_MU_5_2 16
#define HUBBLE_Y_MU_6_1 17
#define HUBBLE_Y_MU_6_2 18
#define HUBBLE_Y_H_C_X 19
#define HUBBLE_Y_H_C_Y 20
#define HUBBLE_Y_H_C_Z 21
#define HUBBLE_Y_J_XX 22
#define HUBBLE_Y_J_XY 23
#define HUBBLE_Y_J_XZ 24
#define HUBBLE_Y_J_YY 25
#define HUBBLE_Y_J_YZ 26
#define HUBBLE_Y_J_ZZ 27
#define HUBBLE_Y_V_APP_1 28
#define HUBBLE_Y_V_APP_2 29
#define HUBBLE_Y_V_APP_3 30
#define HUBBLE_Y_V_APP_4 31
#define HUBBLE_Y_V_APP_5 32
#define HUBBLE_Y_V_APP_6 33
#define HUBBLE_Y_W_TIP_1 34
#define HUBBLE_Y_W_TIP_2 35
#define HUBBLE_Y_W_TIP_3 36
#define HUBBLE_Y_W_TIP_4 37
#define HUBBLE_Y_W_TIP_5 38
#define HUBBLE_Y_W_TIP_6 39
#define HUBBLE_Y_E 40

#ifdef __cplusplus
extern "C" {
#endif

/* pd = the parameter-only quantities of p (HUBBLE_NPD doubles), for the _prepared functions */
int hubble_prepare(const double *p, double *pd);
/* xdot = f(x, u, p), from pd = hubble_prepare(p) */
int hubble_rhs_prepared(const double *x, const double *u, const double *pd, double *xdot, double *work);
/* the rhs for a caller that checked (u, pd) once (issue 13): hubble_rhs_vbar_check(u, pd) = 0
 * (else the code hubble_rhs_prepared would return), then hubble_rhs_prepared_vbar gives
 * hubble_rhs_prepared's code and xdot checking only x, and the velocities the rhs computes on
 * the way, vbar[hubble_rhs_vbar_slot[j]], j < HUBBLE_RHS_NVBAR (equal to
 * hubble_velocities_prepared's to rounding) */
#define HUBBLE_RHS_VBAR 1   /* these entries exist (runtime/csrc/driver.c tests it with #if) */
#define HUBBLE_RHS_NVBAR 22
extern const int hubble_rhs_vbar_slot[HUBBLE_RHS_NVBAR + 1];   /* then -1 */
int hubble_rhs_vbar_check(const double *u, const double *pd);
int hubble_rhs_prepared_vbar(const double *x, const double *u, const double *pd, double *xdot, double *vbar);
/* vbar solving Phi vbar = pbar - p0, from pd = hubble_prepare(p) */
int hubble_velocities_prepared(const double *x, const double *pd, double *vbar, double *work);
/* xdot = f(x, u, p) */
int hubble_rhs(const double *x, const double *u, const double *p, double *xdot, double *work);
/* Phi(x, p): HUBBLE_NV x HUBBLE_NV, row-major (symmetric); 0, 1, or 3 if an entry would be non-finite */
int hubble_phi(const double *x, const double *p, double *Phi, double *work);
/* vbar solving Phi vbar = pbar - p0 */
int hubble_velocities(const double *x, const double *p, double *vbar, double *work);
/* TV = [T, V]: kinetic and potential (strain) energy */
int hubble_energy(const double *x, const double *p, double *TV, double *work);
/* P: power of the external loads and of the motors, dE/dt */
int hubble_power(const double *x, const double *u, const double *p, double *P, double *work);
/* y, ordered as hubble_output_names */
int hubble_outputs(const double *x, const double *p, double *y, double *work);
/* p = the parameters of the spacecraft file */
void hubble_default_params(double *p);

/* pbar = Phi(x) vbar + p0(x) (seed eq. 186): the generalized momenta, HUBBLE_NV doubles ordered
 * like vbar, at the configuration of x (its momentum entries are not read); 0, 1 or 3 */
int hubble_momenta(const double *x, const double *vbar, const double *p, double *pbar, double *work);
/* p0(x) = dT/dvbar at vbar = 0 (the CMG rotors' momenta), HUBBLE_NV doubles; 0 or 1 */
int hubble_p0(const double *x, const double *p, double *p0, double *work);
/* x = x_config with its momentum entries set from the velocities: pbar = Phi vbar + p0 at the
 * configuration (q, delta, nu) of x_config, whose momentum entries are ignored; 0, 1 or 3 */
int hubble_initial_state(const double *x_config, const double *vbar, const double *p, double *x, double *work);
/* Jx = d xdot/d x (HUBBLE_JX_NNZ values), Ju = d xdot/d u (HUBBLE_JU_NNZ), CCS; codes as hubble_rhs */
int hubble_rhs_jac(const double *x, const double *u, const double *p, double *Jx, double *Ju, double *work);
/* the same from pd = hubble_prepare(p) (bit-identical to hubble_rhs_jac); codes as hubble_rhs_prepared */
int hubble_rhs_jac_prepared(const double *x, const double *u, const double *pd, double *Jx, double *Ju, double *work);
/* Jy = d y/d x (HUBBLE_JY_NNZ values), CCS; codes as hubble_outputs */
int hubble_outputs_jac(const double *x, const double *p, double *Jy, double *work);

/* the CCS patterns of the Jacobians (row indices ascending within each column), in hubble_jac.c */
extern const int hubble_jx_colptr[HUBBLE_NX + 1];
extern const int hubble_jx_rowind[HUBBLE_JX_NNZ > 0 ? HUBBLE_JX_NNZ : 1];
extern const int hubble_ju_colptr[HUBBLE_NU + 1];
extern const int hubble_ju_rowind[HUBBLE_JU_NNZ > 0 ? HUBBLE_JU_NNZ : 1];
extern const int hubble_jy_colptr[HUBBLE_NX + 1];
extern const int hubble_jy_rowind[HUBBLE_JY_NNZ > 0 ? HUBBLE_JY_NNZ : 1];
/* the state holding the momentum conjugate to velocity k: x[HUBBLE_MOMENTUM_STATE[k]] = pbar[k] */
extern const int hubble_momentum_state[HUBBLE_NV];
#define HUBBLE_JX_COLPTR hubble_jx_colptr
#define HUBBLE_JX_ROWIND hubble_jx_rowind
#define HUBBLE_JU_COLPTR hubble_ju_colptr
#define HUBBLE_JU_ROWIND hubble_ju_rowind
#define HUBBLE_JY_COLPTR hubble_jy_colptr
#define HUBBLE_JY_ROWIND hubble_jy_rowind
#define HUBBLE_MOMENTUM_STATE hubble_momentum_state

extern const char *const hubble_state_names[HUBBLE_NX];
extern const char *const hubble_input_names[HUBBLE_NU];
extern const char *const hubble_param_names[HUBBLE_NP];
extern const char *const hubble_velocity_names[HUBBLE_NV];
extern const char *const hubble_output_names[HUBBLE_NY];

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
 *     9  h_ga_4  [N m s]  absolute gimbal-axis momentum of device 4
 *    10  delta_1  [rad]  gimbal angle of device 1
 *    11  delta_2  [rad]  gimbal angle of device 2
 *    12  delta_3  [rad]  gimbal angle of device 3
 *    13  delta_4  [rad]  gimbal angle of device 4
 *    14  h_nu_1_1  [kg m^2/s]  modal momentum, appendage 1 mode 1
 *    15  h_nu_1_2  [kg m^2/s]  modal momentum, appendage 1 mode 2
 *    16  h_nu_2_1  [kg m^2/s]  modal momentum, appendage 2 mode 1
 *    17  h_nu_2_2  [kg m^2/s]  modal momentum, appendage 2 mode 2
 *    18  h_nu_3_1  [kg m^2/s]  modal momentum, appendage 3 mode 1
 *    19  h_nu_3_2  [kg m^2/s]  modal momentum, appendage 3 mode 2
 *    20  h_nu_4_1  [kg m^2/s]  modal momentum, appendage 4 mode 1
 *    21  h_nu_4_2  [kg m^2/s]  modal momentum, appendage 4 mode 2
 *    22  h_nu_5_1  [kg m^2/s]  modal momentum, appendage 5 mode 1
 *    23  h_nu_5_2  [kg m^2/s]  modal momentum, appendage 5 mode 2
 *    24  h_nu_6_1  [kg m^2/s]  modal momentum, appendage 6 mode 1
 *    25  h_nu_6_2  [kg m^2/s]  modal momentum, appendage 6 mode 2
 *    26  nu_1_1  [m]  modal amplitude, appendage 1 mode 1
 *    27  nu_1_2  [m]  modal amplitude, appendage 1 mode 2
 *    28  nu_2_1  [m]  modal amplitude, appendage 2 mode 1
 *    29  nu_2_2  [m]  modal amplitude, appendage 2 mode 2
 *    30  nu_3_1  [m]  modal amplitude, appendage 3 mode 1
 *    31  nu_3_2  [m]  modal amplitude, appendage 3 mode 2
 *    32  nu_4_1  [m]  modal amplitude, appendage 4 mode 1
 *    33  nu_4_2  [m]  modal amplitude, appendage 4 mode 2
 *    34  nu_5_1  [m]  modal amplitude, appendage 5 mode 1
 *    35  nu_5_2  [m]  modal amplitude, appendage 5 mode 2
 *    36  nu_6_1  [m]  modal amplitude, appendage 6 mode 1
 *    37  nu_6_2  [m]  modal amplitude, appendage 6 mode 2
 *    38  q_0  [1]  attitude quaternion, scalar first
 *    39  q_1  [1]  attitude quaternion, vector 1
 *    40  q_2  [1]  attitude quaternion, vector 2
 *    41  q_3  [1]  attitude quaternion, vector 3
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
 *     9  g_g_4  [N m]  gimbal motor torque, device 4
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
 *     9  delta_dot_4  [rad/s]  gimbal rate, device 4
 *    10  mu_1_1  [m/s]  modal rate, appendage 1 mode 1
 *    11  mu_1_2  [m/s]  modal rate, appendage 1 mode 2
 *    12  mu_2_1  [m/s]  modal rate, appendage 2 mode 1
 *    13  mu_2_2  [m/s]  modal rate, appendage 2 mode 2
 *    14  mu_3_1  [m/s]  modal rate, appendage 3 mode 1
 *    15  mu_3_2  [m/s]  modal rate, appendage 3 mode 2
 *    16  mu_4_1  [m/s]  modal rate, appendage 4 mode 1
 *    17  mu_4_2  [m/s]  modal rate, appendage 4 mode 2
 *    18  mu_5_1  [m/s]  modal rate, appendage 5 mode 1
 *    19  mu_5_2  [m/s]  modal rate, appendage 5 mode 2
 *    20  mu_6_1  [m/s]  modal rate, appendage 6 mode 1
 *    21  mu_6_2  [m/s]  modal rate, appendage 6 mode 2
 * Outputs y:
 *     0  omega_x  [rad/s]  body angular velocity
 *     1  omega_y  [rad/s]  body angular velocity
 *     2  omega_z  [rad/s]  body angular velocity
 *     3  delta_dot_1  [rad/s]  gimbal rate
 *     4  delta_dot_2  [rad/s]  gimbal rate
 *     5  delta_dot_3  [rad/s]  gimbal rate
 *     6  delta_dot_4  [rad/s]  gimbal rate
 *     7  mu_1_1  [m/s]  modal rate
 *     8  mu_1_2  [m/s]  modal rate
 *     9  mu_2_1  [m/s]  modal rate
 *    10  mu_2_2  [m/s]  modal rate
 *    11  mu_3_1  [m/s]  modal rate
 *    12  mu_3_2  [m/s]  modal rate
 *    13  mu_4_1  [m/s]  modal rate
 *    14  mu_4_2  [m/s]  modal rate
 *    15  mu_5_1  [m/s]  modal rate
 *    16  mu_5_2  [m/s]  modal rate
 *    17  mu_6_1  [m/s]  modal rate
 *    18  mu_6_2  [m/s]  modal rate
 *    19  h_c_x  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    20  h_c_y  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    21  h_c_z  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    22  J_xx  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    23  J_xy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    24  J_xz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    25  J_yy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    26  J_yz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    27  J_zz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    28  V_app_1  [J]  strain energy of the appendage
 *    29  V_app_2  [J]  strain energy of the appendage
 *    30  V_app_3  [J]  strain energy of the appendage
 *    31  V_app_4  [J]  strain energy of the appendage
 *    32  V_app_5  [J]  strain energy of the appendage
 *    33  V_app_6  [J]  strain energy of the appendage
 *    34  w_tip_1  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    35  w_tip_2  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    36  w_tip_3  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    37  w_tip_4  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    38  w_tip_5  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    39  w_tip_6  [m]  tip deflection of the appendage along its normal, sum_i psi_i(l) nu_i (psi_i(l) = +-2, eq. 326)
 *    40  E  [J]  balanced energy T + V - sum_cmg omega_swr h_swa (dE/dt = power)
 * Parameters p (defaults from the source file):
 *     0  m = 10788.0  [kg]  hub mass (devices' masses included, seed eq. 2)
 *     1  c_x = 0.0  [kg m]  hub first mass moment about the body origin, x component
 *     2  c_y = 0.0  [kg m]  hub first mass moment about the body origin, y component
 *     3  c_z = 0.0  [kg m]  hub first mass moment about the body origin, z component
 *     4  I_xx = 68322.26  [kg m^2]  hub inertia about the body origin, xx
 *     5  I_xy = 37.15  [kg m^2]  hub inertia about the body origin, xy
 *     6  I_xz = -1283.81  [kg m^2]  hub inertia about the body origin, xz
 *     7  I_yy = 74130.14  [kg m^2]  hub inertia about the body origin, yy
 *     8  I_yz = 53.96  [kg m^2]  hub inertia about the body origin, yz
 *     9  I_zz = 23504.51  [kg m^2]  hub inertia about the body origin, zz
 *    10  a_s0_1_x = -0.6644630243886747  [1]  spin axis of device 1 at zero gimbal angle, x component
 *    11  a_s0_1_y = -0.6644630243886747  [1]  spin axis of device 1 at zero gimbal angle, y component
 *    12  a_s0_1_z = 0.3420201433256688  [1]  spin axis of device 1 at zero gimbal angle, z component
 *    13  a_g_1_x = 0.2418447626479753  [1]  gimbal axis of device 1, x component
 *    14  a_g_1_y = 0.2418447626479753  [1]  gimbal axis of device 1, y component
 *    15  a_g_1_z = 0.9396926207859083  [1]  gimbal axis of device 1, z component
 *    16  I_sw_1 = 8.62  [kg m^2]  rotor spin-axis inertia, device 1
 *    17  I_tw_1 = 4.31  [kg m^2]  rotor transverse inertia, device 1
 *    18  I_sg_1 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 1
 *    19  I_gg_1 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 1
 *    20  I_tg_1 = 0.0  [kg m^2]  gimbal-frame transverse inertia, device 1
 *    21  omega_swr_1 = 356.03248259860794  [rad/s]  constant rotor rate relative to the gimbal, CMG 1
 *    22  a_s0_2_x = -0.6644630243886747  [1]  spin axis of device 2 at zero gimbal angle, x component
 *    23  a_s0_2_y = -0.6644630243886747  [1]  spin axis of device 2 at zero gimbal angle, y component
 *    24  a_s0_2_z = -0.3420201433256688  [1]  spin axis of device 2 at zero gimbal angle, z component
 *    25  a_g_2_x = 0.2418447626479753  [1]  gimbal axis of device 2, x component
 *    26  a_g_2_y = 0.2418447626479753  [1]  gimbal axis of device 2, y component
 *    27  a_g_2_z = -0.9396926207859083  [1]  gimbal axis of device 2, z component
 *    28  I_sw_2 = 8.62  [kg m^2]  rotor spin-axis inertia, device 2
 *    29  I_tw_2 = 4.31  [kg m^2]  rotor transverse inertia, device 2
 *    30  I_sg_2 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 2
 *    31  I_gg_2 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 2
 *    32  I_tg_2 = 0.0  [kg m^2]  gimbal-frame transverse inertia, device 2
 *    33  omega_swr_2 = 356.03248259860794  [rad/s]  constant rotor rate relative to the gimbal, CMG 2
 *    34  a_s0_3_x = -0.6644630243886747  [1]  spin axis of device 3 at zero gimbal angle, x component
 *    35  a_s0_3_y = 0.6644630243886747  [1]  spin axis of device 3 at zero gimbal angle, y component
 *    36  a_s0_3_z = 0.3420201433256688  [1]  spin axis of device 3 at zero gimbal angle, z component
 *    37  a_g_3_x = 0.2418447626479753  [1]  gimbal axis of device 3, x component
 *    38  a_g_3_y = -0.2418447626479753  [1]  gimbal axis of device 3, y component
 *    39  a_g_3_z = 0.9396926207859083  [1]  gimbal axis of device 3, z component
 *    40  I_sw_3 = 8.62  [kg m^2]  rotor spin-axis inertia, device 3
 *    41  I_tw_3 = 4.31  [kg m^2]  rotor transverse inertia, device 3
 *    42  I_sg_3 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 3
 *    43  I_gg_3 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 3
 *    44  I_tg_3 = 0.0  [kg m^2]  gimbal-frame transverse inertia, device 3
 *    45  omega_swr_3 = 356.03248259860794  [rad/s]  constant rotor rate relative to the gimbal, CMG 3
 *    46  a_s0_4_x = -0.6644630243886747  [1]  spin axis of device 4 at zero gimbal angle, x component
 *    47  a_s0_4_y = 0.6644630243886747  [1]  spin axis of device 4 at zero gimbal angle, y component
 *    48  a_s0_4_z = -0.3420201433256688  [1]  spin axis of device 4 at zero gimbal angle, z component
 *    49  a_g_4_x = 0.2418447626479753  [1]  gimbal axis of device 4, x component
 *    50  a_g_4_y = -0.2418447626479753  [1]  gimbal axis of device 4, y component
 *    51  a_g_4_z = -0.9396926207859083  [1]  gimbal axis of device 4, z component
 *    52  I_sw_4 = 8.62  [kg m^2]  rotor spin-axis inertia, device 4
 *    53  I_tw_4 = 4.31  [kg m^2]  rotor transverse inertia, device 4
 *    54  I_sg_4 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 4
 *    55  I_gg_4 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 4
 *    56  I_tg_4 = 0.0  [kg m^2]  gimbal-frame transverse inertia, device 4
 *    57  omega_swr_4 = 356.03248259860794  [rad/s]  constant rotor rate relative to the gimbal, CMG 4
 *    58  b_1_x = 0.0  [m]  attach point of appendage 1, x component
 *    59  b_1_y = 4.0  [m]  attach point of appendage 1, y component
 *    60  b_1_z = 1.1  [m]  attach point of appendage 1, z component
 *    61  r0_1_x = 0.0  [m]  undeformed direction of appendage 1 (|r0| = l), x component
 *    62  r0_1_y = 0.0  [m]  undeformed direction of appendage 1 (|r0| = l), y component
 *    63  r0_1_z = 4.0  [m]  undeformed direction of appendage 1 (|r0| = l), z component
 *    64  n_1_x = 0.0  [1]  flexure-plane normal of appendage 1, x component
 *    65  n_1_y = 1.0  [1]  flexure-plane normal of appendage 1, y component
 *    66  n_1_z = 0.0  [1]  flexure-plane normal of appendage 1, z component
 *    67  rho_1 = 3.0625  [kg/m]  mass per length of appendage 1
 *    68  l_1 = 4.0  [m]  length of appendage 1
 *    69  EI_1 = 25.037  [N m^2]  bending stiffness of appendage 1
 *    70  b_2_x = 0.0  [m]  attach point of appendage 2, x component
 *    71  b_2_y = 4.0  [m]  attach point of appendage 2, y component
 *    72  b_2_z = 1.1  [m]  attach point of appendage 2, z component
 *    73  r0_2_x = 0.0  [m]  undeformed direction of appendage 2 (|r0| = l), x component
 *    74  r0_2_y = 0.0  [m]  undeformed direction of appendage 2 (|r0| = l), y component
 *    75  r0_2_z = -4.0  [m]  undeformed direction of appendage 2 (|r0| = l), z component
 *    76  n_2_x = 0.0  [1]  flexure-plane normal of appendage 2, x component
 *    77  n_2_y = -1.0  [1]  flexure-plane normal of appendage 2, y component
 *    78  n_2_z = 0.0  [1]  flexure-plane normal of appendage 2, z component
 *    79  rho_2 = 3.0625  [kg/m]  mass per length of appendage 2
 *    80  l_2 = 4.0  [m]  length of appendage 2
 *    81  EI_2 = 25.037  [N m^2]  bending stiffness of appendage 2
 *    82  b_3_x = 0.0  [m]  attach point of appendage 3, x component
 *    83  b_3_y = -4.0  [m]  attach point of appendage 3, y component
 *    84  b_3_z = 1.1  [m]  attach point of appendage 3, z component
 *    85  r0_3_x = 0.0  [m]  undeformed direction of appendage 3 (|r0| = l), x component
 *    86  r0_3_y = 0.0  [m]  undeformed direction of appendage 3 (|r0| = l), y component
 *    87  r0_3_z = 4.0  [m]  undeformed direction of appendage 3 (|r0| = l), z component
 *    88  n_3_x = 0.0  [1]  flexure-plane normal of appendage 3, x component
 *    89  n_3_y = 1.0  [1]  flexure-plane normal of appendage 3, y component
 *    90  n_3_z = 0.0  [1]  flexure-plane normal of appendage 3, z component
 *    91  rho_3 = 3.0625  [kg/m]  mass per length of appendage 3
 *    92  l_3 = 4.0  [m]  length of appendage 3
 *    93  EI_3 = 25.037  [N m^2]  bending stiffness of appendage 3
 *    94  b_4_x = 0.0  [m]  attach point of appendage 4, x component
 *    95  b_4_y = -4.0  [m]  attach point of appendage 4, y component
 *    96  b_4_z = 1.1  [m]  attach point of appendage 4, z component
 *    97  r0_4_x = 0.0  [m]  undeformed direction of appendage 4 (|r0| = l), x component
 *    98  r0_4_y = 0.0  [m]  undeformed direction of appendage 4 (|r0| = l), y component
 *    99  r0_4_z = -4.0  [m]  undeformed direction of appendage 4 (|r0| = l), z component
 *   100  n_4_x = 0.0  [1]  flexure-plane normal of appendage 4, x component
 *   101  n_4_y = -1.0  [1]  flexure-plane normal of appendage 4, y component
 *   102  n_4_z = 0.0  [1]  flexure-plane normal of appendage 4, z component
 *   103  rho_4 = 3.0625  [kg/m]  mass per length of appendage 4
 *   104  l_4 = 4.0  [m]  length of appendage 4
 *   105  EI_4 = 25.037  [N m^2]  bending stiffness of appendage 4
 *   106  b_5_x = 0.0  [m]  attach point of appendage 5, x component
 *   107  b_5_y = 2.0  [m]  attach point of appendage 5, y component
 *   108  b_5_z = 1.1  [m]  attach point of appendage 5, z component
 *   109  r0_5_x = 0.0  [m]  undeformed direction of appendage 5 (|r0| = l), x component
 *   110  r0_5_y = 2.0  [m]  undeformed direction of appendage 5 (|r0| = l), y component
 *   111  r0_5_z = 0.0  [m]  undeformed direction of appendage 5 (|r0| = l), z component
 *   112  n_5_x = 1.0  [1]  flexure-plane normal of appendage 5, x component
 *   113  n_5_y = 0.0  [1]  flexure-plane normal of appendage 5, y component
 *   114  n_5_z = 0.0  [1]  flexure-plane normal of appendage 5, z component
 *   115  rho_5 = 6.125  [kg/m]  mass per length of appendage 5
 *   116  l_5 = 2.0  [m]  length of appendage 5
 *   117  EI_5 = 50.074  [N m^2]  bending stiffness of appendage 5
 *   118  b_6_x = 0.0  [m]  attach point of appendage 6, x component
 *   119  b_6_y = -2.0  [m]  attach point of appendage 6, y component
 *   120  b_6_z = 1.1  [m]  attach point of appendage 6, z component
 *   121  r0_6_x = 0.0  [m]  undeformed direction of appendage 6 (|r0| = l), x component
 *   122  r0_6_y = -2.0  [m]  undeformed direction of appendage 6 (|r0| = l), y component
 *   123  r0_6_z = 0.0  [m]  undeformed direction of appendage 6 (|r0| = l), z component
 *   124  n_6_x = -1.0  [1]  flexure-plane normal of appendage 6, x component
 *   125  n_6_y = 0.0  [1]  flexure-plane normal of appendage 6, y component
 *   126  n_6_z = 0.0  [1]  flexure-plane normal of appendage 6, z component
 *   127  rho_6 = 6.125  [kg/m]  mass per length of appendage 6
 *   128  l_6 = 2.0  [m]  length of appendage 6
 *   129  EI_6 = 50.074  [N m^2]  bending stiffness of appendage 6
 */

#endif /* HUBBLE_H */
