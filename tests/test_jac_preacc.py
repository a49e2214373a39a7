"""Preaccumulation in the forward-mode Jacobian (derive/emit/c.py: forward_jacobian, issue 13
goal 2): the program with temporaries eliminated computes the same Jacobian as plain forward
mode (the chain rule re-associated) with far fewer operations.

Both programs of smallsat_cmg's rhs_jac_prepared are printed by the emitter's own printer and
run here as Python (the printed C statements are valid Python expressions over x, u, pd) at
random x, u and random positive pd: they must agree to rounding at every entry, and the
preaccumulated one must need at least 20 % fewer flops (measured 29 %: 13301 -> 9424; with
preaccumulation off the two are the same program and the test fails).  The generated C of
every model is checked against casadi.jacobian in tests/test_capi.py."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from sympy.core.parameters import distribute

from flexmex.derive.emit import c as cemit
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def model():
    return derive(load_spacecraft(ROOT / "configs" / "smallsat_cmg.toml"))


@pytest.fixture(scope="module")
def programs(model, jac_program_variants):
    return jac_program_variants(model, "PREACC")


def test_preaccumulated_jacobian_equals_forward_mode(programs, run_jac_program):
    out, nx, nu, npd = programs
    (plain, pats0), (pre, pats1) = out[False], out[True]
    assert pats0 == pats1                                   # same structural pattern
    assert pre.ops <= 0.8 * plain.ops, (pre.ops, plain.ops)
    nnz = (len(pats0[0][1]), len(pats0[1][1]))
    rng = np.random.default_rng(13)
    for _ in range(4):
        x = rng.uniform(-1.0, 1.0, nx)
        u = rng.uniform(-1.0, 1.0, nu)
        pd = rng.uniform(0.5, 1.5, npd)
        a = run_jac_program(plain, x, u, pd, nnz)
        b = run_jac_program(pre, x, u, pd, nnz)
        for A, B in zip(a, b):
            assert np.all(np.isfinite(A))
            scale = max(np.max(np.abs(A)), 1e-300)
            assert np.max(np.abs(A - B)) <= 1e-11 * scale, np.max(np.abs(A - B)) / scale


def _repeated_sums(prog) -> int:
    """Sums of the program that are some temporary's whole definition and occur again inside
    another statement's expression."""
    defs = {nd.expr: nd.lhs for nd in prog if not isinstance(nd.lhs, str) and nd.expr.is_Add}
    n = 0
    for nd in prog:
        stack = list(nd.expr.args)
        while stack:
            a = stack.pop()
            if a.is_Add and a in defs and defs[a] != nd.lhs:
                n += 1
            stack += a.args
    return n


def test_sums_with_a_temporary_are_not_recomputed(model):
    """derive/emit/c.py share_sums (after cse, in plan): on smallsat_cmg's rhs_prepared the
    sums t12 + t13 (the rotated gimbal axes) that SymEngine's distribution rebuilds inside the
    momentum rates reuse their temporaries (9 additions; without the pass the check finds them).
    With trig_quadratic the gimbal axes leave Phi's entries and the case does not arise, so the
    pass is checked on the normal form without it."""
    found = {}
    for on in (False, True):
        saved = cemit.SHARE_SUMS, cemit.TRIG_QUADRATIC
        cemit.SHARE_SUMS, cemit.TRIG_QUADRATIC = on, False
        try:
            with distribute(False):
                st = cemit.analyse(model)
                found[on] = _repeated_sums(cemit.prepared_split(model, st).rhs)
        finally:
            cemit.SHARE_SUMS, cemit.TRIG_QUADRATIC = saved
    assert found[False] > 0                 # the case the pass is for exists
    assert found[True] == 0, found
