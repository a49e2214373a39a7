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
 *   3  non-finite result (pyramid4_phi only): x and p are finite but an entry of Phi
 *      would be NaN or +-Inf (an overflow, e.g. from a huge parameter); Phi is not written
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
 * unrolled over the structural nonzeros only (36 stored entries, 5 of them fill-in).
 * 4 of the 10 pivots depend on the parameters only and are factored by
 * pyramid4_prepare (with the parameter-only part of the Schur update); 6 are factored per call.
 *
 * Operation counts (sympy count_ops of the emitted, CSE'd statements; +, -, *, /, sqrt, sin, ...):
 *   pyramid4_prepare              285
 *   pyramid4_rhs_prepared         637
 *   pyramid4_velocities_prepared  460
 *   pyramid4_rhs                  980  (from p: nothing hoisted)
 *   pyramid4_phi                  507
 *   pyramid4_velocities           745  (prepare + velocities_prepared)
 *   pyramid4_energy               1068
 *   pyramid4_power                764
 *   pyramid4_outputs              1494
 */
#ifndef PYRAMID4_H
#define PYRAMID4_H

#define PYRAMID4_NX 18       /* states x */
#define PYRAMID4_NU 10       /* inputs u */
#define PYRAMID4_NP 58       /* parameters p */
#define PYRAMID4_NV 10       /* velocities vbar */
#define PYRAMID4_NY 17       /* outputs y */
#define PYRAMID4_NPD 95     /* prepared parameters pd (pyramid4_prepare) */
#define PYRAMID4_NWORK 105 /* doubles of scratch memory every function needs */

#define PYRAMID4_OK 0
#define PYRAMID4_ERR_NONFINITE 1
#define PYRAMID4_ERR_NOT_PD 2
#define PYRAMID4_ERR_NONFINITE_RESULT 3

#ifdef __cplusplus
extern "C" {
#endif

/* pd = the parameter-only quantities of p (PYRAMID4_NPD doubles), for the _prepared functions */
int pyramid4_prepare(const double *p, double *pd);
/* xdot = f(x, u, p), from pd = pyramid4_prepare(p) */
int pyramid4_rhs_prepared(const double *x, const double *u, const double *pd, double *xdot, double *work);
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
