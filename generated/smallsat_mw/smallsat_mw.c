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

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_mw_prepare_(const double *restrict p, double *restrict pd)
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
    pd[168] = 2.0*a3;
    pd[189] = 0.3914958780198129*a3;
    pd[207] = 0.21696794755535965*a3;
    const double a4 = 1.0*a3;
    const double a5 = a4;
    if (!(a5 > 0.0) || !isfinite(a5)) return 2;
    const double a6 = a4;
    if (!(a6 > 0.0) || !isfinite(a6)) return 2;
    const double a7 = 1.0/a6;
    pd[160] = a7;
    const double a8 = 1.0/a5;
    pd[161] = a8;
    const double a9 = p[68]*p[67];
    pd[214] = 2.0*a9;
    pd[235] = 0.3914958780198129*a9;
    pd[253] = 0.21696794755535965*a9;
    const double a10 = 1.0*a9;
    const double a11 = a10;
    if (!(a11 > 0.0) || !isfinite(a11)) return 2;
    const double a12 = a10;
    if (!(a12 > 0.0) || !isfinite(a12)) return 2;
    const double a13 = 1.0/a12;
    pd[158] = a13;
    const double a14 = 1.0/a11;
    pd[159] = a14;
    const double a15 = p[80]*p[79];
    pd[260] = 2.0*a15;
    pd[281] = 0.3914958780198129*a15;
    pd[299] = 0.21696794755535965*a15;
    const double a16 = 1.0*a15;
    const double a17 = a16;
    if (!(a17 > 0.0) || !isfinite(a17)) return 2;
    const double a18 = a16;
    if (!(a18 > 0.0) || !isfinite(a18)) return 2;
    const double a19 = 1.0/a18;
    pd[156] = a19;
    const double a20 = 1.0/a17;
    pd[157] = a20;
    const double a21 = 1.0/a2;
    pd[300] = a21;
    const double a22 = 1.0/a1;
    pd[301] = a22;
    const double a23 = 1.0/a0;
    pd[302] = a23;
    const double a24 = 0.7829917560396258*p[55];
    const double a25 = a24*p[49];
    pd[173] = a25;
    const double a26 = a24*p[50];
    pd[174] = a26;
    const double a27 = a24*p[51];
    pd[175] = a27;
    const double a28 = p[52]*p[50];
    const double a29 = a24*a28 - 0.7829917560396258*p[53]*p[49]*p[55];
    pd[31] = -a29;
    pd[66] = a29;
    const double a30 = 0.4339358951107193*p[55];
    const double a31 = a28*a30 - 0.4339358951107193*p[53]*p[49]*p[55];
    pd[32] = -a31;
    pd[67] = a31;
    const double a32 = a30*p[49];
    pd[194] = a32;
    const double a33 = a30*p[50];
    pd[195] = a33;
    const double a34 = a30*p[51];
    pd[196] = a34;
    const double a35 = p[52]*p[51];
    const double a36 = a24*a35 - 0.7829917560396258*p[54]*p[49]*p[55];
    pd[38] = -a36;
    pd[91] = a36;
    const double a37 = a35*a30 - 0.4339358951107193*p[54]*p[49]*p[55];
    pd[39] = -a37;
    pd[92] = a37;
    const double a38 = p[53]*p[51];
    const double a39 = a24*a38 - 0.7829917560396258*p[54]*p[50]*p[55];
    pd[74] = -a39;
    pd[98] = a39;
    const double a40 = a38*a30 - 0.4339358951107193*p[54]*p[50]*p[55];
    pd[75] = -a40;
    pd[99] = a40;
    const double a41 = 1.0/p[56];
    const double a42 = a41*p[49];
    pd[179] = a42;
    const double a43 = a41*p[50];
    pd[180] = a43;
    const double a44 = a41*p[51];
    pd[181] = a44;
    const double a45 = 1.0*p[55];
    const double a46 = a45*a43*p[51] + a4*p[53]*p[54];
    pd[56] = a46;
    const double a47 = a45*a41;
    const double a48 = a47*(p[49]*p[49]) + a4*(p[52]*p[52]);
    pd[1] = a48;
    const double a49 = a47*(p[50]*p[50]) + a4*(p[53]*p[53]);
    pd[46] = a49;
    const double a50 = a47*(p[51]*p[51]) + a4*(p[54]*p[54]);
    pd[81] = a50;
    const double a51 = a38 - p[54]*p[50];
    const double a52 = a41*a51;
    pd[165] = a52;
    const double a53 = -a35 + p[54]*p[49];
    const double a54 = a41*a53;
    pd[166] = a54;
    const double a55 = a28 - p[53]*p[49];
    const double a56 = a41*a55;
    pd[167] = a56;
    const double a57 = 0.7829917560396258*a3;
    const double a58 = a57*p[52];
    pd[185] = a58;
    const double a59 = a57*p[53];
    pd[186] = a59;
    const double a60 = a57*p[54];
    pd[187] = a60;
    const double a61 = (p[56]*p[56]*p[56]);
    const double a62 = p[57]/a61;
    pd[188] = 12.362363368326191*a62;
    pd[206] = 485.51881851337106*a62;
    const double a63 = 0.4339358951107193*a3;
    const double a64 = a63*p[52];
    pd[203] = a64;
    const double a65 = a63*p[53];
    pd[204] = a65;
    const double a66 = a63*p[54];
    pd[205] = a66;
    const double a67 = 0.7829917560396258*p[67];
    const double a68 = a67*p[61];
    pd[219] = a68;
    const double a69 = a67*p[62];
    pd[220] = a69;
    const double a70 = a67*p[63];
    pd[221] = a70;
    const double a71 = p[64]*p[62];
    const double a72 = a67*a71 - 0.7829917560396258*p[65]*p[61]*p[67];
    pd[33] = -a72;
    pd[68] = a72;
    const double a73 = 0.4339358951107193*p[67];
    const double a74 = a71*a73 - 0.4339358951107193*p[65]*p[61]*p[67];
    pd[34] = -a74;
    pd[69] = a74;
    const double a75 = a73*p[61];
    pd[240] = a75;
    const double a76 = a73*p[62];
    pd[241] = a76;
    const double a77 = a73*p[63];
    pd[242] = a77;
    const double a78 = p[64]*p[63];
    const double a79 = a67*a78 - 0.7829917560396258*p[66]*p[61]*p[67];
    pd[40] = -a79;
    pd[93] = a79;
    const double a80 = a78*a73 - 0.4339358951107193*p[66]*p[61]*p[67];
    pd[41] = -a80;
    pd[94] = a80;
    const double a81 = p[65]*p[63];
    const double a82 = a67*a81 - 0.7829917560396258*p[66]*p[62]*p[67];
    pd[76] = -a82;
    pd[100] = a82;
    const double a83 = a81*a73 - 0.4339358951107193*p[66]*p[62]*p[67];
    pd[77] = -a83;
    pd[101] = a83;
    const double a84 = 1.0/p[68];
    const double a85 = a84*p[61];
    pd[225] = a85;
    const double a86 = a84*p[62];
    pd[226] = a86;
    const double a87 = a84*p[63];
    pd[227] = a87;
    const double a88 = 1.0*p[67];
    const double a89 = a88*a86*p[63] + a10*p[65]*p[66];
    pd[59] = a89;
    const double a90 = a88*a84;
    const double a91 = a90*(p[61]*p[61]) + a10*(p[64]*p[64]);
    pd[4] = a91;
    const double a92 = a90*(p[62]*p[62]) + a10*(p[65]*p[65]);
    pd[49] = a92;
    const double a93 = a90*(p[63]*p[63]) + a10*(p[66]*p[66]);
    pd[84] = a93;
    const double a94 = a81 - p[66]*p[62];
    const double a95 = a84*a94;
    pd[211] = a95;
    const double a96 = -a78 + p[66]*p[61];
    const double a97 = a84*a96;
    pd[212] = a97;
    const double a98 = a71 - p[65]*p[61];
    const double a99 = a84*a98;
    pd[213] = a99;
    const double a100 = 0.7829917560396258*a9;
    const double a101 = a100*p[64];
    pd[231] = a101;
    const double a102 = a100*p[65];
    pd[232] = a102;
    const double a103 = a100*p[66];
    pd[233] = a103;
    const double a104 = (p[68]*p[68]*p[68]);
    const double a105 = p[69]/a104;
    pd[234] = 12.362363368326191*a105;
    pd[252] = 485.51881851337106*a105;
    const double a106 = 0.4339358951107193*a9;
    const double a107 = a106*p[64];
    pd[249] = a107;
    const double a108 = a106*p[65];
    pd[250] = a108;
    const double a109 = a106*p[66];
    pd[251] = a109;
    const double a110 = 0.7829917560396258*p[79];
    const double a111 = a110*p[73];
    pd[265] = a111;
    const double a112 = a110*p[74];
    pd[266] = a112;
    const double a113 = a110*p[75];
    pd[267] = a113;
    const double a114 = p[76]*p[74];
    const double a115 = a114*a110 - 0.7829917560396258*p[77]*p[73]*p[79];
    pd[35] = -a115;
    pd[70] = a115;
    const double a116 = 0.4339358951107193*p[79];
    const double a117 = a114*a116 - 0.4339358951107193*p[77]*p[73]*p[79];
    pd[36] = -a117;
    pd[71] = a117;
    const double a118 = a116*p[73];
    pd[286] = a118;
    const double a119 = a116*p[74];
    pd[287] = a119;
    const double a120 = a116*p[75];
    pd[288] = a120;
    const double a121 = p[76]*p[75];
    const double a122 = a121*a110 - 0.7829917560396258*p[78]*p[73]*p[79];
    pd[42] = -a122;
    pd[95] = a122;
    const double a123 = a121*a116 - 0.4339358951107193*p[78]*p[73]*p[79];
    pd[43] = -a123;
    pd[96] = a123;
    const double a124 = p[77]*p[75];
    const double a125 = a124*a110 - 0.7829917560396258*p[78]*p[74]*p[79];
    pd[78] = -a125;
    pd[102] = a125;
    const double a126 = a124*a116 - 0.4339358951107193*p[78]*p[74]*p[79];
    pd[79] = -a126;
    pd[103] = a126;
    const double a127 = 1.0/p[80];
    const double a128 = a127*p[73];
    pd[271] = a128;
    const double a129 = a127*p[74];
    pd[272] = a129;
    const double a130 = a127*p[75];
    pd[273] = a130;
    const double a131 = 1.0*p[79];
    const double a132 = a129*a131*p[75] + a16*p[77]*p[78];
    pd[62] = a132;
    const double a133 = a127*a131;
    const double a134 = a133*(p[73]*p[73]) + a16*(p[76]*p[76]);
    pd[7] = a134;
    const double a135 = a133*(p[74]*p[74]) + a16*(p[77]*p[77]);
    pd[52] = a135;
    const double a136 = a133*(p[75]*p[75]) + a16*(p[78]*p[78]);
    pd[87] = a136;
    const double a137 = a124 - p[78]*p[74];
    const double a138 = a127*a137;
    pd[257] = a138;
    const double a139 = -a121 + p[78]*p[73];
    const double a140 = a127*a139;
    pd[258] = a140;
    const double a141 = a114 - p[77]*p[73];
    const double a142 = a127*a141;
    pd[259] = a142;
    const double a143 = 0.7829917560396258*a15;
    const double a144 = a143*p[76];
    pd[277] = a144;
    const double a145 = a143*p[77];
    pd[278] = a145;
    const double a146 = a143*p[78];
    pd[279] = a146;
    const double a147 = (p[80]*p[80]*p[80]);
    const double a148 = p[81]/a147;
    pd[280] = 12.362363368326191*a148;
    pd[298] = 485.51881851337106*a148;
    const double a149 = 0.4339358951107193*a15;
    const double a150 = a149*p[76];
    pd[295] = a150;
    const double a151 = a149*p[77];
    pd[296] = a151;
    const double a152 = a149*p[78];
    pd[297] = a152;
    const double a153 = a4*p[52];
    const double a154 = a45*a42;
    const double a155 = a153*p[53] + a154*p[50];
    pd[11] = a155;
    const double a156 = a153*p[54] + a154*p[51];
    pd[21] = a156;
    const double a157 = a10*p[64];
    const double a158 = a88*a85;
    const double a159 = a157*p[65] + a158*p[62];
    pd[14] = a159;
    const double a160 = a157*p[66] + a158*p[63];
    pd[24] = a160;
    const double a161 = a16*p[76];
    const double a162 = a128*a131;
    const double a163 = a161*p[77] + a162*p[74];
    pd[17] = a163;
    const double a164 = a161*p[78] + a162*p[75];
    pd[27] = a164;
    const double a165 = a24*a51;
    const double a166 = a165;
    const double a167 = a166*a8;
    pd[138] = a167;
    const double a168 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a169 = a168*a165;
    pd[176] = a169;
    const double a170 = a24*a53;
    const double a171 = a168*a170;
    pd[177] = a171;
    const double a172 = a170;
    const double a173 = a172*a8;
    pd[144] = a173;
    const double a174 = a24*a55;
    const double a175 = a168*a174;
    pd[178] = a175;
    const double a176 = a174;
    const double a177 = a176*a8;
    pd[150] = a177;
    const double a178 = a51*a30;
    const double a179 = a168*a178;
    pd[197] = a179;
    const double a180 = a178;
    const double a181 = a180*a7;
    pd[139] = a181;
    const double a182 = a53*a30;
    const double a183 = a168*a182;
    pd[198] = a183;
    const double a184 = a182;
    const double a185 = a184*a7;
    pd[145] = a185;
    const double a186 = a55*a30;
    const double a187 = a168*a186;
    pd[199] = a187;
    const double a188 = a186;
    const double a189 = a188*a7;
    pd[151] = a189;
    const double a190 = a67*a94;
    const double a191 = a190;
    const double a192 = a191*a14;
    pd[140] = a192;
    const double a193 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a194 = a193*a190;
    pd[222] = a194;
    const double a195 = a67*a96;
    const double a196 = a193*a195;
    pd[223] = a196;
    const double a197 = a195;
    const double a198 = a197*a14;
    pd[146] = a198;
    const double a199 = a67*a98;
    const double a200 = a193*a199;
    pd[224] = a200;
    const double a201 = a199;
    const double a202 = a201*a14;
    pd[152] = a202;
    const double a203 = a94*a73;
    const double a204 = a193*a203;
    pd[243] = a204;
    const double a205 = a203;
    const double a206 = a205*a13;
    pd[141] = a206;
    const double a207 = a96*a73;
    const double a208 = a193*a207;
    pd[244] = a208;
    const double a209 = a207;
    const double a210 = a209*a13;
    pd[147] = a210;
    const double a211 = a98*a73;
    const double a212 = a193*a211;
    pd[245] = a212;
    const double a213 = a211;
    const double a214 = a213*a13;
    pd[153] = a214;
    const double a215 = a137*a110;
    const double a216 = a215;
    const double a217 = a216*a20;
    pd[142] = a217;
    const double a218 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a219 = a215*a218;
    pd[268] = a219;
    const double a220 = a139*a110;
    const double a221 = a220*a218;
    pd[269] = a221;
    const double a222 = a220;
    const double a223 = a222*a20;
    pd[148] = a223;
    const double a224 = a141*a110;
    const double a225 = a224*a218;
    pd[270] = a225;
    const double a226 = a224;
    const double a227 = a226*a20;
    pd[154] = a227;
    const double a228 = a137*a116;
    const double a229 = a228*a218;
    pd[289] = a229;
    const double a230 = a228;
    const double a231 = a19*a230;
    pd[105] = (a137*a137)*a133 + a47*(a51*a51) + a48 + a90*(a94*a94) + a91 + a134 - a231*a230 - a166*a167 - a180*a181 - a191*a192 - a205*a206 - a216*a217 + p[0];
    pd[143] = a231;
    const double a232 = a139*a116;
    const double a233 = a232*a218;
    pd[290] = a233;
    const double a234 = a232;
    const double a235 = a19*a234;
    pd[108] = (a139*a139)*a133 + a47*(a53*a53) + a90*(a96*a96) + a49 + a92 + a135 - a235*a234 - a172*a173 - a184*a185 - a197*a198 - a209*a210 - a222*a223 + p[0];
    pd[149] = a235;
    const double a236 = a141*a116;
    const double a237 = a236*a218;
    pd[291] = a237;
    const double a238 = a236;
    const double a239 = a238*a19;
    pd[109] = a141*a131*a140 + a45*a54*a55 + a88*a97*a98 + a46 + a89 + a132 - a239*a234 - a172*a177 - a184*a189 - a197*a202 - a209*a214 - a222*a227;
    pd[110] = (a141*a141)*a133 + a47*(a55*a55) + a90*(a98*a98) + a50 + a93 + a136 - a238*a239 - a176*a177 - a188*a189 - a201*a202 - a213*a214 - a226*a227 + p[0];
    pd[155] = a239;
    const double a240 = a131*a138;
    const double a241 = a45*a52;
    const double a242 = a88*a95;
    pd[106] = a139*a240 + a155 + a159 + a163 + a241*a53 + a242*a96 - a235*a230 - a166*a173 - a180*a185 - a191*a198 - a205*a210 - a216*a223;
    pd[107] = a141*a240 + a156 + a160 + a164 + a241*a55 + a242*a98 - a239*a230 - a166*a177 - a180*a189 - a191*a202 - a205*a214 - a216*a227;
    const double a243 = p[46]*a52 + p[47]*a54 + p[48]*a56;
    const double a244 = a243*a3;
    const double a245 = 1.5659835120792516*a244;
    pd[169] = a245;
    const double a246 = 0.8678717902214386*a244;
    pd[193] = a246;
    const double a247 = p[58]*a95 + p[59]*a97 + p[60]*a99;
    const double a248 = a247*a9;
    const double a249 = 1.5659835120792516*a248;
    pd[215] = a249;
    const double a250 = 0.8678717902214386*a248;
    pd[239] = a250;
    const double a251 = p[70]*a138 + p[71]*a140 + p[72]*a142;
    const double a252 = a251*a15;
    const double a253 = 1.5659835120792516*a252;
    pd[261] = a253;
    const double a254 = 0.8678717902214386*a252;
    pd[285] = a254;
    const double a255 = p[46]*a42 + p[47]*a43 + p[48]*a44;
    const double a256 = a3*a255;
    const double a257 = (p[56]*p[56])*p[55];
    const double a258 = 0.5688257437099108*a257 + 0.7829917560396258*a256;
    const double a259 = -a168*a25 + a258*p[52];
    const double a260 = a259*a8;
    pd[114] = a260;
    const double a261 = -a168*a26 + a258*p[53];
    const double a262 = a261*a8;
    pd[123] = a262;
    const double a263 = -a168*a27 + a258*p[54];
    const double a264 = a263*a8;
    pd[132] = a264;
    const double a265 = -a258;
    const double a266 = -a58*a168 + a265*a41*p[49];
    pd[162] = a266;
    const double a267 = a265*a41*p[50] - a59*a168;
    pd[163] = a267;
    const double a268 = a265*a41*p[51] - a168*a60;
    pd[164] = a268;
    const double a269 = a52*a265;
    pd[182] = a269;
    const double a270 = a54*a265;
    pd[183] = a270;
    const double a271 = a56*a265;
    pd[184] = a271;
    const double a272 = a243*p[55];
    const double a273 = a272*p[49];
    pd[2] = a52*a266 + a42*(a269 + 1.5659835120792516*a273) + p[52]*(-a169 + a245*p[52]);
    const double a274 = a245*p[53] - a171;
    const double a275 = a272*p[50];
    const double a276 = a270 + 1.5659835120792516*a275;
    pd[12] = a52*a267 + a274*p[52] + a276*a42;
    pd[47] = a54*a267 + a274*p[53] + a276*a43;
    const double a277 = a272*p[51];
    const double a278 = a271 + 1.5659835120792516*a277;
    const double a279 = a245*p[54] - a175;
    pd[22] = a52*a268 + a42*a278 + a279*p[52];
    pd[57] = a54*a268 + a279*p[53] + a278*a43;
    pd[82] = a56*a268 + a279*p[54] + a278*a44;
    const double a280 = 0.09076678688638697*a257 + 0.4339358951107193*a256;
    const double a281 = -a168*a32 + a280*p[52];
    const double a282 = a281*a7;
    pd[115] = a282;
    const double a283 = -a168*a33 + a280*p[53];
    const double a284 = a283*a7;
    pd[124] = a284;
    const double a285 = -a168*a34 + a280*p[54];
    const double a286 = a285*a7;
    pd[133] = a286;
    const double a287 = -a280;
    const double a288 = -a64*a168 + a287*a41*p[49];
    pd[190] = a288;
    const double a289 = a52*a287;
    pd[3] = a52*a288 + a42*(0.8678717902214386*a273 + a289) + p[52]*(-a179 + a246*p[52]);
    pd[200] = a289;
    const double a290 = a287*a41*p[50] - a65*a168;
    pd[191] = a290;
    const double a291 = a287*a41*p[51] - a168*a66;
    pd[192] = a291;
    const double a292 = a54*a287;
    pd[201] = a292;
    const double a293 = a56*a287;
    pd[202] = a293;
    const double a294 = a246*p[53] - a183;
    const double a295 = 0.8678717902214386*a275 + a292;
    pd[13] = a52*a290 + a294*p[52] + a295*a42;
    pd[48] = a54*a290 + a294*p[53] + a295*a43;
    const double a296 = 0.8678717902214386*a277 + a293;
    const double a297 = a246*p[54] - a187;
    pd[23] = a52*a291 + a42*a296 + a297*p[52];
    pd[58] = a54*a291 + a43*a296 + a297*p[53];
    pd[83] = a56*a291 + a297*p[54] + a296*a44;
    const double a298 = p[58]*a85 + p[59]*a86 + p[60]*a87;
    const double a299 = a9*a298;
    const double a300 = (p[68]*p[68])*p[67];
    const double a301 = 0.5688257437099108*a300 + 0.7829917560396258*a299;
    const double a302 = -a193*a68 + a301*p[64];
    const double a303 = a302*a14;
    pd[116] = a303;
    const double a304 = -a193*a69 + a301*p[65];
    const double a305 = a304*a14;
    pd[125] = a305;
    const double a306 = -a193*a70 + a301*p[66];
    const double a307 = a306*a14;
    pd[134] = a307;
    const double a308 = -a301;
    const double a309 = -a101*a193 + a308*a84*p[61];
    pd[208] = a309;
    const double a310 = a308*a84*p[62] - a102*a193;
    pd[209] = a310;
    const double a311 = a308*a84*p[63] - a103*a193;
    pd[210] = a311;
    const double a312 = a95*a308;
    pd[228] = a312;
    const double a313 = a97*a308;
    pd[229] = a313;
    const double a314 = a99*a308;
    pd[230] = a314;
    const double a315 = a247*p[67];
    const double a316 = a315*p[61];
    pd[5] = a95*a309 + a85*(a312 + 1.5659835120792516*a316) + p[64]*(-a194 + a249*p[64]);
    const double a317 = a249*p[65] - a196;
    const double a318 = a315*p[62];
    const double a319 = a313 + 1.5659835120792516*a318;
    pd[15] = a95*a310 + a317*p[64] + a319*a85;
    pd[50] = a97*a310 + a317*p[65] + a319*a86;
    const double a320 = a249*p[66] - a200;
    const double a321 = a315*p[63];
    const double a322 = a314 + 1.5659835120792516*a321;
    pd[25] = a95*a311 + a320*p[64] + a322*a85;
    pd[60] = a97*a311 + a320*p[65] + a322*a86;
    pd[85] = a99*a311 + a320*p[66] + a322*a87;
    const double a323 = 0.09076678688638697*a300 + 0.4339358951107193*a299;
    const double a324 = -a193*a75 + a323*p[64];
    const double a325 = a324*a13;
    pd[117] = a325;
    const double a326 = -a193*a76 + a323*p[65];
    const double a327 = a326*a13;
    pd[126] = a327;
    const double a328 = -a193*a77 + a323*p[66];
    const double a329 = a328*a13;
    pd[135] = a329;
    const double a330 = -a323;
    const double a331 = -a107*a193 + a330*a84*p[61];
    pd[236] = a331;
    const double a332 = a95*a330;
    pd[6] = a95*a331 + a85*(0.8678717902214386*a316 + a332) + p[64]*(-a204 + a250*p[64]);
    pd[246] = a332;
    const double a333 = a330*a84*p[62] - a108*a193;
    pd[237] = a333;
    const double a334 = a330*a84*p[63] - a109*a193;
    pd[238] = a334;
    const double a335 = a97*a330;
    pd[247] = a335;
    const double a336 = a99*a330;
    pd[248] = a336;
    const double a337 = a250*p[65] - a208;
    const double a338 = 0.8678717902214386*a318 + a335;
    pd[16] = a95*a333 + a337*p[64] + a338*a85;
    pd[51] = a97*a333 + a337*p[65] + a338*a86;
    const double a339 = a250*p[66] - a212;
    const double a340 = 0.8678717902214386*a321 + a336;
    pd[26] = a95*a334 + a339*p[64] + a340*a85;
    pd[61] = a97*a334 + a339*p[65] + a340*a86;
    pd[86] = a99*a334 + a339*p[66] + a340*a87;
    const double a341 = p[70]*a128 + p[71]*a129 + p[72]*a130;
    const double a342 = a341*a15;
    const double a343 = (p[80]*p[80])*p[79];
    const double a344 = 0.7829917560396258*a342 + 0.5688257437099108*a343;
    const double a345 = a344*p[76] - a218*a111;
    const double a346 = a345*a20;
    pd[118] = a346;
    const double a347 = a344*p[77] - a112*a218;
    const double a348 = a347*a20;
    pd[127] = a348;
    const double a349 = a344*p[78] - a113*a218;
    const double a350 = a349*a20;
    pd[136] = a350;
    const double a351 = -a344;
    const double a352 = a127*a351*p[73] - a144*a218;
    pd[254] = a352;
    const double a353 = a127*a351*p[74] - a145*a218;
    pd[255] = a353;
    const double a354 = a127*a351*p[75] - a146*a218;
    pd[256] = a354;
    const double a355 = a138*a351;
    pd[274] = a355;
    const double a356 = a140*a351;
    pd[275] = a356;
    const double a357 = a142*a351;
    pd[276] = a357;
    const double a358 = a251*p[79];
    const double a359 = a358*p[73];
    pd[8] = a128*(a355 + 1.5659835120792516*a359) + a138*a352 + p[76]*(-a219 + a253*p[76]);
    const double a360 = a358*p[74];
    const double a361 = a356 + 1.5659835120792516*a360;
    const double a362 = a253*p[77] - a221;
    pd[18] = a128*a361 + a138*a353 + a362*p[76];
    pd[53] = a129*a361 + a140*a353 + a362*p[77];
    const double a363 = a358*p[75];
    const double a364 = a357 + 1.5659835120792516*a363;
    const double a365 = a253*p[78] - a225;
    pd[28] = a128*a364 + a138*a354 + a365*p[76];
    pd[63] = a129*a364 + a140*a354 + a365*p[77];
    pd[88] = a130*a364 + a142*a354 + a365*p[78];
    const double a366 = 0.4339358951107193*a342 + 0.09076678688638697*a343;
    const double a367 = -a118*a218 + a366*p[76];
    const double a368 = a19*a367;
    pd[119] = a368;
    const double a369 = a366*p[77] - a119*a218;
    const double a370 = a19*a369;
    pd[128] = a370;
    const double a371 = a366*p[78] - a120*a218;
    const double a372 = a19*a371;
    pd[137] = a372;
    const double a373 = -a366;
    const double a374 = a127*a373*p[73] - a150*a218;
    pd[282] = a374;
    const double a375 = a138*a373;
    pd[9] = a128*(0.8678717902214386*a359 + a375) + a138*a374 + p[76]*(-a229 + a254*p[76]);
    pd[292] = a375;
    const double a376 = a127*a373*p[74] - a151*a218;
    pd[283] = a376;
    const double a377 = a127*a373*p[75] - a152*a218;
    pd[284] = a377;
    const double a378 = a140*a373;
    pd[293] = a378;
    const double a379 = a142*a373;
    pd[294] = a379;
    const double a380 = 0.8678717902214386*a360 + a378;
    const double a381 = a254*p[77] - a233;
    pd[19] = a128*a380 + a138*a376 + a381*p[76];
    pd[54] = a129*a380 + a140*a376 + a381*p[77];
    const double a382 = 0.8678717902214386*a363 + a379;
    const double a383 = a254*p[78] - a237;
    pd[29] = a128*a382 + a138*a377 + a383*p[76];
    pd[64] = a129*a382 + a140*a377 + a383*p[77];
    pd[89] = a130*a382 + a142*a377 + a383*p[78];
    const double a384 = cos(p[21]);
    const double a385 = sin(p[21]);
    const double a386 = -p[13]*p[11] + p[14]*p[10];
    const double a387 = p[12]*a384 - a385*a386;
    const double a388 = p[16]*a387;
    const double a389 = a388*a23;
    pd[129] = a389;
    const double a390 = -p[14]*p[12] + p[15]*p[11];
    const double a391 = p[10]*a384 - a385*a390;
    const double a392 = p[16]*a391;
    const double a393 = a392;
    const double a394 = a393*a23;
    pd[111] = a394;
    const double a395 = p[13]*p[12] - p[15]*p[10];
    const double a396 = p[11]*a384 - a385*a395;
    const double a397 = p[16]*a396;
    const double a398 = a397;
    const double a399 = a398*a23;
    pd[120] = a399;
    const double a400 = cos(p[33]);
    const double a401 = sin(p[33]);
    const double a402 = -p[25]*p[23] + p[26]*p[22];
    const double a403 = p[24]*a400 - a401*a402;
    const double a404 = p[28]*a403;
    const double a405 = a404*a22;
    pd[130] = a405;
    const double a406 = -p[26]*p[24] + p[27]*p[23];
    const double a407 = p[22]*a400 - a401*a406;
    const double a408 = p[28]*a407;
    const double a409 = a408;
    const double a410 = a22*a409;
    pd[112] = a410;
    const double a411 = p[25]*p[24] - p[27]*p[22];
    const double a412 = p[23]*a400 - a401*a411;
    const double a413 = p[28]*a412;
    const double a414 = a413;
    const double a415 = a414*a22;
    pd[121] = a415;
    const double a416 = cos(p[45]);
    const double a417 = sin(p[45]);
    const double a418 = -p[37]*p[35] + p[38]*p[34];
    const double a419 = p[36]*a416 - a417*a418;
    const double a420 = p[40]*a419;
    const double a421 = a420*a21;
    pd[131] = a421;
    const double a422 = -p[38]*p[36] + p[39]*p[35];
    const double a423 = p[34]*a416 - a417*a422;
    const double a424 = p[40]*a423;
    const double a425 = a424;
    const double a426 = a425*a21;
    pd[113] = a426;
    const double a427 = p[37]*p[36] - p[39]*p[34];
    const double a428 = p[35]*a416 - a417*a427;
    const double a429 = p[40]*a428;
    const double a430 = a429;
    const double a431 = a430*a21;
    pd[122] = a431;
    const double a432 = a251*a161;
    const double a433 = a131*a218;
    const double a434 = a137*a433;
    const double a435 = -a434 + a432;
    const double a436 = a45*p[49];
    const double a437 = 0.5*a257;
    const double a438 = a4*a255;
    const double a439 = a437 + a438;
    const double a440 = -a439;
    const double a441 = a436*a168 + a440*p[52];
    const double a442 = a88*p[61];
    const double a443 = 0.5*a300;
    const double a444 = a10*a298;
    const double a445 = a443 + a444;
    const double a446 = -a445;
    const double a447 = a442*a193 + a446*p[64];
    const double a448 = a131*p[73];
    const double a449 = 0.5*a343;
    const double a450 = a341*a16;
    const double a451 = a449 + a450;
    const double a452 = -a451;
    const double a453 = a448*a218 + a452*p[76];
    const double a454 = a243*a153;
    const double a455 = a45*a168;
    const double a456 = a455*a51;
    const double a457 = -a456 + a454;
    const double a458 = a247*a157;
    const double a459 = a88*a193;
    const double a460 = a459*a94;
    const double a461 = -a460 + a458;
    const double a462 = -a436*a243 + a439*a41*a51;
    const double a463 = -a442*a247 + a445*a84*a94;
    const double a464 = a127*a137*a451 - a448*a251;
    pd[65] = p[3] + a129*a435 + a441*a54 + a447*a97 + a453*a140 + a457*a43 + a461*a86 + a462*p[53] + a463*p[65] + a464*p[77] - a231*a369 - a261*a167 - a283*a181 - a304*a192 - a326*a206 - a347*a217;
    pd[90] = -p[2] + a130*a435 + a441*a56 + a447*a99 + a453*a142 + a457*a44 + a461*a87 + a462*p[54] + a463*p[66] + a464*p[78] - a231*a371 - a263*a167 - a285*a181 - a306*a192 - a328*a206 - a349*a217;
    const double a465 = a128*a435 + a441*a52 + a447*a95 + a453*a138 + a457*a42 + a461*a85 + a462*p[52] + a463*p[64] + a464*p[76] - a231*a367 - a259*a167 - a281*a181 - a302*a192 - a324*a206 - a345*a217;
    pd[44] = a465;
    const double a466 = a251*a16;
    const double a467 = a466*p[77];
    const double a468 = a139*a433;
    const double a469 = -a468 + a467;
    const double a470 = a440*p[53] + a455*p[50];
    const double a471 = a446*p[65] + a459*p[62];
    const double a472 = a452*p[77] + a433*p[74];
    const double a473 = a243*a4;
    const double a474 = a473*p[53];
    const double a475 = a455*a53;
    const double a476 = -a475 + a474;
    const double a477 = a247*a10;
    const double a478 = a477*p[65];
    const double a479 = a459*a96;
    const double a480 = -a479 + a478;
    const double a481 = a45*a243;
    const double a482 = a439*a41*a53 - a481*p[50];
    const double a483 = a88*a247;
    const double a484 = a445*a84*a96 - a483*p[62];
    const double a485 = a131*a251;
    const double a486 = a127*a139*a451 - a485*p[74];
    pd[30] = -p[3] + a128*a469 + a52*a470 + a95*a471 + a138*a472 + a42*a476 + a480*a85 + a482*p[52] + a484*p[64] + a486*p[76] - a235*a367 - a259*a173 - a281*a185 - a302*a198 - a324*a210 - a345*a223;
    pd[72] = a129*a469 + a54*a470 + a97*a471 + a140*a472 + a43*a476 + a480*a86 + a482*p[53] + a484*p[65] + a486*p[77] - a235*a369 - a261*a173 - a283*a185 - a304*a198 - a326*a210 - a347*a223;
    pd[97] = p[1] + a130*a469 + a56*a470 + a99*a471 + a142*a472 + a44*a476 + a480*a87 + a482*p[54] + a484*p[66] + a486*p[78] - a235*a371 - a263*a173 - a285*a185 - a306*a198 - a328*a210 - a349*a223;
    const double a487 = a466*p[78];
    const double a488 = a141*a433;
    const double a489 = -a488 + a487;
    const double a490 = a440*p[54] + a455*p[51];
    const double a491 = a446*p[66] + a459*p[63];
    const double a492 = a452*p[78] + a433*p[75];
    const double a493 = a473*p[54];
    const double a494 = a455*a55;
    const double a495 = -a494 + a493;
    const double a496 = a477*p[66];
    const double a497 = a459*a98;
    const double a498 = -a497 + a496;
    const double a499 = a439*a41*a55 - a481*p[51];
    const double a500 = a445*a84*a98 - a483*p[63];
    const double a501 = a127*a141*a451 - a485*p[75];
    pd[37] = p[2] + a128*a489 + a52*a490 + a95*a491 + a138*a492 + a42*a495 + a498*a85 + a499*p[52] + a500*p[64] + a501*p[76] - a239*a367 - a259*a177 - a281*a189 - a302*a202 - a324*a214 - a345*a227;
    pd[73] = -p[1] + a129*a489 + a54*a490 + a97*a491 + a140*a492 + a43*a495 + a498*a86 + a499*p[53] + a500*p[65] + a501*p[77] - a239*a369 - a261*a177 - a283*a189 - a304*a202 - a326*a214 - a347*a227;
    pd[104] = a130*a489 + a56*a490 + a99*a491 + a142*a492 + a44*a495 + a498*a87 + a499*p[54] + a500*p[66] + a501*p[78] - a239*a371 - a263*a177 - a285*a189 - a306*a202 - a328*a214 - a349*a227;
    const double a502 = (a251*a251)*a16;
    const double a503 = a16*(a218*a218);
    const double a504 = a502 + a503;
    const double a505 = -a449*a251 - a450*a251;
    const double a506 = -a449*a218 - a450*a218;
    const double a507 = 0.33333333333333333*a61*p[55] + a4*(a255*a255) + 1.0*a257*a255;
    const double a508 = a4*(a168*a168);
    const double a509 = a507 + a508;
    const double a510 = -a437*a243 - a438*a243;
    const double a511 = 0.33333333333333333*a104*p[67] + a10*(a298*a298) + 1.0*a300*a298;
    const double a512 = a10*(a193*a193);
    const double a513 = a511 + a512;
    const double a514 = -a443*a247 - a444*a247;
    const double a515 = (a341*a341)*a16 + 1.0*a341*a343 + 0.33333333333333333*a147*p[79];
    const double a516 = a515 + a503;
    const double a517 = (p[13]*p[13]);
    const double a518 = (p[25]*p[25]);
    const double a519 = (p[37]*p[37]);
    const double a520 = p[10]*a385 + a384*a390;
    const double a521 = (a520*a520);
    const double a522 = p[22]*a401 + a400*a406;
    const double a523 = (a522*a522);
    const double a524 = p[34]*a417 + a416*a422;
    const double a525 = (a524*a524);
    const double a526 = (a391*a391);
    const double a527 = (a407*a407);
    const double a528 = (a423*a423);
    const double a529 = -a437*a168 - a438*a168;
    const double a530 = (a243*a243)*a4;
    const double a531 = a530 + a508;
    const double a532 = -a443*a193 - a444*a193;
    const double a533 = (a247*a247)*a10;
    const double a534 = a533 + a512;
    const double a535 = a530 + a507;
    const double a536 = a533 + a511;
    const double a537 = a502 + a515;
    pd[0] = p[19]*a517 + p[31]*a518 + p[43]*a519 + p[18]*a526 + p[30]*a527 + p[42]*a528 + p[16]*a526 + p[28]*a527 + p[40]*a528 + p[20]*a521 + p[32]*a523 + p[44]*a525 + p[17]*a517 + p[17]*a521 + p[29]*a518 + p[29]*a523 + p[41]*a519 + p[41]*a525 + p[4] + a128*(a128*a504 + a138*a505 + a506*p[76]) + a52*(a52*a509 - a454*a168 + a510*a42) + a95*(a95*a513 - a458*a193 + a514*a85) + a138*(a128*a505 + a138*a516 - a432*a218) + a42*(a52*a510 + a529*p[52] + a531*a42) + a85*(a95*a514 + a532*p[64] + a534*a85) - a393*a394 - a368*a367 - a410*a409 - a425*a426 - a259*a260 - a281*a282 - a302*a303 - a324*a325 - a345*a346 + p[52]*(-a456*a243 + a529*a42 + a535*p[52]) + p[64]*(-a460*a247 + a532*a85 + a536*p[64]) + p[76]*(a128*a506 - a434*a251 + a537*p[76]);
    const double a538 = a129*a504 + a140*a505 + a506*p[77];
    const double a539 = a54*a509 + a510*a43 - a474*a168;
    const double a540 = a97*a513 + a514*a86 - a478*a193;
    const double a541 = a129*a505 + a140*a516 - a467*a218;
    const double a542 = p[30]*a407;
    const double a543 = p[42]*a423;
    const double a544 = p[13]*p[14];
    const double a545 = p[25]*p[26];
    const double a546 = p[37]*p[38];
    const double a547 = p[11]*a385 + a384*a395;
    const double a548 = a520*a547;
    const double a549 = p[23]*a401 + a400*a411;
    const double a550 = a522*a549;
    const double a551 = p[35]*a417 + a416*a427;
    const double a552 = a524*a551;
    const double a553 = p[18]*a391;
    const double a554 = -a243*a475 + a529*a43 + a535*p[53];
    const double a555 = -a247*a479 + a532*a86 + a536*p[65];
    const double a556 = a129*a506 - a251*a468 + a537*p[77];
    const double a557 = a54*a510 + a529*p[53] + a531*a43;
    const double a558 = a97*a514 + a532*p[65] + a534*a86;
    pd[10] = p[19]*a544 + p[31]*a545 + p[43]*a546 + p[20]*a548 + p[32]*a550 + p[44]*a552 + p[17]*a544 + p[17]*a548 + p[29]*a545 + p[29]*a550 + p[41]*a546 + p[41]*a552 + p[5] + a128*a538 + a52*a539 + a408*a412 + a95*a540 + a138*a541 + a412*a542 + a424*a428 + a428*a543 + a553*a396 + a554*p[52] + a555*p[64] + a556*p[76] + a557*a42 + a558*a85 + a392*a396 - a393*a399 - a370*a367 - a415*a409 - a425*a431 - a259*a262 - a281*a284 - a302*a305 - a324*a327 - a345*a348;
    const double a559 = (p[14]*p[14]);
    const double a560 = (p[26]*p[26]);
    const double a561 = (p[38]*p[38]);
    const double a562 = (a547*a547);
    const double a563 = (a549*a549);
    const double a564 = (a551*a551);
    const double a565 = (a396*a396);
    const double a566 = (a412*a412);
    const double a567 = (a428*a428);
    pd[45] = p[19]*a559 + p[31]*a560 + p[43]*a561 + p[18]*a565 + p[30]*a566 + p[42]*a567 + p[16]*a565 + p[28]*a566 + p[40]*a567 + p[20]*a562 + p[32]*a563 + p[44]*a564 + p[17]*a559 + p[17]*a562 + p[29]*a560 + p[29]*a563 + p[41]*a561 + p[41]*a564 + p[7] + a129*a538 + a54*a539 + a97*a540 + a140*a541 + a554*p[53] + a555*p[65] + a556*p[77] + a557*a43 + a558*a86 - a414*a415 - a370*a369 - a430*a431 - a398*a399 - a261*a262 - a283*a284 - a304*a305 - a326*a327 - a347*a348;
    const double a568 = a130*a504 + a142*a505 + a506*p[78];
    const double a569 = a56*a509 + a510*a44 - a168*a493;
    const double a570 = a99*a513 + a514*a87 - a496*a193;
    const double a571 = a130*a505 + a142*a516 - a487*a218;
    const double a572 = p[13]*p[15];
    const double a573 = p[25]*p[27];
    const double a574 = p[37]*p[39];
    const double a575 = p[12]*a385 + a384*a386;
    const double a576 = a520*a575;
    const double a577 = p[24]*a401 + a400*a402;
    const double a578 = a522*a577;
    const double a579 = p[36]*a417 + a416*a418;
    const double a580 = a524*a579;
    const double a581 = -a243*a494 + a529*a44 + a535*p[54];
    const double a582 = -a247*a497 + a532*a87 + a536*p[66];
    const double a583 = a130*a506 - a251*a488 + a537*p[78];
    const double a584 = a56*a510 + a529*p[54] + a531*a44;
    const double a585 = a99*a514 + a532*p[66] + a534*a87;
    pd[20] = p[19]*a572 + p[31]*a573 + p[43]*a574 + p[20]*a576 + p[32]*a578 + p[44]*a580 + p[17]*a572 + p[17]*a576 + p[29]*a573 + p[29]*a578 + p[41]*a574 + p[41]*a580 + p[6] + a128*a568 + a52*a569 + a408*a403 + a95*a570 + a138*a571 + a403*a542 + a424*a419 + a553*a387 + a543*a419 + a581*p[52] + a582*p[64] + a583*p[76] + a584*a42 + a585*a85 + a392*a387 - a393*a389 - a372*a367 - a405*a409 - a425*a421 - a259*a264 - a281*a286 - a302*a307 - a324*a329 - a345*a350;
    const double a586 = p[14]*p[15];
    const double a587 = p[26]*p[27];
    const double a588 = p[38]*p[39];
    const double a589 = a547*a575;
    const double a590 = a549*a577;
    const double a591 = a551*a579;
    pd[55] = p[19]*a586 + p[31]*a587 + p[43]*a588 + p[18]*a396*a387 + p[30]*a412*a403 + p[42]*a428*a419 + p[20]*a589 + p[32]*a590 + p[44]*a591 + p[17]*a586 + p[17]*a589 + p[29]*a587 + p[29]*a590 + p[41]*a588 + p[41]*a591 + p[8] + a129*a568 + a54*a569 + a97*a570 + a140*a571 + a413*a403 + a429*a419 + a581*p[53] + a582*p[65] + a583*p[77] + a584*a43 + a585*a86 + a397*a387 - a414*a405 - a372*a369 - a430*a421 - a398*a389 - a261*a264 - a283*a286 - a304*a307 - a326*a329 - a347*a350;
    const double a592 = (p[15]*p[15]);
    const double a593 = (p[27]*p[27]);
    const double a594 = (p[39]*p[39]);
    const double a595 = (a575*a575);
    const double a596 = (a577*a577);
    const double a597 = (a579*a579);
    const double a598 = (a387*a387);
    const double a599 = (a403*a403);
    const double a600 = (a419*a419);
    pd[80] = p[19]*a592 + p[31]*a593 + p[43]*a594 + p[18]*a598 + p[30]*a599 + p[42]*a600 + p[16]*a598 + p[28]*a599 + p[40]*a600 + p[20]*a595 + p[32]*a596 + p[44]*a597 + p[17]*a592 + p[17]*a595 + p[29]*a593 + p[29]*a596 + p[41]*a594 + p[41]*a597 + p[9] + a130*a568 + a56*a569 + a99*a570 + a142*a571 + a581*p[54] + a582*p[66] + a583*p[78] + a584*a44 + a585*a87 - a372*a371 - a404*a405 - a420*a421 - a263*a264 - a388*a389 - a285*a286 - a306*a307 - a328*a329 - a349*a350;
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
    const double t25 = pd[100]*x[17] + pd[101]*x[18] + pd[102]*x[19] + pd[103]*x[20] + pd[97] + pd[98]*x[15] + pd[99]*x[16] - t10*t24 - t8*t22;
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
    const double t43 = -pd[111]*x[6] - pd[112]*x[7] - pd[113]*x[8] - pd[114]*x[9] - pd[115]*x[10] - pd[116]*x[11] - pd[117]*x[12] - pd[118]*x[13] - pd[119]*x[14] + x[0];
    const double t44 = -pd[120]*x[6] - pd[121]*x[7] - pd[122]*x[8] - pd[123]*x[9] - pd[124]*x[10] - pd[125]*x[11] - pd[126]*x[12] - pd[127]*x[13] - pd[128]*x[14] - t43*t6 + x[1];
    const double t45 = -pd[129]*x[6] - pd[130]*x[7] - pd[131]*x[8] - pd[132]*x[9] - pd[133]*x[10] - pd[134]*x[11] - pd[135]*x[12] - pd[136]*x[13] - pd[137]*x[14] - t12*t44 - t43*t9 + x[2];
    const double t46 = -pd[138]*x[9] - pd[139]*x[10] - pd[140]*x[11] - pd[141]*x[12] - pd[142]*x[13] - pd[143]*x[14] - t16*t44 - t19*t45 - t43*t14 + x[3];
    const double t47 = -pd[144]*x[9] - pd[145]*x[10] - pd[146]*x[11] - pd[147]*x[12] - pd[148]*x[13] - pd[149]*x[14] - t24*t44 - t26*t45 - t29*t46 - t43*t22 + x[4];
    const double t48 = 1.0/t42;
    const double t49 = -pd[150]*x[9] - pd[151]*x[10] - pd[152]*x[11] - pd[153]*x[12] - pd[154]*x[13] - pd[155]*x[14] - t32*t43 - t34*t44 - t36*t45 - t38*t46 - t41*t47 + x[5];
    const double t50 = t48*t49;
    const double t51 = t40*t47 - t41*t50;
    const double t52 = t28*t46 - t29*t51 - t38*t50;
    const double t53 = t18*t45 - t19*t52 - t26*t51 - t36*t50;
    const double t54 = t11*t44 - t12*t53 - t16*t52 - t24*t51 - t34*t50;
    const double o0 = u[0] + x[1]*t53 - x[2]*t54 + x[4]*t50 - x[5]*t51;
    const double t55 = -t32*t50 + t43*t5 - t6*t54 - t9*t53 - t14*t52 - t22*t51;
    const double o1 = u[1] - x[0]*t53 + x[2]*t55 - x[3]*t50 + x[5]*t52;
    const double o2 = u[2] + x[0]*t54 - x[1]*t55 + x[3]*t51 - x[4]*t52;
    const double o3 = u[3] - t54*x[5] + t53*x[4];
    const double o4 = u[4] + t55*x[5] - t53*x[3];
    const double o5 = u[5] - t55*x[4] + t54*x[3];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t56 = pd[179]*t55 + pd[180]*t54 + pd[181]*t53;
    const double t57 = pd[170]*t55 + pd[171]*t54 + pd[172]*t53;
    const double t58 = -t57*(pd[179]*t52 + pd[180]*t51 + pd[181]*t50) + t56*(pd[170]*t52 + pd[171]*t51 + pd[172]*t50);
    const double t59 = pd[168]*x[15] + pd[169];
    const double t60 = pd[165]*t55 + pd[166]*t54 + pd[167]*t53;
    const double o9 = -pd[188]*x[15] + pd[189]*t58 + (1.0/2.0)*t57*(-pd[173]*t52 - pd[174]*t51 - pd[175]*t50 - pd[176]*t55 - pd[177]*t54 - pd[178]*t53 + t57*t59) + (1.0/2.0)*t56*(pd[182]*t55 + pd[183]*t54 + pd[184]*t53 + pd[185]*t52 + pd[186]*t51 + pd[187]*t50 + t56*t59) + (1.0/2.0)*t60*(pd[162]*t55 + pd[163]*t54 + pd[164]*t53);
    const double t61 = pd[168]*x[16] + pd[193];
    const double o10 = -pd[206]*x[16] + pd[207]*t58 + (1.0/2.0)*t57*(-pd[194]*t52 - pd[195]*t51 - pd[196]*t50 - pd[197]*t55 - pd[198]*t54 - pd[199]*t53 + t57*t61) + (1.0/2.0)*t56*(pd[200]*t55 + pd[201]*t54 + pd[202]*t53 + pd[203]*t52 + pd[204]*t51 + pd[205]*t50 + t56*t61) + (1.0/2.0)*t60*(pd[190]*t55 + pd[191]*t54 + pd[192]*t53);
    const double t62 = pd[225]*t55 + pd[226]*t54 + pd[227]*t53;
    const double t63 = pd[216]*t55 + pd[217]*t54 + pd[218]*t53;
    const double t64 = t62*(pd[216]*t52 + pd[217]*t51 + pd[218]*t50) - t63*(pd[225]*t52 + pd[226]*t51 + pd[227]*t50);
    const double t65 = pd[214]*x[17] + pd[215];
    const double t66 = pd[211]*t55 + pd[212]*t54 + pd[213]*t53;
    const double o11 = -pd[234]*x[17] + pd[235]*t64 + (1.0/2.0)*t62*(pd[228]*t55 + pd[229]*t54 + pd[230]*t53 + pd[231]*t52 + pd[232]*t51 + pd[233]*t50 + t62*t65) + (1.0/2.0)*t66*(pd[208]*t55 + pd[209]*t54 + pd[210]*t53) + (1.0/2.0)*t63*(-pd[219]*t52 - pd[220]*t51 - pd[221]*t50 - pd[222]*t55 - pd[223]*t54 - pd[224]*t53 + t65*t63);
    const double t67 = pd[214]*x[18] + pd[239];
    const double o12 = -pd[252]*x[18] + pd[253]*t64 + (1.0/2.0)*t62*(pd[246]*t55 + pd[247]*t54 + pd[248]*t53 + pd[249]*t52 + pd[250]*t51 + pd[251]*t50 + t62*t67) + (1.0/2.0)*t66*(pd[236]*t55 + pd[237]*t54 + pd[238]*t53) + (1.0/2.0)*t63*(-pd[240]*t52 - pd[241]*t51 - pd[242]*t50 - pd[243]*t55 - pd[244]*t54 - pd[245]*t53 + t67*t63);
    const double t68 = pd[271]*t55 + pd[272]*t54 + pd[273]*t53;
    const double t69 = pd[262]*t55 + pd[263]*t54 + pd[264]*t53;
    const double t70 = -t69*(pd[271]*t52 + pd[272]*t51 + pd[273]*t50) + t68*(pd[262]*t52 + pd[263]*t51 + pd[264]*t50);
    const double t71 = pd[260]*x[19] + pd[261];
    const double t72 = pd[257]*t55 + pd[258]*t54 + pd[259]*t53;
    const double o13 = -pd[280]*x[19] + pd[281]*t70 + (1.0/2.0)*t69*(-pd[265]*t52 - pd[266]*t51 - pd[267]*t50 - pd[268]*t55 - pd[269]*t54 - pd[270]*t53 + t69*t71) + (1.0/2.0)*t68*(pd[274]*t55 + pd[275]*t54 + pd[276]*t53 + pd[277]*t52 + pd[278]*t51 + pd[279]*t50 + t68*t71) + (1.0/2.0)*t72*(pd[254]*t55 + pd[255]*t54 + pd[256]*t53);
    const double t73 = pd[260]*x[20] + pd[285];
    const double o14 = -pd[298]*x[20] + pd[299]*t70 + (1.0/2.0)*t69*(-pd[286]*t52 - pd[287]*t51 - pd[288]*t50 - pd[289]*t55 - pd[290]*t54 - pd[291]*t53 + t69*t73) + (1.0/2.0)*t68*(pd[292]*t55 + pd[293]*t54 + pd[294]*t53 + pd[295]*t52 + pd[296]*t51 + pd[297]*t50 + t68*t73) + (1.0/2.0)*t72*(pd[282]*t55 + pd[283]*t54 + pd[284]*t53);
    const double t74 = -pd[114]*t55 - pd[123]*t54 - pd[132]*t53 - pd[138]*t52 - pd[144]*t51 - pd[150]*t50 + pd[161]*x[9];
    const double o15 = t74;
    const double t75 = -pd[115]*t55 - pd[124]*t54 - pd[133]*t53 - pd[139]*t52 - pd[145]*t51 - pd[151]*t50 + pd[160]*x[10];
    const double o16 = t75;
    const double t76 = -pd[116]*t55 - pd[125]*t54 - pd[134]*t53 - pd[140]*t52 - pd[146]*t51 - pd[152]*t50 + pd[159]*x[11];
    const double o17 = t76;
    const double t77 = -pd[117]*t55 - pd[126]*t54 - pd[135]*t53 - pd[141]*t52 - pd[147]*t51 - pd[153]*t50 + pd[158]*x[12];
    const double o18 = t77;
    const double t78 = -pd[118]*t55 - pd[127]*t54 - pd[136]*t53 - pd[142]*t52 - pd[148]*t51 - pd[154]*t50 + pd[157]*x[13];
    const double o19 = t78;
    const double t79 = -pd[119]*t55 - pd[128]*t54 - pd[137]*t53 - pd[143]*t52 - pd[149]*t51 - pd[155]*t50 + pd[156]*x[14];
    const double o20 = t79;
    const double o21 = (1.0/2.0)*(-t55*x[22] - t54*x[23] - t53*x[24]);
    const double o22 = (1.0/2.0)*(t55*x[21] - t54*x[24] + t53*x[23]);
    const double o23 = (1.0/2.0)*(t55*x[24] + t54*x[21] - t53*x[22]);
    const double o24 = (1.0/2.0)*(-t55*x[23] + t54*x[22] + t53*x[21]);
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
    const double t25 = pd[100]*x[17] + pd[101]*x[18] + pd[102]*x[19] + pd[103]*x[20] + pd[97] + pd[98]*x[15] + pd[99]*x[16] - t10*t24 - t8*t22;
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
    const double t43 = -pd[111]*x[6] - pd[112]*x[7] - pd[113]*x[8] - pd[114]*x[9] - pd[115]*x[10] - pd[116]*x[11] - pd[117]*x[12] - pd[118]*x[13] - pd[119]*x[14] + x[0];
    const double t44 = 1.0/t42;
    const double t45 = -pd[120]*x[6] - pd[121]*x[7] - pd[122]*x[8] - pd[123]*x[9] - pd[124]*x[10] - pd[125]*x[11] - pd[126]*x[12] - pd[127]*x[13] - pd[128]*x[14] - t43*t6 + x[1];
    const double t46 = -pd[129]*x[6] - pd[130]*x[7] - pd[131]*x[8] - pd[132]*x[9] - pd[133]*x[10] - pd[134]*x[11] - pd[135]*x[12] - pd[136]*x[13] - pd[137]*x[14] - t12*t45 - t43*t9 + x[2];
    const double t47 = -pd[138]*x[9] - pd[139]*x[10] - pd[140]*x[11] - pd[141]*x[12] - pd[142]*x[13] - pd[143]*x[14] - t16*t45 - t19*t46 - t43*t14 + x[3];
    const double t48 = -pd[144]*x[9] - pd[145]*x[10] - pd[146]*x[11] - pd[147]*x[12] - pd[148]*x[13] - pd[149]*x[14] - t24*t45 - t26*t46 - t29*t47 - t43*t22 + x[4];
    const double t49 = -pd[150]*x[9] - pd[151]*x[10] - pd[152]*x[11] - pd[153]*x[12] - pd[154]*x[13] - pd[155]*x[14] - t32*t43 - t34*t45 - t36*t46 - t38*t47 - t41*t48 + x[5];
    const double t50 = t44*t49;
    const double t51 = t40*t48 - t41*t50;
    const double t52 = t28*t47 - t29*t51 - t38*t50;
    const double t53 = t18*t46 - t19*t52 - t26*t51 - t36*t50;
    const double t54 = t11*t45 - t12*t53 - t16*t52 - t24*t51 - t34*t50;
    const double t55 = -t32*t50 + t43*t5 - t6*t54 - t9*t53 - t14*t52 - t22*t51;
    const double o0 = t55;
    const double o1 = t54;
    const double o2 = t53;
    const double o3 = t52;
    const double o4 = t51;
    const double o5 = t50;
    const double t56 = -pd[111]*t55 - pd[120]*t54 - pd[129]*t53 + pd[302]*x[6];
    const double o6 = t56;
    const double t57 = -pd[112]*t55 - pd[121]*t54 - pd[130]*t53 + pd[301]*x[7];
    const double o7 = t57;
    const double t58 = -pd[113]*t55 - pd[122]*t54 - pd[131]*t53 + pd[300]*x[8];
    const double o8 = t58;
    const double t59 = -pd[114]*t55 - pd[123]*t54 - pd[132]*t53 - pd[138]*t52 - pd[144]*t51 - pd[150]*t50 + pd[161]*x[9];
    const double o9 = t59;
    const double t60 = -pd[115]*t55 - pd[124]*t54 - pd[133]*t53 - pd[139]*t52 - pd[145]*t51 - pd[151]*t50 + pd[160]*x[10];
    const double o10 = t60;
    const double t61 = -pd[116]*t55 - pd[125]*t54 - pd[134]*t53 - pd[140]*t52 - pd[146]*t51 - pd[152]*t50 + pd[159]*x[11];
    const double o11 = t61;
    const double t62 = -pd[117]*t55 - pd[126]*t54 - pd[135]*t53 - pd[141]*t52 - pd[147]*t51 - pd[153]*t50 + pd[158]*x[12];
    const double o12 = t62;
    const double t63 = -pd[118]*t55 - pd[127]*t54 - pd[136]*t53 - pd[142]*t52 - pd[148]*t51 - pd[154]*t50 + pd[157]*x[13];
    const double o13 = t63;
    const double t64 = -pd[119]*t55 - pd[128]*t54 - pd[137]*t53 - pd[143]*t52 - pd[149]*t51 - pd[155]*t50 + pd[156]*x[14];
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
    const double t15 = (p[25]*p[25]);
    const double t16 = (p[37]*p[37]);
    const double t17 = cos(p[21]);
    const double t18 = -p[14]*p[12] + p[15]*p[11];
    const double t19 = sin(p[21]);
    const double t20 = p[10]*t19 + t17*t18;
    const double t21 = (t20*t20);
    const double t22 = cos(p[33]);
    const double t23 = -p[26]*p[24] + p[27]*p[23];
    const double t24 = sin(p[33]);
    const double t25 = p[22]*t24 + t22*t23;
    const double t26 = (t25*t25);
    const double t27 = cos(p[45]);
    const double t28 = -p[38]*p[36] + p[39]*p[35];
    const double t29 = sin(p[45]);
    const double t30 = p[34]*t29 + t27*t28;
    const double t31 = (t30*t30);
    const double t32 = p[10]*t17 - t19*t18;
    const double t33 = (t32*t32);
    const double t34 = p[22]*t22 - t24*t23;
    const double t35 = (t34*t34);
    const double t36 = p[34]*t27 - t29*t28;
    const double t37 = (t36*t36);
    const double t38 = 1.0/p[56];
    const double t39 = p[53]*p[51] - p[54]*p[50];
    const double t40 = t38*t39;
    const double t41 = (p[56]*p[56]*p[56]);
    const double t42 = 0.33333333333333333*t41*p[55];
    const double t43 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t44 = t3*(t43*t43);
    const double t45 = p[46]*t38;
    const double t46 = p[47]*t38;
    const double t47 = p[48]*t38;
    const double t48 = t45*p[49] + t46*p[50] + t47*p[51];
    const double t49 = (p[56]*p[56])*p[55];
    const double t50 = t3*(t48*t48) + t49*t48;
    const double t51 = t42 + 1.0*t44 + 1.0*t50;
    const double t52 = t3*x[15];
    const double t53 = 0.7829917560396258*t52;
    const double t54 = t3*x[16];
    const double t55 = 0.4339358951107193*t54;
    const double t56 = -p[52]*p[51] + p[54]*p[49];
    const double t57 = p[52]*p[50] - p[53]*p[49];
    const double t58 = t45*t39 + t46*t56 + t47*t57;
    const double t59 = t58*t4;
    const double t60 = -t53*t43 - t55*t43 - t59*t43;
    const double t61 = 0.5*t49;
    const double t62 = 0.5688257437099108*t49;
    const double t63 = t3*t48;
    const double t64 = 0.7829917560396258*t63;
    const double t65 = 0.09076678688638697*t49;
    const double t66 = 0.4339358951107193*t63;
    const double t67 = -t58*t61 - t59*t48 - t62*x[15] - t64*x[15] - t65*x[16] - t66*x[16];
    const double t68 = t38*p[49];
    const double t69 = 1.5659835120792516*t52*t58 + 0.8678717902214386*t54*t58;
    const double t70 = (t58*t58)*t3 + t3*(x[15]*x[15]) + t3*(x[16]*x[16]);
    const double t71 = 1.0*t44 + 1.0*t70 + t69;
    const double t72 = t4*t48;
    const double t73 = -t61*t43 - t72*t43;
    const double t74 = 1.0/p[68];
    const double t75 = p[65]*p[63] - p[66]*p[62];
    const double t76 = t74*t75;
    const double t77 = (p[68]*p[68]*p[68]);
    const double t78 = 0.33333333333333333*t77*p[67];
    const double t79 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t80 = t7*(t79*t79);
    const double t81 = p[58]*t74;
    const double t82 = p[59]*t74;
    const double t83 = p[60]*t74;
    const double t84 = t81*p[61] + t82*p[62] + t83*p[63];
    const double t85 = (p[68]*p[68])*p[67];
    const double t86 = t7*(t84*t84) + t85*t84;
    const double t87 = t78 + 1.0*t80 + 1.0*t86;
    const double t88 = t7*x[17];
    const double t89 = 0.7829917560396258*t88;
    const double t90 = t7*x[18];
    const double t91 = 0.4339358951107193*t90;
    const double t92 = -p[64]*p[63] + p[66]*p[61];
    const double t93 = p[64]*p[62] - p[65]*p[61];
    const double t94 = t81*t75 + t82*t92 + t83*t93;
    const double t95 = t94*t8;
    const double t96 = -t89*t79 - t91*t79 - t95*t79;
    const double t97 = 0.5*t85;
    const double t98 = 0.5688257437099108*t85;
    const double t99 = t7*t84;
    const double t100 = 0.7829917560396258*t99;
    const double t101 = 0.09076678688638697*t85;
    const double t102 = 0.4339358951107193*t99;
    const double t103 = -t94*t97 - t95*t84 - t98*x[17] - t100*x[17] - t101*x[18] - t102*x[18];
    const double t104 = t74*p[61];
    const double t105 = 1.5659835120792516*t88*t94 + 0.8678717902214386*t90*t94;
    const double t106 = (t94*t94)*t7 + t7*(x[17]*x[17]) + t7*(x[18]*x[18]);
    const double t107 = 1.0*t80 + 1.0*t106 + t105;
    const double t108 = t8*t84;
    const double t109 = -t97*t79 - t108*t79;
    const double t110 = 1.0/p[80];
    const double t111 = p[77]*p[75] - p[78]*p[74];
    const double t112 = t110*t111;
    const double t113 = (p[80]*p[80]*p[80]);
    const double t114 = 0.33333333333333333*t113*p[79];
    const double t115 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t116 = t11*(t115*t115);
    const double t117 = p[70]*t110;
    const double t118 = p[71]*t110;
    const double t119 = p[72]*t110;
    const double t120 = t117*p[73] + t118*p[74] + t119*p[75];
    const double t121 = (p[80]*p[80])*p[79];
    const double t122 = t11*(t120*t120) + t121*t120;
    const double t123 = t114 + 1.0*t116 + 1.0*t122;
    const double t124 = t11*x[19];
    const double t125 = 0.7829917560396258*t124;
    const double t126 = t11*x[20];
    const double t127 = 0.4339358951107193*t126;
    const double t128 = -p[76]*p[75] + p[78]*p[73];
    const double t129 = p[76]*p[74] - p[77]*p[73];
    const double t130 = t117*t111 + t118*t128 + t119*t129;
    const double t131 = t130*t12;
    const double t132 = -t125*t115 - t127*t115 - t131*t115;
    const double t133 = 0.5*t121;
    const double t134 = 0.5688257437099108*t121;
    const double t135 = t11*t120;
    const double t136 = 0.7829917560396258*t135;
    const double t137 = 0.09076678688638697*t121;
    const double t138 = 0.4339358951107193*t135;
    const double t139 = -t130*t133 - t131*t120 - t134*x[19] - t136*x[19] - t137*x[20] - t138*x[20];
    const double t140 = t110*p[73];
    const double t141 = 1.5659835120792516*t124*t130 + 0.8678717902214386*t126*t130;
    const double t142 = (t130*t130)*t11 + t11*(x[19]*x[19]) + t11*(x[20]*x[20]);
    const double t143 = 1.0*t116 + 1.0*t142 + t141;
    const double t144 = t12*t120;
    const double t145 = -t133*t115 - t144*t115;
    const double t146 = (p[13]*p[13]);
    const double t147 = t42 + 1.0*t50 + 1.0*t70 + t69;
    const double t148 = t78 + 1.0*t86 + 1.0*t106 + t105;
    const double t149 = t114 + 1.0*t122 + 1.0*t142 + t141;
    const double t150 = p[16]*t32;
    const double t151 = t150;
    const double t152 = 1.0/t0;
    const double t153 = t151*t152;
    const double t154 = 1.0/t14;
    const double t155 = t137 + t138;
    const double t156 = 0.4339358951107193*p[79];
    const double t157 = t115*t156;
    const double t158 = -t157*p[73] + t155*p[76];
    const double t159 = t154*t158;
    const double t160 = 1.0/t1;
    const double t161 = p[28]*t34;
    const double t162 = t161;
    const double t163 = t160*t162;
    const double t164 = p[40]*t36;
    const double t165 = t164;
    const double t166 = 1.0/t2;
    const double t167 = t165*t166;
    const double t168 = t62 + t64;
    const double t169 = 0.7829917560396258*p[55];
    const double t170 = t43*t169;
    const double t171 = -t170*p[49] + t168*p[52];
    const double t172 = 1.0/t5;
    const double t173 = t171*t172;
    const double t174 = t65 + t66;
    const double t175 = 0.4339358951107193*p[55];
    const double t176 = t43*t175;
    const double t177 = -t176*p[49] + t174*p[52];
    const double t178 = 1.0/t6;
    const double t179 = t177*t178;
    const double t180 = t98 + t100;
    const double t181 = 0.7829917560396258*p[67];
    const double t182 = t79*t181;
    const double t183 = -t182*p[61] + t180*p[64];
    const double t184 = 1.0/t9;
    const double t185 = t183*t184;
    const double t186 = t101 + t102;
    const double t187 = 0.4339358951107193*p[67];
    const double t188 = t79*t187;
    const double t189 = -t188*p[61] + t186*p[64];
    const double t190 = 1.0/t10;
    const double t191 = t189*t190;
    const double t192 = t134 + t136;
    const double t193 = 0.7829917560396258*p[79];
    const double t194 = t115*t193;
    const double t195 = -t194*p[73] + t192*p[76];
    const double t196 = 1.0/t13;
    const double t197 = t195*t196;
    const double t198 = p[19]*t146 + p[31]*t15 + p[43]*t16 + p[18]*t33 + p[30]*t35 + p[42]*t37 + p[16]*t33 + p[28]*t35 + p[40]*t37 + p[20]*t21 + p[32]*t26 + p[44]*t31 + p[17]*t21 + p[17]*t146 + p[29]*t15 + p[29]*t26 + p[41]*t16 + p[41]*t31 + p[4] + t40*(t51*t40 + t60*p[52] + t67*t68) + t68*(t40*t67 + t68*t71 + t73*p[52]) + t76*(t87*t76 + t96*p[64] + t103*t104) + t104*(t76*t103 + t104*t107 + t109*p[64]) + t112*(t123*t112 + t132*p[76] + t139*t140) + t140*(t112*t139 + t140*t143 + t145*p[76]) - t151*t153 - t159*t158 - t163*t162 - t165*t167 - t171*t173 - t177*t179 - t183*t185 - t189*t191 - t195*t197 + p[52]*(t40*t60 + t68*t73 + t147*p[52]) + p[64]*(t76*t96 + t104*t109 + t148*p[64]) + p[76]*(t112*t132 + t140*t145 + t149*p[76]);
    if (!(t198 > 0.0) || !isfinite(t198)) return 2;
    const double t199 = t38*t56;
    const double t200 = t38*p[50];
    const double t201 = t51*t199 + t60*p[53] + t67*t200;
    const double t202 = t67*t199 + t73*p[53] + t71*t200;
    const double t203 = t74*t92;
    const double t204 = t74*p[62];
    const double t205 = t87*t203 + t96*p[65] + t103*t204;
    const double t206 = t103*t203 + t109*p[65] + t107*t204;
    const double t207 = t110*t128;
    const double t208 = t110*p[74];
    const double t209 = t123*t207 + t132*p[77] + t139*t208;
    const double t210 = t139*t207 + t145*p[77] + t143*t208;
    const double t211 = t60*t199 + t73*t200 + t147*p[53];
    const double t212 = t96*t203 + t109*t204 + t148*p[65];
    const double t213 = t132*t207 + t145*t208 + t149*p[77];
    const double t214 = (p[14]*p[14]);
    const double t215 = (p[26]*p[26]);
    const double t216 = (p[38]*p[38]);
    const double t217 = p[13]*p[12] - p[15]*p[10];
    const double t218 = p[11]*t19 + t17*t217;
    const double t219 = (t218*t218);
    const double t220 = p[25]*p[24] - p[27]*p[22];
    const double t221 = p[23]*t24 + t22*t220;
    const double t222 = (t221*t221);
    const double t223 = p[37]*p[36] - p[39]*p[34];
    const double t224 = p[35]*t29 + t27*t223;
    const double t225 = (t224*t224);
    const double t226 = p[11]*t17 - t19*t217;
    const double t227 = (t226*t226);
    const double t228 = p[23]*t22 - t24*t220;
    const double t229 = (t228*t228);
    const double t230 = p[35]*t27 - t29*t223;
    const double t231 = (t230*t230);
    const double t232 = p[28]*t228;
    const double t233 = t232;
    const double t234 = t233*t160;
    const double t235 = -t157*p[74] + t155*p[77];
    const double t236 = t154*t235;
    const double t237 = p[30]*t34;
    const double t238 = p[13]*p[14];
    const double t239 = p[25]*p[26];
    const double t240 = p[37]*p[38];
    const double t241 = t20*t218;
    const double t242 = t25*t221;
    const double t243 = t30*t224;
    const double t244 = p[18]*t32;
    const double t245 = p[42]*t36;
    const double t246 = p[16]*t226;
    const double t247 = t246;
    const double t248 = t247*t152;
    const double t249 = p[40]*t230;
    const double t250 = t249;
    const double t251 = t250*t166;
    const double t252 = -t170*p[50] + t168*p[53];
    const double t253 = t252*t172;
    const double t254 = -t176*p[50] + t174*p[53];
    const double t255 = t254*t178;
    const double t256 = -t182*p[62] + t180*p[65];
    const double t257 = t256*t184;
    const double t258 = -t188*p[62] + t186*p[65];
    const double t259 = t258*t190;
    const double t260 = -t194*p[74] + t192*p[77];
    const double t261 = t260*t196;
    const double t262 = p[19]*t238 + p[31]*t239 + p[43]*t240 + p[20]*t241 + p[32]*t242 + p[44]*t243 + p[17]*t238 + p[17]*t241 + p[29]*t239 + p[29]*t242 + p[41]*t240 + p[41]*t243 + p[5] + t40*t201 + t68*t202 + t76*t205 + t161*t228 + t104*t206 + t112*t209 + t140*t210 + t228*t237 + t244*t226 + t245*t230 + t211*p[52] + t212*p[64] + t213*p[76] + t164*t230 + t150*t226 - t151*t248 - t236*t158 - t234*t162 - t165*t251 - t171*t253 - t177*t255 - t183*t257 - t189*t259 - t195*t261;
    const double t263 = 1.0/t198;
    const double t264 = t262*t263;
    const double t265 = p[19]*t214 + p[31]*t215 + p[43]*t216 + p[18]*t227 + p[30]*t229 + p[42]*t231 + p[16]*t227 + p[28]*t229 + p[40]*t231 + p[20]*t219 + p[32]*t222 + p[44]*t225 + p[17]*t214 + p[17]*t219 + p[29]*t215 + p[29]*t222 + p[41]*t216 + p[41]*t225 + p[7] + t199*t201 + t200*t202 + t203*t205 + t204*t206 + t207*t209 + t208*t210 + t211*p[53] + t212*p[65] + t213*p[77] - t233*t234 - t236*t235 - t262*t264 - t250*t251 - t247*t248 - t252*t253 - t254*t255 - t256*t257 - t258*t259 - t260*t261;
    if (!(t265 > 0.0) || !isfinite(t265)) return 2;
    const double t266 = t38*t57;
    const double t267 = t38*p[51];
    const double t268 = t51*t266 + t60*p[54] + t67*t267;
    const double t269 = t67*t266 + t73*p[54] + t71*t267;
    const double t270 = t74*t93;
    const double t271 = t74*p[63];
    const double t272 = t87*t270 + t96*p[66] + t103*t271;
    const double t273 = t103*t270 + t109*p[66] + t107*t271;
    const double t274 = t110*t129;
    const double t275 = t110*p[75];
    const double t276 = t123*t274 + t132*p[78] + t139*t275;
    const double t277 = t139*t274 + t145*p[78] + t143*t275;
    const double t278 = t60*t266 + t73*t267 + t147*p[54];
    const double t279 = t96*t270 + t109*t271 + t148*p[66];
    const double t280 = t132*t274 + t145*t275 + t149*p[78];
    const double t281 = (p[15]*p[15]);
    const double t282 = (p[27]*p[27]);
    const double t283 = (p[39]*p[39]);
    const double t284 = -p[13]*p[11] + p[14]*p[10];
    const double t285 = p[12]*t19 + t17*t284;
    const double t286 = (t285*t285);
    const double t287 = -p[25]*p[23] + p[26]*p[22];
    const double t288 = p[24]*t24 + t22*t287;
    const double t289 = (t288*t288);
    const double t290 = -p[37]*p[35] + p[38]*p[34];
    const double t291 = p[36]*t29 + t27*t290;
    const double t292 = (t291*t291);
    const double t293 = p[12]*t17 - t19*t284;
    const double t294 = (t293*t293);
    const double t295 = p[24]*t22 - t24*t287;
    const double t296 = (t295*t295);
    const double t297 = p[36]*t27 - t29*t290;
    const double t298 = (t297*t297);
    const double t299 = -t157*p[75] + t155*p[78];
    const double t300 = t154*t299;
    const double t301 = p[28]*t295;
    const double t302 = t301*t160;
    const double t303 = p[13]*p[15];
    const double t304 = p[25]*p[27];
    const double t305 = p[37]*p[39];
    const double t306 = t20*t285;
    const double t307 = t25*t288;
    const double t308 = t30*t291;
    const double t309 = p[16]*t293;
    const double t310 = t309*t152;
    const double t311 = p[40]*t297;
    const double t312 = t311*t166;
    const double t313 = -t170*p[51] + t168*p[54];
    const double t314 = t313*t172;
    const double t315 = -t176*p[51] + t174*p[54];
    const double t316 = t315*t178;
    const double t317 = -t182*p[63] + t180*p[66];
    const double t318 = t317*t184;
    const double t319 = -t188*p[63] + t186*p[66];
    const double t320 = t319*t190;
    const double t321 = -t194*p[75] + t192*p[78];
    const double t322 = t321*t196;
    const double t323 = p[19]*t303 + p[31]*t304 + p[43]*t305 + p[20]*t306 + p[32]*t307 + p[44]*t308 + p[17]*t303 + p[17]*t306 + p[29]*t304 + p[29]*t307 + p[41]*t305 + p[41]*t308 + p[6] + t40*t268 + t68*t269 + t76*t272 + t161*t295 + t104*t273 + t112*t276 + t140*t277 + t244*t293 + t237*t295 + t245*t297 + t278*p[52] + t279*p[64] + t280*p[76] + t164*t297 + t150*t293 - t151*t310 - t300*t158 - t302*t162 - t165*t312 - t171*t314 - t177*t316 - t183*t318 - t189*t320 - t195*t322;
    const double t324 = t323*t263;
    const double t325 = p[14]*p[15];
    const double t326 = p[26]*p[27];
    const double t327 = p[38]*p[39];
    const double t328 = t218*t285;
    const double t329 = t221*t288;
    const double t330 = t224*t291;
    const double t331 = p[19]*t325 + p[31]*t326 + p[43]*t327 + p[18]*t226*t293 + p[30]*t228*t295 + p[42]*t230*t297 + p[20]*t328 + p[32]*t329 + p[44]*t330 + p[17]*t325 + p[17]*t328 + p[29]*t326 + p[29]*t329 + p[41]*t327 + p[41]*t330 + p[8] + t232*t295 + t199*t268 + t200*t269 + t203*t272 + t204*t273 + t207*t276 + t208*t277 + t278*p[53] + t279*p[65] + t280*p[77] + t249*t297 + t246*t293 - t233*t302 - t300*t235 - t262*t324 - t250*t312 - t247*t310 - t252*t314 - t254*t316 - t256*t318 - t258*t320 - t260*t322;
    const double t332 = 1.0/t265;
    const double t333 = t331*t332;
    const double t334 = p[19]*t281 + p[31]*t282 + p[43]*t283 + p[18]*t294 + p[30]*t296 + p[42]*t298 + p[16]*t294 + p[28]*t296 + p[40]*t298 + p[20]*t286 + p[32]*t289 + p[44]*t292 + p[17]*t281 + p[17]*t286 + p[29]*t282 + p[29]*t289 + p[41]*t283 + p[41]*t292 + p[9] + t266*t268 + t267*t269 + t270*t272 + t271*t273 + t274*t276 + t275*t277 + t278*p[54] + t279*p[66] + t280*p[78] - t300*t299 - t301*t302 - t323*t324 - t331*t333 - t311*t312 - t313*t314 - t309*t310 - t315*t316 - t317*t318 - t319*t320 - t321*t322;
    if (!(t334 > 0.0) || !isfinite(t334)) return 2;
    const double t335 = -p[0];
    const double t336 = t111*t156;
    const double t337 = t154*t336;
    const double t338 = 1.0*t43*p[55];
    const double t339 = t61 + t72;
    const double t340 = -t339;
    const double t341 = t338*p[49] + t340*p[52];
    const double t342 = t53 + t55 + t59;
    const double t343 = -t338*t39 + t342*p[52];
    const double t344 = 1.0*t79*p[67];
    const double t345 = t97 + t108;
    const double t346 = -t345;
    const double t347 = t344*p[61] + t346*p[64];
    const double t348 = t89 + t91 + t95;
    const double t349 = -t344*t75 + t348*p[64];
    const double t350 = 1.0*t115*p[79];
    const double t351 = t133 + t144;
    const double t352 = -t351;
    const double t353 = t350*p[73] + t352*p[76];
    const double t354 = t125 + t127 + t131;
    const double t355 = -t350*t111 + t354*p[76];
    const double t356 = -t342;
    const double t357 = t40*t339 + t68*t356;
    const double t358 = -t348;
    const double t359 = t76*t345 + t104*t358;
    const double t360 = -t354;
    const double t361 = t112*t351 + t140*t360;
    const double t362 = t169*t39;
    const double t363 = t362*t172;
    const double t364 = t39*t175;
    const double t365 = t364*t178;
    const double t366 = t181*t75;
    const double t367 = t366*t184;
    const double t368 = t75*t187;
    const double t369 = t368*t190;
    const double t370 = t193*t111;
    const double t371 = t370*t196;
    const double t372 = t40*t341 + t68*t343 + t76*t347 + t104*t349 + t112*t353 + t140*t355 + t357*p[52] + t359*p[64] + t361*p[76] - t337*t158 - t171*t363 - t177*t365 - t183*t367 - t189*t369 - t195*t371;
    const double t373 = t372*t263;
    const double t374 = p[3] + t199*t341 + t200*t343 + t203*t347 + t204*t349 + t207*t353 + t208*t355 + t357*p[53] + t359*p[65] + t361*p[77] - t337*t235 - t262*t373 - t252*t363 - t254*t365 - t256*t367 - t258*t369 - t260*t371;
    const double t375 = t374*t332;
    const double t376 = -p[2] + t341*t38*t57 + t347*t74*t93 + t353*t110*t129 + t343*t38*p[51] + t349*t74*p[63] + t355*t110*p[75] + t357*p[54] + t359*p[66] + t361*p[78] - t337*t299 - t323*t373 - t331*t375 - t313*t363 - t315*t365 - t317*t367 - t319*t369 - t321*t371;
    const double t377 = 1.0/t334;
    const double t378 = t376*t377;
    const double t379 = t38*p[55];
    const double t380 = t74*p[67];
    const double t381 = t110*p[79];
    const double t382 = -t335 + 1.0*t379*(t39*t39) + 1.0*t379*(p[49]*p[49]) + 1.0*t380*(t75*t75) + 1.0*t380*(p[61]*p[61]) + 1.0*t381*(t111*t111) + 1.0*t381*(p[73]*p[73]) + 1.0*t3*(p[52]*p[52]) + 1.0*t7*(p[64]*p[64]) + 1.0*t11*(p[76]*p[76]) - t337*t336 - t372*t373 - t374*t375 - t376*t378 - t362*t363 - t364*t365 - t366*t367 - t368*t369 - t370*t371;
    if (!(t382 > 0.0) || !isfinite(t382)) return 2;
    const double t383 = t128*t156;
    const double t384 = t154*t383;
    const double t385 = t338*p[50] + t340*p[53];
    const double t386 = -t338*t56 + t342*p[53];
    const double t387 = t344*p[62] + t346*p[65];
    const double t388 = -t344*t92 + t348*p[65];
    const double t389 = t350*p[74] + t352*p[77];
    const double t390 = -t350*t128 + t354*p[77];
    const double t391 = t199*t339 + t200*t356;
    const double t392 = t203*t345 + t204*t358;
    const double t393 = t207*t351 + t208*t360;
    const double t394 = t169*t56;
    const double t395 = t394*t172;
    const double t396 = t56*t175;
    const double t397 = t396*t178;
    const double t398 = t181*t92;
    const double t399 = t398*t184;
    const double t400 = t92*t187;
    const double t401 = t400*t190;
    const double t402 = t193*t128;
    const double t403 = t402*t196;
    const double t404 = -p[3] + t40*t385 + t68*t386 + t76*t387 + t104*t388 + t112*t389 + t140*t390 + t391*p[52] + t392*p[64] + t393*p[76] - t384*t158 - t171*t395 - t177*t397 - t183*t399 - t189*t401 - t195*t403;
    const double t405 = t404*t263;
    const double t406 = t199*t385 + t200*t386 + t203*t387 + t204*t388 + t207*t389 + t208*t390 + t391*p[53] + t392*p[65] + t393*p[77] - t384*t235 - t262*t405 - t252*t395 - t254*t397 - t256*t399 - t258*t401 - t260*t403;
    const double t407 = t406*t332;
    const double t408 = p[1] + t266*t385 + t267*t386 + t270*t387 + t271*t388 + t274*t389 + t275*t390 + t391*p[54] + t392*p[66] + t393*p[78] - t384*t299 - t323*t405 - t331*t407 - t313*t395 - t315*t397 - t317*t399 - t319*t401 - t321*t403;
    const double t409 = t408*t377;
    const double t410 = t3*p[52];
    const double t411 = t7*p[64];
    const double t412 = t11*p[76];
    const double t413 = t68*p[55];
    const double t414 = t104*p[67];
    const double t415 = t140*p[79];
    const double t416 = t40*p[55];
    const double t417 = t76*p[67];
    const double t418 = t112*p[79];
    const double t419 = 1.0*t410*p[53] + 1.0*t411*p[65] + 1.0*t412*p[77] + 1.0*t413*p[50] + 1.0*t414*p[62] + 1.0*t415*p[74] + 1.0*t416*t56 + 1.0*t417*t92 + 1.0*t418*t128 - t384*t336 - t372*t405 - t374*t407 - t376*t409 - t362*t395 - t364*t397 - t366*t399 - t368*t401 - t370*t403;
    const double t420 = 1.0/t382;
    const double t421 = t419*t420;
    const double t422 = -t335 + 1.0*t379*(t56*t56) + 1.0*t379*(p[50]*p[50]) + 1.0*t380*(t92*t92) + 1.0*t380*(p[62]*p[62]) + 1.0*t381*(t128*t128) + 1.0*t381*(p[74]*p[74]) + 1.0*t3*(p[53]*p[53]) + 1.0*t7*(p[65]*p[65]) + 1.0*t11*(p[77]*p[77]) - t384*t383 - t404*t405 - t406*t407 - t408*t409 - t419*t421 - t394*t395 - t396*t397 - t398*t399 - t400*t401 - t402*t403;
    if (!(t422 > 0.0) || !isfinite(t422)) return 2;
    const double t423 = t129*t156;
    const double t424 = t423*t154;
    const double t425 = t338*p[51] + t340*p[54];
    const double t426 = -t338*t57 + t342*p[54];
    const double t427 = t344*p[63] + t346*p[66];
    const double t428 = -t344*t93 + t348*p[66];
    const double t429 = t350*p[75] + t352*p[78];
    const double t430 = -t350*t129 + t354*p[78];
    const double t431 = t266*t339 + t267*t356;
    const double t432 = t270*t345 + t271*t358;
    const double t433 = t274*t351 + t275*t360;
    const double t434 = t169*t57;
    const double t435 = t434*t172;
    const double t436 = t57*t175;
    const double t437 = t436*t178;
    const double t438 = t181*t93;
    const double t439 = t438*t184;
    const double t440 = t93*t187;
    const double t441 = t440*t190;
    const double t442 = t193*t129;
    const double t443 = t442*t196;
    const double t444 = p[2] + t40*t425 + t68*t426 + t76*t427 + t104*t428 + t112*t429 + t140*t430 + t431*p[52] + t432*p[64] + t433*p[76] - t424*t158 - t171*t435 - t177*t437 - t183*t439 - t189*t441 - t195*t443;
    const double t445 = t444*t263;
    const double t446 = -p[1] + t199*t425 + t200*t426 + t203*t427 + t204*t428 + t207*t429 + t208*t430 + t431*p[53] + t432*p[65] + t433*p[77] - t424*t235 - t262*t445 - t252*t435 - t254*t437 - t256*t439 - t258*t441 - t260*t443;
    const double t447 = t446*t332;
    const double t448 = t266*t425 + t267*t426 + t270*t427 + t271*t428 + t274*t429 + t275*t430 + t431*p[54] + t432*p[66] + t433*p[78] - t424*t299 - t323*t445 - t331*t447 - t313*t435 - t315*t437 - t317*t439 - t319*t441 - t321*t443;
    const double t449 = t448*t377;
    const double t450 = 1.0*t410*p[54] + 1.0*t411*p[66] + 1.0*t412*p[78] + 1.0*t413*p[51] + 1.0*t414*p[63] + 1.0*t415*p[75] + 1.0*t416*t57 + 1.0*t417*t93 + 1.0*t418*t129 - t424*t336 - t372*t445 - t374*t447 - t376*t449 - t362*t435 - t364*t437 - t366*t439 - t368*t441 - t370*t443;
    const double t451 = t450*t420;
    const double t452 = 1.0*t199*t57*p[55] + 1.0*t200*p[51]*p[55] + 1.0*t203*t93*p[67] + 1.0*t204*p[63]*p[67] + 1.0*t207*t129*p[79] + 1.0*t208*p[75]*p[79] + 1.0*t3*p[53]*p[54] + 1.0*t7*p[65]*p[66] + 1.0*t11*p[77]*p[78] - t424*t383 - t404*t445 - t406*t447 - t408*t449 - t419*t451 - t394*t435 - t396*t437 - t398*t439 - t400*t441 - t402*t443;
    const double t453 = 1.0/t422;
    const double t454 = t452*t453;
    const double t455 = -t335 + 1.0*t379*(t57*t57) + 1.0*t379*(p[51]*p[51]) + 1.0*t380*(t93*t93) + 1.0*t380*(p[63]*p[63]) + 1.0*t381*(t129*t129) + 1.0*t381*(p[75]*p[75]) + 1.0*t3*(p[54]*p[54]) + 1.0*t7*(p[66]*p[66]) + 1.0*t11*(p[78]*p[78]) - t423*t424 - t444*t445 - t446*t447 - t448*t449 - t450*t451 - t452*t454 - t434*t435 - t436*t437 - t438*t439 - t440*t441 - t442*t443;
    if (!(t455 > 0.0) || !isfinite(t455)) return 2;
    const double t456 = -t159*x[14] - t163*x[7] - t167*x[8] - t173*x[9] - t179*x[10] - t153*x[6] - t185*x[11] - t191*x[12] - t197*x[13] + x[0];
    const double t457 = -t236*x[14] - t264*t456 - t234*x[7] - t251*x[8] - t253*x[9] - t255*x[10] - t248*x[6] - t257*x[11] - t259*x[12] - t261*x[13] + x[1];
    const double t458 = -t300*x[14] - t324*t456 - t333*t457 - t302*x[7] - t312*x[8] - t314*x[9] - t316*x[10] - t318*x[11] - t310*x[6] - t320*x[12] - t322*x[13] + x[2];
    const double t459 = -t337*x[14] - t373*t456 - t375*t457 - t378*t458 - t363*x[9] - t365*x[10] - t367*x[11] - t369*x[12] - t371*x[13] + x[3];
    const double t460 = -t384*x[14] - t405*t456 - t407*t457 - t409*t458 - t421*t459 - t395*x[9] - t397*x[10] - t399*x[11] - t401*x[12] - t403*x[13] + x[4];
    const double t461 = 1.0/t455;
    const double t462 = -t424*x[14] - t445*t456 - t447*t457 - t449*t458 - t451*t459 - t454*t460 - t435*x[9] - t437*x[10] - t439*x[11] - t441*x[12] - t443*x[13] + x[5];
    const double t463 = t461*t462;
    const double t464 = t453*t460 - t454*t463;
    const double t465 = t420*t459 - t421*t464 - t451*t463;
    const double t466 = t377*t458 - t378*t465 - t409*t464 - t449*t463;
    const double t467 = t332*t457 - t333*t466 - t375*t465 - t407*t464 - t447*t463;
    const double o0 = u[0] + x[1]*t466 - x[2]*t467 + x[4]*t463 - x[5]*t464;
    const double t468 = t263*t456 - t264*t467 - t324*t466 - t373*t465 - t405*t464 - t445*t463;
    const double o1 = u[1] - x[0]*t466 + x[2]*t468 - x[3]*t463 + x[5]*t465;
    const double o2 = u[2] + x[0]*t467 - x[1]*t468 + x[3]*t464 - x[4]*t465;
    const double o3 = u[3] - t467*x[5] + t466*x[4];
    const double o4 = u[4] + t468*x[5] - t466*x[3];
    const double o5 = u[5] - t468*x[4] + t467*x[3];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t469 = p[52]*t468 + p[53]*t467 + p[54]*t466;
    const double t470 = t3*(t68*t465 + t200*t464 + t267*t463);
    const double t471 = p[52]*t465 + p[53]*t464 + p[54]*t463;
    const double t472 = t68*t468 + t200*t467 + t267*t466;
    const double t473 = -t469*t470 + t471*t472*p[56]*p[55];
    const double t474 = t40*t468 + t199*t467 + t266*t466;
    const double t475 = t3*t43;
    const double t476 = -t470 - t474*t475;
    const double t477 = t58*t3;
    const double t478 = 2.0*t52 + 1.5659835120792516*t477;
    const double t479 = t3*t471;
    const double t480 = -t168;
    const double t481 = t469*t475;
    const double t482 = p[57]/t41;
    const double o9 = -12.362363368326191*t482*x[15] + (1.0/2.0)*t469*(t469*t478 + 0.7829917560396258*t476) + (1.0/2.0)*t472*(t472*t478 + t474*t480 + 0.7829917560396258*t479) + 0.3914958780198129*t473 + (1.0/2.0)*t474*(t472*t480 - 0.7829917560396258*t481);
    const double t483 = 2.0*t54 + 0.8678717902214386*t477;
    const double t484 = -t174;
    const double o10 = -485.51881851337106*t482*x[16] + (1.0/2.0)*t469*(t469*t483 + 0.4339358951107193*t476) + (1.0/2.0)*t472*(t472*t483 + t474*t484 + 0.4339358951107193*t479) + 0.21696794755535965*t473 + (1.0/2.0)*t474*(t472*t484 - 0.4339358951107193*t481);
    const double t485 = p[64]*t468 + p[65]*t467 + p[66]*t466;
    const double t486 = t7*(t104*t465 + t204*t464 + t271*t463);
    const double t487 = p[64]*t465 + p[65]*t464 + p[66]*t463;
    const double t488 = t104*t468 + t204*t467 + t271*t466;
    const double t489 = -t485*t486 + t487*t488*p[68]*p[67];
    const double t490 = t76*t468 + t203*t467 + t270*t466;
    const double t491 = t7*t79;
    const double t492 = -t486 - t490*t491;
    const double t493 = t94*t7;
    const double t494 = 2.0*t88 + 1.5659835120792516*t493;
    const double t495 = t487*t7;
    const double t496 = -t180;
    const double t497 = t485*t491;
    const double t498 = p[69]/t77;
    const double o11 = -12.362363368326191*t498*x[17] + (1.0/2.0)*t485*(t485*t494 + 0.7829917560396258*t492) + (1.0/2.0)*t488*(t488*t494 + t490*t496 + 0.7829917560396258*t495) + 0.3914958780198129*t489 + (1.0/2.0)*t490*(t488*t496 - 0.7829917560396258*t497);
    const double t499 = 2.0*t90 + 0.8678717902214386*t493;
    const double t500 = -t186;
    const double o12 = -485.51881851337106*t498*x[18] + (1.0/2.0)*t485*(t485*t499 + 0.4339358951107193*t492) + (1.0/2.0)*t488*(t488*t499 + t490*t500 + 0.4339358951107193*t495) + 0.21696794755535965*t489 + (1.0/2.0)*t490*(t488*t500 - 0.4339358951107193*t497);
    const double t501 = p[76]*t468 + p[77]*t467 + p[78]*t466;
    const double t502 = t11*(t140*t465 + t208*t464 + t275*t463);
    const double t503 = p[76]*t465 + p[77]*t464 + p[78]*t463;
    const double t504 = t140*t468 + t208*t467 + t275*t466;
    const double t505 = -t501*t502 + t503*t504*p[80]*p[79];
    const double t506 = t112*t468 + t207*t467 + t274*t466;
    const double t507 = t11*t115;
    const double t508 = -t502 - t506*t507;
    const double t509 = t130*t11;
    const double t510 = 2.0*t124 + 1.5659835120792516*t509;
    const double t511 = t503*t11;
    const double t512 = -t192;
    const double t513 = t501*t507;
    const double t514 = p[81]/t113;
    const double o13 = -12.362363368326191*t514*x[19] + (1.0/2.0)*t501*(t501*t510 + 0.7829917560396258*t508) + (1.0/2.0)*t504*(t504*t510 + t506*t512 + 0.7829917560396258*t511) + 0.3914958780198129*t505 + (1.0/2.0)*t506*(t504*t512 - 0.7829917560396258*t513);
    const double t515 = 2.0*t126 + 0.8678717902214386*t509;
    const double t516 = -t155;
    const double o14 = -485.51881851337106*t514*x[20] + (1.0/2.0)*t501*(t501*t515 + 0.4339358951107193*t508) + (1.0/2.0)*t504*(t504*t515 + t506*t516 + 0.4339358951107193*t511) + 0.21696794755535965*t505 + (1.0/2.0)*t506*(t504*t516 - 0.4339358951107193*t513);
    const double t517 = t172*x[9] - t173*t468 - t253*t467 - t314*t466 - t363*t465 - t395*t464 - t435*t463;
    const double o15 = t517;
    const double t518 = t178*x[10] - t179*t468 - t255*t467 - t316*t466 - t365*t465 - t397*t464 - t437*t463;
    const double o16 = t518;
    const double t519 = t184*x[11] - t185*t468 - t257*t467 - t318*t466 - t367*t465 - t399*t464 - t439*t463;
    const double o17 = t519;
    const double t520 = t190*x[12] - t191*t468 - t259*t467 - t320*t466 - t369*t465 - t401*t464 - t441*t463;
    const double o18 = t520;
    const double t521 = t196*x[13] - t197*t468 - t261*t467 - t322*t466 - t371*t465 - t403*t464 - t443*t463;
    const double o19 = t521;
    const double t522 = t154*x[14] - t159*t468 - t236*t467 - t300*t466 - t337*t465 - t384*t464 - t424*t463;
    const double o20 = t522;
    const double o21 = (1.0/2.0)*(-t468*x[22] - t467*x[23] - t466*x[24]);
    const double o22 = (1.0/2.0)*(t468*x[21] - t467*x[24] + t466*x[23]);
    const double o23 = (1.0/2.0)*(t468*x[24] + t467*x[21] - t466*x[22]);
    const double o24 = (1.0/2.0)*(-t468*x[23] + t467*x[22] + t466*x[21]);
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
    const double a0 = cos(p[21]);
    const double a1 = sin(p[21]);
    const double a2 = -p[14]*p[12] + p[15]*p[11];
    const double a3 = a0*p[10] - a1*a2;
    const double a4 = p[16]*a3;
    const double a5 = p[13]*p[12] - p[15]*p[10];
    const double a6 = a0*p[11] - a1*a5;
    const double a7 = p[16]*a6;
    const double a8 = -p[13]*p[11] + p[14]*p[10];
    const double a9 = a0*p[12] - a1*a8;
    const double a10 = cos(p[33]);
    const double a11 = sin(p[33]);
    const double a12 = -p[26]*p[24] + p[27]*p[23];
    const double a13 = a10*p[22] - a11*a12;
    const double a14 = p[28]*a13;
    const double a15 = p[25]*p[24] - p[27]*p[22];
    const double a16 = a10*p[23] - a11*a15;
    const double a17 = p[28]*a16;
    const double a18 = -p[25]*p[23] + p[26]*p[22];
    const double a19 = a10*p[24] - a11*a18;
    const double a20 = cos(p[45]);
    const double a21 = sin(p[45]);
    const double a22 = -p[38]*p[36] + p[39]*p[35];
    const double a23 = a20*p[34] - a21*a22;
    const double a24 = p[40]*a23;
    const double a25 = p[37]*p[36] - p[39]*p[34];
    const double a26 = a20*p[35] - a21*a25;
    const double a27 = p[40]*a26;
    const double a28 = -p[37]*p[35] + p[38]*p[34];
    const double a29 = a20*p[36] - a21*a28;
    const double a30 = p[56]*p[55];
    const double a31 = 1.0*a30;
    const double a32 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double a33 = 0.7829917560396258*p[55];
    const double a34 = a32*a33;
    const double a35 = (p[56]*p[56])*p[55];
    const double a36 = 0.5688257437099108*a35;
    const double a37 = 1.0/p[56];
    const double a38 = a37*p[46];
    const double a39 = a37*p[47];
    const double a40 = a37*p[48];
    const double a41 = a38*p[49] + a39*p[50] + a40*p[51];
    const double a42 = a30*a41;
    const double a43 = 0.7829917560396258*a42;
    const double a44 = a36 + a43;
    const double a45 = p[53]*p[51] - p[54]*p[50];
    const double a46 = -p[52]*p[51] + p[54]*p[49];
    const double a47 = p[52]*p[50] - p[53]*p[49];
    const double a48 = 0.4339358951107193*p[55];
    const double a49 = a32*a48;
    const double a50 = 0.09076678688638697*a35;
    const double a51 = 0.4339358951107193*a42;
    const double a52 = a50 + a51;
    const double a53 = p[68]*p[67];
    const double a54 = 1.0*a53;
    const double a55 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a56 = 0.7829917560396258*p[67];
    const double a57 = a55*a56;
    const double a58 = (p[68]*p[68])*p[67];
    const double a59 = 0.5688257437099108*a58;
    const double a60 = 1.0/p[68];
    const double a61 = a60*p[58];
    const double a62 = a60*p[59];
    const double a63 = a60*p[60];
    const double a64 = a61*p[61] + a62*p[62] + a63*p[63];
    const double a65 = a53*a64;
    const double a66 = 0.7829917560396258*a65;
    const double a67 = a59 + a66;
    const double a68 = p[65]*p[63] - p[66]*p[62];
    const double a69 = -p[64]*p[63] + p[66]*p[61];
    const double a70 = p[64]*p[62] - p[65]*p[61];
    const double a71 = 0.4339358951107193*p[67];
    const double a72 = a55*a71;
    const double a73 = 0.09076678688638697*a58;
    const double a74 = 0.4339358951107193*a65;
    const double a75 = a73 + a74;
    const double a76 = p[80]*p[79];
    const double a77 = 1.0*a76;
    const double a78 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a79 = 0.7829917560396258*p[79];
    const double a80 = a78*a79;
    const double a81 = (p[80]*p[80])*p[79];
    const double a82 = 0.5688257437099108*a81;
    const double a83 = 1.0/p[80];
    const double a84 = a83*p[70];
    const double a85 = a83*p[71];
    const double a86 = a83*p[72];
    const double a87 = a84*p[73] + a85*p[74] + a86*p[75];
    const double a88 = a76*a87;
    const double a89 = 0.7829917560396258*a88;
    const double a90 = a82 + a89;
    const double a91 = p[77]*p[75] - p[78]*p[74];
    const double a92 = -p[76]*p[75] + p[78]*p[73];
    const double a93 = p[76]*p[74] - p[77]*p[73];
    const double a94 = 0.4339358951107193*p[79];
    const double a95 = a78*a94;
    const double a96 = 0.09076678688638697*a81;
    const double a97 = 0.4339358951107193*a88;
    const double a98 = a96 + a97;
    const double a99 = (p[13]*p[13]);
    const double a100 = (p[25]*p[25]);
    const double a101 = (p[37]*p[37]);
    const double a102 = a0*a2 + a1*p[10];
    const double a103 = (a102*a102);
    const double a104 = a10*a12 + a11*p[22];
    const double a105 = (a104*a104);
    const double a106 = a20*a22 + a21*p[34];
    const double a107 = (a106*a106);
    const double a108 = (a3*a3);
    const double a109 = (a13*a13);
    const double a110 = (a23*a23);
    const double a111 = a31*(a32*a32);
    const double a112 = a31*(a41*a41) + 1.0*a35*a41 + 0.33333333333333333*(p[56]*p[56]*p[56])*p[55];
    const double a113 = a111 + a112;
    const double a114 = a37*a45;
    const double a115 = a30*x[15];
    const double a116 = 0.7829917560396258*a115;
    const double a117 = a30*x[16];
    const double a118 = 0.4339358951107193*a117;
    const double a119 = a38*a45 + a39*a46 + a40*a47;
    const double a120 = a119*a31;
    const double a121 = -(a116*a32 + a118*a32 + a120*a32);
    const double a122 = 0.5*a35;
    const double a123 = -(a119*a122 + a120*a41 + a36*x[15] + a43*x[15] + a50*x[16] + a51*x[16]);
    const double a124 = a37*p[49];
    const double a125 = a54*(a55*a55);
    const double a126 = a54*(a64*a64) + 1.0*a58*a64 + 0.33333333333333333*(p[68]*p[68]*p[68])*p[67];
    const double a127 = a125 + a126;
    const double a128 = a60*a68;
    const double a129 = a53*x[17];
    const double a130 = 0.7829917560396258*a129;
    const double a131 = a53*x[18];
    const double a132 = 0.4339358951107193*a131;
    const double a133 = a61*a68 + a62*a69 + a63*a70;
    const double a134 = a133*a54;
    const double a135 = -(a130*a55 + a132*a55 + a134*a55);
    const double a136 = 0.5*a58;
    const double a137 = -(a133*a136 + a134*a64 + a59*x[17] + a66*x[17] + a73*x[18] + a74*x[18]);
    const double a138 = a60*p[61];
    const double a139 = a77*(a78*a78);
    const double a140 = a77*(a87*a87) + 1.0*a81*a87 + 0.33333333333333333*(p[80]*p[80]*p[80])*p[79];
    const double a141 = a139 + a140;
    const double a142 = a83*a91;
    const double a143 = a76*x[19];
    const double a144 = 0.7829917560396258*a143;
    const double a145 = a76*x[20];
    const double a146 = 0.4339358951107193*a145;
    const double a147 = a84*a91 + a85*a92 + a86*a93;
    const double a148 = a147*a77;
    const double a149 = -(a144*a78 + a146*a78 + a148*a78);
    const double a150 = 0.5*a81;
    const double a151 = -(a147*a150 + a148*a87 + a82*x[19] + a89*x[19] + a96*x[20] + a97*x[20]);
    const double a152 = a83*p[73];
    const double a153 = a31*a41;
    const double a154 = -(a122*a32 + a153*a32);
    const double a155 = 1.5659835120792516*a115*a119 + 0.8678717902214386*a117*a119 + (a119*a119)*a31 + a31*(x[15]*x[15]) + a31*(x[16]*x[16]);
    const double a156 = a112 + a155;
    const double a157 = a54*a64;
    const double a158 = -(a136*a55 + a157*a55);
    const double a159 = 1.5659835120792516*a129*a133 + 0.8678717902214386*a131*a133 + (a133*a133)*a54 + a54*(x[17]*x[17]) + a54*(x[18]*x[18]);
    const double a160 = a126 + a159;
    const double a161 = a77*a87;
    const double a162 = -(a150*a78 + a161*a78);
    const double a163 = 1.5659835120792516*a143*a147 + 0.8678717902214386*a145*a147 + (a147*a147)*a77 + a77*(x[19]*x[19]) + a77*(x[20]*x[20]);
    const double a164 = a140 + a163;
    const double a165 = a111 + a155;
    const double a166 = a125 + a159;
    const double a167 = a139 + a163;
    const double a168 = p[13]*p[14];
    const double a169 = p[25]*p[26];
    const double a170 = p[37]*p[38];
    const double a171 = a0*a5 + a1*p[11];
    const double a172 = a102*a171;
    const double a173 = a10*a15 + a11*p[23];
    const double a174 = a104*a173;
    const double a175 = a20*a25 + a21*p[35];
    const double a176 = a106*a175;
    const double a177 = p[18]*a3;
    const double a178 = p[30]*a13;
    const double a179 = p[42]*a23;
    const double a180 = a37*a46;
    const double a181 = a37*p[50];
    const double a182 = a113*a180 + a121*p[53] + a123*a181;
    const double a183 = a60*a69;
    const double a184 = a60*p[62];
    const double a185 = a127*a183 + a135*p[65] + a137*a184;
    const double a186 = a83*a92;
    const double a187 = a83*p[74];
    const double a188 = a141*a186 + a149*p[77] + a151*a187;
    const double a189 = a121*a180 + a154*a181 + a156*p[53];
    const double a190 = a135*a183 + a158*a184 + a160*p[65];
    const double a191 = a149*a186 + a162*a187 + a164*p[77];
    const double a192 = a123*a180 + a154*p[53] + a165*a181;
    const double a193 = a137*a183 + a158*p[65] + a166*a184;
    const double a194 = a151*a186 + a162*p[77] + a167*a187;
    const double a195 = p[13]*p[15];
    const double a196 = p[25]*p[27];
    const double a197 = p[37]*p[39];
    const double a198 = a0*a8 + a1*p[12];
    const double a199 = a102*a198;
    const double a200 = a10*a18 + a11*p[24];
    const double a201 = a104*a200;
    const double a202 = a20*a28 + a21*p[36];
    const double a203 = a106*a202;
    const double a204 = a37*a47;
    const double a205 = a37*p[51];
    const double a206 = a113*a204 + a121*p[54] + a123*a205;
    const double a207 = a60*a70;
    const double a208 = a60*p[63];
    const double a209 = a127*a207 + a135*p[66] + a137*a208;
    const double a210 = a83*a93;
    const double a211 = a83*p[75];
    const double a212 = a141*a210 + a149*p[78] + a151*a211;
    const double a213 = a121*a204 + a154*a205 + a156*p[54];
    const double a214 = a135*a207 + a158*a208 + a160*p[66];
    const double a215 = a149*a210 + a162*a211 + a164*p[78];
    const double a216 = a123*a204 + a154*p[54] + a165*a205;
    const double a217 = a137*a207 + a158*p[66] + a166*a208;
    const double a218 = a151*a210 + a162*p[78] + a167*a211;
    const double a219 = 1.0*p[55];
    const double a220 = a219*a32;
    const double a221 = a122 + a153;
    const double a222 = -a221;
    const double a223 = a220*p[49] + a222*p[52];
    const double a224 = 1.0*p[67];
    const double a225 = a224*a55;
    const double a226 = a136 + a157;
    const double a227 = -a226;
    const double a228 = a225*p[61] + a227*p[64];
    const double a229 = 1.0*p[79];
    const double a230 = a229*a78;
    const double a231 = a150 + a161;
    const double a232 = -a231;
    const double a233 = a230*p[73] + a232*p[76];
    const double a234 = a116 + a118 + a120;
    const double a235 = -a220*a45 + a234*p[52];
    const double a236 = a130 + a132 + a134;
    const double a237 = -a225*a68 + a236*p[64];
    const double a238 = a144 + a146 + a148;
    const double a239 = -a230*a91 + a238*p[76];
    const double a240 = -a234;
    const double a241 = a114*a221 + a124*a240;
    const double a242 = -a236;
    const double a243 = a128*a226 + a138*a242;
    const double a244 = -a238;
    const double a245 = a142*a231 + a152*a244;
    const double a246 = a220*p[50] + a222*p[53];
    const double a247 = a225*p[62] + a227*p[65];
    const double a248 = a230*p[74] + a232*p[77];
    const double a249 = -a220*a46 + a234*p[53];
    const double a250 = -a225*a69 + a236*p[65];
    const double a251 = -a230*a92 + a238*p[77];
    const double a252 = a180*a221 + a181*a240;
    const double a253 = a183*a226 + a184*a242;
    const double a254 = a186*a231 + a187*a244;
    const double a255 = a220*p[51] + a222*p[54];
    const double a256 = a225*p[63] + a227*p[66];
    const double a257 = a230*p[75] + a232*p[78];
    const double a258 = -a220*a47 + a234*p[54];
    const double a259 = -a225*a70 + a236*p[66];
    const double a260 = -a230*a93 + a238*p[78];
    const double a261 = a204*a221 + a205*a240;
    const double a262 = a207*a226 + a208*a242;
    const double a263 = a210*a231 + a211*a244;
    const double a264 = (p[14]*p[14]);
    const double a265 = (p[26]*p[26]);
    const double a266 = (p[38]*p[38]);
    const double a267 = (a171*a171);
    const double a268 = (a173*a173);
    const double a269 = (a175*a175);
    const double a270 = (a6*a6);
    const double a271 = (a16*a16);
    const double a272 = (a26*a26);
    const double a273 = p[14]*p[15];
    const double a274 = p[26]*p[27];
    const double a275 = p[38]*p[39];
    const double a276 = a171*a198;
    const double a277 = a173*a200;
    const double a278 = a175*a202;
    const double a279 = (p[15]*p[15]);
    const double a280 = (p[27]*p[27]);
    const double a281 = (p[39]*p[39]);
    const double a282 = (a198*a198);
    const double a283 = (a200*a200);
    const double a284 = (a202*a202);
    const double a285 = (a9*a9);
    const double a286 = (a19*a19);
    const double a287 = (a29*a29);
    const double a288 = a219*a37;
    const double a289 = a224*a60;
    const double a290 = a229*a83;
    const double a291 = a31*p[52];
    const double a292 = a54*p[64];
    const double a293 = a77*p[76];
    const double a294 = a124*a219;
    const double a295 = a138*a224;
    const double a296 = a152*a229;
    const double a297 = a114*a219;
    const double a298 = a128*a224;
    const double a299 = a142*a229;
    L[0] = p[16];
    L[1] = a4;
    L[2] = a7;
    L[3] = p[16]*a9;
    L[4] = p[28];
    L[5] = a14;
    L[6] = a17;
    L[7] = p[28]*a19;
    L[8] = p[40];
    L[9] = a24;
    L[10] = a27;
    L[11] = p[40]*a29;
    L[12] = a31;
    L[13] = -a34*p[49] + a44*p[52];
    L[14] = -a34*p[50] + a44*p[53];
    L[15] = -a34*p[51] + a44*p[54];
    L[16] = a33*a45;
    L[17] = a33*a46;
    L[18] = a33*a47;
    L[19] = a31;
    L[20] = -a49*p[49] + a52*p[52];
    L[21] = -a49*p[50] + a52*p[53];
    L[22] = -a49*p[51] + a52*p[54];
    L[23] = a45*a48;
    L[24] = a46*a48;
    L[25] = a47*a48;
    L[26] = a54;
    L[27] = -a57*p[61] + a67*p[64];
    L[28] = -a57*p[62] + a67*p[65];
    L[29] = -a57*p[63] + a67*p[66];
    L[30] = a56*a68;
    L[31] = a56*a69;
    L[32] = a56*a70;
    L[33] = a54;
    L[34] = -a72*p[61] + a75*p[64];
    L[35] = -a72*p[62] + a75*p[65];
    L[36] = -a72*p[63] + a75*p[66];
    L[37] = a68*a71;
    L[38] = a69*a71;
    L[39] = a70*a71;
    L[40] = a77;
    L[41] = -a80*p[73] + a90*p[76];
    L[42] = -a80*p[74] + a90*p[77];
    L[43] = -a80*p[75] + a90*p[78];
    L[44] = a79*a91;
    L[45] = a79*a92;
    L[46] = a79*a93;
    L[47] = a77;
    L[48] = -a95*p[73] + a98*p[76];
    L[49] = -a95*p[74] + a98*p[77];
    L[50] = -a95*p[75] + a98*p[78];
    L[51] = a91*a94;
    L[52] = a92*a94;
    L[53] = a93*a94;
    L[54] = p[19]*a99 + p[31]*a100 + p[43]*a101 + p[18]*a108 + p[30]*a109 + p[42]*a110 + p[16]*a108 + p[28]*a109 + p[40]*a110 + p[20]*a103 + p[32]*a105 + p[44]*a107 + p[17]*a103 + p[17]*a99 + p[29]*a100 + p[29]*a105 + p[41]*a101 + p[41]*a107 + p[4] + a114*(a113*a114 + a121*p[52] + a123*a124) + a124*(a114*a123 + a124*a165 + a154*p[52]) + a128*(a127*a128 + a135*p[64] + a137*a138) + a138*(a128*a137 + a138*a166 + a158*p[64]) + a142*(a141*a142 + a149*p[76] + a151*a152) + a152*(a142*a151 + a152*a167 + a162*p[76]) + p[52]*(a114*a121 + a124*a154 + a156*p[52]) + p[64]*(a128*a135 + a138*a158 + a160*p[64]) + p[76]*(a142*a149 + a152*a162 + a164*p[76]);
    L[55] = p[19]*a168 + p[31]*a169 + p[43]*a170 + p[20]*a172 + p[32]*a174 + p[44]*a176 + p[17]*a168 + p[17]*a172 + p[29]*a169 + p[29]*a174 + p[41]*a170 + p[41]*a176 + p[5] + a114*a182 + a124*a192 + a128*a185 + a138*a193 + a14*a16 + a142*a188 + a152*a194 + a16*a178 + a177*a6 + a179*a26 + a189*p[52] + a190*p[64] + a191*p[76] + a24*a26 + a4*a6;
    L[56] = p[19]*a195 + p[31]*a196 + p[43]*a197 + p[20]*a199 + p[32]*a201 + p[44]*a203 + p[17]*a195 + p[17]*a199 + p[29]*a196 + p[29]*a201 + p[41]*a197 + p[41]*a203 + p[6] + a114*a206 + a124*a216 + a128*a209 + a138*a217 + a14*a19 + a142*a212 + a152*a218 + a177*a9 + a178*a19 + a179*a29 + a213*p[52] + a214*p[64] + a215*p[76] + a24*a29 + a4*a9;
    L[57] = a114*a223 + a124*a235 + a128*a228 + a138*a237 + a142*a233 + a152*a239 + a241*p[52] + a243*p[64] + a245*p[76];
    L[58] = a114*a246 + a124*a249 + a128*a247 + a138*a250 + a142*a248 + a152*a251 + a252*p[52] + a253*p[64] + a254*p[76] - p[3];
    L[59] = a114*a255 + a124*a258 + a128*a256 + a138*a259 + a142*a257 + a152*a260 + a261*p[52] + a262*p[64] + a263*p[76] + p[2];
    L[60] = p[19]*a264 + p[31]*a265 + p[43]*a266 + p[18]*a270 + p[30]*a271 + p[42]*a272 + p[16]*a270 + p[28]*a271 + p[40]*a272 + p[20]*a267 + p[32]*a268 + p[44]*a269 + p[17]*a264 + p[17]*a267 + p[29]*a265 + p[29]*a268 + p[41]*a266 + p[41]*a269 + p[7] + a180*a182 + a181*a192 + a183*a185 + a184*a193 + a186*a188 + a187*a194 + a189*p[53] + a190*p[65] + a191*p[77];
    L[61] = p[19]*a273 + p[31]*a274 + p[43]*a275 + p[18]*a6*a9 + p[30]*a16*a19 + p[42]*a26*a29 + p[20]*a276 + p[32]*a277 + p[44]*a278 + p[17]*a273 + p[17]*a276 + p[29]*a274 + p[29]*a277 + p[41]*a275 + p[41]*a278 + p[8] + a17*a19 + a180*a206 + a181*a216 + a183*a209 + a184*a217 + a186*a212 + a187*a218 + a213*p[53] + a214*p[65] + a215*p[77] + a27*a29 + a7*a9;
    L[62] = a180*a223 + a181*a235 + a183*a228 + a184*a237 + a186*a233 + a187*a239 + a241*p[53] + a243*p[65] + a245*p[77] + p[3];
    L[63] = a180*a246 + a181*a249 + a183*a247 + a184*a250 + a186*a248 + a187*a251 + a252*p[53] + a253*p[65] + a254*p[77];
    L[64] = a180*a255 + a181*a258 + a183*a256 + a184*a259 + a186*a257 + a187*a260 + a261*p[53] + a262*p[65] + a263*p[77] - p[1];
    L[65] = p[19]*a279 + p[31]*a280 + p[43]*a281 + p[18]*a285 + p[30]*a286 + p[42]*a287 + p[16]*a285 + p[28]*a286 + p[40]*a287 + p[20]*a282 + p[32]*a283 + p[44]*a284 + p[17]*a279 + p[17]*a282 + p[29]*a280 + p[29]*a283 + p[41]*a281 + p[41]*a284 + p[9] + a204*a206 + a205*a216 + a207*a209 + a208*a217 + a210*a212 + a211*a218 + a213*p[54] + a214*p[66] + a215*p[78];
    L[66] = a204*a223 + a205*a235 + a207*a228 + a208*a237 + a210*a233 + a211*a239 + a241*p[54] + a243*p[66] + a245*p[78] - p[2];
    L[67] = a204*a246 + a205*a249 + a207*a247 + a208*a250 + a210*a248 + a211*a251 + a252*p[54] + a253*p[66] + a254*p[78] + p[1];
    L[68] = a204*a255 + a205*a258 + a207*a256 + a208*a259 + a210*a257 + a211*a260 + a261*p[54] + a262*p[66] + a263*p[78];
    L[69] = a288*(a45*a45) + a288*(p[49]*p[49]) + a289*(a68*a68) + a289*(p[61]*p[61]) + a290*(a91*a91) + a290*(p[73]*p[73]) + a31*(p[52]*p[52]) + a54*(p[64]*p[64]) + a77*(p[76]*p[76]) + p[0];
    L[70] = a291*p[53] + a292*p[65] + a293*p[77] + a294*p[50] + a295*p[62] + a296*p[74] + a297*a46 + a298*a69 + a299*a92;
    L[71] = a291*p[54] + a292*p[66] + a293*p[78] + a294*p[51] + a295*p[63] + a296*p[75] + a297*a47 + a298*a70 + a299*a93;
    L[72] = a288*(a46*a46) + a288*(p[50]*p[50]) + a289*(a69*a69) + a289*(p[62]*p[62]) + a290*(a92*a92) + a290*(p[74]*p[74]) + a31*(p[53]*p[53]) + a54*(p[65]*p[65]) + a77*(p[77]*p[77]) + p[0];
    L[73] = a180*a219*a47 + a181*a219*p[51] + a183*a224*a70 + a184*a224*p[63] + a186*a229*a93 + a187*a229*p[75] + a31*p[53]*p[54] + a54*p[65]*p[66] + a77*p[77]*p[78];
    L[74] = a288*(a47*a47) + a288*(p[51]*p[51]) + a289*(a70*a70) + a289*(p[63]*p[63]) + a290*(a93*a93) + a290*(p[75]*p[75]) + a31*(p[54]*p[54]) + a54*(p[66]*p[66]) + a77*(p[78]*p[78]) + p[0];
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
    const double t0 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t1 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t2 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t3 = sin(p[21]);
    const double t4 = cos(p[21]);
    const double t5 = -p[14]*p[12] + p[15]*p[11];
    const double t6 = p[13]*p[12] - p[15]*p[10];
    const double t7 = -p[13]*p[11] + p[14]*p[10];
    const double t8 = (1.0/2.0)*((vb[0]*(p[10]*t3 + t4*t5) + vb[1]*(p[11]*t3 + t4*t6) + vb[2]*(p[12]*t3 + t4*t7))*(vb[0]*(p[10]*t3 + t4*t5) + vb[1]*(p[11]*t3 + t4*t6) + vb[2]*(p[12]*t3 + t4*t7)));
    const double t9 = sin(p[33]);
    const double t10 = cos(p[33]);
    const double t11 = -p[26]*p[24] + p[27]*p[23];
    const double t12 = p[25]*p[24] - p[27]*p[22];
    const double t13 = -p[25]*p[23] + p[26]*p[22];
    const double t14 = (1.0/2.0)*((vb[0]*(p[22]*t9 + t10*t11) + vb[1]*(p[23]*t9 + t10*t12) + vb[2]*(p[24]*t9 + t10*t13))*(vb[0]*(p[22]*t9 + t10*t11) + vb[1]*(p[23]*t9 + t10*t12) + vb[2]*(p[24]*t9 + t10*t13)));
    const double t15 = sin(p[45]);
    const double t16 = cos(p[45]);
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
    const double t99 = x[15]*t26;
    const double t100 = x[16]*t44;
    const double t101 = p[46]*t40 + p[47]*t41 + p[48]*t42;
    const double t102 = t101*t25;
    const double t103 = t100 + t102 + t99;
    const double t104 = -t103;
    const double t105 = t52*vb[3] + t53*vb[4] + t54*vb[5];
    const double t106 = t105*t49;
    const double t107 = vb[0]*t64 + vb[1]*t65 + vb[2]*t66;
    const double t108 = x[17]*t50;
    const double t109 = x[18]*t68;
    const double t110 = p[58]*t64 + p[59]*t65 + p[60]*t66;
    const double t111 = t110*t49;
    const double t112 = t108 + t109 + t111;
    const double t113 = -t112;
    const double t114 = t76*vb[3] + t77*vb[4] + t78*vb[5];
    const double t115 = t114*t73;
    const double t116 = vb[0]*t88 + vb[1]*t89 + vb[2]*t90;
    const double t117 = x[19]*t74;
    const double t118 = x[20]*t92;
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
    const double t151 = -(x[15]*t36 + x[15]*t38 + x[16]*t45 + x[16]*t46 + t101*t125 + t101*t126);
    const double t152 = -(t108*t56 + t109*t56 + t111*t56);
    const double t153 = t49*(t56*t56);
    const double t154 = (p[68]*p[68]*p[68]);
    const double t155 = 0.33333333333333333*p[67]*t154 + t49*(t61*t61) + 1.0*t59*t61;
    const double t156 = -(x[17]*t60 + x[17]*t62 + x[18]*t69 + x[18]*t70 + t110*t131 + t110*t132);
    const double t157 = -(t117*t80 + t118*t80 + t120*t80);
    const double t158 = t73*(t80*t80);
    const double t159 = (p[80]*p[80]*p[80]);
    const double t160 = 0.33333333333333333*p[79]*t159 + t73*(t85*t85) + 1.0*t83*t85;
    const double t161 = -(x[19]*t84 + x[19]*t86 + x[20]*t93 + x[20]*t94 + t119*t137 + t119*t138);
    const double t162 = -(t125*t32 + t126*t32);
    const double t163 = (x[15]*x[15]);
    const double t164 = (x[16]*x[16]);
    const double t165 = t101*t24;
    const double t166 = 1.5659835120792516*x[15]*t165 + 0.8678717902214386*x[16]*t165 + (t101*t101)*t25 + t163*t25 + t164*t25;
    const double t167 = -(t131*t56 + t132*t56);
    const double t168 = (x[17]*x[17]);
    const double t169 = (x[18]*x[18]);
    const double t170 = t110*t48;
    const double t171 = 1.5659835120792516*x[17]*t170 + 0.8678717902214386*x[18]*t170 + (t110*t110)*t49 + t168*t49 + t169*t49;
    const double t172 = -(t137*t80 + t138*t80);
    const double t173 = (x[19]*x[19]);
    const double t174 = (x[20]*x[20]);
    const double t175 = t119*t72;
    const double t176 = 1.5659835120792516*x[19]*t175 + 0.8678717902214386*x[20]*t175 + (t119*t119)*t73 + t173*t73 + t174*t73;
    TV[0] = p[19]*t0 + p[31]*t1 + p[43]*t2 + (1.0/2.0)*p[18]*(t21*t21) + (1.0/2.0)*p[30]*(t22*t22) + (1.0/2.0)*p[42]*(t23*t23) + (1.0/2.0)*p[16]*((vb[6] + t21)*(vb[6] + t21)) + (1.0/2.0)*p[28]*((vb[7] + t22)*(vb[7] + t22)) + (1.0/2.0)*p[40]*((vb[8] + t23)*(vb[8] + t23)) + p[20]*t8 + p[32]*t14 + p[44]*t20 + p[17]*t0 + p[17]*t8 + p[29]*t1 + p[29]*t14 + p[41]*t2 + p[41]*t20 + (1.0/2.0)*vb[9]*(vb[9]*t25 - t26*t33 + t26*t43 + t34*t39) + (1.0/2.0)*vb[10]*(vb[10]*t25 - t33*t44 + t34*t47 + t43*t44) + (1.0/2.0)*vb[11]*(vb[11]*t49 - t50*t57 + t50*t67 + t58*t63) + (1.0/2.0)*vb[12]*(vb[12]*t49 - t57*t68 + t58*t71 + t67*t68) + (1.0/2.0)*vb[13]*(vb[13]*t73 - t74*t81 + t74*t91 + t82*t87) + (1.0/2.0)*vb[14]*(vb[14]*t73 - t81*t92 + t82*t95 + t91*t92) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*t105*(t106 + t107*t49*t56 + t113*t58) + (1.0/2.0)*t107*(t106*t56 + t107*(t153 + t155) + t143*t144 + t152*t58 + t156*t55) + (1.0/2.0)*t114*(t115 + t116*t73*t80 + t122*t82) + (1.0/2.0)*t116*(t115*t80 + t116*(t158 + t160) + t145*t146 + t157*t82 + t161*t79) + (1.0/2.0)*t141*(t103*t31 + t141*t25 + t142*t98) + (1.0/2.0)*t143*(t107*t144 + t112*t55 + t143*t49) + (1.0/2.0)*t145*(t116*t146 + t121*t79 + t145*t73) + (1.0/2.0)*t31*(t103*t141 - t123*t32 - t124*t32 - t128*t32 + t151*t98 + t162*t34 + t31*(t148 + t166)) + (1.0/2.0)*t34*(vb[9]*t39 + vb[10]*t47 + t104*t96 + t127*t43 + t147*t98 + t162*t31 + t34*(t150 + t166)) + (1.0/2.0)*t43*(t123 + t124 + t127*t34 + t128 - t25*t33) + (1.0/2.0)*t55*(t107*t156 + t112*t143 - t129*t56 - t130*t56 - t134*t56 + t167*t58 + t55*(t153 + t171)) + (1.0/2.0)*t58*(vb[11]*t63 + vb[12]*t71 + t105*t113 + t107*t152 + t133*t67 + t167*t55 + t58*(t155 + t171)) + (1.0/2.0)*t67*(t129 + t130 + t133*t58 + t134 - t49*t57) + (1.0/2.0)*t79*(t116*t161 + t121*t145 - t135*t80 - t136*t80 - t140*t80 + t172*t82 + t79*(t158 + t176)) + (1.0/2.0)*t82*(vb[13]*t87 + vb[14]*t95 + t114*t122 + t116*t157 + t139*t91 + t172*t79 + t82*(t160 + t176)) + (1.0/2.0)*t91*(t135 + t136 + t139*t82 + t140 - t73*t81) + (1.0/2.0)*t96*(t104*t34 + t25*t32*t98 + t97) + (1.0/2.0)*t98*(t141*t142 + t147*t34 + t151*t31 + t32*t97 + t98*(t148 + t150)) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    TV[1] = (1.0/2.0)*p[57]*(12.362363368326191*t163 + 485.51881851337106*t164)/t149 + (1.0/2.0)*p[69]*(12.362363368326191*t168 + 485.51881851337106*t169)/t154 + (1.0/2.0)*p[81]*(12.362363368326191*t173 + 485.51881851337106*t174)/t159;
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
    const double t0 = cos(p[21]);
    const double t1 = sin(p[21]);
    const double t2 = -p[14]*p[12] + p[15]*p[11];
    const double t3 = p[10]*t0 - t1*t2;
    const double t4 = p[13]*p[12] - p[15]*p[10];
    const double t5 = p[11]*t0 - t1*t4;
    const double t6 = -p[13]*p[11] + p[14]*p[10];
    const double t7 = p[12]*t0 - t1*t6;
    const double t8 = vb[0]*t3 + vb[1]*t5 + vb[2]*t7;
    const double t9 = vb[6] + t8;
    const double t10 = p[16]*t9;
    const double t11 = cos(p[33]);
    const double t12 = sin(p[33]);
    const double t13 = -p[26]*p[24] + p[27]*p[23];
    const double t14 = p[22]*t11 - t12*t13;
    const double t15 = p[25]*p[24] - p[27]*p[22];
    const double t16 = p[23]*t11 - t12*t15;
    const double t17 = -p[25]*p[23] + p[26]*p[22];
    const double t18 = p[24]*t11 - t12*t17;
    const double t19 = vb[0]*t14 + vb[1]*t16 + vb[2]*t18;
    const double t20 = vb[7] + t19;
    const double t21 = p[28]*t20;
    const double t22 = cos(p[45]);
    const double t23 = sin(p[45]);
    const double t24 = -p[38]*p[36] + p[39]*p[35];
    const double t25 = p[34]*t22 - t23*t24;
    const double t26 = p[37]*p[36] - p[39]*p[34];
    const double t27 = p[35]*t22 - t23*t26;
    const double t28 = -p[37]*p[35] + p[38]*p[34];
    const double t29 = p[36]*t22 - t23*t28;
    const double t30 = vb[0]*t25 + vb[1]*t27 + vb[2]*t29;
    const double t31 = vb[8] + t30;
    const double t32 = p[40]*t31;
    const double t33 = (p[13]*p[13]);
    const double t34 = (p[25]*p[25]);
    const double t35 = (p[37]*p[37]);
    const double t36 = p[10]*t1 + t0*t2;
    const double t37 = (t36*t36);
    const double t38 = p[22]*t12 + t11*t13;
    const double t39 = (t38*t38);
    const double t40 = p[34]*t23 + t22*t24;
    const double t41 = (t40*t40);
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
    const double t144 = p[11]*t1 + t0*t4;
    const double t145 = t144*t36;
    const double t146 = p[23]*t12 + t11*t15;
    const double t147 = t146*t38;
    const double t148 = p[35]*t23 + t22*t26;
    const double t149 = t148*t40;
    const double t150 = p[18]*t3;
    const double t151 = p[30]*t14;
    const double t152 = p[42]*t25;
    const double t153 = t116*t45;
    const double t154 = t122*t68;
    const double t155 = t128*t91;
    const double t156 = t132*t45;
    const double t157 = t136*t68;
    const double t158 = t140*t91;
    const double t159 = p[13]*p[15];
    const double t160 = p[25]*p[27];
    const double t161 = p[37]*p[39];
    const double t162 = p[12]*t1 + t0*t6;
    const double t163 = t162*t36;
    const double t164 = p[24]*t12 + t11*t17;
    const double t165 = t164*t38;
    const double t166 = p[36]*t23 + t22*t28;
    const double t167 = t166*t40;
    const double t168 = (p[14]*p[14]);
    const double t169 = (p[26]*p[26]);
    const double t170 = (p[38]*p[38]);
    const double t171 = (t144*t144);
    const double t172 = (t146*t146);
    const double t173 = (t148*t148);
    const double t174 = p[50]*t45;
    const double t175 = p[53]*t63 + t174*t53 - t56*t59;
    const double t176 = p[62]*t68;
    const double t177 = p[65]*t86 + t176*t76 - t79*t82;
    const double t178 = p[74]*t91;
    const double t179 = p[77]*t109 - t102*t105 + t178*t99;
    const double t180 = t45*t56;
    const double t181 = p[53]*t53 + t112*t174 + t114*t180;
    const double t182 = t68*t79;
    const double t183 = p[65]*t76 + t118*t176 + t120*t182;
    const double t184 = t102*t91;
    const double t185 = p[77]*t99 + t124*t178 + t126*t184;
    const double t186 = -p[53]*t130 + t114*t174 + t131*t180;
    const double t187 = -p[65]*t134 + t120*t176 + t135*t182;
    const double t188 = -p[77]*t138 + t126*t178 + t139*t184;
    const double t189 = p[14]*p[15];
    const double t190 = p[26]*p[27];
    const double t191 = p[38]*p[39];
    const double t192 = t144*t162;
    const double t193 = t146*t164;
    const double t194 = t148*t166;
    const double t195 = p[51]*t45;
    const double t196 = p[63]*t68;
    const double t197 = p[75]*t91;
    const double t198 = t45*t57;
    const double t199 = t68*t80;
    const double t200 = t103*t91;
    const double t201 = (p[15]*p[15]);
    const double t202 = (p[27]*p[27]);
    const double t203 = (p[39]*p[39]);
    const double t204 = (t162*t162);
    const double t205 = (t164*t164);
    const double t206 = (t166*t166);
    const double t207 = (x[15]*x[15]);
    const double t208 = (x[16]*x[16]);
    const double t209 = (1.0/2.0)*p[57]*(12.362363368326191*t207 + 485.51881851337106*t208)/t61;
    const double t210 = (x[17]*x[17]);
    const double t211 = (x[18]*x[18]);
    const double t212 = (1.0/2.0)*p[69]*(12.362363368326191*t210 + 485.51881851337106*t211)/t84;
    const double t213 = (x[19]*x[19]);
    const double t214 = (x[20]*x[20]);
    const double t215 = (1.0/2.0)*p[81]*(12.362363368326191*t213 + 485.51881851337106*t214)/t107;
    const double t216 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2]));
    const double t217 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2]));
    const double t218 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2]));
    const double t219 = (1.0/2.0)*((vb[0]*t36 + vb[1]*t144 + vb[2]*t162)*(vb[0]*t36 + vb[1]*t144 + vb[2]*t162));
    const double t220 = (1.0/2.0)*((vb[0]*t38 + vb[1]*t146 + vb[2]*t164)*(vb[0]*t38 + vb[1]*t146 + vb[2]*t164));
    const double t221 = (1.0/2.0)*((vb[0]*t40 + vb[1]*t148 + vb[2]*t166)*(vb[0]*t40 + vb[1]*t148 + vb[2]*t166));
    const double t222 = 0.7829917560396258*t50;
    const double t223 = vb[0]*t54 + vb[1]*t174 + vb[2]*t195;
    const double t224 = t223*t42;
    const double t225 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t226 = 0.5688257437099108*t43;
    const double t227 = t222*t49;
    const double t228 = t226 + t227;
    const double t229 = t115*vb[3] + t180*vb[4] + t198*vb[5];
    const double t230 = 0.4339358951107193*t50;
    const double t231 = 0.09076678688638697*t43;
    const double t232 = t230*t49;
    const double t233 = t231 + t232;
    const double t234 = 0.7829917560396258*t73;
    const double t235 = vb[0]*t77 + vb[1]*t176 + vb[2]*t196;
    const double t236 = t235*t65;
    const double t237 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t238 = 0.5688257437099108*t66;
    const double t239 = t234*t72;
    const double t240 = t238 + t239;
    const double t241 = t121*vb[3] + t182*vb[4] + t199*vb[5];
    const double t242 = 0.4339358951107193*t73;
    const double t243 = 0.09076678688638697*t66;
    const double t244 = t242*t72;
    const double t245 = t243 + t244;
    const double t246 = 0.7829917560396258*t96;
    const double t247 = vb[0]*t100 + vb[1]*t178 + vb[2]*t197;
    const double t248 = t247*t88;
    const double t249 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t250 = 0.5688257437099108*t89;
    const double t251 = t246*t95;
    const double t252 = t250 + t251;
    const double t253 = t127*vb[3] + t184*vb[4] + t200*vb[5];
    const double t254 = 0.4339358951107193*t96;
    const double t255 = 0.09076678688638697*t89;
    const double t256 = t254*t95;
    const double t257 = t255 + t256;
    const double t258 = t174*vb[4] + t195*vb[5] + t54*vb[3];
    const double t259 = t258*t51;
    const double t260 = vb[0]*t115 + vb[1]*t180 + vb[2]*t198;
    const double t261 = x[15]*t222;
    const double t262 = x[16]*t230;
    const double t263 = t129 + t261 + t262;
    const double t264 = -t263;
    const double t265 = t176*vb[4] + t196*vb[5] + t77*vb[3];
    const double t266 = t265*t74;
    const double t267 = vb[0]*t121 + vb[1]*t182 + vb[2]*t199;
    const double t268 = x[17]*t234;
    const double t269 = x[18]*t242;
    const double t270 = t133 + t268 + t269;
    const double t271 = -t270;
    const double t272 = t100*vb[3] + t178*vb[4] + t197*vb[5];
    const double t273 = t272*t97;
    const double t274 = vb[0]*t127 + vb[1]*t184 + vb[2]*t200;
    const double t275 = x[19]*t246;
    const double t276 = x[20]*t254;
    const double t277 = t137 + t275 + t276;
    const double t278 = -t277;
    const double t279 = vb[9]*t222;
    const double t280 = vb[10]*t230;
    const double t281 = t44 + t52;
    const double t282 = t229*t51;
    const double t283 = vb[11]*t234;
    const double t284 = vb[12]*t242;
    const double t285 = t67 + t75;
    const double t286 = t241*t74;
    const double t287 = vb[13]*t246;
    const double t288 = vb[14]*t254;
    const double t289 = t90 + t98;
    const double t290 = t253*t97;
    const double t291 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t292 = -t281;
    const double t293 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t294 = -t285;
    const double t295 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t296 = -t289;
    const double t297 = -(t130 + t261*t42 + t262*t42);
    const double t298 = -(x[15]*t226 + x[15]*t227 + x[16]*t231 + x[16]*t232 + t113);
    const double t299 = -(t134 + t268*t65 + t269*t65);
    const double t300 = -(x[17]*t238 + x[17]*t239 + x[18]*t243 + x[18]*t244 + t119);
    const double t301 = -(t138 + t275*t88 + t276*t88);
    const double t302 = -(x[19]*t250 + x[19]*t251 + x[20]*t255 + x[20]*t256 + t125);
    const double t303 = t50*t58;
    const double t304 = 1.5659835120792516*x[15]*t303 + 0.8678717902214386*x[16]*t303 + t207*t51 + t208*t51;
    const double t305 = t73*t81;
    const double t306 = 1.5659835120792516*x[17]*t305 + 0.8678717902214386*x[18]*t305 + t210*t74 + t211*t74;
    const double t307 = t104*t96;
    const double t308 = 1.5659835120792516*x[19]*t307 + 0.8678717902214386*x[20]*t307 + t213*t97 + t214*t97;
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
    y[13] = t10*t5 + t16*t21 + t27*t32;
    y[14] = t10*t7 + t18*t21 + t29*t32;
    y[15] = p[19]*t33 + p[31]*t34 + p[43]*t35 + p[18]*(t3*t3) + p[30]*(t14*t14) + p[42]*(t25*t25) + p[20]*t37 + p[32]*t39 + p[44]*t41 + p[17]*t33 + p[17]*t37 + p[29]*t34 + p[29]*t39 + p[41]*t35 + p[41]*t41 + p[4] + p[52]*t64 + p[64]*t87 + p[76]*t110 + t100*t128 + t115*t132 + t116*t54 + t121*t136 + t122*t77 + t127*t140;
    y[16] = p[19]*t141 + p[31]*t142 + p[43]*t143 + p[20]*t145 + p[32]*t147 + p[44]*t149 + p[17]*t141 + p[17]*t145 + p[29]*t142 + p[29]*t147 + p[41]*t143 + p[41]*t149 + p[5] + p[53]*t64 + p[65]*t87 + p[77]*t110 + p[50]*t153 + p[62]*t154 + p[74]*t155 + t102*t158 + t150*t5 + t151*t16 + t152*t27 + t156*t56 + t157*t79;
    y[17] = p[19]*t159 + p[31]*t160 + p[43]*t161 + p[20]*t163 + p[32]*t165 + p[44]*t167 + p[17]*t159 + p[17]*t163 + p[29]*t160 + p[29]*t165 + p[41]*t161 + p[41]*t167 + p[6] + p[54]*t64 + p[66]*t87 + p[78]*t110 + p[51]*t153 + p[63]*t154 + p[75]*t155 + t103*t158 + t150*t7 + t151*t18 + t152*t29 + t156*t57 + t157*t80;
    y[18] = p[19]*t168 + p[31]*t169 + p[43]*t170 + p[18]*(t5*t5) + p[30]*(t16*t16) + p[42]*(t27*t27) + p[20]*t171 + p[32]*t172 + p[44]*t173 + p[17]*t168 + p[17]*t171 + p[29]*t169 + p[29]*t172 + p[41]*t170 + p[41]*t173 + p[7] + p[53]*t175 + p[65]*t177 + p[77]*t179 + t174*t181 + t176*t183 + t178*t185 + t180*t186 + t182*t187 + t184*t188;
    y[19] = p[19]*t189 + p[31]*t190 + p[43]*t191 + p[18]*t5*t7 + p[30]*t16*t18 + p[42]*t27*t29 + p[20]*t192 + p[32]*t193 + p[44]*t194 + p[17]*t189 + p[17]*t192 + p[29]*t190 + p[29]*t193 + p[41]*t191 + p[41]*t194 + p[8] + p[54]*t175 + p[66]*t177 + p[78]*t179 + t181*t195 + t183*t196 + t185*t197 + t186*t198 + t187*t199 + t188*t200;
    y[20] = p[19]*t201 + p[31]*t202 + p[43]*t203 + p[18]*(t7*t7) + p[30]*(t18*t18) + p[42]*(t29*t29) + p[20]*t204 + p[32]*t205 + p[44]*t206 + p[17]*t201 + p[17]*t204 + p[29]*t202 + p[29]*t205 + p[41]*t203 + p[41]*t206 + p[9] + p[54]*(p[54]*t63 + t195*t53 - t57*t59) + p[66]*(p[66]*t86 + t196*t76 - t80*t82) + p[78]*(p[78]*t109 - t103*t105 + t197*t99) + t195*(p[54]*t53 + t112*t195 + t114*t198) + t196*(p[66]*t76 + t118*t196 + t120*t199) + t197*(p[78]*t99 + t124*t197 + t126*t200) + t198*(-p[54]*t130 + t114*t195 + t131*t198) + t199*(-p[66]*t134 + t120*t196 + t135*t199) + t200*(-p[78]*t138 + t126*t197 + t139*t200);
    y[21] = t209;
    y[22] = t212;
    y[23] = t215;
    y[24] = 2*x[15] - 2*x[16];
    y[25] = 2*x[17] - 2*x[18];
    y[26] = 2*x[19] - 2*x[20];
    y[27] = p[19]*t216 + p[31]*t217 + p[43]*t218 + (1.0/2.0)*p[18]*(t8*t8) + (1.0/2.0)*p[30]*(t19*t19) + (1.0/2.0)*p[42]*(t30*t30) + (1.0/2.0)*p[16]*(t9*t9) + (1.0/2.0)*p[28]*(t20*t20) + (1.0/2.0)*p[40]*(t31*t31) + p[20]*t219 + p[32]*t220 + p[44]*t221 + p[17]*t216 + p[17]*t219 + p[29]*t217 + p[29]*t220 + p[41]*t218 + p[41]*t221 + (1.0/2.0)*vb[9]*(vb[9]*t51 - t222*t224 + t222*t229 + t225*t228) + (1.0/2.0)*vb[10]*(vb[10]*t51 - t224*t230 + t225*t233 + t229*t230) + (1.0/2.0)*vb[11]*(vb[11]*t74 - t234*t236 + t234*t241 + t237*t240) + (1.0/2.0)*vb[12]*(vb[12]*t74 - t236*t242 + t237*t245 + t241*t242) + (1.0/2.0)*vb[13]*(vb[13]*t97 - t246*t248 + t246*t253 + t249*t252) + (1.0/2.0)*vb[14]*(vb[14]*t97 - t248*t254 + t249*t257 + t253*t254) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + t209 + t212 + t215 + (1.0/2.0)*t223*(t223*(t112 + t304) + t225*t53 + t260*t298 + t263*t291 - t279*t42 - t280*t42 - t282*t42) + (1.0/2.0)*t225*(vb[9]*t228 + vb[10]*t233 + t223*t53 + t225*(t304 + t63) + t229*t281 + t258*t264 + t260*t297) + (1.0/2.0)*t229*(-t224*t51 + t225*t281 + t279 + t280 + t282) + (1.0/2.0)*t235*(t235*(t118 + t306) + t237*t76 + t267*t300 + t270*t293 - t283*t65 - t284*t65 - t286*t65) + (1.0/2.0)*t237*(vb[11]*t240 + vb[12]*t245 + t235*t76 + t237*(t306 + t86) + t241*t285 + t265*t271 + t267*t299) + (1.0/2.0)*t241*(-t236*t74 + t237*t285 + t283 + t284 + t286) + (1.0/2.0)*t247*(t247*(t124 + t308) + t249*t99 + t274*t302 + t277*t295 - t287*t88 - t288*t88 - t290*t88) + (1.0/2.0)*t249*(vb[13]*t252 + vb[14]*t257 + t247*t99 + t249*(t109 + t308) + t253*t289 + t272*t278 + t274*t301) + (1.0/2.0)*t253*(-t248*t97 + t249*t289 + t287 + t288 + t290) + (1.0/2.0)*t258*(t225*t264 + t259 + t260*t42*t51) + (1.0/2.0)*t260*(t131*t260 + t223*t298 + t225*t297 + t259*t42 + t291*t292) + (1.0/2.0)*t265*(t237*t271 + t266 + t267*t65*t74) + (1.0/2.0)*t267*(t135*t267 + t235*t300 + t237*t299 + t266*t65 + t293*t294) + (1.0/2.0)*t272*(t249*t278 + t273 + t274*t88*t97) + (1.0/2.0)*t274*(t139*t274 + t247*t302 + t249*t301 + t273*t88 + t295*t296) + (1.0/2.0)*t291*(t223*t263 + t260*t292 + t291*t51) + (1.0/2.0)*t293*(t235*t270 + t267*t294 + t293*t74) + (1.0/2.0)*t295*(t247*t277 + t274*t296 + t295*t97) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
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
