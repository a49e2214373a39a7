/* hubble.c -- equations of motion of the flexible spacecraft model "hubble" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/hubble.toml"
 * sha256:      "92326f0229a7a62d7066edd97d933b50c7d4ab806c51c419a5980587c9ad4814"
 * description: "Flexible Hubble Space Telescope model: 4 CMGs on the reaction-wheel spin axes, 2 solar arrays as 6 Euler-Bernoulli beams (Ford 1997, Tables 7 and 8, Sec. 6.2)"
 *
 * Stage 1 computes the structural nonzeros of Phi and b = pbar - p0 from (x, p) into work,
 * stage 2 solves Phi vbar = b in place (LDL^T, D's blocks first, then the Schur complement),
 * stage 3 evaluates the function's expressions of (x, u, p, vbar).  See hubble.h.
 */
#include <math.h>

#include "hubble.h"

/* work layout: [0, HUBBLE_NSLOT_) packed Phi -> its factors; then vbar (HUBBLE_NV) */
#define HUBBLE_NSLOT_ 121

const char *const hubble_state_names[HUBBLE_NX] = {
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
    "h_nu_1_1",
    "h_nu_1_2",
    "h_nu_2_1",
    "h_nu_2_2",
    "h_nu_3_1",
    "h_nu_3_2",
    "h_nu_4_1",
    "h_nu_4_2",
    "h_nu_5_1",
    "h_nu_5_2",
    "h_nu_6_1",
    "h_nu_6_2",
    "nu_1_1",
    "nu_1_2",
    "nu_2_1",
    "nu_2_2",
    "nu_3_1",
    "nu_3_2",
    "nu_4_1",
    "nu_4_2",
    "nu_5_1",
    "nu_5_2",
    "nu_6_1",
    "nu_6_2",
    "q_0",
    "q_1",
    "q_2",
    "q_3"
};

const char *const hubble_input_names[HUBBLE_NU] = {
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

const char *const hubble_param_names[HUBBLE_NP] = {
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
    "omega_swr_4",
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
    "EI_3",
    "b_4_x",
    "b_4_y",
    "b_4_z",
    "r0_4_x",
    "r0_4_y",
    "r0_4_z",
    "n_4_x",
    "n_4_y",
    "n_4_z",
    "rho_4",
    "l_4",
    "EI_4",
    "b_5_x",
    "b_5_y",
    "b_5_z",
    "r0_5_x",
    "r0_5_y",
    "r0_5_z",
    "n_5_x",
    "n_5_y",
    "n_5_z",
    "rho_5",
    "l_5",
    "EI_5",
    "b_6_x",
    "b_6_y",
    "b_6_z",
    "r0_6_x",
    "r0_6_y",
    "r0_6_z",
    "n_6_x",
    "n_6_y",
    "n_6_z",
    "rho_6",
    "l_6",
    "EI_6"
};

const char *const hubble_velocity_names[HUBBLE_NV] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "v_x",
    "v_y",
    "v_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "delta_dot_4",
    "mu_1_1",
    "mu_1_2",
    "mu_2_1",
    "mu_2_2",
    "mu_3_1",
    "mu_3_2",
    "mu_4_1",
    "mu_4_2",
    "mu_5_1",
    "mu_5_2",
    "mu_6_1",
    "mu_6_2"
};

const char *const hubble_output_names[HUBBLE_NY] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "delta_dot_4",
    "mu_1_1",
    "mu_1_2",
    "mu_2_1",
    "mu_2_2",
    "mu_3_1",
    "mu_3_2",
    "mu_4_1",
    "mu_4_2",
    "mu_5_1",
    "mu_5_2",
    "mu_6_1",
    "mu_6_2",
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
    "V_app_4",
    "V_app_5",
    "V_app_6",
    "E"
};

static const double hubble_defaults_[HUBBLE_NP] = {
    10788.0,
    0.0,
    0.0,
    0.0,
    68322.26,
    37.15,
    -1283.81,
    74130.14,
    53.96,
    23504.51,
    -0.6644630243886747,
    -0.6644630243886747,
    0.3420201433256688,
    0.2418447626479753,
    0.2418447626479753,
    0.9396926207859083,
    8.62,
    4.31,
    0.0,
    0.0,
    0.0,
    356.03248259860794,
    -0.6644630243886747,
    -0.6644630243886747,
    -0.3420201433256688,
    0.2418447626479753,
    0.2418447626479753,
    -0.9396926207859083,
    8.62,
    4.31,
    0.0,
    0.0,
    0.0,
    356.03248259860794,
    -0.6644630243886747,
    0.6644630243886747,
    0.3420201433256688,
    0.2418447626479753,
    -0.2418447626479753,
    0.9396926207859083,
    8.62,
    4.31,
    0.0,
    0.0,
    0.0,
    356.03248259860794,
    -0.6644630243886747,
    0.6644630243886747,
    -0.3420201433256688,
    0.2418447626479753,
    -0.2418447626479753,
    -0.9396926207859083,
    8.62,
    4.31,
    0.0,
    0.0,
    0.0,
    356.03248259860794,
    0.0,
    4.0,
    1.1,
    0.0,
    0.0,
    4.0,
    0.0,
    1.0,
    0.0,
    3.0625,
    4.0,
    25.037,
    0.0,
    4.0,
    1.1,
    0.0,
    0.0,
    -4.0,
    0.0,
    -1.0,
    0.0,
    3.0625,
    4.0,
    25.037,
    0.0,
    -4.0,
    1.1,
    0.0,
    0.0,
    4.0,
    0.0,
    1.0,
    0.0,
    3.0625,
    4.0,
    25.037,
    0.0,
    -4.0,
    1.1,
    0.0,
    0.0,
    -4.0,
    0.0,
    -1.0,
    0.0,
    3.0625,
    4.0,
    25.037,
    0.0,
    2.0,
    1.1,
    0.0,
    2.0,
    0.0,
    1.0,
    0.0,
    0.0,
    6.125,
    2.0,
    50.074,
    0.0,
    -2.0,
    1.1,
    0.0,
    -2.0,
    0.0,
    -1.0,
    0.0,
    0.0,
    6.125,
    2.0,
    50.074
};

void hubble_default_params(double *restrict p)
{
    int i;
    for (i = 0; i < HUBBLE_NP; ++i) p[i] = hubble_defaults_[i];
}

static int hubble_finite_(const double *restrict a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* stage 1: L = the structural nonzeros of Phi(x, p) (packed, elimination order), v = pbar - p0 */
static void hubble_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L, double *restrict v)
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
    const double a16 = p[68]*p[67];
    const double a17 = 1.0*a16;
    const double a18 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double a19 = 0.7829917560396258*p[67];
    const double a20 = a18*a19;
    const double a21 = (p[68]*p[68])*p[67];
    const double a22 = 0.5688257437099108*a21;
    const double a23 = 1.0/p[68];
    const double a24 = a23*p[58];
    const double a25 = a23*p[59];
    const double a26 = a23*p[60];
    const double a27 = a24*p[61] + a25*p[62] + a26*p[63];
    const double a28 = a16*a27;
    const double a29 = 0.7829917560396258*a28;
    const double a30 = a22 + a29;
    const double a31 = p[65]*p[63] - p[66]*p[62];
    const double a32 = -p[64]*p[63] + p[66]*p[61];
    const double a33 = p[64]*p[62] - p[65]*p[61];
    const double a34 = 0.4339358951107193*p[67];
    const double a35 = a18*a34;
    const double a36 = 0.09076678688638697*a21;
    const double a37 = 0.4339358951107193*a28;
    const double a38 = a36 + a37;
    const double a39 = p[80]*p[79];
    const double a40 = 1.0*a39;
    const double a41 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double a42 = 0.7829917560396258*p[79];
    const double a43 = a41*a42;
    const double a44 = (p[80]*p[80])*p[79];
    const double a45 = 0.5688257437099108*a44;
    const double a46 = 1.0/p[80];
    const double a47 = a46*p[70];
    const double a48 = a46*p[71];
    const double a49 = a46*p[72];
    const double a50 = a47*p[73] + a48*p[74] + a49*p[75];
    const double a51 = a39*a50;
    const double a52 = 0.7829917560396258*a51;
    const double a53 = a45 + a52;
    const double a54 = p[77]*p[75] - p[78]*p[74];
    const double a55 = -p[76]*p[75] + p[78]*p[73];
    const double a56 = p[76]*p[74] - p[77]*p[73];
    const double a57 = 0.4339358951107193*p[79];
    const double a58 = a41*a57;
    const double a59 = 0.09076678688638697*a44;
    const double a60 = 0.4339358951107193*a51;
    const double a61 = a59 + a60;
    const double a62 = p[92]*p[91];
    const double a63 = 1.0*a62;
    const double a64 = p[82]*p[88] + p[83]*p[89] + p[84]*p[90];
    const double a65 = 0.7829917560396258*p[91];
    const double a66 = a64*a65;
    const double a67 = (p[92]*p[92])*p[91];
    const double a68 = 0.5688257437099108*a67;
    const double a69 = 1.0/p[92];
    const double a70 = a69*p[82];
    const double a71 = a69*p[83];
    const double a72 = a69*p[84];
    const double a73 = a70*p[85] + a71*p[86] + a72*p[87];
    const double a74 = a62*a73;
    const double a75 = 0.7829917560396258*a74;
    const double a76 = a68 + a75;
    const double a77 = p[89]*p[87] - p[90]*p[86];
    const double a78 = -p[88]*p[87] + p[90]*p[85];
    const double a79 = p[88]*p[86] - p[89]*p[85];
    const double a80 = 0.4339358951107193*p[91];
    const double a81 = a64*a80;
    const double a82 = 0.09076678688638697*a67;
    const double a83 = 0.4339358951107193*a74;
    const double a84 = a82 + a83;
    const double a85 = p[104]*p[103];
    const double a86 = 1.0*a85;
    const double a87 = p[94]*p[100] + p[95]*p[101] + p[96]*p[102];
    const double a88 = 0.7829917560396258*p[103];
    const double a89 = a87*a88;
    const double a90 = (p[104]*p[104])*p[103];
    const double a91 = 0.5688257437099108*a90;
    const double a92 = 1.0/p[104];
    const double a93 = a92*p[94];
    const double a94 = a92*p[95];
    const double a95 = a92*p[96];
    const double a96 = a93*p[97] + a94*p[98] + a95*p[99];
    const double a97 = a85*a96;
    const double a98 = 0.7829917560396258*a97;
    const double a99 = a91 + a98;
    const double a100 = p[101]*p[99] - p[102]*p[98];
    const double a101 = -p[100]*p[99] + p[102]*p[97];
    const double a102 = p[100]*p[98] - p[101]*p[97];
    const double a103 = 0.4339358951107193*p[103];
    const double a104 = a103*a87;
    const double a105 = 0.09076678688638697*a90;
    const double a106 = 0.4339358951107193*a97;
    const double a107 = a105 + a106;
    const double a108 = p[116]*p[115];
    const double a109 = 1.0*a108;
    const double a110 = p[106]*p[112] + p[107]*p[113] + p[108]*p[114];
    const double a111 = 0.7829917560396258*p[115];
    const double a112 = a110*a111;
    const double a113 = (p[116]*p[116])*p[115];
    const double a114 = 0.5688257437099108*a113;
    const double a115 = 1.0/p[116];
    const double a116 = a115*p[106];
    const double a117 = a115*p[107];
    const double a118 = a115*p[108];
    const double a119 = a116*p[109] + a117*p[110] + a118*p[111];
    const double a120 = a108*a119;
    const double a121 = 0.7829917560396258*a120;
    const double a122 = a114 + a121;
    const double a123 = p[113]*p[111] - p[114]*p[110];
    const double a124 = -p[112]*p[111] + p[114]*p[109];
    const double a125 = p[112]*p[110] - p[113]*p[109];
    const double a126 = 0.4339358951107193*p[115];
    const double a127 = a110*a126;
    const double a128 = 0.09076678688638697*a113;
    const double a129 = 0.4339358951107193*a120;
    const double a130 = a128 + a129;
    const double a131 = p[128]*p[127];
    const double a132 = 1.0*a131;
    const double a133 = p[118]*p[124] + p[119]*p[125] + p[120]*p[126];
    const double a134 = 0.7829917560396258*p[127];
    const double a135 = a133*a134;
    const double a136 = (p[128]*p[128])*p[127];
    const double a137 = 0.5688257437099108*a136;
    const double a138 = 1.0/p[128];
    const double a139 = a138*p[118];
    const double a140 = a138*p[119];
    const double a141 = a138*p[120];
    const double a142 = a139*p[121] + a140*p[122] + a141*p[123];
    const double a143 = a131*a142;
    const double a144 = 0.7829917560396258*a143;
    const double a145 = a137 + a144;
    const double a146 = p[125]*p[123] - p[126]*p[122];
    const double a147 = -p[124]*p[123] + p[126]*p[121];
    const double a148 = p[124]*p[122] - p[125]*p[121];
    const double a149 = 0.4339358951107193*p[127];
    const double a150 = a133*a149;
    const double a151 = 0.09076678688638697*a136;
    const double a152 = 0.4339358951107193*a143;
    const double a153 = a151 + a152;
    const double a154 = (p[13]*p[13]);
    const double a155 = (p[25]*p[25]);
    const double a156 = (p[37]*p[37]);
    const double a157 = (p[49]*p[49]);
    const double a158 = sin(x[10]);
    const double a159 = cos(x[10]);
    const double a160 = -p[14]*p[12] + p[15]*p[11];
    const double a161 = a158*p[10] + a159*a160;
    const double a162 = (a161*a161);
    const double a163 = sin(x[11]);
    const double a164 = cos(x[11]);
    const double a165 = -p[26]*p[24] + p[27]*p[23];
    const double a166 = a163*p[22] + a164*a165;
    const double a167 = (a166*a166);
    const double a168 = sin(x[12]);
    const double a169 = cos(x[12]);
    const double a170 = -p[38]*p[36] + p[39]*p[35];
    const double a171 = a168*p[34] + a169*a170;
    const double a172 = (a171*a171);
    const double a173 = sin(x[13]);
    const double a174 = cos(x[13]);
    const double a175 = -p[50]*p[48] + p[51]*p[47];
    const double a176 = a173*p[46] + a174*a175;
    const double a177 = (a176*a176);
    const double a178 = -a158*a160 + a159*p[10];
    const double a179 = (a178*a178);
    const double a180 = -a163*a165 + a164*p[22];
    const double a181 = (a180*a180);
    const double a182 = -a168*a170 + a169*p[34];
    const double a183 = (a182*a182);
    const double a184 = -a173*a175 + a174*p[46];
    const double a185 = (a184*a184);
    const double a186 = a17*(a18*a18);
    const double a187 = a17*(a27*a27) + 1.0*a21*a27 + 0.33333333333333333*(p[68]*p[68]*p[68])*p[67];
    const double a188 = a186 + a187;
    const double a189 = a23*a31;
    const double a190 = a16*x[26];
    const double a191 = 0.7829917560396258*a190;
    const double a192 = a16*x[27];
    const double a193 = 0.4339358951107193*a192;
    const double a194 = a24*a31 + a25*a32 + a26*a33;
    const double a195 = a17*a194;
    const double a196 = -a18*a191 - a18*a193 - a18*a195;
    const double a197 = 0.5*a21;
    const double a198 = -a194*a197 - a195*a27 - a22*x[26] - a29*x[26] - a36*x[27] - a37*x[27];
    const double a199 = a23*p[61];
    const double a200 = a40*(a41*a41);
    const double a201 = a40*(a50*a50) + 1.0*a44*a50 + 0.33333333333333333*(p[80]*p[80]*p[80])*p[79];
    const double a202 = a200 + a201;
    const double a203 = a46*a54;
    const double a204 = a39*x[28];
    const double a205 = 0.7829917560396258*a204;
    const double a206 = a39*x[29];
    const double a207 = 0.4339358951107193*a206;
    const double a208 = a47*a54 + a48*a55 + a49*a56;
    const double a209 = a208*a40;
    const double a210 = -a205*a41 - a207*a41 - a209*a41;
    const double a211 = 0.5*a44;
    const double a212 = -a208*a211 - a209*a50 - a45*x[28] - a52*x[28] - a59*x[29] - a60*x[29];
    const double a213 = a46*p[73];
    const double a214 = a63*(a64*a64);
    const double a215 = a63*(a73*a73) + 1.0*a67*a73 + 0.33333333333333333*(p[92]*p[92]*p[92])*p[91];
    const double a216 = a214 + a215;
    const double a217 = a69*a77;
    const double a218 = a62*x[30];
    const double a219 = 0.7829917560396258*a218;
    const double a220 = a62*x[31];
    const double a221 = 0.4339358951107193*a220;
    const double a222 = a70*a77 + a71*a78 + a72*a79;
    const double a223 = a222*a63;
    const double a224 = -a219*a64 - a221*a64 - a223*a64;
    const double a225 = 0.5*a67;
    const double a226 = -a222*a225 - a223*a73 - a68*x[30] - a75*x[30] - a82*x[31] - a83*x[31];
    const double a227 = a69*p[85];
    const double a228 = a86*(a87*a87);
    const double a229 = a86*(a96*a96) + 1.0*a90*a96 + 0.33333333333333333*(p[104]*p[104]*p[104])*p[103];
    const double a230 = a228 + a229;
    const double a231 = a100*a92;
    const double a232 = a85*x[32];
    const double a233 = 0.7829917560396258*a232;
    const double a234 = a85*x[33];
    const double a235 = 0.4339358951107193*a234;
    const double a236 = a100*a93 + a101*a94 + a102*a95;
    const double a237 = a236*a86;
    const double a238 = -a233*a87 - a235*a87 - a237*a87;
    const double a239 = 0.5*a90;
    const double a240 = -a105*x[33] - a106*x[33] - a236*a239 - a237*a96 - a91*x[32] - a98*x[32];
    const double a241 = a92*p[97];
    const double a242 = a109*(a110*a110);
    const double a243 = a109*(a119*a119) + 1.0*a113*a119 + 0.33333333333333333*(p[116]*p[116]*p[116])*p[115];
    const double a244 = a242 + a243;
    const double a245 = a115*a123;
    const double a246 = a108*x[34];
    const double a247 = 0.7829917560396258*a246;
    const double a248 = a108*x[35];
    const double a249 = 0.4339358951107193*a248;
    const double a250 = a116*a123 + a117*a124 + a118*a125;
    const double a251 = a109*a250;
    const double a252 = -a110*a247 - a110*a249 - a110*a251;
    const double a253 = 0.5*a113;
    const double a254 = -a114*x[34] - a119*a251 - a121*x[34] - a128*x[35] - a129*x[35] - a250*a253;
    const double a255 = a115*p[109];
    const double a256 = a132*(a133*a133);
    const double a257 = a132*(a142*a142) + 1.0*a136*a142 + 0.33333333333333333*(p[128]*p[128]*p[128])*p[127];
    const double a258 = a256 + a257;
    const double a259 = a138*a146;
    const double a260 = a131*x[36];
    const double a261 = 0.7829917560396258*a260;
    const double a262 = a131*x[37];
    const double a263 = 0.4339358951107193*a262;
    const double a264 = a139*a146 + a140*a147 + a141*a148;
    const double a265 = a132*a264;
    const double a266 = -a133*a261 - a133*a263 - a133*a265;
    const double a267 = 0.5*a136;
    const double a268 = -a137*x[36] - a142*a265 - a144*x[36] - a151*x[37] - a152*x[37] - a264*a267;
    const double a269 = a138*p[121];
    const double a270 = a17*a27;
    const double a271 = -a18*a197 - a18*a270;
    const double a272 = a17*(a194*a194) + a17*(x[26]*x[26]) + a17*(x[27]*x[27]) + 1.5659835120792516*a190*a194 + 0.8678717902214386*a192*a194;
    const double a273 = a187 + a272;
    const double a274 = a40*a50;
    const double a275 = -a211*a41 - a274*a41;
    const double a276 = 1.5659835120792516*a204*a208 + 0.8678717902214386*a206*a208 + (a208*a208)*a40 + a40*(x[28]*x[28]) + a40*(x[29]*x[29]);
    const double a277 = a201 + a276;
    const double a278 = a63*a73;
    const double a279 = -a225*a64 - a278*a64;
    const double a280 = 1.5659835120792516*a218*a222 + 0.8678717902214386*a220*a222 + (a222*a222)*a63 + a63*(x[30]*x[30]) + a63*(x[31]*x[31]);
    const double a281 = a215 + a280;
    const double a282 = a86*a96;
    const double a283 = -a239*a87 - a282*a87;
    const double a284 = 1.5659835120792516*a232*a236 + 0.8678717902214386*a234*a236 + (a236*a236)*a86 + a86*(x[32]*x[32]) + a86*(x[33]*x[33]);
    const double a285 = a229 + a284;
    const double a286 = a109*a119;
    const double a287 = -a110*a253 - a110*a286;
    const double a288 = a109*(a250*a250) + a109*(x[34]*x[34]) + a109*(x[35]*x[35]) + 1.5659835120792516*a246*a250 + 0.8678717902214386*a248*a250;
    const double a289 = a243 + a288;
    const double a290 = a132*a142;
    const double a291 = -a133*a267 - a133*a290;
    const double a292 = a132*(a264*a264) + a132*(x[36]*x[36]) + a132*(x[37]*x[37]) + 1.5659835120792516*a260*a264 + 0.8678717902214386*a262*a264;
    const double a293 = a257 + a292;
    const double a294 = a186 + a272;
    const double a295 = a200 + a276;
    const double a296 = a214 + a280;
    const double a297 = a228 + a284;
    const double a298 = a242 + a288;
    const double a299 = a256 + a292;
    const double a300 = p[13]*p[12] - p[15]*p[10];
    const double a301 = a158*p[11] + a159*a300;
    const double a302 = a161*a301;
    const double a303 = p[25]*p[24] - p[27]*p[22];
    const double a304 = a163*p[23] + a164*a303;
    const double a305 = a166*a304;
    const double a306 = p[37]*p[36] - p[39]*p[34];
    const double a307 = a168*p[35] + a169*a306;
    const double a308 = a171*a307;
    const double a309 = p[49]*p[48] - p[51]*p[46];
    const double a310 = a173*p[47] + a174*a309;
    const double a311 = a176*a310;
    const double a312 = -a158*a300 + a159*p[11];
    const double a313 = a178*a312;
    const double a314 = -a163*a303 + a164*p[23];
    const double a315 = a180*a314;
    const double a316 = -a168*a306 + a169*p[35];
    const double a317 = a182*a316;
    const double a318 = -a173*a309 + a174*p[47];
    const double a319 = a184*a318;
    const double a320 = a23*a32;
    const double a321 = a23*p[62];
    const double a322 = a188*a320 + a196*p[65] + a198*a321;
    const double a323 = a46*a55;
    const double a324 = a46*p[74];
    const double a325 = a202*a323 + a210*p[77] + a212*a324;
    const double a326 = a69*a78;
    const double a327 = a69*p[86];
    const double a328 = a216*a326 + a224*p[89] + a226*a327;
    const double a329 = a101*a92;
    const double a330 = a92*p[98];
    const double a331 = a230*a329 + a238*p[101] + a240*a330;
    const double a332 = a115*a124;
    const double a333 = a115*p[110];
    const double a334 = a244*a332 + a252*p[113] + a254*a333;
    const double a335 = a138*a147;
    const double a336 = a138*p[122];
    const double a337 = a258*a335 + a266*p[125] + a268*a336;
    const double a338 = a196*a320 + a271*a321 + a273*p[65];
    const double a339 = a210*a323 + a275*a324 + a277*p[77];
    const double a340 = a224*a326 + a279*a327 + a281*p[89];
    const double a341 = a238*a329 + a283*a330 + a285*p[101];
    const double a342 = a252*a332 + a287*a333 + a289*p[113];
    const double a343 = a266*a335 + a291*a336 + a293*p[125];
    const double a344 = a198*a320 + a271*p[65] + a294*a321;
    const double a345 = a212*a323 + a275*p[77] + a295*a324;
    const double a346 = a226*a326 + a279*p[89] + a296*a327;
    const double a347 = a240*a329 + a283*p[101] + a297*a330;
    const double a348 = a254*a332 + a287*p[113] + a298*a333;
    const double a349 = a268*a335 + a291*p[125] + a299*a336;
    const double a350 = -p[13]*p[11] + p[14]*p[10];
    const double a351 = a158*p[12] + a159*a350;
    const double a352 = a161*a351;
    const double a353 = -p[25]*p[23] + p[26]*p[22];
    const double a354 = a163*p[24] + a164*a353;
    const double a355 = a166*a354;
    const double a356 = -p[37]*p[35] + p[38]*p[34];
    const double a357 = a168*p[36] + a169*a356;
    const double a358 = a171*a357;
    const double a359 = -p[49]*p[47] + p[50]*p[46];
    const double a360 = a173*p[48] + a174*a359;
    const double a361 = a176*a360;
    const double a362 = -a158*a350 + a159*p[12];
    const double a363 = a178*a362;
    const double a364 = -a163*a353 + a164*p[24];
    const double a365 = a180*a364;
    const double a366 = -a168*a356 + a169*p[36];
    const double a367 = a182*a366;
    const double a368 = -a173*a359 + a174*p[48];
    const double a369 = a184*a368;
    const double a370 = a23*a33;
    const double a371 = a23*p[63];
    const double a372 = a188*a370 + a196*p[66] + a198*a371;
    const double a373 = a46*a56;
    const double a374 = a46*p[75];
    const double a375 = a202*a373 + a210*p[78] + a212*a374;
    const double a376 = a69*a79;
    const double a377 = a69*p[87];
    const double a378 = a216*a376 + a224*p[90] + a226*a377;
    const double a379 = a102*a92;
    const double a380 = a92*p[99];
    const double a381 = a230*a379 + a238*p[102] + a240*a380;
    const double a382 = a115*a125;
    const double a383 = a115*p[111];
    const double a384 = a244*a382 + a252*p[114] + a254*a383;
    const double a385 = a138*a148;
    const double a386 = a138*p[123];
    const double a387 = a258*a385 + a266*p[126] + a268*a386;
    const double a388 = a196*a370 + a271*a371 + a273*p[66];
    const double a389 = a210*a373 + a275*a374 + a277*p[78];
    const double a390 = a224*a376 + a279*a377 + a281*p[90];
    const double a391 = a238*a379 + a283*a380 + a285*p[102];
    const double a392 = a252*a382 + a287*a383 + a289*p[114];
    const double a393 = a266*a385 + a291*a386 + a293*p[126];
    const double a394 = a198*a370 + a271*p[66] + a294*a371;
    const double a395 = a212*a373 + a275*p[78] + a295*a374;
    const double a396 = a226*a376 + a279*p[90] + a296*a377;
    const double a397 = a240*a379 + a283*p[102] + a297*a380;
    const double a398 = a254*a382 + a287*p[114] + a298*a383;
    const double a399 = a268*a385 + a291*p[126] + a299*a386;
    const double a400 = 1.0*p[67];
    const double a401 = a18*a400;
    const double a402 = a197 + a270;
    const double a403 = -a402;
    const double a404 = a401*p[61] + a403*p[64];
    const double a405 = 1.0*p[79];
    const double a406 = a405*a41;
    const double a407 = a211 + a274;
    const double a408 = -a407;
    const double a409 = a406*p[73] + a408*p[76];
    const double a410 = 1.0*p[91];
    const double a411 = a410*a64;
    const double a412 = a225 + a278;
    const double a413 = -a412;
    const double a414 = a411*p[85] + a413*p[88];
    const double a415 = 1.0*p[103];
    const double a416 = a415*a87;
    const double a417 = a239 + a282;
    const double a418 = -a417;
    const double a419 = a416*p[97] + a418*p[100];
    const double a420 = 1.0*p[115];
    const double a421 = a110*a420;
    const double a422 = a253 + a286;
    const double a423 = -a422;
    const double a424 = a421*p[109] + a423*p[112];
    const double a425 = 1.0*p[127];
    const double a426 = a133*a425;
    const double a427 = a267 + a290;
    const double a428 = -a427;
    const double a429 = a426*p[121] + a428*p[124];
    const double a430 = a191 + a193 + a195;
    const double a431 = -a31*a401 + a430*p[64];
    const double a432 = a205 + a207 + a209;
    const double a433 = -a406*a54 + a432*p[76];
    const double a434 = a219 + a221 + a223;
    const double a435 = -a411*a77 + a434*p[88];
    const double a436 = a233 + a235 + a237;
    const double a437 = -a100*a416 + a436*p[100];
    const double a438 = a247 + a249 + a251;
    const double a439 = -a123*a421 + a438*p[112];
    const double a440 = a261 + a263 + a265;
    const double a441 = -a146*a426 + a440*p[124];
    const double a442 = -a430;
    const double a443 = a189*a402 + a199*a442;
    const double a444 = -a432;
    const double a445 = a203*a407 + a213*a444;
    const double a446 = -a434;
    const double a447 = a217*a412 + a227*a446;
    const double a448 = -a436;
    const double a449 = a231*a417 + a241*a448;
    const double a450 = -a438;
    const double a451 = a245*a422 + a255*a450;
    const double a452 = -a440;
    const double a453 = a259*a427 + a269*a452;
    const double a454 = a401*p[62] + a403*p[65];
    const double a455 = a406*p[74] + a408*p[77];
    const double a456 = a411*p[86] + a413*p[89];
    const double a457 = a416*p[98] + a418*p[101];
    const double a458 = a421*p[110] + a423*p[113];
    const double a459 = a426*p[122] + a428*p[125];
    const double a460 = -a32*a401 + a430*p[65];
    const double a461 = -a406*a55 + a432*p[77];
    const double a462 = -a411*a78 + a434*p[89];
    const double a463 = -a101*a416 + a436*p[101];
    const double a464 = -a124*a421 + a438*p[113];
    const double a465 = -a147*a426 + a440*p[125];
    const double a466 = a320*a402 + a321*a442;
    const double a467 = a323*a407 + a324*a444;
    const double a468 = a326*a412 + a327*a446;
    const double a469 = a329*a417 + a330*a448;
    const double a470 = a332*a422 + a333*a450;
    const double a471 = a335*a427 + a336*a452;
    const double a472 = a401*p[63] + a403*p[66];
    const double a473 = a406*p[75] + a408*p[78];
    const double a474 = a411*p[87] + a413*p[90];
    const double a475 = a416*p[99] + a418*p[102];
    const double a476 = a421*p[111] + a423*p[114];
    const double a477 = a426*p[123] + a428*p[126];
    const double a478 = -a33*a401 + a430*p[66];
    const double a479 = -a406*a56 + a432*p[78];
    const double a480 = -a411*a79 + a434*p[90];
    const double a481 = -a102*a416 + a436*p[102];
    const double a482 = -a125*a421 + a438*p[114];
    const double a483 = -a148*a426 + a440*p[126];
    const double a484 = a370*a402 + a371*a442;
    const double a485 = a373*a407 + a374*a444;
    const double a486 = a376*a412 + a377*a446;
    const double a487 = a379*a417 + a380*a448;
    const double a488 = a382*a422 + a383*a450;
    const double a489 = a385*a427 + a386*a452;
    const double a490 = (p[14]*p[14]);
    const double a491 = (p[26]*p[26]);
    const double a492 = (p[38]*p[38]);
    const double a493 = (p[50]*p[50]);
    const double a494 = (a301*a301);
    const double a495 = (a304*a304);
    const double a496 = (a307*a307);
    const double a497 = (a310*a310);
    const double a498 = (a312*a312);
    const double a499 = (a314*a314);
    const double a500 = (a316*a316);
    const double a501 = (a318*a318);
    const double a502 = a301*a351;
    const double a503 = a304*a354;
    const double a504 = a307*a357;
    const double a505 = a310*a360;
    const double a506 = a312*a362;
    const double a507 = a314*a364;
    const double a508 = a316*a366;
    const double a509 = a318*a368;
    const double a510 = (p[15]*p[15]);
    const double a511 = (p[27]*p[27]);
    const double a512 = (p[39]*p[39]);
    const double a513 = (p[51]*p[51]);
    const double a514 = (a351*a351);
    const double a515 = (a354*a354);
    const double a516 = (a357*a357);
    const double a517 = (a360*a360);
    const double a518 = (a362*a362);
    const double a519 = (a364*a364);
    const double a520 = (a366*a366);
    const double a521 = (a368*a368);
    const double a522 = a23*a400;
    const double a523 = a405*a46;
    const double a524 = a410*a69;
    const double a525 = a415*a92;
    const double a526 = a115*a420;
    const double a527 = a138*a425;
    const double a528 = a17*p[64];
    const double a529 = a40*p[76];
    const double a530 = a63*p[88];
    const double a531 = a86*p[100];
    const double a532 = a109*p[112];
    const double a533 = a132*p[124];
    const double a534 = a199*a400;
    const double a535 = a213*a405;
    const double a536 = a227*a410;
    const double a537 = a241*a415;
    const double a538 = a255*a420;
    const double a539 = a269*a425;
    const double a540 = a189*a400;
    const double a541 = a203*a405;
    const double a542 = a217*a410;
    const double a543 = a231*a415;
    const double a544 = a245*a420;
    const double a545 = a259*a425;
    const double a546 = p[16]*p[21];
    const double a547 = p[28]*p[33];
    const double a548 = p[40]*p[45];
    const double a549 = p[52]*p[57];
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
    L[16] = a17;
    L[17] = -a20*p[61] + a30*p[64];
    L[18] = -a20*p[62] + a30*p[65];
    L[19] = -a20*p[63] + a30*p[66];
    L[20] = a19*a31;
    L[21] = a19*a32;
    L[22] = a19*a33;
    L[23] = a17;
    L[24] = -a35*p[61] + a38*p[64];
    L[25] = -a35*p[62] + a38*p[65];
    L[26] = -a35*p[63] + a38*p[66];
    L[27] = a31*a34;
    L[28] = a32*a34;
    L[29] = a33*a34;
    L[30] = a40;
    L[31] = -a43*p[73] + a53*p[76];
    L[32] = -a43*p[74] + a53*p[77];
    L[33] = -a43*p[75] + a53*p[78];
    L[34] = a42*a54;
    L[35] = a42*a55;
    L[36] = a42*a56;
    L[37] = a40;
    L[38] = -a58*p[73] + a61*p[76];
    L[39] = -a58*p[74] + a61*p[77];
    L[40] = -a58*p[75] + a61*p[78];
    L[41] = a54*a57;
    L[42] = a55*a57;
    L[43] = a56*a57;
    L[44] = a63;
    L[45] = -a66*p[85] + a76*p[88];
    L[46] = -a66*p[86] + a76*p[89];
    L[47] = -a66*p[87] + a76*p[90];
    L[48] = a65*a77;
    L[49] = a65*a78;
    L[50] = a65*a79;
    L[51] = a63;
    L[52] = -a81*p[85] + a84*p[88];
    L[53] = -a81*p[86] + a84*p[89];
    L[54] = -a81*p[87] + a84*p[90];
    L[55] = a77*a80;
    L[56] = a78*a80;
    L[57] = a79*a80;
    L[58] = a86;
    L[59] = -a89*p[97] + a99*p[100];
    L[60] = -a89*p[98] + a99*p[101];
    L[61] = -a89*p[99] + a99*p[102];
    L[62] = a100*a88;
    L[63] = a101*a88;
    L[64] = a102*a88;
    L[65] = a86;
    L[66] = -a104*p[97] + a107*p[100];
    L[67] = -a104*p[98] + a107*p[101];
    L[68] = -a104*p[99] + a107*p[102];
    L[69] = a100*a103;
    L[70] = a101*a103;
    L[71] = a102*a103;
    L[72] = a109;
    L[73] = -a112*p[109] + a122*p[112];
    L[74] = -a112*p[110] + a122*p[113];
    L[75] = -a112*p[111] + a122*p[114];
    L[76] = a111*a123;
    L[77] = a111*a124;
    L[78] = a111*a125;
    L[79] = a109;
    L[80] = -a127*p[109] + a130*p[112];
    L[81] = -a127*p[110] + a130*p[113];
    L[82] = -a127*p[111] + a130*p[114];
    L[83] = a123*a126;
    L[84] = a124*a126;
    L[85] = a125*a126;
    L[86] = a132;
    L[87] = -a135*p[121] + a145*p[124];
    L[88] = -a135*p[122] + a145*p[125];
    L[89] = -a135*p[123] + a145*p[126];
    L[90] = a134*a146;
    L[91] = a134*a147;
    L[92] = a134*a148;
    L[93] = a132;
    L[94] = -a150*p[121] + a153*p[124];
    L[95] = -a150*p[122] + a153*p[125];
    L[96] = -a150*p[123] + a153*p[126];
    L[97] = a146*a149;
    L[98] = a147*a149;
    L[99] = a148*a149;
    L[100] = p[19]*a154 + p[31]*a155 + p[43]*a156 + p[55]*a157 + p[18]*a179 + p[30]*a181 + p[42]*a183 + p[54]*a185 + p[16]*a179 + p[28]*a181 + p[40]*a183 + p[52]*a185 + p[20]*a162 + p[32]*a167 + p[44]*a172 + p[56]*a177 + p[17]*a154 + p[17]*a162 + p[29]*a155 + p[29]*a167 + p[41]*a156 + p[41]*a172 + p[53]*a157 + p[53]*a177 + p[4] + a189*(a188*a189 + a196*p[64] + a198*a199) + a199*(a189*a198 + a199*a294 + a271*p[64]) + a203*(a202*a203 + a210*p[76] + a212*a213) + a213*(a203*a212 + a213*a295 + a275*p[76]) + a217*(a216*a217 + a224*p[88] + a226*a227) + a227*(a217*a226 + a227*a296 + a279*p[88]) + a231*(a230*a231 + a238*p[100] + a240*a241) + a241*(a231*a240 + a241*a297 + a283*p[100]) + a245*(a244*a245 + a252*p[112] + a254*a255) + a255*(a245*a254 + a255*a298 + a287*p[112]) + a259*(a258*a259 + a266*p[124] + a268*a269) + a269*(a259*a268 + a269*a299 + a291*p[124]) + p[64]*(a189*a196 + a199*a271 + a273*p[64]) + p[76]*(a203*a210 + a213*a275 + a277*p[76]) + p[88]*(a217*a224 + a227*a279 + a281*p[88]) + p[100]*(a231*a238 + a241*a283 + a285*p[100]) + p[112]*(a245*a252 + a255*a287 + a289*p[112]) + p[124]*(a259*a266 + a269*a291 + a293*p[124]);
    L[101] = p[18]*a313 + p[30]*a315 + p[42]*a317 + p[54]*a319 + p[16]*a313 + p[28]*a315 + p[40]*a317 + p[52]*a319 + p[20]*a302 + p[32]*a305 + p[44]*a308 + p[56]*a311 + p[17]*a302 + p[29]*a305 + p[41]*a308 + p[53]*a311 + p[5] + a0*p[14] + a1*p[14] + a12*p[50] + a13*p[50] + a189*a322 + a199*a344 + a203*a325 + a213*a345 + a217*a328 + a227*a346 + a231*a331 + a241*a347 + a245*a334 + a255*a348 + a259*a337 + a269*a349 + a338*p[64] + a339*p[76] + a340*p[88] + a341*p[100] + a342*p[112] + a343*p[124] + a4*p[26] + a5*p[26] + a8*p[38] + a9*p[38];
    L[102] = p[18]*a363 + p[30]*a365 + p[42]*a367 + p[54]*a369 + p[16]*a363 + p[28]*a365 + p[40]*a367 + p[52]*a369 + p[20]*a352 + p[32]*a355 + p[44]*a358 + p[56]*a361 + p[17]*a352 + p[29]*a355 + p[41]*a358 + p[53]*a361 + p[6] + a0*p[15] + a1*p[15] + a12*p[51] + a13*p[51] + a189*a372 + a199*a394 + a203*a375 + a213*a395 + a217*a378 + a227*a396 + a231*a381 + a241*a397 + a245*a384 + a255*a398 + a259*a387 + a269*a399 + a388*p[64] + a389*p[76] + a390*p[88] + a391*p[100] + a392*p[112] + a393*p[124] + a4*p[27] + a5*p[27] + a8*p[39] + a9*p[39];
    L[103] = a189*a404 + a199*a431 + a203*a409 + a213*a433 + a217*a414 + a227*a435 + a231*a419 + a241*a437 + a245*a424 + a255*a439 + a259*a429 + a269*a441 + a443*p[64] + a445*p[76] + a447*p[88] + a449*p[100] + a451*p[112] + a453*p[124];
    L[104] = a189*a454 + a199*a460 + a203*a455 + a213*a461 + a217*a456 + a227*a462 + a231*a457 + a241*a463 + a245*a458 + a255*a464 + a259*a459 + a269*a465 + a466*p[64] + a467*p[76] + a468*p[88] + a469*p[100] + a470*p[112] + a471*p[124] - p[3];
    L[105] = a189*a472 + a199*a478 + a203*a473 + a213*a479 + a217*a474 + a227*a480 + a231*a475 + a241*a481 + a245*a476 + a255*a482 + a259*a477 + a269*a483 + a484*p[64] + a485*p[76] + a486*p[88] + a487*p[100] + a488*p[112] + a489*p[124] + p[2];
    L[106] = p[19]*a490 + p[31]*a491 + p[43]*a492 + p[55]*a493 + p[18]*a498 + p[30]*a499 + p[42]*a500 + p[54]*a501 + p[16]*a498 + p[28]*a499 + p[40]*a500 + p[52]*a501 + p[20]*a494 + p[32]*a495 + p[44]*a496 + p[56]*a497 + p[17]*a490 + p[17]*a494 + p[29]*a491 + p[29]*a495 + p[41]*a492 + p[41]*a496 + p[53]*a493 + p[53]*a497 + p[7] + a320*a322 + a321*a344 + a323*a325 + a324*a345 + a326*a328 + a327*a346 + a329*a331 + a330*a347 + a332*a334 + a333*a348 + a335*a337 + a336*a349 + a338*p[65] + a339*p[77] + a340*p[89] + a341*p[101] + a342*p[113] + a343*p[125];
    L[107] = p[18]*a506 + p[30]*a507 + p[42]*a508 + p[54]*a509 + p[16]*a506 + p[28]*a507 + p[40]*a508 + p[52]*a509 + p[20]*a502 + p[32]*a503 + p[44]*a504 + p[56]*a505 + p[17]*a502 + p[29]*a503 + p[41]*a504 + p[53]*a505 + p[8] + a10*p[39] + a11*p[39] + a14*p[51] + a15*p[51] + a2*p[15] + a3*p[15] + a320*a372 + a321*a394 + a323*a375 + a324*a395 + a326*a378 + a327*a396 + a329*a381 + a330*a397 + a332*a384 + a333*a398 + a335*a387 + a336*a399 + a388*p[65] + a389*p[77] + a390*p[89] + a391*p[101] + a392*p[113] + a393*p[125] + a6*p[27] + a7*p[27];
    L[108] = a320*a404 + a321*a431 + a323*a409 + a324*a433 + a326*a414 + a327*a435 + a329*a419 + a330*a437 + a332*a424 + a333*a439 + a335*a429 + a336*a441 + a443*p[65] + a445*p[77] + a447*p[89] + a449*p[101] + a451*p[113] + a453*p[125] + p[3];
    L[109] = a320*a454 + a321*a460 + a323*a455 + a324*a461 + a326*a456 + a327*a462 + a329*a457 + a330*a463 + a332*a458 + a333*a464 + a335*a459 + a336*a465 + a466*p[65] + a467*p[77] + a468*p[89] + a469*p[101] + a470*p[113] + a471*p[125];
    L[110] = a320*a472 + a321*a478 + a323*a473 + a324*a479 + a326*a474 + a327*a480 + a329*a475 + a330*a481 + a332*a476 + a333*a482 + a335*a477 + a336*a483 + a484*p[65] + a485*p[77] + a486*p[89] + a487*p[101] + a488*p[113] + a489*p[125] - p[1];
    L[111] = p[19]*a510 + p[31]*a511 + p[43]*a512 + p[55]*a513 + p[18]*a518 + p[30]*a519 + p[42]*a520 + p[54]*a521 + p[16]*a518 + p[28]*a519 + p[40]*a520 + p[52]*a521 + p[20]*a514 + p[32]*a515 + p[44]*a516 + p[56]*a517 + p[17]*a510 + p[17]*a514 + p[29]*a511 + p[29]*a515 + p[41]*a512 + p[41]*a516 + p[53]*a513 + p[53]*a517 + p[9] + a370*a372 + a371*a394 + a373*a375 + a374*a395 + a376*a378 + a377*a396 + a379*a381 + a380*a397 + a382*a384 + a383*a398 + a385*a387 + a386*a399 + a388*p[66] + a389*p[78] + a390*p[90] + a391*p[102] + a392*p[114] + a393*p[126];
    L[112] = a370*a404 + a371*a431 + a373*a409 + a374*a433 + a376*a414 + a377*a435 + a379*a419 + a380*a437 + a382*a424 + a383*a439 + a385*a429 + a386*a441 + a443*p[66] + a445*p[78] + a447*p[90] + a449*p[102] + a451*p[114] + a453*p[126] - p[2];
    L[113] = a370*a454 + a371*a460 + a373*a455 + a374*a461 + a376*a456 + a377*a462 + a379*a457 + a380*a463 + a382*a458 + a383*a464 + a385*a459 + a386*a465 + a466*p[66] + a467*p[78] + a468*p[90] + a469*p[102] + a470*p[114] + a471*p[126] + p[1];
    L[114] = a370*a472 + a371*a478 + a373*a473 + a374*a479 + a376*a474 + a377*a480 + a379*a475 + a380*a481 + a382*a476 + a383*a482 + a385*a477 + a386*a483 + a484*p[66] + a485*p[78] + a486*p[90] + a487*p[102] + a488*p[114] + a489*p[126];
    L[115] = (a100*a100)*a525 + a109*(p[112]*p[112]) + (a123*a123)*a526 + a132*(p[124]*p[124]) + (a146*a146)*a527 + a17*(p[64]*p[64]) + (a31*a31)*a522 + a40*(p[76]*p[76]) + a522*(p[61]*p[61]) + a523*(a54*a54) + a523*(p[73]*p[73]) + a524*(a77*a77) + a524*(p[85]*p[85]) + a525*(p[97]*p[97]) + a526*(p[109]*p[109]) + a527*(p[121]*p[121]) + a63*(p[88]*p[88]) + a86*(p[100]*p[100]) + p[0];
    L[116] = a101*a543 + a124*a544 + a147*a545 + a32*a540 + a528*p[65] + a529*p[77] + a530*p[89] + a531*p[101] + a532*p[113] + a533*p[125] + a534*p[62] + a535*p[74] + a536*p[86] + a537*p[98] + a538*p[110] + a539*p[122] + a541*a55 + a542*a78;
    L[117] = a102*a543 + a125*a544 + a148*a545 + a33*a540 + a528*p[66] + a529*p[78] + a530*p[90] + a531*p[102] + a532*p[114] + a533*p[126] + a534*p[63] + a535*p[75] + a536*p[87] + a537*p[99] + a538*p[111] + a539*p[123] + a541*a56 + a542*a79;
    L[118] = (a101*a101)*a525 + a109*(p[113]*p[113]) + (a124*a124)*a526 + a132*(p[125]*p[125]) + (a147*a147)*a527 + a17*(p[65]*p[65]) + (a32*a32)*a522 + a40*(p[77]*p[77]) + a522*(p[62]*p[62]) + a523*(a55*a55) + a523*(p[74]*p[74]) + a524*(a78*a78) + a524*(p[86]*p[86]) + a525*(p[98]*p[98]) + a526*(p[110]*p[110]) + a527*(p[122]*p[122]) + a63*(p[89]*p[89]) + a86*(p[101]*p[101]) + p[0];
    L[119] = a102*a329*a415 + a109*p[113]*p[114] + a125*a332*a420 + a132*p[125]*p[126] + a148*a335*a425 + a17*p[65]*p[66] + a320*a33*a400 + a321*a400*p[63] + a323*a405*a56 + a324*a405*p[75] + a326*a410*a79 + a327*a410*p[87] + a330*a415*p[99] + a333*a420*p[111] + a336*a425*p[123] + a40*p[77]*p[78] + a63*p[89]*p[90] + a86*p[101]*p[102];
    L[120] = (a102*a102)*a525 + a109*(p[114]*p[114]) + (a125*a125)*a526 + a132*(p[126]*p[126]) + (a148*a148)*a527 + a17*(p[66]*p[66]) + (a33*a33)*a522 + a40*(p[78]*p[78]) + a522*(p[63]*p[63]) + a523*(a56*a56) + a523*(p[75]*p[75]) + a524*(a79*a79) + a524*(p[87]*p[87]) + a525*(p[99]*p[99]) + a526*(p[111]*p[111]) + a527*(p[123]*p[123]) + a63*(p[90]*p[90]) + a86*(p[102]*p[102]) + p[0];
    v[0] = -a178*a546 - a180*a547 - a182*a548 - a184*a549 + x[0];
    v[1] = -a312*a546 - a314*a547 - a316*a548 - a318*a549 + x[1];
    v[2] = -a362*a546 - a364*a547 - a366*a548 - a368*a549 + x[2];
    v[3] = x[3];
    v[4] = x[4];
    v[5] = x[5];
    v[6] = x[6];
    v[7] = x[7];
    v[8] = x[8];
    v[9] = x[9];
    v[10] = x[14];
    v[11] = x[15];
    v[12] = x[16];
    v[13] = x[17];
    v[14] = x[18];
    v[15] = x[19];
    v[16] = x[20];
    v[17] = x[21];
    v[18] = x[22];
    v[19] = x[23];
    v[20] = x[24];
    v[21] = x[25];
}

/* stage 2: Phi vbar = v in place; L is overwritten by the factors.  0 ok, 2 not PD */
static int hubble_solve_(double *restrict L, double *restrict v)
{
    double d, r;
    double t[6];
    /* factorization Phi = L diag(d) L^T: L (unit lower) overwrites the off-diagonal slots, */
    /* 1/d the diagonal ones.  Pivots 0..15 factor D's blocks and leave the Schur */
    /* complement S = R - C D^-1 C^T in the R slots; pivots 16..21 factor S. */
    /* --- D: device and modal velocities --- */
    /* pivot 0: delta_dot_1 (3 coupled) */
    d = L[0];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[0] = r;
    t[0] = L[1]; L[1] = t[0] * r;
    t[1] = L[2]; L[2] = t[1] * r;
    t[2] = L[3]; L[3] = t[2] * r;
    L[100] -= L[1] * t[0];
    L[101] -= L[2] * t[0];
    L[102] -= L[3] * t[0];
    L[106] -= L[2] * t[1];
    L[107] -= L[3] * t[1];
    L[111] -= L[3] * t[2];
    /* pivot 1: delta_dot_2 (3 coupled) */
    d = L[4];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[4] = r;
    t[0] = L[5]; L[5] = t[0] * r;
    t[1] = L[6]; L[6] = t[1] * r;
    t[2] = L[7]; L[7] = t[2] * r;
    L[100] -= L[5] * t[0];
    L[101] -= L[6] * t[0];
    L[102] -= L[7] * t[0];
    L[106] -= L[6] * t[1];
    L[107] -= L[7] * t[1];
    L[111] -= L[7] * t[2];
    /* pivot 2: delta_dot_3 (3 coupled) */
    d = L[8];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[8] = r;
    t[0] = L[9]; L[9] = t[0] * r;
    t[1] = L[10]; L[10] = t[1] * r;
    t[2] = L[11]; L[11] = t[2] * r;
    L[100] -= L[9] * t[0];
    L[101] -= L[10] * t[0];
    L[102] -= L[11] * t[0];
    L[106] -= L[10] * t[1];
    L[107] -= L[11] * t[1];
    L[111] -= L[11] * t[2];
    /* pivot 3: delta_dot_4 (3 coupled) */
    d = L[12];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[12] = r;
    t[0] = L[13]; L[13] = t[0] * r;
    t[1] = L[14]; L[14] = t[1] * r;
    t[2] = L[15]; L[15] = t[2] * r;
    L[100] -= L[13] * t[0];
    L[101] -= L[14] * t[0];
    L[102] -= L[15] * t[0];
    L[106] -= L[14] * t[1];
    L[107] -= L[15] * t[1];
    L[111] -= L[15] * t[2];
    /* pivot 4: mu_1_1 (6 coupled) */
    d = L[16];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[16] = r;
    t[0] = L[17]; L[17] = t[0] * r;
    t[1] = L[18]; L[18] = t[1] * r;
    t[2] = L[19]; L[19] = t[2] * r;
    t[3] = L[20]; L[20] = t[3] * r;
    t[4] = L[21]; L[21] = t[4] * r;
    t[5] = L[22]; L[22] = t[5] * r;
    L[100] -= L[17] * t[0];
    L[101] -= L[18] * t[0];
    L[102] -= L[19] * t[0];
    L[103] -= L[20] * t[0];
    L[104] -= L[21] * t[0];
    L[105] -= L[22] * t[0];
    L[106] -= L[18] * t[1];
    L[107] -= L[19] * t[1];
    L[108] -= L[20] * t[1];
    L[109] -= L[21] * t[1];
    L[110] -= L[22] * t[1];
    L[111] -= L[19] * t[2];
    L[112] -= L[20] * t[2];
    L[113] -= L[21] * t[2];
    L[114] -= L[22] * t[2];
    L[115] -= L[20] * t[3];
    L[116] -= L[21] * t[3];
    L[117] -= L[22] * t[3];
    L[118] -= L[21] * t[4];
    L[119] -= L[22] * t[4];
    L[120] -= L[22] * t[5];
    /* pivot 5: mu_1_2 (6 coupled) */
    d = L[23];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[23] = r;
    t[0] = L[24]; L[24] = t[0] * r;
    t[1] = L[25]; L[25] = t[1] * r;
    t[2] = L[26]; L[26] = t[2] * r;
    t[3] = L[27]; L[27] = t[3] * r;
    t[4] = L[28]; L[28] = t[4] * r;
    t[5] = L[29]; L[29] = t[5] * r;
    L[100] -= L[24] * t[0];
    L[101] -= L[25] * t[0];
    L[102] -= L[26] * t[0];
    L[103] -= L[27] * t[0];
    L[104] -= L[28] * t[0];
    L[105] -= L[29] * t[0];
    L[106] -= L[25] * t[1];
    L[107] -= L[26] * t[1];
    L[108] -= L[27] * t[1];
    L[109] -= L[28] * t[1];
    L[110] -= L[29] * t[1];
    L[111] -= L[26] * t[2];
    L[112] -= L[27] * t[2];
    L[113] -= L[28] * t[2];
    L[114] -= L[29] * t[2];
    L[115] -= L[27] * t[3];
    L[116] -= L[28] * t[3];
    L[117] -= L[29] * t[3];
    L[118] -= L[28] * t[4];
    L[119] -= L[29] * t[4];
    L[120] -= L[29] * t[5];
    /* pivot 6: mu_2_1 (6 coupled) */
    d = L[30];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[30] = r;
    t[0] = L[31]; L[31] = t[0] * r;
    t[1] = L[32]; L[32] = t[1] * r;
    t[2] = L[33]; L[33] = t[2] * r;
    t[3] = L[34]; L[34] = t[3] * r;
    t[4] = L[35]; L[35] = t[4] * r;
    t[5] = L[36]; L[36] = t[5] * r;
    L[100] -= L[31] * t[0];
    L[101] -= L[32] * t[0];
    L[102] -= L[33] * t[0];
    L[103] -= L[34] * t[0];
    L[104] -= L[35] * t[0];
    L[105] -= L[36] * t[0];
    L[106] -= L[32] * t[1];
    L[107] -= L[33] * t[1];
    L[108] -= L[34] * t[1];
    L[109] -= L[35] * t[1];
    L[110] -= L[36] * t[1];
    L[111] -= L[33] * t[2];
    L[112] -= L[34] * t[2];
    L[113] -= L[35] * t[2];
    L[114] -= L[36] * t[2];
    L[115] -= L[34] * t[3];
    L[116] -= L[35] * t[3];
    L[117] -= L[36] * t[3];
    L[118] -= L[35] * t[4];
    L[119] -= L[36] * t[4];
    L[120] -= L[36] * t[5];
    /* pivot 7: mu_2_2 (6 coupled) */
    d = L[37];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[37] = r;
    t[0] = L[38]; L[38] = t[0] * r;
    t[1] = L[39]; L[39] = t[1] * r;
    t[2] = L[40]; L[40] = t[2] * r;
    t[3] = L[41]; L[41] = t[3] * r;
    t[4] = L[42]; L[42] = t[4] * r;
    t[5] = L[43]; L[43] = t[5] * r;
    L[100] -= L[38] * t[0];
    L[101] -= L[39] * t[0];
    L[102] -= L[40] * t[0];
    L[103] -= L[41] * t[0];
    L[104] -= L[42] * t[0];
    L[105] -= L[43] * t[0];
    L[106] -= L[39] * t[1];
    L[107] -= L[40] * t[1];
    L[108] -= L[41] * t[1];
    L[109] -= L[42] * t[1];
    L[110] -= L[43] * t[1];
    L[111] -= L[40] * t[2];
    L[112] -= L[41] * t[2];
    L[113] -= L[42] * t[2];
    L[114] -= L[43] * t[2];
    L[115] -= L[41] * t[3];
    L[116] -= L[42] * t[3];
    L[117] -= L[43] * t[3];
    L[118] -= L[42] * t[4];
    L[119] -= L[43] * t[4];
    L[120] -= L[43] * t[5];
    /* pivot 8: mu_3_1 (6 coupled) */
    d = L[44];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[44] = r;
    t[0] = L[45]; L[45] = t[0] * r;
    t[1] = L[46]; L[46] = t[1] * r;
    t[2] = L[47]; L[47] = t[2] * r;
    t[3] = L[48]; L[48] = t[3] * r;
    t[4] = L[49]; L[49] = t[4] * r;
    t[5] = L[50]; L[50] = t[5] * r;
    L[100] -= L[45] * t[0];
    L[101] -= L[46] * t[0];
    L[102] -= L[47] * t[0];
    L[103] -= L[48] * t[0];
    L[104] -= L[49] * t[0];
    L[105] -= L[50] * t[0];
    L[106] -= L[46] * t[1];
    L[107] -= L[47] * t[1];
    L[108] -= L[48] * t[1];
    L[109] -= L[49] * t[1];
    L[110] -= L[50] * t[1];
    L[111] -= L[47] * t[2];
    L[112] -= L[48] * t[2];
    L[113] -= L[49] * t[2];
    L[114] -= L[50] * t[2];
    L[115] -= L[48] * t[3];
    L[116] -= L[49] * t[3];
    L[117] -= L[50] * t[3];
    L[118] -= L[49] * t[4];
    L[119] -= L[50] * t[4];
    L[120] -= L[50] * t[5];
    /* pivot 9: mu_3_2 (6 coupled) */
    d = L[51];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[51] = r;
    t[0] = L[52]; L[52] = t[0] * r;
    t[1] = L[53]; L[53] = t[1] * r;
    t[2] = L[54]; L[54] = t[2] * r;
    t[3] = L[55]; L[55] = t[3] * r;
    t[4] = L[56]; L[56] = t[4] * r;
    t[5] = L[57]; L[57] = t[5] * r;
    L[100] -= L[52] * t[0];
    L[101] -= L[53] * t[0];
    L[102] -= L[54] * t[0];
    L[103] -= L[55] * t[0];
    L[104] -= L[56] * t[0];
    L[105] -= L[57] * t[0];
    L[106] -= L[53] * t[1];
    L[107] -= L[54] * t[1];
    L[108] -= L[55] * t[1];
    L[109] -= L[56] * t[1];
    L[110] -= L[57] * t[1];
    L[111] -= L[54] * t[2];
    L[112] -= L[55] * t[2];
    L[113] -= L[56] * t[2];
    L[114] -= L[57] * t[2];
    L[115] -= L[55] * t[3];
    L[116] -= L[56] * t[3];
    L[117] -= L[57] * t[3];
    L[118] -= L[56] * t[4];
    L[119] -= L[57] * t[4];
    L[120] -= L[57] * t[5];
    /* pivot 10: mu_4_1 (6 coupled) */
    d = L[58];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[58] = r;
    t[0] = L[59]; L[59] = t[0] * r;
    t[1] = L[60]; L[60] = t[1] * r;
    t[2] = L[61]; L[61] = t[2] * r;
    t[3] = L[62]; L[62] = t[3] * r;
    t[4] = L[63]; L[63] = t[4] * r;
    t[5] = L[64]; L[64] = t[5] * r;
    L[100] -= L[59] * t[0];
    L[101] -= L[60] * t[0];
    L[102] -= L[61] * t[0];
    L[103] -= L[62] * t[0];
    L[104] -= L[63] * t[0];
    L[105] -= L[64] * t[0];
    L[106] -= L[60] * t[1];
    L[107] -= L[61] * t[1];
    L[108] -= L[62] * t[1];
    L[109] -= L[63] * t[1];
    L[110] -= L[64] * t[1];
    L[111] -= L[61] * t[2];
    L[112] -= L[62] * t[2];
    L[113] -= L[63] * t[2];
    L[114] -= L[64] * t[2];
    L[115] -= L[62] * t[3];
    L[116] -= L[63] * t[3];
    L[117] -= L[64] * t[3];
    L[118] -= L[63] * t[4];
    L[119] -= L[64] * t[4];
    L[120] -= L[64] * t[5];
    /* pivot 11: mu_4_2 (6 coupled) */
    d = L[65];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[65] = r;
    t[0] = L[66]; L[66] = t[0] * r;
    t[1] = L[67]; L[67] = t[1] * r;
    t[2] = L[68]; L[68] = t[2] * r;
    t[3] = L[69]; L[69] = t[3] * r;
    t[4] = L[70]; L[70] = t[4] * r;
    t[5] = L[71]; L[71] = t[5] * r;
    L[100] -= L[66] * t[0];
    L[101] -= L[67] * t[0];
    L[102] -= L[68] * t[0];
    L[103] -= L[69] * t[0];
    L[104] -= L[70] * t[0];
    L[105] -= L[71] * t[0];
    L[106] -= L[67] * t[1];
    L[107] -= L[68] * t[1];
    L[108] -= L[69] * t[1];
    L[109] -= L[70] * t[1];
    L[110] -= L[71] * t[1];
    L[111] -= L[68] * t[2];
    L[112] -= L[69] * t[2];
    L[113] -= L[70] * t[2];
    L[114] -= L[71] * t[2];
    L[115] -= L[69] * t[3];
    L[116] -= L[70] * t[3];
    L[117] -= L[71] * t[3];
    L[118] -= L[70] * t[4];
    L[119] -= L[71] * t[4];
    L[120] -= L[71] * t[5];
    /* pivot 12: mu_5_1 (6 coupled) */
    d = L[72];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[72] = r;
    t[0] = L[73]; L[73] = t[0] * r;
    t[1] = L[74]; L[74] = t[1] * r;
    t[2] = L[75]; L[75] = t[2] * r;
    t[3] = L[76]; L[76] = t[3] * r;
    t[4] = L[77]; L[77] = t[4] * r;
    t[5] = L[78]; L[78] = t[5] * r;
    L[100] -= L[73] * t[0];
    L[101] -= L[74] * t[0];
    L[102] -= L[75] * t[0];
    L[103] -= L[76] * t[0];
    L[104] -= L[77] * t[0];
    L[105] -= L[78] * t[0];
    L[106] -= L[74] * t[1];
    L[107] -= L[75] * t[1];
    L[108] -= L[76] * t[1];
    L[109] -= L[77] * t[1];
    L[110] -= L[78] * t[1];
    L[111] -= L[75] * t[2];
    L[112] -= L[76] * t[2];
    L[113] -= L[77] * t[2];
    L[114] -= L[78] * t[2];
    L[115] -= L[76] * t[3];
    L[116] -= L[77] * t[3];
    L[117] -= L[78] * t[3];
    L[118] -= L[77] * t[4];
    L[119] -= L[78] * t[4];
    L[120] -= L[78] * t[5];
    /* pivot 13: mu_5_2 (6 coupled) */
    d = L[79];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[79] = r;
    t[0] = L[80]; L[80] = t[0] * r;
    t[1] = L[81]; L[81] = t[1] * r;
    t[2] = L[82]; L[82] = t[2] * r;
    t[3] = L[83]; L[83] = t[3] * r;
    t[4] = L[84]; L[84] = t[4] * r;
    t[5] = L[85]; L[85] = t[5] * r;
    L[100] -= L[80] * t[0];
    L[101] -= L[81] * t[0];
    L[102] -= L[82] * t[0];
    L[103] -= L[83] * t[0];
    L[104] -= L[84] * t[0];
    L[105] -= L[85] * t[0];
    L[106] -= L[81] * t[1];
    L[107] -= L[82] * t[1];
    L[108] -= L[83] * t[1];
    L[109] -= L[84] * t[1];
    L[110] -= L[85] * t[1];
    L[111] -= L[82] * t[2];
    L[112] -= L[83] * t[2];
    L[113] -= L[84] * t[2];
    L[114] -= L[85] * t[2];
    L[115] -= L[83] * t[3];
    L[116] -= L[84] * t[3];
    L[117] -= L[85] * t[3];
    L[118] -= L[84] * t[4];
    L[119] -= L[85] * t[4];
    L[120] -= L[85] * t[5];
    /* pivot 14: mu_6_1 (6 coupled) */
    d = L[86];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[86] = r;
    t[0] = L[87]; L[87] = t[0] * r;
    t[1] = L[88]; L[88] = t[1] * r;
    t[2] = L[89]; L[89] = t[2] * r;
    t[3] = L[90]; L[90] = t[3] * r;
    t[4] = L[91]; L[91] = t[4] * r;
    t[5] = L[92]; L[92] = t[5] * r;
    L[100] -= L[87] * t[0];
    L[101] -= L[88] * t[0];
    L[102] -= L[89] * t[0];
    L[103] -= L[90] * t[0];
    L[104] -= L[91] * t[0];
    L[105] -= L[92] * t[0];
    L[106] -= L[88] * t[1];
    L[107] -= L[89] * t[1];
    L[108] -= L[90] * t[1];
    L[109] -= L[91] * t[1];
    L[110] -= L[92] * t[1];
    L[111] -= L[89] * t[2];
    L[112] -= L[90] * t[2];
    L[113] -= L[91] * t[2];
    L[114] -= L[92] * t[2];
    L[115] -= L[90] * t[3];
    L[116] -= L[91] * t[3];
    L[117] -= L[92] * t[3];
    L[118] -= L[91] * t[4];
    L[119] -= L[92] * t[4];
    L[120] -= L[92] * t[5];
    /* pivot 15: mu_6_2 (6 coupled) */
    d = L[93];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[93] = r;
    t[0] = L[94]; L[94] = t[0] * r;
    t[1] = L[95]; L[95] = t[1] * r;
    t[2] = L[96]; L[96] = t[2] * r;
    t[3] = L[97]; L[97] = t[3] * r;
    t[4] = L[98]; L[98] = t[4] * r;
    t[5] = L[99]; L[99] = t[5] * r;
    L[100] -= L[94] * t[0];
    L[101] -= L[95] * t[0];
    L[102] -= L[96] * t[0];
    L[103] -= L[97] * t[0];
    L[104] -= L[98] * t[0];
    L[105] -= L[99] * t[0];
    L[106] -= L[95] * t[1];
    L[107] -= L[96] * t[1];
    L[108] -= L[97] * t[1];
    L[109] -= L[98] * t[1];
    L[110] -= L[99] * t[1];
    L[111] -= L[96] * t[2];
    L[112] -= L[97] * t[2];
    L[113] -= L[98] * t[2];
    L[114] -= L[99] * t[2];
    L[115] -= L[97] * t[3];
    L[116] -= L[98] * t[3];
    L[117] -= L[99] * t[3];
    L[118] -= L[98] * t[4];
    L[119] -= L[99] * t[4];
    L[120] -= L[99] * t[5];
    /* --- S = R - C D^-1 C^T: omega, v --- */
    /* pivot 16: omega_x (5 coupled) */
    d = L[100];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[100] = r;
    t[0] = L[101]; L[101] = t[0] * r;
    t[1] = L[102]; L[102] = t[1] * r;
    t[2] = L[103]; L[103] = t[2] * r;
    t[3] = L[104]; L[104] = t[3] * r;
    t[4] = L[105]; L[105] = t[4] * r;
    L[106] -= L[101] * t[0];
    L[107] -= L[102] * t[0];
    L[108] -= L[103] * t[0];
    L[109] -= L[104] * t[0];
    L[110] -= L[105] * t[0];
    L[111] -= L[102] * t[1];
    L[112] -= L[103] * t[1];
    L[113] -= L[104] * t[1];
    L[114] -= L[105] * t[1];
    L[115] -= L[103] * t[2];
    L[116] -= L[104] * t[2];
    L[117] -= L[105] * t[2];
    L[118] -= L[104] * t[3];
    L[119] -= L[105] * t[3];
    L[120] -= L[105] * t[4];
    /* pivot 17: omega_y (4 coupled) */
    d = L[106];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[106] = r;
    t[0] = L[107]; L[107] = t[0] * r;
    t[1] = L[108]; L[108] = t[1] * r;
    t[2] = L[109]; L[109] = t[2] * r;
    t[3] = L[110]; L[110] = t[3] * r;
    L[111] -= L[107] * t[0];
    L[112] -= L[108] * t[0];
    L[113] -= L[109] * t[0];
    L[114] -= L[110] * t[0];
    L[115] -= L[108] * t[1];
    L[116] -= L[109] * t[1];
    L[117] -= L[110] * t[1];
    L[118] -= L[109] * t[2];
    L[119] -= L[110] * t[2];
    L[120] -= L[110] * t[3];
    /* pivot 18: omega_z (3 coupled) */
    d = L[111];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[111] = r;
    t[0] = L[112]; L[112] = t[0] * r;
    t[1] = L[113]; L[113] = t[1] * r;
    t[2] = L[114]; L[114] = t[2] * r;
    L[115] -= L[112] * t[0];
    L[116] -= L[113] * t[0];
    L[117] -= L[114] * t[0];
    L[118] -= L[113] * t[1];
    L[119] -= L[114] * t[1];
    L[120] -= L[114] * t[2];
    /* pivot 19: v_x (2 coupled) */
    d = L[115];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[115] = r;
    t[0] = L[116]; L[116] = t[0] * r;
    t[1] = L[117]; L[117] = t[1] * r;
    L[118] -= L[116] * t[0];
    L[119] -= L[117] * t[0];
    L[120] -= L[117] * t[1];
    /* pivot 20: v_y (1 coupled) */
    d = L[118];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[118] = r;
    t[0] = L[119]; L[119] = t[0] * r;
    L[120] -= L[119] * t[0];
    /* pivot 21: v_z (0 coupled) */
    d = L[120];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[120] = r;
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
    v[9] *= L[12];
    v[0] -= L[17] * v[10];
    v[1] -= L[18] * v[10];
    v[2] -= L[19] * v[10];
    v[3] -= L[20] * v[10];
    v[4] -= L[21] * v[10];
    v[5] -= L[22] * v[10];
    v[10] *= L[16];
    v[0] -= L[24] * v[11];
    v[1] -= L[25] * v[11];
    v[2] -= L[26] * v[11];
    v[3] -= L[27] * v[11];
    v[4] -= L[28] * v[11];
    v[5] -= L[29] * v[11];
    v[11] *= L[23];
    v[0] -= L[31] * v[12];
    v[1] -= L[32] * v[12];
    v[2] -= L[33] * v[12];
    v[3] -= L[34] * v[12];
    v[4] -= L[35] * v[12];
    v[5] -= L[36] * v[12];
    v[12] *= L[30];
    v[0] -= L[38] * v[13];
    v[1] -= L[39] * v[13];
    v[2] -= L[40] * v[13];
    v[3] -= L[41] * v[13];
    v[4] -= L[42] * v[13];
    v[5] -= L[43] * v[13];
    v[13] *= L[37];
    v[0] -= L[45] * v[14];
    v[1] -= L[46] * v[14];
    v[2] -= L[47] * v[14];
    v[3] -= L[48] * v[14];
    v[4] -= L[49] * v[14];
    v[5] -= L[50] * v[14];
    v[14] *= L[44];
    v[0] -= L[52] * v[15];
    v[1] -= L[53] * v[15];
    v[2] -= L[54] * v[15];
    v[3] -= L[55] * v[15];
    v[4] -= L[56] * v[15];
    v[5] -= L[57] * v[15];
    v[15] *= L[51];
    v[0] -= L[59] * v[16];
    v[1] -= L[60] * v[16];
    v[2] -= L[61] * v[16];
    v[3] -= L[62] * v[16];
    v[4] -= L[63] * v[16];
    v[5] -= L[64] * v[16];
    v[16] *= L[58];
    v[0] -= L[66] * v[17];
    v[1] -= L[67] * v[17];
    v[2] -= L[68] * v[17];
    v[3] -= L[69] * v[17];
    v[4] -= L[70] * v[17];
    v[5] -= L[71] * v[17];
    v[17] *= L[65];
    v[0] -= L[73] * v[18];
    v[1] -= L[74] * v[18];
    v[2] -= L[75] * v[18];
    v[3] -= L[76] * v[18];
    v[4] -= L[77] * v[18];
    v[5] -= L[78] * v[18];
    v[18] *= L[72];
    v[0] -= L[80] * v[19];
    v[1] -= L[81] * v[19];
    v[2] -= L[82] * v[19];
    v[3] -= L[83] * v[19];
    v[4] -= L[84] * v[19];
    v[5] -= L[85] * v[19];
    v[19] *= L[79];
    v[0] -= L[87] * v[20];
    v[1] -= L[88] * v[20];
    v[2] -= L[89] * v[20];
    v[3] -= L[90] * v[20];
    v[4] -= L[91] * v[20];
    v[5] -= L[92] * v[20];
    v[20] *= L[86];
    v[0] -= L[94] * v[21];
    v[1] -= L[95] * v[21];
    v[2] -= L[96] * v[21];
    v[3] -= L[97] * v[21];
    v[4] -= L[98] * v[21];
    v[5] -= L[99] * v[21];
    v[21] *= L[93];
    v[1] -= L[101] * v[0];
    v[2] -= L[102] * v[0];
    v[3] -= L[103] * v[0];
    v[4] -= L[104] * v[0];
    v[5] -= L[105] * v[0];
    v[0] *= L[100];
    v[2] -= L[107] * v[1];
    v[3] -= L[108] * v[1];
    v[4] -= L[109] * v[1];
    v[5] -= L[110] * v[1];
    v[1] *= L[106];
    v[3] -= L[112] * v[2];
    v[4] -= L[113] * v[2];
    v[5] -= L[114] * v[2];
    v[2] *= L[111];
    v[4] -= L[116] * v[3];
    v[5] -= L[117] * v[3];
    v[3] *= L[115];
    v[5] -= L[119] * v[4];
    v[4] *= L[118];
    v[5] *= L[120];
    /* back substitution L^T vbar = z */
    v[4] -= L[119] * v[5];
    v[3] -= L[116] * v[4];
    v[3] -= L[117] * v[5];
    v[2] -= L[112] * v[3];
    v[2] -= L[113] * v[4];
    v[2] -= L[114] * v[5];
    v[1] -= L[107] * v[2];
    v[1] -= L[108] * v[3];
    v[1] -= L[109] * v[4];
    v[1] -= L[110] * v[5];
    v[0] -= L[101] * v[1];
    v[0] -= L[102] * v[2];
    v[0] -= L[103] * v[3];
    v[0] -= L[104] * v[4];
    v[0] -= L[105] * v[5];
    v[21] -= L[94] * v[0];
    v[21] -= L[95] * v[1];
    v[21] -= L[96] * v[2];
    v[21] -= L[97] * v[3];
    v[21] -= L[98] * v[4];
    v[21] -= L[99] * v[5];
    v[20] -= L[87] * v[0];
    v[20] -= L[88] * v[1];
    v[20] -= L[89] * v[2];
    v[20] -= L[90] * v[3];
    v[20] -= L[91] * v[4];
    v[20] -= L[92] * v[5];
    v[19] -= L[80] * v[0];
    v[19] -= L[81] * v[1];
    v[19] -= L[82] * v[2];
    v[19] -= L[83] * v[3];
    v[19] -= L[84] * v[4];
    v[19] -= L[85] * v[5];
    v[18] -= L[73] * v[0];
    v[18] -= L[74] * v[1];
    v[18] -= L[75] * v[2];
    v[18] -= L[76] * v[3];
    v[18] -= L[77] * v[4];
    v[18] -= L[78] * v[5];
    v[17] -= L[66] * v[0];
    v[17] -= L[67] * v[1];
    v[17] -= L[68] * v[2];
    v[17] -= L[69] * v[3];
    v[17] -= L[70] * v[4];
    v[17] -= L[71] * v[5];
    v[16] -= L[59] * v[0];
    v[16] -= L[60] * v[1];
    v[16] -= L[61] * v[2];
    v[16] -= L[62] * v[3];
    v[16] -= L[63] * v[4];
    v[16] -= L[64] * v[5];
    v[15] -= L[52] * v[0];
    v[15] -= L[53] * v[1];
    v[15] -= L[54] * v[2];
    v[15] -= L[55] * v[3];
    v[15] -= L[56] * v[4];
    v[15] -= L[57] * v[5];
    v[14] -= L[45] * v[0];
    v[14] -= L[46] * v[1];
    v[14] -= L[47] * v[2];
    v[14] -= L[48] * v[3];
    v[14] -= L[49] * v[4];
    v[14] -= L[50] * v[5];
    v[13] -= L[38] * v[0];
    v[13] -= L[39] * v[1];
    v[13] -= L[40] * v[2];
    v[13] -= L[41] * v[3];
    v[13] -= L[42] * v[4];
    v[13] -= L[43] * v[5];
    v[12] -= L[31] * v[0];
    v[12] -= L[32] * v[1];
    v[12] -= L[33] * v[2];
    v[12] -= L[34] * v[3];
    v[12] -= L[35] * v[4];
    v[12] -= L[36] * v[5];
    v[11] -= L[24] * v[0];
    v[11] -= L[25] * v[1];
    v[11] -= L[26] * v[2];
    v[11] -= L[27] * v[3];
    v[11] -= L[28] * v[4];
    v[11] -= L[29] * v[5];
    v[10] -= L[17] * v[0];
    v[10] -= L[18] * v[1];
    v[10] -= L[19] * v[2];
    v[10] -= L[20] * v[3];
    v[10] -= L[21] * v[4];
    v[10] -= L[22] * v[5];
    v[9] -= L[13] * v[0];
    v[9] -= L[14] * v[1];
    v[9] -= L[15] * v[2];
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

/* stages 1 and 2: vbar = work + HUBBLE_NSLOT_ */
static int hubble_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    hubble_phi_blocks_(x, p, work, work + HUBBLE_NSLOT_);
    return hubble_solve_(work, work + HUBBLE_NSLOT_);
}

int hubble_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    const double *vb = work + HUBBLE_NSLOT_;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(u, HUBBLE_NU) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    if (hubble_vbar_(x, p, work)) return 2;
    const double t0 = cos(x[10]);
    const double t1 = sin(x[10]);
    const double t2 = -p[14]*p[12] + p[15]*p[11];
    const double t3 = p[13]*p[12] - p[15]*p[10];
    const double t4 = -p[13]*p[11] + p[14]*p[10];
    const double t5 = vb[0]*(p[10]*t0 - t1*t2) + vb[1]*(p[11]*t0 - t1*t3) + vb[2]*(p[12]*t0 - t1*t4);
    const double t6 = p[10]*t1 + t0*t2;
    const double t7 = p[11]*t1 + t0*t3;
    const double t8 = p[12]*t1 + t0*t4;
    const double t9 = t5*(vb[0]*t6 + vb[1]*t7 + vb[2]*t8);
    const double t10 = -vb[0]*t6 - vb[1]*t7 - vb[2]*t8;
    const double t11 = cos(x[11]);
    const double t12 = sin(x[11]);
    const double t13 = -p[26]*p[24] + p[27]*p[23];
    const double t14 = p[25]*p[24] - p[27]*p[22];
    const double t15 = -p[25]*p[23] + p[26]*p[22];
    const double t16 = vb[0]*(p[22]*t11 - t12*t13) + vb[1]*(p[23]*t11 - t12*t14) + vb[2]*(p[24]*t11 - t12*t15);
    const double t17 = p[22]*t12 + t11*t13;
    const double t18 = p[23]*t12 + t11*t14;
    const double t19 = p[24]*t12 + t11*t15;
    const double t20 = t16*(vb[0]*t17 + vb[1]*t18 + vb[2]*t19);
    const double t21 = -vb[0]*t17 - vb[1]*t18 - vb[2]*t19;
    const double t22 = cos(x[12]);
    const double t23 = sin(x[12]);
    const double t24 = -p[38]*p[36] + p[39]*p[35];
    const double t25 = p[37]*p[36] - p[39]*p[34];
    const double t26 = -p[37]*p[35] + p[38]*p[34];
    const double t27 = vb[0]*(p[34]*t22 - t23*t24) + vb[1]*(p[35]*t22 - t23*t25) + vb[2]*(p[36]*t22 - t23*t26);
    const double t28 = p[34]*t23 + t22*t24;
    const double t29 = p[35]*t23 + t22*t25;
    const double t30 = p[36]*t23 + t22*t26;
    const double t31 = t27*(vb[0]*t28 + vb[1]*t29 + vb[2]*t30);
    const double t32 = -vb[0]*t28 - vb[1]*t29 - vb[2]*t30;
    const double t33 = cos(x[13]);
    const double t34 = sin(x[13]);
    const double t35 = -p[50]*p[48] + p[51]*p[47];
    const double t36 = p[49]*p[48] - p[51]*p[46];
    const double t37 = -p[49]*p[47] + p[50]*p[46];
    const double t38 = vb[0]*(p[46]*t33 - t34*t35) + vb[1]*(p[47]*t33 - t34*t36) + vb[2]*(p[48]*t33 - t34*t37);
    const double t39 = p[46]*t34 + t33*t35;
    const double t40 = p[47]*t34 + t33*t36;
    const double t41 = p[48]*t34 + t33*t37;
    const double t42 = t38*(vb[0]*t39 + vb[1]*t40 + vb[2]*t41);
    const double t43 = -vb[0]*t39 - vb[1]*t40 - vb[2]*t41;
    const double t44 = p[69]/(p[68]*p[68]*p[68]);
    const double t45 = p[68]*p[67];
    const double t46 = 0.3914958780198129*t45;
    const double t47 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t48 = 1.0/p[68];
    const double t49 = p[61]*t48;
    const double t50 = p[62]*t48;
    const double t51 = p[63]*t48;
    const double t52 = t49*vb[3] + t50*vb[4] + t51*vb[5];
    const double t53 = t47*t52;
    const double t54 = vb[0]*t49 + vb[1]*t50 + vb[2]*t51;
    const double t55 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t56 = t54*t55;
    const double t57 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t58 = 0.7829917560396258*t45;
    const double t59 = t57*t58;
    const double t60 = (p[68]*p[68])*p[67];
    const double t61 = p[58]*t49 + p[59]*t50 + p[60]*t51;
    const double t62 = -t58*t61 - 0.5688257437099108*t60;
    const double t63 = t48*(p[65]*p[63] - p[66]*p[62]);
    const double t64 = t48*(-p[64]*p[63] + p[66]*p[61]);
    const double t65 = t48*(p[64]*p[62] - p[65]*p[61]);
    const double t66 = vb[0]*t63 + vb[1]*t64 + vb[2]*t65;
    const double t67 = (1.0/2.0)*t66;
    const double t68 = 2.0*t45;
    const double t69 = t45*(p[58]*t63 + p[59]*t64 + p[60]*t65);
    const double t70 = x[26]*t68 + 1.5659835120792516*t69;
    const double t71 = (1.0/2.0)*t47;
    const double t72 = (1.0/2.0)*t54;
    const double t73 = 0.21696794755535965*t45;
    const double t74 = 0.4339358951107193*t45;
    const double t75 = t57*t74;
    const double t76 = -0.09076678688638697*t60 - t61*t74;
    const double t77 = x[27]*t68 + 0.8678717902214386*t69;
    const double t78 = p[81]/(p[80]*p[80]*p[80]);
    const double t79 = p[80]*p[79];
    const double t80 = 0.3914958780198129*t79;
    const double t81 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t82 = 1.0/p[80];
    const double t83 = p[73]*t82;
    const double t84 = p[74]*t82;
    const double t85 = p[75]*t82;
    const double t86 = t83*vb[3] + t84*vb[4] + t85*vb[5];
    const double t87 = t81*t86;
    const double t88 = vb[0]*t83 + vb[1]*t84 + vb[2]*t85;
    const double t89 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t90 = t88*t89;
    const double t91 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t92 = 0.7829917560396258*t79;
    const double t93 = t91*t92;
    const double t94 = (p[80]*p[80])*p[79];
    const double t95 = p[70]*t83 + p[71]*t84 + p[72]*t85;
    const double t96 = -t92*t95 - 0.5688257437099108*t94;
    const double t97 = t82*(p[77]*p[75] - p[78]*p[74]);
    const double t98 = t82*(-p[76]*p[75] + p[78]*p[73]);
    const double t99 = t82*(p[76]*p[74] - p[77]*p[73]);
    const double t100 = vb[0]*t97 + vb[1]*t98 + vb[2]*t99;
    const double t101 = (1.0/2.0)*t100;
    const double t102 = 2.0*t79;
    const double t103 = t79*(p[70]*t97 + p[71]*t98 + p[72]*t99);
    const double t104 = x[28]*t102 + 1.5659835120792516*t103;
    const double t105 = (1.0/2.0)*t81;
    const double t106 = (1.0/2.0)*t88;
    const double t107 = 0.21696794755535965*t79;
    const double t108 = 0.4339358951107193*t79;
    const double t109 = t108*t91;
    const double t110 = -t108*t95 - 0.09076678688638697*t94;
    const double t111 = x[29]*t102 + 0.8678717902214386*t103;
    const double t112 = p[93]/(p[92]*p[92]*p[92]);
    const double t113 = p[92]*p[91];
    const double t114 = 0.3914958780198129*t113;
    const double t115 = p[88]*vb[0] + p[89]*vb[1] + p[90]*vb[2];
    const double t116 = 1.0/p[92];
    const double t117 = p[85]*t116;
    const double t118 = p[86]*t116;
    const double t119 = p[87]*t116;
    const double t120 = t117*vb[3] + t118*vb[4] + t119*vb[5];
    const double t121 = t115*t120;
    const double t122 = vb[0]*t117 + vb[1]*t118 + vb[2]*t119;
    const double t123 = p[88]*vb[3] + p[89]*vb[4] + p[90]*vb[5];
    const double t124 = t122*t123;
    const double t125 = p[82]*p[88] + p[83]*p[89] + p[84]*p[90];
    const double t126 = 0.7829917560396258*t113;
    const double t127 = t125*t126;
    const double t128 = (p[92]*p[92])*p[91];
    const double t129 = p[82]*t117 + p[83]*t118 + p[84]*t119;
    const double t130 = -t126*t129 - 0.5688257437099108*t128;
    const double t131 = t116*(p[89]*p[87] - p[90]*p[86]);
    const double t132 = t116*(-p[88]*p[87] + p[90]*p[85]);
    const double t133 = t116*(p[88]*p[86] - p[89]*p[85]);
    const double t134 = vb[0]*t131 + vb[1]*t132 + vb[2]*t133;
    const double t135 = (1.0/2.0)*t134;
    const double t136 = 2.0*t113;
    const double t137 = t113*(p[82]*t131 + p[83]*t132 + p[84]*t133);
    const double t138 = x[30]*t136 + 1.5659835120792516*t137;
    const double t139 = (1.0/2.0)*t115;
    const double t140 = (1.0/2.0)*t122;
    const double t141 = 0.21696794755535965*t113;
    const double t142 = 0.4339358951107193*t113;
    const double t143 = t125*t142;
    const double t144 = -0.09076678688638697*t128 - t129*t142;
    const double t145 = x[31]*t136 + 0.8678717902214386*t137;
    const double t146 = p[105]/(p[104]*p[104]*p[104]);
    const double t147 = p[104]*p[103];
    const double t148 = 0.3914958780198129*t147;
    const double t149 = p[100]*vb[0] + p[101]*vb[1] + p[102]*vb[2];
    const double t150 = 1.0/p[104];
    const double t151 = p[97]*t150;
    const double t152 = p[98]*t150;
    const double t153 = p[99]*t150;
    const double t154 = t151*vb[3] + t152*vb[4] + t153*vb[5];
    const double t155 = t149*t154;
    const double t156 = vb[0]*t151 + vb[1]*t152 + vb[2]*t153;
    const double t157 = p[100]*vb[3] + p[101]*vb[4] + p[102]*vb[5];
    const double t158 = t156*t157;
    const double t159 = p[94]*p[100] + p[95]*p[101] + p[96]*p[102];
    const double t160 = 0.7829917560396258*t147;
    const double t161 = t159*t160;
    const double t162 = (p[104]*p[104])*p[103];
    const double t163 = p[94]*t151 + p[95]*t152 + p[96]*t153;
    const double t164 = -t160*t163 - 0.5688257437099108*t162;
    const double t165 = t150*(p[101]*p[99] - p[102]*p[98]);
    const double t166 = t150*(-p[100]*p[99] + p[102]*p[97]);
    const double t167 = t150*(p[100]*p[98] - p[101]*p[97]);
    const double t168 = vb[0]*t165 + vb[1]*t166 + vb[2]*t167;
    const double t169 = (1.0/2.0)*t168;
    const double t170 = 2.0*t147;
    const double t171 = t147*(p[94]*t165 + p[95]*t166 + p[96]*t167);
    const double t172 = x[32]*t170 + 1.5659835120792516*t171;
    const double t173 = (1.0/2.0)*t149;
    const double t174 = (1.0/2.0)*t156;
    const double t175 = 0.21696794755535965*t147;
    const double t176 = 0.4339358951107193*t147;
    const double t177 = t159*t176;
    const double t178 = -0.09076678688638697*t162 - t163*t176;
    const double t179 = x[33]*t170 + 0.8678717902214386*t171;
    const double t180 = p[117]/(p[116]*p[116]*p[116]);
    const double t181 = p[116]*p[115];
    const double t182 = 0.3914958780198129*t181;
    const double t183 = p[112]*vb[0] + p[113]*vb[1] + p[114]*vb[2];
    const double t184 = 1.0/p[116];
    const double t185 = p[109]*t184;
    const double t186 = p[110]*t184;
    const double t187 = p[111]*t184;
    const double t188 = t185*vb[3] + t186*vb[4] + t187*vb[5];
    const double t189 = t183*t188;
    const double t190 = vb[0]*t185 + vb[1]*t186 + vb[2]*t187;
    const double t191 = p[112]*vb[3] + p[113]*vb[4] + p[114]*vb[5];
    const double t192 = t190*t191;
    const double t193 = p[106]*p[112] + p[107]*p[113] + p[108]*p[114];
    const double t194 = 0.7829917560396258*t181;
    const double t195 = t193*t194;
    const double t196 = (p[116]*p[116])*p[115];
    const double t197 = p[106]*t185 + p[107]*t186 + p[108]*t187;
    const double t198 = -t194*t197 - 0.5688257437099108*t196;
    const double t199 = t184*(p[113]*p[111] - p[114]*p[110]);
    const double t200 = t184*(-p[112]*p[111] + p[114]*p[109]);
    const double t201 = t184*(p[112]*p[110] - p[113]*p[109]);
    const double t202 = vb[0]*t199 + vb[1]*t200 + vb[2]*t201;
    const double t203 = (1.0/2.0)*t202;
    const double t204 = 2.0*t181;
    const double t205 = t181*(p[106]*t199 + p[107]*t200 + p[108]*t201);
    const double t206 = x[34]*t204 + 1.5659835120792516*t205;
    const double t207 = (1.0/2.0)*t183;
    const double t208 = (1.0/2.0)*t190;
    const double t209 = 0.21696794755535965*t181;
    const double t210 = 0.4339358951107193*t181;
    const double t211 = t193*t210;
    const double t212 = -0.09076678688638697*t196 - t197*t210;
    const double t213 = x[35]*t204 + 0.8678717902214386*t205;
    const double t214 = p[129]/(p[128]*p[128]*p[128]);
    const double t215 = p[128]*p[127];
    const double t216 = 0.3914958780198129*t215;
    const double t217 = p[124]*vb[0] + p[125]*vb[1] + p[126]*vb[2];
    const double t218 = 1.0/p[128];
    const double t219 = p[121]*t218;
    const double t220 = p[122]*t218;
    const double t221 = p[123]*t218;
    const double t222 = t219*vb[3] + t220*vb[4] + t221*vb[5];
    const double t223 = t217*t222;
    const double t224 = vb[0]*t219 + vb[1]*t220 + vb[2]*t221;
    const double t225 = p[124]*vb[3] + p[125]*vb[4] + p[126]*vb[5];
    const double t226 = t224*t225;
    const double t227 = p[118]*p[124] + p[119]*p[125] + p[120]*p[126];
    const double t228 = 0.7829917560396258*t215;
    const double t229 = t227*t228;
    const double t230 = (p[128]*p[128])*p[127];
    const double t231 = p[118]*t219 + p[119]*t220 + p[120]*t221;
    const double t232 = -t228*t231 - 0.5688257437099108*t230;
    const double t233 = t218*(p[125]*p[123] - p[126]*p[122]);
    const double t234 = t218*(-p[124]*p[123] + p[126]*p[121]);
    const double t235 = t218*(p[124]*p[122] - p[125]*p[121]);
    const double t236 = vb[0]*t233 + vb[1]*t234 + vb[2]*t235;
    const double t237 = (1.0/2.0)*t236;
    const double t238 = 2.0*t215;
    const double t239 = t215*(p[118]*t233 + p[119]*t234 + p[120]*t235);
    const double t240 = x[36]*t238 + 1.5659835120792516*t239;
    const double t241 = (1.0/2.0)*t217;
    const double t242 = (1.0/2.0)*t224;
    const double t243 = 0.21696794755535965*t215;
    const double t244 = 0.4339358951107193*t215;
    const double t245 = t227*t244;
    const double t246 = -0.09076678688638697*t230 - t231*t244;
    const double t247 = x[37]*t238 + 0.8678717902214386*t239;
    const double t248 = (1.0/2.0)*vb[0];
    const double t249 = (1.0/2.0)*x[40];
    const double t250 = (1.0/2.0)*x[41];
    const double t251 = (1.0/2.0)*vb[1];
    const double t252 = (1.0/2.0)*vb[2];
    xdot[0] = u[0] + x[1]*vb[2] - x[2]*vb[1] + x[4]*vb[5] - x[5]*vb[4];
    xdot[1] = u[1] - x[0]*vb[2] + x[2]*vb[0] - x[3]*vb[5] + x[5]*vb[3];
    xdot[2] = u[2] + x[0]*vb[1] - x[1]*vb[0] + x[3]*vb[4] - x[4]*vb[3];
    xdot[3] = u[3] - vb[1]*x[5] + vb[2]*x[4];
    xdot[4] = u[4] + vb[0]*x[5] - vb[2]*x[3];
    xdot[5] = u[5] - vb[0]*x[4] + vb[1]*x[3];
    xdot[6] = p[18]*t10*t5 + p[16]*t10*(p[21] + t5) + p[20]*t9 + p[17]*t9 + u[6];
    xdot[7] = p[30]*t16*t21 + p[28]*t21*(p[33] + t16) + p[32]*t20 + p[29]*t20 + u[7];
    xdot[8] = p[42]*t27*t32 + p[40]*t32*(p[45] + t27) + p[44]*t31 + p[41]*t31 + u[8];
    xdot[9] = p[54]*t38*t43 + p[52]*t43*(p[57] + t38) + p[56]*t42 + p[53]*t42 + u[9];
    xdot[10] = vb[6];
    xdot[11] = vb[7];
    xdot[12] = vb[8];
    xdot[13] = vb[9];
    xdot[14] = -12.362363368326191*x[26]*t44 - t46*t53 + t46*t56 + t67*(-t47*t59 + t54*t62) + t71*(t47*t70 - t52*t58 - t59*t66) + t72*(t54*t70 + t55*t58 + t62*t66);
    xdot[15] = -485.51881851337106*x[27]*t44 - t53*t73 + t56*t73 + t67*(-t47*t75 + t54*t76) + t71*(t47*t77 - t52*t74 - t66*t75) + t72*(t54*t77 + t55*t74 + t66*t76);
    xdot[16] = -12.362363368326191*x[28]*t78 + t101*(-t81*t93 + t88*t96) + t105*(-t100*t93 + t104*t81 - t86*t92) + t106*(t100*t96 + t104*t88 + t89*t92) - t80*t87 + t80*t90;
    xdot[17] = -485.51881851337106*x[29]*t78 + t101*(-t109*t81 + t110*t88) + t105*(-t100*t109 - t108*t86 + t111*t81) + t106*(t100*t110 + t108*t89 + t111*t88) - t107*t87 + t107*t90;
    xdot[18] = -12.362363368326191*x[30]*t112 - t114*t121 + t114*t124 + t135*(-t115*t127 + t122*t130) + t139*(t115*t138 - t120*t126 - t127*t134) + t140*(t122*t138 + t123*t126 + t130*t134);
    xdot[19] = -485.51881851337106*x[31]*t112 - t121*t141 + t124*t141 + t135*(-t115*t143 + t122*t144) + t139*(t115*t145 - t120*t142 - t134*t143) + t140*(t122*t145 + t123*t142 + t134*t144);
    xdot[20] = -12.362363368326191*x[32]*t146 - t148*t155 + t148*t158 + t169*(-t149*t161 + t156*t164) + t173*(t149*t172 - t154*t160 - t161*t168) + t174*(t156*t172 + t157*t160 + t164*t168);
    xdot[21] = -485.51881851337106*x[33]*t146 - t155*t175 + t158*t175 + t169*(-t149*t177 + t156*t178) + t173*(t149*t179 - t154*t176 - t168*t177) + t174*(t156*t179 + t157*t176 + t168*t178);
    xdot[22] = -12.362363368326191*x[34]*t180 - t182*t189 + t182*t192 + t203*(-t183*t195 + t190*t198) + t207*(t183*t206 - t188*t194 - t195*t202) + t208*(t190*t206 + t191*t194 + t198*t202);
    xdot[23] = -485.51881851337106*x[35]*t180 - t189*t209 + t192*t209 + t203*(-t183*t211 + t190*t212) + t207*(t183*t213 - t188*t210 - t202*t211) + t208*(t190*t213 + t191*t210 + t202*t212);
    xdot[24] = -12.362363368326191*x[36]*t214 - t216*t223 + t216*t226 + t237*(-t217*t229 + t224*t232) + t241*(t217*t240 - t222*t228 - t229*t236) + t242*(t224*t240 + t225*t228 + t232*t236);
    xdot[25] = -485.51881851337106*x[37]*t214 - t223*t243 + t226*t243 + t237*(-t217*t245 + t224*t246) + t241*(t217*t247 - t222*t244 - t236*t245) + t242*(t224*t247 + t225*t244 + t236*t246);
    xdot[26] = vb[10];
    xdot[27] = vb[11];
    xdot[28] = vb[12];
    xdot[29] = vb[13];
    xdot[30] = vb[14];
    xdot[31] = vb[15];
    xdot[32] = vb[16];
    xdot[33] = vb[17];
    xdot[34] = vb[18];
    xdot[35] = vb[19];
    xdot[36] = vb[20];
    xdot[37] = vb[21];
    xdot[38] = -vb[1]*t249 - vb[2]*t250 - x[39]*t248;
    xdot[39] = -vb[1]*t250 + vb[2]*t249 + x[38]*t248;
    xdot[40] = x[38]*t251 - x[39]*t252 + x[41]*t248;
    xdot[41] = x[38]*t252 + x[39]*t251 - x[40]*t248;
    return 0;
}

int hubble_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    hubble_phi_blocks_(x, p, work, work + HUBBLE_NSLOT_);
    for (i = 0; i < HUBBLE_NV * HUBBLE_NV; ++i) Phi[i] = 0.0;
    Phi[138] = work[0];
    Phi[6] = work[1];
    Phi[132] = work[1];
    Phi[28] = work[2];
    Phi[133] = work[2];
    Phi[50] = work[3];
    Phi[134] = work[3];
    Phi[161] = work[4];
    Phi[7] = work[5];
    Phi[154] = work[5];
    Phi[29] = work[6];
    Phi[155] = work[6];
    Phi[51] = work[7];
    Phi[156] = work[7];
    Phi[184] = work[8];
    Phi[8] = work[9];
    Phi[176] = work[9];
    Phi[30] = work[10];
    Phi[177] = work[10];
    Phi[52] = work[11];
    Phi[178] = work[11];
    Phi[207] = work[12];
    Phi[9] = work[13];
    Phi[198] = work[13];
    Phi[31] = work[14];
    Phi[199] = work[14];
    Phi[53] = work[15];
    Phi[200] = work[15];
    Phi[230] = work[16];
    Phi[10] = work[17];
    Phi[220] = work[17];
    Phi[32] = work[18];
    Phi[221] = work[18];
    Phi[54] = work[19];
    Phi[222] = work[19];
    Phi[76] = work[20];
    Phi[223] = work[20];
    Phi[98] = work[21];
    Phi[224] = work[21];
    Phi[120] = work[22];
    Phi[225] = work[22];
    Phi[253] = work[23];
    Phi[11] = work[24];
    Phi[242] = work[24];
    Phi[33] = work[25];
    Phi[243] = work[25];
    Phi[55] = work[26];
    Phi[244] = work[26];
    Phi[77] = work[27];
    Phi[245] = work[27];
    Phi[99] = work[28];
    Phi[246] = work[28];
    Phi[121] = work[29];
    Phi[247] = work[29];
    Phi[276] = work[30];
    Phi[12] = work[31];
    Phi[264] = work[31];
    Phi[34] = work[32];
    Phi[265] = work[32];
    Phi[56] = work[33];
    Phi[266] = work[33];
    Phi[78] = work[34];
    Phi[267] = work[34];
    Phi[100] = work[35];
    Phi[268] = work[35];
    Phi[122] = work[36];
    Phi[269] = work[36];
    Phi[299] = work[37];
    Phi[13] = work[38];
    Phi[286] = work[38];
    Phi[35] = work[39];
    Phi[287] = work[39];
    Phi[57] = work[40];
    Phi[288] = work[40];
    Phi[79] = work[41];
    Phi[289] = work[41];
    Phi[101] = work[42];
    Phi[290] = work[42];
    Phi[123] = work[43];
    Phi[291] = work[43];
    Phi[322] = work[44];
    Phi[14] = work[45];
    Phi[308] = work[45];
    Phi[36] = work[46];
    Phi[309] = work[46];
    Phi[58] = work[47];
    Phi[310] = work[47];
    Phi[80] = work[48];
    Phi[311] = work[48];
    Phi[102] = work[49];
    Phi[312] = work[49];
    Phi[124] = work[50];
    Phi[313] = work[50];
    Phi[345] = work[51];
    Phi[15] = work[52];
    Phi[330] = work[52];
    Phi[37] = work[53];
    Phi[331] = work[53];
    Phi[59] = work[54];
    Phi[332] = work[54];
    Phi[81] = work[55];
    Phi[333] = work[55];
    Phi[103] = work[56];
    Phi[334] = work[56];
    Phi[125] = work[57];
    Phi[335] = work[57];
    Phi[368] = work[58];
    Phi[16] = work[59];
    Phi[352] = work[59];
    Phi[38] = work[60];
    Phi[353] = work[60];
    Phi[60] = work[61];
    Phi[354] = work[61];
    Phi[82] = work[62];
    Phi[355] = work[62];
    Phi[104] = work[63];
    Phi[356] = work[63];
    Phi[126] = work[64];
    Phi[357] = work[64];
    Phi[391] = work[65];
    Phi[17] = work[66];
    Phi[374] = work[66];
    Phi[39] = work[67];
    Phi[375] = work[67];
    Phi[61] = work[68];
    Phi[376] = work[68];
    Phi[83] = work[69];
    Phi[377] = work[69];
    Phi[105] = work[70];
    Phi[378] = work[70];
    Phi[127] = work[71];
    Phi[379] = work[71];
    Phi[414] = work[72];
    Phi[18] = work[73];
    Phi[396] = work[73];
    Phi[40] = work[74];
    Phi[397] = work[74];
    Phi[62] = work[75];
    Phi[398] = work[75];
    Phi[84] = work[76];
    Phi[399] = work[76];
    Phi[106] = work[77];
    Phi[400] = work[77];
    Phi[128] = work[78];
    Phi[401] = work[78];
    Phi[437] = work[79];
    Phi[19] = work[80];
    Phi[418] = work[80];
    Phi[41] = work[81];
    Phi[419] = work[81];
    Phi[63] = work[82];
    Phi[420] = work[82];
    Phi[85] = work[83];
    Phi[421] = work[83];
    Phi[107] = work[84];
    Phi[422] = work[84];
    Phi[129] = work[85];
    Phi[423] = work[85];
    Phi[460] = work[86];
    Phi[20] = work[87];
    Phi[440] = work[87];
    Phi[42] = work[88];
    Phi[441] = work[88];
    Phi[64] = work[89];
    Phi[442] = work[89];
    Phi[86] = work[90];
    Phi[443] = work[90];
    Phi[108] = work[91];
    Phi[444] = work[91];
    Phi[130] = work[92];
    Phi[445] = work[92];
    Phi[483] = work[93];
    Phi[21] = work[94];
    Phi[462] = work[94];
    Phi[43] = work[95];
    Phi[463] = work[95];
    Phi[65] = work[96];
    Phi[464] = work[96];
    Phi[87] = work[97];
    Phi[465] = work[97];
    Phi[109] = work[98];
    Phi[466] = work[98];
    Phi[131] = work[99];
    Phi[467] = work[99];
    Phi[0] = work[100];
    Phi[22] = work[101];
    Phi[1] = work[101];
    Phi[44] = work[102];
    Phi[2] = work[102];
    Phi[66] = work[103];
    Phi[3] = work[103];
    Phi[88] = work[104];
    Phi[4] = work[104];
    Phi[110] = work[105];
    Phi[5] = work[105];
    Phi[23] = work[106];
    Phi[45] = work[107];
    Phi[24] = work[107];
    Phi[67] = work[108];
    Phi[25] = work[108];
    Phi[89] = work[109];
    Phi[26] = work[109];
    Phi[111] = work[110];
    Phi[27] = work[110];
    Phi[46] = work[111];
    Phi[68] = work[112];
    Phi[47] = work[112];
    Phi[90] = work[113];
    Phi[48] = work[113];
    Phi[112] = work[114];
    Phi[49] = work[114];
    Phi[69] = work[115];
    Phi[91] = work[116];
    Phi[70] = work[116];
    Phi[113] = work[117];
    Phi[71] = work[117];
    Phi[92] = work[118];
    Phi[114] = work[119];
    Phi[93] = work[119];
    Phi[115] = work[120];
    return 0;
}

int hubble_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    int i;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    if (hubble_vbar_(x, p, work)) return 2;
    for (i = 0; i < HUBBLE_NV; ++i) vbar[i] = work[HUBBLE_NSLOT_ + i];
    return 0;
}

int hubble_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + HUBBLE_NSLOT_;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    if (hubble_vbar_(x, p, work)) return 2;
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
    const double t32 = p[68]*p[67];
    const double t33 = 1.0*t32;
    const double t34 = 0.7829917560396258*t32;
    const double t35 = 1.0/p[68];
    const double t36 = p[61]*t35;
    const double t37 = p[62]*t35;
    const double t38 = p[63]*t35;
    const double t39 = vb[0]*t36 + vb[1]*t37 + vb[2]*t38;
    const double t40 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t41 = t39*t40;
    const double t42 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t43 = (p[68]*p[68])*p[67];
    const double t44 = 0.5688257437099108*t43;
    const double t45 = p[58]*t36 + p[59]*t37 + p[60]*t38;
    const double t46 = t34*t45;
    const double t47 = t44 + t46;
    const double t48 = t35*(p[65]*p[63] - p[66]*p[62]);
    const double t49 = t35*(-p[64]*p[63] + p[66]*p[61]);
    const double t50 = t35*(p[64]*p[62] - p[65]*p[61]);
    const double t51 = t48*vb[3] + t49*vb[4] + t50*vb[5];
    const double t52 = 0.4339358951107193*t32;
    const double t53 = 0.09076678688638697*t43;
    const double t54 = t45*t52;
    const double t55 = t53 + t54;
    const double t56 = p[80]*p[79];
    const double t57 = 1.0*t56;
    const double t58 = 0.7829917560396258*t56;
    const double t59 = 1.0/p[80];
    const double t60 = p[73]*t59;
    const double t61 = p[74]*t59;
    const double t62 = p[75]*t59;
    const double t63 = vb[0]*t60 + vb[1]*t61 + vb[2]*t62;
    const double t64 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t65 = t63*t64;
    const double t66 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t67 = (p[80]*p[80])*p[79];
    const double t68 = 0.5688257437099108*t67;
    const double t69 = p[70]*t60 + p[71]*t61 + p[72]*t62;
    const double t70 = t58*t69;
    const double t71 = t68 + t70;
    const double t72 = t59*(p[77]*p[75] - p[78]*p[74]);
    const double t73 = t59*(-p[76]*p[75] + p[78]*p[73]);
    const double t74 = t59*(p[76]*p[74] - p[77]*p[73]);
    const double t75 = t72*vb[3] + t73*vb[4] + t74*vb[5];
    const double t76 = 0.4339358951107193*t56;
    const double t77 = 0.09076678688638697*t67;
    const double t78 = t69*t76;
    const double t79 = t77 + t78;
    const double t80 = p[92]*p[91];
    const double t81 = 1.0*t80;
    const double t82 = 0.7829917560396258*t80;
    const double t83 = 1.0/p[92];
    const double t84 = p[85]*t83;
    const double t85 = p[86]*t83;
    const double t86 = p[87]*t83;
    const double t87 = vb[0]*t84 + vb[1]*t85 + vb[2]*t86;
    const double t88 = p[82]*p[88] + p[83]*p[89] + p[84]*p[90];
    const double t89 = t87*t88;
    const double t90 = p[88]*vb[0] + p[89]*vb[1] + p[90]*vb[2];
    const double t91 = (p[92]*p[92])*p[91];
    const double t92 = 0.5688257437099108*t91;
    const double t93 = p[82]*t84 + p[83]*t85 + p[84]*t86;
    const double t94 = t82*t93;
    const double t95 = t92 + t94;
    const double t96 = t83*(p[89]*p[87] - p[90]*p[86]);
    const double t97 = t83*(-p[88]*p[87] + p[90]*p[85]);
    const double t98 = t83*(p[88]*p[86] - p[89]*p[85]);
    const double t99 = t96*vb[3] + t97*vb[4] + t98*vb[5];
    const double t100 = 0.4339358951107193*t80;
    const double t101 = 0.09076678688638697*t91;
    const double t102 = t100*t93;
    const double t103 = t101 + t102;
    const double t104 = p[104]*p[103];
    const double t105 = 1.0*t104;
    const double t106 = 0.7829917560396258*t104;
    const double t107 = 1.0/p[104];
    const double t108 = p[97]*t107;
    const double t109 = p[98]*t107;
    const double t110 = p[99]*t107;
    const double t111 = vb[0]*t108 + vb[1]*t109 + vb[2]*t110;
    const double t112 = p[94]*p[100] + p[95]*p[101] + p[96]*p[102];
    const double t113 = t111*t112;
    const double t114 = p[100]*vb[0] + p[101]*vb[1] + p[102]*vb[2];
    const double t115 = (p[104]*p[104])*p[103];
    const double t116 = 0.5688257437099108*t115;
    const double t117 = p[94]*t108 + p[95]*t109 + p[96]*t110;
    const double t118 = t106*t117;
    const double t119 = t116 + t118;
    const double t120 = t107*(p[101]*p[99] - p[102]*p[98]);
    const double t121 = t107*(-p[100]*p[99] + p[102]*p[97]);
    const double t122 = t107*(p[100]*p[98] - p[101]*p[97]);
    const double t123 = t120*vb[3] + t121*vb[4] + t122*vb[5];
    const double t124 = 0.4339358951107193*t104;
    const double t125 = 0.09076678688638697*t115;
    const double t126 = t117*t124;
    const double t127 = t125 + t126;
    const double t128 = p[116]*p[115];
    const double t129 = 1.0*t128;
    const double t130 = 0.7829917560396258*t128;
    const double t131 = 1.0/p[116];
    const double t132 = p[109]*t131;
    const double t133 = p[110]*t131;
    const double t134 = p[111]*t131;
    const double t135 = vb[0]*t132 + vb[1]*t133 + vb[2]*t134;
    const double t136 = p[106]*p[112] + p[107]*p[113] + p[108]*p[114];
    const double t137 = t135*t136;
    const double t138 = p[112]*vb[0] + p[113]*vb[1] + p[114]*vb[2];
    const double t139 = (p[116]*p[116])*p[115];
    const double t140 = 0.5688257437099108*t139;
    const double t141 = p[106]*t132 + p[107]*t133 + p[108]*t134;
    const double t142 = t130*t141;
    const double t143 = t140 + t142;
    const double t144 = t131*(p[113]*p[111] - p[114]*p[110]);
    const double t145 = t131*(-p[112]*p[111] + p[114]*p[109]);
    const double t146 = t131*(p[112]*p[110] - p[113]*p[109]);
    const double t147 = t144*vb[3] + t145*vb[4] + t146*vb[5];
    const double t148 = 0.4339358951107193*t128;
    const double t149 = 0.09076678688638697*t139;
    const double t150 = t141*t148;
    const double t151 = t149 + t150;
    const double t152 = p[128]*p[127];
    const double t153 = 1.0*t152;
    const double t154 = 0.7829917560396258*t152;
    const double t155 = 1.0/p[128];
    const double t156 = p[121]*t155;
    const double t157 = p[122]*t155;
    const double t158 = p[123]*t155;
    const double t159 = vb[0]*t156 + vb[1]*t157 + vb[2]*t158;
    const double t160 = p[118]*p[124] + p[119]*p[125] + p[120]*p[126];
    const double t161 = t159*t160;
    const double t162 = p[124]*vb[0] + p[125]*vb[1] + p[126]*vb[2];
    const double t163 = (p[128]*p[128])*p[127];
    const double t164 = 0.5688257437099108*t163;
    const double t165 = p[118]*t156 + p[119]*t157 + p[120]*t158;
    const double t166 = t154*t165;
    const double t167 = t164 + t166;
    const double t168 = t155*(p[125]*p[123] - p[126]*p[122]);
    const double t169 = t155*(-p[124]*p[123] + p[126]*p[121]);
    const double t170 = t155*(p[124]*p[122] - p[125]*p[121]);
    const double t171 = t168*vb[3] + t169*vb[4] + t170*vb[5];
    const double t172 = 0.4339358951107193*t152;
    const double t173 = 0.09076678688638697*t163;
    const double t174 = t165*t172;
    const double t175 = t173 + t174;
    const double t176 = t36*vb[3] + t37*vb[4] + t38*vb[5];
    const double t177 = t176*t33;
    const double t178 = vb[0]*t48 + vb[1]*t49 + vb[2]*t50;
    const double t179 = x[26]*t34;
    const double t180 = x[27]*t52;
    const double t181 = p[58]*t48 + p[59]*t49 + p[60]*t50;
    const double t182 = t181*t33;
    const double t183 = t179 + t180 + t182;
    const double t184 = -t183;
    const double t185 = t60*vb[3] + t61*vb[4] + t62*vb[5];
    const double t186 = t185*t57;
    const double t187 = vb[0]*t72 + vb[1]*t73 + vb[2]*t74;
    const double t188 = x[28]*t58;
    const double t189 = x[29]*t76;
    const double t190 = p[70]*t72 + p[71]*t73 + p[72]*t74;
    const double t191 = t190*t57;
    const double t192 = t188 + t189 + t191;
    const double t193 = -t192;
    const double t194 = t84*vb[3] + t85*vb[4] + t86*vb[5];
    const double t195 = t194*t81;
    const double t196 = vb[0]*t96 + vb[1]*t97 + vb[2]*t98;
    const double t197 = x[30]*t82;
    const double t198 = x[31]*t100;
    const double t199 = p[82]*t96 + p[83]*t97 + p[84]*t98;
    const double t200 = t199*t81;
    const double t201 = t197 + t198 + t200;
    const double t202 = -t201;
    const double t203 = t108*vb[3] + t109*vb[4] + t110*vb[5];
    const double t204 = t105*t203;
    const double t205 = vb[0]*t120 + vb[1]*t121 + vb[2]*t122;
    const double t206 = x[32]*t106;
    const double t207 = x[33]*t124;
    const double t208 = p[94]*t120 + p[95]*t121 + p[96]*t122;
    const double t209 = t105*t208;
    const double t210 = t206 + t207 + t209;
    const double t211 = -t210;
    const double t212 = t132*vb[3] + t133*vb[4] + t134*vb[5];
    const double t213 = t129*t212;
    const double t214 = vb[0]*t144 + vb[1]*t145 + vb[2]*t146;
    const double t215 = x[34]*t130;
    const double t216 = x[35]*t148;
    const double t217 = p[106]*t144 + p[107]*t145 + p[108]*t146;
    const double t218 = t129*t217;
    const double t219 = t215 + t216 + t218;
    const double t220 = -t219;
    const double t221 = t156*vb[3] + t157*vb[4] + t158*vb[5];
    const double t222 = t153*t221;
    const double t223 = vb[0]*t168 + vb[1]*t169 + vb[2]*t170;
    const double t224 = x[36]*t154;
    const double t225 = x[37]*t172;
    const double t226 = p[118]*t168 + p[119]*t169 + p[120]*t170;
    const double t227 = t153*t226;
    const double t228 = t224 + t225 + t227;
    const double t229 = -t228;
    const double t230 = vb[10]*t34;
    const double t231 = vb[11]*t52;
    const double t232 = 0.5*t43;
    const double t233 = t33*t45;
    const double t234 = t232 + t233;
    const double t235 = t33*t51;
    const double t236 = vb[12]*t58;
    const double t237 = vb[13]*t76;
    const double t238 = 0.5*t67;
    const double t239 = t57*t69;
    const double t240 = t238 + t239;
    const double t241 = t57*t75;
    const double t242 = vb[14]*t82;
    const double t243 = vb[15]*t100;
    const double t244 = 0.5*t91;
    const double t245 = t81*t93;
    const double t246 = t244 + t245;
    const double t247 = t81*t99;
    const double t248 = vb[16]*t106;
    const double t249 = vb[17]*t124;
    const double t250 = 0.5*t115;
    const double t251 = t105*t117;
    const double t252 = t250 + t251;
    const double t253 = t105*t123;
    const double t254 = vb[18]*t130;
    const double t255 = vb[19]*t148;
    const double t256 = 0.5*t139;
    const double t257 = t129*t141;
    const double t258 = t256 + t257;
    const double t259 = t129*t147;
    const double t260 = vb[20]*t154;
    const double t261 = vb[21]*t172;
    const double t262 = 0.5*t163;
    const double t263 = t153*t165;
    const double t264 = t262 + t263;
    const double t265 = t153*t171;
    const double t266 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t267 = -t234;
    const double t268 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t269 = -t240;
    const double t270 = p[88]*vb[3] + p[89]*vb[4] + p[90]*vb[5];
    const double t271 = -t246;
    const double t272 = p[100]*vb[3] + p[101]*vb[4] + p[102]*vb[5];
    const double t273 = -t252;
    const double t274 = p[112]*vb[3] + p[113]*vb[4] + p[114]*vb[5];
    const double t275 = -t258;
    const double t276 = p[124]*vb[3] + p[125]*vb[4] + p[126]*vb[5];
    const double t277 = -t264;
    const double t278 = -t179*t40 - t180*t40 - t182*t40;
    const double t279 = t33*(t40*t40);
    const double t280 = (p[68]*p[68]*p[68]);
    const double t281 = 0.33333333333333333*p[67]*t280 + t33*(t45*t45) + 1.0*t43*t45;
    const double t282 = -x[26]*t44 - x[26]*t46 - x[27]*t53 - x[27]*t54 - t181*t232 - t181*t233;
    const double t283 = -t188*t64 - t189*t64 - t191*t64;
    const double t284 = t57*(t64*t64);
    const double t285 = (p[80]*p[80]*p[80]);
    const double t286 = 0.33333333333333333*p[79]*t285 + t57*(t69*t69) + 1.0*t67*t69;
    const double t287 = -x[28]*t68 - x[28]*t70 - x[29]*t77 - x[29]*t78 - t190*t238 - t190*t239;
    const double t288 = -t197*t88 - t198*t88 - t200*t88;
    const double t289 = t81*(t88*t88);
    const double t290 = (p[92]*p[92]*p[92]);
    const double t291 = 0.33333333333333333*p[91]*t290 + t81*(t93*t93) + 1.0*t91*t93;
    const double t292 = -x[30]*t92 - x[30]*t94 - x[31]*t101 - x[31]*t102 - t199*t244 - t199*t245;
    const double t293 = -t112*t206 - t112*t207 - t112*t209;
    const double t294 = t105*(t112*t112);
    const double t295 = (p[104]*p[104]*p[104]);
    const double t296 = 0.33333333333333333*p[103]*t295 + t105*(t117*t117) + 1.0*t115*t117;
    const double t297 = -x[32]*t116 - x[32]*t118 - x[33]*t125 - x[33]*t126 - t208*t250 - t208*t251;
    const double t298 = -t136*t215 - t136*t216 - t136*t218;
    const double t299 = t129*(t136*t136);
    const double t300 = (p[116]*p[116]*p[116]);
    const double t301 = 0.33333333333333333*p[115]*t300 + t129*(t141*t141) + 1.0*t139*t141;
    const double t302 = -x[34]*t140 - x[34]*t142 - x[35]*t149 - x[35]*t150 - t217*t256 - t217*t257;
    const double t303 = -t160*t224 - t160*t225 - t160*t227;
    const double t304 = t153*(t160*t160);
    const double t305 = (p[128]*p[128]*p[128]);
    const double t306 = 0.33333333333333333*p[127]*t305 + t153*(t165*t165) + 1.0*t163*t165;
    const double t307 = -x[36]*t164 - x[36]*t166 - x[37]*t173 - x[37]*t174 - t226*t262 - t226*t263;
    const double t308 = -t232*t40 - t233*t40;
    const double t309 = (x[26]*x[26]);
    const double t310 = (x[27]*x[27]);
    const double t311 = t181*t32;
    const double t312 = 1.5659835120792516*x[26]*t311 + 0.8678717902214386*x[27]*t311 + (t181*t181)*t33 + t309*t33 + t310*t33;
    const double t313 = -t238*t64 - t239*t64;
    const double t314 = (x[28]*x[28]);
    const double t315 = (x[29]*x[29]);
    const double t316 = t190*t56;
    const double t317 = 1.5659835120792516*x[28]*t316 + 0.8678717902214386*x[29]*t316 + (t190*t190)*t57 + t314*t57 + t315*t57;
    const double t318 = -t244*t88 - t245*t88;
    const double t319 = (x[30]*x[30]);
    const double t320 = (x[31]*x[31]);
    const double t321 = t199*t80;
    const double t322 = 1.5659835120792516*x[30]*t321 + 0.8678717902214386*x[31]*t321 + (t199*t199)*t81 + t319*t81 + t320*t81;
    const double t323 = -t112*t250 - t112*t251;
    const double t324 = (x[32]*x[32]);
    const double t325 = (x[33]*x[33]);
    const double t326 = t104*t208;
    const double t327 = 1.5659835120792516*x[32]*t326 + 0.8678717902214386*x[33]*t326 + t105*(t208*t208) + t105*t324 + t105*t325;
    const double t328 = -t136*t256 - t136*t257;
    const double t329 = (x[34]*x[34]);
    const double t330 = (x[35]*x[35]);
    const double t331 = t128*t217;
    const double t332 = 1.5659835120792516*x[34]*t331 + 0.8678717902214386*x[35]*t331 + t129*(t217*t217) + t129*t329 + t129*t330;
    const double t333 = -t160*t262 - t160*t263;
    const double t334 = (x[36]*x[36]);
    const double t335 = (x[37]*x[37]);
    const double t336 = t152*t226;
    const double t337 = 1.5659835120792516*x[36]*t336 + 0.8678717902214386*x[37]*t336 + t153*(t226*t226) + t153*t334 + t153*t335;
    TV[0] = p[19]*t0 + p[31]*t1 + p[43]*t2 + p[55]*t3 + (1.0/2.0)*p[18]*(t28*t28) + (1.0/2.0)*p[30]*(t29*t29) + (1.0/2.0)*p[42]*(t30*t30) + (1.0/2.0)*p[54]*(t31*t31) + (1.0/2.0)*p[16]*((p[21] + t28)*(p[21] + t28)) + (1.0/2.0)*p[28]*((p[33] + t29)*(p[33] + t29)) + (1.0/2.0)*p[40]*((p[45] + t30)*(p[45] + t30)) + (1.0/2.0)*p[52]*((p[57] + t31)*(p[57] + t31)) + p[20]*t9 + p[32]*t15 + p[44]*t21 + p[56]*t27 + p[17]*t0 + p[17]*t9 + p[29]*t1 + p[29]*t15 + p[41]*t2 + p[41]*t21 + p[53]*t27 + p[53]*t3 + (1.0/2.0)*vb[10]*(vb[10]*t33 - t34*t41 + t34*t51 + t42*t47) + (1.0/2.0)*vb[11]*(vb[11]*t33 - t41*t52 + t42*t55 + t51*t52) + (1.0/2.0)*vb[12]*(vb[12]*t57 - t58*t65 + t58*t75 + t66*t71) + (1.0/2.0)*vb[13]*(vb[13]*t57 - t65*t76 + t66*t79 + t75*t76) + (1.0/2.0)*vb[14]*(vb[14]*t81 - t82*t89 + t82*t99 + t90*t95) + (1.0/2.0)*vb[15]*(vb[15]*t81 - t100*t89 + t100*t99 + t103*t90) + (1.0/2.0)*vb[16]*(vb[16]*t105 - t106*t113 + t106*t123 + t114*t119) + (1.0/2.0)*vb[17]*(vb[17]*t105 - t113*t124 + t114*t127 + t123*t124) + (1.0/2.0)*vb[18]*(vb[18]*t129 - t130*t137 + t130*t147 + t138*t143) + (1.0/2.0)*vb[19]*(vb[19]*t129 - t137*t148 + t138*t151 + t147*t148) + (1.0/2.0)*vb[20]*(vb[20]*t153 - t154*t161 + t154*t171 + t162*t167) + (1.0/2.0)*vb[21]*(vb[21]*t153 - t161*t172 + t162*t175 + t171*t172) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) + (1.0/2.0)*t111*(t111*(t294 + t327) - t112*t248 - t112*t249 - t112*t253 + t114*t323 + t205*t297 + t210*t272) + (1.0/2.0)*t114*(vb[16]*t119 + vb[17]*t127 + t111*t323 + t114*(t296 + t327) + t123*t252 + t203*t211 + t205*t293) + (1.0/2.0)*t123*(-t105*t113 + t114*t252 + t248 + t249 + t253) + (1.0/2.0)*t135*(t135*(t299 + t332) - t136*t254 - t136*t255 - t136*t259 + t138*t328 + t214*t302 + t219*t274) + (1.0/2.0)*t138*(vb[18]*t143 + vb[19]*t151 + t135*t328 + t138*(t301 + t332) + t147*t258 + t212*t220 + t214*t298) + (1.0/2.0)*t147*(-t129*t137 + t138*t258 + t254 + t255 + t259) + (1.0/2.0)*t159*(t159*(t304 + t337) - t160*t260 - t160*t261 - t160*t265 + t162*t333 + t223*t307 + t228*t276) + (1.0/2.0)*t162*(vb[20]*t167 + vb[21]*t175 + t159*t333 + t162*(t306 + t337) + t171*t264 + t221*t229 + t223*t303) + (1.0/2.0)*t171*(-t153*t161 + t162*t264 + t260 + t261 + t265) + (1.0/2.0)*t176*(t177 + t178*t33*t40 + t184*t42) + (1.0/2.0)*t178*(t177*t40 + t178*(t279 + t281) + t266*t267 + t278*t42 + t282*t39) + (1.0/2.0)*t185*(t186 + t187*t57*t64 + t193*t66) + (1.0/2.0)*t187*(t186*t64 + t187*(t284 + t286) + t268*t269 + t283*t66 + t287*t63) + (1.0/2.0)*t194*(t195 + t196*t81*t88 + t202*t90) + (1.0/2.0)*t196*(t195*t88 + t196*(t289 + t291) + t270*t271 + t288*t90 + t292*t87) + (1.0/2.0)*t203*(t105*t112*t205 + t114*t211 + t204) + (1.0/2.0)*t205*(t111*t297 + t112*t204 + t114*t293 + t205*(t294 + t296) + t272*t273) + (1.0/2.0)*t212*(t129*t136*t214 + t138*t220 + t213) + (1.0/2.0)*t214*(t135*t302 + t136*t213 + t138*t298 + t214*(t299 + t301) + t274*t275) + (1.0/2.0)*t221*(t153*t160*t223 + t162*t229 + t222) + (1.0/2.0)*t223*(t159*t307 + t160*t222 + t162*t303 + t223*(t304 + t306) + t276*t277) + (1.0/2.0)*t266*(t178*t267 + t183*t39 + t266*t33) + (1.0/2.0)*t268*(t187*t269 + t192*t63 + t268*t57) + (1.0/2.0)*t270*(t196*t271 + t201*t87 + t270*t81) + (1.0/2.0)*t272*(t105*t272 + t111*t210 + t205*t273) + (1.0/2.0)*t274*(t129*t274 + t135*t219 + t214*t275) + (1.0/2.0)*t276*(t153*t276 + t159*t228 + t223*t277) + (1.0/2.0)*t39*(t178*t282 + t183*t266 - t230*t40 - t231*t40 - t235*t40 + t308*t42 + t39*(t279 + t312)) + (1.0/2.0)*t42*(vb[10]*t47 + vb[11]*t55 + t176*t184 + t178*t278 + t234*t51 + t308*t39 + t42*(t281 + t312)) + (1.0/2.0)*t51*(t230 + t231 + t234*t42 + t235 - t33*t41) + (1.0/2.0)*t63*(t187*t287 + t192*t268 - t236*t64 - t237*t64 - t241*t64 + t313*t66 + t63*(t284 + t317)) + (1.0/2.0)*t66*(vb[12]*t71 + vb[13]*t79 + t185*t193 + t187*t283 + t240*t75 + t313*t63 + t66*(t286 + t317)) + (1.0/2.0)*t75*(t236 + t237 + t240*t66 + t241 - t57*t65) + (1.0/2.0)*t87*(t196*t292 + t201*t270 - t242*t88 - t243*t88 - t247*t88 + t318*t90 + t87*(t289 + t322)) + (1.0/2.0)*t90*(vb[14]*t95 + vb[15]*t103 + t194*t202 + t196*t288 + t246*t99 + t318*t87 + t90*(t291 + t322)) + (1.0/2.0)*t99*(t242 + t243 + t246*t90 + t247 - t81*t89) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    TV[1] = (1.0/2.0)*p[69]*(12.362363368326191*t309 + 485.51881851337106*t310)/t280 + (1.0/2.0)*p[81]*(12.362363368326191*t314 + 485.51881851337106*t315)/t285 + (1.0/2.0)*p[93]*(12.362363368326191*t319 + 485.51881851337106*t320)/t290 + (1.0/2.0)*p[105]*(12.362363368326191*t324 + 485.51881851337106*t325)/t295 + (1.0/2.0)*p[117]*(12.362363368326191*t329 + 485.51881851337106*t330)/t300 + (1.0/2.0)*p[129]*(12.362363368326191*t334 + 485.51881851337106*t335)/t305;
    return 0;
}

int hubble_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + HUBBLE_NSLOT_;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(u, HUBBLE_NU) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    if (hubble_vbar_(x, p, work)) return 2;
    P[0] = vb[6]*u[6] + vb[7]*u[7] + vb[8]*u[8] + vb[9]*u[9] + u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2];
    return 0;
}

int hubble_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + HUBBLE_NSLOT_;
    if (!hubble_finite_(x, HUBBLE_NX) || !hubble_finite_(p, HUBBLE_NP)) return 1;
    if (hubble_vbar_(x, p, work)) return 2;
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
    const double t56 = p[58]*p[64] + p[59]*p[65] + p[60]*p[66];
    const double t57 = (p[68]*p[68])*p[67];
    const double t58 = 0.5*t57;
    const double t59 = 1.0/p[68];
    const double t60 = p[58]*t59;
    const double t61 = p[59]*t59;
    const double t62 = p[60]*t59;
    const double t63 = p[61]*t60 + p[62]*t61 + p[63]*t62;
    const double t64 = p[68]*p[67];
    const double t65 = 1.0*t64;
    const double t66 = t63*t65;
    const double t67 = -t56*t58 - t56*t66;
    const double t68 = p[61]*t59;
    const double t69 = p[65]*p[63] - p[66]*p[62];
    const double t70 = -p[64]*p[63] + p[66]*p[61];
    const double t71 = p[64]*p[62] - p[65]*p[61];
    const double t72 = t60*t69 + t61*t70 + t62*t71;
    const double t73 = 1.0*p[67]*t56*t72;
    const double t74 = t65*(t72*t72);
    const double t75 = (p[68]*p[68]*p[68]);
    const double t76 = 0.33333333333333333*p[67]*t75 + 1.0*t57*t63 + (t63*t63)*t65;
    const double t77 = t74 + t76;
    const double t78 = p[64]*t77 + t67*t68 - t69*t73;
    const double t79 = p[70]*p[76] + p[71]*p[77] + p[72]*p[78];
    const double t80 = (p[80]*p[80])*p[79];
    const double t81 = 0.5*t80;
    const double t82 = 1.0/p[80];
    const double t83 = p[70]*t82;
    const double t84 = p[71]*t82;
    const double t85 = p[72]*t82;
    const double t86 = p[73]*t83 + p[74]*t84 + p[75]*t85;
    const double t87 = p[80]*p[79];
    const double t88 = 1.0*t87;
    const double t89 = t86*t88;
    const double t90 = -t79*t81 - t79*t89;
    const double t91 = p[73]*t82;
    const double t92 = p[77]*p[75] - p[78]*p[74];
    const double t93 = -p[76]*p[75] + p[78]*p[73];
    const double t94 = p[76]*p[74] - p[77]*p[73];
    const double t95 = t83*t92 + t84*t93 + t85*t94;
    const double t96 = 1.0*p[79]*t79*t95;
    const double t97 = t88*(t95*t95);
    const double t98 = (p[80]*p[80]*p[80]);
    const double t99 = 0.33333333333333333*p[79]*t98 + 1.0*t80*t86 + (t86*t86)*t88;
    const double t100 = t97 + t99;
    const double t101 = p[76]*t100 + t90*t91 - t92*t96;
    const double t102 = p[82]*p[88] + p[83]*p[89] + p[84]*p[90];
    const double t103 = (p[92]*p[92])*p[91];
    const double t104 = 0.5*t103;
    const double t105 = 1.0/p[92];
    const double t106 = p[82]*t105;
    const double t107 = p[83]*t105;
    const double t108 = p[84]*t105;
    const double t109 = p[85]*t106 + p[86]*t107 + p[87]*t108;
    const double t110 = p[92]*p[91];
    const double t111 = 1.0*t110;
    const double t112 = t109*t111;
    const double t113 = -t102*t104 - t102*t112;
    const double t114 = p[85]*t105;
    const double t115 = p[89]*p[87] - p[90]*p[86];
    const double t116 = -p[88]*p[87] + p[90]*p[85];
    const double t117 = p[88]*p[86] - p[89]*p[85];
    const double t118 = t106*t115 + t107*t116 + t108*t117;
    const double t119 = 1.0*p[91]*t102*t118;
    const double t120 = t111*(t118*t118);
    const double t121 = (p[92]*p[92]*p[92]);
    const double t122 = 0.33333333333333333*p[91]*t121 + 1.0*t103*t109 + (t109*t109)*t111;
    const double t123 = t120 + t122;
    const double t124 = p[88]*t123 + t113*t114 - t115*t119;
    const double t125 = p[94]*p[100] + p[95]*p[101] + p[96]*p[102];
    const double t126 = (p[104]*p[104])*p[103];
    const double t127 = 0.5*t126;
    const double t128 = 1.0/p[104];
    const double t129 = p[94]*t128;
    const double t130 = p[95]*t128;
    const double t131 = p[96]*t128;
    const double t132 = p[97]*t129 + p[98]*t130 + p[99]*t131;
    const double t133 = p[104]*p[103];
    const double t134 = 1.0*t133;
    const double t135 = t132*t134;
    const double t136 = -t125*t127 - t125*t135;
    const double t137 = p[97]*t128;
    const double t138 = p[101]*p[99] - p[102]*p[98];
    const double t139 = -p[100]*p[99] + p[102]*p[97];
    const double t140 = p[100]*p[98] - p[101]*p[97];
    const double t141 = t129*t138 + t130*t139 + t131*t140;
    const double t142 = 1.0*p[103]*t125*t141;
    const double t143 = t134*(t141*t141);
    const double t144 = (p[104]*p[104]*p[104]);
    const double t145 = 0.33333333333333333*p[103]*t144 + 1.0*t126*t132 + (t132*t132)*t134;
    const double t146 = t143 + t145;
    const double t147 = p[100]*t146 + t136*t137 - t138*t142;
    const double t148 = p[106]*p[112] + p[107]*p[113] + p[108]*p[114];
    const double t149 = (p[116]*p[116])*p[115];
    const double t150 = 0.5*t149;
    const double t151 = 1.0/p[116];
    const double t152 = p[106]*t151;
    const double t153 = p[107]*t151;
    const double t154 = p[108]*t151;
    const double t155 = p[109]*t152 + p[110]*t153 + p[111]*t154;
    const double t156 = p[116]*p[115];
    const double t157 = 1.0*t156;
    const double t158 = t155*t157;
    const double t159 = -t148*t150 - t148*t158;
    const double t160 = p[109]*t151;
    const double t161 = p[113]*p[111] - p[114]*p[110];
    const double t162 = -p[112]*p[111] + p[114]*p[109];
    const double t163 = p[112]*p[110] - p[113]*p[109];
    const double t164 = t152*t161 + t153*t162 + t154*t163;
    const double t165 = 1.0*p[115]*t148*t164;
    const double t166 = t157*(t164*t164);
    const double t167 = (p[116]*p[116]*p[116]);
    const double t168 = 0.33333333333333333*p[115]*t167 + 1.0*t149*t155 + (t155*t155)*t157;
    const double t169 = t166 + t168;
    const double t170 = p[112]*t169 + t159*t160 - t161*t165;
    const double t171 = p[118]*p[124] + p[119]*p[125] + p[120]*p[126];
    const double t172 = (p[128]*p[128])*p[127];
    const double t173 = 0.5*t172;
    const double t174 = 1.0/p[128];
    const double t175 = p[118]*t174;
    const double t176 = p[119]*t174;
    const double t177 = p[120]*t174;
    const double t178 = p[121]*t175 + p[122]*t176 + p[123]*t177;
    const double t179 = p[128]*p[127];
    const double t180 = 1.0*t179;
    const double t181 = t178*t180;
    const double t182 = -t171*t173 - t171*t181;
    const double t183 = p[121]*t174;
    const double t184 = p[125]*p[123] - p[126]*p[122];
    const double t185 = -p[124]*p[123] + p[126]*p[121];
    const double t186 = p[124]*p[122] - p[125]*p[121];
    const double t187 = t175*t184 + t176*t185 + t177*t186;
    const double t188 = 1.0*p[127]*t171*t187;
    const double t189 = t180*(t187*t187);
    const double t190 = (p[128]*p[128]*p[128]);
    const double t191 = 0.33333333333333333*p[127]*t190 + 1.0*t172*t178 + (t178*t178)*t180;
    const double t192 = t189 + t191;
    const double t193 = p[124]*t192 + t182*t183 - t184*t188;
    const double t194 = (t56*t56)*t65;
    const double t195 = t194 + t74;
    const double t196 = t58*t72 + t66*t72;
    const double t197 = -t196;
    const double t198 = t59*t69;
    const double t199 = p[64]*t67 + t195*t68 + t197*t198;
    const double t200 = (t79*t79)*t88;
    const double t201 = t200 + t97;
    const double t202 = t81*t95 + t89*t95;
    const double t203 = -t202;
    const double t204 = t82*t92;
    const double t205 = p[76]*t90 + t201*t91 + t203*t204;
    const double t206 = (t102*t102)*t111;
    const double t207 = t120 + t206;
    const double t208 = t104*t118 + t112*t118;
    const double t209 = -t208;
    const double t210 = t105*t115;
    const double t211 = p[88]*t113 + t114*t207 + t209*t210;
    const double t212 = (t125*t125)*t134;
    const double t213 = t143 + t212;
    const double t214 = t127*t141 + t135*t141;
    const double t215 = -t214;
    const double t216 = t128*t138;
    const double t217 = p[100]*t136 + t137*t213 + t215*t216;
    const double t218 = (t148*t148)*t157;
    const double t219 = t166 + t218;
    const double t220 = t150*t164 + t158*t164;
    const double t221 = -t220;
    const double t222 = t151*t161;
    const double t223 = p[112]*t159 + t160*t219 + t221*t222;
    const double t224 = (t171*t171)*t180;
    const double t225 = t189 + t224;
    const double t226 = t173*t187 + t181*t187;
    const double t227 = -t226;
    const double t228 = t174*t184;
    const double t229 = p[124]*t182 + t183*t225 + t227*t228;
    const double t230 = t65*t72;
    const double t231 = t230*t56;
    const double t232 = t194 + t76;
    const double t233 = -p[64]*t231 + t197*t68 + t198*t232;
    const double t234 = t88*t95;
    const double t235 = t234*t79;
    const double t236 = t200 + t99;
    const double t237 = -p[76]*t235 + t203*t91 + t204*t236;
    const double t238 = t111*t118;
    const double t239 = t102*t238;
    const double t240 = t122 + t206;
    const double t241 = -p[88]*t239 + t114*t209 + t210*t240;
    const double t242 = t134*t141;
    const double t243 = t125*t242;
    const double t244 = t145 + t212;
    const double t245 = -p[100]*t243 + t137*t215 + t216*t244;
    const double t246 = t157*t164;
    const double t247 = t148*t246;
    const double t248 = t168 + t218;
    const double t249 = -p[112]*t247 + t160*t221 + t222*t248;
    const double t250 = t180*t187;
    const double t251 = t171*t250;
    const double t252 = t191 + t224;
    const double t253 = -p[124]*t251 + t183*t227 + t228*t252;
    const double t254 = p[13]*p[14];
    const double t255 = p[25]*p[26];
    const double t256 = p[37]*p[38];
    const double t257 = p[49]*p[50];
    const double t258 = p[11]*t5 + t24*t4;
    const double t259 = t258*t44;
    const double t260 = p[23]*t10 + t26*t9;
    const double t261 = t260*t46;
    const double t262 = p[35]*t15 + t14*t28;
    const double t263 = t262*t48;
    const double t264 = p[47]*t20 + t19*t30;
    const double t265 = t264*t50;
    const double t266 = t25*t7;
    const double t267 = t12*t27;
    const double t268 = t17*t29;
    const double t269 = t22*t31;
    const double t270 = t199*t59;
    const double t271 = t205*t82;
    const double t272 = t105*t211;
    const double t273 = t128*t217;
    const double t274 = t151*t223;
    const double t275 = t174*t229;
    const double t276 = t233*t59;
    const double t277 = t237*t82;
    const double t278 = t105*t241;
    const double t279 = t128*t245;
    const double t280 = t151*t249;
    const double t281 = t174*t253;
    const double t282 = p[13]*p[15];
    const double t283 = p[25]*p[27];
    const double t284 = p[37]*p[39];
    const double t285 = p[49]*p[51];
    const double t286 = p[12]*t5 + t32*t4;
    const double t287 = t286*t44;
    const double t288 = p[24]*t10 + t34*t9;
    const double t289 = t288*t46;
    const double t290 = p[36]*t15 + t14*t36;
    const double t291 = t290*t48;
    const double t292 = p[48]*t20 + t19*t38;
    const double t293 = t292*t50;
    const double t294 = t33*t7;
    const double t295 = t12*t35;
    const double t296 = t17*t37;
    const double t297 = t22*t39;
    const double t298 = (p[14]*p[14]);
    const double t299 = (p[26]*p[26]);
    const double t300 = (p[38]*p[38]);
    const double t301 = (p[50]*p[50]);
    const double t302 = (t258*t258);
    const double t303 = (t260*t260);
    const double t304 = (t262*t262);
    const double t305 = (t264*t264);
    const double t306 = (t25*t25);
    const double t307 = (t27*t27);
    const double t308 = (t29*t29);
    const double t309 = (t31*t31);
    const double t310 = p[62]*t59;
    const double t311 = p[65]*t77 + t310*t67 - t70*t73;
    const double t312 = p[74]*t82;
    const double t313 = p[77]*t100 + t312*t90 - t93*t96;
    const double t314 = p[86]*t105;
    const double t315 = p[89]*t123 + t113*t314 - t116*t119;
    const double t316 = p[98]*t128;
    const double t317 = p[101]*t146 + t136*t316 - t139*t142;
    const double t318 = p[110]*t151;
    const double t319 = p[113]*t169 + t159*t318 - t162*t165;
    const double t320 = p[122]*t174;
    const double t321 = p[125]*t192 + t182*t320 - t185*t188;
    const double t322 = t59*t70;
    const double t323 = p[65]*t67 + t195*t310 + t197*t322;
    const double t324 = t82*t93;
    const double t325 = p[77]*t90 + t201*t312 + t203*t324;
    const double t326 = t105*t116;
    const double t327 = p[89]*t113 + t207*t314 + t209*t326;
    const double t328 = t128*t139;
    const double t329 = p[101]*t136 + t213*t316 + t215*t328;
    const double t330 = t151*t162;
    const double t331 = p[113]*t159 + t219*t318 + t221*t330;
    const double t332 = t174*t185;
    const double t333 = p[125]*t182 + t225*t320 + t227*t332;
    const double t334 = -p[65]*t231 + t197*t310 + t232*t322;
    const double t335 = -p[77]*t235 + t203*t312 + t236*t324;
    const double t336 = -p[89]*t239 + t209*t314 + t240*t326;
    const double t337 = -p[101]*t243 + t215*t316 + t244*t328;
    const double t338 = -p[113]*t247 + t221*t318 + t248*t330;
    const double t339 = -p[125]*t251 + t227*t320 + t252*t332;
    const double t340 = p[14]*p[15];
    const double t341 = p[26]*p[27];
    const double t342 = p[38]*p[39];
    const double t343 = p[50]*p[51];
    const double t344 = t258*t286;
    const double t345 = t260*t288;
    const double t346 = t262*t290;
    const double t347 = t264*t292;
    const double t348 = t25*t33;
    const double t349 = t27*t35;
    const double t350 = t29*t37;
    const double t351 = t31*t39;
    const double t352 = p[63]*t59;
    const double t353 = p[75]*t82;
    const double t354 = p[87]*t105;
    const double t355 = p[99]*t128;
    const double t356 = p[111]*t151;
    const double t357 = p[123]*t174;
    const double t358 = t59*t71;
    const double t359 = t82*t94;
    const double t360 = t105*t117;
    const double t361 = t128*t140;
    const double t362 = t151*t163;
    const double t363 = t174*t186;
    const double t364 = (p[15]*p[15]);
    const double t365 = (p[27]*p[27]);
    const double t366 = (p[39]*p[39]);
    const double t367 = (p[51]*p[51]);
    const double t368 = (t286*t286);
    const double t369 = (t288*t288);
    const double t370 = (t290*t290);
    const double t371 = (t292*t292);
    const double t372 = (t33*t33);
    const double t373 = (t35*t35);
    const double t374 = (t37*t37);
    const double t375 = (t39*t39);
    const double t376 = (x[26]*x[26]);
    const double t377 = (x[27]*x[27]);
    const double t378 = (1.0/2.0)*p[69]*(12.362363368326191*t376 + 485.51881851337106*t377)/t75;
    const double t379 = (x[28]*x[28]);
    const double t380 = (x[29]*x[29]);
    const double t381 = (1.0/2.0)*p[81]*(12.362363368326191*t379 + 485.51881851337106*t380)/t98;
    const double t382 = (x[30]*x[30]);
    const double t383 = (x[31]*x[31]);
    const double t384 = (1.0/2.0)*p[93]*(12.362363368326191*t382 + 485.51881851337106*t383)/t121;
    const double t385 = (x[32]*x[32]);
    const double t386 = (x[33]*x[33]);
    const double t387 = (1.0/2.0)*p[105]*(12.362363368326191*t385 + 485.51881851337106*t386)/t144;
    const double t388 = (x[34]*x[34]);
    const double t389 = (x[35]*x[35]);
    const double t390 = (1.0/2.0)*p[117]*(12.362363368326191*t388 + 485.51881851337106*t389)/t167;
    const double t391 = (x[36]*x[36]);
    const double t392 = (x[37]*x[37]);
    const double t393 = (1.0/2.0)*p[129]*(12.362363368326191*t391 + 485.51881851337106*t392)/t190;
    const double t394 = (1.0/2.0)*((p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6])*(p[13]*vb[0] + p[14]*vb[1] + p[15]*vb[2] + vb[6]));
    const double t395 = (1.0/2.0)*((p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7])*(p[25]*vb[0] + p[26]*vb[1] + p[27]*vb[2] + vb[7]));
    const double t396 = (1.0/2.0)*((p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8])*(p[37]*vb[0] + p[38]*vb[1] + p[39]*vb[2] + vb[8]));
    const double t397 = (1.0/2.0)*((p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9])*(p[49]*vb[0] + p[50]*vb[1] + p[51]*vb[2] + vb[9]));
    const double t398 = (1.0/2.0)*((vb[0]*t44 + vb[1]*t258 + vb[2]*t286)*(vb[0]*t44 + vb[1]*t258 + vb[2]*t286));
    const double t399 = (1.0/2.0)*((vb[0]*t46 + vb[1]*t260 + vb[2]*t288)*(vb[0]*t46 + vb[1]*t260 + vb[2]*t288));
    const double t400 = (1.0/2.0)*((vb[0]*t48 + vb[1]*t262 + vb[2]*t290)*(vb[0]*t48 + vb[1]*t262 + vb[2]*t290));
    const double t401 = (1.0/2.0)*((vb[0]*t50 + vb[1]*t264 + vb[2]*t292)*(vb[0]*t50 + vb[1]*t264 + vb[2]*t292));
    const double t402 = vb[0]*t7 + vb[1]*t25 + vb[2]*t33;
    const double t403 = vb[0]*t12 + vb[1]*t27 + vb[2]*t35;
    const double t404 = vb[0]*t17 + vb[1]*t29 + vb[2]*t37;
    const double t405 = vb[0]*t22 + vb[1]*t31 + vb[2]*t39;
    const double t406 = p[21] + t402;
    const double t407 = p[33] + t403;
    const double t408 = p[45] + t404;
    const double t409 = p[57] + t405;
    const double t410 = 0.7829917560396258*t64;
    const double t411 = vb[0]*t68 + vb[1]*t310 + vb[2]*t352;
    const double t412 = t411*t56;
    const double t413 = p[64]*vb[0] + p[65]*vb[1] + p[66]*vb[2];
    const double t414 = 0.5688257437099108*t57;
    const double t415 = t410*t63;
    const double t416 = t414 + t415;
    const double t417 = t198*vb[3] + t322*vb[4] + t358*vb[5];
    const double t418 = 0.4339358951107193*t64;
    const double t419 = 0.09076678688638697*t57;
    const double t420 = t418*t63;
    const double t421 = t419 + t420;
    const double t422 = 0.7829917560396258*t87;
    const double t423 = vb[0]*t91 + vb[1]*t312 + vb[2]*t353;
    const double t424 = t423*t79;
    const double t425 = p[76]*vb[0] + p[77]*vb[1] + p[78]*vb[2];
    const double t426 = 0.5688257437099108*t80;
    const double t427 = t422*t86;
    const double t428 = t426 + t427;
    const double t429 = t204*vb[3] + t324*vb[4] + t359*vb[5];
    const double t430 = 0.4339358951107193*t87;
    const double t431 = 0.09076678688638697*t80;
    const double t432 = t430*t86;
    const double t433 = t431 + t432;
    const double t434 = 0.7829917560396258*t110;
    const double t435 = vb[0]*t114 + vb[1]*t314 + vb[2]*t354;
    const double t436 = t102*t435;
    const double t437 = p[88]*vb[0] + p[89]*vb[1] + p[90]*vb[2];
    const double t438 = 0.5688257437099108*t103;
    const double t439 = t109*t434;
    const double t440 = t438 + t439;
    const double t441 = t210*vb[3] + t326*vb[4] + t360*vb[5];
    const double t442 = 0.4339358951107193*t110;
    const double t443 = 0.09076678688638697*t103;
    const double t444 = t109*t442;
    const double t445 = t443 + t444;
    const double t446 = 0.7829917560396258*t133;
    const double t447 = vb[0]*t137 + vb[1]*t316 + vb[2]*t355;
    const double t448 = t125*t447;
    const double t449 = p[100]*vb[0] + p[101]*vb[1] + p[102]*vb[2];
    const double t450 = 0.5688257437099108*t126;
    const double t451 = t132*t446;
    const double t452 = t450 + t451;
    const double t453 = t216*vb[3] + t328*vb[4] + t361*vb[5];
    const double t454 = 0.4339358951107193*t133;
    const double t455 = 0.09076678688638697*t126;
    const double t456 = t132*t454;
    const double t457 = t455 + t456;
    const double t458 = 0.7829917560396258*t156;
    const double t459 = vb[0]*t160 + vb[1]*t318 + vb[2]*t356;
    const double t460 = t148*t459;
    const double t461 = p[112]*vb[0] + p[113]*vb[1] + p[114]*vb[2];
    const double t462 = 0.5688257437099108*t149;
    const double t463 = t155*t458;
    const double t464 = t462 + t463;
    const double t465 = t222*vb[3] + t330*vb[4] + t362*vb[5];
    const double t466 = 0.4339358951107193*t156;
    const double t467 = 0.09076678688638697*t149;
    const double t468 = t155*t466;
    const double t469 = t467 + t468;
    const double t470 = 0.7829917560396258*t179;
    const double t471 = vb[0]*t183 + vb[1]*t320 + vb[2]*t357;
    const double t472 = t171*t471;
    const double t473 = p[124]*vb[0] + p[125]*vb[1] + p[126]*vb[2];
    const double t474 = 0.5688257437099108*t172;
    const double t475 = t178*t470;
    const double t476 = t474 + t475;
    const double t477 = t228*vb[3] + t332*vb[4] + t363*vb[5];
    const double t478 = 0.4339358951107193*t179;
    const double t479 = 0.09076678688638697*t172;
    const double t480 = t178*t478;
    const double t481 = t479 + t480;
    const double t482 = t310*vb[4] + t352*vb[5] + t68*vb[3];
    const double t483 = t482*t65;
    const double t484 = vb[0]*t198 + vb[1]*t322 + vb[2]*t358;
    const double t485 = x[26]*t410;
    const double t486 = x[27]*t418;
    const double t487 = t230 + t485 + t486;
    const double t488 = -t487;
    const double t489 = t312*vb[4] + t353*vb[5] + t91*vb[3];
    const double t490 = t489*t88;
    const double t491 = vb[0]*t204 + vb[1]*t324 + vb[2]*t359;
    const double t492 = x[28]*t422;
    const double t493 = x[29]*t430;
    const double t494 = t234 + t492 + t493;
    const double t495 = -t494;
    const double t496 = t114*vb[3] + t314*vb[4] + t354*vb[5];
    const double t497 = t111*t496;
    const double t498 = vb[0]*t210 + vb[1]*t326 + vb[2]*t360;
    const double t499 = x[30]*t434;
    const double t500 = x[31]*t442;
    const double t501 = t238 + t499 + t500;
    const double t502 = -t501;
    const double t503 = t137*vb[3] + t316*vb[4] + t355*vb[5];
    const double t504 = t134*t503;
    const double t505 = vb[0]*t216 + vb[1]*t328 + vb[2]*t361;
    const double t506 = x[32]*t446;
    const double t507 = x[33]*t454;
    const double t508 = t242 + t506 + t507;
    const double t509 = -t508;
    const double t510 = t160*vb[3] + t318*vb[4] + t356*vb[5];
    const double t511 = t157*t510;
    const double t512 = vb[0]*t222 + vb[1]*t330 + vb[2]*t362;
    const double t513 = x[34]*t458;
    const double t514 = x[35]*t466;
    const double t515 = t246 + t513 + t514;
    const double t516 = -t515;
    const double t517 = t183*vb[3] + t320*vb[4] + t357*vb[5];
    const double t518 = t180*t517;
    const double t519 = vb[0]*t228 + vb[1]*t332 + vb[2]*t363;
    const double t520 = x[36]*t470;
    const double t521 = x[37]*t478;
    const double t522 = t250 + t520 + t521;
    const double t523 = -t522;
    const double t524 = vb[10]*t410;
    const double t525 = vb[11]*t418;
    const double t526 = t58 + t66;
    const double t527 = t417*t65;
    const double t528 = vb[12]*t422;
    const double t529 = vb[13]*t430;
    const double t530 = t81 + t89;
    const double t531 = t429*t88;
    const double t532 = vb[14]*t434;
    const double t533 = vb[15]*t442;
    const double t534 = t104 + t112;
    const double t535 = t111*t441;
    const double t536 = vb[16]*t446;
    const double t537 = vb[17]*t454;
    const double t538 = t127 + t135;
    const double t539 = t134*t453;
    const double t540 = vb[18]*t458;
    const double t541 = vb[19]*t466;
    const double t542 = t150 + t158;
    const double t543 = t157*t465;
    const double t544 = vb[20]*t470;
    const double t545 = vb[21]*t478;
    const double t546 = t173 + t181;
    const double t547 = t180*t477;
    const double t548 = p[64]*vb[3] + p[65]*vb[4] + p[66]*vb[5];
    const double t549 = -t526;
    const double t550 = p[76]*vb[3] + p[77]*vb[4] + p[78]*vb[5];
    const double t551 = -t530;
    const double t552 = p[88]*vb[3] + p[89]*vb[4] + p[90]*vb[5];
    const double t553 = -t534;
    const double t554 = p[100]*vb[3] + p[101]*vb[4] + p[102]*vb[5];
    const double t555 = -t538;
    const double t556 = p[112]*vb[3] + p[113]*vb[4] + p[114]*vb[5];
    const double t557 = -t542;
    const double t558 = p[124]*vb[3] + p[125]*vb[4] + p[126]*vb[5];
    const double t559 = -t546;
    const double t560 = -t231 - t485*t56 - t486*t56;
    const double t561 = -x[26]*t414 - x[26]*t415 - x[27]*t419 - x[27]*t420 - t196;
    const double t562 = -t235 - t492*t79 - t493*t79;
    const double t563 = -x[28]*t426 - x[28]*t427 - x[29]*t431 - x[29]*t432 - t202;
    const double t564 = -t102*t499 - t102*t500 - t239;
    const double t565 = -x[30]*t438 - x[30]*t439 - x[31]*t443 - x[31]*t444 - t208;
    const double t566 = -t125*t506 - t125*t507 - t243;
    const double t567 = -x[32]*t450 - x[32]*t451 - x[33]*t455 - x[33]*t456 - t214;
    const double t568 = -t148*t513 - t148*t514 - t247;
    const double t569 = -x[34]*t462 - x[34]*t463 - x[35]*t467 - x[35]*t468 - t220;
    const double t570 = -t171*t520 - t171*t521 - t251;
    const double t571 = -x[36]*t474 - x[36]*t475 - x[37]*t479 - x[37]*t480 - t226;
    const double t572 = t64*t72;
    const double t573 = 1.5659835120792516*x[26]*t572 + 0.8678717902214386*x[27]*t572 + t376*t65 + t377*t65;
    const double t574 = t87*t95;
    const double t575 = 1.5659835120792516*x[28]*t574 + 0.8678717902214386*x[29]*t574 + t379*t88 + t380*t88;
    const double t576 = t110*t118;
    const double t577 = 1.5659835120792516*x[30]*t576 + 0.8678717902214386*x[31]*t576 + t111*t382 + t111*t383;
    const double t578 = t133*t141;
    const double t579 = 1.5659835120792516*x[32]*t578 + 0.8678717902214386*x[33]*t578 + t134*t385 + t134*t386;
    const double t580 = t156*t164;
    const double t581 = 1.5659835120792516*x[34]*t580 + 0.8678717902214386*x[35]*t580 + t157*t388 + t157*t389;
    const double t582 = t179*t187;
    const double t583 = 1.5659835120792516*x[36]*t582 + 0.8678717902214386*x[37]*t582 + t180*t391 + t180*t392;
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
    y[12] = vb[15];
    y[13] = vb[16];
    y[14] = vb[17];
    y[15] = vb[18];
    y[16] = vb[19];
    y[17] = vb[20];
    y[18] = vb[21];
    y[19] = p[13]*t0 + p[25]*t1 + p[37]*t2 + p[49]*t3 + t12*t13 + t17*t18 + t22*t23 + t7*t8;
    y[20] = p[14]*t0 + p[26]*t1 + p[38]*t2 + p[50]*t3 + t13*t27 + t18*t29 + t23*t31 + t25*t8;
    y[21] = p[15]*t0 + p[27]*t1 + p[39]*t2 + p[51]*t3 + t13*t35 + t18*t37 + t23*t39 + t33*t8;
    y[22] = p[19]*t40 + p[31]*t41 + p[43]*t42 + p[55]*t43 + p[18]*t52 + p[30]*t53 + p[42]*t54 + p[54]*t55 + p[16]*t52 + p[28]*t53 + p[40]*t54 + p[52]*t55 + p[20]*t45 + p[32]*t47 + p[44]*t49 + p[56]*t51 + p[17]*t40 + p[17]*t45 + p[29]*t41 + p[29]*t47 + p[41]*t42 + p[41]*t49 + p[53]*t43 + p[53]*t51 + p[4] + p[64]*t78 + p[76]*t101 + p[88]*t124 + p[100]*t147 + p[112]*t170 + p[124]*t193 + t114*t211 + t137*t217 + t160*t223 + t183*t229 + t198*t233 + t199*t68 + t204*t237 + t205*t91 + t210*t241 + t216*t245 + t222*t249 + t228*t253;
    y[23] = p[19]*t254 + p[31]*t255 + p[43]*t256 + p[55]*t257 + p[18]*t266 + p[30]*t267 + p[42]*t268 + p[54]*t269 + p[16]*t266 + p[28]*t267 + p[40]*t268 + p[52]*t269 + p[20]*t259 + p[32]*t261 + p[44]*t263 + p[56]*t265 + p[17]*t254 + p[17]*t259 + p[29]*t255 + p[29]*t261 + p[41]*t256 + p[41]*t263 + p[53]*t257 + p[53]*t265 + p[5] + p[65]*t78 + p[77]*t101 + p[89]*t124 + p[101]*t147 + p[113]*t170 + p[125]*t193 + p[62]*t270 + p[74]*t271 + p[86]*t272 + p[98]*t273 + p[110]*t274 + p[122]*t275 + t116*t278 + t139*t279 + t162*t280 + t185*t281 + t276*t70 + t277*t93;
    y[24] = p[19]*t282 + p[31]*t283 + p[43]*t284 + p[55]*t285 + p[18]*t294 + p[30]*t295 + p[42]*t296 + p[54]*t297 + p[16]*t294 + p[28]*t295 + p[40]*t296 + p[52]*t297 + p[20]*t287 + p[32]*t289 + p[44]*t291 + p[56]*t293 + p[17]*t282 + p[17]*t287 + p[29]*t283 + p[29]*t289 + p[41]*t284 + p[41]*t291 + p[53]*t285 + p[53]*t293 + p[6] + p[66]*t78 + p[78]*t101 + p[90]*t124 + p[102]*t147 + p[114]*t170 + p[126]*t193 + p[63]*t270 + p[75]*t271 + p[87]*t272 + p[99]*t273 + p[111]*t274 + p[123]*t275 + t117*t278 + t140*t279 + t163*t280 + t186*t281 + t276*t71 + t277*t94;
    y[25] = p[19]*t298 + p[31]*t299 + p[43]*t300 + p[55]*t301 + p[18]*t306 + p[30]*t307 + p[42]*t308 + p[54]*t309 + p[16]*t306 + p[28]*t307 + p[40]*t308 + p[52]*t309 + p[20]*t302 + p[32]*t303 + p[44]*t304 + p[56]*t305 + p[17]*t298 + p[17]*t302 + p[29]*t299 + p[29]*t303 + p[41]*t300 + p[41]*t304 + p[53]*t301 + p[53]*t305 + p[7] + p[65]*t311 + p[77]*t313 + p[89]*t315 + p[101]*t317 + p[113]*t319 + p[125]*t321 + t310*t323 + t312*t325 + t314*t327 + t316*t329 + t318*t331 + t320*t333 + t322*t334 + t324*t335 + t326*t336 + t328*t337 + t330*t338 + t332*t339;
    y[26] = p[19]*t340 + p[31]*t341 + p[43]*t342 + p[55]*t343 + p[18]*t348 + p[30]*t349 + p[42]*t350 + p[54]*t351 + p[16]*t348 + p[28]*t349 + p[40]*t350 + p[52]*t351 + p[20]*t344 + p[32]*t345 + p[44]*t346 + p[56]*t347 + p[17]*t340 + p[17]*t344 + p[29]*t341 + p[29]*t345 + p[41]*t342 + p[41]*t346 + p[53]*t343 + p[53]*t347 + p[8] + p[66]*t311 + p[78]*t313 + p[90]*t315 + p[102]*t317 + p[114]*t319 + p[126]*t321 + t323*t352 + t325*t353 + t327*t354 + t329*t355 + t331*t356 + t333*t357 + t334*t358 + t335*t359 + t336*t360 + t337*t361 + t338*t362 + t339*t363;
    y[27] = p[19]*t364 + p[31]*t365 + p[43]*t366 + p[55]*t367 + p[18]*t372 + p[30]*t373 + p[42]*t374 + p[54]*t375 + p[16]*t372 + p[28]*t373 + p[40]*t374 + p[52]*t375 + p[20]*t368 + p[32]*t369 + p[44]*t370 + p[56]*t371 + p[17]*t364 + p[17]*t368 + p[29]*t365 + p[29]*t369 + p[41]*t366 + p[41]*t370 + p[53]*t367 + p[53]*t371 + p[9] + p[66]*(p[66]*t77 + t352*t67 - t71*t73) + p[78]*(p[78]*t100 + t353*t90 - t94*t96) + p[90]*(p[90]*t123 + t113*t354 - t117*t119) + p[102]*(p[102]*t146 + t136*t355 - t140*t142) + p[114]*(p[114]*t169 + t159*t356 - t163*t165) + p[126]*(p[126]*t192 + t182*t357 - t186*t188) + t352*(p[66]*t67 + t195*t352 + t197*t358) + t353*(p[78]*t90 + t201*t353 + t203*t359) + t354*(p[90]*t113 + t207*t354 + t209*t360) + t355*(p[102]*t136 + t213*t355 + t215*t361) + t356*(p[114]*t159 + t219*t356 + t221*t362) + t357*(p[126]*t182 + t225*t357 + t227*t363) + t358*(-p[66]*t231 + t197*t352 + t232*t358) + t359*(-p[78]*t235 + t203*t353 + t236*t359) + t360*(-p[90]*t239 + t209*t354 + t240*t360) + t361*(-p[102]*t243 + t215*t355 + t244*t361) + t362*(-p[114]*t247 + t221*t356 + t248*t362) + t363*(-p[126]*t251 + t227*t357 + t252*t363);
    y[28] = t378;
    y[29] = t381;
    y[30] = t384;
    y[31] = t387;
    y[32] = t390;
    y[33] = t393;
    y[34] = p[19]*t394 + p[31]*t395 + p[43]*t396 + p[55]*t397 + (1.0/2.0)*p[18]*(t402*t402) + (1.0/2.0)*p[30]*(t403*t403) + (1.0/2.0)*p[42]*(t404*t404) + (1.0/2.0)*p[54]*(t405*t405) + (1.0/2.0)*p[16]*(t406*t406) + (1.0/2.0)*p[28]*(t407*t407) + (1.0/2.0)*p[40]*(t408*t408) + (1.0/2.0)*p[52]*(t409*t409) + p[20]*t398 + p[32]*t399 + p[44]*t400 + p[56]*t401 + p[17]*t394 + p[17]*t398 + p[29]*t395 + p[29]*t399 + p[41]*t396 + p[41]*t400 + p[53]*t397 + p[53]*t401 + (1.0/2.0)*vb[10]*(vb[10]*t65 - t410*t412 + t410*t417 + t413*t416) + (1.0/2.0)*vb[11]*(vb[11]*t65 - t412*t418 + t413*t421 + t417*t418) + (1.0/2.0)*vb[12]*(vb[12]*t88 - t422*t424 + t422*t429 + t425*t428) + (1.0/2.0)*vb[13]*(vb[13]*t88 - t424*t430 + t425*t433 + t429*t430) + (1.0/2.0)*vb[14]*(vb[14]*t111 - t434*t436 + t434*t441 + t437*t440) + (1.0/2.0)*vb[15]*(vb[15]*t111 - t436*t442 + t437*t445 + t441*t442) + (1.0/2.0)*vb[16]*(vb[16]*t134 - t446*t448 + t446*t453 + t449*t452) + (1.0/2.0)*vb[17]*(vb[17]*t134 - t448*t454 + t449*t457 + t453*t454) + (1.0/2.0)*vb[18]*(vb[18]*t157 - t458*t460 + t458*t465 + t461*t464) + (1.0/2.0)*vb[19]*(vb[19]*t157 - t460*t466 + t461*t469 + t465*t466) + (1.0/2.0)*vb[20]*(vb[20]*t180 - t470*t472 + t470*t477 + t473*t476) + (1.0/2.0)*vb[21]*(vb[21]*t180 - t472*t478 + t473*t481 + t477*t478) + (1.0/2.0)*vb[0]*(p[4]*vb[0] + p[5]*vb[1] + p[6]*vb[2] + p[2]*vb[5] - p[3]*vb[4]) + (1.0/2.0)*vb[1]*(p[5]*vb[0] + p[7]*vb[1] + p[8]*vb[2] - p[1]*vb[5] + p[3]*vb[3]) + (1.0/2.0)*vb[2]*(p[6]*vb[0] + p[8]*vb[1] + p[9]*vb[2] + p[1]*vb[4] - p[2]*vb[3]) - t13*t407 - t18*t408 - t23*t409 + t378 + t381 + t384 + t387 + t390 + t393 - t406*t8 + (1.0/2.0)*t411*(t411*(t195 + t573) + t413*t67 + t484*t561 + t487*t548 - t524*t56 - t525*t56 - t527*t56) + (1.0/2.0)*t413*(vb[10]*t416 + vb[11]*t421 + t411*t67 + t413*(t573 + t77) + t417*t526 + t482*t488 + t484*t560) + (1.0/2.0)*t417*(-t412*t65 + t413*t526 + t524 + t525 + t527) + (1.0/2.0)*t423*(t423*(t201 + t575) + t425*t90 + t491*t563 + t494*t550 - t528*t79 - t529*t79 - t531*t79) + (1.0/2.0)*t425*(vb[12]*t428 + vb[13]*t433 + t423*t90 + t425*(t100 + t575) + t429*t530 + t489*t495 + t491*t562) + (1.0/2.0)*t429*(-t424*t88 + t425*t530 + t528 + t529 + t531) + (1.0/2.0)*t435*(-t102*t532 - t102*t533 - t102*t535 + t113*t437 + t435*(t207 + t577) + t498*t565 + t501*t552) + (1.0/2.0)*t437*(vb[14]*t440 + vb[15]*t445 + t113*t435 + t437*(t123 + t577) + t441*t534 + t496*t502 + t498*t564) + (1.0/2.0)*t441*(-t111*t436 + t437*t534 + t532 + t533 + t535) + (1.0/2.0)*t447*(-t125*t536 - t125*t537 - t125*t539 + t136*t449 + t447*(t213 + t579) + t505*t567 + t508*t554) + (1.0/2.0)*t449*(vb[16]*t452 + vb[17]*t457 + t136*t447 + t449*(t146 + t579) + t453*t538 + t503*t509 + t505*t566) + (1.0/2.0)*t453*(-t134*t448 + t449*t538 + t536 + t537 + t539) + (1.0/2.0)*t459*(-t148*t540 - t148*t541 - t148*t543 + t159*t461 + t459*(t219 + t581) + t512*t569 + t515*t556) + (1.0/2.0)*t461*(vb[18]*t464 + vb[19]*t469 + t159*t459 + t461*(t169 + t581) + t465*t542 + t510*t516 + t512*t568) + (1.0/2.0)*t465*(-t157*t460 + t461*t542 + t540 + t541 + t543) + (1.0/2.0)*t471*(-t171*t544 - t171*t545 - t171*t547 + t182*t473 + t471*(t225 + t583) + t519*t571 + t522*t558) + (1.0/2.0)*t473*(vb[20]*t476 + vb[21]*t481 + t182*t471 + t473*(t192 + t583) + t477*t546 + t517*t523 + t519*t570) + (1.0/2.0)*t477*(-t180*t472 + t473*t546 + t544 + t545 + t547) + (1.0/2.0)*t482*(t413*t488 + t483 + t484*t56*t65) + (1.0/2.0)*t484*(t232*t484 + t411*t561 + t413*t560 + t483*t56 + t548*t549) + (1.0/2.0)*t489*(t425*t495 + t490 + t491*t79*t88) + (1.0/2.0)*t491*(t236*t491 + t423*t563 + t425*t562 + t490*t79 + t550*t551) + (1.0/2.0)*t496*(t102*t111*t498 + t437*t502 + t497) + (1.0/2.0)*t498*(t102*t497 + t240*t498 + t435*t565 + t437*t564 + t552*t553) + (1.0/2.0)*t503*(t125*t134*t505 + t449*t509 + t504) + (1.0/2.0)*t505*(t125*t504 + t244*t505 + t447*t567 + t449*t566 + t554*t555) + (1.0/2.0)*t510*(t148*t157*t512 + t461*t516 + t511) + (1.0/2.0)*t512*(t148*t511 + t248*t512 + t459*t569 + t461*t568 + t556*t557) + (1.0/2.0)*t517*(t171*t180*t519 + t473*t523 + t518) + (1.0/2.0)*t519*(t171*t518 + t252*t519 + t471*t571 + t473*t570 + t558*t559) + (1.0/2.0)*t548*(t411*t487 + t484*t549 + t548*t65) + (1.0/2.0)*t550*(t423*t494 + t491*t551 + t550*t88) + (1.0/2.0)*t552*(t111*t552 + t435*t501 + t498*t553) + (1.0/2.0)*t554*(t134*t554 + t447*t508 + t505*t555) + (1.0/2.0)*t556*(t157*t556 + t459*t515 + t512*t557) + (1.0/2.0)*t558*(t180*t558 + t471*t522 + t519*t559) + (1.0/2.0)*vb[3]*(-p[2]*vb[2] + p[3]*vb[1] + p[0]*vb[3]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] - p[3]*vb[0] + p[0]*vb[4]) + (1.0/2.0)*vb[5]*(-p[1]*vb[1] + p[2]*vb[0] + p[0]*vb[5]);
    return 0;
}
