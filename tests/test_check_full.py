"""The whole check, as `flexmex check` and the main job (`flexmex run`) run it: it completes on
its default random samples and gives the findings the README reports.  (Its parts are tested
one by one in test_check_ch34.py / test_check_ch5.py; this is the end-to-end run, which once
stopped on a random hub that broke the mass-centre rule.)

And the rule that keeps verdicts from flipping on another machine (libm digits, BLAS, CPU):
every verdict's residual sits at least 100x from its tolerance, on either side, or the finding
says in ``margin_note`` why its verdict does not rest on such a margin."""
from __future__ import annotations

import json
import math
from collections import Counter

import pytest

from flexmex.derive.check import runner
from flexmex.derive.check.finding import MIN_MARGIN, Finding, margin_violations


@pytest.fixture(scope="module")
def findings():
    return runner.run()


def test_full_check_runs_and_its_totals_are_the_readmes(findings):
    counts = Counter(f.status for f in findings)
    assert len(findings) == 264
    assert counts == {"agrees": 224, "disagrees": 25, "not-checked": 15}, counts
    assert len({f.id for f in findings}) == len(findings)
    # every disagreement carries its corrected form or its evidence
    for f in findings:
        if f.status == "disagrees":
            assert f.corrected or f.evidence, f.id


def test_every_verdict_is_far_from_its_tolerance(findings):
    bad = {f.id: (f.residual, f.tolerance, f.margin) for f in findings if f.id in margin_violations(findings)}
    assert not bad, f"verdicts within {MIN_MARGIN:g}x of their tolerance, with no margin_note: {bad}"
    # the notes are the exception, not the rule: every equation of the seed has a numeric margin
    noted = [f.id for f in findings if f.margin_note]
    assert len(noted) <= 25, noted
    assert all(f.kind != "equation" or f.id in ("eq113", "eq258") for f in findings if f.margin_note), noted


def test_the_margin_rule_can_fail():
    near = Finding("x", "equation", "w", "agrees", 2e-11, tolerance=1e-9)           # 50x inside
    far = Finding("y", "equation", "w", "disagrees", 1e-2, tolerance=1e-9)
    noted = Finding("z", "claim", "w", "agrees", 0.3, tolerance=0.5, margin_note="judgment threshold")
    assert margin_violations([near, far, noted]) == ["x"]
    assert math.isclose(near.margin, 50.0) and math.isclose(far.margin, 1e7)
    assert Finding("e", "equation", "w", "agrees", 0.0, tolerance=1e-9).margin == math.inf


def test_margin_in_json_and_report(findings):
    recs = json.loads(runner.to_json(findings))
    by_id = {r["id"]: r for r in recs}
    assert all("margin" in r and "tolerance" in r for r in recs)
    assert by_id["eq326-328"]["status"] == "agrees" and by_id["eq326-328"]["margin"] not in (None,)
    m = by_id["eq326-328"]["margin"]
    assert m == "inf" or m >= 1e6, m
    md = runner.markdown(findings)
    assert "| margin |" in md and "## Verdicts that do not rest on a residual-vs-tolerance margin" in md
