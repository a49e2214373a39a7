"""The ``flexmex`` command line.

    flexmex derive CONFIG [--modes N] [--allow-large]  derive and summarise the symbolic model
    flexmex check [--json FILE] [--report FILE]        the seed's equations and claims vs the derivation
    flexmex generate CONFIG... [--out DIR] [--update | --check] [--modes N] [--allow-large]
    flexmex simulate SPACECRAFT --law LAW [--t-final T] [--method rk4|dp54|cvodes] [--set name=value ...] [--out DIR]
                     [--input NAME=VALUE ...] [--inputs FILE.csv [--hold | --linear]]
    flexmex simulate SPACECRAFT --list                 every law, --set key (units, defaults) and input
                     [--max-steps N] [--max-samples N] [--allow-large]
    flexmex optimize SPACECRAFT --slew AXIS:DEG | --to q --time T | --time-max T [--minimize TERM:W,...] [...]
    flexmex reproduce [NAME ...] [--out DIR] [--list] [--workers N]
    flexmex run [--out DIR]                            the main job: derive, check, generate, fly Hubble, report
    flexmex linearize SPACECRAFT [--at state.json] [--out ss.npz|ss.mat|ss.json] [--reduced]
    flexmex modes SPACECRAFT [--at state.json] [--out DIR]   natural frequencies, shares, clamped-hub frequencies
    flexmex sweep STUDY.toml [--samples N] [--scheduler ADDRESS] [--out DIR] [--workers N] [--only INDEX]
                                                       a Monte Carlo campaign / gain sweep on Dask (runtime/sweep/)
    flexmex fmu CONFIG|NAME [--out FILE.fmu] [--kind me|cs|both]   an FMI 2.0 FMU of a generated model

Exit status: 0 on success (``check`` exits 0 whatever it finds), 1 when ``generate --check``
finds stale files, 2 on bad input (a bad spacecraft file, argument, law, parameter, scenario or
output directory; a file that cannot be written;
a generated model whose .c, .h or .casadi is not the file its manifest describes -- refused by
every command that loads it, and reported so by ``generate --check``), 3 when a simulation started and failed while
running (``simulate``: the control law failed, the model's equations failed, the state became
non-finite, the step budget ran out): the message names the law, the time and the cause (the
singularity, for a CMG cluster), and the samples up to that time with the state reached are
saved in the output directory (summary.json ``failure``, trajectory.npz ``t_fail``, ``x_fail``).
``optimize``: 4 when the solver (IPOPT) did not converge, 5 when the optimum was not confirmed by its
replay in the full model (outputs written, summary.json ``verified: false``).
130 when interrupted (Ctrl-C).  Every error is one line ``flexmex: error: ...`` on stderr.

Limits (checked before any work starts; the message names the flag that lifts each):
spacecraft files of at most 1 MiB; at most 16 devices (the runtime's control laws), 32
appendages, 20 modes per appendage and 100 in all (``--allow-large``, flexmex.derive.rules); a
simulation of at most 1,000,000 steps (``--max-steps``) and 200,000 samples (``--max-samples``).

Nothing of the user's is overwritten: ``generate`` replaces ``DIR/<name>/`` only if
it is flexmex output (its manifest.json, nothing else in it), ``simulate``, ``reproduce`` and
``run`` write only into directories that are new, empty or carry flexmex's ``.flexmex-output``
marker (runtime/fileio.py); otherwise exit 2, and nothing is touched.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


from flexmex.runtime.errors import SimulationFailed, UsageError  # noqa: E402  (one class, also under python -m flexmex.runtime.cli)


def _load(path: str, modes: int | None = None, allow_large: bool = False):
    from flexmex.derive.spec import load_spacecraft

    return load_spacecraft(path, modes_override=modes, allow_large=allow_large)


def cmd_derive(args) -> int:
    from flexmex.derive.model import derive

    for path in args.configs:
        t0 = time.perf_counter()
        sc = _load(path, args.modes, args.allow_large)
        model = derive(sc)
        dt = time.perf_counter() - t0
        kinds = ", ".join(f"{d.name}:{d.kind}" for d in sc.devices) or "none"
        modes = ", ".join(f"{a.name}:{a.modes}" + (f"+{a.modes_n}n" if a.modes_n else "")
                          for a in sc.appendages) or "none"
        print(f"{sc.name}: devices [{kinds}], appendages [{modes}]")
        print(f"  states {len(model.states)}, inputs {len(model.inputs)}, parameters {len(model.params)}, "
              f"velocities {len(model.velocities)}; derived in {dt:.2f} s")
    return 0


def cmd_check(args) -> int:
    from flexmex.derive.check import runner
    from flexmex.runtime.fileio import target_problem

    for opt, f in (("--json", args.json), ("--report", args.report)):      # before the (long) check
        if f and Path(f).is_dir():
            raise UsageError(f"{opt} {f}: is a directory")
        prob = f and target_problem(Path(f).absolute().parent, f"{opt} {f}: its directory")
        if prob:
            raise UsageError(prob)
    findings = runner.run(samples=args.samples, seed=args.seed)
    sys.stdout.write(runner.table(findings))
    if args.json:
        _write_atomic(Path(args.json), runner.to_json(findings))
    if args.report:
        _write_atomic(Path(args.report), runner.markdown(findings))
    return 0


def cmd_generate(args) -> int:
    import gc

    # the cyclic collector off from the imports on (as derive.emit.c.gc_paused is over each
    # render): its passes over sympy's import-time objects and caches find little to free
    was = gc.isenabled()
    gc.disable()
    try:
        return _generate(args)
    finally:
        if was:
            gc.enable()


def _generate(args) -> int:
    from flexmex.derive.emit import pipeline
    from flexmex.derive.outdirs import default_generated_dir

    if args.out is None:
        args.out = str(default_generated_dir())

    if args.check:
        stale, corrupt = pipeline.check(args.configs, args.out, modes=args.modes, allow_large=args.allow_large)
        for f in stale:
            print(f"stale: {f}")
        if corrupt:        # the loader's verification (flexmex.derive.integrity): it refuses these models
            for line in corrupt:
                print(f"flexmex: error: {line}", file=sys.stderr)
            return 2
        if stale:
            print("generated code is out of date: run 'flexmex generate --update'", file=sys.stderr)
            return 1
        print("generated code is up to date")
        return 0
    configs = args.configs or [str(p) for p in pipeline.default_configs()]
    written = pipeline.generate(configs, args.out, modes=args.modes, allow_large=args.allow_large)
    for p in written:
        print(f"wrote {p}")
    return 0


def cmd_simulate(args) -> int:
    from flexmex.runtime import runs

    if args.list:
        from flexmex.runtime import simhelp

        _print_long(simhelp.list_text(args.spacecraft))
        return 0
    if not args.law:
        from flexmex.runtime.sim import LAWS

        raise UsageError(f"simulate {args.spacecraft}: --law is required (one of {', '.join(LAWS)}; "
                         f"'flexmex simulate {args.spacecraft} --list' lists the laws and keys)")
    if args.interp and not args.inputs:
        raise UsageError(f"--{args.interp}: applies to an input table (--inputs FILE.csv)")
    overrides = _set_items(args.set)
    summary = runs.simulate(args.spacecraft, args.law, t_final=args.t_final, overrides=overrides,
                                 out=Path(args.out), progress=not args.quiet, method=args.method,
                                 inputs=args.input or None, inputs_file=args.inputs, interp=args.interp or "hold",
                                 max_steps=args.max_steps, max_samples=args.max_samples, allow_large=args.allow_large)
    print(summary)
    return 0


def _set_items(items) -> dict:
    """``--set NAME=VALUE`` items as a dict (numbers as floats; other words kept for the law to check)."""
    overrides = {}
    for item in items or []:
        if "=" not in item:
            raise UsageError(f"--set {item!r}: expected name=value")
        k, v = item.split("=", 1)
        try:
            overrides[k.strip()] = float(v)
        except ValueError:
            overrides[k.strip()] = v.strip()      # a mode name (inverse=sda, k2_mode=quat ...): the law validates it
    return overrides


def cmd_optimize(args) -> int:
    """An optimal reorientation (runtime/optimize): solved, replayed in the full model, compared."""
    from flexmex.runtime.optimize import OptimizeFailed, optimize

    try:
        rec = optimize(args.spacecraft, slew=args.slew, to=args.to, time=args.time, time_max=args.time_max,
                       minimize=args.minimize, intervals=args.intervals, degree=args.degree,
                       gimbal_rate_max=args.gimbal_rate_max, gimbal_torque_max=args.gimbal_torque_max,
                       wheel_speed_max=args.wheel_speed_max, wheel_torque_max=args.wheel_torque_max,
                       sigma_min=args.sigma_min, hessian=args.hessian, max_iter=args.max_iter, out=args.out,
                       seed_k0=args.seed_k0, replay_dt=args.replay_dt, compare=not args.no_compare,
                       free_modes=args.free_modes, overrides=_set_items(args.set), replay=args.replay,
                       servo_gain=args.servo_gain, final_rate=args.final_rate)
    except OptimizeFailed as e:
        print(f"flexmex: error: {_one_line(e)}", file=sys.stderr)
        return e.code
    if not args.quiet:
        rp = rec["replay"]
        print(f"{rec['spacecraft']}: {rec['maneuver']} in {rec['T_s']:.6g} s: IPOPT {rec['solver']['status']} "
              f"({rec['solver']['iterations']} iterations, {rec['solver']['wall_s']:.1f} s); verified by the "
              f"{rp.get('mode', 'open')} replay "
              f"(final error {rp['final_attitude_error_deg']:.3g} deg); wrote {rec['out']}")
        from flexmex.runtime.optimize.report import table

        print(table(rec["comparison"]), end="")
    for w in rec.get("warnings") or []:      # e.g. the gimbal-torque clip bound in the servo replay
        print(f"flexmex: warning: {w}", file=sys.stderr)
    return 0


def cmd_reproduce(args) -> int:
    from flexmex.runtime.reproduction import scenarios

    if args.list:
        for name, sc in scenarios.SCENARIOS.items():
            print(f"{name:24s} {sc.title}")
        return 0
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers {args.workers}: must be at least 1 (1: everything in this process)")
    scenarios.reproduce(args.names or None, out=Path(args.out), progress=not args.quiet, workers=args.workers)
    return 0


def cmd_run(args) -> int:
    """The main job: derive and check, generate, fly the default (Hubble) maneuver, write the report."""
    from flexmex.runtime import mainjob

    mainjob.run(Path(args.out))
    return 0


def cmd_linearize(args) -> int:
    """A, B, C, D at rest or at --at (runtime/linear)."""
    from flexmex.runtime.linear import cli as lcli

    return lcli.linearize(args)


def cmd_modes(args) -> int:
    """Modal analysis of the free-floating spacecraft (runtime/linear)."""
    from flexmex.runtime.linear import cli as lcli

    return lcli.modes(args)


def cmd_sweep(args) -> int:
    """A Monte Carlo campaign / gain sweep of a study file on Dask (runtime/sweep/)."""
    from flexmex.runtime.sweep import campaign

    if args.only is not None:
        res = campaign.run(args.study, samples=args.samples, only=args.only)
        row = res["only"]
        print(f"sample {row['sample']} (replicate {row['replicate']}, grid point {row['grid_point']}): "
              f"{row['status']}{': ' + row['message'] if row['message'] else ''}")
        for k, v in row.items():
            if k not in ("sample", "replicate", "grid_point", "status", "message", "wall_s") and v not in (None, ""):
                print(f"  {k:44s} {v!r}" if isinstance(v, float) else f"  {k:44s} {v}")
        print(f"replay with simulate: {res['replay']['simulate']}")
        return 0
    s = campaign.run(args.study, samples=args.samples, scheduler=args.scheduler, out=args.out,
                     workers=args.workers, quiet=args.quiet, batch=args.batch)
    c = s["status"]
    print(f"{s['spacecraft']} / {s['law']}: {s['rows']} samples ({s['ran']} run now): {c['ok']} ok, "
          f"{c['rejected']} rejected, {c['failed']} failed; wrote {s['out']}/results.parquet, summary.md, summary.json")
    return 0


def cmd_fmu(args) -> int:
    """An FMI 2.0 FMU (Model Exchange and/or Co-Simulation) of a generated model (runtime/fmu)."""
    from flexmex.runtime.fmu import build_fmu, summary

    print(summary(build_fmu(args.model, args.out, args.kind)))
    return 0


def _write_atomic(path: Path, text: str) -> None:
    from flexmex.runtime.fileio import atomic_write_text

    atomic_write_text(path, text)


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"{n} must be >= 1")
    return n


def _print_long(text: str) -> None:
    """Print a long listing; a reader that stops early (``| head``) is not an error."""
    try:
        sys.stdout.write(text if text.endswith("\n") else text + "\n")
        sys.stdout.flush()
    except BrokenPipeError:
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())   # no second error at exit


class _SimulateHelp(argparse.Action):
    """``flexmex simulate --help``: the usage, then every law and --set key (runtime/simhelp.py,
    rendered only when asked for)."""

    def __call__(self, parser, namespace, values, option_string=None):
        from flexmex.runtime import simhelp

        parser.epilog = simhelp.help_text()
        _print_long(parser.format_help())
        parser.exit()
ALLOW_LARGE_HELP = ("lift the size limits on appendages and modes (flexmex.derive.rules: 32 appendages, 20 modes each, "
                    "100 in all); derive and generate also beyond 16 devices, which simulate cannot fly")
DEFAULT_MAX_STEPS = 1_000_000             # = flexmex.runtime.sim.DEFAULT_MAX_STEPS (tests/test_hostile_inputs.py)
DEFAULT_MAX_SAMPLES = 200_000             # = flexmex.runtime.sim.DEFAULT_MAX_SAMPLES


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="flexmex", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)

    p = sub.add_parser("derive", help="derive the symbolic model and print a summary")
    p.add_argument("configs", nargs="+")
    p.add_argument("--modes", type=_positive_int, default=None,
                   help="assumed modes per appendage (overrides the file)")
    p.add_argument("--allow-large", action="store_true", help=ALLOW_LARGE_HELP)
    p.set_defaults(func=cmd_derive)

    p = sub.add_parser("check", help="check the seed's printed equations and claims")
    p.add_argument("--json", metavar="FILE")
    p.add_argument("--report", metavar="FILE")
    p.add_argument("--samples", type=_positive_int, default=20)
    p.add_argument("--seed", type=int, default=1997)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("generate", help="emit C, CasADi, manifest and equations into generated/<name>/")
    p.add_argument("configs", nargs="*")
    p.add_argument("--out", default=None, help="output folder (default: the checkout's generated/; "
                   "./generated for an installed flexmex)")
    p.add_argument("--modes", type=_positive_int, default=None)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--update", action="store_true", help="rewrite the committed outputs (the default action)")
    g.add_argument("--check", action="store_true", help="regenerate into a temporary folder and diff")
    p.add_argument("--allow-large", action="store_true", help=ALLOW_LARGE_HELP)
    p.set_defaults(func=cmd_generate)

    p = sub.add_parser("simulate", help="fly one maneuver", add_help=False,
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="Fly one maneuver of a generated spacecraft model (a name under generated/ or a\n"
                                   "directory) and write out/<spacecraft>_<law>/ (trajectory, summary.json, plots).")
    p.add_argument("-h", "--help", action=_SimulateHelp, nargs=0, help="show this help, every law and --set key, and exit")
    p.add_argument("spacecraft")
    p.add_argument("--law", default=None, help="the control law (see below); required unless --list")
    p.add_argument("--list", action="store_true",
                   help="list every law, --set key (with units and defaults) and input of SPACECRAFT, and exit")
    p.add_argument("--t-final", type=float, default=None, help="end time in s (default 200)")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="a law parameter, initial condition, run key or model parameter (below; repeatable)")
    p.add_argument("--method", default="rk4", choices=("rk4", "dp54", "cvodes"),
                   help="integrator: rk4 (fixed step, --set dt=...), dp54 (adaptive, --set rtol=... atol=...), "
                        "cvodes (CasADi/SUNDIALS, the law sampled every dt and held)")
    p.add_argument("--input", action="append", metavar="NAME=VALUE",
                   help="a constant open-loop input (an input of the manifest, e.g. g_w_1=0.01), added to the law's")
    p.add_argument("--inputs", metavar="FILE.csv", help="a table of inputs: a column 't' (s) and input names")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--hold", dest="interp", action="store_const", const="hold",
                   help="the table's values are held between its rows (the default)")
    g.add_argument("--linear", dest="interp", action="store_const", const="linear",
                   help="the table's values are interpolated linearly between its rows")
    p.add_argument("--out", default="reports/simulate")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--max-steps", type=_positive_int, default=DEFAULT_MAX_STEPS, metavar="N",
                   help=f"the integration-step budget (default {DEFAULT_MAX_STEPS}): rk4 and cvodes refuse a run "
                        f"of more than N steps of dt before starting, dp54 and cvodes stop after N steps")
    p.add_argument("--max-samples", type=_positive_int, default=DEFAULT_MAX_SAMPLES, metavar="N",
                   help=f"the most samples a run stores (default {DEFAULT_MAX_SAMPLES})")
    p.add_argument("--allow-large", action="store_true", help=ALLOW_LARGE_HELP)
    p.set_defaults(func=cmd_simulate, interp=None)

    p = sub.add_parser("optimize", help="an optimal reorientation, verified by replay in the full model",
                       description="Solve an optimal rest-to-rest (or, with --final-rate, rest-to-spin) reorientation "
                                   "(CasADi Opti + IPOPT, direct "
                                   "collocation on the generated model), replay it in the full model (C runtime) and "
                                   "compare it with the seed's laws. Exit 0 verified, 2 bad input, 4 solver failed, "
                                   "5 not verified by the replay.")
    p.add_argument("spacecraft")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--slew", metavar="AXIS:DEG", help="rotation from q = (1,0,0,0) about a body axis (x, y, z, -z, or ax,ay,az)")
    g.add_argument("--to", metavar="q0,q1,q2,q3", help="the final attitude quaternion (scalar first)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--time", type=float, metavar="T", help="the maneuver time, s (fixed)")
    g.add_argument("--time-max", type=float, metavar="T", help="free final time up to T s (with --minimize time)")
    p.add_argument("--minimize", default=None, metavar="TERM:W,...",
                   help="objective: strain, residual, effort, time with weights (default effort, with the modes at rest at T)")
    p.add_argument("--final-rate", default=None, metavar="WX,WY,WZ",
                   help="rest to spin: end at the target attitude with body angular velocity omega(T) = "
                        "(wx, wy, wz) rad/s, body frame (default 0,0,0: rest to rest; fixed --time only; the "
                        "seed's laws are not flown for a spin target; a leading minus needs '=': --final-rate=-0.01,0,0)")
    p.add_argument("--free-modes", action="store_true",
                   help="do not require the appendage modes at rest at T (nu = mu = 0); minimize 'residual' instead")
    p.add_argument("--intervals", type=int, default=150, help="collocation intervals (default 150)")
    p.add_argument("--degree", type=int, default=3, help="collocation degree (Legendre points, default 3)")
    p.add_argument("--gimbal-rate-max", type=float, default=None, metavar="RAD_S")
    p.add_argument("--gimbal-torque-max", type=float, default=None, metavar="NM")
    p.add_argument("--wheel-speed-max", type=float, default=None, metavar="RAD_S")
    p.add_argument("--wheel-torque-max", type=float, default=None, metavar="NM")
    p.add_argument("--sigma-min", type=float, default=None, help="lower bound on sigma33 (seed eq. 280), CMGs")
    p.add_argument("--hessian", default="exact", choices=("limited-memory", "exact"))
    p.add_argument("--max-iter", type=_positive_int, default=500)
    p.add_argument("--seed-k0", type=float, default=None, help="Lyapunov gain k0 of the warm start and comparison")
    p.add_argument("--replay-dt", type=float, default=0.01, help="the replay's RK4 step bound, s (default 0.01)")
    p.add_argument("--replay", choices=("open", "servo"), default=None,
                   help="verify through the gimbal-rate servo of seed eq. 244 (servo: default for gimballed "
                        "clusters) or with the motor torques open loop (open: default for wheels)")
    p.add_argument("--servo-gain", type=float, default=None, metavar="K_DELTA",
                   help="the servo replay's gimbal-rate gain K_delta, 1/s (default 10, eq. 244)")
    p.add_argument("--no-compare", action="store_true", help="do not fly the seed's laws for the comparison")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="a model parameter, or the rest state it starts from: delta0_I (gimbal angle, rad), "
                        "omega_swr0_I (rotor rate, rad/s); as for simulate")
    p.add_argument("--out", default="reports/optimize")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_optimize)

    p = sub.add_parser("reproduce", help="reproduce the seed's examples")
    p.add_argument("names", nargs="*")
    p.add_argument("--out", default="reports/reproduce")
    p.add_argument("--list", action="store_true")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="processes drawing the figures, runs flown at once (default: one per CPU; 1: all here)")
    p.set_defaults(func=cmd_reproduce)

    p = sub.add_parser("linearize", help="A, B, C, D of a generated model at an equilibrium (manifest names)")
    p.add_argument("spacecraft", help="a name under generated/, a generated directory or a current spacecraft file")
    p.add_argument("--at", metavar="state.json", help="a JSON object of state names and values "
                   "(default: at rest, gimbals at their initial angles, rotors at their rates)")
    p.add_argument("--out", metavar="FILE", help="write the model: .npz (numpy), .mat (MATLAB) or .json")
    p.add_argument("--reduced", action="store_true",
                   help="the minimal model without the conserved momenta h, p (and one quaternion component), "
                        "with only the inputs that conserve them")
    p.set_defaults(func=cmd_linearize)

    p = sub.add_parser("modes", help="natural frequencies of the free-floating spacecraft, shares per appendage, "
                                     "clamped-hub frequencies")
    p.add_argument("spacecraft", help="a name under generated/, a generated directory or a current spacecraft file")
    p.add_argument("--at", metavar="state.json", help="the state to linearize at (as for linearize)")
    p.add_argument("--out", metavar="DIR", help="write modes.json, modes.md and mode_shapes.png into DIR")
    p.set_defaults(func=cmd_modes)

    p = sub.add_parser("sweep", help="a Monte Carlo campaign / gain sweep of a study file on Dask")
    p.add_argument("study", metavar="STUDY.toml")
    p.add_argument("--samples", type=_positive_int, default=None, help="samples per grid point (overrides the file)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="an existing Dask scheduler (tcp://host:8786); default: an embedded local cluster")
    p.add_argument("--workers", type=_positive_int, default=None,
                   help="worker processes of the embedded cluster (default: one per core)")
    p.add_argument("--batch", type=_positive_int, default=None, help="samples per Dask task (default: chosen)")
    p.add_argument("--out", default=None, help="results directory (default reports/sweep/<study name>); "
                                               "re-running into it resumes")
    p.add_argument("--only", type=int, default=None, metavar="INDEX",
                   help="run sample INDEX alone in this process and print it (nothing is written)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("run", help="the main job")
    p.add_argument("--out", default="reports")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("fmu", help="build an FMI 2.0 FMU (Model Exchange and Co-Simulation) of a generated model")
    p.add_argument("model", metavar="CONFIG|NAME", help="a spacecraft file or the name of a generated model")
    p.add_argument("--out", default=None, metavar="FILE.fmu", help="the FMU to write (default ./NAME.fmu)")
    p.add_argument("--kind", default="both", choices=("me", "cs", "both"),
                   help="Model Exchange, Co-Simulation or both in one FMU (default both)")
    p.set_defaults(func=cmd_fmu)
    return ap


def main(argv: list[str] | None = None) -> int:
    from flexmex.derive.spec import SpecError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (SpecError, UsageError) as e:
        print(f"flexmex: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except RuntimeError as e:
        # the generator's GenerateError: only the commands that import the generator (and sympy,
        # ~1 s of start-up that simulate and the others need not pay) can raise it
        pl = sys.modules.get("flexmex.derive.emit.pipeline")
        if pl is None or not isinstance(e, pl.GenerateError):
            raise
        print(f"flexmex: error: {_one_line(e)}", file=sys.stderr)
        return 2
    except SimulationFailed as e:
        print(f"flexmex: error: {_one_line(e)}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("flexmex: interrupted", file=sys.stderr)
        return 130
    except OSError as e:                 # a file that cannot be read or written (read-only, full, vanished)
        where = f"{e.filename}: " if e.filename else ""
        print(f"flexmex: error: {where}{_one_line(e.strerror or e)}", file=sys.stderr)
        return 2


def _one_line(e: BaseException) -> str:
    return " ".join(str(e).split())


# the commands after which the process ends without tearing the interpreter down (see run)
FAST_EXIT = frozenset({"generate"})


def run() -> None:
    """The ``flexmex`` program (the console script, ``python -m flexmex`` and ``python -m
    flexmex.runtime.cli``): :func:`main` on ``sys.argv``, then exit with its status.

    After ``generate`` the process ends with ``os._exit`` once the atexit handlers have run and
    stdout and stderr are flushed: the interpreter's teardown would free the derivation's sympy
    objects and caches one by one, ~0.35 s CPU of hubble's ~4 s generate (README, Generation,
    Session 10), with nothing left to do for them.  mypy ends the same way by default (its
    ``--fast-exit``).  Every output file is written, fsynced and renamed before main returns.
    ``FLEXMEX_FULL_EXIT=1`` keeps the full teardown (e.g. for a leak checker), as a profiler or
    tracer does (``python -m cProfile -o F -m flexmex ...`` writes F after run returns).  :func:`main`
    called in a process of one's own (tests, embedding) never exits."""
    argv = sys.argv[1:]
    rc = main(argv)
    # under a profiler or a tracer (python -m cProfile -o F, coverage) the full exit: they write
    # their results after main returns
    traced = sys.getprofile() is not None or sys.gettrace() is not None
    if argv[:1] and argv[0] in FAST_EXIT and os.environ.get("FLEXMEX_FULL_EXIT") != "1" and not traced:
        import atexit

        run_exitfuncs = getattr(atexit, "_run_exitfuncs", None)
        if run_exitfuncs is not None:
            run_exitfuncs()                  # logging.shutdown, weakref.finalize (tempfile), ...
            try:
                for stream in (sys.stdout, sys.stderr):
                    if stream is not None:   # None: started with the stream closed (>&-), pythonw
                        stream.flush()
            except (OSError, ValueError):    # a broken pipe, a closed file: exit 120 as Python's
                rc = rc or 120               # own exit does (which also prints that it ignored it)
            os._exit(rc)
    sys.exit(rc)


if __name__ == "__main__":
    run()
