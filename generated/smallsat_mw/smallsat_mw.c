/* smallsat_mw.c -- equations of motion of the flexible spacecraft model "smallsat_mw" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/smallsat_mw.toml"
 * sha256:      "df1808f0c4356e3dcd2c0f6044168bacb420e5f086e9538d848920528c6da63a"
 * description: "Small flexible satellite, 3 momentum wheels on the principal axes, 3 one-metre beams (Ford 1997, Tables 4 and 5, Sec. 6.1)"
 *
 * Stage 1 computes the structural nonzeros of Phi and b = pbar - p0 from (x, p) into work,
 * stage 2 solves Phi vbar = b in place (LDL^T, D's blocks first, then the Schur complement),
 * stage 3 evaluates the function's expressions of (x, u, p, vbar).  See smallsat_mw.h.
 */
#include <math.h>

#include "smallsat_mw.h"

/* work layout: [0, SMALLSAT_MW_NSLOT_) packed Phi -> its factors; then vbar (SMALLSAT_MW_NV) */
#define SMALLSAT_MW_NSLOT_ 75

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

static int smallsat_mw_finite_(const double *restrict a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* stage 1: L = the structural nonzeros of Phi(x, p) (packed, elimination order), v = pbar - p0 */
static void smallsat_mw_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L, double *restrict v)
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
    const double a121 = -a116*a32 - a118*a32 - a120*a32;
    const double a122 = 0.5*a35;
    const double a123 = -a119*a122 - a120*a41 - a36*x[15] - a43*x[15] - a50*x[16] - a51*x[16];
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
    const double a135 = -a130*a55 - a132*a55 - a134*a55;
    const double a136 = 0.5*a58;
    const double a137 = -a133*a136 - a134*a64 - a59*x[17] - a66*x[17] - a73*x[18] - a74*x[18];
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
    const double a149 = -a144*a78 - a146*a78 - a148*a78;
    const double a150 = 0.5*a81;
    const double a151 = -a147*a150 - a148*a87 - a82*x[19] - a89*x[19] - a96*x[20] - a97*x[20];
    const double a152 = a83*p[73];
    const double a153 = a31*a41;
    const double a154 = -a122*a32 - a153*a32;
    const double a155 = 1.5659835120792516*a115*a119 + 0.8678717902214386*a117*a119 + (a119*a119)*a31 + a31*(x[15]*x[15]) + a31*(x[16]*x[16]);
    const double a156 = a112 + a155;
    const double a157 = a54*a64;
    const double a158 = -a136*a55 - a157*a55;
    const double a159 = 1.5659835120792516*a129*a133 + 0.8678717902214386*a131*a133 + (a133*a133)*a54 + a54*(x[17]*x[17]) + a54*(x[18]*x[18]);
    const double a160 = a126 + a159;
    const double a161 = a77*a87;
    const double a162 = -a150*a78 - a161*a78;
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
    v[0] = x[0];
    v[1] = x[1];
    v[2] = x[2];
    v[3] = x[3];
    v[4] = x[4];
    v[5] = x[5];
    v[6] = x[6];
    v[7] = x[7];
    v[8] = x[8];
    v[9] = x[9];
    v[10] = x[10];
    v[11] = x[11];
    v[12] = x[12];
    v[13] = x[13];
    v[14] = x[14];
}

/* stage 2: Phi vbar = v in place; L is overwritten by the factors.  0 ok, 2 not PD */
static int smallsat_mw_solve_(double *restrict L, double *restrict v)
{
    double d, r;
    double t[6];
    /* factorization Phi = L diag(d) L^T: L (unit lower) overwrites the off-diagonal slots, */
    /* 1/d the diagonal ones.  Pivots 0..8 factor D's blocks and leave the Schur */
    /* complement S = R - C D^-1 C^T in the R slots; pivots 9..14 factor S. */
    /* --- D: device and modal velocities --- */
    /* pivot 0: omega_swr_1 (3 coupled) */
    d = L[0];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[0] = r;
    t[0] = L[1]; L[1] = t[0] * r;
    t[1] = L[2]; L[2] = t[1] * r;
    t[2] = L[3]; L[3] = t[2] * r;
    L[54] -= L[1] * t[0];
    L[55] -= L[2] * t[0];
    L[56] -= L[3] * t[0];
    L[60] -= L[2] * t[1];
    L[61] -= L[3] * t[1];
    L[65] -= L[3] * t[2];
    /* pivot 1: omega_swr_2 (3 coupled) */
    d = L[4];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[4] = r;
    t[0] = L[5]; L[5] = t[0] * r;
    t[1] = L[6]; L[6] = t[1] * r;
    t[2] = L[7]; L[7] = t[2] * r;
    L[54] -= L[5] * t[0];
    L[55] -= L[6] * t[0];
    L[56] -= L[7] * t[0];
    L[60] -= L[6] * t[1];
    L[61] -= L[7] * t[1];
    L[65] -= L[7] * t[2];
    /* pivot 2: omega_swr_3 (3 coupled) */
    d = L[8];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[8] = r;
    t[0] = L[9]; L[9] = t[0] * r;
    t[1] = L[10]; L[10] = t[1] * r;
    t[2] = L[11]; L[11] = t[2] * r;
    L[54] -= L[9] * t[0];
    L[55] -= L[10] * t[0];
    L[56] -= L[11] * t[0];
    L[60] -= L[10] * t[1];
    L[61] -= L[11] * t[1];
    L[65] -= L[11] * t[2];
    /* pivot 3: mu_1_1 (6 coupled) */
    d = L[12];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[12] = r;
    t[0] = L[13]; L[13] = t[0] * r;
    t[1] = L[14]; L[14] = t[1] * r;
    t[2] = L[15]; L[15] = t[2] * r;
    t[3] = L[16]; L[16] = t[3] * r;
    t[4] = L[17]; L[17] = t[4] * r;
    t[5] = L[18]; L[18] = t[5] * r;
    L[54] -= L[13] * t[0];
    L[55] -= L[14] * t[0];
    L[56] -= L[15] * t[0];
    L[57] -= L[16] * t[0];
    L[58] -= L[17] * t[0];
    L[59] -= L[18] * t[0];
    L[60] -= L[14] * t[1];
    L[61] -= L[15] * t[1];
    L[62] -= L[16] * t[1];
    L[63] -= L[17] * t[1];
    L[64] -= L[18] * t[1];
    L[65] -= L[15] * t[2];
    L[66] -= L[16] * t[2];
    L[67] -= L[17] * t[2];
    L[68] -= L[18] * t[2];
    L[69] -= L[16] * t[3];
    L[70] -= L[17] * t[3];
    L[71] -= L[18] * t[3];
    L[72] -= L[17] * t[4];
    L[73] -= L[18] * t[4];
    L[74] -= L[18] * t[5];
    /* pivot 4: mu_1_2 (6 coupled) */
    d = L[19];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[19] = r;
    t[0] = L[20]; L[20] = t[0] * r;
    t[1] = L[21]; L[21] = t[1] * r;
    t[2] = L[22]; L[22] = t[2] * r;
    t[3] = L[23]; L[23] = t[3] * r;
    t[4] = L[24]; L[24] = t[4] * r;
    t[5] = L[25]; L[25] = t[5] * r;
    L[54] -= L[20] * t[0];
    L[55] -= L[21] * t[0];
    L[56] -= L[22] * t[0];
    L[57] -= L[23] * t[0];
    L[58] -= L[24] * t[0];
    L[59] -= L[25] * t[0];
    L[60] -= L[21] * t[1];
    L[61] -= L[22] * t[1];
    L[62] -= L[23] * t[1];
    L[63] -= L[24] * t[1];
    L[64] -= L[25] * t[1];
    L[65] -= L[22] * t[2];
    L[66] -= L[23] * t[2];
    L[67] -= L[24] * t[2];
    L[68] -= L[25] * t[2];
    L[69] -= L[23] * t[3];
    L[70] -= L[24] * t[3];
    L[71] -= L[25] * t[3];
    L[72] -= L[24] * t[4];
    L[73] -= L[25] * t[4];
    L[74] -= L[25] * t[5];
    /* pivot 5: mu_2_1 (6 coupled) */
    d = L[26];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[26] = r;
    t[0] = L[27]; L[27] = t[0] * r;
    t[1] = L[28]; L[28] = t[1] * r;
    t[2] = L[29]; L[29] = t[2] * r;
    t[3] = L[30]; L[30] = t[3] * r;
    t[4] = L[31]; L[31] = t[4] * r;
    t[5] = L[32]; L[32] = t[5] * r;
    L[54] -= L[27] * t[0];
    L[55] -= L[28] * t[0];
    L[56] -= L[29] * t[0];
    L[57] -= L[30] * t[0];
    L[58] -= L[31] * t[0];
    L[59] -= L[32] * t[0];
    L[60] -= L[28] * t[1];
    L[61] -= L[29] * t[1];
    L[62] -= L[30] * t[1];
    L[63] -= L[31] * t[1];
    L[64] -= L[32] * t[1];
    L[65] -= L[29] * t[2];
    L[66] -= L[30] * t[2];
    L[67] -= L[31] * t[2];
    L[68] -= L[32] * t[2];
    L[69] -= L[30] * t[3];
    L[70] -= L[31] * t[3];
    L[71] -= L[32] * t[3];
    L[72] -= L[31] * t[4];
    L[73] -= L[32] * t[4];
    L[74] -= L[32] * t[5];
    /* pivot 6: mu_2_2 (6 coupled) */
    d = L[33];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[33] = r;
    t[0] = L[34]; L[34] = t[0] * r;
    t[1] = L[35]; L[35] = t[1] * r;
    t[2] = L[36]; L[36] = t[2] * r;
    t[3] = L[37]; L[37] = t[3] * r;
    t[4] = L[38]; L[38] = t[4] * r;
    t[5] = L[39]; L[39] = t[5] * r;
    L[54] -= L[34] * t[0];
    L[55] -= L[35] * t[0];
    L[56] -= L[36] * t[0];
    L[57] -= L[37] * t[0];
    L[58] -= L[38] * t[0];
    L[59] -= L[39] * t[0];
    L[60] -= L[35] * t[1];
    L[61] -= L[36] * t[1];
    L[62] -= L[37] * t[1];
    L[63] -= L[38] * t[1];
    L[64] -= L[39] * t[1];
    L[65] -= L[36] * t[2];
    L[66] -= L[37] * t[2];
    L[67] -= L[38] * t[2];
    L[68] -= L[39] * t[2];
    L[69] -= L[37] * t[3];
    L[70] -= L[38] * t[3];
    L[71] -= L[39] * t[3];
    L[72] -= L[38] * t[4];
    L[73] -= L[39] * t[4];
    L[74] -= L[39] * t[5];
    /* pivot 7: mu_3_1 (6 coupled) */
    d = L[40];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[40] = r;
    t[0] = L[41]; L[41] = t[0] * r;
    t[1] = L[42]; L[42] = t[1] * r;
    t[2] = L[43]; L[43] = t[2] * r;
    t[3] = L[44]; L[44] = t[3] * r;
    t[4] = L[45]; L[45] = t[4] * r;
    t[5] = L[46]; L[46] = t[5] * r;
    L[54] -= L[41] * t[0];
    L[55] -= L[42] * t[0];
    L[56] -= L[43] * t[0];
    L[57] -= L[44] * t[0];
    L[58] -= L[45] * t[0];
    L[59] -= L[46] * t[0];
    L[60] -= L[42] * t[1];
    L[61] -= L[43] * t[1];
    L[62] -= L[44] * t[1];
    L[63] -= L[45] * t[1];
    L[64] -= L[46] * t[1];
    L[65] -= L[43] * t[2];
    L[66] -= L[44] * t[2];
    L[67] -= L[45] * t[2];
    L[68] -= L[46] * t[2];
    L[69] -= L[44] * t[3];
    L[70] -= L[45] * t[3];
    L[71] -= L[46] * t[3];
    L[72] -= L[45] * t[4];
    L[73] -= L[46] * t[4];
    L[74] -= L[46] * t[5];
    /* pivot 8: mu_3_2 (6 coupled) */
    d = L[47];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[47] = r;
    t[0] = L[48]; L[48] = t[0] * r;
    t[1] = L[49]; L[49] = t[1] * r;
    t[2] = L[50]; L[50] = t[2] * r;
    t[3] = L[51]; L[51] = t[3] * r;
    t[4] = L[52]; L[52] = t[4] * r;
    t[5] = L[53]; L[53] = t[5] * r;
    L[54] -= L[48] * t[0];
    L[55] -= L[49] * t[0];
    L[56] -= L[50] * t[0];
    L[57] -= L[51] * t[0];
    L[58] -= L[52] * t[0];
    L[59] -= L[53] * t[0];
    L[60] -= L[49] * t[1];
    L[61] -= L[50] * t[1];
    L[62] -= L[51] * t[1];
    L[63] -= L[52] * t[1];
    L[64] -= L[53] * t[1];
    L[65] -= L[50] * t[2];
    L[66] -= L[51] * t[2];
    L[67] -= L[52] * t[2];
    L[68] -= L[53] * t[2];
    L[69] -= L[51] * t[3];
    L[70] -= L[52] * t[3];
    L[71] -= L[53] * t[3];
    L[72] -= L[52] * t[4];
    L[73] -= L[53] * t[4];
    L[74] -= L[53] * t[5];
    /* --- S = R - C D^-1 C^T: omega, v --- */
    /* pivot 9: omega_x (5 coupled) */
    d = L[54];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[54] = r;
    t[0] = L[55]; L[55] = t[0] * r;
    t[1] = L[56]; L[56] = t[1] * r;
    t[2] = L[57]; L[57] = t[2] * r;
    t[3] = L[58]; L[58] = t[3] * r;
    t[4] = L[59]; L[59] = t[4] * r;
    L[60] -= L[55] * t[0];
    L[61] -= L[56] * t[0];
    L[62] -= L[57] * t[0];
    L[63] -= L[58] * t[0];
    L[64] -= L[59] * t[0];
    L[65] -= L[56] * t[1];
    L[66] -= L[57] * t[1];
    L[67] -= L[58] * t[1];
    L[68] -= L[59] * t[1];
    L[69] -= L[57] * t[2];
    L[70] -= L[58] * t[2];
    L[71] -= L[59] * t[2];
    L[72] -= L[58] * t[3];
    L[73] -= L[59] * t[3];
    L[74] -= L[59] * t[4];
    /* pivot 10: omega_y (4 coupled) */
    d = L[60];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[60] = r;
    t[0] = L[61]; L[61] = t[0] * r;
    t[1] = L[62]; L[62] = t[1] * r;
    t[2] = L[63]; L[63] = t[2] * r;
    t[3] = L[64]; L[64] = t[3] * r;
    L[65] -= L[61] * t[0];
    L[66] -= L[62] * t[0];
    L[67] -= L[63] * t[0];
    L[68] -= L[64] * t[0];
    L[69] -= L[62] * t[1];
    L[70] -= L[63] * t[1];
    L[71] -= L[64] * t[1];
    L[72] -= L[63] * t[2];
    L[73] -= L[64] * t[2];
    L[74] -= L[64] * t[3];
    /* pivot 11: omega_z (3 coupled) */
    d = L[65];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[65] = r;
    t[0] = L[66]; L[66] = t[0] * r;
    t[1] = L[67]; L[67] = t[1] * r;
    t[2] = L[68]; L[68] = t[2] * r;
    L[69] -= L[66] * t[0];
    L[70] -= L[67] * t[0];
    L[71] -= L[68] * t[0];
    L[72] -= L[67] * t[1];
    L[73] -= L[68] * t[1];
    L[74] -= L[68] * t[2];
    /* pivot 12: v_x (2 coupled) */
    d = L[69];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[69] = r;
    t[0] = L[70]; L[70] = t[0] * r;
    t[1] = L[71]; L[71] = t[1] * r;
    L[72] -= L[70] * t[0];
    L[73] -= L[71] * t[0];
    L[74] -= L[71] * t[1];
    /* pivot 13: v_y (1 coupled) */
    d = L[72];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[72] = r;
    t[0] = L[73]; L[73] = t[0] * r;
    L[74] -= L[73] * t[0];
    /* pivot 14: v_z (0 coupled) */
    d = L[74];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[74] = r;
    /* forward substitution L y = b, then z = diag(1/d) y */
    v[0] -= L[1] * v[6];
    v[1] -= L[2] * v[6];
    v[2] -= L[3] * v[6];
    v[6] *= L[0];
    v[0] -= L[5] * v[7];
    v[1] -= L[6] * v[7];
    v[2] -= L[7] * v[7];
    v[7] *= L[4];
    v[0] -= L[9] * v[8];
    v[1] -= L[10] * v[8];
    v[2] -= L[11] * v[8];
    v[8] *= L[8];
    v[0] -= L[13] * v[9];
    v[1] -= L[14] * v[9];
    v[2] -= L[15] * v[9];
    v[3] -= L[16] * v[9];
    v[4] -= L[17] * v[9];
    v[5] -= L[18] * v[9];
    v[9] *= L[12];
    v[0] -= L[20] * v[10];
    v[1] -= L[21] * v[10];
    v[2] -= L[22] * v[10];
    v[3] -= L[23] * v[10];
    v[4] -= L[24] * v[10];
    v[5] -= L[25] * v[10];
    v[10] *= L[19];
    v[0] -= L[27] * v[11];
    v[1] -= L[28] * v[11];
    v[2] -= L[29] * v[11];
    v[3] -= L[30] * v[11];
    v[4] -= L[31] * v[11];
    v[5] -= L[32] * v[11];
    v[11] *= L[26];
    v[0] -= L[34] * v[12];
    v[1] -= L[35] * v[12];
    v[2] -= L[36] * v[12];
    v[3] -= L[37] * v[12];
    v[4] -= L[38] * v[12];
    v[5] -= L[39] * v[12];
    v[12] *= L[33];
    v[0] -= L[41] * v[13];
    v[1] -= L[42] * v[13];
    v[2] -= L[43] * v[13];
    v[3] -= L[44] * v[13];
    v[4] -= L[45] * v[13];
    v[5] -= L[46] * v[13];
    v[13] *= L[40];
    v[0] -= L[48] * v[14];
    v[1] -= L[49] * v[14];
    v[2] -= L[50] * v[14];
    v[3] -= L[51] * v[14];
    v[4] -= L[52] * v[14];
    v[5] -= L[53] * v[14];
    v[14] *= L[47];
    v[1] -= L[55] * v[0];
    v[2] -= L[56] * v[0];
    v[3] -= L[57] * v[0];
    v[4] -= L[58] * v[0];
    v[5] -= L[59] * v[0];
    v[0] *= L[54];
    v[2] -= L[61] * v[1];
    v[3] -= L[62] * v[1];
    v[4] -= L[63] * v[1];
    v[5] -= L[64] * v[1];
    v[1] *= L[60];
    v[3] -= L[66] * v[2];
    v[4] -= L[67] * v[2];
    v[5] -= L[68] * v[2];
    v[2] *= L[65];
    v[4] -= L[70] * v[3];
    v[5] -= L[71] * v[3];
    v[3] *= L[69];
    v[5] -= L[73] * v[4];
    v[4] *= L[72];
    v[5] *= L[74];
    /* back substitution L^T vbar = z */
    v[4] -= L[73] * v[5];
    v[3] -= L[70] * v[4];
    v[3] -= L[71] * v[5];
    v[2] -= L[66] * v[3];
    v[2] -= L[67] * v[4];
    v[2] -= L[68] * v[5];
    v[1] -= L[61] * v[2];
    v[1] -= L[62] * v[3];
    v[1] -= L[63] * v[4];
    v[1] -= L[64] * v[5];
    v[0] -= L[55] * v[1];
    v[0] -= L[56] * v[2];
    v[0] -= L[57] * v[3];
    v[0] -= L[58] * v[4];
    v[0] -= L[59] * v[5];
    v[14] -= L[48] * v[0];
    v[14] -= L[49] * v[1];
    v[14] -= L[50] * v[2];
    v[14] -= L[51] * v[3];
    v[14] -= L[52] * v[4];
    v[14] -= L[53] * v[5];
    v[13] -= L[41] * v[0];
    v[13] -= L[42] * v[1];
    v[13] -= L[43] * v[2];
    v[13] -= L[44] * v[3];
    v[13] -= L[45] * v[4];
    v[13] -= L[46] * v[5];
    v[12] -= L[34] * v[0];
    v[12] -= L[35] * v[1];
    v[12] -= L[36] * v[2];
    v[12] -= L[37] * v[3];
    v[12] -= L[38] * v[4];
    v[12] -= L[39] * v[5];
    v[11] -= L[27] * v[0];
    v[11] -= L[28] * v[1];
    v[11] -= L[29] * v[2];
    v[11] -= L[30] * v[3];
    v[11] -= L[31] * v[4];
    v[11] -= L[32] * v[5];
    v[10] -= L[20] * v[0];
    v[10] -= L[21] * v[1];
    v[10] -= L[22] * v[2];
    v[10] -= L[23] * v[3];
    v[10] -= L[24] * v[4];
    v[10] -= L[25] * v[5];
    v[9] -= L[13] * v[0];
    v[9] -= L[14] * v[1];
    v[9] -= L[15] * v[2];
    v[9] -= L[16] * v[3];
    v[9] -= L[17] * v[4];
    v[9] -= L[18] * v[5];
    v[8] -= L[9] * v[0];
    v[8] -= L[10] * v[1];
    v[8] -= L[11] * v[2];
    v[7] -= L[5] * v[0];
    v[7] -= L[6] * v[1];
    v[7] -= L[7] * v[2];
    v[6] -= L[1] * v[0];
    v[6] -= L[2] * v[1];
    v[6] -= L[3] * v[2];
    return 0;
}

/* stages 1 and 2: vbar = work + SMALLSAT_MW_NSLOT_ */
static int smallsat_mw_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    smallsat_mw_phi_blocks_(x, p, work, work + SMALLSAT_MW_NSLOT_);
    return smallsat_mw_solve_(work, work + SMALLSAT_MW_NSLOT_);
}

int smallsat_mw_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NSLOT_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    const double t0 = p[57]/(p[56]*p[56]*p[56]);
    const double t1 = p[56]*p[55];
    const double t2 = 0.3914958780198129*t1;
    const double t3 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t4 = 1.0/p[56];
    const double t5 = p[49]*t4;
    const double t6 = p[50]*t4;
    const double t7 = p[51]*t4;
    const double t8 = t5*vb[3] + t6*vb[4] + t7*vb[5];
    const double t9 = t3*t8;
    const double t10 = vb[0]*t5 + vb[1]*t6 + vb[2]*t7;
    const double t11 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t12 = t10*t11;
    const double t13 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t14 = 0.7829917560396258*t1;
    const double t15 = t13*t14;
    const double t16 = (p[56]*p[56])*p[55];
    const double t17 = p[46]*t5 + p[47]*t6 + p[48]*t7;
    const double t18 = -t14*t17 - 0.5688257437099108*t16;
    const double t19 = t4*(p[53]*p[51] - p[54]*p[50]);
    const double t20 = t4*(-p[52]*p[51] + p[54]*p[49]);
    const double t21 = t4*(p[52]*p[50] - p[53]*p[49]);
    const double t22 = vb[0]*t19 + vb[1]*t20 + vb[2]*t21;
    const double t23 = (1.0/2.0)*t22;
    const double t24 = 2.0*t1;
    const double t25 = t1*(p[46]*t19 + p[47]*t20 + p[48]*t21);
    const double t26 = x[15]*t24 + 1.5659835120792516*t25;
    const double t27 = (1.0/2.0)*t3;
    const double t28 = (1.0/2.0)*t10;
    const double t29 = 0.21696794755535965*t1;
    const double t30 = 0.4339358951107193*t1;
    const double t31 = t13*t30;
    const double t32 = -0.09076678688638697*t16 - t17*t30;
    const double t33 = x[16]*t24 + 0.8678717902214386*t25;
    const double t34 = p[69]/(p[68]*p[68]*p[68]);
    const double t35 = p[68]*p[67];
    const double t36 = 0.3914958780198129*t35;
    const double t37 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t38 = 1.0/p[68];
    const double t39 = p[61]*t38;
    const double t40 = p[62]*t38;
    const double t41 = p[63]*t38;
    const double t42 = t39*vb[3] + t40*vb[4] + t41*vb[5];
    const double t43 = t37*t42;
    const double t44 = vb[0]*t39 + vb[1]*t40 + vb[2]*t41;
    const double t45 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t46 = t44*t45;
    const double t47 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t48 = 0.7829917560396258*t35;
    const double t49 = t47*t48;
    const double t50 = (p[68]*p[68])*p[67];
    const double t51 = p[58]*t39 + p[59]*t40 + p[60]*t41;
    const double t52 = -t48*t51 - 0.5688257437099108*t50;
    const double t53 = t38*(p[65]*p[63] - p[66]*p[62]);
    const double t54 = t38*(-p[64]*p[63] + p[66]*p[61]);
    const double t55 = t38*(p[64]*p[62] - p[65]*p[61]);
    const double t56 = vb[0]*t53 + vb[1]*t54 + vb[2]*t55;
    const double t57 = (1.0/2.0)*t56;
    const double t58 = 2.0*t35;
    const double t59 = t35*(p[58]*t53 + p[59]*t54 + p[60]*t55);
    const double t60 = x[17]*t58 + 1.5659835120792516*t59;
    const double t61 = (1.0/2.0)*t37;
    const double t62 = (1.0/2.0)*t44;
    const double t63 = 0.21696794755535965*t35;
    const double t64 = 0.4339358951107193*t35;
    const double t65 = t47*t64;
    const double t66 = -0.09076678688638697*t50 - t51*t64;
    const double t67 = x[18]*t58 + 0.8678717902214386*t59;
    const double t68 = p[81]/(p[80]*p[80]*p[80]);
    const double t69 = p[80]*p[79];
    const double t70 = 0.3914958780198129*t69;
    const double t71 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t72 = 1.0/p[80];
    const double t73 = p[73]*t72;
    const double t74 = p[74]*t72;
    const double t75 = p[75]*t72;
    const double t76 = t73*vb[3] + t74*vb[4] + t75*vb[5];
    const double t77 = t71*t76;
    const double t78 = vb[0]*t73 + vb[1]*t74 + vb[2]*t75;
    const double t79 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t80 = t78*t79;
    const double t81 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t82 = 0.7829917560396258*t69;
    const double t83 = t81*t82;
    const double t84 = (p[80]*p[80])*p[79];
    const double t85 = p[70]*t73 + p[71]*t74 + p[72]*t75;
    const double t86 = -t82*t85 - 0.5688257437099108*t84;
    const double t87 = t72*(p[77]*p[75] - p[78]*p[74]);
    const double t88 = t72*(-p[76]*p[75] + p[78]*p[73]);
    const double t89 = t72*(p[76]*p[74] - p[77]*p[73]);
    const double t90 = vb[0]*t87 + vb[1]*t88 + vb[2]*t89;
    const double t91 = (1.0/2.0)*t90;
    const double t92 = 2.0*t69;
    const double t93 = t69*(p[70]*t87 + p[71]*t88 + p[72]*t89);
    const double t94 = x[19]*t92 + 1.5659835120792516*t93;
    const double t95 = (1.0/2.0)*t71;
    const double t96 = (1.0/2.0)*t78;
    const double t97 = 0.21696794755535965*t69;
    const double t98 = 0.4339358951107193*t69;
    const double t99 = t81*t98;
    const double t100 = -0.09076678688638697*t84 - t85*t98;
    const double t101 = x[20]*t92 + 0.8678717902214386*t93;
    const double t102 = (1.0/2.0)*vb[0];
    const double t103 = (1.0/2.0)*x[23];
    const double t104 = (1.0/2.0)*x[24];
    const double t105 = (1.0/2.0)*vb[1];
    const double t106 = (1.0/2.0)*vb[2];
    xdot[0] = u[0] + x[1]*vb[2] - x[2]*vb[1] + x[4]*vb[5] - x[5]*vb[4];
    xdot[1] = u[1] - x[0]*vb[2] + x[2]*vb[0] - x[3]*vb[5] + x[5]*vb[3];
    xdot[2] = u[2] + x[0]*vb[1] - x[1]*vb[0] + x[3]*vb[4] - x[4]*vb[3];
    xdot[3] = u[3] - vb[1]*x[5] + vb[2]*x[4];
    xdot[4] = u[4] + vb[0]*x[5] - vb[2]*x[3];
    xdot[5] = u[5] - vb[0]*x[4] + vb[1]*x[3];
    xdot[6] = u[6];
    xdot[7] = u[7];
    xdot[8] = u[8];
    xdot[9] = -12.362363368326191*x[15]*t0 + t12*t2 - t2*t9 + t23*(t10*t18 - t15*t3) + t27*(-t14*t8 - t15*t22 + t26*t3) + t28*(t10*t26 + t11*t14 + t18*t22);
    xdot[10] = -485.51881851337106*x[16]*t0 + t12*t29 + t23*(t10*t32 - t3*t31) + t27*(-t22*t31 + t3*t33 - t30*t8) + t28*(t10*t33 + t11*t30 + t22*t32) - t29*t9;
    xdot[11] = -12.362363368326191*x[17]*t34 - t36*t43 + t36*t46 + t57*(-t37*t49 + t44*t52) + t61*(t37*t60 - t42*t48 - t49*t56) + t62*(t44*t60 + t45*t48 + t52*t56);
    xdot[12] = -485.51881851337106*x[18]*t34 - t43*t63 + t46*t63 + t57*(-t37*t65 + t44*t66) + t61*(t37*t67 - t42*t64 - t56*t65) + t62*(t44*t67 + t45*t64 + t56*t66);
    xdot[13] = -12.362363368326191*x[19]*t68 - t70*t77 + t70*t80 + t91*(-t71*t83 + t78*t86) + t95*(t71*t94 - t76*t82 - t83*t90) + t96*(t78*t94 + t79*t82 + t86*t90);
    xdot[14] = -485.51881851337106*x[20]*t68 - t77*t97 + t80*t97 + t91*(t100*t78 - t71*t99) + t95*(t101*t71 - t76*t98 - t90*t99) + t96*(t100*t90 + t101*t78 + t79*t98);
    xdot[15] = vb[9];
    xdot[16] = vb[10];
    xdot[17] = vb[11];
    xdot[18] = vb[12];
    xdot[19] = vb[13];
    xdot[20] = vb[14];
    xdot[21] = -vb[1]*t103 - vb[2]*t104 - x[22]*t102;
    xdot[22] = -vb[1]*t104 + vb[2]*t103 + x[21]*t102;
    xdot[23] = x[21]*t105 - x[22]*t106 + x[24]*t102;
    xdot[24] = x[21]*t106 + x[22]*t105 - x[23]*t102;
    return 0;
}

int smallsat_mw_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    smallsat_mw_phi_blocks_(x, p, work, work + SMALLSAT_MW_NSLOT_);
    for (i = 0; i < SMALLSAT_MW_NV * SMALLSAT_MW_NV; ++i) Phi[i] = 0.0;
    Phi[96] = work[0];
    Phi[6] = work[1];
    Phi[90] = work[1];
    Phi[21] = work[2];
    Phi[91] = work[2];
    Phi[36] = work[3];
    Phi[92] = work[3];
    Phi[112] = work[4];
    Phi[7] = work[5];
    Phi[105] = work[5];
    Phi[22] = work[6];
    Phi[106] = work[6];
    Phi[37] = work[7];
    Phi[107] = work[7];
    Phi[128] = work[8];
    Phi[8] = work[9];
    Phi[120] = work[9];
    Phi[23] = work[10];
    Phi[121] = work[10];
    Phi[38] = work[11];
    Phi[122] = work[11];
    Phi[144] = work[12];
    Phi[9] = work[13];
    Phi[135] = work[13];
    Phi[24] = work[14];
    Phi[136] = work[14];
    Phi[39] = work[15];
    Phi[137] = work[15];
    Phi[54] = work[16];
    Phi[138] = work[16];
    Phi[69] = work[17];
    Phi[139] = work[17];
    Phi[84] = work[18];
    Phi[140] = work[18];
    Phi[160] = work[19];
    Phi[10] = work[20];
    Phi[150] = work[20];
    Phi[25] = work[21];
    Phi[151] = work[21];
    Phi[40] = work[22];
    Phi[152] = work[22];
    Phi[55] = work[23];
    Phi[153] = work[23];
    Phi[70] = work[24];
    Phi[154] = work[24];
    Phi[85] = work[25];
    Phi[155] = work[25];
    Phi[176] = work[26];
    Phi[11] = work[27];
    Phi[165] = work[27];
    Phi[26] = work[28];
    Phi[166] = work[28];
    Phi[41] = work[29];
    Phi[167] = work[29];
    Phi[56] = work[30];
    Phi[168] = work[30];
    Phi[71] = work[31];
    Phi[169] = work[31];
    Phi[86] = work[32];
    Phi[170] = work[32];
    Phi[192] = work[33];
    Phi[12] = work[34];
    Phi[180] = work[34];
    Phi[27] = work[35];
    Phi[181] = work[35];
    Phi[42] = work[36];
    Phi[182] = work[36];
    Phi[57] = work[37];
    Phi[183] = work[37];
    Phi[72] = work[38];
    Phi[184] = work[38];
    Phi[87] = work[39];
    Phi[185] = work[39];
    Phi[208] = work[40];
    Phi[13] = work[41];
    Phi[195] = work[41];
    Phi[28] = work[42];
    Phi[196] = work[42];
    Phi[43] = work[43];
    Phi[197] = work[43];
    Phi[58] = work[44];
    Phi[198] = work[44];
    Phi[73] = work[45];
    Phi[199] = work[45];
    Phi[88] = work[46];
    Phi[200] = work[46];
    Phi[224] = work[47];
    Phi[14] = work[48];
    Phi[210] = work[48];
    Phi[29] = work[49];
    Phi[211] = work[49];
    Phi[44] = work[50];
    Phi[212] = work[50];
    Phi[59] = work[51];
    Phi[213] = work[51];
    Phi[74] = work[52];
    Phi[214] = work[52];
    Phi[89] = work[53];
    Phi[215] = work[53];
    Phi[0] = work[54];
    Phi[15] = work[55];
    Phi[1] = work[55];
    Phi[30] = work[56];
    Phi[2] = work[56];
    Phi[45] = work[57];
    Phi[3] = work[57];
    Phi[60] = work[58];
    Phi[4] = work[58];
    Phi[75] = work[59];
    Phi[5] = work[59];
    Phi[16] = work[60];
    Phi[31] = work[61];
    Phi[17] = work[61];
    Phi[46] = work[62];
    Phi[18] = work[62];
    Phi[61] = work[63];
    Phi[19] = work[63];
    Phi[76] = work[64];
    Phi[20] = work[64];
    Phi[32] = work[65];
    Phi[47] = work[66];
    Phi[33] = work[66];
    Phi[62] = work[67];
    Phi[34] = work[67];
    Phi[77] = work[68];
    Phi[35] = work[68];
    Phi[48] = work[69];
    Phi[63] = work[70];
    Phi[49] = work[70];
    Phi[78] = work[71];
    Phi[50] = work[71];
    Phi[64] = work[72];
    Phi[79] = work[73];
    Phi[65] = work[73];
    Phi[80] = work[74];
    return 0;
}

int smallsat_mw_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    int i;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    for (i = 0; i < SMALLSAT_MW_NV; ++i) vbar[i] = work[SMALLSAT_MW_NSLOT_ + i];
    return 0;
}

int smallsat_mw_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NSLOT_;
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
    const double t147 = -t100*t32 - t102*t32 - t32*t99;
    const double t148 = t25*(t32*t32);
    const double t149 = (p[56]*p[56]*p[56]);
    const double t150 = 0.33333333333333333*p[55]*t149 + t25*(t37*t37) + 1.0*t35*t37;
    const double t151 = -x[15]*t36 - x[15]*t38 - x[16]*t45 - x[16]*t46 - t101*t125 - t101*t126;
    const double t152 = -t108*t56 - t109*t56 - t111*t56;
    const double t153 = t49*(t56*t56);
    const double t154 = (p[68]*p[68]*p[68]);
    const double t155 = 0.33333333333333333*p[67]*t154 + t49*(t61*t61) + 1.0*t59*t61;
    const double t156 = -x[17]*t60 - x[17]*t62 - x[18]*t69 - x[18]*t70 - t110*t131 - t110*t132;
    const double t157 = -t117*t80 - t118*t80 - t120*t80;
    const double t158 = t73*(t80*t80);
    const double t159 = (p[80]*p[80]*p[80]);
    const double t160 = 0.33333333333333333*p[79]*t159 + t73*(t85*t85) + 1.0*t83*t85;
    const double t161 = -x[19]*t84 - x[19]*t86 - x[20]*t93 - x[20]*t94 - t119*t137 - t119*t138;
    const double t162 = -t125*t32 - t126*t32;
    const double t163 = (x[15]*x[15]);
    const double t164 = (x[16]*x[16]);
    const double t165 = t101*t24;
    const double t166 = 1.5659835120792516*x[15]*t165 + 0.8678717902214386*x[16]*t165 + (t101*t101)*t25 + t163*t25 + t164*t25;
    const double t167 = -t131*t56 - t132*t56;
    const double t168 = (x[17]*x[17]);
    const double t169 = (x[18]*x[18]);
    const double t170 = t110*t48;
    const double t171 = 1.5659835120792516*x[17]*t170 + 0.8678717902214386*x[18]*t170 + (t110*t110)*t49 + t168*t49 + t169*t49;
    const double t172 = -t137*t80 - t138*t80;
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
    const double *vb = work + SMALLSAT_MW_NSLOT_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    P[0] = u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2] + u[6]*vb[6] + u[7]*vb[7] + u[8]*vb[8];
    return 0;
}

int smallsat_mw_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NSLOT_;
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
    const double t53 = -t42*t44 - t42*t52;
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
    const double t76 = -t65*t67 - t65*t75;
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
    const double t99 = -t88*t90 - t88*t98;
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
    const double t297 = -t130 - t261*t42 - t262*t42;
    const double t298 = -x[15]*t226 - x[15]*t227 - x[16]*t231 - x[16]*t232 - t113;
    const double t299 = -t134 - t268*t65 - t269*t65;
    const double t300 = -x[17]*t238 - x[17]*t239 - x[18]*t243 - x[18]*t244 - t119;
    const double t301 = -t138 - t275*t88 - t276*t88;
    const double t302 = -x[19]*t250 - x[19]*t251 - x[20]*t255 - x[20]*t256 - t125;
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
    y[24] = p[19]*t216 + p[31]*t217 + p[43]*t218 + (1.0/2.0)*p[18]*(t8*t8) + (1.0/2.0)*p[30]*(t19*t19) + (1.0/2.0)*p[42]*(t30*t30) + (1.0/2.0)*p[16]*(t9*t9) + (1.0/2.0)*p[28]*(t20*t20) + (1.0/2.0)*p[40]*(t31*t31) + p[20]*t219 + p[32]*t220 + p[44]*t221 + p[17]*t216 + p[17]*t219 + p[29]*t217 + p[29]*t220 + p[41]*t218 + p[41]*t221 + (1.0/2.0)*vb[9]*(vb[9]*t51 - t222*t224 + t222*t229 + t225*t228) + (1.0/2.0)*vb[10]*(vb[10]*t51 - t224*t230 + t225*t233 + t229*t230) + (1.0/2.0)*vb[11]*(vb[11]*t74 - t234*t236 + t234*t241 + t237*t240) + (1.0/2.0)*vb[12]*(vb[12]*t74 - t236*t242 + t237*t245 + t241*t242) + (1.0/2.0)*vb[13]*(vb[13]*t97 - t246*t248 + t246*t253 + t249*t252) + (1.0/2.0)*vb[14]*(vb[14]*t97 - t248*t254 + t249*t257 + t253*t254) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + t209 + t212 + t215 + (1.0/2.0)*t223*(t223*(t112 + t304) + t225*t53 + t260*t298 + t263*t291 - t279*t42 - t280*t42 - t282*t42) + (1.0/2.0)*t225*(vb[9]*t228 + vb[10]*t233 + t223*t53 + t225*(t304 + t63) + t229*t281 + t258*t264 + t260*t297) + (1.0/2.0)*t229*(-t224*t51 + t225*t281 + t279 + t280 + t282) + (1.0/2.0)*t235*(t235*(t118 + t306) + t237*t76 + t267*t300 + t270*t293 - t283*t65 - t284*t65 - t286*t65) + (1.0/2.0)*t237*(vb[11]*t240 + vb[12]*t245 + t235*t76 + t237*(t306 + t86) + t241*t285 + t265*t271 + t267*t299) + (1.0/2.0)*t241*(-t236*t74 + t237*t285 + t283 + t284 + t286) + (1.0/2.0)*t247*(t247*(t124 + t308) + t249*t99 + t274*t302 + t277*t295 - t287*t88 - t288*t88 - t290*t88) + (1.0/2.0)*t249*(vb[13]*t252 + vb[14]*t257 + t247*t99 + t249*(t109 + t308) + t253*t289 + t272*t278 + t274*t301) + (1.0/2.0)*t253*(-t248*t97 + t249*t289 + t287 + t288 + t290) + (1.0/2.0)*t258*(t225*t264 + t259 + t260*t42*t51) + (1.0/2.0)*t260*(t131*t260 + t223*t298 + t225*t297 + t259*t42 + t291*t292) + (1.0/2.0)*t265*(t237*t271 + t266 + t267*t65*t74) + (1.0/2.0)*t267*(t135*t267 + t235*t300 + t237*t299 + t266*t65 + t293*t294) + (1.0/2.0)*t272*(t249*t278 + t273 + t274*t88*t97) + (1.0/2.0)*t274*(t139*t274 + t247*t302 + t249*t301 + t273*t88 + t295*t296) + (1.0/2.0)*t291*(t223*t263 + t260*t292 + t291*t51) + (1.0/2.0)*t293*(t235*t270 + t267*t294 + t293*t74) + (1.0/2.0)*t295*(t247*t277 + t274*t296 + t295*t97) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    return 0;
}
