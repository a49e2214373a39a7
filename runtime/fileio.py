"""Atomic file output: write to a temporary file beside the target, then rename.

A failed or interrupted write leaves the previous file (or none) in place, never half a file.
The file gets the usual permissions (0666 less the umask), not mkstemp's 0600.
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(path: Path, write: Callable) -> Path:
    """Call ``write(binary_file)`` on a temporary file and rename it to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as fh:
            write(fh)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    return atomic_write(path, lambda fh: fh.write(text.encode("utf-8")))


# Which directories flexmex may write into: derive/outdirs.py (one rule for generate and the runtime)
from flexmex.derive.outdirs import (MANIFEST, MANIFEST_FORMAT, OUTPUT_MARKER, OUTPUT_MARKER_TEXT,  # noqa: E402,F401
                            enclosing_model_dir, is_model_dir, model_dir_problem, output_dir_problem,
                            read_manifest, target_problem)


def claim_output_dir(d) -> Path:
    """Create ``d`` (and its parents) and mark it as flexmex output (call after
    :func:`output_dir_problem` said it is fine)."""
    d = Path(d)
    d.mkdir(parents=True, exist_ok=True)
    if not (d / OUTPUT_MARKER).is_file():
        atomic_write_text(d / OUTPUT_MARKER, OUTPUT_MARKER_TEXT)
    return d


def output_file(path, suffixes: tuple[str, ...], rule: str) -> Path:
    """The ``--out FILE`` of a command that writes one file (``flexmex fmu``, ``linearize``),
    refused before any work if it cannot be one: its suffix must be one of ``suffixes`` (else
    ``rule``, the sentence that says so), it may not be a directory, and its directory must be
    one flexmex may write into (:func:`target_problem`).  Raises UsageError (one line, exit 2)."""
    from .errors import UsageError

    p = Path(path)
    if p.suffix.lower() not in suffixes:
        raise UsageError(f"--out {path}: {rule}")
    if p.is_dir():
        raise UsageError(f"--out {path}: is a directory")
    prob = target_problem(p.absolute().parent, f"--out {path}: its directory")
    if prob:
        raise UsageError(prob)
    return p
