"""One record of the check: a printed equation, a numeric claim or a table, and its verdict."""
from __future__ import annotations

from dataclasses import dataclass, field, asdict
from typing import Literal

Kind = Literal["equation", "claim", "table"]
Status = Literal["agrees", "disagrees", "not-checked"]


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

    def to_json(self) -> dict:
        d = asdict(self)
        return {k: d[k] for k in ("id", "kind", "status", "residual", "detail", "corrected", "what", "printed", "evidence")}


def rel_residual(a, b, floor: float = 1e-300) -> float:
    """max |a - b| / max(|b|, |a|, floor), elementwise over arrays flattened."""
    import numpy as np

    a = np.asarray(a, dtype=float).ravel()
    b = np.asarray(b, dtype=float).ravel()
    scale = max(float(np.max(np.abs(a), initial=0.0)), float(np.max(np.abs(b), initial=0.0)), floor)
    return float(np.max(np.abs(a - b), initial=0.0) / scale)
