"""Are the files of a generated model directory the files its manifest describes?

``manifest.json`` records, at generation, the size and SHA-256 of every other file written
alongside it (``files``: name -> ``{"bytes", "sha256"}``; the manifest cannot record its own
hash).  :func:`problems` compares the model's code -- ``<name>.c``, ``<name>.h`` and
``<name>.casadi``, the files a simulation runs on -- with that record.  It is the one
verification both places use: the runtime's loader (:func:`flexmex.runtime.model.load`, which refuses
to compile or fly a model whose code differs from its manifest) and ``flexmex generate
--check`` (:func:`flexmex.derive.emit.pipeline.check_up_to_date`).

This module is a leaf: it imports the standard library only (no numpy, no sympy, no other
``derive`` module), so the runtime may import it without pulling in the symbolic side.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

__all__ = ["MANIFEST", "CODE_SUFFIXES", "file_record", "code_files", "problems"]

MANIFEST = "manifest.json"
#: the files of a model the runtime reads (compiled C, its header, the CasADi functions)
CODE_SUFFIXES = (".c", ".h", ".casadi")


def file_record(data: bytes) -> dict:
    """What the manifest records of one generated file."""
    return {"bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}


def code_files(name: str) -> list[str]:
    return [f"{name}{s}" for s in CODE_SUFFIXES]


def problems(gen_dir, manifest: dict | None = None) -> list[str]:
    """One line per file of ``gen_dir`` that is not what its manifest describes (empty when
    every code file matches).  ``manifest``: the parsed ``manifest.json`` of ``gen_dir``
    (read here when None).  Each line names the file and the rule, e.g.
    ``generated/x/x.c: its SHA-256 does not match the manifest (...)``."""
    d = Path(gen_dir)
    man_path = d / MANIFEST
    if manifest is None:
        try:
            manifest = json.loads(man_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            return [f"{man_path}: cannot read the manifest: {e}"]
    if not isinstance(manifest, dict):
        return [f"{man_path}: not a flexmex manifest (a JSON object is expected)"]
    sc = manifest.get("spacecraft")
    name = sc.get("name") if isinstance(sc, dict) else None
    if not isinstance(name, str) or not name:
        return [f"{man_path}: no spacecraft name in the manifest"]
    files = manifest.get("files")
    if not isinstance(files, dict):
        return [f"{man_path}: records no file hashes (written by an older flexmex): run 'flexmex generate'"]
    out = []
    for fname in code_files(name):
        path = d / fname
        rec = files.get(fname)
        if not isinstance(rec, dict) or not isinstance(rec.get("sha256"), str):
            out.append(f"{path}: the manifest records no SHA-256 for it: run 'flexmex generate'")
            continue
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            out.append(f"{path}: missing (the manifest describes it): run 'flexmex generate'")
            continue
        except OSError as e:
            out.append(f"{path}: cannot read it: {e.strerror or e}")
            continue
        got = file_record(data)
        if got["sha256"] != rec["sha256"]:
            size = rec.get("bytes")
            what = (f"{got['bytes']} bytes, the manifest says {size}" if size != got["bytes"]
                    else f"{got['bytes']} bytes as recorded, other content")
            out.append(f"{path}: its SHA-256 does not match the manifest ({what}): the file was edited or "
                       f"truncated; regenerate it with 'flexmex generate'")
    return out
