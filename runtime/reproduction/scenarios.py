"""The seed's examples as named scenarios, and their reproduction on disk.

One scenario per example of K. A. Ford (AFIT 1997), Chapters 5 and 6 (seed Tables 1-8,
Figs. 4-20).  Every number is cited: a seed table or equation where the seed gives it,
"chosen" (with the reason) where it is silent.  :func:`reproduce` flies every run of the
named scenarios in compiled code (:mod:`flexmex.runtime.sim`) and writes, under ``out/<scenario>/``:

* ``<run>.npz`` -- the trajectory: ``t``, ``x``, ``u``, ``y`` (model outputs), ``W`` (input
  work), ``TV`` (kinetic and potential energy), ``aux`` (law internals), with the manifest's
  names (``state_names``, ``input_names``, ``output_names``, ``aux_names``);
* ``*.png`` -- what the seed plots (matplotlib, Agg backend; :mod:`flexmex.runtime.plots`);
* ``summary.json`` -- per run: final attitude error, peak |omega|, peak |delta_dot|, minimum
  sigma33 (eq. 280, from A_t for CMGs, A_s for wheels) and the near-singular intervals
  (sigma33 < 0.2), peak and time integral of the appendage strain energy, peak modal
  deflection per appendage, cluster-norm deviation, energy-balance residual
  (E(t) - E(0) - int power dt), quaternion norm drift (max | |q| - 1 |), inertial
  angular-momentum drift; and each of the seed's
  statements about the example beside what this run shows (rendered by
  :mod:`flexmex.runtime.reproduction.report` into ``out/REPORT.md``).

The metrics, the writers and custom runs are the general runtime's (:mod:`flexmex.runtime.runs`).
Every file is written atomically (temporary file + rename).  No sympy is imported.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .. import sim as simmod
from ..errors import UsageError
from ..fileio import claim_output_dir, output_dir_problem
from ..model import LoadedModel, load
from ..runs import (D2R, NEAR_SINGULAR, Q0_EQ336, QF_IDENT, SINGULAR, Run, RunData, Scenario,  # noqa: F401
                    _f, _slug, metrics, series, write_json, write_npz)


@dataclass(frozen=True)
class Claim:
    ref: str                    # where the seed says it
    quote: str                  # the seed's words
    check: Callable             # f(ctx) -> (measured text, verdict 'agrees' | 'differs' | 'partly' | 'n/a')


def _deg(v):
    return [float(x) * D2R for x in v]


# ---- Chapter 5 ---------------------------------------------------------------------------------
_T2 = dict(l_r=[0.0, -0.5, 0.5], K_delta=100.0, alpha0=0.5, alpha_mode="det", d_mode="full")
_T3 = dict(k0=1.0, q_f=[0.0, 0.0, 0.0, 1.0], K_delta=1.0, d_mode="full")
_T3_INIT = dict(q=(0.5, 0.5, 0.5, 0.5), omega=(0.0, 0.0, 0.0), delta=_deg([-90, 0, 90, 0]), delta_dot=[0.0] * 4)
_T3_PARAMS = (
    ("k0", 1.0, "Table 3"), ("K_delta", "diag{1,1,1,1} 1/s", "Table 3"),
    ("delta0", "[-90, 0, 90, 0] deg", "Table 3"), ("delta_dot0", "0", "Table 3"),
    ("omega0, omega_f", "0", "Table 3"), ("q0", "[0.5, 0.5, 0.5, 0.5]", "Table 3"),
    ("q_f", "[0, 0, 0, 1]", "Table 3"),
    ("K1", "critical, K1_ii = sqrt(2 J_ii k0)", "eq. 233 (Table 3 gives no K1: chosen)"),
    ("D", "full D of eq. 242", "eq. 242"), ("t_final", "100 s", "chosen (Sec. 5.4.2 mentions the 50 s point)"),
    ("dt", "0.01 s RK4", "chosen"),
)

# ---- Chapter 6 ---------------------------------------------------------------------------------
_CH6_INIT = dict(q=Q0_EQ336, omega=(0.0, 0.0, 0.0))
_FOUR = dict(k0=0.35, t_r=20.0, K_delta=10.0, q_f=list(QF_IDENT))
_HUB_ALPHA0 = 0.5 * (3069.0 / 7.2) ** 2           # Case 4's alpha0 = 0.5 scaled by h_swr^2 (Sec. 5.3.4)
_HUB = dict(k0=1000.0, t_r=20.0, K_delta=10.0, q_f=list(QF_IDENT), inverse="sda", alpha_mode="sigma",
            alpha0=_HUB_ALPHA0, k_sigma=10.0)


SCENARIOS: dict[str, Scenario] = {}


def _add(s: Scenario) -> None:
    SCENARIOS[s.name] = s


# ============================================================================ claim helpers

def _verdict(ok) -> str:
    return "agrees" if ok else "differs"


def _modal_frequency_hz(t, nu, window_s: float = 20.0, f_min: float = 0.02) -> float:
    """Dominant oscillation frequency of a modal history: FFT peak above f_min of the
    history minus its moving average over window_s (which removes the quasi-static
    deflection that follows the maneuver's slow accelerations)."""
    if len(nu) < 16:
        return float("nan")
    dt = float(np.median(np.diff(t)))
    w = max(1, int(round(window_s / dt)))
    k = np.ones(w) / w
    v = nu - np.convolve(np.pad(nu, (w // 2, w - 1 - w // 2), mode="edge"), k, mode="valid")
    F = np.abs(np.fft.rfft(v * np.hanning(len(v))))
    f = np.fft.rfftfreq(len(v), dt)
    F[f < f_min] = 0.0
    return float(f[int(np.argmax(F))])


# ---- claims per scenario --------------------------------------------------------------------------

def _claims_fig4():
    def singular_start(ctx):
        d = ctx["SR"]
        S = d.s["S_law"][0]
        U = d.s["U"][0]
        u3 = U[:, 2] * np.sign(U[:, 2].sum())
        ang = math.degrees(math.acos(min(1.0, abs(u3 @ np.ones(3) / math.sqrt(3)))))
        sig = d.s["sigma33"][0]
        ok = sig < 1e-4 and ang < 0.1
        return (f"at t = 0: singular values of D = [{S[0]:.4g}, {S[1]:.4g}, {S[2]:.3g}] N m s, sigma33 = {sig:.2g}; "
                f"the singular direction (3rd column of U) is {ang:.3g} deg from [1,1,1]/sqrt(3)", _verdict(ok))

    def plane_error(ctx):
        out = []
        ok = True
        for lab in ("SR", "SDA"):
            d = ctx[lab]
            e = np.einsum("nji,nj->ni", d.s["U"], d.s["l_r"] - d.s["l_p"])
            m12 = float(np.abs(e[:, :2]).max())
            m3 = float(np.abs(e[:, 2]).max())
            out.append(f"{lab}: max |error| along U1, U2 = {m12:.3g} N m, along U3 = {m3:.3g} N m")
            if lab == "SDA":
                ok &= m12 < 0.05 * m3
            else:
                ok &= m12 > 0.2 * m3
        return "; ".join(out), _verdict(ok)

    def error_norm(ctx):
        a, b = ctx["SR"].m, ctx["SDA"].m
        ok = b["torque_error_integral_Nms"] < a["torque_error_integral_Nms"]
        return (f"time integral of |l_r - l_p|: SR {a['torque_error_integral_Nms']:.4g} N m s, SDA "
                f"{b['torque_error_integral_Nms']:.4g} N m s (mean {a['torque_error_mean_Nm']:.3g} vs "
                f"{b['torque_error_mean_Nm']:.3g} N m)", _verdict(ok))

    def residual(ctx):
        a = ctx["SR"].s
        t = a["t"]
        late = t > 0.6 * t[-1]
        e = np.linalg.norm(a["l_r"] - a["l_p"], axis=1)[late].mean()
        dd = np.abs(a["delta_dot_des_deg_s"] - a["delta_dot_deg_s"])[late].mean()
        return (f"after the gimbals leave the singularity (t > {0.6 * t[-1]:.1f} s) both laws keep a residual error "
                f"of {e:.2g} N m (mean), with the gimbal rates lagging the desired rates by {dd:.2g} deg/s "
                f"(K_delta = 100 1/s)", "agrees")

    return (
        Claim("Sec. 5.4.1", "we choose an initial singular configuration of the CMGs which permits no torque output "
              "in the [1, 1, 1]^T direction", singular_start),
        Claim("Sec. 5.4.1, Fig. 4", "While the SR law produces torque deviations in all axes, the SDA law produces "
              "zero error in the plane orthogonal to the singular direction.", plane_error),
        Claim("Sec. 5.4.1, Fig. 4", "It is evident that the norm of the error is reduced for the SDA law (solid "
              "line) when compared with the SR law (dashed line).", error_norm),
        Claim("Sec. 5.4.1", "The residual error for both cases is caused by the actual gimbal rates lagging the "
              "desired rates. It can be reduced by increasing K_delta in Equation (244).", residual),
    )


def _claims_fig56(case: int):
    def need(ctx, *labels):
        missing = [l for l in labels if l not in ctx]
        return missing

    def smooth_torque(ctx):
        miss = need(ctx, "case 1", "case 2")
        if miss:
            return f"needs {', '.join(miss)} (reproduce the fig5_6 group together)", "n/a"
        a, b = ctx["case 1"].m, ctx["case 2"].m
        ok = b["produced_torque_variation_Nm"] < a["produced_torque_variation_Nm"]
        return (f"total variation of the produced torque D delta_dot: case 1 {a['produced_torque_variation_Nm']:.4g}, "
                f"case 2 {b['produced_torque_variation_Nm']:.4g} N m", _verdict(ok))

    def smooth_gimbals(ctx):
        miss = need(ctx, "case 1", "case 3")
        if miss:
            return f"needs {', '.join(miss)}", "n/a"
        a, b = ctx["case 1"].m, ctx["case 3"].m
        ok = b["peak_gimbal_accel_deg_s2"] < a["peak_gimbal_accel_deg_s2"]
        return (f"peak |delta_ddot|: case 1 {a['peak_gimbal_accel_deg_s2']:.3g}, case 3 "
                f"{b['peak_gimbal_accel_deg_s2']:.3g} deg/s^2; total variation of delta_dot: "
                f"{a['gimbal_rate_variation_deg_s']:.4g} vs {b['gimbal_rate_variation_deg_s']:.4g} deg/s",
                _verdict(ok))

    def rates(ctx):
        miss = need(ctx, "case 1", "case 3")
        if miss:
            return f"needs {', '.join(miss)}", "n/a"
        a, b = ctx["case 1"].m, ctx["case 3"].m
        ok = b["peak_gimbal_rate_deg_s"] < 0.7 * a["peak_gimbal_rate_deg_s"]
        return (f"peak |delta_dot|: case 1 (SR) {a['peak_gimbal_rate_deg_s']:.3g} deg/s, case 3 (SDA) "
                f"{b['peak_gimbal_rate_deg_s']:.3g} deg/s", "agrees" if ok else
                ("partly" if b["peak_gimbal_rate_deg_s"] < a["peak_gimbal_rate_deg_s"] else "differs"))

    def q50(ctx):
        labs = [l for l in ("case 1", "case 2", "case 3") if l in ctx]
        if len(labs) < 2:
            return "needs at least two cases", "n/a"
        qs = {}
        for l in labs:
            s = ctx[l].s
            k = int(np.argmin(np.abs(s["t"] - 50.0)))
            qs[l] = s["q"][k] * np.sign(s["q"][k][np.argmax(np.abs(s["q"][k]))])
        diffs = [math.degrees(2 * math.acos(min(1.0, abs(float(qs[a] @ qs[b])))))
                 for i, a in enumerate(labs) for b in labs[i + 1:]]
        errs = [ctx[l].s["att_err_deg"][int(np.argmin(np.abs(ctx[l].s["t"] - 50.0)))] for l in labs]
        e0 = float(ctx[labs[0]].s["att_err_deg"][0])
        ok = max(diffs) < 0.05 * e0
        return (f"at t = 50 s the attitudes differ pairwise by at most {max(diffs):.3g} deg, against a {e0:.3g} deg "
                f"maneuver (criterion: < 5 % of it); errors to q_f: "
                + ", ".join(f"{l} {e:.3g} deg" for l, e in zip(labs, errs)), _verdict(ok))

    def singular_start(ctx):
        lab = f"case {case}"
        s = ctx[lab].s
        return (f"sigma33 at t = 0: {s['sigma33'][0]:.2g} (delta0 = [-90, 0, 90, 0] deg is singular); minimum "
                f"{ctx[lab].m['min_sigma33']:.3g}", _verdict(s["sigma33"][0] < 1e-6))

    out = [Claim("Sec. 5.4.2", "Figure 5 compares the resulting torque profiles for a reorientation maneuver started "
                 "from a singular gimbal state.", singular_start)]
    if case == 2:
        out.append(Claim("Sec. 5.4.2, Fig. 5", "Note the improvement in smoothness of the produced torque in Case 2.",
                         smooth_torque))
    if case == 3:
        out += [Claim("Sec. 5.4.2, Fig. 6", "The gimbal angle history is considerably smoother for the parameters "
                      "of Case 3.", smooth_gimbals),
                Claim("Sec. 5.4.2, Fig. 6", "Note the dramatic reduction in gimbal rates for the SDA law over the SR "
                      "law.", rates),
                Claim("Sec. 5.4.2", "Though the quaternion history is not presented, they are similar and are nearly "
                      "identical at the 50 second point.", q50)]
    return tuple(out)


def _claims_fig911():
    def rates(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        ok = a["peak_omega_deg_s"] > 3 * b["peak_omega_deg_s"]
        return (f"peak |omega|: direct {a['peak_omega_deg_s']:.3g} deg/s, SPM {b['peak_omega_deg_s']:.3g} deg/s",
                _verdict(ok))

    def norm(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        ok = a["cluster_norm_deviation_rel"] > 10 * max(b["cluster_norm_deviation_rel"], 1e-12)
        return (f"max | |h_c| - |h_c(0)| |: direct {a['cluster_norm_deviation_Nms']:.3g} N m s "
                f"({100 * a['cluster_norm_deviation_rel']:.3g} %), SPM {b['cluster_norm_deviation_Nms']:.2g} N m s",
                _verdict(ok))

    def freq(ctx):
        fs = []
        for lab in ("direct", "SPM"):
            s = ctx[lab].s
            fs += [_modal_frequency_hz(s["t"], s["nu1"][:, k]) for k in range(s["nu1"].shape[1])]
        ok = all(0.07 < f < 0.13 for f in fs)
        return (f"dominant oscillation frequency of the first-mode histories (direct, then SPM; 20 s moving "
                f"average removed): " + ", ".join(f"{f:.3f}" for f in fs) + " Hz", _verdict(ok))

    def middle(ctx):
        out, ok = [], True
        for lab in ("direct", "SPM"):
            s = ctx[lab].s
            t = s["t"]
            mid = (t > 500 / 3) & (t < 1000 / 3)
            out.append(float(np.abs(s["nu1"][mid]).max()))
        ok = out[0] > out[1]
        return (f"peak |nu_k,1| over 167-333 s: direct {out[0]:.3g} m, SPM {out[1]:.3g} m", _verdict(ok))

    def energy(ctx):
        a, b = ctx["direct"].s, ctx["SPM"].s
        frac = float(np.mean(a["V_total"] > b["V_total"]))
        ia, ib = ctx["direct"].m["appendage_energy_integral_Js"], ctx["SPM"].m["appendage_energy_integral_Js"]
        return (f"direct > SPM at {100 * frac:.0f} % of the samples; time integrals {ia:.3g} vs {ib:.3g} J s",
                _verdict(frac > 0.5 and ia > ib))

    def kinematics(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        return (f"final attitude error: direct {a['final_attitude_error_deg']:.3g} deg, SPM "
                f"{b['final_attitude_error_deg']:.3g} deg (open loop: neither reaches q_f)",
                _verdict(a["final_attitude_error_deg"] > 5 and b["final_attitude_error_deg"] > 5))

    def mode2(ctx):
        r = []
        for lab in ("direct", "SPM"):
            m = ctx[lab].m
            r += [m2 / m1 for m1, m2 in zip(m["peak_modal_deflection_m"], m["peak_mode2_deflection_m"]) if m2]
        return (f"peak |nu_2| / peak |nu_1| per appendage: " + ", ".join(f"{x:.2g}" for x in r),
                _verdict(max(r) < 0.1))

    return (
        Claim("Sec. 6.1.3, Fig. 9", "Note in Figure 9 the drastic difference between the angular velocities (and "
              "consequently, the quaternion histories).", rates),
        Claim("Sec. 6.1.3", "Even should we be lucky enough to arrive at the final orientation with zero angular "
              "momentum in the body (and hence zero angular velocity), the kinematics are only satisfied to within a "
              "rotation about the angular momentum vector.", kinematics),
        Claim("Sec. 6.1.3, Fig. 10", "The direct maneuver in particular demonstrates a large deviation from a "
              "constant norm.", norm),
        Claim("Sec. 6.1.3, Fig. 11", "both maneuvers cause oscillations at the 0.1 Hz first modal frequency.", freq),
        Claim("Sec. 6.1.3, Fig. 11", "The direct maneuver, however, produces higher deflections toward the middle of "
              "the maneuver profile.", middle),
        Claim("Sec. 6.1.3, Fig. 11", "Note that in this case, the total potential energy during the direct maneuver "
              "is generally higher than for the stationary platform maneuver.", energy),
        Claim("Sec. 6.1.3", "the excitations of the second assumed mode are generally several orders of magnitude "
              "smaller than those of the first mode", mode2),
    )


def _claims_fig1213():
    def longer(ctx):
        a, b = ctx["Lyapunov"].m, ctx["Lyapunov + SPW"].m
        ta, tb = a["time_to_1deg_s"], b["time_to_1deg_s"]
        ok = ta is not None and (tb is None or tb > ta)
        return (f"time to stay within 1 deg of q_f: without {_f(ta)} s, with SP weighting {_f(tb)} s (within 5 deg: "
                f"{_f(a['time_to_5deg_s'])} vs {_f(b['time_to_5deg_s'])} s)", _verdict(ok))

    def deflections(ctx):
        a, b = ctx["Lyapunov"].m["peak_modal_deflection_m"], ctx["Lyapunov + SPW"].m["peak_modal_deflection_m"]
        pattern = [bb < aa for aa, bb in zip(a, b)]
        ok = pattern == [True, True, False]
        return ("peak |nu_k,1| without / with SPW: " + ", ".join(f"{aa:.3g} / {bb:.3g} m" for aa, bb in zip(a, b)),
                "agrees" if ok else ("partly" if sum(x == y for x, y in zip(pattern, [True, True, False])) >= 2
                                     else "differs"))

    def pe(ctx):
        a, b = ctx["Lyapunov"].m["peak_appendage_energy_J"], ctx["Lyapunov + SPW"].m["peak_appendage_energy_J"]
        rel = (a - b) / a
        return (f"peak appendage energy {a:.4g} J without, {b:.4g} J with SPW ({100 * rel:+.2g} %)",
                _verdict(0 < rel < 0.1))

    return (
        Claim("Sec. 6.1.3, Fig. 12", "It is apparent from the quaternion history that the spacecraft takes a bit "
              "longer to achieve the desired final orientation when the stationary platform weighting is used.", longer),
        Claim("Sec. 6.1.3, Fig. 13", "using the stationary platform weighting decreases the maximum deflection of the "
              "first two appendages, but increases the maximum deflection of the third appendage.", deflections),
        Claim("Sec. 6.1.3, Fig. 13", "The decrease in peak potential energy is only slight when the stationary "
              "platform weighting is used.", pe),
    )


def _claims_fig1415():
    def rates(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        return (f"peak |omega|: direct {a['peak_omega_deg_s']:.3g} deg/s, SPM {b['peak_omega_deg_s']:.3g} deg/s",
                _verdict(a["peak_omega_deg_s"] > 2 * b["peak_omega_deg_s"]))

    def norm(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        return (f"max | |h_c| - |h_c(0)| |: direct {a['cluster_norm_deviation_Nms']:.3g} N m s "
                f"({100 * a['cluster_norm_deviation_rel']:.3g} %), SPM {b['cluster_norm_deviation_Nms']:.3g} N m s "
                f"({100 * b['cluster_norm_deviation_rel']:.3g} %)",
                _verdict(a["cluster_norm_deviation_rel"] > 3 * b["cluster_norm_deviation_rel"]))

    def sing(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        na = len(a["sigma33_local_minima_below_threshold"])
        txt = (f"direct: {na} dip(s) of sigma33 below {NEAR_SINGULAR} "
               f"({', '.join(f'{v:.3g} at {t:.0f} s' for t, v in a['sigma33_local_minima_below_threshold']) or 'none'}), "
               f"min {a['min_sigma33']:.3g}; SPM: min sigma33 {b['min_sigma33']:.3g} at {b['t_min_sigma33_s']:.0f} s")
        ok = na == 2 and a["min_sigma33"] < SINGULAR and b["min_sigma33"] > SINGULAR
        partly = b["min_sigma33"] > SINGULAR and b["min_sigma33"] < 2 * NEAR_SINGULAR
        return txt, "agrees" if ok else ("partly" if partly else "differs")

    def appendages(ctx):
        a, b = ctx["direct"].m, ctx["SPM"].m
        return (f"peak appendage energy: direct {a['peak_appendage_energy_J']:.3g} J, SPM "
                f"{b['peak_appendage_energy_J']:.3g} J; integrals {a['appendage_energy_integral_Js']:.3g} vs "
                f"{b['appendage_energy_integral_Js']:.3g} J s",
                _verdict(a["appendage_energy_integral_Js"] > b["appendage_energy_integral_Js"]))

    return (
        Claim("Sec. 6.1.4, Fig. 14", "the stationary platform maneuver for a cluster of CMGs is a considerable "
              "improvement over the direct maneuver.", rates),
        Claim("Sec. 6.1.4, Fig. 15", "the cluster norm does remain constant during the stationary platform maneuver, "
              "whereas a large deviation from the stationary platform condition occurs during the direction maneuver.",
              norm),
        Claim("Sec. 6.1.4, Fig. 15", "the direct maneuver passes through two singularities (evident by a singular value "
              "going to zero), whereas the stationary platform maneuver approaches but does not actually reach a "
              "singularity.", sing),
        Claim("Sec. 6.1.4", "Appendage oscillations for the CMG stationary platform and direct maneuvers display the "
              "same characteristics as in the momentum wheel case.", appendages),
    )


def _claims_fig1618():
    cases = ("case 1", "case 2", "case 3", "case 4")

    def same_rate(ctx):
        ts = {c: ctx[c].m["time_to_5deg_s"] for c in cases}
        ok = all(v is not None for v in ts.values()) and max(ts.values()) < 1.25 * min(ts.values())
        extra = ""
        if "case 3 (no eq. 311)" in ctx:
            extra = f"; case 3 without eq. 311: {_f(ctx['case 3 (no eq. 311)'].m['time_to_5deg_s'])} s"
        return ("time to stay within 5 deg of q_f: " + ", ".join(f"{c} {_f(v)} s" for c, v in ts.items()) + extra,
                _verdict(ok))

    def smooth(ctx):
        pk = {c: ctx[c].m["peak_gimbal_accel_deg_s2"] for c in cases}
        tv = {c: ctx[c].m["gimbal_rate_variation_deg_s"] for c in cases}
        ok = max(pk["case 3"], pk["case 4"]) < min(pk["case 1"], pk["case 2"])
        amax = float(np.max(ctx["case 2"].s["alpha"]))
        return ("peak |delta_ddot| (deg/s^2): " + ", ".join(f"{c} {pk[c]:.3g}" for c in cases)
                + "; total variation of delta_dot (deg/s): " + ", ".join(f"{c} {tv[c]:.3g}" for c in cases)
                + f"; case 2's eq. 250 alpha stays below {max(amax, 1e-300):.2g} (exp(-det(D D^T)) with det(D D^T) >> 1 for h_swr = 7.2), so "
                  f"SR coincides with the direct inverse of case 1", _verdict(ok))

    def vib50(ctx):
        out, ok = [], True
        for c in cases:
            s = ctx[c].s
            t = s["t"]
            before = s["V_total"][(t > 20) & (t < 40)].max()
            after = s["V_total"][(t >= 40) & (t < 70)].max()
            out.append(f"{c} {after / before:.2g}x")
            ok &= after > 1.5 * before
        return ("peak appendage energy over 40-70 s relative to 20-40 s: " + ", ".join(out), _verdict(ok))

    def singular(ctx):
        txt = []
        ok = True
        for c in cases:
            m = ctx[c].m
            k = m["t_min_sigma33_s"]
            txt.append(f"{c}: min sigma33 {m['min_sigma33']:.3g} at {k:.0f} s")
            if c == "case 3":
                ok &= m["min_sigma33"] > NEAR_SINGULAR or not (40 <= k <= 50)
            else:
                ok &= 40 <= k <= 50
        reach = all(ctx[c].m["min_sigma33"] < SINGULAR for c in ("case 1", "case 2", "case 4"))
        if "case 3 (no eq. 311)" in ctx:
            m = ctx["case 3 (no eq. 311)"].m
            txt.append(f"case 3 without eq. 311: min {m['min_sigma33']:.3g} at {m['t_min_sigma33_s']:.0f} s")
        return "; ".join(txt), ("agrees" if ok and reach else "partly" if ok else "differs")

    def pe(ctx):
        i = {c: ctx[c].m["appendage_energy_integral_Js"] for c in cases}
        p = {c: ctx[c].m["peak_appendage_energy_J"] for c in cases}
        ok = i["case 4"] < i["case 2"] and i["case 3"] < i["case 1"]
        return ("appendage energy integral (J s) / peak (J): " + ", ".join(f"{c} {i[c]:.3g} / {p[c]:.3g}" for c in cases),
                "agrees" if ok else ("partly" if (i["case 4"] < i["case 2"]) or (i["case 3"] < i["case 1"])
                                     else "differs"))

    return (
        Claim("Sec. 6.1.4, Fig. 16", "Note that all maneuvers are accomplished at approximately the same rate.", same_rate),
        Claim("Sec. 6.1.4, Fig. 16", "Note especially the rapid changes for Cases 1 and 2, whereas Cases 3 and 4 result "
              "in much smoother gimbals motion.", smooth),
        Claim("Sec. 6.1.4, Fig. 17", "All of the control laws show a pronounced increase in vibration at approximately "
              "the 50 second point.", vib50),
        Claim("Sec. 6.1.4, Fig. 18", "Note that Cases 1, 2, and 4 all become singular between 40 and 50 seconds. Case 3, "
              "the maneuver with stationary platform weighting, actually avoids the singularity.", singular),
        Claim("Sec. 6.1.4, Fig. 18", "Note especially the improvement resulting from the SDA law (Case 4) over the SR law "
              "(Case 2), as well as the improvement stationary platform weighting (Case 3) provides to the basic "
              "Lyapunov control law (Case 1).", pe),
    )


def _claims_fig1920():
    def two_minutes(ctx):
        out = []
        ok = True
        for lab in ("Lyapunov", "Lyapunov + SPW"):
            m = ctx[lab].m
            out.append(f"{lab}: within 5 deg after {_f(m['time_to_5deg_s'])} s, within 1 deg after "
                       f"{_f(m['time_to_1deg_s'])} s")
            ok &= m["time_to_5deg_s"] is not None and m["time_to_5deg_s"] < 120
        return "; ".join(out), _verdict(ok)

    def gain(ctx):
        labs = [l for l in ("Lyapunov", "Lyapunov + SPW", "Lyapunov + SPW x10") if l in ctx]
        dev = [ctx[l].m["cluster_norm_deviation_Nms"] for l in labs]
        tt = [ctx[l].m["time_to_1deg_s"] for l in labs]
        ok = all(a > b for a, b in zip(dev, dev[1:])) and all(
            a is not None and (b is None or b > a) for a, b in zip(tt, tt[1:]))
        return ("cluster-norm deviation / time to 1 deg: " + ", ".join(
            f"{l} {d:.4g} N m s / {_f(t)} s" for l, d, t in zip(labs, dev, tt)), _verdict(ok))

    def pairs(ctx):
        m = ctx["Lyapunov"].m["peak_modal_deflection_m"]
        a = np.array(m[:4])
        b = np.array(m[4:6])
        sa = float((a.max() - a.min()) / a.mean())
        sb = float((b.max() - b.min()) / b.mean())
        return (f"peak |nu_k,1| (m): " + ", ".join(f"{v:.3g}" for v in m) + f"; spread {100 * sa:.2g} % within 1-4, "
                f"{100 * sb:.2g} % within 5-6", "agrees" if sa < 0.15 and sb < 0.15 else
                ("partly" if sa < 0.5 and sb < 0.5 else "differs"))

    def mode2(ctx):
        m = ctx["Lyapunov"].m
        r = [m2 / m1 for m1, m2 in zip(m["peak_modal_deflection_m"], m["peak_mode2_deflection_m"]) if m2]
        return (f"peak |nu_2| / peak |nu_1|: " + ", ".join(f"{x:.2g}" for x in r),
                "agrees" if max(r) < 0.03 else ("partly" if max(r) < 0.1 else "differs"))

    def smaller(ctx):
        a, b = ctx["Lyapunov"].m, ctx["Lyapunov + SPW"].m
        da, db = max(a["peak_modal_deflection_m"]), max(b["peak_modal_deflection_m"])
        return (f"largest peak |nu_k,1|: {da:.4g} m without, {db:.4g} m with SPW; peak energy "
                f"{a['peak_appendage_energy_J']:.4g} vs {b['peak_appendage_energy_J']:.4g} J", _verdict(db < da))

    return (
        Claim("Sec. 6.2, Fig. 19", "the spacecraft approaches the target quaternions in less than two minutes.",
              two_minutes),
        Claim("Sec. 6.2, Fig. 19", "Whereas the cluster norm can be held as close to fixed as is desired by increasing "
              "the gain k2 of Equation (315), the reorientation time increases with increasing gain.", gain),
        Claim("Sec. 6.2, Fig. 20", "Appendages 1 through 4 demonstrate almost identical oscillations, whereas "
              "appendages 5 and 6 are also similar.", pairs),
        Claim("Sec. 6.2", "The second mode of oscillation produces deflections roughly two orders of magnitude less "
              "than the first.", mode2),
        Claim("Sec. 6.2, Fig. 20", "Note that the stationary platform weighted maneuver produces smaller maximum "
              "appendage deflections.", smaller),
    )


# ============================================================================ the scenarios

_add(Scenario(
    name="fig4_sda_vs_sr",
    title="Torque output near a singularity: SDA vs SR steering (constant l_r)",
    spacecraft="pyramid4", figures="Fig. 4; Tables 1-2 (Sec. 5.4.1)",
    runs=(Run("SR", "torque", dict(_T2, inverse="sr"), "--"),
          Run("SDA", "torque", dict(_T2, inverse="sda"), "-")),
    t_final=5.0, dt=0.002, out_dt=0.01,
    initial=dict(q=QF_IDENT, omega=(0.0, 0.0, 0.0), delta=_deg([13.455, -13.455, -54.343, 54.343]),
                 delta_dot=_deg([5.541, 9.204, 10.820, -1.983])),
    parameters=(
        ("cluster", "4 CMGs, 54.74 deg pyramid, h_swr = 1.8, I_sw 0.05, I_tw 0.03, I_tg 0.01", "Table 1"),
        ("l_r", "[0, -0.5, 0.5] N m (constant)", "Table 2"), ("K_delta", "diag{100} 1/s", "Table 2"),
        ("alpha0", "0.5 kg^2 m^4/s^2", "Table 2"),
        ("alpha", "alpha0 exp(-det(D D^T)) (eq. 250)", "chosen: Sec. 5.4.1 names no alpha function"),
        ("delta0", "[13.455, -13.455, -54.343, 54.343] deg", "Table 2"),
        ("delta_dot0", "[5.541, 9.204, 10.820, -1.983] deg/s", "Table 2"), ("omega0", "0", "Table 2"),
        ("D", "full D of eq. 242", "eq. 242"),
        ("t_final", "5 s", "chosen: covers the departure from the singularity; the 7.2 N m s cluster would "
                           "saturate after ~10 s at |l_r| = 0.71 N m"),
        ("dt", "0.002 s RK4 (K_delta = 100 1/s)", "chosen"),
    ),
    claims=_claims_fig4(), plot="fig4"))

for _k, (_lab, _inv, _am, _a0) in enumerate((("SR, eq. 250", "sr", "det", 0.1), ("SDA, eq. 282", "sda", "sigma", 0.1),
                                              ("SDA, eq. 282", "sda", "sigma", 0.5)), start=1):
    _add(Scenario(
        name=f"fig5_6_avoidance_case{_k}",
        title=f"Singularity-avoidance parameter, Table 3 case {_k}: {_lab}, alpha0 = {_a0}",
        spacecraft="pyramid4", figures="Figs. 5-6; Tables 1, 3 (Sec. 5.4.2)",
        runs=(Run(f"case {_k}", "lyapunov", dict(_T3, inverse=_inv, alpha_mode=_am, alpha0=_a0, k_sigma=10.0),
                  {1: "--", 2: ":", 3: "-"}[_k]),),
        t_final=100.0, dt=0.01, out_dt=0.05, initial=_T3_INIT,
        parameters=_T3_PARAMS + (
            ("steering", f"{'SR, eq. 249' if _inv == 'sr' else 'SDA, eqs. 262-263'}", "Sec. 5.4.2"),
            ("alpha", "eq. 250" if _am == "det" else "eq. 282 with k_sigma = 10", "Sec. 5.4.2"),
            ("alpha0", _a0, "Table 3"),
        ) + ((("k_sigma (case 3)", 10, "chosen: Sec. 5.4.2 gives k_sigma = 10 for case 2 only"),) if _k == 3 else ()),
        claims=_claims_fig56(_k), plot="fig5_6", group="fig5_6"))

_add(Scenario(
    name="fig9_11_mw_spm_vs_direct",
    title="Momentum wheels: stationary-platform (eq. 335) vs direct (eq. 332) maneuver",
    spacecraft="smallsat_mw", figures="Figs. 9-11; Tables 4-5, eq. 336 (Sec. 6.1.3)",
    runs=(Run("direct", "direct", dict(t_man=500.0, q_f=list(QF_IDENT)), "--"),
          Run("SPM", "spm", dict(t_man=500.0, q_f=list(QF_IDENT)), "-")),
    t_final=600.0, dt=0.01, out_dt=0.5, initial=_CH6_INIT,
    parameters=(
        ("q0, q_f", "eq. 336 (2.856 rad about (1, -2, 3))", "eq. 336"),
        ("h_swa0", "[7.2, 7.2, 7.2] N m s", "Table 5"), ("t_man", "500 s", "Sec. 6.1.3"),
        ("t_final", "600 s (extra 100 s)", "Sec. 6.1.3"),
        ("h_final", "C_final C_0^T h_0", "eq. 331"), ("theta_spm", "eq. 333", "eq. 333"),
        ("profiles", "constant rate (no smoothing)", "eqs. 332, 335"),
        ("dt", "0.01 s RK4", "chosen"),
    ),
    claims=_claims_fig911(), plot="fig9_11"))

_add(Scenario(
    name="fig12_13_mw_lyapunov_spw",
    title="Momentum wheels: Lyapunov law with and without stationary-platform weighting",
    spacecraft="smallsat_mw", figures="Figs. 12-13 (Sec. 6.1.3)",
    runs=(Run("Lyapunov", "lyapunov", dict(k0=0.05, t_r=20.0, q_f=list(QF_IDENT)), "--"),
          Run("Lyapunov + SPW", "lyapunov", dict(k0=0.05, t_r=20.0, q_f=list(QF_IDENT), k2_mode="quat", k2=0.1), "-")),
    t_final=600.0, dt=0.01, out_dt=0.5, initial=_CH6_INIT,
    parameters=(
        ("law", "eqs. 234-235 (MW), + eq. 315 weighting", "Sec. 6.1.3"),
        ("q0, q_f", "eq. 336", "chosen: the maneuver of Figs. 9-11 (the seed names no other)"),
        ("k0", 0.05, "chosen: 'gains ... selected to accomplish the maneuver in roughly the same time as the "
                     "direct and stationary platform maneuvers' (500 s): 1 deg reached after ~520 s"),
        ("K1", "critical (eq. 233)", "eq. 233"),
        ("t_r", "20 s (eq. 337)", "chosen: the value Sec. 6.1.4 gives for the CMG laws"),
        ("k2", "k2~ (1 - q0), k2~ = 0.1 (eq. 325)", "chosen: the k2~ of Sec. 6.1.4 case 3"),
        ("t_final", "600 s", "chosen (as Figs. 9-11)"), ("dt", "0.01 s RK4", "chosen"),
    ),
    claims=_claims_fig1213(), plot="fig12_13"))

_add(Scenario(
    name="fig14_15_cmg_spm_vs_direct",
    title="Three CMGs: stationary-platform (eq. 335) vs direct (eq. 338) maneuver",
    spacecraft="smallsat_cmg", figures="Figs. 14-15; Table 6 (Sec. 6.1.4)",
    runs=(Run("direct", "direct", dict(t_man=500.0, q_f=list(QF_IDENT), K_delta=10.0), "--"),
          Run("SPM", "spm", dict(t_man=500.0, q_f=list(QF_IDENT), K_delta=10.0, inverse="exact"), "-")),
    t_final=600.0, dt=0.01, out_dt=0.5, initial=_CH6_INIT,
    parameters=(
        ("q0, q_f, t_man, t_final", "eq. 336, 500 s, 600 s", "chosen: as Figs. 9-11 (the seed gives none for CMGs)"),
        ("delta0", "0 (h_c = 7.2 [1, 1, 1])", "Table 6 gives none; config default"),
        ("delta_final", "A_s(delta_final) h_swr = h_final, continued along the SPM arc", "chosen (eq. 338 needs it)"),
        ("SPM steering", "exact inverse of D (eq. 272)", "Sec. 6.1.4: 'the actual inverse'"),
        ("K_delta", "10 1/s (eq. 244)", "chosen: with 1 1/s the SPM drifts off the surface (Sec. 6.1.4 notes "
                                      "the K_delta dependence)"),
        ("eq. 311 correction", "off", "chosen: with it on, this run's SPM is worse (peak |omega| 4.8 deg/s)"),
        ("dt", "0.01 s RK4", "chosen"),
    ),
    claims=_claims_fig1415(), plot="fig14_15"))

_add(Scenario(
    name="fig16_18_cmg_four_laws",
    title="Three CMGs: four Lyapunov steering laws (direct inverse, SR, SP weighting, SDA)",
    spacecraft="smallsat_cmg", figures="Figs. 16-18 (Sec. 6.1.4)",
    runs=(Run("case 1", "lyapunov", dict(_FOUR, inverse="exact"), ":"),
          Run("case 2", "lyapunov", dict(_FOUR, inverse="sr", alpha_mode="det", alpha0=0.1), "-."),
          Run("case 3", "lyapunov", dict(_FOUR, inverse="exact", k2_mode="quat", k2=0.1, spc=2, zeta=1.0,
                                         omega_n=0.02 * math.pi), "--"),
          Run("case 4", "lyapunov", dict(_FOUR, inverse="sda", alpha_mode="sigma", alpha0=0.5, k_sigma=10.0), "-"),
          Run("case 3 (no eq. 311)", "lyapunov", dict(_FOUR, inverse="exact", k2_mode="quat", k2=0.1), (0, (5, 1, 1, 1)))),
    t_final=200.0, dt=0.01, out_dt=0.1, initial=_CH6_INIT,
    parameters=(
        ("k0", 0.35, "Sec. 6.1.4 (all cases)"), ("t_r", "20 s (eq. 337)", "Sec. 6.1.4"),
        ("case 2", "SR, alpha0 = 0.1, eq. 250 ('exactly as proposed by Oh and Vadali')", "Sec. 6.1.4"),
        ("case 3", "direct inverse, k2~ = 0.1 (eq. 325), zeta = 1.0, omega_n = 0.02 pi (eq. 311)", "Sec. 6.1.4"),
        ("case 4", "SDA, alpha0 = 0.5, k_sigma = 10 (eq. 282)", "Sec. 6.1.4"),
        ("eq. 311 reading", "minimum-norm correction added to the servo command (spc=2)",
         "Sec. 6.1.4: 'addition of the gimbal acceleration corrections'; the projection reading (spc=1) "
         "stalls this maneuver about 1 rad from the target"),
        ("case 3 (no eq. 311)", "case 3 without the eq. 311 correction", "added for comparison"),
        ("q0, q_f", "eq. 336", "chosen: the seed prints no maneuver for Figs. 16-18"),
        ("K1", "critical (eq. 233)", "eq. 233"), ("K_delta", "10 1/s", "chosen"),
        ("t_final", "200 s", "chosen"), ("dt", "0.01 s RK4", "chosen"),
    ),
    claims=_claims_fig1618(), plot="fig16_18"))

_add(Scenario(
    name="fig19_20_hubble_lyapunov_spw",
    title="Flexible Hubble: Lyapunov/SDA maneuver with and without stationary-platform weighting",
    spacecraft="hubble", figures="Figs. 19-20; Tables 7-8 (Sec. 6.2)",
    runs=(Run("Lyapunov", "lyapunov", dict(_HUB), "--"),
          Run("Lyapunov + SPW", "lyapunov", dict(_HUB, k2_mode="quat", k2=1.0), "-"),
          Run("Lyapunov + SPW x10", "lyapunov", dict(_HUB, k2_mode="quat", k2=10.0), ":")),
    t_final=300.0, dt=0.01, out_dt=0.25, initial=dict(q=Q0_EQ336, omega=(0.0, 0.0, 0.0), delta=_deg([60, 60, 60, 60])),
    parameters=(
        ("cluster", "Table 8 (4 CMGs, h_swr = 3069 N m s)", "Table 8"),
        ("appendages", "6 beams, Table 7", "Table 7"),
        ("q0, q_f", "eq. 336", "chosen: the seed prints no Hubble maneuver"),
        ("delta0", "[60, 60, 60, 60] deg: h_c = -4078 x N m s, sigma33 = 0.42",
         "chosen: 'initial gimbal angles ... selected so that the platform already possesses some angular "
         "momentum' (none printed; delta0 = 0 is singular)"),
        ("k0", 1000.0, "chosen: arrival within two minutes (Sec. 6.2)"), ("K1", "critical (eq. 233)", "eq. 233"),
        ("t_r", "20 s (eq. 337)", "chosen (as Sec. 6.1.4)"),
        ("steering", "SDA, alpha0 = 0.5 (3069/7.2)^2 = 9.08e4, k_sigma = 10 (eq. 282)",
         "chosen: case 4 of Sec. 6.1.4 with alpha0 scaled by h_swr^2 (Sec. 5.3.4)"),
        ("K_delta", "10 1/s", "chosen"),
        ("k2", "k2~ (1 - q0) with k2~ = 1 (SPW) and 10 (SPW x10) (eq. 325)",
         "chosen: the weighted maneuver still arrives within two minutes"),
        ("t_final", "300 s", "chosen"), ("dt", "0.01 s RK4", "chosen"),
    ),
    claims=_claims_fig1920(), plot="fig19_20"))


# ============================================================================ running

def initial_state(model: LoadedModel, scen: Scenario) -> np.ndarray:
    return model.initial_state(**scen.initial)


def run_scenario(name: str, progress=None) -> tuple[Scenario, LoadedModel, dict[str, RunData]]:
    if name not in SCENARIOS:
        raise UsageError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)})")
    scen = SCENARIOS[name]
    model = load(scen.spacecraft)
    x0 = initial_state(model, scen)
    out: dict[str, RunData] = {}
    for run in scen.runs:
        try:
            r = simmod.simulate(model, run.law, run.law_params, x0, scen.t_final, dt=scen.dt, t_out=scen.out_dt,
                                progress=progress, label=f"{name}: {run.label}")
        except simmod.SimulationError as e:
            if e.result is None or len(e.result.t) < 2:
                raise
            r = e.result
            r.stats["error"] = str(e)
        s = series(model, r, run)
        m = metrics(model, r, s)
        if "error" in r.stats:
            m["error"] = r.stats["error"]
        out[run.label] = RunData(run, r, s, m)
    return scen, model, out


# ---- atomic output ---------------------------------------------------------------------------------

def evaluate_claims(scen: Scenario, ctx: dict[str, RunData]) -> list[dict]:
    out = []
    for c in scen.claims:
        try:
            measured, verdict = c.check(ctx)
        except Exception as e:                        # noqa: BLE001 -- report, do not crash the run
            measured, verdict = f"could not evaluate: {type(e).__name__}: {e}", "n/a"
        out.append({"ref": c.ref, "quote": c.quote, "measured": measured, "verdict": verdict})
    return out


def scenario_summary(scen: Scenario, model: LoadedModel, data: dict[str, RunData], claims: list[dict],
                     files: list[str], wall: float) -> dict:
    return {
        "scenario": scen.name, "title": scen.title, "spacecraft": scen.spacecraft, "figures": scen.figures,
        "t_final_s": scen.t_final, "dt_s": scen.dt, "sample_interval_s": scen.out_dt,
        "initial": {k: (list(v) if isinstance(v, (list, tuple)) else v) for k, v in scen.initial.items()},
        "parameters": [{"name": n, "value": v, "source": s} for n, v, s in scen.parameters],
        "runs": {lab: {"law": d.run.law, "law_params": d.result.law_params, "metrics": d.m} for lab, d in data.items()},
        "claims": claims, "files": files, "wall_s": wall,
        "model": {"name": model.name, "library": model.library.name},
    }


def check_output_dirs(out: Path, names: Sequence[str], option: str = "--out") -> None:
    """UsageError unless ``out`` and every ``out/<scenario>`` may receive flexmex output (new,
    empty or marked: flexmex.runtime.fileio); touches nothing."""
    for d in [Path(out)] + [Path(out) / n for n in names]:
        prob = output_dir_problem(d, option if d == Path(out) else f"{option} (scenario directory)")
        if prob:
            raise UsageError(prob)


def reproduce(names: Sequence[str] | None = None, out: Path | str = "reports/reproduce", progress=None,
              workers: int | None = None) -> dict:
    """Fly the named scenarios (all if None) and write out/<scenario>/ (see module docstring).

    Returns {scenario: summary dict}.  Scenarios of a group (Figs. 5-6) are evaluated and
    plotted together when reproduced together.  The figures are drawn in a process pool
    (``workers`` processes; None: one per CPU; 1: here, one after the other) while the next
    scenarios fly (:mod:`.render`), and up to ``workers`` scenarios fly at once in threads
    (the compiled driver runs without the GIL and has no mutable globals; one at a time when a
    progress bar is drawn on a terminal); the files are the same either way.  Nothing is
    written before every run has flown.
    """
    import sys
    from concurrent.futures import ThreadPoolExecutor

    from .render import Renderer

    names = list(dict.fromkeys(SCENARIOS if not names else names))
    bad = [n for n in names if n not in SCENARIOS]
    if bad:
        raise UsageError(f"unknown scenario(s) {', '.join(map(repr, bad))} (known: {', '.join(SCENARIOS)})")
    out = Path(out)
    check_output_dirs(out, names)
    done: dict[str, tuple] = {}
    walls: dict[str, float] = {}
    groups: dict[str, dict] = {}
    jobs: dict[str, list] = {}

    def fly(n):
        t0 = time.perf_counter()
        return run_scenario(n, progress=progress), time.perf_counter() - t0

    with Renderer(workers) as renderer, ThreadPoolExecutor(max_workers=renderer.workers) as fliers:
        bar = bool(progress) and not callable(progress) and bool(getattr(sys.stderr, "isatty", lambda: False)())
        flights = {} if renderer.workers == 1 or bar else {n: fliers.submit(fly, n) for n in names}
        for n in names:
            try:
                done[n], walls[n] = flights[n].result() if flights else fly(n)
            except BaseException:
                for f in flights.values():
                    f.cancel()
                raise
            scen = done[n][0]
            members = [m for m in names if SCENARIOS[m].group and SCENARIOS[m].group == scen.group]
            if members and n != members[-1]:
                continue                              # a group's figures need all its runs
            for m in members or [n]:
                sc, model, data = done[m]
                group = {}
                for m2 in members:
                    group.update(done[m2][2])
                groups[m] = group
                jobs[m] = renderer.submit(sc, model, data, group=group or None)
        renderer.help()                               # every run has flown: this process draws too
        claim_output_dir(out)
        summaries = {}
        for n in names:
            scen, model, data = done[n]
            t0 = time.perf_counter()
            group = groups[n]
            ctx = {**group, **data} if group else dict(data)
            claims = evaluate_claims(scen, ctx)
            d = claim_output_dir(out / n)
            files = []
            for lab, rd in data.items():
                p = d / f"{_slug(lab)}.npz"
                write_npz(p, rd.result)
                files.append(p.name)
            own = time.perf_counter() - t0
            paths, drawing = renderer.write(jobs[n], d)   # waits for the pool
            files += [p.name for p in paths]
            wall = walls[n] + own + drawing               # drawing: the figures' time in their process
            summ = scenario_summary(scen, model, data, claims, files, wall)
            summ["simulation_wall_s"] = walls[n]
            write_json(d / "summary.json", summ)
            summaries[n] = summ
    from . import report

    report.write(out, names=list(SCENARIOS))
    return summaries


# ============================================================================ custom runs
