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
void smallsat_mw_sincos_(double x, double *restrict sn, double *restrict cs)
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
 * own_trig): the same operations as smallsat_mw_sincos_ lane by lane, so the same bits, written
 * as loops over four lanes with selects that gcc -O2 turns into vector chains (-march=native:
 * AVX2) instead of four scalar chains.  If any lane is outside |x| <= 2^20 (or NaN), each lane
 * goes through smallsat_mw_sincos_.  Not inlined: a call of its own was faster in the RK4 loop
 * than inlined copies (README, Basilisk section, Session 9 branch step). */
static
#if defined(__GNUC__)
__attribute__((noinline, unused))  /* unused: a model without two state angles has no call */
#endif
void smallsat_mw_sincos4_(const double *restrict x, double *restrict sn, double *restrict cs)
{
    double y[4], lo[4], s[4], c[4];
    unsigned q[4];
    int i, out = 0;
    for (i = 0; i < 4; ++i)
        out |= !(fabs(x[i]) <= 0x1p20);
    if (out) {
        for (i = 0; i < 4; ++i)
            smallsat_mw_sincos_(x[i], &sn[i], &cs[i]);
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
/* work layout: prepared parameters pd (SMALLSAT_MW_NPD) or packed Phi (SMALLSAT_MW_NSLOT_), then vbar (SMALLSAT_MW_NV) */
#define SMALLSAT_MW_NSLOT_ 75
#define SMALLSAT_MW_NWORK0_ (SMALLSAT_MW_NPD > SMALLSAT_MW_NSLOT_ ? SMALLSAT_MW_NPD : SMALLSAT_MW_NSLOT_)
/* pd layout: read by both prepared functions [0, SMALLSAT_MW_PD_RHS_), only by rhs_prepared
 * [SMALLSAT_MW_PD_RHS_, SMALLSAT_MW_PD_NONE_), by neither [SMALLSAT_MW_PD_NONE_, SMALLSAT_MW_PD_VEL_), only by
 * velocities_prepared [SMALLSAT_MW_PD_VEL_, SMALLSAT_MW_NPD) */
#define SMALLSAT_MW_PD_RHS_ 148
#define SMALLSAT_MW_PD_NONE_ 286
#define SMALLSAT_MW_PD_VEL_ 286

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

/* the spacecraft file's numbers, one assignment each: not a loop over a constant array, which
 * GCC 12.2 with -march=native on AVX-512 Intel hosts vectorised wrong (the constant {1, 1, 0, 0}
 * stored as four 1.0; README "Runtime and control laws") */
void smallsat_mw_default_params(double *restrict p)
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
    p[21] = 0.0;     /* delta_lock_1 */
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
    p[33] = 0.0;     /* delta_lock_2 */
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
    p[45] = 0.0;     /* delta_lock_3 */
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
    pd[156] = p[52];
    pd[157] = p[53];
    pd[158] = p[54];
    pd[202] = p[64];
    pd[203] = p[65];
    pd[204] = p[66];
    pd[248] = p[76];
    pd[249] = p[77];
    pd[250] = p[78];
    const double a3 = p[56]*p[55];
    wk[0] = a3;
    pd[154] = 2.0*a3;
    pd[175] = 0.39149587801981289*a3;
    pd[193] = 0.21696794755535964*a3;
    const double a4 = 1.0*a3;
    wk[1] = a4;
    const double a5 = a4;
    if (!(a5 > 0.0) || !isfinite(a5)) return 2;
    const double a6 = a4;
    if (!(a6 > 0.0) || !isfinite(a6)) return 2;
    const double a7 = 1.0/a6;
    wk[2] = a7;
    pd[146] = a7;
    const double a8 = 1.0/a5;
    wk[3] = a8;
    pd[147] = a8;
    const double a9 = p[68]*p[67];
    wk[4] = a9;
    pd[200] = 2.0*a9;
    pd[221] = 0.39149587801981289*a9;
    pd[239] = 0.21696794755535964*a9;
    const double a10 = 1.0*a9;
    wk[5] = a10;
    const double a11 = a10;
    if (!(a11 > 0.0) || !isfinite(a11)) return 2;
    const double a12 = a10;
    if (!(a12 > 0.0) || !isfinite(a12)) return 2;
    const double a13 = 1.0/a12;
    wk[6] = a13;
    pd[144] = a13;
    const double a14 = 1.0/a11;
    wk[7] = a14;
    pd[145] = a14;
    const double a15 = p[80]*p[79];
    wk[8] = a15;
    pd[246] = 2.0*a15;
    pd[267] = 0.39149587801981289*a15;
    pd[285] = 0.21696794755535964*a15;
    const double a16 = 1.0*a15;
    wk[9] = a16;
    const double a17 = a16;
    if (!(a17 > 0.0) || !isfinite(a17)) return 2;
    const double a18 = a16;
    if (!(a18 > 0.0) || !isfinite(a18)) return 2;
    const double a19 = 1.0/a18;
    wk[10] = a19;
    pd[142] = a19;
    const double a20 = 1.0/a17;
    wk[11] = a20;
    pd[143] = a20;
    const double a21 = 1.0/a2;
    wk[12] = a21;
    pd[286] = a21;
    const double a22 = 1.0/a1;
    wk[13] = a22;
    pd[287] = a22;
    const double a23 = 1.0/a0;
    wk[14] = a23;
    pd[288] = a23;
    const double a24 = 0.78299175603962579*p[55];
    const double a25 = a24*p[49];
    wk[15] = a25;
    pd[159] = a25;
    const double a26 = a24*p[50];
    wk[16] = a26;
    pd[160] = a26;
    const double a27 = a24*p[51];
    wk[17] = a27;
    pd[161] = a27;
    const double a28 = p[52]*p[50];
    const double a29 = p[53]*p[49];
    pd[0] = a24*a28 - a24*a29;
    const double a30 = 0.43393589511071928*p[55];
    pd[1] = a28*a30 - a29*a30;
    const double a31 = a30*p[49];
    wk[18] = a31;
    pd[180] = a31;
    const double a32 = a30*p[50];
    wk[19] = a32;
    pd[181] = a32;
    const double a33 = a30*p[51];
    wk[20] = a33;
    pd[182] = a33;
    const double a34 = p[52]*p[51];
    const double a35 = p[54]*p[49];
    pd[6] = a24*a34 - a24*a35;
    pd[7] = a34*a30 - a35*a30;
    const double a36 = p[53]*p[51];
    const double a37 = p[54]*p[50];
    pd[12] = a36*a24 - a37*a24;
    pd[13] = a36*a30 - a37*a30;
    const double a38 = 1.0/p[56];
    const double a39 = a38*p[49];
    wk[21] = a39;
    pd[165] = a39;
    const double a40 = a38*p[50];
    wk[22] = a40;
    pd[166] = a40;
    const double a41 = a38*p[51];
    wk[23] = a41;
    pd[167] = a41;
    const double a42 = a36 - a37;
    wk[24] = a42;
    const double a43 = a42*a38;
    wk[25] = a43;
    pd[151] = a43;
    const double a44 = a35 - a34;
    wk[26] = a44;
    const double a45 = a44*a38;
    wk[27] = a45;
    pd[152] = a45;
    const double a46 = a28 - a29;
    wk[28] = a46;
    const double a47 = a46*a38;
    wk[29] = a47;
    pd[153] = a47;
    const double a48 = a24*p[56];
    wk[30] = a48;
    const double a49 = a48*p[52];
    wk[31] = a49;
    pd[171] = a49;
    const double a50 = a48*p[53];
    wk[32] = a50;
    pd[172] = a50;
    const double a51 = a48*p[54];
    wk[33] = a51;
    pd[173] = a51;
    const double a52 = (p[56]*p[56]*p[56]);
    wk[34] = a52;
    const double a53 = p[57]/a52;
    pd[174] = 12.362363368326191*a53;
    pd[192] = 485.51881851337106*a53;
    const double a54 = 0.43393589511071928*a3;
    wk[35] = a54;
    const double a55 = a54*p[52];
    wk[36] = a55;
    pd[189] = a55;
    const double a56 = a54*p[53];
    wk[37] = a56;
    pd[190] = a56;
    const double a57 = a54*p[54];
    wk[38] = a57;
    pd[191] = a57;
    const double a58 = 0.78299175603962579*p[67];
    const double a59 = a58*p[61];
    wk[39] = a59;
    pd[205] = a59;
    const double a60 = a58*p[62];
    wk[40] = a60;
    pd[206] = a60;
    const double a61 = a58*p[63];
    wk[41] = a61;
    pd[207] = a61;
    const double a62 = p[64]*p[62];
    const double a63 = p[65]*p[61];
    pd[2] = a58*a62 - a58*a63;
    const double a64 = 0.43393589511071928*p[67];
    pd[3] = a62*a64 - a63*a64;
    const double a65 = a64*p[61];
    wk[42] = a65;
    pd[226] = a65;
    const double a66 = a64*p[62];
    wk[43] = a66;
    pd[227] = a66;
    const double a67 = a64*p[63];
    wk[44] = a67;
    pd[228] = a67;
    const double a68 = p[64]*p[63];
    const double a69 = p[66]*p[61];
    pd[8] = a58*a68 - a58*a69;
    pd[9] = a68*a64 - a69*a64;
    const double a70 = p[65]*p[63];
    const double a71 = p[66]*p[62];
    pd[14] = a70*a58 - a71*a58;
    pd[15] = a70*a64 - a71*a64;
    const double a72 = 1.0/p[68];
    const double a73 = a72*p[61];
    wk[45] = a73;
    pd[211] = a73;
    const double a74 = a72*p[62];
    wk[46] = a74;
    pd[212] = a74;
    const double a75 = a72*p[63];
    wk[47] = a75;
    pd[213] = a75;
    const double a76 = a70 - a71;
    wk[48] = a76;
    const double a77 = a76*a72;
    wk[49] = a77;
    pd[197] = a77;
    const double a78 = a69 - a68;
    wk[50] = a78;
    const double a79 = a78*a72;
    wk[51] = a79;
    pd[198] = a79;
    const double a80 = a62 - a63;
    wk[52] = a80;
    const double a81 = a80*a72;
    wk[53] = a81;
    pd[199] = a81;
    const double a82 = a58*p[68];
    wk[54] = a82;
    const double a83 = a82*p[64];
    wk[55] = a83;
    pd[217] = a83;
    const double a84 = a82*p[65];
    wk[56] = a84;
    pd[218] = a84;
    const double a85 = a82*p[66];
    wk[57] = a85;
    pd[219] = a85;
    const double a86 = (p[68]*p[68]*p[68]);
    wk[58] = a86;
    const double a87 = p[69]/a86;
    pd[220] = 12.362363368326191*a87;
    pd[238] = 485.51881851337106*a87;
    const double a88 = 0.43393589511071928*a9;
    wk[59] = a88;
    const double a89 = a88*p[64];
    wk[60] = a89;
    pd[235] = a89;
    const double a90 = a88*p[65];
    wk[61] = a90;
    pd[236] = a90;
    const double a91 = a88*p[66];
    wk[62] = a91;
    pd[237] = a91;
    const double a92 = 0.78299175603962579*p[79];
    const double a93 = a92*p[73];
    wk[63] = a93;
    pd[251] = a93;
    const double a94 = a92*p[74];
    wk[64] = a94;
    pd[252] = a94;
    const double a95 = a92*p[75];
    wk[65] = a95;
    pd[253] = a95;
    const double a96 = p[76]*p[74];
    const double a97 = p[77]*p[73];
    pd[4] = a92*a96 - a92*a97;
    const double a98 = 0.43393589511071928*p[79];
    pd[5] = a96*a98 - a97*a98;
    const double a99 = a98*p[73];
    wk[66] = a99;
    pd[272] = a99;
    const double a100 = a98*p[74];
    wk[67] = a100;
    pd[273] = a100;
    const double a101 = a98*p[75];
    wk[68] = a101;
    pd[274] = a101;
    const double a102 = p[76]*p[75];
    const double a103 = p[78]*p[73];
    pd[10] = a92*a102 - a92*a103;
    pd[11] = a102*a98 - a103*a98;
    const double a104 = p[77]*p[75];
    const double a105 = p[78]*p[74];
    pd[16] = a104*a92 - a105*a92;
    pd[17] = a104*a98 - a105*a98;
    const double a106 = 1.0/p[80];
    const double a107 = a106*p[73];
    wk[69] = a107;
    pd[257] = a107;
    const double a108 = a106*p[74];
    wk[70] = a108;
    pd[258] = a108;
    const double a109 = a106*p[75];
    wk[71] = a109;
    pd[259] = a109;
    const double a110 = a104 - a105;
    wk[72] = a110;
    const double a111 = a110*a106;
    wk[73] = a111;
    pd[243] = a111;
    const double a112 = a103 - a102;
    wk[74] = a112;
    const double a113 = a112*a106;
    wk[75] = a113;
    pd[244] = a113;
    const double a114 = a96 - a97;
    wk[76] = a114;
    const double a115 = a114*a106;
    wk[77] = a115;
    pd[245] = a115;
    const double a116 = a92*p[80];
    wk[78] = a116;
    const double a117 = a116*p[76];
    wk[79] = a117;
    pd[263] = a117;
    const double a118 = a116*p[77];
    wk[80] = a118;
    pd[264] = a118;
    const double a119 = a116*p[78];
    wk[81] = a119;
    pd[265] = a119;
    const double a120 = (p[80]*p[80]*p[80]);
    wk[82] = a120;
    const double a121 = p[81]/a120;
    pd[266] = 12.362363368326191*a121;
    pd[284] = 485.51881851337106*a121;
    const double a122 = 0.43393589511071928*a15;
    wk[83] = a122;
    const double a123 = a122*p[76];
    wk[84] = a123;
    pd[281] = a123;
    const double a124 = a122*p[77];
    wk[85] = a124;
    pd[282] = a124;
    const double a125 = a122*p[78];
    wk[86] = a125;
    pd[283] = a125;
    const double a126 = 1.0*p[55];
    wk[87] = a126;
    const double a127 = a126*a38;
    wk[88] = a127;
    const double a128 = a127*(p[49]*p[49]) + a4*(p[52]*p[52]);
    pd[33] = a128;
    const double a129 = a127*(p[50]*p[50]) + a4*(p[53]*p[53]);
    pd[64] = a129;
    const double a130 = a127*(p[51]*p[51]) + a4*(p[54]*p[54]);
    wk[89] = a130;
    pd[84] = a130;
    const double a131 = a4*p[52];
    wk[90] = a131;
    const double a132 = a131*p[53] + a126*a39*p[50];
    pd[43] = a132;
    const double a133 = 1.0*p[67];
    wk[91] = a133;
    const double a134 = a133*a72;
    wk[92] = a134;
    const double a135 = a134*(p[61]*p[61]) + a10*(p[64]*p[64]);
    pd[36] = a135;
    const double a136 = a134*(p[62]*p[62]) + a10*(p[65]*p[65]);
    pd[67] = a136;
    const double a137 = a134*(p[63]*p[63]) + a10*(p[66]*p[66]);
    wk[93] = a137;
    pd[87] = a137;
    const double a138 = a10*p[64];
    wk[94] = a138;
    const double a139 = a138*p[66] + a133*a75*p[61];
    wk[95] = a139;
    pd[57] = a139;
    const double a140 = a133*a74;
    const double a141 = a140*p[61] + a138*p[65];
    pd[46] = a141;
    const double a142 = a10*p[65];
    wk[96] = a142;
    const double a143 = a140*p[63] + a142*p[66];
    wk[97] = a143;
    pd[77] = a143;
    const double a144 = 1.0*p[79];
    wk[98] = a144;
    const double a145 = a106*a144;
    wk[99] = a145;
    const double a146 = a16*(p[76]*p[76]) + a145*(p[73]*p[73]);
    pd[39] = a146;
    const double a147 = a16*(p[77]*p[77]) + a145*(p[74]*p[74]);
    pd[70] = a147;
    const double a148 = a16*(p[78]*p[78]) + a145*(p[75]*p[75]);
    wk[100] = a148;
    pd[90] = a148;
    const double a149 = a16*p[77];
    wk[101] = a149;
    const double a150 = a149*p[76] + a107*a144*p[74];
    pd[49] = a150;
    const double a151 = a144*p[75];
    const double a152 = a107*a151 + a16*p[76]*p[78];
    wk[102] = a152;
    pd[60] = a152;
    const double a153 = a108*a151 + a149*p[78];
    wk[103] = a153;
    pd[80] = a153;
    const double a154 = a126*p[51];
    const double a155 = a4*p[54];
    wk[104] = a155;
    const double a156 = a154*a39 + a155*p[52];
    wk[105] = a156;
    pd[54] = a156;
    const double a157 = a154*a40 + a155*p[53];
    wk[106] = a157;
    pd[74] = a157;
    const double a158 = a42*a24;
    const double a159 = a158;
    wk[107] = a159;
    const double a160 = a159*a8;
    pd[93] = a160;
    const double a161 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    wk[108] = a161;
    const double a162 = a158*a161;
    wk[109] = a162;
    pd[162] = a162;
    const double a163 = a24*a44;
    const double a164 = a163*a161;
    wk[110] = a164;
    pd[163] = a164;
    const double a165 = a163;
    wk[111] = a165;
    const double a166 = a165*a8;
    pd[99] = a166;
    const double a167 = a24*a46;
    const double a168 = a167*a161;
    wk[112] = a168;
    pd[164] = a168;
    const double a169 = a167;
    wk[113] = a169;
    const double a170 = a169*a8;
    wk[114] = a170;
    pd[106] = a170;
    const double a171 = a42*a30;
    const double a172 = a161*a171;
    wk[115] = a172;
    pd[183] = a172;
    const double a173 = a171;
    wk[116] = a173;
    const double a174 = a173*a7;
    pd[94] = a174;
    const double a175 = a44*a30;
    const double a176 = a161*a175;
    wk[117] = a176;
    pd[184] = a176;
    const double a177 = a175;
    wk[118] = a177;
    const double a178 = a177*a7;
    pd[100] = a178;
    const double a179 = a46*a30;
    const double a180 = a161*a179;
    wk[119] = a180;
    pd[185] = a180;
    const double a181 = a179;
    wk[120] = a181;
    const double a182 = a181*a7;
    wk[121] = a182;
    pd[107] = a182;
    const double a183 = a76*a58;
    const double a184 = a183;
    wk[122] = a184;
    const double a185 = a184*a14;
    pd[95] = a185;
    const double a186 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    wk[123] = a186;
    const double a187 = a183*a186;
    wk[124] = a187;
    pd[208] = a187;
    const double a188 = a58*a78;
    const double a189 = a188*a186;
    wk[125] = a189;
    pd[209] = a189;
    const double a190 = a188;
    wk[126] = a190;
    const double a191 = a190*a14;
    pd[101] = a191;
    const double a192 = a58*a80;
    const double a193 = a192*a186;
    wk[127] = a193;
    pd[210] = a193;
    const double a194 = a192;
    wk[128] = a194;
    const double a195 = a194*a14;
    wk[129] = a195;
    pd[108] = a195;
    const double a196 = a76*a64;
    const double a197 = a196*a186;
    wk[130] = a197;
    pd[229] = a197;
    const double a198 = a196;
    wk[131] = a198;
    const double a199 = a198*a13;
    pd[96] = a199;
    const double a200 = a78*a64;
    const double a201 = a200*a186;
    wk[132] = a201;
    pd[230] = a201;
    const double a202 = a200;
    wk[133] = a202;
    const double a203 = a202*a13;
    pd[102] = a203;
    const double a204 = a80*a64;
    const double a205 = a204*a186;
    wk[134] = a205;
    pd[231] = a205;
    const double a206 = a204;
    wk[135] = a206;
    const double a207 = a206*a13;
    wk[136] = a207;
    pd[109] = a207;
    const double a208 = a110*a92;
    const double a209 = a208;
    wk[137] = a209;
    const double a210 = a209*a20;
    pd[97] = a210;
    const double a211 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    wk[138] = a211;
    const double a212 = a208*a211;
    wk[139] = a212;
    pd[254] = a212;
    const double a213 = a92*a112;
    const double a214 = a213*a211;
    wk[140] = a214;
    pd[255] = a214;
    const double a215 = a213;
    wk[141] = a215;
    const double a216 = a215*a20;
    pd[103] = a216;
    const double a217 = a92*a114;
    const double a218 = a217*a211;
    wk[142] = a218;
    pd[256] = a218;
    const double a219 = a217;
    wk[143] = a219;
    const double a220 = a219*a20;
    wk[144] = a220;
    pd[110] = a220;
    const double a221 = a110*a98;
    const double a222 = a211*a221;
    wk[145] = a222;
    pd[275] = a222;
    const double a223 = a221;
    wk[146] = a223;
    const double a224 = a19*a223;
    const double a225 = ((a128 + a135) + (a146 + p[0])) + ((a145*(a110*a110) + a134*(a76*a76)) + a127*(a42*a42)) - (((a224*a223 + a159*a160) + (a173*a174 + a184*a185)) + (a198*a199 + a209*a210));
    if (!(a225 > 0.0) || !isfinite(a225)) return 2;
    pd[98] = a224;
    const double a226 = 1.0/a225;
    wk[147] = a226;
    pd[20] = a226;
    const double a227 = a112*a98;
    const double a228 = a211*a227;
    wk[148] = a228;
    pd[276] = a228;
    const double a229 = a227;
    wk[149] = a229;
    const double a230 = a19*a229;
    pd[104] = a230;
    const double a231 = a144*a111;
    wk[150] = a231;
    const double a232 = ((a141 + a132) + (a150 + a112*a231)) + (a133*a77*a78 + a126*a45*a42) - (((a230*a223 + a159*a166) + (a173*a178 + a184*a191)) + (a198*a203 + a209*a216));
    wk[151] = a232;
    pd[23] = a232;
    const double a233 = a232*a226;
    const double a234 = ((a147 + a129) + (a136 + p[0])) + ((a145*(a112*a112) + a134*(a78*a78)) + a127*(a44*a44)) - (((a230*a229 + a232*a233) + (a165*a166 + a177*a178)) + ((a190*a191 + a202*a203) + a215*a216));
    if (!(a234 > 0.0) || !isfinite(a234)) return 2;
    pd[105] = a233;
    const double a235 = 1.0/a234;
    wk[152] = a235;
    pd[25] = a235;
    const double a236 = a114*a98;
    wk[153] = a236;
    const double a237 = a211*a236;
    wk[154] = a237;
    pd[277] = a237;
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
    const double a31 = wk[18];
    const double a32 = wk[19];
    const double a33 = wk[20];
    const double a39 = wk[21];
    const double a40 = wk[22];
    const double a41 = wk[23];
    const double a42 = wk[24];
    const double a43 = wk[25];
    const double a44 = wk[26];
    const double a45 = wk[27];
    const double a46 = wk[28];
    const double a47 = wk[29];
    const double a48 = wk[30];
    const double a49 = wk[31];
    const double a50 = wk[32];
    const double a51 = wk[33];
    const double a54 = wk[35];
    const double a55 = wk[36];
    const double a56 = wk[37];
    const double a57 = wk[38];
    const double a59 = wk[39];
    const double a60 = wk[40];
    const double a61 = wk[41];
    const double a65 = wk[42];
    const double a66 = wk[43];
    const double a67 = wk[44];
    const double a73 = wk[45];
    const double a74 = wk[46];
    const double a75 = wk[47];
    const double a76 = wk[48];
    const double a77 = wk[49];
    const double a78 = wk[50];
    const double a79 = wk[51];
    const double a80 = wk[52];
    const double a81 = wk[53];
    const double a82 = wk[54];
    const double a83 = wk[55];
    const double a84 = wk[56];
    const double a85 = wk[57];
    const double a86 = wk[58];
    const double a88 = wk[59];
    const double a89 = wk[60];
    const double a90 = wk[61];
    const double a91 = wk[62];
    const double a93 = wk[63];
    const double a94 = wk[64];
    const double a95 = wk[65];
    const double a99 = wk[66];
    const double a100 = wk[67];
    const double a101 = wk[68];
    const double a107 = wk[69];
    const double a108 = wk[70];
    const double a109 = wk[71];
    const double a110 = wk[72];
    const double a111 = wk[73];
    const double a112 = wk[74];
    const double a113 = wk[75];
    const double a114 = wk[76];
    const double a115 = wk[77];
    const double a116 = wk[78];
    const double a117 = wk[79];
    const double a118 = wk[80];
    const double a119 = wk[81];
    const double a120 = wk[82];
    const double a122 = wk[83];
    const double a123 = wk[84];
    const double a124 = wk[85];
    const double a125 = wk[86];
    const double a126 = wk[87];
    const double a127 = wk[88];
    const double a130 = wk[89];
    const double a131 = wk[90];
    const double a133 = wk[91];
    const double a134 = wk[92];
    const double a137 = wk[93];
    const double a138 = wk[94];
    const double a139 = wk[95];
    const double a142 = wk[96];
    const double a143 = wk[97];
    const double a144 = wk[98];
    const double a145 = wk[99];
    const double a148 = wk[100];
    const double a149 = wk[101];
    const double a152 = wk[102];
    const double a153 = wk[103];
    const double a155 = wk[104];
    const double a156 = wk[105];
    const double a157 = wk[106];
    const double a159 = wk[107];
    const double a161 = wk[108];
    const double a162 = wk[109];
    const double a164 = wk[110];
    const double a165 = wk[111];
    const double a168 = wk[112];
    const double a169 = wk[113];
    const double a170 = wk[114];
    const double a172 = wk[115];
    const double a173 = wk[116];
    const double a176 = wk[117];
    const double a177 = wk[118];
    const double a180 = wk[119];
    const double a181 = wk[120];
    const double a182 = wk[121];
    const double a184 = wk[122];
    const double a186 = wk[123];
    const double a187 = wk[124];
    const double a189 = wk[125];
    const double a190 = wk[126];
    const double a193 = wk[127];
    const double a194 = wk[128];
    const double a195 = wk[129];
    const double a197 = wk[130];
    const double a198 = wk[131];
    const double a201 = wk[132];
    const double a202 = wk[133];
    const double a205 = wk[134];
    const double a206 = wk[135];
    const double a207 = wk[136];
    const double a209 = wk[137];
    const double a211 = wk[138];
    const double a212 = wk[139];
    const double a214 = wk[140];
    const double a215 = wk[141];
    const double a218 = wk[142];
    const double a219 = wk[143];
    const double a220 = wk[144];
    const double a222 = wk[145];
    const double a223 = wk[146];
    const double a226 = wk[147];
    const double a228 = wk[148];
    const double a229 = wk[149];
    const double a231 = wk[150];
    const double a232 = wk[151];
    const double a235 = wk[152];
    const double a236 = wk[153];
    const double a237 = wk[154];
    const double a238 = a236;
    const double a239 = a19*a238;
    pd[111] = a239;
    const double a240 = a133*a80;
    const double a241 = a126*a46;
    const double a242 = ((a139 + a156) + (a152 + a114*a231)) + (a77*a240 + a43*a241) - (((a239*a223 + a159*a170) + (a173*a182 + a184*a195)) + (a198*a207 + a209*a220));
    pd[29] = a242;
    const double a243 = a242*a226;
    pd[112] = a243;
    const double a244 = ((a143 + a153) + (a157 + a45*a241)) + (a240*a79 + a112*a144*a115) - (((a239*a229 + a232*a243) + (a165*a170 + a177*a182)) + ((a190*a195 + a202*a207) + a215*a220));
    pd[27] = a244;
    const double a245 = a244*a235;
    const double a246 = ((a148 + a130) + (a137 + p[0])) + ((a145*(a114*a114) + a134*(a80*a80)) + a127*(a46*a46)) - (((a239*a238 + a242*a243) + (a244*a245 + a169*a170)) + ((a181*a182 + a194*a195) + (a206*a207 + a219*a220)));
    if (!(a246 > 0.0) || !isfinite(a246)) return 2;
    pd[113] = a245;
    const double a247 = 1.0/a246;
    pd[31] = a247;
    const double a248 = (a45*p[47] + a43*p[46]) + a47*p[48];
    wk[155] = a248;
    const double a249 = 1.5659835120792516*a248;
    const double a250 = a3*a249;
    pd[155] = a250;
    const double a251 = 0.86787179022143857*a248;
    const double a252 = a3*a251;
    pd[179] = a252;
    const double a253 = (a77*p[58] + a81*p[60]) + a79*p[59];
    wk[156] = a253;
    const double a254 = 1.5659835120792516*a253;
    const double a255 = a254*a9;
    pd[201] = a255;
    const double a256 = 0.86787179022143857*a253;
    const double a257 = a256*a9;
    pd[225] = a257;
    const double a258 = (a111*p[70] + a115*p[72]) + a113*p[71];
    wk[157] = a258;
    const double a259 = 1.5659835120792516*a258;
    const double a260 = a15*a259;
    pd[247] = a260;
    const double a261 = 0.86787179022143857*a258;
    const double a262 = a15*a261;
    pd[271] = a262;
    double smallsat_mw_sn0, smallsat_mw_cs0;
    smallsat_mw_sincos_(p[21], &smallsat_mw_sn0, &smallsat_mw_cs0);
    const double a263 = smallsat_mw_cs0;
    wk[158] = a263;
    const double a264 = smallsat_mw_sn0;
    wk[159] = a264;
    const double a265 = p[14]*p[10] - p[13]*p[11];
    wk[160] = a265;
    const double a266 = a263*p[12] - a264*a265;
    wk[161] = a266;
    const double a267 = a266*p[16];
    wk[162] = a267;
    const double a268 = a267*a23;
    wk[163] = a268;
    pd[133] = a268;
    const double a269 = p[15]*p[11] - p[14]*p[12];
    wk[164] = a269;
    const double a270 = a263*p[10] - a269*a264;
    wk[165] = a270;
    const double a271 = a270*p[16];
    wk[166] = a271;
    const double a272 = a271;
    wk[167] = a272;
    const double a273 = a272*a23;
    wk[168] = a273;
    pd[114] = a273;
    const double a274 = p[13]*p[12] - p[15]*p[10];
    wk[169] = a274;
    const double a275 = a263*p[11] - a264*a274;
    wk[170] = a275;
    const double a276 = a275*p[16];
    wk[171] = a276;
    const double a277 = a276;
    wk[172] = a277;
    const double a278 = a277*a23;
    wk[173] = a278;
    pd[124] = a278;
    double smallsat_mw_sn1, smallsat_mw_cs1;
    smallsat_mw_sincos_(p[33], &smallsat_mw_sn1, &smallsat_mw_cs1);
    const double a279 = smallsat_mw_cs1;
    wk[174] = a279;
    const double a280 = smallsat_mw_sn1;
    wk[175] = a280;
    const double a281 = p[26]*p[22] - p[25]*p[23];
    wk[176] = a281;
    const double a282 = a279*p[24] - a280*a281;
    wk[177] = a282;
    const double a283 = a282*p[28];
    wk[178] = a283;
    const double a284 = a283*a22;
    wk[179] = a284;
    pd[134] = a284;
    const double a285 = p[27]*p[23] - p[26]*p[24];
    wk[180] = a285;
    const double a286 = a279*p[22] - a285*a280;
    wk[181] = a286;
    const double a287 = a286*p[28];
    wk[182] = a287;
    const double a288 = a287;
    wk[183] = a288;
    const double a289 = a22*a288;
    wk[184] = a289;
    pd[115] = a289;
    const double a290 = p[25]*p[24] - p[27]*p[22];
    wk[185] = a290;
    const double a291 = a279*p[23] - a280*a290;
    wk[186] = a291;
    const double a292 = a291*p[28];
    wk[187] = a292;
    const double a293 = a292;
    wk[188] = a293;
    const double a294 = a293*a22;
    wk[189] = a294;
    pd[125] = a294;
    double smallsat_mw_sn2, smallsat_mw_cs2;
    smallsat_mw_sincos_(p[45], &smallsat_mw_sn2, &smallsat_mw_cs2);
    const double a295 = smallsat_mw_cs2;
    wk[190] = a295;
    const double a296 = smallsat_mw_sn2;
    wk[191] = a296;
    const double a297 = p[38]*p[34] - p[37]*p[35];
    wk[192] = a297;
    const double a298 = a295*p[36] - a296*a297;
    wk[193] = a298;
    const double a299 = a298*p[40];
    wk[194] = a299;
    const double a300 = a299*a21;
    wk[195] = a300;
    pd[135] = a300;
    const double a301 = p[39]*p[35] - p[38]*p[36];
    wk[196] = a301;
    const double a302 = a295*p[34] - a301*a296;
    wk[197] = a302;
    const double a303 = a302*p[40];
    wk[198] = a303;
    const double a304 = a303;
    wk[199] = a304;
    const double a305 = a304*a21;
    wk[200] = a305;
    pd[116] = a305;
    const double a306 = p[37]*p[36] - p[39]*p[34];
    wk[201] = a306;
    const double a307 = a295*p[35] - a296*a306;
    wk[202] = a307;
    const double a308 = a307*p[40];
    wk[203] = a308;
    const double a309 = a308;
    wk[204] = a309;
    const double a310 = a309*a21;
    wk[205] = a310;
    pd[126] = a310;
    const double a311 = (a41*p[48] + a40*p[47]) + a39*p[46];
    wk[206] = a311;
    const double a312 = a311*a48;
    const double a313 = p[55]*(p[56]*p[56]);
    wk[207] = a313;
    const double a314 = 0.56882574370991079*a313;
    const double a315 = -(a312 + a314);
    const double a316 = a315*a39 - a49*a161;
    pd[148] = a316;
    const double a317 = a315*a40 - a50*a161;
    pd[149] = a317;
    const double a318 = a315*a41 - a51*a161;
    pd[150] = a318;
    const double a319 = a43*a315;
    pd[168] = a319;
    const double a320 = a249*p[55];
    pd[34] = (a43*a316 + a39*(a319 + a320*p[49])) + p[52]*(a250*p[52] - a162);
    const double a321 = a45*a315;
    pd[169] = a321;
    const double a322 = a47*a315;
    pd[170] = a322;
    const double a323 = a321 + a320*p[50];
    const double a324 = a250*p[53] - a164;
    pd[44] = (a43*a317 + a323*a39) + a324*p[52];
    pd[65] = (a45*a317 + a323*a40) + a324*p[53];
    const double a325 = a322 + a320*p[51];
    const double a326 = a250*p[54] - a168;
    pd[55] = (a43*a318 + a325*a39) + a326*p[52];
    pd[75] = (a45*a318 + a325*a40) + a326*p[53];
    pd[85] = (a47*a318 + a325*a41) + a326*p[54];
    const double a327 = a312 + a314;
    const double a328 = a327*p[52] - a161*a25;
    wk[208] = a328;
    const double a329 = a328*a8;
    wk[209] = a329;
    pd[117] = a329;
    const double a330 = a327*p[53] - a161*a26;
    wk[210] = a330;
    const double a331 = a330*a8;
    wk[211] = a331;
    pd[127] = a331;
    const double a332 = a327*p[54] - a161*a27;
    wk[212] = a332;
    const double a333 = a332*a8;
    wk[213] = a333;
    pd[136] = a333;
    const double a334 = a311*a54;
    const double a335 = 0.090766786886386966*a313;
    const double a336 = -(a334 + a335);
    const double a337 = a336*a39 - a55*a161;
    pd[176] = a337;
    const double a338 = a336*a40 - a56*a161;
    pd[177] = a338;
    const double a339 = a336*a41 - a57*a161;
    pd[178] = a339;
    const double a340 = a43*a336;
    pd[186] = a340;
    const double a341 = a251*p[55];
    pd[35] = (a43*a337 + a39*(a340 + a341*p[49])) + p[52]*(a252*p[52] - a172);
    const double a342 = a45*a336;
    pd[187] = a342;
    const double a343 = a47*a336;
    pd[188] = a343;
    const double a344 = a342 + a341*p[50];
    const double a345 = a252*p[53] - a176;
    pd[45] = (a43*a338 + a344*a39) + a345*p[52];
    pd[66] = (a45*a338 + a344*a40) + a345*p[53];
    const double a346 = a343 + a341*p[51];
    const double a347 = a252*p[54] - a180;
    pd[56] = (a43*a339 + a346*a39) + a347*p[52];
    pd[76] = (a45*a339 + a346*a40) + a347*p[53];
    pd[86] = (a47*a339 + a346*a41) + a347*p[54];
    const double a348 = a334 + a335;
    const double a349 = a348*p[52] - a161*a31;
    wk[214] = a349;
    const double a350 = a349*a7;
    wk[215] = a350;
    pd[118] = a350;
    const double a351 = a348*p[53] - a161*a32;
    wk[216] = a351;
    const double a352 = a351*a7;
    wk[217] = a352;
    pd[128] = a352;
    const double a353 = a348*p[54] - a161*a33;
    wk[218] = a353;
    const double a354 = a353*a7;
    wk[219] = a354;
    pd[137] = a354;
    const double a355 = (a75*p[60] + a74*p[59]) + a73*p[58];
    const double a356 = a355*a82;
    const double a357 = p[67]*(p[68]*p[68]);
    const double a358 = 0.56882574370991079*a357;
    const double a359 = -(a356 + a358);
    const double a360 = a359*a73 - a83*a186;
    pd[194] = a360;
    const double a361 = a359*a74 - a84*a186;
    pd[195] = a361;
    const double a362 = a359*a75 - a85*a186;
    pd[196] = a362;
    const double a363 = a77*a359;
    pd[214] = a363;
    const double a364 = a254*p[67];
    pd[37] = (a77*a360 + a73*(a363 + a364*p[61])) + p[64]*(a255*p[64] - a187);
    const double a365 = a79*a359;
    pd[215] = a365;
    const double a366 = a81*a359;
    pd[216] = a366;
    const double a367 = a365 + a364*p[62];
    const double a368 = a255*p[65] - a189;
    pd[47] = (a77*a361 + a367*a73) + a368*p[64];
    pd[68] = (a79*a361 + a367*a74) + a368*p[65];
    const double a369 = a366 + a364*p[63];
    const double a370 = a255*p[66] - a193;
    pd[58] = (a77*a362 + a369*a73) + a370*p[64];
    pd[78] = (a79*a362 + a369*a74) + a370*p[65];
    pd[88] = (a81*a362 + a369*a75) + a370*p[66];
    const double a371 = a356 + a358;
    const double a372 = a371*p[64] - a186*a59;
    wk[220] = a372;
    const double a373 = a372*a14;
    wk[221] = a373;
    pd[119] = a373;
    const double a374 = a371*p[65] - a186*a60;
    wk[222] = a374;
    const double a375 = a374*a14;
    wk[223] = a375;
    pd[129] = a375;
    const double a376 = a371*p[66] - a186*a61;
    wk[224] = a376;
    const double a377 = a376*a14;
    wk[225] = a377;
    pd[138] = a377;
    const double a378 = a88*a355;
    const double a379 = 0.090766786886386966*a357;
    const double a380 = -(a378 + a379);
    const double a381 = a380*a73 - a89*a186;
    pd[222] = a381;
    const double a382 = a380*a74 - a90*a186;
    pd[223] = a382;
    const double a383 = a380*a75 - a91*a186;
    pd[224] = a383;
    const double a384 = a77*a380;
    pd[232] = a384;
    const double a385 = a256*p[67];
    pd[38] = (a77*a381 + a73*(a384 + a385*p[61])) + p[64]*(a257*p[64] - a197);
    const double a386 = a79*a380;
    pd[233] = a386;
    const double a387 = a81*a380;
    pd[234] = a387;
    const double a388 = a386 + a385*p[62];
    const double a389 = a257*p[65] - a201;
    pd[48] = (a77*a382 + a388*a73) + a389*p[64];
    pd[69] = (a79*a382 + a388*a74) + a389*p[65];
    const double a390 = a387 + a385*p[63];
    const double a391 = a257*p[66] - a205;
    pd[59] = (a77*a383 + a390*a73) + a391*p[64];
    pd[79] = (a79*a383 + a390*a74) + a391*p[65];
    pd[89] = (a81*a383 + a390*a75) + a391*p[66];
    const double a392 = a378 + a379;
    const double a393 = a392*p[64] - a65*a186;
    wk[226] = a393;
    const double a394 = a393*a13;
    wk[227] = a394;
    pd[120] = a394;
    const double a395 = a392*p[65] - a66*a186;
    wk[228] = a395;
    const double a396 = a395*a13;
    wk[229] = a396;
    pd[130] = a396;
    const double a397 = a392*p[66] - a67*a186;
    wk[230] = a397;
    const double a398 = a397*a13;
    wk[231] = a398;
    pd[139] = a398;
    const double a399 = (a109*p[72] + a108*p[71]) + a107*p[70];
    const double a400 = a399*a116;
    const double a401 = p[79]*(p[80]*p[80]);
    const double a402 = 0.56882574370991079*a401;
    const double a403 = -(a400 + a402);
    const double a404 = a107*a403 - a211*a117;
    pd[240] = a404;
    const double a405 = a108*a403 - a211*a118;
    pd[241] = a405;
    const double a406 = a109*a403 - a211*a119;
    pd[242] = a406;
    const double a407 = a111*a403;
    pd[260] = a407;
    const double a408 = a259*p[79];
    pd[40] = (a107*(a407 + a408*p[73]) + a111*a404) + p[76]*(a260*p[76] - a212);
    const double a409 = a113*a403;
    pd[261] = a409;
    const double a410 = a115*a403;
    pd[262] = a410;
    const double a411 = a409 + a408*p[74];
    const double a412 = a260*p[77] - a214;
    pd[50] = (a107*a411 + a111*a405) + a412*p[76];
    pd[71] = (a108*a411 + a113*a405) + a412*p[77];
    const double a413 = a410 + a408*p[75];
    const double a414 = a260*p[78] - a218;
    pd[61] = (a107*a413 + a111*a406) + a414*p[76];
    pd[81] = (a108*a413 + a113*a406) + a414*p[77];
    pd[91] = (a109*a413 + a115*a406) + a414*p[78];
    const double a415 = a400 + a402;
    const double a416 = a415*p[76] - a211*a93;
    wk[232] = a416;
    const double a417 = a416*a20;
    wk[233] = a417;
    pd[121] = a417;
    const double a418 = a415*p[77] - a211*a94;
    wk[234] = a418;
    const double a419 = a418*a20;
    wk[235] = a419;
    pd[131] = a419;
    const double a420 = a415*p[78] - a211*a95;
    wk[236] = a420;
    const double a421 = a420*a20;
    wk[237] = a421;
    pd[140] = a421;
    const double a422 = a399*a122;
    const double a423 = 0.090766786886386966*a401;
    const double a424 = -(a422 + a423);
    const double a425 = a107*a424 - a211*a123;
    pd[268] = a425;
    const double a426 = a108*a424 - a211*a124;
    pd[269] = a426;
    const double a427 = a109*a424 - a211*a125;
    pd[270] = a427;
    const double a428 = a111*a424;
    pd[278] = a428;
    const double a429 = a261*p[79];
    pd[41] = (a107*(a428 + a429*p[73]) + a111*a425) + p[76]*(a262*p[76] - a222);
    const double a430 = a113*a424;
    pd[279] = a430;
    const double a431 = a115*a424;
    pd[280] = a431;
    const double a432 = a430 + a429*p[74];
    const double a433 = a262*p[77] - a228;
    pd[51] = (a107*a432 + a111*a426) + a433*p[76];
    pd[72] = (a108*a432 + a113*a426) + a433*p[77];
    const double a434 = a431 + a429*p[75];
    const double a435 = a262*p[78] - a237;
    pd[62] = (a107*a434 + a111*a427) + a435*p[76];
    pd[82] = (a108*a434 + a113*a427) + a435*p[77];
    pd[92] = (a109*a434 + a115*a427) + a435*p[78];
    const double a436 = a422 + a423;
    const double a437 = a436*p[76] - a211*a99;
    wk[238] = a437;
    const double a438 = a19*a437;
    wk[239] = a438;
    pd[122] = a438;
    const double a439 = a436*p[77] - a211*a100;
    wk[240] = a439;
    const double a440 = a19*a439;
    wk[241] = a440;
    pd[132] = a440;
    const double a441 = a436*p[78] - a211*a101;
    wk[242] = a441;
    const double a442 = a441*a19;
    wk[243] = a442;
    pd[141] = a442;
    const double a443 = a211*a144;
    const double a444 = a112*a443;
    wk[244] = a444;
    const double a445 = a149*a258;
    wk[245] = a445;
    const double a446 = a444 - a445;
    const double a447 = a16*a399;
    const double a448 = 0.5*a401;
    const double a449 = a447 + a448;
    const double a450 = a449*p[77] - a443*p[74];
    const double a451 = a10*a355;
    wk[246] = a451;
    const double a452 = 0.5*a357;
    wk[247] = a452;
    const double a453 = a451 + a452;
    const double a454 = a133*a186;
    const double a455 = a453*p[65] - a454*p[62];
    const double a456 = a4*a311;
    wk[248] = a456;
    const double a457 = 0.5*a313;
    wk[249] = a457;
    const double a458 = a456 + a457;
    const double a459 = a126*a161;
    const double a460 = a458*p[53] - a459*p[50];
    const double a461 = a459*a44;
    wk[250] = a461;
    const double a462 = a248*a4*p[53];
    wk[251] = a462;
    const double a463 = a461 - a462;
    const double a464 = -(a456 + a457);
    const double a465 = a126*a248;
    const double a466 = a45*a464 + a465*p[50];
    const double a467 = -(a447 + a448);
    const double a468 = a144*a258;
    const double a469 = a113*a467 + a468*p[74];
    const double a470 = -(a451 + a452);
    const double a471 = a133*a253;
    wk[252] = a471;
    const double a472 = a79*a470 + a471*p[62];
    const double a473 = a253*a142;
    wk[253] = a473;
    const double a474 = a454*a78 - a473;
    pd[18] = (((p[3] + a107*a446) + (a111*a450 + a77*a455)) + ((a43*a460 + a463*a39) + (a466*p[52] + a469*p[76]))) + (a472*p[64] + a474*a73) - (((a440*a223 + a159*a331) + (a173*a352 + a184*a375)) + (a198*a396 + a209*a419));
    pd[22] = (((a108*a446 + a45*a460) + (a79*a455 + a113*a450)) + ((a463*a40 + a466*p[53]) + (a469*p[77] + a472*p[65]))) + a474*a74 - (((a440*a229 + a165*a331) + (a177*a352 + a190*a375)) + (a202*a396 + a215*a419));
    pd[28] = (((a109*a446 + a47*a460) + (a81*a455 + a115*a450)) + ((a463*a41 + a466*p[54]) + (a469*p[78] + a472*p[66]))) + a474*a75 - (((p[1] + a440*a238) + (a169*a331 + a181*a352)) + ((a194*a375 + a206*a396) + a219*a419));
    const double a475 = a114*a443;
    wk[254] = a475;
    const double a476 = a16*a258;
    const double a477 = a476*p[78];
    wk[255] = a477;
    const double a478 = a475 - a477;
    const double a479 = a449*p[78] - a443*p[75];
    const double a480 = a453*p[66] - a454*p[63];
    const double a481 = a458*p[54] - a459*p[51];
    const double a482 = a81*a470 + a471*p[63];
    const double a483 = a253*a10*p[66];
    wk[256] = a483;
    const double a484 = a454*a80 - a483;
    const double a485 = a115*a467 + a468*p[75];
    const double a486 = a47*a464 + a465*p[51];
    const double a487 = a459*a46;
    wk[257] = a487;
    const double a488 = a155*a248;
    wk[258] = a488;
    const double a489 = a487 - a488;
    pd[19] = (((a107*a478 + a111*a479) + (a77*a480 + a43*a481)) + ((a482*p[64] + a484*a73) + (a485*p[76] + a486*p[52]))) + a489*a39 - (((p[2] + a442*a223) + (a159*a333 + a173*a354)) + ((a184*a377 + a198*a398) + a209*a421));
    pd[24] = (((p[1] + a108*a478) + (a45*a481 + a79*a480)) + ((a113*a479 + a482*p[65]) + (a484*a74 + a485*p[77]))) + (a486*p[53] + a489*a40) - (((a442*a229 + a165*a333) + (a177*a354 + a190*a377)) + (a202*a398 + a215*a421));
    pd[30] = (((a109*a478 + a47*a481) + (a81*a480 + a115*a479)) + ((a482*p[66] + a484*a75) + (a485*p[78] + a486*p[54]))) + a489*a41 - (((a442*a238 + a169*a333) + (a181*a354 + a194*a377)) + (a206*a398 + a219*a421));
    const double a490 = a110*a443;
    wk[259] = a490;
    const double a491 = a476*p[76];
    wk[260] = a491;
    const double a492 = a490 - a491;
    const double a493 = a449*p[76] - a443*p[73];
    const double a494 = a453*p[64] - a454*p[61];
    const double a495 = a458*p[52] - a459*p[49];
    const double a496 = a43*a464 + a465*p[49];
    const double a497 = a77*a470 + a471*p[61];
    const double a498 = a111*a467 + a468*p[73];
    const double a499 = a459*a42;
    wk[261] = a499;
    const double a500 = a131*a248;
    wk[262] = a500;
    const double a501 = a499 - a500;
    const double a502 = a138*a253;
    wk[263] = a502;
    const double a503 = a454*a76 - a502;
    const double a504 = (((a107*a492 + a111*a493) + (a77*a494 + a43*a495)) + ((a496*p[52] + a497*p[64]) + (a498*p[76] + a501*a39))) + a503*a73 - (((a438*a223 + a159*a329) + (a173*a350 + a184*a373)) + (a198*a394 + a209*a417));
    wk[264] = a504;
    pd[52] = a504;
    const double a505 = a504*a226;
    wk[265] = a505;
    pd[21] = (((a108*a492 + a45*a495) + (a493*a113 + a496*p[53])) + ((a79*a494 + a497*p[65]) + (a498*p[77] + a501*a40))) + a503*a74 - (((p[3] + a438*a229) + (a232*a505 + a165*a329)) + ((a177*a350 + a190*a373) + (a202*a394 + a215*a417)));
    pd[26] = (((p[2] + a109*a492) + (a493*a115 + a47*a495)) + ((a496*p[54] + a81*a494) + (a497*p[66] + a498*p[78]))) + (a501*a41 + a503*a75) - (((a438*a238 + a242*a505) + (a169*a329 + a181*a350)) + ((a194*a373 + a206*a394) + a219*a417));
    pd[123] = a505;
    const double a506 = a16*(a211*a211);
    const double a507 = a16*(a258*a258);
    wk[266] = a507;
    const double a508 = a506 + a507;
    wk[267] = a508;
    const double a509 = -(a447*a258 + a448*a258);
    wk[268] = a509;
    const double a510 = -(a211*a447 + a211*a448);
    wk[269] = a510;
    const double a511 = (a16*(a399*a399) + 1.0*a399*a401) + 0.33333333333333331*a120*p[79];
    wk[270] = a511;
    const double a512 = a506 + a511;
    wk[271] = a512;
    const double a513 = a10*(a186*a186);
    wk[272] = a513;
    const double a514 = (a10*(a355*a355) + 1.0*a355*a357) + 0.33333333333333331*a86*p[67];
    wk[273] = a514;
    const double a515 = a513 + a514;
    wk[274] = a515;
    const double a516 = -(a253*a451 + a253*a452);
    wk[275] = a516;
    return 0;
}

/* part 3 of 3 of smallsat_mw_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int smallsat_mw_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a4 = wk[1];
    const double a10 = wk[5];
    const double a39 = wk[21];
    const double a40 = wk[22];
    const double a41 = wk[23];
    const double a43 = wk[25];
    const double a45 = wk[27];
    const double a47 = wk[29];
    const double a52 = wk[34];
    const double a73 = wk[45];
    const double a74 = wk[46];
    const double a75 = wk[47];
    const double a76 = wk[48];
    const double a77 = wk[49];
    const double a78 = wk[50];
    const double a79 = wk[51];
    const double a80 = wk[52];
    const double a81 = wk[53];
    const double a107 = wk[69];
    const double a108 = wk[70];
    const double a109 = wk[71];
    const double a111 = wk[73];
    const double a113 = wk[75];
    const double a115 = wk[77];
    const double a161 = wk[108];
    const double a186 = wk[123];
    const double a211 = wk[138];
    const double a248 = wk[155];
    const double a253 = wk[156];
    const double a258 = wk[157];
    const double a263 = wk[158];
    const double a264 = wk[159];
    const double a265 = wk[160];
    const double a266 = wk[161];
    const double a267 = wk[162];
    const double a268 = wk[163];
    const double a269 = wk[164];
    const double a270 = wk[165];
    const double a271 = wk[166];
    const double a272 = wk[167];
    const double a273 = wk[168];
    const double a274 = wk[169];
    const double a275 = wk[170];
    const double a276 = wk[171];
    const double a277 = wk[172];
    const double a278 = wk[173];
    const double a279 = wk[174];
    const double a280 = wk[175];
    const double a281 = wk[176];
    const double a282 = wk[177];
    const double a283 = wk[178];
    const double a284 = wk[179];
    const double a285 = wk[180];
    const double a286 = wk[181];
    const double a287 = wk[182];
    const double a288 = wk[183];
    const double a289 = wk[184];
    const double a290 = wk[185];
    const double a291 = wk[186];
    const double a292 = wk[187];
    const double a293 = wk[188];
    const double a294 = wk[189];
    const double a295 = wk[190];
    const double a296 = wk[191];
    const double a297 = wk[192];
    const double a298 = wk[193];
    const double a299 = wk[194];
    const double a300 = wk[195];
    const double a301 = wk[196];
    const double a302 = wk[197];
    const double a303 = wk[198];
    const double a304 = wk[199];
    const double a305 = wk[200];
    const double a306 = wk[201];
    const double a307 = wk[202];
    const double a308 = wk[203];
    const double a309 = wk[204];
    const double a310 = wk[205];
    const double a311 = wk[206];
    const double a313 = wk[207];
    const double a328 = wk[208];
    const double a329 = wk[209];
    const double a330 = wk[210];
    const double a331 = wk[211];
    const double a332 = wk[212];
    const double a333 = wk[213];
    const double a349 = wk[214];
    const double a350 = wk[215];
    const double a351 = wk[216];
    const double a352 = wk[217];
    const double a353 = wk[218];
    const double a354 = wk[219];
    const double a372 = wk[220];
    const double a373 = wk[221];
    const double a374 = wk[222];
    const double a375 = wk[223];
    const double a376 = wk[224];
    const double a377 = wk[225];
    const double a393 = wk[226];
    const double a394 = wk[227];
    const double a395 = wk[228];
    const double a396 = wk[229];
    const double a397 = wk[230];
    const double a398 = wk[231];
    const double a416 = wk[232];
    const double a417 = wk[233];
    const double a418 = wk[234];
    const double a419 = wk[235];
    const double a420 = wk[236];
    const double a421 = wk[237];
    const double a437 = wk[238];
    const double a438 = wk[239];
    const double a439 = wk[240];
    const double a440 = wk[241];
    const double a441 = wk[242];
    const double a442 = wk[243];
    const double a444 = wk[244];
    const double a445 = wk[245];
    const double a451 = wk[246];
    const double a452 = wk[247];
    const double a456 = wk[248];
    const double a457 = wk[249];
    const double a461 = wk[250];
    const double a462 = wk[251];
    const double a471 = wk[252];
    const double a473 = wk[253];
    const double a475 = wk[254];
    const double a477 = wk[255];
    const double a483 = wk[256];
    const double a487 = wk[257];
    const double a488 = wk[258];
    const double a490 = wk[259];
    const double a491 = wk[260];
    const double a499 = wk[261];
    const double a500 = wk[262];
    const double a502 = wk[263];
    const double a504 = wk[264];
    const double a505 = wk[265];
    const double a507 = wk[266];
    const double a508 = wk[267];
    const double a509 = wk[268];
    const double a510 = wk[269];
    const double a511 = wk[270];
    const double a512 = wk[271];
    const double a513 = wk[272];
    const double a514 = wk[273];
    const double a515 = wk[274];
    const double a516 = wk[275];
    const double a517 = a4*(a161*a161);
    const double a518 = (a4*(a311*a311) + 1.0*a311*a313) + 0.33333333333333331*a52*p[55];
    const double a519 = a517 + a518;
    const double a520 = -(a248*a456 + a248*a457);
    const double a521 = a301*a295 + a296*p[34];
    const double a522 = (a521*a521);
    const double a523 = (a302*a302);
    const double a524 = (a286*a286);
    const double a525 = (a270*a270);
    const double a526 = a269*a263 + a264*p[10];
    const double a527 = (a526*a526);
    const double a528 = (p[25]*p[25]);
    const double a529 = (p[37]*p[37]);
    const double a530 = (p[13]*p[13]);
    const double a531 = a285*a279 + a280*p[22];
    const double a532 = (a531*a531);
    const double a533 = a4*(a248*a248);
    const double a534 = a533 + a517;
    const double a535 = -(a456*a161 + a457*a161);
    const double a536 = a10*(a253*a253);
    const double a537 = a536 + a513;
    const double a538 = -(a451*a186 + a452*a186);
    const double a539 = a533 + a518;
    const double a540 = a536 + a514;
    const double a541 = a471*a186;
    const double a542 = a511 + a507;
    pd[32] = ((((p[4] + a107*((a107*a508 + a111*a509) + a510*p[76])) + (a111*(a107*a509 + a111*a512 - a211*a491) + a77*(a77*a515 + a516*a73 - a502*a186))) + ((a43*(a43*a519 + a520*a39 - a500*a161) + a522*p[44]) + (a522*p[41] + a523*p[42]))) + (((a523*p[40] + a524*p[30]) + (a524*p[28] + a525*p[18])) + ((a525*p[16] + a527*p[20]) + (a527*p[17] + a528*p[31])))) + ((((a528*p[29] + a529*p[43]) + (a529*p[41] + a530*p[19])) + ((a530*p[17] + a532*p[32]) + (a532*p[29] + a39*((a43*a520 + a534*a39) + a535*p[52])))) + ((a73*((a77*a516 + a537*a73) + a538*p[64]) + p[52]*(a535*a39 + a539*p[52] - a248*a499)) + (p[64]*(a538*a73 + a540*p[64] - a541*a76) + p[76]*(a107*a510 + a542*p[76] - a258*a490)))) - ((((a272*a273 + a438*a437) + (a504*a505 + a289*a288)) + ((a304*a305 + a328*a329) + (a349*a350 + a372*a373))) + (a393*a394 + a416*a417));
    const double a543 = a291*p[30];
    const double a544 = (a108*a508 + a113*a509) + a510*p[77];
    const double a545 = a108*a509 + a113*a512 - a211*a445;
    const double a546 = a79*a515 + a516*a74 - a473*a186;
    const double a547 = a45*a519 + a520*a40 - a462*a161;
    const double a548 = a296*p[35] + a295*a306;
    const double a549 = a521*a548;
    const double a550 = p[37]*p[38];
    const double a551 = (a79*a516 + a537*a74) + a538*p[65];
    const double a552 = a108*a510 + a542*p[77] - a258*a444;
    const double a553 = (a45*a520 + a534*a40) + a535*p[53];
    const double a554 = p[25]*p[26];
    const double a555 = a538*a74 + a540*p[65] - a541*a78;
    const double a556 = a270*p[18];
    const double a557 = a264*p[11] + a263*a274;
    const double a558 = a526*a557;
    const double a559 = a280*p[23] + a279*a290;
    const double a560 = a531*a559;
    const double a561 = p[17]*p[13];
    const double a562 = a535*a40 + a539*p[53] - a248*a461;
    pd[42] = ((((p[5] + a286*a292) + (a286*a543 + a107*a544)) + ((a111*a545 + a77*a546) + (a43*a547 + a303*a307))) + (((a549*p[44] + a549*p[41]) + (a550*p[43] + a550*p[41])) + ((a551*a73 + a552*p[76]) + (a553*a39 + a554*p[31])))) + ((((a554*p[29] + a555*p[64]) + (a556*a275 + a558*p[20])) + ((a558*p[17] + a560*p[32]) + (a560*p[29] + a561*p[14]))) + ((a562*p[52] + a271*a275) + (a302*a307*p[42] + p[19]*p[13]*p[14]))) - ((((a272*a278 + a440*a437) + (a294*a288 + a304*a310)) + ((a328*a331 + a349*a352) + (a372*a375 + a393*a396))) + a416*a419);
    const double a563 = (a559*a559);
    const double a564 = (a275*a275);
    const double a565 = (a548*a548);
    const double a566 = (a291*a291);
    const double a567 = (p[26]*p[26]);
    const double a568 = (a307*a307);
    const double a569 = (p[38]*p[38]);
    const double a570 = (a557*a557);
    const double a571 = (p[14]*p[14]);
    pd[63] = ((((p[7] + a108*a544) + (a45*a547 + a79*a546)) + ((a113*a545 + a551*a74) + (a552*p[77] + a553*a40))) + (((a555*p[65] + a562*p[53]) + (a563*p[32] + a563*p[29])) + ((a564*p[18] + a564*p[16]) + (a565*p[44] + a565*p[41])))) + ((((a566*p[30] + a566*p[28]) + (a567*p[31] + a567*p[29])) + ((a568*p[42] + a568*p[40]) + (a569*p[43] + a569*p[41]))) + ((a570*p[20] + a570*p[17]) + (a571*p[19] + a571*p[17]))) - ((((a293*a294 + a440*a439) + (a309*a310 + a277*a278)) + ((a330*a331 + a351*a352) + (a374*a375 + a395*a396))) + a418*a419);
    const double a572 = (a109*a508 + a115*a509) + a510*p[78];
    const double a573 = a109*a509 + a115*a512 - a211*a477;
    const double a574 = a81*a515 + a516*a75 - a483*a186;
    const double a575 = a47*a519 + a520*a41 - a488*a161;
    const double a576 = a298*p[42];
    const double a577 = (a81*a516 + a537*a75) + a538*p[66];
    const double a578 = (a47*a520 + a534*a41) + a535*p[54];
    const double a579 = p[37]*p[39];
    const double a580 = p[19]*p[15];
    const double a581 = a535*a41 + a539*p[54] - a248*a487;
    const double a582 = p[29]*p[27];
    const double a583 = a538*a75 + a540*p[66] - a541*a80;
    const double a584 = a280*p[24] + a279*a281;
    const double a585 = a531*a584;
    const double a586 = p[31]*p[27];
    const double a587 = a296*p[36] + a295*a297;
    const double a588 = a521*a587;
    const double a589 = a109*a510 + a542*p[78] - a258*a475;
    const double a590 = a264*p[12] + a263*a265;
    const double a591 = a526*a590;
    pd[53] = ((((p[6] + a107*a572) + (a287*a282 + a111*a573)) + ((a77*a574 + a43*a575) + (a302*a576 + a303*a298))) + (((a556*a266 + a561*p[15]) + (a271*a266 + a577*a73)) + ((a578*a39 + a579*p[43]) + (a579*p[41] + a580*p[13])))) + ((((a581*p[52] + a582*p[25]) + (a583*p[64] + a585*p[32])) + ((a585*p[29] + a586*p[25]) + (a588*p[44] + a588*p[41]))) + ((a589*p[76] + a591*p[20]) + (a591*p[17] + a286*a282*p[30]))) - ((((a272*a268 + a442*a437) + (a284*a288 + a304*a300)) + ((a328*a333 + a349*a354) + (a372*a377 + a393*a398))) + a416*a421);
    const double a592 = p[38]*p[39];
    const double a593 = a557*a590;
    const double a594 = a548*a587;
    const double a595 = a559*a584;
    pd[73] = ((((p[8] + a108*a572) + (a45*a575 + a292*a282)) + ((a282*a543 + a79*a574) + (a113*a573 + a307*a576))) + (((a308*a298 + a577*a74) + (a578*a40 + a580*p[14])) + ((a581*p[53] + a582*p[26]) + (a583*p[65] + a586*p[26])))) + ((((a589*p[77] + a592*p[43]) + (a592*p[41] + a593*p[20])) + ((a593*p[17] + a594*p[44]) + (a594*p[41] + a595*p[32]))) + ((a595*p[29] + a276*a266) + (a275*a266*p[18] + p[17]*p[14]*p[15]))) - ((((a293*a284 + a442*a439) + (a309*a300 + a277*a268)) + ((a330*a333 + a351*a354) + (a374*a377 + a395*a398))) + a418*a421);
    const double a596 = (a298*a298);
    const double a597 = (a584*a584);
    const double a598 = (a282*a282);
    const double a599 = (a587*a587);
    const double a600 = (a266*a266);
    const double a601 = (p[39]*p[39]);
    const double a602 = (p[27]*p[27]);
    const double a603 = (a590*a590);
    const double a604 = (p[15]*p[15]);
    pd[83] = ((((p[9] + a109*a572) + (a47*a575 + a81*a574)) + ((a115*a573 + a577*a75) + (a578*a41 + a581*p[54]))) + (((a583*p[66] + a589*p[78]) + (a596*p[42] + a596*p[40])) + ((a597*p[32] + a597*p[29]) + (a598*p[30] + a598*p[28])))) + ((((a599*p[44] + a599*p[41]) + (a600*p[18] + a600*p[16])) + ((a601*p[43] + a601*p[41]) + (a602*p[31] + a602*p[29]))) + ((a603*p[20] + a603*p[17]) + (a604*p[19] + a604*p[17]))) - ((((a441*a442 + a283*a284) + (a299*a300 + a267*a268)) + ((a332*a333 + a353*a354) + (a376*a377 + a397*a398))) + a420*a421);
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int smallsat_mw_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[276];
    if (smallsat_mw_prepare_0_(p, pd, wk)) return 2;
    if (smallsat_mw_prepare_1_(p, pd, wk)) return 2;
    if (smallsat_mw_prepare_2_(p, pd, wk)) return 2;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 12 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int smallsat_mw_check_pd_(const double *restrict pd, int from, int to)
{
    if (!smallsat_mw_finite_(pd + from, to - from)) return 1;
    if (!(pd[288] > 0.0) ||
        !(pd[287] > 0.0) ||
        !(pd[286] > 0.0) ||
        !(pd[147] > 0.0) ||
        !(pd[146] > 0.0) ||
        !(pd[145] > 0.0) ||
        !(pd[144] > 0.0) ||
        !(pd[143] > 0.0) ||
        !(pd[142] > 0.0) ||
        !(pd[20] > 0.0) ||
        !(pd[25] > 0.0) ||
        !(pd[31] > 0.0))
        return smallsat_mw_finite_(pd, SMALLSAT_MW_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (chk 1) an element of
 * xdot[0], xdot[1], xdot[2], xdot[3], xdot[4], xdot[5], xdot[6], xdot[7], xdot[8], xdot[9], xdot[10], xdot[11], xdot[12], xdot[13], xdot[14], xdot[15], xdot[16], xdot[17], xdot[18], xdot[19], xdot[20], xdot[21], xdot[22] is non-finite (these outputs' inputs together are
 * every input the body reads: a non-finite input makes one non-finite or fails a pivot),
 * 3 (chk 2, u and pd known finite) xdot[21], xdot[22] is non-finite (their inputs
 * hold every entry of x);
 * xdot is written only on 0, and then, if vb is not NULL, the velocities
 * the body computes, vb[smallsat_mw_rhs_vbar_slot[j]] */
static int smallsat_mw_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk, double *restrict vb)
{
    const double t0 = (x[15]*x[15]) + (x[16]*x[16]);
    const double t1 = (x[17]*x[17]) + (x[18]*x[18]);
    const double t2 = (x[19]*x[19]) + (x[20]*x[20]);
    const double t3 = ((pd[0]*x[15] + pd[1]*x[16]) + (pd[2]*x[17] + pd[3]*x[18])) + (pd[4]*x[19] + pd[5]*x[20]);
    const double t4 = pd[21] - t3;
    const double t5 = pd[25]*t4;
    const double t6 = ((pd[10]*x[19] + pd[11]*x[20]) + (pd[6]*x[15] + pd[7]*x[16])) + (pd[8]*x[17] + pd[9]*x[18]);
    const double t7 = pd[26] - (t6 + pd[27]*t5);
    const double t8 = pd[31]*t7;
    const double t9 = (((pd[32] + pd[33]*t0) + (pd[34]*x[15] + pd[35]*x[16])) + ((pd[36]*t1 + pd[37]*x[17]) + (pd[38]*x[18] + pd[39]*t2))) + (pd[40]*x[19] + pd[41]*x[20]) - (t5*t4 + t7*t8);
    const double t10 = pd[18] + t3;
    const double t11 = pd[20]*t10;
    const double t12 = pd[22] - pd[23]*t11;
    const double t13 = pd[25]*t12;
    const double t14 = ((pd[12]*x[15] + pd[13]*x[16]) + (pd[14]*x[17] + pd[15]*x[18])) + (pd[16]*x[19] + pd[17]*x[20]);
    const double t15 = pd[28] - ((t14 + pd[27]*t13) + pd[29]*t11);
    const double t16 = pd[31]*t15;
    const double t17 = (((pd[42] + pd[43]*t0) + (pd[44]*x[15] + pd[45]*x[16])) + ((pd[46]*t1 + pd[47]*x[17]) + (pd[48]*x[18] + pd[49]*t2))) + (pd[50]*x[19] + pd[51]*x[20]) - ((pd[52]*t11 + t13*t4) + t7*t16);
    const double t18 = 1.0/t9;
    const double t19 = t17*t18;
    const double t20 = (((pd[63] + pd[64]*t0) + (pd[65]*x[15] + pd[66]*x[16])) + ((pd[67]*t1 + pd[68]*x[17]) + (pd[69]*x[18] + pd[70]*t2))) + (pd[71]*x[19] + pd[72]*x[20]) - ((t13*t12 + t15*t16) + (t17*t19 + t10*t11));
    const double t21 = pd[19] + t6;
    const double t22 = pd[20]*t21;
    const double t23 = pd[24] + t14 - pd[23]*t22;
    const double t24 = pd[25]*t23;
    const double t25 = pd[30] - (pd[27]*t24 + pd[29]*t22);
    const double t26 = pd[31]*t25;
    const double t27 = (((pd[53] + pd[54]*t0) + (pd[55]*x[15] + pd[56]*x[16])) + ((pd[57]*t1 + pd[58]*x[17]) + (pd[59]*x[18] + pd[60]*t2))) + (pd[61]*x[19] + pd[62]*x[20]) - ((pd[52]*t22 + t24*t4) + t7*t26);
    const double t28 = t27*t18;
    const double t29 = (((pd[73] + pd[74]*t0) + (pd[75]*x[15] + pd[76]*x[16])) + ((pd[77]*t1 + pd[78]*x[17]) + (pd[79]*x[18] + pd[80]*t2))) + (pd[81]*x[19] + pd[82]*x[20]) - ((t24*t12 + t15*t26) + (t17*t28 + t10*t22));
    const double t30 = 1.0/t20;
    const double t31 = t29*t30;
    const double t32 = (((pd[83] + pd[84]*t0) + (pd[85]*x[15] + pd[86]*x[16])) + ((pd[87]*t1 + pd[88]*x[17]) + (pd[89]*x[18] + pd[90]*t2))) + (pd[91]*x[19] + pd[92]*x[20]) - (((t24*t23 + t25*t26) + (t27*t28 + t29*t31)) + t21*t22);
    const double t33 = 1.0/t32;
    const double t34 = x[3] - (((pd[93]*x[9] + pd[94]*x[10]) + (pd[95]*x[11] + pd[96]*x[12])) + (pd[97]*x[13] + pd[98]*x[14]));
    const double t35 = x[4] - (((pd[100]*x[10] + pd[101]*x[11]) + (pd[102]*x[12] + pd[103]*x[13])) + ((pd[104]*x[14] + pd[105]*t34) + pd[99]*x[9]));
    const double t36 = x[5] - (((pd[106]*x[9] + pd[107]*x[10]) + (pd[108]*x[11] + pd[109]*x[12])) + ((pd[110]*x[13] + pd[111]*x[14]) + (pd[112]*t34 + pd[113]*t35)));
    const double t37 = x[0] - ((((pd[114]*x[6] + pd[115]*x[7]) + (pd[116]*x[8] + pd[117]*x[9])) + ((pd[118]*x[10] + pd[119]*x[11]) + (pd[120]*x[12] + pd[121]*x[13]))) + ((pd[122]*x[14] + pd[123]*t34) + (t5*t35 + t8*t36)));
    const double t38 = x[1] - ((((pd[124]*x[6] + pd[125]*x[7]) + (pd[126]*x[8] + pd[127]*x[9])) + ((pd[128]*x[10] + pd[129]*x[11]) + (pd[130]*x[12] + pd[131]*x[13]))) + (((pd[132]*x[14] + t13*t35) + (t16*t36 + t19*t37)) + t34*t11));
    const double t39 = x[2] - ((((pd[133]*x[6] + pd[134]*x[7]) + (pd[135]*x[8] + pd[136]*x[9])) + ((pd[137]*x[10] + pd[138]*x[11]) + (pd[139]*x[12] + pd[140]*x[13]))) + (((pd[141]*x[14] + t24*t35) + (t26*t36 + t28*t37)) + (t31*t38 + t34*t22)));
    const double t40 = t33*t39;
    const double t41 = t30*t38 - t31*t40;
    const double t42 = t18*t37 - (t19*t41 + t28*t40);
    const double t43 = pd[31]*t36 - ((t8*t42 + t16*t41) + t26*t40);
    const double t44 = pd[25]*t35 - ((pd[113]*t43 + t5*t42) + (t13*t41 + t24*t40));
    const double o0 = (u[0] + x[1]*t40) + x[4]*t43 - (x[2]*t41 + x[5]*t44);
    const double t45 = pd[20]*t34 - (((pd[105]*t44 + pd[112]*t43) + (pd[123]*t42 + t11*t41)) + t22*t40);
    const double o1 = (u[1] + x[2]*t42) + x[5]*t45 - (x[0]*t40 + x[3]*t43);
    const double o2 = (u[2] + x[0]*t41) + x[3]*t44 - (x[1]*t42 + x[4]*t45);
    const double o3 = u[3] + t40*x[4] - t41*x[5];
    const double o4 = u[4] + t42*x[5] - t40*x[3];
    const double o5 = u[5] + t41*x[3] - t42*x[4];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t46 = (pd[156]*t42 + pd[157]*t41) + pd[158]*t40;
    const double t47 = pd[155] + pd[154]*x[15];
    const double t48 = (pd[165]*t42 + pd[166]*t41) + pd[167]*t40;
    const double t49 = (pd[151]*t42 + pd[152]*t41) + pd[153]*t40;
    const double t50 = t48*((pd[156]*t45 + pd[157]*t44) + pd[158]*t43) - t46*((pd[165]*t45 + pd[166]*t44) + pd[167]*t43);
    const double o9 = (1.0/2.0)*((t46*(t46*t47 - (((pd[159]*t45 + pd[160]*t44) + (pd[161]*t43 + pd[162]*t42)) + (pd[163]*t41 + pd[164]*t40))) + t48*(((pd[168]*t42 + pd[169]*t41) + (pd[170]*t40 + pd[171]*t45)) + ((pd[172]*t44 + pd[173]*t43) + t48*t47))) + t49*((pd[148]*t42 + pd[149]*t41) + pd[150]*t40)) + pd[175]*t50 - pd[174]*x[15];
    const double t51 = pd[179] + pd[154]*x[16];
    const double o10 = (1.0/2.0)*((t46*(t46*t51 - (((pd[180]*t45 + pd[181]*t44) + (pd[182]*t43 + pd[183]*t42)) + (pd[184]*t41 + pd[185]*t40))) + t48*(((pd[186]*t42 + pd[187]*t41) + (pd[188]*t40 + pd[189]*t45)) + ((pd[190]*t44 + pd[191]*t43) + t48*t51))) + t49*((pd[176]*t42 + pd[177]*t41) + pd[178]*t40)) + pd[193]*t50 - pd[192]*x[16];
    const double t52 = (pd[211]*t42 + pd[212]*t41) + pd[213]*t40;
    const double t53 = pd[201] + pd[200]*x[17];
    const double t54 = (pd[197]*t42 + pd[198]*t41) + pd[199]*t40;
    const double t55 = (pd[202]*t42 + pd[203]*t41) + pd[204]*t40;
    const double t56 = t52*((pd[202]*t45 + pd[203]*t44) + pd[204]*t43) - t55*((pd[211]*t45 + pd[212]*t44) + pd[213]*t43);
    const double o11 = (1.0/2.0)*((t52*(((pd[214]*t42 + pd[215]*t41) + (pd[216]*t40 + pd[217]*t45)) + ((pd[218]*t44 + pd[219]*t43) + t52*t53)) + t54*((pd[194]*t42 + pd[195]*t41) + pd[196]*t40)) + t55*(t53*t55 - (((pd[205]*t45 + pd[206]*t44) + (pd[207]*t43 + pd[208]*t42)) + (pd[209]*t41 + pd[210]*t40)))) + pd[221]*t56 - pd[220]*x[17];
    const double t57 = pd[225] + pd[200]*x[18];
    const double o12 = (1.0/2.0)*((t52*(((pd[232]*t42 + pd[233]*t41) + (pd[234]*t40 + pd[235]*t45)) + ((pd[236]*t44 + pd[237]*t43) + t52*t57)) + t54*((pd[222]*t42 + pd[223]*t41) + pd[224]*t40)) + t55*(t57*t55 - (((pd[226]*t45 + pd[227]*t44) + (pd[228]*t43 + pd[229]*t42)) + (pd[230]*t41 + pd[231]*t40)))) + pd[239]*t56 - pd[238]*x[18];
    const double t58 = (pd[248]*t42 + pd[249]*t41) + pd[250]*t40;
    const double t59 = pd[247] + pd[246]*x[19];
    const double t60 = (pd[257]*t42 + pd[258]*t41) + pd[259]*t40;
    const double t61 = (pd[243]*t42 + pd[244]*t41) + pd[245]*t40;
    const double t62 = t60*((pd[248]*t45 + pd[249]*t44) + pd[250]*t43) - t58*((pd[257]*t45 + pd[258]*t44) + pd[259]*t43);
    const double o13 = (1.0/2.0)*((t58*(t58*t59 - (((pd[251]*t45 + pd[252]*t44) + (pd[253]*t43 + pd[254]*t42)) + (pd[255]*t41 + pd[256]*t40))) + t60*(((pd[260]*t42 + pd[261]*t41) + (pd[262]*t40 + pd[263]*t45)) + ((pd[264]*t44 + pd[265]*t43) + t60*t59))) + t61*((pd[240]*t42 + pd[241]*t41) + pd[242]*t40)) + pd[267]*t62 - pd[266]*x[19];
    const double t63 = pd[271] + pd[246]*x[20];
    const double o14 = (1.0/2.0)*((t58*(t58*t63 - (((pd[272]*t45 + pd[273]*t44) + (pd[274]*t43 + pd[275]*t42)) + (pd[276]*t41 + pd[277]*t40))) + t60*(((pd[278]*t42 + pd[279]*t41) + (pd[280]*t40 + pd[281]*t45)) + ((pd[282]*t44 + pd[283]*t43) + t60*t63))) + t61*((pd[268]*t42 + pd[269]*t41) + pd[270]*t40)) + pd[285]*t62 - pd[284]*x[20];
    const double t64 = pd[147]*x[9] - (((pd[106]*t43 + pd[117]*t42) + (pd[127]*t41 + pd[136]*t40)) + (pd[93]*t45 + pd[99]*t44));
    const double o15 = t64;
    const double t65 = pd[146]*x[10] - (((pd[100]*t44 + pd[107]*t43) + (pd[118]*t42 + pd[128]*t41)) + (pd[137]*t40 + pd[94]*t45));
    const double o16 = t65;
    const double t66 = pd[145]*x[11] - (((pd[101]*t44 + pd[108]*t43) + (pd[119]*t42 + pd[129]*t41)) + (pd[138]*t40 + pd[95]*t45));
    const double o17 = t66;
    const double t67 = pd[144]*x[12] - (((pd[102]*t44 + pd[109]*t43) + (pd[120]*t42 + pd[130]*t41)) + (pd[139]*t40 + pd[96]*t45));
    const double o18 = t67;
    const double t68 = pd[143]*x[13] - (((pd[103]*t44 + pd[110]*t43) + (pd[121]*t42 + pd[131]*t41)) + (pd[140]*t40 + pd[97]*t45));
    const double o19 = t68;
    const double t69 = pd[142]*x[14] - (((pd[104]*t44 + pd[111]*t43) + (pd[122]*t42 + pd[132]*t41)) + (pd[141]*t40 + pd[98]*t45));
    const double o20 = t69;
    const double o21 = (1.0/2.0)*(-((t42*x[22] + t41*x[23]) + t40*x[24]));
    const double o22 = (1.0/2.0)*(t42*x[21] + t40*x[23] - t41*x[24]);
    const double o23 = (1.0/2.0)*(t42*x[24] + t41*x[21] - t40*x[22]);
    const double o24 = (1.0/2.0)*(t41*x[22] + t40*x[21] - t42*x[23]);
    if (!((t9 > 0.0) & (t9 < HUGE_VAL) & (t20 > 0.0) & (t20 < HUGE_VAL) & (t32 > 0.0) & (t32 < HUGE_VAL))) return 2;
    if (chk == 1) { const double osum = (((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + (o14 + o15)))) + (((o16 + o17) + (o18 + o19)) + ((o20 + o21) + o22))); if (!(osum - osum == 0.0)) return 3; }
    if (chk == 2) { const double osum = (o21 + o22); if (!(osum - osum == 0.0)) return 3; }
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
    if (vb) {
        vb[0] = t42;
        vb[1] = t41;
        vb[2] = t40;
        vb[3] = t45;
        vb[4] = t44;
        vb[5] = t43;
        vb[9] = t64;
        vb[10] = t65;
        vb[11] = t66;
        vb[12] = t67;
        vb[13] = t68;
        vb[14] = t69;
    }
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as smallsat_mw_rhs_core_ */
static int smallsat_mw_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    const double t0 = (x[15]*x[15]) + (x[16]*x[16]);
    const double t1 = (x[17]*x[17]) + (x[18]*x[18]);
    const double t2 = (x[19]*x[19]) + (x[20]*x[20]);
    const double t3 = ((pd[0]*x[15] + pd[1]*x[16]) + (pd[2]*x[17] + pd[3]*x[18])) + (pd[4]*x[19] + pd[5]*x[20]);
    const double t4 = pd[21] - t3;
    const double t5 = pd[25]*t4;
    const double t6 = ((pd[10]*x[19] + pd[11]*x[20]) + (pd[6]*x[15] + pd[7]*x[16])) + (pd[8]*x[17] + pd[9]*x[18]);
    const double t7 = pd[26] - (t6 + pd[27]*t5);
    const double t8 = pd[31]*t7;
    const double t9 = (((pd[32] + pd[33]*t0) + (pd[34]*x[15] + pd[35]*x[16])) + ((pd[36]*t1 + pd[37]*x[17]) + (pd[38]*x[18] + pd[39]*t2))) + (pd[40]*x[19] + pd[41]*x[20]) - (t5*t4 + t7*t8);
    const double t10 = pd[18] + t3;
    const double t11 = pd[20]*t10;
    const double t12 = pd[22] - pd[23]*t11;
    const double t13 = pd[25]*t12;
    const double t14 = ((pd[12]*x[15] + pd[13]*x[16]) + (pd[14]*x[17] + pd[15]*x[18])) + (pd[16]*x[19] + pd[17]*x[20]);
    const double t15 = pd[28] - ((t14 + pd[27]*t13) + pd[29]*t11);
    const double t16 = pd[31]*t15;
    const double t17 = (((pd[42] + pd[43]*t0) + (pd[44]*x[15] + pd[45]*x[16])) + ((pd[46]*t1 + pd[47]*x[17]) + (pd[48]*x[18] + pd[49]*t2))) + (pd[50]*x[19] + pd[51]*x[20]) - ((pd[52]*t11 + t13*t4) + t7*t16);
    const double t18 = 1.0/t9;
    const double t19 = t17*t18;
    const double t20 = (((pd[63] + pd[64]*t0) + (pd[65]*x[15] + pd[66]*x[16])) + ((pd[67]*t1 + pd[68]*x[17]) + (pd[69]*x[18] + pd[70]*t2))) + (pd[71]*x[19] + pd[72]*x[20]) - ((t13*t12 + t15*t16) + (t17*t19 + t10*t11));
    const double t21 = pd[19] + t6;
    const double t22 = pd[20]*t21;
    const double t23 = pd[24] + t14 - pd[23]*t22;
    const double t24 = pd[25]*t23;
    const double t25 = pd[30] - (pd[27]*t24 + pd[29]*t22);
    const double t26 = pd[31]*t25;
    const double t27 = (((pd[53] + pd[54]*t0) + (pd[55]*x[15] + pd[56]*x[16])) + ((pd[57]*t1 + pd[58]*x[17]) + (pd[59]*x[18] + pd[60]*t2))) + (pd[61]*x[19] + pd[62]*x[20]) - ((pd[52]*t22 + t24*t4) + t7*t26);
    const double t28 = t27*t18;
    const double t29 = (((pd[73] + pd[74]*t0) + (pd[75]*x[15] + pd[76]*x[16])) + ((pd[77]*t1 + pd[78]*x[17]) + (pd[79]*x[18] + pd[80]*t2))) + (pd[81]*x[19] + pd[82]*x[20]) - ((t24*t12 + t15*t26) + (t17*t28 + t10*t22));
    const double t30 = 1.0/t20;
    const double t31 = t29*t30;
    const double t32 = (((pd[83] + pd[84]*t0) + (pd[85]*x[15] + pd[86]*x[16])) + ((pd[87]*t1 + pd[88]*x[17]) + (pd[89]*x[18] + pd[90]*t2))) + (pd[91]*x[19] + pd[92]*x[20]) - (((t24*t23 + t25*t26) + (t27*t28 + t29*t31)) + t21*t22);
    const double t33 = x[3] - (((pd[93]*x[9] + pd[94]*x[10]) + (pd[95]*x[11] + pd[96]*x[12])) + (pd[97]*x[13] + pd[98]*x[14]));
    const double t34 = x[4] - (((pd[100]*x[10] + pd[101]*x[11]) + (pd[102]*x[12] + pd[103]*x[13])) + ((pd[104]*x[14] + pd[105]*t33) + pd[99]*x[9]));
    const double t35 = x[5] - (((pd[106]*x[9] + pd[107]*x[10]) + (pd[108]*x[11] + pd[109]*x[12])) + ((pd[110]*x[13] + pd[111]*x[14]) + (pd[112]*t33 + pd[113]*t34)));
    const double t36 = x[0] - ((((pd[114]*x[6] + pd[115]*x[7]) + (pd[116]*x[8] + pd[117]*x[9])) + ((pd[118]*x[10] + pd[119]*x[11]) + (pd[120]*x[12] + pd[121]*x[13]))) + ((pd[122]*x[14] + pd[123]*t33) + (t5*t34 + t8*t35)));
    const double t37 = x[1] - ((((pd[124]*x[6] + pd[125]*x[7]) + (pd[126]*x[8] + pd[127]*x[9])) + ((pd[128]*x[10] + pd[129]*x[11]) + (pd[130]*x[12] + pd[131]*x[13]))) + (((pd[132]*x[14] + t13*t34) + (t16*t35 + t19*t36)) + t33*t11));
    const double t38 = 1.0/t32;
    const double t39 = x[2] - ((((pd[133]*x[6] + pd[134]*x[7]) + (pd[135]*x[8] + pd[136]*x[9])) + ((pd[137]*x[10] + pd[138]*x[11]) + (pd[139]*x[12] + pd[140]*x[13]))) + (((pd[141]*x[14] + t24*t34) + (t26*t35 + t28*t36)) + (t31*t37 + t33*t22)));
    const double t40 = t38*t39;
    const double t41 = t30*t37 - t31*t40;
    const double t42 = t18*t36 - (t19*t41 + t28*t40);
    const double o0 = t42;
    const double o1 = t41;
    const double o2 = t40;
    const double t43 = pd[31]*t35 - ((t8*t42 + t16*t41) + t26*t40);
    const double t44 = pd[25]*t34 - ((pd[113]*t43 + t5*t42) + (t13*t41 + t24*t40));
    const double t45 = pd[20]*t33 - (((pd[105]*t44 + pd[112]*t43) + (pd[123]*t42 + t11*t41)) + t22*t40);
    const double o3 = t45;
    const double o4 = t44;
    const double o5 = t43;
    const double t46 = pd[288]*x[6] - ((pd[114]*t42 + pd[124]*t41) + pd[133]*t40);
    const double o6 = t46;
    const double t47 = pd[287]*x[7] - ((pd[115]*t42 + pd[125]*t41) + pd[134]*t40);
    const double o7 = t47;
    const double t48 = pd[286]*x[8] - ((pd[116]*t42 + pd[126]*t41) + pd[135]*t40);
    const double o8 = t48;
    const double t49 = pd[147]*x[9] - (((pd[106]*t43 + pd[117]*t42) + (pd[127]*t41 + pd[136]*t40)) + (pd[93]*t45 + pd[99]*t44));
    const double o9 = t49;
    const double t50 = pd[146]*x[10] - (((pd[100]*t44 + pd[107]*t43) + (pd[118]*t42 + pd[128]*t41)) + (pd[137]*t40 + pd[94]*t45));
    const double o10 = t50;
    const double t51 = pd[145]*x[11] - (((pd[101]*t44 + pd[108]*t43) + (pd[119]*t42 + pd[129]*t41)) + (pd[138]*t40 + pd[95]*t45));
    const double o11 = t51;
    const double t52 = pd[144]*x[12] - (((pd[102]*t44 + pd[109]*t43) + (pd[120]*t42 + pd[130]*t41)) + (pd[139]*t40 + pd[96]*t45));
    const double o12 = t52;
    const double t53 = pd[143]*x[13] - (((pd[103]*t44 + pd[110]*t43) + (pd[121]*t42 + pd[131]*t41)) + (pd[140]*t40 + pd[97]*t45));
    const double o13 = t53;
    const double t54 = pd[142]*x[14] - (((pd[104]*t44 + pd[111]*t43) + (pd[122]*t42 + pd[132]*t41)) + (pd[141]*t40 + pd[98]*t45));
    const double o14 = t54;
    if (!((t9 > 0.0) & (t9 < HUGE_VAL) & (t20 > 0.0) & (t20 < HUGE_VAL) & (t32 > 0.0) & (t32 < HUGE_VAL))) return 2;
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

/* xdot from (x, u, p) directly, for smallsat_mw_rhs: the same equations, normal form and
 * factorization as smallsat_mw_rhs_core_, but nothing hoisted into pd (when the parameter-only
 * work is redone on every call this is the cheaper form).  0 ok, 2 a pivot <= 0 or non-finite */
static int smallsat_mw_rhs_direct_(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot)
{
    const double t0 = p[16];
    const double t1 = p[28];
    const double t2 = p[40];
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
    const double t15 = 1.0/p[68];
    const double t16 = t15*p[67];
    const double t17 = p[65]*p[63] - p[66]*p[62];
    const double t18 = 1.0/p[80];
    const double t19 = t18*p[79];
    const double t20 = p[77]*p[75] - p[78]*p[74];
    const double t21 = 1.0/p[56];
    const double t22 = t21*p[55];
    const double t23 = p[53]*p[51] - p[54]*p[50];
    const double t24 = 1.0/t14;
    const double t25 = t20*p[79];
    const double t26 = 0.43393589511071928*t25;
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
    const double t37 = t17*t36;
    const double t38 = 1.0/t9;
    const double t39 = t37*t38;
    const double t40 = 0.43393589511071928*p[67];
    const double t41 = t17*t40;
    const double t42 = 1.0/t10;
    const double t43 = t41*t42;
    const double t44 = 0.78299175603962579*t25;
    const double t45 = 1.0/t13;
    const double t46 = t44*t45;
    const double t47 = p[0] + 1.0*((((t16*(t17*t17) + t16*(p[61]*p[61])) + (t19*(t20*t20) + t19*(p[73]*p[73]))) + ((t22*(t23*t23) + t22*(p[49]*p[49])) + (t3*(p[52]*p[52]) + t7*(p[64]*p[64])))) + t11*(p[76]*p[76])) - (((t27*t26 + t29*t31) + (t33*t35 + t37*t39)) + (t41*t43 + t44*t46));
    const double t48 = p[66]*p[61] - p[64]*p[63];
    const double t49 = p[78]*p[73] - p[76]*p[75];
    const double t50 = p[54]*p[49] - p[52]*p[51];
    const double t51 = 0.43393589511071928*p[79];
    const double t52 = t49*t51;
    const double t53 = t24*t52;
    const double t54 = t20*t18;
    const double t55 = t54*p[79];
    const double t56 = t23*t21;
    const double t57 = t50*p[55];
    const double t58 = t18*p[74];
    const double t59 = t58*p[79];
    const double t60 = t21*p[49];
    const double t61 = t60*p[55];
    const double t62 = t7*p[64];
    const double t63 = t48*t15;
    const double t64 = t28*t50;
    const double t65 = t64*t30;
    const double t66 = t50*t32;
    const double t67 = t66*t34;
    const double t68 = t36*t48;
    const double t69 = t68*t38;
    const double t70 = t48*t40;
    const double t71 = t70*t42;
    const double t72 = 0.78299175603962579*p[79];
    const double t73 = t49*t72;
    const double t74 = t73*t45;
    const double t75 = 1.0*((((t55*t49 + t56*t57) + (t59*p[73] + t61*p[50])) + ((t62*p[65] + t16*p[61]*p[62]) + (t63*t17*p[67] + t3*p[52]*p[53]))) + t11*p[76]*p[77]) - (((t53*t26 + t29*t65) + (t33*t67 + t37*t69)) + (t41*t71 + t44*t74));
    const double t76 = 1.0/t47;
    const double t77 = t75*t76;
    const double t78 = p[0] + 1.0*((((t16*(t48*t48) + t16*(p[62]*p[62])) + (t19*(t49*t49) + t19*(p[74]*p[74]))) + ((t22*(t50*t50) + t22*(p[50]*p[50])) + (t3*(p[53]*p[53]) + t7*(p[65]*p[65])))) + t11*(p[77]*p[77])) - (((t53*t52 + t75*t77) + (t64*t65 + t66*t67)) + ((t68*t69 + t70*t71) + t73*t74));
    const double t79 = p[64]*p[62] - p[65]*p[61];
    const double t80 = p[76]*p[74] - p[77]*p[73];
    const double t81 = p[52]*p[50] - p[53]*p[49];
    const double t82 = t80*t51;
    const double t83 = t24*t82;
    const double t84 = t17*t15;
    const double t85 = t79*p[67];
    const double t86 = t16*p[63];
    const double t87 = t11*p[78];
    const double t88 = t3*p[54];
    const double t89 = t81*t21;
    const double t90 = t18*p[73];
    const double t91 = t28*t81;
    const double t92 = t91*t30;
    const double t93 = t81*t32;
    const double t94 = t93*t34;
    const double t95 = t36*t79;
    const double t96 = t95*t38;
    const double t97 = t79*t40;
    const double t98 = t97*t42;
    const double t99 = t72*t80;
    const double t100 = t99*t45;
    const double t101 = 1.0*((((t55*t80 + t61*p[51]) + (t62*p[66] + t84*t85)) + ((t86*p[61] + t87*p[76]) + (t88*p[52] + t89*t23*p[55]))) + t90*p[75]*p[79]) - (((t83*t26 + t29*t92) + (t33*t94 + t37*t96)) + (t41*t98 + t44*t100));
    const double t102 = t101*t76;
    const double t103 = t21*p[51];
    const double t104 = 1.0*((((t63*t85 + t57*t89) + (t59*p[75] + t86*p[62])) + ((t87*p[77] + t88*p[53]) + (t19*t49*t80 + t103*p[50]*p[55]))) + t7*p[65]*p[66]) - (((t83*t52 + t75*t102) + (t64*t92 + t66*t94)) + ((t68*t96 + t70*t98) + t73*t100));
    const double t105 = 1.0/t78;
    const double t106 = t104*t105;
    const double t107 = p[0] + 1.0*((((t16*(t79*t79) + t16*(p[63]*p[63])) + (t19*(t80*t80) + t19*(p[75]*p[75]))) + ((t22*(t81*t81) + t22*(p[51]*p[51])) + (t3*(p[54]*p[54]) + t7*(p[66]*p[66])))) + t11*(p[78]*p[78])) - (((t83*t82 + t101*t102) + (t104*t106 + t91*t92)) + ((t93*t94 + t95*t96) + (t97*t98 + t99*t100)));
    const double t108 = (p[80]*p[80]*p[80]);
    const double t109 = 0.33333333333333331*t108*p[79];
    const double t110 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double t111 = t11*(t110*t110);
    const double t112 = t18*p[75];
    const double t113 = (t112*p[72] + t58*p[71]) + t90*p[70];
    const double t114 = p[79]*(p[80]*p[80]);
    const double t115 = t11*(t113*t113) + t113*t114;
    const double t116 = t109 + 1.0*(t111 + t115);
    const double t117 = 0.090766786886386966*t114;
    const double t118 = t12*t113;
    const double t119 = t80*t18;
    const double t120 = t49*t18;
    const double t121 = (t54*p[70] + t119*p[72]) + t120*p[71];
    const double t122 = 0.5*t114;
    const double t123 = 0.43393589511071928*t11;
    const double t124 = t123*x[20];
    const double t125 = 0.78299175603962579*t11;
    const double t126 = t113*t125;
    const double t127 = 0.56882574370991079*t114;
    const double t128 = -(((t117*x[20] + t118*t121) + (t122*t121 + t124*t113)) + (t126*x[19] + t127*x[19]));
    const double t129 = t125*x[19];
    const double t130 = t121*t12;
    const double t131 = t11*t110;
    const double t132 = 0.43393589511071928*t131;
    const double t133 = -((t129*t110 + t130*t110) + t132*x[20]);
    const double t134 = (p[56]*p[56]*p[56]);
    const double t135 = 0.33333333333333331*t134*p[55];
    const double t136 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t137 = t3*(t136*t136);
    const double t138 = t21*p[47];
    const double t139 = (t103*p[48] + t138*p[50]) + t60*p[46];
    const double t140 = p[55]*(p[56]*p[56]);
    const double t141 = t3*(t139*t139) + t139*t140;
    const double t142 = t135 + 1.0*(t137 + t141);
    const double t143 = 0.5*t140;
    const double t144 = (t56*p[46] + t89*p[48]) + t50*t138;
    const double t145 = t32*p[56];
    const double t146 = t145*x[16];
    const double t147 = t3*x[15];
    const double t148 = 0.78299175603962579*t147;
    const double t149 = t144*t4;
    const double t150 = 0.56882574370991079*t140;
    const double t151 = 0.090766786886386966*t140;
    const double t152 = -(((t143*t144 + t146*t139) + (t148*t139 + t149*t139)) + (t150*x[15] + t151*x[16]));
    const double t153 = t152*t21;
    const double t154 = -((t146*t136 + t148*t136) + t149*t136);
    const double t155 = (p[68]*p[68]*p[68]);
    const double t156 = 0.33333333333333331*t155*p[67];
    const double t157 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t158 = t7*(t157*t157);
    const double t159 = t15*p[63];
    const double t160 = t15*p[62];
    const double t161 = t15*p[61];
    const double t162 = (t159*p[60] + t160*p[59]) + t161*p[58];
    const double t163 = p[67]*(p[68]*p[68]);
    const double t164 = t7*(t162*t162) + t162*t163;
    const double t165 = t156 + 1.0*(t158 + t164);
    const double t166 = t8*t162;
    const double t167 = t79*t15;
    const double t168 = (t63*p[59] + t84*p[58]) + t167*p[60];
    const double t169 = 0.5*t163;
    const double t170 = t7*x[18];
    const double t171 = 0.43393589511071928*t170;
    const double t172 = 0.78299175603962579*t7;
    const double t173 = t172*x[17];
    const double t174 = 0.56882574370991079*t163;
    const double t175 = 0.090766786886386966*t163;
    const double t176 = -(((t166*t168 + t169*t168) + (t171*t162 + t173*t162)) + (t174*x[17] + t175*x[18]));
    const double t177 = t168*t8;
    const double t178 = t7*t157;
    const double t179 = 0.43393589511071928*t178;
    const double t180 = 0.78299175603962579*t178;
    const double t181 = -((t177*t157 + t179*x[18]) + t180*x[17]);
    const double t182 = p[39]*p[35] - p[38]*p[36];
    double smallsat_mw_sn0, smallsat_mw_cs0;
    smallsat_mw_sincos_(p[45], &smallsat_mw_sn0, &smallsat_mw_cs0);
    const double t183 = smallsat_mw_cs0;
    const double t184 = smallsat_mw_sn0;
    const double t185 = t182*t183 + t184*p[34];
    const double t186 = (t185*t185);
    const double t187 = t183*p[34] - t182*t184;
    const double t188 = (t187*t187);
    const double t189 = p[15]*p[11] - p[14]*p[12];
    double smallsat_mw_sn1, smallsat_mw_cs1;
    smallsat_mw_sincos_(p[21], &smallsat_mw_sn1, &smallsat_mw_cs1);
    const double t190 = smallsat_mw_cs1;
    const double t191 = smallsat_mw_sn1;
    const double t192 = t189*t190 + t191*p[10];
    const double t193 = (t192*t192);
    const double t194 = (p[13]*p[13]);
    const double t195 = p[27]*p[23] - p[26]*p[24];
    double smallsat_mw_sn2, smallsat_mw_cs2;
    smallsat_mw_sincos_(p[33], &smallsat_mw_sn2, &smallsat_mw_cs2);
    const double t196 = smallsat_mw_cs2;
    const double t197 = smallsat_mw_sn2;
    const double t198 = t195*t196 + t197*p[22];
    const double t199 = (t198*t198);
    const double t200 = (p[37]*p[37]);
    const double t201 = t190*p[10] - t189*t191;
    const double t202 = (t201*t201);
    const double t203 = (p[25]*p[25]);
    const double t204 = t196*p[22] - t195*t197;
    const double t205 = (t204*t204);
    const double t206 = t144*t3;
    const double t207 = 0.86787179022143857*t206;
    const double t208 = 1.5659835120792516*t206;
    const double t209 = t207*x[16] + t208*x[15];
    const double t210 = (t3*(t144*t144) + t3*(x[15]*x[15])) + t3*(x[16]*x[16]);
    const double t211 = t209 + 1.0*(t137 + t210);
    const double t212 = t4*t139;
    const double t213 = -(t212*t136 + t143*t136);
    const double t214 = t168*t7;
    const double t215 = 0.86787179022143857*t214;
    const double t216 = 1.5659835120792516*t214;
    const double t217 = t215*x[18] + t216*x[17];
    const double t218 = (t7*(t168*t168) + t7*(x[17]*x[17])) + t7*(x[18]*x[18]);
    const double t219 = t217 + 1.0*(t158 + t218);
    const double t220 = -(t166*t157 + t169*t157);
    const double t221 = t128*t18;
    const double t222 = t121*t11;
    const double t223 = 0.86787179022143857*t222;
    const double t224 = 1.5659835120792516*t222;
    const double t225 = t223*x[20] + t224*x[19];
    const double t226 = (t11*(t121*t121) + t11*(x[19]*x[19])) + t11*(x[20]*x[20]);
    const double t227 = t225 + 1.0*(t111 + t226);
    const double t228 = -(t118*t110 + t122*t110);
    const double t229 = t213*t21;
    const double t230 = (t135 + t209) + 1.0*(t141 + t210);
    const double t231 = (t217 + t156) + 1.0*(t218 + t164);
    const double t232 = (t109 + t225) + 1.0*(t115 + t226);
    const double t233 = t201*p[16];
    const double t234 = t233;
    const double t235 = 1.0/t0;
    const double t236 = t234*t235;
    const double t237 = t113*t123;
    const double t238 = t117 + t237;
    const double t239 = t110*t51;
    const double t240 = t238*p[76] - t239*p[73];
    const double t241 = t24*t240;
    const double t242 = t118 + t122;
    const double t243 = 1.0*p[79];
    const double t244 = t243*t110;
    const double t245 = t242*p[76] - t244*p[73];
    const double t246 = t212 + t143;
    const double t247 = 1.0*p[55];
    const double t248 = t247*t136;
    const double t249 = t246*p[52] - t248*p[49];
    const double t250 = t166 + t169;
    const double t251 = 1.0*t157;
    const double t252 = t251*p[67];
    const double t253 = t250*p[64] - t252*p[61];
    const double t254 = -(t212 + t143);
    const double t255 = t21*((t146 + t148) + t149);
    const double t256 = t56*t254 + t255*p[49];
    const double t257 = -(t166 + t169);
    const double t258 = (t171 + t173) + t177;
    const double t259 = t84*t257 + t258*t161;
    const double t260 = -(t118 + t122);
    const double t261 = (t124 + t129) + t130;
    const double t262 = t54*t260 + t261*t90;
    const double t263 = -((t146 + t148) + t149);
    const double t264 = t248*t23 + t263*p[52];
    const double t265 = -((t124 + t129) + t130);
    const double t266 = t265*p[76] + 1.0*t25*t110;
    const double t267 = -((t171 + t173) + t177);
    const double t268 = t252*t17 + t267*p[64];
    const double t269 = 0.78299175603962579*t3*t139;
    const double t270 = t269 + t150;
    const double t271 = t28*t136;
    const double t272 = t270*p[52] - t271*p[49];
    const double t273 = t272*t30;
    const double t274 = t139*t145;
    const double t275 = t274 + t151;
    const double t276 = t136*t32;
    const double t277 = t275*p[52] - t276*p[49];
    const double t278 = t277*t34;
    const double t279 = t162*t172;
    const double t280 = t279 + t174;
    const double t281 = t36*t157;
    const double t282 = t280*p[64] - t281*p[61];
    const double t283 = t282*t38;
    const double t284 = 0.43393589511071928*t7*t162;
    const double t285 = t284 + t175;
    const double t286 = t157*t40;
    const double t287 = t285*p[64] - t286*p[61];
    const double t288 = t287*t42;
    const double t289 = t126 + t127;
    const double t290 = t72*t110;
    const double t291 = t289*p[76] - t290*p[73];
    const double t292 = t291*t45;
    const double t293 = (((t54*t245 + t56*t249) + (t84*t253 + t256*p[52])) + ((t259*p[64] + t262*p[76]) + (t264*t60 + t266*t90))) + t268*t161 - (((t241*t26 + t29*t273) + (t33*t278 + t37*t283)) + (t41*t288 + t44*t292));
    const double t294 = t293*t76;
    const double t295 = t21*p[50];
    const double t296 = t50*t21;
    const double t297 = (((t63*t253 + t245*t120) + (t256*p[53] + t259*p[65])) + ((t262*p[77] + t264*t295) + (t249*t296 + t266*t58))) + t268*t160 - (((p[3] + t241*t52) + (t75*t294 + t64*t273)) + ((t66*t278 + t68*t283) + (t70*t288 + t73*t292)));
    const double t298 = t297*t105;
    const double t299 = 1.0/t1;
    const double t300 = t204*p[28];
    const double t301 = t300;
    const double t302 = t299*t301;
    const double t303 = (((p[2] + t89*t249) + (t245*t119 + t253*t167)) + ((t256*p[54] + t259*p[66]) + (t262*p[78] + t264*t103))) + (t266*t112 + t268*t159) - (((t241*t82 + t101*t294) + (t104*t298 + t91*t273)) + ((t93*t278 + t95*t283) + (t97*t288 + t99*t292)));
    const double t304 = 1.0/t107;
    const double t305 = t303*t304;
    const double t306 = t187*p[40];
    const double t307 = t306;
    const double t308 = 1.0/t2;
    const double t309 = t307*t308;
    const double t310 = ((((p[4] + t54*((t54*t116 + t128*t90) + t133*p[76])) + (t56*((t56*t142 + t153*p[49]) + t154*p[52]) + t84*((t84*t165 + t176*t161) + t181*p[64]))) + ((t186*p[44] + t186*p[41]) + (t188*p[42] + t188*p[40]))) + (((t193*p[20] + t193*p[17]) + (t194*p[19] + t194*p[17])) + ((t199*p[32] + t199*p[29]) + (t200*p[43] + t200*p[41])))) + ((((t202*p[18] + t202*p[16]) + (t203*p[31] + t203*p[29])) + ((t205*p[30] + t205*p[28]) + (t60*((t153*t23 + t211*t60) + t213*p[52]) + t161*((t84*t176 + t219*t161) + t220*p[64])))) + ((t90*((t221*t20 + t227*t90) + t228*p[76]) + p[52]*((t56*t154 + t229*p[49]) + t230*p[52])) + (p[64]*((t84*t181 + t220*t161) + t231*p[64]) + p[76]*((t54*t133 + t228*t90) + t232*p[76])))) - ((((t234*t236 + t241*t240) + (t293*t294 + t297*t298)) + ((t302*t301 + t303*t305) + (t307*t309 + t272*t273))) + ((t277*t278 + t282*t283) + (t287*t288 + t291*t292)));
    const double t311 = (t63*t165 + t176*t160) + t181*p[65];
    const double t312 = (t120*t116 + t128*t58) + t133*p[77];
    const double t313 = (t296*t142 + t153*p[50]) + t154*p[53];
    const double t314 = (t295*t211 + t153*t50) + t213*p[53];
    const double t315 = (t221*t49 + t227*t58) + t228*p[77];
    const double t316 = t133*t18;
    const double t317 = (t228*t58 + t232*p[77]) + t316*t49;
    const double t318 = (t63*t181 + t220*t160) + t231*p[65];
    const double t319 = (t63*t176 + t219*t160) + t220*p[65];
    const double t320 = (t296*t154 + t229*p[50]) + t230*p[53];
    const double t321 = p[37]*p[36] - p[39]*p[34];
    const double t322 = t184*p[35] + t183*t321;
    const double t323 = (t322*t322);
    const double t324 = p[13]*p[12] - p[15]*p[10];
    const double t325 = t191*p[11] + t190*t324;
    const double t326 = (t325*t325);
    const double t327 = (p[26]*p[26]);
    const double t328 = p[25]*p[24] - p[27]*p[22];
    const double t329 = t197*p[23] + t196*t328;
    const double t330 = (t329*t329);
    const double t331 = t190*p[11] - t191*t324;
    const double t332 = (t331*t331);
    const double t333 = t196*p[23] - t197*t328;
    const double t334 = (t333*t333);
    const double t335 = t183*p[35] - t184*t321;
    const double t336 = (t335*t335);
    const double t337 = (p[38]*p[38]);
    const double t338 = (p[14]*p[14]);
    const double t339 = t333*p[28];
    const double t340 = t339;
    const double t341 = t340*t299;
    const double t342 = t110*p[74];
    const double t343 = t238*p[77] - t342*t51;
    const double t344 = t24*t343;
    const double t345 = t242*p[77] - t342*t243;
    const double t346 = t246*p[53] - t248*p[50];
    const double t347 = t250*p[65] - t252*p[62];
    const double t348 = t244*t49 + t265*p[77];
    const double t349 = t348*t18;
    const double t350 = t254*t296 + t255*p[50];
    const double t351 = t63*t257 + t258*t160;
    const double t352 = t260*t120 + t261*t58;
    const double t353 = t248*t50 + t263*p[53];
    const double t354 = t252*t48 + t267*p[65];
    const double t355 = t270*p[53] - t271*p[50];
    const double t356 = t355*t30;
    const double t357 = t275*p[53] - t276*p[50];
    const double t358 = t357*t34;
    const double t359 = t280*p[65] - t281*p[62];
    const double t360 = t359*t38;
    const double t361 = t285*p[65] - t286*p[62];
    const double t362 = t361*t42;
    const double t363 = t289*p[77] - t290*p[74];
    const double t364 = t363*t45;
    const double t365 = (((p[3] + t54*t345) + (t56*t346 + t84*t347)) + ((t349*p[73] + t350*p[52]) + (t351*p[64] + t352*p[76]))) + (t353*t60 + t354*t161) - (((t344*t26 + t29*t356) + (t33*t358 + t37*t360)) + (t41*t362 + t44*t364));
    const double t366 = t365*t76;
    const double t367 = (((t63*t347 + t120*t345) + (t348*t58 + t296*t346)) + ((t350*p[53] + t351*p[65]) + (t352*p[77] + t353*t295))) + t354*t160 - (((t344*t52 + t75*t366) + (t64*t356 + t66*t358)) + ((t68*t360 + t70*t362) + t73*t364));
    const double t368 = t367*t105;
    const double t369 = (((t89*t346 + t167*t347) + (t119*t345 + t349*p[75])) + ((t350*p[54] + t351*p[66]) + (t352*p[78] + t353*t103))) + t354*t159 - ((((p[1] + t344*t82) + (t101*t366 + t104*t368)) + ((t91*t356 + t93*t358) + (t95*t360 + t97*t362))) + t99*t364);
    const double t370 = t369*t304;
    const double t371 = t333*p[30];
    const double t372 = p[37]*p[38];
    const double t373 = t198*t329;
    const double t374 = t185*t322;
    const double t375 = t331*p[18];
    const double t376 = t192*t325;
    const double t377 = p[19]*p[13];
    const double t378 = p[31]*p[26];
    const double t379 = p[17]*p[13];
    const double t380 = t331*p[16];
    const double t381 = t380;
    const double t382 = t381*t235;
    const double t383 = t335*p[40];
    const double t384 = t383;
    const double t385 = t384*t308;
    const double t386 = ((((p[5] + t54*t312) + (t56*t313 + t84*t311)) + ((t204*t371 + t300*t333) + (t306*t335 + t314*t60))) + (((t372*p[43] + t372*p[41]) + (t373*p[32] + t373*p[29])) + ((t315*t90 + t317*p[76]) + (t374*p[44] + t374*p[41])))) + ((((t318*p[64] + t319*t161) + (t375*t201 + t320*p[52])) + ((t376*p[20] + t376*p[17]) + (t377*p[14] + t378*p[25]))) + ((t379*p[14] + t233*t331) + (t187*t335*p[42] + p[29]*p[25]*p[26]))) - ((((t234*t382 + t344*t240) + (t293*t366 + t297*t368)) + ((t303*t370 + t341*t301) + (t307*t385 + t272*t356))) + ((t277*t358 + t282*t360) + (t287*t362 + t291*t364)));
    const double t387 = 1.0/t310;
    const double t388 = t386*t387;
    const double t389 = ((((p[7] + t63*t311) + (t120*t312 + t296*t313)) + ((t295*t314 + t315*t58) + (t317*p[77] + t318*p[65]))) + (((t319*t160 + t320*p[53]) + (t323*p[44] + t323*p[41])) + ((t326*p[20] + t326*p[17]) + (t327*p[31] + t327*p[29])))) + ((((t330*p[32] + t330*p[29]) + (t332*p[18] + t332*p[16])) + ((t334*p[30] + t334*p[28]) + (t336*p[42] + t336*p[40]))) + ((t337*p[43] + t337*p[41]) + (t338*p[19] + t338*p[17]))) - ((((t340*t341 + t344*t343) + (t365*t366 + t367*t368)) + ((t369*t370 + t386*t388) + (t384*t385 + t381*t382))) + (((t355*t356 + t357*t358) + (t359*t360 + t361*t362)) + t363*t364));
    const double t390 = (t89*t142 + t153*p[51]) + t154*p[54];
    const double t391 = (t167*t165 + t176*t159) + t181*p[66];
    const double t392 = (t119*t116 + t133*p[78]) + t221*p[75];
    const double t393 = (t167*t176 + t219*t159) + t220*p[66];
    const double t394 = (t221*t80 + t227*t112) + t228*p[78];
    const double t395 = (t89*t152 + t211*t103) + t213*p[54];
    const double t396 = (t167*t181 + t220*t159) + t231*p[66];
    const double t397 = (t228*t112 + t232*p[78]) + t316*t80;
    const double t398 = (t89*t154 + t229*p[51]) + t230*p[54];
    const double t399 = p[14]*p[10] - p[13]*p[11];
    const double t400 = t191*p[12] + t190*t399;
    const double t401 = (t400*t400);
    const double t402 = p[38]*p[34] - p[37]*p[35];
    const double t403 = t183*p[36] - t184*t402;
    const double t404 = (t403*t403);
    const double t405 = t190*p[12] - t191*t399;
    const double t406 = (t405*t405);
    const double t407 = t184*p[36] + t183*t402;
    const double t408 = (t407*t407);
    const double t409 = p[26]*p[22] - p[25]*p[23];
    const double t410 = t197*p[24] + t196*t409;
    const double t411 = (t410*t410);
    const double t412 = (p[15]*p[15]);
    const double t413 = t196*p[24] - t197*t409;
    const double t414 = (t413*t413);
    const double t415 = (p[39]*p[39]);
    const double t416 = (p[27]*p[27]);
    const double t417 = t238*p[78] - t239*p[75];
    const double t418 = t417*t24;
    const double t419 = t413*p[28];
    const double t420 = t419*t299;
    const double t421 = t242*p[78] - t244*p[75];
    const double t422 = t136*p[51];
    const double t423 = t246*p[54] - t247*t422;
    const double t424 = t250*p[66] - t252*p[63];
    const double t425 = t89*t254 + t255*p[51];
    const double t426 = t260*t119 + t261*t112;
    const double t427 = t85*t251 + t267*p[66];
    const double t428 = t257*t167 + t258*t159;
    const double t429 = t248*t81 + t263*p[54];
    const double t430 = t244*t80 + t265*p[78];
    const double t431 = t430*t18;
    const double t432 = t270*p[54] - t28*t422;
    const double t433 = t432*t30;
    const double t434 = t275*p[54] - t422*t32;
    const double t435 = t434*t34;
    const double t436 = t280*p[66] - t281*p[63];
    const double t437 = t436*t38;
    const double t438 = t285*p[66] - t286*p[63];
    const double t439 = t438*t42;
    const double t440 = t289*p[78] - t290*p[75];
    const double t441 = t440*t45;
    const double t442 = (((t54*t421 + t56*t423) + (t84*t424 + t425*p[52])) + ((t426*p[76] + t427*t161) + (t428*p[64] + t429*t60))) + t431*p[73] - (((p[2] + t418*t26) + (t29*t433 + t33*t435)) + ((t37*t437 + t41*t439) + t44*t441));
    const double t443 = t442*t76;
    const double t444 = (((p[1] + t63*t424) + (t120*t421 + t296*t423)) + ((t425*p[53] + t426*p[77]) + (t427*t160 + t428*p[65]))) + (t429*t295 + t430*t58) - (((t418*t52 + t75*t443) + (t64*t433 + t66*t435)) + ((t68*t437 + t70*t439) + t73*t441));
    const double t445 = t444*t105;
    const double t446 = (((t89*t423 + t167*t424) + (t119*t421 + t425*p[54])) + ((t426*p[78] + t427*t159) + (t428*p[66] + t429*t103))) + t431*p[75] - (((t418*t82 + t101*t443) + (t104*t445 + t91*t433)) + ((t93*t435 + t95*t437) + (t97*t439 + t99*t441)));
    const double t447 = t446*t304;
    const double t448 = t403*p[42];
    const double t449 = t185*t407;
    const double t450 = p[41]*p[39];
    const double t451 = t198*t410;
    const double t452 = p[29]*p[27];
    const double t453 = t192*t400;
    const double t454 = p[43]*p[39];
    const double t455 = t405*p[16];
    const double t456 = t455*t235;
    const double t457 = t403*p[40];
    const double t458 = t457*t308;
    const double t459 = ((((p[6] + t54*t392) + (t56*t390 + t84*t391)) + ((t300*t413 + t187*t448) + (t306*t403 + t377*p[15]))) + (((t379*p[15] + t393*t161) + (t449*p[44] + t449*p[41])) + ((t450*p[37] + t451*p[32]) + (t451*p[29] + t452*p[25])))) + ((((t453*p[20] + t453*p[17]) + (t394*t90 + t395*t60)) + ((t396*p[64] + t397*p[76]) + (t398*p[52] + t454*p[37]))) + ((t233*t405 + t204*t413*p[30]) + (t201*t405*p[18] + p[31]*p[25]*p[27]))) - ((((t234*t456 + t418*t240) + (t293*t443 + t297*t445)) + ((t303*t447 + t420*t301) + (t307*t458 + t272*t433))) + ((t277*t435 + t282*t437) + (t287*t439 + t291*t441)));
    const double t460 = t459*t387;
    const double t461 = t322*t407;
    const double t462 = t325*t400;
    const double t463 = p[14]*p[15];
    const double t464 = t329*t410;
    const double t465 = ((((p[8] + t63*t391) + (t120*t392 + t339*t413)) + ((t296*t390 + t413*t371) + (t295*t395 + t335*t448))) + (((t383*t403 + t375*t405) + (t378*p[27] + t393*t160)) + ((t450*p[38] + t452*p[26]) + (t394*t58 + t396*p[65])))) + ((((t397*p[77] + t398*p[53]) + (t454*p[38] + t461*p[44])) + ((t461*p[41] + t462*p[20]) + (t462*p[17] + t463*p[19]))) + ((t463*p[17] + t464*p[32]) + (t464*p[29] + t380*t405))) - ((((t340*t420 + t418*t343) + (t365*t443 + t367*t445)) + ((t369*t447 + t386*t460) + (t384*t458 + t381*t456))) + (((t355*t433 + t357*t435) + (t359*t437 + t361*t439)) + t363*t441));
    const double t466 = 1.0/t389;
    const double t467 = t465*t466;
    const double t468 = ((((p[9] + t89*t390) + (t167*t391 + t119*t392)) + ((t393*t159 + t394*t112) + (t395*t103 + t396*p[66]))) + (((t397*p[78] + t398*p[54]) + (t401*p[20] + t401*p[17])) + ((t404*p[42] + t404*p[40]) + (t406*p[18] + t406*p[16])))) + ((((t408*p[44] + t408*p[41]) + (t411*p[32] + t411*p[29])) + ((t412*p[19] + t412*p[17]) + (t414*p[30] + t414*p[28]))) + ((t415*p[43] + t415*p[41]) + (t416*p[31] + t416*p[29]))) - ((((t417*t418 + t419*t420) + (t442*t443 + t444*t445)) + ((t446*t447 + t459*t460) + (t465*t467 + t457*t458))) + (((t455*t456 + t432*t433) + (t434*t435 + t436*t437)) + (t438*t439 + t440*t441)));
    const double t469 = 1.0/t468;
    const double t470 = x[3] - (((t27*x[14] + t31*x[9]) + (t35*x[10] + t39*x[11])) + (t43*x[12] + t46*x[13]));
    const double t471 = x[4] - (((t53*x[14] + t77*t470) + (t65*x[9] + t67*x[10])) + ((t69*x[11] + t71*x[12]) + t74*x[13]));
    const double t472 = x[5] - (((t83*x[14] + t102*t470) + (t106*t471 + t92*x[9])) + ((t94*x[10] + t96*x[11]) + (t98*x[12] + t100*x[13])));
    const double t473 = x[0] - ((((t241*x[14] + t294*t470) + (t298*t471 + t302*x[7])) + ((t305*t472 + t309*x[8]) + (t273*x[9] + t278*x[10]))) + ((t236*x[6] + t283*x[11]) + (t288*x[12] + t292*x[13])));
    const double t474 = x[1] - ((((t344*x[14] + t366*t470) + (t368*t471 + t370*t472)) + ((t341*x[7] + t388*t473) + (t385*x[8] + t356*x[9]))) + (((t358*x[10] + t382*x[6]) + (t360*x[11] + t362*x[12])) + t364*x[13]));
    const double t475 = x[2] - ((((t418*x[14] + t443*t470) + (t445*t471 + t447*t472)) + ((t460*t473 + t467*t474) + (t420*x[7] + t458*x[8]))) + (((t433*x[9] + t435*x[10]) + (t437*x[11] + t456*x[6])) + (t439*x[12] + t441*x[13])));
    const double t476 = t469*t475;
    const double t477 = t466*t474 - t467*t476;
    const double t478 = t387*t473 - (t388*t477 + t460*t476);
    const double t479 = t304*t472 - ((t305*t478 + t370*t477) + t447*t476);
    const double t480 = t105*t471 - ((t106*t479 + t298*t478) + (t368*t477 + t445*t476));
    const double o0 = (u[0] + x[1]*t476) + x[4]*t479 - (x[2]*t477 + x[5]*t480);
    const double t481 = t76*t470 - (((t77*t480 + t102*t479) + (t294*t478 + t366*t477)) + t443*t476);
    const double o1 = (u[1] + x[2]*t478) + x[5]*t481 - (x[0]*t476 + x[3]*t479);
    const double o2 = (u[2] + x[0]*t477) + x[3]*t480 - (x[1]*t478 + x[4]*t481);
    const double o3 = u[3] + t476*x[4] - t477*x[5];
    const double o4 = u[4] + t478*x[5] - t476*x[3];
    const double o5 = u[5] + t477*x[3] - t478*x[4];
    const double o6 = u[6];
    const double o7 = u[7];
    const double o8 = u[8];
    const double t482 = (p[52]*t478 + p[53]*t477) + p[54]*t476;
    const double t483 = t3*((t295*t480 + t103*t479) + t60*t481);
    const double t484 = (t56*t478 + t89*t476) + t296*t477;
    const double t485 = t3*t136;
    const double t486 = -(t483 + t484*t485);
    const double t487 = t208 + 2.0*t147;
    const double t488 = (t295*t477 + t103*t476) + t60*t478;
    const double t489 = (p[52]*t481 + p[53]*t480) + p[54]*t479;
    const double t490 = t3*t489;
    const double t491 = -(t269 + t150);
    const double t492 = t488*t490 - t482*t483;
    const double t493 = p[57]/t134;
    const double o9 = (1.0/2.0)*((t482*(0.78299175603962579*t486 + t482*t487) + t488*((0.78299175603962579*t490 + t488*t487) + t484*t491)) + t484*(t488*t491 - 0.78299175603962579*t482*t485)) + 0.39149587801981289*t492 - 12.362363368326191*t493*x[15];
    const double t494 = t207 + 2.0*t3*x[16];
    const double t495 = -(t274 + t151);
    const double o10 = (1.0/2.0)*((t482*(0.43393589511071928*t486 + t482*t494) + t488*((t488*t494 + t489*t145) + t484*t495)) + t484*(t488*t495 - t482*t136*t145)) + 0.21696794755535964*t492 - 485.51881851337106*t493*x[16];
    const double t496 = (p[64]*t478 + p[65]*t477) + p[66]*t476;
    const double t497 = t7*((t159*t479 + t160*t480) + t161*t481);
    const double t498 = (t63*t477 + t84*t478) + t167*t476;
    const double t499 = -(t497 + t178*t498);
    const double t500 = t216 + 2.0*t7*x[17];
    const double t501 = (t159*t476 + t160*t477) + t161*t478;
    const double t502 = (p[64]*t481 + p[65]*t480) + p[66]*t479;
    const double t503 = -(t279 + t174);
    const double t504 = t502*t7;
    const double t505 = t501*t504 - t496*t497;
    const double t506 = p[69]/t155;
    const double o11 = (1.0/2.0)*((t496*(0.78299175603962579*t499 + t496*t500) + t501*((t501*t500 + t502*t172) + t498*t503)) + t498*(t501*t503 - t180*t496)) + 0.39149587801981289*t505 - 12.362363368326191*t506*x[17];
    const double t507 = t215 + 2.0*t170;
    const double t508 = -(t284 + t175);
    const double o12 = (1.0/2.0)*((t496*(0.43393589511071928*t499 + t496*t507) + t501*((0.43393589511071928*t504 + t501*t507) + t498*t508)) + t498*(t501*t508 - t179*t496)) + 0.21696794755535964*t505 - 485.51881851337106*t506*x[18];
    const double t509 = (p[76]*t478 + p[77]*t477) + p[78]*t476;
    const double t510 = t11*((t112*t479 + t58*t480) + t90*t481);
    const double t511 = (t54*t478 + t119*t476) + t120*t477;
    const double t512 = -(t510 + t131*t511);
    const double t513 = 2.0*t11;
    const double t514 = t224 + t513*x[19];
    const double t515 = (t112*t476 + t58*t477) + t90*t478;
    const double t516 = (p[76]*t481 + p[77]*t480) + p[78]*t479;
    const double t517 = -(t126 + t127);
    const double t518 = t515*t516*t11 - t509*t510;
    const double t519 = p[81]/t108;
    const double o13 = (1.0/2.0)*((t509*(0.78299175603962579*t512 + t509*t514) + t515*((t515*t514 + t516*t125) + t517*t511)) + t511*(t515*t517 - t509*t110*t125)) + 0.39149587801981289*t518 - 12.362363368326191*t519*x[19];
    const double t520 = t223 + t513*x[20];
    const double t521 = -(t117 + t237);
    const double o14 = (1.0/2.0)*((t509*(0.43393589511071928*t512 + t509*t520) + t515*((t515*t520 + t516*t123) + t511*t521)) + t511*(t515*t521 - t132*t509)) + 0.21696794755535964*t518 - 485.51881851337106*t519*x[20];
    const double t522 = t30*x[9] - (((t31*t481 + t65*t480) + (t92*t479 + t273*t478)) + (t356*t477 + t433*t476));
    const double o15 = t522;
    const double t523 = t34*x[10] - (((t35*t481 + t67*t480) + (t94*t479 + t278*t478)) + (t358*t477 + t435*t476));
    const double o16 = t523;
    const double t524 = t38*x[11] - (((t39*t481 + t69*t480) + (t96*t479 + t283*t478)) + (t360*t477 + t437*t476));
    const double o17 = t524;
    const double t525 = t42*x[12] - (((t43*t481 + t71*t480) + (t98*t479 + t288*t478)) + (t362*t477 + t439*t476));
    const double o18 = t525;
    const double t526 = t45*x[13] - (((t46*t481 + t74*t480) + (t100*t479 + t292*t478)) + (t364*t477 + t441*t476));
    const double o19 = t526;
    const double t527 = t24*x[14] - (((t27*t481 + t53*t480) + (t83*t479 + t241*t478)) + (t344*t477 + t418*t476));
    const double o20 = t527;
    const double o21 = (1.0/2.0)*(-((t478*x[22] + t477*x[23]) + t476*x[24]));
    const double o22 = (1.0/2.0)*(t478*x[21] + t476*x[23] - t477*x[24]);
    const double o23 = (1.0/2.0)*(t478*x[24] + t477*x[21] - t476*x[22]);
    const double o24 = (1.0/2.0)*(t477*x[22] + t476*x[21] - t478*x[23]);
    if (!((t0 > 0.0) & (t0 < HUGE_VAL) & (t1 > 0.0) & (t1 < HUGE_VAL) & (t2 > 0.0) & (t2 < HUGE_VAL) & (t5 > 0.0) & (t5 < HUGE_VAL) & (t6 > 0.0) & (t6 < HUGE_VAL) & (t9 > 0.0) & (t9 < HUGE_VAL) & (t10 > 0.0) & (t10 < HUGE_VAL) & (t13 > 0.0) & (t13 < HUGE_VAL) & (t14 > 0.0) & (t14 < HUGE_VAL) & (t47 > 0.0) & (t47 < HUGE_VAL) & (t78 > 0.0) & (t78 < HUGE_VAL) & (t107 > 0.0) & (t107 < HUGE_VAL) & (t310 > 0.0) & (t310 < HUGE_VAL) & (t389 > 0.0) & (t389 < HUGE_VAL) & (t468 > 0.0) & (t468 < HUGE_VAL))) return 2;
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
    double smallsat_mw_sn0, smallsat_mw_cs0;
    smallsat_mw_sincos_(p[21], &smallsat_mw_sn0, &smallsat_mw_cs0);
    const double a1 = smallsat_mw_sn0;
    const double a2 = smallsat_mw_cs0;
    const double a3 = a2*p[10] - a0*a1;
    const double a4 = a3*p[16];
    const double a5 = p[13]*p[12] - p[15]*p[10];
    const double a6 = a2*p[11] - a1*a5;
    const double a7 = a6*p[16];
    const double a8 = p[14]*p[10] - p[13]*p[11];
    const double a9 = a2*p[12] - a1*a8;
    const double a10 = p[27]*p[23] - p[26]*p[24];
    double smallsat_mw_sn1, smallsat_mw_cs1;
    smallsat_mw_sincos_(p[33], &smallsat_mw_sn1, &smallsat_mw_cs1);
    const double a11 = smallsat_mw_sn1;
    const double a12 = smallsat_mw_cs1;
    const double a13 = a12*p[22] - a10*a11;
    const double a14 = a13*p[28];
    const double a15 = p[25]*p[24] - p[27]*p[22];
    const double a16 = a12*p[23] - a11*a15;
    const double a17 = p[26]*p[22] - p[25]*p[23];
    const double a18 = a12*p[24] - a11*a17;
    const double a19 = a18*p[28];
    const double a20 = p[39]*p[35] - p[38]*p[36];
    double smallsat_mw_sn2, smallsat_mw_cs2;
    smallsat_mw_sincos_(p[45], &smallsat_mw_sn2, &smallsat_mw_cs2);
    const double a21 = smallsat_mw_sn2;
    const double a22 = smallsat_mw_cs2;
    const double a23 = a22*p[34] - a20*a21;
    const double a24 = a23*p[40];
    const double a25 = p[37]*p[36] - p[39]*p[34];
    const double a26 = a22*p[35] - a21*a25;
    const double a27 = p[38]*p[34] - p[37]*p[35];
    const double a28 = a22*p[36] - a21*a27;
    const double a29 = a28*p[40];
    const double a30 = 1.0*p[55];
    const double a31 = a30*p[56];
    const double a32 = p[53]*p[51] - p[54]*p[50];
    const double a33 = 0.78299175603962579*p[55];
    const double a34 = p[54]*p[49] - p[52]*p[51];
    const double a35 = p[52]*p[50] - p[53]*p[49];
    const double a36 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double a37 = a33*a36;
    const double a38 = 1.0/p[56];
    const double a39 = a38*p[50];
    const double a40 = a38*p[51];
    const double a41 = a38*p[49];
    const double a42 = (a39*p[47] + a40*p[48]) + a41*p[46];
    const double a43 = a33*p[56];
    const double a44 = a42*a43;
    const double a45 = p[55]*(p[56]*p[56]);
    const double a46 = 0.56882574370991079*a45;
    const double a47 = a44 + a46;
    const double a48 = 0.43393589511071928*p[55];
    const double a49 = a36*a48;
    const double a50 = a48*p[56];
    const double a51 = 0.090766786886386966*a45;
    const double a52 = a51 + a42*a50;
    const double a53 = 1.0*p[67];
    const double a54 = a53*p[68];
    const double a55 = p[65]*p[63] - p[66]*p[62];
    const double a56 = 0.78299175603962579*p[67];
    const double a57 = p[66]*p[61] - p[64]*p[63];
    const double a58 = p[64]*p[62] - p[65]*p[61];
    const double a59 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double a60 = a56*a59;
    const double a61 = 1.0/p[68];
    const double a62 = a61*p[60];
    const double a63 = a61*p[62];
    const double a64 = a61*p[61];
    const double a65 = (a62*p[63] + a63*p[59]) + a64*p[58];
    const double a66 = a56*p[68];
    const double a67 = p[67]*(p[68]*p[68]);
    const double a68 = 0.56882574370991079*a67;
    const double a69 = a68 + a65*a66;
    const double a70 = 0.43393589511071928*p[67];
    const double a71 = a59*a70;
    const double a72 = a70*p[68];
    const double a73 = 0.090766786886386966*a67;
    const double a74 = a73 + a65*a72;
    const double a75 = 1.0*p[79];
    const double a76 = a75*p[80];
    const double a77 = p[77]*p[75] - p[78]*p[74];
    const double a78 = 0.78299175603962579*p[79];
    const double a79 = p[78]*p[73] - p[76]*p[75];
    const double a80 = p[76]*p[74] - p[77]*p[73];
    const double a81 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double a82 = a78*a81;
    const double a83 = 1.0/p[80];
    const double a84 = a83*p[75];
    const double a85 = a83*p[74];
    const double a86 = a83*p[73];
    const double a87 = (a84*p[72] + a85*p[71]) + a86*p[70];
    const double a88 = a78*p[80];
    const double a89 = p[79]*(p[80]*p[80]);
    const double a90 = 0.56882574370991079*a89;
    const double a91 = a90 + a87*a88;
    const double a92 = 0.43393589511071928*p[79];
    const double a93 = a81*a92;
    const double a94 = a92*p[80];
    const double a95 = a87*a94;
    const double a96 = 0.090766786886386966*a89;
    const double a97 = a95 + a96;
    const double a98 = a75*a83;
    const double a99 = a53*a61;
    const double a100 = a30*a38;
    const double a101 = a77*a83;
    const double a102 = a55*a61;
    const double a103 = a102*a53;
    const double a104 = a34*a38;
    const double a105 = a30*a32;
    const double a106 = a75*a86;
    const double a107 = a53*a64;
    const double a108 = a76*p[77];
    const double a109 = a54*p[65];
    const double a110 = a30*p[50];
    const double a111 = a31*p[53];
    const double a112 = a75*a80;
    const double a113 = a35*a38;
    const double a114 = a75*a81;
    const double a115 = a76*a87;
    const double a116 = 0.5*a89;
    const double a117 = a115 + a116;
    const double a118 = a117*p[76] - a114*p[73];
    const double a119 = a53*a59;
    const double a120 = a54*a65;
    const double a121 = 0.5*a67;
    const double a122 = a120 + a121;
    const double a123 = a122*p[64] - a119*p[61];
    const double a124 = a30*a36;
    const double a125 = a31*a42;
    const double a126 = 0.5*a45;
    const double a127 = a125 + a126;
    const double a128 = a127*p[52] - a124*p[49];
    const double a129 = a32*a38;
    const double a130 = a94*x[20];
    const double a131 = a88*x[19];
    const double a132 = a80*a83;
    const double a133 = a79*a83;
    const double a134 = (a101*p[70] + a132*p[72]) + a133*p[71];
    const double a135 = a134*a76;
    const double a136 = -((a130 + a131) + a135);
    const double a137 = a114*a77 + a136*p[76];
    const double a138 = a72*x[18];
    const double a139 = a66*x[17];
    const double a140 = a57*a61;
    const double a141 = (a102*p[58] + a140*p[59]) + a58*a62;
    const double a142 = a141*a54;
    const double a143 = -((a138 + a139) + a142);
    const double a144 = a119*a55 + a143*p[64];
    const double a145 = -(a115 + a116);
    const double a146 = (a130 + a131) + a135;
    const double a147 = a101*a145 + a146*a86;
    const double a148 = -(a120 + a121);
    const double a149 = (a138 + a139) + a142;
    const double a150 = a102*a148 + a149*a64;
    const double a151 = a50*x[16];
    const double a152 = a43*x[15];
    const double a153 = (a104*p[47] + a113*p[48]) + a129*p[46];
    const double a154 = a153*a31;
    const double a155 = -((a151 + a152) + a154);
    const double a156 = a124*a32 + a155*p[52];
    const double a157 = -(a125 + a126);
    const double a158 = (a151 + a152) + a154;
    const double a159 = a129*a157 + a158*a41;
    const double a160 = a117*p[77] - a114*p[74];
    const double a161 = a119*a57 + a143*p[65];
    const double a162 = a124*a34 + a155*p[53];
    const double a163 = a122*p[65] - a119*p[62];
    const double a164 = a133*a145 + a146*a85;
    const double a165 = a140*a148 + a149*a63;
    const double a166 = a127*p[53] - a124*p[50];
    const double a167 = a114*a79 + a136*p[77];
    const double a168 = a104*a157 + a158*a39;
    const double a169 = a117*p[78] - a114*p[75];
    const double a170 = a127*p[54] - a124*p[51];
    const double a171 = a114*a80 + a136*p[78];
    const double a172 = a124*a35 + a155*p[54];
    const double a173 = a132*a145 + a146*a84;
    const double a174 = a122*p[66] - a119*p[63];
    const double a175 = a58*a61;
    const double a176 = a61*p[63];
    const double a177 = a148*a175 + a149*a176;
    const double a178 = a113*a157 + a158*a40;
    const double a179 = a119*a58 + a143*p[66];
    const double a180 = a76*(a81*a81);
    const double a181 = (a76*(a87*a87) + 1.0*a87*a89) + 0.33333333333333331*p[79]*(p[80]*p[80]*p[80]);
    const double a182 = a180 + a181;
    const double a183 = -(((a116*a134 + a131*a87) + (a135*a87 + a90*x[19])) + (a95*x[20] + a96*x[20]));
    const double a184 = -((a130*a81 + a131*a81) + a135*a81);
    const double a185 = a31*(a36*a36);
    const double a186 = (a31*(a42*a42) + 1.0*a42*a45) + 0.33333333333333331*p[55]*(p[56]*p[56]*p[56]);
    const double a187 = a185 + a186;
    const double a188 = -(((a126*a153 + a151*a42) + (a154*a42 + a44*x[15])) + (a46*x[15] + a51*x[16]));
    const double a189 = -((a151*a36 + a152*a36) + a154*a36);
    const double a190 = a134*p[80]*p[79];
    const double a191 = ((a76*(a134*a134) + a76*(x[19]*x[19])) + (a76*(x[20]*x[20]) + 0.86787179022143857*a190*x[20])) + 1.5659835120792516*a190*x[19];
    const double a192 = a180 + a191;
    const double a193 = -(a115*a81 + a116*a81);
    const double a194 = -(((a120*a141 + a121*a141) + (a138*a65 + a139*a65)) + (a68*x[17] + a73*x[18]));
    const double a195 = a54*(a59*a59);
    const double a196 = a141*p[68]*p[67];
    const double a197 = ((a54*(a141*a141) + a54*(x[17]*x[17])) + (a54*(x[18]*x[18]) + 0.86787179022143857*a196*x[18])) + 1.5659835120792516*a196*x[17];
    const double a198 = a195 + a197;
    const double a199 = -(a120*a59 + a121*a59);
    const double a200 = a184*a83;
    const double a201 = a181 + a191;
    const double a202 = -((a138*a59 + a139*a59) + a142*a59);
    const double a203 = a199*a61;
    const double a204 = (a54*(a65*a65) + 1.0*a65*a67) + 0.33333333333333331*p[67]*(p[68]*p[68]*p[68]);
    const double a205 = a197 + a204;
    const double a206 = -(a125*a36 + a126*a36);
    const double a207 = a153*p[56]*p[55];
    const double a208 = ((a31*(a153*a153) + a31*(x[15]*x[15])) + (a31*(x[16]*x[16]) + 0.86787179022143857*a207*x[16])) + 1.5659835120792516*a207*x[15];
    const double a209 = a186 + a208;
    const double a210 = a20*a22 + a21*p[34];
    const double a211 = (a210*a210);
    const double a212 = (p[37]*p[37]);
    const double a213 = a10*a12 + a11*p[22];
    const double a214 = (a213*a213);
    const double a215 = (p[13]*p[13]);
    const double a216 = a195 + a204;
    const double a217 = (a3*a3);
    const double a218 = (p[25]*p[25]);
    const double a219 = (a23*a23);
    const double a220 = (a13*a13);
    const double a221 = a0*a2 + a1*p[10];
    const double a222 = (a221*a221);
    const double a223 = a185 + a208;
    const double a224 = (a140*a216 + a194*a63) + a202*p[65];
    const double a225 = (a133*a183 + a192*a85) + a193*p[77];
    const double a226 = a21*p[35] + a22*a25;
    const double a227 = a210*a226;
    const double a228 = a11*p[23] + a12*a15;
    const double a229 = a213*a228;
    const double a230 = p[17]*p[13];
    const double a231 = (a104*a188 + a206*p[53]) + a223*a39;
    const double a232 = a1*p[11] + a2*a5;
    const double a233 = a221*p[17];
    const double a234 = (a140*a194 + a198*a63) + a199*p[65];
    const double a235 = a221*p[20];
    const double a236 = p[25]*p[26];
    const double a237 = a3*p[18];
    const double a238 = a193*a83;
    const double a239 = (a200*a79 + a201*p[77]) + a238*p[74];
    const double a240 = (a133*a182 + a183*a85) + a184*p[77];
    const double a241 = p[19]*p[13];
    const double a242 = p[37]*p[38];
    const double a243 = (a104*a187 + a188*a39) + a189*p[53];
    const double a244 = (a104*a189 + a206*a39) + a209*p[53];
    const double a245 = (a140*a202 + a203*p[62]) + a205*p[65];
    const double a246 = a23*p[42];
    const double a247 = a16*p[30];
    const double a248 = (a132*a182 + a183*a84) + a184*p[78];
    const double a249 = (a175*a216 + a176*a194) + a202*p[66];
    const double a250 = (a113*a187 + a188*a40) + a189*p[54];
    const double a251 = p[41]*p[39];
    const double a252 = a11*p[24] + a12*a17;
    const double a253 = a252*p[29];
    const double a254 = a1*p[12] + a2*a8;
    const double a255 = (a132*a183 + a192*a84) + a193*p[78];
    const double a256 = a21*p[36] + a22*a27;
    const double a257 = a256*p[44];
    const double a258 = p[25]*p[27];
    const double a259 = (a175*a194 + a176*a198) + a199*p[66];
    const double a260 = (a175*a202 + a203*p[63]) + a205*p[66];
    const double a261 = p[43]*p[39];
    const double a262 = (a200*a80 + a201*p[78]) + a238*p[75];
    const double a263 = (a113*a188 + a206*p[54]) + a223*a40;
    const double a264 = a256*p[41];
    const double a265 = (a113*a189 + a206*a40) + a209*p[54];
    const double a266 = a252*p[32];
    const double a267 = (a228*a228);
    const double a268 = (a232*a232);
    const double a269 = (p[14]*p[14]);
    const double a270 = (p[26]*p[26]);
    const double a271 = (p[38]*p[38]);
    const double a272 = (a16*a16);
    const double a273 = (a26*a26);
    const double a274 = (a6*a6);
    const double a275 = (a226*a226);
    const double a276 = a232*a254;
    const double a277 = p[26]*p[27];
    const double a278 = p[14]*p[15];
    const double a279 = (a256*a256);
    const double a280 = (a252*a252);
    const double a281 = (a254*a254);
    const double a282 = (p[39]*p[39]);
    const double a283 = (a28*a28);
    const double a284 = (a18*a18);
    const double a285 = (p[15]*p[15]);
    const double a286 = (p[27]*p[27]);
    const double a287 = (a9*a9);
    L[0] = p[16];
    L[1] = a4;
    L[2] = a7;
    L[3] = a9*p[16];
    L[4] = p[28];
    L[5] = a14;
    L[6] = a16*p[28];
    L[7] = a19;
    L[8] = p[40];
    L[9] = a24;
    L[10] = a26*p[40];
    L[11] = a29;
    L[12] = a31;
    L[13] = a32*a33;
    L[14] = a33*a34;
    L[15] = a33*a35;
    L[16] = a47*p[52] - a37*p[49];
    L[17] = a47*p[53] - a37*p[50];
    L[18] = a47*p[54] - a37*p[51];
    L[19] = a31;
    L[20] = a32*a48;
    L[21] = a34*a48;
    L[22] = a35*a48;
    L[23] = a52*p[52] - a49*p[49];
    L[24] = a52*p[53] - a49*p[50];
    L[25] = a52*p[54] - a49*p[51];
    L[26] = a54;
    L[27] = a55*a56;
    L[28] = a56*a57;
    L[29] = a56*a58;
    L[30] = a69*p[64] - a60*p[61];
    L[31] = a69*p[65] - a60*p[62];
    L[32] = a69*p[66] - a60*p[63];
    L[33] = a54;
    L[34] = a55*a70;
    L[35] = a57*a70;
    L[36] = a58*a70;
    L[37] = a74*p[64] - a71*p[61];
    L[38] = a74*p[65] - a71*p[62];
    L[39] = a74*p[66] - a71*p[63];
    L[40] = a76;
    L[41] = a77*a78;
    L[42] = a78*a79;
    L[43] = a78*a80;
    L[44] = a91*p[76] - a82*p[73];
    L[45] = a91*p[77] - a82*p[74];
    L[46] = a91*p[78] - a82*p[75];
    L[47] = a76;
    L[48] = a77*a92;
    L[49] = a79*a92;
    L[50] = a80*a92;
    L[51] = a97*p[76] - a93*p[73];
    L[52] = a97*p[77] - a93*p[74];
    L[53] = a97*p[78] - a93*p[75];
    L[54] = (((p[0] + a100*(a32*a32)) + (a100*(p[49]*p[49]) + a31*(p[52]*p[52]))) + ((a54*(p[64]*p[64]) + a76*(p[76]*p[76])) + (a98*(a77*a77) + a98*(p[73]*p[73])))) + (a99*(a55*a55) + a99*(p[61]*p[61]));
    L[55] = (((a103*a57 + a104*a105) + (a106*p[74] + a107*p[62])) + ((a108*p[76] + a109*p[64]) + (a110*a41 + a111*p[52]))) + a101*a75*a79;
    L[56] = (((a101*a112 + a103*a58) + (a105*a113 + a106*p[75])) + ((a107*p[63] + a30*a41*p[51]) + (a31*p[52]*p[54] + a54*p[64]*p[66]))) + a76*p[76]*p[78];
    L[57] = (((a101*a118 + a102*a123) + (a128*a129 + a137*a86)) + ((a144*a64 + a147*p[76]) + (a150*p[64] + a156*a41))) + a159*p[52];
    L[58] = (((p[3] + a101*a160) + (a102*a163 + a129*a166)) + ((a161*a64 + a162*a41) + (a164*p[76] + a165*p[64]))) + (a167*a86 + a168*p[52]);
    L[59] = (((a101*a169 + a102*a174) + (a129*a170 + a171*a86)) + ((a172*a41 + a173*p[76]) + (a177*p[64] + a178*p[52]))) + a179*a64 - p[2];
    L[60] = (((p[0] + a100*(a34*a34)) + (a100*(p[50]*p[50]) + a31*(p[53]*p[53]))) + ((a54*(p[65]*p[65]) + a76*(p[77]*p[77])) + (a98*(a79*a79) + a98*(p[74]*p[74])))) + (a99*(a57*a57) + a99*(p[62]*p[62]));
    L[61] = (((a108*p[78] + a109*p[66]) + (a110*a40 + a111*p[54])) + ((a112*a133 + a104*a30*a35) + (a175*a53*a57 + a53*a63*p[63]))) + a75*a84*p[74];
    L[62] = (((a104*a128 + a118*a133) + (a123*a140 + a137*a85)) + ((a144*a63 + a147*p[77]) + (a150*p[65] + a156*a39))) + a159*p[53] - p[3];
    L[63] = (((a104*a166 + a133*a160) + (a140*a163 + a161*a63)) + ((a162*a39 + a164*p[77]) + (a165*p[65] + a167*a85))) + a168*p[53];
    L[64] = (((p[1] + a104*a170) + (a133*a169 + a140*a174)) + ((a171*a85 + a172*a39) + (a173*p[77] + a177*p[65]))) + (a178*p[53] + a179*a63);
    L[65] = (((p[0] + a100*(a35*a35)) + (a100*(p[51]*p[51]) + a31*(p[54]*p[54]))) + ((a54*(p[66]*p[66]) + a76*(p[78]*p[78])) + (a98*(a80*a80) + a98*(p[75]*p[75])))) + (a99*(a58*a58) + a99*(p[63]*p[63]));
    L[66] = (((p[2] + a113*a128) + (a118*a132 + a123*a175)) + ((a137*a84 + a144*a176) + (a147*p[78] + a150*p[66]))) + (a156*a40 + a159*p[54]);
    L[67] = (((a113*a166 + a132*a160) + (a161*a176 + a162*a40)) + ((a163*a175 + a164*p[78]) + (a165*p[66] + a167*a84))) + a168*p[54] - p[1];
    L[68] = (((a113*a170 + a132*a169) + (a171*a84 + a172*a40)) + ((a173*p[78] + a174*a175) + (a176*a179 + a177*p[66]))) + a178*p[54];
    L[69] = ((((p[4] + a101*((a101*a182 + a183*a86) + a184*p[76])) + (a102*((a102*a216 + a194*a64) + a202*p[64]) + a129*((a129*a187 + a188*a41) + a189*p[52]))) + ((a211*p[44] + a211*p[41]) + (a212*p[43] + a212*p[41]))) + (((a214*p[32] + a214*p[29]) + (a215*p[19] + a215*p[17])) + ((a217*p[18] + a217*p[16]) + (a218*p[31] + a218*p[29])))) + ((((a219*p[42] + a219*p[40]) + (a220*p[30] + a220*p[28])) + ((a222*p[20] + a222*p[17]) + (a41*((a129*a188 + a206*p[52]) + a223*a41) + a64*((a102*a194 + a198*a64) + a199*p[64])))) + ((a86*((a101*a183 + a192*a86) + a193*p[76]) + p[52]*((a129*a189 + a206*a41) + a209*p[52])) + (p[64]*((a102*a202 + a203*p[61]) + a205*p[64]) + p[76]*((a193*a86 + a200*a77) + a201*p[76]))));
    L[70] = ((((p[5] + a101*a240) + (a102*a224 + a129*a243)) + ((a13*a247 + a14*a16) + (a225*a86 + a227*p[44]))) + (((a227*p[41] + a229*p[32]) + (a229*p[29] + a230*p[14])) + ((a231*a41 + a232*a233) + (a232*a235 + a234*a64)))) + ((((a236*p[31] + a236*p[29]) + (a237*a6 + a239*p[76])) + ((a24*a26 + a241*p[14]) + (a242*p[43] + a242*p[41]))) + ((a244*p[52] + a245*p[64]) + (a246*a26 + a4*a6)));
    L[71] = ((((p[6] + a101*a248) + (a102*a249 + a129*a250)) + ((a13*a19 + a210*a257) + (a210*a264 + a213*a253))) + (((a213*a266 + a230*p[15]) + (a233*a254 + a235*a254)) + ((a237*a9 + a24*a28) + (a241*p[15] + a246*a28)))) + ((((a251*p[37] + a255*a86) + (a258*p[31] + a258*p[29])) + ((a259*a64 + a260*p[64]) + (a261*p[37] + a262*p[76]))) + ((a263*a41 + a265*p[52]) + (a4*a9 + a13*a18*p[30])));
    L[72] = ((((p[7] + a104*a243) + (a133*a240 + a140*a224)) + ((a225*a85 + a231*a39) + (a234*a63 + a239*p[77]))) + (((a244*p[53] + a245*p[65]) + (a267*p[32] + a267*p[29])) + ((a268*p[20] + a268*p[17]) + (a269*p[19] + a269*p[17])))) + ((((a270*p[31] + a270*p[29]) + (a271*p[43] + a271*p[41])) + ((a272*p[30] + a272*p[28]) + (a273*p[42] + a273*p[40]))) + ((a274*p[18] + a274*p[16]) + (a275*p[44] + a275*p[41])));
    L[73] = ((((p[8] + a104*a250) + (a133*a248 + a140*a249)) + ((a16*a19 + a18*a247) + (a226*a257 + a226*a264))) + (((a228*a253 + a228*a266) + (a251*p[38] + a255*a85)) + ((a259*a63 + a26*a29) + (a260*p[65] + a261*p[38])))) + ((((a262*p[77] + a263*a39) + (a265*p[53] + a276*p[20])) + ((a276*p[17] + a277*p[31]) + (a277*p[29] + a278*p[19]))) + ((a278*p[17] + a7*a9) + (a26*a28*p[42] + a6*a9*p[18])));
    L[74] = ((((p[9] + a113*a250) + (a132*a248 + a175*a249)) + ((a176*a259 + a255*a84) + (a260*p[66] + a262*p[78]))) + (((a263*a40 + a265*p[54]) + (a279*p[44] + a279*p[41])) + ((a280*p[32] + a280*p[29]) + (a281*p[20] + a281*p[17])))) + ((((a282*p[43] + a282*p[41]) + (a283*p[42] + a283*p[40])) + ((a284*p[30] + a284*p[28]) + (a285*p[19] + a285*p[17]))) + ((a286*p[31] + a286*p[29]) + (a287*p[18] + a287*p[16])));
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
    /* [PD_NONE_, NPD - 2): the entries no function reads (the ABI words after them were just
     * compared with finite constants) */
    rc = smallsat_mw_check_pd_(pd, SMALLSAT_MW_PD_NONE_, SMALLSAT_MW_NPD - 2);
    /* x and u are scanned only if the program fails: each entry is read and every operation
     * carries NaN and Inf along, so a non-finite one fails a check (code 2 or 3, nothing written) */
    if (rc == 2 && (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU))) return 1;
    if (rc) return rc;
    rc = smallsat_mw_rhs_core_(x, u, pd, xdot, 1, 0);
    if (rc == 0) return 0;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU)) return 1;
    if (!smallsat_mw_finite_(pd, SMALLSAT_MW_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_mw_rhs does */
    return rc == 3 ? smallsat_mw_rhs_core_(x, u, pd, xdot, 0, 0) : rc;
}

/* the velocities the rhs core computes (smallsat_mw_rhs_prepared_vbar), then -1 */
const int smallsat_mw_rhs_vbar_slot[SMALLSAT_MW_RHS_NVBAR + 1] = {
    0,
    1,
    2,
    3,
    4,
    5,
    9,
    10,
    11,
    12,
    13,
    14,
    -1
};

/* what smallsat_mw_rhs_prepared checks of (u, pd) on every call, checked once: 0 if
 * smallsat_mw_rhs_prepared_vbar(x, u, pd) returns what smallsat_mw_rhs_prepared(x, u, pd) returns
 * (code and xdot) at every x, else the code smallsat_mw_rhs_prepared returns at a finite x
 * (SMALLSAT_MW_ERR_ABI, 1 u or an entry of pd non-finite, 2 a parameter-only pivot not > 0) */
int smallsat_mw_rhs_vbar_check(const double *restrict u, const double *restrict pd)
{
    if (!smallsat_mw_abi_ok_(pd)) return SMALLSAT_MW_ERR_ABI;
    if (!smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(pd, SMALLSAT_MW_NPD)) return 1;
    return smallsat_mw_check_pd_(pd, SMALLSAT_MW_NPD, SMALLSAT_MW_NPD);
}

/* smallsat_mw_rhs_prepared for (u, pd) that smallsat_mw_rhs_vbar_check accepted: per call only x is
 * checked (1 if not finite); the same code and xdot, and on 0 the velocities the rhs computes,
 * vbar[smallsat_mw_rhs_vbar_slot[j]], j < SMALLSAT_MW_RHS_NVBAR (the other entries not written) */
int smallsat_mw_rhs_prepared_vbar(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict vbar)
{
    /* x is scanned only if the program fails (as in smallsat_mw_rhs_prepared): each entry is read
     * and every operation carries NaN and Inf along, so a non-finite one fails a check (code 2
     * or 3, nothing written); u and pd are finite (smallsat_mw_rhs_vbar_check) */
    int rc = smallsat_mw_rhs_core_(x, u, pd, xdot, 2, vbar);
    if (rc == 0) return 0;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX)) return 1;
    /* finite inputs, non-finite result (overflow): written, as smallsat_mw_rhs_prepared does */
    return rc == 3 ? smallsat_mw_rhs_core_(x, u, pd, xdot, 0, vbar) : rc;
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
    const double t6 = (t3*vb[2] + t4*vb[1]) + t5*vb[0];
    const double t7 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t8 = t6*t7;
    const double t9 = 0.78299175603962579*t0;
    const double t10 = t9*vb[11];
    const double t11 = 0.43393589511071928*t0;
    const double t12 = t11*vb[12];
    const double t13 = t2*(p[64]*p[62] - p[65]*p[61]);
    const double t14 = t2*(p[66]*p[61] - p[64]*p[63]);
    const double t15 = t2*(p[65]*p[63] - p[66]*p[62]);
    const double t16 = (t13*vb[5] + t14*vb[4]) + t15*vb[3];
    const double t17 = t1*t16;
    const double t18 = (t3*p[60] + t4*p[59]) + t5*p[58];
    const double t19 = t1*t18;
    const double t20 = p[67]*(p[68]*p[68]);
    const double t21 = 0.5*t20;
    const double t22 = t19 + t21;
    const double t23 = (p[64]*vb[0] + p[65]*vb[1]) + p[66]*vb[2];
    const double t24 = (t13*vb[2] + t14*vb[1]) + t15*vb[0];
    const double t25 = (t3*vb[5] + t4*vb[4]) + t5*vb[3];
    const double t26 = t1*t25;
    const double t27 = t11*x[18];
    const double t28 = t9*x[17];
    const double t29 = (t13*p[60] + t14*p[59]) + t15*p[58];
    const double t30 = t1*t29;
    const double t31 = 0.090766786886386966*t20;
    const double t32 = 0.56882574370991079*t20;
    const double t33 = -(((t18*t27 + t18*t28) + (t18*t30 + t21*t29)) + (t31*x[18] + t32*x[17]));
    const double t34 = -((t27*t7 + t28*t7) + t30*t7);
    const double t35 = t1*(t7*t7);
    const double t36 = (p[68]*p[68]*p[68]);
    const double t37 = (t1*(t18*t18) + 1.0*t18*t20) + 0.33333333333333331*t36*p[67];
    const double t38 = -(t19 + t21);
    const double t39 = (p[64]*vb[3] + p[65]*vb[4]) + p[66]*vb[5];
    const double t40 = t0*t29;
    const double t41 = (x[18]*x[18]);
    const double t42 = (x[17]*x[17]);
    const double t43 = ((t1*t41 + t1*t42) + (t1*(t29*t29) + 0.86787179022143857*t40*x[18])) + 1.5659835120792516*t40*x[17];
    const double t44 = (t27 + t28) + t30;
    const double t45 = -(t19*t7 + t21*t7);
    const double t46 = p[76]*p[74] - p[77]*p[73];
    const double t47 = 1.0/p[80];
    const double t48 = t47*vb[5];
    const double t49 = t47*(p[78]*p[73] - p[76]*p[75]);
    const double t50 = p[77]*p[75] - p[78]*p[74];
    const double t51 = t47*t50;
    const double t52 = (t46*t48 + t49*vb[4]) + t51*vb[3];
    const double t53 = p[80]*p[79];
    const double t54 = 1.0*t53;
    const double t55 = t47*p[75];
    const double t56 = t47*p[74];
    const double t57 = t47*vb[0];
    const double t58 = (t55*vb[2] + t56*vb[1]) + t57*p[73];
    const double t59 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double t60 = t58*t59;
    const double t61 = 0.43393589511071928*t53;
    const double t62 = t61*vb[14];
    const double t63 = 0.78299175603962579*t53;
    const double t64 = t63*vb[13];
    const double t65 = t52*t54;
    const double t66 = (p[76]*vb[0] + p[77]*vb[1]) + p[78]*vb[2];
    const double t67 = t47*p[73];
    const double t68 = (t55*p[72] + t56*p[71]) + t67*p[70];
    const double t69 = t54*t68;
    const double t70 = p[79]*(p[80]*p[80]);
    const double t71 = 0.5*t70;
    const double t72 = t69 + t71;
    const double t73 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t74 = 1.0/p[56];
    const double t75 = t74*(p[54]*p[49] - p[52]*p[51]);
    const double t76 = t74*(p[52]*p[50] - p[53]*p[49]);
    const double t77 = t74*(p[53]*p[51] - p[54]*p[50]);
    const double t78 = (t75*vb[4] + t76*vb[5]) + t77*vb[3];
    const double t79 = p[56]*p[55];
    const double t80 = 1.0*t79;
    const double t81 = t78*t80;
    const double t82 = (t75*vb[1] + t76*vb[2]) + t77*vb[0];
    const double t83 = t74*p[51];
    const double t84 = t74*p[50];
    const double t85 = t74*p[49];
    const double t86 = (t83*p[48] + t84*p[47]) + t85*p[46];
    const double t87 = 0.78299175603962579*t79;
    const double t88 = t87*x[15];
    const double t89 = 0.43393589511071928*t79;
    const double t90 = t86*t89;
    const double t91 = p[55]*(p[56]*p[56]);
    const double t92 = 0.090766786886386966*t91;
    const double t93 = (t75*p[47] + t76*p[48]) + t77*p[46];
    const double t94 = t80*t86;
    const double t95 = 0.56882574370991079*t91;
    const double t96 = 0.5*t91;
    const double t97 = -(((t86*t88 + t90*x[16]) + (t92*x[16] + t93*t94)) + (t93*t96 + t95*x[15]));
    const double t98 = (t83*vb[2] + t84*vb[1]) + t85*vb[0];
    const double t99 = t80*(t73*t73);
    const double t100 = t79*t93;
    const double t101 = (x[16]*x[16]);
    const double t102 = (x[15]*x[15]);
    const double t103 = ((t101*t80 + t102*t80) + (t80*(t93*t93) + 0.86787179022143857*t100*x[16])) + 1.5659835120792516*t100*x[15];
    const double t104 = t89*vb[10];
    const double t105 = t89*x[16];
    const double t106 = t80*t93;
    const double t107 = (t105 + t106) + t88;
    const double t108 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t109 = t87*vb[9];
    const double t110 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t111 = -(t73*t94 + t73*t96);
    const double t112 = t46*t47;
    const double t113 = (t112*vb[2] + t49*vb[1]) + t50*t57;
    const double t114 = (t48*p[75] + t56*vb[4]) + t67*vb[3];
    const double t115 = t114*t54;
    const double t116 = t61*x[20];
    const double t117 = t63*x[19];
    const double t118 = (t112*p[72] + t49*p[71]) + t51*p[70];
    const double t119 = t118*t54;
    const double t120 = -((t116 + t117) + t119);
    const double t121 = -((t27 + t28) + t30);
    const double t122 = (p[76]*vb[3] + p[77]*vb[4]) + p[78]*vb[5];
    const double t123 = (t116 + t117) + t119;
    const double t124 = -(t69 + t71);
    const double t125 = -((t116*t59 + t117*t59) + t119*t59);
    const double t126 = (p[80]*p[80]*p[80]);
    const double t127 = (t54*(t68*t68) + 1.0*t68*t70) + 0.33333333333333331*t126*p[79];
    const double t128 = t118*t53;
    const double t129 = (x[20]*x[20]);
    const double t130 = (x[19]*x[19]);
    const double t131 = ((t129*t54 + t130*t54) + (t54*(t118*t118) + 0.86787179022143857*t128*x[20])) + 1.5659835120792516*t128*x[19];
    const double t132 = -(t59*t69 + t59*t71);
    const double t133 = t61*t68;
    const double t134 = 0.090766786886386966*t70;
    const double t135 = t133 + t134;
    const double t136 = 0.56882574370991079*t70;
    const double t137 = t136 + t63*t68;
    const double t138 = p[26]*p[22] - p[25]*p[23];
    double smallsat_mw_sn0, smallsat_mw_cs0;
    smallsat_mw_sincos_(p[33], &smallsat_mw_sn0, &smallsat_mw_cs0);
    const double t139 = smallsat_mw_cs0;
    const double t140 = smallsat_mw_sn0;
    const double t141 = p[25]*p[24] - p[27]*p[22];
    const double t142 = p[27]*p[23] - p[26]*p[24];
    const double t143 = (1.0/2.0)*(((vb[0]*(t139*t142 + t140*p[22]) + vb[1]*(t139*t141 + t140*p[23])) + vb[2]*(t138*t139 + t140*p[24]))*((vb[0]*(t139*t142 + t140*p[22]) + vb[1]*(t139*t141 + t140*p[23])) + vb[2]*(t138*t139 + t140*p[24])));
    const double t144 = p[38]*p[34] - p[37]*p[35];
    double smallsat_mw_sn1, smallsat_mw_cs1;
    smallsat_mw_sincos_(p[45], &smallsat_mw_sn1, &smallsat_mw_cs1);
    const double t145 = smallsat_mw_sn1;
    const double t146 = smallsat_mw_cs1;
    const double t147 = p[37]*p[36] - p[39]*p[34];
    const double t148 = p[39]*p[35] - p[38]*p[36];
    const double t149 = (vb[0]*(t146*p[34] - t145*t148) + vb[1]*(t146*p[35] - t145*t147)) + vb[2]*(t146*p[36] - t144*t145);
    const double t150 = t73*t80;
    const double t151 = t94 + t96;
    const double t152 = p[14]*p[10] - p[13]*p[11];
    double smallsat_mw_sn2, smallsat_mw_cs2;
    smallsat_mw_sincos_(p[21], &smallsat_mw_sn2, &smallsat_mw_cs2);
    const double t153 = smallsat_mw_sn2;
    const double t154 = smallsat_mw_cs2;
    const double t155 = p[13]*p[12] - p[15]*p[10];
    const double t156 = p[15]*p[11] - p[14]*p[12];
    const double t157 = (vb[0]*(t154*p[10] - t153*t156) + vb[1]*(t154*p[11] - t153*t155)) + vb[2]*(t154*p[12] - t152*t153);
    const double t158 = (vb[0]*(t139*p[22] - t140*t142) + vb[1]*(t139*p[23] - t140*t141)) + vb[2]*(t139*p[24] - t138*t140);
    const double t159 = (1.0/2.0)*(((p[13]*vb[0] + p[14]*vb[1]) + p[15]*vb[2])*((p[13]*vb[0] + p[14]*vb[1]) + p[15]*vb[2]));
    const double t160 = (1.0/2.0)*(((p[37]*vb[0] + p[38]*vb[1]) + p[39]*vb[2])*((p[37]*vb[0] + p[38]*vb[1]) + p[39]*vb[2]));
    const double t161 = (p[56]*p[56]*p[56]);
    const double t162 = (t80*(t86*t86) + 1.0*t86*t91) + 0.33333333333333331*t161*p[55];
    const double t163 = (t83*vb[5] + t84*vb[4]) + t85*vb[3];
    const double t164 = t163*t80;
    const double t165 = -((t105*t73 + t106*t73) + t73*t88);
    const double t166 = -(t94 + t96);
    const double t167 = t31 + t11*t18;
    const double t168 = (1.0/2.0)*(((vb[0]*(t145*p[34] + t146*t148) + vb[1]*(t145*p[35] + t146*t147)) + vb[2]*(t144*t146 + t145*p[36]))*((vb[0]*(t145*p[34] + t146*t148) + vb[1]*(t145*p[35] + t146*t147)) + vb[2]*(t144*t146 + t145*p[36])));
    const double t169 = -(((t117*t68 + t118*t69) + (t118*t71 + t133*x[20])) + (t134*x[20] + t136*x[19]));
    const double t170 = t54*(t59*t59);
    const double t171 = (1.0/2.0)*(((p[25]*vb[0] + p[26]*vb[1]) + p[27]*vb[2])*((p[25]*vb[0] + p[26]*vb[1]) + p[27]*vb[2]));
    const double t172 = (1.0/2.0)*(((vb[0]*(t153*p[10] + t154*t156) + vb[1]*(t153*p[11] + t154*t155)) + vb[2]*(t152*t154 + t153*p[12]))*((vb[0]*(t153*p[10] + t154*t156) + vb[1]*(t153*p[11] + t154*t155)) + vb[2]*(t152*t154 + t153*p[12])));
    const double t173 = t90 + t92;
    const double t174 = -((t105 + t106) + t88);
    const double t175 = t95 + t86*t87;
    const double t176 = t73*t98;
    const double t177 = t32 + t18*t9;
    TV[0] = (((((t143*p[32] + t143*p[29]) + (t159*p[19] + t159*p[17])) + ((t160*p[43] + t160*p[41]) + (t168*p[44] + t168*p[41]))) + (((t171*p[31] + t171*p[29]) + (t172*p[20] + t172*p[17])) + (((1.0/2.0)*t108*((t107*t98 + t108*t80) + t166*t82) + (1.0/2.0)*t110*(((t110*(t103 + t162) + t111*t98) + (t151*t78 + t163*t174)) + ((t165*t82 + t173*vb[10]) + t175*vb[9]))) + ((1.0/2.0)*t113*(((t113*(t127 + t170) + t115*t59) + (t122*t124 + t125*t66)) + t169*t58) + (1.0/2.0)*t114*((t115 + t120*t66) + t113*t54*t59))))) + (((((1.0/2.0)*t122*((t113*t124 + t122*t54) + t123*t58) + (1.0/2.0)*t16*((t10 + t12) + (t17 + t22*t23) - t1*t8)) + ((1.0/2.0)*t163*((t164 + t110*t174) + t150*t82) + (1.0/2.0)*t23*(((t121*t25 + t16*t22) + (t167*vb[12] + t177*vb[11])) + ((t23*(t37 + t43) + t24*t34) + t45*t6)))) + (((1.0/2.0)*t24*(((t23*t34 + t24*(t35 + t37)) + (t26*t7 + t33*t6)) + t38*t39) + (1.0/2.0)*t25*((t26 + t121*t23) + t1*t24*t7)) + ((1.0/2.0)*t39*((t1*t39 + t24*t38) + t44*t6) + (1.0/2.0)*t52*((t62 + t64) + (t65 + t66*t72) - t54*t60)))) + ((((1.0/2.0)*t58*((t113*t169 + t122*t123) + (t132*t66 + t58*(t131 + t170)) - ((t59*t62 + t59*t64) + t59*t65)) + (1.0/2.0)*t6*((t23*t45 + t24*t33) + (t39*t44 + t6*(t35 + t43)) - ((t10*t7 + t12*t7) + t17*t7))) + ((1.0/2.0)*t66*(((t113*t125 + t114*t120) + (t132*t58 + t135*vb[14])) + ((t137*vb[13] + t52*t72) + t66*(t127 + t131))) + (1.0/2.0)*t78*((t104 + t109) + (t81 + t110*t151) - t150*t98))) + (((1.0/2.0)*t82*(((t108*t166 + t110*t165) + (t164*t73 + t82*(t162 + t99))) + t97*t98) + (1.0/2.0)*t98*((t107*t108 + t110*t111) + (t82*t97 + t98*(t103 + t99)) - ((t104*t73 + t109*t73) + t73*t81))) + ((1.0/2.0)*p[18]*(t157*t157) + (1.0/2.0)*p[30]*(t158*t158)))))) + (((((1.0/2.0)*p[42]*(t149*t149) + (1.0/2.0)*p[16]*((t157 + vb[6])*(t157 + vb[6]))) + ((1.0/2.0)*p[28]*((t158 + vb[7])*(t158 + vb[7])) + (1.0/2.0)*p[40]*((t149 + vb[8])*(t149 + vb[8])))) + (((1.0/2.0)*vb[9]*((t110*t175 + t78*t87) + t80*vb[9] - t176*t87) + (1.0/2.0)*vb[10]*((t110*t173 + t78*t89) + t80*vb[10] - t176*t89)) + ((1.0/2.0)*vb[11]*((t1*vb[11] + t16*t9) + t177*t23 - t8*t9) + (1.0/2.0)*vb[12]*((t1*vb[12] + t11*t16) + t167*t23 - t11*t8)))) + ((((1.0/2.0)*vb[13]*((t137*t66 + t52*t63) + t54*vb[13] - t60*t63) + (1.0/2.0)*vb[14]*((t135*t66 + t52*t61) + t54*vb[14] - t60*t61)) + ((1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4]) + (1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5]))) + (((1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2])) + ((1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1])))));
    TV[1] = (1.0/2.0)*((p[57]*(12.362363368326191*t102 + 485.51881851337106*t101)/t161 + p[69]*(12.362363368326191*t42 + 485.51881851337106*t41)/t36) + p[81]*(12.362363368326191*t130 + 485.51881851337106*t129)/t126);
    return 0;
}

int smallsat_mw_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NWORK0_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(u, SMALLSAT_MW_NU) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    P[0] = (((u[3]*vb[3] + u[4]*vb[4]) + (u[5]*vb[5] + u[0]*vb[0])) + ((u[1]*vb[1] + u[2]*vb[2]) + (u[6]*vb[6] + u[7]*vb[7]))) + u[8]*vb[8];
    return 0;
}

int smallsat_mw_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + SMALLSAT_MW_NWORK0_;
    if (!smallsat_mw_finite_(x, SMALLSAT_MW_NX) || !smallsat_mw_finite_(p, SMALLSAT_MW_NP)) return 1;
    if (smallsat_mw_vbar_(x, p, work)) return 2;
    const double t0 = p[39]*p[35] - p[38]*p[36];
    double smallsat_mw_sn0, smallsat_mw_cs0;
    smallsat_mw_sincos_(p[45], &smallsat_mw_sn0, &smallsat_mw_cs0);
    const double t1 = smallsat_mw_sn0;
    const double t2 = smallsat_mw_cs0;
    const double t3 = t2*p[34] - t0*t1;
    const double t4 = p[38]*p[34] - p[37]*p[35];
    const double t5 = t2*p[36] - t1*t4;
    const double t6 = p[37]*p[36] - p[39]*p[34];
    const double t7 = t2*p[35] - t1*t6;
    const double t8 = (t3*vb[0] + t5*vb[2]) + t7*vb[1];
    const double t9 = t8 + vb[8];
    const double t10 = t9*p[40];
    const double t11 = p[27]*p[23] - p[26]*p[24];
    double smallsat_mw_sn1, smallsat_mw_cs1;
    smallsat_mw_sincos_(p[33], &smallsat_mw_sn1, &smallsat_mw_cs1);
    const double t12 = smallsat_mw_sn1;
    const double t13 = smallsat_mw_cs1;
    const double t14 = t13*p[22] - t11*t12;
    const double t15 = p[26]*p[22] - p[25]*p[23];
    const double t16 = t13*p[24] - t12*t15;
    const double t17 = p[25]*p[24] - p[27]*p[22];
    const double t18 = t13*p[23] - t12*t17;
    const double t19 = (t14*vb[0] + t16*vb[2]) + t18*vb[1];
    const double t20 = t19 + vb[7];
    const double t21 = t20*p[28];
    const double t22 = p[15]*p[11] - p[14]*p[12];
    double smallsat_mw_sn2, smallsat_mw_cs2;
    smallsat_mw_sincos_(p[21], &smallsat_mw_sn2, &smallsat_mw_cs2);
    const double t23 = smallsat_mw_sn2;
    const double t24 = smallsat_mw_cs2;
    const double t25 = t24*p[10] - t22*t23;
    const double t26 = p[14]*p[10] - p[13]*p[11];
    const double t27 = t24*p[12] - t23*t26;
    const double t28 = p[13]*p[12] - p[15]*p[10];
    const double t29 = t24*p[11] - t23*t28;
    const double t30 = (t25*vb[0] + t27*vb[2]) + t29*vb[1];
    const double t31 = t30 + vb[6];
    const double t32 = t31*p[16];
    const double t33 = (p[70]*p[76] + p[71]*p[77]) + p[72]*p[78];
    const double t34 = p[76]*p[74] - p[77]*p[73];
    const double t35 = 1.0/p[80];
    const double t36 = t35*p[72];
    const double t37 = p[78]*p[73] - p[76]*p[75];
    const double t38 = t35*t37;
    const double t39 = p[77]*p[75] - p[78]*p[74];
    const double t40 = t35*t39;
    const double t41 = (t34*t36 + t38*p[71]) + t40*p[70];
    const double t42 = p[80]*p[79];
    const double t43 = 1.0*t42;
    const double t44 = t41*t43;
    const double t45 = t33*t44;
    const double t46 = t43*(t33*t33);
    const double t47 = t35*p[74];
    const double t48 = t35*p[73];
    const double t49 = (t36*p[75] + t47*p[71]) + t48*p[70];
    const double t50 = p[79]*(p[80]*p[80]);
    const double t51 = (p[80]*p[80]*p[80]);
    const double t52 = (t43*(t49*t49) + 1.0*t49*t50) + 0.33333333333333331*t51*p[79];
    const double t53 = t46 + t52;
    const double t54 = 0.5*t50;
    const double t55 = -(t41*t54 + t44*t49);
    const double t56 = t40*t53 + t48*t55 - t45*p[76];
    const double t57 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t58 = p[52]*p[50] - p[53]*p[49];
    const double t59 = 1.0/p[56];
    const double t60 = t58*t59;
    const double t61 = p[54]*p[49] - p[52]*p[51];
    const double t62 = t59*t61;
    const double t63 = p[53]*p[51] - p[54]*p[50];
    const double t64 = t59*t63;
    const double t65 = (t60*p[48] + t62*p[47]) + t64*p[46];
    const double t66 = p[56]*p[55];
    const double t67 = 1.0*t66;
    const double t68 = t65*t67;
    const double t69 = t57*t68;
    const double t70 = t67*(t57*t57);
    const double t71 = p[55]*(p[56]*p[56]);
    const double t72 = t59*p[50];
    const double t73 = t59*p[51];
    const double t74 = t59*p[49];
    const double t75 = (t72*p[47] + t73*p[48]) + t74*p[46];
    const double t76 = 1.0*t75;
    const double t77 = (p[56]*p[56]*p[56]);
    const double t78 = (t67*(t75*t75) + t71*t76) + 0.33333333333333331*t77*p[55];
    const double t79 = t70 + t78;
    const double t80 = t66*t76;
    const double t81 = 0.5*t71;
    const double t82 = -(t65*t80 + t65*t81);
    const double t83 = t64*t79 + t74*t82 - t69*p[52];
    const double t84 = t43*(t41*t41);
    const double t85 = t46 + t84;
    const double t86 = t43*t49;
    const double t87 = -(t33*t54 + t33*t86);
    const double t88 = (t40*t55 + t48*t85) + t87*p[76];
    const double t89 = 1.0/p[68];
    const double t90 = t89*p[63];
    const double t91 = t89*p[62];
    const double t92 = t89*p[61];
    const double t93 = (t90*p[60] + t91*p[59]) + t92*p[58];
    const double t94 = p[64]*p[62] - p[65]*p[61];
    const double t95 = t89*t94;
    const double t96 = p[66]*p[61] - p[64]*p[63];
    const double t97 = t89*t96;
    const double t98 = p[65]*p[63] - p[66]*p[62];
    const double t99 = t89*t98;
    const double t100 = (t95*p[60] + t97*p[59]) + t99*p[58];
    const double t101 = p[68]*p[67];
    const double t102 = 1.0*t101;
    const double t103 = t100*t102;
    const double t104 = p[67]*(p[68]*p[68]);
    const double t105 = 0.5*t104;
    const double t106 = -(t100*t105 + t103*t93);
    const double t107 = t102*(t100*t100);
    const double t108 = (p[58]*p[64] + p[59]*p[65]) + p[60]*p[66];
    const double t109 = t102*(t108*t108);
    const double t110 = t107 + t109;
    const double t111 = t102*t93;
    const double t112 = -(t105*t108 + t108*t111);
    const double t113 = (t106*t99 + t110*t92) + t112*p[64];
    const double t114 = t67*(t65*t65);
    const double t115 = t114 + t70;
    const double t116 = -(t57*t80 + t57*t81);
    const double t117 = (t115*t74 + t116*p[52]) + t64*t82;
    const double t118 = t103*t108;
    const double t119 = (p[68]*p[68]*p[68]);
    const double t120 = (t102*(t93*t93) + 1.0*t104*t93) + 0.33333333333333331*t119*p[67];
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
    const double t170 = (t38*t55 + t47*t85) + t87*p[77];
    const double t171 = t59*((t115*t72 + t116*p[53]) + t62*t82);
    const double t172 = t112*t91 + t139*p[65] - t138*t96;
    const double t173 = t116*t72 + t130*p[53] - t129*t61;
    const double t174 = (p[14]*p[14]);
    const double t175 = (t142*t142);
    const double t176 = (t148*t148);
    const double t177 = (t144*t144);
    const double t178 = (p[26]*p[26]);
    const double t179 = (t106*t97 + t110*t91) + t112*p[65];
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
    const double t200 = (t166*vb[2] + t38*vb[1]) + t40*vb[0];
    const double t201 = 0.78299175603962579*t42;
    const double t202 = t201*x[19];
    const double t203 = 0.090766786886386966*t50;
    const double t204 = 0.56882574370991079*t50;
    const double t205 = 0.43393589511071928*t42;
    const double t206 = t205*t49;
    const double t207 = t55 - ((t202*t49 + t203*x[20]) + (t204*x[19] + t206*x[20]));
    const double t208 = (t155*vb[2] + t47*vb[1]) + t48*vb[0];
    const double t209 = (t155*vb[5] + t47*vb[4]) + t48*vb[3];
    const double t210 = t209*t43;
    const double t211 = t205*x[20];
    const double t212 = -((t45 + t202*t33) + t211*t33);
    const double t213 = (p[76]*vb[0] + p[77]*vb[1]) + p[78]*vb[2];
    const double t214 = (p[76]*vb[3] + p[77]*vb[4]) + p[78]*vb[5];
    const double t215 = -(t54 + t86);
    const double t216 = 0.78299175603962579*t101;
    const double t217 = t216*vb[11];
    const double t218 = 0.43393589511071928*t101;
    const double t219 = t218*vb[12];
    const double t220 = (t95*vb[5] + t97*vb[4]) + t99*vb[3];
    const double t221 = t102*t220;
    const double t222 = t218*x[18];
    const double t223 = t216*x[17];
    const double t224 = 0.090766786886386966*t104;
    const double t225 = 0.56882574370991079*t104;
    const double t226 = t106 - ((t222*t93 + t223*t93) + (t224*x[18] + t225*x[17]));
    const double t227 = (t95*vb[2] + t97*vb[1]) + t99*vb[0];
    const double t228 = (t90*vb[2] + t91*vb[1]) + t92*vb[0];
    const double t229 = t100*t101;
    const double t230 = (t102*t194 + t102*t195) + (0.86787179022143857*t229*x[18] + 1.5659835120792516*t229*x[17]);
    const double t231 = (p[64]*vb[3] + p[65]*vb[4]) + p[66]*vb[5];
    const double t232 = (t103 + t222) + t223;
    const double t233 = (p[64]*vb[0] + p[65]*vb[1]) + p[66]*vb[2];
    const double t234 = t102*t108;
    const double t235 = t105 + t111;
    const double t236 = -((t202 + t211) + t44);
    const double t237 = (t90*vb[5] + t91*vb[4]) + t92*vb[3];
    const double t238 = t102*t237;
    const double t239 = -((t103 + t222) + t223);
    const double t240 = t201*vb[13];
    const double t241 = (t166*vb[5] + t38*vb[4]) + t40*vb[3];
    const double t242 = t241*t43;
    const double t243 = t41*t42;
    const double t244 = (t197*t43 + t198*t43) + (0.86787179022143857*t243*x[20] + 1.5659835120792516*t243*x[19]);
    const double t245 = t205*vb[14];
    const double t246 = (t202 + t211) + t44;
    const double t247 = (t72*vb[4] + t73*vb[5]) + t74*vb[3];
    const double t248 = t59*vb[1];
    const double t249 = (t248*t61 + t60*vb[2]) + t64*vb[0];
    const double t250 = t57*t67;
    const double t251 = t247*t67;
    const double t252 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t253 = 0.43393589511071928*t66;
    const double t254 = t253*x[16];
    const double t255 = 0.78299175603962579*t66;
    const double t256 = t255*x[15];
    const double t257 = -((t254 + t256) + t68);
    const double t258 = t54 + t86;
    const double t259 = t203 + t206;
    const double t260 = t204 + t201*t49;
    const double t261 = -(t105 + t111);
    const double t262 = (t248*p[50] + t73*vb[2]) + t74*vb[0];
    const double t263 = t253*t75;
    const double t264 = 0.090766786886386966*t71;
    const double t265 = 0.56882574370991079*t71;
    const double t266 = t82 - ((t256*t75 + t263*x[16]) + (t264*x[16] + t265*x[15]));
    const double t267 = -((t69 + t254*t57) + t256*t57);
    const double t268 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t269 = -(t80 + t81);
    const double t270 = t224 + t218*t93;
    const double t271 = -((t118 + t108*t222) + t108*t223);
    const double t272 = t225 + t216*t93;
    const double t273 = (1.0/2.0)*(((p[13]*vb[0] + p[14]*vb[1]) + p[15]*vb[2])*((p[13]*vb[0] + p[14]*vb[1]) + p[15]*vb[2]));
    const double t274 = (1.0/2.0)*(((t136*vb[0] + t142*vb[1]) + t157*vb[2])*((t136*vb[0] + t142*vb[1]) + t157*vb[2]));
    const double t275 = (1.0/2.0)*(((p[37]*vb[0] + p[38]*vb[1]) + p[39]*vb[2])*((p[37]*vb[0] + p[38]*vb[1]) + p[39]*vb[2]));
    const double t276 = t262*t57;
    const double t277 = (t60*vb[5] + t62*vb[4]) + t64*vb[3];
    const double t278 = t263 + t264;
    const double t279 = t208*t33;
    const double t280 = (1.0/2.0)*(((t126*vb[0] + t148*vb[1]) + t164*vb[2])*((t126*vb[0] + t148*vb[1]) + t164*vb[2]));
    const double t281 = t255*vb[9];
    const double t282 = t277*t67;
    const double t283 = t65*t66;
    const double t284 = (t191*t67 + t192*t67) + (0.86787179022143857*t283*x[16] + 1.5659835120792516*t283*x[15]);
    const double t285 = t253*vb[10];
    const double t286 = (t254 + t256) + t68;
    const double t287 = (1.0/2.0)*(((p[25]*vb[0] + p[26]*vb[1]) + p[27]*vb[2])*((p[25]*vb[0] + p[26]*vb[1]) + p[27]*vb[2]));
    const double t288 = (1.0/2.0)*(((t134*vb[0] + t144*vb[1]) + t160*vb[2])*((t134*vb[0] + t144*vb[1]) + t160*vb[2]));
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
    y[12] = (t10*t3 + t14*t21) + t25*t32;
    y[13] = (t10*t7 + t18*t21) + t29*t32;
    y[14] = (t10*t5 + t16*t21) + t27*t32;
    y[15] = ((((p[4] + t113*t92) + (t117*t74 + t122*t98)) + ((t125*p[76] + t127*p[44]) + (t127*p[41] + t128*p[43]))) + (((t128*p[41] + t131*p[52]) + (t132*p[31] + t132*p[29])) + ((t133*p[19] + t133*p[17]) + (t135*p[20] + t135*p[17])))) + ((((t137*p[32] + t137*p[29]) + (t140*p[64] + t40*t56)) + ((t48*t88 + t64*t83) + (p[18]*(t25*t25) + p[30]*(t14*t14)))) + p[42]*(t3*t3));
    y[16] = ((((p[5] + t113*t91) + (t117*t72 + t122*t96)) + ((t125*p[77] + t131*p[53]) + (t136*t143 + t136*t154))) + (((t14*t153 + t140*p[65]) + (t141*p[37] + t145*p[20])) + ((t145*p[17] + t146*p[19]) + (t146*p[17] + t147*t3)))) + ((((t149*p[44] + t149*p[41]) + (t150*p[31] + t150*p[29])) + ((t151*p[37] + t152*t29) + (t38*t56 + t47*t88))) + t62*t83);
    y[17] = ((((p[6] + t113*t90) + (t117*t73 + t122*t94)) + ((t125*p[78] + t131*p[54]) + (t140*p[66] + t152*t27))) + (((t155*t88 + t156*p[43]) + (t156*p[41] + t158*p[32])) + ((t158*p[29] + t159*p[31]) + (t159*p[29] + t161*p[20])))) + ((((t161*p[17] + t162*p[13]) + (t163*p[13] + t165*p[44])) + ((t165*p[41] + t166*t56) + (t60*t83 + t14*t16*p[30]))) + t3*t5*p[42]);
    y[18] = ((((p[7] + t167*t38) + (t168*t97 + t169*t62)) + ((t170*t47 + t171*p[50]) + (t172*p[65] + t173*p[53]))) + (((t174*p[19] + t174*p[17]) + (t175*p[32] + t175*p[29])) + ((t176*p[44] + t176*p[41]) + (t177*p[20] + t177*p[17])))) + ((((t178*p[31] + t178*p[29]) + (t179*t91 + t180*p[43])) + ((t180*p[41] + t181*p[77]) + (p[18]*(t29*t29) + p[30]*(t18*t18)))) + p[42]*(t7*t7));
    y[19] = ((((p[8] + t141*p[39]) + (t143*t157 + t147*t5)) + ((t151*p[39] + t153*t16) + (t154*t157 + t155*t170))) + (((t162*p[14] + t163*p[14]) + (t166*t167 + t168*t95)) + ((t169*t60 + t171*p[51]) + (t172*p[66] + t173*p[54])))) + ((((t179*t90 + t181*p[78]) + (t182*p[31] + t182*p[29])) + ((t183*p[44] + t183*p[41]) + (t184*p[20] + t184*p[17]))) + t27*t29*p[18]);
    y[20] = ((((p[9] + t155*((t155*t85 + t166*t55) + t87*p[78])) + (t166*(t155*t55 + t166*t53 - t45*p[78]) + t185*p[44])) + ((t185*p[41] + t186*p[43]) + (t186*p[41] + t187*p[19]))) + (((t187*p[17] + t188*p[32]) + (t188*p[29] + t189*p[31])) + ((t189*p[29] + t190*p[20]) + (t190*p[17] + t60*(t60*t79 + t73*t82 - t69*p[54]))))) + ((((t73*((t115*t73 + t116*p[54]) + t60*t82) + t90*((t106*t95 + t110*t90) + t112*p[66])) + (t95*(t106*t90 + t121*t95 - t118*p[66]) + p[18]*(t27*t27))) + ((p[30]*(t16*t16) + p[42]*(t5*t5)) + (p[54]*(t116*t73 + t130*p[54] - t129*t58) + p[66]*(t112*t90 + t139*p[66] - t138*t94)))) + p[78]*(t124*p[78] + t155*t87 - t123*t34));
    y[21] = t193;
    y[22] = t196;
    y[23] = t199;
    y[24] = 2*(x[15] - x[16]);
    y[25] = 2*(x[17] - x[18]);
    y[26] = 2*(x[19] - x[20]);
    y[27] = (((((t193 + t196) + (t199 + t273*p[19])) + ((t273*p[17] + t274*p[32]) + (t274*p[29] + t275*p[43]))) + (((t275*p[41] + t280*p[44]) + (t280*p[41] + t287*p[31])) + ((t287*p[29] + t288*p[20]) + (t288*p[17] + (1.0/2.0)*t200*(((t200*t53 + t207*t208) + (t210*t33 + t212*t213)) + t214*t215))))) + (((((1.0/2.0)*t208*((t200*t207 + t208*(t244 + t85)) + (t213*t87 + t214*t246) - ((t240*t33 + t242*t33) + t245*t33)) + (1.0/2.0)*t209*((t210 + t213*t236) + t200*t33*t43)) + ((1.0/2.0)*t213*(((t200*t212 + t208*t87) + (t209*t236 + t213*(t124 + t244))) + ((t241*t258 + t259*vb[14]) + t260*vb[13])) + (1.0/2.0)*t214*((t200*t215 + t208*t246) + t214*t43))) + (((1.0/2.0)*t220*((t217 + t219) + (t221 + t233*t235) - t228*t234) + (1.0/2.0)*t227*(((t108*t238 + t121*t227) + (t226*t228 + t231*t261)) + t233*t271)) + ((1.0/2.0)*t228*((t112*t233 + t226*t227) + (t228*(t110 + t230) + t231*t232) - ((t108*t217 + t108*t219) + t108*t221)) + (1.0/2.0)*t231*((t102*t231 + t227*t261) + t228*t232)))) + ((((1.0/2.0)*t233*(((t112*t228 + t220*t235) + (t227*t271 + t233*(t139 + t230))) + ((t237*t239 + t270*vb[12]) + t272*vb[11])) + (1.0/2.0)*t237*((t238 + t227*t234) + t233*t239)) + ((1.0/2.0)*t241*((t240 + t242) + (t245 + t213*t258) - t279*t43) + (1.0/2.0)*t247*((t251 + t249*t250) + t252*t257))) + (((1.0/2.0)*t249*(((t249*t79 + t251*t57) + (t252*t267 + t262*t266)) + t268*t269) + (1.0/2.0)*t252*(((t116*t262 + t247*t257) + (t249*t267 + t252*(t130 + t284))) + ((t277*t289 + t278*vb[10]) + t290*vb[9]))) + ((1.0/2.0)*t262*((t116*t252 + t249*t266) + (t262*(t115 + t284) + t268*t286) - ((t281*t57 + t282*t57) + t285*t57)) + (1.0/2.0)*t268*((t249*t269 + t262*t286) + t268*t67)))))) + ((((((1.0/2.0)*t277*((t281 + t282) + (t285 + t252*t289) - t250*t262) + (1.0/2.0)*p[18]*(t30*t30)) + ((1.0/2.0)*p[30]*(t19*t19) + (1.0/2.0)*p[42]*(t8*t8))) + (((1.0/2.0)*p[16]*(t31*t31) + (1.0/2.0)*p[28]*(t20*t20)) + ((1.0/2.0)*p[40]*(t9*t9) + (1.0/2.0)*vb[9]*((t252*t290 + t255*t277) + t67*vb[9] - t255*t276)))) + ((((1.0/2.0)*vb[10]*((t252*t278 + t253*t277) + t67*vb[10] - t253*t276) + (1.0/2.0)*vb[11]*((t102*vb[11] + t216*t220) + t233*t272 - t216*t291)) + ((1.0/2.0)*vb[12]*((t102*vb[12] + t218*t220) + t233*t270 - t218*t291) + (1.0/2.0)*vb[13]*((t201*t241 + t213*t260) + t43*vb[13] - t201*t279))) + (((1.0/2.0)*vb[14]*((t205*t241 + t213*t259) + t43*vb[14] - t205*t279) + (1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4])) + ((1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5]) + (1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]))))) + (((1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0])) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1])));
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
