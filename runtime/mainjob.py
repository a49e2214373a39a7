"""The main job (``flexmex run``, the README's main command; works from a fresh clone).

1. derive and check: :func:`flexmex.derive.check.runner.run` -> ``out/check.md``, ``out/check.json``

2. ``generated/`` up to date: :func:`flexmex.derive.emit.pipeline.check_up_to_date` for the shipped
   spacecraft files.  The repository is never
   modified: when ``generated/`` is stale or missing, the current derivation is generated into
   ``out/generated/`` and the simulation flies that (with a note saying so);
3. fly the Hubble scenario (``fig19_20_hubble_lyapunov_spw``) into ``out/``;
4. write ``out/REPORT.md``.
"""
from __future__ import annotations

import os
import time
from pathlib import Path

from .runs import write_text

REPO = Path(__file__).resolve().parent.parent
MAIN_SCENARIO = "fig19_20_hubble_lyapunov_spw"


def _log(msg: str) -> None:
    print(msg, flush=True)


def step_check(out: Path, notes: list[str]) -> None:
    from flexmex.derive.check import runner

    t0 = time.perf_counter()
    findings = runner.run()
    write_text(out / "check.json", runner.to_json(findings))
    write_text(out / "check.md", runner.markdown(findings))
    counts = {}
    for f in findings:
        counts[f.status] = counts.get(f.status, 0) + 1
    notes.append(f"check: {len(findings)} findings ({', '.join(f'{v} {k}' for k, v in sorted(counts.items()))}) "
                 f"in {time.perf_counter() - t0:.0f} s — check.md, check.json")
    _log(notes[-1])


def step_generated(notes: list[str], out: Path | None = None) -> Path | None:
    """Verify generated/; returns the generated root the simulation should use (None: the
    repository's generated/)."""
    from flexmex.derive.emit import pipeline

    t0 = time.perf_counter()
    configs = [str(p) for p in pipeline.default_configs()]
    gen = REPO / "generated"
    stale = pipeline.check_up_to_date(configs, gen)
    if not stale:
        notes.append(f"generated/ is up to date ({len(configs)} spacecraft; verified in "
                     f"{time.perf_counter() - t0:.0f} s)")
        _log(notes[-1])
        return None
    shown = ", ".join(str(p.relative_to(REPO)) if p.is_relative_to(REPO) else str(p) for p in stale[:3])
    msg = (f"generated/ is NOT up to date: {len(stale)} file(s) differ from a fresh generation ({shown}"
           f"{', ...' if len(stale) > 3 else ''}); run 'flexmex generate --update'")
    if out is None:
        notes.append(msg)
        _log(notes[-1])
        return None
    dest = Path(out) / "generated"
    written = pipeline.generate(configs, dest)
    notes.append(msg + f". This run flies a fresh generation written to {dest} ({len(written)} files, "
                 f"{time.perf_counter() - t0:.0f} s); the repository was not modified")
    _log(notes[-1])
    return dest


def run(out: Path) -> Path:
    """Run the main job into ``out``; returns the path of REPORT.md."""
    from .reproduction import report, scenarios

    from flexmex.derive.emit import pipeline

    from .errors import UsageError
    from .fileio import claim_output_dir

    out = Path(out)
    # nothing of the user's is overwritten: out, out/<scenario> and out/generated/<name> must be
    # flexmex output (or new), checked before the check runs (flexmex.runtime.fileio)
    scenarios.check_output_dirs(out, [MAIN_SCENARIO])
    try:
        pipeline.preflight(pipeline.spacecraft_names(pipeline.default_configs()), out / "generated")
    except pipeline.GenerateError as e:
        raise UsageError(str(e)) from None
    claim_output_dir(out)
    notes: list[str] = []
    t0 = time.perf_counter()
    _log("flexmex run: derive and check ...")
    step_check(out, notes)
    _log("flexmex run: generated/ up to date? ...")
    gen_root = step_generated(notes, out)
    _log(f"flexmex run: flying {MAIN_SCENARIO} ...")
    t1 = time.perf_counter()
    old = os.environ.get("FLEXMEX_GENERATED")
    if gen_root is not None:
        os.environ["FLEXMEX_GENERATED"] = str(gen_root)
    try:
        summ = scenarios.reproduce([MAIN_SCENARIO], out=out, progress=True)[MAIN_SCENARIO]
    finally:
        if gen_root is not None:
            if old is None:
                os.environ.pop("FLEXMEX_GENERATED", None)
            else:
                os.environ["FLEXMEX_GENERATED"] = old
    def _err(r):
        e = r["metrics"].get("final_attitude_error_deg")
        return "—" if e is None else f"{e:.3g} deg"

    notes.append(f"{MAIN_SCENARIO}: {len(summ['runs'])} runs in {time.perf_counter() - t1:.1f} s; "
                 + "; ".join(f"{lab}: final attitude error {_err(r)}" for lab, r in summ["runs"].items()))
    notes.append(f"main job wall time {time.perf_counter() - t0:.0f} s")
    path = report.write(out, notes, names=list(scenarios.SCENARIOS))
    _log(f"wrote {path}")
    return path
