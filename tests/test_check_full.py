"""The whole check, as `flexmex check` and the main job (`flexmex run`) run it: it completes on
its default random samples and gives the findings the README reports.  (Its parts are tested
one by one in test_check_ch34.py / test_check_ch5.py; this is the end-to-end run, which once
stopped on a random hub that broke the mass-centre rule.)"""
from __future__ import annotations

from collections import Counter

from derive.check import runner


def test_full_check_runs_and_its_totals_are_the_readmes():
    findings = runner.run()
    counts = Counter(f.status for f in findings)
    assert len(findings) == 264
    assert counts == {"agrees": 224, "disagrees": 25, "not-checked": 15}, counts
    assert len({f.id for f in findings}) == len(findings)
    # every disagreement carries its corrected form or its evidence
    for f in findings:
        if f.status == "disagrees":
            assert f.corrected or f.evidence, f.id
