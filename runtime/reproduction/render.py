"""The reproduction's figures drawn in a process pool while the next scenarios fly.

Drawing the PNGs (matplotlib's Agg: ticks, texts, legends, lines, then the PNG's zlib) is most of
``flexmex reproduce``; the simulations are compiled code.  :class:`Renderer` draws each figure
(:func:`flexmex.runtime.plots.figures`: one builder per file) in a worker process as soon as its
scenario has flown, while the main process flies the next one; the main process alone writes
the files (atomically, in the order the serial path writes them), so what lands on disk does not
depend on which worker drew what or when.  A figure is the same bytes whichever process draws it
(the same matplotlib, fonts and rc settings: the workers are forked from the main process, or
import the same modules where there is no fork); tests/test_reproduce_render.py compares the
pool's bytes with the serial path's.

* The pool has one worker per CPU this process may use (``os.sched_getaffinity``, else
  ``os.cpu_count()``); with one CPU, ``workers=1``, or where no process pool can be started
  (no ``/dev/shm``, no semaphores) the figures are drawn here, one after the other, by the same
  function.  A worker that dies (killed, out of memory) costs nothing but time: its figures are
  drawn again here.
* A figure that shows a whole group (seed Figs. 5-6: the three Table 3 cases in one figure, the
  same file in each case's directory; :data:`flexmex.runtime.plots.GROUP_KINDS`) is drawn once
  and its bytes written into every member's directory.
* Once every scenario has flown the main process draws, too (:meth:`Renderer.help`): the
  figures no worker has taken yet, from the last submitted back, while the workers take them
  from the front.
* The workers ignore SIGINT: Ctrl-C reaches the main process, which stops the pool
  (``flexmex: interrupted``, no worker tracebacks).
"""
from __future__ import annotations

import dataclasses
import multiprocessing
import os
import signal
import time
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from .. import plots
from ..runs import RunData


def default_workers() -> int:
    """The CPUs this process may run on (its affinity mask where the OS has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _worker_init() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _draw(scen, names, data: dict, group: dict | None, k: int) -> tuple[bytes, float]:
    """The PNG of the scenario's ``k``-th figure and the wall seconds it took (in any process)."""
    t0 = time.perf_counter()
    _, build = plots.figures(scen, names, data, group)[k]
    return plots.png(build()), time.perf_counter() - t0


def _plot_data(data: dict | None) -> dict | None:
    """What the figures read of each run (its Run and series): no trajectory arrays, no model."""
    if data is None:
        return None
    return {lab: RunData(d.run, None, d.s, d.m) for lab, d in data.items()}


class _Here:
    """A figure drawn in this process when asked for (the serial path; a future's stand-in)."""

    def __init__(self, args):
        self.args = args
        self._value = None

    def result(self):
        if self._value is None:
            self._value = _draw(*self.args)
        return self._value


class Renderer:
    """Figures of reproduced scenarios: :meth:`submit` as soon as a scenario's runs are in,
    :meth:`write` into its directory later; :meth:`close` at the end (or use ``with``)."""

    def __init__(self, workers: int | None = None):
        self.workers = default_workers() if workers is None else max(1, int(workers))
        self._pool: ProcessPoolExecutor | None = None
        self._shared: dict[tuple, object] = {}          # group figures: drawn once
        self._done: dict[int, tuple] = {}               # id(handle): (handle, PNG bytes, seconds)
        self._handles: list = []                         # in submission order
        if self.workers > 1:
            methods = multiprocessing.get_all_start_methods()
            ctx = multiprocessing.get_context("fork" if "fork" in methods else None)
            try:
                self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx,
                                                 initializer=_worker_init)
                self._pool.submit(int).result()          # the workers start now, before any other thread
            except (OSError, ImportError, NotImplementedError, ValueError, BrokenProcessPool):
                self.close()                             # no semaphores, no /dev/shm, no fork
        if self._pool is None:
            self.workers = 1

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close(cancel=exc[0] is not None)

    def close(self, cancel: bool = False) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=cancel)
            self._pool = None

    def _start(self, args):
        if self._pool is not None:
            try:
                return self._pool.submit(_draw, *args), args
            except (BrokenProcessPool, RuntimeError, OSError):
                self.close()
        return _Here(args), args

    def submit(self, scen, model, data: dict, group: dict | None = None) -> list[tuple[str, object]]:
        """Start drawing the scenario's figures; returns [(file name, handle)] for :meth:`write`."""
        names = plots.plot_names(model)
        jobs = plots.figures(scen, names, data, group)
        light = dataclasses.replace(scen, claims=())     # the claims' checks are closures: not sent
        pdata, pgroup = _plot_data(data), _plot_data(group)
        out = []
        for k, (fname, _) in enumerate(jobs):
            key = (scen.group, scen.plot, fname, tuple(group)) if group and scen.plot in plots.GROUP_KINDS else None
            if key is not None and key in self._shared:
                out.append((fname, self._shared[key]))
                continue
            handle = self._start((light, names, pdata, pgroup, k))
            self._handles.append(handle)
            if key is not None:
                self._shared[key] = handle
            out.append((fname, handle))
        return out

    def _result(self, handle) -> tuple[bytes, float]:
        fut, args = handle
        if isinstance(fut, Future):
            if fut.cancel():                             # not started yet: this process is free, draw it here
                return _draw(*args)
            try:
                return fut.result()
            except BrokenProcessPool:                    # a worker died: draw it here
                self.close()
                return _draw(*args)
        return fut.result()

    def help(self) -> int:
        """Draw here, from the last submitted back, the figures no worker has taken yet (call it
        when this process has nothing else to do: every figure submitted); returns how many."""
        n = 0
        for handle in reversed(self._handles):
            fut, args = handle
            if id(handle) not in self._done and isinstance(fut, Future) and fut.cancel():
                self._done[id(handle)] = (handle, *_draw(*args))
                n += 1
        return n

    def write(self, jobs: list[tuple[str, object]], d: Path) -> tuple[list[Path], float]:
        """Wait for the figures of :meth:`submit` and write them (atomically) into ``d``; returns
        their paths and the seconds their drawing took in its process (a group figure counts
        once, for the first directory it is written into).  A figure no worker has started yet
        is drawn here (this process has nothing else to do)."""
        paths, took = [], 0.0
        for fname, handle in jobs:
            if id(handle) not in self._done:
                self._done[id(handle)] = (handle, *self._result(handle))
                took += self._done[id(handle)][2]
            paths.append(plots.write_png(Path(d) / fname, self._done[id(handle)][1]))
        return paths, took
