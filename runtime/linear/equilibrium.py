"""The state a model is linearized at.

Default (:func:`default_state`): at rest -- omega = v = 0, every gimbal and modal rate zero,
the modal amplitudes zero, the attitude q = (1, 0, 0, 0) -- with the gimbals at the
spacecraft file's initial angles (manifest ``initial.devices[].delta0``) and the free-spin
rotors at its rates (``omega_swr``; a CMG's rotor rate is a parameter).  The momenta are
pbar = Phi vbar + p0 (seed eq. 209): the linear momentum p is zero and the angular momentum
h is the rotors' own.  With omega = 0 and nothing moving, xdot = 0 (h^x omega = 0, no
gyroscopic torque on a gimbal): an equilibrium.

``--at state.json`` (:func:`state_from_file`): a JSON object of manifest state names and
numbers, e.g. ``{"delta_1": 0.5, "h_x": 0.1}``; the states it does not name keep their
default value; q is normalised.  A file that names no momentum state
(h_*, p_*, h_ga_*, h_swa_*, h_nu_*) gets the momenta of rest in the configuration it gives
(pbar = Phi vbar + p0 there, the rotors at their rates), so ``{"delta_1": 0.5}`` is again an
equilibrium.  The resulting x need not be an equilibrium: :func:`residual` says how far
xdot(x, 0) is from zero, and the callers report it.
"""
from __future__ import annotations

import difflib
import json
import math
from pathlib import Path

import numpy as np

from ..errors import UsageError
from .access import Generated

MAX_STATE_FILE = 1 << 20


def default_state(gm: Generated, p=None, config=None) -> np.ndarray:
    """At rest (module docstring); with ``config`` (a state vector) at rest in its configuration
    (its gimbal angles, modal amplitudes and attitude) instead of the file's."""
    p = gm.default_params() if p is None else p
    states, vels = gm.states, gm.velocities
    sidx, vidx = {n: i for i, n in enumerate(states)}, {n: i for i, n in enumerate(vels)}
    x = np.zeros(len(states))
    x[sidx["q_0"]] = 1.0
    vbar = np.zeros(len(vels))
    for d in gm.manifest.get("initial", {}).get("devices", []):
        j = int(d["index"])
        if f"delta_{j}" in sidx and config is None:
            x[sidx[f"delta_{j}"]] = float(d["delta0"])
        if f"omega_swr_{j}" in vidx:                     # a free-spin rotor: its rate is a velocity
            vbar[vidx[f"omega_swr_{j}"]] = float(d["omega_swr"])
    if config is not None:
        x = np.array(config, dtype=float)
    Phi = np.asarray(gm.functions["phi"](x, p))
    p0 = np.asarray(gm.functions["p0"](x, p)).ravel()
    x[gm.momentum_state_idx()] = Phi @ vbar + p0
    return x


def state_from_file(gm: Generated, path, p=None) -> np.ndarray:
    """The default state with the entries a JSON file names replaced (module docstring)."""
    path = Path(path)
    where = f"--at {path}"
    if not path.is_file():
        raise UsageError(f"{where}: no such file" if not path.exists() else f"{where}: not a regular file")
    if path.stat().st_size > MAX_STATE_FILE:
        raise UsageError(f"{where}: larger than {MAX_STATE_FILE} bytes")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise UsageError(f"{where}: not valid JSON ({' '.join(str(e).split())})") from None
    if not isinstance(data, dict) or not data:
        raise UsageError(f"{where}: must be a non-empty JSON object of state names and numbers "
                         f"(e.g. {{\"delta_1\": 0.5}})")
    states = gm.states
    x = default_state(gm, p)
    for k, v in data.items():
        if k not in states:
            near = difflib.get_close_matches(k, states, n=3)
            hint = f" (nearest: {', '.join(near)})" if near else ""
            raise UsageError(f"{where}: {k!r} is not a state of {gm.name}{hint}; states: {', '.join(states)}")
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise UsageError(f"{where}: {k}: the value must be a number, got {json.dumps(v)[:40]}")
        if not math.isfinite(float(v)) or abs(float(v)) > 1e12:
            raise UsageError(f"{where}: {k}: the value must be finite with |value| <= 1e12, got {v}")
        x[states.index(k)] = float(v)
    mom = gm.momentum_state_idx()
    if not any(states[i] in data for i in mom):     # no momentum given: at rest in the configuration given
        x[mom] = 0.0
        x[mom] = default_state(gm, p, config=x)[mom]
    q = x[[states.index(f"q_{i}") for i in range(4)]]
    if not np.linalg.norm(q) > 1e-12:
        raise UsageError(f"{where}: q_0..q_3: the quaternion must be non-zero")
    x[[states.index(f"q_{i}") for i in range(4)]] = q / np.linalg.norm(q)     # unit, as the kinematics keep it
    return x


def residual(gm: Generated, x, p=None) -> np.ndarray:
    """xdot(x, u = 0): zero at an equilibrium."""
    p = gm.default_params() if p is None else p
    return np.asarray(gm.functions["rhs"](x, np.zeros(len(gm.inputs)), p)).ravel()
