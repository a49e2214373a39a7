"""Clamped-free Euler-Bernoulli assumed modes (Ford 1997, eqs 163-175, 326-330).

Mode shapes (eqs 326-327), written in the nondimensional coordinate ``xi = x/l``
(``beta_i = lambda_i l``, so ``lambda_i x = beta_i xi`` and ``phi_i(xi) = psi_i(l xi)``
*exactly*, with no rescaling)::

    phi_i(xi) = cosh(beta_i xi) - cos(beta_i xi) - sigma_i (sinh(beta_i xi) - sin(beta_i xi))
    sigma_i   = (cosh beta_i + cos beta_i) / (sinh beta_i + sin beta_i)             (= c_i of eq 327)

with ``beta_i`` the i-th positive root of ``cos b cosh b + 1 = 0`` (eq 328).  These satisfy the
comparison-function boundary conditions of eq 165: phi(0) = phi'(0) = phi''(1) = phi'''(1) = 0.

Nondimensional modal integrals (returned by :func:`modal_integrals`)::

    m1hat_i  = int_0^1 phi_i dxi             (closed form 2 sigma_i / beta_i)
    m2hat_i  = int_0^1 xi phi_i dxi          (closed form 2 / beta_i^2)
    M3hat_ij = int_0^1 phi_i phi_j dxi       (closed form delta_ij)
    Khat_ij  = int_0^1 phi_i'' phi_j'' dxi   (closed form beta_i^4 delta_ij), '' = d^2/dxi^2

Relation to the seed's dimensional integrals (eqs 170-173) for a *uniform* beam (rho, EI
constant).  Substitute x = l xi, dx = l dxi, psi(x) = phi(xi), and
psi''(x) = d^2 psi/dx^2 = phi''(xi) / l^2::

    m1 = (1/l)   int_0^l rho psi dx        = (1/l)   rho l   int_0^1 phi dxi         = rho * m1hat
    m2 = (1/l^2) int_0^l rho x psi dx      = (1/l^2) rho l^2 int_0^1 xi phi dxi      = rho * m2hat
    M3 = (1/l^2) int_0^l rho psi psi^T dx  = (1/l^2) rho l   int_0^1 phi phi^T dxi   = (rho/l) * M3hat
    K  = int_0^l EI psi'' psi''^T dx       = EI l (1/l^4)    int_0^1 phi'' phi''^T   = (EI/l^3) * Khat

so rho, l and EI remain run-time parameters; only the dimensionless hats are baked in here.

Tip-deflection remark (seed Sec 6.2: "the modal parameters actually represent the tip
deflection").  For eq 326 *as printed*, phi_i(1) = psi_i(l) = 2 (-1)^(i+1), i.e. +2, -2, +2, ...
(checked numerically to ~1e-15 in tests/test_modes.py, and in mpmath at high precision).  Hence
the tip deflection is v(l, t) = sum_i psi_i(l) nu_i = 2 nu_1 - 2 nu_2 + ..., and the claim that
nu_i *is* the tip deflection does NOT hold for eq 326 as printed (it is off by a factor of 2 and an
alternating sign); it would hold only for modes rescaled so that psi_i(l) = 1.  This module
implements eq 326 as printed (mass-normalised: M3hat = identity).

Numerics.  All structural constants (beta_i, sigma_i, the integrals) are computed in mpmath at
high precision and rounded to float.  For the float shape functions the form of eq 326 suffers
catastrophic cancellation (cosh - sigma sinh with cosh ~ e^beta / 2 ~ 1e16 at i = 12), so
:func:`phi` etc. use the algebraically identical stable form::

    phi(xi) = C e^{-beta (1 - xi)} + D e^{-beta xi} - cos(beta xi) + sigma sin(beta xi)
    C = (1 - sigma) e^beta / 2 = (sin b - cos b - e^-b) / (1 + 2 e^-b sin b - e^-2b)
    D = (1 + sigma) / 2
    sigma = (1 + 2 e^-b cos b + e^-2b) / (1 + 2 e^-b sin b - e^-2b)

in which every term is O(1) on 0 <= xi <= 1 (no cancellation, no overflow for any beta).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from numbers import Integral

import mpmath
import numpy as np

__all__ = [
    "ModalIntegrals",
    "clamped_free_eigenvalues",
    "modal_integrals",
    "phi",
    "phi_d",
    "phi_dd",
    "phi_ddd",
    "phi_tip",
    "phi_mp",
    "modal_frequency",
    "modal_period",
    "sigma",
    "offdiagonal_quadrature",
    "OFFDIAG_ZERO_TOL",
]

#: Off-diagonal M3hat/Khat entries whose high-precision quadrature is below this magnitude are
#: returned as exact 0.0 (they vanish analytically by orthogonality of the exact eigenfunctions).
#: A larger off-diagonal value would indicate a bug and raises RuntimeError.
OFFDIAG_ZERO_TOL = 1e-13

#: closed form and quadrature must agree to this (relative for nonzero entries) or RuntimeError.
_SELF_CHECK_TOL = 1e-14


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------
def _check_index(i) -> int:
    if isinstance(i, bool) or not isinstance(i, Integral) or int(i) < 1:
        raise ValueError(f"mode index must be an integer >= 1 (1-based), got {i!r}")
    return int(i)


def _check_count(n) -> int:
    if isinstance(n, bool) or not isinstance(n, Integral) or int(n) < 0:
        raise ValueError(f"number of modes must be an integer >= 0, got {n!r}")
    return int(n)


def _dps_for(i: int) -> int:
    """Working precision (decimal digits) ample for mode i even in the cancelling eq-326 form:
    40 guard digits plus the log10(e^beta) digits lost in cosh - sigma sinh."""
    beta_approx = (2 * i - 1) * math.pi / 2
    return 40 + int(beta_approx / math.log(10)) + 5


@functools.lru_cache(maxsize=None)
def _beta_mp(i: int, dps: int) -> mpmath.mpf:
    """i-th root of cos b cosh b + 1 = 0, at `dps` digits.

    Solved in the equivalent, well-conditioned form f(b) = cos b + sech b = 0.  The i-th root is
    bracketed by [(i-1) pi, i pi] (f changes sign there: |sech b| < 1 = |cos b| at the ends) and
    lies close to the asymptote (2i-1) pi/2.  A bracketing solver (Illinois regula falsi) on that
    bracket is polished with Newton, and the result is verified to remain inside the bracket.
    """
    with mpmath.workdps(dps + 10):
        f = lambda b: mpmath.cos(b) + mpmath.sech(b)  # noqa: E731
        lo, hi = (i - 1) * mpmath.pi, i * mpmath.pi
        if i == 1:
            lo = mpmath.mpf(1)  # f(0) = 2 > 0 anyway; keep away from 0
        b = mpmath.findroot(f, (lo, hi), solver="illinois")
        b = mpmath.findroot(f, b, solver="newton")
        if not (lo < b < hi):  # pragma: no cover - defensive
            raise RuntimeError(f"root {i} escaped its bracket: {b}")
        res = mpmath.cos(b) * mpmath.cosh(b) + 1
        if abs(res) > mpmath.mpf(10) ** (-(dps - 5)) * mpmath.cosh(b):  # pragma: no cover
            raise RuntimeError(f"root {i} not converged: residual {res}")
        # NB: return inside the context and without unary +, which would round to the
        # caller's (default 15-digit) precision.
        return b


@functools.lru_cache(maxsize=None)
def _params_mp(i: int, dps: int):
    """(beta, sigma, C, D) in mpmath at `dps` digits (stable exponential expressions)."""
    b = _beta_mp(i, dps)
    with mpmath.workdps(dps + 10):
        e1 = mpmath.exp(-b)
        e2 = e1 * e1
        den = 1 + 2 * e1 * mpmath.sin(b) - e2          # (sinh b + sin b) * 2 e^-b
        sig = (1 + 2 * e1 * mpmath.cos(b) + e2) / den  # (cosh b + cos b) * 2 e^-b / den
        C = (mpmath.sin(b) - mpmath.cos(b) - e1) / den  # (1 - sigma) e^b / 2
        D = (1 + sig) / 2
        return b, sig, C, D


@functools.lru_cache(maxsize=None)
def _params(i: int) -> tuple[float, float, float, float]:
    """(beta, sigma, C, D) rounded to float (for the numpy shape functions)."""
    return tuple(float(v) for v in _params_mp(i, _dps_for(i)))


# --------------------------------------------------------------------------------------------
# eigenvalues
# --------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def _eigenvalues(n: int) -> tuple[float, ...]:
    return tuple(float(_beta_mp(i, _dps_for(i))) for i in range(1, n + 1))


def clamped_free_eigenvalues(n) -> tuple[float, ...]:
    """First n roots beta_i = lambda_i l of cos(b) cosh(b) + 1 = 0 (seed eq 328).

    Solved in mpmath at >= 45 significant digits and rounded (correctly, to nearest) to float.
    beta_1..4 = 1.8751040687119611, 4.6940911329741746, 7.8547574382376126, 10.995540734875467
    (seed eq 329 prints 1.8751, 4.6941, 7.8548, 10.996); beta_i -> (2i-1) pi/2 from alternating
    sides, exponentially fast.
    """
    return _eigenvalues(_check_count(n))


def sigma(i) -> float:
    """sigma_i = c_i = (cosh beta_i + cos beta_i)/(sinh beta_i + sin beta_i) (eq 327), float."""
    return _params(_check_index(i))[1]


# --------------------------------------------------------------------------------------------
# shape functions
# --------------------------------------------------------------------------------------------
def _eval(i, xi, k: int):
    """k-th xi-derivative of phi_i, stable exponential form, numpy-vectorised."""
    b, sig, C, D = _params(_check_index(i))
    x = np.asarray(xi, dtype=float)
    bx = b * x
    ep = C * np.exp(-b * (1.0 - x))  # (1 - sigma) e^{b xi} / 2
    em = D * np.exp(-bx)             # (1 + sigma) e^{-b xi} / 2
    c, s = np.cos(bx), np.sin(bx)
    if k == 0:
        out = ep + em - c + sig * s
    elif k == 1:
        out = b * (ep - em + s + sig * c)
    elif k == 2:
        out = b**2 * (ep + em + c - sig * s)
    elif k == 3:
        out = b**3 * (ep - em - s - sig * c)
    else:  # pragma: no cover
        raise ValueError(k)
    return float(out) if out.ndim == 0 else out


def phi(i, xi):
    """phi_i(xi), mode i (1-based), xi = x/l in [0, 1]. Scalar in -> float, array in -> ndarray."""
    return _eval(i, xi, 0)


def phi_d(i, xi):
    """d phi_i / d xi (to get d psi/dx divide by l)."""
    return _eval(i, xi, 1)


def phi_dd(i, xi):
    """d^2 phi_i / d xi^2 (to get psi''(x) divide by l^2)."""
    return _eval(i, xi, 2)


def phi_ddd(i, xi):
    """d^3 phi_i / d xi^3 (to get psi'''(x) divide by l^3)."""
    return _eval(i, xi, 3)


def phi_tip(i) -> float:
    """phi_i(1) = psi_i(l): the tip value of eq 326 as printed.

    Equals 2 (-1)^(i+1) (i.e. +2, -2, +2, ...), NOT 1 -- see the module docstring: the seed's
    remark that "the modal parameters actually represent the tip deflection" does not hold for
    eq 326 as printed (tip deflection = sum_i phi_tip(i) nu_i).
    """
    return phi(i, 1.0)


def phi_mp(i, xi, k: int = 0, dps: int | None = None):
    """Reference k-th xi-derivative (k = 0..4) of phi_i in mpmath, in the literal eq-326 form
    (cosh/cos/sinh/sin, no rearrangement), at `dps` digits (default: enough to absorb the
    cosh - sigma sinh cancellation).  Used for independent checks; returns an mpf."""
    i = _check_index(i)
    dps = _dps_for(i) if dps is None else dps
    b = _beta_mp(i, dps)
    with mpmath.workdps(dps):
        sig = (mpmath.cosh(b) + mpmath.cos(b)) / (mpmath.sinh(b) + mpmath.sin(b))
        z = b * mpmath.mpf(xi)
        ch, c, sh, s = mpmath.cosh(z), mpmath.cos(z), mpmath.sinh(z), mpmath.sin(z)
        forms = [
            ch - c - sig * (sh - s),
            sh + s - sig * (ch - c),
            ch + c - sig * (sh + s),
            sh - s - sig * (ch + c),
            ch - c - sig * (sh - s),
        ]
        return b**k * forms[k]


# --------------------------------------------------------------------------------------------
# modal integrals
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ModalIntegrals:
    """Nondimensional modal integrals for n clamped-free modes (see module docstring).

    m1[i] = int phi_i, m2[i] = int xi phi_i, M3[i][j] = int phi_i phi_j, K[i][j] = int phi_i''
    phi_j'' over xi in [0, 1].  Dimensional (eqs 170-173, uniform beam): m1 = rho m1hat,
    m2 = rho m2hat, M3 = (rho/l) M3hat, K = (EI/l^3) Khat.
    """

    m1: tuple[float, ...]
    m2: tuple[float, ...]
    M3: tuple[tuple[float, ...], ...]
    K: tuple[tuple[float, ...], ...]


#: Gauss-Legendre rule used on each subinterval (mpmath degree 4 -> 3*2^3 = 24 nodes).
_GL_DEGREE = 4


def _gl_grid(n: int, dps: int):
    """Composite Gauss-Legendre nodes/weights on [0, 1] at `dps` digits.

    [0, 1] is split into S = max(4, ceil(beta_n / 2)) equal panels of width h <= 2/beta_n.  On
    each panel the integrands (sums of O(1)-coefficient terms e^{+-beta xi}-scaled and
    sin/cos(beta xi), total rate <= 2 beta_n) behave like e^{4 t} over t in [-1, 1], for which the
    24-point rule's relative error is ~4^48/48! ~ 1e-32.
    """
    from mpmath.calculus.quadrature import GaussLegendre

    bmax = float(_beta_mp(n, dps))
    panels = max(4, int(math.ceil(bmax / 2)))
    with mpmath.workdps(dps):
        ref = GaussLegendre(mpmath.mp).calc_nodes(_GL_DEGREE, mpmath.mp.prec)
        h = mpmath.mpf(1) / panels
        xs, ws = [], []
        for p in range(panels):
            a = p * h
            for t, w in ref:
                xs.append(a + (t + 1) * h / 2)
                ws.append(w * h / 2)
    return xs, ws


def _sample_mp(i: int, xs, dps: int):
    """phi_i and phi_i'' (literal eq-326 form) at the mpf points xs, at `dps` digits.

    Same formulas as :func:`phi_mp`, batched: sigma once per mode, cosh/sinh from one exp and
    cos/sin from one cos_sin call per point.
    """
    b = _beta_mp(i, dps)
    with mpmath.workdps(dps):
        sig = (mpmath.cosh(b) + mpmath.cos(b)) / (mpmath.sinh(b) + mpmath.sin(b))
        b2 = b * b
        p0, p2 = [], []
        for x in xs:
            z = b * x
            e = mpmath.exp(z)
            ei = 1 / e
            ch, sh = (e + ei) / 2, (e - ei) / 2
            c, s = mpmath.cos_sin(z)
            p0.append(ch - c - sig * (sh - s))
            p2.append(b2 * (ch + c - sig * (sh + s)))
        return p0, p2


@functools.lru_cache(maxsize=None)
def _modal_integrals(n: int) -> ModalIntegrals:
    if n == 0:
        return ModalIntegrals((), (), (), ())
    dps = _dps_for(n)
    xs, ws = _gl_grid(n, dps)
    with mpmath.workdps(dps):
        # literal eq-326 shapes (and 2nd derivatives) sampled once per mode on the grid
        samples = [_sample_mp(i, xs, dps) for i in range(1, n + 1)]
        P = [smp[0] for smp in samples]
        P2 = [smp[1] for smp in samples]
        wP = [[w * v for w, v in zip(ws, row)] for row in P]
        wP2 = [[w * v for w, v in zip(ws, row)] for row in P2]
        m1q = [mpmath.fsum(row) for row in wP]
        m2q = [mpmath.fsum(x * v for x, v in zip(xs, row)) for row in wP]
        M3q = [[mpmath.fdot(wP[a], P[c]) for c in range(n)] for a in range(n)]
        Kq = [[mpmath.fdot(wP2[a], P2[c]) for c in range(n)] for a in range(n)]

        # run-time cross-check against the closed forms
        for a in range(n):
            b, sig, _, _ = _params_mp(a + 1, dps)
            checks = (
                ("m1hat", m1q[a], 2 * sig / b),
                ("m2hat", m2q[a], 2 / b**2),
                ("M3hat", M3q[a][a], mpmath.mpf(1)),
                ("Khat", Kq[a][a], b**4),
            )
            for name, q, c in checks:
                if abs(q - c) > _SELF_CHECK_TOL * abs(c):  # pragma: no cover
                    raise RuntimeError(f"{name}[{a + 1}] quadrature {q} != closed form {c}")

        M3 = [[0.0] * n for _ in range(n)]
        K = [[0.0] * n for _ in range(n)]
        for a in range(n):
            for c in range(n):
                if a == c:
                    M3[a][c], K[a][c] = float(M3q[a][c]), float(Kq[a][c])
                    continue
                # analytically zero (orthogonality); K compared on its beta_i^2 beta_j^2 scale
                kscale = float(_params_mp(a + 1, dps)[0] * _params_mp(c + 1, dps)[0]) ** 2
                if abs(M3q[a][c]) >= OFFDIAG_ZERO_TOL or abs(Kq[a][c]) >= OFFDIAG_ZERO_TOL * kscale:
                    raise RuntimeError(  # pragma: no cover
                        f"off-diagonal ({a + 1},{c + 1}) not ~0: M3 {M3q[a][c]}, K {Kq[a][c]}"
                    )
        return ModalIntegrals(
            m1=tuple(float(v) for v in m1q),
            m2=tuple(float(v) for v in m2q),
            M3=tuple(tuple(r) for r in M3),
            K=tuple(tuple(r) for r in K),
        )


@functools.lru_cache(maxsize=None)
def offdiagonal_quadrature(n: int) -> tuple[float, float]:
    """max |M3hat_ij| and max |Khat_ij| / (beta_i beta_j)^2 over i != j, as computed by the same
    high-precision quadrature before snapping to 0.0 (diagnostic; documents the snap)."""
    n = _check_count(n)
    if n < 2:
        return 0.0, 0.0
    dps = _dps_for(n)
    xs, ws = _gl_grid(n, dps)
    with mpmath.workdps(dps):
        samples = [_sample_mp(i, xs, dps) for i in range(1, n + 1)]
        P = [smp[0] for smp in samples]
        P2 = [smp[1] for smp in samples]
        bs = [_beta_mp(i, dps) for i in range(1, n + 1)]
        mm = mk = mpmath.mpf(0)
        for a in range(n):
            wa = [w * v for w, v in zip(ws, P[a])]
            wa2 = [w * v for w, v in zip(ws, P2[a])]
            for c in range(a + 1, n):
                mm = max(mm, abs(mpmath.fdot(wa, P[c])))
                mk = max(mk, abs(mpmath.fdot(wa2, P2[c])) / (bs[a] * bs[c]) ** 2)
        return float(mm), float(mk)


def modal_integrals(n) -> ModalIntegrals:
    """Nondimensional modal integrals m1hat, m2hat, M3hat, Khat for the first n modes.

    Returned values are the high-precision mpmath quadratures of the literal eq-326 shapes,
    rounded to float; each is cross-checked at run time against its closed form (2 sigma/beta,
    2/beta^2, delta_ij, beta^4 delta_ij) to 1e-14, and off-diagonal M3/K entries (analytically
    zero by orthogonality) are returned as exact 0.0 after the quadrature confirms they are below
    OFFDIAG_ZERO_TOL (1e-13; in practice they come out ~1e-40).  Cached (structural constants).
    Multiply by rho, rho, rho/l, EI/l^3 respectively to get eqs 170-173.
    """
    return _modal_integrals(_check_count(n))


# --------------------------------------------------------------------------------------------
# frequencies
# --------------------------------------------------------------------------------------------
def modal_frequency(beta, EI, rho, l):
    """omega_i = (beta_i / l)^2 sqrt(EI / rho) in rad/s (seed eq 330).

    beta may be a scalar (-> float) or array-like (-> ndarray); EI, rho, l must be > 0.
    """
    for name, v in (("EI", EI), ("rho", rho), ("l", l)):
        if not (float(v) > 0 and math.isfinite(float(v))):
            raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    b = np.asarray(beta, dtype=float)
    w = (b / l) ** 2 * math.sqrt(EI / rho)
    return float(w) if w.ndim == 0 else w


def modal_period(beta, EI, rho, l):
    """T_i = 2 pi / omega_i in seconds (same broadcasting as modal_frequency)."""
    return 2 * math.pi / modal_frequency(beta, EI, rho, l)


# --------------------------------------------------------------------------------------------
# non-uniform beams (issue 10): integrals over a section and the tip slope
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SegmentIntegrals:
    """Integrals over one section a <= xi <= b of the clamped-free shapes (eq 326), for the
    Ritz (assumed-modes) treatment of a stepped beam: the basis stays the uniform beam's
    eigenfunctions over the whole length, and the mass and stiffness are summed section by
    section, int rho f_k f_l dx = l sum_s rho_s int_{a_s}^{b_s} f_k f_l dxi and
    int EI psi_i'' psi_j'' dx = l^-3 sum_s EI_s int_{a_s}^{b_s} phi_i'' phi_j'' dxi.

    z0 = b - a, z1 = int xi, z2 = int xi^2; m1[i] = int phi_i, m2[i] = int xi phi_i,
    M3[i][j] = int phi_i phi_j, K[i][j] = int phi_i'' phi_j'' (no longer diagonal)."""

    z0: float
    z1: float
    z2: float
    m1: tuple[float, ...]
    m2: tuple[float, ...]
    M3: tuple[tuple[float, ...], ...]
    K: tuple[tuple[float, ...], ...]


@functools.lru_cache(maxsize=None)
def _segment_integrals(n: int, a: float, b: float) -> SegmentIntegrals:
    from mpmath.calculus.quadrature import GaussLegendre

    dps = _dps_for(max(n, 1))
    with mpmath.workdps(dps):
        A, B = mpmath.mpf(a), mpmath.mpf(b)
        bmax = float(_beta_mp(max(n, 1), dps))
        panels = max(4, int(math.ceil(bmax * (b - a) / 2)))
        ref = GaussLegendre(mpmath.mp).calc_nodes(_GL_DEGREE, mpmath.mp.prec)
        h = (B - A) / panels
        xs, ws = [], []
        for p in range(panels):
            lo = A + p * h
            for t, w in ref:
                xs.append(lo + (t + 1) * h / 2)
                ws.append(w * h / 2)
        samples = [_sample_mp(i, xs, dps) for i in range(1, n + 1)]
        P = [smp[0] for smp in samples]
        P2 = [smp[1] for smp in samples]
        wP = [[w * v for w, v in zip(ws, row)] for row in P]
        wP2 = [[w * v for w, v in zip(ws, row)] for row in P2]
        return SegmentIntegrals(
            z0=float(B - A), z1=float((B**2 - A**2) / 2), z2=float((B**3 - A**3) / 3),
            m1=tuple(float(mpmath.fsum(r)) for r in wP),
            m2=tuple(float(mpmath.fsum(x * v for x, v in zip(xs, r))) for r in wP),
            M3=tuple(tuple(float(mpmath.fdot(wP[i], P[j])) for j in range(n)) for i in range(n)),
            K=tuple(tuple(float(mpmath.fdot(wP2[i], P2[j])) for j in range(n)) for i in range(n)),
        )


def segment_integrals(n, a: float, b: float) -> SegmentIntegrals:
    """:class:`SegmentIntegrals` of the first n shapes over a <= xi <= b (0 <= a < b <= 1),
    by the same high-precision Gauss-Legendre quadrature as :func:`modal_integrals` (panels of
    width <= 2/beta_n), rounded to float.  Cached (structural constants)."""
    n = _check_count(n)
    a, b = float(a), float(b)
    if not (0.0 <= a < b <= 1.0):
        raise ValueError(f"segment must satisfy 0 <= a < b <= 1, got [{a!r}, {b!r}]")
    return _segment_integrals(n, a, b)


@functools.lru_cache(maxsize=None)
def phi_slope_tip(i) -> float:
    """phi_i'(1) = l psi_i'(l): the tip slope of mode i (literal eq-326 form in mpmath), which
    turns the modal rates into the tip section's small rotation rate (tip body, issue 10)."""
    return float(phi_mp(_check_index(i), 1, k=1))
