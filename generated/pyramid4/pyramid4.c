/* pyramid4.c -- equations of motion of the flexible spacecraft model "pyramid4" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/pyramid4.toml"
 * sha256:      "db94f84635a42a4916b64e02f0b9049c0be7e7609154bd14204fb611c350a1a0"
 * description: "Rigid hub + 4 single-gimbal CMGs in a 54.74 deg pyramid (Ford 1997, Table 1 / Table 2; SDA example, Sec. 5.4.1)"
 *
 * pyramid4_prepare_ computes every parameter-only quantity of the equations of motion into
 * pd: the coefficients of the state monomials of Phi's entries, of pbar - p0 and of xdot, and
 * the parameter-only part of the structured LDL^T factorization of Phi (D's pivots, L, and the
 * parameter-only part of the Schur update S = R - C D^-1 C^T).  pyramid4_rhs_core_ and
 * pyramid4_vbar_core_ then evaluate, from (x, u, pd), the state-dependent entries of Phi and
 * b = pbar - p0, the rest of the factorization (one check per pivot), the substitutions and
 * xdot, as one straight-line body each (one common-subexpression elimination across all of
 * it).  pyramid4_rhs_direct_ is the same computation from (x, u, p) with nothing hoisted,
 * for pyramid4_rhs.  Energy, power and outputs use prepare + the velocities, then their own
 * expressions of (x, u, p, vbar).  See pyramid4.h.
 */
#include <math.h>

#include "pyramid4.h"

/* work layout: prepared parameters pd (PYRAMID4_NPD) or packed Phi (PYRAMID4_NSLOT_), then vbar (PYRAMID4_NV) */
#define PYRAMID4_NSLOT_ 36
#define PYRAMID4_NWORK0_ (PYRAMID4_NPD > PYRAMID4_NSLOT_ ? PYRAMID4_NPD : PYRAMID4_NSLOT_)
/* pd layout: read by both prepared functions [0, PYRAMID4_PD_RHS_), only by rhs_prepared
 * [PYRAMID4_PD_RHS_, PYRAMID4_PD_NONE_), by neither [PYRAMID4_PD_NONE_, PYRAMID4_PD_VEL_), only by
 * velocities_prepared [PYRAMID4_PD_VEL_, PYRAMID4_NPD) */
#define PYRAMID4_PD_RHS_ 83
#define PYRAMID4_PD_NONE_ 95
#define PYRAMID4_PD_VEL_ 95

const char *const pyramid4_state_names[PYRAMID4_NX] = {
    "h_x",
    "h_y",
    "h_z",
    "p_x",
    "p_y",
    "p_z",
    "h_ga_1",
    "h_ga_2",
    "h_ga_3",
    "h_ga_4",
    "delta_1",
    "delta_2",
    "delta_3",
    "delta_4",
    "q_0",
    "q_1",
    "q_2",
    "q_3"
};

const char *const pyramid4_input_names[PYRAMID4_NU] = {
    "g_e_x",
    "g_e_y",
    "g_e_z",
    "f_e_x",
    "f_e_y",
    "f_e_z",
    "g_g_1",
    "g_g_2",
    "g_g_3",
    "g_g_4"
};

const char *const pyramid4_param_names[PYRAMID4_NP] = {
    "m",
    "c_x",
    "c_y",
    "c_z",
    "I_xx",
    "I_xy",
    "I_xz",
    "I_yy",
    "I_yz",
    "I_zz",
    "a_s0_1_x",
    "a_s0_1_y",
    "a_s0_1_z",
    "a_g_1_x",
    "a_g_1_y",
    "a_g_1_z",
    "I_sw_1",
    "I_tw_1",
    "I_sg_1",
    "I_gg_1",
    "I_tg_1",
    "omega_swr_1",
    "a_s0_2_x",
    "a_s0_2_y",
    "a_s0_2_z",
    "a_g_2_x",
    "a_g_2_y",
    "a_g_2_z",
    "I_sw_2",
    "I_tw_2",
    "I_sg_2",
    "I_gg_2",
    "I_tg_2",
    "omega_swr_2",
    "a_s0_3_x",
    "a_s0_3_y",
    "a_s0_3_z",
    "a_g_3_x",
    "a_g_3_y",
    "a_g_3_z",
    "I_sw_3",
    "I_tw_3",
    "I_sg_3",
    "I_gg_3",
    "I_tg_3",
    "omega_swr_3",
    "a_s0_4_x",
    "a_s0_4_y",
    "a_s0_4_z",
    "a_g_4_x",
    "a_g_4_y",
    "a_g_4_z",
    "I_sw_4",
    "I_tw_4",
    "I_sg_4",
    "I_gg_4",
    "I_tg_4",
    "omega_swr_4"
};

const char *const pyramid4_velocity_names[PYRAMID4_NV] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "v_x",
    "v_y",
    "v_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "delta_dot_4"
};

const char *const pyramid4_output_names[PYRAMID4_NY] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "delta_dot_4",
    "h_c_x",
    "h_c_y",
    "h_c_z",
    "J_xx",
    "J_xy",
    "J_xz",
    "J_yy",
    "J_yz",
    "J_zz",
    "E"
};

static const double pyramid4_defaults_[PYRAMID4_NP] = {
    100.0,
    0.0,
    0.0,
    0.0,
    86.215,
    0.0,
    0.0,
    85.07,
    0.0,
    113.565,
    0.0,
    1.0,
    0.0,
    0.8165408118857462,
    0.0,
    0.5772877120855479,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    36.0,
    -1.0,
    0.0,
    0.0,
    0.0,
    0.8165408118857462,
    0.5772877120855479,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    36.0,
    0.0,
    -1.0,
    0.0,
    -0.8165408118857462,
    0.0,
    0.5772877120855479,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    36.0,
    1.0,
    0.0,
    0.0,
    0.0,
    -0.8165408118857462,
    0.5772877120855479,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    36.0
};

void pyramid4_default_params(double *restrict p)
{
    int i;
    for (i = 0; i < PYRAMID4_NP; ++i) p[i] = pyramid4_defaults_[i];
}

/* 1 if every a[i] is finite: a*0.0 is 0 for finite a, NaN for NaN and +-Inf (branch-free) */
static int pyramid4_finite_(const double *restrict a, int n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int i;
    for (i = 0; i + 4 <= n; i += 4) {
        s0 += a[i] * 0.0;
        s1 += a[i + 1] * 0.0;
        s2 += a[i + 2] * 0.0;
        s3 += a[i + 3] * 0.0;
    }
    for (; i < n; ++i) s0 += a[i] * 0.0;
    return (s0 + s1) + (s2 + s3) == 0.0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int pyramid4_prepare_(const double *restrict p, double *restrict pd)
{
    const double a0 = p[19] + p[17];
    if (!(a0 > 0.0) || !isfinite(a0)) return 2;
    const double a1 = p[31] + p[29];
    if (!(a1 > 0.0) || !isfinite(a1)) return 2;
    const double a2 = p[43] + p[41];
    if (!(a2 > 0.0) || !isfinite(a2)) return 2;
    const double a3 = p[55] + p[53];
    if (!(a3 > 0.0) || !isfinite(a3)) return 2;
    pd[0] = p[10];
    pd[2] = p[22];
    pd[4] = p[34];
    pd[6] = p[46];
    pd[8] = p[11];
    pd[10] = p[23];
    pd[12] = p[35];
    pd[14] = p[47];
    pd[16] = p[12];
    pd[18] = p[24];
    pd[20] = p[36];
    pd[22] = p[48];
    pd[25] = p[18] + p[16];
    pd[26] = p[30] + p[28];
    pd[27] = p[42] + p[40];
    pd[28] = p[54] + p[52];
    pd[29] = p[20] + p[17];
    pd[30] = p[32] + p[29];
    pd[31] = p[44] + p[41];
    pd[32] = p[56] + p[53];
    pd[36] = p[2];
    pd[39] = p[1];
    pd[40] = p[3];
    pd[42] = p[0];
    pd[83] = p[21];
    pd[84] = p[18];
    pd[85] = p[16];
    pd[86] = p[33];
    pd[87] = p[30];
    pd[88] = p[28];
    pd[89] = p[45];
    pd[90] = p[42];
    pd[91] = p[40];
    pd[92] = p[57];
    pd[93] = p[54];
    pd[94] = p[52];
    const double a4 = p[15]*p[11] - p[14]*p[12];
    pd[1] = a4;
    const double a5 = p[27]*p[23] - p[26]*p[24];
    pd[3] = a5;
    const double a6 = p[39]*p[35] - p[38]*p[36];
    pd[5] = a6;
    const double a7 = p[51]*p[47] - p[50]*p[48];
    pd[7] = a7;
    const double a8 = p[13]*p[12] - p[15]*p[10];
    pd[9] = a8;
    const double a9 = p[25]*p[24] - p[27]*p[22];
    pd[11] = a9;
    const double a10 = p[37]*p[36] - p[39]*p[34];
    pd[13] = a10;
    const double a11 = p[49]*p[48] - p[51]*p[46];
    pd[15] = a11;
    const double a12 = p[14]*p[10] - p[13]*p[11];
    pd[17] = a12;
    const double a13 = p[26]*p[22] - p[25]*p[23];
    pd[19] = a13;
    const double a14 = p[38]*p[34] - p[37]*p[35];
    pd[21] = a14;
    const double a15 = p[50]*p[46] - p[49]*p[47];
    pd[23] = a15;
    const double a16 = -p[3];
    pd[35] = a16;
    const double a17 = p[16]*p[21];
    pd[43] = a17*p[10];
    pd[44] = a4*a17;
    pd[55] = a17*p[11];
    pd[56] = a8*a17;
    pd[67] = a17*p[12];
    pd[68] = a12*a17;
    const double a18 = p[28]*p[33];
    pd[45] = a18*p[22];
    pd[46] = a5*a18;
    pd[57] = a18*p[23];
    pd[58] = a9*a18;
    pd[69] = a18*p[24];
    pd[70] = a13*a18;
    const double a19 = p[40]*p[45];
    pd[47] = a19*p[34];
    pd[48] = a6*a19;
    pd[59] = a19*p[35];
    pd[60] = a10*a19;
    pd[71] = a19*p[36];
    pd[72] = a14*a19;
    const double a20 = p[52]*p[57];
    pd[49] = a20*p[46];
    pd[50] = a7*a20;
    pd[61] = a20*p[47];
    pd[62] = a11*a20;
    pd[73] = a20*p[48];
    pd[74] = a15*a20;
    const double a21 = 1.0/a3;
    pd[79] = a21;
    const double a22 = 1.0/a2;
    pd[80] = a22;
    const double a23 = 1.0/a1;
    pd[81] = a23;
    const double a24 = 1.0/a0;
    pd[82] = a24;
    const double a25 = p[31]*p[25] + p[29]*p[25];
    const double a26 = a23*a25;
    pd[52] = a26;
    const double a27 = p[19]*p[13];
    const double a28 = a27 + p[17]*p[13];
    const double a29 = a28*a24;
    pd[51] = a29;
    const double a30 = p[43]*p[37];
    const double a31 = a30 + p[41]*p[37];
    const double a32 = a31*a22;
    pd[53] = a32;
    const double a33 = p[53]*p[50];
    const double a34 = a33 + p[55]*p[50];
    const double a35 = a34*a21;
    pd[66] = a35;
    const double a36 = p[17]*p[15];
    const double a37 = a36 + p[19]*p[15];
    const double a38 = a37*a24;
    pd[75] = a38;
    const double a39 = p[41]*p[39];
    const double a40 = a39 + p[43]*p[39];
    const double a41 = a40*a22;
    pd[77] = a41;
    const double a42 = p[55]*p[51];
    const double a43 = a42 + p[53]*p[51];
    const double a44 = a43*a21;
    pd[78] = a44;
    const double a45 = p[53]*p[49];
    const double a46 = p[55]*p[49];
    const double a47 = a45 + a46;
    const double a48 = a47*a21;
    pd[54] = a48;
    const double a49 = (p[49]*p[49]);
    const double a50 = (p[37]*p[37]);
    const double a51 = (p[25]*p[25]);
    const double a52 = (p[13]*p[13]);
    pd[24] = p[4] + a49*p[55] + a49*p[53] + a50*p[43] + a50*p[41] + a51*p[31] + a51*p[29] + a52*p[19] + a52*p[17] - a28*a29 - a26*a25 - a31*a32 - a47*a48;
    const double a53 = p[29]*p[27];
    const double a54 = p[31]*p[27];
    const double a55 = a53 + a54;
    const double a56 = a55*a23;
    pd[34] = p[6] + a27*p[15] + a39*p[37] + a45*p[51] + a42*p[49] + a36*p[13] + a53*p[25] + a54*p[25] + a30*p[39] - a28*a38 - a56*a25 - a31*a41 - a47*a44;
    pd[76] = a56;
    const double a57 = (p[51]*p[51]);
    const double a58 = (p[39]*p[39]);
    const double a59 = (p[27]*p[27]);
    const double a60 = (p[15]*p[15]);
    pd[41] = p[9] + a57*p[55] + a57*p[53] + a58*p[43] + a58*p[41] + a59*p[31] + a59*p[29] + a60*p[19] + a60*p[17] - a55*a56 - a40*a41 - a43*a44 - a37*a38;
    const double a61 = p[17]*p[14];
    const double a62 = p[19]*p[14];
    const double a63 = a61 + a62;
    const double a64 = a63*a24;
    pd[63] = a64;
    const double a65 = p[29]*p[26];
    const double a66 = p[31]*p[26];
    const double a67 = a65 + a66;
    const double a68 = a67*a23;
    pd[64] = a68;
    const double a69 = p[43]*p[38];
    const double a70 = p[41]*p[38];
    const double a71 = a69 + a70;
    pd[38] = p[8] + a69*p[39] + a39*p[38] + a33*p[51] + a42*p[50] + a62*p[15] + a36*p[14] + a53*p[26] + a54*p[26] - a67*a56 - a71*a41 - a63*a38 - a34*a44;
    const double a72 = a71*a22;
    pd[33] = p[5] + a27*p[14] + a61*p[13] + a46*p[50] + a33*p[49] + a65*p[25] + a66*p[25] + a30*p[38] + a70*p[37] - a28*a64 - a68*a25 - a31*a72 - a47*a35;
    pd[65] = a72;
    const double a73 = (p[50]*p[50]);
    const double a74 = (p[38]*p[38]);
    const double a75 = (p[26]*p[26]);
    const double a76 = (p[14]*p[14]);
    pd[37] = p[7] + a73*p[55] + a73*p[53] + a74*p[43] + a74*p[41] + a75*p[31] + a75*p[29] + a76*p[19] + a76*p[17] - a67*a68 - a71*a72 - a63*a64 - a34*a35;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 4 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int pyramid4_check_pd_(const double *restrict pd, int from, int to)
{
    if (!pyramid4_finite_(pd + from, to - from)) return 1;
    if (!(pd[82] > 0.0) ||
        !(pd[81] > 0.0) ||
        !(pd[80] > 0.0) ||
        !(pd[79] > 0.0))
        return pyramid4_finite_(pd, PYRAMID4_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (only if chk) an element of
 * xdot is non-finite; xdot is written only on 0 */
static int pyramid4_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk)
{
    const double t0 = cos(x[10]);
    const double t1 = sin(x[10]);
    const double t2 = pd[0]*t0 - pd[1]*t1;
    const double t3 = cos(x[11]);
    const double t4 = sin(x[11]);
    const double t5 = pd[2]*t3 - pd[3]*t4;
    const double t6 = cos(x[12]);
    const double t7 = sin(x[12]);
    const double t8 = pd[4]*t6 - pd[5]*t7;
    const double t9 = cos(x[13]);
    const double t10 = sin(x[13]);
    const double t11 = pd[6]*t9 - pd[7]*t10;
    const double t12 = pd[1]*t0;
    const double t13 = pd[0]*t1;
    const double t14 = t12 + t13;
    const double t15 = pd[3]*t3;
    const double t16 = pd[2]*t4;
    const double t17 = t15 + t16;
    const double t18 = pd[5]*t6;
    const double t19 = pd[4]*t7;
    const double t20 = t18 + t19;
    const double t21 = pd[7]*t9;
    const double t22 = pd[6]*t10;
    const double t23 = t21 + t22;
    const double t24 = pd[24] + pd[25]*(t2*t2) + pd[26]*(t5*t5) + pd[27]*(t8*t8) + pd[28]*(t11*t11) + pd[29]*(t14*t14) + pd[30]*(t17*t17) + pd[31]*(t20*t20) + pd[32]*(t23*t23);
    if (!(t24 > 0.0) || !isfinite(t24)) return 2;
    const double t25 = pd[8]*t0 - pd[9]*t1;
    const double t26 = pd[10]*t3 - pd[11]*t4;
    const double t27 = pd[12]*t6 - pd[13]*t7;
    const double t28 = pd[14]*t9 - pd[15]*t10;
    const double t29 = pd[9]*t0;
    const double t30 = pd[8]*t1;
    const double t31 = t29 + t30;
    const double t32 = pd[11]*t3;
    const double t33 = pd[10]*t4;
    const double t34 = t32 + t33;
    const double t35 = pd[13]*t6;
    const double t36 = pd[12]*t7;
    const double t37 = t35 + t36;
    const double t38 = pd[15]*t9;
    const double t39 = pd[14]*t10;
    const double t40 = t38 + t39;
    const double t41 = pd[30]*t17;
    const double t42 = pd[27]*t8;
    const double t43 = pd[32]*t40;
    const double t44 = pd[26]*t5;
    const double t45 = pd[25]*t2;
    const double t46 = pd[33] + t34*t41 + t27*t42 + t43*t23 + t26*t44 + t25*t45 + pd[28]*t11*t28 + pd[29]*t31*t14 + pd[31]*t20*t37;
    const double t47 = 1.0/t24;
    const double t48 = t46*t47;
    const double t49 = pd[37] + pd[25]*(t25*t25) + pd[26]*(t26*t26) + pd[27]*(t27*t27) + pd[28]*(t28*t28) + pd[29]*(t31*t31) + pd[30]*(t34*t34) + pd[31]*(t37*t37) + pd[32]*(t40*t40) - t46*t48;
    if (!(t49 > 0.0) || !isfinite(t49)) return 2;
    const double t50 = pd[16]*t0 - pd[17]*t1;
    const double t51 = pd[18]*t3 - pd[19]*t4;
    const double t52 = pd[20]*t6 - pd[21]*t7;
    const double t53 = pd[22]*t9 - pd[23]*t10;
    const double t54 = pd[17]*t0;
    const double t55 = pd[16]*t1;
    const double t56 = t54 + t55;
    const double t57 = pd[19]*t3;
    const double t58 = pd[18]*t4;
    const double t59 = t57 + t58;
    const double t60 = pd[21]*t6;
    const double t61 = pd[20]*t7;
    const double t62 = t60 + t61;
    const double t63 = pd[23]*t9;
    const double t64 = pd[22]*t10;
    const double t65 = t63 + t64;
    const double t66 = 1.0/t49;
    const double t67 = pd[31]*t62;
    const double t68 = pd[28]*t53;
    const double t69 = pd[29]*t56;
    const double t70 = pd[34] + t11*t68 + t20*t67 + t41*t59 + t42*t52 + t44*t51 + t45*t50 + t69*t14 + pd[32]*t23*t65;
    const double t71 = t70*t47;
    const double t72 = pd[38] + t37*t67 + t28*t68 + t43*t65 + t31*t69 - t46*t71 + pd[25]*t25*t50 + pd[26]*t26*t51 + pd[27]*t27*t52 + pd[30]*t34*t59;
    const double t73 = t66*t72;
    const double t74 = pd[41] + pd[25]*(t50*t50) + pd[26]*(t51*t51) + pd[27]*(t52*t52) + pd[28]*(t53*t53) + pd[29]*(t56*t56) + pd[30]*(t59*t59) + pd[31]*(t62*t62) + pd[32]*(t65*t65) - t73*t72 - t70*t71;
    if (!(t74 > 0.0) || !isfinite(t74)) return 2;
    const double t75 = pd[40]*t66;
    const double t76 = -pd[36] - t75*t72;
    const double t77 = 1.0/t74;
    const double t78 = t76*t77;
    const double t79 = pd[42] - pd[40]*t75 - t76*t78;
    if (!(t79 > 0.0) || !isfinite(t79)) return 2;
    const double t80 = pd[35]*t47;
    const double t81 = -t46*t80;
    const double t82 = t81*t66;
    const double t83 = pd[39] - t82*t72 - t70*t80;
    const double t84 = t83*t77;
    const double t85 = -pd[40]*t82 - t76*t84;
    const double t86 = 1.0/t79;
    const double t87 = t85*t86;
    const double t88 = pd[42] - pd[35]*t80 - t81*t82 - t83*t84 - t85*t87;
    if (!(t88 > 0.0) || !isfinite(t88)) return 2;
    const double t89 = pd[36]*t47;
    const double t90 = -pd[39] - t46*t89;
    const double t91 = t90*t66;
    const double t92 = -t91*t72 - t70*t89;
    const double t93 = t92*t77;
    const double t94 = -pd[40]*t91 - t76*t93;
    const double t95 = t94*t86;
    const double t96 = -pd[35]*t89 - t81*t91 - t83*t93 - t85*t95;
    const double t97 = 1.0/t88;
    const double t98 = t96*t97;
    const double t99 = pd[42] - pd[36]*t89 - t90*t91 - t92*t93 - t94*t95 - t96*t98;
    if (!(t99 > 0.0) || !isfinite(t99)) return 2;
    const double t100 = x[0] + pd[44]*t1 + pd[46]*t4 + pd[48]*t7 + pd[50]*t10 - pd[43]*t0 - pd[45]*t3 - pd[47]*t6 - pd[49]*t9 - pd[51]*x[6] - pd[52]*x[7] - pd[53]*x[8] - pd[54]*x[9];
    const double t101 = x[1] + pd[56]*t1 + pd[58]*t4 + pd[60]*t7 + pd[62]*t10 - pd[55]*t0 - pd[57]*t3 - pd[59]*t6 - pd[61]*t9 - pd[63]*x[6] - pd[64]*x[7] - pd[65]*x[8] - pd[66]*x[9] - t100*t48;
    const double t102 = x[2] + pd[68]*t1 + pd[70]*t4 + pd[72]*t7 + pd[74]*t10 - pd[67]*t0 - pd[69]*t3 - pd[71]*t6 - pd[73]*t9 - pd[75]*x[6] - pd[76]*x[7] - pd[77]*x[8] - pd[78]*x[9] - t73*t101 - t100*t71;
    const double t103 = x[3] - t75*t101 - t78*t102;
    const double t104 = x[4] - t82*t101 - t84*t102 - t87*t103 - t100*t80;
    const double t105 = 1.0/t99;
    const double t106 = x[5] - t91*t101 - t93*t102 - t95*t103 - t98*t104 - t100*t89;
    const double t107 = t105*t106;
    const double t108 = t97*t104 - t98*t107;
    const double t109 = t86*t103 - t87*t108 - t95*t107;
    const double t110 = t77*t102 - t78*t109 - t84*t108 - t93*t107;
    const double t111 = t66*t101 - t73*t110 - t75*t109 - t82*t108 - t91*t107;
    const double o0 = u[0] + x[1]*t110 + x[4]*t107 - x[2]*t111 - x[5]*t108;
    const double t112 = t47*t100 - t48*t111 - t71*t110 - t80*t108 - t89*t107;
    const double o1 = u[1] + x[2]*t112 + x[5]*t109 - x[0]*t110 - x[3]*t107;
    const double o2 = u[2] + x[0]*t111 + x[3]*t108 - x[1]*t112 - x[4]*t109;
    const double o3 = u[3] + t110*x[4] - t111*x[5];
    const double o4 = u[4] + t112*x[5] - t110*x[3];
    const double o5 = u[5] + t111*x[3] - t112*x[4];
    const double t113 = t2*t112 + t25*t111 + t50*t110;
    const double t114 = -t112*(t12 + t13) - t111*(t29 + t30) - t110*(t54 + t55);
    const double o6 = u[6] + pd[29]*t113*(t31*t111 + t56*t110 + t14*t112) + pd[84]*t114*t113 + pd[85]*t114*(pd[83] + t113);
    const double t115 = t5*t112 + t26*t111 + t51*t110;
    const double t116 = -t112*(t15 + t16) - t111*(t32 + t33) - t110*(t57 + t58);
    const double o7 = u[7] + pd[30]*t115*(t17*t112 + t34*t111 + t59*t110) + pd[87]*t116*t115 + pd[88]*t116*(pd[86] + t115);
    const double t117 = t8*t112 + t27*t111 + t52*t110;
    const double t118 = -t112*(t18 + t19) - t111*(t35 + t36) - t110*(t60 + t61);
    const double o8 = u[8] + pd[31]*t117*(t20*t112 + t37*t111 + t62*t110) + pd[90]*t118*t117 + pd[91]*t118*(pd[89] + t117);
    const double t119 = t11*t112 + t28*t111 + t53*t110;
    const double t120 = -t112*(t21 + t22) - t111*(t38 + t39) - t110*(t63 + t64);
    const double o9 = u[9] + pd[32]*t119*(t40*t111 + t23*t112 + t65*t110) + pd[93]*t120*t119 + pd[94]*t120*(pd[92] + t119);
    const double t121 = pd[82]*x[6] - pd[51]*t112 - pd[63]*t111 - pd[75]*t110;
    const double o10 = t121;
    const double t122 = pd[81]*x[7] - pd[52]*t112 - pd[64]*t111 - pd[76]*t110;
    const double o11 = t122;
    const double t123 = pd[80]*x[8] - pd[53]*t112 - pd[65]*t111 - pd[77]*t110;
    const double o12 = t123;
    const double t124 = pd[79]*x[9] - pd[54]*t112 - pd[66]*t111 - pd[78]*t110;
    const double o13 = t124;
    const double o14 = (1.0/2.0)*(-t112*x[15] - t111*x[16] - t110*x[17]);
    const double o15 = (1.0/2.0)*(t112*x[14] + t110*x[16] - t111*x[17]);
    const double o16 = (1.0/2.0)*(t112*x[17] + t111*x[14] - t110*x[15]);
    const double o17 = (1.0/2.0)*(t111*x[15] + t110*x[14] - t112*x[16]);
    if (chk && !((((((o0*0.0 + o1*0.0) + (o2*0.0 + o3*0.0)) + ((o4*0.0 + o5*0.0) + (o6*0.0 + o7*0.0))) + (((o8*0.0 + o9*0.0) + (o10*0.0 + o11*0.0)) + ((o12*0.0 + o13*0.0) + (o14*0.0 + o15*0.0)))) + (o16*0.0 + o17*0.0)) == 0.0)) return 3;
    xdot[0] = o0;
    xdot[1] = o1;
    xdot[2] = o2;
    xdot[3] = o3;
    xdot[4] = o4;
    xdot[5] = o5;
    xdot[6] = o6;
    xdot[7] = o7;
    xdot[8] = o8;
    xdot[9] = o9;
    xdot[10] = o10;
    xdot[11] = o11;
    xdot[12] = o12;
    xdot[13] = o13;
    xdot[14] = o14;
    xdot[15] = o15;
    xdot[16] = o16;
    xdot[17] = o17;
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as pyramid4_rhs_core_ */
static int pyramid4_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    const double t0 = cos(x[10]);
    const double t1 = sin(x[10]);
    const double t2 = pd[0]*t0 - pd[1]*t1;
    const double t3 = cos(x[11]);
    const double t4 = sin(x[11]);
    const double t5 = pd[2]*t3 - pd[3]*t4;
    const double t6 = cos(x[12]);
    const double t7 = sin(x[12]);
    const double t8 = pd[4]*t6 - pd[5]*t7;
    const double t9 = cos(x[13]);
    const double t10 = sin(x[13]);
    const double t11 = pd[6]*t9 - pd[7]*t10;
    const double t12 = pd[0]*t1 + pd[1]*t0;
    const double t13 = pd[2]*t4 + pd[3]*t3;
    const double t14 = pd[4]*t7 + pd[5]*t6;
    const double t15 = pd[6]*t10 + pd[7]*t9;
    const double t16 = pd[24] + pd[25]*(t2*t2) + pd[26]*(t5*t5) + pd[27]*(t8*t8) + pd[28]*(t11*t11) + pd[29]*(t12*t12) + pd[30]*(t13*t13) + pd[31]*(t14*t14) + pd[32]*(t15*t15);
    if (!(t16 > 0.0) || !isfinite(t16)) return 2;
    const double t17 = pd[8]*t0 - pd[9]*t1;
    const double t18 = pd[10]*t3 - pd[11]*t4;
    const double t19 = pd[12]*t6 - pd[13]*t7;
    const double t20 = pd[14]*t9 - pd[15]*t10;
    const double t21 = pd[8]*t1 + pd[9]*t0;
    const double t22 = pd[10]*t4 + pd[11]*t3;
    const double t23 = pd[12]*t7 + pd[13]*t6;
    const double t24 = pd[14]*t10 + pd[15]*t9;
    const double t25 = pd[30]*t13;
    const double t26 = pd[32]*t24;
    const double t27 = pd[27]*t8;
    const double t28 = pd[26]*t5;
    const double t29 = pd[25]*t2;
    const double t30 = pd[29]*t21;
    const double t31 = pd[33] + t22*t25 + t15*t26 + t19*t27 + t18*t28 + t17*t29 + t30*t12 + pd[28]*t20*t11 + pd[31]*t23*t14;
    const double t32 = 1.0/t16;
    const double t33 = t31*t32;
    const double t34 = pd[37] + pd[25]*(t17*t17) + pd[26]*(t18*t18) + pd[27]*(t19*t19) + pd[28]*(t20*t20) + pd[29]*(t21*t21) + pd[30]*(t22*t22) + pd[31]*(t23*t23) + pd[32]*(t24*t24) - t31*t33;
    if (!(t34 > 0.0) || !isfinite(t34)) return 2;
    const double t35 = pd[16]*t0 - pd[17]*t1;
    const double t36 = pd[18]*t3 - pd[19]*t4;
    const double t37 = pd[20]*t6 - pd[21]*t7;
    const double t38 = pd[22]*t9 - pd[23]*t10;
    const double t39 = pd[16]*t1 + pd[17]*t0;
    const double t40 = pd[18]*t4 + pd[19]*t3;
    const double t41 = pd[20]*t7 + pd[21]*t6;
    const double t42 = pd[22]*t10 + pd[23]*t9;
    const double t43 = 1.0/t34;
    const double t44 = pd[31]*t41;
    const double t45 = pd[28]*t38;
    const double t46 = pd[34] + t25*t40 + t27*t37 + t28*t36 + t29*t35 + t44*t14 + t45*t11 + pd[29]*t39*t12 + pd[32]*t15*t42;
    const double t47 = t46*t32;
    const double t48 = pd[38] + t23*t44 + t20*t45 + t26*t42 + t30*t39 - t31*t47 + pd[25]*t17*t35 + pd[26]*t18*t36 + pd[27]*t19*t37 + pd[30]*t22*t40;
    const double t49 = t43*t48;
    const double t50 = pd[41] + pd[25]*(t35*t35) + pd[26]*(t36*t36) + pd[27]*(t37*t37) + pd[28]*(t38*t38) + pd[29]*(t39*t39) + pd[30]*(t40*t40) + pd[31]*(t41*t41) + pd[32]*(t42*t42) - t49*t48 - t46*t47;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = pd[40]*t43;
    const double t52 = -pd[36] - t51*t48;
    const double t53 = 1.0/t50;
    const double t54 = t52*t53;
    const double t55 = pd[42] - pd[40]*t51 - t52*t54;
    if (!(t55 > 0.0) || !isfinite(t55)) return 2;
    const double t56 = pd[35]*t32;
    const double t57 = -t31*t56;
    const double t58 = t57*t43;
    const double t59 = pd[39] - t58*t48 - t46*t56;
    const double t60 = t59*t53;
    const double t61 = -pd[40]*t58 - t52*t60;
    const double t62 = 1.0/t55;
    const double t63 = t61*t62;
    const double t64 = pd[42] - pd[35]*t56 - t57*t58 - t59*t60 - t61*t63;
    if (!(t64 > 0.0) || !isfinite(t64)) return 2;
    const double t65 = pd[36]*t32;
    const double t66 = -pd[39] - t31*t65;
    const double t67 = t66*t43;
    const double t68 = -t67*t48 - t46*t65;
    const double t69 = t68*t53;
    const double t70 = -pd[40]*t67 - t52*t69;
    const double t71 = t70*t62;
    const double t72 = -pd[35]*t65 - t57*t67 - t59*t69 - t61*t71;
    const double t73 = 1.0/t64;
    const double t74 = t72*t73;
    const double t75 = pd[42] - pd[36]*t65 - t66*t67 - t68*t69 - t70*t71 - t72*t74;
    if (!(t75 > 0.0) || !isfinite(t75)) return 2;
    const double t76 = x[0] + pd[44]*t1 + pd[46]*t4 + pd[48]*t7 + pd[50]*t10 - pd[43]*t0 - pd[45]*t3 - pd[47]*t6 - pd[49]*t9 - pd[51]*x[6] - pd[52]*x[7] - pd[53]*x[8] - pd[54]*x[9];
    const double t77 = x[1] + pd[56]*t1 + pd[58]*t4 + pd[60]*t7 + pd[62]*t10 - pd[55]*t0 - pd[57]*t3 - pd[59]*t6 - pd[61]*t9 - pd[63]*x[6] - pd[64]*x[7] - pd[65]*x[8] - pd[66]*x[9] - t76*t33;
    const double t78 = x[2] + pd[68]*t1 + pd[70]*t4 + pd[72]*t7 + pd[74]*t10 - pd[67]*t0 - pd[69]*t3 - pd[71]*t6 - pd[73]*t9 - pd[75]*x[6] - pd[76]*x[7] - pd[77]*x[8] - pd[78]*x[9] - t49*t77 - t76*t47;
    const double t79 = x[3] - t51*t77 - t54*t78;
    const double t80 = x[4] - t58*t77 - t60*t78 - t63*t79 - t76*t56;
    const double t81 = 1.0/t75;
    const double t82 = x[5] - t67*t77 - t69*t78 - t71*t79 - t74*t80 - t76*t65;
    const double t83 = t81*t82;
    const double t84 = t73*t80 - t74*t83;
    const double t85 = t62*t79 - t63*t84 - t71*t83;
    const double t86 = t53*t78 - t54*t85 - t60*t84 - t69*t83;
    const double t87 = t43*t77 - t49*t86 - t51*t85 - t58*t84 - t67*t83;
    const double t88 = t32*t76 - t33*t87 - t47*t86 - t56*t84 - t65*t83;
    const double o0 = t88;
    const double o1 = t87;
    const double o2 = t86;
    const double o3 = t85;
    const double o4 = t84;
    const double o5 = t83;
    const double t89 = pd[82]*x[6] - pd[51]*t88 - pd[63]*t87 - pd[75]*t86;
    const double o6 = t89;
    const double t90 = pd[81]*x[7] - pd[52]*t88 - pd[64]*t87 - pd[76]*t86;
    const double o7 = t90;
    const double t91 = pd[80]*x[8] - pd[53]*t88 - pd[65]*t87 - pd[77]*t86;
    const double o8 = t91;
    const double t92 = pd[79]*x[9] - pd[54]*t88 - pd[66]*t87 - pd[78]*t86;
    const double o9 = t92;
    if (chk && !(((((o0*0.0 + o1*0.0) + (o2*0.0 + o3*0.0)) + ((o4*0.0 + o5*0.0) + (o6*0.0 + o7*0.0))) + (o8*0.0 + o9*0.0)) == 0.0)) return 3;
    vbar[0] = o0;
    vbar[1] = o1;
    vbar[2] = o2;
    vbar[3] = o3;
    vbar[4] = o4;
    vbar[5] = o5;
    vbar[6] = o6;
    vbar[7] = o7;
    vbar[8] = o8;
    vbar[9] = o9;
    return 0;
}

/* xdot from (x, u, p) directly, for pyramid4_rhs: the same equations, normal form and
 * factorization as pyramid4_rhs_core_, but nothing hoisted into pd (when the parameter-only
 * work is redone on every call this is the cheaper form).  0 ok, 2 a pivot <= 0 or non-finite */
static int pyramid4_rhs_direct_(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot)
{
    const double t0 = p[19] + p[17];
    if (!(t0 > 0.0) || !isfinite(t0)) return 2;
    const double t1 = p[31] + p[29];
    if (!(t1 > 0.0) || !isfinite(t1)) return 2;
    const double t2 = p[43] + p[41];
    if (!(t2 > 0.0) || !isfinite(t2)) return 2;
    const double t3 = p[55] + p[53];
    if (!(t3 > 0.0) || !isfinite(t3)) return 2;
    const double t4 = p[39]*p[35] - p[38]*p[36];
    const double t5 = cos(x[12]);
    const double t6 = t4*t5;
    const double t7 = sin(x[12]);
    const double t8 = t7*p[34];
    const double t9 = t6 + t8;
    const double t10 = (t9*t9);
    const double t11 = (p[37]*p[37]);
    const double t12 = p[51]*p[47] - p[50]*p[48];
    const double t13 = cos(x[13]);
    const double t14 = t12*t13;
    const double t15 = sin(x[13]);
    const double t16 = t15*p[46];
    const double t17 = t14 + t16;
    const double t18 = (t17*t17);
    const double t19 = p[27]*p[23] - p[26]*p[24];
    const double t20 = cos(x[11]);
    const double t21 = t19*t20;
    const double t22 = sin(x[11]);
    const double t23 = t22*p[22];
    const double t24 = t21 + t23;
    const double t25 = (t24*t24);
    const double t26 = p[15]*p[11] - p[14]*p[12];
    const double t27 = cos(x[10]);
    const double t28 = t26*t27;
    const double t29 = sin(x[10]);
    const double t30 = t29*p[10];
    const double t31 = t28 + t30;
    const double t32 = (t31*t31);
    const double t33 = (p[13]*p[13]);
    const double t34 = (p[49]*p[49]);
    const double t35 = t5*p[34] - t4*t7;
    const double t36 = (t35*t35);
    const double t37 = t27*p[10] - t26*t29;
    const double t38 = (t37*t37);
    const double t39 = t13*p[46] - t12*t15;
    const double t40 = (t39*t39);
    const double t41 = (p[25]*p[25]);
    const double t42 = t20*p[22] - t19*t22;
    const double t43 = (t42*t42);
    const double t44 = p[19]*p[13];
    const double t45 = t44 + p[17]*p[13];
    const double t46 = 1.0/t0;
    const double t47 = t45*t46;
    const double t48 = 1.0/t1;
    const double t49 = p[29]*p[25];
    const double t50 = t49 + p[31]*p[25];
    const double t51 = t48*t50;
    const double t52 = p[43]*p[37] + p[41]*p[37];
    const double t53 = 1.0/t2;
    const double t54 = t52*t53;
    const double t55 = p[53]*p[49];
    const double t56 = t55 + p[55]*p[49];
    const double t57 = 1.0/t3;
    const double t58 = t56*t57;
    const double t59 = p[4] + t10*p[44] + t10*p[41] + t11*p[43] + t11*p[41] + t18*p[56] + t18*p[53] + t25*p[32] + t25*p[29] + t32*p[20] + t32*p[17] + t33*p[19] + t33*p[17] + t34*p[55] + t34*p[53] + t36*p[42] + t36*p[40] + t38*p[18] + t38*p[16] + t40*p[54] + t40*p[52] + t41*p[31] + t41*p[29] + t43*p[30] + t43*p[28] - t45*t47 - t51*t50 - t52*t54 - t56*t58;
    if (!(t59 > 0.0) || !isfinite(t59)) return 2;
    const double t60 = p[49]*p[48] - p[51]*p[46];
    const double t61 = t13*p[47] - t15*t60;
    const double t62 = (t61*t61);
    const double t63 = (p[50]*p[50]);
    const double t64 = t13*t60;
    const double t65 = t15*p[47];
    const double t66 = t64 + t65;
    const double t67 = (t66*t66);
    const double t68 = p[25]*p[24] - p[27]*p[22];
    const double t69 = t20*p[23] - t22*t68;
    const double t70 = (t69*t69);
    const double t71 = p[37]*p[36] - p[39]*p[34];
    const double t72 = t5*p[35] - t7*t71;
    const double t73 = (t72*t72);
    const double t74 = (p[38]*p[38]);
    const double t75 = (p[26]*p[26]);
    const double t76 = (p[14]*p[14]);
    const double t77 = p[13]*p[12] - p[15]*p[10];
    const double t78 = t27*t77;
    const double t79 = t29*p[11];
    const double t80 = t78 + t79;
    const double t81 = (t80*t80);
    const double t82 = t20*t68;
    const double t83 = t22*p[23];
    const double t84 = t82 + t83;
    const double t85 = (t84*t84);
    const double t86 = t27*p[11] - t29*t77;
    const double t87 = (t86*t86);
    const double t88 = t5*t71;
    const double t89 = t7*p[35];
    const double t90 = t88 + t89;
    const double t91 = (t90*t90);
    const double t92 = p[29]*p[26];
    const double t93 = p[31]*p[26];
    const double t94 = t92 + t93;
    const double t95 = t94*t48;
    const double t96 = p[41]*p[38];
    const double t97 = p[43]*p[38];
    const double t98 = t96 + t97;
    const double t99 = t98*t53;
    const double t100 = p[17]*p[14];
    const double t101 = p[19]*p[14];
    const double t102 = t100 + t101;
    const double t103 = t102*t46;
    const double t104 = p[53]*p[50];
    const double t105 = p[55]*p[50];
    const double t106 = t104 + t105;
    const double t107 = t106*t57;
    const double t108 = t61*p[52];
    const double t109 = t9*t90;
    const double t110 = t24*t84;
    const double t111 = t17*t66;
    const double t112 = t31*p[17];
    const double t113 = t31*p[20];
    const double t114 = t35*p[40];
    const double t115 = t42*t69;
    const double t116 = t37*t86;
    const double t117 = p[5] + t100*p[13] + t104*p[49] + t105*p[49] + t101*p[13] + t92*p[25] + t39*t108 + t93*p[25] + t109*p[44] + t109*p[41] + t110*p[32] + t110*p[29] + t111*p[56] + t111*p[53] + t80*t112 + t80*t113 + t72*t114 + t96*p[37] + t115*p[30] + t115*p[28] + t116*p[18] + t116*p[16] + t97*p[37] - t45*t103 - t95*t50 - t52*t99 - t56*t107 + t35*t72*p[42] + t39*t61*p[54];
    const double t118 = 1.0/t59;
    const double t119 = t117*t118;
    const double t120 = p[7] + t62*p[54] + t62*p[52] + t63*p[55] + t63*p[53] + t67*p[56] + t67*p[53] + t70*p[30] + t70*p[28] + t73*p[42] + t73*p[40] + t74*p[43] + t74*p[41] + t75*p[31] + t75*p[29] + t76*p[19] + t76*p[17] + t81*p[20] + t81*p[17] + t85*p[32] + t85*p[29] + t87*p[18] + t87*p[16] + t91*p[44] + t91*p[41] - t94*t95 - t98*t99 - t102*t103 - t106*t107 - t117*t119;
    if (!(t120 > 0.0) || !isfinite(t120)) return 2;
    const double t121 = p[26]*p[22] - p[25]*p[23];
    const double t122 = t20*p[24] - t22*t121;
    const double t123 = (t122*t122);
    const double t124 = (p[39]*p[39]);
    const double t125 = p[38]*p[34] - p[37]*p[35];
    const double t126 = t5*p[36] - t125*t7;
    const double t127 = (t126*t126);
    const double t128 = p[50]*p[46] - p[49]*p[47];
    const double t129 = t13*p[48] - t15*t128;
    const double t130 = (t129*t129);
    const double t131 = p[14]*p[10] - p[13]*p[11];
    const double t132 = t27*p[12] - t29*t131;
    const double t133 = (t132*t132);
    const double t134 = (p[27]*p[27]);
    const double t135 = (p[15]*p[15]);
    const double t136 = t27*t131;
    const double t137 = t29*p[12];
    const double t138 = t136 + t137;
    const double t139 = (t138*t138);
    const double t140 = (p[51]*p[51]);
    const double t141 = t20*t121;
    const double t142 = t22*p[24];
    const double t143 = t141 + t142;
    const double t144 = (t143*t143);
    const double t145 = t125*t5;
    const double t146 = t7*p[36];
    const double t147 = t145 + t146;
    const double t148 = (t147*t147);
    const double t149 = t13*t128;
    const double t150 = t15*p[48];
    const double t151 = t149 + t150;
    const double t152 = (t151*t151);
    const double t153 = p[31]*p[27];
    const double t154 = t153 + p[29]*p[27];
    const double t155 = t154*t48;
    const double t156 = p[41]*p[39];
    const double t157 = p[43]*p[39];
    const double t158 = t156 + t157;
    const double t159 = t158*t53;
    const double t160 = p[55]*p[51];
    const double t161 = t160 + p[53]*p[51];
    const double t162 = t161*t57;
    const double t163 = p[17]*p[15];
    const double t164 = t163 + p[19]*p[15];
    const double t165 = t164*t46;
    const double t166 = t39*t129;
    const double t167 = t126*p[40];
    const double t168 = t122*t42;
    const double t169 = t132*t37;
    const double t170 = t147*t9;
    const double t171 = t126*p[42];
    const double t172 = t17*t151;
    const double t173 = t24*t143;
    const double t174 = p[6] + t44*p[15] + t156*p[37] + t166*p[54] + t166*p[52] + t167*t35 + t168*p[30] + t168*p[28] + t169*p[18] + t169*p[16] + t157*p[37] + t170*p[44] + t170*p[41] + t171*t35 + t55*p[51] + t160*p[49] + t163*p[13] + t49*p[27] + t153*p[25] + t112*t138 + t113*t138 + t172*p[56] + t172*p[53] + t173*p[32] + t173*p[29] - t45*t165 - t155*t50 - t52*t159 - t56*t162;
    const double t175 = t174*t118;
    const double t176 = t66*t151;
    const double t177 = t84*t143;
    const double t178 = t147*t90;
    const double t179 = t132*t86;
    const double t180 = t61*t129;
    const double t181 = t122*t69;
    const double t182 = t80*t138;
    const double t183 = p[8] + t156*p[38] + t167*t72 + t157*p[38] + t171*t72 + t176*p[56] + t176*p[53] + t177*p[32] + t177*p[29] + t178*p[44] + t178*p[41] + t179*p[18] + t179*p[16] + t180*p[54] + t180*p[52] + t104*p[51] + t181*p[30] + t181*p[28] + t182*p[20] + t182*p[17] + t160*p[50] + t101*p[15] + t163*p[14] + t92*p[27] + t153*p[26] - t94*t155 - t98*t159 - t102*t165 - t106*t162 - t117*t175;
    const double t184 = 1.0/t120;
    const double t185 = t183*t184;
    const double t186 = p[9] + t123*p[30] + t123*p[28] + t124*p[43] + t124*p[41] + t127*p[42] + t127*p[40] + t130*p[54] + t130*p[52] + t133*p[18] + t133*p[16] + t134*p[31] + t134*p[29] + t135*p[19] + t135*p[17] + t139*p[20] + t139*p[17] + t140*p[55] + t140*p[53] + t144*p[32] + t144*p[29] + t148*p[44] + t148*p[41] + t152*p[56] + t152*p[53] - t154*t155 - t158*t159 - t161*t162 - t164*t165 - t174*t175 - t183*t185;
    if (!(t186 > 0.0) || !isfinite(t186)) return 2;
    const double t187 = t184*p[3];
    const double t188 = -p[2] - t183*t187;
    const double t189 = 1.0/t186;
    const double t190 = t188*t189;
    const double t191 = p[0] - t187*p[3] - t188*t190;
    if (!(t191 > 0.0) || !isfinite(t191)) return 2;
    const double t192 = -p[3];
    const double t193 = t192*t118;
    const double t194 = -t117*t193;
    const double t195 = t194*t184;
    const double t196 = p[1] - t174*t193 - t183*t195;
    const double t197 = t196*t189;
    const double t198 = -t195*p[3] - t188*t197;
    const double t199 = 1.0/t191;
    const double t200 = t198*t199;
    const double t201 = p[0] - t192*t193 - t194*t195 - t196*t197 - t198*t200;
    if (!(t201 > 0.0) || !isfinite(t201)) return 2;
    const double t202 = t118*p[2];
    const double t203 = -p[1] - t117*t202;
    const double t204 = t203*t184;
    const double t205 = -t174*t202 - t183*t204;
    const double t206 = t205*t189;
    const double t207 = -t204*p[3] - t188*t206;
    const double t208 = t207*t199;
    const double t209 = -t192*t202 - t194*t204 - t196*t206 - t198*t208;
    const double t210 = 1.0/t201;
    const double t211 = t209*t210;
    const double t212 = p[0] - t202*p[2] - t203*t204 - t205*t206 - t207*t208 - t209*t211;
    if (!(t212 > 0.0) || !isfinite(t212)) return 2;
    const double t213 = p[28]*p[33];
    const double t214 = p[16]*p[21];
    const double t215 = p[52]*p[57];
    const double t216 = x[0] - t213*t42 - t214*t37 - t215*t39 - t114*p[45] - t51*x[7] - t54*x[8] - t58*x[9] - t47*x[6];
    const double t217 = x[1] - t213*t69 - t214*t86 - t108*p[57] - t95*x[7] - t99*x[8] - t107*x[9] - t119*t216 - t103*x[6] - t72*p[40]*p[45];
    const double t218 = x[2] - t167*p[45] - t122*t213 - t132*t214 - t215*t129 - t155*x[7] - t159*x[8] - t162*x[9] - t175*t216 - t185*t217 - t165*x[6];
    const double t219 = x[3] - t187*t217 - t190*t218;
    const double t220 = x[4] - t193*t216 - t195*t217 - t197*t218 - t200*t219;
    const double t221 = 1.0/t212;
    const double t222 = x[5] - t202*t216 - t204*t217 - t206*t218 - t208*t219 - t211*t220;
    const double t223 = t221*t222;
    const double t224 = t210*t220 - t211*t223;
    const double t225 = t199*t219 - t200*t224 - t208*t223;
    const double t226 = t189*t218 - t190*t225 - t197*t224 - t206*t223;
    const double t227 = t184*t217 - t185*t226 - t187*t225 - t195*t224 - t204*t223;
    const double o0 = u[0] + x[1]*t226 + x[4]*t223 - x[2]*t227 - x[5]*t224;
    const double t228 = t118*t216 - t119*t227 - t175*t226 - t193*t224 - t202*t223;
    const double o1 = u[1] + x[2]*t228 + x[5]*t225 - x[0]*t226 - x[3]*t223;
    const double o2 = u[2] + x[0]*t227 + x[3]*t224 - x[1]*t228 - x[4]*t225;
    const double o3 = u[3] + t226*x[4] - t227*x[5];
    const double o4 = u[4] + t228*x[5] - t226*x[3];
    const double o5 = u[5] + t227*x[3] - t228*x[4];
    const double t229 = t132*t226 + t37*t228 + t86*t227;
    const double t230 = t229*(t31*t228 + t80*t227 + t138*t226);
    const double t231 = -t228*(t28 + t30) - t227*(t78 + t79) - t226*(t136 + t137);
    const double o6 = u[6] + t230*p[20] + t230*p[17] + t229*t231*p[18] + t231*p[16]*(t229 + p[21]);
    const double t232 = t122*t226 + t42*t228 + t69*t227;
    const double t233 = t232*(t24*t228 + t84*t227 + t143*t226);
    const double t234 = -t228*(t21 + t23) - t227*(t82 + t83) - t226*(t141 + t142);
    const double o7 = u[7] + t233*p[32] + t233*p[29] + t232*t234*p[30] + t234*p[28]*(t232 + p[33]);
    const double t235 = t126*t226 + t35*t228 + t72*t227;
    const double t236 = t235*(t147*t226 + t9*t228 + t90*t227);
    const double t237 = -t228*(t6 + t8) - t227*(t88 + t89) - t226*(t145 + t146);
    const double o8 = u[8] + t236*p[44] + t236*p[41] + t235*t237*p[42] + t237*p[40]*(t235 + p[45]);
    const double t238 = t39*t228 + t61*t227 + t129*t226;
    const double t239 = t238*(t17*t228 + t66*t227 + t151*t226);
    const double t240 = -t228*(t14 + t16) - t227*(t64 + t65) - t226*(t149 + t150);
    const double o9 = u[9] + t239*p[56] + t239*p[53] + t238*t240*p[54] + t240*p[52]*(t238 + p[57]);
    const double t241 = t46*x[6] - t47*t228 - t103*t227 - t165*t226;
    const double o10 = t241;
    const double t242 = t48*x[7] - t51*t228 - t95*t227 - t155*t226;
    const double o11 = t242;
    const double t243 = t53*x[8] - t54*t228 - t99*t227 - t159*t226;
    const double o12 = t243;
    const double t244 = t57*x[9] - t58*t228 - t107*t227 - t162*t226;
    const double o13 = t244;
    const double o14 = (1.0/2.0)*(-t228*x[15] - t227*x[16] - t226*x[17]);
    const double o15 = (1.0/2.0)*(t228*x[14] + t226*x[16] - t227*x[17]);
    const double o16 = (1.0/2.0)*(t228*x[17] + t227*x[14] - t226*x[15]);
    const double o17 = (1.0/2.0)*(t227*x[15] + t226*x[14] - t228*x[16]);
    xdot[0] = o0;
    xdot[1] = o1;
    xdot[2] = o2;
    xdot[3] = o3;
    xdot[4] = o4;
    xdot[5] = o5;
    xdot[6] = o6;
    xdot[7] = o7;
    xdot[8] = o8;
    xdot[9] = o9;
    xdot[10] = o10;
    xdot[11] = o11;
    xdot[12] = o12;
    xdot[13] = o13;
    xdot[14] = o14;
    xdot[15] = o15;
    xdot[16] = o16;
    xdot[17] = o17;
    return 0;
}

/* Phi's stored entries (packed, elimination order) from (x, p), for pyramid4_phi */
static void pyramid4_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L)
{
    const double a0 = p[17]*p[13];
    const double a1 = p[17]*p[14];
    const double a2 = p[19]*p[14];
    const double a3 = p[19]*p[15];
    const double a4 = p[29]*p[26];
    const double a5 = p[31]*p[26];
    const double a6 = p[29]*p[27];
    const double a7 = p[31]*p[27];
    const double a8 = p[41]*p[37];
    const double a9 = p[43]*p[37];
    const double a10 = p[41]*p[38];
    const double a11 = p[43]*p[38];
    const double a12 = p[53]*p[49];
    const double a13 = p[55]*p[50];
    const double a14 = p[53]*p[51];
    const double a15 = p[55]*p[51];
    const double a16 = p[51]*p[47] - p[50]*p[48];
    const double a17 = cos(x[13]);
    const double a18 = sin(x[13]);
    const double a19 = a16*a17 + a18*p[46];
    const double a20 = (a19*a19);
    const double a21 = (p[37]*p[37]);
    const double a22 = p[39]*p[35] - p[38]*p[36];
    const double a23 = cos(x[12]);
    const double a24 = sin(x[12]);
    const double a25 = a22*a23 + a24*p[34];
    const double a26 = (a25*a25);
    const double a27 = p[27]*p[23] - p[26]*p[24];
    const double a28 = cos(x[11]);
    const double a29 = sin(x[11]);
    const double a30 = a27*a28 + a29*p[22];
    const double a31 = (a30*a30);
    const double a32 = p[15]*p[11] - p[14]*p[12];
    const double a33 = cos(x[10]);
    const double a34 = sin(x[10]);
    const double a35 = a32*a33 + a34*p[10];
    const double a36 = (a35*a35);
    const double a37 = (p[25]*p[25]);
    const double a38 = (p[13]*p[13]);
    const double a39 = a17*p[46] - a16*a18;
    const double a40 = (a39*a39);
    const double a41 = (p[49]*p[49]);
    const double a42 = a33*p[10] - a32*a34;
    const double a43 = (a42*a42);
    const double a44 = a23*p[34] - a22*a24;
    const double a45 = (a44*a44);
    const double a46 = a28*p[22] - a27*a29;
    const double a47 = (a46*a46);
    const double a48 = p[49]*p[48] - p[51]*p[46];
    const double a49 = a17*a48 + a18*p[47];
    const double a50 = a19*a49;
    const double a51 = p[13]*p[12] - p[15]*p[10];
    const double a52 = a33*a51 + a34*p[11];
    const double a53 = a35*a52;
    const double a54 = p[37]*p[36] - p[39]*p[34];
    const double a55 = a23*a54 + a24*p[35];
    const double a56 = a25*a55;
    const double a57 = p[25]*p[24] - p[27]*p[22];
    const double a58 = a28*a57 + a29*p[23];
    const double a59 = a58*p[32];
    const double a60 = a28*p[23] - a29*a57;
    const double a61 = a60*p[28];
    const double a62 = a33*p[11] - a34*a51;
    const double a63 = a42*a62;
    const double a64 = a58*p[29];
    const double a65 = a23*p[35] - a24*a54;
    const double a66 = a44*a65;
    const double a67 = a60*p[30];
    const double a68 = a17*p[47] - a18*a48;
    const double a69 = a39*a68;
    const double a70 = p[50]*p[46] - p[49]*p[47];
    const double a71 = a17*a70 + a18*p[48];
    const double a72 = a19*a71;
    const double a73 = p[38]*p[34] - p[37]*p[35];
    const double a74 = a23*a73 + a24*p[36];
    const double a75 = a25*a74;
    const double a76 = p[14]*p[10] - p[13]*p[11];
    const double a77 = a33*a76 + a34*p[12];
    const double a78 = a77*p[17];
    const double a79 = p[26]*p[22] - p[25]*p[23];
    const double a80 = a28*a79 + a29*p[24];
    const double a81 = a30*a80;
    const double a82 = a77*p[20];
    const double a83 = a33*p[12] - a34*a76;
    const double a84 = a42*a83;
    const double a85 = a28*p[24] - a29*a79;
    const double a86 = a46*a85;
    const double a87 = a17*p[48] - a18*a70;
    const double a88 = a39*a87;
    const double a89 = a23*p[36] - a24*a73;
    const double a90 = a44*a89;
    const double a91 = (p[50]*p[50]);
    const double a92 = (a55*a55);
    const double a93 = (p[38]*p[38]);
    const double a94 = (a58*a58);
    const double a95 = (p[26]*p[26]);
    const double a96 = (a52*a52);
    const double a97 = (p[14]*p[14]);
    const double a98 = (a49*a49);
    const double a99 = (a60*a60);
    const double a100 = (a65*a65);
    const double a101 = (a62*a62);
    const double a102 = (a68*a68);
    const double a103 = a55*a74;
    const double a104 = a49*a71;
    const double a105 = a65*a89;
    const double a106 = a68*a87;
    const double a107 = a62*a83;
    const double a108 = (p[39]*p[39]);
    const double a109 = (p[15]*p[15]);
    const double a110 = (a71*a71);
    const double a111 = (a74*a74);
    const double a112 = (a77*a77);
    const double a113 = (a83*a83);
    const double a114 = (a80*a80);
    const double a115 = (p[27]*p[27]);
    const double a116 = (p[51]*p[51]);
    const double a117 = (a85*a85);
    const double a118 = (a87*a87);
    const double a119 = (a89*a89);
    L[0] = p[19] + p[17];
    L[1] = a0 + p[19]*p[13];
    L[2] = a1 + a2;
    L[3] = a3 + p[17]*p[15];
    L[4] = p[31] + p[29];
    L[5] = p[31]*p[25] + p[29]*p[25];
    L[6] = a4 + a5;
    L[7] = a6 + a7;
    L[8] = p[43] + p[41];
    L[9] = a8 + a9;
    L[10] = a10 + a11;
    L[11] = p[43]*p[39] + p[41]*p[39];
    L[12] = p[55] + p[53];
    L[13] = a12 + p[55]*p[49];
    L[14] = a13 + p[53]*p[50];
    L[15] = a14 + a15;
    L[16] = p[4] + a20*p[56] + a20*p[53] + a21*p[43] + a21*p[41] + a26*p[44] + a26*p[41] + a31*p[32] + a31*p[29] + a36*p[20] + a36*p[17] + a37*p[31] + a37*p[29] + a38*p[19] + a38*p[17] + a40*p[54] + a40*p[52] + a41*p[55] + a41*p[53] + a43*p[18] + a43*p[16] + a45*p[42] + a45*p[40] + a47*p[30] + a47*p[28];
    L[17] = p[5] + a0*p[14] + a12*p[50] + a13*p[49] + a2*p[13] + a30*a59 + a30*a64 + a4*p[25] + a46*a61 + a46*a67 + a5*p[25] + a50*p[56] + a50*p[53] + a53*p[20] + a53*p[17] + a56*p[44] + a56*p[41] + a63*p[18] + a63*p[16] + a66*p[42] + a66*p[40] + a69*p[54] + a69*p[52] + a8*p[38] + a9*p[38];
    L[18] = p[6] + a0*p[15] + a14*p[49] + a15*p[49] + a3*p[13] + a35*a78 + a35*a82 + a6*p[25] + a7*p[25] + a72*p[56] + a72*p[53] + a75*p[44] + a75*p[41] + a8*p[39] + a81*p[32] + a81*p[29] + a84*p[18] + a84*p[16] + a86*p[30] + a86*p[28] + a88*p[54] + a88*p[52] + a9*p[39] + a90*p[42] + a90*p[40];
    L[19] = -p[3];
    L[20] = p[2];
    L[21] = p[7] + a100*p[42] + a100*p[40] + a101*p[18] + a101*p[16] + a102*p[54] + a102*p[52] + a91*p[55] + a91*p[53] + a92*p[44] + a92*p[41] + a93*p[43] + a93*p[41] + a94*p[32] + a94*p[29] + a95*p[31] + a95*p[29] + a96*p[20] + a96*p[17] + a97*p[19] + a97*p[17] + a98*p[56] + a98*p[53] + a99*p[30] + a99*p[28];
    L[22] = p[8] + a1*p[15] + a10*p[39] + a103*p[44] + a103*p[41] + a104*p[56] + a104*p[53] + a105*p[42] + a105*p[40] + a106*p[54] + a106*p[52] + a107*p[18] + a107*p[16] + a11*p[39] + a14*p[50] + a15*p[50] + a3*p[14] + a4*p[27] + a52*a78 + a52*a82 + a59*a80 + a61*a85 + a64*a80 + a67*a85 + a7*p[26];
    L[23] = p[3];
    L[24] = 0;
    L[25] = -p[1];
    L[26] = p[9] + a108*p[43] + a108*p[41] + a109*p[19] + a109*p[17] + a110*p[56] + a110*p[53] + a111*p[44] + a111*p[41] + a112*p[20] + a112*p[17] + a113*p[18] + a113*p[16] + a114*p[32] + a114*p[29] + a115*p[31] + a115*p[29] + a116*p[55] + a116*p[53] + a117*p[30] + a117*p[28] + a118*p[54] + a118*p[52] + a119*p[42] + a119*p[40];
    L[27] = -p[2];
    L[28] = p[1];
    L[29] = 0;
    L[30] = p[0];
    L[31] = 0;
    L[32] = 0;
    L[33] = p[0];
    L[34] = 0;
    L[35] = p[0];
}

/* 1 if pd carries this file's ABI hash (written by its pyramid4_prepare) */
static int pyramid4_abi_ok_(const double *restrict pd)
{
    return pd[PYRAMID4_NPD - 2] == (double)PYRAMID4_ABI_HASH_HI && pd[PYRAMID4_NPD - 1] == (double)PYRAMID4_ABI_HASH_LO;
}

int pyramid4_prepare(const double *restrict p, double *restrict pd)
{
    int i, rc;
    if (!pyramid4_finite_(p, PYRAMID4_NP)) {
        for (i = 0; i < PYRAMID4_NPD - 2; ++i) pd[i] = NAN;
        rc = 1;
    } else {
        rc = pyramid4_prepare_(p, pd);
        if (rc)     /* the prepared functions then return 2 as well */
            for (i = 0; i < PYRAMID4_NPD - 2; ++i) pd[i] = 0.0;   /* 1/d = 0: not > 0 */
    }
    /* the ABI hash, always: a failed prepare's pd still gives its own code, not PYRAMID4_ERR_ABI */
    pd[PYRAMID4_NPD - 2] = (double)PYRAMID4_ABI_HASH_HI;
    pd[PYRAMID4_NPD - 1] = (double)PYRAMID4_ABI_HASH_LO;
    return rc;
}

int pyramid4_rhs_prepared(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict work)
{
    int rc;
    (void)work;
    if (!pyramid4_abi_ok_(pd)) return PYRAMID4_ERR_ABI;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU)) return 1;
    rc = pyramid4_check_pd_(pd, PYRAMID4_PD_NONE_, PYRAMID4_NPD);
    if (rc) return rc;
    rc = pyramid4_rhs_core_(x, u, pd, xdot, 1);
    if (rc == 0) return 0;
    if (!pyramid4_finite_(pd, PYRAMID4_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as pyramid4_rhs does */
    return rc == 3 ? pyramid4_rhs_core_(x, u, pd, xdot, 0) : rc;
}

int pyramid4_velocities_prepared(const double *restrict x, const double *restrict pd, double *restrict vbar, double *restrict work)
{
    int rc;
    (void)work;
    if (!pyramid4_abi_ok_(pd)) return PYRAMID4_ERR_ABI;
    if (!pyramid4_finite_(x, PYRAMID4_NX)) return 1;
    rc = pyramid4_check_pd_(pd, PYRAMID4_PD_RHS_, PYRAMID4_PD_VEL_);
    if (rc) return rc;
    rc = pyramid4_vbar_core_(x, pd, vbar, 1);
    if (rc == 0) return 0;
    if (!pyramid4_finite_(pd, PYRAMID4_NPD)) return 1;
    return rc == 3 ? pyramid4_vbar_core_(x, pd, vbar, 0) : rc;
}

int pyramid4_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    (void)work;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    return pyramid4_rhs_direct_(x, u, p, xdot);
}

int pyramid4_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    const double *L = work;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    pyramid4_phi_blocks_(x, p, work);
    /* finite x and p, a non-finite entry (overflow): an error, not a matrix of NaN/Inf */
    if (!pyramid4_finite_(L, PYRAMID4_NSLOT_)) return PYRAMID4_ERR_NONFINITE_RESULT;
    for (i = 0; i < PYRAMID4_NV * PYRAMID4_NV; ++i) Phi[i] = 0.0;
    Phi[66] = L[0];
    Phi[6] = L[1];
    Phi[60] = L[1];
    Phi[16] = L[2];
    Phi[61] = L[2];
    Phi[26] = L[3];
    Phi[62] = L[3];
    Phi[77] = L[4];
    Phi[7] = L[5];
    Phi[70] = L[5];
    Phi[17] = L[6];
    Phi[71] = L[6];
    Phi[27] = L[7];
    Phi[72] = L[7];
    Phi[88] = L[8];
    Phi[8] = L[9];
    Phi[80] = L[9];
    Phi[18] = L[10];
    Phi[81] = L[10];
    Phi[28] = L[11];
    Phi[82] = L[11];
    Phi[99] = L[12];
    Phi[9] = L[13];
    Phi[90] = L[13];
    Phi[19] = L[14];
    Phi[91] = L[14];
    Phi[29] = L[15];
    Phi[92] = L[15];
    Phi[0] = L[16];
    Phi[10] = L[17];
    Phi[1] = L[17];
    Phi[20] = L[18];
    Phi[2] = L[18];
    Phi[40] = L[19];
    Phi[4] = L[19];
    Phi[50] = L[20];
    Phi[5] = L[20];
    Phi[11] = L[21];
    Phi[21] = L[22];
    Phi[12] = L[22];
    Phi[31] = L[23];
    Phi[13] = L[23];
    Phi[51] = L[25];
    Phi[15] = L[25];
    Phi[22] = L[26];
    Phi[32] = L[27];
    Phi[23] = L[27];
    Phi[42] = L[28];
    Phi[24] = L[28];
    Phi[33] = L[30];
    Phi[44] = L[33];
    Phi[55] = L[35];
    return 0;
}

int pyramid4_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_prepare_(p, work)) return 2;
    return pyramid4_vbar_core_(x, work, vbar, 0);
}

/* stages 1 and 2 for energy, power, outputs: pd = work, vbar = work + PYRAMID4_NWORK0_ */
static int pyramid4_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    if (pyramid4_prepare_(p, work)) return 2;
    return pyramid4_vbar_core_(x, work, work + PYRAMID4_NWORK0_, 0);
}

int pyramid4_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + PYRAMID4_NWORK0_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    const double t0 = p[38]*p[34] - p[37]*p[35];
    const double t1 = sin(x[12]);
    const double t2 = cos(x[12]);
    const double t3 = p[37]*p[36] - p[39]*p[34];
    const double t4 = p[39]*p[35] - p[38]*p[36];
    const double t5 = vb[0]*(t2*p[34] - t1*t4) + vb[1]*(t2*p[35] - t1*t3) + vb[2]*(t2*p[36] - t0*t1);
    const double t6 = p[14]*p[10] - p[13]*p[11];
    const double t7 = cos(x[10]);
    const double t8 = sin(x[10]);
    const double t9 = p[13]*p[12] - p[15]*p[10];
    const double t10 = p[15]*p[11] - p[14]*p[12];
    const double t11 = (1.0/2.0)*((vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11]) + vb[2]*(t6*t7 + t8*p[12]))*(vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11]) + vb[2]*(t6*t7 + t8*p[12])));
    const double t12 = p[26]*p[22] - p[25]*p[23];
    const double t13 = sin(x[11]);
    const double t14 = cos(x[11]);
    const double t15 = p[25]*p[24] - p[27]*p[22];
    const double t16 = p[27]*p[23] - p[26]*p[24];
    const double t17 = vb[0]*(t14*p[22] - t13*t16) + vb[1]*(t14*p[23] - t13*t15) + vb[2]*(t14*p[24] - t12*t13);
    const double t18 = (1.0/2.0)*((vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t19 = vb[0]*(t7*p[10] - t10*t8) + vb[1]*(t7*p[11] - t8*t9) + vb[2]*(t7*p[12] - t6*t8);
    const double t20 = p[50]*p[46] - p[49]*p[47];
    const double t21 = sin(x[13]);
    const double t22 = cos(x[13]);
    const double t23 = p[49]*p[48] - p[51]*p[46];
    const double t24 = p[51]*p[47] - p[50]*p[48];
    const double t25 = vb[0]*(t22*p[46] - t21*t24) + vb[1]*(t22*p[47] - t21*t23) + vb[2]*(t22*p[48] - t20*t21);
    const double t26 = (1.0/2.0)*((vb[9] + p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2])*(vb[9] + p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2]));
    const double t27 = (1.0/2.0)*((vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t28 = (1.0/2.0)*((vb[0]*(t13*p[22] + t14*t16) + vb[1]*(t13*p[23] + t14*t15) + vb[2]*(t12*t14 + t13*p[24]))*(vb[0]*(t13*p[22] + t14*t16) + vb[1]*(t13*p[23] + t14*t15) + vb[2]*(t12*t14 + t13*p[24])));
    const double t29 = (1.0/2.0)*((vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t30 = (1.0/2.0)*((vb[0]*(t1*p[34] + t2*t4) + vb[1]*(t1*p[35] + t2*t3) + vb[2]*(t0*t2 + t1*p[36]))*(vb[0]*(t1*p[34] + t2*t4) + vb[1]*(t1*p[35] + t2*t3) + vb[2]*(t0*t2 + t1*p[36])));
    const double t31 = (1.0/2.0)*((vb[0]*(t21*p[46] + t22*t24) + vb[1]*(t21*p[47] + t22*t23) + vb[2]*(t20*t22 + t21*p[48]))*(vb[0]*(t21*p[46] + t22*t24) + vb[1]*(t21*p[47] + t22*t23) + vb[2]*(t20*t22 + t21*p[48])));
    TV[0] = t11*p[20] + t11*p[17] + t18*p[43] + t18*p[41] + t26*p[55] + t26*p[53] + t27*p[31] + t27*p[29] + t28*p[32] + t28*p[29] + t29*p[19] + t29*p[17] + t30*p[44] + t30*p[41] + t31*p[56] + t31*p[53] + (1.0/2.0)*p[18]*(t19*t19) + (1.0/2.0)*p[30]*(t17*t17) + (1.0/2.0)*p[42]*(t5*t5) + (1.0/2.0)*p[54]*(t25*t25) + (1.0/2.0)*p[16]*((t19 + p[21])*(t19 + p[21])) + (1.0/2.0)*p[28]*((t17 + p[33])*(t17 + p[33])) + (1.0/2.0)*p[40]*((t5 + p[45])*(t5 + p[45])) + (1.0/2.0)*p[52]*((t25 + p[57])*(t25 + p[57])) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]);
    TV[1] = 0;
    return 0;
}

int pyramid4_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + PYRAMID4_NWORK0_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    P[0] = vb[6]*u[6] + vb[7]*u[7] + vb[8]*u[8] + vb[9]*u[9] + u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2];
    return 0;
}

int pyramid4_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + PYRAMID4_NWORK0_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    const double t0 = vb[8]*(p[43] + p[41]);
    const double t1 = vb[6]*(p[19] + p[17]);
    const double t2 = vb[9]*(p[55] + p[53]);
    const double t3 = p[27]*p[23] - p[26]*p[24];
    const double t4 = sin(x[11]);
    const double t5 = cos(x[11]);
    const double t6 = t5*p[22] - t3*t4;
    const double t7 = p[28]*p[33];
    const double t8 = vb[7]*(p[31] + p[29]);
    const double t9 = p[51]*p[47] - p[50]*p[48];
    const double t10 = sin(x[13]);
    const double t11 = cos(x[13]);
    const double t12 = t11*p[46] - t10*t9;
    const double t13 = p[52]*p[57];
    const double t14 = p[39]*p[35] - p[38]*p[36];
    const double t15 = sin(x[12]);
    const double t16 = cos(x[12]);
    const double t17 = t16*p[34] - t14*t15;
    const double t18 = t17*p[40];
    const double t19 = p[15]*p[11] - p[14]*p[12];
    const double t20 = sin(x[10]);
    const double t21 = cos(x[10]);
    const double t22 = t21*p[10] - t19*t20;
    const double t23 = p[16]*p[21];
    const double t24 = p[37]*p[36] - p[39]*p[34];
    const double t25 = t16*p[35] - t15*t24;
    const double t26 = p[40]*p[45];
    const double t27 = p[49]*p[48] - p[51]*p[46];
    const double t28 = t11*p[47] - t10*t27;
    const double t29 = p[25]*p[24] - p[27]*p[22];
    const double t30 = t5*p[23] - t29*t4;
    const double t31 = t30*p[28];
    const double t32 = p[13]*p[12] - p[15]*p[10];
    const double t33 = t21*p[11] - t20*t32;
    const double t34 = p[38]*p[34] - p[37]*p[35];
    const double t35 = t16*p[36] - t15*t34;
    const double t36 = p[26]*p[22] - p[25]*p[23];
    const double t37 = t5*p[24] - t36*t4;
    const double t38 = p[50]*p[46] - p[49]*p[47];
    const double t39 = t11*p[48] - t10*t38;
    const double t40 = p[14]*p[10] - p[13]*p[11];
    const double t41 = t21*p[12] - t20*t40;
    const double t42 = (p[13]*p[13]);
    const double t43 = t19*t21 + t20*p[10];
    const double t44 = (t43*t43);
    const double t45 = t10*p[46] + t11*t9;
    const double t46 = (t45*t45);
    const double t47 = t3*t5 + t4*p[22];
    const double t48 = (t47*t47);
    const double t49 = t14*t16 + t15*p[34];
    const double t50 = (t49*t49);
    const double t51 = (p[25]*p[25]);
    const double t52 = (t22*t22);
    const double t53 = (p[37]*p[37]);
    const double t54 = (p[49]*p[49]);
    const double t55 = (t6*t6);
    const double t56 = (t17*t17);
    const double t57 = (t12*t12);
    const double t58 = t20*p[11] + t21*t32;
    const double t59 = t58*p[17];
    const double t60 = p[17]*p[13];
    const double t61 = t10*p[47] + t11*t27;
    const double t62 = t45*t61;
    const double t63 = t29*t5 + t4*p[23];
    const double t64 = t47*t63;
    const double t65 = t15*p[35] + t16*t24;
    const double t66 = t49*t65;
    const double t67 = p[25]*p[26];
    const double t68 = p[49]*p[50];
    const double t69 = p[37]*p[38];
    const double t70 = t58*p[20];
    const double t71 = t22*p[18];
    const double t72 = t30*p[30];
    const double t73 = p[19]*p[13];
    const double t74 = t17*t25;
    const double t75 = t12*t28;
    const double t76 = t22*p[16];
    const double t77 = p[49]*p[51];
    const double t78 = p[25]*p[27];
    const double t79 = t20*p[12] + t21*t40;
    const double t80 = t43*t79;
    const double t81 = t10*p[48] + t11*t38;
    const double t82 = t45*t81;
    const double t83 = t15*p[36] + t16*t34;
    const double t84 = t49*t83;
    const double t85 = p[37]*p[39];
    const double t86 = t36*t5 + t4*p[24];
    const double t87 = t47*t86;
    const double t88 = t12*t39;
    const double t89 = t37*t6;
    const double t90 = (t61*t61);
    const double t91 = (p[50]*p[50]);
    const double t92 = (t65*t65);
    const double t93 = (p[38]*p[38]);
    const double t94 = (p[26]*p[26]);
    const double t95 = (t58*t58);
    const double t96 = (p[14]*p[14]);
    const double t97 = (t63*t63);
    const double t98 = (t33*t33);
    const double t99 = (t28*t28);
    const double t100 = (t30*t30);
    const double t101 = (t25*t25);
    const double t102 = t61*t81;
    const double t103 = p[50]*p[51];
    const double t104 = p[38]*p[39];
    const double t105 = p[26]*p[27];
    const double t106 = t65*t83;
    const double t107 = t63*t86;
    const double t108 = t28*t39;
    const double t109 = p[14]*p[15];
    const double t110 = t25*t35;
    const double t111 = t33*t41;
    const double t112 = (t83*t83);
    const double t113 = (p[39]*p[39]);
    const double t114 = (p[51]*p[51]);
    const double t115 = (t86*t86);
    const double t116 = (p[27]*p[27]);
    const double t117 = (t81*t81);
    const double t118 = (t79*t79);
    const double t119 = (t35*t35);
    const double t120 = (t41*t41);
    const double t121 = (t37*t37);
    const double t122 = (t39*t39);
    const double t123 = (p[15]*p[15]);
    const double t124 = t12*vb[0] + t28*vb[1] + t39*vb[2];
    const double t125 = t124 + p[57];
    const double t126 = t22*vb[0] + t33*vb[1] + t41*vb[2];
    const double t127 = t126 + p[21];
    const double t128 = t17*vb[0] + t25*vb[1] + t35*vb[2];
    const double t129 = t128 + p[45];
    const double t130 = t30*vb[1] + t37*vb[2] + t6*vb[0];
    const double t131 = t130 + p[33];
    const double t132 = (1.0/2.0)*((t47*vb[0] + t63*vb[1] + t86*vb[2])*(t47*vb[0] + t63*vb[1] + t86*vb[2]));
    const double t133 = (1.0/2.0)*((t43*vb[0] + t58*vb[1] + t79*vb[2])*(t43*vb[0] + t58*vb[1] + t79*vb[2]));
    const double t134 = (1.0/2.0)*((vb[9] + p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2])*(vb[9] + p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2]));
    const double t135 = (1.0/2.0)*((vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t136 = (1.0/2.0)*((vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t137 = (1.0/2.0)*((t45*vb[0] + t61*vb[1] + t81*vb[2])*(t45*vb[0] + t61*vb[1] + t81*vb[2]));
    const double t138 = (1.0/2.0)*((t49*vb[0] + t65*vb[1] + t83*vb[2])*(t49*vb[0] + t65*vb[1] + t83*vb[2]));
    const double t139 = (1.0/2.0)*((vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    y[0] = vb[0];
    y[1] = vb[1];
    y[2] = vb[2];
    y[3] = vb[6];
    y[4] = vb[7];
    y[5] = vb[8];
    y[6] = vb[9];
    y[7] = t0*p[37] + t1*p[13] + t12*t13 + t18*p[45] + t2*p[49] + t22*t23 + t6*t7 + t8*p[25];
    y[8] = t0*p[38] + t1*p[14] + t13*t28 + t2*p[50] + t23*t33 + t25*t26 + t31*p[33] + t8*p[26];
    y[9] = t0*p[39] + t1*p[15] + t13*t39 + t2*p[51] + t23*t41 + t26*t35 + t37*t7 + t8*p[27];
    y[10] = p[4] + t42*p[19] + t42*p[17] + t44*p[20] + t44*p[17] + t46*p[56] + t46*p[53] + t48*p[32] + t48*p[29] + t50*p[44] + t50*p[41] + t51*p[31] + t51*p[29] + t52*p[18] + t52*p[16] + t53*p[43] + t53*p[41] + t54*p[55] + t54*p[53] + t55*p[30] + t55*p[28] + t56*p[42] + t56*p[40] + t57*p[54] + t57*p[52];
    y[11] = p[5] + t31*t6 + t33*t71 + t33*t76 + t43*t59 + t43*t70 + t6*t72 + t60*p[14] + t62*p[56] + t62*p[53] + t64*p[32] + t64*p[29] + t66*p[44] + t66*p[41] + t67*p[31] + t67*p[29] + t68*p[55] + t68*p[53] + t69*p[43] + t69*p[41] + t73*p[14] + t74*p[42] + t74*p[40] + t75*p[54] + t75*p[52];
    y[12] = p[6] + t18*t35 + t41*t71 + t41*t76 + t60*p[15] + t73*p[15] + t77*p[55] + t77*p[53] + t78*p[31] + t78*p[29] + t80*p[20] + t80*p[17] + t82*p[56] + t82*p[53] + t84*p[44] + t84*p[41] + t85*p[43] + t85*p[41] + t87*p[32] + t87*p[29] + t88*p[54] + t88*p[52] + t89*p[30] + t89*p[28] + t17*t35*p[42];
    y[13] = p[7] + t100*p[30] + t100*p[28] + t101*p[42] + t101*p[40] + t90*p[56] + t90*p[53] + t91*p[55] + t91*p[53] + t92*p[44] + t92*p[41] + t93*p[43] + t93*p[41] + t94*p[31] + t94*p[29] + t95*p[20] + t95*p[17] + t96*p[19] + t96*p[17] + t97*p[32] + t97*p[29] + t98*p[18] + t98*p[16] + t99*p[54] + t99*p[52];
    y[14] = p[8] + t102*p[56] + t102*p[53] + t103*p[55] + t103*p[53] + t104*p[43] + t104*p[41] + t105*p[31] + t105*p[29] + t106*p[44] + t106*p[41] + t107*p[32] + t107*p[29] + t108*p[54] + t108*p[52] + t109*p[19] + t109*p[17] + t110*p[42] + t110*p[40] + t111*p[18] + t111*p[16] + t31*t37 + t37*t72 + t59*t79 + t70*t79;
    y[15] = p[9] + t112*p[44] + t112*p[41] + t113*p[43] + t113*p[41] + t114*p[55] + t114*p[53] + t115*p[32] + t115*p[29] + t116*p[31] + t116*p[29] + t117*p[56] + t117*p[53] + t118*p[20] + t118*p[17] + t119*p[42] + t119*p[40] + t120*p[18] + t120*p[16] + t121*p[30] + t121*p[28] + t122*p[54] + t122*p[52] + t123*p[19] + t123*p[17];
    y[16] = t132*p[32] + t132*p[29] + t133*p[20] + t133*p[17] + t134*p[55] + t134*p[53] + t135*p[43] + t135*p[41] + t136*p[31] + t136*p[29] + t137*p[56] + t137*p[53] + t138*p[44] + t138*p[41] + t139*p[19] + t139*p[17] + (1.0/2.0)*p[18]*(t126*t126) + (1.0/2.0)*p[30]*(t130*t130) + (1.0/2.0)*p[42]*(t128*t128) + (1.0/2.0)*p[54]*(t124*t124) + (1.0/2.0)*p[16]*(t127*t127) + (1.0/2.0)*p[28]*(t131*t131) + (1.0/2.0)*p[40]*(t129*t129) + (1.0/2.0)*p[52]*(t125*t125) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]) - t125*t13 - t127*t23 - t129*t26 - t131*t7;
    return 0;
}


/* ------------------------------------------------------------------ C API completion
 * momenta, p0, initial state from velocities, the exact Jacobians and their patterns */

const int pyramid4_momentum_state[PYRAMID4_NV] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9
};

/* 1 if the configuration entries of x (all but the momenta) are finite */
static int pyramid4_config_finite_(const double *restrict x)
{
    return ((((x[10]*0.0 + x[11]*0.0) + (x[12]*0.0 + x[13]*0.0)) + ((x[14]*0.0 + x[15]*0.0) + (x[16]*0.0 + x[17]*0.0)))) == 0.0;
}

int pyramid4_p0(const double *restrict x, const double *restrict p, double *restrict p0, double *restrict work)
{
    (void)work;
    if (!pyramid4_config_finite_(x) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    {
        const double t0 = sin(x[13]);
        const double t1 = cos(x[13]);
        const double t2 = p[52]*p[57];
        const double t3 = sin(x[12]);
        const double t4 = cos(x[12]);
        const double t5 = p[40]*p[45];
        const double t6 = sin(x[11]);
        const double t7 = cos(x[11]);
        const double t8 = p[28]*p[33];
        const double t9 = sin(x[10]);
        const double t10 = cos(x[10]);
        const double t11 = p[16]*p[21];
        p0[0] = t11*(t10*p[10] - t9*(p[15]*p[11] - p[14]*p[12])) + t2*(t1*p[46] - t0*(p[51]*p[47] - p[50]*p[48])) + t5*(t4*p[34] - t3*(p[39]*p[35] - p[38]*p[36])) + t8*(t7*p[22] - t6*(p[27]*p[23] - p[26]*p[24]));
        p0[1] = t11*(t10*p[11] - t9*(p[13]*p[12] - p[15]*p[10])) + t2*(t1*p[47] - t0*(p[49]*p[48] - p[51]*p[46])) + t5*(t4*p[35] - t3*(p[37]*p[36] - p[39]*p[34])) + t8*(t7*p[23] - t6*(p[25]*p[24] - p[27]*p[22]));
        p0[2] = t11*(t10*p[12] - t9*(p[14]*p[10] - p[13]*p[11])) + t2*(t1*p[48] - t0*(p[50]*p[46] - p[49]*p[47])) + t5*(t4*p[36] - t3*(p[38]*p[34] - p[37]*p[35])) + t8*(t7*p[24] - t6*(p[26]*p[22] - p[25]*p[23]));
        p0[3] = 0;
        p0[4] = 0;
        p0[5] = 0;
        p0[6] = 0;
        p0[7] = 0;
        p0[8] = 0;
        p0[9] = 0;
    }
    return 0;
}

int pyramid4_momenta(const double *restrict x, const double *restrict vbar, const double *restrict p, double *restrict pbar, double *restrict work)
{
    const double *L = work;
    if (!pyramid4_config_finite_(x) || !pyramid4_finite_(vbar, PYRAMID4_NV) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    pyramid4_phi_blocks_(x, p, work);
    if (!pyramid4_finite_(L, PYRAMID4_NSLOT_)) return PYRAMID4_ERR_NONFINITE_RESULT;
    {
        const double t0 = sin(x[13]);
        const double t1 = cos(x[13]);
        const double t2 = p[52]*p[57];
        const double t3 = sin(x[12]);
        const double t4 = cos(x[12]);
        const double t5 = p[40]*p[45];
        const double t6 = sin(x[11]);
        const double t7 = cos(x[11]);
        const double t8 = p[28]*p[33];
        const double t9 = sin(x[10]);
        const double t10 = cos(x[10]);
        const double t11 = p[16]*p[21];
        pbar[0] = t11*(t10*p[10] - t9*(p[15]*p[11] - p[14]*p[12])) + t2*(t1*p[46] - t0*(p[51]*p[47] - p[50]*p[48])) + t5*(t4*p[34] - t3*(p[39]*p[35] - p[38]*p[36])) + t8*(t7*p[22] - t6*(p[27]*p[23] - p[26]*p[24]));
        pbar[1] = t11*(t10*p[11] - t9*(p[13]*p[12] - p[15]*p[10])) + t2*(t1*p[47] - t0*(p[49]*p[48] - p[51]*p[46])) + t5*(t4*p[35] - t3*(p[37]*p[36] - p[39]*p[34])) + t8*(t7*p[23] - t6*(p[25]*p[24] - p[27]*p[22]));
        pbar[2] = t11*(t10*p[12] - t9*(p[14]*p[10] - p[13]*p[11])) + t2*(t1*p[48] - t0*(p[50]*p[46] - p[49]*p[47])) + t5*(t4*p[36] - t3*(p[38]*p[34] - p[37]*p[35])) + t8*(t7*p[24] - t6*(p[26]*p[22] - p[25]*p[23]));
        pbar[3] = 0;
        pbar[4] = 0;
        pbar[5] = 0;
        pbar[6] = 0;
        pbar[7] = 0;
        pbar[8] = 0;
        pbar[9] = 0;
    }
    pbar[0] += ((((L[1]*vbar[6] + L[5]*vbar[7]) + (L[9]*vbar[8] + L[13]*vbar[9])) + ((L[16]*vbar[0] + L[17]*vbar[1]) + (L[18]*vbar[2] + L[19]*vbar[4]))) + L[20]*vbar[5]);
    pbar[1] += ((((L[2]*vbar[6] + L[6]*vbar[7]) + (L[10]*vbar[8] + L[14]*vbar[9])) + ((L[17]*vbar[0] + L[21]*vbar[1]) + (L[22]*vbar[2] + L[23]*vbar[3]))) + L[25]*vbar[5]);
    pbar[2] += ((((L[3]*vbar[6] + L[7]*vbar[7]) + (L[11]*vbar[8] + L[15]*vbar[9])) + ((L[18]*vbar[0] + L[22]*vbar[1]) + (L[26]*vbar[2] + L[27]*vbar[3]))) + L[28]*vbar[4]);
    pbar[3] += ((L[23]*vbar[1] + L[27]*vbar[2]) + L[30]*vbar[3]);
    pbar[4] += ((L[19]*vbar[0] + L[28]*vbar[2]) + L[33]*vbar[4]);
    pbar[5] += ((L[20]*vbar[0] + L[25]*vbar[1]) + L[35]*vbar[5]);
    pbar[6] += ((L[0]*vbar[6] + L[1]*vbar[0]) + (L[2]*vbar[1] + L[3]*vbar[2]));
    pbar[7] += ((L[4]*vbar[7] + L[5]*vbar[0]) + (L[6]*vbar[1] + L[7]*vbar[2]));
    pbar[8] += ((L[8]*vbar[8] + L[9]*vbar[0]) + (L[10]*vbar[1] + L[11]*vbar[2]));
    pbar[9] += ((L[12]*vbar[9] + L[13]*vbar[0]) + (L[14]*vbar[1] + L[15]*vbar[2]));
    return 0;
}

int pyramid4_initial_state(const double *restrict x_config, const double *restrict vbar, const double *restrict p, double *restrict x, double *restrict work)
{
    /* work: [0, NSLOT) packed Phi, then pbar (NV), then a copy of x_config (NX) */
    double *pb = work + PYRAMID4_NSLOT_, *xc = work + PYRAMID4_NSLOT_ + PYRAMID4_NV;
    int i, rc;
    for (i = 0; i < PYRAMID4_NX; ++i) xc[i] = x_config[i];
    for (i = 0; i < PYRAMID4_NV; ++i) xc[PYRAMID4_MOMENTUM_STATE[i]] = 0.0;
    rc = pyramid4_momenta(xc, vbar, p, pb, work);
    if (rc) return rc;
    for (i = 0; i < PYRAMID4_NX; ++i) x[i] = xc[i];
    for (i = 0; i < PYRAMID4_NV; ++i) x[PYRAMID4_MOMENTUM_STATE[i]] = pb[i];
    return 0;
}
