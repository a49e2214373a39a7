"""Negated partials in the forward-mode Jacobian (derive/emit/c.py: INLINE_NEGATIONS in
_value_number; issue 13 goal 2).

A local partial that is only a negated symbol (-pd[k], -t: ~150 of them on smallsat_cmg) is
not a temporary of its own: its readers take -s, which their sums print as a subtraction.
smallsat_cmg's rhs_jac_prepared program is planned with the pass off and on, printed by the
emitter's printer and run as Python (as tests/test_jac_preacc.py does) at random x, u and
positive pd: the Jacobians agree to rounding, and the program with the pass has no
temporary that is a bare negation (without it the count assertion fails)."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from sympy.core.parameters import distribute

from flexmex.derive.emit import c as cemit
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

ROOT = Path(__file__).resolve().parents[1]
NEG = re.compile(r"^const double t\d+ = -(pd\[\d+\]|t\d+);$")


@pytest.fixture(scope="module")
def programs():
    model = derive(load_spacecraft(ROOT / "configs" / "smallsat_cmg.toml"))
    with distribute(False):
        st = cemit.analyse(model)
        sp_ = cemit.prepared_split(model, st)
    xs = [v.symbol for v in model.states]
    us = [v.symbol for v in model.inputs]
    nx, nu = len(xs), len(us)
    seeds = {s: j for j, s in enumerate(xs)}
    seeds.update({s: nx + j for j, s in enumerate(us)})
    names = {s: f"x[{i}]" for i, s in enumerate(xs)}
    names.update({s: f"u[{i}]" for i, s in enumerate(us)})
    names.update({sp_.hoister.placeholders[c]: f"pd[{k}]" for k, c in enumerate(sp_.pd)})

    def row(lhs):
        return int(lhs[len("xdot["):-1]) if lhs.startswith("xdot[") else None

    out = {}
    for on in (False, True):
        saved = cemit.INLINE_NEGATIONS
        cemit.INLINE_NEGATIONS = on
        try:
            order, pats = cemit._jac_program(sp_.rhs, seeds, row, [("Jx", nx, 0), ("Ju", nu, nx)])
        finally:
            cemit.INLINE_NEGATIONS = saved
        out[on] = (cemit.print_jac_program(order, names, "t"), pats)
    return out, nx, nu, len(sp_.pd)


def _run(code, x, u, pd, nnz):
    env = {"x": list(x), "u": list(u), "pd": list(pd), "Jx": [0.0] * nnz[0], "Ju": [0.0] * nnz[1],
           "sin": math.sin, "cos": math.cos, "sqrt": math.sqrt, "isfinite": math.isfinite}
    src = "\n".join(ln.replace("const double ", "").rstrip(";")
                    for ln in code.lines if not ln.startswith("if "))
    exec(compile(src, "<jac>", "exec"), env)
    return np.array(env["Jx"]), np.array(env["Ju"])


def test_negated_partials_are_not_temporaries(programs):
    out, nx, nu, npd = programs
    (off, pats0), (on, pats1) = out[False], out[True]
    assert pats0 == pats1
    n_off = sum(1 for ln in off.lines if NEG.match(ln))
    n_on = sum(1 for ln in on.lines if NEG.match(ln))
    assert n_off >= 50 and n_on == 0, (n_off, n_on)
    assert len(on.lines) <= len(off.lines) - n_off
    nnz = (len(pats0[0][1]), len(pats0[1][1]))
    rng = np.random.default_rng(29)
    for _ in range(3):
        x = rng.uniform(-1.0, 1.0, nx)
        u = rng.uniform(-1.0, 1.0, nu)
        pd = rng.uniform(0.5, 1.5, npd)
        for A, B in zip(_run(off, x, u, pd, nnz), _run(on, x, u, pd, nnz)):
            assert np.all(np.isfinite(A))
            scale = max(np.max(np.abs(A)), 1e-300)
            assert np.max(np.abs(A - B)) <= 1e-12 * scale, np.max(np.abs(A - B)) / scale
