"""PNG figures of the reproduced scenarios: what the seed plots in Figs. 4-20 (matplotlib, Agg).

Line styles follow the seed's legends (e.g. Fig. 4: SDA solid, SR dashed; Figs. 16-18: case 1
dotted, 2 dash-dot, 3 dashed, 4 solid).  Every file is written atomically.
"""
from __future__ import annotations

from flexmex.runtime.fileio import atomic_write
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLORS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def _save(fig, path: Path) -> Path:
    try:
        atomic_write(Path(path), lambda fh: fig.savefig(fh, format="png", dpi=100))
    finally:
        plt.close(fig)
    return path


def _fig(nr, nc, title, w=5.0, h=2.6):
    fig, axes = plt.subplots(nr, nc, figsize=(w * nc, h * nr), squeeze=False)
    fig.suptitle(title, fontsize=10)
    return fig, axes


def _finish(fig):
    fig.tight_layout(rect=(0, 0, 1, 0.96))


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

def _fig4(scen, model, data, out):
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
    _finish(fig)
    return [_save(fig, out / "fig4_torques.png")]


def _fig5_6(scen, model, data, out, group):
    data = dict(sorted((group or data).items()))
    n = len(data)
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
    _finish(fig)
    p1 = _save(fig, out / "fig5_torques.png")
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
    _finish(fig)
    return [p1, _save(fig, out / "fig6_reorientation.png")]


def _appendage_figure(scen, data, out, fname, title, first_only=True, model=None):
    d0 = next(iter(data.values()))
    na = d0.s["nu1"].shape[1] if "nu1" in d0.s else 0
    if not na:
        return []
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
        a.plot(d.s["t"], d.s["V_total"], linestyle=d.run.style, color=COLORS[i % len(COLORS)], lw=1.0, label=lab)
    a.set_ylabel("appendage potential energy (J)", fontsize=8)
    a.set_title("total strain energy of the beams", fontsize=8)
    a.grid(alpha=0.3)
    a.legend(fontsize=6)
    for k in range(na + 1, nr * 2):
        ax[k // 2, k % 2].set_visible(False)
    for a in ax[-1]:
        a.set_xlabel("t (s)", fontsize=8)
    _finish(fig)
    return [_save(fig, out / fname)]


def _mw_reorientation(scen, data, out, fname, title, model=None):
    fig, ax = _fig(2, 2, title)
    spin = _names(model, "free_spin") or ("1", "2", "3", "4")
    _lines(ax[0, 0], data, "omega_deg_s", "omega (deg/s)", labels=XYZ)
    _lines(ax[0, 1], data, "q", "quaternion", labels=Q)
    _lines(ax[1, 0], data, "h_swa", "rotor momenta h_swa (N m s)", labels=spin)
    _lines(ax[1, 1], data, "g_w", "spin-axis torques g_w (N m)", labels=spin)
    _finish(fig)
    return [_save(fig, out / fname)]


def _fig9_11(scen, model, data, out):
    paths = _mw_reorientation(scen, data, out, "fig9_reorientation.png",
                              "SPM (solid) and direct (dashed) maneuvers, momentum wheels (seed Fig. 9)", model)
    fig, ax = _fig(1, 1, "Cluster norms (seed Fig. 10)", w=6)
    _lines(ax[0, 0], data, "hc_norm", "|h_c| (N m s)")
    _finish(fig)
    paths.append(_save(fig, out / "fig10_cluster_norm.png"))
    paths += _appendage_figure(scen, data, out, "fig11_appendages.png", "Appendage excitations (seed Fig. 11)",
                               model=model)
    return paths


def _fig12_13(scen, model, data, out):
    paths = _mw_reorientation(scen, data, out, "fig12_reorientation.png",
                              "Lyapunov maneuver with (solid) and without (dashed) SP weighting, MWs (seed Fig. 12)",
                              model)
    paths += _appendage_figure(scen, data, out, "fig13_appendages.png", "Appendage excitations (seed Fig. 13)",
                               model=model)
    return paths


def _cmg_reorientation(data, out, fname, title, model=None):
    fig, ax = _fig(2, 2, title)
    gim = _names(model, "gimballed") or ("1", "2", "3", "4")
    _lines(ax[0, 0], data, "omega_deg_s", "omega (deg/s)", labels=XYZ)
    _lines(ax[0, 1], data, "q", "quaternion", labels=Q)
    _lines(ax[1, 0], data, "delta_deg", "gimbal angles (deg)", labels=gim)
    _lines(ax[1, 1], data, "delta_dot_deg_s", "gimbal rates (deg/s)", labels=gim)
    _finish(fig)
    return _save(fig, out / fname)


def _fig14_15(scen, model, data, out):
    paths = [_cmg_reorientation(data, out, "fig14_reorientation.png",
                                "SPM (solid) and direct (dashed) maneuvers, CMGs (seed Fig. 14)", model)]
    fig, ax = _fig(1, 2, "Cluster norms and singular values (seed Fig. 15)")
    _lines(ax[0, 0], data, "hc_norm", "|h_c| (N m s)")
    _lines(ax[0, 1], data, "sigma33", "sigma33 (eq. 280)")
    _finish(fig)
    paths.append(_save(fig, out / "fig15_cluster.png"))
    paths += _appendage_figure(scen, data, out, "fig14_15_appendages.png", "Appendage excitations (CMG SPM vs direct)",
                               model=model)
    return paths


def _fig16_18(scen, model, data, out):
    fig, ax = _fig(2, 2, "Four CMG control laws: case 1 (...), 2 (-.-), 3 (---), 4 (solid) (seed Fig. 16)")
    _lines(ax[0, 0], data, "q", "quaternion", legend=False)
    _lines(ax[0, 1], data, "att_err_deg", "attitude error (deg)")
    _lines(ax[1, 0], data, "delta_deg", "gimbal angles (deg)", legend=False)
    _lines(ax[1, 1], data, "delta_dot_deg_s", "gimbal rates (deg/s)", legend=False)
    _finish(fig)
    paths = [_save(fig, out / "fig16_reorientation.png")]
    paths += _appendage_figure(scen, data, out, "fig17_modes.png", "Modal responses (seed Fig. 17)", model=model)
    fig, ax = _fig(1, 2, "Singular values and potential energy (seed Fig. 18)")
    _lines(ax[0, 0], data, "sigma33", "sigma33 (eq. 280)")
    _lines(ax[0, 1], data, "V_total", "appendage potential energy (J)")
    _finish(fig)
    paths.append(_save(fig, out / "fig18_singular_energy.png"))
    return paths


def _fig19_20(scen, model, data, out):
    fig, ax = _fig(2, 2, "Hubble: Lyapunov maneuver with (solid) and without (dashed) SP weighting (seed Fig. 19)")
    _lines(ax[0, 0], data, "q", "quaternion", legend=False)
    _lines(ax[0, 1], data, "att_err_deg", "attitude error (deg)")
    _lines(ax[1, 0], data, "hc_norm", "|h_c| (N m s)")
    _lines(ax[1, 1], data, "omega_norm_deg_s", "|omega| (deg/s)")
    _finish(fig)
    paths = [_save(fig, out / "fig19_reorientation.png")]
    paths += _appendage_figure(scen, data, out, "fig20_appendages.png", "Hubble appendage excitations (seed Fig. 20)",
                               model=model)
    return paths


def _generic(scen, model, data, out):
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
    _finish(fig)
    paths = [_save(fig, out / "reorientation.png")]
    paths += _appendage_figure(scen, data, out, "appendages.png", f"{scen.title}: appendages", model=model)
    return paths


def plot_scenario(scen, model, data: dict, out: Path, group: dict | None = None) -> list[Path]:
    """Write the scenario's figures into ``out``; returns their paths."""
    out = Path(out)
    kind = scen.plot
    if kind == "fig4":
        return _fig4(scen, model, data, out)
    if kind == "fig5_6":
        return _fig5_6(scen, model, data, out, group)
    if kind == "fig9_11":
        return _fig9_11(scen, model, data, out)
    if kind == "fig12_13":
        return _fig12_13(scen, model, data, out)
    if kind == "fig14_15":
        return _fig14_15(scen, model, data, out)
    if kind == "fig16_18":
        return _fig16_18(scen, model, data, out)
    if kind == "fig19_20":
        return _fig19_20(scen, model, data, out)
    return _generic(scen, model, data, out)
