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
