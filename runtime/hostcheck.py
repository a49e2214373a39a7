"""The host build's check (runtime/model.py ``checked_library``), run as a program:

    python -m flexmex.runtime.hostcheck GEN_DIR HOST_LIB PORTABLE_LIB

prints ``{"why": ""}`` when the host build HOST_LIB of the model in GEN_DIR computes the portable
build PORTABLE_LIB's bits on :func:`probe`, else ``{"why": "<the first difference>"}``.  A child
of its own: a host build that crashes takes only this process down (the caller rejects it), and
the check loads no second copy of the model into the caller's process.

What the probe covers: the generated model's functions that the runtime binds, the driver and the
integrators (RK4, DP5(4)), and where there are devices every law of runtime/csrc/laws.c for 20 steps:
Lyapunov (seed eqs. 232-235; on gimballed devices with the CMG steering of eq. 243, its default
SDA inverse, eq. 262, and the SR inverse, eq. 249), direct (eq. 332 / 338), SPM (eqs. 333-335) and,
on gimballed devices, the torque law (Sec. 5.4.1).  Not every option of every law: the exact and
pseudoinverse steering, the eq. 311 correction and the eq. 315/325 weighting are not run (the
suite's tests/test_native_isa.py compares a Lyapunov run of smallsat_mw on the developers' host).
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

from . import sim
from .errors import UsageError
from .model import PROBE_VERSION, LoadedModel

SEED = 20261218


def probe(m: LoadedModel) -> list[tuple[str, bytes | str]]:
    """What a library computes, as bytes, for the host build's check: the parameter defaults,
    the model functions (rhs, phi, velocities, energy, power, outputs) at 4 states drawn from a
    fixed seed (unit quaternion), and short runs through the driver and integrators (RK4 and
    DP5(4) open loop, RK4 under each law where the cluster has devices): each of the library's C
    files takes part (not every option of every law: see the module docstring).  An error is
    recorded as its message (both builds must fail alike)."""
    out: list[tuple[str, bytes | str]] = [("default_params", m.default_params.tobytes())]
    rng = np.random.default_rng(SEED)
    qi = m.states.index("q_0") if "q_0" in m.states else None

    def rec(label, f):
        try:
            v = f()
            out.append((label, np.ascontiguousarray(v, dtype=np.float64).tobytes()))
        except Exception as e:       # noqa: BLE001 -- recorded: both builds must fail alike
            out.append((label, f"{type(e).__name__}: {e}"))

    for k in range(4):
        x = rng.normal(size=m.nx) * 0.5
        if qi is not None:
            q = rng.normal(size=4)
            x[qi:qi + 4] = q / np.linalg.norm(q)
        u = rng.normal(size=m.nu)
        rec(f"rhs at state {k}", lambda: m.rhs(x, u))
        rec(f"phi at state {k}", lambda: m.phi(x))
        rec(f"velocities at state {k}", lambda: m.velocities(x))
        rec(f"energy at state {k}", lambda: m.energy(x))
        rec(f"power at state {k}", lambda: [m.power(x, u)])
        rec(f"outputs at state {k}", lambda: m.outputs(x))

    def run(law, lp, **kw):
        x0 = m.initial_state(q=[math.cos(0.15), 0.0, math.sin(0.15) * 0.6, math.sin(0.15) * 0.8],
                             omega=[0.01, -0.02, 0.005])
        r = sim.simulate(m, law, lp, x0, 0.2, t_out=0.05, **kw)
        return np.concatenate([np.ravel(getattr(r, f)) for f in ("t", "x", "u", "y", "TV")])

    rec("RK4 run, no law", lambda: run("none", None, dt=0.01))
    rec("DP5(4) run, no law", lambda: run("none", None, method="dp54", rtol=1e-8, atol=1e-10))
    if m.devices:
        rec("RK4 run, Lyapunov law", lambda: run("lyapunov", dict(k0=5.0), dt=0.01))
        rec("RK4 run, direct law", lambda: run("direct", dict(t_man=0.2), dt=0.01))
        rec("RK4 run, SPM law", lambda: run("spm", dict(t_man=0.2), dt=0.01))
        if all(d.gimballed for d in m.devices):      # the CMG steering's other inverse, and the torque law
            rec("RK4 run, Lyapunov law, SR inverse", lambda: run("lyapunov", dict(k0=5.0, inverse="sr"), dt=0.01))
            rec("RK4 run, torque law", lambda: run("torque", dict(l_r=[0.01, -0.02, 0.005]), dt=0.01))
    return out


def disagreement(gen_dir: Path, host: Path, reference: Path) -> str:
    """'' when the host build ``host`` computes the portable build ``reference``'s bits on
    :func:`probe`; else the first difference, named."""
    a = LoadedModel(gen_dir, _library=(host, "host build under check"))
    b = LoadedModel(gen_dir, _library=(reference, "portable reference"))
    pa, pb = probe(a), probe(b)
    for (label, va), (_, vb) in zip(pa, pb):
        if va == vb:
            continue
        if isinstance(va, bytes) and isinstance(vb, bytes) and len(va) == len(vb):
            xa, xb = np.frombuffer(va), np.frombuffer(vb)
            i = int(np.flatnonzero(xa.view(np.uint64) != xb.view(np.uint64))[0])
            what = f"entry {i}"
            if label == "default_params" and i < len(a.param_names):
                what = f"{a.param_names[i]}"
            return (f"{label}: {what} is {float(xa[i])!r} in the host build, {float(xb[i])!r} in the "
                    f"portable build")
        return f"{label}: {va if isinstance(va, str) else 'values'} in the host build, " \
               f"{vb if isinstance(vb, str) else 'values'} in the portable build"
    return ""


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 3:
        print("usage: python -m flexmex.runtime.hostcheck GEN_DIR HOST_LIB PORTABLE_LIB", file=sys.stderr)
        return 2
    gen_dir, host, ref = (Path(a) for a in args)
    for what, p in (("HOST_LIB", host), ("PORTABLE_LIB", ref)):
        if not p.is_file():
            print(f"hostcheck: error: {what} {p}: no such library", file=sys.stderr)
            return 2
    try:
        why = disagreement(gen_dir, host, ref)
    except (UsageError, OSError, AttributeError, RuntimeError, KeyError, ValueError, TypeError) as e:
        # a model directory that is not one, a file that is no library or not this model's
        # (a missing symbol, other dimensions), a manifest of another shape
        print(f"hostcheck: error: {type(e).__name__}: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    print(json.dumps({"why": why, "probe": PROBE_VERSION}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
