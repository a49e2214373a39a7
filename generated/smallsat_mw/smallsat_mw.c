/* smallsat_mw.c -- equations of motion of the flexible spacecraft model "smallsat_mw" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/smallsat_mw.toml"
 * sha256:      "df1808f0c4356e3dcd2c0f6044168bacb420e5f086e9538d848920528c6da63a"
 * description: "Small flexible satellite, 3 momentum wheels on the principal axes, 3 one-metre beams (Ford 1997, Tables 4 and 5, Sec. 6.1)"
 *
 * smallsat_mw_prepare_ computes every parameter-only quantity of the equations of motion into
 * pd: the coefficients of the state monomials of Phi's entries, of pbar - p0 and of xdot, and
 * the parameter-only part of the structured LDL^T factorization of Phi (D's pivots, L, and the
 * parameter-only part of the Schur update S = R - C D^-1 C^T).  smallsat_mw_rhs_core_ and
 * smallsat_mw_vbar_core_ then evaluate, from (x, u, pd), the state-dependent entries of Phi and
 * b = pbar - p0, the rest of the factorization (one check per pivot), the substitutions and
 * xdot, as one straight-line body each (one common-subexpression elimination across all of
 * it).  smallsat_mw_rhs_direct_ is the same computation from (x, u, p) with nothing hoisted,
 * for smallsat_mw_rhs.  Energy, power and outputs use prepare + the velocities, then their own
 * expressions of (x, u, p, vbar).  See smallsat_mw.h.
 */
#include <math.h>

#include "smallsat_mw.h"

/* work layout: prepared parameters pd (SMALLSAT_MW_NPD) or packed Phi (SMALLSAT_MW_NSLOT_), then vbar (SMALLSAT_MW_NV) */
#define SMALLSAT_MW_NSLOT_ 75
#define SMALLSAT_MW_NWORK0_ (SMALLSAT_MW_NPD > SMALLSAT_MW_NSLOT_ ? SMALLSAT_MW_NPD : SMALLSAT_MW_NSLOT_)
/* pd layout: read by both prepared functions [0, SMALLSAT_MW_PD_RHS_), only by rhs_prepared
 * [SMALLSAT_MW_PD_RHS_, SMALLSAT_MW_PD_NONE_), by neither [SMALLSAT_MW_PD_NONE_, SMALLSAT_MW_PD_VEL_), only by
 * velocities_prepared [SMALLSAT_MW_PD_VEL_, SMALLSAT_MW_NPD) */
#define SMALLSAT_MW_PD_RHS_ 162
#define SMALLSAT_MW_PD_NONE_ 300
#define SMALLSAT_MW_PD_VEL_ 300

const char *const smallsat_mw_state_names[SMALLSAT_MW_NX] = {
    "h_x",
    "h_y",
    "h_z",
    "p_x",
    "p_y",
    "p_z",
    "h_swa_1",
    "h_swa_2",
    "h_swa_3",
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

const char *const smallsat_mw_input_names[SMALLSAT_MW_NU] = {
    "g_e_x",
    "g_e_y",
    "g_e_z",
    "f_e_x",
    "f_e_y",
    "f_e_z",
    "g_w_1",
    "g_w_2",
    "g_w_3"
};

const char *const smallsat_mw_param_names[SMALLSAT_MW_NP] = {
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
    "delta_lock_1",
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
    "delta_lock_2",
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
    "delta_lock_3",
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

const char *const smallsat_mw_velocity_names[SMALLSAT_MW_NV] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "v_x",
    "v_y",
    "v_z",
    "omega_swr_1",
    "omega_swr_2",
    "omega_swr_3",
    "mu_1_1",
    "mu_1_2",
    "mu_2_1",
    "mu_2_2",
    "mu_3_1",
    "mu_3_2"
};

const char *const smallsat_mw_output_names[SMALLSAT_MW_NY] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "omega_swr_1",
    "omega_swr_2",
    "omega_swr_3",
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

static const double smallsat_mw_defaults_[SMALLSAT_MW_NP] = {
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
    0.0,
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
    0.0,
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
    0.0,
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

void smallsat_mw_default_params(double *restrict p)
{
    int i;
    for (i = 0; i < SMALLSAT_MW_NP; ++i) p[i] = smallsat_mw_defaults_[i];
}

/* 1 if every a[i] is finite: a*0.0 is 0 for finite a, NaN for NaN and +-Inf (branch-free) */
static int smallsat_mw_finite_(const double *restrict a, int n)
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

/* part 1 of 3 of smallsat_mw_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_mw_prepare_0_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a0 = p[16];
    if (!(a0 > 0.0) || !isfinite(a0)) return 2;
    const double a1 = p[28];
    if (!(a1 > 0.0) || !isfinite(a1)) return 2;
    const double a2 = p[40];
    if (!(a2 > 0.0) || !isfinite(a2)) return 2;
    pd[170] = p[52];
    pd[171] = p[53];
    pd[172] = p[54];
    pd[216] = p[64];
    pd[217] = p[65];
    pd[218] = p[66];
    pd[262] = p[76];
    pd[263] = p[77];
    pd[264] = p[78];
    const double a3 = p[56]*p[55];
    wk[0] = a3;
    pd[168] = 2.0*a3;
    pd[189] = 0.39149587801981289*a3;
    pd[207] = 0.21696794755535964*a3;
    const double a4 = 1.0*a3;
    wk[1] = a4;
    const double a5 = a4;
    if (!(a5 > 0.0) || !isfinite(a5)) return 2;
    const double a6 = a4;
    if (!(a6 > 0.0) || !isfinite(a6)) return 2;
    const double a7 = 1.0/a6;
    wk[2] = a7;
    pd[160] = a7;
    const double a8 = 1.0/a5;
    wk[3] = a8;
    pd[161] = a8;
    const double a9 = p[68]*p[67];
    wk[4] = a9;
    pd[214] = 2.0*a9;
    pd[235] = 0.39149587801981289*a9;
    pd[253] = 0.21696794755535964*a9;
    const double a10 = 1.0*a9;
    wk[5] = a10;
    const double a11 = a10;
    if (!(a11 > 0.0) || !isfinite(a11)) return 2;
    const double a12 = a10;
    if (!(a12 > 0.0) || !isfinite(a12)) return 2;
    const double a13 = 1.0/a12;
    wk[6] = a13;
    pd[158] = a13;
    const double a14 = 1.0/a11;
    wk[7] = a14;
    pd[159] = a14;
    const double a15 = p[80]*p[79];
    wk[8] = a15;
    pd[260] = 2.0*a15;
    pd[281] = 0.39149587801981289*a15;
    pd[299] = 0.21696794755535964*a15;
    const double a16 = 1.0*a15;
    wk[9] = a16;
    const double a17 = a16;
    if (!(a17 > 0.0) || !isfinite(a17)) return 2;
    const double a18 = a16;
    if (!(a18 > 0.0) || !isfinite(a18)) return 2;
    const double a19 = 1.0/a18;
    wk[10] = a19;
    pd[156] = a19;
    const double a20 = 1.0/a17;
    wk[11] = a20;
    pd[157] = a20;
    const double a21 = 1.0/a2;
    wk[12] = a21;
    pd[300] = a21;
    const double a22 = 1.0/a1;
    wk[13] = a22;
    pd[301] = a22;
    const double a23 = 1.0/a0;
    wk[14] = a23;
    pd[302] = a23;
    const double a24 = 0.78299175603962579*p[55];
    const double a25 = a24*p[49];
    wk[15] = a25;
    pd[173] = a25;
    const double a26 = a24*p[50];
    wk[16] = a26;
    pd[174] = a26;
    const double a27 = a24*p[51];
    wk[17] = a27;
    pd[175] = a27;
    const double a28 = 1.0/p[56];
    const double a29 = a28*p[49];
    wk[18] = a29;
    pd[179] = a29;
    const double a30 = a28*p[50];
    wk[19] = a30;
    pd[180] = a30;
    const double a31 = a28*p[51];
    wk[20] = a31;
    pd[181] = a31;
    const double a32 = 0.78299175603962579*a3;
    wk[21] = a32;
    const double a33 = a32*p[52];
    wk[22] = a33;
    pd[185] = a33;
    const double a34 = a32*p[53];
    wk[23] = a34;
    pd[186] = a34;
    const double a35 = a32*p[54];
    wk[24] = a35;
    pd[187] = a35;
    const double a36 = (p[56]*p[56]*p[56]);
    wk[25] = a36;
    const double a37 = p[57]/a36;
    pd[188] = 12.362363368326191*a37;
    pd[206] = 485.51881851337106*a37;
    const double a38 = 0.43393589511071928*p[55];
    const double a39 = a38*p[49];
    wk[26] = a39;
    pd[194] = a39;
    const double a40 = a38*p[50];
    wk[27] = a40;
    pd[195] = a40;
    const double a41 = a38*p[51];
    wk[28] = a41;
    pd[196] = a41;
    const double a42 = 0.43393589511071928*a3;
    wk[29] = a42;
    const double a43 = a42*p[52];
    wk[30] = a43;
    pd[203] = a43;
    const double a44 = a42*p[53];
    wk[31] = a44;
    pd[204] = a44;
    const double a45 = a42*p[54];
    wk[32] = a45;
    pd[205] = a45;
    const double a46 = 0.78299175603962579*p[67];
    wk[33] = a46;
    const double a47 = a46*p[61];
    wk[34] = a47;
    pd[219] = a47;
    const double a48 = a46*p[62];
    wk[35] = a48;
    pd[220] = a48;
    const double a49 = a46*p[63];
    wk[36] = a49;
    pd[221] = a49;
    const double a50 = 1.0/p[68];
    wk[37] = a50;
    const double a51 = a50*p[61];
    wk[38] = a51;
    pd[225] = a51;
    const double a52 = a50*p[62];
    wk[39] = a52;
    pd[226] = a52;
    const double a53 = a50*p[63];
    wk[40] = a53;
    pd[227] = a53;
    const double a54 = 0.78299175603962579*a9;
    wk[41] = a54;
    const double a55 = a54*p[64];
    wk[42] = a55;
    pd[231] = a55;
    const double a56 = a54*p[65];
    wk[43] = a56;
    pd[232] = a56;
    const double a57 = a54*p[66];
    wk[44] = a57;
    pd[233] = a57;
    const double a58 = (p[68]*p[68]*p[68]);
    wk[45] = a58;
    const double a59 = p[69]/a58;
    pd[234] = 12.362363368326191*a59;
    pd[252] = 485.51881851337106*a59;
    const double a60 = 0.43393589511071928*p[67];
    wk[46] = a60;
    const double a61 = a60*p[61];
    wk[47] = a61;
    pd[240] = a61;
    const double a62 = a60*p[62];
    wk[48] = a62;
    pd[241] = a62;
    const double a63 = a60*p[63];
    wk[49] = a63;
    pd[242] = a63;
    const double a64 = 0.43393589511071928*a9;
    wk[50] = a64;
    const double a65 = a64*p[64];
    wk[51] = a65;
    pd[249] = a65;
    const double a66 = a64*p[65];
    wk[52] = a66;
    pd[250] = a66;
    const double a67 = a64*p[66];
    wk[53] = a67;
    pd[251] = a67;
    const double a68 = 0.78299175603962579*p[79];
    wk[54] = a68;
    const double a69 = a68*p[73];
    wk[55] = a69;
    pd[265] = a69;
    const double a70 = a68*p[74];
    wk[56] = a70;
    pd[266] = a70;
    const double a71 = a68*p[75];
    wk[57] = a71;
    pd[267] = a71;
    const double a72 = 1.0/p[80];
    wk[58] = a72;
    const double a73 = a72*p[73];
    wk[59] = a73;
    pd[271] = a73;
    const double a74 = a72*p[74];
    wk[60] = a74;
    pd[272] = a74;
    const double a75 = a72*p[75];
    wk[61] = a75;
    pd[273] = a75;
    const double a76 = 1.0*p[79];
    wk[62] = a76;
    const double a77 = a16*p[76]*p[78] + a73*a76*p[75];
    wk[63] = a77;
    pd[27] = a77;
    const double a78 = a72*a76;
    wk[64] = a78;
    const double a79 = a16*(p[76]*p[76]) + a78*(p[73]*p[73]);
    wk[65] = a79;
    pd[7] = a79;
    const double a80 = a16*(p[77]*p[77]) + a78*(p[74]*p[74]);
    pd[52] = a80;
    const double a81 = a16*(p[78]*p[78]) + a78*(p[75]*p[75]);
    pd[87] = a81;
    const double a82 = a15*p[76];
    wk[66] = a82;
    const double a83 = 0.78299175603962579*a82;
    wk[67] = a83;
    pd[277] = a83;
    const double a84 = 0.43393589511071928*a82;
    wk[68] = a84;
    pd[295] = a84;
    const double a85 = 0.78299175603962579*a15;
    wk[69] = a85;
    const double a86 = a85*p[77];
    wk[70] = a86;
    pd[278] = a86;
    const double a87 = a85*p[78];
    wk[71] = a87;
    pd[279] = a87;
    const double a88 = (p[80]*p[80]*p[80]);
    wk[72] = a88;
    const double a89 = p[81]/a88;
    pd[280] = 12.362363368326191*a89;
    pd[298] = 485.51881851337106*a89;
    const double a90 = 0.43393589511071928*p[79];
    wk[73] = a90;
    const double a91 = a90*p[73];
    wk[74] = a91;
    pd[286] = a91;
    const double a92 = a90*p[74];
    wk[75] = a92;
    pd[287] = a92;
    const double a93 = a90*p[75];
    wk[76] = a93;
    pd[288] = a93;
    const double a94 = 0.43393589511071928*a15;
    wk[77] = a94;
    const double a95 = a94*p[77];
    wk[78] = a95;
    pd[296] = a95;
    const double a96 = a94*p[78];
    wk[79] = a96;
    pd[297] = a96;
    const double a97 = 1.0*p[55];
    wk[80] = a97;
    const double a98 = a97*a28;
    wk[81] = a98;
    const double a99 = a98*(p[49]*p[49]) + a4*(p[52]*p[52]);
    wk[82] = a99;
    pd[1] = a99;
    const double a100 = a98*(p[50]*p[50]) + a4*(p[53]*p[53]);
    pd[46] = a100;
    const double a101 = a98*(p[51]*p[51]) + a4*(p[54]*p[54]);
    pd[81] = a101;
    const double a102 = a4*p[54];
    wk[83] = a102;
    const double a103 = a102*p[52] + a97*a29*p[51];
    wk[84] = a103;
    pd[21] = a103;
    const double a104 = 1.0*p[67];
    wk[85] = a104;
    const double a105 = a104*a50;
    wk[86] = a105;
    const double a106 = a105*(p[61]*p[61]) + a10*(p[64]*p[64]);
    wk[87] = a106;
    pd[4] = a106;
    const double a107 = a105*(p[62]*p[62]) + a10*(p[65]*p[65]);
    pd[49] = a107;
    const double a108 = a105*(p[63]*p[63]) + a10*(p[66]*p[66]);
    pd[84] = a108;
    const double a109 = a10*p[65];
    wk[88] = a109;
    const double a110 = a109*p[66] + a104*a52*p[63];
    pd[59] = a110;
    const double a111 = a104*p[61];
    const double a112 = a109*p[64] + a111*a52;
    wk[89] = a112;
    pd[14] = a112;
    const double a113 = a10*p[66];
    wk[90] = a113;
    const double a114 = a111*a53 + a113*p[64];
    wk[91] = a114;
    pd[24] = a114;
    const double a115 = a4*p[53];
    wk[92] = a115;
    const double a116 = a97*p[50];
    const double a117 = a115*p[52] + a116*a29;
    wk[93] = a117;
    pd[11] = a117;
    const double a118 = a115*p[54] + a116*a31;
    pd[56] = a118;
    const double a119 = a74*a76;
    const double a120 = a16*p[77];
    const double a121 = a119*p[73] + a120*p[76];
    wk[94] = a121;
    pd[17] = a121;
    const double a122 = a119*p[75] + a120*p[78];
    pd[62] = a122;
    const double a123 = p[53]*p[49];
    const double a124 = a24*a123;
    const double a125 = p[52]*p[50];
    const double a126 = a24*a125;
    pd[31] = a124 - a126;
    pd[66] = a126 - a124;
    const double a127 = a123*a38;
    const double a128 = a125*a38;
    pd[32] = a127 - a128;
    pd[67] = a128 - a127;
    const double a129 = a125 - a123;
    wk[95] = a129;
    const double a130 = a28*a129;
    wk[96] = a130;
    pd[167] = a130;
    const double a131 = a24*a129;
    const double a132 = a131;
    const double a133 = a132*a8;
    wk[97] = a133;
    pd[150] = a133;
    const double a134 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    wk[98] = a134;
    const double a135 = a134*a131;
    wk[99] = a135;
    pd[178] = a135;
    const double a136 = a129*a38;
    const double a137 = a134*a136;
    wk[100] = a137;
    pd[199] = a137;
    const double a138 = a136;
    const double a139 = a138*a7;
    wk[101] = a139;
    pd[151] = a139;
    const double a140 = p[65]*p[61];
    const double a141 = a46*a140;
    const double a142 = p[64]*p[62];
    const double a143 = a46*a142;
    pd[33] = a141 - a143;
    pd[68] = a143 - a141;
    const double a144 = a140*a60;
    const double a145 = a142*a60;
    pd[34] = a144 - a145;
    pd[69] = a145 - a144;
    const double a146 = a142 - a140;
    wk[102] = a146;
    const double a147 = a50*a146;
    wk[103] = a147;
    pd[213] = a147;
    const double a148 = a46*a146;
    const double a149 = a148;
    const double a150 = a149*a14;
    wk[104] = a150;
    pd[152] = a150;
    const double a151 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    wk[105] = a151;
    const double a152 = a151*a148;
    wk[106] = a152;
    pd[224] = a152;
    const double a153 = a146*a60;
    const double a154 = a153*a151;
    wk[107] = a154;
    pd[245] = a154;
    const double a155 = a153;
    const double a156 = a155*a13;
    wk[108] = a156;
    pd[153] = a156;
    const double a157 = p[77]*p[73];
    const double a158 = a68*a157;
    const double a159 = p[76]*p[74];
    const double a160 = a68*a159;
    pd[35] = a158 - a160;
    pd[70] = a160 - a158;
    const double a161 = a157*a90;
    const double a162 = a159*a90;
    pd[36] = a161 - a162;
    pd[71] = a162 - a161;
    const double a163 = a159 - a157;
    wk[109] = a163;
    const double a164 = a72*a163;
    wk[110] = a164;
    pd[259] = a164;
    const double a165 = a68*a163;
    const double a166 = a165;
    const double a167 = a166*a20;
    wk[111] = a167;
    pd[154] = a167;
    const double a168 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    wk[112] = a168;
    const double a169 = a168*a165;
    wk[113] = a169;
    pd[270] = a169;
    const double a170 = a163*a90;
    const double a171 = a168*a170;
    wk[114] = a171;
    pd[291] = a171;
    const double a172 = a170;
    const double a173 = a172*a19;
    wk[115] = a173;
    pd[110] = a101 + a108 + a81 + p[0] + a98*(a129*a129) + a105*(a146*a146) + a78*(a163*a163) - a172*a173 - a132*a133 - a138*a139 - a149*a150 - a155*a156 - a166*a167;
    pd[155] = a173;
    const double a174 = p[54]*p[49];
    const double a175 = a24*a174;
    const double a176 = p[52]*p[51];
    const double a177 = a24*a176;
    pd[38] = a175 - a177;
    pd[91] = a177 - a175;
    const double a178 = a174*a38;
    const double a179 = a176*a38;
    pd[39] = a178 - a179;
    pd[92] = a179 - a178;
    const double a180 = a174 - a176;
    wk[116] = a180;
    const double a181 = a28*a180;
    wk[117] = a181;
    pd[166] = a181;
    const double a182 = a24*a180;
    const double a183 = a134*a182;
    wk[118] = a183;
    pd[177] = a183;
    const double a184 = a182;
    const double a185 = a184*a8;
    wk[119] = a185;
    pd[144] = a185;
    const double a186 = a180*a38;
    const double a187 = a134*a186;
    wk[120] = a187;
    pd[198] = a187;
    const double a188 = a186;
    const double a189 = a188*a7;
    wk[121] = a189;
    pd[145] = a189;
    const double a190 = p[66]*p[61];
    const double a191 = a46*a190;
    const double a192 = p[64]*p[63];
    const double a193 = a46*a192;
    pd[40] = a191 - a193;
    pd[93] = a193 - a191;
    const double a194 = a190*a60;
    const double a195 = a192*a60;
    pd[41] = a194 - a195;
    pd[94] = a195 - a194;
    const double a196 = a190 - a192;
    wk[122] = a196;
    const double a197 = a50*a196;
    wk[123] = a197;
    pd[212] = a197;
    const double a198 = a46*a196;
    const double a199 = a151*a198;
    wk[124] = a199;
    pd[223] = a199;
    const double a200 = a198;
    const double a201 = a200*a14;
    wk[125] = a201;
    pd[146] = a201;
    const double a202 = a196*a60;
    const double a203 = a202*a151;
    wk[126] = a203;
    pd[244] = a203;
    const double a204 = a202;
    const double a205 = a204*a13;
    wk[127] = a205;
    pd[147] = a205;
    const double a206 = p[78]*p[73];
    const double a207 = a68*a206;
    const double a208 = p[76]*p[75];
    const double a209 = a68*a208;
    pd[42] = a207 - a209;
    pd[95] = a209 - a207;
    const double a210 = a206*a90;
    const double a211 = a208*a90;
    pd[43] = a210 - a211;
    pd[96] = a211 - a210;
    const double a212 = a206 - a208;
    wk[128] = a212;
    const double a213 = a72*a212;
    wk[129] = a213;
    pd[258] = a213;
    const double a214 = a68*a212;
    const double a215 = a168*a214;
    wk[130] = a215;
    pd[269] = a215;
    const double a216 = a214;
    const double a217 = a216*a20;
    wk[131] = a217;
    pd[148] = a217;
    const double a218 = a212*a90;
    const double a219 = a168*a218;
    wk[132] = a219;
    pd[290] = a219;
    const double a220 = a218;
    const double a221 = a19*a220;
    wk[133] = a221;
    pd[108] = a100 + a107 + a80 + p[0] + a98*(a180*a180) + a105*(a196*a196) + a78*(a212*a212) - a221*a220 - a184*a185 - a188*a189 - a200*a201 - a204*a205 - a216*a217;
    pd[149] = a221;
    const double a222 = a163*a76;
    wk[134] = a222;
    const double a223 = a130*a97;
    wk[135] = a223;
    pd[109] = a118 + a110 + a122 + a213*a222 + a223*a180 - a173*a220 - a184*a133 - a188*a139 - a200*a150 - a204*a156 - a216*a167 + a104*a147*a196;
    const double a224 = p[54]*p[50];
    const double a225 = a24*a224;
    const double a226 = p[53]*p[51];
    const double a227 = a24*a226;
    pd[74] = a225 - a227;
    pd[98] = a227 - a225;
    const double a228 = a224*a38;
    const double a229 = a226*a38;
    pd[75] = a228 - a229;
    pd[99] = a229 - a228;
    const double a230 = a226 - a224;
    wk[136] = a230;
    const double a231 = a28*a230;
    wk[137] = a231;
    pd[165] = a231;
    const double a232 = a24*a230;
    const double a233 = a134*a232;
    wk[138] = a233;
    pd[176] = a233;
    const double a234 = a232;
    wk[139] = a234;
    const double a235 = a234*a8;
    wk[140] = a235;
    pd[138] = a235;
    const double a236 = a230*a38;
    const double a237 = a134*a236;
    wk[141] = a237;
    pd[197] = a237;
    const double a238 = a236;
    wk[142] = a238;
    return 0;
}

/* part 2 of 3 of smallsat_mw_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_mw_prepare_1_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a3 = wk[0];
    const double a4 = wk[1];
    const double a7 = wk[2];
    const double a8 = wk[3];
    const double a9 = wk[4];
    const double a10 = wk[5];
    const double a13 = wk[6];
    const double a14 = wk[7];
    const double a15 = wk[8];
    const double a16 = wk[9];
    const double a19 = wk[10];
    const double a20 = wk[11];
    const double a21 = wk[12];
    const double a22 = wk[13];
    const double a23 = wk[14];
    const double a25 = wk[15];
    const double a26 = wk[16];
    const double a27 = wk[17];
    const double a29 = wk[18];
    const double a30 = wk[19];
    const double a31 = wk[20];
    const double a32 = wk[21];
    const double a33 = wk[22];
    const double a34 = wk[23];
    const double a35 = wk[24];
    const double a39 = wk[26];
    const double a40 = wk[27];
    const double a41 = wk[28];
    const double a42 = wk[29];
    const double a43 = wk[30];
    const double a44 = wk[31];
    const double a45 = wk[32];
    const double a46 = wk[33];
    const double a47 = wk[34];
    const double a48 = wk[35];
    const double a49 = wk[36];
    const double a50 = wk[37];
    const double a51 = wk[38];
    const double a52 = wk[39];
    const double a53 = wk[40];
    const double a54 = wk[41];
    const double a55 = wk[42];
    const double a56 = wk[43];
    const double a57 = wk[44];
    const double a60 = wk[46];
    const double a61 = wk[47];
    const double a62 = wk[48];
    const double a63 = wk[49];
    const double a64 = wk[50];
    const double a65 = wk[51];
    const double a66 = wk[52];
    const double a67 = wk[53];
    const double a68 = wk[54];
    const double a69 = wk[55];
    const double a70 = wk[56];
    const double a71 = wk[57];
    const double a72 = wk[58];
    const double a73 = wk[59];
    const double a74 = wk[60];
    const double a75 = wk[61];
    const double a76 = wk[62];
    const double a77 = wk[63];
    const double a78 = wk[64];
    const double a79 = wk[65];
    const double a82 = wk[66];
    const double a83 = wk[67];
    const double a84 = wk[68];
    const double a85 = wk[69];
    const double a86 = wk[70];
    const double a87 = wk[71];
    const double a90 = wk[73];
    const double a91 = wk[74];
    const double a92 = wk[75];
    const double a93 = wk[76];
    const double a94 = wk[77];
    const double a95 = wk[78];
    const double a96 = wk[79];
    const double a97 = wk[80];
    const double a98 = wk[81];
    const double a99 = wk[82];
    const double a102 = wk[83];
    const double a103 = wk[84];
    const double a104 = wk[85];
    const double a105 = wk[86];
    const double a106 = wk[87];
    const double a109 = wk[88];
    const double a112 = wk[89];
    const double a114 = wk[91];
    const double a115 = wk[92];
    const double a117 = wk[93];
    const double a121 = wk[94];
    const double a130 = wk[96];
    const double a133 = wk[97];
    const double a134 = wk[98];
    const double a135 = wk[99];
    const double a137 = wk[100];
    const double a139 = wk[101];
    const double a146 = wk[102];
    const double a147 = wk[103];
    const double a150 = wk[104];
    const double a151 = wk[105];
    const double a152 = wk[106];
    const double a154 = wk[107];
    const double a156 = wk[108];
    const double a163 = wk[109];
    const double a164 = wk[110];
    const double a167 = wk[111];
    const double a168 = wk[112];
    const double a169 = wk[113];
    const double a171 = wk[114];
    const double a173 = wk[115];
    const double a180 = wk[116];
    const double a181 = wk[117];
    const double a183 = wk[118];
    const double a185 = wk[119];
    const double a187 = wk[120];
    const double a189 = wk[121];
    const double a196 = wk[122];
    const double a197 = wk[123];
    const double a199 = wk[124];
    const double a201 = wk[125];
    const double a203 = wk[126];
    const double a205 = wk[127];
    const double a212 = wk[128];
    const double a213 = wk[129];
    const double a215 = wk[130];
    const double a217 = wk[131];
    const double a219 = wk[132];
    const double a221 = wk[133];
    const double a222 = wk[134];
    const double a223 = wk[135];
    const double a230 = wk[136];
    const double a231 = wk[137];
    const double a233 = wk[138];
    const double a234 = wk[139];
    const double a235 = wk[140];
    const double a237 = wk[141];
    const double a238 = wk[142];
    const double a239 = a238*a7;
    wk[143] = a239;
    pd[139] = a239;
    const double a240 = a130*p[48] + a181*p[47] + a231*p[46];
    wk[144] = a240;
    const double a241 = 1.5659835120792516*a240;
    const double a242 = a241*a3;
    pd[169] = a242;
    const double a243 = 0.86787179022143857*a240;
    const double a244 = a243*a3;
    pd[193] = a244;
    const double a245 = p[66]*p[62];
    const double a246 = a46*a245;
    const double a247 = p[65]*p[63];
    const double a248 = a46*a247;
    pd[76] = a246 - a248;
    pd[100] = a248 - a246;
    const double a249 = a245*a60;
    const double a250 = a247*a60;
    pd[77] = a249 - a250;
    pd[101] = a250 - a249;
    const double a251 = a247 - a245;
    wk[145] = a251;
    const double a252 = a50*a251;
    wk[146] = a252;
    pd[211] = a252;
    const double a253 = a46*a251;
    const double a254 = a151*a253;
    pd[222] = a254;
    const double a255 = a253;
    const double a256 = a255*a14;
    wk[147] = a256;
    pd[140] = a256;
    const double a257 = a251*a60;
    const double a258 = a257*a151;
    pd[243] = a258;
    const double a259 = a257;
    const double a260 = a259*a13;
    wk[148] = a260;
    pd[141] = a260;
    const double a261 = a252*p[58] + a147*p[60] + a197*p[59];
    wk[149] = a261;
    const double a262 = 1.5659835120792516*a261;
    const double a263 = a262*a9;
    pd[215] = a263;
    const double a264 = 0.86787179022143857*a261;
    const double a265 = a264*a9;
    pd[239] = a265;
    const double a266 = p[78]*p[74];
    const double a267 = a68*a266;
    const double a268 = p[77]*p[75];
    const double a269 = a68*a268;
    pd[78] = a267 - a269;
    pd[102] = a269 - a267;
    const double a270 = a266*a90;
    const double a271 = a268*a90;
    pd[79] = a270 - a271;
    pd[103] = a271 - a270;
    const double a272 = a268 - a266;
    wk[150] = a272;
    const double a273 = a72*a272;
    wk[151] = a273;
    pd[257] = a273;
    const double a274 = a68*a272;
    const double a275 = a168*a274;
    pd[268] = a275;
    const double a276 = a274;
    const double a277 = a276*a20;
    wk[152] = a277;
    pd[142] = a277;
    const double a278 = a272*a90;
    const double a279 = a168*a278;
    pd[289] = a279;
    const double a280 = a278;
    const double a281 = a19*a280;
    wk[153] = a281;
    pd[105] = a99 + a106 + a79 + p[0] + a98*(a230*a230) + a105*(a251*a251) + a78*(a272*a272) - a281*a280 - a234*a235 - a238*a239 - a255*a256 - a259*a260 - a276*a277;
    pd[143] = a281;
    const double a282 = a104*a252;
    pd[106] = a117 + a112 + a121 + a282*a196 - a221*a280 - a234*a185 - a238*a189 - a255*a201 - a259*a205 - a276*a217 + a212*a76*a273 + a181*a97*a230;
    pd[107] = a103 + a114 + a77 + a273*a222 + a230*a223 + a282*a146 - a173*a280 - a234*a133 - a238*a139 - a255*a150 - a259*a156 - a276*a167;
    const double a283 = a273*p[70] + a164*p[72] + a213*p[71];
    wk[154] = a283;
    const double a284 = 1.5659835120792516*a283;
    const double a285 = a15*a284;
    pd[261] = a285;
    const double a286 = 0.86787179022143857*a283;
    const double a287 = a15*a286;
    pd[285] = a287;
    const double a288 = cos(p[21]);
    wk[155] = a288;
    const double a289 = sin(p[21]);
    wk[156] = a289;
    const double a290 = p[14]*p[10] - p[13]*p[11];
    wk[157] = a290;
    const double a291 = a288*p[12] - a289*a290;
    wk[158] = a291;
    const double a292 = a291*p[16];
    wk[159] = a292;
    const double a293 = a292*a23;
    wk[160] = a293;
    pd[129] = a293;
    const double a294 = p[15]*p[11] - p[14]*p[12];
    wk[161] = a294;
    const double a295 = a288*p[10] - a294*a289;
    wk[162] = a295;
    const double a296 = a295*p[16];
    wk[163] = a296;
    const double a297 = a296;
    wk[164] = a297;
    const double a298 = a297*a23;
    wk[165] = a298;
    pd[111] = a298;
    const double a299 = p[13]*p[12] - p[15]*p[10];
    wk[166] = a299;
    const double a300 = a288*p[11] - a289*a299;
    wk[167] = a300;
    const double a301 = a300*p[16];
    wk[168] = a301;
    const double a302 = a301;
    wk[169] = a302;
    const double a303 = a302*a23;
    wk[170] = a303;
    pd[120] = a303;
    const double a304 = cos(p[33]);
    wk[171] = a304;
    const double a305 = sin(p[33]);
    wk[172] = a305;
    const double a306 = p[26]*p[22] - p[25]*p[23];
    wk[173] = a306;
    const double a307 = a304*p[24] - a305*a306;
    wk[174] = a307;
    const double a308 = a307*p[28];
    wk[175] = a308;
    const double a309 = a308*a22;
    wk[176] = a309;
    pd[130] = a309;
    const double a310 = p[27]*p[23] - p[26]*p[24];
    wk[177] = a310;
    const double a311 = a304*p[22] - a310*a305;
    wk[178] = a311;
    const double a312 = a311*p[28];
    wk[179] = a312;
    const double a313 = a312;
    wk[180] = a313;
    const double a314 = a22*a313;
    wk[181] = a314;
    pd[112] = a314;
    const double a315 = p[25]*p[24] - p[27]*p[22];
    wk[182] = a315;
    const double a316 = a304*p[23] - a305*a315;
    wk[183] = a316;
    const double a317 = a316*p[28];
    wk[184] = a317;
    const double a318 = a317;
    wk[185] = a318;
    const double a319 = a318*a22;
    wk[186] = a319;
    pd[121] = a319;
    const double a320 = cos(p[45]);
    wk[187] = a320;
    const double a321 = sin(p[45]);
    wk[188] = a321;
    const double a322 = p[38]*p[34] - p[37]*p[35];
    wk[189] = a322;
    const double a323 = a320*p[36] - a321*a322;
    wk[190] = a323;
    const double a324 = a323*p[40];
    wk[191] = a324;
    const double a325 = a324*a21;
    wk[192] = a325;
    pd[131] = a325;
    const double a326 = p[39]*p[35] - p[38]*p[36];
    wk[193] = a326;
    const double a327 = a320*p[34] - a326*a321;
    wk[194] = a327;
    const double a328 = a327*p[40];
    wk[195] = a328;
    const double a329 = a328;
    wk[196] = a329;
    const double a330 = a329*a21;
    wk[197] = a330;
    pd[113] = a330;
    const double a331 = p[37]*p[36] - p[39]*p[34];
    wk[198] = a331;
    const double a332 = a320*p[35] - a321*a331;
    wk[199] = a332;
    const double a333 = a332*p[40];
    wk[200] = a333;
    const double a334 = a333;
    wk[201] = a334;
    const double a335 = a334*a21;
    wk[202] = a335;
    pd[122] = a335;
    const double a336 = a31*p[48] + a30*p[47] + a29*p[46];
    wk[203] = a336;
    const double a337 = a336*a32;
    const double a338 = p[55]*(p[56]*p[56]);
    wk[204] = a338;
    const double a339 = 0.56882574370991079*a338;
    const double a340 = -a337 - a339;
    const double a341 = a340*a29 - a33*a134;
    pd[162] = a341;
    const double a342 = a340*a30 - a134*a34;
    pd[163] = a342;
    const double a343 = a340*a31 - a134*a35;
    pd[164] = a343;
    const double a344 = a231*a340;
    pd[182] = a344;
    const double a345 = a241*p[55];
    pd[2] = a231*a341 + a29*(a344 + a345*p[49]) + p[52]*(-a233 + a242*p[52]);
    const double a346 = a181*a340;
    pd[183] = a346;
    const double a347 = a130*a340;
    pd[184] = a347;
    const double a348 = a346 + a345*p[50];
    const double a349 = -a183 + a242*p[53];
    pd[12] = a231*a342 + a348*a29 + a349*p[52];
    pd[47] = a181*a342 + a348*a30 + a349*p[53];
    const double a350 = a347 + a345*p[51];
    const double a351 = -a135 + a242*p[54];
    pd[22] = a231*a343 + a29*a350 + a351*p[52];
    pd[57] = a181*a343 + a30*a350 + a351*p[53];
    pd[82] = a130*a343 + a31*a350 + a351*p[54];
    const double a352 = a337 + a339;
    const double a353 = a352*p[52] - a134*a25;
    wk[205] = a353;
    const double a354 = a353*a8;
    wk[206] = a354;
    pd[114] = a354;
    const double a355 = a352*p[53] - a134*a26;
    wk[207] = a355;
    const double a356 = a355*a8;
    wk[208] = a356;
    pd[123] = a356;
    const double a357 = a352*p[54] - a134*a27;
    wk[209] = a357;
    const double a358 = a357*a8;
    wk[210] = a358;
    pd[132] = a358;
    const double a359 = a336*a42;
    const double a360 = 0.090766786886386966*a338;
    const double a361 = -a359 - a360;
    const double a362 = a361*a29 - a43*a134;
    pd[190] = a362;
    const double a363 = a361*a30 - a134*a44;
    pd[191] = a363;
    const double a364 = a361*a31 - a134*a45;
    pd[192] = a364;
    const double a365 = a231*a361;
    pd[200] = a365;
    const double a366 = a243*p[55];
    pd[3] = a231*a362 + a29*(a365 + a366*p[49]) + p[52]*(-a237 + a244*p[52]);
    const double a367 = a181*a361;
    pd[201] = a367;
    const double a368 = a130*a361;
    pd[202] = a368;
    const double a369 = a367 + a366*p[50];
    const double a370 = -a187 + a244*p[53];
    pd[13] = a231*a363 + a369*a29 + a370*p[52];
    pd[48] = a181*a363 + a369*a30 + a370*p[53];
    const double a371 = a368 + a366*p[51];
    const double a372 = -a137 + a244*p[54];
    pd[23] = a231*a364 + a29*a371 + a372*p[52];
    pd[58] = a181*a364 + a30*a371 + a372*p[53];
    pd[83] = a130*a364 + a31*a371 + a372*p[54];
    const double a373 = a359 + a360;
    const double a374 = a373*p[52] - a134*a39;
    wk[211] = a374;
    const double a375 = a374*a7;
    wk[212] = a375;
    pd[115] = a375;
    const double a376 = a373*p[53] - a134*a40;
    wk[213] = a376;
    const double a377 = a376*a7;
    wk[214] = a377;
    pd[124] = a377;
    const double a378 = a373*p[54] - a134*a41;
    wk[215] = a378;
    const double a379 = a378*a7;
    wk[216] = a379;
    pd[133] = a379;
    const double a380 = a52*p[59] + a53*p[60] + a51*p[58];
    wk[217] = a380;
    const double a381 = a380*a54;
    const double a382 = p[67]*(p[68]*p[68]);
    wk[218] = a382;
    const double a383 = 0.56882574370991079*a382;
    const double a384 = -a381 - a383;
    const double a385 = a384*a51 - a55*a151;
    pd[208] = a385;
    const double a386 = a384*a52 - a56*a151;
    pd[209] = a386;
    const double a387 = a384*a53 - a57*a151;
    pd[210] = a387;
    const double a388 = a252*a384;
    pd[228] = a388;
    const double a389 = a262*p[67];
    pd[5] = a252*a385 + a51*(a388 + a389*p[61]) + p[64]*(-a254 + a263*p[64]);
    const double a390 = a197*a384;
    pd[229] = a390;
    const double a391 = a147*a384;
    pd[230] = a391;
    const double a392 = a390 + a389*p[62];
    const double a393 = -a199 + a263*p[65];
    pd[15] = a252*a386 + a392*a51 + a393*p[64];
    pd[50] = a197*a386 + a392*a52 + a393*p[65];
    const double a394 = a391 + a389*p[63];
    const double a395 = -a152 + a263*p[66];
    pd[25] = a252*a387 + a394*a51 + a395*p[64];
    pd[60] = a197*a387 + a394*a52 + a395*p[65];
    pd[85] = a147*a387 + a394*a53 + a395*p[66];
    const double a396 = a381 + a383;
    const double a397 = a396*p[64] - a151*a47;
    wk[219] = a397;
    const double a398 = a397*a14;
    wk[220] = a398;
    pd[116] = a398;
    const double a399 = a396*p[65] - a151*a48;
    wk[221] = a399;
    const double a400 = a399*a14;
    wk[222] = a400;
    pd[125] = a400;
    const double a401 = a396*p[66] - a151*a49;
    wk[223] = a401;
    const double a402 = a401*a14;
    wk[224] = a402;
    pd[134] = a402;
    const double a403 = a64*a380;
    const double a404 = 0.090766786886386966*a382;
    const double a405 = -a403 - a404;
    const double a406 = a405*a51 - a65*a151;
    pd[236] = a406;
    const double a407 = a405*a52 - a66*a151;
    pd[237] = a407;
    const double a408 = a405*a53 - a67*a151;
    pd[238] = a408;
    const double a409 = a252*a405;
    pd[246] = a409;
    const double a410 = a264*p[67];
    pd[6] = a252*a406 + a51*(a409 + a410*p[61]) + p[64]*(-a258 + a265*p[64]);
    const double a411 = a197*a405;
    pd[247] = a411;
    const double a412 = a147*a405;
    pd[248] = a412;
    const double a413 = a411 + a410*p[62];
    const double a414 = -a203 + a265*p[65];
    pd[16] = a252*a407 + a413*a51 + a414*p[64];
    pd[51] = a197*a407 + a413*a52 + a414*p[65];
    const double a415 = a412 + a410*p[63];
    const double a416 = -a154 + a265*p[66];
    pd[26] = a252*a408 + a415*a51 + a416*p[64];
    pd[61] = a197*a408 + a415*a52 + a416*p[65];
    pd[86] = a147*a408 + a415*a53 + a416*p[66];
    const double a417 = a403 + a404;
    const double a418 = a417*p[64] - a61*a151;
    wk[225] = a418;
    const double a419 = a418*a13;
    wk[226] = a419;
    pd[117] = a419;
    const double a420 = a417*p[65] - a62*a151;
    wk[227] = a420;
    const double a421 = a420*a13;
    wk[228] = a421;
    pd[126] = a421;
    const double a422 = a417*p[66] - a63*a151;
    wk[229] = a422;
    const double a423 = a422*a13;
    wk[230] = a423;
    pd[135] = a423;
    const double a424 = a75*p[72] + a74*p[71] + a73*p[70];
    wk[231] = a424;
    const double a425 = a424*a85;
    const double a426 = p[79]*(p[80]*p[80]);
    wk[232] = a426;
    const double a427 = 0.56882574370991079*a426;
    const double a428 = -a425 - a427;
    const double a429 = a73*a428 - a168*a83;
    pd[254] = a429;
    const double a430 = a74*a428 - a168*a86;
    pd[255] = a430;
    const double a431 = a75*a428 - a168*a87;
    pd[256] = a431;
    const double a432 = a273*a428;
    pd[274] = a432;
    const double a433 = a284*p[79];
    pd[8] = a73*(a432 + a433*p[73]) + a273*a429 + p[76]*(-a275 + a82*a284);
    const double a434 = a213*a428;
    pd[275] = a434;
    const double a435 = a164*a428;
    pd[276] = a435;
    const double a436 = a434 + a433*p[74];
    const double a437 = -a215 + a285*p[77];
    pd[18] = a73*a436 + a273*a430 + a437*p[76];
    pd[53] = a74*a436 + a213*a430 + a437*p[77];
    const double a438 = a435 + a433*p[75];
    const double a439 = -a169 + a285*p[78];
    pd[28] = a73*a438 + a273*a431 + a439*p[76];
    pd[63] = a74*a438 + a213*a431 + a439*p[77];
    pd[88] = a75*a438 + a164*a431 + a439*p[78];
    const double a440 = a425 + a427;
    const double a441 = a440*p[76] - a168*a69;
    wk[233] = a441;
    const double a442 = a441*a20;
    wk[234] = a442;
    pd[118] = a442;
    const double a443 = a440*p[77] - a168*a70;
    wk[235] = a443;
    const double a444 = a443*a20;
    wk[236] = a444;
    pd[127] = a444;
    const double a445 = a440*p[78] - a168*a71;
    wk[237] = a445;
    const double a446 = a445*a20;
    wk[238] = a446;
    pd[136] = a446;
    const double a447 = a424*a94;
    const double a448 = 0.090766786886386966*a426;
    const double a449 = -a447 - a448;
    const double a450 = a73*a449 - a168*a84;
    pd[282] = a450;
    const double a451 = a74*a449 - a168*a95;
    pd[283] = a451;
    const double a452 = a75*a449 - a168*a96;
    pd[284] = a452;
    const double a453 = a273*a449;
    pd[292] = a453;
    const double a454 = a286*p[79];
    pd[9] = a73*(a453 + a454*p[73]) + a273*a450 + p[76]*(-a279 + a82*a286);
    const double a455 = a213*a449;
    pd[293] = a455;
    const double a456 = a164*a449;
    pd[294] = a456;
    const double a457 = a455 + a454*p[74];
    const double a458 = -a219 + a287*p[77];
    pd[19] = a73*a457 + a273*a451 + a458*p[76];
    pd[54] = a74*a457 + a213*a451 + a458*p[77];
    const double a459 = a456 + a454*p[75];
    const double a460 = -a171 + a287*p[78];
    pd[29] = a73*a459 + a273*a452 + a460*p[76];
    pd[64] = a74*a459 + a213*a452 + a460*p[77];
    pd[89] = a75*a459 + a164*a452 + a460*p[78];
    const double a461 = a447 + a448;
    const double a462 = a461*p[76] - a168*a91;
    wk[239] = a462;
    const double a463 = a19*a462;
    wk[240] = a463;
    pd[119] = a463;
    const double a464 = a461*p[77] - a168*a92;
    wk[241] = a464;
    const double a465 = a19*a464;
    wk[242] = a465;
    pd[128] = a465;
    const double a466 = a461*p[78] - a168*a93;
    wk[243] = a466;
    const double a467 = a19*a466;
    wk[244] = a467;
    pd[137] = a467;
    const double a468 = a16*a283;
    wk[245] = a468;
    const double a469 = a468*p[77];
    wk[246] = a469;
    const double a470 = a168*a76;
    wk[247] = a470;
    const double a471 = a212*a470;
    wk[248] = a471;
    const double a472 = a469 - a471;
    const double a473 = a16*a424;
    wk[249] = a473;
    const double a474 = 0.5*a426;
    wk[250] = a474;
    const double a475 = -a473 - a474;
    wk[251] = a475;
    const double a476 = a470*p[74] + a475*p[77];
    const double a477 = a104*a151;
    wk[252] = a477;
    const double a478 = a10*a380;
    wk[253] = a478;
    const double a479 = 0.5*a382;
    wk[254] = a479;
    const double a480 = -a478 - a479;
    wk[255] = a480;
    const double a481 = a477*p[62] + a480*p[65];
    const double a482 = a97*a134;
    wk[256] = a482;
    const double a483 = a4*a336;
    wk[257] = a483;
    const double a484 = 0.5*a338;
    wk[258] = a484;
    const double a485 = -a483 - a484;
    wk[259] = a485;
    const double a486 = a482*p[50] + a485*p[53];
    const double a487 = a240*a115;
    wk[260] = a487;
    const double a488 = a482*a180;
    wk[261] = a488;
    const double a489 = a487 - a488;
    const double a490 = a483 + a484;
    wk[262] = a490;
    const double a491 = a240*a97;
    wk[263] = a491;
    const double a492 = a181*a490 - a491*p[50];
    const double a493 = a261*a109;
    wk[264] = a493;
    const double a494 = a477*a196;
    wk[265] = a494;
    const double a495 = a493 - a494;
    const double a496 = a473 + a474;
    wk[266] = a496;
    const double a497 = a76*a283;
    wk[267] = a497;
    const double a498 = a213*a496 - a497*p[74];
    const double a499 = a478 + a479;
    wk[268] = a499;
    const double a500 = a104*a261;
    wk[269] = a500;
    const double a501 = a197*a499 - a500*p[62];
    pd[30] = -p[3] + a73*a472 + a273*a476 + a252*a481 + a231*a486 + a29*a489 + a492*p[52] + a495*a51 + a498*p[76] + a501*p[64] - a221*a462 - a353*a185 - a374*a189 - a397*a201 - a418*a205 - a441*a217;
    pd[72] = a74*a472 + a181*a486 + a213*a476 + a197*a481 + a30*a489 + a492*p[53] + a495*a52 + a498*p[77] + a501*p[65] - a221*a464 - a355*a185 - a376*a189 - a399*a201 - a420*a205 - a443*a217;
    pd[97] = p[1] + a75*a472 + a130*a486 + a164*a476 + a147*a481 + a31*a489 + a492*p[54] + a495*a53 + a498*p[78] + a501*p[66] - a221*a466 - a357*a185 - a378*a189 - a401*a201 - a422*a205 - a445*a217;
    const double a502 = a468*p[78];
    wk[270] = a502;
    const double a503 = a163*a470;
    wk[271] = a503;
    const double a504 = a502 - a503;
    wk[272] = a504;
    const double a505 = a470*p[75] + a475*p[78];
    wk[273] = a505;
    const double a506 = a477*p[63] + a480*p[66];
    wk[274] = a506;
    const double a507 = a482*p[51] + a485*p[54];
    wk[275] = a507;
    const double a508 = a240*a102;
    wk[276] = a508;
    return 0;
}

/* part 3 of 3 of smallsat_mw_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_mw_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a4 = wk[1];
    const double a10 = wk[5];
    const double a16 = wk[9];
    const double a29 = wk[18];
    const double a30 = wk[19];
    const double a31 = wk[20];
    const double a36 = wk[25];
    const double a51 = wk[38];
    const double a52 = wk[39];
    const double a53 = wk[40];
    const double a58 = wk[45];
    const double a73 = wk[59];
    const double a74 = wk[60];
    const double a75 = wk[61];
    const double a88 = wk[72];
    const double a113 = wk[90];
    const double a129 = wk[95];
    const double a130 = wk[96];
    const double a133 = wk[97];
    const double a134 = wk[98];
    const double a139 = wk[101];
    const double a146 = wk[102];
    const double a147 = wk[103];
    const double a150 = wk[104];
    const double a151 = wk[105];
    const double a156 = wk[108];
    const double a164 = wk[110];
    const double a167 = wk[111];
    const double a168 = wk[112];
    const double a173 = wk[115];
    const double a181 = wk[117];
    const double a197 = wk[123];
    const double a213 = wk[129];
    const double a230 = wk[136];
    const double a231 = wk[137];
    const double a235 = wk[140];
    const double a239 = wk[143];
    const double a240 = wk[144];
    const double a251 = wk[145];
    const double a252 = wk[146];
    const double a256 = wk[147];
    const double a260 = wk[148];
    const double a261 = wk[149];
    const double a272 = wk[150];
    const double a273 = wk[151];
    const double a277 = wk[152];
    const double a281 = wk[153];
    const double a283 = wk[154];
    const double a288 = wk[155];
    const double a289 = wk[156];
    const double a290 = wk[157];
    const double a291 = wk[158];
    const double a292 = wk[159];
    const double a293 = wk[160];
    const double a294 = wk[161];
    const double a295 = wk[162];
    const double a296 = wk[163];
    const double a297 = wk[164];
    const double a298 = wk[165];
    const double a299 = wk[166];
    const double a300 = wk[167];
    const double a301 = wk[168];
    const double a302 = wk[169];
    const double a303 = wk[170];
    const double a304 = wk[171];
    const double a305 = wk[172];
    const double a306 = wk[173];
    const double a307 = wk[174];
    const double a308 = wk[175];
    const double a309 = wk[176];
    const double a310 = wk[177];
    const double a311 = wk[178];
    const double a312 = wk[179];
    const double a313 = wk[180];
    const double a314 = wk[181];
    const double a315 = wk[182];
    const double a316 = wk[183];
    const double a317 = wk[184];
    const double a318 = wk[185];
    const double a319 = wk[186];
    const double a320 = wk[187];
    const double a321 = wk[188];
    const double a322 = wk[189];
    const double a323 = wk[190];
    const double a324 = wk[191];
    const double a325 = wk[192];
    const double a326 = wk[193];
    const double a327 = wk[194];
    const double a328 = wk[195];
    const double a329 = wk[196];
    const double a330 = wk[197];
    const double a331 = wk[198];
    const double a332 = wk[199];
    const double a333 = wk[200];
    const double a334 = wk[201];
    const double a335 = wk[202];
    const double a336 = wk[203];
    const double a338 = wk[204];
    const double a353 = wk[205];
    const double a354 = wk[206];
    const double a355 = wk[207];
    const double a356 = wk[208];
    const double a357 = wk[209];
    const double a358 = wk[210];
    const double a374 = wk[211];
    const double a375 = wk[212];
    const double a376 = wk[213];
    const double a377 = wk[214];
    const double a378 = wk[215];
    const double a379 = wk[216];
    const double a380 = wk[217];
    const double a382 = wk[218];
    const double a397 = wk[219];
    const double a398 = wk[220];
    const double a399 = wk[221];
    const double a400 = wk[222];
    const double a401 = wk[223];
    const double a402 = wk[224];
    const double a418 = wk[225];
    const double a419 = wk[226];
    const double a420 = wk[227];
    const double a421 = wk[228];
    const double a422 = wk[229];
    const double a423 = wk[230];
    const double a424 = wk[231];
    const double a426 = wk[232];
    const double a441 = wk[233];
    const double a442 = wk[234];
    const double a443 = wk[235];
    const double a444 = wk[236];
    const double a445 = wk[237];
    const double a446 = wk[238];
    const double a462 = wk[239];
    const double a463 = wk[240];
    const double a464 = wk[241];
    const double a465 = wk[242];
    const double a466 = wk[243];
    const double a467 = wk[244];
    const double a468 = wk[245];
    const double a469 = wk[246];
    const double a470 = wk[247];
    const double a471 = wk[248];
    const double a473 = wk[249];
    const double a474 = wk[250];
    const double a475 = wk[251];
    const double a477 = wk[252];
    const double a478 = wk[253];
    const double a479 = wk[254];
    const double a480 = wk[255];
    const double a482 = wk[256];
    const double a483 = wk[257];
    const double a484 = wk[258];
    const double a485 = wk[259];
    const double a487 = wk[260];
    const double a488 = wk[261];
    const double a490 = wk[262];
    const double a491 = wk[263];
    const double a493 = wk[264];
    const double a494 = wk[265];
    const double a496 = wk[266];
    const double a497 = wk[267];
    const double a499 = wk[268];
    const double a500 = wk[269];
    const double a502 = wk[270];
    const double a503 = wk[271];
    const double a504 = wk[272];
    const double a505 = wk[273];
    const double a506 = wk[274];
    const double a507 = wk[275];
    const double a508 = wk[276];
    const double a509 = a482*a129;
    const double a510 = a508 - a509;
    const double a511 = a147*a499 - a500*p[63];
    const double a512 = a261*a113;
    const double a513 = a477*a146;
    const double a514 = a512 - a513;
    const double a515 = a164*a496 - a497*p[75];
    const double a516 = a130*a490 - a491*p[51];
    pd[37] = p[2] + a73*a504 + a273*a505 + a252*a506 + a231*a507 + a29*a510 + a511*p[64] + a514*a51 + a515*p[76] + a516*p[52] - a173*a462 - a353*a133 - a374*a139 - a397*a150 - a418*a156 - a441*a167;
    pd[73] = -p[1] + a74*a504 + a181*a507 + a213*a505 + a197*a506 + a30*a510 + a511*p[65] + a514*a52 + a515*p[77] + a516*p[53] - a173*a464 - a355*a133 - a376*a139 - a399*a150 - a420*a156 - a443*a167;
    pd[104] = a75*a504 + a130*a507 + a164*a505 + a147*a506 + a31*a510 + a511*p[66] + a514*a53 + a515*p[78] + a516*p[54] - a173*a466 - a357*a133 - a378*a139 - a401*a150 - a422*a156 - a445*a167;
    const double a517 = a468*p[76];
    const double a518 = a272*a470;
    const double a519 = a517 - a518;
    const double a520 = a470*p[73] + a475*p[76];
    const double a521 = a477*p[61] + a480*p[64];
    const double a522 = a482*p[49] + a485*p[52];
    const double a523 = a240*a4*p[52];
    const double a524 = a482*a230;
    const double a525 = a523 - a524;
    const double a526 = a273*a496 - a497*p[73];
    const double a527 = a252*a499 - a500*p[61];
    const double a528 = a231*a490 - a491*p[49];
    const double a529 = a261*a10*p[64];
    const double a530 = a477*a251;
    const double a531 = a529 - a530;
    pd[65] = p[3] + a74*a519 + a520*a213 + a521*a197 + a181*a522 + a525*a30 + a526*p[77] + a527*p[65] + a528*p[53] + a531*a52 - a281*a464 - a355*a235 - a376*a239 - a399*a256 - a420*a260 - a443*a277;
    pd[90] = -p[2] + a75*a519 + a520*a164 + a521*a147 + a130*a522 + a525*a31 + a526*p[78] + a527*p[66] + a528*p[54] + a531*a53 - a281*a466 - a357*a235 - a378*a239 - a401*a256 - a422*a260 - a445*a277;
    const double a532 = a73*a519 + a520*a273 + a521*a252 + a231*a522 + a525*a29 + a526*p[76] + a527*p[64] + a528*p[52] + a531*a51 - a281*a462 - a353*a235 - a374*a239 - a397*a256 - a418*a260 - a441*a277;
    pd[44] = a532;
    const double a533 = a16*(a168*a168);
    const double a534 = a16*(a283*a283);
    const double a535 = a533 + a534;
    const double a536 = -a473*a283 - a474*a283;
    const double a537 = -a168*a473 - a168*a474;
    const double a538 = a16*(a424*a424) + 1.0*a424*a426 + 0.33333333333333331*a88*p[79];
    const double a539 = a533 + a538;
    const double a540 = a10*(a151*a151);
    const double a541 = a10*(a380*a380) + 1.0*a380*a382 + 0.33333333333333331*a58*p[67];
    const double a542 = a540 + a541;
    const double a543 = -a478*a261 - a479*a261;
    const double a544 = a4*(a134*a134);
    const double a545 = a4*(a336*a336) + 1.0*a336*a338 + 0.33333333333333331*a36*p[55];
    const double a546 = a544 + a545;
    const double a547 = -a240*a483 - a240*a484;
    const double a548 = a326*a320 + a321*p[34];
    const double a549 = (a548*a548);
    const double a550 = (a327*a327);
    const double a551 = (a295*a295);
    const double a552 = (a311*a311);
    const double a553 = (p[37]*p[37]);
    const double a554 = (p[25]*p[25]);
    const double a555 = a310*a304 + a305*p[22];
    const double a556 = (a555*a555);
    const double a557 = a294*a288 + a289*p[10];
    const double a558 = (a557*a557);
    const double a559 = (p[13]*p[13]);
    const double a560 = a4*(a240*a240);
    const double a561 = a544 + a560;
    const double a562 = -a483*a134 - a484*a134;
    const double a563 = -a478*a151 - a479*a151;
    const double a564 = a10*(a261*a261);
    const double a565 = a540 + a564;
    const double a566 = a545 + a560;
    const double a567 = a541 + a564;
    const double a568 = a538 + a534;
    pd[0] = p[4] + a73*(a73*a535 + a273*a536 + a537*p[76]) + a273*(a73*a536 + a273*a539 - a168*a517) + a252*(a252*a542 + a543*a51 - a529*a151) + a231*(a231*a546 + a547*a29 - a523*a134) + a549*p[44] + a549*p[41] + a550*p[42] + a550*p[40] + a551*p[18] + a551*p[16] + a552*p[30] + a552*p[28] + a553*p[43] + a553*p[41] + a554*p[31] + a554*p[29] + a556*p[32] + a556*p[29] + a558*p[20] + a558*p[17] + a559*p[19] + a559*p[17] + a29*(a231*a547 + a561*a29 + a562*p[52]) + a51*(a252*a543 + a563*p[64] + a565*a51) + p[52]*(a562*a29 + a566*p[52] - a240*a524) + p[64]*(a563*a51 + a567*p[64] - a261*a530) + p[76]*(a73*a537 + a568*p[76] - a283*a518) - a297*a298 - a463*a462 - a314*a313 - a329*a330 - a353*a354 - a374*a375 - a397*a398 - a418*a419 - a441*a442;
    const double a569 = a74*a535 + a213*a536 + a537*p[77];
    const double a570 = a316*p[30];
    const double a571 = a74*a536 + a213*a539 - a168*a469;
    const double a572 = a197*a542 + a543*a52 - a493*a151;
    const double a573 = a181*a546 + a547*a30 - a487*a134;
    const double a574 = a197*a543 + a563*p[65] + a565*a52;
    const double a575 = a321*p[35] + a320*a331;
    const double a576 = a548*a575;
    const double a577 = p[37]*p[38];
    const double a578 = a289*p[11] + a288*a299;
    const double a579 = a557*a578;
    const double a580 = a563*a52 + a567*p[65] - a261*a494;
    const double a581 = a74*a537 + a568*p[77] - a283*a471;
    const double a582 = a562*a30 + a566*p[53] - a240*a488;
    const double a583 = a181*a547 + a561*a30 + a562*p[53];
    const double a584 = p[13]*p[14];
    const double a585 = p[31]*p[25];
    const double a586 = a305*p[23] + a304*a315;
    const double a587 = a555*a586;
    const double a588 = a295*p[18];
    const double a589 = p[29]*p[25];
    pd[10] = p[5] + a73*a569 + a311*a570 + a312*a316 + a273*a571 + a252*a572 + a231*a573 + a327*a333 + a574*a51 + a576*p[44] + a576*p[41] + a577*p[43] + a577*p[41] + a579*p[20] + a579*p[17] + a580*p[64] + a581*p[76] + a582*p[52] + a583*a29 + a584*p[19] + a584*p[17] + a585*p[26] + a587*p[32] + a587*p[29] + a588*a300 + a589*p[26] + a296*a300 - a297*a303 - a465*a462 - a319*a313 - a329*a335 - a353*a356 - a374*a377 - a397*a400 - a418*a421 - a441*a444 + a327*a332*p[42];
    const double a590 = (a300*a300);
    const double a591 = (a332*a332);
    const double a592 = (p[14]*p[14]);
    const double a593 = (a316*a316);
    const double a594 = (a575*a575);
    const double a595 = (a586*a586);
    const double a596 = (p[26]*p[26]);
    const double a597 = (a578*a578);
    const double a598 = (p[38]*p[38]);
    pd[45] = p[7] + a74*a569 + a181*a573 + a213*a571 + a197*a572 + a574*a52 + a580*p[65] + a581*p[77] + a582*p[53] + a583*a30 + a590*p[18] + a590*p[16] + a591*p[42] + a591*p[40] + a592*p[19] + a592*p[17] + a593*p[30] + a593*p[28] + a594*p[44] + a594*p[41] + a595*p[32] + a595*p[29] + a596*p[31] + a596*p[29] + a597*p[20] + a597*p[17] + a598*p[43] + a598*p[41] - a318*a319 - a465*a464 - a334*a335 - a302*a303 - a355*a356 - a376*a377 - a399*a400 - a420*a421 - a443*a444;
    const double a599 = a75*a535 + a164*a536 + a537*p[78];
    const double a600 = a75*a536 + a164*a539 - a168*a502;
    const double a601 = a147*a542 + a543*a53 - a512*a151;
    const double a602 = a130*a546 + a547*a31 - a134*a508;
    const double a603 = a321*p[36] + a320*a322;
    const double a604 = a603*p[41];
    const double a605 = a603*p[44];
    const double a606 = a323*p[42];
    const double a607 = a130*a547 + a561*a31 + a562*p[54];
    const double a608 = p[37]*p[39];
    const double a609 = p[19]*p[15];
    const double a610 = a75*a537 + a568*p[78] - a283*a503;
    const double a611 = a562*a31 + a566*p[54] - a240*a509;
    const double a612 = a563*a53 + a567*p[66] - a261*a513;
    const double a613 = p[17]*p[15];
    const double a614 = a289*p[12] + a288*a290;
    const double a615 = a557*a614;
    const double a616 = a147*a543 + a563*p[66] + a565*a53;
    const double a617 = a305*p[24] + a304*a306;
    const double a618 = a555*a617;
    pd[20] = p[6] + a73*a599 + a312*a307 + a273*a600 + a252*a601 + a231*a602 + a548*a604 + a548*a605 + a327*a606 + a328*a323 + a585*p[27] + a588*a291 + a589*p[27] + a607*a29 + a608*p[43] + a608*p[41] + a609*p[13] + a610*p[76] + a611*p[52] + a612*p[64] + a613*p[13] + a615*p[20] + a615*p[17] + a616*a51 + a618*p[32] + a618*p[29] + a296*a291 - a297*a293 - a467*a462 - a309*a313 - a329*a325 - a353*a358 - a374*a379 - a397*a402 - a418*a423 - a441*a446 + a311*a307*p[30];
    const double a619 = p[38]*p[39];
    const double a620 = p[26]*p[27];
    const double a621 = a578*a614;
    const double a622 = a586*a617;
    pd[55] = p[8] + a74*a599 + a181*a602 + a317*a307 + a213*a600 + a197*a601 + a307*a570 + a332*a606 + a333*a323 + a575*a604 + a575*a605 + a30*a607 + a609*p[14] + a610*p[77] + a611*p[53] + a612*p[65] + a613*p[14] + a616*a52 + a619*p[43] + a619*p[41] + a620*p[31] + a620*p[29] + a621*p[20] + a621*p[17] + a622*p[32] + a622*p[29] + a301*a291 - a318*a309 - a467*a464 - a334*a325 - a302*a293 - a355*a358 - a376*a379 - a399*a402 - a420*a423 - a443*a446 + a300*a291*p[18];
    const double a623 = (a603*a603);
    const double a624 = (a307*a307);
    const double a625 = (p[15]*p[15]);
    const double a626 = (a617*a617);
    const double a627 = (a323*a323);
    const double a628 = (p[27]*p[27]);
    const double a629 = (a291*a291);
    const double a630 = (p[39]*p[39]);
    const double a631 = (a614*a614);
    pd[80] = p[9] + a75*a599 + a130*a602 + a164*a600 + a147*a601 + a31*a607 + a610*p[78] + a611*p[54] + a612*p[66] + a616*a53 + a623*p[44] + a623*p[41] + a624*p[30] + a624*p[28] + a625*p[19] + a625*p[17] + a626*p[32] + a626*p[29] + a627*p[42] + a627*p[40] + a628*p[31] + a628*p[29] + a629*p[18] + a629*p[16] + a630*p[43] + a630*p[41] + a631*p[20] + a631*p[17] - a467*a466 - a308*a309 - a324*a325 - a357*a358 - a292*a293 - a378*a379 - a401*a402 - a422*a423 - a445*a446;
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_mw_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[277];
    if (smallsat_mw_prepare_0_(p, pd, wk)) return 2;
    if (smallsat_mw_prepare_1_(p, pd, wk)) return 2;
    if (smallsat_mw_prepare_2_(p, pd, wk)) return 2;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 9 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int smallsat_mw_check_pd_(const double *restrict pd, int from, int to)
{
    if (!smallsat_mw_finite_(pd + from, to - from)) return 1;
    if (!(pd[302] > 0.0) ||
        !(pd[301] > 0.0) ||
        !(pd[300] > 0.0) ||
        !(pd[161] > 0.0) ||
        !(pd[160] > 0.0) ||
        !(pd[159] > 0.0) ||
        !(pd[158] > 0.0) ||
        !(pd[157] > 0.0) ||
        !(pd[156] > 0.0))
        return smallsat_mw_finite_(pd, SMALLSAT_MW_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (only if chk) an element of
 * xdot is non-finite; xdot is written only on 0 */
static int smallsat_mw_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk)
{
    const double t0 = (x[15]*x[15]) + (x[16]*x[16]);
    const double t1 = (x[17]*x[17]) + (x[18]*x[18]);
    const double t2 = (x[19]*x[19]) + (x[20]*x[20]);
    const double t3 = pd[0] + pd[1]*t0 + pd[2]*x[15] + pd[3]*x[16] + pd[4]*t1 + pd[5]*x[17] + pd[6]*x[18] + pd[7]*t2 + pd[8]*x[19] + pd[9]*x[20];
    if (!(t3 > 0.0) || !isfinite(t3)) return 2;
    const double t4 = pd[10] + pd[11]*t0 + pd[12]*x[15] + pd[13]*x[16] + pd[14]*t1 + pd[15]*x[17] + pd[16]*x[18] + pd[17]*t2 + pd[18]*x[19] + pd[19]*x[20];
    const double t5 = 1.0/t3;
    const double t6 = t4*t5;
    const double t7 = pd[45] + pd[46]*t0 + pd[47]*x[15] + pd[48]*x[16] + pd[49]*t1 + pd[50]*x[17] + pd[51]*x[18] + pd[52]*t2 + pd[53]*x[19] + pd[54]*x[20] - t4*t6;
    if (!(t7 > 0.0) || !isfinite(t7)) return 2;
    const double t8 = pd[20] + pd[21]*t0 + pd[22]*x[15] + pd[23]*x[16] + pd[24]*t1 + pd[25]*x[17] + pd[26]*x[18] + pd[27]*t2 + pd[28]*x[19] + pd[29]*x[20];
    const double t9 = t8*t5;
    const double t10 = pd[55] + pd[56]*t0 + pd[57]*x[15] + pd[58]*x[16] + pd[59]*t1 + pd[60]*x[17] + pd[61]*x[18] + pd[62]*t2 + pd[63]*x[19] + pd[64]*x[20] - t4*t9;
    const double t11 = 1.0/t7;
    const double t12 = t10*t11;
    const double t13 = pd[80] + pd[81]*t0 + pd[82]*x[15] + pd[83]*x[16] + pd[84]*t1 + pd[85]*x[17] + pd[86]*x[18] + pd[87]*t2 + pd[88]*x[19] + pd[89]*x[20] - t10*t12 - t8*t9;
    if (!(t13 > 0.0) || !isfinite(t13)) return 2;
    const double t14 = pd[44]*t5;
    const double t15 = pd[65] + pd[66]*x[15] + pd[67]*x[16] + pd[68]*x[17] + pd[69]*x[18] + pd[70]*x[19] + pd[71]*x[20] - t4*t14;
    const double t16 = t15*t11;
    const double t17 = pd[90] + pd[91]*x[15] + pd[92]*x[16] + pd[93]*x[17] + pd[94]*x[18] + pd[95]*x[19] + pd[96]*x[20] - t10*t16 - t8*t14;
    const double t18 = 1.0/t13;
    const double t19 = t17*t18;
    const double t20 = pd[105] - pd[44]*t14 - t15*t16 - t17*t19;
    if (!(t20 > 0.0) || !isfinite(t20)) return 2;
    const double t21 = pd[30] + pd[31]*x[15] + pd[32]*x[16] + pd[33]*x[17] + pd[34]*x[18] + pd[35]*x[19] + pd[36]*x[20];
    const double t22 = t21*t5;
    const double t23 = pd[72] - t4*t22;
    const double t24 = t23*t11;
    const double t25 = pd[97] + pd[100]*x[17] + pd[101]*x[18] + pd[102]*x[19] + pd[103]*x[20] + pd[98]*x[15] + pd[99]*x[16] - t10*t24 - t8*t22;
    const double t26 = t25*t18;
    const double t27 = pd[106] - pd[44]*t22 - t15*t24 - t17*t26;
    const double t28 = 1.0/t20;
    const double t29 = t27*t28;
    const double t30 = pd[108] - t23*t24 - t25*t26 - t21*t22 - t27*t29;
    if (!(t30 > 0.0) || !isfinite(t30)) return 2;
    const double t31 = pd[37] + pd[38]*x[15] + pd[39]*x[16] + pd[40]*x[17] + pd[41]*x[18] + pd[42]*x[19] + pd[43]*x[20];
    const double t32 = t31*t5;
    const double t33 = pd[73] + pd[74]*x[15] + pd[75]*x[16] + pd[76]*x[17] + pd[77]*x[18] + pd[78]*x[19] + pd[79]*x[20] - t4*t32;
    const double t34 = t33*t11;
    const double t35 = pd[104] - t32*t8 - t10*t34;
    const double t36 = t35*t18;
    const double t37 = pd[107] - pd[44]*t32 - t15*t34 - t17*t36;
    const double t38 = t37*t28;
    const double t39 = pd[109] - t32*t21 - t23*t34 - t25*t36 - t27*t38;
    const double t40 = 1.0/t30;
    const double t41 = t39*t40;
    const double t42 = pd[110] - t32*t31 - t33*t34 - t35*t36 - t37*t38 - t39*t41;
    if (!(t42 > 0.0) || !isfinite(t42)) return 2;
    const double t43 = x[0] - pd[111]*x[6] - pd[112]*x[7] - pd[113]*x[8] - pd[114]*x[9] - pd[115]*x[10] - pd[116]*x[11] - pd[117]*x[12] - pd[118]*x[13] - pd[119]*x[14];
    const double t44 = x[1] - pd[120]*x[6] - pd[121]*x[7] - pd[122]*x[8] - pd[123]*x[9] - pd[124]*x[10] - pd[125]*x[11] - pd[126]*x[12] - pd[127]*x[13] - pd[128]*x[14] - t43*t6;
    const double t45 = x[2] - pd[129]*x[6] - pd[130]*x[7] - pd[131]*x[8] - pd[132]*x[9] - pd[133]*x[10] - pd[134]*x[11] - pd[135]*x[12] - pd[136]*x[13] - pd[137]*x[14] - t12*t44 - t43*t9;
    const double t46 = x[3] - pd[138]*x[9] - pd[139]*x[10] - pd[140]*x[11] - pd[141]*x[12] - pd[142]*x[13] - pd[143]*x[14] - t16*t44 - t19*t45 - t43*t14;
    const double t47 = x[4] - pd[144]*x[9] - pd[145]*x[10] - pd[146]*x[11] - pd[147]*x[12] - pd[148]*x[13] - pd[149]*x[14] - t24*t44 - t26*t45 - t29*t46 - t43*t22;
    const double t48 = 1.0/t42;
    const double t49 = x[5] - pd[150]*x[9] - pd[151]*x[10] - pd[152]*x[11] - pd[153]*x[12] - pd[154]*x[13] - pd[155]*x[14] - t32*t43 - t34*t44 - t36*t45 - t38*t46 - t41*t47;
    const double t50 = t48*t49;
    const double t51 = t40*t47 - t41*t50;
    const double t52 = t28*t46 - t29*t51 - t38*t50;
    const double t53 = t18*t45 - t19*t52 - t26*t51 - t36*t50;
    const double t54 = t11*t44 - t12*t53 - t16*t52 - t24*t51 - t34*t50;
    const double o0 = u[0] + x[1]*t53 + x[4]*t50 - x[2]*t54 - x[5]*t51;
    const double t55 = t43*t5 - t32*t50 - t6*t54 - t9*t53 - t14*t52 - t22*t51;
    const double o1 = u[1] + x[2]*t55 + x[5]*t52 - x[0]*t53 - x[3]*t50;
    const double o2 = u[2] + x[0]*t54 + x[3]*t51 - x[1]*t55 - x[4]*t52;
    const double o3 = u[3] + t53*x[4] - t54*x[5];
    const double o4 = u[4] + t55*x[5] - t53*x[3];
    const double o5 = u[5] + t54*x[3] - t55*x[4];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t56 = pd[170]*t55 + pd[171]*t54 + pd[172]*t53;
    const double t57 = pd[169] + pd[168]*x[15];
    const double t58 = pd[179]*t55 + pd[180]*t54 + pd[181]*t53;
    const double t59 = pd[165]*t55 + pd[166]*t54 + pd[167]*t53;
    const double t60 = t58*(pd[170]*t52 + pd[171]*t51 + pd[172]*t50) - t56*(pd[179]*t52 + pd[180]*t51 + pd[181]*t50);
    const double o9 = (1.0/2.0)*(t56*(t56*t57 - pd[173]*t52 - pd[174]*t51 - pd[175]*t50 - pd[176]*t55 - pd[177]*t54 - pd[178]*t53) + t58*(pd[182]*t55 + pd[183]*t54 + pd[184]*t53 + pd[185]*t52 + pd[186]*t51 + pd[187]*t50 + t58*t57) + t59*(pd[162]*t55 + pd[163]*t54 + pd[164]*t53)) + pd[189]*t60 - pd[188]*x[15];
    const double t61 = pd[193] + pd[168]*x[16];
    const double o10 = (1.0/2.0)*(t56*(t56*t61 - pd[194]*t52 - pd[195]*t51 - pd[196]*t50 - pd[197]*t55 - pd[198]*t54 - pd[199]*t53) + t58*(pd[200]*t55 + pd[201]*t54 + pd[202]*t53 + pd[203]*t52 + pd[204]*t51 + pd[205]*t50 + t58*t61) + t59*(pd[190]*t55 + pd[191]*t54 + pd[192]*t53)) + pd[207]*t60 - pd[206]*x[16];
    const double t62 = pd[225]*t55 + pd[226]*t54 + pd[227]*t53;
    const double t63 = pd[215] + pd[214]*x[17];
    const double t64 = pd[211]*t55 + pd[212]*t54 + pd[213]*t53;
    const double t65 = pd[216]*t55 + pd[217]*t54 + pd[218]*t53;
    const double t66 = t62*(pd[216]*t52 + pd[217]*t51 + pd[218]*t50) - t65*(pd[225]*t52 + pd[226]*t51 + pd[227]*t50);
    const double o11 = (1.0/2.0)*(t62*(pd[228]*t55 + pd[229]*t54 + pd[230]*t53 + pd[231]*t52 + pd[232]*t51 + pd[233]*t50 + t62*t63) + t64*(pd[208]*t55 + pd[209]*t54 + pd[210]*t53) + t65*(t63*t65 - pd[219]*t52 - pd[220]*t51 - pd[221]*t50 - pd[222]*t55 - pd[223]*t54 - pd[224]*t53)) + pd[235]*t66 - pd[234]*x[17];
    const double t67 = pd[239] + pd[214]*x[18];
    const double o12 = (1.0/2.0)*(t62*(pd[246]*t55 + pd[247]*t54 + pd[248]*t53 + pd[249]*t52 + pd[250]*t51 + pd[251]*t50 + t62*t67) + t64*(pd[236]*t55 + pd[237]*t54 + pd[238]*t53) + t65*(t67*t65 - pd[240]*t52 - pd[241]*t51 - pd[242]*t50 - pd[243]*t55 - pd[244]*t54 - pd[245]*t53)) + pd[253]*t66 - pd[252]*x[18];
    const double t68 = pd[262]*t55 + pd[263]*t54 + pd[264]*t53;
    const double t69 = pd[261] + pd[260]*x[19];
    const double t70 = pd[271]*t55 + pd[272]*t54 + pd[273]*t53;
    const double t71 = pd[257]*t55 + pd[258]*t54 + pd[259]*t53;
    const double t72 = t70*(pd[262]*t52 + pd[263]*t51 + pd[264]*t50) - t68*(pd[271]*t52 + pd[272]*t51 + pd[273]*t50);
    const double o13 = (1.0/2.0)*(t68*(t68*t69 - pd[265]*t52 - pd[266]*t51 - pd[267]*t50 - pd[268]*t55 - pd[269]*t54 - pd[270]*t53) + t70*(pd[274]*t55 + pd[275]*t54 + pd[276]*t53 + pd[277]*t52 + pd[278]*t51 + pd[279]*t50 + t70*t69) + t71*(pd[254]*t55 + pd[255]*t54 + pd[256]*t53)) + pd[281]*t72 - pd[280]*x[19];
    const double t73 = pd[285] + pd[260]*x[20];
    const double o14 = (1.0/2.0)*(t68*(t68*t73 - pd[286]*t52 - pd[287]*t51 - pd[288]*t50 - pd[289]*t55 - pd[290]*t54 - pd[291]*t53) + t70*(pd[292]*t55 + pd[293]*t54 + pd[294]*t53 + pd[295]*t52 + pd[296]*t51 + pd[297]*t50 + t70*t73) + t71*(pd[282]*t55 + pd[283]*t54 + pd[284]*t53)) + pd[299]*t72 - pd[298]*x[20];
    const double t74 = pd[161]*x[9] - pd[114]*t55 - pd[123]*t54 - pd[132]*t53 - pd[138]*t52 - pd[144]*t51 - pd[150]*t50;
    const double o15 = t74;
    const double t75 = pd[160]*x[10] - pd[115]*t55 - pd[124]*t54 - pd[133]*t53 - pd[139]*t52 - pd[145]*t51 - pd[151]*t50;
    const double o16 = t75;
    const double t76 = pd[159]*x[11] - pd[116]*t55 - pd[125]*t54 - pd[134]*t53 - pd[140]*t52 - pd[146]*t51 - pd[152]*t50;
    const double o17 = t76;
    const double t77 = pd[158]*x[12] - pd[117]*t55 - pd[126]*t54 - pd[135]*t53 - pd[141]*t52 - pd[147]*t51 - pd[153]*t50;
    const double o18 = t77;
    const double t78 = pd[157]*x[13] - pd[118]*t55 - pd[127]*t54 - pd[136]*t53 - pd[142]*t52 - pd[148]*t51 - pd[154]*t50;
    const double o19 = t78;
    const double t79 = pd[156]*x[14] - pd[119]*t55 - pd[128]*t54 - pd[137]*t53 - pd[143]*t52 - pd[149]*t51 - pd[155]*t50;
    const double o20 = t79;
    const double o21 = (1.0/2.0)*(-t55*x[22] - t54*x[23] - t53*x[24]);
    const double o22 = (1.0/2.0)*(t55*x[21] + t53*x[23] - t54*x[24]);
    const double o23 = (1.0/2.0)*(t55*x[24] + t54*x[21] - t53*x[22]);
    const double o24 = (1.0/2.0)*(t54*x[22] + t53*x[21] - t55*x[23]);
    if (chk && !((((((o0*0.0 + o1*0.0) + (o2*0.0 + o3*0.0)) + ((o4*0.0 + o5*0.0) + (o6*0.0 + o7*0.0))) + (((o8*0.0 + o9*0.0) + (o10*0.0 + o11*0.0)) + ((o12*0.0 + o13*0.0) + (o14*0.0 + o15*0.0)))) + ((((o16*0.0 + o17*0.0) + (o18*0.0 + o19*0.0)) + ((o20*0.0 + o21*0.0) + (o22*0.0 + o23*0.0))) + o24*0.0)) == 0.0)) return 3;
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
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as smallsat_mw_rhs_core_ */
static int smallsat_mw_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    const double t0 = (x[15]*x[15]) + (x[16]*x[16]);
    const double t1 = (x[17]*x[17]) + (x[18]*x[18]);
    const double t2 = (x[19]*x[19]) + (x[20]*x[20]);
    const double t3 = pd[0] + pd[1]*t0 + pd[2]*x[15] + pd[3]*x[16] + pd[4]*t1 + pd[5]*x[17] + pd[6]*x[18] + pd[7]*t2 + pd[8]*x[19] + pd[9]*x[20];
    if (!(t3 > 0.0) || !isfinite(t3)) return 2;
    const double t4 = pd[10] + pd[11]*t0 + pd[12]*x[15] + pd[13]*x[16] + pd[14]*t1 + pd[15]*x[17] + pd[16]*x[18] + pd[17]*t2 + pd[18]*x[19] + pd[19]*x[20];
    const double t5 = 1.0/t3;
    const double t6 = t4*t5;
    const double t7 = pd[45] + pd[46]*t0 + pd[47]*x[15] + pd[48]*x[16] + pd[49]*t1 + pd[50]*x[17] + pd[51]*x[18] + pd[52]*t2 + pd[53]*x[19] + pd[54]*x[20] - t4*t6;
    if (!(t7 > 0.0) || !isfinite(t7)) return 2;
    const double t8 = pd[20] + pd[21]*t0 + pd[22]*x[15] + pd[23]*x[16] + pd[24]*t1 + pd[25]*x[17] + pd[26]*x[18] + pd[27]*t2 + pd[28]*x[19] + pd[29]*x[20];
    const double t9 = t8*t5;
    const double t10 = pd[55] + pd[56]*t0 + pd[57]*x[15] + pd[58]*x[16] + pd[59]*t1 + pd[60]*x[17] + pd[61]*x[18] + pd[62]*t2 + pd[63]*x[19] + pd[64]*x[20] - t4*t9;
    const double t11 = 1.0/t7;
    const double t12 = t10*t11;
    const double t13 = pd[80] + pd[81]*t0 + pd[82]*x[15] + pd[83]*x[16] + pd[84]*t1 + pd[85]*x[17] + pd[86]*x[18] + pd[87]*t2 + pd[88]*x[19] + pd[89]*x[20] - t10*t12 - t8*t9;
    if (!(t13 > 0.0) || !isfinite(t13)) return 2;
    const double t14 = pd[44]*t5;
    const double t15 = pd[65] + pd[66]*x[15] + pd[67]*x[16] + pd[68]*x[17] + pd[69]*x[18] + pd[70]*x[19] + pd[71]*x[20] - t4*t14;
    const double t16 = t15*t11;
    const double t17 = pd[90] + pd[91]*x[15] + pd[92]*x[16] + pd[93]*x[17] + pd[94]*x[18] + pd[95]*x[19] + pd[96]*x[20] - t10*t16 - t8*t14;
    const double t18 = 1.0/t13;
    const double t19 = t17*t18;
    const double t20 = pd[105] - pd[44]*t14 - t15*t16 - t17*t19;
    if (!(t20 > 0.0) || !isfinite(t20)) return 2;
    const double t21 = pd[30] + pd[31]*x[15] + pd[32]*x[16] + pd[33]*x[17] + pd[34]*x[18] + pd[35]*x[19] + pd[36]*x[20];
    const double t22 = t21*t5;
    const double t23 = pd[72] - t4*t22;
    const double t24 = t23*t11;
    const double t25 = pd[97] + pd[100]*x[17] + pd[101]*x[18] + pd[102]*x[19] + pd[103]*x[20] + pd[98]*x[15] + pd[99]*x[16] - t10*t24 - t8*t22;
    const double t26 = t25*t18;
    const double t27 = pd[106] - pd[44]*t22 - t15*t24 - t17*t26;
    const double t28 = 1.0/t20;
    const double t29 = t27*t28;
    const double t30 = pd[108] - t23*t24 - t25*t26 - t21*t22 - t27*t29;
    if (!(t30 > 0.0) || !isfinite(t30)) return 2;
    const double t31 = pd[37] + pd[38]*x[15] + pd[39]*x[16] + pd[40]*x[17] + pd[41]*x[18] + pd[42]*x[19] + pd[43]*x[20];
    const double t32 = t31*t5;
    const double t33 = pd[73] + pd[74]*x[15] + pd[75]*x[16] + pd[76]*x[17] + pd[77]*x[18] + pd[78]*x[19] + pd[79]*x[20] - t4*t32;
    const double t34 = t33*t11;
    const double t35 = pd[104] - t32*t8 - t10*t34;
    const double t36 = t35*t18;
    const double t37 = pd[107] - pd[44]*t32 - t15*t34 - t17*t36;
    const double t38 = t37*t28;
    const double t39 = pd[109] - t32*t21 - t23*t34 - t25*t36 - t27*t38;
    const double t40 = 1.0/t30;
    const double t41 = t39*t40;
    const double t42 = pd[110] - t32*t31 - t33*t34 - t35*t36 - t37*t38 - t39*t41;
    if (!(t42 > 0.0) || !isfinite(t42)) return 2;
    const double t43 = x[0] - pd[111]*x[6] - pd[112]*x[7] - pd[113]*x[8] - pd[114]*x[9] - pd[115]*x[10] - pd[116]*x[11] - pd[117]*x[12] - pd[118]*x[13] - pd[119]*x[14];
    const double t44 = 1.0/t42;
    const double t45 = x[1] - pd[120]*x[6] - pd[121]*x[7] - pd[122]*x[8] - pd[123]*x[9] - pd[124]*x[10] - pd[125]*x[11] - pd[126]*x[12] - pd[127]*x[13] - pd[128]*x[14] - t43*t6;
    const double t46 = x[2] - pd[129]*x[6] - pd[130]*x[7] - pd[131]*x[8] - pd[132]*x[9] - pd[133]*x[10] - pd[134]*x[11] - pd[135]*x[12] - pd[136]*x[13] - pd[137]*x[14] - t12*t45 - t43*t9;
    const double t47 = x[3] - pd[138]*x[9] - pd[139]*x[10] - pd[140]*x[11] - pd[141]*x[12] - pd[142]*x[13] - pd[143]*x[14] - t16*t45 - t19*t46 - t43*t14;
    const double t48 = x[4] - pd[144]*x[9] - pd[145]*x[10] - pd[146]*x[11] - pd[147]*x[12] - pd[148]*x[13] - pd[149]*x[14] - t24*t45 - t26*t46 - t29*t47 - t43*t22;
    const double t49 = x[5] - pd[150]*x[9] - pd[151]*x[10] - pd[152]*x[11] - pd[153]*x[12] - pd[154]*x[13] - pd[155]*x[14] - t32*t43 - t34*t45 - t36*t46 - t38*t47 - t41*t48;
    const double t50 = t44*t49;
    const double t51 = t40*t48 - t41*t50;
    const double t52 = t28*t47 - t29*t51 - t38*t50;
    const double t53 = t18*t46 - t19*t52 - t26*t51 - t36*t50;
    const double t54 = t11*t45 - t12*t53 - t16*t52 - t24*t51 - t34*t50;
    const double t55 = t43*t5 - t32*t50 - t6*t54 - t9*t53 - t14*t52 - t22*t51;
    const double o0 = t55;
    const double o1 = t54;
    const double o2 = t53;
    const double o3 = t52;
    const double o4 = t51;
    const double o5 = t50;
    const double t56 = pd[302]*x[6] - pd[111]*t55 - pd[120]*t54 - pd[129]*t53;
    const double o6 = t56;
    const double t57 = pd[301]*x[7] - pd[112]*t55 - pd[121]*t54 - pd[130]*t53;
    const double o7 = t57;
    const double t58 = pd[300]*x[8] - pd[113]*t55 - pd[122]*t54 - pd[131]*t53;
    const double o8 = t58;
    const double t59 = pd[161]*x[9] - pd[114]*t55 - pd[123]*t54 - pd[132]*t53 - pd[138]*t52 - pd[144]*t51 - pd[150]*t50;
    const double o9 = t59;
    const double t60 = pd[160]*x[10] - pd[115]*t55 - pd[124]*t54 - pd[133]*t53 - pd[139]*t52 - pd[145]*t51 - pd[151]*t50;
    const double o10 = t60;
    const double t61 = pd[159]*x[11] - pd[116]*t55 - pd[125]*t54 - pd[134]*t53 - pd[140]*t52 - pd[146]*t51 - pd[152]*t50;
    const double o11 = t61;
    const double t62 = pd[158]*x[12] - pd[117]*t55 - pd[126]*t54 - pd[135]*t53 - pd[141]*t52 - pd[147]*t51 - pd[153]*t50;
    const double o12 = t62;
    const double t63 = pd[157]*x[13] - pd[118]*t55 - pd[127]*t54 - pd[136]*t53 - pd[142]*t52 - pd[148]*t51 - pd[154]*t50;
    const double o13 = t63;
    const double t64 = pd[156]*x[14] - pd[119]*t55 - pd[128]*t54 - pd[137]*t53 - pd[143]*t52 - pd[149]*t51 - pd[155]*t50;
    const double o14 = t64;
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

/* xdot from (x, u, p) directly, for smallsat_mw_rhs: the same equations, normal form and
 * factorization as smallsat_mw_rhs_core_, but nothing hoisted into pd (when the parameter-only
 * work is redone on every call this is the cheaper form).  0 ok, 2 a pivot <= 0 or non-finite */
static int smallsat_mw_rhs_direct_(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot)
{
    const double t0 = p[16];
    if (!(t0 > 0.0) || !isfinite(t0)) return 2;
    const double t1 = p[28];
    if (!(t1 > 0.0) || !isfinite(t1)) return 2;
    const double t2 = p[40];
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
    const double t16 = p[77]*p[75] - p[78]*p[74];
    const double t17 = t15*t16;
    const double t18 = (p[80]*p[80]*p[80]);
    const double t19 = 0.33333333333333331*t18*p[79];
    const double t20 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t21 = t11*(t20*t20);
    const double t22 = t15*p[75];
    const double t23 = t15*p[74];
    const double t24 = t15*p[73];
    const double t25 = t22*p[72] + t23*p[71] + t24*p[70];
    const double t26 = p[79]*(p[80]*p[80]);
    const double t27 = t11*(t25*t25) + t25*t26;
    const double t28 = t19 + 1.0*(t21 + t27);
    const double t29 = 0.43393589511071928*t11;
    const double t30 = t29*t25;
    const double t31 = 0.090766786886386966*t26;
    const double t32 = 0.78299175603962579*t11;
    const double t33 = t32*x[19];
    const double t34 = p[76]*p[74] - p[77]*p[73];
    const double t35 = t34*t15;
    const double t36 = p[78]*p[73] - p[76]*p[75];
    const double t37 = t15*t36;
    const double t38 = t17*p[70] + t35*p[72] + t37*p[71];
    const double t39 = 0.5*t26;
    const double t40 = t38*t12;
    const double t41 = 0.56882574370991079*t26;
    const double t42 = -t30*x[20] - t31*x[20] - t33*t25 - t38*t39 - t40*t25 - t41*x[19];
    const double t43 = 0.43393589511071928*t20;
    const double t44 = t43*t11;
    const double t45 = -t33*t20 - t40*t20 - t44*x[20];
    const double t46 = 1.0/p[56];
    const double t47 = p[53]*p[51] - p[54]*p[50];
    const double t48 = t46*t47;
    const double t49 = (p[56]*p[56]*p[56]);
    const double t50 = 0.33333333333333331*t49*p[55];
    const double t51 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t52 = t3*(t51*t51);
    const double t53 = t46*p[51];
    const double t54 = t46*p[50];
    const double t55 = t46*p[49];
    const double t56 = t53*p[48] + t54*p[47] + t55*p[46];
    const double t57 = p[55]*(p[56]*p[56]);
    const double t58 = t3*(t56*t56) + t56*t57;
    const double t59 = t46*(t50 + 1.0*(t52 + t58));
    const double t60 = 0.43393589511071928*t3;
    const double t61 = t60*x[16];
    const double t62 = 0.78299175603962579*t3;
    const double t63 = t62*x[15];
    const double t64 = p[52]*p[50] - p[53]*p[49];
    const double t65 = t46*t64;
    const double t66 = p[54]*p[49] - p[52]*p[51];
    const double t67 = t46*t66;
    const double t68 = t65*p[48] + t67*p[47] + t48*p[46];
    const double t69 = t4*t56;
    const double t70 = 0.5*t57;
    const double t71 = 0.56882574370991079*t57;
    const double t72 = 0.090766786886386966*t57;
    const double t73 = -t61*t56 - t63*t56 - t68*t69 - t68*t70 - t71*x[15] - t72*x[16];
    const double t74 = t68*t4;
    const double t75 = -t61*t51 - t63*t51 - t74*t51;
    const double t76 = cos(p[45]);
    const double t77 = p[39]*p[35] - p[38]*p[36];
    const double t78 = sin(p[45]);
    const double t79 = t76*p[34] - t77*t78;
    const double t80 = (t79*t79);
    const double t81 = cos(p[33]);
    const double t82 = p[27]*p[23] - p[26]*p[24];
    const double t83 = sin(p[33]);
    const double t84 = t81*p[22] - t82*t83;
    const double t85 = (t84*t84);
    const double t86 = 1.0/p[68];
    const double t87 = p[65]*p[63] - p[66]*p[62];
    const double t88 = t86*t87;
    const double t89 = (p[68]*p[68]*p[68]);
    const double t90 = 0.33333333333333331*t89*p[67];
    const double t91 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t92 = t7*(t91*t91);
    const double t93 = t86*p[62];
    const double t94 = t86*p[63];
    const double t95 = t86*p[61];
    const double t96 = t93*p[59] + t94*p[60] + t95*p[58];
    const double t97 = p[67]*(p[68]*p[68]);
    const double t98 = t7*(t96*t96) + t96*t97;
    const double t99 = t90 + 1.0*(t92 + t98);
    const double t100 = p[64]*p[62] - p[65]*p[61];
    const double t101 = t86*t100;
    const double t102 = p[66]*p[61] - p[64]*p[63];
    const double t103 = t86*t102;
    const double t104 = t101*p[60] + t103*p[59] + t88*p[58];
    const double t105 = 0.5*t97;
    const double t106 = 0.43393589511071928*t7;
    const double t107 = t106*x[18];
    const double t108 = 0.78299175603962579*t7;
    const double t109 = t108*x[17];
    const double t110 = t104*t8;
    const double t111 = 0.56882574370991079*t97;
    const double t112 = 0.090766786886386966*t97;
    const double t113 = -t104*t105 - t107*t96 - t109*t96 - t110*t96 - t111*x[17] - t112*x[18];
    const double t114 = -t107*t91 - t109*t91 - t110*t91;
    const double t115 = p[15]*p[11] - p[14]*p[12];
    const double t116 = cos(p[21]);
    const double t117 = sin(p[21]);
    const double t118 = t115*t116 + t117*p[10];
    const double t119 = (t118*t118);
    const double t120 = t116*p[10] - t115*t117;
    const double t121 = (t120*t120);
    const double t122 = t77*t76 + t78*p[34];
    const double t123 = (t122*t122);
    const double t124 = t82*t81 + t83*p[22];
    const double t125 = (t124*t124);
    const double t126 = (p[37]*p[37]);
    const double t127 = (p[25]*p[25]);
    const double t128 = (p[13]*p[13]);
    const double t129 = t68*t3;
    const double t130 = 0.86787179022143857*t129;
    const double t131 = 1.5659835120792516*t129;
    const double t132 = t130*x[16] + t131*x[15];
    const double t133 = t3*(t68*t68) + t3*(x[15]*x[15]) + t3*(x[16]*x[16]);
    const double t134 = t132 + 1.0*(t52 + t133);
    const double t135 = -t69*t51 - t70*t51;
    const double t136 = t104*t7;
    const double t137 = 0.86787179022143857*t136;
    const double t138 = 1.5659835120792516*t136;
    const double t139 = t137*x[18] + t138*x[17];
    const double t140 = t7*(t104*t104) + t7*(x[17]*x[17]) + t7*(x[18]*x[18]);
    const double t141 = t139 + 1.0*(t92 + t140);
    const double t142 = t8*t96;
    const double t143 = -t105*t91 - t142*t91;
    const double t144 = t38*t11;
    const double t145 = 0.86787179022143857*t144;
    const double t146 = 1.5659835120792516*t144;
    const double t147 = t145*x[20] + t146*x[19];
    const double t148 = t11*(t38*t38) + t11*(x[19]*x[19]) + t11*(x[20]*x[20]);
    const double t149 = t147 + 1.0*(t21 + t148);
    const double t150 = t12*t25;
    const double t151 = -t39*t20 - t150*t20;
    const double t152 = t50 + t132 + 1.0*(t58 + t133);
    const double t153 = t139 + t90 + 1.0*(t140 + t98);
    const double t154 = t19 + t147 + 1.0*(t27 + t148);
    const double t155 = t120*p[16];
    const double t156 = t155;
    const double t157 = 1.0/t0;
    const double t158 = t156*t157;
    const double t159 = 1.0/t14;
    const double t160 = t30 + t31;
    const double t161 = p[73]*p[79];
    const double t162 = t160*p[76] - t43*t161;
    const double t163 = t159*t162;
    const double t164 = 1.0/t1;
    const double t165 = t84*p[28];
    const double t166 = t164*t165;
    const double t167 = t79*p[40];
    const double t168 = t167;
    const double t169 = 1.0/t2;
    const double t170 = t168*t169;
    const double t171 = t56*t62;
    const double t172 = t171 + t71;
    const double t173 = 0.78299175603962579*p[55];
    const double t174 = t51*t173;
    const double t175 = t172*p[52] - t174*p[49];
    const double t176 = 1.0/t5;
    const double t177 = t175*t176;
    const double t178 = t56*t60;
    const double t179 = t178 + t72;
    const double t180 = 0.43393589511071928*p[55];
    const double t181 = t51*t180;
    const double t182 = t179*p[52] - t181*p[49];
    const double t183 = 1.0/t6;
    const double t184 = t182*t183;
    const double t185 = t96*t108;
    const double t186 = t185 + t111;
    const double t187 = 0.78299175603962579*p[67];
    const double t188 = t91*p[61];
    const double t189 = t186*p[64] - t187*t188;
    const double t190 = 1.0/t9;
    const double t191 = t189*t190;
    const double t192 = t96*t106;
    const double t193 = t192 + t112;
    const double t194 = 0.43393589511071928*p[67];
    const double t195 = t193*p[64] - t188*t194;
    const double t196 = 1.0/t10;
    const double t197 = t195*t196;
    const double t198 = t25*t32;
    const double t199 = t198 + t41;
    const double t200 = 0.78299175603962579*t20;
    const double t201 = t199*p[76] - t161*t200;
    const double t202 = 1.0/t13;
    const double t203 = t201*t202;
    const double t204 = p[4] + t17*(t28*t17 + t42*t24 + t45*p[76]) + t48*(t59*t47 + t73*t55 + t75*p[52]) + t80*p[42] + t80*p[40] + t85*p[30] + t85*p[28] + t88*(t88*t99 + t113*t95 + t114*p[64]) + t119*p[20] + t119*p[17] + t121*p[18] + t121*p[16] + t123*p[44] + t123*p[41] + t125*p[32] + t125*p[29] + t126*p[43] + t126*p[41] + t127*p[31] + t127*p[29] + t128*p[19] + t128*p[17] + t55*(t48*t73 + t134*t55 + t135*p[52]) + t95*(t88*t113 + t141*t95 + t143*p[64]) + t24*(t17*t42 + t149*t24 + t151*p[76]) + p[52]*(t48*t75 + t135*t55 + t152*p[52]) + p[64]*(t88*t114 + t143*t95 + t153*p[64]) + p[76]*(t17*t45 + t151*t24 + t154*p[76]) - t156*t158 - t163*t162 - t166*t165 - t168*t170 - t175*t177 - t182*t184 - t189*t191 - t195*t197 - t201*t203;
    if (!(t204 > 0.0) || !isfinite(t204)) return 2;
    const double t205 = t28*t37 + t42*t23 + t45*p[77];
    const double t206 = t59*t66 + t73*t54 + t75*p[53];
    const double t207 = t103*t99 + t113*t93 + t114*p[65];
    const double t208 = t37*t42 + t149*t23 + t151*p[77];
    const double t209 = t103*t113 + t141*t93 + t143*p[65];
    const double t210 = t46*(t67*t73 + t134*t54 + t135*p[53]);
    const double t211 = t37*t45 + t151*t23 + t154*p[77];
    const double t212 = t103*t114 + t143*t93 + t153*p[65];
    const double t213 = t67*t75 + t135*t54 + t152*p[53];
    const double t214 = p[37]*p[36] - p[39]*p[34];
    const double t215 = t76*p[35] - t78*t214;
    const double t216 = (t215*t215);
    const double t217 = t78*p[35] + t76*t214;
    const double t218 = (t217*t217);
    const double t219 = (p[26]*p[26]);
    const double t220 = p[25]*p[24] - p[27]*p[22];
    const double t221 = t83*p[23] + t81*t220;
    const double t222 = (t221*t221);
    const double t223 = p[13]*p[12] - p[15]*p[10];
    const double t224 = t116*p[11] - t117*t223;
    const double t225 = (t224*t224);
    const double t226 = (p[38]*p[38]);
    const double t227 = t81*p[23] - t83*t220;
    const double t228 = (t227*t227);
    const double t229 = t117*p[11] + t116*t223;
    const double t230 = (t229*t229);
    const double t231 = (p[14]*p[14]);
    const double t232 = t227*p[28];
    const double t233 = t232;
    const double t234 = t233*t164;
    const double t235 = p[74]*p[79];
    const double t236 = t160*p[77] - t43*t235;
    const double t237 = t159*t236;
    const double t238 = t227*p[30];
    const double t239 = p[29]*p[25];
    const double t240 = t122*t217;
    const double t241 = p[13]*p[14];
    const double t242 = p[37]*p[38];
    const double t243 = p[31]*p[25];
    const double t244 = t124*t221;
    const double t245 = t224*p[18];
    const double t246 = t118*t229;
    const double t247 = t224*p[16];
    const double t248 = t247;
    const double t249 = t248*t157;
    const double t250 = t215*p[40];
    const double t251 = t250*t169;
    const double t252 = t172*p[53] - t174*p[50];
    const double t253 = t252*t176;
    const double t254 = t179*p[53] - t181*p[50];
    const double t255 = t254*t183;
    const double t256 = t91*p[62];
    const double t257 = t186*p[65] - t187*t256;
    const double t258 = t257*t190;
    const double t259 = t193*p[65] - t256*t194;
    const double t260 = t259*t196;
    const double t261 = t199*p[77] - t200*t235;
    const double t262 = t261*t202;
    const double t263 = p[5] + t17*t205 + t84*t232 + t84*t238 + t48*t206 + t88*t207 + t208*t24 + t209*t95 + t210*p[49] + t239*p[26] + t240*p[44] + t240*p[41] + t241*p[19] + t241*p[17] + t211*p[76] + t212*p[64] + t213*p[52] + t242*p[43] + t242*p[41] + t243*p[26] + t244*p[32] + t244*p[29] + t245*t120 + t246*p[20] + t246*p[17] + t167*t215 + t155*t224 - t156*t249 - t237*t162 - t234*t165 - t168*t251 - t175*t253 - t182*t255 - t189*t258 - t195*t260 - t201*t262 + t79*t215*p[42];
    const double t264 = 1.0/t204;
    const double t265 = t263*t264;
    const double t266 = p[7] + t37*t205 + t67*t206 + t103*t207 + t208*t23 + t209*t93 + t210*p[50] + t211*p[77] + t212*p[65] + t213*p[53] + t216*p[42] + t216*p[40] + t218*p[44] + t218*p[41] + t219*p[31] + t219*p[29] + t222*p[32] + t222*p[29] + t225*p[18] + t225*p[16] + t226*p[43] + t226*p[41] + t228*p[30] + t228*p[28] + t230*p[20] + t230*p[17] + t231*p[19] + t231*p[17] - t233*t234 - t237*t236 - t263*t265 - t250*t251 - t248*t249 - t252*t253 - t254*t255 - t257*t258 - t259*t260 - t261*t262;
    if (!(t266 > 0.0) || !isfinite(t266)) return 2;
    const double t267 = t28*t35 + t42*t22 + t45*p[78];
    const double t268 = t59*t64 + t73*t53 + t75*p[54];
    const double t269 = t101*t99 + t113*t94 + t114*p[66];
    const double t270 = t35*t42 + t149*t22 + t151*p[78];
    const double t271 = t65*t73 + t134*t53 + t135*p[54];
    const double t272 = t101*t114 + t143*t94 + t153*p[66];
    const double t273 = t35*t45 + t151*t22 + t154*p[78];
    const double t274 = t86*(t101*t113 + t141*t94 + t143*p[66]);
    const double t275 = t65*t75 + t135*t53 + t152*p[54];
    const double t276 = (p[39]*p[39]);
    const double t277 = p[26]*p[22] - p[25]*p[23];
    const double t278 = t83*p[24] + t81*t277;
    const double t279 = (t278*t278);
    const double t280 = p[38]*p[34] - p[37]*p[35];
    const double t281 = t78*p[36] + t76*t280;
    const double t282 = (t281*t281);
    const double t283 = t76*p[36] - t78*t280;
    const double t284 = (t283*t283);
    const double t285 = p[14]*p[10] - p[13]*p[11];
    const double t286 = t117*p[12] + t116*t285;
    const double t287 = (t286*t286);
    const double t288 = t81*p[24] - t83*t277;
    const double t289 = (t288*t288);
    const double t290 = (p[15]*p[15]);
    const double t291 = (p[27]*p[27]);
    const double t292 = t116*p[12] - t117*t285;
    const double t293 = (t292*t292);
    const double t294 = p[75]*p[79];
    const double t295 = t160*p[78] - t43*t294;
    const double t296 = t159*t295;
    const double t297 = t288*p[28];
    const double t298 = t297;
    const double t299 = t298*t164;
    const double t300 = t281*p[41];
    const double t301 = t281*p[44];
    const double t302 = p[41]*p[39];
    const double t303 = p[13]*p[15];
    const double t304 = p[43]*p[39];
    const double t305 = t124*t278;
    const double t306 = t283*p[42];
    const double t307 = t283*p[40];
    const double t308 = t118*t286;
    const double t309 = t292*p[16];
    const double t310 = t309*t157;
    const double t311 = t307;
    const double t312 = t311*t169;
    const double t313 = t172*p[54] - t174*p[51];
    const double t314 = t313*t176;
    const double t315 = t179*p[54] - t181*p[51];
    const double t316 = t315*t183;
    const double t317 = t91*p[63];
    const double t318 = t186*p[66] - t187*t317;
    const double t319 = t318*t190;
    const double t320 = t193*p[66] - t317*t194;
    const double t321 = t320*t196;
    const double t322 = t199*p[78] - t200*t294;
    const double t323 = t322*t202;
    const double t324 = p[6] + t17*t267 + t84*t297 + t48*t268 + t88*t269 + t122*t300 + t122*t301 + t239*p[27] + t243*p[27] + t270*t24 + t271*t55 + t302*p[37] + t272*p[64] + t273*p[76] + t303*p[19] + t303*p[17] + t304*p[37] + t305*p[32] + t305*p[29] + t306*t79 + t274*p[61] + t79*t307 + t308*p[20] + t308*p[17] + t275*p[52] + t155*t292 - t156*t310 - t296*t162 - t299*t165 - t168*t312 - t175*t314 - t182*t316 - t189*t319 - t195*t321 - t201*t323 + t84*t288*p[30] + t120*t292*p[18];
    const double t325 = t324*t264;
    const double t326 = t221*t278;
    const double t327 = p[14]*p[15];
    const double t328 = p[26]*p[27];
    const double t329 = t229*t286;
    const double t330 = p[8] + t37*t267 + t67*t268 + t227*t297 + t103*t269 + t288*t238 + t217*t300 + t217*t301 + t245*t292 + t270*t23 + t271*t54 + t302*p[38] + t272*p[65] + t273*p[77] + t304*p[38] + t306*t215 + t274*p[62] + t275*p[53] + t215*t307 + t326*p[32] + t326*p[29] + t327*p[19] + t327*p[17] + t328*p[31] + t328*p[29] + t329*p[20] + t329*p[17] + t247*t292 - t233*t299 - t296*t236 - t263*t325 - t250*t312 - t248*t310 - t252*t314 - t254*t316 - t257*t319 - t259*t321 - t261*t323;
    const double t331 = 1.0/t266;
    const double t332 = t330*t331;
    const double t333 = p[9] + t35*t267 + t65*t268 + t101*t269 + t270*t22 + t271*t53 + t272*p[66] + t273*p[78] + t274*p[63] + t275*p[54] + t276*p[43] + t276*p[41] + t279*p[32] + t279*p[29] + t282*p[44] + t282*p[41] + t284*p[42] + t284*p[40] + t287*p[20] + t287*p[17] + t289*p[30] + t289*p[28] + t290*p[19] + t290*p[17] + t291*p[31] + t291*p[29] + t293*p[18] + t293*p[16] - t296*t295 - t298*t299 - t324*t325 - t330*t332 - t311*t312 - t313*t314 - t309*t310 - t315*t316 - t318*t319 - t320*t321 - t322*t323;
    if (!(t333 > 0.0) || !isfinite(t333)) return 2;
    const double t334 = t86*p[67];
    const double t335 = t15*p[79];
    const double t336 = t46*p[55];
    const double t337 = t16*p[79];
    const double t338 = 0.43393589511071928*t337;
    const double t339 = t159*t338;
    const double t340 = 1.0*t20;
    const double t341 = -t39 - t150;
    const double t342 = t340*t161 + t341*p[76];
    const double t343 = p[49]*p[55];
    const double t344 = 1.0*t51;
    const double t345 = -t69 - t70;
    const double t346 = t343*t344 + t345*p[52];
    const double t347 = 1.0*p[67];
    const double t348 = t347*t91;
    const double t349 = -t105 - t142;
    const double t350 = t348*p[61] + t349*p[64];
    const double t351 = t46*(t69 + t70);
    const double t352 = -t61 - t63 - t74;
    const double t353 = t351*t47 + t352*t55;
    const double t354 = t39 + t150;
    const double t355 = t29*x[20];
    const double t356 = -t33 - t40 - t355;
    const double t357 = t17*t354 + t356*t24;
    const double t358 = t105 + t142;
    const double t359 = -t107 - t109 - t110;
    const double t360 = t88*t358 + t359*t95;
    const double t361 = t33 + t40 + t355;
    const double t362 = t15*(t361*p[76] - t340*t337);
    const double t363 = t107 + t109 + t110;
    const double t364 = t86*(t363*p[64] - t348*t87);
    const double t365 = t61 + t63 + t74;
    const double t366 = t344*p[55];
    const double t367 = t46*(t365*p[52] - t366*t47);
    const double t368 = t173*t47;
    const double t369 = t368*t176;
    const double t370 = t47*t180;
    const double t371 = t370*t183;
    const double t372 = t187*t87;
    const double t373 = t372*t190;
    const double t374 = t87*t194;
    const double t375 = t374*t196;
    const double t376 = 0.78299175603962579*t337;
    const double t377 = t376*t202;
    const double t378 = t17*t342 + t48*t346 + t88*t350 + t353*p[52] + t357*p[76] + t360*p[64] + t362*p[73] + t364*p[61] + t367*p[49] - t339*t162 - t175*t369 - t182*t371 - t189*t373 - t195*t375 - t201*t377;
    const double t379 = t378*t264;
    const double t380 = p[3] + t37*t342 + t67*t346 + t103*t350 + t353*p[53] + t357*p[77] + t360*p[65] + t362*p[74] + t364*p[62] + t367*p[50] - t339*t236 - t263*t379 - t252*t369 - t254*t371 - t257*t373 - t259*t375 - t261*t377;
    const double t381 = t380*t331;
    const double t382 = -p[2] + t35*t342 + t65*t346 + t101*t350 + t353*p[54] + t357*p[78] + t360*p[66] + t362*p[75] + t364*p[63] + t367*p[51] - t339*t295 - t324*t379 - t330*t381 - t313*t369 - t315*t371 - t318*t373 - t320*t375 - t322*t377;
    const double t383 = 1.0/t333;
    const double t384 = t382*t383;
    const double t385 = p[0] + 1.0*(t3*(p[52]*p[52]) + t334*(t87*t87) + t334*(p[61]*p[61]) + t335*(t16*t16) + t335*(p[73]*p[73]) + t336*(t47*t47) + t336*(p[49]*p[49]) + t7*(p[64]*p[64]) + t11*(p[76]*p[76])) - t339*t338 - t378*t379 - t380*t381 - t382*t384 - t368*t369 - t370*t371 - t372*t373 - t374*t375 - t376*t377;
    if (!(t385 > 0.0) || !isfinite(t385)) return 2;
    const double t386 = t36*p[79];
    const double t387 = 0.43393589511071928*t386;
    const double t388 = t159*t387;
    const double t389 = t340*t235 + t341*p[77];
    const double t390 = t347*t256 + t349*p[65];
    const double t391 = t46*(t345*p[53] + t366*p[50]);
    const double t392 = t351*t66 + t352*t54;
    const double t393 = t103*t358 + t359*t93;
    const double t394 = t37*t354 + t356*t23;
    const double t395 = t363*p[65] - t348*t102;
    const double t396 = t365*p[53] - t366*t66;
    const double t397 = t361*p[77] - t340*t386;
    const double t398 = t173*t66;
    const double t399 = t398*t176;
    const double t400 = t66*t180;
    const double t401 = t400*t183;
    const double t402 = t187*t102;
    const double t403 = t402*t190;
    const double t404 = t102*t194;
    const double t405 = t404*t196;
    const double t406 = 0.78299175603962579*t386;
    const double t407 = t406*t202;
    const double t408 = -p[3] + t17*t389 + t88*t390 + t391*t47 + t392*p[52] + t393*p[64] + t394*p[76] + t395*t95 + t396*t55 + t397*t24 - t388*t162 - t175*t399 - t182*t401 - t189*t403 - t195*t405 - t201*t407;
    const double t409 = t408*t264;
    const double t410 = t37*t389 + t103*t390 + t391*t66 + t392*p[53] + t393*p[65] + t394*p[77] + t395*t93 + t396*t54 + t397*t23 - t388*t236 - t263*t409 - t252*t399 - t254*t401 - t257*t403 - t259*t405 - t261*t407;
    const double t411 = t410*t331;
    const double t412 = p[1] + t35*t389 + t101*t390 + t391*t64 + t392*p[54] + t393*p[66] + t394*p[78] + t395*t94 + t396*t53 + t397*t22 - t388*t295 - t324*t409 - t330*t411 - t313*t399 - t315*t401 - t318*t403 - t320*t405 - t322*t407;
    const double t413 = t412*t383;
    const double t414 = t336*t66;
    const double t415 = t88*p[67];
    const double t416 = t54*p[55];
    const double t417 = t11*p[76];
    const double t418 = t7*p[65];
    const double t419 = 1.0*(t414*t47 + t415*t102 + t416*p[49] + t417*p[77] + t418*p[64] + t161*t23 + t3*p[52]*p[53] + t335*t16*t36 + t95*p[62]*p[67]) - t388*t338 - t378*t409 - t380*t411 - t382*t413 - t368*t399 - t370*t401 - t372*t403 - t374*t405 - t376*t407;
    const double t420 = 1.0/t385;
    const double t421 = t419*t420;
    const double t422 = p[0] + 1.0*(t3*(p[53]*p[53]) + t334*(t102*t102) + t334*(p[62]*p[62]) + t335*(t36*t36) + t335*(p[74]*p[74]) + t336*(t66*t66) + t336*(p[50]*p[50]) + t7*(p[65]*p[65]) + t11*(p[77]*p[77])) - t388*t387 - t408*t409 - t410*t411 - t412*t413 - t419*t421 - t398*t399 - t400*t401 - t402*t403 - t404*t405 - t406*t407;
    if (!(t422 > 0.0) || !isfinite(t422)) return 2;
    const double t423 = t34*p[79];
    const double t424 = 0.43393589511071928*t423;
    const double t425 = t424*t159;
    const double t426 = t340*t294 + t341*p[78];
    const double t427 = t345*p[54] + t366*p[51];
    const double t428 = t348*p[63] + t349*p[66];
    const double t429 = t101*t358 + t359*t94;
    const double t430 = t351*t64 + t352*t53;
    const double t431 = t86*(t363*p[66] - t348*t100);
    const double t432 = t35*t354 + t356*t22;
    const double t433 = t365*p[54] - t366*t64;
    const double t434 = t361*p[78] - t423*t340;
    const double t435 = t173*t64;
    const double t436 = t435*t176;
    const double t437 = t64*t180;
    const double t438 = t437*t183;
    const double t439 = t187*t100;
    const double t440 = t439*t190;
    const double t441 = t100*t194;
    const double t442 = t441*t196;
    const double t443 = 0.78299175603962579*t423;
    const double t444 = t443*t202;
    const double t445 = p[2] + t17*t426 + t48*t427 + t88*t428 + t429*p[64] + t430*p[52] + t431*p[61] + t432*p[76] + t433*t55 + t434*t24 - t425*t162 - t175*t436 - t182*t438 - t189*t440 - t195*t442 - t201*t444;
    const double t446 = t445*t264;
    const double t447 = -p[1] + t37*t426 + t67*t427 + t103*t428 + t429*p[65] + t430*p[53] + t431*p[62] + t432*p[77] + t433*t54 + t434*t23 - t425*t236 - t263*t446 - t252*t436 - t254*t438 - t257*t440 - t259*t442 - t261*t444;
    const double t448 = t447*t331;
    const double t449 = t35*t426 + t65*t427 + t101*t428 + t429*p[66] + t430*p[54] + t431*p[63] + t432*p[78] + t433*t53 + t434*t22 - t425*t295 - t324*t446 - t330*t448 - t313*t436 - t315*t438 - t318*t440 - t320*t442 - t322*t444;
    const double t450 = t449*t383;
    const double t451 = t94*p[67];
    const double t452 = t3*p[54];
    const double t453 = 1.0*(t35*t337 + t343*t53 + t415*t100 + t417*p[78] + t451*p[61] + t452*p[52] + t335*p[73]*p[75] + t336*t47*t64 + t7*p[64]*p[66]) - t425*t338 - t378*t446 - t380*t448 - t382*t450 - t368*t436 - t370*t438 - t372*t440 - t374*t442 - t376*t444;
    const double t454 = t453*t420;
    const double t455 = 1.0*(t35*t386 + t414*t64 + t416*p[51] + t418*p[66] + t451*p[62] + t452*p[53] + t23*t294 + t334*t102*t100 + t11*p[77]*p[78]) - t425*t387 - t408*t446 - t410*t448 - t412*t450 - t419*t454 - t398*t436 - t400*t438 - t402*t440 - t404*t442 - t406*t444;
    const double t456 = 1.0/t422;
    const double t457 = t455*t456;
    const double t458 = p[0] + 1.0*(t3*(p[54]*p[54]) + t334*(t100*t100) + t334*(p[63]*p[63]) + t335*(t34*t34) + t335*(p[75]*p[75]) + t336*(t64*t64) + t336*(p[51]*p[51]) + t7*(p[66]*p[66]) + t11*(p[78]*p[78])) - t424*t425 - t445*t446 - t447*t448 - t449*t450 - t453*t454 - t455*t457 - t435*t436 - t437*t438 - t439*t440 - t441*t442 - t443*t444;
    if (!(t458 > 0.0) || !isfinite(t458)) return 2;
    const double t459 = x[0] - t163*x[14] - t166*x[7] - t170*x[8] - t177*x[9] - t184*x[10] - t158*x[6] - t191*x[11] - t197*x[12] - t203*x[13];
    const double t460 = x[1] - t237*x[14] - t265*t459 - t234*x[7] - t251*x[8] - t253*x[9] - t255*x[10] - t249*x[6] - t258*x[11] - t260*x[12] - t262*x[13];
    const double t461 = x[2] - t296*x[14] - t325*t459 - t332*t460 - t299*x[7] - t312*x[8] - t314*x[9] - t316*x[10] - t319*x[11] - t310*x[6] - t321*x[12] - t323*x[13];
    const double t462 = x[3] - t339*x[14] - t379*t459 - t381*t460 - t384*t461 - t369*x[9] - t371*x[10] - t373*x[11] - t375*x[12] - t377*x[13];
    const double t463 = x[4] - t388*x[14] - t409*t459 - t411*t460 - t413*t461 - t421*t462 - t399*x[9] - t401*x[10] - t403*x[11] - t405*x[12] - t407*x[13];
    const double t464 = 1.0/t458;
    const double t465 = x[5] - t425*x[14] - t446*t459 - t448*t460 - t450*t461 - t454*t462 - t457*t463 - t436*x[9] - t438*x[10] - t440*x[11] - t442*x[12] - t444*x[13];
    const double t466 = t464*t465;
    const double t467 = t456*t463 - t457*t466;
    const double t468 = t420*t462 - t421*t467 - t454*t466;
    const double t469 = t383*t461 - t384*t468 - t413*t467 - t450*t466;
    const double t470 = t331*t460 - t332*t469 - t381*t468 - t411*t467 - t448*t466;
    const double o0 = u[0] + x[1]*t469 + x[4]*t466 - x[2]*t470 - x[5]*t467;
    const double t471 = t264*t459 - t265*t470 - t325*t469 - t379*t468 - t409*t467 - t446*t466;
    const double o1 = u[1] + x[2]*t471 + x[5]*t468 - x[0]*t469 - x[3]*t466;
    const double o2 = u[2] + x[0]*t470 + x[3]*t467 - x[1]*t471 - x[4]*t468;
    const double o3 = u[3] + t469*x[4] - t470*x[5];
    const double o4 = u[4] + t471*x[5] - t469*x[3];
    const double o5 = u[5] + t470*x[3] - t471*x[4];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t472 = p[52]*t471 + p[53]*t470 + p[54]*t469;
    const double t473 = t3*(t53*t466 + t54*t467 + t55*t468);
    const double t474 = t65*t469 + t67*t470 + t48*t471;
    const double t475 = -t473 - t3*t51*t474;
    const double t476 = 2.0*t3;
    const double t477 = t131 + t476*x[15];
    const double t478 = t53*t469 + t54*t470 + t55*t471;
    const double t479 = p[52]*t468 + p[53]*t467 + p[54]*t466;
    const double t480 = -t171 - t71;
    const double t481 = t472*t51;
    const double t482 = t3*t479;
    const double t483 = t478*t482 - t472*t473;
    const double t484 = p[57]/t49;
    const double o9 = (1.0/2.0)*(t472*(0.78299175603962579*t475 + t472*t477) + t478*(t478*t477 + t479*t62 + t480*t474) + t474*(t478*t480 - t481*t62)) + 0.39149587801981289*t483 - 12.362363368326191*t484*x[15];
    const double t485 = t130 + t476*x[16];
    const double t486 = -t178 - t72;
    const double o10 = (1.0/2.0)*(t472*(0.43393589511071928*t475 + t472*t485) + t478*(0.43393589511071928*t482 + t478*t485 + t474*t486) + t474*(t478*t486 - t481*t60)) + 0.21696794755535964*t483 - 485.51881851337106*t484*x[16];
    const double t487 = p[64]*t471 + p[65]*t470 + p[66]*t469;
    const double t488 = t7*(t93*t467 + t94*t466 + t95*t468);
    const double t489 = t101*t469 + t103*t470 + t88*t471;
    const double t490 = -t488 - t489*t7*t91;
    const double t491 = 2.0*t7;
    const double t492 = t138 + t491*x[17];
    const double t493 = t93*t470 + t94*t469 + t95*t471;
    const double t494 = p[64]*t468 + p[65]*t467 + p[66]*t466;
    const double t495 = -t185 - t111;
    const double t496 = t487*t91;
    const double t497 = t494*t7;
    const double t498 = t493*t497 - t487*t488;
    const double t499 = p[69]/t89;
    const double o11 = (1.0/2.0)*(t487*(0.78299175603962579*t490 + t487*t492) + t493*(t493*t492 + t494*t108 + t495*t489) + t489*(t493*t495 - t496*t108)) + 0.39149587801981289*t498 - 12.362363368326191*t499*x[17];
    const double t500 = t137 + t491*x[18];
    const double t501 = -t192 - t112;
    const double o12 = (1.0/2.0)*(t487*(0.43393589511071928*t490 + t487*t500) + t493*(0.43393589511071928*t497 + t493*t500 + t489*t501) + t489*(t493*t501 - t496*t106)) + 0.21696794755535964*t498 - 485.51881851337106*t499*x[18];
    const double t502 = p[76]*t471 + p[77]*t470 + p[78]*t469;
    const double t503 = t11*(t22*t466 + t23*t467 + t24*t468);
    const double t504 = t17*t471 + t35*t469 + t37*t470;
    const double t505 = -t503 - t504*t11*t20;
    const double t506 = 2.0*t11;
    const double t507 = t146 + t506*x[19];
    const double t508 = t22*t469 + t23*t470 + t24*t471;
    const double t509 = p[76]*t468 + p[77]*t467 + p[78]*t466;
    const double t510 = -t198 - t41;
    const double t511 = -t502*t503 + t508*t509*t11;
    const double t512 = p[81]/t18;
    const double o13 = (1.0/2.0)*(t502*(0.78299175603962579*t505 + t502*t507) + t508*(t508*t507 + t509*t32 + t504*t510) + t504*(t508*t510 - t502*t20*t32)) + 0.39149587801981289*t511 - 12.362363368326191*t512*x[19];
    const double t513 = t145 + t506*x[20];
    const double t514 = -t30 - t31;
    const double o14 = (1.0/2.0)*(t502*(0.43393589511071928*t505 + t502*t513) + t508*(t29*t509 + t508*t513 + t504*t514) + t504*(t508*t514 - t44*t502)) + 0.21696794755535964*t511 - 485.51881851337106*t512*x[20];
    const double t515 = t176*x[9] - t177*t471 - t253*t470 - t314*t469 - t369*t468 - t399*t467 - t436*t466;
    const double o15 = t515;
    const double t516 = t183*x[10] - t184*t471 - t255*t470 - t316*t469 - t371*t468 - t401*t467 - t438*t466;
    const double o16 = t516;
    const double t517 = t190*x[11] - t191*t471 - t258*t470 - t319*t469 - t373*t468 - t403*t467 - t440*t466;
    const double o17 = t517;
    const double t518 = t196*x[12] - t197*t471 - t260*t470 - t321*t469 - t375*t468 - t405*t467 - t442*t466;
    const double o18 = t518;
    const double t519 = t202*x[13] - t203*t471 - t262*t470 - t323*t469 - t377*t468 - t407*t467 - t444*t466;
    const double o19 = t519;
    const double t520 = t159*x[14] - t163*t471 - t237*t470 - t296*t469 - t339*t468 - t388*t467 - t425*t466;
    const double o20 = t520;
    const double o21 = (1.0/2.0)*(-t471*x[22] - t470*x[23] - t469*x[24]);
    const double o22 = (1.0/2.0)*(t471*x[21] + t469*x[23] - t470*x[24]);
    const double o23 = (1.0/2.0)*(t471*x[24] + t470*x[21] - t469*x[22]);
    const double o24 = (1.0/2.0)*(t470*x[22] + t469*x[21] - t471*x[23]);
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
    return 0;
}

/* Phi's stored entries (packed, elimination order) from (x, p), for smallsat_mw_phi */
static void smallsat_mw_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L)
{
    const double a0 = p[15]*p[11] - p[14]*p[12];
    const double a1 = sin(p[21]);
    const double a2 = cos(p[21]);
    const double a3 = a2*p[10] - a0*a1;
    const double a4 = a3*p[16];
    const double a5 = p[13]*p[12] - p[15]*p[10];
    const double a6 = a2*p[11] - a1*a5;
    const double a7 = p[14]*p[10] - p[13]*p[11];
    const double a8 = a2*p[12] - a1*a7;
    const double a9 = a8*p[16];
    const double a10 = p[27]*p[23] - p[26]*p[24];
    const double a11 = sin(p[33]);
    const double a12 = cos(p[33]);
    const double a13 = a12*p[22] - a10*a11;
    const double a14 = a13*p[28];
    const double a15 = p[25]*p[24] - p[27]*p[22];
    const double a16 = a12*p[23] - a11*a15;
    const double a17 = a16*p[28];
    const double a18 = p[26]*p[22] - p[25]*p[23];
    const double a19 = a12*p[24] - a11*a18;
    const double a20 = p[39]*p[35] - p[38]*p[36];
    const double a21 = sin(p[45]);
    const double a22 = cos(p[45]);
    const double a23 = a22*p[34] - a20*a21;
    const double a24 = a23*p[40];
    const double a25 = p[37]*p[36] - p[39]*p[34];
    const double a26 = a22*p[35] - a21*a25;
    const double a27 = p[38]*p[34] - p[37]*p[35];
    const double a28 = a22*p[36] - a21*a27;
    const double a29 = a28*p[40];
    const double a30 = 1.0*p[55];
    const double a31 = a30*p[56];
    const double a32 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a33 = 0.78299175603962579*p[55];
    const double a34 = a32*a33;
    const double a35 = 1.0/p[56];
    const double a36 = a35*p[51];
    const double a37 = a35*p[50];
    const double a38 = a35*p[49];
    const double a39 = a36*p[48] + a37*p[47] + a38*p[46];
    const double a40 = a33*p[56];
    const double a41 = p[55]*(p[56]*p[56]);
    const double a42 = 0.56882574370991079*a41;
    const double a43 = a42 + a39*a40;
    const double a44 = p[53]*p[51] - p[54]*p[50];
    const double a45 = p[54]*p[49] - p[52]*p[51];
    const double a46 = p[52]*p[50] - p[53]*p[49];
    const double a47 = 0.43393589511071928*p[55];
    const double a48 = a32*a47;
    const double a49 = a47*p[56];
    const double a50 = 0.090766786886386966*a41;
    const double a51 = a50 + a39*a49;
    const double a52 = 1.0*p[67];
    const double a53 = a52*p[68];
    const double a54 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a55 = 0.78299175603962579*p[67];
    const double a56 = a54*a55;
    const double a57 = 1.0/p[68];
    const double a58 = a57*p[63];
    const double a59 = a57*p[62];
    const double a60 = a57*p[61];
    const double a61 = a58*p[60] + a59*p[59] + a60*p[58];
    const double a62 = a55*p[68];
    const double a63 = p[67]*(p[68]*p[68]);
    const double a64 = 0.56882574370991079*a63;
    const double a65 = a64 + a61*a62;
    const double a66 = p[65]*p[63] - p[66]*p[62];
    const double a67 = p[66]*p[61] - p[64]*p[63];
    const double a68 = p[64]*p[62] - p[65]*p[61];
    const double a69 = 0.43393589511071928*p[67];
    const double a70 = a54*a69;
    const double a71 = a69*p[68];
    const double a72 = 0.090766786886386966*a63;
    const double a73 = a72 + a61*a71;
    const double a74 = 1.0*p[79];
    const double a75 = a74*p[80];
    const double a76 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a77 = 0.78299175603962579*p[79];
    const double a78 = a76*a77;
    const double a79 = 1.0/p[80];
    const double a80 = a79*p[75];
    const double a81 = a79*p[74];
    const double a82 = a79*p[73];
    const double a83 = a80*p[72] + a81*p[71] + a82*p[70];
    const double a84 = a77*p[80];
    const double a85 = p[79]*(p[80]*p[80]);
    const double a86 = 0.56882574370991079*a85;
    const double a87 = a86 + a83*a84;
    const double a88 = p[77]*p[75] - p[78]*p[74];
    const double a89 = p[78]*p[73] - p[76]*p[75];
    const double a90 = p[76]*p[74] - p[77]*p[73];
    const double a91 = 0.43393589511071928*p[79];
    const double a92 = a76*a91;
    const double a93 = a91*p[80];
    const double a94 = 0.090766786886386966*a85;
    const double a95 = a94 + a83*a93;
    const double a96 = a93*x[20];
    const double a97 = a84*x[19];
    const double a98 = a79*a90;
    const double a99 = a79*a89;
    const double a100 = a79*a88;
    const double a101 = a100*p[70] + a98*p[72] + a99*p[71];
    const double a102 = a101*a75;
    const double a103 = 0.5*a85;
    const double a104 = a79*(-a101*a103 - a102*a83 - a83*a96 - a83*a97 - a86*x[19] - a94*x[20]);
    const double a105 = a75*(a76*a76);
    const double a106 = a101*p[80]*p[79];
    const double a107 = a75*(a101*a101) + a75*(x[19]*x[19]) + a75*(x[20]*x[20]) + 0.86787179022143857*a106*x[20] + 1.5659835120792516*a106*x[19];
    const double a108 = a105 + a107;
    const double a109 = a75*a83;
    const double a110 = -a103*a76 - a109*a76;
    const double a111 = a71*x[18];
    const double a112 = a62*x[17];
    const double a113 = a57*a68;
    const double a114 = a57*a67;
    const double a115 = a57*a66;
    const double a116 = a113*p[60] + a114*p[59] + a115*p[58];
    const double a117 = a116*a53;
    const double a118 = -a111*a54 - a112*a54 - a117*a54;
    const double a119 = a53*a61;
    const double a120 = 0.5*a63;
    const double a121 = -a119*a54 - a120*a54;
    const double a122 = a53*(a61*a61) + 1.0*a61*a63 + 0.33333333333333331*p[67]*(p[68]*p[68]*p[68]);
    const double a123 = a116*p[68]*p[67];
    const double a124 = a53*(a116*a116) + a53*(x[17]*x[17]) + a53*(x[18]*x[18]) + 0.86787179022143857*a123*x[18] + 1.5659835120792516*a123*x[17];
    const double a125 = a122 + a124;
    const double a126 = a10*a12 + a11*p[22];
    const double a127 = (a126*a126);
    const double a128 = a40*x[15];
    const double a129 = a49*x[16];
    const double a130 = a35*a46;
    const double a131 = a35*a45;
    const double a132 = a35*a44;
    const double a133 = a130*p[48] + a131*p[47] + a132*p[46];
    const double a134 = a133*a31;
    const double a135 = 0.5*a41;
    const double a136 = -a128*a39 - a129*a39 - a133*a135 - a134*a39 - a42*x[15] - a50*x[16];
    const double a137 = a31*(a32*a32);
    const double a138 = p[56]*x[15];
    const double a139 = a133*p[55];
    const double a140 = a31*(a133*a133) + a31*(x[15]*x[15]) + a31*(x[16]*x[16]) + 1.5659835120792516*a138*a139 + 0.86787179022143857*a139*p[56]*x[16];
    const double a141 = a137 + a140;
    const double a142 = a31*a39;
    const double a143 = -a135*a32 - a142*a32;
    const double a144 = (p[25]*p[25]);
    const double a145 = -a129*a32 - a134*a32 - a138*a34;
    const double a146 = a31*(a39*a39) + 1.0*a39*a41 + 0.33333333333333331*p[55]*(p[56]*p[56]*p[56]);
    const double a147 = a140 + a146;
    const double a148 = a0*a2 + a1*p[10];
    const double a149 = (a148*a148);
    const double a150 = (p[13]*p[13]);
    const double a151 = -a111*a61 - a112*a61 - a116*a119 - a116*a120 - a64*x[17] - a72*x[18];
    const double a152 = a53*(a54*a54);
    const double a153 = a124 + a152;
    const double a154 = (a3*a3);
    const double a155 = (a23*a23);
    const double a156 = a122 + a152;
    const double a157 = a137 + a146;
    const double a158 = (p[37]*p[37]);
    const double a159 = a20*a22 + a21*p[34];
    const double a160 = (a159*a159);
    const double a161 = (a13*a13);
    const double a162 = a75*(a83*a83) + 1.0*a83*a85 + 0.33333333333333331*p[79]*(p[80]*p[80]*p[80]);
    const double a163 = a105 + a162;
    const double a164 = -a102*a76 - a76*a96 - a76*a97;
    const double a165 = a107 + a162;
    const double a166 = a131*a157 + a136*a37 + a145*p[53];
    const double a167 = a114*a151 + a121*p[65] + a153*a59;
    const double a168 = a21*p[35] + a22*a25;
    const double a169 = a159*a168;
    const double a170 = p[37]*p[38];
    const double a171 = p[29]*p[26];
    const double a172 = a1*p[11] + a2*a5;
    const double a173 = a148*a172;
    const double a174 = a11*p[23] + a12*a15;
    const double a175 = a126*a174;
    const double a176 = a104*a89 + a108*a81 + a110*p[77];
    const double a177 = p[17]*p[13];
    const double a178 = a131*a145 + a143*a37 + a147*p[53];
    const double a179 = a131*a136 + a141*a37 + a143*p[53];
    const double a180 = a114*a118 + a121*a59 + a125*p[65];
    const double a181 = a110*a81 + a164*a99 + a165*p[77];
    const double a182 = p[19]*p[13];
    const double a183 = p[31]*p[26];
    const double a184 = a114*a156 + a118*p[65] + a151*a59;
    const double a185 = a104*p[74] + a163*a99 + a164*p[77];
    const double a186 = a6*p[18];
    const double a187 = a23*p[42];
    const double a188 = a130*a157 + a136*a36 + a145*p[54];
    const double a189 = a104*a90 + a108*a80 + a110*p[78];
    const double a190 = a113*a151 + a121*p[66] + a153*a58;
    const double a191 = a113*a156 + a118*p[66] + a151*a58;
    const double a192 = a130*a136 + a141*a36 + a143*p[54];
    const double a193 = a21*p[36] + a22*a27;
    const double a194 = a159*a193;
    const double a195 = p[41]*p[39];
    const double a196 = a11*p[24] + a12*a18;
    const double a197 = a126*a196;
    const double a198 = p[25]*p[27];
    const double a199 = a104*p[75] + a163*a98 + a164*p[78];
    const double a200 = a1*p[12] + a2*a7;
    const double a201 = a148*a200;
    const double a202 = a130*a145 + a143*a36 + a147*p[54];
    const double a203 = a113*a118 + a121*a58 + a125*p[66];
    const double a204 = a110*a80 + a164*a98 + a165*p[78];
    const double a205 = a19*p[30];
    const double a206 = p[43]*p[39];
    const double a207 = a74*a76;
    const double a208 = -a103 - a109;
    const double a209 = a207*p[73] + a208*p[76];
    const double a210 = a30*a32;
    const double a211 = -a135 - a142;
    const double a212 = a210*p[49] + a211*p[52];
    const double a213 = a52*a54;
    const double a214 = a111 + a112 + a117;
    const double a215 = a214*p[64] - a213*a66;
    const double a216 = a128 + a129 + a134;
    const double a217 = a216*p[52] - a210*a44;
    const double a218 = a103 + a109;
    const double a219 = -a102 - a96 - a97;
    const double a220 = a100*a218 + a219*a82;
    const double a221 = a57*(a119 + a120);
    const double a222 = -a111 - a112 - a117;
    const double a223 = a221*a66 + a222*a60;
    const double a224 = -a119 - a120;
    const double a225 = a213*p[61] + a224*p[64];
    const double a226 = a102 + a96 + a97;
    const double a227 = a79*(a226*p[76] - a207*a88);
    const double a228 = a135 + a142;
    const double a229 = a35*(-a128 - a129 - a134);
    const double a230 = a132*a228 + a229*p[49];
    const double a231 = a207*p[74] + a208*p[77];
    const double a232 = a213*p[62] + a224*p[65];
    const double a233 = a210*p[50] + a211*p[53];
    const double a234 = a214*p[65] - a213*a67;
    const double a235 = a218*a99 + a219*a81;
    const double a236 = a221*a67 + a222*a59;
    const double a237 = a131*a228 + a229*p[50];
    const double a238 = a226*p[77] - a207*a89;
    const double a239 = a216*p[53] - a210*a45;
    const double a240 = a207*p[75] + a208*p[78];
    const double a241 = a213*p[63] + a224*p[66];
    const double a242 = a210*p[51] + a211*p[54];
    const double a243 = a214*p[66] - a213*a68;
    const double a244 = a79*(a226*p[78] - a207*a90);
    const double a245 = a35*(a216*p[54] - a210*a46);
    const double a246 = a218*a98 + a219*a80;
    const double a247 = a130*a228 + a229*p[51];
    const double a248 = a221*a68 + a222*a58;
    const double a249 = (a168*a168);
    const double a250 = (p[38]*p[38]);
    const double a251 = (a174*a174);
    const double a252 = (p[26]*p[26]);
    const double a253 = (a172*a172);
    const double a254 = (a6*a6);
    const double a255 = (a16*a16);
    const double a256 = (a26*a26);
    const double a257 = (p[14]*p[14]);
    const double a258 = a168*a193;
    const double a259 = a174*a196;
    const double a260 = a172*a200;
    const double a261 = p[14]*p[15];
    const double a262 = (a196*a196);
    const double a263 = (p[27]*p[27]);
    const double a264 = (p[15]*p[15]);
    const double a265 = (a193*a193);
    const double a266 = (a8*a8);
    const double a267 = (p[39]*p[39]);
    const double a268 = (a200*a200);
    const double a269 = (a19*a19);
    const double a270 = (a28*a28);
    const double a271 = a52*a57;
    const double a272 = a30*a35;
    const double a273 = a74*a79;
    const double a274 = a115*a52;
    const double a275 = a74*p[74];
    const double a276 = a30*p[50];
    const double a277 = a75*p[76];
    const double a278 = a52*p[62];
    const double a279 = a53*p[64];
    const double a280 = a74*a99;
    const double a281 = a31*p[53];
    const double a282 = a30*a46;
    L[0] = p[16];
    L[1] = a4;
    L[2] = a6*p[16];
    L[3] = a9;
    L[4] = p[28];
    L[5] = a14;
    L[6] = a17;
    L[7] = a19*p[28];
    L[8] = p[40];
    L[9] = a24;
    L[10] = a26*p[40];
    L[11] = a29;
    L[12] = a31;
    L[13] = a43*p[52] - a34*p[49];
    L[14] = a43*p[53] - a34*p[50];
    L[15] = a43*p[54] - a34*p[51];
    L[16] = a33*a44;
    L[17] = a33*a45;
    L[18] = a33*a46;
    L[19] = a31;
    L[20] = a51*p[52] - a48*p[49];
    L[21] = a51*p[53] - a48*p[50];
    L[22] = a51*p[54] - a48*p[51];
    L[23] = a44*a47;
    L[24] = a45*a47;
    L[25] = a46*a47;
    L[26] = a53;
    L[27] = a65*p[64] - a56*p[61];
    L[28] = a65*p[65] - a56*p[62];
    L[29] = a65*p[66] - a56*p[63];
    L[30] = a55*a66;
    L[31] = a55*a67;
    L[32] = a55*a68;
    L[33] = a53;
    L[34] = a73*p[64] - a70*p[61];
    L[35] = a73*p[65] - a70*p[62];
    L[36] = a73*p[66] - a70*p[63];
    L[37] = a66*a69;
    L[38] = a67*a69;
    L[39] = a68*a69;
    L[40] = a75;
    L[41] = a87*p[76] - a78*p[73];
    L[42] = a87*p[77] - a78*p[74];
    L[43] = a87*p[78] - a78*p[75];
    L[44] = a77*a88;
    L[45] = a77*a89;
    L[46] = a77*a90;
    L[47] = a75;
    L[48] = a95*p[76] - a92*p[73];
    L[49] = a95*p[77] - a92*p[74];
    L[50] = a95*p[78] - a92*p[75];
    L[51] = a88*a91;
    L[52] = a89*a91;
    L[53] = a90*a91;
    L[54] = p[4] + a100*(a100*a163 + a104*p[73] + a164*p[76]) + a115*(a115*a156 + a118*p[64] + a151*a60) + a127*p[32] + a127*p[29] + a132*(a132*a157 + a136*a38 + a145*p[52]) + a144*p[31] + a144*p[29] + a149*p[20] + a149*p[17] + a150*p[19] + a150*p[17] + a154*p[18] + a154*p[16] + a155*p[42] + a155*p[40] + a158*p[43] + a158*p[41] + a160*p[44] + a160*p[41] + a161*p[30] + a161*p[28] + a38*(a132*a136 + a141*a38 + a143*p[52]) + a60*(a115*a151 + a121*p[64] + a153*a60) + a82*(a104*a88 + a108*a82 + a110*p[76]) + p[52]*(a132*a145 + a143*a38 + a147*p[52]) + p[64]*(a115*a118 + a121*a60 + a125*p[64]) + p[76]*(a100*a164 + a110*a82 + a165*p[76]);
    L[55] = p[5] + a100*a185 + a115*a184 + a13*a17 + a132*a166 + a167*a60 + a169*p[44] + a169*p[41] + a170*p[43] + a170*p[41] + a171*p[25] + a173*p[20] + a173*p[17] + a175*p[32] + a175*p[29] + a176*a82 + a177*p[14] + a178*p[52] + a179*a38 + a180*p[64] + a181*p[76] + a182*p[14] + a183*p[25] + a186*a3 + a187*a26 + a24*a26 + a4*a6 + a13*a16*p[30];
    L[56] = p[6] + a100*a199 + a115*a191 + a13*a205 + a132*a188 + a14*a19 + a177*p[15] + a182*p[15] + a187*a28 + a189*a82 + a190*a60 + a192*a38 + a194*p[44] + a194*p[41] + a195*p[37] + a197*p[32] + a197*p[29] + a198*p[31] + a198*p[29] + a201*p[20] + a201*p[17] + a202*p[52] + a203*p[64] + a204*p[76] + a206*p[37] + a24*a28 + a4*a8 + a3*a8*p[18];
    L[57] = a100*a209 + a115*a225 + a132*a212 + a215*a60 + a217*a38 + a220*p[76] + a223*p[64] + a227*p[73] + a230*p[52];
    L[58] = -p[3] + a100*a231 + a115*a232 + a132*a233 + a234*a60 + a235*p[76] + a236*p[64] + a237*p[52] + a238*a82 + a239*a38;
    L[59] = p[2] + a100*a240 + a115*a241 + a132*a242 + a243*a60 + a244*p[73] + a245*p[49] + a246*p[76] + a247*p[52] + a248*p[64];
    L[60] = p[7] + a114*a184 + a131*a166 + a167*a59 + a176*a81 + a178*p[53] + a179*a37 + a180*p[65] + a181*p[77] + a185*a99 + a249*p[44] + a249*p[41] + a250*p[43] + a250*p[41] + a251*p[32] + a251*p[29] + a252*p[31] + a252*p[29] + a253*p[20] + a253*p[17] + a254*p[18] + a254*p[16] + a255*p[30] + a255*p[28] + a256*p[42] + a256*p[40] + a257*p[19] + a257*p[17];
    L[61] = p[8] + a114*a191 + a131*a188 + a16*a205 + a17*a19 + a171*p[27] + a183*p[27] + a186*a8 + a189*a81 + a190*a59 + a192*a37 + a195*p[38] + a199*a99 + a202*p[53] + a203*p[65] + a204*p[77] + a206*p[38] + a258*p[44] + a258*p[41] + a259*p[32] + a259*p[29] + a26*a29 + a260*p[20] + a260*p[17] + a261*p[19] + a261*p[17] + a6*a9 + a26*a28*p[42];
    L[62] = p[3] + a114*a225 + a131*a212 + a209*a99 + a215*a59 + a217*a37 + a220*p[77] + a223*p[65] + a227*p[74] + a230*p[53];
    L[63] = a114*a232 + a131*a233 + a231*a99 + a234*a59 + a235*p[77] + a236*p[65] + a237*p[53] + a238*a81 + a239*a37;
    L[64] = -p[1] + a114*a241 + a131*a242 + a240*a99 + a243*a59 + a244*p[74] + a245*p[50] + a246*p[77] + a247*p[53] + a248*p[65];
    L[65] = p[9] + a113*a191 + a130*a188 + a189*a80 + a190*a58 + a192*a36 + a199*a98 + a202*p[54] + a203*p[66] + a204*p[78] + a262*p[32] + a262*p[29] + a263*p[31] + a263*p[29] + a264*p[19] + a264*p[17] + a265*p[44] + a265*p[41] + a266*p[18] + a266*p[16] + a267*p[43] + a267*p[41] + a268*p[20] + a268*p[17] + a269*p[30] + a269*p[28] + a270*p[42] + a270*p[40];
    L[66] = -p[2] + a113*a225 + a130*a212 + a209*a98 + a215*a58 + a217*a36 + a220*p[78] + a223*p[66] + a227*p[75] + a230*p[54];
    L[67] = p[1] + a113*a232 + a130*a233 + a231*a98 + a234*a58 + a235*p[78] + a236*p[66] + a237*p[54] + a238*a80 + a239*a36;
    L[68] = a113*a241 + a130*a242 + a240*a98 + a243*a58 + a244*p[75] + a245*p[51] + a246*p[78] + a247*p[54] + a248*p[66];
    L[69] = p[0] + a271*(a66*a66) + a271*(p[61]*p[61]) + a272*(a44*a44) + a272*(p[49]*p[49]) + a273*(a88*a88) + a273*(p[73]*p[73]) + a31*(p[52]*p[52]) + a53*(p[64]*p[64]) + a75*(p[76]*p[76]);
    L[70] = a274*a67 + a275*a82 + a276*a38 + a277*p[77] + a278*a60 + a279*p[65] + a280*a88 + a281*p[52] + a132*a30*a45;
    L[71] = a132*a282 + a274*a68 + a277*p[78] + a279*p[66] + a30*a36*p[49] + a31*p[52]*p[54] + a52*a60*p[63] + a74*a82*p[75] + a74*a88*a98;
    L[72] = p[0] + a271*(a67*a67) + a271*(p[62]*p[62]) + a272*(a45*a45) + a272*(p[50]*p[50]) + a273*(a89*a89) + a273*(p[74]*p[74]) + a31*(p[53]*p[53]) + a53*(p[65]*p[65]) + a75*(p[77]*p[77]);
    L[73] = a131*a282 + a275*a80 + a276*a36 + a278*a58 + a280*a90 + a281*p[54] + a114*a52*a68 + a53*p[65]*p[66] + a75*p[77]*p[78];
    L[74] = p[0] + a271*(a68*a68) + a271*(p[63]*p[63]) + a272*(a46*a46) + a272*(p[51]*p[51]) + a273*(a90*a90) + a273*(p[75]*p[75]) + a31*(p[54]*p[54]) + a53*(p[66]*p[66]) + a75*(p[78]*p[78]);
}

/* 1 if pd carries this file's ABI hash (written by its smallsat_mw_prepare) */
static int smallsat_mw_abi_ok_(const double *restrict pd)
{
    return pd[SMALLSAT_MW_NPD - 2] == (double)SMALLSAT_MW_ABI_HASH_HI && pd[SMALLSAT_MW_NPD - 1] == (double)SMALLSAT_MW_ABI_HASH_LO;
}

int smallsat_mw_prepare(const double *restrict p, double *restrict pd)
{
    int i, rc;
    if (!smallsat_mw_finite_(p, SMALLSAT_MW_NP)) {
        for (i = 0; i < SMALLSAT_MW_NPD - 2; ++i) pd[i] = NAN;
        rc = 1;
    } else {
        rc = smallsat_mw_prepare_(p, pd);
        if (rc)     /* the prepared functions then return 2 as well */
            for (i = 0; i < SMALLSAT_MW_NPD - 2; ++i) pd[i] = 0.0;   /* 1/d = 0: not > 0 */
    }
    /* the ABI hash, always: a failed prepare's pd still gives its own code, not SMALLSAT_MW_ERR_ABI */
    pd[SMALLSAT_MW_NPD - 2] = (double)SMALLSAT_MW_ABI_HASH_HI;
    pd[SMALLSAT_MW_NPD - 1] = (double)SMALLSAT_MW_ABI_HASH_LO;
    return rc;
}

int smallsat_mw_rhs_prepared(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict work)
{
    int rc;
    (void)work;
    if (!smallsat_mw_abi_ok_(pd)) return SMALLSAT_MW_ERR_ABI;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU)) return 1;
    rc = smallsat_mw_check_pd_(pd, SMALLSAT_MW_PD_NONE_, SMALLSAT_MW_NPD);
    if (rc) return rc;
    rc = smallsat_mw_rhs_core_(x, u, pd, xdot, 1);
    if (rc == 0) return 0;
    if (!smallsat_mw_finite_(pd, SMALLSAT_MW_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_mw_rhs does */
    return rc == 3 ? smallsat_mw_rhs_core_(x, u, pd, xdot, 0) : rc;
}

int smallsat_mw_velocities_prepared(const double *restrict x, const double *restrict pd, double *restrict vbar, double *restrict work)
{
    int rc;
    (void)work;
    if (!smallsat_mw_abi_ok_(pd)) return SMALLSAT_MW_ERR_ABI;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX)) return 1;
    rc = smallsat_mw_check_pd_(pd, SMALLSAT_MW_PD_RHS_, SMALLSAT_MW_PD_VEL_);
    if (rc) return rc;
    rc = smallsat_mw_vbar_core_(x, pd, vbar, 1);
    if (rc == 0) return 0;
    if (!smallsat_mw_finite_(pd, SMALLSAT_MW_NPD)) return 1;
    return rc == 3 ? smallsat_mw_vbar_core_(x, pd, vbar, 0) : rc;
}

int smallsat_mw_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    (void)work;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    return smallsat_mw_rhs_direct_(x, u, p, xdot);
}

int smallsat_mw_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    const double *L = work;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    smallsat_mw_phi_blocks_(x, p, work);
    /* finite x and p, a non-finite entry (overflow): an error, not a matrix of NaN/Inf */
    if (!smallsat_mw_finite_(L, SMALLSAT_MW_NSLOT_)) return SMALLSAT_MW_ERR_NONFINITE_RESULT;
    for (i = 0; i < SMALLSAT_MW_NV * SMALLSAT_MW_NV; ++i) Phi[i] = 0.0;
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

int smallsat_mw_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_prepare_(p, work)) return 2;
    return smallsat_mw_vbar_core_(x, work, vbar, 0);
}

/* stages 1 and 2 for energy, power, outputs: pd = work, vbar = work + SMALLSAT_MW_NWORK0_ */
static int smallsat_mw_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    if (smallsat_mw_prepare_(p, work)) return 2;
    return smallsat_mw_vbar_core_(x, work, work + SMALLSAT_MW_NWORK0_, 0);
}

int smallsat_mw_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NWORK0_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    const double t0 = p[68]*p[67];
    const double t1 = 1.0*t0;
    const double t2 = 1.0/p[68];
    const double t3 = t2*p[63];
    const double t4 = t2*p[62];
    const double t5 = t2*p[61];
    const double t6 = t3*vb[2] + t4*vb[1] + t5*vb[0];
    const double t7 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t8 = t6*t7;
    const double t9 = 0.78299175603962579*t0;
    const double t10 = t9*vb[11];
    const double t11 = 0.43393589511071928*t0;
    const double t12 = t11*vb[12];
    const double t13 = t2*(p[64]*p[62] - p[65]*p[61]);
    const double t14 = t2*(p[66]*p[61] - p[64]*p[63]);
    const double t15 = t2*(p[65]*p[63] - p[66]*p[62]);
    const double t16 = t13*vb[5] + t14*vb[4] + t15*vb[3];
    const double t17 = t1*t16;
    const double t18 = t3*p[60] + t4*p[59] + t5*p[58];
    const double t19 = t1*t18;
    const double t20 = p[67]*(p[68]*p[68]);
    const double t21 = 0.5*t20;
    const double t22 = t19 + t21;
    const double t23 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t24 = t13*vb[2] + t14*vb[1] + t15*vb[0];
    const double t25 = t3*vb[5] + t4*vb[4] + t5*vb[3];
    const double t26 = t1*t25;
    const double t27 = t11*x[18];
    const double t28 = t9*x[17];
    const double t29 = t13*p[60] + t14*p[59] + t15*p[58];
    const double t30 = t1*t29;
    const double t31 = 0.090766786886386966*t20;
    const double t32 = 0.56882574370991079*t20;
    const double t33 = -t18*t27 - t18*t28 - t18*t30 - t21*t29 - t31*x[18] - t32*x[17];
    const double t34 = -t27*t7 - t28*t7 - t30*t7;
    const double t35 = t1*(t7*t7);
    const double t36 = (p[68]*p[68]*p[68]);
    const double t37 = t1*(t18*t18) + 1.0*t18*t20 + 0.33333333333333331*t36*p[67];
    const double t38 = -t19 - t21;
    const double t39 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t40 = t0*t29;
    const double t41 = (x[18]*x[18]);
    const double t42 = (x[17]*x[17]);
    const double t43 = t1*t41 + t1*t42 + t1*(t29*t29) + 0.86787179022143857*t40*x[18] + 1.5659835120792516*t40*x[17];
    const double t44 = t27 + t28 + t30;
    const double t45 = -t19*t7 - t21*t7;
    const double t46 = p[76]*p[74] - p[77]*p[73];
    const double t47 = 1.0/p[80];
    const double t48 = t47*vb[5];
    const double t49 = t47*(p[78]*p[73] - p[76]*p[75]);
    const double t50 = p[77]*p[75] - p[78]*p[74];
    const double t51 = t47*t50;
    const double t52 = t46*t48 + t49*vb[4] + t51*vb[3];
    const double t53 = p[80]*p[79];
    const double t54 = 1.0*t53;
    const double t55 = t47*p[75];
    const double t56 = t47*p[74];
    const double t57 = t47*vb[0];
    const double t58 = t55*vb[2] + t56*vb[1] + t57*p[73];
    const double t59 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t60 = t58*t59;
    const double t61 = 0.43393589511071928*t53;
    const double t62 = t61*vb[14];
    const double t63 = 0.78299175603962579*t53;
    const double t64 = t63*vb[13];
    const double t65 = t52*t54;
    const double t66 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t67 = t47*p[73];
    const double t68 = t55*p[72] + t56*p[71] + t67*p[70];
    const double t69 = t54*t68;
    const double t70 = p[79]*(p[80]*p[80]);
    const double t71 = 0.5*t70;
    const double t72 = t69 + t71;
    const double t73 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t74 = 1.0/p[56];
    const double t75 = t74*(p[54]*p[49] - p[52]*p[51]);
    const double t76 = t74*(p[52]*p[50] - p[53]*p[49]);
    const double t77 = t74*(p[53]*p[51] - p[54]*p[50]);
    const double t78 = t75*vb[4] + t76*vb[5] + t77*vb[3];
    const double t79 = p[56]*p[55];
    const double t80 = 1.0*t79;
    const double t81 = t78*t80;
    const double t82 = t75*vb[1] + t76*vb[2] + t77*vb[0];
    const double t83 = t74*p[51];
    const double t84 = t74*p[50];
    const double t85 = t74*p[49];
    const double t86 = t83*p[48] + t84*p[47] + t85*p[46];
    const double t87 = 0.78299175603962579*t79;
    const double t88 = t87*x[15];
    const double t89 = 0.43393589511071928*t79;
    const double t90 = t86*t89;
    const double t91 = p[55]*(p[56]*p[56]);
    const double t92 = 0.090766786886386966*t91;
    const double t93 = t75*p[47] + t76*p[48] + t77*p[46];
    const double t94 = t80*t86;
    const double t95 = 0.56882574370991079*t91;
    const double t96 = 0.5*t91;
    const double t97 = -t86*t88 - t90*x[16] - t92*x[16] - t93*t94 - t93*t96 - t95*x[15];
    const double t98 = t83*vb[2] + t84*vb[1] + t85*vb[0];
    const double t99 = t80*(t73*t73);
    const double t100 = t79*t93;
    const double t101 = (x[16]*x[16]);
    const double t102 = (x[15]*x[15]);
    const double t103 = t101*t80 + t102*t80 + t80*(t93*t93) + 0.86787179022143857*t100*x[16] + 1.5659835120792516*t100*x[15];
    const double t104 = t89*vb[10];
    const double t105 = t89*x[16];
    const double t106 = t80*t93;
    const double t107 = t105 + t106 + t88;
    const double t108 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t109 = t87*vb[9];
    const double t110 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t111 = -t73*t94 - t73*t96;
    const double t112 = t46*t47;
    const double t113 = t112*vb[2] + t49*vb[1] + t50*t57;
    const double t114 = t48*p[75] + t56*vb[4] + t67*vb[3];
    const double t115 = t114*t54;
    const double t116 = t61*x[20];
    const double t117 = t63*x[19];
    const double t118 = t112*p[72] + t49*p[71] + t51*p[70];
    const double t119 = t118*t54;
    const double t120 = -t116 - t117 - t119;
    const double t121 = -t27 - t28 - t30;
    const double t122 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t123 = t116 + t117 + t119;
    const double t124 = -t69 - t71;
    const double t125 = -t116*t59 - t117*t59 - t119*t59;
    const double t126 = (p[80]*p[80]*p[80]);
    const double t127 = t54*(t68*t68) + 1.0*t68*t70 + 0.33333333333333331*t126*p[79];
    const double t128 = t118*t53;
    const double t129 = (x[20]*x[20]);
    const double t130 = (x[19]*x[19]);
    const double t131 = t129*t54 + t130*t54 + t54*(t118*t118) + 0.86787179022143857*t128*x[20] + 1.5659835120792516*t128*x[19];
    const double t132 = -t59*t69 - t59*t71;
    const double t133 = t61*t68;
    const double t134 = 0.090766786886386966*t70;
    const double t135 = t133 + t134;
    const double t136 = 0.56882574370991079*t70;
    const double t137 = t136 + t63*t68;
    const double t138 = p[26]*p[22] - p[25]*p[23];
    const double t139 = cos(p[33]);
    const double t140 = sin(p[33]);
    const double t141 = p[25]*p[24] - p[27]*p[22];
    const double t142 = p[27]*p[23] - p[26]*p[24];
    const double t143 = (1.0/2.0)*((vb[0]*(t139*t142 + t140*p[22]) + vb[1]*(t139*t141 + t140*p[23]) + vb[2]*(t138*t139 + t140*p[24]))*(vb[0]*(t139*t142 + t140*p[22]) + vb[1]*(t139*t141 + t140*p[23]) + vb[2]*(t138*t139 + t140*p[24])));
    const double t144 = p[38]*p[34] - p[37]*p[35];
    const double t145 = sin(p[45]);
    const double t146 = cos(p[45]);
    const double t147 = p[37]*p[36] - p[39]*p[34];
    const double t148 = p[39]*p[35] - p[38]*p[36];
    const double t149 = vb[0]*(t146*p[34] - t145*t148) + vb[1]*(t146*p[35] - t145*t147) + vb[2]*(t146*p[36] - t144*t145);
    const double t150 = t73*t80;
    const double t151 = t94 + t96;
    const double t152 = p[14]*p[10] - p[13]*p[11];
    const double t153 = sin(p[21]);
    const double t154 = cos(p[21]);
    const double t155 = p[13]*p[12] - p[15]*p[10];
    const double t156 = p[15]*p[11] - p[14]*p[12];
    const double t157 = vb[0]*(t154*p[10] - t153*t156) + vb[1]*(t154*p[11] - t153*t155) + vb[2]*(t154*p[12] - t152*t153);
    const double t158 = vb[0]*(t139*p[22] - t140*t142) + vb[1]*(t139*p[23] - t140*t141) + vb[2]*(t139*p[24] - t138*t140);
    const double t159 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t160 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t161 = (p[56]*p[56]*p[56]);
    const double t162 = t80*(t86*t86) + 1.0*t86*t91 + 0.33333333333333331*t161*p[55];
    const double t163 = t83*vb[5] + t84*vb[4] + t85*vb[3];
    const double t164 = t163*t80;
    const double t165 = -t105*t73 - t106*t73 - t73*t88;
    const double t166 = -t94 - t96;
    const double t167 = t31 + t11*t18;
    const double t168 = (1.0/2.0)*((vb[0]*(t145*p[34] + t146*t148) + vb[1]*(t145*p[35] + t146*t147) + vb[2]*(t144*t146 + t145*p[36]))*(vb[0]*(t145*p[34] + t146*t148) + vb[1]*(t145*p[35] + t146*t147) + vb[2]*(t144*t146 + t145*p[36])));
    const double t169 = -t117*t68 - t118*t69 - t118*t71 - t133*x[20] - t134*x[20] - t136*x[19];
    const double t170 = t54*(t59*t59);
    const double t171 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t172 = (1.0/2.0)*((vb[0]*(t153*p[10] + t154*t156) + vb[1]*(t153*p[11] + t154*t155) + vb[2]*(t152*t154 + t153*p[12]))*(vb[0]*(t153*p[10] + t154*t156) + vb[1]*(t153*p[11] + t154*t155) + vb[2]*(t152*t154 + t153*p[12])));
    const double t173 = t90 + t92;
    const double t174 = -t105 - t106 - t88;
    const double t175 = t95 + t86*t87;
    const double t176 = t73*t98;
    const double t177 = t32 + t18*t9;
    TV[0] = t143*p[32] + t143*p[29] + t159*p[19] + t159*p[17] + t160*p[43] + t160*p[41] + t168*p[44] + t168*p[41] + t171*p[31] + t171*p[29] + t172*p[20] + t172*p[17] + (1.0/2.0)*t108*(t107*t98 + t108*t80 + t166*t82) + (1.0/2.0)*t110*(t110*(t103 + t162) + t111*t98 + t151*t78 + t163*t174 + t165*t82 + t173*vb[10] + t175*vb[9]) + (1.0/2.0)*t113*(t113*(t127 + t170) + t115*t59 + t122*t124 + t125*t66 + t169*t58) + (1.0/2.0)*t114*(t115 + t120*t66 + t113*t54*t59) + (1.0/2.0)*t122*(t113*t124 + t122*t54 + t123*t58) + (1.0/2.0)*t16*(t10 + t12 + t17 + t22*t23 - t1*t8) + (1.0/2.0)*t163*(t164 + t110*t174 + t150*t82) + (1.0/2.0)*t23*(t121*t25 + t16*t22 + t167*vb[12] + t177*vb[11] + t23*(t37 + t43) + t24*t34 + t45*t6) + (1.0/2.0)*t24*(t23*t34 + t24*(t35 + t37) + t26*t7 + t33*t6 + t38*t39) + (1.0/2.0)*t25*(t26 + t121*t23 + t1*t24*t7) + (1.0/2.0)*t39*(t1*t39 + t24*t38 + t44*t6) + (1.0/2.0)*t52*(t62 + t64 + t65 + t66*t72 - t54*t60) + (1.0/2.0)*t58*(t113*t169 + t122*t123 + t132*t66 + t58*(t131 + t170) - t59*t62 - t59*t64 - t59*t65) + (1.0/2.0)*t6*(t23*t45 + t24*t33 + t39*t44 + t6*(t35 + t43) - t10*t7 - t12*t7 - t17*t7) + (1.0/2.0)*t66*(t113*t125 + t114*t120 + t132*t58 + t135*vb[14] + t137*vb[13] + t52*t72 + t66*(t127 + t131)) + (1.0/2.0)*t78*(t104 + t109 + t81 + t110*t151 - t150*t98) + (1.0/2.0)*t82*(t108*t166 + t110*t165 + t164*t73 + t82*(t162 + t99) + t97*t98) + (1.0/2.0)*t98*(t107*t108 + t110*t111 + t82*t97 + t98*(t103 + t99) - t104*t73 - t109*t73 - t73*t81) + (1.0/2.0)*p[18]*(t157*t157) + (1.0/2.0)*p[30]*(t158*t158) + (1.0/2.0)*p[42]*(t149*t149) + (1.0/2.0)*p[16]*((t157 + vb[6])*(t157 + vb[6])) + (1.0/2.0)*p[28]*((t158 + vb[7])*(t158 + vb[7])) + (1.0/2.0)*p[40]*((t149 + vb[8])*(t149 + vb[8])) + (1.0/2.0)*vb[9]*(t110*t175 + t78*t87 + t80*vb[9] - t176*t87) + (1.0/2.0)*vb[10]*(t110*t173 + t78*t89 + t80*vb[10] - t176*t89) + (1.0/2.0)*vb[11]*(t1*vb[11] + t16*t9 + t177*t23 - t8*t9) + (1.0/2.0)*vb[12]*(t1*vb[12] + t11*t16 + t167*t23 - t11*t8) + (1.0/2.0)*vb[13]*(t137*t66 + t52*t63 + t54*vb[13] - t60*t63) + (1.0/2.0)*vb[14]*(t135*t66 + t52*t61 + t54*vb[14] - t60*t61) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]);
    TV[1] = (1.0/2.0)*(p[57]*(12.362363368326191*t102 + 485.51881851337106*t101)/t161 + p[69]*(12.362363368326191*t42 + 485.51881851337106*t41)/t36 + p[81]*(12.362363368326191*t130 + 485.51881851337106*t129)/t126);
    return 0;
}

int smallsat_mw_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NWORK0_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    P[0] = u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2] + u[6]*vb[6] + u[7]*vb[7] + u[8]*vb[8];
    return 0;
}

int smallsat_mw_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NWORK0_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    const double t0 = p[39]*p[35] - p[38]*p[36];
    const double t1 = sin(p[45]);
    const double t2 = cos(p[45]);
    const double t3 = t2*p[34] - t0*t1;
    const double t4 = p[38]*p[34] - p[37]*p[35];
    const double t5 = t2*p[36] - t1*t4;
    const double t6 = p[37]*p[36] - p[39]*p[34];
    const double t7 = t2*p[35] - t1*t6;
    const double t8 = t3*vb[0] + t5*vb[2] + t7*vb[1];
    const double t9 = t8 + vb[8];
    const double t10 = t9*p[40];
    const double t11 = p[27]*p[23] - p[26]*p[24];
    const double t12 = sin(p[33]);
    const double t13 = cos(p[33]);
    const double t14 = t13*p[22] - t11*t12;
    const double t15 = p[26]*p[22] - p[25]*p[23];
    const double t16 = t13*p[24] - t12*t15;
    const double t17 = p[25]*p[24] - p[27]*p[22];
    const double t18 = t13*p[23] - t12*t17;
    const double t19 = t14*vb[0] + t16*vb[2] + t18*vb[1];
    const double t20 = t19 + vb[7];
    const double t21 = t20*p[28];
    const double t22 = p[15]*p[11] - p[14]*p[12];
    const double t23 = sin(p[21]);
    const double t24 = cos(p[21]);
    const double t25 = t24*p[10] - t22*t23;
    const double t26 = p[14]*p[10] - p[13]*p[11];
    const double t27 = t24*p[12] - t23*t26;
    const double t28 = p[13]*p[12] - p[15]*p[10];
    const double t29 = t24*p[11] - t23*t28;
    const double t30 = t25*vb[0] + t27*vb[2] + t29*vb[1];
    const double t31 = t30 + vb[6];
    const double t32 = t31*p[16];
    const double t33 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t34 = p[76]*p[74] - p[77]*p[73];
    const double t35 = 1.0/p[80];
    const double t36 = t35*p[72];
    const double t37 = p[78]*p[73] - p[76]*p[75];
    const double t38 = t35*t37;
    const double t39 = p[77]*p[75] - p[78]*p[74];
    const double t40 = t35*t39;
    const double t41 = t34*t36 + t38*p[71] + t40*p[70];
    const double t42 = p[80]*p[79];
    const double t43 = 1.0*t42;
    const double t44 = t41*t43;
    const double t45 = t33*t44;
    const double t46 = t43*(t33*t33);
    const double t47 = t35*p[74];
    const double t48 = t35*p[73];
    const double t49 = t36*p[75] + t47*p[71] + t48*p[70];
    const double t50 = p[79]*(p[80]*p[80]);
    const double t51 = (p[80]*p[80]*p[80]);
    const double t52 = t43*(t49*t49) + 1.0*t49*t50 + 0.33333333333333331*t51*p[79];
    const double t53 = t46 + t52;
    const double t54 = 0.5*t50;
    const double t55 = -t41*t54 - t44*t49;
    const double t56 = t40*t53 + t48*t55 - t45*p[76];
    const double t57 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t58 = p[52]*p[50] - p[53]*p[49];
    const double t59 = 1.0/p[56];
    const double t60 = t58*t59;
    const double t61 = p[54]*p[49] - p[52]*p[51];
    const double t62 = t59*t61;
    const double t63 = p[53]*p[51] - p[54]*p[50];
    const double t64 = t59*t63;
    const double t65 = t60*p[48] + t62*p[47] + t64*p[46];
    const double t66 = p[56]*p[55];
    const double t67 = 1.0*t66;
    const double t68 = t65*t67;
    const double t69 = t57*t68;
    const double t70 = t67*(t57*t57);
    const double t71 = p[55]*(p[56]*p[56]);
    const double t72 = t59*p[50];
    const double t73 = t59*p[51];
    const double t74 = t59*p[49];
    const double t75 = t72*p[47] + t73*p[48] + t74*p[46];
    const double t76 = 1.0*t75;
    const double t77 = (p[56]*p[56]*p[56]);
    const double t78 = t67*(t75*t75) + t71*t76 + 0.33333333333333331*t77*p[55];
    const double t79 = t70 + t78;
    const double t80 = t66*t76;
    const double t81 = 0.5*t71;
    const double t82 = -t65*t80 - t65*t81;
    const double t83 = t64*t79 + t74*t82 - t69*p[52];
    const double t84 = t43*(t41*t41);
    const double t85 = t46 + t84;
    const double t86 = t43*t49;
    const double t87 = -t33*t54 - t33*t86;
    const double t88 = t40*t55 + t48*t85 + t87*p[76];
    const double t89 = 1.0/p[68];
    const double t90 = t89*p[63];
    const double t91 = t89*p[62];
    const double t92 = t89*p[61];
    const double t93 = t90*p[60] + t91*p[59] + t92*p[58];
    const double t94 = p[64]*p[62] - p[65]*p[61];
    const double t95 = t89*t94;
    const double t96 = p[66]*p[61] - p[64]*p[63];
    const double t97 = t89*t96;
    const double t98 = p[65]*p[63] - p[66]*p[62];
    const double t99 = t89*t98;
    const double t100 = t95*p[60] + t97*p[59] + t99*p[58];
    const double t101 = p[68]*p[67];
    const double t102 = 1.0*t101;
    const double t103 = t100*t102;
    const double t104 = p[67]*(p[68]*p[68]);
    const double t105 = 0.5*t104;
    const double t106 = -t100*t105 - t103*t93;
    const double t107 = t102*(t100*t100);
    const double t108 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t109 = t102*(t108*t108);
    const double t110 = t107 + t109;
    const double t111 = t102*t93;
    const double t112 = -t105*t108 - t108*t111;
    const double t113 = t106*t99 + t110*t92 + t112*p[64];
    const double t114 = t67*(t65*t65);
    const double t115 = t114 + t70;
    const double t116 = -t57*t80 - t57*t81;
    const double t117 = t115*t74 + t116*p[52] + t64*t82;
    const double t118 = t103*t108;
    const double t119 = (p[68]*p[68]*p[68]);
    const double t120 = t102*(t93*t93) + 1.0*t104*t93 + 0.33333333333333331*t119*p[67];
    const double t121 = t109 + t120;
    const double t122 = t89*(t106*t92 + t121*t99 - t118*p[64]);
    const double t123 = 1.0*t33*t41*p[79];
    const double t124 = t52 + t84;
    const double t125 = t124*p[76] + t48*t87 - t123*t39;
    const double t126 = t0*t2 + t1*p[34];
    const double t127 = (t126*t126);
    const double t128 = (p[37]*p[37]);
    const double t129 = 1.0*t57*t65*p[55];
    const double t130 = t114 + t78;
    const double t131 = t116*t74 + t130*p[52] - t129*t63;
    const double t132 = (p[25]*p[25]);
    const double t133 = (p[13]*p[13]);
    const double t134 = t22*t24 + t23*p[10];
    const double t135 = (t134*t134);
    const double t136 = t11*t13 + t12*p[22];
    const double t137 = (t136*t136);
    const double t138 = 1.0*t100*t108*p[67];
    const double t139 = t107 + t120;
    const double t140 = t112*t92 + t139*p[64] - t138*t98;
    const double t141 = p[41]*p[38];
    const double t142 = t12*p[23] + t13*t17;
    const double t143 = t142*p[29];
    const double t144 = t23*p[11] + t24*t28;
    const double t145 = t134*t144;
    const double t146 = p[13]*p[14];
    const double t147 = t7*p[42];
    const double t148 = t1*p[35] + t2*t6;
    const double t149 = t126*t148;
    const double t150 = p[25]*p[26];
    const double t151 = p[43]*p[38];
    const double t152 = t25*p[18];
    const double t153 = t18*p[30];
    const double t154 = t142*p[32];
    const double t155 = t35*p[75];
    const double t156 = p[37]*p[39];
    const double t157 = t12*p[24] + t13*t15;
    const double t158 = t136*t157;
    const double t159 = p[25]*p[27];
    const double t160 = t23*p[12] + t24*t26;
    const double t161 = t134*t160;
    const double t162 = p[17]*p[15];
    const double t163 = p[19]*p[15];
    const double t164 = t1*p[36] + t2*t4;
    const double t165 = t126*t164;
    const double t166 = t34*t35;
    const double t167 = t38*t53 + t47*t55 - t45*p[77];
    const double t168 = t106*t91 + t121*t97 - t118*p[65];
    const double t169 = t62*t79 + t72*t82 - t69*p[53];
    const double t170 = t38*t55 + t47*t85 + t87*p[77];
    const double t171 = t59*(t115*t72 + t116*p[53] + t62*t82);
    const double t172 = t112*t91 + t139*p[65] - t138*t96;
    const double t173 = t116*t72 + t130*p[53] - t129*t61;
    const double t174 = (p[14]*p[14]);
    const double t175 = (t142*t142);
    const double t176 = (t148*t148);
    const double t177 = (t144*t144);
    const double t178 = (p[26]*p[26]);
    const double t179 = t106*t97 + t110*t91 + t112*p[65];
    const double t180 = (p[38]*p[38]);
    const double t181 = t124*p[77] + t47*t87 - t123*t37;
    const double t182 = p[26]*p[27];
    const double t183 = t148*t164;
    const double t184 = t144*t160;
    const double t185 = (t164*t164);
    const double t186 = (p[39]*p[39]);
    const double t187 = (p[15]*p[15]);
    const double t188 = (t157*t157);
    const double t189 = (p[27]*p[27]);
    const double t190 = (t160*t160);
    const double t191 = (x[15]*x[15]);
    const double t192 = (x[16]*x[16]);
    const double t193 = (1.0/2.0)*p[57]*(12.362363368326191*t191 + 485.51881851337106*t192)/t77;
    const double t194 = (x[17]*x[17]);
    const double t195 = (x[18]*x[18]);
    const double t196 = (1.0/2.0)*p[69]*(12.362363368326191*t194 + 485.51881851337106*t195)/t119;
    const double t197 = (x[19]*x[19]);
    const double t198 = (x[20]*x[20]);
    const double t199 = (1.0/2.0)*p[81]*(12.362363368326191*t197 + 485.51881851337106*t198)/t51;
    const double t200 = t166*vb[2] + t38*vb[1] + t40*vb[0];
    const double t201 = 0.78299175603962579*t42;
    const double t202 = t201*x[19];
    const double t203 = 0.090766786886386966*t50;
    const double t204 = 0.56882574370991079*t50;
    const double t205 = 0.43393589511071928*t42;
    const double t206 = t205*t49;
    const double t207 = t55 - t202*t49 - t203*x[20] - t204*x[19] - t206*x[20];
    const double t208 = t155*vb[2] + t47*vb[1] + t48*vb[0];
    const double t209 = t155*vb[5] + t47*vb[4] + t48*vb[3];
    const double t210 = t209*t43;
    const double t211 = t205*x[20];
    const double t212 = -t45 - t202*t33 - t211*t33;
    const double t213 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t214 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t215 = -t54 - t86;
    const double t216 = 0.78299175603962579*t101;
    const double t217 = t216*vb[11];
    const double t218 = 0.43393589511071928*t101;
    const double t219 = t218*vb[12];
    const double t220 = t95*vb[5] + t97*vb[4] + t99*vb[3];
    const double t221 = t102*t220;
    const double t222 = t218*x[18];
    const double t223 = t216*x[17];
    const double t224 = 0.090766786886386966*t104;
    const double t225 = 0.56882574370991079*t104;
    const double t226 = t106 - t222*t93 - t223*t93 - t224*x[18] - t225*x[17];
    const double t227 = t95*vb[2] + t97*vb[1] + t99*vb[0];
    const double t228 = t90*vb[2] + t91*vb[1] + t92*vb[0];
    const double t229 = t100*t101;
    const double t230 = t102*t194 + t102*t195 + 0.86787179022143857*t229*x[18] + 1.5659835120792516*t229*x[17];
    const double t231 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t232 = t103 + t222 + t223;
    const double t233 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t234 = t102*t108;
    const double t235 = t105 + t111;
    const double t236 = -t202 - t211 - t44;
    const double t237 = t90*vb[5] + t91*vb[4] + t92*vb[3];
    const double t238 = t102*t237;
    const double t239 = -t103 - t222 - t223;
    const double t240 = t201*vb[13];
    const double t241 = t166*vb[5] + t38*vb[4] + t40*vb[3];
    const double t242 = t241*t43;
    const double t243 = t41*t42;
    const double t244 = t197*t43 + t198*t43 + 0.86787179022143857*t243*x[20] + 1.5659835120792516*t243*x[19];
    const double t245 = t205*vb[14];
    const double t246 = t202 + t211 + t44;
    const double t247 = t72*vb[4] + t73*vb[5] + t74*vb[3];
    const double t248 = t59*vb[1];
    const double t249 = t248*t61 + t60*vb[2] + t64*vb[0];
    const double t250 = t57*t67;
    const double t251 = t247*t67;
    const double t252 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t253 = 0.43393589511071928*t66;
    const double t254 = t253*x[16];
    const double t255 = 0.78299175603962579*t66;
    const double t256 = t255*x[15];
    const double t257 = -t254 - t256 - t68;
    const double t258 = t54 + t86;
    const double t259 = t203 + t206;
    const double t260 = t204 + t201*t49;
    const double t261 = -t105 - t111;
    const double t262 = t248*p[50] + t73*vb[2] + t74*vb[0];
    const double t263 = t253*t75;
    const double t264 = 0.090766786886386966*t71;
    const double t265 = 0.56882574370991079*t71;
    const double t266 = t82 - t256*t75 - t263*x[16] - t264*x[16] - t265*x[15];
    const double t267 = -t69 - t254*t57 - t256*t57;
    const double t268 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t269 = -t80 - t81;
    const double t270 = t224 + t218*t93;
    const double t271 = -t118 - t108*t222 - t108*t223;
    const double t272 = t225 + t216*t93;
    const double t273 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t274 = (1.0/2.0)*((t136*vb[0] + t142*vb[1] + t157*vb[2])*(t136*vb[0] + t142*vb[1] + t157*vb[2]));
    const double t275 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t276 = t262*t57;
    const double t277 = t60*vb[5] + t62*vb[4] + t64*vb[3];
    const double t278 = t263 + t264;
    const double t279 = t208*t33;
    const double t280 = (1.0/2.0)*((t126*vb[0] + t148*vb[1] + t164*vb[2])*(t126*vb[0] + t148*vb[1] + t164*vb[2]));
    const double t281 = t255*vb[9];
    const double t282 = t277*t67;
    const double t283 = t65*t66;
    const double t284 = t191*t67 + t192*t67 + 0.86787179022143857*t283*x[16] + 1.5659835120792516*t283*x[15];
    const double t285 = t253*vb[10];
    const double t286 = t254 + t256 + t68;
    const double t287 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t288 = (1.0/2.0)*((t134*vb[0] + t144*vb[1] + t160*vb[2])*(t134*vb[0] + t144*vb[1] + t160*vb[2]));
    const double t289 = t80 + t81;
    const double t290 = t265 + t255*t75;
    const double t291 = t108*t228;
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
    y[12] = t10*t3 + t14*t21 + t25*t32;
    y[13] = t10*t7 + t18*t21 + t29*t32;
    y[14] = t10*t5 + t16*t21 + t27*t32;
    y[15] = p[4] + t113*t92 + t117*t74 + t122*t98 + t125*p[76] + t127*p[44] + t127*p[41] + t128*p[43] + t128*p[41] + t131*p[52] + t132*p[31] + t132*p[29] + t133*p[19] + t133*p[17] + t135*p[20] + t135*p[17] + t137*p[32] + t137*p[29] + t140*p[64] + t40*t56 + t48*t88 + t64*t83 + p[18]*(t25*t25) + p[30]*(t14*t14) + p[42]*(t3*t3);
    y[16] = p[5] + t113*t91 + t117*t72 + t122*t96 + t125*p[77] + t131*p[53] + t136*t143 + t136*t154 + t14*t153 + t140*p[65] + t141*p[37] + t145*p[20] + t145*p[17] + t146*p[19] + t146*p[17] + t147*t3 + t149*p[44] + t149*p[41] + t150*p[31] + t150*p[29] + t151*p[37] + t152*t29 + t38*t56 + t47*t88 + t62*t83;
    y[17] = p[6] + t113*t90 + t117*t73 + t122*t94 + t125*p[78] + t131*p[54] + t140*p[66] + t152*t27 + t155*t88 + t156*p[43] + t156*p[41] + t158*p[32] + t158*p[29] + t159*p[31] + t159*p[29] + t161*p[20] + t161*p[17] + t162*p[13] + t163*p[13] + t165*p[44] + t165*p[41] + t166*t56 + t60*t83 + t14*t16*p[30] + t3*t5*p[42];
    y[18] = p[7] + t167*t38 + t168*t97 + t169*t62 + t170*t47 + t171*p[50] + t172*p[65] + t173*p[53] + t174*p[19] + t174*p[17] + t175*p[32] + t175*p[29] + t176*p[44] + t176*p[41] + t177*p[20] + t177*p[17] + t178*p[31] + t178*p[29] + t179*t91 + t180*p[43] + t180*p[41] + t181*p[77] + p[18]*(t29*t29) + p[30]*(t18*t18) + p[42]*(t7*t7);
    y[19] = p[8] + t141*p[39] + t143*t157 + t147*t5 + t151*p[39] + t153*t16 + t154*t157 + t155*t170 + t162*p[14] + t163*p[14] + t166*t167 + t168*t95 + t169*t60 + t171*p[51] + t172*p[66] + t173*p[54] + t179*t90 + t181*p[78] + t182*p[31] + t182*p[29] + t183*p[44] + t183*p[41] + t184*p[20] + t184*p[17] + t27*t29*p[18];
    y[20] = p[9] + t155*(t155*t85 + t166*t55 + t87*p[78]) + t166*(t155*t55 + t166*t53 - t45*p[78]) + t185*p[44] + t185*p[41] + t186*p[43] + t186*p[41] + t187*p[19] + t187*p[17] + t188*p[32] + t188*p[29] + t189*p[31] + t189*p[29] + t190*p[20] + t190*p[17] + t60*(t60*t79 + t73*t82 - t69*p[54]) + t73*(t115*t73 + t116*p[54] + t60*t82) + t90*(t106*t95 + t110*t90 + t112*p[66]) + t95*(t106*t90 + t121*t95 - t118*p[66]) + p[18]*(t27*t27) + p[30]*(t16*t16) + p[42]*(t5*t5) + p[54]*(t116*t73 + t130*p[54] - t129*t58) + p[66]*(t112*t90 + t139*p[66] - t138*t94) + p[78]*(t124*p[78] + t155*t87 - t123*t34);
    y[21] = t193;
    y[22] = t196;
    y[23] = t199;
    y[24] = 2*(x[15] - x[16]);
    y[25] = 2*(x[17] - x[18]);
    y[26] = 2*(x[19] - x[20]);
    y[27] = t193 + t196 + t199 + t273*p[19] + t273*p[17] + t274*p[32] + t274*p[29] + t275*p[43] + t275*p[41] + t280*p[44] + t280*p[41] + t287*p[31] + t287*p[29] + t288*p[20] + t288*p[17] + (1.0/2.0)*t200*(t200*t53 + t207*t208 + t210*t33 + t212*t213 + t214*t215) + (1.0/2.0)*t208*(t200*t207 + t208*(t244 + t85) + t213*t87 + t214*t246 - t240*t33 - t242*t33 - t245*t33) + (1.0/2.0)*t209*(t210 + t213*t236 + t200*t33*t43) + (1.0/2.0)*t213*(t200*t212 + t208*t87 + t209*t236 + t213*(t124 + t244) + t241*t258 + t259*vb[14] + t260*vb[13]) + (1.0/2.0)*t214*(t200*t215 + t208*t246 + t214*t43) + (1.0/2.0)*t220*(t217 + t219 + t221 + t233*t235 - t228*t234) + (1.0/2.0)*t227*(t108*t238 + t121*t227 + t226*t228 + t231*t261 + t233*t271) + (1.0/2.0)*t228*(t112*t233 + t226*t227 + t228*(t110 + t230) + t231*t232 - t108*t217 - t108*t219 - t108*t221) + (1.0/2.0)*t231*(t102*t231 + t227*t261 + t228*t232) + (1.0/2.0)*t233*(t112*t228 + t220*t235 + t227*t271 + t233*(t139 + t230) + t237*t239 + t270*vb[12] + t272*vb[11]) + (1.0/2.0)*t237*(t238 + t227*t234 + t233*t239) + (1.0/2.0)*t241*(t240 + t242 + t245 + t213*t258 - t279*t43) + (1.0/2.0)*t247*(t251 + t249*t250 + t252*t257) + (1.0/2.0)*t249*(t249*t79 + t251*t57 + t252*t267 + t262*t266 + t268*t269) + (1.0/2.0)*t252*(t116*t262 + t247*t257 + t249*t267 + t252*(t130 + t284) + t277*t289 + t278*vb[10] + t290*vb[9]) + (1.0/2.0)*t262*(t116*t252 + t249*t266 + t262*(t115 + t284) + t268*t286 - t281*t57 - t282*t57 - t285*t57) + (1.0/2.0)*t268*(t249*t269 + t262*t286 + t268*t67) + (1.0/2.0)*t277*(t281 + t282 + t285 + t252*t289 - t250*t262) + (1.0/2.0)*p[18]*(t30*t30) + (1.0/2.0)*p[30]*(t19*t19) + (1.0/2.0)*p[42]*(t8*t8) + (1.0/2.0)*p[16]*(t31*t31) + (1.0/2.0)*p[28]*(t20*t20) + (1.0/2.0)*p[40]*(t9*t9) + (1.0/2.0)*vb[9]*(t252*t290 + t255*t277 + t67*vb[9] - t255*t276) + (1.0/2.0)*vb[10]*(t252*t278 + t253*t277 + t67*vb[10] - t253*t276) + (1.0/2.0)*vb[11]*(t102*vb[11] + t216*t220 + t233*t272 - t216*t291) + (1.0/2.0)*vb[12]*(t102*vb[12] + t218*t220 + t233*t270 - t218*t291) + (1.0/2.0)*vb[13]*(t201*t241 + t213*t260 + t43*vb[13] - t201*t279) + (1.0/2.0)*vb[14]*(t205*t241 + t213*t259 + t43*vb[14] - t205*t279) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] + p[3]*vb[3] - p[1]*vb[5]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]);
    return 0;
}


/* ------------------------------------------------------------------ C API completion
 * momenta, p0, initial state from velocities, the exact Jacobians and their patterns */

const int smallsat_mw_momentum_state[SMALLSAT_MW_NV] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14
};

/* 1 if the configuration entries of x (all but the momenta) are finite */
static int smallsat_mw_config_finite_(const double *restrict x)
{
    return (((((x[15]*0.0 + x[16]*0.0) + (x[17]*0.0 + x[18]*0.0)) + ((x[19]*0.0 + x[20]*0.0) + (x[21]*0.0 + x[22]*0.0))) + (x[23]*0.0 + x[24]*0.0))) == 0.0;
}

int smallsat_mw_p0(const double *restrict x, const double *restrict p, double *restrict p0, double *restrict work)
{
    (void)work;
    if (!smallsat_mw_config_finite_(x) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    {
        (void)x;
        (void)p;
        p0[0] = 0;
        p0[1] = 0;
        p0[2] = 0;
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

int smallsat_mw_momenta(const double *restrict x, const double *restrict vbar, const double *restrict p, double *restrict pbar, double *restrict work)
{
    const double *L = work;
    if (!smallsat_mw_config_finite_(x) || !smallsat_mw_finite_(vbar, SMALLSAT_MW_NV) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    smallsat_mw_phi_blocks_(x, p, work);
    if (!smallsat_mw_finite_(L, SMALLSAT_MW_NSLOT_)) return SMALLSAT_MW_ERR_NONFINITE_RESULT;
    {
        pbar[0] = 0;
        pbar[1] = 0;
        pbar[2] = 0;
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

int smallsat_mw_initial_state(const double *restrict x_config, const double *restrict vbar, const double *restrict p, double *restrict x, double *restrict work)
{
    /* work: [0, NSLOT) packed Phi, then pbar (NV), then a copy of x_config (NX) */
    double *pb = work + SMALLSAT_MW_NSLOT_, *xc = work + SMALLSAT_MW_NSLOT_ + SMALLSAT_MW_NV;
    int i, rc;
    for (i = 0; i < SMALLSAT_MW_NX; ++i) xc[i] = x_config[i];
    for (i = 0; i < SMALLSAT_MW_NV; ++i) xc[SMALLSAT_MW_MOMENTUM_STATE[i]] = 0.0;
    rc = smallsat_mw_momenta(xc, vbar, p, pb, work);
    if (rc) return rc;
    for (i = 0; i < SMALLSAT_MW_NX; ++i) x[i] = xc[i];
    for (i = 0; i < SMALLSAT_MW_NV; ++i) x[SMALLSAT_MW_MOMENTUM_STATE[i]] = pb[i];
    return 0;
}
