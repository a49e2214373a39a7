"""The generated C's own sin/cos (templates/sincos.c.j2, NAME_sincos_) against mpmath's values.

The template is rendered and compiled exactly as the generated models compile it (C99, -O2,
warning-free, -ffp-contract=off) with one exported loop around it, and evaluated at about 1.2e5
points: uniform in [-4 pi, 4 pi], within 1..1000 ulp of multiples of pi/4 up to the reduction's
bound 2^20, the reduction's hard cases (the doubles nearest to multiples of pi/2 in each binade,
from the continued fraction of pi/2: there the reduced argument cancels most, |y| down to about
2^-51 at k ~ 5e5), tiny |x| (1e-300..1e-8, +-0), up to the bound and beyond it (libm's sin/cos,
bit for bit), NaN and +-Inf.  The error of each result is
measured against mpmath's value at 160 bits in ulps of the correctly rounded result; the
maximum must stay <= 1 ulp (observed: 0.84 ulp for sin, 0.82 for cos; see the test's output).
The bound is the accuracy claim itself, not a tolerance with a margin: the computation is exact
IEEE arithmetic (C99, no contraction) against mpmath, so the measured maximum does not move with
the machine, and a version with a 53-bit P3 (1.06 ulp at x = 0x1.93c05c9ed3cbcp+19) fails it.  The same check is run on
mutants (a wrong coefficient, a wrong quadrant sign, no swap in odd quadrants, a reduction
without its third part or without the rounding error in its tail) and must reject
each: the test can fail.
"""
import ctypes
import math
import shutil
import subprocess

import mpmath as mp
import numpy as np
import pytest

from flexmex.derive.emit.c import _env
from flexmex.runtime.model import CFLAGS, LDLIBS

CC = shutil.which("cc") or shutil.which("gcc")
pytestmark = pytest.mark.skipif(CC is None, reason="no C compiler")

BOUND = 2.0 ** 20
TINY = 2.0 ** -27
HARNESS = """
void fxt_sincos_n(const double *x, double *s, double *c, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        fxt_sincos_(x[i], &s[i], &c[i]);
}

void fxt_sincos4_n(const double *x, double *s, double *c, int n)
{
    int i;
    for (i = 0; i + 4 <= n; i += 4)
        fxt_sincos4_(x + i, s + i, c + i);
}
"""


def _source() -> str:
    return "#include <math.h>\n\n" + _env().get_template("sincos.c.j2").render(name="fxt")


def _build(tmp_path, src: str, tag: str):
    c = tmp_path / f"sc_{tag}.c"
    so = tmp_path / f"sc_{tag}.so"
    c.write_text(src + HARNESS)
    subprocess.run([CC, *CFLAGS, "-ffp-contract=off", str(c), "-o", str(so), *LDLIBS], check=True,
                   capture_output=True, text=True)
    lib = ctypes.CDLL(str(so))
    dp = ctypes.POINTER(ctypes.c_double)
    lib.fxt_sincos_n.argtypes = [dp, dp, dp, ctypes.c_int]
    lib.fxt_sincos4_n.argtypes = [dp, dp, dp, ctypes.c_int]

    def run(x, fn=lib.fxt_sincos_n):
        x = np.ascontiguousarray(x, dtype=float)
        s, co = np.empty_like(x), np.empty_like(x)
        fn(x.ctypes.data_as(dp), s.ctypes.data_as(dp), co.ctypes.data_as(dp), len(x))
        return s, co
    run.four = lambda x: run(x, lib.fxt_sincos4_n)     # NAME_sincos4_ on groups of four (len(x) % 4 == 0)
    return run


def _ulp_err(got: np.ndarray, x: np.ndarray, f) -> np.ndarray:
    """|got - f(x)| in ulps of the correctly rounded f(x) (mpmath at 160 bits)."""
    out = np.empty(len(x))
    with mp.workprec(160):
        for i, (g, xi) in enumerate(zip(got.tolist(), x.tolist())):
            ex = f(mp.mpf(xi))
            r = float(ex)                       # correctly rounded to nearest
            u = math.ulp(r) if r != 0.0 else math.ulp(0.0)
            out[i] = float(abs(mp.mpf(g) - ex) / u)
    return out


def _hard_cases() -> np.ndarray:
    """The doubles x <= 2^20 nearest to multiples k pi/2: in the binade [2^E, 2^(E+1)) x = M 2^(E-52)
    with M/k close to a = (pi/2) 2^(52-E), i.e. M/k a convergent or semiconvergent of a's continued
    fraction (or a multiple of one), and the neighbours M +- 1."""
    out = set()
    with mp.workprec(400):
        for E in range(-1, 20):
            a = mp.pi / 2 * mp.mpf(2) ** (52 - E)
            kmax = int(mp.mpf(2) ** (E + 1) / (mp.pi / 2)) + 1
            p0, q0, p1, q1 = 1, 0, int(mp.floor(a)), 1
            fr = a - mp.floor(a)
            pairs = [(p1, q1)]
            while fr != 0 and q1 <= kmax:
                b = 1 / fr
                ai = int(mp.floor(b))
                fr = b - ai
                pairs += [(p0 + j * p1, q0 + j * q1) for j in range(1, min(ai, 64) + 1)]
                p0, q0, p1, q1 = p1, q1, ai * p1 + p0, ai * q1 + q0
                pairs.append((p1, q1))
            for m, k in pairs:
                for mult in range(1, 65):
                    if k * mult > kmax:
                        break
                    for dm in (-1, 0, 1):
                        M = m * mult + dm
                        if 2 ** 52 <= M < 2 ** 53 and M * 2.0 ** (E - 52) <= BOUND:
                            out.add(M * 2.0 ** (E - 52))
    return np.array(sorted(out))


def _points(rng) -> np.ndarray:
    pts = [rng.uniform(-4 * np.pi, 4 * np.pi, 60000)]
    # within 1..1000 ulp of multiples k pi/4, small k and up to the bound
    ks = np.concatenate([np.arange(1, 65), rng.integers(65, int(BOUND / (np.pi / 4)), 400)])
    near = []
    for k in ks.tolist():
        with mp.workprec(160):
            x0 = float(k * mp.pi / 4)
        u = math.ulp(x0)
        for d in rng.integers(1, 1001, 20).tolist() + [1, 2, 3]:
            near += [x0 + d * u, x0 - d * u]
        near.append(x0)
    near = np.array(near)
    pts += [near, -near]
    # wide magnitudes up to the bound
    pts.append(np.exp(rng.uniform(np.log(1e-8), np.log(BOUND), 8000)) * rng.choice([-1.0, 1.0], 8000))
    hard = _hard_cases()
    pts += [hard, -hard]
    pts.append(np.array([BOUND, -BOUND, np.nextafter(BOUND, 0.0), TINY, -TINY,
                         np.nextafter(TINY, 0.0), np.pi / 4, -np.pi / 4, np.pi / 2, np.pi, 2 * np.pi]))
    return np.concatenate(pts)


@pytest.fixture(scope="module")
def own(tmp_path_factory):
    return _build(tmp_path_factory.mktemp("sincos"), _source(), "own")


@pytest.fixture(scope="module")
def points():
    return _points(np.random.default_rng(20261218))


def _max_err(run, x):
    s, c = run(x)
    return float(_ulp_err(s, x, mp.sin).max()), float(_ulp_err(c, x, mp.cos).max())


def test_accuracy_within_one_ulp(own, points):
    es, ec = _max_err(own, points)
    print(f"\nown sincos over {len(points)} points: max error sin {es:.3f} ulp, cos {ec:.3f} ulp")
    assert es <= 1.0 and ec <= 1.0, (es, ec)


def test_tiny_and_signed_zero(own):
    x = np.concatenate([np.exp(np.linspace(np.log(1e-300), np.log(1e-8), 2000)), [5e-324, 2.0 ** -1022]])
    x = np.concatenate([x, -x])
    s, c = own(x)
    es, ec = float(_ulp_err(s, x, mp.sin).max()), float(_ulp_err(c, x, mp.cos).max())
    assert es <= 1.0 and ec <= 1.0, (es, ec)
    s, c = own(np.array([0.0, -0.0]))
    assert s.tolist() == [0.0, 0.0] and math.copysign(1.0, s[0]) == 1.0 and math.copysign(1.0, s[1]) == -1.0
    assert c.tolist() == [1.0, 1.0]


def test_beyond_bound_and_nonfinite_is_libm(own):
    rng = np.random.default_rng(7)
    big = np.concatenate([[np.nextafter(BOUND, np.inf), 2 * BOUND, 1e10, 1e300, np.finfo(float).max],
                          np.exp(rng.uniform(np.log(BOUND * 1.0000001), np.log(1e22), 200))])
    big = np.concatenate([big, -big])
    s, c = own(big)
    assert s.tolist() == [math.sin(v) for v in big.tolist()]       # the fallback: libm's bits
    assert c.tolist() == [math.cos(v) for v in big.tolist()]
    s, c = own(np.array([np.nan, np.inf, -np.inf]))
    assert np.isnan(s).all() and np.isnan(c).all()


MUTANTS = {
    # a coefficient off in its 8th hex digit (relative 1e-9 of S4)
    "coefficient": ("0x1.71de3a54607a5p-19", "0x1.71de3a55607a5p-19"),
    # the cosine's quadrant sign taken as the sine's
    "quadrant": ("*cs = ((q + 1u) & 2u) ? -b : b;", "*cs = (q & 2u) ? -b : b;"),
    # the swap of sin and cos in odd quadrants dropped
    "swap": ("const double a = (q & 1u) ? c : s;", "const double a = s;"),
    # the first difference's rounding error left out of the tail
    "tail": ("const double lo = ((t - y) - p3) + (e - kd * 0x1.b839a252049c1p-104);",
             "const double lo = ((t - y) - p3) + (0.0 * e - kd * 0x1.b839a252049c1p-104);"),
    # Cody-Waite without the third part of pi/2
    "reduction": ("const double p3 = kd * 0x1.3198a2e000000p-69;", "const double p3 = 0.0 * kd;"),
    # the first version: P3 the 53-bit remainder (its product rounded) and no fourth part
    "p3_53bit": (("const double p3 = kd * 0x1.3198a2e000000p-69;", "const double p3 = kd * 0x1.3198a2e037073p-69;"),
                 ("const double lo = ((t - y) - p3) + (e - kd * 0x1.b839a252049c1p-104);",
                  "const double lo = ((t - y) - p3) + e;")),
}


@pytest.mark.parametrize("which", sorted(MUTANTS))
def test_check_rejects_mutant(tmp_path, points, which):
    edits = MUTANTS[which]
    src = _source()
    for old, new in (edits if isinstance(edits[0], tuple) else [edits]):
        assert src.count(old) >= 1              # the coefficients and P3 are in NAME_sincos4_ too: all replaced
        src = src.replace(old, new)
    run = _build(tmp_path, src, which)
    hard = _hard_cases()
    sub = np.concatenate([points[::6], hard, -hard])
    es, ec = _max_err(run, sub)
    assert max(es, ec) > 1.0, (which, es, ec)


def test_own_trig_pass_on_statement_lines():
    """derive/emit/c.py own_trig: one NAME_sincos_ per argument, placed before its first use and
    shared by sin and cos; other arguments and functions (asin, sinh, xsin, sin of an expression)
    keep libm; comment lines untouched; a call made inside a block is not used after the block
    closes; an assignment to an argument after its call is refused."""
    from flexmex.derive.emit.c import own_trig
    lines = ["const double t0 = 2.0;",
             "/* sin(x[3]) in a comment */",
             "const double t1 = sin(x[3]) + asin(t0) + sinh(t0) + xsin(t0) + sin(2*t0);",
             "const double t2 = cos(x[3])*cos(t0);",
             "if (t2 > 0.0) {",
             "    const double t3 = sin(p[1]);",
             "}",
             "const double t4 = cos(p[1]) + sin(x[3]);"]
    out = own_trig(lines, "m")
    assert out == ["const double t0 = 2.0;",
                   "/* sin(x[3]) in a comment */",
                   "double m_sn0, m_cs0;", "m_sincos_(x[3], &m_sn0, &m_cs0);",
                   "const double t1 = m_sn0 + asin(t0) + sinh(t0) + xsin(t0) + sin(2*t0);",
                   "double m_sn1, m_cs1;", "m_sincos_(t0, &m_sn1, &m_cs1);",
                   "const double t2 = m_cs0*m_cs1;",
                   "if (t2 > 0.0) {",
                   "double m_sn2, m_cs2;", "m_sincos_(p[1], &m_sn2, &m_cs2);",
                   "    const double t3 = m_sn2;",
                   "}",
                   "double m_sn3, m_cs3;", "m_sincos_(p[1], &m_sn3, &m_cs3);",
                   "const double t4 = m_cs3 + m_sn0;"], out
    with pytest.raises(ValueError, match="assigned after"):
        own_trig(["double t3 = 1.0;", "const double t1 = sin(t3);", "t3 = 2.0;", "const double t2 = sin(t3);"], "m")
    with pytest.raises(ValueError, match="assigned after"):
        own_trig(["const double t1 = cos(wk[2]);", "wk[2] += 1.0;"], "m")


def _groups(points, rng) -> np.ndarray:
    """The points in groups of four, then groups with one lane beyond the bound, NaN or Inf (the
    whole group then goes through NAME_sincos_) and +-0."""
    x = points[: len(points) // 4 * 4]
    odd = np.concatenate([[np.nextafter(BOUND, np.inf), -1e10, np.nan, np.inf, -np.inf, 0.0, -0.0, BOUND],
                          rng.uniform(2.0 * BOUND, 2.0 ** 30, 40) * rng.choice([-1.0, 1.0], 40)])
    mixed = rng.uniform(-10.0, 10.0, (len(odd), 4))
    mixed[np.arange(len(odd)), rng.integers(0, 4, len(odd))] = odd
    return np.concatenate([x, mixed.ravel()])


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.view(np.uint64).tolist() == b.view(np.uint64).tolist()


def test_sincos4_same_bits_as_scalar(own, points):
    """NAME_sincos4_ (the state angles four at a time, vectorised) gives NAME_sincos_'s bits in every lane."""
    x = _groups(points, np.random.default_rng(11))
    s1, c1 = own(x)
    s4, c4 = own.four(x)
    assert _same_bits(s4, s1) and _same_bits(c4, c1)


# mutants of NAME_sincos4_ alone (the last occurrence of the text): the bit comparison must reject each
MUTANTS4 = {
    "quadrant4": ("cs[i] = ((q[i] + 1u) & 2u) ? -b : b;", "cs[i] = (q[i] & 2u) ? -b : b;"),
    "coefficient4": ("0x1.71de3a54607a5p-19", "0x1.71de3a55607a5p-19"),
    "fallback4": ("out |= !(fabs(x[i]) <= 0x1p20);", "out |= !(fabs(x[i]) <= 0x1p30);"),
}


@pytest.mark.parametrize("which", sorted(MUTANTS4))
def test_sincos4_check_rejects_mutant(tmp_path, points, which):
    old, new = MUTANTS4[which]
    src = _source()
    i = src.rindex(old)
    assert i > src.index("_sincos4_(")
    run = _build(tmp_path, src[:i] + new + src[i + len(old):], which)
    x = _groups(points, np.random.default_rng(11))
    s1, c1 = run(x)
    s4, c4 = run.four(x)
    assert not (_same_bits(s4, s1) and _same_bits(c4, c1)), which
