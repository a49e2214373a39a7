"""``flexmex linearize`` and ``flexmex modes`` (runtime/cli.py parses, this runs).

Every argument is checked before any work: the spacecraft (flexmex.runtime.model.find), the --at file
(flexmex.runtime.linear.equilibrium), the --out file's suffix and directory; a bad one is a UsageError
(one line, exit 2) and nothing is written.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ..errors import UsageError
from . import access, equilibrium, linearization, modal, writers

EQ_TOL = 1e-9


def _state(gm, at):
    x0 = equilibrium.state_from_file(gm, at) if at else equilibrium.default_state(gm)
    return x0


def _warn_equilibrium(gm, x0) -> None:
    r = np.abs(equilibrium.residual(gm, x0))
    scale = max(1.0, float(np.abs(x0).max()))
    if r.max() > EQ_TOL * scale:
        k = int(np.argmax(r))
        print(f"flexmex: warning: {gm.name}: the state is not an equilibrium (|d {gm.states[k]}/dt| = "
              f"{r[k]:.3g}); the model is the linearization at this point", file=sys.stderr)


def linearize(args) -> int:
    out = writers.check_out(args.out) if args.out else None
    gm = access.open_model(args.spacecraft)
    x0 = _state(gm, args.at)
    _warn_equilibrium(gm, x0)
    ss = linearization.linearize(gm, x0)
    if args.reduced:
        ss = linearization.reduce(gm, ss)
    lam = np.linalg.eigvals(ss.A)
    _, osc, _, _ = modal.classify(lam, ss.A)
    f = sorted(float(v) / (2 * np.pi) for v in lam.imag[osc])
    kind = "reduced" if ss.reduced else "full"
    print(f"{gm.name}: {kind} linear model, {len(ss.states)} states, {len(ss.inputs)} inputs, "
          f"{len(ss.outputs)} outputs")
    if ss.reduced:
        print(f"  eliminated states: {', '.join(ss.notes['eliminated_states'])}; "
              f"dropped inputs: {', '.join(ss.notes['dropped_inputs']) or 'none'}")
    print(f"  oscillation frequencies (Hz): {', '.join(f'{v:.6g}' for v in f) or 'none'}")
    if out is not None:
        writers.write_state_space(out, ss)
        print(f"wrote {out}")
    return 0


def modes(args) -> int:
    from ..fileio import claim_output_dir, output_dir_problem

    out = Path(args.out) if args.out else None
    if out is not None:
        prob = output_dir_problem(out, "--out")
        if prob:
            raise UsageError(prob)
    gm = access.open_model(args.spacecraft)
    x0 = _state(gm, args.at)
    _warn_equilibrium(gm, x0)
    res = modal.analyse(gm, x0)
    table = writers.modes_table(res)
    sys.stdout.write(table)
    if out is not None:
        claim_output_dir(out)
        from ..fileio import atomic_write_text

        atomic_write_text(out / "modes.json", writers.modes_json(res))
        atomic_write_text(out / "modes.md", table)
        png = writers.plot_mode_shapes(out / "mode_shapes.png", gm, res)
        print(f"wrote {out / 'modes.json'}, {out / 'modes.md'}" + (f", {png}" if png else ""))
    return 0
