"""The factorization's entries as quadratic forms in (cos d, sin d) (derive/emit/c.py:
trig_quadratic, TRIG_QUADRATIC; issue 13 goal 4).

Each gimballed device contributes to Phi's omega-omega block (seed eq. 71) and to its Schur
update products of parameter-scaled copies of a_s(delta), a_t(delta) (seed eqs. 25-26); with
the pass those are written in the monomials cos^2 d, cos d sin d (sin^2 d = 1 - cos^2 d) with
merged coefficients from prepare.  smallsat_cmg generated with the pass on and off (the C
compiled and called through ctypes, pd from each build's own prepare): rhs_prepared agrees
between the two and with the NumPy reference at random states (gimbal angles all round) and
parameters, and the pass has fewer operations (with it off the two builds are one program and
the count assertion fails)."""
from __future__ import annotations

import ctypes

import numpy as np
import pytest
import sympy as sp


D = ctypes.POINTER(ctypes.c_double)


def _arr(v):
    a = np.ascontiguousarray(v, dtype=float)
    return a, a.ctypes.data_as(D)


@pytest.fixture(scope="module")
def builds(emitter_variants):
    model, v = emitter_variants("smallsat_cmg.toml", ("TRIG_QUADRATIC",), "trig")
    return model, {on: (b["lib"], b["ctx"], b["nwork"]) for on, b in v.items()}


def test_trig_quadratic_same_rhs_fewer_operations(builds):
    model, out = builds
    name = model.name
    ctx0, ctx1 = out[False][1], out[True][1]
    # observed: smallsat_cmg 1160 -> 1145, pyramid4 537 -> 517, gmw4 (benchmarks/bench_basilisk.py) 637 -> 569
    assert ctx1["ops"]["rhs_prepared"] <= ctx0["ops"]["rhs_prepared"] - 10, \
        (ctx1["ops"]["rhs_prepared"], ctx0["ops"]["rhs_prepared"])
    num = model.numeric()
    ngim = sum(1 for d in model.devices if d.gimballed)
    assert ngim > 0
    rng = np.random.default_rng(11)
    p_def = num.default_params()
    nmod = sum(len(a.nu) for a in model.appendages)
    for _ in range(8):
        p = p_def * (1 + 0.02 * rng.standard_normal(p_def.size))
        kw = {"nu": 0.05 * rng.standard_normal(nmod), "mu": 0.1 * rng.standard_normal(nmod)} if nmod else {}
        x = num.state_from(p=p, q=rng.standard_normal(4), omega=0.05 * rng.standard_normal(3),
                           v=0.1 * rng.standard_normal(3), delta=rng.uniform(-np.pi, np.pi, ngim),
                           delta_dot=0.3 * rng.standard_normal(ngim), **kw)
        u = rng.standard_normal(num.nu)
        ref = num.rhs(x, u, p)
        scale = np.maximum(np.abs(ref), 1e-3 * np.max(np.abs(ref)))
        got = {}
        for on, (lib, ctx, nw) in out.items():
            pd, pdp = _arr(np.zeros(max(ctx["npd"], 1)))
            _, pp = _arr(p)
            assert getattr(lib, f"{name}_prepare")(pp, pdp) == 0
            xd, xdp = _arr(np.zeros(len(x)))
            _, xp = _arr(x)
            _, up = _arr(u)
            _, wp = _arr(np.zeros(max(nw, 1)))
            assert getattr(lib, f"{name}_rhs_prepared")(xp, up, pdp, xdp, wp) == 0
            assert np.all(np.abs(xd - ref) <= 1e-11 * scale), (on, np.max(np.abs(xd - ref) / scale))
            got[on] = xd
        assert np.all(np.abs(got[True] - got[False]) <= 1e-12 * scale)


# ---- the polynomial arithmetic of trig_quadratic (_TrigPoly) against sympy's Poly path

def test_trig_poly_is_sympys_poly_on_smallsat_cmg(monkeypatch):
    """Every monomial of the factorization of smallsat_cmg: where the DAG arithmetic
    (_TrigPoly.quadratic) decides, its verdict and terms are those of the sympy path
    (Poly(expand(e), C, S), _trig_quadratic_sympy) expression for expression (srepr); it decides
    all but a few, and finds quadratic forms (a break in the arithmetic -- a lost sin^2 = 1 -
    cos^2, a dropped term, a wrong sign -- shows up as a mismatch)."""
    from flexmex.derive.emit import c as cemit
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    sc = load_spacecraft(root / "configs" / "smallsat_cmg.toml")
    model = derive(sc)
    stats = {"decided": 0, "undecided": 0, "quadratic": 0}
    inner = cemit.trig_quadratic

    def checked(W, H):
        out = inner(W, H)                       # syncs H._trigpoly with H
        tp = H._trigpoly
        for m in W:
            fast = tp.quadratic(m)
            if fast is None:
                stats["undecided"] += 1
                continue
            ref = cemit._trig_quadratic_sympy(m, H)
            stats["decided"] += 1
            if ref:
                stats["quadratic"] += 1
                assert fast[0] == ref[0], (m, fast, ref)
                assert [(ij, sp.srepr(k)) for ij, k in fast[1]] == [(ij, sp.srepr(k)) for ij, k in ref[1]], m
            else:
                assert fast is False, (m, fast)
        return out

    monkeypatch.setattr(cemit, "trig_quadratic", checked)
    cemit.build(model, "configs/smallsat_cmg.toml", sc.sha256)
    # observed: 235 monomials decided (36 quadratic forms), 0 undecided
    assert stats["quadratic"] >= 10 and stats["decided"] >= 0.9 * (stats["decided"] + stats["undecided"]), stats


def test_trig_poly_cases():
    """The verdicts on hand-made monomials: a device's squared axis component (cos^2, cos sin,
    sin^2 -> 1 - cos^2 with expanded parameter coefficients), a state symbol, two angles, C
    under a division, degree 3 (not a quadratic form), and what the arithmetic leaves to sympy
    (a float, a square root of a parameter, a power beyond its degree cap) -- each the sympy
    path's answer where it decides."""
    from flexmex.derive.emit import c as cemit

    a, b, d, e, om = sp.symbols("a b delta eps omega", real=True)
    H = cemit.Hoister([a, b])
    w = sp.Symbol("fmx_w0")
    H.xdefs.append((w, a * sp.cos(d) - b * sp.sin(d), False))
    tp = cemit._TrigPoly(H)
    tp.sync()
    C, S = sp.cos(d), sp.sin(d)
    cases = {
        w ** 2: (d, [((0, 0), b ** 2), ((1, 1), -2 * a * b), ((2, 0), a ** 2 - b ** 2)]),
        w * C: (d, [((1, 1), -b), ((2, 0), a)]),
        3 * w * S: (d, [((0, 0), -3 * b), ((1, 1), 3 * a), ((2, 0), 3 * b)]),
        w * om: False,                          # a state symbol
        w * sp.cos(e): False,                   # two angles
        1 / w: False,                           # C, S under a division
        w ** 3: False,                          # degree 3
        sp.Float(0.5) * w ** 2: None,           # left to sympy
        sp.sqrt(a) * w: None,
        w ** 5: None,                           # beyond the degree cap
        w * (w - a * C): (d, [((0, 0), b ** 2), ((1, 1), -a * b), ((2, 0), -b ** 2)]),
    }
    undecided = {
        sp.Float(0.5) * w ** 2: (d, [((0, 0), sp.Float(0.5) * b ** 2), ((1, 1), sp.Float(-1.0) * a * b),
                                     ((2, 0), sp.Float(0.5) * a ** 2 - sp.Float(0.5) * b ** 2)]),
        sp.sqrt(a) * w: (d, [((0, 1), -sp.sqrt(a) * b), ((1, 0), a ** sp.Rational(3, 2))]),
        w ** 5: False,
    }
    for m, want in cases.items():
        got = tp.quadratic(m)
        assert got == want, (m, got, want)
        ref = cemit._trig_quadratic_sympy(m, H)
        if got is not None:
            assert got == ref, (m, got, ref)
        else:                                   # what sympy decides for the undecided ones
            assert ref == undecided[m], (m, ref, undecided[m])
