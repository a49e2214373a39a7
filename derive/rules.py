"""The physical rules on a spacecraft's numbers, stated once.

Both places that accept spacecraft numbers apply these rules: :mod:`flexmex.derive.spec` on a
spacecraft file (and names the location as ``<file>: <field>``, raising ``SpecError``) and
:meth:`flexmex.runtime.model.LoadedModel.validate_params` on the run-time parameter vector (names the
location as ``<model>: <parameter>``, raising ``UsageError``).  Each rule is a pure function
on numbers that returns ``None`` when the rule holds, otherwise the rule in words with the
offending values (no location: the caller adds it).

This module is a leaf: it imports numpy only (no sympy, no other ``derive`` module, no file
handling), so the runtime may import it without pulling in the symbolic side.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = [
    "TOL_UNIT", "TOL_REL", "TOL_TRIANGLE", "TOL_PD",
    "finite_problem", "positive_problem", "nonnegative_problem",
    "hub_mass_problem", "hub_inertia_problem", "mass_centre_inertia_problem",
    "unit_vector_problem", "spin_gimbal_orthogonal_problem",
    "spin_inertia_problem", "gimbal_inertia_problem",
    "beam_length_problem", "beam_normal_problem",
    "GIMBALLED", "ROTOR_INERTIAS", "BEAM_POSITIVE",
    "MAG_MAX", "MAG_MIN", "magnitude_problem",
    "MAX_DEVICES", "MAX_APPENDAGES", "MAX_MODES", "MAX_MODES_TOTAL", "HARD_MAX_DEVICES", "HARD_MAX_APPENDAGES",
    "HARD_MAX_MODES", "HARD_MAX_MODES_TOTAL", "size_problems",
]

TOL_UNIT = 1e-9        # | |a| - 1 |, and |a_s0 . a_g|
TOL_REL = 1e-9         # |r0| vs length, n.r0 (relative to |r0|), hub symmetry
TOL_TRIANGLE = 1e-12   # principal-moment triangle inequality, relative to I3
TOL_PD = 1e-12         # smallest principal moment must exceed TOL_PD * largest

#: every number of a spacecraft (file or run-time parameter, SI units) has |x| <= MAG_MAX, and a
#: quantity that must be positive (a mass, rho, l, EI, I_sw) is >= MAG_MIN: beyond these the
#: equations overflow or lose all digits (1e308 inertia, a subnormal mass) long before any
#: real spacecraft (the largest ever flown: ~4e5 kg, ~1e8 kg m^2; the smallest wheels ~1e-7 kg m^2)
MAG_MAX = 1e12
MAG_MIN = 1e-12

#: Size limits: ONE definition, applied by flexmex.derive.spec to a spacecraft file (derive, generate)
#: and by flexmex.runtime.runs.simulate to a loaded model.  MAX_DEVICES is the capacity of the
#: runtime's control laws (FX_NMAX in runtime/csrc/laws.h, checked when the driver is bound):
#: the model is derived and generated beyond it only with --allow-large, and no flag lets the
#: runtime fly it.  The others bound the work (the derivation and the C grow with the mode
#: count; 3 appendages x 20 modes derive in ~30 s): --allow-large lifts them.
MAX_DEVICES = 16
MAX_APPENDAGES = 32
MAX_MODES = 20             # assumed modes per appendage
MAX_MODES_TOTAL = 100      # assumed modes of all appendages together
#: ceilings that --allow-large does not lift: beyond them the work has no useful bound (and
#: cosh(beta_i l) of the clamped-free shapes overflows a double past mode ~225, seed eq. 326)
HARD_MAX_DEVICES = 256
HARD_MAX_APPENDAGES = 256
HARD_MAX_MODES = 200
HARD_MAX_MODES_TOTAL = 1000

#: device kinds with a free gimbal (the gimbal-axis inertia is inverted, seed eq. 22)
GIMBALLED = ("gmw", "cmg")
#: the five rotor inertias of a device (seed eqs. 3-4), each >= 0
ROTOR_INERTIAS = ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg")
#: beam properties that must be positive: mass per length, length, bending stiffness
BEAM_POSITIVE = ("rho", "length", "EI")


# ----------------------------------------------------------------------------- scalars

def finite_problem(x) -> str | None:
    """A number must be finite (an integer too large for a double is not)."""
    try:
        v = float(x)
    except OverflowError:
        return (f"an integer of about {int(x.bit_length() * 0.30103) + 1} digits is too large for a double "
                f"(|x| < 1.8e308)")
    return None if math.isfinite(v) else f"must be finite, got {x!r}"


def magnitude_problem(x) -> str | None:
    """|x| <= MAG_MAX (a number the equations can carry without overflow)."""
    return None if abs(float(x)) <= MAG_MAX else \
        f"magnitude {float(x):.6g} is beyond the limit {MAG_MAX:g} (SI units: no spacecraft is this large)"


def _tiny(x: float, what: str = "must be") -> str | None:
    return (f"{what} at least {MAG_MIN:g} (got {x!r}: so small a value makes the equations lose "
            f"every digit)") if 0 < x < MAG_MIN else None


def positive_problem(x: float) -> str | None:
    """x >= MAG_MIN > 0 (rho, l, EI of a beam, ...)."""
    x = float(x)
    return (None if x > 0 else f"must be positive, got {x!r}") or _tiny(x)


def nonnegative_problem(x: float) -> str | None:
    """x >= 0 (rotor inertias)."""
    return None if not float(x) < 0 else f"must be non-negative, got {float(x)!r}"


# ----------------------------------------------------------------------------- hub

def hub_mass_problem(m: float) -> str | None:
    """The hub mass (devices' masses included, seed eq. 2) is positive."""
    m = float(m)
    return (None if m > 0 else f"hub mass must be positive, got {m!r}") or _tiny(m, "hub mass must be")


def _principal_problem(lam, what: str) -> str | None:
    """Positive definite and triangle inequality on ascending principal moments ``lam``."""
    if not lam[0] > TOL_PD * abs(lam[2]):
        return f"{what} must be positive definite (principal moments {lam.tolist()})"
    if lam[0] + lam[1] < lam[2] * (1.0 - TOL_TRIANGLE):
        return f"{what} has principal moments {lam.tolist()} breaking the triangle inequality I1 + I2 >= I3"
    return None


def hub_inertia_problem(inertia) -> str | None:
    """The hub inertia about the body origin: symmetric (TOL_REL relative), positive definite,
    principal moments obeying the triangle inequality I1 + I2 >= I3."""
    I = np.asarray(inertia, dtype=float)
    scale = float(np.max(np.abs(I)))
    asym = float(np.max(np.abs(I - I.T)))
    if asym > TOL_REL * scale:
        return f"hub inertia must be symmetric (max |I - I^T| = {asym:.3g}, tolerance {TOL_REL:g} relative)"
    return _principal_problem(np.linalg.eigvalsh(0.5 * (I + I.T)), "hub inertia")


def mass_centre_inertia_problem(mass: float, inertia, first_moment) -> str | None:
    """Why (mass, inertia about the origin, first moment) is not a physical body, or None.

    The inertia about the mass centre, I_c = I - (|c|^2 1 - c c^T)/m (parallel-axis theorem),
    must itself be positive definite and obey the triangle inequality; otherwise Phi is not
    positive definite at rest.  ``inertia`` is assumed to pass :func:`hub_inertia_problem`.
    """
    I = np.asarray(inertia, dtype=float)
    c = np.asarray(first_moment, dtype=float)
    Ic = I - (float(c @ c) * np.eye(3) - np.outer(c, c)) / mass
    lam = np.linalg.eigvalsh(0.5 * (Ic + Ic.T))
    scale = float(np.max(np.abs(np.linalg.eigvalsh(I))))
    if not lam[0] > TOL_PD * scale:
        return (f"with this first moment c = {c.tolist()} the inertia about the mass centre, "
                f"I - (|c|^2 1 - c c^T)/m, is not positive definite (principal moments {lam.tolist()})")
    if lam[0] + lam[1] < lam[2] * (1.0 - TOL_TRIANGLE):
        return (f"with this first moment c = {c.tolist()} the inertia about the mass centre has principal "
                f"moments {lam.tolist()} breaking the triangle inequality I1 + I2 >= I3")
    return None


# ----------------------------------------------------------------------------- devices

def unit_vector_problem(a, symbol: str = "a") -> str | None:
    """|a| = 1 within TOL_UNIT (axes and normals are never re-normalised)."""
    norm = float(np.linalg.norm(np.asarray(a, dtype=float)))
    if abs(norm - 1.0) > TOL_UNIT:
        return f"must be a unit vector (|{symbol}| = {norm:.12g}, tolerance {TOL_UNIT:g})"
    return None


def spin_gimbal_orthogonal_problem(spin_axis, gimbal_axis) -> str | None:
    """a_s0 . a_g = 0 within TOL_UNIT (seed Sec. 3.1)."""
    dot = float(np.dot(np.asarray(spin_axis, dtype=float), np.asarray(gimbal_axis, dtype=float)))
    if abs(dot) > TOL_UNIT:
        return f"must be orthogonal to the spin axis (a_s0 . a_g = {dot:.3g}, tolerance {TOL_UNIT:g})"
    return None


def spin_inertia_problem(I_sw: float) -> str | None:
    """The wheel spin inertia is positive (it divides h_swr, seed eq. 10)."""
    x = float(I_sw)
    return (None if x > 0 else f"wheel spin inertia must be positive (I_sw > 0), got {x!r}") or \
        _tiny(x, "wheel spin inertia must be")


def gimbal_inertia_problem(kind: str, I_gg: float, I_tw: float) -> str | None:
    """A gimballed device ("gmw", "cmg") needs I_gg + I_tw > 0 (I_g is inverted, seed eq. 22)."""
    if kind in GIMBALLED and not float(I_gg) + float(I_tw) > 0:
        return (f"gimballed device ({kind}) needs positive gimbal-axis inertia I_gg + I_tw > 0 "
                f"(seed eq. 22), got I_gg = {float(I_gg)!r}, I_tw = {float(I_tw)!r}")
    return None


# ----------------------------------------------------------------------------- appendages

def beam_length_problem(r0, length: float) -> str | None:
    """|r0| = l within TOL_REL relative (seed eq. 118 uses x/l along r0)."""
    r = float(np.linalg.norm(np.asarray(r0, dtype=float)))
    length = float(length)
    if abs(r - length) > TOL_REL * length:
        return (f"length |r0| = {r:.12g} must equal the beam length l = {length:.12g} "
                f"(tolerance {TOL_REL:g} relative)")
    return None


def beam_normal_problem(normal, r0) -> str | None:
    """n . r0 = 0 within TOL_REL |r0| (seed Sec. 4.1)."""
    n, r0 = np.asarray(normal, dtype=float), np.asarray(r0, dtype=float)
    dot = float(n @ r0)
    if abs(dot) > TOL_REL * float(np.linalg.norm(r0)):
        return f"must be orthogonal to the beam direction r0 (n.r0 = {dot:.3g}; seed Sec. 4.1 assumes n.r0 = 0)"
    return None


# ----------------------------------------------------------------------------- sizes

def size_problems(n_devices: int, modes, allow_large: bool = False, runtime: bool = False) -> list[tuple[str, str]]:
    """(what, rule) for every size limit a spacecraft breaks: ``n_devices`` devices and
    appendages with ``modes`` (a list: assumed modes per appendage).  ``allow_large`` lifts
    every limit except, with ``runtime`` (a model to fly), MAX_DEVICES."""
    out: list[tuple[str, str]] = []
    lift = "; --allow-large lifts this limit"
    if n_devices > MAX_DEVICES and not (allow_large and not runtime):
        how = ("no flag lifts it: the runtime's control laws are compiled for at most "
               f"{MAX_DEVICES} devices (FX_NMAX in runtime/csrc/laws.h)") if runtime else \
            (f"the runtime's control laws handle at most {MAX_DEVICES} (FX_NMAX in runtime/csrc/laws.h); "
             "--allow-large generates it anyway, but flexmex simulate cannot fly it")
        out.append(("devices", f"{n_devices} devices, more than {MAX_DEVICES}: {how}"))
    if allow_large:
        hard = "; no flag lifts this ceiling"
        if n_devices > HARD_MAX_DEVICES:
            out.append(("devices", f"{n_devices} devices, more than the ceiling {HARD_MAX_DEVICES}{hard}"))
        if len(modes) > HARD_MAX_APPENDAGES:
            out.append(("appendages", f"{len(modes)} appendages, more than the ceiling {HARD_MAX_APPENDAGES}{hard}"))
        big = [(k, m) for k, m in enumerate(modes) if m > HARD_MAX_MODES]
        if big:
            k, m = big[0]
            out.append((f"appendages[{k}].modes", f"{m} modes, more than the ceiling {HARD_MAX_MODES} per appendage "
                        f"(cosh(beta l) of the shapes overflows a double past mode ~225){hard}"))
        elif sum(modes) > HARD_MAX_MODES_TOTAL:
            out.append(("appendages", f"{sum(modes)} assumed modes in all, more than the ceiling "
                        f"{HARD_MAX_MODES_TOTAL}{hard}"))
        return out
    if len(modes) > MAX_APPENDAGES:
        out.append(("appendages", f"{len(modes)} appendages, more than the limit {MAX_APPENDAGES}{lift}"))
    for k, m in enumerate(modes):
        if m > MAX_MODES:
            out.append((f"appendages[{k}].modes", f"{m} modes, more than the limit {MAX_MODES} per appendage "
                        f"(the derivation and the code grow with the mode count){lift}"))
            break
    total = sum(modes)
    if not out and total > MAX_MODES_TOTAL:
        out.append(("appendages", f"{total} assumed modes in all, more than the limit {MAX_MODES_TOTAL}{lift}"))
    return out
