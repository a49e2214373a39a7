"""Study files (``flexmex sweep STUDY.toml``): parsing and validation.

A study is a TOML file::

    spacecraft = "smallsat_mw"      # a generated name, a generated directory or a spacecraft
                                    # file (configs/x.toml); a path is relative to the study file
    law = "spm"                     # as flexmex simulate --law
    samples = 200                   # Monte Carlo samples per grid point (--samples N overrides)
    seed = 20261217                 # one seed for the whole campaign
    t_final = 600.0                 # s, as flexmex simulate --t-final (default 200)
    method = "rk4"                  # rk4 | dp54 | cvodes (default rk4)
    batch = 10                      # samples per Dask task (default: chosen from the campaign size)

    [law_params]                    # law parameters (vectors as lists), as --set
    t_man = 500.0
    q_f = [1.0, 0.0, 0.0, 0.0]

    [set]                           # initial state, run keys, model parameters, as --set
    dt = 0.01
    t_out = 0.5

    [grid]                          # law (or model) parameters swept, crossed with the dispersions
    k0 = [0.03, 0.05, 0.08]

    [[dispersions]]                 # one parameter or initial condition by its manifest / --set name
    name = "EI_1"
    dist = "normal"                 # normal (sigma) | uniform (low, high) | truncnormal (sigma, low, high)
    sigma = 0.05
    relative = true                 # the offset is a fraction of the nominal value (default false)

    [[dispersions]]                 # a correlated group: the hub inertia J -> R J R^T, R a rotation
    group = "hub_inertia_rotation"  # by a normal rotation vector (sigma_deg per axis): stays physical
    sigma_deg = 0.5

    [[dispersions]]                 # a correlated group: device j's spin and gimbal axes rotated
    group = "device_axes_rotation"  # together (they stay unit and orthogonal)
    device = 1
    sigma_deg = 0.2

    [[dispersions]]                 # a correlated group: a multivariate normal offset
    group = "multivariate_normal"
    names = ["rho_1", "EI_1"]
    cov = [[1e-4, 5e-5], [5e-5, 1e-4]]
    relative = true

Sample ``i`` of a campaign of G grid points is replicate ``r = i // G`` at grid point
``g = i % G`` (the grid in file order, the last key fastest): its random numbers come from
``numpy.random.SeedSequence((seed, r))`` only, so every grid point sees the same dispersed
spacecraft (common random numbers: the grid's effect is not masked by sampling noise), the
results do not depend on the number of workers or the order they run in, and raising
``samples`` extends a campaign without changing the samples already run.

:func:`load_study` reads and checks a file; a bad one is a :class:`StudyError` (one line
naming the file, the field and the rule; exit 2).  The model-dependent checks (names exist,
the nominal sample obeys the parameter rules) are :func:`check_against_model`.
"""
from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import UsageError

DISTS = ("normal", "uniform", "truncnormal")
GROUPS = ("hub_inertia_rotation", "device_axes_rotation", "multivariate_normal")
METHODS = ("rk4", "dp54", "cvodes")
TOP_KEYS = ("description", "spacecraft", "law", "samples", "seed", "t_final", "method", "batch", "max_steps",
            "law_params", "set", "grid", "dispersions")
MAX_SAMPLES = 10_000_000        # per grid point: beyond this a campaign needs a second study file
MAX_GRID_POINTS = 100_000
MAX_BYTES = 1 << 20


class StudyError(UsageError):
    """A bad study file: ``<file>: <field>: <rule>`` (exit 2)."""

    def __init__(self, path, fld: str, rule: str):
        super().__init__(f"study file {path}: {fld}: {rule}")
        self.path, self.field, self.rule = str(path), fld, rule


@dataclass(frozen=True)
class Dispersion:
    """One entry of ``[[dispersions]]``: a single name (``name``, ``dist``) or a group."""
    index: int                        # position in the file (its draws come in this order)
    name: str | None = None
    dist: str | None = None
    sigma: float | None = None
    low: float | None = None
    high: float | None = None
    relative: bool = False
    group: str | None = None
    sigma_deg: float | None = None
    device: int | None = None
    names: tuple = ()
    cov: tuple = ()

    @property
    def targets(self) -> tuple[str, ...]:
        """The names this entry sets (for the groups of a 3-vector: the components)."""
        if self.group == "hub_inertia_rotation":
            return ("I_xx", "I_xy", "I_xz", "I_yy", "I_yz", "I_zz")
        if self.group == "device_axes_rotation":
            j = self.device
            return tuple(f"a_s0_{j}_{a}" for a in "xyz") + tuple(f"a_g_{j}_{a}" for a in "xyz")
        if self.group == "multivariate_normal":
            return tuple(self.names)
        return (self.name,)

    @property
    def label(self) -> str:
        return self.name if self.group is None else (f"{self.group}_{self.device}" if self.device else self.group)

    @property
    def drawn_columns(self) -> tuple[str, ...]:
        """Extra columns of the draw itself (the rotation vector of a rotation group, rad)."""
        if self.group in ("hub_inertia_rotation", "device_axes_rotation"):
            return tuple(f"{self.label}_{a}" for a in "xyz")
        return ()


@dataclass(frozen=True)
class Study:
    path: str                         # the file as given
    spacecraft: str                   # as written in the file
    spacecraft_ref: str               # what flexmex.runtime.model.load takes (a path resolved against the file)
    law: str
    samples: int
    seed: int
    t_final: float
    method: str
    batch: int | None
    max_steps: int
    law_params: dict
    set: dict
    grid: dict                        # name -> tuple of values (file order)
    dispersions: tuple
    description: str = ""
    text: str = field(default="", repr=False)

    @property
    def grid_points(self) -> int:
        n = 1
        for v in self.grid.values():
            n *= len(v)
        return n

    def grid_values(self, g: int) -> dict:
        """The grid point g (the last key varies fastest)."""
        out = {}
        for k in reversed(list(self.grid)):
            vals = self.grid[k]
            out[k] = vals[g % len(vals)]
            g //= len(vals)
        return {k: out[k] for k in self.grid}

    def total(self, samples: int | None = None) -> int:
        return (self.samples if samples is None else samples) * self.grid_points

    def spec(self) -> dict:
        """A plain dict of everything a worker needs (sent to Dask workers; :func:`from_spec`)."""
        return {"path": self.path, "spacecraft": self.spacecraft, "spacecraft_ref": self.spacecraft_ref,
                "law": self.law, "samples": self.samples, "seed": self.seed, "t_final": self.t_final,
                "method": self.method, "batch": self.batch, "max_steps": self.max_steps,
                "law_params": self.law_params, "set": self.set, "grid": {k: list(v) for k, v in self.grid.items()},
                "dispersions": [_disp_dict(d) for d in self.dispersions], "description": self.description}

    def fingerprint_fields(self) -> dict:
        """What makes two studies the same campaign (not ``samples``: more samples extend it;
        not ``batch``: how the work is cut does not change a result)."""
        s = self.spec()
        for k in ("path", "samples", "batch", "description", "spacecraft_ref"):
            s.pop(k)
        return json.loads(json.dumps(s, sort_keys=True))


def _disp_dict(d: Dispersion) -> dict:
    out = {k: getattr(d, k) for k in ("index", "name", "dist", "sigma", "low", "high", "relative", "group",
                                      "sigma_deg", "device")}
    out["names"] = list(d.names)
    out["cov"] = [list(r) for r in d.cov]
    return {k: v for k, v in out.items() if v is not None and v != []}


def from_spec(spec: dict) -> Study:
    disps = tuple(Dispersion(**{**d, "names": tuple(d.get("names", ())),
                                "cov": tuple(tuple(r) for r in d.get("cov", ()))}) for d in spec["dispersions"])
    return Study(path=spec["path"], spacecraft=spec["spacecraft"], spacecraft_ref=spec["spacecraft_ref"],
                 law=spec["law"], samples=spec["samples"], seed=spec["seed"], t_final=spec["t_final"],
                 method=spec["method"], batch=spec["batch"], max_steps=spec["max_steps"],
                 law_params=dict(spec["law_params"]), set=dict(spec["set"]),
                 grid={k: tuple(v) for k, v in spec["grid"].items()}, dispersions=disps,
                 description=spec.get("description", ""))


# ============================================================================ parsing

def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _num(path, fld, v, *, positive=False, nonneg=False) -> float:
    if not _is_num(v):
        raise StudyError(path, fld, f"must be a number, got {v!r}")
    x = float(v)
    if not math.isfinite(x):
        raise StudyError(path, fld, f"must be finite, got {v!r}")
    if abs(x) > 1e12:
        raise StudyError(path, fld, f"|{x:g}| exceeds 1e12")
    if positive and not x > 0:
        raise StudyError(path, fld, f"must be positive, got {x:g}")
    if nonneg and not x >= 0:
        raise StudyError(path, fld, f"must be >= 0, got {x:g}")
    return x


def _int(path, fld, v, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise StudyError(path, fld, f"must be an integer, got {v!r}")
    if not lo <= v <= hi:
        raise StudyError(path, fld, f"must be between {lo} and {hi}, got {v}")
    return int(v)


def _value(path, fld, v):
    """A law / --set value: a number, a mode name, or a list of numbers."""
    if _is_num(v):
        return _num(path, fld, v)
    if isinstance(v, str) and v.strip():
        return v.strip()
    if isinstance(v, list) and v and all(_is_num(x) for x in v):
        return [_num(path, f"{fld}[{i}]", x) for i, x in enumerate(v)]
    raise StudyError(path, fld, f"must be a number, a name or a list of numbers, got {v!r}")


def _table(path, data, key) -> dict:
    v = data.get(key, {})
    if not isinstance(v, dict):
        raise StudyError(path, key, "must be a table ([" + key + "])")
    return v


def load_study(path) -> Study:
    """Read and check a study file (everything that does not need the model)."""
    p = Path(path)
    if not p.is_file():
        raise StudyError(path, "(file)", "no such file" if not p.exists() else "not a regular file")
    if p.stat().st_size > MAX_BYTES:
        raise StudyError(path, "(file)", f"larger than {MAX_BYTES} bytes")
    raw = p.read_bytes()
    try:
        text = raw.decode("utf-8")
        data = tomllib.loads(text)
    except UnicodeDecodeError:
        raise StudyError(path, "(file)", "not UTF-8 text") from None
    except tomllib.TOMLDecodeError as e:
        raise StudyError(path, "(syntax)", f"not valid TOML: {e}") from None
    for k in data:
        if k not in TOP_KEYS:
            raise StudyError(path, k, f"unknown key (known: {', '.join(TOP_KEYS)})")
    from .. import sim as simmod

    for k in ("spacecraft", "law"):
        if k not in data:
            raise StudyError(path, k, "required")
        if not isinstance(data[k], str) or not data[k].strip():
            raise StudyError(path, k, f"must be a non-empty string, got {data[k]!r}")
    law = data["law"].strip()
    if law not in simmod.LAWS:
        raise StudyError(path, "law", f"unknown law {law!r} (one of {', '.join(simmod.LAWS)})")
    sc = data["spacecraft"].strip()
    ref = sc
    cand = (p.parent / sc)
    if ("/" in sc or sc.endswith(".toml")) and cand.exists():
        ref = str(cand.resolve())
    if "samples" not in data:
        raise StudyError(path, "samples", "required (samples per grid point)")
    samples = _int(path, "samples", data["samples"], 1, MAX_SAMPLES)
    if "seed" not in data:
        raise StudyError(path, "seed", "required (one integer seed for the campaign)")
    seed = _int(path, "seed", data["seed"], 0, 2**63 - 1)
    t_final = _num(path, "t_final", data.get("t_final", 200.0), positive=True)
    method = data.get("method", "rk4")
    if method not in METHODS:
        raise StudyError(path, "method", f"must be one of {', '.join(METHODS)}, got {method!r}")
    batch = data.get("batch")
    if batch is not None:
        batch = _int(path, "batch", batch, 1, 100_000)
    max_steps = _int(path, "max_steps", data.get("max_steps", simmod.DEFAULT_MAX_STEPS), 1, 10**9)
    desc = data.get("description", "")
    if not isinstance(desc, str):
        raise StudyError(path, "description", "must be a string")
    lp = {k: _value(path, f"law_params.{k}", v) for k, v in _table(path, data, "law_params").items()}
    st = {k: _value(path, f"set.{k}", v) for k, v in _table(path, data, "set").items()}
    for k, v in st.items():
        if isinstance(v, list):
            raise StudyError(path, f"set.{k}", "must be one number (components by name: q0_0, omega0_x, ...)")
    both = set(lp) & set(st)
    if both:
        k = sorted(both)[0]
        raise StudyError(path, f"set.{k}", "given in [law_params] too")
    grid = {}
    for k, v in _table(path, data, "grid").items():
        fld = f"grid.{k}"
        if not isinstance(v, list) or not v:
            raise StudyError(path, fld, "must be a non-empty list of values")
        if all(_is_num(x) for x in v):
            vals = tuple(_num(path, f"{fld}[{i}]", x) for i, x in enumerate(v))
        elif all(isinstance(x, str) and x.strip() for x in v):
            vals = tuple(x.strip() for x in v)
        else:
            raise StudyError(path, fld, "must be all numbers or all names")
        if len(set(vals)) != len(vals):
            raise StudyError(path, fld, "repeats a value")
        if k in lp or k in st:
            raise StudyError(path, fld, "also given a fixed value in [law_params] / [set]")
        grid[k] = vals
    n_grid = 1
    for v in grid.values():
        n_grid *= len(v)
    if n_grid > MAX_GRID_POINTS:
        raise StudyError(path, "grid", f"{n_grid} grid points, more than {MAX_GRID_POINTS}")
    raw_d = data.get("dispersions", [])
    if not isinstance(raw_d, list) or not all(isinstance(d, dict) for d in raw_d):
        raise StudyError(path, "dispersions", "must be an array of tables ([[dispersions]])")
    disps = tuple(_dispersion(path, i, d) for i, d in enumerate(raw_d))
    seen: dict[str, str] = {}
    for d in disps:
        fld = f"dispersions[{d.index}]"
        for t in d.targets:
            if t in seen:
                raise StudyError(path, fld, f"{t} is already dispersed by {seen[t]}")
            if t in grid:
                raise StudyError(path, fld, f"{t} is also a grid key")
            seen[t] = fld
    return Study(path=str(path), spacecraft=sc, spacecraft_ref=ref, law=law, samples=samples, seed=seed,
                 t_final=t_final, method=method, batch=batch, max_steps=max_steps, law_params=lp, set=st,
                 grid=grid, dispersions=disps, description=desc, text=text)


_DISP_KEYS = {"name", "dist", "sigma", "low", "high", "relative", "group", "sigma_deg", "device", "names", "cov"}


def _dispersion(path, i, d: dict) -> Dispersion:
    fld = f"dispersions[{i}]"
    for k in d:
        if k not in _DISP_KEYS:
            raise StudyError(path, f"{fld}.{k}", f"unknown key (known: {', '.join(sorted(_DISP_KEYS))})")
    rel = d.get("relative", False)
    if not isinstance(rel, bool):
        raise StudyError(path, f"{fld}.relative", "must be true or false")

    def only(allowed):
        for k in d:
            if k not in allowed:
                raise StudyError(path, f"{fld}.{k}", f"does not apply here (this entry takes {', '.join(sorted(allowed))})")

    if "group" in d:
        g = d["group"]
        if g not in GROUPS:
            raise StudyError(path, f"{fld}.group", f"must be one of {', '.join(GROUPS)}, got {g!r}")
        if g in ("hub_inertia_rotation", "device_axes_rotation"):
            only({"group", "sigma_deg"} | ({"device"} if g == "device_axes_rotation" else set()))
            if "sigma_deg" not in d:
                raise StudyError(path, f"{fld}.sigma_deg", "required (the rotation's standard deviation per axis, deg)")
            sd = _num(path, f"{fld}.sigma_deg", d["sigma_deg"], positive=True)
            if sd > 30.0:
                raise StudyError(path, f"{fld}.sigma_deg", f"must be at most 30 deg (a small rotation), got {sd:g}")
            dev = None
            if g == "device_axes_rotation":
                if "device" not in d:
                    raise StudyError(path, f"{fld}.device", "required (the device number, 1-based)")
                dev = _int(path, f"{fld}.device", d["device"], 1, 256)
            return Dispersion(index=i, group=g, sigma_deg=sd, device=dev)
        only({"group", "names", "cov", "relative"})
        names = d.get("names")
        if not isinstance(names, list) or not names or not all(isinstance(n, str) and n for n in names):
            raise StudyError(path, f"{fld}.names", "must be a non-empty list of names")
        if len(set(names)) != len(names):
            raise StudyError(path, f"{fld}.names", "repeats a name")
        cov = d.get("cov")
        n = len(names)
        if (not isinstance(cov, list) or len(cov) != n
                or not all(isinstance(r, list) and len(r) == n for r in cov)):
            raise StudyError(path, f"{fld}.cov", f"must be a {n} x {n} matrix (a list of {n} lists of {n} numbers)")
        C = [[_num(path, f"{fld}.cov[{a}][{b}]", cov[a][b]) for b in range(n)] for a in range(n)]
        import numpy as np

        A = np.array(C)
        if np.max(np.abs(A - A.T)) > 1e-12 * max(np.max(np.abs(A)), 1e-300):
            raise StudyError(path, f"{fld}.cov", "must be symmetric")
        lam = np.linalg.eigvalsh(A)
        if not lam[0] >= -1e-12 * max(lam[-1], 0.0) or not lam[-1] > 0:
            raise StudyError(path, f"{fld}.cov", f"must be positive semi-definite and non-zero "
                                                f"(eigenvalues {', '.join(f'{x:.3g}' for x in lam)})")
        return Dispersion(index=i, group=g, names=tuple(names), cov=tuple(tuple(r) for r in C), relative=rel)
    if "name" not in d:
        raise StudyError(path, f"{fld}.name", "required (or a group = ...)")
    name = d["name"]
    if not isinstance(name, str) or not name.strip():
        raise StudyError(path, f"{fld}.name", "must be a non-empty string")
    dist = d.get("dist")
    if dist not in DISTS:
        raise StudyError(path, f"{fld}.dist", f"must be one of {', '.join(DISTS)}, got {dist!r}")
    sigma = low = high = None
    if dist == "normal":
        only({"name", "dist", "sigma", "relative"})
    elif dist == "uniform":
        only({"name", "dist", "low", "high", "relative"})
    else:
        only({"name", "dist", "sigma", "low", "high", "relative"})
    if dist in ("normal", "truncnormal"):
        if "sigma" not in d:
            raise StudyError(path, f"{fld}.sigma", f"required for dist = {dist!r}")
        sigma = _num(path, f"{fld}.sigma", d["sigma"], positive=True)
    if dist in ("uniform", "truncnormal"):
        for k in ("low", "high"):
            if k not in d:
                raise StudyError(path, f"{fld}.{k}", f"required for dist = {dist!r} (the offset's bound"
                                                     f"{', a fraction of the nominal' if rel else ''})")
        low = _num(path, f"{fld}.low", d["low"])
        high = _num(path, f"{fld}.high", d["high"])
        if not low < high:
            raise StudyError(path, f"{fld}.high", f"must exceed low ({low:g}), got {high:g}")
        if dist == "truncnormal" and not (low < 0.0 < high):
            raise StudyError(path, f"{fld}.low", "the truncation interval [low, high] must contain 0 "
                                                 "(the offsets are about the nominal)")
    return Dispersion(index=i, name=name.strip(), dist=dist, sigma=sigma, low=low, high=high, relative=rel)


# ============================================================================ model checks

def nominal_overrides(study: Study) -> dict:
    """The fixed keys of every sample: [set], [law_params] (vectors as given)."""
    return {**study.set, **study.law_params}


def check_against_model(study: Study, model) -> dict:
    """The checks that need the loaded model: every dispersed and grid name is a key of this
    spacecraft and law; the nominal value of each dispersed name (returned: name -> value).
    Raises StudyError naming the field."""
    from .. import sim as simmod
    from ..runkeys import INITIAL_KEYS, RUN_KEYS

    path = study.path
    n_dev = len(model.devices)
    kinds = {d.kind for d in model.devices}
    fixed = nominal_overrides(study)

    def kind_of(name: str, fld: str) -> str:
        if name in model._pidx:
            return "model"
        if name in RUN_KEYS:
            raise StudyError(path, fld, f"{name} is a run key (the integration), not a parameter to disperse")
        base = name.rpartition("_")[0]
        if base in INITIAL_KEYS:
            return "initial"
        try:
            simmod.normalize_law_params({name: 0.0}, n_dev, study.law, kinds)
        except UsageError as e:
            raise StudyError(path, fld, f"{name!r} is not a model parameter, initial condition or law parameter "
                                        f"of {model.name} / {study.law} ({e}; 'flexmex simulate {model.name} "
                                        f"--list' lists them)") from None
        return "law"

    for k in study.grid:
        kind_of(k, f"grid.{k}")
    nominal: dict = {}
    for d in study.dispersions:
        fld = f"dispersions[{d.index}]"
        if d.group == "device_axes_rotation" and not 1 <= d.device <= n_dev:
            raise StudyError(path, f"{fld}.device", f"{model.name} has {n_dev} devices, no device {d.device}")
        for t in d.targets:
            kind = kind_of(t, f"{fld}.name" if d.group is None else f"{fld}.names" if d.names else f"{fld}.group")
            if t in fixed and not isinstance(fixed[t], (int, float)):
                raise StudyError(path, fld, f"{t} is fixed to {fixed[t]!r}, not a number")
            if t in fixed:
                nominal[t] = float(fixed[t])
            elif kind == "model":
                nominal[t] = float(model.default_params[model._pidx[t]])
            elif kind == "initial":
                nominal[t] = _initial_default(model, t)
            else:
                raise StudyError(path, fld, f"law parameter {t}: give its nominal value in [law_params]")
            if d.relative and nominal[t] == 0.0:
                raise StudyError(path, f"{fld}.relative", f"the nominal value of {t} is 0: a relative "
                                                          f"dispersion of it is always 0 (make it absolute)")
    return nominal


def _initial_default(model, key: str) -> float:
    from ..runkeys import Q0_EQ336

    base, _, suf = key.rpartition("_")
    i = {"x": 0, "y": 1, "z": 2}.get(suf) if base == "omega0" else (int(suf) if suf.isdigit() else -1)
    if base == "q0" and 0 <= i < 4:
        return float(Q0_EQ336[i])
    if base == "delta0":
        dd = model.default_delta()
        return float(dd[i - 1]) if 1 <= i <= len(dd) else 0.0
    if base == "omega_swr0":
        w = model.default_omega_swr()
        return float(w[i - 1]) if 1 <= i <= len(w) else 0.0
    return 0.0
