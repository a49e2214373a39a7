"""The results of a sweep on disk: Parquet part files, written as batches finish.

Layout of ``--out DIR``::

    .flexmex-output          the output marker (runtime/fileio.py; written first)
    sweep.json               the campaign's fingerprint, the study as checked, the column kinds
    study.toml               the study file's text as it was run
    parts/part-<first>.parquet   one per finished batch (pyarrow), written atomically
    results.parquet          every row, sorted by sample (rewritten at the end of each run)
    summary.json, summary.md, plots/*.png   (runtime/sweep/summary.py)

A part file appears complete or not at all (temporary file + rename, runtime/fileio.py), so an
interrupted campaign leaves only finished samples; re-running the same study into the same
DIR reads the ``sample`` column of the parts and runs the rest.  A different study (any
field but ``samples``, ``batch`` and ``description``; or a regenerated model) in the same DIR is an
error naming the fields that differ, never a silent mix.
"""
from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from ..errors import UsageError
from ..fileio import atomic_write, atomic_write_text, claim_output_dir, output_dir_problem
from .worker import BASE_COLUMNS, TIMING

FORMAT = "flexmex-sweep"
PART_GLOB = "part-*.parquet"


def fingerprint(fields: dict) -> str:
    return hashlib.sha256(json.dumps(fields, sort_keys=True).encode()).hexdigest()


def build_schema(grid: dict, params: list[str], metric_kinds: dict) -> pa.Schema:
    """Columns: sample, replicate, grid_point, status, message; the grid keys; the drawn
    values by name; every metric (float64, or text); warnings; wall_s."""
    f = [pa.field("sample", pa.int64()), pa.field("replicate", pa.int64()), pa.field("grid_point", pa.int64()),
         pa.field("status", pa.string()), pa.field("message", pa.string())]
    for k, vals in grid.items():
        f.append(pa.field(k, pa.string() if isinstance(vals[0], str) else pa.float64()))
    f += [pa.field(k, pa.float64()) for k in params]
    f += [pa.field(k, pa.string() if kind == "str" else pa.float64()) for k, kind in metric_kinds.items()]
    f += [pa.field("warnings", pa.string()), pa.field("wall_s", pa.float64())]
    return pa.schema(f)


class Store:
    def __init__(self, out: Path, record: dict, schema: pa.Schema):
        self.dir = Path(out)
        self.parts = self.dir / "parts"
        self.record = record            # fingerprint, study, columns
        self.schema = schema

    # ---- opening -------------------------------------------------------------------------
    def check(self) -> None:
        """Before anything is written: DIR may be used, and holds no other study's results."""
        prob = output_dir_problem(self.dir)
        if prob:
            raise UsageError(prob)
        meta = self.dir / "sweep.json"
        if meta.is_file():
            try:
                old = json.loads(meta.read_text())
            except ValueError:
                raise UsageError(f"{meta}: not a flexmex sweep record (unreadable JSON); use another --out") from None
            if not isinstance(old, dict) or old.get("format") != FORMAT:
                raise UsageError(f"{meta}: not a flexmex sweep record; use another --out")
            if old.get("fingerprint") != self.record["fingerprint"]:
                a, b = old.get("campaign", {}), self.record["campaign"]
                diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
                raise UsageError(f"{self.dir}: holds the results of a different study ({', '.join(diff) or 'fingerprint'} "
                                 f"differ{'s' if len(diff) == 1 else ''} from {old.get('study_file', '?')}); "
                                 f"use another --out, or remove {self.dir} to start again")
        elif any(self.parts.glob(PART_GLOB)) if self.parts.is_dir() else False:
            raise UsageError(f"{self.dir}: holds part files but no sweep.json; use another --out")

    def open(self, study_text: str) -> None:
        claim_output_dir(self.dir)
        self.parts.mkdir(exist_ok=True)
        atomic_write_text(self.dir / "study.toml", study_text)
        atomic_write_text(self.dir / "sweep.json", json.dumps({"format": FORMAT, **self.record}, indent=2) + "\n")

    # ---- parts --------------------------------------------------------------------------------
    def part_files(self) -> list[Path]:
        return sorted(self.parts.glob(PART_GLOB)) if self.parts.is_dir() else []

    def done(self) -> set[int]:
        out: set[int] = set()
        for p in self.part_files():
            out.update(pq.read_table(p, columns=["sample"]).column("sample").to_pylist())
        return out

    def write_part(self, rows: list[dict]) -> Path:
        rows = sorted(rows, key=lambda r: r["sample"])
        names = self.schema.names
        table = pa.Table.from_pylist([{k: r.get(k) for k in names} for r in rows], schema=self.schema)
        path = self.parts / f"part-{rows[0]['sample']:012d}.parquet"
        return atomic_write(path, lambda fh: pq.write_table(table, fh))

    def read(self, total: int | None = None) -> pa.Table:
        """Every finished row (samples < total), sorted by sample, one row per sample."""
        tabs = [pq.read_table(p) for p in self.part_files()]
        if not tabs:
            return self.schema.empty_table()
        t = pa.concat_tables(tabs).sort_by("sample")
        s = t.column("sample").to_pylist()
        keep = [k for k in range(len(s)) if (k == 0 or s[k] != s[k - 1]) and (total is None or s[k] < total)]
        return t.take(pa.array(keep, pa.int64())) if len(keep) != len(s) else t

    def write_results(self, table: pa.Table) -> Path:
        return atomic_write(self.dir / "results.parquet", lambda fh: pq.write_table(table, fh))


def result_columns(table: pa.Table) -> list[str]:
    """The columns that are a sample's result (not its timing): what must be bit-identical
    whatever the workers."""
    return [c for c in table.column_names if c not in TIMING]


def to_bytes(table: pa.Table) -> bytes:
    buf = io.BytesIO()
    pq.write_table(table, buf)
    return buf.getvalue()


__all__ = ["Store", "build_schema", "fingerprint", "result_columns", "BASE_COLUMNS"]
