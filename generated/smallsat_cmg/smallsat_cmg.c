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
#define SMALLSAT_CMG_PD_RHS_ 193
#define SMALLSAT_CMG_PD_NONE_ 340
#define SMALLSAT_CMG_PD_VEL_ 340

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
    pd[51] = p[18] + p[16];
    pd[52] = p[30] + p[28];
    pd[53] = p[42] + p[40];
    pd[54] = p[20] + p[17];
    pd[55] = p[32] + p[29];
    pd[56] = p[44] + p[41];
    pd[193] = p[21];
    pd[194] = p[18];
    pd[195] = p[16];
    pd[196] = p[33];
    pd[197] = p[30];
    pd[198] = p[28];
    pd[199] = p[45];
    pd[200] = p[42];
    pd[201] = p[40];
    pd[210] = p[52];
    pd[211] = p[53];
    pd[212] = p[54];
    pd[256] = p[64];
    pd[257] = p[65];
    pd[258] = p[66];
    pd[302] = p[76];
    pd[303] = p[77];
    pd[304] = p[78];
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
    pd[138] = a12*p[10];
    pd[139] = a3*a12;
    pd[154] = a12*p[11];
    pd[155] = a6*a12;
    pd[169] = a12*p[12];
    pd[170] = a9*a12;
    const double a13 = p[28]*p[33];
    pd[140] = a13*p[22];
    pd[141] = a4*a13;
    pd[156] = a13*p[23];
    pd[157] = a7*a13;
    pd[171] = a13*p[24];
    pd[172] = a10*a13;
    const double a14 = p[40]*p[45];
    pd[142] = a14*p[34];
    pd[143] = a5*a14;
    pd[158] = a14*p[35];
    pd[159] = a8*a14;
    pd[173] = a14*p[36];
    pd[174] = a11*a14;
    const double a15 = 1.0/a2;
    wk[0] = a15;
    pd[190] = a15;
    const double a16 = 1.0/a1;
    wk[1] = a16;
    pd[191] = a16;
    const double a17 = 1.0/a0;
    wk[2] = a17;
    pd[192] = a17;
    const double a18 = p[56]*p[55];
    wk[3] = a18;
    pd[208] = 2.0*a18;
    pd[229] = 0.39149587801981289*a18;
    pd[247] = 0.21696794755535964*a18;
    const double a19 = 1.0*a18;
    wk[4] = a19;
    const double a20 = a19;
    if (!(a20 > 0.0) || !isfinite(a20)) return 2;
    const double a21 = a19;
    if (!(a21 > 0.0) || !isfinite(a21)) return 2;
    const double a22 = 1.0/a21;
    wk[5] = a22;
    pd[188] = a22;
    const double a23 = 1.0/a20;
    wk[6] = a23;
    pd[189] = a23;
    const double a24 = p[68]*p[67];
    wk[7] = a24;
    pd[254] = 2.0*a24;
    pd[275] = 0.39149587801981289*a24;
    pd[293] = 0.21696794755535964*a24;
    const double a25 = 1.0*a24;
    wk[8] = a25;
    const double a26 = a25;
    if (!(a26 > 0.0) || !isfinite(a26)) return 2;
    const double a27 = a25;
    if (!(a27 > 0.0) || !isfinite(a27)) return 2;
    const double a28 = 1.0/a27;
    wk[9] = a28;
    pd[186] = a28;
    const double a29 = 1.0/a26;
    wk[10] = a29;
    pd[187] = a29;
    const double a30 = p[80]*p[79];
    pd[300] = 2.0*a30;
    pd[321] = 0.39149587801981289*a30;
    pd[339] = 0.21696794755535964*a30;
    const double a31 = 1.0*a30;
    wk[11] = a31;
    const double a32 = a31;
    if (!(a32 > 0.0) || !isfinite(a32)) return 2;
    const double a33 = a31;
    if (!(a33 > 0.0) || !isfinite(a33)) return 2;
    const double a34 = 1.0/a33;
    wk[12] = a34;
    pd[184] = a34;
    const double a35 = 1.0/a32;
    wk[13] = a35;
    pd[185] = a35;
    const double a36 = p[31]*p[25] + p[29]*p[25];
    wk[14] = a36;
    const double a37 = a16*a36;
    wk[15] = a37;
    pd[145] = a37;
    const double a38 = p[43]*p[37] + p[41]*p[37];
    wk[16] = a38;
    const double a39 = a38*a15;
    wk[17] = a39;
    pd[146] = a39;
    const double a40 = 0.78299175603962579*p[55];
    const double a41 = a40*p[49];
    wk[18] = a41;
    pd[213] = a41;
    const double a42 = a40*p[50];
    wk[19] = a42;
    pd[214] = a42;
    const double a43 = a40*p[51];
    wk[20] = a43;
    pd[215] = a43;
    const double a44 = p[52]*p[50];
    const double a45 = p[53]*p[49];
    pd[18] = a40*a44 - a40*a45;
    const double a46 = 0.43393589511071928*p[55];
    pd[19] = a44*a46 - a45*a46;
    const double a47 = a46*p[49];
    wk[21] = a47;
    pd[234] = a47;
    const double a48 = a46*p[50];
    wk[22] = a48;
    pd[235] = a48;
    const double a49 = a46*p[51];
    wk[23] = a49;
    pd[236] = a49;
    const double a50 = p[52]*p[51];
    const double a51 = p[54]*p[49];
    pd[24] = a40*a50 - a40*a51;
    pd[25] = a50*a46 - a51*a46;
    const double a52 = p[53]*p[51];
    const double a53 = p[54]*p[50];
    pd[30] = a52*a40 - a53*a40;
    pd[31] = a52*a46 - a53*a46;
    const double a54 = 1.0/p[56];
    const double a55 = a54*p[49];
    wk[24] = a55;
    pd[219] = a55;
    const double a56 = a54*p[50];
    wk[25] = a56;
    pd[220] = a56;
    const double a57 = a54*p[51];
    wk[26] = a57;
    pd[221] = a57;
    const double a58 = a52 - a53;
    wk[27] = a58;
    const double a59 = a58*a54;
    wk[28] = a59;
    pd[205] = a59;
    const double a60 = a51 - a50;
    wk[29] = a60;
    const double a61 = a60*a54;
    wk[30] = a61;
    pd[206] = a61;
    const double a62 = a44 - a45;
    wk[31] = a62;
    const double a63 = a62*a54;
    wk[32] = a63;
    pd[207] = a63;
    const double a64 = a40*p[56];
    wk[33] = a64;
    const double a65 = a64*p[52];
    wk[34] = a65;
    pd[225] = a65;
    const double a66 = a64*p[53];
    wk[35] = a66;
    pd[226] = a66;
    const double a67 = a64*p[54];
    wk[36] = a67;
    pd[227] = a67;
    const double a68 = (p[56]*p[56]*p[56]);
    wk[37] = a68;
    const double a69 = p[57]/a68;
    pd[228] = 12.362363368326191*a69;
    pd[246] = 485.51881851337106*a69;
    const double a70 = 0.43393589511071928*a18;
    wk[38] = a70;
    const double a71 = a70*p[52];
    wk[39] = a71;
    pd[243] = a71;
    const double a72 = a70*p[53];
    wk[40] = a72;
    pd[244] = a72;
    const double a73 = a70*p[54];
    wk[41] = a73;
    pd[245] = a73;
    const double a74 = 0.78299175603962579*p[67];
    wk[42] = a74;
    const double a75 = a74*p[61];
    wk[43] = a75;
    pd[259] = a75;
    const double a76 = a74*p[62];
    wk[44] = a76;
    pd[260] = a76;
    const double a77 = a74*p[63];
    wk[45] = a77;
    pd[261] = a77;
    const double a78 = p[64]*p[62];
    const double a79 = p[65]*p[61];
    pd[20] = a74*a78 - a74*a79;
    const double a80 = 0.43393589511071928*p[67];
    wk[46] = a80;
    pd[21] = a78*a80 - a79*a80;
    const double a81 = a80*p[61];
    wk[47] = a81;
    pd[280] = a81;
    const double a82 = a80*p[62];
    wk[48] = a82;
    pd[281] = a82;
    const double a83 = a80*p[63];
    wk[49] = a83;
    pd[282] = a83;
    const double a84 = p[64]*p[63];
    const double a85 = p[66]*p[61];
    pd[26] = a74*a84 - a74*a85;
    pd[27] = a84*a80 - a85*a80;
    const double a86 = p[65]*p[63];
    const double a87 = p[66]*p[62];
    pd[32] = a86*a74 - a87*a74;
    pd[33] = a86*a80 - a87*a80;
    const double a88 = 1.0/p[68];
    const double a89 = a88*p[61];
    wk[50] = a89;
    pd[265] = a89;
    const double a90 = a88*p[62];
    wk[51] = a90;
    pd[266] = a90;
    const double a91 = a88*p[63];
    wk[52] = a91;
    pd[267] = a91;
    const double a92 = 1.0*p[67];
    wk[53] = a92;
    const double a93 = a92*a90*p[63] + a25*p[65]*p[66];
    wk[54] = a93;
    pd[101] = a93;
    const double a94 = a92*a88;
    wk[55] = a94;
    const double a95 = a94*(p[61]*p[61]) + a25*(p[64]*p[64]);
    wk[56] = a95;
    pd[60] = a95;
    const double a96 = a94*(p[62]*p[62]) + a25*(p[65]*p[65]);
    wk[57] = a96;
    pd[91] = a96;
    const double a97 = a94*(p[63]*p[63]) + a25*(p[66]*p[66]);
    wk[58] = a97;
    pd[111] = a97;
    const double a98 = a86 - a87;
    wk[59] = a98;
    const double a99 = a98*a88;
    wk[60] = a99;
    pd[251] = a99;
    const double a100 = a85 - a84;
    wk[61] = a100;
    const double a101 = a100*a88;
    wk[62] = a101;
    pd[252] = a101;
    const double a102 = a78 - a79;
    wk[63] = a102;
    const double a103 = a102*a88;
    wk[64] = a103;
    pd[253] = a103;
    const double a104 = a74*p[68];
    wk[65] = a104;
    const double a105 = a104*p[64];
    wk[66] = a105;
    pd[271] = a105;
    const double a106 = a104*p[65];
    wk[67] = a106;
    pd[272] = a106;
    const double a107 = a104*p[66];
    wk[68] = a107;
    pd[273] = a107;
    const double a108 = (p[68]*p[68]*p[68]);
    wk[69] = a108;
    const double a109 = p[69]/a108;
    pd[274] = 12.362363368326191*a109;
    pd[292] = 485.51881851337106*a109;
    const double a110 = 0.43393589511071928*a24;
    wk[70] = a110;
    const double a111 = a110*p[64];
    wk[71] = a111;
    pd[289] = a111;
    const double a112 = a110*p[65];
    wk[72] = a112;
    pd[290] = a112;
    const double a113 = a110*p[66];
    wk[73] = a113;
    pd[291] = a113;
    const double a114 = 0.78299175603962579*p[79];
    wk[74] = a114;
    const double a115 = a114*p[73];
    wk[75] = a115;
    pd[305] = a115;
    const double a116 = a114*p[74];
    wk[76] = a116;
    pd[306] = a116;
    const double a117 = a114*p[75];
    wk[77] = a117;
    pd[307] = a117;
    const double a118 = p[76]*p[74];
    const double a119 = p[77]*p[73];
    pd[22] = a118*a114 - a119*a114;
    const double a120 = 0.43393589511071928*p[79];
    wk[78] = a120;
    pd[23] = a118*a120 - a119*a120;
    const double a121 = a120*p[73];
    wk[79] = a121;
    pd[326] = a121;
    const double a122 = a120*p[74];
    wk[80] = a122;
    pd[327] = a122;
    const double a123 = a120*p[75];
    wk[81] = a123;
    pd[328] = a123;
    const double a124 = p[76]*p[75];
    const double a125 = p[78]*p[73];
    pd[28] = a114*a124 - a125*a114;
    pd[29] = a120*a124 - a125*a120;
    const double a126 = p[77]*p[75];
    const double a127 = p[78]*p[74];
    pd[34] = a126*a114 - a127*a114;
    pd[35] = a120*a126 - a120*a127;
    const double a128 = 1.0/p[80];
    const double a129 = a128*p[73];
    wk[82] = a129;
    pd[311] = a129;
    const double a130 = a128*p[74];
    wk[83] = a130;
    pd[312] = a130;
    const double a131 = a128*p[75];
    wk[84] = a131;
    pd[313] = a131;
    const double a132 = a126 - a127;
    wk[85] = a132;
    const double a133 = a128*a132;
    wk[86] = a133;
    pd[297] = a133;
    const double a134 = a125 - a124;
    wk[87] = a134;
    const double a135 = a134*a128;
    wk[88] = a135;
    pd[298] = a135;
    const double a136 = a118 - a119;
    wk[89] = a136;
    const double a137 = a136*a128;
    wk[90] = a137;
    pd[299] = a137;
    const double a138 = 0.78299175603962579*a30;
    wk[91] = a138;
    const double a139 = a138*p[76];
    wk[92] = a139;
    pd[317] = a139;
    const double a140 = a138*p[77];
    wk[93] = a140;
    pd[318] = a140;
    const double a141 = a138*p[78];
    wk[94] = a141;
    pd[319] = a141;
    const double a142 = (p[80]*p[80]*p[80]);
    wk[95] = a142;
    const double a143 = p[81]/a142;
    pd[320] = 12.362363368326191*a143;
    pd[338] = 485.51881851337106*a143;
    const double a144 = (a135*p[71] + a133*p[70]) + a137*p[72];
    wk[96] = a144;
    const double a145 = 0.86787179022143857*a144*a30;
    wk[97] = a145;
    pd[325] = a145;
    const double a146 = 1.5659835120792516*a144;
    wk[98] = a146;
    const double a147 = a146*a30;
    wk[99] = a147;
    pd[301] = a147;
    const double a148 = 0.43393589511071928*a30;
    wk[100] = a148;
    const double a149 = a148*p[76];
    wk[101] = a149;
    pd[335] = a149;
    const double a150 = a148*p[77];
    wk[102] = a150;
    pd[336] = a150;
    const double a151 = a148*p[78];
    wk[103] = a151;
    pd[337] = a151;
    const double a152 = 1.0*p[55];
    wk[104] = a152;
    const double a153 = a152*a54;
    wk[105] = a153;
    const double a154 = a19*(p[52]*p[52]) + a153*(p[49]*p[49]);
    wk[106] = a154;
    pd[57] = a154;
    const double a155 = a19*(p[53]*p[53]) + a153*(p[50]*p[50]);
    wk[107] = a155;
    pd[88] = a155;
    const double a156 = a19*(p[54]*p[54]) + a153*(p[51]*p[51]);
    wk[108] = a156;
    pd[108] = a156;
    const double a157 = a19*p[53];
    wk[109] = a157;
    const double a158 = a157*p[52] + a152*a55*p[50];
    wk[110] = a158;
    pd[67] = a158;
    const double a159 = a152*p[51];
    const double a160 = a157*p[54] + a159*a56;
    wk[111] = a160;
    pd[98] = a160;
    const double a161 = a19*p[54];
    wk[112] = a161;
    const double a162 = a159*a55 + a161*p[52];
    wk[113] = a162;
    pd[78] = a162;
    const double a163 = 1.0*p[79];
    wk[114] = a163;
    const double a164 = a128*a163;
    wk[115] = a164;
    const double a165 = a164*(p[73]*p[73]) + a31*(p[76]*p[76]);
    wk[116] = a165;
    pd[63] = a165;
    const double a166 = a164*(p[74]*p[74]) + a31*(p[77]*p[77]);
    wk[117] = a166;
    pd[94] = a166;
    const double a167 = a164*(p[75]*p[75]) + a31*(p[78]*p[78]);
    wk[118] = a167;
    pd[114] = a167;
    const double a168 = a31*p[76];
    wk[119] = a168;
    const double a169 = a168*p[77] + a129*a163*p[74];
    wk[120] = a169;
    pd[73] = a169;
    const double a170 = a92*a89;
    const double a171 = a25*p[64];
    const double a172 = a170*p[62] + a171*p[65];
    wk[121] = a172;
    pd[70] = a172;
    const double a173 = a170*p[63] + a171*p[66];
    wk[122] = a173;
    pd[81] = a173;
    const double a174 = a163*p[75];
    const double a175 = a31*p[78];
    wk[123] = a175;
    const double a176 = a129*a174 + a175*p[76];
    wk[124] = a176;
    pd[84] = a176;
    const double a177 = a130*a174 + a175*p[77];
    wk[125] = a177;
    pd[104] = a177;
    const double a178 = a58*a40;
    const double a179 = a178;
    wk[126] = a179;
    const double a180 = a179*a23;
    wk[127] = a180;
    pd[117] = a180;
    const double a181 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    wk[128] = a181;
    const double a182 = a178*a181;
    wk[129] = a182;
    pd[216] = a182;
    const double a183 = a40*a60;
    const double a184 = a183*a181;
    wk[130] = a184;
    pd[217] = a184;
    const double a185 = a183;
    wk[131] = a185;
    const double a186 = a185*a23;
    wk[132] = a186;
    pd[123] = a186;
    const double a187 = a40*a62;
    const double a188 = a187*a181;
    wk[133] = a188;
    pd[218] = a188;
    const double a189 = a187;
    wk[134] = a189;
    const double a190 = a189*a23;
    wk[135] = a190;
    pd[130] = a190;
    const double a191 = a58*a46;
    const double a192 = a181*a191;
    wk[136] = a192;
    pd[237] = a192;
    const double a193 = a191;
    wk[137] = a193;
    const double a194 = a193*a22;
    wk[138] = a194;
    pd[118] = a194;
    const double a195 = a60*a46;
    const double a196 = a181*a195;
    wk[139] = a196;
    pd[238] = a196;
    const double a197 = a195;
    wk[140] = a197;
    const double a198 = a197*a22;
    wk[141] = a198;
    pd[124] = a198;
    const double a199 = a62*a46;
    const double a200 = a181*a199;
    wk[142] = a200;
    pd[239] = a200;
    const double a201 = a199;
    wk[143] = a201;
    const double a202 = a201*a22;
    wk[144] = a202;
    pd[131] = a202;
    const double a203 = a98*a74;
    const double a204 = a203;
    wk[145] = a204;
    const double a205 = a204*a29;
    wk[146] = a205;
    pd[119] = a205;
    const double a206 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    wk[147] = a206;
    const double a207 = a203*a206;
    wk[148] = a207;
    pd[262] = a207;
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
    const double a19 = wk[4];
    const double a22 = wk[5];
    const double a23 = wk[6];
    const double a24 = wk[7];
    const double a25 = wk[8];
    const double a28 = wk[9];
    const double a29 = wk[10];
    const double a31 = wk[11];
    const double a34 = wk[12];
    const double a35 = wk[13];
    const double a41 = wk[18];
    const double a42 = wk[19];
    const double a43 = wk[20];
    const double a47 = wk[21];
    const double a48 = wk[22];
    const double a49 = wk[23];
    const double a55 = wk[24];
    const double a56 = wk[25];
    const double a57 = wk[26];
    const double a58 = wk[27];
    const double a59 = wk[28];
    const double a60 = wk[29];
    const double a61 = wk[30];
    const double a62 = wk[31];
    const double a63 = wk[32];
    const double a64 = wk[33];
    const double a65 = wk[34];
    const double a66 = wk[35];
    const double a67 = wk[36];
    const double a70 = wk[38];
    const double a71 = wk[39];
    const double a72 = wk[40];
    const double a73 = wk[41];
    const double a74 = wk[42];
    const double a75 = wk[43];
    const double a76 = wk[44];
    const double a77 = wk[45];
    const double a80 = wk[46];
    const double a81 = wk[47];
    const double a82 = wk[48];
    const double a83 = wk[49];
    const double a89 = wk[50];
    const double a90 = wk[51];
    const double a91 = wk[52];
    const double a92 = wk[53];
    const double a93 = wk[54];
    const double a94 = wk[55];
    const double a95 = wk[56];
    const double a96 = wk[57];
    const double a97 = wk[58];
    const double a98 = wk[59];
    const double a99 = wk[60];
    const double a100 = wk[61];
    const double a101 = wk[62];
    const double a102 = wk[63];
    const double a103 = wk[64];
    const double a104 = wk[65];
    const double a105 = wk[66];
    const double a106 = wk[67];
    const double a107 = wk[68];
    const double a110 = wk[70];
    const double a111 = wk[71];
    const double a112 = wk[72];
    const double a113 = wk[73];
    const double a114 = wk[74];
    const double a115 = wk[75];
    const double a116 = wk[76];
    const double a117 = wk[77];
    const double a120 = wk[78];
    const double a121 = wk[79];
    const double a122 = wk[80];
    const double a123 = wk[81];
    const double a129 = wk[82];
    const double a130 = wk[83];
    const double a131 = wk[84];
    const double a132 = wk[85];
    const double a133 = wk[86];
    const double a134 = wk[87];
    const double a135 = wk[88];
    const double a136 = wk[89];
    const double a137 = wk[90];
    const double a138 = wk[91];
    const double a139 = wk[92];
    const double a140 = wk[93];
    const double a141 = wk[94];
    const double a144 = wk[96];
    const double a145 = wk[97];
    const double a146 = wk[98];
    const double a147 = wk[99];
    const double a148 = wk[100];
    const double a149 = wk[101];
    const double a150 = wk[102];
    const double a151 = wk[103];
    const double a152 = wk[104];
    const double a153 = wk[105];
    const double a154 = wk[106];
    const double a155 = wk[107];
    const double a156 = wk[108];
    const double a157 = wk[109];
    const double a158 = wk[110];
    const double a160 = wk[111];
    const double a162 = wk[113];
    const double a163 = wk[114];
    const double a164 = wk[115];
    const double a165 = wk[116];
    const double a166 = wk[117];
    const double a167 = wk[118];
    const double a169 = wk[120];
    const double a172 = wk[121];
    const double a173 = wk[122];
    const double a176 = wk[124];
    const double a177 = wk[125];
    const double a179 = wk[126];
    const double a180 = wk[127];
    const double a181 = wk[128];
    const double a182 = wk[129];
    const double a184 = wk[130];
    const double a185 = wk[131];
    const double a186 = wk[132];
    const double a188 = wk[133];
    const double a189 = wk[134];
    const double a190 = wk[135];
    const double a192 = wk[136];
    const double a193 = wk[137];
    const double a194 = wk[138];
    const double a196 = wk[139];
    const double a197 = wk[140];
    const double a198 = wk[141];
    const double a200 = wk[142];
    const double a201 = wk[143];
    const double a202 = wk[144];
    const double a204 = wk[145];
    const double a205 = wk[146];
    const double a206 = wk[147];
    const double a207 = wk[148];
    const double a208 = a74*a100;
    const double a209 = a208*a206;
    pd[263] = a209;
    const double a210 = a208;
    wk[149] = a210;
    const double a211 = a210*a29;
    pd[125] = a211;
    const double a212 = a74*a102;
    const double a213 = a212*a206;
    pd[264] = a213;
    const double a214 = a212;
    wk[150] = a214;
    const double a215 = a214*a29;
    pd[132] = a215;
    const double a216 = a98*a80;
    const double a217 = a206*a216;
    pd[283] = a217;
    const double a218 = a216;
    wk[151] = a218;
    const double a219 = a218*a28;
    pd[120] = a219;
    const double a220 = a100*a80;
    const double a221 = a206*a220;
    pd[284] = a221;
    const double a222 = a220;
    wk[152] = a222;
    const double a223 = a222*a28;
    pd[126] = a223;
    const double a224 = a102*a80;
    const double a225 = a206*a224;
    pd[285] = a225;
    const double a226 = a224;
    wk[153] = a226;
    const double a227 = a226*a28;
    pd[133] = a227;
    const double a228 = a132*a114;
    const double a229 = a228;
    wk[154] = a229;
    const double a230 = a229*a35;
    pd[121] = a230;
    const double a231 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    wk[155] = a231;
    const double a232 = a231*a228;
    pd[308] = a232;
    const double a233 = a134*a114;
    const double a234 = a233*a231;
    pd[309] = a234;
    const double a235 = a233;
    wk[156] = a235;
    const double a236 = a235*a35;
    pd[127] = a236;
    const double a237 = a136*a114;
    const double a238 = a237*a231;
    pd[310] = a238;
    const double a239 = a237;
    wk[157] = a239;
    const double a240 = a239*a35;
    pd[134] = a240;
    const double a241 = a120*a132;
    const double a242 = a231*a241;
    pd[329] = a242;
    const double a243 = a241;
    wk[158] = a243;
    const double a244 = a34*a243;
    const double a245 = ((a95 + a165) + (a154 + p[0])) + ((a164*(a132*a132) + a94*(a98*a98)) + a153*(a58*a58)) - (((a244*a243 + a179*a180) + (a193*a194 + a204*a205)) + (a218*a219 + a229*a230));
    if (!(a245 > 0.0) || !isfinite(a245)) return 2;
    pd[122] = a244;
    const double a246 = 1.0/a245;
    wk[159] = a246;
    pd[38] = a246;
    const double a247 = a134*a120;
    const double a248 = a231*a247;
    pd[330] = a248;
    const double a249 = a247;
    wk[160] = a249;
    const double a250 = a34*a249;
    pd[128] = a250;
    const double a251 = a136*a120;
    const double a252 = a231*a251;
    pd[331] = a252;
    const double a253 = a251;
    wk[161] = a253;
    const double a254 = a34*a253;
    pd[135] = a254;
    const double a255 = a152*a58;
    const double a256 = ((a162 + a176) + (a173 + a255*a63)) + (a136*a163*a133 + a92*a99*a102) - (((a254*a243 + a179*a190) + (a193*a202 + a204*a215)) + (a218*a227 + a229*a240));
    wk[162] = a256;
    pd[47] = a256;
    const double a257 = a256*a246;
    pd[136] = a257;
    const double a258 = a163*a135;
    const double a259 = a92*a101;
    const double a260 = ((a169 + a172) + (a158 + a258*a132)) + (a259*a98 + a61*a255) - (((a250*a243 + a179*a186) + (a193*a198 + a204*a211)) + (a218*a223 + a229*a236));
    wk[163] = a260;
    pd[41] = a260;
    const double a261 = a260*a246;
    const double a262 = ((a166 + a96) + (a155 + p[0])) + ((a164*(a134*a134) + a94*(a100*a100)) + a153*(a60*a60)) - (((a250*a249 + a260*a261) + (a185*a186 + a197*a198)) + ((a210*a211 + a222*a223) + a235*a236));
    if (!(a262 > 0.0) || !isfinite(a262)) return 2;
    pd[129] = a261;
    const double a263 = 1.0/a262;
    pd[43] = a263;
    const double a264 = ((a93 + a177) + (a160 + a136*a258)) + (a259*a102 + a152*a63*a60) - (((a254*a249 + a260*a257) + (a185*a190 + a197*a202)) + ((a210*a215 + a222*a227) + a235*a240));
    pd[45] = a264;
    const double a265 = a264*a263;
    const double a266 = ((a97 + a167) + (a156 + p[0])) + ((a164*(a136*a136) + a94*(a102*a102)) + a153*(a62*a62)) - (((a254*a253 + a256*a257) + (a264*a265 + a189*a190)) + ((a201*a202 + a214*a215) + (a226*a227 + a239*a240)));
    if (!(a266 > 0.0) || !isfinite(a266)) return 2;
    pd[137] = a265;
    const double a267 = 1.0/a266;
    pd[49] = a267;
    const double a268 = p[19]*p[13];
    wk[164] = a268;
    const double a269 = a268 + p[17]*p[13];
    wk[165] = a269;
    const double a270 = a269*a17;
    wk[166] = a270;
    pd[144] = a270;
    const double a271 = p[17]*p[15];
    wk[167] = a271;
    const double a272 = a271 + p[19]*p[15];
    wk[168] = a272;
    const double a273 = a272*a17;
    wk[169] = a273;
    pd[175] = a273;
    const double a274 = (a61*p[47] + a63*p[48]) + a59*p[46];
    wk[170] = a274;
    const double a275 = a18*a274;
    const double a276 = 1.5659835120792516*a275;
    pd[209] = a276;
    const double a277 = 0.86787179022143857*a275;
    pd[233] = a277;
    const double a278 = (a101*p[59] + a99*p[58]) + a103*p[60];
    wk[171] = a278;
    const double a279 = 1.5659835120792516*a278;
    const double a280 = a279*a24;
    pd[255] = a280;
    const double a281 = 0.86787179022143857*a278;
    const double a282 = a281*a24;
    pd[279] = a282;
    const double a283 = p[17]*p[14];
    wk[172] = a283;
    const double a284 = p[19]*p[14];
    wk[173] = a284;
    const double a285 = a283 + a284;
    wk[174] = a285;
    const double a286 = a285*a17;
    wk[175] = a286;
    pd[160] = a286;
    const double a287 = p[29]*p[26];
    wk[176] = a287;
    const double a288 = p[31]*p[26];
    wk[177] = a288;
    const double a289 = a287 + a288;
    wk[178] = a289;
    const double a290 = a289*a16;
    wk[179] = a290;
    pd[161] = a290;
    const double a291 = p[41]*p[38];
    wk[180] = a291;
    const double a292 = p[43]*p[38];
    wk[181] = a292;
    const double a293 = a291 + a292;
    wk[182] = a293;
    const double a294 = a293*a15;
    wk[183] = a294;
    pd[162] = a294;
    const double a295 = p[29]*p[27];
    wk[184] = a295;
    const double a296 = p[31]*p[27];
    wk[185] = a296;
    const double a297 = a295 + a296;
    wk[186] = a297;
    const double a298 = a297*a16;
    wk[187] = a298;
    pd[176] = a298;
    const double a299 = p[41]*p[39];
    wk[188] = a299;
    const double a300 = p[43]*p[39];
    wk[189] = a300;
    const double a301 = a299 + a300;
    wk[190] = a301;
    const double a302 = a301*a15;
    wk[191] = a302;
    pd[177] = a302;
    const double a303 = (a57*p[48] + a56*p[47]) + a55*p[46];
    wk[192] = a303;
    const double a304 = a303*a64;
    const double a305 = p[55]*(p[56]*p[56]);
    wk[193] = a305;
    const double a306 = 0.56882574370991079*a305;
    const double a307 = -(a304 + a306);
    const double a308 = a307*a55 - a181*a65;
    pd[202] = a308;
    const double a309 = a307*a56 - a181*a66;
    pd[203] = a309;
    const double a310 = a307*a57 - a181*a67;
    pd[204] = a310;
    const double a311 = a59*a307;
    pd[222] = a311;
    const double a312 = a61*a307;
    pd[223] = a312;
    const double a313 = a63*a307;
    pd[224] = a313;
    const double a314 = a274*p[55];
    const double a315 = 1.5659835120792516*a314;
    pd[58] = (a59*a308 + a55*(a311 + a315*p[49])) + p[52]*(a276*p[52] - a182);
    const double a316 = a312 + a315*p[50];
    const double a317 = a276*p[53] - a184;
    pd[68] = (a59*a309 + a55*a316) + a317*p[52];
    pd[89] = (a61*a309 + a56*a316) + a317*p[53];
    const double a318 = a314*p[51];
    const double a319 = a313 + 1.5659835120792516*a318;
    const double a320 = a276*p[54] - a188;
    pd[79] = (a59*a310 + a55*a319) + a320*p[52];
    pd[99] = (a61*a310 + a56*a319) + a320*p[53];
    pd[109] = (a63*a310 + a57*a319) + a320*p[54];
    const double a321 = a304 + a306;
    const double a322 = a321*p[52] - a181*a41;
    wk[194] = a322;
    const double a323 = a322*a23;
    wk[195] = a323;
    pd[147] = a323;
    const double a324 = a321*p[53] - a181*a42;
    wk[196] = a324;
    const double a325 = a324*a23;
    wk[197] = a325;
    pd[163] = a325;
    const double a326 = a321*p[54] - a181*a43;
    wk[198] = a326;
    const double a327 = a326*a23;
    wk[199] = a327;
    pd[178] = a327;
    const double a328 = a303*a70;
    const double a329 = 0.090766786886386966*a305;
    const double a330 = -(a328 + a329);
    const double a331 = a330*a55 - a181*a71;
    pd[230] = a331;
    const double a332 = a330*a56 - a181*a72;
    pd[231] = a332;
    const double a333 = a330*a57 - a181*a73;
    pd[232] = a333;
    const double a334 = a59*a330;
    pd[240] = a334;
    const double a335 = 0.86787179022143857*a314;
    pd[59] = (a59*a331 + a55*(a334 + a335*p[49])) + p[52]*(a277*p[52] - a192);
    const double a336 = a61*a330;
    pd[241] = a336;
    const double a337 = a63*a330;
    pd[242] = a337;
    const double a338 = a336 + a335*p[50];
    const double a339 = a277*p[53] - a196;
    pd[69] = (a59*a332 + a55*a338) + a339*p[52];
    pd[90] = (a61*a332 + a56*a338) + a339*p[53];
    const double a340 = a337 + 0.86787179022143857*a318;
    const double a341 = a277*p[54] - a200;
    pd[80] = (a59*a333 + a55*a340) + a341*p[52];
    pd[100] = (a61*a333 + a56*a340) + a341*p[53];
    pd[110] = (a63*a333 + a57*a340) + a341*p[54];
    const double a342 = a328 + a329;
    const double a343 = a342*p[52] - a181*a47;
    wk[200] = a343;
    const double a344 = a343*a22;
    wk[201] = a344;
    pd[148] = a344;
    const double a345 = a342*p[53] - a181*a48;
    wk[202] = a345;
    const double a346 = a345*a22;
    wk[203] = a346;
    pd[164] = a346;
    const double a347 = a342*p[54] - a181*a49;
    wk[204] = a347;
    const double a348 = a347*a22;
    wk[205] = a348;
    pd[179] = a348;
    const double a349 = (a91*p[60] + a90*p[59]) + a89*p[58];
    wk[206] = a349;
    const double a350 = a349*a104;
    const double a351 = p[67]*(p[68]*p[68]);
    wk[207] = a351;
    const double a352 = 0.56882574370991079*a351;
    const double a353 = -(a350 + a352);
    const double a354 = a353*a89 - a105*a206;
    pd[248] = a354;
    const double a355 = a353*a90 - a106*a206;
    pd[249] = a355;
    const double a356 = a353*a91 - a107*a206;
    pd[250] = a356;
    const double a357 = a99*a353;
    pd[268] = a357;
    const double a358 = a279*p[67];
    pd[61] = (a99*a354 + a89*(a357 + a358*p[61])) + p[64]*(a280*p[64] - a207);
    const double a359 = a101*a353;
    pd[269] = a359;
    const double a360 = a103*a353;
    pd[270] = a360;
    const double a361 = a359 + a358*p[62];
    const double a362 = a280*p[65] - a209;
    pd[71] = (a99*a355 + a361*a89) + a362*p[64];
    pd[92] = (a101*a355 + a361*a90) + a362*p[65];
    const double a363 = a360 + a358*p[63];
    const double a364 = a280*p[66] - a213;
    pd[82] = (a99*a356 + a363*a89) + a364*p[64];
    pd[102] = (a101*a356 + a363*a90) + a364*p[65];
    pd[112] = (a103*a356 + a363*a91) + a364*p[66];
    const double a365 = a350 + a352;
    const double a366 = a365*p[64] - a206*a75;
    wk[208] = a366;
    const double a367 = a366*a29;
    wk[209] = a367;
    pd[149] = a367;
    const double a368 = a365*p[65] - a206*a76;
    wk[210] = a368;
    const double a369 = a368*a29;
    wk[211] = a369;
    pd[165] = a369;
    const double a370 = a365*p[66] - a206*a77;
    wk[212] = a370;
    const double a371 = a370*a29;
    wk[213] = a371;
    pd[180] = a371;
    const double a372 = a349*a110;
    const double a373 = 0.090766786886386966*a351;
    const double a374 = -(a372 + a373);
    const double a375 = a374*a89 - a111*a206;
    pd[276] = a375;
    const double a376 = a374*a90 - a112*a206;
    pd[277] = a376;
    const double a377 = a374*a91 - a113*a206;
    pd[278] = a377;
    const double a378 = a99*a374;
    pd[286] = a378;
    const double a379 = a281*p[67];
    pd[62] = (a99*a375 + a89*(a378 + a379*p[61])) + p[64]*(a282*p[64] - a217);
    const double a380 = a101*a374;
    pd[287] = a380;
    const double a381 = a103*a374;
    pd[288] = a381;
    const double a382 = a380 + a379*p[62];
    const double a383 = a282*p[65] - a221;
    pd[72] = (a99*a376 + a382*a89) + a383*p[64];
    pd[93] = (a101*a376 + a382*a90) + a383*p[65];
    const double a384 = a381 + a379*p[63];
    const double a385 = a282*p[66] - a225;
    pd[83] = (a99*a377 + a384*a89) + a385*p[64];
    pd[103] = (a101*a377 + a384*a90) + a385*p[65];
    pd[113] = (a103*a377 + a384*a91) + a385*p[66];
    const double a386 = a372 + a373;
    const double a387 = a386*p[64] - a206*a81;
    wk[214] = a387;
    const double a388 = a387*a28;
    wk[215] = a388;
    pd[150] = a388;
    const double a389 = a386*p[65] - a206*a82;
    wk[216] = a389;
    const double a390 = a389*a28;
    wk[217] = a390;
    pd[166] = a390;
    const double a391 = a386*p[66] - a206*a83;
    wk[218] = a391;
    const double a392 = a391*a28;
    wk[219] = a392;
    pd[181] = a392;
    const double a393 = (a131*p[72] + a130*p[71]) + a129*p[70];
    wk[220] = a393;
    const double a394 = a393*a138;
    const double a395 = p[79]*(p[80]*p[80]);
    wk[221] = a395;
    const double a396 = 0.56882574370991079*a395;
    const double a397 = -(a394 + a396);
    const double a398 = a129*a397 - a231*a139;
    pd[294] = a398;
    const double a399 = a130*a397 - a231*a140;
    pd[295] = a399;
    const double a400 = a131*a397 - a231*a141;
    pd[296] = a400;
    const double a401 = a133*a397;
    pd[314] = a401;
    const double a402 = a146*p[79];
    pd[64] = (a129*(a401 + a402*p[73]) + a133*a398) + p[76]*(a147*p[76] - a232);
    const double a403 = a135*a397;
    pd[315] = a403;
    const double a404 = a137*a397;
    pd[316] = a404;
    const double a405 = a403 + a402*p[74];
    const double a406 = a147*p[77] - a234;
    pd[74] = (a129*a405 + a133*a399) + a406*p[76];
    pd[95] = (a130*a405 + a135*a399) + a406*p[77];
    const double a407 = a404 + a402*p[75];
    const double a408 = a147*p[78] - a238;
    pd[85] = (a129*a407 + a133*a400) + a408*p[76];
    pd[105] = (a130*a407 + a135*a400) + a408*p[77];
    pd[115] = (a131*a407 + a137*a400) + a408*p[78];
    const double a409 = a394 + a396;
    const double a410 = a409*p[76] - a231*a115;
    wk[222] = a410;
    const double a411 = a410*a35;
    wk[223] = a411;
    pd[151] = a411;
    const double a412 = a409*p[77] - a231*a116;
    wk[224] = a412;
    const double a413 = a412*a35;
    wk[225] = a413;
    pd[167] = a413;
    const double a414 = a409*p[78] - a231*a117;
    wk[226] = a414;
    const double a415 = a414*a35;
    wk[227] = a415;
    pd[182] = a415;
    const double a416 = a393*a148;
    const double a417 = 0.090766786886386966*a395;
    const double a418 = -(a416 + a417);
    const double a419 = a129*a418 - a231*a149;
    pd[322] = a419;
    const double a420 = a130*a418 - a231*a150;
    pd[323] = a420;
    const double a421 = a131*a418 - a231*a151;
    pd[324] = a421;
    const double a422 = a133*a418;
    pd[332] = a422;
    const double a423 = a135*a418;
    pd[333] = a423;
    const double a424 = a137*a418;
    pd[334] = a424;
    const double a425 = a144*p[73];
    wk[228] = a425;
    const double a426 = 0.86787179022143857*p[79];
    pd[65] = (a129*(a422 + a425*a426) + a133*a419) + p[76]*(a145*p[76] - a242);
    const double a427 = a144*p[74];
    const double a428 = a423 + a427*a426;
    const double a429 = a145*p[77] - a248;
    pd[75] = (a129*a428 + a133*a420) + a429*p[76];
    pd[96] = (a130*a428 + a135*a420) + a429*p[77];
    const double a430 = a144*p[75];
    wk[229] = a430;
    const double a431 = a424 + a430*a426;
    const double a432 = a145*p[78] - a252;
    pd[86] = (a129*a431 + a133*a421) + a432*p[76];
    pd[106] = (a130*a431 + a135*a421) + a432*p[77];
    pd[116] = (a131*a431 + a137*a421) + a432*p[78];
    const double a433 = a416 + a417;
    const double a434 = a433*p[76] - a231*a121;
    wk[230] = a434;
    const double a435 = a34*a434;
    wk[231] = a435;
    pd[152] = a435;
    const double a436 = a433*p[77] - a231*a122;
    wk[232] = a436;
    const double a437 = a34*a436;
    wk[233] = a437;
    pd[168] = a437;
    const double a438 = a433*p[78] - a231*a123;
    wk[234] = a438;
    const double a439 = a438*a34;
    wk[235] = a439;
    pd[183] = a439;
    const double a440 = a231*a163;
    wk[236] = a440;
    const double a441 = a134*a440;
    wk[237] = a441;
    const double a442 = a144*a31*p[77];
    wk[238] = a442;
    const double a443 = a441 - a442;
    const double a444 = a25*a349;
    wk[239] = a444;
    const double a445 = 0.5*a351;
    wk[240] = a445;
    const double a446 = a444 + a445;
    wk[241] = a446;
    const double a447 = a92*a206;
    wk[242] = a447;
    const double a448 = a446*p[65] - a447*p[62];
    const double a449 = a393*a31;
    wk[243] = a449;
    const double a450 = 0.5*a395;
    wk[244] = a450;
    const double a451 = a449 + a450;
    wk[245] = a451;
    const double a452 = a451*p[77] - a440*p[74];
    const double a453 = a19*a303;
    wk[246] = a453;
    const double a454 = 0.5*a305;
    wk[247] = a454;
    const double a455 = a453 + a454;
    wk[248] = a455;
    const double a456 = a152*a181;
    wk[249] = a456;
    const double a457 = a455*p[53] - a456*p[50];
    const double a458 = -(a453 + a454);
    wk[250] = a458;
    const double a459 = a152*a274;
    wk[251] = a459;
    const double a460 = a61*a458 + a459*p[50];
    const double a461 = a456*a60;
    wk[252] = a461;
    const double a462 = a157*a274;
    wk[253] = a462;
    const double a463 = a461 - a462;
    const double a464 = -(a444 + a445);
    wk[254] = a464;
    const double a465 = a92*a278;
    wk[255] = a465;
    const double a466 = a101*a464 + a465*p[62];
    const double a467 = a447*a100;
    wk[256] = a467;
    const double a468 = a278*a25;
    wk[257] = a468;
    const double a469 = a468*p[65];
    wk[258] = a469;
    const double a470 = a467 - a469;
    const double a471 = -(a449 + a450);
    wk[259] = a471;
    const double a472 = a163*a427 + a135*a471;
    pd[36] = (((p[3] + a129*a443) + (a99*a448 + a133*a452)) + ((a59*a457 + a460*p[52]) + (a463*a55 + a466*p[64]))) + (a470*a89 + a472*p[76]) - (((a437*a243 + a179*a325) + (a193*a346 + a204*a369)) + (a218*a390 + a229*a413));
    pd[40] = (((a130*a443 + a135*a452) + (a101*a448 + a61*a457)) + ((a460*p[53] + a463*a56) + (a466*p[65] + a470*a90))) + a472*p[77] - (((a437*a249 + a185*a325) + (a197*a346 + a210*a369)) + (a222*a390 + a235*a413));
    pd[46] = (((a131*a443 + a63*a457) + (a103*a448 + a137*a452)) + ((a460*p[54] + a463*a57) + (a466*p[66] + a470*a91))) + a472*p[78] - (((p[1] + a437*a253) + (a189*a325 + a201*a346)) + ((a214*a369 + a226*a390) + a239*a413));
    return 0;
}

/* part 3 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a19 = wk[4];
    const double a25 = wk[8];
    const double a31 = wk[11];
    const double a36 = wk[14];
    const double a37 = wk[15];
    const double a38 = wk[16];
    const double a39 = wk[17];
    const double a55 = wk[24];
    const double a56 = wk[25];
    const double a57 = wk[26];
    const double a58 = wk[27];
    const double a59 = wk[28];
    const double a61 = wk[30];
    const double a62 = wk[31];
    const double a63 = wk[32];
    const double a68 = wk[37];
    const double a89 = wk[50];
    const double a90 = wk[51];
    const double a91 = wk[52];
    const double a98 = wk[59];
    const double a99 = wk[60];
    const double a101 = wk[62];
    const double a102 = wk[63];
    const double a103 = wk[64];
    const double a108 = wk[69];
    const double a129 = wk[82];
    const double a130 = wk[83];
    const double a131 = wk[84];
    const double a132 = wk[85];
    const double a133 = wk[86];
    const double a135 = wk[88];
    const double a136 = wk[89];
    const double a137 = wk[90];
    const double a142 = wk[95];
    const double a144 = wk[96];
    const double a161 = wk[112];
    const double a163 = wk[114];
    const double a168 = wk[119];
    const double a175 = wk[123];
    const double a179 = wk[126];
    const double a181 = wk[128];
    const double a185 = wk[131];
    const double a189 = wk[134];
    const double a193 = wk[137];
    const double a197 = wk[140];
    const double a201 = wk[143];
    const double a204 = wk[145];
    const double a206 = wk[147];
    const double a210 = wk[149];
    const double a214 = wk[150];
    const double a218 = wk[151];
    const double a222 = wk[152];
    const double a226 = wk[153];
    const double a229 = wk[154];
    const double a231 = wk[155];
    const double a235 = wk[156];
    const double a239 = wk[157];
    const double a243 = wk[158];
    const double a246 = wk[159];
    const double a249 = wk[160];
    const double a253 = wk[161];
    const double a256 = wk[162];
    const double a260 = wk[163];
    const double a268 = wk[164];
    const double a269 = wk[165];
    const double a270 = wk[166];
    const double a271 = wk[167];
    const double a272 = wk[168];
    const double a273 = wk[169];
    const double a274 = wk[170];
    const double a278 = wk[171];
    const double a283 = wk[172];
    const double a284 = wk[173];
    const double a285 = wk[174];
    const double a286 = wk[175];
    const double a287 = wk[176];
    const double a288 = wk[177];
    const double a289 = wk[178];
    const double a290 = wk[179];
    const double a291 = wk[180];
    const double a292 = wk[181];
    const double a293 = wk[182];
    const double a294 = wk[183];
    const double a295 = wk[184];
    const double a296 = wk[185];
    const double a297 = wk[186];
    const double a298 = wk[187];
    const double a299 = wk[188];
    const double a300 = wk[189];
    const double a301 = wk[190];
    const double a302 = wk[191];
    const double a303 = wk[192];
    const double a305 = wk[193];
    const double a322 = wk[194];
    const double a323 = wk[195];
    const double a324 = wk[196];
    const double a325 = wk[197];
    const double a326 = wk[198];
    const double a327 = wk[199];
    const double a343 = wk[200];
    const double a344 = wk[201];
    const double a345 = wk[202];
    const double a346 = wk[203];
    const double a347 = wk[204];
    const double a348 = wk[205];
    const double a349 = wk[206];
    const double a351 = wk[207];
    const double a366 = wk[208];
    const double a367 = wk[209];
    const double a368 = wk[210];
    const double a369 = wk[211];
    const double a370 = wk[212];
    const double a371 = wk[213];
    const double a387 = wk[214];
    const double a388 = wk[215];
    const double a389 = wk[216];
    const double a390 = wk[217];
    const double a391 = wk[218];
    const double a392 = wk[219];
    const double a393 = wk[220];
    const double a395 = wk[221];
    const double a410 = wk[222];
    const double a411 = wk[223];
    const double a412 = wk[224];
    const double a413 = wk[225];
    const double a414 = wk[226];
    const double a415 = wk[227];
    const double a425 = wk[228];
    const double a430 = wk[229];
    const double a434 = wk[230];
    const double a435 = wk[231];
    const double a436 = wk[232];
    const double a437 = wk[233];
    const double a438 = wk[234];
    const double a439 = wk[235];
    const double a440 = wk[236];
    const double a441 = wk[237];
    const double a442 = wk[238];
    const double a444 = wk[239];
    const double a445 = wk[240];
    const double a446 = wk[241];
    const double a447 = wk[242];
    const double a449 = wk[243];
    const double a450 = wk[244];
    const double a451 = wk[245];
    const double a453 = wk[246];
    const double a454 = wk[247];
    const double a455 = wk[248];
    const double a456 = wk[249];
    const double a458 = wk[250];
    const double a459 = wk[251];
    const double a461 = wk[252];
    const double a462 = wk[253];
    const double a464 = wk[254];
    const double a465 = wk[255];
    const double a467 = wk[256];
    const double a468 = wk[257];
    const double a469 = wk[258];
    const double a471 = wk[259];
    const double a473 = a136*a440;
    const double a474 = a175*a144;
    const double a475 = a473 - a474;
    const double a476 = a446*p[66] - a447*p[63];
    const double a477 = a451*p[78] - a440*p[75];
    const double a478 = a455*p[54] - a456*p[51];
    const double a479 = a63*a458 + a459*p[51];
    const double a480 = a103*a464 + a465*p[63];
    const double a481 = a456*a62;
    const double a482 = a161*a274;
    const double a483 = a481 - a482;
    const double a484 = a447*a102;
    const double a485 = a468*p[66];
    const double a486 = a484 - a485;
    const double a487 = a163*a430 + a137*a471;
    pd[37] = (((a129*a475 + a99*a476) + (a133*a477 + a59*a478)) + ((a479*p[52] + a480*p[64]) + (a483*a55 + a486*a89))) + a487*p[76] - (((p[2] + a439*a243) + (a179*a327 + a193*a348)) + ((a204*a371 + a218*a392) + a229*a415));
    pd[42] = (((p[1] + a130*a475) + (a135*a477 + a101*a476)) + ((a61*a478 + a479*p[53]) + (a480*p[65] + a483*a56))) + (a486*a90 + a487*p[77]) - (((a439*a249 + a185*a327) + (a197*a348 + a210*a371)) + (a222*a392 + a235*a415));
    pd[48] = (((a131*a475 + a63*a478) + (a103*a476 + a137*a477)) + ((a479*p[54] + a480*p[66]) + (a483*a57 + a486*a91))) + a487*p[78] - (((a439*a253 + a189*a327) + (a201*a348 + a214*a371)) + (a226*a392 + a239*a415));
    const double a488 = a440*a132;
    const double a489 = a168*a144;
    const double a490 = a488 - a489;
    const double a491 = a446*p[64] - a447*p[61];
    const double a492 = a451*p[76] - a440*p[73];
    const double a493 = a455*p[52] - a456*p[49];
    const double a494 = a59*a458 + a459*p[49];
    const double a495 = a447*a98;
    const double a496 = a468*p[64];
    const double a497 = a495 - a496;
    const double a498 = a99*a464 + a465*p[61];
    const double a499 = a163*a425 + a133*a471;
    const double a500 = a58*a456;
    const double a501 = a19*a274*p[52];
    const double a502 = a500 - a501;
    const double a503 = (((a129*a490 + a99*a491) + (a133*a492 + a59*a493)) + ((a494*p[52] + a497*a89) + (a498*p[64] + a499*p[76]))) + a502*a55 - (((a435*a243 + a179*a323) + (a193*a344 + a204*a367)) + (a218*a388 + a229*a411));
    pd[76] = a503;
    const double a504 = a503*a246;
    pd[39] = (((a130*a490 + a135*a492) + (a101*a491 + a61*a493)) + ((a494*p[53] + a497*a90) + (a498*p[65] + a499*p[77]))) + a502*a56 - (((p[3] + a435*a249) + (a260*a504 + a185*a323)) + ((a197*a344 + a210*a367) + (a222*a388 + a235*a411)));
    pd[44] = (((p[2] + a131*a490) + (a63*a493 + a492*a137)) + ((a491*a103 + a494*p[54]) + (a497*a91 + a498*p[66]))) + (a499*p[78] + a502*a57) - (((a435*a253 + a256*a504) + (a189*a323 + a201*a344)) + ((a214*a367 + a226*a388) + a239*a411));
    pd[153] = a504;
    const double a505 = a31*(a231*a231);
    const double a506 = a31*(a144*a144);
    const double a507 = a505 + a506;
    const double a508 = -(a449*a144 + a450*a144);
    const double a509 = -(a231*a449 + a231*a450);
    const double a510 = a25*(a206*a206);
    const double a511 = (a25*(a349*a349) + 1.0*a349*a351) + 0.33333333333333331*a108*p[67];
    const double a512 = a510 + a511;
    const double a513 = -(a444*a278 + a445*a278);
    const double a514 = (a31*(a393*a393) + 1.0*a393*a395) + 0.33333333333333331*a142*p[79];
    const double a515 = a505 + a514;
    const double a516 = a19*(a181*a181);
    const double a517 = (a19*(a303*a303) + 1.0*a303*a305) + 0.33333333333333331*a68*p[55];
    const double a518 = a516 + a517;
    const double a519 = -(a274*a453 + a274*a454);
    const double a520 = (p[13]*p[13]);
    const double a521 = (p[37]*p[37]);
    const double a522 = (p[25]*p[25]);
    const double a523 = a19*(a274*a274);
    const double a524 = a516 + a523;
    const double a525 = -(a453*a181 + a454*a181);
    const double a526 = a25*(a278*a278);
    const double a527 = a526 + a510;
    const double a528 = -(a444*a206 + a445*a206);
    const double a529 = a517 + a523;
    const double a530 = a526 + a511;
    const double a531 = a514 + a506;
    pd[50] = (((p[4] + a129*((a129*a507 + a133*a508) + a509*p[76])) + (a99*(a99*a512 + a513*a89 - a496*a206) + a133*(a129*a508 + a133*a515 - a231*a489))) + ((a59*(a59*a518 + a519*a55 - a501*a181) + a520*p[19]) + (a520*p[17] + a521*p[43]))) + (((a521*p[41] + a522*p[31]) + (a522*p[29] + a55*((a59*a519 + a524*a55) + a525*p[52]))) + ((a89*((a99*a513 + a527*a89) + a528*p[64]) + p[52]*(a525*a55 + a529*p[52] - a274*a500)) + (p[64]*(a528*a89 + a530*p[64] - a278*a495) + p[76]*(a129*a509 + a531*p[76] - a144*a488)))) - ((((a269*a270 + a435*a434) + (a503*a504 + a37*a36)) + ((a38*a39 + a322*a323) + (a343*a344 + a366*a367))) + (a387*a388 + a410*a411));
    const double a532 = (a130*a507 + a135*a508) + a509*p[77];
    const double a533 = a101*a512 + a513*a90 - a469*a206;
    const double a534 = a130*a508 + a135*a515 - a231*a442;
    const double a535 = a61*a518 + a519*a56 - a462*a181;
    const double a536 = (a61*a519 + a524*a56) + a525*p[53];
    const double a537 = (a101*a513 + a527*a90) + a528*p[65];
    const double a538 = a525*a56 + a529*p[53] - a274*a461;
    const double a539 = a528*a90 + a530*p[65] - a278*a467;
    const double a540 = a130*a509 + a531*p[77] - a144*a441;
    pd[66] = (((p[5] + a268*p[14]) + (a283*p[13] + a129*a532)) + ((a99*a533 + a133*a534) + (a59*a535 + a55*a536))) + (((a537*a89 + a538*p[52]) + (a539*p[64] + a540*p[76])) + ((a287*p[25] + a288*p[25]) + (a291*p[37] + a292*p[37]))) - ((((a269*a286 + a437*a434) + (a290*a36 + a38*a294)) + ((a322*a325 + a343*a346) + (a366*a369 + a387*a390))) + a410*a413);
    const double a541 = (p[26]*p[26]);
    const double a542 = (p[14]*p[14]);
    const double a543 = (p[38]*p[38]);
    pd[87] = (((p[7] + a130*a532) + (a135*a534 + a101*a533)) + ((a61*a535 + a56*a536) + (a537*a90 + a538*p[53]))) + (((a539*p[65] + a540*p[77]) + (a541*p[31] + a541*p[29])) + ((a542*p[19] + a542*p[17]) + (a543*p[43] + a543*p[41]))) - ((((a289*a290 + a437*a436) + (a293*a294 + a285*a286)) + ((a324*a325 + a345*a346) + (a368*a369 + a389*a390))) + a412*a413);
    const double a544 = (a131*a507 + a137*a508) + a509*p[78];
    const double a545 = a103*a512 + a513*a91 - a485*a206;
    const double a546 = a131*a508 + a137*a515 - a231*a474;
    const double a547 = a63*a518 + a519*a57 - a482*a181;
    const double a548 = (a63*a519 + a524*a57) + a525*p[54];
    const double a549 = a525*a57 + a529*p[54] - a274*a481;
    const double a550 = a528*a91 + a530*p[66] - a278*a484;
    const double a551 = a131*a509 + a531*p[78] - a144*a473;
    const double a552 = (a103*a513 + a527*a91) + a528*p[66];
    pd[77] = (((p[6] + a268*p[15]) + (a299*p[37] + a300*p[37])) + ((a129*a544 + a99*a545) + (a133*a546 + a59*a547))) + (((a271*p[13] + a55*a548) + (a549*p[52] + a550*p[64])) + ((a551*p[76] + a552*a89) + (a295*p[25] + a296*p[25]))) - ((((a269*a273 + a439*a434) + (a298*a36 + a38*a302)) + ((a322*a327 + a343*a348) + (a366*a371 + a387*a392))) + a410*a415);
    pd[97] = (((p[8] + a299*p[38]) + (a130*a544 + a135*a546)) + ((a101*a545 + a61*a547) + (a284*p[15] + a271*p[14]))) + (((a56*a548 + a549*p[53]) + (a550*p[65] + a551*p[77])) + ((a552*a90 + a295*p[26]) + (a296*p[26] + a292*p[39]))) - ((((a289*a298 + a439*a436) + (a293*a302 + a285*a273)) + ((a324*a327 + a345*a348) + (a368*a371 + a389*a392))) + a412*a415);
    const double a553 = (p[39]*p[39]);
    const double a554 = (p[15]*p[15]);
    const double a555 = (p[27]*p[27]);
    pd[107] = (((p[9] + a131*a544) + (a63*a547 + a103*a545)) + ((a137*a546 + a57*a548) + (a549*p[54] + a550*p[66]))) + (((a551*p[78] + a552*a91) + (a553*p[43] + a553*p[41])) + ((a554*p[19] + a554*p[17]) + (a555*p[31] + a555*p[29]))) - ((((a438*a439 + a297*a298) + (a301*a302 + a272*a273)) + ((a326*a327 + a347*a348) + (a370*a371 + a391*a392))) + a414*a415);
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_cmg_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[260];
    if (smallsat_cmg_prepare_0_(p, pd, wk)) return 2;
    if (smallsat_cmg_prepare_1_(p, pd, wk)) return 2;
    if (smallsat_cmg_prepare_2_(p, pd, wk)) return 2;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 12 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int smallsat_cmg_check_pd_(const double *restrict pd, int from, int to)
{
    if (!smallsat_cmg_finite_(pd + from, to - from)) return 1;
    if (!(pd[192] > 0.0) ||
        !(pd[191] > 0.0) ||
        !(pd[190] > 0.0) ||
        !(pd[189] > 0.0) ||
        !(pd[188] > 0.0) ||
        !(pd[187] > 0.0) ||
        !(pd[186] > 0.0) ||
        !(pd[185] > 0.0) ||
        !(pd[184] > 0.0) ||
        !(pd[38] > 0.0) ||
        !(pd[43] > 0.0) ||
        !(pd[49] > 0.0))
        return smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (chk 1) an element of
 * xdot[0], xdot[1], xdot[2], xdot[3], xdot[4], xdot[5], xdot[6], xdot[7], xdot[8], xdot[9], xdot[10], xdot[11], xdot[12], xdot[13], xdot[14], xdot[15], xdot[16], xdot[17], xdot[18], xdot[19], xdot[20], xdot[21], xdot[22], xdot[23], xdot[24], xdot[25] is non-finite (these outputs' inputs together are
 * every input the body reads: a non-finite input makes one non-finite or fails a pivot),
 * 3 (chk 2, u and pd known finite) xdot[24], xdot[25] is non-finite (their inputs
 * hold every entry of x);
 * xdot is written only on 0, and then, if vb is not NULL, the velocities
 * the body computes, vb[smallsat_cmg_rhs_vbar_slot[j]] */
static int smallsat_cmg_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk, double *restrict vb)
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
    const double t21 = ((pd[18]*x[18] + pd[19]*x[19]) + (pd[20]*x[20] + pd[21]*x[21])) + (pd[22]*x[22] + pd[23]*x[23]);
    const double t22 = pd[39] - t21;
    const double t23 = pd[43]*t22;
    const double t24 = ((pd[24]*x[18] + pd[25]*x[19]) + (pd[26]*x[20] + pd[27]*x[21])) + (pd[28]*x[22] + pd[29]*x[23]);
    const double t25 = pd[44] - (t24 + pd[45]*t23);
    const double t26 = pd[49]*t25;
    const double t27 = (((pd[50] + pd[51]*(t2*t2)) + (pd[52]*(t5*t5) + pd[53]*(t8*t8))) + ((pd[54]*(t11*t11) + pd[55]*(t14*t14)) + (pd[56]*(t17*t17) + pd[57]*t18))) + (((pd[58]*x[18] + pd[59]*x[19]) + (pd[60]*t19 + pd[61]*x[20])) + ((pd[62]*x[21] + pd[63]*t20) + (pd[64]*x[22] + pd[65]*x[23]))) - (t23*t22 + t25*t26);
    if (!(t27 > 0.0) || !isfinite(t27)) return 2;
    const double t28 = pd[6]*t0 - pd[7]*t1;
    const double t29 = pd[8]*t3 - pd[9]*t4;
    const double t30 = pd[10]*t6 - pd[11]*t7;
    const double t31 = pd[7]*t0;
    const double t32 = pd[6]*t1;
    const double t33 = t31 + t32;
    const double t34 = pd[9]*t3;
    const double t35 = pd[8]*t4;
    const double t36 = t34 + t35;
    const double t37 = pd[11]*t6;
    const double t38 = pd[10]*t7;
    const double t39 = t37 + t38;
    const double t40 = pd[36] + t21;
    const double t41 = pd[38]*t40;
    const double t42 = pd[40] - pd[41]*t41;
    const double t43 = pd[43]*t42;
    const double t44 = ((pd[30]*x[18] + pd[31]*x[19]) + (pd[32]*x[20] + pd[33]*x[21])) + (pd[34]*x[22] + pd[35]*x[23]);
    const double t45 = pd[46] - ((t44 + pd[45]*t43) + pd[47]*t41);
    const double t46 = pd[49]*t45;
    const double t47 = pd[55]*t36;
    const double t48 = pd[52]*t29;
    const double t49 = pd[54]*t33;
    const double t50 = pd[51]*t28;
    const double t51 = (((pd[66] + pd[67]*t18) + (pd[68]*x[18] + pd[69]*x[19])) + ((pd[70]*t19 + pd[71]*x[20]) + (pd[72]*x[21] + pd[73]*t20))) + (((pd[74]*x[22] + pd[75]*x[23]) + (t14*t47 + t5*t48)) + ((t49*t11 + t2*t50) + (pd[53]*t30*t8 + pd[56]*t17*t39))) - ((pd[76]*t41 + t43*t22) + t25*t46);
    const double t52 = 1.0/t27;
    const double t53 = t51*t52;
    const double t54 = (((pd[87] + pd[51]*(t28*t28)) + (pd[52]*(t29*t29) + pd[53]*(t30*t30))) + ((pd[54]*(t33*t33) + pd[55]*(t36*t36)) + (pd[56]*(t39*t39) + pd[88]*t18))) + (((pd[89]*x[18] + pd[90]*x[19]) + (pd[91]*t19 + pd[92]*x[20])) + ((pd[93]*x[21] + pd[94]*t20) + (pd[95]*x[22] + pd[96]*x[23]))) - ((t43*t42 + t45*t46) + (t51*t53 + t40*t41));
    if (!(t54 > 0.0) || !isfinite(t54)) return 2;
    const double t55 = pd[12]*t0 - pd[13]*t1;
    const double t56 = pd[14]*t3 - pd[15]*t4;
    const double t57 = pd[16]*t6 - pd[17]*t7;
    const double t58 = pd[13]*t0;
    const double t59 = pd[12]*t1;
    const double t60 = t58 + t59;
    const double t61 = pd[15]*t3;
    const double t62 = pd[14]*t4;
    const double t63 = t61 + t62;
    const double t64 = pd[17]*t6;
    const double t65 = pd[16]*t7;
    const double t66 = t64 + t65;
    const double t67 = pd[37] + t24;
    const double t68 = pd[38]*t67;
    const double t69 = pd[42] + t44 - pd[41]*t68;
    const double t70 = pd[43]*t69;
    const double t71 = pd[48] - (pd[45]*t70 + pd[47]*t68);
    const double t72 = pd[49]*t71;
    const double t73 = pd[56]*t66;
    const double t74 = pd[53]*t57;
    const double t75 = (((pd[77] + pd[78]*t18) + (pd[79]*x[18] + pd[80]*x[19])) + ((pd[81]*t19 + pd[82]*x[20]) + (pd[83]*x[21] + pd[84]*t20))) + (((pd[85]*x[22] + pd[86]*x[23]) + (t17*t73 + t74*t8)) + ((pd[51]*t2*t55 + pd[52]*t5*t56) + (pd[54]*t60*t11 + pd[55]*t14*t63))) - ((pd[76]*t68 + t70*t22) + t25*t72);
    const double t76 = t75*t52;
    const double t77 = (((pd[97] + pd[100]*x[19]) + (pd[101]*t19 + pd[102]*x[20])) + ((pd[103]*x[21] + pd[104]*t20) + (pd[105]*x[22] + pd[106]*x[23]))) + (((pd[98]*t18 + pd[99]*x[18]) + (t49*t60 + t30*t74)) + ((t48*t56 + t39*t73) + (t50*t55 + t47*t63))) - ((t70*t42 + t45*t72) + (t51*t76 + t40*t68));
    const double t78 = 1.0/t54;
    const double t79 = t77*t78;
    const double t80 = (((pd[107] + pd[108]*t18) + (pd[109]*x[18] + pd[110]*x[19])) + ((pd[111]*t19 + pd[112]*x[20]) + (pd[113]*x[21] + pd[114]*t20))) + (((pd[115]*x[22] + pd[116]*x[23]) + (pd[51]*(t55*t55) + pd[52]*(t56*t56))) + ((pd[53]*(t57*t57) + pd[54]*(t60*t60)) + (pd[55]*(t63*t63) + pd[56]*(t66*t66)))) - (((t70*t69 + t71*t72) + (t75*t76 + t77*t79)) + t67*t68);
    if (!(t80 > 0.0) || !isfinite(t80)) return 2;
    const double t81 = 1.0/t80;
    const double t82 = x[3] - (((pd[117]*x[12] + pd[118]*x[13]) + (pd[119]*x[14] + pd[120]*x[15])) + (pd[121]*x[16] + pd[122]*x[17]));
    const double t83 = x[4] - (((pd[123]*x[12] + pd[124]*x[13]) + (pd[125]*x[14] + pd[126]*x[15])) + ((pd[127]*x[16] + pd[128]*x[17]) + pd[129]*t82));
    const double t84 = x[5] - (((pd[130]*x[12] + pd[131]*x[13]) + (pd[132]*x[14] + pd[133]*x[15])) + ((pd[134]*x[16] + pd[135]*x[17]) + (pd[136]*t82 + pd[137]*t83)));
    const double t85 = (x[0] + pd[139]*t1) + (pd[141]*t4 + pd[143]*t7) - ((((pd[138]*t0 + pd[140]*t3) + (pd[142]*t6 + pd[144]*x[6])) + ((pd[145]*x[7] + pd[146]*x[8]) + (pd[147]*x[12] + pd[148]*x[13]))) + (((pd[149]*x[14] + pd[150]*x[15]) + (pd[151]*x[16] + pd[152]*x[17])) + ((pd[153]*t82 + t23*t83) + t26*t84)));
    const double t86 = (x[1] + pd[155]*t1) + (pd[157]*t4 + pd[159]*t7) - ((((pd[154]*t0 + pd[156]*t3) + (pd[158]*t6 + pd[160]*x[6])) + ((pd[161]*x[7] + pd[162]*x[8]) + (pd[163]*x[12] + pd[164]*x[13]))) + (((pd[165]*x[14] + pd[166]*x[15]) + (pd[167]*x[16] + pd[168]*x[17])) + ((t43*t83 + t46*t84) + (t53*t85 + t82*t41))));
    const double t87 = (x[2] + pd[170]*t1) + (pd[172]*t4 + pd[174]*t7) - (((((pd[169]*t0 + pd[171]*t3) + (pd[173]*t6 + pd[175]*x[6])) + ((pd[176]*x[7] + pd[177]*x[8]) + (pd[178]*x[12] + pd[179]*x[13]))) + (((pd[180]*x[14] + pd[181]*x[15]) + (pd[182]*x[16] + pd[183]*x[17])) + ((t70*t83 + t72*t84) + (t76*t85 + t79*t86)))) + t82*t68);
    const double t88 = t81*t87;
    const double t89 = t78*t86 - t79*t88;
    const double t90 = t52*t85 - (t53*t89 + t76*t88);
    const double t91 = pd[49]*t84 - ((t26*t90 + t46*t89) + t72*t88);
    const double t92 = pd[43]*t83 - ((pd[137]*t91 + t23*t90) + (t43*t89 + t70*t88));
    const double o0 = (u[0] + x[1]*t88) + x[4]*t91 - (x[2]*t89 + x[5]*t92);
    const double t93 = pd[38]*t82 - (((pd[129]*t92 + pd[136]*t91) + (pd[153]*t90 + t41*t89)) + t68*t88);
    const double o1 = (u[1] + x[2]*t90) + x[5]*t93 - (x[0]*t88 + x[3]*t91);
    const double o2 = (u[2] + x[0]*t89) + x[3]*t92 - (x[1]*t90 + x[4]*t93);
    const double o3 = u[3] + t88*x[4] - t89*x[5];
    const double o4 = u[4] + t90*x[5] - t88*x[3];
    const double o5 = u[5] + t89*x[3] - t90*x[4];
    const double t94 = (t2*t90 + t28*t89) + t55*t88;
    const double t95 = -((t33*t89 + t60*t88) + t11*t90);
    const double o6 = (u[6] + pd[194]*t94*t95) + (pd[195]*t95*(pd[193] + t94) + pd[54]*t94*((t33*t89 + t60*t88) + t11*t90));
    const double t96 = (t5*t90 + t29*t89) + t56*t88;
    const double t97 = -((t14*t90 + t36*t89) + t63*t88);
    const double o7 = (u[7] + pd[197]*t96*t97) + (pd[198]*t97*(pd[196] + t96) + pd[55]*t96*((t14*t90 + t36*t89) + t63*t88));
    const double t98 = (t30*t89 + t57*t88) + t8*t90;
    const double t99 = -((t17*t90 + t39*t89) + t66*t88);
    const double o8 = (u[8] + pd[200]*t98*t99) + (pd[201]*t99*(pd[199] + t98) + pd[56]*t98*((t17*t90 + t39*t89) + t66*t88));
    const double t100 = pd[192]*x[6] - ((pd[144]*t90 + pd[160]*t89) + pd[175]*t88);
    const double o9 = t100;
    const double t101 = pd[191]*x[7] - ((pd[145]*t90 + pd[161]*t89) + pd[176]*t88);
    const double o10 = t101;
    const double t102 = pd[190]*x[8] - ((pd[146]*t90 + pd[162]*t89) + pd[177]*t88);
    const double o11 = t102;
    const double t103 = (pd[210]*t90 + pd[211]*t89) + pd[212]*t88;
    const double t104 = pd[209] + pd[208]*x[18];
    const double t105 = (pd[219]*t90 + pd[220]*t89) + pd[221]*t88;
    const double t106 = (pd[205]*t90 + pd[206]*t89) + pd[207]*t88;
    const double t107 = t105*((pd[210]*t93 + pd[211]*t92) + pd[212]*t91) - t103*((pd[219]*t93 + pd[220]*t92) + pd[221]*t91);
    const double o12 = (1.0/2.0)*((t103*(t103*t104 - (((pd[213]*t93 + pd[214]*t92) + (pd[215]*t91 + pd[216]*t90)) + (pd[217]*t89 + pd[218]*t88))) + t105*(((pd[222]*t90 + pd[223]*t89) + (pd[224]*t88 + pd[225]*t93)) + ((pd[226]*t92 + pd[227]*t91) + t105*t104))) + t106*((pd[202]*t90 + pd[203]*t89) + pd[204]*t88)) + pd[229]*t107 - pd[228]*x[18];
    const double t108 = pd[233] + pd[208]*x[19];
    const double o13 = (1.0/2.0)*((t103*(t103*t108 - (((pd[234]*t93 + pd[235]*t92) + (pd[236]*t91 + pd[237]*t90)) + (pd[238]*t89 + pd[239]*t88))) + t105*(((pd[240]*t90 + pd[241]*t89) + (pd[242]*t88 + pd[243]*t93)) + ((pd[244]*t92 + pd[245]*t91) + t105*t108))) + t106*((pd[230]*t90 + pd[231]*t89) + pd[232]*t88)) + pd[247]*t107 - pd[246]*x[19];
    const double t109 = (pd[256]*t90 + pd[257]*t89) + pd[258]*t88;
    const double t110 = pd[255] + pd[254]*x[20];
    const double t111 = (pd[265]*t90 + pd[266]*t89) + pd[267]*t88;
    const double t112 = (pd[251]*t90 + pd[252]*t89) + pd[253]*t88;
    const double t113 = t111*((pd[256]*t93 + pd[257]*t92) + pd[258]*t91) - t109*((pd[265]*t93 + pd[266]*t92) + pd[267]*t91);
    const double o14 = (1.0/2.0)*((t109*(t109*t110 - (((pd[259]*t93 + pd[260]*t92) + (pd[261]*t91 + pd[262]*t90)) + (pd[263]*t89 + pd[264]*t88))) + t111*(((pd[268]*t90 + pd[269]*t89) + (pd[270]*t88 + pd[271]*t93)) + ((pd[272]*t92 + pd[273]*t91) + t111*t110))) + t112*((pd[248]*t90 + pd[249]*t89) + pd[250]*t88)) + pd[275]*t113 - pd[274]*x[20];
    const double t114 = pd[279] + pd[254]*x[21];
    const double o15 = (1.0/2.0)*((t109*(t109*t114 - (((pd[280]*t93 + pd[281]*t92) + (pd[282]*t91 + pd[283]*t90)) + (pd[284]*t89 + pd[285]*t88))) + t111*(((pd[286]*t90 + pd[287]*t89) + (pd[288]*t88 + pd[289]*t93)) + ((pd[290]*t92 + pd[291]*t91) + t111*t114))) + t112*((pd[276]*t90 + pd[277]*t89) + pd[278]*t88)) + pd[293]*t113 - pd[292]*x[21];
    const double t115 = (pd[302]*t90 + pd[303]*t89) + pd[304]*t88;
    const double t116 = pd[301] + pd[300]*x[22];
    const double t117 = (pd[311]*t90 + pd[312]*t89) + pd[313]*t88;
    const double t118 = (pd[297]*t90 + pd[298]*t89) + pd[299]*t88;
    const double t119 = t117*((pd[302]*t93 + pd[303]*t92) + pd[304]*t91) - t115*((pd[311]*t93 + pd[312]*t92) + pd[313]*t91);
    const double o16 = (1.0/2.0)*((t115*(t115*t116 - (((pd[305]*t93 + pd[306]*t92) + (pd[307]*t91 + pd[308]*t90)) + (pd[309]*t89 + pd[310]*t88))) + t117*(((pd[314]*t90 + pd[315]*t89) + (pd[316]*t88 + pd[317]*t93)) + ((pd[318]*t92 + pd[319]*t91) + t117*t116))) + t118*((pd[294]*t90 + pd[295]*t89) + pd[296]*t88)) + pd[321]*t119 - pd[320]*x[22];
    const double t120 = pd[325] + pd[300]*x[23];
    const double o17 = (1.0/2.0)*((t115*(t115*t120 - (((pd[326]*t93 + pd[327]*t92) + (pd[328]*t91 + pd[329]*t90)) + (pd[330]*t89 + pd[331]*t88))) + t117*(((pd[332]*t90 + pd[333]*t89) + (pd[334]*t88 + pd[335]*t93)) + ((pd[336]*t92 + pd[337]*t91) + t117*t120))) + t118*((pd[322]*t90 + pd[323]*t89) + pd[324]*t88)) + pd[339]*t119 - pd[338]*x[23];
    const double t121 = pd[189]*x[12] - (((pd[117]*t93 + pd[123]*t92) + (pd[130]*t91 + pd[147]*t90)) + (pd[163]*t89 + pd[178]*t88));
    const double o18 = t121;
    const double t122 = pd[188]*x[13] - (((pd[118]*t93 + pd[124]*t92) + (pd[131]*t91 + pd[148]*t90)) + (pd[164]*t89 + pd[179]*t88));
    const double o19 = t122;
    const double t123 = pd[187]*x[14] - (((pd[119]*t93 + pd[125]*t92) + (pd[132]*t91 + pd[149]*t90)) + (pd[165]*t89 + pd[180]*t88));
    const double o20 = t123;
    const double t124 = pd[186]*x[15] - (((pd[120]*t93 + pd[126]*t92) + (pd[133]*t91 + pd[150]*t90)) + (pd[166]*t89 + pd[181]*t88));
    const double o21 = t124;
    const double t125 = pd[185]*x[16] - (((pd[121]*t93 + pd[127]*t92) + (pd[134]*t91 + pd[151]*t90)) + (pd[167]*t89 + pd[182]*t88));
    const double o22 = t125;
    const double t126 = pd[184]*x[17] - (((pd[122]*t93 + pd[128]*t92) + (pd[135]*t91 + pd[152]*t90)) + (pd[168]*t89 + pd[183]*t88));
    const double o23 = t126;
    const double o24 = (1.0/2.0)*(-((t90*x[25] + t89*x[26]) + t88*x[27]));
    const double o25 = (1.0/2.0)*(t90*x[24] + t88*x[26] - t89*x[27]);
    const double o26 = (1.0/2.0)*(t90*x[27] + t89*x[24] - t88*x[25]);
    const double o27 = (1.0/2.0)*(t89*x[25] + t88*x[24] - t90*x[26]);
    if (chk == 1) { const double osum = (((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + (o14 + o15)))) + ((((o16 + o17) + (o18 + o19)) + ((o20 + o21) + (o22 + o23))) + (o24 + o25))); if (!(osum - osum == 0.0)) return 3; }
    if (chk == 2) { const double osum = (o24 + o25); if (!(osum - osum == 0.0)) return 3; }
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
    if (vb) {
        vb[0] = t90;
        vb[1] = t89;
        vb[2] = t88;
        vb[3] = t93;
        vb[4] = t92;
        vb[5] = t91;
        vb[6] = t100;
        vb[7] = t101;
        vb[8] = t102;
        vb[9] = t121;
        vb[10] = t122;
        vb[11] = t123;
        vb[12] = t124;
        vb[13] = t125;
        vb[14] = t126;
    }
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
    const double t15 = ((pd[18]*x[18] + pd[19]*x[19]) + (pd[20]*x[20] + pd[21]*x[21])) + (pd[22]*x[22] + pd[23]*x[23]);
    const double t16 = pd[39] - t15;
    const double t17 = pd[43]*t16;
    const double t18 = ((pd[24]*x[18] + pd[25]*x[19]) + (pd[26]*x[20] + pd[27]*x[21])) + (pd[28]*x[22] + pd[29]*x[23]);
    const double t19 = pd[44] - (t18 + pd[45]*t17);
    const double t20 = pd[49]*t19;
    const double t21 = (((pd[50] + pd[51]*(t2*t2)) + (pd[52]*(t5*t5) + pd[53]*(t8*t8))) + ((pd[54]*(t9*t9) + pd[55]*(t10*t10)) + (pd[56]*(t11*t11) + pd[57]*t12))) + (((pd[58]*x[18] + pd[59]*x[19]) + (pd[60]*t13 + pd[61]*x[20])) + ((pd[62]*x[21] + pd[63]*t14) + (pd[64]*x[22] + pd[65]*x[23]))) - (t17*t16 + t19*t20);
    if (!(t21 > 0.0) || !isfinite(t21)) return 2;
    const double t22 = pd[6]*t0 - pd[7]*t1;
    const double t23 = pd[8]*t3 - pd[9]*t4;
    const double t24 = pd[10]*t6 - pd[11]*t7;
    const double t25 = pd[6]*t1 + pd[7]*t0;
    const double t26 = pd[8]*t4 + pd[9]*t3;
    const double t27 = pd[10]*t7 + pd[11]*t6;
    const double t28 = pd[36] + t15;
    const double t29 = pd[38]*t28;
    const double t30 = pd[40] - pd[41]*t29;
    const double t31 = pd[43]*t30;
    const double t32 = ((pd[30]*x[18] + pd[31]*x[19]) + (pd[32]*x[20] + pd[33]*x[21])) + (pd[34]*x[22] + pd[35]*x[23]);
    const double t33 = pd[46] - ((t32 + pd[45]*t31) + pd[47]*t29);
    const double t34 = pd[49]*t33;
    const double t35 = pd[52]*t23;
    const double t36 = pd[54]*t25;
    const double t37 = (((pd[66] + pd[67]*t12) + (pd[68]*x[18] + pd[69]*x[19])) + ((pd[70]*t13 + pd[71]*x[20]) + (pd[72]*x[21] + pd[73]*t14))) + (((pd[74]*x[22] + pd[75]*x[23]) + (t5*t35 + t36*t9)) + ((pd[51]*t22*t2 + pd[53]*t24*t8) + (pd[55]*t10*t26 + pd[56]*t11*t27))) - ((pd[76]*t29 + t31*t16) + t19*t34);
    const double t38 = 1.0/t21;
    const double t39 = t37*t38;
    const double t40 = (((pd[87] + pd[51]*(t22*t22)) + (pd[52]*(t23*t23) + pd[53]*(t24*t24))) + ((pd[54]*(t25*t25) + pd[55]*(t26*t26)) + (pd[56]*(t27*t27) + pd[88]*t12))) + (((pd[89]*x[18] + pd[90]*x[19]) + (pd[91]*t13 + pd[92]*x[20])) + ((pd[93]*x[21] + pd[94]*t14) + (pd[95]*x[22] + pd[96]*x[23]))) - ((t31*t30 + t33*t34) + (t37*t39 + t28*t29));
    if (!(t40 > 0.0) || !isfinite(t40)) return 2;
    const double t41 = pd[12]*t0 - pd[13]*t1;
    const double t42 = pd[14]*t3 - pd[15]*t4;
    const double t43 = pd[16]*t6 - pd[17]*t7;
    const double t44 = pd[12]*t1 + pd[13]*t0;
    const double t45 = pd[14]*t4 + pd[15]*t3;
    const double t46 = pd[16]*t7 + pd[17]*t6;
    const double t47 = pd[37] + t18;
    const double t48 = pd[38]*t47;
    const double t49 = pd[42] + t32 - pd[41]*t48;
    const double t50 = pd[43]*t49;
    const double t51 = pd[48] - (pd[45]*t50 + pd[47]*t48);
    const double t52 = pd[49]*t51;
    const double t53 = pd[55]*t45;
    const double t54 = pd[56]*t46;
    const double t55 = pd[53]*t43;
    const double t56 = pd[51]*t41;
    const double t57 = (((pd[77] + pd[78]*t12) + (pd[79]*x[18] + pd[80]*x[19])) + ((pd[81]*t13 + pd[82]*x[20]) + (pd[83]*x[21] + pd[84]*t14))) + (((pd[85]*x[22] + pd[86]*x[23]) + (t10*t53 + t11*t54)) + ((t55*t8 + t56*t2) + (pd[52]*t5*t42 + pd[54]*t44*t9))) - ((pd[76]*t48 + t50*t16) + t19*t52);
    const double t58 = t57*t38;
    const double t59 = (((pd[97] + pd[100]*x[19]) + (pd[101]*t13 + pd[102]*x[20])) + ((pd[103]*x[21] + pd[104]*t14) + (pd[105]*x[22] + pd[106]*x[23]))) + (((pd[98]*t12 + pd[99]*x[18]) + (t36*t44 + t24*t55)) + ((t35*t42 + t27*t54) + (t22*t56 + t26*t53))) - ((t50*t30 + t33*t52) + (t37*t58 + t28*t48));
    const double t60 = 1.0/t40;
    const double t61 = t59*t60;
    const double t62 = (((pd[107] + pd[108]*t12) + (pd[109]*x[18] + pd[110]*x[19])) + ((pd[111]*t13 + pd[112]*x[20]) + (pd[113]*x[21] + pd[114]*t14))) + (((pd[115]*x[22] + pd[116]*x[23]) + (pd[51]*(t41*t41) + pd[52]*(t42*t42))) + ((pd[53]*(t43*t43) + pd[54]*(t44*t44)) + (pd[55]*(t45*t45) + pd[56]*(t46*t46)))) - (((t50*t49 + t51*t52) + (t57*t58 + t59*t61)) + t47*t48);
    if (!(t62 > 0.0) || !isfinite(t62)) return 2;
    const double t63 = x[3] - (((pd[117]*x[12] + pd[118]*x[13]) + (pd[119]*x[14] + pd[120]*x[15])) + (pd[121]*x[16] + pd[122]*x[17]));
    const double t64 = x[4] - (((pd[123]*x[12] + pd[124]*x[13]) + (pd[125]*x[14] + pd[126]*x[15])) + ((pd[127]*x[16] + pd[128]*x[17]) + pd[129]*t63));
    const double t65 = x[5] - (((pd[130]*x[12] + pd[131]*x[13]) + (pd[132]*x[14] + pd[133]*x[15])) + ((pd[134]*x[16] + pd[135]*x[17]) + (pd[136]*t63 + pd[137]*t64)));
    const double t66 = (x[0] + pd[139]*t1) + (pd[141]*t4 + pd[143]*t7) - ((((pd[138]*t0 + pd[140]*t3) + (pd[142]*t6 + pd[144]*x[6])) + ((pd[145]*x[7] + pd[146]*x[8]) + (pd[147]*x[12] + pd[148]*x[13]))) + (((pd[149]*x[14] + pd[150]*x[15]) + (pd[151]*x[16] + pd[152]*x[17])) + ((pd[153]*t63 + t17*t64) + t20*t65)));
    const double t67 = (x[1] + pd[155]*t1) + (pd[157]*t4 + pd[159]*t7) - ((((pd[154]*t0 + pd[156]*t3) + (pd[158]*t6 + pd[160]*x[6])) + ((pd[161]*x[7] + pd[162]*x[8]) + (pd[163]*x[12] + pd[164]*x[13]))) + (((pd[165]*x[14] + pd[166]*x[15]) + (pd[167]*x[16] + pd[168]*x[17])) + ((t31*t64 + t34*t65) + (t39*t66 + t63*t29))));
    const double t68 = 1.0/t62;
    const double t69 = (x[2] + pd[170]*t1) + (pd[172]*t4 + pd[174]*t7) - (((((pd[169]*t0 + pd[171]*t3) + (pd[173]*t6 + pd[175]*x[6])) + ((pd[176]*x[7] + pd[177]*x[8]) + (pd[178]*x[12] + pd[179]*x[13]))) + (((pd[180]*x[14] + pd[181]*x[15]) + (pd[182]*x[16] + pd[183]*x[17])) + ((t50*t64 + t52*t65) + (t58*t66 + t61*t67)))) + t63*t48);
    const double t70 = t68*t69;
    const double t71 = t60*t67 - t61*t70;
    const double t72 = t38*t66 - (t39*t71 + t58*t70);
    const double o0 = t72;
    const double o1 = t71;
    const double o2 = t70;
    const double t73 = pd[49]*t65 - ((t20*t72 + t34*t71) + t52*t70);
    const double t74 = pd[43]*t64 - ((pd[137]*t73 + t17*t72) + (t31*t71 + t50*t70));
    const double t75 = pd[38]*t63 - (((pd[129]*t74 + pd[136]*t73) + (pd[153]*t72 + t29*t71)) + t48*t70);
    const double o3 = t75;
    const double o4 = t74;
    const double o5 = t73;
    const double t76 = pd[192]*x[6] - ((pd[144]*t72 + pd[160]*t71) + pd[175]*t70);
    const double o6 = t76;
    const double t77 = pd[191]*x[7] - ((pd[145]*t72 + pd[161]*t71) + pd[176]*t70);
    const double o7 = t77;
    const double t78 = pd[190]*x[8] - ((pd[146]*t72 + pd[162]*t71) + pd[177]*t70);
    const double o8 = t78;
    const double t79 = pd[189]*x[12] - (((pd[117]*t75 + pd[123]*t74) + (pd[130]*t73 + pd[147]*t72)) + (pd[163]*t71 + pd[178]*t70));
    const double o9 = t79;
    const double t80 = pd[188]*x[13] - (((pd[118]*t75 + pd[124]*t74) + (pd[131]*t73 + pd[148]*t72)) + (pd[164]*t71 + pd[179]*t70));
    const double o10 = t80;
    const double t81 = pd[187]*x[14] - (((pd[119]*t75 + pd[125]*t74) + (pd[132]*t73 + pd[149]*t72)) + (pd[165]*t71 + pd[180]*t70));
    const double o11 = t81;
    const double t82 = pd[186]*x[15] - (((pd[120]*t75 + pd[126]*t74) + (pd[133]*t73 + pd[150]*t72)) + (pd[166]*t71 + pd[181]*t70));
    const double o12 = t82;
    const double t83 = pd[185]*x[16] - (((pd[121]*t75 + pd[127]*t74) + (pd[134]*t73 + pd[151]*t72)) + (pd[167]*t71 + pd[182]*t70));
    const double o13 = t83;
    const double t84 = pd[184]*x[17] - (((pd[122]*t75 + pd[128]*t74) + (pd[135]*t73 + pd[152]*t72)) + (pd[168]*t71 + pd[183]*t70));
    const double o14 = t84;
    if (chk) { const double osum = ((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + o14))); if (!(osum - osum == 0.0)) return 3; }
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
    const double t15 = 1.0/p[80];
    const double t16 = t15*p[79];
    const double t17 = p[77]*p[75] - p[78]*p[74];
    const double t18 = 1.0/p[68];
    const double t19 = t18*p[67];
    const double t20 = p[65]*p[63] - p[66]*p[62];
    const double t21 = 1.0/p[56];
    const double t22 = t21*p[55];
    const double t23 = p[53]*p[51] - p[54]*p[50];
    const double t24 = 1.0/t14;
    const double t25 = 0.43393589511071928*p[79];
    const double t26 = t17*t25;
    const double t27 = t24*t26;
    const double t28 = 0.78299175603962579*p[55];
    const double t29 = t23*t28;
    const double t30 = 1.0/t5;
    const double t31 = t29*t30;
    const double t32 = 0.43393589511071928*p[55];
    const double t33 = t23*t32;
    const double t34 = 1.0/t6;
    const double t35 = t33*t34;
    const double t36 = 0.78299175603962579*p[67];
    const double t37 = t20*t36;
    const double t38 = 1.0/t9;
    const double t39 = t37*t38;
    const double t40 = 0.43393589511071928*p[67];
    const double t41 = t20*t40;
    const double t42 = 1.0/t10;
    const double t43 = t41*t42;
    const double t44 = 0.78299175603962579*p[79];
    const double t45 = t17*t44;
    const double t46 = 1.0/t13;
    const double t47 = t45*t46;
    const double t48 = p[0] + 1.0*((((t3*(p[52]*p[52]) + t7*(p[64]*p[64])) + (t11*(p[76]*p[76]) + t16*(t17*t17))) + ((t16*(p[73]*p[73]) + t19*(t20*t20)) + (t19*(p[61]*p[61]) + t22*(t23*t23)))) + t22*(p[49]*p[49])) - (((t27*t26 + t29*t31) + (t33*t35 + t37*t39)) + (t41*t43 + t45*t47));
    if (!(t48 > 0.0) || !isfinite(t48)) return 2;
    const double t49 = p[78]*p[73] - p[76]*p[75];
    const double t50 = p[66]*p[61] - p[64]*p[63];
    const double t51 = p[54]*p[49] - p[52]*p[51];
    const double t52 = t49*t25;
    const double t53 = t24*t52;
    const double t54 = t18*p[62];
    const double t55 = p[61]*p[67];
    const double t56 = t50*t18;
    const double t57 = t20*p[67];
    const double t58 = t15*p[74];
    const double t59 = t58*p[79];
    const double t60 = t22*p[50];
    const double t61 = t49*t15;
    const double t62 = t17*p[79];
    const double t63 = t7*p[65];
    const double t64 = t11*p[77];
    const double t65 = t3*p[53];
    const double t66 = t28*t51;
    const double t67 = t66*t30;
    const double t68 = t51*t32;
    const double t69 = t68*t34;
    const double t70 = t36*t50;
    const double t71 = t70*t38;
    const double t72 = t50*t40;
    const double t73 = t72*t42;
    const double t74 = t44*t49;
    const double t75 = t74*t46;
    const double t76 = 1.0*((((t54*t55 + t56*t57) + (t59*p[73] + t60*p[49])) + ((t61*t62 + t63*p[64]) + (t64*p[76] + t65*p[52]))) + t23*t51*t22) - (((t53*t26 + t29*t67) + (t33*t69 + t37*t71)) + (t41*t73 + t45*t75));
    const double t77 = 1.0/t48;
    const double t78 = t76*t77;
    const double t79 = p[0] + 1.0*((((t3*(p[53]*p[53]) + t7*(p[65]*p[65])) + (t11*(p[77]*p[77]) + t16*(t49*t49))) + ((t16*(p[74]*p[74]) + t19*(t50*t50)) + (t19*(p[62]*p[62]) + t22*(t51*t51)))) + t22*(p[50]*p[50])) - (((t53*t52 + t76*t78) + (t66*t67 + t68*t69)) + ((t70*t71 + t72*t73) + t74*t75));
    if (!(t79 > 0.0) || !isfinite(t79)) return 2;
    const double t80 = p[76]*p[74] - p[77]*p[73];
    const double t81 = p[64]*p[62] - p[65]*p[61];
    const double t82 = p[52]*p[50] - p[53]*p[49];
    const double t83 = t80*t25;
    const double t84 = t24*t83;
    const double t85 = t81*t18;
    const double t86 = t82*t22;
    const double t87 = t18*p[63];
    const double t88 = t17*t15;
    const double t89 = t80*p[79];
    const double t90 = t28*t82;
    const double t91 = t90*t30;
    const double t92 = t82*t32;
    const double t93 = t92*t34;
    const double t94 = t36*t81;
    const double t95 = t94*t38;
    const double t96 = t81*t40;
    const double t97 = t96*t42;
    const double t98 = t44*t80;
    const double t99 = t98*t46;
    const double t100 = 1.0*((((t85*t57 + t23*t86) + (t87*t55 + t88*t89)) + ((t3*p[52]*p[54] + t7*p[64]*p[66]) + (t11*p[76]*p[78] + t16*p[73]*p[75]))) + t22*p[49]*p[51]) - (((t84*t26 + t29*t91) + (t33*t93 + t37*t95)) + (t41*t97 + t45*t99));
    const double t101 = t100*t77;
    const double t102 = t50*p[67];
    const double t103 = p[63]*p[67];
    const double t104 = 1.0*((((t85*t102 + t51*t86) + (t103*t54 + t59*p[75])) + ((t60*p[51] + t61*t89) + (t63*p[66] + t64*p[78]))) + t65*p[54]) - (((t84*t52 + t76*t101) + (t66*t91 + t68*t93)) + ((t70*t95 + t72*t97) + t74*t99));
    const double t105 = 1.0/t79;
    const double t106 = t104*t105;
    const double t107 = p[0] + 1.0*((((t3*(p[54]*p[54]) + t7*(p[66]*p[66])) + (t11*(p[78]*p[78]) + t16*(t80*t80))) + ((t16*(p[75]*p[75]) + t19*(t81*t81)) + (t19*(p[63]*p[63]) + t22*(t82*t82)))) + t22*(p[51]*p[51])) - (((t84*t83 + t100*t101) + (t104*t106 + t90*t91)) + ((t92*t93 + t94*t95) + (t96*t97 + t98*t99)));
    if (!(t107 > 0.0) || !isfinite(t107)) return 2;
    const double t108 = t20*t18;
    const double t109 = (p[68]*p[68]*p[68]);
    const double t110 = 0.33333333333333331*t109*p[67];
    const double t111 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t112 = t7*(t111*t111);
    const double t113 = t18*p[61];
    const double t114 = (t87*p[60] + t54*p[59]) + t113*p[58];
    const double t115 = p[67]*(p[68]*p[68]);
    const double t116 = t7*(t114*t114) + t114*t115;
    const double t117 = t110 + 1.0*(t112 + t116);
    const double t118 = 0.5*t115;
    const double t119 = (t85*p[60] + t108*p[58]) + t56*p[59];
    const double t120 = 0.43393589511071928*t7;
    const double t121 = t120*x[21];
    const double t122 = 0.78299175603962579*t7;
    const double t123 = t122*x[20];
    const double t124 = t119*t8;
    const double t125 = 0.56882574370991079*t115;
    const double t126 = 0.090766786886386966*t115;
    const double t127 = -(((t118*t119 + t121*t114) + (t123*t114 + t124*t114)) + (t125*x[20] + t126*x[21]));
    const double t128 = -((t121*t111 + t123*t111) + t124*t111);
    const double t129 = t23*t21;
    const double t130 = (p[56]*p[56]*p[56]);
    const double t131 = 0.33333333333333331*t130*p[55];
    const double t132 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t133 = t3*(t132*t132);
    const double t134 = t21*p[51];
    const double t135 = t21*p[50];
    const double t136 = t21*p[49];
    const double t137 = (t134*p[48] + t135*p[47]) + t136*p[46];
    const double t138 = p[55]*(p[56]*p[56]);
    const double t139 = t3*(t137*t137) + t137*t138;
    const double t140 = t131 + 1.0*(t133 + t139);
    const double t141 = t4*t137;
    const double t142 = t82*t21;
    const double t143 = t51*t21;
    const double t144 = (t129*p[46] + t142*p[48]) + t143*p[47];
    const double t145 = 0.5*t138;
    const double t146 = 0.78299175603962579*t3;
    const double t147 = t146*x[18];
    const double t148 = 0.56882574370991079*t138;
    const double t149 = 0.43393589511071928*t3;
    const double t150 = t137*t149;
    const double t151 = 0.090766786886386966*t138;
    const double t152 = -(((t141*t144 + t145*t144) + (t147*t137 + t148*x[18])) + (t150*x[19] + t151*x[19]));
    const double t153 = t149*x[19];
    const double t154 = t144*t4;
    const double t155 = -((t153*t132 + t147*t132) + t154*t132);
    const double t156 = p[15]*p[11] - p[14]*p[12];
    const double t157 = cos(x[9]);
    const double t158 = t156*t157;
    const double t159 = sin(x[9]);
    const double t160 = t159*p[10];
    const double t161 = t158 + t160;
    const double t162 = (t161*t161);
    const double t163 = t157*p[10] - t156*t159;
    const double t164 = (t163*t163);
    const double t165 = (p[25]*p[25]);
    const double t166 = p[39]*p[35] - p[38]*p[36];
    const double t167 = cos(x[11]);
    const double t168 = t166*t167;
    const double t169 = sin(x[11]);
    const double t170 = t169*p[34];
    const double t171 = t168 + t170;
    const double t172 = (t171*t171);
    const double t173 = cos(x[10]);
    const double t174 = p[27]*p[23] - p[26]*p[24];
    const double t175 = sin(x[10]);
    const double t176 = t173*p[22] - t174*t175;
    const double t177 = (t176*t176);
    const double t178 = (p[37]*p[37]);
    const double t179 = t3*t144;
    const double t180 = 0.86787179022143857*t179;
    const double t181 = 1.5659835120792516*t179;
    const double t182 = t180*x[19] + t181*x[18];
    const double t183 = (t3*(t144*t144) + t3*(x[18]*x[18])) + t3*(x[19]*x[19]);
    const double t184 = t182 + 1.0*(t133 + t183);
    const double t185 = -(t141*t132 + t145*t132);
    const double t186 = (p[13]*p[13]);
    const double t187 = t167*p[34] - t166*t169;
    const double t188 = (t187*t187);
    const double t189 = t174*t173;
    const double t190 = t175*p[22];
    const double t191 = t189 + t190;
    const double t192 = (t191*t191);
    const double t193 = t119*t7;
    const double t194 = 0.86787179022143857*t193;
    const double t195 = 1.5659835120792516*t193;
    const double t196 = t194*x[21] + t195*x[20];
    const double t197 = (t7*(t119*t119) + t7*(x[20]*x[20])) + t7*(x[21]*x[21]);
    const double t198 = t196 + 1.0*(t112 + t197);
    const double t199 = t8*t114;
    const double t200 = -(t199*t111 + t118*t111);
    const double t201 = t15*p[73];
    const double t202 = p[79]*(p[80]*p[80]);
    const double t203 = 0.5*t202;
    const double t204 = t80*t15;
    const double t205 = (t204*p[72] + t61*p[71]) + t88*p[70];
    const double t206 = 0.43393589511071928*t11;
    const double t207 = t206*x[23];
    const double t208 = t15*p[75];
    const double t209 = (t208*p[72] + t58*p[71]) + t201*p[70];
    const double t210 = 0.78299175603962579*t11;
    const double t211 = t210*x[22];
    const double t212 = t205*t12;
    const double t213 = 0.56882574370991079*t202;
    const double t214 = 0.090766786886386966*t202;
    const double t215 = -(((t203*t205 + t207*t209) + (t211*t209 + t212*t209)) + (t213*x[22] + t214*x[23]));
    const double t216 = t205*t11;
    const double t217 = 0.86787179022143857*t216;
    const double t218 = 1.5659835120792516*t216;
    const double t219 = t217*x[23] + t218*x[22];
    const double t220 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double t221 = t11*(t220*t220);
    const double t222 = (t11*(t205*t205) + t11*(x[22]*x[22])) + t11*(x[23]*x[23]);
    const double t223 = t219 + 1.0*(t221 + t222);
    const double t224 = t12*t209;
    const double t225 = -(t224*t220 + t203*t220);
    const double t226 = (p[80]*p[80]*p[80]);
    const double t227 = 0.33333333333333331*t226*p[79];
    const double t228 = t11*(t209*t209) + t209*t202;
    const double t229 = t227 + 1.0*(t221 + t228);
    const double t230 = -((t207*t220 + t211*t220) + t212*t220);
    const double t231 = t155*t21;
    const double t232 = (t131 + t182) + 1.0*(t139 + t183);
    const double t233 = (t196 + t110) + 1.0*(t197 + t116);
    const double t234 = (t227 + t219) + 1.0*(t228 + t222);
    const double t235 = p[17]*p[13];
    const double t236 = t235 + p[19]*p[13];
    const double t237 = 1.0/t0;
    const double t238 = t236*t237;
    const double t239 = t209*t206;
    const double t240 = t239 + t214;
    const double t241 = t220*t25;
    const double t242 = t240*p[76] - t241*p[73];
    const double t243 = t24*t242;
    const double t244 = t224 + t203;
    const double t245 = 1.0*t220;
    const double t246 = t245*p[79];
    const double t247 = t244*p[76] - t246*p[73];
    const double t248 = t199 + t118;
    const double t249 = 1.0*t111;
    const double t250 = t248*p[64] - t249*t55;
    const double t251 = t141 + t145;
    const double t252 = 1.0*t132*p[55];
    const double t253 = t251*p[52] - t252*p[49];
    const double t254 = -(t141 + t145);
    const double t255 = (t153 + t147) + t154;
    const double t256 = t254*t129 + t255*t136;
    const double t257 = -((t153 + t147) + t154);
    const double t258 = t252*t23 + t257*p[52];
    const double t259 = -(t199 + t118);
    const double t260 = (t121 + t123) + t124;
    const double t261 = t108*t259 + t260*t113;
    const double t262 = -(t224 + t203);
    const double t263 = (t207 + t211) + t212;
    const double t264 = t262*t88 + t263*t201;
    const double t265 = -((t207 + t211) + t212);
    const double t266 = t245*t62 + t265*p[76];
    const double t267 = t249*p[67];
    const double t268 = -((t121 + t123) + t124);
    const double t269 = t267*t20 + t268*p[64];
    const double t270 = t137*t146;
    const double t271 = t270 + t148;
    const double t272 = t28*t132;
    const double t273 = t271*p[52] - t272*p[49];
    const double t274 = t273*t30;
    const double t275 = t150 + t151;
    const double t276 = t132*t32;
    const double t277 = t275*p[52] - t276*p[49];
    const double t278 = t277*t34;
    const double t279 = t114*t122;
    const double t280 = t279 + t125;
    const double t281 = t36*t111;
    const double t282 = t280*p[64] - t281*p[61];
    const double t283 = t282*t38;
    const double t284 = t114*t120;
    const double t285 = t284 + t126;
    const double t286 = t111*t40;
    const double t287 = t285*p[64] - t286*p[61];
    const double t288 = t287*t42;
    const double t289 = t209*t210;
    const double t290 = t289 + t213;
    const double t291 = t44*t220;
    const double t292 = t290*p[76] - t291*p[73];
    const double t293 = t292*t46;
    const double t294 = (((t247*t88 + t250*t108) + (t129*t253 + t256*p[52])) + ((t258*t136 + t261*p[64]) + (t264*p[76] + t266*t201))) + t269*t113 - (((t243*t26 + t29*t274) + (t33*t278 + t37*t283)) + (t41*t288 + t45*t293));
    const double t295 = t294*t77;
    const double t296 = (((t247*t61 + t250*t56) + (t143*t253 + t256*p[53])) + ((t258*t135 + t261*p[65]) + (t264*p[77] + t266*t58))) + t269*t54 - (((p[3] + t243*t52) + (t76*t295 + t66*t274)) + ((t68*t278 + t70*t283) + (t72*t288 + t74*t293)));
    const double t297 = t296*t105;
    const double t298 = 1.0/t1;
    const double t299 = p[29]*p[25];
    const double t300 = p[31]*p[25];
    const double t301 = t299 + t300;
    const double t302 = t298*t301;
    const double t303 = (((p[2] + t85*t250) + (t247*t204 + t142*t253)) + ((t256*p[54] + t258*t134) + (t261*p[66] + t264*p[78]))) + (t266*t208 + t269*t87) - (((t243*t83 + t100*t295) + (t104*t297 + t90*t274)) + ((t92*t278 + t94*t283) + (t96*t288 + t98*t293)));
    const double t304 = 1.0/t107;
    const double t305 = t303*t304;
    const double t306 = p[41]*p[37];
    const double t307 = t306 + p[43]*p[37];
    const double t308 = 1.0/t2;
    const double t309 = t307*t308;
    const double t310 = ((((p[4] + t108*((t108*t117 + t127*t113) + t128*p[64])) + (t129*((t129*t140 + t152*t136) + t155*p[52]) + t162*p[20])) + ((t162*p[17] + t164*p[18]) + (t164*p[16] + t165*p[31]))) + (((t165*p[29] + t172*p[44]) + (t172*p[41] + t177*p[30])) + ((t177*p[28] + t178*p[43]) + (t178*p[41] + t136*((t129*t152 + t184*t136) + t185*p[52]))))) + ((((t186*p[19] + t186*p[17]) + (t188*p[42] + t188*p[40])) + ((t192*p[32] + t192*p[29]) + (t113*((t108*t127 + t198*t113) + t200*p[64]) + t201*((t215*t88 + t223*t201) + t225*p[76])))) + ((t88*((t229*t88 + t215*t201) + t230*p[76]) + p[52]*((t23*t231 + t185*t136) + t232*p[52])) + (p[64]*((t108*t128 + t200*t113) + t233*p[64]) + p[76]*((t230*t88 + t225*t201) + t234*p[76])))) - ((((t236*t238 + t243*t242) + (t294*t295 + t296*t297)) + ((t302*t301 + t303*t305) + (t307*t309 + t273*t274))) + ((t277*t278 + t282*t283) + (t287*t288 + t292*t293)));
    if (!(t310 > 0.0) || !isfinite(t310)) return 2;
    const double t311 = (t143*t140 + t152*t135) + t155*p[53];
    const double t312 = (t143*t152 + t184*t135) + t185*p[53];
    const double t313 = (t229*t61 + t215*t58) + t230*p[77];
    const double t314 = (t127*t54 + t117*t56) + t128*p[65];
    const double t315 = (t127*t56 + t198*t54) + t200*p[65];
    const double t316 = (t200*t54 + t128*t56) + t233*p[65];
    const double t317 = (t215*t61 + t223*t58) + t225*p[77];
    const double t318 = (t51*t231 + t185*t135) + t232*p[53];
    const double t319 = (t230*t61 + t225*t58) + t234*p[77];
    const double t320 = p[37]*p[36] - p[39]*p[34];
    const double t321 = t167*t320;
    const double t322 = t169*p[35];
    const double t323 = t321 + t322;
    const double t324 = (t323*t323);
    const double t325 = p[13]*p[12] - p[15]*p[10];
    const double t326 = t157*t325;
    const double t327 = t159*p[11];
    const double t328 = t326 + t327;
    const double t329 = (t328*t328);
    const double t330 = p[25]*p[24] - p[27]*p[22];
    const double t331 = t173*p[23] - t175*t330;
    const double t332 = (t331*t331);
    const double t333 = t157*p[11] - t159*t325;
    const double t334 = (t333*t333);
    const double t335 = (p[38]*p[38]);
    const double t336 = (p[14]*p[14]);
    const double t337 = (p[26]*p[26]);
    const double t338 = t167*p[35] - t169*t320;
    const double t339 = (t338*t338);
    const double t340 = t173*t330;
    const double t341 = t175*p[23];
    const double t342 = t340 + t341;
    const double t343 = (t342*t342);
    const double t344 = p[29]*p[26];
    const double t345 = p[31]*p[26];
    const double t346 = t344 + t345;
    const double t347 = t346*t298;
    const double t348 = t240*p[77] - t241*p[74];
    const double t349 = t24*t348;
    const double t350 = t248*p[65] - t267*p[62];
    const double t351 = t251*p[53] - t252*p[50];
    const double t352 = t244*p[77] - t246*p[74];
    const double t353 = t254*t143 + t255*t135;
    const double t354 = t259*t56 + t260*t54;
    const double t355 = t262*t61 + t263*t58;
    const double t356 = t252*t51 + t257*p[53];
    const double t357 = t249*t102 + t268*p[65];
    const double t358 = t246*t49 + t265*p[77];
    const double t359 = t271*p[53] - t272*p[50];
    const double t360 = t359*t30;
    const double t361 = t275*p[53] - t276*p[50];
    const double t362 = t361*t34;
    const double t363 = t280*p[65] - t281*p[62];
    const double t364 = t363*t38;
    const double t365 = t285*p[65] - t286*p[62];
    const double t366 = t365*t42;
    const double t367 = t290*p[77] - t291*p[74];
    const double t368 = t367*t46;
    const double t369 = (((p[3] + t108*t350) + (t129*t351 + t352*t88)) + ((t353*p[52] + t354*p[64]) + (t355*p[76] + t356*t136))) + (t357*t113 + t358*t201) - (((t349*t26 + t29*t360) + (t33*t362 + t37*t364)) + (t41*t366 + t45*t368));
    const double t370 = t369*t77;
    const double t371 = (((t143*t351 + t352*t61) + (t353*p[53] + t350*t56)) + ((t354*p[65] + t355*p[77]) + (t356*t135 + t357*t54))) + t358*t58 - (((t349*t52 + t76*t370) + (t66*t360 + t68*t362)) + ((t70*t364 + t72*t366) + t74*t368));
    const double t372 = t371*t105;
    const double t373 = (((t85*t350 + t142*t351) + (t204*t352 + t353*p[54])) + ((t354*p[66] + t355*p[78]) + (t356*t134 + t357*t87))) + t358*t208 - ((((p[1] + t349*t83) + (t100*t370 + t104*t372)) + ((t90*t360 + t92*t362) + (t94*t364 + t96*t366))) + t98*t368);
    const double t374 = t373*t304;
    const double t375 = p[19]*p[14];
    const double t376 = p[43]*p[38];
    const double t377 = t171*t323;
    const double t378 = t191*p[29];
    const double t379 = t191*p[32];
    const double t380 = t161*p[17];
    const double t381 = t176*p[30];
    const double t382 = t187*t338;
    const double t383 = t163*t333;
    const double t384 = t375 + p[17]*p[14];
    const double t385 = t384*t237;
    const double t386 = p[41]*p[38];
    const double t387 = t376 + t386;
    const double t388 = t387*t308;
    const double t389 = ((((p[5] + t235*p[14]) + (t375*p[13] + t376*p[37])) + ((t108*t314 + t129*t311) + (t136*t312 + t313*t88))) + (((t315*t113 + t377*p[44]) + (t377*p[41] + t342*t378)) + ((t342*t379 + t316*p[64]) + (t317*t201 + t318*p[52])))) + ((((t328*t380 + t319*p[76]) + (t331*t381 + t382*p[42])) + ((t382*p[40] + t383*p[18]) + (t383*p[16] + t299*p[26]))) + ((t300*p[26] + t306*p[38]) + (t161*t328*p[20] + t176*t331*p[28]))) - ((((t236*t385 + t349*t242) + (t294*t370 + t296*t372)) + ((t303*t374 + t347*t301) + (t307*t388 + t273*t360))) + ((t277*t362 + t282*t364) + (t287*t366 + t292*t368)));
    const double t390 = 1.0/t310;
    const double t391 = t389*t390;
    const double t392 = ((((p[7] + t143*t311) + (t135*t312 + t313*t61)) + ((t314*t56 + t315*t54) + (t316*p[65] + t317*t58))) + (((t318*p[53] + t319*p[77]) + (t324*p[44] + t324*p[41])) + ((t329*p[20] + t329*p[17]) + (t332*p[30] + t332*p[28])))) + ((((t334*p[18] + t334*p[16]) + (t335*p[43] + t335*p[41])) + ((t336*p[19] + t336*p[17]) + (t337*p[31] + t337*p[29]))) + ((t339*p[42] + t339*p[40]) + (t343*p[32] + t343*p[29]))) - ((((t346*t347 + t349*t348) + (t369*t370 + t371*t372)) + ((t373*t374 + t389*t391) + (t387*t388 + t384*t385))) + (((t359*t360 + t361*t362) + (t363*t364 + t365*t366)) + t367*t368));
    if (!(t392 > 0.0) || !isfinite(t392)) return 2;
    const double t393 = (t85*t117 + t127*t87) + t128*p[66];
    const double t394 = (t142*t140 + t152*t134) + t155*p[54];
    const double t395 = (t204*t229 + t215*t208) + t230*p[78];
    const double t396 = (t142*t152 + t134*t184) + t185*p[54];
    const double t397 = (t204*t215 + t223*t208) + t225*p[78];
    const double t398 = (t85*t127 + t198*t87) + t200*p[66];
    const double t399 = (t85*t128 + t200*t87) + t233*p[66];
    const double t400 = (t82*t231 + t134*t185) + t232*p[54];
    const double t401 = (t204*t230 + t225*t208) + t234*p[78];
    const double t402 = p[38]*p[34] - p[37]*p[35];
    const double t403 = t167*t402;
    const double t404 = t169*p[36];
    const double t405 = t403 + t404;
    const double t406 = (t405*t405);
    const double t407 = p[26]*p[22] - p[25]*p[23];
    const double t408 = t173*p[24] - t175*t407;
    const double t409 = (t408*t408);
    const double t410 = (p[15]*p[15]);
    const double t411 = t173*t407;
    const double t412 = t175*p[24];
    const double t413 = t411 + t412;
    const double t414 = (t413*t413);
    const double t415 = t167*p[36] - t169*t402;
    const double t416 = (t415*t415);
    const double t417 = p[14]*p[10] - p[13]*p[11];
    const double t418 = t157*p[12] - t159*t417;
    const double t419 = (t418*t418);
    const double t420 = (p[39]*p[39]);
    const double t421 = t157*t417;
    const double t422 = t159*p[12];
    const double t423 = t421 + t422;
    const double t424 = (t423*t423);
    const double t425 = (p[27]*p[27]);
    const double t426 = t240*p[78] - t241*p[75];
    const double t427 = t426*t24;
    const double t428 = p[31]*p[27] + p[29]*p[27];
    const double t429 = t428*t298;
    const double t430 = t248*p[66] - t249*t103;
    const double t431 = t251*p[54] - t252*p[51];
    const double t432 = t244*p[78] - t246*p[75];
    const double t433 = t254*t142 + t255*t134;
    const double t434 = t267*t81 + t268*p[66];
    const double t435 = t246*t80 + t265*p[78];
    const double t436 = t85*t259 + t260*t87;
    const double t437 = t262*t204 + t263*t208;
    const double t438 = t252*t82 + t257*p[54];
    const double t439 = t271*p[54] - t272*p[51];
    const double t440 = t439*t30;
    const double t441 = t275*p[54] - t276*p[51];
    const double t442 = t441*t34;
    const double t443 = t280*p[66] - t281*p[63];
    const double t444 = t443*t38;
    const double t445 = t285*p[66] - t286*p[63];
    const double t446 = t445*t42;
    const double t447 = t290*p[78] - t291*p[75];
    const double t448 = t447*t46;
    const double t449 = (((t108*t430 + t129*t431) + (t432*t88 + t433*p[52])) + ((t434*t113 + t435*t201) + (t436*p[64] + t437*p[76]))) + t438*t136 - (((p[2] + t427*t26) + (t29*t440 + t33*t442)) + ((t37*t444 + t41*t446) + t45*t448));
    const double t450 = t449*t77;
    const double t451 = (((p[1] + t143*t431) + (t432*t61 + t430*t56)) + ((t433*p[53] + t434*t54) + (t435*t58 + t436*p[65]))) + (t437*p[77] + t438*t135) - (((t427*t52 + t76*t450) + (t66*t440 + t68*t442)) + ((t70*t444 + t72*t446) + t74*t448));
    const double t452 = t451*t105;
    const double t453 = (((t85*t430 + t142*t431) + (t204*t432 + t433*p[54])) + ((t434*t87 + t435*t208) + (t436*p[66] + t437*p[78]))) + t438*t134 - (((t427*t83 + t100*t450) + (t104*t452 + t90*t440)) + ((t92*t442 + t94*t444) + (t96*t446 + t98*t448)));
    const double t454 = t453*t304;
    const double t455 = p[43]*p[39];
    const double t456 = p[17]*p[15];
    const double t457 = t423*p[20];
    const double t458 = t405*p[44];
    const double t459 = t405*p[41];
    const double t460 = t408*p[28];
    const double t461 = p[19]*p[15];
    const double t462 = t163*t418;
    const double t463 = t187*t415;
    const double t464 = t456 + t461;
    const double t465 = t464*t237;
    const double t466 = t455 + p[41]*p[39];
    const double t467 = t466*t308;
    const double t468 = ((((p[6] + t455*p[37]) + (t108*t393 + t129*t394)) + ((t456*p[13] + t161*t457) + (t171*t458 + t171*t459))) + (((t176*t460 + t136*t396) + (t378*t413 + t380*t423)) + ((t381*t408 + t379*t413) + (t395*t88 + t397*t201)))) + ((((t398*t113 + t399*p[64]) + (t400*p[52] + t401*p[76])) + ((t461*p[13] + t462*p[18]) + (t462*p[16] + t463*p[42]))) + ((t463*p[40] + t299*p[27]) + (t300*p[27] + t306*p[39]))) - ((((t236*t465 + t427*t242) + (t294*t450 + t296*t452)) + ((t303*t454 + t429*t301) + (t307*t467 + t273*t440))) + ((t277*t442 + t282*t444) + (t287*t446 + t292*t448)));
    const double t469 = t468*t390;
    const double t470 = t342*t413;
    const double t471 = t338*t415;
    const double t472 = t333*t418;
    const double t473 = t331*t408;
    const double t474 = ((((p[8] + t455*p[38]) + (t143*t394 + t456*p[14])) + ((t135*t396 + t323*t458) + (t323*t459 + t328*t457))) + (((t395*t61 + t393*t56) + (t397*t58 + t398*t54)) + ((t399*p[65] + t400*p[53]) + (t401*p[77] + t461*p[14])))) + ((((t470*p[32] + t470*p[29]) + (t471*p[42] + t471*p[40])) + ((t472*p[18] + t472*p[16]) + (t473*p[30] + t473*p[28]))) + ((t344*p[27] + t345*p[27]) + (t386*p[39] + t328*t423*p[17]))) - ((((t346*t429 + t427*t348) + (t369*t450 + t371*t452)) + ((t373*t454 + t389*t469) + (t387*t467 + t384*t465))) + (((t359*t440 + t361*t442) + (t363*t444 + t365*t446)) + t367*t448));
    const double t475 = 1.0/t392;
    const double t476 = t474*t475;
    const double t477 = ((((p[9] + t85*t393) + (t142*t394 + t204*t395)) + ((t134*t396 + t397*t208) + (t398*t87 + t399*p[66]))) + (((t400*p[54] + t401*p[78]) + (t406*p[44] + t406*p[41])) + ((t409*p[30] + t409*p[28]) + (t410*p[19] + t410*p[17])))) + ((((t414*p[32] + t414*p[29]) + (t416*p[42] + t416*p[40])) + ((t419*p[18] + t419*p[16]) + (t420*p[43] + t420*p[41]))) + ((t424*p[20] + t424*p[17]) + (t425*p[31] + t425*p[29]))) - ((((t426*t427 + t428*t429) + (t449*t450 + t451*t452)) + ((t453*t454 + t468*t469) + (t474*t476 + t466*t467))) + (((t464*t465 + t439*t440) + (t441*t442 + t443*t444)) + (t445*t446 + t447*t448)));
    if (!(t477 > 0.0) || !isfinite(t477)) return 2;
    const double t478 = 1.0/t477;
    const double t479 = p[16]*p[21];
    const double t480 = p[40]*p[45];
    const double t481 = x[3] - (((t27*x[17] + t31*x[12]) + (t35*x[13] + t39*x[14])) + (t43*x[15] + t47*x[16]));
    const double t482 = x[4] - (((t53*x[17] + t78*t481) + (t67*x[12] + t69*x[13])) + ((t71*x[14] + t73*x[15]) + t75*x[16]));
    const double t483 = x[5] - (((t84*x[17] + t101*t481) + (t106*t482 + t91*x[12])) + ((t93*x[13] + t95*x[14]) + (t97*x[15] + t99*x[16])));
    const double t484 = p[28]*p[33];
    const double t485 = x[0] - ((((t163*t479 + t176*t484) + (t187*t480 + t243*x[17])) + ((t295*t481 + t297*t482) + (t302*x[7] + t305*t483))) + (((t309*x[8] + t274*x[12]) + (t278*x[13] + t238*x[6])) + ((t283*x[14] + t288*x[15]) + t293*x[16])));
    const double t486 = x[1] - ((((t331*t484 + t338*t480) + (t333*t479 + t349*x[17])) + ((t370*t481 + t372*t482) + (t374*t483 + t347*x[7]))) + (((t391*t485 + t388*x[8]) + (t360*x[12] + t362*x[13])) + ((t385*x[6] + t364*x[14]) + (t366*x[15] + t368*x[16]))));
    const double t487 = x[2] - (((((t460*p[33] + t418*t479) + (t415*t480 + t427*x[17])) + ((t450*t481 + t452*t482) + (t454*t483 + t469*t485))) + (((t476*t486 + t429*x[7]) + (t467*x[8] + t440*x[12])) + ((t442*x[13] + t444*x[14]) + (t465*x[6] + t446*x[15])))) + t448*x[16]);
    const double t488 = t478*t487;
    const double t489 = t475*t486 - t476*t488;
    const double t490 = t390*t485 - (t391*t489 + t469*t488);
    const double t491 = t304*t483 - ((t305*t490 + t374*t489) + t454*t488);
    const double t492 = t105*t482 - ((t106*t491 + t297*t490) + (t372*t489 + t452*t488));
    const double o0 = (u[0] + x[1]*t488) + x[4]*t491 - (x[2]*t489 + x[5]*t492);
    const double t493 = t77*t481 - (((t78*t492 + t101*t491) + (t295*t490 + t370*t489)) + t450*t488);
    const double o1 = (u[1] + x[2]*t490) + x[5]*t493 - (x[0]*t488 + x[3]*t491);
    const double o2 = (u[2] + x[0]*t489) + x[3]*t492 - (x[1]*t490 + x[4]*t493);
    const double o3 = u[3] + t488*x[4] - t489*x[5];
    const double o4 = u[4] + t490*x[5] - t488*x[3];
    const double o5 = u[5] + t489*x[3] - t490*x[4];
    const double t494 = (t163*t490 + t333*t489) + t418*t488;
    const double t495 = t494*((t161*t490 + t328*t489) + t423*t488);
    const double t496 = -((t161*t490 + t328*t489) + t423*t488);
    const double o6 = ((u[6] + t495*p[20]) + (t495*p[17] + t494*t496*p[18])) + t496*p[16]*(t494 + p[21]);
    const double t497 = (t176*t490 + t331*t489) + t408*t488;
    const double t498 = t497*((t191*t490 + t342*t489) + t413*t488);
    const double t499 = -((t191*t490 + t342*t489) + t413*t488);
    const double o7 = ((u[7] + t498*p[32]) + (t498*p[29] + t497*t499*p[30])) + t499*p[28]*(t497 + p[33]);
    const double t500 = (t187*t490 + t338*t489) + t415*t488;
    const double t501 = t500*((t171*t490 + t323*t489) + t405*t488);
    const double t502 = -((t171*t490 + t323*t489) + t405*t488);
    const double o8 = ((u[8] + t501*p[44]) + (t501*p[41] + t500*t502*p[42])) + t502*p[40]*(t500 + p[45]);
    const double t503 = t237*x[6] - ((t238*t490 + t385*t489) + t465*t488);
    const double o9 = t503;
    const double t504 = t298*x[7] - ((t302*t490 + t347*t489) + t429*t488);
    const double o10 = t504;
    const double t505 = t308*x[8] - ((t309*t490 + t388*t489) + t467*t488);
    const double o11 = t505;
    const double t506 = (p[52]*t490 + p[53]*t489) + p[54]*t488;
    const double t507 = t3*((t134*t491 + t135*t492) + t136*t493);
    const double t508 = (t129*t490 + t142*t488) + t143*t489;
    const double t509 = -(t507 + t3*t132*t508);
    const double t510 = 2.0*t3;
    const double t511 = t181 + t510*x[18];
    const double t512 = (t134*t488 + t135*t489) + t136*t490;
    const double t513 = (p[52]*t493 + p[53]*t492) + p[54]*t491;
    const double t514 = -(t270 + t148);
    const double t515 = t132*t506;
    const double t516 = t3*t512*t513 - t506*t507;
    const double t517 = p[57]/t130;
    const double o12 = (1.0/2.0)*((t506*(0.78299175603962579*t509 + t506*t511) + t512*((t146*t513 + t512*t511) + t514*t508)) + t508*(t512*t514 - t146*t515)) + 0.39149587801981289*t516 - 12.362363368326191*t517*x[18];
    const double t518 = t180 + t510*x[19];
    const double t519 = -(t150 + t151);
    const double o13 = (1.0/2.0)*((t506*(0.43393589511071928*t509 + t506*t518) + t512*((t149*t513 + t512*t518) + t508*t519)) + t508*(t512*t519 - t149*t515)) + 0.21696794755535964*t516 - 485.51881851337106*t517*x[19];
    const double t520 = (p[64]*t490 + p[65]*t489) + p[66]*t488;
    const double t521 = t7*((t87*t491 + t54*t492) + t113*t493);
    const double t522 = (t85*t488 + t108*t490) + t56*t489;
    const double t523 = -(t521 + t7*t522*t111);
    const double t524 = 2.0*t7;
    const double t525 = t195 + t524*x[20];
    const double t526 = (t87*t488 + t54*t489) + t113*t490;
    const double t527 = (p[64]*t493 + p[65]*t492) + p[66]*t491;
    const double t528 = -(t279 + t125);
    const double t529 = t520*t111;
    const double t530 = t527*t7;
    const double t531 = t526*t530 - t520*t521;
    const double t532 = p[69]/t109;
    const double o14 = (1.0/2.0)*((t520*(0.78299175603962579*t523 + t520*t525) + t526*((t526*t525 + t527*t122) + t528*t522)) + t522*(t526*t528 - t529*t122)) + 0.39149587801981289*t531 - 12.362363368326191*t532*x[20];
    const double t533 = t194 + t524*x[21];
    const double t534 = -(t284 + t126);
    const double o15 = (1.0/2.0)*((t520*(0.43393589511071928*t523 + t520*t533) + t526*((0.43393589511071928*t530 + t526*t533) + t522*t534)) + t522*(t526*t534 - t529*t120)) + 0.21696794755535964*t531 - 485.51881851337106*t532*x[21];
    const double t535 = (p[76]*t490 + p[77]*t489) + p[78]*t488;
    const double t536 = t11*((t208*t491 + t58*t492) + t201*t493);
    const double t537 = (t204*t488 + t61*t489) + t88*t490;
    const double t538 = -(t536 + t537*t11*t220);
    const double t539 = 2.0*t11;
    const double t540 = t218 + t539*x[22];
    const double t541 = (t208*t488 + t58*t489) + t201*t490;
    const double t542 = (p[76]*t493 + p[77]*t492) + p[78]*t491;
    const double t543 = -(t289 + t213);
    const double t544 = t535*t220;
    const double t545 = t541*t542*t11 - t535*t536;
    const double t546 = p[81]/t226;
    const double o16 = (1.0/2.0)*((t535*(0.78299175603962579*t538 + t535*t540) + t541*((t541*t540 + t542*t210) + t543*t537)) + t537*(t541*t543 - t544*t210)) + 0.39149587801981289*t545 - 12.362363368326191*t546*x[22];
    const double t547 = t217 + t539*x[23];
    const double t548 = -(t239 + t214);
    const double o17 = (1.0/2.0)*((t535*(0.43393589511071928*t538 + t535*t547) + t541*((t541*t547 + t542*t206) + t537*t548)) + t537*(t541*t548 - t544*t206)) + 0.21696794755535964*t545 - 485.51881851337106*t546*x[23];
    const double t549 = t30*x[12] - (((t31*t493 + t67*t492) + (t91*t491 + t274*t490)) + (t360*t489 + t440*t488));
    const double o18 = t549;
    const double t550 = t34*x[13] - (((t35*t493 + t69*t492) + (t93*t491 + t278*t490)) + (t362*t489 + t442*t488));
    const double o19 = t550;
    const double t551 = t38*x[14] - (((t39*t493 + t71*t492) + (t95*t491 + t283*t490)) + (t364*t489 + t444*t488));
    const double o20 = t551;
    const double t552 = t42*x[15] - (((t43*t493 + t73*t492) + (t97*t491 + t288*t490)) + (t366*t489 + t446*t488));
    const double o21 = t552;
    const double t553 = t46*x[16] - (((t47*t493 + t75*t492) + (t99*t491 + t293*t490)) + (t368*t489 + t448*t488));
    const double o22 = t553;
    const double t554 = t24*x[17] - (((t27*t493 + t53*t492) + (t84*t491 + t243*t490)) + (t349*t489 + t427*t488));
    const double o23 = t554;
    const double o24 = (1.0/2.0)*(-((t490*x[25] + t489*x[26]) + t488*x[27]));
    const double o25 = (1.0/2.0)*(t490*x[24] + t488*x[26] - t489*x[27]);
    const double o26 = (1.0/2.0)*(t490*x[27] + t489*x[24] - t488*x[25]);
    const double o27 = (1.0/2.0)*(t489*x[25] + t488*x[24] - t490*x[26]);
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
    const double a0 = p[17]*p[13];
    const double a1 = p[19]*p[13];
    const double a2 = p[19]*p[14];
    const double a3 = p[17]*p[15];
    const double a4 = p[29]*p[25];
    const double a5 = p[31]*p[26];
    const double a6 = p[29]*p[27];
    const double a7 = p[31]*p[27];
    const double a8 = p[41]*p[37];
    const double a9 = p[43]*p[38];
    const double a10 = p[41]*p[39];
    const double a11 = p[43]*p[39];
    const double a12 = 1.0*p[55];
    const double a13 = a12*p[56];
    const double a14 = p[53]*p[51] - p[54]*p[50];
    const double a15 = 0.78299175603962579*p[55];
    const double a16 = p[54]*p[49] - p[52]*p[51];
    const double a17 = p[52]*p[50] - p[53]*p[49];
    const double a18 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double a19 = a15*a18;
    const double a20 = 1.0/p[56];
    const double a21 = a20*p[51];
    const double a22 = a20*p[47];
    const double a23 = a20*p[49];
    const double a24 = (a21*p[48] + a22*p[50]) + a23*p[46];
    const double a25 = a15*p[56];
    const double a26 = a24*a25;
    const double a27 = p[55]*(p[56]*p[56]);
    const double a28 = 0.56882574370991079*a27;
    const double a29 = a26 + a28;
    const double a30 = a18*p[51];
    const double a31 = 0.43393589511071928*p[55];
    const double a32 = a18*a31;
    const double a33 = a31*p[56];
    const double a34 = 0.090766786886386966*a27;
    const double a35 = a34 + a24*a33;
    const double a36 = 1.0*p[67];
    const double a37 = a36*p[68];
    const double a38 = p[65]*p[63] - p[66]*p[62];
    const double a39 = 0.78299175603962579*p[67];
    const double a40 = p[66]*p[61] - p[64]*p[63];
    const double a41 = p[64]*p[62] - p[65]*p[61];
    const double a42 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double a43 = a39*a42;
    const double a44 = 1.0/p[68];
    const double a45 = a44*p[63];
    const double a46 = a44*p[62];
    const double a47 = a44*p[61];
    const double a48 = (a45*p[60] + a46*p[59]) + a47*p[58];
    const double a49 = a39*p[68];
    const double a50 = a48*a49;
    const double a51 = p[67]*(p[68]*p[68]);
    const double a52 = 0.56882574370991079*a51;
    const double a53 = a50 + a52;
    const double a54 = 0.43393589511071928*p[67];
    const double a55 = a42*a54;
    const double a56 = a54*p[68];
    const double a57 = 0.090766786886386966*a51;
    const double a58 = a57 + a48*a56;
    const double a59 = 1.0*p[79];
    const double a60 = a59*p[80];
    const double a61 = p[77]*p[75] - p[78]*p[74];
    const double a62 = 0.78299175603962579*p[79];
    const double a63 = p[78]*p[73] - p[76]*p[75];
    const double a64 = a63*p[79];
    const double a65 = p[76]*p[74] - p[77]*p[73];
    const double a66 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double a67 = a62*a66;
    const double a68 = 1.0/p[80];
    const double a69 = a68*p[72];
    const double a70 = a68*p[74];
    const double a71 = a68*p[73];
    const double a72 = (a69*p[75] + a70*p[71]) + a71*p[70];
    const double a73 = a62*p[80];
    const double a74 = a72*a73;
    const double a75 = p[79]*(p[80]*p[80]);
    const double a76 = 0.56882574370991079*a75;
    const double a77 = a74 + a76;
    const double a78 = 0.43393589511071928*p[79];
    const double a79 = a66*a78;
    const double a80 = a78*p[80];
    const double a81 = 0.090766786886386966*a75;
    const double a82 = a81 + a72*a80;
    const double a83 = a59*a68;
    const double a84 = a36*a44;
    const double a85 = a12*a20;
    const double a86 = a63*a68;
    const double a87 = a59*a86;
    const double a88 = a40*a44;
    const double a89 = a36*a38;
    const double a90 = a16*a20;
    const double a91 = a12*a14;
    const double a92 = a36*a46;
    const double a93 = a60*p[77];
    const double a94 = a13*p[52];
    const double a95 = a61*a68;
    const double a96 = a41*a44;
    const double a97 = a17*a20;
    const double a98 = a12*a21;
    const double a99 = a59*p[75];
    const double a100 = a37*p[66];
    const double a101 = a59*a66;
    const double a102 = a60*a72;
    const double a103 = 0.5*a75;
    const double a104 = a102 + a103;
    const double a105 = a104*p[76] - a101*p[73];
    const double a106 = a36*a42;
    const double a107 = a37*a48;
    const double a108 = 0.5*a51;
    const double a109 = a107 + a108;
    const double a110 = a109*p[64] - a106*p[61];
    const double a111 = a110*a44;
    const double a112 = a12*a18;
    const double a113 = a13*a24;
    const double a114 = 0.5*a27;
    const double a115 = a113 + a114;
    const double a116 = a115*p[52] - a112*p[49];
    const double a117 = a14*a20;
    const double a118 = a80*x[23];
    const double a119 = a73*x[22];
    const double a120 = (a65*a69 + a86*p[71]) + a95*p[70];
    const double a121 = a120*a60;
    const double a122 = -((a118 + a119) + a121);
    const double a123 = a101*a61 + a122*p[76];
    const double a124 = a56*x[21];
    const double a125 = a49*x[20];
    const double a126 = a38*a44;
    const double a127 = (a126*p[58] + a88*p[59]) + a96*p[60];
    const double a128 = a127*a37;
    const double a129 = -((a124 + a125) + a128);
    const double a130 = a106*a38 + a129*p[64];
    const double a131 = a33*x[19];
    const double a132 = a25*x[18];
    const double a133 = (a117*p[46] + a16*a22) + a97*p[48];
    const double a134 = a13*a133;
    const double a135 = -((a131 + a132) + a134);
    const double a136 = a112*a14 + a135*p[52];
    const double a137 = -(a102 + a103);
    const double a138 = (a118 + a119) + a121;
    const double a139 = a137*a95 + a138*a71;
    const double a140 = -(a107 + a108);
    const double a141 = (a124 + a125) + a128;
    const double a142 = a126*a140 + a141*a47;
    const double a143 = -(a113 + a114);
    const double a144 = (a131 + a132) + a134;
    const double a145 = a117*a143 + a144*a23;
    const double a146 = a109*p[65] - a106*p[62];
    const double a147 = a146*a44;
    const double a148 = a101*a63 + a122*p[77];
    const double a149 = a106*a40 + a129*p[65];
    const double a150 = a115*p[53] - a112*p[50];
    const double a151 = a112*a16 + a135*p[53];
    const double a152 = a104*p[77] - a101*p[74];
    const double a153 = a140*a88 + a141*a46;
    const double a154 = a20*p[50];
    const double a155 = a143*a90 + a144*a154;
    const double a156 = a137*a86 + a138*a70;
    const double a157 = a104*p[78] - a101*p[75];
    const double a158 = a115*p[54] - a12*a30;
    const double a159 = a101*a65 + a122*p[78];
    const double a160 = a106*a41 + a129*p[66];
    const double a161 = a65*a68;
    const double a162 = a68*p[75];
    const double a163 = a137*a161 + a138*a162;
    const double a164 = a140*a96 + a141*a45;
    const double a165 = a109*p[66] - a106*p[63];
    const double a166 = a165*a44;
    const double a167 = a143*a97 + a144*a21;
    const double a168 = a112*a17 + a135*p[54];
    const double a169 = a13*(a18*a18);
    const double a170 = (a13*(a24*a24) + 1.0*a24*a27) + 0.33333333333333331*p[55]*(p[56]*p[56]*p[56]);
    const double a171 = a169 + a170;
    const double a172 = -(((a114*a133 + a131*a24) + (a134*a24 + a26*x[18])) + (a28*x[18] + a34*x[19]));
    const double a173 = p[56]*x[19];
    const double a174 = p[56]*x[18];
    const double a175 = -((a134*a18 + a173*a32) + a174*a19);
    const double a176 = a60*(a66*a66);
    const double a177 = a120*p[80]*p[79];
    const double a178 = ((a60*(a120*a120) + a60*(x[22]*x[22])) + (a60*(x[23]*x[23]) + 0.86787179022143857*a177*x[23])) + 1.5659835120792516*a177*x[22];
    const double a179 = a176 + a178;
    const double a180 = a68*(-(((a103*a120 + a118*a72) + (a121*a72 + a74*x[22])) + (a76*x[22] + a81*x[23])));
    const double a181 = -(a102*a66 + a103*a66);
    const double a182 = a133*p[55];
    const double a183 = ((a13*(a133*a133) + a13*(x[18]*x[18])) + (a13*(x[19]*x[19]) + 0.86787179022143857*a173*a182)) + 1.5659835120792516*a174*a182;
    const double a184 = a169 + a183;
    const double a185 = -(a113*a18 + a114*a18);
    const double a186 = a170 + a183;
    const double a187 = -((a118*a66 + a119*a66) + a121*a66);
    const double a188 = a187*a68;
    const double a189 = (a60*(a72*a72) + 1.0*a72*a75) + 0.33333333333333331*p[79]*(p[80]*p[80]*p[80]);
    const double a190 = a178 + a189;
    const double a191 = p[27]*p[23] - p[26]*p[24];
    const double a192 = cos(x[10]);
    const double a193 = sin(x[10]);
    const double a194 = a191*a192 + a193*p[22];
    const double a195 = (a194*a194);
    const double a196 = (p[25]*p[25]);
    const double a197 = (p[13]*p[13]);
    const double a198 = p[39]*p[35] - p[38]*p[36];
    const double a199 = cos(x[11]);
    const double a200 = sin(x[11]);
    const double a201 = a198*a199 + a200*p[34];
    const double a202 = (a201*a201);
    const double a203 = a199*p[34] - a198*a200;
    const double a204 = (a203*a203);
    const double a205 = p[15]*p[11] - p[14]*p[12];
    const double a206 = sin(x[9]);
    const double a207 = cos(x[9]);
    const double a208 = a207*p[10] - a205*a206;
    const double a209 = (a208*a208);
    const double a210 = -(((a108*a127 + a124*a48) + (a128*a48 + a50*x[20])) + (a52*x[20] + a57*x[21]));
    const double a211 = a37*(a42*a42);
    const double a212 = a127*p[68]*p[67];
    const double a213 = ((a37*(a127*a127) + a37*(x[20]*x[20])) + (a37*(x[21]*x[21]) + 0.86787179022143857*a212*x[21])) + 1.5659835120792516*a212*x[20];
    const double a214 = a211 + a213;
    const double a215 = -(a107*a42 + a108*a42);
    const double a216 = (p[37]*p[37]);
    const double a217 = (a37*(a48*a48) + 1.0*a48*a51) + 0.33333333333333331*p[67]*(p[68]*p[68]*p[68]);
    const double a218 = a211 + a217;
    const double a219 = a218*a44;
    const double a220 = -((a124*a42 + a125*a42) + a128*a42);
    const double a221 = a176 + a189;
    const double a222 = a192*p[22] - a191*a193;
    const double a223 = (a222*a222);
    const double a224 = a205*a207 + a206*p[10];
    const double a225 = (a224*a224);
    const double a226 = a213 + a217;
    const double a227 = (a210*a88 + a214*a46) + a215*p[65];
    const double a228 = (a154*a184 + a172*a90) + a185*p[53];
    const double a229 = (a210*a46 + a218*a88) + a220*p[65];
    const double a230 = p[37]*p[36] - p[39]*p[34];
    const double a231 = a199*a230 + a200*p[35];
    const double a232 = a201*a231;
    const double a233 = p[13]*p[12] - p[15]*p[10];
    const double a234 = a206*p[11] + a207*a233;
    const double a235 = a224*a234;
    const double a236 = (a154*a185 + a175*a90) + a186*p[53];
    const double a237 = (a180*p[74] + a187*p[77]) + a221*a86;
    const double a238 = (a154*a172 + a171*a90) + a175*p[53];
    const double a239 = (a215*a46 + a220*a88) + a226*p[65];
    const double a240 = a68*((a179*a70 + a180*a63) + a181*p[77]);
    const double a241 = (a181*a70 + a188*a63) + a190*p[77];
    const double a242 = p[25]*p[24] - p[27]*p[22];
    const double a243 = a192*a242 + a193*p[23];
    const double a244 = a194*a243;
    const double a245 = a192*p[23] - a193*a242;
    const double a246 = a222*a245;
    const double a247 = a207*p[11] - a206*a233;
    const double a248 = a208*a247;
    const double a249 = a199*p[35] - a200*a230;
    const double a250 = a203*a249;
    const double a251 = (a171*a97 + a172*a21) + a175*p[54];
    const double a252 = (a162*a179 + a180*a65) + a181*p[78];
    const double a253 = p[38]*p[34] - p[37]*p[35];
    const double a254 = a199*a253 + a200*p[36];
    const double a255 = a201*a254;
    const double a256 = (a161*a221 + a180*p[75]) + a187*p[78];
    const double a257 = p[26]*p[22] - p[25]*p[23];
    const double a258 = a192*a257 + a193*p[24];
    const double a259 = a258*p[29];
    const double a260 = a44*((a210*a45 + a219*a41) + a220*p[66]);
    const double a261 = p[14]*p[10] - p[13]*p[11];
    const double a262 = a206*p[12] + a207*a261;
    const double a263 = a262*p[17];
    const double a264 = a258*p[32];
    const double a265 = a262*p[20];
    const double a266 = (a172*a97 + a184*a21) + a185*p[54];
    const double a267 = a199*p[36] - a200*a253;
    const double a268 = a203*a267;
    const double a269 = a192*p[24] - a193*a257;
    const double a270 = a222*a269;
    const double a271 = (a175*a97 + a185*a21) + a186*p[54];
    const double a272 = (a162*a181 + a188*a65) + a190*p[78];
    const double a273 = (a210*a96 + a214*a45) + a215*p[66];
    const double a274 = a207*p[12] - a206*a261;
    const double a275 = a208*a274;
    const double a276 = (a215*a45 + a220*a96) + a226*p[66];
    const double a277 = (a231*a231);
    const double a278 = (p[38]*p[38]);
    const double a279 = (a243*a243);
    const double a280 = (p[26]*p[26]);
    const double a281 = (p[14]*p[14]);
    const double a282 = (a247*a247);
    const double a283 = (a245*a245);
    const double a284 = (a249*a249);
    const double a285 = (a234*a234);
    const double a286 = a231*a254;
    const double a287 = a249*a267;
    const double a288 = a247*a274;
    const double a289 = a245*a269;
    const double a290 = (p[39]*p[39]);
    const double a291 = (a258*a258);
    const double a292 = (p[15]*p[15]);
    const double a293 = (p[27]*p[27]);
    const double a294 = (a269*a269);
    const double a295 = (a254*a254);
    const double a296 = (a267*a267);
    const double a297 = (a274*a274);
    const double a298 = (a262*a262);
    L[0] = p[19] + p[17];
    L[1] = a0 + a1;
    L[2] = a2 + p[17]*p[14];
    L[3] = a3 + p[19]*p[15];
    L[4] = p[31] + p[29];
    L[5] = a4 + p[31]*p[25];
    L[6] = a5 + p[29]*p[26];
    L[7] = a6 + a7;
    L[8] = p[43] + p[41];
    L[9] = a8 + p[43]*p[37];
    L[10] = a9 + p[41]*p[38];
    L[11] = a10 + a11;
    L[12] = a13;
    L[13] = a14*a15;
    L[14] = a15*a16;
    L[15] = a15*a17;
    L[16] = a29*p[52] - a19*p[49];
    L[17] = a29*p[53] - a19*p[50];
    L[18] = a29*p[54] - a15*a30;
    L[19] = a13;
    L[20] = a14*a31;
    L[21] = a16*a31;
    L[22] = a17*a31;
    L[23] = a35*p[52] - a32*p[49];
    L[24] = a35*p[53] - a32*p[50];
    L[25] = a35*p[54] - a30*a31;
    L[26] = a37;
    L[27] = a38*a39;
    L[28] = a39*a40;
    L[29] = a39*a41;
    L[30] = a53*p[64] - a43*p[61];
    L[31] = a53*p[65] - a43*p[62];
    L[32] = a53*p[66] - a43*p[63];
    L[33] = a37;
    L[34] = a38*a54;
    L[35] = a40*a54;
    L[36] = a41*a54;
    L[37] = a58*p[64] - a55*p[61];
    L[38] = a58*p[65] - a55*p[62];
    L[39] = a58*p[66] - a55*p[63];
    L[40] = a60;
    L[41] = a61*a62;
    L[42] = 0.78299175603962579*a64;
    L[43] = a62*a65;
    L[44] = a77*p[76] - a67*p[73];
    L[45] = a77*p[77] - a67*p[74];
    L[46] = a77*p[78] - a67*p[75];
    L[47] = a60;
    L[48] = a61*a78;
    L[49] = 0.43393589511071928*a64;
    L[50] = a65*a78;
    L[51] = a82*p[76] - a79*p[73];
    L[52] = a82*p[77] - a79*p[74];
    L[53] = a82*p[78] - a79*p[75];
    L[54] = (((p[0] + a13*(p[52]*p[52])) + (a37*(p[64]*p[64]) + a60*(p[76]*p[76]))) + ((a83*(a61*a61) + a83*(p[73]*p[73])) + (a84*(a38*a38) + a84*(p[61]*p[61])))) + (a85*(a14*a14) + a85*(p[49]*p[49]));
    L[55] = (((a61*a87 + a88*a89) + (a90*a91 + a92*p[61])) + ((a93*p[76] + a94*p[53]) + (a12*a23*p[50] + a37*p[64]*p[65]))) + a59*a71*p[74];
    L[56] = (((a100*p[64] + a71*a99) + (a89*a96 + a91*a97)) + ((a94*p[54] + a98*p[49]) + (a36*a47*p[63] + a59*a65*a95))) + a60*p[76]*p[78];
    L[57] = (((a105*a95 + a111*a38) + (a116*a117 + a123*a71)) + ((a130*a47 + a136*a23) + (a139*p[76] + a142*p[64]))) + a145*p[52];
    L[58] = (((p[3] + a117*a150) + (a147*a38 + a148*a71)) + ((a149*a47 + a151*a23) + (a152*a95 + a153*p[64]))) + (a155*p[52] + a156*p[76]);
    L[59] = (((a117*a158 + a157*a95) + (a159*a71 + a160*a47)) + ((a163*p[76] + a164*p[64]) + (a166*a38 + a167*p[52]))) + a168*a23 - p[2];
    L[60] = (((p[0] + a13*(p[53]*p[53])) + (a37*(p[65]*p[65]) + a60*(p[77]*p[77]))) + ((a83*(a63*a63) + a83*(p[74]*p[74])) + (a84*(a40*a40) + a84*(p[62]*p[62])))) + (a85*(a16*a16) + a85*(p[50]*p[50]));
    L[61] = (((a100*p[65] + a65*a87) + (a70*a99 + a92*p[63])) + ((a93*p[78] + a98*p[50]) + (a12*a16*a97 + a13*p[53]*p[54]))) + a36*a41*a88;
    L[62] = (((a105*a86 + a110*a88) + (a116*a90 + a123*a70)) + ((a130*a46 + a136*a154) + (a139*p[77] + a142*p[65]))) + a145*p[53] - p[3];
    L[63] = (((a146*a88 + a148*a70) + (a149*a46 + a150*a90)) + ((a151*a154 + a152*a86) + (a153*p[65] + a155*p[53]))) + a156*p[77];
    L[64] = (((p[1] + a154*a168) + (a157*a86 + a158*a90)) + ((a159*a70 + a160*a46) + (a163*p[77] + a164*p[65]))) + (a165*a88 + a167*p[53]);
    L[65] = (((p[0] + a13*(p[54]*p[54])) + (a37*(p[66]*p[66]) + a60*(p[78]*p[78]))) + ((a83*(a65*a65) + a83*(p[75]*p[75])) + (a84*(a41*a41) + a84*(p[63]*p[63])))) + (a85*(a17*a17) + a85*(p[51]*p[51]));
    L[66] = (((p[2] + a105*a161) + (a111*a41 + a116*a97)) + ((a123*a162 + a130*a45) + (a136*a21 + a139*p[78]))) + (a142*p[66] + a145*p[54]);
    L[67] = (((a147*a41 + a148*a162) + (a149*a45 + a150*a97)) + ((a151*a21 + a152*a161) + (a153*p[66] + a155*p[54]))) + a156*p[78] - p[1];
    L[68] = (((a157*a161 + a158*a97) + (a159*a162 + a160*a45)) + ((a163*p[78] + a164*p[66]) + (a166*a41 + a167*p[54]))) + a168*a21;
    L[69] = ((((p[4] + a117*((a117*a171 + a172*a23) + a175*p[52])) + (a126*((a210*a47 + a219*a38) + a220*p[64]) + a195*p[32])) + ((a195*p[29] + a196*p[31]) + (a196*p[29] + a197*p[19]))) + (((a197*p[17] + a202*p[44]) + (a202*p[41] + a204*p[42])) + ((a204*p[40] + a209*p[18]) + (a209*p[16] + a216*p[43])))) + ((((a216*p[41] + a223*p[30]) + (a223*p[28] + a225*p[20])) + ((a225*p[17] + a23*((a117*a172 + a184*a23) + a185*p[52])) + (a47*((a126*a210 + a214*a47) + a215*p[64]) + a71*((a179*a71 + a180*a61) + a181*p[76])))) + ((a95*((a180*p[73] + a187*p[76]) + a221*a95) + p[52]*((a117*a175 + a185*a23) + a186*p[52])) + (p[64]*((a126*a220 + a215*a47) + a226*p[64]) + p[76]*((a181*a71 + a188*a61) + a190*p[76]))));
    L[70] = ((((p[5] + a0*p[14]) + (a1*p[14] + a117*a238)) + ((a126*a229 + a227*a47) + (a228*a23 + a232*p[44]))) + (((a232*p[41] + a235*p[20]) + (a235*p[17] + a236*p[52])) + ((a237*a95 + a239*p[64]) + (a240*p[73] + a241*p[76])))) + ((((a244*p[32] + a244*p[29]) + (a246*p[30] + a246*p[28])) + ((a248*p[18] + a248*p[16]) + (a250*p[42] + a250*p[40]))) + ((a4*p[26] + a5*p[25]) + (a8*p[38] + a9*p[37])));
    L[71] = ((((p[6] + a0*p[15]) + (a1*p[15] + a11*p[37])) + ((a117*a251 + a194*a259) + (a194*a264 + a224*a263))) + (((a224*a265 + a23*a266) + (a252*a71 + a255*p[44])) + ((a255*p[41] + a256*a95) + (a260*a38 + a268*p[42])))) + ((((a268*p[40] + a270*p[30]) + (a270*p[28] + a271*p[52])) + ((a272*p[76] + a273*a47) + (a275*p[18] + a275*p[16]))) + ((a276*p[64] + a4*p[27]) + (a7*p[25] + a8*p[39])));
    L[72] = ((((p[7] + a154*a228) + (a227*a46 + a229*a88)) + ((a236*p[53] + a237*a86) + (a238*a90 + a239*p[65]))) + (((a240*p[74] + a241*p[77]) + (a277*p[44] + a277*p[41])) + ((a278*p[43] + a278*p[41]) + (a279*p[32] + a279*p[29])))) + ((((a280*p[31] + a280*p[29]) + (a281*p[19] + a281*p[17])) + ((a282*p[18] + a282*p[16]) + (a283*p[30] + a283*p[28]))) + ((a284*p[42] + a284*p[40]) + (a285*p[20] + a285*p[17])));
    L[73] = ((((p[8] + a10*p[38]) + (a11*p[38] + a154*a266)) + ((a2*p[15] + a234*a263) + (a234*a265 + a243*a259))) + (((a243*a264 + a251*a90) + (a252*a70 + a256*a86)) + ((a260*a40 + a271*p[53]) + (a272*p[77] + a273*a46)))) + ((((a276*p[65] + a286*p[44]) + (a286*p[41] + a287*p[42])) + ((a287*p[40] + a288*p[18]) + (a288*p[16] + a289*p[30]))) + ((a289*p[28] + a3*p[14]) + (a6*p[26] + a7*p[26])));
    L[74] = ((((p[9] + a161*a256) + (a162*a252 + a21*a266)) + ((a251*a97 + a260*a41) + (a271*p[54] + a272*p[78]))) + (((a273*a45 + a276*p[66]) + (a290*p[43] + a290*p[41])) + ((a291*p[32] + a291*p[29]) + (a292*p[19] + a292*p[17])))) + ((((a293*p[31] + a293*p[29]) + (a294*p[30] + a294*p[28])) + ((a295*p[44] + a295*p[41]) + (a296*p[42] + a296*p[40]))) + ((a297*p[18] + a297*p[16]) + (a298*p[20] + a298*p[17])));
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
    rc = smallsat_cmg_check_pd_(pd, SMALLSAT_CMG_PD_NONE_, SMALLSAT_CMG_NPD);
    /* x and u are scanned only if the program fails: each entry is read and every operation
     * carries NaN and Inf along, so a non-finite one fails a check (code 2 or 3, nothing written) */
    if (rc == 2 && (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU))) return 1;
    if (rc) return rc;
    rc = smallsat_cmg_rhs_core_(x, u, pd, xdot, 1, 0);
    if (rc == 0) return 0;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU)) return 1;
    if (!smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_cmg_rhs does */
    return rc == 3 ? smallsat_cmg_rhs_core_(x, u, pd, xdot, 0, 0) : rc;
}

/* the velocities the rhs core computes (smallsat_cmg_rhs_prepared_vbar), then -1 */
const int smallsat_cmg_rhs_vbar_slot[SMALLSAT_CMG_RHS_NVBAR + 1] = {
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
    10,
    11,
    12,
    13,
    14,
    -1
};

/* what smallsat_cmg_rhs_prepared checks of (u, pd) on every call, checked once: 0 if
 * smallsat_cmg_rhs_prepared_vbar(x, u, pd) returns what smallsat_cmg_rhs_prepared(x, u, pd) returns
 * (code and xdot) at every x, else the code smallsat_cmg_rhs_prepared returns at a finite x
 * (SMALLSAT_CMG_ERR_ABI, 1 u or an entry of pd non-finite, 2 a parameter-only pivot not > 0) */
int smallsat_cmg_rhs_vbar_check(const double *restrict u, const double *restrict pd)
{
    if (!smallsat_cmg_abi_ok_(pd)) return SMALLSAT_CMG_ERR_ABI;
    if (!smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(pd, SMALLSAT_CMG_NPD)) return 1;
    return smallsat_cmg_check_pd_(pd, SMALLSAT_CMG_NPD, SMALLSAT_CMG_NPD);
}

/* smallsat_cmg_rhs_prepared for (u, pd) that smallsat_cmg_rhs_vbar_check accepted: per call only x is
 * checked (1 if not finite); the same code and xdot, and on 0 the velocities the rhs computes,
 * vbar[smallsat_cmg_rhs_vbar_slot[j]], j < SMALLSAT_CMG_RHS_NVBAR (the other entries not written) */
int smallsat_cmg_rhs_prepared_vbar(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict vbar)
{
    /* x is scanned only if the program fails (as in smallsat_cmg_rhs_prepared): each entry is read
     * and every operation carries NaN and Inf along, so a non-finite one fails a check (code 2
     * or 3, nothing written); u and pd are finite (smallsat_cmg_rhs_vbar_check) */
    int rc = smallsat_cmg_rhs_core_(x, u, pd, xdot, 2, vbar);
    if (rc == 0) return 0;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_cmg_rhs_prepared does */
    return rc == 3 ? smallsat_cmg_rhs_core_(x, u, pd, xdot, 0, vbar) : rc;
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
    Phi[54] = L[13];
    Phi[138] = L[13];
    Phi[69] = L[14];
    Phi[139] = L[14];
    Phi[84] = L[15];
    Phi[140] = L[15];
    Phi[9] = L[16];
    Phi[135] = L[16];
    Phi[24] = L[17];
    Phi[136] = L[17];
    Phi[39] = L[18];
    Phi[137] = L[18];
    Phi[160] = L[19];
    Phi[55] = L[20];
    Phi[153] = L[20];
    Phi[70] = L[21];
    Phi[154] = L[21];
    Phi[85] = L[22];
    Phi[155] = L[22];
    Phi[10] = L[23];
    Phi[150] = L[23];
    Phi[25] = L[24];
    Phi[151] = L[24];
    Phi[40] = L[25];
    Phi[152] = L[25];
    Phi[176] = L[26];
    Phi[56] = L[27];
    Phi[168] = L[27];
    Phi[71] = L[28];
    Phi[169] = L[28];
    Phi[86] = L[29];
    Phi[170] = L[29];
    Phi[11] = L[30];
    Phi[165] = L[30];
    Phi[26] = L[31];
    Phi[166] = L[31];
    Phi[41] = L[32];
    Phi[167] = L[32];
    Phi[192] = L[33];
    Phi[57] = L[34];
    Phi[183] = L[34];
    Phi[72] = L[35];
    Phi[184] = L[35];
    Phi[87] = L[36];
    Phi[185] = L[36];
    Phi[12] = L[37];
    Phi[180] = L[37];
    Phi[27] = L[38];
    Phi[181] = L[38];
    Phi[42] = L[39];
    Phi[182] = L[39];
    Phi[208] = L[40];
    Phi[58] = L[41];
    Phi[198] = L[41];
    Phi[73] = L[42];
    Phi[199] = L[42];
    Phi[88] = L[43];
    Phi[200] = L[43];
    Phi[13] = L[44];
    Phi[195] = L[44];
    Phi[28] = L[45];
    Phi[196] = L[45];
    Phi[43] = L[46];
    Phi[197] = L[46];
    Phi[224] = L[47];
    Phi[59] = L[48];
    Phi[213] = L[48];
    Phi[74] = L[49];
    Phi[214] = L[49];
    Phi[89] = L[50];
    Phi[215] = L[50];
    Phi[14] = L[51];
    Phi[210] = L[51];
    Phi[29] = L[52];
    Phi[211] = L[52];
    Phi[44] = L[53];
    Phi[212] = L[53];
    Phi[48] = L[54];
    Phi[63] = L[55];
    Phi[49] = L[55];
    Phi[78] = L[56];
    Phi[50] = L[56];
    Phi[3] = L[57];
    Phi[45] = L[57];
    Phi[18] = L[58];
    Phi[46] = L[58];
    Phi[33] = L[59];
    Phi[47] = L[59];
    Phi[64] = L[60];
    Phi[79] = L[61];
    Phi[65] = L[61];
    Phi[4] = L[62];
    Phi[60] = L[62];
    Phi[19] = L[63];
    Phi[61] = L[63];
    Phi[34] = L[64];
    Phi[62] = L[64];
    Phi[80] = L[65];
    Phi[5] = L[66];
    Phi[75] = L[66];
    Phi[20] = L[67];
    Phi[76] = L[67];
    Phi[35] = L[68];
    Phi[77] = L[68];
    Phi[0] = L[69];
    Phi[15] = L[70];
    Phi[1] = L[70];
    Phi[30] = L[71];
    Phi[2] = L[71];
    Phi[16] = L[72];
    Phi[31] = L[73];
    Phi[17] = L[73];
    Phi[32] = L[74];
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
    const double t0 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t1 = 1.0/p[68];
    const double t2 = t1*p[63];
    const double t3 = t1*p[62];
    const double t4 = t1*p[61];
    const double t5 = (t2*vb[5] + t3*vb[4]) + t4*vb[3];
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
    const double t17 = (t13*p[60] + t15*p[59]) + t16*p[58];
    const double t18 = t17*t7;
    const double t19 = -((t0*t10 + t0*t12) + t0*t18);
    const double t20 = (p[64]*vb[0] + p[65]*vb[1]) + p[66]*vb[2];
    const double t21 = t7*(t0*t0);
    const double t22 = (t2*p[60] + t3*p[59]) + t4*p[58];
    const double t23 = p[67]*(p[68]*p[68]);
    const double t24 = (p[68]*p[68]*p[68]);
    const double t25 = (t7*(t22*t22) + 1.0*t22*t23) + 0.33333333333333331*t24*p[67];
    const double t26 = t1*vb[1];
    const double t27 = (t13*vb[2] + t14*t26) + t16*vb[0];
    const double t28 = (t2*vb[2] + t26*p[62]) + t4*vb[0];
    const double t29 = t22*t9;
    const double t30 = 0.090766786886386966*t23;
    const double t31 = 0.56882574370991079*t23;
    const double t32 = 0.5*t23;
    const double t33 = -(((t12*t22 + t17*t32) + (t18*t22 + t29*x[21])) + (t30*x[21] + t31*x[20]));
    const double t34 = t22*t7;
    const double t35 = -(t32 + t34);
    const double t36 = (p[64]*vb[3] + p[65]*vb[4]) + p[66]*vb[5];
    const double t37 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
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
    const double t49 = (t45*vb[5] + t47*vb[4]) + t48*vb[3];
    const double t50 = 1.0*t38;
    const double t51 = t49*t50;
    const double t52 = t43*vb[2];
    const double t53 = t43*vb[1];
    const double t54 = (t44*t52 + t46*t53) + t48*vb[0];
    const double t55 = t43*p[75];
    const double t56 = t43*p[74];
    const double t57 = t43*p[73];
    const double t58 = (t55*p[72] + t56*p[71]) + t57*p[70];
    const double t59 = t39*x[23];
    const double t60 = t41*x[22];
    const double t61 = p[79]*(p[80]*p[80]);
    const double t62 = 0.090766786886386966*t61;
    const double t63 = (t45*p[72] + t47*p[71]) + t48*p[70];
    const double t64 = t50*t63;
    const double t65 = 0.56882574370991079*t61;
    const double t66 = 0.5*t61;
    const double t67 = -(((t58*t59 + t58*t60) + (t58*t64 + t62*x[23])) + (t63*t66 + t65*x[22]));
    const double t68 = t50*(t37*t37);
    const double t69 = t38*t63;
    const double t70 = (x[23]*x[23]);
    const double t71 = (x[22]*x[22]);
    const double t72 = ((t50*t70 + t50*t71) + (t50*(t63*t63) + 0.86787179022143857*t69*x[23])) + 1.5659835120792516*t69*x[22];
    const double t73 = (t52*p[75] + t53*p[74]) + t57*vb[0];
    const double t74 = (t59 + t60) + t64;
    const double t75 = (p[76]*vb[3] + p[77]*vb[4]) + p[78]*vb[5];
    const double t76 = (p[76]*vb[0] + p[77]*vb[1]) + p[78]*vb[2];
    const double t77 = t50*t58;
    const double t78 = -(t37*t66 + t37*t77);
    const double t79 = t9*vb[12];
    const double t80 = t11*vb[11];
    const double t81 = (t13*vb[5] + t15*vb[4]) + t16*vb[3];
    const double t82 = t7*t81;
    const double t83 = t17*t6;
    const double t84 = (x[21]*x[21]);
    const double t85 = (x[20]*x[20]);
    const double t86 = ((t7*t84 + t7*t85) + (t7*(t17*t17) + 0.86787179022143857*t83*x[21])) + 1.5659835120792516*t83*x[20];
    const double t87 = (t10 + t12) + t18;
    const double t88 = -(t0*t32 + t0*t34);
    const double t89 = t37*t50;
    const double t90 = t66 + t77;
    const double t91 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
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
    const double t104 = (t101*vb[4] + t102*t103) + t99*vb[5];
    const double t105 = 1.0*t92;
    const double t106 = t104*t105;
    const double t107 = t97*p[51];
    const double t108 = t97*p[50];
    const double t109 = t97*p[46];
    const double t110 = (t107*p[48] + t108*p[47]) + t109*p[49];
    const double t111 = t95*x[18];
    const double t112 = t93*x[19];
    const double t113 = (t101*p[47] + t102*t109) + t99*p[48];
    const double t114 = t105*t110;
    const double t115 = p[55]*(p[56]*p[56]);
    const double t116 = 0.090766786886386966*t115;
    const double t117 = 0.56882574370991079*t115;
    const double t118 = 0.5*t115;
    const double t119 = -(((t110*t111 + t110*t112) + (t113*t114 + t113*t118)) + (t116*x[19] + t117*x[18]));
    const double t120 = t97*vb[2];
    const double t121 = t97*vb[1];
    const double t122 = t97*vb[0];
    const double t123 = (t100*t121 + t102*t122) + t120*t98;
    const double t124 = t105*t113;
    const double t125 = (t111 + t112) + t124;
    const double t126 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t127 = t105*(t91*t91);
    const double t128 = t113*t92;
    const double t129 = (x[19]*x[19]);
    const double t130 = (x[18]*x[18]);
    const double t131 = ((t105*t129 + t105*t130) + (t105*(t113*t113) + 0.86787179022143857*t128*x[19])) + 1.5659835120792516*t128*x[18];
    const double t132 = (t120*p[51] + t121*p[50]) + t122*p[49];
    const double t133 = -(t114*t91 + t118*t91);
    const double t134 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t135 = t0*t7;
    const double t136 = t32 + t34;
    const double t137 = (t103*p[49] + t107*vb[5]) + t108*vb[4];
    const double t138 = t105*t91;
    const double t139 = t105*t137;
    const double t140 = -((t111 + t112) + t124);
    const double t141 = -((t10 + t12) + t18);
    const double t142 = (t55*vb[5] + t56*vb[4]) + t57*vb[3];
    const double t143 = -((t59 + t60) + t64);
    const double t144 = -((t37*t59 + t37*t60) + t37*t64);
    const double t145 = (p[80]*p[80]*p[80]);
    const double t146 = (t50*(t58*t58) + 1.0*t58*t61) + 0.33333333333333331*t145*p[79];
    const double t147 = t62 + t39*t58;
    const double t148 = t65 + t41*t58;
    const double t149 = t29 + t30;
    const double t150 = t31 + t11*t22;
    const double t151 = -((t111*t91 + t112*t91) + t124*t91);
    const double t152 = (p[56]*p[56]*p[56]);
    const double t153 = (t105*(t110*t110) + 1.0*t110*t115) + 0.33333333333333331*t152*p[55];
    const double t154 = t114 + t118;
    const double t155 = t116 + t110*t93;
    const double t156 = t117 + t110*t95;
    const double t157 = t142*t50;
    const double t158 = p[13]*p[12] - p[15]*p[10];
    const double t159 = cos(x[9]);
    const double t160 = sin(x[9]);
    const double t161 = p[14]*p[10] - p[13]*p[11];
    const double t162 = p[15]*p[11] - p[14]*p[12];
    const double t163 = (((vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11])) + vb[2]*(t159*t161 + t160*p[12]))*((vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11])) + vb[2]*(t159*t161 + t160*p[12])));
    const double t164 = (1.0/2.0)*p[17];
    const double t165 = -(t114 + t118);
    const double t166 = -(t66 + t77);
    const double t167 = p[38]*p[34] - p[37]*p[35];
    const double t168 = cos(x[11]);
    const double t169 = sin(x[11]);
    const double t170 = p[37]*p[36] - p[39]*p[34];
    const double t171 = p[39]*p[35] - p[38]*p[36];
    const double t172 = (1.0/2.0)*(((vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35])) + vb[2]*(t167*t168 + t169*p[36]))*((vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35])) + vb[2]*(t167*t168 + t169*p[36])));
    const double t173 = t132*t91;
    const double t174 = p[26]*p[22] - p[25]*p[23];
    const double t175 = sin(x[10]);
    const double t176 = cos(x[10]);
    const double t177 = p[25]*p[24] - p[27]*p[22];
    const double t178 = p[27]*p[23] - p[26]*p[24];
    const double t179 = (vb[0]*(t176*p[22] - t175*t178) + vb[1]*(t176*p[23] - t175*t177)) + vb[2]*(t176*p[24] - t174*t175);
    const double t180 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t181 = (1.0/2.0)*(((vb[0]*(t175*p[22] + t176*t178) + vb[1]*(t175*p[23] + t176*t177)) + vb[2]*(t174*t176 + t175*p[24]))*((vb[0]*(t175*p[22] + t176*t178) + vb[1]*(t175*p[23] + t176*t177)) + vb[2]*(t174*t176 + t175*p[24])));
    const double t182 = (vb[0]*(t159*p[10] - t160*t162) + vb[1]*(t159*p[11] - t158*t160)) + vb[2]*(t159*p[12] - t160*t161);
    const double t183 = (((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    const double t184 = (vb[0]*(t168*p[34] - t169*t171) + vb[1]*(t168*p[35] - t169*t170)) + vb[2]*(t168*p[36] - t167*t169);
    const double t185 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
    const double t186 = t37*t73;
    const double t187 = t0*t28;
    TV[0] = (((((t163*t164 + t164*t183) + (t172*p[44] + t172*p[41])) + ((t180*p[43] + t180*p[41]) + (t181*p[32] + t181*p[29]))) + (((t185*p[31] + t185*p[29]) + ((1.0/2.0)*t104*((t106 + t94) + (t96 + t134*t154) - t132*t138) + (1.0/2.0)*t123*(((t119*t132 + t123*(t127 + t153)) + (t126*t165 + t134*t151)) + t139*t91))) + (((1.0/2.0)*t126*((t105*t126 + t123*t165) + t125*t132) + (1.0/2.0)*t132*((t119*t123 + t125*t126) + (t132*(t127 + t131) + t133*t134) - ((t106*t91 + t91*t94) + t91*t96))) + ((1.0/2.0)*t134*(((t104*t154 + t123*t151) + (t132*t133 + t134*(t131 + t153))) + ((t137*t140 + t155*vb[10]) + t156*vb[9])) + (1.0/2.0)*t137*((t139 + t123*t138) + t134*t140))))) + (((((1.0/2.0)*t142*((t157 + t143*t76) + t54*t89) + (1.0/2.0)*t163*p[20]) + ((1.0/2.0)*t183*p[19] + (1.0/2.0)*t20*(((t136*t81 + t141*t5) + (t149*vb[12] + t150*vb[11])) + ((t19*t27 + t20*(t25 + t86)) + t28*t88)))) + (((1.0/2.0)*t27*(((t0*t8 + t19*t20) + (t27*(t21 + t25) + t28*t33)) + t35*t36) + (1.0/2.0)*t28*((t20*t88 + t27*t33) + (t28*(t21 + t86) + t36*t87) - ((t0*t79 + t0*t80) + t0*t82))) + ((1.0/2.0)*t36*((t27*t35 + t28*t87) + t36*t7) + (1.0/2.0)*t49*((t40 + t42) + (t51 + t76*t90) - t73*t89)))) + ((((1.0/2.0)*t5*((t8 + t135*t27) + t141*t20) + (1.0/2.0)*t54*(((t144*t76 + t157*t37) + (t166*t75 + t54*(t146 + t68))) + t67*t73)) + ((1.0/2.0)*t73*((t54*t67 + t73*(t68 + t72)) + (t74*t75 + t76*t78) - ((t37*t40 + t37*t42) + t37*t51)) + (1.0/2.0)*t75*((t166*t54 + t50*t75) + t73*t74))) + (((1.0/2.0)*t76*(((t142*t143 + t144*t54) + (t147*vb[14] + t148*vb[13])) + ((t49*t90 + t73*t78) + t76*(t146 + t72))) + (1.0/2.0)*t81*((t79 + t80) + (t82 + t136*t20) - t135*t28)) + ((1.0/2.0)*p[18]*(t182*t182) + (1.0/2.0)*p[30]*(t179*t179)))))) + (((((1.0/2.0)*p[42]*(t184*t184) + (1.0/2.0)*p[16]*((t182 + p[21])*(t182 + p[21]))) + ((1.0/2.0)*p[28]*((t179 + p[33])*(t179 + p[33])) + (1.0/2.0)*p[40]*((t184 + p[45])*(t184 + p[45])))) + (((1.0/2.0)*vb[9]*((t104*t95 + t105*vb[9]) + t134*t156 - t173*t95) + (1.0/2.0)*vb[10]*((t104*t93 + t105*vb[10]) + t134*t155 - t173*t93)) + ((1.0/2.0)*vb[11]*((t11*t81 + t150*t20) + t7*vb[11] - t11*t187) + (1.0/2.0)*vb[12]*((t149*t20 + t7*vb[12]) + t81*t9 - t187*t9)))) + ((((1.0/2.0)*vb[13]*((t148*t76 + t41*t49) + t50*vb[13] - t186*t41) + (1.0/2.0)*vb[14]*((t147*t76 + t39*t49) + t50*vb[14] - t186*t39)) + ((1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4]) + (1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5]))) + (((1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2])) + ((1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1])))));
    TV[1] = (1.0/2.0)*((p[57]*(12.362363368326191*t130 + 485.51881851337106*t129)/t152 + p[69]*(12.362363368326191*t85 + 485.51881851337106*t84)/t24) + p[81]*(12.362363368326191*t71 + 485.51881851337106*t70)/t145);
    return 0;
}

int smallsat_cmg_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NWORK0_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    P[0] = (((vb[6]*u[6] + vb[7]*u[7]) + (vb[8]*u[8] + u[3]*vb[3])) + ((u[4]*vb[4] + u[5]*vb[5]) + (u[0]*vb[0] + u[1]*vb[1]))) + u[2]*vb[2];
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
    const double t31 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t32 = p[64]*p[62] - p[65]*p[61];
    const double t33 = 1.0/p[68];
    const double t34 = t32*t33;
    const double t35 = p[66]*p[61] - p[64]*p[63];
    const double t36 = t33*t35;
    const double t37 = p[65]*p[63] - p[66]*p[62];
    const double t38 = t33*t37;
    const double t39 = (t34*p[60] + t36*p[59]) + t38*p[58];
    const double t40 = p[68]*p[67];
    const double t41 = 1.0*t40;
    const double t42 = t39*t41;
    const double t43 = t31*t42;
    const double t44 = t41*(t31*t31);
    const double t45 = t33*p[63];
    const double t46 = t33*p[62];
    const double t47 = t33*p[61];
    const double t48 = (t45*p[60] + t46*p[59]) + t47*p[58];
    const double t49 = p[67]*(p[68]*p[68]);
    const double t50 = (p[68]*p[68]*p[68]);
    const double t51 = (t41*(t48*t48) + 1.0*t48*t49) + 0.33333333333333331*t50*p[67];
    const double t52 = t44 + t51;
    const double t53 = 0.5*t49;
    const double t54 = -(t39*t53 + t42*t48);
    const double t55 = t38*t52 + t47*t54 - t43*p[64];
    const double t56 = p[77]*p[75] - p[78]*p[74];
    const double t57 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double t58 = p[76]*p[74] - p[77]*p[73];
    const double t59 = 1.0/p[80];
    const double t60 = t58*t59;
    const double t61 = p[78]*p[73] - p[76]*p[75];
    const double t62 = t59*t61;
    const double t63 = t56*t59;
    const double t64 = (t60*p[72] + t62*p[71]) + t63*p[70];
    const double t65 = 1.0*t57*t64*p[79];
    const double t66 = t59*p[75];
    const double t67 = t59*p[74];
    const double t68 = t59*p[73];
    const double t69 = (t66*p[72] + t67*p[71]) + t68*p[70];
    const double t70 = p[80]*p[79];
    const double t71 = 1.0*t70;
    const double t72 = t69*t71;
    const double t73 = p[79]*(p[80]*p[80]);
    const double t74 = 0.5*t73;
    const double t75 = -(t57*t72 + t57*t74);
    const double t76 = t59*t75;
    const double t77 = t71*(t64*t64);
    const double t78 = (p[80]*p[80]*p[80]);
    const double t79 = (t71*(t69*t69) + 1.0*t69*t73) + 0.33333333333333331*t78*p[79];
    const double t80 = t77 + t79;
    const double t81 = t76*p[73] + t80*p[76] - t56*t65;
    const double t82 = 1.0*t31*t39*p[67];
    const double t83 = t41*t48;
    const double t84 = -(t31*t53 + t31*t83);
    const double t85 = t41*(t39*t39);
    const double t86 = t51 + t85;
    const double t87 = t47*t84 + t86*p[64] - t37*t82;
    const double t88 = (p[37]*p[37]);
    const double t89 = (p[25]*p[25]);
    const double t90 = t44 + t85;
    const double t91 = (t38*t54 + t47*t90) + t84*p[64];
    const double t92 = (p[13]*p[13]);
    const double t93 = t64*t71;
    const double t94 = t57*t93;
    const double t95 = t71*(t57*t57);
    const double t96 = t79 + t95;
    const double t97 = t59*t96;
    const double t98 = -(t64*t74 + t69*t93);
    const double t99 = t56*t97 + t68*t98 - t94*p[76];
    const double t100 = t7*t9 + t8*p[22];
    const double t101 = (t100*t100);
    const double t102 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t103 = p[56]*p[55];
    const double t104 = 1.0*t103;
    const double t105 = t104*(t102*t102);
    const double t106 = 1.0/p[56];
    const double t107 = t106*p[51];
    const double t108 = t106*p[50];
    const double t109 = t106*p[49];
    const double t110 = (t107*p[48] + t108*p[47]) + t109*p[46];
    const double t111 = p[55]*(p[56]*p[56]);
    const double t112 = (p[56]*p[56]*p[56]);
    const double t113 = (t104*(t110*t110) + 1.0*t110*t111) + 0.33333333333333331*t112*p[55];
    const double t114 = t105 + t113;
    const double t115 = p[53]*p[51] - p[54]*p[50];
    const double t116 = t106*t115;
    const double t117 = p[52]*p[50] - p[53]*p[49];
    const double t118 = t106*t117;
    const double t119 = p[54]*p[49] - p[52]*p[51];
    const double t120 = t106*t119;
    const double t121 = (t116*p[46] + t118*p[48]) + t120*p[47];
    const double t122 = t104*t121;
    const double t123 = t102*t122;
    const double t124 = t104*t110;
    const double t125 = 0.5*t111;
    const double t126 = -(t121*t124 + t121*t125);
    const double t127 = t109*t126 + t114*t116 - t123*p[52];
    const double t128 = t104*(t121*t121);
    const double t129 = t105 + t128;
    const double t130 = -(t102*t124 + t102*t125);
    const double t131 = (t109*t129 + t116*t126) + t130*p[52];
    const double t132 = t2*t4 + t3*p[34];
    const double t133 = (t132*t132);
    const double t134 = (t10*t10);
    const double t135 = t77 + t95;
    const double t136 = (t135*t68 + t63*t98) + t75*p[76];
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
    const double t173 = (t135*t67 + t62*t98) + t75*p[77];
    const double t174 = t33*t90;
    const double t175 = t33*((t174*p[62] + t36*t54) + t84*p[65]);
    const double t176 = t106*t129;
    const double t177 = t106*((t120*t126 + t130*p[53]) + t176*p[50]);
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
    const double t218 = (t16*vb[0] + t24*vb[1]) + t30*vb[2];
    const double t219 = t218 + p[21];
    const double t220 = (t60*vb[5] + t62*vb[4]) + t63*vb[3];
    const double t221 = (t66*vb[2] + t67*vb[1]) + t68*vb[0];
    const double t222 = t221*t57;
    const double t223 = 0.43393589511071928*t70;
    const double t224 = t223*vb[14];
    const double t225 = 0.78299175603962579*t70;
    const double t226 = t225*vb[13];
    const double t227 = t220*t71;
    const double t228 = t72 + t74;
    const double t229 = (p[76]*vb[0] + p[77]*vb[1]) + p[78]*vb[2];
    const double t230 = (t10*vb[0] + t22*vb[1]) + t28*vb[2];
    const double t231 = t230 + p[33];
    const double t232 = (t66*vb[5] + t67*vb[4]) + t68*vb[3];
    const double t233 = t232*t71;
    const double t234 = (t60*vb[2] + t62*vb[1]) + t63*vb[0];
    const double t235 = t223*x[23];
    const double t236 = t225*x[22];
    const double t237 = 0.090766786886386966*t73;
    const double t238 = 0.56882574370991079*t73;
    const double t239 = t98 - ((t235*t69 + t236*t69) + (t237*x[23] + t238*x[22]));
    const double t240 = -((t94 + t235*t57) + t236*t57);
    const double t241 = -(t72 + t74);
    const double t242 = (p[76]*vb[3] + p[77]*vb[4]) + p[78]*vb[5];
    const double t243 = t33*vb[0];
    const double t244 = (t243*t37 + t34*vb[2]) + t36*vb[1];
    const double t245 = (t45*vb[5] + t46*vb[4]) + t47*vb[3];
    const double t246 = t245*t41;
    const double t247 = 0.43393589511071928*t40;
    const double t248 = t247*x[21];
    const double t249 = 0.090766786886386966*t49;
    const double t250 = 0.56882574370991079*t49;
    const double t251 = 0.78299175603962579*t40;
    const double t252 = t251*x[20];
    const double t253 = t54 - ((t248*t48 + t249*x[21]) + (t250*x[20] + t252*t48));
    const double t254 = (t243*p[61] + t45*vb[2]) + t46*vb[1];
    const double t255 = -((t43 + t248*t31) + t252*t31);
    const double t256 = (p[64]*vb[0] + p[65]*vb[1]) + p[66]*vb[2];
    const double t257 = (p[64]*vb[3] + p[65]*vb[4]) + p[66]*vb[5];
    const double t258 = -(t53 + t83);
    const double t259 = (t116*vb[0] + t118*vb[2]) + t120*vb[1];
    const double t260 = (t107*vb[5] + t108*vb[4]) + t109*vb[3];
    const double t261 = t104*t260;
    const double t262 = 0.78299175603962579*t103;
    const double t263 = t262*x[18];
    const double t264 = 0.090766786886386966*t111;
    const double t265 = 0.43393589511071928*t103;
    const double t266 = t110*t265;
    const double t267 = 0.56882574370991079*t111;
    const double t268 = t126 - ((t110*t263 + t264*x[19]) + (t266*x[19] + t267*x[18]));
    const double t269 = (t107*vb[2] + t108*vb[1]) + t109*vb[0];
    const double t270 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t271 = t265*x[19];
    const double t272 = -((t123 + t102*t263) + t102*t271);
    const double t273 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t274 = -(t124 + t125);
    const double t275 = t64*t70;
    const double t276 = (t215*t71 + t216*t71) + (0.86787179022143857*t275*x[23] + 1.5659835120792516*t275*x[22]);
    const double t277 = (t235 + t236) + t93;
    const double t278 = t247*vb[12];
    const double t279 = t251*vb[11];
    const double t280 = (t34*vb[5] + t36*vb[4]) + t38*vb[3];
    const double t281 = t280*t41;
    const double t282 = (t248 + t252) + t42;
    const double t283 = t39*t40;
    const double t284 = (t212*t41 + t213*t41) + (0.86787179022143857*t283*x[21] + 1.5659835120792516*t283*x[20]);
    const double t285 = -((t248 + t252) + t42);
    const double t286 = t102*t104;
    const double t287 = -((t122 + t263) + t271);
    const double t288 = -((t235 + t236) + t93);
    const double t289 = t237 + t223*t69;
    const double t290 = t238 + t225*t69;
    const double t291 = (t122 + t263) + t271;
    const double t292 = (1.0/2.0)*(((t132*vb[0] + t144*vb[1]) + t159*vb[2])*((t132*vb[0] + t144*vb[1]) + t159*vb[2]));
    const double t293 = t102*t269;
    const double t294 = (t116*vb[3] + t118*vb[5]) + t120*vb[4];
    const double t295 = t267 + t110*t262;
    const double t296 = t103*t121;
    const double t297 = (t104*t209 + t104*t210) + (0.86787179022143857*t296*x[19] + 1.5659835120792516*t296*x[18]);
    const double t298 = t124 + t125;
    const double t299 = t264 + t266;
    const double t300 = (t19*vb[1] + t26*vb[2]) + t5*vb[0];
    const double t301 = t300 + p[45];
    const double t302 = t262*vb[9];
    const double t303 = t265*vb[10];
    const double t304 = t104*t294;
    const double t305 = (1.0/2.0)*(((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    const double t306 = (1.0/2.0)*(((t138*vb[0] + t149*vb[1]) + t165*vb[2])*((t138*vb[0] + t149*vb[1]) + t165*vb[2]));
    const double t307 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t308 = (1.0/2.0)*(((t100*vb[0] + t146*vb[1]) + t161*vb[2])*((t100*vb[0] + t146*vb[1]) + t161*vb[2]));
    const double t309 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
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
    y[12] = ((t0*p[37] + t1*p[13]) + (t10*t11 + t12*p[25])) + (t16*t17 + t5*t6);
    y[13] = ((t0*p[38] + t1*p[14]) + (t11*t22 + t12*p[26])) + (t17*t24 + t20*p[45]);
    y[14] = ((t0*p[39] + t1*p[15]) + (t11*t28 + t12*p[27])) + (t17*t30 + t26*t6);
    y[15] = ((((p[4] + t101*p[32]) + (t101*p[29] + t109*t131)) + ((t116*t127 + t133*p[44]) + (t133*p[41] + t134*p[30]))) + (((t134*p[28] + t136*t68) + (t137*p[42] + t137*p[40])) + ((t139*p[20] + t139*p[17]) + (t140*p[18] + t140*p[16])))) + ((((t143*p[52] + t38*t55) + (t47*t91 + t63*t99)) + ((t81*p[76] + t87*p[64]) + (t88*p[43] + t88*p[41]))) + ((t89*p[31] + t89*p[29]) + (t92*p[19] + t92*p[17])));
    y[16] = ((((p[5] + t120*t127) + (t136*t67 + t143*p[53])) + ((t144*t145 + t144*t151) + (t147*p[32] + t147*p[29]))) + (((t148*p[31] + t148*p[29]) + (t150*p[20] + t150*p[17])) + ((t152*t5 + t153*p[13]) + (t154*p[50] + t155*p[43])))) + ((((t155*p[41] + t156*p[13]) + (t157*p[30] + t157*p[28])) + ((t158*p[18] + t158*p[16]) + (t20*t5 + t36*t55))) + ((t46*t91 + t62*t99) + (t81*p[77] + t87*p[65])));
    y[17] = ((((p[6] + t118*t127) + (t136*t66 + t143*p[54])) + ((t145*t159 + t151*t159) + (t154*p[51] + t160*p[43]))) + (((t160*p[41] + t162*p[32]) + (t162*p[29] + t163*p[31])) + ((t163*p[29] + t164*p[19]) + (t164*p[17] + t166*p[20])))) + ((((t166*p[17] + t167*p[30]) + (t167*p[28] + t168*p[18])) + ((t168*p[16] + t169*p[42]) + (t169*p[40] + t34*t55))) + ((t45*t91 + t60*t99) + (t81*p[78] + t87*p[66])));
    y[18] = ((((p[7] + t120*t186) + (t170*t62 + t172*t35)) + ((t173*t67 + t175*p[62]) + (t177*p[50] + t179*p[53]))) + (((t180*p[43] + t180*p[41]) + (t181*p[31] + t181*p[29])) + ((t182*p[65] + t183*p[44]) + (t183*p[41] + t184*p[19])))) + ((((t184*p[17] + t187*p[42]) + (t187*p[40] + t188*p[18])) + ((t188*p[16] + t189*p[20]) + (t189*p[17] + t190*p[32]))) + ((t190*p[29] + t191*p[30]) + (t191*p[28] + t192*p[77])));
    y[19] = ((((p[8] + t118*t186) + (t152*t26 + t153*p[15])) + ((t156*p[15] + t170*t60) + (t172*t32 + t173*t66))) + (((t175*p[63] + t177*p[51]) + (t179*p[54] + t182*p[66])) + ((t192*p[78] + t193*p[43]) + (t193*p[41] + t194*p[32])))) + ((((t194*p[29] + t195*p[44]) + (t195*p[41] + t196*p[31])) + ((t196*p[29] + t197*p[20]) + (t197*p[17] + t198*p[30]))) + ((t198*p[28] + t199*p[18]) + (t199*p[16] + t20*t26)));
    y[20] = ((((p[9] + t107*((t118*t126 + t130*p[54]) + t176*p[51])) + (t118*(t114*t118 + t185*p[51] - t123*p[54]) + t200*p[44])) + ((t200*p[41] + t201*p[43]) + (t201*p[41] + t202*p[31]))) + (((t202*p[29] + t203*p[20]) + (t203*p[17] + t204*p[19])) + ((t204*p[17] + t205*p[18]) + (t205*p[16] + t206*p[30])))) + ((((t206*p[28] + t207*p[42]) + (t207*p[40] + t208*p[32])) + ((t208*p[29] + t34*(t171*p[63] + t34*t52 - t43*p[66])) + (t45*((t174*p[63] + t34*t54) + t84*p[66]) + t60*(t58*t97 + t66*t98 - t94*p[78])))) + ((t66*((t135*t66 + t60*t98) + t75*p[78]) + p[54]*(t142*p[54] + t178*p[51] - t117*t141)) + (p[66]*(t45*t84 + t86*p[66] - t32*t82) + p[78]*(t76*p[75] + t80*p[78] - t58*t65))));
    y[21] = t211;
    y[22] = t214;
    y[23] = t217;
    y[24] = 2*(x[18] - x[19]);
    y[25] = 2*(x[20] - x[21]);
    y[26] = 2*(x[22] - x[23]);
    y[27] = (((((t211 + t214) + (t217 + t292*p[44])) + ((t292*p[41] + t305*p[19]) + (t305*p[17] + t306*p[20]))) + (((t306*p[17] + t307*p[43]) + (t307*p[41] + t308*p[32])) + ((t308*p[29] + t309*p[31]) + (t309*p[29] + (1.0/2.0)*t220*((t224 + t226) + (t227 + t228*t229) - t222*t71))))) + (((((1.0/2.0)*t221*((t221*(t135 + t276) + t229*t75) + (t234*t239 + t242*t277) - ((t224*t57 + t226*t57) + t227*t57)) + (1.0/2.0)*t229*(((t220*t228 + t221*t75) + (t229*(t276 + t80) + t232*t288)) + ((t234*t240 + t289*vb[14]) + t290*vb[13]))) + ((1.0/2.0)*t232*((t233 + t229*t288) + t234*t57*t71) + (1.0/2.0)*t234*(((t221*t239 + t229*t240) + (t233*t57 + t234*t96)) + t241*t242))) + (((1.0/2.0)*t242*((t221*t277 + t234*t241) + t242*t71) + (1.0/2.0)*t244*(((t244*t52 + t246*t31) + (t253*t254 + t255*t256)) + t257*t258)) + ((1.0/2.0)*t245*((t246 + t256*t285) + t244*t31*t41) + (1.0/2.0)*t254*((t244*t253 + t254*(t284 + t90)) + (t256*t84 + t257*t282) - ((t278*t31 + t279*t31) + t281*t31))))) + ((((1.0/2.0)*t256*(((t244*t255 + t245*t285) + (t254*t84 + t256*(t284 + t86))) + ((t280*t311 + t312*vb[11]) + t313*vb[12])) + (1.0/2.0)*t257*((t244*t258 + t254*t282) + t257*t41)) + ((1.0/2.0)*t259*(((t102*t261 + t114*t259) + (t268*t269 + t270*t272)) + t273*t274) + (1.0/2.0)*t260*((t261 + t259*t286) + t270*t287))) + (((1.0/2.0)*t269*((t130*t270 + t259*t268) + (t269*(t129 + t297) + t273*t291) - ((t102*t302 + t102*t303) + t102*t304)) + (1.0/2.0)*t270*(((t130*t269 + t259*t272) + (t260*t287 + t270*(t142 + t297))) + ((t294*t298 + t295*vb[9]) + t299*vb[10]))) + ((1.0/2.0)*t273*((t104*t273 + t259*t274) + t269*t291) + (1.0/2.0)*t280*((t278 + t279) + (t281 + t256*t311) - t310*t41)))))) + ((((((1.0/2.0)*t294*((t302 + t303) + (t304 + t270*t298) - t269*t286) + (1.0/2.0)*p[18]*(t218*t218)) + ((1.0/2.0)*p[30]*(t230*t230) + (1.0/2.0)*p[42]*(t300*t300))) + (((1.0/2.0)*p[16]*(t219*t219) + (1.0/2.0)*p[28]*(t231*t231)) + ((1.0/2.0)*p[40]*(t301*t301) + (1.0/2.0)*vb[9]*((t104*vb[9] + t262*t294) + t270*t295 - t262*t293)))) + ((((1.0/2.0)*vb[10]*((t104*vb[10] + t265*t294) + t270*t299 - t265*t293) + (1.0/2.0)*vb[11]*((t251*t280 + t256*t312) + t41*vb[11] - t251*t310)) + ((1.0/2.0)*vb[12]*((t247*t280 + t256*t313) + t41*vb[12] - t247*t310) + (1.0/2.0)*vb[13]*((t220*t225 + t229*t290) + t71*vb[13] - t222*t225))) + (((1.0/2.0)*vb[14]*((t220*t223 + t229*t289) + t71*vb[14] - t222*t223) + (1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4])) + ((1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5]) + (1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]))))) + (((1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0])) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]))) - ((t11*t231 + t17*t219) + t301*t6);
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
        p0[0] = (t2*(t1*p[34] - t0*(p[39]*p[35] - p[38]*p[36])) + t5*(t4*p[22] - t3*(p[27]*p[23] - p[26]*p[24]))) + t8*(t7*p[10] - t6*(p[15]*p[11] - p[14]*p[12]));
        p0[1] = (t2*(t1*p[35] - t0*(p[37]*p[36] - p[39]*p[34])) + t5*(t4*p[23] - t3*(p[25]*p[24] - p[27]*p[22]))) + t8*(t7*p[11] - t6*(p[13]*p[12] - p[15]*p[10]));
        p0[2] = (t2*(t1*p[36] - t0*(p[38]*p[34] - p[37]*p[35])) + t5*(t4*p[24] - t3*(p[26]*p[22] - p[25]*p[23]))) + t8*(t7*p[12] - t6*(p[14]*p[10] - p[13]*p[11]));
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
        pbar[0] = (t2*(t1*p[34] - t0*(p[39]*p[35] - p[38]*p[36])) + t5*(t4*p[22] - t3*(p[27]*p[23] - p[26]*p[24]))) + t8*(t7*p[10] - t6*(p[15]*p[11] - p[14]*p[12]));
        pbar[1] = (t2*(t1*p[35] - t0*(p[37]*p[36] - p[39]*p[34])) + t5*(t4*p[23] - t3*(p[25]*p[24] - p[27]*p[22]))) + t8*(t7*p[11] - t6*(p[13]*p[12] - p[15]*p[10]));
        pbar[2] = (t2*(t1*p[36] - t0*(p[38]*p[34] - p[37]*p[35])) + t5*(t4*p[24] - t3*(p[26]*p[22] - p[25]*p[23]))) + t8*(t7*p[12] - t6*(p[14]*p[10] - p[13]*p[11]));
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
    pbar[0] += ((((L[1]*vbar[6] + L[5]*vbar[7]) + (L[9]*vbar[8] + L[16]*vbar[9])) + ((L[23]*vbar[10] + L[30]*vbar[11]) + (L[37]*vbar[12] + L[44]*vbar[13]))) + (((L[51]*vbar[14] + L[57]*vbar[3]) + (L[62]*vbar[4] + L[66]*vbar[5])) + ((L[69]*vbar[0] + L[70]*vbar[1]) + L[71]*vbar[2])));
    pbar[1] += ((((L[2]*vbar[6] + L[6]*vbar[7]) + (L[10]*vbar[8] + L[17]*vbar[9])) + ((L[24]*vbar[10] + L[31]*vbar[11]) + (L[38]*vbar[12] + L[45]*vbar[13]))) + (((L[52]*vbar[14] + L[58]*vbar[3]) + (L[63]*vbar[4] + L[67]*vbar[5])) + ((L[70]*vbar[0] + L[72]*vbar[1]) + L[73]*vbar[2])));
    pbar[2] += ((((L[3]*vbar[6] + L[7]*vbar[7]) + (L[11]*vbar[8] + L[18]*vbar[9])) + ((L[25]*vbar[10] + L[32]*vbar[11]) + (L[39]*vbar[12] + L[46]*vbar[13]))) + (((L[53]*vbar[14] + L[59]*vbar[3]) + (L[64]*vbar[4] + L[68]*vbar[5])) + ((L[71]*vbar[0] + L[73]*vbar[1]) + L[74]*vbar[2])));
    pbar[3] += ((((L[13]*vbar[9] + L[20]*vbar[10]) + (L[27]*vbar[11] + L[34]*vbar[12])) + ((L[41]*vbar[13] + L[48]*vbar[14]) + (L[54]*vbar[3] + L[55]*vbar[4]))) + ((L[56]*vbar[5] + L[57]*vbar[0]) + (L[58]*vbar[1] + L[59]*vbar[2])));
    pbar[4] += ((((L[14]*vbar[9] + L[21]*vbar[10]) + (L[28]*vbar[11] + L[35]*vbar[12])) + ((L[42]*vbar[13] + L[49]*vbar[14]) + (L[55]*vbar[3] + L[60]*vbar[4]))) + ((L[61]*vbar[5] + L[62]*vbar[0]) + (L[63]*vbar[1] + L[64]*vbar[2])));
    pbar[5] += ((((L[15]*vbar[9] + L[22]*vbar[10]) + (L[29]*vbar[11] + L[36]*vbar[12])) + ((L[43]*vbar[13] + L[50]*vbar[14]) + (L[56]*vbar[3] + L[61]*vbar[4]))) + ((L[65]*vbar[5] + L[66]*vbar[0]) + (L[67]*vbar[1] + L[68]*vbar[2])));
    pbar[6] += ((L[0]*vbar[6] + L[1]*vbar[0]) + (L[2]*vbar[1] + L[3]*vbar[2]));
    pbar[7] += ((L[4]*vbar[7] + L[5]*vbar[0]) + (L[6]*vbar[1] + L[7]*vbar[2]));
    pbar[8] += ((L[8]*vbar[8] + L[9]*vbar[0]) + (L[10]*vbar[1] + L[11]*vbar[2]));
    pbar[9] += (((L[12]*vbar[9] + L[13]*vbar[3]) + (L[14]*vbar[4] + L[15]*vbar[5])) + ((L[16]*vbar[0] + L[17]*vbar[1]) + L[18]*vbar[2]));
    pbar[10] += (((L[19]*vbar[10] + L[20]*vbar[3]) + (L[21]*vbar[4] + L[22]*vbar[5])) + ((L[23]*vbar[0] + L[24]*vbar[1]) + L[25]*vbar[2]));
    pbar[11] += (((L[26]*vbar[11] + L[27]*vbar[3]) + (L[28]*vbar[4] + L[29]*vbar[5])) + ((L[30]*vbar[0] + L[31]*vbar[1]) + L[32]*vbar[2]));
    pbar[12] += (((L[33]*vbar[12] + L[34]*vbar[3]) + (L[35]*vbar[4] + L[36]*vbar[5])) + ((L[37]*vbar[0] + L[38]*vbar[1]) + L[39]*vbar[2]));
    pbar[13] += (((L[40]*vbar[13] + L[41]*vbar[3]) + (L[42]*vbar[4] + L[43]*vbar[5])) + ((L[44]*vbar[0] + L[45]*vbar[1]) + L[46]*vbar[2]));
    pbar[14] += (((L[47]*vbar[14] + L[48]*vbar[3]) + (L[49]*vbar[4] + L[50]*vbar[5])) + ((L[51]*vbar[0] + L[52]*vbar[1]) + L[53]*vbar[2]));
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
