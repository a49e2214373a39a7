/* smallsat_cmg.c -- equations of motion of the flexible spacecraft model "smallsat_cmg" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/smallsat_cmg.toml"
 * sha256:      "73df8301412d2e16d16280ac9f4afac64d487f2802c18ad9887d6fe1c6d14ace"
 * description: "Small flexible satellite, 3 orthogonal single-gimbal CMGs, 3 one-metre beams (Ford 1997, Tables 4 and 6, Sec. 6.1.4)"
 *
 * smallsat_cmg_prepare_ computes every parameter-only quantity of the equations of motion into
 * pd: the coefficients of the state monomials of Phi's entries, of pbar - p0 and of xdot, and
 * the parameter-only part of the structured LDL^T factorization of Phi (D's pivots, L, and the
 * parameter-only part of the Schur update S = R - C D^-1 C^T).  smallsat_cmg_rhs_core_ and
 * smallsat_cmg_vbar_core_ then evaluate, from (x, u, pd), the state-dependent entries of Phi and
 * b = pbar - p0, the rest of the factorization (one check per pivot), the substitutions and
 * xdot, as one straight-line body each (one common-subexpression elimination across all of
 * it).  smallsat_cmg_rhs_direct_ is the same computation from (x, u, p) with nothing hoisted,
 * for smallsat_cmg_rhs.  Energy, power and outputs use prepare + the velocities, then their own
 * expressions of (x, u, p, vbar).  See smallsat_cmg.h.
 */
#include <math.h>

#include "smallsat_cmg.h"

/* work layout: prepared parameters pd (SMALLSAT_CMG_NPD) or packed Phi (SMALLSAT_CMG_NSLOT_), then vbar (SMALLSAT_CMG_NV) */
#define SMALLSAT_CMG_NSLOT_ 75
#define SMALLSAT_CMG_NWORK0_ (SMALLSAT_CMG_NPD > SMALLSAT_CMG_NSLOT_ ? SMALLSAT_CMG_NPD : SMALLSAT_CMG_NSLOT_)
/* pd layout: read by both prepared functions [0, SMALLSAT_CMG_PD_RHS_), only by rhs_prepared
 * [SMALLSAT_CMG_PD_RHS_, SMALLSAT_CMG_PD_NONE_), by neither [SMALLSAT_CMG_PD_NONE_, SMALLSAT_CMG_PD_VEL_), only by
 * velocities_prepared [SMALLSAT_CMG_PD_VEL_, SMALLSAT_CMG_NPD) */
#define SMALLSAT_CMG_PD_RHS_ 207
#define SMALLSAT_CMG_PD_NONE_ 354
#define SMALLSAT_CMG_PD_VEL_ 354

const char *const smallsat_cmg_state_names[SMALLSAT_CMG_NX] = {
    "h_x",
    "h_y",
    "h_z",
    "p_x",
    "p_y",
    "p_z",
    "h_ga_1",
    "h_ga_2",
    "h_ga_3",
    "delta_1",
    "delta_2",
    "delta_3",
    "h_nu_1_1",
    "h_nu_1_2",
    "h_nu_2_1",
    "h_nu_2_2",
    "h_nu_3_1",
    "h_nu_3_2",
    "nu_1_1",
    "nu_1_2",
    "nu_2_1",
    "nu_2_2",
    "nu_3_1",
    "nu_3_2",
    "q_0",
    "q_1",
    "q_2",
    "q_3"
};

const char *const smallsat_cmg_input_names[SMALLSAT_CMG_NU] = {
    "g_e_x",
    "g_e_y",
    "g_e_z",
    "f_e_x",
    "f_e_y",
    "f_e_z",
    "g_g_1",
    "g_g_2",
    "g_g_3"
};

const char *const smallsat_cmg_param_names[SMALLSAT_CMG_NP] = {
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
    "b_1_x",
    "b_1_y",
    "b_1_z",
    "r0_1_x",
    "r0_1_y",
    "r0_1_z",
    "n_1_x",
    "n_1_y",
    "n_1_z",
    "rho_1",
    "l_1",
    "EI_1",
    "b_2_x",
    "b_2_y",
    "b_2_z",
    "r0_2_x",
    "r0_2_y",
    "r0_2_z",
    "n_2_x",
    "n_2_y",
    "n_2_z",
    "rho_2",
    "l_2",
    "EI_2",
    "b_3_x",
    "b_3_y",
    "b_3_z",
    "r0_3_x",
    "r0_3_y",
    "r0_3_z",
    "n_3_x",
    "n_3_y",
    "n_3_z",
    "rho_3",
    "l_3",
    "EI_3"
};

const char *const smallsat_cmg_velocity_names[SMALLSAT_CMG_NV] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "v_x",
    "v_y",
    "v_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "mu_1_1",
    "mu_1_2",
    "mu_2_1",
    "mu_2_2",
    "mu_3_1",
    "mu_3_2"
};

const char *const smallsat_cmg_output_names[SMALLSAT_CMG_NY] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "mu_1_1",
    "mu_1_2",
    "mu_2_1",
    "mu_2_2",
    "mu_3_1",
    "mu_3_2",
    "h_c_x",
    "h_c_y",
    "h_c_z",
    "J_xx",
    "J_xy",
    "J_xz",
    "J_yy",
    "J_yz",
    "J_zz",
    "V_app_1",
    "V_app_2",
    "V_app_3",
    "w_tip_1",
    "w_tip_2",
    "w_tip_3",
    "E"
};

static const double smallsat_cmg_defaults_[SMALLSAT_CMG_NP] = {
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
    1.0,
    0.0,
    0.0,
    0.0,
    1.0,
    0.0,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    144.0,
    0.0,
    1.0,
    0.0,
    0.0,
    0.0,
    1.0,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    144.0,
    0.0,
    0.0,
    1.0,
    1.0,
    0.0,
    0.0,
    0.05,
    0.03,
    0.0,
    0.0,
    0.01,
    144.0,
    1.0,
    0.0,
    0.0,
    1.0,
    0.0,
    0.0,
    0.0,
    0.0,
    1.0,
    0.1,
    1.0,
    0.0031935,
    0.0,
    1.0,
    0.0,
    0.0,
    1.0,
    0.0,
    1.0,
    0.0,
    0.0,
    0.1,
    1.0,
    0.0031935,
    0.0,
    0.0,
    1.0,
    0.0,
    0.0,
    1.0,
    0.0,
    1.0,
    0.0,
    0.1,
    1.0,
    0.0031935
};

void smallsat_cmg_default_params(double *restrict p)
{
    int i;
    for (i = 0; i < SMALLSAT_CMG_NP; ++i) p[i] = smallsat_cmg_defaults_[i];
}

/* 1 if every a[i] is finite: a*0.0 is 0 for finite a, NaN for NaN and +-Inf (branch-free) */
static int smallsat_cmg_finite_(const double *restrict a, int n)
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
static int smallsat_cmg_prepare_(const double *restrict p, double *restrict pd)
{
    const double a0 = p[19] + p[17];
    if (!(a0 > 0.0) || !isfinite(a0)) return 2;
    const double a1 = p[31] + p[29];
    if (!(a1 > 0.0) || !isfinite(a1)) return 2;
    const double a2 = p[43] + p[41];
    if (!(a2 > 0.0) || !isfinite(a2)) return 2;
    pd[0] = p[10];
    pd[2] = p[22];
    pd[4] = p[34];
    pd[6] = p[11];
    pd[8] = p[23];
    pd[10] = p[35];
    pd[12] = p[12];
    pd[14] = p[24];
    pd[16] = p[36];
    pd[19] = p[18] + p[16];
    pd[20] = p[30] + p[28];
    pd[21] = p[42] + p[40];
    pd[22] = p[20] + p[17];
    pd[23] = p[32] + p[29];
    pd[24] = p[44] + p[41];
    pd[207] = p[21];
    pd[208] = p[18];
    pd[209] = p[16];
    pd[210] = p[33];
    pd[211] = p[30];
    pd[212] = p[28];
    pd[213] = p[45];
    pd[214] = p[42];
    pd[215] = p[40];
    pd[224] = p[52];
    pd[225] = p[53];
    pd[226] = p[54];
    pd[270] = p[64];
    pd[271] = p[65];
    pd[272] = p[66];
    pd[316] = p[76];
    pd[317] = p[77];
    pd[318] = p[78];
    const double a3 = -p[14]*p[12] + p[15]*p[11];
    pd[1] = a3;
    const double a4 = -p[26]*p[24] + p[27]*p[23];
    pd[3] = a4;
    const double a5 = -p[38]*p[36] + p[39]*p[35];
    pd[5] = a5;
    const double a6 = p[13]*p[12] - p[15]*p[10];
    pd[7] = a6;
    const double a7 = p[25]*p[24] - p[27]*p[22];
    pd[9] = a7;
    const double a8 = p[37]*p[36] - p[39]*p[34];
    pd[11] = a8;
    const double a9 = -p[13]*p[11] + p[14]*p[10];
    pd[13] = a9;
    const double a10 = -p[25]*p[23] + p[26]*p[22];
    pd[15] = a10;
    const double a11 = -p[37]*p[35] + p[38]*p[34];
    pd[17] = a11;
    const double a12 = p[16]*p[21];
    pd[135] = p[10]*a12;
    pd[136] = a3*a12;
    pd[150] = p[11]*a12;
    pd[151] = a6*a12;
    pd[165] = p[12]*a12;
    pd[166] = a9*a12;
    const double a13 = p[28]*p[33];
    pd[137] = p[22]*a13;
    pd[138] = a4*a13;
    pd[152] = p[23]*a13;
    pd[153] = a7*a13;
    pd[167] = p[24]*a13;
    pd[168] = a10*a13;
    const double a14 = p[40]*p[45];
    pd[139] = p[34]*a14;
    pd[140] = a5*a14;
    pd[154] = p[35]*a14;
    pd[155] = a8*a14;
    pd[169] = p[36]*a14;
    pd[170] = a11*a14;
    const double a15 = 1.0/a2;
    pd[204] = a15;
    const double a16 = 1.0/a1;
    pd[205] = a16;
    const double a17 = 1.0/a0;
    pd[206] = a17;
    const double a18 = p[56]*p[55];
    pd[222] = 2.0*a18;
    pd[243] = 0.3914958780198129*a18;
    pd[261] = 0.21696794755535965*a18;
    const double a19 = 1.0*a18;
    const double a20 = a19;
    if (!(a20 > 0.0) || !isfinite(a20)) return 2;
    const double a21 = a19;
    if (!(a21 > 0.0) || !isfinite(a21)) return 2;
    const double a22 = 1.0/a21;
    pd[202] = a22;
    const double a23 = 1.0/a20;
    pd[203] = a23;
    const double a24 = p[68]*p[67];
    pd[268] = 2.0*a24;
    pd[289] = 0.3914958780198129*a24;
    pd[307] = 0.21696794755535965*a24;
    const double a25 = 1.0*a24;
    const double a26 = a25;
    if (!(a26 > 0.0) || !isfinite(a26)) return 2;
    const double a27 = a25;
    if (!(a27 > 0.0) || !isfinite(a27)) return 2;
    const double a28 = 1.0/a27;
    pd[200] = a28;
    const double a29 = 1.0/a26;
    pd[201] = a29;
    const double a30 = p[80]*p[79];
    pd[314] = 2.0*a30;
    pd[335] = 0.3914958780198129*a30;
    pd[353] = 0.21696794755535965*a30;
    const double a31 = 1.0*a30;
    const double a32 = a31;
    if (!(a32 > 0.0) || !isfinite(a32)) return 2;
    const double a33 = a31;
    if (!(a33 > 0.0) || !isfinite(a33)) return 2;
    const double a34 = 1.0/a33;
    pd[198] = a34;
    const double a35 = 1.0/a32;
    pd[199] = a35;
    const double a36 = p[19]*p[15] + p[17]*p[15];
    const double a37 = a36*a17;
    pd[171] = a37;
    const double a38 = p[31]*p[27] + p[29]*p[27];
    const double a39 = a38*a16;
    pd[172] = a39;
    const double a40 = p[43]*p[39] + p[41]*p[39];
    const double a41 = a40*a15;
    pd[173] = a41;
    const double a42 = 0.7829917560396258*p[55];
    const double a43 = a42*p[49];
    pd[227] = a43;
    const double a44 = a42*p[50];
    pd[228] = a44;
    const double a45 = a42*p[51];
    pd[229] = a45;
    const double a46 = p[52]*p[50];
    const double a47 = a42*a46 - 0.7829917560396258*p[53]*p[49]*p[55];
    pd[55] = -a47;
    pd[90] = a47;
    const double a48 = 0.4339358951107193*p[55];
    const double a49 = a46*a48 - 0.4339358951107193*p[53]*p[49]*p[55];
    pd[56] = -a49;
    pd[91] = a49;
    const double a50 = a48*p[49];
    pd[248] = a50;
    const double a51 = a48*p[50];
    pd[249] = a51;
    const double a52 = a48*p[51];
    pd[250] = a52;
    const double a53 = p[52]*p[51];
    const double a54 = a42*a53 - 0.7829917560396258*p[54]*p[49]*p[55];
    pd[62] = -a54;
    pd[115] = a54;
    const double a55 = a53*a48 - 0.4339358951107193*p[54]*p[49]*p[55];
    pd[63] = -a55;
    pd[116] = a55;
    const double a56 = p[53]*p[51];
    const double a57 = a42*a56 - 0.7829917560396258*p[54]*p[50]*p[55];
    pd[98] = -a57;
    pd[122] = a57;
    const double a58 = a56*a48 - 0.4339358951107193*p[54]*p[50]*p[55];
    pd[99] = -a58;
    pd[123] = a58;
    const double a59 = 1.0/p[56];
    const double a60 = a59*p[49];
    pd[233] = a60;
    const double a61 = a59*p[50];
    pd[234] = a61;
    const double a62 = a59*p[51];
    pd[235] = a62;
    const double a63 = 1.0*p[55];
    const double a64 = a63*a61*p[51] + a19*p[53]*p[54];
    pd[80] = a64;
    const double a65 = a63*a59;
    const double a66 = a19*(p[52]*p[52]) + a65*(p[49]*p[49]);
    pd[25] = a66;
    const double a67 = a19*(p[53]*p[53]) + a65*(p[50]*p[50]);
    pd[70] = a67;
    const double a68 = a19*(p[54]*p[54]) + a65*(p[51]*p[51]);
    pd[105] = a68;
    const double a69 = a56 - p[54]*p[50];
    const double a70 = a59*a69;
    pd[219] = a70;
    const double a71 = -a53 + p[54]*p[49];
    const double a72 = a59*a71;
    pd[220] = a72;
    const double a73 = a46 - p[53]*p[49];
    const double a74 = a59*a73;
    pd[221] = a74;
    const double a75 = 0.7829917560396258*a18;
    const double a76 = a75*p[52];
    pd[239] = a76;
    const double a77 = a75*p[53];
    pd[240] = a77;
    const double a78 = a75*p[54];
    pd[241] = a78;
    const double a79 = (p[56]*p[56]*p[56]);
    const double a80 = p[57]/a79;
    pd[242] = 12.362363368326191*a80;
    pd[260] = 485.51881851337106*a80;
    const double a81 = 0.4339358951107193*a18;
    const double a82 = a81*p[52];
    pd[257] = a82;
    const double a83 = a81*p[53];
    pd[258] = a83;
    const double a84 = a81*p[54];
    pd[259] = a84;
    const double a85 = 0.7829917560396258*p[67];
    const double a86 = a85*p[61];
    pd[273] = a86;
    const double a87 = a85*p[62];
    pd[274] = a87;
    const double a88 = a85*p[63];
    pd[275] = a88;
    const double a89 = p[64]*p[62];
    const double a90 = a85*a89 - 0.7829917560396258*p[65]*p[61]*p[67];
    pd[57] = -a90;
    pd[92] = a90;
    const double a91 = 0.4339358951107193*p[67];
    const double a92 = a89*a91 - 0.4339358951107193*p[65]*p[61]*p[67];
    pd[58] = -a92;
    pd[93] = a92;
    const double a93 = a91*p[61];
    pd[294] = a93;
    const double a94 = a91*p[62];
    pd[295] = a94;
    const double a95 = a91*p[63];
    pd[296] = a95;
    const double a96 = p[64]*p[63];
    const double a97 = a85*a96 - 0.7829917560396258*p[66]*p[61]*p[67];
    pd[64] = -a97;
    pd[117] = a97;
    const double a98 = a96*a91 - 0.4339358951107193*p[66]*p[61]*p[67];
    pd[65] = -a98;
    pd[118] = a98;
    const double a99 = p[65]*p[63];
    const double a100 = a85*a99 - 0.7829917560396258*p[66]*p[62]*p[67];
    pd[100] = -a100;
    pd[124] = a100;
    const double a101 = a99*a91 - 0.4339358951107193*p[66]*p[62]*p[67];
    pd[101] = -a101;
    pd[125] = a101;
    const double a102 = 1.0/p[68];
    const double a103 = a102*p[61];
    pd[279] = a103;
    const double a104 = a102*p[62];
    pd[280] = a104;
    const double a105 = a102*p[63];
    pd[281] = a105;
    const double a106 = 1.0*p[67];
    const double a107 = a106*a104*p[63] + a25*p[65]*p[66];
    pd[83] = a107;
    const double a108 = a106*a102;
    const double a109 = a108*(p[61]*p[61]) + a25*(p[64]*p[64]);
    pd[28] = a109;
    const double a110 = a108*(p[62]*p[62]) + a25*(p[65]*p[65]);
    pd[73] = a110;
    const double a111 = a108*(p[63]*p[63]) + a25*(p[66]*p[66]);
    pd[108] = a111;
    const double a112 = a99 - p[66]*p[62];
    const double a113 = a102*a112;
    pd[265] = a113;
    const double a114 = -a96 + p[66]*p[61];
    const double a115 = a102*a114;
    pd[266] = a115;
    const double a116 = a89 - p[65]*p[61];
    const double a117 = a102*a116;
    pd[267] = a117;
    const double a118 = 0.7829917560396258*a24;
    const double a119 = a118*p[64];
    pd[285] = a119;
    const double a120 = a118*p[65];
    pd[286] = a120;
    const double a121 = a118*p[66];
    pd[287] = a121;
    const double a122 = (p[68]*p[68]*p[68]);
    const double a123 = p[69]/a122;
    pd[288] = 12.362363368326191*a123;
    pd[306] = 485.51881851337106*a123;
    const double a124 = 0.4339358951107193*a24;
    const double a125 = a124*p[64];
    pd[303] = a125;
    const double a126 = a124*p[65];
    pd[304] = a126;
    const double a127 = a124*p[66];
    pd[305] = a127;
    const double a128 = 0.7829917560396258*p[79];
    const double a129 = a128*p[73];
    pd[319] = a129;
    const double a130 = a128*p[74];
    pd[320] = a130;
    const double a131 = a128*p[75];
    pd[321] = a131;
    const double a132 = p[76]*p[74];
    const double a133 = a128*a132 - 0.7829917560396258*p[77]*p[73]*p[79];
    pd[59] = -a133;
    pd[94] = a133;
    const double a134 = 0.4339358951107193*p[79];
    const double a135 = a134*a132 - 0.4339358951107193*p[77]*p[73]*p[79];
    pd[60] = -a135;
    pd[95] = a135;
    const double a136 = a134*p[73];
    pd[340] = a136;
    const double a137 = a134*p[74];
    pd[341] = a137;
    const double a138 = a134*p[75];
    pd[342] = a138;
    const double a139 = p[76]*p[75];
    const double a140 = a128*a139 - 0.7829917560396258*p[78]*p[73]*p[79];
    pd[66] = -a140;
    pd[119] = a140;
    const double a141 = a134*a139 - 0.4339358951107193*p[78]*p[73]*p[79];
    pd[67] = -a141;
    pd[120] = a141;
    const double a142 = p[77]*p[75];
    const double a143 = a128*a142 - 0.7829917560396258*p[78]*p[74]*p[79];
    pd[102] = -a143;
    pd[126] = a143;
    const double a144 = a134*a142 - 0.4339358951107193*p[78]*p[74]*p[79];
    pd[103] = -a144;
    pd[127] = a144;
    const double a145 = 1.0/p[80];
    const double a146 = a145*p[73];
    pd[325] = a146;
    const double a147 = a145*p[74];
    pd[326] = a147;
    const double a148 = a145*p[75];
    pd[327] = a148;
    const double a149 = 1.0*p[79];
    const double a150 = a149*a147*p[75] + a31*p[77]*p[78];
    pd[86] = a150;
    const double a151 = a149*a145;
    const double a152 = a151*(p[73]*p[73]) + a31*(p[76]*p[76]);
    pd[31] = a152;
    const double a153 = a151*(p[74]*p[74]) + a31*(p[77]*p[77]);
    pd[76] = a153;
    const double a154 = a151*(p[75]*p[75]) + a31*(p[78]*p[78]);
    pd[111] = a154;
    const double a155 = a142 - p[78]*p[74];
    const double a156 = a145*a155;
    pd[311] = a156;
    const double a157 = -a139 + p[78]*p[73];
    const double a158 = a145*a157;
    pd[312] = a158;
    const double a159 = a132 - p[77]*p[73];
    const double a160 = a145*a159;
    pd[313] = a160;
    const double a161 = 0.7829917560396258*a30;
    const double a162 = a161*p[76];
    pd[331] = a162;
    const double a163 = a161*p[77];
    pd[332] = a163;
    const double a164 = a161*p[78];
    pd[333] = a164;
    const double a165 = (p[80]*p[80]*p[80]);
    const double a166 = p[81]/a165;
    pd[334] = 12.362363368326191*a166;
    pd[352] = 485.51881851337106*a166;
    const double a167 = 0.4339358951107193*a30;
    const double a168 = a167*p[76];
    pd[349] = a168;
    const double a169 = a167*p[77];
    pd[350] = a169;
    const double a170 = a167*p[78];
    pd[351] = a170;
    const double a171 = a19*p[52];
    const double a172 = a63*a60;
    const double a173 = a171*p[53] + a172*p[50];
    pd[35] = a173;
    const double a174 = a171*p[54] + a172*p[51];
    pd[45] = a174;
    const double a175 = a25*p[64];
    const double a176 = a106*a103;
    const double a177 = a175*p[65] + a176*p[62];
    pd[38] = a177;
    const double a178 = a175*p[66] + a176*p[63];
    pd[48] = a178;
    const double a179 = a31*p[76];
    const double a180 = a149*a146;
    const double a181 = a179*p[77] + a180*p[74];
    pd[41] = a181;
    const double a182 = a179*p[78] + a180*p[75];
    pd[51] = a182;
    const double a183 = a42*a69;
    const double a184 = a183;
    const double a185 = a184*a23;
    pd[180] = a185;
    const double a186 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a187 = a186*a183;
    pd[230] = a187;
    const double a188 = a42*a71;
    const double a189 = a186*a188;
    pd[231] = a189;
    const double a190 = a188;
    const double a191 = a190*a23;
    pd[186] = a191;
    const double a192 = a42*a73;
    const double a193 = a186*a192;
    pd[232] = a193;
    const double a194 = a192;
    const double a195 = a194*a23;
    pd[192] = a195;
    const double a196 = a69*a48;
    const double a197 = a186*a196;
    pd[251] = a197;
    const double a198 = a196;
    const double a199 = a198*a22;
    pd[181] = a199;
    const double a200 = a71*a48;
    const double a201 = a186*a200;
    pd[252] = a201;
    const double a202 = a200;
    const double a203 = a202*a22;
    pd[187] = a203;
    const double a204 = a73*a48;
    const double a205 = a186*a204;
    pd[253] = a205;
    const double a206 = a204;
    const double a207 = a206*a22;
    pd[193] = a207;
    const double a208 = a85*a112;
    const double a209 = a208;
    const double a210 = a209*a29;
    pd[182] = a210;
    const double a211 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a212 = a211*a208;
    pd[276] = a212;
    const double a213 = a85*a114;
    const double a214 = a211*a213;
    pd[277] = a214;
    const double a215 = a213;
    const double a216 = a215*a29;
    pd[188] = a216;
    const double a217 = a85*a116;
    const double a218 = a211*a217;
    pd[278] = a218;
    const double a219 = a217;
    const double a220 = a219*a29;
    pd[194] = a220;
    const double a221 = a112*a91;
    const double a222 = a211*a221;
    pd[297] = a222;
    const double a223 = a221;
    const double a224 = a223*a28;
    pd[183] = a224;
    const double a225 = a114*a91;
    const double a226 = a211*a225;
    pd[298] = a226;
    const double a227 = a225;
    const double a228 = a227*a28;
    pd[189] = a228;
    const double a229 = a116*a91;
    const double a230 = a211*a229;
    pd[299] = a230;
    const double a231 = a229;
    const double a232 = a231*a28;
    pd[195] = a232;
    const double a233 = a128*a155;
    const double a234 = a233;
    const double a235 = a234*a35;
    pd[184] = a235;
    const double a236 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a237 = a236*a233;
    pd[322] = a237;
    const double a238 = a128*a157;
    const double a239 = a236*a238;
    pd[323] = a239;
    const double a240 = a238;
    const double a241 = a240*a35;
    pd[190] = a241;
    const double a242 = a128*a159;
    const double a243 = a236*a242;
    pd[324] = a243;
    const double a244 = a242;
    const double a245 = a244*a35;
    pd[196] = a245;
    const double a246 = a134*a155;
    const double a247 = a246*a236;
    pd[343] = a247;
    const double a248 = a246;
    const double a249 = a34*a248;
    pd[129] = a65*(a69*a69) + a66 + a108*(a112*a112) + a109 + a151*(a155*a155) + a152 - a249*a248 - a184*a185 - a198*a199 - a209*a210 - a223*a224 - a234*a235 + p[0];
    pd[185] = a249;
    const double a250 = a134*a157;
    const double a251 = a250*a236;
    pd[344] = a251;
    const double a252 = a250;
    const double a253 = a34*a252;
    pd[132] = a65*(a71*a71) + a108*(a114*a114) + a151*(a157*a157) + a67 + a110 + a153 - a253*a252 - a190*a191 - a202*a203 - a215*a216 - a227*a228 - a240*a241 + p[0];
    pd[191] = a253;
    const double a254 = a134*a159;
    const double a255 = a254*a236;
    pd[345] = a255;
    const double a256 = a254;
    const double a257 = a256*a34;
    pd[133] = a63*a72*a73 + a106*a115*a116 + a149*a158*a159 + a64 + a107 + a150 - a257*a252 - a190*a195 - a202*a207 - a215*a220 - a227*a232 - a240*a245;
    pd[134] = a65*(a73*a73) + a108*(a116*a116) + a151*(a159*a159) + a68 + a111 + a154 - a256*a257 - a194*a195 - a206*a207 - a219*a220 - a231*a232 - a244*a245 + p[0];
    pd[197] = a257;
    const double a258 = a63*a70;
    const double a259 = a106*a113;
    const double a260 = a149*a156;
    pd[130] = a173 + a177 + a181 + a71*a258 + a259*a114 + a260*a157 - a253*a248 - a184*a191 - a198*a203 - a209*a216 - a223*a228 - a234*a241;
    pd[131] = a174 + a73*a258 + a178 + a182 + a259*a116 + a260*a159 - a257*a248 - a184*a195 - a198*a207 - a209*a220 - a223*a232 - a234*a245;
    const double a261 = p[46]*a70 + p[47]*a72 + p[48]*a74;
    const double a262 = a18*a261;
    const double a263 = 1.5659835120792516*a262;
    pd[223] = a263;
    const double a264 = 0.8678717902214386*a262;
    pd[247] = a264;
    const double a265 = p[58]*a113 + p[59]*a115 + p[60]*a117;
    const double a266 = a265*a24;
    const double a267 = 1.5659835120792516*a266;
    pd[269] = a267;
    const double a268 = 0.8678717902214386*a266;
    pd[293] = a268;
    const double a269 = p[70]*a156 + p[71]*a158 + p[72]*a160;
    const double a270 = a269*a30;
    const double a271 = 1.5659835120792516*a270;
    pd[315] = a271;
    const double a272 = 0.8678717902214386*a270;
    pd[339] = a272;
    const double a273 = p[19]*p[13];
    const double a274 = p[17]*p[13];
    const double a275 = a273 + a274;
    const double a276 = a275*a17;
    pd[141] = a276;
    const double a277 = p[31]*p[25];
    const double a278 = p[29]*p[25];
    const double a279 = a277 + a278;
    const double a280 = a16*a279;
    pd[142] = a280;
    const double a281 = p[43]*p[37];
    const double a282 = p[41]*p[37];
    const double a283 = a281 + a282;
    const double a284 = a283*a15;
    pd[143] = a284;
    const double a285 = p[19]*p[14];
    const double a286 = p[17]*p[14];
    const double a287 = a285 + a286;
    const double a288 = a287*a17;
    pd[156] = a288;
    const double a289 = p[31]*p[26];
    const double a290 = p[29]*p[26];
    const double a291 = a289 + a290;
    const double a292 = a291*a16;
    pd[157] = a292;
    const double a293 = p[43]*p[38];
    const double a294 = p[41]*p[38];
    const double a295 = a293 + a294;
    const double a296 = a295*a15;
    pd[158] = a296;
    const double a297 = p[46]*a60 + p[47]*a61 + p[48]*a62;
    const double a298 = a18*a297;
    const double a299 = (p[56]*p[56])*p[55];
    const double a300 = 0.5688257437099108*a299 + 0.7829917560396258*a298;
    const double a301 = -a186*a43 + a300*p[52];
    const double a302 = a301*a23;
    pd[144] = a302;
    const double a303 = -a186*a44 + a300*p[53];
    const double a304 = a303*a23;
    pd[159] = a304;
    const double a305 = -a186*a45 + a300*p[54];
    const double a306 = a305*a23;
    pd[174] = a306;
    const double a307 = -a300;
    const double a308 = -a186*a76 + a59*a307*p[49];
    pd[216] = a308;
    const double a309 = -a186*a77 + a59*a307*p[50];
    pd[217] = a309;
    const double a310 = -a186*a78 + a59*a307*p[51];
    pd[218] = a310;
    const double a311 = a70*a307;
    pd[236] = a311;
    const double a312 = a72*a307;
    pd[237] = a312;
    const double a313 = a74*a307;
    pd[238] = a313;
    const double a314 = a261*p[55];
    const double a315 = a314*p[49];
    pd[26] = a70*a308 + a60*(a311 + 1.5659835120792516*a315) + p[52]*(-a187 + a263*p[52]);
    const double a316 = a314*p[50];
    const double a317 = a312 + 1.5659835120792516*a316;
    const double a318 = a263*p[53] - a189;
    pd[36] = a70*a309 + a60*a317 + a318*p[52];
    pd[71] = a72*a309 + a61*a317 + a318*p[53];
    const double a319 = a314*p[51];
    const double a320 = a313 + 1.5659835120792516*a319;
    const double a321 = a263*p[54] - a193;
    pd[46] = a70*a310 + a60*a320 + a321*p[52];
    pd[81] = a72*a310 + a61*a320 + a321*p[53];
    pd[106] = a74*a310 + a62*a320 + a321*p[54];
    const double a322 = 0.09076678688638697*a299 + 0.4339358951107193*a298;
    const double a323 = -a186*a50 + a322*p[52];
    const double a324 = a323*a22;
    pd[145] = a324;
    const double a325 = -a186*a51 + a322*p[53];
    const double a326 = a325*a22;
    pd[160] = a326;
    const double a327 = -a186*a52 + a322*p[54];
    const double a328 = a327*a22;
    pd[175] = a328;
    const double a329 = -a322;
    const double a330 = -a186*a82 + a59*a329*p[49];
    pd[244] = a330;
    const double a331 = a70*a329;
    pd[27] = a70*a330 + a60*(0.8678717902214386*a315 + a331) + p[52]*(-a197 + a264*p[52]);
    pd[254] = a331;
    const double a332 = -a186*a83 + a59*a329*p[50];
    pd[245] = a332;
    const double a333 = -a186*a84 + a59*a329*p[51];
    pd[246] = a333;
    const double a334 = a72*a329;
    pd[255] = a334;
    const double a335 = a74*a329;
    pd[256] = a335;
    const double a336 = 0.8678717902214386*a316 + a334;
    const double a337 = a264*p[53] - a201;
    pd[37] = a70*a332 + a60*a336 + a337*p[52];
    pd[72] = a72*a332 + a61*a336 + a337*p[53];
    const double a338 = 0.8678717902214386*a319 + a335;
    const double a339 = a264*p[54] - a205;
    pd[47] = a70*a333 + a60*a338 + a339*p[52];
    pd[82] = a72*a333 + a61*a338 + a339*p[53];
    pd[107] = a74*a333 + a62*a338 + a339*p[54];
    const double a340 = p[58]*a103 + p[59]*a104 + p[60]*a105;
    const double a341 = a24*a340;
    const double a342 = (p[68]*p[68])*p[67];
    const double a343 = 0.5688257437099108*a342 + 0.7829917560396258*a341;
    const double a344 = -a211*a86 + a343*p[64];
    const double a345 = a344*a29;
    pd[146] = a345;
    const double a346 = -a211*a87 + a343*p[65];
    const double a347 = a346*a29;
    pd[161] = a347;
    const double a348 = -a211*a88 + a343*p[66];
    const double a349 = a348*a29;
    pd[176] = a349;
    const double a350 = -a343;
    const double a351 = -a119*a211 + a350*a102*p[61];
    pd[262] = a351;
    const double a352 = a350*a102*p[62] - a120*a211;
    pd[263] = a352;
    const double a353 = a350*a102*p[63] - a121*a211;
    pd[264] = a353;
    const double a354 = a113*a350;
    pd[282] = a354;
    const double a355 = a115*a350;
    pd[283] = a355;
    const double a356 = a117*a350;
    pd[284] = a356;
    const double a357 = a265*p[67];
    const double a358 = a357*p[61];
    pd[29] = a113*a351 + a103*(a354 + 1.5659835120792516*a358) + p[64]*(-a212 + a267*p[64]);
    const double a359 = a267*p[65] - a214;
    const double a360 = a357*p[62];
    const double a361 = a355 + 1.5659835120792516*a360;
    pd[39] = a113*a352 + a359*p[64] + a361*a103;
    pd[74] = a115*a352 + a359*p[65] + a361*a104;
    const double a362 = a267*p[66] - a218;
    const double a363 = a357*p[63];
    const double a364 = a356 + 1.5659835120792516*a363;
    pd[49] = a113*a353 + a362*p[64] + a364*a103;
    pd[84] = a115*a353 + a362*p[65] + a364*a104;
    pd[109] = a117*a353 + a362*p[66] + a364*a105;
    const double a365 = 0.09076678688638697*a342 + 0.4339358951107193*a341;
    const double a366 = -a211*a93 + a365*p[64];
    const double a367 = a366*a28;
    pd[147] = a367;
    const double a368 = -a211*a94 + a365*p[65];
    const double a369 = a368*a28;
    pd[162] = a369;
    const double a370 = -a211*a95 + a365*p[66];
    const double a371 = a370*a28;
    pd[177] = a371;
    const double a372 = -a365;
    const double a373 = -a125*a211 + a372*a102*p[61];
    pd[290] = a373;
    const double a374 = a113*a372;
    pd[30] = a113*a373 + a103*(0.8678717902214386*a358 + a374) + p[64]*(-a222 + a268*p[64]);
    pd[300] = a374;
    const double a375 = a372*a102*p[62] - a126*a211;
    pd[291] = a375;
    const double a376 = a372*a102*p[63] - a127*a211;
    pd[292] = a376;
    const double a377 = a115*a372;
    pd[301] = a377;
    const double a378 = a117*a372;
    pd[302] = a378;
    const double a379 = a268*p[65] - a226;
    const double a380 = 0.8678717902214386*a360 + a377;
    pd[40] = a113*a375 + a379*p[64] + a380*a103;
    pd[75] = a115*a375 + a379*p[65] + a380*a104;
    const double a381 = a268*p[66] - a230;
    const double a382 = 0.8678717902214386*a363 + a378;
    pd[50] = a113*a376 + a381*p[64] + a382*a103;
    pd[85] = a115*a376 + a381*p[65] + a382*a104;
    pd[110] = a117*a376 + a381*p[66] + a382*a105;
    const double a383 = p[70]*a146 + p[71]*a147 + p[72]*a148;
    const double a384 = a30*a383;
    const double a385 = (p[80]*p[80])*p[79];
    const double a386 = 0.5688257437099108*a385 + 0.7829917560396258*a384;
    const double a387 = -a236*a129 + a386*p[76];
    const double a388 = a387*a35;
    pd[148] = a388;
    const double a389 = -a236*a130 + a386*p[77];
    const double a390 = a389*a35;
    pd[163] = a390;
    const double a391 = -a236*a131 + a386*p[78];
    const double a392 = a391*a35;
    pd[178] = a392;
    const double a393 = -a386;
    const double a394 = -a162*a236 + a393*a145*p[73];
    pd[308] = a394;
    const double a395 = a393*a145*p[74] - a163*a236;
    pd[309] = a395;
    const double a396 = a393*a145*p[75] - a164*a236;
    pd[310] = a396;
    const double a397 = a156*a393;
    pd[328] = a397;
    const double a398 = a158*a393;
    pd[329] = a398;
    const double a399 = a160*a393;
    pd[330] = a399;
    const double a400 = a269*p[79];
    const double a401 = a400*p[73];
    pd[32] = a156*a394 + a146*(a397 + 1.5659835120792516*a401) + p[76]*(-a237 + a271*p[76]);
    const double a402 = a271*p[77] - a239;
    const double a403 = a400*p[74];
    const double a404 = a398 + 1.5659835120792516*a403;
    pd[42] = a156*a395 + a402*p[76] + a404*a146;
    pd[77] = a158*a395 + a402*p[77] + a404*a147;
    const double a405 = a271*p[78] - a243;
    const double a406 = a400*p[75];
    const double a407 = a399 + 1.5659835120792516*a406;
    pd[52] = a156*a396 + a405*p[76] + a407*a146;
    pd[87] = a158*a396 + a405*p[77] + a407*a147;
    pd[112] = a160*a396 + a405*p[78] + a407*a148;
    const double a408 = 0.09076678688638697*a385 + 0.4339358951107193*a384;
    const double a409 = -a136*a236 + a408*p[76];
    const double a410 = a34*a409;
    pd[149] = a410;
    const double a411 = a408*p[77] - a137*a236;
    const double a412 = a34*a411;
    pd[164] = a412;
    const double a413 = a408*p[78] - a138*a236;
    const double a414 = a34*a413;
    pd[179] = a414;
    const double a415 = -a408;
    const double a416 = -a168*a236 + a415*a145*p[73];
    pd[336] = a416;
    const double a417 = a156*a415;
    pd[33] = a156*a416 + a146*(0.8678717902214386*a401 + a417) + p[76]*(-a247 + a272*p[76]);
    pd[346] = a417;
    const double a418 = a415*a145*p[74] - a169*a236;
    pd[337] = a418;
    const double a419 = a415*a145*p[75] - a170*a236;
    pd[338] = a419;
    const double a420 = a158*a415;
    pd[347] = a420;
    const double a421 = a160*a415;
    pd[348] = a421;
    const double a422 = a272*p[77] - a251;
    const double a423 = 0.8678717902214386*a403 + a420;
    pd[43] = a156*a418 + a422*p[76] + a423*a146;
    pd[78] = a158*a418 + a422*p[77] + a423*a147;
    const double a424 = a272*p[78] - a255;
    const double a425 = 0.8678717902214386*a406 + a421;
    pd[53] = a156*a419 + a424*p[76] + a425*a146;
    pd[88] = a158*a419 + a424*p[77] + a425*a147;
    pd[113] = a160*a419 + a424*p[78] + a425*a148;
    const double a426 = a63*p[49];
    const double a427 = 0.5*a299;
    const double a428 = a19*a297;
    const double a429 = a427 + a428;
    const double a430 = -a429;
    const double a431 = a426*a186 + a430*p[52];
    const double a432 = a106*p[61];
    const double a433 = 0.5*a342;
    const double a434 = a25*a340;
    const double a435 = a433 + a434;
    const double a436 = -a435;
    const double a437 = a432*a211 + a436*p[64];
    const double a438 = a149*p[73];
    const double a439 = 0.5*a385;
    const double a440 = a31*a383;
    const double a441 = a439 + a440;
    const double a442 = -a441;
    const double a443 = a438*a236 + a442*p[76];
    const double a444 = a261*a171;
    const double a445 = a63*a186;
    const double a446 = a445*a69;
    const double a447 = -a446 + a444;
    const double a448 = a265*a175;
    const double a449 = a106*a211;
    const double a450 = a449*a112;
    const double a451 = -a450 + a448;
    const double a452 = a269*a179;
    const double a453 = a149*a236;
    const double a454 = a453*a155;
    const double a455 = -a454 + a452;
    const double a456 = -a426*a261 + a429*a59*a69;
    const double a457 = -a432*a265 + a435*a102*a112;
    const double a458 = -a438*a269 + a441*a145*a155;
    pd[89] = p[3] + a431*a72 + a437*a115 + a443*a158 + a447*a61 + a451*a104 + a455*a147 + a456*p[53] + a457*p[65] + a458*p[77] - a249*a411 - a303*a185 - a325*a199 - a346*a210 - a368*a224 - a389*a235;
    pd[114] = -p[2] + a431*a74 + a437*a117 + a443*a160 + a447*a62 + a451*a105 + a455*a148 + a456*p[54] + a457*p[66] + a458*p[78] - a249*a413 - a305*a185 - a327*a199 - a348*a210 - a370*a224 - a391*a235;
    const double a459 = a431*a70 + a437*a113 + a443*a156 + a447*a60 + a451*a103 + a455*a146 + a456*p[52] + a457*p[64] + a458*p[76] - a249*a409 - a301*a185 - a323*a199 - a344*a210 - a366*a224 - a387*a235;
    pd[68] = a459;
    const double a460 = a430*p[53] + a445*p[50];
    const double a461 = a436*p[65] + a449*p[62];
    const double a462 = a442*p[77] + a453*p[74];
    const double a463 = a19*a261;
    const double a464 = a463*p[53];
    const double a465 = a445*a71;
    const double a466 = -a465 + a464;
    const double a467 = a265*a25;
    const double a468 = a467*p[65];
    const double a469 = a449*a114;
    const double a470 = -a469 + a468;
    const double a471 = a269*a31;
    const double a472 = a471*p[77];
    const double a473 = a453*a157;
    const double a474 = -a473 + a472;
    const double a475 = a63*a261;
    const double a476 = a429*a59*a71 - a475*p[50];
    const double a477 = a106*a265;
    const double a478 = a435*a102*a114 - a477*p[62];
    const double a479 = a149*a269;
    const double a480 = a441*a145*a157 - a479*p[74];
    pd[54] = -p[3] + a70*a460 + a113*a461 + a156*a462 + a60*a466 + a470*a103 + a474*a146 + a476*p[52] + a478*p[64] + a480*p[76] - a253*a409 - a301*a191 - a323*a203 - a344*a216 - a366*a228 - a387*a241;
    pd[96] = a72*a460 + a115*a461 + a158*a462 + a61*a466 + a470*a104 + a474*a147 + a476*p[53] + a478*p[65] + a480*p[77] - a253*a411 - a303*a191 - a325*a203 - a346*a216 - a368*a228 - a389*a241;
    pd[121] = p[1] + a74*a460 + a117*a461 + a160*a462 + a62*a466 + a470*a105 + a474*a148 + a476*p[54] + a478*p[66] + a480*p[78] - a253*a413 - a305*a191 - a327*a203 - a348*a216 - a370*a228 - a391*a241;
    const double a481 = a430*p[54] + a445*p[51];
    const double a482 = a436*p[66] + a449*p[63];
    const double a483 = a442*p[78] + a453*p[75];
    const double a484 = a463*p[54];
    const double a485 = a445*a73;
    const double a486 = -a485 + a484;
    const double a487 = a467*p[66];
    const double a488 = a449*a116;
    const double a489 = -a488 + a487;
    const double a490 = a471*p[78];
    const double a491 = a453*a159;
    const double a492 = -a491 + a490;
    const double a493 = a429*a59*a73 - a475*p[51];
    const double a494 = a435*a102*a116 - a477*p[63];
    const double a495 = a441*a145*a159 - a479*p[75];
    pd[61] = p[2] + a70*a481 + a113*a482 + a156*a483 + a60*a486 + a489*a103 + a492*a146 + a493*p[52] + a494*p[64] + a495*p[76] - a257*a409 - a301*a195 - a323*a207 - a344*a220 - a366*a232 - a387*a245;
    pd[97] = -p[1] + a72*a481 + a115*a482 + a158*a483 + a61*a486 + a489*a104 + a492*a147 + a493*p[53] + a494*p[65] + a495*p[77] - a257*a411 - a303*a195 - a325*a207 - a346*a220 - a368*a232 - a389*a245;
    pd[128] = a74*a481 + a117*a482 + a160*a483 + a62*a486 + a489*a105 + a492*a148 + a493*p[54] + a494*p[66] + a495*p[78] - a257*a413 - a305*a195 - a327*a207 - a348*a220 - a370*a232 - a391*a245;
    const double a496 = a19*(a297*a297) + 1.0*a299*a297 + 0.33333333333333333*a79*p[55];
    const double a497 = a19*(a186*a186);
    const double a498 = a496 + a497;
    const double a499 = -a427*a261 - a428*a261;
    const double a500 = 0.33333333333333333*a122*p[67] + a25*(a340*a340) + 1.0*a342*a340;
    const double a501 = a25*(a211*a211);
    const double a502 = a500 + a501;
    const double a503 = -a433*a265 - a434*a265;
    const double a504 = 0.33333333333333333*a165*p[79] + a31*(a383*a383) + 1.0*a385*a383;
    const double a505 = a31*(a236*a236);
    const double a506 = a504 + a505;
    const double a507 = -a439*a269 - a440*a269;
    const double a508 = (p[13]*p[13]);
    const double a509 = (p[25]*p[25]);
    const double a510 = (p[37]*p[37]);
    const double a511 = -a427*a186 - a428*a186;
    const double a512 = a19*(a261*a261);
    const double a513 = a512 + a497;
    const double a514 = -a433*a211 - a434*a211;
    const double a515 = (a265*a265)*a25;
    const double a516 = a515 + a501;
    const double a517 = -a439*a236 - a440*a236;
    const double a518 = (a269*a269)*a31;
    const double a519 = a518 + a505;
    const double a520 = a512 + a496;
    const double a521 = a515 + a500;
    const double a522 = a518 + a504;
    pd[18] = p[19]*a508 + p[31]*a509 + p[43]*a510 + p[17]*a508 + p[29]*a509 + p[41]*a510 + p[4] + a70*(a70*a498 - a444*a186 + a499*a60) + a113*(a113*a502 - a448*a211 + a503*a103) + a156*(a156*a506 - a452*a236 + a507*a146) + a60*(a70*a499 + a511*p[52] + a513*a60) + a103*(a113*a503 + a514*p[64] + a516*a103) + a146*(a156*a507 + a517*p[76] + a519*a146) - a275*a276 - a410*a409 - a280*a279 - a283*a284 - a301*a302 - a323*a324 - a344*a345 - a366*a367 - a387*a388 + p[52]*(-a446*a261 + a511*a60 + a520*p[52]) + p[64]*(-a450*a265 + a514*a103 + a521*p[64]) + p[76]*(-a454*a269 + a517*a146 + a522*p[76]);
    const double a523 = a72*a498 - a186*a464 + a499*a61;
    const double a524 = a115*a502 + a503*a104 - a468*a211;
    const double a525 = a158*a506 + a507*a147 - a472*a236;
    const double a526 = a72*a499 + a511*p[53] + a513*a61;
    const double a527 = -a261*a465 + a511*a61 + a520*p[53];
    const double a528 = -a265*a469 + a514*a104 + a521*p[65];
    const double a529 = -a269*a473 + a517*a147 + a522*p[77];
    const double a530 = a115*a503 + a514*p[65] + a516*a104;
    const double a531 = a158*a507 + a517*p[77] + a519*a147;
    pd[34] = p[5] + p[14]*a273 + p[14]*a274 + p[26]*a277 + p[26]*a278 + p[38]*a281 + p[38]*a282 + a70*a523 + a113*a524 + a156*a525 + a60*a526 + a527*p[52] + a528*p[64] + a529*p[76] + a530*a103 + a531*a146 - a275*a288 - a412*a409 - a292*a279 - a283*a296 - a301*a304 - a323*a326 - a344*a347 - a366*a369 - a387*a390;
    const double a532 = (p[14]*p[14]);
    const double a533 = (p[26]*p[26]);
    const double a534 = (p[38]*p[38]);
    pd[69] = p[19]*a532 + p[31]*a533 + p[43]*a534 + p[17]*a532 + p[29]*a533 + p[41]*a534 + p[7] + a72*a523 + a115*a524 + a158*a525 + a61*a526 + a527*p[53] + a528*p[65] + a529*p[77] + a530*a104 + a531*a147 - a291*a292 - a412*a411 - a295*a296 - a287*a288 - a303*a304 - a325*a326 - a346*a347 - a368*a369 - a389*a390;
    const double a535 = a74*a498 - a186*a484 + a499*a62;
    const double a536 = a117*a502 + a503*a105 - a487*a211;
    const double a537 = a160*a506 + a507*a148 - a490*a236;
    const double a538 = a74*a499 + a511*p[54] + a513*a62;
    const double a539 = -a261*a485 + a511*a62 + a520*p[54];
    const double a540 = -a265*a488 + a514*a105 + a521*p[66];
    const double a541 = -a269*a491 + a517*a148 + a522*p[78];
    const double a542 = a117*a503 + a514*p[66] + a516*a105;
    const double a543 = a160*a507 + a517*p[78] + a519*a148;
    pd[44] = p[6] + p[15]*a273 + p[15]*a274 + p[27]*a277 + p[27]*a278 + p[39]*a281 + p[39]*a282 + a70*a535 + a113*a536 + a156*a537 + a60*a538 + a539*p[52] + a540*p[64] + a541*p[76] + a542*a103 + a543*a146 - a275*a37 - a414*a409 - a39*a279 - a283*a41 - a301*a306 - a323*a328 - a344*a349 - a366*a371 - a387*a392;
    pd[79] = p[8] + p[15]*a285 + p[15]*a286 + p[27]*a289 + p[27]*a290 + p[39]*a293 + p[39]*a294 + a72*a535 + a115*a536 + a158*a537 + a61*a538 + a539*p[53] + a540*p[65] + a541*p[77] + a542*a104 + a543*a147 - a291*a39 - a414*a411 - a295*a41 - a287*a37 - a303*a306 - a325*a328 - a346*a349 - a368*a371 - a389*a392;
    const double a544 = (p[15]*p[15]);
    const double a545 = (p[27]*p[27]);
    const double a546 = (p[39]*p[39]);
    pd[104] = p[19]*a544 + p[31]*a545 + p[43]*a546 + p[17]*a544 + p[29]*a545 + p[41]*a546 + p[9] + a74*a535 + a117*a536 + a160*a537 + a62*a538 + a539*p[54] + a540*p[66] + a541*p[78] + a542*a105 + a543*a148 - a414*a413 - a38*a39 - a40*a41 - a305*a306 - a36*a37 - a327*a328 - a348*a349 - a370*a371 - a391*a392;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 9 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int smallsat_cmg_check_pd_(const double *restrict pd, int from, int to)
{
    if (!smallsat_cmg_finite_(pd + from, to - from)) return 1;
    if (!(pd[206] > 0.0) ||
        !(pd[205] > 0.0) ||
        !(pd[204] > 0.0) ||
        !(pd[203] > 0.0) ||
        !(pd[202] > 0.0) ||
        !(pd[201] > 0.0) ||
        !(pd[200] > 0.0) ||
        !(pd[199] > 0.0) ||
        !(pd[198] > 0.0))
        return smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (only if chk) an element of
 * xdot is non-finite; xdot is written only on 0 */
static int smallsat_cmg_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk)
{
    const double t0 = cos(x[9]);
    const double t1 = sin(x[9]);
    const double t2 = pd[0]*t0 - pd[1]*t1;
    const double t3 = cos(x[10]);
    const double t4 = sin(x[10]);
    const double t5 = pd[2]*t3 - pd[3]*t4;
    const double t6 = cos(x[11]);
    const double t7 = sin(x[11]);
    const double t8 = pd[4]*t6 - pd[5]*t7;
    const double t9 = pd[0]*t1 + pd[1]*t0;
    const double t10 = pd[2]*t4 + pd[3]*t3;
    const double t11 = pd[4]*t7 + pd[5]*t6;
    const double t12 = (x[18]*x[18]) + (x[19]*x[19]);
    const double t13 = (x[20]*x[20]) + (x[21]*x[21]);
    const double t14 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t15 = pd[18] + pd[19]*(t2*t2) + pd[20]*(t5*t5) + pd[21]*(t8*t8) + pd[22]*(t9*t9) + pd[23]*(t10*t10) + pd[24]*(t11*t11) + pd[25]*t12 + pd[26]*x[18] + pd[27]*x[19] + pd[28]*t13 + pd[29]*x[20] + pd[30]*x[21] + pd[31]*t14 + pd[32]*x[22] + pd[33]*x[23];
    if (!(t15 > 0.0) || !isfinite(t15)) return 2;
    const double t16 = pd[6]*t0 - pd[7]*t1;
    const double t17 = pd[8]*t3 - pd[9]*t4;
    const double t18 = pd[10]*t6 - pd[11]*t7;
    const double t19 = pd[6]*t1 + pd[7]*t0;
    const double t20 = pd[8]*t4 + pd[9]*t3;
    const double t21 = pd[10]*t7 + pd[11]*t6;
    const double t22 = pd[22]*t9;
    const double t23 = pd[23]*t10;
    const double t24 = pd[24]*t11;
    const double t25 = pd[19]*t2;
    const double t26 = pd[20]*t5;
    const double t27 = pd[21]*t8;
    const double t28 = pd[34] + pd[35]*t12 + pd[36]*x[18] + pd[37]*x[19] + pd[38]*t13 + pd[39]*x[20] + pd[40]*x[21] + pd[41]*t14 + pd[42]*x[22] + pd[43]*x[23] + t19*t22 + t20*t23 + t21*t24 + t16*t25 + t17*t26 + t18*t27;
    const double t29 = 1.0/t15;
    const double t30 = t28*t29;
    const double t31 = pd[19]*(t16*t16) + pd[20]*(t17*t17) + pd[21]*(t18*t18) + pd[22]*(t19*t19) + pd[23]*(t20*t20) + pd[24]*(t21*t21) + pd[69] + pd[70]*t12 + pd[71]*x[18] + pd[72]*x[19] + pd[73]*t13 + pd[74]*x[20] + pd[75]*x[21] + pd[76]*t14 + pd[77]*x[22] + pd[78]*x[23] - t28*t30;
    if (!(t31 > 0.0) || !isfinite(t31)) return 2;
    const double t32 = pd[12]*t0 - pd[13]*t1;
    const double t33 = pd[14]*t3 - pd[15]*t4;
    const double t34 = pd[16]*t6 - pd[17]*t7;
    const double t35 = pd[12]*t1 + pd[13]*t0;
    const double t36 = pd[14]*t4 + pd[15]*t3;
    const double t37 = pd[16]*t7 + pd[17]*t6;
    const double t38 = pd[44] + pd[45]*t12 + pd[46]*x[18] + pd[47]*x[19] + pd[48]*t13 + pd[49]*x[20] + pd[50]*x[21] + pd[51]*t14 + pd[52]*x[22] + pd[53]*x[23] + t22*t35 + t23*t36 + t24*t37 + t25*t32 + t26*t33 + t27*t34;
    const double t39 = t38*t29;
    const double t40 = pd[19]*t16*t32 + pd[20]*t17*t33 + pd[21]*t18*t34 + pd[22]*t19*t35 + pd[23]*t20*t36 + pd[24]*t21*t37 + pd[79] + pd[80]*t12 + pd[81]*x[18] + pd[82]*x[19] + pd[83]*t13 + pd[84]*x[20] + pd[85]*x[21] + pd[86]*t14 + pd[87]*x[22] + pd[88]*x[23] - t28*t39;
    const double t41 = 1.0/t31;
    const double t42 = t40*t41;
    const double t43 = pd[104] + pd[105]*t12 + pd[106]*x[18] + pd[107]*x[19] + pd[108]*t13 + pd[109]*x[20] + pd[110]*x[21] + pd[111]*t14 + pd[112]*x[22] + pd[113]*x[23] + pd[19]*(t32*t32) + pd[20]*(t33*t33) + pd[21]*(t34*t34) + pd[22]*(t35*t35) + pd[23]*(t36*t36) + pd[24]*(t37*t37) - t40*t42 - t38*t39;
    if (!(t43 > 0.0) || !isfinite(t43)) return 2;
    const double t44 = pd[68]*t29;
    const double t45 = pd[89] + pd[90]*x[18] + pd[91]*x[19] + pd[92]*x[20] + pd[93]*x[21] + pd[94]*x[22] + pd[95]*x[23] - t28*t44;
    const double t46 = t45*t41;
    const double t47 = pd[114] + pd[115]*x[18] + pd[116]*x[19] + pd[117]*x[20] + pd[118]*x[21] + pd[119]*x[22] + pd[120]*x[23] - t40*t46 - t38*t44;
    const double t48 = 1.0/t43;
    const double t49 = t47*t48;
    const double t50 = pd[129] - pd[68]*t44 - t45*t46 - t47*t49;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = pd[54] + pd[55]*x[18] + pd[56]*x[19] + pd[57]*x[20] + pd[58]*x[21] + pd[59]*x[22] + pd[60]*x[23];
    const double t52 = t51*t29;
    const double t53 = pd[96] - t28*t52;
    const double t54 = t53*t41;
    const double t55 = pd[121] + pd[122]*x[18] + pd[123]*x[19] + pd[124]*x[20] + pd[125]*x[21] + pd[126]*x[22] + pd[127]*x[23] - t40*t54 - t38*t52;
    const double t56 = t55*t48;
    const double t57 = pd[130] - pd[68]*t52 - t45*t54 - t47*t56;
    const double t58 = 1.0/t50;
    const double t59 = t57*t58;
    const double t60 = pd[132] - t53*t54 - t55*t56 - t51*t52 - t57*t59;
    if (!(t60 > 0.0) || !isfinite(t60)) return 2;
    const double t61 = pd[61] + pd[62]*x[18] + pd[63]*x[19] + pd[64]*x[20] + pd[65]*x[21] + pd[66]*x[22] + pd[67]*x[23];
    const double t62 = t61*t29;
    const double t63 = pd[100]*x[20] + pd[101]*x[21] + pd[102]*x[22] + pd[103]*x[23] + pd[97] + pd[98]*x[18] + pd[99]*x[19] - t28*t62;
    const double t64 = t63*t41;
    const double t65 = pd[128] - t62*t38 - t40*t64;
    const double t66 = t65*t48;
    const double t67 = pd[131] - pd[68]*t62 - t45*t64 - t47*t66;
    const double t68 = t67*t58;
    const double t69 = pd[133] - t62*t51 - t53*t64 - t55*t66 - t57*t68;
    const double t70 = 1.0/t60;
    const double t71 = t69*t70;
    const double t72 = pd[134] - t62*t61 - t63*t64 - t65*t66 - t67*t68 - t69*t71;
    if (!(t72 > 0.0) || !isfinite(t72)) return 2;
    const double t73 = -pd[135]*t0 + pd[136]*t1 - pd[137]*t3 + pd[138]*t4 - pd[139]*t6 + pd[140]*t7 - pd[141]*x[6] - pd[142]*x[7] - pd[143]*x[8] - pd[144]*x[12] - pd[145]*x[13] - pd[146]*x[14] - pd[147]*x[15] - pd[148]*x[16] - pd[149]*x[17] + x[0];
    const double t74 = -pd[150]*t0 + pd[151]*t1 - pd[152]*t3 + pd[153]*t4 - pd[154]*t6 + pd[155]*t7 - pd[156]*x[6] - pd[157]*x[7] - pd[158]*x[8] - pd[159]*x[12] - pd[160]*x[13] - pd[161]*x[14] - pd[162]*x[15] - pd[163]*x[16] - pd[164]*x[17] - t73*t30 + x[1];
    const double t75 = -pd[165]*t0 + pd[166]*t1 - pd[167]*t3 + pd[168]*t4 - pd[169]*t6 + pd[170]*t7 - pd[171]*x[6] - pd[172]*x[7] - pd[173]*x[8] - pd[174]*x[12] - pd[175]*x[13] - pd[176]*x[14] - pd[177]*x[15] - pd[178]*x[16] - pd[179]*x[17] - t42*t74 - t73*t39 + x[2];
    const double t76 = -pd[180]*x[12] - pd[181]*x[13] - pd[182]*x[14] - pd[183]*x[15] - pd[184]*x[16] - pd[185]*x[17] - t46*t74 - t49*t75 - t73*t44 + x[3];
    const double t77 = -pd[186]*x[12] - pd[187]*x[13] - pd[188]*x[14] - pd[189]*x[15] - pd[190]*x[16] - pd[191]*x[17] - t54*t74 - t56*t75 - t59*t76 - t73*t52 + x[4];
    const double t78 = 1.0/t72;
    const double t79 = -pd[192]*x[12] - pd[193]*x[13] - pd[194]*x[14] - pd[195]*x[15] - pd[196]*x[16] - pd[197]*x[17] - t62*t73 - t64*t74 - t66*t75 - t68*t76 - t71*t77 + x[5];
    const double t80 = t78*t79;
    const double t81 = t70*t77 - t71*t80;
    const double t82 = t58*t76 - t59*t81 - t68*t80;
    const double t83 = t48*t75 - t49*t82 - t56*t81 - t66*t80;
    const double t84 = t41*t74 - t42*t83 - t46*t82 - t54*t81 - t64*t80;
    const double o0 = u[0] + x[1]*t83 - x[2]*t84 + x[4]*t80 - x[5]*t81;
    const double t85 = -t62*t80 + t73*t29 - t30*t84 - t39*t83 - t44*t82 - t52*t81;
    const double o1 = u[1] - x[0]*t83 + x[2]*t85 - x[3]*t80 + x[5]*t82;
    const double o2 = u[2] + x[0]*t84 - x[1]*t85 + x[3]*t81 - x[4]*t82;
    const double o3 = u[3] - t84*x[5] + t83*x[4];
    const double o4 = u[4] + t85*x[5] - t83*x[3];
    const double o5 = u[5] - t85*x[4] + t84*x[3];
    const double t86 = t2*t85 + t16*t84 + t32*t83;
    const double t87 = -t19*t84 - t35*t83 - t9*t85;
    const double o6 = pd[208]*t86*t87 + pd[209]*t87*(pd[207] + t86) + pd[22]*t86*(t19*t84 + t35*t83 + t9*t85) + u[6];
    const double t88 = t5*t85 + t17*t84 + t33*t83;
    const double t89 = -t20*t84 - t36*t83 - t10*t85;
    const double o7 = pd[211]*t88*t89 + pd[212]*t89*(pd[210] + t88) + pd[23]*t88*(t20*t84 + t36*t83 + t10*t85) + u[7];
    const double t90 = t8*t85 + t18*t84 + t34*t83;
    const double t91 = -t11*t85 - t21*t84 - t37*t83;
    const double o8 = pd[214]*t90*t91 + pd[215]*t91*(pd[213] + t90) + pd[24]*t90*(t11*t85 + t21*t84 + t37*t83) + u[8];
    const double t92 = -pd[141]*t85 - pd[156]*t84 - pd[171]*t83 + pd[206]*x[6];
    const double o9 = t92;
    const double t93 = -pd[142]*t85 - pd[157]*t84 - pd[172]*t83 + pd[205]*x[7];
    const double o10 = t93;
    const double t94 = -pd[143]*t85 - pd[158]*t84 - pd[173]*t83 + pd[204]*x[8];
    const double o11 = t94;
    const double t95 = pd[233]*t85 + pd[234]*t84 + pd[235]*t83;
    const double t96 = pd[224]*t85 + pd[225]*t84 + pd[226]*t83;
    const double t97 = -t96*(pd[233]*t82 + pd[234]*t81 + pd[235]*t80) + t95*(pd[224]*t82 + pd[225]*t81 + pd[226]*t80);
    const double t98 = pd[222]*x[18] + pd[223];
    const double t99 = pd[219]*t85 + pd[220]*t84 + pd[221]*t83;
    const double o12 = -pd[242]*x[18] + pd[243]*t97 + (1.0/2.0)*t96*(-pd[227]*t82 - pd[228]*t81 - pd[229]*t80 - pd[230]*t85 - pd[231]*t84 - pd[232]*t83 + t96*t98) + (1.0/2.0)*t95*(pd[236]*t85 + pd[237]*t84 + pd[238]*t83 + pd[239]*t82 + pd[240]*t81 + pd[241]*t80 + t95*t98) + (1.0/2.0)*t99*(pd[216]*t85 + pd[217]*t84 + pd[218]*t83);
    const double t100 = pd[222]*x[19] + pd[247];
    const double o13 = -pd[260]*x[19] + pd[261]*t97 + (1.0/2.0)*t96*(-pd[248]*t82 - pd[249]*t81 - pd[250]*t80 - pd[251]*t85 - pd[252]*t84 - pd[253]*t83 + t96*t100) + (1.0/2.0)*t95*(pd[254]*t85 + pd[255]*t84 + pd[256]*t83 + pd[257]*t82 + pd[258]*t81 + pd[259]*t80 + t95*t100) + (1.0/2.0)*t99*(pd[244]*t85 + pd[245]*t84 + pd[246]*t83);
    const double t101 = pd[279]*t85 + pd[280]*t84 + pd[281]*t83;
    const double t102 = pd[270]*t85 + pd[271]*t84 + pd[272]*t83;
    const double t103 = -t102*(pd[279]*t82 + pd[280]*t81 + pd[281]*t80) + t101*(pd[270]*t82 + pd[271]*t81 + pd[272]*t80);
    const double t104 = pd[268]*x[20] + pd[269];
    const double t105 = pd[265]*t85 + pd[266]*t84 + pd[267]*t83;
    const double o14 = -pd[288]*x[20] + pd[289]*t103 + (1.0/2.0)*t102*(-pd[273]*t82 - pd[274]*t81 - pd[275]*t80 - pd[276]*t85 - pd[277]*t84 - pd[278]*t83 + t102*t104) + (1.0/2.0)*t101*(pd[282]*t85 + pd[283]*t84 + pd[284]*t83 + pd[285]*t82 + pd[286]*t81 + pd[287]*t80 + t101*t104) + (1.0/2.0)*t105*(pd[262]*t85 + pd[263]*t84 + pd[264]*t83);
    const double t106 = pd[268]*x[21] + pd[293];
    const double o15 = -pd[306]*x[21] + pd[307]*t103 + (1.0/2.0)*t102*(-pd[294]*t82 - pd[295]*t81 - pd[296]*t80 - pd[297]*t85 - pd[298]*t84 - pd[299]*t83 + t102*t106) + (1.0/2.0)*t101*(pd[300]*t85 + pd[301]*t84 + pd[302]*t83 + pd[303]*t82 + pd[304]*t81 + pd[305]*t80 + t101*t106) + (1.0/2.0)*t105*(pd[290]*t85 + pd[291]*t84 + pd[292]*t83);
    const double t107 = pd[325]*t85 + pd[326]*t84 + pd[327]*t83;
    const double t108 = pd[316]*t85 + pd[317]*t84 + pd[318]*t83;
    const double t109 = -t108*(pd[325]*t82 + pd[326]*t81 + pd[327]*t80) + t107*(pd[316]*t82 + pd[317]*t81 + pd[318]*t80);
    const double t110 = pd[314]*x[22] + pd[315];
    const double t111 = pd[311]*t85 + pd[312]*t84 + pd[313]*t83;
    const double o16 = -pd[334]*x[22] + pd[335]*t109 + (1.0/2.0)*t108*(-pd[319]*t82 - pd[320]*t81 - pd[321]*t80 - pd[322]*t85 - pd[323]*t84 - pd[324]*t83 + t108*t110) + (1.0/2.0)*t107*(pd[328]*t85 + pd[329]*t84 + pd[330]*t83 + pd[331]*t82 + pd[332]*t81 + pd[333]*t80 + t107*t110) + (1.0/2.0)*t111*(pd[308]*t85 + pd[309]*t84 + pd[310]*t83);
    const double t112 = pd[314]*x[23] + pd[339];
    const double o17 = -pd[352]*x[23] + pd[353]*t109 + (1.0/2.0)*t108*(-pd[340]*t82 - pd[341]*t81 - pd[342]*t80 - pd[343]*t85 - pd[344]*t84 - pd[345]*t83 + t108*t112) + (1.0/2.0)*t107*(pd[346]*t85 + pd[347]*t84 + pd[348]*t83 + pd[349]*t82 + pd[350]*t81 + pd[351]*t80 + t107*t112) + (1.0/2.0)*t111*(pd[336]*t85 + pd[337]*t84 + pd[338]*t83);
    const double t113 = -pd[144]*t85 - pd[159]*t84 - pd[174]*t83 - pd[180]*t82 - pd[186]*t81 - pd[192]*t80 + pd[203]*x[12];
    const double o18 = t113;
    const double t114 = -pd[145]*t85 - pd[160]*t84 - pd[175]*t83 - pd[181]*t82 - pd[187]*t81 - pd[193]*t80 + pd[202]*x[13];
    const double o19 = t114;
    const double t115 = -pd[146]*t85 - pd[161]*t84 - pd[176]*t83 - pd[182]*t82 - pd[188]*t81 - pd[194]*t80 + pd[201]*x[14];
    const double o20 = t115;
    const double t116 = -pd[147]*t85 - pd[162]*t84 - pd[177]*t83 - pd[183]*t82 - pd[189]*t81 - pd[195]*t80 + pd[200]*x[15];
    const double o21 = t116;
    const double t117 = -pd[148]*t85 - pd[163]*t84 - pd[178]*t83 - pd[184]*t82 - pd[190]*t81 - pd[196]*t80 + pd[199]*x[16];
    const double o22 = t117;
    const double t118 = -pd[149]*t85 - pd[164]*t84 - pd[179]*t83 - pd[185]*t82 - pd[191]*t81 - pd[197]*t80 + pd[198]*x[17];
    const double o23 = t118;
    const double o24 = (1.0/2.0)*(-t85*x[25] - t84*x[26] - t83*x[27]);
    const double o25 = (1.0/2.0)*(t85*x[24] - t84*x[27] + t83*x[26]);
    const double o26 = (1.0/2.0)*(t85*x[27] + t84*x[24] - t83*x[25]);
    const double o27 = (1.0/2.0)*(-t85*x[26] + t84*x[25] + t83*x[24]);
    if (chk && !((((((o0*0.0 + o1*0.0) + (o2*0.0 + o3*0.0)) + ((o4*0.0 + o5*0.0) + (o6*0.0 + o7*0.0))) + (((o8*0.0 + o9*0.0) + (o10*0.0 + o11*0.0)) + ((o12*0.0 + o13*0.0) + (o14*0.0 + o15*0.0)))) + ((((o16*0.0 + o17*0.0) + (o18*0.0 + o19*0.0)) + ((o20*0.0 + o21*0.0) + (o22*0.0 + o23*0.0))) + ((o24*0.0 + o25*0.0) + (o26*0.0 + o27*0.0)))) == 0.0)) return 3;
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
    xdot[18] = o18;
    xdot[19] = o19;
    xdot[20] = o20;
    xdot[21] = o21;
    xdot[22] = o22;
    xdot[23] = o23;
    xdot[24] = o24;
    xdot[25] = o25;
    xdot[26] = o26;
    xdot[27] = o27;
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as smallsat_cmg_rhs_core_ */
static int smallsat_cmg_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    const double t0 = cos(x[9]);
    const double t1 = sin(x[9]);
    const double t2 = pd[0]*t0 - pd[1]*t1;
    const double t3 = cos(x[10]);
    const double t4 = sin(x[10]);
    const double t5 = pd[2]*t3 - pd[3]*t4;
    const double t6 = cos(x[11]);
    const double t7 = sin(x[11]);
    const double t8 = pd[4]*t6 - pd[5]*t7;
    const double t9 = pd[0]*t1 + pd[1]*t0;
    const double t10 = pd[2]*t4 + pd[3]*t3;
    const double t11 = pd[4]*t7 + pd[5]*t6;
    const double t12 = (x[18]*x[18]) + (x[19]*x[19]);
    const double t13 = (x[20]*x[20]) + (x[21]*x[21]);
    const double t14 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t15 = pd[18] + pd[19]*(t2*t2) + pd[20]*(t5*t5) + pd[21]*(t8*t8) + pd[22]*(t9*t9) + pd[23]*(t10*t10) + pd[24]*(t11*t11) + pd[25]*t12 + pd[26]*x[18] + pd[27]*x[19] + pd[28]*t13 + pd[29]*x[20] + pd[30]*x[21] + pd[31]*t14 + pd[32]*x[22] + pd[33]*x[23];
    if (!(t15 > 0.0) || !isfinite(t15)) return 2;
    const double t16 = pd[6]*t0 - pd[7]*t1;
    const double t17 = pd[8]*t3 - pd[9]*t4;
    const double t18 = pd[10]*t6 - pd[11]*t7;
    const double t19 = pd[6]*t1 + pd[7]*t0;
    const double t20 = pd[8]*t4 + pd[9]*t3;
    const double t21 = pd[10]*t7 + pd[11]*t6;
    const double t22 = pd[22]*t9;
    const double t23 = pd[23]*t10;
    const double t24 = pd[24]*t11;
    const double t25 = pd[19]*t2;
    const double t26 = pd[20]*t5;
    const double t27 = pd[21]*t8;
    const double t28 = pd[34] + pd[35]*t12 + pd[36]*x[18] + pd[37]*x[19] + pd[38]*t13 + pd[39]*x[20] + pd[40]*x[21] + pd[41]*t14 + pd[42]*x[22] + pd[43]*x[23] + t19*t22 + t20*t23 + t21*t24 + t16*t25 + t17*t26 + t18*t27;
    const double t29 = 1.0/t15;
    const double t30 = t28*t29;
    const double t31 = pd[19]*(t16*t16) + pd[20]*(t17*t17) + pd[21]*(t18*t18) + pd[22]*(t19*t19) + pd[23]*(t20*t20) + pd[24]*(t21*t21) + pd[69] + pd[70]*t12 + pd[71]*x[18] + pd[72]*x[19] + pd[73]*t13 + pd[74]*x[20] + pd[75]*x[21] + pd[76]*t14 + pd[77]*x[22] + pd[78]*x[23] - t28*t30;
    if (!(t31 > 0.0) || !isfinite(t31)) return 2;
    const double t32 = pd[12]*t0 - pd[13]*t1;
    const double t33 = pd[14]*t3 - pd[15]*t4;
    const double t34 = pd[16]*t6 - pd[17]*t7;
    const double t35 = pd[12]*t1 + pd[13]*t0;
    const double t36 = pd[14]*t4 + pd[15]*t3;
    const double t37 = pd[16]*t7 + pd[17]*t6;
    const double t38 = pd[44] + pd[45]*t12 + pd[46]*x[18] + pd[47]*x[19] + pd[48]*t13 + pd[49]*x[20] + pd[50]*x[21] + pd[51]*t14 + pd[52]*x[22] + pd[53]*x[23] + t22*t35 + t23*t36 + t24*t37 + t25*t32 + t26*t33 + t27*t34;
    const double t39 = t38*t29;
    const double t40 = pd[19]*t16*t32 + pd[20]*t17*t33 + pd[21]*t18*t34 + pd[22]*t19*t35 + pd[23]*t20*t36 + pd[24]*t21*t37 + pd[79] + pd[80]*t12 + pd[81]*x[18] + pd[82]*x[19] + pd[83]*t13 + pd[84]*x[20] + pd[85]*x[21] + pd[86]*t14 + pd[87]*x[22] + pd[88]*x[23] - t28*t39;
    const double t41 = 1.0/t31;
    const double t42 = t40*t41;
    const double t43 = pd[104] + pd[105]*t12 + pd[106]*x[18] + pd[107]*x[19] + pd[108]*t13 + pd[109]*x[20] + pd[110]*x[21] + pd[111]*t14 + pd[112]*x[22] + pd[113]*x[23] + pd[19]*(t32*t32) + pd[20]*(t33*t33) + pd[21]*(t34*t34) + pd[22]*(t35*t35) + pd[23]*(t36*t36) + pd[24]*(t37*t37) - t40*t42 - t38*t39;
    if (!(t43 > 0.0) || !isfinite(t43)) return 2;
    const double t44 = pd[68]*t29;
    const double t45 = pd[89] + pd[90]*x[18] + pd[91]*x[19] + pd[92]*x[20] + pd[93]*x[21] + pd[94]*x[22] + pd[95]*x[23] - t28*t44;
    const double t46 = t45*t41;
    const double t47 = pd[114] + pd[115]*x[18] + pd[116]*x[19] + pd[117]*x[20] + pd[118]*x[21] + pd[119]*x[22] + pd[120]*x[23] - t40*t46 - t38*t44;
    const double t48 = 1.0/t43;
    const double t49 = t47*t48;
    const double t50 = pd[129] - pd[68]*t44 - t45*t46 - t47*t49;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = pd[54] + pd[55]*x[18] + pd[56]*x[19] + pd[57]*x[20] + pd[58]*x[21] + pd[59]*x[22] + pd[60]*x[23];
    const double t52 = t51*t29;
    const double t53 = pd[96] - t28*t52;
    const double t54 = t53*t41;
    const double t55 = pd[121] + pd[122]*x[18] + pd[123]*x[19] + pd[124]*x[20] + pd[125]*x[21] + pd[126]*x[22] + pd[127]*x[23] - t40*t54 - t38*t52;
    const double t56 = t55*t48;
    const double t57 = pd[130] - pd[68]*t52 - t45*t54 - t47*t56;
    const double t58 = 1.0/t50;
    const double t59 = t57*t58;
    const double t60 = pd[132] - t53*t54 - t55*t56 - t51*t52 - t57*t59;
    if (!(t60 > 0.0) || !isfinite(t60)) return 2;
    const double t61 = pd[61] + pd[62]*x[18] + pd[63]*x[19] + pd[64]*x[20] + pd[65]*x[21] + pd[66]*x[22] + pd[67]*x[23];
    const double t62 = t61*t29;
    const double t63 = pd[100]*x[20] + pd[101]*x[21] + pd[102]*x[22] + pd[103]*x[23] + pd[97] + pd[98]*x[18] + pd[99]*x[19] - t28*t62;
    const double t64 = t63*t41;
    const double t65 = pd[128] - t62*t38 - t40*t64;
    const double t66 = t65*t48;
    const double t67 = pd[131] - pd[68]*t62 - t45*t64 - t47*t66;
    const double t68 = t67*t58;
    const double t69 = pd[133] - t62*t51 - t53*t64 - t55*t66 - t57*t68;
    const double t70 = 1.0/t60;
    const double t71 = t69*t70;
    const double t72 = pd[134] - t62*t61 - t63*t64 - t65*t66 - t67*t68 - t69*t71;
    if (!(t72 > 0.0) || !isfinite(t72)) return 2;
    const double t73 = -pd[135]*t0 + pd[136]*t1 - pd[137]*t3 + pd[138]*t4 - pd[139]*t6 + pd[140]*t7 - pd[141]*x[6] - pd[142]*x[7] - pd[143]*x[8] - pd[144]*x[12] - pd[145]*x[13] - pd[146]*x[14] - pd[147]*x[15] - pd[148]*x[16] - pd[149]*x[17] + x[0];
    const double t74 = 1.0/t72;
    const double t75 = -pd[150]*t0 + pd[151]*t1 - pd[152]*t3 + pd[153]*t4 - pd[154]*t6 + pd[155]*t7 - pd[156]*x[6] - pd[157]*x[7] - pd[158]*x[8] - pd[159]*x[12] - pd[160]*x[13] - pd[161]*x[14] - pd[162]*x[15] - pd[163]*x[16] - pd[164]*x[17] - t73*t30 + x[1];
    const double t76 = -pd[165]*t0 + pd[166]*t1 - pd[167]*t3 + pd[168]*t4 - pd[169]*t6 + pd[170]*t7 - pd[171]*x[6] - pd[172]*x[7] - pd[173]*x[8] - pd[174]*x[12] - pd[175]*x[13] - pd[176]*x[14] - pd[177]*x[15] - pd[178]*x[16] - pd[179]*x[17] - t42*t75 - t73*t39 + x[2];
    const double t77 = -pd[180]*x[12] - pd[181]*x[13] - pd[182]*x[14] - pd[183]*x[15] - pd[184]*x[16] - pd[185]*x[17] - t46*t75 - t49*t76 - t73*t44 + x[3];
    const double t78 = -pd[186]*x[12] - pd[187]*x[13] - pd[188]*x[14] - pd[189]*x[15] - pd[190]*x[16] - pd[191]*x[17] - t54*t75 - t56*t76 - t59*t77 - t73*t52 + x[4];
    const double t79 = -pd[192]*x[12] - pd[193]*x[13] - pd[194]*x[14] - pd[195]*x[15] - pd[196]*x[16] - pd[197]*x[17] - t62*t73 - t64*t75 - t66*t76 - t68*t77 - t71*t78 + x[5];
    const double t80 = t74*t79;
    const double t81 = t70*t78 - t71*t80;
    const double t82 = t58*t77 - t59*t81 - t68*t80;
    const double t83 = t48*t76 - t49*t82 - t56*t81 - t66*t80;
    const double t84 = t41*t75 - t42*t83 - t46*t82 - t54*t81 - t64*t80;
    const double t85 = -t62*t80 + t73*t29 - t30*t84 - t39*t83 - t44*t82 - t52*t81;
    const double o0 = t85;
    const double o1 = t84;
    const double o2 = t83;
    const double o3 = t82;
    const double o4 = t81;
    const double o5 = t80;
    const double t86 = -pd[141]*t85 - pd[156]*t84 - pd[171]*t83 + pd[206]*x[6];
    const double o6 = t86;
    const double t87 = -pd[142]*t85 - pd[157]*t84 - pd[172]*t83 + pd[205]*x[7];
    const double o7 = t87;
    const double t88 = -pd[143]*t85 - pd[158]*t84 - pd[173]*t83 + pd[204]*x[8];
    const double o8 = t88;
    const double t89 = -pd[144]*t85 - pd[159]*t84 - pd[174]*t83 - pd[180]*t82 - pd[186]*t81 - pd[192]*t80 + pd[203]*x[12];
    const double o9 = t89;
    const double t90 = -pd[145]*t85 - pd[160]*t84 - pd[175]*t83 - pd[181]*t82 - pd[187]*t81 - pd[193]*t80 + pd[202]*x[13];
    const double o10 = t90;
    const double t91 = -pd[146]*t85 - pd[161]*t84 - pd[176]*t83 - pd[182]*t82 - pd[188]*t81 - pd[194]*t80 + pd[201]*x[14];
    const double o11 = t91;
    const double t92 = -pd[147]*t85 - pd[162]*t84 - pd[177]*t83 - pd[183]*t82 - pd[189]*t81 - pd[195]*t80 + pd[200]*x[15];
    const double o12 = t92;
    const double t93 = -pd[148]*t85 - pd[163]*t84 - pd[178]*t83 - pd[184]*t82 - pd[190]*t81 - pd[196]*t80 + pd[199]*x[16];
    const double o13 = t93;
    const double t94 = -pd[149]*t85 - pd[164]*t84 - pd[179]*t83 - pd[185]*t82 - pd[191]*t81 - pd[197]*t80 + pd[198]*x[17];
    const double o14 = t94;
    if (chk && !(((((o0*0.0 + o1*0.0) + (o2*0.0 + o3*0.0)) + ((o4*0.0 + o5*0.0) + (o6*0.0 + o7*0.0))) + (((o8*0.0 + o9*0.0) + (o10*0.0 + o11*0.0)) + ((o12*0.0 + o13*0.0) + o14*0.0))) == 0.0)) return 3;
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
    vbar[10] = o10;
    vbar[11] = o11;
    vbar[12] = o12;
    vbar[13] = o13;
    vbar[14] = o14;
    return 0;
}

/* xdot from (x, u, p) directly, for smallsat_cmg_rhs: the same equations, normal form and
 * factorization as smallsat_cmg_rhs_core_, but nothing hoisted into pd (when the parameter-only
 * work is redone on every call this is the cheaper form).  0 ok, 2 a pivot <= 0 or non-finite */
static int smallsat_cmg_rhs_direct_(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot)
{
    const double t0 = p[19] + p[17];
    if (!(t0 > 0.0) || !isfinite(t0)) return 2;
    const double t1 = p[31] + p[29];
    if (!(t1 > 0.0) || !isfinite(t1)) return 2;
    const double t2 = p[43] + p[41];
    if (!(t2 > 0.0) || !isfinite(t2)) return 2;
    const double t3 = p[56]*p[55];
    const double t4 = 1.0*t3;
    const double t5 = t4;
    if (!(t5 > 0.0) || !isfinite(t5)) return 2;
    const double t6 = t4;
    if (!(t6 > 0.0) || !isfinite(t6)) return 2;
    const double t7 = p[68]*p[67];
    const double t8 = 1.0*t7;
    const double t9 = t8;
    if (!(t9 > 0.0) || !isfinite(t9)) return 2;
    const double t10 = t8;
    if (!(t10 > 0.0) || !isfinite(t10)) return 2;
    const double t11 = p[80]*p[79];
    const double t12 = 1.0*t11;
    const double t13 = t12;
    if (!(t13 > 0.0) || !isfinite(t13)) return 2;
    const double t14 = t12;
    if (!(t14 > 0.0) || !isfinite(t14)) return 2;
    const double t15 = cos(x[9]);
    const double t16 = sin(x[9]);
    const double t17 = -p[14]*p[12] + p[15]*p[11];
    const double t18 = p[10]*t15 - t16*t17;
    const double t19 = (t18*t18);
    const double t20 = cos(x[10]);
    const double t21 = sin(x[10]);
    const double t22 = -p[26]*p[24] + p[27]*p[23];
    const double t23 = p[22]*t20 - t21*t22;
    const double t24 = (t23*t23);
    const double t25 = cos(x[11]);
    const double t26 = sin(x[11]);
    const double t27 = -p[38]*p[36] + p[39]*p[35];
    const double t28 = p[34]*t25 - t26*t27;
    const double t29 = (t28*t28);
    const double t30 = 1.0/p[56];
    const double t31 = p[53]*p[51] - p[54]*p[50];
    const double t32 = t30*t31;
    const double t33 = (p[56]*p[56]*p[56]);
    const double t34 = 0.33333333333333333*t33*p[55];
    const double t35 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t36 = t3*(t35*t35);
    const double t37 = p[46]*t30;
    const double t38 = p[47]*t30;
    const double t39 = p[48]*t30;
    const double t40 = t37*p[49] + t38*p[50] + t39*p[51];
    const double t41 = (p[56]*p[56])*p[55];
    const double t42 = t3*(t40*t40) + t41*t40;
    const double t43 = t34 + 1.0*t36 + 1.0*t42;
    const double t44 = t3*x[18];
    const double t45 = 0.7829917560396258*t44;
    const double t46 = t3*x[19];
    const double t47 = 0.4339358951107193*t46;
    const double t48 = -p[52]*p[51] + p[54]*p[49];
    const double t49 = p[52]*p[50] - p[53]*p[49];
    const double t50 = t37*t31 + t38*t48 + t39*t49;
    const double t51 = t50*t4;
    const double t52 = -t45*t35 - t47*t35 - t51*t35;
    const double t53 = 0.5*t41;
    const double t54 = 0.5688257437099108*t41;
    const double t55 = t3*t40;
    const double t56 = 0.7829917560396258*t55;
    const double t57 = 0.09076678688638697*t41;
    const double t58 = 0.4339358951107193*t55;
    const double t59 = -t50*t53 - t51*t40 - t54*x[18] - t56*x[18] - t57*x[19] - t58*x[19];
    const double t60 = t30*p[49];
    const double t61 = 1.5659835120792516*t44*t50 + 0.8678717902214386*t46*t50;
    const double t62 = (t50*t50)*t3 + t3*(x[18]*x[18]) + t3*(x[19]*x[19]);
    const double t63 = 1.0*t36 + 1.0*t62 + t61;
    const double t64 = t4*t40;
    const double t65 = -t53*t35 - t35*t64;
    const double t66 = 1.0/p[68];
    const double t67 = p[65]*p[63] - p[66]*p[62];
    const double t68 = t66*t67;
    const double t69 = (p[68]*p[68]*p[68]);
    const double t70 = 0.33333333333333333*t69*p[67];
    const double t71 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t72 = t7*(t71*t71);
    const double t73 = p[58]*t66;
    const double t74 = p[59]*t66;
    const double t75 = p[60]*t66;
    const double t76 = t73*p[61] + t74*p[62] + t75*p[63];
    const double t77 = (p[68]*p[68])*p[67];
    const double t78 = t7*(t76*t76) + t77*t76;
    const double t79 = t70 + 1.0*t72 + 1.0*t78;
    const double t80 = t7*x[20];
    const double t81 = 0.7829917560396258*t80;
    const double t82 = t7*x[21];
    const double t83 = 0.4339358951107193*t82;
    const double t84 = -p[64]*p[63] + p[66]*p[61];
    const double t85 = p[64]*p[62] - p[65]*p[61];
    const double t86 = t73*t67 + t74*t84 + t75*t85;
    const double t87 = t86*t8;
    const double t88 = -t81*t71 - t83*t71 - t87*t71;
    const double t89 = 0.5*t77;
    const double t90 = 0.5688257437099108*t77;
    const double t91 = t7*t76;
    const double t92 = 0.7829917560396258*t91;
    const double t93 = 0.09076678688638697*t77;
    const double t94 = 0.4339358951107193*t91;
    const double t95 = -t86*t89 - t87*t76 - t90*x[20] - t92*x[20] - t93*x[21] - t94*x[21];
    const double t96 = t66*p[61];
    const double t97 = 1.5659835120792516*t80*t86 + 0.8678717902214386*t82*t86;
    const double t98 = (t86*t86)*t7 + t7*(x[20]*x[20]) + t7*(x[21]*x[21]);
    const double t99 = 1.0*t72 + 1.0*t98 + t97;
    const double t100 = t8*t76;
    const double t101 = -t89*t71 - t100*t71;
    const double t102 = 1.0/p[80];
    const double t103 = p[77]*p[75] - p[78]*p[74];
    const double t104 = t102*t103;
    const double t105 = (p[80]*p[80]*p[80]);
    const double t106 = 0.33333333333333333*t105*p[79];
    const double t107 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t108 = t11*(t107*t107);
    const double t109 = p[70]*t102;
    const double t110 = p[71]*t102;
    const double t111 = p[72]*t102;
    const double t112 = t109*p[73] + t110*p[74] + t111*p[75];
    const double t113 = (p[80]*p[80])*p[79];
    const double t114 = t11*(t112*t112) + t113*t112;
    const double t115 = t106 + 1.0*t108 + 1.0*t114;
    const double t116 = t11*x[22];
    const double t117 = 0.7829917560396258*t116;
    const double t118 = t11*x[23];
    const double t119 = 0.4339358951107193*t118;
    const double t120 = -p[76]*p[75] + p[78]*p[73];
    const double t121 = p[76]*p[74] - p[77]*p[73];
    const double t122 = t109*t103 + t110*t120 + t111*t121;
    const double t123 = t122*t12;
    const double t124 = -t117*t107 - t119*t107 - t123*t107;
    const double t125 = 0.5*t113;
    const double t126 = 0.5688257437099108*t113;
    const double t127 = t11*t112;
    const double t128 = 0.7829917560396258*t127;
    const double t129 = 0.09076678688638697*t113;
    const double t130 = 0.4339358951107193*t127;
    const double t131 = -t122*t125 - t123*t112 - t126*x[22] - t128*x[22] - t129*x[23] - t130*x[23];
    const double t132 = t102*p[73];
    const double t133 = 1.5659835120792516*t116*t122 + 0.8678717902214386*t118*t122;
    const double t134 = (t122*t122)*t11 + t11*(x[22]*x[22]) + t11*(x[23]*x[23]);
    const double t135 = 1.0*t108 + 1.0*t134 + t133;
    const double t136 = t12*t112;
    const double t137 = -t125*t107 - t136*t107;
    const double t138 = (p[13]*p[13]);
    const double t139 = (p[25]*p[25]);
    const double t140 = (p[37]*p[37]);
    const double t141 = p[10]*t16 + t15*t17;
    const double t142 = (t141*t141);
    const double t143 = p[22]*t21 + t20*t22;
    const double t144 = (t143*t143);
    const double t145 = p[34]*t26 + t25*t27;
    const double t146 = (t145*t145);
    const double t147 = t34 + 1.0*t42 + 1.0*t62 + t61;
    const double t148 = t70 + 1.0*t78 + 1.0*t98 + t97;
    const double t149 = t106 + 1.0*t114 + 1.0*t134 + t133;
    const double t150 = p[19]*p[13];
    const double t151 = p[17]*p[13];
    const double t152 = t150 + t151;
    const double t153 = 1.0/t0;
    const double t154 = t152*t153;
    const double t155 = 1.0/t14;
    const double t156 = t129 + t130;
    const double t157 = 0.4339358951107193*p[79];
    const double t158 = t107*t157;
    const double t159 = -t158*p[73] + t156*p[76];
    const double t160 = t155*t159;
    const double t161 = 1.0/t1;
    const double t162 = p[31]*p[25];
    const double t163 = p[29]*p[25];
    const double t164 = t162 + t163;
    const double t165 = t161*t164;
    const double t166 = p[43]*p[37];
    const double t167 = p[41]*p[37];
    const double t168 = t166 + t167;
    const double t169 = 1.0/t2;
    const double t170 = t168*t169;
    const double t171 = t54 + t56;
    const double t172 = 0.7829917560396258*p[55];
    const double t173 = t35*t172;
    const double t174 = -t173*p[49] + t171*p[52];
    const double t175 = 1.0/t5;
    const double t176 = t174*t175;
    const double t177 = t57 + t58;
    const double t178 = 0.4339358951107193*p[55];
    const double t179 = t35*t178;
    const double t180 = -t179*p[49] + t177*p[52];
    const double t181 = 1.0/t6;
    const double t182 = t180*t181;
    const double t183 = t90 + t92;
    const double t184 = 0.7829917560396258*p[67];
    const double t185 = t71*t184;
    const double t186 = -t185*p[61] + t183*p[64];
    const double t187 = 1.0/t9;
    const double t188 = t186*t187;
    const double t189 = t93 + t94;
    const double t190 = 0.4339358951107193*p[67];
    const double t191 = t71*t190;
    const double t192 = -t191*p[61] + t189*p[64];
    const double t193 = 1.0/t10;
    const double t194 = t192*t193;
    const double t195 = t126 + t128;
    const double t196 = 0.7829917560396258*p[79];
    const double t197 = t107*t196;
    const double t198 = -t197*p[73] + t195*p[76];
    const double t199 = 1.0/t13;
    const double t200 = t198*t199;
    const double t201 = p[19]*t138 + p[31]*t139 + p[43]*t140 + p[18]*t19 + p[30]*t24 + p[42]*t29 + p[16]*t19 + p[28]*t24 + p[40]*t29 + p[20]*t142 + p[32]*t144 + p[44]*t146 + p[17]*t138 + p[17]*t142 + p[29]*t139 + p[29]*t144 + p[41]*t140 + p[41]*t146 + p[4] + t32*(t43*t32 + t52*p[52] + t59*t60) + t60*(t32*t59 + t60*t63 + t65*p[52]) + t68*(t79*t68 + t88*p[64] + t95*t96) + t96*(t68*t95 + t96*t99 + t101*p[64]) + t104*(t115*t104 + t124*p[76] + t131*t132) + t132*(t104*t131 + t132*t135 + t137*p[76]) - t152*t154 - t160*t159 - t165*t164 - t168*t170 - t174*t176 - t180*t182 - t186*t188 - t192*t194 - t198*t200 + p[52]*(t32*t52 + t60*t65 + t147*p[52]) + p[64]*(t68*t88 + t96*t101 + t148*p[64]) + p[76]*(t104*t124 + t132*t137 + t149*p[76]);
    if (!(t201 > 0.0) || !isfinite(t201)) return 2;
    const double t202 = t30*t48;
    const double t203 = t30*p[50];
    const double t204 = t43*t202 + t52*p[53] + t59*t203;
    const double t205 = t59*t202 + t65*p[53] + t63*t203;
    const double t206 = t66*t84;
    const double t207 = t66*p[62];
    const double t208 = t79*t206 + t88*p[65] + t95*t207;
    const double t209 = t95*t206 + t101*p[65] + t99*t207;
    const double t210 = t102*t120;
    const double t211 = t102*p[74];
    const double t212 = t115*t210 + t124*p[77] + t131*t211;
    const double t213 = t131*t210 + t137*p[77] + t135*t211;
    const double t214 = t52*t202 + t65*t203 + t147*p[53];
    const double t215 = t88*t206 + t101*t207 + t148*p[65];
    const double t216 = t124*t210 + t137*t211 + t149*p[77];
    const double t217 = (p[14]*p[14]);
    const double t218 = (p[26]*p[26]);
    const double t219 = (p[38]*p[38]);
    const double t220 = p[13]*p[12] - p[15]*p[10];
    const double t221 = p[11]*t16 + t220*t15;
    const double t222 = (t221*t221);
    const double t223 = p[25]*p[24] - p[27]*p[22];
    const double t224 = p[23]*t21 + t223*t20;
    const double t225 = (t224*t224);
    const double t226 = p[37]*p[36] - p[39]*p[34];
    const double t227 = p[35]*t26 + t226*t25;
    const double t228 = (t227*t227);
    const double t229 = p[11]*t15 - t220*t16;
    const double t230 = (t229*t229);
    const double t231 = p[23]*t20 - t223*t21;
    const double t232 = (t231*t231);
    const double t233 = p[35]*t25 - t226*t26;
    const double t234 = (t233*t233);
    const double t235 = p[31]*p[26];
    const double t236 = p[29]*p[26];
    const double t237 = t235 + t236;
    const double t238 = t237*t161;
    const double t239 = -t158*p[74] + t156*p[77];
    const double t240 = t155*t239;
    const double t241 = t221*t141;
    const double t242 = t224*t143;
    const double t243 = t227*t145;
    const double t244 = t229*t18;
    const double t245 = t23*t231;
    const double t246 = t28*t233;
    const double t247 = p[19]*p[14];
    const double t248 = p[17]*p[14];
    const double t249 = t247 + t248;
    const double t250 = t249*t153;
    const double t251 = p[43]*p[38];
    const double t252 = p[41]*p[38];
    const double t253 = t251 + t252;
    const double t254 = t253*t169;
    const double t255 = -t173*p[50] + t171*p[53];
    const double t256 = t255*t175;
    const double t257 = -t179*p[50] + t177*p[53];
    const double t258 = t257*t181;
    const double t259 = -t185*p[62] + t183*p[65];
    const double t260 = t259*t187;
    const double t261 = -t191*p[62] + t189*p[65];
    const double t262 = t261*t193;
    const double t263 = -t197*p[74] + t195*p[77];
    const double t264 = t263*t199;
    const double t265 = p[18]*t244 + p[30]*t245 + p[42]*t246 + p[16]*t244 + p[28]*t245 + p[40]*t246 + p[20]*t241 + p[32]*t242 + p[44]*t243 + p[17]*t241 + p[29]*t242 + p[41]*t243 + p[5] + p[14]*t150 + p[14]*t151 + p[26]*t162 + p[26]*t163 + p[38]*t166 + p[38]*t167 + t32*t204 + t60*t205 + t68*t208 + t96*t209 + t104*t212 + t132*t213 + t214*p[52] + t215*p[64] + t216*p[76] - t152*t250 - t240*t159 - t238*t164 - t168*t254 - t174*t256 - t180*t258 - t186*t260 - t192*t262 - t198*t264;
    const double t266 = 1.0/t201;
    const double t267 = t265*t266;
    const double t268 = p[19]*t217 + p[31]*t218 + p[43]*t219 + p[18]*t230 + p[30]*t232 + p[42]*t234 + p[16]*t230 + p[28]*t232 + p[40]*t234 + p[20]*t222 + p[32]*t225 + p[44]*t228 + p[17]*t217 + p[17]*t222 + p[29]*t218 + p[29]*t225 + p[41]*t219 + p[41]*t228 + p[7] + t202*t204 + t203*t205 + t206*t208 + t207*t209 + t210*t212 + t211*t213 + t214*p[53] + t215*p[65] + t216*p[77] - t237*t238 - t240*t239 - t265*t267 - t253*t254 - t249*t250 - t255*t256 - t257*t258 - t259*t260 - t261*t262 - t263*t264;
    if (!(t268 > 0.0) || !isfinite(t268)) return 2;
    const double t269 = t30*t49;
    const double t270 = t30*p[51];
    const double t271 = t43*t269 + t52*p[54] + t59*t270;
    const double t272 = t59*t269 + t65*p[54] + t63*t270;
    const double t273 = t66*t85;
    const double t274 = t66*p[63];
    const double t275 = t79*t273 + t88*p[66] + t95*t274;
    const double t276 = t95*t273 + t101*p[66] + t99*t274;
    const double t277 = t102*t121;
    const double t278 = t102*p[75];
    const double t279 = t115*t277 + t124*p[78] + t131*t278;
    const double t280 = t131*t277 + t137*p[78] + t135*t278;
    const double t281 = t52*t269 + t65*t270 + t147*p[54];
    const double t282 = t88*t273 + t101*t274 + t148*p[66];
    const double t283 = t124*t277 + t137*t278 + t149*p[78];
    const double t284 = (p[15]*p[15]);
    const double t285 = (p[27]*p[27]);
    const double t286 = (p[39]*p[39]);
    const double t287 = -p[13]*p[11] + p[14]*p[10];
    const double t288 = p[12]*t16 + t287*t15;
    const double t289 = (t288*t288);
    const double t290 = -p[25]*p[23] + p[26]*p[22];
    const double t291 = p[24]*t21 + t290*t20;
    const double t292 = (t291*t291);
    const double t293 = -p[37]*p[35] + p[38]*p[34];
    const double t294 = p[36]*t26 + t293*t25;
    const double t295 = (t294*t294);
    const double t296 = p[12]*t15 - t287*t16;
    const double t297 = (t296*t296);
    const double t298 = p[24]*t20 - t290*t21;
    const double t299 = (t298*t298);
    const double t300 = p[36]*t25 - t293*t26;
    const double t301 = (t300*t300);
    const double t302 = -t158*p[75] + t156*p[78];
    const double t303 = t155*t302;
    const double t304 = p[31]*p[27] + p[29]*p[27];
    const double t305 = t304*t161;
    const double t306 = t288*t141;
    const double t307 = t291*t143;
    const double t308 = t294*t145;
    const double t309 = t296*t18;
    const double t310 = t23*t298;
    const double t311 = t28*t300;
    const double t312 = p[19]*p[15] + p[17]*p[15];
    const double t313 = t312*t153;
    const double t314 = p[43]*p[39] + p[41]*p[39];
    const double t315 = t314*t169;
    const double t316 = -t173*p[51] + t171*p[54];
    const double t317 = t316*t175;
    const double t318 = -t179*p[51] + t177*p[54];
    const double t319 = t318*t181;
    const double t320 = -t185*p[63] + t183*p[66];
    const double t321 = t320*t187;
    const double t322 = -t191*p[63] + t189*p[66];
    const double t323 = t322*t193;
    const double t324 = -t197*p[75] + t195*p[78];
    const double t325 = t324*t199;
    const double t326 = p[18]*t309 + p[30]*t310 + p[42]*t311 + p[16]*t309 + p[28]*t310 + p[40]*t311 + p[20]*t306 + p[32]*t307 + p[44]*t308 + p[17]*t306 + p[29]*t307 + p[41]*t308 + p[6] + p[15]*t150 + p[15]*t151 + p[27]*t162 + p[27]*t163 + p[39]*t166 + p[39]*t167 + t32*t271 + t60*t272 + t68*t275 + t96*t276 + t104*t279 + t132*t280 + t281*p[52] + t282*p[64] + t283*p[76] - t152*t313 - t303*t159 - t305*t164 - t168*t315 - t174*t317 - t180*t319 - t186*t321 - t192*t323 - t198*t325;
    const double t327 = t326*t266;
    const double t328 = t221*t288;
    const double t329 = t224*t291;
    const double t330 = t227*t294;
    const double t331 = t229*t296;
    const double t332 = t231*t298;
    const double t333 = t233*t300;
    const double t334 = p[18]*t331 + p[30]*t332 + p[42]*t333 + p[16]*t331 + p[28]*t332 + p[40]*t333 + p[20]*t328 + p[32]*t329 + p[44]*t330 + p[17]*t328 + p[29]*t329 + p[41]*t330 + p[8] + p[15]*t247 + p[15]*t248 + p[27]*t235 + p[27]*t236 + p[39]*t251 + p[39]*t252 + t202*t271 + t203*t272 + t206*t275 + t207*t276 + t210*t279 + t211*t280 + t281*p[53] + t282*p[65] + t283*p[77] - t237*t305 - t303*t239 - t265*t327 - t253*t315 - t249*t313 - t255*t317 - t257*t319 - t259*t321 - t261*t323 - t263*t325;
    const double t335 = 1.0/t268;
    const double t336 = t334*t335;
    const double t337 = p[19]*t284 + p[31]*t285 + p[43]*t286 + p[18]*t297 + p[30]*t299 + p[42]*t301 + p[16]*t297 + p[28]*t299 + p[40]*t301 + p[20]*t289 + p[32]*t292 + p[44]*t295 + p[17]*t284 + p[17]*t289 + p[29]*t285 + p[29]*t292 + p[41]*t286 + p[41]*t295 + p[9] + t269*t271 + t270*t272 + t273*t275 + t274*t276 + t277*t279 + t278*t280 + t281*p[54] + t282*p[66] + t283*p[78] - t303*t302 - t304*t305 - t326*t327 - t334*t336 - t314*t315 - t316*t317 - t312*t313 - t318*t319 - t320*t321 - t322*t323 - t324*t325;
    if (!(t337 > 0.0) || !isfinite(t337)) return 2;
    const double t338 = -p[0];
    const double t339 = t103*t157;
    const double t340 = t155*t339;
    const double t341 = 1.0*t35*p[55];
    const double t342 = t53 + t64;
    const double t343 = -t342;
    const double t344 = t341*p[49] + t343*p[52];
    const double t345 = t45 + t47 + t51;
    const double t346 = -t341*t31 + t345*p[52];
    const double t347 = 1.0*t71*p[67];
    const double t348 = t89 + t100;
    const double t349 = -t348;
    const double t350 = t347*p[61] + t349*p[64];
    const double t351 = t81 + t83 + t87;
    const double t352 = -t347*t67 + t351*p[64];
    const double t353 = 1.0*t107*p[79];
    const double t354 = t125 + t136;
    const double t355 = -t354;
    const double t356 = t353*p[73] + t355*p[76];
    const double t357 = t117 + t119 + t123;
    const double t358 = -t353*t103 + t357*p[76];
    const double t359 = -t345;
    const double t360 = t32*t342 + t60*t359;
    const double t361 = -t351;
    const double t362 = t68*t348 + t96*t361;
    const double t363 = -t357;
    const double t364 = t104*t354 + t132*t363;
    const double t365 = t172*t31;
    const double t366 = t365*t175;
    const double t367 = t31*t178;
    const double t368 = t367*t181;
    const double t369 = t184*t67;
    const double t370 = t369*t187;
    const double t371 = t67*t190;
    const double t372 = t371*t193;
    const double t373 = t196*t103;
    const double t374 = t373*t199;
    const double t375 = t32*t344 + t60*t346 + t68*t350 + t96*t352 + t104*t356 + t132*t358 + t360*p[52] + t362*p[64] + t364*p[76] - t340*t159 - t174*t366 - t180*t368 - t186*t370 - t192*t372 - t198*t374;
    const double t376 = t375*t266;
    const double t377 = p[3] + t202*t344 + t203*t346 + t206*t350 + t207*t352 + t210*t356 + t211*t358 + t360*p[53] + t362*p[65] + t364*p[77] - t340*t239 - t265*t376 - t255*t366 - t257*t368 - t259*t370 - t261*t372 - t263*t374;
    const double t378 = t377*t335;
    const double t379 = -p[2] + t30*t344*t49 + t30*t346*p[51] + t350*t66*t85 + t356*t102*t121 + t352*t66*p[63] + t358*t102*p[75] + t360*p[54] + t362*p[66] + t364*p[78] - t340*t302 - t326*t376 - t334*t378 - t316*t366 - t318*t368 - t320*t370 - t322*t372 - t324*t374;
    const double t380 = 1.0/t337;
    const double t381 = t379*t380;
    const double t382 = t30*p[55];
    const double t383 = t66*p[67];
    const double t384 = t102*p[79];
    const double t385 = 1.0*t3*(p[52]*p[52]) + 1.0*(t31*t31)*t382 - t338 + 1.0*t382*(p[49]*p[49]) + 1.0*t383*(t67*t67) + 1.0*t383*(p[61]*p[61]) + 1.0*t384*(t103*t103) + 1.0*t384*(p[73]*p[73]) + 1.0*t7*(p[64]*p[64]) + 1.0*t11*(p[76]*p[76]) - t340*t339 - t375*t376 - t377*t378 - t379*t381 - t365*t366 - t367*t368 - t369*t370 - t371*t372 - t373*t374;
    if (!(t385 > 0.0) || !isfinite(t385)) return 2;
    const double t386 = t120*t157;
    const double t387 = t155*t386;
    const double t388 = t341*p[50] + t343*p[53];
    const double t389 = -t341*t48 + t345*p[53];
    const double t390 = t347*p[62] + t349*p[65];
    const double t391 = -t347*t84 + t351*p[65];
    const double t392 = t353*p[74] + t355*p[77];
    const double t393 = -t353*t120 + t357*p[77];
    const double t394 = t202*t342 + t203*t359;
    const double t395 = t206*t348 + t207*t361;
    const double t396 = t210*t354 + t211*t363;
    const double t397 = t172*t48;
    const double t398 = t397*t175;
    const double t399 = t48*t178;
    const double t400 = t399*t181;
    const double t401 = t184*t84;
    const double t402 = t401*t187;
    const double t403 = t84*t190;
    const double t404 = t403*t193;
    const double t405 = t196*t120;
    const double t406 = t405*t199;
    const double t407 = -p[3] + t32*t388 + t60*t389 + t68*t390 + t96*t391 + t104*t392 + t132*t393 + t394*p[52] + t395*p[64] + t396*p[76] - t387*t159 - t174*t398 - t180*t400 - t186*t402 - t192*t404 - t198*t406;
    const double t408 = t407*t266;
    const double t409 = t202*t388 + t203*t389 + t206*t390 + t207*t391 + t210*t392 + t211*t393 + t394*p[53] + t395*p[65] + t396*p[77] - t387*t239 - t265*t408 - t255*t398 - t257*t400 - t259*t402 - t261*t404 - t263*t406;
    const double t410 = t409*t335;
    const double t411 = p[1] + t269*t388 + t270*t389 + t273*t390 + t274*t391 + t277*t392 + t278*t393 + t394*p[54] + t395*p[66] + t396*p[78] - t387*t302 - t326*t408 - t334*t410 - t316*t398 - t318*t400 - t320*t402 - t322*t404 - t324*t406;
    const double t412 = t411*t380;
    const double t413 = t32*p[55];
    const double t414 = t3*p[52];
    const double t415 = t7*p[64];
    const double t416 = t11*p[76];
    const double t417 = t60*p[55];
    const double t418 = t96*p[67];
    const double t419 = t132*p[79];
    const double t420 = t68*p[67];
    const double t421 = t104*p[79];
    const double t422 = 1.0*t48*t413 + 1.0*t414*p[53] + 1.0*t415*p[65] + 1.0*t416*p[77] + 1.0*t417*p[50] + 1.0*t418*p[62] + 1.0*t419*p[74] + 1.0*t420*t84 + 1.0*t421*t120 - t387*t339 - t375*t408 - t377*t410 - t379*t412 - t365*t398 - t367*t400 - t369*t402 - t371*t404 - t373*t406;
    const double t423 = 1.0/t385;
    const double t424 = t422*t423;
    const double t425 = 1.0*t3*(p[53]*p[53]) + 1.0*(t48*t48)*t382 - t338 + 1.0*t382*(p[50]*p[50]) + 1.0*t383*(t84*t84) + 1.0*t383*(p[62]*p[62]) + 1.0*t384*(t120*t120) + 1.0*t384*(p[74]*p[74]) + 1.0*t7*(p[65]*p[65]) + 1.0*t11*(p[77]*p[77]) - t387*t386 - t407*t408 - t409*t410 - t411*t412 - t422*t424 - t397*t398 - t399*t400 - t401*t402 - t403*t404 - t405*t406;
    if (!(t425 > 0.0) || !isfinite(t425)) return 2;
    const double t426 = t121*t157;
    const double t427 = t426*t155;
    const double t428 = t341*p[51] + t343*p[54];
    const double t429 = -t341*t49 + t345*p[54];
    const double t430 = t347*p[63] + t349*p[66];
    const double t431 = -t347*t85 + t351*p[66];
    const double t432 = t353*p[75] + t355*p[78];
    const double t433 = -t353*t121 + t357*p[78];
    const double t434 = t269*t342 + t270*t359;
    const double t435 = t273*t348 + t274*t361;
    const double t436 = t277*t354 + t278*t363;
    const double t437 = t172*t49;
    const double t438 = t437*t175;
    const double t439 = t49*t178;
    const double t440 = t439*t181;
    const double t441 = t184*t85;
    const double t442 = t441*t187;
    const double t443 = t85*t190;
    const double t444 = t443*t193;
    const double t445 = t196*t121;
    const double t446 = t445*t199;
    const double t447 = p[2] + t32*t428 + t60*t429 + t68*t430 + t96*t431 + t104*t432 + t132*t433 + t434*p[52] + t435*p[64] + t436*p[76] - t427*t159 - t174*t438 - t180*t440 - t186*t442 - t192*t444 - t198*t446;
    const double t448 = t447*t266;
    const double t449 = -p[1] + t202*t428 + t203*t429 + t206*t430 + t207*t431 + t210*t432 + t211*t433 + t434*p[53] + t435*p[65] + t436*p[77] - t427*t239 - t265*t448 - t255*t438 - t257*t440 - t259*t442 - t261*t444 - t263*t446;
    const double t450 = t449*t335;
    const double t451 = t269*t428 + t270*t429 + t273*t430 + t274*t431 + t277*t432 + t278*t433 + t434*p[54] + t435*p[66] + t436*p[78] - t427*t302 - t326*t448 - t334*t450 - t316*t438 - t318*t440 - t320*t442 - t322*t444 - t324*t446;
    const double t452 = t451*t380;
    const double t453 = 1.0*t49*t413 + 1.0*t414*p[54] + 1.0*t415*p[66] + 1.0*t416*p[78] + 1.0*t417*p[51] + 1.0*t418*p[63] + 1.0*t419*p[75] + 1.0*t420*t85 + 1.0*t421*t121 - t427*t339 - t375*t448 - t377*t450 - t379*t452 - t365*t438 - t367*t440 - t369*t442 - t371*t444 - t373*t446;
    const double t454 = t453*t423;
    const double t455 = 1.0*t3*p[53]*p[54] + 1.0*t202*t49*p[55] + 1.0*t203*p[51]*p[55] + 1.0*t206*t85*p[67] + 1.0*t207*p[63]*p[67] + 1.0*t210*t121*p[79] + 1.0*t211*p[75]*p[79] + 1.0*t7*p[65]*p[66] + 1.0*t11*p[77]*p[78] - t427*t386 - t407*t448 - t409*t450 - t411*t452 - t422*t454 - t397*t438 - t399*t440 - t401*t442 - t403*t444 - t405*t446;
    const double t456 = 1.0/t425;
    const double t457 = t455*t456;
    const double t458 = 1.0*t3*(p[54]*p[54]) + 1.0*(t49*t49)*t382 - t338 + 1.0*t382*(p[51]*p[51]) + 1.0*t383*(t85*t85) + 1.0*t383*(p[63]*p[63]) + 1.0*t384*(t121*t121) + 1.0*t384*(p[75]*p[75]) + 1.0*t7*(p[66]*p[66]) + 1.0*t11*(p[78]*p[78]) - t426*t427 - t447*t448 - t449*t450 - t451*t452 - t453*t454 - t455*t457 - t437*t438 - t439*t440 - t441*t442 - t443*t444 - t445*t446;
    if (!(t458 > 0.0) || !isfinite(t458)) return 2;
    const double t459 = p[16]*p[21];
    const double t460 = p[28]*p[33];
    const double t461 = p[40]*p[45];
    const double t462 = -t23*t460 - t28*t461 - t459*t18 - t160*x[17] - t165*x[7] - t170*x[8] - t176*x[12] - t182*x[13] - t154*x[6] - t188*x[14] - t194*x[15] - t200*x[16] + x[0];
    const double t463 = -t229*t459 - t231*t460 - t233*t461 - t240*x[17] - t267*t462 - t238*x[7] - t254*x[8] - t256*x[12] - t258*x[13] - t250*x[6] - t260*x[14] - t262*x[15] - t264*x[16] + x[1];
    const double t464 = -t296*t459 - t298*t460 - t300*t461 - t303*x[17] - t327*t462 - t336*t463 - t305*x[7] - t315*x[8] - t317*x[12] - t319*x[13] - t321*x[14] - t313*x[6] - t323*x[15] - t325*x[16] + x[2];
    const double t465 = -t340*x[17] - t376*t462 - t378*t463 - t381*t464 - t366*x[12] - t368*x[13] - t370*x[14] - t372*x[15] - t374*x[16] + x[3];
    const double t466 = -t387*x[17] - t408*t462 - t410*t463 - t412*t464 - t424*t465 - t398*x[12] - t400*x[13] - t402*x[14] - t404*x[15] - t406*x[16] + x[4];
    const double t467 = 1.0/t458;
    const double t468 = -t427*x[17] - t448*t462 - t450*t463 - t452*t464 - t454*t465 - t457*t466 - t438*x[12] - t440*x[13] - t442*x[14] - t444*x[15] - t446*x[16] + x[5];
    const double t469 = t467*t468;
    const double t470 = t456*t466 - t457*t469;
    const double t471 = t423*t465 - t424*t470 - t454*t469;
    const double t472 = t380*t464 - t381*t471 - t412*t470 - t452*t469;
    const double t473 = t335*t463 - t336*t472 - t378*t471 - t410*t470 - t450*t469;
    const double o0 = u[0] + x[1]*t472 - x[2]*t473 + x[4]*t469 - x[5]*t470;
    const double t474 = t266*t462 - t267*t473 - t327*t472 - t376*t471 - t408*t470 - t448*t469;
    const double o1 = u[1] - x[0]*t472 + x[2]*t474 - x[3]*t469 + x[5]*t471;
    const double o2 = u[2] + x[0]*t473 - x[1]*t474 + x[3]*t470 - x[4]*t471;
    const double o3 = u[3] - t473*x[5] + t472*x[4];
    const double o4 = u[4] + t474*x[5] - t472*x[3];
    const double o5 = u[5] - t474*x[4] + t473*x[3];
    const double t475 = t229*t473 + t296*t472 + t18*t474;
    const double t476 = t475*(t221*t473 + t288*t472 + t141*t474);
    const double t477 = -t221*t473 - t288*t472 - t141*t474;
    const double o6 = p[18]*t475*t477 + p[16]*t477*(t475 + p[21]) + p[20]*t476 + p[17]*t476 + u[6];
    const double t478 = t23*t474 + t231*t473 + t298*t472;
    const double t479 = t478*(t224*t473 + t291*t472 + t143*t474);
    const double t480 = -t224*t473 - t291*t472 - t143*t474;
    const double o7 = p[30]*t478*t480 + p[28]*t480*(t478 + p[33]) + p[32]*t479 + p[29]*t479 + u[7];
    const double t481 = t28*t474 + t233*t473 + t300*t472;
    const double t482 = t481*(t227*t473 + t294*t472 + t145*t474);
    const double t483 = -t227*t473 - t294*t472 - t145*t474;
    const double o8 = p[42]*t481*t483 + p[40]*t483*(t481 + p[45]) + p[44]*t482 + p[41]*t482 + u[8];
    const double t484 = t153*x[6] - t154*t474 - t250*t473 - t313*t472;
    const double o9 = t484;
    const double t485 = t161*x[7] - t165*t474 - t238*t473 - t305*t472;
    const double o10 = t485;
    const double t486 = t169*x[8] - t170*t474 - t254*t473 - t315*t472;
    const double o11 = t486;
    const double t487 = p[52]*t474 + p[53]*t473 + p[54]*t472;
    const double t488 = t3*(t60*t471 + t203*t470 + t270*t469);
    const double t489 = p[52]*t471 + p[53]*t470 + p[54]*t469;
    const double t490 = t60*t474 + t203*t473 + t270*t472;
    const double t491 = -t487*t488 + t489*t490*p[56]*p[55];
    const double t492 = t32*t474 + t202*t473 + t269*t472;
    const double t493 = t3*t35;
    const double t494 = -t488 - t492*t493;
    const double t495 = t50*t3;
    const double t496 = 2.0*t44 + 1.5659835120792516*t495;
    const double t497 = t3*t489;
    const double t498 = -t171;
    const double t499 = t487*t493;
    const double t500 = p[57]/t33;
    const double o12 = -12.362363368326191*t500*x[18] + (1.0/2.0)*t487*(t487*t496 + 0.7829917560396258*t494) + (1.0/2.0)*t490*(t490*t496 + t492*t498 + 0.7829917560396258*t497) + 0.3914958780198129*t491 + (1.0/2.0)*t492*(t490*t498 - 0.7829917560396258*t499);
    const double t501 = 2.0*t46 + 0.8678717902214386*t495;
    const double t502 = -t177;
    const double o13 = -485.51881851337106*t500*x[19] + (1.0/2.0)*t487*(t487*t501 + 0.4339358951107193*t494) + (1.0/2.0)*t490*(t490*t501 + t492*t502 + 0.4339358951107193*t497) + 0.21696794755535965*t491 + (1.0/2.0)*t492*(t490*t502 - 0.4339358951107193*t499);
    const double t503 = p[64]*t474 + p[65]*t473 + p[66]*t472;
    const double t504 = t7*(t96*t471 + t207*t470 + t274*t469);
    const double t505 = p[64]*t471 + p[65]*t470 + p[66]*t469;
    const double t506 = t96*t474 + t207*t473 + t274*t472;
    const double t507 = -t503*t504 + t505*t506*p[68]*p[67];
    const double t508 = t68*t474 + t206*t473 + t273*t472;
    const double t509 = t7*t71;
    const double t510 = -t504 - t508*t509;
    const double t511 = t86*t7;
    const double t512 = 2.0*t80 + 1.5659835120792516*t511;
    const double t513 = t505*t7;
    const double t514 = -t183;
    const double t515 = t503*t509;
    const double t516 = p[69]/t69;
    const double o14 = -12.362363368326191*t516*x[20] + (1.0/2.0)*t503*(t503*t512 + 0.7829917560396258*t510) + (1.0/2.0)*t506*(t506*t512 + t508*t514 + 0.7829917560396258*t513) + 0.3914958780198129*t507 + (1.0/2.0)*t508*(t506*t514 - 0.7829917560396258*t515);
    const double t517 = 2.0*t82 + 0.8678717902214386*t511;
    const double t518 = -t189;
    const double o15 = -485.51881851337106*t516*x[21] + (1.0/2.0)*t503*(t503*t517 + 0.4339358951107193*t510) + (1.0/2.0)*t506*(t506*t517 + t508*t518 + 0.4339358951107193*t513) + 0.21696794755535965*t507 + (1.0/2.0)*t508*(t506*t518 - 0.4339358951107193*t515);
    const double t519 = p[76]*t474 + p[77]*t473 + p[78]*t472;
    const double t520 = t11*(t132*t471 + t211*t470 + t278*t469);
    const double t521 = p[76]*t471 + p[77]*t470 + p[78]*t469;
    const double t522 = t132*t474 + t211*t473 + t278*t472;
    const double t523 = -t519*t520 + t521*t522*p[80]*p[79];
    const double t524 = t104*t474 + t210*t473 + t277*t472;
    const double t525 = t11*t107;
    const double t526 = -t520 - t524*t525;
    const double t527 = t122*t11;
    const double t528 = 2.0*t116 + 1.5659835120792516*t527;
    const double t529 = t521*t11;
    const double t530 = -t195;
    const double t531 = t519*t525;
    const double t532 = p[81]/t105;
    const double o16 = -12.362363368326191*t532*x[22] + (1.0/2.0)*t519*(t519*t528 + 0.7829917560396258*t526) + (1.0/2.0)*t522*(t522*t528 + t524*t530 + 0.7829917560396258*t529) + 0.3914958780198129*t523 + (1.0/2.0)*t524*(t522*t530 - 0.7829917560396258*t531);
    const double t533 = 2.0*t118 + 0.8678717902214386*t527;
    const double t534 = -t156;
    const double o17 = -485.51881851337106*t532*x[23] + (1.0/2.0)*t519*(t519*t533 + 0.4339358951107193*t526) + (1.0/2.0)*t522*(t522*t533 + t524*t534 + 0.4339358951107193*t529) + 0.21696794755535965*t523 + (1.0/2.0)*t524*(t522*t534 - 0.4339358951107193*t531);
    const double t535 = t175*x[12] - t176*t474 - t256*t473 - t317*t472 - t366*t471 - t398*t470 - t438*t469;
    const double o18 = t535;
    const double t536 = t181*x[13] - t182*t474 - t258*t473 - t319*t472 - t368*t471 - t400*t470 - t440*t469;
    const double o19 = t536;
    const double t537 = t187*x[14] - t188*t474 - t260*t473 - t321*t472 - t370*t471 - t402*t470 - t442*t469;
    const double o20 = t537;
    const double t538 = t193*x[15] - t194*t474 - t262*t473 - t323*t472 - t372*t471 - t404*t470 - t444*t469;
    const double o21 = t538;
    const double t539 = t199*x[16] - t200*t474 - t264*t473 - t325*t472 - t374*t471 - t406*t470 - t446*t469;
    const double o22 = t539;
    const double t540 = t155*x[17] - t160*t474 - t240*t473 - t303*t472 - t340*t471 - t387*t470 - t427*t469;
    const double o23 = t540;
    const double o24 = (1.0/2.0)*(-t474*x[25] - t473*x[26] - t472*x[27]);
    const double o25 = (1.0/2.0)*(t474*x[24] - t473*x[27] + t472*x[26]);
    const double o26 = (1.0/2.0)*(t474*x[27] + t473*x[24] - t472*x[25]);
    const double o27 = (1.0/2.0)*(-t474*x[26] + t473*x[25] + t472*x[24]);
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
    xdot[18] = o18;
    xdot[19] = o19;
    xdot[20] = o20;
    xdot[21] = o21;
    xdot[22] = o22;
    xdot[23] = o23;
    xdot[24] = o24;
    xdot[25] = o25;
    xdot[26] = o26;
    xdot[27] = o27;
    return 0;
}

/* Phi's stored entries (packed, elimination order) from (x, p), for smallsat_cmg_phi */
static void smallsat_cmg_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L)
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
    const double a12 = p[56]*p[55];
    const double a13 = 1.0*a12;
    const double a14 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a15 = 0.7829917560396258*p[55];
    const double a16 = a14*a15;
    const double a17 = (p[56]*p[56])*p[55];
    const double a18 = 0.5688257437099108*a17;
    const double a19 = 1.0/p[56];
    const double a20 = a19*p[46];
    const double a21 = a19*p[47];
    const double a22 = a19*p[48];
    const double a23 = a20*p[49] + a21*p[50] + a22*p[51];
    const double a24 = a12*a23;
    const double a25 = 0.7829917560396258*a24;
    const double a26 = a18 + a25;
    const double a27 = p[53]*p[51] - p[54]*p[50];
    const double a28 = -p[52]*p[51] + p[54]*p[49];
    const double a29 = p[52]*p[50] - p[53]*p[49];
    const double a30 = 0.4339358951107193*p[55];
    const double a31 = a14*a30;
    const double a32 = 0.09076678688638697*a17;
    const double a33 = 0.4339358951107193*a24;
    const double a34 = a32 + a33;
    const double a35 = p[68]*p[67];
    const double a36 = 1.0*a35;
    const double a37 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a38 = 0.7829917560396258*p[67];
    const double a39 = a37*a38;
    const double a40 = (p[68]*p[68])*p[67];
    const double a41 = 0.5688257437099108*a40;
    const double a42 = 1.0/p[68];
    const double a43 = a42*p[58];
    const double a44 = a42*p[59];
    const double a45 = a42*p[60];
    const double a46 = a43*p[61] + a44*p[62] + a45*p[63];
    const double a47 = a35*a46;
    const double a48 = 0.7829917560396258*a47;
    const double a49 = a41 + a48;
    const double a50 = p[65]*p[63] - p[66]*p[62];
    const double a51 = -p[64]*p[63] + p[66]*p[61];
    const double a52 = p[64]*p[62] - p[65]*p[61];
    const double a53 = 0.4339358951107193*p[67];
    const double a54 = a37*a53;
    const double a55 = 0.09076678688638697*a40;
    const double a56 = 0.4339358951107193*a47;
    const double a57 = a55 + a56;
    const double a58 = p[80]*p[79];
    const double a59 = 1.0*a58;
    const double a60 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a61 = 0.7829917560396258*p[79];
    const double a62 = a60*a61;
    const double a63 = (p[80]*p[80])*p[79];
    const double a64 = 0.5688257437099108*a63;
    const double a65 = 1.0/p[80];
    const double a66 = a65*p[70];
    const double a67 = a65*p[71];
    const double a68 = a65*p[72];
    const double a69 = a66*p[73] + a67*p[74] + a68*p[75];
    const double a70 = a58*a69;
    const double a71 = 0.7829917560396258*a70;
    const double a72 = a64 + a71;
    const double a73 = p[77]*p[75] - p[78]*p[74];
    const double a74 = -p[76]*p[75] + p[78]*p[73];
    const double a75 = p[76]*p[74] - p[77]*p[73];
    const double a76 = 0.4339358951107193*p[79];
    const double a77 = a60*a76;
    const double a78 = 0.09076678688638697*a63;
    const double a79 = 0.4339358951107193*a70;
    const double a80 = a78 + a79;
    const double a81 = (p[13]*p[13]);
    const double a82 = (p[25]*p[25]);
    const double a83 = (p[37]*p[37]);
    const double a84 = sin(x[9]);
    const double a85 = cos(x[9]);
    const double a86 = -p[14]*p[12] + p[15]*p[11];
    const double a87 = a84*p[10] + a85*a86;
    const double a88 = (a87*a87);
    const double a89 = sin(x[10]);
    const double a90 = cos(x[10]);
    const double a91 = -p[26]*p[24] + p[27]*p[23];
    const double a92 = a89*p[22] + a90*a91;
    const double a93 = (a92*a92);
    const double a94 = sin(x[11]);
    const double a95 = cos(x[11]);
    const double a96 = -p[38]*p[36] + p[39]*p[35];
    const double a97 = a94*p[34] + a95*a96;
    const double a98 = (a97*a97);
    const double a99 = -a84*a86 + a85*p[10];
    const double a100 = (a99*a99);
    const double a101 = -a89*a91 + a90*p[22];
    const double a102 = (a101*a101);
    const double a103 = -a94*a96 + a95*p[34];
    const double a104 = (a103*a103);
    const double a105 = a13*(a14*a14);
    const double a106 = a13*(a23*a23) + 1.0*a17*a23 + 0.33333333333333333*(p[56]*p[56]*p[56])*p[55];
    const double a107 = a105 + a106;
    const double a108 = a19*a27;
    const double a109 = a12*x[18];
    const double a110 = 0.7829917560396258*a109;
    const double a111 = a12*x[19];
    const double a112 = 0.4339358951107193*a111;
    const double a113 = a20*a27 + a21*a28 + a22*a29;
    const double a114 = a113*a13;
    const double a115 = -(a110*a14 + a112*a14 + a114*a14);
    const double a116 = 0.5*a17;
    const double a117 = -(a113*a116 + a114*a23 + a18*x[18] + a25*x[18] + a32*x[19] + a33*x[19]);
    const double a118 = a19*p[49];
    const double a119 = a36*(a37*a37);
    const double a120 = a36*(a46*a46) + 1.0*a40*a46 + 0.33333333333333333*(p[68]*p[68]*p[68])*p[67];
    const double a121 = a119 + a120;
    const double a122 = a42*a50;
    const double a123 = a35*x[20];
    const double a124 = 0.7829917560396258*a123;
    const double a125 = a35*x[21];
    const double a126 = 0.4339358951107193*a125;
    const double a127 = a43*a50 + a44*a51 + a45*a52;
    const double a128 = a127*a36;
    const double a129 = -(a124*a37 + a126*a37 + a128*a37);
    const double a130 = 0.5*a40;
    const double a131 = -(a127*a130 + a128*a46 + a41*x[20] + a48*x[20] + a55*x[21] + a56*x[21]);
    const double a132 = a42*p[61];
    const double a133 = a59*(a60*a60);
    const double a134 = a59*(a69*a69) + 1.0*a63*a69 + 0.33333333333333333*(p[80]*p[80]*p[80])*p[79];
    const double a135 = a133 + a134;
    const double a136 = a65*a73;
    const double a137 = a58*x[22];
    const double a138 = 0.7829917560396258*a137;
    const double a139 = a58*x[23];
    const double a140 = 0.4339358951107193*a139;
    const double a141 = a66*a73 + a67*a74 + a68*a75;
    const double a142 = a141*a59;
    const double a143 = -(a138*a60 + a140*a60 + a142*a60);
    const double a144 = 0.5*a63;
    const double a145 = -(a141*a144 + a142*a69 + a64*x[22] + a71*x[22] + a78*x[23] + a79*x[23]);
    const double a146 = a65*p[73];
    const double a147 = a13*a23;
    const double a148 = -(a116*a14 + a14*a147);
    const double a149 = 1.5659835120792516*a109*a113 + 0.8678717902214386*a111*a113 + (a113*a113)*a13 + a13*(x[18]*x[18]) + a13*(x[19]*x[19]);
    const double a150 = a106 + a149;
    const double a151 = a36*a46;
    const double a152 = -(a130*a37 + a151*a37);
    const double a153 = 1.5659835120792516*a123*a127 + 0.8678717902214386*a125*a127 + (a127*a127)*a36 + a36*(x[20]*x[20]) + a36*(x[21]*x[21]);
    const double a154 = a120 + a153;
    const double a155 = a59*a69;
    const double a156 = -(a144*a60 + a155*a60);
    const double a157 = 1.5659835120792516*a137*a141 + 0.8678717902214386*a139*a141 + (a141*a141)*a59 + a59*(x[22]*x[22]) + a59*(x[23]*x[23]);
    const double a158 = a134 + a157;
    const double a159 = a105 + a149;
    const double a160 = a119 + a153;
    const double a161 = a133 + a157;
    const double a162 = p[13]*p[12] - p[15]*p[10];
    const double a163 = a162*a85 + a84*p[11];
    const double a164 = a163*a87;
    const double a165 = p[25]*p[24] - p[27]*p[22];
    const double a166 = a165*a90 + a89*p[23];
    const double a167 = a166*a92;
    const double a168 = p[37]*p[36] - p[39]*p[34];
    const double a169 = a168*a95 + a94*p[35];
    const double a170 = a169*a97;
    const double a171 = -a162*a84 + a85*p[11];
    const double a172 = a171*a99;
    const double a173 = -a165*a89 + a90*p[23];
    const double a174 = a101*a173;
    const double a175 = -a168*a94 + a95*p[35];
    const double a176 = a103*a175;
    const double a177 = a19*a28;
    const double a178 = a19*p[50];
    const double a179 = a107*a177 + a115*p[53] + a117*a178;
    const double a180 = a42*a51;
    const double a181 = a42*p[62];
    const double a182 = a121*a180 + a129*p[65] + a131*a181;
    const double a183 = a65*a74;
    const double a184 = a65*p[74];
    const double a185 = a135*a183 + a143*p[77] + a145*a184;
    const double a186 = a115*a177 + a148*a178 + a150*p[53];
    const double a187 = a129*a180 + a152*a181 + a154*p[65];
    const double a188 = a143*a183 + a156*a184 + a158*p[77];
    const double a189 = a117*a177 + a148*p[53] + a159*a178;
    const double a190 = a131*a180 + a152*p[65] + a160*a181;
    const double a191 = a145*a183 + a156*p[77] + a161*a184;
    const double a192 = -p[13]*p[11] + p[14]*p[10];
    const double a193 = a192*a85 + a84*p[12];
    const double a194 = a193*a87;
    const double a195 = -p[25]*p[23] + p[26]*p[22];
    const double a196 = a195*a90 + a89*p[24];
    const double a197 = a196*a92;
    const double a198 = -p[37]*p[35] + p[38]*p[34];
    const double a199 = a198*a95 + a94*p[36];
    const double a200 = a199*a97;
    const double a201 = -a192*a84 + a85*p[12];
    const double a202 = a201*a99;
    const double a203 = -a195*a89 + a90*p[24];
    const double a204 = a101*a203;
    const double a205 = -a198*a94 + a95*p[36];
    const double a206 = a103*a205;
    const double a207 = a19*a29;
    const double a208 = a19*p[51];
    const double a209 = a107*a207 + a115*p[54] + a117*a208;
    const double a210 = a42*a52;
    const double a211 = a42*p[63];
    const double a212 = a121*a210 + a129*p[66] + a131*a211;
    const double a213 = a65*a75;
    const double a214 = a65*p[75];
    const double a215 = a135*a213 + a143*p[78] + a145*a214;
    const double a216 = a115*a207 + a148*a208 + a150*p[54];
    const double a217 = a129*a210 + a152*a211 + a154*p[66];
    const double a218 = a143*a213 + a156*a214 + a158*p[78];
    const double a219 = a117*a207 + a148*p[54] + a159*a208;
    const double a220 = a131*a210 + a152*p[66] + a160*a211;
    const double a221 = a145*a213 + a156*p[78] + a161*a214;
    const double a222 = 1.0*p[55];
    const double a223 = a14*a222;
    const double a224 = a116 + a147;
    const double a225 = -a224;
    const double a226 = a223*p[49] + a225*p[52];
    const double a227 = 1.0*p[67];
    const double a228 = a227*a37;
    const double a229 = a130 + a151;
    const double a230 = -a229;
    const double a231 = a228*p[61] + a230*p[64];
    const double a232 = 1.0*p[79];
    const double a233 = a232*a60;
    const double a234 = a144 + a155;
    const double a235 = -a234;
    const double a236 = a233*p[73] + a235*p[76];
    const double a237 = a110 + a112 + a114;
    const double a238 = -a223*a27 + a237*p[52];
    const double a239 = a124 + a126 + a128;
    const double a240 = -a228*a50 + a239*p[64];
    const double a241 = a138 + a140 + a142;
    const double a242 = -a233*a73 + a241*p[76];
    const double a243 = -a237;
    const double a244 = a108*a224 + a118*a243;
    const double a245 = -a239;
    const double a246 = a122*a229 + a132*a245;
    const double a247 = -a241;
    const double a248 = a136*a234 + a146*a247;
    const double a249 = a223*p[50] + a225*p[53];
    const double a250 = a228*p[62] + a230*p[65];
    const double a251 = a233*p[74] + a235*p[77];
    const double a252 = -a223*a28 + a237*p[53];
    const double a253 = -a228*a51 + a239*p[65];
    const double a254 = -a233*a74 + a241*p[77];
    const double a255 = a177*a224 + a178*a243;
    const double a256 = a180*a229 + a181*a245;
    const double a257 = a183*a234 + a184*a247;
    const double a258 = a223*p[51] + a225*p[54];
    const double a259 = a228*p[63] + a230*p[66];
    const double a260 = a233*p[75] + a235*p[78];
    const double a261 = -a223*a29 + a237*p[54];
    const double a262 = -a228*a52 + a239*p[66];
    const double a263 = -a233*a75 + a241*p[78];
    const double a264 = a207*a224 + a208*a243;
    const double a265 = a210*a229 + a211*a245;
    const double a266 = a213*a234 + a214*a247;
    const double a267 = (p[14]*p[14]);
    const double a268 = (p[26]*p[26]);
    const double a269 = (p[38]*p[38]);
    const double a270 = (a163*a163);
    const double a271 = (a166*a166);
    const double a272 = (a169*a169);
    const double a273 = (a171*a171);
    const double a274 = (a173*a173);
    const double a275 = (a175*a175);
    const double a276 = a163*a193;
    const double a277 = a166*a196;
    const double a278 = a169*a199;
    const double a279 = a171*a201;
    const double a280 = a173*a203;
    const double a281 = a175*a205;
    const double a282 = (p[15]*p[15]);
    const double a283 = (p[27]*p[27]);
    const double a284 = (p[39]*p[39]);
    const double a285 = (a193*a193);
    const double a286 = (a196*a196);
    const double a287 = (a199*a199);
    const double a288 = (a201*a201);
    const double a289 = (a203*a203);
    const double a290 = (a205*a205);
    const double a291 = a19*a222;
    const double a292 = a227*a42;
    const double a293 = a232*a65;
    const double a294 = a13*p[52];
    const double a295 = a36*p[64];
    const double a296 = a59*p[76];
    const double a297 = a118*a222;
    const double a298 = a132*a227;
    const double a299 = a146*a232;
    const double a300 = a108*a222;
    const double a301 = a122*a227;
    const double a302 = a136*a232;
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
    L[12] = a13;
    L[13] = -a16*p[49] + a26*p[52];
    L[14] = -a16*p[50] + a26*p[53];
    L[15] = -a16*p[51] + a26*p[54];
    L[16] = a15*a27;
    L[17] = a15*a28;
    L[18] = a15*a29;
    L[19] = a13;
    L[20] = -a31*p[49] + a34*p[52];
    L[21] = -a31*p[50] + a34*p[53];
    L[22] = -a31*p[51] + a34*p[54];
    L[23] = a27*a30;
    L[24] = a28*a30;
    L[25] = a29*a30;
    L[26] = a36;
    L[27] = -a39*p[61] + a49*p[64];
    L[28] = -a39*p[62] + a49*p[65];
    L[29] = -a39*p[63] + a49*p[66];
    L[30] = a38*a50;
    L[31] = a38*a51;
    L[32] = a38*a52;
    L[33] = a36;
    L[34] = -a54*p[61] + a57*p[64];
    L[35] = -a54*p[62] + a57*p[65];
    L[36] = -a54*p[63] + a57*p[66];
    L[37] = a50*a53;
    L[38] = a51*a53;
    L[39] = a52*a53;
    L[40] = a59;
    L[41] = -a62*p[73] + a72*p[76];
    L[42] = -a62*p[74] + a72*p[77];
    L[43] = -a62*p[75] + a72*p[78];
    L[44] = a61*a73;
    L[45] = a61*a74;
    L[46] = a61*a75;
    L[47] = a59;
    L[48] = -a77*p[73] + a80*p[76];
    L[49] = -a77*p[74] + a80*p[77];
    L[50] = -a77*p[75] + a80*p[78];
    L[51] = a73*a76;
    L[52] = a74*a76;
    L[53] = a75*a76;
    L[54] = p[19]*a81 + p[31]*a82 + p[43]*a83 + p[18]*a100 + p[30]*a102 + p[42]*a104 + p[16]*a100 + p[28]*a102 + p[40]*a104 + p[20]*a88 + p[32]*a93 + p[44]*a98 + p[17]*a81 + p[17]*a88 + p[29]*a82 + p[29]*a93 + p[41]*a83 + p[41]*a98 + p[4] + a108*(a107*a108 + a115*p[52] + a117*a118) + a118*(a108*a117 + a118*a159 + a148*p[52]) + a122*(a121*a122 + a129*p[64] + a131*a132) + a132*(a122*a131 + a132*a160 + a152*p[64]) + a136*(a135*a136 + a143*p[76] + a145*a146) + a146*(a136*a145 + a146*a161 + a156*p[76]) + p[52]*(a108*a115 + a118*a148 + a150*p[52]) + p[64]*(a122*a129 + a132*a152 + a154*p[64]) + p[76]*(a136*a143 + a146*a156 + a158*p[76]);
    L[55] = p[18]*a172 + p[30]*a174 + p[42]*a176 + p[16]*a172 + p[28]*a174 + p[40]*a176 + p[20]*a164 + p[32]*a167 + p[44]*a170 + p[17]*a164 + p[29]*a167 + p[41]*a170 + p[5] + a0*p[14] + a1*p[14] + a108*a179 + a118*a189 + a122*a182 + a132*a190 + a136*a185 + a146*a191 + a186*p[52] + a187*p[64] + a188*p[76] + a4*p[26] + a5*p[26] + a8*p[38] + a9*p[38];
    L[56] = p[18]*a202 + p[30]*a204 + p[42]*a206 + p[16]*a202 + p[28]*a204 + p[40]*a206 + p[20]*a194 + p[32]*a197 + p[44]*a200 + p[17]*a194 + p[29]*a197 + p[41]*a200 + p[6] + a0*p[15] + a1*p[15] + a108*a209 + a118*a219 + a122*a212 + a132*a220 + a136*a215 + a146*a221 + a216*p[52] + a217*p[64] + a218*p[76] + a4*p[27] + a5*p[27] + a8*p[39] + a9*p[39];
    L[57] = a108*a226 + a118*a238 + a122*a231 + a132*a240 + a136*a236 + a146*a242 + a244*p[52] + a246*p[64] + a248*p[76];
    L[58] = a108*a249 + a118*a252 + a122*a250 + a132*a253 + a136*a251 + a146*a254 + a255*p[52] + a256*p[64] + a257*p[76] - p[3];
    L[59] = a108*a258 + a118*a261 + a122*a259 + a132*a262 + a136*a260 + a146*a263 + a264*p[52] + a265*p[64] + a266*p[76] + p[2];
    L[60] = p[19]*a267 + p[31]*a268 + p[43]*a269 + p[18]*a273 + p[30]*a274 + p[42]*a275 + p[16]*a273 + p[28]*a274 + p[40]*a275 + p[20]*a270 + p[32]*a271 + p[44]*a272 + p[17]*a267 + p[17]*a270 + p[29]*a268 + p[29]*a271 + p[41]*a269 + p[41]*a272 + p[7] + a177*a179 + a178*a189 + a180*a182 + a181*a190 + a183*a185 + a184*a191 + a186*p[53] + a187*p[65] + a188*p[77];
    L[61] = p[18]*a279 + p[30]*a280 + p[42]*a281 + p[16]*a279 + p[28]*a280 + p[40]*a281 + p[20]*a276 + p[32]*a277 + p[44]*a278 + p[17]*a276 + p[29]*a277 + p[41]*a278 + p[8] + a10*p[39] + a11*p[39] + a177*a209 + a178*a219 + a180*a212 + a181*a220 + a183*a215 + a184*a221 + a2*p[15] + a216*p[53] + a217*p[65] + a218*p[77] + a3*p[15] + a6*p[27] + a7*p[27];
    L[62] = a177*a226 + a178*a238 + a180*a231 + a181*a240 + a183*a236 + a184*a242 + a244*p[53] + a246*p[65] + a248*p[77] + p[3];
    L[63] = a177*a249 + a178*a252 + a180*a250 + a181*a253 + a183*a251 + a184*a254 + a255*p[53] + a256*p[65] + a257*p[77];
    L[64] = a177*a258 + a178*a261 + a180*a259 + a181*a262 + a183*a260 + a184*a263 + a264*p[53] + a265*p[65] + a266*p[77] - p[1];
    L[65] = p[19]*a282 + p[31]*a283 + p[43]*a284 + p[18]*a288 + p[30]*a289 + p[42]*a290 + p[16]*a288 + p[28]*a289 + p[40]*a290 + p[20]*a285 + p[32]*a286 + p[44]*a287 + p[17]*a282 + p[17]*a285 + p[29]*a283 + p[29]*a286 + p[41]*a284 + p[41]*a287 + p[9] + a207*a209 + a208*a219 + a210*a212 + a211*a220 + a213*a215 + a214*a221 + a216*p[54] + a217*p[66] + a218*p[78];
    L[66] = a207*a226 + a208*a238 + a210*a231 + a211*a240 + a213*a236 + a214*a242 + a244*p[54] + a246*p[66] + a248*p[78] - p[2];
    L[67] = a207*a249 + a208*a252 + a210*a250 + a211*a253 + a213*a251 + a214*a254 + a255*p[54] + a256*p[66] + a257*p[78] + p[1];
    L[68] = a207*a258 + a208*a261 + a210*a259 + a211*a262 + a213*a260 + a214*a263 + a264*p[54] + a265*p[66] + a266*p[78];
    L[69] = a13*(p[52]*p[52]) + (a27*a27)*a291 + a291*(p[49]*p[49]) + a292*(a50*a50) + a292*(p[61]*p[61]) + a293*(a73*a73) + a293*(p[73]*p[73]) + a36*(p[64]*p[64]) + a59*(p[76]*p[76]) + p[0];
    L[70] = a28*a300 + a294*p[53] + a295*p[65] + a296*p[77] + a297*p[50] + a298*p[62] + a299*p[74] + a301*a51 + a302*a74;
    L[71] = a29*a300 + a294*p[54] + a295*p[66] + a296*p[78] + a297*p[51] + a298*p[63] + a299*p[75] + a301*a52 + a302*a75;
    L[72] = a13*(p[53]*p[53]) + (a28*a28)*a291 + a291*(p[50]*p[50]) + a292*(a51*a51) + a292*(p[62]*p[62]) + a293*(a74*a74) + a293*(p[74]*p[74]) + a36*(p[65]*p[65]) + a59*(p[77]*p[77]) + p[0];
    L[73] = a13*p[53]*p[54] + a177*a222*a29 + a178*a222*p[51] + a180*a227*a52 + a181*a227*p[63] + a183*a232*a75 + a184*a232*p[75] + a36*p[65]*p[66] + a59*p[77]*p[78];
    L[74] = a13*(p[54]*p[54]) + (a29*a29)*a291 + a291*(p[51]*p[51]) + a292*(a52*a52) + a292*(p[63]*p[63]) + a293*(a75*a75) + a293*(p[75]*p[75]) + a36*(p[66]*p[66]) + a59*(p[78]*p[78]) + p[0];
}

/* 1 if pd carries this file's ABI hash (written by its smallsat_cmg_prepare) */
static int smallsat_cmg_abi_ok_(const double *restrict pd)
{
    return pd[SMALLSAT_CMG_NPD - 2] == (double)SMALLSAT_CMG_ABI_HASH_HI && pd[SMALLSAT_CMG_NPD - 1] == (double)SMALLSAT_CMG_ABI_HASH_LO;
}

int smallsat_cmg_prepare(const double *restrict p, double *restrict pd)
{
    int i, rc;
    if (!smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) {
        for (i = 0; i < SMALLSAT_CMG_NPD - 2; ++i) pd[i] = NAN;
        rc = 1;
    } else {
        rc = smallsat_cmg_prepare_(p, pd);
        if (rc)     /* the prepared functions then return 2 as well */
            for (i = 0; i < SMALLSAT_CMG_NPD - 2; ++i) pd[i] = 0.0;   /* 1/d = 0: not > 0 */
    }
    /* the ABI hash, always: a failed prepare's pd still gives its own code, not SMALLSAT_CMG_ERR_ABI */
    pd[SMALLSAT_CMG_NPD - 2] = (double)SMALLSAT_CMG_ABI_HASH_HI;
    pd[SMALLSAT_CMG_NPD - 1] = (double)SMALLSAT_CMG_ABI_HASH_LO;
    return rc;
}

int smallsat_cmg_rhs_prepared(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict work)
{
    int rc;
    (void)work;
    if (!smallsat_cmg_abi_ok_(pd)) return SMALLSAT_CMG_ERR_ABI;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU)) return 1;
    rc = smallsat_cmg_check_pd_(pd, SMALLSAT_CMG_PD_NONE_, SMALLSAT_CMG_NPD);
    if (rc) return rc;
    rc = smallsat_cmg_rhs_core_(x, u, pd, xdot, 1);
    if (rc == 0) return 0;
    if (!smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_cmg_rhs does */
    return rc == 3 ? smallsat_cmg_rhs_core_(x, u, pd, xdot, 0) : rc;
}

int smallsat_cmg_velocities_prepared(const double *restrict x, const double *restrict pd, double *restrict vbar, double *restrict work)
{
    int rc;
    (void)work;
    if (!smallsat_cmg_abi_ok_(pd)) return SMALLSAT_CMG_ERR_ABI;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX)) return 1;
    rc = smallsat_cmg_check_pd_(pd, SMALLSAT_CMG_PD_RHS_, SMALLSAT_CMG_PD_VEL_);
    if (rc) return rc;
    rc = smallsat_cmg_vbar_core_(x, pd, vbar, 1);
    if (rc == 0) return 0;
    if (!smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD)) return 1;
    return rc == 3 ? smallsat_cmg_vbar_core_(x, pd, vbar, 0) : rc;
}

int smallsat_cmg_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    (void)work;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    return smallsat_cmg_rhs_direct_(x, u, p, xdot);
}

int smallsat_cmg_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    const double *L = work;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    smallsat_cmg_phi_blocks_(x, p, work);
    /* finite x and p, a non-finite entry (overflow): an error, not a matrix of NaN/Inf */
    if (!smallsat_cmg_finite_(L, SMALLSAT_CMG_NSLOT_)) return SMALLSAT_CMG_ERR_NONFINITE_RESULT;
    for (i = 0; i < SMALLSAT_CMG_NV * SMALLSAT_CMG_NV; ++i) Phi[i] = 0.0;
    Phi[96] = L[0];
    Phi[6] = L[1];
    Phi[90] = L[1];
    Phi[21] = L[2];
    Phi[91] = L[2];
    Phi[36] = L[3];
    Phi[92] = L[3];
    Phi[112] = L[4];
    Phi[7] = L[5];
    Phi[105] = L[5];
    Phi[22] = L[6];
    Phi[106] = L[6];
    Phi[37] = L[7];
    Phi[107] = L[7];
    Phi[128] = L[8];
    Phi[8] = L[9];
    Phi[120] = L[9];
    Phi[23] = L[10];
    Phi[121] = L[10];
    Phi[38] = L[11];
    Phi[122] = L[11];
    Phi[144] = L[12];
    Phi[9] = L[13];
    Phi[135] = L[13];
    Phi[24] = L[14];
    Phi[136] = L[14];
    Phi[39] = L[15];
    Phi[137] = L[15];
    Phi[54] = L[16];
    Phi[138] = L[16];
    Phi[69] = L[17];
    Phi[139] = L[17];
    Phi[84] = L[18];
    Phi[140] = L[18];
    Phi[160] = L[19];
    Phi[10] = L[20];
    Phi[150] = L[20];
    Phi[25] = L[21];
    Phi[151] = L[21];
    Phi[40] = L[22];
    Phi[152] = L[22];
    Phi[55] = L[23];
    Phi[153] = L[23];
    Phi[70] = L[24];
    Phi[154] = L[24];
    Phi[85] = L[25];
    Phi[155] = L[25];
    Phi[176] = L[26];
    Phi[11] = L[27];
    Phi[165] = L[27];
    Phi[26] = L[28];
    Phi[166] = L[28];
    Phi[41] = L[29];
    Phi[167] = L[29];
    Phi[56] = L[30];
    Phi[168] = L[30];
    Phi[71] = L[31];
    Phi[169] = L[31];
    Phi[86] = L[32];
    Phi[170] = L[32];
    Phi[192] = L[33];
    Phi[12] = L[34];
    Phi[180] = L[34];
    Phi[27] = L[35];
    Phi[181] = L[35];
    Phi[42] = L[36];
    Phi[182] = L[36];
    Phi[57] = L[37];
    Phi[183] = L[37];
    Phi[72] = L[38];
    Phi[184] = L[38];
    Phi[87] = L[39];
    Phi[185] = L[39];
    Phi[208] = L[40];
    Phi[13] = L[41];
    Phi[195] = L[41];
    Phi[28] = L[42];
    Phi[196] = L[42];
    Phi[43] = L[43];
    Phi[197] = L[43];
    Phi[58] = L[44];
    Phi[198] = L[44];
    Phi[73] = L[45];
    Phi[199] = L[45];
    Phi[88] = L[46];
    Phi[200] = L[46];
    Phi[224] = L[47];
    Phi[14] = L[48];
    Phi[210] = L[48];
    Phi[29] = L[49];
    Phi[211] = L[49];
    Phi[44] = L[50];
    Phi[212] = L[50];
    Phi[59] = L[51];
    Phi[213] = L[51];
    Phi[74] = L[52];
    Phi[214] = L[52];
    Phi[89] = L[53];
    Phi[215] = L[53];
    Phi[0] = L[54];
    Phi[15] = L[55];
    Phi[1] = L[55];
    Phi[30] = L[56];
    Phi[2] = L[56];
    Phi[45] = L[57];
    Phi[3] = L[57];
    Phi[60] = L[58];
    Phi[4] = L[58];
    Phi[75] = L[59];
    Phi[5] = L[59];
    Phi[16] = L[60];
    Phi[31] = L[61];
    Phi[17] = L[61];
    Phi[46] = L[62];
    Phi[18] = L[62];
    Phi[61] = L[63];
    Phi[19] = L[63];
    Phi[76] = L[64];
    Phi[20] = L[64];
    Phi[32] = L[65];
    Phi[47] = L[66];
    Phi[33] = L[66];
    Phi[62] = L[67];
    Phi[34] = L[67];
    Phi[77] = L[68];
    Phi[35] = L[68];
    Phi[48] = L[69];
    Phi[63] = L[70];
    Phi[49] = L[70];
    Phi[78] = L[71];
    Phi[50] = L[71];
    Phi[64] = L[72];
    Phi[79] = L[73];
    Phi[65] = L[73];
    Phi[80] = L[74];
    return 0;
}

int smallsat_cmg_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_prepare_(p, work)) return 2;
    return smallsat_cmg_vbar_core_(x, work, vbar, 0);
}

/* stages 1 and 2 for energy, power, outputs: pd = work, vbar = work + SMALLSAT_CMG_NWORK0_ */
static int smallsat_cmg_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    if (smallsat_cmg_prepare_(p, work)) return 2;
    return smallsat_cmg_vbar_core_(x, work, work + SMALLSAT_CMG_NWORK0_, 0);
}

int smallsat_cmg_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NWORK0_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    const double t0 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6]));
    const double t1 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7]));
    const double t2 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8]));
    const double t3 = sin(x[9]);
    const double t4 = cos(x[9]);
    const double t5 = -p[14]*p[12] + p[15]*p[11];
    const double t6 = p[13]*p[12] - p[15]*p[10];
    const double t7 = -p[13]*p[11] + p[14]*p[10];
    const double t8 = (1.0/2.0)*((vb[0]*(p[10]*t3 + t4*t5) + vb[1]*(p[11]*t3 + t4*t6) + vb[2]*(p[12]*t3 + t4*t7))*(vb[0]*(p[10]*t3 + t4*t5) + vb[1]*(p[11]*t3 + t4*t6) + vb[2]*(p[12]*t3 + t4*t7)));
    const double t9 = sin(x[10]);
    const double t10 = cos(x[10]);
    const double t11 = -p[26]*p[24] + p[27]*p[23];
    const double t12 = p[25]*p[24] - p[27]*p[22];
    const double t13 = -p[25]*p[23] + p[26]*p[22];
    const double t14 = (1.0/2.0)*((vb[0]*(p[22]*t9 + t10*t11) + vb[1]*(p[23]*t9 + t10*t12) + vb[2]*(p[24]*t9 + t10*t13))*(vb[0]*(p[22]*t9 + t10*t11) + vb[1]*(p[23]*t9 + t10*t12) + vb[2]*(p[24]*t9 + t10*t13)));
    const double t15 = sin(x[11]);
    const double t16 = cos(x[11]);
    const double t17 = -p[38]*p[36] + p[39]*p[35];
    const double t18 = p[37]*p[36] - p[39]*p[34];
    const double t19 = -p[37]*p[35] + p[38]*p[34];
    const double t20 = (1.0/2.0)*((vb[0]*(p[34]*t15 + t16*t17) + vb[1]*(p[35]*t15 + t16*t18) + vb[2]*(p[36]*t15 + t16*t19))*(vb[0]*(p[34]*t15 + t16*t17) + vb[1]*(p[35]*t15 + t16*t18) + vb[2]*(p[36]*t15 + t16*t19)));
    const double t21 = vb[0]*(p[10]*t4 - t3*t5) + vb[1]*(p[11]*t4 - t3*t6) + vb[2]*(p[12]*t4 - t3*t7);
    const double t22 = vb[0]*(p[22]*t10 - t11*t9) + vb[1]*(p[23]*t10 - t12*t9) + vb[2]*(p[24]*t10 - t13*t9);
    const double t23 = vb[0]*(p[34]*t16 - t15*t17) + vb[1]*(p[35]*t16 - t15*t18) + vb[2]*(p[36]*t16 - t15*t19);
    const double t24 = p[56]*p[55];
    const double t25 = 1.0*t24;
    const double t26 = 0.7829917560396258*t24;
    const double t27 = 1.0/p[56];
    const double t28 = p[49]*t27;
    const double t29 = p[50]*t27;
    const double t30 = p[51]*t27;
    const double t31 = vb[0]*t28 + vb[1]*t29 + vb[2]*t30;
    const double t32 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t33 = t31*t32;
    const double t34 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t35 = (p[56]*p[56])*p[55];
    const double t36 = 0.5688257437099108*t35;
    const double t37 = p[46]*t28 + p[47]*t29 + p[48]*t30;
    const double t38 = t26*t37;
    const double t39 = t36 + t38;
    const double t40 = t27*(p[53]*p[51] - p[54]*p[50]);
    const double t41 = t27*(-p[52]*p[51] + p[54]*p[49]);
    const double t42 = t27*(p[52]*p[50] - p[53]*p[49]);
    const double t43 = t40*vb[3] + t41*vb[4] + t42*vb[5];
    const double t44 = 0.4339358951107193*t24;
    const double t45 = 0.09076678688638697*t35;
    const double t46 = t37*t44;
    const double t47 = t45 + t46;
    const double t48 = p[68]*p[67];
    const double t49 = 1.0*t48;
    const double t50 = 0.7829917560396258*t48;
    const double t51 = 1.0/p[68];
    const double t52 = p[61]*t51;
    const double t53 = p[62]*t51;
    const double t54 = p[63]*t51;
    const double t55 = vb[0]*t52 + vb[1]*t53 + vb[2]*t54;
    const double t56 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t57 = t55*t56;
    const double t58 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t59 = (p[68]*p[68])*p[67];
    const double t60 = 0.5688257437099108*t59;
    const double t61 = p[58]*t52 + p[59]*t53 + p[60]*t54;
    const double t62 = t50*t61;
    const double t63 = t60 + t62;
    const double t64 = t51*(p[65]*p[63] - p[66]*p[62]);
    const double t65 = t51*(-p[64]*p[63] + p[66]*p[61]);
    const double t66 = t51*(p[64]*p[62] - p[65]*p[61]);
    const double t67 = t64*vb[3] + t65*vb[4] + t66*vb[5];
    const double t68 = 0.4339358951107193*t48;
    const double t69 = 0.09076678688638697*t59;
    const double t70 = t61*t68;
    const double t71 = t69 + t70;
    const double t72 = p[80]*p[79];
    const double t73 = 1.0*t72;
    const double t74 = 0.7829917560396258*t72;
    const double t75 = 1.0/p[80];
    const double t76 = p[73]*t75;
    const double t77 = p[74]*t75;
    const double t78 = p[75]*t75;
    const double t79 = vb[0]*t76 + vb[1]*t77 + vb[2]*t78;
    const double t80 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t81 = t79*t80;
    const double t82 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t83 = (p[80]*p[80])*p[79];
    const double t84 = 0.5688257437099108*t83;
    const double t85 = p[70]*t76 + p[71]*t77 + p[72]*t78;
    const double t86 = t74*t85;
    const double t87 = t84 + t86;
    const double t88 = t75*(p[77]*p[75] - p[78]*p[74]);
    const double t89 = t75*(-p[76]*p[75] + p[78]*p[73]);
    const double t90 = t75*(p[76]*p[74] - p[77]*p[73]);
    const double t91 = t88*vb[3] + t89*vb[4] + t90*vb[5];
    const double t92 = 0.4339358951107193*t72;
    const double t93 = 0.09076678688638697*t83;
    const double t94 = t85*t92;
    const double t95 = t93 + t94;
    const double t96 = t28*vb[3] + t29*vb[4] + t30*vb[5];
    const double t97 = t25*t96;
    const double t98 = vb[0]*t40 + vb[1]*t41 + vb[2]*t42;
    const double t99 = x[18]*t26;
    const double t100 = x[19]*t44;
    const double t101 = p[46]*t40 + p[47]*t41 + p[48]*t42;
    const double t102 = t101*t25;
    const double t103 = t100 + t102 + t99;
    const double t104 = -t103;
    const double t105 = t52*vb[3] + t53*vb[4] + t54*vb[5];
    const double t106 = t105*t49;
    const double t107 = vb[0]*t64 + vb[1]*t65 + vb[2]*t66;
    const double t108 = x[20]*t50;
    const double t109 = x[21]*t68;
    const double t110 = p[58]*t64 + p[59]*t65 + p[60]*t66;
    const double t111 = t110*t49;
    const double t112 = t108 + t109 + t111;
    const double t113 = -t112;
    const double t114 = t76*vb[3] + t77*vb[4] + t78*vb[5];
    const double t115 = t114*t73;
    const double t116 = vb[0]*t88 + vb[1]*t89 + vb[2]*t90;
    const double t117 = x[22]*t74;
    const double t118 = x[23]*t92;
    const double t119 = p[70]*t88 + p[71]*t89 + p[72]*t90;
    const double t120 = t119*t73;
    const double t121 = t117 + t118 + t120;
    const double t122 = -t121;
    const double t123 = vb[9]*t26;
    const double t124 = vb[10]*t44;
    const double t125 = 0.5*t35;
    const double t126 = t25*t37;
    const double t127 = t125 + t126;
    const double t128 = t25*t43;
    const double t129 = vb[11]*t50;
    const double t130 = vb[12]*t68;
    const double t131 = 0.5*t59;
    const double t132 = t49*t61;
    const double t133 = t131 + t132;
    const double t134 = t49*t67;
    const double t135 = vb[13]*t74;
    const double t136 = vb[14]*t92;
    const double t137 = 0.5*t83;
    const double t138 = t73*t85;
    const double t139 = t137 + t138;
    const double t140 = t73*t91;
    const double t141 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t142 = -t127;
    const double t143 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t144 = -t133;
    const double t145 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t146 = -t139;
    const double t147 = -(t100*t32 + t102*t32 + t32*t99);
    const double t148 = t25*(t32*t32);
    const double t149 = (p[56]*p[56]*p[56]);
    const double t150 = 0.33333333333333333*p[55]*t149 + t25*(t37*t37) + 1.0*t35*t37;
    const double t151 = -(x[18]*t36 + x[18]*t38 + x[19]*t45 + x[19]*t46 + t101*t125 + t101*t126);
    const double t152 = -(t108*t56 + t109*t56 + t111*t56);
    const double t153 = t49*(t56*t56);
    const double t154 = (p[68]*p[68]*p[68]);
    const double t155 = 0.33333333333333333*p[67]*t154 + t49*(t61*t61) + 1.0*t59*t61;
    const double t156 = -(x[20]*t60 + x[20]*t62 + x[21]*t69 + x[21]*t70 + t110*t131 + t110*t132);
    const double t157 = -(t117*t80 + t118*t80 + t120*t80);
    const double t158 = t73*(t80*t80);
    const double t159 = (p[80]*p[80]*p[80]);
    const double t160 = 0.33333333333333333*p[79]*t159 + t73*(t85*t85) + 1.0*t83*t85;
    const double t161 = -(x[22]*t84 + x[22]*t86 + x[23]*t93 + x[23]*t94 + t119*t137 + t119*t138);
    const double t162 = -(t125*t32 + t126*t32);
    const double t163 = (x[18]*x[18]);
    const double t164 = (x[19]*x[19]);
    const double t165 = t101*t24;
    const double t166 = 1.5659835120792516*x[18]*t165 + 0.8678717902214386*x[19]*t165 + (t101*t101)*t25 + t163*t25 + t164*t25;
    const double t167 = -(t131*t56 + t132*t56);
    const double t168 = (x[20]*x[20]);
    const double t169 = (x[21]*x[21]);
    const double t170 = t110*t48;
    const double t171 = 1.5659835120792516*x[20]*t170 + 0.8678717902214386*x[21]*t170 + (t110*t110)*t49 + t168*t49 + t169*t49;
    const double t172 = -(t137*t80 + t138*t80);
    const double t173 = (x[22]*x[22]);
    const double t174 = (x[23]*x[23]);
    const double t175 = t119*t72;
    const double t176 = 1.5659835120792516*x[22]*t175 + 0.8678717902214386*x[23]*t175 + (t119*t119)*t73 + t173*t73 + t174*t73;
    TV[0] = p[19]*t0 + p[31]*t1 + p[43]*t2 + (1.0/2.0)*p[18]*(t21*t21) + (1.0/2.0)*p[30]*(t22*t22) + (1.0/2.0)*p[42]*(t23*t23) + (1.0/2.0)*p[16]*((p[21] + t21)*(p[21] + t21)) + (1.0/2.0)*p[28]*((p[33] + t22)*(p[33] + t22)) + (1.0/2.0)*p[40]*((p[45] + t23)*(p[45] + t23)) + p[20]*t8 + p[32]*t14 + p[44]*t20 + p[17]*t0 + p[17]*t8 + p[29]*t1 + p[29]*t14 + p[41]*t2 + p[41]*t20 + (1.0/2.0)*vb[9]*(vb[9]*t25 - t26*t33 + t26*t43 + t34*t39) + (1.0/2.0)*vb[10]*(vb[10]*t25 - t33*t44 + t34*t47 + t43*t44) + (1.0/2.0)*vb[11]*(vb[11]*t49 - t50*t57 + t50*t67 + t58*t63) + (1.0/2.0)*vb[12]*(vb[12]*t49 - t57*t68 + t58*t71 + t67*t68) + (1.0/2.0)*vb[13]*(vb[13]*t73 - t74*t81 + t74*t91 + t82*t87) + (1.0/2.0)*vb[14]*(vb[14]*t73 - t81*t92 + t82*t95 + t91*t92) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*t105*(t106 + t107*t49*t56 + t113*t58) + (1.0/2.0)*t107*(t106*t56 + t107*(t153 + t155) + t143*t144 + t152*t58 + t156*t55) + (1.0/2.0)*t114*(t115 + t116*t73*t80 + t122*t82) + (1.0/2.0)*t116*(t115*t80 + t116*(t158 + t160) + t145*t146 + t157*t82 + t161*t79) + (1.0/2.0)*t141*(t103*t31 + t141*t25 + t142*t98) + (1.0/2.0)*t143*(t107*t144 + t112*t55 + t143*t49) + (1.0/2.0)*t145*(t116*t146 + t121*t79 + t145*t73) + (1.0/2.0)*t31*(t103*t141 - t123*t32 - t124*t32 - t128*t32 + t151*t98 + t162*t34 + t31*(t148 + t166)) + (1.0/2.0)*t34*(vb[9]*t39 + vb[10]*t47 + t104*t96 + t127*t43 + t147*t98 + t162*t31 + t34*(t150 + t166)) + (1.0/2.0)*t43*(t123 + t124 + t127*t34 + t128 - t25*t33) + (1.0/2.0)*t55*(t107*t156 + t112*t143 - t129*t56 - t130*t56 - t134*t56 + t167*t58 + t55*(t153 + t171)) + (1.0/2.0)*t58*(vb[11]*t63 + vb[12]*t71 + t105*t113 + t107*t152 + t133*t67 + t167*t55 + t58*(t155 + t171)) + (1.0/2.0)*t67*(t129 + t130 + t133*t58 + t134 - t49*t57) + (1.0/2.0)*t79*(t116*t161 + t121*t145 - t135*t80 - t136*t80 - t140*t80 + t172*t82 + t79*(t158 + t176)) + (1.0/2.0)*t82*(vb[13]*t87 + vb[14]*t95 + t114*t122 + t116*t157 + t139*t91 + t172*t79 + t82*(t160 + t176)) + (1.0/2.0)*t91*(t135 + t136 + t139*t82 + t140 - t73*t81) + (1.0/2.0)*t96*(t104*t34 + t25*t32*t98 + t97) + (1.0/2.0)*t98*(t141*t142 + t147*t34 + t151*t31 + t32*t97 + t98*(t148 + t150)) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    TV[1] = (1.0/2.0)*p[57]*(12.362363368326191*t163 + 485.51881851337106*t164)/t149 + (1.0/2.0)*p[69]*(12.362363368326191*t168 + 485.51881851337106*t169)/t154 + (1.0/2.0)*p[81]*(12.362363368326191*t173 + 485.51881851337106*t174)/t159;
    return 0;
}

int smallsat_cmg_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NWORK0_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    P[0] = vb[6]*u[6] + vb[7]*u[7] + vb[8]*u[8] + u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2];
    return 0;
}

int smallsat_cmg_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NWORK0_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    const double t0 = vb[6]*(p[19] + p[17]);
    const double t1 = vb[7]*(p[31] + p[29]);
    const double t2 = vb[8]*(p[43] + p[41]);
    const double t3 = cos(x[9]);
    const double t4 = sin(x[9]);
    const double t5 = -p[14]*p[12] + p[15]*p[11];
    const double t6 = p[10]*t3 - t4*t5;
    const double t7 = p[16]*p[21];
    const double t8 = cos(x[10]);
    const double t9 = sin(x[10]);
    const double t10 = -p[26]*p[24] + p[27]*p[23];
    const double t11 = p[22]*t8 - t10*t9;
    const double t12 = p[28]*p[33];
    const double t13 = cos(x[11]);
    const double t14 = sin(x[11]);
    const double t15 = -p[38]*p[36] + p[39]*p[35];
    const double t16 = p[34]*t13 - t14*t15;
    const double t17 = p[40]*p[45];
    const double t18 = p[13]*p[12] - p[15]*p[10];
    const double t19 = p[11]*t3 - t18*t4;
    const double t20 = p[25]*p[24] - p[27]*p[22];
    const double t21 = p[23]*t8 - t20*t9;
    const double t22 = p[37]*p[36] - p[39]*p[34];
    const double t23 = p[35]*t13 - t14*t22;
    const double t24 = -p[13]*p[11] + p[14]*p[10];
    const double t25 = p[12]*t3 - t24*t4;
    const double t26 = -p[25]*p[23] + p[26]*p[22];
    const double t27 = p[24]*t8 - t26*t9;
    const double t28 = -p[37]*p[35] + p[38]*p[34];
    const double t29 = p[36]*t13 - t14*t28;
    const double t30 = (p[13]*p[13]);
    const double t31 = (p[25]*p[25]);
    const double t32 = (p[37]*p[37]);
    const double t33 = p[10]*t4 + t3*t5;
    const double t34 = (t33*t33);
    const double t35 = p[22]*t9 + t10*t8;
    const double t36 = (t35*t35);
    const double t37 = p[34]*t14 + t13*t15;
    const double t38 = (t37*t37);
    const double t39 = (t6*t6);
    const double t40 = (t11*t11);
    const double t41 = (t16*t16);
    const double t42 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t43 = (p[56]*p[56])*p[55];
    const double t44 = 0.5*t43;
    const double t45 = 1.0/p[56];
    const double t46 = p[46]*t45;
    const double t47 = p[47]*t45;
    const double t48 = p[48]*t45;
    const double t49 = p[49]*t46 + p[50]*t47 + p[51]*t48;
    const double t50 = p[56]*p[55];
    const double t51 = 1.0*t50;
    const double t52 = t49*t51;
    const double t53 = -(t42*t44 + t42*t52);
    const double t54 = p[49]*t45;
    const double t55 = p[53]*p[51] - p[54]*p[50];
    const double t56 = -p[52]*p[51] + p[54]*p[49];
    const double t57 = p[52]*p[50] - p[53]*p[49];
    const double t58 = t46*t55 + t47*t56 + t48*t57;
    const double t59 = 1.0*p[55]*t42*t58;
    const double t60 = t51*(t58*t58);
    const double t61 = (p[56]*p[56]*p[56]);
    const double t62 = 0.33333333333333333*p[55]*t61 + 1.0*t43*t49 + (t49*t49)*t51;
    const double t63 = t60 + t62;
    const double t64 = p[52]*t63 + t53*t54 - t55*t59;
    const double t65 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t66 = (p[68]*p[68])*p[67];
    const double t67 = 0.5*t66;
    const double t68 = 1.0/p[68];
    const double t69 = p[58]*t68;
    const double t70 = p[59]*t68;
    const double t71 = p[60]*t68;
    const double t72 = p[61]*t69 + p[62]*t70 + p[63]*t71;
    const double t73 = p[68]*p[67];
    const double t74 = 1.0*t73;
    const double t75 = t72*t74;
    const double t76 = -(t65*t67 + t65*t75);
    const double t77 = p[61]*t68;
    const double t78 = p[65]*p[63] - p[66]*p[62];
    const double t79 = -p[64]*p[63] + p[66]*p[61];
    const double t80 = p[64]*p[62] - p[65]*p[61];
    const double t81 = t69*t78 + t70*t79 + t71*t80;
    const double t82 = 1.0*p[67]*t65*t81;
    const double t83 = t74*(t81*t81);
    const double t84 = (p[68]*p[68]*p[68]);
    const double t85 = 0.33333333333333333*p[67]*t84 + 1.0*t66*t72 + (t72*t72)*t74;
    const double t86 = t83 + t85;
    const double t87 = p[64]*t86 + t76*t77 - t78*t82;
    const double t88 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t89 = (p[80]*p[80])*p[79];
    const double t90 = 0.5*t89;
    const double t91 = 1.0/p[80];
    const double t92 = p[70]*t91;
    const double t93 = p[71]*t91;
    const double t94 = p[72]*t91;
    const double t95 = p[73]*t92 + p[74]*t93 + p[75]*t94;
    const double t96 = p[80]*p[79];
    const double t97 = 1.0*t96;
    const double t98 = t95*t97;
    const double t99 = -(t88*t90 + t88*t98);
    const double t100 = p[73]*t91;
    const double t101 = p[77]*p[75] - p[78]*p[74];
    const double t102 = -p[76]*p[75] + p[78]*p[73];
    const double t103 = p[76]*p[74] - p[77]*p[73];
    const double t104 = t101*t92 + t102*t93 + t103*t94;
    const double t105 = 1.0*p[79]*t104*t88;
    const double t106 = (t104*t104)*t97;
    const double t107 = (p[80]*p[80]*p[80]);
    const double t108 = 0.33333333333333333*p[79]*t107 + 1.0*t89*t95 + (t95*t95)*t97;
    const double t109 = t106 + t108;
    const double t110 = p[76]*t109 + t100*t99 - t101*t105;
    const double t111 = (t42*t42)*t51;
    const double t112 = t111 + t60;
    const double t113 = t44*t58 + t52*t58;
    const double t114 = -t113;
    const double t115 = t45*t55;
    const double t116 = p[52]*t53 + t112*t54 + t114*t115;
    const double t117 = (t65*t65)*t74;
    const double t118 = t117 + t83;
    const double t119 = t67*t81 + t75*t81;
    const double t120 = -t119;
    const double t121 = t68*t78;
    const double t122 = p[64]*t76 + t118*t77 + t120*t121;
    const double t123 = (t88*t88)*t97;
    const double t124 = t106 + t123;
    const double t125 = t104*t90 + t104*t98;
    const double t126 = -t125;
    const double t127 = t101*t91;
    const double t128 = p[76]*t99 + t100*t124 + t126*t127;
    const double t129 = t51*t58;
    const double t130 = t129*t42;
    const double t131 = t111 + t62;
    const double t132 = -p[52]*t130 + t114*t54 + t115*t131;
    const double t133 = t74*t81;
    const double t134 = t133*t65;
    const double t135 = t117 + t85;
    const double t136 = -p[64]*t134 + t120*t77 + t121*t135;
    const double t137 = t104*t97;
    const double t138 = t137*t88;
    const double t139 = t108 + t123;
    const double t140 = -p[76]*t138 + t100*t126 + t127*t139;
    const double t141 = p[13]*p[14];
    const double t142 = p[25]*p[26];
    const double t143 = p[37]*p[38];
    const double t144 = p[11]*t4 + t18*t3;
    const double t145 = t144*t33;
    const double t146 = p[23]*t9 + t20*t8;
    const double t147 = t146*t35;
    const double t148 = p[35]*t14 + t13*t22;
    const double t149 = t148*t37;
    const double t150 = t19*t6;
    const double t151 = t11*t21;
    const double t152 = t16*t23;
    const double t153 = t116*t45;
    const double t154 = t122*t68;
    const double t155 = t128*t91;
    const double t156 = t132*t45;
    const double t157 = t136*t68;
    const double t158 = t140*t91;
    const double t159 = p[13]*p[15];
    const double t160 = p[25]*p[27];
    const double t161 = p[37]*p[39];
    const double t162 = p[12]*t4 + t24*t3;
    const double t163 = t162*t33;
    const double t164 = p[24]*t9 + t26*t8;
    const double t165 = t164*t35;
    const double t166 = p[36]*t14 + t13*t28;
    const double t167 = t166*t37;
    const double t168 = t25*t6;
    const double t169 = t11*t27;
    const double t170 = t16*t29;
    const double t171 = (p[14]*p[14]);
    const double t172 = (p[26]*p[26]);
    const double t173 = (p[38]*p[38]);
    const double t174 = (t144*t144);
    const double t175 = (t146*t146);
    const double t176 = (t148*t148);
    const double t177 = (t19*t19);
    const double t178 = (t21*t21);
    const double t179 = (t23*t23);
    const double t180 = p[50]*t45;
    const double t181 = p[53]*t63 + t180*t53 - t56*t59;
    const double t182 = p[62]*t68;
    const double t183 = p[65]*t86 + t182*t76 - t79*t82;
    const double t184 = p[74]*t91;
    const double t185 = p[77]*t109 - t102*t105 + t184*t99;
    const double t186 = t45*t56;
    const double t187 = p[53]*t53 + t112*t180 + t114*t186;
    const double t188 = t68*t79;
    const double t189 = p[65]*t76 + t118*t182 + t120*t188;
    const double t190 = t102*t91;
    const double t191 = p[77]*t99 + t124*t184 + t126*t190;
    const double t192 = -p[53]*t130 + t114*t180 + t131*t186;
    const double t193 = -p[65]*t134 + t120*t182 + t135*t188;
    const double t194 = -p[77]*t138 + t126*t184 + t139*t190;
    const double t195 = p[14]*p[15];
    const double t196 = p[26]*p[27];
    const double t197 = p[38]*p[39];
    const double t198 = t144*t162;
    const double t199 = t146*t164;
    const double t200 = t148*t166;
    const double t201 = t19*t25;
    const double t202 = t21*t27;
    const double t203 = t23*t29;
    const double t204 = p[51]*t45;
    const double t205 = p[63]*t68;
    const double t206 = p[75]*t91;
    const double t207 = t45*t57;
    const double t208 = t68*t80;
    const double t209 = t103*t91;
    const double t210 = (p[15]*p[15]);
    const double t211 = (p[27]*p[27]);
    const double t212 = (p[39]*p[39]);
    const double t213 = (t162*t162);
    const double t214 = (t164*t164);
    const double t215 = (t166*t166);
    const double t216 = (t25*t25);
    const double t217 = (t27*t27);
    const double t218 = (t29*t29);
    const double t219 = (x[18]*x[18]);
    const double t220 = (x[19]*x[19]);
    const double t221 = (1.0/2.0)*p[57]*(12.362363368326191*t219 + 485.51881851337106*t220)/t61;
    const double t222 = (x[20]*x[20]);
    const double t223 = (x[21]*x[21]);
    const double t224 = (1.0/2.0)*p[69]*(12.362363368326191*t222 + 485.51881851337106*t223)/t84;
    const double t225 = (x[22]*x[22]);
    const double t226 = (x[23]*x[23]);
    const double t227 = (1.0/2.0)*p[81]*(12.362363368326191*t225 + 485.51881851337106*t226)/t107;
    const double t228 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6]));
    const double t229 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7]));
    const double t230 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8]));
    const double t231 = (1.0/2.0)*((vb[0]*t33 + vb[1]*t144 + vb[2]*t162)*(vb[0]*t33 + vb[1]*t144 + vb[2]*t162));
    const double t232 = (1.0/2.0)*((vb[0]*t35 + vb[1]*t146 + vb[2]*t164)*(vb[0]*t35 + vb[1]*t146 + vb[2]*t164));
    const double t233 = (1.0/2.0)*((vb[0]*t37 + vb[1]*t148 + vb[2]*t166)*(vb[0]*t37 + vb[1]*t148 + vb[2]*t166));
    const double t234 = vb[0]*t6 + vb[1]*t19 + vb[2]*t25;
    const double t235 = vb[0]*t11 + vb[1]*t21 + vb[2]*t27;
    const double t236 = vb[0]*t16 + vb[1]*t23 + vb[2]*t29;
    const double t237 = p[21] + t234;
    const double t238 = p[33] + t235;
    const double t239 = p[45] + t236;
    const double t240 = 0.7829917560396258*t50;
    const double t241 = vb[0]*t54 + vb[1]*t180 + vb[2]*t204;
    const double t242 = t241*t42;
    const double t243 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t244 = 0.5688257437099108*t43;
    const double t245 = t240*t49;
    const double t246 = t244 + t245;
    const double t247 = t115*vb[3] + t186*vb[4] + t207*vb[5];
    const double t248 = 0.4339358951107193*t50;
    const double t249 = 0.09076678688638697*t43;
    const double t250 = t248*t49;
    const double t251 = t249 + t250;
    const double t252 = 0.7829917560396258*t73;
    const double t253 = vb[0]*t77 + vb[1]*t182 + vb[2]*t205;
    const double t254 = t253*t65;
    const double t255 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t256 = 0.5688257437099108*t66;
    const double t257 = t252*t72;
    const double t258 = t256 + t257;
    const double t259 = t121*vb[3] + t188*vb[4] + t208*vb[5];
    const double t260 = 0.4339358951107193*t73;
    const double t261 = 0.09076678688638697*t66;
    const double t262 = t260*t72;
    const double t263 = t261 + t262;
    const double t264 = 0.7829917560396258*t96;
    const double t265 = vb[0]*t100 + vb[1]*t184 + vb[2]*t206;
    const double t266 = t265*t88;
    const double t267 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t268 = 0.5688257437099108*t89;
    const double t269 = t264*t95;
    const double t270 = t268 + t269;
    const double t271 = t127*vb[3] + t190*vb[4] + t209*vb[5];
    const double t272 = 0.4339358951107193*t96;
    const double t273 = 0.09076678688638697*t89;
    const double t274 = t272*t95;
    const double t275 = t273 + t274;
    const double t276 = t180*vb[4] + t204*vb[5] + t54*vb[3];
    const double t277 = t276*t51;
    const double t278 = vb[0]*t115 + vb[1]*t186 + vb[2]*t207;
    const double t279 = x[18]*t240;
    const double t280 = x[19]*t248;
    const double t281 = t129 + t279 + t280;
    const double t282 = -t281;
    const double t283 = t182*vb[4] + t205*vb[5] + t77*vb[3];
    const double t284 = t283*t74;
    const double t285 = vb[0]*t121 + vb[1]*t188 + vb[2]*t208;
    const double t286 = x[20]*t252;
    const double t287 = x[21]*t260;
    const double t288 = t133 + t286 + t287;
    const double t289 = -t288;
    const double t290 = t100*vb[3] + t184*vb[4] + t206*vb[5];
    const double t291 = t290*t97;
    const double t292 = vb[0]*t127 + vb[1]*t190 + vb[2]*t209;
    const double t293 = x[22]*t264;
    const double t294 = x[23]*t272;
    const double t295 = t137 + t293 + t294;
    const double t296 = -t295;
    const double t297 = vb[9]*t240;
    const double t298 = vb[10]*t248;
    const double t299 = t44 + t52;
    const double t300 = t247*t51;
    const double t301 = vb[11]*t252;
    const double t302 = vb[12]*t260;
    const double t303 = t67 + t75;
    const double t304 = t259*t74;
    const double t305 = vb[13]*t264;
    const double t306 = vb[14]*t272;
    const double t307 = t90 + t98;
    const double t308 = t271*t97;
    const double t309 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t310 = -t299;
    const double t311 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t312 = -t303;
    const double t313 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t314 = -t307;
    const double t315 = -(t130 + t279*t42 + t280*t42);
    const double t316 = -(x[18]*t244 + x[18]*t245 + x[19]*t249 + x[19]*t250 + t113);
    const double t317 = -(t134 + t286*t65 + t287*t65);
    const double t318 = -(x[20]*t256 + x[20]*t257 + x[21]*t261 + x[21]*t262 + t119);
    const double t319 = -(t138 + t293*t88 + t294*t88);
    const double t320 = -(x[22]*t268 + x[22]*t269 + x[23]*t273 + x[23]*t274 + t125);
    const double t321 = t50*t58;
    const double t322 = 1.5659835120792516*x[18]*t321 + 0.8678717902214386*x[19]*t321 + t219*t51 + t220*t51;
    const double t323 = t73*t81;
    const double t324 = 1.5659835120792516*x[20]*t323 + 0.8678717902214386*x[21]*t323 + t222*t74 + t223*t74;
    const double t325 = t104*t96;
    const double t326 = 1.5659835120792516*x[22]*t325 + 0.8678717902214386*x[23]*t325 + t225*t97 + t226*t97;
    y[0] = vb[0];
    y[1] = vb[1];
    y[2] = vb[2];
    y[3] = vb[6];
    y[4] = vb[7];
    y[5] = vb[8];
    y[6] = vb[9];
    y[7] = vb[10];
    y[8] = vb[11];
    y[9] = vb[12];
    y[10] = vb[13];
    y[11] = vb[14];
    y[12] = p[13]*t0 + p[25]*t1 + p[37]*t2 + t11*t12 + t16*t17 + t6*t7;
    y[13] = p[14]*t0 + p[26]*t1 + p[38]*t2 + t12*t21 + t17*t23 + t19*t7;
    y[14] = p[15]*t0 + p[27]*t1 + p[39]*t2 + t12*t27 + t17*t29 + t25*t7;
    y[15] = p[19]*t30 + p[31]*t31 + p[43]*t32 + p[18]*t39 + p[30]*t40 + p[42]*t41 + p[16]*t39 + p[28]*t40 + p[40]*t41 + p[20]*t34 + p[32]*t36 + p[44]*t38 + p[17]*t30 + p[17]*t34 + p[29]*t31 + p[29]*t36 + p[41]*t32 + p[41]*t38 + p[4] + p[52]*t64 + p[64]*t87 + p[76]*t110 + t100*t128 + t115*t132 + t116*t54 + t121*t136 + t122*t77 + t127*t140;
    y[16] = p[19]*t141 + p[31]*t142 + p[43]*t143 + p[18]*t150 + p[30]*t151 + p[42]*t152 + p[16]*t150 + p[28]*t151 + p[40]*t152 + p[20]*t145 + p[32]*t147 + p[44]*t149 + p[17]*t141 + p[17]*t145 + p[29]*t142 + p[29]*t147 + p[41]*t143 + p[41]*t149 + p[5] + p[53]*t64 + p[65]*t87 + p[77]*t110 + p[50]*t153 + p[62]*t154 + p[74]*t155 + t102*t158 + t156*t56 + t157*t79;
    y[17] = p[19]*t159 + p[31]*t160 + p[43]*t161 + p[18]*t168 + p[30]*t169 + p[42]*t170 + p[16]*t168 + p[28]*t169 + p[40]*t170 + p[20]*t163 + p[32]*t165 + p[44]*t167 + p[17]*t159 + p[17]*t163 + p[29]*t160 + p[29]*t165 + p[41]*t161 + p[41]*t167 + p[6] + p[54]*t64 + p[66]*t87 + p[78]*t110 + p[51]*t153 + p[63]*t154 + p[75]*t155 + t103*t158 + t156*t57 + t157*t80;
    y[18] = p[19]*t171 + p[31]*t172 + p[43]*t173 + p[18]*t177 + p[30]*t178 + p[42]*t179 + p[16]*t177 + p[28]*t178 + p[40]*t179 + p[20]*t174 + p[32]*t175 + p[44]*t176 + p[17]*t171 + p[17]*t174 + p[29]*t172 + p[29]*t175 + p[41]*t173 + p[41]*t176 + p[7] + p[53]*t181 + p[65]*t183 + p[77]*t185 + t180*t187 + t182*t189 + t184*t191 + t186*t192 + t188*t193 + t190*t194;
    y[19] = p[19]*t195 + p[31]*t196 + p[43]*t197 + p[18]*t201 + p[30]*t202 + p[42]*t203 + p[16]*t201 + p[28]*t202 + p[40]*t203 + p[20]*t198 + p[32]*t199 + p[44]*t200 + p[17]*t195 + p[17]*t198 + p[29]*t196 + p[29]*t199 + p[41]*t197 + p[41]*t200 + p[8] + p[54]*t181 + p[66]*t183 + p[78]*t185 + t187*t204 + t189*t205 + t191*t206 + t192*t207 + t193*t208 + t194*t209;
    y[20] = p[19]*t210 + p[31]*t211 + p[43]*t212 + p[18]*t216 + p[30]*t217 + p[42]*t218 + p[16]*t216 + p[28]*t217 + p[40]*t218 + p[20]*t213 + p[32]*t214 + p[44]*t215 + p[17]*t210 + p[17]*t213 + p[29]*t211 + p[29]*t214 + p[41]*t212 + p[41]*t215 + p[9] + p[54]*(p[54]*t63 + t204*t53 - t57*t59) + p[66]*(p[66]*t86 + t205*t76 - t80*t82) + p[78]*(p[78]*t109 - t103*t105 + t206*t99) + t204*(p[54]*t53 + t112*t204 + t114*t207) + t205*(p[66]*t76 + t118*t205 + t120*t208) + t206*(p[78]*t99 + t124*t206 + t126*t209) + t207*(-p[54]*t130 + t114*t204 + t131*t207) + t208*(-p[66]*t134 + t120*t205 + t135*t208) + t209*(-p[78]*t138 + t126*t206 + t139*t209);
    y[21] = t221;
    y[22] = t224;
    y[23] = t227;
    y[24] = 2*x[18] - 2*x[19];
    y[25] = 2*x[20] - 2*x[21];
    y[26] = 2*x[22] - 2*x[23];
    y[27] = p[19]*t228 + p[31]*t229 + p[43]*t230 + (1.0/2.0)*p[18]*(t234*t234) + (1.0/2.0)*p[30]*(t235*t235) + (1.0/2.0)*p[42]*(t236*t236) + (1.0/2.0)*p[16]*(t237*t237) + (1.0/2.0)*p[28]*(t238*t238) + (1.0/2.0)*p[40]*(t239*t239) + p[20]*t231 + p[32]*t232 + p[44]*t233 + p[17]*t228 + p[17]*t231 + p[29]*t229 + p[29]*t232 + p[41]*t230 + p[41]*t233 + (1.0/2.0)*vb[9]*(vb[9]*t51 - t240*t242 + t240*t247 + t243*t246) + (1.0/2.0)*vb[10]*(vb[10]*t51 - t242*t248 + t243*t251 + t247*t248) + (1.0/2.0)*vb[11]*(vb[11]*t74 - t252*t254 + t252*t259 + t255*t258) + (1.0/2.0)*vb[12]*(vb[12]*t74 - t254*t260 + t255*t263 + t259*t260) + (1.0/2.0)*vb[13]*(vb[13]*t97 - t264*t266 + t264*t271 + t267*t270) + (1.0/2.0)*vb[14]*(vb[14]*t97 - t266*t272 + t267*t275 + t271*t272) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) - t12*t238 - t17*t239 + t221 + t224 + t227 - t237*t7 + (1.0/2.0)*t241*(t241*(t112 + t322) + t243*t53 + t278*t316 + t281*t309 - t297*t42 - t298*t42 - t300*t42) + (1.0/2.0)*t243*(vb[9]*t246 + vb[10]*t251 + t241*t53 + t243*(t322 + t63) + t247*t299 + t276*t282 + t278*t315) + (1.0/2.0)*t247*(-t242*t51 + t243*t299 + t297 + t298 + t300) + (1.0/2.0)*t253*(t253*(t118 + t324) + t255*t76 + t285*t318 + t288*t311 - t301*t65 - t302*t65 - t304*t65) + (1.0/2.0)*t255*(vb[11]*t258 + vb[12]*t263 + t253*t76 + t255*(t324 + t86) + t259*t303 + t283*t289 + t285*t317) + (1.0/2.0)*t259*(-t254*t74 + t255*t303 + t301 + t302 + t304) + (1.0/2.0)*t265*(t265*(t124 + t326) + t267*t99 + t292*t320 + t295*t313 - t305*t88 - t306*t88 - t308*t88) + (1.0/2.0)*t267*(vb[13]*t270 + vb[14]*t275 + t265*t99 + t267*(t109 + t326) + t271*t307 + t290*t296 + t292*t319) + (1.0/2.0)*t271*(-t266*t97 + t267*t307 + t305 + t306 + t308) + (1.0/2.0)*t276*(t243*t282 + t277 + t278*t42*t51) + (1.0/2.0)*t278*(t131*t278 + t241*t316 + t243*t315 + t277*t42 + t309*t310) + (1.0/2.0)*t283*(t255*t289 + t284 + t285*t65*t74) + (1.0/2.0)*t285*(t135*t285 + t253*t318 + t255*t317 + t284*t65 + t311*t312) + (1.0/2.0)*t290*(t267*t296 + t291 + t292*t88*t97) + (1.0/2.0)*t292*(t139*t292 + t265*t320 + t267*t319 + t291*t88 + t313*t314) + (1.0/2.0)*t309*(t241*t281 + t278*t310 + t309*t51) + (1.0/2.0)*t311*(t253*t288 + t285*t312 + t311*t74) + (1.0/2.0)*t313*(t265*t295 + t292*t314 + t313*t97) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    return 0;
}


/* ------------------------------------------------------------------ C API completion
 * momenta, p0, initial state from velocities, the exact Jacobians and their patterns */

const int smallsat_cmg_momentum_state[SMALLSAT_CMG_NV] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17
};

/* 1 if the configuration entries of x (all but the momenta) are finite */
static int smallsat_cmg_config_finite_(const double *restrict x)
{
    return (((((x[9]*0.0 + x[10]*0.0) + (x[11]*0.0 + x[18]*0.0)) + ((x[19]*0.0 + x[20]*0.0) + (x[21]*0.0 + x[22]*0.0))) + (((x[23]*0.0 + x[24]*0.0) + (x[25]*0.0 + x[26]*0.0)) + x[27]*0.0))) == 0.0;
}

int smallsat_cmg_p0(const double *restrict x, const double *restrict p, double *restrict p0, double *restrict work)
{
    (void)work;
    if (!smallsat_cmg_config_finite_(x) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    {
        const double t0 = cos(x[9]);
        const double t1 = sin(x[9]);
        const double t2 = p[16]*p[21];
        const double t3 = cos(x[10]);
        const double t4 = sin(x[10]);
        const double t5 = p[28]*p[33];
        const double t6 = cos(x[11]);
        const double t7 = sin(x[11]);
        const double t8 = p[40]*p[45];
        p0[0] = t2*(p[10]*t0 - t1*(-p[14]*p[12] + p[15]*p[11])) + t5*(p[22]*t3 - t4*(-p[26]*p[24] + p[27]*p[23])) + t8*(p[34]*t6 - t7*(-p[38]*p[36] + p[39]*p[35]));
        p0[1] = t2*(p[11]*t0 - t1*(p[13]*p[12] - p[15]*p[10])) + t5*(p[23]*t3 - t4*(p[25]*p[24] - p[27]*p[22])) + t8*(p[35]*t6 - t7*(p[37]*p[36] - p[39]*p[34]));
        p0[2] = t2*(p[12]*t0 - t1*(-p[13]*p[11] + p[14]*p[10])) + t5*(p[24]*t3 - t4*(-p[25]*p[23] + p[26]*p[22])) + t8*(p[36]*t6 - t7*(-p[37]*p[35] + p[38]*p[34]));
        p0[3] = 0;
        p0[4] = 0;
        p0[5] = 0;
        p0[6] = 0;
        p0[7] = 0;
        p0[8] = 0;
        p0[9] = 0;
        p0[10] = 0;
        p0[11] = 0;
        p0[12] = 0;
        p0[13] = 0;
        p0[14] = 0;
    }
    return 0;
}

int smallsat_cmg_momenta(const double *restrict x, const double *restrict vbar, const double *restrict p, double *restrict pbar, double *restrict work)
{
    const double *L = work;
    if (!smallsat_cmg_config_finite_(x) || !smallsat_cmg_finite_(vbar, SMALLSAT_CMG_NV) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    smallsat_cmg_phi_blocks_(x, p, work);
    if (!smallsat_cmg_finite_(L, SMALLSAT_CMG_NSLOT_)) return SMALLSAT_CMG_ERR_NONFINITE_RESULT;
    {
        const double t0 = cos(x[9]);
        const double t1 = sin(x[9]);
        const double t2 = p[16]*p[21];
        const double t3 = cos(x[10]);
        const double t4 = sin(x[10]);
        const double t5 = p[28]*p[33];
        const double t6 = cos(x[11]);
        const double t7 = sin(x[11]);
        const double t8 = p[40]*p[45];
        pbar[0] = t2*(p[10]*t0 - t1*(-p[14]*p[12] + p[15]*p[11])) + t5*(p[22]*t3 - t4*(-p[26]*p[24] + p[27]*p[23])) + t8*(p[34]*t6 - t7*(-p[38]*p[36] + p[39]*p[35]));
        pbar[1] = t2*(p[11]*t0 - t1*(p[13]*p[12] - p[15]*p[10])) + t5*(p[23]*t3 - t4*(p[25]*p[24] - p[27]*p[22])) + t8*(p[35]*t6 - t7*(p[37]*p[36] - p[39]*p[34]));
        pbar[2] = t2*(p[12]*t0 - t1*(-p[13]*p[11] + p[14]*p[10])) + t5*(p[24]*t3 - t4*(-p[25]*p[23] + p[26]*p[22])) + t8*(p[36]*t6 - t7*(-p[37]*p[35] + p[38]*p[34]));
        pbar[3] = 0;
        pbar[4] = 0;
        pbar[5] = 0;
        pbar[6] = 0;
        pbar[7] = 0;
        pbar[8] = 0;
        pbar[9] = 0;
        pbar[10] = 0;
        pbar[11] = 0;
        pbar[12] = 0;
        pbar[13] = 0;
        pbar[14] = 0;
    }
    pbar[0] += ((((L[1]*vbar[6] + L[5]*vbar[7]) + (L[9]*vbar[8] + L[13]*vbar[9])) + ((L[20]*vbar[10] + L[27]*vbar[11]) + (L[34]*vbar[12] + L[41]*vbar[13]))) + (((L[48]*vbar[14] + L[54]*vbar[0]) + (L[55]*vbar[1] + L[56]*vbar[2])) + ((L[57]*vbar[3] + L[58]*vbar[4]) + L[59]*vbar[5])));
    pbar[1] += ((((L[2]*vbar[6] + L[6]*vbar[7]) + (L[10]*vbar[8] + L[14]*vbar[9])) + ((L[21]*vbar[10] + L[28]*vbar[11]) + (L[35]*vbar[12] + L[42]*vbar[13]))) + (((L[49]*vbar[14] + L[55]*vbar[0]) + (L[60]*vbar[1] + L[61]*vbar[2])) + ((L[62]*vbar[3] + L[63]*vbar[4]) + L[64]*vbar[5])));
    pbar[2] += ((((L[3]*vbar[6] + L[7]*vbar[7]) + (L[11]*vbar[8] + L[15]*vbar[9])) + ((L[22]*vbar[10] + L[29]*vbar[11]) + (L[36]*vbar[12] + L[43]*vbar[13]))) + (((L[50]*vbar[14] + L[56]*vbar[0]) + (L[61]*vbar[1] + L[65]*vbar[2])) + ((L[66]*vbar[3] + L[67]*vbar[4]) + L[68]*vbar[5])));
    pbar[3] += ((((L[16]*vbar[9] + L[23]*vbar[10]) + (L[30]*vbar[11] + L[37]*vbar[12])) + ((L[44]*vbar[13] + L[51]*vbar[14]) + (L[57]*vbar[0] + L[62]*vbar[1]))) + ((L[66]*vbar[2] + L[69]*vbar[3]) + (L[70]*vbar[4] + L[71]*vbar[5])));
    pbar[4] += ((((L[17]*vbar[9] + L[24]*vbar[10]) + (L[31]*vbar[11] + L[38]*vbar[12])) + ((L[45]*vbar[13] + L[52]*vbar[14]) + (L[58]*vbar[0] + L[63]*vbar[1]))) + ((L[67]*vbar[2] + L[70]*vbar[3]) + (L[72]*vbar[4] + L[73]*vbar[5])));
    pbar[5] += ((((L[18]*vbar[9] + L[25]*vbar[10]) + (L[32]*vbar[11] + L[39]*vbar[12])) + ((L[46]*vbar[13] + L[53]*vbar[14]) + (L[59]*vbar[0] + L[64]*vbar[1]))) + ((L[68]*vbar[2] + L[71]*vbar[3]) + (L[73]*vbar[4] + L[74]*vbar[5])));
    pbar[6] += ((L[0]*vbar[6] + L[1]*vbar[0]) + (L[2]*vbar[1] + L[3]*vbar[2]));
    pbar[7] += ((L[4]*vbar[7] + L[5]*vbar[0]) + (L[6]*vbar[1] + L[7]*vbar[2]));
    pbar[8] += ((L[8]*vbar[8] + L[9]*vbar[0]) + (L[10]*vbar[1] + L[11]*vbar[2]));
    pbar[9] += (((L[12]*vbar[9] + L[13]*vbar[0]) + (L[14]*vbar[1] + L[15]*vbar[2])) + ((L[16]*vbar[3] + L[17]*vbar[4]) + L[18]*vbar[5]));
    pbar[10] += (((L[19]*vbar[10] + L[20]*vbar[0]) + (L[21]*vbar[1] + L[22]*vbar[2])) + ((L[23]*vbar[3] + L[24]*vbar[4]) + L[25]*vbar[5]));
    pbar[11] += (((L[26]*vbar[11] + L[27]*vbar[0]) + (L[28]*vbar[1] + L[29]*vbar[2])) + ((L[30]*vbar[3] + L[31]*vbar[4]) + L[32]*vbar[5]));
    pbar[12] += (((L[33]*vbar[12] + L[34]*vbar[0]) + (L[35]*vbar[1] + L[36]*vbar[2])) + ((L[37]*vbar[3] + L[38]*vbar[4]) + L[39]*vbar[5]));
    pbar[13] += (((L[40]*vbar[13] + L[41]*vbar[0]) + (L[42]*vbar[1] + L[43]*vbar[2])) + ((L[44]*vbar[3] + L[45]*vbar[4]) + L[46]*vbar[5]));
    pbar[14] += (((L[47]*vbar[14] + L[48]*vbar[0]) + (L[49]*vbar[1] + L[50]*vbar[2])) + ((L[51]*vbar[3] + L[52]*vbar[4]) + L[53]*vbar[5]));
    return 0;
}

int smallsat_cmg_initial_state(const double *restrict x_config, const double *restrict vbar, const double *restrict p, double *restrict x, double *restrict work)
{
    /* work: [0, NSLOT) packed Phi, then pbar (NV), then a copy of x_config (NX) */
    double *pb = work + SMALLSAT_CMG_NSLOT_, *xc = work + SMALLSAT_CMG_NSLOT_ + SMALLSAT_CMG_NV;
    int i, rc;
    for (i = 0; i < SMALLSAT_CMG_NX; ++i) xc[i] = x_config[i];
    for (i = 0; i < SMALLSAT_CMG_NV; ++i) xc[SMALLSAT_CMG_MOMENTUM_STATE[i]] = 0.0;
    rc = smallsat_cmg_momenta(xc, vbar, p, pb, work);
    if (rc) return rc;
    for (i = 0; i < SMALLSAT_CMG_NX; ++i) x[i] = xc[i];
    for (i = 0; i < SMALLSAT_CMG_NV; ++i) x[SMALLSAT_CMG_MOMENTUM_STATE[i]] = pb[i];
    return 0;
}
