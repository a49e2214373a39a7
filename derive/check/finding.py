"""One record of the check: a printed equation, a numeric claim or a table, and its verdict.

Every numeric verdict compares a non-negative ``residual`` (how far the printed statement is
from the derivation, relative) with a ``tolerance``: ``agrees`` when residual <= tolerance.
Its ``margin`` is the factor between the two, on whichever side the residual falls
(tolerance / residual when it agrees, residual / tolerance when it disagrees).  The rule
(:data:`MIN_MARGIN`, enforced by ``tests/test_check_full.py``): every verdict sits at least
100x away from its tolerance, so no libm, CPU or compiler difference can flip it -- or the
finding says why not in ``margin_note``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, asdict
from typing import Literal

Kind = Literal["equation", "claim", "table"]
Status = Literal["agrees", "disagrees", "not-checked"]

#: a verdict's residual must be at least this factor away from its tolerance (either side)
MIN_MARGIN = 100.0


@dataclass(frozen=True)
class Finding:
    id: str                      # "eq66", "eq186-194", "claim-eq271", "table2"
    kind: Kind
    what: str                    # one line: what is compared
    status: Status
    residual: float | None       # max relative residual over the samples (None if not numeric)
    detail: str = ""             # how it was checked: samples, method, tolerance; evidence
    corrected: str = ""          # LaTeX of the corrected form (empty when it agrees)
    printed: str = ""            # LaTeX of the printed form
    evidence: dict = field(default_factory=dict)   # e.g. a counterexample state
    tolerance: float | None = None                 # agrees iff residual <= tolerance
    margin_note: str = ""        # why the verdict cannot rest on a residual-vs-tolerance margin

    @property
    def margin(self) -> float | None:
        """Factor between residual and tolerance on the verdict's side (inf for an exact 0)."""
        if self.residual is None or self.tolerance is None:
            return None
        r, tol = abs(self.residual), self.tolerance
        if r <= tol:
            return math.inf if r == 0.0 else tol / r
        return r / tol

    def to_json(self) -> dict:
        d = asdict(self)
        out = {k: d[k] for k in ("id", "kind", "status", "residual", "tolerance", "detail", "corrected", "what",
                                 "printed", "evidence", "margin_note")}
        m = self.margin
        out["margin"] = None if m is None else ("inf" if math.isinf(m) else m)
        return out


def margin_violations(findings, min_margin: float = MIN_MARGIN) -> list[str]:
    """Ids of the numeric verdicts within ``min_margin`` of their tolerance (or without a
    tolerance) that do not document why in ``margin_note``; empty when the rule holds."""
    bad = []
    for f in findings:
        if f.status == "not-checked" or f.margin_note:
            continue
        m = f.margin
        if m is None or m < min_margin:
            bad.append(f.id)
    return bad


def fmt_margin(f: "Finding") -> str:
    m = f.margin
    if m is None:
        return "note" if f.margin_note else "—"
    return "exact" if math.isinf(m) else f"{m:.0e}"


def verdict(residual: float | None, tolerance: float) -> Status:
    """The one rule: agrees iff residual <= tolerance (a missing residual disagrees)."""
    return "agrees" if (residual is not None and residual <= tolerance) else "disagrees"


def rel_residual(a, b, floor: float = 1e-300) -> float:
    """max |a - b| / max(|b|, |a|, floor), elementwise over arrays flattened."""
    import numpy as np

    a = np.asarray(a, dtype=float).ravel()
    b = np.asarray(b, dtype=float).ravel()
    scale = max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)), floor)
    return float(np.max(np.abs(a - b), initial=0.0) / scale)
