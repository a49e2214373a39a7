"""``out/REPORT.md``: the seed's statements about each reproduced example beside what this run shows.

Reads ``out/<scenario>/summary.json`` (written by :func:`flexmex.runtime.reproduction.scenarios.reproduce`) and,
when present, ``out/check.json`` (the equation/claim check of :mod:`flexmex.derive.check`).  For
every scenario: the parameters and where each comes from, the key metrics per run, and each
quoted statement of the seed with the measurement and a verdict (agrees / partly / differs /
n/a), followed by a list of every place where this run and the seed differ.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Iterable

from ..runs import write_text

VERDICT_MARK = {"agrees": "agrees", "partly": "partly", "differs": "**differs**", "n/a": "n/a"}

METRIC_ROWS = (
    ("final_attitude_error_deg", "final attitude error (deg)"),
    ("time_to_5deg_s", "time to stay within 5 deg (s)"),
    ("time_to_1deg_s", "time to stay within 1 deg (s)"),
    ("peak_omega_deg_s", "peak abs(omega) (deg/s)"),
    ("peak_gimbal_rate_deg_s", "peak abs(delta_dot) (deg/s)"),
    ("peak_gimbal_accel_deg_s2", "peak abs(delta_ddot) (deg/s^2)"),
    ("min_sigma33", "min sigma33 (eq. 280)"),
    ("t_min_sigma33_s", "time of min sigma33 (s)"),
    ("near_singular_intervals_s", "near-singular intervals, sigma33 < 0.2 (s)"),
    ("peak_appendage_energy_J", "peak appendage strain energy (J)"),
    ("appendage_energy_integral_Js", "time integral of strain energy (J s)"),
    ("peak_modal_deflection_m", "peak abs(nu_k,1) per appendage (m)"),
    ("peak_tip_deflection_m", "peak tip deflection per appendage (m)"),
    ("cluster_norm_deviation_Nms", "cluster-norm deviation (N m s)"),
    ("torque_error_mean_Nm", "mean abs(l_r - l_p) (N m)"),
    ("energy_balance_residual_rel", "energy-balance residual, relative"),
    ("quaternion_norm_drift", "quaternion norm drift, max abs(abs(q) - 1)"),
    ("inertial_momentum_drift_rel", "inertial angular-momentum drift, relative"),
    ("wall_s", "wall time (s)"),
)


def _fmt(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e5):
            return f"{v:.3g}"
        return f"{v:.4g}"
    if isinstance(v, list):
        if not v:
            return "none"
        if all(isinstance(x, list) for x in v):
            s = ", ".join("[" + ", ".join(_fmt(y) for y in x) + "]" for x in v[:6])
            return s + (f" (+{len(v) - 6})" if len(v) > 6 else "")
        return ", ".join(_fmt(x) for x in v)
    return str(v).replace("|", "\\|")


def _md(s: str) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def load_summaries(out: Path, names: Iterable[str] | None = None) -> dict[str, dict]:
    """The summaries of the scenarios ``names`` (in that order; None: every ``out/*/summary.json``,
    sorted by name) that are present under ``out``."""
    if names is None:
        names = sorted(p.parent.name for p in Path(out).glob("*/summary.json"))
    found = {}
    for name in names:
        p = Path(out) / name / "summary.json"
        if p.is_file():
            try:
                found[name] = json.loads(p.read_text())
            except ValueError:
                continue
    return found


def _check_section(out: Path) -> list[str]:
    p = Path(out) / "check.json"
    if not p.is_file():
        return []
    try:
        findings = json.loads(p.read_text())
    except ValueError:
        return ["_check.json could not be read._", ""]
    counts: dict[str, int] = {}
    for f in findings:
        counts[f.get("status", "?")] = counts.get(f.get("status", "?"), 0) + 1
    lines = ["## The seed's equations and claims against the derivation", "",
             f"{len(findings)} findings: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
             + " (details: [check.md](check.md), [check.json](check.json)).", ""]
    bad = [f for f in findings if f.get("status") == "disagrees"]
    if bad:
        lines += ["| id | what | residual |", "|---|---|---|"]
        for f in bad:
            r = f.get("residual")
            lines.append(f"| {f.get('id')} | {_md(f.get('what', ''))} | {_fmt(r)} |")
        lines.append("")
    return lines


def render(out: Path, notes: Iterable[str] = (), names: Iterable[str] | None = None) -> str:
    """REPORT.md for the scenarios ``names`` (their order; the caller passes
    ``flexmex.runtime.reproduction.scenarios.SCENARIOS``, which this module does not import)."""
    out = Path(out)
    summ = load_summaries(out, names)
    L = ["# flexmex: reproduction of K. A. Ford (AFIT 1997), Chapters 5-6", ""]
    notes = list(notes)
    if notes:
        L += ["## Notes from this run", ""] + [f"- {n}" for n in notes] + [""]
    L += _check_section(out)
    if not summ:
        L += ["No scenario has been reproduced into this folder (run `flexmex reproduce`).", ""]
        return "\n".join(L) + "\n"
    L += ["## Scenarios", "", "| scenario | spacecraft | seed | runs | statements: agree / partly / differ |",
          "|---|---|---|---|---|"]
    differ_list = []
    for name, s in summ.items():
        v = [c["verdict"] for c in s.get("claims", [])]
        L.append(f"| [{name}](#{name.replace('_', '-')}) | {s['spacecraft']} | {_md(s['figures'])} | "
                 f"{', '.join(s['runs'])} | {v.count('agrees')} / {v.count('partly')} / {v.count('differs')} |")
        for c in s.get("claims", []):
            if c["verdict"] in ("differs", "partly"):
                differ_list.append((name, c))
    L.append("")
    for name, s in summ.items():
        L += [f"## {name}", "", f"**{_md(s['title'])}** — spacecraft `{s['spacecraft']}`, seed {s['figures']}; "
              f"t = 0 .. {s['t_final_s']} s, RK4 dt = {s['dt_s']} s, samples every {s['sample_interval_s']} s; "
              f"wall time {s.get('wall_s', 0):.1f} s (simulation {s.get('simulation_wall_s', 0):.1f} s).", ""]
        L += ["### What the seed says, and what this run shows", "",
              "| seed | the seed says | this run shows | verdict |", "|---|---|---|---|"]
        for c in s.get("claims", []):
            L.append(f"| {_md(c['ref'])} | \"{_md(c['quote'])}\" | {_md(c['measured'])} | "
                     f"{VERDICT_MARK.get(c['verdict'], c['verdict'])} |")
        L.append("")
        runs = s["runs"]
        L += ["### Metrics", "", "| metric | " + " | ".join(runs) + " |", "|---|" + "---|" * len(runs)]
        for key, label in METRIC_ROWS:
            vals = [runs[r]["metrics"].get(key) for r in runs]
            if all(v is None for v in vals):
                continue
            L.append(f"| {label} | " + " | ".join(_fmt(v) for v in vals) + " |")
        errs = [f"{r}: {runs[r]['metrics']['error']}" for r in runs if runs[r]["metrics"].get("error")]
        L.append("")
        if errs:
            L += ["Runs stopped early: " + "; ".join(_md(e) for e in errs), ""]
        L += ["### Parameters", "", "| parameter | value | source |", "|---|---|---|"]
        for p in s.get("parameters", []):
            L.append(f"| {_md(p['name'])} | {_md(_fmt(p['value']) if not isinstance(p['value'], str) else p['value'])} "
                     f"| {_md(p['source'])} |")
        for lab, r in runs.items():
            lp = {k: v for k, v in r["law_params"].items() if k not in ("hold",)}
            L.append(f"| law `{r['law']}` ({_md(lab)}) | {_md(json.dumps(lp, default=str))} | flexmex.runtime.sim |")
        L.append("")
        pngs = [f for f in s.get("files", []) if f.endswith(".png")]
        if pngs:
            L += ["### Figures", ""] + [f"![{f}]({name}/{f})" for f in pngs] + [""]
    if differ_list:
        L += ["## Where this run and the seed differ", ""]
        for name, c in differ_list:
            L.append(f"- **{name}** ({c['ref']}, {c['verdict']}): the seed says \"{_md(c['quote'])}\" — this run: "
                     f"{_md(c['measured'])}")
        L.append("")
    return "\n".join(L) + "\n"


def write(out: Path, notes: Iterable[str] = (), names: Iterable[str] | None = None) -> Path:
    """Render and write ``out/REPORT.md`` atomically; returns its path."""
    path = Path(out) / "REPORT.md"
    write_text(path, render(out, notes, names))
    return path
