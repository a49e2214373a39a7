"""Worker-side execution of a sweep: a batch of samples through the compiled driver.

:func:`run_batch` is the Dask task.  Each worker process loads (compiles at most once, the
content-hash cache of runtime/model.py under ``$FLEXMEX_CACHE``) the study's model on its
first batch and keeps it; every sample then

1. draws its values (runtime/sweep/sampling.py: a function of (seed, replicate) only);
2. is checked as ``flexmex simulate`` checks a run (:func:`flexmex.runtime.runs.plan_run`: the
   parameter rules of flexmex.derive.rules through ``LoadedModel.set_params``, the law's parameter
   names and values, the initial conditions, the integration keys) -- a break is a row with
   status ``rejected`` and the rule as its message;
3. flies in ONE call into the C driver (:func:`flexmex.runtime.sim.simulate`: no Python per step);
   a law or integration failure is a row ``failed`` with the message ``simulate`` prints;
4. gets every metric ``simulate`` reports (:func:`flexmex.runtime.runs.metrics`), flattened to
   columns (:func:`flatten_metrics`).

A sample never raises: one bad sample is one row, the campaign goes on.
"""
from __future__ import annotations

import hashlib
import json
import time
import warnings
from pathlib import Path

import numpy as np

from .. import runs
from .. import sim as simmod
from ..errors import UsageError
from ..model import ModelError, load
from .sampling import draw, sample_coords
from .study import Study, from_spec, nominal_overrides

#: metrics of runs.metrics kept as JSON text (lists of [t0, t1] intervals, [t, value] minima),
#: with a count column beside each
LIST_METRICS = ("near_singular_intervals_s", "sigma33_local_minima_below_threshold", "singular_intervals_s")
#: timing of one sample (machine- and load-dependent: not part of a result's identity)
TIMING = ("wall_s", "steps_per_s")
BASE_COLUMNS = ("sample", "replicate", "grid_point", "status", "message")

_MODELS: dict = {}          # per worker process: (model reference, manifest sha) -> LoadedModel


def manifest_sha(model) -> str:
    return hashlib.sha256((Path(model.dir) / "manifest.json").read_bytes()).hexdigest()


def _one_line(e: BaseException) -> str:
    return " ".join(str(e).split()) or type(e).__name__


def flatten_metrics(m: dict) -> dict:
    """runs.metrics -> flat columns: per-appendage lists as ``<name>_1..``, interval lists as
    JSON text plus ``<name>_count``; timing apart (:data:`TIMING`)."""
    out: dict = {}
    for k, v in m.items():
        if k in TIMING:
            continue
        if k in LIST_METRICS:
            out[k] = json.dumps(v)
            out[f"{k}_count"] = float(len(v))
        elif isinstance(v, list):
            for i, x in enumerate(v, start=1):
                out[f"{k}_{i}"] = None if x is None else float(x)
        elif isinstance(v, str):
            out[k] = v
        else:
            out[k] = None if v is None else float(v)
    return out


def get_model(ref: str, sha: str | None = None):
    key = (ref, sha)
    m = _MODELS.get(key)
    if m is None:
        m = load(ref)
        if sha is not None and manifest_sha(m) != sha:
            raise UsageError(f"{m.dir}: this worker's model {m.name} is not the one the study was checked "
                             f"against (manifest.json differs; regenerate or deploy the same generated/ here)")
        _MODELS[key] = m
    return m


def sample_overrides(study: Study, grid: dict, values: dict) -> dict:
    return {**nominal_overrides(study), **grid, **values}


def run_sample(study: Study, model, nominal: dict, i: int) -> dict:
    """One row (see module docstring); never raises (except KeyboardInterrupt)."""
    wall = time.perf_counter()
    row = _run_sample(study, model, nominal, i)
    row["wall_s"] = time.perf_counter() - wall
    return row


def _run_sample(study: Study, model, nominal: dict, i: int) -> dict:
    r, g = sample_coords(study, i)
    row: dict = {"sample": i, "replicate": r, "grid_point": g, "status": "ok", "message": ""}
    grid = study.grid_values(g)
    row.update(grid)
    try:
        values, extra = draw(study, nominal, r)
    except Exception as e:          # noqa: BLE001 -- a row, never a stopped campaign
        row.update(status="failed", message=f"drawing the sample: {_one_line(e)}")
        return row
    row.update(values)
    row.update(extra)
    model.reset_params()
    try:
        with np.errstate(all="ignore"):
            pl = runs.plan_run(model, study.law, study.t_final, sample_overrides(study, grid, values),
                               method=study.method, max_steps=study.max_steps)
    except UsageError as e:
        row.update(status="rejected", message=_one_line(e))
        return row
    except Exception as e:          # noqa: BLE001
        row.update(status="rejected", message=f"{type(e).__name__}: {_one_line(e)}")
        return row
    try:
        res = simmod.simulate(model, study.law, pl.lparams, pl.x0, pl.t_final,
                              dt=None if pl.method == "dp54" else pl.dt, t_out=pl.t_out, method=pl.method,
                              max_steps=study.max_steps, label=f"{model.name}/{study.law}#{i}", **pl.tol)
    except simmod.SimulationError as e:
        row.update(status="failed", message=_one_line(e))
        return row
    except ModelError as e:         # raised only while setting up the law
        row.update(status="failed", message=f"{model.name}/{study.law}: cannot set up the run with these "
                                            f"parameters: {_one_line(e)}")
        return row
    except UsageError as e:         # a law parameter value out of its rule (checked when packing the law)
        row.update(status="rejected", message=_one_line(e))
        return row
    except Exception as e:          # noqa: BLE001
        row.update(status="failed", message=f"{type(e).__name__}: {_one_line(e)}")
        return row
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            s = runs.series(model, res)
            m = runs.metrics(model, res, s)
    except Exception as e:          # noqa: BLE001
        row.update(status="failed", message=f"computing the metrics: {type(e).__name__}: {_one_line(e)}")
        return row
    row.update(flatten_metrics(m))
    w = runs.run_warnings(m)
    row["warnings"] = "; ".join(w)
    return row


def run_batch(spec: dict, indices: list[int]) -> list[dict]:
    """The Dask task: the rows of ``indices`` (a list of sample numbers) of the study ``spec``
    (:meth:`Study.spec` plus ``nominal`` and ``manifest_sha``)."""
    study = from_spec(spec)
    model = get_model(spec["spacecraft_ref"], spec.get("manifest_sha"))
    return [run_sample(study, model, spec["nominal"], int(i)) for i in indices]
