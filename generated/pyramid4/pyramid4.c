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
#define PYRAMID4_NSLOT_ 31
#define PYRAMID4_NWORK0_ (PYRAMID4_NPD > PYRAMID4_NSLOT_ ? PYRAMID4_NPD : PYRAMID4_NSLOT_)
/* pd layout: read by both prepared functions [0, PYRAMID4_PD_RHS_), only by rhs_prepared
 * [PYRAMID4_PD_RHS_, PYRAMID4_PD_NONE_), by neither [PYRAMID4_PD_NONE_, PYRAMID4_PD_VEL_), only by
 * velocities_prepared [PYRAMID4_PD_VEL_, PYRAMID4_NPD) */
#define PYRAMID4_PD_RHS_ 87
#define PYRAMID4_PD_NONE_ 99
#define PYRAMID4_PD_VEL_ 99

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
    const double a4 = p[0];
    if (!(a4 > 0.0) || !isfinite(a4)) return 2;
    const double a5 = p[0];
    if (!(a5 > 0.0) || !isfinite(a5)) return 2;
    const double a6 = p[0];
    if (!(a6 > 0.0) || !isfinite(a6)) return 2;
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
    pd[87] = p[21];
    pd[88] = p[18];
    pd[89] = p[16];
    pd[90] = p[33];
    pd[91] = p[30];
    pd[92] = p[28];
    pd[93] = p[45];
    pd[94] = p[42];
    pd[95] = p[40];
    pd[96] = p[57];
    pd[97] = p[54];
    pd[98] = p[52];
    const double a7 = p[15]*p[11] - p[14]*p[12];
    pd[1] = a7;
    const double a8 = p[27]*p[23] - p[26]*p[24];
    pd[3] = a8;
    const double a9 = p[39]*p[35] - p[38]*p[36];
    pd[5] = a9;
    const double a10 = p[51]*p[47] - p[50]*p[48];
    pd[7] = a10;
    const double a11 = p[13]*p[12] - p[15]*p[10];
    pd[9] = a11;
    const double a12 = p[25]*p[24] - p[27]*p[22];
    pd[11] = a12;
    const double a13 = p[37]*p[36] - p[39]*p[34];
    pd[13] = a13;
    const double a14 = p[49]*p[48] - p[51]*p[46];
    pd[15] = a14;
    const double a15 = p[14]*p[10] - p[13]*p[11];
    pd[17] = a15;
    const double a16 = p[26]*p[22] - p[25]*p[23];
    pd[19] = a16;
    const double a17 = p[38]*p[34] - p[37]*p[35];
    pd[21] = a17;
    const double a18 = p[50]*p[46] - p[49]*p[47];
    pd[23] = a18;
    const double a19 = p[16]*p[21];
    pd[38] = a19*p[10];
    pd[39] = a7*a19;
    pd[52] = a19*p[11];
    pd[53] = a11*a19;
    pd[66] = a19*p[12];
    pd[67] = a15*a19;
    const double a20 = p[28]*p[33];
    pd[40] = a20*p[22];
    pd[41] = a8*a20;
    pd[54] = a20*p[23];
    pd[55] = a12*a20;
    pd[68] = a20*p[24];
    pd[69] = a16*a20;
    const double a21 = p[40]*p[45];
    pd[42] = a21*p[34];
    pd[43] = a9*a21;
    pd[56] = a21*p[35];
    pd[57] = a13*a21;
    pd[70] = a21*p[36];
    pd[71] = a17*a21;
    const double a22 = p[52]*p[57];
    pd[44] = a22*p[46];
    pd[45] = a10*a22;
    pd[58] = a22*p[47];
    pd[59] = a14*a22;
    pd[72] = a22*p[48];
    pd[73] = a18*a22;
    const double a23 = 1.0/a6;
    pd[80] = a23;
    const double a24 = a23*p[2];
    pd[51] = a24;
    const double a25 = 1.0/a5;
    pd[81] = a25;
    const double a26 = a25*p[1];
    pd[79] = a26;
    const double a27 = 1.0/a4;
    pd[82] = a27;
    const double a28 = a27*p[3];
    pd[64] = a28;
    const double a29 = 1.0/a3;
    pd[83] = a29;
    const double a30 = 1.0/a2;
    pd[84] = a30;
    const double a31 = 1.0/a1;
    pd[85] = a31;
    const double a32 = 1.0/a0;
    pd[86] = a32;
    const double a33 = p[31]*p[25] + p[29]*p[25];
    const double a34 = a31*a33;
    pd[47] = a34;
    const double a35 = -p[3];
    const double a36 = a35*a25;
    pd[50] = a36;
    const double a37 = -p[1];
    const double a38 = a37*a23;
    pd[65] = a38;
    const double a39 = p[19]*p[15] + p[17]*p[15];
    const double a40 = a39*a32;
    pd[74] = a40;
    const double a41 = p[55]*p[51] + p[53]*p[51];
    const double a42 = a41*a29;
    pd[77] = a42;
    const double a43 = -p[2];
    const double a44 = a43*a27;
    pd[78] = a44;
    const double a45 = p[43]*p[37];
    const double a46 = a45 + p[41]*p[37];
    const double a47 = a46*a30;
    pd[48] = a47;
    const double a48 = p[41]*p[39];
    const double a49 = a48 + p[43]*p[39];
    const double a50 = a49*a30;
    pd[76] = a50;
    const double a51 = p[17]*p[13];
    const double a52 = p[19]*p[13];
    const double a53 = a51 + a52;
    const double a54 = a53*a32;
    pd[46] = a54;
    const double a55 = p[53]*p[49];
    const double a56 = p[55]*p[49];
    const double a57 = a55 + a56;
    const double a58 = a57*a29;
    pd[49] = a58;
    const double a59 = (p[13]*p[13]);
    const double a60 = (p[49]*p[49]);
    const double a61 = (p[37]*p[37]);
    const double a62 = (p[25]*p[25]);
    pd[24] = (((p[4] + a59*p[19]) + (a59*p[17] + a60*p[55])) + ((a60*p[53] + a61*p[43]) + (a61*p[41] + a62*p[31]))) + a62*p[29] - (((a53*a54 + a34*a33) + (a46*a47 + a57*a58)) + (a35*a36 + a24*p[2]));
    const double a63 = p[29]*p[27];
    const double a64 = p[31]*p[27];
    const double a65 = a63 + a64;
    const double a66 = a65*a31;
    pd[34] = (((p[6] + a51*p[15]) + (a52*p[15] + a48*p[37])) + ((a55*p[51] + a56*p[51]) + (a63*p[25] + a64*p[25]))) + a45*p[39] - (((a53*a40 + a66*a33) + (a46*a50 + a57*a42)) + a35*a26);
    pd[75] = a66;
    const double a67 = (p[51]*p[51]);
    const double a68 = (p[15]*p[15]);
    const double a69 = (p[27]*p[27]);
    const double a70 = (p[39]*p[39]);
    pd[37] = (((p[9] + a67*p[55]) + (a67*p[53] + a68*p[19])) + ((a68*p[17] + a69*p[31]) + (a69*p[29] + a70*p[43]))) + a70*p[41] - (((a65*a66 + a49*a50) + (a41*a42 + a39*a40)) + (a43*a44 + a26*p[1]));
    const double a71 = p[17]*p[14];
    const double a72 = p[19]*p[14];
    const double a73 = a71 + a72;
    const double a74 = a73*a32;
    pd[60] = a74;
    const double a75 = p[29]*p[26];
    const double a76 = p[31]*p[26];
    const double a77 = a75 + a76;
    const double a78 = a77*a31;
    pd[61] = a78;
    const double a79 = p[43]*p[38];
    const double a80 = p[41]*p[38];
    const double a81 = a79 + a80;
    const double a82 = a81*a30;
    pd[62] = a82;
    const double a83 = p[53]*p[50];
    const double a84 = p[55]*p[50];
    const double a85 = a83 + a84;
    pd[36] = (((p[8] + a79*p[39]) + (a48*p[38] + a83*p[51])) + ((a84*p[51] + a71*p[15]) + (a72*p[15] + a63*p[26]))) + a64*p[26] - (((a77*a66 + a81*a50) + (a73*a40 + a85*a42)) + a44*p[3]);
    const double a86 = a85*a29;
    pd[33] = (((p[5] + a51*p[14]) + (a52*p[14] + a56*p[50])) + ((a83*p[49] + a75*p[25]) + (a76*p[25] + a45*p[38]))) + a80*p[37] - (((a53*a74 + a78*a33) + (a46*a82 + a57*a86)) + a38*p[2]);
    pd[63] = a86;
    const double a87 = (p[38]*p[38]);
    const double a88 = (p[50]*p[50]);
    const double a89 = (p[14]*p[14]);
    const double a90 = (p[26]*p[26]);
    pd[35] = (((p[7] + a87*p[43]) + (a87*p[41] + a88*p[55])) + ((a88*p[53] + a89*p[19]) + (a89*p[17] + a90*p[31]))) + a90*p[29] - (((a77*a78 + a81*a82) + (a73*a74 + a85*a86)) + (a28*p[3] + a37*a38));
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 7 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int pyramid4_check_pd_(const double *restrict pd, int from, int to)
{
    if (!pyramid4_finite_(pd + from, to - from)) return 1;
    if (!(pd[86] > 0.0) ||
        !(pd[85] > 0.0) ||
        !(pd[84] > 0.0) ||
        !(pd[83] > 0.0) ||
        !(pd[82] > 0.0) ||
        !(pd[81] > 0.0) ||
        !(pd[80] > 0.0))
        return pyramid4_finite_(pd, PYRAMID4_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (chk 1) an element of
 * xdot[0], xdot[1], xdot[2], xdot[3], xdot[4], xdot[5], xdot[6], xdot[7], xdot[8], xdot[9], xdot[10], xdot[11], xdot[12], xdot[13], xdot[14], xdot[15] is non-finite (these outputs' inputs together are
 * every input the body reads: a non-finite input makes one non-finite or fails a pivot),
 * 3 (chk 2, u and pd known finite) xdot[14], xdot[15] is non-finite (their inputs
 * hold every entry of x);
 * xdot is written only on 0, and then, if vb is not NULL, the velocities
 * the body computes, vb[pyramid4_rhs_vbar_slot[j]] */
static int pyramid4_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk, double *restrict vb)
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
    const double t24 = (((pd[24] + pd[25]*(t2*t2)) + (pd[26]*(t5*t5) + pd[27]*(t8*t8))) + ((pd[28]*(t11*t11) + pd[29]*(t14*t14)) + (pd[30]*(t17*t17) + pd[31]*(t20*t20)))) + pd[32]*(t23*t23);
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
    const double t41 = pd[28]*t28;
    const double t42 = pd[27]*t27;
    const double t43 = pd[26]*t5;
    const double t44 = pd[25]*t2;
    const double t45 = pd[29]*t31;
    const double t46 = (((pd[33] + t11*t41) + (t8*t42 + t26*t43)) + ((t25*t44 + t45*t14) + (pd[30]*t17*t34 + pd[31]*t20*t37))) + pd[32]*t40*t23;
    const double t47 = 1.0/t24;
    const double t48 = t46*t47;
    const double t49 = (((pd[35] + pd[25]*(t25*t25)) + (pd[26]*(t26*t26) + pd[27]*(t27*t27))) + ((pd[28]*(t28*t28) + pd[29]*(t31*t31)) + (pd[30]*(t34*t34) + pd[31]*(t37*t37)))) + pd[32]*(t40*t40) - t46*t48;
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
    const double t66 = pd[31]*t62;
    const double t67 = pd[30]*t59;
    const double t68 = pd[32]*t65;
    const double t69 = (((pd[34] + t20*t66) + (t17*t67 + t43*t51)) + ((t23*t68 + t44*t50) + (pd[27]*t8*t52 + pd[28]*t11*t53))) + pd[29]*t56*t14;
    const double t70 = t69*t47;
    const double t71 = (((pd[36] + t37*t66) + (t34*t67 + t41*t53)) + ((t42*t52 + t40*t68) + (t45*t56 + pd[25]*t25*t50))) + pd[26]*t26*t51 - t46*t70;
    const double t72 = 1.0/t49;
    const double t73 = t71*t72;
    const double t74 = (((pd[37] + pd[25]*(t50*t50)) + (pd[26]*(t51*t51) + pd[27]*(t52*t52))) + ((pd[28]*(t53*t53) + pd[29]*(t56*t56)) + (pd[30]*(t59*t59) + pd[31]*(t62*t62)))) + pd[32]*(t65*t65) - (t69*t70 + t71*t73);
    if (!(t74 > 0.0) || !isfinite(t74)) return 2;
    const double t75 = 1.0/t74;
    const double t76 = ((x[0] + pd[39]*t1) + (pd[41]*t4 + pd[43]*t7)) + pd[45]*t10 - ((((pd[38]*t0 + pd[40]*t3) + (pd[42]*t6 + pd[44]*t9)) + ((pd[46]*x[6] + pd[47]*x[7]) + (pd[48]*x[8] + pd[49]*x[9]))) + (pd[50]*x[4] + pd[51]*x[5]));
    const double t77 = ((x[1] + pd[53]*t1) + (pd[55]*t4 + pd[57]*t7)) + pd[59]*t10 - ((((pd[52]*t0 + pd[54]*t3) + (pd[56]*t6 + pd[58]*t9)) + ((pd[60]*x[6] + pd[61]*x[7]) + (pd[62]*x[8] + pd[63]*x[9]))) + ((pd[64]*x[3] + pd[65]*x[5]) + t76*t48));
    const double t78 = ((x[2] + pd[67]*t1) + (pd[69]*t4 + pd[71]*t7)) + pd[73]*t10 - ((((pd[66]*t0 + pd[68]*t3) + (pd[70]*t6 + pd[72]*t9)) + ((pd[74]*x[6] + pd[75]*x[7]) + (pd[76]*x[8] + pd[77]*x[9]))) + ((pd[78]*x[3] + pd[79]*x[4]) + (t76*t70 + t77*t73)));
    const double t79 = t75*t78;
    const double t80 = t77*t72 - t73*t79;
    const double t81 = t76*t47 - (t48*t80 + t70*t79);
    const double t82 = pd[80]*x[5] - (pd[51]*t81 + pd[65]*t80);
    const double t83 = pd[81]*x[4] - (pd[50]*t81 + pd[79]*t79);
    const double o0 = (u[0] + x[1]*t79) + x[4]*t82 - (x[2]*t80 + x[5]*t83);
    const double t84 = pd[82]*x[3] - (pd[64]*t80 + pd[78]*t79);
    const double o1 = (u[1] + x[2]*t81) + x[5]*t84 - (x[0]*t79 + x[3]*t82);
    const double o2 = (u[2] + x[0]*t80) + x[3]*t83 - (x[1]*t81 + x[4]*t84);
    const double o3 = u[3] + t79*x[4] - t80*x[5];
    const double o4 = u[4] + t81*x[5] - t79*x[3];
    const double o5 = u[5] + t80*x[3] - t81*x[4];
    const double t85 = (t2*t81 + t25*t80) + t50*t79;
    const double t86 = -((t31*t80 + t56*t79) + t14*t81);
    const double o6 = (u[6] + pd[29]*t85*((t31*t80 + t56*t79) + t14*t81)) + (pd[88]*t86*t85 + pd[89]*t86*(pd[87] + t85));
    const double t87 = (t5*t81 + t26*t80) + t51*t79;
    const double t88 = -((t17*t81 + t34*t80) + t59*t79);
    const double o7 = (u[7] + pd[30]*t87*((t17*t81 + t34*t80) + t59*t79)) + (pd[91]*t88*t87 + pd[92]*t88*(pd[90] + t87));
    const double t89 = (t8*t81 + t27*t80) + t52*t79;
    const double t90 = -((t20*t81 + t37*t80) + t62*t79);
    const double o8 = (u[8] + pd[31]*t89*((t20*t81 + t37*t80) + t62*t79)) + (pd[94]*t90*t89 + pd[95]*t90*(pd[93] + t89));
    const double t91 = (t11*t81 + t28*t80) + t53*t79;
    const double t92 = -((t40*t80 + t23*t81) + t65*t79);
    const double o9 = (u[9] + pd[32]*t91*((t40*t80 + t23*t81) + t65*t79)) + (pd[97]*t92*t91 + pd[98]*t92*(pd[96] + t91));
    const double t93 = pd[86]*x[6] - ((pd[46]*t81 + pd[60]*t80) + pd[74]*t79);
    const double o10 = t93;
    const double t94 = pd[85]*x[7] - ((pd[47]*t81 + pd[61]*t80) + pd[75]*t79);
    const double o11 = t94;
    const double t95 = pd[84]*x[8] - ((pd[48]*t81 + pd[62]*t80) + pd[76]*t79);
    const double o12 = t95;
    const double t96 = pd[83]*x[9] - ((pd[49]*t81 + pd[63]*t80) + pd[77]*t79);
    const double o13 = t96;
    const double o14 = (1.0/2.0)*(-((t81*x[15] + t80*x[16]) + t79*x[17]));
    const double o15 = (1.0/2.0)*(t81*x[14] + t79*x[16] - t80*x[17]);
    const double o16 = (1.0/2.0)*(t81*x[17] + t80*x[14] - t79*x[15]);
    const double o17 = (1.0/2.0)*(t80*x[15] + t79*x[14] - t81*x[16]);
    if (chk == 1) { const double osum = ((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + (o14 + o15)))); if (!(osum - osum == 0.0)) return 3; }
    if (chk == 2) { const double osum = (o14 + o15); if (!(osum - osum == 0.0)) return 3; }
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
    if (vb) {
        vb[0] = t81;
        vb[1] = t80;
        vb[2] = t79;
        vb[3] = t84;
        vb[4] = t83;
        vb[5] = t82;
        vb[6] = t93;
        vb[7] = t94;
        vb[8] = t95;
        vb[9] = t96;
    }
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
    const double t16 = (((pd[24] + pd[25]*(t2*t2)) + (pd[26]*(t5*t5) + pd[27]*(t8*t8))) + ((pd[28]*(t11*t11) + pd[29]*(t12*t12)) + (pd[30]*(t13*t13) + pd[31]*(t14*t14)))) + pd[32]*(t15*t15);
    if (!(t16 > 0.0) || !isfinite(t16)) return 2;
    const double t17 = pd[8]*t0 - pd[9]*t1;
    const double t18 = pd[10]*t3 - pd[11]*t4;
    const double t19 = pd[12]*t6 - pd[13]*t7;
    const double t20 = pd[14]*t9 - pd[15]*t10;
    const double t21 = pd[8]*t1 + pd[9]*t0;
    const double t22 = pd[10]*t4 + pd[11]*t3;
    const double t23 = pd[12]*t7 + pd[13]*t6;
    const double t24 = pd[14]*t10 + pd[15]*t9;
    const double t25 = pd[28]*t20;
    const double t26 = pd[26]*t5;
    const double t27 = pd[25]*t2;
    const double t28 = pd[29]*t21;
    const double t29 = (((pd[33] + t25*t11) + (t18*t26 + t17*t27)) + ((t28*t12 + pd[27]*t8*t19) + (pd[30]*t13*t22 + pd[31]*t23*t14))) + pd[32]*t15*t24;
    const double t30 = 1.0/t16;
    const double t31 = t29*t30;
    const double t32 = (((pd[35] + pd[25]*(t17*t17)) + (pd[26]*(t18*t18) + pd[27]*(t19*t19))) + ((pd[28]*(t20*t20) + pd[29]*(t21*t21)) + (pd[30]*(t22*t22) + pd[31]*(t23*t23)))) + pd[32]*(t24*t24) - t29*t31;
    if (!(t32 > 0.0) || !isfinite(t32)) return 2;
    const double t33 = pd[16]*t0 - pd[17]*t1;
    const double t34 = pd[18]*t3 - pd[19]*t4;
    const double t35 = pd[20]*t6 - pd[21]*t7;
    const double t36 = pd[22]*t9 - pd[23]*t10;
    const double t37 = pd[16]*t1 + pd[17]*t0;
    const double t38 = pd[18]*t4 + pd[19]*t3;
    const double t39 = pd[20]*t7 + pd[21]*t6;
    const double t40 = pd[22]*t10 + pd[23]*t9;
    const double t41 = pd[30]*t38;
    const double t42 = pd[27]*t35;
    const double t43 = pd[32]*t40;
    const double t44 = pd[31]*t39;
    const double t45 = (((pd[34] + t13*t41) + (t8*t42 + t15*t43)) + ((t26*t34 + t27*t33) + (t44*t14 + pd[28]*t36*t11))) + pd[29]*t37*t12;
    const double t46 = t45*t30;
    const double t47 = (((pd[36] + t23*t44) + (t22*t41 + t25*t36)) + ((t19*t42 + t24*t43) + (t28*t37 + pd[25]*t17*t33))) + pd[26]*t18*t34 - t29*t46;
    const double t48 = 1.0/t32;
    const double t49 = t47*t48;
    const double t50 = (((pd[37] + pd[25]*(t33*t33)) + (pd[26]*(t34*t34) + pd[27]*(t35*t35))) + ((pd[28]*(t36*t36) + pd[29]*(t37*t37)) + (pd[30]*(t38*t38) + pd[31]*(t39*t39)))) + pd[32]*(t40*t40) - (t45*t46 + t47*t49);
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = ((x[0] + pd[39]*t1) + (pd[41]*t4 + pd[43]*t7)) + pd[45]*t10 - ((((pd[38]*t0 + pd[40]*t3) + (pd[42]*t6 + pd[44]*t9)) + ((pd[46]*x[6] + pd[47]*x[7]) + (pd[48]*x[8] + pd[49]*x[9]))) + (pd[50]*x[4] + pd[51]*x[5]));
    const double t52 = ((x[1] + pd[53]*t1) + (pd[55]*t4 + pd[57]*t7)) + pd[59]*t10 - ((((pd[52]*t0 + pd[54]*t3) + (pd[56]*t6 + pd[58]*t9)) + ((pd[60]*x[6] + pd[61]*x[7]) + (pd[62]*x[8] + pd[63]*x[9]))) + ((pd[64]*x[3] + pd[65]*x[5]) + t51*t31));
    const double t53 = 1.0/t50;
    const double t54 = ((x[2] + pd[67]*t1) + (pd[69]*t4 + pd[71]*t7)) + pd[73]*t10 - ((((pd[66]*t0 + pd[68]*t3) + (pd[70]*t6 + pd[72]*t9)) + ((pd[74]*x[6] + pd[75]*x[7]) + (pd[76]*x[8] + pd[77]*x[9]))) + ((pd[78]*x[3] + pd[79]*x[4]) + (t51*t46 + t52*t49)));
    const double t55 = t53*t54;
    const double t56 = t52*t48 - t49*t55;
    const double t57 = t51*t30 - (t31*t56 + t46*t55);
    const double o0 = t57;
    const double o1 = t56;
    const double o2 = t55;
    const double t58 = pd[82]*x[3] - (pd[64]*t56 + pd[78]*t55);
    const double o3 = t58;
    const double t59 = pd[81]*x[4] - (pd[50]*t57 + pd[79]*t55);
    const double o4 = t59;
    const double t60 = pd[80]*x[5] - (pd[51]*t57 + pd[65]*t56);
    const double o5 = t60;
    const double t61 = pd[86]*x[6] - ((pd[46]*t57 + pd[60]*t56) + pd[74]*t55);
    const double o6 = t61;
    const double t62 = pd[85]*x[7] - ((pd[47]*t57 + pd[61]*t56) + pd[75]*t55);
    const double o7 = t62;
    const double t63 = pd[84]*x[8] - ((pd[48]*t57 + pd[62]*t56) + pd[76]*t55);
    const double o8 = t63;
    const double t64 = pd[83]*x[9] - ((pd[49]*t57 + pd[63]*t56) + pd[77]*t55);
    const double o9 = t64;
    if (chk) { const double osum = ((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (o8 + o9)); if (!(osum - osum == 0.0)) return 3; }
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
    const double t4 = p[0];
    if (!(t4 > 0.0) || !isfinite(t4)) return 2;
    const double t5 = p[0];
    if (!(t5 > 0.0) || !isfinite(t5)) return 2;
    const double t6 = p[0];
    if (!(t6 > 0.0) || !isfinite(t6)) return 2;
    const double t7 = cos(x[13]);
    const double t8 = p[51]*p[47] - p[50]*p[48];
    const double t9 = sin(x[13]);
    const double t10 = t7*p[46] - t8*t9;
    const double t11 = (t10*t10);
    const double t12 = cos(x[12]);
    const double t13 = p[39]*p[35] - p[38]*p[36];
    const double t14 = sin(x[12]);
    const double t15 = t12*p[34] - t13*t14;
    const double t16 = (t15*t15);
    const double t17 = cos(x[11]);
    const double t18 = p[27]*p[23] - p[26]*p[24];
    const double t19 = sin(x[11]);
    const double t20 = t17*p[22] - t18*t19;
    const double t21 = (t20*t20);
    const double t22 = t13*t12;
    const double t23 = t14*p[34];
    const double t24 = t22 + t23;
    const double t25 = (t24*t24);
    const double t26 = cos(x[10]);
    const double t27 = p[15]*p[11] - p[14]*p[12];
    const double t28 = sin(x[10]);
    const double t29 = t26*p[10] - t27*t28;
    const double t30 = (t29*t29);
    const double t31 = (p[37]*p[37]);
    const double t32 = (p[49]*p[49]);
    const double t33 = (p[25]*p[25]);
    const double t34 = (p[13]*p[13]);
    const double t35 = t18*t17;
    const double t36 = t19*p[22];
    const double t37 = t35 + t36;
    const double t38 = (t37*t37);
    const double t39 = t27*t26;
    const double t40 = t28*p[10];
    const double t41 = t39 + t40;
    const double t42 = (t41*t41);
    const double t43 = t8*t7;
    const double t44 = t9*p[46];
    const double t45 = t43 + t44;
    const double t46 = (t45*t45);
    const double t47 = p[19]*p[13];
    const double t48 = t47 + p[17]*p[13];
    const double t49 = 1.0/t0;
    const double t50 = t48*t49;
    const double t51 = 1.0/t1;
    const double t52 = p[31]*p[25] + p[29]*p[25];
    const double t53 = t51*t52;
    const double t54 = p[43]*p[37];
    const double t55 = t54 + p[41]*p[37];
    const double t56 = 1.0/t2;
    const double t57 = t55*t56;
    const double t58 = p[55]*p[49] + p[53]*p[49];
    const double t59 = 1.0/t3;
    const double t60 = t58*t59;
    const double t61 = -p[3];
    const double t62 = 1.0/t5;
    const double t63 = t61*t62;
    const double t64 = 1.0/t6;
    const double t65 = t64*p[2];
    const double t66 = ((((p[4] + t11*p[54]) + (t11*p[52] + t16*p[42])) + ((t16*p[40] + t21*p[30]) + (t21*p[28] + t25*p[44]))) + (((t25*p[41] + t30*p[18]) + (t30*p[16] + t31*p[43])) + ((t31*p[41] + t32*p[55]) + (t32*p[53] + t33*p[31])))) + ((((t33*p[29] + t34*p[19]) + (t34*p[17] + t38*p[32])) + ((t38*p[29] + t42*p[20]) + (t42*p[17] + t46*p[56]))) + t46*p[53]) - (((t48*t50 + t53*t52) + (t55*t57 + t58*t60)) + (t61*t63 + t65*p[2]));
    if (!(t66 > 0.0) || !isfinite(t66)) return 2;
    const double t67 = p[37]*p[36] - p[39]*p[34];
    const double t68 = t12*p[35] - t14*t67;
    const double t69 = (t68*t68);
    const double t70 = p[49]*p[48] - p[51]*p[46];
    const double t71 = t7*p[47] - t9*t70;
    const double t72 = (t71*t71);
    const double t73 = p[13]*p[12] - p[15]*p[10];
    const double t74 = t26*p[11] - t28*t73;
    const double t75 = (t74*t74);
    const double t76 = t12*t67;
    const double t77 = t14*p[35];
    const double t78 = t76 + t77;
    const double t79 = (t78*t78);
    const double t80 = p[25]*p[24] - p[27]*p[22];
    const double t81 = t17*p[23] - t19*t80;
    const double t82 = (t81*t81);
    const double t83 = (p[26]*p[26]);
    const double t84 = (p[38]*p[38]);
    const double t85 = (p[14]*p[14]);
    const double t86 = t26*t73;
    const double t87 = t28*p[11];
    const double t88 = t86 + t87;
    const double t89 = (t88*t88);
    const double t90 = (p[50]*p[50]);
    const double t91 = t17*t80;
    const double t92 = t19*p[23];
    const double t93 = t91 + t92;
    const double t94 = (t93*t93);
    const double t95 = t7*t70;
    const double t96 = t9*p[47];
    const double t97 = t95 + t96;
    const double t98 = (t97*t97);
    const double t99 = p[29]*p[26];
    const double t100 = p[31]*p[26];
    const double t101 = t99 + t100;
    const double t102 = t101*t51;
    const double t103 = p[43]*p[38];
    const double t104 = p[41]*p[38];
    const double t105 = t103 + t104;
    const double t106 = t105*t56;
    const double t107 = p[17]*p[14];
    const double t108 = p[19]*p[14];
    const double t109 = t107 + t108;
    const double t110 = t109*t49;
    const double t111 = p[53]*p[50];
    const double t112 = p[55]*p[50];
    const double t113 = t111 + t112;
    const double t114 = t113*t59;
    const double t115 = 1.0/t4;
    const double t116 = t115*p[3];
    const double t117 = -p[1];
    const double t118 = t117*t64;
    const double t119 = t41*t88;
    const double t120 = t45*t97;
    const double t121 = t20*p[30];
    const double t122 = t20*p[28];
    const double t123 = t15*t68;
    const double t124 = t29*t74;
    const double t125 = t10*t71;
    const double t126 = t24*t78;
    const double t127 = t37*t93;
    const double t128 = ((((p[5] + t47*p[14]) + (t107*p[13] + t111*p[49])) + ((t112*p[49] + t99*p[25]) + (t100*p[25] + t119*p[20]))) + (((t119*p[17] + t120*p[56]) + (t120*p[53] + t81*t121)) + ((t81*t122 + t123*p[42]) + (t123*p[40] + t124*p[18])))) + ((((t124*p[16] + t125*p[54]) + (t125*p[52] + t54*p[38])) + ((t126*p[44] + t126*p[41]) + (t127*p[32] + t127*p[29]))) + t104*p[37]) - (((t48*t110 + t102*t52) + (t55*t106 + t58*t114)) + t118*p[2]);
    const double t129 = 1.0/t66;
    const double t130 = t128*t129;
    const double t131 = ((((p[7] + t69*p[42]) + (t69*p[40] + t72*p[54])) + ((t72*p[52] + t75*p[18]) + (t75*p[16] + t79*p[44]))) + (((t79*p[41] + t82*p[30]) + (t82*p[28] + t83*p[31])) + ((t83*p[29] + t84*p[43]) + (t84*p[41] + t85*p[19])))) + ((((t85*p[17] + t89*p[20]) + (t89*p[17] + t90*p[55])) + ((t90*p[53] + t94*p[32]) + (t94*p[29] + t98*p[56]))) + t98*p[53]) - (((t101*t102 + t105*t106) + (t109*t110 + t113*t114)) + ((t116*p[3] + t117*t118) + t128*t130));
    if (!(t131 > 0.0) || !isfinite(t131)) return 2;
    const double t132 = p[38]*p[34] - p[37]*p[35];
    const double t133 = t12*p[36] - t14*t132;
    const double t134 = (t133*t133);
    const double t135 = p[50]*p[46] - p[49]*p[47];
    const double t136 = t7*p[48] - t9*t135;
    const double t137 = (t136*t136);
    const double t138 = (p[15]*p[15]);
    const double t139 = p[14]*p[10] - p[13]*p[11];
    const double t140 = t26*t139;
    const double t141 = t28*p[12];
    const double t142 = t140 + t141;
    const double t143 = (t142*t142);
    const double t144 = t26*p[12] - t28*t139;
    const double t145 = (t144*t144);
    const double t146 = p[26]*p[22] - p[25]*p[23];
    const double t147 = t17*p[24] - t146*t19;
    const double t148 = (t147*t147);
    const double t149 = (p[51]*p[51]);
    const double t150 = (p[39]*p[39]);
    const double t151 = (p[27]*p[27]);
    const double t152 = t12*t132;
    const double t153 = t14*p[36];
    const double t154 = t152 + t153;
    const double t155 = (t154*t154);
    const double t156 = t7*t135;
    const double t157 = t9*p[48];
    const double t158 = t156 + t157;
    const double t159 = (t158*t158);
    const double t160 = t146*t17;
    const double t161 = t19*p[24];
    const double t162 = t160 + t161;
    const double t163 = (t162*t162);
    const double t164 = p[29]*p[27];
    const double t165 = p[31]*p[27];
    const double t166 = t164 + t165;
    const double t167 = t166*t51;
    const double t168 = p[41]*p[39];
    const double t169 = t168 + p[43]*p[39];
    const double t170 = t169*t56;
    const double t171 = p[53]*p[51];
    const double t172 = p[55]*p[51];
    const double t173 = t171 + t172;
    const double t174 = t173*t59;
    const double t175 = p[17]*p[15];
    const double t176 = t175 + p[19]*p[15];
    const double t177 = t176*t49;
    const double t178 = -p[2];
    const double t179 = t178*t115;
    const double t180 = t62*p[1];
    const double t181 = t154*p[44];
    const double t182 = t133*p[42];
    const double t183 = t144*t29;
    const double t184 = t162*t37;
    const double t185 = t133*p[40];
    const double t186 = t154*p[41];
    const double t187 = t45*t158;
    const double t188 = t10*t136;
    const double t189 = t41*t142;
    const double t190 = ((((p[6] + t47*p[15]) + (t181*t24 + t182*t15)) + ((t183*p[18] + t183*p[16]) + (t147*t121 + t147*t122))) + (((t168*p[37] + t184*p[32]) + (t184*p[29] + t185*t15)) + ((t186*t24 + t171*p[49]) + (t172*p[49] + t175*p[13])))) + ((((t164*p[25] + t165*p[25]) + (t54*p[39] + t187*p[56])) + ((t187*p[53] + t188*p[54]) + (t188*p[52] + t189*p[20]))) + t189*p[17]) - (((t48*t177 + t167*t52) + (t55*t170 + t58*t174)) + t61*t180);
    const double t191 = t190*t129;
    const double t192 = t97*t158;
    const double t193 = t71*p[52];
    const double t194 = t88*t142;
    const double t195 = t144*t74;
    const double t196 = t147*t81;
    const double t197 = t162*t93;
    const double t198 = ((((p[8] + t103*p[39]) + (t181*t78 + t182*t68)) + ((t168*p[38] + t185*t68) + (t186*t78 + t192*p[56]))) + (((t192*p[53] + t193*t136) + (t194*p[20] + t194*p[17])) + ((t195*p[18] + t195*p[16]) + (t196*p[30] + t196*p[28])))) + ((((t197*p[32] + t197*p[29]) + (t171*p[50] + t172*p[50])) + ((t108*p[15] + t175*p[14]) + (t164*p[26] + t165*p[26]))) + t71*t136*p[54]) - (((t101*t167 + t105*t170) + (t109*t177 + t113*t174)) + (t179*p[3] + t128*t191));
    const double t199 = 1.0/t131;
    const double t200 = t198*t199;
    const double t201 = ((((p[9] + t134*p[42]) + (t134*p[40] + t137*p[54])) + ((t137*p[52] + t138*p[19]) + (t138*p[17] + t143*p[20]))) + (((t143*p[17] + t145*p[18]) + (t145*p[16] + t148*p[30])) + ((t148*p[28] + t149*p[55]) + (t149*p[53] + t150*p[43])))) + ((((t150*p[41] + t151*p[31]) + (t151*p[29] + t155*p[44])) + ((t155*p[41] + t159*p[56]) + (t159*p[53] + t163*p[32]))) + t163*p[29]) - (((t166*t167 + t169*t170) + (t173*t174 + t176*t177)) + ((t178*t179 + t180*p[1]) + (t190*t191 + t198*t200)));
    if (!(t201 > 0.0) || !isfinite(t201)) return 2;
    const double t202 = 1.0/t201;
    const double t203 = p[16]*p[21];
    const double t204 = p[28]*p[33];
    const double t205 = p[52]*p[57];
    const double t206 = p[40]*p[45];
    const double t207 = x[0] - ((((t204*t20 + t203*t29) + (t205*t10 + t206*t15)) + ((t53*x[7] + t57*x[8]) + (t60*x[9] + t63*x[4]))) + (t65*x[5] + t50*x[6]));
    const double t208 = x[1] - ((((t193*p[57] + t204*t81) + (t203*t74 + t206*t68)) + ((t102*x[7] + t106*x[8]) + (t114*x[9] + t116*x[3]))) + ((t118*x[5] + t130*t207) + t110*x[6]));
    const double t209 = x[2] - ((((t144*t203 + t147*t204) + (t185*p[45] + t205*t136)) + ((t167*x[7] + t170*x[8]) + (t174*x[9] + t179*x[3]))) + ((t180*x[4] + t191*t207) + (t200*t208 + t177*x[6])));
    const double t210 = t202*t209;
    const double t211 = t199*t208 - t200*t210;
    const double t212 = t129*t207 - (t130*t211 + t191*t210);
    const double t213 = t64*x[5] - (t65*t212 + t118*t211);
    const double t214 = t62*x[4] - (t63*t212 + t180*t210);
    const double o0 = (u[0] + x[1]*t210) + x[4]*t213 - (x[2]*t211 + x[5]*t214);
    const double t215 = t115*x[3] - (t116*t211 + t179*t210);
    const double o1 = (u[1] + x[2]*t212) + x[5]*t215 - (x[0]*t210 + x[3]*t213);
    const double o2 = (u[2] + x[0]*t211) + x[3]*t214 - (x[1]*t212 + x[4]*t215);
    const double o3 = u[3] + t210*x[4] - t211*x[5];
    const double o4 = u[4] + t212*x[5] - t210*x[3];
    const double o5 = u[5] + t211*x[3] - t212*x[4];
    const double t216 = (t144*t210 + t29*t212) + t74*t211;
    const double t217 = t216*((t41*t212 + t88*t211) + t142*t210);
    const double t218 = -((t41*t212 + t88*t211) + t142*t210);
    const double o6 = ((u[6] + t217*p[20]) + (t217*p[17] + t216*t218*p[18])) + t218*p[16]*(t216 + p[21]);
    const double t219 = (t147*t210 + t20*t212) + t81*t211;
    const double t220 = t219*((t162*t210 + t37*t212) + t93*t211);
    const double t221 = -((t162*t210 + t37*t212) + t93*t211);
    const double o7 = ((u[7] + t220*p[32]) + (t220*p[29] + t219*t221*p[30])) + t221*p[28]*(t219 + p[33]);
    const double t222 = (t133*t210 + t15*t212) + t68*t211;
    const double t223 = t222*((t154*t210 + t24*t212) + t78*t211);
    const double t224 = -((t154*t210 + t24*t212) + t78*t211);
    const double o8 = ((u[8] + t223*p[44]) + (t223*p[41] + t222*t224*p[42])) + t224*p[40]*(t222 + p[45]);
    const double t225 = (t10*t212 + t71*t211) + t136*t210;
    const double t226 = t225*((t45*t212 + t97*t211) + t158*t210);
    const double t227 = -((t45*t212 + t97*t211) + t158*t210);
    const double o9 = ((u[9] + t226*p[56]) + (t226*p[53] + t225*t227*p[54])) + t227*p[52]*(t225 + p[57]);
    const double t228 = t49*x[6] - ((t50*t212 + t110*t211) + t177*t210);
    const double o10 = t228;
    const double t229 = t51*x[7] - ((t53*t212 + t102*t211) + t167*t210);
    const double o11 = t229;
    const double t230 = t56*x[8] - ((t57*t212 + t106*t211) + t170*t210);
    const double o12 = t230;
    const double t231 = t59*x[9] - ((t60*t212 + t114*t211) + t174*t210);
    const double o13 = t231;
    const double o14 = (1.0/2.0)*(-((t212*x[15] + t211*x[16]) + t210*x[17]));
    const double o15 = (1.0/2.0)*(t212*x[14] + t210*x[16] - t211*x[17]);
    const double o16 = (1.0/2.0)*(t212*x[17] + t211*x[14] - t210*x[15]);
    const double o17 = (1.0/2.0)*(t211*x[15] + t210*x[14] - t212*x[16]);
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
    const double a16 = (p[49]*p[49]);
    const double a17 = p[39]*p[35] - p[38]*p[36];
    const double a18 = cos(x[12]);
    const double a19 = sin(x[12]);
    const double a20 = a17*a18 + a19*p[34];
    const double a21 = (a20*a20);
    const double a22 = (p[37]*p[37]);
    const double a23 = (p[25]*p[25]);
    const double a24 = (p[13]*p[13]);
    const double a25 = p[27]*p[23] - p[26]*p[24];
    const double a26 = cos(x[11]);
    const double a27 = sin(x[11]);
    const double a28 = a25*a26 + a27*p[22];
    const double a29 = (a28*a28);
    const double a30 = p[51]*p[47] - p[50]*p[48];
    const double a31 = cos(x[13]);
    const double a32 = sin(x[13]);
    const double a33 = a30*a31 + a32*p[46];
    const double a34 = (a33*a33);
    const double a35 = p[15]*p[11] - p[14]*p[12];
    const double a36 = cos(x[10]);
    const double a37 = sin(x[10]);
    const double a38 = a35*a36 + a37*p[10];
    const double a39 = (a38*a38);
    const double a40 = a31*p[46] - a30*a32;
    const double a41 = (a40*a40);
    const double a42 = a36*p[10] - a35*a37;
    const double a43 = (a42*a42);
    const double a44 = a26*p[22] - a25*a27;
    const double a45 = (a44*a44);
    const double a46 = a18*p[34] - a17*a19;
    const double a47 = (a46*a46);
    const double a48 = p[25]*p[24] - p[27]*p[22];
    const double a49 = a26*a48 + a27*p[23];
    const double a50 = a28*a49;
    const double a51 = p[13]*p[12] - p[15]*p[10];
    const double a52 = a36*a51 + a37*p[11];
    const double a53 = a52*p[17];
    const double a54 = p[49]*p[48] - p[51]*p[46];
    const double a55 = a31*a54 + a32*p[47];
    const double a56 = a33*p[53];
    const double a57 = p[37]*p[36] - p[39]*p[34];
    const double a58 = a18*a57 + a19*p[35];
    const double a59 = a20*a58;
    const double a60 = a33*p[56];
    const double a61 = a36*p[11] - a37*a51;
    const double a62 = a42*a61;
    const double a63 = a31*p[47] - a32*a54;
    const double a64 = a40*a63;
    const double a65 = a26*p[23] - a27*a48;
    const double a66 = a44*a65;
    const double a67 = a18*p[35] - a19*a57;
    const double a68 = a46*a67;
    const double a69 = p[38]*p[34] - p[37]*p[35];
    const double a70 = a18*a69 + a19*p[36];
    const double a71 = a20*a70;
    const double a72 = p[14]*p[10] - p[13]*p[11];
    const double a73 = a36*a72 + a37*p[12];
    const double a74 = p[50]*p[46] - p[49]*p[47];
    const double a75 = a31*a74 + a32*p[48];
    const double a76 = p[26]*p[22] - p[25]*p[23];
    const double a77 = a26*a76 + a27*p[24];
    const double a78 = a77*p[32];
    const double a79 = a73*p[20];
    const double a80 = a36*p[12] - a37*a72;
    const double a81 = a42*a80;
    const double a82 = a77*p[29];
    const double a83 = a31*p[48] - a32*a74;
    const double a84 = a40*a83;
    const double a85 = a26*p[24] - a27*a76;
    const double a86 = a44*a85;
    const double a87 = a18*p[36] - a19*a69;
    const double a88 = a46*a87;
    const double a89 = (p[50]*p[50]);
    const double a90 = (p[38]*p[38]);
    const double a91 = (p[26]*p[26]);
    const double a92 = (a55*a55);
    const double a93 = (a52*a52);
    const double a94 = (a58*a58);
    const double a95 = (p[14]*p[14]);
    const double a96 = (a67*a67);
    const double a97 = (a63*a63);
    const double a98 = (a49*a49);
    const double a99 = (a61*a61);
    const double a100 = (a65*a65);
    const double a101 = a55*a75;
    const double a102 = a58*a70;
    const double a103 = a63*a83;
    const double a104 = a67*a87;
    const double a105 = a61*a80;
    const double a106 = a65*a85;
    const double a107 = (p[51]*p[51]);
    const double a108 = (a75*a75);
    const double a109 = (a70*a70);
    const double a110 = (p[39]*p[39]);
    const double a111 = (a77*a77);
    const double a112 = (a73*a73);
    const double a113 = (p[15]*p[15]);
    const double a114 = (a80*a80);
    const double a115 = (p[27]*p[27]);
    const double a116 = (a85*a85);
    const double a117 = (a87*a87);
    const double a118 = (a83*a83);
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
    L[16] = p[0];
    L[17] = p[3];
    L[18] = -p[2];
    L[19] = p[0];
    L[20] = -p[3];
    L[21] = p[1];
    L[22] = p[0];
    L[23] = p[2];
    L[24] = -p[1];
    L[25] = ((((p[4] + a16*p[55]) + (a16*p[53] + a21*p[44])) + ((a21*p[41] + a22*p[43]) + (a22*p[41] + a23*p[31]))) + (((a23*p[29] + a24*p[19]) + (a24*p[17] + a29*p[32])) + ((a29*p[29] + a34*p[56]) + (a34*p[53] + a39*p[20])))) + ((((a39*p[17] + a41*p[54]) + (a41*p[52] + a43*p[18])) + ((a43*p[16] + a45*p[30]) + (a45*p[28] + a47*p[42]))) + a47*p[40]);
    L[26] = ((((p[5] + a0*p[14]) + (a12*p[50] + a13*p[49])) + ((a2*p[13] + a38*a53) + (a4*p[25] + a5*p[25]))) + (((a50*p[32] + a50*p[29]) + (a55*a56 + a55*a60)) + ((a59*p[44] + a59*p[41]) + (a62*p[18] + a62*p[16])))) + ((((a64*p[54] + a64*p[52]) + (a66*p[30] + a66*p[28])) + ((a68*p[42] + a68*p[40]) + (a8*p[38] + a9*p[38]))) + a38*a52*p[20]);
    L[27] = ((((p[6] + a0*p[15]) + (a14*p[49] + a15*p[49])) + ((a28*a78 + a28*a82) + (a3*p[13] + a38*a79))) + (((a56*a75 + a6*p[25]) + (a60*a75 + a7*p[25])) + ((a71*p[44] + a71*p[41]) + (a8*p[39] + a81*p[18])))) + ((((a81*p[16] + a84*p[54]) + (a84*p[52] + a86*p[30])) + ((a86*p[28] + a88*p[42]) + (a88*p[40] + a9*p[39]))) + a38*a73*p[17]);
    L[28] = ((((p[7] + a100*p[30]) + (a100*p[28] + a89*p[55])) + ((a89*p[53] + a90*p[43]) + (a90*p[41] + a91*p[31]))) + (((a91*p[29] + a92*p[56]) + (a92*p[53] + a93*p[20])) + ((a93*p[17] + a94*p[44]) + (a94*p[41] + a95*p[19])))) + ((((a95*p[17] + a96*p[42]) + (a96*p[40] + a97*p[54])) + ((a97*p[52] + a98*p[32]) + (a98*p[29] + a99*p[18]))) + a99*p[16]);
    L[29] = ((((p[8] + a1*p[15]) + (a10*p[39] + a101*p[56])) + ((a101*p[53] + a102*p[44]) + (a102*p[41] + a103*p[54]))) + (((a103*p[52] + a104*p[42]) + (a104*p[40] + a105*p[18])) + ((a105*p[16] + a106*p[30]) + (a106*p[28] + a11*p[39])))) + ((((a14*p[50] + a15*p[50]) + (a3*p[14] + a4*p[27])) + ((a49*a78 + a49*a82) + (a52*a79 + a53*a73))) + a7*p[26]);
    L[30] = ((((p[9] + a107*p[55]) + (a107*p[53] + a108*p[56])) + ((a108*p[53] + a109*p[44]) + (a109*p[41] + a110*p[43]))) + (((a110*p[41] + a111*p[32]) + (a111*p[29] + a112*p[20])) + ((a112*p[17] + a113*p[19]) + (a113*p[17] + a114*p[18])))) + ((((a114*p[16] + a115*p[31]) + (a115*p[29] + a116*p[30])) + ((a116*p[28] + a117*p[42]) + (a117*p[40] + a118*p[54]))) + a118*p[52]);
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
    rc = pyramid4_check_pd_(pd, PYRAMID4_PD_NONE_, PYRAMID4_NPD);
    /* x and u are scanned only if the program fails: each entry is read and every operation
     * carries NaN and Inf along, so a non-finite one fails a check (code 2 or 3, nothing written) */
    if (rc == 2 && (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU))) return 1;
    if (rc) return rc;
    rc = pyramid4_rhs_core_(x, u, pd, xdot, 1, 0);
    if (rc == 0) return 0;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU)) return 1;
    if (!pyramid4_finite_(pd, PYRAMID4_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as pyramid4_rhs does */
    return rc == 3 ? pyramid4_rhs_core_(x, u, pd, xdot, 0, 0) : rc;
}

/* the velocities the rhs core computes (pyramid4_rhs_prepared_vbar), then -1 */
const int pyramid4_rhs_vbar_slot[PYRAMID4_RHS_NVBAR + 1] = {
    0,
    1,
    2,
    3,
    4,
    5,
    6,
    7,
    8,
    9,
    -1
};

/* what pyramid4_rhs_prepared checks of (u, pd) on every call, checked once: 0 if
 * pyramid4_rhs_prepared_vbar(x, u, pd) returns what pyramid4_rhs_prepared(x, u, pd) returns
 * (code and xdot) at every x, else the code pyramid4_rhs_prepared returns at a finite x
 * (PYRAMID4_ERR_ABI, 1 u or an entry of pd non-finite, 2 a parameter-only pivot not > 0) */
int pyramid4_rhs_vbar_check(const double *restrict u, const double *restrict pd)
{
    if (!pyramid4_abi_ok_(pd)) return PYRAMID4_ERR_ABI;
    if (!pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(pd, PYRAMID4_NPD)) return 1;
    return pyramid4_check_pd_(pd, PYRAMID4_NPD, PYRAMID4_NPD);
}

/* pyramid4_rhs_prepared for (u, pd) that pyramid4_rhs_vbar_check accepted: per call only x is
 * checked (1 if not finite); the same code and xdot, and on 0 the velocities the rhs computes,
 * vbar[pyramid4_rhs_vbar_slot[j]], j < PYRAMID4_RHS_NVBAR (the other entries not written) */
int pyramid4_rhs_prepared_vbar(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict vbar)
{
    /* x is scanned only if the program fails (as in pyramid4_rhs_prepared): each entry is read
     * and every operation carries NaN and Inf along, so a non-finite one fails a check (code 2
     * or 3, nothing written); u and pd are finite (pyramid4_rhs_vbar_check) */
    int rc = pyramid4_rhs_core_(x, u, pd, xdot, 2, vbar);
    if (rc == 0) return 0;
    if (!pyramid4_finite_(x, PYRAMID4_NX)) return 1;
    /* finite inputs, non-finite result (overflow): written, as pyramid4_rhs_prepared does */
    return rc == 3 ? pyramid4_rhs_core_(x, u, pd, xdot, 0, vbar) : rc;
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
    Phi[33] = L[16];
    Phi[13] = L[17];
    Phi[31] = L[17];
    Phi[23] = L[18];
    Phi[32] = L[18];
    Phi[44] = L[19];
    Phi[4] = L[20];
    Phi[40] = L[20];
    Phi[24] = L[21];
    Phi[42] = L[21];
    Phi[55] = L[22];
    Phi[5] = L[23];
    Phi[50] = L[23];
    Phi[15] = L[24];
    Phi[51] = L[24];
    Phi[0] = L[25];
    Phi[10] = L[26];
    Phi[1] = L[26];
    Phi[20] = L[27];
    Phi[2] = L[27];
    Phi[11] = L[28];
    Phi[21] = L[29];
    Phi[12] = L[29];
    Phi[22] = L[30];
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
    const double t5 = (vb[0]*(t2*p[34] - t1*t4) + vb[1]*(t2*p[35] - t1*t3)) + vb[2]*(t2*p[36] - t0*t1);
    const double t6 = p[14]*p[10] - p[13]*p[11];
    const double t7 = cos(x[10]);
    const double t8 = sin(x[10]);
    const double t9 = p[13]*p[12] - p[15]*p[10];
    const double t10 = p[15]*p[11] - p[14]*p[12];
    const double t11 = (1.0/2.0)*(((vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11])) + vb[2]*(t6*t7 + t8*p[12]))*((vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11])) + vb[2]*(t6*t7 + t8*p[12])));
    const double t12 = p[26]*p[22] - p[25]*p[23];
    const double t13 = sin(x[11]);
    const double t14 = cos(x[11]);
    const double t15 = p[25]*p[24] - p[27]*p[22];
    const double t16 = p[27]*p[23] - p[26]*p[24];
    const double t17 = (vb[0]*(t14*p[22] - t13*t16) + vb[1]*(t14*p[23] - t13*t15)) + vb[2]*(t14*p[24] - t12*t13);
    const double t18 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t19 = (vb[0]*(t7*p[10] - t10*t8) + vb[1]*(t7*p[11] - t8*t9)) + vb[2]*(t7*p[12] - t6*t8);
    const double t20 = p[50]*p[46] - p[49]*p[47];
    const double t21 = sin(x[13]);
    const double t22 = cos(x[13]);
    const double t23 = p[49]*p[48] - p[51]*p[46];
    const double t24 = p[51]*p[47] - p[50]*p[48];
    const double t25 = (vb[0]*(t22*p[46] - t21*t24) + vb[1]*(t22*p[47] - t21*t23)) + vb[2]*(t22*p[48] - t20*t21);
    const double t26 = (1.0/2.0)*(((vb[9] + p[49]*vb[0]) + (p[50]*vb[1] + p[51]*vb[2]))*((vb[9] + p[49]*vb[0]) + (p[50]*vb[1] + p[51]*vb[2])));
    const double t27 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
    const double t28 = (1.0/2.0)*(((vb[0]*(t13*p[22] + t14*t16) + vb[1]*(t13*p[23] + t14*t15)) + vb[2]*(t12*t14 + t13*p[24]))*((vb[0]*(t13*p[22] + t14*t16) + vb[1]*(t13*p[23] + t14*t15)) + vb[2]*(t12*t14 + t13*p[24])));
    const double t29 = (1.0/2.0)*(((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    const double t30 = (1.0/2.0)*(((vb[0]*(t1*p[34] + t2*t4) + vb[1]*(t1*p[35] + t2*t3)) + vb[2]*(t0*t2 + t1*p[36]))*((vb[0]*(t1*p[34] + t2*t4) + vb[1]*(t1*p[35] + t2*t3)) + vb[2]*(t0*t2 + t1*p[36])));
    const double t31 = (1.0/2.0)*(((vb[0]*(t21*p[46] + t22*t24) + vb[1]*(t21*p[47] + t22*t23)) + vb[2]*(t20*t22 + t21*p[48]))*((vb[0]*(t21*p[46] + t22*t24) + vb[1]*(t21*p[47] + t22*t23)) + vb[2]*(t20*t22 + t21*p[48])));
    TV[0] = ((((t11*p[20] + t11*p[17]) + (t18*p[43] + t18*p[41])) + ((t26*p[55] + t26*p[53]) + (t27*p[31] + t27*p[29]))) + (((t28*p[32] + t28*p[29]) + (t29*p[19] + t29*p[17])) + ((t30*p[44] + t30*p[41]) + (t31*p[56] + t31*p[53])))) + (((((1.0/2.0)*p[18]*(t19*t19) + (1.0/2.0)*p[30]*(t17*t17)) + ((1.0/2.0)*p[42]*(t5*t5) + (1.0/2.0)*p[54]*(t25*t25))) + (((1.0/2.0)*p[16]*((t19 + p[21])*(t19 + p[21])) + (1.0/2.0)*p[28]*((t17 + p[33])*(t17 + p[33]))) + ((1.0/2.0)*p[40]*((t5 + p[45])*(t5 + p[45])) + (1.0/2.0)*p[52]*((t25 + p[57])*(t25 + p[57]))))) + ((((1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4]) + (1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5])) + ((1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]))) + ((1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]))));
    TV[1] = 0;
    return 0;
}

int pyramid4_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + PYRAMID4_NWORK0_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    P[0] = (((vb[6]*u[6] + vb[7]*u[7]) + (vb[8]*u[8] + vb[9]*u[9])) + ((u[3]*vb[3] + u[4]*vb[4]) + (u[5]*vb[5] + u[0]*vb[0]))) + (u[1]*vb[1] + u[2]*vb[2]);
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
    const double t124 = (t12*vb[0] + t28*vb[1]) + t39*vb[2];
    const double t125 = t124 + p[57];
    const double t126 = (t22*vb[0] + t33*vb[1]) + t41*vb[2];
    const double t127 = t126 + p[21];
    const double t128 = (t17*vb[0] + t25*vb[1]) + t35*vb[2];
    const double t129 = t128 + p[45];
    const double t130 = (t30*vb[1] + t37*vb[2]) + t6*vb[0];
    const double t131 = t130 + p[33];
    const double t132 = (1.0/2.0)*(((t47*vb[0] + t63*vb[1]) + t86*vb[2])*((t47*vb[0] + t63*vb[1]) + t86*vb[2]));
    const double t133 = (1.0/2.0)*(((t43*vb[0] + t58*vb[1]) + t79*vb[2])*((t43*vb[0] + t58*vb[1]) + t79*vb[2]));
    const double t134 = (1.0/2.0)*(((vb[9] + p[49]*vb[0]) + (p[50]*vb[1] + p[51]*vb[2]))*((vb[9] + p[49]*vb[0]) + (p[50]*vb[1] + p[51]*vb[2])));
    const double t135 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t136 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
    const double t137 = (1.0/2.0)*(((t45*vb[0] + t61*vb[1]) + t81*vb[2])*((t45*vb[0] + t61*vb[1]) + t81*vb[2]));
    const double t138 = (1.0/2.0)*(((t49*vb[0] + t65*vb[1]) + t83*vb[2])*((t49*vb[0] + t65*vb[1]) + t83*vb[2]));
    const double t139 = (1.0/2.0)*(((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    y[0] = vb[0];
    y[1] = vb[1];
    y[2] = vb[2];
    y[3] = vb[6];
    y[4] = vb[7];
    y[5] = vb[8];
    y[6] = vb[9];
    y[7] = ((t0*p[37] + t1*p[13]) + (t12*t13 + t18*p[45])) + ((t2*p[49] + t22*t23) + (t6*t7 + t8*p[25]));
    y[8] = ((t0*p[38] + t1*p[14]) + (t13*t28 + t2*p[50])) + ((t23*t33 + t25*t26) + (t31*p[33] + t8*p[26]));
    y[9] = ((t0*p[39] + t1*p[15]) + (t13*t39 + t2*p[51])) + ((t23*t41 + t26*t35) + (t37*t7 + t8*p[27]));
    y[10] = ((((p[4] + t42*p[19]) + (t42*p[17] + t44*p[20])) + ((t44*p[17] + t46*p[56]) + (t46*p[53] + t48*p[32]))) + (((t48*p[29] + t50*p[44]) + (t50*p[41] + t51*p[31])) + ((t51*p[29] + t52*p[18]) + (t52*p[16] + t53*p[43])))) + ((((t53*p[41] + t54*p[55]) + (t54*p[53] + t55*p[30])) + ((t55*p[28] + t56*p[42]) + (t56*p[40] + t57*p[54]))) + t57*p[52]);
    y[11] = ((((p[5] + t31*t6) + (t33*t71 + t33*t76)) + ((t43*t59 + t43*t70) + (t6*t72 + t60*p[14]))) + (((t62*p[56] + t62*p[53]) + (t64*p[32] + t64*p[29])) + ((t66*p[44] + t66*p[41]) + (t67*p[31] + t67*p[29])))) + ((((t68*p[55] + t68*p[53]) + (t69*p[43] + t69*p[41])) + ((t73*p[14] + t74*p[42]) + (t74*p[40] + t75*p[54]))) + t75*p[52]);
    y[12] = ((((p[6] + t18*t35) + (t41*t71 + t41*t76)) + ((t60*p[15] + t73*p[15]) + (t77*p[55] + t77*p[53]))) + (((t78*p[31] + t78*p[29]) + (t80*p[20] + t80*p[17])) + ((t82*p[56] + t82*p[53]) + (t84*p[44] + t84*p[41])))) + ((((t85*p[43] + t85*p[41]) + (t87*p[32] + t87*p[29])) + ((t88*p[54] + t88*p[52]) + (t89*p[30] + t89*p[28]))) + t17*t35*p[42]);
    y[13] = ((((p[7] + t100*p[30]) + (t100*p[28] + t101*p[42])) + ((t101*p[40] + t90*p[56]) + (t90*p[53] + t91*p[55]))) + (((t91*p[53] + t92*p[44]) + (t92*p[41] + t93*p[43])) + ((t93*p[41] + t94*p[31]) + (t94*p[29] + t95*p[20])))) + ((((t95*p[17] + t96*p[19]) + (t96*p[17] + t97*p[32])) + ((t97*p[29] + t98*p[18]) + (t98*p[16] + t99*p[54]))) + t99*p[52]);
    y[14] = ((((p[8] + t102*p[56]) + (t102*p[53] + t103*p[55])) + ((t103*p[53] + t104*p[43]) + (t104*p[41] + t105*p[31]))) + (((t105*p[29] + t106*p[44]) + (t106*p[41] + t107*p[32])) + ((t107*p[29] + t108*p[54]) + (t108*p[52] + t109*p[19])))) + ((((t109*p[17] + t110*p[42]) + (t110*p[40] + t111*p[18])) + ((t111*p[16] + t31*t37) + (t37*t72 + t59*t79))) + t70*t79);
    y[15] = ((((p[9] + t112*p[44]) + (t112*p[41] + t113*p[43])) + ((t113*p[41] + t114*p[55]) + (t114*p[53] + t115*p[32]))) + (((t115*p[29] + t116*p[31]) + (t116*p[29] + t117*p[56])) + ((t117*p[53] + t118*p[20]) + (t118*p[17] + t119*p[42])))) + ((((t119*p[40] + t120*p[18]) + (t120*p[16] + t121*p[30])) + ((t121*p[28] + t122*p[54]) + (t122*p[52] + t123*p[19]))) + t123*p[17]);
    y[16] = ((((t132*p[32] + t132*p[29]) + (t133*p[20] + t133*p[17])) + ((t134*p[55] + t134*p[53]) + (t135*p[43] + t135*p[41]))) + (((t136*p[31] + t136*p[29]) + (t137*p[56] + t137*p[53])) + ((t138*p[44] + t138*p[41]) + (t139*p[19] + t139*p[17])))) + (((((1.0/2.0)*p[18]*(t126*t126) + (1.0/2.0)*p[30]*(t130*t130)) + ((1.0/2.0)*p[42]*(t128*t128) + (1.0/2.0)*p[54]*(t124*t124))) + (((1.0/2.0)*p[16]*(t127*t127) + (1.0/2.0)*p[28]*(t131*t131)) + ((1.0/2.0)*p[40]*(t129*t129) + (1.0/2.0)*p[52]*(t125*t125)))) + ((((1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4]) + (1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5])) + ((1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]))) + ((1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1])))) - ((t125*t13 + t127*t23) + (t129*t26 + t131*t7));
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
        p0[0] = (t11*(t10*p[10] - t9*(p[15]*p[11] - p[14]*p[12])) + t2*(t1*p[46] - t0*(p[51]*p[47] - p[50]*p[48]))) + (t5*(t4*p[34] - t3*(p[39]*p[35] - p[38]*p[36])) + t8*(t7*p[22] - t6*(p[27]*p[23] - p[26]*p[24])));
        p0[1] = (t11*(t10*p[11] - t9*(p[13]*p[12] - p[15]*p[10])) + t2*(t1*p[47] - t0*(p[49]*p[48] - p[51]*p[46]))) + (t5*(t4*p[35] - t3*(p[37]*p[36] - p[39]*p[34])) + t8*(t7*p[23] - t6*(p[25]*p[24] - p[27]*p[22])));
        p0[2] = (t11*(t10*p[12] - t9*(p[14]*p[10] - p[13]*p[11])) + t2*(t1*p[48] - t0*(p[50]*p[46] - p[49]*p[47]))) + (t5*(t4*p[36] - t3*(p[38]*p[34] - p[37]*p[35])) + t8*(t7*p[24] - t6*(p[26]*p[22] - p[25]*p[23])));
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
        pbar[0] = (t11*(t10*p[10] - t9*(p[15]*p[11] - p[14]*p[12])) + t2*(t1*p[46] - t0*(p[51]*p[47] - p[50]*p[48]))) + (t5*(t4*p[34] - t3*(p[39]*p[35] - p[38]*p[36])) + t8*(t7*p[22] - t6*(p[27]*p[23] - p[26]*p[24])));
        pbar[1] = (t11*(t10*p[11] - t9*(p[13]*p[12] - p[15]*p[10])) + t2*(t1*p[47] - t0*(p[49]*p[48] - p[51]*p[46]))) + (t5*(t4*p[35] - t3*(p[37]*p[36] - p[39]*p[34])) + t8*(t7*p[23] - t6*(p[25]*p[24] - p[27]*p[22])));
        pbar[2] = (t11*(t10*p[12] - t9*(p[14]*p[10] - p[13]*p[11])) + t2*(t1*p[48] - t0*(p[50]*p[46] - p[49]*p[47]))) + (t5*(t4*p[36] - t3*(p[38]*p[34] - p[37]*p[35])) + t8*(t7*p[24] - t6*(p[26]*p[22] - p[25]*p[23])));
        pbar[3] = 0;
        pbar[4] = 0;
        pbar[5] = 0;
        pbar[6] = 0;
        pbar[7] = 0;
        pbar[8] = 0;
        pbar[9] = 0;
    }
    pbar[0] += ((((L[1]*vbar[6] + L[5]*vbar[7]) + (L[9]*vbar[8] + L[13]*vbar[9])) + ((L[20]*vbar[4] + L[23]*vbar[5]) + (L[25]*vbar[0] + L[26]*vbar[1]))) + L[27]*vbar[2]);
    pbar[1] += ((((L[2]*vbar[6] + L[6]*vbar[7]) + (L[10]*vbar[8] + L[14]*vbar[9])) + ((L[17]*vbar[3] + L[24]*vbar[5]) + (L[26]*vbar[0] + L[28]*vbar[1]))) + L[29]*vbar[2]);
    pbar[2] += ((((L[3]*vbar[6] + L[7]*vbar[7]) + (L[11]*vbar[8] + L[15]*vbar[9])) + ((L[18]*vbar[3] + L[21]*vbar[4]) + (L[27]*vbar[0] + L[29]*vbar[1]))) + L[30]*vbar[2]);
    pbar[3] += ((L[16]*vbar[3] + L[17]*vbar[1]) + L[18]*vbar[2]);
    pbar[4] += ((L[19]*vbar[4] + L[20]*vbar[0]) + L[21]*vbar[2]);
    pbar[5] += ((L[22]*vbar[5] + L[23]*vbar[0]) + L[24]*vbar[1]);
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
