"""PNG figures of the reproduced scenarios: what the seed plots in Figs. 4-20 (matplotlib, Agg).

Line styles follow the seed's legends (e.g. Fig. 4: SDA solid, SR dashed; Figs. 16-18: case 1
dotted, 2 dash-dot, 3 dashed, 4 solid).  Every file is written atomically.

A scenario's figures are a list of (file name, builder) pairs (:func:`figures`); a builder makes
one figure from the runs' series, so the figures can be drawn one at a time and in any process
(``flexmex reproduce`` draws them in a process pool: :mod:`flexmex.runtime.reproduction.render`).
:func:`png` is a figure's bytes -- the same in whichever process it is drawn (tested);
:func:`plot_scenario` draws and writes them all here.  The figures are made without pyplot
(``matplotlib.figure.Figure`` on the Agg canvas: no figure manager, no interactive-mode hooks on
every artist change), the same pixels and bytes as ``pyplot.subplots``.
"""
from __future__ import annotations

import io
from pathlib import Path
from types import SimpleNamespace
from typing import Callable

import matplotlib

from flexmex.runtime.fileio import atomic_write

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

COLORS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")

#: savefig's arguments of every figure
DPI = 100


def png(fig) -> bytes:
    """The PNG of ``fig`` (Agg at :data:`DPI`; matplotlib's metadata, Pillow's default zlib level)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI)
    return buf.getvalue()


def write_png(path: Path, data: bytes) -> Path:
    """Write PNG bytes atomically."""
    return atomic_write(Path(path), lambda fh: fh.write(data))


def _save(fig, path: Path) -> Path:
    return write_png(path, png(fig))


def _fig(nr, nc, title, w=5.0, h=2.6):
    fig = Figure(figsize=(w * nc, h * nr))
    FigureCanvasAgg(fig)
    axes = fig.subplots(nr, nc, squeeze=False)
    fig.suptitle(title, fontsize=10)
    return fig, axes


#: fixed margins and gaps of every figure, inches: left (tick labels + y label), right, bottom
#: (tick labels + x label), top (the suptitle and an axes title), between columns, between rows (x label of the
#: row above + an axes title)
_MARGINS = dict(left=0.62, right=0.15, bottom=0.48, top=0.90, wgap=0.62, hgap=0.70)


def _finish(fig):
    """A fixed layout from the grid's geometry (what tight_layout chose for these figures,
    without measuring every text: that measuring was a third of ``flexmex reproduce``)."""
    w, h = fig.get_size_inches()
    nr, nc = fig.axes[0].get_subplotspec().get_gridspec().get_geometry()
    m = dict(_MARGINS)
    if not any(ax.get_title() for ax in fig.axes):       # no axes titles: the rows closer
        m["top"] -= 0.28
        m["hgap"] -= 0.22
    aw = (w - m["left"] - m["right"] - (nc - 1) * m["wgap"]) / nc
    ah = (h - m["top"] - m["bottom"] - (nr - 1) * m["hgap"]) / nr
    fig.subplots_adjust(left=m["left"] / w, right=1 - m["right"] / w, bottom=m["bottom"] / h,
                        top=1 - m["top"] / h, wspace=m["wgap"] / aw, hspace=m["hgap"] / ah)


def _lines(ax, data, key, ylabel, comp=None, transform=None, legend=True, labels=None):
    """One curve per run (or per component with comp='all')."""
    for k, (lab, d) in enumerate(data.items()):
        s = d.s
        if key not in s:
            continue
        y = s[key]
        if transform is not None:
            y = transform(y)
        style = d.run.style
        if y.ndim == 1:
            ax.plot(s["t"], y, linestyle=style, color=COLORS[k % len(COLORS)], label=lab, lw=1.1)
        else:
            cols = range(y.shape[1]) if comp is None else [comp]
            for c in cols:
                ax.plot(s["t"], y[:, c], linestyle=style, color=COLORS[c % len(COLORS)], lw=1.0,
                        label=f"{lab} {labels[c] if labels and c < len(labels) else c + 1}" if legend else None)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.set_xlabel("t (s)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=6, ncol=2)


def _per_run_components(axes_row, data, key, ylabel, labels):
    for ax, (lab, d) in zip(axes_row, data.items()):
        s = d.s
        if key not in s:
            ax.set_visible(False)
            continue
        y = s[key]
        for c in range(y.shape[1]):
            ax.plot(s["t"], y[:, c], color=COLORS[c % len(COLORS)], linestyle=d.run.style, lw=1.0,
                    label=labels[c] if labels and c < len(labels) else str(c + 1))
        ax.set_title(lab, fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.set_xlabel("t (s)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=3)


XYZ = ("x", "y", "z")
Q = ("q0", "q1", "q2", "q3")


def _names(model, which: str) -> tuple:
    """Legend labels by the spacecraft file's names (the manifest's structure): the gimballed
    devices (delta columns), the free-spin devices (h_swa, g_w columns) or the appendages."""
    if model is None:
        return None
    if which == "appendages":
        return tuple(model.appendage_names)
    devs = model.gimballed if which == "gimballed" else model.free_spin
    return tuple(d.name or f"device {d.index}" for d in devs)


# ------------------------------------------------------------------------------------ scenarios
#
# Each _figN returns the scenario's figures as [(file name, builder)]: builder() makes the figure
# (laid out, not drawn).  Nothing is built before its builder is called.

def _fig4(scen, model, data):
    def build():
        runs = list(data.items())
        fig, ax = _fig(3, len(runs), f"{scen.title} (seed Fig. 4)")
        for j, (lab, d) in enumerate(runs):
            s = d.s
            a = ax[0, j]
            for c in range(3):
                a.plot(s["t"], s["l_r"][:, c], "--", color=COLORS[c], lw=1.0, label=f"l_r {XYZ[c]}")
                a.plot(s["t"], s["l_p"][:, c], "-", color=COLORS[c], lw=1.0, label=f"l_p {XYZ[c]}")
            a.set_title(f"{lab}: body frame", fontsize=8)
            a.set_ylabel("torque (N m)", fontsize=8)
            a.legend(fontsize=6, ncol=3)
            a = ax[1, j]
            lr_u = np.einsum("nji,nj->ni", s["U"], s["l_r"])
            lp_u = np.einsum("nji,nj->ni", s["U"], s["l_p"])
            for c in range(3):
                a.plot(s["t"], lr_u[:, c], "--", color=COLORS[c], lw=1.0, label=f"desired U{c + 1}")
                a.plot(s["t"], lp_u[:, c], "-", color=COLORS[c], lw=1.0, label=f"produced U{c + 1}")
            a.set_title(f"{lab}: in the basis of U (singular directions)", fontsize=8)
            a.set_ylabel("torque (N m)", fontsize=8)
            a.legend(fontsize=6, ncol=3)
            for a in ax[:2, j]:
                a.set_xlabel("t (s)", fontsize=8)
                a.grid(alpha=0.3)
                a.tick_params(labelsize=7)
        for lab, d in runs:
            d.s["_err"] = np.linalg.norm(d.s["l_r"] - d.s["l_p"], axis=1)
        _lines(ax[2, 0], data, "_err", "|l_r - l_p| (N m)")
        ax[2, 0].set_title("torque error norm", fontsize=8)
        if len(runs) > 1:
            a = ax[2, 1]
            for k, (lab, d) in enumerate(runs):
                for c in range(3):
                    a.plot(d.s["t"], d.s["S_law"][:, c], linestyle=d.run.style, color=COLORS[c], lw=1.0,
                           label=f"{lab} S{c + 1}{c + 1}")
            a.set_ylabel("singular values of D (N m s)", fontsize=8)
            a.set_xlabel("t (s)", fontsize=8)
            a.grid(alpha=0.3)
            a.legend(fontsize=6, ncol=2)
            a.tick_params(labelsize=7)
            for j in range(2, len(runs)):
                ax[2, j].set_visible(False)
        return fig

    return [("fig4_torques.png", build)]


def _fig5_6(scen, model, data, group):
    data = dict(sorted((group or data).items()))
    n = len(data)

    def torques():
        fig, ax = _fig(1, n, "Torque produced (solid) and desired (dashed), Table 3 cases (seed Fig. 5)", w=4.5)
        for j, (lab, d) in enumerate(data.items()):
            a = ax[0, j]
            for c in range(3):
                a.plot(d.s["t"], d.s["l_r"][:, c], "--", color=COLORS[c], lw=1.0, label=f"l_r {XYZ[c]}")
                a.plot(d.s["t"], d.s["l_p"][:, c], "-", color=COLORS[c], lw=1.0, label=f"l_p {XYZ[c]}")
            a.set_title(lab, fontsize=8)
            a.set_xlabel("t (s)", fontsize=8)
            a.set_ylabel("torque (N m)", fontsize=8)
            a.grid(alpha=0.3)
            a.legend(fontsize=6, ncol=2)
        return fig

    def reorientation():
        fig, ax = _fig(4, n, "Reorientation parameters (seed Fig. 6)", w=4.5, h=2.3)
        _per_run_components(ax[0], data, "omega_deg_s", "omega (deg/s)", XYZ)
        for j, (lab, d) in enumerate(data.items()):
            a = ax[1, j]
            for c in range(3):
                a.plot(d.s["t"], d.s["S"][:, c], color=COLORS[c], lw=1.0, label=f"S{c + 1}{c + 1}")
            a.set_ylabel("singular values (N m s)", fontsize=8)
            a.legend(fontsize=6)
            a.grid(alpha=0.3)
        _per_run_components(ax[2], data, "delta_deg", "delta (deg)", _names(model, "gimballed"))
        _per_run_components(ax[3], data, "delta_dot_deg_s", "delta_dot (deg/s)", _names(model, "gimballed"))
        return fig

    return [("fig5_torques.png", torques), ("fig6_reorientation.png", reorientation)]


def _appendage_figure(scen, data, fname, title, first_only=True, model=None):
    d0 = next(iter(data.values()))
    na = d0.s["nu1"].shape[1] if "nu1" in d0.s else 0
    if not na:
        return []

    def build():
        nr = (na + 1 + 1) // 2
        names = _names(model, "appendages") or ()
        names = names if len(names) == na else tuple(f"appendage {k + 1}" for k in range(na))
        fig, ax = _fig(nr, 2, title, w=5.0, h=2.3)
        for k in range(na):
            a = ax[k // 2, k % 2]
            for i, (lab, d) in enumerate(data.items()):
                a.plot(d.s["t"], d.s["nu1"][:, k], linestyle=d.run.style, color=COLORS[i % len(COLORS)], lw=0.9,
                       label=lab)
            a.set_ylabel(f"nu_{k + 1},1 (m)", fontsize=8)
            a.set_title(f"{names[k]} (appendage {k + 1}), first assumed mode", fontsize=8)
            a.grid(alpha=0.3)
            a.tick_params(labelsize=7)
            a.legend(fontsize=6)
        a = ax[na // 2, na % 2]
        for i, (lab, d) in enumerate(data.items()):
            a.plot(d.s["t"], d.s["V_total"], linestyle=d.run.style, color=COLORS[i % len(COLORS)], lw=1.0,
                   label=lab)
        a.set_ylabel("appendage potential energy (J)", fontsize=8)
        a.set_title("total strain energy of the beams", fontsize=8)
        a.grid(alpha=0.3)
        a.legend(fontsize=6)
        for k in range(na + 1, nr * 2):
            ax[k // 2, k % 2].set_visible(False)
        for a in ax[-1]:
            a.set_xlabel("t (s)", fontsize=8)
        return fig

    return [(fname, build)]


def _mw_reorientation(scen, data, fname, title, model=None):
    def build():
        fig, ax = _fig(2, 2, title)
        spin = _names(model, "free_spin") or ("1", "2", "3", "4")
        _lines(ax[0, 0], data, "omega_deg_s", "omega (deg/s)", labels=XYZ)
        _lines(ax[0, 1], data, "q", "quaternion", labels=Q)
        _lines(ax[1, 0], data, "h_swa", "rotor momenta h_swa (N m s)", labels=spin)
        _lines(ax[1, 1], data, "g_w", "spin-axis torques g_w (N m)", labels=spin)
        return fig

    return [(fname, build)]


def _fig9_11(scen, model, data):
    def cluster_norm():
        fig, ax = _fig(1, 1, "Cluster norms (seed Fig. 10)", w=6)
        _lines(ax[0, 0], data, "hc_norm", "|h_c| (N m s)")
        return fig

    return (_mw_reorientation(scen, data, "fig9_reorientation.png",
                              "SPM (solid) and direct (dashed) maneuvers, momentum wheels (seed Fig. 9)", model)
            + [("fig10_cluster_norm.png", cluster_norm)]
            + _appendage_figure(scen, data, "fig11_appendages.png", "Appendage excitations (seed Fig. 11)",
                                model=model))


def _fig12_13(scen, model, data):
    return (_mw_reorientation(scen, data, "fig12_reorientation.png",
                              "Lyapunov maneuver with (solid) and without (dashed) SP weighting, MWs (seed Fig. 12)",
                              model)
            + _appendage_figure(scen, data, "fig13_appendages.png", "Appendage excitations (seed Fig. 13)",
                                model=model))


def _cmg_reorientation(data, fname, title, model=None):
    def build():
        fig, ax = _fig(2, 2, title)
        gim = _names(model, "gimballed") or ("1", "2", "3", "4")
        _lines(ax[0, 0], data, "omega_deg_s", "omega (deg/s)", labels=XYZ)
        _lines(ax[0, 1], data, "q", "quaternion", labels=Q)
        _lines(ax[1, 0], data, "delta_deg", "gimbal angles (deg)", labels=gim)
        _lines(ax[1, 1], data, "delta_dot_deg_s", "gimbal rates (deg/s)", labels=gim)
        return fig

    return [(fname, build)]


def _fig14_15(scen, model, data):
    def cluster():
        fig, ax = _fig(1, 2, "Cluster norms and singular values (seed Fig. 15)")
        _lines(ax[0, 0], data, "hc_norm", "|h_c| (N m s)")
        _lines(ax[0, 1], data, "sigma33", "sigma33 (eq. 280)")
        return fig

    return (_cmg_reorientation(data, "fig14_reorientation.png",
                               "SPM (solid) and direct (dashed) maneuvers, CMGs (seed Fig. 14)", model)
            + [("fig15_cluster.png", cluster)]
            + _appendage_figure(scen, data, "fig14_15_appendages.png", "Appendage excitations (CMG SPM vs direct)",
                                model=model))


def _fig16_18(scen, model, data):
    def reorientation():
        fig, ax = _fig(2, 2, "Four CMG control laws: case 1 (...), 2 (-.-), 3 (---), 4 (solid) (seed Fig. 16)")
        _lines(ax[0, 0], data, "q", "quaternion", legend=False)
        _lines(ax[0, 1], data, "att_err_deg", "attitude error (deg)")
        _lines(ax[1, 0], data, "delta_deg", "gimbal angles (deg)", legend=False)
        _lines(ax[1, 1], data, "delta_dot_deg_s", "gimbal rates (deg/s)", legend=False)
        return fig

    def singular_energy():
        fig, ax = _fig(1, 2, "Singular values and potential energy (seed Fig. 18)")
        _lines(ax[0, 0], data, "sigma33", "sigma33 (eq. 280)")
        _lines(ax[0, 1], data, "V_total", "appendage potential energy (J)")
        return fig

    return ([("fig16_reorientation.png", reorientation)]
            + _appendage_figure(scen, data, "fig17_modes.png", "Modal responses (seed Fig. 17)", model=model)
            + [("fig18_singular_energy.png", singular_energy)])


def _fig19_20(scen, model, data):
    def reorientation():
        fig, ax = _fig(2, 2, "Hubble: Lyapunov maneuver with (solid) and without (dashed) SP weighting (seed Fig. 19)")
        _lines(ax[0, 0], data, "q", "quaternion", legend=False)
        _lines(ax[0, 1], data, "att_err_deg", "attitude error (deg)")
        _lines(ax[1, 0], data, "hc_norm", "|h_c| (N m s)")
        _lines(ax[1, 1], data, "omega_norm_deg_s", "|omega| (deg/s)")
        return fig

    return ([("fig19_reorientation.png", reorientation)]
            + _appendage_figure(scen, data, "fig20_appendages.png", "Hubble appendage excitations (seed Fig. 20)",
                                model=model))


def _generic(scen, model, data):
    def reorientation():
        fig, ax = _fig(2, 2, scen.title)
        _lines(ax[0, 0], data, "att_err_deg", "attitude error (deg)")
        _lines(ax[0, 1], data, "omega_deg_s", "omega (deg/s)", labels=XYZ)
        d0 = next(iter(data.values()))
        if "delta_dot_deg_s" in d0.s:
            _lines(ax[1, 0], data, "delta_dot_deg_s", "gimbal rates (deg/s)", labels=_names(model, "gimballed"))
        elif "h_swa" in d0.s:
            _lines(ax[1, 0], data, "h_swa", "rotor momenta (N m s)", labels=_names(model, "free_spin"))
        else:
            ax[1, 0].set_visible(False)
        _lines(ax[1, 1], data, "hc_norm", "|h_c| (N m s)")
        return fig

    return ([("reorientation.png", reorientation)]
            + _appendage_figure(scen, data, "appendages.png", f"{scen.title}: appendages", model=model))


#: plot kinds whose figures show the scenario's whole group (the same figures, drawn from the same
#: runs, for each scenario of the group)
GROUP_KINDS = frozenset({"fig5_6"})

_KINDS = {"fig4": _fig4, "fig9_11": _fig9_11, "fig12_13": _fig12_13, "fig14_15": _fig14_15,
          "fig16_18": _fig16_18, "fig19_20": _fig19_20}


def figures(scen, model, data: dict, group: dict | None = None) -> list[tuple[str, Callable]]:
    """The scenario's figures, in the order they are written: [(file name, builder)], where
    ``builder()`` returns the laid-out figure (:func:`png` draws it).  ``model`` is only asked for
    names (:func:`plot_names`); ``group``: the runs of the scenario's group (Figs. 5-6)."""
    if scen.plot == "fig5_6":
        jobs = _fig5_6(scen, model, data, group)
    else:
        jobs = _KINDS.get(scen.plot, _generic)(scen, model, data)

    def laid_out(build):
        def make():
            fig = build()
            _finish(fig)
            return fig
        return make

    return [(name, laid_out(build)) for name, build in jobs]


def plot_names(model):
    """What the figures ask of the model (legend labels: :func:`_names`), without the model:
    a small picklable stand-in for the figure workers (None stays None)."""
    if model is None:
        return None
    dev = lambda ds: tuple(SimpleNamespace(name=d.name, index=d.index) for d in ds)  # noqa: E731
    return SimpleNamespace(appendage_names=tuple(model.appendage_names), gimballed=dev(model.gimballed),
                           free_spin=dev(model.free_spin))


def plot_scenario(scen, model, data: dict, out: Path, group: dict | None = None) -> list[Path]:
    """Write the scenario's figures into ``out``; returns their paths."""
    out = Path(out)
    return [_save(build(), out / name) for name, build in figures(scen, model, data, group)]
