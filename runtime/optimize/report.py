"""Comparison against the seed's laws and the output directory of ``flexmex optimize``.

The seed's laws fly the same slew for the same time T in the compiled runtime (RK4, 0.01 s):
Lyapunov (eq. 243 + steering on CMGs, eqs. 232-235 on wheels) and Lyapunov with
stationary-platform weighting (eq. 325, k2_mode = 'quat').  For each (and for the replayed
optimum): peak tip deflection, residual vibration energy at T (strain + modal kinetic,
runtime/optimize/objectives.py), peak gimbal rate, min sigma33 (eq. 280), final error.
"""
from __future__ import annotations

import math

import numpy as np

from .. import runs
from .. import sim as simmod
from . import objectives as obj
from .replay import qerr_deg

SEED_LAWS = (("Lyapunov", {}), ("Lyapunov + SPW", {"k2_mode": "quat", "k2": 1.0}))


def row(model, r: simmod.SimResult, qf) -> dict:
    iq = [model.state_index(f"q_{i}") for i in range(4)]
    out = {"final_error_deg": qerr_deg(r.x[-1, iq], qf),
           "residual_energy_J": obj.residual_energy(model, r.x[-1])}
    itip = [model.output_index(f"w_tip_{k}") for k in range(1, model.n_appendages + 1)]
    out["peak_tip_deflection_m"] = float(np.abs(r.y[:, itip]).max()) if itip else None
    g = model.gimballed
    if g:
        idd = [model.output_index(f"delta_dot_{d.index}") for d in g]
        out["peak_gimbal_rate_deg_s"] = float(np.degrees(np.abs(r.y[:, idd]).max()))
        if all(d.kind == "cmg" for d in model.devices):
            idl = [model.state_index(f"delta_{d.index}") for d in g]
            out["min_sigma33"] = float(obj.sigma33(model, r.x[:, idl]).min())
        else:
            out["min_sigma33"] = None
    else:
        out["peak_gimbal_rate_deg_s"] = None
        out["min_sigma33"] = None
    return out


def fly_seed(model, man, T: float, seed_params: dict) -> dict:
    """{label: (SimResult or None, row or {'failed': message})} for the seed's laws."""
    out = {}
    dt = 0.01
    Tr = math.ceil(T / dt - 1e-9) * dt
    for label, extra in SEED_LAWS:
        prm = dict(seed_params, **extra, q_f=list(man.qf))
        try:
            r = simmod.simulate(model, "lyapunov", prm, man.x0, Tr, dt=dt, t_out=dt)
            out[label] = (r, row(model, r, man.qf))
        except simmod.SimulationError as e:
            out[label] = (None, {"failed": str(e)})
    return out


def best_seed_energy(seed: dict) -> tuple[float, str] | None:
    """(J, label) the least residual vibration energy of the seed's laws flown (None if none flew):
    the reference of the replay's absolute residual-energy bound (replay.py)."""
    ok = [(rw["residual_energy_J"], lab) for lab, (_, rw) in seed.items() if "failed" not in rw]
    if not ok:
        return None
    e, lab = min(ok)
    return float(e), f"residual energy of the seed's best law ({lab})"


def table(rows: dict) -> str:
    cols = [("peak_tip_deflection_m", "peak tip defl. [m]"), ("residual_energy_J", "residual vib. energy [J]"),
            ("peak_gimbal_rate_deg_s", "peak gimbal rate [deg/s]"), ("min_sigma33", "min sigma33 (eq. 280)"),
            ("final_error_deg", "final error [deg]")]
    lines = ["| maneuver | " + " | ".join(c[1] for c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for lab, rw in rows.items():
        if "failed" in rw:
            lines.append(f"| {lab} | failed: {rw['failed']} |")
            continue
        cells = []
        for k, _ in cols:
            v = rw.get(k)
            cells.append("—" if v is None else f"{v:.4g}")
        lines.append(f"| {lab} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write(d, model, man, sol, r, pred, verdict, seed, record) -> list[str]:
    """summary.json, trajectory.npz (the replay, manifest names), solution.npz (the NLP's grid),
    comparison.md and the plots of runs/plots (optimum and the seed's laws together)."""
    from .. import plots

    files = []
    r.law = "optimize"
    r.law_params = {"q_f": list(man.qf)}
    runs.write_npz(d / "trajectory.npz", r)
    files.append("trajectory.npz")

    def wsol(fh):
        np.savez_compressed(fh, t_nodes=sol.t_nodes, s_nodes=sol.s_nodes, s_coll=sol.s_coll, c=sol.c, tau=sol.tau,
                            T=np.array(sol.T), t_pred=pred["t"], x_pred=pred["x"],
                            state_names=np.array(model.states))
    runs._atomic(d / "solution.npz", wsol)
    files.append("solution.npz")
    rows = {"optimal (replayed)": row(model, r, man.qf)}
    data = {}
    run = runs.Run("optimal", "optimize", r.law_params)
    s = runs.series(model, r, run)
    data["optimal"] = runs.RunData(run, r, s, runs.metrics(model, r, s))
    for lab, (rs, rw) in seed.items():
        rows[lab] = rw
        if rs is not None:
            rn = runs.Run(lab, "lyapunov", rs.law_params, "--")
            ss = runs.series(model, rs, rn)
            data[lab] = runs.RunData(rn, rs, ss, runs.metrics(model, rs, ss))
    runs.write_text(d / "comparison.md", f"# {model.name}: {man.label} in {sol.T:g} s\n\n" + table(rows))
    files.append("comparison.md")
    scen = runs.Scenario(name=d.name, title=f"{model.name}: optimal {man.label} in {sol.T:.4g} s vs the seed's laws",
                         spacecraft=model.name, figures="custom", runs=tuple(v.run for v in data.values()),
                         t_final=float(sol.T), initial={})
    try:
        files += [p.name for p in plots.plot_scenario(scen, model, data, d)]
    except Exception as e:           # noqa: BLE001 -- a plot is not worth losing the result
        record.setdefault("notes", []).append(f"plots not drawn: {e}")
    record.update(comparison=rows, metrics=data["optimal"].m, files=files + ["summary.json"])
    runs.write_json(d / "summary.json", record)
    return files
