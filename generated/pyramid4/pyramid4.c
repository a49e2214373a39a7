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
    const double a4 = -p[14]*p[12] + p[15]*p[11];
    pd[1] = a4;
    const double a5 = -p[26]*p[24] + p[27]*p[23];
    pd[3] = a5;
    const double a6 = -p[38]*p[36] + p[39]*p[35];
    pd[5] = a6;
    const double a7 = -p[50]*p[48] + p[51]*p[47];
    pd[7] = a7;
    const double a8 = p[13]*p[12] - p[15]*p[10];
    pd[9] = a8;
    const double a9 = p[25]*p[24] - p[27]*p[22];
    pd[11] = a9;
    const double a10 = p[37]*p[36] - p[39]*p[34];
    pd[13] = a10;
    const double a11 = p[49]*p[48] - p[51]*p[46];
    pd[15] = a11;
    const double a12 = -p[13]*p[11] + p[14]*p[10];
    pd[17] = a12;
    const double a13 = -p[25]*p[23] + p[26]*p[22];
    pd[19] = a13;
    const double a14 = -p[37]*p[35] + p[38]*p[34];
    pd[21] = a14;
    const double a15 = -p[49]*p[47] + p[50]*p[46];
    pd[23] = a15;
    const double a16 = -p[3];
    pd[35] = a16;
    const double a17 = p[16]*p[21];
    pd[43] = p[10]*a17;
    pd[44] = a4*a17;
    pd[55] = p[11]*a17;
    pd[56] = a8*a17;
    pd[67] = p[12]*a17;
    pd[68] = a12*a17;
    const double a18 = p[28]*p[33];
    pd[45] = p[22]*a18;
    pd[46] = a5*a18;
    pd[57] = p[23]*a18;
    pd[58] = a9*a18;
    pd[69] = p[24]*a18;
    pd[70] = a13*a18;
    const double a19 = p[40]*p[45];
    pd[47] = p[34]*a19;
    pd[48] = a6*a19;
    pd[59] = p[35]*a19;
    pd[60] = a10*a19;
    pd[71] = p[36]*a19;
    pd[72] = a14*a19;
    const double a20 = p[52]*p[57];
    pd[49] = p[46]*a20;
    pd[50] = a7*a20;
    pd[61] = p[47]*a20;
    pd[62] = a11*a20;
    pd[73] = p[48]*a20;
    pd[74] = a15*a20;
    const double a21 = 1.0/a3;
    pd[79] = a21;
    const double a22 = 1.0/a2;
    pd[80] = a22;
    const double a23 = 1.0/a1;
    pd[81] = a23;
    const double a24 = 1.0/a0;
    pd[82] = a24;
    const double a25 = p[19]*p[15] + p[17]*p[15];
    const double a26 = a25*a24;
    pd[75] = a26;
    const double a27 = p[31]*p[27] + p[29]*p[27];
    const double a28 = a27*a23;
    pd[76] = a28;
    const double a29 = p[43]*p[39] + p[41]*p[39];
    const double a30 = a29*a22;
    pd[77] = a30;
    const double a31 = p[55]*p[51] + p[53]*p[51];
    const double a32 = a31*a21;
    pd[78] = a32;
    const double a33 = (p[15]*p[15]);
    const double a34 = (p[27]*p[27]);
    const double a35 = (p[39]*p[39]);
    const double a36 = (p[51]*p[51]);
    pd[41] = p[19]*a33 + p[31]*a34 + p[43]*a35 + p[55]*a36 + p[17]*a33 + p[29]*a34 + p[41]*a35 + p[53]*a36 + p[9] - a27*a28 - a29*a30 - a31*a32 - a25*a26;
    const double a37 = p[19]*p[13];
    const double a38 = p[17]*p[13];
    const double a39 = a37 + a38;
    const double a40 = a39*a24;
    pd[51] = a40;
    const double a41 = p[31]*p[25];
    const double a42 = p[29]*p[25];
    const double a43 = a41 + a42;
    const double a44 = a23*a43;
    pd[52] = a44;
    const double a45 = p[43]*p[37];
    const double a46 = p[41]*p[37];
    const double a47 = a45 + a46;
    const double a48 = a47*a22;
    pd[53] = a48;
    const double a49 = p[55]*p[49];
    const double a50 = p[53]*p[49];
    const double a51 = a49 + a50;
    pd[34] = p[6] + p[15]*a37 + p[15]*a38 + p[27]*a41 + p[27]*a42 + p[39]*a45 + p[39]*a46 + p[51]*a49 + p[51]*a50 - a39*a26 - a28*a43 - a47*a30 - a51*a32;
    const double a52 = a51*a21;
    pd[54] = a52;
    const double a53 = (p[13]*p[13]);
    const double a54 = (p[25]*p[25]);
    const double a55 = (p[37]*p[37]);
    const double a56 = (p[49]*p[49]);
    pd[24] = p[19]*a53 + p[31]*a54 + p[43]*a55 + p[55]*a56 + p[17]*a53 + p[29]*a54 + p[41]*a55 + p[53]*a56 + p[4] - a39*a40 - a44*a43 - a47*a48 - a51*a52;
    const double a57 = p[19]*p[14];
    const double a58 = p[17]*p[14];
    const double a59 = a57 + a58;
    const double a60 = a59*a24;
    pd[63] = a60;
    const double a61 = p[31]*p[26];
    const double a62 = p[29]*p[26];
    const double a63 = a61 + a62;
    const double a64 = a63*a23;
    pd[64] = a64;
    const double a65 = p[43]*p[38];
    const double a66 = p[41]*p[38];
    const double a67 = a65 + a66;
    const double a68 = a67*a22;
    pd[65] = a68;
    const double a69 = p[55]*p[50];
    const double a70 = p[53]*p[50];
    const double a71 = a69 + a70;
    pd[38] = p[8] + p[15]*a57 + p[15]*a58 + p[27]*a61 + p[27]*a62 + p[39]*a65 + p[39]*a66 + p[51]*a69 + p[51]*a70 - a63*a28 - a67*a30 - a59*a26 - a71*a32;
    const double a72 = a71*a21;
    pd[33] = p[5] + p[14]*a37 + p[14]*a38 + p[26]*a41 + p[26]*a42 + p[38]*a45 + p[38]*a46 + p[50]*a49 + p[50]*a50 - a39*a60 - a64*a43 - a47*a68 - a51*a72;
    pd[66] = a72;
    const double a73 = (p[14]*p[14]);
    const double a74 = (p[26]*p[26]);
    const double a75 = (p[38]*p[38]);
    const double a76 = (p[50]*p[50]);
    pd[37] = p[19]*a73 + p[31]*a74 + p[43]*a75 + p[55]*a76 + p[17]*a73 + p[29]*a74 + p[41]*a75 + p[53]*a76 + p[7] - a63*a64 - a67*a68 - a59*a60 - a71*a72;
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
    const double t25 = pd[29]*t12;
    const double t26 = pd[30]*t13;
    const double t27 = pd[31]*t14;
    const double t28 = pd[32]*t15;
    const double t29 = pd[25]*t2;
    const double t30 = pd[26]*t5;
    const double t31 = pd[27]*t8;
    const double t32 = pd[28]*t11;
    const double t33 = pd[33] + t21*t25 + t22*t26 + t23*t27 + t24*t28 + t17*t29 + t18*t30 + t19*t31 + t20*t32;
    const double t34 = 1.0/t16;
    const double t35 = t33*t34;
    const double t36 = pd[25]*(t17*t17) + pd[26]*(t18*t18) + pd[27]*(t19*t19) + pd[28]*(t20*t20) + pd[29]*(t21*t21) + pd[30]*(t22*t22) + pd[31]*(t23*t23) + pd[32]*(t24*t24) + pd[37] - t33*t35;
    if (!(t36 > 0.0) || !isfinite(t36)) return 2;
    const double t37 = pd[16]*t0 - pd[17]*t1;
    const double t38 = pd[18]*t3 - pd[19]*t4;
    const double t39 = pd[20]*t6 - pd[21]*t7;
    const double t40 = pd[22]*t9 - pd[23]*t10;
    const double t41 = pd[16]*t1 + pd[17]*t0;
    const double t42 = pd[18]*t4 + pd[19]*t3;
    const double t43 = pd[20]*t7 + pd[21]*t6;
    const double t44 = pd[22]*t10 + pd[23]*t9;
    const double t45 = 1.0/t36;
    const double t46 = pd[34] + t25*t41 + t26*t42 + t27*t43 + t28*t44 + t29*t37 + t30*t38 + t31*t39 + t32*t40;
    const double t47 = t46*t34;
    const double t48 = pd[25]*t17*t37 + pd[26]*t18*t38 + pd[27]*t19*t39 + pd[28]*t20*t40 + pd[29]*t21*t41 + pd[30]*t22*t42 + pd[31]*t23*t43 + pd[32]*t24*t44 + pd[38] - t33*t47;
    const double t49 = t45*t48;
    const double t50 = pd[25]*(t37*t37) + pd[26]*(t38*t38) + pd[27]*(t39*t39) + pd[28]*(t40*t40) + pd[29]*(t41*t41) + pd[30]*(t42*t42) + pd[31]*(t43*t43) + pd[32]*(t44*t44) + pd[41] - t49*t48 - t46*t47;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = -pd[42];
    const double t52 = pd[40]*t45;
    const double t53 = -pd[36] - t52*t48;
    const double t54 = 1.0/t50;
    const double t55 = t53*t54;
    const double t56 = -pd[40]*t52 - t51 - t53*t55;
    if (!(t56 > 0.0) || !isfinite(t56)) return 2;
    const double t57 = pd[35]*t34;
    const double t58 = -t33*t57;
    const double t59 = t58*t45;
    const double t60 = pd[39] - t59*t48 - t46*t57;
    const double t61 = t60*t54;
    const double t62 = -pd[40]*t59 - t53*t61;
    const double t63 = 1.0/t56;
    const double t64 = t62*t63;
    const double t65 = -pd[35]*t57 - t51 - t58*t59 - t60*t61 - t62*t64;
    if (!(t65 > 0.0) || !isfinite(t65)) return 2;
    const double t66 = pd[36]*t34;
    const double t67 = -pd[39] - t33*t66;
    const double t68 = t67*t45;
    const double t69 = -t68*t48 - t46*t66;
    const double t70 = t69*t54;
    const double t71 = -pd[40]*t68 - t53*t70;
    const double t72 = t71*t63;
    const double t73 = -pd[35]*t66 - t58*t68 - t60*t70 - t62*t72;
    const double t74 = 1.0/t65;
    const double t75 = t73*t74;
    const double t76 = -pd[36]*t66 - t51 - t67*t68 - t69*t70 - t71*t72 - t73*t75;
    if (!(t76 > 0.0) || !isfinite(t76)) return 2;
    const double t77 = -pd[43]*t0 + pd[44]*t1 - pd[45]*t3 + pd[46]*t4 - pd[47]*t6 + pd[48]*t7 - pd[49]*t9 + pd[50]*t10 - pd[51]*x[6] - pd[52]*x[7] - pd[53]*x[8] - pd[54]*x[9] + x[0];
    const double t78 = -pd[55]*t0 + pd[56]*t1 - pd[57]*t3 + pd[58]*t4 - pd[59]*t6 + pd[60]*t7 - pd[61]*t9 + pd[62]*t10 - pd[63]*x[6] - pd[64]*x[7] - pd[65]*x[8] - pd[66]*x[9] - t77*t35 + x[1];
    const double t79 = -pd[67]*t0 + pd[68]*t1 - pd[69]*t3 + pd[70]*t4 - pd[71]*t6 + pd[72]*t7 - pd[73]*t9 + pd[74]*t10 - pd[75]*x[6] - pd[76]*x[7] - pd[77]*x[8] - pd[78]*x[9] - t49*t78 - t77*t47 + x[2];
    const double t80 = -t52*t78 - t55*t79 + x[3];
    const double t81 = -t59*t78 - t61*t79 - t64*t80 - t77*t57 + x[4];
    const double t82 = 1.0/t76;
    const double t83 = -t68*t78 - t70*t79 - t72*t80 - t75*t81 - t77*t66 + x[5];
    const double t84 = t82*t83;
    const double t85 = t74*t81 - t75*t84;
    const double t86 = t63*t80 - t64*t85 - t72*t84;
    const double t87 = t54*t79 - t55*t86 - t61*t85 - t70*t84;
    const double t88 = t45*t78 - t49*t87 - t52*t86 - t59*t85 - t68*t84;
    const double o0 = u[0] + x[1]*t87 - x[2]*t88 + x[4]*t84 - x[5]*t85;
    const double t89 = t34*t77 - t35*t88 - t47*t87 - t57*t85 - t66*t84;
    const double o1 = u[1] - x[0]*t87 + x[2]*t89 - x[3]*t84 + x[5]*t86;
    const double o2 = u[2] + x[0]*t88 - x[1]*t89 + x[3]*t85 - x[4]*t86;
    const double o3 = u[3] - t88*x[5] + t87*x[4];
    const double o4 = u[4] + t89*x[5] - t87*x[3];
    const double o5 = u[5] - t89*x[4] + t88*x[3];
    const double t90 = t2*t89 + t17*t88 + t37*t87;
    const double t91 = -t21*t88 - t12*t89 - t41*t87;
    const double o6 = pd[29]*t90*(t21*t88 + t12*t89 + t41*t87) + pd[84]*t90*t91 + pd[85]*t91*(pd[83] + t90) + u[6];
    const double t92 = t5*t89 + t18*t88 + t38*t87;
    const double t93 = -t22*t88 - t42*t87 - t13*t89;
    const double o7 = pd[30]*t92*(t22*t88 + t42*t87 + t13*t89) + pd[87]*t92*t93 + pd[88]*t93*(pd[86] + t92) + u[7];
    const double t94 = t8*t89 + t19*t88 + t39*t87;
    const double t95 = -t23*t88 - t43*t87 - t14*t89;
    const double o8 = pd[31]*t94*(t23*t88 + t43*t87 + t14*t89) + pd[90]*t94*t95 + pd[91]*t95*(pd[89] + t94) + u[8];
    const double t96 = t11*t89 + t20*t88 + t40*t87;
    const double t97 = -t15*t89 - t24*t88 - t44*t87;
    const double o9 = pd[32]*t96*(t15*t89 + t24*t88 + t44*t87) + pd[93]*t96*t97 + pd[94]*t97*(pd[92] + t96) + u[9];
    const double t98 = -pd[51]*t89 - pd[63]*t88 - pd[75]*t87 + pd[82]*x[6];
    const double o10 = t98;
    const double t99 = -pd[52]*t89 - pd[64]*t88 - pd[76]*t87 + pd[81]*x[7];
    const double o11 = t99;
    const double t100 = -pd[53]*t89 - pd[65]*t88 - pd[77]*t87 + pd[80]*x[8];
    const double o12 = t100;
    const double t101 = -pd[54]*t89 - pd[66]*t88 - pd[78]*t87 + pd[79]*x[9];
    const double o13 = t101;
    const double o14 = (1.0/2.0)*(-t89*x[15] - t88*x[16] - t87*x[17]);
    const double o15 = (1.0/2.0)*(t89*x[14] - t88*x[17] + t87*x[16]);
    const double o16 = (1.0/2.0)*(t89*x[17] + t88*x[14] - t87*x[15]);
    const double o17 = (1.0/2.0)*(-t89*x[16] + t88*x[15] + t87*x[14]);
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
    const double t25 = pd[29]*t12;
    const double t26 = pd[30]*t13;
    const double t27 = pd[31]*t14;
    const double t28 = pd[32]*t15;
    const double t29 = pd[25]*t2;
    const double t30 = pd[26]*t5;
    const double t31 = pd[27]*t8;
    const double t32 = pd[28]*t11;
    const double t33 = pd[33] + t21*t25 + t22*t26 + t23*t27 + t24*t28 + t17*t29 + t18*t30 + t19*t31 + t20*t32;
    const double t34 = 1.0/t16;
    const double t35 = t33*t34;
    const double t36 = pd[25]*(t17*t17) + pd[26]*(t18*t18) + pd[27]*(t19*t19) + pd[28]*(t20*t20) + pd[29]*(t21*t21) + pd[30]*(t22*t22) + pd[31]*(t23*t23) + pd[32]*(t24*t24) + pd[37] - t33*t35;
    if (!(t36 > 0.0) || !isfinite(t36)) return 2;
    const double t37 = pd[16]*t0 - pd[17]*t1;
    const double t38 = pd[18]*t3 - pd[19]*t4;
    const double t39 = pd[20]*t6 - pd[21]*t7;
    const double t40 = pd[22]*t9 - pd[23]*t10;
    const double t41 = pd[16]*t1 + pd[17]*t0;
    const double t42 = pd[18]*t4 + pd[19]*t3;
    const double t43 = pd[20]*t7 + pd[21]*t6;
    const double t44 = pd[22]*t10 + pd[23]*t9;
    const double t45 = 1.0/t36;
    const double t46 = pd[34] + t25*t41 + t26*t42 + t27*t43 + t28*t44 + t29*t37 + t30*t38 + t31*t39 + t32*t40;
    const double t47 = t46*t34;
    const double t48 = pd[25]*t17*t37 + pd[26]*t18*t38 + pd[27]*t19*t39 + pd[28]*t20*t40 + pd[29]*t21*t41 + pd[30]*t22*t42 + pd[31]*t23*t43 + pd[32]*t24*t44 + pd[38] - t33*t47;
    const double t49 = t45*t48;
    const double t50 = pd[25]*(t37*t37) + pd[26]*(t38*t38) + pd[27]*(t39*t39) + pd[28]*(t40*t40) + pd[29]*(t41*t41) + pd[30]*(t42*t42) + pd[31]*(t43*t43) + pd[32]*(t44*t44) + pd[41] - t49*t48 - t46*t47;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = -pd[42];
    const double t52 = pd[40]*t45;
    const double t53 = -pd[36] - t52*t48;
    const double t54 = 1.0/t50;
    const double t55 = t53*t54;
    const double t56 = -pd[40]*t52 - t51 - t53*t55;
    if (!(t56 > 0.0) || !isfinite(t56)) return 2;
    const double t57 = pd[35]*t34;
    const double t58 = -t33*t57;
    const double t59 = t58*t45;
    const double t60 = pd[39] - t59*t48 - t46*t57;
    const double t61 = t60*t54;
    const double t62 = -pd[40]*t59 - t53*t61;
    const double t63 = 1.0/t56;
    const double t64 = t62*t63;
    const double t65 = -pd[35]*t57 - t51 - t58*t59 - t60*t61 - t62*t64;
    if (!(t65 > 0.0) || !isfinite(t65)) return 2;
    const double t66 = pd[36]*t34;
    const double t67 = -pd[39] - t33*t66;
    const double t68 = t67*t45;
    const double t69 = -t68*t48 - t46*t66;
    const double t70 = t69*t54;
    const double t71 = -pd[40]*t68 - t53*t70;
    const double t72 = t71*t63;
    const double t73 = -pd[35]*t66 - t58*t68 - t60*t70 - t62*t72;
    const double t74 = 1.0/t65;
    const double t75 = t73*t74;
    const double t76 = -pd[36]*t66 - t51 - t67*t68 - t69*t70 - t71*t72 - t73*t75;
    if (!(t76 > 0.0) || !isfinite(t76)) return 2;
    const double t77 = -pd[43]*t0 + pd[44]*t1 - pd[45]*t3 + pd[46]*t4 - pd[47]*t6 + pd[48]*t7 - pd[49]*t9 + pd[50]*t10 - pd[51]*x[6] - pd[52]*x[7] - pd[53]*x[8] - pd[54]*x[9] + x[0];
    const double t78 = -pd[55]*t0 + pd[56]*t1 - pd[57]*t3 + pd[58]*t4 - pd[59]*t6 + pd[60]*t7 - pd[61]*t9 + pd[62]*t10 - pd[63]*x[6] - pd[64]*x[7] - pd[65]*x[8] - pd[66]*x[9] - t77*t35 + x[1];
    const double t79 = -pd[67]*t0 + pd[68]*t1 - pd[69]*t3 + pd[70]*t4 - pd[71]*t6 + pd[72]*t7 - pd[73]*t9 + pd[74]*t10 - pd[75]*x[6] - pd[76]*x[7] - pd[77]*x[8] - pd[78]*x[9] - t49*t78 - t77*t47 + x[2];
    const double t80 = -t52*t78 - t55*t79 + x[3];
    const double t81 = -t59*t78 - t61*t79 - t64*t80 - t77*t57 + x[4];
    const double t82 = 1.0/t76;
    const double t83 = -t68*t78 - t70*t79 - t72*t80 - t75*t81 - t77*t66 + x[5];
    const double t84 = t82*t83;
    const double t85 = t74*t81 - t75*t84;
    const double t86 = t63*t80 - t64*t85 - t72*t84;
    const double t87 = t54*t79 - t55*t86 - t61*t85 - t70*t84;
    const double t88 = t45*t78 - t49*t87 - t52*t86 - t59*t85 - t68*t84;
    const double t89 = t34*t77 - t35*t88 - t47*t87 - t57*t85 - t66*t84;
    const double o0 = t89;
    const double o1 = t88;
    const double o2 = t87;
    const double o3 = t86;
    const double o4 = t85;
    const double o5 = t84;
    const double t90 = -pd[51]*t89 - pd[63]*t88 - pd[75]*t87 + pd[82]*x[6];
    const double o6 = t90;
    const double t91 = -pd[52]*t89 - pd[64]*t88 - pd[76]*t87 + pd[81]*x[7];
    const double o7 = t91;
    const double t92 = -pd[53]*t89 - pd[65]*t88 - pd[77]*t87 + pd[80]*x[8];
    const double o8 = t92;
    const double t93 = -pd[54]*t89 - pd[66]*t88 - pd[78]*t87 + pd[79]*x[9];
    const double o9 = t93;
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
    const double t4 = (p[13]*p[13]);
    const double t5 = (p[25]*p[25]);
    const double t6 = (p[37]*p[37]);
    const double t7 = (p[49]*p[49]);
    const double t8 = sin(x[10]);
    const double t9 = cos(x[10]);
    const double t10 = -p[14]*p[12] + p[15]*p[11];
    const double t11 = p[10]*t8 + t9*t10;
    const double t12 = (t11*t11);
    const double t13 = sin(x[11]);
    const double t14 = cos(x[11]);
    const double t15 = -p[26]*p[24] + p[27]*p[23];
    const double t16 = p[22]*t13 + t14*t15;
    const double t17 = (t16*t16);
    const double t18 = sin(x[12]);
    const double t19 = cos(x[12]);
    const double t20 = -p[38]*p[36] + p[39]*p[35];
    const double t21 = p[34]*t18 + t19*t20;
    const double t22 = (t21*t21);
    const double t23 = sin(x[13]);
    const double t24 = cos(x[13]);
    const double t25 = -p[50]*p[48] + p[51]*p[47];
    const double t26 = p[46]*t23 + t24*t25;
    const double t27 = (t26*t26);
    const double t28 = p[10]*t9 - t8*t10;
    const double t29 = (t28*t28);
    const double t30 = p[22]*t14 - t13*t15;
    const double t31 = (t30*t30);
    const double t32 = p[34]*t19 - t18*t20;
    const double t33 = (t32*t32);
    const double t34 = p[46]*t24 - t23*t25;
    const double t35 = (t34*t34);
    const double t36 = p[19]*p[13];
    const double t37 = p[17]*p[13];
    const double t38 = t36 + t37;
    const double t39 = 1.0/t0;
    const double t40 = t38*t39;
    const double t41 = 1.0/t1;
    const double t42 = p[31]*p[25];
    const double t43 = p[29]*p[25];
    const double t44 = t42 + t43;
    const double t45 = t41*t44;
    const double t46 = p[43]*p[37];
    const double t47 = p[41]*p[37];
    const double t48 = t46 + t47;
    const double t49 = 1.0/t2;
    const double t50 = t48*t49;
    const double t51 = p[55]*p[49];
    const double t52 = p[53]*p[49];
    const double t53 = t51 + t52;
    const double t54 = 1.0/t3;
    const double t55 = t53*t54;
    const double t56 = p[19]*t4 + p[31]*t5 + p[43]*t6 + p[55]*t7 + p[18]*t29 + p[30]*t31 + p[42]*t33 + p[54]*t35 + p[16]*t29 + p[28]*t31 + p[40]*t33 + p[52]*t35 + p[20]*t12 + p[32]*t17 + p[44]*t22 + p[56]*t27 + p[17]*t4 + p[17]*t12 + p[29]*t5 + p[29]*t17 + p[41]*t6 + p[41]*t22 + p[53]*t7 + p[53]*t27 + p[4] - t38*t40 - t45*t44 - t48*t50 - t53*t55;
    if (!(t56 > 0.0) || !isfinite(t56)) return 2;
    const double t57 = (p[14]*p[14]);
    const double t58 = (p[26]*p[26]);
    const double t59 = (p[38]*p[38]);
    const double t60 = (p[50]*p[50]);
    const double t61 = p[13]*p[12] - p[15]*p[10];
    const double t62 = p[11]*t8 + t9*t61;
    const double t63 = (t62*t62);
    const double t64 = p[25]*p[24] - p[27]*p[22];
    const double t65 = p[23]*t13 + t14*t64;
    const double t66 = (t65*t65);
    const double t67 = p[37]*p[36] - p[39]*p[34];
    const double t68 = p[35]*t18 + t19*t67;
    const double t69 = (t68*t68);
    const double t70 = p[49]*p[48] - p[51]*p[46];
    const double t71 = p[47]*t23 + t24*t70;
    const double t72 = (t71*t71);
    const double t73 = p[11]*t9 - t8*t61;
    const double t74 = (t73*t73);
    const double t75 = p[23]*t14 - t13*t64;
    const double t76 = (t75*t75);
    const double t77 = p[35]*t19 - t18*t67;
    const double t78 = (t77*t77);
    const double t79 = p[47]*t24 - t23*t70;
    const double t80 = (t79*t79);
    const double t81 = p[31]*p[26];
    const double t82 = p[29]*p[26];
    const double t83 = t81 + t82;
    const double t84 = t83*t41;
    const double t85 = p[43]*p[38];
    const double t86 = p[41]*p[38];
    const double t87 = t85 + t86;
    const double t88 = t87*t49;
    const double t89 = p[19]*p[14];
    const double t90 = p[17]*p[14];
    const double t91 = t89 + t90;
    const double t92 = t91*t39;
    const double t93 = p[55]*p[50];
    const double t94 = p[53]*p[50];
    const double t95 = t93 + t94;
    const double t96 = t95*t54;
    const double t97 = t11*t62;
    const double t98 = t16*t65;
    const double t99 = t21*t68;
    const double t100 = t26*t71;
    const double t101 = t28*t73;
    const double t102 = t30*t75;
    const double t103 = t32*t77;
    const double t104 = t34*t79;
    const double t105 = p[18]*t101 + p[30]*t102 + p[42]*t103 + p[54]*t104 + p[16]*t101 + p[28]*t102 + p[40]*t103 + p[52]*t104 + p[20]*t97 + p[32]*t98 + p[44]*t99 + p[56]*t100 + p[17]*t97 + p[29]*t98 + p[41]*t99 + p[53]*t100 + p[5] + p[14]*t36 + p[14]*t37 + p[26]*t42 + p[26]*t43 + p[38]*t46 + p[38]*t47 + p[50]*t51 + p[50]*t52 - t38*t92 - t84*t44 - t48*t88 - t53*t96;
    const double t106 = 1.0/t56;
    const double t107 = t105*t106;
    const double t108 = p[19]*t57 + p[31]*t58 + p[43]*t59 + p[55]*t60 + p[18]*t74 + p[30]*t76 + p[42]*t78 + p[54]*t80 + p[16]*t74 + p[28]*t76 + p[40]*t78 + p[52]*t80 + p[20]*t63 + p[32]*t66 + p[44]*t69 + p[56]*t72 + p[17]*t57 + p[17]*t63 + p[29]*t58 + p[29]*t66 + p[41]*t59 + p[41]*t69 + p[53]*t60 + p[53]*t72 + p[7] - t83*t84 - t87*t88 - t91*t92 - t95*t96 - t105*t107;
    if (!(t108 > 0.0) || !isfinite(t108)) return 2;
    const double t109 = (p[15]*p[15]);
    const double t110 = (p[27]*p[27]);
    const double t111 = (p[39]*p[39]);
    const double t112 = (p[51]*p[51]);
    const double t113 = -p[13]*p[11] + p[14]*p[10];
    const double t114 = p[12]*t8 + t9*t113;
    const double t115 = (t114*t114);
    const double t116 = -p[25]*p[23] + p[26]*p[22];
    const double t117 = p[24]*t13 + t14*t116;
    const double t118 = (t117*t117);
    const double t119 = -p[37]*p[35] + p[38]*p[34];
    const double t120 = p[36]*t18 + t19*t119;
    const double t121 = (t120*t120);
    const double t122 = -p[49]*p[47] + p[50]*p[46];
    const double t123 = p[48]*t23 + t24*t122;
    const double t124 = (t123*t123);
    const double t125 = p[12]*t9 - t8*t113;
    const double t126 = (t125*t125);
    const double t127 = p[24]*t14 - t13*t116;
    const double t128 = (t127*t127);
    const double t129 = p[36]*t19 - t18*t119;
    const double t130 = (t129*t129);
    const double t131 = p[48]*t24 - t23*t122;
    const double t132 = (t131*t131);
    const double t133 = p[31]*p[27] + p[29]*p[27];
    const double t134 = t133*t41;
    const double t135 = p[43]*p[39] + p[41]*p[39];
    const double t136 = t135*t49;
    const double t137 = p[55]*p[51] + p[53]*p[51];
    const double t138 = t137*t54;
    const double t139 = p[19]*p[15] + p[17]*p[15];
    const double t140 = t139*t39;
    const double t141 = t11*t114;
    const double t142 = t16*t117;
    const double t143 = t21*t120;
    const double t144 = t26*t123;
    const double t145 = t28*t125;
    const double t146 = t30*t127;
    const double t147 = t32*t129;
    const double t148 = t34*t131;
    const double t149 = p[18]*t145 + p[30]*t146 + p[42]*t147 + p[54]*t148 + p[16]*t145 + p[28]*t146 + p[40]*t147 + p[52]*t148 + p[20]*t141 + p[32]*t142 + p[44]*t143 + p[56]*t144 + p[17]*t141 + p[29]*t142 + p[41]*t143 + p[53]*t144 + p[6] + p[15]*t36 + p[15]*t37 + p[27]*t42 + p[27]*t43 + p[39]*t46 + p[39]*t47 + p[51]*t51 + p[51]*t52 - t38*t140 - t134*t44 - t48*t136 - t53*t138;
    const double t150 = t149*t106;
    const double t151 = t62*t114;
    const double t152 = t65*t117;
    const double t153 = t68*t120;
    const double t154 = t71*t123;
    const double t155 = t73*t125;
    const double t156 = t75*t127;
    const double t157 = t77*t129;
    const double t158 = t79*t131;
    const double t159 = p[18]*t155 + p[30]*t156 + p[42]*t157 + p[54]*t158 + p[16]*t155 + p[28]*t156 + p[40]*t157 + p[52]*t158 + p[20]*t151 + p[32]*t152 + p[44]*t153 + p[56]*t154 + p[17]*t151 + p[29]*t152 + p[41]*t153 + p[53]*t154 + p[8] + p[15]*t89 + p[15]*t90 + p[27]*t81 + p[27]*t82 + p[39]*t85 + p[39]*t86 + p[51]*t93 + p[51]*t94 - t83*t134 - t87*t136 - t91*t140 - t95*t138 - t105*t150;
    const double t160 = 1.0/t108;
    const double t161 = t159*t160;
    const double t162 = p[19]*t109 + p[31]*t110 + p[43]*t111 + p[55]*t112 + p[18]*t126 + p[30]*t128 + p[42]*t130 + p[54]*t132 + p[16]*t126 + p[28]*t128 + p[40]*t130 + p[52]*t132 + p[20]*t115 + p[32]*t118 + p[44]*t121 + p[56]*t124 + p[17]*t109 + p[17]*t115 + p[29]*t110 + p[29]*t118 + p[41]*t111 + p[41]*t121 + p[53]*t112 + p[53]*t124 + p[9] - t133*t134 - t135*t136 - t137*t138 - t139*t140 - t149*t150 - t159*t161;
    if (!(t162 > 0.0) || !isfinite(t162)) return 2;
    const double t163 = -p[0];
    const double t164 = p[3]*t160;
    const double t165 = -p[2] - t159*t164;
    const double t166 = 1.0/t162;
    const double t167 = t165*t166;
    const double t168 = -p[3]*t164 - t163 - t165*t167;
    if (!(t168 > 0.0) || !isfinite(t168)) return 2;
    const double t169 = -p[3];
    const double t170 = t169*t106;
    const double t171 = -t105*t170;
    const double t172 = t171*t160;
    const double t173 = p[1] - t149*t170 - t159*t172;
    const double t174 = t173*t166;
    const double t175 = -p[3]*t172 - t165*t174;
    const double t176 = 1.0/t168;
    const double t177 = t175*t176;
    const double t178 = -t163 - t169*t170 - t171*t172 - t173*t174 - t175*t177;
    if (!(t178 > 0.0) || !isfinite(t178)) return 2;
    const double t179 = p[2]*t106;
    const double t180 = -p[1] - t105*t179;
    const double t181 = t180*t160;
    const double t182 = -t149*t179 - t159*t181;
    const double t183 = t182*t166;
    const double t184 = -p[3]*t181 - t165*t183;
    const double t185 = t184*t176;
    const double t186 = -t169*t179 - t171*t181 - t173*t183 - t175*t185;
    const double t187 = 1.0/t178;
    const double t188 = t186*t187;
    const double t189 = -p[2]*t179 - t163 - t180*t181 - t182*t183 - t184*t185 - t186*t188;
    if (!(t189 > 0.0) || !isfinite(t189)) return 2;
    const double t190 = p[16]*p[21];
    const double t191 = p[28]*p[33];
    const double t192 = p[40]*p[45];
    const double t193 = p[52]*p[57];
    const double t194 = -t190*t28 - t191*t30 - t192*t32 - t193*t34 - t45*x[7] - t50*x[8] - t55*x[9] - t40*x[6] + x[0];
    const double t195 = -t190*t73 - t191*t75 - t192*t77 - t193*t79 - t84*x[7] - t88*x[8] - t96*x[9] - t107*t194 - t92*x[6] + x[1];
    const double t196 = -t190*t125 - t191*t127 - t192*t129 - t193*t131 - t134*x[7] - t136*x[8] - t138*x[9] - t150*t194 - t161*t195 - t140*x[6] + x[2];
    const double t197 = -t164*t195 - t167*t196 + x[3];
    const double t198 = -t170*t194 - t172*t195 - t174*t196 - t177*t197 + x[4];
    const double t199 = 1.0/t189;
    const double t200 = -t179*t194 - t181*t195 - t183*t196 - t185*t197 - t188*t198 + x[5];
    const double t201 = t199*t200;
    const double t202 = t187*t198 - t188*t201;
    const double t203 = t176*t197 - t177*t202 - t185*t201;
    const double t204 = t166*t196 - t167*t203 - t174*t202 - t183*t201;
    const double t205 = t160*t195 - t161*t204 - t164*t203 - t172*t202 - t181*t201;
    const double o0 = u[0] + x[1]*t204 - x[2]*t205 + x[4]*t201 - x[5]*t202;
    const double t206 = t106*t194 - t107*t205 - t150*t204 - t170*t202 - t179*t201;
    const double o1 = u[1] - x[0]*t204 + x[2]*t206 - x[3]*t201 + x[5]*t203;
    const double o2 = u[2] + x[0]*t205 - x[1]*t206 + x[3]*t202 - x[4]*t203;
    const double o3 = u[3] - t205*x[5] + t204*x[4];
    const double o4 = u[4] + t206*x[5] - t204*x[3];
    const double o5 = u[5] - t206*x[4] + t205*x[3];
    const double t207 = t28*t206 + t73*t205 + t125*t204;
    const double t208 = t207*(t11*t206 + t62*t205 + t114*t204);
    const double t209 = -t11*t206 - t62*t205 - t114*t204;
    const double o6 = p[18]*t207*t209 + p[16]*t209*(t207 + p[21]) + p[20]*t208 + p[17]*t208 + u[6];
    const double t210 = t30*t206 + t75*t205 + t127*t204;
    const double t211 = t210*(t16*t206 + t65*t205 + t117*t204);
    const double t212 = -t16*t206 - t65*t205 - t117*t204;
    const double o7 = p[30]*t210*t212 + p[28]*t212*(t210 + p[33]) + p[32]*t211 + p[29]*t211 + u[7];
    const double t213 = t32*t206 + t77*t205 + t129*t204;
    const double t214 = t213*(t21*t206 + t68*t205 + t120*t204);
    const double t215 = -t21*t206 - t68*t205 - t120*t204;
    const double o8 = p[42]*t213*t215 + p[40]*t215*(t213 + p[45]) + p[44]*t214 + p[41]*t214 + u[8];
    const double t216 = t34*t206 + t79*t205 + t131*t204;
    const double t217 = t216*(t26*t206 + t71*t205 + t123*t204);
    const double t218 = -t26*t206 - t71*t205 - t123*t204;
    const double o9 = p[54]*t216*t218 + p[52]*t218*(t216 + p[57]) + p[56]*t217 + p[53]*t217 + u[9];
    const double t219 = t39*x[6] - t40*t206 - t92*t205 - t140*t204;
    const double o10 = t219;
    const double t220 = t41*x[7] - t45*t206 - t84*t205 - t134*t204;
    const double o11 = t220;
    const double t221 = t49*x[8] - t50*t206 - t88*t205 - t136*t204;
    const double o12 = t221;
    const double t222 = t54*x[9] - t55*t206 - t96*t205 - t138*t204;
    const double o13 = t222;
    const double o14 = (1.0/2.0)*(-t206*x[15] - t205*x[16] - t204*x[17]);
    const double o15 = (1.0/2.0)*(t206*x[14] - t205*x[17] + t204*x[16]);
    const double o16 = (1.0/2.0)*(t206*x[17] + t205*x[14] - t204*x[15]);
    const double o17 = (1.0/2.0)*(-t206*x[16] + t205*x[15] + t204*x[14]);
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
    const double a0 = p[19]*p[13];
    const double a1 = p[17]*p[13];
    const double a2 = p[19]*p[14];
    const double a3 = p[17]*p[14];
    const double a4 = p[31]*p[25];
    const double a5 = p[29]*p[25];
    const double a6 = p[31]*p[26];
    const double a7 = p[29]*p[26];
    const double a8 = p[43]*p[37];
    const double a9 = p[41]*p[37];
    const double a10 = p[43]*p[38];
    const double a11 = p[41]*p[38];
    const double a12 = p[55]*p[49];
    const double a13 = p[53]*p[49];
    const double a14 = p[55]*p[50];
    const double a15 = p[53]*p[50];
    const double a16 = (p[13]*p[13]);
    const double a17 = (p[25]*p[25]);
    const double a18 = (p[37]*p[37]);
    const double a19 = (p[49]*p[49]);
    const double a20 = sin(x[10]);
    const double a21 = cos(x[10]);
    const double a22 = -p[14]*p[12] + p[15]*p[11];
    const double a23 = a20*p[10] + a21*a22;
    const double a24 = (a23*a23);
    const double a25 = sin(x[11]);
    const double a26 = cos(x[11]);
    const double a27 = -p[26]*p[24] + p[27]*p[23];
    const double a28 = a25*p[22] + a26*a27;
    const double a29 = (a28*a28);
    const double a30 = sin(x[12]);
    const double a31 = cos(x[12]);
    const double a32 = -p[38]*p[36] + p[39]*p[35];
    const double a33 = a30*p[34] + a31*a32;
    const double a34 = (a33*a33);
    const double a35 = sin(x[13]);
    const double a36 = cos(x[13]);
    const double a37 = -p[50]*p[48] + p[51]*p[47];
    const double a38 = a35*p[46] + a36*a37;
    const double a39 = (a38*a38);
    const double a40 = -a20*a22 + a21*p[10];
    const double a41 = (a40*a40);
    const double a42 = -a25*a27 + a26*p[22];
    const double a43 = (a42*a42);
    const double a44 = -a30*a32 + a31*p[34];
    const double a45 = (a44*a44);
    const double a46 = -a35*a37 + a36*p[46];
    const double a47 = (a46*a46);
    const double a48 = p[13]*p[12] - p[15]*p[10];
    const double a49 = a20*p[11] + a21*a48;
    const double a50 = a23*a49;
    const double a51 = p[25]*p[24] - p[27]*p[22];
    const double a52 = a25*p[23] + a26*a51;
    const double a53 = a28*a52;
    const double a54 = p[37]*p[36] - p[39]*p[34];
    const double a55 = a30*p[35] + a31*a54;
    const double a56 = a33*a55;
    const double a57 = p[49]*p[48] - p[51]*p[46];
    const double a58 = a35*p[47] + a36*a57;
    const double a59 = a38*a58;
    const double a60 = -a20*a48 + a21*p[11];
    const double a61 = a40*a60;
    const double a62 = -a25*a51 + a26*p[23];
    const double a63 = a42*a62;
    const double a64 = -a30*a54 + a31*p[35];
    const double a65 = a44*a64;
    const double a66 = -a35*a57 + a36*p[47];
    const double a67 = a46*a66;
    const double a68 = -p[13]*p[11] + p[14]*p[10];
    const double a69 = a20*p[12] + a21*a68;
    const double a70 = a23*a69;
    const double a71 = -p[25]*p[23] + p[26]*p[22];
    const double a72 = a25*p[24] + a26*a71;
    const double a73 = a28*a72;
    const double a74 = -p[37]*p[35] + p[38]*p[34];
    const double a75 = a30*p[36] + a31*a74;
    const double a76 = a33*a75;
    const double a77 = -p[49]*p[47] + p[50]*p[46];
    const double a78 = a35*p[48] + a36*a77;
    const double a79 = a38*a78;
    const double a80 = -a20*a68 + a21*p[12];
    const double a81 = a40*a80;
    const double a82 = -a25*a71 + a26*p[24];
    const double a83 = a42*a82;
    const double a84 = -a30*a74 + a31*p[36];
    const double a85 = a44*a84;
    const double a86 = -a35*a77 + a36*p[48];
    const double a87 = a46*a86;
    const double a88 = (p[14]*p[14]);
    const double a89 = (p[26]*p[26]);
    const double a90 = (p[38]*p[38]);
    const double a91 = (p[50]*p[50]);
    const double a92 = (a49*a49);
    const double a93 = (a52*a52);
    const double a94 = (a55*a55);
    const double a95 = (a58*a58);
    const double a96 = (a60*a60);
    const double a97 = (a62*a62);
    const double a98 = (a64*a64);
    const double a99 = (a66*a66);
    const double a100 = a49*a69;
    const double a101 = a52*a72;
    const double a102 = a55*a75;
    const double a103 = a58*a78;
    const double a104 = a60*a80;
    const double a105 = a62*a82;
    const double a106 = a64*a84;
    const double a107 = a66*a86;
    const double a108 = (p[15]*p[15]);
    const double a109 = (p[27]*p[27]);
    const double a110 = (p[39]*p[39]);
    const double a111 = (p[51]*p[51]);
    const double a112 = (a69*a69);
    const double a113 = (a72*a72);
    const double a114 = (a75*a75);
    const double a115 = (a78*a78);
    const double a116 = (a80*a80);
    const double a117 = (a82*a82);
    const double a118 = (a84*a84);
    const double a119 = (a86*a86);
    L[0] = p[19] + p[17];
    L[1] = a0 + a1;
    L[2] = a2 + a3;
    L[3] = p[19]*p[15] + p[17]*p[15];
    L[4] = p[31] + p[29];
    L[5] = a4 + a5;
    L[6] = a6 + a7;
    L[7] = p[31]*p[27] + p[29]*p[27];
    L[8] = p[43] + p[41];
    L[9] = a8 + a9;
    L[10] = a10 + a11;
    L[11] = p[43]*p[39] + p[41]*p[39];
    L[12] = p[55] + p[53];
    L[13] = a12 + a13;
    L[14] = a14 + a15;
    L[15] = p[55]*p[51] + p[53]*p[51];
    L[16] = p[19]*a16 + p[31]*a17 + p[43]*a18 + p[55]*a19 + p[18]*a41 + p[30]*a43 + p[42]*a45 + p[54]*a47 + p[16]*a41 + p[28]*a43 + p[40]*a45 + p[52]*a47 + p[20]*a24 + p[32]*a29 + p[44]*a34 + p[56]*a39 + p[17]*a16 + p[17]*a24 + p[29]*a17 + p[29]*a29 + p[41]*a18 + p[41]*a34 + p[53]*a19 + p[53]*a39 + p[4];
    L[17] = p[18]*a61 + p[30]*a63 + p[42]*a65 + p[54]*a67 + p[16]*a61 + p[28]*a63 + p[40]*a65 + p[52]*a67 + p[20]*a50 + p[32]*a53 + p[44]*a56 + p[56]*a59 + p[17]*a50 + p[29]*a53 + p[41]*a56 + p[53]*a59 + p[5] + a0*p[14] + a1*p[14] + a12*p[50] + a13*p[50] + a4*p[26] + a5*p[26] + a8*p[38] + a9*p[38];
    L[18] = p[18]*a81 + p[30]*a83 + p[42]*a85 + p[54]*a87 + p[16]*a81 + p[28]*a83 + p[40]*a85 + p[52]*a87 + p[20]*a70 + p[32]*a73 + p[44]*a76 + p[56]*a79 + p[17]*a70 + p[29]*a73 + p[41]*a76 + p[53]*a79 + p[6] + a0*p[15] + a1*p[15] + a12*p[51] + a13*p[51] + a4*p[27] + a5*p[27] + a8*p[39] + a9*p[39];
    L[19] = -p[3];
    L[20] = p[2];
    L[21] = p[19]*a88 + p[31]*a89 + p[43]*a90 + p[55]*a91 + p[18]*a96 + p[30]*a97 + p[42]*a98 + p[54]*a99 + p[16]*a96 + p[28]*a97 + p[40]*a98 + p[52]*a99 + p[20]*a92 + p[32]*a93 + p[44]*a94 + p[56]*a95 + p[17]*a88 + p[17]*a92 + p[29]*a89 + p[29]*a93 + p[41]*a90 + p[41]*a94 + p[53]*a91 + p[53]*a95 + p[7];
    L[22] = p[18]*a104 + p[30]*a105 + p[42]*a106 + p[54]*a107 + p[16]*a104 + p[28]*a105 + p[40]*a106 + p[52]*a107 + p[20]*a100 + p[32]*a101 + p[44]*a102 + p[56]*a103 + p[17]*a100 + p[29]*a101 + p[41]*a102 + p[53]*a103 + p[8] + a10*p[39] + a11*p[39] + a14*p[51] + a15*p[51] + a2*p[15] + a3*p[15] + a6*p[27] + a7*p[27];
    L[23] = p[3];
    L[24] = 0;
    L[25] = -p[1];
    L[26] = p[19]*a108 + p[31]*a109 + p[43]*a110 + p[55]*a111 + p[18]*a116 + p[30]*a117 + p[42]*a118 + p[54]*a119 + p[16]*a116 + p[28]*a117 + p[40]*a118 + p[52]*a119 + p[20]*a112 + p[32]*a113 + p[44]*a114 + p[56]*a115 + p[17]*a108 + p[17]*a112 + p[29]*a109 + p[29]*a113 + p[41]*a110 + p[41]*a114 + p[53]*a111 + p[53]*a115 + p[9];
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
    const double t0 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6]));
    const double t1 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7]));
    const double t2 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8]));
    const double t3 = (1.0/2.0)*((p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9])*(p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9]));
    const double t4 = sin(x[10]);
    const double t5 = cos(x[10]);
    const double t6 = -p[14]*p[12] + p[15]*p[11];
    const double t7 = p[13]*p[12] - p[15]*p[10];
    const double t8 = -p[13]*p[11] + p[14]*p[10];
    const double t9 = (1.0/2.0)*((vb[0]*(p[10]*t4 + t5*t6) + vb[1]*(p[11]*t4 + t5*t7) + vb[2]*(p[12]*t4 + t5*t8))*(vb[0]*(p[10]*t4 + t5*t6) + vb[1]*(p[11]*t4 + t5*t7) + vb[2]*(p[12]*t4 + t5*t8)));
    const double t10 = sin(x[11]);
    const double t11 = cos(x[11]);
    const double t12 = -p[26]*p[24] + p[27]*p[23];
    const double t13 = p[25]*p[24] - p[27]*p[22];
    const double t14 = -p[25]*p[23] + p[26]*p[22];
    const double t15 = (1.0/2.0)*((vb[0]*(p[22]*t10 + t11*t12) + vb[1]*(p[23]*t10 + t11*t13) + vb[2]*(p[24]*t10 + t11*t14))*(vb[0]*(p[22]*t10 + t11*t12) + vb[1]*(p[23]*t10 + t11*t13) + vb[2]*(p[24]*t10 + t11*t14)));
    const double t16 = sin(x[12]);
    const double t17 = cos(x[12]);
    const double t18 = -p[38]*p[36] + p[39]*p[35];
    const double t19 = p[37]*p[36] - p[39]*p[34];
    const double t20 = -p[37]*p[35] + p[38]*p[34];
    const double t21 = (1.0/2.0)*((vb[0]*(p[34]*t16 + t17*t18) + vb[1]*(p[35]*t16 + t17*t19) + vb[2]*(p[36]*t16 + t17*t20))*(vb[0]*(p[34]*t16 + t17*t18) + vb[1]*(p[35]*t16 + t17*t19) + vb[2]*(p[36]*t16 + t17*t20)));
    const double t22 = sin(x[13]);
    const double t23 = cos(x[13]);
    const double t24 = -p[50]*p[48] + p[51]*p[47];
    const double t25 = p[49]*p[48] - p[51]*p[46];
    const double t26 = -p[49]*p[47] + p[50]*p[46];
    const double t27 = (1.0/2.0)*((vb[0]*(p[46]*t22 + t23*t24) + vb[1]*(p[47]*t22 + t23*t25) + vb[2]*(p[48]*t22 + t23*t26))*(vb[0]*(p[46]*t22 + t23*t24) + vb[1]*(p[47]*t22 + t23*t25) + vb[2]*(p[48]*t22 + t23*t26)));
    const double t28 = vb[0]*(p[10]*t5 - t4*t6) + vb[1]*(p[11]*t5 - t4*t7) + vb[2]*(p[12]*t5 - t4*t8);
    const double t29 = vb[0]*(p[22]*t11 - t10*t12) + vb[1]*(p[23]*t11 - t10*t13) + vb[2]*(p[24]*t11 - t10*t14);
    const double t30 = vb[0]*(p[34]*t17 - t16*t18) + vb[1]*(p[35]*t17 - t16*t19) + vb[2]*(p[36]*t17 - t16*t20);
    const double t31 = vb[0]*(p[46]*t23 - t22*t24) + vb[1]*(p[47]*t23 - t22*t25) + vb[2]*(p[48]*t23 - t22*t26);
    TV[0] = p[19]*t0 + p[31]*t1 + p[43]*t2 + p[55]*t3 + (1.0/2.0)*p[18]*(t28*t28) + (1.0/2.0)*p[30]*(t29*t29) + (1.0/2.0)*p[42]*(t30*t30) + (1.0/2.0)*p[54]*(t31*t31) + (1.0/2.0)*p[16]*((p[21] + t28)*(p[21] + t28)) + (1.0/2.0)*p[28]*((p[33] + t29)*(p[33] + t29)) + (1.0/2.0)*p[40]*((p[45] + t30)*(p[45] + t30)) + (1.0/2.0)*p[52]*((p[57] + t31)*(p[57] + t31)) + p[20]*t9 + p[32]*t15 + p[44]*t21 + p[56]*t27 + p[17]*t0 + p[17]*t9 + p[29]*t1 + p[29]*t15 + p[41]*t2 + p[41]*t21 + p[53]*t27 + p[53]*t3 + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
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
    const double t0 = vb[6]*(p[19] + p[17]);
    const double t1 = vb[7]*(p[31] + p[29]);
    const double t2 = vb[8]*(p[43] + p[41]);
    const double t3 = vb[9]*(p[55] + p[53]);
    const double t4 = cos(x[10]);
    const double t5 = sin(x[10]);
    const double t6 = -p[14]*p[12] + p[15]*p[11];
    const double t7 = p[10]*t4 - t5*t6;
    const double t8 = p[16]*p[21];
    const double t9 = cos(x[11]);
    const double t10 = sin(x[11]);
    const double t11 = -p[26]*p[24] + p[27]*p[23];
    const double t12 = p[22]*t9 - t10*t11;
    const double t13 = p[28]*p[33];
    const double t14 = cos(x[12]);
    const double t15 = sin(x[12]);
    const double t16 = -p[38]*p[36] + p[39]*p[35];
    const double t17 = p[34]*t14 - t15*t16;
    const double t18 = p[40]*p[45];
    const double t19 = cos(x[13]);
    const double t20 = sin(x[13]);
    const double t21 = -p[50]*p[48] + p[51]*p[47];
    const double t22 = p[46]*t19 - t20*t21;
    const double t23 = p[52]*p[57];
    const double t24 = p[13]*p[12] - p[15]*p[10];
    const double t25 = p[11]*t4 - t24*t5;
    const double t26 = p[25]*p[24] - p[27]*p[22];
    const double t27 = p[23]*t9 - t10*t26;
    const double t28 = p[37]*p[36] - p[39]*p[34];
    const double t29 = p[35]*t14 - t15*t28;
    const double t30 = p[49]*p[48] - p[51]*p[46];
    const double t31 = p[47]*t19 - t20*t30;
    const double t32 = -p[13]*p[11] + p[14]*p[10];
    const double t33 = p[12]*t4 - t32*t5;
    const double t34 = -p[25]*p[23] + p[26]*p[22];
    const double t35 = p[24]*t9 - t10*t34;
    const double t36 = -p[37]*p[35] + p[38]*p[34];
    const double t37 = p[36]*t14 - t15*t36;
    const double t38 = -p[49]*p[47] + p[50]*p[46];
    const double t39 = p[48]*t19 - t20*t38;
    const double t40 = (p[13]*p[13]);
    const double t41 = (p[25]*p[25]);
    const double t42 = (p[37]*p[37]);
    const double t43 = (p[49]*p[49]);
    const double t44 = p[10]*t5 + t4*t6;
    const double t45 = (t44*t44);
    const double t46 = p[22]*t10 + t11*t9;
    const double t47 = (t46*t46);
    const double t48 = p[34]*t15 + t14*t16;
    const double t49 = (t48*t48);
    const double t50 = p[46]*t20 + t19*t21;
    const double t51 = (t50*t50);
    const double t52 = (t7*t7);
    const double t53 = (t12*t12);
    const double t54 = (t17*t17);
    const double t55 = (t22*t22);
    const double t56 = p[13]*p[14];
    const double t57 = p[25]*p[26];
    const double t58 = p[37]*p[38];
    const double t59 = p[49]*p[50];
    const double t60 = p[11]*t5 + t24*t4;
    const double t61 = t44*t60;
    const double t62 = p[23]*t10 + t26*t9;
    const double t63 = t46*t62;
    const double t64 = p[35]*t15 + t14*t28;
    const double t65 = t48*t64;
    const double t66 = p[47]*t20 + t19*t30;
    const double t67 = t50*t66;
    const double t68 = t25*t7;
    const double t69 = t12*t27;
    const double t70 = t17*t29;
    const double t71 = t22*t31;
    const double t72 = p[13]*p[15];
    const double t73 = p[25]*p[27];
    const double t74 = p[37]*p[39];
    const double t75 = p[49]*p[51];
    const double t76 = p[12]*t5 + t32*t4;
    const double t77 = t44*t76;
    const double t78 = p[24]*t10 + t34*t9;
    const double t79 = t46*t78;
    const double t80 = p[36]*t15 + t14*t36;
    const double t81 = t48*t80;
    const double t82 = p[48]*t20 + t19*t38;
    const double t83 = t50*t82;
    const double t84 = t33*t7;
    const double t85 = t12*t35;
    const double t86 = t17*t37;
    const double t87 = t22*t39;
    const double t88 = (p[14]*p[14]);
    const double t89 = (p[26]*p[26]);
    const double t90 = (p[38]*p[38]);
    const double t91 = (p[50]*p[50]);
    const double t92 = (t60*t60);
    const double t93 = (t62*t62);
    const double t94 = (t64*t64);
    const double t95 = (t66*t66);
    const double t96 = (t25*t25);
    const double t97 = (t27*t27);
    const double t98 = (t29*t29);
    const double t99 = (t31*t31);
    const double t100 = p[14]*p[15];
    const double t101 = p[26]*p[27];
    const double t102 = p[38]*p[39];
    const double t103 = p[50]*p[51];
    const double t104 = t60*t76;
    const double t105 = t62*t78;
    const double t106 = t64*t80;
    const double t107 = t66*t82;
    const double t108 = t25*t33;
    const double t109 = t27*t35;
    const double t110 = t29*t37;
    const double t111 = t31*t39;
    const double t112 = (p[15]*p[15]);
    const double t113 = (p[27]*p[27]);
    const double t114 = (p[39]*p[39]);
    const double t115 = (p[51]*p[51]);
    const double t116 = (t76*t76);
    const double t117 = (t78*t78);
    const double t118 = (t80*t80);
    const double t119 = (t82*t82);
    const double t120 = (t33*t33);
    const double t121 = (t35*t35);
    const double t122 = (t37*t37);
    const double t123 = (t39*t39);
    const double t124 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6]));
    const double t125 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7]));
    const double t126 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8]));
    const double t127 = (1.0/2.0)*((p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9])*(p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9]));
    const double t128 = (1.0/2.0)*((vb[0]*t44 + vb[1]*t60 + vb[2]*t76)*(vb[0]*t44 + vb[1]*t60 + vb[2]*t76));
    const double t129 = (1.0/2.0)*((vb[0]*t46 + vb[1]*t62 + vb[2]*t78)*(vb[0]*t46 + vb[1]*t62 + vb[2]*t78));
    const double t130 = (1.0/2.0)*((vb[0]*t48 + vb[1]*t64 + vb[2]*t80)*(vb[0]*t48 + vb[1]*t64 + vb[2]*t80));
    const double t131 = (1.0/2.0)*((vb[0]*t50 + vb[1]*t66 + vb[2]*t82)*(vb[0]*t50 + vb[1]*t66 + vb[2]*t82));
    const double t132 = vb[0]*t7 + vb[1]*t25 + vb[2]*t33;
    const double t133 = vb[0]*t12 + vb[1]*t27 + vb[2]*t35;
    const double t134 = vb[0]*t17 + vb[1]*t29 + vb[2]*t37;
    const double t135 = vb[0]*t22 + vb[1]*t31 + vb[2]*t39;
    const double t136 = p[21] + t132;
    const double t137 = p[33] + t133;
    const double t138 = p[45] + t134;
    const double t139 = p[57] + t135;
    y[0] = vb[0];
    y[1] = vb[1];
    y[2] = vb[2];
    y[3] = vb[6];
    y[4] = vb[7];
    y[5] = vb[8];
    y[6] = vb[9];
    y[7] = p[13]*t0 + p[25]*t1 + p[37]*t2 + p[49]*t3 + t12*t13 + t17*t18 + t22*t23 + t7*t8;
    y[8] = p[14]*t0 + p[26]*t1 + p[38]*t2 + p[50]*t3 + t13*t27 + t18*t29 + t23*t31 + t25*t8;
    y[9] = p[15]*t0 + p[27]*t1 + p[39]*t2 + p[51]*t3 + t13*t35 + t18*t37 + t23*t39 + t33*t8;
    y[10] = p[19]*t40 + p[31]*t41 + p[43]*t42 + p[55]*t43 + p[18]*t52 + p[30]*t53 + p[42]*t54 + p[54]*t55 + p[16]*t52 + p[28]*t53 + p[40]*t54 + p[52]*t55 + p[20]*t45 + p[32]*t47 + p[44]*t49 + p[56]*t51 + p[17]*t40 + p[17]*t45 + p[29]*t41 + p[29]*t47 + p[41]*t42 + p[41]*t49 + p[53]*t43 + p[53]*t51 + p[4];
    y[11] = p[19]*t56 + p[31]*t57 + p[43]*t58 + p[55]*t59 + p[18]*t68 + p[30]*t69 + p[42]*t70 + p[54]*t71 + p[16]*t68 + p[28]*t69 + p[40]*t70 + p[52]*t71 + p[20]*t61 + p[32]*t63 + p[44]*t65 + p[56]*t67 + p[17]*t56 + p[17]*t61 + p[29]*t57 + p[29]*t63 + p[41]*t58 + p[41]*t65 + p[53]*t59 + p[53]*t67 + p[5];
    y[12] = p[19]*t72 + p[31]*t73 + p[43]*t74 + p[55]*t75 + p[18]*t84 + p[30]*t85 + p[42]*t86 + p[54]*t87 + p[16]*t84 + p[28]*t85 + p[40]*t86 + p[52]*t87 + p[20]*t77 + p[32]*t79 + p[44]*t81 + p[56]*t83 + p[17]*t72 + p[17]*t77 + p[29]*t73 + p[29]*t79 + p[41]*t74 + p[41]*t81 + p[53]*t75 + p[53]*t83 + p[6];
    y[13] = p[19]*t88 + p[31]*t89 + p[43]*t90 + p[55]*t91 + p[18]*t96 + p[30]*t97 + p[42]*t98 + p[54]*t99 + p[16]*t96 + p[28]*t97 + p[40]*t98 + p[52]*t99 + p[20]*t92 + p[32]*t93 + p[44]*t94 + p[56]*t95 + p[17]*t88 + p[17]*t92 + p[29]*t89 + p[29]*t93 + p[41]*t90 + p[41]*t94 + p[53]*t91 + p[53]*t95 + p[7];
    y[14] = p[19]*t100 + p[31]*t101 + p[43]*t102 + p[55]*t103 + p[18]*t108 + p[30]*t109 + p[42]*t110 + p[54]*t111 + p[16]*t108 + p[28]*t109 + p[40]*t110 + p[52]*t111 + p[20]*t104 + p[32]*t105 + p[44]*t106 + p[56]*t107 + p[17]*t100 + p[17]*t104 + p[29]*t101 + p[29]*t105 + p[41]*t102 + p[41]*t106 + p[53]*t103 + p[53]*t107 + p[8];
    y[15] = p[19]*t112 + p[31]*t113 + p[43]*t114 + p[55]*t115 + p[18]*t120 + p[30]*t121 + p[42]*t122 + p[54]*t123 + p[16]*t120 + p[28]*t121 + p[40]*t122 + p[52]*t123 + p[20]*t116 + p[32]*t117 + p[44]*t118 + p[56]*t119 + p[17]*t112 + p[17]*t116 + p[29]*t113 + p[29]*t117 + p[41]*t114 + p[41]*t118 + p[53]*t115 + p[53]*t119 + p[9];
    y[16] = p[19]*t124 + p[31]*t125 + p[43]*t126 + p[55]*t127 + (1.0/2.0)*p[18]*(t132*t132) + (1.0/2.0)*p[30]*(t133*t133) + (1.0/2.0)*p[42]*(t134*t134) + (1.0/2.0)*p[54]*(t135*t135) + (1.0/2.0)*p[16]*(t136*t136) + (1.0/2.0)*p[28]*(t137*t137) + (1.0/2.0)*p[40]*(t138*t138) + (1.0/2.0)*p[52]*(t139*t139) + p[20]*t128 + p[32]*t129 + p[44]*t130 + p[56]*t131 + p[17]*t124 + p[17]*t128 + p[29]*t125 + p[29]*t129 + p[41]*t126 + p[41]*t130 + p[53]*t127 + p[53]*t131 + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) - t13*t137 - t136*t8 - t138*t18 - t139*t23 + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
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
        const double t0 = cos(x[10]);
        const double t1 = sin(x[10]);
        const double t2 = p[16]*p[21];
        const double t3 = cos(x[11]);
        const double t4 = sin(x[11]);
        const double t5 = p[28]*p[33];
        const double t6 = cos(x[12]);
        const double t7 = sin(x[12]);
        const double t8 = p[40]*p[45];
        const double t9 = cos(x[13]);
        const double t10 = sin(x[13]);
        const double t11 = p[52]*p[57];
        p0[0] = t11*(p[46]*t9 - t10*(-p[50]*p[48] + p[51]*p[47])) + t2*(p[10]*t0 - t1*(-p[14]*p[12] + p[15]*p[11])) + t5*(p[22]*t3 - t4*(-p[26]*p[24] + p[27]*p[23])) + t8*(p[34]*t6 - t7*(-p[38]*p[36] + p[39]*p[35]));
        p0[1] = t11*(p[47]*t9 - t10*(p[49]*p[48] - p[51]*p[46])) + t2*(p[11]*t0 - t1*(p[13]*p[12] - p[15]*p[10])) + t5*(p[23]*t3 - t4*(p[25]*p[24] - p[27]*p[22])) + t8*(p[35]*t6 - t7*(p[37]*p[36] - p[39]*p[34]));
        p0[2] = t11*(p[48]*t9 - t10*(-p[49]*p[47] + p[50]*p[46])) + t2*(p[12]*t0 - t1*(-p[13]*p[11] + p[14]*p[10])) + t5*(p[24]*t3 - t4*(-p[25]*p[23] + p[26]*p[22])) + t8*(p[36]*t6 - t7*(-p[37]*p[35] + p[38]*p[34]));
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
        const double t0 = cos(x[10]);
        const double t1 = sin(x[10]);
        const double t2 = p[16]*p[21];
        const double t3 = cos(x[11]);
        const double t4 = sin(x[11]);
        const double t5 = p[28]*p[33];
        const double t6 = cos(x[12]);
        const double t7 = sin(x[12]);
        const double t8 = p[40]*p[45];
        const double t9 = cos(x[13]);
        const double t10 = sin(x[13]);
        const double t11 = p[52]*p[57];
        pbar[0] = t11*(p[46]*t9 - t10*(-p[50]*p[48] + p[51]*p[47])) + t2*(p[10]*t0 - t1*(-p[14]*p[12] + p[15]*p[11])) + t5*(p[22]*t3 - t4*(-p[26]*p[24] + p[27]*p[23])) + t8*(p[34]*t6 - t7*(-p[38]*p[36] + p[39]*p[35]));
        pbar[1] = t11*(p[47]*t9 - t10*(p[49]*p[48] - p[51]*p[46])) + t2*(p[11]*t0 - t1*(p[13]*p[12] - p[15]*p[10])) + t5*(p[23]*t3 - t4*(p[25]*p[24] - p[27]*p[22])) + t8*(p[35]*t6 - t7*(p[37]*p[36] - p[39]*p[34]));
        pbar[2] = t11*(p[48]*t9 - t10*(-p[49]*p[47] + p[50]*p[46])) + t2*(p[12]*t0 - t1*(-p[13]*p[11] + p[14]*p[10])) + t5*(p[24]*t3 - t4*(-p[25]*p[23] + p[26]*p[22])) + t8*(p[36]*t6 - t7*(-p[37]*p[35] + p[38]*p[34]));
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
