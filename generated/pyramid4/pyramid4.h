/* pyramid4.h -- equations of motion of the flexible spacecraft model "pyramid4" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.h.j2
 * source:      "configs/pyramid4.toml"
 * sha256:      "db94f84635a42a4916b64e02f0b9049c0be7e7609154bd14204fb611c350a1a0"
 * description: "Rigid hub + 4 single-gimbal CMGs in a 54.74 deg pyramid (Ford 1997, Table 1 / Table 2; SDA example, Sec. 5.4.1)"
 *
 * Model: K. A. Ford (AFIT 1997) derived from first principles by flexmex (derive.model).
 * Free of allocation and of mutable globals; needs only <math.h>.  All memory is the
 * caller's: every function takes a scratch array `work` of PYRAMID4_NWORK doubles.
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
 * pyramid4_prepare(p, pd) computes once every parameter-only quantity of the equations of
 * motion into pd (PYRAMID4_NPD doubles, caller-owned; contents private to this version of
 * this file) and pyramid4_rhs_prepared / pyramid4_velocities_prepared evaluate from
 * (x, u, pd) only the state-dependent part.  pyramid4_rhs(x, u, p, ...) evaluates the same
 * equations (same factorization, same checks) from p in one pass, with nothing hoisted: the
 * two agree to rounding (not bit for bit).  pyramid4_velocities is pyramid4_prepare into
 * work followed by pyramid4_velocities_prepared (bit-identical).
 *
 * Return codes (every int function):
 *   0  ok
 *   1  non-finite input: an element of x, u or p is NaN or +-Inf -- for the prepared
 *      functions: of x, u or pd (nothing is written)
 *   2  Phi (the momentum map, pbar = Phi vbar + p0) is not positive definite at this
 *      state and these parameters: a pivot <= 0 or non-finite in its structured
 *      Cholesky (LDL^T) factorization (the outputs are not written)
 *   3  non-finite result (pyramid4_phi, pyramid4_momenta, pyramid4_initial_state): x and p are finite but an entry of Phi
 *      would be NaN or +-Inf (an overflow, e.g. from a huge parameter); nothing is written
 *   4  (PYRAMID4_ERR_ABI, the _prepared functions) pd does not carry this file's
 *      PYRAMID4_ABI_HASH: it was written by another model or another version (nothing is written)
 * pyramid4_phi does not factor Phi and returns 0, 1 or 3.  pyramid4_prepare returns 1 or 2
 * when p is non-finite or a parameter-only pivot fails, and then fills pd so that the
 * prepared functions return the same code.
 *
 * Solve Phi vbar = pbar - p0: Phi = [[R, C], [C^T, D]], R the 6x6 (omega, v) block; D is
 * block-diagonal (from the sympy zero pattern of Phi):
 *   delta_dot_1: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_2: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_3: scalar pivot; C couples it to omega_x, omega_y, omega_z
 *   delta_dot_4: scalar pivot; C couples it to omega_x, omega_y, omega_z
 * D's blocks are factored first, then the Schur complement S = R - C D^-1 C^T (6x6),
 * unrolled over the structural nonzeros only (31 stored entries, 0 of them fill-in).
 * 7 of the 10 pivots depend on the parameters only and are factored by
 * pyramid4_prepare (with the parameter-only part of the Schur update); 3 are factored per call.
 *
 * Operation counts (sympy count_ops of the emitted, CSE'd statements; +, -, *, /, sqrt, sin, ...):
 *   pyramid4_prepare              1017
 *   pyramid4_rhs_prepared         517
 *   pyramid4_velocities_prepared  268
 *   pyramid4_rhs                  908  (from p: nothing hoisted)
 *   pyramid4_phi                  508
 *   pyramid4_velocities           1285  (prepare + velocities_prepared)
 *   pyramid4_energy               1608
 *   pyramid4_power                1304
 *   pyramid4_outputs              2034
 *   pyramid4_rhs_jac_prepared     3016  (forward mode through the solve)
 *   pyramid4_outputs_jac          3995  (prepare + forward mode)
 */
#ifndef PYRAMID4_H
#define PYRAMID4_H

#define PYRAMID4_NX 18       /* states x */
#define PYRAMID4_NU 10       /* inputs u */
#define PYRAMID4_NP 58       /* parameters p */
#define PYRAMID4_NV 10       /* velocities vbar */
#define PYRAMID4_NY 17       /* outputs y */
#define PYRAMID4_NPD 145     /* prepared parameters pd (pyramid4_prepare), the ABI hash in the last two */
#define PYRAMID4_NWORK 173 /* doubles of scratch memory every function needs */
#define PYRAMID4_NWORK_JAC PYRAMID4_NWORK   /* ... the Jacobian functions included */

#define PYRAMID4_OK 0
#define PYRAMID4_ERR_NONFINITE 1
#define PYRAMID4_ERR_NOT_PD 2
#define PYRAMID4_ERR_NONFINITE_RESULT 3
/* pd was not written by this file's pyramid4_prepare (the _prepared functions) */
#define PYRAMID4_ERR_ABI 4

/* the flexmex that generated this file, and the hash of the layout of x, u, p, pd and work
 * (names, order, sizes, what pyramid4_prepare writes where): it changes when a layout
 * changes, not when only numbers do; pyramid4_prepare writes it into pd (as two 32-bit
 * halves, pd[PYRAMID4_NPD-2] = HI, pd[PYRAMID4_NPD-1] = LO) and every _prepared function checks it */
#define PYRAMID4_FLEXMEX_VERSION "0.1.0"
#define PYRAMID4_FLEXMEX_VERSION_NUM 100   /* major*10000 + minor*100 + patch */
#define PYRAMID4_ABI_HASH 0x18121F3E56266658ULL
#define PYRAMID4_ABI_HASH_HI 403840830UL
#define PYRAMID4_ABI_HASH_LO 1445357144UL

/* Exact Jacobians, compressed-column (CCS) sparse: the nonzeros of column j are values
 * [COLPTR[j], COLPTR[j+1]) with rows ROWIND[k] (ascending); the pattern is structural (every
 * entry the equations can make nonzero, none they cannot) */
#define PYRAMID4_JX_NNZ 264   /* d xdot / d x: NX x NX */
#define PYRAMID4_JU_NNZ 10   /* d xdot / d u: NX x NU */
#define PYRAMID4_JY_NNZ 178   /* d y / d x: NY x NX */

/* Index macros: x[PYRAMID4_X_Q_0], u[PYRAMID4_U_G_E_X], p[...], vbar[PYRAMID4_V_...], y[PYRAMID4_Y_...] */
#define PYRAMID4_X_H_X 0
#define PYRAMID4_X_H_Y 1
#define PYRAMID4_X_H_Z 2
#define PYRAMID4_X_P_X 3
#define PYRAMID4_X_P_Y 4
#define PYRAMID4_X_P_Z 5
#define PYRAMID4_X_H_GA_1 6
#define PYRAMID4_X_H_GA_2 7
#define PYRAMID4_X_H_GA_3 8
#define PYRAMID4_X_H_GA_4 9
#define PYRAMID4_X_DELTA_1 10
#define PYRAMID4_X_DELTA_2 11
#define PYRAMID4_X_DELTA_3 12
#define PYRAMID4_X_DELTA_4 13
#define PYRAMID4_X_Q_0 14
#define PYRAMID4_X_Q_1 15
#define PYRAMID4_X_Q_2 16
#define PYRAMID4_X_Q_3 17
#define PYRAMID4_U_G_E_X 0
#define PYRAMID4_U_G_E_Y 1
#define PYRAMID4_U_G_E_Z 2
#define PYRAMID4_U_F_E_X 3
#define PYRAMID4_U_F_E_Y 4
#define PYRAMID4_U_F_E_Z 5
#define PYRAMID4_U_G_G_1 6
#define PYRAMID4_U_G_G_2 7
#define PYRAMID4_U_G_G_3 8
#define PYRAMID4_U_G_G_4 9
#define PYRAMID4_P_M 0
#define PYRAMID4_P_C_X 1
#define PYRAMID4_P_C_Y 2
#define PYRAMID4_P_C_Z 3
#define PYRAMID4_P_I_XX 4
#define PYRAMID4_P_I_XY 5
#define PYRAMID4_P_I_XZ 6
#define PYRAMID4_P_I_YY 7
#define PYRAMID4_P_I_YZ 8
#define PYRAMID4_P_I_ZZ 9
#define PYRAMID4_P_A_S0_1_X 10
#define PYRAMID4_P_A_S0_1_Y 11
#define PYRAMID4_P_A_S0_1_Z 12
#define PYRAMID4_P_A_G_1_X 13
#define PYRAMID4_P_A_G_1_Y 14
#define PYRAMID4_P_A_G_1_Z 15
#define PYRAMID4_P_I_SW_1 16
#define PYRAMID4_P_I_TW_1 17
#define PYRAMID4_P_I_SG_1 18
#define PYRAMID4_P_I_GG_1 19
#define PYRAMID4_P_I_TG_1 20
#define PYRAMID4_P_OMEGA_SWR_1 21
#define PYRAMID4_P_A_S0_2_X 22
#define PYRAMID4_P_A_S0_2_Y 23
#define PYRAMID4_P_A_S0_2_Z 24
#define PYRAMID4_P_A_G_2_X 25
#define PYRAMID4_P_A_G_2_Y 26
#define PYRAMID4_P_A_G_2_Z 27
#define PYRAMID4_P_I_SW_2 28
#define PYRAMID4_P_I_TW_2 29
#define PYRAMID4_P_I_SG_2 30
#define PYRAMID4_P_I_GG_2 31
#define PYRAMID4_P_I_TG_2 32
#define PYRAMID4_P_OMEGA_SWR_2 33
#define PYRAMID4_P_A_S0_3_X 34
#define PYRAMID4_P_A_S0_3_Y 35
#define PYRAMID4_P_A_S0_3_Z 36
#define PYRAMID4_P_A_G_3_X 37
#define PYRAMID4_P_A_G_3_Y 38
#define PYRAMID4_P_A_G_3_Z 39
#define PYRAMID4_P_I_SW_3 40
#define PYRAMID4_P_I_TW_3 41
#define PYRAMID4_P_I_SG_3 42
#define PYRAMID4_P_I_GG_3 43
#define PYRAMID4_P_I_TG_3 44
#define PYRAMID4_P_OMEGA_SWR_3 45
#define PYRAMID4_P_A_S0_4_X 46
#define PYRAMID4_P_A_S0_4_Y 47
#define PYRAMID4_P_A_S0_4_Z 48
#define PYRAMID4_P_A_G_4_X 49
#define PYRAMID4_P_A_G_4_Y 50
#define PYRAMID4_P_A_G_4_Z 51
#define PYRAMID4_P_I_SW_4 52
#define PYRAMID4_P_I_TW_4 53
#define PYRAMID4_P_I_SG_4 54
#define PYRAMID4_P_I_GG_4 55
#define PYRAMID4_P_I_TG_4 56
#define PYRAMID4_P_OMEGA_SWR_4 57
#define PYRAMID4_V_OMEGA_X 0
#define PYRAMID4_V_OMEGA_Y 1
#define PYRAMID4_V_OMEGA_Z 2
#define PYRAMID4_V_V_X 3
#define PYRAMID4_V_V_Y 4
#define PYRAMID4_V_V_Z 5
#define PYRAMID4_V_DELTA_DOT_1 6
#define PYRAMID4_V_DELTA_DOT_2 7
#define PYRAMID4_V_DELTA_DOT_3 8
#define PYRAMID4_V_DELTA_DOT_4 9
#define PYRAMID4_Y_OMEGA_X 0
#define PYRAMID4_Y_OMEGA_Y 1
#define PYRAMID4_Y_OMEGA_Z 2
#define PYRAMID4_Y_DELTA_DOT_1 3
#define PYRAMID4_Y_DELTA_DOT_2 4
#define PYRAMID4_Y_DELTA_DOT_3 5
#define PYRAMID4_Y_DELTA_DOT_4 6
#define PYRAMID4_Y_H_C_X 7
#define PYRAMID4_Y_H_C_Y 8
#define PYRAMID4_Y_H_C_Z 9
#define PYRAMID4_Y_J_XX 10
#define PYRAMID4_Y_J_XY 11
#define PYRAMID4_Y_J_XZ 12
#define PYRAMID4_Y_J_YY 13
#define PYRAMID4_Y_J_YZ 14
#define PYRAMID4_Y_J_ZZ 15
#define PYRAMID4_Y_E 16

#ifdef __cplusplus
extern "C" {
#endif

/* pd = the parameter-only quantities of p (PYRAMID4_NPD doubles), for the _prepared functions */
int pyramid4_prepare(const double *p, double *pd);
/* xdot = f(x, u, p), from pd = pyramid4_prepare(p) */
int pyramid4_rhs_prepared(const double *x, const double *u, const double *pd, double *xdot, double *work);
/* the rhs for a caller that checked (u, pd) once (issue 13): pyramid4_rhs_vbar_check(u, pd) = 0
 * (else the code pyramid4_rhs_prepared would return), then pyramid4_rhs_prepared_vbar gives
 * pyramid4_rhs_prepared's code and xdot checking only x, and the velocities the rhs computes on
 * the way, vbar[pyramid4_rhs_vbar_slot[j]], j < PYRAMID4_RHS_NVBAR (equal to
 * pyramid4_velocities_prepared's to rounding) */
#define PYRAMID4_RHS_VBAR 1   /* these entries exist (runtime/csrc/driver.c tests it with #if) */
#define PYRAMID4_RHS_NVBAR 10
extern const int pyramid4_rhs_vbar_slot[PYRAMID4_RHS_NVBAR + 1];   /* then -1 */
int pyramid4_rhs_vbar_check(const double *u, const double *pd);
int pyramid4_rhs_prepared_vbar(const double *x, const double *u, const double *pd, double *xdot, double *vbar);
/* vbar solving Phi vbar = pbar - p0, from pd = pyramid4_prepare(p) */
int pyramid4_velocities_prepared(const double *x, const double *pd, double *vbar, double *work);
/* xdot = f(x, u, p) */
int pyramid4_rhs(const double *x, const double *u, const double *p, double *xdot, double *work);
/* Phi(x, p): PYRAMID4_NV x PYRAMID4_NV, row-major (symmetric); 0, 1, or 3 if an entry would be non-finite */
int pyramid4_phi(const double *x, const double *p, double *Phi, double *work);
/* vbar solving Phi vbar = pbar - p0 */
int pyramid4_velocities(const double *x, const double *p, double *vbar, double *work);
/* TV = [T, V]: kinetic and potential (strain) energy */
int pyramid4_energy(const double *x, const double *p, double *TV, double *work);
/* P: power of the external loads and of the motors, dE/dt */
int pyramid4_power(const double *x, const double *u, const double *p, double *P, double *work);
/* y, ordered as pyramid4_output_names */
int pyramid4_outputs(const double *x, const double *p, double *y, double *work);
/* p = the parameters of the spacecraft file */
void pyramid4_default_params(double *p);

/* pbar = Phi(x) vbar + p0(x) (seed eq. 186): the generalized momenta, PYRAMID4_NV doubles ordered
 * like vbar, at the configuration of x (its momentum entries are not read); 0, 1 or 3 */
int pyramid4_momenta(const double *x, const double *vbar, const double *p, double *pbar, double *work);
/* p0(x) = dT/dvbar at vbar = 0 (the CMG rotors' momenta), PYRAMID4_NV doubles; 0 or 1 */
int pyramid4_p0(const double *x, const double *p, double *p0, double *work);
/* x = x_config with its momentum entries set from the velocities: pbar = Phi vbar + p0 at the
 * configuration (q, delta, nu) of x_config, whose momentum entries are ignored; 0, 1 or 3 */
int pyramid4_initial_state(const double *x_config, const double *vbar, const double *p, double *x, double *work);
/* Jx = d xdot/d x (PYRAMID4_JX_NNZ values), Ju = d xdot/d u (PYRAMID4_JU_NNZ), CCS; codes as pyramid4_rhs */
int pyramid4_rhs_jac(const double *x, const double *u, const double *p, double *Jx, double *Ju, double *work);
/* the same from pd = pyramid4_prepare(p) (bit-identical to pyramid4_rhs_jac); codes as pyramid4_rhs_prepared */
int pyramid4_rhs_jac_prepared(const double *x, const double *u, const double *pd, double *Jx, double *Ju, double *work);
/* Jy = d y/d x (PYRAMID4_JY_NNZ values), CCS; codes as pyramid4_outputs */
int pyramid4_outputs_jac(const double *x, const double *p, double *Jy, double *work);

/* the CCS patterns of the Jacobians (row indices ascending within each column), in pyramid4_jac.c */
extern const int pyramid4_jx_colptr[PYRAMID4_NX + 1];
extern const int pyramid4_jx_rowind[PYRAMID4_JX_NNZ > 0 ? PYRAMID4_JX_NNZ : 1];
extern const int pyramid4_ju_colptr[PYRAMID4_NU + 1];
extern const int pyramid4_ju_rowind[PYRAMID4_JU_NNZ > 0 ? PYRAMID4_JU_NNZ : 1];
extern const int pyramid4_jy_colptr[PYRAMID4_NX + 1];
extern const int pyramid4_jy_rowind[PYRAMID4_JY_NNZ > 0 ? PYRAMID4_JY_NNZ : 1];
/* the state holding the momentum conjugate to velocity k: x[PYRAMID4_MOMENTUM_STATE[k]] = pbar[k] */
extern const int pyramid4_momentum_state[PYRAMID4_NV];
#define PYRAMID4_JX_COLPTR pyramid4_jx_colptr
#define PYRAMID4_JX_ROWIND pyramid4_jx_rowind
#define PYRAMID4_JU_COLPTR pyramid4_ju_colptr
#define PYRAMID4_JU_ROWIND pyramid4_ju_rowind
#define PYRAMID4_JY_COLPTR pyramid4_jy_colptr
#define PYRAMID4_JY_ROWIND pyramid4_jy_rowind
#define PYRAMID4_MOMENTUM_STATE pyramid4_momentum_state

extern const char *const pyramid4_state_names[PYRAMID4_NX];
extern const char *const pyramid4_input_names[PYRAMID4_NU];
extern const char *const pyramid4_param_names[PYRAMID4_NP];
extern const char *const pyramid4_velocity_names[PYRAMID4_NV];
extern const char *const pyramid4_output_names[PYRAMID4_NY];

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
 *    14  q_0  [1]  attitude quaternion, scalar first
 *    15  q_1  [1]  attitude quaternion, vector 1
 *    16  q_2  [1]  attitude quaternion, vector 2
 *    17  q_3  [1]  attitude quaternion, vector 3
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
 * Outputs y:
 *     0  omega_x  [rad/s]  body angular velocity
 *     1  omega_y  [rad/s]  body angular velocity
 *     2  omega_z  [rad/s]  body angular velocity
 *     3  delta_dot_1  [rad/s]  gimbal rate
 *     4  delta_dot_2  [rad/s]  gimbal rate
 *     5  delta_dot_3  [rad/s]  gimbal rate
 *     6  delta_dot_4  [rad/s]  gimbal rate
 *     7  h_c_x  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *     8  h_c_y  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *     9  h_c_z  [N m s]  cluster momentum (seed eqs. 212/217/220)
 *    10  J_xx  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    11  J_xy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    12  J_xz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    13  J_yy  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    14  J_yz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    15  J_zz  [kg m^2]  inertia-like matrix of h = J omega + h_c
 *    16  E  [J]  balanced energy T + V - sum_cmg omega_swr h_swa (dE/dt = power)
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
 *    10  a_s0_1_x = 0.0  [1]  spin axis of device 1 at zero gimbal angle, x component
 *    11  a_s0_1_y = 1.0  [1]  spin axis of device 1 at zero gimbal angle, y component
 *    12  a_s0_1_z = 0.0  [1]  spin axis of device 1 at zero gimbal angle, z component
 *    13  a_g_1_x = 0.8165408118857462  [1]  gimbal axis of device 1, x component
 *    14  a_g_1_y = 0.0  [1]  gimbal axis of device 1, y component
 *    15  a_g_1_z = 0.5772877120855479  [1]  gimbal axis of device 1, z component
 *    16  I_sw_1 = 0.05  [kg m^2]  rotor spin-axis inertia, device 1
 *    17  I_tw_1 = 0.03  [kg m^2]  rotor transverse inertia, device 1
 *    18  I_sg_1 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 1
 *    19  I_gg_1 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 1
 *    20  I_tg_1 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 1
 *    21  omega_swr_1 = 36.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 1
 *    22  a_s0_2_x = -1.0  [1]  spin axis of device 2 at zero gimbal angle, x component
 *    23  a_s0_2_y = 0.0  [1]  spin axis of device 2 at zero gimbal angle, y component
 *    24  a_s0_2_z = 0.0  [1]  spin axis of device 2 at zero gimbal angle, z component
 *    25  a_g_2_x = 0.0  [1]  gimbal axis of device 2, x component
 *    26  a_g_2_y = 0.8165408118857462  [1]  gimbal axis of device 2, y component
 *    27  a_g_2_z = 0.5772877120855479  [1]  gimbal axis of device 2, z component
 *    28  I_sw_2 = 0.05  [kg m^2]  rotor spin-axis inertia, device 2
 *    29  I_tw_2 = 0.03  [kg m^2]  rotor transverse inertia, device 2
 *    30  I_sg_2 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 2
 *    31  I_gg_2 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 2
 *    32  I_tg_2 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 2
 *    33  omega_swr_2 = 36.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 2
 *    34  a_s0_3_x = 0.0  [1]  spin axis of device 3 at zero gimbal angle, x component
 *    35  a_s0_3_y = -1.0  [1]  spin axis of device 3 at zero gimbal angle, y component
 *    36  a_s0_3_z = 0.0  [1]  spin axis of device 3 at zero gimbal angle, z component
 *    37  a_g_3_x = -0.8165408118857462  [1]  gimbal axis of device 3, x component
 *    38  a_g_3_y = 0.0  [1]  gimbal axis of device 3, y component
 *    39  a_g_3_z = 0.5772877120855479  [1]  gimbal axis of device 3, z component
 *    40  I_sw_3 = 0.05  [kg m^2]  rotor spin-axis inertia, device 3
 *    41  I_tw_3 = 0.03  [kg m^2]  rotor transverse inertia, device 3
 *    42  I_sg_3 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 3
 *    43  I_gg_3 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 3
 *    44  I_tg_3 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 3
 *    45  omega_swr_3 = 36.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 3
 *    46  a_s0_4_x = 1.0  [1]  spin axis of device 4 at zero gimbal angle, x component
 *    47  a_s0_4_y = 0.0  [1]  spin axis of device 4 at zero gimbal angle, y component
 *    48  a_s0_4_z = 0.0  [1]  spin axis of device 4 at zero gimbal angle, z component
 *    49  a_g_4_x = 0.0  [1]  gimbal axis of device 4, x component
 *    50  a_g_4_y = -0.8165408118857462  [1]  gimbal axis of device 4, y component
 *    51  a_g_4_z = 0.5772877120855479  [1]  gimbal axis of device 4, z component
 *    52  I_sw_4 = 0.05  [kg m^2]  rotor spin-axis inertia, device 4
 *    53  I_tw_4 = 0.03  [kg m^2]  rotor transverse inertia, device 4
 *    54  I_sg_4 = 0.0  [kg m^2]  gimbal-frame spin-axis inertia, device 4
 *    55  I_gg_4 = 0.0  [kg m^2]  gimbal-frame gimbal-axis inertia, device 4
 *    56  I_tg_4 = 0.01  [kg m^2]  gimbal-frame transverse inertia, device 4
 *    57  omega_swr_4 = 36.0  [rad/s]  constant rotor rate relative to the gimbal, CMG 4
 */

#endif /* PYRAMID4_H */
