"""Running a campaign on Dask (dask.distributed): ``flexmex sweep STUDY.toml``.

:func:`run` checks the study against the model (bad input: one line, exit 2, nothing
written), opens the results store (resuming what is there), and runs the missing samples in
batches as Dask tasks (:func:`flexmex.runtime.sweep.worker.run_batch`): by default on an embedded
``LocalCluster`` (one worker process per core, one thread each: the C driver holds the GIL-free
part only briefly, processes scale); ``scheduler="tcp://host:8786"`` uses an existing cluster
(``dask scheduler`` / ``dask worker`` on any machines that can import flexmex and find the
same generated model).  Rows come back to this process, which writes one Parquet part per
finished batch (runtime/sweep/store.py) and shows a progress bar on stderr.
"""
from __future__ import annotations

import logging
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from .. import runs
from .. import sim as simmod
from ..errors import UsageError
from ..model import load
from . import store as st
from . import summary as sm
from .study import Study, StudyError, check_against_model, load_study, nominal_overrides
from .worker import flatten_metrics, manifest_sha, run_sample


def _metric_kinds(study: Study, model, nominal: dict) -> dict:
    """The metric columns of this model and law: from a short flight (two sample intervals)
    of the nominal sample; a nominal sample that breaks a rule is a bad study."""
    grid0 = study.grid_values(0)
    ov = {**nominal_overrides(study), **grid0, **nominal}
    model.reset_params()
    try:
        pl = runs.plan_run(model, study.law, study.t_final, ov, method=study.method, max_steps=study.max_steps)
    except UsageError as e:
        raise StudyError(study.path, "(nominal sample)", f"the study's fixed and nominal values break a rule: "
                                                        f"{' '.join(str(e).split())}") from None
    t_short = min(pl.t_final, 2.0 * float(pl.t_out))
    lp = dict(pl.lparams)
    try:
        res = simmod.simulate(model, study.law, lp, pl.x0, t_short, dt=None if pl.method == "dp54" else pl.dt,
                              t_out=pl.t_out, method=pl.method, max_steps=study.max_steps, **pl.tol)
    except simmod.SimulationError as e:
        if e.result is None or len(e.result.t) < 2:
            raise StudyError(study.path, "(nominal sample)", f"fails at its start: {' '.join(str(e).split())}") from None
        res = e.result
    except Exception as e:          # noqa: BLE001 -- the message, not a traceback
        raise StudyError(study.path, "(nominal sample)", f"cannot be flown: {' '.join(str(e).split())}") from None
    with np.errstate(all="ignore"):
        m = runs.metrics(model, res, runs.series(model, res))
    model.reset_params()
    return {k: ("str" if isinstance(v, str) else "float") for k, v in flatten_metrics(m).items()}


def prepare(study_path, samples: int | None = None):
    """(study, model, nominal, record, schema): every check that needs no output directory."""
    study = load_study(study_path)
    if samples is not None and not 1 <= samples <= 10_000_000:
        raise UsageError(f"--samples {samples}: must be between 1 and 10000000")
    try:
        model = load(study.spacecraft_ref)
        runs.check_model_size(model)
    except UsageError as e:
        raise StudyError(study.path, "spacecraft", " ".join(str(e).split())) from None
    nominal = check_against_model(study, model)
    kinds = _metric_kinds(study, model, nominal)
    params = []
    for d in study.dispersions:
        params += [t for t in d.targets if t not in params] + list(d.drawn_columns)
    campaign = {**study.fingerprint_fields(), "model_manifest_sha256": manifest_sha(model), "nominal": nominal}
    record = {"fingerprint": st.fingerprint(campaign), "campaign": campaign, "study_file": str(study.path),
              "samples": samples or study.samples,
              "columns": {"grid": list(study.grid), "parameters": params, "metrics": kinds}}
    schema = st.build_schema(study.grid, params, kinds)
    return study, model, nominal, record, schema


class Progress:
    """A progress bar on stderr: done/total, throughput, ETA, the counts of each status."""

    def __init__(self, total: int, done0: int, quiet: bool):
        self.total, self.done, self.quiet = total, done0, quiet
        self.new = 0
        self.counts = {"ok": 0, "rejected": 0, "failed": 0}
        self.t0 = time.perf_counter()
        self.last = 0.0
        self.tty = sys.stderr.isatty()

    def update(self, rows) -> None:
        for r in rows:
            self.counts[r["status"]] = self.counts.get(r["status"], 0) + 1
        self.done += len(rows)
        self.new += len(rows)
        now = time.perf_counter()
        if self.quiet or (now - self.last < (0.2 if self.tty else 10.0) and self.done < self.total):
            return
        self.last = now
        el = now - self.t0
        rate = self.new / el if el > 0 else 0.0
        left = self.total - self.done
        eta = left / rate if rate > 0 else float("nan")
        frac = self.done / self.total if self.total else 1.0
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        c = self.counts
        line = (f"sweep [{bar}] {self.done}/{self.total} ({100 * frac:.0f}%) {rate:.1f} samples/s "
                f"ETA {_dur(eta)}  ok {c['ok']} rejected {c['rejected']} failed {c['failed']}")
        sys.stderr.write(("\r" + line) if self.tty else line + "\n")
        sys.stderr.flush()

    def close(self) -> None:
        if not self.quiet and self.tty:
            sys.stderr.write("\n")


def _dur(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def _client(scheduler: str | None, workers: int | None):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as e:
            raise UsageError(f"--scheduler {scheduler}: cannot connect: {' '.join(str(e).split())}") from None
        try:
            client.wait_for_workers(1, timeout=60)
        except TimeoutError:
            client.close()
            raise UsageError(f"--scheduler {scheduler}: no worker joined within 60 s") from None
        return client, None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.CRITICAL, scheduler_port=0)   # no worker tracebacks at shutdown
    return Client(cluster), cluster


def run(study_path, samples: int | None = None, scheduler: str | None = None, out=None,
        workers: int | None = None, quiet: bool = False, only: int | None = None, batch: int | None = None,
        plots: bool = True) -> dict:
    """Run (or resume) the campaign of ``study_path``; returns the summary (summary.py)."""
    t_start = time.perf_counter()
    study, model, nominal, record, schema = prepare(study_path, samples)
    n = samples or study.samples
    total = study.total(n)
    if only is not None:
        if not 0 <= only < total:
            raise UsageError(f"--only {only}: this study has samples 0..{total - 1}")
        row = run_sample(study, model, nominal, only)
        return {"only": row, "replay": sm.replay_commands(study, row, len(model.devices), str(study_path))}
    out = Path(out) if out is not None else Path("reports/sweep") / Path(study.path).stem
    store = st.Store(out, record, schema)
    store.check()
    done = store.done()
    todo = [i for i in range(total) if i not in done]
    timing = {"prepare_s": time.perf_counter() - t_start}
    client = cluster = None
    if todo:                         # connect (or start the cluster) before anything is written
        t0 = time.perf_counter()
        client, cluster = _client(scheduler, workers)
        timing["cluster_start_s"] = time.perf_counter() - t0
    try:
        store.open(study.text)
        if todo:
            spec = {**study.spec(), "nominal": nominal, "manifest_sha": record["campaign"]["model_manifest_sha256"]}
            timing.update(_execute(client, spec, todo, total, total - len(todo), store, quiet, batch or study.batch))
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    t1 = time.perf_counter()
    table = store.read(total)
    store.write_results(table)
    summ = sm.summarize(study, table, {**record, "samples": n}, out, len(model.devices), str(study_path), plots=plots)
    timing["summary_s"] = time.perf_counter() - t1
    summ["out"] = str(out)
    summ["ran"] = len(todo)
    summ["timing"] = timing          # this run's wall times (not written: they depend on the machine and its load)
    return summ


def _execute(client, spec, todo, total, done0, store, quiet, batch) -> dict:
    """Run ``todo`` on the cluster of ``client``, one part file per finished batch; returns
    the wall time of the samples, the worker count and the batch size."""
    from dask.distributed import as_completed

    from .worker import run_batch

    t1 = time.perf_counter()
    prog = Progress(total, done0, quiet)
    try:
        nw = max(1, len(client.scheduler_info().get("workers", {})))
        size = batch or max(1, min(50, math.ceil(len(todo) / (16 * nw))))     # ~16 tasks per worker: balanced ends
        chunks = [todo[k:k + size] for k in range(0, len(todo), size)]
        futs = [client.submit(run_batch, spec, ch, pure=False) for ch in chunks]
        for fut in as_completed(futs):
            try:
                rows = fut.result()
            except UsageError as e:
                raise UsageError(f"a worker could not run the study: {' '.join(str(e).split())}") from None
            store.write_part(rows)
            prog.update(rows)
            _maybe_stop_for_test(store)
        t2 = time.perf_counter()
    finally:
        prog.close()
    return {"samples_s": t2 - t1, "workers": nw, "batch": size}


def _maybe_stop_for_test(store) -> None:
    """FLEXMEX_SWEEP_STOP_AFTER=N: behave as if interrupted (Ctrl-C) once N part files exist
    (tests of the resume; not for users)."""
    lim = os.environ.get("FLEXMEX_SWEEP_STOP_AFTER")
    if lim and len(store.part_files()) >= int(lim):
        raise KeyboardInterrupt
