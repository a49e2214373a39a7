"""The Chapter 3-4 check (flexmex.derive.check.equations_ch34): runs on a small sample count and pins the
verdicts, so that any change of a transcription, of the model or of the check shows up here.

Every disagreement pinned below was inspected by hand against a derivation on paper:

* eq121 -- fifth term printed int (v_dot/l) v^T r0 dm; the deflection velocity is v_dot n^x r0 / l
  (eq. 119), so the v-mu cross term is int (v_dot/l) v^T n^x r0 dm (as a_4 of eq. 132 has it).
* eq124 -- printed m_beam v^T w^x c_b0 with c_b0 "the first moment of the undeformed beam";
  the factor m_beam is spurious (eq. 126 has none).
* eq144 -- printed v^x (dL/domega); the Boltzmann-Hamel equation has v^x (dL/dv) = v^x p
  (eqs. 20, 63, 158, 179, App. A eq. 382).
* eq169 -- printed 1/2 mu^T M3 mu; with M3 = (1/l^2) int rho psi psi^T (eq. 172) the modal
  kinetic energy is (l^2/2) mu^T M3 mu (as eqs. 175, 177, 194 print it).
"""
from __future__ import annotations

import ast
import inspect

import numpy as np
import pytest

from flexmex.derive.check import equations_ch34 as E
from flexmex.derive.check.finding import Finding
from flexmex.derive.seed import ch3, ch4

PINNED = {
    "agrees": {
        'eq6', 'eq8', 'eq10', 'eq11', 'eq12', 'eq13', 'eq15', 'eq18', 'eq20', 'eq21-22', 'eq23-24', 'eq25-26', 'eq29-30',
        'eq31-32', 'eq37', 'eq38', 'eq39', 'eq40', 'eq41', 'eq42', 'eq43-44', 'eq47-50', 'eq51', 'eq52', 'eq53-54', 'eq55',
        'eq56', 'eq57', 'eq58', 'eq59', 'eq61-62', 'eq63', 'eq64', 'eq65', 'eq66', 'eq67', 'eq68', 'eq69-70', 'eq71', 'eq72',
        'eq73-75', 'eq76', 'eq77', 'eq78', 'eq79', 'eq80', 'eq81-82', 'eq83', 'eq84', 'eq85', 'eq86', 'eq87', 'eq87-mixed',
        'eq88', 'eq89', 'eq90', 'eq97-101', 'eq102-103', 'eq104', 'eq105', 'eq106', 'eq107-108', 'eq113', 'eq116', 'eq117',
        'eq118-120', 'eq122', 'eq123', 'eq125', 'eq126', 'eq127', 'eq129', 'eq130', 'eq131', 'eq132', 'eq133', 'eq134',
        'eq135', 'eq136', 'eq137', 'eq138', 'eq139-141', 'eq143', 'eq147', 'eq148', 'eq149', 'eq150', 'eq151', 'eq152',
        'eq153', 'eq154', 'eq155', 'eq156', 'eq157', 'eq158', 'eq159', 'eq160-161', 'eq162', 'eq165', 'eq170-173', 'eq174',
        'eq175', 'eq176', 'eq177', 'eq178', 'eq179', 'eq180', 'eq181-182', 'eq183', 'eq184-194', 'eq186', 'eq187', 'eq188',
        'eq189-193', 'eq190', 'eq191', 'eq194', 'eq195', 'eq196', 'eq197', 'eq198', 'eq199', 'eq199-sys', 'eq200', 'eq201',
        'eq202', 'eq203', 'eq204', 'eq205', 'eq206', 'eq207', 'eq208', 'eq209', 'claim-eq184-spd', 'claim-order-ch34',
    },
    "disagrees": {'eq121', 'eq124', 'eq144', 'eq169'},
    "not-checked": {
        'eq1-2', 'eq3', 'eq4-5', 'eq7', 'eq16-17', 'eq19', 'eq33-36', 'eq45-46', 'eq60', 'eq91-96', 'eq109-112',
        'eq114-115', 'eq142', 'eq145-146', 'eq163-168',
    },
}


@pytest.fixture(scope="module")
def findings() -> list[Finding]:
    return E.checks({"samples": 2, "seed": 4242})


def test_pinned_verdicts(findings):
    got = {(f.id, f.status) for f in findings}
    want = {(i, st) for st, ids in PINNED.items() for i in ids}
    assert got == want, f"new/changed: {sorted(got - want)}; missing: {sorted(want - got)}"


def test_ids_unique_and_well_formed(findings):
    ids = [f.id for f in findings]
    assert len(ids) == len(set(ids))
    for f in findings:
        assert f.kind in ("equation", "claim", "table")
        assert f.status in ("agrees", "disagrees", "not-checked")
        assert f.detail
        f.to_json()  # serialisable


def test_disagreements_carry_corrected_form_and_evidence(findings):
    for f in findings:
        if f.status == "disagrees":
            assert f.corrected, f.id
            assert f.evidence and "printed" in f.evidence and "model" in f.evidence and "x" in f.evidence, f.id
            assert "corrected form residual" in f.detail, f.id
            rc = float(f.detail.split("corrected form residual ")[1].split()[0].rstrip(";"))
            assert rc <= E.TOL, (f.id, rc)
            assert f.residual > 1e-3, f.id      # a real discrepancy, not round-off
        elif f.status == "agrees":
            assert f.residual is not None and f.residual <= E.TOL and not f.corrected, f.id


def test_printed_latex_attached(findings):
    for f in findings:
        if f.id.startswith("eq") and f.status != "not-checked" and f.id not in ("eq87-mixed", "eq199-sys"):
            assert f.printed, f.id


def test_transcriptions_do_not_import_the_derivation():
    """RULE (independence): flexmex.derive.seed.* never imports the model, the energies or the modes."""
    for mod in (ch3, ch4):
        tree = ast.parse(inspect.getsource(mod))
        names = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom):
                names.add(("." * node.level) + (node.module or ""))
        assert not any(n.split(".")[-1] in ("model", "energy", "kinematics", "modes", "numeric") for n in names), names


def test_seed_typos_are_transcribed_as_printed():
    """The four printed forms that disagree are evaluated as printed, not silently fixed."""
    rng = np.random.default_rng(0)
    m1, m2, M3 = rng.normal(size=2), rng.normal(size=2), np.diag(rng.uniform(1, 2, size=2))
    nu, mu = rng.normal(size=2), rng.normal(size=2)
    a = (0.0, 0.0, 0.0, 0.0, 0.0)
    assert ch4.eq_169(a, m1, m2, M3, nu, mu) == pytest.approx(0.5 * mu @ M3 @ mu)           # 1/2, not l^2/2
    w, v, h, p = rng.normal(size=(4, 3))
    _, hd = ch4.eq_143_144(p, h, w, v, np.zeros(3), np.zeros(3))
    assert hd == pytest.approx(-np.cross(w, h) - np.cross(v, h))                            # v x dL/domega
    b, r0 = np.array([0.3, 0.0, 0.0]), np.array([0.0, 2.0, 0.0])
    _, rhs = ch4.eq_124(v, w, b, r0, np.array([0, 0, 1.0]), 0.5, 2.0, lambda x: 0 * x)
    mb, cb, _ = ch4.beam_rigid_moments(b, r0, 0.5, 2.0)
    assert rhs == pytest.approx(mb * v @ np.cross(w, cb))                                   # m_beam factor kept


def test_random_spacecraft_are_physical_bodies():
    """The check's random spacecraft pass every rule of the spacecraft file (flexmex.derive.rules via
    flexmex.derive.spec), incl. the mass-centre rule: a random hub whose first moment made the inertia
    about its mass centre impossible once stopped the full check (`flexmex run`)."""
    import numpy as np

    from flexmex.derive.check.equations_ch34 import STRUCTURES, random_spec
    from flexmex.derive.spec import spacecraft_from_dict

    rng = np.random.default_rng(2026)
    for key, (kinds, modes) in sorted(STRUCTURES.items()):
        for _ in range(200):
            sc = spacecraft_from_dict(random_spec(rng, kinds, modes), "<random>")
            assert sc.hub.mass > 0
