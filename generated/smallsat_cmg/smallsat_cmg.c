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

/* part 1 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_0_(const double *restrict p, double *restrict pd, double *restrict wk)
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
    const double a3 = p[15]*p[11] - p[14]*p[12];
    pd[1] = a3;
    const double a4 = p[27]*p[23] - p[26]*p[24];
    pd[3] = a4;
    const double a5 = p[39]*p[35] - p[38]*p[36];
    pd[5] = a5;
    const double a6 = p[13]*p[12] - p[15]*p[10];
    pd[7] = a6;
    const double a7 = p[25]*p[24] - p[27]*p[22];
    pd[9] = a7;
    const double a8 = p[37]*p[36] - p[39]*p[34];
    pd[11] = a8;
    const double a9 = p[14]*p[10] - p[13]*p[11];
    pd[13] = a9;
    const double a10 = p[26]*p[22] - p[25]*p[23];
    pd[15] = a10;
    const double a11 = p[38]*p[34] - p[37]*p[35];
    pd[17] = a11;
    const double a12 = p[16]*p[21];
    pd[135] = a12*p[10];
    pd[136] = a3*a12;
    pd[150] = a12*p[11];
    pd[151] = a6*a12;
    pd[165] = a12*p[12];
    pd[166] = a9*a12;
    const double a13 = p[28]*p[33];
    pd[137] = a13*p[22];
    pd[138] = a4*a13;
    pd[152] = a13*p[23];
    pd[153] = a7*a13;
    pd[167] = a13*p[24];
    pd[168] = a10*a13;
    const double a14 = p[40]*p[45];
    pd[139] = a14*p[34];
    pd[140] = a5*a14;
    pd[154] = a14*p[35];
    pd[155] = a8*a14;
    pd[169] = a14*p[36];
    pd[170] = a11*a14;
    const double a15 = 1.0/a2;
    wk[0] = a15;
    pd[204] = a15;
    const double a16 = 1.0/a1;
    wk[1] = a16;
    pd[205] = a16;
    const double a17 = 1.0/a0;
    wk[2] = a17;
    pd[206] = a17;
    const double a18 = p[56]*p[55];
    wk[3] = a18;
    pd[222] = 2.0*a18;
    pd[243] = 0.39149587801981289*a18;
    pd[261] = 0.21696794755535964*a18;
    const double a19 = 1.0*a18;
    wk[4] = a19;
    const double a20 = a19;
    if (!(a20 > 0.0) || !isfinite(a20)) return 2;
    const double a21 = a19;
    if (!(a21 > 0.0) || !isfinite(a21)) return 2;
    const double a22 = 1.0/a21;
    wk[5] = a22;
    pd[202] = a22;
    const double a23 = 1.0/a20;
    wk[6] = a23;
    pd[203] = a23;
    const double a24 = p[68]*p[67];
    wk[7] = a24;
    pd[268] = 2.0*a24;
    pd[289] = 0.39149587801981289*a24;
    pd[307] = 0.21696794755535964*a24;
    const double a25 = 1.0*a24;
    wk[8] = a25;
    const double a26 = a25;
    if (!(a26 > 0.0) || !isfinite(a26)) return 2;
    const double a27 = a25;
    if (!(a27 > 0.0) || !isfinite(a27)) return 2;
    const double a28 = 1.0/a27;
    wk[9] = a28;
    pd[200] = a28;
    const double a29 = 1.0/a26;
    wk[10] = a29;
    pd[201] = a29;
    const double a30 = p[80]*p[79];
    wk[11] = a30;
    pd[314] = 2.0*a30;
    pd[335] = 0.39149587801981289*a30;
    pd[353] = 0.21696794755535964*a30;
    const double a31 = 1.0*a30;
    wk[12] = a31;
    const double a32 = a31;
    if (!(a32 > 0.0) || !isfinite(a32)) return 2;
    const double a33 = a31;
    if (!(a33 > 0.0) || !isfinite(a33)) return 2;
    const double a34 = 1.0/a33;
    wk[13] = a34;
    pd[198] = a34;
    const double a35 = 1.0/a32;
    wk[14] = a35;
    pd[199] = a35;
    const double a36 = p[31]*p[25] + p[29]*p[25];
    wk[15] = a36;
    const double a37 = a16*a36;
    wk[16] = a37;
    pd[142] = a37;
    const double a38 = p[19]*p[15] + p[17]*p[15];
    wk[17] = a38;
    const double a39 = a38*a17;
    wk[18] = a39;
    pd[171] = a39;
    const double a40 = 0.78299175603962579*p[55];
    wk[19] = a40;
    const double a41 = a40*p[49];
    wk[20] = a41;
    pd[227] = a41;
    const double a42 = a40*p[50];
    wk[21] = a42;
    pd[228] = a42;
    const double a43 = a40*p[51];
    wk[22] = a43;
    pd[229] = a43;
    const double a44 = 1.0/p[56];
    wk[23] = a44;
    const double a45 = a44*p[49];
    wk[24] = a45;
    pd[233] = a45;
    const double a46 = a44*p[50];
    wk[25] = a46;
    pd[234] = a46;
    const double a47 = a44*p[51];
    wk[26] = a47;
    pd[235] = a47;
    const double a48 = 0.78299175603962579*a18;
    wk[27] = a48;
    const double a49 = a48*p[52];
    wk[28] = a49;
    pd[239] = a49;
    const double a50 = a48*p[53];
    wk[29] = a50;
    pd[240] = a50;
    const double a51 = a48*p[54];
    wk[30] = a51;
    pd[241] = a51;
    const double a52 = (p[56]*p[56]*p[56]);
    wk[31] = a52;
    const double a53 = p[57]/a52;
    pd[242] = 12.362363368326191*a53;
    pd[260] = 485.51881851337106*a53;
    const double a54 = 0.43393589511071928*p[55];
    wk[32] = a54;
    const double a55 = a54*p[49];
    wk[33] = a55;
    pd[248] = a55;
    const double a56 = a54*p[50];
    wk[34] = a56;
    pd[249] = a56;
    const double a57 = a54*p[51];
    wk[35] = a57;
    pd[250] = a57;
    const double a58 = 0.43393589511071928*a18;
    wk[36] = a58;
    const double a59 = a58*p[52];
    wk[37] = a59;
    pd[257] = a59;
    const double a60 = a58*p[53];
    wk[38] = a60;
    pd[258] = a60;
    const double a61 = a58*p[54];
    wk[39] = a61;
    pd[259] = a61;
    const double a62 = 0.78299175603962579*p[67];
    wk[40] = a62;
    const double a63 = a62*p[61];
    wk[41] = a63;
    pd[273] = a63;
    const double a64 = a62*p[62];
    wk[42] = a64;
    pd[274] = a64;
    const double a65 = a62*p[63];
    wk[43] = a65;
    pd[275] = a65;
    const double a66 = 1.0/p[68];
    wk[44] = a66;
    const double a67 = a66*p[61];
    wk[45] = a67;
    pd[279] = a67;
    const double a68 = a66*p[62];
    wk[46] = a68;
    pd[280] = a68;
    const double a69 = a66*p[63];
    wk[47] = a69;
    pd[281] = a69;
    const double a70 = 0.78299175603962579*a24;
    wk[48] = a70;
    const double a71 = a70*p[64];
    wk[49] = a71;
    pd[285] = a71;
    const double a72 = a70*p[65];
    wk[50] = a72;
    pd[286] = a72;
    const double a73 = a70*p[66];
    wk[51] = a73;
    pd[287] = a73;
    const double a74 = (p[68]*p[68]*p[68]);
    wk[52] = a74;
    const double a75 = p[69]/a74;
    pd[288] = 12.362363368326191*a75;
    pd[306] = 485.51881851337106*a75;
    const double a76 = 0.43393589511071928*p[67];
    wk[53] = a76;
    const double a77 = a76*p[61];
    wk[54] = a77;
    pd[294] = a77;
    const double a78 = a76*p[62];
    wk[55] = a78;
    pd[295] = a78;
    const double a79 = a76*p[63];
    wk[56] = a79;
    pd[296] = a79;
    const double a80 = 0.43393589511071928*a24;
    wk[57] = a80;
    const double a81 = a80*p[64];
    wk[58] = a81;
    pd[303] = a81;
    const double a82 = a80*p[65];
    wk[59] = a82;
    pd[304] = a82;
    const double a83 = a80*p[66];
    wk[60] = a83;
    pd[305] = a83;
    const double a84 = 0.78299175603962579*p[79];
    wk[61] = a84;
    const double a85 = a84*p[73];
    wk[62] = a85;
    pd[319] = a85;
    const double a86 = a84*p[74];
    wk[63] = a86;
    pd[320] = a86;
    const double a87 = a84*p[75];
    wk[64] = a87;
    pd[321] = a87;
    const double a88 = 1.0/p[80];
    wk[65] = a88;
    const double a89 = a88*p[73];
    wk[66] = a89;
    pd[325] = a89;
    const double a90 = a88*p[74];
    wk[67] = a90;
    pd[326] = a90;
    const double a91 = a88*p[75];
    wk[68] = a91;
    pd[327] = a91;
    const double a92 = 0.78299175603962579*a30;
    wk[69] = a92;
    const double a93 = a92*p[76];
    wk[70] = a93;
    pd[331] = a93;
    const double a94 = a92*p[77];
    wk[71] = a94;
    pd[332] = a94;
    const double a95 = a92*p[78];
    wk[72] = a95;
    pd[333] = a95;
    const double a96 = (p[80]*p[80]*p[80]);
    wk[73] = a96;
    const double a97 = p[81]/a96;
    pd[334] = 12.362363368326191*a97;
    pd[352] = 485.51881851337106*a97;
    const double a98 = 0.43393589511071928*p[79];
    wk[74] = a98;
    const double a99 = a98*p[73];
    wk[75] = a99;
    pd[340] = a99;
    const double a100 = a98*p[74];
    wk[76] = a100;
    pd[341] = a100;
    const double a101 = a98*p[75];
    wk[77] = a101;
    pd[342] = a101;
    const double a102 = 0.43393589511071928*a30;
    wk[78] = a102;
    const double a103 = a102*p[76];
    wk[79] = a103;
    pd[349] = a103;
    const double a104 = a102*p[77];
    wk[80] = a104;
    pd[350] = a104;
    const double a105 = a102*p[78];
    wk[81] = a105;
    pd[351] = a105;
    const double a106 = 1.0*p[55];
    wk[82] = a106;
    const double a107 = a106*a44;
    wk[83] = a107;
    const double a108 = a19*(p[52]*p[52]) + a107*(p[49]*p[49]);
    wk[84] = a108;
    pd[25] = a108;
    const double a109 = a19*(p[53]*p[53]) + a107*(p[50]*p[50]);
    wk[85] = a109;
    pd[70] = a109;
    const double a110 = a19*(p[54]*p[54]) + a107*(p[51]*p[51]);
    pd[105] = a110;
    const double a111 = a19*p[52];
    const double a112 = a111*p[54] + a106*a47*p[49];
    wk[86] = a112;
    pd[45] = a112;
    const double a113 = a106*a46;
    const double a114 = a113*p[49] + a111*p[53];
    wk[87] = a114;
    pd[35] = a114;
    const double a115 = a113*p[51] + a19*p[53]*p[54];
    wk[88] = a115;
    pd[80] = a115;
    const double a116 = 1.0*p[67];
    wk[89] = a116;
    const double a117 = a116*a66;
    wk[90] = a117;
    const double a118 = a117*(p[61]*p[61]) + a25*(p[64]*p[64]);
    wk[91] = a118;
    pd[28] = a118;
    const double a119 = a117*(p[62]*p[62]) + a25*(p[65]*p[65]);
    wk[92] = a119;
    pd[73] = a119;
    const double a120 = a117*(p[63]*p[63]) + a25*(p[66]*p[66]);
    pd[108] = a120;
    const double a121 = a25*p[65];
    const double a122 = a121*p[64] + a116*a67*p[62];
    wk[93] = a122;
    pd[38] = a122;
    const double a123 = a116*a69;
    const double a124 = a123*p[61] + a25*p[64]*p[66];
    wk[94] = a124;
    pd[48] = a124;
    const double a125 = a121*p[66] + a123*p[62];
    wk[95] = a125;
    pd[83] = a125;
    const double a126 = 1.0*p[79];
    wk[96] = a126;
    const double a127 = a126*a88;
    wk[97] = a127;
    const double a128 = a127*(p[73]*p[73]) + a31*(p[76]*p[76]);
    wk[98] = a128;
    pd[31] = a128;
    const double a129 = a127*(p[74]*p[74]) + a31*(p[77]*p[77]);
    wk[99] = a129;
    pd[76] = a129;
    const double a130 = a127*(p[75]*p[75]) + a31*(p[78]*p[78]);
    pd[111] = a130;
    const double a131 = a31*p[78];
    const double a132 = a131*p[76] + a126*a91*p[73];
    wk[100] = a132;
    pd[51] = a132;
    const double a133 = p[74]*p[79];
    wk[101] = a133;
    const double a134 = 1.0*a133;
    wk[102] = a134;
    const double a135 = a89*a134 + a31*p[76]*p[77];
    wk[103] = a135;
    pd[41] = a135;
    const double a136 = a134*a91 + a131*p[77];
    wk[104] = a136;
    pd[86] = a136;
    const double a137 = p[43]*p[38];
    wk[105] = a137;
    const double a138 = a137 + p[41]*p[38];
    wk[106] = a138;
    const double a139 = a138*a15;
    wk[107] = a139;
    pd[158] = a139;
    const double a140 = p[41]*p[39];
    wk[108] = a140;
    const double a141 = a140 + p[43]*p[39];
    wk[109] = a141;
    const double a142 = a141*a15;
    wk[110] = a142;
    pd[173] = a142;
    const double a143 = p[53]*p[49];
    const double a144 = a40*a143;
    const double a145 = p[52]*p[50];
    const double a146 = a40*a145;
    pd[55] = a144 - a146;
    pd[90] = a146 - a144;
    const double a147 = a143*a54;
    const double a148 = a145*a54;
    pd[56] = a147 - a148;
    pd[91] = a148 - a147;
    const double a149 = a145 - a143;
    wk[111] = a149;
    const double a150 = a44*a149;
    wk[112] = a150;
    pd[221] = a150;
    const double a151 = a40*a149;
    const double a152 = a151;
    const double a153 = a152*a23;
    wk[113] = a153;
    pd[192] = a153;
    const double a154 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    wk[114] = a154;
    const double a155 = a154*a151;
    wk[115] = a155;
    pd[232] = a155;
    const double a156 = a149*a54;
    const double a157 = a154*a156;
    wk[116] = a157;
    pd[253] = a157;
    const double a158 = a156;
    const double a159 = a158*a22;
    wk[117] = a159;
    pd[193] = a159;
    const double a160 = p[65]*p[61];
    const double a161 = a62*a160;
    const double a162 = p[64]*p[62];
    const double a163 = a62*a162;
    pd[57] = a161 - a163;
    pd[92] = a163 - a161;
    const double a164 = a160*a76;
    const double a165 = a162*a76;
    pd[58] = a164 - a165;
    pd[93] = a165 - a164;
    const double a166 = a162 - a160;
    wk[118] = a166;
    const double a167 = a66*a166;
    wk[119] = a167;
    pd[267] = a167;
    const double a168 = a62*a166;
    const double a169 = a168;
    const double a170 = a169*a29;
    wk[120] = a170;
    pd[194] = a170;
    const double a171 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    wk[121] = a171;
    const double a172 = a171*a168;
    wk[122] = a172;
    pd[278] = a172;
    const double a173 = a166*a76;
    const double a174 = a171*a173;
    wk[123] = a174;
    pd[299] = a174;
    const double a175 = a173;
    const double a176 = a175*a28;
    wk[124] = a176;
    pd[195] = a176;
    const double a177 = p[77]*p[73];
    const double a178 = a177*a84;
    const double a179 = p[76]*p[74];
    const double a180 = a179*a84;
    pd[59] = a178 - a180;
    pd[94] = a180 - a178;
    const double a181 = a177*a98;
    const double a182 = a179*a98;
    pd[60] = a181 - a182;
    pd[95] = a182 - a181;
    const double a183 = a179 - a177;
    wk[125] = a183;
    const double a184 = a183*a88;
    wk[126] = a184;
    pd[313] = a184;
    const double a185 = a183*a84;
    const double a186 = a185;
    const double a187 = a186*a35;
    wk[127] = a187;
    pd[196] = a187;
    const double a188 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    wk[128] = a188;
    const double a189 = a185*a188;
    wk[129] = a189;
    pd[324] = a189;
    const double a190 = a183*a98;
    const double a191 = a190*a188;
    wk[130] = a191;
    pd[345] = a191;
    const double a192 = a190;
    const double a193 = a192*a34;
    wk[131] = a193;
    pd[134] = a110 + a120 + a130 + p[0] + a107*(a149*a149) + a117*(a166*a166) + a127*(a183*a183) - a192*a193 - a152*a153 - a158*a159 - a169*a170 - a175*a176 - a186*a187;
    pd[197] = a193;
    const double a194 = p[54]*p[49];
    const double a195 = a40*a194;
    const double a196 = p[52]*p[51];
    const double a197 = a40*a196;
    pd[62] = a195 - a197;
    pd[115] = a197 - a195;
    const double a198 = a194*a54;
    const double a199 = a196*a54;
    pd[63] = a198 - a199;
    pd[116] = a199 - a198;
    const double a200 = a194 - a196;
    wk[132] = a200;
    const double a201 = a44*a200;
    wk[133] = a201;
    pd[220] = a201;
    const double a202 = a40*a200;
    const double a203 = a154*a202;
    wk[134] = a203;
    pd[231] = a203;
    const double a204 = a202;
    wk[135] = a204;
    const double a205 = a204*a23;
    wk[136] = a205;
    pd[186] = a205;
    const double a206 = a200*a54;
    const double a207 = a154*a206;
    wk[137] = a207;
    pd[252] = a207;
    const double a208 = a206;
    wk[138] = a208;
    const double a209 = a208*a22;
    wk[139] = a209;
    pd[187] = a209;
    const double a210 = p[66]*p[61];
    wk[140] = a210;
    const double a211 = a62*a210;
    wk[141] = a211;
    return 0;
}

/* part 2 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_1_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a15 = wk[0];
    const double a16 = wk[1];
    const double a17 = wk[2];
    const double a18 = wk[3];
    const double a22 = wk[5];
    const double a23 = wk[6];
    const double a24 = wk[7];
    const double a28 = wk[9];
    const double a29 = wk[10];
    const double a30 = wk[11];
    const double a31 = wk[12];
    const double a34 = wk[13];
    const double a35 = wk[14];
    const double a40 = wk[19];
    const double a41 = wk[20];
    const double a42 = wk[21];
    const double a43 = wk[22];
    const double a44 = wk[23];
    const double a45 = wk[24];
    const double a46 = wk[25];
    const double a47 = wk[26];
    const double a48 = wk[27];
    const double a49 = wk[28];
    const double a50 = wk[29];
    const double a51 = wk[30];
    const double a54 = wk[32];
    const double a55 = wk[33];
    const double a56 = wk[34];
    const double a57 = wk[35];
    const double a58 = wk[36];
    const double a59 = wk[37];
    const double a60 = wk[38];
    const double a61 = wk[39];
    const double a62 = wk[40];
    const double a63 = wk[41];
    const double a64 = wk[42];
    const double a65 = wk[43];
    const double a66 = wk[44];
    const double a67 = wk[45];
    const double a68 = wk[46];
    const double a69 = wk[47];
    const double a70 = wk[48];
    const double a71 = wk[49];
    const double a72 = wk[50];
    const double a73 = wk[51];
    const double a76 = wk[53];
    const double a77 = wk[54];
    const double a78 = wk[55];
    const double a79 = wk[56];
    const double a80 = wk[57];
    const double a81 = wk[58];
    const double a82 = wk[59];
    const double a83 = wk[60];
    const double a84 = wk[61];
    const double a85 = wk[62];
    const double a86 = wk[63];
    const double a87 = wk[64];
    const double a88 = wk[65];
    const double a89 = wk[66];
    const double a90 = wk[67];
    const double a91 = wk[68];
    const double a92 = wk[69];
    const double a93 = wk[70];
    const double a94 = wk[71];
    const double a95 = wk[72];
    const double a98 = wk[74];
    const double a99 = wk[75];
    const double a100 = wk[76];
    const double a101 = wk[77];
    const double a102 = wk[78];
    const double a103 = wk[79];
    const double a104 = wk[80];
    const double a105 = wk[81];
    const double a106 = wk[82];
    const double a107 = wk[83];
    const double a108 = wk[84];
    const double a109 = wk[85];
    const double a112 = wk[86];
    const double a114 = wk[87];
    const double a115 = wk[88];
    const double a116 = wk[89];
    const double a117 = wk[90];
    const double a118 = wk[91];
    const double a119 = wk[92];
    const double a122 = wk[93];
    const double a124 = wk[94];
    const double a125 = wk[95];
    const double a126 = wk[96];
    const double a127 = wk[97];
    const double a128 = wk[98];
    const double a129 = wk[99];
    const double a132 = wk[100];
    const double a133 = wk[101];
    const double a135 = wk[103];
    const double a136 = wk[104];
    const double a150 = wk[112];
    const double a153 = wk[113];
    const double a154 = wk[114];
    const double a155 = wk[115];
    const double a157 = wk[116];
    const double a159 = wk[117];
    const double a166 = wk[118];
    const double a167 = wk[119];
    const double a170 = wk[120];
    const double a171 = wk[121];
    const double a172 = wk[122];
    const double a174 = wk[123];
    const double a176 = wk[124];
    const double a184 = wk[126];
    const double a187 = wk[127];
    const double a188 = wk[128];
    const double a189 = wk[129];
    const double a191 = wk[130];
    const double a193 = wk[131];
    const double a200 = wk[132];
    const double a201 = wk[133];
    const double a203 = wk[134];
    const double a204 = wk[135];
    const double a205 = wk[136];
    const double a207 = wk[137];
    const double a208 = wk[138];
    const double a209 = wk[139];
    const double a210 = wk[140];
    const double a211 = wk[141];
    const double a212 = p[64]*p[63];
    const double a213 = a62*a212;
    pd[64] = a211 - a213;
    pd[117] = a213 - a211;
    const double a214 = a210*a76;
    const double a215 = a212*a76;
    pd[65] = a214 - a215;
    pd[118] = a215 - a214;
    const double a216 = a210 - a212;
    wk[142] = a216;
    const double a217 = a66*a216;
    wk[143] = a217;
    pd[266] = a217;
    const double a218 = a62*a216;
    const double a219 = a171*a218;
    pd[277] = a219;
    const double a220 = a218;
    const double a221 = a220*a29;
    wk[144] = a221;
    pd[188] = a221;
    const double a222 = a216*a76;
    const double a223 = a171*a222;
    pd[298] = a223;
    const double a224 = a222;
    const double a225 = a224*a28;
    wk[145] = a225;
    pd[189] = a225;
    const double a226 = p[78]*p[73];
    const double a227 = a226*a84;
    const double a228 = p[76]*p[75];
    const double a229 = a228*a84;
    pd[66] = a227 - a229;
    pd[119] = a229 - a227;
    const double a230 = a226*a98;
    const double a231 = a228*a98;
    pd[67] = a230 - a231;
    pd[120] = a231 - a230;
    const double a232 = a226 - a228;
    wk[146] = a232;
    const double a233 = a232*a88;
    wk[147] = a233;
    pd[312] = a233;
    const double a234 = a232*a84;
    const double a235 = a234*a188;
    pd[323] = a235;
    const double a236 = a234;
    const double a237 = a236*a35;
    wk[148] = a237;
    pd[190] = a237;
    const double a238 = a232*a98;
    const double a239 = a238*a188;
    pd[344] = a239;
    const double a240 = a238;
    const double a241 = a34*a240;
    wk[149] = a241;
    pd[132] = a109 + a119 + a129 + p[0] + a107*(a200*a200) + a117*(a216*a216) + a127*(a232*a232) - a241*a240 - a204*a205 - a208*a209 - a220*a221 - a224*a225 - a236*a237;
    pd[191] = a241;
    const double a242 = a184*a126;
    const double a243 = a106*a200;
    pd[133] = a115 + a125 + a136 + a232*a242 + a150*a243 - a193*a240 - a204*a153 - a208*a159 - a220*a170 - a224*a176 - a236*a187 + a167*a116*a216;
    const double a244 = p[54]*p[50];
    const double a245 = a40*a244;
    const double a246 = p[53]*p[51];
    const double a247 = a40*a246;
    pd[98] = a245 - a247;
    pd[122] = a247 - a245;
    const double a248 = a244*a54;
    const double a249 = a246*a54;
    pd[99] = a248 - a249;
    pd[123] = a249 - a248;
    const double a250 = a246 - a244;
    wk[150] = a250;
    const double a251 = a44*a250;
    wk[151] = a251;
    pd[219] = a251;
    const double a252 = a40*a250;
    const double a253 = a154*a252;
    pd[230] = a253;
    const double a254 = a252;
    const double a255 = a254*a23;
    wk[152] = a255;
    pd[180] = a255;
    const double a256 = a250*a54;
    const double a257 = a154*a256;
    pd[251] = a257;
    const double a258 = a256;
    const double a259 = a258*a22;
    wk[153] = a259;
    pd[181] = a259;
    const double a260 = a150*p[48] + a201*p[47] + a251*p[46];
    wk[154] = a260;
    const double a261 = 1.5659835120792516*a260;
    const double a262 = a18*a261;
    pd[223] = a262;
    const double a263 = 0.86787179022143857*a260;
    const double a264 = a18*a263;
    pd[247] = a264;
    const double a265 = p[66]*p[62];
    const double a266 = a62*a265;
    const double a267 = p[65]*p[63];
    const double a268 = a62*a267;
    pd[100] = a266 - a268;
    pd[124] = a268 - a266;
    const double a269 = a265*a76;
    const double a270 = a267*a76;
    pd[101] = a269 - a270;
    pd[125] = a270 - a269;
    const double a271 = a267 - a265;
    wk[155] = a271;
    const double a272 = a66*a271;
    wk[156] = a272;
    pd[265] = a272;
    const double a273 = a62*a271;
    const double a274 = a171*a273;
    pd[276] = a274;
    const double a275 = a273;
    const double a276 = a275*a29;
    wk[157] = a276;
    pd[182] = a276;
    const double a277 = a271*a76;
    const double a278 = a171*a277;
    pd[297] = a278;
    const double a279 = a277;
    const double a280 = a279*a28;
    wk[158] = a280;
    pd[183] = a280;
    const double a281 = a167*p[60] + a217*p[59] + a272*p[58];
    wk[159] = a281;
    const double a282 = 1.5659835120792516*a281;
    const double a283 = a282*a24;
    pd[269] = a283;
    const double a284 = 0.86787179022143857*a281;
    const double a285 = a284*a24;
    pd[293] = a285;
    const double a286 = p[78]*p[74];
    const double a287 = a286*a84;
    const double a288 = p[77]*p[75];
    const double a289 = a288*a84;
    pd[102] = a287 - a289;
    pd[126] = a289 - a287;
    const double a290 = a286*a98;
    const double a291 = a288*a98;
    pd[103] = a290 - a291;
    pd[127] = a291 - a290;
    const double a292 = a288 - a286;
    wk[160] = a292;
    const double a293 = a292*a88;
    wk[161] = a293;
    pd[311] = a293;
    const double a294 = a292*a84;
    const double a295 = a294*a188;
    pd[322] = a295;
    const double a296 = a294;
    const double a297 = a296*a35;
    wk[162] = a297;
    pd[184] = a297;
    const double a298 = a292*a98;
    const double a299 = a298*a188;
    pd[343] = a299;
    const double a300 = a298;
    const double a301 = a34*a300;
    wk[163] = a301;
    pd[129] = a108 + a118 + a128 + p[0] + a107*(a250*a250) + a117*(a271*a271) + a127*(a292*a292) - a301*a300 - a254*a255 - a258*a259 - a275*a276 - a279*a280 - a296*a297;
    pd[185] = a301;
    const double a302 = a272*a116;
    pd[130] = a114 + a122 + a135 + a251*a243 + a302*a216 - a241*a300 - a254*a205 - a258*a209 - a275*a221 - a279*a225 - a296*a237 + a232*a293*a126;
    pd[131] = a112 + a124 + a132 + a292*a242 + a302*a166 - a193*a300 - a254*a153 - a258*a159 - a275*a170 - a279*a176 - a296*a187 + a150*a106*a250;
    const double a303 = a184*p[72] + a233*p[71] + a293*p[70];
    wk[164] = a303;
    const double a304 = 1.5659835120792516*a303;
    const double a305 = a304*a30;
    pd[315] = a305;
    const double a306 = 0.86787179022143857*a303;
    const double a307 = a306*a30;
    pd[339] = a307;
    const double a308 = p[17]*p[13];
    wk[165] = a308;
    const double a309 = p[19]*p[13];
    wk[166] = a309;
    const double a310 = a308 + a309;
    wk[167] = a310;
    const double a311 = a310*a17;
    wk[168] = a311;
    pd[141] = a311;
    const double a312 = p[41]*p[37];
    wk[169] = a312;
    const double a313 = p[43]*p[37];
    wk[170] = a313;
    const double a314 = a312 + a313;
    wk[171] = a314;
    const double a315 = a314*a15;
    wk[172] = a315;
    pd[143] = a315;
    const double a316 = p[17]*p[14];
    wk[173] = a316;
    const double a317 = p[19]*p[14];
    wk[174] = a317;
    const double a318 = a316 + a317;
    wk[175] = a318;
    const double a319 = a318*a17;
    wk[176] = a319;
    pd[156] = a319;
    const double a320 = p[29]*p[26];
    wk[177] = a320;
    const double a321 = p[31]*p[26];
    wk[178] = a321;
    const double a322 = a320 + a321;
    wk[179] = a322;
    const double a323 = a322*a16;
    wk[180] = a323;
    pd[157] = a323;
    const double a324 = p[29]*p[27];
    wk[181] = a324;
    const double a325 = p[31]*p[27];
    wk[182] = a325;
    const double a326 = a324 + a325;
    wk[183] = a326;
    const double a327 = a326*a16;
    wk[184] = a327;
    pd[172] = a327;
    const double a328 = a47*p[48] + a46*p[47] + a45*p[46];
    wk[185] = a328;
    const double a329 = a328*a48;
    const double a330 = p[55]*(p[56]*p[56]);
    wk[186] = a330;
    const double a331 = 0.56882574370991079*a330;
    const double a332 = -a329 - a331;
    const double a333 = a45*a332 - a154*a49;
    pd[216] = a333;
    const double a334 = a46*a332 - a154*a50;
    pd[217] = a334;
    const double a335 = a47*a332 - a154*a51;
    pd[218] = a335;
    const double a336 = a251*a332;
    pd[236] = a336;
    const double a337 = a261*p[55];
    pd[26] = a251*a333 + a45*(a336 + a337*p[49]) + p[52]*(-a253 + a262*p[52]);
    const double a338 = a201*a332;
    pd[237] = a338;
    const double a339 = a150*a332;
    pd[238] = a339;
    const double a340 = a338 + a337*p[50];
    const double a341 = -a203 + a262*p[53];
    pd[36] = a251*a334 + a45*a340 + a341*p[52];
    pd[71] = a201*a334 + a46*a340 + a341*p[53];
    const double a342 = a339 + a337*p[51];
    const double a343 = -a155 + a262*p[54];
    pd[46] = a251*a335 + a45*a342 + a343*p[52];
    pd[81] = a201*a335 + a46*a342 + a343*p[53];
    pd[106] = a150*a335 + a47*a342 + a343*p[54];
    const double a344 = a329 + a331;
    const double a345 = a344*p[52] - a154*a41;
    wk[187] = a345;
    const double a346 = a345*a23;
    wk[188] = a346;
    pd[144] = a346;
    const double a347 = a344*p[53] - a154*a42;
    wk[189] = a347;
    const double a348 = a347*a23;
    wk[190] = a348;
    pd[159] = a348;
    const double a349 = a344*p[54] - a154*a43;
    wk[191] = a349;
    const double a350 = a349*a23;
    wk[192] = a350;
    pd[174] = a350;
    const double a351 = a328*a58;
    const double a352 = 0.090766786886386966*a330;
    const double a353 = -a351 - a352;
    const double a354 = a45*a353 - a154*a59;
    pd[244] = a354;
    const double a355 = a46*a353 - a154*a60;
    pd[245] = a355;
    const double a356 = a47*a353 - a154*a61;
    pd[246] = a356;
    const double a357 = a251*a353;
    pd[254] = a357;
    const double a358 = a263*p[55];
    pd[27] = a251*a354 + a45*(a357 + a358*p[49]) + p[52]*(-a257 + a264*p[52]);
    const double a359 = a201*a353;
    pd[255] = a359;
    const double a360 = a150*a353;
    pd[256] = a360;
    const double a361 = a359 + a358*p[50];
    const double a362 = -a207 + a264*p[53];
    pd[37] = a251*a355 + a45*a361 + a362*p[52];
    pd[72] = a201*a355 + a46*a361 + a362*p[53];
    const double a363 = a360 + a358*p[51];
    const double a364 = -a157 + a264*p[54];
    pd[47] = a251*a356 + a45*a363 + a364*p[52];
    pd[82] = a201*a356 + a46*a363 + a364*p[53];
    pd[107] = a150*a356 + a47*a363 + a364*p[54];
    const double a365 = a351 + a352;
    const double a366 = a365*p[52] - a154*a55;
    wk[193] = a366;
    const double a367 = a366*a22;
    wk[194] = a367;
    pd[145] = a367;
    const double a368 = a365*p[53] - a154*a56;
    wk[195] = a368;
    const double a369 = a368*a22;
    wk[196] = a369;
    pd[160] = a369;
    const double a370 = a365*p[54] - a154*a57;
    wk[197] = a370;
    const double a371 = a370*a22;
    wk[198] = a371;
    pd[175] = a371;
    const double a372 = a68*p[59] + a69*p[60] + a67*p[58];
    wk[199] = a372;
    const double a373 = a372*a70;
    const double a374 = p[67]*(p[68]*p[68]);
    wk[200] = a374;
    const double a375 = 0.56882574370991079*a374;
    const double a376 = -a373 - a375;
    const double a377 = a376*a67 - a71*a171;
    pd[262] = a377;
    const double a378 = a376*a68 - a72*a171;
    pd[263] = a378;
    const double a379 = a376*a69 - a73*a171;
    pd[264] = a379;
    const double a380 = a272*a376;
    pd[282] = a380;
    const double a381 = a282*p[67];
    pd[29] = a272*a377 + a67*(a380 + a381*p[61]) + p[64]*(-a274 + a283*p[64]);
    const double a382 = a217*a376;
    pd[283] = a382;
    const double a383 = a167*a376;
    pd[284] = a383;
    const double a384 = a382 + a381*p[62];
    const double a385 = -a219 + a283*p[65];
    pd[39] = a272*a378 + a384*a67 + a385*p[64];
    pd[74] = a217*a378 + a384*a68 + a385*p[65];
    const double a386 = a383 + a381*p[63];
    const double a387 = -a172 + a283*p[66];
    pd[49] = a272*a379 + a386*a67 + a387*p[64];
    pd[84] = a217*a379 + a386*a68 + a387*p[65];
    pd[109] = a167*a379 + a386*a69 + a387*p[66];
    const double a388 = a373 + a375;
    const double a389 = a388*p[64] - a171*a63;
    wk[201] = a389;
    const double a390 = a389*a29;
    wk[202] = a390;
    pd[146] = a390;
    const double a391 = a388*p[65] - a171*a64;
    wk[203] = a391;
    const double a392 = a391*a29;
    wk[204] = a392;
    pd[161] = a392;
    const double a393 = a388*p[66] - a171*a65;
    wk[205] = a393;
    const double a394 = a393*a29;
    wk[206] = a394;
    pd[176] = a394;
    const double a395 = a372*a80;
    const double a396 = 0.090766786886386966*a374;
    const double a397 = -a395 - a396;
    const double a398 = a397*a67 - a81*a171;
    pd[290] = a398;
    const double a399 = a397*a68 - a82*a171;
    pd[291] = a399;
    const double a400 = a397*a69 - a83*a171;
    pd[292] = a400;
    const double a401 = a272*a397;
    pd[300] = a401;
    const double a402 = a284*p[67];
    pd[30] = a272*a398 + a67*(a401 + a402*p[61]) + p[64]*(-a278 + a285*p[64]);
    const double a403 = a217*a397;
    pd[301] = a403;
    const double a404 = a167*a397;
    pd[302] = a404;
    const double a405 = a403 + a402*p[62];
    const double a406 = -a223 + a285*p[65];
    pd[40] = a272*a399 + a405*a67 + a406*p[64];
    pd[75] = a217*a399 + a405*a68 + a406*p[65];
    const double a407 = a404 + a402*p[63];
    const double a408 = -a174 + a285*p[66];
    pd[50] = a272*a400 + a407*a67 + a408*p[64];
    pd[85] = a217*a400 + a407*a68 + a408*p[65];
    pd[110] = a167*a400 + a407*a69 + a408*p[66];
    const double a409 = a395 + a396;
    const double a410 = a409*p[64] - a171*a77;
    wk[207] = a410;
    const double a411 = a410*a28;
    wk[208] = a411;
    pd[147] = a411;
    const double a412 = a409*p[65] - a171*a78;
    wk[209] = a412;
    const double a413 = a412*a28;
    wk[210] = a413;
    pd[162] = a413;
    const double a414 = a409*p[66] - a171*a79;
    wk[211] = a414;
    const double a415 = a414*a28;
    wk[212] = a415;
    pd[177] = a415;
    const double a416 = a89*p[70] + a91*p[72] + a90*p[71];
    wk[213] = a416;
    const double a417 = a416*a92;
    const double a418 = p[79]*(p[80]*p[80]);
    wk[214] = a418;
    const double a419 = 0.56882574370991079*a418;
    const double a420 = -a417 - a419;
    const double a421 = a89*a420 - a93*a188;
    pd[308] = a421;
    const double a422 = a420*a90 - a94*a188;
    pd[309] = a422;
    const double a423 = a420*a91 - a95*a188;
    pd[310] = a423;
    const double a424 = a293*a420;
    pd[328] = a424;
    const double a425 = a304*p[79];
    pd[32] = a89*(a424 + a425*p[73]) + a293*a421 + p[76]*(-a295 + a305*p[76]);
    const double a426 = a233*a420;
    pd[329] = a426;
    const double a427 = a184*a420;
    pd[330] = a427;
    const double a428 = a426 + a304*a133;
    const double a429 = -a235 + a305*p[77];
    pd[42] = a89*a428 + a293*a422 + a429*p[76];
    pd[77] = a233*a422 + a428*a90 + a429*p[77];
    const double a430 = a427 + a425*p[75];
    const double a431 = -a189 + a305*p[78];
    pd[52] = a89*a430 + a293*a423 + a431*p[76];
    pd[87] = a233*a423 + a430*a90 + a431*p[77];
    pd[112] = a184*a423 + a430*a91 + a431*p[78];
    const double a432 = a417 + a419;
    const double a433 = a432*p[76] - a188*a85;
    wk[215] = a433;
    const double a434 = a433*a35;
    wk[216] = a434;
    pd[148] = a434;
    const double a435 = a432*p[77] - a86*a188;
    wk[217] = a435;
    const double a436 = a435*a35;
    wk[218] = a436;
    pd[163] = a436;
    const double a437 = a432*p[78] - a87*a188;
    wk[219] = a437;
    const double a438 = a437*a35;
    wk[220] = a438;
    pd[178] = a438;
    const double a439 = a416*a102;
    const double a440 = 0.090766786886386966*a418;
    const double a441 = -a439 - a440;
    const double a442 = a89*a441 - a103*a188;
    pd[336] = a442;
    const double a443 = a441*a90 - a104*a188;
    pd[337] = a443;
    const double a444 = a441*a91 - a105*a188;
    pd[338] = a444;
    const double a445 = a293*a441;
    pd[346] = a445;
    const double a446 = a306*p[79];
    pd[33] = a89*(a445 + a446*p[73]) + a293*a442 + p[76]*(-a299 + a307*p[76]);
    const double a447 = a233*a441;
    pd[347] = a447;
    const double a448 = a184*a441;
    pd[348] = a448;
    const double a449 = a447 + a306*a133;
    const double a450 = -a239 + a307*p[77];
    pd[43] = a89*a449 + a293*a443 + a450*p[76];
    pd[78] = a233*a443 + a449*a90 + a450*p[77];
    const double a451 = a448 + a446*p[75];
    const double a452 = -a191 + a307*p[78];
    pd[53] = a89*a451 + a293*a444 + a452*p[76];
    pd[88] = a233*a444 + a451*a90 + a452*p[77];
    pd[113] = a184*a444 + a451*a91 + a452*p[78];
    const double a453 = a439 + a440;
    const double a454 = a453*p[76] - a99*a188;
    wk[221] = a454;
    const double a455 = a34*a454;
    wk[222] = a455;
    pd[149] = a455;
    const double a456 = a453*p[77] - a100*a188;
    wk[223] = a456;
    const double a457 = a34*a456;
    wk[224] = a457;
    pd[164] = a457;
    const double a458 = a453*p[78] - a101*a188;
    wk[225] = a458;
    const double a459 = a34*a458;
    wk[226] = a459;
    pd[179] = a459;
    const double a460 = a303*a31;
    wk[227] = a460;
    return 0;
}

/* part 3 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a19 = wk[4];
    const double a25 = wk[8];
    const double a31 = wk[12];
    const double a36 = wk[15];
    const double a37 = wk[16];
    const double a38 = wk[17];
    const double a39 = wk[18];
    const double a45 = wk[24];
    const double a46 = wk[25];
    const double a47 = wk[26];
    const double a52 = wk[31];
    const double a67 = wk[45];
    const double a68 = wk[46];
    const double a69 = wk[47];
    const double a74 = wk[52];
    const double a89 = wk[66];
    const double a90 = wk[67];
    const double a91 = wk[68];
    const double a96 = wk[73];
    const double a106 = wk[82];
    const double a116 = wk[89];
    const double a126 = wk[96];
    const double a134 = wk[102];
    const double a137 = wk[105];
    const double a138 = wk[106];
    const double a139 = wk[107];
    const double a140 = wk[108];
    const double a141 = wk[109];
    const double a142 = wk[110];
    const double a149 = wk[111];
    const double a150 = wk[112];
    const double a153 = wk[113];
    const double a154 = wk[114];
    const double a159 = wk[117];
    const double a166 = wk[118];
    const double a167 = wk[119];
    const double a170 = wk[120];
    const double a171 = wk[121];
    const double a176 = wk[124];
    const double a183 = wk[125];
    const double a184 = wk[126];
    const double a187 = wk[127];
    const double a188 = wk[128];
    const double a193 = wk[131];
    const double a200 = wk[132];
    const double a201 = wk[133];
    const double a205 = wk[136];
    const double a209 = wk[139];
    const double a216 = wk[142];
    const double a217 = wk[143];
    const double a221 = wk[144];
    const double a225 = wk[145];
    const double a232 = wk[146];
    const double a233 = wk[147];
    const double a237 = wk[148];
    const double a241 = wk[149];
    const double a250 = wk[150];
    const double a251 = wk[151];
    const double a255 = wk[152];
    const double a259 = wk[153];
    const double a260 = wk[154];
    const double a271 = wk[155];
    const double a272 = wk[156];
    const double a276 = wk[157];
    const double a280 = wk[158];
    const double a281 = wk[159];
    const double a292 = wk[160];
    const double a293 = wk[161];
    const double a297 = wk[162];
    const double a301 = wk[163];
    const double a303 = wk[164];
    const double a308 = wk[165];
    const double a309 = wk[166];
    const double a310 = wk[167];
    const double a311 = wk[168];
    const double a312 = wk[169];
    const double a313 = wk[170];
    const double a314 = wk[171];
    const double a315 = wk[172];
    const double a316 = wk[173];
    const double a317 = wk[174];
    const double a318 = wk[175];
    const double a319 = wk[176];
    const double a320 = wk[177];
    const double a321 = wk[178];
    const double a322 = wk[179];
    const double a323 = wk[180];
    const double a324 = wk[181];
    const double a325 = wk[182];
    const double a326 = wk[183];
    const double a327 = wk[184];
    const double a328 = wk[185];
    const double a330 = wk[186];
    const double a345 = wk[187];
    const double a346 = wk[188];
    const double a347 = wk[189];
    const double a348 = wk[190];
    const double a349 = wk[191];
    const double a350 = wk[192];
    const double a366 = wk[193];
    const double a367 = wk[194];
    const double a368 = wk[195];
    const double a369 = wk[196];
    const double a370 = wk[197];
    const double a371 = wk[198];
    const double a372 = wk[199];
    const double a374 = wk[200];
    const double a389 = wk[201];
    const double a390 = wk[202];
    const double a391 = wk[203];
    const double a392 = wk[204];
    const double a393 = wk[205];
    const double a394 = wk[206];
    const double a410 = wk[207];
    const double a411 = wk[208];
    const double a412 = wk[209];
    const double a413 = wk[210];
    const double a414 = wk[211];
    const double a415 = wk[212];
    const double a416 = wk[213];
    const double a418 = wk[214];
    const double a433 = wk[215];
    const double a434 = wk[216];
    const double a435 = wk[217];
    const double a436 = wk[218];
    const double a437 = wk[219];
    const double a438 = wk[220];
    const double a454 = wk[221];
    const double a455 = wk[222];
    const double a456 = wk[223];
    const double a457 = wk[224];
    const double a458 = wk[225];
    const double a459 = wk[226];
    const double a460 = wk[227];
    const double a461 = a460*p[77];
    const double a462 = a126*a188;
    const double a463 = a232*a462;
    const double a464 = a461 - a463;
    const double a465 = a106*a154;
    const double a466 = a19*a328;
    const double a467 = 0.5*a330;
    const double a468 = -a466 - a467;
    const double a469 = a465*p[50] + a468*p[53];
    const double a470 = a116*a171;
    const double a471 = a25*a372;
    const double a472 = 0.5*a374;
    const double a473 = -a471 - a472;
    const double a474 = a470*p[62] + a473*p[65];
    const double a475 = a416*a31;
    const double a476 = 0.5*a418;
    const double a477 = -a475 - a476;
    const double a478 = a477*p[77] + a134*a188;
    const double a479 = a19*a260;
    const double a480 = a479*p[53];
    const double a481 = a465*a200;
    const double a482 = a480 - a481;
    const double a483 = a466 + a467;
    const double a484 = a260*a106;
    const double a485 = a201*a483 - a484*p[50];
    const double a486 = a471 + a472;
    const double a487 = a281*a116;
    const double a488 = a217*a486 - a487*p[62];
    const double a489 = a475 + a476;
    const double a490 = a233*a489 - a303*a134;
    const double a491 = a281*a25;
    const double a492 = a491*p[65];
    const double a493 = a470*a216;
    const double a494 = a492 - a493;
    pd[54] = -p[3] + a89*a464 + a251*a469 + a272*a474 + a293*a478 + a45*a482 + a485*p[52] + a488*p[64] + a490*p[76] + a494*a67 - a241*a454 - a345*a205 - a366*a209 - a389*a221 - a410*a225 - a433*a237;
    pd[96] = a201*a469 + a217*a474 + a233*a478 + a46*a482 + a485*p[53] + a488*p[65] + a490*p[77] + a464*a90 + a494*a68 - a241*a456 - a347*a205 - a368*a209 - a391*a221 - a412*a225 - a435*a237;
    pd[121] = p[1] + a150*a469 + a167*a474 + a184*a478 + a47*a482 + a485*p[54] + a488*p[66] + a490*p[78] + a464*a91 + a494*a69 - a241*a458 - a349*a205 - a370*a209 - a393*a221 - a414*a225 - a437*a237;
    const double a495 = a460*p[78];
    const double a496 = a183*a462;
    const double a497 = a495 - a496;
    const double a498 = a465*p[51] + a468*p[54];
    const double a499 = a470*p[63] + a473*p[66];
    const double a500 = a462*p[75] + a477*p[78];
    const double a501 = a479*p[54];
    const double a502 = a465*a149;
    const double a503 = a501 - a502;
    const double a504 = a303*a126;
    const double a505 = a184*a489 - a504*p[75];
    const double a506 = a150*a483 - a484*p[51];
    const double a507 = a167*a486 - a487*p[63];
    const double a508 = a491*p[66];
    const double a509 = a470*a166;
    const double a510 = a508 - a509;
    pd[61] = p[2] + a89*a497 + a251*a498 + a272*a499 + a293*a500 + a45*a503 + a505*p[76] + a506*p[52] + a507*p[64] + a510*a67 - a193*a454 - a345*a153 - a366*a159 - a389*a170 - a410*a176 - a433*a187;
    pd[97] = -p[1] + a201*a498 + a217*a499 + a233*a500 + a46*a503 + a505*p[77] + a506*p[53] + a507*p[65] + a510*a68 + a497*a90 - a193*a456 - a347*a153 - a368*a159 - a391*a170 - a412*a176 - a435*a187;
    pd[128] = a150*a498 + a167*a499 + a184*a500 + a47*a503 + a505*p[78] + a506*p[54] + a507*p[66] + a510*a69 + a497*a91 - a193*a458 - a349*a153 - a370*a159 - a393*a170 - a414*a176 - a437*a187;
    const double a511 = a465*p[49] + a468*p[52];
    const double a512 = a251*a483 - a484*p[49];
    const double a513 = a470*p[61] + a473*p[64];
    const double a514 = a272*a486 - a487*p[61];
    const double a515 = a462*p[73] + a477*p[76];
    const double a516 = a293*a489 - a504*p[73];
    const double a517 = a460*p[76];
    const double a518 = a292*a462;
    const double a519 = a517 - a518;
    const double a520 = a491*p[64];
    const double a521 = a470*a271;
    const double a522 = a520 - a521;
    const double a523 = a479*p[52];
    const double a524 = a465*a250;
    const double a525 = a523 - a524;
    pd[89] = p[3] + a201*a511 + a512*p[53] + a217*a513 + a514*p[65] + a233*a515 + a516*p[77] + a519*a90 + a522*a68 + a525*a46 - a301*a456 - a347*a255 - a368*a259 - a391*a276 - a412*a280 - a435*a297;
    pd[114] = -p[2] + a150*a511 + a512*p[54] + a167*a513 + a514*p[66] + a184*a515 + a516*p[78] + a519*a91 + a522*a69 + a47*a525 - a301*a458 - a349*a255 - a370*a259 - a393*a276 - a414*a280 - a437*a297;
    const double a526 = a89*a519 + a251*a511 + a512*p[52] + a272*a513 + a514*p[64] + a293*a515 + a516*p[76] + a522*a67 + a525*a45 - a301*a454 - a345*a255 - a366*a259 - a389*a276 - a410*a280 - a433*a297;
    pd[68] = a526;
    const double a527 = a31*(a303*a303);
    const double a528 = a31*(a188*a188);
    const double a529 = a527 + a528;
    const double a530 = -a303*a475 - a303*a476;
    const double a531 = -a475*a188 - a476*a188;
    const double a532 = a19*(a154*a154);
    const double a533 = a19*(a328*a328) + 1.0*a328*a330 + 0.33333333333333331*a52*p[55];
    const double a534 = a532 + a533;
    const double a535 = -a260*a466 - a260*a467;
    const double a536 = a25*(a171*a171);
    const double a537 = a25*(a372*a372) + 1.0*a372*a374 + 0.33333333333333331*a74*p[67];
    const double a538 = a536 + a537;
    const double a539 = -a281*a471 - a281*a472;
    const double a540 = a31*(a416*a416) + 1.0*a416*a418 + 0.33333333333333331*a96*p[79];
    const double a541 = a528 + a540;
    const double a542 = a19*(a260*a260);
    const double a543 = a542 + a532;
    const double a544 = -a466*a154 - a467*a154;
    const double a545 = (p[13]*p[13]);
    const double a546 = (p[25]*p[25]);
    const double a547 = (p[37]*p[37]);
    const double a548 = a25*(a281*a281);
    const double a549 = a536 + a548;
    const double a550 = -a471*a171 - a472*a171;
    const double a551 = a542 + a533;
    const double a552 = a537 + a548;
    const double a553 = a527 + a540;
    pd[18] = p[4] + a89*(a89*a529 + a293*a530 + a531*p[76]) + a251*(a251*a534 + a45*a535 - a154*a523) + a272*(a272*a538 + a539*a67 - a520*a171) + a293*(a89*a530 + a293*a541 - a517*a188) + a45*(a251*a535 + a45*a543 + a544*p[52]) + a545*p[19] + a545*p[17] + a546*p[31] + a546*p[29] + a547*p[43] + a547*p[41] + a67*(a272*a539 + a549*a67 + a550*p[64]) + p[52]*(a45*a544 + a551*p[52] - a260*a524) + p[64]*(a550*a67 + a552*p[64] - a281*a521) + p[76]*(a89*a531 + a553*p[76] - a303*a518) - a310*a311 - a455*a454 - a37*a36 - a314*a315 - a345*a346 - a366*a367 - a389*a390 - a410*a411 - a433*a434;
    const double a554 = a233*a530 + a529*a90 + a531*p[77];
    const double a555 = a201*a534 + a46*a535 - a154*a480;
    const double a556 = a217*a538 + a539*a68 - a492*a171;
    const double a557 = a233*a541 + a530*a90 - a461*a188;
    const double a558 = a201*a535 + a46*a543 + a544*p[53];
    const double a559 = a217*a539 + a549*a68 + a550*p[65];
    const double a560 = a531*a90 + a553*p[77] - a303*a463;
    const double a561 = a550*a68 + a552*p[65] - a281*a493;
    const double a562 = a46*a544 + a551*p[53] - a260*a481;
    pd[34] = p[5] + a309*p[14] + a89*a554 + a251*a555 + a272*a556 + a293*a557 + a316*p[13] + a45*a558 + a559*a67 + a560*p[76] + a561*p[64] + a562*p[52] + a320*p[25] + a321*p[25] + a312*p[38] + a313*p[38] - a310*a319 - a457*a454 - a323*a36 - a314*a139 - a345*a348 - a366*a369 - a389*a392 - a410*a413 - a433*a436;
    const double a563 = (p[26]*p[26]);
    const double a564 = (p[14]*p[14]);
    const double a565 = (p[38]*p[38]);
    pd[69] = p[7] + a201*a555 + a217*a556 + a233*a557 + a46*a558 + a554*a90 + a559*a68 + a560*p[77] + a561*p[65] + a562*p[53] + a563*p[31] + a563*p[29] + a564*p[19] + a564*p[17] + a565*p[43] + a565*p[41] - a322*a323 - a457*a456 - a138*a139 - a318*a319 - a347*a348 - a368*a369 - a391*a392 - a412*a413 - a435*a436;
    const double a566 = a184*a530 + a529*a91 + a531*p[78];
    const double a567 = a150*a534 + a47*a535 - a154*a501;
    const double a568 = a167*a538 + a539*a69 - a508*a171;
    const double a569 = a184*a541 + a530*a91 - a495*a188;
    const double a570 = a150*a535 + a47*a543 + a544*p[54];
    const double a571 = a47*a544 + a551*p[54] - a260*a502;
    const double a572 = a550*a69 + a552*p[66] - a281*a509;
    const double a573 = a531*a91 + a553*p[78] - a303*a496;
    const double a574 = a167*a539 + a549*a69 + a550*p[66];
    pd[44] = p[6] + a308*p[15] + a309*p[15] + a89*a566 + a251*a567 + a272*a568 + a293*a569 + a45*a570 + a571*p[52] + a572*p[64] + a573*p[76] + a574*a67 + a324*p[25] + a325*p[25] + a312*p[39] + a313*p[39] - a310*a39 - a459*a454 - a327*a36 - a314*a142 - a345*a350 - a366*a371 - a389*a394 - a410*a415 - a433*a438;
    pd[79] = p[8] + a137*p[39] + a140*p[38] + a201*a567 + a217*a568 + a233*a569 + a46*a570 + a316*p[15] + a317*p[15] + a566*a90 + a571*p[53] + a572*p[65] + a573*p[77] + a574*a68 + a324*p[26] + a325*p[26] - a322*a327 - a459*a456 - a138*a142 - a318*a39 - a347*a350 - a368*a371 - a391*a394 - a412*a415 - a435*a438;
    const double a575 = (p[15]*p[15]);
    const double a576 = (p[39]*p[39]);
    const double a577 = (p[27]*p[27]);
    pd[104] = p[9] + a150*a567 + a167*a568 + a184*a569 + a47*a570 + a566*a91 + a571*p[54] + a572*p[66] + a573*p[78] + a574*a69 + a575*p[19] + a575*p[17] + a576*p[43] + a576*p[41] + a577*p[31] + a577*p[29] - a459*a458 - a326*a327 - a141*a142 - a349*a350 - a38*a39 - a370*a371 - a393*a394 - a414*a415 - a437*a438;
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_cmg_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[228];
    if (smallsat_cmg_prepare_0_(p, pd, wk)) return 2;
    if (smallsat_cmg_prepare_1_(p, pd, wk)) return 2;
    if (smallsat_cmg_prepare_2_(p, pd, wk)) return 2;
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
    const double t9 = pd[1]*t0;
    const double t10 = pd[0]*t1;
    const double t11 = t9 + t10;
    const double t12 = pd[3]*t3;
    const double t13 = pd[2]*t4;
    const double t14 = t12 + t13;
    const double t15 = pd[5]*t6;
    const double t16 = pd[4]*t7;
    const double t17 = t15 + t16;
    const double t18 = (x[18]*x[18]) + (x[19]*x[19]);
    const double t19 = (x[20]*x[20]) + (x[21]*x[21]);
    const double t20 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t21 = pd[18] + pd[19]*(t2*t2) + pd[20]*(t5*t5) + pd[21]*(t8*t8) + pd[22]*(t11*t11) + pd[23]*(t14*t14) + pd[24]*(t17*t17) + pd[25]*t18 + pd[26]*x[18] + pd[27]*x[19] + pd[28]*t19 + pd[29]*x[20] + pd[30]*x[21] + pd[31]*t20 + pd[32]*x[22] + pd[33]*x[23];
    if (!(t21 > 0.0) || !isfinite(t21)) return 2;
    const double t22 = pd[6]*t0 - pd[7]*t1;
    const double t23 = pd[8]*t3 - pd[9]*t4;
    const double t24 = pd[10]*t6 - pd[11]*t7;
    const double t25 = pd[7]*t0;
    const double t26 = pd[6]*t1;
    const double t27 = t25 + t26;
    const double t28 = pd[9]*t3;
    const double t29 = pd[8]*t4;
    const double t30 = t28 + t29;
    const double t31 = pd[11]*t6;
    const double t32 = pd[10]*t7;
    const double t33 = t31 + t32;
    const double t34 = pd[21]*t24;
    const double t35 = pd[22]*t27;
    const double t36 = pd[24]*t33;
    const double t37 = pd[19]*t22;
    const double t38 = pd[23]*t14;
    const double t39 = pd[20]*t23;
    const double t40 = pd[34] + pd[35]*t18 + pd[36]*x[18] + pd[37]*x[19] + pd[38]*t19 + pd[39]*x[20] + pd[40]*x[21] + pd[41]*t20 + pd[42]*x[22] + pd[43]*x[23] + t8*t34 + t11*t35 + t17*t36 + t2*t37 + t30*t38 + t39*t5;
    const double t41 = 1.0/t21;
    const double t42 = t40*t41;
    const double t43 = pd[69] + pd[19]*(t22*t22) + pd[20]*(t23*t23) + pd[21]*(t24*t24) + pd[22]*(t27*t27) + pd[23]*(t30*t30) + pd[24]*(t33*t33) + pd[70]*t18 + pd[71]*x[18] + pd[72]*x[19] + pd[73]*t19 + pd[74]*x[20] + pd[75]*x[21] + pd[76]*t20 + pd[77]*x[22] + pd[78]*x[23] - t40*t42;
    if (!(t43 > 0.0) || !isfinite(t43)) return 2;
    const double t44 = pd[12]*t0 - pd[13]*t1;
    const double t45 = pd[14]*t3 - pd[15]*t4;
    const double t46 = pd[16]*t6 - pd[17]*t7;
    const double t47 = pd[13]*t0;
    const double t48 = pd[12]*t1;
    const double t49 = t47 + t48;
    const double t50 = pd[15]*t3;
    const double t51 = pd[14]*t4;
    const double t52 = t50 + t51;
    const double t53 = pd[17]*t6;
    const double t54 = pd[16]*t7;
    const double t55 = t53 + t54;
    const double t56 = pd[44] + pd[45]*t18 + pd[46]*x[18] + pd[47]*x[19] + pd[48]*t19 + pd[49]*x[20] + pd[50]*x[21] + pd[51]*t20 + pd[52]*x[22] + pd[53]*x[23] + t38*t52 + pd[19]*t2*t44 + pd[20]*t45*t5 + pd[21]*t8*t46 + pd[22]*t11*t49 + pd[24]*t17*t55;
    const double t57 = t56*t41;
    const double t58 = pd[79] + pd[80]*t18 + pd[81]*x[18] + pd[82]*x[19] + pd[83]*t19 + pd[84]*x[20] + pd[85]*x[21] + pd[86]*t20 + pd[87]*x[22] + pd[88]*x[23] + t35*t49 + t36*t55 + t37*t44 + t34*t46 + t39*t45 - t40*t57 + pd[23]*t30*t52;
    const double t59 = 1.0/t43;
    const double t60 = t58*t59;
    const double t61 = pd[104] + pd[105]*t18 + pd[106]*x[18] + pd[107]*x[19] + pd[108]*t19 + pd[109]*x[20] + pd[110]*x[21] + pd[111]*t20 + pd[112]*x[22] + pd[113]*x[23] + pd[19]*(t44*t44) + pd[20]*(t45*t45) + pd[21]*(t46*t46) + pd[22]*(t49*t49) + pd[23]*(t52*t52) + pd[24]*(t55*t55) - t58*t60 - t56*t57;
    if (!(t61 > 0.0) || !isfinite(t61)) return 2;
    const double t62 = pd[68]*t41;
    const double t63 = pd[89] + pd[90]*x[18] + pd[91]*x[19] + pd[92]*x[20] + pd[93]*x[21] + pd[94]*x[22] + pd[95]*x[23] - t40*t62;
    const double t64 = t63*t59;
    const double t65 = pd[114] + pd[115]*x[18] + pd[116]*x[19] + pd[117]*x[20] + pd[118]*x[21] + pd[119]*x[22] + pd[120]*x[23] - t58*t64 - t56*t62;
    const double t66 = 1.0/t61;
    const double t67 = t65*t66;
    const double t68 = pd[129] - pd[68]*t62 - t63*t64 - t65*t67;
    if (!(t68 > 0.0) || !isfinite(t68)) return 2;
    const double t69 = pd[54] + pd[55]*x[18] + pd[56]*x[19] + pd[57]*x[20] + pd[58]*x[21] + pd[59]*x[22] + pd[60]*x[23];
    const double t70 = t69*t41;
    const double t71 = pd[96] - t40*t70;
    const double t72 = t71*t59;
    const double t73 = pd[121] + pd[122]*x[18] + pd[123]*x[19] + pd[124]*x[20] + pd[125]*x[21] + pd[126]*x[22] + pd[127]*x[23] - t58*t72 - t56*t70;
    const double t74 = t73*t66;
    const double t75 = pd[130] - pd[68]*t70 - t63*t72 - t65*t74;
    const double t76 = 1.0/t68;
    const double t77 = t75*t76;
    const double t78 = pd[132] - t71*t72 - t73*t74 - t69*t70 - t75*t77;
    if (!(t78 > 0.0) || !isfinite(t78)) return 2;
    const double t79 = pd[61] + pd[62]*x[18] + pd[63]*x[19] + pd[64]*x[20] + pd[65]*x[21] + pd[66]*x[22] + pd[67]*x[23];
    const double t80 = t79*t41;
    const double t81 = pd[97] + pd[100]*x[20] + pd[101]*x[21] + pd[102]*x[22] + pd[103]*x[23] + pd[98]*x[18] + pd[99]*x[19] - t40*t80;
    const double t82 = t81*t59;
    const double t83 = pd[128] - t80*t56 - t58*t82;
    const double t84 = t83*t66;
    const double t85 = pd[131] - pd[68]*t80 - t63*t82 - t65*t84;
    const double t86 = t85*t76;
    const double t87 = pd[133] - t80*t69 - t71*t82 - t73*t84 - t75*t86;
    const double t88 = 1.0/t78;
    const double t89 = t87*t88;
    const double t90 = pd[134] - t80*t79 - t81*t82 - t83*t84 - t85*t86 - t87*t89;
    if (!(t90 > 0.0) || !isfinite(t90)) return 2;
    const double t91 = x[0] + pd[136]*t1 + pd[138]*t4 + pd[140]*t7 - pd[135]*t0 - pd[137]*t3 - pd[139]*t6 - pd[141]*x[6] - pd[142]*x[7] - pd[143]*x[8] - pd[144]*x[12] - pd[145]*x[13] - pd[146]*x[14] - pd[147]*x[15] - pd[148]*x[16] - pd[149]*x[17];
    const double t92 = x[1] + pd[151]*t1 + pd[153]*t4 + pd[155]*t7 - pd[150]*t0 - pd[152]*t3 - pd[154]*t6 - pd[156]*x[6] - pd[157]*x[7] - pd[158]*x[8] - pd[159]*x[12] - pd[160]*x[13] - pd[161]*x[14] - pd[162]*x[15] - pd[163]*x[16] - pd[164]*x[17] - t91*t42;
    const double t93 = x[2] + pd[166]*t1 + pd[168]*t4 + pd[170]*t7 - pd[165]*t0 - pd[167]*t3 - pd[169]*t6 - pd[171]*x[6] - pd[172]*x[7] - pd[173]*x[8] - pd[174]*x[12] - pd[175]*x[13] - pd[176]*x[14] - pd[177]*x[15] - pd[178]*x[16] - pd[179]*x[17] - t60*t92 - t91*t57;
    const double t94 = x[3] - pd[180]*x[12] - pd[181]*x[13] - pd[182]*x[14] - pd[183]*x[15] - pd[184]*x[16] - pd[185]*x[17] - t64*t92 - t67*t93 - t91*t62;
    const double t95 = x[4] - pd[186]*x[12] - pd[187]*x[13] - pd[188]*x[14] - pd[189]*x[15] - pd[190]*x[16] - pd[191]*x[17] - t72*t92 - t74*t93 - t77*t94 - t91*t70;
    const double t96 = 1.0/t90;
    const double t97 = x[5] - pd[192]*x[12] - pd[193]*x[13] - pd[194]*x[14] - pd[195]*x[15] - pd[196]*x[16] - pd[197]*x[17] - t80*t91 - t82*t92 - t84*t93 - t86*t94 - t89*t95;
    const double t98 = t96*t97;
    const double t99 = t88*t95 - t89*t98;
    const double t100 = t76*t94 - t77*t99 - t86*t98;
    const double t101 = t66*t93 - t67*t100 - t74*t99 - t84*t98;
    const double t102 = t59*t92 - t60*t101 - t64*t100 - t72*t99 - t82*t98;
    const double o0 = u[0] + x[1]*t101 + x[4]*t98 - x[2]*t102 - x[5]*t99;
    const double t103 = t91*t41 - t80*t98 - t42*t102 - t57*t101 - t62*t100 - t70*t99;
    const double o1 = u[1] + x[2]*t103 + x[5]*t100 - x[0]*t101 - x[3]*t98;
    const double o2 = u[2] + x[0]*t102 + x[3]*t99 - x[1]*t103 - x[4]*t100;
    const double o3 = u[3] + t101*x[4] - t102*x[5];
    const double o4 = u[4] + t103*x[5] - t101*x[3];
    const double o5 = u[5] + t102*x[3] - t103*x[4];
    const double t104 = t2*t103 + t22*t102 + t44*t101;
    const double t105 = -t103*(t9 + t10) - t102*(t25 + t26) - t101*(t47 + t48);
    const double o6 = u[6] + pd[208]*t104*t105 + pd[209]*t105*(pd[207] + t104) + pd[22]*t104*(t11*t103 + t27*t102 + t49*t101);
    const double t106 = t23*t102 + t45*t101 + t5*t103;
    const double t107 = -t103*(t12 + t13) - t102*(t28 + t29) - t101*(t50 + t51);
    const double o7 = u[7] + pd[211]*t106*t107 + pd[212]*t107*(pd[210] + t106) + pd[23]*t106*(t14*t103 + t30*t102 + t52*t101);
    const double t108 = t8*t103 + t24*t102 + t46*t101;
    const double t109 = -t103*(t15 + t16) - t102*(t31 + t32) - t101*(t53 + t54);
    const double o8 = u[8] + pd[214]*t108*t109 + pd[215]*t109*(pd[213] + t108) + pd[24]*t108*(t17*t103 + t33*t102 + t55*t101);
    const double t110 = pd[206]*x[6] - pd[141]*t103 - pd[156]*t102 - pd[171]*t101;
    const double o9 = t110;
    const double t111 = pd[205]*x[7] - pd[142]*t103 - pd[157]*t102 - pd[172]*t101;
    const double o10 = t111;
    const double t112 = pd[204]*x[8] - pd[143]*t103 - pd[158]*t102 - pd[173]*t101;
    const double o11 = t112;
    const double t113 = pd[224]*t103 + pd[225]*t102 + pd[226]*t101;
    const double t114 = pd[223] + pd[222]*x[18];
    const double t115 = pd[233]*t103 + pd[234]*t102 + pd[235]*t101;
    const double t116 = pd[219]*t103 + pd[220]*t102 + pd[221]*t101;
    const double t117 = t115*(pd[224]*t100 + pd[225]*t99 + pd[226]*t98) - t113*(pd[233]*t100 + pd[234]*t99 + pd[235]*t98);
    const double o12 = (1.0/2.0)*(t113*(t113*t114 - pd[227]*t100 - pd[228]*t99 - pd[229]*t98 - pd[230]*t103 - pd[231]*t102 - pd[232]*t101) + t115*(pd[236]*t103 + pd[237]*t102 + pd[238]*t101 + pd[239]*t100 + pd[240]*t99 + pd[241]*t98 + t115*t114) + t116*(pd[216]*t103 + pd[217]*t102 + pd[218]*t101)) + pd[243]*t117 - pd[242]*x[18];
    const double t118 = pd[247] + pd[222]*x[19];
    const double o13 = (1.0/2.0)*(t113*(t113*t118 - pd[248]*t100 - pd[249]*t99 - pd[250]*t98 - pd[251]*t103 - pd[252]*t102 - pd[253]*t101) + t115*(pd[254]*t103 + pd[255]*t102 + pd[256]*t101 + pd[257]*t100 + pd[258]*t99 + pd[259]*t98 + t115*t118) + t116*(pd[244]*t103 + pd[245]*t102 + pd[246]*t101)) + pd[261]*t117 - pd[260]*x[19];
    const double t119 = pd[270]*t103 + pd[271]*t102 + pd[272]*t101;
    const double t120 = pd[269] + pd[268]*x[20];
    const double t121 = pd[279]*t103 + pd[280]*t102 + pd[281]*t101;
    const double t122 = pd[265]*t103 + pd[266]*t102 + pd[267]*t101;
    const double t123 = t121*(pd[270]*t100 + pd[271]*t99 + pd[272]*t98) - t119*(pd[279]*t100 + pd[280]*t99 + pd[281]*t98);
    const double o14 = (1.0/2.0)*(t119*(t119*t120 - pd[273]*t100 - pd[274]*t99 - pd[275]*t98 - pd[276]*t103 - pd[277]*t102 - pd[278]*t101) + t121*(pd[282]*t103 + pd[283]*t102 + pd[284]*t101 + pd[285]*t100 + pd[286]*t99 + pd[287]*t98 + t121*t120) + t122*(pd[262]*t103 + pd[263]*t102 + pd[264]*t101)) + pd[289]*t123 - pd[288]*x[20];
    const double t124 = pd[293] + pd[268]*x[21];
    const double o15 = (1.0/2.0)*(t119*(t119*t124 - pd[294]*t100 - pd[295]*t99 - pd[296]*t98 - pd[297]*t103 - pd[298]*t102 - pd[299]*t101) + t121*(pd[300]*t103 + pd[301]*t102 + pd[302]*t101 + pd[303]*t100 + pd[304]*t99 + pd[305]*t98 + t121*t124) + t122*(pd[290]*t103 + pd[291]*t102 + pd[292]*t101)) + pd[307]*t123 - pd[306]*x[21];
    const double t125 = pd[316]*t103 + pd[317]*t102 + pd[318]*t101;
    const double t126 = pd[315] + pd[314]*x[22];
    const double t127 = pd[325]*t103 + pd[326]*t102 + pd[327]*t101;
    const double t128 = pd[311]*t103 + pd[312]*t102 + pd[313]*t101;
    const double t129 = t127*(pd[316]*t100 + pd[317]*t99 + pd[318]*t98) - t125*(pd[325]*t100 + pd[326]*t99 + pd[327]*t98);
    const double o16 = (1.0/2.0)*(t125*(t125*t126 - pd[319]*t100 - pd[320]*t99 - pd[321]*t98 - pd[322]*t103 - pd[323]*t102 - pd[324]*t101) + t127*(pd[328]*t103 + pd[329]*t102 + pd[330]*t101 + pd[331]*t100 + pd[332]*t99 + pd[333]*t98 + t127*t126) + t128*(pd[308]*t103 + pd[309]*t102 + pd[310]*t101)) + pd[335]*t129 - pd[334]*x[22];
    const double t130 = pd[339] + pd[314]*x[23];
    const double o17 = (1.0/2.0)*(t125*(t125*t130 - pd[340]*t100 - pd[341]*t99 - pd[342]*t98 - pd[343]*t103 - pd[344]*t102 - pd[345]*t101) + t127*(pd[346]*t103 + pd[347]*t102 + pd[348]*t101 + pd[349]*t100 + pd[350]*t99 + pd[351]*t98 + t127*t130) + t128*(pd[336]*t103 + pd[337]*t102 + pd[338]*t101)) + pd[353]*t129 - pd[352]*x[23];
    const double t131 = pd[203]*x[12] - pd[144]*t103 - pd[159]*t102 - pd[174]*t101 - pd[180]*t100 - pd[186]*t99 - pd[192]*t98;
    const double o18 = t131;
    const double t132 = pd[202]*x[13] - pd[145]*t103 - pd[160]*t102 - pd[175]*t101 - pd[181]*t100 - pd[187]*t99 - pd[193]*t98;
    const double o19 = t132;
    const double t133 = pd[201]*x[14] - pd[146]*t103 - pd[161]*t102 - pd[176]*t101 - pd[182]*t100 - pd[188]*t99 - pd[194]*t98;
    const double o20 = t133;
    const double t134 = pd[200]*x[15] - pd[147]*t103 - pd[162]*t102 - pd[177]*t101 - pd[183]*t100 - pd[189]*t99 - pd[195]*t98;
    const double o21 = t134;
    const double t135 = pd[199]*x[16] - pd[148]*t103 - pd[163]*t102 - pd[178]*t101 - pd[184]*t100 - pd[190]*t99 - pd[196]*t98;
    const double o22 = t135;
    const double t136 = pd[198]*x[17] - pd[149]*t103 - pd[164]*t102 - pd[179]*t101 - pd[185]*t100 - pd[191]*t99 - pd[197]*t98;
    const double o23 = t136;
    const double o24 = (1.0/2.0)*(-t103*x[25] - t102*x[26] - t101*x[27]);
    const double o25 = (1.0/2.0)*(t103*x[24] + t101*x[26] - t102*x[27]);
    const double o26 = (1.0/2.0)*(t103*x[27] + t102*x[24] - t101*x[25]);
    const double o27 = (1.0/2.0)*(t102*x[25] + t101*x[24] - t103*x[26]);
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
    const double t22 = pd[22]*t19;
    const double t23 = pd[24]*t21;
    const double t24 = pd[19]*t2;
    const double t25 = pd[21]*t8;
    const double t26 = pd[20]*t5;
    const double t27 = pd[34] + pd[35]*t12 + pd[36]*x[18] + pd[37]*x[19] + pd[38]*t13 + pd[39]*x[20] + pd[40]*x[21] + pd[41]*t14 + pd[42]*x[22] + pd[43]*x[23] + t9*t22 + t11*t23 + t16*t24 + t18*t25 + t17*t26 + pd[23]*t10*t20;
    const double t28 = 1.0/t15;
    const double t29 = t27*t28;
    const double t30 = pd[69] + pd[19]*(t16*t16) + pd[20]*(t17*t17) + pd[21]*(t18*t18) + pd[22]*(t19*t19) + pd[23]*(t20*t20) + pd[24]*(t21*t21) + pd[70]*t12 + pd[71]*x[18] + pd[72]*x[19] + pd[73]*t13 + pd[74]*x[20] + pd[75]*x[21] + pd[76]*t14 + pd[77]*x[22] + pd[78]*x[23] - t27*t29;
    if (!(t30 > 0.0) || !isfinite(t30)) return 2;
    const double t31 = pd[12]*t0 - pd[13]*t1;
    const double t32 = pd[14]*t3 - pd[15]*t4;
    const double t33 = pd[16]*t6 - pd[17]*t7;
    const double t34 = pd[12]*t1 + pd[13]*t0;
    const double t35 = pd[14]*t4 + pd[15]*t3;
    const double t36 = pd[16]*t7 + pd[17]*t6;
    const double t37 = pd[23]*t35;
    const double t38 = pd[44] + pd[45]*t12 + pd[46]*x[18] + pd[47]*x[19] + pd[48]*t13 + pd[49]*x[20] + pd[50]*x[21] + pd[51]*t14 + pd[52]*x[22] + pd[53]*x[23] + t10*t37 + t24*t31 + t25*t33 + t26*t32 + pd[22]*t9*t34 + pd[24]*t11*t36;
    const double t39 = t38*t28;
    const double t40 = pd[79] + pd[80]*t12 + pd[81]*x[18] + pd[82]*x[19] + pd[83]*t13 + pd[84]*x[20] + pd[85]*x[21] + pd[86]*t14 + pd[87]*x[22] + pd[88]*x[23] + t22*t34 + t23*t36 + t20*t37 - t27*t39 + pd[19]*t16*t31 + pd[20]*t17*t32 + pd[21]*t18*t33;
    const double t41 = 1.0/t30;
    const double t42 = t40*t41;
    const double t43 = pd[104] + pd[105]*t12 + pd[106]*x[18] + pd[107]*x[19] + pd[108]*t13 + pd[109]*x[20] + pd[110]*x[21] + pd[111]*t14 + pd[112]*x[22] + pd[113]*x[23] + pd[19]*(t31*t31) + pd[20]*(t32*t32) + pd[21]*(t33*t33) + pd[22]*(t34*t34) + pd[23]*(t35*t35) + pd[24]*(t36*t36) - t40*t42 - t38*t39;
    if (!(t43 > 0.0) || !isfinite(t43)) return 2;
    const double t44 = pd[68]*t28;
    const double t45 = pd[89] + pd[90]*x[18] + pd[91]*x[19] + pd[92]*x[20] + pd[93]*x[21] + pd[94]*x[22] + pd[95]*x[23] - t27*t44;
    const double t46 = t45*t41;
    const double t47 = pd[114] + pd[115]*x[18] + pd[116]*x[19] + pd[117]*x[20] + pd[118]*x[21] + pd[119]*x[22] + pd[120]*x[23] - t40*t46 - t38*t44;
    const double t48 = 1.0/t43;
    const double t49 = t47*t48;
    const double t50 = pd[129] - pd[68]*t44 - t45*t46 - t47*t49;
    if (!(t50 > 0.0) || !isfinite(t50)) return 2;
    const double t51 = pd[54] + pd[55]*x[18] + pd[56]*x[19] + pd[57]*x[20] + pd[58]*x[21] + pd[59]*x[22] + pd[60]*x[23];
    const double t52 = t51*t28;
    const double t53 = pd[96] - t27*t52;
    const double t54 = t53*t41;
    const double t55 = pd[121] + pd[122]*x[18] + pd[123]*x[19] + pd[124]*x[20] + pd[125]*x[21] + pd[126]*x[22] + pd[127]*x[23] - t40*t54 - t38*t52;
    const double t56 = t55*t48;
    const double t57 = pd[130] - pd[68]*t52 - t45*t54 - t47*t56;
    const double t58 = 1.0/t50;
    const double t59 = t57*t58;
    const double t60 = pd[132] - t53*t54 - t55*t56 - t51*t52 - t57*t59;
    if (!(t60 > 0.0) || !isfinite(t60)) return 2;
    const double t61 = pd[61] + pd[62]*x[18] + pd[63]*x[19] + pd[64]*x[20] + pd[65]*x[21] + pd[66]*x[22] + pd[67]*x[23];
    const double t62 = t61*t28;
    const double t63 = pd[97] + pd[100]*x[20] + pd[101]*x[21] + pd[102]*x[22] + pd[103]*x[23] + pd[98]*x[18] + pd[99]*x[19] - t27*t62;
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
    const double t73 = x[0] + pd[136]*t1 + pd[138]*t4 + pd[140]*t7 - pd[135]*t0 - pd[137]*t3 - pd[139]*t6 - pd[141]*x[6] - pd[142]*x[7] - pd[143]*x[8] - pd[144]*x[12] - pd[145]*x[13] - pd[146]*x[14] - pd[147]*x[15] - pd[148]*x[16] - pd[149]*x[17];
    const double t74 = 1.0/t72;
    const double t75 = x[1] + pd[151]*t1 + pd[153]*t4 + pd[155]*t7 - pd[150]*t0 - pd[152]*t3 - pd[154]*t6 - pd[156]*x[6] - pd[157]*x[7] - pd[158]*x[8] - pd[159]*x[12] - pd[160]*x[13] - pd[161]*x[14] - pd[162]*x[15] - pd[163]*x[16] - pd[164]*x[17] - t73*t29;
    const double t76 = x[2] + pd[166]*t1 + pd[168]*t4 + pd[170]*t7 - pd[165]*t0 - pd[167]*t3 - pd[169]*t6 - pd[171]*x[6] - pd[172]*x[7] - pd[173]*x[8] - pd[174]*x[12] - pd[175]*x[13] - pd[176]*x[14] - pd[177]*x[15] - pd[178]*x[16] - pd[179]*x[17] - t42*t75 - t73*t39;
    const double t77 = x[3] - pd[180]*x[12] - pd[181]*x[13] - pd[182]*x[14] - pd[183]*x[15] - pd[184]*x[16] - pd[185]*x[17] - t46*t75 - t49*t76 - t73*t44;
    const double t78 = x[4] - pd[186]*x[12] - pd[187]*x[13] - pd[188]*x[14] - pd[189]*x[15] - pd[190]*x[16] - pd[191]*x[17] - t54*t75 - t56*t76 - t59*t77 - t73*t52;
    const double t79 = x[5] - pd[192]*x[12] - pd[193]*x[13] - pd[194]*x[14] - pd[195]*x[15] - pd[196]*x[16] - pd[197]*x[17] - t62*t73 - t64*t75 - t66*t76 - t68*t77 - t71*t78;
    const double t80 = t74*t79;
    const double t81 = t70*t78 - t71*t80;
    const double t82 = t58*t77 - t59*t81 - t68*t80;
    const double t83 = t48*t76 - t49*t82 - t56*t81 - t66*t80;
    const double t84 = t41*t75 - t42*t83 - t46*t82 - t54*t81 - t64*t80;
    const double t85 = t73*t28 - t62*t80 - t29*t84 - t39*t83 - t44*t82 - t52*t81;
    const double o0 = t85;
    const double o1 = t84;
    const double o2 = t83;
    const double o3 = t82;
    const double o4 = t81;
    const double o5 = t80;
    const double t86 = pd[206]*x[6] - pd[141]*t85 - pd[156]*t84 - pd[171]*t83;
    const double o6 = t86;
    const double t87 = pd[205]*x[7] - pd[142]*t85 - pd[157]*t84 - pd[172]*t83;
    const double o7 = t87;
    const double t88 = pd[204]*x[8] - pd[143]*t85 - pd[158]*t84 - pd[173]*t83;
    const double o8 = t88;
    const double t89 = pd[203]*x[12] - pd[144]*t85 - pd[159]*t84 - pd[174]*t83 - pd[180]*t82 - pd[186]*t81 - pd[192]*t80;
    const double o9 = t89;
    const double t90 = pd[202]*x[13] - pd[145]*t85 - pd[160]*t84 - pd[175]*t83 - pd[181]*t82 - pd[187]*t81 - pd[193]*t80;
    const double o10 = t90;
    const double t91 = pd[201]*x[14] - pd[146]*t85 - pd[161]*t84 - pd[176]*t83 - pd[182]*t82 - pd[188]*t81 - pd[194]*t80;
    const double o11 = t91;
    const double t92 = pd[200]*x[15] - pd[147]*t85 - pd[162]*t84 - pd[177]*t83 - pd[183]*t82 - pd[189]*t81 - pd[195]*t80;
    const double o12 = t92;
    const double t93 = pd[199]*x[16] - pd[148]*t85 - pd[163]*t84 - pd[178]*t83 - pd[184]*t82 - pd[190]*t81 - pd[196]*t80;
    const double o13 = t93;
    const double t94 = pd[198]*x[17] - pd[149]*t85 - pd[164]*t84 - pd[179]*t83 - pd[185]*t82 - pd[191]*t81 - pd[197]*t80;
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
    const double t15 = 1.0/p[56];
    const double t16 = p[53]*p[51] - p[54]*p[50];
    const double t17 = t15*t16;
    const double t18 = (p[56]*p[56]*p[56]);
    const double t19 = 0.33333333333333331*t18*p[55];
    const double t20 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t21 = t3*(t20*t20);
    const double t22 = t15*p[51];
    const double t23 = t15*p[50];
    const double t24 = t15*p[49];
    const double t25 = t22*p[48] + t23*p[47] + t24*p[46];
    const double t26 = p[55]*(p[56]*p[56]);
    const double t27 = t3*(t25*t25) + t25*t26;
    const double t28 = t19 + 1.0*(t21 + t27);
    const double t29 = t3*x[19];
    const double t30 = 0.43393589511071928*t29;
    const double t31 = p[52]*p[50] - p[53]*p[49];
    const double t32 = t15*t31;
    const double t33 = p[54]*p[49] - p[52]*p[51];
    const double t34 = t15*t33;
    const double t35 = t17*p[46] + t32*p[48] + t34*p[47];
    const double t36 = 0.5*t26;
    const double t37 = t35*t4;
    const double t38 = 0.78299175603962579*t3;
    const double t39 = t25*t38;
    const double t40 = 0.56882574370991079*t26;
    const double t41 = 0.090766786886386966*t26;
    const double t42 = -t30*t25 - t35*t36 - t37*t25 - t39*x[18] - t40*x[18] - t41*x[19];
    const double t43 = t42*t15;
    const double t44 = t38*x[18];
    const double t45 = -t30*t20 - t37*t20 - t44*t20;
    const double t46 = 1.0/p[80];
    const double t47 = p[77]*p[75] - p[78]*p[74];
    const double t48 = t46*t47;
    const double t49 = (p[80]*p[80]*p[80]);
    const double t50 = 0.33333333333333331*t49*p[79];
    const double t51 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t52 = t11*(t51*t51);
    const double t53 = t46*p[75];
    const double t54 = t46*p[74];
    const double t55 = t46*p[73];
    const double t56 = t53*p[72] + t54*p[71] + t55*p[70];
    const double t57 = p[79]*(p[80]*p[80]);
    const double t58 = t11*(t56*t56) + t56*t57;
    const double t59 = t50 + 1.0*(t52 + t58);
    const double t60 = 0.43393589511071928*p[79];
    const double t61 = t60*p[80];
    const double t62 = t61*x[23];
    const double t63 = p[76]*p[74] - p[77]*p[73];
    const double t64 = t46*t63;
    const double t65 = p[78]*p[73] - p[76]*p[75];
    const double t66 = t46*t65;
    const double t67 = t64*p[72] + t66*p[71] + t48*p[70];
    const double t68 = t67*t12;
    const double t69 = 0.78299175603962579*t11;
    const double t70 = t69*x[22];
    const double t71 = -t62*t51 - t68*t51 - t70*t51;
    const double t72 = 0.5*t57;
    const double t73 = t56*t69;
    const double t74 = 0.56882574370991079*t57;
    const double t75 = 0.090766786886386966*t57;
    const double t76 = -t67*t72 - t62*t56 - t68*t56 - t73*x[22] - t74*x[22] - t75*x[23];
    const double t77 = t76*t46;
    const double t78 = p[27]*p[23] - p[26]*p[24];
    const double t79 = cos(x[10]);
    const double t80 = t78*t79;
    const double t81 = sin(x[10]);
    const double t82 = t81*p[22];
    const double t83 = t80 + t82;
    const double t84 = (t83*t83);
    const double t85 = cos(x[11]);
    const double t86 = p[39]*p[35] - p[38]*p[36];
    const double t87 = sin(x[11]);
    const double t88 = t85*p[34] - t86*t87;
    const double t89 = (t88*t88);
    const double t90 = (p[13]*p[13]);
    const double t91 = t79*p[22] - t78*t81;
    const double t92 = (t91*t91);
    const double t93 = cos(x[9]);
    const double t94 = p[15]*p[11] - p[14]*p[12];
    const double t95 = sin(x[9]);
    const double t96 = t93*p[10] - t94*t95;
    const double t97 = (t96*t96);
    const double t98 = t86*t85;
    const double t99 = t87*p[34];
    const double t100 = t98 + t99;
    const double t101 = (t100*t100);
    const double t102 = (p[37]*p[37]);
    const double t103 = t94*t93;
    const double t104 = t95*p[10];
    const double t105 = t103 + t104;
    const double t106 = (t105*t105);
    const double t107 = (p[25]*p[25]);
    const double t108 = t3*x[18];
    const double t109 = 0.86787179022143857*t29*t35 + 1.5659835120792516*t35*t108;
    const double t110 = t3*(t35*t35) + t3*(x[18]*x[18]) + t3*(x[19]*x[19]);
    const double t111 = t109 + 1.0*(t21 + t110);
    const double t112 = t4*t25;
    const double t113 = -t36*t20 - t112*t20;
    const double t114 = 1.0/p[68];
    const double t115 = t114*p[61];
    const double t116 = t114*p[62];
    const double t117 = t114*p[63];
    const double t118 = t116*p[59] + t117*p[60] + t115*p[58];
    const double t119 = t8*t118;
    const double t120 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t121 = p[67]*(p[68]*p[68]);
    const double t122 = 0.5*t121;
    const double t123 = -t119*t120 - t120*t122;
    const double t124 = p[65]*p[63] - p[66]*p[62];
    const double t125 = t114*t124;
    const double t126 = p[64]*p[62] - p[65]*p[61];
    const double t127 = t114*t126;
    const double t128 = p[66]*p[61] - p[64]*p[63];
    const double t129 = t114*t128;
    const double t130 = t125*p[58] + t127*p[60] + t129*p[59];
    const double t131 = t7*t130;
    const double t132 = 0.86787179022143857*t131;
    const double t133 = 1.5659835120792516*t131;
    const double t134 = t132*x[21] + t133*x[20];
    const double t135 = t7*(t130*t130) + t7*(x[20]*x[20]) + t7*(x[21]*x[21]);
    const double t136 = t7*(t120*t120);
    const double t137 = t134 + 1.0*(t135 + t136);
    const double t138 = t8*t130;
    const double t139 = 0.78299175603962579*t7;
    const double t140 = t118*t139;
    const double t141 = 0.56882574370991079*t121;
    const double t142 = 0.43393589511071928*p[67];
    const double t143 = t142*p[68];
    const double t144 = t118*t143;
    const double t145 = 0.090766786886386966*t121;
    const double t146 = -t118*t138 - t140*x[20] - t141*x[20] - t144*x[21] - t145*x[21] - t130*t122;
    const double t147 = t67*t11;
    const double t148 = 0.86787179022143857*t147;
    const double t149 = 1.5659835120792516*t147;
    const double t150 = t148*x[23] + t149*x[22];
    const double t151 = t11*(t67*t67) + t11*(x[22]*x[22]) + t11*(x[23]*x[23]);
    const double t152 = t150 + 1.0*(t52 + t151);
    const double t153 = t12*t56;
    const double t154 = -t72*t51 - t153*t51;
    const double t155 = (p[68]*p[68]*p[68]);
    const double t156 = 0.33333333333333331*t155*p[67];
    const double t157 = t7*(t118*t118) + t118*t121;
    const double t158 = t156 + 1.0*(t136 + t157);
    const double t159 = t143*x[21];
    const double t160 = t139*x[20];
    const double t161 = -t120*t138 - t120*t159 - t120*t160;
    const double t162 = t113*t15;
    const double t163 = t19 + t109 + 1.0*(t27 + t110);
    const double t164 = t134 + t156 + 1.0*(t135 + t157);
    const double t165 = t154*t46;
    const double t166 = t150 + t50 + 1.0*(t151 + t58);
    const double t167 = p[17]*p[13];
    const double t168 = t167 + p[19]*p[13];
    const double t169 = 1.0/t0;
    const double t170 = t168*t169;
    const double t171 = 1.0/t14;
    const double t172 = t56*t61;
    const double t173 = t172 + t75;
    const double t174 = t51*t60;
    const double t175 = t173*p[76] - t174*p[73];
    const double t176 = t171*t175;
    const double t177 = 1.0/t1;
    const double t178 = p[29]*p[25];
    const double t179 = p[31]*p[25];
    const double t180 = t178 + t179;
    const double t181 = t177*t180;
    const double t182 = p[43]*p[37] + p[41]*p[37];
    const double t183 = 1.0/t2;
    const double t184 = t182*t183;
    const double t185 = t39 + t40;
    const double t186 = 0.78299175603962579*p[55];
    const double t187 = t20*p[49];
    const double t188 = t185*p[52] - t186*t187;
    const double t189 = 1.0/t5;
    const double t190 = t188*t189;
    const double t191 = 0.43393589511071928*t3*t25;
    const double t192 = t191 + t41;
    const double t193 = 0.43393589511071928*p[55];
    const double t194 = t192*p[52] - t187*t193;
    const double t195 = 1.0/t6;
    const double t196 = t194*t195;
    const double t197 = t140 + t141;
    const double t198 = 0.78299175603962579*p[67];
    const double t199 = t120*t198;
    const double t200 = t197*p[64] - t199*p[61];
    const double t201 = 1.0/t9;
    const double t202 = t200*t201;
    const double t203 = t144 + t145;
    const double t204 = t120*t142;
    const double t205 = t203*p[64] - t204*p[61];
    const double t206 = 1.0/t10;
    const double t207 = t205*t206;
    const double t208 = t73 + t74;
    const double t209 = 0.78299175603962579*p[79];
    const double t210 = t51*t209;
    const double t211 = t208*p[76] - t210*p[73];
    const double t212 = 1.0/t13;
    const double t213 = t211*t212;
    const double t214 = p[4] + t17*(t28*t17 + t43*p[49] + t45*p[52]) + t48*(t48*t59 + t71*p[76] + t77*p[73]) + t84*p[32] + t84*p[29] + t89*p[42] + t89*p[40] + t90*p[19] + t90*p[17] + t92*p[30] + t92*p[28] + t97*p[18] + t97*p[16] + t101*p[44] + t101*p[41] + t102*p[43] + t102*p[41] + t106*p[20] + t106*p[17] + t107*p[31] + t107*p[29] + t24*(t17*t42 + t111*t24 + t113*p[52]) + t115*(t123*p[64] + t137*t115 + t125*t146) + t55*(t48*t76 + t152*t55 + t154*p[76]) + t125*(t115*t146 + t158*t125 + t161*p[64]) + p[52]*(t17*t45 + t162*p[49] + t163*p[52]) + p[64]*(t123*t115 + t164*p[64] + t125*t161) + p[76]*(t48*t71 + t165*p[73] + t166*p[76]) - t168*t170 - t176*t175 - t181*t180 - t182*t184 - t188*t190 - t194*t196 - t200*t202 - t205*t207 - t211*t213;
    if (!(t214 > 0.0) || !isfinite(t214)) return 2;
    const double t215 = t28*t34 + t43*p[50] + t45*p[53];
    const double t216 = t66*t59 + t76*t54 + t71*p[77];
    const double t217 = t116*t146 + t158*t129 + t161*p[65];
    const double t218 = t123*p[65] + t137*t116 + t129*t146;
    const double t219 = t34*t45 + t162*p[50] + t163*p[53];
    const double t220 = t66*t71 + t165*p[74] + t166*p[77];
    const double t221 = t111*t15;
    const double t222 = t15*(t43*t33 + t113*p[53] + t221*p[50]);
    const double t223 = t123*t114;
    const double t224 = t164*p[65] + t223*p[62] + t129*t161;
    const double t225 = t66*t76 + t152*t54 + t154*p[77];
    const double t226 = p[37]*p[36] - p[39]*p[34];
    const double t227 = t85*p[35] - t87*t226;
    const double t228 = (t227*t227);
    const double t229 = p[13]*p[12] - p[15]*p[10];
    const double t230 = t93*p[11] - t95*t229;
    const double t231 = (t230*t230);
    const double t232 = (p[38]*p[38]);
    const double t233 = p[25]*p[24] - p[27]*p[22];
    const double t234 = t79*t233;
    const double t235 = t81*p[23];
    const double t236 = t234 + t235;
    const double t237 = (t236*t236);
    const double t238 = (p[14]*p[14]);
    const double t239 = t85*t226;
    const double t240 = t87*p[35];
    const double t241 = t239 + t240;
    const double t242 = (t241*t241);
    const double t243 = (p[26]*p[26]);
    const double t244 = t93*t229;
    const double t245 = t95*p[11];
    const double t246 = t244 + t245;
    const double t247 = (t246*t246);
    const double t248 = t79*p[23] - t81*t233;
    const double t249 = (t248*t248);
    const double t250 = p[29]*p[26];
    const double t251 = p[31]*p[26];
    const double t252 = t250 + t251;
    const double t253 = t252*t177;
    const double t254 = t173*p[77] - t174*p[74];
    const double t255 = t171*t254;
    const double t256 = t236*p[29];
    const double t257 = t236*p[32];
    const double t258 = t230*p[16];
    const double t259 = t246*p[17];
    const double t260 = t100*t241;
    const double t261 = p[19]*p[14];
    const double t262 = t105*p[20];
    const double t263 = t91*p[30];
    const double t264 = t91*p[28];
    const double t265 = t88*t227;
    const double t266 = p[41]*p[38];
    const double t267 = p[43]*p[38];
    const double t268 = p[17]*p[14];
    const double t269 = t268 + t261;
    const double t270 = t269*t169;
    const double t271 = t266 + t267;
    const double t272 = t271*t183;
    const double t273 = t186*t20;
    const double t274 = t185*p[53] - t273*p[50];
    const double t275 = t274*t189;
    const double t276 = t20*t193;
    const double t277 = t192*p[53] - t276*p[50];
    const double t278 = t277*t195;
    const double t279 = t197*p[65] - t199*p[62];
    const double t280 = t279*t201;
    const double t281 = t203*p[65] - t204*p[62];
    const double t282 = t281*t206;
    const double t283 = t208*p[77] - t210*p[74];
    const double t284 = t283*t212;
    const double t285 = p[5] + t167*p[14] + t17*t215 + t48*t216 + t83*t256 + t83*t257 + t96*t258 + t105*t259 + t217*t125 + t260*p[44] + t260*p[41] + t218*t115 + t261*p[13] + t219*p[52] + t246*t262 + t220*p[76] + t222*p[49] + t248*t263 + t248*t264 + t224*p[64] + t265*p[42] + t265*p[40] + t225*t55 + t178*p[26] + t179*p[26] + t266*p[37] + t267*p[37] - t168*t270 - t255*t175 - t253*t180 - t182*t272 - t188*t275 - t194*t278 - t200*t280 - t205*t282 - t211*t284 + t96*t230*p[18];
    const double t286 = 1.0/t214;
    const double t287 = t285*t286;
    const double t288 = p[7] + t34*t215 + t66*t216 + t217*t129 + t218*t116 + t219*p[53] + t220*p[77] + t222*p[50] + t224*p[65] + t225*t54 + t228*p[42] + t228*p[40] + t231*p[18] + t231*p[16] + t232*p[43] + t232*p[41] + t237*p[32] + t237*p[29] + t238*p[19] + t238*p[17] + t242*p[44] + t242*p[41] + t243*p[31] + t243*p[29] + t247*p[20] + t247*p[17] + t249*p[30] + t249*p[28] - t252*t253 - t255*t254 - t285*t287 - t271*t272 - t269*t270 - t274*t275 - t277*t278 - t279*t280 - t281*t282 - t283*t284;
    if (!(t288 > 0.0) || !isfinite(t288)) return 2;
    const double t289 = t28*t32 + t43*p[51] + t45*p[54];
    const double t290 = t64*t59 + t71*p[78] + t77*p[75];
    const double t291 = t117*t146 + t158*t127 + t161*p[66];
    const double t292 = t64*t76 + t152*t53 + t154*p[78];
    const double t293 = t123*p[66] + t137*t117 + t127*t146;
    const double t294 = t15*(t32*t42 + t113*p[54] + t221*p[51]);
    const double t295 = t64*t71 + t165*p[75] + t166*p[78];
    const double t296 = t164*p[66] + t223*p[63] + t127*t161;
    const double t297 = t32*t45 + t162*p[51] + t163*p[54];
    const double t298 = p[14]*p[10] - p[13]*p[11];
    const double t299 = t93*t298;
    const double t300 = t95*p[12];
    const double t301 = t299 + t300;
    const double t302 = (t301*t301);
    const double t303 = p[38]*p[34] - p[37]*p[35];
    const double t304 = t85*p[36] - t87*t303;
    const double t305 = (t304*t304);
    const double t306 = p[26]*p[22] - p[25]*p[23];
    const double t307 = t79*p[24] - t81*t306;
    const double t308 = (t307*t307);
    const double t309 = t93*p[12] - t95*t298;
    const double t310 = (t309*t309);
    const double t311 = t85*t303;
    const double t312 = t87*p[36];
    const double t313 = t311 + t312;
    const double t314 = (t313*t313);
    const double t315 = (p[39]*p[39]);
    const double t316 = t79*t306;
    const double t317 = t81*p[24];
    const double t318 = t316 + t317;
    const double t319 = (t318*t318);
    const double t320 = (p[27]*p[27]);
    const double t321 = (p[15]*p[15]);
    const double t322 = t51*p[75];
    const double t323 = t173*p[78] - t322*t60;
    const double t324 = t171*t323;
    const double t325 = p[31]*p[27] + p[29]*p[27];
    const double t326 = t325*t177;
    const double t327 = p[41]*p[39];
    const double t328 = p[43]*p[39];
    const double t329 = t304*p[42];
    const double t330 = t304*p[40];
    const double t331 = t309*p[18];
    const double t332 = t309*p[16];
    const double t333 = t100*t313;
    const double t334 = t83*t318;
    const double t335 = p[19]*p[15];
    const double t336 = t335 + p[17]*p[15];
    const double t337 = t336*t169;
    const double t338 = t327 + t328;
    const double t339 = t338*t183;
    const double t340 = t185*p[54] - t273*p[51];
    const double t341 = t340*t189;
    const double t342 = t192*p[54] - t276*p[51];
    const double t343 = t342*t195;
    const double t344 = t197*p[66] - t199*p[63];
    const double t345 = t344*t201;
    const double t346 = t203*p[66] - t204*p[63];
    const double t347 = t346*t206;
    const double t348 = t208*p[78] - t209*t322;
    const double t349 = t348*t212;
    const double t350 = p[6] + t167*p[15] + t327*p[37] + t17*t289 + t328*p[37] + t48*t290 + t88*t329 + t88*t330 + t96*t331 + t96*t332 + t262*t301 + t263*t307 + t264*t307 + t291*t125 + t292*t55 + t293*t115 + t294*p[49] + t333*p[44] + t333*p[41] + t295*p[76] + t334*p[32] + t334*p[29] + t296*p[64] + t297*p[52] + t335*p[13] + t178*p[27] + t179*p[27] - t168*t337 - t324*t175 - t326*t180 - t182*t339 - t188*t341 - t194*t343 - t200*t345 - t205*t347 - t211*t349 + t105*t301*p[17];
    const double t351 = t350*t286;
    const double t352 = t248*t307;
    const double t353 = t241*t313;
    const double t354 = p[8] + t268*p[15] + t34*t289 + t328*p[38] + t66*t290 + t230*t331 + t230*t332 + t256*t318 + t227*t329 + t227*t330 + t259*t301 + t257*t318 + t291*t129 + t292*t54 + t293*t116 + t294*p[50] + t295*p[77] + t296*p[65] + t297*p[53] + t335*p[14] + t352*p[30] + t352*p[28] + t353*p[44] + t353*p[41] + t250*p[27] + t251*p[27] + t266*p[39] - t252*t326 - t324*t254 - t285*t351 - t271*t339 - t269*t337 - t274*t341 - t277*t343 - t279*t345 - t281*t347 - t283*t349 + t246*t301*p[20];
    const double t355 = 1.0/t288;
    const double t356 = t354*t355;
    const double t357 = p[9] + t32*t289 + t64*t290 + t291*t127 + t292*t53 + t293*t117 + t294*p[51] + t295*p[78] + t296*p[66] + t297*p[54] + t302*p[20] + t302*p[17] + t305*p[42] + t305*p[40] + t308*p[30] + t308*p[28] + t310*p[18] + t310*p[16] + t314*p[44] + t314*p[41] + t315*p[43] + t315*p[41] + t319*p[32] + t319*p[29] + t320*p[31] + t320*p[29] + t321*p[19] + t321*p[17] - t324*t323 - t325*t326 - t350*t351 - t354*t356 - t338*t339 - t340*t341 - t336*t337 - t342*t343 - t344*t345 - t346*t347 - t348*t349;
    if (!(t357 > 0.0) || !isfinite(t357)) return 2;
    const double t358 = t46*p[79];
    const double t359 = t114*p[67];
    const double t360 = t15*p[55];
    const double t361 = t47*t60;
    const double t362 = t171*t361;
    const double t363 = 1.0*t20*p[55];
    const double t364 = -t36 - t112;
    const double t365 = t363*p[49] + t364*p[52];
    const double t366 = 1.0*p[79];
    const double t367 = t366*t51;
    const double t368 = -t72 - t153;
    const double t369 = t367*p[73] + t368*p[76];
    const double t370 = t30 + t37 + t44;
    const double t371 = t370*p[52] - t363*t16;
    const double t372 = 1.0*t120;
    const double t373 = t372*p[67];
    const double t374 = -t119 - t122;
    const double t375 = t373*p[61] + t374*p[64];
    const double t376 = t36 + t112;
    const double t377 = -t30 - t37 - t44;
    const double t378 = t17*t376 + t24*t377;
    const double t379 = t72 + t153;
    const double t380 = -t62 - t68 - t70;
    const double t381 = t48*t379 + t380*t55;
    const double t382 = t119 + t122;
    const double t383 = t114*(-t138 - t159 - t160);
    const double t384 = t382*t125 + t383*p[61];
    const double t385 = t138 + t159 + t160;
    const double t386 = t385*p[64] - t373*t124;
    const double t387 = t62 + t68 + t70;
    const double t388 = t387*p[76] - t367*t47;
    const double t389 = t388*t46;
    const double t390 = t186*t16;
    const double t391 = t390*t189;
    const double t392 = t16*t193;
    const double t393 = t392*t195;
    const double t394 = t198*t124;
    const double t395 = t394*t201;
    const double t396 = t124*t142;
    const double t397 = t396*t206;
    const double t398 = t209*t47;
    const double t399 = t398*t212;
    const double t400 = t17*t365 + t48*t369 + t24*t371 + t375*t125 + t378*p[52] + t381*p[76] + t384*p[64] + t386*t115 + t389*p[73] - t362*t175 - t188*t391 - t194*t393 - t200*t395 - t205*t397 - t211*t399;
    const double t401 = t400*t286;
    const double t402 = p[3] + t34*t365 + t66*t369 + t23*t371 + t375*t129 + t378*p[53] + t381*p[77] + t384*p[65] + t386*t116 + t388*t54 - t362*t254 - t285*t401 - t274*t391 - t277*t393 - t279*t395 - t281*t397 - t283*t399;
    const double t403 = t402*t355;
    const double t404 = -p[2] + t32*t365 + t64*t369 + t22*t371 + t375*t127 + t378*p[54] + t381*p[78] + t384*p[66] + t386*t117 + t389*p[75] - t362*t323 - t350*t401 - t354*t403 - t340*t391 - t342*t393 - t344*t395 - t346*t397 - t348*t399;
    const double t405 = 1.0/t357;
    const double t406 = t404*t405;
    const double t407 = p[0] + 1.0*(t3*(p[52]*p[52]) + t358*(t47*t47) + t358*(p[73]*p[73]) + t359*(t124*t124) + t359*(p[61]*p[61]) + t360*(t16*t16) + t360*(p[49]*p[49]) + t7*(p[64]*p[64]) + t11*(p[76]*p[76])) - t362*t361 - t400*t401 - t402*t403 - t404*t406 - t390*t391 - t392*t393 - t394*t395 - t396*t397 - t398*t399;
    if (!(t407 > 0.0) || !isfinite(t407)) return 2;
    const double t408 = t65*t60;
    const double t409 = t171*t408;
    const double t410 = t363*p[50] + t364*p[53];
    const double t411 = t367*p[74] + t368*p[77];
    const double t412 = t370*p[53] - t363*t33;
    const double t413 = t373*p[62] + t374*p[65];
    const double t414 = t382*t129 + t383*p[62];
    const double t415 = t66*t379 + t380*t54;
    const double t416 = t15*t377;
    const double t417 = t34*t376 + t416*p[50];
    const double t418 = t387*p[77] - t367*t65;
    const double t419 = t128*p[67];
    const double t420 = t385*p[65] - t372*t419;
    const double t421 = t186*t33;
    const double t422 = t421*t189;
    const double t423 = t33*t193;
    const double t424 = t423*t195;
    const double t425 = t198*t128;
    const double t426 = t425*t201;
    const double t427 = t128*t142;
    const double t428 = t427*t206;
    const double t429 = t209*t65;
    const double t430 = t429*t212;
    const double t431 = -p[3] + t17*t410 + t48*t411 + t24*t412 + t413*t125 + t414*p[64] + t415*p[76] + t417*p[52] + t418*t55 + t420*t115 - t409*t175 - t188*t422 - t194*t424 - t200*t426 - t205*t428 - t211*t430;
    const double t432 = t431*t286;
    const double t433 = t15*t412;
    const double t434 = t34*t410 + t66*t411 + t413*t129 + t414*p[65] + t415*p[77] + t417*p[53] + t418*t54 + t420*t116 + t433*p[50] - t409*t254 - t285*t432 - t274*t422 - t277*t424 - t279*t426 - t281*t428 - t283*t430;
    const double t435 = t434*t355;
    const double t436 = p[1] + t32*t410 + t64*t411 + t413*t127 + t414*p[66] + t415*p[78] + t417*p[54] + t418*t53 + t420*t117 + t433*p[51] - t409*t323 - t350*t432 - t354*t435 - t340*t422 - t342*t424 - t344*t426 - t346*t428 - t348*t430;
    const double t437 = t436*t405;
    const double t438 = t48*p[79];
    const double t439 = t11*p[77];
    const double t440 = t7*p[64];
    const double t441 = t3*p[52];
    const double t442 = 1.0*(t419*t125 + t438*t65 + t439*p[76] + t440*p[65] + t441*p[53] + t16*t33*t360 + t358*p[73]*p[74] + t359*p[61]*p[62] + t360*p[49]*p[50]) - t409*t361 - t400*t432 - t402*t435 - t404*t437 - t390*t422 - t392*t424 - t394*t426 - t396*t428 - t398*t430;
    const double t443 = 1.0/t407;
    const double t444 = t442*t443;
    const double t445 = p[0] + 1.0*(t3*(p[53]*p[53]) + t358*(t65*t65) + t358*(p[74]*p[74]) + t359*(t128*t128) + t359*(p[62]*p[62]) + t360*(t33*t33) + t360*(p[50]*p[50]) + t7*(p[65]*p[65]) + t11*(p[77]*p[77])) - t409*t408 - t431*t432 - t434*t435 - t436*t437 - t442*t444 - t421*t422 - t423*t424 - t425*t426 - t427*t428 - t429*t430;
    if (!(t445 > 0.0) || !isfinite(t445)) return 2;
    const double t446 = t63*t60;
    const double t447 = t446*t171;
    const double t448 = t363*p[51] + t364*p[54];
    const double t449 = t366*t322 + t368*p[78];
    const double t450 = t370*p[54] - t363*t31;
    const double t451 = t373*p[63] + t374*p[66];
    const double t452 = t387*p[78] - t367*t63;
    const double t453 = t32*t376 + t416*p[51];
    const double t454 = t382*t127 + t383*p[63];
    const double t455 = t64*t379 + t380*t53;
    const double t456 = t385*p[66] - t373*t126;
    const double t457 = t186*t31;
    const double t458 = t457*t189;
    const double t459 = t31*t193;
    const double t460 = t459*t195;
    const double t461 = t198*t126;
    const double t462 = t461*t201;
    const double t463 = t126*t142;
    const double t464 = t463*t206;
    const double t465 = t209*t63;
    const double t466 = t465*t212;
    const double t467 = p[2] + t17*t448 + t48*t449 + t24*t450 + t451*t125 + t452*t55 + t453*p[52] + t454*p[64] + t455*p[76] + t456*t115 - t447*t175 - t188*t458 - t194*t460 - t200*t462 - t205*t464 - t211*t466;
    const double t468 = t467*t286;
    const double t469 = t15*t450;
    const double t470 = t456*t114;
    const double t471 = -p[1] + t34*t448 + t66*t449 + t451*t129 + t452*t54 + t453*p[53] + t454*p[65] + t455*p[77] + t469*p[50] + t470*p[62] - t447*t254 - t285*t468 - t274*t458 - t277*t460 - t279*t462 - t281*t464 - t283*t466;
    const double t472 = t471*t355;
    const double t473 = t32*t448 + t64*t449 + t451*t127 + t452*t53 + t453*p[54] + t454*p[66] + t455*p[78] + t469*p[51] + t470*p[63] - t447*t323 - t350*t468 - t354*t472 - t340*t458 - t342*t460 - t344*t462 - t346*t464 - t348*t466;
    const double t474 = t473*t405;
    const double t475 = t32*p[55];
    const double t476 = t358*p[75];
    const double t477 = t359*p[63];
    const double t478 = t360*p[51];
    const double t479 = 1.0*(t16*t475 + t438*t63 + t440*p[66] + t441*p[54] + t476*p[73] + t477*p[61] + t478*p[49] + t126*t125*p[67] + t11*p[76]*p[78]) - t447*t361 - t400*t468 - t402*t472 - t404*t474 - t390*t458 - t392*t460 - t394*t462 - t396*t464 - t398*t466;
    const double t480 = t479*t443;
    const double t481 = 1.0*(t33*t475 + t419*t127 + t439*p[78] + t476*p[74] + t477*p[62] + t478*p[50] + t3*p[53]*p[54] + t358*t65*t63 + t7*p[65]*p[66]) - t447*t408 - t431*t468 - t434*t472 - t436*t474 - t442*t480 - t421*t458 - t423*t460 - t425*t462 - t427*t464 - t429*t466;
    const double t482 = 1.0/t445;
    const double t483 = t481*t482;
    const double t484 = p[0] + 1.0*(t3*(p[54]*p[54]) + t358*(t63*t63) + t358*(p[75]*p[75]) + t359*(t126*t126) + t359*(p[63]*p[63]) + t360*(t31*t31) + t360*(p[51]*p[51]) + t7*(p[66]*p[66]) + t11*(p[78]*p[78])) - t446*t447 - t467*t468 - t471*t472 - t473*t474 - t479*t480 - t481*t483 - t457*t458 - t459*t460 - t461*t462 - t463*t464 - t465*t466;
    if (!(t484 > 0.0) || !isfinite(t484)) return 2;
    const double t485 = p[28]*p[33];
    const double t486 = p[40]*p[45];
    const double t487 = x[0] - t88*t486 - t264*p[33] - t176*x[17] - t181*x[7] - t184*x[8] - t190*x[12] - t196*x[13] - t170*x[6] - t202*x[14] - t207*x[15] - t213*x[16] - t96*p[16]*p[21];
    const double t488 = x[1] - t258*p[21] - t248*t485 - t227*t486 - t255*x[17] - t287*t487 - t253*x[7] - t272*x[8] - t275*x[12] - t278*x[13] - t270*x[6] - t280*x[14] - t282*x[15] - t284*x[16];
    const double t489 = x[2] - t307*t485 - t304*t486 - t332*p[21] - t324*x[17] - t351*t487 - t356*t488 - t326*x[7] - t339*x[8] - t341*x[12] - t343*x[13] - t345*x[14] - t337*x[6] - t347*x[15] - t349*x[16];
    const double t490 = x[3] - t362*x[17] - t401*t487 - t403*t488 - t406*t489 - t391*x[12] - t393*x[13] - t395*x[14] - t397*x[15] - t399*x[16];
    const double t491 = x[4] - t409*x[17] - t432*t487 - t435*t488 - t437*t489 - t444*t490 - t422*x[12] - t424*x[13] - t426*x[14] - t428*x[15] - t430*x[16];
    const double t492 = 1.0/t484;
    const double t493 = x[5] - t447*x[17] - t468*t487 - t472*t488 - t474*t489 - t480*t490 - t483*t491 - t458*x[12] - t460*x[13] - t462*x[14] - t464*x[15] - t466*x[16];
    const double t494 = t492*t493;
    const double t495 = t482*t491 - t483*t494;
    const double t496 = t443*t490 - t444*t495 - t480*t494;
    const double t497 = t405*t489 - t406*t496 - t437*t495 - t474*t494;
    const double t498 = t355*t488 - t356*t497 - t403*t496 - t435*t495 - t472*t494;
    const double o0 = u[0] + x[1]*t497 + x[4]*t494 - x[2]*t498 - x[5]*t495;
    const double t499 = t286*t487 - t287*t498 - t351*t497 - t401*t496 - t432*t495 - t468*t494;
    const double o1 = u[1] + x[2]*t499 + x[5]*t496 - x[0]*t497 - x[3]*t494;
    const double o2 = u[2] + x[0]*t498 + x[3]*t495 - x[1]*t499 - x[4]*t496;
    const double o3 = u[3] + t497*x[4] - t498*x[5];
    const double o4 = u[4] + t499*x[5] - t497*x[3];
    const double o5 = u[5] + t498*x[3] - t499*x[4];
    const double t500 = t96*t499 + t230*t498 + t309*t497;
    const double t501 = t500*(t105*t499 + t246*t498 + t301*t497);
    const double t502 = -t499*(t103 + t104) - t498*(t244 + t245) - t497*(t299 + t300);
    const double o6 = u[6] + t501*p[20] + t501*p[17] + t500*t502*p[18] + t502*p[16]*(t500 + p[21]);
    const double t503 = t91*t499 + t248*t498 + t307*t497;
    const double t504 = t503*(t83*t499 + t236*t498 + t318*t497);
    const double t505 = -t499*(t80 + t82) - t498*(t234 + t235) - t497*(t316 + t317);
    const double o7 = u[7] + t504*p[32] + t504*p[29] + t503*t505*p[30] + t505*p[28]*(t503 + p[33]);
    const double t506 = t88*t499 + t227*t498 + t304*t497;
    const double t507 = t506*(t100*t499 + t241*t498 + t313*t497);
    const double t508 = -t499*(t98 + t99) - t498*(t239 + t240) - t497*(t311 + t312);
    const double o8 = u[8] + t507*p[44] + t507*p[41] + t506*t508*p[42] + t508*p[40]*(t506 + p[45]);
    const double t509 = t169*x[6] - t170*t499 - t270*t498 - t337*t497;
    const double o9 = t509;
    const double t510 = t177*x[7] - t181*t499 - t253*t498 - t326*t497;
    const double o10 = t510;
    const double t511 = t183*x[8] - t184*t499 - t272*t498 - t339*t497;
    const double o11 = t511;
    const double t512 = p[52]*t499 + p[53]*t498 + p[54]*t497;
    const double t513 = t3*(t22*t494 + t23*t495 + t24*t496);
    const double t514 = t17*t499 + t32*t497 + t34*t498;
    const double t515 = t3*t20;
    const double t516 = -t513 - t514*t515;
    const double t517 = t35*t3;
    const double t518 = 2.0*t108 + 1.5659835120792516*t517;
    const double t519 = t22*t497 + t23*t498 + t24*t499;
    const double t520 = p[52]*t496 + p[53]*t495 + p[54]*t494;
    const double t521 = -t39 - t40;
    const double t522 = t3*t520;
    const double t523 = t519*t522 - t512*t513;
    const double t524 = p[57]/t18;
    const double o12 = (1.0/2.0)*(t512*(0.78299175603962579*t516 + t512*t518) + t519*(t38*t520 + t519*t518 + t521*t514) + t514*(t519*t521 - t20*t38*t512)) + 0.39149587801981289*t523 - 12.362363368326191*t524*x[18];
    const double t525 = 2.0*t29 + 0.86787179022143857*t517;
    const double t526 = -t191 - t41;
    const double o13 = (1.0/2.0)*(t512*(0.43393589511071928*t516 + t512*t525) + t519*(0.43393589511071928*t522 + t519*t525 + t514*t526) + t514*(t519*t526 - 0.43393589511071928*t512*t515)) + 0.21696794755535964*t523 - 485.51881851337106*t524*x[19];
    const double t527 = p[64]*t499 + p[65]*t498 + p[66]*t497;
    const double t528 = t7*(t116*t495 + t117*t494 + t115*t496);
    const double t529 = t125*t499 + t127*t497 + t129*t498;
    const double t530 = -t528 - t7*t529*t120;
    const double t531 = 2.0*t7;
    const double t532 = t133 + t531*x[20];
    const double t533 = t116*t498 + t117*t497 + t115*t499;
    const double t534 = p[64]*t496 + p[65]*t495 + p[66]*t494;
    const double t535 = -t140 - t141;
    const double t536 = t527*t120;
    const double t537 = -t527*t528 + t7*t533*t534;
    const double t538 = p[69]/t155;
    const double o14 = (1.0/2.0)*(t527*(0.78299175603962579*t530 + t527*t532) + t533*(t533*t532 + t534*t139 + t529*t535) + t529*(t533*t535 - t536*t139)) + 0.39149587801981289*t537 - 12.362363368326191*t538*x[20];
    const double t539 = t132 + t531*x[21];
    const double t540 = -t144 - t145;
    const double o15 = (1.0/2.0)*(t527*(0.43393589511071928*t530 + t527*t539) + t533*(t533*t539 + t534*t143 + t529*t540) + t529*(t533*t540 - t536*t143)) + 0.21696794755535964*t537 - 485.51881851337106*t538*x[21];
    const double t541 = p[76]*t499 + p[77]*t498 + p[78]*t497;
    const double t542 = t11*(t53*t494 + t54*t495 + t55*t496);
    const double t543 = t64*t497 + t66*t498 + t48*t499;
    const double t544 = -t542 - t543*t11*t51;
    const double t545 = 2.0*t11;
    const double t546 = t149 + t545*x[22];
    const double t547 = t53*t497 + t54*t498 + t55*t499;
    const double t548 = p[76]*t496 + p[77]*t495 + p[78]*t494;
    const double t549 = -t73 - t74;
    const double t550 = t541*t51;
    const double t551 = -t541*t542 + t547*t548*t11;
    const double t552 = p[81]/t49;
    const double o16 = (1.0/2.0)*(t541*(0.78299175603962579*t544 + t541*t546) + t547*(t547*t546 + t548*t69 + t549*t543) + t543*(t547*t549 - t550*t69)) + 0.39149587801981289*t551 - 12.362363368326191*t552*x[22];
    const double t553 = t148 + t545*x[23];
    const double t554 = -t172 - t75;
    const double o17 = (1.0/2.0)*(t541*(0.43393589511071928*t544 + t541*t553) + t547*(t547*t553 + t548*t61 + t543*t554) + t543*(t547*t554 - t550*t61)) + 0.21696794755535964*t551 - 485.51881851337106*t552*x[23];
    const double t555 = t189*x[12] - t190*t499 - t275*t498 - t341*t497 - t391*t496 - t422*t495 - t458*t494;
    const double o18 = t555;
    const double t556 = t195*x[13] - t196*t499 - t278*t498 - t343*t497 - t393*t496 - t424*t495 - t460*t494;
    const double o19 = t556;
    const double t557 = t201*x[14] - t202*t499 - t280*t498 - t345*t497 - t395*t496 - t426*t495 - t462*t494;
    const double o20 = t557;
    const double t558 = t206*x[15] - t207*t499 - t282*t498 - t347*t497 - t397*t496 - t428*t495 - t464*t494;
    const double o21 = t558;
    const double t559 = t212*x[16] - t213*t499 - t284*t498 - t349*t497 - t399*t496 - t430*t495 - t466*t494;
    const double o22 = t559;
    const double t560 = t171*x[17] - t176*t499 - t255*t498 - t324*t497 - t362*t496 - t409*t495 - t447*t494;
    const double o23 = t560;
    const double o24 = (1.0/2.0)*(-t499*x[25] - t498*x[26] - t497*x[27]);
    const double o25 = (1.0/2.0)*(t499*x[24] + t497*x[26] - t498*x[27]);
    const double o26 = (1.0/2.0)*(t499*x[27] + t498*x[24] - t497*x[25]);
    const double o27 = (1.0/2.0)*(t498*x[25] + t497*x[24] - t499*x[26]);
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
    const double a1 = p[17]*p[14];
    const double a2 = p[19]*p[14];
    const double a3 = p[17]*p[15];
    const double a4 = p[29]*p[25];
    const double a5 = p[31]*p[25];
    const double a6 = p[31]*p[26];
    const double a7 = p[29]*p[27];
    const double a8 = p[41]*p[37];
    const double a9 = p[43]*p[37];
    const double a10 = p[43]*p[38];
    const double a11 = p[41]*p[39];
    const double a12 = 1.0*p[55];
    const double a13 = a12*p[56];
    const double a14 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a15 = 0.78299175603962579*p[55];
    const double a16 = a14*a15;
    const double a17 = 1.0/p[56];
    const double a18 = a17*p[51];
    const double a19 = a17*p[50];
    const double a20 = a17*p[49];
    const double a21 = a18*p[48] + a19*p[47] + a20*p[46];
    const double a22 = a15*p[56];
    const double a23 = p[55]*(p[56]*p[56]);
    const double a24 = 0.56882574370991079*a23;
    const double a25 = a24 + a21*a22;
    const double a26 = p[53]*p[51] - p[54]*p[50];
    const double a27 = p[54]*p[49] - p[52]*p[51];
    const double a28 = p[52]*p[50] - p[53]*p[49];
    const double a29 = 0.43393589511071928*p[55];
    const double a30 = a14*a29;
    const double a31 = a29*p[56];
    const double a32 = 0.090766786886386966*a23;
    const double a33 = a32 + a21*a31;
    const double a34 = 1.0*p[67];
    const double a35 = a34*p[68];
    const double a36 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a37 = 0.78299175603962579*p[67];
    const double a38 = a36*a37;
    const double a39 = 1.0/p[68];
    const double a40 = a39*p[63];
    const double a41 = a39*p[62];
    const double a42 = a39*p[61];
    const double a43 = a40*p[60] + a41*p[59] + a42*p[58];
    const double a44 = a43*p[68];
    const double a45 = p[67]*(p[68]*p[68]);
    const double a46 = 0.56882574370991079*a45;
    const double a47 = a46 + a37*a44;
    const double a48 = p[65]*p[63] - p[66]*p[62];
    const double a49 = p[66]*p[61] - p[64]*p[63];
    const double a50 = p[64]*p[62] - p[65]*p[61];
    const double a51 = 0.43393589511071928*p[67];
    const double a52 = a36*a51;
    const double a53 = a44*a51;
    const double a54 = 0.090766786886386966*a45;
    const double a55 = a53 + a54;
    const double a56 = 1.0*p[79];
    const double a57 = a56*p[80];
    const double a58 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a59 = 0.78299175603962579*p[79];
    const double a60 = a58*a59;
    const double a61 = 1.0/p[80];
    const double a62 = a61*p[75];
    const double a63 = a61*p[74];
    const double a64 = a61*p[73];
    const double a65 = a62*p[72] + a63*p[71] + a64*p[70];
    const double a66 = a59*p[80];
    const double a67 = p[79]*(p[80]*p[80]);
    const double a68 = 0.56882574370991079*a67;
    const double a69 = a68 + a65*a66;
    const double a70 = p[77]*p[75] - p[78]*p[74];
    const double a71 = p[78]*p[73] - p[76]*p[75];
    const double a72 = p[76]*p[74] - p[77]*p[73];
    const double a73 = 0.43393589511071928*p[79];
    const double a74 = a58*a73;
    const double a75 = a73*p[80];
    const double a76 = a65*a75;
    const double a77 = 0.090766786886386966*a67;
    const double a78 = a76 + a77;
    const double a79 = a66*x[22];
    const double a80 = a61*a72;
    const double a81 = a61*a71;
    const double a82 = a61*a70;
    const double a83 = a80*p[72] + a81*p[71] + a82*p[70];
    const double a84 = a57*a65;
    const double a85 = 0.5*a67;
    const double a86 = -a65*a79 - a68*x[22] - a76*x[23] - a77*x[23] - a83*a84 - a83*a85;
    const double a87 = a57*(a58*a58);
    const double a88 = a83*p[79];
    const double a89 = p[80]*x[22];
    const double a90 = a57*(a83*a83) + a57*(x[22]*x[22]) + a57*(x[23]*x[23]) + 1.5659835120792516*a88*a89 + 0.86787179022143857*a88*p[80]*x[23];
    const double a91 = a87 + a90;
    const double a92 = -a58*a84 - a58*a85;
    const double a93 = a35*(a36*a36);
    const double a94 = a35*(a43*a43) + 1.0*a43*a45 + 0.33333333333333331*p[67]*(p[68]*p[68]*p[68]);
    const double a95 = a93 + a94;
    const double a96 = a39*a48;
    const double a97 = a37*x[20];
    const double a98 = a39*a50;
    const double a99 = a39*a49;
    const double a100 = a96*p[58] + a98*p[60] + a99*p[59];
    const double a101 = a35*a43;
    const double a102 = 0.5*a45;
    const double a103 = -a100*a101 - a100*a102 - a44*a97 - a46*x[20] - a53*x[21] - a54*x[21];
    const double a104 = p[68]*x[20];
    const double a105 = p[68]*x[21];
    const double a106 = a100*a35;
    const double a107 = -a104*a38 - a105*a52 - a106*a36;
    const double a108 = a100*p[67];
    const double a109 = a35*(a100*a100) + a35*(x[20]*x[20]) + a35*(x[21]*x[21]) + 0.86787179022143857*a105*a108 + 1.5659835120792516*a104*a108;
    const double a110 = a109 + a93;
    const double a111 = -a101*a36 - a102*a36;
    const double a112 = a13*(a14*a14);
    const double a113 = a13*(a21*a21) + 1.0*a21*a23 + 0.33333333333333331*p[55]*(p[56]*p[56]*p[56]);
    const double a114 = a112 + a113;
    const double a115 = a17*a26;
    const double a116 = a22*x[18];
    const double a117 = a31*x[19];
    const double a118 = a17*a28;
    const double a119 = a17*a27;
    const double a120 = a115*p[46] + a118*p[48] + a119*p[47];
    const double a121 = a120*a13;
    const double a122 = 0.5*a23;
    const double a123 = -a116*a21 - a117*a21 - a120*a122 - a121*a21 - a24*x[18] - a32*x[19];
    const double a124 = -a116*a14 - a117*a14 - a121*a14;
    const double a125 = p[39]*p[35] - p[38]*p[36];
    const double a126 = cos(x[11]);
    const double a127 = sin(x[11]);
    const double a128 = a125*a126 + a127*p[34];
    const double a129 = (a128*a128);
    const double a130 = (p[37]*p[37]);
    const double a131 = p[15]*p[11] - p[14]*p[12];
    const double a132 = cos(x[9]);
    const double a133 = sin(x[9]);
    const double a134 = a131*a132 + a133*p[10];
    const double a135 = (a134*a134);
    const double a136 = a13*a21;
    const double a137 = -a122*a14 - a136*a14;
    const double a138 = a137*a17;
    const double a139 = a120*p[56]*p[55];
    const double a140 = a13*(a120*a120) + a13*(x[18]*x[18]) + a13*(x[19]*x[19]) + 0.86787179022143857*a139*x[19] + 1.5659835120792516*a139*x[18];
    const double a141 = a113 + a140;
    const double a142 = (p[25]*p[25]);
    const double a143 = (p[13]*p[13]);
    const double a144 = a57*(a65*a65) + 1.0*a65*a67 + 0.33333333333333331*p[79]*(p[80]*p[80]*p[80]);
    const double a145 = a144 + a87;
    const double a146 = a75*x[23];
    const double a147 = a57*a83;
    const double a148 = -a146*a58 - a147*a58 - a60*a89;
    const double a149 = a112 + a140;
    const double a150 = a109 + a94;
    const double a151 = a132*p[10] - a131*a133;
    const double a152 = (a151*a151);
    const double a153 = p[27]*p[23] - p[26]*p[24];
    const double a154 = cos(x[10]);
    const double a155 = sin(x[10]);
    const double a156 = a153*a154 + a155*p[22];
    const double a157 = (a156*a156);
    const double a158 = a154*p[22] - a153*a155;
    const double a159 = (a158*a158);
    const double a160 = a144 + a90;
    const double a161 = a126*p[34] - a125*a127;
    const double a162 = (a161*a161);
    const double a163 = a145*a81 + a148*p[77] + a63*a86;
    const double a164 = a114*a119 + a123*a19 + a124*p[53];
    const double a165 = a63*a91 + a81*a86 + a92*p[77];
    const double a166 = a119*a123 + a137*p[53] + a149*a19;
    const double a167 = p[37]*p[36] - p[39]*p[34];
    const double a168 = a126*a167 + a127*p[35];
    const double a169 = a128*a168;
    const double a170 = p[25]*p[24] - p[27]*p[22];
    const double a171 = a154*a170 + a155*p[23];
    const double a172 = a171*p[29];
    const double a173 = p[13]*p[12] - p[15]*p[10];
    const double a174 = a132*a173 + a133*p[11];
    const double a175 = a134*p[20];
    const double a176 = a132*p[11] - a133*a173;
    const double a177 = a151*a176;
    const double a178 = a119*a124 + a138*p[50] + a141*p[53];
    const double a179 = a107*a99 + a111*a41 + a150*p[65];
    const double a180 = a61*a92;
    const double a181 = a148*a81 + a160*p[77] + a180*p[74];
    const double a182 = a103*a99 + a110*a41 + a111*p[65];
    const double a183 = a154*p[23] - a155*a170;
    const double a184 = a158*a183;
    const double a185 = a126*p[35] - a127*a167;
    const double a186 = a161*a185;
    const double a187 = a103*a41 + a107*p[65] + a95*a99;
    const double a188 = a103*a40 + a107*p[66] + a95*a98;
    const double a189 = a114*a118 + a123*a18 + a124*p[54];
    const double a190 = a62*a91 + a80*a86 + a92*p[78];
    const double a191 = a118*a123 + a137*p[54] + a149*a18;
    const double a192 = p[26]*p[22] - p[25]*p[23];
    const double a193 = a154*a192 + a155*p[24];
    const double a194 = p[14]*p[10] - p[13]*p[11];
    const double a195 = a132*a194 + a133*p[12];
    const double a196 = a195*p[17];
    const double a197 = a193*p[32];
    const double a198 = a145*a80 + a148*p[78] + a62*a86;
    const double a199 = p[38]*p[34] - p[37]*p[35];
    const double a200 = a126*a199 + a127*p[36];
    const double a201 = a128*a200;
    const double a202 = a118*a124 + a138*p[51] + a141*p[54];
    const double a203 = a107*a98 + a111*a40 + a150*p[66];
    const double a204 = a148*a80 + a160*p[78] + a180*p[75];
    const double a205 = a103*a98 + a110*a40 + a111*p[66];
    const double a206 = a126*p[36] - a127*a199;
    const double a207 = a161*a206;
    const double a208 = a132*p[12] - a133*a194;
    const double a209 = a151*a208;
    const double a210 = a154*p[24] - a155*a192;
    const double a211 = a210*p[30];
    const double a212 = a210*p[28];
    const double a213 = a56*a58;
    const double a214 = -a84 - a85;
    const double a215 = a213*p[73] + a214*p[76];
    const double a216 = a146 + a147 + a79;
    const double a217 = a216*p[76] - a213*a70;
    const double a218 = a12*a14;
    const double a219 = -a122 - a136;
    const double a220 = a218*p[49] + a219*p[52];
    const double a221 = a34*a36;
    const double a222 = a105*a51;
    const double a223 = a97*p[68];
    const double a224 = a106 + a222 + a223;
    const double a225 = a224*p[64] - a221*a48;
    const double a226 = -a101 - a102;
    const double a227 = a221*p[61] + a226*p[64];
    const double a228 = a116 + a117 + a121;
    const double a229 = a228*p[52] - a218*a26;
    const double a230 = a84 + a85;
    const double a231 = -a146 - a147 - a79;
    const double a232 = a230*a82 + a231*a64;
    const double a233 = a101 + a102;
    const double a234 = -a106 - a222 - a223;
    const double a235 = a233*a96 + a234*a42;
    const double a236 = a122 + a136;
    const double a237 = -a116 - a117 - a121;
    const double a238 = a115*a236 + a20*a237;
    const double a239 = a213*p[74] + a214*p[77];
    const double a240 = a216*p[77] - a213*a71;
    const double a241 = a224*p[65] - a221*a49;
    const double a242 = a228*p[53] - a218*a27;
    const double a243 = a233*a99 + a234*a41;
    const double a244 = a221*p[62] + a226*p[65];
    const double a245 = a230*a81 + a231*a63;
    const double a246 = a119*a236 + a19*a237;
    const double a247 = a218*p[50] + a219*p[53];
    const double a248 = a213*p[75] + a214*p[78];
    const double a249 = a221*p[63] + a226*p[66];
    const double a250 = a216*p[78] - a213*a72;
    const double a251 = a224*p[66] - a221*a50;
    const double a252 = a228*p[54] - a218*a28;
    const double a253 = a218*p[51] + a219*p[54];
    const double a254 = a230*a80 + a231*a62;
    const double a255 = a233*a98 + a234*a40;
    const double a256 = a118*a236 + a18*a237;
    const double a257 = (p[38]*p[38]);
    const double a258 = (p[26]*p[26]);
    const double a259 = (a174*a174);
    const double a260 = (p[14]*p[14]);
    const double a261 = (a168*a168);
    const double a262 = (a185*a185);
    const double a263 = (a176*a176);
    const double a264 = (a183*a183);
    const double a265 = (a171*a171);
    const double a266 = a168*a200;
    const double a267 = a188*a39;
    const double a268 = a185*a206;
    const double a269 = a176*a208;
    const double a270 = a250*a61;
    const double a271 = (a193*a193);
    const double a272 = (a195*a195);
    const double a273 = (p[15]*p[15]);
    const double a274 = (p[27]*p[27]);
    const double a275 = (p[39]*p[39]);
    const double a276 = (a208*a208);
    const double a277 = (a206*a206);
    const double a278 = (a210*a210);
    const double a279 = (a200*a200);
    const double a280 = a56*a61;
    const double a281 = a34*a39;
    const double a282 = a12*a17;
    const double a283 = a56*a82;
    const double a284 = a34*p[61];
    const double a285 = a35*p[64];
    const double a286 = a56*a64;
    const double a287 = a34*a50;
    const double a288 = a118*a12;
    const double a289 = a12*p[51];
    const double a290 = a57*p[78];
    const double a291 = a13*p[54];
    L[0] = p[19] + p[17];
    L[1] = a0 + p[17]*p[13];
    L[2] = a1 + a2;
    L[3] = a3 + p[19]*p[15];
    L[4] = p[31] + p[29];
    L[5] = a4 + a5;
    L[6] = a6 + p[29]*p[26];
    L[7] = a7 + p[31]*p[27];
    L[8] = p[43] + p[41];
    L[9] = a8 + a9;
    L[10] = a10 + p[41]*p[38];
    L[11] = a11 + p[43]*p[39];
    L[12] = a13;
    L[13] = a25*p[52] - a16*p[49];
    L[14] = a25*p[53] - a16*p[50];
    L[15] = a25*p[54] - a16*p[51];
    L[16] = a15*a26;
    L[17] = a15*a27;
    L[18] = a15*a28;
    L[19] = a13;
    L[20] = a33*p[52] - a30*p[49];
    L[21] = a33*p[53] - a30*p[50];
    L[22] = a33*p[54] - a30*p[51];
    L[23] = a26*a29;
    L[24] = a27*a29;
    L[25] = a28*a29;
    L[26] = a35;
    L[27] = a47*p[64] - a38*p[61];
    L[28] = a47*p[65] - a38*p[62];
    L[29] = a47*p[66] - a38*p[63];
    L[30] = a37*a48;
    L[31] = a37*a49;
    L[32] = a37*a50;
    L[33] = a35;
    L[34] = a55*p[64] - a52*p[61];
    L[35] = a55*p[65] - a52*p[62];
    L[36] = a55*p[66] - a52*p[63];
    L[37] = a48*a51;
    L[38] = a49*a51;
    L[39] = a50*a51;
    L[40] = a57;
    L[41] = a69*p[76] - a60*p[73];
    L[42] = a69*p[77] - a60*p[74];
    L[43] = a69*p[78] - a60*p[75];
    L[44] = a59*a70;
    L[45] = a59*a71;
    L[46] = a59*a72;
    L[47] = a57;
    L[48] = a78*p[76] - a74*p[73];
    L[49] = a78*p[77] - a74*p[74];
    L[50] = a78*p[78] - a74*p[75];
    L[51] = a70*a73;
    L[52] = a71*a73;
    L[53] = a72*a73;
    L[54] = p[4] + a115*(a114*a115 + a123*a20 + a124*p[52]) + a129*p[44] + a129*p[41] + a130*p[43] + a130*p[41] + a135*p[20] + a135*p[17] + a142*p[31] + a142*p[29] + a143*p[19] + a143*p[17] + a152*p[18] + a152*p[16] + a157*p[32] + a157*p[29] + a159*p[30] + a159*p[28] + a162*p[42] + a162*p[40] + a20*(a115*a123 + a137*p[52] + a149*a20) + a42*(a103*a96 + a110*a42 + a111*p[64]) + a64*(a64*a91 + a82*a86 + a92*p[76]) + a82*(a145*a82 + a148*p[76] + a64*a86) + a96*(a103*a42 + a107*p[64] + a95*a96) + p[52]*(a115*a124 + a138*p[49] + a141*p[52]) + p[64]*(a107*a96 + a111*a42 + a150*p[64]) + p[76]*(a148*a82 + a160*p[76] + a64*a92);
    L[55] = p[5] + a0*p[14] + a1*p[13] + a115*a164 + a156*a172 + a163*a82 + a165*a64 + a166*a20 + a169*p[44] + a169*p[41] + a174*a175 + a177*p[18] + a177*p[16] + a178*p[52] + a179*p[64] + a181*p[76] + a182*a42 + a184*p[30] + a184*p[28] + a186*p[42] + a186*p[40] + a187*a96 + a4*p[26] + a5*p[26] + a8*p[38] + a9*p[38] + a134*a174*p[17] + a156*a171*p[32];
    L[56] = p[6] + a0*p[15] + a115*a189 + a134*a196 + a156*a197 + a158*a211 + a158*a212 + a175*a195 + a188*a96 + a190*a64 + a191*a20 + a198*a82 + a201*p[44] + a201*p[41] + a202*p[52] + a203*p[64] + a204*p[76] + a205*a42 + a207*p[42] + a207*p[40] + a209*p[18] + a209*p[16] + a3*p[13] + a4*p[27] + a5*p[27] + a8*p[39] + a9*p[39] + a156*a193*p[29];
    L[57] = a115*a220 + a20*a229 + a215*a82 + a217*a64 + a225*a42 + a227*a96 + a232*p[76] + a235*p[64] + a238*p[52];
    L[58] = -p[3] + a115*a247 + a20*a242 + a239*a82 + a240*a64 + a241*a42 + a243*p[64] + a244*a96 + a245*p[76] + a246*p[52];
    L[59] = p[2] + a115*a253 + a20*a252 + a248*a82 + a249*a96 + a250*a64 + a251*a42 + a254*p[76] + a255*p[64] + a256*p[52];
    L[60] = p[7] + a119*a164 + a163*a81 + a165*a63 + a166*a19 + a178*p[53] + a179*p[65] + a181*p[77] + a182*a41 + a187*a99 + a257*p[43] + a257*p[41] + a258*p[31] + a258*p[29] + a259*p[20] + a259*p[17] + a260*p[19] + a260*p[17] + a261*p[44] + a261*p[41] + a262*p[42] + a262*p[40] + a263*p[18] + a263*p[16] + a264*p[30] + a264*p[28] + a265*p[32] + a265*p[29];
    L[61] = p[8] + a10*p[39] + a11*p[38] + a119*a189 + a171*a197 + a172*a193 + a174*a196 + a183*a211 + a183*a212 + a19*a191 + a190*a63 + a198*a81 + a2*p[15] + a202*p[53] + a203*p[65] + a204*p[77] + a205*a41 + a266*p[44] + a266*p[41] + a267*a49 + a268*p[42] + a268*p[40] + a269*p[18] + a269*p[16] + a3*p[14] + a6*p[27] + a7*p[26] + a174*a195*p[20];
    L[62] = p[3] + a119*a220 + a19*a229 + a215*a81 + a217*a63 + a225*a41 + a227*a99 + a232*p[77] + a235*p[65] + a238*p[53];
    L[63] = a119*a247 + a19*a242 + a239*a81 + a240*a63 + a241*a41 + a243*p[65] + a244*a99 + a245*p[77] + a246*p[53];
    L[64] = -p[1] + a119*a253 + a19*a252 + a248*a81 + a249*a99 + a251*a41 + a254*p[77] + a255*p[65] + a256*p[53] + a270*p[74];
    L[65] = p[9] + a118*a189 + a18*a191 + a190*a62 + a198*a80 + a202*p[54] + a203*p[66] + a204*p[78] + a205*a40 + a267*a50 + a271*p[32] + a271*p[29] + a272*p[20] + a272*p[17] + a273*p[19] + a273*p[17] + a274*p[31] + a274*p[29] + a275*p[43] + a275*p[41] + a276*p[18] + a276*p[16] + a277*p[42] + a277*p[40] + a278*p[30] + a278*p[28] + a279*p[44] + a279*p[41];
    L[66] = -p[2] + a118*a220 + a18*a229 + a215*a80 + a217*a62 + a225*a40 + a227*a98 + a232*p[78] + a235*p[66] + a238*p[54];
    L[67] = p[1] + a118*a247 + a18*a242 + a239*a80 + a240*a62 + a241*a40 + a243*p[66] + a244*a98 + a245*p[78] + a246*p[54];
    L[68] = a118*a253 + a18*a252 + a248*a80 + a249*a98 + a251*a40 + a254*p[78] + a255*p[66] + a256*p[54] + a270*p[75];
    L[69] = p[0] + a13*(p[52]*p[52]) + a280*(a70*a70) + a280*(p[73]*p[73]) + a281*(a48*a48) + a281*(p[61]*p[61]) + a282*(a26*a26) + a282*(p[49]*p[49]) + a35*(p[64]*p[64]) + a57*(p[76]*p[76]);
    L[70] = a283*a71 + a284*a41 + a285*p[65] + a286*p[74] + a119*a12*a26 + a12*a20*p[50] + a13*p[52]*p[53] + a34*a49*a96 + a57*p[76]*p[77];
    L[71] = a20*a289 + a26*a288 + a283*a72 + a284*a40 + a285*p[66] + a286*p[75] + a287*a96 + a290*p[76] + a291*p[52];
    L[72] = p[0] + a13*(p[53]*p[53]) + a280*(a71*a71) + a280*(p[74]*p[74]) + a281*(a49*a49) + a281*(p[62]*p[62]) + a282*(a27*a27) + a282*(p[50]*p[50]) + a35*(p[65]*p[65]) + a57*(p[77]*p[77]);
    L[73] = a19*a289 + a27*a288 + a287*a99 + a290*p[77] + a291*p[53] + a34*a41*p[63] + a35*p[65]*p[66] + a56*a63*p[75] + a56*a72*a81;
    L[74] = p[0] + a13*(p[54]*p[54]) + a280*(a72*a72) + a280*(p[75]*p[75]) + a281*(a50*a50) + a281*(p[63]*p[63]) + a282*(a28*a28) + a282*(p[51]*p[51]) + a35*(p[66]*p[66]) + a57*(p[78]*p[78]);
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
    const double t0 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t1 = 1.0/p[68];
    const double t2 = t1*p[63];
    const double t3 = t1*p[62];
    const double t4 = t1*p[61];
    const double t5 = t2*vb[5] + t3*vb[4] + t4*vb[3];
    const double t6 = p[68]*p[67];
    const double t7 = 1.0*t6;
    const double t8 = t5*t7;
    const double t9 = 0.43393589511071928*t6;
    const double t10 = t9*x[21];
    const double t11 = 0.78299175603962579*t6;
    const double t12 = t11*x[20];
    const double t13 = t1*(p[64]*p[62] - p[65]*p[61]);
    const double t14 = p[66]*p[61] - p[64]*p[63];
    const double t15 = t1*t14;
    const double t16 = t1*(p[65]*p[63] - p[66]*p[62]);
    const double t17 = t13*p[60] + t15*p[59] + t16*p[58];
    const double t18 = t17*t7;
    const double t19 = -t0*t10 - t0*t12 - t0*t18;
    const double t20 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t21 = t7*(t0*t0);
    const double t22 = t2*p[60] + t3*p[59] + t4*p[58];
    const double t23 = p[67]*(p[68]*p[68]);
    const double t24 = (p[68]*p[68]*p[68]);
    const double t25 = t7*(t22*t22) + 1.0*t22*t23 + 0.33333333333333331*t24*p[67];
    const double t26 = t1*vb[1];
    const double t27 = t13*vb[2] + t14*t26 + t16*vb[0];
    const double t28 = t2*vb[2] + t26*p[62] + t4*vb[0];
    const double t29 = t22*t9;
    const double t30 = 0.090766786886386966*t23;
    const double t31 = 0.56882574370991079*t23;
    const double t32 = 0.5*t23;
    const double t33 = -t12*t22 - t17*t32 - t18*t22 - t29*x[21] - t30*x[21] - t31*x[20];
    const double t34 = t22*t7;
    const double t35 = -t32 - t34;
    const double t36 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t37 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t38 = p[80]*p[79];
    const double t39 = 0.43393589511071928*t38;
    const double t40 = t39*vb[14];
    const double t41 = 0.78299175603962579*t38;
    const double t42 = t41*vb[13];
    const double t43 = 1.0/p[80];
    const double t44 = p[76]*p[74] - p[77]*p[73];
    const double t45 = t43*t44;
    const double t46 = p[78]*p[73] - p[76]*p[75];
    const double t47 = t43*t46;
    const double t48 = t43*(p[77]*p[75] - p[78]*p[74]);
    const double t49 = t45*vb[5] + t47*vb[4] + t48*vb[3];
    const double t50 = 1.0*t38;
    const double t51 = t49*t50;
    const double t52 = t43*vb[2];
    const double t53 = t43*vb[1];
    const double t54 = t44*t52 + t46*t53 + t48*vb[0];
    const double t55 = t43*p[75];
    const double t56 = t43*p[74];
    const double t57 = t43*p[73];
    const double t58 = t55*p[72] + t56*p[71] + t57*p[70];
    const double t59 = t39*x[23];
    const double t60 = t41*x[22];
    const double t61 = p[79]*(p[80]*p[80]);
    const double t62 = 0.090766786886386966*t61;
    const double t63 = t45*p[72] + t47*p[71] + t48*p[70];
    const double t64 = t50*t63;
    const double t65 = 0.56882574370991079*t61;
    const double t66 = 0.5*t61;
    const double t67 = -t58*t59 - t58*t60 - t58*t64 - t62*x[23] - t63*t66 - t65*x[22];
    const double t68 = t50*(t37*t37);
    const double t69 = t38*t63;
    const double t70 = (x[23]*x[23]);
    const double t71 = (x[22]*x[22]);
    const double t72 = t50*t70 + t50*t71 + t50*(t63*t63) + 0.86787179022143857*t69*x[23] + 1.5659835120792516*t69*x[22];
    const double t73 = t52*p[75] + t53*p[74] + t57*vb[0];
    const double t74 = t59 + t60 + t64;
    const double t75 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t76 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t77 = t50*t58;
    const double t78 = -t37*t66 - t37*t77;
    const double t79 = t9*vb[12];
    const double t80 = t11*vb[11];
    const double t81 = t13*vb[5] + t15*vb[4] + t16*vb[3];
    const double t82 = t7*t81;
    const double t83 = t17*t6;
    const double t84 = (x[21]*x[21]);
    const double t85 = (x[20]*x[20]);
    const double t86 = t7*t84 + t7*t85 + t7*(t17*t17) + 0.86787179022143857*t83*x[21] + 1.5659835120792516*t83*x[20];
    const double t87 = t10 + t12 + t18;
    const double t88 = -t0*t32 - t0*t34;
    const double t89 = t37*t50;
    const double t90 = t66 + t77;
    const double t91 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t92 = p[56]*p[55];
    const double t93 = 0.43393589511071928*t92;
    const double t94 = t93*vb[10];
    const double t95 = 0.78299175603962579*t92;
    const double t96 = t95*vb[9];
    const double t97 = 1.0/p[56];
    const double t98 = p[52]*p[50] - p[53]*p[49];
    const double t99 = t97*t98;
    const double t100 = p[54]*p[49] - p[52]*p[51];
    const double t101 = t100*t97;
    const double t102 = p[53]*p[51] - p[54]*p[50];
    const double t103 = t97*vb[3];
    const double t104 = t101*vb[4] + t102*t103 + t99*vb[5];
    const double t105 = 1.0*t92;
    const double t106 = t104*t105;
    const double t107 = t97*p[51];
    const double t108 = t97*p[50];
    const double t109 = t97*p[46];
    const double t110 = t107*p[48] + t108*p[47] + t109*p[49];
    const double t111 = t95*x[18];
    const double t112 = t93*x[19];
    const double t113 = t101*p[47] + t102*t109 + t99*p[48];
    const double t114 = t105*t110;
    const double t115 = p[55]*(p[56]*p[56]);
    const double t116 = 0.090766786886386966*t115;
    const double t117 = 0.56882574370991079*t115;
    const double t118 = 0.5*t115;
    const double t119 = -t110*t111 - t110*t112 - t113*t114 - t113*t118 - t116*x[19] - t117*x[18];
    const double t120 = t97*vb[2];
    const double t121 = t97*vb[1];
    const double t122 = t97*vb[0];
    const double t123 = t100*t121 + t102*t122 + t120*t98;
    const double t124 = t105*t113;
    const double t125 = t111 + t112 + t124;
    const double t126 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t127 = t105*(t91*t91);
    const double t128 = t113*t92;
    const double t129 = (x[19]*x[19]);
    const double t130 = (x[18]*x[18]);
    const double t131 = t105*t129 + t105*t130 + t105*(t113*t113) + 0.86787179022143857*t128*x[19] + 1.5659835120792516*t128*x[18];
    const double t132 = t120*p[51] + t121*p[50] + t122*p[49];
    const double t133 = -t114*t91 - t118*t91;
    const double t134 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t135 = t0*t7;
    const double t136 = t32 + t34;
    const double t137 = t103*p[49] + t107*vb[5] + t108*vb[4];
    const double t138 = t105*t91;
    const double t139 = t105*t137;
    const double t140 = -t111 - t112 - t124;
    const double t141 = -t10 - t12 - t18;
    const double t142 = t55*vb[5] + t56*vb[4] + t57*vb[3];
    const double t143 = -t59 - t60 - t64;
    const double t144 = -t37*t59 - t37*t60 - t37*t64;
    const double t145 = (p[80]*p[80]*p[80]);
    const double t146 = t50*(t58*t58) + 1.0*t58*t61 + 0.33333333333333331*t145*p[79];
    const double t147 = t62 + t39*t58;
    const double t148 = t65 + t41*t58;
    const double t149 = t29 + t30;
    const double t150 = t31 + t11*t22;
    const double t151 = -t111*t91 - t112*t91 - t124*t91;
    const double t152 = (p[56]*p[56]*p[56]);
    const double t153 = t105*(t110*t110) + 1.0*t110*t115 + 0.33333333333333331*t152*p[55];
    const double t154 = t114 + t118;
    const double t155 = t116 + t110*t93;
    const double t156 = t117 + t110*t95;
    const double t157 = t142*t50;
    const double t158 = p[13]*p[12] - p[15]*p[10];
    const double t159 = cos(x[9]);
    const double t160 = sin(x[9]);
    const double t161 = p[14]*p[10] - p[13]*p[11];
    const double t162 = p[15]*p[11] - p[14]*p[12];
    const double t163 = ((vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11]) + vb[2]*(t159*t161 + t160*p[12]))*(vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11]) + vb[2]*(t159*t161 + t160*p[12])));
    const double t164 = (1.0/2.0)*p[17];
    const double t165 = -t114 - t118;
    const double t166 = -t66 - t77;
    const double t167 = p[38]*p[34] - p[37]*p[35];
    const double t168 = cos(x[11]);
    const double t169 = sin(x[11]);
    const double t170 = p[37]*p[36] - p[39]*p[34];
    const double t171 = p[39]*p[35] - p[38]*p[36];
    const double t172 = (1.0/2.0)*((vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35]) + vb[2]*(t167*t168 + t169*p[36]))*(vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35]) + vb[2]*(t167*t168 + t169*p[36])));
    const double t173 = t132*t91;
    const double t174 = p[26]*p[22] - p[25]*p[23];
    const double t175 = sin(x[10]);
    const double t176 = cos(x[10]);
    const double t177 = p[25]*p[24] - p[27]*p[22];
    const double t178 = p[27]*p[23] - p[26]*p[24];
    const double t179 = vb[0]*(t176*p[22] - t175*t178) + vb[1]*(t176*p[23] - t175*t177) + vb[2]*(t176*p[24] - t174*t175);
    const double t180 = (1.0/2.0)*((vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t181 = (1.0/2.0)*((vb[0]*(t175*p[22] + t176*t178) + vb[1]*(t175*p[23] + t176*t177) + vb[2]*(t174*t176 + t175*p[24]))*(vb[0]*(t175*p[22] + t176*t178) + vb[1]*(t175*p[23] + t176*t177) + vb[2]*(t174*t176 + t175*p[24])));
    const double t182 = vb[0]*(t159*p[10] - t160*t162) + vb[1]*(t159*p[11] - t158*t160) + vb[2]*(t159*p[12] - t160*t161);
    const double t183 = ((vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t184 = vb[0]*(t168*p[34] - t169*t171) + vb[1]*(t168*p[35] - t169*t170) + vb[2]*(t168*p[36] - t167*t169);
    const double t185 = (1.0/2.0)*((vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t186 = t37*t73;
    const double t187 = t0*t28;
    TV[0] = t163*t164 + t164*t183 + t172*p[44] + t172*p[41] + t180*p[43] + t180*p[41] + t181*p[32] + t181*p[29] + t185*p[31] + t185*p[29] + (1.0/2.0)*t104*(t106 + t94 + t96 + t134*t154 - t132*t138) + (1.0/2.0)*t123*(t119*t132 + t123*(t127 + t153) + t126*t165 + t134*t151 + t139*t91) + (1.0/2.0)*t126*(t105*t126 + t123*t165 + t125*t132) + (1.0/2.0)*t132*(t119*t123 + t125*t126 + t132*(t127 + t131) + t133*t134 - t106*t91 - t91*t94 - t91*t96) + (1.0/2.0)*t134*(t104*t154 + t123*t151 + t132*t133 + t134*(t131 + t153) + t137*t140 + t155*vb[10] + t156*vb[9]) + (1.0/2.0)*t137*(t139 + t123*t138 + t134*t140) + (1.0/2.0)*t142*(t157 + t143*t76 + t54*t89) + (1.0/2.0)*t163*p[20] + (1.0/2.0)*t183*p[19] + (1.0/2.0)*t20*(t136*t81 + t141*t5 + t149*vb[12] + t150*vb[11] + t19*t27 + t20*(t25 + t86) + t28*t88) + (1.0/2.0)*t27*(t0*t8 + t19*t20 + t27*(t21 + t25) + t28*t33 + t35*t36) + (1.0/2.0)*t28*(t20*t88 + t27*t33 + t28*(t21 + t86) + t36*t87 - t0*t79 - t0*t80 - t0*t82) + (1.0/2.0)*t36*(t27*t35 + t28*t87 + t36*t7) + (1.0/2.0)*t49*(t40 + t42 + t51 + t76*t90 - t73*t89) + (1.0/2.0)*t5*(t8 + t135*t27 + t141*t20) + (1.0/2.0)*t54*(t144*t76 + t157*t37 + t166*t75 + t54*(t146 + t68) + t67*t73) + (1.0/2.0)*t73*(t54*t67 + t73*(t68 + t72) + t74*t75 + t76*t78 - t37*t40 - t37*t42 - t37*t51) + (1.0/2.0)*t75*(t166*t54 + t50*t75 + t73*t74) + (1.0/2.0)*t76*(t142*t143 + t144*t54 + t147*vb[14] + t148*vb[13] + t49*t90 + t73*t78 + t76*(t146 + t72)) + (1.0/2.0)*t81*(t79 + t80 + t82 + t136*t20 - t135*t28) + (1.0/2.0)*p[18]*(t182*t182) + (1.0/2.0)*p[30]*(t179*t179) + (1.0/2.0)*p[42]*(t184*t184) + (1.0/2.0)*p[16]*((t182 + p[21])*(t182 + p[21])) + (1.0/2.0)*p[28]*((t179 + p[33])*(t179 + p[33])) + (1.0/2.0)*p[40]*((t184 + p[45])*(t184 + p[45])) + (1.0/2.0)*vb[9]*(t104*t95 + t105*vb[9] + t134*t156 - t173*t95) + (1.0/2.0)*vb[10]*(t104*t93 + t105*vb[10] + t134*t155 - t173*t93) + (1.0/2.0)*vb[11]*(t11*t81 + t150*t20 + t7*vb[11] - t11*t187) + (1.0/2.0)*vb[12]*(t149*t20 + t7*vb[12] + t81*t9 - t187*t9) + (1.0/2.0)*vb[13]*(t148*t76 + t41*t49 + t50*vb[13] - t186*t41) + (1.0/2.0)*vb[14]*(t147*t76 + t39*t49 + t50*vb[14] - t186*t39) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]);
    TV[1] = (1.0/2.0)*(p[57]*(12.362363368326191*t130 + 485.51881851337106*t129)/t152 + p[69]*(12.362363368326191*t85 + 485.51881851337106*t84)/t24 + p[81]*(12.362363368326191*t71 + 485.51881851337106*t70)/t145);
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
    const double t0 = vb[8]*(p[43] + p[41]);
    const double t1 = vb[6]*(p[19] + p[17]);
    const double t2 = p[39]*p[35] - p[38]*p[36];
    const double t3 = sin(x[11]);
    const double t4 = cos(x[11]);
    const double t5 = t4*p[34] - t2*t3;
    const double t6 = p[40]*p[45];
    const double t7 = p[27]*p[23] - p[26]*p[24];
    const double t8 = sin(x[10]);
    const double t9 = cos(x[10]);
    const double t10 = t9*p[22] - t7*t8;
    const double t11 = p[28]*p[33];
    const double t12 = vb[7]*(p[31] + p[29]);
    const double t13 = p[15]*p[11] - p[14]*p[12];
    const double t14 = sin(x[9]);
    const double t15 = cos(x[9]);
    const double t16 = t15*p[10] - t13*t14;
    const double t17 = p[16]*p[21];
    const double t18 = p[37]*p[36] - p[39]*p[34];
    const double t19 = t4*p[35] - t18*t3;
    const double t20 = t19*p[40];
    const double t21 = p[25]*p[24] - p[27]*p[22];
    const double t22 = t9*p[23] - t21*t8;
    const double t23 = p[13]*p[12] - p[15]*p[10];
    const double t24 = t15*p[11] - t14*t23;
    const double t25 = p[38]*p[34] - p[37]*p[35];
    const double t26 = t4*p[36] - t25*t3;
    const double t27 = p[26]*p[22] - p[25]*p[23];
    const double t28 = t9*p[24] - t27*t8;
    const double t29 = p[14]*p[10] - p[13]*p[11];
    const double t30 = t15*p[12] - t14*t29;
    const double t31 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t32 = p[64]*p[62] - p[65]*p[61];
    const double t33 = 1.0/p[68];
    const double t34 = t32*t33;
    const double t35 = p[66]*p[61] - p[64]*p[63];
    const double t36 = t33*t35;
    const double t37 = p[65]*p[63] - p[66]*p[62];
    const double t38 = t33*t37;
    const double t39 = t34*p[60] + t36*p[59] + t38*p[58];
    const double t40 = p[68]*p[67];
    const double t41 = 1.0*t40;
    const double t42 = t39*t41;
    const double t43 = t31*t42;
    const double t44 = t41*(t31*t31);
    const double t45 = t33*p[63];
    const double t46 = t33*p[62];
    const double t47 = t33*p[61];
    const double t48 = t45*p[60] + t46*p[59] + t47*p[58];
    const double t49 = p[67]*(p[68]*p[68]);
    const double t50 = (p[68]*p[68]*p[68]);
    const double t51 = t41*(t48*t48) + 1.0*t48*t49 + 0.33333333333333331*t50*p[67];
    const double t52 = t44 + t51;
    const double t53 = 0.5*t49;
    const double t54 = -t39*t53 - t42*t48;
    const double t55 = t38*t52 + t47*t54 - t43*p[64];
    const double t56 = p[77]*p[75] - p[78]*p[74];
    const double t57 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t58 = p[76]*p[74] - p[77]*p[73];
    const double t59 = 1.0/p[80];
    const double t60 = t58*t59;
    const double t61 = p[78]*p[73] - p[76]*p[75];
    const double t62 = t59*t61;
    const double t63 = t56*t59;
    const double t64 = t60*p[72] + t62*p[71] + t63*p[70];
    const double t65 = 1.0*t57*t64*p[79];
    const double t66 = t59*p[75];
    const double t67 = t59*p[74];
    const double t68 = t59*p[73];
    const double t69 = t66*p[72] + t67*p[71] + t68*p[70];
    const double t70 = p[80]*p[79];
    const double t71 = 1.0*t70;
    const double t72 = t69*t71;
    const double t73 = p[79]*(p[80]*p[80]);
    const double t74 = 0.5*t73;
    const double t75 = -t57*t72 - t57*t74;
    const double t76 = t59*t75;
    const double t77 = t71*(t64*t64);
    const double t78 = (p[80]*p[80]*p[80]);
    const double t79 = t71*(t69*t69) + 1.0*t69*t73 + 0.33333333333333331*t78*p[79];
    const double t80 = t77 + t79;
    const double t81 = t76*p[73] + t80*p[76] - t56*t65;
    const double t82 = 1.0*t31*t39*p[67];
    const double t83 = t41*t48;
    const double t84 = -t31*t53 - t31*t83;
    const double t85 = t41*(t39*t39);
    const double t86 = t51 + t85;
    const double t87 = t47*t84 + t86*p[64] - t37*t82;
    const double t88 = (p[37]*p[37]);
    const double t89 = (p[25]*p[25]);
    const double t90 = t44 + t85;
    const double t91 = t38*t54 + t47*t90 + t84*p[64];
    const double t92 = (p[13]*p[13]);
    const double t93 = t64*t71;
    const double t94 = t57*t93;
    const double t95 = t71*(t57*t57);
    const double t96 = t79 + t95;
    const double t97 = t59*t96;
    const double t98 = -t64*t74 - t69*t93;
    const double t99 = t56*t97 + t68*t98 - t94*p[76];
    const double t100 = t7*t9 + t8*p[22];
    const double t101 = (t100*t100);
    const double t102 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t103 = p[56]*p[55];
    const double t104 = 1.0*t103;
    const double t105 = t104*(t102*t102);
    const double t106 = 1.0/p[56];
    const double t107 = t106*p[51];
    const double t108 = t106*p[50];
    const double t109 = t106*p[49];
    const double t110 = t107*p[48] + t108*p[47] + t109*p[46];
    const double t111 = p[55]*(p[56]*p[56]);
    const double t112 = (p[56]*p[56]*p[56]);
    const double t113 = t104*(t110*t110) + 1.0*t110*t111 + 0.33333333333333331*t112*p[55];
    const double t114 = t105 + t113;
    const double t115 = p[53]*p[51] - p[54]*p[50];
    const double t116 = t106*t115;
    const double t117 = p[52]*p[50] - p[53]*p[49];
    const double t118 = t106*t117;
    const double t119 = p[54]*p[49] - p[52]*p[51];
    const double t120 = t106*t119;
    const double t121 = t116*p[46] + t118*p[48] + t120*p[47];
    const double t122 = t104*t121;
    const double t123 = t102*t122;
    const double t124 = t104*t110;
    const double t125 = 0.5*t111;
    const double t126 = -t121*t124 - t121*t125;
    const double t127 = t109*t126 + t114*t116 - t123*p[52];
    const double t128 = t104*(t121*t121);
    const double t129 = t105 + t128;
    const double t130 = -t102*t124 - t102*t125;
    const double t131 = t109*t129 + t116*t126 + t130*p[52];
    const double t132 = t2*t4 + t3*p[34];
    const double t133 = (t132*t132);
    const double t134 = (t10*t10);
    const double t135 = t77 + t95;
    const double t136 = t135*t68 + t63*t98 + t75*p[76];
    const double t137 = (t5*t5);
    const double t138 = t13*t15 + t14*p[10];
    const double t139 = (t138*t138);
    const double t140 = (t16*t16);
    const double t141 = 1.0*t102*t121*p[55];
    const double t142 = t113 + t128;
    const double t143 = t109*t130 + t142*p[52] - t115*t141;
    const double t144 = t18*t4 + t3*p[35];
    const double t145 = t132*p[41];
    const double t146 = t21*t9 + t8*p[23];
    const double t147 = t100*t146;
    const double t148 = p[25]*p[26];
    const double t149 = t14*p[11] + t15*t23;
    const double t150 = t138*t149;
    const double t151 = t132*p[44];
    const double t152 = t19*p[42];
    const double t153 = p[19]*p[14];
    const double t154 = t106*t131;
    const double t155 = p[37]*p[38];
    const double t156 = p[17]*p[14];
    const double t157 = t10*t22;
    const double t158 = t16*t24;
    const double t159 = t25*t4 + t3*p[36];
    const double t160 = p[37]*p[39];
    const double t161 = t27*t9 + t8*p[24];
    const double t162 = t100*t161;
    const double t163 = p[25]*p[27];
    const double t164 = p[13]*p[15];
    const double t165 = t14*p[12] + t15*t29;
    const double t166 = t138*t165;
    const double t167 = t10*t28;
    const double t168 = t16*t30;
    const double t169 = t26*t5;
    const double t170 = t61*t97 + t67*t98 - t94*p[77];
    const double t171 = t33*t54;
    const double t172 = t33*(t171*p[62] + t36*t52 - t43*p[65]);
    const double t173 = t135*t67 + t62*t98 + t75*p[77];
    const double t174 = t33*t90;
    const double t175 = t33*(t174*p[62] + t36*t54 + t84*p[65]);
    const double t176 = t106*t129;
    const double t177 = t106*(t120*t126 + t130*p[53] + t176*p[50]);
    const double t178 = t106*t130;
    const double t179 = t142*p[53] + t178*p[50] - t119*t141;
    const double t180 = (p[38]*p[38]);
    const double t181 = (p[26]*p[26]);
    const double t182 = t46*t84 + t86*p[65] - t35*t82;
    const double t183 = (t144*t144);
    const double t184 = (p[14]*p[14]);
    const double t185 = t106*t126;
    const double t186 = t114*t120 + t185*p[50] - t123*p[53];
    const double t187 = (t19*t19);
    const double t188 = (t24*t24);
    const double t189 = (t149*t149);
    const double t190 = (t146*t146);
    const double t191 = (t22*t22);
    const double t192 = t76*p[74] + t80*p[77] - t61*t65;
    const double t193 = p[38]*p[39];
    const double t194 = t146*t161;
    const double t195 = t144*t159;
    const double t196 = p[26]*p[27];
    const double t197 = t149*t165;
    const double t198 = t22*t28;
    const double t199 = t24*t30;
    const double t200 = (t159*t159);
    const double t201 = (p[39]*p[39]);
    const double t202 = (p[27]*p[27]);
    const double t203 = (t165*t165);
    const double t204 = (p[15]*p[15]);
    const double t205 = (t30*t30);
    const double t206 = (t28*t28);
    const double t207 = (t26*t26);
    const double t208 = (t161*t161);
    const double t209 = (x[18]*x[18]);
    const double t210 = (x[19]*x[19]);
    const double t211 = (1.0/2.0)*p[57]*(12.362363368326191*t209 + 485.51881851337106*t210)/t112;
    const double t212 = (x[20]*x[20]);
    const double t213 = (x[21]*x[21]);
    const double t214 = (1.0/2.0)*p[69]*(12.362363368326191*t212 + 485.51881851337106*t213)/t50;
    const double t215 = (x[22]*x[22]);
    const double t216 = (x[23]*x[23]);
    const double t217 = (1.0/2.0)*p[81]*(12.362363368326191*t215 + 485.51881851337106*t216)/t78;
    const double t218 = t16*vb[0] + t24*vb[1] + t30*vb[2];
    const double t219 = t218 + p[21];
    const double t220 = t60*vb[5] + t62*vb[4] + t63*vb[3];
    const double t221 = t66*vb[2] + t67*vb[1] + t68*vb[0];
    const double t222 = t221*t57;
    const double t223 = 0.43393589511071928*t70;
    const double t224 = t223*vb[14];
    const double t225 = 0.78299175603962579*t70;
    const double t226 = t225*vb[13];
    const double t227 = t220*t71;
    const double t228 = t72 + t74;
    const double t229 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t230 = t10*vb[0] + t22*vb[1] + t28*vb[2];
    const double t231 = t230 + p[33];
    const double t232 = t66*vb[5] + t67*vb[4] + t68*vb[3];
    const double t233 = t232*t71;
    const double t234 = t60*vb[2] + t62*vb[1] + t63*vb[0];
    const double t235 = t223*x[23];
    const double t236 = t225*x[22];
    const double t237 = 0.090766786886386966*t73;
    const double t238 = 0.56882574370991079*t73;
    const double t239 = t98 - t235*t69 - t236*t69 - t237*x[23] - t238*x[22];
    const double t240 = -t94 - t235*t57 - t236*t57;
    const double t241 = -t72 - t74;
    const double t242 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t243 = t33*vb[0];
    const double t244 = t243*t37 + t34*vb[2] + t36*vb[1];
    const double t245 = t45*vb[5] + t46*vb[4] + t47*vb[3];
    const double t246 = t245*t41;
    const double t247 = 0.43393589511071928*t40;
    const double t248 = t247*x[21];
    const double t249 = 0.090766786886386966*t49;
    const double t250 = 0.56882574370991079*t49;
    const double t251 = 0.78299175603962579*t40;
    const double t252 = t251*x[20];
    const double t253 = t54 - t248*t48 - t249*x[21] - t250*x[20] - t252*t48;
    const double t254 = t243*p[61] + t45*vb[2] + t46*vb[1];
    const double t255 = -t43 - t248*t31 - t252*t31;
    const double t256 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t257 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t258 = -t53 - t83;
    const double t259 = t116*vb[0] + t118*vb[2] + t120*vb[1];
    const double t260 = t107*vb[5] + t108*vb[4] + t109*vb[3];
    const double t261 = t104*t260;
    const double t262 = 0.78299175603962579*t103;
    const double t263 = t262*x[18];
    const double t264 = 0.090766786886386966*t111;
    const double t265 = 0.43393589511071928*t103;
    const double t266 = t110*t265;
    const double t267 = 0.56882574370991079*t111;
    const double t268 = t126 - t110*t263 - t264*x[19] - t266*x[19] - t267*x[18];
    const double t269 = t107*vb[2] + t108*vb[1] + t109*vb[0];
    const double t270 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t271 = t265*x[19];
    const double t272 = -t123 - t102*t263 - t102*t271;
    const double t273 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t274 = -t124 - t125;
    const double t275 = t64*t70;
    const double t276 = t215*t71 + t216*t71 + 0.86787179022143857*t275*x[23] + 1.5659835120792516*t275*x[22];
    const double t277 = t235 + t236 + t93;
    const double t278 = t247*vb[12];
    const double t279 = t251*vb[11];
    const double t280 = t34*vb[5] + t36*vb[4] + t38*vb[3];
    const double t281 = t280*t41;
    const double t282 = t248 + t252 + t42;
    const double t283 = t39*t40;
    const double t284 = t212*t41 + t213*t41 + 0.86787179022143857*t283*x[21] + 1.5659835120792516*t283*x[20];
    const double t285 = -t248 - t252 - t42;
    const double t286 = t102*t104;
    const double t287 = -t122 - t263 - t271;
    const double t288 = -t235 - t236 - t93;
    const double t289 = t237 + t223*t69;
    const double t290 = t238 + t225*t69;
    const double t291 = t122 + t263 + t271;
    const double t292 = (1.0/2.0)*((t132*vb[0] + t144*vb[1] + t159*vb[2])*(t132*vb[0] + t144*vb[1] + t159*vb[2]));
    const double t293 = t102*t269;
    const double t294 = t116*vb[3] + t118*vb[5] + t120*vb[4];
    const double t295 = t267 + t110*t262;
    const double t296 = t103*t121;
    const double t297 = t104*t209 + t104*t210 + 0.86787179022143857*t296*x[19] + 1.5659835120792516*t296*x[18];
    const double t298 = t124 + t125;
    const double t299 = t264 + t266;
    const double t300 = t19*vb[1] + t26*vb[2] + t5*vb[0];
    const double t301 = t300 + p[45];
    const double t302 = t262*vb[9];
    const double t303 = t265*vb[10];
    const double t304 = t104*t294;
    const double t305 = (1.0/2.0)*((vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(vb[6] + p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t306 = (1.0/2.0)*((t138*vb[0] + t149*vb[1] + t165*vb[2])*(t138*vb[0] + t149*vb[1] + t165*vb[2]));
    const double t307 = (1.0/2.0)*((vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(vb[8] + p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t308 = (1.0/2.0)*((t100*vb[0] + t146*vb[1] + t161*vb[2])*(t100*vb[0] + t146*vb[1] + t161*vb[2]));
    const double t309 = (1.0/2.0)*((vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(vb[7] + p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t310 = t254*t31;
    const double t311 = t53 + t83;
    const double t312 = t250 + t251*t48;
    const double t313 = t249 + t247*t48;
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
    y[12] = t0*p[37] + t1*p[13] + t10*t11 + t12*p[25] + t16*t17 + t5*t6;
    y[13] = t0*p[38] + t1*p[14] + t11*t22 + t12*p[26] + t17*t24 + t20*p[45];
    y[14] = t0*p[39] + t1*p[15] + t11*t28 + t12*p[27] + t17*t30 + t26*t6;
    y[15] = p[4] + t101*p[32] + t101*p[29] + t109*t131 + t116*t127 + t133*p[44] + t133*p[41] + t134*p[30] + t134*p[28] + t136*t68 + t137*p[42] + t137*p[40] + t139*p[20] + t139*p[17] + t140*p[18] + t140*p[16] + t143*p[52] + t38*t55 + t47*t91 + t63*t99 + t81*p[76] + t87*p[64] + t88*p[43] + t88*p[41] + t89*p[31] + t89*p[29] + t92*p[19] + t92*p[17];
    y[16] = p[5] + t120*t127 + t136*t67 + t143*p[53] + t144*t145 + t144*t151 + t147*p[32] + t147*p[29] + t148*p[31] + t148*p[29] + t150*p[20] + t150*p[17] + t152*t5 + t153*p[13] + t154*p[50] + t155*p[43] + t155*p[41] + t156*p[13] + t157*p[30] + t157*p[28] + t158*p[18] + t158*p[16] + t20*t5 + t36*t55 + t46*t91 + t62*t99 + t81*p[77] + t87*p[65];
    y[17] = p[6] + t118*t127 + t136*t66 + t143*p[54] + t145*t159 + t151*t159 + t154*p[51] + t160*p[43] + t160*p[41] + t162*p[32] + t162*p[29] + t163*p[31] + t163*p[29] + t164*p[19] + t164*p[17] + t166*p[20] + t166*p[17] + t167*p[30] + t167*p[28] + t168*p[18] + t168*p[16] + t169*p[42] + t169*p[40] + t34*t55 + t45*t91 + t60*t99 + t81*p[78] + t87*p[66];
    y[18] = p[7] + t120*t186 + t170*t62 + t172*t35 + t173*t67 + t175*p[62] + t177*p[50] + t179*p[53] + t180*p[43] + t180*p[41] + t181*p[31] + t181*p[29] + t182*p[65] + t183*p[44] + t183*p[41] + t184*p[19] + t184*p[17] + t187*p[42] + t187*p[40] + t188*p[18] + t188*p[16] + t189*p[20] + t189*p[17] + t190*p[32] + t190*p[29] + t191*p[30] + t191*p[28] + t192*p[77];
    y[19] = p[8] + t118*t186 + t152*t26 + t153*p[15] + t156*p[15] + t170*t60 + t172*t32 + t173*t66 + t175*p[63] + t177*p[51] + t179*p[54] + t182*p[66] + t192*p[78] + t193*p[43] + t193*p[41] + t194*p[32] + t194*p[29] + t195*p[44] + t195*p[41] + t196*p[31] + t196*p[29] + t197*p[20] + t197*p[17] + t198*p[30] + t198*p[28] + t199*p[18] + t199*p[16] + t20*t26;
    y[20] = p[9] + t107*(t118*t126 + t130*p[54] + t176*p[51]) + t118*(t114*t118 + t185*p[51] - t123*p[54]) + t200*p[44] + t200*p[41] + t201*p[43] + t201*p[41] + t202*p[31] + t202*p[29] + t203*p[20] + t203*p[17] + t204*p[19] + t204*p[17] + t205*p[18] + t205*p[16] + t206*p[30] + t206*p[28] + t207*p[42] + t207*p[40] + t208*p[32] + t208*p[29] + t34*(t171*p[63] + t34*t52 - t43*p[66]) + t45*(t174*p[63] + t34*t54 + t84*p[66]) + t60*(t58*t97 + t66*t98 - t94*p[78]) + t66*(t135*t66 + t60*t98 + t75*p[78]) + p[54]*(t142*p[54] + t178*p[51] - t117*t141) + p[66]*(t45*t84 + t86*p[66] - t32*t82) + p[78]*(t76*p[75] + t80*p[78] - t58*t65);
    y[21] = t211;
    y[22] = t214;
    y[23] = t217;
    y[24] = 2*(x[18] - x[19]);
    y[25] = 2*(x[20] - x[21]);
    y[26] = 2*(x[22] - x[23]);
    y[27] = t211 + t214 + t217 + t292*p[44] + t292*p[41] + t305*p[19] + t305*p[17] + t306*p[20] + t306*p[17] + t307*p[43] + t307*p[41] + t308*p[32] + t308*p[29] + t309*p[31] + t309*p[29] + (1.0/2.0)*t220*(t224 + t226 + t227 + t228*t229 - t222*t71) + (1.0/2.0)*t221*(t221*(t135 + t276) + t229*t75 + t234*t239 + t242*t277 - t224*t57 - t226*t57 - t227*t57) + (1.0/2.0)*t229*(t220*t228 + t221*t75 + t229*(t276 + t80) + t232*t288 + t234*t240 + t289*vb[14] + t290*vb[13]) + (1.0/2.0)*t232*(t233 + t229*t288 + t234*t57*t71) + (1.0/2.0)*t234*(t221*t239 + t229*t240 + t233*t57 + t234*t96 + t241*t242) + (1.0/2.0)*t242*(t221*t277 + t234*t241 + t242*t71) + (1.0/2.0)*t244*(t244*t52 + t246*t31 + t253*t254 + t255*t256 + t257*t258) + (1.0/2.0)*t245*(t246 + t256*t285 + t244*t31*t41) + (1.0/2.0)*t254*(t244*t253 + t254*(t284 + t90) + t256*t84 + t257*t282 - t278*t31 - t279*t31 - t281*t31) + (1.0/2.0)*t256*(t244*t255 + t245*t285 + t254*t84 + t256*(t284 + t86) + t280*t311 + t312*vb[11] + t313*vb[12]) + (1.0/2.0)*t257*(t244*t258 + t254*t282 + t257*t41) + (1.0/2.0)*t259*(t102*t261 + t114*t259 + t268*t269 + t270*t272 + t273*t274) + (1.0/2.0)*t260*(t261 + t259*t286 + t270*t287) + (1.0/2.0)*t269*(t130*t270 + t259*t268 + t269*(t129 + t297) + t273*t291 - t102*t302 - t102*t303 - t102*t304) + (1.0/2.0)*t270*(t130*t269 + t259*t272 + t260*t287 + t270*(t142 + t297) + t294*t298 + t295*vb[9] + t299*vb[10]) + (1.0/2.0)*t273*(t104*t273 + t259*t274 + t269*t291) + (1.0/2.0)*t280*(t278 + t279 + t281 + t256*t311 - t310*t41) + (1.0/2.0)*t294*(t302 + t303 + t304 + t270*t298 - t269*t286) + (1.0/2.0)*p[18]*(t218*t218) + (1.0/2.0)*p[30]*(t230*t230) + (1.0/2.0)*p[42]*(t300*t300) + (1.0/2.0)*p[16]*(t219*t219) + (1.0/2.0)*p[28]*(t231*t231) + (1.0/2.0)*p[40]*(t301*t301) + (1.0/2.0)*vb[9]*(t104*vb[9] + t262*t294 + t270*t295 - t262*t293) + (1.0/2.0)*vb[10]*(t104*vb[10] + t265*t294 + t270*t299 - t265*t293) + (1.0/2.0)*vb[11]*(t251*t280 + t256*t312 + t41*vb[11] - t251*t310) + (1.0/2.0)*vb[12]*(t247*t280 + t256*t313 + t41*vb[12] - t247*t310) + (1.0/2.0)*vb[13]*(t220*t225 + t229*t290 + t71*vb[13] - t222*t225) + (1.0/2.0)*vb[14]*(t220*t223 + t229*t289 + t71*vb[14] - t222*t223) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]) - t11*t231 - t17*t219 - t301*t6;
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
        const double t0 = sin(x[11]);
        const double t1 = cos(x[11]);
        const double t2 = p[40]*p[45];
        const double t3 = sin(x[10]);
        const double t4 = cos(x[10]);
        const double t5 = p[28]*p[33];
        const double t6 = sin(x[9]);
        const double t7 = cos(x[9]);
        const double t8 = p[16]*p[21];
        p0[0] = t2*(t1*p[34] - t0*(p[39]*p[35] - p[38]*p[36])) + t5*(t4*p[22] - t3*(p[27]*p[23] - p[26]*p[24])) + t8*(t7*p[10] - t6*(p[15]*p[11] - p[14]*p[12]));
        p0[1] = t2*(t1*p[35] - t0*(p[37]*p[36] - p[39]*p[34])) + t5*(t4*p[23] - t3*(p[25]*p[24] - p[27]*p[22])) + t8*(t7*p[11] - t6*(p[13]*p[12] - p[15]*p[10]));
        p0[2] = t2*(t1*p[36] - t0*(p[38]*p[34] - p[37]*p[35])) + t5*(t4*p[24] - t3*(p[26]*p[22] - p[25]*p[23])) + t8*(t7*p[12] - t6*(p[14]*p[10] - p[13]*p[11]));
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
        const double t0 = sin(x[11]);
        const double t1 = cos(x[11]);
        const double t2 = p[40]*p[45];
        const double t3 = sin(x[10]);
        const double t4 = cos(x[10]);
        const double t5 = p[28]*p[33];
        const double t6 = sin(x[9]);
        const double t7 = cos(x[9]);
        const double t8 = p[16]*p[21];
        pbar[0] = t2*(t1*p[34] - t0*(p[39]*p[35] - p[38]*p[36])) + t5*(t4*p[22] - t3*(p[27]*p[23] - p[26]*p[24])) + t8*(t7*p[10] - t6*(p[15]*p[11] - p[14]*p[12]));
        pbar[1] = t2*(t1*p[35] - t0*(p[37]*p[36] - p[39]*p[34])) + t5*(t4*p[23] - t3*(p[25]*p[24] - p[27]*p[22])) + t8*(t7*p[11] - t6*(p[13]*p[12] - p[15]*p[10]));
        pbar[2] = t2*(t1*p[36] - t0*(p[38]*p[34] - p[37]*p[35])) + t5*(t4*p[24] - t3*(p[26]*p[22] - p[25]*p[23])) + t8*(t7*p[12] - t6*(p[14]*p[10] - p[13]*p[11]));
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
