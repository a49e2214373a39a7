"""Run every check module and render the findings (terminal table, JSON records, Markdown report)."""
from __future__ import annotations

import importlib
import json
import types

import numpy as np

from .finding import Finding, fmt_margin

#: check modules, each exposing ``checks(ctx) -> list[Finding]``
MODULES = ("equations_ch34", "equations_ch5", "claims")


def make_context(samples: int = 20, seed: int = 1997) -> types.SimpleNamespace:
    return types.SimpleNamespace(samples=samples, seed=seed, rng=np.random.default_rng(seed))


def run(samples: int = 20, seed: int = 1997, modules=MODULES) -> list[Finding]:
    findings: list[Finding] = []
    for name in modules:
        mod = importlib.import_module(f"flexmex.derive.check.{name}")
        ctx = make_context(samples, seed)
        findings.extend(mod.checks(ctx))
    ids = [f.id for f in findings]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise RuntimeError(f"duplicate finding ids: {dup}")
    return findings


def _fmt_res(r) -> str:
    return "—" if r is None else f"{r:.1e}"


def table(findings: list[Finding]) -> str:
    """A plain-text table: id, what, status, residual, margin (factor to the tolerance)."""
    rows = [("id", "what", "status", "residual", "margin")]
    rows += [(f.id, f.what[:70], f.status, _fmt_res(f.residual), fmt_margin(f)) for f in findings]
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    counts = {s: sum(f.status == s for f in findings) for s in ("agrees", "disagrees", "not-checked")}
    lines.append("")
    lines.append(f"{len(findings)} findings: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    return "\n".join(lines) + "\n"


def to_json(findings: list[Finding]) -> str:
    return json.dumps([f.to_json() for f in findings], indent=2, sort_keys=True, default=_json_default) + "\n"


def _json_default(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    return str(o)


def markdown(findings: list[Finding]) -> str:
    """The check report: summary table, then every disagreement with printed and corrected forms."""
    out = ["# flexmex check: the seed's printed equations and claims against the derivation", ""]
    out.append("Margin: the factor between a verdict's residual and its tolerance, on the verdict's side "
               "(every verdict sits at least 100x away, or says why not; *exact*: residual 0; *note*: see the "
               "notes below).")
    out.append("")
    out.append("| id | kind | what | status | residual | tolerance | margin |")
    out.append("|---|---|---|---|---|---|---|")
    for f in findings:
        out.append(f"| {f.id} | {f.kind} | {f.what} | **{f.status}** | {_fmt_res(f.residual)} | "
                   f"{_fmt_res(f.tolerance)} | {fmt_margin(f)} |")
    out.append("")
    bad = [f for f in findings if f.status == "disagrees"]
    if bad:
        out.append("## Disagreements")
        out.append("")
    for f in bad:
        out.append(f"### {f.id} — {f.what}")
        out.append("")
        if f.printed:
            out.append("Printed:")
            out.append("")
            out.append(f"$$ {f.printed} $$")
            out.append("")
        if f.corrected:
            out.append("Corrected (agrees with the derivation):")
            out.append("")
            out.append(f"$$ {f.corrected} $$")
            out.append("")
        if f.detail:
            out.append(f"Evidence: {f.detail}")
            out.append("")
        if f.evidence:
            out.append("```json")
            out.append(json.dumps(f.evidence, indent=2, sort_keys=True, default=_json_default))
            out.append("```")
            out.append("")
    noted = [f for f in findings if f.margin_note]
    if noted:
        out.append("## Verdicts that do not rest on a residual-vs-tolerance margin")
        out.append("")
        for f in noted:
            out.append(f"- **{f.id}** ({f.status}): {f.margin_note}")
        out.append("")
    nc = [f for f in findings if f.status == "not-checked"]
    if nc:
        out.append("## Not checked")
        out.append("")
        for f in nc:
            out.append(f"- **{f.id}** ({f.what}): {f.detail}")
        out.append("")
    return "\n".join(out)
