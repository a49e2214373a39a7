"""A generated model as its manifest and CasADi functions (no compiled C, no sympy)."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UsageError


@dataclass
class Generated:
    dir: Path
    manifest: dict
    functions: dict = field(repr=False)

    @property
    def name(self) -> str:
        return str(self.manifest["spacecraft"]["name"])

    def names(self, key: str) -> list[str]:
        return [str(r["name"]) for r in self.manifest.get(key, [])]

    @property
    def states(self) -> list[str]:
        return self.names("states")

    @property
    def inputs(self) -> list[str]:
        return self.names("inputs")

    @property
    def outputs(self) -> list[str]:
        return self.names("outputs")

    @property
    def velocities(self) -> list[str]:
        return self.names("velocities")

    def default_params(self) -> np.ndarray:
        return np.array([float(r["default"]) for r in self.manifest["parameters"]])

    def param(self, name: str, p=None):
        names = self.names("parameters")
        if name not in names:
            return None
        return float((self.default_params() if p is None else p)[names.index(name)])

    def appendages(self) -> list[dict]:
        """Per appendage: index, name, and the indices of its own states (modal amplitudes),
        momenta and velocities, from the manifest (older manifests: the names nu_a_k, mu_a_k);
        its ``basis`` and its bending ``planes`` (:func:`_planes`), each with the state and
        velocity indices of its coordinates."""
        sidx = {n: i for i, n in enumerate(self.states)}
        vidx = {n: i for i, n in enumerate(self.velocities)}
        out = []
        for a in self.manifest.get("structure", {}).get("appendages", []):
            k = int(a["index"])
            st = a.get("states") or [f"nu_{k}_{i}" for i in range(1, int(a["modes"]) + 1)]
            ve = a.get("velocities") or [f"mu_{k}_{i}" for i in range(1, int(a["modes"]) + 1)]
            out.append({"index": k, "name": str(a["name"]), "row": a, "states": list(st), "velocities": list(ve),
                        "state_idx": [sidx[n] for n in st], "velocity_idx": [vidx[n] for n in ve],
                        "basis": str(a.get("basis", "clamped_free_uniform")),
                        "planes": [dict(pl, state_idx=[sidx[n] for n in pl["states"]],
                                        velocity_idx=[vidx[n] for n in pl["velocities"]])
                                   for pl in _planes(a, list(st), list(ve))]})
        return out

    def momentum_state_idx(self) -> list[int]:
        """State index of each velocity's conjugate momentum (pbar = Phi vbar + p0), vbar order."""
        return [int(r["state_index"]) for r in self.manifest["momenta"]]


def _planes(row: dict, states: list[str], velocities: list[str]) -> list[dict]:
    """The bending planes of a manifest appendage row: its ``planes`` (issue-10 appendages:
    [{"plane", "direction", "shapes", "states", "velocities"}], the basis function number k of
    each coordinate in ``shapes``); else, from ``modes_u``/``modes_n`` (the u-plane's
    coordinates first, then the n-plane's) or, for the seed's uniform one-plane beam, one plane
    u with shapes 1..modes."""
    if row.get("planes"):
        return [{"plane": str(p["plane"]), "direction": str(p.get("direction", "")),
                 "shapes": [int(k) for k in p["shapes"]], "states": [str(n) for n in p["states"]],
                 "velocities": [str(n) for n in p["velocities"]]} for p in row["planes"]]
    mu_ = int(row.get("modes_u", len(states)))
    mn = int(row.get("modes_n", 0))
    out = [("u", "n x r0 / l", 0, mu_), ("n", "n", mu_, mn)]
    return [{"plane": pl, "direction": d, "shapes": list(range(1, m + 1)), "states": states[o:o + m],
             "velocities": velocities[o:o + m]} for pl, d, o, m in out if m]


def _load_functions(path: Path) -> dict:
    import casadi as ca

    fns = ca.FileDeserializer(str(path)).unpack()
    fns = {f.name(): f for f in (fns if isinstance(fns, (list, tuple)) else [fns])}
    if "rhs" in fns and "rhs_jac_x" not in fns:          # an older generation: rebuild by AD
        rhs = fns["rhs"]
        x, u, p = rhs.sx_in()
        xdot = rhs(x, u, p)
        fns["rhs_jac_x"] = ca.Function("rhs_jac_x", [x, u, p], [ca.densify(ca.jacobian(xdot, x))],
                                       ["x", "u", "p"], ["A"])
        fns["rhs_jac_u"] = ca.Function("rhs_jac_u", [x, u, p], [ca.densify(ca.jacobian(xdot, u))],
                                       ["x", "u", "p"], ["B"])
    return fns


def open_model(name_or_dir) -> Generated:
    """A spacecraft name (generated/<name>), a generated directory or a spacecraft file whose
    generated directory is current (flexmex.runtime.model.find), verified against its manifest.  (The
    runtime never derives: a file without current generated code is refused with the
    'flexmex generate' hint; tests build a Generated from flexmex.derive.emit directly.)"""
    from ..model import find, verify

    d = find(name_or_dir)
    man_path = d / "manifest.json"
    try:
        man = json.loads(man_path.read_text())
    except (OSError, ValueError) as e:
        raise UsageError(f"{man_path}: cannot read manifest: {e}") from None
    verify(d, man)
    cas = d / f"{man['spacecraft']['name']}.casadi"
    if not cas.is_file():
        raise UsageError(f"{d}: missing generated file {cas.name} (run 'flexmex generate')")
    fns = _load_functions(cas)
    for need in ("rhs", "phi", "p0", "velocities", "energy", "outputs"):
        if need not in fns:
            raise UsageError(f"{cas}: function {need!r} missing (run 'flexmex generate')")
    return Generated(d, man, fns)
