"""Tests for flexmex.derive.modes: clamped-free assumed modes (seed eqs 163-175, 326-330)."""

from __future__ import annotations

import dataclasses
import math

import mpmath
import numpy as np
import pytest

from flexmex.derive import modes
from flexmex.derive.modes import (
    ModalIntegrals,
    clamped_free_eigenvalues,
    modal_frequency,
    modal_integrals,
    modal_period,
    phi,
    phi_d,
    phi_dd,
    phi_ddd,
    phi_mp,
    phi_tip,
    sigma,
)

N = 12  # highest mode count exercised


# ------------------------------------------------------------------------------------------
# eigenvalues (eqs 328, 329)
# ------------------------------------------------------------------------------------------
def test_eigenvalues_satisfy_characteristic_equation_in_mpmath():
    betas = clamped_free_eigenvalues(N)
    assert len(betas) == N and all(isinstance(b, float) for b in betas)
    with mpmath.workdps(60):
        for b in betas:
            B = mpmath.mpf(b)  # the float itself, exactly
            # relative residual of cos b cosh b + 1 = 0, scaled by the size of the terms; a float
            # root is only good to ~ulp(b)*|d/db|, so compare with that scale too.
            g = mpmath.cos(B) * mpmath.cosh(B) + 1
            rel = abs(g) / mpmath.cosh(B)
            assert rel < 1e-12
            # well-conditioned form: |cos b + sech b| <= ~ulp(b)
            assert abs(mpmath.cos(B) + mpmath.sech(B)) < 4 * math.ulp(b)


def test_eigenvalues_are_correctly_rounded():
    with mpmath.workdps(60):
        for i, b in enumerate(clamped_free_eigenvalues(N), start=1):
            # independent root solve (secant from the asymptote) at 60 digits
            ref = mpmath.findroot(lambda x: mpmath.cos(x) * mpmath.cosh(x) + 1,
                                  (2 * i - 1) * mpmath.pi / 2)
            assert b == float(ref)


def test_eigenvalues_match_eq_329_printed_digits():
    printed = (1.8751, 4.6941, 7.8548, 10.996)
    decimals = (4, 4, 4, 3)
    betas = clamped_free_eigenvalues(4)
    for b, p, d in zip(betas, printed, decimals):
        assert round(b, d) == p
        assert abs(b - p) <= 0.5 * 10**-d


def test_eigenvalue_reference_values():
    expected = (1.875104068711961, 4.694091132974175, 7.854757438237613, 10.99554073487547)
    for b, e in zip(clamped_free_eigenvalues(4), expected):
        assert b == pytest.approx(e, rel=1e-15)


def test_eigenvalues_increase_and_approach_asymptote():
    betas = clamped_free_eigenvalues(N)
    assert all(b2 > b1 for b1, b2 in zip(betas, betas[1:]))
    with mpmath.workdps(60):
        for i in range(1, N + 1):
            B = modes._beta_mp(i, 60)
            a = (2 * i - 1) * mpmath.pi / 2
            gap = B - a
            # beta_i - (2i-1)pi/2 ~ (-1)^(i+1) 2 e^{-beta_i} (from cos b = -sech b): alternating
            # sides, exponentially fast
            assert mpmath.sign(gap) == (-1) ** (i + 1)
            if i >= 2:
                assert abs(abs(gap) / (2 * mpmath.exp(-a)) - 1) < 0.05
            assert abs(betas[i - 1] - float(a)) <= abs(float(gap)) + 2 * math.ulp(betas[i - 1])
    assert abs(betas[-1] - (2 * N - 1) * math.pi / 2) < 1e-14


def test_eigenvalues_prefix_and_arguments():
    assert clamped_free_eigenvalues(0) == ()
    assert clamped_free_eigenvalues(12)[:4] == clamped_free_eigenvalues(4)
    for bad in (-1, 2.5, True, "3"):
        with pytest.raises(ValueError):
            clamped_free_eigenvalues(bad)
    for bad in (0, -1, 1.0):
        with pytest.raises(ValueError):
            phi(bad, 0.5)


# ------------------------------------------------------------------------------------------
# shape functions: boundary conditions (165), stable numerics
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("i", range(1, N + 1))
def test_boundary_conditions_eq165(i):
    b = clamped_free_eigenvalues(i)[-1]
    # float, stable form (scale-aware tolerances: the k-th derivative is O(b^k))
    assert abs(phi(i, 0.0)) < 1e-15
    assert abs(phi_d(i, 0.0)) < 1e-15 * b
    assert abs(phi_dd(i, 1.0)) < 1e-14 * b**2
    assert abs(phi_ddd(i, 1.0)) < 1e-14 * b**3
    # and the literal eq-326 form in mpmath
    with mpmath.workdps(60):
        assert abs(phi_mp(i, 0, 0)) < 1e-40
        assert abs(phi_mp(i, 0, 1)) < 1e-40
        assert abs(phi_mp(i, 1, 2)) < 1e-25 * b**2
        assert abs(phi_mp(i, 1, 3)) < 1e-25 * b**3


@pytest.mark.parametrize("i", [1, 2, 4, 10, 12])
def test_float_shapes_match_mpmath_literal_form(i):
    xs = np.linspace(0.0, 1.0, 101)
    b = clamped_free_eigenvalues(i)[-1]
    for k, f in enumerate((phi, phi_d, phi_dd, phi_ddd)):
        num = f(i, xs)
        assert isinstance(num, np.ndarray) and num.shape == xs.shape
        ref = np.array([float(phi_mp(i, float(x), k)) for x in xs])
        # error floor ~ (b xi) * eps from rounding the argument: allow 1e-14 * b^k absolute
        assert np.max(np.abs(num - ref)) < 1e-14 * b**k, (i, k)


def test_naive_double_form_is_unstable_but_ours_is_not():
    """Documents why the stable form is needed: eq 326 evaluated literally in double at i = 12
    loses all accuracy near the tip."""
    i = 12
    b, s = clamped_free_eigenvalues(i)[-1], sigma(i)
    xs = np.linspace(0.0, 1.0, 101)
    naive = np.cosh(b * xs) - np.cos(b * xs) - s * (np.sinh(b * xs) - np.sin(b * xs))
    ref = np.array([float(phi_mp(i, float(x))) for x in xs])
    assert np.max(np.abs(naive - ref)) > 1e-3
    assert np.max(np.abs(phi(i, xs) - ref)) < 1e-13


def test_scalar_in_scalar_out():
    assert isinstance(phi(1, 0.5), float)
    assert isinstance(phi_dd(3, 0.25), float)
    assert phi(2, np.array([0.3]))[0] == phi(2, 0.3)


def test_sigma_matches_eq_327():
    with mpmath.workdps(60):
        for i in range(1, N + 1):
            b = modes._beta_mp(i, 60)
            c = (mpmath.cosh(b) + mpmath.cos(b)) / (mpmath.sinh(b) + mpmath.sin(b))
            assert sigma(i) == float(c)


@pytest.mark.parametrize("i", range(1, N + 1))
def test_tip_value_is_plus_minus_two_not_one(i):
    """phi_i(1) = 2(-1)^(i+1) for eq 326 as printed, so the seed's remark that the modal
    coordinates "actually represent the tip deflection" (Sec 6.2) does NOT hold for these
    functions: tip deflection = sum_i (+-2) nu_i."""
    expected = 2.0 * (-1) ** (i + 1)
    assert phi_tip(i) == pytest.approx(expected, abs=1e-14)
    with mpmath.workdps(60):
        assert abs(phi_mp(i, 1) - expected) < 1e-30
    assert abs(phi_tip(i)) != pytest.approx(1.0, abs=0.5)


# ------------------------------------------------------------------------------------------
# modal integrals (eqs 170-173)
# ------------------------------------------------------------------------------------------
def test_modal_integrals_structure_and_cache():
    mi = modal_integrals(4)
    assert isinstance(mi, ModalIntegrals)
    assert [f.name for f in dataclasses.fields(mi)] == ["m1", "m2", "M3", "K"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        mi.m1 = ()
    assert isinstance(mi.m1, tuple) and isinstance(mi.M3, tuple) and isinstance(mi.M3[0], tuple)
    assert all(isinstance(v, float) for row in mi.K for v in row)
    assert len(mi.m1) == len(mi.m2) == len(mi.M3) == len(mi.K) == 4
    assert all(len(r) == 4 for r in mi.M3 + mi.K)
    assert modal_integrals(4) is mi  # lru_cache
    assert modal_integrals(0) == ModalIntegrals((), (), (), ())


def test_modal_integrals_consistent_across_n():
    a, b = modal_integrals(4), modal_integrals(N)
    assert b.m1[:4] == a.m1 and b.m2[:4] == a.m2
    assert tuple(r[:4] for r in b.M3[:4]) == a.M3
    assert tuple(r[:4] for r in b.K[:4]) == a.K


def _closed_forms_mp(i, dps=40):
    with mpmath.workdps(dps):
        b = modes._beta_mp(i, dps)
        s = (mpmath.cosh(b) + mpmath.cos(b)) / (mpmath.sinh(b) + mpmath.sin(b))
        return 2 * s / b, 2 / b**2, b**4


def test_closed_forms_vs_quadrature():
    mi = modal_integrals(N)
    for i in range(1, N + 1):
        c1, c2, c4 = (float(v) for v in _closed_forms_mp(i))
        assert mi.m1[i - 1] == pytest.approx(c1, rel=1e-14, abs=0)
        assert mi.m2[i - 1] == pytest.approx(c2, rel=1e-14, abs=0)
        assert mi.M3[i - 1][i - 1] == pytest.approx(1.0, rel=1e-14, abs=0)
        assert mi.K[i - 1][i - 1] == pytest.approx(c4, rel=1e-14, abs=0)


@pytest.mark.parametrize("i,j", [(1, 1), (1, 2), (2, 2), (3, 4), (4, 4), (2, 12), (12, 12)])
def test_independent_tanh_sinh_quadrature(i, j):
    """A second, independent quadrature (mpmath tanh-sinh, adaptive) of the literal eq-326
    integrands agrees with the returned values and with the closed forms to 1e-14."""
    mi = modal_integrals(N)
    dps = 40  # >= 16 digits lost to cosh - sigma sinh at i = 12 still leaves ~24
    panels = 2 + int(clamped_free_eigenvalues(max(i, j))[-1] / 4)
    with mpmath.workdps(dps):
        pts = mpmath.linspace(0, 1, panels + 1)
        memo = {}

        def ev(k, x, d):  # the four integrands share tanh-sinh nodes: evaluate each once
            key = (k, x, d)
            if key not in memo:
                memo[key] = phi_mp(k, x, d, dps)
            return memo[key]

        f0 = lambda k: (lambda x: ev(k, x, 0))  # noqa: E731
        f2 = lambda k: (lambda x: ev(k, x, 2))  # noqa: E731
        q = lambda f: mpmath.quad(f, pts, maxdegree=4)  # noqa: E731
        # (degree capped: off-diagonals sit at the ~1e-27 precision floor and would otherwise
        # drive the adaptive rule to its maximum degree; error estimates are ~1e-39 at degree 4)
        m3 = q(lambda x: f0(i)(x) * f0(j)(x))
        kk = q(lambda x: f2(i)(x) * f2(j)(x))
        if i == j:
            m1 = q(f0(i))
            m2 = q(lambda x: x * f0(i)(x))
            c1, c2, c4 = _closed_forms_mp(i)
            assert abs(m1 - c1) < 1e-14 * abs(c1)
            assert abs(m2 - c2) < 1e-14 * abs(c2)
            assert abs(m3 - 1) < 1e-14
            assert abs(kk - c4) < 1e-14 * c4
            assert float(m1) == pytest.approx(mi.m1[i - 1], rel=1e-15)
            assert float(m2) == pytest.approx(mi.m2[i - 1], rel=1e-15)
        else:
            assert abs(m3) < 1e-15
            assert abs(kk) < 1e-15 * c4_scale(i, j)
    assert float(m3) == pytest.approx(mi.M3[i - 1][j - 1], rel=1e-15, abs=1e-15)
    assert float(kk) == pytest.approx(mi.K[i - 1][j - 1], rel=1e-15, abs=1e-15 * c4_scale(i, j))


def c4_scale(i, j):
    b = clamped_free_eigenvalues(max(i, j))
    return (b[i - 1] * b[j - 1]) ** 2


def test_orthonormality_and_diagonal_stiffness():
    mi = modal_integrals(N)
    M3, K = np.array(mi.M3), np.array(mi.K)
    betas = np.array(clamped_free_eigenvalues(N))
    assert np.array_equal(M3, M3.T) and np.array_equal(K, K.T)
    assert np.max(np.abs(M3 - np.eye(N))) < 1e-15
    assert np.max(np.abs(K - np.diag(betas**4)) / betas**4) < 1e-14
    off = ~np.eye(N, dtype=bool)
    assert np.max(np.abs(M3[off])) <= 1e-15 and np.max(np.abs(K[off])) <= 1e-15


def test_offdiagonal_quadrature_really_is_zero():
    """The exact 0.0 off-diagonals are justified: the quadrature itself is << 1e-13."""
    mm, mk = modes.offdiagonal_quadrature(N)
    assert mm < 1e-30 and mk < 1e-30
    assert modes.OFFDIAG_ZERO_TOL == 1e-13


def test_rayleigh_quotient_equals_eigenvalue():
    """Khat_ii / M3hat_ii = beta_i^4 (Rayleigh quotient of the exact eigenfunction) -- computed
    here with an independent float Gauss-Legendre quadrature of the stable-form shapes."""
    x, w = np.polynomial.legendre.leggauss(200)
    xs, ws = (x + 1) / 2, w / 2
    betas = clamped_free_eigenvalues(N)
    mi = modal_integrals(N)
    for i in range(1, N + 1):
        num = np.sum(ws * phi_dd(i, xs) ** 2)
        den = np.sum(ws * phi(i, xs) ** 2)
        assert num / den == pytest.approx(betas[i - 1] ** 4, rel=1e-12)
        assert mi.K[i - 1][i - 1] / mi.M3[i - 1][i - 1] == pytest.approx(betas[i - 1] ** 4, rel=1e-14)
        # and the float quadrature of m1, m2 agrees with the returned values
        assert np.sum(ws * phi(i, xs)) == pytest.approx(mi.m1[i - 1], rel=1e-12)
        assert np.sum(ws * xs * phi(i, xs)) == pytest.approx(mi.m2[i - 1], rel=1e-11)


def test_dimensional_scaling_matches_eqs_170_173():
    """Integrate eqs 170-173 in x (dimensional) for a uniform beam and compare with the
    documented scalings rho*m1hat, rho*m2hat, (rho/l)*M3hat, (EI/l^3)*Khat."""
    rho, l, EI = 3.0625, 4.0, 25.037
    n = 3
    mi = modal_integrals(n)
    x, w = np.polynomial.legendre.leggauss(120)
    X, W = (x + 1) * l / 2, w * l / 2
    for i in range(1, n + 1):
        psi_i = phi(i, X / l)
        psi_dd_i = phi_dd(i, X / l) / l**2
        assert np.sum(W * rho * psi_i) / l == pytest.approx(rho * mi.m1[i - 1], rel=1e-12)
        assert np.sum(W * rho * X * psi_i) / l**2 == pytest.approx(rho * mi.m2[i - 1], rel=1e-12)
        for j in range(1, n + 1):
            M3 = np.sum(W * rho * psi_i * phi(j, X / l)) / l**2
            K = np.sum(W * EI * psi_dd_i * phi_dd(j, X / l) / l**2)
            assert M3 == pytest.approx(rho / l * mi.M3[i - 1][j - 1], abs=1e-12)
            assert K == pytest.approx(EI / l**3 * mi.K[i - 1][j - 1], abs=1e-10 * EI / l**3)


# ------------------------------------------------------------------------------------------
# frequencies (eq 330) and the seed's quoted figures
# ------------------------------------------------------------------------------------------
def test_modal_frequency_formula():
    b = clamped_free_eigenvalues(3)
    w = modal_frequency(b[0], 2.0, 0.5, 1.5)
    assert w == pytest.approx((b[0] / 1.5) ** 2 * math.sqrt(4.0), rel=1e-15)
    assert modal_period(b[0], 2.0, 0.5, 1.5) == pytest.approx(2 * math.pi / w, rel=1e-15)
    arr = modal_frequency(np.array(b), 2.0, 0.5, 1.5)
    assert isinstance(arr, np.ndarray) and arr.shape == (3,)
    for bad in ((0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (1.0, 1.0, float("nan"))):
        with pytest.raises(ValueError):
            modal_frequency(b[0], *bad)


def test_table4_small_satellite_first_period_is_10s():
    """Sec 6.1.1 / Table 4: rho 0.1 kg/m, l 1 m, EI 0.0031935 N m^2 -> "approximately 10 s".
    Computed: T1 = 9.99990 s (omega1 = 0.628325 rad/s, f1 = 0.100001 Hz). Agrees."""
    b1 = clamped_free_eigenvalues(1)[0]
    T1 = modal_period(b1, 0.0031935, 0.1, 1.0)
    assert T1 == pytest.approx(10.0, rel=0.01)
    assert T1 == pytest.approx(9.99990, abs=1e-5)


def test_table7_hubble_out_of_plane_first_frequency_0p1Hz():
    """Sec 6.3 / Table 7: rho 3.0625 kg/m, l 4 m, EI 25.037 N m^2 -> text "0.1 Hz".
    Computed: f1 = 0.100001 Hz (omega1 = 0.628324 rad/s, T1 = 9.99991 s). Agrees."""
    b1 = clamped_free_eigenvalues(1)[0]
    f1 = modal_frequency(b1, 25.037, 3.0625, 4.0) / (2 * math.pi)
    assert f1 == pytest.approx(0.1, rel=1e-3)
    assert f1 == pytest.approx(0.1000009, abs=1e-7)


def test_table7_hubble_in_plane_first_frequency_0p4Hz():
    """Sec 6.3 / Table 7: rho 6.125 kg/m, l 2 m, EI 50.074 N m^2 -> text "0.4 Hz".
    Computed: f1 = 0.400004 Hz (omega1 = 2.51330 rad/s, T1 = 2.49998 s). Agrees."""
    b1 = clamped_free_eigenvalues(1)[0]
    f1 = modal_frequency(b1, 50.074, 6.125, 2.0) / (2 * math.pi)
    assert f1 == pytest.approx(0.4, rel=1e-3)
    assert f1 == pytest.approx(0.4000037, abs=1e-7)


def test_second_mode_about_six_times_first():
    """Sec 6.1.2: "the second modal frequency is about six times the first" -> (b2/b1)^2 = 6.27."""
    b1, b2 = clamped_free_eigenvalues(2)
    ratio = modal_frequency(b2, 1.0, 1.0, 1.0) / modal_frequency(b1, 1.0, 1.0, 1.0)
    assert ratio == pytest.approx(6.2669, abs=1e-4)
