"""Open-loop inputs: constant values and time tables (CSV) of the model's inputs.

The compiled driver flies them (``runtime/csrc/driver.c``, ``fx_sched`` of ``laws.h``): the
table goes into the law's parameter array and is added to the law's inputs at every call,
so ``u = law(t, x) + table(t)``; with ``law='none'`` the model is driven by the table alone.
No Python runs per step.

CSV file (``flexmex simulate ... --inputs FILE.csv [--hold | --linear]``)::

    # lines starting with '#' and blank lines are skipped
    t, g_e_x, g_w_1          <- header: a time column 't' (s) and input names of the manifest
    0.0, 0.0, 0.01
    5.0, 0.002, 0.0

* times strictly increasing, the first at or before the start of the run (t = 0); every
  value a finite number (``float()`` syntax: ``1e-3``, no ``nan`` / ``inf``);
* inputs without a column are 0 (plus the law's), columns are in the manifest's units
  (``flexmex simulate SPACECRAFT --list`` shows them);
* ``hold`` (the default): zero-order hold, u = u_k on t_k <= t < t_{k+1}; ``linear``: linear
  between the rows.  After the last row its values are held to the end of the run (the
  printed summary says so when the table ends before ``t_final``);
* with ``--method rk4`` or ``cvodes`` the times of a held table must lie on the step grid
  (multiples of ``dt``: the input changes between steps, where RK4 integrates it exactly);
  ``--method dp54`` restarts at every row instead.  ``cvodes`` samples the law and the table
  every ``dt`` and holds them, so it takes held tables only.
* at most :data:`MAX_ROWS` rows.

Constant inputs (``--input g_w_1=0.01``, repeatable) are a one-row table, or are added to
every row of a CSV file that has no column of that name.
"""
from __future__ import annotations

import csv
import difflib
import hashlib
import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from flexmex.derive.rules import magnitude_problem

from .errors import UsageError

MAX_ROWS = 1_000_000
MAX_BYTES = 200 * 1024 * 1024
INTERP = ("hold", "linear")
TTOL = 1e-9                    # FX_SCHED_TTOL of laws.h: times within TTOL (1 + |t|) s count as equal
GRID_TOL = 1e-6                # a held row's time may be this many steps off the dt grid (then snapped)


@dataclass(frozen=True)
class InputSchedule:
    """Rows (t_k, u_k) over all of the model's inputs (``u``: m x nu, manifest order)."""
    t: np.ndarray
    u: np.ndarray
    interp: str = "hold"
    source: str = "--input"
    columns: tuple = ()                       # the inputs the user set (the others are 0)
    notes: list = field(default_factory=list)
    sha256: str | None = None                 # of the CSV file's bytes

    @property
    def rows(self) -> int:
        return int(self.t.size)

    def at(self, t: float, side: int = 1) -> np.ndarray:
        """The table at time t (numpy reference of laws.c fx_sched_add)."""
        if self.interp == "hold":
            tol = TTOL * (1.0 + abs(t))
            k = int(np.searchsorted(self.t, t - tol if side < 0 else t + tol, side="right")) - 1
            return self.u[max(k, 0)].copy()
        k = int(np.searchsorted(self.t, t, side="right")) - 1
        if k < 0 or k >= self.rows - 1:
            return self.u[0 if k < 0 else -1].copy()
        w = (t - self.t[k]) / (self.t[k + 1] - self.t[k])
        return self.u[k] + w * (self.u[k + 1] - self.u[k])

    def record(self) -> dict:
        """What the run's summary.json says about the inputs."""
        return {"source": self.source, "interpolation": self.interp, "rows": self.rows,
                "t_first_s": float(self.t[0]), "t_last_s": float(self.t[-1]), "columns": list(self.columns),
                "constant": self.rows == 1, "sha256": self.sha256}


def _nearest(name: str, names: Sequence[str]) -> str:
    near = difflib.get_close_matches(name, list(names), n=3, cutoff=0.6)
    return f"; nearest: {', '.join(near)}" if near else ""


def _unknown_input(where: str, name: str, inputs: Sequence[str], model: str) -> UsageError:
    return UsageError(f"{where}: {name!r} is not an input of {model} (inputs: {', '.join(inputs)}"
                      f"{_nearest(name, inputs)})")


def _finite(where: str, text: str) -> float:
    s = text.strip()
    if not s:
        raise UsageError(f"{where}: empty value (give a number)")
    try:
        v = float(s)
    except ValueError:
        raise UsageError(f"{where}: {s!r} is not a number") from None
    if not math.isfinite(v):
        raise UsageError(f"{where}: {s!r} is not finite (every value must be a finite number)")
    return _in_range(where, v)


def _in_range(where: str, v: float) -> float:
    """An input within flexmex.derive.rules' magnitude bound (|u| <= 1e12 SI, as every other number)."""
    prob = magnitude_problem(v)
    if prob:
        raise UsageError(f"{where}: {prob}")
    return v


def parse_constants(items: Sequence[str] | Mapping | None, inputs: Sequence[str], model: str) -> dict[str, float]:
    """``--input NAME=VALUE`` items (or a mapping) -> {input name: value}, validated."""
    out: dict[str, float] = {}
    if items is None:
        return out
    pairs = list(items.items()) if isinstance(items, Mapping) else []
    if not isinstance(items, Mapping):
        for it in items:
            if "=" not in str(it):
                raise UsageError(f"--input {it!r}: expected NAME=VALUE (e.g. --input {inputs[0] if inputs else 'g_e_x'}=0.01)")
            k, v = str(it).split("=", 1)
            pairs.append((k.strip(), v))
    for k, v in pairs:
        if k not in inputs:
            raise _unknown_input(f"--input {k}", k, inputs, model)
        if k in out:
            raise UsageError(f"--input {k}: given twice")
        # a number given through the Python API is checked as its text, by the one rule (_finite)
        val = _finite(f"--input {k}", v if isinstance(v, str) else str(v))
        out[k] = val
    return out


def read_csv(path: str | Path, inputs: Sequence[str], model: str) -> tuple[np.ndarray, dict[str, np.ndarray], str]:
    """The table of a CSV file: (times, {input: column}, SHA-256 of the bytes); every rule of
    the module docstring is checked, a violation is one UsageError naming the file, the line
    and the column."""
    p = Path(path)
    try:
        if not p.is_file():
            raise UsageError(f"{p}: no such file (--inputs takes a CSV file)" if not p.exists()
                             else f"{p}: not a regular file (--inputs takes a CSV file)")
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise UsageError(f"{p}: {size} bytes, more than the {MAX_BYTES} an input table may have")
        raw = p.read_bytes()
    except OSError as e:
        raise UsageError(f"{p}: cannot read: {e.strerror or e}") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise UsageError(f"{p}: not UTF-8 text (byte {e.start})") from None
    header = None
    times: list[float] = []
    cols: list[list[float]] = []
    try:
        rows = list(csv.reader(io.StringIO(text, newline=""), skipinitialspace=True))
    except csv.Error as e:
        raise UsageError(f"{p}: not a CSV file ({e})") from None
    for lineno, row in enumerate(rows, 1):
        if not row or all(not f.strip() for f in row) or row[0].lstrip().startswith("#"):
            continue
        if header is None:
            header = [f.strip() for f in row]
            if "t" not in header:
                raise UsageError(f"{p}: line {lineno}: the header has no time column 't' "
                                 f"(header: {', '.join(header)}; e.g. 't, {inputs[0] if inputs else 'g_e_x'}')")
            seen = set()
            for name in header:
                if name in seen:
                    raise UsageError(f"{p}: line {lineno}: column {name!r} appears twice")
                seen.add(name)
                if name != "t" and name not in inputs:
                    raise _unknown_input(f"{p}: line {lineno}: column {name!r}", name, inputs, model)
            if len(header) < 2:
                raise UsageError(f"{p}: line {lineno}: the header names no input (columns: 't' and input names)")
            it = header.index("t")
            cols = [[] for _ in header]
            continue
        if len(row) != len(header):
            raise UsageError(f"{p}: line {lineno}: {len(row)} fields, the header has {len(header)}")
        if len(times) >= MAX_ROWS:
            raise UsageError(f"{p}: more than {MAX_ROWS} rows (the limit of an input table)")
        for j, (name, f) in enumerate(zip(header, row)):
            cols[j].append(_finite(f"{p}: line {lineno}: column {name!r}", f))
        t = cols[it][-1]
        if times and not t > times[-1]:
            raise UsageError(f"{p}: line {lineno}: t = {t:g} s does not increase (previous row t = {times[-1]:g} s; "
                             f"times must be strictly increasing)")
        times.append(t)
    if header is None:
        raise UsageError(f"{p}: empty (expected a header 't, <input>, ...' and rows of numbers)")
    if not times:
        raise UsageError(f"{p}: no rows after the header")
    table = {name: np.array(c, float) for name, c in zip(header, cols) if name != "t"}
    return np.array(times, float), table, hashlib.sha256(raw).hexdigest()


def build(model_name: str, inputs: Sequence[str], constants: Mapping[str, float] | None = None,
          csv_path: str | Path | None = None, interp: str = "hold", t0: float = 0.0) -> InputSchedule | None:
    """The schedule of constant inputs and/or a CSV file over all ``inputs`` (None if neither)."""
    if interp not in INTERP:
        raise UsageError(f"input interpolation {interp!r}: one of {', '.join(INTERP)}")
    constants = dict(constants or {})
    if csv_path is None:
        if not constants:
            return None
        u = np.zeros((1, len(inputs)))
        for k, v in constants.items():
            u[0, inputs.index(k)] = v
        return InputSchedule(np.array([float(t0)]), u, "hold", "--input", tuple(constants))
    t, table, sha = read_csv(csv_path, inputs, model_name)
    both = sorted(set(table) & set(constants))
    if both:
        raise UsageError(f"--input {both[0]}: {csv_path} has a column {both[0]!r} too (give each input once)")
    if t[0] > t0 + TTOL * (1.0 + abs(t0)):
        raise UsageError(f"{csv_path}: the first row is at t = {t[0]:g} s, after the start of the run "
                         f"(t = {t0:g} s): add a row at t = {t0:g}")
    u = np.zeros((t.size, len(inputs)))
    for k, col in table.items():
        u[:, inputs.index(k)] = col
    for k, v in constants.items():
        u[:, inputs.index(k)] += v
    return InputSchedule(t, u, interp, str(csv_path), tuple(list(table) + list(constants)), sha256=sha)


def for_run(s: InputSchedule, method: str, dt: float | None, t0: float, t_final: float, hold: str) -> InputSchedule:
    """Check the schedule against the run (method, step) and put a held table's times on the
    step grid (they are within GRID_TOL steps of it, else UsageError).  Adds the notes the
    summary prints (the table ending before t_final)."""
    notes = []
    t = s.t.copy()
    if s.rows > 1 and method == "cvodes" and s.interp == "linear":
        raise UsageError(f"{s.source}: linear inputs with --method cvodes: CVODES holds the law and the inputs "
                         f"over each control interval dt; use --hold, or --method rk4 / dp54")
    if s.rows > 1 and method in ("rk4", "cvodes") and s.interp == "hold" and dt:
        n = (t - t0) / dt
        k = np.round(n)
        off = np.abs(n - k) > GRID_TOL
        if np.any(off & (t > t0)):
            i = int(np.flatnonzero(off & (t > t0))[0])
            raise UsageError(f"{s.source}: row {i + 1}: t = {t[i]:.12g} s is not on the step grid of dt = {dt:g} s "
                             f"(a held input changes between steps: make the times multiples of dt, "
                             f"or use --linear or --method dp54)")
        t = np.where(t > t0, t0 + k * dt, t)          # exactly the driver's step times t0 + n dt
        if np.any(np.diff(t) <= 0):
            i = int(np.flatnonzero(np.diff(t) <= 0)[0])
            raise UsageError(f"{s.source}: rows {i + 1} and {i + 2} fall on the same step of dt = {dt:g} s")
    if s.rows > 1 and hold == "step" and s.interp == "linear":
        notes.append("inputs: with hold=step the linear table is sampled at each step's start and held")
    if s.rows > 1 and t[-1] < t_final - TTOL * (1.0 + abs(t_final)):
        notes.append(f"inputs: {s.source} ends at t = {t[-1]:g} s; its last row is held to t_final = {t_final:g} s")
    return InputSchedule(t, s.u, s.interp, s.source, s.columns, notes, s.sha256)
