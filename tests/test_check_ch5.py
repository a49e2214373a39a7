"""Pins the findings of the Chapter 5-6 / appendix check (flexmex.derive.check.equations_ch5, claims).

Every disagreement below was inspected by hand (see the finding's detail/evidence):
eq245 (star bracketing), eq258/eq259 (S^T S for a rectangular S), eq306-308 (signs of
d/dt dF/ddelta), eq313 (first factor of V_h_dot), eq319 (missing 1/h_c^T h_c), eq347
(transposed direction cosines), eq380 (p_dot for h_c_dot), the claims on det units, the
"seven orders", global asymptotic stability (q = -q_f), K1 = 0, eq. 236's left side, the
PSD argument 320-323 and the stability claim of 324, the orthogonal-cluster principal-axis
maximum (sqrt 2) and SPM threshold, 408 => 409, the MW "hyper-ellipsoid" for N > 3, the
nullity of dF/ddelta, and Table 8's list lengths.
"""
from __future__ import annotations

import json
import re
import types
from pathlib import Path

import pytest

PINNED = {
    "eq210-212": "agrees",
    "eq216": "agrees",
    "eq218-219": "agrees",
    "eq215": "agrees",
    "eq213": "agrees",
    "eq214": "agrees",
    "eq217": "agrees",
    "eq220": "agrees",
    "eq224": "agrees",
    "eq229": "agrees",
    "eq227": "agrees",
    "eq228": "agrees",
    "eq232": "agrees",
    "eq234": "agrees",
    "eq232b": "agrees",
    "eq233": "agrees",
    "eq235": "agrees",
    "eq240": "agrees",
    "eq240-line1": "agrees",
    "eq241": "agrees",
    "eq239-242": "agrees",
    "eq236-238": "agrees",
    "eq245": "disagrees",
    "eq247-248": "agrees",
    "eq253-254": "agrees",
    "eq255-257": "agrees",
    "eq260-261": "agrees",
    "eq264": "agrees",
    "eq265-266": "agrees",
    "eq267": "agrees",
    "eq268": "agrees",
    "eq258": "disagrees",
    "eq259": "disagrees",
    "eq273-278": "agrees",
    "eq283-286": "agrees",
    "eq284-285": "agrees",
    "eq287-293": "agrees",
    "eq294": "agrees",
    "eq296-298": "agrees",
    "eq300-302": "agrees",
    "eq305": "agrees",
    "eq306-308": "disagrees",
    "eq309-311": "agrees",
    "eq313": "disagrees",
    "eq314-315": "agrees",
    "eq316-317": "agrees",
    "eq318": "agrees",
    "eq319": "disagrees",
    "eq326-328": "agrees",
    "eq330": "agrees",
    "eq331": "agrees",
    "eq333-335": "agrees",
    "eq340-343": "agrees",
    "eq347": "disagrees",
    "eq351-353": "agrees",
    "eq355-356": "agrees",
    "eq357-358": "agrees",
    "eq364-366": "agrees",
    "eq367-368": "agrees",
    "eq354": "agrees",
    "eq225-226": "agrees",
    "eq369-371": "agrees",
    "eq359-360": "agrees",
    "eq361-362": "agrees",
    "eq372-375": "agrees",
    "eq376-377": "agrees",
    "eq380": "disagrees",
    "eq381-382": "agrees",
    "eq383": "agrees",
    "eq384-390": "agrees",
    "eq392-393": "agrees",
    "eq394-395": "agrees",
    "eq396-400": "agrees",
    "eq397": "agrees",
    "eq401-408": "agrees",
    "claim-eq271": "agrees",
    "claim-eq269": "agrees",
    "claim-eq270": "agrees",
    "claim-eq279-281": "agrees",
    "claim-eq280-282-scale": "agrees",
    "claim-sec534-det-units": "disagrees",
    "claim-sec534-seven-orders": "disagrees",
    "claim-eq232-gas": "disagrees",
    "claim-sec52-K1-zero": "disagrees",
    "claim-eq236-lhs": "disagrees",
    "claim-eq324-suff": "agrees",
    "claim-eq320-323": "disagrees",
    "claim-eq324-stability": "disagrees",
    "claim-eq325": "agrees",
    "claim-appB": "agrees",
    "claim-appC-attractor": "agrees",
    "claim-appC-local": "agrees",
    "claim-appD-max-norm": "agrees",
    "claim-appD-max-component": "agrees",
    "claim-appD-min": "agrees",
    "claim-sec614-principal-axis": "disagrees",
    "claim-sec614-spm-limit": "disagrees",
    "claim-eq408-409": "disagrees",
    "claim-eq296-ellipsoid": "disagrees",
    "claim-eq305-nullity": "disagrees",
    "claim-sec55-necessary": "agrees",
    "claim-eq329": "agrees",
    "claim-sec612-ratio": "agrees",
    "claim-table4-period": "agrees",
    "claim-table7-frequencies": "agrees",
    "claim-eq336": "agrees",
    "claim-eq337": "agrees",
    "table2": "agrees",
    "table8": "disagrees",
    "table4-7": "agrees",
}


@pytest.fixture(scope="module")
def findings():
    from flexmex.derive.check import claims, equations_ch5

    ctx = types.SimpleNamespace(samples=2, seed=1997)
    return equations_ch5.checks(ctx) + claims.checks(ctx)


def test_no_check_failed_to_run(findings):
    broken = [(f.id, f.detail[:300]) for f in findings if f.status == "not-checked"]
    assert not broken


def test_statuses_pinned(findings):
    got = {f.id: f.status for f in findings}
    assert len(got) == len(findings), "duplicate finding ids"
    diff = {k: (PINNED.get(k), got.get(k)) for k in set(PINNED) | set(got) if PINNED.get(k) != got.get(k)}
    assert not diff, diff


def test_disagreements_are_documented(findings):
    for f in findings:
        assert f.kind in ("equation", "claim", "table")
        assert f.detail
        if f.status == "disagrees":
            assert f.corrected, f.id
        json.dumps(f.to_json())


def test_printed_latex_attached(findings):
    missing = [f.id for f in findings if f.kind == "equation" and not f.printed]
    assert not missing


def test_seed_transcriptions_cover_210_to_412():
    keys = set()
    root = Path(__file__).resolve().parents[1] / "derive" / "seed"
    for name in ("ch5.py", "ch6.py", "appendix.py"):
        keys |= {int(k) for k in re.findall(r'"eq(\d+)"', (root / name).read_text())}
    assert [n for n in range(210, 413) if n not in keys] == []
