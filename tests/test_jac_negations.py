"""Negated partials in the forward-mode Jacobian (derive/emit/c.py: INLINE_NEGATIONS in
_value_number; issue 13 goal 2).

A local partial that is only a negated symbol (-pd[k], -t: ~150 of them on smallsat_cmg) is
not a temporary of its own: its readers take -s, which their sums print as a subtraction.
smallsat_cmg's rhs_jac_prepared program is planned with the pass off and on, printed by the
emitter's printer and run as Python (as tests/test_jac_preacc.py does) at random x, u and
positive pd: the Jacobians agree to rounding, and the program with the pass has no
temporary that is a bare negation (without it the count assertion fails)."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

ROOT = Path(__file__).resolve().parents[1]
NEG = re.compile(r"^const double t\d+ = -(pd\[\d+\]|t\d+);$")


@pytest.fixture(scope="module")
def programs(jac_program_variants):
    return jac_program_variants(derive(load_spacecraft(ROOT / "configs" / "smallsat_cmg.toml")), "INLINE_NEGATIONS")


def test_negated_partials_are_not_temporaries(programs, run_jac_program):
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
        for A, B in zip(run_jac_program(off, x, u, pd, nnz), run_jac_program(on, x, u, pd, nnz)):
            assert np.all(np.isfinite(A))
            scale = max(np.max(np.abs(A)), 1e-300)
            assert np.max(np.abs(A - B)) <= 1e-12 * scale, np.max(np.abs(A - B)) / scale
