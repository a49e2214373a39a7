"""Closed- and open-loop simulation of a loaded model, in ONE call into compiled code.

:func:`simulate` packs the law and its parameters into the flat slot arrays of
``runtime/csrc/driver.c`` and calls ``fx_drv_run``, which loops law -> rhs -> integrator
(``runtime/csrc/integrate.c``, RK4 or Dormand-Prince 5(4) with dense output) and stores the
samples into numpy arrays owned here.  Python is called back only for progress reports
(every ``progress_every`` steps), never per step.  Optionally (``method='cvodes'``) CasADi's
CVODES integrates the generated CasADi functions, with the compiled law sampled and held.

Laws (``law=``), all from ``runtime/csrc/laws.h`` (K. A. Ford 1997, Chapters 5-6):

=============  ================================================================================
``none``       zero inputs (free motion)
``lyapunov``   Lyapunov feedback, eqs. 232-235 (MW: g_w by eq. 235) / eq. 243 + steering (CMG),
               optional stationary-platform weighting (eq. 315/325) and smoothing (eq. 337)
``direct``     open loop: eq. 332 (MW, h_c_dot = (h_final - h_0)/t_man) or eq. 338 (CMG,
               delta_dot = (delta_final - delta_0)/t_man, through the eq. 244 servo)
``spm``        open loop stationary-platform maneuver, eq. 335 (MW or CMG steering)
``torque``     constant required torque l_r through the CMG steering chain (Sec. 5.4.1)
=============  ================================================================================

Law parameters (``law_params``; CLI ``--set name=value``), with their defaults:

* Lyapunov: ``k0`` (1.0), ``K1`` (None: critical damping, eq. 233; scalar, 3 or 3x3), ``q_f``
  ([1,0,0,0]), ``omega_f``, ``omega_f_dot`` (0), ``k2_mode`` ('off' | 'const' | 'quat' = eq. 325),
  ``k2`` (0), ``h_sq`` (<= 0: from the state), ``t_r`` (0: no smoothing), ``t_start`` (0).
* CMG steering: ``inverse`` ('exact' eq. 247 | 'pinv' 248 | 'sr' 249 | 'sda' 262),
  ``alpha_mode`` ('const' | 'det' eq. 250 | 'sigma' eq. 282), ``alpha0`` (0.01 h_ref^2),
  ``k_sigma`` (10), ``d_mode`` ('full' eq. 242 | 'approx' eq. 272), ``K_delta`` (10 1/s, eq. 244),
  ``omdot`` ('neglect' | 'given' | 'rigid'), ``spc`` (0 off; 1 = eq. 311 by projection; 2 = eq. 311 correction added to the servo), ``zeta`` (1), ``omega_n`` (0),
  ``spc_h_sq`` (<= 0: from the state).
* MW distribution: ``dist`` ('exact' eq. 217 | 'minnorm' eq. 235).
* Open loop: ``t_man`` (required), ``ol_t_r`` (0), ``ol_t_start`` (0), ``h_0`` / ``h_final`` /
  ``theta_spm`` (default: eqs. 331, 333 from x0 and q_f), ``delta_final`` (CMG direct; default:
  the gimbal angles with A_s h_swr = h_final, continued along the SPM arc from x0).
* Torque: ``l_r`` (3).
* Integration: ``hold`` ('stage': the law at every RK stage | 'step': zero-order hold per step).

Vector parameters can also be set by component: ``q_f_0`` .. ``q_f_3``, ``omega_f_x``, ``l_r_y``,
``K1_z`` (diagonal), ``K_delta_2`` (device 2), ``h_final_x`` ...  Unknown names and values
raise :class:`flexmex.runtime.errors.UsageError`, and so does a parameter that the chosen law does not
read on the spacecraft's cluster (``LAW_PARAMS``, e.g. ``k0`` for ``none``, ``inverse`` for the
Lyapunov law on momentum wheels); a run records only the parameters its law reads.  LAW_DOC /
LAW_PARAM_DOC (below the tables) give each law and parameter its unit, default and the laws
that read it (``flexmex simulate --help``; the laws are those of LAW_PARAMS).

Open-loop inputs (``inputs=``, a :class:`flexmex.runtime.inputs.InputSchedule`: constants or a table of
inputs against time, held or linear) are added to the law's inputs inside the compiled loop.
"""
from __future__ import annotations

import ctypes
import math
import sys
import time
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from . import laws_ref as lr
from . import slots
from .errors import UsageError
from .model import LoadedModel

# ---------------------------------------------------------------- driver.c slot layout
# the driver's flat layout (ip slots, dp offsets, cluster stride, aux base), read from driver.c's
# X-macros -- the one place an offset is written (runtime/slots.py); check_slot_tables still
# compares it with the compiled library's own tables
IP, DP, N_DP, NMAX, CL_STRIDE, AUX_BASE = slots.IP, slots.DP, slots.N_DP, slots.NMAX, slots.CL_STRIDE, slots.AUX_BASE
N_IP = len(IP)
assert NMAX == lr.NMAX, "laws_ref.NMAX differs from laws.h FX_NMAX"
AUX_NAMES = (["l_r_x", "l_r_y", "l_r_z", "hc_dot_x", "hc_dot_y", "hc_dot_z", "S_1", "S_2", "S_3"]
             + [f"U_{i}{k}" for i in range(1, 4) for k in range(1, 4)]
             + ["alpha", "k_sm", "k2", "F", "dF", "l_p_x", "l_p_y", "l_p_z", "law_rc"])
assert len(AUX_NAMES) == AUX_BASE

FAM_NONE, FAM_MW, FAM_CMG, FAM_OL, FAM_TORQUE = -1, 0, 1, 2, 3
FAM_SERVO = 4     # internal (driver.c servo_add): law 'none' + the servo replay's gimbal-rate loop, never listed
KIND_CODE = {"gmw": lr.KIND_GMW, "mw": lr.KIND_MW, "cmg": lr.KIND_CMG}

MODES = {
    "k2_mode": {"off": lr.K2_OFF, "const": lr.K2_CONST, "quat": lr.K2_QUAT},
    "inverse": {"exact": lr.INV_EXACT, "pinv": lr.INV_PINV, "sr": lr.INV_SR, "sda": lr.INV_SDA},
    "alpha_mode": {"const": lr.ALPHA_CONST, "det": lr.ALPHA_DET, "sigma": lr.ALPHA_SIGMA},
    "d_mode": {"full": lr.D_FULL, "approx": lr.D_APPROX},
    "omdot": {"neglect": lr.OMDOT_NEGLECT, "given": lr.OMDOT_GIVEN, "rigid": lr.OMDOT_RIGID},
    "dist": {"exact": lr.DIST_EXACT, "minnorm": lr.DIST_MINNORM},
    "hold": {"stage": 0, "step": 1},
    "spc": {"off": 0, "project": 1, "on": 1, "add": 2},
}
LAWS = ("none", "lyapunov", "direct", "spm", "torque")
VECTORS = {"q_f": 4, "omega_f": 3, "omega_f_dot": 3, "l_r": 3, "h_0": 3, "h_final": 3}
SCALARS = ("k0", "k2", "h_sq", "t_r", "t_start", "alpha0", "k_sigma", "zeta", "omega_n", "spc_h_sq",
           "t_man", "ol_t_r", "ol_t_start", "theta_spm")
PER_DEVICE = ("K_delta", "delta_final")
LAW_PARAM_NAMES = tuple(sorted(set(VECTORS) | set(SCALARS) | set(PER_DEVICE) | set(MODES) | {"K1"}))

# Which parameters each law reads, by cluster ("mw": all momentum wheels, "cmg": all CMGs;
# "any": whatever the devices) -- the one statement of it: a parameter given for a law that
# does not read it is an error (normalize_law_params), and a run records only these.
_LYAPUNOV = ("k0", "K1", "q_f", "omega_f", "omega_f_dot", "k2_mode", "k2", "h_sq", "t_r", "t_start")
_SERVO = ("K_delta", "omdot", "spc", "zeta", "omega_n", "spc_h_sq")           # eq. 244 (+ eq. 311), eq. 245
_INVERSE = ("inverse", "alpha_mode", "alpha0", "k_sigma")                    # eqs. 247-250, 262-263, 282
_OPEN_LOOP = ("t_man", "ol_t_r", "ol_t_start", "q_f", "h_final")             # q_f -> h_final (eq. 331)
LAW_PARAMS: dict[str, dict[str, tuple[str, ...]]] = {
    "none": {"any": ("hold",)},                                               # hold: where the input table is read
    "lyapunov": {"mw": _LYAPUNOV + ("dist", "hold"),                           # eqs. 232-235
                 "cmg": _LYAPUNOV + _INVERSE + ("d_mode",) + _SERVO + ("hold",)},   # eq. 243 + steering
    "direct": {"mw": _OPEN_LOOP + ("h_0", "dist", "hold"),                     # eq. 332
               "cmg": _OPEN_LOOP + ("delta_final",) + _SERVO + ("hold",)},    # eq. 338 through eq. 244
    "spm": {"mw": _OPEN_LOOP + ("h_0", "theta_spm", "dist", "hold"),           # eqs. 333-335
            "cmg": _OPEN_LOOP + ("h_0", "theta_spm") + _INVERSE + _SERVO + ("hold",)},   # D of eq. 272
    "torque": {"cmg": ("l_r", "omega_f") + _INVERSE + ("d_mode",) + _SERVO + ("hold",)},  # Sec. 5.4.1
}
assert set(LAW_PARAMS) == set(LAWS) and all(set(v) <= set(LAW_PARAM_NAMES)
                                            for by in LAW_PARAMS.values() for v in by.values())
_CLUSTER_WORDS = {"mw": " on momentum wheels", "cmg": " on CMGs", "any": ""}


def law_param_names(law: str, kinds) -> tuple[str, ...] | None:
    """The parameters ``law`` reads on a cluster of these device kinds (LAW_PARAMS); None when
    the law does not fly such a cluster (pack_law then refuses it with its own message)."""
    by = LAW_PARAMS.get(law)
    if by is None:
        return None
    kinds = set(kinds)
    key = "any" if "any" in by else ("mw" if kinds == {"mw"} else "cmg" if kinds == {"cmg"} else None)
    return by.get(key) if key else None


def _unused_law_param(law: str, kinds, key: str, base: str) -> None:
    """Raise the UsageError for a parameter ``key`` (component of ``base``) that ``law`` does not read."""
    names = law_param_names(law, kinds)
    if names is None or base in names:
        return
    by = LAW_PARAMS[law]
    where = _CLUSTER_WORDS["any" if "any" in by else ("mw" if set(kinds) == {"mw"} else "cmg")]
    takes = f"it takes {', '.join(names)}" if names else "it takes no parameters"
    raise UsageError(f"law {law!r}{where} does not use parameter {key!r} ({takes})")

# ---- what `flexmex simulate --help` / `--list` say about each law parameter (data, rendered by
# runtime/simhelp.py; tests/test_simulate_cli.py checks it covers LAW_PARAM_NAMES):
# name -> (unit, default, the laws that read it, meaning).  "CMG steering" is read by every law
# that steers a CMG cluster (lyapunov, direct, spm, torque).
_LY, _OL, _ST = ("lyapunov",), ("direct", "spm"), ("lyapunov", "direct", "spm", "torque")
LAW_DOC = {
    "none": "zero inputs: free motion, or driven by --input / --inputs alone",
    "lyapunov": "Lyapunov feedback to q_f (eqs. 232-235; CMG: eq. 243 + steering), all-MW or all-CMG",
    "direct": "open loop over t_man: eq. 332 (MW) or eq. 338 (CMG)",
    "spm": "open-loop stationary-platform maneuver over t_man, eq. 335 (MW or CMG)",
    "torque": "constant required torque l_r through the CMG steering (Sec. 5.4.1), CMG only",
}
LAW_PARAM_DOC = {
    "k0": ("N m", "1.0", _LY, "attitude gain (eqs. 232-234)"),
    "K1": ("N m s", "critical damping, K1_ii = sqrt(2 J_ii k0) (eq. 233)", _LY,
           "rate gain: a scalar, 3 diagonal entries (K1_x..K1_z) or a 3x3 matrix"),
    "q_f": ("1", "1, 0, 0, 0", _LY + _OL, "target quaternion q_f_0..q_f_3 (scalar first); open loop: h_final of eq. 331"),
    "omega_f": ("rad/s", "0", _LY + ("torque",), "target body rate omega_f_x..z"),
    "omega_f_dot": ("rad/s^2", "0", _LY, "target body acceleration"),
    "k2_mode": ("-", "off", _LY, "stationary-platform weighting: off | const (eq. 315) | quat (eq. 325)"),
    "k2": ("1/s", "0", _LY, "weight of eq. 315 (k2~ of eq. 325 for k2_mode=quat)"),
    "h_sq": ("(N m s)^2", "<= 0: |J omega + h_c|^2 from the state", _LY, "h^T h of eq. 315"),
    "t_r": ("s", "0 (no smoothing)", _LY, "ramp time of the cubic smoothing, eq. 337"),
    "t_start": ("s", "0", _LY, "time origin of the smoothing ramp"),
    "inverse": ("-", "sda", _ST, "CMG steering inverse: exact (eq. 247) | pinv (248) | sr (249) | sda (262)"),
    "alpha_mode": ("-", "sigma", _ST, "CMG steering: avoidance parameter const | det (eq. 250) | sigma (eq. 282)"),
    "alpha0": ("(N m s)^2", "0.01 h_ref^2 (h_ref^2 = mean h_swr^2)", _ST, "CMG steering: alpha scale (eqs. 249-250, 282)"),
    "k_sigma": ("1", "10", _ST, "CMG steering: exponent gain of eq. 282"),
    "d_mode": ("-", "full", _ST, "CMG steering: D of eq. 242 (full) or eq. 272 (approx)"),
    "K_delta": ("1/s", "10", _ST, "CMG steering: gimbal-rate servo gain of eq. 244 (K_delta_1.. per device)"),
    "omdot": ("-", "neglect", _ST, "CMG steering: omega_dot in eq. 245: neglect | given | rigid"),
    "spc": ("-", "0 (off)", _ST, "CMG steering: eq. 311 correction: 0/off | 1/project | 2/add"),
    "zeta": ("1", "1", _ST, "CMG steering: damping of eq. 310"),
    "omega_n": ("rad/s", "0", _ST, "CMG steering: natural frequency of eq. 310"),
    "spc_h_sq": ("(N m s)^2", "<= 0: from the state", _ST, "CMG steering: h^2 of eq. 309"),
    "dist": ("-", "exact for 3 wheels, else minnorm", _LY + _OL, "MW torque distribution: exact (eq. 217) | minnorm (eq. 235)"),
    "t_man": ("s", "5/6 t_final (flexmex simulate; required in the Python API)", _OL, "maneuver time (eqs. 332, 335, 338)"),
    "ol_t_r": ("s", "0 (constant rate)", _OL, "smoothing ramp of the open-loop profile (<= t_man/2)"),
    "ol_t_start": ("s", "0", _OL, "start of the open-loop maneuver"),
    "h_0": ("N m s", "the cluster momentum at the start", _OL, "initial cluster momentum (eq. 331)"),
    "h_final": ("N m s", "eq. 331 from the start and q_f", _OL, "final cluster momentum"),
    "theta_spm": ("rad", "eq. 333 from h_0 and h_final", ("spm",), "rotation angle of the stationary-platform maneuver"),
    "delta_final": ("rad", "the gimbal angles with A_s h_swr = h_final along the SPM arc", ("direct",),
                    "final gimbal angles of eq. 338 (CMG; delta_final_1.. per device)"),
    "l_r": ("N m", "0", ("torque",), "required torque l_r_x..z through the CMG steering"),
    "hold": ("-", "stage (cvodes: step)", ("none",) + _LY + _OL + ("torque",),
             "where the law (and the input table) is evaluated: stage (every RK4 stage) | step (once per step, held)"),
}
# the laws that read each parameter are LAW_PARAMS' (the one statement of it), not a second list
LAW_PARAM_DOC = {k: (unit, default, tuple(law for law in LAWS if any(k in v for v in LAW_PARAMS[law].values())),
                     meaning) for k, (unit, default, _laws, meaning) in LAW_PARAM_DOC.items()}

DRV_ERRORS = {-1: "bad arguments (sizes, tolerances or output times)", -2: "work buffer too small",
              -3: "maximum number of steps reached", -4: "step size underflow", -5: "the model's rhs failed",
              -6: "the control law failed", -100: "aborted",
              -7: "the state became non-finite (is the step dt too large for this motion?)",
              -8: "CVODES failed", -101: "law set-up rejected (cluster geometry or parameters)", -102: "work buffer too small (fx_drv_work_size)"}
LAW_ERRORS = {1: "non-finite input", 2: "bad argument", 3: "singular matrix", 4: "device kind not handled by this law",
              5: "axes not unit / not orthogonal", 6: "the model's velocities() failed"}

#: the work a run may take unless asked for more (flexmex simulate --max-steps, --max-samples):
#: integration steps (RK4: (t_final - t0)/dt, checked before starting; DP5 and CVODES: the
#: run stops there, with the samples so far) and stored samples (memory: ~1 kB each for hubble)
DEFAULT_MAX_STEPS = 1_000_000
DEFAULT_MAX_SAMPLES = 200_000
#: the smallest relative tolerance (dp54, cvodes): below, the error estimate is rounding noise
#: (a few hundred machine epsilons) and the step size collapses
RTOL_MIN = 1e-13

_DP_T = ctypes.POINTER(ctypes.c_double)
_IP_T = ctypes.POINTER(ctypes.c_int)
PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_double, ctypes.c_long)


class SimulationError(RuntimeError):
    """The compiled loop stopped early; ``.result`` holds the samples computed so far,
    ``.t_fail`` / ``.x_fail`` the time and state reached (None if unknown) and ``.reason``
    the cause in words (the message without the model/law/time prefix)."""

    def __init__(self, msg, result=None, t_fail=None, x_fail=None, reason=None):
        super().__init__(msg)
        self.result = result
        self.t_fail = t_fail
        self.x_fail = x_fail
        self.reason = reason or msg


# ---------------------------------------------------------------- results
@dataclass
class SimResult:
    model: str
    law: str
    law_params: dict
    t: np.ndarray                 # (n,)
    x: np.ndarray                 # (n, nx)
    u: np.ndarray                 # (n, nu)
    y: np.ndarray                 # (n, ny) the model's outputs
    W: np.ndarray                 # (n,) input work int power dt (integrated with x)
    TV: np.ndarray                # (n, 2) kinetic and potential energy
    aux: np.ndarray               # (n, naux) law internals (AUX_NAMES + delta_dot_des_j, delta_ddot_j)
    names: dict                   # states, inputs, outputs, aux
    stats: dict = field(default_factory=dict)

    @property
    def outputs(self) -> np.ndarray:
        return self.y

    def _col(self, group: str, arr: np.ndarray, name: str) -> np.ndarray:
        try:
            return arr[:, self.names[group].index(name)]
        except ValueError:
            raise UsageError(f"{self.model}: no {group[:-1]} named {name!r}") from None

    def state(self, name):
        return self._col("states", self.x, name)

    def input(self, name):
        return self._col("inputs", self.u, name)

    def output(self, name):
        return self._col("outputs", self.y, name)

    def aux_(self, name):
        return self._col("aux", self.aux, name)

    def columns(self) -> dict[str, np.ndarray]:
        """Every recorded channel by name (t, states, inputs, outputs, W, T, V, law internals)."""
        cols = {"t": self.t}
        for n, c in zip(self.names["states"], self.x.T):
            cols[n] = c
        for n, c in zip(self.names["inputs"], self.u.T):
            cols[f"u.{n}" if n in cols else n] = c
        for n, c in zip(self.names["outputs"], self.y.T):
            cols[f"y.{n}" if n in cols else n] = c
        cols["W"] = self.W
        cols["T"], cols["V"] = self.TV[:, 0], self.TV[:, 1]
        for n, c in zip(self.names["aux"], self.aux.T):
            cols[f"law.{n}"] = c
        return cols


# ---------------------------------------------------------------- law packing
def _mode(name, value) -> int:
    table = MODES[name]
    if isinstance(value, str):
        if value not in table:
            raise UsageError(f"law parameter {name}: unknown value {value!r} (one of {', '.join(table)})")
        return table[value]
    if isinstance(value, bool):
        return int(value) if name == "spc" else _bad(name, value)
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise UsageError(f"law parameter {name}: unknown value {value!r} (one of {', '.join(table)})") from None
    if v != int(v) or int(v) not in table.values():
        raise UsageError(f"law parameter {name}: unknown value {value!r} (one of "
                         f"{', '.join(f'{k}={c}' for k, c in table.items())})")
    return int(v)


def _bad(name, value):
    raise UsageError(f"law parameter {name}: bad value {value!r}")


#: names _num checks that are settings of the run, not law parameters
RUN_SETTINGS = ("t_final", "t0", "dt", "t_out", "rtol", "atol")


def _num(name, value) -> float:
    what = name if name in RUN_SETTINGS or "0_" in name else f"law parameter {name}"
    if isinstance(value, bool) or isinstance(value, str):
        raise UsageError(f"{what}: value {value!r} is not a number")
    try:
        v = float(value)
    except (TypeError, ValueError, OverflowError):
        raise UsageError(f"{what}: value {value!r} is not a number") from None
    if not math.isfinite(v):
        raise UsageError(f"{what}: value must be finite, got {value!r}")
    return v


def _check_magnitudes(prm: Mapping) -> None:
    """Every number of the law's parameters within flexmex.derive.rules.MAG_MAX (a gain of 1e308
    overflows the law at its first call)."""
    from flexmex.derive import rules

    for k, v in prm.items():
        if isinstance(v, (str, bool)) or v is None:
            continue
        try:
            a = np.asarray(v, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            continue
        big = a[np.isfinite(a) & (np.abs(a) > rules.MAG_MAX)]
        if big.size:
            raise UsageError(f"law parameter {k}: {rules.magnitude_problem(float(big[0]))}")


def _tolerances(rtol, atol) -> tuple[float, float]:
    r = 1e-8 if rtol is None else _num("rtol", rtol)
    a = 1e-10 if atol is None else _num("atol", atol)
    if not (r > 0 and a > 0):
        raise UsageError(f"rtol and atol must be positive (got rtol = {r:g}, atol = {a:g})")
    if not RTOL_MIN <= r < 1.0:
        raise UsageError(f"rtol = {r:g}: must be at least {RTOL_MIN:g} (a smaller relative tolerance is below "
                         f"rounding, ~500 machine epsilons, and the step size collapses) and below 1")
    return r, a


def _times(t_out) -> np.ndarray:
    """t_out (a sample interval or sample times) as finite floats, else UsageError."""
    try:
        ta = np.atleast_1d(np.asarray(t_out, float))
    except (TypeError, ValueError):
        raise UsageError(f"t_out: value {t_out!r} is not a number (a sample interval in s, or times)") from None
    if ta.size == 0 or not np.all(np.isfinite(ta)):
        raise UsageError(f"t_out: must be finite, got {t_out!r}")
    return ta


def _vec(name, value, n) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise UsageError(f"law parameter {name}: expected {n} numbers, got {value!r}") from None
    if a.size != n or not np.all(np.isfinite(a)):
        raise UsageError(f"law parameter {name}: expected {n} finite numbers, got {value!r}")
    return a


_COMP = {"x": 0, "y": 1, "z": 2}


def normalize_law_params(params: Mapping | None, n_dev: int, law: str | None = None, kinds=None) -> dict:
    """Validate names and fold component forms (q_f_0, l_r_x, K_delta_2, K1_z ...) into vectors.

    With ``law`` and ``kinds`` (the cluster's device kinds), a parameter that this law does
    not read on such a cluster (LAW_PARAMS) is an error naming the law and the parameter and
    listing what the law takes -- not silently ignored."""
    out: dict = {}
    comps: dict[str, dict[int, float]] = {}
    check = law is not None and kinds is not None
    for key, val in (params or {}).items():
        if key in LAW_PARAM_NAMES:
            if check:
                _unused_law_param(law, kinds, key, key)
            out[key] = val
            continue
        base, _, suf = key.rpartition("_")
        if base in VECTORS or base in PER_DEVICE or base == "K1":
            if base in PER_DEVICE:
                idx = int(suf) - 1 if suf.isdigit() else -1
                ok = 0 <= idx < n_dev
            elif base == "q_f":
                idx = int(suf) if suf.isdigit() else -1
                ok = 0 <= idx < 4
            else:
                idx = _COMP.get(suf, -1)
                ok = idx >= 0
            if ok:
                if check:
                    _unused_law_param(law, kinds, key, base)
                comps.setdefault(base, {})[idx] = _num(key, val)
                continue
        raise UsageError(f"unknown law parameter {key!r} (known: {', '.join(LAW_PARAM_NAMES)}; vector "
                         f"components as q_f_0..q_f_3, l_r_x, K_delta_1, ...)")
    for base, parts in comps.items():
        if base == "K1":
            cur = out.get("K1")
            K = np.zeros(3) if cur is None else np.asarray(cur, float)
            if K.size == 1:
                K = np.full(3, float(K.reshape(-1)[0]))
            if K.size == 9:
                K = K.reshape(3, 3).copy()
                for i, v in parts.items():
                    K[i, i] = v
            elif K.size == 3:
                K = K.copy()
                for i, v in parts.items():
                    K[i] = v
            out["K1"] = K
            continue
        n = VECTORS.get(base, n_dev)
        cur = out.get(base)
        v = np.full(n, np.nan) if cur is None else np.broadcast_to(np.asarray(cur, float), (n,)).copy()
        for i, x in parts.items():
            v[i] = x
        out[base] = v            # missing components are filled from the defaults later
    return out


def _cluster_flat(model: LoadedModel, x0: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, lr.Cluster]:
    devs = model.devices
    n = len(devs)
    flat = np.zeros(1 + CL_STRIDE * NMAX)
    flat[0] = n
    if n > NMAX:
        raise UsageError(f"{model.name}: {n} devices, more than {NMAX}: no flag lifts it: the runtime's control "
                         f"laws are compiled for at most {NMAX} devices (FX_NMAX in runtime/csrc/laws.h)")
    g = lambda k: float(p[model.param_index(k)])   # noqa: E731
    w0 = model.default_omega_swr()
    spin_i = {d.index: i for i, d in enumerate(model.free_spin)}
    rows = []
    for k, d in enumerate(devs):
        j = d.index
        a_s0 = model.vector_param(f"a_s0_{j}", p)
        a_g = model.vector_param(f"a_g_{j}", p)
        I = [g(f"I_{s}_{j}") for s in ("sw", "tw", "sg", "gg", "tg")]
        if d.kind == "cmg":
            w = g(f"omega_swr_{j}")
            delta0 = float(x0[model.state_index(f"delta_{j}")])
        elif d.kind == "mw":
            w = float(w0[spin_i[j]]) if j in spin_i and len(w0) else 0.0
            delta0 = g(f"delta_lock_{j}")
        else:
            w = float(w0[spin_i[j]]) if j in spin_i and len(w0) else 0.0
            delta0 = float(x0[model.state_index(f"delta_{j}")])
        row = [KIND_CODE[d.kind], *a_s0, *a_g, *I, w, I[0] * w, delta0]
        flat[1 + CL_STRIDE * k: 1 + CL_STRIDE * (k + 1)] = row
        rows.append(row)
    R = np.array(rows) if rows else np.zeros((0, CL_STRIDE))
    cl = lr.Cluster(kind=R[:, 0].astype(int), a_s0=R[:, 1:4], a_g=R[:, 4:7], I_sw=R[:, 7], I_tw=R[:, 8],
                    I_sg=R[:, 9], I_gg=R[:, 10], I_tg=R[:, 11], omega_swr=R[:, 12], h_swr=R[:, 13],
                    delta0=R[:, 14])
    return flat, cl


def body_inertia(model: LoadedModel, p=None) -> np.ndarray:
    """I_body of laws.h: the rigid 3x3 inertia without the device rotational inertias
    (hub incl. device masses and the undeformed appendages) = Phi_omega,omega at nu = 0 minus
    sum_j (I_s a_s a_s^T + I_t a_t a_t^T + I_g a_g a_g^T)."""
    p = model.params if p is None else p
    x = model.initial_state(p=p)
    P = model.phi(x, p)[:3, :3]
    _, cl = _cluster_flat(model, x, p)
    if cl.n:
        delta = np.array([x[model.state_index(f"delta_{d.index}")] if d.gimballed else cl.delta0[k]
                          for k, d in enumerate(model.devices)])
        A_s, A_t, A_g = lr.axes(cl, delta)
        P = P - (A_s * cl.I_s) @ A_s.T - (A_t * cl.I_t) @ A_t.T - (A_g * cl.I_g) @ A_g.T
    return 0.5 * (P + P.T)


def _offsets(model: LoadedModel) -> dict:
    def first(names, prefix):
        for i, n in enumerate(names):
            if n.startswith(prefix):
                return i
        return -1

    return {"X_HSWA": first(model.states, "h_swa_"), "X_DELTA": first(model.states, "delta_"),
            "X_Q": model.state_index("q_0"), "V_OMEGA": model.velocity_index("omega_x"),
            "V_DDOT": first(model.velocity_names, "delta_dot_"), "U_GG": first(model.inputs, "g_g_"),
            "U_GW": first(model.inputs, "g_w_")}


def h_ref_sq(cl: lr.Cluster) -> float:
    return float(np.mean(cl.h_swr ** 2)) if cl.n else 0.0


def solve_delta_final(model: LoadedModel, cl: lr.Cluster, delta0: np.ndarray, h0: np.ndarray,
                      h_final: np.ndarray, steps: int = 200) -> np.ndarray:
    """Gimbal angles with A_s(delta) h_swr = h_final (the cluster at rest at the target),
    continued from delta0 along the stationary-platform arc h0 -> h_final (eq. 335) with a
    minimum-norm Newton correction at each of ``steps`` points.  Raises UsageError if the
    arc leaves the reachable set (no converged solution)."""
    d = np.array(delta0, float)
    n0, nf = np.linalg.norm(h0), np.linalg.norm(h_final)
    th = lr.theta_spm(h0, h_final) if n0 > 0 and nf > 0 else 0.0
    e = np.cross(h0, h_final)
    ne = np.linalg.norm(e)
    e = e / ne if ne > 0 else np.zeros(3)

    def target(s):
        # rotate h0 about e by s*th, scale the norm linearly
        hv = h0 * math.cos(s * th) + np.cross(e, h0) * math.sin(s * th) + e * (e @ h0) * (1 - math.cos(s * th))
        return hv * ((1 - s) + s * nf / n0) if n0 > 0 else s * h_final

    for k in range(1, steps + 1):
        ht = target(k / steps) if k < steps else h_final
        for _ in range(50):
            A_s, A_t, _ = lr.axes(cl, d)
            r = A_s @ cl.h_swr - ht
            if np.linalg.norm(r) < 1e-12 * max(1.0, np.linalg.norm(ht)):
                break
            Jm = -A_t * cl.h_swr                       # d(A_s h_swr)/d delta (eq. 291)
            d = d - np.linalg.pinv(Jm) @ r
        else:
            raise UsageError(f"{model.name}: no gimbal angles give h_c = h_final along the arc "
                             f"(step {k}/{steps}, residual {np.linalg.norm(r):.3g} N m s): the target "
                             f"momentum is outside the cluster's reach; give delta_final explicitly")
    return d


@dataclass
class PackedLaw:
    ip: np.ndarray
    dp: np.ndarray
    cl: np.ndarray
    I_body: np.ndarray
    cluster: lr.Cluster
    resolved: dict                 # the effective parameters (for the record)


def _manifest_rows(model: LoadedModel, group: str, key: str) -> list:
    rows = model.manifest.get(group, [])
    if len(rows) != {"inputs": model.nu, "velocities": model.nv}[group] or any(key not in r for r in rows):
        raise UsageError(f"{model.dir / 'manifest.json'}: {group} without {key!r} "
                         f"(generated by an older flexmex: run 'flexmex generate')")
    return [-1 if r[key] is None else int(r[key]) for r in rows]


def input_state_map(model: LoadedModel) -> list[int]:
    """For each input the state whose derivative it adds to with coefficient 1 (xdot = f + B u:
    h_dot = ... + g_e, p_dot = ... + f_e, h_ga_dot = ... + g_g, h_swa_dot = g_w), -1 if none:
    a generation-time fact of the symbolic model (manifest ``inputs[i].adds_to_state``)."""
    return _manifest_rows(model, "inputs", "adds_to_state")


def conjugate_map(model: LoadedModel) -> list[int]:
    """For each input the velocity it does work on (d power / d u_i = vbar_k: g_e -> omega,
    f_e -> v, g_g -> delta_dot, g_w -> omega_swr), -1 if none (manifest
    ``inputs[i].power_conjugate``, read off the symbolic power at generation)."""
    return _manifest_rows(model, "inputs", "power_conjugate")


def velocity_sources(model: LoadedModel) -> list[int]:
    """Where driver.c reads each velocity off rhs(x, 0): the state j with xdot_j = vbar_k
    (manifest ``velocities[k].from_state_derivative``: delta_dot, mu), else -2 for omega (from
    q_dot = 1/2 G(q) omega, seed eq. 62), -3 for omega_swr (seed eq. 10), -1 (v: none) -- the two
    kinematic relations driver.c implements (vbar_from_xdot)."""
    out = []
    for n, j in zip(model.velocity_names, _manifest_rows(model, "velocities", "from_state_derivative")):
        if j >= 0:
            out.append(j)
        elif n.startswith("omega_swr_"):
            out.append(-3)
        elif n in ("omega_x", "omega_y", "omega_z"):
            out.append(-2)
        else:
            out.append(-1)
    return out


def pack_law(model: LoadedModel, law: str, law_params: Mapping | None, x0: np.ndarray, p=None,
             fast: bool = True, inputs=None, servo=None) -> PackedLaw:
    """Validate the law and its parameters and fill the driver's slot arrays; ``inputs`` (a
    flexmex.runtime.inputs.InputSchedule) is appended to dp after the fixed slots (driver.c).
    ``servo`` (internal, runtime/optimize/replay.py): (times, gimbal rates (rows x gimbals), K_delta,
    torque limit or None) -- law 'none' with the input table as feed-forward becomes the driver's
    servo family (driver.c FX_FAM_SERVO, seed eq. 244), its rate table appended after the input table."""
    if law not in LAWS:
        raise UsageError(f"unknown law {law!r} (one of {', '.join(LAWS)})")
    p = model.params if p is None else np.asarray(p, float)
    x0 = np.asarray(x0, float)
    n_dev = len(model.devices)
    kinds = {d.kind for d in model.devices}
    prm = normalize_law_params(law_params, n_dev, law, kinds)
    _check_magnitudes(prm)
    clf, cl = _cluster_flat(model, x0, p)
    ip = np.zeros(N_IP + 2 * max(model.nu, 1) + model.nv, dtype=np.int32)
    dp = np.zeros(N_DP)
    for k, v in _offsets(model).items():
        ip[IP[k]] = v
    href2 = h_ref_sq(cl)
    res: dict = {}

    def take(name, default):
        v = prm.get(name, default)
        res[name] = v
        return v

    def vec(name, default, n):
        v = prm.get(name)
        d = np.asarray(default, float).reshape(-1)
        if v is None:
            out = d.copy()
        else:
            out = _vec(name, v, n) if not (isinstance(v, np.ndarray) and np.isnan(v).any()) else \
                np.where(np.isnan(v), d, v)
            out = _vec(name, out, n)
        res[name] = out.tolist()
        return out

    ip[IP["HOLD"]] = _mode("hold", take("hold", "stage"))
    pmap = conjugate_map(model)
    ip[N_IP:N_IP + model.nu] = pmap
    ip[IP["POWER"]] = 1 if all(k >= 0 for k in pmap) else 0
    ip[N_IP + model.nu:N_IP + 2 * model.nu] = input_state_map(model)
    ip[N_IP + 2 * model.nu:N_IP + 2 * model.nu + model.nv] = velocity_sources(model)
    ip[IP["FAST"]] = 1 if (ip[IP["POWER"]] and fast) else 0
    # ---- Lyapunov
    k0 = _num("k0", take("k0", 1.0))
    dp[DP["K0"]] = k0
    K1 = prm.get("K1")
    if K1 is None:
        ip[IP["K1MODE"]] = lr.K1_CRITICAL
        res["K1"] = "critical (eq. 233)"
    else:
        Km = np.asarray(K1, float)
        if Km.size == 1:
            Km = np.eye(3) * float(Km.reshape(-1)[0])
        elif Km.size == 3:
            Km = np.diag(Km.reshape(-1))
        elif Km.size == 9:
            Km = Km.reshape(3, 3)
        else:
            raise UsageError(f"law parameter K1: give a scalar, 3 diagonal entries or a 3x3 matrix, got {K1!r}")
        if not np.all(np.isfinite(Km)) or np.any(np.linalg.eigvalsh(0.5 * (Km + Km.T)) < 0):
            raise UsageError("law parameter K1 must be finite and positive semi-definite")
        ip[IP["K1MODE"]] = lr.K1_GIVEN
        dp[DP["K1"]:DP["K1"] + 9] = Km.reshape(-1)
        res["K1"] = Km.tolist()
    qf = vec("q_f", [1.0, 0, 0, 0], 4)
    nq = np.linalg.norm(qf)
    if not nq > 0:
        raise UsageError("law parameter q_f must be a non-zero quaternion")
    qf = qf / nq
    dp[DP["QF"]:DP["QF"] + 4] = qf
    dp[DP["OMF"]:DP["OMF"] + 3] = vec("omega_f", [0, 0, 0], 3)
    dp[DP["OMFD"]:DP["OMFD"] + 3] = vec("omega_f_dot", [0, 0, 0], 3)
    ip[IP["K2MODE"]] = _mode("k2_mode", take("k2_mode", "off"))
    dp[DP["K2"]] = _num("k2", take("k2", 0.0))
    if dp[DP["K2"]] < 0:
        raise UsageError("law parameter k2 must be >= 0 (eq. 314)")
    dp[DP["LHSQ"]] = _num("h_sq", take("h_sq", 0.0))
    dp[DP["TR"]] = _num("t_r", take("t_r", 0.0))
    dp[DP["TSTART"]] = _num("t_start", take("t_start", 0.0))
    # ---- steering
    ip[IP["INVERSE"]] = _mode("inverse", take("inverse", "sda"))
    ip[IP["ALPHAMODE"]] = _mode("alpha_mode", take("alpha_mode", "sigma"))
    dp[DP["ALPHA0"]] = _num("alpha0", take("alpha0", 0.01 * href2))
    dp[DP["KSIGMA"]] = _num("k_sigma", take("k_sigma", 10.0))
    ip[IP["DMODE"]] = _mode("d_mode", take("d_mode", "full"))
    Kd = prm.get("K_delta", 10.0)
    Kd = np.broadcast_to(np.asarray(Kd, float), (n_dev,)).copy() if np.asarray(Kd).size in (1, n_dev) else None
    if Kd is None:
        raise UsageError(f"law parameter K_delta: give one value or {n_dev} (one per device)")
    Kd = np.where(np.isnan(Kd), 10.0, Kd)
    if np.any(Kd <= 0) and kinds & {"cmg", "gmw"} and law != "none":
        raise UsageError("law parameter K_delta must be positive (eq. 244)")
    res["K_delta"] = Kd.tolist()
    dp[DP["KDELTA"]:DP["KDELTA"] + n_dev] = Kd
    ip[IP["OMDOT"]] = _mode("omdot", take("omdot", "neglect"))
    ip[IP["SPC"]] = _mode("spc", take("spc", 0))
    dp[DP["ZETA"]] = _num("zeta", take("zeta", 1.0))
    dp[DP["OMN"]] = _num("omega_n", take("omega_n", 0.0))
    dp[DP["SHSQ"]] = _num("spc_h_sq", take("spc_h_sq", 0.0))
    ip[IP["DIST"]] = _mode("dist", take("dist", "exact" if n_dev == 3 else "minnorm"))
    # ---- per law
    if law == "none":
        ip[IP["FAMILY"]] = FAM_NONE
    elif law == "lyapunov":
        if kinds == {"mw"}:
            ip[IP["FAMILY"]] = FAM_MW
        elif kinds == {"cmg"}:
            ip[IP["FAMILY"]] = FAM_CMG
        else:
            raise UsageError(f"{model.name}: the Lyapunov law needs an all-MW or all-CMG cluster "
                             f"(devices: {', '.join(sorted(kinds)) or 'none'})")
    elif law == "torque":
        if kinds != {"cmg"}:
            raise UsageError(f"{model.name}: law 'torque' steers a CMG cluster (devices: {', '.join(sorted(kinds)) or 'none'})")
        ip[IP["FAMILY"]] = FAM_TORQUE
        dp[DP["LR"]:DP["LR"] + 3] = vec("l_r", [0, 0, 0], 3)
    else:   # direct / spm
        if kinds not in ({"mw"}, {"cmg"}):
            raise UsageError(f"{model.name}: law {law!r} needs an all-MW or all-CMG cluster")
        ip[IP["FAMILY"]] = FAM_OL
        if "t_man" not in prm:
            raise UsageError(f"law {law!r} needs t_man (the maneuver time, eq. 332)")
        t_man = _num("t_man", take("t_man", None))
        if not t_man > 0:
            raise UsageError(f"law parameter t_man must be positive, got {t_man}")
        dp[DP["TMAN"]] = t_man
        dp[DP["OLTR"]] = _num("ol_t_r", take("ol_t_r", 0.0))
        if dp[DP["OLTR"]] > 0.5 * t_man:
            raise UsageError("law parameter ol_t_r must be at most t_man / 2")
        dp[DP["OLTSTART"]] = _num("ol_t_start", take("ol_t_start", 0.0))
        y0 = model.outputs(x0, p)
        hc0 = np.array([y0[model.output_index(f"h_c_{a}")] for a in "xyz"])
        hsys = np.array([x0[model.state_index(f"h_{a}")] for a in "xyz"])
        q0 = np.array([x0[model.state_index(f"q_{i}")] for i in range(4)])
        h0 = vec("h_0", hc0, 3)
        hf = vec("h_final", lr.h_final(q0, qf, hsys), 3)         # eq. 331
        dp[DP["H0"]:DP["H0"] + 3] = h0
        dp[DP["HF"]:DP["HF"] + 3] = hf
        dp[DP["THETA"]] = _num("theta_spm", take("theta_spm", lr.theta_spm(h0, hf)))   # eq. 333
        if law == "spm":
            ip[IP["OLKIND"]] = lr.OL_SPM
        elif kinds == {"mw"}:
            ip[IP["OLKIND"]] = lr.OL_DIRECT_MW
        else:
            ip[IP["OLKIND"]] = lr.OL_DIRECT_CMG
            d0 = np.array([x0[model.state_index(f"delta_{d.index}")] for d in model.devices])
            dp[DP["DELTA0"]:DP["DELTA0"] + n_dev] = d0
            dfin = prm.get("delta_final")
            if dfin is None or np.isnan(np.asarray(dfin, float)).any():
                dcalc = solve_delta_final(model, cl, d0, hc0, hf)
                dfin = dcalc if dfin is None else np.where(np.isnan(dfin), dcalc, dfin)
            dfin = _vec("delta_final", dfin, n_dev)
            res["delta_final"] = dfin.tolist()
            dp[DP["DELTAF"]:DP["DELTAF"] + n_dev] = dfin
    steers = kinds == {"cmg"} and law in ("lyapunov", "torque", "spm")
    if steers and ip[IP["INVERSE"]] == lr.INV_EXACT and n_dev != 3:
        raise UsageError(f"law parameter inverse='exact' (eq. 247, delta_dot = D^-1 l_r) needs exactly 3 CMGs: "
                         f"{model.name} has {n_dev} (use inverse=pinv, sr or sda)")
    Ib = body_inertia(model, p)
    if inputs is not None:                    # the open-loop input table (driver.c, laws.h fx_sched)
        U = np.asarray(inputs.u, float).reshape(inputs.rows, -1)
        if U.shape[1] != model.nu or not np.all(np.isfinite(U)) or not np.all(np.diff(inputs.t) > 0):
            raise UsageError(f"{model.name}: input table must have {model.nu} finite columns and increasing times")
        ip[IP["SCHED_N"]] = inputs.rows
        ip[IP["SCHED_INTERP"]] = {"hold": lr.SCHED_HOLD, "linear": lr.SCHED_LINEAR}[inputs.interp]
        dp = np.concatenate([dp, np.asarray(inputs.t, float), U.reshape(-1)])
    if servo is not None:                     # internal: the servo replay (driver.c servo_setup)
        ts, Ws, K, tmax = servo
        ts, Ws = np.asarray(ts, float), np.asarray(Ws, float).reshape(len(ts), -1)
        if law != "none" or inputs is None or not np.all(np.diff(ts) > 0) or not np.all(np.isfinite(Ws)):
            raise UsageError(f"{model.name}: the servo replay needs law 'none', an input table and a finite rate table")
        ip[IP["FAMILY"]] = FAM_SERVO
        ip[IP["FAST"]] = 0
        ip[IP["SERVO_N"]] = ts.size
        dp[DP["KDELTA"]:DP["KDELTA"] + n_dev] = float(K)
        dp[DP["TMAX"]] = 0.0 if tmax is None else float(tmax)
        dp = np.concatenate([dp, ts, Ws.reshape(-1)])
    used = law_param_names(law, kinds)          # the record: what this law reads (LAW_PARAMS)
    if used is not None:
        res = {k: v for k, v in res.items() if k in used}
    return PackedLaw(ip, dp, clf, np.ascontiguousarray(Ib.reshape(-1)), cl, res)


def check_slot_tables(lib) -> None:
    """IP and DP above against driver.c's own tables (fx_drv_slots: the slot names in order
    and the dp offsets, from the one X-macro list that also makes its enums), by name."""
    f = lib.fx_drv_slots
    f.restype = ctypes.c_char_p
    f.argtypes = [ctypes.c_int, _IP_T, ctypes.c_int, _IP_T]
    count = ctypes.c_int(0)
    ip_names = f(0, None, 0, ctypes.byref(count)).decode().split()
    f(1, None, 0, ctypes.byref(count))                  # the number of dp offsets (names + end)
    off = (ctypes.c_int * max(count.value, 1))()
    dp_names = f(1, off, count.value, None).decode().split()
    c_ip = {n: i for i, n in enumerate(ip_names)}
    c_dp = {n: off[i] for i, n in enumerate(dp_names)} if count.value == len(dp_names) + 1 else {}
    c_n = off[count.value - 1] if count.value else -1
    if c_ip != IP or c_dp != DP or c_n != N_DP:
        raise RuntimeError(f"driver slot tables differ from runtime/sim.py: C ip {c_ip}, dp {c_dp} (n {c_n}); "
                           f"Python ip {IP}, dp {DP} (n {N_DP})")


def _bind(model: LoadedModel):
    L = model._lib
    if getattr(model, "_drv", None) is None:
        if not hasattr(L, "fx_drv_run"):
            raise RuntimeError(f"{model.library}: no fx_drv_run (the runtime driver was not compiled in)")
        lay = (ctypes.c_int * 6)()
        L.fx_drv_layout.argtypes = [_IP_T]
        L.fx_drv_layout(lay)
        if (lay[0], lay[1], lay[2], lay[3], lay[4]) != (N_IP, N_DP, CL_STRIDE, AUX_BASE, NMAX):
            raise RuntimeError(f"driver layout mismatch: C {list(lay)}, Python "
                               f"{[N_IP, N_DP, CL_STRIDE, AUX_BASE, NMAX]}")
        check_slot_tables(L)
        run = L.fx_drv_run
        run.restype = ctypes.c_int
        run.argtypes = ([_DP_T, _DP_T, _DP_T, _IP_T, _DP_T, ctypes.c_int, ctypes.c_double, ctypes.c_double,
                         ctypes.c_long, ctypes.c_long, _DP_T, _DP_T, ctypes.c_long, _DP_T]
                        + [_DP_T] * 6 + [ctypes.c_int, PROGRESS_FN, ctypes.c_long, _DP_T, _DP_T, ctypes.c_long])
        ev = L.fx_drv_eval_law
        ev.restype = ctypes.c_int
        ev.argtypes = [_DP_T, _DP_T, _DP_T, _IP_T, _DP_T, ctypes.c_double, _DP_T, _DP_T, _DP_T, ctypes.c_int,
                       _DP_T, ctypes.c_long]
        ls, ln = L.fx_drv_law_setup, L.fx_drv_law_next
        ls.restype = ln.restype = ctypes.c_int
        ls.argtypes = [_DP_T, _DP_T, _DP_T, _IP_T, _DP_T, _DP_T, ctypes.c_long, _IP_T]
        ln.argtypes = [ctypes.c_double, _DP_T, _DP_T, _DP_T, ctypes.c_int, _DP_T]
        model._drv_law = (ls, ln)
        ws = L.fx_drv_work_size
        ws.restype = ctypes.c_long
        ws.argtypes = [ctypes.c_int]
        # the driver allocates nothing: caller-owned work of these many doubles
        model._drv_work = (int(ws(0)), int(ws(1)))
        model._drv = (run, ev)
    return model._drv


def _p(a):
    return a.ctypes.data_as(_DP_T)


def _pi(a):
    return a.ctypes.data_as(_IP_T)


def eval_law(model: LoadedModel, law: str, law_params: Mapping | None, x, t: float = 0.0,
             packed: PackedLaw | None = None, x0=None) -> tuple[np.ndarray, dict]:
    """The law's inputs u and internals (AUX names) at one state (t, x), in compiled code."""
    _, ev = _bind(model)
    x = np.ascontiguousarray(x, float)
    pk = packed or pack_law(model, law, law_params, x if x0 is None else x0)
    n = len(model.devices)
    u = np.zeros(max(model.nu, 1))
    aux = np.zeros(AUX_BASE + 2 * n)
    work = np.zeros(model._drv_work[0])
    rc = ev(_p(model.params), _p(pk.I_body), _p(pk.cl), _pi(pk.ip), _p(pk.dp), float(t), _p(x), _p(u), _p(aux),
            aux.size, _p(work), work.size)
    if rc < 0:
        raise SimulationError(f"law set-up failed ({DRV_ERRORS.get(rc, rc)})")
    names = _aux_names(n)
    return u[:model.nu], {k: float(v) for k, v in zip(names, aux)} | {"rc": rc}


def _aux_names(n):
    return list(AUX_NAMES) + [f"delta_dot_des_{j}" for j in range(1, n + 1)] + \
        [f"delta_ddot_{j}" for j in range(1, n + 1)]


def _cvodes_integrator(model: LoadedModel, h: float, grid, rtol: float, atol: float, max_steps: int):
    """CasADi's CVODES (SUNDIALS, BDF with Newton iterations on the AD Jacobian) on the
    generated CasADi functions: z = (x, W), z' = (rhs(x, u, p), power(x, u, p)), with (u, p)
    constant over one call; over [0, h] (grid None) or at the times ``grid`` from 0."""
    import casadi as ca

    fns = model.casadi_functions(jacobians=False)
    if "rhs" not in fns or "power" not in fns:
        raise UsageError(f"{model.name}: method='cvodes' needs {model.name}.casadi with rhs and power "
                         f"(run 'flexmex generate')")
    x = ca.SX.sym("x", model.nx)
    W = ca.SX.sym("W")
    u = ca.SX.sym("u", model.nu)
    p = ca.SX.sym("p", model.np)
    dae = {"x": ca.vertcat(x, W), "p": ca.vertcat(u, p),
           "ode": ca.vertcat(fns["rhs"](x, u, p), fns["power"](x, u, p))}
    opts = {"abstol": float(atol), "reltol": float(rtol)}
    if max_steps > 0:                        # else CVODES's default (500 per call)
        opts["max_num_steps"] = int(min(max_steps, 2**31 - 1))
    tf = h if grid is None else [float(g) for g in grid]
    return ca.integrator(f"{model.name}_cvodes", "cvodes", dae, 0.0, tf, opts)


def _run_cvodes(model: LoadedModel, pk: PackedLaw, x0, t0, dt, nsteps, every, dp5o, T, X, U, Y, TV, AUX,
                prog, pe, stats) -> tuple[int, str]:
    """``method='cvodes'``: a sampled-data loop.  The law (compiled, with its memory kept
    between calls: fx_drv_law_setup / fx_drv_law_next of driver.c) is evaluated at the control
    times t0 + k dt and its inputs held over [t_k, t_k + dt] (zero-order hold, as
    ``hold='step'`` with RK4); CVODES integrates each interval to its tolerances.  Without a
    law (free motion) one CVODES call covers the whole sample grid.  ``max_steps`` (> 0) bounds
    the CVODES steps of the whole run (and of each call).  Returns (code, CVODES's message):
    codes as fx_drv_run, -8 CVODES failed.  Python runs once per control interval, not per step."""
    ls, ln = model._drv_law
    nx, nu = model.nx, model.nu
    naux = AUX.shape[1]
    stats[:] = 0.0
    lawwork = np.zeros(model._drv_work[0])
    setup_rc = ctypes.c_int(0)
    rc = ls(_p(model.params), _p(pk.I_body), _p(pk.cl), _pi(pk.ip), _p(pk.dp), _p(lawwork), lawwork.size,
            ctypes.byref(setup_rc))
    if rc:
        stats[9] = float(setup_rc.value)
        return int(rc), ""
    p = np.asarray(model.params, float)
    rtol, atol, max_steps = float(dp5o[0]), float(dp5o[1]), int(dp5o[5])
    free = pk.ip[IP["FAMILY"]] == FAM_NONE and pk.ip[IP["SCHED_N"]] == 0
    z = np.append(np.asarray(x0, float), 0.0)
    u = np.zeros(max(nu, 1))
    aux = np.zeros(naux)
    rows = nsteps // every + 1

    def law(t, xk) -> int:
        r = ln(float(t), _p(np.ascontiguousarray(xk)), _p(u), _p(aux), naux, _p(lawwork))
        stats[4] += 1
        if r:
            stats[7] = float(r)
        return int(r)

    def sample(k, t, zk) -> None:
        T[k] = t
        X[k] = zk
        U[k] = u
        AUX[k] = aux
        try:
            Y[k, :model.ny] = model.outputs(zk[:nx])
        except Exception:                       # noqa: BLE001 -- as fx_drv_run: NaN where a function fails
            Y[k] = np.nan
        try:
            TV[k] = model.energy(zk[:nx])
        except Exception:                       # noqa: BLE001
            TV[k] = np.nan
        stats[8] = k + 1

    def add(I) -> bool:
        """Accumulate one call's statistics; False once the step budget is spent."""
        st = I.stats()
        stats[0] += float(st.get("nsteps", 0))
        stats[1] += float(st.get("nsteps", 0))
        stats[2] += float(st.get("netfails", 0)) + float(st.get("nncfails", 0))
        stats[3] += float(st.get("nfevals", 0))
        return not (max_steps > 0 and stats[0] > max_steps)

    def stop(code, t, zk, msg=""):
        """A run that stopped early: the state reached in the row after the last sample (as fx_drv_run)."""
        k = int(stats[8])
        if zk is not None and k < len(T) and np.all(np.isfinite(zk)):
            T[k] = t
            X[k] = zk
            stats[11] = 1.0
        return code, msg

    stats[5] = t0
    if law(t0, z[:nx]):
        return stop(-6, t0, z)
    sample(0, t0, z)
    if free:
        I = _cvodes_integrator(model, dt, dt * every * np.arange(1, rows), rtol, atol, max_steps)
        try:
            Z = np.asarray(I(x0=z, p=np.concatenate([u[:nu], p]))["xf"]).T
        except RuntimeError as e:
            return stop(-8, t0, z, str(e))
        if not add(I):
            return stop(-3, t0, z)
        for k in range(1, rows):
            t = t0 + k * every * dt
            if not np.all(np.isfinite(Z[k - 1])):
                return stop(-7, stats[5], X[k - 1])
            if law(t, Z[k - 1, :nx]):
                return stop(-6, t, Z[k - 1])
            sample(k, t, Z[k - 1])
            stats[5] = t
        return 0, ""
    I = _cvodes_integrator(model, dt, None, rtol, atol, max_steps)
    for k in range(1, nsteps + 1):
        zprev = z
        try:
            z = np.asarray(I(x0=z, p=np.concatenate([u[:nu], p]))["xf"]).reshape(-1)
        except RuntimeError as e:
            return stop(-8, stats[5], zprev, str(e))
        if not add(I):
            return stop(-3, stats[5], zprev)
        if not np.all(np.isfinite(z)):
            return stop(-7, stats[5], zprev)
        t = t0 + k * dt
        stats[5] = t
        if law(t, z[:nx]):
            return stop(-6, t, z)
        if k % every == 0:
            sample(k // every, t, z)
        if prog is not None and k % pe == 0 and k < nsteps and prog(t, k):
            return -100, ""
    return 0, ""


class _Progress:
    """A one-line progress bar on stderr (or a user callable f(t, t_final))."""

    def __init__(self, progress, t0, t_final, label):
        self.cb = progress if callable(progress) else None
        self.bar = bool(progress) and not callable(progress)
        self.t0, self.t_final, self.label = t0, t_final, label
        self.start = time.perf_counter()
        self.last = -1.0
        self.tty = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self.error: BaseException | None = None

    def __call__(self, t, steps):
        try:
            if self.cb:
                r = self.cb(t, self.t_final)
                return 1 if r is False else 0
            if self.bar and self.tty:
                now = time.perf_counter()
                if now - self.last < 0.1:
                    return 0
                self.last = now
                frac = (t - self.t0) / max(self.t_final - self.t0, 1e-300)
                n = int(30 * min(max(frac, 0.0), 1.0))
                el = time.perf_counter() - self.start
                sys.stderr.write(f"\r{self.label} [{'#' * n}{'.' * (30 - n)}] {100 * frac:5.1f}% "
                                 f"t={t:8.2f} s {el:6.1f} s")
                sys.stderr.flush()
            return 0
        except BaseException as e:           # noqa: BLE001 -- incl. KeyboardInterrupt: abort the C loop
            self.error = e
            return 1

    def done(self):
        if self.bar:
            el = time.perf_counter() - self.start
            lead = "\r" if self.tty else ""
            sys.stderr.write(f"{lead}{self.label} [{'#' * 30}] 100.0% t={self.t_final:8.2f} s {el:6.1f} s\n")
            sys.stderr.flush()


def simulate(model: LoadedModel, law: str, law_params: Mapping | None, x0, t_final: float, dt: float | None = None,
             rtol: float | None = None, atol: float | None = None, method: str = "rk4", t_out=None,
             progress=None, progress_every: int | None = None, t0: float = 0.0,
             max_steps: int = DEFAULT_MAX_STEPS, label: str | None = None, fast: bool = True,
             max_samples: int = DEFAULT_MAX_SAMPLES, inputs=None, _servo=None) -> SimResult:
    """Fly ``law`` from ``x0`` over [t0, t_final] in one call into compiled code.

    ``method='rk4'``: fixed step ``dt`` (default 0.01 s); ``t_out`` is a sample interval
    (a multiple of dt; default: every step up to 5000 samples) or an array of equally
    spaced times on the step grid.  ``method='dp54'``: adaptive Dormand-Prince 5(4),
    ``rtol`` (1e-8) / ``atol`` (1e-10), samples by dense output at ``t_out`` (an array, or a
    sample interval; default 1000 samples).  ``method='cvodes'``: CasADi's CVODES (SUNDIALS
    BDF, Newton on the AD Jacobian of the generated CasADi rhs) to ``rtol`` (1e-8) / ``atol``
    (1e-10), for stiff models (many or high-frequency modes); the law is evaluated every ``dt``
    (default 0.01 s, compiled, see :func:`_run_cvodes`) and held over the interval (a
    sampled-data controller; ``hold`` does not apply), ``t_out`` as for RK4.  Python runs once
    per control interval here (about 1-2 ms each), so this path is the accurate reference,
    not the fast one.  ``progress``: True for a bar on stderr, or
    f(t, t_final) (return False to abort); called every ``progress_every`` steps.
    ``inputs``: a :class:`flexmex.runtime.inputs.InputSchedule` (open-loop inputs, added to the law's:
    u = law(t, x) + table(t)); its rules for each method are those of :mod:`flexmex.runtime.inputs`.

    Work is bounded before anything runs: RK4 and CVODES refuse more than ``max_steps``
    steps of dt (UsageError naming the limit; DP5 and CVODES stop at ``max_steps``
    integrator steps), every method more than ``max_samples`` samples.  A run that stops
    early raises :class:`SimulationError` with the samples so far and the time and state
    reached (``t_fail``, ``x_fail``).
    """
    if not isinstance(model, LoadedModel):
        raise UsageError("simulate: model must be a flexmex.runtime.model.LoadedModel (flexmex.runtime.model.load(name))")
    run, _ = _bind(model)
    x0 = np.ascontiguousarray(x0, float).reshape(-1)
    if x0.size != model.nx or not np.all(np.isfinite(x0)):
        raise UsageError(f"{model.name}: x0 must have {model.nx} finite entries")
    t_final, t0 = _num("t_final", t_final), _num("t0", t0)
    if not t_final > t0:
        raise UsageError(f"t_final must exceed t0 (got t_final={t_final}, t0={t0})")
    max_steps, max_samples = int(max_steps), int(max_samples)
    if max_steps < 1 or max_samples < 2:
        raise UsageError(f"max_steps must be >= 1 and max_samples >= 2 (got {max_steps}, {max_samples})")
    n_dev = len(model.devices)
    naux = AUX_BASE + 2 * n_dev
    method = {"rk4": "rk4", "dp54": "dp54", "dp5": "dp54", "dopri5": "dp54", "cvodes": "cvodes"}.get(str(method).lower())
    if method is None:
        raise UsageError("method must be 'rk4', 'dp54' or 'cvodes'")
    dp5o = np.zeros(6)
    if method in ("rk4", "cvodes"):
        if method == "rk4" and (rtol is not None or atol is not None):
            raise UsageError("rtol/atol are for method='dp54' or 'cvodes'; RK4 takes dt")
        if method == "cvodes" and str((law_params or {}).get("hold", "step")) != "step":
            raise UsageError("hold: with method='cvodes' the law is sampled every dt and held (hold='step'); "
                             f"hold={(law_params or {})['hold']!r} does not apply")
        if method == "cvodes":
            dp5o[:] = [*_tolerances(rtol, atol), 0.0, 0.0, 0.0, float(max_steps)]
        dt = 0.01 if dt is None else _num("dt", dt)
        if not dt > 0:
            raise UsageError(f"dt = {dt:g}: the step must be positive")
        ratio = (t_final - t0) / dt
        if not ratio <= max_steps + 0.5:
            raise UsageError(f"t_final - t0 = {t_final - t0:g} s at dt = {dt:g} s is {ratio:.4g} steps, more than "
                             f"the limit max_steps = {max_steps} (flexmex simulate --max-steps N lifts it)")
        nsteps = int(round(ratio))
        if nsteps < 1 or abs(nsteps * dt - (t_final - t0)) > 1e-9 * max(1.0, t_final - t0):
            raise UsageError(f"t_final - t0 = {t_final - t0} is not a whole number of steps dt = {dt}")
        if t_out is None:
            every = max(1, -(-nsteps // 5000))
            while nsteps % every:
                every += 1
        else:
            ta = _times(t_out)
            if ta.size == 1:
                r = float(ta[0]) / dt
                every = int(round(r))
                if every < 1 or abs(every - r) > 1e-6:
                    raise UsageError(f"t_out = {float(ta[0])} is not a positive multiple of dt = {dt}")
            else:
                d = np.diff(ta)
                r = d[0] / dt if d.size else 0
                every = int(round(r))
                if (every < 1 or np.any(np.abs(d / dt - every) > 1e-6) or abs(ta[0] - t0) > 1e-9
                        or abs(ta[-1] - t_final) > 1e-9 * max(1.0, t_final)):
                    raise UsageError("with RK4, t_out must be equally spaced multiples of dt from t0 to t_final "
                                     "(or give a sample interval); use method='dp54' for arbitrary times")
            if every > nsteps:
                raise UsageError(f"t_out = {every * dt:g} s is longer than t_final - t0 = {t_final - t0:g} s")
            if nsteps % every:
                raise UsageError(f"t_out = {every * dt:g} s ({every} steps of dt = {dt:g} s) does not divide "
                                 f"t_final - t0 = {t_final - t0:g} s ({nsteps} steps)")
        rows = nsteps // every + 1
        tout = np.zeros(1)
        nt = 0
        pe = progress_every or max(every, (max(nsteps // 100, 1) // every) * every)
    else:
        if dt is not None:
            raise UsageError("dt is for method='rk4' or 'cvodes'; DP5 takes rtol/atol")
        dp5o[:] = [*_tolerances(rtol, atol), 0.0, 0.0, 0.0, float(max_steps)]
        if t_out is None:
            tout = np.linspace(t0, t_final, 1001)
        else:
            ta = _times(t_out)
            if ta.size == 1:
                if not ta[0] > 0:
                    raise UsageError("the sample interval t_out must be positive")
                if not (t_final - t0) / ta[0] < max_samples:
                    raise UsageError(f"t_out = {ta[0]:g} s over t_final - t0 = {t_final - t0:g} s is "
                                     f"{(t_final - t0) / ta[0]:.4g} samples, more than the limit max_samples = "
                                     f"{max_samples} (flexmex simulate --max-samples N lifts it)")
                m = int(round((t_final - t0) / ta[0]))
                tout = t0 + ta[0] * np.arange(m + 1)
                if tout[-1] < t_final - 1e-9:
                    tout = np.append(tout, t_final)
                tout[-1] = min(tout[-1], t_final)
            else:
                tout = ta
            if np.any(np.diff(tout) < 0) or tout[0] < t0 or not np.all(np.isfinite(tout)):
                raise UsageError("t_out must be finite, non-decreasing and >= t0")
        tout = np.ascontiguousarray(tout, float)
        rows = nt = tout.size
        nsteps, every = 0, 0
        dt = 0.0
        pe = progress_every or max(1, nt // 100)
    if rows > max_samples:
        raise UsageError(f"{rows} samples, more than the limit max_samples = {max_samples} (choose a longer "
                         f"sample interval t_out; flexmex simulate --max-samples N lifts the limit)")
    notes: list = []
    if inputs is not None:
        from . import inputs as inmod

        inputs = inmod.for_run(inputs, method, dt if method != "dp54" else None, t0, t_final,
                               str((law_params or {}).get("hold", "step" if method == "cvodes" else "stage")))
        notes = list(inputs.notes)
    pk = pack_law(model, law, law_params, x0, fast=fast, inputs=inputs, servo=_servo)
    nxa = model.nx + 1
    T = np.full(rows, np.nan)                 # rows the run did not store keep NaN
    X = np.zeros((rows, nxa))
    U = np.zeros((rows, max(model.nu, 1)))
    Y = np.zeros((rows, max(model.ny, 1)))
    TV = np.zeros((rows, 2))
    AUX = np.zeros((rows, naux))
    stats = np.zeros(18)                      # 12, and 6 servo counters (driver.c fx_drv_run)
    prog = _Progress(progress, t0, t_final, label or f"{model.name}/{law}")
    cb = PROGRESS_FN(prog) if progress else PROGRESS_FN()
    wall = time.perf_counter()
    cv_msg = ""
    if method == "cvodes":
        rc, cv_msg = _run_cvodes(model, pk, x0, t0, dt, nsteps, every, dp5o, T, X, U, Y, TV, AUX,
                                 prog if progress else None, int(pe), stats)
    else:
        work = np.zeros(model._drv_work[1])
        rc = run(_p(model.params), _p(pk.I_body), _p(pk.cl), _pi(pk.ip), _p(pk.dp), 0 if method == "rk4" else 1,
                 t0, dt, nsteps, every, _p(dp5o), _p(tout), nt, _p(x0), _p(T), _p(X), _p(U), _p(Y), _p(TV),
                 _p(AUX), naux, cb, int(pe), _p(stats), _p(work), work.size)
    wall = time.perf_counter() - wall
    if progress and rc == 0:
        prog.done()
    elif progress and prog.tty:
        sys.stderr.write("\n")
    n = int(stats[8])
    x_fail = t_fail = None
    if rc != 0 and n < rows and stats[11] == 1.0:
        t_fail, x_fail = float(T[n]), X[n, :model.nx].copy()
    while n > 0 and np.isnan(T[n - 1]):        # a row counted but never stored (the step that failed)
        n -= 1
    if rc != 0 and x_fail is None and n > 0:
        t_fail, x_fail = float(T[n - 1]), X[n - 1, :model.nx].copy()
    st = {"method": method, "dt": dt if method != "dp54" else None, "rtol": dp5o[0] if method != "rk4" else None,
          "atol": dp5o[1] if method != "rk4" else None, "steps": int(stats[0]), "accepted": int(stats[1]),
          "rejected": int(stats[2]), "rhs_calls": int(stats[3]), "law_calls": int(stats[4]),
          "t_reached": float(stats[5]), "wall_s": wall, "rc": int(rc),
          "steps_per_s": float(stats[0]) / wall if wall > 0 else float("nan"), "fast_path": bool(stats[10]),
          "notes": notes}
    if _servo is not None:                    # driver.c servo_add's counters
        st["servo_c"] = {"clipped_stages": int(stats[12]), "clipped_steps": int(stats[13]),
                         "first_clip_t_s": None if np.isnan(stats[14]) else float(stats[14]),
                         "peak_servo_torque_Nm": float(stats[15]), "peak_demanded_torque_Nm": float(stats[16]),
                         "servo_evaluations": int(stats[17])}
    res = SimResult(model.name, law, pk.resolved, T[:n].copy(), X[:n, :model.nx].copy(), U[:n, :model.nu].copy(),
                    Y[:n, :model.ny].copy(), X[:n, model.nx].copy(), TV[:n].copy(), AUX[:n].copy(),
                    {"states": list(model.states), "inputs": list(model.inputs), "outputs": list(model.output_names),
                     "velocities": list(model.velocity_names), "aux": _aux_names(n_dev)}, st)
    if prog.error is not None:
        if isinstance(prog.error, KeyboardInterrupt):
            raise prog.error
        raise SimulationError(f"progress callback raised {prog.error!r}", res) from prog.error
    if rc != 0:
        msg = DRV_ERRORS.get(rc, f"code {rc}")
        if rc == -6:
            msg += f" ({LAW_ERRORS.get(int(stats[7]), int(stats[7]))})"
        if rc == -5:
            msg += f" (rhs code {int(stats[6])}: {RHS_ERRORS.get(int(stats[6]), 'error')})"
        if rc == -101:
            msg += f" (law code {int(stats[9])}: {LAW_ERRORS.get(int(stats[9]), '')})"
        if rc == -3:
            msg += f" (max_steps = {max_steps}; flexmex simulate --max-steps N lifts the limit)"
        if rc == -8:
            msg += f": {cv_msg[-600:]}"
        t_stop = float(stats[5]) if t_fail is None else t_fail
        reason = _failure_reason(model, law, pk, rc, msg, x_fail, int(stats[7]))
        res.stats["t_fail"] = t_stop
        raise SimulationError(f"{model.name}/{law}: simulation stopped at t = {t_stop:.6g} s: {reason}", res,
                              t_fail=t_stop, x_fail=x_fail, reason=reason)
    return res


#: what a non-zero code of the generated <name>_rhs means (generated/<name>/<name>.h)
RHS_ERRORS = {1: "non-finite input", 2: "Phi not positive definite"}
#: sigma33 (eq. 280) below this: the cluster is called singular in failure messages
SIGMA33_SINGULAR = 0.05


def cluster_singularity(model: LoadedModel, x, p=None) -> dict | None:
    """For an all-CMG cluster at state ``x``: sigma33 (eq. 280, sqrt(3/N) S_3 / h_swr from the
    singular values S of A_t diag(h_swr), S_3 = 0 for N < 3), S and the singular direction u_3
    (the body direction in which the cluster produces no torque); None for other clusters."""
    if not model.devices or any(d.kind != "cmg" for d in model.devices):
        return None
    x = np.asarray(x, float)
    p = model.params if p is None else p
    _, cl = _cluster_flat(model, x, p)
    delta = np.array([x[model.state_index(f"delta_{d.index}")] for d in model.devices])
    if not np.all(np.isfinite(delta)):
        return None
    _, A_t, _ = lr.axes(cl, delta)
    U, S, _ = np.linalg.svd(A_t * cl.h_swr)
    S = np.concatenate([S, np.zeros(3 - S.size)])
    u3 = U[:, 2] * (1.0 if U[np.argmax(np.abs(U[:, 2])), 2] >= 0 else -1.0)
    hr = math.sqrt(float(cl.h_swr @ cl.h_swr))
    return {"sigma33": math.sqrt(3.0) * float(S[2]) / hr if hr > 0 else 0.0, "S": S.tolist(),
            "u3": u3.tolist(), "delta_deg": np.degrees(delta).tolist()}


def _law_label(law: str, pk: PackedLaw) -> str:
    inv = pk.resolved.get("inverse")
    eq = {"exact": "eq. 247", "pinv": "eq. 248", "sr": "eq. 249", "sda": "eqs. 262-263"}.get(inv)
    cmg = pk.cluster.n and all(int(k) == lr.KIND_CMG for k in pk.cluster.kind)
    steers = cmg and law in ("lyapunov", "torque", "spm")
    return f"the control law {law!r}" + (f" (inverse {inv!r}, {eq})" if steers and eq else "")


def _failure_reason(model: LoadedModel, law: str, pk: PackedLaw, rc: int, msg: str, x_fail, law_code: int) -> str:
    """The cause of a stopped run in words: the law, and the singularity when the CMG cluster
    is singular at the state reached (issue 8: not just 'bad argument' or 'the rhs failed')."""
    sing = None
    if x_fail is not None and rc in (-5, -6, -7, -8):
        try:
            sing = cluster_singularity(model, x_fail)
        except (UsageError, ValueError, np.linalg.LinAlgError):
            sing = None
    what = LAW_ERRORS.get(law_code, f"code {law_code}")
    if sing is None or not sing["sigma33"] < SIGMA33_SINGULAR:
        return f"{_law_label(law, pk)} failed ({what})" if rc == -6 else msg
    where = (f"the CMG cluster is singular there: sigma33 = {sing['sigma33']:.3g} (eq. 280), singular values "
             f"of A_t diag(h_swr) {', '.join(f'{v:.3g}' for v in sing['S'])} N m s, singular direction u3 = "
             f"[{', '.join(f'{round(v, 3) + 0.0:.3f}' for v in sing['u3'])}] (no torque about it), gimbal angles "
             f"[{', '.join(f'{v:.4g}' for v in sing['delta_deg'])}] deg")
    if rc == -6:
        return f"{_law_label(law, pk)} failed ({what}): {where}"
    return f"{_law_label(law, pk)} met a singular CMG cluster and the run failed ({msg}): {where}"
