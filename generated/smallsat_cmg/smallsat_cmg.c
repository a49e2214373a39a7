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
void smallsat_cmg_sincos_(double x, double *restrict sn, double *restrict cs)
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
 * own_trig): the same operations as smallsat_cmg_sincos_ lane by lane, so the same bits, written
 * as loops over four lanes with selects that gcc -O2 turns into vector chains (-march=native:
 * AVX2) instead of four scalar chains.  If any lane is outside |x| <= 2^20 (or NaN), each lane
 * goes through smallsat_cmg_sincos_.  Not inlined: a call of its own was faster in the RK4 loop
 * than inlined copies (README, Basilisk section, Session 9 branch step). */
static
#if defined(__GNUC__)
__attribute__((noinline, unused))  /* unused: a model without two state angles has no call */
#endif
void smallsat_cmg_sincos4_(const double *restrict x, double *restrict sn, double *restrict cs)
{
    double y[4], lo[4], s[4], c[4];
    unsigned q[4];
    int i, out = 0;
    for (i = 0; i < 4; ++i)
        out |= !(fabs(x[i]) <= 0x1p20);
    if (out) {
        for (i = 0; i < 4; ++i)
            smallsat_cmg_sincos_(x[i], &sn[i], &cs[i]);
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
/* work layout: prepared parameters pd (SMALLSAT_CMG_NPD) or packed Phi (SMALLSAT_CMG_NSLOT_), then vbar (SMALLSAT_CMG_NV) */
#define SMALLSAT_CMG_NSLOT_ 75
#define SMALLSAT_CMG_NWORK0_ (SMALLSAT_CMG_NPD > SMALLSAT_CMG_NSLOT_ ? SMALLSAT_CMG_NPD : SMALLSAT_CMG_NSLOT_)
/* pd layout: read by both prepared functions [0, SMALLSAT_CMG_PD_RHS_), only by rhs_prepared
 * [SMALLSAT_CMG_PD_RHS_, SMALLSAT_CMG_PD_NONE_), by neither [SMALLSAT_CMG_PD_NONE_, SMALLSAT_CMG_PD_VEL_), only by
 * velocities_prepared [SMALLSAT_CMG_PD_VEL_, SMALLSAT_CMG_NPD) */
#define SMALLSAT_CMG_PD_RHS_ 205
#define SMALLSAT_CMG_PD_NONE_ 373
#define SMALLSAT_CMG_PD_VEL_ 373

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

/* the spacecraft file's numbers, one assignment each: not a loop over a constant array, which
 * GCC 12.2 with -march=native on AVX-512 Intel hosts vectorised wrong (the constant {1, 1, 0, 0}
 * stored as four 1.0; README "Runtime and control laws") */
void smallsat_cmg_default_params(double *restrict p)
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
    p[10] = 1.0;     /* a_s0_1_x */
    p[11] = 0.0;     /* a_s0_1_y */
    p[12] = 0.0;     /* a_s0_1_z */
    p[13] = 0.0;     /* a_g_1_x */
    p[14] = 1.0;     /* a_g_1_y */
    p[15] = 0.0;     /* a_g_1_z */
    p[16] = 0.05;     /* I_sw_1 */
    p[17] = 0.03;     /* I_tw_1 */
    p[18] = 0.0;     /* I_sg_1 */
    p[19] = 0.0;     /* I_gg_1 */
    p[20] = 0.01;     /* I_tg_1 */
    p[21] = 144.0;     /* omega_swr_1 */
    p[22] = 0.0;     /* a_s0_2_x */
    p[23] = 1.0;     /* a_s0_2_y */
    p[24] = 0.0;     /* a_s0_2_z */
    p[25] = 0.0;     /* a_g_2_x */
    p[26] = 0.0;     /* a_g_2_y */
    p[27] = 1.0;     /* a_g_2_z */
    p[28] = 0.05;     /* I_sw_2 */
    p[29] = 0.03;     /* I_tw_2 */
    p[30] = 0.0;     /* I_sg_2 */
    p[31] = 0.0;     /* I_gg_2 */
    p[32] = 0.01;     /* I_tg_2 */
    p[33] = 144.0;     /* omega_swr_2 */
    p[34] = 0.0;     /* a_s0_3_x */
    p[35] = 0.0;     /* a_s0_3_y */
    p[36] = 1.0;     /* a_s0_3_z */
    p[37] = 1.0;     /* a_g_3_x */
    p[38] = 0.0;     /* a_g_3_y */
    p[39] = 0.0;     /* a_g_3_z */
    p[40] = 0.05;     /* I_sw_3 */
    p[41] = 0.03;     /* I_tw_3 */
    p[42] = 0.0;     /* I_sg_3 */
    p[43] = 0.0;     /* I_gg_3 */
    p[44] = 0.01;     /* I_tg_3 */
    p[45] = 144.0;     /* omega_swr_3 */
    p[46] = 1.0;     /* b_1_x */
    p[47] = 0.0;     /* b_1_y */
    p[48] = 0.0;     /* b_1_z */
    p[49] = 1.0;     /* r0_1_x */
    p[50] = 0.0;     /* r0_1_y */
    p[51] = 0.0;     /* r0_1_z */
    p[52] = 0.0;     /* n_1_x */
    p[53] = 0.0;     /* n_1_y */
    p[54] = 1.0;     /* n_1_z */
    p[55] = 0.1;     /* rho_1 */
    p[56] = 1.0;     /* l_1 */
    p[57] = 0.0031935;     /* EI_1 */
    p[58] = 0.0;     /* b_2_x */
    p[59] = 1.0;     /* b_2_y */
    p[60] = 0.0;     /* b_2_z */
    p[61] = 0.0;     /* r0_2_x */
    p[62] = 1.0;     /* r0_2_y */
    p[63] = 0.0;     /* r0_2_z */
    p[64] = 1.0;     /* n_2_x */
    p[65] = 0.0;     /* n_2_y */
    p[66] = 0.0;     /* n_2_z */
    p[67] = 0.1;     /* rho_2 */
    p[68] = 1.0;     /* l_2 */
    p[69] = 0.0031935;     /* EI_2 */
    p[70] = 0.0;     /* b_3_x */
    p[71] = 0.0;     /* b_3_y */
    p[72] = 1.0;     /* b_3_z */
    p[73] = 0.0;     /* r0_3_x */
    p[74] = 0.0;     /* r0_3_y */
    p[75] = 1.0;     /* r0_3_z */
    p[76] = 0.0;     /* n_3_x */
    p[77] = 1.0;     /* n_3_y */
    p[78] = 0.0;     /* n_3_z */
    p[79] = 0.1;     /* rho_3 */
    p[80] = 1.0;     /* l_3 */
    p[81] = 0.0031935;     /* EI_3 */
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
    pd[205] = p[10];
    pd[207] = p[22];
    pd[209] = p[34];
    pd[211] = p[11];
    pd[213] = p[23];
    pd[215] = p[35];
    pd[217] = p[12];
    pd[219] = p[24];
    pd[221] = p[36];
    pd[223] = p[21];
    pd[224] = p[18];
    pd[225] = p[16];
    pd[227] = p[33];
    pd[228] = p[30];
    pd[229] = p[28];
    pd[231] = p[45];
    pd[232] = p[42];
    pd[233] = p[40];
    pd[243] = p[52];
    pd[244] = p[53];
    pd[245] = p[54];
    pd[289] = p[64];
    pd[290] = p[65];
    pd[291] = p[66];
    pd[335] = p[76];
    pd[336] = p[77];
    pd[337] = p[78];
    const double a3 = p[16]*p[21];
    wk[0] = a3;
    pd[150] = a3*p[10];
    pd[166] = a3*p[11];
    pd[181] = a3*p[12];
    const double a4 = p[28]*p[33];
    wk[1] = a4;
    pd[152] = a4*p[22];
    pd[168] = a4*p[23];
    pd[183] = a4*p[24];
    const double a5 = p[40]*p[45];
    wk[2] = a5;
    pd[154] = a5*p[34];
    pd[170] = a5*p[35];
    pd[185] = a5*p[36];
    const double a6 = 1.0/a2;
    wk[3] = a6;
    pd[202] = a6;
    const double a7 = 1.0/a1;
    wk[4] = a7;
    pd[203] = a7;
    const double a8 = 1.0/a0;
    wk[5] = a8;
    pd[204] = a8;
    const double a9 = p[20] + p[17];
    wk[6] = a9;
    pd[226] = a9;
    const double a10 = p[32] + p[29];
    wk[7] = a10;
    pd[230] = a10;
    const double a11 = p[44] + p[41];
    wk[8] = a11;
    pd[234] = a11;
    const double a12 = p[56]*p[55];
    wk[9] = a12;
    pd[241] = 2.0*a12;
    pd[262] = 0.39149587801981289*a12;
    pd[280] = 0.21696794755535964*a12;
    const double a13 = 1.0*a12;
    wk[10] = a13;
    const double a14 = a13;
    if (!(a14 > 0.0) || !isfinite(a14)) return 2;
    const double a15 = a13;
    if (!(a15 > 0.0) || !isfinite(a15)) return 2;
    const double a16 = 1.0/a15;
    wk[11] = a16;
    pd[200] = a16;
    const double a17 = 1.0/a14;
    wk[12] = a17;
    pd[201] = a17;
    const double a18 = p[68]*p[67];
    wk[13] = a18;
    pd[287] = 2.0*a18;
    pd[308] = 0.39149587801981289*a18;
    pd[326] = 0.21696794755535964*a18;
    const double a19 = 1.0*a18;
    wk[14] = a19;
    const double a20 = a19;
    if (!(a20 > 0.0) || !isfinite(a20)) return 2;
    const double a21 = a19;
    if (!(a21 > 0.0) || !isfinite(a21)) return 2;
    const double a22 = 1.0/a21;
    wk[15] = a22;
    pd[198] = a22;
    const double a23 = 1.0/a20;
    wk[16] = a23;
    pd[199] = a23;
    const double a24 = p[80]*p[79];
    wk[17] = a24;
    pd[333] = 2.0*a24;
    pd[354] = 0.39149587801981289*a24;
    pd[372] = 0.21696794755535964*a24;
    const double a25 = 1.0*a24;
    wk[18] = a25;
    const double a26 = a25;
    if (!(a26 > 0.0) || !isfinite(a26)) return 2;
    const double a27 = a25;
    if (!(a27 > 0.0) || !isfinite(a27)) return 2;
    const double a28 = 1.0/a27;
    wk[19] = a28;
    pd[196] = a28;
    const double a29 = 1.0/a26;
    wk[20] = a29;
    pd[197] = a29;
    const double a30 = p[15]*p[10];
    wk[21] = a30;
    const double a31 = p[13]*p[12] - a30;
    pd[167] = a3*a31;
    pd[212] = a31;
    const double a32 = p[43]*p[39] + p[41]*p[39];
    wk[22] = a32;
    const double a33 = a32*a6;
    wk[23] = a33;
    pd[189] = a33;
    const double a34 = 0.78299175603962579*p[55];
    const double a35 = a34*p[49];
    wk[24] = a35;
    pd[246] = a35;
    const double a36 = a34*p[50];
    wk[25] = a36;
    pd[247] = a36;
    const double a37 = a34*p[51];
    wk[26] = a37;
    pd[248] = a37;
    const double a38 = p[52]*p[50];
    const double a39 = p[53]*p[49];
    pd[0] = a34*a38 - a34*a39;
    const double a40 = 0.43393589511071928*p[55];
    pd[1] = a38*a40 - a39*a40;
    const double a41 = a40*p[49];
    wk[27] = a41;
    pd[267] = a41;
    const double a42 = a40*p[50];
    wk[28] = a42;
    pd[268] = a42;
    const double a43 = a40*p[51];
    wk[29] = a43;
    pd[269] = a43;
    const double a44 = p[52]*p[51];
    const double a45 = p[54]*p[49];
    pd[6] = a34*a44 - a34*a45;
    pd[7] = a44*a40 - a45*a40;
    const double a46 = p[53]*p[51];
    const double a47 = p[54]*p[50];
    pd[12] = a46*a34 - a47*a34;
    pd[13] = a46*a40 - a47*a40;
    const double a48 = 1.0/p[56];
    const double a49 = a48*p[49];
    wk[30] = a49;
    pd[252] = a49;
    const double a50 = a48*p[50];
    wk[31] = a50;
    pd[253] = a50;
    const double a51 = a48*p[51];
    wk[32] = a51;
    pd[254] = a51;
    const double a52 = a46 - a47;
    wk[33] = a52;
    const double a53 = a52*a48;
    wk[34] = a53;
    pd[238] = a53;
    const double a54 = a45 - a44;
    wk[35] = a54;
    const double a55 = a54*a48;
    wk[36] = a55;
    pd[239] = a55;
    const double a56 = a38 - a39;
    wk[37] = a56;
    const double a57 = a56*a48;
    wk[38] = a57;
    pd[240] = a57;
    const double a58 = 0.78299175603962579*a12;
    wk[39] = a58;
    const double a59 = a58*p[52];
    wk[40] = a59;
    pd[258] = a59;
    const double a60 = a58*p[53];
    wk[41] = a60;
    pd[259] = a60;
    const double a61 = a58*p[54];
    wk[42] = a61;
    pd[260] = a61;
    const double a62 = (p[56]*p[56]*p[56]);
    wk[43] = a62;
    const double a63 = p[57]/a62;
    pd[261] = 12.362363368326191*a63;
    pd[279] = 485.51881851337106*a63;
    const double a64 = 0.43393589511071928*a12;
    wk[44] = a64;
    const double a65 = a64*p[52];
    wk[45] = a65;
    pd[276] = a65;
    const double a66 = a64*p[53];
    wk[46] = a66;
    pd[277] = a66;
    const double a67 = a64*p[54];
    wk[47] = a67;
    pd[278] = a67;
    const double a68 = 0.78299175603962579*p[67];
    const double a69 = a68*p[61];
    wk[48] = a69;
    pd[292] = a69;
    const double a70 = a68*p[62];
    wk[49] = a70;
    pd[293] = a70;
    const double a71 = a68*p[63];
    wk[50] = a71;
    pd[294] = a71;
    const double a72 = p[64]*p[62];
    const double a73 = p[65]*p[61];
    pd[2] = a68*a72 - a68*a73;
    const double a74 = 0.43393589511071928*p[67];
    pd[3] = a72*a74 - a73*a74;
    const double a75 = a74*p[61];
    wk[51] = a75;
    pd[313] = a75;
    const double a76 = a74*p[62];
    wk[52] = a76;
    pd[314] = a76;
    const double a77 = a74*p[63];
    wk[53] = a77;
    pd[315] = a77;
    const double a78 = p[64]*p[63];
    const double a79 = p[66]*p[61];
    pd[8] = a68*a78 - a68*a79;
    pd[9] = a78*a74 - a79*a74;
    const double a80 = p[65]*p[63];
    const double a81 = p[66]*p[62];
    pd[14] = a80*a68 - a81*a68;
    pd[15] = a80*a74 - a81*a74;
    const double a82 = 1.0/p[68];
    const double a83 = a82*p[61];
    wk[54] = a83;
    pd[298] = a83;
    const double a84 = a82*p[62];
    wk[55] = a84;
    pd[299] = a84;
    const double a85 = a82*p[63];
    wk[56] = a85;
    pd[300] = a85;
    const double a86 = a80 - a81;
    wk[57] = a86;
    const double a87 = a86*a82;
    wk[58] = a87;
    pd[284] = a87;
    const double a88 = a79 - a78;
    wk[59] = a88;
    const double a89 = a88*a82;
    wk[60] = a89;
    pd[285] = a89;
    const double a90 = a72 - a73;
    wk[61] = a90;
    const double a91 = a90*a82;
    wk[62] = a91;
    pd[286] = a91;
    const double a92 = a68*p[68];
    wk[63] = a92;
    const double a93 = a92*p[64];
    wk[64] = a93;
    pd[304] = a93;
    const double a94 = a92*p[66];
    wk[65] = a94;
    pd[306] = a94;
    const double a95 = p[68]*p[65];
    const double a96 = a95*a68;
    wk[66] = a96;
    pd[305] = a96;
    const double a97 = a95*a74;
    wk[67] = a97;
    pd[323] = a97;
    const double a98 = (p[68]*p[68]*p[68]);
    wk[68] = a98;
    const double a99 = p[69]/a98;
    pd[307] = 12.362363368326191*a99;
    pd[325] = 485.51881851337106*a99;
    const double a100 = a74*p[68];
    wk[69] = a100;
    const double a101 = a100*p[64];
    wk[70] = a101;
    pd[322] = a101;
    const double a102 = a100*p[66];
    wk[71] = a102;
    pd[324] = a102;
    const double a103 = 0.78299175603962579*p[79];
    wk[72] = a103;
    const double a104 = a103*p[73];
    wk[73] = a104;
    pd[338] = a104;
    const double a105 = a103*p[74];
    wk[74] = a105;
    pd[339] = a105;
    const double a106 = a103*p[75];
    wk[75] = a106;
    pd[340] = a106;
    const double a107 = p[76]*p[74];
    const double a108 = p[77]*p[73];
    pd[4] = a107*a103 - a108*a103;
    const double a109 = 0.43393589511071928*p[79];
    wk[76] = a109;
    pd[5] = a107*a109 - a108*a109;
    const double a110 = a109*p[73];
    wk[77] = a110;
    pd[359] = a110;
    const double a111 = a109*p[74];
    wk[78] = a111;
    pd[360] = a111;
    const double a112 = a109*p[75];
    wk[79] = a112;
    pd[361] = a112;
    const double a113 = p[76]*p[75];
    const double a114 = p[78]*p[73];
    pd[10] = a103*a113 - a114*a103;
    pd[11] = a109*a113 - a114*a109;
    const double a115 = p[77]*p[75];
    const double a116 = p[78]*p[74];
    pd[16] = a115*a103 - a116*a103;
    pd[17] = a109*a115 - a109*a116;
    const double a117 = 1.0/p[80];
    const double a118 = a117*p[73];
    wk[80] = a118;
    pd[344] = a118;
    const double a119 = a117*p[74];
    wk[81] = a119;
    pd[345] = a119;
    const double a120 = a117*p[75];
    wk[82] = a120;
    pd[346] = a120;
    const double a121 = a115 - a116;
    wk[83] = a121;
    const double a122 = a117*a121;
    wk[84] = a122;
    pd[330] = a122;
    const double a123 = a114 - a113;
    wk[85] = a123;
    const double a124 = a123*a117;
    wk[86] = a124;
    pd[331] = a124;
    const double a125 = a107 - a108;
    wk[87] = a125;
    const double a126 = a125*a117;
    wk[88] = a126;
    pd[332] = a126;
    const double a127 = 0.78299175603962579*a24;
    wk[89] = a127;
    const double a128 = a127*p[76];
    wk[90] = a128;
    pd[350] = a128;
    const double a129 = a127*p[77];
    wk[91] = a129;
    pd[351] = a129;
    const double a130 = a127*p[78];
    wk[92] = a130;
    pd[352] = a130;
    const double a131 = (p[80]*p[80]*p[80]);
    wk[93] = a131;
    const double a132 = p[81]/a131;
    pd[353] = 12.362363368326191*a132;
    pd[371] = 485.51881851337106*a132;
    const double a133 = 0.43393589511071928*a24;
    wk[94] = a133;
    const double a134 = a133*p[76];
    wk[95] = a134;
    pd[368] = a134;
    const double a135 = a133*p[77];
    wk[96] = a135;
    pd[369] = a135;
    const double a136 = a133*p[78];
    wk[97] = a136;
    pd[370] = a136;
    const double a137 = 1.0*p[55];
    wk[98] = a137;
    const double a138 = a137*a48;
    wk[99] = a138;
    const double a139 = a13*(p[52]*p[52]) + a138*(p[49]*p[49]);
    wk[100] = a139;
    pd[39] = a139;
    const double a140 = a13*(p[53]*p[53]) + a138*(p[50]*p[50]);
    wk[101] = a140;
    pd[88] = a140;
    const double a141 = a13*(p[54]*p[54]) + a138*(p[51]*p[51]);
    wk[102] = a141;
    pd[120] = a141;
    const double a142 = a13*p[53];
    wk[103] = a142;
    const double a143 = a142*p[54] + a137*a51*p[50];
    wk[104] = a143;
    pd[98] = a143;
    const double a144 = a137*p[49];
    const double a145 = a144*a50 + a142*p[52];
    wk[105] = a145;
    pd[49] = a145;
    const double a146 = a13*p[54];
    wk[106] = a146;
    const double a147 = a144*a51 + a146*p[52];
    wk[107] = a147;
    pd[66] = a147;
    const double a148 = 1.0*p[67];
    wk[108] = a148;
    const double a149 = a148*a82;
    wk[109] = a149;
    const double a150 = a149*(p[61]*p[61]) + a19*(p[64]*p[64]);
    wk[110] = a150;
    pd[42] = a150;
    const double a151 = a149*(p[62]*p[62]) + a19*(p[65]*p[65]);
    wk[111] = a151;
    pd[91] = a151;
    const double a152 = a149*(p[63]*p[63]) + a19*(p[66]*p[66]);
    wk[112] = a152;
    pd[123] = a152;
    const double a153 = 1.0*p[79];
    wk[113] = a153;
    const double a154 = a117*a153;
    wk[114] = a154;
    const double a155 = a154*(p[73]*p[73]) + a25*(p[76]*p[76]);
    wk[115] = a155;
    pd[45] = a155;
    const double a156 = a154*(p[74]*p[74]) + a25*(p[77]*p[77]);
    wk[116] = a156;
    pd[94] = a156;
    const double a157 = a154*(p[75]*p[75]) + a25*(p[78]*p[78]);
    wk[117] = a157;
    pd[126] = a157;
    const double a158 = a25*p[76];
    wk[118] = a158;
    const double a159 = a158*p[78] + a118*a153*p[75];
    wk[119] = a159;
    pd[72] = a159;
    const double a160 = a19*p[65];
    wk[120] = a160;
    const double a161 = p[61]*p[67];
    wk[121] = a161;
    const double a162 = a160*p[64] + 1.0*a161*a84;
    wk[122] = a162;
    pd[52] = a162;
    const double a163 = p[63]*p[67];
    wk[123] = a163;
    const double a164 = 1.0*a163;
    const double a165 = a164*a83 + a19*p[64]*p[66];
    wk[124] = a165;
    pd[69] = a165;
    const double a166 = a160*p[66] + a164*a84;
    wk[125] = a166;
    pd[101] = a166;
    const double a167 = a52*a34;
    const double a168 = a167;
    wk[126] = a168;
    const double a169 = a168*a17;
    wk[127] = a169;
    pd[129] = a169;
    const double a170 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    wk[128] = a170;
    const double a171 = a167*a170;
    wk[129] = a171;
    pd[249] = a171;
    const double a172 = a34*a54;
    const double a173 = a172*a170;
    wk[130] = a173;
    pd[250] = a173;
    const double a174 = a172;
    wk[131] = a174;
    const double a175 = a174*a17;
    wk[132] = a175;
    pd[135] = a175;
    const double a176 = a34*a56;
    const double a177 = a176*a170;
    wk[133] = a177;
    pd[251] = a177;
    const double a178 = a176;
    wk[134] = a178;
    const double a179 = a178*a17;
    wk[135] = a179;
    pd[142] = a179;
    const double a180 = a52*a40;
    const double a181 = a170*a180;
    wk[136] = a181;
    pd[270] = a181;
    const double a182 = a180;
    wk[137] = a182;
    const double a183 = a182*a16;
    wk[138] = a183;
    pd[130] = a183;
    const double a184 = a54*a40;
    const double a185 = a170*a184;
    wk[139] = a185;
    pd[271] = a185;
    const double a186 = a184;
    wk[140] = a186;
    const double a187 = a186*a16;
    wk[141] = a187;
    pd[136] = a187;
    const double a188 = a56*a40;
    const double a189 = a170*a188;
    wk[142] = a189;
    pd[272] = a189;
    const double a190 = a188;
    wk[143] = a190;
    const double a191 = a190*a16;
    wk[144] = a191;
    pd[143] = a191;
    const double a192 = a86*a68;
    const double a193 = a192;
    wk[145] = a193;
    const double a194 = a193*a23;
    wk[146] = a194;
    pd[131] = a194;
    const double a195 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    wk[147] = a195;
    const double a196 = a192*a195;
    wk[148] = a196;
    pd[295] = a196;
    const double a197 = a68*a88;
    const double a198 = a197*a195;
    wk[149] = a198;
    pd[296] = a198;
    const double a199 = a197;
    wk[150] = a199;
    const double a200 = a199*a23;
    wk[151] = a200;
    pd[137] = a200;
    const double a201 = a68*a90;
    const double a202 = a201*a195;
    wk[152] = a202;
    pd[297] = a202;
    const double a203 = a201;
    wk[153] = a203;
    const double a204 = a203*a23;
    wk[154] = a204;
    pd[144] = a204;
    const double a205 = a86*a74;
    const double a206 = a195*a205;
    wk[155] = a206;
    pd[316] = a206;
    const double a207 = a205;
    wk[156] = a207;
    const double a208 = a207*a22;
    wk[157] = a208;
    pd[132] = a208;
    const double a209 = a88*a74;
    const double a210 = a195*a209;
    wk[158] = a210;
    pd[317] = a210;
    const double a211 = a209;
    wk[159] = a211;
    const double a212 = a211*a22;
    wk[160] = a212;
    pd[138] = a212;
    const double a213 = a90*a74;
    const double a214 = a195*a213;
    wk[161] = a214;
    pd[318] = a214;
    const double a215 = a213;
    wk[162] = a215;
    const double a216 = a215*a22;
    wk[163] = a216;
    pd[145] = a216;
    const double a217 = a121*a103;
    wk[164] = a217;
    const double a218 = a217;
    wk[165] = a218;
    const double a219 = a218*a29;
    wk[166] = a219;
    pd[133] = a219;
    const double a220 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    wk[167] = a220;
    return 0;
}

/* part 2 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_1_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a3 = wk[0];
    const double a4 = wk[1];
    const double a5 = wk[2];
    const double a6 = wk[3];
    const double a7 = wk[4];
    const double a8 = wk[5];
    const double a10 = wk[7];
    const double a11 = wk[8];
    const double a12 = wk[9];
    const double a16 = wk[11];
    const double a17 = wk[12];
    const double a18 = wk[13];
    const double a23 = wk[16];
    const double a24 = wk[17];
    const double a25 = wk[18];
    const double a28 = wk[19];
    const double a29 = wk[20];
    const double a35 = wk[24];
    const double a36 = wk[25];
    const double a37 = wk[26];
    const double a41 = wk[27];
    const double a42 = wk[28];
    const double a43 = wk[29];
    const double a49 = wk[30];
    const double a50 = wk[31];
    const double a51 = wk[32];
    const double a52 = wk[33];
    const double a53 = wk[34];
    const double a54 = wk[35];
    const double a55 = wk[36];
    const double a56 = wk[37];
    const double a57 = wk[38];
    const double a58 = wk[39];
    const double a59 = wk[40];
    const double a60 = wk[41];
    const double a61 = wk[42];
    const double a64 = wk[44];
    const double a65 = wk[45];
    const double a66 = wk[46];
    const double a67 = wk[47];
    const double a69 = wk[48];
    const double a70 = wk[49];
    const double a83 = wk[54];
    const double a84 = wk[55];
    const double a85 = wk[56];
    const double a86 = wk[57];
    const double a87 = wk[58];
    const double a88 = wk[59];
    const double a89 = wk[60];
    const double a90 = wk[61];
    const double a91 = wk[62];
    const double a92 = wk[63];
    const double a93 = wk[64];
    const double a94 = wk[65];
    const double a96 = wk[66];
    const double a103 = wk[72];
    const double a109 = wk[76];
    const double a118 = wk[80];
    const double a120 = wk[82];
    const double a121 = wk[83];
    const double a122 = wk[84];
    const double a123 = wk[85];
    const double a124 = wk[86];
    const double a125 = wk[87];
    const double a126 = wk[88];
    const double a137 = wk[98];
    const double a138 = wk[99];
    const double a139 = wk[100];
    const double a140 = wk[101];
    const double a141 = wk[102];
    const double a143 = wk[104];
    const double a145 = wk[105];
    const double a147 = wk[107];
    const double a148 = wk[108];
    const double a149 = wk[109];
    const double a150 = wk[110];
    const double a151 = wk[111];
    const double a152 = wk[112];
    const double a153 = wk[113];
    const double a154 = wk[114];
    const double a155 = wk[115];
    const double a156 = wk[116];
    const double a157 = wk[117];
    const double a159 = wk[119];
    const double a161 = wk[121];
    const double a162 = wk[122];
    const double a163 = wk[123];
    const double a165 = wk[124];
    const double a166 = wk[125];
    const double a168 = wk[126];
    const double a169 = wk[127];
    const double a170 = wk[128];
    const double a171 = wk[129];
    const double a173 = wk[130];
    const double a174 = wk[131];
    const double a175 = wk[132];
    const double a177 = wk[133];
    const double a178 = wk[134];
    const double a179 = wk[135];
    const double a181 = wk[136];
    const double a182 = wk[137];
    const double a183 = wk[138];
    const double a185 = wk[139];
    const double a186 = wk[140];
    const double a187 = wk[141];
    const double a189 = wk[142];
    const double a190 = wk[143];
    const double a191 = wk[144];
    const double a193 = wk[145];
    const double a194 = wk[146];
    const double a195 = wk[147];
    const double a196 = wk[148];
    const double a198 = wk[149];
    const double a199 = wk[150];
    const double a200 = wk[151];
    const double a202 = wk[152];
    const double a203 = wk[153];
    const double a204 = wk[154];
    const double a207 = wk[156];
    const double a208 = wk[157];
    const double a211 = wk[159];
    const double a212 = wk[160];
    const double a215 = wk[162];
    const double a216 = wk[163];
    const double a217 = wk[164];
    const double a218 = wk[165];
    const double a219 = wk[166];
    const double a220 = wk[167];
    const double a221 = a220*a217;
    wk[168] = a221;
    pd[341] = a221;
    const double a222 = a123*a103;
    const double a223 = a222*a220;
    wk[169] = a223;
    pd[342] = a223;
    const double a224 = a222;
    wk[170] = a224;
    const double a225 = a224*a29;
    pd[139] = a225;
    const double a226 = a125*a103;
    const double a227 = a226*a220;
    wk[171] = a227;
    pd[343] = a227;
    const double a228 = a226;
    wk[172] = a228;
    const double a229 = a228*a29;
    pd[146] = a229;
    const double a230 = a109*a121;
    const double a231 = a220*a230;
    wk[173] = a231;
    pd[362] = a231;
    const double a232 = a230;
    wk[174] = a232;
    const double a233 = a28*a232;
    const double a234 = ((a155 + a150) + (a139 + p[0])) + ((a154*(a121*a121) + a149*(a86*a86)) + a138*(a52*a52)) - (((a233*a232 + a168*a169) + (a182*a183 + a193*a194)) + (a207*a208 + a218*a219));
    if (!(a234 > 0.0) || !isfinite(a234)) return 2;
    pd[134] = a233;
    const double a235 = 1.0/a234;
    wk[175] = a235;
    pd[20] = a235;
    const double a236 = a123*a109;
    const double a237 = a220*a236;
    wk[176] = a237;
    pd[363] = a237;
    const double a238 = a236;
    wk[177] = a238;
    const double a239 = a28*a238;
    pd[140] = a239;
    const double a240 = a125*a109;
    const double a241 = a220*a240;
    wk[178] = a241;
    pd[364] = a241;
    const double a242 = a240;
    wk[179] = a242;
    const double a243 = a28*a242;
    pd[147] = a243;
    const double a244 = a125*a153;
    const double a245 = ((a147 + a159) + (a165 + a122*a244)) + (a148*a87*a90 + a137*a57*a52) - (((a243*a232 + a168*a179) + (a182*a191 + a193*a204)) + (a207*a216 + a218*a229));
    wk[180] = a245;
    pd[29] = a245;
    const double a246 = a245*a235;
    pd[148] = a246;
    const double a247 = p[15]*p[11];
    wk[181] = a247;
    const double a248 = p[14]*p[12];
    wk[182] = a248;
    const double a249 = a247 - a248;
    pd[151] = a3*a249;
    pd[206] = a249;
    const double a250 = p[27]*p[23];
    const double a251 = p[26]*p[24];
    const double a252 = a250 - a251;
    pd[153] = a4*a252;
    pd[208] = a252;
    const double a253 = p[39]*p[35];
    const double a254 = p[38]*p[36];
    const double a255 = a253 - a254;
    pd[155] = a5*a255;
    pd[210] = a255;
    const double a256 = p[17]*p[13];
    wk[183] = a256;
    const double a257 = a256 + p[19]*p[13];
    wk[184] = a257;
    const double a258 = a257*a8;
    wk[185] = a258;
    pd[156] = a258;
    const double a259 = p[29]*p[25];
    wk[186] = a259;
    const double a260 = a259 + p[31]*p[25];
    wk[187] = a260;
    const double a261 = a7*a260;
    wk[188] = a261;
    pd[157] = a261;
    const double a262 = p[25]*p[24];
    const double a263 = p[27]*p[22];
    const double a264 = a262 - a263;
    pd[169] = a4*a264;
    pd[214] = a264;
    const double a265 = p[37]*p[36];
    const double a266 = p[39]*p[34];
    const double a267 = a265 - a266;
    pd[171] = a5*a267;
    pd[216] = a267;
    const double a268 = p[14]*p[10];
    wk[189] = a268;
    const double a269 = p[13]*p[11];
    wk[190] = a269;
    const double a270 = a268 - a269;
    pd[182] = a3*a270;
    pd[218] = a270;
    const double a271 = p[26]*p[22];
    wk[191] = a271;
    const double a272 = p[25]*p[23];
    wk[192] = a272;
    const double a273 = a271 - a272;
    pd[184] = a4*a273;
    pd[220] = a273;
    const double a274 = p[38]*p[34];
    const double a275 = p[37]*p[35];
    const double a276 = a274 - a275;
    pd[186] = a5*a276;
    pd[222] = a276;
    const double a277 = p[19]*p[15];
    wk[193] = a277;
    const double a278 = a277 + p[17]*p[15];
    wk[194] = a278;
    const double a279 = a278*a8;
    wk[195] = a279;
    pd[187] = a279;
    const double a280 = p[31]*p[27];
    wk[196] = a280;
    const double a281 = a280 + p[29]*p[27];
    wk[197] = a281;
    const double a282 = a281*a7;
    wk[198] = a282;
    pd[188] = a282;
    const double a283 = (a53*p[46] + a57*p[48]) + a55*p[47];
    wk[199] = a283;
    const double a284 = 1.5659835120792516*a283;
    const double a285 = a12*a284;
    pd[242] = a285;
    const double a286 = 0.86787179022143857*a283;
    const double a287 = a12*a286;
    pd[266] = a287;
    const double a288 = (a89*p[59] + a87*p[58]) + a91*p[60];
    wk[200] = a288;
    const double a289 = 1.5659835120792516*a288;
    const double a290 = a289*a18;
    pd[288] = a290;
    const double a291 = 0.86787179022143857*a288;
    wk[201] = a291;
    const double a292 = a291*a18;
    wk[202] = a292;
    pd[312] = a292;
    const double a293 = (a124*p[71] + a122*p[70]) + a126*p[72];
    wk[203] = a293;
    const double a294 = 1.5659835120792516*a293;
    wk[204] = a294;
    const double a295 = a294*a24;
    wk[205] = a295;
    pd[334] = a295;
    const double a296 = 0.86787179022143857*a293;
    wk[206] = a296;
    const double a297 = a296*a24;
    wk[207] = a297;
    pd[358] = a297;
    const double a298 = p[74]*p[79];
    wk[208] = a298;
    const double a299 = 1.0*a298;
    wk[209] = a299;
    const double a300 = a25*p[77];
    wk[210] = a300;
    const double a301 = a118*a299 + a300*p[76];
    pd[55] = a301;
    const double a302 = a120*a299 + a300*p[78];
    pd[104] = a302;
    const double a303 = a148*a89;
    const double a304 = a137*a54;
    const double a305 = ((a162 + a301) + (a145 + a303*a86)) + (a53*a304 + a153*a124*a121) - (((a239*a232 + a168*a175) + (a182*a187 + a193*a200)) + (a207*a212 + a218*a225));
    wk[211] = a305;
    pd[23] = a305;
    const double a306 = a305*a235;
    const double a307 = ((a151 + a156) + (a140 + p[0])) + ((a154*(a123*a123) + a149*(a88*a88)) + a138*(a54*a54)) - (((a239*a238 + a305*a306) + (a174*a175 + a186*a187)) + ((a199*a200 + a211*a212) + a224*a225));
    if (!(a307 > 0.0) || !isfinite(a307)) return 2;
    pd[141] = a306;
    const double a308 = 1.0/a307;
    pd[25] = a308;
    const double a309 = ((a166 + a302) + (a143 + a124*a244)) + (a303*a90 + a304*a57) - (((a243*a238 + a305*a246) + (a174*a179 + a186*a191)) + ((a199*a204 + a211*a216) + a224*a229));
    pd[27] = a309;
    const double a310 = a309*a308;
    const double a311 = ((a157 + a141) + (a152 + p[0])) + ((a154*(a125*a125) + a149*(a90*a90)) + a138*(a56*a56)) - (((a243*a242 + a245*a246) + (a309*a310 + a178*a179)) + ((a190*a191 + a203*a204) + (a215*a216 + a228*a229)));
    if (!(a311 > 0.0) || !isfinite(a311)) return 2;
    pd[149] = a310;
    const double a312 = 1.0/a311;
    pd[31] = a312;
    const double a313 = p[41]*p[37];
    wk[212] = a313;
    const double a314 = p[43]*p[37];
    wk[213] = a314;
    const double a315 = a313 + a314;
    wk[214] = a315;
    const double a316 = a315*a6;
    wk[215] = a316;
    pd[158] = a316;
    const double a317 = p[17]*p[14];
    wk[216] = a317;
    const double a318 = p[19]*p[14];
    wk[217] = a318;
    const double a319 = a317 + a318;
    wk[218] = a319;
    const double a320 = a319*a8;
    wk[219] = a320;
    pd[172] = a320;
    const double a321 = p[29]*p[26];
    wk[220] = a321;
    const double a322 = p[31]*p[26];
    wk[221] = a322;
    const double a323 = a321 + a322;
    wk[222] = a323;
    const double a324 = a323*a7;
    wk[223] = a324;
    pd[173] = a324;
    const double a325 = p[41]*p[38];
    wk[224] = a325;
    const double a326 = p[43]*p[38];
    wk[225] = a326;
    const double a327 = a325 + a326;
    wk[226] = a327;
    const double a328 = a327*a6;
    wk[227] = a328;
    pd[174] = a328;
    const double a329 = p[42] + p[40];
    wk[228] = a329;
    const double a330 = 2*p[35];
    const double a331 = a266*a330;
    const double a332 = a330*a265;
    const double a333 = -a332;
    const double a334 = -a331;
    pd[86] = a329*(a331 + a333) + a11*(a334 + a332);
    const double a335 = 2*a274;
    const double a336 = a335*p[36];
    const double a337 = -a336;
    pd[37] = a329*(a336 + a334) + a11*(a331 + a337);
    pd[118] = a329*(a337 + a332) + a11*(a336 + a333);
    const double a338 = a254*p[35];
    const double a339 = (p[34]*p[34]);
    wk[229] = a339;
    const double a340 = a339*p[39];
    const double a341 = a265*p[34];
    const double a342 = (p[35]*p[35]);
    wk[230] = a342;
    const double a343 = a342*p[39];
    pd[62] = a329*(a338 + a340 - (a341 + a343)) + a11*(a341 + a343 - (a338 + a340));
    const double a344 = (p[36]*p[36]);
    wk[231] = a344;
    const double a345 = a344*p[38];
    const double a346 = a275*p[34];
    const double a347 = a253*p[36];
    const double a348 = a339*p[38];
    pd[79] = a329*(a345 + a346 - (a347 + a348)) + a11*(a347 + a348 - (a345 + a346));
    const double a349 = a266*p[36];
    const double a350 = a342*p[37];
    const double a351 = a274*p[35];
    const double a352 = a344*p[37];
    pd[111] = a329*(a349 + a350 - (a351 + a352)) + a11*(a351 + a352 - (a349 + a350));
    const double a353 = 2*a253*a254;
    const double a354 = (p[39]*p[39]);
    wk[232] = a354;
    const double a355 = a354*a342;
    const double a356 = (p[38]*p[38]);
    wk[233] = a356;
    const double a357 = a356*a344;
    const double a358 = a355 + a357 - a353;
    wk[234] = a358;
    pd[38] = a329*(a353 + a339 - (a355 + a357)) + a11*(a358 - a339);
    const double a359 = 2*a266*a265;
    const double a360 = a354*a339;
    const double a361 = (p[37]*p[37]);
    wk[235] = a361;
    const double a362 = a361*a344;
    const double a363 = a360 + a362 - a359;
    wk[236] = a363;
    pd[87] = a329*(a342 + a359 - (a360 + a362)) + a11*(a363 - a342);
    const double a364 = a335*a275;
    const double a365 = a356*a339;
    const double a366 = a361*a342;
    const double a367 = a365 + a366 - a364;
    wk[237] = a367;
    pd[119] = a329*(a344 + a364 - (a365 + a366)) + a11*(a367 - a344);
    const double a368 = p[34]*p[35];
    wk[238] = a368;
    const double a369 = a354*a368;
    const double a370 = a345*p[37];
    const double a371 = a254*a266;
    const double a372 = a253*a265;
    const double a373 = a371 + a372 - (a369 + a370);
    wk[239] = a373;
    pd[63] = a329*((a368 + a369) + a370 - (a371 + a372)) + a11*(a373 - a368);
    const double a374 = p[34]*p[36];
    wk[240] = a374;
    const double a375 = a356*a374;
    const double a376 = a343*p[37];
    const double a377 = a266*p[38]*p[35];
    const double a378 = a254*a275;
    const double a379 = a377 + a378 - (a375 + a376);
    wk[241] = a379;
    pd[80] = a329*((a374 + a375) + a376 - (a377 + a378)) + a11*(a379 - a374);
    const double a380 = p[35]*p[36];
    wk[242] = a380;
    const double a381 = a361*a380;
    const double a382 = a340*p[38];
    const double a383 = a266*a275;
    const double a384 = a274*a265;
    const double a385 = a383 + a384 - (a381 + a382);
    wk[243] = a385;
    pd[112] = a329*((a380 + a381) + a382 - (a383 + a384)) + a11*(a385 - a380);
    const double a386 = 2*p[24];
    const double a387 = a271*a386;
    const double a388 = a386*a272;
    const double a389 = -a388;
    const double a390 = p[30] + p[28];
    wk[244] = a390;
    const double a391 = -a387;
    pd[116] = a10*(a387 + a389) + a390*(a391 + a388);
    const double a392 = 2*a263;
    const double a393 = a392*p[23];
    const double a394 = -a393;
    pd[35] = a10*(a393 + a391) + a390*(a387 + a394);
    pd[84] = a10*(a394 + a388) + a390*(a393 + a389);
    const double a395 = (p[24]*p[24]);
    wk[245] = a395;
    const double a396 = a395*p[25];
    wk[246] = a396;
    const double a397 = a271*p[23];
    const double a398 = (p[23]*p[23]);
    wk[247] = a398;
    const double a399 = a398*p[25];
    const double a400 = a263*p[24];
    pd[109] = a10*(a396 + a397 - (a399 + a400)) + a390*(a399 + a400 - (a396 + a397));
    const double a401 = a262*p[22];
    const double a402 = a398*p[27];
    const double a403 = p[23]*p[24];
    wk[248] = a403;
    const double a404 = a403*p[26];
    const double a405 = (p[22]*p[22]);
    wk[249] = a405;
    const double a406 = a405*p[27];
    pd[60] = a10*(a401 + a402 - (a404 + a406)) + a390*(a404 + a406 - (a401 + a402));
    const double a407 = a403*p[27];
    const double a408 = a405*p[26];
    const double a409 = a395*p[26];
    const double a410 = a272*p[22];
    pd[77] = a10*(a407 + a408 - (a409 + a410)) + a390*(a409 + a410 - (a407 + a408));
    const double a411 = (p[27]*p[27]);
    wk[250] = a411;
    const double a412 = a411*a398;
    const double a413 = (p[26]*p[26]);
    wk[251] = a413;
    const double a414 = a413*a395;
    const double a415 = 2*a404*p[27];
    const double a416 = a412 + a414 - a415;
    wk[252] = a416;
    pd[36] = a10*(a416 - a405) + a390*(a405 + a415 - (a412 + a414));
    const double a417 = a405*a411;
    const double a418 = (p[25]*p[25]);
    wk[253] = a418;
    const double a419 = a418*a395;
    const double a420 = a392*a262;
    const double a421 = a417 + a419 - a420;
    wk[254] = a421;
    pd[85] = a10*(a421 - a398) + a390*(a398 + a420 - (a417 + a419));
    const double a422 = a405*a413;
    const double a423 = a418*a398;
    const double a424 = 2*a271*a272;
    const double a425 = a422 + a423 - a424;
    wk[255] = a425;
    pd[117] = a10*(a425 - a395) + a390*(a395 + a424 - (a422 + a423));
    const double a426 = a263*a272;
    const double a427 = a271*a262;
    const double a428 = a418*a403;
    const double a429 = a406*p[26];
    const double a430 = a426 + a427 - (a428 + a429);
    wk[256] = a430;
    pd[110] = a10*(a430 - a403) + a390*((a403 + a428) + a429 - (a426 + a427));
    const double a431 = a271*a250;
    const double a432 = a272*a251;
    const double a433 = p[22]*p[24];
    wk[257] = a433;
    const double a434 = a413*a433;
    const double a435 = a399*p[27];
    const double a436 = a431 + a432 - (a434 + a435);
    wk[258] = a436;
    pd[78] = a10*(a436 - a433) + a390*((a433 + a434) + a435 - (a431 + a432));
    const double a437 = (a51*p[48] + a50*p[47]) + a49*p[46];
    wk[259] = a437;
    const double a438 = a437*a58;
    const double a439 = p[55]*(p[56]*p[56]);
    wk[260] = a439;
    const double a440 = 0.56882574370991079*a439;
    const double a441 = -(a438 + a440);
    const double a442 = a49*a441 - a170*a59;
    pd[235] = a442;
    const double a443 = a50*a441 - a170*a60;
    pd[236] = a443;
    const double a444 = a51*a441 - a170*a61;
    pd[237] = a444;
    const double a445 = a53*a441;
    pd[255] = a445;
    const double a446 = a284*p[55];
    pd[40] = (a53*a442 + a49*(a445 + a446*p[49])) + p[52]*(a285*p[52] - a171);
    const double a447 = a55*a441;
    pd[256] = a447;
    const double a448 = a57*a441;
    pd[257] = a448;
    const double a449 = a447 + a446*p[50];
    const double a450 = a285*p[53] - a173;
    pd[50] = (a53*a443 + a49*a449) + a450*p[52];
    pd[89] = (a55*a443 + a50*a449) + a450*p[53];
    const double a451 = p[51]*p[55];
    wk[261] = a451;
    const double a452 = a448 + a451*a284;
    const double a453 = a285*p[54] - a177;
    pd[67] = (a53*a444 + a49*a452) + a453*p[52];
    pd[99] = (a55*a444 + a50*a452) + a453*p[53];
    pd[121] = (a57*a444 + a51*a452) + a453*p[54];
    const double a454 = a438 + a440;
    const double a455 = a454*p[52] - a170*a35;
    wk[262] = a455;
    const double a456 = a455*a17;
    wk[263] = a456;
    pd[159] = a456;
    const double a457 = a454*p[53] - a170*a36;
    wk[264] = a457;
    const double a458 = a457*a17;
    wk[265] = a458;
    pd[175] = a458;
    const double a459 = a454*p[54] - a170*a37;
    wk[266] = a459;
    const double a460 = a459*a17;
    wk[267] = a460;
    pd[190] = a460;
    const double a461 = a437*a64;
    const double a462 = 0.090766786886386966*a439;
    const double a463 = -(a461 + a462);
    const double a464 = a49*a463 - a170*a65;
    pd[263] = a464;
    const double a465 = a50*a463 - a170*a66;
    pd[264] = a465;
    const double a466 = a51*a463 - a170*a67;
    pd[265] = a466;
    const double a467 = a53*a463;
    pd[273] = a467;
    const double a468 = a286*p[55];
    pd[41] = (a53*a464 + a49*(a467 + a468*p[49])) + p[52]*(a287*p[52] - a181);
    const double a469 = a55*a463;
    pd[274] = a469;
    const double a470 = a57*a463;
    pd[275] = a470;
    const double a471 = a469 + a468*p[50];
    const double a472 = a287*p[53] - a185;
    pd[51] = (a53*a465 + a49*a471) + a472*p[52];
    pd[90] = (a55*a465 + a50*a471) + a472*p[53];
    const double a473 = a470 + a451*a286;
    const double a474 = a287*p[54] - a189;
    pd[68] = (a53*a466 + a49*a473) + a474*p[52];
    pd[100] = (a55*a466 + a50*a473) + a474*p[53];
    pd[122] = (a57*a466 + a51*a473) + a474*p[54];
    const double a475 = a461 + a462;
    const double a476 = a475*p[52] - a170*a41;
    wk[268] = a476;
    const double a477 = a476*a16;
    wk[269] = a477;
    pd[160] = a477;
    const double a478 = a475*p[53] - a170*a42;
    wk[270] = a478;
    const double a479 = a478*a16;
    wk[271] = a479;
    pd[176] = a479;
    const double a480 = a475*p[54] - a170*a43;
    wk[272] = a480;
    const double a481 = a480*a16;
    wk[273] = a481;
    pd[191] = a481;
    const double a482 = (a85*p[60] + a84*p[59]) + a83*p[58];
    wk[274] = a482;
    const double a483 = a482*a92;
    const double a484 = p[67]*(p[68]*p[68]);
    wk[275] = a484;
    const double a485 = 0.56882574370991079*a484;
    const double a486 = -(a483 + a485);
    const double a487 = a486*a83 - a93*a195;
    pd[281] = a487;
    const double a488 = a87*a486;
    pd[43] = (a87*a487 + a83*(a488 + a161*a289)) + p[64]*(a290*p[64] - a196);
    pd[301] = a488;
    const double a489 = a486*a84 - a96*a195;
    pd[282] = a489;
    const double a490 = a486*a85 - a94*a195;
    pd[283] = a490;
    const double a491 = a89*a486;
    pd[302] = a491;
    const double a492 = a91*a486;
    pd[303] = a492;
    const double a493 = a492 + a163*a289;
    const double a494 = a290*p[66] - a202;
    pd[70] = (a87*a490 + a493*a83) + a494*p[64];
    pd[102] = (a89*a490 + a493*a84) + a494*p[65];
    pd[124] = (a91*a490 + a493*a85) + a494*p[66];
    const double a495 = p[62]*p[67];
    wk[276] = a495;
    const double a496 = a491 + a495*a289;
    const double a497 = a290*p[65] - a198;
    pd[53] = (a87*a489 + a496*a83) + a497*p[64];
    pd[92] = (a89*a489 + a496*a84) + a497*p[65];
    const double a498 = a483 + a485;
    wk[277] = a498;
    const double a499 = a498*p[64] - a195*a69;
    wk[278] = a499;
    const double a500 = a499*a23;
    wk[279] = a500;
    pd[161] = a500;
    const double a501 = a498*p[65] - a195*a70;
    wk[280] = a501;
    const double a502 = a501*a23;
    wk[281] = a502;
    return 0;
}

/* part 3 of 3 of smallsat_cmg_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_cmg_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a9 = wk[6];
    const double a10 = wk[7];
    const double a11 = wk[8];
    const double a13 = wk[10];
    const double a19 = wk[14];
    const double a22 = wk[15];
    const double a23 = wk[16];
    const double a25 = wk[18];
    const double a28 = wk[19];
    const double a29 = wk[20];
    const double a30 = wk[21];
    const double a32 = wk[22];
    const double a33 = wk[23];
    const double a49 = wk[30];
    const double a50 = wk[31];
    const double a51 = wk[32];
    const double a52 = wk[33];
    const double a53 = wk[34];
    const double a54 = wk[35];
    const double a55 = wk[36];
    const double a56 = wk[37];
    const double a57 = wk[38];
    const double a62 = wk[43];
    const double a71 = wk[50];
    const double a75 = wk[51];
    const double a76 = wk[52];
    const double a77 = wk[53];
    const double a83 = wk[54];
    const double a84 = wk[55];
    const double a85 = wk[56];
    const double a86 = wk[57];
    const double a87 = wk[58];
    const double a88 = wk[59];
    const double a89 = wk[60];
    const double a90 = wk[61];
    const double a91 = wk[62];
    const double a97 = wk[67];
    const double a98 = wk[68];
    const double a100 = wk[69];
    const double a101 = wk[70];
    const double a102 = wk[71];
    const double a104 = wk[73];
    const double a105 = wk[74];
    const double a106 = wk[75];
    const double a110 = wk[77];
    const double a111 = wk[78];
    const double a112 = wk[79];
    const double a118 = wk[80];
    const double a119 = wk[81];
    const double a120 = wk[82];
    const double a121 = wk[83];
    const double a122 = wk[84];
    const double a123 = wk[85];
    const double a124 = wk[86];
    const double a125 = wk[87];
    const double a126 = wk[88];
    const double a127 = wk[89];
    const double a128 = wk[90];
    const double a129 = wk[91];
    const double a130 = wk[92];
    const double a131 = wk[93];
    const double a133 = wk[94];
    const double a134 = wk[95];
    const double a135 = wk[96];
    const double a136 = wk[97];
    const double a137 = wk[98];
    const double a142 = wk[103];
    const double a146 = wk[106];
    const double a153 = wk[113];
    const double a158 = wk[118];
    const double a160 = wk[120];
    const double a161 = wk[121];
    const double a163 = wk[123];
    const double a168 = wk[126];
    const double a170 = wk[128];
    const double a174 = wk[131];
    const double a178 = wk[134];
    const double a182 = wk[137];
    const double a186 = wk[140];
    const double a190 = wk[143];
    const double a193 = wk[145];
    const double a195 = wk[147];
    const double a199 = wk[150];
    const double a203 = wk[153];
    const double a206 = wk[155];
    const double a207 = wk[156];
    const double a210 = wk[158];
    const double a211 = wk[159];
    const double a214 = wk[161];
    const double a215 = wk[162];
    const double a218 = wk[165];
    const double a220 = wk[167];
    const double a221 = wk[168];
    const double a223 = wk[169];
    const double a224 = wk[170];
    const double a227 = wk[171];
    const double a228 = wk[172];
    const double a231 = wk[173];
    const double a232 = wk[174];
    const double a235 = wk[175];
    const double a237 = wk[176];
    const double a238 = wk[177];
    const double a241 = wk[178];
    const double a242 = wk[179];
    const double a245 = wk[180];
    const double a247 = wk[181];
    const double a248 = wk[182];
    const double a256 = wk[183];
    const double a257 = wk[184];
    const double a258 = wk[185];
    const double a259 = wk[186];
    const double a260 = wk[187];
    const double a261 = wk[188];
    const double a268 = wk[189];
    const double a269 = wk[190];
    const double a271 = wk[191];
    const double a272 = wk[192];
    const double a277 = wk[193];
    const double a278 = wk[194];
    const double a279 = wk[195];
    const double a280 = wk[196];
    const double a281 = wk[197];
    const double a282 = wk[198];
    const double a283 = wk[199];
    const double a288 = wk[200];
    const double a291 = wk[201];
    const double a292 = wk[202];
    const double a293 = wk[203];
    const double a294 = wk[204];
    const double a295 = wk[205];
    const double a296 = wk[206];
    const double a297 = wk[207];
    const double a298 = wk[208];
    const double a299 = wk[209];
    const double a300 = wk[210];
    const double a305 = wk[211];
    const double a313 = wk[212];
    const double a314 = wk[213];
    const double a315 = wk[214];
    const double a316 = wk[215];
    const double a317 = wk[216];
    const double a318 = wk[217];
    const double a319 = wk[218];
    const double a320 = wk[219];
    const double a321 = wk[220];
    const double a322 = wk[221];
    const double a323 = wk[222];
    const double a324 = wk[223];
    const double a325 = wk[224];
    const double a326 = wk[225];
    const double a327 = wk[226];
    const double a328 = wk[227];
    const double a329 = wk[228];
    const double a339 = wk[229];
    const double a342 = wk[230];
    const double a344 = wk[231];
    const double a354 = wk[232];
    const double a356 = wk[233];
    const double a358 = wk[234];
    const double a361 = wk[235];
    const double a363 = wk[236];
    const double a367 = wk[237];
    const double a368 = wk[238];
    const double a373 = wk[239];
    const double a374 = wk[240];
    const double a379 = wk[241];
    const double a380 = wk[242];
    const double a385 = wk[243];
    const double a390 = wk[244];
    const double a395 = wk[245];
    const double a396 = wk[246];
    const double a398 = wk[247];
    const double a403 = wk[248];
    const double a405 = wk[249];
    const double a411 = wk[250];
    const double a413 = wk[251];
    const double a416 = wk[252];
    const double a418 = wk[253];
    const double a421 = wk[254];
    const double a425 = wk[255];
    const double a430 = wk[256];
    const double a433 = wk[257];
    const double a436 = wk[258];
    const double a437 = wk[259];
    const double a439 = wk[260];
    const double a451 = wk[261];
    const double a455 = wk[262];
    const double a456 = wk[263];
    const double a457 = wk[264];
    const double a458 = wk[265];
    const double a459 = wk[266];
    const double a460 = wk[267];
    const double a476 = wk[268];
    const double a477 = wk[269];
    const double a478 = wk[270];
    const double a479 = wk[271];
    const double a480 = wk[272];
    const double a481 = wk[273];
    const double a482 = wk[274];
    const double a484 = wk[275];
    const double a495 = wk[276];
    const double a498 = wk[277];
    const double a499 = wk[278];
    const double a500 = wk[279];
    const double a501 = wk[280];
    const double a502 = wk[281];
    pd[177] = a502;
    const double a503 = a498*p[66] - a195*a71;
    const double a504 = a503*a23;
    pd[192] = a504;
    const double a505 = a482*a100;
    const double a506 = 0.090766786886386966*a484;
    const double a507 = -(a505 + a506);
    const double a508 = a507*a83 - a101*a195;
    pd[309] = a508;
    const double a509 = a87*a507;
    pd[44] = (a87*a508 + a83*(a509 + a161*a291)) + p[64]*(a292*p[64] - a206);
    pd[319] = a509;
    const double a510 = a507*a84 - a97*a195;
    pd[310] = a510;
    const double a511 = a507*a85 - a102*a195;
    pd[311] = a511;
    const double a512 = a89*a507;
    pd[320] = a512;
    const double a513 = a91*a507;
    pd[321] = a513;
    const double a514 = a512 + a495*a291;
    const double a515 = a292*p[65] - a210;
    pd[54] = (a87*a510 + a514*a83) + a515*p[64];
    pd[93] = (a89*a510 + a514*a84) + a515*p[65];
    const double a516 = a513 + a163*a291;
    const double a517 = a292*p[66] - a214;
    pd[71] = (a87*a511 + a516*a83) + a517*p[64];
    pd[103] = (a89*a511 + a516*a84) + a517*p[65];
    pd[125] = (a91*a511 + a516*a85) + a517*p[66];
    const double a518 = a505 + a506;
    const double a519 = a518*p[64] - a195*a75;
    const double a520 = a519*a22;
    pd[162] = a520;
    const double a521 = a518*p[65] - a195*a76;
    const double a522 = a521*a22;
    pd[178] = a522;
    const double a523 = a518*p[66] - a195*a77;
    const double a524 = a523*a22;
    pd[193] = a524;
    const double a525 = (a120*p[72] + a119*p[71]) + a118*p[70];
    const double a526 = a525*a127;
    const double a527 = p[79]*(p[80]*p[80]);
    const double a528 = 0.56882574370991079*a527;
    const double a529 = -(a526 + a528);
    const double a530 = a118*a529 - a220*a128;
    pd[327] = a530;
    const double a531 = a119*a529 - a220*a129;
    pd[328] = a531;
    const double a532 = a120*a529 - a220*a130;
    pd[329] = a532;
    const double a533 = a122*a529;
    pd[347] = a533;
    const double a534 = a294*p[79];
    pd[46] = (a118*(a533 + a534*p[73]) + a122*a530) + p[76]*(a295*p[76] - a221);
    const double a535 = a124*a529;
    pd[348] = a535;
    const double a536 = a126*a529;
    pd[349] = a536;
    const double a537 = a535 + a298*a294;
    const double a538 = a295*p[77] - a223;
    pd[56] = (a118*a537 + a122*a531) + a538*p[76];
    pd[95] = (a119*a537 + a124*a531) + a538*p[77];
    const double a539 = a536 + a534*p[75];
    const double a540 = a295*p[78] - a227;
    pd[73] = (a118*a539 + a122*a532) + a540*p[76];
    pd[105] = (a119*a539 + a124*a532) + a540*p[77];
    pd[127] = (a120*a539 + a126*a532) + a540*p[78];
    const double a541 = a526 + a528;
    const double a542 = a541*p[76] - a220*a104;
    const double a543 = a542*a29;
    pd[163] = a543;
    const double a544 = a541*p[77] - a220*a105;
    const double a545 = a544*a29;
    pd[179] = a545;
    const double a546 = a541*p[78] - a220*a106;
    const double a547 = a546*a29;
    pd[194] = a547;
    const double a548 = a525*a133;
    const double a549 = 0.090766786886386966*a527;
    const double a550 = -(a548 + a549);
    const double a551 = a118*a550 - a220*a134;
    pd[355] = a551;
    const double a552 = a119*a550 - a220*a135;
    pd[356] = a552;
    const double a553 = a120*a550 - a220*a136;
    pd[357] = a553;
    const double a554 = a122*a550;
    pd[365] = a554;
    const double a555 = a296*p[79];
    pd[47] = (a118*(a554 + a555*p[73]) + a122*a551) + p[76]*(a297*p[76] - a231);
    const double a556 = a124*a550;
    pd[366] = a556;
    const double a557 = a126*a550;
    pd[367] = a557;
    const double a558 = a556 + a298*a296;
    const double a559 = a297*p[77] - a237;
    pd[57] = (a118*a558 + a122*a552) + a559*p[76];
    pd[96] = (a119*a558 + a124*a552) + a559*p[77];
    const double a560 = a557 + a555*p[75];
    const double a561 = a297*p[78] - a241;
    pd[74] = (a118*a560 + a122*a553) + a561*p[76];
    pd[106] = (a119*a560 + a124*a553) + a561*p[77];
    pd[128] = (a120*a560 + a126*a553) + a561*p[78];
    const double a562 = a548 + a549;
    const double a563 = a562*p[76] - a220*a110;
    const double a564 = a28*a563;
    pd[164] = a564;
    const double a565 = a562*p[77] - a220*a111;
    const double a566 = a28*a565;
    pd[180] = a566;
    const double a567 = a562*p[78] - a220*a112;
    const double a568 = a567*a28;
    pd[195] = a568;
    const double a569 = p[10]*p[11];
    const double a570 = 2*a569*p[15];
    const double a571 = a248*p[10];
    const double a572 = 2*a571;
    const double a573 = -a572;
    const double a574 = p[18] + p[16];
    const double a575 = -a570;
    pd[33] = a9*(a570 + a573) + a574*(a572 + a575);
    const double a576 = a269*p[12];
    const double a577 = 2*a576;
    const double a578 = -a577;
    pd[82] = a9*(a575 + a577) + a574*(a570 + a578);
    pd[114] = a9*(a572 + a578) + a574*(a573 + a577);
    const double a579 = a247*p[12];
    const double a580 = (p[10]*p[10]);
    const double a581 = a580*p[14];
    const double a582 = (p[12]*p[12]);
    const double a583 = a582*p[14];
    const double a584 = a269*p[10];
    pd[75] = a9*(a579 + a581 - (a583 + a584)) + a574*(a583 + a584 - (a579 + a581));
    const double a585 = p[10]*p[12];
    const double a586 = a585*p[13];
    const double a587 = (p[11]*p[11]);
    const double a588 = a587*p[15];
    const double a589 = a248*p[11];
    const double a590 = a580*p[15];
    pd[58] = a9*(a586 + a588 - (a589 + a590)) + a574*(a589 + a590 - (a586 + a588));
    const double a591 = a268*p[11];
    const double a592 = a582*p[13];
    const double a593 = a587*p[13];
    const double a594 = a585*p[15];
    pd[107] = a9*(a591 + a592 - (a593 + a594)) + a574*(a593 + a594 - (a591 + a592));
    const double a595 = (p[15]*p[15]);
    const double a596 = a595*a587;
    const double a597 = (p[14]*p[14]);
    const double a598 = a597*a582;
    const double a599 = 2*a248*a247;
    const double a600 = a596 + a598 - a599;
    pd[34] = a9*(a600 - a580) + a574*(a580 + a599 - (a596 + a598));
    const double a601 = a248*a30;
    const double a602 = a576*p[15];
    const double a603 = a595*a569;
    const double a604 = a583*p[13];
    const double a605 = a601 + a602 - (a603 + a604);
    pd[59] = a9*(a605 - a569) + a574*((a569 + a603) + a604 - (a601 + a602));
    const double a606 = a247*a268;
    const double a607 = a248*a269;
    const double a608 = a597*a585;
    const double a609 = a593*p[15];
    const double a610 = a606 + a607 - (a608 + a609);
    pd[76] = a9*(a610 - a585) + a574*((a585 + a608) + a609 - (a606 + a607));
    const double a611 = a580*a595;
    const double a612 = (p[13]*p[13]);
    const double a613 = a612*a582;
    const double a614 = 2*a594*p[13];
    const double a615 = a611 + a613 - a614;
    pd[83] = a9*(a615 - a587) + a574*(a587 + a614 - (a611 + a613));
    const double a616 = a580*a597;
    const double a617 = a612*a587;
    const double a618 = 2*a269*a268;
    const double a619 = a616 + a617 - a618;
    pd[115] = a9*(a619 - a582) + a574*(a582 + a618 - (a616 + a617));
    const double a620 = a571*p[13];
    const double a621 = a30*a269;
    const double a622 = p[11]*p[12];
    const double a623 = a612*a622;
    const double a624 = a581*p[15];
    const double a625 = a620 + a621 - (a623 + a624);
    pd[108] = a9*(a625 - a622) + a574*((a622 + a623) + a624 - (a620 + a621));
    const double a626 = p[27]*p[24];
    const double a627 = a271*a626;
    const double a628 = a626*a272;
    const double a629 = p[22]*p[23];
    const double a630 = a411*a629;
    const double a631 = a396*p[26];
    const double a632 = a627 + a628 - (a630 + a631);
    pd[61] = a10*(a632 - a629) + a390*((a629 + a630) + a631 - (a627 + a628));
    const double a633 = a220*a153;
    const double a634 = a123*a633;
    const double a635 = a300*a293;
    const double a636 = a634 - a635;
    const double a637 = a13*a437;
    const double a638 = 0.5*a439;
    const double a639 = a637 + a638;
    const double a640 = a137*a170;
    const double a641 = a639*p[53] - a640*p[50];
    const double a642 = a19*a482;
    const double a643 = 0.5*a484;
    const double a644 = a642 + a643;
    const double a645 = 1.0*a195;
    const double a646 = a644*p[65] - a645*a495;
    const double a647 = a525*a25;
    const double a648 = 0.5*a527;
    const double a649 = a647 + a648;
    const double a650 = a649*p[77] - a220*a299;
    const double a651 = -(a637 + a638);
    const double a652 = a137*a283;
    const double a653 = a55*a651 + a652*p[50];
    const double a654 = a640*a54;
    const double a655 = a142*a283;
    const double a656 = a654 - a655;
    const double a657 = -(a642 + a643);
    const double a658 = 1.0*a288;
    const double a659 = a89*a657 + a658*a495;
    const double a660 = a645*p[67];
    const double a661 = a660*a88;
    const double a662 = a160*a288;
    const double a663 = a661 - a662;
    const double a664 = -(a647 + a648);
    const double a665 = a124*a664 + a299*a293;
    pd[18] = (((p[3] + a118*a636) + (a53*a641 + a87*a646)) + ((a122*a650 + a653*p[52]) + (a656*a49 + a659*p[64]))) + (a663*a83 + a665*p[76]) - (((a566*a232 + a168*a458) + (a182*a479 + a193*a502)) + (a207*a522 + a218*a545));
    pd[22] = (((a119*a636 + a124*a650) + (a89*a646 + a55*a641)) + ((a653*p[53] + a656*a50) + (a659*p[65] + a663*a84))) + a665*p[77] - (((a566*a238 + a174*a458) + (a186*a479 + a199*a502)) + (a211*a522 + a224*a545));
    pd[28] = (((a120*a636 + a57*a641) + (a91*a646 + a126*a650)) + ((a653*p[54] + a656*a51) + (a659*p[66] + a663*a85))) + a665*p[78] - (((p[1] + a566*a242) + (a178*a458 + a190*a479)) + ((a203*a502 + a215*a522) + a228*a545));
    const double a666 = a125*a633;
    const double a667 = a293*a25*p[78];
    const double a668 = a666 - a667;
    const double a669 = 1.0*a451;
    const double a670 = a639*p[54] - a669*a170;
    const double a671 = a644*p[66] - a163*a645;
    const double a672 = a649*p[78] - a633*p[75];
    const double a673 = a57*a651 + a283*a669;
    const double a674 = a163*a658 + a91*a657;
    const double a675 = a153*a293;
    const double a676 = a126*a664 + a675*p[75];
    const double a677 = a660*a90;
    const double a678 = a288*a19;
    const double a679 = a678*p[66];
    const double a680 = a677 - a679;
    const double a681 = a640*a56;
    const double a682 = a146*a283;
    const double a683 = a681 - a682;
    pd[19] = (((a118*a668 + a53*a670) + (a87*a671 + a122*a672)) + ((a673*p[52] + a674*p[64]) + (a676*p[76] + a680*a83))) + a683*a49 - (((p[2] + a568*a232) + (a168*a460 + a182*a481)) + ((a193*a504 + a207*a524) + a218*a547));
    pd[24] = (((p[1] + a119*a668) + (a124*a672 + a89*a671)) + ((a55*a670 + a673*p[53]) + (a674*p[65] + a676*p[77]))) + (a680*a84 + a683*a50) - (((a568*a238 + a174*a460) + (a186*a481 + a199*a504)) + (a211*a524 + a224*a547));
    pd[30] = (((a120*a668 + a57*a670) + (a91*a671 + a126*a672)) + ((a673*p[54] + a674*p[66]) + (a676*p[78] + a680*a85))) + a683*a51 - (((a568*a242 + a178*a460) + (a190*a481 + a203*a504)) + (a215*a524 + a228*a547));
    const double a684 = a633*a121;
    const double a685 = a158*a293;
    const double a686 = a684 - a685;
    const double a687 = a639*p[52] - a640*p[49];
    const double a688 = a644*p[64] - a161*a645;
    const double a689 = a649*p[76] - a633*p[73];
    const double a690 = a53*a651 + a652*p[49];
    const double a691 = a660*a86;
    const double a692 = a678*p[64];
    const double a693 = a691 - a692;
    const double a694 = a161*a658 + a87*a657;
    const double a695 = a122*a664 + a675*p[73];
    const double a696 = a52*a640;
    const double a697 = a13*a283*p[52];
    const double a698 = a696 - a697;
    const double a699 = (((a118*a686 + a53*a687) + (a87*a688 + a122*a689)) + ((a690*p[52] + a693*a83) + (a694*p[64] + a695*p[76]))) + a698*a49 - (((a564*a232 + a168*a456) + (a182*a477 + a193*a500)) + (a207*a520 + a218*a543));
    pd[64] = a699;
    const double a700 = a699*a235;
    pd[21] = (((a119*a686 + a124*a689) + (a89*a688 + a55*a687)) + ((a690*p[53] + a693*a84) + (a694*p[65] + a695*p[77]))) + a698*a50 - (((p[3] + a564*a238) + (a305*a700 + a174*a456)) + ((a186*a477 + a199*a500) + (a211*a520 + a224*a543)));
    pd[26] = (((p[2] + a120*a686) + (a57*a687 + a689*a126)) + ((a688*a91 + a690*p[54]) + (a693*a85 + a694*p[66]))) + (a695*p[78] + a698*a51) - (((a564*a242 + a245*a700) + (a178*a456 + a190*a477)) + ((a203*a500 + a215*a520) + a228*a543));
    pd[165] = a700;
    const double a701 = a25*(a220*a220);
    const double a702 = a25*(a293*a293);
    const double a703 = a701 + a702;
    const double a704 = -(a647*a293 + a648*a293);
    const double a705 = -(a220*a647 + a220*a648);
    const double a706 = a13*(a170*a170);
    const double a707 = (a13*(a437*a437) + 1.0*a437*a439) + 0.33333333333333331*a62*p[55];
    const double a708 = a706 + a707;
    const double a709 = -(a283*a637 + a283*a638);
    const double a710 = a19*(a195*a195);
    const double a711 = (a19*(a482*a482) + 1.0*a482*a484) + 0.33333333333333331*a98*p[67];
    const double a712 = a710 + a711;
    const double a713 = -(a642*a288 + a643*a288);
    const double a714 = (a25*(a525*a525) + 1.0*a525*a527) + 0.33333333333333331*a131*p[79];
    const double a715 = a701 + a714;
    const double a716 = a13*(a283*a283);
    const double a717 = a706 + a716;
    const double a718 = -(a637*a170 + a638*a170);
    const double a719 = a19*(a288*a288);
    const double a720 = a710 + a719;
    const double a721 = -(a642*a195 + a643*a195);
    const double a722 = a707 + a716;
    const double a723 = a711 + a719;
    const double a724 = a714 + a702;
    pd[32] = ((((p[4] + a118*((a118*a703 + a122*a704) + a705*p[76])) + (a53*(a53*a708 + a709*a49 - a697*a170) + a87*(a87*a712 + a713*a83 - a692*a195))) + ((a122*(a118*a704 + a122*a715 - a220*a685) + a10*a405) + (a418*p[31] + a418*p[29]))) + (((a390*a416 + a361*p[43]) + (a361*p[41] + a329*a358)) + ((a580*a9 + a612*p[19]) + (a612*p[17] + a11*a339)))) + (((a574*a600 + a49*((a53*a709 + a717*a49) + a718*p[52])) + (a83*((a87*a713 + a720*a83) + a721*p[64]) + p[52]*(a718*a49 + a722*p[52] - a283*a696))) + (p[64]*(a721*a83 + a723*p[64] - a288*a691) + p[76]*(a118*a705 + a724*p[76] - a293*a684))) - ((((a257*a258 + a564*a563) + (a699*a700 + a261*a260)) + ((a315*a316 + a455*a456) + (a476*a477 + a499*a500))) + (a519*a520 + a542*a543));
    const double a725 = (a119*a703 + a124*a704) + a705*p[77];
    const double a726 = a55*a708 + a709*a50 - a655*a170;
    const double a727 = a89*a712 + a713*a84 - a662*a195;
    const double a728 = a119*a704 + a124*a715 - a220*a635;
    const double a729 = (a55*a709 + a717*a50) + a718*p[53];
    const double a730 = a119*a705 + a724*p[77] - a293*a634;
    const double a731 = (a89*a713 + a720*a84) + a721*p[65];
    const double a732 = a721*a84 + a723*p[65] - a288*a661;
    const double a733 = a718*a50 + a722*p[53] - a283*a654;
    pd[48] = ((((p[5] + a256*p[14]) + (a326*p[37] + a118*a725)) + ((a53*a726 + a87*a727) + (a122*a728 + a318*p[13]))) + (((a10*a629 + a390*a632) + (a329*a373 + a9*a569)) + ((a11*a368 + a574*a605) + (a49*a729 + a259*p[26])))) + (((a730*p[76] + a731*a83) + (a732*p[64] + a733*p[52])) + (a322*p[25] + a313*p[38])) - ((((a257*a320 + a566*a563) + (a324*a260 + a315*a328)) + ((a455*a458 + a476*a479) + (a499*a502 + a519*a522))) + a542*a545);
    pd[81] = ((((p[7] + a119*a725) + (a124*a728 + a89*a727)) + ((a55*a726 + a10*a398) + (a390*a421 + a413*p[31]))) + (((a413*p[29] + a329*a363) + (a342*a11 + a356*p[43])) + ((a356*p[41] + a9*a587) + (a574*a615 + a50*a729)))) + (((a597*p[19] + a597*p[17]) + (a730*p[77] + a731*a84)) + (a732*p[65] + a733*p[53])) - ((((a323*a324 + a566*a565) + (a327*a328 + a319*a320)) + ((a457*a458 + a478*a479) + (a501*a502 + a521*a522))) + a544*a545);
    const double a734 = (a120*a703 + a126*a704) + a705*p[78];
    const double a735 = a57*a708 + a709*a51 - a682*a170;
    const double a736 = a91*a712 + a713*a85 - a679*a195;
    const double a737 = a120*a704 + a126*a715 - a220*a667;
    const double a738 = (a57*a709 + a717*a51) + a718*p[54];
    const double a739 = a721*a85 + a723*p[66] - a288*a677;
    const double a740 = (a91*a713 + a720*a85) + a721*p[66];
    const double a741 = a718*a51 + a722*p[54] - a283*a681;
    const double a742 = a120*a705 + a724*p[78] - a293*a666;
    pd[65] = ((((p[6] + a256*p[15]) + (a118*a734 + a53*a735)) + ((a87*a736 + a122*a737) + (a10*a433 + a390*a436))) + (((a329*a379 + a277*p[13]) + (a9*a585 + a11*a374)) + ((a574*a610 + a49*a738) + (a259*p[27] + a739*p[64])))) + (((a740*a83 + a741*p[52]) + (a742*p[76] + a280*p[25])) + (a313*p[39] + a314*p[39])) - ((((a257*a279 + a568*a563) + (a282*a260 + a315*a33)) + ((a455*a460 + a476*a481) + (a499*a504 + a519*a524))) + a542*a547);
    pd[97] = ((((p[8] + a317*p[15]) + (a325*p[39] + a326*p[39])) + ((a119*a734 + a124*a737) + (a89*a736 + a55*a735))) + (((a10*a403 + a390*a430) + (a329*a385 + a277*p[14])) + ((a9*a622 + a11*a380) + (a574*a625 + a50*a738)))) + (((a739*p[65] + a740*a84) + (a741*p[53] + a742*p[77])) + (a321*p[27] + a322*p[27])) - ((((a323*a282 + a568*a565) + (a327*a33 + a319*a279)) + ((a457*a460 + a478*a481) + (a501*a504 + a521*a524))) + a544*a547);
    pd[113] = ((((p[9] + a120*a734) + (a57*a735 + a91*a736)) + ((a126*a737 + a10*a395) + (a390*a425 + a411*p[31]))) + (((a411*p[29] + a329*a367) + (a354*p[43] + a354*p[41])) + ((a344*a11 + a51*a738) + (a9*a582 + a574*a619)))) + (((a595*p[19] + a595*p[17]) + (a739*p[66] + a740*a85)) + (a741*p[54] + a742*p[78])) - ((((a567*a568 + a281*a282) + (a32*a33 + a278*a279)) + ((a459*a460 + a480*a481) + (a503*a504 + a523*a524))) + a546*a547);
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_cmg_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[282];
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
    if (!(pd[204] > 0.0) ||
        !(pd[203] > 0.0) ||
        !(pd[202] > 0.0) ||
        !(pd[201] > 0.0) ||
        !(pd[200] > 0.0) ||
        !(pd[199] > 0.0) ||
        !(pd[198] > 0.0) ||
        !(pd[197] > 0.0) ||
        !(pd[196] > 0.0) ||
        !(pd[20] > 0.0) ||
        !(pd[25] > 0.0) ||
        !(pd[31] > 0.0))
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
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[9], x[10], x[11], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
    const double t0 = smallsat_cmg_cs0;
    const double t1 = smallsat_cmg_sn0;
    const double t2 = t0*t1;
    const double t3 = (t0*t0);
    const double t4 = smallsat_cmg_sn1;
    const double t5 = smallsat_cmg_cs1;
    const double t6 = t4*t5;
    const double t7 = (t5*t5);
    const double t8 = smallsat_cmg_sn2;
    const double t9 = smallsat_cmg_cs2;
    const double t10 = t8*t9;
    const double t11 = (t9*t9);
    const double t12 = (x[18]*x[18]) + (x[19]*x[19]);
    const double t13 = (x[20]*x[20]) + (x[21]*x[21]);
    const double t14 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t15 = ((pd[0]*x[18] + pd[1]*x[19]) + (pd[2]*x[20] + pd[3]*x[21])) + (pd[4]*x[22] + pd[5]*x[23]);
    const double t16 = pd[21] - t15;
    const double t17 = pd[25]*t16;
    const double t18 = ((pd[6]*x[18] + pd[7]*x[19]) + (pd[8]*x[20] + pd[9]*x[21])) + (pd[10]*x[22] + pd[11]*x[23]);
    const double t19 = pd[26] - (t18 + pd[27]*t17);
    const double t20 = pd[31]*t19;
    const double t21 = (((pd[32] + pd[33]*t2) + (pd[34]*t3 + pd[35]*t6)) + ((pd[36]*t7 + pd[37]*t10) + (pd[38]*t11 + pd[39]*t12))) + (((pd[40]*x[18] + pd[41]*x[19]) + (pd[42]*t13 + pd[43]*x[20])) + ((pd[44]*x[21] + pd[45]*t14) + (pd[46]*x[22] + pd[47]*x[23]))) - (t17*t16 + t19*t20);
    const double t22 = pd[18] + t15;
    const double t23 = pd[20]*t22;
    const double t24 = pd[22] - pd[23]*t23;
    const double t25 = pd[25]*t24;
    const double t26 = ((pd[12]*x[18] + pd[13]*x[19]) + (pd[14]*x[20] + pd[15]*x[21])) + (pd[16]*x[22] + pd[17]*x[23]);
    const double t27 = pd[28] - ((t26 + pd[27]*t25) + pd[29]*t23);
    const double t28 = pd[31]*t27;
    const double t29 = (((pd[48] + pd[49]*t12) + (pd[50]*x[18] + pd[51]*x[19])) + ((pd[52]*t13 + pd[53]*x[20]) + (pd[54]*x[21] + pd[55]*t14))) + (((pd[56]*x[22] + pd[57]*x[23]) + (pd[58]*t2 + pd[59]*t3)) + ((pd[60]*t6 + pd[61]*t7) + (pd[62]*t10 + pd[63]*t11))) - ((pd[64]*t23 + t25*t16) + t19*t28);
    const double t30 = 1.0/t21;
    const double t31 = t29*t30;
    const double t32 = (((pd[81] + pd[82]*t2) + (pd[83]*t3 + pd[84]*t6)) + ((pd[85]*t7 + pd[86]*t10) + (pd[87]*t11 + pd[88]*t12))) + (((pd[89]*x[18] + pd[90]*x[19]) + (pd[91]*t13 + pd[92]*x[20])) + ((pd[93]*x[21] + pd[94]*t14) + (pd[95]*x[22] + pd[96]*x[23]))) - ((t25*t24 + t27*t28) + (t29*t31 + t22*t23));
    const double t33 = pd[19] + t18;
    const double t34 = pd[20]*t33;
    const double t35 = pd[24] + t26 - pd[23]*t34;
    const double t36 = pd[25]*t35;
    const double t37 = pd[30] - (pd[27]*t36 + pd[29]*t34);
    const double t38 = pd[31]*t37;
    const double t39 = (((pd[65] + pd[66]*t12) + (pd[67]*x[18] + pd[68]*x[19])) + ((pd[69]*t13 + pd[70]*x[20]) + (pd[71]*x[21] + pd[72]*t14))) + (((pd[73]*x[22] + pd[74]*x[23]) + (pd[75]*t2 + pd[76]*t3)) + ((pd[77]*t6 + pd[78]*t7) + (pd[79]*t10 + pd[80]*t11))) - ((pd[64]*t34 + t36*t16) + t19*t38);
    const double t40 = t39*t30;
    const double t41 = (((pd[97] + pd[98]*t12) + (pd[99]*x[18] + pd[100]*x[19])) + ((pd[101]*t13 + pd[102]*x[20]) + (pd[103]*x[21] + pd[104]*t14))) + (((pd[105]*x[22] + pd[106]*x[23]) + (pd[107]*t2 + pd[108]*t3)) + ((pd[109]*t6 + pd[110]*t7) + (pd[111]*t10 + pd[112]*t11))) - ((t36*t24 + t27*t38) + (t29*t40 + t22*t34));
    const double t42 = 1.0/t32;
    const double t43 = t41*t42;
    const double t44 = (((pd[113] + pd[114]*t2) + (pd[115]*t3 + pd[116]*t6)) + ((pd[117]*t7 + pd[118]*t10) + (pd[119]*t11 + pd[120]*t12))) + (((pd[121]*x[18] + pd[122]*x[19]) + (pd[123]*t13 + pd[124]*x[20])) + ((pd[125]*x[21] + pd[126]*t14) + (pd[127]*x[22] + pd[128]*x[23]))) - (((t36*t35 + t37*t38) + (t39*t40 + t41*t43)) + t33*t34);
    const double t45 = 1.0/t44;
    const double t46 = x[3] - (((pd[129]*x[12] + pd[130]*x[13]) + (pd[131]*x[14] + pd[132]*x[15])) + (pd[133]*x[16] + pd[134]*x[17]));
    const double t47 = x[4] - (((pd[135]*x[12] + pd[136]*x[13]) + (pd[137]*x[14] + pd[138]*x[15])) + ((pd[139]*x[16] + pd[140]*x[17]) + pd[141]*t46));
    const double t48 = x[5] - (((pd[142]*x[12] + pd[143]*x[13]) + (pd[144]*x[14] + pd[145]*x[15])) + ((pd[146]*x[16] + pd[147]*x[17]) + (pd[148]*t46 + pd[149]*t47)));
    const double t49 = (x[0] + pd[151]*t1) + (pd[153]*t4 + pd[155]*t8) - ((((pd[150]*t0 + pd[152]*t5) + (pd[154]*t9 + pd[156]*x[6])) + ((pd[157]*x[7] + pd[158]*x[8]) + (pd[159]*x[12] + pd[160]*x[13]))) + (((pd[161]*x[14] + pd[162]*x[15]) + (pd[163]*x[16] + pd[164]*x[17])) + ((pd[165]*t46 + t17*t47) + t20*t48)));
    const double t50 = (x[1] + pd[167]*t1) + (pd[169]*t4 + pd[171]*t8) - ((((pd[166]*t0 + pd[168]*t5) + (pd[170]*t9 + pd[172]*x[6])) + ((pd[173]*x[7] + pd[174]*x[8]) + (pd[175]*x[12] + pd[176]*x[13]))) + (((pd[177]*x[14] + pd[178]*x[15]) + (pd[179]*x[16] + pd[180]*x[17])) + ((t25*t47 + t28*t48) + (t31*t49 + t46*t23))));
    const double t51 = (x[2] + pd[182]*t1) + (pd[184]*t4 + pd[186]*t8) - (((((pd[181]*t0 + pd[183]*t5) + (pd[185]*t9 + pd[187]*x[6])) + ((pd[188]*x[7] + pd[189]*x[8]) + (pd[190]*x[12] + pd[191]*x[13]))) + (((pd[192]*x[14] + pd[193]*x[15]) + (pd[194]*x[16] + pd[195]*x[17])) + ((t36*t47 + t38*t48) + (t40*t49 + t43*t50)))) + t46*t34);
    const double t52 = t45*t51;
    const double t53 = t42*t50 - t43*t52;
    const double t54 = t30*t49 - (t31*t53 + t40*t52);
    const double t55 = pd[31]*t48 - ((t20*t54 + t28*t53) + t38*t52);
    const double t56 = pd[25]*t47 - ((pd[149]*t55 + t17*t54) + (t25*t53 + t36*t52));
    const double o0 = (u[0] + x[1]*t52) + x[4]*t55 - (x[2]*t53 + x[5]*t56);
    const double t57 = pd[20]*t46 - (((pd[141]*t56 + pd[148]*t55) + (pd[165]*t54 + t23*t53)) + t34*t52);
    const double o1 = (u[1] + x[2]*t54) + x[5]*t57 - (x[0]*t52 + x[3]*t55);
    const double o2 = (u[2] + x[0]*t53) + x[3]*t56 - (x[1]*t54 + x[4]*t57);
    const double o3 = u[3] + t52*x[4] - t53*x[5];
    const double o4 = u[4] + t54*x[5] - t52*x[3];
    const double o5 = u[5] + t53*x[3] - t54*x[4];
    const double t58 = (t54*(pd[205]*t0 - pd[206]*t1) + t53*(pd[211]*t0 - pd[212]*t1)) + t52*(pd[217]*t0 - pd[218]*t1);
    const double t59 = pd[206]*t0;
    const double t60 = pd[205]*t1;
    const double t61 = pd[212]*t0;
    const double t62 = pd[211]*t1;
    const double t63 = pd[218]*t0;
    const double t64 = pd[217]*t1;
    const double t65 = -((t54*(t59 + t60) + t53*(t61 + t62)) + t52*(t63 + t64));
    const double o6 = (u[6] + pd[224]*t58*t65) + (pd[225]*t65*(pd[223] + t58) + pd[226]*t58*((t54*(t59 + t60) + t53*(t61 + t62)) + t52*(t63 + t64)));
    const double t66 = (t54*(pd[207]*t5 - pd[208]*t4) + t53*(pd[213]*t5 - pd[214]*t4)) + t52*(pd[219]*t5 - pd[220]*t4);
    const double t67 = pd[208]*t5;
    const double t68 = pd[207]*t4;
    const double t69 = pd[214]*t5;
    const double t70 = pd[213]*t4;
    const double t71 = pd[220]*t5;
    const double t72 = pd[219]*t4;
    const double t73 = -((t54*(t67 + t68) + t53*(t69 + t70)) + t52*(t71 + t72));
    const double o7 = (u[7] + pd[228]*t66*t73) + (pd[229]*t73*(pd[227] + t66) + pd[230]*t66*((t54*(t67 + t68) + t53*(t69 + t70)) + t52*(t71 + t72)));
    const double t74 = pd[210]*t9;
    const double t75 = pd[209]*t8;
    const double t76 = pd[216]*t9;
    const double t77 = pd[215]*t8;
    const double t78 = pd[222]*t9;
    const double t79 = pd[221]*t8;
    const double t80 = -((t54*(t74 + t75) + t53*(t76 + t77)) + t52*(t78 + t79));
    const double t81 = (t54*(pd[209]*t9 - pd[210]*t8) + t53*(pd[215]*t9 - pd[216]*t8)) + t52*(pd[221]*t9 - pd[222]*t8);
    const double o8 = (u[8] + pd[232]*t80*t81) + (pd[233]*t80*(pd[231] + t81) + pd[234]*t81*((t54*(t74 + t75) + t53*(t76 + t77)) + t52*(t78 + t79)));
    const double t82 = pd[204]*x[6] - ((pd[156]*t54 + pd[172]*t53) + pd[187]*t52);
    const double o9 = t82;
    const double t83 = pd[203]*x[7] - ((pd[157]*t54 + pd[173]*t53) + pd[188]*t52);
    const double o10 = t83;
    const double t84 = pd[202]*x[8] - ((pd[158]*t54 + pd[174]*t53) + pd[189]*t52);
    const double o11 = t84;
    const double t85 = (pd[243]*t54 + pd[244]*t53) + pd[245]*t52;
    const double t86 = pd[242] + pd[241]*x[18];
    const double t87 = (pd[252]*t54 + pd[253]*t53) + pd[254]*t52;
    const double t88 = (pd[238]*t54 + pd[239]*t53) + pd[240]*t52;
    const double t89 = t87*((pd[243]*t57 + pd[244]*t56) + pd[245]*t55) - t85*((pd[252]*t57 + pd[253]*t56) + pd[254]*t55);
    const double o12 = (1.0/2.0)*((t85*(t85*t86 - (((pd[246]*t57 + pd[247]*t56) + (pd[248]*t55 + pd[249]*t54)) + (pd[250]*t53 + pd[251]*t52))) + t87*(((pd[255]*t54 + pd[256]*t53) + (pd[257]*t52 + pd[258]*t57)) + ((pd[259]*t56 + pd[260]*t55) + t87*t86))) + t88*((pd[235]*t54 + pd[236]*t53) + pd[237]*t52)) + pd[262]*t89 - pd[261]*x[18];
    const double t90 = pd[266] + pd[241]*x[19];
    const double o13 = (1.0/2.0)*((t85*(t85*t90 - (((pd[267]*t57 + pd[268]*t56) + (pd[269]*t55 + pd[270]*t54)) + (pd[271]*t53 + pd[272]*t52))) + t87*(((pd[273]*t54 + pd[274]*t53) + (pd[275]*t52 + pd[276]*t57)) + ((pd[277]*t56 + pd[278]*t55) + t87*t90))) + t88*((pd[263]*t54 + pd[264]*t53) + pd[265]*t52)) + pd[280]*t89 - pd[279]*x[19];
    const double t91 = (pd[289]*t54 + pd[290]*t53) + pd[291]*t52;
    const double t92 = pd[288] + pd[287]*x[20];
    const double t93 = (pd[298]*t54 + pd[299]*t53) + pd[300]*t52;
    const double t94 = (pd[284]*t54 + pd[285]*t53) + pd[286]*t52;
    const double t95 = t93*((pd[289]*t57 + pd[290]*t56) + pd[291]*t55) - t91*((pd[298]*t57 + pd[299]*t56) + pd[300]*t55);
    const double o14 = (1.0/2.0)*((t91*(t91*t92 - (((pd[292]*t57 + pd[293]*t56) + (pd[294]*t55 + pd[295]*t54)) + (pd[296]*t53 + pd[297]*t52))) + t93*(((pd[301]*t54 + pd[302]*t53) + (pd[303]*t52 + pd[304]*t57)) + ((pd[305]*t56 + pd[306]*t55) + t93*t92))) + t94*((pd[281]*t54 + pd[282]*t53) + pd[283]*t52)) + pd[308]*t95 - pd[307]*x[20];
    const double t96 = pd[312] + pd[287]*x[21];
    const double o15 = (1.0/2.0)*((t91*(t91*t96 - (((pd[313]*t57 + pd[314]*t56) + (pd[315]*t55 + pd[316]*t54)) + (pd[317]*t53 + pd[318]*t52))) + t93*(((pd[319]*t54 + pd[320]*t53) + (pd[321]*t52 + pd[322]*t57)) + ((pd[323]*t56 + pd[324]*t55) + t93*t96))) + t94*((pd[309]*t54 + pd[310]*t53) + pd[311]*t52)) + pd[326]*t95 - pd[325]*x[21];
    const double t97 = (pd[335]*t54 + pd[336]*t53) + pd[337]*t52;
    const double t98 = pd[334] + pd[333]*x[22];
    const double t99 = (pd[344]*t54 + pd[345]*t53) + pd[346]*t52;
    const double t100 = (pd[330]*t54 + pd[331]*t53) + pd[332]*t52;
    const double t101 = t99*((pd[335]*t57 + pd[336]*t56) + pd[337]*t55) - t97*((pd[344]*t57 + pd[345]*t56) + pd[346]*t55);
    const double o16 = (1.0/2.0)*((t97*(t97*t98 - (((pd[338]*t57 + pd[339]*t56) + (pd[340]*t55 + pd[341]*t54)) + (pd[342]*t53 + pd[343]*t52))) + t99*(((pd[347]*t54 + pd[348]*t53) + (pd[349]*t52 + pd[350]*t57)) + ((pd[351]*t56 + pd[352]*t55) + t99*t98))) + t100*((pd[327]*t54 + pd[328]*t53) + pd[329]*t52)) + pd[354]*t101 - pd[353]*x[22];
    const double t102 = pd[358] + pd[333]*x[23];
    const double o17 = (1.0/2.0)*((t97*(t97*t102 - (((pd[359]*t57 + pd[360]*t56) + (pd[361]*t55 + pd[362]*t54)) + (pd[363]*t53 + pd[364]*t52))) + t99*(((pd[365]*t54 + pd[366]*t53) + (pd[367]*t52 + pd[368]*t57)) + ((pd[369]*t56 + pd[370]*t55) + t99*t102))) + t100*((pd[355]*t54 + pd[356]*t53) + pd[357]*t52)) + pd[372]*t101 - pd[371]*x[23];
    const double t103 = pd[201]*x[12] - (((pd[129]*t57 + pd[135]*t56) + (pd[142]*t55 + pd[159]*t54)) + (pd[175]*t53 + pd[190]*t52));
    const double o18 = t103;
    const double t104 = pd[200]*x[13] - (((pd[130]*t57 + pd[136]*t56) + (pd[143]*t55 + pd[160]*t54)) + (pd[176]*t53 + pd[191]*t52));
    const double o19 = t104;
    const double t105 = pd[199]*x[14] - (((pd[131]*t57 + pd[137]*t56) + (pd[144]*t55 + pd[161]*t54)) + (pd[177]*t53 + pd[192]*t52));
    const double o20 = t105;
    const double t106 = pd[198]*x[15] - (((pd[132]*t57 + pd[138]*t56) + (pd[145]*t55 + pd[162]*t54)) + (pd[178]*t53 + pd[193]*t52));
    const double o21 = t106;
    const double t107 = pd[197]*x[16] - (((pd[133]*t57 + pd[139]*t56) + (pd[146]*t55 + pd[163]*t54)) + (pd[179]*t53 + pd[194]*t52));
    const double o22 = t107;
    const double t108 = pd[196]*x[17] - (((pd[134]*t57 + pd[140]*t56) + (pd[147]*t55 + pd[164]*t54)) + (pd[180]*t53 + pd[195]*t52));
    const double o23 = t108;
    const double o24 = (1.0/2.0)*(-((t54*x[25] + t53*x[26]) + t52*x[27]));
    const double o25 = (1.0/2.0)*(t54*x[24] + t52*x[26] - t53*x[27]);
    const double o26 = (1.0/2.0)*(t54*x[27] + t53*x[24] - t52*x[25]);
    const double o27 = (1.0/2.0)*(t53*x[25] + t52*x[24] - t54*x[26]);
    if (!((t21 > 0.0) & (t21 < HUGE_VAL) & (t32 > 0.0) & (t32 < HUGE_VAL) & (t44 > 0.0) & (t44 < HUGE_VAL))) return 2;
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
        vb[0] = t54;
        vb[1] = t53;
        vb[2] = t52;
        vb[3] = t57;
        vb[4] = t56;
        vb[5] = t55;
        vb[6] = t82;
        vb[7] = t83;
        vb[8] = t84;
        vb[9] = t103;
        vb[10] = t104;
        vb[11] = t105;
        vb[12] = t106;
        vb[13] = t107;
        vb[14] = t108;
    }
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as smallsat_cmg_rhs_core_ */
static int smallsat_cmg_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[9], x[10], x[11], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
    const double t0 = smallsat_cmg_cs0;
    const double t1 = smallsat_cmg_sn0;
    const double t2 = t0*t1;
    const double t3 = (t0*t0);
    const double t4 = smallsat_cmg_sn1;
    const double t5 = smallsat_cmg_cs1;
    const double t6 = t4*t5;
    const double t7 = (t5*t5);
    const double t8 = smallsat_cmg_sn2;
    const double t9 = smallsat_cmg_cs2;
    const double t10 = t8*t9;
    const double t11 = (t9*t9);
    const double t12 = (x[18]*x[18]) + (x[19]*x[19]);
    const double t13 = (x[20]*x[20]) + (x[21]*x[21]);
    const double t14 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t15 = ((pd[0]*x[18] + pd[1]*x[19]) + (pd[2]*x[20] + pd[3]*x[21])) + (pd[4]*x[22] + pd[5]*x[23]);
    const double t16 = pd[21] - t15;
    const double t17 = pd[25]*t16;
    const double t18 = ((pd[6]*x[18] + pd[7]*x[19]) + (pd[8]*x[20] + pd[9]*x[21])) + (pd[10]*x[22] + pd[11]*x[23]);
    const double t19 = pd[26] - (t18 + pd[27]*t17);
    const double t20 = pd[31]*t19;
    const double t21 = (((pd[32] + pd[33]*t2) + (pd[34]*t3 + pd[35]*t6)) + ((pd[36]*t7 + pd[37]*t10) + (pd[38]*t11 + pd[39]*t12))) + (((pd[40]*x[18] + pd[41]*x[19]) + (pd[42]*t13 + pd[43]*x[20])) + ((pd[44]*x[21] + pd[45]*t14) + (pd[46]*x[22] + pd[47]*x[23]))) - (t17*t16 + t19*t20);
    const double t22 = pd[18] + t15;
    const double t23 = pd[20]*t22;
    const double t24 = pd[22] - pd[23]*t23;
    const double t25 = pd[25]*t24;
    const double t26 = ((pd[12]*x[18] + pd[13]*x[19]) + (pd[14]*x[20] + pd[15]*x[21])) + (pd[16]*x[22] + pd[17]*x[23]);
    const double t27 = pd[28] - ((t26 + pd[27]*t25) + pd[29]*t23);
    const double t28 = pd[31]*t27;
    const double t29 = (((pd[48] + pd[49]*t12) + (pd[50]*x[18] + pd[51]*x[19])) + ((pd[52]*t13 + pd[53]*x[20]) + (pd[54]*x[21] + pd[55]*t14))) + (((pd[56]*x[22] + pd[57]*x[23]) + (pd[58]*t2 + pd[59]*t3)) + ((pd[60]*t6 + pd[61]*t7) + (pd[62]*t10 + pd[63]*t11))) - ((pd[64]*t23 + t25*t16) + t19*t28);
    const double t30 = 1.0/t21;
    const double t31 = t29*t30;
    const double t32 = (((pd[81] + pd[82]*t2) + (pd[83]*t3 + pd[84]*t6)) + ((pd[85]*t7 + pd[86]*t10) + (pd[87]*t11 + pd[88]*t12))) + (((pd[89]*x[18] + pd[90]*x[19]) + (pd[91]*t13 + pd[92]*x[20])) + ((pd[93]*x[21] + pd[94]*t14) + (pd[95]*x[22] + pd[96]*x[23]))) - ((t25*t24 + t27*t28) + (t29*t31 + t22*t23));
    const double t33 = pd[19] + t18;
    const double t34 = pd[20]*t33;
    const double t35 = pd[24] + t26 - pd[23]*t34;
    const double t36 = pd[25]*t35;
    const double t37 = pd[30] - (pd[27]*t36 + pd[29]*t34);
    const double t38 = pd[31]*t37;
    const double t39 = (((pd[65] + pd[66]*t12) + (pd[67]*x[18] + pd[68]*x[19])) + ((pd[69]*t13 + pd[70]*x[20]) + (pd[71]*x[21] + pd[72]*t14))) + (((pd[73]*x[22] + pd[74]*x[23]) + (pd[75]*t2 + pd[76]*t3)) + ((pd[77]*t6 + pd[78]*t7) + (pd[79]*t10 + pd[80]*t11))) - ((pd[64]*t34 + t36*t16) + t19*t38);
    const double t40 = t39*t30;
    const double t41 = (((pd[97] + pd[98]*t12) + (pd[99]*x[18] + pd[100]*x[19])) + ((pd[101]*t13 + pd[102]*x[20]) + (pd[103]*x[21] + pd[104]*t14))) + (((pd[105]*x[22] + pd[106]*x[23]) + (pd[107]*t2 + pd[108]*t3)) + ((pd[109]*t6 + pd[110]*t7) + (pd[111]*t10 + pd[112]*t11))) - ((t36*t24 + t27*t38) + (t29*t40 + t22*t34));
    const double t42 = 1.0/t32;
    const double t43 = t41*t42;
    const double t44 = (((pd[113] + pd[114]*t2) + (pd[115]*t3 + pd[116]*t6)) + ((pd[117]*t7 + pd[118]*t10) + (pd[119]*t11 + pd[120]*t12))) + (((pd[121]*x[18] + pd[122]*x[19]) + (pd[123]*t13 + pd[124]*x[20])) + ((pd[125]*x[21] + pd[126]*t14) + (pd[127]*x[22] + pd[128]*x[23]))) - (((t36*t35 + t37*t38) + (t39*t40 + t41*t43)) + t33*t34);
    const double t45 = x[3] - (((pd[129]*x[12] + pd[130]*x[13]) + (pd[131]*x[14] + pd[132]*x[15])) + (pd[133]*x[16] + pd[134]*x[17]));
    const double t46 = x[4] - (((pd[135]*x[12] + pd[136]*x[13]) + (pd[137]*x[14] + pd[138]*x[15])) + ((pd[139]*x[16] + pd[140]*x[17]) + pd[141]*t45));
    const double t47 = x[5] - (((pd[142]*x[12] + pd[143]*x[13]) + (pd[144]*x[14] + pd[145]*x[15])) + ((pd[146]*x[16] + pd[147]*x[17]) + (pd[148]*t45 + pd[149]*t46)));
    const double t48 = (x[0] + pd[151]*t1) + (pd[153]*t4 + pd[155]*t8) - ((((pd[150]*t0 + pd[152]*t5) + (pd[154]*t9 + pd[156]*x[6])) + ((pd[157]*x[7] + pd[158]*x[8]) + (pd[159]*x[12] + pd[160]*x[13]))) + (((pd[161]*x[14] + pd[162]*x[15]) + (pd[163]*x[16] + pd[164]*x[17])) + ((pd[165]*t45 + t17*t46) + t20*t47)));
    const double t49 = (x[1] + pd[167]*t1) + (pd[169]*t4 + pd[171]*t8) - ((((pd[166]*t0 + pd[168]*t5) + (pd[170]*t9 + pd[172]*x[6])) + ((pd[173]*x[7] + pd[174]*x[8]) + (pd[175]*x[12] + pd[176]*x[13]))) + (((pd[177]*x[14] + pd[178]*x[15]) + (pd[179]*x[16] + pd[180]*x[17])) + ((t25*t46 + t28*t47) + (t31*t48 + t45*t23))));
    const double t50 = 1.0/t44;
    const double t51 = (x[2] + pd[182]*t1) + (pd[184]*t4 + pd[186]*t8) - (((((pd[181]*t0 + pd[183]*t5) + (pd[185]*t9 + pd[187]*x[6])) + ((pd[188]*x[7] + pd[189]*x[8]) + (pd[190]*x[12] + pd[191]*x[13]))) + (((pd[192]*x[14] + pd[193]*x[15]) + (pd[194]*x[16] + pd[195]*x[17])) + ((t36*t46 + t38*t47) + (t40*t48 + t43*t49)))) + t45*t34);
    const double t52 = t50*t51;
    const double t53 = t42*t49 - t43*t52;
    const double t54 = t30*t48 - (t31*t53 + t40*t52);
    const double o0 = t54;
    const double o1 = t53;
    const double o2 = t52;
    const double t55 = pd[31]*t47 - ((t20*t54 + t28*t53) + t38*t52);
    const double t56 = pd[25]*t46 - ((pd[149]*t55 + t17*t54) + (t25*t53 + t36*t52));
    const double t57 = pd[20]*t45 - (((pd[141]*t56 + pd[148]*t55) + (pd[165]*t54 + t23*t53)) + t34*t52);
    const double o3 = t57;
    const double o4 = t56;
    const double o5 = t55;
    const double t58 = pd[204]*x[6] - ((pd[156]*t54 + pd[172]*t53) + pd[187]*t52);
    const double o6 = t58;
    const double t59 = pd[203]*x[7] - ((pd[157]*t54 + pd[173]*t53) + pd[188]*t52);
    const double o7 = t59;
    const double t60 = pd[202]*x[8] - ((pd[158]*t54 + pd[174]*t53) + pd[189]*t52);
    const double o8 = t60;
    const double t61 = pd[201]*x[12] - (((pd[129]*t57 + pd[135]*t56) + (pd[142]*t55 + pd[159]*t54)) + (pd[175]*t53 + pd[190]*t52));
    const double o9 = t61;
    const double t62 = pd[200]*x[13] - (((pd[130]*t57 + pd[136]*t56) + (pd[143]*t55 + pd[160]*t54)) + (pd[176]*t53 + pd[191]*t52));
    const double o10 = t62;
    const double t63 = pd[199]*x[14] - (((pd[131]*t57 + pd[137]*t56) + (pd[144]*t55 + pd[161]*t54)) + (pd[177]*t53 + pd[192]*t52));
    const double o11 = t63;
    const double t64 = pd[198]*x[15] - (((pd[132]*t57 + pd[138]*t56) + (pd[145]*t55 + pd[162]*t54)) + (pd[178]*t53 + pd[193]*t52));
    const double o12 = t64;
    const double t65 = pd[197]*x[16] - (((pd[133]*t57 + pd[139]*t56) + (pd[146]*t55 + pd[163]*t54)) + (pd[179]*t53 + pd[194]*t52));
    const double o13 = t65;
    const double t66 = pd[196]*x[17] - (((pd[134]*t57 + pd[140]*t56) + (pd[147]*t55 + pd[164]*t54)) + (pd[180]*t53 + pd[195]*t52));
    const double o14 = t66;
    if (!((t21 > 0.0) & (t21 < HUGE_VAL) & (t32 > 0.0) & (t32 < HUGE_VAL) & (t44 > 0.0) & (t44 < HUGE_VAL))) return 2;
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
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[9], x[11], x[10], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
    const double t0 = p[19] + p[17];
    const double t1 = p[31] + p[29];
    const double t2 = p[43] + p[41];
    const double t3 = p[56]*p[55];
    const double t4 = 1.0*t3;
    const double t5 = t4;
    const double t6 = t4;
    const double t7 = p[68]*p[67];
    const double t8 = 1.0*t7;
    const double t9 = t8;
    const double t10 = t8;
    const double t11 = p[80]*p[79];
    const double t12 = 1.0*t11;
    const double t13 = t12;
    const double t14 = t12;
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
    const double t157 = smallsat_cmg_cs0;
    const double t158 = t156*t157;
    const double t159 = smallsat_cmg_sn0;
    const double t160 = t159*p[10];
    const double t161 = t158 + t160;
    const double t162 = (t161*t161);
    const double t163 = t157*p[10] - t156*t159;
    const double t164 = (t163*t163);
    const double t165 = (p[25]*p[25]);
    const double t166 = p[39]*p[35] - p[38]*p[36];
    const double t167 = smallsat_cmg_cs1;
    const double t168 = t166*t167;
    const double t169 = smallsat_cmg_sn1;
    const double t170 = t169*p[34];
    const double t171 = t168 + t170;
    const double t172 = (t171*t171);
    const double t173 = smallsat_cmg_cs2;
    const double t174 = p[27]*p[23] - p[26]*p[24];
    const double t175 = smallsat_cmg_sn2;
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
    if (!((t0 > 0.0) & (t0 < HUGE_VAL) & (t1 > 0.0) & (t1 < HUGE_VAL) & (t2 > 0.0) & (t2 < HUGE_VAL) & (t5 > 0.0) & (t5 < HUGE_VAL) & (t6 > 0.0) & (t6 < HUGE_VAL) & (t9 > 0.0) & (t9 < HUGE_VAL) & (t10 > 0.0) & (t10 < HUGE_VAL) & (t13 > 0.0) & (t13 < HUGE_VAL) & (t14 > 0.0) & (t14 < HUGE_VAL) & (t48 > 0.0) & (t48 < HUGE_VAL) & (t79 > 0.0) & (t79 < HUGE_VAL) & (t107 > 0.0) & (t107 < HUGE_VAL) & (t310 > 0.0) & (t310 < HUGE_VAL) & (t392 > 0.0) & (t392 < HUGE_VAL) & (t477 > 0.0) & (t477 < HUGE_VAL))) return 2;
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
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[10], x[11], x[9], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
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
    const double a192 = smallsat_cmg_cs0;
    const double a193 = smallsat_cmg_sn0;
    const double a194 = a191*a192 + a193*p[22];
    const double a195 = (a194*a194);
    const double a196 = (p[25]*p[25]);
    const double a197 = (p[13]*p[13]);
    const double a198 = p[39]*p[35] - p[38]*p[36];
    const double a199 = smallsat_cmg_cs1;
    const double a200 = smallsat_cmg_sn1;
    const double a201 = a198*a199 + a200*p[34];
    const double a202 = (a201*a201);
    const double a203 = a199*p[34] - a198*a200;
    const double a204 = (a203*a203);
    const double a205 = p[15]*p[11] - p[14]*p[12];
    const double a206 = smallsat_cmg_sn2;
    const double a207 = smallsat_cmg_cs2;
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
    /* [PD_NONE_, NPD - 2): the entries no function reads (the ABI words after them were just
     * compared with finite constants) */
    rc = smallsat_cmg_check_pd_(pd, SMALLSAT_CMG_PD_NONE_, SMALLSAT_CMG_NPD - 2);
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
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[9], x[11], x[10], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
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
    const double t159 = smallsat_cmg_cs0;
    const double t160 = smallsat_cmg_sn0;
    const double t161 = p[14]*p[10] - p[13]*p[11];
    const double t162 = p[15]*p[11] - p[14]*p[12];
    const double t163 = (((vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11])) + vb[2]*(t159*t161 + t160*p[12]))*((vb[0]*(t159*t162 + t160*p[10]) + vb[1]*(t158*t159 + t160*p[11])) + vb[2]*(t159*t161 + t160*p[12])));
    const double t164 = (1.0/2.0)*p[17];
    const double t165 = -(t114 + t118);
    const double t166 = -(t66 + t77);
    const double t167 = p[38]*p[34] - p[37]*p[35];
    const double t168 = smallsat_cmg_cs1;
    const double t169 = smallsat_cmg_sn1;
    const double t170 = p[37]*p[36] - p[39]*p[34];
    const double t171 = p[39]*p[35] - p[38]*p[36];
    const double t172 = (1.0/2.0)*(((vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35])) + vb[2]*(t167*t168 + t169*p[36]))*((vb[0]*(t168*t171 + t169*p[34]) + vb[1]*(t168*t170 + t169*p[35])) + vb[2]*(t167*t168 + t169*p[36])));
    const double t173 = t132*t91;
    const double t174 = p[26]*p[22] - p[25]*p[23];
    const double t175 = smallsat_cmg_sn2;
    const double t176 = smallsat_cmg_cs2;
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
    double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
    { const double smallsat_cmg_angles[4] = {x[11], x[10], x[9], 0.0};
      smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
    }
    const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
    const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
    const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
    const double t0 = vb[8]*(p[43] + p[41]);
    const double t1 = vb[6]*(p[19] + p[17]);
    const double t2 = p[39]*p[35] - p[38]*p[36];
    const double t3 = smallsat_cmg_sn0;
    const double t4 = smallsat_cmg_cs0;
    const double t5 = t4*p[34] - t2*t3;
    const double t6 = p[40]*p[45];
    const double t7 = p[27]*p[23] - p[26]*p[24];
    const double t8 = smallsat_cmg_sn1;
    const double t9 = smallsat_cmg_cs1;
    const double t10 = t9*p[22] - t7*t8;
    const double t11 = p[28]*p[33];
    const double t12 = vb[7]*(p[31] + p[29]);
    const double t13 = p[15]*p[11] - p[14]*p[12];
    const double t14 = smallsat_cmg_sn2;
    const double t15 = smallsat_cmg_cs2;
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
        double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
        { const double smallsat_cmg_angles[4] = {x[11], x[10], x[9], 0.0};
          smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
        }
        const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
        const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
        const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
        const double t0 = smallsat_cmg_sn0;
        const double t1 = smallsat_cmg_cs0;
        const double t2 = p[40]*p[45];
        const double t3 = smallsat_cmg_sn1;
        const double t4 = smallsat_cmg_cs1;
        const double t5 = p[28]*p[33];
        const double t6 = smallsat_cmg_sn2;
        const double t7 = smallsat_cmg_cs2;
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
        double smallsat_cmg_sn[4], smallsat_cmg_cs[4];
        { const double smallsat_cmg_angles[4] = {x[11], x[10], x[9], 0.0};
          smallsat_cmg_sincos4_(smallsat_cmg_angles + 0, smallsat_cmg_sn + 0, smallsat_cmg_cs + 0);
        }
        const double smallsat_cmg_sn0 = smallsat_cmg_sn[0], smallsat_cmg_cs0 = smallsat_cmg_cs[0];
        const double smallsat_cmg_sn1 = smallsat_cmg_sn[1], smallsat_cmg_cs1 = smallsat_cmg_cs[1];
        const double smallsat_cmg_sn2 = smallsat_cmg_sn[2], smallsat_cmg_cs2 = smallsat_cmg_cs[2];
        const double t0 = smallsat_cmg_sn0;
        const double t1 = smallsat_cmg_cs0;
        const double t2 = p[40]*p[45];
        const double t3 = smallsat_cmg_sn1;
        const double t4 = smallsat_cmg_cs1;
        const double t5 = p[28]*p[33];
        const double t6 = smallsat_cmg_sn2;
        const double t7 = smallsat_cmg_cs2;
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
