"""The physical rules on a spacecraft's numbers, stated once.

Both places that accept spacecraft numbers apply these rules: :mod:`derive.spec` on a
spacecraft file (and names the location as ``<file>: <field>``, raising ``SpecError``) and
:meth:`runtime.model.LoadedModel.validate_params` on the run-time parameter vector (names the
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
]

TOL_UNIT = 1e-9        # | |a| - 1 |, and |a_s0 . a_g|
TOL_REL = 1e-9         # |r0| vs length, n.r0 (relative to |r0|), hub symmetry
TOL_TRIANGLE = 1e-12   # principal-moment triangle inequality, relative to I3
TOL_PD = 1e-12         # smallest principal moment must exceed TOL_PD * largest

#: device kinds with a free gimbal (the gimbal-axis inertia is inverted, seed eq. 22)
GIMBALLED = ("gmw", "cmg")
#: the five rotor inertias of a device (seed eqs. 3-4), each >= 0
ROTOR_INERTIAS = ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg")
#: beam properties that must be positive: mass per length, length, bending stiffness
BEAM_POSITIVE = ("rho", "length", "EI")


# ----------------------------------------------------------------------------- scalars

def finite_problem(x) -> str | None:
    """A number must be finite."""
    return None if math.isfinite(float(x)) else f"must be finite, got {x!r}"


def positive_problem(x: float) -> str | None:
    """x > 0 (rho, l, EI of a beam, ...)."""
    return None if float(x) > 0 else f"must be positive, got {float(x)!r}"


def nonnegative_problem(x: float) -> str | None:
    """x >= 0 (rotor inertias)."""
    return None if not float(x) < 0 else f"must be non-negative, got {float(x)!r}"


# ----------------------------------------------------------------------------- hub

def hub_mass_problem(m: float) -> str | None:
    """The hub mass (devices' masses included, seed eq. 2) is positive."""
    return None if float(m) > 0 else f"hub mass must be positive, got {float(m)!r}"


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
    return None if float(I_sw) > 0 else f"wheel spin inertia must be positive (I_sw > 0), got {float(I_sw)!r}"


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
