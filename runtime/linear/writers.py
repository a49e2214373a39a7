"""Files of ``flexmex linearize`` and ``flexmex modes`` (every write atomic: runtime/fileio.py).

State-space files (:func:`write_state_space`, chosen by the suffix):

* ``.npz`` (numpy): arrays A, B, C, D, x0, xdot0 and the name arrays states, inputs, outputs
  (unicode, no pickles: ``np.load(path)`` reads it);
* ``.mat`` (scipy.io.savemat, MATLAB 5): the same, the names as cell arrays of strings;
* ``.json``: the same as lists (matrices as lists of rows), plus ``spacecraft``, ``reduced``
  and, for a reduced model, ``reduction`` (eliminated states, dropped inputs, method).

A reduced model (``--reduced``) also carries ``T`` (full dx = T dx) and ``full_states`` (the
names of x0's entries).
"""
from __future__ import annotations

import io
import json
import math
from pathlib import Path

import numpy as np

from ..errors import UsageError
from ..fileio import atomic_write, atomic_write_text
from .linearization import StateSpace

SUFFIXES = (".npz", ".mat", ".json")


def check_out(path) -> Path:
    """The --out path of linearize, refused (UsageError) before any work if it cannot be one."""
    from ..fileio import output_file

    suffix = Path(path).suffix
    return output_file(path, SUFFIXES, f"the suffix must be one of {', '.join(SUFFIXES)} "
                                       f"(the file format), got {suffix or 'none'!r}")


def _json_payload(ss: StateSpace) -> dict:
    d = {"spacecraft": ss.name, "reduced": ss.reduced,
         "states": list(ss.states), "inputs": list(ss.inputs), "outputs": list(ss.outputs),
         "x0": ss.x0.tolist(), "xdot0": ss.xdot0.tolist(),
         "A": ss.A.tolist(), "B": ss.B.tolist(), "C": ss.C.tolist(), "D": ss.D.tolist(),
         "convention": "dx/dt = A dx + B du, dy = C dx + D du about x0 (u0 = 0); x0 and xdot0 are over the "
                       "full state of the manifest"}
    if ss.reduced:
        d["reduction"] = ss.notes
        d["T"] = ss.T.tolist()
    return d


def write_state_space(path, ss: StateSpace) -> Path:
    path = Path(path)
    suf = path.suffix.lower()
    arrays = {"A": ss.A, "B": ss.B, "C": ss.C, "D": ss.D, "x0": ss.x0, "xdot0": ss.xdot0}
    names = {"states": ss.states, "inputs": ss.inputs, "outputs": ss.outputs}
    if ss.reduced:                     # dx_full = T dx; x0, xdot0 are over the full states
        arrays["T"] = ss.T
        names["full_states"] = ss.notes["full_states"]
    if suf == ".json":
        return atomic_write_text(path, json.dumps(_json_payload(ss), indent=1) + "\n")
    buf = io.BytesIO()
    if suf == ".npz":
        np.savez(buf, **arrays, **{k: np.array(v, dtype=str) for k, v in names.items()},
                 reduced=np.array(ss.reduced))
    elif suf == ".mat":
        from scipy.io import savemat

        cells = {k: np.array(list(v), dtype=object) for k, v in names.items()}
        savemat(buf, {**arrays, **cells, "reduced": ss.reduced, "spacecraft": ss.name}, do_compression=True)
    else:  # pragma: no cover  (check_out refuses it)
        raise UsageError(f"--out {path}: unknown suffix")
    data = buf.getvalue()
    return atomic_write(path, lambda fh: fh.write(data))


# ----------------------------------------------------------------------------- modes

def modes_json(res: dict) -> str:
    return json.dumps({k: v for k, v in res.items() if not k.startswith("_")}, indent=1) + "\n"


def _pct(v: float) -> str:
    return f"{100 * v:.1f}"


def modes_table(res: dict) -> str:
    """The Markdown tables: free-floating modes with their shares, then the clamped-hub frequencies."""
    groups = [g for g in res["groups"] if g not in ("hub", "devices")]
    planes = {}                          # two-plane appendages: their planes, in manifest order
    for m in res["modes"]:
        for g, d in m.get("plane_shares", {}).items():
            planes.setdefault(g, list(d))
    lines = [f"Modes of the free-floating {res['spacecraft']} at rest "
             f"(gyroscopic coupling of the spinning rotors included; {res['rigid_zero_eigenvalues']} rigid "
             f"zero eigenvalues not listed).  strain %: the appendage's share of the mode's strain energy; "
             f"hub KE %: the hub's own share of the mode's kinetic energy"
             + ("; (u, n): the strain % per bending plane" if planes else ""), ""]
    head = (["mode", "f (Hz)", "period (s)"] +
            [f"{g} strain %" + (f" ({', '.join(planes[g])})" if g in planes else "") for g in groups] +
            ["hub KE %", "clamped-hub f of the dominant appendage (Hz)"])
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "|".join(["---"] * len(head)) + "|")
    for i, m in enumerate(res["modes"], 1):
        near = m.get("nearest_clamped_hz")
        cells = [str(i), f"{m['frequency_hz']:.6g}", f"{m['period_s']:.4g}"] + \
            [_pct(m["shares"][g]) + (" (" + ", ".join(_pct(m["plane_shares"][g][pl]) for pl in planes[g]) + ")"
                                     if g in planes else "") for g in groups] + [_pct(m["kinetic_hub"])] + \
            [f"{near:.6g} ({m['dominant_appendage']})" if near is not None else "-"]
        lines.append("| " + " | ".join(cells) + " |")
    for u in res.get("unstable", []):
        lines.append(f"\nunstable: eigenvalue {u['eigenvalue'][0]:.6g} {u['eigenvalue'][1]:+.6g}i")
    if res["clamped_hub"]:
        lines += ["", "Clamped-hub (cantilever) frequencies, Hz", ""]
        nmax = max(len(c["frequencies_hz"]) for c in res["clamped_hub"])
        head = ["appendage"] + [f"mode {k}" for k in range(1, nmax + 1)]
        lines.append("| " + " | ".join(head) + " |")
        lines.append("|" + "|".join(["---"] * len(head)) + "|")
        for c in res["clamped_hub"]:
            f = [f"{v:.6g}" for v in c["frequencies_hz"]] + [""] * (nmax - len(c["frequencies_hz"]))
            lines.append("| " + " | ".join([c["appendage"]] + f) + " |")
    if res["equilibrium_residual"] > 0:
        lines += ["", f"(|xdot(x0, 0)| = {res['equilibrium_residual']:.3g}: x0 is not an equilibrium)"]
    return "\n".join(lines) + "\n"


BASES = ("clamped_free_uniform",)        # the bases whose shapes the plot knows (flexmex.derive.modes.phi)


def _panels(apps: list[dict]) -> list[tuple[dict, dict]]:
    """(appendage, plane) per panel of the plot, from the manifest's ``basis`` and ``planes``
    (flexmex.runtime.linear.access): one panel per bending plane of every appendage whose basis the
    plot knows (the uniform clamped-free shapes phi_k(x/l) over the whole length, also for
    stepped sections)."""
    return [(a, pl) for a in apps if a["basis"] in BASES for pl in a["planes"]]


def plot_mode_shapes(path, gm, res: dict, nmodes: int = 6) -> Path | None:
    """Deflection along each appendage of the lowest ``nmodes`` modes, one panel per appendage
    and bending plane: w(xi) = sum_k phi_k(xi) dnu_k over the plane's coordinates (the
    manifest's ``planes``: the basis function number k of each), with the assumed-mode shapes
    of flexmex.derive.modes (the clamped-free shapes of seed eq. 326, the basis of the generated beams
    also for stepped sections, whose boundaries are drawn dotted).  Every mode is scaled so
    that its largest deflection over all appendages and planes is 1 and phased so that it is
    real there."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from flexmex.derive.modes import phi

    panels = _panels(gm.appendages())
    if not panels or not res["modes"]:
        return None
    xi = np.linspace(0.0, 1.0, 101)
    ms = list(range(min(nmodes, len(res["modes"]))))
    ncol = min(3, len(panels))
    nrow = math.ceil(len(panels) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.0 * nrow), squeeze=False)
    curves = {}
    for mi in ms:
        dx = res["_vectors"][mi]
        shapes = [np.asarray(sum(dx[j] * phi(k, xi) for j, k in zip(pl["state_idx"], pl["shapes"])), dtype=complex)
                  for _, pl in panels]
        big = max(shapes, key=lambda w: np.abs(w).max())
        j = int(np.argmax(np.abs(big)))
        scale = big[j] if abs(big[j]) > 0 else 1.0
        for pi, w in enumerate(shapes):
            curves[(mi, pi)] = np.real(w / scale)
    for pi, (a, pl) in enumerate(panels):
        ax = axes[pi // ncol][pi % ncol]
        length = gm.param(f"l_{a['index']}") or 1.0
        for mi in ms:
            ax.plot(xi * length, curves[(mi, pi)], color=f"C{mi % 10}",
                    label=f"mode {mi + 1}: {res['modes'][mi]['frequency_hz']:.4g} Hz")
        for e in a["row"].get("section_edges_xi", [])[1:-1]:
            ax.axvline(e * length, color="0.5", lw=0.8, ls=":")
        title = a["name"] if len(a["planes"]) == 1 else f"{a['name']}, plane {pl['plane']} (along {pl['direction']})"
        if a["row"].get("tip_body"):
            title += ", tip body"
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("distance from the root (m)")
        ax.set_ylabel("elastic deflection (scaled)")
        ax.axhline(0.0, color="0.7", lw=0.5)
        ax.grid(alpha=0.3)
        if pi == 0:
            ax.legend(fontsize=7)
    for k in range(len(panels), nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    fig.suptitle(f"{res['spacecraft']}: mode shapes of the free-floating spacecraft")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    data = buf.getvalue()
    return atomic_write(Path(path), lambda fh: fh.write(data))
