"""Custom runs: fly a generated model under a law and write what a user needs to judge it.

:func:`simulate` flies one maneuver in compiled code (:mod:`flexmex.runtime.sim`) and writes, under
``out/<spacecraft>_<law>/``:

* ``trajectory.npz`` -- ``t``, ``x``, ``u``, ``y`` (model outputs), ``W`` (input work), ``TV``
  (kinetic and potential energy), ``aux`` (law internals), with the manifest's names;
* ``*.png`` -- the plots of :mod:`flexmex.runtime.plots`;
* ``summary.json`` -- final attitude error, peak |omega|, peak |delta_dot|, minimum sigma33
  (eq. 280, from A_t for CMGs, A_s for wheels) and the near-singular intervals (sigma33 < 0.2),
  peak and time integral of the appendage strain energy, peak modal deflection per appendage,
  cluster-norm deviation, energy-balance residual (E(t) - E(0) - int power dt), quaternion
  norm drift (max | |q| - 1 |), inertial angular-momentum drift.

The metrics (:func:`series`, :func:`metrics`) and the writers are shared with the seed's
reproduction (:mod:`flexmex.runtime.reproduction`), which this module does not import.  Every file is
written atomically (temporary file + rename).  No sympy is imported.
"""
from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from . import laws_ref as lr
from . import sim as simmod
from flexmex.derive.rules import magnitude_problem
from .errors import UsageError
from .errors import SimulationFailed
from .fileio import atomic_write, claim_output_dir, output_dir_problem
from .model import LoadedModel, ModelError, load

from .runkeys import Q0_EQ336  # noqa: E402  (seed eq. 336, scalar first: the default start)
QF_IDENT = (1.0, 0.0, 0.0, 0.0)                  # seed eq. 336
NEAR_SINGULAR = 0.2                              # sigma33 (eq. 280) below this: "near-singular" (chosen)
SINGULAR = 0.05                                  # sigma33 below this: "singular" (chosen)
D2R = math.pi / 180.0


# ============================================================================ definitions


@dataclass(frozen=True)
class Run:
    label: str                  # e.g. "SR", "SDA", "direct", "SPM", "case 1"
    law: str                    # flexmex.runtime.sim law name
    law_params: dict
    style: str = "-"            # the seed's line style for this run (legends of Figs. 4-20)


@dataclass(frozen=True)
class Scenario:
    name: str
    title: str
    spacecraft: str
    figures: str                # seed figures / tables reproduced
    runs: tuple
    t_final: float
    initial: dict               # initial_state() keywords (q, omega, delta, delta_dot, ...)
    dt: float = 0.01
    out_dt: float = 0.1
    parameters: tuple = ()      # (name, value, source) rows for the record
    claims: tuple = ()
    plot: str = "generic"
    group: str | None = None    # scenarios plotted together (Figs. 5-6)


# ============================================================================ metrics & series

@dataclass
class RunData:
    run: Run
    result: simmod.SimResult
    s: dict                      # derived series
    m: dict                      # metrics


def _cluster(model: LoadedModel, x0) -> lr.Cluster:
    return simmod._cluster_flat(model, np.asarray(x0, float), model.params)[1]


def series(model: LoadedModel, r: simmod.SimResult, run: Run | None = None) -> dict:
    """Derived time series of one run (degrees for angles and rates)."""
    t = r.t
    q = np.stack([r.state(f"q_{i}") for i in range(4)], axis=1)
    q_norm = np.linalg.norm(q, axis=1)             # 1 for the exact solution: the integrator's drift
    qn = q / q_norm[:, None]
    qf = np.asarray(r.law_params.get("q_f", QF_IDENT), float)
    qf = qf / np.linalg.norm(qf)
    err = 2.0 * np.degrees(np.arccos(np.clip(np.abs(qn @ qf), 0.0, 1.0)))
    omega = np.stack([r.output(f"omega_{a}") for a in "xyz"], axis=1)
    h_c = np.stack([r.output(f"h_c_{a}") for a in "xyz"], axis=1)
    h = np.stack([r.state(f"h_{a}") for a in "xyz"], axis=1)
    # inertial components R(q) h = C_bi(q)^T h
    C = np.array([lr.quat_dcm(qq) for qq in qn])
    h_in = np.einsum("nji,nj->ni", C, h)
    s = {"t": t, "q": qn, "q_norm": q_norm, "att_err_deg": err, "omega_deg_s": np.degrees(omega),
         "omega_norm_deg_s": np.degrees(np.linalg.norm(omega, axis=1)), "h_c": h_c,
         "hc_norm": np.linalg.norm(h_c, axis=1), "h": h, "h_norm": np.linalg.norm(h, axis=1),
         "h_inertial": h_in, "E": r.output("E"), "W": r.W, "T": r.TV[:, 0], "V": r.TV[:, 1]}
    gim = model.gimballed
    if gim:
        s["delta_deg"] = np.degrees(np.stack([r.state(f"delta_{d.index}") for d in gim], axis=1))
        s["delta_dot_deg_s"] = np.degrees(np.stack([r.output(f"delta_dot_{d.index}") for d in gim], axis=1))
        n = len(model.devices)
        s["delta_ddot_deg_s2"] = np.degrees(np.stack([r.aux_(f"delta_ddot_{j}") for j in range(1, n + 1)], axis=1))
        s["delta_dot_des_deg_s"] = np.degrees(np.stack([r.aux_(f"delta_dot_des_{j}") for j in range(1, n + 1)],
                                                       axis=1))
        s["g_g"] = np.stack([r.input(f"g_g_{d.index}") for d in gim], axis=1)
    spin = model.free_spin
    if spin:
        s["h_swa"] = np.stack([r.state(f"h_swa_{d.index}") for d in spin], axis=1)
        s["g_w"] = np.stack([r.input(f"g_w_{d.index}") for d in spin], axis=1)
    # singular values of the cluster: sigma33 of eq. 280 (A_t diag(h_swr) for CMGs, A_s for MWs)
    cl = _cluster(model, r.x[0])
    if cl.n:
        if gim and all(d.kind == "cmg" for d in model.devices):
            dl = np.stack([r.state(f"delta_{d.index}") for d in model.devices], axis=1)
            c, sn = np.cos(dl), np.sin(dl)
            a_t0 = cl.a_t0
            A_t = c[:, None, :] * a_t0.T[None] + sn[:, None, :] * cl.a_s0.T[None]
            M = A_t * cl.h_swr[None, None, :]
            S = _three_singular_values(np.linalg.svd(M, compute_uv=False))
            hr = math.sqrt(float(cl.h_swr @ cl.h_swr))
            s["S"] = S
            s["sigma33"] = math.sqrt(3.0) * S[:, 2] / hr             # eq. 280 (sqrt(3/N) S33 / h_swr)
            s["sigma_basis"] = "A_t diag(h_swr) (eq. 272)"
        else:
            A_s, _, _ = lr.axes(cl, cl.delta0)
            S = lr.singular_values3(A_s)
            s["S"] = np.tile(S, (len(t), 1))
            s["sigma33"] = np.full(len(t), math.sqrt(3.0 / cl.n) * S[2])
            s["sigma_basis"] = "A_s (eq. 217)"
    na = model.n_appendages
    if na:
        s["V_app"] = np.stack([r.output(f"V_app_{k}") for k in range(1, na + 1)], axis=1)
        s["V_total"] = s["V_app"].sum(axis=1)
        s["nu"] = [np.stack([r.state(f"nu_{k}_{i}") for i in range(1, model.modes[k - 1] + 1)], axis=1)
                   for k in range(1, na + 1)]
        s["tip"] = np.stack([r.output(f"w_tip_{k}") for k in range(1, na + 1)], axis=1)   # generated output
        s["nu1"] = np.stack([nu[:, 0] for nu in s["nu"]], axis=1)
    aux = r.aux
    s["l_r"] = aux[:, 0:3]
    s["hc_dot_cmd"] = aux[:, 3:6]
    s["l_p"] = aux[:, 23:26]
    U = aux[:, 9:18].reshape(-1, 3, 3).copy()
    for k in range(1, len(U)):                     # SVD signs are arbitrary: keep each column continuous
        flip = np.einsum("ic,ic->c", U[k], U[k - 1]) < 0
        U[k][:, flip] *= -1.0
    s["U"] = U
    s["S_law"] = aux[:, 6:9]
    s["alpha"] = aux[:, 18]
    return s


def _three_singular_values(S: np.ndarray) -> np.ndarray:
    """(n, min(3, N)) singular values of 3 x N matrices -> (n, 3): for N < 3 the rank is at
    most N, so S22 (N = 1) and S33 are 0 (a cluster of fewer than 3 devices is always singular)."""
    return np.pad(S, ((0, 0), (0, 3 - S.shape[1]))) if S.shape[1] < 3 else S


def _intervals(t, mask) -> list[list[float]]:
    out = []
    start = None
    for i, m in enumerate(mask):
        if m and start is None:
            start = t[i]
        if not m and start is not None:
            out.append([float(start), float(t[i - 1])])
            start = None
    if start is not None:
        out.append([float(start), float(t[-1])])
    return out


def _first_below(t, v, lim):
    """First time after which v stays below lim (None if it never settles)."""
    above = np.flatnonzero(v >= lim)
    if above.size == 0:
        return float(t[0])
    k = above[-1] + 1
    return float(t[k]) if k < len(t) else None


def _local_minima(t, v, lim) -> list[list[float]]:
    out = []
    for i in range(1, len(v) - 1):
        if v[i] < lim and v[i] <= v[i - 1] and v[i] < v[i + 1]:
            out.append([float(t[i]), float(v[i])])
    return out


def metrics(model: LoadedModel, r: simmod.SimResult, s: dict) -> dict:
    t = s["t"]
    m: dict = {"t_final": float(t[-1]), "samples": int(len(t))}
    if r.law == "torque":            # no target attitude
        m["final_attitude_error_deg"] = m["time_to_5deg_s"] = m["time_to_1deg_s"] = None
    else:
        m["final_attitude_error_deg"] = float(s["att_err_deg"][-1])
        m["time_to_5deg_s"] = _first_below(t, s["att_err_deg"], 5.0)
        m["time_to_1deg_s"] = _first_below(t, s["att_err_deg"], 1.0)
    m["peak_omega_deg_s"] = float(s["omega_norm_deg_s"].max())
    if "delta_dot_deg_s" in s:
        m["peak_gimbal_rate_deg_s"] = float(np.abs(s["delta_dot_deg_s"]).max())
        m["peak_gimbal_accel_deg_s2"] = float(np.abs(s["delta_ddot_deg_s2"]).max())
        dd = s["delta_dot_deg_s"]
        m["gimbal_rate_variation_deg_s"] = float(np.abs(np.diff(dd, axis=0)).sum())   # total variation
    else:
        m["peak_gimbal_rate_deg_s"] = None
    if "sigma33" in s:
        sg = s["sigma33"]
        k = int(np.argmin(sg))
        m["sigma33_basis"] = s["sigma_basis"]
        m["min_sigma33"] = float(sg[k])
        m["t_min_sigma33_s"] = float(t[k])
        m["near_singular_threshold"] = NEAR_SINGULAR
        m["near_singular_intervals_s"] = _intervals(t, sg < NEAR_SINGULAR)
        m["sigma33_local_minima_below_threshold"] = _local_minima(t, sg, NEAR_SINGULAR)
        m["singular_intervals_s"] = _intervals(t, sg < SINGULAR)
    if "V_total" in s:
        V = s["V_total"]
        m["peak_appendage_energy_J"] = float(V.max())
        m["t_peak_appendage_energy_s"] = float(t[int(np.argmax(V))])
        m["appendage_energy_integral_Js"] = float(np.trapezoid(V, t))
        m["peak_appendage_energy_per_appendage_J"] = [float(v) for v in s["V_app"].max(axis=0)]
        m["peak_modal_deflection_m"] = [float(np.abs(nu[:, 0]).max()) for nu in s["nu"]]
        m["peak_mode2_deflection_m"] = [float(np.abs(nu[:, 1]).max()) if nu.shape[1] > 1 else None
                                        for nu in s["nu"]]
        m["peak_tip_deflection_m"] = [float(v) for v in np.abs(s["tip"]).max(axis=0)]
    hn = s["hc_norm"]
    m["cluster_norm_initial_Nms"] = float(hn[0])
    m["cluster_norm_deviation_Nms"] = float(np.abs(hn - hn[0]).max())
    m["cluster_norm_deviation_rel"] = float(np.abs(hn - hn[0]).max() / hn[0]) if hn[0] > 0 else None
    res = s["E"] - s["E"][0] - s["W"]
    scale = max(float(np.abs(s["T"]).max()), float(np.abs(s["W"]).max()), 1e-300)
    m["energy_balance_residual_J"] = float(np.abs(res).max())
    m["energy_balance_residual_rel"] = float(np.abs(res).max() / scale)
    # the integrator does not renormalise q: max | |q| - 1 | over the run (0 for the exact solution)
    m["quaternion_norm_drift"] = float(np.abs(s["q_norm"] - 1.0).max())
    m["work_J"] = float(s["W"][-1])
    hi = s["h_inertial"]
    h0 = float(np.linalg.norm(hi[0]))
    m["inertial_momentum_Nms"] = h0
    m["inertial_momentum_drift_rel"] = float(np.linalg.norm(hi - hi[0], axis=1).max() / h0) if h0 > 0 else \
        float(np.linalg.norm(hi - hi[0], axis=1).max())
    m["body_momentum_norm_drift_rel"] = float(np.abs(s["h_norm"] - s["h_norm"][0]).max() / h0) if h0 > 0 else None
    if np.any(np.abs(s["l_r"]) > 0) and "delta_dot_deg_s" in s:    # CMG: l_p = D delta_dot (eq. 264)
        e = np.linalg.norm(s["l_r"] - s["l_p"], axis=1)
        m["torque_error_mean_Nm"] = float(e.mean())
        m["torque_error_max_Nm"] = float(e.max())
        m["torque_error_integral_Nms"] = float(np.trapezoid(e, t))
        lp = s["l_p"]
        m["produced_torque_variation_Nm"] = float(np.abs(np.diff(lp, axis=0)).sum())
    m["wall_s"] = float(r.stats.get("wall_s", float("nan")))
    m["steps"] = int(r.stats.get("steps", 0))
    m["steps_per_s"] = float(r.stats.get("steps_per_s", float("nan")))
    return m


# ============================================================================ writers

def _f(x, nd=3):
    if x is None:
        return "—"
    if isinstance(x, float) and (abs(x) >= 1e4 or (abs(x) < 1e-3 and x != 0)):
        return f"{x:.{nd}g}"
    return f"{x:.{nd}g}" if isinstance(x, float) else str(x)


def _atomic(path: Path, write: Callable) -> None:
    atomic_write(path, write)


def write_text(path: Path, text: str) -> None:
    _atomic(path, lambda fh: fh.write(text.encode("utf-8")))


def write_json(path: Path, obj) -> None:
    write_text(path, json.dumps(_jsonable(obj), indent=2, sort_keys=False, allow_nan=True) + "\n")


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, (np.floating,)):
        o = float(o)
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def write_npz(path: Path, r: simmod.SimResult, failure: "simmod.SimulationError | None" = None) -> None:
    """The trajectory; for a run that stopped early also ``t_fail`` and ``x_fail`` (the time
    and state reached, NaN if unknown) and ``failure`` (the message)."""
    extra = {}
    if failure is not None:
        xf = failure.x_fail
        extra = dict(t_fail=np.array(np.nan if failure.t_fail is None else failure.t_fail),
                     x_fail=np.full(r.x.shape[1], np.nan) if xf is None else np.asarray(xf, float),
                     failure=np.array(str(failure)))

    def w(fh):
        np.savez_compressed(fh, t=r.t, x=r.x, u=r.u, y=r.y, W=r.W, TV=r.TV, aux=r.aux,
                            state_names=np.array(r.names["states"]), input_names=np.array(r.names["inputs"]),
                            output_names=np.array(r.names["outputs"]), aux_names=np.array(r.names["aux"]),
                            model=np.array(r.model), law=np.array(r.law),
                            law_params=np.array(json.dumps(_jsonable(r.law_params))), **extra)
    _atomic(path, w)


def _save_failed_run(model: LoadedModel, law: str, r: simmod.SimResult, failure, d: Path, record: dict) -> None:
    """A custom run that stopped early: trajectory.npz (the samples so far, t_fail, x_fail),
    summary.json (``failure``: the message, the time, the state reached, the cluster's
    singular values there; the metrics of the samples so far), the plots if they can be drawn;
    then SimulationFailed (exit 3)."""
    from . import plots

    xf = failure.x_fail
    fail = {"message": str(failure), "reason": failure.reason, "t_fail_s": failure.t_fail,
            "samples_saved": int(len(r.t)), "t_last_sample_s": float(r.t[-1]) if len(r.t) else None,
            "state_at_failure": dict(zip(model.states, (float(v) for v in xf))) if xf is not None else None}
    sing = simmod.cluster_singularity(model, xf) if xf is not None else None
    if sing is not None:
        fail["cluster_at_failure"] = sing
    write_npz(d / "trajectory.npz", r, failure)
    files, m = ["trajectory.npz"], {}
    if len(r.t) >= 2:
        # the samples of a failed run (often growing without bound) may overflow in the metrics or
        # not plot: the failure is what is reported (one line), not numpy's warnings about them
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                run = Run(law, law, r.law_params)
                s = series(model, r, run)
                m = metrics(model, r, s)
                scen = Scenario(name=d.name, title=f"{model.name}: {law} (custom run, stopped at t = "
                                                   f"{failure.t_fail:.6g} s)", spacecraft=model.name,
                                figures="custom", runs=(run,), t_final=float(r.t[-1]),
                                initial=record.get("initial", {}))
                files += [p.name for p in plots.plot_scenario(scen, model, {law: RunData(run, r, s, m)}, d)]
            except Exception:                 # noqa: BLE001 -- keep the failure, with the samples saved
                pass
    write_json(d / "summary.json", {**record, "out": str(d), "failure": fail, "metrics": m, "files": files})
    saved = f"{len(r.t)} samples (up to t = {float(r.t[-1]):.6g} s)" if len(r.t) else "no samples (it failed at the start)"
    raise SimulationFailed(f"{failure}; {saved} and the state at the failure saved in {d}", out=d)


def _slug(label: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in label.lower()).strip("_").replace("__", "_")


#: a run whose energy balance or quaternion norm is off by more than this is not to be trusted
#: (RK4 at the default dt keeps both near 1e-10 .. 1e-15 on the reference spacecraft)
ENERGY_RESIDUAL_WARN = 1e-3      # relative: |E(t) - E(0) - int power dt| / scale
QUATERNION_DRIFT_WARN = 1e-6     # max | |q| - 1 |


def run_warnings(m: dict) -> list[str]:
    """What the printed summary warns about: an integration that did not hold the energy
    balance or the quaternion norm (ENERGY_RESIDUAL_WARN, QUATERNION_DRIFT_WARN: the step is
    too large for the motion, or the law drove it beyond what the model describes), the
    near-singular intervals of the run (sigma33 < NEAR_SINGULAR, eq. 280) and its singular
    ones (< SINGULAR)."""
    out = []
    e = m.get("energy_balance_residual_rel")
    qd = m.get("quaternion_norm_drift")
    bad = []
    if isinstance(e, (int, float)) and not e <= ENERGY_RESIDUAL_WARN:
        bad.append(f"energy-balance residual {e:.3g} (relative; > {ENERGY_RESIDUAL_WARN:g})")
    if isinstance(qd, (int, float)) and not qd <= QUATERNION_DRIFT_WARN:
        bad.append(f"quaternion norm drift {qd:.3g} (> {QUATERNION_DRIFT_WARN:g})")
    if bad:
        out.append("the integration is not to be trusted: " + ", ".join(bad)
                   + "; reduce dt (--set dt=...), use --method dp54, or check the inputs and law gains")
    near = m.get("near_singular_intervals_s") or []
    if near:
        spans = ", ".join(f"{a:g}-{b:g} s" for a, b in near[:6]) + (f" (+{len(near) - 6} more)" if len(near) > 6 else "")
        sing = m.get("singular_intervals_s") or []
        out.append(f"near-singular cluster: sigma33 (eq. 280) < {NEAR_SINGULAR} during {spans}; "
                   f"min sigma33 = {m['min_sigma33']:.3g} at t = {m['t_min_sigma33_s']:g} s"
                   + (f"; below {SINGULAR} (singular) during {len(sing)} interval(s)" if sing else ""))
    return out


class Summary(dict):
    def __str__(self) -> str:
        lines = [f"{self['spacecraft']} / {self['law']}: t = 0 .. {self['t_final_s']} s, wrote {self['out']}"]
        for k, v in self["metrics"].items():
            if isinstance(v, float):
                lines.append(f"  {k:38s} {v:.6g}")
            elif isinstance(v, (int, str)) or v is None:
                lines.append(f"  {k:38s} {v}")
            elif isinstance(v, list) and len(v) <= 8:
                lines.append(f"  {k:38s} {', '.join(_f(x) if isinstance(x, float) else str(x) for x in v)}")
        lines += [f"note: {w}" for w in self.get("notes") or []]
        lines += [f"warning: {w}" for w in self.get("warnings") or []]
        return "\n".join(lines)


# the keys of a custom run's start and integration, and what --help / --list say of them
from .runkeys import DEFAULT_START, INITIAL_DOC, INITIAL_KEYS, RUN_DOC, RUN_KEYS, _INIT_ARG  # noqa: E402,F401

_NO_SUCH = {"q0": "no q0", "omega0": "no omega0", "delta0": "no gimballed devices (no gimbal angles)",
            "delta_dot0": "no gimballed devices (no gimbal rates)", "omega_swr0": "no free-spin wheels",
            "nu0": "no appendages (no modes)", "mu0": "no appendages (no modes)"}


def check_model_size(model: LoadedModel, allow_large: bool = False) -> None:
    """The size limits of flexmex.derive.rules (the ones generate applies to the spacecraft file) on a
    loaded model; UsageError naming the limit and the flag that lifts it."""
    from flexmex.derive import rules

    probs = rules.size_problems(len(model.devices), list(model.modes), allow_large=allow_large, runtime=True)
    if probs:
        what, rule = probs[0]
        raise UsageError(f"{model.name}: {what}: {rule}")


def simulate(spacecraft: str, law: str, t_final: float | None = None, overrides: Mapping | None = None,
             out: Path | str = "reports/simulate", progress=None, method: str = "rk4",
             inputs: Mapping | Sequence[str] | None = None, inputs_file: str | Path | None = None,
             interp: str = "hold", max_steps: int = simmod.DEFAULT_MAX_STEPS,
             max_samples: int = simmod.DEFAULT_MAX_SAMPLES, allow_large: bool = False) -> Summary:
    """A custom run: ``spacecraft`` (a generated name or directory) flown with ``law``.

    ``overrides`` (name -> number) may set model parameters (the manifest's names, e.g.
    ``EI_1``), law parameters (:mod:`flexmex.runtime.sim`, e.g. ``k0``, ``t_man``, ``q_f_0``), initial
    conditions (``q0_0..q0_3``, ``omega0_x``, ``delta0_1`` (rad) ..., default: the attitude
    of eq. 336 at rest) and ``dt`` / ``t_out`` / ``rtol`` / ``atol``.  ``method``: 'rk4' (fixed
    step dt), 'dp54' (adaptive, rtol/atol) or 'cvodes' (CasADi's CVODES to rtol/atol, the law
    sampled every dt and held).  Unknown names are errors (UsageError).
    ``inputs`` (name -> value, or "NAME=VALUE" items) are constant open-loop inputs and
    ``inputs_file`` a CSV table of inputs against time (``interp`` 'hold' or 'linear'), added
    to the law's inputs (rules: :mod:`flexmex.runtime.inputs`).
    Writes ``out/<spacecraft>_<law>/`` (trajectory, summary.json, plots), which must be new,
    empty or flexmex output (flexmex.runtime.fileio); checked, with the model's size and the run's cost
    (``max_steps``, ``max_samples``, see flexmex.runtime.sim), before anything runs.  A run that stops
    early still writes the samples up to that time and the state reached (summary.json
    ``failure``, trajectory.npz ``t_fail``, ``x_fail``) and raises SimulationFailed.
    """
    from . import plots

    if law not in simmod.LAWS:
        raise UsageError(f"unknown law {law!r} (one of {', '.join(simmod.LAWS)})")
    model = load(spacecraft)
    check_model_size(model, allow_large)
    d = Path(out) / f"{model.name}_{law}"
    prob = output_dir_problem(d)
    if prob:
        raise UsageError(prob)
    overrides = dict(overrides or {})
    mparams, lparams, init, runkw = {}, {}, {}, {}
    n_g, n_s, n_m = len(model.gimballed), len(model.free_spin), sum(model.modes)
    sizes = {"q0": 4, "omega0": 3, "delta0": n_g, "delta_dot0": n_g, "omega_swr0": n_s, "nu0": n_m, "mu0": n_m}
    for k, v in overrides.items():
        if k in model._pidx:
            mparams[k] = v
            continue
        if k in RUN_KEYS:
            runkw[k] = v
            continue
        base, _, suf = k.rpartition("_")
        if base in INITIAL_KEYS:
            n = sizes[base]
            idx = {"x": 0, "y": 1, "z": 2}.get(suf) if base == "omega0" else (int(suf) if suf.isdigit() else None)
            if base in ("delta0", "delta_dot0", "omega_swr0") and idx is not None:
                idx -= 1
            if n == 0:
                raise UsageError(f"initial condition {k!r}: {model.name} has {_NO_SUCH[base]}")
            if idx is None or not 0 <= idx < n:
                from .simhelp import initial_keys

                valid = [r[0] for r in initial_keys(model.manifest) if r[0].rpartition("_")[0] == base]
                raise UsageError(f"initial condition {k!r}: no such key for {model.name} ("
                                 + (f"{base} keys: {valid[0]}..{valid[-1]}" if valid else f"it has no {base} keys")
                                 + "; 'flexmex simulate " + model.name + " --list' lists them)")
            val = simmod._num(k, v)
            if magnitude_problem(val):
                raise UsageError(f"initial condition {k}: {magnitude_problem(val)}")
            init.setdefault(base, {})[idx] = val
            continue
        lparams[k] = v
    for k in lparams:                                          # none of the four kinds of key
        try:
            simmod.normalize_law_params({k: 0.0}, len(model.devices))
        except UsageError:
            from .simhelp import unknown_key

            raise unknown_key(k, model) from None
    # raises on unknown names and on parameters this law does not read (simmod.LAW_PARAMS)
    simmod.normalize_law_params(lparams, len(model.devices), law, {d.kind for d in model.devices})
    if mparams:
        model.set_params(mparams)
    kw = {"q": list(Q0_EQ336), "omega": [0.0, 0.0, 0.0]}
    defaults = {"q0": list(Q0_EQ336), "omega0": [0.0] * 3, "delta0": list(model.default_delta()),
                "delta_dot0": [0.0] * n_g, "omega_swr0": list(model.default_omega_swr()),
                "nu0": [0.0] * n_m, "mu0": [0.0] * n_m}
    for base, parts in init.items():
        v = list(defaults[base])
        for i, x in parts.items():
            v[i] = x
        kw[_INIT_ARG[base]] = v
    try:
        x0 = model.initial_state(**kw)
    except ModelError as e:          # a code of the generated C (RC_MEANING), e.g. phi's 3: not a traceback
        raise UsageError(f"{model.name}: cannot build the initial state from these parameters and initial "
                         f"conditions: {e}") from None
    t_final = 200.0 if t_final is None else simmod._num("t_final", t_final)
    from . import inputs as inmod

    sched = inmod.build(model.name, list(model.inputs), inmod.parse_constants(inputs, list(model.inputs), model.name),
                        inputs_file, interp)
    if law in ("direct", "spm") and "t_man" not in lparams:
        lparams["t_man"] = 5.0 / 6.0 * t_final
    method = str(method).lower()
    if method not in ("rk4", "dp54", "cvodes"):
        raise UsageError(f"unknown method {method!r} (one of rk4, dp54, cvodes)")
    dt = simmod._num("dt", runkw.get("dt", 0.01))
    if not dt > 0:
        raise UsageError(f"dt = {dt:g}: the step must be positive (--set dt=...)")
    if not t_final > 0:
        raise UsageError(f"t_final = {t_final:g}: must be positive (--t-final)")
    if method == "dp54":                           # no step: samples every t_final / 2000 by default
        t_out = runkw.get("t_out", t_final / 2000.0)
    else:
        affordable = t_final / dt <= max_steps     # else flexmex.runtime.sim refuses the run (the step limit)
        t_out = runkw.get("t_out", max(dt, round(t_final / 2000.0 / dt) * dt) if affordable else dt)
    tol = {k: runkw[k] for k in ("rtol", "atol") if k in runkw}
    if method == "rk4" and tol:
        raise UsageError(f"{', '.join(tol)}: for --method dp54 or cvodes (rk4 takes dt)")
    if method == "dp54" and "dt" in runkw:
        raise UsageError("dt: for --method rk4 or cvodes (dp54 takes rtol/atol; t_out sets the samples)")
    failure = None
    try:
        r = simmod.simulate(model, law, lparams, x0, t_final, dt=None if method == "dp54" else dt, t_out=t_out,
                            progress=progress, label=f"{model.name}/{law}", method=method, inputs=sched,
                            max_steps=max_steps, max_samples=max_samples, **tol)
    except simmod.SimulationError as e:
        if e.result is None:
            raise
        r, failure = e.result, e
    except ModelError as e:          # raised only while setting up the law (the run itself returns codes)
        raise UsageError(f"{model.name}/{law}: cannot set up the run with these parameters: {e}") from None
    run = Run(law, law, lparams)
    claim_output_dir(d)
    if failure is not None:
        _save_failed_run(model, law, r, failure, d, dict(spacecraft=model.name, law=law, t_final_s=t_final,
                                                           law_params=r.law_params, model_overrides=mparams,
                                                           initial=kw))
    s = series(model, r, run)
    m = metrics(model, r, s)
    write_npz(d / "trajectory.npz", r)
    files = ["trajectory.npz"]
    scen = Scenario(name=f"{model.name}_{law}", title=f"{model.name}: {law} (custom run)", spacecraft=model.name,
                    figures="custom", runs=(run,), t_final=t_final, initial=kw, dt=dt, out_dt=float(t_out))
    files += [p.name for p in plots.plot_scenario(scen, model, {law: RunData(run, r, s, m)}, d)]
    integ = {k: (float(r.stats[k]) if r.stats[k] is not None and k != "method" else r.stats[k])
             for k in ("method", "dt", "rtol", "atol")}
    integ.update(steps=r.stats["steps"], rhs_calls=r.stats["rhs_calls"], law_calls=r.stats["law_calls"])
    summ = Summary(spacecraft=model.name, law=law, t_final_s=t_final, out=str(d), metrics=m,
                   law_params=r.law_params, model_overrides=mparams, initial=kw, integrator=integ, files=files,
                   inputs=sched.record() if sched is not None else None,
                   warnings=run_warnings(m), notes=list(r.stats.get("notes", [])))
    write_json(d / "summary.json", dict(summ))
    return summ
