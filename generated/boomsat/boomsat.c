/* boomsat.c -- equations of motion of the flexible spacecraft model "boomsat" (C99)
 *
 * generated -- do not edit
 * generator:   "flexmex 0.1.0"
 * template:    model.c.j2
 * source:      "configs/boomsat.toml"
 * sha256:      "ad52e619961da436cf995c8f9b5a1086834ecf9f23f8c049bcf42343a63c3a41"
 * description: "Small satellite, 3 orthogonal single-gimbal CMGs (as smallsat_cmg), a 2 m magnetometer boom with a 0.5 kg tip body (two planes), a two-plane solar-array mast and a stepped antenna boom (flexmex issue 10 reference)"
 *
 * boomsat_prepare_ computes every parameter-only quantity of the equations of motion into
 * pd: the coefficients of the state monomials of Phi's entries, of pbar - p0 and of xdot, and
 * the parameter-only part of the structured LDL^T factorization of Phi (D's pivots, L, and the
 * parameter-only part of the Schur update S = R - C D^-1 C^T).  boomsat_rhs_core_ and
 * boomsat_vbar_core_ then evaluate, from (x, u, pd), the state-dependent entries of Phi and
 * b = pbar - p0, the rest of the factorization (one check per pivot), the substitutions and
 * xdot, as one straight-line body each (one common-subexpression elimination across all of
 * it).  boomsat_rhs_direct_ is the same computation from (x, u, p) with nothing hoisted,
 * for boomsat_rhs.  Energy, power and outputs use prepare + the velocities, then their own
 * expressions of (x, u, p, vbar).  See boomsat.h.
 */
#include <math.h>

#include "boomsat.h"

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
void boomsat_sincos_(double x, double *restrict sn, double *restrict cs)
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
 * own_trig): the same operations as boomsat_sincos_ lane by lane, so the same bits, written
 * as loops over four lanes with selects that gcc -O2 turns into vector chains (-march=native:
 * AVX2) instead of four scalar chains.  If any lane is outside |x| <= 2^20 (or NaN), each lane
 * goes through boomsat_sincos_.  Not inlined: a call of its own was faster in the RK4 loop
 * than inlined copies (README, Basilisk section, Session 9 branch step). */
static
#if defined(__GNUC__)
__attribute__((noinline, unused))  /* unused: a model without two state angles has no call */
#endif
void boomsat_sincos4_(const double *restrict x, double *restrict sn, double *restrict cs)
{
    double y[4], lo[4], s[4], c[4];
    unsigned q[4];
    int i, out = 0;
    for (i = 0; i < 4; ++i)
        out |= !(fabs(x[i]) <= 0x1p20);
    if (out) {
        for (i = 0; i < 4; ++i)
            boomsat_sincos_(x[i], &sn[i], &cs[i]);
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
/* work layout: prepared parameters pd (BOOMSAT_NPD) or packed Phi (BOOMSAT_NSLOT_), then vbar (BOOMSAT_NV) */
#define BOOMSAT_NSLOT_ 110
#define BOOMSAT_NWORK0_ (BOOMSAT_NPD > BOOMSAT_NSLOT_ ? BOOMSAT_NPD : BOOMSAT_NSLOT_)
/* pd layout: read by both prepared functions [0, BOOMSAT_PD_RHS_), only by rhs_prepared
 * [BOOMSAT_PD_RHS_, BOOMSAT_PD_NONE_), by neither [BOOMSAT_PD_NONE_, BOOMSAT_PD_VEL_), only by
 * velocities_prepared [BOOMSAT_PD_VEL_, BOOMSAT_NPD) */
#define BOOMSAT_PD_RHS_ 387
#define BOOMSAT_PD_NONE_ 592
#define BOOMSAT_PD_VEL_ 592

const char *const boomsat_state_names[BOOMSAT_NX] = {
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
    "h_nu_1_3",
    "h_nu_1_4",
    "h_nu_2_1",
    "h_nu_2_2",
    "h_nu_2_3",
    "h_nu_2_4",
    "h_nu_3_1",
    "h_nu_3_2",
    "nu_1_1",
    "nu_1_2",
    "nu_1_3",
    "nu_1_4",
    "nu_2_1",
    "nu_2_2",
    "nu_2_3",
    "nu_2_4",
    "nu_3_1",
    "nu_3_2",
    "q_0",
    "q_1",
    "q_2",
    "q_3"
};

const char *const boomsat_input_names[BOOMSAT_NU] = {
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

const char *const boomsat_param_names[BOOMSAT_NP] = {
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
    "EI_n_1",
    "m_tip_1",
    "J_tip_1_xx",
    "J_tip_1_xy",
    "J_tip_1_xz",
    "J_tip_1_yy",
    "J_tip_1_yz",
    "J_tip_1_zz",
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
    "EI_n_2",
    "b_3_x",
    "b_3_y",
    "b_3_z",
    "r0_3_x",
    "r0_3_y",
    "r0_3_z",
    "n_3_x",
    "n_3_y",
    "n_3_z",
    "l_3",
    "rho_3_1",
    "EI_3_1",
    "rho_3_2",
    "EI_3_2",
    "rho_3_3",
    "EI_3_3"
};

const char *const boomsat_velocity_names[BOOMSAT_NV] = {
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
    "mu_1_3",
    "mu_1_4",
    "mu_2_1",
    "mu_2_2",
    "mu_2_3",
    "mu_2_4",
    "mu_3_1",
    "mu_3_2"
};

const char *const boomsat_output_names[BOOMSAT_NY] = {
    "omega_x",
    "omega_y",
    "omega_z",
    "delta_dot_1",
    "delta_dot_2",
    "delta_dot_3",
    "mu_1_1",
    "mu_1_2",
    "mu_1_3",
    "mu_1_4",
    "mu_2_1",
    "mu_2_2",
    "mu_2_3",
    "mu_2_4",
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
    "w_tip_n_1",
    "w_tip_n_2",
    "E"
};

/* the spacecraft file's numbers, one assignment each: not a loop over a constant array, which
 * GCC 12.2 with -march=native on AVX-512 Intel hosts vectorised wrong (the constant {1, 1, 0, 0}
 * stored as four 1.0; README "Runtime and control laws") */
void boomsat_default_params(double *restrict p)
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
    p[46] = 0.0;     /* b_1_x */
    p[47] = 0.0;     /* b_1_y */
    p[48] = 0.5;     /* b_1_z */
    p[49] = 0.0;     /* r0_1_x */
    p[50] = 0.0;     /* r0_1_y */
    p[51] = 2.0;     /* r0_1_z */
    p[52] = 1.0;     /* n_1_x */
    p[53] = 0.0;     /* n_1_y */
    p[54] = 0.0;     /* n_1_z */
    p[55] = 0.3;     /* rho_1 */
    p[56] = 2.0;     /* l_1 */
    p[57] = 200.0;     /* EI_1 */
    p[58] = 200.0;     /* EI_n_1 */
    p[59] = 0.5;     /* m_tip_1 */
    p[60] = 0.0002;     /* J_tip_1_xx */
    p[61] = 0.0;     /* J_tip_1_xy */
    p[62] = 0.0;     /* J_tip_1_xz */
    p[63] = 0.0002;     /* J_tip_1_yy */
    p[64] = 0.0;     /* J_tip_1_yz */
    p[65] = 0.00015;     /* J_tip_1_zz */
    p[66] = 0.0;     /* b_2_x */
    p[67] = -0.5;     /* b_2_y */
    p[68] = 0.0;     /* b_2_z */
    p[69] = 0.0;     /* r0_2_x */
    p[70] = -1.5;     /* r0_2_y */
    p[71] = 0.0;     /* r0_2_z */
    p[72] = 1.0;     /* n_2_x */
    p[73] = 0.0;     /* n_2_y */
    p[74] = 0.0;     /* n_2_z */
    p[75] = 1.2;     /* rho_2 */
    p[76] = 1.5;     /* l_2 */
    p[77] = 30.0;     /* EI_2 */
    p[78] = 120.0;     /* EI_n_2 */
    p[79] = 0.5;     /* b_3_x */
    p[80] = 0.0;     /* b_3_y */
    p[81] = 0.0;     /* b_3_z */
    p[82] = 1.5;     /* r0_3_x */
    p[83] = 0.0;     /* r0_3_y */
    p[84] = 0.0;     /* r0_3_z */
    p[85] = 0.0;     /* n_3_x */
    p[86] = 0.0;     /* n_3_y */
    p[87] = 1.0;     /* n_3_z */
    p[88] = 1.5;     /* l_3 */
    p[89] = 0.8;     /* rho_3_1 */
    p[90] = 80.0;     /* EI_3_1 */
    p[91] = 0.5;     /* rho_3_2 */
    p[92] = 40.0;     /* EI_3_2 */
    p[93] = 0.3;     /* rho_3_3 */
    p[94] = 15.0;     /* EI_3_3 */
}

/* 1 if every a[i] is finite: a*0.0 is 0 for finite a, NaN for NaN and +-Inf (branch-free) */
static int boomsat_finite_(const double *restrict a, int n)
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

/* part 1 of 5 of boomsat_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int boomsat_prepare_0_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a0 = p[19] + p[17];
    if (!(a0 > 0.0) || !isfinite(a0)) return 2;
    const double a1 = p[31] + p[29];
    if (!(a1 > 0.0) || !isfinite(a1)) return 2;
    const double a2 = p[43] + p[41];
    if (!(a2 > 0.0) || !isfinite(a2)) return 2;
    pd[159] = p[59];
    pd[387] = p[10];
    pd[389] = p[22];
    pd[391] = p[34];
    pd[393] = p[11];
    pd[395] = p[23];
    pd[397] = p[35];
    pd[399] = p[12];
    pd[401] = p[24];
    pd[403] = p[36];
    pd[405] = p[21];
    pd[406] = p[18];
    pd[407] = p[16];
    pd[409] = p[33];
    pd[410] = p[30];
    pd[411] = p[28];
    pd[413] = p[45];
    pd[414] = p[42];
    pd[415] = p[40];
    pd[419] = p[52];
    pd[420] = p[53];
    pd[421] = p[54];
    pd[481] = p[72];
    pd[482] = p[73];
    pd[483] = p[74];
    pd[547] = p[85];
    pd[548] = p[86];
    pd[549] = p[87];
    const double a3 = p[47] + p[50];
    wk[0] = a3;
    pd[0] = a3;
    const double a4 = 2*p[53];
    wk[1] = a4;
    pd[1] = a4;
    const double a5 = p[48] + p[51];
    wk[2] = a5;
    pd[3] = a5;
    const double a6 = 2*p[54];
    wk[3] = a6;
    pd[4] = a6;
    const double a7 = p[46] + p[49];
    wk[4] = a7;
    pd[6] = a7;
    const double a8 = 2*p[52];
    wk[5] = a8;
    pd[7] = a8;
    const double a9 = p[16]*p[21];
    pd[349] = a9*p[10];
    pd[360] = a9*p[11];
    pd[371] = a9*p[12];
    const double a10 = p[28]*p[33];
    pd[351] = a10*p[22];
    pd[362] = a10*p[23];
    pd[373] = a10*p[24];
    const double a11 = p[40]*p[45];
    pd[353] = a11*p[34];
    pd[364] = a11*p[35];
    pd[375] = a11*p[36];
    const double a12 = 1.0/a2;
    wk[6] = a12;
    pd[384] = a12;
    const double a13 = 1.0/a1;
    wk[7] = a13;
    pd[385] = a13;
    const double a14 = 1.0/a0;
    wk[8] = a14;
    pd[386] = a14;
    const double a15 = p[20] + p[17];
    wk[9] = a15;
    pd[408] = a15;
    const double a16 = p[32] + p[29];
    wk[10] = a16;
    pd[412] = a16;
    const double a17 = p[44] + p[41];
    wk[11] = a17;
    pd[416] = a17;
    const double a18 = p[56]*p[55];
    wk[12] = a18;
    pd[428] = 2.0*a18;
    pd[444] = 0.39149587801981289*a18;
    pd[460] = 0.21696794755535964*a18;
    const double a19 = 0.5*p[55];
    wk[13] = a19;
    pd[443] = a19*p[56];
    const double a20 = p[76]*p[75];
    wk[14] = a20;
    pd[490] = 2.0*a20;
    pd[506] = 0.39149587801981289*a20;
    pd[522] = 0.21696794755535964*a20;
    const double a21 = 0.5*p[75];
    wk[15] = a21;
    pd[505] = a21*p[76];
    const double a22 = 1.0*p[75];
    wk[16] = a22;
    const double a23 = a22*p[76];
    wk[17] = a23;
    const double a24 = a23;
    if (!(a24 > 0.0) || !isfinite(a24)) return 2;
    const double a25 = a23;
    if (!(a25 > 0.0) || !isfinite(a25)) return 2;
    const double a26 = a23;
    if (!(a26 > 0.0) || !isfinite(a26)) return 2;
    const double a27 = a23;
    if (!(a27 > 0.0) || !isfinite(a27)) return 2;
    pd[479] = a23;
    const double a28 = a22*p[69];
    wk[18] = a28;
    pd[41] = a28;
    const double a29 = a22*p[70];
    wk[19] = a29;
    pd[43] = a29;
    const double a30 = a22*p[71];
    wk[20] = a30;
    pd[45] = a30;
    const double a31 = 1.0/a24;
    wk[21] = a31;
    pd[46] = a31;
    const double a32 = 1.0/a25;
    wk[22] = a32;
    pd[50] = a32;
    const double a33 = 1.0/a26;
    pd[54] = a33;
    const double a34 = 1.0/a27;
    pd[58] = a34;
    const double a35 = p[31]*p[27] + p[29]*p[27];
    wk[23] = a35;
    const double a36 = a35*a13;
    wk[24] = a36;
    pd[378] = a36;
    const double a37 = 1.0*p[55];
    wk[25] = a37;
    const double a38 = a37*p[56];
    wk[26] = a38;
    pd[417] = a38;
    const double a39 = 0.78299175603962579*a18;
    wk[27] = a39;
    const double a40 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    wk[28] = a40;
    pd[418] = a39*a40;
    const double a41 = a39*p[52];
    wk[29] = a41;
    pd[439] = a41;
    const double a42 = a39*p[53];
    wk[30] = a42;
    pd[440] = a42;
    const double a43 = a39*p[54];
    wk[31] = a43;
    pd[441] = a43;
    const double a44 = 1.5659835120792516*a40;
    wk[32] = a44;
    pd[462] = a18*a44;
    const double a45 = 0.86787179022143857*a40;
    wk[33] = a45;
    pd[471] = a18*a45;
    const double a46 = 0.78299175603962579*p[55];
    wk[34] = a46;
    const double a47 = a46*p[49];
    wk[35] = a47;
    pd[430] = a47;
    const double a48 = a46*p[51];
    wk[36] = a48;
    pd[432] = a48;
    const double a49 = p[50]*p[55];
    wk[37] = a49;
    const double a50 = 0.78299175603962579*a49;
    wk[38] = a50;
    pd[431] = a50;
    const double a51 = 0.43393589511071928*a49;
    wk[39] = a51;
    pd[451] = a51;
    const double a52 = 1.0/p[56];
    wk[40] = a52;
    const double a53 = a52*p[49];
    wk[41] = a53;
    pd[433] = a53;
    const double a54 = a52*p[50];
    wk[42] = a54;
    pd[434] = a54;
    const double a55 = a52*p[51];
    wk[43] = a55;
    pd[435] = a55;
    const double a56 = 0.43393589511071928*a18;
    wk[44] = a56;
    const double a57 = a56*a40;
    wk[45] = a57;
    pd[445] = a57;
    const double a58 = a56*p[52];
    wk[46] = a58;
    pd[456] = a58;
    const double a59 = a56*p[53];
    wk[47] = a59;
    pd[457] = a59;
    const double a60 = a56*p[54];
    wk[48] = a60;
    pd[458] = a60;
    const double a61 = 0.43393589511071928*p[55];
    wk[49] = a61;
    const double a62 = a61*p[49];
    wk[50] = a62;
    pd[450] = a62;
    const double a63 = a61*p[51];
    wk[51] = a63;
    pd[452] = a63;
    const double a64 = 0.78299175603962579*a20;
    wk[52] = a64;
    const double a65 = (p[66]*p[72] + p[67]*p[73]) + p[68]*p[74];
    wk[53] = a65;
    pd[480] = a64*a65;
    const double a66 = a64*p[72];
    wk[54] = a66;
    pd[501] = a66;
    const double a67 = a66;
    wk[55] = a67;
    pd[68] = a67;
    const double a68 = a67*a33;
    wk[56] = a68;
    pd[322] = a68;
    const double a69 = a64*p[73];
    wk[57] = a69;
    pd[502] = a69;
    const double a70 = a69;
    wk[58] = a70;
    pd[106] = a70;
    const double a71 = a70*a33;
    wk[59] = a71;
    pd[332] = a71;
    const double a72 = a64*p[74];
    wk[60] = a72;
    pd[503] = a72;
    const double a73 = a72;
    wk[61] = a73;
    pd[137] = a73;
    const double a74 = a73*a33;
    wk[62] = a74;
    pd[343] = a74;
    const double a75 = a20*a65;
    pd[524] = 1.5659835120792516*a75;
    pd[533] = 0.86787179022143857*a75;
    const double a76 = 0.78299175603962579*p[75];
    wk[63] = a76;
    const double a77 = a76*p[69];
    wk[64] = a77;
    pd[492] = a77;
    const double a78 = a76*p[70];
    wk[65] = a78;
    pd[493] = a78;
    const double a79 = a76*p[71];
    wk[66] = a79;
    pd[494] = a79;
    const double a80 = 1.0/p[76];
    wk[67] = a80;
    const double a81 = a80*p[69];
    wk[68] = a81;
    pd[495] = a81;
    const double a82 = a80*p[70];
    wk[69] = a82;
    pd[496] = a82;
    const double a83 = a80*p[71];
    wk[70] = a83;
    pd[497] = a83;
    const double a84 = 0.43393589511071928*a20;
    wk[71] = a84;
    const double a85 = a84*a65;
    wk[72] = a85;
    pd[507] = a85;
    const double a86 = a84*p[72];
    wk[73] = a86;
    pd[518] = a86;
    const double a87 = a86;
    wk[74] = a87;
    pd[69] = a87;
    const double a88 = a87*a34;
    wk[75] = a88;
    pd[323] = a88;
    const double a89 = a84*p[73];
    wk[76] = a89;
    pd[519] = a89;
    const double a90 = a89;
    wk[77] = a90;
    pd[107] = a90;
    const double a91 = a90*a34;
    wk[78] = a91;
    pd[333] = a91;
    const double a92 = a84*p[74];
    wk[79] = a92;
    pd[520] = a92;
    const double a93 = a92;
    wk[80] = a93;
    pd[138] = a93;
    const double a94 = a93*a34;
    wk[81] = a94;
    pd[344] = a94;
    const double a95 = 0.43393589511071928*p[75];
    wk[82] = a95;
    const double a96 = a95*p[69];
    wk[83] = a96;
    pd[512] = a96;
    const double a97 = a95*p[70];
    wk[84] = a97;
    pd[513] = a97;
    const double a98 = a95*p[71];
    wk[85] = a98;
    pd[514] = a98;
    const double a99 = 1.0/p[88];
    wk[86] = a99;
    const double a100 = a99*p[82];
    wk[87] = a100;
    pd[559] = a100;
    const double a101 = a99*p[83];
    wk[88] = a101;
    pd[560] = a101;
    const double a102 = a99*p[84];
    wk[89] = a102;
    pd[561] = a102;
    const double a103 = p[86]*p[84] - p[87]*p[83];
    wk[90] = a103;
    const double a104 = a103*a99;
    wk[91] = a104;
    pd[544] = a104;
    const double a105 = (p[88]*p[88]*p[88]);
    wk[92] = a105;
    const double a106 = 1.0/a105;
    pd[568] = a106*(19.50505235373857*p[90] - (18.559824111706725*p[92] + 0.94522824203184619*p[94]));
    pd[569] = a106*((0.033259274417830817*p[94] + 1.3895627047255936*p[92]) + 10.939541389182766*p[90]);
    pd[589] = a106*((185.20805640046819*p[90] + 273.31304139900072*p[92]) + 26.997720713902144*p[94]);
    const double a107 = a23*(p[72]*p[72]);
    wk[93] = a107;
    const double a108 = a22*a80;
    wk[94] = a108;
    const double a109 = a108*(p[69]*p[69]);
    pd[166] = a107 + a109;
    const double a110 = a23*(p[73]*p[73]);
    wk[95] = a110;
    const double a111 = a108*(p[70]*p[70]);
    wk[96] = a111;
    pd[244] = a110 + a111;
    const double a112 = a23*(p[74]*p[74]);
    wk[97] = a112;
    const double a113 = a108*(p[71]*p[71]);
    pd[296] = a112 + a113;
    const double a114 = a23*p[73];
    wk[98] = a114;
    const double a115 = a114*p[72];
    wk[99] = a115;
    const double a116 = a82*a28;
    wk[100] = a116;
    pd[186] = a115 + a116;
    const double a117 = a23*p[74];
    wk[101] = a117;
    const double a118 = a117*p[72];
    wk[102] = a118;
    const double a119 = a81*a30;
    wk[103] = a119;
    pd[212] = a118 + a119;
    const double a120 = a82*a30;
    wk[104] = a120;
    const double a121 = a120 + a117*p[73];
    wk[105] = a121;
    pd[264] = a121;
    const double a122 = p[15]*p[11];
    wk[106] = a122;
    const double a123 = p[14]*p[12];
    wk[107] = a123;
    const double a124 = a122 - a123;
    pd[350] = a9*a124;
    pd[388] = a124;
    const double a125 = p[27]*p[23];
    wk[108] = a125;
    const double a126 = p[26]*p[24];
    wk[109] = a126;
    const double a127 = a125 - a126;
    pd[352] = a10*a127;
    pd[390] = a127;
    const double a128 = p[39]*p[35];
    wk[110] = a128;
    const double a129 = p[38]*p[36];
    wk[111] = a129;
    const double a130 = a128 - a129;
    pd[354] = a11*a130;
    pd[392] = a130;
    const double a131 = p[17]*p[13];
    wk[112] = a131;
    const double a132 = a131 + p[19]*p[13];
    wk[113] = a132;
    const double a133 = a132*a14;
    wk[114] = a133;
    pd[355] = a133;
    const double a134 = p[41]*p[37];
    wk[115] = a134;
    const double a135 = a134 + p[43]*p[37];
    wk[116] = a135;
    const double a136 = a135*a12;
    wk[117] = a136;
    pd[357] = a136;
    const double a137 = p[13]*p[12];
    wk[118] = a137;
    const double a138 = p[15]*p[10];
    wk[119] = a138;
    const double a139 = a137 - a138;
    pd[361] = a9*a139;
    pd[394] = a139;
    const double a140 = p[25]*p[24];
    wk[120] = a140;
    const double a141 = p[27]*p[22];
    wk[121] = a141;
    const double a142 = a140 - a141;
    pd[363] = a10*a142;
    pd[396] = a142;
    const double a143 = p[37]*p[36];
    wk[122] = a143;
    const double a144 = p[39]*p[34];
    wk[123] = a144;
    const double a145 = a143 - a144;
    pd[365] = a11*a145;
    pd[398] = a145;
    const double a146 = p[14]*p[10];
    wk[124] = a146;
    const double a147 = p[13]*p[11];
    wk[125] = a147;
    const double a148 = a146 - a147;
    pd[372] = a9*a148;
    pd[400] = a148;
    const double a149 = p[26]*p[22];
    wk[126] = a149;
    const double a150 = p[25]*p[23];
    wk[127] = a150;
    const double a151 = a149 - a150;
    pd[374] = a10*a151;
    pd[402] = a151;
    const double a152 = p[38]*p[34];
    wk[128] = a152;
    const double a153 = p[37]*p[35];
    wk[129] = a153;
    const double a154 = a152 - a153;
    pd[376] = a11*a154;
    pd[404] = a154;
    const double a155 = p[19]*p[15];
    wk[130] = a155;
    const double a156 = a155 + p[17]*p[15];
    wk[131] = a156;
    const double a157 = a156*a14;
    wk[132] = a157;
    pd[377] = a157;
    const double a158 = p[43]*p[39];
    wk[133] = a158;
    const double a159 = a158 + p[41]*p[39];
    wk[134] = a159;
    const double a160 = a159*a12;
    wk[135] = a160;
    pd[379] = a160;
    const double a161 = (p[56]*p[56]*p[56]);
    wk[136] = a161;
    const double a162 = 1.0/a161;
    const double a163 = 12.362363368326191*a162;
    pd[442] = a163*p[57];
    pd[469] = a163*p[58];
    const double a164 = 485.51881851337106*a162;
    pd[459] = a164*p[57];
    pd[478] = a164*p[58];
    const double a165 = (p[76]*p[76]*p[76]);
    wk[137] = a165;
    const double a166 = 1.0/a165;
    const double a167 = 12.362363368326191*a166;
    pd[504] = a167*p[77];
    pd[531] = a167*p[78];
    const double a168 = 485.51881851337106*a166;
    pd[521] = a168*p[77];
    pd[540] = a168*p[78];
    const double a169 = p[87]*p[82];
    wk[138] = a169;
    const double a170 = a169 - p[85]*p[84];
    wk[139] = a170;
    const double a171 = a99*a170;
    wk[140] = a171;
    pd[545] = a171;
    const double a172 = p[85]*p[83];
    wk[141] = a172;
    const double a173 = a172 - p[86]*p[82];
    wk[142] = a173;
    const double a174 = a99*a173;
    wk[143] = a174;
    pd[546] = a174;
    const double a175 = p[88]*p[91];
    wk[144] = a175;
    const double a176 = p[88]*p[89];
    wk[145] = a176;
    const double a177 = p[88]*p[93];
    wk[146] = a177;
    pd[552] = (0.51607605185394911*a175 + 0.036403838490115595*a176) + 1.4475201096559354*a177;
    pd[576] = (0.5671155340171099*a177 + 0.47828763510652006*a176) + 0.95459683087637004*a175;
    const double a178 = (0.25803802592697456*a175 + 0.018201919245057797*a176) + 0.72376005482796768*a177;
    wk[147] = a178;
    const double a179 = a178;
    if (!(a179 > 0.0) || !isfinite(a179)) return 2;
    const double a180 = 1.0/a179;
    wk[148] = a180;
    pd[383] = a180;
    const double a181 = 0.13065529613994337*a176 + 0.60799151431152354*a175 - 0.73864681045146696*a177;
    wk[149] = a181;
    pd[550] = a181;
    const double a182 = 0.065327648069971683*a176 + 0.30399575715576177*a175 - 0.36932340522573348*a177;
    wk[150] = a182;
    const double a183 = a182*a180;
    pd[315] = a183;
    const double a184 = (0.28355776700855495*a177 + 0.23914381755326003*a176) + 0.47729841543818502*a175;
    wk[151] = a184;
    const double a185 = a184 - a182*a183;
    if (!(a185 > 0.0) || !isfinite(a185)) return 2;
    const double a186 = 1.0/a185;
    wk[152] = a186;
    pd[382] = a186;
    const double a187 = p[72]*p[70];
    const double a188 = a76*a187;
    const double a189 = p[73]*p[69];
    const double a190 = a76*a189;
    pd[75] = a188 - a190;
    pd[94] = a190 - a188;
    const double a191 = a187*a95;
    const double a192 = a189*a95;
    pd[76] = a191 - a192;
    pd[95] = a192 - a191;
    const double a193 = a187 - a189;
    wk[153] = a193;
    const double a194 = 2.0*p[75];
    wk[154] = a194;
    pd[301] = a193*a194*p[74];
    const double a195 = a113 + a108*(a193*a193);
    wk[155] = a195;
    pd[308] = a195;
    const double a196 = a193*a80;
    wk[156] = a196;
    pd[489] = a196;
    const double a197 = a76*a193;
    wk[157] = a197;
    pd[530] = a197;
    const double a198 = a197;
    wk[158] = a198;
    pd[135] = a198;
    const double a199 = a198*a31;
    wk[159] = a199;
    pd[341] = a199;
    const double a200 = a193*a95;
    wk[160] = a200;
    pd[539] = a200;
    const double a201 = a200;
    wk[161] = a201;
    pd[136] = a201;
    const double a202 = a201*a32;
    wk[162] = a202;
    pd[342] = a202;
    const double a203 = p[73]*p[71];
    wk[163] = a203;
    const double a204 = p[74]*p[70];
    wk[164] = a204;
    const double a205 = a203 - a204;
    wk[165] = a205;
    pd[171] = a205*a194*p[72];
    const double a206 = a109 + a108*(a205*a205);
    wk[166] = a206;
    pd[178] = a206;
    const double a207 = a205*a80;
    wk[167] = a207;
    pd[487] = a207;
    const double a208 = a205*a76;
    wk[168] = a208;
    pd[528] = a208;
    const double a209 = a208;
    wk[169] = a209;
    pd[66] = a209;
    const double a210 = a209*a31;
    wk[170] = a210;
    pd[320] = a210;
    const double a211 = a205*a95;
    wk[171] = a211;
    pd[537] = a211;
    return 0;
}

/* part 2 of 5 of boomsat_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int boomsat_prepare_1_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a4 = wk[1];
    const double a6 = wk[3];
    const double a8 = wk[5];
    const double a12 = wk[6];
    const double a13 = wk[7];
    const double a14 = wk[8];
    const double a18 = wk[12];
    const double a20 = wk[14];
    const double a22 = wk[16];
    const double a31 = wk[21];
    const double a32 = wk[22];
    const double a37 = wk[25];
    const double a38 = wk[26];
    const double a39 = wk[27];
    const double a46 = wk[34];
    const double a52 = wk[40];
    const double a53 = wk[41];
    const double a54 = wk[42];
    const double a55 = wk[43];
    const double a56 = wk[44];
    const double a61 = wk[49];
    const double a64 = wk[52];
    const double a65 = wk[53];
    const double a76 = wk[63];
    const double a77 = wk[64];
    const double a78 = wk[65];
    const double a79 = wk[66];
    const double a80 = wk[67];
    const double a81 = wk[68];
    const double a82 = wk[69];
    const double a83 = wk[70];
    const double a84 = wk[71];
    const double a95 = wk[82];
    const double a96 = wk[83];
    const double a97 = wk[84];
    const double a98 = wk[85];
    const double a99 = wk[86];
    const double a100 = wk[87];
    const double a101 = wk[88];
    const double a102 = wk[89];
    const double a104 = wk[91];
    const double a108 = wk[94];
    const double a111 = wk[96];
    const double a116 = wk[100];
    const double a119 = wk[103];
    const double a120 = wk[104];
    const double a169 = wk[138];
    const double a171 = wk[140];
    const double a172 = wk[141];
    const double a174 = wk[143];
    const double a175 = wk[144];
    const double a176 = wk[145];
    const double a177 = wk[146];
    const double a178 = wk[147];
    const double a180 = wk[148];
    const double a181 = wk[149];
    const double a182 = wk[150];
    const double a184 = wk[151];
    const double a186 = wk[152];
    const double a193 = wk[153];
    const double a194 = wk[154];
    const double a196 = wk[156];
    const double a203 = wk[163];
    const double a204 = wk[164];
    const double a205 = wk[165];
    const double a207 = wk[167];
    const double a211 = wk[171];
    const double a212 = a211;
    wk[172] = a212;
    pd[67] = a212;
    const double a213 = a212*a32;
    wk[173] = a213;
    pd[321] = a213;
    const double a214 = a77*a196;
    const double a215 = a207*a79;
    pd[90] = a214 - a215;
    pd[129] = a215 - a214;
    const double a216 = a96*a196;
    const double a217 = a207*a98;
    pd[91] = a216 - a217;
    pd[130] = a217 - a216;
    const double a218 = a203*a76;
    const double a219 = a204*a76;
    pd[117] = a218 - a219;
    pd[142] = a219 - a218;
    const double a220 = a203*a95;
    const double a221 = a204*a95;
    pd[118] = a220 - a221;
    pd[143] = a221 - a220;
    const double a222 = a22*a205;
    const double a223 = a22*a193;
    pd[217] = a222*p[74] + a223*p[72];
    const double a224 = a119 + a207*a223;
    wk[174] = a224;
    pd[230] = a224;
    const double a225 = p[74]*p[69];
    const double a226 = p[72]*p[71];
    const double a227 = a225 - a226;
    wk[175] = a227;
    pd[249] = a227*a194*p[73];
    const double a228 = a22*a227;
    pd[191] = a222*p[73] + a228*p[72];
    pd[269] = a223*p[73] + a228*p[74];
    const double a229 = a111 + a108*(a227*a227);
    wk[176] = a229;
    pd[256] = a229;
    const double a230 = a227*a80;
    wk[177] = a230;
    pd[488] = a230;
    const double a231 = a116 + a230*a222;
    wk[178] = a231;
    pd[204] = a231;
    const double a232 = a230*a223;
    wk[179] = a232;
    pd[282] = a232 + a120;
    const double a233 = (a230*p[67] + a207*p[66]) + a196*p[68];
    wk[180] = a233;
    pd[523] = a64*a233;
    pd[532] = a84*a233;
    const double a234 = a76*a227;
    wk[181] = a234;
    pd[529] = a234;
    const double a235 = a234;
    wk[182] = a235;
    pd[104] = a235;
    const double a236 = a235*a31;
    wk[183] = a236;
    pd[330] = a236;
    const double a237 = a227*a95;
    wk[184] = a237;
    pd[538] = a237;
    const double a238 = a237;
    wk[185] = a238;
    pd[105] = a238;
    const double a239 = a238*a32;
    wk[186] = a239;
    pd[331] = a239;
    const double a240 = a230*a77;
    const double a241 = a207*a78;
    pd[79] = a240 - a241;
    pd[98] = a241 - a240;
    const double a242 = a230*a96;
    const double a243 = a207*a97;
    pd[80] = a242 - a243;
    pd[99] = a243 - a242;
    const double a244 = a76*a226;
    const double a245 = a76*a225;
    pd[86] = a244 - a245;
    pd[125] = a245 - a244;
    const double a246 = a226*a95;
    const double a247 = a225*a95;
    pd[87] = a246 - a247;
    pd[126] = a247 - a246;
    const double a248 = a78*a196;
    const double a249 = a230*a79;
    pd[121] = a248 - a249;
    pd[146] = a249 - a248;
    const double a250 = a97*a196;
    const double a251 = a230*a98;
    pd[122] = a250 - a251;
    pd[147] = a251 - a250;
    const double a252 = a20*a233;
    const double a253 = 1.5659835120792516*a252;
    wk[187] = a253;
    pd[491] = a253;
    const double a254 = 0.86787179022143857*a252;
    wk[188] = a254;
    pd[511] = a254;
    const double a255 = (p[52]*p[52]);
    wk[189] = a255;
    const double a256 = a255*a38;
    wk[190] = a256;
    const double a257 = a52*a37;
    const double a258 = a257*(p[49]*p[49]);
    pd[160] = a256 + a258;
    const double a259 = (p[53]*p[53]);
    wk[191] = a259;
    const double a260 = a259*a38;
    wk[192] = a260;
    const double a261 = a257*(p[50]*p[50]);
    pd[238] = a260 + a261;
    const double a262 = (p[54]*p[54]);
    wk[193] = a262;
    const double a263 = a262*a38;
    wk[194] = a263;
    const double a264 = a257*(p[51]*p[51]);
    pd[290] = a263 + a264;
    const double a265 = p[53]*p[51];
    const double a266 = p[54]*p[50];
    const double a267 = a265 - a266;
    wk[195] = a267;
    const double a268 = 2.0*p[55];
    pd[165] = a267*a268*p[52];
    const double a269 = a52*a267;
    wk[196] = a269;
    pd[425] = a269;
    const double a270 = 2*a269;
    wk[197] = a270;
    pd[8] = a270;
    const double a271 = a270*p[59];
    wk[198] = a271;
    pd[115] = a271 + a266*a61 - a265*a61;
    pd[116] = a271 + a265*a46 - a266*a46;
    const double a272 = a267*a46;
    wk[199] = a272;
    pd[466] = a272;
    const double a273 = a271 + a272;
    wk[200] = a273;
    pd[62] = a273;
    const double a274 = a267*a61;
    wk[201] = a274;
    pd[475] = a274;
    const double a275 = (a267*a267);
    wk[202] = a275;
    const double a276 = a258 + a257*a275;
    wk[203] = a276;
    pd[177] = a276;
    const double a277 = p[54]*p[49];
    const double a278 = p[52]*p[51];
    const double a279 = a277 - a278;
    wk[204] = a279;
    pd[243] = a279*a268*p[53];
    const double a280 = a52*a279;
    wk[205] = a280;
    pd[426] = a280;
    const double a281 = 2*a280;
    wk[206] = a281;
    pd[2] = a281;
    const double a282 = a281*p[59];
    wk[207] = a282;
    pd[84] = a282 + a278*a61 - a277*a61;
    pd[85] = a282 + a277*a46 - a278*a46;
    const double a283 = a279*a46;
    wk[208] = a283;
    pd[467] = a283;
    const double a284 = a6*p[59];
    wk[209] = a284;
    pd[72] = a284 + a53*a283 - a54*a272;
    const double a285 = a279*a61;
    wk[210] = a285;
    pd[71] = a284 + a54*a274 - a53*a285;
    pd[476] = a285;
    const double a286 = a282 + a283;
    wk[211] = a286;
    pd[100] = a286;
    const double a287 = a279*a37;
    wk[212] = a287;
    const double a288 = a267*a37;
    wk[213] = a288;
    pd[185] = a287*p[52] + a288*p[53];
    const double a289 = (a279*a279);
    wk[214] = a289;
    const double a290 = a261 + a257*a289;
    wk[215] = a290;
    pd[255] = a290;
    const double a291 = a37*p[49];
    wk[216] = a291;
    const double a292 = a54*a291;
    const double a293 = a292 + a287*a269;
    wk[217] = a293;
    pd[203] = a293;
    const double a294 = a38*p[52];
    wk[218] = a294;
    const double a295 = a294*p[53];
    wk[219] = a295;
    pd[180] = a295 + a292;
    const double a296 = p[52]*p[50];
    const double a297 = p[53]*p[49];
    const double a298 = a296 - a297;
    wk[220] = a298;
    pd[295] = a298*a268*p[54];
    const double a299 = a298*a37;
    wk[221] = a299;
    pd[211] = a299*p[52] + a288*p[54];
    pd[263] = a287*p[54] + a299*p[53];
    const double a300 = a52*a298;
    wk[222] = a300;
    pd[427] = a300;
    const double a301 = 2*a300;
    wk[223] = a301;
    pd[5] = a301;
    const double a302 = a301*p[59];
    wk[224] = a302;
    pd[73] = a302 + a297*a61 - a296*a61;
    pd[74] = a302 + a296*a46 - a297*a46;
    const double a303 = (a300*p[48] + a280*p[47]) + a269*p[46];
    wk[225] = a303;
    pd[461] = a39*a303;
    const double a304 = a298*a46;
    wk[226] = a304;
    pd[468] = a304;
    const double a305 = a4*p[59];
    wk[227] = a305;
    pd[83] = a305 + a55*a272 - a53*a304;
    const double a306 = a298*a61;
    wk[228] = a306;
    pd[82] = a305 + a306*a53 - a55*a274;
    pd[477] = a306;
    const double a307 = a8*p[59];
    wk[229] = a307;
    pd[113] = a307 + a55*a285 - a306*a54;
    pd[114] = a307 + a54*a304 - a55*a283;
    const double a308 = a302 + a304;
    wk[230] = a308;
    pd[131] = a308;
    const double a309 = a56*a303;
    wk[231] = a309;
    pd[470] = a309;
    const double a310 = (a298*a298);
    wk[232] = a310;
    const double a311 = a264 + a257*a310;
    wk[233] = a311;
    pd[307] = a311;
    const double a312 = 1.5659835120792516*a303;
    wk[234] = a312;
    const double a313 = a18*a312;
    wk[235] = a313;
    pd[429] = a313;
    const double a314 = 0.86787179022143857*a303;
    wk[236] = a314;
    const double a315 = a18*a314;
    wk[237] = a315;
    pd[449] = a315;
    const double a316 = a37*p[51];
    wk[238] = a316;
    const double a317 = a53*a316;
    const double a318 = a317 + a299*a269;
    wk[239] = a318;
    pd[229] = a318;
    const double a319 = a38*p[54];
    wk[240] = a319;
    const double a320 = a319*p[52];
    wk[241] = a320;
    pd[206] = a320 + a317;
    const double a321 = a319*p[53];
    wk[242] = a321;
    const double a322 = a54*a316;
    pd[258] = a321 + a322;
    const double a323 = a322 + a299*a280;
    wk[243] = a323;
    pd[281] = a323;
    const double a324 = p[29]*p[25];
    wk[244] = a324;
    const double a325 = p[31]*p[25];
    wk[245] = a325;
    const double a326 = a324 + a325;
    wk[246] = a326;
    const double a327 = a13*a326;
    wk[247] = a327;
    pd[356] = a327;
    const double a328 = p[17]*p[14];
    wk[248] = a328;
    const double a329 = p[19]*p[14];
    wk[249] = a329;
    const double a330 = a328 + a329;
    wk[250] = a330;
    const double a331 = a330*a14;
    wk[251] = a331;
    pd[366] = a331;
    const double a332 = p[29]*p[26];
    wk[252] = a332;
    const double a333 = p[31]*p[26];
    wk[253] = a333;
    const double a334 = a332 + a333;
    wk[254] = a334;
    const double a335 = a334*a13;
    wk[255] = a335;
    pd[367] = a335;
    const double a336 = p[43]*p[38];
    wk[256] = a336;
    const double a337 = p[41]*p[38];
    wk[257] = a337;
    const double a338 = a336 + a337;
    wk[258] = a338;
    const double a339 = a338*a12;
    wk[259] = a339;
    pd[368] = a339;
    const double a340 = 0.43570934618578133*a177;
    wk[260] = a340;
    const double a341 = 0.28257270525713329*a175;
    wk[261] = a341;
    const double a342 = 0.064709704596711118*a176;
    wk[262] = a342;
    const double a343 = -((a340 + a341) + a342);
    pd[570] = (1.0/2.0)*a343;
    const double a344 = a100*a343;
    pd[553] = a344;
    const double a345 = a101*a343;
    pd[554] = a345;
    const double a346 = a102*a343;
    pd[555] = a346;
    const double a347 = (a340 + a341) + a342;
    pd[571] = (1.0/2.0)*a347;
    const double a348 = a347*p[85];
    pd[60] = a100*a348 + a344*p[85];
    pd[77] = a101*a348 + a344*p[86];
    pd[562] = a348;
    const double a349 = a99*a343;
    pd[88] = a169*a349 + a102*a348;
    const double a350 = a347*p[86];
    pd[96] = a172*a349 + a100*a350;
    pd[110] = a101*a350 + a345*p[86];
    pd[119] = a102*a350 + a345*p[87];
    pd[563] = a350;
    const double a351 = a347*p[87];
    pd[127] = a100*a351 + a346*p[85];
    pd[144] = a101*a351 + a346*p[86];
    pd[149] = a102*a351 + a346*p[87];
    pd[564] = a351;
    const double a352 = a347*a104;
    wk[263] = a352;
    const double a353 = a352*a180;
    wk[264] = a353;
    pd[324] = a353;
    const double a354 = a347*a171;
    wk[265] = a354;
    const double a355 = a354*a180;
    wk[266] = a355;
    pd[334] = a355;
    const double a356 = a347*a174;
    wk[267] = a356;
    const double a357 = a356*a180;
    wk[268] = a357;
    pd[345] = a357;
    const double a358 = (p[79]*p[85] + p[80]*p[86]) + p[81]*p[87];
    wk[269] = a358;
    const double a359 = -((a340*a358 + a341*a358) + a342*a358);
    wk[270] = a359;
    const double a360 = a104*a359;
    wk[271] = a360;
    pd[556] = a360;
    const double a361 = a171*a359;
    wk[272] = a361;
    pd[557] = a361;
    const double a362 = a174*a359;
    wk[273] = a362;
    pd[558] = a362;
    const double a363 = 0.20196791196859923*a177;
    wk[274] = a363;
    const double a364 = 0.38526225334058589*a175;
    wk[275] = a364;
    const double a365 = 0.25064155373873259*a176;
    wk[276] = a365;
    const double a366 = a363 - (a364 + a365);
    pd[590] = (1.0/2.0)*a366;
    const double a367 = a100*a366;
    pd[577] = a367;
    const double a368 = a101*a366;
    pd[578] = a368;
    const double a369 = a102*a366;
    pd[579] = a369;
    const double a370 = a364 + a365 - a363;
    pd[591] = (1.0/2.0)*a370;
    const double a371 = a370*p[85];
    pd[61] = a100*a371 + a367*p[85];
    pd[78] = a101*a371 + a367*p[86];
    pd[583] = a371;
    const double a372 = a99*a366;
    pd[89] = a169*a372 + a102*a371;
    const double a373 = a370*p[86];
    pd[97] = a172*a372 + a100*a373;
    pd[111] = a101*a373 + a368*p[86];
    pd[120] = a102*a373 + a368*p[87];
    pd[584] = a373;
    const double a374 = a370*p[87];
    pd[128] = a100*a374 + a369*p[85];
    pd[145] = a101*a374 + a369*p[86];
    pd[150] = a102*a374 + a369*p[87];
    pd[585] = a374;
    const double a375 = a104*a370 - a182*a353;
    wk[277] = a375;
    const double a376 = a375*a186;
    wk[278] = a376;
    pd[325] = a376;
    const double a377 = a171*a370 - a182*a355;
    wk[279] = a377;
    const double a378 = a377*a186;
    wk[280] = a378;
    pd[335] = a378;
    const double a379 = a174*a370 - a182*a357;
    wk[281] = a379;
    const double a380 = a379*a186;
    wk[282] = a380;
    pd[346] = a380;
    const double a381 = a358*a363 - (a358*a364 + a358*a365);
    wk[283] = a381;
    const double a382 = a104*a381;
    wk[284] = a382;
    pd[580] = a382;
    const double a383 = a171*a381;
    wk[285] = a383;
    pd[581] = a383;
    const double a384 = a174*a381;
    wk[286] = a384;
    pd[582] = a384;
    const double a385 = 4*p[59];
    wk[287] = a385;
    const double a386 = a385*a300;
    wk[288] = a386;
    const double a387 = a386*p[53];
    const double a388 = a385*a280;
    wk[289] = a388;
    const double a389 = a388*p[54];
    pd[25] = a387 - a389;
    const double a390 = a389 - a387;
    pd[10] = a291 + a390;
    pd[11] = a390;
    const double a391 = a385*a269;
    wk[290] = a391;
    const double a392 = a391*p[54];
    const double a393 = a386*p[52];
    pd[29] = a392 - a393;
    const double a394 = a393 - a392;
    pd[14] = a394;
    const double a395 = a37*p[50];
    wk[291] = a395;
    pd[13] = a395 + a394;
    const double a396 = a388*p[52];
    const double a397 = a391*p[53];
    pd[31] = a396 - a397;
    const double a398 = a397 - a396;
    pd[16] = a316 + a398;
    pd[17] = a398;
    const double a399 = (p[85]*p[85]);
    wk[292] = a399;
    const double a400 = (p[82]*p[82]);
    wk[293] = a400;
    const double a401 = (p[88]*p[88]);
    wk[294] = a401;
    const double a402 = 1.0/a401;
    wk[295] = a402;
    const double a403 = a184*a402;
    pd[172] = a184*a399 + a400*a403;
    const double a404 = a178*a402;
    pd[173] = a178*a399 + a400*a404;
    const double a405 = a402*a181;
    pd[174] = a400*a405 + a399*a181;
    const double a406 = p[82]*p[83];
    wk[296] = a406;
    const double a407 = a184*p[86];
    pd[192] = a406*a403 + a407*p[85];
    const double a408 = a178*p[86];
    pd[193] = a406*a404 + a408*p[85];
    const double a409 = a181*p[86];
    pd[194] = a406*a405 + a409*p[85];
    const double a410 = a403*p[84];
    pd[270] = a407*p[87] + a410*p[83];
    const double a411 = p[85]*p[87];
    wk[297] = a411;
    pd[218] = a184*a411 + a410*p[82];
    const double a412 = a404*p[84];
    pd[219] = a178*a411 + a412*p[82];
    pd[271] = a408*p[87] + a412*p[83];
    const double a413 = a405*p[84];
    pd[220] = a411*a181 + a413*p[82];
    pd[272] = a409*p[87] + a413*p[83];
    const double a414 = (p[86]*p[86]);
    wk[298] = a414;
    const double a415 = (p[83]*p[83]);
    wk[299] = a415;
    pd[250] = a184*a414 + a415*a403;
    pd[251] = a178*a414 + a415*a404;
    pd[252] = a415*a405 + a414*a181;
    const double a416 = (p[87]*p[87]);
    wk[300] = a416;
    const double a417 = (p[84]*p[84]);
    wk[301] = a417;
    pd[302] = a184*a416 + a417*a403;
    pd[303] = a178*a416 + a417*a404;
    pd[304] = a417*a405 + a416*a181;
    const double a418 = (a104*p[79] + a171*p[80]) + a174*p[81];
    wk[302] = a418;
    const double a419 = a175*a418;
    const double a420 = a176*a418;
    const double a421 = a177*a418;
    const double a422 = (0.56514541051426659*a419 + 0.12941940919342224*a420) + 0.87141869237156266*a421;
    wk[303] = a422;
    pd[551] = a422;
    const double a423 = 0.50128310747746518*a420 + 0.77052450668117178*a419 - 0.40393582393719846*a421;
    wk[304] = a423;
    pd[575] = a423;
    const double a424 = (a82*p[67] + a81*p[66]) + a83*p[68];
    wk[305] = a424;
    const double a425 = a64*a424;
    const double a426 = (p[76]*p[76]);
    wk[306] = a426;
    const double a427 = a426*p[75];
    wk[307] = a427;
    const double a428 = 0.56882574370991079*a427;
    const double a429 = a425 + a428;
    pd[40] = a429*p[72] - a65*a77;
    pd[42] = a429*p[73] - a65*a78;
    pd[44] = a429*p[74] - a65*a79;
    const double a430 = -(a425 + a428);
    wk[308] = a430;
    const double a431 = a207*a430;
    wk[309] = a431;
    pd[51] = a431 + a77*a233;
    pd[498] = a431;
    const double a432 = a230*a430;
    wk[310] = a432;
    pd[52] = a432 + a78*a233;
    pd[499] = a432;
    const double a433 = a196*a430;
    wk[311] = a433;
    pd[53] = a433 + a79*a233;
    pd[500] = a433;
    return 0;
}

/* part 3 of 5 of boomsat_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int boomsat_prepare_2_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a15 = wk[9];
    const double a16 = wk[10];
    const double a17 = wk[11];
    const double a39 = wk[27];
    const double a40 = wk[28];
    const double a41 = wk[29];
    const double a42 = wk[30];
    const double a43 = wk[31];
    const double a44 = wk[32];
    const double a45 = wk[33];
    const double a49 = wk[37];
    const double a53 = wk[41];
    const double a54 = wk[42];
    const double a55 = wk[43];
    const double a56 = wk[44];
    const double a57 = wk[45];
    const double a59 = wk[47];
    const double a65 = wk[53];
    const double a66 = wk[54];
    const double a69 = wk[57];
    const double a72 = wk[60];
    const double a81 = wk[68];
    const double a82 = wk[69];
    const double a83 = wk[70];
    const double a84 = wk[71];
    const double a85 = wk[72];
    const double a86 = wk[73];
    const double a89 = wk[76];
    const double a92 = wk[79];
    const double a96 = wk[83];
    const double a97 = wk[84];
    const double a98 = wk[85];
    const double a122 = wk[106];
    const double a123 = wk[107];
    const double a125 = wk[108];
    const double a126 = wk[109];
    const double a128 = wk[110];
    const double a129 = wk[111];
    const double a137 = wk[118];
    const double a138 = wk[119];
    const double a140 = wk[120];
    const double a141 = wk[121];
    const double a143 = wk[122];
    const double a144 = wk[123];
    const double a146 = wk[124];
    const double a147 = wk[125];
    const double a149 = wk[126];
    const double a150 = wk[127];
    const double a152 = wk[128];
    const double a153 = wk[129];
    const double a193 = wk[153];
    const double a196 = wk[156];
    const double a197 = wk[157];
    const double a200 = wk[160];
    const double a205 = wk[165];
    const double a207 = wk[167];
    const double a208 = wk[168];
    const double a211 = wk[171];
    const double a227 = wk[175];
    const double a230 = wk[177];
    const double a233 = wk[180];
    const double a234 = wk[181];
    const double a237 = wk[184];
    const double a253 = wk[187];
    const double a254 = wk[188];
    const double a267 = wk[195];
    const double a269 = wk[196];
    const double a272 = wk[199];
    const double a274 = wk[201];
    const double a279 = wk[204];
    const double a280 = wk[205];
    const double a283 = wk[208];
    const double a285 = wk[210];
    const double a298 = wk[220];
    const double a300 = wk[222];
    const double a303 = wk[225];
    const double a304 = wk[226];
    const double a306 = wk[228];
    const double a309 = wk[231];
    const double a312 = wk[234];
    const double a313 = wk[235];
    const double a314 = wk[236];
    const double a315 = wk[237];
    const double a424 = wk[305];
    const double a427 = wk[307];
    const double a430 = wk[308];
    const double a431 = wk[309];
    const double a432 = wk[310];
    const double a433 = wk[311];
    const double a434 = a81*a430;
    pd[484] = a434;
    const double a435 = a82*a430;
    pd[485] = a435;
    const double a436 = a83*a430;
    pd[486] = a436;
    const double a437 = a430*p[72];
    pd[525] = a437;
    const double a438 = a430*p[73];
    pd[526] = a438;
    const double a439 = a430*p[74];
    pd[527] = a439;
    const double a440 = 1.5659835120792516*p[75];
    const double a441 = a233*a440;
    pd[167] = (a207*(a434 - a66*a65) + a81*(a431 + a441*p[69])) + p[72]*(a253*p[72] - a208*a65);
    const double a442 = a205*a65;
    wk[312] = a442;
    const double a443 = a65*a440;
    pd[169] = (a207*(a442*a440 - a66*a233) + a81*(a437 + a443*p[69])) + p[72]*(a434 - a208*a233);
    const double a444 = a84*a424;
    const double a445 = 0.090766786886386966*a427;
    const double a446 = a444 + a445;
    pd[47] = a446*p[72] - a65*a96;
    pd[48] = a446*p[73] - a65*a97;
    pd[49] = a446*p[74] - a65*a98;
    const double a447 = -(a444 + a445);
    const double a448 = a207*a447;
    pd[55] = a448 + a96*a233;
    pd[515] = a448;
    const double a449 = a230*a447;
    pd[56] = a449 + a97*a233;
    pd[516] = a449;
    const double a450 = a196*a447;
    pd[57] = a450 + a98*a233;
    pd[517] = a450;
    const double a451 = a81*a447;
    pd[508] = a451;
    const double a452 = a82*a447;
    pd[509] = a452;
    const double a453 = a83*a447;
    pd[510] = a453;
    const double a454 = a447*p[72];
    pd[534] = a454;
    const double a455 = a447*p[73];
    pd[535] = a455;
    const double a456 = a447*p[74];
    pd[536] = a456;
    const double a457 = 0.86787179022143857*p[75];
    const double a458 = a233*a457;
    pd[168] = (a207*(a451 - a85*p[72]) + a81*(a448 + a458*p[69])) + p[72]*(a254*p[72] - a211*a65);
    const double a459 = a65*a457;
    pd[170] = (a207*(a442*a457 - a86*a233) + a81*(a454 + a459*p[69])) + p[72]*(a451 - a211*a233);
    const double a460 = a435 - a69*a65;
    const double a461 = a432 + a441*p[70];
    const double a462 = a253*p[73] - a234*a65;
    pd[187] = (a207*a460 + a81*a461) + a462*p[72];
    pd[245] = (a230*a460 + a82*a461) + a462*p[73];
    const double a463 = a452 - a85*p[73];
    const double a464 = a449 + a458*p[70];
    const double a465 = a254*p[73] - a237*a65;
    pd[188] = (a207*a463 + a81*a464) + a465*p[72];
    pd[246] = (a230*a463 + a82*a464) + a465*p[73];
    const double a466 = a436 - a72*a65;
    const double a467 = a433 + a441*p[71];
    const double a468 = a253*p[74] - a197*a65;
    pd[213] = (a207*a466 + a81*a467) + a468*p[72];
    pd[265] = (a230*a466 + a82*a467) + a468*p[73];
    pd[297] = (a83*a467 + a196*a466) + a468*p[74];
    const double a469 = a453 - a85*p[74];
    const double a470 = a450 + a458*p[71];
    const double a471 = a254*p[74] - a200*a65;
    pd[214] = (a207*a469 + a81*a470) + a471*p[72];
    pd[266] = (a230*a469 + a82*a470) + a471*p[73];
    pd[298] = (a83*a470 + a196*a469) + a471*p[74];
    const double a472 = a193*a459 - a92*a233;
    const double a473 = a456 + a459*p[71];
    const double a474 = a453 - a200*a233;
    pd[216] = (a207*a472 + a81*a473) + a474*p[72];
    pd[268] = (a230*a472 + a82*a473) + a474*p[73];
    pd[300] = (a83*a473 + a196*a472) + a474*p[74];
    const double a475 = a227*a65;
    wk[313] = a475;
    const double a476 = a475*a440 - a69*a233;
    const double a477 = a438 + a443*p[70];
    const double a478 = a435 - a234*a233;
    pd[189] = (a207*a476 + a81*a477) + a478*p[72];
    pd[247] = (a230*a476 + a82*a477) + a478*p[73];
    const double a479 = a475*a457 - a89*a233;
    const double a480 = a455 + a459*p[70];
    const double a481 = a452 - a237*a233;
    pd[190] = (a207*a479 + a81*a480) + a481*p[72];
    pd[248] = (a230*a479 + a82*a480) + a481*p[73];
    const double a482 = a193*a65;
    wk[314] = a482;
    const double a483 = a482*a440 - a72*a233;
    const double a484 = a439 + a443*p[71];
    const double a485 = a436 - a197*a233;
    pd[215] = (a207*a483 + a81*a484) + a485*p[72];
    pd[267] = (a230*a483 + a82*a484) + a485*p[73];
    pd[299] = (a83*a484 + a196*a483) + a485*p[74];
    const double a486 = p[18] + p[16];
    wk[315] = a486;
    const double a487 = 2*p[10];
    const double a488 = a123*a487;
    const double a489 = a122*a487;
    const double a490 = -a489;
    const double a491 = -a488;
    pd[153] = a486*(a488 + a490) + a15*(a489 + a491);
    const double a492 = 2*a147;
    const double a493 = a492*p[12];
    const double a494 = -a493;
    pd[232] = a486*(a489 + a494) + a15*(a490 + a493);
    pd[284] = a486*(a491 + a493) + a15*(a488 + a494);
    const double a495 = (p[12]*p[12]);
    wk[316] = a495;
    const double a496 = a495*p[14];
    const double a497 = a147*p[10];
    const double a498 = a122*p[12];
    const double a499 = (p[10]*p[10]);
    wk[317] = a499;
    const double a500 = a499*p[14];
    pd[223] = a486*(a496 + a497 - (a498 + a500)) + a15*(a498 + a500 - (a496 + a497));
    const double a501 = a138*p[12];
    const double a502 = (p[11]*p[11]);
    wk[318] = a502;
    const double a503 = a502*p[13];
    const double a504 = a146*p[11];
    const double a505 = a495*p[13];
    pd[275] = a486*(a501 + a503 - (a504 + a505)) + a15*(a504 + a505 - (a501 + a503));
    const double a506 = a123*p[11];
    const double a507 = a499*p[15];
    const double a508 = p[10]*p[12];
    wk[319] = a508;
    const double a509 = a508*p[13];
    const double a510 = a502*p[15];
    pd[197] = a486*(a506 + a507 - (a509 + a510)) + a15*(a509 + a510 - (a506 + a507));
    const double a511 = 2*a122*a123;
    const double a512 = (p[15]*p[15]);
    wk[320] = a512;
    const double a513 = a512*a502;
    const double a514 = (p[14]*p[14]);
    wk[321] = a514;
    const double a515 = a514*a495;
    const double a516 = a513 + a515 - a511;
    wk[322] = a516;
    pd[154] = a486*(a511 + a499 - (a513 + a515)) + a15*(a516 - a499);
    const double a517 = a514*a508;
    const double a518 = a510*p[13];
    const double a519 = a122*a146;
    const double a520 = a123*a147;
    const double a521 = a519 + a520 - (a517 + a518);
    wk[323] = a521;
    pd[224] = a486*((a508 + a517) + a518 - (a519 + a520)) + a15*(a521 - a508);
    const double a522 = 2*a138*a137;
    const double a523 = a512*a499;
    const double a524 = (p[13]*p[13]);
    wk[324] = a524;
    const double a525 = a495*a524;
    const double a526 = a523 + a525 - a522;
    wk[325] = a526;
    pd[233] = a486*(a502 + a522 - (a523 + a525)) + a15*(a526 - a502);
    const double a527 = a146*a492;
    const double a528 = a514*a499;
    const double a529 = a502*a524;
    const double a530 = a528 + a529 - a527;
    wk[326] = a530;
    pd[285] = a486*(a495 + a527 - (a528 + a529)) + a15*(a530 - a495);
    const double a531 = p[10]*p[11];
    wk[327] = a531;
    const double a532 = a512*a531;
    const double a533 = a496*p[13];
    const double a534 = a123*a138;
    const double a535 = a122*a137;
    const double a536 = a534 + a535 - (a532 + a533);
    wk[328] = a536;
    pd[198] = a486*((a531 + a532) + a533 - (a534 + a535)) + a15*(a536 - a531);
    const double a537 = p[30] + p[28];
    wk[329] = a537;
    const double a538 = 2*a126;
    const double a539 = a538*p[22];
    const double a540 = a141*p[23];
    const double a541 = 2*a540;
    const double a542 = -a541;
    const double a543 = -a539;
    pd[155] = a537*(a539 + a542) + a16*(a541 + a543);
    const double a544 = a150*p[24];
    const double a545 = 2*a544;
    const double a546 = -a545;
    pd[234] = a537*(a541 + a546) + a16*(a542 + a545);
    pd[286] = a537*(a543 + a545) + a16*(a539 + a546);
    const double a547 = a126*p[23];
    const double a548 = (p[22]*p[22]);
    wk[330] = a548;
    const double a549 = a548*p[27];
    const double a550 = a140*p[22];
    const double a551 = (p[23]*p[23]);
    wk[331] = a551;
    const double a552 = a551*p[27];
    pd[199] = a537*(a547 + a549 - (a550 + a552)) + a16*(a550 + a552 - (a547 + a549));
    const double a553 = a150*p[22];
    const double a554 = (p[24]*p[24]);
    wk[332] = a554;
    const double a555 = a554*p[26];
    const double a556 = a125*p[24];
    const double a557 = a548*p[26];
    pd[225] = a537*(a553 + a555 - (a556 + a557)) + a16*(a556 + a557 - (a553 + a555));
    const double a558 = a551*p[25];
    const double a559 = a141*p[24];
    const double a560 = a554*p[25];
    const double a561 = a149*p[23];
    pd[277] = a537*(a558 + a559 - (a560 + a561)) + a16*(a560 + a561 - (a558 + a559));
    const double a562 = a125*a538;
    const double a563 = (p[27]*p[27]);
    wk[333] = a563;
    const double a564 = a563*a551;
    const double a565 = (p[26]*p[26]);
    wk[334] = a565;
    const double a566 = a565*a554;
    const double a567 = a564 + a566 - a562;
    wk[335] = a567;
    pd[156] = a537*(a562 + a548 - (a564 + a566)) + a16*(a567 - a548);
    const double a568 = 2*a141*a140;
    const double a569 = a563*a548;
    const double a570 = (p[25]*p[25]);
    wk[336] = a570;
    const double a571 = a554*a570;
    const double a572 = a569 + a571 - a568;
    wk[337] = a572;
    pd[235] = a537*(a551 + a568 - (a569 + a571)) + a16*(a572 - a551);
    const double a573 = 2*a150*a149;
    const double a574 = a565*a548;
    const double a575 = a551*a570;
    const double a576 = a574 + a575 - a573;
    wk[338] = a576;
    pd[287] = a537*(a554 + a573 - (a574 + a575)) + a16*(a576 - a554);
    const double a577 = p[22]*p[23];
    wk[339] = a577;
    const double a578 = a563*a577;
    const double a579 = a560*p[26];
    const double a580 = a126*a141;
    const double a581 = a544*p[27];
    const double a582 = a580 + a581 - (a578 + a579);
    wk[340] = a582;
    pd[200] = a537*((a577 + a578) + a579 - (a580 + a581)) + a16*(a582 - a577);
    const double a583 = p[22]*p[24];
    wk[341] = a583;
    const double a584 = a565*a583;
    const double a585 = a558*p[27];
    const double a586 = a126*a150;
    const double a587 = a540*p[26];
    const double a588 = a586 + a587 - (a584 + a585);
    wk[342] = a588;
    pd[226] = a537*((a583 + a584) + a585 - (a586 + a587)) + a16*(a588 - a583);
    const double a589 = p[23]*p[24];
    wk[343] = a589;
    const double a590 = a570*a589;
    const double a591 = a549*p[26];
    const double a592 = a141*a150;
    const double a593 = a140*a149;
    const double a594 = a592 + a593 - (a590 + a591);
    wk[344] = a594;
    pd[278] = a537*((a589 + a590) + a591 - (a592 + a593)) + a16*(a594 - a589);
    const double a595 = p[42] + p[40];
    wk[345] = a595;
    const double a596 = a129*p[34];
    const double a597 = 2*a596;
    const double a598 = a144*p[35];
    const double a599 = 2*a598;
    const double a600 = -a599;
    const double a601 = -a597;
    pd[157] = a595*(a597 + a600) + a17*(a599 + a601);
    const double a602 = a153*p[36];
    const double a603 = 2*a602;
    const double a604 = -a603;
    pd[236] = a595*(a599 + a604) + a17*(a600 + a603);
    pd[288] = a595*(a601 + a603) + a17*(a597 + a604);
    const double a605 = (p[34]*p[34]);
    wk[346] = a605;
    const double a606 = a605*p[39];
    const double a607 = a129*p[35];
    const double a608 = a143*p[34];
    const double a609 = (p[35]*p[35]);
    wk[347] = a609;
    const double a610 = a609*p[39];
    pd[201] = a595*(a606 + a607 - (a608 + a610)) + a17*(a608 + a610 - (a606 + a607));
    const double a611 = (p[36]*p[36]);
    wk[348] = a611;
    const double a612 = a611*p[38];
    const double a613 = a153*p[34];
    const double a614 = a128*p[36];
    const double a615 = a605*p[38];
    pd[227] = a595*(a612 + a613 - (a614 + a615)) + a17*(a614 + a615 - (a612 + a613));
    const double a616 = a609*p[37];
    const double a617 = a144*p[36];
    const double a618 = p[34]*p[35];
    wk[349] = a618;
    const double a619 = a618*p[38];
    const double a620 = a611*p[37];
    pd[279] = a595*(a616 + a617 - (a619 + a620)) + a17*(a619 + a620 - (a616 + a617));
    const double a621 = 2*a129*a128;
    const double a622 = (p[39]*p[39]);
    wk[350] = a622;
    const double a623 = a622*a609;
    const double a624 = (p[38]*p[38]);
    wk[351] = a624;
    const double a625 = a624*a611;
    const double a626 = a623 + a625 - a621;
    wk[352] = a626;
    pd[158] = a595*(a621 + a605 - (a623 + a625)) + a17*(a626 - a605);
    const double a627 = a622*a618;
    const double a628 = a612*p[37];
    const double a629 = a129*a144;
    const double a630 = a602*p[39];
    const double a631 = a629 + a630 - (a627 + a628);
    wk[353] = a631;
    pd[202] = a595*((a618 + a627) + a628 - (a629 + a630)) + a17*(a631 - a618);
    const double a632 = 2*a144*a143;
    const double a633 = a622*a605;
    const double a634 = (p[37]*p[37]);
    wk[354] = a634;
    const double a635 = a611*a634;
    const double a636 = a633 + a635 - a632;
    wk[355] = a636;
    pd[237] = a595*(a609 + a632 - (a633 + a635)) + a17*(a636 - a609);
    const double a637 = 2*a153*a152;
    const double a638 = a624*a605;
    const double a639 = a609*a634;
    const double a640 = a638 + a639 - a637;
    wk[356] = a640;
    pd[289] = a595*(a611 + a637 - (a638 + a639)) + a17*(a640 - a611);
    const double a641 = p[34]*p[36];
    wk[357] = a641;
    const double a642 = a624*a641;
    const double a643 = a616*p[39];
    const double a644 = a598*p[38];
    const double a645 = a129*a153;
    const double a646 = a644 + a645 - (a642 + a643);
    wk[358] = a646;
    pd[228] = a595*((a641 + a642) + a643 - (a644 + a645)) + a17*(a646 - a641);
    const double a647 = p[35]*p[36];
    wk[359] = a647;
    const double a648 = a634*a647;
    const double a649 = a606*p[38];
    const double a650 = a144*a153;
    const double a651 = a596*p[37];
    const double a652 = a650 + a651 - (a648 + a649);
    wk[360] = a652;
    pd[280] = a595*((a647 + a648) + a649 - (a650 + a651)) + a17*(a652 - a647);
    const double a653 = p[11]*p[12];
    wk[361] = a653;
    const double a654 = a524*a653;
    const double a655 = a507*p[14];
    const double a656 = p[13]*p[10];
    const double a657 = a122*a656;
    const double a658 = a123*a656;
    const double a659 = a657 + a658 - (a654 + a655);
    wk[362] = a659;
    pd[276] = a486*((a653 + a654) + a655 - (a657 + a658)) + a15*(a659 - a653);
    const double a660 = (a54*p[47] + a53*p[46]) + a55*p[48];
    wk[363] = a660;
    const double a661 = a39*a660;
    wk[364] = a661;
    const double a662 = (p[56]*p[56]);
    wk[365] = a662;
    const double a663 = a662*p[55];
    const double a664 = 0.56882574370991079*a663;
    wk[366] = a664;
    const double a665 = -(a661 + a664);
    const double a666 = a53*a665;
    pd[422] = a666;
    const double a667 = a54*a665;
    pd[423] = a667;
    const double a668 = a55*a665;
    pd[424] = a668;
    const double a669 = a665*a269;
    wk[367] = a669;
    pd[436] = a669;
    const double a670 = a312*p[55];
    pd[161] = (a53*(a669 + a670*p[49]) + a269*(a666 - a41*a40)) + p[52]*(a313*p[52] - a40*a272);
    const double a671 = a665*a280;
    wk[368] = a671;
    pd[437] = a671;
    const double a672 = a665*a300;
    wk[369] = a672;
    pd[438] = a672;
    const double a673 = a665*p[52];
    pd[463] = a673;
    const double a674 = a665*p[53];
    pd[464] = a674;
    const double a675 = a665*p[54];
    pd[465] = a675;
    const double a676 = a40*p[55];
    const double a677 = 1.5659835120792516*a676;
    pd[163] = (a53*(a673 + a677*p[49]) + a269*(a267*a677 - a41*a303)) + p[52]*(a666 - a303*a272);
    const double a678 = a671 + a49*a312;
    const double a679 = a667 - a42*a40;
    const double a680 = a313*p[53] - a40*a283;
    pd[181] = (a53*a678 + a679*a269) + a680*p[52];
    pd[239] = (a54*a678 + a679*a280) + a680*p[53];
    const double a681 = a674 + a49*a44;
    const double a682 = a279*a677 - a42*a303;
    const double a683 = a667 - a303*a283;
    pd[183] = (a53*a681 + a682*a269) + a683*p[52];
    pd[241] = (a54*a681 + a682*a280) + a683*p[53];
    const double a684 = a672 + a670*p[51];
    const double a685 = a668 - a43*a40;
    const double a686 = a313*p[54] - a40*a304;
    pd[207] = (a53*a684 + a685*a269) + a686*p[52];
    pd[259] = (a54*a684 + a280*a685) + a686*p[53];
    pd[291] = (a55*a684 + a300*a685) + a686*p[54];
    const double a687 = a675 + a677*p[51];
    const double a688 = a298*a677 - a43*a303;
    const double a689 = a668 - a303*a304;
    pd[209] = (a53*a687 + a688*a269) + a689*p[52];
    pd[261] = (a54*a687 + a280*a688) + a689*p[53];
    pd[293] = (a55*a687 + a300*a688) + a689*p[54];
    const double a690 = a56*a660;
    wk[370] = a690;
    const double a691 = 0.090766786886386966*a663;
    wk[371] = a691;
    const double a692 = -(a690 + a691);
    const double a693 = a53*a692;
    pd[446] = a693;
    const double a694 = a54*a692;
    pd[447] = a694;
    const double a695 = a55*a692;
    wk[372] = a695;
    pd[448] = a695;
    const double a696 = a692*a269;
    wk[373] = a696;
    pd[453] = a696;
    const double a697 = a314*p[55];
    pd[162] = (a53*(a696 + a697*p[49]) + a269*(a693 - a57*p[52])) + p[52]*(a315*p[52] - a40*a274);
    const double a698 = a692*a280;
    wk[374] = a698;
    pd[454] = a698;
    const double a699 = a692*a300;
    wk[375] = a699;
    pd[455] = a699;
    const double a700 = a692*p[52];
    pd[472] = a700;
    const double a701 = 0.86787179022143857*a676;
    wk[376] = a701;
    pd[164] = (a53*(a700 + a701*p[49]) + a269*(a267*a701 - a309*p[52])) + p[52]*(a693 - a303*a274);
    const double a702 = a692*p[53];
    pd[473] = a702;
    const double a703 = a692*p[54];
    pd[474] = a703;
    const double a704 = a698 + a49*a314;
    const double a705 = a694 - a57*p[53];
    const double a706 = a315*p[53] - a40*a285;
    pd[182] = (a53*a704 + a705*a269) + a706*p[52];
    pd[240] = (a54*a704 + a705*a280) + a706*p[53];
    const double a707 = a702 + a49*a45;
    const double a708 = a279*a701 - a59*a303;
    const double a709 = a694 - a303*a285;
    pd[184] = (a53*a707 + a708*a269) + a709*p[52];
    pd[242] = (a54*a707 + a708*a280) + a709*p[53];
    const double a710 = a699 + a697*p[51];
    const double a711 = a695 - a57*p[54];
    const double a712 = a315*p[54] - a306*a40;
    pd[208] = (a53*a710 + a711*a269) + a712*p[52];
    pd[260] = (a54*a710 + a280*a711) + a712*p[53];
    pd[292] = (a55*a710 + a300*a711) + a712*p[54];
    const double a713 = a703 + a701*p[51];
    wk[377] = a713;
    return 0;
}

/* part 4 of 5 of boomsat_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int boomsat_prepare_3_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a3 = wk[0];
    const double a4 = wk[1];
    const double a5 = wk[2];
    const double a6 = wk[3];
    const double a7 = wk[4];
    const double a8 = wk[5];
    const double a15 = wk[9];
    const double a16 = wk[10];
    const double a17 = wk[11];
    const double a19 = wk[13];
    const double a21 = wk[15];
    const double a22 = wk[16];
    const double a23 = wk[17];
    const double a28 = wk[18];
    const double a29 = wk[19];
    const double a30 = wk[20];
    const double a37 = wk[25];
    const double a38 = wk[26];
    const double a40 = wk[28];
    const double a41 = wk[29];
    const double a42 = wk[30];
    const double a43 = wk[31];
    const double a47 = wk[35];
    const double a48 = wk[36];
    const double a50 = wk[38];
    const double a51 = wk[39];
    const double a52 = wk[40];
    const double a53 = wk[41];
    const double a54 = wk[42];
    const double a55 = wk[43];
    const double a58 = wk[46];
    const double a59 = wk[47];
    const double a60 = wk[48];
    const double a62 = wk[50];
    const double a63 = wk[51];
    const double a65 = wk[53];
    const double a67 = wk[55];
    const double a68 = wk[56];
    const double a70 = wk[58];
    const double a71 = wk[59];
    const double a73 = wk[61];
    const double a74 = wk[62];
    const double a81 = wk[68];
    const double a82 = wk[69];
    const double a83 = wk[70];
    const double a87 = wk[74];
    const double a88 = wk[75];
    const double a90 = wk[77];
    const double a91 = wk[78];
    const double a93 = wk[80];
    const double a94 = wk[81];
    const double a100 = wk[87];
    const double a101 = wk[88];
    const double a102 = wk[89];
    const double a103 = wk[90];
    const double a104 = wk[91];
    const double a105 = wk[92];
    const double a107 = wk[93];
    const double a110 = wk[95];
    const double a112 = wk[97];
    const double a114 = wk[98];
    const double a115 = wk[99];
    const double a117 = wk[101];
    const double a118 = wk[102];
    const double a121 = wk[105];
    const double a131 = wk[112];
    const double a132 = wk[113];
    const double a133 = wk[114];
    const double a134 = wk[115];
    const double a135 = wk[116];
    const double a136 = wk[117];
    const double a161 = wk[136];
    const double a165 = wk[137];
    const double a170 = wk[139];
    const double a171 = wk[140];
    const double a173 = wk[142];
    const double a174 = wk[143];
    const double a175 = wk[144];
    const double a176 = wk[145];
    const double a177 = wk[146];
    const double a180 = wk[148];
    const double a182 = wk[150];
    const double a186 = wk[152];
    const double a195 = wk[155];
    const double a196 = wk[156];
    const double a198 = wk[158];
    const double a199 = wk[159];
    const double a201 = wk[161];
    const double a202 = wk[162];
    const double a206 = wk[166];
    const double a207 = wk[167];
    const double a209 = wk[169];
    const double a210 = wk[170];
    const double a212 = wk[172];
    const double a213 = wk[173];
    const double a224 = wk[174];
    const double a229 = wk[176];
    const double a230 = wk[177];
    const double a231 = wk[178];
    const double a232 = wk[179];
    const double a233 = wk[180];
    const double a235 = wk[182];
    const double a236 = wk[183];
    const double a238 = wk[185];
    const double a239 = wk[186];
    const double a255 = wk[189];
    const double a256 = wk[190];
    const double a259 = wk[191];
    const double a260 = wk[192];
    const double a262 = wk[193];
    const double a263 = wk[194];
    const double a267 = wk[195];
    const double a269 = wk[196];
    const double a270 = wk[197];
    const double a271 = wk[198];
    const double a273 = wk[200];
    const double a274 = wk[201];
    const double a275 = wk[202];
    const double a276 = wk[203];
    const double a279 = wk[204];
    const double a280 = wk[205];
    const double a281 = wk[206];
    const double a282 = wk[207];
    const double a284 = wk[209];
    const double a285 = wk[210];
    const double a286 = wk[211];
    const double a287 = wk[212];
    const double a288 = wk[213];
    const double a289 = wk[214];
    const double a290 = wk[215];
    const double a291 = wk[216];
    const double a293 = wk[217];
    const double a294 = wk[218];
    const double a295 = wk[219];
    const double a298 = wk[220];
    const double a299 = wk[221];
    const double a300 = wk[222];
    const double a301 = wk[223];
    const double a302 = wk[224];
    const double a303 = wk[225];
    const double a305 = wk[227];
    const double a306 = wk[228];
    const double a307 = wk[229];
    const double a308 = wk[230];
    const double a309 = wk[231];
    const double a310 = wk[232];
    const double a311 = wk[233];
    const double a316 = wk[238];
    const double a318 = wk[239];
    const double a319 = wk[240];
    const double a320 = wk[241];
    const double a321 = wk[242];
    const double a323 = wk[243];
    const double a324 = wk[244];
    const double a325 = wk[245];
    const double a326 = wk[246];
    const double a327 = wk[247];
    const double a329 = wk[249];
    const double a330 = wk[250];
    const double a331 = wk[251];
    const double a334 = wk[254];
    const double a335 = wk[255];
    const double a336 = wk[256];
    const double a338 = wk[258];
    const double a339 = wk[259];
    const double a340 = wk[260];
    const double a341 = wk[261];
    const double a342 = wk[262];
    const double a352 = wk[263];
    const double a353 = wk[264];
    const double a354 = wk[265];
    const double a355 = wk[266];
    const double a356 = wk[267];
    const double a357 = wk[268];
    const double a358 = wk[269];
    const double a359 = wk[270];
    const double a360 = wk[271];
    const double a361 = wk[272];
    const double a362 = wk[273];
    const double a363 = wk[274];
    const double a364 = wk[275];
    const double a365 = wk[276];
    const double a375 = wk[277];
    const double a376 = wk[278];
    const double a377 = wk[279];
    const double a378 = wk[280];
    const double a379 = wk[281];
    const double a380 = wk[282];
    const double a381 = wk[283];
    const double a382 = wk[284];
    const double a383 = wk[285];
    const double a384 = wk[286];
    const double a385 = wk[287];
    const double a386 = wk[288];
    const double a388 = wk[289];
    const double a391 = wk[290];
    const double a395 = wk[291];
    const double a399 = wk[292];
    const double a400 = wk[293];
    const double a401 = wk[294];
    const double a402 = wk[295];
    const double a406 = wk[296];
    const double a411 = wk[297];
    const double a414 = wk[298];
    const double a415 = wk[299];
    const double a416 = wk[300];
    const double a417 = wk[301];
    const double a418 = wk[302];
    const double a422 = wk[303];
    const double a423 = wk[304];
    const double a424 = wk[305];
    const double a426 = wk[306];
    const double a442 = wk[312];
    const double a475 = wk[313];
    const double a482 = wk[314];
    const double a486 = wk[315];
    const double a499 = wk[317];
    const double a502 = wk[318];
    const double a514 = wk[321];
    const double a516 = wk[322];
    const double a524 = wk[324];
    const double a526 = wk[325];
    const double a531 = wk[327];
    const double a536 = wk[328];
    const double a537 = wk[329];
    const double a548 = wk[330];
    const double a551 = wk[331];
    const double a565 = wk[334];
    const double a567 = wk[335];
    const double a570 = wk[336];
    const double a572 = wk[337];
    const double a577 = wk[339];
    const double a582 = wk[340];
    const double a595 = wk[345];
    const double a605 = wk[346];
    const double a609 = wk[347];
    const double a618 = wk[349];
    const double a624 = wk[351];
    const double a626 = wk[352];
    const double a631 = wk[353];
    const double a634 = wk[354];
    const double a636 = wk[355];
    const double a660 = wk[363];
    const double a661 = wk[364];
    const double a662 = wk[365];
    const double a664 = wk[366];
    const double a669 = wk[367];
    const double a671 = wk[368];
    const double a672 = wk[369];
    const double a690 = wk[370];
    const double a691 = wk[371];
    const double a695 = wk[372];
    const double a696 = wk[373];
    const double a698 = wk[374];
    const double a699 = wk[375];
    const double a701 = wk[376];
    const double a713 = wk[377];
    const double a714 = a298*a701 - a309*p[54];
    const double a715 = a695 - a306*a303;
    pd[210] = (a53*a713 + a714*a269) + a715*p[52];
    pd[262] = (a54*a713 + a280*a714) + a715*p[53];
    pd[294] = (a55*a713 + a300*a714) + a715*p[54];
    const double a716 = 2.7530109693450697*a52;
    const double a717 = a716*p[54];
    const double a718 = a716*p[53];
    const double a719 = a52*p[52];
    const double a720 = 2.7530109693450697*a719;
    const double a721 = (a717*p[62] + a718*p[61]) + a720*p[60];
    const double a722 = p[59]*(-(p[48] + p[51]));
    const double a723 = a3*p[59];
    const double a724 = a722*a281 + a723*a301;
    const double a725 = a661 + a664;
    pd[9] = (a721 + a724) + a725*p[52] - a40*a47;
    const double a726 = (a717*p[64] + a718*p[63]) + a720*p[61];
    const double a727 = p[59]*(-(p[46] + p[49]));
    const double a728 = a5*p[59];
    const double a729 = a727*a301 + a728*a270;
    pd[12] = (a726 + a729) + a725*p[53] - a40*a50;
    const double a730 = (a717*p[65] + a718*p[64]) + a720*p[62];
    const double a731 = a7*p[59];
    const double a732 = p[59]*(-(p[47] + p[50]));
    const double a733 = a731*a281 + a732*a270;
    pd[15] = (a730 + a733) + a725*p[54] - a40*a48;
    const double a734 = 1.0/a662;
    const double a735 = a734*a385;
    const double a736 = a289*a735;
    const double a737 = a735*a275;
    const double a738 = a735*a310;
    const double a739 = (a736 + a737) + (a738 + a38);
    const double a740 = (a739 + a717*a730) + (a718*a726 + a720*a721);
    if (!(a740 > 0.0) || !isfinite(a740)) return 2;
    const double a741 = 1.0/a740;
    pd[18] = a741;
    const double a742 = a273*a741;
    pd[316] = a742;
    const double a743 = a286*a741;
    pd[326] = a743;
    const double a744 = a308*a741;
    pd[337] = a744;
    const double a745 = a6*a723;
    const double a746 = a4*a722;
    const double a747 = 2.7530109693450697*a734;
    const double a748 = a267*p[60];
    const double a749 = a298*a747;
    const double a750 = a279*a747;
    const double a751 = -((a747*a748 + a749*p[62]) + a750*p[61]);
    pd[24] = ((a669 + a745) + (a746 + a751)) + a47*a303;
    const double a752 = a6*a727;
    const double a753 = a8*a728;
    const double a754 = a267*a747;
    const double a755 = -((a749*p[64] + a750*p[63]) + a754*p[61]);
    pd[28] = ((a671 + a752) + (a753 + a755)) + a50*a303;
    const double a756 = a4*a731;
    const double a757 = a8*a732;
    const double a758 = -((a749*p[65] + a750*p[64]) + a754*p[62]);
    pd[30] = ((a672 + a756) + (a757 + a758)) + a48*a303;
    const double a759 = 9.5615568204232684*a734;
    const double a760 = a298*a759;
    const double a761 = a279*a759;
    const double a762 = (a748*a759 + a760*p[62]) + a761*p[61];
    pd[33] = (a696 + a762) + a62*a303 - (a745 + a746);
    const double a763 = a267*a759;
    const double a764 = (a760*p[64] + a761*p[63]) + a763*p[61];
    pd[37] = (a698 + a764) + a51*a303 - (a752 + a753);
    const double a765 = (a760*p[65] + a761*p[64]) + a763*p[62];
    pd[38] = (a699 + a765) + a63*a303 - (a756 + a757);
    const double a766 = a386*p[54];
    const double a767 = a388*p[53];
    const double a768 = a391*p[52];
    const double a769 = -((a766 + a767) + a768);
    const double a770 = (a769 + a717*a765) + (a718*a764 + a720*a762);
    pd[34] = a770;
    const double a771 = a770*a741;
    pd[312] = a771;
    const double a772 = (a766 + a767) + a768;
    const double a773 = a719*a751;
    const double a774 = a755*p[53];
    const double a775 = (a772 + 2.7530109693450697*a773) + (a716*a774 + a717*a758);
    pd[26] = a775;
    const double a776 = a775*a741;
    pd[310] = a776;
    const double a777 = 9.5615568204232684*a52;
    const double a778 = a777*p[54];
    const double a779 = a778*p[62];
    const double a780 = a777*p[53];
    const double a781 = a780*p[61];
    const double a782 = 9.5615568204232684*a719;
    const double a783 = a782*p[60];
    const double a784 = a690 + a691;
    pd[19] = ((a724 + a779) + (a781 + a783)) + a40*a62 - a784*p[52];
    const double a785 = a778*p[64];
    const double a786 = a780*p[63];
    const double a787 = a782*p[61];
    pd[21] = ((a729 + a785) + (a786 + a787)) + a40*a51 - a784*p[53];
    const double a788 = a778*p[65];
    const double a789 = a780*p[64];
    const double a790 = a782*p[62];
    pd[22] = ((a733 + a788) + (a789 + a790)) + a40*a63 - a784*p[54];
    const double a791 = a719*(-((a779 + a781) + a783));
    const double a792 = -((a788 + a789) + a790);
    const double a793 = -((a785 + a786) + a787);
    const double a794 = (2.7530109693450697*a791 + a717*a792) + a718*a793 - ((a736 + a737) + a738);
    pd[20] = a794;
    const double a795 = a794*a741;
    const double a796 = a739 - ((9.5615568204232684*a791 + a778*a792) + (a780*a793 + a794*a795));
    if (!(a796 > 0.0) || !isfinite(a796)) return 2;
    pd[309] = a795;
    const double a797 = 1.0/a796;
    pd[23] = a797;
    const double a798 = a769 - ((9.5615568204232684*a773 + a777*a774) + (a778*a758 + a794*a776));
    pd[27] = a798;
    const double a799 = a772 - ((a778*a765 + a780*a764) + (a782*a762 + a794*a771));
    pd[35] = a799;
    const double a800 = a274 - (a271 + a794*a742);
    pd[63] = a800;
    const double a801 = a285 - (a282 + a794*a743);
    pd[101] = a801;
    const double a802 = a306 - (a302 + a794*a744);
    pd[132] = a802;
    const double a803 = a798*a797;
    pd[311] = a803;
    const double a804 = a799*a797;
    pd[313] = a804;
    const double a805 = a800*a797;
    pd[317] = a805;
    const double a806 = a307 + a41 - (a775*a742 + a798*a805);
    pd[64] = a806;
    const double a807 = a801*a797;
    pd[327] = a807;
    const double a808 = a42 + a305 - (a775*a743 + a798*a807);
    pd[102] = a808;
    const double a809 = a802*a797;
    pd[338] = a809;
    const double a810 = a43 + a284 - (a775*a744 + a798*a809);
    pd[133] = a810;
    const double a811 = a262*a385;
    const double a812 = a255*a385;
    const double a813 = a259*a385;
    const double a814 = (a811 + a812) + (a813 + a38);
    const double a815 = a814 - (((a749*a758 + a750*a755) + (a754*a751 + a775*a776)) + a798*a803);
    if (!(a815 > 0.0) || !isfinite(a815)) return 2;
    const double a816 = 1.0/a815;
    pd[32] = a816;
    const double a817 = -(((a811 + a812) + (a813 + a749*a765)) + ((a750*a764 + a754*a762) + (a775*a771 + a798*a804)));
    pd[36] = a817;
    const double a818 = a817*a816;
    const double a819 = (a814 + a760*a765) + (a761*a764 + a763*a762) - ((a770*a771 + a799*a804) + a817*a818);
    if (!(a819 > 0.0) || !isfinite(a819)) return 2;
    pd[314] = a818;
    const double a820 = 1.0/a819;
    pd[39] = a820;
    const double a821 = a806*a816;
    pd[318] = a821;
    const double a822 = a58 - ((a307 + a770*a742) + (a799*a805 + a817*a821));
    pd[65] = a822;
    const double a823 = a822*a820;
    pd[319] = a823;
    const double a824 = a808*a816;
    pd[328] = a824;
    const double a825 = a59 - ((a305 + a770*a743) + (a799*a807 + a817*a824));
    pd[103] = a825;
    const double a826 = a825*a820;
    pd[329] = a826;
    const double a827 = a810*a816;
    pd[339] = a827;
    const double a828 = a60 - ((a284 + a770*a744) + (a799*a809 + a817*a827));
    pd[134] = a828;
    const double a829 = a828*a820;
    pd[340] = a829;
    const double a830 = p[0] + p[59];
    const double a831 = 0.26666666666666661*a177;
    const double a832 = 0.33333333333333343*a175;
    const double a833 = 0.39999999999999997*a176;
    const double a834 = (a831 + a832) + a833;
    const double a835 = a834*a402;
    const double a836 = ((a256 + a107) + (a206 + a276)) + ((a830 + a400*a835) + (a834*a399 + a835*(a103*a103))) - ((((a352*a353 + a375*a376) + (a273*a742 + a800*a805)) + ((a806*a821 + a822*a823) + (a209*a210 + a212*a213))) + (a67*a68 + a87*a88));
    if (!(a836 > 0.0) || !isfinite(a836)) return 2;
    const double a837 = 1.0/a836;
    pd[92] = a837;
    const double a838 = a103*a835;
    const double a839 = a834*p[86];
    const double a840 = ((a115 + a295) + (a293 + a231)) + ((a170*a838 + a835*a406) + a839*p[85]) - ((((a352*a355 + a375*a378) + (a273*a743 + a800*a807)) + ((a806*a824 + a822*a826) + (a209*a236 + a212*a239))) + (a67*a71 + a87*a91));
    pd[108] = a840;
    const double a841 = a840*a837;
    const double a842 = ((a830 + a110) + (a260 + a290)) + ((a229 + a834*a414) + (a835*a415 + a835*(a170*a170))) - ((((a354*a355 + a377*a378) + (a840*a841 + a286*a743)) + ((a801*a807 + a808*a824) + (a825*a826 + a235*a236))) + ((a238*a239 + a70*a71) + a90*a91));
    if (!(a842 > 0.0) || !isfinite(a842)) return 2;
    pd[336] = a841;
    const double a843 = 1.0/a842;
    pd[123] = a843;
    const double a844 = a835*p[84];
    const double a845 = ((a118 + a320) + (a224 + a318)) + ((a173*a838 + a834*a411) + a844*p[82]) - ((((a352*a357 + a375*a380) + (a273*a744 + a800*a809)) + ((a806*a827 + a822*a829) + (a209*a199 + a212*a202))) + (a67*a74 + a87*a94));
    pd[139] = a845;
    const double a846 = a845*a837;
    pd[347] = a846;
    const double a847 = ((a321 + a232) + (a323 + a121)) + ((a839*p[87] + a844*p[83]) + a170*a173*a835) - ((((a354*a357 + a377*a380) + (a840*a846 + a286*a744)) + ((a801*a809 + a808*a827) + (a825*a829 + a235*a199))) + ((a238*a202 + a70*a74) + a90*a94));
    pd[140] = a847;
    const double a848 = a847*a843;
    const double a849 = ((a830 + a263) + (a112 + a311)) + ((a195 + a834*a416) + (a835*a417 + a835*(a173*a173))) - ((((a356*a357 + a379*a380) + (a845*a846 + a847*a848)) + ((a308*a744 + a802*a809) + (a810*a827 + a828*a829))) + ((a198*a199 + a201*a202) + (a73*a74 + a93*a94)));
    if (!(a849 > 0.0) || !isfinite(a849)) return 2;
    pd[348] = a848;
    const double a850 = 1.0/a849;
    pd[151] = a850;
    const double a851 = (a100*p[79] + a102*p[81]) + a101*p[80];
    const double a852 = a340*a851;
    const double a853 = a341*a851;
    const double a854 = a342*a851;
    const double a855 = a401*p[89];
    const double a856 = 0.019207717649999852*a855;
    const double a857 = a401*p[93];
    const double a858 = 0.38194212517728393*a857;
    const double a859 = a401*p[91];
    const double a860 = 0.16767590088262693*a859;
    const double a861 = -(((a852 + a853) + (a854 + a856)) + (a858 + a860));
    const double a862 = a359*p[85] + a100*a861;
    pd[541] = a862;
    const double a863 = a104*a861;
    pd[175] = (a104*a862 + a100*(a863 + a100*a422)) + p[85]*(a360 + a422*p[85]);
    pd[565] = a863;
    const double a864 = a359*p[86] + a101*a861;
    pd[542] = a864;
    const double a865 = a359*p[87] + a102*a861;
    pd[543] = a865;
    const double a866 = a171*a861;
    pd[566] = a866;
    const double a867 = a174*a861;
    pd[567] = a867;
    const double a868 = a866 + a101*a422;
    const double a869 = a361 + a422*p[86];
    pd[195] = (a104*a864 + a100*a868) + a869*p[85];
    pd[253] = (a171*a864 + a101*a868) + a869*p[86];
    const double a870 = a867 + a102*a422;
    const double a871 = a362 + a422*p[87];
    pd[221] = (a104*a865 + a100*a870) + a871*p[85];
    pd[273] = (a171*a865 + a101*a870) + a871*p[86];
    pd[305] = (a174*a865 + a102*a870) + a871*p[87];
    const double a872 = ((a852 + a853) + (a854 + a856)) + (a858 + a860);
    const double a873 = a359*a100 + a872*p[85];
    wk[378] = a873;
    const double a874 = a873*a180;
    pd[358] = a874;
    const double a875 = a359*a101 + a872*p[86];
    wk[379] = a875;
    const double a876 = a875*a180;
    pd[369] = a876;
    const double a877 = a359*a102 + a872*p[87];
    wk[380] = a877;
    const double a878 = a877*a180;
    wk[381] = a878;
    pd[380] = a878;
    const double a879 = a851*a363;
    const double a880 = 0.18939852668446247*a857;
    const double a881 = a851*a364;
    const double a882 = a851*a365;
    const double a883 = 0.070953887219302389*a855;
    const double a884 = 0.20921142635154705*a859;
    const double a885 = a879 + a880 - ((a881 + a882) + (a883 + a884));
    const double a886 = a100*a885 + a381*p[85];
    pd[572] = a886;
    const double a887 = a104*a885;
    pd[176] = (a104*a886 + a100*(a887 + a100*a423)) + p[85]*(a382 + a423*p[85]);
    pd[586] = a887;
    const double a888 = a101*a885 + a381*p[86];
    pd[573] = a888;
    const double a889 = a102*a885 + a381*p[87];
    pd[574] = a889;
    const double a890 = a171*a885;
    pd[587] = a890;
    const double a891 = a174*a885;
    pd[588] = a891;
    const double a892 = a890 + a101*a423;
    const double a893 = a383 + a423*p[86];
    pd[196] = (a104*a888 + a100*a892) + a893*p[85];
    pd[254] = (a171*a888 + a101*a892) + a893*p[86];
    const double a894 = a891 + a102*a423;
    const double a895 = a384 + a423*p[87];
    pd[222] = (a104*a889 + a100*a894) + a895*p[85];
    pd[274] = (a171*a889 + a101*a894) + a895*p[86];
    pd[306] = (a174*a889 + a102*a894) + a895*p[87];
    const double a896 = (a881 + a882) + (a883 + a884) - (a879 + a880);
    const double a897 = a100*a381 + a896*p[85] - a182*a874;
    wk[382] = a897;
    const double a898 = a897*a186;
    pd[359] = a898;
    const double a899 = a101*a381 + a896*p[86] - a182*a876;
    wk[383] = a899;
    const double a900 = a899*a186;
    pd[370] = a900;
    const double a901 = a102*a381 + a896*p[87] - a182*a878;
    wk[384] = a901;
    const double a902 = a901*a186;
    wk[385] = a902;
    pd[381] = a902;
    const double a903 = a358*a831;
    const double a904 = a358*a832;
    const double a905 = a358*a833;
    const double a906 = -((a903 + a904) + a905);
    const double a907 = a851*a831;
    const double a908 = a851*a832;
    const double a909 = a851*a833;
    const double a910 = 0.23111111111111107*a857;
    const double a911 = 0.18888888888888894*a859;
    const double a912 = 0.079999999999999988*a855;
    const double a913 = ((a907 + a908) + (a909 + a910)) + (a911 + a912);
    const double a914 = a100*a906 + a913*p[85];
    const double a915 = (a903 + a904) + a905;
    const double a916 = a831*a418;
    const double a917 = a832*a418;
    const double a918 = a833*a418;
    const double a919 = -((a916 + a917) + a918);
    const double a920 = a104*a915 + a919*p[85];
    const double a921 = a23*a424;
    const double a922 = a426*a21;
    const double a923 = a921 + a922;
    const double a924 = a923*p[72] - a28*a65;
    const double a925 = a22*a442;
    const double a926 = a23*a233*p[72];
    const double a927 = a925 - a926;
    const double a928 = a40*a288;
    const double a929 = a294*a303;
    const double a930 = a928 - a929;
    const double a931 = a660*a38;
    const double a932 = a662*a19;
    const double a933 = a931 + a932;
    const double a934 = a933*p[52] - a291*a40;
    const double a935 = -(((a907 + a908) + (a909 + a910)) + (a911 + a912));
    const double a936 = (a916 + a917) + a918;
    const double a937 = a104*a935 + a100*a936;
    const double a938 = -(a921 + a922);
    const double a939 = a28*a233 + a207*a938;
    const double a940 = -(a931 + a932);
    const double a941 = a291*a303 + a940*a269;
    pd[59] = (((a104*a914 + a100*a920) + (a207*a924 + a81*a927)) + ((a53*a930 + a934*a269) + (a937*p[85] + a939*p[72]))) + a941*p[52] - (a352*a874 + a375*a898);
    pd[93] = (((a722 + a171*a914) + (a101*a920 + a54*a930)) + ((a230*a924 + a82*a927) + (a934*a280 + a937*p[86]))) + (a939*p[73] + a941*p[53]) - ((p[3] + a354*a874) + a377*a898);
    pd[124] = (((a723 + p[2]) + (a174*a914 + a102*a920)) + ((a55*a930 + a83*a927) + (a196*a924 + a934*a300))) + ((a937*p[87] + a939*p[74]) + a941*p[54]) - (a356*a874 + a379*a898);
    const double a942 = a101*a906 + a913*p[86];
    const double a943 = a171*a915 + a919*p[86];
    const double a944 = a923*p[73] - a65*a29;
    const double a945 = a22*a475;
    const double a946 = a114*a233;
    const double a947 = a945 - a946;
    const double a948 = a287*a40;
    const double a949 = a303*a38*p[53];
    const double a950 = a948 - a949;
    const double a951 = a933*p[53] - a40*a395;
    const double a952 = a171*a935 + a101*a936;
    const double a953 = a230*a938 + a29*a233;
    const double a954 = a395*a303 + a940*a280;
    pd[70] = (((a728 + p[3]) + (a104*a942 + a100*a943)) + ((a207*a944 + a81*a947) + (a53*a950 + a951*a269))) + ((a952*p[85] + a953*p[72]) + a954*p[52]) - (a352*a876 + a375*a900);
    pd[109] = (((a171*a942 + a101*a943) + (a54*a950 + a230*a944)) + ((a82*a947 + a951*a280) + (a952*p[86] + a953*p[73]))) + a954*p[53] - (a354*a876 + a377*a900);
    pd[141] = (((a727 + a174*a942) + (a102*a943 + a55*a950)) + ((a83*a947 + a196*a944) + (a951*a300 + a952*p[87]))) + (a953*p[74] + a954*p[54]) - ((p[1] + a356*a876) + a379*a900);
    const double a955 = a102*a906 + a913*p[87];
    const double a956 = a174*a915 + a919*p[87];
    const double a957 = a923*p[74] - a30*a65;
    const double a958 = a22*a482;
    wk[386] = a958;
    const double a959 = a117*a233;
    const double a960 = a958 - a959;
    const double a961 = a299*a40;
    const double a962 = a319*a303;
    wk[387] = a962;
    const double a963 = a961 - a962;
    const double a964 = a174*a935 + a102*a936;
    const double a965 = a30*a233 + a196*a938;
    const double a966 = a933*p[54] - a316*a40;
    const double a967 = a316*a303 + a940*a300;
    pd[81] = (((a732 + a104*a955) + (a100*a956 + a207*a957)) + ((a81*a960 + a53*a963) + (a964*p[85] + a965*p[72]))) + (a966*a269 + a967*p[52]) - ((p[2] + a352*a878) + a375*a902);
    pd[112] = (((a731 + p[1]) + (a171*a955 + a101*a956)) + ((a54*a963 + a230*a957) + (a82*a960 + a964*p[86]))) + ((a965*p[73] + a966*a280) + a967*p[53]) - (a354*a878 + a377*a902);
    pd[148] = (((a174*a955 + a102*a956) + (a55*a963 + a83*a960)) + ((a196*a957 + a964*p[87]) + (a965*p[74] + a966*a300))) + a967*p[54] - (a356*a878 + a379*a902);
    const double a968 = (a358*a358);
    const double a969 = (a831*a968 + a832*a968) + a833*a968;
    const double a970 = (a851*a851);
    const double a971 = (((a831*a970 + a832*a970) + (a833*a970 + 0.021333333333333329*a105*p[89])) + ((0.15999999999999998*a851*a855 + 0.37777777777777788*a851*a859) + (0.20187654320987652*a105*p[93] + 0.11012345679012349*a105*p[91]))) + 0.46222222222222215*a851*a857;
    const double a972 = a969 + a971;
    const double a973 = -(((a851*a916 + a851*a917) + (a909*a418 + a910*a418)) + (a911*a418 + a912*a418));
    const double a974 = -((a358*a916 + a358*a917) + a905*a418);
    wk[388] = a974;
    const double a975 = (a418*a418);
    const double a976 = (a831*a975 + a832*a975) + a833*a975;
    const double a977 = a969 + a976;
    const double a978 = -(((a358*a907 + a358*a910) + (a358*a911 + a358*a912)) + (a851*a904 + a851*a905));
    wk[389] = a978;
    const double a979 = a23*(a65*a65);
    const double a980 = (a23*(a424*a424) + 0.33333333333333331*a165*p[75]) + a22*a424*a426;
    const double a981 = a979 + a980;
    const double a982 = -(a233*a921 + a233*a922);
    const double a983 = a23*(a233*a233);
    const double a984 = a983 + a979;
    const double a985 = -(a65*a921 + a65*a922);
    wk[390] = a985;
    const double a986 = a38*(a303*a303);
    const double a987 = a38*(a40*a40);
    const double a988 = a986 + a987;
    const double a989 = -(a303*a931 + a303*a932);
    wk[391] = a989;
    const double a990 = -(a40*a931 + a40*a932);
    const double a991 = (a38*(a660*a660) + 0.33333333333333331*a161*p[55]) + a662*a660*a37;
    const double a992 = a987 + a991;
    wk[392] = a992;
    const double a993 = a986 + a991;
    const double a994 = a983 + a980;
    wk[393] = a994;
    const double a995 = a976 + a971;
    wk[394] = a995;
    pd[152] = ((((p[4] + p[60]) + (a104*((a104*a972 + a100*a973) + a974*p[85]) + a100*((a104*a973 + a100*a977) + a978*p[85]))) + ((a207*(a207*a981 + a81*a982 - a65*a926) + a81*((a207*a982 + a81*a984) + a985*p[72])) + (a53*((a53*a988 + a989*a269) + a990*p[52]) + a595*a626))) + (((a537*a567 + a486*a516) + (a570*p[31] + a570*p[29])) + ((a524*p[19] + a524*p[17]) + (a17*a605 + a634*p[43])))) + (((a634*p[41] + a499*a15) + (a16*a548 + a269*(a53*a989 + a992*a269 - a40*a929))) + ((p[52]*(a53*a990 + a993*p[52] - a303*a928) + p[72]*(a81*a985 + a994*p[72] - a233*a925)) + p[85]*((a104*a974 + a100*a978) + a995*p[85]))) - (((a132*a133 + a873*a874) + (a897*a898 + a327*a326)) + a135*a136);
    const double a996 = (a171*a972 + a101*a973) + a974*p[86];
    const double a997 = (a171*a973 + a101*a977) + a978*p[86];
    const double a998 = a230*a981 + a82*a982 - a65*a946;
    const double a999 = (a230*a982 + a82*a984) + a985*p[73];
    const double a1000 = (a54*a988 + a989*a280) + a990*p[53];
    const double a1001 = a54*a989 + a992*a280 - a40*a949;
    const double a1002 = a82*a985 + a994*p[73] - a233*a945;
    const double a1003 = (a171*a974 + a101*a978) + a995*p[86];
    const double a1004 = a54*a990 + a993*p[53] - a303*a948;
    pd[179] = ((((p[5] + p[61]) + (a131*p[14] + a336*p[37])) + ((a104*a996 + a100*a997) + (a329*p[13] + a207*a998))) + (((a81*a999 + a53*a1000) + (a324*p[26] + a595*a631)) + ((a537*a582 + a325*p[26]) + (a486*a536 + a17*a618)))) + (((a15*a531 + a16*a577) + (a1001*a269 + a1002*p[72])) + ((a1003*p[85] + a1004*p[52]) + a134*p[38])) - (((a132*a331 + a873*a876) + (a897*a900 + a335*a326)) + a135*a339);
    pd[231] = ((((p[7] + p[63]) + (a171*a996 + a101*a997)) + ((a54*a1000 + a230*a998) + (a82*a999 + a595*a636))) + (((a609*a17 + a624*p[43]) + (a624*p[41] + a537*a572)) + ((a551*a16 + a565*p[31]) + (a565*p[29] + a486*a526)))) + (((a502*a15 + a514*p[19]) + (a514*p[17] + a1001*a280)) + ((a1002*p[73] + a1003*p[86]) + a1004*p[53])) - (((a334*a335 + a875*a876) + (a899*a900 + a338*a339)) + a330*a331);
    const double a1005 = (a174*a972 + a102*a973) + a974*p[87];
    wk[395] = a1005;
    const double a1006 = (a174*a973 + a102*a977) + a978*p[87];
    wk[396] = a1006;
    const double a1007 = a83*a982 + a196*a981 - a65*a959;
    wk[397] = a1007;
    const double a1008 = (a83*a984 + a196*a982) + a985*p[74];
    wk[398] = a1008;
    const double a1009 = (a55*a988 + a989*a300) + a990*p[54];
    wk[399] = a1009;
    const double a1010 = a55*a990 + a993*p[54] - a303*a961;
    wk[400] = a1010;
    return 0;
}

/* part 5 of 5 of boomsat_prepare_ (one straight-line program cut into functions that
 * compile fast; wk hands values on to later parts) */
static int boomsat_prepare_4_(const double *restrict p, double *restrict pd, double *restrict wk)
{
    const double a15 = wk[9];
    const double a16 = wk[10];
    const double a17 = wk[11];
    const double a35 = wk[23];
    const double a36 = wk[24];
    const double a40 = wk[28];
    const double a53 = wk[41];
    const double a54 = wk[42];
    const double a55 = wk[43];
    const double a81 = wk[68];
    const double a82 = wk[69];
    const double a83 = wk[70];
    const double a100 = wk[87];
    const double a101 = wk[88];
    const double a102 = wk[89];
    const double a104 = wk[91];
    const double a131 = wk[112];
    const double a132 = wk[113];
    const double a134 = wk[115];
    const double a135 = wk[116];
    const double a155 = wk[130];
    const double a156 = wk[131];
    const double a157 = wk[132];
    const double a158 = wk[133];
    const double a159 = wk[134];
    const double a160 = wk[135];
    const double a171 = wk[140];
    const double a174 = wk[143];
    const double a196 = wk[156];
    const double a207 = wk[167];
    const double a230 = wk[177];
    const double a233 = wk[180];
    const double a269 = wk[196];
    const double a280 = wk[205];
    const double a300 = wk[222];
    const double a324 = wk[244];
    const double a325 = wk[245];
    const double a326 = wk[246];
    const double a328 = wk[248];
    const double a330 = wk[250];
    const double a332 = wk[252];
    const double a333 = wk[253];
    const double a334 = wk[254];
    const double a337 = wk[257];
    const double a338 = wk[258];
    const double a486 = wk[315];
    const double a495 = wk[316];
    const double a508 = wk[319];
    const double a512 = wk[320];
    const double a521 = wk[323];
    const double a530 = wk[326];
    const double a537 = wk[329];
    const double a554 = wk[332];
    const double a563 = wk[333];
    const double a576 = wk[338];
    const double a583 = wk[341];
    const double a588 = wk[342];
    const double a589 = wk[343];
    const double a594 = wk[344];
    const double a595 = wk[345];
    const double a611 = wk[348];
    const double a622 = wk[350];
    const double a640 = wk[356];
    const double a641 = wk[357];
    const double a646 = wk[358];
    const double a647 = wk[359];
    const double a652 = wk[360];
    const double a653 = wk[361];
    const double a659 = wk[362];
    const double a873 = wk[378];
    const double a875 = wk[379];
    const double a877 = wk[380];
    const double a878 = wk[381];
    const double a897 = wk[382];
    const double a899 = wk[383];
    const double a901 = wk[384];
    const double a902 = wk[385];
    const double a958 = wk[386];
    const double a962 = wk[387];
    const double a974 = wk[388];
    const double a978 = wk[389];
    const double a985 = wk[390];
    const double a989 = wk[391];
    const double a992 = wk[392];
    const double a994 = wk[393];
    const double a995 = wk[394];
    const double a1005 = wk[395];
    const double a1006 = wk[396];
    const double a1007 = wk[397];
    const double a1008 = wk[398];
    const double a1009 = wk[399];
    const double a1010 = wk[400];
    const double a1011 = (a174*a974 + a102*a978) + a995*p[87];
    const double a1012 = a55*a989 + a992*a300 - a40*a962;
    const double a1013 = a83*a985 + a994*p[74] - a233*a958;
    pd[205] = ((((p[6] + p[62]) + (a131*p[15] + a158*p[37])) + ((a104*a1005 + a100*a1006) + (a207*a1007 + a81*a1008))) + (((a53*a1009 + a155*p[13]) + (a324*p[27] + a595*a646)) + ((a537*a588 + a325*p[27]) + (a486*a521 + a17*a641)))) + (((a15*a508 + a16*a583) + (a1010*p[52] + a1011*p[85])) + ((a1012*a269 + a1013*p[72]) + a134*p[39])) - (((a132*a157 + a873*a878) + (a897*a902 + a36*a326)) + a135*a160);
    pd[257] = ((((p[8] + p[64]) + (a328*p[15] + a158*p[38])) + ((a171*a1005 + a101*a1006) + (a54*a1009 + a230*a1007))) + (((a82*a1008 + a155*p[14]) + (a595*a652 + a537*a594)) + ((a486*a659 + a17*a647) + (a15*a653 + a16*a589)))) + (((a332*p[27] + a333*p[27]) + (a1010*p[53] + a1011*p[86])) + ((a280*a1012 + a1013*p[73]) + a337*p[39])) - (((a334*a36 + a875*a878) + (a899*a902 + a338*a160)) + a330*a157);
    pd[283] = ((((p[9] + p[65]) + (a174*a1005 + a102*a1006)) + ((a55*a1009 + a83*a1008) + (a196*a1007 + a595*a640))) + (((a622*p[43] + a622*p[41]) + (a611*a17 + a537*a576)) + ((a563*p[31] + a563*p[29]) + (a554*a16 + a486*a530)))) + (((a512*p[19] + a512*p[17]) + (a495*a15 + a300*a1012)) + ((a1010*p[54] + a1011*p[87]) + a1013*p[74])) - (((a877*a878 + a35*a36) + (a901*a902 + a159*a160)) + a156*a157);
    return 0;
}

/* pd = the parameter-only quantities of p.  0 ok, 2 a parameter-only pivot <= 0 or non-finite */
static int boomsat_prepare_(const double *restrict p, double *restrict pd)
{
    double wk[401];
    if (boomsat_prepare_0_(p, pd, wk)) return 2;
    if (boomsat_prepare_1_(p, pd, wk)) return 2;
    if (boomsat_prepare_2_(p, pd, wk)) return 2;
    if (boomsat_prepare_3_(p, pd, wk)) return 2;
    if (boomsat_prepare_4_(p, pd, wk)) return 2;
    return 0;
}

/* the prepared functions' check of pd: 1/d of the 16 parameter-only pivots
 * must be > 0; the entries the function does not read, [from, to), are scanned:
 * a non-finite entry that it reads makes a result non-finite or fails a pivot check (every
 * operation of the prepared programs carries NaN and Inf along), and the caller then scans
 * the whole of pd.  0 ok, 1 non-finite, 2 a pivot not > 0 */
static int boomsat_check_pd_(const double *restrict pd, int from, int to)
{
    if (!boomsat_finite_(pd + from, to - from)) return 1;
    if (!(pd[386] > 0.0) ||
        !(pd[385] > 0.0) ||
        !(pd[384] > 0.0) ||
        !(pd[18] > 0.0) ||
        !(pd[23] > 0.0) ||
        !(pd[32] > 0.0) ||
        !(pd[39] > 0.0) ||
        !(pd[46] > 0.0) ||
        !(pd[50] > 0.0) ||
        !(pd[54] > 0.0) ||
        !(pd[58] > 0.0) ||
        !(pd[383] > 0.0) ||
        !(pd[382] > 0.0) ||
        !(pd[92] > 0.0) ||
        !(pd[123] > 0.0) ||
        !(pd[151] > 0.0))
        return boomsat_finite_(pd, BOOMSAT_NPD) ? 2 : 1;
    return 0;
}

/* xdot from (x, u, pd): Phi's state-dependent entries, the factorization, the substitutions
 * and xdot in one body.  0 ok, 2 a pivot <= 0 or non-finite, 3 (chk 1) an element of
 * xdot[0], xdot[1], xdot[2], xdot[3], xdot[4], xdot[5], xdot[6], xdot[7], xdot[8], xdot[9], xdot[10], xdot[11], xdot[12], xdot[13], xdot[14], xdot[15], xdot[16], xdot[17], xdot[18], xdot[19], xdot[20], xdot[21], xdot[30], xdot[32], xdot[33] is non-finite (these outputs' inputs together are
 * every input the body reads: a non-finite input makes one non-finite or fails a pivot),
 * 3 (chk 2, u and pd known finite) xdot[32], xdot[33] is non-finite (their inputs
 * hold every entry of x);
 * xdot is written only on 0, and then, if vb is not NULL, the velocities
 * the body computes, vb[boomsat_rhs_vbar_slot[j]] */
static int boomsat_rhs_core_(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, int chk, double *restrict vb)
{
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[9], x[10], x[11], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double t0 = boomsat_cs0;
    const double t1 = boomsat_sn0;
    const double t2 = t0*t1;
    const double t3 = (t0*t0);
    const double t4 = boomsat_cs1;
    const double t5 = boomsat_sn1;
    const double t6 = t4*t5;
    const double t7 = (t4*t4);
    const double t8 = boomsat_cs2;
    const double t9 = boomsat_sn2;
    const double t10 = t8*t9;
    const double t11 = (t8*t8);
    const double t12 = x[25] - x[24];
    const double t13 = x[23] - x[22];
    const double t14 = pd[4]*t12 + pd[5]*t13 - pd[3];
    const double t15 = x[24] - x[25];
    const double t16 = x[22] - x[23];
    const double t17 = (pd[0] + pd[1]*t15) + pd[2]*t16;
    const double t18 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t19 = -(x[22]*x[24] + x[23]*x[25]);
    const double t20 = (x[26]*x[26]) + (x[27]*x[27]);
    const double t21 = -(x[26]*x[28] + x[27]*x[29]);
    const double t22 = (x[31]*x[31]);
    const double t23 = (x[30]*x[30]);
    const double t24 = x[30]*x[31];
    const double t25 = (x[24]*x[24]) + (x[25]*x[25]);
    const double t26 = (x[28]*x[28]) + (x[29]*x[29]);
    const double t27 = pd[9] + pd[11]*x[25] - pd[10]*x[24];
    const double t28 = pd[18]*t27;
    const double t29 = pd[11]*x[24] - ((pd[19] + pd[10]*x[25]) + pd[20]*t28);
    const double t30 = pd[23]*t29;
    const double t31 = (pd[24] + pd[10]*x[22]) + pd[25]*x[23] - (pd[26]*t28 + pd[27]*t30);
    const double t32 = pd[32]*t31;
    const double t33 = (pd[33] + pd[10]*x[23]) + pd[25]*x[22] - ((pd[34]*t28 + pd[35]*t30) + pd[36]*t32);
    const double t34 = pd[39]*t33;
    const double t35 = pd[40] - pd[41]*x[28];
    const double t36 = pd[46]*t35;
    const double t37 = pd[47] - pd[41]*x[29];
    const double t38 = pd[50]*t37;
    const double t39 = pd[51] + pd[41]*x[26];
    const double t40 = pd[54]*t39;
    const double t41 = pd[55] + pd[41]*x[27];
    const double t42 = pd[58]*t41;
    const double t43 = (pd[59] + pd[60]*x[30]) + pd[61]*x[31] - (((pd[62]*t28 + pd[63]*t30) + (pd[64]*t32 + pd[65]*t34)) + ((pd[66]*t36 + pd[67]*t38) + (pd[68]*t40 + pd[69]*t42)));
    const double t44 = pd[92]*t43;
    const double t45 = pd[73]*x[23];
    const double t46 = pd[71]*x[25];
    const double t47 = pd[74]*x[22];
    const double t48 = pd[72]*x[24];
    const double t49 = (((pd[93] + t45) + (t46 + pd[94]*x[26])) + ((pd[95]*x[27] + pd[96]*x[30]) + (pd[97]*x[31] + pd[98]*x[28]))) + pd[99]*x[29] - ((((t47 + t48) + (pd[100]*t28 + pd[101]*t30)) + ((pd[102]*t32 + pd[103]*t34) + (pd[104]*t36 + pd[105]*t38))) + ((pd[106]*t40 + pd[107]*t42) + pd[108]*t44));
    const double t50 = pd[123]*t49;
    const double t51 = pd[83]*x[24];
    const double t52 = pd[85]*x[22];
    const double t53 = pd[82]*x[25];
    const double t54 = pd[84]*x[23];
    const double t55 = (((pd[124] + t51) + (t52 + pd[125]*x[26])) + ((pd[126]*x[27] + pd[127]*x[30]) + (pd[128]*x[31] + pd[129]*x[28]))) + pd[130]*x[29] - ((((t53 + t54) + (pd[131]*t28 + pd[132]*t30)) + ((pd[133]*t32 + pd[134]*t34) + (pd[135]*t36 + pd[136]*t38))) + ((pd[137]*t40 + pd[138]*t42) + (pd[139]*t44 + pd[140]*t50)));
    const double t56 = pd[151]*t55;
    const double t57 = ((((pd[152] + pd[153]*t2) + (pd[154]*t3 + pd[155]*t6)) + ((pd[156]*t7 + pd[157]*t10) + (pd[158]*t11 + pd[159]*((t14*t14) + (t17*t17))))) + (((pd[160]*t18 + pd[161]*x[22]) + (pd[162]*x[23] + pd[163]*x[24])) + ((pd[164]*x[25] + pd[165]*t19) + (pd[166]*t20 + pd[167]*x[26])))) + ((((pd[168]*x[27] + pd[169]*x[28]) + (pd[170]*x[29] + pd[171]*t21)) + ((pd[172]*t22 + pd[173]*t23) + (pd[174]*t24 + pd[175]*x[30]))) + ((pd[176]*x[31] + pd[177]*t25) + pd[178]*t26)) - ((((t27*t28 + t31*t32) + (t33*t34 + t35*t36)) + ((t37*t38 + t39*t40) + (t41*t42 + t43*t44))) + ((t49*t50 + t29*t30) + t55*t56));
    const double t58 = pd[7]*t12 + pd[8]*t13 - pd[6];
    const double t59 = (pd[3] + pd[4]*t15) + pd[5]*t16;
    const double t60 = pd[12] + pd[14]*x[25] - pd[13]*x[24];
    const double t61 = pd[18]*t60;
    const double t62 = pd[14]*x[24] - ((pd[21] + pd[13]*x[25]) + pd[20]*t61);
    const double t63 = pd[23]*t62;
    const double t64 = (pd[28] + pd[13]*x[22]) + pd[29]*x[23] - (pd[26]*t61 + pd[27]*t63);
    const double t65 = pd[32]*t64;
    const double t66 = (pd[37] + pd[13]*x[23]) + pd[29]*x[22] - ((pd[34]*t61 + pd[35]*t63) + pd[36]*t65);
    const double t67 = pd[39]*t66;
    const double t68 = pd[42] - pd[43]*x[28];
    const double t69 = pd[46]*t68;
    const double t70 = pd[48] - pd[43]*x[29];
    const double t71 = pd[50]*t70;
    const double t72 = pd[52] + pd[43]*x[26];
    const double t73 = pd[54]*t72;
    const double t74 = pd[56] + pd[43]*x[27];
    const double t75 = pd[58]*t74;
    const double t76 = (((pd[70] + t47) + (t48 + pd[75]*x[26])) + ((pd[76]*x[27] + pd[77]*x[30]) + (pd[78]*x[31] + pd[79]*x[28]))) + pd[80]*x[29] - ((((t45 + t46) + (pd[62]*t61 + pd[63]*t63)) + ((pd[64]*t65 + pd[65]*t67) + (pd[66]*t69 + pd[67]*t71))) + (pd[68]*t73 + pd[69]*t75));
    const double t77 = pd[92]*t76;
    const double t78 = (pd[109] + pd[110]*x[30]) + pd[111]*x[31] - ((((pd[100]*t61 + pd[101]*t63) + (pd[102]*t65 + pd[103]*t67)) + ((pd[104]*t69 + pd[105]*t71) + (pd[106]*t73 + pd[107]*t75))) + pd[108]*t77);
    const double t79 = pd[123]*t78;
    const double t80 = pd[115]*x[23];
    const double t81 = pd[113]*x[25];
    const double t82 = pd[114]*x[24];
    const double t83 = pd[116]*x[22];
    const double t84 = (((pd[141] + t80) + (t81 + pd[142]*x[26])) + ((pd[143]*x[27] + pd[144]*x[30]) + (pd[145]*x[31] + pd[146]*x[28]))) + pd[147]*x[29] - ((((t82 + t83) + (pd[131]*t61 + pd[132]*t63)) + ((pd[133]*t65 + pd[134]*t67) + (pd[135]*t69 + pd[136]*t71))) + ((pd[137]*t73 + pd[138]*t75) + (pd[139]*t77 + pd[140]*t79)));
    const double t85 = pd[151]*t84;
    const double t86 = ((((pd[179] + pd[180]*t18) + (pd[181]*x[22] + pd[182]*x[23])) + ((pd[183]*x[24] + pd[184]*x[25]) + (pd[185]*t19 + pd[186]*t20))) + (((pd[187]*x[26] + pd[188]*x[27]) + (pd[189]*x[28] + pd[190]*x[29])) + ((pd[191]*t21 + pd[192]*t22) + (pd[193]*t23 + pd[194]*t24)))) + ((((pd[195]*x[30] + pd[196]*x[31]) + (pd[197]*t2 + pd[198]*t3)) + ((pd[199]*t6 + pd[200]*t7) + (pd[201]*t10 + pd[202]*t11))) + ((pd[203]*t25 + pd[204]*t26) + pd[159]*t17*t58)) - ((((t27*t61 + t63*t29) + (t31*t65 + t33*t67)) + ((t35*t69 + t37*t71) + (t39*t73 + t41*t75))) + ((t43*t77 + t49*t79) + t55*t85));
    const double t87 = 1.0/t57;
    const double t88 = t86*t87;
    const double t89 = ((((pd[231] + pd[159]*((t58*t58) + (t59*t59))) + (pd[232]*t2 + pd[233]*t3)) + ((pd[234]*t6 + pd[235]*t7) + (pd[236]*t10 + pd[237]*t11))) + (((pd[238]*t18 + pd[239]*x[22]) + (pd[240]*x[23] + pd[241]*x[24])) + ((pd[242]*x[25] + pd[243]*t19) + (pd[244]*t20 + pd[245]*x[26])))) + ((((pd[246]*x[27] + pd[247]*x[28]) + (pd[248]*x[29] + pd[249]*t21)) + ((pd[250]*t22 + pd[251]*t23) + (pd[252]*t24 + pd[253]*x[30]))) + ((pd[254]*x[31] + pd[255]*t25) + pd[256]*t26)) - ((((t60*t61 + t63*t62) + (t64*t65 + t66*t67)) + ((t68*t69 + t70*t71) + (t72*t73 + t74*t75))) + ((t76*t77 + t78*t79) + (t84*t85 + t86*t88)));
    const double t90 = (pd[6] + pd[7]*t15) + pd[8]*t16;
    const double t91 = pd[1]*t12 + pd[2]*t13 - pd[0];
    const double t92 = pd[15] + pd[17]*x[25] - pd[16]*x[24];
    const double t93 = pd[18]*t92;
    const double t94 = pd[17]*x[24] - ((pd[22] + pd[16]*x[25]) + pd[20]*t93);
    const double t95 = pd[23]*t94;
    const double t96 = (pd[30] + pd[16]*x[22]) + pd[31]*x[23] - (pd[26]*t93 + pd[27]*t95);
    const double t97 = pd[32]*t96;
    const double t98 = (pd[38] + pd[16]*x[23]) + pd[31]*x[22] - ((pd[34]*t93 + pd[35]*t95) + pd[36]*t97);
    const double t99 = pd[39]*t98;
    const double t100 = pd[44] - pd[45]*x[28];
    const double t101 = pd[46]*t100;
    const double t102 = pd[49] - pd[45]*x[29];
    const double t103 = pd[50]*t102;
    const double t104 = pd[53] + pd[45]*x[26];
    const double t105 = pd[54]*t104;
    const double t106 = pd[57] + pd[45]*x[27];
    const double t107 = pd[58]*t106;
    const double t108 = (((pd[81] + t53) + (t54 + pd[86]*x[26])) + ((pd[87]*x[27] + pd[88]*x[30]) + (pd[89]*x[31] + pd[90]*x[28]))) + pd[91]*x[29] - ((((t51 + t52) + (pd[62]*t93 + pd[63]*t95)) + ((pd[64]*t97 + pd[65]*t99) + (pd[66]*t101 + pd[67]*t103))) + (pd[68]*t105 + pd[69]*t107));
    const double t109 = pd[92]*t108;
    const double t110 = (((pd[112] + t82) + (t83 + pd[117]*x[26])) + ((pd[118]*x[27] + pd[119]*x[30]) + (pd[120]*x[31] + pd[121]*x[28]))) + pd[122]*x[29] - ((((t80 + t81) + (pd[100]*t93 + pd[101]*t95)) + ((pd[102]*t97 + pd[103]*t99) + (pd[104]*t101 + pd[105]*t103))) + ((pd[106]*t105 + pd[107]*t107) + pd[108]*t109));
    const double t111 = pd[123]*t110;
    const double t112 = (pd[148] + pd[149]*x[30]) + pd[150]*x[31] - ((((pd[131]*t93 + pd[132]*t95) + (pd[133]*t97 + pd[134]*t99)) + ((pd[135]*t101 + pd[136]*t103) + (pd[137]*t105 + pd[138]*t107))) + (pd[139]*t109 + pd[140]*t111));
    const double t113 = pd[151]*t112;
    const double t114 = ((((pd[205] + pd[206]*t18) + (pd[207]*x[22] + pd[208]*x[23])) + ((pd[209]*x[24] + pd[210]*x[25]) + (pd[211]*t19 + pd[212]*t20))) + (((pd[213]*x[26] + pd[214]*x[27]) + (pd[215]*x[28] + pd[216]*x[29])) + ((pd[217]*t21 + pd[218]*t22) + (pd[219]*t23 + pd[220]*t24)))) + ((((pd[221]*x[30] + pd[222]*x[31]) + (pd[223]*t2 + pd[224]*t3)) + ((pd[225]*t6 + pd[226]*t7) + (pd[227]*t10 + pd[228]*t11))) + ((pd[229]*t25 + pd[230]*t26) + pd[159]*t14*t90)) - ((((t27*t93 + t95*t29) + (t31*t97 + t33*t99)) + ((t35*t101 + t37*t103) + (t39*t105 + t41*t107))) + ((t43*t109 + t49*t111) + t55*t113));
    const double t115 = t114*t87;
    const double t116 = ((((pd[257] + pd[258]*t18) + (pd[259]*x[22] + pd[260]*x[23])) + ((pd[261]*x[24] + pd[262]*x[25]) + (pd[263]*t19 + pd[264]*t20))) + (((pd[265]*x[26] + pd[266]*x[27]) + (pd[267]*x[28] + pd[268]*x[29])) + ((pd[269]*t21 + pd[270]*t22) + (pd[271]*t23 + pd[272]*t24)))) + ((((pd[273]*x[30] + pd[274]*x[31]) + (pd[275]*t2 + pd[276]*t3)) + ((pd[277]*t6 + pd[278]*t7) + (pd[279]*t10 + pd[280]*t11))) + ((pd[281]*t25 + pd[282]*t26) + pd[159]*t59*t91)) - ((((t60*t93 + t95*t62) + (t64*t97 + t66*t99)) + ((t68*t101 + t70*t103) + (t72*t105 + t74*t107))) + ((t76*t109 + t78*t111) + (t84*t113 + t86*t115)));
    const double t117 = 1.0/t89;
    const double t118 = t116*t117;
    const double t119 = ((((pd[283] + pd[159]*((t90*t90) + (t91*t91))) + (pd[284]*t2 + pd[285]*t3)) + ((pd[286]*t6 + pd[287]*t7) + (pd[288]*t10 + pd[289]*t11))) + (((pd[290]*t18 + pd[291]*x[22]) + (pd[292]*x[23] + pd[293]*x[24])) + ((pd[294]*x[25] + pd[295]*t19) + (pd[296]*t20 + pd[297]*x[26])))) + ((((pd[298]*x[27] + pd[299]*x[28]) + (pd[300]*x[29] + pd[301]*t21)) + ((pd[302]*t22 + pd[303]*t23) + (pd[304]*t24 + pd[305]*x[30]))) + ((pd[306]*x[31] + pd[307]*t25) + pd[308]*t26)) - ((((t95*t94 + t96*t97) + (t92*t93 + t98*t99)) + ((t100*t101 + t102*t103) + (t104*t105 + t106*t107))) + (((t108*t109 + t110*t111) + (t112*t113 + t114*t115)) + t116*t118));
    const double t120 = 1.0/t119;
    const double t121 = x[21] - pd[315]*x[20];
    const double t122 = x[13] - pd[309]*x[12];
    const double t123 = x[14] - (pd[310]*x[12] + pd[311]*t122);
    const double t124 = x[15] - ((pd[312]*x[12] + pd[313]*t122) + pd[314]*t123);
    const double t125 = x[3] - ((((pd[316]*x[12] + pd[317]*t122) + (pd[318]*t123 + pd[319]*t124)) + ((pd[320]*x[16] + pd[321]*x[17]) + (pd[322]*x[18] + pd[323]*x[19]))) + (pd[324]*x[20] + pd[325]*t121));
    const double t126 = x[4] - ((((pd[326]*x[12] + pd[327]*t122) + (pd[328]*t123 + pd[329]*t124)) + ((pd[330]*x[16] + pd[331]*x[17]) + (pd[332]*x[18] + pd[333]*x[19]))) + ((pd[334]*x[20] + pd[335]*t121) + pd[336]*t125));
    const double t127 = x[5] - ((((pd[337]*x[12] + pd[338]*t122) + (pd[339]*t123 + pd[340]*t124)) + ((pd[341]*x[16] + pd[342]*x[17]) + (pd[343]*x[18] + pd[344]*x[19]))) + ((pd[345]*x[20] + pd[346]*t121) + (pd[347]*t125 + pd[348]*t126)));
    const double t128 = (x[0] + pd[350]*t1) + (pd[352]*t5 + pd[354]*t9) - (((((pd[349]*t0 + pd[351]*t4) + (pd[353]*t8 + pd[355]*x[6])) + ((pd[356]*x[7] + pd[357]*x[8]) + (pd[358]*x[20] + pd[359]*t121))) + (((t32*t123 + t34*t124) + (t36*x[16] + t28*x[12])) + ((t38*x[17] + t40*x[18]) + (t42*x[19] + t44*t125)))) + ((t50*t126 + t56*t127) + t122*t30));
    const double t129 = (x[1] + pd[361]*t1) + (pd[363]*t5 + pd[365]*t9) - (((((pd[360]*t0 + pd[362]*t4) + (pd[364]*t8 + pd[366]*x[6])) + ((pd[367]*x[7] + pd[368]*x[8]) + (pd[369]*x[20] + pd[370]*t121))) + (((t63*t122 + t65*t123) + (t67*t124 + t69*x[16])) + ((t71*x[17] + t61*x[12]) + (t73*x[18] + t75*x[19])))) + ((t77*t125 + t79*t126) + (t85*t127 + t88*t128)));
    const double t130 = (x[2] + pd[372]*t1) + (pd[374]*t5 + pd[376]*t9) - (((((pd[371]*t0 + pd[373]*t4) + (pd[375]*t8 + pd[377]*x[6])) + ((pd[378]*x[7] + pd[379]*x[8]) + (pd[380]*x[20] + pd[381]*t121))) + (((t95*t122 + t97*t123) + (t99*t124 + t101*x[16])) + ((t103*x[17] + t105*x[18]) + (t107*x[19] + t93*x[12])))) + (((t109*t125 + t111*t126) + (t113*t127 + t115*t128)) + t118*t129));
    const double t131 = t120*t130;
    const double t132 = t117*t129 - t118*t131;
    const double t133 = t87*t128 - (t88*t132 + t115*t131);
    const double t134 = pd[151]*t127 - ((t56*t133 + t85*t132) + t113*t131);
    const double t135 = pd[123]*t126 - ((pd[348]*t134 + t50*t133) + (t79*t132 + t111*t131));
    const double o0 = (u[0] + x[1]*t131) + x[4]*t134 - (x[2]*t132 + x[5]*t135);
    const double t136 = pd[92]*t125 - (((pd[336]*t135 + pd[347]*t134) + (t44*t133 + t77*t132)) + t109*t131);
    const double o1 = (u[1] + x[2]*t133) + x[5]*t136 - (x[0]*t131 + x[3]*t134);
    const double o2 = (u[2] + x[0]*t132) + x[3]*t135 - (x[1]*t133 + x[4]*t136);
    const double o3 = u[3] + t131*x[4] - t132*x[5];
    const double o4 = u[4] + t133*x[5] - t131*x[3];
    const double o5 = u[5] + t132*x[3] - t133*x[4];
    const double t137 = (t133*(pd[387]*t0 - pd[388]*t1) + t132*(pd[393]*t0 - pd[394]*t1)) + t131*(pd[399]*t0 - pd[400]*t1);
    const double t138 = pd[388]*t0;
    const double t139 = pd[387]*t1;
    const double t140 = pd[394]*t0;
    const double t141 = pd[393]*t1;
    const double t142 = pd[400]*t0;
    const double t143 = pd[399]*t1;
    const double t144 = -((t133*(t138 + t139) + t132*(t140 + t141)) + t131*(t142 + t143));
    const double o6 = (u[6] + pd[406]*t137*t144) + (pd[407]*t144*(pd[405] + t137) + pd[408]*t137*((t133*(t138 + t139) + t132*(t140 + t141)) + t131*(t142 + t143)));
    const double t145 = (t133*(pd[389]*t4 - pd[390]*t5) + t132*(pd[395]*t4 - pd[396]*t5)) + t131*(pd[401]*t4 - pd[402]*t5);
    const double t146 = pd[390]*t4;
    const double t147 = pd[389]*t5;
    const double t148 = pd[396]*t4;
    const double t149 = pd[395]*t5;
    const double t150 = pd[402]*t4;
    const double t151 = pd[401]*t5;
    const double t152 = -((t133*(t146 + t147) + t132*(t148 + t149)) + t131*(t150 + t151));
    const double o7 = (u[7] + pd[410]*t145*t152) + (pd[411]*t152*(pd[409] + t145) + pd[412]*t145*((t133*(t146 + t147) + t132*(t148 + t149)) + t131*(t150 + t151)));
    const double t153 = (t133*(pd[391]*t8 - pd[392]*t9) + t132*(pd[397]*t8 - pd[398]*t9)) + t131*(pd[403]*t8 - pd[404]*t9);
    const double t154 = pd[392]*t8;
    const double t155 = pd[391]*t9;
    const double t156 = pd[398]*t8;
    const double t157 = pd[397]*t9;
    const double t158 = pd[404]*t8;
    const double t159 = pd[403]*t9;
    const double t160 = -((t133*(t154 + t155) + t132*(t156 + t157)) + t131*(t158 + t159));
    const double o8 = (u[8] + pd[414]*t153*t160) + (pd[415]*t160*(pd[413] + t153) + pd[416]*t153*((t133*(t154 + t155) + t132*(t156 + t157)) + t131*(t158 + t159)));
    const double t161 = pd[386]*x[6] - ((pd[355]*t133 + pd[366]*t132) + pd[377]*t131);
    const double o9 = t161;
    const double t162 = pd[385]*x[7] - ((pd[356]*t133 + pd[367]*t132) + pd[378]*t131);
    const double o10 = t162;
    const double t163 = pd[384]*x[8] - ((pd[357]*t133 + pd[368]*t132) + pd[379]*t131);
    const double o11 = t163;
    const double t164 = (pd[433]*t133 + pd[434]*t132) + pd[435]*t131;
    const double t165 = pd[39]*t124 - (((pd[319]*t136 + pd[329]*t135) + (pd[340]*t134 + t34*t133)) + (t67*t132 + t99*t131));
    const double t166 = pd[32]*t123 - (((pd[314]*t165 + pd[318]*t136) + (pd[328]*t135 + pd[339]*t134)) + ((t32*t133 + t65*t132) + t97*t131));
    const double t167 = pd[429] + pd[428]*x[22];
    const double t168 = (pd[419]*t133 + pd[420]*t132) + pd[421]*t131;
    const double t169 = pd[432]*t134;
    const double t170 = pd[431]*t135;
    const double t171 = pd[430]*t136;
    const double t172 = (pd[425]*t133 + pd[426]*t132) + pd[427]*t131;
    const double t173 = -(pd[418] + pd[417]*x[24]);
    const double t174 = (pd[422]*t133 + pd[423]*t132) + pd[424]*t131;
    const double t175 = t166 - t165;
    const double t176 = pd[23]*t122 - (((pd[311]*t166 + pd[313]*t165) + (pd[317]*t136 + pd[327]*t135)) + ((pd[338]*t134 + t63*t132) + (t95*t131 + t30*t133)));
    const double t177 = pd[18]*x[12] - ((((pd[309]*t176 + pd[310]*t166) + (pd[312]*t165 + pd[316]*t136)) + ((pd[326]*t135 + pd[337]*t134) + (t28*t133 + t61*t132))) + t93*t131);
    const double t178 = t177 - t176;
    const double t179 = (t134 + pd[4]*t175) + (pd[5]*t178 + t17*t133) - t90*t132;
    const double t180 = pd[2]*t133;
    const double t181 = pd[8]*t132;
    const double t182 = (t135 + pd[1]*t175) + (pd[2]*t178 + t90*t131) - t59*t133;
    const double t183 = pd[8]*t131;
    const double t184 = pd[5]*t133;
    const double t185 = (t136 + pd[7]*t175) + (pd[8]*t178 + t59*t132) - t17*t131;
    const double t186 = pd[5]*t132;
    const double t187 = pd[2]*t131;
    const double t188 = (pd[433]*t136 + pd[434]*t135) + pd[435]*t134;
    const double t189 = t164*((pd[419]*t136 + pd[420]*t135) + pd[421]*t134) - t188*t168;
    const double t190 = pd[443]*t164;
    const double o12 = ((1.0/2.0)*((t164*(((pd[417]*t166 + pd[436]*t133) + (pd[437]*t132 + pd[438]*t131)) + ((pd[439]*t136 + pd[440]*t135) + (pd[441]*t134 + t164*t167))) + t168*(t168*t167 + t172*t173 - ((t169 + t170) + t171))) + t172*(t174 + t168*t173)) + pd[159]*((t179*(t180 - t181) + t182*(t183 - t184)) + t185*(t186 - t187))) + (pd[444]*t189 + t190*t166) - pd[442]*x[22];
    const double t191 = pd[449] + pd[428]*x[23];
    const double t192 = pd[451]*t135;
    const double t193 = pd[452]*t134;
    const double t194 = pd[450]*t136;
    const double t195 = -(pd[445] + pd[417]*x[25]);
    const double t196 = (pd[446]*t133 + pd[447]*t132) + pd[448]*t131;
    const double o13 = ((1.0/2.0)*((t164*(((pd[417]*t165 + pd[453]*t133) + (pd[454]*t132 + pd[455]*t131)) + ((pd[456]*t136 + pd[457]*t135) + (pd[458]*t134 + t164*t191))) + t168*(t168*t191 + t172*t195 - ((t192 + t193) + t194))) + t172*(t196 + t168*t195)) + pd[159]*((t179*(t181 - t180) + t182*(t184 - t183)) + t185*(t187 - t186))) + (pd[460]*t189 + t190*t165) - pd[459]*x[23];
    const double t197 = pd[462] + pd[428]*x[24];
    const double t198 = -(pd[461] + pd[417]*x[22]);
    const double t199 = pd[1]*t133;
    const double t200 = pd[7]*t132;
    const double t201 = pd[7]*t131;
    const double t202 = pd[4]*t133;
    const double t203 = pd[4]*t132;
    const double t204 = pd[1]*t131;
    const double t205 = t188*t172 - t164*((pd[425]*t136 + pd[426]*t135) + pd[427]*t134);
    const double o14 = ((1.0/2.0)*((t164*((pd[463]*t133 + pd[464]*t132) + (pd[465]*t131 + t197*t164) - ((pd[417]*t177 + pd[466]*t136) + (pd[467]*t135 + pd[468]*t134))) + t168*(t174 + t198*t172)) + t172*(((t169 + t170) + (t171 + t197*t172)) + t198*t168)) + pd[159]*((t179*(t199 - t200) + t182*(t201 - t202)) + t185*(t203 - t204))) + pd[444]*t205 - (pd[469]*x[24] + t190*t177);
    const double t206 = pd[471] + pd[428]*x[25];
    const double t207 = -(pd[470] + pd[417]*x[23]);
    const double o15 = ((1.0/2.0)*((t164*((pd[472]*t133 + pd[473]*t132) + (pd[474]*t131 + t206*t164) - ((pd[417]*t176 + pd[475]*t136) + (pd[476]*t135 + pd[477]*t134))) + t168*(t196 + t207*t172)) + t172*(((t192 + t193) + (t194 + t206*t172)) + t207*t168)) + pd[159]*((t179*(t200 - t199) + t182*(t202 - t201)) + t185*(t204 - t203))) + pd[460]*t205 - (pd[478]*x[25] + t190*t176);
    const double t208 = (pd[481]*t133 + pd[482]*t132) + pd[483]*t131;
    const double t209 = pd[494]*t134;
    const double t210 = pd[493]*t135;
    const double t211 = pd[492]*t136;
    const double t212 = pd[491] + pd[490]*x[26];
    const double t213 = (pd[487]*t133 + pd[488]*t132) + pd[489]*t131;
    const double t214 = -(pd[480] + pd[479]*x[28]);
    const double t215 = (pd[495]*t133 + pd[496]*t132) + pd[497]*t131;
    const double t216 = pd[54]*x[18] - (((pd[322]*t136 + pd[332]*t135) + (pd[343]*t134 + t40*t133)) + (t73*t132 + t105*t131));
    const double t217 = (pd[484]*t133 + pd[485]*t132) + pd[486]*t131;
    const double t218 = (pd[495]*t136 + pd[496]*t135) + pd[497]*t134;
    const double t219 = t215*((pd[481]*t136 + pd[482]*t135) + pd[483]*t134) - t208*t218;
    const double t220 = pd[505]*t215;
    const double o16 = ((1.0/2.0)*((t208*(t208*t212 + t213*t214 - ((t209 + t210) + t211)) + t215*(((pd[479]*t216 + pd[498]*t133) + (pd[499]*t132 + pd[500]*t131)) + ((pd[501]*t136 + pd[502]*t135) + (pd[503]*t134 + t215*t212)))) + t213*(t217 + t208*t214)) + pd[506]*t219) + t220*t216 - pd[504]*x[26];
    const double t221 = pd[514]*t134;
    const double t222 = pd[513]*t135;
    const double t223 = pd[512]*t136;
    const double t224 = pd[511] + pd[490]*x[27];
    const double t225 = -(pd[507] + pd[479]*x[29]);
    const double t226 = pd[58]*x[19] - (((pd[323]*t136 + pd[333]*t135) + (pd[344]*t134 + t42*t133)) + (t75*t132 + t107*t131));
    const double t227 = (pd[508]*t133 + pd[509]*t132) + pd[510]*t131;
    const double o17 = ((1.0/2.0)*((t208*(t208*t224 + t213*t225 - ((t221 + t222) + t223)) + t215*(((pd[479]*t226 + pd[515]*t133) + (pd[516]*t132 + pd[517]*t131)) + ((pd[518]*t136 + pd[519]*t135) + (pd[520]*t134 + t215*t224)))) + t213*(t227 + t208*t225)) + pd[522]*t219) + t220*t226 - pd[521]*x[27];
    const double t228 = -(pd[523] + pd[479]*x[26]);
    const double t229 = pd[524] + pd[490]*x[28];
    const double t230 = pd[46]*x[16] - (((pd[320]*t136 + pd[330]*t135) + (pd[341]*t134 + t36*t133)) + (t69*t132 + t101*t131));
    const double t231 = t218*t213 - t215*((pd[487]*t136 + pd[488]*t135) + pd[489]*t134);
    const double o18 = (1.0/2.0)*((t208*(t217 + t213*t228) + t215*((pd[525]*t133 + pd[526]*t132) + (pd[527]*t131 + t215*t229) - ((pd[479]*t230 + pd[528]*t136) + (pd[529]*t135 + pd[530]*t134)))) + t213*(((t209 + t210) + (t211 + t208*t228)) + t213*t229)) + pd[506]*t231 - (pd[531]*x[28] + t220*t230);
    const double t232 = -(pd[532] + pd[479]*x[27]);
    const double t233 = pd[533] + pd[490]*x[29];
    const double t234 = pd[50]*x[17] - (((pd[321]*t136 + pd[331]*t135) + (pd[342]*t134 + t38*t133)) + (t71*t132 + t103*t131));
    const double o19 = (1.0/2.0)*((t208*(t227 + t213*t232) + t215*((pd[534]*t133 + pd[535]*t132) + (pd[536]*t131 + t215*t233) - ((pd[479]*t234 + pd[537]*t136) + (pd[538]*t135 + pd[539]*t134)))) + t213*(((t221 + t222) + (t223 + t208*t232)) + t213*t233)) + pd[522]*t231 - (pd[540]*x[29] + t220*t234);
    const double t235 = (pd[547]*t133 + pd[548]*t132) + pd[549]*t131;
    const double t236 = (pd[551] + pd[550]*x[31]) + pd[552]*x[30];
    const double t237 = (pd[559]*t133 + pd[560]*t132) + pd[561]*t131;
    const double t238 = (pd[544]*t133 + pd[545]*t132) + pd[546]*t131;
    const double t239 = t235*((pd[559]*t136 + pd[560]*t135) + pd[561]*t134);
    const double t240 = t237*((pd[547]*t136 + pd[548]*t135) + pd[549]*t134);
    const double o20 = ((1.0/2.0)*((t235*(((pd[553]*t136 + pd[554]*t135) + (pd[555]*t134 + pd[556]*t133)) + ((pd[557]*t132 + pd[558]*t131) + t235*t236)) + t237*(((pd[562]*t136 + pd[563]*t135) + (pd[564]*t134 + pd[565]*t133)) + ((pd[566]*t132 + pd[567]*t131) + t237*t236))) + t238*((pd[541]*t133 + pd[542]*t132) + pd[543]*t131)) + pd[570]*t239) + pd[571]*t240 - (pd[568]*x[31] + pd[569]*x[30]);
    const double t241 = (pd[575] + pd[550]*x[30]) + pd[576]*x[31];
    const double o21 = ((1.0/2.0)*((t235*(((pd[577]*t136 + pd[578]*t135) + (pd[579]*t134 + pd[580]*t133)) + ((pd[581]*t132 + pd[582]*t131) + t235*t241)) + t237*(((pd[583]*t136 + pd[584]*t135) + (pd[585]*t134 + pd[586]*t133)) + ((pd[587]*t132 + pd[588]*t131) + t237*t241))) + t238*((pd[572]*t133 + pd[573]*t132) + pd[574]*t131)) + pd[590]*t239) + pd[591]*t240 - (pd[568]*x[30] + pd[589]*x[31]);
    const double o22 = t177;
    const double o23 = t176;
    const double o24 = t166;
    const double o25 = t165;
    const double o26 = t230;
    const double o27 = t234;
    const double o28 = t216;
    const double o29 = t226;
    const double t242 = pd[382]*t121 - (((pd[325]*t136 + pd[335]*t135) + (pd[346]*t134 + pd[359]*t133)) + (pd[370]*t132 + pd[381]*t131));
    const double t243 = pd[383]*x[20] - (((pd[315]*t242 + pd[324]*t136) + (pd[334]*t135 + pd[345]*t134)) + ((pd[358]*t133 + pd[369]*t132) + pd[380]*t131));
    const double o30 = t243;
    const double o31 = t242;
    const double o32 = (1.0/2.0)*(-((t133*x[33] + t132*x[34]) + t131*x[35]));
    const double o33 = (1.0/2.0)*(t133*x[32] + t131*x[34] - t132*x[35]);
    const double o34 = (1.0/2.0)*(t133*x[35] + t132*x[32] - t131*x[33]);
    const double o35 = (1.0/2.0)*(t132*x[33] + t131*x[32] - t133*x[34]);
    if (!((t57 > 0.0) & (t57 < HUGE_VAL) & (t89 > 0.0) & (t89 < HUGE_VAL) & (t119 > 0.0) & (t119 < HUGE_VAL))) return 2;
    if (chk == 1) { const double osum = (((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + (o14 + o15)))) + ((((o16 + o17) + (o18 + o19)) + ((o20 + o21) + (o30 + o32))) + o33)); if (!(osum - osum == 0.0)) return 3; }
    if (chk == 2) { const double osum = (o32 + o33); if (!(osum - osum == 0.0)) return 3; }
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
    xdot[28] = o28;
    xdot[29] = o29;
    xdot[30] = o30;
    xdot[31] = o31;
    xdot[32] = o32;
    xdot[33] = o33;
    xdot[34] = o34;
    xdot[35] = o35;
    if (vb) {
        vb[0] = t133;
        vb[1] = t132;
        vb[2] = t131;
        vb[3] = t136;
        vb[4] = t135;
        vb[5] = t134;
        vb[6] = t161;
        vb[7] = t162;
        vb[8] = t163;
        vb[9] = t177;
        vb[10] = t176;
        vb[11] = t166;
        vb[12] = t165;
        vb[13] = t230;
        vb[14] = t234;
        vb[15] = t216;
        vb[16] = t226;
        vb[17] = t243;
        vb[18] = t242;
    }
    return 0;
}

/* vbar solving Phi vbar = pbar - p0, from (x, pd).  Codes as boomsat_rhs_core_ */
static int boomsat_vbar_core_(const double *restrict x, const double *restrict pd, double *restrict vbar, int chk)
{
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[9], x[10], x[11], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double t0 = boomsat_sn0;
    const double t1 = boomsat_cs0;
    const double t2 = t0*t1;
    const double t3 = (t1*t1);
    const double t4 = boomsat_cs1;
    const double t5 = boomsat_sn1;
    const double t6 = t4*t5;
    const double t7 = (t4*t4);
    const double t8 = boomsat_cs2;
    const double t9 = boomsat_sn2;
    const double t10 = t8*t9;
    const double t11 = (t8*t8);
    const double t12 = x[25] - x[24];
    const double t13 = x[23] - x[22];
    const double t14 = pd[4]*t12 + pd[5]*t13 - pd[3];
    const double t15 = x[24] - x[25];
    const double t16 = x[22] - x[23];
    const double t17 = (pd[0] + pd[1]*t15) + pd[2]*t16;
    const double t18 = (x[22]*x[22]) + (x[23]*x[23]);
    const double t19 = -(x[22]*x[24] + x[23]*x[25]);
    const double t20 = (x[26]*x[26]) + (x[27]*x[27]);
    const double t21 = -(x[26]*x[28] + x[27]*x[29]);
    const double t22 = (x[31]*x[31]);
    const double t23 = (x[30]*x[30]);
    const double t24 = x[30]*x[31];
    const double t25 = (x[24]*x[24]) + (x[25]*x[25]);
    const double t26 = (x[28]*x[28]) + (x[29]*x[29]);
    const double t27 = pd[9] + pd[11]*x[25] - pd[10]*x[24];
    const double t28 = pd[18]*t27;
    const double t29 = pd[11]*x[24] - ((pd[19] + pd[10]*x[25]) + pd[20]*t28);
    const double t30 = pd[23]*t29;
    const double t31 = (pd[24] + pd[10]*x[22]) + pd[25]*x[23] - (pd[26]*t28 + pd[27]*t30);
    const double t32 = pd[32]*t31;
    const double t33 = (pd[33] + pd[10]*x[23]) + pd[25]*x[22] - ((pd[34]*t28 + pd[35]*t30) + pd[36]*t32);
    const double t34 = pd[39]*t33;
    const double t35 = pd[40] - pd[41]*x[28];
    const double t36 = pd[46]*t35;
    const double t37 = pd[47] - pd[41]*x[29];
    const double t38 = pd[50]*t37;
    const double t39 = pd[51] + pd[41]*x[26];
    const double t40 = pd[54]*t39;
    const double t41 = pd[55] + pd[41]*x[27];
    const double t42 = pd[58]*t41;
    const double t43 = (pd[59] + pd[60]*x[30]) + pd[61]*x[31] - (((pd[62]*t28 + pd[63]*t30) + (pd[64]*t32 + pd[65]*t34)) + ((pd[66]*t36 + pd[67]*t38) + (pd[68]*t40 + pd[69]*t42)));
    const double t44 = pd[92]*t43;
    const double t45 = pd[73]*x[23];
    const double t46 = pd[71]*x[25];
    const double t47 = pd[74]*x[22];
    const double t48 = pd[72]*x[24];
    const double t49 = (((pd[93] + t45) + (t46 + pd[94]*x[26])) + ((pd[95]*x[27] + pd[96]*x[30]) + (pd[97]*x[31] + pd[98]*x[28]))) + pd[99]*x[29] - ((((t47 + t48) + (pd[100]*t28 + pd[101]*t30)) + ((pd[102]*t32 + pd[103]*t34) + (pd[104]*t36 + pd[105]*t38))) + ((pd[106]*t40 + pd[107]*t42) + pd[108]*t44));
    const double t50 = pd[123]*t49;
    const double t51 = pd[83]*x[24];
    const double t52 = pd[85]*x[22];
    const double t53 = pd[82]*x[25];
    const double t54 = pd[84]*x[23];
    const double t55 = (((pd[124] + t51) + (t52 + pd[125]*x[26])) + ((pd[126]*x[27] + pd[127]*x[30]) + (pd[128]*x[31] + pd[129]*x[28]))) + pd[130]*x[29] - ((((t53 + t54) + (pd[131]*t28 + pd[132]*t30)) + ((pd[133]*t32 + pd[134]*t34) + (pd[135]*t36 + pd[136]*t38))) + ((pd[137]*t40 + pd[138]*t42) + (pd[139]*t44 + pd[140]*t50)));
    const double t56 = pd[151]*t55;
    const double t57 = ((((pd[152] + pd[153]*t2) + (pd[154]*t3 + pd[155]*t6)) + ((pd[156]*t7 + pd[157]*t10) + (pd[158]*t11 + pd[159]*((t14*t14) + (t17*t17))))) + (((pd[160]*t18 + pd[161]*x[22]) + (pd[162]*x[23] + pd[163]*x[24])) + ((pd[164]*x[25] + pd[165]*t19) + (pd[166]*t20 + pd[167]*x[26])))) + ((((pd[168]*x[27] + pd[169]*x[28]) + (pd[170]*x[29] + pd[171]*t21)) + ((pd[172]*t22 + pd[173]*t23) + (pd[174]*t24 + pd[175]*x[30]))) + ((pd[176]*x[31] + pd[177]*t25) + pd[178]*t26)) - ((((t27*t28 + t31*t32) + (t33*t34 + t35*t36)) + ((t37*t38 + t39*t40) + (t41*t42 + t43*t44))) + ((t49*t50 + t29*t30) + t55*t56));
    const double t58 = pd[7]*t12 + pd[8]*t13 - pd[6];
    const double t59 = (pd[3] + pd[4]*t15) + pd[5]*t16;
    const double t60 = pd[12] + pd[14]*x[25] - pd[13]*x[24];
    const double t61 = pd[18]*t60;
    const double t62 = pd[14]*x[24] - ((pd[21] + pd[13]*x[25]) + pd[20]*t61);
    const double t63 = pd[23]*t62;
    const double t64 = (pd[28] + pd[13]*x[22]) + pd[29]*x[23] - (pd[26]*t61 + pd[27]*t63);
    const double t65 = pd[32]*t64;
    const double t66 = (pd[37] + pd[13]*x[23]) + pd[29]*x[22] - ((pd[34]*t61 + pd[35]*t63) + pd[36]*t65);
    const double t67 = pd[39]*t66;
    const double t68 = pd[42] - pd[43]*x[28];
    const double t69 = pd[46]*t68;
    const double t70 = pd[48] - pd[43]*x[29];
    const double t71 = pd[50]*t70;
    const double t72 = pd[52] + pd[43]*x[26];
    const double t73 = pd[54]*t72;
    const double t74 = pd[56] + pd[43]*x[27];
    const double t75 = pd[58]*t74;
    const double t76 = (((pd[70] + t47) + (t48 + pd[75]*x[26])) + ((pd[76]*x[27] + pd[77]*x[30]) + (pd[78]*x[31] + pd[79]*x[28]))) + pd[80]*x[29] - ((((t45 + t46) + (pd[62]*t61 + pd[63]*t63)) + ((pd[64]*t65 + pd[65]*t67) + (pd[66]*t69 + pd[67]*t71))) + (pd[68]*t73 + pd[69]*t75));
    const double t77 = pd[92]*t76;
    const double t78 = (pd[109] + pd[110]*x[30]) + pd[111]*x[31] - ((((pd[100]*t61 + pd[101]*t63) + (pd[102]*t65 + pd[103]*t67)) + ((pd[104]*t69 + pd[105]*t71) + (pd[106]*t73 + pd[107]*t75))) + pd[108]*t77);
    const double t79 = pd[123]*t78;
    const double t80 = pd[115]*x[23];
    const double t81 = pd[113]*x[25];
    const double t82 = pd[114]*x[24];
    const double t83 = pd[116]*x[22];
    const double t84 = (((pd[141] + t80) + (t81 + pd[142]*x[26])) + ((pd[143]*x[27] + pd[144]*x[30]) + (pd[145]*x[31] + pd[146]*x[28]))) + pd[147]*x[29] - ((((t82 + t83) + (pd[131]*t61 + pd[132]*t63)) + ((pd[133]*t65 + pd[134]*t67) + (pd[135]*t69 + pd[136]*t71))) + ((pd[137]*t73 + pd[138]*t75) + (pd[139]*t77 + pd[140]*t79)));
    const double t85 = pd[151]*t84;
    const double t86 = ((((pd[179] + pd[180]*t18) + (pd[181]*x[22] + pd[182]*x[23])) + ((pd[183]*x[24] + pd[184]*x[25]) + (pd[185]*t19 + pd[186]*t20))) + (((pd[187]*x[26] + pd[188]*x[27]) + (pd[189]*x[28] + pd[190]*x[29])) + ((pd[191]*t21 + pd[192]*t22) + (pd[193]*t23 + pd[194]*t24)))) + ((((pd[195]*x[30] + pd[196]*x[31]) + (pd[197]*t2 + pd[198]*t3)) + ((pd[199]*t6 + pd[200]*t7) + (pd[201]*t10 + pd[202]*t11))) + ((pd[203]*t25 + pd[204]*t26) + pd[159]*t17*t58)) - ((((t27*t61 + t63*t29) + (t31*t65 + t33*t67)) + ((t35*t69 + t37*t71) + (t39*t73 + t41*t75))) + ((t43*t77 + t49*t79) + t55*t85));
    const double t87 = 1.0/t57;
    const double t88 = t86*t87;
    const double t89 = ((((pd[231] + pd[159]*((t58*t58) + (t59*t59))) + (pd[232]*t2 + pd[233]*t3)) + ((pd[234]*t6 + pd[235]*t7) + (pd[236]*t10 + pd[237]*t11))) + (((pd[238]*t18 + pd[239]*x[22]) + (pd[240]*x[23] + pd[241]*x[24])) + ((pd[242]*x[25] + pd[243]*t19) + (pd[244]*t20 + pd[245]*x[26])))) + ((((pd[246]*x[27] + pd[247]*x[28]) + (pd[248]*x[29] + pd[249]*t21)) + ((pd[250]*t22 + pd[251]*t23) + (pd[252]*t24 + pd[253]*x[30]))) + ((pd[254]*x[31] + pd[255]*t25) + pd[256]*t26)) - ((((t60*t61 + t63*t62) + (t64*t65 + t66*t67)) + ((t68*t69 + t70*t71) + (t72*t73 + t74*t75))) + ((t76*t77 + t78*t79) + (t84*t85 + t86*t88)));
    const double t90 = (pd[6] + pd[7]*t15) + pd[8]*t16;
    const double t91 = pd[1]*t12 + pd[2]*t13 - pd[0];
    const double t92 = pd[15] + pd[17]*x[25] - pd[16]*x[24];
    const double t93 = pd[18]*t92;
    const double t94 = pd[17]*x[24] - ((pd[22] + pd[16]*x[25]) + pd[20]*t93);
    const double t95 = pd[23]*t94;
    const double t96 = (pd[30] + pd[16]*x[22]) + pd[31]*x[23] - (pd[26]*t93 + pd[27]*t95);
    const double t97 = pd[32]*t96;
    const double t98 = (pd[38] + pd[16]*x[23]) + pd[31]*x[22] - ((pd[34]*t93 + pd[35]*t95) + pd[36]*t97);
    const double t99 = pd[39]*t98;
    const double t100 = pd[44] - pd[45]*x[28];
    const double t101 = pd[46]*t100;
    const double t102 = pd[49] - pd[45]*x[29];
    const double t103 = pd[50]*t102;
    const double t104 = pd[53] + pd[45]*x[26];
    const double t105 = pd[54]*t104;
    const double t106 = pd[57] + pd[45]*x[27];
    const double t107 = pd[58]*t106;
    const double t108 = (((pd[81] + t53) + (t54 + pd[86]*x[26])) + ((pd[87]*x[27] + pd[88]*x[30]) + (pd[89]*x[31] + pd[90]*x[28]))) + pd[91]*x[29] - ((((t51 + t52) + (pd[62]*t93 + pd[63]*t95)) + ((pd[64]*t97 + pd[65]*t99) + (pd[66]*t101 + pd[67]*t103))) + (pd[68]*t105 + pd[69]*t107));
    const double t109 = pd[92]*t108;
    const double t110 = (((pd[112] + t82) + (t83 + pd[117]*x[26])) + ((pd[118]*x[27] + pd[119]*x[30]) + (pd[120]*x[31] + pd[121]*x[28]))) + pd[122]*x[29] - ((((t80 + t81) + (pd[100]*t93 + pd[101]*t95)) + ((pd[102]*t97 + pd[103]*t99) + (pd[104]*t101 + pd[105]*t103))) + ((pd[106]*t105 + pd[107]*t107) + pd[108]*t109));
    const double t111 = pd[123]*t110;
    const double t112 = (pd[148] + pd[149]*x[30]) + pd[150]*x[31] - ((((pd[131]*t93 + pd[132]*t95) + (pd[133]*t97 + pd[134]*t99)) + ((pd[135]*t101 + pd[136]*t103) + (pd[137]*t105 + pd[138]*t107))) + (pd[139]*t109 + pd[140]*t111));
    const double t113 = pd[151]*t112;
    const double t114 = ((((pd[205] + pd[206]*t18) + (pd[207]*x[22] + pd[208]*x[23])) + ((pd[209]*x[24] + pd[210]*x[25]) + (pd[211]*t19 + pd[212]*t20))) + (((pd[213]*x[26] + pd[214]*x[27]) + (pd[215]*x[28] + pd[216]*x[29])) + ((pd[217]*t21 + pd[218]*t22) + (pd[219]*t23 + pd[220]*t24)))) + ((((pd[221]*x[30] + pd[222]*x[31]) + (pd[223]*t2 + pd[224]*t3)) + ((pd[225]*t6 + pd[226]*t7) + (pd[227]*t10 + pd[228]*t11))) + ((pd[229]*t25 + pd[230]*t26) + pd[159]*t14*t90)) - ((((t27*t93 + t95*t29) + (t31*t97 + t33*t99)) + ((t35*t101 + t37*t103) + (t39*t105 + t41*t107))) + ((t43*t109 + t49*t111) + t55*t113));
    const double t115 = t114*t87;
    const double t116 = ((((pd[257] + pd[258]*t18) + (pd[259]*x[22] + pd[260]*x[23])) + ((pd[261]*x[24] + pd[262]*x[25]) + (pd[263]*t19 + pd[264]*t20))) + (((pd[265]*x[26] + pd[266]*x[27]) + (pd[267]*x[28] + pd[268]*x[29])) + ((pd[269]*t21 + pd[270]*t22) + (pd[271]*t23 + pd[272]*t24)))) + ((((pd[273]*x[30] + pd[274]*x[31]) + (pd[275]*t2 + pd[276]*t3)) + ((pd[277]*t6 + pd[278]*t7) + (pd[279]*t10 + pd[280]*t11))) + ((pd[281]*t25 + pd[282]*t26) + pd[159]*t59*t91)) - ((((t60*t93 + t95*t62) + (t64*t97 + t66*t99)) + ((t68*t101 + t70*t103) + (t72*t105 + t74*t107))) + ((t76*t109 + t78*t111) + (t84*t113 + t86*t115)));
    const double t117 = 1.0/t89;
    const double t118 = t116*t117;
    const double t119 = ((((pd[283] + pd[159]*((t90*t90) + (t91*t91))) + (pd[284]*t2 + pd[285]*t3)) + ((pd[286]*t6 + pd[287]*t7) + (pd[288]*t10 + pd[289]*t11))) + (((pd[290]*t18 + pd[291]*x[22]) + (pd[292]*x[23] + pd[293]*x[24])) + ((pd[294]*x[25] + pd[295]*t19) + (pd[296]*t20 + pd[297]*x[26])))) + ((((pd[298]*x[27] + pd[299]*x[28]) + (pd[300]*x[29] + pd[301]*t21)) + ((pd[302]*t22 + pd[303]*t23) + (pd[304]*t24 + pd[305]*x[30]))) + ((pd[306]*x[31] + pd[307]*t25) + pd[308]*t26)) - ((((t95*t94 + t96*t97) + (t92*t93 + t98*t99)) + ((t100*t101 + t102*t103) + (t104*t105 + t106*t107))) + (((t108*t109 + t110*t111) + (t112*t113 + t114*t115)) + t116*t118));
    const double t120 = x[21] - pd[315]*x[20];
    const double t121 = x[13] - pd[309]*x[12];
    const double t122 = x[14] - (pd[310]*x[12] + pd[311]*t121);
    const double t123 = x[15] - ((pd[312]*x[12] + pd[313]*t121) + pd[314]*t122);
    const double t124 = x[3] - ((((pd[316]*x[12] + pd[317]*t121) + (pd[318]*t122 + pd[319]*t123)) + ((pd[320]*x[16] + pd[321]*x[17]) + (pd[322]*x[18] + pd[323]*x[19]))) + (pd[324]*x[20] + pd[325]*t120));
    const double t125 = x[4] - ((((pd[326]*x[12] + pd[327]*t121) + (pd[328]*t122 + pd[329]*t123)) + ((pd[330]*x[16] + pd[331]*x[17]) + (pd[332]*x[18] + pd[333]*x[19]))) + ((pd[334]*x[20] + pd[335]*t120) + pd[336]*t124));
    const double t126 = x[5] - ((((pd[337]*x[12] + pd[338]*t121) + (pd[339]*t122 + pd[340]*t123)) + ((pd[341]*x[16] + pd[342]*x[17]) + (pd[343]*x[18] + pd[344]*x[19]))) + ((pd[345]*x[20] + pd[346]*t120) + (pd[347]*t124 + pd[348]*t125)));
    const double t127 = (x[0] + pd[350]*t0) + (pd[352]*t5 + pd[354]*t9) - (((((pd[349]*t1 + pd[351]*t4) + (pd[353]*t8 + pd[355]*x[6])) + ((pd[356]*x[7] + pd[357]*x[8]) + (pd[358]*x[20] + pd[359]*t120))) + (((t32*t122 + t34*t123) + (t36*x[16] + t28*x[12])) + ((t38*x[17] + t40*x[18]) + (t42*x[19] + t44*t124)))) + ((t50*t125 + t56*t126) + t121*t30));
    const double t128 = (x[1] + pd[361]*t0) + (pd[363]*t5 + pd[365]*t9) - (((((pd[360]*t1 + pd[362]*t4) + (pd[364]*t8 + pd[366]*x[6])) + ((pd[367]*x[7] + pd[368]*x[8]) + (pd[369]*x[20] + pd[370]*t120))) + (((t63*t121 + t65*t122) + (t67*t123 + t69*x[16])) + ((t71*x[17] + t61*x[12]) + (t73*x[18] + t75*x[19])))) + ((t77*t124 + t79*t125) + (t85*t126 + t88*t127)));
    const double t129 = 1.0/t119;
    const double t130 = (x[2] + pd[372]*t0) + (pd[374]*t5 + pd[376]*t9) - (((((pd[371]*t1 + pd[373]*t4) + (pd[375]*t8 + pd[377]*x[6])) + ((pd[378]*x[7] + pd[379]*x[8]) + (pd[380]*x[20] + pd[381]*t120))) + (((t95*t121 + t97*t122) + (t99*t123 + t101*x[16])) + ((t103*x[17] + t105*x[18]) + (t107*x[19] + t93*x[12])))) + (((t109*t124 + t111*t125) + (t113*t126 + t115*t127)) + t118*t128));
    const double t131 = t129*t130;
    const double t132 = t117*t128 - t118*t131;
    const double t133 = t87*t127 - (t88*t132 + t115*t131);
    const double o0 = t133;
    const double o1 = t132;
    const double o2 = t131;
    const double t134 = pd[151]*t126 - ((t56*t133 + t85*t132) + t113*t131);
    const double t135 = pd[123]*t125 - ((pd[348]*t134 + t50*t133) + (t79*t132 + t111*t131));
    const double t136 = pd[92]*t124 - (((pd[336]*t135 + pd[347]*t134) + (t44*t133 + t77*t132)) + t109*t131);
    const double o3 = t136;
    const double o4 = t135;
    const double o5 = t134;
    const double t137 = pd[386]*x[6] - ((pd[355]*t133 + pd[366]*t132) + pd[377]*t131);
    const double o6 = t137;
    const double t138 = pd[385]*x[7] - ((pd[356]*t133 + pd[367]*t132) + pd[378]*t131);
    const double o7 = t138;
    const double t139 = pd[384]*x[8] - ((pd[357]*t133 + pd[368]*t132) + pd[379]*t131);
    const double o8 = t139;
    const double t140 = pd[39]*t123 - (((pd[319]*t136 + pd[329]*t135) + (pd[340]*t134 + t34*t133)) + (t67*t132 + t99*t131));
    const double t141 = pd[32]*t122 - (((pd[314]*t140 + pd[318]*t136) + (pd[328]*t135 + pd[339]*t134)) + ((t32*t133 + t65*t132) + t97*t131));
    const double t142 = pd[23]*t121 - (((pd[311]*t141 + pd[313]*t140) + (pd[317]*t136 + pd[327]*t135)) + ((pd[338]*t134 + t63*t132) + (t95*t131 + t30*t133)));
    const double t143 = pd[18]*x[12] - ((((pd[309]*t142 + pd[310]*t141) + (pd[312]*t140 + pd[316]*t136)) + ((pd[326]*t135 + pd[337]*t134) + (t28*t133 + t61*t132))) + t93*t131);
    const double o9 = t143;
    const double o10 = t142;
    const double o11 = t141;
    const double o12 = t140;
    const double t144 = pd[46]*x[16] - (((pd[320]*t136 + pd[330]*t135) + (pd[341]*t134 + t36*t133)) + (t69*t132 + t101*t131));
    const double o13 = t144;
    const double t145 = pd[50]*x[17] - (((pd[321]*t136 + pd[331]*t135) + (pd[342]*t134 + t38*t133)) + (t71*t132 + t103*t131));
    const double o14 = t145;
    const double t146 = pd[54]*x[18] - (((pd[322]*t136 + pd[332]*t135) + (pd[343]*t134 + t40*t133)) + (t73*t132 + t105*t131));
    const double o15 = t146;
    const double t147 = pd[58]*x[19] - (((pd[323]*t136 + pd[333]*t135) + (pd[344]*t134 + t42*t133)) + (t75*t132 + t107*t131));
    const double o16 = t147;
    const double t148 = pd[382]*t120 - (((pd[325]*t136 + pd[335]*t135) + (pd[346]*t134 + pd[359]*t133)) + (pd[370]*t132 + pd[381]*t131));
    const double t149 = pd[383]*x[20] - (((pd[315]*t148 + pd[324]*t136) + (pd[334]*t135 + pd[345]*t134)) + ((pd[358]*t133 + pd[369]*t132) + pd[380]*t131));
    const double o17 = t149;
    const double o18 = t148;
    if (!((t57 > 0.0) & (t57 < HUGE_VAL) & (t89 > 0.0) & (t89 < HUGE_VAL) & (t119 > 0.0) & (t119 < HUGE_VAL))) return 2;
    if (chk) { const double osum = (((((o0 + o1) + (o2 + o3)) + ((o4 + o5) + (o6 + o7))) + (((o8 + o9) + (o10 + o11)) + ((o12 + o13) + (o14 + o15)))) + ((o16 + o17) + o18)); if (!(osum - osum == 0.0)) return 3; }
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
    vbar[15] = o15;
    vbar[16] = o16;
    vbar[17] = o17;
    vbar[18] = o18;
    return 0;
}

/* xdot from (x, u, p) directly, for boomsat_rhs: the same equations, normal form and
 * factorization as boomsat_rhs_core_, but nothing hoisted into pd (when the parameter-only
 * work is redone on every call this is the cheaper form).  0 ok, 2 a pivot <= 0 or non-finite */
static int boomsat_rhs_direct_(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot)
{
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[10], x[11], x[9], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double t0 = p[19] + p[17];
    const double t1 = p[31] + p[29];
    const double t2 = p[43] + p[41];
    const double t3 = p[56]*p[55];
    const double t4 = 1.0*t3;
    const double t5 = p[54]*p[49] - p[52]*p[51];
    const double t6 = (t5*t5);
    const double t7 = (p[56]*p[56]);
    const double t8 = 1.0/t7;
    const double t9 = t8*p[59];
    const double t10 = t6*t9;
    const double t11 = p[53]*p[51] - p[54]*p[50];
    const double t12 = (t11*t11);
    const double t13 = t9*t12;
    const double t14 = p[52]*p[50] - p[53]*p[49];
    const double t15 = (t14*t14);
    const double t16 = t9*t15;
    const double t17 = t4 + 4*((t10 + t13) + t16);
    const double t18 = 1.0/p[56];
    const double t19 = t18*p[54];
    const double t20 = t19*p[65];
    const double t21 = t18*p[53];
    const double t22 = t21*p[64];
    const double t23 = t18*p[52];
    const double t24 = t23*p[62];
    const double t25 = 2.7530109693450697*((t20 + t22) + t24);
    const double t26 = t19*p[64];
    const double t27 = t21*p[63];
    const double t28 = t23*p[61];
    const double t29 = 2.7530109693450697*((t26 + t27) + t28);
    const double t30 = t19*p[62];
    const double t31 = t21*p[61];
    const double t32 = t23*p[60];
    const double t33 = 2.7530109693450697*((t30 + t31) + t32);
    const double t34 = t17 + 2.7530109693450697*((t19*t25 + t21*t29) + t23*t33);
    const double t35 = 9.5615568204232684*(-((t20 + t22) + t24));
    const double t36 = t19*t35;
    const double t37 = 9.5615568204232684*(-((t26 + t27) + t28));
    const double t38 = t21*t37;
    const double t39 = 9.5615568204232684*(-((t30 + t31) + t32));
    const double t40 = t23*t39;
    const double t41 = 2.7530109693450697*((t36 + t38) + t40) - 4*((t10 + t13) + t16);
    const double t42 = 1.0/t34;
    const double t43 = t41*t42;
    const double t44 = t17 - (9.5615568204232684*((t36 + t38) + t40) + t41*t43);
    const double t45 = (p[54]*p[54]);
    const double t46 = t45*p[59];
    const double t47 = (p[53]*p[53]);
    const double t48 = t47*p[59];
    const double t49 = (p[52]*p[52]);
    const double t50 = t49*p[59];
    const double t51 = t4 + 4*((t46 + t48) + t50);
    const double t52 = t8*t14;
    const double t53 = t52*p[65];
    const double t54 = t5*t8;
    const double t55 = t54*p[64];
    const double t56 = t8*t11;
    const double t57 = t56*p[62];
    const double t58 = 2.7530109693450697*(-((t53 + t55) + t57));
    const double t59 = t52*p[64];
    const double t60 = t54*p[63];
    const double t61 = t56*p[61];
    const double t62 = 2.7530109693450697*(-((t59 + t60) + t61));
    const double t63 = t52*p[62];
    const double t64 = t54*p[61];
    const double t65 = t56*p[60];
    const double t66 = 2.7530109693450697*(-((t63 + t64) + t65));
    const double t67 = t18*t14;
    const double t68 = t67*p[59]*p[54];
    const double t69 = t21*t5*p[59];
    const double t70 = t18*t11;
    const double t71 = t70*p[59]*p[52];
    const double t72 = 4*((t68 + t69) + t71);
    const double t73 = t19*t58;
    const double t74 = t21*t62;
    const double t75 = t23*t66;
    const double t76 = t72 + 2.7530109693450697*((t73 + t74) + t75);
    const double t77 = t76*t42;
    const double t78 = 4*(-((t68 + t69) + t71));
    const double t79 = t78 - (9.5615568204232684*((t73 + t74) + t75) + t41*t77);
    const double t80 = 1.0/t44;
    const double t81 = t79*t80;
    const double t82 = t51 - ((2.7530109693450697*((t52*t58 + t54*t62) + t56*t66) + t76*t77) + t79*t81);
    const double t83 = 9.5615568204232684*((t59 + t60) + t61);
    const double t84 = t54*t83;
    const double t85 = 9.5615568204232684*((t63 + t64) + t65);
    const double t86 = t56*t85;
    const double t87 = 9.5615568204232684*((t53 + t55) + t57);
    const double t88 = t52*t87;
    const double t89 = t19*t87;
    const double t90 = t21*t83;
    const double t91 = t23*t85;
    const double t92 = t78 + 2.7530109693450697*((t89 + t90) + t91);
    const double t93 = t92*t42;
    const double t94 = t72 - (9.5615568204232684*((t89 + t90) + t91) + t41*t93);
    const double t95 = t94*t80;
    const double t96 = -((4*((t46 + t48) + t50) + 2.7530109693450697*((t84 + t86) + t88)) + (t76*t93 + t79*t95));
    const double t97 = 1.0/t82;
    const double t98 = t96*t97;
    const double t99 = t51 + 9.5615568204232684*((t84 + t86) + t88) - ((t92*t93 + t94*t95) + t96*t98);
    const double t100 = p[76]*p[75];
    const double t101 = 1.0*t100;
    const double t102 = t101;
    const double t103 = t101;
    const double t104 = t101;
    const double t105 = t101;
    const double t106 = p[88]*p[93];
    const double t107 = 0.72376005482796768*t106;
    const double t108 = p[88]*p[89];
    const double t109 = 0.018201919245057797*t108;
    const double t110 = p[88]*p[91];
    const double t111 = 0.25803802592697456*t110;
    const double t112 = (t107 + t109) + t111;
    const double t113 = 0.28355776700855495*t106;
    const double t114 = 0.23914381755326003*t108;
    const double t115 = 0.47729841543818502*t110;
    const double t116 = 0.065327648069971683*t108 + 0.30399575715576177*t110 - 0.36932340522573348*t106;
    const double t117 = 1.0/t112;
    const double t118 = t116*t117;
    const double t119 = (t113 + t114) + t115 - t116*t118;
    const double t120 = p[0] + p[59];
    const double t121 = 1.0/p[76];
    const double t122 = t121*p[75];
    const double t123 = p[73]*p[71] - p[74]*p[70];
    const double t124 = t18*p[55];
    const double t125 = 0.26666666666666661*t106;
    const double t126 = 0.33333333333333343*t110;
    const double t127 = 0.39999999999999997*t108;
    const double t128 = (t125 + t126) + t127;
    const double t129 = (p[88]*p[88]);
    const double t130 = t128/t129;
    const double t131 = p[86]*p[84] - p[87]*p[83];
    const double t132 = 0.78299175603962579*p[75];
    const double t133 = t123*t132;
    const double t134 = 1.0/t102;
    const double t135 = t133*t134;
    const double t136 = 0.43393589511071928*p[75];
    const double t137 = t123*t136;
    const double t138 = 1.0/t103;
    const double t139 = t137*t138;
    const double t140 = 0.78299175603962579*t100;
    const double t141 = t140*p[72];
    const double t142 = 1.0/t104;
    const double t143 = t141*t142;
    const double t144 = 0.43393589511071928*t100;
    const double t145 = t144*p[72];
    const double t146 = 1.0/t105;
    const double t147 = t145*t146;
    const double t148 = 0.43570934618578133*t106;
    const double t149 = 0.28257270525713329*t110;
    const double t150 = 0.064709704596711118*t108;
    const double t151 = (t148 + t149) + t150;
    const double t152 = 1.0/p[88];
    const double t153 = t131*t152;
    const double t154 = t151*t153;
    const double t155 = t154*t117;
    const double t156 = 0.38526225334058589*t110;
    const double t157 = 0.25064155373873259*t108;
    const double t158 = 0.20196791196859923*t106;
    const double t159 = t156 + t157 - t158;
    const double t160 = t153*t159 - t116*t155;
    const double t161 = 1.0/t119;
    const double t162 = t160*t161;
    const double t163 = 2*p[59];
    const double t164 = t70*t163;
    const double t165 = 0.78299175603962579*p[55];
    const double t166 = t164 + t11*t165;
    const double t167 = t166*t42;
    const double t168 = 0.43393589511071928*p[55];
    const double t169 = t168*t11 - (t164 + t41*t167);
    const double t170 = t169*t80;
    const double t171 = t163*p[52];
    const double t172 = t3*p[52];
    const double t173 = t171 + 0.78299175603962579*t172 - (t76*t167 + t79*t170);
    const double t174 = t173*t97;
    const double t175 = 0.43393589511071928*t172 - ((t171 + t92*t167) + (t94*t170 + t96*t174));
    const double t176 = 1.0/t99;
    const double t177 = t175*t176;
    const double t178 = ((t120 + 1.0*(((t49*t3 + t100*(p[72]*p[72])) + (t122*(t123*t123) + t122*(p[69]*p[69]))) + (t124*t12 + t124*(p[49]*p[49])))) + (t128*(p[85]*p[85]) + t130*(t131*t131))) + t130*(p[82]*p[82]) - ((((t135*t133 + t137*t139) + (t141*t143 + t145*t147)) + ((t154*t155 + t160*t162) + (t166*t167 + t169*t170))) + (t173*t174 + t175*t177));
    const double t179 = p[74]*p[69] - p[72]*p[71];
    const double t180 = p[87]*p[82] - p[85]*p[84];
    const double t181 = t179*p[75];
    const double t182 = 0.78299175603962579*t181;
    const double t183 = t182*t134;
    const double t184 = 0.43393589511071928*t181;
    const double t185 = t184*t138;
    const double t186 = t100*p[73];
    const double t187 = 0.78299175603962579*t186;
    const double t188 = t187*t142;
    const double t189 = t144*p[73];
    const double t190 = t189*t146;
    const double t191 = t152*t180;
    const double t192 = t151*t191;
    const double t193 = t192*t117;
    const double t194 = t191*t159 - t116*t193;
    const double t195 = t194*t161;
    const double t196 = t123*t121;
    const double t197 = t121*p[69];
    const double t198 = t197*p[75];
    const double t199 = t124*p[50];
    const double t200 = t180*t130;
    const double t201 = t130*p[83];
    const double t202 = t18*t5;
    const double t203 = t163*t202;
    const double t204 = t203 + t5*t165;
    const double t205 = t204*t42;
    const double t206 = t168*t5 - (t203 + t41*t205);
    const double t207 = t206*t80;
    const double t208 = t163*p[53];
    const double t209 = 0.78299175603962579*t3;
    const double t210 = t208 + t209*p[53] - (t76*t205 + t79*t207);
    const double t211 = t210*t97;
    const double t212 = 0.43393589511071928*t3;
    const double t213 = t212*p[53] - ((t208 + t92*t205) + (t94*t207 + t96*t211));
    const double t214 = t213*t176;
    const double t215 = (1.0*(((t172*p[53] + t181*t196) + (t186*p[72] + t198*p[70])) + (t199*p[49] + t124*t5*t11)) + t131*t200) + (t201*p[82] + t128*p[85]*p[86]) - ((((t183*t133 + t137*t185) + (t141*t188 + t145*t190)) + ((t154*t193 + t160*t195) + (t166*t205 + t169*t207))) + (t173*t211 + t175*t214));
    const double t216 = 1.0/t178;
    const double t217 = t215*t216;
    const double t218 = ((t120 + 1.0*(((t47*t3 + t100*(p[73]*p[73])) + (t122*(t179*t179) + t122*(p[70]*p[70]))) + (t124*t6 + t124*(p[50]*p[50])))) + (t128*(p[86]*p[86]) + t130*(t180*t180))) + t130*(p[83]*p[83]) - ((((t183*t182 + t184*t185) + (t187*t188 + t189*t190)) + ((t192*t193 + t194*t195) + (t215*t217 + t204*t205))) + ((t206*t207 + t210*t211) + t213*t214));
    const double t219 = p[72]*p[70] - p[73]*p[69];
    const double t220 = p[85]*p[83] - p[86]*p[82];
    const double t221 = t132*t219;
    const double t222 = t221*t134;
    const double t223 = t219*t136;
    const double t224 = t223*t138;
    const double t225 = t140*p[74];
    const double t226 = t225*t142;
    const double t227 = t144*p[74];
    const double t228 = t227*t146;
    const double t229 = t152*t220;
    const double t230 = t151*t229;
    const double t231 = t230*t117;
    const double t232 = t229*t159 - t116*t231;
    const double t233 = t232*t161;
    const double t234 = t124*t14;
    const double t235 = t128*p[87];
    const double t236 = t67*t163;
    const double t237 = t236 + t14*t165;
    const double t238 = t237*t42;
    const double t239 = t168*t14 - (t236 + t41*t238);
    const double t240 = t239*t80;
    const double t241 = t163*p[54];
    const double t242 = t241 + t209*p[54] - (t76*t238 + t79*t240);
    const double t243 = t242*t97;
    const double t244 = t212*p[54] - ((t241 + t92*t238) + (t94*t240 + t96*t243));
    const double t245 = t244*t176;
    const double t246 = (1.0*(((t172*p[54] + t198*p[71]) + (t234*t11 + t100*p[72]*p[74])) + (t219*t196*p[75] + t124*p[49]*p[51])) + t235*p[85]) + (t131*t220*t130 + t130*p[82]*p[84]) - ((((t222*t133 + t137*t224) + (t141*t226 + t145*t228)) + ((t154*t231 + t160*t233) + (t166*t238 + t169*t240))) + (t173*t243 + t175*t245));
    const double t247 = t246*t216;
    const double t248 = t219*t121;
    const double t249 = t121*p[70];
    const double t250 = (1.0*(((t181*t248 + t186*p[74]) + (t199*p[51] + t234*t5)) + (t249*p[71]*p[75] + t3*p[53]*p[54])) + t220*t200) + (t201*p[84] + t235*p[86]) - ((((t222*t182 + t184*t224) + (t187*t226 + t189*t228)) + ((t192*t231 + t194*t233) + (t215*t247 + t204*t238))) + ((t206*t240 + t210*t243) + t213*t245));
    const double t251 = 1.0/t218;
    const double t252 = t250*t251;
    const double t253 = ((t120 + 1.0*(((t45*t3 + t100*(p[74]*p[74])) + (t122*(t219*t219) + t122*(p[71]*p[71]))) + (t124*t15 + t124*(p[51]*p[51])))) + (t128*(p[87]*p[87]) + t130*(t220*t220))) + t130*(p[84]*p[84]) - ((((t222*t221 + t223*t224) + (t225*t226 + t227*t228)) + ((t230*t231 + t232*t233) + (t246*t247 + t250*t252))) + ((t237*t238 + t239*t240) + (t242*t243 + t244*t245)));
    const double t254 = (p[66]*p[72] + p[67]*p[73]) + p[68]*p[74];
    const double t255 = (t100*(t254*t254) + t100*(x[28]*x[28])) + t100*(x[29]*x[29]);
    const double t256 = t179*t121;
    const double t257 = (t196*p[66] + t248*p[68]) + t256*p[67];
    const double t258 = (t100*(t257*t257) + t100*(x[26]*x[26])) + t100*(x[27]*x[27]);
    const double t259 = t100*t254;
    const double t260 = t100*t257;
    const double t261 = t259*x[28];
    const double t262 = (1.0*(t255 + t258) + 0.86787179022143857*(t259*x[29] + t260*x[27])) + 1.5659835120792516*(t261 + t260*x[26]);
    const double t263 = t121*p[71];
    const double t264 = (t197*p[66] + t263*p[68]) + t249*p[67];
    const double t265 = t140*x[26];
    const double t266 = t101*t257;
    const double t267 = p[75]*(p[76]*p[76]);
    const double t268 = 0.56882574370991079*t267;
    const double t269 = t264*t144;
    const double t270 = 0.090766786886386966*t267;
    const double t271 = 0.5*t267;
    const double t272 = -(((t264*t265 + t264*t266) + (t268*x[26] + t269*x[27])) + (t270*x[27] + t257*t271));
    const double t273 = t101*t264;
    const double t274 = t100*x[28];
    const double t275 = 0.78299175603962579*t274;
    const double t276 = -(((t254*t273 + t254*t271) + (t264*t275 + t268*x[28])) + (t269*x[29] + t270*x[29]));
    const double t277 = (p[76]*p[76]*p[76]);
    const double t278 = 0.33333333333333331*t277*p[75];
    const double t279 = t100*(t264*t264) + t264*t267;
    const double t280 = 0.86787179022143857*t259;
    const double t281 = (t278 + 1.0*(t255 + t279)) + (1.5659835120792516*t261 + t280*x[29]);
    const double t282 = -((1.0*((t254*t260 + t274*x[26]) + t100*x[27]*x[29]) + 0.43393589511071928*(t259*x[27] + t260*x[29])) + 0.78299175603962579*(t259*x[26] + t260*x[28]));
    const double t283 = (p[88]*p[88]*p[88]);
    const double t284 = t152*p[84];
    const double t285 = t152*p[83];
    const double t286 = t152*p[82];
    const double t287 = (t284*p[81] + t285*p[80]) + t286*p[79];
    const double t288 = t129*p[89];
    const double t289 = t129*p[91];
    const double t290 = t129*p[93];
    const double t291 = ((0.021333333333333329*t283*p[89] + 0.15999999999999998*t287*t288) + (0.37777777777777788*t287*t289 + 0.20187654320987652*t283*p[93])) + (0.11012345679012349*t283*p[91] + 0.46222222222222215*t287*t290);
    const double t292 = (p[79]*p[85] + p[80]*p[86]) + p[81]*p[87];
    const double t293 = (t292*t292);
    const double t294 = t106*t293;
    const double t295 = (t287*t287);
    const double t296 = t106*t295;
    const double t297 = t110*t293;
    const double t298 = t110*t295;
    const double t299 = t108*t293;
    const double t300 = t108*t295;
    const double t301 = (t291 + 0.26666666666666661*(t294 + t296)) + (0.33333333333333343*(t297 + t298) + 0.39999999999999997*(t299 + t300));
    const double t302 = t158*x[31];
    const double t303 = 0.18939852668446247*t290;
    const double t304 = t156*x[31];
    const double t305 = (t153*p[79] + t191*p[80]) + t229*p[81];
    const double t306 = t125*t305;
    const double t307 = t149*t287;
    const double t308 = t150*t287;
    const double t309 = 0.38194212517728393*t290;
    const double t310 = t148*t287;
    const double t311 = 0.019207717649999852*t288;
    const double t312 = 0.16767590088262693*t289;
    const double t313 = t287*t157;
    const double t314 = 0.070953887219302389*t288;
    const double t315 = 0.20921142635154705*t289;
    const double t316 = t287*t126;
    const double t317 = t287*t127;
    const double t318 = 0.23111111111111107*t290;
    const double t319 = 0.18888888888888894*t289;
    const double t320 = 0.079999999999999988*t288;
    const double t321 = t287*t302 + t303*x[31] - ((((t287*t304 + t287*t306) + (t307*x[30] + t308*x[30])) + ((t309*x[30] + t310*x[30]) + (t311*x[30] + t312*x[30]))) + (((t313*x[31] + t314*x[31]) + (t315*x[31] + t316*t305)) + ((t317*t305 + t318*t305) + (t319*t305 + t320*t305))));
    const double t322 = t148*x[30];
    const double t323 = t157*x[31];
    const double t324 = t127*t305;
    const double t325 = t149*t292;
    const double t326 = t150*t292;
    const double t327 = t292*t125;
    const double t328 = t292*t126;
    const double t329 = t292*t302 - (((t292*t322 + t292*t304) + (t292*t323 + t292*t324)) + ((t325*x[30] + t326*x[30]) + (t327*t305 + t328*t305)));
    const double t330 = (x[30]*x[30]);
    const double t331 = (x[31]*x[31]);
    const double t332 = t110*t305;
    const double t333 = 0.77052450668117178*t332;
    const double t334 = 0.56514541051426659*t332;
    const double t335 = t108*t305;
    const double t336 = 0.50128310747746518*t335;
    const double t337 = 0.60799151431152354*t110;
    const double t338 = t337*x[30];
    const double t339 = 0.13065529613994337*t108;
    const double t340 = t339*x[31];
    const double t341 = t106*t305;
    const double t342 = 0.40393582393719846*t341;
    const double t343 = t106*x[30];
    const double t344 = 0.73864681045146696*t343;
    const double t345 = t108*x[30];
    const double t346 = (((t107*t330 + t109*t330) + (t111*t330 + t113*t331)) + ((t114*t331 + t115*t331) + (t333*x[31] + t334*x[30]))) + (((t336*x[31] + t338*x[31]) + (t340*x[30] + 0.12941940919342224*t305*t345)) + 0.87141869237156266*t305*t343) - (t342*x[31] + t344*x[31]);
    const double t347 = (t305*t305);
    const double t348 = t106*t347;
    const double t349 = t110*t347;
    const double t350 = t108*t347;
    const double t351 = t152*((t346 + 0.26666666666666661*(t348 + t294)) + (0.33333333333333343*(t349 + t297) + 0.39999999999999997*(t350 + t299)));
    const double t352 = -(((t292*t317 + t292*t318) + (t292*t319 + t292*t320)) + (t287*t327 + t287*t328));
    const double t353 = p[27]*p[23] - p[26]*p[24];
    const double t354 = boomsat_cs0;
    const double t355 = t353*t354;
    const double t356 = boomsat_sn0;
    const double t357 = t356*p[22];
    const double t358 = t355 + t357;
    const double t359 = (t358*t358);
    const double t360 = boomsat_cs1;
    const double t361 = p[39]*p[35] - p[38]*p[36];
    const double t362 = boomsat_sn1;
    const double t363 = t360*p[34] - t361*t362;
    const double t364 = (t363*t363);
    const double t365 = boomsat_cs2;
    const double t366 = p[15]*p[11] - p[14]*p[12];
    const double t367 = boomsat_sn2;
    const double t368 = t365*p[10] - t366*t367;
    const double t369 = (t368*t368);
    const double t370 = (p[13]*p[13]);
    const double t371 = t366*t365;
    const double t372 = t367*p[10];
    const double t373 = t371 + t372;
    const double t374 = (t373*t373);
    const double t375 = t354*p[22] - t353*t356;
    const double t376 = (t375*t375);
    const double t377 = (p[37]*p[37]);
    const double t378 = (p[25]*p[25]);
    const double t379 = t361*t360;
    const double t380 = t362*p[34];
    const double t381 = t379 + t380;
    const double t382 = (t381*t381);
    const double t383 = (p[56]*p[56]*p[56]);
    const double t384 = 0.33333333333333331*t383*p[55];
    const double t385 = t18*p[51];
    const double t386 = t18*p[50];
    const double t387 = t18*p[49];
    const double t388 = (t385*p[48] + t386*p[47]) + t387*p[46];
    const double t389 = t7*p[55];
    const double t390 = t3*(t388*t388) + t388*t389;
    const double t391 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t392 = (t3*(t391*t391) + t3*(x[24]*x[24])) + t3*(x[25]*x[25]);
    const double t393 = t3*t391;
    const double t394 = t393*x[25];
    const double t395 = t3*x[24];
    const double t396 = t395*t391;
    const double t397 = (t384 + 1.0*(t390 + t392)) + (0.86787179022143857*t394 + 1.5659835120792516*t396);
    const double t398 = 0.090766786886386966*t389;
    const double t399 = (t67*p[48] + t70*p[46]) + t202*p[47];
    const double t400 = 0.5*t389;
    const double t401 = t212*x[23];
    const double t402 = t399*t4;
    const double t403 = t388*t209;
    const double t404 = 0.56882574370991079*t389;
    const double t405 = -(((t398*x[23] + t399*t400) + (t401*t388 + t402*t388)) + (t403*x[22] + t404*x[22]));
    const double t406 = t3*x[23];
    const double t407 = t399*t3;
    const double t408 = -((1.0*((t399*t393 + t395*x[22]) + t406*x[25]) + 0.43393589511071928*(t407*x[25] + t406*t391)) + 0.78299175603962579*(t399*t395 + t393*x[22]));
    const double t409 = (t3*(t399*t399) + t3*(x[22]*x[22])) + t3*(x[23]*x[23]);
    const double t410 = t399*t406;
    const double t411 = (1.0*(t392 + t409) + 0.86787179022143857*(t394 + t410)) + 1.5659835120792516*(t396 + t407*x[22]);
    const double t412 = t212*x[25];
    const double t413 = t4*t388;
    const double t414 = -(((t398*x[25] + t412*t388) + (t413*t391 + t400*t391)) + (t403*x[24] + t404*x[24]));
    const double t415 = x[22] - x[23];
    const double t416 = 2*t67;
    const double t417 = t415*t416;
    const double t418 = 2*(x[24] - x[25]);
    const double t419 = t418*p[54];
    const double t420 = -((t417 + t419) + (p[48] + p[51]));
    const double t421 = 2*t202;
    const double t422 = t421*t415;
    const double t423 = t418*p[53];
    const double t424 = (t422 + t423) + (p[47] + p[50]);
    const double t425 = 1.5659835120792516*t407;
    const double t426 = (t384 + 1.0*(t390 + t409)) + (0.86787179022143857*t410 + t425*x[22]);
    const double t427 = 1.5659835120792516*t260;
    const double t428 = 0.86787179022143857*t260;
    const double t429 = (t278 + 1.0*(t258 + t279)) + (t427*x[26] + t428*x[27]);
    const double t430 = t152*t352;
    const double t431 = ((t346 + t291) + (0.26666666666666661*(t348 + t296) + 0.33333333333333343*(t349 + t298))) + 0.39999999999999997*(t350 + t300);
    const double t432 = p[19]*p[13];
    const double t433 = t432 + p[17]*p[13];
    const double t434 = 1.0/t0;
    const double t435 = t433*t434;
    const double t436 = -(0.78299175603962579*t259 + t101*x[28]);
    const double t437 = t264*t140;
    const double t438 = t437 + t268;
    const double t439 = t436*t197 + t438*p[72];
    const double t440 = t439*t134;
    const double t441 = -(t101*x[29] + t254*t144);
    const double t442 = t269 + t270;
    const double t443 = t197*t441 + t442*p[72];
    const double t444 = t443*t138;
    const double t445 = 0.78299175603962579*t260;
    const double t446 = t101*x[26];
    const double t447 = t445 + t446;
    const double t448 = -(t437 + t268);
    const double t449 = t197*t447 + t448*t196;
    const double t450 = t449*t142;
    const double t451 = 1.0/t1;
    const double t452 = p[31]*p[25] + p[29]*p[25];
    const double t453 = t451*t452;
    const double t454 = t144*t257;
    const double t455 = t101*x[27];
    const double t456 = t454 + t455;
    const double t457 = -(t269 + t270);
    const double t458 = t197*t456 + t196*t457;
    const double t459 = t458*t146;
    const double t460 = -((t325 + t326) + t148*t292);
    const double t461 = t152*t460;
    const double t462 = ((t307 + t308) + (t309 + t310)) + (t311 + t312);
    const double t463 = t461*p[82] + t462*p[85];
    const double t464 = t463*t117;
    const double t465 = t292*t158 - (t292*t156 + t292*t157);
    const double t466 = t152*t465;
    const double t467 = t287*t156;
    const double t468 = t287*t158;
    const double t469 = (t467 + t313) + (t314 + t315) - (t303 + t468);
    const double t470 = t466*p[82] + t469*p[85] - t116*t464;
    const double t471 = t470*t161;
    const double t472 = p[43]*p[37];
    const double t473 = t472 + p[41]*p[37];
    const double t474 = 1.0/t2;
    const double t475 = t473*t474;
    const double t476 = t144*x[29];
    const double t477 = t101*t254;
    const double t478 = (t476 + t275) + t477;
    const double t479 = t144*x[27];
    const double t480 = -((t479 + t265) + t266);
    const double t481 = t196*t478 + t480*p[72];
    const double t482 = -((t476 + t275) + t477);
    const double t483 = t273 + t271;
    const double t484 = t197*t482 + t483*p[72];
    const double t485 = t292*t127;
    const double t486 = -((t327 + t328) + t485);
    const double t487 = t287*t125;
    const double t488 = ((t316 + t317) + (t318 + t487)) + (t319 + t320);
    const double t489 = t286*t486 + t488*p[85];
    const double t490 = t209*x[24];
    const double t491 = t4*t391;
    const double t492 = -((t490 + t412) + t491);
    const double t493 = t413 + t400;
    const double t494 = t492*t387 + t493*p[52];
    const double t495 = (t327 + t328) + t485;
    const double t496 = t149*x[30];
    const double t497 = t126*t305;
    const double t498 = t150*x[30];
    const double t499 = t302 - (((t322 + t304) + (t496 + t306)) + ((t497 + t498) + (t323 + t324)));
    const double t500 = t152*(t153*t495 + t499*p[85]);
    const double t501 = t18*((t490 + t412) + t491);
    const double t502 = t209*x[22];
    const double t503 = -((t401 + t502) + t402);
    const double t504 = t501*t11 + t503*p[52];
    const double t505 = -(t413 + t400);
    const double t506 = (t401 + t502) + t402;
    const double t507 = t505*t70 + t506*t387;
    const double t508 = -(((t316 + t317) + (t318 + t487)) + (t319 + t320));
    const double t509 = t152*(((t322 + t304) + (t496 + t306)) + ((t497 + t498) + (t323 + t324)) - t302);
    const double t510 = t153*t508 + t509*p[82];
    const double t511 = (t479 + t265) + t266;
    const double t512 = -(t273 + t271);
    const double t513 = t197*t511 + t196*t512;
    const double t514 = t420*p[59];
    const double t515 = t514*t202;
    const double t516 = t424*p[59];
    const double t517 = t516*t67;
    const double t518 = t403 + t404;
    const double t519 = -(t4*x[24] + t209*t391);
    const double t520 = t18*t519;
    const double t521 = (t33 + 2*(t515 + t517)) + (t518*p[52] + t520*p[49]);
    const double t522 = t521*t42;
    const double t523 = -(t212*t391 + t4*x[25]);
    const double t524 = t212*t388;
    const double t525 = t524 + t398;
    const double t526 = (t39 + t523*t387) + t525*p[52] - (2*(t515 + t517) + t41*t522);
    const double t527 = t526*t80;
    const double t528 = t516*p[54];
    const double t529 = t514*p[53];
    const double t530 = -(t403 + t404);
    const double t531 = t399*t209;
    const double t532 = t4*x[22];
    const double t533 = t531 + t532;
    const double t534 = (t66 + 2*(t528 + t529)) + (t530*t70 + t533*t387) - (t76*t522 + t79*t527);
    const double t535 = t534*t97;
    const double t536 = -(t524 + t398);
    const double t537 = t18*t536;
    const double t538 = t212*t399;
    const double t539 = t4*x[23];
    const double t540 = t538 + t539;
    const double t541 = (t85 + t537*t11) + t540*t387 - ((2*(t528 + t529) + t92*t522) + (t94*t527 + t96*t535));
    const double t542 = t541*t176;
    const double t543 = (((t197*t481 + t196*t484) + (t153*t489 + t494*t70)) + ((t500*p[82] + t504*t387) + (t507*p[52] + t510*p[85]))) + t513*p[72] - ((((t440*t133 + t137*t444) + (t141*t450 + t145*t459)) + ((t154*t464 + t160*t471) + (t166*t522 + t169*t527))) + (t173*t535 + t175*t542));
    const double t544 = t543*t216;
    const double t545 = (((t514 + t249*t481) + (t256*t484 + t191*t489)) + ((t494*t202 + t500*p[83]) + (t504*t386 + t507*p[53]))) + (t510*p[86] + t513*p[73]) - ((((p[3] + t440*t182) + (t184*t444 + t187*t450)) + ((t189*t459 + t192*t464) + (t194*t471 + t215*t544))) + ((t204*t522 + t206*t527) + (t210*t535 + t213*t542)));
    const double t546 = t545*t251;
    const double t547 = (((t516 + p[2]) + (t263*t481 + t248*t484)) + ((t229*t489 + t494*t67) + (t500*p[84] + t504*t385))) + ((t507*p[54] + t510*p[87]) + t513*p[74]) - ((((t440*t221 + t223*t444) + (t225*t450 + t227*t459)) + ((t230*t464 + t232*t471) + (t246*t544 + t250*t546))) + ((t237*t522 + t239*t527) + (t242*t535 + t244*t542)));
    const double t548 = 1.0/t253;
    const double t549 = t547*t548;
    const double t550 = ((((p[4] + p[60]) + (t197*((t197*t262 + t196*t272) + t276*p[72]) + t196*((t197*t272 + t196*t281) + t282*p[72]))) + ((t153*((t153*t301 + t286*t321) + t329*p[85]) + t286*((t153*t321 + t351*p[82]) + t352*p[85])) + (t359*p[32] + t359*p[29]))) + (((t364*p[42] + t364*p[40]) + (t369*p[18] + t369*p[16])) + ((t370*p[19] + t370*p[17]) + (t374*p[20] + t374*p[17])))) + ((((t376*p[30] + t376*p[28]) + (t377*p[43] + t377*p[41])) + ((t378*p[31] + t378*p[29]) + (t382*p[44] + t382*p[41]))) + (((t70*((t397*t70 + t405*t387) + t408*p[52]) + t387*((t405*t70 + t411*t387) + t414*p[52])) + (p[59]*(t420*t420) + p[59]*(t424*t424))) + ((p[52]*((t408*t70 + t414*t387) + t426*p[52]) + p[72]*((t197*t276 + t196*t282) + t429*p[72])) + p[85]*((t153*t329 + t430*p[82]) + t431*p[85])))) - ((((t433*t435 + t440*t439) + (t443*t444 + t449*t450)) + ((t453*t452 + t458*t459) + (t463*t464 + t470*t471))) + (((t473*t475 + t543*t544) + (t545*t546 + t547*t549)) + ((t521*t522 + t526*t527) + (t534*t535 + t541*t542))));
    const double t551 = t121*t272;
    const double t552 = t121*t262;
    const double t553 = (t179*t551 + t276*p[73]) + t552*p[70];
    const double t554 = (t256*t281 + t282*p[73]) + t551*p[70];
    const double t555 = t152*t321;
    const double t556 = (t191*t301 + t329*p[86]) + t555*p[83];
    const double t557 = (t191*t321 + t351*p[83]) + t352*p[86];
    const double t558 = (t405*t202 + t411*t386) + t414*p[53];
    const double t559 = (t397*t202 + t405*t386) + t408*p[53];
    const double t560 = (t249*t276 + t256*t282) + t429*p[73];
    const double t561 = (t408*t202 + t414*t386) + t426*p[53];
    const double t562 = (t191*t329 + t430*p[83]) + t431*p[86];
    const double t563 = p[25]*p[24] - p[27]*p[22];
    const double t564 = t354*t563;
    const double t565 = t356*p[23];
    const double t566 = t564 + t565;
    const double t567 = (t566*t566);
    const double t568 = p[37]*p[36] - p[39]*p[34];
    const double t569 = t360*p[35] - t362*t568;
    const double t570 = (t569*t569);
    const double t571 = p[13]*p[12] - p[15]*p[10];
    const double t572 = t365*t571;
    const double t573 = t367*p[11];
    const double t574 = t572 + t573;
    const double t575 = (t574*t574);
    const double t576 = t354*p[23] - t356*t563;
    const double t577 = (t576*t576);
    const double t578 = t365*p[11] - t367*t571;
    const double t579 = (t578*t578);
    const double t580 = (p[38]*p[38]);
    const double t581 = (p[14]*p[14]);
    const double t582 = (p[26]*p[26]);
    const double t583 = t360*t568;
    const double t584 = t362*p[35];
    const double t585 = t583 + t584;
    const double t586 = (t585*t585);
    const double t587 = (t417 + t419) + (p[48] + p[51]);
    const double t588 = 2*t70;
    const double t589 = t588*t415;
    const double t590 = t418*p[52];
    const double t591 = -((t589 + t590) + (p[46] + p[49]));
    const double t592 = p[29]*p[26];
    const double t593 = p[31]*p[26];
    const double t594 = t592 + t593;
    const double t595 = t594*t451;
    const double t596 = t436*t249 + t438*p[73];
    const double t597 = t596*t134;
    const double t598 = t249*t441 + t442*p[73];
    const double t599 = t598*t138;
    const double t600 = t121*t447;
    const double t601 = t448*t256 + t600*p[70];
    const double t602 = t601*t142;
    const double t603 = t249*t456 + t256*t457;
    const double t604 = t603*t146;
    const double t605 = t461*p[83] + t462*p[86];
    const double t606 = t605*t117;
    const double t607 = t466*p[83] + t469*p[86] - t116*t606;
    const double t608 = t607*t161;
    const double t609 = p[43]*p[38];
    const double t610 = p[41]*p[38];
    const double t611 = t609 + t610;
    const double t612 = t611*t474;
    const double t613 = t587*p[59];
    const double t614 = t256*t478 + t480*p[73];
    const double t615 = t121*t482;
    const double t616 = t483*p[73] + t615*p[70];
    const double t617 = t152*t486;
    const double t618 = t488*p[86] + t617*p[83];
    const double t619 = t191*t495 + t499*p[86];
    const double t620 = t492*t386 + t493*p[53];
    const double t621 = t5*t501 + t503*p[53];
    const double t622 = t505*t202 + t506*t386;
    const double t623 = t249*t511 + t256*t512;
    const double t624 = t191*t508 + t509*p[83];
    const double t625 = t613*t70;
    const double t626 = t591*p[59];
    const double t627 = t626*t67;
    const double t628 = (t29 + 2*(t625 + t627)) + (t518*p[53] + t520*p[50]);
    const double t629 = t628*t42;
    const double t630 = (t37 + t523*t386) + t525*p[53] - (2*(t625 + t627) + t41*t629);
    const double t631 = t630*t80;
    const double t632 = t626*p[54];
    const double t633 = t613*p[52];
    const double t634 = (t62 + 2*(t632 + t633)) + (t530*t202 + t533*t386) - (t76*t629 + t79*t631);
    const double t635 = t634*t97;
    const double t636 = (t83 + t537*t5) + t540*t386 - ((2*(t632 + t633) + t92*t629) + (t94*t631 + t96*t635));
    const double t637 = t636*t176;
    const double t638 = (((t613 + p[3]) + (t197*t614 + t196*t616)) + ((t153*t618 + t286*t619) + (t620*t70 + t621*t387))) + ((t622*p[52] + t623*p[72]) + t624*p[85]) - ((((t597*t133 + t137*t599) + (t141*t602 + t145*t604)) + ((t154*t606 + t160*t608) + (t166*t629 + t169*t631))) + (t173*t635 + t175*t637));
    const double t639 = t638*t216;
    const double t640 = (((t249*t614 + t256*t616) + (t191*t618 + t285*t619)) + ((t620*t202 + t621*t386) + (t622*p[53] + t623*p[73]))) + t624*p[86] - ((((t597*t182 + t184*t599) + (t187*t602 + t189*t604)) + ((t192*t606 + t194*t608) + (t215*t639 + t204*t629))) + ((t206*t631 + t210*t635) + t213*t637));
    const double t641 = t640*t251;
    const double t642 = p[17]*p[14];
    const double t643 = p[19]*p[14];
    const double t644 = t642 + t643;
    const double t645 = t644*t434;
    const double t646 = (((t626 + t263*t614) + (t248*t616 + t229*t618)) + ((t284*t619 + t620*t67) + (t621*t385 + t622*p[54]))) + (t623*p[74] + t624*p[87]) - ((((p[1] + t597*t221) + (t223*t599 + t225*t602)) + ((t227*t604 + t230*t606) + (t232*t608 + t246*t639))) + (((t250*t641 + t237*t629) + (t239*t631 + t242*t635)) + t244*t637));
    const double t647 = t646*t548;
    const double t648 = t566*p[29];
    const double t649 = t566*p[32];
    const double t650 = t585*p[44];
    const double t651 = t585*p[41];
    const double t652 = t373*t574;
    const double t653 = t363*t569;
    const double t654 = t368*p[16];
    const double t655 = t375*t576;
    const double t656 = ((((p[5] + p[61]) + (t432*p[14] + t642*p[13])) + ((t424*t626 + t197*t553) + (t196*t554 + t153*t556))) + (((t286*t557 + t592*p[25]) + (t358*t648 + t358*t649)) + ((t381*t650 + t381*t651) + (t558*t387 + t652*p[20])))) + ((((t652*p[17] + t653*p[42]) + (t653*p[40] + t559*t70)) + ((t560*p[72] + t561*p[52]) + (t578*t654 + t655*p[30]))) + (((t655*p[28] + t562*p[85]) + (t593*p[25] + t472*p[38])) + (t610*p[37] + t368*t578*p[18]))) - ((((t433*t645 + t597*t439) + (t443*t599 + t449*t602)) + ((t458*t604 + t595*t452) + (t463*t606 + t470*t608))) + (((t473*t612 + t543*t639) + (t545*t641 + t547*t647)) + ((t521*t629 + t526*t631) + (t534*t635 + t541*t637))));
    const double t657 = 1.0/t550;
    const double t658 = t656*t657;
    const double t659 = ((((p[7] + p[63]) + (t249*t553 + t256*t554)) + ((t191*t556 + t285*t557) + (t558*t386 + t559*t202))) + (((t560*p[73] + t561*p[53]) + (t562*p[86] + t567*p[32])) + ((t567*p[29] + t570*p[42]) + (t570*p[40] + t575*p[20])))) + ((((t575*p[17] + t577*p[30]) + (t577*p[28] + t579*p[18])) + ((t579*p[16] + t580*p[43]) + (t580*p[41] + t581*p[19]))) + (((t581*p[17] + t582*p[31]) + (t582*p[29] + t586*p[44])) + ((t586*p[41] + p[59]*(t587*t587)) + p[59]*(t591*t591)))) - (((((t594*t595 + t597*t596) + (t598*t599 + t601*t602)) + ((t603*t604 + t605*t606) + (t607*t608 + t611*t612))) + (((t638*t639 + t640*t641) + (t644*t645 + t646*t647)) + ((t656*t658 + t628*t629) + (t630*t631 + t634*t635)))) + t636*t637);
    const double t660 = (t248*t272 + t276*p[74]) + t552*p[71];
    const double t661 = (t248*t281 + t282*p[74]) + t551*p[71];
    const double t662 = (t229*t301 + t329*p[87]) + t555*p[84];
    const double t663 = (t397*t67 + t405*t385) + t408*p[54];
    const double t664 = t152*((t229*t321 + t351*p[84]) + t352*p[87]);
    const double t665 = (t263*t276 + t248*t282) + t429*p[74];
    const double t666 = (t229*t329 + t430*p[84]) + t431*p[87];
    const double t667 = (t408*t67 + t414*t385) + t426*p[54];
    const double t668 = (t405*t67 + t411*t385) + t414*p[54];
    const double t669 = p[38]*p[34] - p[37]*p[35];
    const double t670 = t360*p[36] - t362*t669;
    const double t671 = (t670*t670);
    const double t672 = p[26]*p[22] - p[25]*p[23];
    const double t673 = t354*p[24] - t356*t672;
    const double t674 = (t673*t673);
    const double t675 = (p[39]*p[39]);
    const double t676 = p[14]*p[10] - p[13]*p[11];
    const double t677 = t365*t676;
    const double t678 = t367*p[12];
    const double t679 = t677 + t678;
    const double t680 = (t679*t679);
    const double t681 = (p[27]*p[27]);
    const double t682 = (p[15]*p[15]);
    const double t683 = t354*t672;
    const double t684 = t356*p[24];
    const double t685 = t683 + t684;
    const double t686 = (t685*t685);
    const double t687 = t360*t669;
    const double t688 = t362*p[36];
    const double t689 = t687 + t688;
    const double t690 = (t689*t689);
    const double t691 = t365*p[12] - t367*t676;
    const double t692 = (t691*t691);
    const double t693 = (t589 + t590) + (p[46] + p[49]);
    const double t694 = -((t422 + t423) + (p[47] + p[50]));
    const double t695 = t436*t263 + t438*p[74];
    const double t696 = t695*t134;
    const double t697 = p[29]*p[27];
    const double t698 = p[31]*p[27];
    const double t699 = t697 + t698;
    const double t700 = t699*t451;
    const double t701 = t263*t441 + t442*p[74];
    const double t702 = t701*t138;
    const double t703 = t448*t248 + t600*p[71];
    const double t704 = t703*t142;
    const double t705 = t263*t456 + t248*t457;
    const double t706 = t705*t146;
    const double t707 = t461*p[84] + t462*p[87];
    const double t708 = t707*t117;
    const double t709 = t466*p[84] + t469*p[87] - t116*t708;
    const double t710 = t709*t161;
    const double t711 = t694*p[59];
    const double t712 = t248*t478 + t480*p[74];
    const double t713 = t483*p[74] + t615*p[71];
    const double t714 = t488*p[87] + t617*p[84];
    const double t715 = t229*t495 + t499*p[87];
    const double t716 = t492*t385 + t493*p[54];
    const double t717 = t501*t14 + t503*p[54];
    const double t718 = t505*t67 + t506*t385;
    const double t719 = t263*t511 + t248*t512;
    const double t720 = t229*t508 + t509*p[84];
    const double t721 = t693*p[59];
    const double t722 = t721*t202;
    const double t723 = t711*t70;
    const double t724 = (t25 + 2*(t722 + t723)) + (t518*p[54] + t520*p[51]);
    const double t725 = t724*t42;
    const double t726 = (t35 + t523*t385) + t525*p[54] - (2*(t722 + t723) + t41*t725);
    const double t727 = t726*t80;
    const double t728 = t721*p[53];
    const double t729 = t711*p[52];
    const double t730 = (t58 + 2*(t728 + t729)) + (t530*t67 + t533*t385) - (t76*t725 + t79*t727);
    const double t731 = t730*t97;
    const double t732 = (t87 + t537*t14) + t540*t385 - ((2*(t728 + t729) + t92*t725) + (t94*t727 + t96*t731));
    const double t733 = t732*t176;
    const double t734 = (((t711 + t197*t712) + (t196*t713 + t153*t714)) + ((t286*t715 + t716*t70) + (t717*t387 + t718*p[52]))) + (t719*p[72] + t720*p[85]) - ((((p[2] + t696*t133) + (t137*t702 + t141*t704)) + ((t145*t706 + t154*t708) + (t160*t710 + t166*t725))) + ((t169*t727 + t173*t731) + t175*t733));
    const double t735 = t734*t216;
    const double t736 = p[41]*p[39];
    const double t737 = t736 + p[43]*p[39];
    const double t738 = t737*t474;
    const double t739 = t121*t712;
    const double t740 = (((t721 + p[1]) + (t256*t713 + t191*t714)) + ((t285*t715 + t716*t202) + (t717*t386 + t718*p[53]))) + ((t719*p[73] + t720*p[86]) + t739*p[70]) - ((((t696*t182 + t184*t702) + (t187*t704 + t189*t706)) + ((t192*t708 + t194*t710) + (t215*t735 + t204*t725))) + ((t206*t727 + t210*t731) + t213*t733));
    const double t741 = t740*t251;
    const double t742 = (((t248*t713 + t229*t714) + (t284*t715 + t716*t67)) + ((t717*t385 + t718*p[54]) + (t719*p[74] + t720*p[87]))) + t739*p[71] - ((((t696*t221 + t223*t702) + (t225*t704 + t227*t706)) + ((t230*t708 + t232*t710) + (t246*t735 + t250*t741))) + ((t237*t725 + t239*t727) + (t242*t731 + t244*t733)));
    const double t743 = t742*t548;
    const double t744 = p[17]*p[15];
    const double t745 = t691*p[18];
    const double t746 = t691*p[16];
    const double t747 = t381*t689;
    const double t748 = t373*t679;
    const double t749 = t363*t670;
    const double t750 = t358*t685;
    const double t751 = t375*t673;
    const double t752 = t744 + p[19]*p[15];
    const double t753 = t752*t434;
    const double t754 = ((((p[6] + p[62]) + (t432*p[15] + t514*t693)) + ((t736*p[37] + t197*t660) + (t196*t661 + t153*t662))) + (((t744*p[13] + t368*t745) + (t368*t746 + t663*t70)) + ((t664*p[82] + t747*p[44]) + (t747*p[41] + t748*p[20])))) + ((((t748*p[17] + t749*p[42]) + (t749*p[40] + t665*p[72])) + ((t666*p[85] + t667*p[52]) + (t750*p[32] + t750*p[29]))) + (((t751*p[30] + t751*p[28]) + (t668*t387 + t697*p[25])) + (t698*p[25] + t472*p[39]))) - ((((t433*t753 + t696*t439) + (t443*t702 + t449*t704)) + ((t458*t706 + t700*t452) + (t463*t708 + t470*t710))) + (((t473*t738 + t543*t735) + (t545*t741 + t547*t743)) + ((t521*t725 + t526*t727) + (t534*t731 + t541*t733))));
    const double t755 = t754*t657;
    const double t756 = t574*t679;
    const double t757 = t569*t670;
    const double t758 = t576*t673;
    const double t759 = ((((p[8] + p[64]) + (t609*p[39] + t736*p[38])) + ((t613*t694 + t249*t660) + (t256*t661 + t643*p[15]))) + (((t191*t662 + t744*p[14]) + (t650*t689 + t578*t745)) + ((t578*t746 + t651*t689) + (t648*t685 + t649*t685)))) + ((((t663*t202 + t664*p[83]) + (t665*p[73] + t666*p[86])) + ((t667*p[53] + t668*t386) + (t756*p[20] + t756*p[17]))) + (((t757*p[42] + t757*p[40]) + (t758*p[30] + t758*p[28])) + (t697*p[26] + t698*p[26]))) - (((((t594*t700 + t696*t596) + (t598*t702 + t601*t704)) + ((t603*t706 + t605*t708) + (t607*t710 + t611*t738))) + (((t638*t735 + t640*t741) + (t644*t753 + t646*t743)) + ((t656*t755 + t628*t725) + (t630*t727 + t634*t731)))) + t636*t733);
    const double t760 = 1.0/t659;
    const double t761 = t759*t760;
    const double t762 = ((((p[9] + p[65]) + (t263*t660 + t248*t661)) + ((t229*t662 + t663*t67) + (t664*p[84] + t665*p[74]))) + (((t666*p[87] + t667*p[54]) + (t668*t385 + t671*p[42])) + ((t671*p[40] + t674*p[30]) + (t674*p[28] + t675*p[43])))) + ((((t675*p[41] + t680*p[20]) + (t680*p[17] + t681*p[31])) + ((t681*p[29] + t682*p[19]) + (t682*p[17] + t686*p[32]))) + (((t686*p[29] + t690*p[44]) + (t690*p[41] + t692*p[18])) + ((t692*p[16] + p[59]*(t693*t693)) + p[59]*(t694*t694)))) - (((((t696*t695 + t699*t700) + (t701*t702 + t703*t704)) + ((t705*t706 + t707*t708) + (t709*t710 + t734*t735))) + (((t737*t738 + t740*t741) + (t742*t743 + t754*t755)) + ((t759*t761 + t752*t753) + (t724*t725 + t726*t727)))) + (t730*t731 + t732*t733));
    const double t763 = 1.0/t762;
    const double t764 = p[40]*p[45];
    const double t765 = p[28]*p[33];
    const double t766 = x[21] - t118*x[20];
    const double t767 = x[13] - t43*x[12];
    const double t768 = x[14] - (t767*t81 + t77*x[12]);
    const double t769 = x[15] - ((t767*t95 + t768*t98) + t93*x[12]);
    const double t770 = x[3] - ((((t135*x[16] + t139*x[17]) + (t143*x[18] + t147*x[19])) + ((t155*x[20] + t162*t766) + (t767*t170 + t768*t174))) + (t769*t177 + t167*x[12]));
    const double t771 = x[4] - ((((t183*x[16] + t185*x[17]) + (t188*x[18] + t190*x[19])) + ((t193*x[20] + t195*t766) + (t217*t770 + t767*t207))) + ((t768*t211 + t769*t214) + t205*x[12]));
    const double t772 = x[5] - ((((t222*x[16] + t224*x[17]) + (t226*x[18] + t228*x[19])) + ((t231*x[20] + t233*t766) + (t247*t770 + t252*t771))) + ((t767*t240 + t768*t243) + (t769*t245 + t238*x[12])));
    const double t773 = x[0] - (((((t363*t764 + t375*t765) + (t654*p[21] + t440*x[16])) + ((t444*x[17] + t453*x[7]) + (t450*x[18] + t459*x[19]))) + (((t464*x[20] + t471*t766) + (t544*t770 + t546*t771)) + ((t549*t772 + t475*x[8]) + (t767*t527 + t768*t535)))) + ((t769*t542 + t522*x[12]) + t435*x[6]));
    const double t774 = x[1] - (((((t569*t764 + t576*t765) + (t597*x[16] + t599*x[17])) + ((t602*x[18] + t595*x[7]) + (t604*x[19] + t606*x[20]))) + (((t608*t766 + t639*t770) + (t641*t771 + t647*t772)) + ((t658*t773 + t612*x[8]) + (t767*t631 + t768*t635)))) + ((t769*t637 + t629*x[12]) + (t645*x[6] + t578*p[16]*p[21])));
    const double t775 = x[2] - (((((t670*t764 + t673*t765) + (t746*p[21] + t696*x[16])) + ((t702*x[17] + t704*x[18]) + (t706*x[19] + t700*x[7]))) + (((t708*x[20] + t710*t766) + (t735*t770 + t741*t771)) + ((t743*t772 + t755*t773) + (t761*t774 + t767*t727)))) + (((t768*t731 + t769*t733) + (t738*x[8] + t725*x[12])) + t753*x[6]));
    const double t776 = t763*t775;
    const double t777 = t760*t774 - t761*t776;
    const double t778 = t657*t773 - (t658*t777 + t755*t776);
    const double t779 = t548*t772 - ((t549*t778 + t647*t777) + t743*t776);
    const double t780 = t251*t771 - ((t252*t779 + t546*t778) + (t641*t777 + t741*t776));
    const double o0 = (u[0] + x[1]*t776) + x[4]*t779 - (x[2]*t777 + x[5]*t780);
    const double t781 = t216*t770 - (((t217*t780 + t247*t779) + (t544*t778 + t639*t777)) + t735*t776);
    const double o1 = (u[1] + x[2]*t778) + x[5]*t781 - (x[0]*t776 + x[3]*t779);
    const double o2 = (u[2] + x[0]*t777) + x[3]*t780 - (x[1]*t778 + x[4]*t781);
    const double o3 = u[3] + t776*x[4] - t777*x[5];
    const double o4 = u[4] + t778*x[5] - t776*x[3];
    const double o5 = u[5] + t777*x[3] - t778*x[4];
    const double t782 = (t368*t778 + t578*t777) + t691*t776;
    const double t783 = t782*((t373*t778 + t574*t777) + t679*t776);
    const double t784 = -((t373*t778 + t574*t777) + t679*t776);
    const double o6 = ((u[6] + t783*p[20]) + (t783*p[17] + t782*t784*p[18])) + t784*p[16]*(t782 + p[21]);
    const double t785 = (t375*t778 + t576*t777) + t673*t776;
    const double t786 = t785*((t358*t778 + t566*t777) + t685*t776);
    const double t787 = -((t358*t778 + t566*t777) + t685*t776);
    const double o7 = ((u[7] + t786*p[32]) + (t786*p[29] + t785*t787*p[30])) + t787*p[28]*(t785 + p[33]);
    const double t788 = (t363*t778 + t569*t777) + t670*t776;
    const double t789 = t788*((t381*t778 + t585*t777) + t689*t776);
    const double t790 = -((t381*t778 + t585*t777) + t689*t776);
    const double o8 = ((u[8] + t789*p[44]) + (t789*p[41] + t788*t790*p[42])) + t790*p[40]*(t788 + p[45]);
    const double t791 = t434*x[6] - ((t435*t778 + t645*t777) + t753*t776);
    const double o9 = t791;
    const double t792 = t451*x[7] - ((t453*t778 + t595*t777) + t700*t776);
    const double o10 = t792;
    const double t793 = t474*x[8] - ((t475*t778 + t612*t777) + t738*t776);
    const double o11 = t793;
    const double t794 = (t385*t776 + t386*t777) + t387*t778;
    const double t795 = (t67*t776 + t70*t778) + t202*t777;
    const double t796 = t769*t176 - (((t177*t781 + t214*t780) + (t245*t779 + t542*t778)) + (t637*t777 + t733*t776));
    const double t797 = t768*t97 - (((t98*t796 + t174*t781) + (t211*t780 + t243*t779)) + ((t535*t778 + t635*t777) + t731*t776));
    const double t798 = 2.0*t3;
    const double t799 = t425 + t798*x[22];
    const double t800 = (p[52]*t781 + p[53]*t780) + p[54]*t779;
    const double t801 = (p[52]*t778 + p[53]*t777) + p[54]*t776;
    const double t802 = (t385*t779 + t386*t780) + t387*t781;
    const double t803 = t3*t802;
    const double t804 = 0.78299175603962579*t803;
    const double t805 = t530*t794;
    const double t806 = t3*t794;
    const double t807 = t806*t800 - t801*t803;
    const double t808 = 0.5*t806;
    const double t809 = t767*t80 - (((t81*t797 + t95*t796) + (t170*t781 + t207*t780)) + ((t240*t779 + t527*t778) + (t631*t777 + t727*t776)));
    const double t810 = t42*x[12] - ((((t43*t809 + t77*t797) + (t93*t796 + t167*t781)) + ((t205*t780 + t238*t779) + (t522*t778 + t629*t777))) + t725*t776);
    const double t811 = t810 - t809;
    const double t812 = 2*(t797 - t796);
    const double t813 = t163*((t780 + t421*t811) + (t693*t776 + t812*p[53]) - t587*t778);
    const double t814 = t70*t776;
    const double t815 = t67*t778;
    const double t816 = t163*((t781 + t587*t777) + (t588*t811 + t812*p[52]) - t424*t776);
    const double t817 = t67*t777;
    const double t818 = t202*t776;
    const double t819 = t163*((t779 + t424*t778) + (t811*t416 + t812*p[54]) - t693*t777);
    const double t820 = t202*t778;
    const double t821 = t70*t777;
    const double t822 = 1.0/t383;
    const double t823 = 12.362363368326191*t822;
    const double o12 = (((1.0/2.0)*((t794*((t530*t795 + t4*t797) + (t794*t799 + t800*t209)) + t801*(t801*t799 + t795*t519 - t804)) + t795*(t805 + t801*t519)) + 0.39149587801981289*t807) + (t808*t797 + t813*(t814 - t815))) + (t816*(t817 - t818) + t819*(t820 - t821)) - t823*p[57]*x[22];
    const double t824 = 2.0*t406 + 0.86787179022143857*t407;
    const double t825 = t212*t802;
    const double t826 = t536*t794;
    const double t827 = 485.51881851337106*t822;
    const double o13 = (((1.0/2.0)*((t794*((t212*t800 + t536*t795) + (t4*t796 + t794*t824)) + t801*(t523*t795 + t801*t824 - t825)) + t795*(t826 + t523*t801)) + 0.21696794755535964*t807) + (t808*t796 + t813*(t815 - t814))) + (t816*(t818 - t817) + t819*(t821 - t820)) - t827*p[57]*x[23];
    const double t828 = (t67*t779 + t70*t781) + t202*t780;
    const double t829 = t3*t828;
    const double t830 = 2.0*t395 + 1.5659835120792516*t393;
    const double t831 = -(t531 + t532);
    const double t832 = t803*t795 - t794*t829;
    const double t833 = p[52]*t776;
    const double t834 = p[54]*t778;
    const double t835 = p[54]*t777;
    const double t836 = p[53]*t776;
    const double t837 = p[53]*t778;
    const double t838 = p[52]*t777;
    const double o14 = (((1.0/2.0)*((t794*(t530*t801 + t794*t830 - (0.78299175603962579*t829 + t4*t810)) + t801*(t805 + t795*t831)) + t795*((t804 + t801*t831) + t795*t830)) + 0.39149587801981289*t832) + (t813*(t833 - t834) + t816*(t835 - t836))) + t819*(t837 - t838) - (t808*t810 + t823*p[58]*x[24]);
    const double t839 = 0.86787179022143857*t393 + t798*x[25];
    const double t840 = -(t538 + t539);
    const double o15 = (((1.0/2.0)*((t794*(t536*t801 + t794*t839 - (t212*t828 + t4*t809)) + t801*(t826 + t795*t840)) + t795*((t825 + t801*t840) + t795*t839)) + 0.21696794755535964*t832) + (t813*(t834 - t833) + t816*(t836 - t835))) + t819*(t838 - t837) - (t808*t809 + t827*p[58]*x[25]);
    const double t841 = (t197*t778 + t263*t776) + t249*t777;
    const double t842 = t142*x[18] - (((t143*t781 + t188*t780) + (t226*t779 + t450*t778)) + (t602*t777 + t704*t776));
    const double t843 = (p[72]*t781 + p[73]*t780) + p[74]*t779;
    const double t844 = (t196*t778 + t248*t776) + t256*t777;
    const double t845 = 2.0*t100;
    const double t846 = t427 + t845*x[26];
    const double t847 = (p[72]*t778 + p[73]*t777) + p[74]*t776;
    const double t848 = t100*((t197*t781 + t263*t779) + t249*t780);
    const double t849 = 0.78299175603962579*t848;
    const double t850 = t448*t841;
    const double t851 = t100*t841;
    const double t852 = t851*t843 - t847*t848;
    const double t853 = 0.5*t851;
    const double t854 = 1.0/t277;
    const double t855 = 12.362363368326191*t854;
    const double o16 = ((1.0/2.0)*((t841*((t101*t842 + t140*t843) + (t448*t844 + t841*t846)) + t847*(t436*t844 + t847*t846 - t849)) + t844*(t850 + t436*t847)) + 0.39149587801981289*t852) + t853*t842 - t855*p[77]*x[26];
    const double t856 = t146*x[19] - (((t147*t781 + t190*t780) + (t228*t779 + t459*t778)) + (t604*t777 + t706*t776));
    const double t857 = t428 + t845*x[27];
    const double t858 = 0.43393589511071928*t848;
    const double t859 = t457*t841;
    const double t860 = 485.51881851337106*t854;
    const double o17 = ((1.0/2.0)*((t841*((t101*t856 + t144*t843) + (t457*t844 + t841*t857)) + t847*(t441*t844 + t847*t857 - t858)) + t844*(t859 + t441*t847)) + 0.21696794755535964*t852) + t853*t856 - t860*p[77]*x[27];
    const double t861 = (t196*t781 + t248*t779) + t256*t780;
    const double t862 = t100*t861;
    const double t863 = 1.5659835120792516*t259 + t845*x[28];
    const double t864 = t134*x[16] - (((t135*t781 + t183*t780) + (t222*t779 + t440*t778)) + (t597*t777 + t696*t776));
    const double t865 = -(t445 + t446);
    const double t866 = t848*t844 - t841*t862;
    const double o18 = (1.0/2.0)*((t841*(t448*t847 + t841*t863 - (0.78299175603962579*t862 + t101*t864)) + t847*(t850 + t844*t865)) + t844*((t849 + t847*t865) + t844*t863)) + 0.39149587801981289*t866 - (t853*t864 + t855*p[78]*x[28]);
    const double t867 = t280 + t845*x[29];
    const double t868 = t138*x[17] - (((t139*t781 + t185*t780) + (t224*t779 + t444*t778)) + (t599*t777 + t702*t776));
    const double t869 = -(t454 + t455);
    const double o19 = (1.0/2.0)*((t841*(t457*t847 + t841*t867 - (t101*t868 + t144*t861)) + t847*(t859 + t844*t869)) + t844*((t858 + t847*t869) + t844*t867)) + 0.21696794755535964*t866 - (t853*t868 + t860*p[78]*x[29]);
    const double t870 = (p[85]*t778 + p[86]*t777) + p[87]*t776;
    const double t871 = (t284*t779 + t285*t780) + t286*t781;
    const double t872 = t871*(-((t148 + t149) + t150));
    const double t873 = (t153*t778 + t191*t777) + t229*t776;
    const double t874 = t106*x[31];
    const double t875 = ((t334 + t340) + (0.036403838490115595*t345 + 1.4475201096559354*t343)) + ((0.12941940919342224*t335 + 0.87141869237156266*t341) + (t337*x[31] + 0.51607605185394911*t110*x[30])) - 0.73864681045146696*t874;
    const double t876 = (t284*t776 + t285*t777) + t286*t778;
    const double t877 = (p[85]*t781 + p[86]*t780) + p[87]*t779;
    const double t878 = t151*t877;
    const double t879 = -(((t307 + t308) + (t309 + t310)) + (t311 + t312));
    const double t880 = (1.0/2.0)/t283;
    const double o20 = (1.0/2.0)*(((t870*t872 + t870*((t872 + t460*t873) + t870*t875)) + (t876*t878 + t876*((t878 + t876*t875) + t879*t873))) + t873*(t460*t870 + t876*t879)) - t880*((p[90]*(39.01010470747714*x[31] + 21.879082778365532*x[30]) + p[92]*(2.7791254094511872*x[30] - 37.119648223413449*x[31])) + p[94]*(0.066518548835661634*x[30] - 1.8904564840636924*x[31]));
    const double t881 = t871*(t158 - (t156 + t157));
    const double t882 = ((t333 + t336) + (t338 + 0.5671155340171099*t874)) + ((t339*x[30] + 0.47828763510652006*t108*x[31]) + 0.95459683087637004*t110*x[31]) - (t342 + t344);
    const double t883 = t159*t877;
    const double t884 = t303 + t468 - ((t467 + t313) + (t314 + t315));
    const double o21 = (1.0/2.0)*(((t870*t881 + t870*((t881 + t465*t873) + t870*t882)) + (t876*t883 + t876*((t883 + t876*t882) + t873*t884))) + t873*(t465*t870 + t876*t884)) - t880*((p[90]*(370.41611280093639*x[31] + 39.01010470747714*x[30]) + p[92]*(546.62608279800145*x[31] - 37.119648223413449*x[30])) + p[94]*(53.995441427804288*x[31] - 1.8904564840636924*x[30]));
    const double o22 = t810;
    const double o23 = t809;
    const double o24 = t797;
    const double o25 = t796;
    const double o26 = t864;
    const double o27 = t868;
    const double o28 = t842;
    const double o29 = t856;
    const double t885 = t161*t766 - (((t162*t781 + t195*t780) + (t233*t779 + t471*t778)) + (t608*t777 + t710*t776));
    const double t886 = t117*x[20] - (((t118*t885 + t155*t781) + (t193*t780 + t231*t779)) + ((t464*t778 + t606*t777) + t708*t776));
    const double o30 = t886;
    const double o31 = t885;
    const double o32 = (1.0/2.0)*(-((t778*x[33] + t777*x[34]) + t776*x[35]));
    const double o33 = (1.0/2.0)*(t778*x[32] + t776*x[34] - t777*x[35]);
    const double o34 = (1.0/2.0)*(t778*x[35] + t777*x[32] - t776*x[33]);
    const double o35 = (1.0/2.0)*(t777*x[33] + t776*x[32] - t778*x[34]);
    if (!((t0 > 0.0) & (t0 < HUGE_VAL) & (t1 > 0.0) & (t1 < HUGE_VAL) & (t2 > 0.0) & (t2 < HUGE_VAL) & (t34 > 0.0) & (t34 < HUGE_VAL) & (t44 > 0.0) & (t44 < HUGE_VAL) & (t82 > 0.0) & (t82 < HUGE_VAL) & (t99 > 0.0) & (t99 < HUGE_VAL) & (t102 > 0.0) & (t102 < HUGE_VAL) & (t103 > 0.0) & (t103 < HUGE_VAL) & (t104 > 0.0) & (t104 < HUGE_VAL) & (t105 > 0.0) & (t105 < HUGE_VAL) & (t112 > 0.0) & (t112 < HUGE_VAL) & (t119 > 0.0) & (t119 < HUGE_VAL) & (t178 > 0.0) & (t178 < HUGE_VAL) & (t218 > 0.0) & (t218 < HUGE_VAL) & (t253 > 0.0) & (t253 < HUGE_VAL) & (t550 > 0.0) & (t550 < HUGE_VAL) & (t659 > 0.0) & (t659 < HUGE_VAL) & (t762 > 0.0) & (t762 < HUGE_VAL))) return 2;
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
    xdot[28] = o28;
    xdot[29] = o29;
    xdot[30] = o30;
    xdot[31] = o31;
    xdot[32] = o32;
    xdot[33] = o33;
    xdot[34] = o34;
    xdot[35] = o35;
    return 0;
}

/* Phi's stored entries (packed, elimination order) from (x, p), for boomsat_phi */
static void boomsat_phi_blocks_(const double *restrict x, const double *restrict p, double *restrict L)
{
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[9], x[10], x[11], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double a0 = p[17]*p[13];
    const double a1 = p[19]*p[13];
    const double a2 = p[17]*p[14];
    const double a3 = p[19]*p[15];
    const double a4 = p[31]*p[25];
    const double a5 = p[29]*p[26];
    const double a6 = p[31]*p[26];
    const double a7 = p[29]*p[27];
    const double a8 = p[41]*p[38];
    const double a9 = p[43]*p[38];
    const double a10 = p[41]*p[39];
    const double a11 = p[43]*p[39];
    const double a12 = 1.0/p[56];
    const double a13 = 2.7530109693450697*a12;
    const double a14 = a13*p[54];
    const double a15 = a13*p[53];
    const double a16 = a13*p[52];
    const double a17 = (a14*p[64] + a15*p[63]) + a16*p[61];
    const double a18 = (a14*p[62] + a15*p[61]) + a16*p[60];
    const double a19 = (a14*p[65] + a15*p[64]) + a16*p[62];
    const double a20 = 1.0*p[55];
    const double a21 = a20*p[56];
    const double a22 = p[54]*p[49] - p[52]*p[51];
    const double a23 = (a22*a22);
    const double a24 = (p[56]*p[56]);
    const double a25 = 1.0/a24;
    const double a26 = 4*p[59];
    const double a27 = a25*a26;
    const double a28 = a23*a27;
    const double a29 = p[53]*p[51] - p[54]*p[50];
    const double a30 = (a29*a29);
    const double a31 = a27*a30;
    const double a32 = p[52]*p[50] - p[53]*p[49];
    const double a33 = (a32*a32);
    const double a34 = a27*a33;
    const double a35 = (a21 + a28) + (a31 + a34);
    const double a36 = 9.5615568204232684*a12;
    const double a37 = a36*p[54];
    const double a38 = a36*p[53];
    const double a39 = a36*p[52];
    const double a40 = -((a37*p[65] + a38*p[64]) + a39*p[62]);
    const double a41 = -((a37*p[64] + a38*p[63]) + a39*p[61]);
    const double a42 = -((a37*p[62] + a38*p[61]) + a39*p[60]);
    const double a43 = 2.7530109693450697*a25;
    const double a44 = a32*a43;
    const double a45 = a22*a43;
    const double a46 = a29*a43;
    const double a47 = -((a44*p[65] + a45*p[64]) + a46*p[62]);
    const double a48 = -((a44*p[64] + a45*p[63]) + a46*p[61]);
    const double a49 = -((a44*p[62] + a45*p[61]) + a46*p[60]);
    const double a50 = a12*a22;
    const double a51 = a26*a50*p[53];
    const double a52 = a12*a29;
    const double a53 = a26*a52*p[52];
    const double a54 = a12*a32;
    const double a55 = a26*a54*p[54];
    const double a56 = (a51 + a53) + a55;
    const double a57 = 9.5615568204232684*a25;
    const double a58 = a32*a57;
    const double a59 = a22*a57;
    const double a60 = a29*a57;
    const double a61 = (a58*p[65] + a59*p[64]) + a60*p[62];
    const double a62 = (a58*p[64] + a59*p[63]) + a60*p[61];
    const double a63 = (a58*p[62] + a59*p[61]) + a60*p[60];
    const double a64 = -((a51 + a53) + a55);
    const double a65 = 2*p[59];
    const double a66 = a52*a65;
    const double a67 = 0.78299175603962579*p[55];
    const double a68 = a50*a65;
    const double a69 = a54*a65;
    const double a70 = a32*p[55];
    const double a71 = 2*(x[22] - x[23]);
    const double a72 = a54*a71;
    const double a73 = 2*(x[24] - x[25]);
    const double a74 = a73*p[54];
    const double a75 = -((a72 + a74) + (p[48] + p[51]));
    const double a76 = a75*p[59];
    const double a77 = 2*a50;
    const double a78 = a76*a77;
    const double a79 = a50*a71;
    const double a80 = a73*p[53];
    const double a81 = (a79 + a80) + (p[47] + p[50]);
    const double a82 = a81*p[59];
    const double a83 = 2*a54;
    const double a84 = a82*a83;
    const double a85 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double a86 = a67*p[56];
    const double a87 = a21*x[24];
    const double a88 = -(a87 + a85*a86);
    const double a89 = a12*p[49];
    const double a90 = a12*p[51];
    const double a91 = a12*p[50];
    const double a92 = (a89*p[46] + a90*p[48]) + a91*p[47];
    const double a93 = a86*a92;
    const double a94 = a24*p[55];
    const double a95 = 0.56882574370991079*a94;
    const double a96 = a93 + a95;
    const double a97 = a52*a71;
    const double a98 = a73*p[52];
    const double a99 = -((a97 + a98) + (p[46] + p[49]));
    const double a100 = a99*p[59];
    const double a101 = a100*a83;
    const double a102 = (a72 + a74) + (p[48] + p[51]);
    const double a103 = a102*p[59];
    const double a104 = 2*a52;
    const double a105 = a103*a104;
    const double a106 = (a97 + a98) + (p[46] + p[49]);
    const double a107 = a106*p[59];
    const double a108 = a107*a77;
    const double a109 = -((a79 + a80) + (p[47] + p[50]));
    const double a110 = a109*p[59];
    const double a111 = a104*a110;
    const double a112 = 0.43393589511071928*p[55];
    const double a113 = a112*p[56];
    const double a114 = a21*x[25];
    const double a115 = -(a114 + a113*a85);
    const double a116 = a113*a92;
    const double a117 = 0.090766786886386966*a94;
    const double a118 = a116 + a117;
    const double a119 = (p[54]*p[54]);
    const double a120 = a119*a26;
    const double a121 = (p[53]*p[53]);
    const double a122 = a121*a26;
    const double a123 = (p[52]*p[52]);
    const double a124 = a123*a26;
    const double a125 = (a120 + a122) + (a124 + a21);
    const double a126 = a65*p[52];
    const double a127 = a65*p[53];
    const double a128 = a65*p[54];
    const double a129 = 2*p[54];
    const double a130 = a129*a82;
    const double a131 = 2*p[53];
    const double a132 = a131*a76;
    const double a133 = -(a93 + a95);
    const double a134 = (a50*p[47] + a52*p[46]) + a54*p[48];
    const double a135 = a134*a86 + a21*x[22];
    const double a136 = a100*a129;
    const double a137 = 2*p[52];
    const double a138 = a103*a137;
    const double a139 = a107*a131;
    const double a140 = a110*a137;
    const double a141 = -(a116 + a117);
    const double a142 = a113*a134 + a21*x[23];
    const double a143 = 1.0*p[75];
    const double a144 = a143*p[76];
    const double a145 = p[73]*p[71] - p[74]*p[70];
    const double a146 = 0.78299175603962579*p[75];
    const double a147 = p[74]*p[69] - p[72]*p[71];
    const double a148 = a147*p[75];
    const double a149 = p[72]*p[70] - p[73]*p[69];
    const double a150 = (p[66]*p[72] + p[67]*p[73]) + p[68]*p[74];
    const double a151 = a146*p[76];
    const double a152 = a144*x[28];
    const double a153 = -(a152 + a150*a151);
    const double a154 = 1.0/p[76];
    const double a155 = a154*p[69];
    const double a156 = a154*p[71];
    const double a157 = a154*p[70];
    const double a158 = (a155*p[66] + a156*p[68]) + a157*p[67];
    const double a159 = a151*a158;
    const double a160 = (p[76]*p[76]);
    const double a161 = a160*p[75];
    const double a162 = 0.56882574370991079*a161;
    const double a163 = a159 + a162;
    const double a164 = 0.43393589511071928*p[75];
    const double a165 = a164*p[76];
    const double a166 = -(a144*x[29] + a150*a165);
    const double a167 = a158*a165;
    const double a168 = 0.090766786886386966*a161;
    const double a169 = a167 + a168;
    const double a170 = -(a159 + a162);
    const double a171 = a145*a154;
    const double a172 = a149*a154;
    const double a173 = a147*a154;
    const double a174 = (a171*p[66] + a172*p[68]) + a173*p[67];
    const double a175 = a144*x[26] + a151*a174;
    const double a176 = -(a167 + a168);
    const double a177 = a144*x[27];
    const double a178 = a177 + a165*a174;
    const double a179 = p[88]*p[93];
    const double a180 = 0.72376005482796768*a179;
    const double a181 = p[88]*p[89];
    const double a182 = 0.018201919245057797*a181;
    const double a183 = p[88]*p[91];
    const double a184 = 0.25803802592697456*a183;
    const double a185 = 0.43570934618578133*a179;
    const double a186 = 0.28257270525713329*a183;
    const double a187 = 0.064709704596711118*a181;
    const double a188 = (a185 + a186) + a187;
    const double a189 = 1.0/p[88];
    const double a190 = p[86]*p[84] - p[87]*p[83];
    const double a191 = a189*a190;
    const double a192 = p[87]*p[82] - p[85]*p[84];
    const double a193 = a189*a192;
    const double a194 = p[85]*p[83] - p[86]*p[82];
    const double a195 = a189*a194;
    const double a196 = (p[79]*p[85] + p[80]*p[86]) + p[81]*p[87];
    const double a197 = a185*a196;
    const double a198 = -((a197 + a186*a196) + a187*a196);
    const double a199 = a189*p[82];
    const double a200 = a189*p[84];
    const double a201 = a189*p[83];
    const double a202 = (a199*p[79] + a200*p[81]) + a201*p[80];
    const double a203 = a186*a202;
    const double a204 = a185*a202;
    const double a205 = (p[88]*p[88]);
    const double a206 = a205*p[89];
    const double a207 = 0.019207717649999852*a206;
    const double a208 = a205*p[93];
    const double a209 = 0.38194212517728393*a208;
    const double a210 = a205*p[91];
    const double a211 = 0.16767590088262693*a210;
    const double a212 = ((a203 + a204) + (a207 + a209)) + (a211 + a187*a202);
    const double a213 = 0.47729841543818502*a183;
    const double a214 = 0.28355776700855495*a179;
    const double a215 = 0.23914381755326003*a181;
    const double a216 = 0.20196791196859923*a179;
    const double a217 = 0.38526225334058589*a183;
    const double a218 = 0.25064155373873259*a181;
    const double a219 = a217 + a218 - a216;
    const double a220 = a196*a218;
    const double a221 = a196*a216 - (a220 + a196*a217);
    const double a222 = a202*a216;
    const double a223 = a202*a218;
    const double a224 = 0.18939852668446247*a208;
    const double a225 = 0.070953887219302389*a206;
    const double a226 = 0.20921142635154705*a210;
    const double a227 = (a223 + a225) + (a226 + a202*a217) - (a222 + a224);
    const double a228 = a12*a20;
    const double a229 = a143*a154;
    const double a230 = 0.26666666666666661*a179;
    const double a231 = 0.33333333333333343*a183;
    const double a232 = 0.39999999999999997*a181;
    const double a233 = (a230 + a231) + a232;
    const double a234 = a233/a205;
    const double a235 = p[0] + p[59];
    const double a236 = a20*p[49];
    const double a237 = a144*p[73];
    const double a238 = a21*p[52];
    const double a239 = a192*a234;
    const double a240 = a234*p[83];
    const double a241 = a143*p[70];
    const double a242 = a233*p[85];
    const double a243 = a143*a149;
    const double a244 = 1.0*a70;
    const double a245 = a165*x[29];
    const double a246 = a151*x[28];
    const double a247 = a144*a150;
    const double a248 = -((a245 + a246) + a247);
    const double a249 = a144*a158;
    const double a250 = 0.5*a161;
    const double a251 = a249 + a250;
    const double a252 = a155*a248 + a251*p[72];
    const double a253 = a154*a252;
    const double a254 = a86*x[24];
    const double a255 = a113*x[25];
    const double a256 = a21*a85;
    const double a257 = (a254 + a255) + a256;
    const double a258 = a113*x[23];
    const double a259 = a86*x[22];
    const double a260 = a134*a21;
    const double a261 = -((a258 + a259) + a260);
    const double a262 = a257*a52 + a261*p[52];
    const double a263 = a196*a230;
    const double a264 = a196*a231;
    const double a265 = a196*a232;
    const double a266 = -((a263 + a264) + a265);
    const double a267 = a202*a231;
    const double a268 = a202*a230;
    const double a269 = a202*a232;
    const double a270 = 0.23111111111111107*a208;
    const double a271 = 0.18888888888888894*a210;
    const double a272 = 0.079999999999999988*a206;
    const double a273 = ((a267 + a268) + (a269 + a270)) + (a271 + a272);
    const double a274 = a199*a266 + a273*p[85];
    const double a275 = -(((a267 + a268) + (a269 + a270)) + (a271 + a272));
    const double a276 = a216*x[31];
    const double a277 = a217*x[31];
    const double a278 = a186*x[30];
    const double a279 = (a191*p[79] + a193*p[80]) + a195*p[81];
    const double a280 = a231*a279;
    const double a281 = a187*x[30];
    const double a282 = a185*x[30];
    const double a283 = a230*a279;
    const double a284 = a218*x[31];
    const double a285 = a232*a279;
    const double a286 = ((a277 + a278) + (a280 + a281)) + ((a282 + a283) + (a284 + a285)) - a276;
    const double a287 = a191*a275 + a199*a286;
    const double a288 = -((a254 + a255) + a256);
    const double a289 = a21*a92;
    const double a290 = 0.5*a94;
    const double a291 = a289 + a290;
    const double a292 = a288*a89 + a291*p[52];
    const double a293 = (a263 + a264) + a265;
    const double a294 = a276 - (((a277 + a278) + (a280 + a281)) + ((a282 + a283) + (a284 + a285)));
    const double a295 = a191*a293 + a294*p[85];
    const double a296 = (a245 + a246) + a247;
    const double a297 = a165*x[27];
    const double a298 = a151*x[26];
    const double a299 = a144*a174;
    const double a300 = -((a297 + a298) + a299);
    const double a301 = a171*a296 + a300*p[72];
    const double a302 = -(a249 + a250);
    const double a303 = (a297 + a298) + a299;
    const double a304 = a155*a303 + a171*a302;
    const double a305 = -(a289 + a290);
    const double a306 = (a258 + a259) + a260;
    const double a307 = a305*a52 + a306*a89;
    const double a308 = a201*a266 + a273*p[86];
    const double a309 = a288*a91 + a291*p[53];
    const double a310 = a157*a248 + a251*p[73];
    const double a311 = a193*a293 + a294*p[86];
    const double a312 = a173*a296 + a300*p[73];
    const double a313 = a257*a50 + a261*p[53];
    const double a314 = a157*a303 + a173*a302;
    const double a315 = a305*a50 + a306*a91;
    const double a316 = a193*a275 + a201*a286;
    const double a317 = a156*a248 + a251*p[74];
    const double a318 = a288*a90 + a291*p[54];
    const double a319 = a172*a296 + a300*p[74];
    const double a320 = a257*a54 + a261*p[54];
    const double a321 = a195*a275 + a200*a286;
    const double a322 = a156*a303 + a172*a302;
    const double a323 = a200*a266 + a273*p[87];
    const double a324 = a195*a293 + a294*p[87];
    const double a325 = a305*a54 + a306*a90;
    const double a326 = p[15]*p[11] - p[14]*p[12];
    const double a327 = boomsat_sn0;
    const double a328 = boomsat_cs0;
    const double a329 = a328*p[10] - a326*a327;
    const double a330 = (a329*a329);
    const double a331 = p[27]*p[23] - p[26]*p[24];
    const double a332 = boomsat_sn1;
    const double a333 = boomsat_cs1;
    const double a334 = a333*p[22] - a331*a332;
    const double a335 = (a334*a334);
    const double a336 = (p[37]*p[37]);
    const double a337 = (p[25]*p[25]);
    const double a338 = (p[13]*p[13]);
    const double a339 = -(((a158*a298 + a158*a299) + (a162*x[26] + a167*x[27])) + (a168*x[27] + a174*a250));
    const double a340 = p[76]*p[75];
    const double a341 = 0.86787179022143857*a340;
    const double a342 = 1.5659835120792516*a340;
    const double a343 = ((a144*(a150*a150) + a144*(x[28]*x[28])) + (a144*(x[29]*x[29]) + a150*a341*x[29])) + a150*a342*x[28];
    const double a344 = ((a144*(a174*a174) + a144*(x[26]*x[26])) + (a144*(x[27]*x[27]) + a174*a341*x[27])) + a174*a342*x[26];
    const double a345 = a343 + a344;
    const double a346 = -(((a150*a250 + a158*a245) + (a158*a246 + a158*a247)) + (a162*x[28] + a168*x[29]));
    const double a347 = a196*a276 - (((a196*a277 + a196*a278) + (a196*a280 + a196*a281)) + ((a197*x[30] + a220*x[31]) + (a263*a279 + a265*a279)));
    const double a348 = a189*a347;
    const double a349 = -(((a196*a269 + a196*a270) + (a196*a271 + a196*a272)) + (a202*a263 + a202*a264));
    const double a350 = (a202*a202);
    const double a351 = (p[88]*p[88]*p[88]);
    const double a352 = (((a230*a350 + a231*a350) + (a232*a350 + 0.021333333333333329*a351*p[89])) + ((0.15999999999999998*a202*a206 + 0.37777777777777788*a202*a210) + (0.20187654320987652*a351*p[93] + 0.11012345679012349*a351*p[91]))) + 0.46222222222222215*a202*a208;
    const double a353 = a179*x[31];
    const double a354 = a279*x[30];
    const double a355 = a181*x[31];
    const double a356 = a183*x[31];
    const double a357 = (a279*a279);
    const double a358 = (x[31]*x[31]);
    const double a359 = (x[30]*x[30]);
    const double a360 = (((a180*a359 + a182*a359) + (a184*a359 + a213*a358)) + ((a214*a358 + a215*a358) + (a230*a357 + a231*a357))) + (((a232*a357 + 0.13065529613994337*a355*x[30]) + (0.56514541051426659*a183*a354 + 0.60799151431152354*a356*x[30])) + ((0.50128310747746518*a279*a355 + 0.12941940919342224*a181*a354) + (0.77052450668117178*a279*a356 + 0.87141869237156266*a179*a354))) - (0.73864681045146696*a353*x[30] + 0.40393582393719846*a279*a353);
    const double a361 = a352 + a360;
    const double a362 = p[39]*p[35] - p[38]*p[36];
    const double a363 = boomsat_sn2;
    const double a364 = boomsat_cs2;
    const double a365 = a364*p[34] - a362*a363;
    const double a366 = (a365*a365);
    const double a367 = a331*a333 + a332*p[22];
    const double a368 = (a367*a367);
    const double a369 = a326*a328 + a327*p[10];
    const double a370 = (a369*a369);
    const double a371 = (a196*a196);
    const double a372 = (a230*a371 + a231*a371) + a232*a371;
    const double a373 = a352 + a372;
    const double a374 = a222*x[31] + a224*x[31] - ((((a202*a277 + a202*a280) + (a202*a281 + a202*a283)) + ((a203*x[30] + a204*x[30]) + (a207*x[30] + a209*x[30]))) + (((a211*x[30] + a223*x[31]) + (a225*x[31] + a226*x[31])) + ((a269*a279 + a270*a279) + (a271*a279 + a272*a279))));
    const double a375 = a362*a364 + a363*p[34];
    const double a376 = (a375*a375);
    const double a377 = (a144*(a158*a158) + 0.33333333333333331*p[75]*(p[76]*p[76]*p[76])) + a143*a158*a160;
    const double a378 = a343 + a377;
    const double a379 = -(((a150*a297 + a150*a298) + (a152*x[26] + a174*a245)) + ((a174*a246 + a174*a247) + a177*x[29]));
    const double a380 = -(((a114*x[23] + a134*a254) + (a134*a255 + a134*a256)) + ((a258*a85 + a259*a85) + a87*x[22]));
    const double a381 = -(((a116*x[25] + a117*x[25]) + (a289*a85 + a290*a85)) + (a93*x[24] + a95*x[24]));
    const double a382 = (a21*(a92*a92) + 0.33333333333333331*p[55]*(p[56]*p[56]*p[56])) + a20*a24*a92;
    const double a383 = p[56]*p[55];
    const double a384 = a134*a383;
    const double a385 = ((a21*(a134*a134) + a21*(x[22]*x[22])) + (a21*(x[23]*x[23]) + 0.86787179022143857*a384*x[23])) + 1.5659835120792516*a384*x[22];
    const double a386 = a382 + a385;
    const double a387 = a360 + a372;
    const double a388 = -(((a116*x[23] + a117*x[23]) + (a134*a289 + a134*a290)) + (a93*x[22] + a95*x[22]));
    const double a389 = a383*a85;
    const double a390 = ((a21*(a85*a85) + a21*(x[24]*x[24])) + (a21*(x[25]*x[25]) + 0.86787179022143857*a389*x[25])) + 1.5659835120792516*a389*x[24];
    const double a391 = a385 + a390;
    const double a392 = a344 + a377;
    const double a393 = a382 + a390;
    const double a394 = (a193*a374 + a201*a387) + a349*p[86];
    const double a395 = p[25]*p[24] - p[27]*p[22];
    const double a396 = a333*p[23] - a332*a395;
    const double a397 = a334*a396;
    const double a398 = (a380*p[53] + a388*a91) + a393*a50;
    const double a399 = (a157*a346 + a173*a379) + a392*p[73];
    const double a400 = p[13]*p[12] - p[15]*p[10];
    const double a401 = a327*p[11] + a328*a400;
    const double a402 = a369*p[17];
    const double a403 = a328*p[11] - a327*a400;
    const double a404 = a329*a403;
    const double a405 = (a380*a50 + a381*a91) + a386*p[53];
    const double a406 = p[37]*p[36] - p[39]*p[34];
    const double a407 = a364*p[35] - a363*a406;
    const double a408 = a365*a407;
    const double a409 = (a192*a348 + a201*a349) + a361*p[86];
    const double a410 = (a193*a373 + a201*a374) + a347*p[86];
    const double a411 = a332*p[23] + a333*a395;
    const double a412 = a367*a411;
    const double a413 = a369*p[20];
    const double a414 = a363*p[35] + a364*a406;
    const double a415 = a375*a414;
    const double a416 = (a381*p[53] + a388*a50) + a391*a91;
    const double a417 = (a157*a345 + a173*a339) + a346*p[73];
    const double a418 = (a157*a339 + a173*a378) + a379*p[73];
    const double a419 = (a195*a373 + a200*a374) + a347*p[87];
    const double a420 = p[38]*p[34] - p[37]*p[35];
    const double a421 = a364*p[36] - a363*a420;
    const double a422 = a365*a421;
    const double a423 = (a195*a347 + a200*a349) + a361*p[87];
    const double a424 = p[26]*p[22] - p[25]*p[23];
    const double a425 = a332*p[24] + a333*a424;
    const double a426 = a425*p[29];
    const double a427 = (a380*a54 + a381*a90) + a386*p[54];
    const double a428 = a333*p[24] - a332*a424;
    const double a429 = a334*a428;
    const double a430 = p[14]*p[10] - p[13]*p[11];
    const double a431 = a328*p[12] - a327*a430;
    const double a432 = a329*a431;
    const double a433 = a327*p[12] + a328*a430;
    const double a434 = a425*p[32];
    const double a435 = a363*p[36] + a364*a420;
    const double a436 = a375*a435;
    const double a437 = (a381*p[54] + a388*a54) + a391*a90;
    const double a438 = (a156*a345 + a172*a339) + a346*p[74];
    const double a439 = (a195*a374 + a200*a387) + a349*p[87];
    const double a440 = (a380*p[54] + a388*a90) + a393*a54;
    const double a441 = (a156*a346 + a172*a379) + a392*p[74];
    const double a442 = (a156*a339 + a172*a378) + a379*p[74];
    const double a443 = (a403*a403);
    const double a444 = (a407*a407);
    const double a445 = (a396*a396);
    const double a446 = (a401*a401);
    const double a447 = (p[26]*p[26]);
    const double a448 = (p[38]*p[38]);
    const double a449 = (a414*a414);
    const double a450 = (p[14]*p[14]);
    const double a451 = (a411*a411);
    const double a452 = a396*a428;
    const double a453 = a403*a431;
    const double a454 = a407*a421;
    const double a455 = a401*a433;
    const double a456 = a414*a435;
    const double a457 = (a425*a425);
    const double a458 = (a433*a433);
    const double a459 = (p[39]*p[39]);
    const double a460 = (a431*a431);
    const double a461 = (a428*a428);
    const double a462 = (p[27]*p[27]);
    const double a463 = (p[15]*p[15]);
    const double a464 = (a421*a421);
    const double a465 = (a435*a435);
    L[0] = p[19] + p[17];
    L[1] = a0 + a1;
    L[2] = a2 + p[19]*p[14];
    L[3] = a3 + p[17]*p[15];
    L[4] = p[31] + p[29];
    L[5] = a4 + p[29]*p[25];
    L[6] = a5 + a6;
    L[7] = a7 + p[31]*p[27];
    L[8] = p[43] + p[41];
    L[9] = p[43]*p[37] + p[41]*p[37];
    L[10] = a8 + a9;
    L[11] = a10 + a11;
    L[12] = (a35 + a14*a19) + (a15*a17 + a16*a18);
    L[13] = (a14*a40 + a15*a41) + a16*a42 - ((a28 + a31) + a34);
    L[14] = (a56 + a14*a47) + (a15*a48 + a16*a49);
    L[15] = (a64 + a14*a61) + (a15*a62 + a16*a63);
    L[16] = a66 + a29*a67;
    L[17] = a68 + a22*a67;
    L[18] = a69 + 0.78299175603962579*a70;
    L[19] = ((a18 + a78) + (a84 + a88*a89)) + a96*p[52];
    L[20] = ((a101 + a105) + (a17 + a88*a91)) + a96*p[53];
    L[21] = ((a108 + a111) + (a19 + a88*a90)) + a96*p[54];
    L[22] = a35 - ((a37*a40 + a38*a41) + a39*a42);
    L[23] = a64 - ((a37*a47 + a38*a48) + a39*a49);
    L[24] = a56 - ((a37*a61 + a38*a62) + a39*a63);
    L[25] = a112*a29 - a66;
    L[26] = a112*a22 - a68;
    L[27] = 0.43393589511071928*a70 - a69;
    L[28] = (a42 + a115*a89) + a118*p[52] - (a78 + a84);
    L[29] = (a41 + a115*a91) + a118*p[53] - (a101 + a105);
    L[30] = (a40 + a115*a90) + a118*p[54] - (a108 + a111);
    L[31] = a125 - ((a44*a47 + a45*a48) + a46*a49);
    L[32] = -(((a120 + a122) + (a124 + a44*a61)) + (a45*a62 + a46*a63));
    L[33] = a126 + a86*p[52];
    L[34] = a127 + a86*p[53];
    L[35] = a128 + a86*p[54];
    L[36] = ((a130 + a132) + (a49 + a133*a52)) + a135*a89;
    L[37] = ((a136 + a138) + (a48 + a133*a50)) + a135*a91;
    L[38] = ((a139 + a140) + (a47 + a133*a54)) + a135*a90;
    L[39] = (a125 + a58*a61) + (a59*a62 + a60*a63);
    L[40] = a113*p[52] - a126;
    L[41] = a113*p[53] - a127;
    L[42] = a113*p[54] - a128;
    L[43] = (a63 + a141*a52) + a142*a89 - (a130 + a132);
    L[44] = (a62 + a141*a50) + a142*a91 - (a136 + a138);
    L[45] = (a61 + a141*a54) + a142*a90 - (a139 + a140);
    L[46] = a144;
    L[47] = a145*a146;
    L[48] = 0.78299175603962579*a148;
    L[49] = a146*a149;
    L[50] = a153*a155 + a163*p[72];
    L[51] = a153*a157 + a163*p[73];
    L[52] = a153*a156 + a163*p[74];
    L[53] = a144;
    L[54] = a145*a164;
    L[55] = 0.43393589511071928*a148;
    L[56] = a149*a164;
    L[57] = a155*a166 + a169*p[72];
    L[58] = a157*a166 + a169*p[73];
    L[59] = a156*a166 + a169*p[74];
    L[60] = a144;
    L[61] = a151*p[72];
    L[62] = a151*p[73];
    L[63] = a151*p[74];
    L[64] = a155*a175 + a170*a171;
    L[65] = a157*a175 + a170*a173;
    L[66] = a156*a175 + a170*a172;
    L[67] = a144;
    L[68] = a165*p[72];
    L[69] = a165*p[73];
    L[70] = a165*p[74];
    L[71] = a155*a178 + a171*a176;
    L[72] = a157*a178 + a173*a176;
    L[73] = a156*a178 + a172*a176;
    L[74] = (a180 + a182) + a184;
    L[75] = 0.065327648069971683*a181 + 0.30399575715576177*a183 - 0.36932340522573348*a179;
    L[76] = a188*a191;
    L[77] = a188*a193;
    L[78] = a188*a195;
    L[79] = a198*a199 + a212*p[85];
    L[80] = a198*a201 + a212*p[86];
    L[81] = a198*a200 + a212*p[87];
    L[82] = (a213 + a214) + a215;
    L[83] = a191*a219;
    L[84] = a193*a219;
    L[85] = a195*a219;
    L[86] = a199*a221 + a227*p[85];
    L[87] = a201*a221 + a227*p[86];
    L[88] = a200*a221 + a227*p[87];
    L[89] = (((a235 + a123*a21) + (a144*(p[72]*p[72]) + a228*a30)) + ((a228*(p[49]*p[49]) + a229*(a145*a145)) + (a229*(p[69]*p[69]) + a233*(p[85]*p[85])))) + (a234*(a190*a190) + a234*(p[82]*p[82]));
    L[90] = (((a155*a241 + a190*a239) + (a236*a91 + a237*p[72])) + ((a238*p[53] + a240*p[82]) + (a242*p[86] + a143*a145*a173))) + a20*a29*a50;
    L[91] = (((a171*a243 + a236*a90) + (a238*p[54] + a242*p[87])) + ((a244*a52 + a143*a155*p[71]) + (a144*p[72]*p[74] + a190*a194*a234))) + a234*p[82]*p[84];
    L[92] = (((a145*a253 + a155*a301) + (a191*a274 + a199*a295)) + ((a262*a89 + a287*p[85]) + (a292*a52 + a304*p[72]))) + a307*p[52];
    L[93] = (((a103 + p[3]) + (a155*a312 + a171*a310)) + ((a191*a308 + a199*a311) + (a309*a52 + a313*a89))) + ((a314*p[72] + a315*p[52]) + a316*p[85]);
    L[94] = (((a110 + a155*a319) + (a171*a317 + a191*a323)) + ((a199*a324 + a318*a52) + (a320*a89 + a321*p[85]))) + (a322*p[72] + a325*p[52]) - p[2];
    L[95] = (((a235 + a121*a21) + (a144*(p[73]*p[73]) + a228*a23)) + ((a228*(p[50]*p[50]) + a229*(a147*a147)) + (a229*(p[70]*p[70]) + a233*(p[86]*p[86])))) + (a234*(a192*a192) + a234*(p[83]*p[83]));
    L[96] = (((a156*a241 + a173*a243) + (a194*a239 + a237*p[74])) + ((a240*p[84] + a244*a50) + (a20*a91*p[51] + a21*p[53]*p[54]))) + a233*p[86]*p[87];
    L[97] = (((a76 + a157*a301) + (a173*a252 + a193*a274)) + ((a201*a295 + a262*a91) + (a287*p[86] + a292*a50))) + (a304*p[73] + a307*p[53]) - p[3];
    L[98] = (((a157*a312 + a173*a310) + (a193*a308 + a201*a311)) + ((a309*a50 + a313*a91) + (a314*p[73] + a315*p[53]))) + a316*p[86];
    L[99] = (((a107 + p[1]) + (a157*a319 + a173*a317)) + ((a193*a323 + a201*a324) + (a318*a50 + a320*a91))) + ((a321*p[86] + a322*p[73]) + a325*p[53]);
    L[100] = (((a235 + a119*a21) + (a144*(p[74]*p[74]) + a228*a33)) + ((a228*(p[51]*p[51]) + a229*(a149*a149)) + (a229*(p[71]*p[71]) + a233*(p[87]*p[87])))) + (a234*(a194*a194) + a234*(p[84]*p[84]));
    L[101] = (((a82 + p[2]) + (a149*a253 + a156*a301)) + ((a195*a274 + a200*a295) + (a262*a90 + a287*p[87]))) + ((a292*a54 + a304*p[74]) + a307*p[54]);
    L[102] = (((a100 + a156*a312) + (a172*a310 + a195*a308)) + ((a200*a311 + a309*a54) + (a313*a90 + a314*p[74]))) + (a315*p[54] + a316*p[87]) - p[1];
    L[103] = (((a156*a319 + a172*a317) + (a195*a323 + a200*a324)) + ((a318*a54 + a320*a90) + (a321*p[87] + a322*p[74]))) + a325*p[54];
    L[104] = ((((p[4] + p[60]) + (a155*((a155*a345 + a171*a339) + a346*p[72]) + a171*((a155*a339 + a171*a378) + a379*p[72]))) + ((a191*((a191*a373 + a199*a374) + a347*p[85]) + a199*((a191*a374 + a199*a387) + a349*p[85])) + (a330*p[18] + a330*p[16]))) + (((a335*p[30] + a335*p[28]) + (a336*p[43] + a336*p[41])) + ((a337*p[31] + a337*p[29]) + (a338*p[19] + a338*p[17])))) + ((((a366*p[42] + a366*p[40]) + (a368*p[32] + a368*p[29])) + ((a370*p[20] + a370*p[17]) + (a376*p[44] + a376*p[41]))) + (((a52*((a380*p[52] + a388*a89) + a393*a52) + a89*((a381*p[52] + a388*a52) + a391*a89)) + (p[59]*(a75*a75) + p[59]*(a81*a81))) + ((p[52]*((a380*a52 + a381*a89) + a386*p[52]) + p[72]*((a155*a346 + a171*a379) + a392*p[72])) + p[85]*((a190*a348 + a199*a349) + a361*p[85]))));
    L[105] = ((((p[5] + p[61]) + (a0*p[14] + a1*p[14])) + ((a155*a417 + a171*a418) + (a191*a410 + a199*a394))) + (((a397*p[30] + a397*p[28]) + (a398*a52 + a399*p[72])) + ((a401*a402 + a401*a413) + (a404*p[18] + a404*p[16])))) + ((((a405*p[52] + a408*p[42]) + (a408*p[40] + a409*p[85])) + ((a412*p[32] + a412*p[29]) + (a415*p[44] + a415*p[41]))) + (((a416*a89 + a5*p[25]) + (a6*p[25] + a8*p[37])) + (a82*a99 + a9*p[37])));
    L[106] = ((((p[6] + p[62]) + (a0*p[15] + a1*p[15])) + ((a10*p[37] + a106*a76) + (a11*p[37] + a155*a438))) + (((a171*a442 + a191*a419) + (a199*a439 + a367*a426)) + ((a367*a434 + a4*p[27]) + (a402*a433 + a413*a433)))) + ((((a422*p[42] + a422*p[40]) + (a423*p[85] + a427*p[52])) + ((a429*p[30] + a429*p[28]) + (a432*p[18] + a432*p[16]))) + (((a436*p[44] + a436*p[41]) + (a437*a89 + a440*a52)) + (a441*p[72] + a7*p[25])));
    L[107] = ((((p[7] + p[63]) + (a157*a417 + a173*a418)) + ((a193*a410 + a201*a394) + (a398*a50 + a399*p[73]))) + (((a405*p[53] + a409*p[86]) + (a416*a91 + a443*p[18])) + ((a443*p[16] + a444*p[42]) + (a444*p[40] + a445*p[30])))) + ((((a445*p[28] + a446*p[20]) + (a446*p[17] + a447*p[31])) + ((a447*p[29] + a448*p[43]) + (a448*p[41] + a449*p[44]))) + (((a449*p[41] + a450*p[19]) + (a450*p[17] + a451*p[32])) + ((a451*p[29] + p[59]*(a102*a102)) + p[59]*(a99*a99))));
    L[108] = ((((p[8] + p[64]) + (a10*p[38] + a103*a109)) + ((a11*p[38] + a157*a438) + (a173*a442 + a193*a419))) + (((a2*p[15] + a201*a439) + (a3*p[14] + a411*a426)) + ((a411*a434 + a423*p[86]) + (a427*p[53] + a437*a91)))) + ((((a440*a50 + a441*p[73]) + (a452*p[30] + a452*p[28])) + ((a453*p[18] + a453*p[16]) + (a454*p[42] + a454*p[40]))) + (((a455*p[20] + a455*p[17]) + (a456*p[44] + a456*p[41])) + (a5*p[27] + a6*p[27])));
    L[109] = ((((p[9] + p[65]) + (a156*a438 + a172*a442)) + ((a195*a419 + a200*a439) + (a423*p[87] + a427*p[54]))) + (((a437*a90 + a440*a54) + (a441*p[74] + a457*p[32])) + ((a457*p[29] + a458*p[20]) + (a458*p[17] + a459*p[43])))) + ((((a459*p[41] + a460*p[18]) + (a460*p[16] + a461*p[30])) + ((a461*p[28] + a462*p[31]) + (a462*p[29] + a463*p[19]))) + (((a463*p[17] + a464*p[42]) + (a464*p[40] + a465*p[44])) + ((a465*p[41] + p[59]*(a106*a106)) + p[59]*(a109*a109))));
}

/* 1 if pd carries this file's ABI hash (written by its boomsat_prepare) */
static int boomsat_abi_ok_(const double *restrict pd)
{
    return pd[BOOMSAT_NPD - 2] == (double)BOOMSAT_ABI_HASH_HI && pd[BOOMSAT_NPD - 1] == (double)BOOMSAT_ABI_HASH_LO;
}

int boomsat_prepare(const double *restrict p, double *restrict pd)
{
    int i, rc;
    if (!boomsat_finite_(p, BOOMSAT_NP)) {
        for (i = 0; i < BOOMSAT_NPD - 2; ++i) pd[i] = NAN;
        rc = 1;
    } else {
        rc = boomsat_prepare_(p, pd);
        if (rc)     /* the prepared functions then return 2 as well */
            for (i = 0; i < BOOMSAT_NPD - 2; ++i) pd[i] = 0.0;   /* 1/d = 0: not > 0 */
    }
    /* the ABI hash, always: a failed prepare's pd still gives its own code, not BOOMSAT_ERR_ABI */
    pd[BOOMSAT_NPD - 2] = (double)BOOMSAT_ABI_HASH_HI;
    pd[BOOMSAT_NPD - 1] = (double)BOOMSAT_ABI_HASH_LO;
    return rc;
}

int boomsat_rhs_prepared(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict work)
{
    int rc;
    (void)work;
    if (!boomsat_abi_ok_(pd)) return BOOMSAT_ERR_ABI;
    /* [PD_NONE_, NPD - 2): the entries no function reads (the ABI words after them were just
     * compared with finite constants) */
    rc = boomsat_check_pd_(pd, BOOMSAT_PD_NONE_, BOOMSAT_NPD - 2);
    /* x and u are scanned only if the program fails: each entry is read and every operation
     * carries NaN and Inf along, so a non-finite one fails a check (code 2 or 3, nothing written) */
    if (rc == 2 && (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(u, BOOMSAT_NU))) return 1;
    if (rc) return rc;
    rc = boomsat_rhs_core_(x, u, pd, xdot, 1, 0);
    if (rc == 0) return 0;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(u, BOOMSAT_NU)) return 1;
    if (!boomsat_finite_(pd, BOOMSAT_NPD)) return 1;
    /* finite inputs, non-finite result (overflow): written, as boomsat_rhs does */
    return rc == 3 ? boomsat_rhs_core_(x, u, pd, xdot, 0, 0) : rc;
}

/* the velocities the rhs core computes (boomsat_rhs_prepared_vbar), then -1 */
const int boomsat_rhs_vbar_slot[BOOMSAT_RHS_NVBAR + 1] = {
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
    15,
    16,
    17,
    18,
    -1
};

/* what boomsat_rhs_prepared checks of (u, pd) on every call, checked once: 0 if
 * boomsat_rhs_prepared_vbar(x, u, pd) returns what boomsat_rhs_prepared(x, u, pd) returns
 * (code and xdot) at every x, else the code boomsat_rhs_prepared returns at a finite x
 * (BOOMSAT_ERR_ABI, 1 u or an entry of pd non-finite, 2 a parameter-only pivot not > 0) */
int boomsat_rhs_vbar_check(const double *restrict u, const double *restrict pd)
{
    if (!boomsat_abi_ok_(pd)) return BOOMSAT_ERR_ABI;
    if (!boomsat_finite_(u, BOOMSAT_NU) || !boomsat_finite_(pd, BOOMSAT_NPD)) return 1;
    return boomsat_check_pd_(pd, BOOMSAT_NPD, BOOMSAT_NPD);
}

/* boomsat_rhs_prepared for (u, pd) that boomsat_rhs_vbar_check accepted: per call only x is
 * checked (1 if not finite); the same code and xdot, and on 0 the velocities the rhs computes,
 * vbar[boomsat_rhs_vbar_slot[j]], j < BOOMSAT_RHS_NVBAR (the other entries not written) */
int boomsat_rhs_prepared_vbar(const double *restrict x, const double *restrict u, const double *restrict pd, double *restrict xdot, double *restrict vbar)
{
    /* x is scanned only if the program fails (as in boomsat_rhs_prepared): each entry is read
     * and every operation carries NaN and Inf along, so a non-finite one fails a check (code 2
     * or 3, nothing written); u and pd are finite (boomsat_rhs_vbar_check) */
    int rc = boomsat_rhs_core_(x, u, pd, xdot, 2, vbar);
    if (rc == 0) return 0;
    if (!boomsat_finite_(x, BOOMSAT_NX)) return 1;
    /* finite inputs, non-finite result (overflow): written, as boomsat_rhs_prepared does */
    return rc == 3 ? boomsat_rhs_core_(x, u, pd, xdot, 0, vbar) : rc;
}

int boomsat_velocities_prepared(const double *restrict x, const double *restrict pd, double *restrict vbar, double *restrict work)
{
    int rc;
    (void)work;
    if (!boomsat_abi_ok_(pd)) return BOOMSAT_ERR_ABI;
    if (!boomsat_finite_(x, BOOMSAT_NX)) return 1;
    rc = boomsat_check_pd_(pd, BOOMSAT_PD_RHS_, BOOMSAT_PD_VEL_);
    if (rc) return rc;
    rc = boomsat_vbar_core_(x, pd, vbar, 1);
    if (rc == 0) return 0;
    if (!boomsat_finite_(pd, BOOMSAT_NPD)) return 1;
    return rc == 3 ? boomsat_vbar_core_(x, pd, vbar, 0) : rc;
}

int boomsat_rhs(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict xdot, double *restrict work)
{
    (void)work;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(u, BOOMSAT_NU) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    return boomsat_rhs_direct_(x, u, p, xdot);
}

int boomsat_phi(const double *restrict x, const double *restrict p, double *restrict Phi, double *restrict work)
{
    int i;
    const double *L = work;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    boomsat_phi_blocks_(x, p, work);
    /* finite x and p, a non-finite entry (overflow): an error, not a matrix of NaN/Inf */
    if (!boomsat_finite_(L, BOOMSAT_NSLOT_)) return BOOMSAT_ERR_NONFINITE_RESULT;
    for (i = 0; i < BOOMSAT_NV * BOOMSAT_NV; ++i) Phi[i] = 0.0;
    Phi[120] = L[0];
    Phi[6] = L[1];
    Phi[114] = L[1];
    Phi[25] = L[2];
    Phi[115] = L[2];
    Phi[44] = L[3];
    Phi[116] = L[3];
    Phi[140] = L[4];
    Phi[7] = L[5];
    Phi[133] = L[5];
    Phi[26] = L[6];
    Phi[134] = L[6];
    Phi[45] = L[7];
    Phi[135] = L[7];
    Phi[160] = L[8];
    Phi[8] = L[9];
    Phi[152] = L[9];
    Phi[27] = L[10];
    Phi[153] = L[10];
    Phi[46] = L[11];
    Phi[154] = L[11];
    Phi[180] = L[12];
    Phi[199] = L[13];
    Phi[181] = L[13];
    Phi[218] = L[14];
    Phi[182] = L[14];
    Phi[237] = L[15];
    Phi[183] = L[15];
    Phi[66] = L[16];
    Phi[174] = L[16];
    Phi[85] = L[17];
    Phi[175] = L[17];
    Phi[104] = L[18];
    Phi[176] = L[18];
    Phi[9] = L[19];
    Phi[171] = L[19];
    Phi[28] = L[20];
    Phi[172] = L[20];
    Phi[47] = L[21];
    Phi[173] = L[21];
    Phi[200] = L[22];
    Phi[219] = L[23];
    Phi[201] = L[23];
    Phi[238] = L[24];
    Phi[202] = L[24];
    Phi[67] = L[25];
    Phi[193] = L[25];
    Phi[86] = L[26];
    Phi[194] = L[26];
    Phi[105] = L[27];
    Phi[195] = L[27];
    Phi[10] = L[28];
    Phi[190] = L[28];
    Phi[29] = L[29];
    Phi[191] = L[29];
    Phi[48] = L[30];
    Phi[192] = L[30];
    Phi[220] = L[31];
    Phi[239] = L[32];
    Phi[221] = L[32];
    Phi[68] = L[33];
    Phi[212] = L[33];
    Phi[87] = L[34];
    Phi[213] = L[34];
    Phi[106] = L[35];
    Phi[214] = L[35];
    Phi[11] = L[36];
    Phi[209] = L[36];
    Phi[30] = L[37];
    Phi[210] = L[37];
    Phi[49] = L[38];
    Phi[211] = L[38];
    Phi[240] = L[39];
    Phi[69] = L[40];
    Phi[231] = L[40];
    Phi[88] = L[41];
    Phi[232] = L[41];
    Phi[107] = L[42];
    Phi[233] = L[42];
    Phi[12] = L[43];
    Phi[228] = L[43];
    Phi[31] = L[44];
    Phi[229] = L[44];
    Phi[50] = L[45];
    Phi[230] = L[45];
    Phi[260] = L[46];
    Phi[70] = L[47];
    Phi[250] = L[47];
    Phi[89] = L[48];
    Phi[251] = L[48];
    Phi[108] = L[49];
    Phi[252] = L[49];
    Phi[13] = L[50];
    Phi[247] = L[50];
    Phi[32] = L[51];
    Phi[248] = L[51];
    Phi[51] = L[52];
    Phi[249] = L[52];
    Phi[280] = L[53];
    Phi[71] = L[54];
    Phi[269] = L[54];
    Phi[90] = L[55];
    Phi[270] = L[55];
    Phi[109] = L[56];
    Phi[271] = L[56];
    Phi[14] = L[57];
    Phi[266] = L[57];
    Phi[33] = L[58];
    Phi[267] = L[58];
    Phi[52] = L[59];
    Phi[268] = L[59];
    Phi[300] = L[60];
    Phi[72] = L[61];
    Phi[288] = L[61];
    Phi[91] = L[62];
    Phi[289] = L[62];
    Phi[110] = L[63];
    Phi[290] = L[63];
    Phi[15] = L[64];
    Phi[285] = L[64];
    Phi[34] = L[65];
    Phi[286] = L[65];
    Phi[53] = L[66];
    Phi[287] = L[66];
    Phi[320] = L[67];
    Phi[73] = L[68];
    Phi[307] = L[68];
    Phi[92] = L[69];
    Phi[308] = L[69];
    Phi[111] = L[70];
    Phi[309] = L[70];
    Phi[16] = L[71];
    Phi[304] = L[71];
    Phi[35] = L[72];
    Phi[305] = L[72];
    Phi[54] = L[73];
    Phi[306] = L[73];
    Phi[340] = L[74];
    Phi[359] = L[75];
    Phi[341] = L[75];
    Phi[74] = L[76];
    Phi[326] = L[76];
    Phi[93] = L[77];
    Phi[327] = L[77];
    Phi[112] = L[78];
    Phi[328] = L[78];
    Phi[17] = L[79];
    Phi[323] = L[79];
    Phi[36] = L[80];
    Phi[324] = L[80];
    Phi[55] = L[81];
    Phi[325] = L[81];
    Phi[360] = L[82];
    Phi[75] = L[83];
    Phi[345] = L[83];
    Phi[94] = L[84];
    Phi[346] = L[84];
    Phi[113] = L[85];
    Phi[347] = L[85];
    Phi[18] = L[86];
    Phi[342] = L[86];
    Phi[37] = L[87];
    Phi[343] = L[87];
    Phi[56] = L[88];
    Phi[344] = L[88];
    Phi[60] = L[89];
    Phi[79] = L[90];
    Phi[61] = L[90];
    Phi[98] = L[91];
    Phi[62] = L[91];
    Phi[3] = L[92];
    Phi[57] = L[92];
    Phi[22] = L[93];
    Phi[58] = L[93];
    Phi[41] = L[94];
    Phi[59] = L[94];
    Phi[80] = L[95];
    Phi[99] = L[96];
    Phi[81] = L[96];
    Phi[4] = L[97];
    Phi[76] = L[97];
    Phi[23] = L[98];
    Phi[77] = L[98];
    Phi[42] = L[99];
    Phi[78] = L[99];
    Phi[100] = L[100];
    Phi[5] = L[101];
    Phi[95] = L[101];
    Phi[24] = L[102];
    Phi[96] = L[102];
    Phi[43] = L[103];
    Phi[97] = L[103];
    Phi[0] = L[104];
    Phi[19] = L[105];
    Phi[1] = L[105];
    Phi[38] = L[106];
    Phi[2] = L[106];
    Phi[20] = L[107];
    Phi[39] = L[108];
    Phi[21] = L[108];
    Phi[40] = L[109];
    return 0;
}

int boomsat_velocities(const double *restrict x, const double *restrict p, double *restrict vbar, double *restrict work)
{
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    if (boomsat_prepare_(p, work)) return 2;
    return boomsat_vbar_core_(x, work, vbar, 0);
}

/* stages 1 and 2 for energy, power, outputs: pd = work, vbar = work + BOOMSAT_NWORK0_ */
static int boomsat_vbar_(const double *restrict x, const double *restrict p, double *restrict work)
{
    if (boomsat_prepare_(p, work)) return 2;
    return boomsat_vbar_core_(x, work, work + BOOMSAT_NWORK0_, 0);
}

int boomsat_energy(const double *restrict x, const double *restrict p, double *restrict TV, double *restrict work)
{
    const double *vb = work + BOOMSAT_NWORK0_;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    if (boomsat_vbar_(x, p, work)) return 2;
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[9], x[11], x[10], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double t0 = p[56]*p[55];
    const double t1 = 0.43393589511071928*t0;
    const double t2 = 0.78299175603962579*t0;
    const double t3 = 1.0/p[56];
    const double t4 = p[54]*p[49] - p[52]*p[51];
    const double t5 = t3*t4;
    const double t6 = p[52]*p[50] - p[53]*p[49];
    const double t7 = t3*t6;
    const double t8 = p[53]*p[51] - p[54]*p[50];
    const double t9 = t3*t8;
    const double t10 = (t5*vb[4] + t7*vb[5]) + t9*vb[3];
    const double t11 = 1.0*t0;
    const double t12 = t3*p[51];
    const double t13 = t3*vb[1];
    const double t14 = t3*p[49];
    const double t15 = (t12*vb[2] + t13*p[50]) + t14*vb[0];
    const double t16 = t1*x[25];
    const double t17 = t2*x[24];
    const double t18 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t19 = t11*t18;
    const double t20 = -((t16 + t17) + t19);
    const double t21 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t22 = t3*p[50];
    const double t23 = (t12*p[48] + t14*p[46]) + t22*p[47];
    const double t24 = t11*t23;
    const double t25 = (p[56]*p[56]);
    const double t26 = t25*p[55];
    const double t27 = 0.5*t26;
    const double t28 = t24 + t27;
    const double t29 = 1.0/p[88];
    const double t30 = t29*(p[85]*p[83] - p[86]*p[82]);
    const double t31 = t29*(p[87]*p[82] - p[85]*p[84]);
    const double t32 = t29*(p[86]*p[84] - p[87]*p[83]);
    const double t33 = (t30*vb[2] + t31*vb[1]) + t32*vb[0];
    const double t34 = (p[79]*p[85] + p[80]*p[86]) + p[81]*p[87];
    const double t35 = p[88]*p[93];
    const double t36 = 0.26666666666666661*t35;
    const double t37 = t34*t36;
    const double t38 = p[88]*p[91];
    const double t39 = 0.33333333333333343*t38;
    const double t40 = t34*t39;
    const double t41 = p[88]*p[89];
    const double t42 = 0.39999999999999997*t41;
    const double t43 = t34*t42;
    const double t44 = (t37 + t40) + t43;
    const double t45 = t29*p[84];
    const double t46 = t29*p[83];
    const double t47 = t29*p[82];
    const double t48 = (t45*vb[5] + t46*vb[4]) + t47*vb[3];
    const double t49 = (t34*t34);
    const double t50 = (t36*t49 + t39*t49) + t42*t49;
    const double t51 = (t45*p[81] + t46*p[80]) + t47*p[79];
    const double t52 = (p[88]*p[88]);
    const double t53 = t52*p[93];
    const double t54 = t52*p[91];
    const double t55 = (t51*t51);
    const double t56 = t52*p[89];
    const double t57 = (p[88]*p[88]*p[88]);
    const double t58 = (((t36*t55 + t39*t55) + (t42*t55 + 0.021333333333333329*t57*p[89])) + ((0.15999999999999998*t51*t56 + 0.37777777777777788*t51*t54) + (0.20187654320987652*t57*p[93] + 0.11012345679012349*t57*p[91]))) + 0.46222222222222215*t51*t53;
    const double t59 = (t45*vb[2] + t46*vb[1]) + t47*vb[0];
    const double t60 = 0.43570934618578133*t35;
    const double t61 = t51*t60;
    const double t62 = 0.38526225334058589*t38;
    const double t63 = t51*t62;
    const double t64 = 0.28257270525713329*t38;
    const double t65 = t64*x[30];
    const double t66 = (t30*p[81] + t31*p[80]) + t32*p[79];
    const double t67 = t36*t51;
    const double t68 = 0.25064155373873259*t41;
    const double t69 = t51*t68;
    const double t70 = 0.18939852668446247*t53;
    const double t71 = 0.079999999999999988*t56;
    const double t72 = 0.38194212517728393*t53;
    const double t73 = 0.16767590088262693*t54;
    const double t74 = 0.070953887219302389*t56;
    const double t75 = 0.20921142635154705*t54;
    const double t76 = t39*t51;
    const double t77 = 0.18888888888888894*t54;
    const double t78 = 0.23111111111111107*t53;
    const double t79 = 0.20196791196859923*t35;
    const double t80 = t51*t79;
    const double t81 = 0.019207717649999852*t56;
    const double t82 = t42*t51;
    const double t83 = 0.064709704596711118*t41;
    const double t84 = t51*t83;
    const double t85 = t70*x[31] + t80*x[31] - ((((t51*t65 + t61*x[30]) + (t63*x[31] + t66*t67)) + ((t66*t71 + t66*t76) + (t66*t77 + t66*t78))) + (((t66*t82 + t69*x[31]) + (t72*x[30] + t73*x[30])) + ((t74*x[31] + t75*x[31]) + (t81*x[30] + t84*x[30]))));
    const double t86 = -(((t67 + t71) + (t76 + t77)) + (t78 + t82));
    const double t87 = (p[85]*vb[3] + p[86]*vb[4]) + p[87]*vb[5];
    const double t88 = (p[85]*vb[0] + p[86]*vb[1]) + p[87]*vb[2];
    const double t89 = t34*t64;
    const double t90 = t34*t68;
    const double t91 = t39*t66;
    const double t92 = t62*x[31];
    const double t93 = t42*t66;
    const double t94 = t34*t60;
    const double t95 = t34*t83;
    const double t96 = t34*t79;
    const double t97 = t96*x[31] - (((t34*t91 + t34*t92) + (t34*t93 + t37*t66)) + ((t89*x[30] + t90*x[31]) + (t94*x[30] + t95*x[30])));
    const double t98 = (t12*vb[5] + t14*vb[3]) + t22*vb[4];
    const double t99 = (t16 + t17) + t19;
    const double t100 = (p[56]*p[56]*p[56]);
    const double t101 = (t11*(t23*t23) + 1.0*t23*t26) + 0.33333333333333331*t100*p[55];
    const double t102 = 0.86787179022143857*t0;
    const double t103 = 1.5659835120792516*t0;
    const double t104 = (x[25]*x[25]);
    const double t105 = (x[24]*x[24]);
    const double t106 = ((t104*t11 + t105*t11) + (t11*(t18*t18) + t102*t18*x[25])) + t103*t18*x[24];
    const double t107 = (t13*t4 + t7*vb[2]) + t9*vb[0];
    const double t108 = t1*x[23];
    const double t109 = t2*x[22];
    const double t110 = (t5*p[47] + t7*p[48]) + t9*p[46];
    const double t111 = t11*t110;
    const double t112 = 0.090766786886386966*t26;
    const double t113 = 0.56882574370991079*t26;
    const double t114 = -(((t108*t23 + t109*t23) + (t110*t27 + t111*t23)) + (t112*x[23] + t113*x[22]));
    const double t115 = t110*t2;
    const double t116 = t1*t18;
    const double t117 = t11*x[23];
    const double t118 = t11*x[24];
    const double t119 = -(((t109*t18 + t110*t16) + (t110*t19 + t115*x[24])) + ((t116*x[23] + t117*x[25]) + t118*x[22]));
    const double t120 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t121 = -(t24 + t27);
    const double t122 = t1*t23;
    const double t123 = -(t112 + t122);
    const double t124 = t2*t23;
    const double t125 = -(t113 + t124);
    const double t126 = 1.0/p[76];
    const double t127 = t126*vb[5];
    const double t128 = t126*p[70];
    const double t129 = t126*p[69];
    const double t130 = (t127*p[71] + t128*vb[4]) + t129*vb[3];
    const double t131 = p[76]*p[75];
    const double t132 = 1.0*t131;
    const double t133 = 0.43393589511071928*t131;
    const double t134 = t133*x[29];
    const double t135 = 0.78299175603962579*t131;
    const double t136 = t135*x[28];
    const double t137 = (p[66]*p[72] + p[67]*p[73]) + p[68]*p[74];
    const double t138 = t132*t137;
    const double t139 = (t134 + t136) + t138;
    const double t140 = p[72]*p[70] - p[73]*p[69];
    const double t141 = t126*t140;
    const double t142 = t126*(p[74]*p[69] - p[72]*p[71]);
    const double t143 = t126*(p[73]*p[71] - p[74]*p[70]);
    const double t144 = (t141*vb[2] + t142*vb[1]) + t143*vb[0];
    const double t145 = (p[72]*vb[0] + p[73]*vb[1]) + p[74]*vb[2];
    const double t146 = t133*x[27];
    const double t147 = t135*x[26];
    const double t148 = (t141*p[68] + t142*p[67]) + t143*p[66];
    const double t149 = t132*t148;
    const double t150 = -((t146 + t147) + t149);
    const double t151 = (x[23]*x[23]);
    const double t152 = (x[22]*x[22]);
    const double t153 = ((t11*t151 + t11*t152) + (t11*(t110*t110) + t102*t110*x[23])) + t103*t110*x[22];
    const double t154 = (t108 + t109) + t111;
    const double t155 = -(((t112*x[25] + t113*x[24]) + (t16*t23 + t17*t23)) + (t18*t27 + t19*t23));
    const double t156 = t117 + t1*t110;
    const double t157 = t115 + t11*x[22];
    const double t158 = -(t116 + t11*x[25]);
    const double t159 = -(t118 + t18*t2);
    const double t160 = t79*x[31];
    const double t161 = t60*x[30];
    const double t162 = t36*t66;
    const double t163 = t68*x[31];
    const double t164 = t83*x[30];
    const double t165 = ((t161 + t162) + (t163 + t164)) + ((t65 + t91) + (t92 + t93)) - t160;
    const double t166 = (t36 + t39) + t42;
    const double t167 = (p[72]*vb[3] + p[73]*vb[4]) + p[74]*vb[5];
    const double t168 = t126*p[71];
    const double t169 = (t128*vb[1] + t129*vb[0]) + t168*vb[2];
    const double t170 = (t146 + t147) + t149;
    const double t171 = (t128*p[67] + t129*p[66]) + t168*p[68];
    const double t172 = 1.0*t171;
    const double t173 = t131*t172;
    const double t174 = p[75]*(p[76]*p[76]);
    const double t175 = 0.5*t174;
    const double t176 = -(t173 + t175);
    const double t177 = -((t108 + t109) + t111);
    const double t178 = t112 + t122;
    const double t179 = t113 + t124;
    const double t180 = t3*(2.7530109693450697*vb[9] - 9.5615568204232684*vb[10]);
    const double t181 = (2.7530109693450697*vb[11] - 9.5615568204232684*vb[12])/t25;
    const double t182 = vb[1] + t180*p[53] - t181*t4;
    const double t183 = vb[2] + t180*p[54] - t181*t6;
    const double t184 = vb[0] + t180*p[52] - t181*t8;
    const double t185 = t96 - (t90 + t34*t62);
    const double t186 = (t30*vb[5] + t31*vb[4]) + t32*vb[3];
    const double t187 = t62 + t68 - t79;
    const double t188 = (t63 + t69) + (t74 + t75) - (t70 + t80);
    const double t189 = 0.47729841543818502*t38;
    const double t190 = 0.28355776700855495*t35;
    const double t191 = 0.23914381755326003*t41;
    const double t192 = 0.065327648069971683*t41 + 0.30399575715576177*t38 - 0.36932340522573348*t35;
    const double t193 = (p[76]*p[76]*p[76]);
    const double t194 = (t132*(t171*t171) + t172*t174) + 0.33333333333333331*t193*p[75];
    const double t195 = 0.86787179022143857*t131;
    const double t196 = 1.5659835120792516*t131;
    const double t197 = (x[29]*x[29]);
    const double t198 = (x[28]*x[28]);
    const double t199 = ((t132*t197 + t132*t198) + (t132*(t137*t137) + t137*t195*x[29])) + t137*t196*x[28];
    const double t200 = 0.090766786886386966*t174;
    const double t201 = 0.56882574370991079*t174;
    const double t202 = -(((t146*t171 + t147*t171) + (t148*t173 + t148*t175)) + (t200*x[27] + t201*x[26]));
    const double t203 = t132*x[29];
    const double t204 = t132*x[28];
    const double t205 = -(((t134*t148 + t136*t148) + (t137*t146 + t137*t147)) + ((t137*t149 + t203*x[27]) + t204*x[26]));
    const double t206 = t133*t171;
    const double t207 = -(t200 + t206);
    const double t208 = t135*t171;
    const double t209 = -(t201 + t208);
    const double t210 = t160 - (((t161 + t162) + (t163 + t164)) + ((t65 + t91) + (t92 + t93)));
    const double t211 = p[13]*p[12] - p[15]*p[10];
    const double t212 = boomsat_cs0;
    const double t213 = boomsat_sn0;
    const double t214 = p[14]*p[10] - p[13]*p[11];
    const double t215 = p[15]*p[11] - p[14]*p[12];
    const double t216 = (1.0/2.0)*(((vb[0]*(t212*t215 + t213*p[10]) + vb[1]*(t211*t212 + t213*p[11])) + vb[2]*(t212*t214 + t213*p[12]))*((vb[0]*(t212*t215 + t213*p[10]) + vb[1]*(t211*t212 + t213*p[11])) + vb[2]*(t212*t214 + t213*p[12])));
    const double t217 = p[38]*p[34] - p[37]*p[35];
    const double t218 = boomsat_cs1;
    const double t219 = boomsat_sn1;
    const double t220 = p[37]*p[36] - p[39]*p[34];
    const double t221 = p[39]*p[35] - p[38]*p[36];
    const double t222 = (1.0/2.0)*(((vb[0]*(t218*t221 + t219*p[34]) + vb[1]*(t218*t220 + t219*p[35])) + vb[2]*(t217*t218 + t219*p[36]))*((vb[0]*(t218*t221 + t219*p[34]) + vb[1]*(t218*t220 + t219*p[35])) + vb[2]*(t217*t218 + t219*p[36])));
    const double t223 = -(((t134*t171 + t136*t171) + (t137*t173 + t137*t175)) + (t200*x[29] + t201*x[28]));
    const double t224 = (x[27]*x[27]);
    const double t225 = (x[26]*x[26]);
    const double t226 = ((t132*t224 + t132*t225) + (t132*(t148*t148) + t148*t195*x[27])) + t148*t196*x[26];
    const double t227 = t173 + t175;
    const double t228 = (t127*t140 + t142*vb[4]) + t143*vb[3];
    const double t229 = t200 + t206;
    const double t230 = t201 + t208;
    const double t231 = p[26]*p[22] - p[25]*p[23];
    const double t232 = boomsat_sn2;
    const double t233 = boomsat_cs2;
    const double t234 = p[25]*p[24] - p[27]*p[22];
    const double t235 = p[27]*p[23] - p[26]*p[24];
    const double t236 = (vb[0]*(t233*p[22] - t232*t235) + vb[1]*(t233*p[23] - t232*t234)) + vb[2]*(t233*p[24] - t231*t232);
    const double t237 = -((t37 + t40) + t43);
    const double t238 = ((t67 + t71) + (t76 + t77)) + (t78 + t82);
    const double t239 = (t60 + t64) + t83;
    const double t240 = 2*(x[22] - x[23]);
    const double t241 = 2*(x[24] - x[25]);
    const double t242 = (p[48] + p[51]) + (t240*t7 + t241*p[54]);
    const double t243 = (p[46] + p[49]) + (t240*t9 + t241*p[52]);
    const double t244 = 2*(vb[11] - vb[12]);
    const double t245 = 2*(vb[9] - vb[10]);
    const double t246 = (1.0/2.0)*p[59];
    const double t247 = -((t134 + t136) + t138);
    const double t248 = t132*x[27] + t133*t148;
    const double t249 = t132*x[26] + t135*t148;
    const double t250 = -(t203 + t133*t137);
    const double t251 = -(t204 + t135*t137);
    const double t252 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t253 = (1.0/2.0)*(((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    const double t254 = (1.0/2.0)*(((vb[0]*(t232*p[22] + t233*t235) + vb[1]*(t232*p[23] + t233*t234)) + vb[2]*(t231*t233 + t232*p[24]))*((vb[0]*(t232*p[22] + t233*t235) + vb[1]*(t232*p[23] + t233*t234)) + vb[2]*(t231*t233 + t232*p[24])));
    const double t255 = (vb[0]*(t212*p[10] - t213*t215) + vb[1]*(t212*p[11] - t211*t213)) + vb[2]*(t212*p[12] - t213*t214);
    const double t256 = (vb[0]*(t218*p[34] - t219*t221) + vb[1]*(t218*p[35] - t219*t220)) + vb[2]*(t218*p[36] - t217*t219);
    const double t257 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
    const double t258 = (p[47] + p[50]) + (t240*t5 + t241*p[53]);
    const double t259 = -(((t34*t71 + t34*t76) + (t34*t77 + t34*t78)) + (t34*t82 + t37*t51));
    const double t260 = x[30]*x[31];
    const double t261 = t41*x[31];
    const double t262 = t66*x[30];
    const double t263 = (t66*t66);
    const double t264 = (x[31]*x[31]);
    const double t265 = (x[30]*x[30]);
    const double t266 = 0.25803802592697456*t38;
    const double t267 = t66*x[31];
    const double t268 = 0.72376005482796768*t35;
    const double t269 = 0.018201919245057797*t41;
    const double t270 = (((t189*t264 + t190*t264) + (t191*t264 + t263*t36)) + ((t263*t39 + t263*t42) + (t265*t266 + t265*t268))) + (((t265*t269 + 0.13065529613994337*t261*x[30]) + (0.56514541051426659*t262*t38 + 0.60799151431152354*t260*t38)) + ((0.50128310747746518*t261*t66 + 0.12941940919342224*t262*t41) + (0.77052450668117178*t267*t38 + 0.87141869237156266*t262*t35))) - (0.73864681045146696*t260*t35 + 0.40393582393719846*t267*t35);
    const double t271 = ((t61 + t72) + (t73 + t81)) + (t84 + t51*t64);
    const double t272 = -((t89 + t94) + t95);
    TV[0] = (((((t216*p[20] + t216*p[17]) + (t222*p[44] + t222*p[41])) + ((t246*(((vb[3] + t242*vb[1]) + (t244*p[52] + t245*t9) - t258*vb[2])*((vb[3] + t242*vb[1]) + (t244*p[52] + t245*t9) - t258*vb[2])) + t246*(((vb[4] + t243*vb[2]) + (t244*p[53] + t245*t5) - t242*vb[0])*((vb[4] + t243*vb[2]) + (t244*p[53] + t245*t5) - t242*vb[0]))) + (t246*(((vb[5] + t244*p[54]) + (t245*t7 + t258*vb[0]) - t243*vb[1])*((vb[5] + t244*p[54]) + (t245*t7 + t258*vb[0]) - t243*vb[1])) + t252*p[43]))) + (((t252*p[41] + t253*p[19]) + (t253*p[17] + t254*p[32])) + ((t254*p[29] + t257*p[31]) + (t257*p[29] + (1.0/2.0)*t10*(((t1*vb[10] + t10*t11) + (t15*t20 + t2*vb[9])) + t21*t28))))) + (((((1.0/2.0)*t107*(((t107*(t101 + t106) + t114*t15) + (t119*t21 + t120*t121)) + ((t123*vb[12] + t125*vb[11]) + t98*t99)) + (1.0/2.0)*t120*(((t1*vb[12] + t107*t121) + (t11*t120 + t15*t154)) + t2*vb[11])) + ((1.0/2.0)*t130*((t130*t132 + t139*t144) + t145*t150) + (1.0/2.0)*t144*(((t130*t139 + t144*(t194 + t199)) + (t145*t205 + t167*t176)) + ((t169*t202 + t207*vb[16]) + t209*vb[15])))) + (((1.0/2.0)*t145*(((t130*t150 + t144*t205) + (t145*(t194 + t226) + t169*t223)) + ((t227*t228 + t229*vb[14]) + t230*vb[13])) + (1.0/2.0)*t15*((((t10*t20 + t107*t114) + (t120*t154 + t15*(t106 + t153))) + ((t155*t21 + t156*vb[12]) + (t157*vb[11] + t158*vb[10]))) + t159*vb[9])) + ((1.0/2.0)*t167*(((t132*t167 + t133*vb[16]) + (t135*vb[15] + t144*t176)) + t169*t170) + (1.0/2.0)*t169*((((t144*t202 + t145*t223) + (t167*t170 + t169*(t199 + t226))) + ((t228*t247 + t248*vb[16]) + (t249*vb[15] + t250*vb[14]))) + t251*vb[13])))) + ((((1.0/2.0)*t182*((t182*p[63] + t183*p[64]) + t184*p[61]) + (1.0/2.0)*t183*((t182*p[64] + t183*p[65]) + t184*p[62])) + ((1.0/2.0)*t184*((t182*p[61] + t183*p[62]) + t184*p[60]) + (1.0/2.0)*t186*(((t166*t186 + t187*vb[18]) + (t237*t59 + t238*t88)) + t239*vb[17]))) + (((1.0/2.0)*t21*(((t10*t28 + t107*t119) + (t15*t155 + t177*t98)) + ((t178*vb[10] + t179*vb[9]) + t21*(t101 + t153))) + (1.0/2.0)*t228*(((t132*t228 + t133*vb[14]) + (t135*vb[13] + t145*t227)) + t169*t247)) + ((1.0/2.0)*t33*(((t33*(t50 + t58) + t44*t48) + (t59*t85 + t86*t87)) + t88*t97) + (1.0/2.0)*t48*((t166*t48 + t210*t88) + t33*t44)))))) + ((((((1.0/2.0)*t59*(((t165*t87 + t185*vb[18]) + (t186*t237 + t259*t88)) + ((t272*vb[17] + t33*t85) + t59*(t270 + t50))) + (1.0/2.0)*t87*((t165*t59 + t166*t87) + t33*t86)) + ((1.0/2.0)*t88*(((t186*t238 + t188*vb[18]) + (t210*t48 + t259*t59)) + ((t271*vb[17] + t33*t97) + t88*(t270 + t58))) + (1.0/2.0)*t98*((t107*t99 + t11*t98) + t177*t21))) + (((1.0/2.0)*p[18]*(t255*t255) + (1.0/2.0)*p[30]*(t236*t236)) + ((1.0/2.0)*p[42]*(t256*t256) + (1.0/2.0)*p[16]*((t255 + p[21])*(t255 + p[21]))))) + ((((1.0/2.0)*p[28]*((t236 + p[33])*(t236 + p[33])) + (1.0/2.0)*p[40]*((t256 + p[45])*(t256 + p[45]))) + ((1.0/2.0)*vb[9]*((t10*t2 + t11*vb[9]) + (t15*t159 + t179*t21)) + (1.0/2.0)*vb[10]*((t1*t10 + t11*vb[10]) + (t15*t158 + t178*t21)))) + (((1.0/2.0)*vb[11]*((t107*t125 + t11*vb[11]) + (t120*t2 + t15*t157)) + (1.0/2.0)*vb[12]*((t1*t120 + t107*t123) + (t11*vb[12] + t15*t156))) + ((1.0/2.0)*vb[13]*((t132*vb[13] + t135*t228) + (t145*t230 + t169*t251)) + (1.0/2.0)*vb[14]*((t132*vb[14] + t133*t228) + (t145*t229 + t169*t250)))))) + (((((1.0/2.0)*vb[15]*((t132*vb[15] + t135*t167) + (t144*t209 + t169*t249)) + (1.0/2.0)*vb[16]*((t132*vb[16] + t133*t167) + (t144*t207 + t169*t248))) + ((1.0/2.0)*vb[17]*(((t186*t239 + t192*vb[18]) + (t271*t88 + t272*t59)) + vb[17]*((t266 + t268) + t269)) + (1.0/2.0)*vb[18]*(((t185*t59 + t186*t187) + (t188*t88 + t192*vb[17])) + vb[18]*((t189 + t190) + t191)))) + (((1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4]) + (1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5])) + ((1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3]) + (1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2])))) + ((1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1]))));
    TV[1] = (1.0/2.0)*(((p[57]*(12.362363368326191*t152 + 485.51881851337106*t151) + p[58]*(12.362363368326191*t105 + 485.51881851337106*t104))/t100 + (p[77]*(12.362363368326191*t225 + 485.51881851337106*t224) + p[78]*(12.362363368326191*t198 + 485.51881851337106*t197))/t193) + ((p[90]*(x[30]*(19.50505235373857*x[31] + 10.939541389182766*x[30]) + x[31]*(185.20805640046819*x[31] + 19.50505235373857*x[30])) + p[92]*(x[30]*(1.3895627047255936*x[30] - 18.559824111706725*x[31]) + x[31]*(273.31304139900072*x[31] - 18.559824111706725*x[30]))) + p[94]*(x[30]*(0.033259274417830817*x[30] - 0.94522824203184619*x[31]) + x[31]*(26.997720713902144*x[31] - 0.94522824203184619*x[30])))/t57);
    return 0;
}

int boomsat_power(const double *restrict x, const double *restrict u, const double *restrict p, double *restrict P, double *restrict work)
{
    const double *vb = work + BOOMSAT_NWORK0_;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(u, BOOMSAT_NU) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    if (boomsat_vbar_(x, p, work)) return 2;
    P[0] = (((vb[6]*u[6] + vb[7]*u[7]) + (vb[8]*u[8] + u[3]*vb[3])) + ((u[4]*vb[4] + u[5]*vb[5]) + (u[0]*vb[0] + u[1]*vb[1]))) + u[2]*vb[2];
    return 0;
}

int boomsat_outputs(const double *restrict x, const double *restrict p, double *restrict y, double *restrict work)
{
    const double *vb = work + BOOMSAT_NWORK0_;
    if (!boomsat_finite_(x, BOOMSAT_NX) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    if (boomsat_vbar_(x, p, work)) return 2;
    double boomsat_sn[4], boomsat_cs[4];
    { const double boomsat_angles[4] = {x[11], x[10], x[9], 0.0};
      boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
    }
    const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
    const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
    const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
    const double t0 = vb[8]*(p[43] + p[41]);
    const double t1 = vb[7]*(p[31] + p[29]);
    const double t2 = vb[6]*(p[19] + p[17]);
    const double t3 = p[39]*p[35] - p[38]*p[36];
    const double t4 = boomsat_sn0;
    const double t5 = boomsat_cs0;
    const double t6 = t5*p[34] - t3*t4;
    const double t7 = p[40]*p[45];
    const double t8 = p[27]*p[23] - p[26]*p[24];
    const double t9 = boomsat_sn1;
    const double t10 = boomsat_cs1;
    const double t11 = t10*p[22] - t8*t9;
    const double t12 = p[28]*p[33];
    const double t13 = p[15]*p[11] - p[14]*p[12];
    const double t14 = boomsat_sn2;
    const double t15 = boomsat_cs2;
    const double t16 = t15*p[10] - t13*t14;
    const double t17 = p[16]*p[21];
    const double t18 = p[37]*p[36] - p[39]*p[34];
    const double t19 = t5*p[35] - t18*t4;
    const double t20 = p[25]*p[24] - p[27]*p[22];
    const double t21 = t10*p[23] - t20*t9;
    const double t22 = p[13]*p[12] - p[15]*p[10];
    const double t23 = t15*p[11] - t14*t22;
    const double t24 = p[26]*p[22] - p[25]*p[23];
    const double t25 = t10*p[24] - t24*t9;
    const double t26 = p[38]*p[34] - p[37]*p[35];
    const double t27 = t5*p[36] - t26*t4;
    const double t28 = p[14]*p[10] - p[13]*p[11];
    const double t29 = t15*p[12] - t14*t28;
    const double t30 = 1.0/p[76];
    const double t31 = p[72]*p[70] - p[73]*p[69];
    const double t32 = t30*t31;
    const double t33 = p[74]*p[69] - p[72]*p[71];
    const double t34 = t30*t33;
    const double t35 = p[73]*p[71] - p[74]*p[70];
    const double t36 = t30*t35;
    const double t37 = (t32*p[68] + t34*p[67]) + t36*p[66];
    const double t38 = (p[66]*p[72] + p[67]*p[73]) + p[68]*p[74];
    const double t39 = p[76]*p[75];
    const double t40 = 1.0*t39;
    const double t41 = t38*t40;
    const double t42 = t37*t41;
    const double t43 = t40*(t38*t38);
    const double t44 = t30*p[71];
    const double t45 = t30*p[70];
    const double t46 = t30*p[69];
    const double t47 = (t44*p[68] + t45*p[67]) + t46*p[66];
    const double t48 = p[75]*(p[76]*p[76]);
    const double t49 = (p[76]*p[76]*p[76]);
    const double t50 = (t40*(t47*t47) + 1.0*t47*t48) + 0.33333333333333331*t49*p[75];
    const double t51 = t43 + t50;
    const double t52 = t37*t40;
    const double t53 = 0.5*t48;
    const double t54 = -(t37*t53 + t47*t52);
    const double t55 = t36*t51 + t46*t54 - t42*p[72];
    const double t56 = t10*t8 + t9*p[22];
    const double t57 = (t56*t56);
    const double t58 = t13*t15 + t14*p[10];
    const double t59 = (t58*t58);
    const double t60 = (t6*t6);
    const double t61 = (t11*t11);
    const double t62 = (t16*t16);
    const double t63 = 1.0*t37*t38*p[75];
    const double t64 = -(t38*t53 + t41*t47);
    const double t65 = t40*(t37*t37);
    const double t66 = t50 + t65;
    const double t67 = t46*t64 + t66*p[72] - t35*t63;
    const double t68 = (p[25]*p[25]);
    const double t69 = 1.0/p[56];
    const double t70 = p[52]*p[50] - p[53]*p[49];
    const double t71 = t69*t70;
    const double t72 = p[54]*p[49] - p[52]*p[51];
    const double t73 = t69*t72;
    const double t74 = p[53]*p[51] - p[54]*p[50];
    const double t75 = t69*t74;
    const double t76 = (t71*p[48] + t73*p[47]) + t75*p[46];
    const double t77 = (p[46]*p[52] + p[47]*p[53]) + p[48]*p[54];
    const double t78 = p[56]*p[55];
    const double t79 = 1.0*t78;
    const double t80 = t77*t79;
    const double t81 = t76*t80;
    const double t82 = t79*(t77*t77);
    const double t83 = t69*p[51];
    const double t84 = t69*p[50];
    const double t85 = t69*p[49];
    const double t86 = (t83*p[48] + t84*p[47]) + t85*p[46];
    const double t87 = (p[56]*p[56]);
    const double t88 = t87*p[55];
    const double t89 = (p[56]*p[56]*p[56]);
    const double t90 = (t79*(t86*t86) + 1.0*t86*t88) + 0.33333333333333331*t89*p[55];
    const double t91 = t82 + t90;
    const double t92 = t79*t86;
    const double t93 = 0.5*t88;
    const double t94 = -(t76*t92 + t76*t93);
    const double t95 = t75*t91 + t85*t94 - t81*p[52];
    const double t96 = 1.0*t76*t77*p[55];
    const double t97 = -(t77*t93 + t80*t86);
    const double t98 = t69*t97;
    const double t99 = t79*(t76*t76);
    const double t100 = t90 + t99;
    const double t101 = t100*p[52] + t98*p[49] - t74*t96;
    const double t102 = t82 + t99;
    const double t103 = (t102*t85 + t75*t94) + t97*p[52];
    const double t104 = (p[37]*p[37]);
    const double t105 = t3*t5 + t4*p[34];
    const double t106 = (t105*t105);
    const double t107 = t43 + t65;
    const double t108 = t30*((t107*t46 + t36*t54) + t64*p[72]);
    const double t109 = (p[13]*p[13]);
    const double t110 = (p[79]*p[85] + p[80]*p[86]) + p[81]*p[87];
    const double t111 = (t110*t110);
    const double t112 = p[88]*p[93];
    const double t113 = 0.26666666666666661*t112;
    const double t114 = p[88]*p[91];
    const double t115 = 0.33333333333333343*t114;
    const double t116 = p[88]*p[89];
    const double t117 = 0.39999999999999997*t116;
    const double t118 = (t111*t113 + t111*t115) + t111*t117;
    const double t119 = 1.0/p[88];
    const double t120 = t119*p[83];
    const double t121 = t119*p[84];
    const double t122 = t119*p[82];
    const double t123 = (t120*p[80] + t121*p[81]) + t122*p[79];
    const double t124 = (t123*t123);
    const double t125 = (p[88]*p[88]);
    const double t126 = t125*p[93];
    const double t127 = t125*p[91];
    const double t128 = t125*p[89];
    const double t129 = (p[88]*p[88]*p[88]);
    const double t130 = (((t113*t124 + t115*t124) + (t117*t124 + 0.021333333333333329*t129*p[89])) + ((0.15999999999999998*t123*t128 + 0.37777777777777788*t123*t127) + (0.20187654320987652*t129*p[93] + 0.11012345679012349*t129*p[91]))) + 0.46222222222222215*t123*t126;
    const double t131 = t118 + t130;
    const double t132 = t119*(p[86]*p[84] - p[87]*p[83]);
    const double t133 = t119*(p[85]*p[83] - p[86]*p[82]);
    const double t134 = t119*(p[87]*p[82] - p[85]*p[84]);
    const double t135 = (t132*p[79] + t133*p[81]) + t134*p[80];
    const double t136 = t113*t123;
    const double t137 = t117*t135;
    const double t138 = 0.23111111111111107*t126;
    const double t139 = 0.18888888888888894*t127;
    const double t140 = t115*t135;
    const double t141 = 0.079999999999999988*t128;
    const double t142 = -(((t123*t137 + t123*t140) + (t135*t136 + t135*t138)) + (t135*t139 + t135*t141));
    const double t143 = t110*t113;
    const double t144 = -((t110*t137 + t110*t140) + t135*t143);
    const double t145 = (t122*t142 + t131*t132) + t144*p[85];
    const double t146 = -(p[48] + p[51]);
    const double t147 = p[47] + p[50];
    const double t148 = t115*t123;
    const double t149 = t110*t117;
    const double t150 = -(((t110*t136 + t110*t138) + (t110*t139 + t110*t141)) + (t110*t148 + t123*t149));
    const double t151 = (t135*t135);
    const double t152 = (t113*t151 + t115*t151) + t117*t151;
    const double t153 = t130 + t152;
    const double t154 = (t122*t150 + t132*t144) + t153*p[85];
    const double t155 = t118 + t152;
    const double t156 = (t122*t155 + t132*t142) + t150*p[85];
    const double t157 = t11*t21;
    const double t158 = t14*p[11] + t15*t22;
    const double t159 = t158*t58;
    const double t160 = -(p[46] + p[49]);
    const double t161 = p[13]*p[14];
    const double t162 = p[43]*p[38];
    const double t163 = t16*t23;
    const double t164 = t19*t6;
    const double t165 = p[41]*p[37];
    const double t166 = t10*t20 + t9*p[23];
    const double t167 = t166*t56;
    const double t168 = t18*t5 + t4*p[35];
    const double t169 = t105*t168;
    const double t170 = p[25]*p[26];
    const double t171 = t27*t6;
    const double t172 = t16*t29;
    const double t173 = t26*t5 + t4*p[36];
    const double t174 = t105*t173;
    const double t175 = p[25]*p[27];
    const double t176 = t11*t25;
    const double t177 = p[13]*p[15];
    const double t178 = p[46] + p[49];
    const double t179 = t14*p[12] + t15*t28;
    const double t180 = t179*t58;
    const double t181 = t10*t24 + t9*p[24];
    const double t182 = t181*t56;
    const double t183 = (p[26]*p[26]);
    const double t184 = (t21*t21);
    const double t185 = (t19*t19);
    const double t186 = (t120*t142 + t131*t134) + t144*p[86];
    const double t187 = (t23*t23);
    const double t188 = (p[14]*p[14]);
    const double t189 = (p[38]*p[38]);
    const double t190 = (t166*t166);
    const double t191 = (t168*t168);
    const double t192 = (t102*t84 + t73*t94) + t97*p[53];
    const double t193 = t34*t51 + t45*t54 - t42*p[73];
    const double t194 = (t158*t158);
    const double t195 = p[48] + p[51];
    const double t196 = (t120*t155 + t134*t142) + t150*p[86];
    const double t197 = t100*p[53] + t98*p[50] - t72*t96;
    const double t198 = t45*t64 + t66*p[73] - t33*t63;
    const double t199 = (t120*t150 + t134*t144) + t153*p[86];
    const double t200 = t73*t91 + t84*t94 - t81*p[53];
    const double t201 = (t107*t45 + t34*t54) + t64*p[73];
    const double t202 = t23*t29;
    const double t203 = p[26]*p[27];
    const double t204 = t166*t181;
    const double t205 = -(p[47] + p[50]);
    const double t206 = t21*t25;
    const double t207 = p[14]*p[15];
    const double t208 = t168*t173;
    const double t209 = t158*t179;
    const double t210 = t19*t27;
    const double t211 = (p[39]*p[39]);
    const double t212 = (p[27]*p[27]);
    const double t213 = (t29*t29);
    const double t214 = (t25*t25);
    const double t215 = (t179*t179);
    const double t216 = (p[15]*p[15]);
    const double t217 = (t27*t27);
    const double t218 = (t173*t173);
    const double t219 = (t181*t181);
    const double t220 = (x[24]*x[24]);
    const double t221 = (x[25]*x[25]);
    const double t222 = (x[22]*x[22]);
    const double t223 = (x[23]*x[23]);
    const double t224 = (1.0/2.0)*(p[57]*(12.362363368326191*t222 + 485.51881851337106*t223) + p[58]*(12.362363368326191*t220 + 485.51881851337106*t221))/t89;
    const double t225 = (x[28]*x[28]);
    const double t226 = (x[29]*x[29]);
    const double t227 = (x[26]*x[26]);
    const double t228 = (x[27]*x[27]);
    const double t229 = (1.0/2.0)*(p[77]*(12.362363368326191*t227 + 485.51881851337106*t228) + p[78]*(12.362363368326191*t225 + 485.51881851337106*t226))/t49;
    const double t230 = (1.0/2.0)*((p[90]*(x[30]*(19.50505235373857*x[31] + 10.939541389182766*x[30]) + x[31]*(185.20805640046819*x[31] + 19.50505235373857*x[30])) + p[92]*(x[30]*(1.3895627047255936*x[30] - 18.559824111706725*x[31]) + x[31]*(273.31304139900072*x[31] - 18.559824111706725*x[30]))) + p[94]*(x[30]*(0.033259274417830817*x[30] - 0.94522824203184619*x[31]) + x[31]*(26.997720713902144*x[31] - 0.94522824203184619*x[30])))/t129;
    const double t231 = 2*(x[22] - x[23]);
    const double t232 = 2*(x[24] - x[25]);
    const double t233 = (t19*vb[1] + t27*vb[2]) + t6*vb[0];
    const double t234 = t233 + p[45];
    const double t235 = (t16*vb[0] + t23*vb[1]) + t29*vb[2];
    const double t236 = t235 + p[21];
    const double t237 = 0.43393589511071928*t39;
    const double t238 = 0.78299175603962579*t39;
    const double t239 = (t32*vb[5] + t34*vb[4]) + t36*vb[3];
    const double t240 = (t44*vb[2] + t45*vb[1]) + t46*vb[0];
    const double t241 = t237*x[29];
    const double t242 = t238*x[28];
    const double t243 = -((t241 + t242) + t41);
    const double t244 = t40*t47;
    const double t245 = t244 + t53;
    const double t246 = (p[72]*vb[0] + p[73]*vb[1]) + p[74]*vb[2];
    const double t247 = t40*x[28];
    const double t248 = -(t247 + t238*t38);
    const double t249 = t238*t47;
    const double t250 = 0.56882574370991079*t48;
    const double t251 = t249 + t250;
    const double t252 = (p[52]*vb[3] + p[53]*vb[4]) + p[54]*vb[5];
    const double t253 = 0.78299175603962579*t78;
    const double t254 = t253*t76 + t79*x[22];
    const double t255 = (t83*vb[2] + t84*vb[1]) + t85*vb[0];
    const double t256 = (t71*vb[2] + t73*vb[1]) + t75*vb[0];
    const double t257 = t253*t86;
    const double t258 = 0.56882574370991079*t88;
    const double t259 = -(t257 + t258);
    const double t260 = (1.0/2.0)*(((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2]))*((vb[8] + p[37]*vb[0]) + (p[38]*vb[1] + p[39]*vb[2])));
    const double t261 = 2*(vb[9] - vb[10]);
    const double t262 = (t147 + t231*t73) + t232*p[53];
    const double t263 = (t178 + t231*t75) + t232*p[52];
    const double t264 = 2*(vb[11] - vb[12]);
    const double t265 = (1.0/2.0)*p[59];
    const double t266 = 1.5659835120792516*t39;
    const double t267 = 0.86787179022143857*t39;
    const double t268 = (t227*t40 + t228*t40) + (t266*t37*x[26] + t267*t37*x[27]);
    const double t269 = (t225*t40 + t226*t40) + (t266*t38*x[28] + t267*t38*x[29]);
    const double t270 = t237*t47;
    const double t271 = t238*x[26];
    const double t272 = 0.090766786886386966*t48;
    const double t273 = t54 - ((t250*x[26] + t270*x[27]) + (t271*t47 + t272*x[27]));
    const double t274 = (t32*vb[2] + t34*vb[1]) + t36*vb[0];
    const double t275 = t40*x[27];
    const double t276 = t275 + t237*t37;
    const double t277 = t64 - ((t242*t47 + t250*x[28]) + (t270*x[29] + t272*x[29]));
    const double t278 = t238*t37 + t40*x[26];
    const double t279 = t237*x[27];
    const double t280 = (t271 + t279) + t52;
    const double t281 = (p[72]*vb[3] + p[73]*vb[4]) + p[74]*vb[5];
    const double t282 = -(t237*t38 + t40*x[29]);
    const double t283 = (1.0/2.0)*(((t105*vb[0] + t168*vb[1]) + t173*vb[2])*((t105*vb[0] + t168*vb[1]) + t173*vb[2]));
    const double t284 = (1.0/2.0)*(((t166*vb[1] + t181*vb[2]) + t56*vb[0])*((t166*vb[1] + t181*vb[2]) + t56*vb[0]));
    const double t285 = 0.86787179022143857*t78;
    const double t286 = 1.5659835120792516*t78;
    const double t287 = (t220*t79 + t221*t79) + (t285*t77*x[25] + t286*t77*x[24]);
    const double t288 = 0.43393589511071928*t78;
    const double t289 = t288*t86;
    const double t290 = t253*x[22];
    const double t291 = 0.090766786886386966*t88;
    const double t292 = t94 - ((t258*x[22] + t289*x[23]) + (t290*t86 + t291*x[23]));
    const double t293 = t288*x[25];
    const double t294 = t253*x[24];
    const double t295 = (t293 + t294) + t80;
    const double t296 = (t83*vb[5] + t84*vb[4]) + t85*vb[3];
    const double t297 = t288*x[23];
    const double t298 = t79*x[25];
    const double t299 = t79*x[24];
    const double t300 = -(((t81 + t290*t77) + (t293*t76 + t294*t76)) + ((t297*t77 + t298*x[23]) + t299*x[22]));
    const double t301 = (p[52]*vb[0] + p[53]*vb[1]) + p[54]*vb[2];
    const double t302 = -(t92 + t93);
    const double t303 = -(t289 + t291);
    const double t304 = (t71*vb[5] + t73*vb[4]) + t75*vb[3];
    const double t305 = -(t299 + t253*t77);
    const double t306 = t257 + t258;
    const double t307 = (t195 + t231*t71) + t232*p[54];
    const double t308 = (1.0/2.0)*(((t158*vb[1] + t179*vb[2]) + t58*vb[0])*((t158*vb[1] + t179*vb[2]) + t58*vb[0]));
    const double t309 = -((t293 + t294) + t80);
    const double t310 = t92 + t93;
    const double t311 = -(t298 + t288*t77);
    const double t312 = t289 + t291;
    const double t313 = -(((t42 + t241*t37) + (t242*t37 + t247*x[26])) + ((t271*t38 + t275*x[29]) + t279*t38));
    const double t314 = (t44*vb[5] + t45*vb[4]) + t46*vb[3];
    const double t315 = (t241 + t242) + t41;
    const double t316 = -(t244 + t53);
    const double t317 = -(t270 + t272);
    const double t318 = -(t249 + t250);
    const double t319 = (1.0/2.0)*(((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2]))*((vb[6] + p[13]*vb[0]) + (p[14]*vb[1] + p[15]*vb[2])));
    const double t320 = t288*t76 + t79*x[23];
    const double t321 = (t132*vb[3] + t133*vb[5]) + t134*vb[4];
    const double t322 = t110*t115;
    const double t323 = -((t143 + t149) + t322);
    const double t324 = (t120*vb[1] + t121*vb[2]) + t122*vb[0];
    const double t325 = (t113 + t115) + t117;
    const double t326 = t117*t123;
    const double t327 = ((t136 + t138) + (t139 + t141)) + (t148 + t326);
    const double t328 = (p[85]*vb[0] + p[86]*vb[1]) + p[87]*vb[2];
    const double t329 = 0.20196791196859923*t112;
    const double t330 = 0.38526225334058589*t114;
    const double t331 = 0.25064155373873259*t116;
    const double t332 = t330 + t331 - t329;
    const double t333 = 0.43570934618578133*t112;
    const double t334 = 0.28257270525713329*t114;
    const double t335 = 0.064709704596711118*t116;
    const double t336 = (t333 + t334) + t335;
    const double t337 = (2.7530109693450697*vb[11] - 9.5615568204232684*vb[12])/t87;
    const double t338 = t69*(2.7530109693450697*vb[9] - 9.5615568204232684*vb[10]);
    const double t339 = vb[1] + t338*p[53] - t337*t72;
    const double t340 = vb[2] + t338*p[54] - t337*t70;
    const double t341 = vb[0] + t338*p[52] - t337*t74;
    const double t342 = (t143 + t149) + t322;
    const double t343 = (t132*vb[0] + t133*vb[2]) + t134*vb[1];
    const double t344 = (t120*vb[4] + t121*vb[5]) + t122*vb[3];
    const double t345 = t330*x[31];
    const double t346 = t334*x[30];
    const double t347 = t113*t135;
    const double t348 = t331*x[31];
    const double t349 = t335*x[30];
    const double t350 = t333*x[30];
    const double t351 = t329*x[31];
    const double t352 = t351 - (((t137 + t140) + (t345 + t346)) + ((t347 + t348) + (t349 + t350)));
    const double t353 = (1.0/2.0)*(((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2]))*((vb[7] + p[25]*vb[0]) + (p[26]*vb[1] + p[27]*vb[2])));
    const double t354 = (t11*vb[0] + t21*vb[1]) + t25*vb[2];
    const double t355 = t354 + p[33];
    const double t356 = t123*t330;
    const double t357 = 0.18939852668446247*t126;
    const double t358 = 0.38194212517728393*t126;
    const double t359 = t123*t331;
    const double t360 = 0.20921142635154705*t127;
    const double t361 = 0.16767590088262693*t127;
    const double t362 = 0.070953887219302389*t128;
    const double t363 = 0.019207717649999852*t128;
    const double t364 = t123*t335;
    const double t365 = (t142 + t123*t351) + t357*x[31] - ((((t123*t346 + t123*t350) + (t356*x[31] + t358*x[30])) + ((t359*x[31] + t360*x[31]) + (t361*x[30] + t362*x[31]))) + (t363*x[30] + t364*x[30]));
    const double t366 = -(((t136 + t138) + (t139 + t141)) + (t148 + t326));
    const double t367 = (p[85]*vb[3] + p[86]*vb[4]) + p[87]*vb[5];
    const double t368 = t110*t333;
    const double t369 = t110*t331;
    const double t370 = t110*t335;
    const double t371 = t144 + t110*t351 - (((t110*t345 + t110*t346) + (t368*x[30] + t369*x[31])) + t370*x[30]);
    const double t372 = t135*x[30];
    const double t373 = t135*x[31];
    const double t374 = (x[31]*x[31]);
    const double t375 = 0.47729841543818502*t114;
    const double t376 = 0.23914381755326003*t116;
    const double t377 = x[30]*x[31];
    const double t378 = (x[30]*x[30]);
    const double t379 = 0.25803802592697456*t114;
    const double t380 = 0.28355776700855495*t112;
    const double t381 = 0.018201919245057797*t116;
    const double t382 = 0.72376005482796768*t112;
    const double t383 = (((t374*t375 + t374*t376) + (t374*t380 + t378*t379)) + ((t378*t381 + t378*t382) + (0.13065529613994337*t116*t377 + 0.56514541051426659*t114*t372))) + (((0.60799151431152354*t114*t377 + 0.50128310747746518*t116*t373) + (0.12941940919342224*t116*t372 + 0.77052450668117178*t114*t373)) + 0.87141869237156266*t112*t372) - (0.73864681045146696*t112*t377 + 0.40393582393719846*t112*t373);
    const double t384 = ((t137 + t140) + (t345 + t346)) + ((t347 + t348) + (t349 + t350)) - t351;
    const double t385 = t110*t329 - (t369 + t110*t330);
    const double t386 = -((t368 + t370) + t110*t334);
    const double t387 = t270 + t272;
    const double t388 = ((t358 + t361) + (t363 + t364)) + (t123*t333 + t123*t334);
    const double t389 = 0.065327648069971683*t116 + 0.30399575715576177*t114 - 0.36932340522573348*t112;
    const double t390 = (t356 + t359) + (t360 + t362) - (t357 + t123*t329);
    const double t391 = t76*t79;
    const double t392 = -((t290 + t297) + t391);
    const double t393 = (t290 + t297) + t391;
    const double t394 = t97 - ((t258*x[24] + t289*x[25]) + (t291*x[25] + t294*t86));
    const double t395 = (t222*t79 + t223*t79) + (t285*t76*x[23] + t286*t76*x[22]);
    const double t396 = -((t271 + t279) + t52);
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
    y[16] = ((t0*p[37] + t1*p[25]) + (t11*t12 + t16*t17)) + (t2*p[13] + t6*t7);
    y[17] = ((t0*p[38] + t1*p[26]) + (t12*t21 + t17*t23)) + (t19*t7 + t2*p[14]);
    y[18] = ((t0*p[39] + t1*p[27]) + (t12*t25 + t17*t29)) + (t2*p[15] + t27*t7);
    y[19] = ((((p[4] + p[60]) + (t101*p[52] + t103*t85)) + ((t104*p[43] + t104*p[41]) + (t106*p[44] + t106*p[41]))) + (((t108*p[69] + t109*p[19]) + (t109*p[17] + t122*t156)) + ((t132*t145 + t154*p[85]) + (t36*t55 + t57*p[32])))) + ((((t57*p[29] + t59*p[20]) + (t59*p[17] + t60*p[42])) + ((t60*p[40] + t61*p[30]) + (t61*p[28] + t62*p[18]))) + (((t62*p[16] + t67*p[72]) + (t68*p[31] + t68*p[29])) + ((t75*t95 + p[59]*(t146*t146)) + p[59]*(t147*t147))));
    y[20] = ((((p[5] + p[61]) + (t101*p[53] + t103*t84)) + ((t108*p[70] + t120*t156) + (t134*t145 + t154*p[86]))) + (((t157*p[30] + t157*p[28]) + (t159*p[20] + t159*p[17])) + ((t161*p[19] + t161*p[17]) + (t162*p[37] + t163*p[18])))) + ((((t163*p[16] + t164*p[42]) + (t164*p[40] + t165*p[38])) + ((t167*p[32] + t167*p[29]) + (t169*p[44] + t169*p[41]))) + (((t170*p[31] + t170*p[29]) + (t34*t55 + t67*p[73])) + (t73*t95 + t147*t160*p[59])));
    y[21] = ((((p[6] + p[62]) + (t101*p[54] + t103*t83)) + ((t108*p[71] + t121*t156) + (t133*t145 + t154*p[87]))) + (((t165*p[39] + t171*p[42]) + (t171*p[40] + t172*p[18])) + ((t172*p[16] + t174*p[44]) + (t174*p[41] + t175*p[31])))) + ((((t175*p[29] + t176*p[30]) + (t176*p[28] + t177*p[19])) + ((t177*p[17] + t180*p[20]) + (t180*p[17] + t182*p[32]))) + (((t182*p[29] + t32*t55) + (t67*p[74] + t71*t95)) + (t146*t178*p[59] + p[43]*p[37]*p[39])));
    y[22] = ((((p[7] + p[63]) + (t120*t196 + t134*t186)) + ((t183*p[31] + t183*p[29]) + (t184*p[30] + t184*p[28]))) + (((t185*p[42] + t185*p[40]) + (t187*p[18] + t187*p[16])) + ((t188*p[19] + t188*p[17]) + (t189*p[43] + t189*p[41])))) + ((((t190*p[32] + t190*p[29]) + (t191*p[44] + t191*p[41])) + ((t192*t84 + t193*t34) + (t194*p[20] + t194*p[17]))) + (((t197*p[53] + t198*p[73]) + (t199*p[86] + t200*t73)) + ((t201*t45 + p[59]*(t160*t160)) + p[59]*(t195*t195))));
    y[23] = ((((p[8] + p[64]) + (t121*t196 + t133*t186)) + ((t162*p[39] + t192*t83) + (t193*t32 + t197*p[54]))) + (((t198*p[74] + t199*p[87]) + (t200*t71 + t201*t44)) + ((t202*p[18] + t202*p[16]) + (t203*p[31] + t203*p[29])))) + ((((t204*p[32] + t204*p[29]) + (t206*p[30] + t206*p[28])) + ((t207*p[19] + t207*p[17]) + (t208*p[44] + t208*p[41]))) + (((t209*p[20] + t209*p[17]) + (t210*p[42] + t210*p[40])) + (t195*t205*p[59] + p[41]*p[38]*p[39])));
    y[24] = ((((p[9] + p[65]) + (t121*((t121*t155 + t133*t142) + t150*p[87]) + t133*((t121*t142 + t131*t133) + t144*p[87]))) + ((t211*p[43] + t211*p[41]) + (t212*p[31] + t212*p[29]))) + (((t213*p[18] + t213*p[16]) + (t214*p[30] + t214*p[28])) + ((t215*p[20] + t215*p[17]) + (t216*p[19] + t216*p[17])))) + ((((t217*p[42] + t217*p[40]) + (t218*p[44] + t218*p[41])) + ((t219*p[32] + t219*p[29]) + (t32*(t32*t51 + t44*t54 - t42*p[74]) + t44*((t107*t44 + t32*t54) + t64*p[74])))) + (((t71*(t71*t91 + t83*t94 - t81*p[54]) + t83*((t102*t83 + t71*t94) + t97*p[54])) + (p[59]*(t178*t178) + p[59]*(t205*t205))) + ((p[54]*(t100*p[54] + t98*p[51] - t70*t96) + p[74]*(t44*t64 + t66*p[74] - t31*t63)) + p[87]*((t121*t150 + t133*t144) + t153*p[87]))));
    y[25] = t224;
    y[26] = t229;
    y[27] = t230;
    y[28] = t231;
    y[29] = 2*(x[26] - x[27]);
    y[30] = 2*(x[30] - x[31]);
    y[31] = t232;
    y[32] = 2*(x[28] - x[29]);
    y[33] = (((((t224 + t229) + (t230 + t260*p[43])) + ((t260*p[41] + t265*(((vb[3] + t261*t75) + (t264*p[52] + t307*vb[1]) - t262*vb[2])*((vb[3] + t261*t75) + (t264*p[52] + t307*vb[1]) - t262*vb[2]))) + (t265*(((vb[4] + t261*t73) + (t263*vb[2] + t264*p[53]) - t307*vb[0])*((vb[4] + t261*t73) + (t263*vb[2] + t264*p[53]) - t307*vb[0])) + t265*(((vb[5] + t261*t71) + (t262*vb[0] + t264*p[54]) - t263*vb[1])*((vb[5] + t261*t71) + (t262*vb[0] + t264*p[54]) - t263*vb[1]))))) + (((t283*p[44] + t283*p[41]) + (t284*p[32] + t284*p[29])) + ((t308*p[20] + t308*p[17]) + (t319*p[19] + t319*p[17])))) + ((((t353*p[31] + t353*p[29]) + ((1.0/2.0)*t239*(((t237*vb[14] + t238*vb[13]) + (t239*t40 + t240*t243)) + t245*t246) + (1.0/2.0)*t240*((((t239*t243 + t240*((t107 + t268) + t269)) + (t246*t277 + t248*vb[13])) + ((t273*t274 + t276*vb[16]) + (t278*vb[15] + t280*t281))) + t282*vb[14]))) + (((1.0/2.0)*t246*(((t239*t245 + t240*t277) + (t246*(t268 + t66) + t251*vb[13])) + ((t274*t313 + t314*t396) + t387*vb[14])) + (1.0/2.0)*t252*(((t252*t79 + t253*vb[11]) + (t255*t393 + t256*t302)) + t288*vb[12])) + ((1.0/2.0)*t255*((((t252*t393 + t254*vb[11]) + (t255*((t102 + t287) + t395) + t256*t292)) + ((t301*t394 + t304*t309) + (t305*vb[9] + t311*vb[10]))) + t320*vb[12]) + (1.0/2.0)*t256*(((t252*t302 + t255*t292) + (t256*(t287 + t91) + t259*vb[11])) + ((t295*t296 + t300*t301) + t303*vb[12]))))) + ((((1.0/2.0)*t274*(((t240*t273 + t246*t313) + (t274*(t269 + t51) + t281*t316)) + ((t314*t315 + t317*vb[16]) + t318*vb[15])) + (1.0/2.0)*t281*(((t237*vb[16] + t238*vb[15]) + (t240*t280 + t274*t316)) + t281*t40)) + ((1.0/2.0)*t296*((t256*t295 + t296*t79) + t301*t392) + (1.0/2.0)*t301*(((t255*t394 + t256*t300) + (t296*t392 + t301*(t100 + t395))) + ((t304*t310 + t306*vb[9]) + t312*vb[10])))) + (((1.0/2.0)*t304*(((t253*vb[9] + t255*t309) + (t288*vb[10] + t301*t310)) + t304*t79) + (1.0/2.0)*t314*((t246*t396 + t274*t315) + t314*t40)) + ((1.0/2.0)*t321*(((t321*t325 + t323*t324) + (t327*t328 + t332*vb[18])) + t336*vb[17]) + (1.0/2.0)*t324*(((t150*t328 + t321*t323) + (t324*(t155 + t383) + t343*t365)) + ((t367*t384 + t385*vb[18]) + t386*vb[17]))))))) + ((((((1.0/2.0)*t328*(((t150*t324 + t321*t327) + (t328*(t153 + t383) + t343*t371)) + ((t344*t352 + t388*vb[17]) + t390*vb[18])) + (1.0/2.0)*t339*((t339*p[63] + t340*p[64]) + t341*p[61])) + ((1.0/2.0)*t340*((t339*p[64] + t340*p[65]) + t341*p[62]) + (1.0/2.0)*t341*((t339*p[61] + t340*p[62]) + t341*p[60]))) + (((1.0/2.0)*t343*(((t131*t343 + t324*t365) + (t328*t371 + t342*t344)) + t366*t367) + (1.0/2.0)*t344*((t325*t344 + t328*t352) + t342*t343)) + ((1.0/2.0)*t367*((t324*t384 + t325*t367) + t343*t366) + (1.0/2.0)*p[18]*(t235*t235)))) + ((((1.0/2.0)*p[30]*(t354*t354) + (1.0/2.0)*p[42]*(t233*t233)) + ((1.0/2.0)*p[16]*(t236*t236) + (1.0/2.0)*p[28]*(t355*t355))) + (((1.0/2.0)*p[40]*(t234*t234) + (1.0/2.0)*vb[9]*((t253*t304 + t255*t305) + (t301*t306 + t79*vb[9]))) + ((1.0/2.0)*vb[10]*((t255*t311 + t288*t304) + (t301*t312 + t79*vb[10])) + (1.0/2.0)*vb[11]*((t252*t253 + t254*t255) + (t256*t259 + t79*vb[11])))))) + (((((1.0/2.0)*vb[12]*((t252*t288 + t255*t320) + (t256*t303 + t79*vb[12])) + (1.0/2.0)*vb[13]*((t238*t239 + t240*t248) + (t246*t251 + t40*vb[13]))) + ((1.0/2.0)*vb[14]*((t237*t239 + t240*t282) + (t246*t387 + t40*vb[14])) + (1.0/2.0)*vb[15]*((t238*t281 + t240*t278) + (t274*t318 + t40*vb[15])))) + (((1.0/2.0)*vb[16]*((t237*t281 + t240*t276) + (t274*t317 + t40*vb[16])) + (1.0/2.0)*vb[17]*(((t321*t336 + t324*t386) + (t328*t388 + t389*vb[18])) + vb[17]*((t379 + t381) + t382))) + ((1.0/2.0)*vb[18]*(((t321*t332 + t324*t385) + (t328*t390 + t389*vb[17])) + vb[18]*((t375 + t376) + t380)) + (1.0/2.0)*vb[0]*((p[4]*vb[0] + p[5]*vb[1]) + (p[6]*vb[2] + p[2]*vb[5]) - p[3]*vb[4])))) + ((((1.0/2.0)*vb[1]*((p[5]*vb[0] + p[7]*vb[1]) + (p[8]*vb[2] + p[3]*vb[3]) - p[1]*vb[5]) + (1.0/2.0)*vb[2]*((p[6]*vb[0] + p[8]*vb[1]) + (p[9]*vb[2] + p[1]*vb[4]) - p[2]*vb[3])) + ((1.0/2.0)*vb[3]*(p[3]*vb[1] + p[0]*vb[3] - p[2]*vb[2]) + (1.0/2.0)*vb[4]*(p[1]*vb[2] + p[0]*vb[4] - p[3]*vb[0]))) + (1.0/2.0)*vb[5]*(p[2]*vb[0] + p[0]*vb[5] - p[1]*vb[1])))) - ((t12*t355 + t17*t236) + t234*t7);
    return 0;
}


/* ------------------------------------------------------------------ C API completion
 * momenta, p0, initial state from velocities, the exact Jacobians and their patterns */

const int boomsat_momentum_state[BOOMSAT_NV] = {
    0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17, 18,
    19, 20, 21
};

/* 1 if the configuration entries of x (all but the momenta) are finite */
static int boomsat_config_finite_(const double *restrict x)
{
    return ((((((x[9]*0.0 + x[10]*0.0) + (x[11]*0.0 + x[22]*0.0)) + ((x[23]*0.0 + x[24]*0.0) + (x[25]*0.0 + x[26]*0.0))) + (((x[27]*0.0 + x[28]*0.0) + (x[29]*0.0 + x[30]*0.0)) + ((x[31]*0.0 + x[32]*0.0) + (x[33]*0.0 + x[34]*0.0)))) + x[35]*0.0)) == 0.0;
}

int boomsat_p0(const double *restrict x, const double *restrict p, double *restrict p0, double *restrict work)
{
    (void)work;
    if (!boomsat_config_finite_(x) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    {
        double boomsat_sn[4], boomsat_cs[4];
        { const double boomsat_angles[4] = {x[11], x[10], x[9], 0.0};
          boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
        }
        const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
        const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
        const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
        const double t0 = boomsat_sn0;
        const double t1 = boomsat_cs0;
        const double t2 = p[40]*p[45];
        const double t3 = boomsat_sn1;
        const double t4 = boomsat_cs1;
        const double t5 = p[28]*p[33];
        const double t6 = boomsat_sn2;
        const double t7 = boomsat_cs2;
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
        p0[15] = 0;
        p0[16] = 0;
        p0[17] = 0;
        p0[18] = 0;
    }
    return 0;
}

int boomsat_momenta(const double *restrict x, const double *restrict vbar, const double *restrict p, double *restrict pbar, double *restrict work)
{
    const double *L = work;
    if (!boomsat_config_finite_(x) || !boomsat_finite_(vbar, BOOMSAT_NV) || !boomsat_finite_(p, BOOMSAT_NP)) return 1;
    boomsat_phi_blocks_(x, p, work);
    if (!boomsat_finite_(L, BOOMSAT_NSLOT_)) return BOOMSAT_ERR_NONFINITE_RESULT;
    {
        double boomsat_sn[4], boomsat_cs[4];
        { const double boomsat_angles[4] = {x[11], x[10], x[9], 0.0};
          boomsat_sincos4_(boomsat_angles + 0, boomsat_sn + 0, boomsat_cs + 0);
        }
        const double boomsat_sn0 = boomsat_sn[0], boomsat_cs0 = boomsat_cs[0];
        const double boomsat_sn1 = boomsat_sn[1], boomsat_cs1 = boomsat_cs[1];
        const double boomsat_sn2 = boomsat_sn[2], boomsat_cs2 = boomsat_cs[2];
        const double t0 = boomsat_sn0;
        const double t1 = boomsat_cs0;
        const double t2 = p[40]*p[45];
        const double t3 = boomsat_sn1;
        const double t4 = boomsat_cs1;
        const double t5 = p[28]*p[33];
        const double t6 = boomsat_sn2;
        const double t7 = boomsat_cs2;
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
        pbar[15] = 0;
        pbar[16] = 0;
        pbar[17] = 0;
        pbar[18] = 0;
    }
    pbar[0] += (((((L[1]*vbar[6] + L[5]*vbar[7]) + (L[9]*vbar[8] + L[19]*vbar[9])) + ((L[28]*vbar[10] + L[36]*vbar[11]) + (L[43]*vbar[12] + L[50]*vbar[13]))) + (((L[57]*vbar[14] + L[64]*vbar[15]) + (L[71]*vbar[16] + L[79]*vbar[17])) + ((L[86]*vbar[18] + L[92]*vbar[3]) + (L[97]*vbar[4] + L[101]*vbar[5])))) + ((L[104]*vbar[0] + L[105]*vbar[1]) + L[106]*vbar[2]));
    pbar[1] += (((((L[2]*vbar[6] + L[6]*vbar[7]) + (L[10]*vbar[8] + L[20]*vbar[9])) + ((L[29]*vbar[10] + L[37]*vbar[11]) + (L[44]*vbar[12] + L[51]*vbar[13]))) + (((L[58]*vbar[14] + L[65]*vbar[15]) + (L[72]*vbar[16] + L[80]*vbar[17])) + ((L[87]*vbar[18] + L[93]*vbar[3]) + (L[98]*vbar[4] + L[102]*vbar[5])))) + ((L[105]*vbar[0] + L[107]*vbar[1]) + L[108]*vbar[2]));
    pbar[2] += (((((L[3]*vbar[6] + L[7]*vbar[7]) + (L[11]*vbar[8] + L[21]*vbar[9])) + ((L[30]*vbar[10] + L[38]*vbar[11]) + (L[45]*vbar[12] + L[52]*vbar[13]))) + (((L[59]*vbar[14] + L[66]*vbar[15]) + (L[73]*vbar[16] + L[81]*vbar[17])) + ((L[88]*vbar[18] + L[94]*vbar[3]) + (L[99]*vbar[4] + L[103]*vbar[5])))) + ((L[106]*vbar[0] + L[108]*vbar[1]) + L[109]*vbar[2]));
    pbar[3] += ((((L[16]*vbar[9] + L[25]*vbar[10]) + (L[33]*vbar[11] + L[40]*vbar[12])) + ((L[47]*vbar[13] + L[54]*vbar[14]) + (L[61]*vbar[15] + L[68]*vbar[16]))) + (((L[76]*vbar[17] + L[83]*vbar[18]) + (L[89]*vbar[3] + L[90]*vbar[4])) + ((L[91]*vbar[5] + L[92]*vbar[0]) + (L[93]*vbar[1] + L[94]*vbar[2]))));
    pbar[4] += ((((L[17]*vbar[9] + L[26]*vbar[10]) + (L[34]*vbar[11] + L[41]*vbar[12])) + ((L[48]*vbar[13] + L[55]*vbar[14]) + (L[62]*vbar[15] + L[69]*vbar[16]))) + (((L[77]*vbar[17] + L[84]*vbar[18]) + (L[90]*vbar[3] + L[95]*vbar[4])) + ((L[96]*vbar[5] + L[97]*vbar[0]) + (L[98]*vbar[1] + L[99]*vbar[2]))));
    pbar[5] += ((((L[18]*vbar[9] + L[27]*vbar[10]) + (L[35]*vbar[11] + L[42]*vbar[12])) + ((L[49]*vbar[13] + L[56]*vbar[14]) + (L[63]*vbar[15] + L[70]*vbar[16]))) + (((L[78]*vbar[17] + L[85]*vbar[18]) + (L[91]*vbar[3] + L[96]*vbar[4])) + ((L[100]*vbar[5] + L[101]*vbar[0]) + (L[102]*vbar[1] + L[103]*vbar[2]))));
    pbar[6] += ((L[0]*vbar[6] + L[1]*vbar[0]) + (L[2]*vbar[1] + L[3]*vbar[2]));
    pbar[7] += ((L[4]*vbar[7] + L[5]*vbar[0]) + (L[6]*vbar[1] + L[7]*vbar[2]));
    pbar[8] += ((L[8]*vbar[8] + L[9]*vbar[0]) + (L[10]*vbar[1] + L[11]*vbar[2]));
    pbar[9] += ((((L[12]*vbar[9] + L[13]*vbar[10]) + (L[14]*vbar[11] + L[15]*vbar[12])) + ((L[16]*vbar[3] + L[17]*vbar[4]) + (L[18]*vbar[5] + L[19]*vbar[0]))) + (L[20]*vbar[1] + L[21]*vbar[2]));
    pbar[10] += ((((L[13]*vbar[9] + L[22]*vbar[10]) + (L[23]*vbar[11] + L[24]*vbar[12])) + ((L[25]*vbar[3] + L[26]*vbar[4]) + (L[27]*vbar[5] + L[28]*vbar[0]))) + (L[29]*vbar[1] + L[30]*vbar[2]));
    pbar[11] += ((((L[14]*vbar[9] + L[23]*vbar[10]) + (L[31]*vbar[11] + L[32]*vbar[12])) + ((L[33]*vbar[3] + L[34]*vbar[4]) + (L[35]*vbar[5] + L[36]*vbar[0]))) + (L[37]*vbar[1] + L[38]*vbar[2]));
    pbar[12] += ((((L[15]*vbar[9] + L[24]*vbar[10]) + (L[32]*vbar[11] + L[39]*vbar[12])) + ((L[40]*vbar[3] + L[41]*vbar[4]) + (L[42]*vbar[5] + L[43]*vbar[0]))) + (L[44]*vbar[1] + L[45]*vbar[2]));
    pbar[13] += (((L[46]*vbar[13] + L[47]*vbar[3]) + (L[48]*vbar[4] + L[49]*vbar[5])) + ((L[50]*vbar[0] + L[51]*vbar[1]) + L[52]*vbar[2]));
    pbar[14] += (((L[53]*vbar[14] + L[54]*vbar[3]) + (L[55]*vbar[4] + L[56]*vbar[5])) + ((L[57]*vbar[0] + L[58]*vbar[1]) + L[59]*vbar[2]));
    pbar[15] += (((L[60]*vbar[15] + L[61]*vbar[3]) + (L[62]*vbar[4] + L[63]*vbar[5])) + ((L[64]*vbar[0] + L[65]*vbar[1]) + L[66]*vbar[2]));
    pbar[16] += (((L[67]*vbar[16] + L[68]*vbar[3]) + (L[69]*vbar[4] + L[70]*vbar[5])) + ((L[71]*vbar[0] + L[72]*vbar[1]) + L[73]*vbar[2]));
    pbar[17] += (((L[74]*vbar[17] + L[75]*vbar[18]) + (L[76]*vbar[3] + L[77]*vbar[4])) + ((L[78]*vbar[5] + L[79]*vbar[0]) + (L[80]*vbar[1] + L[81]*vbar[2])));
    pbar[18] += (((L[75]*vbar[17] + L[82]*vbar[18]) + (L[83]*vbar[3] + L[84]*vbar[4])) + ((L[85]*vbar[5] + L[86]*vbar[0]) + (L[87]*vbar[1] + L[88]*vbar[2])));
    return 0;
}

int boomsat_initial_state(const double *restrict x_config, const double *restrict vbar, const double *restrict p, double *restrict x, double *restrict work)
{
    /* work: [0, NSLOT) packed Phi, then pbar (NV), then a copy of x_config (NX) */
    double *pb = work + BOOMSAT_NSLOT_, *xc = work + BOOMSAT_NSLOT_ + BOOMSAT_NV;
    int i, rc;
    for (i = 0; i < BOOMSAT_NX; ++i) xc[i] = x_config[i];
    for (i = 0; i < BOOMSAT_NV; ++i) xc[BOOMSAT_MOMENTUM_STATE[i]] = 0.0;
    rc = boomsat_momenta(xc, vbar, p, pb, work);
    if (rc) return rc;
    for (i = 0; i < BOOMSAT_NX; ++i) x[i] = xc[i];
    for (i = 0; i < BOOMSAT_NV; ++i) x[BOOMSAT_MOMENTUM_STATE[i]] = pb[i];
    return 0;
}
