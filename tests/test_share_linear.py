"""Shared linear parts of Phi and the one-sum output check (derive/emit/c.py:
share_linear_parts, _output_check; issue 13 goal 2).

smallsat_mw's omega-v block of Phi carries the appendage's modal first moment: its
off-diagonal entries are the same linear form in the modal coordinates up to sign, which
share_linear_parts computes once.  The generator is run with both passes on and with both off
(the C compiled and called through ctypes, pd from each build's own prepare): rhs_prepared
agrees between the two and with the NumPy reference at random states and parameters, and the
shared program has fewer operations (with the passes off the two builds are one program and
the count assertion fails).  The output check: finite inputs whose outputs overflow, or whose
outputs are finite but sum past DBL_MAX, give the same code and the same (bit-identical)
xdot from both builds.  The deferred input check (DEFER_INPUT_CHECK: x and u scanned only
when the program fails): every entry of x and u set to NaN, +Inf or -Inf in turn gives code 1
and leaves xdot untouched, in both builds."""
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
    model, v = emitter_variants("smallsat_mw.toml", ("SHARE_LINEAR", "SUM_CHECK", "DEFER_INPUT_CHECK"), "share")
    return model, {on: (b["lib"], b["ctx"], b["c"], b["nwork"]) for on, b in v.items()}


def _rhs(lib, name, npd, nwork, x, u, p):
    pd, pdp = _arr(np.zeros(max(npd, 1)))
    _, pp = _arr(p)
    assert getattr(lib, f"{name}_prepare")(pp, pdp) == 0
    xd, xdp = _arr(np.zeros(len(x)))
    _, xp = _arr(x)
    _, up = _arr(u)
    _, wp = _arr(np.zeros(max(nwork, 1)))
    rc = getattr(lib, f"{name}_rhs_prepared")(xp, up, pdp, xdp, wp)
    return rc, xd


def test_shared_linear_parts_same_rhs_fewer_operations(builds):
    model, out = builds
    name = model.name
    (_, ctx0, src0, _), (_, ctx1, src1, _) = out[False], out[True]
    # the omega-v forms: hubble 2049 -> 1898 flops with both passes; smallsat_mw 944 -> 863
    assert ctx1["ops"]["rhs_prepared"] <= ctx0["ops"]["rhs_prepared"] - 20, \
        (ctx1["ops"]["rhs_prepared"], ctx0["ops"]["rhs_prepared"])
    assert "osum - osum == 0.0" in src1 and "osum" not in src0
    num = model.numeric()
    rng = np.random.default_rng(7)
    p_def = num.default_params()
    nmod = sum(len(a.nu) for a in model.appendages)
    assert nmod > 0
    for _ in range(8):
        p = p_def * (1 + 0.02 * rng.standard_normal(p_def.size))
        x = num.state_from(p=p, q=rng.standard_normal(4), omega=0.05 * rng.standard_normal(3),
                           v=0.1 * rng.standard_normal(3), nu=0.05 * rng.standard_normal(nmod),
                           mu=0.1 * rng.standard_normal(nmod))
        u = rng.standard_normal(num.nu)
        ref = num.rhs(x, u, p)
        scale = np.maximum(np.abs(ref), 1e-3 * np.max(np.abs(ref)))
        got = {}
        for on, (lib, ctx, _, nw) in out.items():
            rc, xd = _rhs(lib, name, ctx["npd"], nw, x, u, p)
            assert rc == 0
            assert np.all(np.abs(xd - ref) <= 1e-11 * scale), (on, np.max(np.abs(xd - ref) / scale))
            got[on] = xd
        assert np.all(np.abs(got[True] - got[False]) <= 1e-12 * scale)


def test_output_check_overflow_same_code_and_values(builds):
    """u at the edge of the double range: outputs that overflow (written, code 0) and outputs
    that are finite but whose sum overflows (the one-sum check fires, the callers recompute
    without it: the same values, code 0)."""
    model, out = builds
    name = model.name
    num = model.numeric()
    p = num.default_params()
    x = num.state_from(p=p, q=np.array([1.0, 0.0, 0.0, 0.0]))
    for u in (np.full(num.nu, 1.7e308), np.concatenate([[1.0e308, 1.0e308], np.zeros(num.nu - 2)])):
        res = {on: _rhs(lib, name, ctx["npd"], nw, x, u, p) for on, (lib, ctx, _, nw) in out.items()}
        assert res[True][0] == res[False][0] == 0
        assert np.array_equal(res[True][1], res[False][1], equal_nan=True)
    # the second case really is a finite result whose sum overflows
    with np.errstate(over="ignore"):
        assert np.all(np.isfinite(res[True][1])) and not np.isfinite(np.sum(res[True][1]))


def test_deferred_input_check_codes(builds):
    model, out = builds
    name = model.name
    num = model.numeric()
    p = num.default_params()
    x0 = num.state_from(p=p, q=np.array([1.0, 0.0, 0.0, 0.0]), omega=(0.01, -0.02, 0.03))
    u0 = 0.1 * np.ones(num.nu)
    _, ctx1, src1, _ = out[True]
    _, ctx0, src0, _ = out[False]
    assert ctx1["xu_deferred"] and not ctx0["xu_deferred"]
    body = src1[src1.index(f"int {name}_rhs_prepared("):]
    body = body[: body.index("\n}\n")]
    # no unconditional scan up front (the one before the program only when a pd pivot fails)
    assert body.index(f"if (!{name}_finite_(x,") > body.index(f"{name}_rhs_core_(")
    assert f"if (!{name}_finite_(x," in src0[src0.index(f"int {name}_rhs_prepared("):][:400]
    for on, (lib, ctx, _, nw) in out.items():
        pd, pdp = _arr(np.zeros(max(ctx["npd"], 1)))
        _, pp = _arr(p)
        assert getattr(lib, f"{name}_prepare")(pp, pdp) == 0
        _, wp = _arr(np.zeros(max(nw, 1)))
        f = getattr(lib, f"{name}_rhs_prepared")
        for vec in ("x", "u"):
            for i in range(num.nx if vec == "x" else num.nu):
                for bad in (np.nan, np.inf, -np.inf):
                    x, u = x0.copy(), u0.copy()
                    (x if vec == "x" else u)[i] = bad
                    xd, xdp = _arr(np.full(num.nx, 7.0))
                    _, xp = _arr(x)
                    _, up = _arr(u)
                    assert f(xp, up, pdp, xdp, wp) == 1, (on, vec, i, bad)
                    assert np.all(xd == 7.0), (on, vec, i, bad)
