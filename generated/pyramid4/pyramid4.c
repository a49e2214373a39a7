/* pyramid4.c -- equations of motion of the flexible spacecraft model "pyramid4" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/pyramid4.toml"
 * sha256:      "db94f84635a42a4916b64e02f0b9049c0be7e7609154bd14204fb611c350a1a0"
 * description: "Rigid hub + 4 single-gimbal CMGs in a 54.74 deg pyramid (Ford 1997, Table 1 / Table 2; SDA example, Sec. 5.4.1)"
 *
 * Stage 1 computes the structural nonzeros of Phi and b = pbar - p0 from (x, p) into work,
 * stage 2 solves Phi vbar = b in place (LDL^T, D's blocks first, then the Schur complement),
 * stage 3 evaluates the function's expressions of (x, u, p, vbar).  See pyramid4.h.
 */
#include <math.h>

#include "pyramid4.h"

/* work layout: [0, PYRAMID4_NSLOT_) packed Phi -> its factors; then vbar (PYRAMID4_NV) */
#define PYRAMID4_NSLOT_ 36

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

static int pyramid4_finite_(const double *restrict a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(a[i])) return 0;
    return 1;
}

/* stage 1: L = the structural nonzeros of Phi(x, p) (packed, elimination order), v = pbar - p0 */
static void pyramid4_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L, double *restrict v)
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
    const double a120 = p[16]*p[21];
    const double a121 = p[28]*p[33];
    const double a122 = p[40]*p[45];
    const double a123 = p[52]*p[57];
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
    v[0] = -a120*a40 - a121*a42 - a122*a44 - a123*a46 + x[0];
    v[1] = -a120*a60 - a121*a62 - a122*a64 - a123*a66 + x[1];
    v[2] = -a120*a80 - a121*a82 - a122*a84 - a123*a86 + x[2];
    v[3] = x[3];
    v[4] = x[4];
    v[5] = x[5];
    v[6] = x[6];
    v[7] = x[7];
    v[8] = x[8];
    v[9] = x[9];
}

/* stage 2: Phi vbar = v in place; L is overwritten by the factors.  0 ok, 2 not PD */
static int pyramid4_solve_(double *restrict L, double *restrict v)
{
    double d, r;
    double t[4];
    /* factorization Phi = L diag(d) L^T: L (unit lower) overwrites the off-diagonal slots, */
    /* 1/d the diagonal ones.  Pivots 0..3 factor D's blocks and leave the Schur */
    /* complement S = R - C D^-1 C^T in the R slots; pivots 4..9 factor S. */
    /* --- D: device and modal velocities --- */
    /* pivot 0: delta_dot_1 (3 coupled) */
    d = L[0];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[0] = r;
    t[0] = L[1]; L[1] = t[0] * r;
    t[1] = L[2]; L[2] = t[1] * r;
    t[2] = L[3]; L[3] = t[2] * r;
    L[16] -= L[1] * t[0];
    L[17] -= L[2] * t[0];
    L[18] -= L[3] * t[0];
    L[21] -= L[2] * t[1];
    L[22] -= L[3] * t[1];
    L[26] -= L[3] * t[2];
    /* pivot 1: delta_dot_2 (3 coupled) */
    d = L[4];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[4] = r;
    t[0] = L[5]; L[5] = t[0] * r;
    t[1] = L[6]; L[6] = t[1] * r;
    t[2] = L[7]; L[7] = t[2] * r;
    L[16] -= L[5] * t[0];
    L[17] -= L[6] * t[0];
    L[18] -= L[7] * t[0];
    L[21] -= L[6] * t[1];
    L[22] -= L[7] * t[1];
    L[26] -= L[7] * t[2];
    /* pivot 2: delta_dot_3 (3 coupled) */
    d = L[8];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[8] = r;
    t[0] = L[9]; L[9] = t[0] * r;
    t[1] = L[10]; L[10] = t[1] * r;
    t[2] = L[11]; L[11] = t[2] * r;
    L[16] -= L[9] * t[0];
    L[17] -= L[10] * t[0];
    L[18] -= L[11] * t[0];
    L[21] -= L[10] * t[1];
    L[22] -= L[11] * t[1];
    L[26] -= L[11] * t[2];
    /* pivot 3: delta_dot_4 (3 coupled) */
    d = L[12];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[12] = r;
    t[0] = L[13]; L[13] = t[0] * r;
    t[1] = L[14]; L[14] = t[1] * r;
    t[2] = L[15]; L[15] = t[2] * r;
    L[16] -= L[13] * t[0];
    L[17] -= L[14] * t[0];
    L[18] -= L[15] * t[0];
    L[21] -= L[14] * t[1];
    L[22] -= L[15] * t[1];
    L[26] -= L[15] * t[2];
    /* --- S = R - C D^-1 C^T: omega, v --- */
    /* pivot 4: omega_x (4 coupled) */
    d = L[16];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[16] = r;
    t[0] = L[17]; L[17] = t[0] * r;
    t[1] = L[18]; L[18] = t[1] * r;
    t[2] = L[19]; L[19] = t[2] * r;
    t[3] = L[20]; L[20] = t[3] * r;
    L[21] -= L[17] * t[0];
    L[22] -= L[18] * t[0];
    L[24] -= L[19] * t[0];
    L[25] -= L[20] * t[0];
    L[26] -= L[18] * t[1];
    L[28] -= L[19] * t[1];
    L[29] -= L[20] * t[1];
    L[33] -= L[19] * t[2];
    L[34] -= L[20] * t[2];
    L[35] -= L[20] * t[3];
    /* pivot 5: omega_y (4 coupled) */
    d = L[21];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[21] = r;
    t[0] = L[22]; L[22] = t[0] * r;
    t[1] = L[23]; L[23] = t[1] * r;
    t[2] = L[24]; L[24] = t[2] * r;
    t[3] = L[25]; L[25] = t[3] * r;
    L[26] -= L[22] * t[0];
    L[27] -= L[23] * t[0];
    L[28] -= L[24] * t[0];
    L[29] -= L[25] * t[0];
    L[30] -= L[23] * t[1];
    L[31] -= L[24] * t[1];
    L[32] -= L[25] * t[1];
    L[33] -= L[24] * t[2];
    L[34] -= L[25] * t[2];
    L[35] -= L[25] * t[3];
    /* pivot 6: omega_z (3 coupled) */
    d = L[26];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[26] = r;
    t[0] = L[27]; L[27] = t[0] * r;
    t[1] = L[28]; L[28] = t[1] * r;
    t[2] = L[29]; L[29] = t[2] * r;
    L[30] -= L[27] * t[0];
    L[31] -= L[28] * t[0];
    L[32] -= L[29] * t[0];
    L[33] -= L[28] * t[1];
    L[34] -= L[29] * t[1];
    L[35] -= L[29] * t[2];
    /* pivot 7: v_x (2 coupled) */
    d = L[30];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[30] = r;
    t[0] = L[31]; L[31] = t[0] * r;
    t[1] = L[32]; L[32] = t[1] * r;
    L[33] -= L[31] * t[0];
    L[34] -= L[32] * t[0];
    L[35] -= L[32] * t[1];
    /* pivot 8: v_y (1 coupled) */
    d = L[33];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[33] = r;
    t[0] = L[34]; L[34] = t[0] * r;
    L[35] -= L[34] * t[0];
    /* pivot 9: v_z (0 coupled) */
    d = L[35];
    if (!(d > 0.0) || !isfinite(d)) return 2;
    r = 1.0 / d;
    L[35] = r;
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
    v[1] -= L[17] * v[0];
    v[2] -= L[18] * v[0];
    v[4] -= L[19] * v[0];
    v[5] -= L[20] * v[0];
    v[0] *= L[16];
    v[2] -= L[22] * v[1];
    v[3] -= L[23] * v[1];
    v[4] -= L[24] * v[1];
    v[5] -= L[25] * v[1];
    v[1] *= L[21];
    v[3] -= L[27] * v[2];
    v[4] -= L[28] * v[2];
    v[5] -= L[29] * v[2];
    v[2] *= L[26];
    v[4] -= L[31] * v[3];
    v[5] -= L[32] * v[3];
    v[3] *= L[30];
    v[5] -= L[34] * v[4];
    v[4] *= L[33];
    v[5] *= L[35];
    /* back substitution L^T vbar = z */
    v[4] -= L[34] * v[5];
    v[3] -= L[31] * v[4];
    v[3] -= L[32] * v[5];
    v[2] -= L[27] * v[3];
    v[2] -= L[28] * v[4];
    v[2] -= L[29] * v[5];
    v[1] -= L[22] * v[2];
    v[1] -= L[23] * v[3];
    v[1] -= L[24] * v[4];
    v[1] -= L[25] * v[5];
    v[0] -= L[17] * v[1];
    v[0] -= L[18] * v[2];
    v[0] -= L[19] * v[4];
    v[0] -= L[20] * v[5];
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

/* stages 1 and 2: vbar = work + PYRAMID4_NSLOT_ */
static int pyramid4_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    pyramid4_phi_blocks_(x, p, work, work + PYRAMID4_NSLOT_);
    return pyramid4_solve_(work, work + PYRAMID4_NSLOT_);
}

int pyramid4_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    const double *vb = work + PYRAMID4_NSLOT_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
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
    const double t44 = (1.0/2.0)*vb[0];
    const double t45 = (1.0/2.0)*x[16];
    const double t46 = (1.0/2.0)*x[17];
    const double t47 = (1.0/2.0)*vb[1];
    const double t48 = (1.0/2.0)*vb[2];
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
    xdot[14] = -vb[1]*t45 - vb[2]*t46 - x[15]*t44;
    xdot[15] = -vb[1]*t46 + vb[2]*t45 + x[14]*t44;
    xdot[16] = x[14]*t47 - x[15]*t48 + x[17]*t44;
    xdot[17] = x[14]*t48 + x[15]*t47 - x[16]*t44;
    return 0;
}

int pyramid4_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    pyramid4_phi_blocks_(x, p, work, work + PYRAMID4_NSLOT_);
    for (i = 0; i < PYRAMID4_NV * PYRAMID4_NV; ++i) Phi[i] = 0.0;
    Phi[66] = work[0];
    Phi[6] = work[1];
    Phi[60] = work[1];
    Phi[16] = work[2];
    Phi[61] = work[2];
    Phi[26] = work[3];
    Phi[62] = work[3];
    Phi[77] = work[4];
    Phi[7] = work[5];
    Phi[70] = work[5];
    Phi[17] = work[6];
    Phi[71] = work[6];
    Phi[27] = work[7];
    Phi[72] = work[7];
    Phi[88] = work[8];
    Phi[8] = work[9];
    Phi[80] = work[9];
    Phi[18] = work[10];
    Phi[81] = work[10];
    Phi[28] = work[11];
    Phi[82] = work[11];
    Phi[99] = work[12];
    Phi[9] = work[13];
    Phi[90] = work[13];
    Phi[19] = work[14];
    Phi[91] = work[14];
    Phi[29] = work[15];
    Phi[92] = work[15];
    Phi[0] = work[16];
    Phi[10] = work[17];
    Phi[1] = work[17];
    Phi[20] = work[18];
    Phi[2] = work[18];
    Phi[40] = work[19];
    Phi[4] = work[19];
    Phi[50] = work[20];
    Phi[5] = work[20];
    Phi[11] = work[21];
    Phi[21] = work[22];
    Phi[12] = work[22];
    Phi[31] = work[23];
    Phi[13] = work[23];
    Phi[51] = work[25];
    Phi[15] = work[25];
    Phi[22] = work[26];
    Phi[32] = work[27];
    Phi[23] = work[27];
    Phi[42] = work[28];
    Phi[24] = work[28];
    Phi[33] = work[30];
    Phi[44] = work[33];
    Phi[55] = work[35];
    return 0;
}

int pyramid4_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    int i;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    for (i = 0; i < PYRAMID4_NV; ++i) vbar[i] = work[PYRAMID4_NSLOT_ + i];
    return 0;
}

int pyramid4_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + PYRAMID4_NSLOT_;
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
    const double *vb = work + PYRAMID4_NSLOT_;
    if (!pyramid4_finite_(x, PYRAMID4_NX) || !pyramid4_finite_(u, PYRAMID4_NU) || !pyramid4_finite_(p, PYRAMID4_NP)) return 1;
    if (pyramid4_vbar_(x, p, work)) return 2;
    P[0] = vb[6]*u[6] + vb[7]*u[7] + vb[8]*u[8] + vb[9]*u[9] + u[3]*vb[3] + u[4]*vb[4] + u[5]*vb[5] + u[0]*vb[0] + u[1]*vb[1] + u[2]*vb[2];
    return 0;
}

int pyramid4_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + PYRAMID4_NSLOT_;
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
