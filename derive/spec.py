"""Spacecraft description files (TOML) -> frozen dataclasses (docs/INTERFACES.md).

The physical model is K. A. Ford's (AFIT 1997): a rigid hub with a cluster of
momentum-exchange devices (seed Ch. 3, eqs. 1-32) and Euler-Bernoulli beam
appendages (seed Ch. 4, Fig. 3, eq. 118).  All quantities are SI and expressed in
the hub body frame F_b.

File format
-----------
Top level::

    name        = "pyramid4"   # required; ^[a-z][a-z0-9_]*$, <= 32 chars, not a C
                               # keyword (it prefixes the generated C symbols), and
                               # not reserved (c_prefix_problem): no <math.h>/<stddef.h>
                               # name or macro (nan, null, sqrt, m_pi ...), no macro or
                               # identifier of runtime/csrc (nx, np, aug ...), not fx,
                               # fx_*, flexmex, flexmex_*, not read as a number (inf)
    description = "..."        # optional free text

``[hub]`` (required) -- the rigid body INCLUDING the translational (parallel-axis)
contribution of the device masses (seed eq. 2)::

    mass         = 100.0                  # m, kg, > 0
    inertia      = [[Ixx,Ixy,Ixz], ...]   # I, 3x3, kg m^2, about the body origin;
                                          # symmetric (1e-9 rel), positive definite,
                                          # principal moments obey I1 + I2 >= I3
    first_moment = [cx, cy, cz]           # c, kg m (seed eq. 5); [0,0,0] if the
                                          # origin is the mass centre

``[[devices]]`` (optional, any number) -- one table per device::

    name        = "cmg1"        # C identifier (same rule as the top-level name)
    kind        = "cmg"         # "gmw" | "mw" | "cmg"  (seed Sec. 3.3 specialisations)
    spin_axis   = [x, y, z]     # a_s0, unit, spin axis at delta = 0 (seed eq. 25)
    gimbal_axis = [x, y, z]     # a_g, unit, orthogonal to a_s0 (seed Sec. 3.1);
                                # for "mw" the gimbal is locked, a_g still fixes the
                                # transverse directions a_t0 = a_s0 x a_g
    I_sw = 0.05                 # wheel spin-axis inertia, kg m^2, > 0 (seed eq. 3-4)
    I_tw = 0.03                 # wheel transverse inertia, kg m^2, >= 0
    I_sg = 0.0                  # gimbal-frame spin-axis inertia, kg m^2, >= 0
    I_gg = 0.0                  # gimbal-frame gimbal-axis inertia, kg m^2, >= 0
    I_tg = 0.01                 # gimbal-frame transverse inertia, kg m^2, >= 0
    omega_swr = 36.0            # wheel rate relative to the gimbal, rad/s   } exactly
    h_swr     = 1.8             # or relative momentum, kg m^2/s (seed eq.10)} one
                                # (h_swr is stored as omega_swr = h_swr / I_sw)
    delta0_deg = 0.0            # optional initial gimbal angle, degrees (stored in rad)

Gimballed devices ("gmw", "cmg") need I_gg + I_tw > 0 (the gimbal-axis inertia I_g
is inverted in seed eq. 22).  The rotor-inertia triangle inequality is not required
(rotors are idealised).

``[cluster]`` (optional, instead of ``[[devices]]``) -- the compact, table-like form
of the seed's cluster tables: every entry is a list with one element per device and
all lists must have the same length N = len(kind)::

    kind = [...]; names = [...] (optional, default "<kind><j>", j = 1..N)
    spin_axes = [[..],..]; gimbal_axes = [[..],..]
    I_sw = [...]; I_tw = [...]; I_sg = [...]; I_gg = [...]; I_tg = [...]
    omega_swr = [...] or h_swr = [...]; delta0_deg = [...] (optional)

``[[appendages]]`` (optional, any number) -- clamped-free beams (seed Fig. 3, eq. 118,
r = b + (x/l) r0 + v n x r0 / l)::

    name      = "beam1"       # C identifier
    attach    = [x, y, z]     # b, attach point, m
    direction = [x, y, z]     # r0, undeformed beam axis, m; |r0| = length (1e-9 rel)
    normal    = [x, y, z]     # n_hat, unit normal of the bending plane, n.r0 = 0
    rho       = 0.1           # mass per unit length, kg/m, > 0
    length    = 1.0           # l, m, > 0
    EI        = 0.0031935     # bending stiffness, N m^2, > 0
    modes     = 2             # number of assumed modes, integer >= 1

Optional additions per appendage (issue 10; an appendage without them is the seed's uniform
one-plane beam and generates exactly as before)::

    tip_mass    = 0.5                       # kg, > 0: a rigid body at the tip, its mass centre
                                            # at the tip point
    tip_inertia = [[Jxx,Jxy,Jxz], ...]      # 3x3 about the tip point, body axes, kg m^2;
                                            # symmetric, positive SEMI-definite, triangle
                                            # inequality (rules.tip_inertia_problem); needs
                                            # tip_mass; default 0 (a point mass)
    EI_n        = 0.02                      # N m^2, > 0: a second bending plane, displacement
                                            # along n (the first plane bends along
                                            # u = n x r0 / l); needs modes_n
    modes_n     = 2                         # assumed modes of the second plane, integer >= 1
    segments    = [{length = 0.8, rho = 0.3, EI = 40.0, EI_n = 40.0}, ...]
                                            # stepped sections, root to tip, instead of rho and
                                            # EI (and EI_n): lengths > 0 adding up to `length`
                                            # (TOL_REL), rho, EI > 0; EI_n in every segment or
                                            # in none (then with modes_n); at most
                                            # rules.MAX_SEGMENTS segments

The segment boundaries, as fractions of the length, are structure (fixed at generation): the
modal integrals over a segment are transcendental in its end points (the clamped-free shapes
of seed eq. 326), so a run-time boundary would need a quadrature in the generated code.  The
total length l stays a run-time parameter (the segments scale with it), as do every segment's
rho, EI, EI_n and the tip body's mass and inertia.

There is no ``[defaults]`` section: unknown fields anywhere are errors.  Integers are
accepted where floats are expected, booleans never.  Every number has |x| <= 1e12 (SI;
an integer too large for a double is refused as such), and the quantities that must be
positive (mass, I_sw, rho, length, EI) are >= 1e-12 (flexmex.derive.rules.MAG_MAX, MAG_MIN).  A file
is at most FILE_MAX_BYTES (1 MiB).  Size limits (flexmex.derive.rules, shared with the runtime;
``allow_large`` lifts them): at most 16 devices (the runtime's control laws), 32
appendages, 20 modes per appendage, 100 in all.  Device and appendage names are labels
(manifest, equations.md, plots): they never reach the C.  Every violation raises
``SpecError(path, field, rule)``, ``str()`` = ``"<file>: <field>: <rule>"``, where
``field`` is dotted with 0-based indices in file order, e.g. ``devices[2].gimbal_axis``
or ``cluster.I_sw``.  Device and appendage names share one namespace and must be
unique.
"""
from __future__ import annotations

import dataclasses
import hashlib
import os
import json
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import rules
from .rules import GIMBALLED, TOL_REL, TOL_TRIANGLE, TOL_UNIT, mass_centre_inertia_problem  # noqa: F401

__all__ = [
    "SpecError", "Hub", "Device", "Appendage", "Segment", "Spacecraft",
    "load_spacecraft", "validate_file", "spacecraft_from_dict", "DEVICE_KINDS",
]

Vec3 = tuple[float, float, float]
DEVICE_KINDS = ("gmw", "mw", "cmg")

NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
NAME_MAX = 32
C99_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for "
    "goto if inline int long register restrict return short signed sizeof static struct "
    "switch typedef union unsigned void volatile while _Bool _Complex _Imaginary".split()
)
#: keywords of later C standards (C11, C23) that a newer compiler reads as such
C_LATER_KEYWORDS = frozenset("alignas alignof bool constexpr false nullptr static_assert thread_local true "
                             "typeof typeof_unqual".split())

# The spacecraft name reaches C (the device and appendage names do not: they are labels in the
# manifest, equations.md and the plots).  The generated symbols are <name>_<suffix> and
# <NAME>_<SUFFIX>, and the runtime compiles the driver with -DFX_NAME=<name> -DFX_UPPER=<NAME>,
# which the preprocessor expands before pasting: a name whose upper-case form is an object-like
# macro (NAN from <math.h>, NULL from <stddef.h>, NX of runtime/csrc/driver.c), or whose
# <name>_<suffix> is a runtime identifier (aug_rhs in driver.c), breaks the build.  Hence:
#: object-like macros of the headers the C includes (<math.h>, <stddef.h>; C99 and common
#: POSIX/SVID extensions), upper case
C_HEADER_MACROS = frozenset(
    "NULL NAN INFINITY HUGE_VAL HUGE_VALF HUGE_VALL FP_NAN FP_INFINITE FP_ZERO FP_SUBNORMAL FP_NORMAL "
    "FP_FAST_FMA FP_FAST_FMAF FP_FAST_FMAL FP_ILOGB0 FP_ILOGBNAN FP_LLOGB0 FP_LLOGBNAN MATH_ERRNO "
    "MATH_ERREXCEPT FP_INT_UPWARD FP_INT_DOWNWARD FP_INT_TOWARDZERO FP_INT_TONEARESTFROMZERO FP_INT_TONEAREST "
    "M_E M_LOG2E M_LOG10E M_LN2 M_LN10 M_PI M_PI_2 M_PI_4 M_1_PI M_2_PI M_2_SQRTPI M_SQRT2 M_SQRT1_2 "
    "MAXFLOAT HUGE DOMAIN SING OVERFLOW UNDERFLOW TLOSS PLOSS X_TLOSS".split())
#: identifiers those headers reserve (types, the lower-case macros, the <math.h> functions)
C_HEADER_NAMES = frozenset(
    "math_errhandling offsetof ptrdiff_t size_t wchar_t max_align_t float_t double_t "
    "fpclassify isfinite isinf isnan isnormal signbit isgreater isgreaterequal isless islessequal "
    "islessgreater isunordered acos asin atan atan2 cos sin tan acosh asinh atanh cosh sinh tanh exp exp2 "
    "expm1 frexp ilogb ldexp log log10 log1p log2 logb modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc "
    "lgamma tgamma ceil floor nearbyint rint lrint llrint round lround llround trunc fmod remainder remquo "
    "copysign nan nextafter nexttoward fdim fmax fmin fma j0 j1 jn y0 y1 yn gamma".split())
#: macros and identifiers of the runtime's C (runtime/csrc) the name would collide with
#: (tests/test_hostile_inputs.py recomputes this set from the sources)
RUNTIME_C_NAMES = frozenset(
    "nx nu np nv ny nwork npd nxa aux_base cl_stride ctx_d dwork_d ywork_d drv_eabort drv_ealloc drv_esetup "
    "fam_none fam_torque vsrc_omega vsrc_omega_swr aug fake rc drv_vbar rk4_x".split())
#: prefixes of the runtime's own C symbols and macros (fx_*, FX_*, FLEXMEX_*_H)
RUNTIME_C_PREFIXES = ("fx", "flexmex")
#: words Python and most tools read as numbers
NUMBER_WORDS = frozenset({"inf", "infinity", "nan"})

#: the largest spacecraft file read (the reference files are < 10 kB)
FILE_MAX_BYTES = 1 << 20

# The numeric (physical) rules and their tolerances TOL_UNIT, TOL_REL, TOL_TRIANGLE live in
# flexmex.derive.rules, shared with the run-time parameter check (flexmex.runtime.model.validate_params);
# this module adds the file's own rules (types, fields, names) and the field names.


class SpecError(Exception):
    """A spacecraft file breaks a rule: ``str()`` is ``"<file>: <field>: <rule>"``."""

    def __init__(self, path: Any, field: str, rule: str):
        self.path, self.field, self.rule = str(path), field, rule
        super().__init__(f"{self.path}: {field}: {rule}")


@dataclass(frozen=True)
class Hub:
    mass: float                                   # kg
    inertia: tuple[Vec3, Vec3, Vec3]              # kg m^2 about the body origin
    first_moment: Vec3                            # c, kg m


@dataclass(frozen=True)
class Device:
    name: str
    kind: str                                     # 'gmw' | 'mw' | 'cmg'
    spin_axis: Vec3                               # a_s0 (delta = 0)
    gimbal_axis: Vec3                             # a_g
    I_sw: float
    I_tw: float
    I_sg: float
    I_gg: float
    I_tg: float
    omega_swr: float                              # rad/s, h_swr = I_sw * omega_swr
    delta0: float                                 # rad


@dataclass(frozen=True)
class Segment:
    """One stepped section of an appendage (root to tip)."""
    length: float                                 # m
    rho: float                                    # kg/m
    EI: float                                     # N m^2, bending along u = n x r0 / l
    EI_n: float | None = None                     # N m^2, bending along n (second plane) or None


@dataclass(frozen=True)
class Appendage:
    name: str
    attach: Vec3                                  # b, m
    direction: Vec3                               # r0, m
    normal: Vec3                                  # n_hat
    rho: float | None                             # kg/m (None: given per segment)
    length: float                                 # m
    EI: float | None                              # N m^2 (None: given per segment)
    modes: int
    tip_mass: float | None = None                 # kg; None: no tip body
    tip_inertia: tuple[Vec3, Vec3, Vec3] | None = None   # kg m^2 about the tip point, body axes
    EI_n: float | None = None                     # N m^2, second plane of a uniform beam
    modes_n: int = 0                              # assumed modes of the second plane (0: none)
    segments: tuple[Segment, ...] = ()            # stepped sections (empty: uniform)

    @property
    def two_plane(self) -> bool:
        return self.modes_n > 0

    @property
    def plain(self) -> bool:
        """The seed's uniform one-plane beam (none of the issue-10 additions)."""
        return self.tip_mass is None and not self.two_plane and not self.segments


@dataclass(frozen=True)
class Spacecraft:
    name: str
    description: str
    hub: Hub
    devices: tuple[Device, ...]
    appendages: tuple[Appendage, ...]
    source: str
    sha256: str

    def with_modes(self, n: int) -> "Spacecraft":
        """Copy with every appendage keeping ``n`` assumed modes."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise SpecError(self.source, "modes", f"mode count must be an integer >= 1, got {n!r}")
        apps = tuple(dataclasses.replace(a, modes=n, modes_n=n if a.modes_n else 0) for a in self.appendages)
        return dataclasses.replace(self, appendages=apps)


# ----------------------------------------------------------------------------- helpers

_MISSING = object()


def _sub(field: str, key: str) -> str:
    return f"{field}.{key}" if field else key


def _check_keys(path, obj, field: str, required, optional=()) -> None:
    if not isinstance(obj, dict):
        raise SpecError(path, field or "(top level)", "must be a table")
    allowed = tuple(required) + tuple(optional)
    for k in obj:
        if k not in allowed:
            raise SpecError(path, _sub(field, k), f"unknown field (allowed: {', '.join(allowed)})")
    for k in required:
        if k not in obj:
            raise SpecError(path, _sub(field, k), "missing required field")


def _number(path, field: str, v) -> float:
    if isinstance(v, bool):
        raise SpecError(path, field, "must be a number, not a boolean")
    if not isinstance(v, (int, float)):
        raise SpecError(path, field, f"must be a number, got {type(v).__name__}")
    _rule(path, field, rules.finite_problem(v))
    _rule(path, field, rules.magnitude_problem(v))
    return float(v)


def _rule(path, field: str, problem: str | None) -> None:
    """Raise SpecError(path, field, problem) if a flexmex.derive.rules rule reported a problem."""
    if problem:
        raise SpecError(path, field, problem)


def _positive(path, field, v) -> float:
    x = _number(path, field, v)
    _rule(path, field, rules.positive_problem(x))
    return x


def _nonnegative(path, field, v) -> float:
    x = _number(path, field, v)
    _rule(path, field, rules.nonnegative_problem(x))
    return x


def _vec3(path, field, v) -> Vec3:
    if not isinstance(v, list) or len(v) != 3:
        n = len(v) if isinstance(v, list) else type(v).__name__
        raise SpecError(path, field, f"must be a vector of length 3 (list of 3 numbers), got {n}")
    return tuple(_number(path, f"{field}[{i}]", x) for i, x in enumerate(v))  # type: ignore[return-value]


def _unit(path, field, v, symbol: str = "a") -> Vec3:
    a = _vec3(path, field, v)
    _rule(path, field, rules.unit_vector_problem(a, symbol))
    return a


def _string(path, field, v) -> str:
    if not isinstance(v, str):
        raise SpecError(path, field, f"must be a string, got {type(v).__name__}")
    return v


def _cname(path, field, v) -> str:
    s = _string(path, field, v)
    if not NAME_RE.match(s):
        raise SpecError(path, field, f"{s!r} is not a lower-case C identifier (^[a-z][a-z0-9_]*$)")
    if len(s) > NAME_MAX:
        raise SpecError(path, field, f"{s!r} is too long ({len(s)} > {NAME_MAX} characters)")
    if s in C99_KEYWORDS or s in C_LATER_KEYWORDS:
        raise SpecError(path, field, f"{s!r} is a C keyword")
    return s


def c_prefix_problem(name: str) -> str | None:
    """Why ``name`` (a lower-case C identifier) cannot prefix the generated C symbols, or None."""
    if name in NUMBER_WORDS:
        return f"{name!r} reads as a number (float({name!r})); choose another name"
    for p in RUNTIME_C_PREFIXES:
        if name == p or name.startswith(p + "_"):
            return f"{name!r} is reserved: names {p}, {p}_* are the runtime's own C symbols (fx_*, FX_*, FLEXMEX_*)"
    if name.upper() in C_HEADER_MACROS:
        return (f"{name!r} is reserved: its upper-case form {name.upper()} is a macro of <math.h>/<stddef.h>, "
                f"so the generated C (macros {name.upper()}_*) could not compile")
    if name in C_HEADER_NAMES:
        return f"{name!r} is reserved: an identifier of the C library headers the generated code includes"
    if name in RUNTIME_C_NAMES:
        return (f"{name!r} is reserved: it collides with a macro or identifier of the runtime's C "
                f"(runtime/csrc: {name.upper()} or {name}_*)")
    return None


# ----------------------------------------------------------------------------- sections

def _hub(path, h) -> Hub:
    _check_keys(path, h, "hub", ("mass", "inertia", "first_moment"))
    mass = _number(path, "hub.mass", h["mass"])
    _rule(path, "hub.mass", rules.hub_mass_problem(mass))
    rows = h["inertia"]
    if not isinstance(rows, list) or len(rows) != 3:
        raise SpecError(path, "hub.inertia", "must be a 3x3 matrix (list of 3 rows of length 3)")
    I = np.array([_vec3(path, f"hub.inertia[{i}]", r) for i, r in enumerate(rows)])
    _rule(path, "hub.inertia", rules.hub_inertia_problem(I))
    I = 0.5 * (I + I.T)
    c = _vec3(path, "hub.first_moment", h["first_moment"])
    _rule(path, "hub.first_moment", rules.mass_centre_inertia_problem(mass, I, np.array(c)))
    return Hub(mass, tuple(tuple(float(x) for x in r) for r in I), c)  # type: ignore[arg-type]


_DEVICE_REQUIRED = ("name", "kind", "spin_axis", "gimbal_axis", "I_sw", "I_tw", "I_sg", "I_gg", "I_tg")
_DEVICE_OPTIONAL = ("omega_swr", "h_swr", "delta0_deg")
# device key -> [cluster] list key
_CLUSTER_KEY = {"name": "names", "kind": "kind", "spin_axis": "spin_axes", "gimbal_axis": "gimbal_axes",
                **{k: k for k in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg", "omega_swr", "h_swr", "delta0_deg")}}


def _device(path, d: dict, fname: Callable[[str], str]) -> Device:
    """One device from a dict with [[devices]] keys; ``fname(key)`` names the field."""
    kind = _string(path, fname("kind"), d["kind"])
    if kind not in DEVICE_KINDS:
        raise SpecError(path, fname("kind"), f"unknown device kind {kind!r} (allowed: {', '.join(DEVICE_KINDS)})")
    name = _cname(path, fname("name"), d["name"])
    a_s = _unit(path, fname("spin_axis"), d["spin_axis"])
    a_g = _unit(path, fname("gimbal_axis"), d["gimbal_axis"])
    _rule(path, fname("gimbal_axis"), rules.spin_gimbal_orthogonal_problem(a_s, a_g))
    inert = {k: _nonnegative(path, fname(k), d[k]) for k in rules.ROTOR_INERTIAS}
    _rule(path, fname("I_sw"), rules.spin_inertia_problem(inert["I_sw"]))
    _rule(path, fname("I_gg"), rules.gimbal_inertia_problem(kind, inert["I_gg"], inert["I_tw"]))
    has_w, has_h = d.get("omega_swr", _MISSING) is not _MISSING, d.get("h_swr", _MISSING) is not _MISSING
    if has_w and has_h:
        raise SpecError(path, fname("h_swr"), "give exactly one of omega_swr or h_swr, not both")
    if not (has_w or has_h):
        raise SpecError(path, fname("omega_swr"),
                        "missing required field: give exactly one of omega_swr (rad/s) or h_swr (kg m^2/s)")
    if has_w:
        omega = _number(path, fname("omega_swr"), d["omega_swr"])
    else:
        omega = _number(path, fname("h_swr"), d["h_swr"]) / inert["I_sw"]
        _rule(path, fname("h_swr"), rules.magnitude_problem(omega) and
              f"h_swr / I_sw = omega_swr = {omega:.6g} rad/s is beyond the limit {rules.MAG_MAX:g}")
    delta0 = math.radians(_number(path, fname("delta0_deg"), d.get("delta0_deg", 0.0)))
    return Device(name, kind, a_s, a_g, inert["I_sw"], inert["I_tw"], inert["I_sg"], inert["I_gg"],
                  inert["I_tg"], omega, delta0)


def _devices(path, items) -> list[Device]:
    if not isinstance(items, list):
        raise SpecError(path, "devices", "must be an array of tables ([[devices]])")
    out = []
    for j, d in enumerate(items):
        field = f"devices[{j}]"
        _check_keys(path, d, field, _DEVICE_REQUIRED, _DEVICE_OPTIONAL)
        out.append(_device(path, d, lambda k, f=field: f"{f}.{k}"))
    return out


def _cluster(path, c) -> list[Device]:
    req = tuple(_CLUSTER_KEY[k] for k in _DEVICE_REQUIRED if k != "name")
    opt = ("names",) + tuple(_CLUSTER_KEY[k] for k in _DEVICE_OPTIONAL)
    _check_keys(path, c, "cluster", req, opt)
    for k, v in c.items():
        if not isinstance(v, list):
            raise SpecError(path, f"cluster.{k}", "must be a list with one entry per device")
    n = len(c["kind"])
    if n == 0:
        raise SpecError(path, "cluster.kind", "must list at least one device")
    for k, v in c.items():
        if len(v) != n:
            raise SpecError(path, f"cluster.{k}",
                            f"list length {len(v)} does not match the {n} devices of cluster.kind")
    names = c.get("names") or [f"{k}{j + 1}" if isinstance(k, str) else k for j, k in enumerate(c["kind"])]
    out = []
    for j in range(n):
        d = {dk: (names[j] if ck == "names" else c[ck][j]) for dk, ck in _CLUSTER_KEY.items()
             if ck == "names" or ck in c}
        out.append(_device(path, d, lambda k, j=j: f"cluster.{_CLUSTER_KEY[k]}[{j}]"))
    return out


_APPENDAGE_KEYS = ("name", "attach", "direction", "normal", "rho", "length", "EI", "modes")
_APPENDAGE_OPTIONAL = ("tip_mass", "tip_inertia", "EI_n", "modes_n", "segments")


def _mode_count(path, field, modes) -> int:
    if isinstance(modes, bool) or not isinstance(modes, int):
        raise SpecError(path, field, f"must be an integer, got {type(modes).__name__}")
    if modes < 1:
        raise SpecError(path, field, f"must be an integer >= 1, got {modes}")
    return modes


def _segments(path, f, items, length) -> tuple[Segment, ...]:
    field = f"{f}.segments"
    if not isinstance(items, list) or not items:
        raise SpecError(path, field, "must be a non-empty array of tables [{length, rho, EI[, EI_n]}, ...]")
    if len(items) > rules.MAX_SEGMENTS:
        raise SpecError(path, field, f"{len(items)} segments, more than the limit {rules.MAX_SEGMENTS}")
    out = []
    for s_idx, seg in enumerate(items):
        sf = f"{field}[{s_idx}]"
        _check_keys(path, seg, sf, ("length", "rho", "EI"), ("EI_n",))
        ls = _positive(path, f"{sf}.length", seg["length"])
        rho = _positive(path, f"{sf}.rho", seg["rho"])
        EI = _positive(path, f"{sf}.EI", seg["EI"])
        EI_n = _positive(path, f"{sf}.EI_n", seg["EI_n"]) if "EI_n" in seg else None
        out.append(Segment(ls, rho, EI, EI_n))
    with_n = [sg.EI_n is not None for sg in out]
    if any(with_n) and not all(with_n):
        k = with_n.index(False)
        raise SpecError(path, f"{field}[{k}].EI_n", "give EI_n in every segment or in none (the second "
                                                  "bending plane runs the whole length)")
    _rule(path, field, rules.segment_lengths_problem([sg.length for sg in out], length))
    return tuple(out)


def _appendages(path, items) -> list[Appendage]:
    if not isinstance(items, list):
        raise SpecError(path, "appendages", "must be an array of tables ([[appendages]])")
    out = []
    for k, a in enumerate(items):
        f = f"appendages[{k}]"
        stepped = isinstance(a, dict) and "segments" in a
        if stepped:
            for key in ("rho", "EI", "EI_n"):
                if key in a:
                    raise SpecError(path, f"{f}.{key}", f"give {key} per segment when segments are given "
                                                        f"(segments = [{{length, rho, EI, EI_n}}, ...])")
            _check_keys(path, a, f, tuple(k_ for k_ in _APPENDAGE_KEYS if k_ not in ("rho", "EI")),
                        _APPENDAGE_OPTIONAL)
        else:
            _check_keys(path, a, f, _APPENDAGE_KEYS, _APPENDAGE_OPTIONAL)
        name = _cname(path, f"{f}.name", a["name"])
        b = _vec3(path, f"{f}.attach", a["attach"])
        r0 = _vec3(path, f"{f}.direction", a["direction"])
        n = _unit(path, f"{f}.normal", a["normal"], "n")
        length = _positive(path, f"{f}.length", a["length"])
        if stepped:
            rho = EI = None
        else:
            rho = _positive(path, f"{f}.rho", a["rho"])
            EI = _positive(path, f"{f}.EI", a["EI"])
        modes = _mode_count(path, f"{f}.modes", a["modes"])
        _rule(path, f"{f}.direction", rules.beam_length_problem(r0, length))
        _rule(path, f"{f}.normal", rules.beam_normal_problem(n, r0))
        extra: dict = {}
        if "tip_inertia" in a and "tip_mass" not in a:
            raise SpecError(path, f"{f}.tip_mass", "missing: tip_inertia needs the tip body's tip_mass (kg)")
        if "tip_mass" in a:
            extra["tip_mass"] = _number(path, f"{f}.tip_mass", a["tip_mass"])
            _rule(path, f"{f}.tip_mass", rules.tip_mass_problem(extra["tip_mass"]))
            J = ((0.0, 0.0, 0.0),) * 3
            if "tip_inertia" in a:
                rows = a["tip_inertia"]
                if not isinstance(rows, list) or len(rows) != 3:
                    raise SpecError(path, f"{f}.tip_inertia", "must be a 3x3 matrix (list of 3 rows of length 3)")
                Jm = np.array([_vec3(path, f"{f}.tip_inertia[{i}]", r) for i, r in enumerate(rows)])
                _rule(path, f"{f}.tip_inertia", rules.tip_inertia_problem(Jm))
                Jm = 0.5 * (Jm + Jm.T)
                J = tuple(tuple(float(x) + 0.0 for x in r) for r in Jm)
            extra["tip_inertia"] = J
        segs = _segments(path, f, a["segments"], length) if stepped else ()
        has_n = ("EI_n" in a) or any(sg.EI_n is not None for sg in segs)
        if has_n and "modes_n" not in a:
            raise SpecError(path, f"{f}.modes_n", "missing: a second bending plane (EI_n) needs its modes_n")
        if "modes_n" in a and not has_n:
            raise SpecError(path, f"{f}.EI_n", "missing: modes_n needs the second plane's stiffness EI_n "
                                               "(in every segment when segments are given)")
        if has_n:
            extra["modes_n"] = _mode_count(path, f"{f}.modes_n", a["modes_n"])
            if "EI_n" in a:
                extra["EI_n"] = _positive(path, f"{f}.EI_n", a["EI_n"])
        if segs:
            extra["segments"] = segs
        out.append(Appendage(name, b, r0, n, rho, length, EI, modes, **extra))
    return out


# ----------------------------------------------------------------------------- public API

def _check_sizes(path, sc: "Spacecraft", allow_large: bool, devices_field: str, modes_field=None) -> None:
    """The size limits of flexmex.derive.rules (shared with the runtime), as SpecError."""
    probs = rules.size_problems(len(sc.devices), [a.modes + a.modes_n for a in sc.appendages],
                                allow_large=allow_large)
    if probs:
        what, rule = probs[0]
        field = {"devices": devices_field}.get(what, what)
        if modes_field and "modes" in rule:
            field = modes_field
        raise SpecError(path, field, rule)


def spacecraft_from_dict(data: dict, path, *, sha256: str | None = None, allow_large: bool = False) -> Spacecraft:
    """Validate parsed TOML ``data`` (as from ``tomllib``) and build a Spacecraft.

    ``path`` is used in error messages and stored as ``source``.  ``sha256`` defaults
    to the hash of the canonical JSON of ``data`` (load_spacecraft passes the hash of
    the file bytes).  ``allow_large`` lifts the size limits of :mod:`flexmex.derive.rules`
    (devices, appendages, modes).
    """
    _check_keys(path, data, "", ("name", "hub"), ("description", "devices", "cluster", "appendages"))
    name = _cname(path, "name", data["name"])
    _rule(path, "name", c_prefix_problem(name))
    description = _string(path, "description", data.get("description", ""))
    hub = _hub(path, data["hub"])
    if "devices" in data and "cluster" in data:
        raise SpecError(path, "cluster", "give either [[devices]] or [cluster], not both")
    devices = _cluster(path, data["cluster"]) if "cluster" in data else _devices(path, data.get("devices", []))
    appendages = _appendages(path, data.get("appendages", []))

    seen: dict[str, str] = {}
    fields = ([f"cluster.names[{j}]" if "cluster" in data else f"devices[{j}].name" for j in range(len(devices))]
              + [f"appendages[{k}].name" for k in range(len(appendages))])
    for obj, field in zip([*devices, *appendages], fields):
        if obj.name in seen:
            raise SpecError(path, field, f"duplicate name {obj.name!r} (also {seen[obj.name]})")
        seen[obj.name] = field

    if sha256 is None:
        sha256 = hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()
    sc = Spacecraft(name, description, hub, tuple(devices), tuple(appendages), str(path), sha256)
    _check_sizes(path, sc, allow_large, "cluster.kind" if "cluster" in data else "devices")
    return sc


def load_spacecraft(path, modes_override: int | None = None, *, allow_large: bool = False) -> Spacecraft:
    """Read and validate a spacecraft TOML file; ``modes_override`` replaces every
    appendage's mode count.  Files above FILE_MAX_BYTES are refused unread;
    ``allow_large`` lifts the size limits of :mod:`flexmex.derive.rules` (devices, appendages, modes)."""
    try:
        if os.path.exists(path) and not os.path.isfile(path):      # a FIFO or a device would block or never end
            raise SpecError(path, "(file)", "not a regular file (a spacecraft file is a TOML text file)")
        with open(path, "rb") as fh:
            raw = fh.read(FILE_MAX_BYTES + 1)
    except OSError as e:
        raise SpecError(path, "(file)", f"cannot read file: {e.strerror or e}") from None
    if len(raw) > FILE_MAX_BYTES:
        raise SpecError(path, "(file)", f"larger than the limit of {FILE_MAX_BYTES} bytes (1 MiB) for a "
                                        f"spacecraft file")
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise SpecError(path, "(toml)", f"invalid TOML: {e}") from None
    except RecursionError:
        raise SpecError(path, "(toml)", "values nested too deeply to parse (a spacecraft file nests at most "
                                        "3 levels: [[devices]], a matrix's rows)") from None
    override = modes_override is not None
    sc = spacecraft_from_dict(data, path, sha256=hashlib.sha256(raw).hexdigest(), allow_large=allow_large or override)
    if override:
        if isinstance(modes_override, bool) or not isinstance(modes_override, int) or modes_override < 1:
            raise SpecError(path, "modes_override", f"mode count must be an integer >= 1, got {modes_override!r}")
        sc = sc.with_modes(modes_override)
        _check_sizes(path, sc, allow_large, "cluster.kind" if "cluster" in data else "devices",
                     modes_field="--modes")
    return sc


def validate_file(path) -> Spacecraft:
    """CLI entry: load and validate ``path`` silently; raises SpecError on any violation."""
    return load_spacecraft(path)
