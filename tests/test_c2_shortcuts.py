"""Session 10 round 2 (derive/emit/c.py): work the C build no longer does twice gives what doing it
twice gave -- p0 CSE'd and printed once and retargeted to pbar (c._retarget), the arrays a CSE'd
block reads taken off a free-symbol memo that already holds its expressions (_cse_code's fmemo)."""
from __future__ import annotations

import pytest
import sympy as sp

from flexmex.derive.emit import c


@pytest.fixture(scope="module")
def cmg():
    from flexmex.derive.emit.pipeline import CONFIG_DIR
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft

    return derive(load_spacecraft(CONFIG_DIR / "smallsat_cmg.toml"))


def _names(m):
    names, arg_of = {}, {}
    for arr, vs in (("x", m.states), ("p", m.params), ("vbar", m.velocities), ("u", m.inputs)):
        for i, v in enumerate(vs):
            names[v.symbol] = f"{arr}[{i}]"
            arg_of[v.symbol] = arr
    return names, arg_of


def test_retarget_is_a_second_cse_code(cmg):
    """p0 into pbar (capi): the retargeted p0 block equals _cse_code of p0 with pbar's targets,
    line for line, with the same operation count and arrays read."""
    names, arg_of = _names(cmg)
    nv = len(cmg.p0)
    p0 = c._cse_code(list(cmg.p0), [f"p0[{i}]" for i in range(nv)], c._Printer(names), "t", arg_of)
    ref = c._cse_code(list(cmg.p0), [f"pbar[{i}]" for i in range(nv)], c._Printer(names), "t", arg_of)
    got = c._retarget(p0, [f"pbar[{i}]" for i in range(nv)])
    assert any(line.startswith("const double ") for line in ref.lines)      # temporaries to keep
    assert got.lines == ref.lines and got.ops == ref.ops and got.uses == ref.uses
    assert p0.lines[-1].startswith(f"p0[{nv - 1}] = ")                        # p0code itself unchanged


def test_cse_code_uses_from_a_shared_memo(cmg):
    """_cse_code with a free-symbol memo filled by other walks (check_args in build) reads the
    same arrays as with its own memo; a memo of the other expressions does not leak into it."""
    names, arg_of = _names(cmg)
    ex = [cmg.T, cmg.V]
    own = c._cse_code(ex, ["TV[0]", "TV[1]"], c._Printer(names), "t", arg_of)
    memo: dict = {}
    for e in list(cmg.xdot) + ex:
        c.free_symbols(sp.sympify(e), memo)
    shared = c._cse_code(ex, ["TV[0]", "TV[1]"], c._Printer(names), "t", arg_of, memo)
    assert own.uses == shared.uses == {"x", "p", "vbar"}
    assert own.lines == shared.lines and own.ops == shared.ops
    power = c._cse_code([cmg.power], ["P[0]"], c._Printer(names), "t", arg_of, memo)
    assert "u" in power.uses          # power reads the inputs (T and V do not)


def test_could_neg_ties_are_sympys():
    """A sum with as many negative terms as others: could_neg's answer with distribute off (as in
    build: False without sympy's two sort keys) and on (sympy's own tie rule) is sympy's."""
    from sympy.core.parameters import distribute

    x, y, z = sp.symbols("x y z")
    ties = [x - y, y - x, x - 1, 1 - x, sp.Float(2.5) - x, x - sp.Float(2.5), x * y - 2 * x,
            2 * x - x * y, x - y + z * y - 3 * z, -x + y - sp.Rational(1, 3) * z + 4 * x * z,
            sp.sin(x) - sp.cos(y), sp.cos(y) - sp.sin(x)]
    seen = set()
    for on in (False, True):
        with distribute(on):
            for e in ties:
                assert e.is_Add and 2 * sum(c.could_neg(a) for a in e.args) == len(e.args), e
                ref = e.could_extract_minus_sign()
                assert c.could_neg(e) is ref, (on, e)
                seen.add((on, ref))
    assert (True, True) in seen and (True, False) in seen     # sympy's rule decides both ways
    assert seen >= {(False, False)}
