/* smallsat_cmg.c -- equations of motion of the flexible spacecraft model "smallsat_cmg" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/smallsat_cmg.toml"
 * sha256:      "73df8301412d2e16d16280ac9f4afac64d487f2802c18ad9887d6fe1c6d14ace"
 * description: "Small flexible satellite, 3 orthogonal single-gimbal CMGs, 3 one-metre beams (Ford 1997, Tables 4 and 6, Sec. 6.1.4)"
 *
 * Stage 1 computes the structural nonzeros of Phi and b = pbar - p0 from (x, p) into work,
 * stage 2 solves Phi vbar = b in place (LDL^T, D's blocks first, then the Schur complement),
 * stage 3 evaluates the function's expressions of (x, u, p, vbar).  See smallsat_cmg.h.
 */
#include <math.h>

#include "smallsat_cmg.h"

/* work layout: [0, SMALLSAT_CMG_NSLOT_) packed Phi -> its factors; then vbar (SMALLSAT_CMG_NV) */
#define SMALLSAT_CMG_NSLOT_ 75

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

static int smallsat_cmg_finite_(const double *restrict a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* stage 1: L = the structural nonzeros of Phi(x, p) (packed, elimination order), v = pbar - p0 */
static void smallsat_cmg_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L, double *restrict v)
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
    const double a115 = -a110*a14 - a112*a14 - a114*a14;
    const double a116 = 0.5*a17;
    const double a117 = -a113*a116 - a114*a23 - a18*x[18] - a25*x[18] - a32*x[19] - a33*x[19];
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
    const double a129 = -a124*a37 - a126*a37 - a128*a37;
    const double a130 = 0.5*a40;
    const double a131 = -a127*a130 - a128*a46 - a41*x[20] - a48*x[20] - a55*x[21] - a56*x[21];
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
    const double a143 = -a138*a60 - a140*a60 - a142*a60;
    const double a144 = 0.5*a63;
    const double a145 = -a141*a144 - a142*a69 - a64*x[22] - a71*x[22] - a78*x[23] - a79*x[23];
    const double a146 = a65*p[73];
    const double a147 = a13*a23;
    const double a148 = -a116*a14 - a14*a147;
    const double a149 = 1.5659835120792516*a109*a113 + 0.8678717902214386*a111*a113 + (a113*a113)*a13 + a13*(x[18]*x[18]) + a13*(x[19]*x[19]);
    const double a150 = a106 + a149;
    const double a151 = a36*a46;
    const double a152 = -a130*a37 - a151*a37;
    const double a153 = 1.5659835120792516*a123*a127 + 0.8678717902214386*a125*a127 + (a127*a127)*a36 + a36*(x[20]*x[20]) + a36*(x[21]*x[21]);
    const double a154 = a120 + a153;
    const double a155 = a59*a69;
    const double a156 = -a144*a60 - a155*a60;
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
    const double a303 = p[16]*p[21];
    const double a304 = p[28]*p[33];
    const double a305 = p[40]*p[45];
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
    v[0] = -a101*a304 - a103*a305 - a303*a99 + x[0];
    v[1] = -a171*a303 - a173*a304 - a175*a305 + x[1];
    v[2] = -a201*a303 - a203*a304 - a205*a305 + x[2];
    v[3] = x[3];
    v[4] = x[4];
    v[5] = x[5];
    v[6] = x[6];
    v[7] = x[7];
    v[8] = x[8];
    v[9] = x[12];
    v[10] = x[13];
    v[11] = x[14];
    v[12] = x[15];
    v[13] = x[16];
    v[14] = x[17];
}

/* stage 2: Phi vbar = v in place; L is overwritten by the factors.  0 ok, 2 not PD */
static int smallsat_cmg_solve_(double *restrict L, double *restrict v)
{
    double d, r;
    double t[6];
    /* factorization Phi = L diag(d) L^T: L (unit lower) overwrites the off-diagonal slots, */
    /* 1/d the diagonal ones.  Pivots 0..8 factor D's blocks and leave the Schur */
    /* complement S = R - C D^-1 C^T in the R slots; pivots 9..14 factor S. */
    /* --- D: device and modal velocities --- */
    /* pivot 0: delta_dot_1 (3 coupled) */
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
    /* pivot 1: delta_dot_2 (3 coupled) */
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
    /* pivot 2: delta_dot_3 (3 coupled) */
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

/* stages 1 and 2: vbar = work + SMALLSAT_CMG_NSLOT_ */
static int smallsat_cmg_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    smallsat_cmg_phi_blocks_(x, p, work, work + SMALLSAT_CMG_NSLOT_);
    return smallsat_cmg_solve_(work, work + SMALLSAT_CMG_NSLOT_);
}

int smallsat_cmg_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NSLOT_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    const double t0 = cos(x[9]);
    const double t1 = sin(x[9]);
    const double t2 = -p[14]*p[12] + p[15]*p[11];
    const double t3 = p[13]*p[12] - p[15]*p[10];
    const double t4 = -p[13]*p[11] + p[14]*p[10];
    const double t5 = vb[0]*(p[10]*t0 - t1*t2) + vb[1]*(p[11]*t0 - t1*t3) + vb[2]*(p[12]*t0 - t1*t4);
    const double t6 = p[10]*t1 + t0*t2;
    const double t7 = p[11]*t1 + t0*t3;
    const double t8 = p[12]*t1 + t0*t4;
    const double t9 = t5*(vb[0]*t6 + vb[1]*t7 + vb[2]*t8);
    const double t10 = -vb[0]*t6 - vb[1]*t7 - vb[2]*t8;
    const double t11 = cos(x[10]);
    const double t12 = sin(x[10]);
    const double t13 = -p[26]*p[24] + p[27]*p[23];
    const double t14 = p[25]*p[24] - p[27]*p[22];
    const double t15 = -p[25]*p[23] + p[26]*p[22];
    const double t16 = vb[0]*(p[22]*t11 - t12*t13) + vb[1]*(p[23]*t11 - t12*t14) + vb[2]*(p[24]*t11 - t12*t15);
    const double t17 = p[22]*t12 + t11*t13;
    const double t18 = p[23]*t12 + t11*t14;
    const double t19 = p[24]*t12 + t11*t15;
    const double t20 = t16*(vb[0]*t17 + vb[1]*t18 + vb[2]*t19);
    const double t21 = -vb[0]*t17 - vb[1]*t18 - vb[2]*t19;
    const double t22 = cos(x[11]);
    const double t23 = sin(x[11]);
    const double t24 = -p[38]*p[36] + p[39]*p[35];
    const double t25 = p[37]*p[36] - p[39]*p[34];
    const double t26 = -p[37]*p[35] + p[38]*p[34];
    const double t27 = vb[0]*(p[34]*t22 - t23*t24) + vb[1]*(p[35]*t22 - t23*t25) + vb[2]*(p[36]*t22 - t23*t26);
    const double t28 = p[34]*t23 + t22*t24;
    const double t29 = p[35]*t23 + t22*t25;
    const double t30 = p[36]*t23 + t22*t26;
    const double t31 = t27*(vb[0]*t28 + vb[1]*t29 + vb[2]*t30);
    const double t32 = -vb[0]*t28 - vb[1]*t29 - vb[2]*t30;
    const double t33 = p[57]/(p[56]*p[56]*p[56]);
    const double t34 = p[56]*p[55];
    const double t35 = 0.3914958780198129*t34;
    const double t36 = p[52]*vb[0] + p[53]*vb[1] + p[54]*vb[2];
    const double t37 = 1.0/p[56];
    const double t38 = p[49]*t37;
    const double t39 = p[50]*t37;
    const double t40 = p[51]*t37;
    const double t41 = t38*vb[3] + t39*vb[4] + t40*vb[5];
    const double t42 = t36*t41;
    const double t43 = vb[0]*t38 + vb[1]*t39 + vb[2]*t40;
    const double t44 = p[52]*vb[3] + p[53]*vb[4] + p[54]*vb[5];
    const double t45 = t43*t44;
    const double t46 = p[46]*p[52] + p[47]*p[53] + p[48]*p[54];
    const double t47 = 0.7829917560396258*t34;
    const double t48 = t46*t47;
    const double t49 = (p[56]*p[56])*p[55];
    const double t50 = p[46]*t38 + p[47]*t39 + p[48]*t40;
    const double t51 = -t47*t50 - 0.5688257437099108*t49;
    const double t52 = t37*(p[53]*p[51] - p[54]*p[50]);
    const double t53 = t37*(-p[52]*p[51] + p[54]*p[49]);
    const double t54 = t37*(p[52]*p[50] - p[53]*p[49]);
    const double t55 = vb[0]*t52 + vb[1]*t53 + vb[2]*t54;
    const double t56 = (1.0/2.0)*t55;
    const double t57 = 2.0*t34;
    const double t58 = t34*(p[46]*t52 + p[47]*t53 + p[48]*t54);
    const double t59 = x[18]*t57 + 1.5659835120792516*t58;
    const double t60 = (1.0/2.0)*t36;
    const double t61 = (1.0/2.0)*t43;
    const double t62 = 0.21696794755535965*t34;
    const double t63 = 0.4339358951107193*t34;
    const double t64 = t46*t63;
    const double t65 = -0.09076678688638697*t49 - t50*t63;
    const double t66 = x[19]*t57 + 0.8678717902214386*t58;
    const double t67 = p[69]/(p[68]*p[68]*p[68]);
    const double t68 = p[68]*p[67];
    const double t69 = 0.3914958780198129*t68;
    const double t70 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t71 = 1.0/p[68];
    const double t72 = p[61]*t71;
    const double t73 = p[62]*t71;
    const double t74 = p[63]*t71;
    const double t75 = t72*vb[3] + t73*vb[4] + t74*vb[5];
    const double t76 = t70*t75;
    const double t77 = vb[0]*t72 + vb[1]*t73 + vb[2]*t74;
    const double t78 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t79 = t77*t78;
    const double t80 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t81 = 0.7829917560396258*t68;
    const double t82 = t80*t81;
    const double t83 = (p[68]*p[68])*p[67];
    const double t84 = p[58]*t72 + p[59]*t73 + p[60]*t74;
    const double t85 = -t81*t84 - 0.5688257437099108*t83;
    const double t86 = t71*(p[65]*p[63] - p[66]*p[62]);
    const double t87 = t71*(-p[64]*p[63] + p[66]*p[61]);
    const double t88 = t71*(p[64]*p[62] - p[65]*p[61]);
    const double t89 = vb[0]*t86 + vb[1]*t87 + vb[2]*t88;
    const double t90 = (1.0/2.0)*t89;
    const double t91 = 2.0*t68;
    const double t92 = t68*(p[58]*t86 + p[59]*t87 + p[60]*t88);
    const double t93 = x[20]*t91 + 1.5659835120792516*t92;
    const double t94 = (1.0/2.0)*t70;
    const double t95 = (1.0/2.0)*t77;
    const double t96 = 0.21696794755535965*t68;
    const double t97 = 0.4339358951107193*t68;
    const double t98 = t80*t97;
    const double t99 = -0.09076678688638697*t83 - t84*t97;
    const double t100 = x[21]*t91 + 0.8678717902214386*t92;
    const double t101 = p[81]/(p[80]*p[80]*p[80]);
    const double t102 = p[80]*p[79];
    const double t103 = 0.3914958780198129*t102;
    const double t104 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t105 = 1.0/p[80];
    const double t106 = p[73]*t105;
    const double t107 = p[74]*t105;
    const double t108 = p[75]*t105;
    const double t109 = t106*vb[3] + t107*vb[4] + t108*vb[5];
    const double t110 = t104*t109;
    const double t111 = vb[0]*t106 + vb[1]*t107 + vb[2]*t108;
    const double t112 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t113 = t111*t112;
    const double t114 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t115 = 0.7829917560396258*t102;
    const double t116 = t114*t115;
    const double t117 = (p[80]*p[80])*p[79];
    const double t118 = p[70]*t106 + p[71]*t107 + p[72]*t108;
    const double t119 = -t115*t118 - 0.5688257437099108*t117;
    const double t120 = t105*(p[77]*p[75] - p[78]*p[74]);
    const double t121 = t105*(-p[76]*p[75] + p[78]*p[73]);
    const double t122 = t105*(p[76]*p[74] - p[77]*p[73]);
    const double t123 = vb[0]*t120 + vb[1]*t121 + vb[2]*t122;
    const double t124 = (1.0/2.0)*t123;
    const double t125 = 2.0*t102;
    const double t126 = t102*(p[70]*t120 + p[71]*t121 + p[72]*t122);
    const double t127 = x[22]*t125 + 1.5659835120792516*t126;
    const double t128 = (1.0/2.0)*t104;
    const double t129 = (1.0/2.0)*t111;
    const double t130 = 0.21696794755535965*t102;
    const double t131 = 0.4339358951107193*t102;
    const double t132 = t114*t131;
    const double t133 = -0.09076678688638697*t117 - t118*t131;
    const double t134 = x[23]*t125 + 0.8678717902214386*t126;
    const double t135 = (1.0/2.0)*vb[0];
    const double t136 = (1.0/2.0)*x[26];
    const double t137 = (1.0/2.0)*x[27];
    const double t138 = (1.0/2.0)*vb[1];
    const double t139 = (1.0/2.0)*vb[2];
    xdot[0] = u[0] + x[1]*vb[2] - x[2]*vb[1] + x[4]*vb[5] - x[5]*vb[4];
    xdot[1] = u[1] - x[0]*vb[2] + x[2]*vb[0] - x[3]*vb[5] + x[5]*vb[3];
    xdot[2] = u[2] + x[0]*vb[1] - x[1]*vb[0] + x[3]*vb[4] - x[4]*vb[3];
    xdot[3] = u[3] - vb[1]*x[5] + vb[2]*x[4];
    xdot[4] = u[4] + vb[0]*x[5] - vb[2]*x[3];
    xdot[5] = u[5] - vb[0]*x[4] + vb[1]*x[3];
    xdot[6] = p[18]*t10*t5 + p[16]*t10*(p[21] + t5) + p[20]*t9 + p[17]*t9 + u[6];
    xdot[7] = p[30]*t16*t21 + p[28]*t21*(p[33] + t16) + p[32]*t20 + p[29]*t20 + u[7];
    xdot[8] = p[42]*t27*t32 + p[40]*t32*(p[45] + t27) + p[44]*t31 + p[41]*t31 + u[8];
    xdot[9] = vb[6];
    xdot[10] = vb[7];
    xdot[11] = vb[8];
    xdot[12] = -12.362363368326191*x[18]*t33 - t35*t42 + t35*t45 + t56*(-t36*t48 + t43*t51) + t60*(t36*t59 - t41*t47 - t48*t55) + t61*(t43*t59 + t44*t47 + t51*t55);
    xdot[13] = -485.51881851337106*x[19]*t33 - t42*t62 + t45*t62 + t56*(-t36*t64 + t43*t65) + t60*(t36*t66 - t41*t63 - t55*t64) + t61*(t43*t66 + t44*t63 + t55*t65);
    xdot[14] = -12.362363368326191*x[20]*t67 - t69*t76 + t69*t79 + t90*(-t70*t82 + t77*t85) + t94*(t70*t93 - t75*t81 - t82*t89) + t95*(t77*t93 + t78*t81 + t85*t89);
    xdot[15] = -485.51881851337106*x[21]*t67 - t76*t96 + t79*t96 + t90*(-t70*t98 + t77*t99) + t94*(t100*t70 - t75*t97 - t89*t98) + t95*(t100*t77 + t78*t97 + t89*t99);
    xdot[16] = -12.362363368326191*x[22]*t101 - t103*t110 + t103*t113 + t124*(-t104*t116 + t111*t119) + t128*(t104*t127 - t109*t115 - t116*t123) + t129*(t111*t127 + t112*t115 + t119*t123);
    xdot[17] = -485.51881851337106*x[23]*t101 - t110*t130 + t113*t130 + t124*(-t104*t132 + t111*t133) + t128*(t104*t134 - t109*t131 - t123*t132) + t129*(t111*t134 + t112*t131 + t123*t133);
    xdot[18] = vb[9];
    xdot[19] = vb[10];
    xdot[20] = vb[11];
    xdot[21] = vb[12];
    xdot[22] = vb[13];
    xdot[23] = vb[14];
    xdot[24] = -vb[1]*t136 - vb[2]*t137 - x[25]*t135;
    xdot[25] = -vb[1]*t137 + vb[2]*t136 + x[24]*t135;
    xdot[26] = x[24]*t138 - x[25]*t139 + x[27]*t135;
    xdot[27] = x[24]*t139 + x[25]*t138 - x[26]*t135;
    return 0;
}

int smallsat_cmg_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    smallsat_cmg_phi_blocks_(x, p, work, work + SMALLSAT_CMG_NSLOT_);
    for (i = 0; i < SMALLSAT_CMG_NV * SMALLSAT_CMG_NV; ++i) Phi[i] = 0.0;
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

int smallsat_cmg_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    int i;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    for (i = 0; i < SMALLSAT_CMG_NV; ++i) vbar[i] = work[SMALLSAT_CMG_NSLOT_ + i];
    return 0;
}

int smallsat_cmg_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NSLOT_;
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
    const double t147 = -t100*t32 - t102*t32 - t32*t99;
    const double t148 = t25*(t32*t32);
    const double t149 = (p[56]*p[56]*p[56]);
    const double t150 = 0.33333333333333333*p[55]*t149 + t25*(t37*t37) + 1.0*t35*t37;
    const double t151 = -x[18]*t36 - x[18]*t38 - x[19]*t45 - x[19]*t46 - t101*t125 - t101*t126;
    const double t152 = -t108*t56 - t109*t56 - t111*t56;
    const double t153 = t49*(t56*t56);
    const double t154 = (p[68]*p[68]*p[68]);
    const double t155 = 0.33333333333333333*p[67]*t154 + t49*(t61*t61) + 1.0*t59*t61;
    const double t156 = -x[20]*t60 - x[20]*t62 - x[21]*t69 - x[21]*t70 - t110*t131 - t110*t132;
    const double t157 = -t117*t80 - t118*t80 - t120*t80;
    const double t158 = t73*(t80*t80);
    const double t159 = (p[80]*p[80]*p[80]);
    const double t160 = 0.33333333333333333*p[79]*t159 + t73*(t85*t85) + 1.0*t83*t85;
    const double t161 = -x[22]*t84 - x[22]*t86 - x[23]*t93 - x[23]*t94 - t119*t137 - t119*t138;
    const double t162 = -t125*t32 - t126*t32;
    const double t163 = (x[18]*x[18]);
    const double t164 = (x[19]*x[19]);
    const double t165 = t101*t24;
    const double t166 = 1.5659835120792516*x[18]*t165 + 0.8678717902214386*x[19]*t165 + (t101*t101)*t25 + t163*t25 + t164*t25;
    const double t167 = -t131*t56 - t132*t56;
    const double t168 = (x[20]*x[20]);
    const double t169 = (x[21]*x[21]);
    const double t170 = t110*t48;
    const double t171 = 1.5659835120792516*x[20]*t170 + 0.8678717902214386*x[21]*t170 + (t110*t110)*t49 + t168*t49 + t169*t49;
    const double t172 = -t137*t80 - t138*t80;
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
    const double *vb = work + SMALLSAT_CMG_NSLOT_;
    if (!smallsat_cmg_finite_(x, SMALLSAT_CMG_NX) || !smallsat_cmg_finite_(u, SMALLSAT_CMG_NU) || !smallsat_cmg_finite_(p, SMALLSAT_CMG_NP)) return 1;
    if (smallsat_cmg_vbar_(x, p, work)) return 2;
    P[0] = vb[6]*u[6] + vb[7]*u[7] + vb[8]*u[8] + u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2];
    return 0;
}

int smallsat_cmg_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + SMALLSAT_CMG_NSLOT_;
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
    const double t315 = -t130 - t279*t42 - t280*t42;
    const double t316 = -x[18]*t244 - x[18]*t245 - x[19]*t249 - x[19]*t250 - t113;
    const double t317 = -t134 - t286*t65 - t287*t65;
    const double t318 = -x[20]*t256 - x[20]*t257 - x[21]*t261 - x[21]*t262 - t119;
    const double t319 = -t138 - t293*t88 - t294*t88;
    const double t320 = -x[22]*t268 - x[22]*t269 - x[23]*t273 - x[23]*t274 - t125;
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
    y[24] = p[19]*t228 + p[31]*t229 + p[43]*t230 + (1.0/2.0)*p[18]*(t234*t234) + (1.0/2.0)*p[30]*(t235*t235) + (1.0/2.0)*p[42]*(t236*t236) + (1.0/2.0)*p[16]*(t237*t237) + (1.0/2.0)*p[28]*(t238*t238) + (1.0/2.0)*p[40]*(t239*t239) + p[20]*t231 + p[32]*t232 + p[44]*t233 + p[17]*t228 + p[17]*t231 + p[29]*t229 + p[29]*t232 + p[41]*t230 + p[41]*t233 + (1.0/2.0)*vb[9]*(vb[9]*t51 - t240*t242 + t240*t247 + t243*t246) + (1.0/2.0)*vb[10]*(vb[10]*t51 - t242*t248 + t243*t251 + t247*t248) + (1.0/2.0)*vb[11]*(vb[11]*t74 - t252*t254 + t252*t259 + t255*t258) + (1.0/2.0)*vb[12]*(vb[12]*t74 - t254*t260 + t255*t263 + t259*t260) + (1.0/2.0)*vb[13]*(vb[13]*t97 - t264*t266 + t264*t271 + t267*t270) + (1.0/2.0)*vb[14]*(vb[14]*t97 - t266*t272 + t267*t275 + t271*t272) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) - t12*t238 - t17*t239 + t221 + t224 + t227 - t237*t7 + (1.0/2.0)*t241*(t241*(t112 + t322) + t243*t53 + t278*t316 + t281*t309 - t297*t42 - t298*t42 - t300*t42) + (1.0/2.0)*t243*(vb[9]*t246 + vb[10]*t251 + t241*t53 + t243*(t322 + t63) + t247*t299 + t276*t282 + t278*t315) + (1.0/2.0)*t247*(-t242*t51 + t243*t299 + t297 + t298 + t300) + (1.0/2.0)*t253*(t253*(t118 + t324) + t255*t76 + t285*t318 + t288*t311 - t301*t65 - t302*t65 - t304*t65) + (1.0/2.0)*t255*(vb[11]*t258 + vb[12]*t263 + t253*t76 + t255*(t324 + t86) + t259*t303 + t283*t289 + t285*t317) + (1.0/2.0)*t259*(-t254*t74 + t255*t303 + t301 + t302 + t304) + (1.0/2.0)*t265*(t265*(t124 + t326) + t267*t99 + t292*t320 + t295*t313 - t305*t88 - t306*t88 - t308*t88) + (1.0/2.0)*t267*(vb[13]*t270 + vb[14]*t275 + t265*t99 + t267*(t109 + t326) + t271*t307 + t290*t296 + t292*t319) + (1.0/2.0)*t271*(-t266*t97 + t267*t307 + t305 + t306 + t308) + (1.0/2.0)*t276*(t243*t282 + t277 + t278*t42*t51) + (1.0/2.0)*t278*(t131*t278 + t241*t316 + t243*t315 + t277*t42 + t309*t310) + (1.0/2.0)*t283*(t255*t289 + t284 + t285*t65*t74) + (1.0/2.0)*t285*(t135*t285 + t253*t318 + t255*t317 + t284*t65 + t311*t312) + (1.0/2.0)*t290*(t267*t296 + t291 + t292*t88*t97) + (1.0/2.0)*t292*(t139*t292 + t265*t320 + t267*t319 + t291*t88 + t313*t314) + (1.0/2.0)*t309*(t241*t281 + t278*t310 + t309*t51) + (1.0/2.0)*t311*(t253*t288 + t285*t312 + t311*t74) + (1.0/2.0)*t313*(t265*t295 + t292*t314 + t313*t97) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    return 0;
}
