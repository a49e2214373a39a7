"""The summary of a sweep (Markdown + JSON) and its plots, from the Parquet rows.

* percentiles (0, 1, 5, 25, 50, 75, 95, 99, 100: ``numpy.percentile``, linear) of every numeric
  metric over the ``ok`` rows that have it (``time_to_1deg_s`` is empty for a run that never
  settles below 1 deg: counted as ``missing``);
* the failures and rejections (counts, and the first rows with their messages);
* the worst cases of the main metrics, each with the two commands that replay it alone:
  ``flexmex sweep STUDY --only INDEX`` and the ``flexmex simulate`` call with every drawn value
  as ``--set`` (exact: ``repr`` of the doubles);
* the parameters ranked by influence on each main metric, |Spearman rho| (scipy.stats);
* plots: a histogram of each main metric, each main metric against its most influential
  parameter.
"""
from __future__ import annotations

import json
import math
import shlex
from pathlib import Path

import numpy as np
import pyarrow as pa

from ..fileio import atomic_write, atomic_write_text

PERCENTILES = (0, 1, 5, 25, 50, 75, 95, 99, 100)
#: the main metrics and which end is worse (the appendage ones per appendage: <name>_<k>)
MAIN = (("time_to_1deg_s", "max"), ("final_attitude_error_deg", "max"), ("peak_tip_deflection_m", "max"),
        ("peak_gimbal_rate_deg_s", "max"), ("min_sigma33", "min"), ("energy_balance_residual_rel", "max"),
        ("peak_omega_deg_s", "max"))
N_WORST = 3


def _col(t: pa.Table, name: str) -> np.ndarray:
    return np.asarray(t.column(name).to_numpy(zero_copy_only=False), dtype=float)


def _strs(t: pa.Table, name: str) -> list:
    return t.column(name).to_pylist()


def percentiles(values: np.ndarray) -> dict:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return {"n": 0}
    q = np.percentile(v, PERCENTILES)
    return {"n": int(v.size), "mean": float(v.mean()), **{f"p{p}": float(x) for p, x in zip(PERCENTILES, q)}}


def main_columns(metric_cols: list[str]) -> list[tuple[str, str]]:
    out = []
    for base, worst in MAIN:
        for c in metric_cols:
            if c == base or (c.startswith(base + "_") and c[len(base) + 1:].isdigit()):
                out.append((c, worst))
    return out


def _fmt_value(v) -> str:
    if isinstance(v, float):
        return repr(v)
    return str(v)


def set_items(overrides: dict, n_dev: int) -> list[str]:
    """``--set`` items of a run's keys (vectors by component, as flexmex simulate takes them)."""
    from ..sim import PER_DEVICE, VECTORS

    out = []
    for k, v in overrides.items():
        if isinstance(v, (list, tuple)):
            if k == "q_f":
                names = [f"q_f_{i}" for i in range(len(v))]
            elif k in PER_DEVICE:
                names = [f"{k}_{i}" for i in range(1, len(v) + 1)]
            elif (k in VECTORS or k == "K1") and len(v) == 3:
                names = [f"{k}_{a}" for a in "xyz"]
            else:
                names = None
            if names is None:
                out.append(f"{k}=<{len(v)} values: not expressible as --set>")
                continue
            out += [f"{n}={_fmt_value(float(x))}" for n, x in zip(names, v)]
        else:
            out.append(f"{k}={_fmt_value(v)}")
    return out


def replay_commands(study, row: dict, n_dev: int, study_cmd_path: str) -> dict:
    from .worker import sample_overrides
    grid = {k: row[k] for k in study.grid}
    values = {}
    for d in study.dispersions:
        for t in d.targets:
            values[t] = row[t]
    ov = sample_overrides(study, grid, values)
    sim = ["flexmex", "simulate", study.spacecraft_ref, "--law", study.law, "--t-final", repr(study.t_final),
           "--method", study.method]
    for item in set_items(ov, n_dev):
        sim += ["--set", item]
    if study.max_steps != 1_000_000:
        sim += ["--max-steps", str(study.max_steps)]
    return {"sweep": shlex.join(["flexmex", "sweep", study_cmd_path, "--only", str(row["sample"])]),
            "simulate": shlex.join(sim)}


def spearman(x: np.ndarray, y: np.ndarray) -> float | None:
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3 or np.ptp(x[ok]) == 0 or np.ptp(y[ok]) == 0:
        return None
    from scipy.stats import spearmanr

    r = spearmanr(x[ok], y[ok]).statistic
    return float(r) if math.isfinite(r) else None


def summarize(study, table: pa.Table, record: dict, out: Path, n_dev: int, study_cmd_path: str,
              plots: bool = True) -> dict:
    """Write summary.json, summary.md and plots/ under ``out``; return the summary."""
    status = _strs(table, "status") if table.num_rows else []
    counts = {s: status.count(s) for s in ("ok", "rejected", "failed")}
    okmask = np.array([s == "ok" for s in status], bool)
    metric_kinds = record["columns"]["metrics"]
    numeric = [c for c, kind in metric_kinds.items() if kind == "float"]
    params = record["columns"]["parameters"] + [k for k, v in study.grid.items() if not isinstance(v[0], str)]
    samples = _col(table, "sample").astype(int) if table.num_rows else np.zeros(0, int)
    pct = {}
    for c in numeric:
        v = _col(table, c)[okmask] if table.num_rows else np.zeros(0)
        p = percentiles(v)
        p["missing"] = int(np.sum(~np.isfinite(v)))
        pct[c] = p
    msgs = _strs(table, "message") if table.num_rows else []
    bad = {s: [{"sample": int(samples[k]), "message": msgs[k]} for k in range(len(status)) if status[k] == s]
           for s in ("rejected", "failed")}
    rows = table.to_pylist() if table.num_rows else []
    worst, ranking = {}, {}
    for c, direction in main_columns(numeric):
        v = _col(table, c)
        if not np.any(np.isfinite(v[okmask])) and c != "time_to_1deg_s":
            continue
        key = np.where(np.isfinite(v), v, np.inf if direction == "max" else -np.inf)   # missing: never settled
        cand = [k for k in range(len(v)) if okmask[k]]
        cand.sort(key=lambda k: (-key[k] if direction == "max" else key[k], samples[k]))
        worst[c] = [{"sample": int(samples[k]), "value": (float(v[k]) if np.isfinite(v[k]) else None),
                     **replay_commands(study, rows[k], n_dev, study_cmd_path)} for k in cand[:N_WORST]]
        rk = []
        for pn in params:
            rho = spearman(_col(table, pn)[okmask], v[okmask])
            if rho is not None:
                rk.append({"parameter": pn, "spearman_rho": rho})
        rk.sort(key=lambda d: (-abs(d["spearman_rho"]), d["parameter"]))
        ranking[c] = rk
    files = []
    if plots and table.num_rows:
        files = _plots(table, okmask, worst, ranking, out / "plots")
    summ = {"study": record.get("study_file"), "spacecraft": study.spacecraft, "law": study.law,
            "samples_per_grid_point": int(record.get("samples", study.samples)), "grid_points": study.grid_points,
            "rows": int(table.num_rows), "status": counts, "percentiles": pct,
            "percentile_method": "numpy.percentile (linear) over the ok rows with a finite value",
            "rejected": bad["rejected"][:50], "failed": bad["failed"][:50],
            "worst": worst, "influence": {c: r[:10] for c, r in ranking.items()}, "plots": files}
    atomic_write_text(out / "summary.json", json.dumps(_clean(summ), indent=2) + "\n")
    atomic_write_text(out / "summary.md", markdown(summ))
    return summ


def _clean(o):
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_clean(v) for v in o]
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def _g(x) -> str:
    return "—" if x is None else f"{x:.4g}"


def markdown(s: dict) -> str:
    st = s["status"]
    L = [f"# Sweep: {s['spacecraft']} / {s['law']}", "",
         f"Study `{s['study']}`: {s['rows']} samples ({s['samples_per_grid_point']} per grid point x "
         f"{s['grid_points']} grid points): **{st.get('ok', 0)} ok, {st.get('rejected', 0)} rejected, "
         f"{st.get('failed', 0)} failed**.", "", "## Percentiles (ok samples)", "",
         "| metric | n | missing | " + " | ".join(f"p{p}" for p in PERCENTILES) + " |",
         "|---|---:|---:|" + "---:|" * len(PERCENTILES)]
    for c, p in s["percentiles"].items():
        L.append(f"| {c} | {p.get('n', 0)} | {p.get('missing', 0)} | "
                 + " | ".join(_g(p.get(f"p{q}")) for q in PERCENTILES) + " |")
    L += ["", f"`missing`: no value (e.g. time_to_1deg_s of a run that never settles below 1 deg). {s['percentile_method']}.", ""]
    L += ["## Worst cases", ""]
    for c, ws in s["worst"].items():
        L.append(f"### {c}")
        L.append("")
        for w in ws:
            L.append(f"- sample {w['sample']}: {_g(w['value']) if w['value'] is not None else 'never (missing)'}")
            L.append(f"  - `{w['sweep']}`")
            L.append(f"  - `{w['simulate']}`")
        L.append("")
    L += ["## Most influential parameters (|Spearman rho| over the ok samples)", ""]
    for c, rk in s["influence"].items():
        if rk:
            L.append(f"- **{c}**: " + ", ".join(f"{d['parameter']} ({d['spearman_rho']:+.3f})" for d in rk[:5]))
    L.append("")
    for kind in ("rejected", "failed"):
        rows = s[kind]
        L += [f"## {kind.capitalize()} ({st.get(kind, 0)})", ""]
        L += [f"- sample {r['sample']}: {r['message']}" for r in rows[:20]]
        if st.get(kind, 0) > 20:
            L.append(f"- ... ({st[kind] - 20} more in summary.json / results.parquet)")
        L.append("")
    if s["plots"]:
        L += ["## Plots", ""] + [f"![{p}]({p})" for p in s["plots"]] + [""]
    return "\n".join(L)


def _plots(table: pa.Table, okmask, worst: dict, ranking: dict, d: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for c in worst:
        v = _col(table, c)[okmask]
        v = v[np.isfinite(v)]
        if v.size == 0:
            continue
        fig, ax = plt.subplots(figsize=(5, 3.2))
        ax.hist(v, bins=min(40, max(5, int(math.sqrt(v.size)))))
        ax.set_xlabel(c)
        ax.set_ylabel("samples")
        ax.set_title(f"{c} ({v.size} ok samples)", fontsize=9)
        fig.tight_layout()
        files.append(_save(fig, d / f"hist_{c}.png", plt))
        rk = ranking.get(c) or []
        if rk:
            pn = rk[0]["parameter"]
            x, y = _col(table, pn)[okmask], _col(table, c)[okmask]
            fig, ax = plt.subplots(figsize=(5, 3.2))
            ax.plot(x, y, ".", ms=3)
            ax.set_xlabel(pn)
            ax.set_ylabel(c)
            ax.set_title(f"{c} vs {pn} (Spearman rho {rk[0]['spearman_rho']:+.3f})", fontsize=9)
            fig.tight_layout()
            files.append(_save(fig, d / f"{c}_vs_{pn}.png", plt))
    return files


def _save(fig, path: Path, plt) -> str:
    atomic_write(path, lambda fh: fig.savefig(fh, format="png", dpi=90))
    plt.close(fig)
    return f"plots/{path.name}"
