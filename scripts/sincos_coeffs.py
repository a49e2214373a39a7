"""Print the constants of the generated C's own sin/cos (templates/sincos.c.j2).

Computed here, with mpmath at 200 bits, not copied from any library:

* pi/2 split for Cody-Waite reduction: P1, P2 and P3 rounded to 33 significant bits (so that k*P1,
  k*P2 and k*P3 are exact for |k| < 2^20), P4 the remainder rounded to a double (k*P4 goes into
  the tail only).  pi/2 - (P1 + P2 + P3 + P4) is printed (about 2^-160).  With a 53-bit P3 (session
  9's first version) the rounding of k*P3 and the omitted k*(pi/2 - P1 - P2 - P3), each about
  0.5 ulp of y at the continued-fraction hard cases (|y| ~ 2^-51 for k ~ 5e5), gave 1.06 ulp.
* the kernels on |y| <= pi/4 (z = y^2), as polynomials in z fitted by mpmath.chebyfit (Chebyshev
  interpolation, near-minimax) and rounded to doubles:
      sin y = y + y z S(z),            S(z) ~ (sin y - y) / y^3,           S1..S7
      cos y = 1 - z/2 + z^2 C(z),      C(z) ~ (cos y - 1 + z/2) / z^2,     C1..C6
  with the maximum relative truncation error of the rounded polynomials over a fine grid
  (it is of the order of 1e-18, well under 0.1 ulp).

Run: python scripts/sincos_coeffs.py
"""
import mpmath as mp

mp.mp.prec = 200
NS, NC = 7, 6                   # coefficients of the sin and the cos kernel
ZMAX = (mp.pi / 4) ** 2 * mp.mpf("1.0001")   # a little beyond pi/4: k from a rounded x*2/pi


def split(v, bits):
    """v rounded to ``bits`` significant bits."""
    m, e = mp.frexp(v)
    return mp.ldexp(mp.nint(m * 2 ** bits), e - bits)


def fsin(z):
    if z == 0:
        return mp.mpf(-1) / 6
    y = mp.sqrt(z)
    return (mp.sin(y) - y) / (y * z)


def fcos(z):
    if z == 0:
        return mp.mpf(1) / 24
    y = mp.sqrt(z)
    return (mp.cos(y) - 1 + z / 2) / (z * z)


def fit(f, n):
    poly, _ = mp.chebyfit(f, [0, ZMAX], n, error=True)
    return [float(c) for c in reversed(poly)]      # c0 + c1 z + ...


def horner(cs, z):
    r = mp.mpf(0)
    for c in reversed(cs):
        r = r * z + mp.mpf(c)
    return r


def main():
    h = mp.pi / 2
    p1 = split(h, 33)
    p2 = split(h - p1, 33)
    p3 = split(h - p1 - p2, 33)
    p4 = mp.mpf(float(h - p1 - p2 - p3))
    print(f"P1 = {float(p1).hex()}  /* {float(p1)!r} */")
    print(f"P2 = {float(p2).hex()}  /* {float(p2)!r} */")
    print(f"P3 = {float(p3).hex()}  /* {float(p3)!r} */")
    print(f"P4 = {float(p4).hex()}  /* {float(p4)!r} */")
    print(f"2/pi = {float(2 / mp.pi).hex()}")
    print(f"pi/2 - (P1+P2+P3+P4) = {mp.nstr(h - p1 - p2 - p3 - p4, 5)}")
    S = fit(fsin, NS)
    C = fit(fcos, NC)
    for nm, cs in (("S", S), ("C", C)):
        for i, c in enumerate(cs):
            print(f"{nm}{i + 1} = {c.hex()}  /* {c!r} */")
    es = ec = mp.mpf(0)
    n = 4000
    for i in range(1, n + 1):
        y = mp.pi / 4 * i / n
        z = y * y
        es = max(es, abs((y + y * z * horner(S, z)) / mp.sin(y) - 1))
        ec = max(ec, abs((1 - z / 2 + z * z * horner(C, z)) / mp.cos(y) - 1))
    print(f"max relative truncation error on (0, pi/4]: sin {mp.nstr(es, 3)}, cos {mp.nstr(ec, 3)}"
          f" (half an ulp: {mp.nstr(mp.mpf(2) ** -53, 3)})")


if __name__ == "__main__":
    main()
