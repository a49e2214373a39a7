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

/* sin x and cos x of one argument with one reduction, in place of libm's sin/cos (the model's
 * states are angles: a third of an RK4 stage of a 4-gimbal model was libm's sincos).
 * For |x| <= 2^20: k = nearest integer to x 2/pi, y + lo = x - k pi/2 by Cody-Waite
 * with pi/2 = P1 + P2 + P3 + P4 (P1, P2, P3 of 33 significant bits, so that k P1, k P2 and k P3
 * are exact for |k| < 2^20; x - k P1 is exact by Sterbenz; the rounding errors of the two
 * differences and k P4 are kept in lo), then the kernels on |y| <= pi/4 (z = y^2, first-order in lo)
 *     sin(y + lo) = y - (y z (-S(z)) + (lo z/2 - lo)),   cos(y + lo) = 1 - z/2 + z^2 C(z) - y lo
 * (1 - z/2 with its rounding error added back), S of 7 and C of 6 coefficients fitted by
 * scripts/sincos_coeffs.py (which prints these constants; relative truncation error on
 * |y| <= pi/4 below 7e-18), and the quadrant k mod 4.  Error against the correctly rounded
 * values below 1 ulp, also at the hard cases of the reduction (x near multiples of pi/2 from the
 * continued fraction of pi/2; tests/test_own_sincos.py measures it); sin(-0) = -0 (the sine's
 * correction is subtracted: it is +0 at x = +-0).  |x| > 2^20, infinite or NaN: libm's sin and
 * cos.  No contraction assumed or needed: gcc in C99 mode (-std=c99) does not contract, so the
 * builds give the same bits with and without -march=native; a compiler that contracts by
 * default (clang with FMA) gives other last bits, within the same error bound. */
static inline
#if defined(__GNUC__)
__attribute__((always_inline))     /* one copy per angle: the pointers become registers */
#endif
void pyramid4_sincos_(double x, double *restrict sn, double *restrict cs)
{
    const double ax = fabs(x);
    if (!(ax <= 0x1p20)) {
        *sn = sin(x);
        *cs = cos(x);
        return;
    }
    {
        const double kd = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52;   /* nearest integer to x 2/pi */
        const unsigned q = (unsigned)(int)kd;
        const double r1 = x - kd * 0x1.921fb54400000p+0;                          /* exact */
        const double p2 = kd * 0x1.0b4611a600000p-34;                             /* exact */
        const double t = r1 - p2;
        const double e = (r1 - t) - p2;                                           /* t's rounding error */
        const double p3 = kd * 0x1.3198a2e000000p-69;                             /* exact */
        const double y = t - p3;                          /* e is added to the tail, off the kernels' path */
        const double lo = ((t - y) - p3) + (e - kd * 0x1.b839a252049c1p-104);
        const double z = y * y;
        const double z2 = z * z;
        const double z4 = z2 * z2;
        /* -S(z) and C(z) Estrin-wise (shorter dependency chains than Horner's: the rhs waits for these) */
        const double ns = (0x1.5555555555555p-3 + z * -0x1.1111111111110p-7)
                          + z2 * (0x1.a01a01a019937p-13 + z * -0x1.71de3a54607a5p-19)
                          + z4 * ((0x1.ae64541295cdfp-26 + z * -0x1.61217ee5cca1bp-33) + z2 * 0x1.ab17bdcbd3414p-41);
        const double pc = (0x1.5555555555555p-5 + z * -0x1.6c16c16c16967p-10)
                          + z2 * (0x1.a01a019f4e9b4p-16 + z * -0x1.27e4fa17bf139p-22)
                          + z4 * (0x1.1eeb68cd22f56p-29 + z * -0x1.907d8f29fe831p-37);
        const double hz = 0.5 * z;
        const double s = y - ((y * z) * ns + (hz * lo - lo));      /* the bracket is +0 at x = +-0 */
        const double wc = 1.0 - hz;
        const double c = wc + (((1.0 - wc) - hz) + (z2 * pc - y * lo));
        const double a = (q & 1u) ? c : s;
        const double b = (q & 1u) ? s : c;
        *sn = (q & 2u) ? -a : a;
        *cs = ((q + 1u) & 2u) ? -b : b;
    }
}

/* four sincos at once (the state angles of one program, padded with 0; derive/emit/c.py
 * own_trig): the same operations as pyramid4_sincos_ lane by lane, so the same bits, written
 * as loops over four lanes with selects that gcc -O2 turns into vector chains (-march=native:
 * AVX2) instead of four scalar chains.  If any lane is outside |x| <= 2^20 (or NaN), each lane
 * goes through pyramid4_sincos_.  Not inlined: a call of its own was faster in the RK4 loop
 * than inlined copies (README, Basilisk section, Session 9 branch step). */
static
#if defined(__GNUC__)
__attribute__((noinline, unused))  /* unused: a model without two state angles has no call */
#endif
void pyramid4_sincos4_(const double *restrict x, double *restrict sn, double *restrict cs)
{
    double y[4], lo[4], s[4], c[4];
    unsigned q[4];
    int i, out = 0;
    for (i = 0; i < 4; ++i)
        out |= !(fabs(x[i]) <= 0x1p20);
    if (out) {
        for (i = 0; i < 4; ++i)
            pyramid4_sincos_(x[i], &sn[i], &cs[i]);
        return;
    }
    for (i = 0; i < 4; ++i) {
        const double kd = (x[i] * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52;
        const double r1 = x[i] - kd * 0x1.921fb54400000p+0;
        const double p2 = kd * 0x1.0b4611a600000p-34;
        const double t = r1 - p2;
        const double e = (r1 - t) - p2;
        const double p3 = kd * 0x1.3198a2e000000p-69;
        q[i] = (unsigned)(int)kd;
        y[i] = t - p3;
        lo[i] = ((t - y[i]) - p3) + (e - kd * 0x1.b839a252049c1p-104);
    }
    for (i = 0; i < 4; ++i) {
        const double z = y[i] * y[i];
        const double z2 = z * z;
        const double z4 = z2 * z2;
        const double ns = (0x1.5555555555555p-3 + z * -0x1.1111111111110p-7)
                          + z2 * (0x1.a01a01a019937p-13 + z * -0x1.71de3a54607a5p-19)
                          + z4 * ((0x1.ae64541295cdfp-26 + z * -0x1.61217ee5cca1bp-33) + z2 * 0x1.ab17bdcbd3414p-41);
        const double pc = (0x1.5555555555555p-5 + z * -0x1.6c16c16c16967p-10)
                          + z2 * (0x1.a01a019f4e9b4p-16 + z * -0x1.27e4fa17bf139p-22)
                          + z4 * (0x1.1eeb68cd22f56p-29 + z * -0x1.907d8f29fe831p-37);
        const double hz = 0.5 * z;
        const double wc = 1.0 - hz;
        s[i] = y[i] - ((y[i] * z) * ns + (hz * lo[i] - lo[i]));
        c[i] = wc + (((1.0 - wc) - hz) + (z2 * pc - y[i] * lo[i]));
    }
    for (i = 0; i < 4; ++i) {
        const double a = (q[i] & 1u) ? c[i] : s[i];
        const double b = (q[i] & 1u) ? s[i] : c[i];
        sn[i] = (q[i] & 2u) ? -a : a;
        cs[i] = ((q[i] + 1u) & 2u) ? -b : b;
    }
}
/* work layout: prepared parameters pd (PYRAMID4_NPD) or packed Phi (PYRAMID4_NSLOT_), then vbar (PYRAMID4_NV) */
#define PYRAMID4_NSLOT_ 31
#define PYRAMID4_NWORK0_ (PYRAMID4_NPD > PYRAMID4_NSLOT_ ? PYRAMID4_NPD : PYRAMID4_NSLOT_)
/* pd layout: read by both prepared functions [0, PYRAMID4_PD_RHS_), only by rhs_prepared
 * [PYRAMID4_PD_RHS_, PYRAMID4_PD_NONE_), by neither [PYRAMID4_PD_NONE_, PYRAMID4_PD_VEL_), only by
 * velocities_prepared [PYRAMID4_PD_VEL_, PYRAMID4_NPD) */
#define PYRAMID4_PD_RHS_ 103
#define PYRAMID4_PD_NONE_ 143
#define PYRAMID4_PD_VEL_ 143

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

/* the spacecraft file's numbers, one assignment each: not a loop over a constant array, which
 * GCC 12.2 with -march=native on AVX-512 Intel hosts vectorised wrong (the constant {1, 1, 0, 0}
 * stored as four 1.0; README "Runtime and control laws") */
void pyramid4_default_params(double *restrict p)
{
    p[0] = 100.0;     /* m */
    p[1] = 0.0;     /* c_x */
    p[2] = 0.0;     /* c_y */
    p[3] = 0.0;     /* c_z */
    p[4] = 86.215;     /* I_xx */
    p[5] = 0.0;     /* I_xy */
    p[6] = 0.0;     /* I_xz */
    p[7] = 85.07;     /* I_yy */
    p[8] = 0.0;     /* I_yz */
    p[9] = 113.565;     /* I_zz */
    p[10] = 0.0;     /* a_s0_1_x */
    p[11] = 1.0;     /* a_s0_1_y */
    p[12] = 0.0;     /* a_s0_1_z */
    p[13] = 0.8165408118857462;     /* a_g_1_x */
    p[14] = 0.0;     /* a_g_1_y */
    p[15] = 0.5772877120855479;     /* a_g_1_z */
    p[16] = 0.05;     /* I_sw_1 */
    p[17] = 0.03;     /* I_tw_1 */
    p[18] = 0.0;     /* I_sg_1 */
    p[19] = 0.0;     /* I_gg_1 */
    p[20] = 0.01;     /* I_tg_1 */
    p[21] = 36.0;     /* omega_swr_1 */
    p[22] = -1.0;     /* a_s0_2_x */
    p[23] = 0.0;     /* a_s0_2_y */
    p[24] = 0.0;     /* a_s0_2_z */
    p[25] = 0.0;     /* a_g_2_x */
    p[26] = 0.8165408118857462;     /* a_g_2_y */
    p[27] = 0.5772877120855479;     /* a_g_2_z */
    p[28] = 0.05;     /* I_sw_2 */
    p[29] = 0.03;     /* I_tw_2 */
    p[30] = 0.0;     /* I_sg_2 */
    p[31] = 0.0;     /* I_gg_2 */
    p[32] = 0.01;     /* I_tg_2 */
    p[33] = 36.0;     /* omega_swr_2 */
    p[34] = 0.0;     /* a_s0_3_x */
    p[35] = -1.0;     /* a_s0_3_y */
    p[36] = 0.0;     /* a_s0_3_z */
    p[37] = -0.8165408118857462;     /* a_g_3_x */
    p[38] = 0.0;     /* a_g_3_y */
    p[39] = 0.5772877120855479;     /* a_g_3_z */
    p[40] = 0.05;     /* I_sw_3 */
    p[41] = 0.03;     /* I_tw_3 */
    p[42] = 0.0;     /* I_sg_3 */
    p[43] = 0.0;     /* I_gg_3 */
    p[44] = 0.01;     /* I_tg_3 */
    p[45] = 36.0;     /* omega_swr_3 */
    p[46] = 1.0;     /* a_s0_4_x */
    p[47] = 0.0;     /* a_s0_4_y */
    p[48] = 0.0;     /* a_s0_4_z */
    p[49] = 0.0;     /* a_g_4_x */
    p[50] = -0.8165408118857462;     /* a_g_4_y */
    p[51] = 0.5772877120855479;     /* a_g_4_z */
    p[52] = 0.05;     /* I_sw_4 */
    p[53] = 0.03;     /* I_tw_4 */
    p[54] = 0.0;     /* I_sg_4 */
    p[55] = 0.0;     /* I_gg_4 */
    p[56] = 0.01;     /* I_tg_4 */
    p[57] = 36.0;     /* omega_swr_4 */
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

/* part 1 of 2 of pyramid4_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int pyramid4_prepare_0_(const double *restrict p, double *restrict pd, double *restrict wk)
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
    pd[103] = p[10];
    pd[105] = p[22];
    pd[107] = p[34];
    pd[109] = p[46];
    pd[111] = p[11];
    pd[113] = p[23];
    pd[115] = p[35];
    pd[117] = p[47];
    pd[119] = p[12];
    pd[121] = p[24];
    pd[123] = p[36];
    pd[125] = p[48];
    pd[127] = p[21];
    pd[128] = p[18];
    pd[129] = p[16];
    pd[131] = p[33];
    pd[132] = p[30];
    pd[133] = p[28];
    pd[135] = p[45];
    pd[136] = p[42];
    pd[137] = p[40];
    pd[139] = p[57];
    pd[140] = p[54];
    pd[141] = p[52];
    const double a7 = p[16]*p[21];
    pd[54] = a7*p[10];
    pd[68] = a7*p[11];
    pd[82] = a7*p[12];
    const double a8 = p[28]*p[33];
    pd[56] = a8*p[22];
    pd[70] = a8*p[23];
    pd[84] = a8*p[24];
    const double a9 = p[40]*p[45];
    pd[58] = a9*p[34];
    pd[72] = a9*p[35];
    pd[86] = a9*p[36];
    const double a10 = p[52]*p[57];
    pd[60] = a10*p[46];
    pd[74] = a10*p[47];
    pd[88] = a10*p[48];
    const double a11 = p[13]*p[12] - p[15]*p[10];
    pd[69] = a7*a11;
    pd[112] = a11;
    const double a12 = p[37]*p[36] - p[39]*p[34];
    pd[73] = a9*a12;
    pd[116] = a12;
    const double a13 = 1.0/a6;
    pd[96] = a13;
    const double a14 = a13*p[2];
    wk[0] = a14;
    pd[67] = a14;
    const double a15 = 1.0/a5;
    pd[97] = a15;
    const double a16 = a15*p[1];
    wk[1] = a16;
    pd[95] = a16;
    const double a17 = 1.0/a4;
    pd[98] = a17;
    const double a18 = a17*p[3];
    wk[2] = a18;
    pd[80] = a18;
    const double a19 = 1.0/a3;
    pd[99] = a19;
    const double a20 = 1.0/a2;
    pd[100] = a20;
    const double a21 = 1.0/a1;
    pd[101] = a21;
    const double a22 = 1.0/a0;
    pd[102] = a22;
    const double a23 = p[20] + p[17];
    wk[3] = a23;
    pd[130] = a23;
    const double a24 = p[32] + p[29];
    wk[4] = a24;
    pd[134] = a24;
    const double a25 = p[44] + p[41];
    wk[5] = a25;
    pd[138] = a25;
    const double a26 = p[56] + p[53];
    wk[6] = a26;
    pd[142] = a26;
    const double a27 = p[31]*p[25] + p[29]*p[25];
    wk[7] = a27;
    const double a28 = a21*a27;
    wk[8] = a28;
    pd[63] = a28;
    const double a29 = -p[3];
    wk[9] = a29;
    const double a30 = a29*a15;
    wk[10] = a30;
    pd[66] = a30;
    const double a31 = -p[1];
    wk[11] = a31;
    const double a32 = a31*a13;
    wk[12] = a32;
    pd[81] = a32;
    const double a33 = p[13]*p[11];
    const double a34 = p[14]*p[10] - a33;
    pd[83] = a7*a34;
    pd[120] = a34;
    const double a35 = p[37]*p[35];
    wk[13] = a35;
    const double a36 = p[38]*p[34] - a35;
    pd[87] = a9*a36;
    pd[124] = a36;
    const double a37 = -p[2];
    wk[14] = a37;
    const double a38 = a37*a17;
    wk[15] = a38;
    pd[94] = a38;
    const double a39 = p[15]*p[11];
    const double a40 = p[14]*p[12];
    const double a41 = a39 - a40;
    pd[55] = a7*a41;
    pd[104] = a41;
    const double a42 = p[27]*p[23];
    const double a43 = p[26]*p[24];
    const double a44 = a42 - a43;
    pd[57] = a8*a44;
    pd[106] = a44;
    const double a45 = p[39]*p[35];
    wk[16] = a45;
    const double a46 = p[38]*p[36];
    wk[17] = a46;
    const double a47 = a45 - a46;
    pd[59] = a9*a47;
    pd[108] = a47;
    const double a48 = p[51]*p[47];
    const double a49 = p[50]*p[48];
    const double a50 = a48 - a49;
    pd[61] = a10*a50;
    pd[110] = a50;
    const double a51 = p[19]*p[13];
    wk[18] = a51;
    const double a52 = a51 + p[17]*p[13];
    wk[19] = a52;
    const double a53 = a52*a22;
    wk[20] = a53;
    pd[62] = a53;
    const double a54 = p[41]*p[37];
    wk[21] = a54;
    const double a55 = a54 + p[43]*p[37];
    wk[22] = a55;
    const double a56 = a55*a20;
    wk[23] = a56;
    pd[64] = a56;
    const double a57 = p[53]*p[49];
    wk[24] = a57;
    const double a58 = a57 + p[55]*p[49];
    wk[25] = a58;
    const double a59 = a58*a19;
    wk[26] = a59;
    pd[65] = a59;
    const double a60 = p[25]*p[24];
    const double a61 = p[27]*p[22];
    const double a62 = a60 - a61;
    pd[71] = a8*a62;
    pd[114] = a62;
    const double a63 = p[49]*p[48];
    const double a64 = p[51]*p[46];
    const double a65 = a63 - a64;
    pd[75] = a10*a65;
    pd[118] = a65;
    const double a66 = p[43]*p[38];
    wk[27] = a66;
    const double a67 = a66 + p[41]*p[38];
    wk[28] = a67;
    const double a68 = a67*a20;
    wk[29] = a68;
    pd[78] = a68;
    const double a69 = p[26]*p[22];
    const double a70 = p[25]*p[23];
    const double a71 = a69 - a70;
    pd[85] = a8*a71;
    pd[122] = a71;
    const double a72 = p[50]*p[46];
    const double a73 = p[49]*p[47];
    const double a74 = a72 - a73;
    pd[89] = a10*a74;
    pd[126] = a74;
    const double a75 = p[17]*p[15];
    wk[30] = a75;
    const double a76 = a75 + p[19]*p[15];
    wk[31] = a76;
    const double a77 = a76*a22;
    wk[32] = a77;
    pd[90] = a77;
    const double a78 = p[55]*p[51];
    wk[33] = a78;
    const double a79 = a78 + p[53]*p[51];
    wk[34] = a79;
    const double a80 = a79*a19;
    wk[35] = a80;
    pd[93] = a80;
    const double a81 = p[17]*p[14];
    wk[36] = a81;
    const double a82 = p[19]*p[14];
    wk[37] = a82;
    const double a83 = a81 + a82;
    wk[38] = a83;
    const double a84 = a83*a22;
    wk[39] = a84;
    pd[76] = a84;
    const double a85 = p[29]*p[26];
    wk[40] = a85;
    const double a86 = p[31]*p[26];
    wk[41] = a86;
    const double a87 = a85 + a86;
    wk[42] = a87;
    const double a88 = a87*a21;
    wk[43] = a88;
    pd[77] = a88;
    const double a89 = p[53]*p[50];
    wk[44] = a89;
    const double a90 = p[55]*p[50];
    wk[45] = a90;
    const double a91 = a89 + a90;
    wk[46] = a91;
    const double a92 = a91*a19;
    wk[47] = a92;
    pd[79] = a92;
    const double a93 = p[29]*p[27];
    wk[48] = a93;
    const double a94 = p[31]*p[27];
    wk[49] = a94;
    const double a95 = a93 + a94;
    wk[50] = a95;
    const double a96 = a95*a21;
    wk[51] = a96;
    pd[91] = a96;
    const double a97 = p[41]*p[39];
    wk[52] = a97;
    const double a98 = p[43]*p[39];
    wk[53] = a98;
    const double a99 = a97 + a98;
    wk[54] = a99;
    const double a100 = a99*a20;
    wk[55] = a100;
    pd[92] = a100;
    const double a101 = 2*p[24];
    const double a102 = a70*a101;
    const double a103 = -a102;
    const double a104 = a69*a101;
    const double a105 = p[30] + p[28];
    wk[56] = a105;
    const double a106 = -a104;
    pd[48] = a24*(a103 + a104) + a105*(a102 + a106);
    const double a107 = 2*a61;
    const double a108 = a107*p[23];
    const double a109 = -a108;
    pd[3] = a24*(a108 + a106) + a105*(a104 + a109);
    pd[30] = a24*(a102 + a109) + a105*(a103 + a108);
    const double a110 = (p[24]*p[24]);
    wk[57] = a110;
    const double a111 = a110*p[25];
    const double a112 = a69*p[23];
    const double a113 = (p[23]*p[23]);
    wk[58] = a113;
    const double a114 = a113*p[25];
    const double a115 = a61*p[24];
    pd[39] = a24*(a111 + a112 - (a114 + a115)) + a105*(a114 + a115 - (a111 + a112));
    const double a116 = p[22]*p[24];
    wk[59] = a116;
    const double a117 = a116*p[25];
    const double a118 = a113*p[27];
    const double a119 = a43*p[23];
    const double a120 = (p[22]*p[22]);
    wk[60] = a120;
    const double a121 = a120*p[27];
    pd[12] = a24*(a117 + a118 - (a119 + a121)) + a105*(a119 + a121 - (a117 + a118));
    const double a122 = a42*p[24];
    const double a123 = a120*p[26];
    const double a124 = p[22]*p[23];
    wk[61] = a124;
    const double a125 = a124*p[25];
    const double a126 = a110*p[26];
    pd[21] = a24*(a122 + a123 - (a125 + a126)) + a105*(a125 + a126 - (a122 + a123));
    const double a127 = (p[27]*p[27]);
    wk[62] = a127;
    const double a128 = a127*a113;
    const double a129 = (p[26]*p[26]);
    wk[63] = a129;
    const double a130 = a129*a110;
    const double a131 = 2*a43*a42;
    const double a132 = a128 + a130 - a131;
    wk[64] = a132;
    pd[4] = a24*(a132 - a120) + a105*(a120 + a131 - (a128 + a130));
    const double a133 = a42*a69;
    const double a134 = a70*a43;
    const double a135 = a116*a129;
    const double a136 = a114*p[27];
    const double a137 = a133 + a134 - (a135 + a136);
    wk[65] = a137;
    pd[22] = a24*(a137 - a116) + a105*((a116 + a135) + a136 - (a133 + a134));
    const double a138 = a120*a127;
    const double a139 = (p[25]*p[25]);
    wk[66] = a139;
    const double a140 = a139*a110;
    const double a141 = a60*a107;
    const double a142 = a138 + a140 - a141;
    wk[67] = a142;
    pd[31] = a24*(a142 - a113) + a105*(a141 + a113 - (a138 + a140));
    const double a143 = a120*a129;
    const double a144 = a139*a113;
    const double a145 = 2*a70*a69;
    const double a146 = a143 + a144 - a145;
    wk[68] = a146;
    pd[49] = a24*(a146 - a110) + a105*(a145 + a110 - (a143 + a144));
    const double a147 = p[27]*p[24];
    const double a148 = a70*a147;
    const double a149 = a147*a69;
    const double a150 = a124*a127;
    const double a151 = a111*p[26];
    const double a152 = a148 + a149 - (a150 + a151);
    wk[69] = a152;
    pd[13] = a24*(a152 - a124) + a105*((a124 + a150) + a151 - (a148 + a149));
    const double a153 = a70*a61;
    const double a154 = a60*a69;
    const double a155 = p[23]*p[24];
    wk[70] = a155;
    const double a156 = a155*a139;
    const double a157 = a123*p[27];
    const double a158 = a153 + a154 - (a156 + a157);
    wk[71] = a158;
    pd[40] = a24*(a158 - a155) + a105*((a155 + a156) + a157 - (a153 + a154));
    const double a159 = p[54] + p[52];
    wk[72] = a159;
    const double a160 = 2*a48;
    const double a161 = a160*p[46];
    const double a162 = -a161;
    const double a163 = a49*p[46];
    const double a164 = 2*a163;
    const double a165 = -a164;
    pd[7] = a159*(a162 + a164) + a26*(a161 + a165);
    const double a166 = a73*p[48];
    const double a167 = 2*a166;
    const double a168 = -a167;
    pd[34] = a159*(a168 + a161) + a26*(a162 + a167);
    pd[52] = a159*(a167 + a165) + a26*(a168 + a164);
    const double a169 = a49*p[47];
    const double a170 = (p[46]*p[46]);
    wk[73] = a170;
    const double a171 = a170*p[51];
    const double a172 = a63*p[46];
    const double a173 = (p[47]*p[47]);
    wk[74] = a173;
    const double a174 = a173*p[51];
    pd[16] = a159*(a169 + a171 - (a172 + a174)) + a26*(a172 + a174 - (a169 + a171));
    const double a175 = (p[48]*p[48]);
    wk[75] = a175;
    const double a176 = a175*p[50];
    const double a177 = a73*p[46];
    const double a178 = a48*p[48];
    const double a179 = a170*p[50];
    pd[25] = a159*(a176 + a177 - (a178 + a179)) + a26*(a178 + a179 - (a176 + a177));
    const double a180 = a173*p[49];
    const double a181 = p[46]*p[48];
    wk[76] = a181;
    const double a182 = a181*p[51];
    const double a183 = a72*p[47];
    const double a184 = a175*p[49];
    pd[43] = a159*(a180 + a182 - (a183 + a184)) + a26*(a183 + a184 - (a180 + a182));
    const double a185 = a49*a160;
    const double a186 = (p[51]*p[51]);
    wk[77] = a186;
    const double a187 = a186*a173;
    const double a188 = (p[50]*p[50]);
    wk[78] = a188;
    const double a189 = a188*a175;
    const double a190 = a187 + a189 - a185;
    wk[79] = a190;
    pd[8] = a159*(a185 + a170 - (a187 + a189)) + a26*(a190 - a170);
    const double a191 = a181*a188;
    const double a192 = a180*p[51];
    const double a193 = a72*a48;
    const double a194 = a73*a49;
    const double a195 = a193 + a194 - (a191 + a192);
    wk[80] = a195;
    pd[26] = a159*((a181 + a191) + a192 - (a193 + a194)) + a26*(a195 - a181);
    const double a196 = 2*a64*a63;
    const double a197 = a186*a170;
    const double a198 = (p[49]*p[49]);
    wk[81] = a198;
    const double a199 = a175*a198;
    const double a200 = a197 + a199 - a196;
    wk[82] = a200;
    pd[35] = a159*(a173 + a196 - (a197 + a199)) + a26*(a200 - a173);
    const double a201 = 2*a73*a72;
    const double a202 = a188*a170;
    const double a203 = a173*a198;
    const double a204 = a202 + a203 - a201;
    wk[83] = a204;
    pd[53] = a159*(a175 + a201 - (a202 + a203)) + a26*(a204 - a175);
    const double a205 = p[46]*p[47];
    wk[84] = a205;
    const double a206 = a205*a186;
    const double a207 = a176*p[49];
    const double a208 = a166*p[51];
    const double a209 = a64*a49;
    const double a210 = a208 + a209 - (a206 + a207);
    wk[85] = a210;
    pd[17] = a159*((a205 + a206) + a207 - (a208 + a209)) + a26*(a210 - a205);
    const double a211 = p[47]*p[48];
    wk[86] = a211;
    const double a212 = a211*a198;
    const double a213 = a179*p[51];
    const double a214 = a73*a64;
    const double a215 = a163*p[49];
    const double a216 = a214 + a215 - (a212 + a213);
    wk[87] = a216;
    pd[44] = a159*((a211 + a212) + a213 - (a214 + a215)) + a26*(a216 - a211);
    const double a217 = p[18] + p[16];
    wk[88] = a217;
    const double a218 = a33*p[12];
    const double a219 = 2*a218;
    const double a220 = -a219;
    const double a221 = p[10]*p[11];
    wk[89] = a221;
    const double a222 = 2*a221*p[15];
    const double a223 = -a222;
    pd[28] = a217*(a220 + a222) + a23*(a219 + a223);
    const double a224 = p[10]*p[12];
    wk[90] = a224;
    const double a225 = 2*p[14];
    const double a226 = a224*a225;
    const double a227 = -a226;
    pd[1] = a217*(a226 + a223) + a23*(a222 + a227);
    pd[46] = a217*(a219 + a227) + a23*(a220 + a226);
    const double a228 = a40*p[11];
    const double a229 = (p[10]*p[10]);
    wk[91] = a229;
    const double a230 = a229*p[15];
    const double a231 = a224*p[13];
    const double a232 = (p[11]*p[11]);
    wk[92] = a232;
    const double a233 = a232*p[15];
    pd[10] = a217*(a228 + a230 - (a231 + a233)) + a23*(a231 + a233 - (a228 + a230));
    const double a234 = (p[12]*p[12]);
    wk[93] = a234;
    const double a235 = a234*p[14];
    const double a236 = a221*p[13];
    const double a237 = a39*p[12];
    const double a238 = a229*p[14];
    pd[19] = a217*(a235 + a236 - (a237 + a238)) + a23*(a237 + a238 - (a235 + a236));
    const double a239 = a224*p[15];
    const double a240 = a232*p[13];
    const double a241 = a221*p[14];
    const double a242 = a234*p[13];
    pd[37] = a217*(a239 + a240 - (a241 + a242)) + a23*(a241 + a242 - (a239 + a240));
    const double a243 = 2*a40*a39;
    const double a244 = (p[15]*p[15]);
    wk[94] = a244;
    const double a245 = a244*a232;
    const double a246 = (p[14]*p[14]);
    wk[95] = a246;
    const double a247 = a246*a234;
    const double a248 = a245 + a247 - a243;
    wk[96] = a248;
    pd[2] = a217*(a243 + a229 - (a245 + a247)) + a23*(a248 - a229);
    const double a249 = a244*a221;
    const double a250 = a235*p[13];
    const double a251 = a239*p[14];
    const double a252 = a218*p[15];
    const double a253 = a251 + a252 - (a249 + a250);
    wk[97] = a253;
    pd[11] = a217*((a249 + a250) + a221 - (a251 + a252)) + a23*(a253 - a221);
    const double a254 = a246*a224;
    const double a255 = a240*p[15];
    const double a256 = a241*p[15];
    const double a257 = a33*a40;
    const double a258 = a256 + a257 - (a254 + a255);
    wk[98] = a258;
    pd[20] = a217*((a254 + a255) + a224 - (a256 + a257)) + a23*(a258 - a224);
    const double a259 = 2*a239*p[13];
    const double a260 = a244*a229;
    const double a261 = (p[13]*p[13]);
    wk[99] = a261;
    const double a262 = a234*a261;
    const double a263 = a260 + a262 - a259;
    wk[100] = a263;
    pd[29] = a217*(a259 + a232 - (a260 + a262)) + a23*(a263 - a232);
    const double a264 = a236*a225;
    const double a265 = a246*a229;
    const double a266 = a232*a261;
    const double a267 = a265 + a266 - a264;
    wk[101] = a267;
    pd[47] = a217*(a264 + a234 - (a265 + a266)) + a23*(a267 - a234);
    const double a268 = p[11]*p[12];
    wk[102] = a268;
    const double a269 = a268*a261;
    const double a270 = a238*p[15];
    const double a271 = a236*p[15];
    const double a272 = a231*p[14];
    const double a273 = a271 + a272 - (a269 + a270);
    wk[103] = a273;
    pd[38] = a217*((a268 + a269) + a270 - (a271 + a272)) + a23*(a273 - a268);
    const double a274 = p[42] + p[40];
    wk[104] = a274;
    return 0;
}

/* part 2 of 2 of pyramid4_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int pyramid4_prepare_1_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a14 = wk[0];
    const double a16 = wk[1];
    const double a18 = wk[2];
    const double a23 = wk[3];
    const double a24 = wk[4];
    const double a25 = wk[5];
    const double a26 = wk[6];
    const double a27 = wk[7];
    const double a28 = wk[8];
    const double a29 = wk[9];
    const double a30 = wk[10];
    const double a31 = wk[11];
    const double a32 = wk[12];
    const double a35 = wk[13];
    const double a37 = wk[14];
    const double a38 = wk[15];
    const double a45 = wk[16];
    const double a46 = wk[17];
    const double a51 = wk[18];
    const double a52 = wk[19];
    const double a53 = wk[20];
    const double a54 = wk[21];
    const double a55 = wk[22];
    const double a56 = wk[23];
    const double a57 = wk[24];
    const double a58 = wk[25];
    const double a59 = wk[26];
    const double a66 = wk[27];
    const double a67 = wk[28];
    const double a68 = wk[29];
    const double a75 = wk[30];
    const double a76 = wk[31];
    const double a77 = wk[32];
    const double a78 = wk[33];
    const double a79 = wk[34];
    const double a80 = wk[35];
    const double a81 = wk[36];
    const double a82 = wk[37];
    const double a83 = wk[38];
    const double a84 = wk[39];
    const double a85 = wk[40];
    const double a86 = wk[41];
    const double a87 = wk[42];
    const double a88 = wk[43];
    const double a89 = wk[44];
    const double a90 = wk[45];
    const double a91 = wk[46];
    const double a92 = wk[47];
    const double a93 = wk[48];
    const double a94 = wk[49];
    const double a95 = wk[50];
    const double a96 = wk[51];
    const double a97 = wk[52];
    const double a98 = wk[53];
    const double a99 = wk[54];
    const double a100 = wk[55];
    const double a105 = wk[56];
    const double a110 = wk[57];
    const double a113 = wk[58];
    const double a116 = wk[59];
    const double a120 = wk[60];
    const double a124 = wk[61];
    const double a127 = wk[62];
    const double a129 = wk[63];
    const double a132 = wk[64];
    const double a137 = wk[65];
    const double a139 = wk[66];
    const double a142 = wk[67];
    const double a146 = wk[68];
    const double a152 = wk[69];
    const double a155 = wk[70];
    const double a158 = wk[71];
    const double a159 = wk[72];
    const double a170 = wk[73];
    const double a173 = wk[74];
    const double a175 = wk[75];
    const double a181 = wk[76];
    const double a186 = wk[77];
    const double a188 = wk[78];
    const double a190 = wk[79];
    const double a195 = wk[80];
    const double a198 = wk[81];
    const double a200 = wk[82];
    const double a204 = wk[83];
    const double a205 = wk[84];
    const double a210 = wk[85];
    const double a211 = wk[86];
    const double a216 = wk[87];
    const double a217 = wk[88];
    const double a221 = wk[89];
    const double a224 = wk[90];
    const double a229 = wk[91];
    const double a232 = wk[92];
    const double a234 = wk[93];
    const double a244 = wk[94];
    const double a246 = wk[95];
    const double a248 = wk[96];
    const double a253 = wk[97];
    const double a258 = wk[98];
    const double a261 = wk[99];
    const double a263 = wk[100];
    const double a267 = wk[101];
    const double a268 = wk[102];
    const double a273 = wk[103];
    const double a274 = wk[104];
    const double a275 = a46*p[35];
    const double a276 = (p[34]*p[34]);
    const double a277 = a276*p[39];
    const double a278 = p[34]*p[36];
    const double a279 = a278*p[37];
    const double a280 = (p[35]*p[35]);
    const double a281 = a280*p[39];
    pd[14] = a274*(a275 + a277 - (a279 + a281)) + a25*(a279 + a281 - (a275 + a277));
    const double a282 = a278*p[39];
    const double a283 = a280*p[37];
    const double a284 = p[34]*p[35];
    const double a285 = a284*p[38];
    const double a286 = (p[36]*p[36]);
    const double a287 = a286*p[37];
    pd[41] = a274*(a282 + a283 - (a285 + a287)) + a25*(a285 + a287 - (a282 + a283));
    const double a288 = a286*p[38];
    const double a289 = a284*p[37];
    const double a290 = p[35]*p[36];
    const double a291 = a290*p[39];
    const double a292 = a276*p[38];
    pd[23] = a274*(a288 + a289 - (a291 + a292)) + a25*(a291 + a292 - (a288 + a289));
    const double a293 = 2*a290*p[37];
    const double a294 = -a293;
    const double a295 = 2*p[39];
    const double a296 = a284*a295;
    const double a297 = -a296;
    pd[32] = a274*(a294 + a296) + a25*(a293 + a297);
    const double a298 = 2*p[38];
    const double a299 = a278*a298;
    const double a300 = -a299;
    pd[5] = a274*(a299 + a297) + a25*(a296 + a300);
    pd[50] = a274*(a293 + a300) + a25*(a294 + a299);
    const double a301 = 2*a46*a45;
    const double a302 = (p[39]*p[39]);
    const double a303 = a302*a280;
    const double a304 = (p[38]*p[38]);
    const double a305 = a304*a286;
    const double a306 = a303 + a305 - a301;
    pd[6] = a274*(a301 + a276 - (a303 + a305)) + a25*(a306 - a276);
    const double a307 = (p[37]*p[37]);
    pd[0] = ((((p[4] + a159*a190) + (a274*a306 + a217*a248)) + ((a24*a120 + a198*p[55]) + (a198*p[53] + a261*p[19]))) + (((a261*p[17] + a307*p[43]) + (a307*p[41] + a25*a276)) + ((a139*p[31] + a139*p[29]) + (a105*a132 + a229*a23)))) + a26*a170 - (((a52*a53 + a28*a27) + (a55*a56 + a58*a59)) + (a29*a30 + a14*p[2]));
    const double a308 = a302*a276;
    const double a309 = a286*a307;
    const double a310 = a279*a295;
    const double a311 = a308 + a309 - a310;
    pd[27] = ((((p[7] + a159*a200) + (a173*a26 + a311*a274)) + ((a142*a105 + a263*a217) + (a188*p[55] + a188*p[53]))) + (((a280*a25 + a304*p[43]) + (a304*p[41] + a232*a23)) + ((a246*p[19] + a246*p[17]) + (a24*a113 + a129*p[31])))) + a129*p[29] - (((a87*a88 + a67*a68) + (a83*a84 + a91*a92)) + (a18*p[3] + a31*a32));
    pd[33] = a274*(a310 + a280 - (a308 + a309)) + a25*(a311 - a280);
    const double a312 = a304*a276;
    const double a313 = a280*a307;
    const double a314 = a289*a298;
    const double a315 = a312 + a313 - a314;
    pd[45] = ((((p[9] + a159*a204) + (a186*p[55] + a186*p[53])) + ((a175*a26 + a146*a105) + (a267*a217 + a315*a274))) + (((a302*p[43] + a302*p[41]) + (a286*a25 + a244*p[19])) + ((a244*p[17] + a234*a23) + (a24*a110 + a127*p[31])))) + a127*p[29] - (((a95*a96 + a99*a100) + (a79*a80 + a76*a77)) + (a37*a38 + a16*p[1]));
    pd[51] = a274*(a314 + a286 - (a312 + a313)) + a25*(a315 - a286);
    const double a316 = a282*p[38];
    const double a317 = a291*p[37];
    const double a318 = a302*a284;
    const double a319 = a288*p[37];
    const double a320 = a316 + a317 - (a318 + a319);
    pd[9] = ((((p[5] + a51*p[14]) + (a81*p[13] + a124*a24)) + ((a253*a217 + a152*a105) + (a320*a274 + a205*a26))) + (((a89*p[49] + a210*a159) + (a90*p[49] + a85*p[25])) + ((a86*p[25] + a25*a284) + (a23*a221 + a54*p[38])))) + a66*p[37] - (((a52*a84 + a88*a27) + (a55*a68 + a58*a92)) + a32*p[2]);
    pd[15] = a274*((a318 + a319) + a284 - (a316 + a317)) + a25*(a320 - a284);
    const double a321 = a285*p[39];
    const double a322 = a35*a46;
    const double a323 = a304*a278;
    const double a324 = a281*p[37];
    const double a325 = a321 + a322 - (a323 + a324);
    pd[18] = ((((p[6] + a51*p[15]) + (a97*p[37] + a98*p[37])) + ((a57*p[51] + a116*a24) + (a78*p[49] + a159*a195))) + (((a137*a105 + a258*a217) + (a325*a274 + a181*a26)) + ((a75*p[13] + a25*a278) + (a93*p[25] + a94*p[25])))) + a23*a224 - (((a52*a77 + a96*a27) + (a55*a100 + a58*a80)) + a29*a16);
    pd[24] = a274*((a323 + a324) + a278 - (a321 + a322)) + a25*(a325 - a278);
    const double a326 = a289*p[39];
    const double a327 = a279*p[38];
    const double a328 = a290*a307;
    const double a329 = a292*p[39];
    const double a330 = a326 + a327 - (a328 + a329);
    pd[36] = ((((p[8] + a97*p[38]) + (a98*p[38] + a290*a25)) + ((a89*p[51] + a78*p[50]) + (a159*a216 + a82*p[15]))) + (((a268*a23 + a155*a24) + (a273*a217 + a158*a105)) + ((a211*a26 + a330*a274) + (a75*p[14] + a93*p[26])))) + a94*p[26] - (((a87*a96 + a67*a100) + (a83*a77 + a91*a80)) + a38*p[3]);
    pd[42] = a274*((a290 + a328) + a329 - (a326 + a327)) + a25*(a330 - a290);
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int pyramid4_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[105];
    if (pyramid4_prepare_0_(p, pd, wk)) return 2;
    if (pyramid4_prepare_1_(p, pd, wk)) return 2;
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
    if (!(pd[102] > 0.0) ||
        !(pd[101] > 0.0) ||
        !(pd[100] > 0.0) ||
        !(pd[99] > 0.0) ||
        !(pd[98] > 0.0) ||
        !(pd[97] > 0.0) ||
        !(pd[96] > 0.0))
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
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[10], x[11], x[12], x[13]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
    const double t0 = pyramid4_cs0;
    const double t1 = pyramid4_sn0;
    const double t2 = t0*t1;
    const double t3 = (t0*t0);
    const double t4 = pyramid4_cs1;
    const double t5 = pyramid4_sn1;
    const double t6 = t4*t5;
    const double t7 = (t4*t4);
    const double t8 = pyramid4_cs2;
    const double t9 = pyramid4_sn2;
    const double t10 = t8*t9;
    const double t11 = (t8*t8);
    const double t12 = pyramid4_cs3;
    const double t13 = pyramid4_sn3;
    const double t14 = t12*t13;
    const double t15 = (t12*t12);
    const double t16 = (((pd[0] + pd[1]*t2) + (pd[2]*t3 + pd[3]*t6)) + ((pd[4]*t7 + pd[5]*t10) + (pd[6]*t11 + pd[7]*t14))) + pd[8]*t15;
    const double t17 = (((pd[9] + pd[10]*t2) + (pd[11]*t3 + pd[12]*t6)) + ((pd[13]*t7 + pd[14]*t10) + (pd[15]*t11 + pd[16]*t14))) + pd[17]*t15;
    const double t18 = 1.0/t16;
    const double t19 = t17*t18;
    const double t20 = (((pd[27] + pd[28]*t2) + (pd[29]*t3 + pd[30]*t6)) + ((pd[31]*t7 + pd[32]*t10) + (pd[33]*t11 + pd[34]*t14))) + pd[35]*t15 - t17*t19;
    const double t21 = (((pd[18] + pd[19]*t2) + (pd[20]*t3 + pd[21]*t6)) + ((pd[22]*t7 + pd[23]*t10) + (pd[24]*t11 + pd[25]*t14))) + pd[26]*t15;
    const double t22 = t21*t18;
    const double t23 = (((pd[36] + pd[37]*t2) + (pd[38]*t3 + pd[39]*t6)) + ((pd[40]*t7 + pd[41]*t10) + (pd[42]*t11 + pd[43]*t14))) + pd[44]*t15 - t17*t22;
    const double t24 = 1.0/t20;
    const double t25 = t23*t24;
    const double t26 = (((pd[45] + pd[46]*t2) + (pd[47]*t3 + pd[48]*t6)) + ((pd[49]*t7 + pd[50]*t10) + (pd[51]*t11 + pd[52]*t14))) + pd[53]*t15 - (t21*t22 + t23*t25);
    const double t27 = 1.0/t26;
    const double t28 = ((x[0] + pd[55]*t1) + (pd[57]*t5 + pd[59]*t9)) + pd[61]*t13 - ((((pd[54]*t0 + pd[56]*t4) + (pd[58]*t8 + pd[60]*t12)) + ((pd[62]*x[6] + pd[63]*x[7]) + (pd[64]*x[8] + pd[65]*x[9]))) + (pd[66]*x[4] + pd[67]*x[5]));
    const double t29 = ((x[1] + pd[69]*t1) + (pd[71]*t5 + pd[73]*t9)) + pd[75]*t13 - ((((pd[76]*x[6] + pd[77]*x[7]) + (pd[78]*x[8] + pd[79]*x[9])) + ((pd[80]*x[3] + pd[81]*x[5]) + (pd[68]*t0 + pd[70]*t4))) + ((pd[72]*t8 + pd[74]*t12) + t28*t19));
    const double t30 = ((x[2] + pd[83]*t1) + (pd[85]*t5 + pd[87]*t9)) + pd[89]*t13 - ((((pd[82]*t0 + pd[84]*t4) + (pd[86]*t8 + pd[88]*t12)) + ((pd[90]*x[6] + pd[91]*x[7]) + (pd[92]*x[8] + pd[93]*x[9]))) + ((pd[94]*x[3] + pd[95]*x[4]) + (t28*t22 + t29*t25)));
    const double t31 = t27*t30;
    const double t32 = t29*t24 - t25*t31;
    const double t33 = t28*t18 - (t19*t32 + t22*t31);
    const double t34 = pd[96]*x[5] - (pd[81]*t32 + pd[67]*t33);
    const double t35 = pd[97]*x[4] - (pd[95]*t31 + pd[66]*t33);
    const double o0 = (u[0] + x[1]*t31) + x[4]*t34 - (x[2]*t32 + x[5]*t35);
    const double t36 = pd[98]*x[3] - (pd[80]*t32 + pd[94]*t31);
    const double o1 = (u[1] + x[2]*t33) + x[5]*t36 - (x[0]*t31 + x[3]*t34);
    const double o2 = (u[2] + x[0]*t32) + x[3]*t35 - (x[1]*t33 + x[4]*t36);
    const double o3 = u[3] + t31*x[4] - t32*x[5];
    const double o4 = u[4] + t33*x[5] - t31*x[3];
    const double o5 = u[5] + t32*x[3] - t33*x[4];
    const double t37 = (t33*(pd[103]*t0 - pd[104]*t1) + t32*(pd[111]*t0 - pd[112]*t1)) + t31*(pd[119]*t0 - pd[120]*t1);
    const double t38 = pd[104]*t0;
    const double t39 = pd[103]*t1;
    const double t40 = pd[112]*t0;
    const double t41 = pd[111]*t1;
    const double t42 = pd[120]*t0;
    const double t43 = pd[119]*t1;
    const double t44 = -((t33*(t38 + t39) + t32*(t40 + t41)) + t31*(t42 + t43));
    const double o6 = (u[6] + pd[128]*t37*t44) + (pd[129]*t44*(pd[127] + t37) + pd[130]*t37*((t33*(t38 + t39) + t32*(t40 + t41)) + t31*(t42 + t43)));
    const double t45 = (t33*(pd[105]*t4 - pd[106]*t5) + t32*(pd[113]*t4 - pd[114]*t5)) + t31*(pd[121]*t4 - pd[122]*t5);
    const double t46 = pd[106]*t4;
    const double t47 = pd[105]*t5;
    const double t48 = pd[114]*t4;
    const double t49 = pd[113]*t5;
    const double t50 = pd[122]*t4;
    const double t51 = pd[121]*t5;
    const double t52 = -((t33*(t46 + t47) + t32*(t48 + t49)) + t31*(t50 + t51));
    const double o7 = (u[7] + pd[132]*t45*t52) + (pd[133]*t52*(pd[131] + t45) + pd[134]*t45*((t33*(t46 + t47) + t32*(t48 + t49)) + t31*(t50 + t51)));
    const double t53 = (t33*(pd[107]*t8 - pd[108]*t9) + t32*(pd[115]*t8 - pd[116]*t9)) + t31*(pd[123]*t8 - pd[124]*t9);
    const double t54 = pd[108]*t8;
    const double t55 = pd[107]*t9;
    const double t56 = pd[116]*t8;
    const double t57 = pd[115]*t9;
    const double t58 = pd[124]*t8;
    const double t59 = pd[123]*t9;
    const double t60 = -((t33*(t54 + t55) + t32*(t56 + t57)) + t31*(t58 + t59));
    const double o8 = (u[8] + pd[136]*t53*t60) + (pd[137]*t60*(pd[135] + t53) + pd[138]*t53*((t33*(t54 + t55) + t32*(t56 + t57)) + t31*(t58 + t59)));
    const double t61 = (t33*(pd[109]*t12 - pd[110]*t13) + t32*(pd[117]*t12 - pd[118]*t13)) + t31*(pd[125]*t12 - pd[126]*t13);
    const double t62 = pd[110]*t12;
    const double t63 = pd[109]*t13;
    const double t64 = pd[118]*t12;
    const double t65 = pd[117]*t13;
    const double t66 = pd[126]*t12;
    const double t67 = pd[125]*t13;
    const double t68 = -((t33*(t62 + t63) + t32*(t64 + t65)) + t31*(t66 + t67));
    const double o9 = (u[9] + pd[140]*t61*t68) + (pd[141]*t68*(pd[139] + t61) + pd[142]*t61*((t33*(t62 + t63) + t32*(t64 + t65)) + t31*(t66 + t67)));
    const double t69 = pd[102]*x[6] - ((pd[76]*t32 + pd[90]*t31) + pd[62]*t33);
    const double o10 = t69;
    const double t70 = pd[101]*x[7] - ((pd[77]*t32 + pd[91]*t31) + pd[63]*t33);
    const double o11 = t70;
    const double t71 = pd[100]*x[8] - ((pd[78]*t32 + pd[92]*t31) + pd[64]*t33);
    const double o12 = t71;
    const double t72 = pd[99]*x[9] - ((pd[79]*t32 + pd[93]*t31) + pd[65]*t33);
    const double o13 = t72;
    const double o14 = (1.0/2.0)*(-((t33*x[15] + t32*x[16]) + t31*x[17]));
    const double o15 = (1.0/2.0)*(t33*x[14] + t31*x[16] - t32*x[17]);
    const double o16 = (1.0/2.0)*(t33*x[17] + t32*x[14] - t31*x[15]);
    const double o17 = (1.0/2.0)*(t32*x[15] + t31*x[14] - t33*x[16]);
    if (!((t16 > 0.0) & (t16 < HUGE_VAL) & (t20 > 0.0) & (t20 < HUGE_VAL) & (t26 > 0.0) & (t26 < HUGE_VAL))) return 2;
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
        vb[0] = t33;
        vb[1] = t32;
        vb[2] = t31;
        vb[3] = t36;
        vb[4] = t35;
        vb[5] = t34;
        vb[6] = t69;
        vb[7] = t70;
        vb[8] = t71;
        vb[9] = t72;
    }
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as pyramid4_rhs_core_ */
static int pyramid4_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[10], x[11], x[12], x[13]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
    const double t0 = pyramid4_sn0;
    const double t1 = pyramid4_cs0;
    const double t2 = t0*t1;
    const double t3 = (t1*t1);
    const double t4 = pyramid4_cs1;
    const double t5 = pyramid4_sn1;
    const double t6 = t4*t5;
    const double t7 = (t4*t4);
    const double t8 = pyramid4_sn2;
    const double t9 = pyramid4_cs2;
    const double t10 = t8*t9;
    const double t11 = (t9*t9);
    const double t12 = pyramid4_cs3;
    const double t13 = pyramid4_sn3;
    const double t14 = t12*t13;
    const double t15 = (t12*t12);
    const double t16 = (((pd[0] + pd[1]*t2) + (pd[2]*t3 + pd[3]*t6)) + ((pd[4]*t7 + pd[5]*t10) + (pd[6]*t11 + pd[7]*t14))) + pd[8]*t15;
    const double t17 = (((pd[9] + pd[10]*t2) + (pd[11]*t3 + pd[12]*t6)) + ((pd[13]*t7 + pd[14]*t10) + (pd[15]*t11 + pd[16]*t14))) + pd[17]*t15;
    const double t18 = 1.0/t16;
    const double t19 = t17*t18;
    const double t20 = (((pd[27] + pd[28]*t2) + (pd[29]*t3 + pd[30]*t6)) + ((pd[31]*t7 + pd[32]*t10) + (pd[33]*t11 + pd[34]*t14))) + pd[35]*t15 - t17*t19;
    const double t21 = (((pd[18] + pd[19]*t2) + (pd[20]*t3 + pd[21]*t6)) + ((pd[22]*t7 + pd[23]*t10) + (pd[24]*t11 + pd[25]*t14))) + pd[26]*t15;
    const double t22 = t21*t18;
    const double t23 = (((pd[36] + pd[37]*t2) + (pd[38]*t3 + pd[39]*t6)) + ((pd[40]*t7 + pd[41]*t10) + (pd[42]*t11 + pd[43]*t14))) + pd[44]*t15 - t17*t22;
    const double t24 = 1.0/t20;
    const double t25 = t23*t24;
    const double t26 = (((pd[45] + pd[46]*t2) + (pd[47]*t3 + pd[48]*t6)) + ((pd[49]*t7 + pd[50]*t10) + (pd[51]*t11 + pd[52]*t14))) + pd[53]*t15 - (t21*t22 + t23*t25);
    const double t27 = ((x[0] + pd[55]*t0) + (pd[57]*t5 + pd[59]*t8)) + pd[61]*t13 - ((((pd[54]*t1 + pd[56]*t4) + (pd[58]*t9 + pd[60]*t12)) + ((pd[62]*x[6] + pd[63]*x[7]) + (pd[64]*x[8] + pd[65]*x[9]))) + (pd[66]*x[4] + pd[67]*x[5]));
    const double t28 = ((x[1] + pd[69]*t0) + (pd[71]*t5 + pd[73]*t8)) + pd[75]*t13 - ((((pd[76]*x[6] + pd[77]*x[7]) + (pd[78]*x[8] + pd[79]*x[9])) + ((pd[80]*x[3] + pd[81]*x[5]) + (pd[68]*t1 + pd[70]*t4))) + ((pd[72]*t9 + pd[74]*t12) + t27*t19));
    const double t29 = 1.0/t26;
    const double t30 = ((x[2] + pd[83]*t0) + (pd[85]*t5 + pd[87]*t8)) + pd[89]*t13 - ((((pd[82]*t1 + pd[84]*t4) + (pd[86]*t9 + pd[88]*t12)) + ((pd[90]*x[6] + pd[91]*x[7]) + (pd[92]*x[8] + pd[93]*x[9]))) + ((pd[94]*x[3] + pd[95]*x[4]) + (t27*t22 + t28*t25)));
    const double t31 = t29*t30;
    const double t32 = t28*t24 - t25*t31;
    const double t33 = t27*t18 - (t19*t32 + t22*t31);
    const double o0 = t33;
    const double o1 = t32;
    const double o2 = t31;
    const double t34 = pd[98]*x[3] - (pd[80]*t32 + pd[94]*t31);
    const double o3 = t34;
    const double t35 = pd[97]*x[4] - (pd[95]*t31 + pd[66]*t33);
    const double o4 = t35;
    const double t36 = pd[96]*x[5] - (pd[81]*t32 + pd[67]*t33);
    const double o5 = t36;
    const double t37 = pd[102]*x[6] - ((pd[76]*t32 + pd[90]*t31) + pd[62]*t33);
    const double o6 = t37;
    const double t38 = pd[101]*x[7] - ((pd[77]*t32 + pd[91]*t31) + pd[63]*t33);
    const double o7 = t38;
    const double t39 = pd[100]*x[8] - ((pd[78]*t32 + pd[92]*t31) + pd[64]*t33);
    const double o8 = t39;
    const double t40 = pd[99]*x[9] - ((pd[79]*t32 + pd[93]*t31) + pd[65]*t33);
    const double o9 = t40;
    if (!((t16 > 0.0) & (t16 < HUGE_VAL) & (t20 > 0.0) & (t20 < HUGE_VAL) & (t26 > 0.0) & (t26 < HUGE_VAL))) return 2;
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
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[13], x[12], x[11], x[10]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
    const double t0 = p[19] + p[17];
    const double t1 = p[31] + p[29];
    const double t2 = p[43] + p[41];
    const double t3 = p[55] + p[53];
    const double t4 = p[0];
    const double t5 = p[0];
    const double t6 = p[0];
    const double t7 = pyramid4_cs0;
    const double t8 = p[51]*p[47] - p[50]*p[48];
    const double t9 = pyramid4_sn0;
    const double t10 = t7*p[46] - t8*t9;
    const double t11 = (t10*t10);
    const double t12 = pyramid4_cs1;
    const double t13 = p[39]*p[35] - p[38]*p[36];
    const double t14 = pyramid4_sn1;
    const double t15 = t12*p[34] - t13*t14;
    const double t16 = (t15*t15);
    const double t17 = pyramid4_cs2;
    const double t18 = p[27]*p[23] - p[26]*p[24];
    const double t19 = pyramid4_sn2;
    const double t20 = t17*p[22] - t18*t19;
    const double t21 = (t20*t20);
    const double t22 = t13*t12;
    const double t23 = t14*p[34];
    const double t24 = t22 + t23;
    const double t25 = (t24*t24);
    const double t26 = pyramid4_cs3;
    const double t27 = p[15]*p[11] - p[14]*p[12];
    const double t28 = pyramid4_sn3;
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
    if (!((t0 > 0.0) & (t0 < HUGE_VAL) & (t1 > 0.0) & (t1 < HUGE_VAL) & (t2 > 0.0) & (t2 < HUGE_VAL) & (t3 > 0.0) & (t3 < HUGE_VAL) & (t4 > 0.0) & (t4 < HUGE_VAL) & (t5 > 0.0) & (t5 < HUGE_VAL) & (t6 > 0.0) & (t6 < HUGE_VAL) & (t66 > 0.0) & (t66 < HUGE_VAL) & (t131 > 0.0) & (t131 < HUGE_VAL) & (t201 > 0.0) & (t201 < HUGE_VAL))) return 2;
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
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[12], x[11], x[13], x[10]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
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
    const double a18 = pyramid4_cs0;
    const double a19 = pyramid4_sn0;
    const double a20 = a17*a18 + a19*p[34];
    const double a21 = (a20*a20);
    const double a22 = (p[37]*p[37]);
    const double a23 = (p[25]*p[25]);
    const double a24 = (p[13]*p[13]);
    const double a25 = p[27]*p[23] - p[26]*p[24];
    const double a26 = pyramid4_cs1;
    const double a27 = pyramid4_sn1;
    const double a28 = a25*a26 + a27*p[22];
    const double a29 = (a28*a28);
    const double a30 = p[51]*p[47] - p[50]*p[48];
    const double a31 = pyramid4_cs2;
    const double a32 = pyramid4_sn2;
    const double a33 = a30*a31 + a32*p[46];
    const double a34 = (a33*a33);
    const double a35 = p[15]*p[11] - p[14]*p[12];
    const double a36 = pyramid4_cs3;
    const double a37 = pyramid4_sn3;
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
    /* [PD_NONE_, NPD - 2): the entries no function reads (the ABI words after them were just
     * compared with finite constants) */
    rc = pyramid4_check_pd_(pd, PYRAMID4_PD_NONE_, PYRAMID4_NPD - 2);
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
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[12], x[10], x[11], x[13]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
    const double t0 = p[38]*p[34] - p[37]*p[35];
    const double t1 = pyramid4_sn0;
    const double t2 = pyramid4_cs0;
    const double t3 = p[37]*p[36] - p[39]*p[34];
    const double t4 = p[39]*p[35] - p[38]*p[36];
    const double t5 = (vb[0]*(t2*p[34] - t1*t4) + vb[1]*(t2*p[35] - t1*t3)) + vb[2]*(t2*p[36] - t0*t1);
    const double t6 = p[14]*p[10] - p[13]*p[11];
    const double t7 = pyramid4_cs1;
    const double t8 = pyramid4_sn1;
    const double t9 = p[13]*p[12] - p[15]*p[10];
    const double t10 = p[15]*p[11] - p[14]*p[12];
    const double t11 = (1.0/2.0)*(((vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11])) + vb[2]*(t6*t7 + t8*p[12]))*((vb[0]*(t10*t7 + t8*p[10]) + vb[1]*(t7*t9 + t8*p[11])) + vb[2]*(t6*t7 + t8*p[12])));
    const double t12 = p[26]*p[22] - p[25]*p[23];
    const double t13 = pyramid4_sn2;
    const double t14 = pyramid4_cs2;
    const double t15 = p[25]*p[24] - p[27]*p[22];
    const double t16 = p[27]*p[23] - p[26]*p[24];
    const double t17 = (vb[0]*(t14*p[22] - t13*t16) + vb[1]*(t14*p[23] - t13*t15)) + vb[2]*(t14*p[24] - t12*t13);
    const double t18 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t19 = (vb[0]*(t7*p[10] - t10*t8) + vb[1]*(t7*p[11] - t8*t9)) + vb[2]*(t7*p[12] - t6*t8);
    const double t20 = p[50]*p[46] - p[49]*p[47];
    const double t21 = pyramid4_sn3;
    const double t22 = pyramid4_cs3;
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
    double pyramid4_sn[4], pyramid4_cs[4];
    { const double pyramid4_angles[4] = {x[11], x[13], x[12], x[10]};
      pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
    }
    const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
    const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
    const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
    const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
    const double t0 = vb[8]*(p[43] + p[41]);
    const double t1 = vb[6]*(p[19] + p[17]);
    const double t2 = vb[9]*(p[55] + p[53]);
    const double t3 = p[27]*p[23] - p[26]*p[24];
    const double t4 = pyramid4_sn0;
    const double t5 = pyramid4_cs0;
    const double t6 = t5*p[22] - t3*t4;
    const double t7 = p[28]*p[33];
    const double t8 = vb[7]*(p[31] + p[29]);
    const double t9 = p[51]*p[47] - p[50]*p[48];
    const double t10 = pyramid4_sn1;
    const double t11 = pyramid4_cs1;
    const double t12 = t11*p[46] - t10*t9;
    const double t13 = p[52]*p[57];
    const double t14 = p[39]*p[35] - p[38]*p[36];
    const double t15 = pyramid4_sn2;
    const double t16 = pyramid4_cs2;
    const double t17 = t16*p[34] - t14*t15;
    const double t18 = t17*p[40];
    const double t19 = p[15]*p[11] - p[14]*p[12];
    const double t20 = pyramid4_sn3;
    const double t21 = pyramid4_cs3;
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
        double pyramid4_sn[4], pyramid4_cs[4];
        { const double pyramid4_angles[4] = {x[13], x[12], x[11], x[10]};
          pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
        }
        const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
        const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
        const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
        const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
        const double t0 = pyramid4_sn0;
        const double t1 = pyramid4_cs0;
        const double t2 = p[52]*p[57];
        const double t3 = pyramid4_sn1;
        const double t4 = pyramid4_cs1;
        const double t5 = p[40]*p[45];
        const double t6 = pyramid4_sn2;
        const double t7 = pyramid4_cs2;
        const double t8 = p[28]*p[33];
        const double t9 = pyramid4_sn3;
        const double t10 = pyramid4_cs3;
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
        double pyramid4_sn[4], pyramid4_cs[4];
        { const double pyramid4_angles[4] = {x[13], x[12], x[11], x[10]};
          pyramid4_sincos4_(pyramid4_angles + 0, pyramid4_sn + 0, pyramid4_cs + 0);
        }
        const double pyramid4_sn0 = pyramid4_sn[0], pyramid4_cs0 = pyramid4_cs[0];
        const double pyramid4_sn1 = pyramid4_sn[1], pyramid4_cs1 = pyramid4_cs[1];
        const double pyramid4_sn2 = pyramid4_sn[2], pyramid4_cs2 = pyramid4_cs[2];
        const double pyramid4_sn3 = pyramid4_sn[3], pyramid4_cs3 = pyramid4_cs[3];
        const double t0 = pyramid4_sn0;
        const double t1 = pyramid4_cs0;
        const double t2 = p[52]*p[57];
        const double t3 = pyramid4_sn1;
        const double t4 = pyramid4_cs1;
        const double t5 = p[40]*p[45];
        const double t6 = pyramid4_sn2;
        const double t7 = pyramid4_cs2;
        const double t8 = p[28]*p[33];
        const double t9 = pyramid4_sn3;
        const double t10 = pyramid4_cs3;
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
