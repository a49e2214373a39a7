"""Chapter 6 of the seed (Ford 1997), eqs. 326-338, and Tables 1-8 as printed.

Mode shapes of the cantilevered beam (326-330), the direct and stationary-platform cluster
maneuvers (331-335), the quaternions of the small-satellite example (336), the cubic input
smoothing (337), the CMG direct maneuver (338).  Tables 1-3 belong to Sec. 5.4 but are kept
here with the other tables.  Numbers quoted in the running text of Chapters 5-6 that the
check tests are collected in ``QUOTED``.

As in :mod:`flexmex.derive.seed.ch5`: printed forms only, numpy, reading decisions in docstrings.
Table values are copied digit for digit (including evident misprints, which are noted).
"""
from __future__ import annotations

import math

import numpy as np

PRINTED: dict[str, str] = {
    "eq326": r"\psi_i(x) = \cosh(\lambda_i x) - \cos(\lambda_i x) - c_i(\sinh(\lambda_i x) - \sin(\lambda_i x))",
    "eq327": r"c_i = \frac{\cosh(\lambda_i l) + \cos(\lambda_i l)}{\sinh(\lambda_i l) + \sin(\lambda_i l)}",
    "eq328": r"\cos \lambda l \cosh \lambda l + 1 = 0",
    "eq329": r"\lambda_1 l = 1.8751,\ \lambda_2 l = 4.6941,\ \lambda_3 l = 7.8548,\ \lambda_4 l = 10.996",
    "eq330": r"\omega_i = \frac{(\lambda_i l)^2}{l^2} \sqrt{\frac{EI}{\rho}}",
    "eq331": r"\mathbf{h}_{final} = \mathbf{C}_{final} \mathbf{C}_0^T \mathbf{h}_0",
    "eq332": r"\dot{\mathbf{h}}_c = \frac{\mathbf{h}_{final} - \mathbf{h}_0}{t_{man}}",
    "eq333": r"\theta_{spm} = \arccos\left(\frac{\mathbf{h}_0^T \mathbf{h}_{final}}{\|\mathbf{h}_0\| \|\mathbf{h}_{final}\|}\right)",
    "eq334": r"\hat{\mathbf{e}}_{spm} = \frac{\mathbf{h}_c \times \mathbf{h}_{final}}{\|\mathbf{h}_c \times \mathbf{h}_{final}\|}",
    "eq335": r"\dot{\mathbf{h}}_c = \hat{\mathbf{e}}_{spm} \times \mathbf{h}_c \left(\frac{\theta_{spm}}{t_{man}}\right)",
    "eq336": r"\mathbf{q}_0 = [0.1423, 0.2645, -0.5291, 0.7936]^T, \quad \mathbf{q}_f = [1, 0, 0, 0]^T",
    "eq337": r"k_{sm} = 3 \left( \frac{t}{t_r} \right)^2 - 2 \left( \frac{t}{t_r} \right)^3, \ 0 \leq t < t_r; \quad k_{sm} = 1, \ t \geq t_r",
    "eq338": r"\dot{\delta} = \frac{\delta_{final} - \delta_0}{t_{man}}",
}


def eq_326(x, lam, c, fn=None):
    r"""psi_i(x) = cosh(lam x) - cos(lam x) - c (sinh(lam x) - sin(lam x))  (eq. 326).

    ``fn``: the module of cosh/cos/sinh/sin (default numpy on float arrays; the check passes
    sympy, to differentiate the printed form exactly, or mpmath)."""
    if fn is None:
        fn, x = np, np.asarray(x, float)
    return fn.cosh(lam * x) - fn.cos(lam * x) - c * (fn.sinh(lam * x) - fn.sin(lam * x))


def eq_327(lam, l, fn=math):
    r"""c_i = (cosh(lam l) + cos(lam l)) / (sinh(lam l) + sin(lam l))  (eq. 327)."""
    b = lam * l
    return (fn.cosh(b) + fn.cos(b)) / (fn.sinh(b) + fn.sin(b))


def eq_328(beta, fn=math):
    r"""cos(beta) cosh(beta) + 1  (eq. 328, beta = lambda l; printed = 0)."""
    return fn.cos(beta) * fn.cosh(beta) + 1


EQ329 = (1.8751, 4.6941, 7.8548, 10.996)      # eq. 329, lambda_i l as printed


def eq_329():
    r"""The four printed roots of eq. 328 (eq. 329)."""
    return EQ329


def eq_330(beta, l, EI, rho):
    r"""omega_i = (lambda_i l)^2 / l^2 sqrt(EI/rho)  (eq. 330), rad/s."""
    return beta ** 2 / l ** 2 * math.sqrt(EI / rho)


def eq_331(C_final, C_0, h_0):
    r"""h_final = C_final C_0^T h_0  (eq. 331); C = C_bi (inertial -> body components)."""
    return C_final @ C_0.T @ h_0


def eq_332(h_final, h_0, t_man):
    r"""h_c_dot = (h_final - h_0) / t_man  (eq. 332)."""
    return (h_final - h_0) / t_man


def eq_333(h_0, h_final):
    r"""theta_spm = arccos(h_0^T h_final / (|h_0| |h_final|))  (eq. 333)."""
    return math.acos(float(np.clip(h_0 @ h_final / (np.linalg.norm(h_0) * np.linalg.norm(h_final)), -1, 1)))


def eq_334(h_c, h_final):
    r"""e_spm = h_c x h_final / |h_c x h_final|  (eq. 334)."""
    e = np.cross(h_c, h_final)
    return e / np.linalg.norm(e)


def eq_335(h_c, h_final, theta_spm, t_man):
    r"""h_c_dot = e_spm x h_c (theta_spm / t_man)  (eq. 335), e_spm from eq. 334 at the current h_c."""
    return np.cross(eq_334(h_c, h_final), h_c) * (theta_spm / t_man)


EQ336_Q0 = (0.1423, 0.2645, -0.5291, 0.7936)   # eq. 336, scalar first (eq. 363)
EQ336_QF = (1.0, 0.0, 0.0, 0.0)


def eq_337(t, t_r):
    r"""k_sm = 3 (t/t_r)^2 - 2 (t/t_r)^3 for 0 <= t < t_r, 1 for t >= t_r  (eq. 337)."""
    tau = t / t_r
    return 3 * tau ** 2 - 2 * tau ** 3 if t < t_r else 1.0


def eq_338(delta_final, delta_0, t_man):
    r"""delta_dot = (delta_final - delta_0) / t_man  (eq. 338)."""
    return (np.asarray(delta_final) - delta_0) / t_man


# ----------------------------------------------------------------------------- tables (as printed)

_D2R = math.pi / 180.0

TABLE1 = {  # Spacecraft physical data for singularity avoidance example (p. 69)
    "h_swr": [1.8, 1.8, 1.8, 1.8],                  # kg m^2/s
    "I": [86.215, 85.070, 113.565],                 # diag, kg m^2
    "I_sw": [0.05, 0.05, 0.05, 0.05],
    "I_tw": [0.03, 0.03, 0.03, 0.03],
    "I_tg": [0.01, 0.01, 0.01, 0.01],
    "I_sg": [0.0, 0.0, 0.0, 0.0],
    "I_gg": [0.0, 0.0, 0.0, 0.0],
    "pyramid_angle_deg": 54.74,
}

TABLE2 = {  # SDA example simulation data (p. 70)
    "K_delta": [100.0, 100.0, 100.0, 100.0],        # diag, 1/s
    "alpha0": 0.5,                                  # kg^2 m^4/s^2
    "delta0_deg": [13.455, -13.455, -54.343, 54.343],
    "delta_dot0_deg_s": [5.541, 9.204, 10.820, -1.983],
    "omega0_deg_s": [0.0, 0.0, 0.0],
    "l_r": [0.0, -0.5, 0.5],                        # N m
    "singular_direction": [1.0, 1.0, 1.0],          # Sec. 5.4.1 text
}

TABLE3 = {  # Singularity avoidance parameter comparison data (p. 72)
    "k0": 1.0,
    "K_delta": [1.0, 1.0, 1.0, 1.0],
    "alpha0_cases_1_2": 0.1,
    "alpha0_case_3": 0.5,
    "delta0_deg": [-90.0, 0.0, 90.0, 0.0],
    "delta_dot0_deg_s": [0.0, 0.0, 0.0, 0.0],
    "omega0_deg_s": [0.0, 0.0, 0.0],
    "omega_f_deg_s": [0.0, 0.0, 0.0],
    "q0": [0.5, 0.5, 0.5, 0.5],
    "qf": [0.0, 0.0, 0.0, 1.0],
    "k_sigma_case_2": 10.0,                          # Sec. 5.4.2 text
}

TABLE4 = {  # Physical data for the small flexible satellite (p. 87)
    "m": 100.0,
    "I": [86.215, 85.070, 113.565],
    "I_sw": [0.05, 0.05, 0.05],
    "b": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "r0": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "n": [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    "rho": [0.1, 0.1, 0.1],
    "l": [1.0, 1.0, 1.0],
    "EI": [0.0031935, 0.0031935, 0.0031935],
}

TABLE5 = {  # Cluster data for the small satellite with momentum wheels (p. 90)
    "I_sw": [0.05, 0.05, 0.05],
    "a_s": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "h_swa0": [7.2, 7.2, 7.2],
}

TABLE6 = {  # Cluster data for small satellite with CMGs (p. 98)
    "I_sw": [0.05, 0.05, 0.05],
    "I_tw": [0.03, 0.03, 0.03],
    "I_tg": [0.01, 0.01, 0.01],
    "I_sg": [0.0, 0.0, 0.0],
    "I_gg": [0.0, 0.0, 0.0],
    "a_s0": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    "a_g": [[0, 1, 0], [0, 0, 1], [1, 0, 0]],
    "h_swr": [7.2, 7.2, 7.2],
}

TABLE7 = {  # Flexible Hubble Space Telescope physical data (p. 106)
    "m": 10788.0,
    "I": [[68322.26, 37.15, -1283.81], [37.15, 74130.14, 53.96], [-1283.81, 53.96, 23504.51]],
    "b": [[0, 4.0, 1.1], [0, 4.0, 1.1], [0, -4.0, 1.1], [0, -4.0, 1.1], [0, 2.0, 1.1], [0, -2.0, 1.1]],
    "r0": [[0, 0, 4.0], [0, 0, -4.0], [0, 0, 4.0], [0, 0, -4.0], [0, 2.0, 0], [0, -2.0, 0]],
    "n": [[0, 1, 0], [0, -1, 0], [0, 1, 0], [0, -1, 0], [1, 0, 0], [-1, 0, 0]],
    "rho": [3.0625, 3.0625, 3.0625, 3.0625, 6.125, 6.125],
    "l": [4.0, 4.0, 4.0, 4.0, 2.0, 2.0],
    "EI": [25.037, 25.037, 25.037, 25.037, 50.074, 50.074],
}

_X, _Y, _R2 = math.cos(70 * _D2R), math.sin(70 * _D2R), math.sqrt(2.0)
TABLE8 = {  # Hubble Space Telescope CMG cluster data (p. 109), lists exactly as printed
    "I_sw": [8.62, 8.62, 8.62],                      # printed with 3 entries for 4 CMGs
    "I_tw_printed": "diag{4.31, 4, 31, 4.31}",       # misprint "4, 31" kept verbatim
    "I_tw": [4.31, 4.31, 4.31],                      # reading: "4, 31" -> 4.31 (3 entries as printed)
    "I_sg_gg_tg": [0.0, 0.0, 0.0, 0.0],
    "a_s0": [[-_Y / _R2, -_Y / _R2, _X], [-_Y / _R2, -_Y / _R2, -_X],
             [-_Y / _R2, _Y / _R2, _X], [-_Y / _R2, _Y / _R2, -_X]],
    "a_g": [[_X / _R2, _X / _R2, _Y], [_X / _R2, _X / _R2, -_Y],
            [_X / _R2, -_X / _R2, _Y], [_X / _R2, -_X / _R2, -_Y]],
    "h_swr": [3069.0, 3069.0, 3069.0],               # printed with 3 entries for 4 CMGs
}

# Numbers quoted in the running text (Chapters 5-6, Appendix D) that the check tests.
QUOTED = {
    "table4_first_mode_period_s": 10.0,              # Sec. 6.1.1: "first mode period of approximately 10 seconds"
    "fig11_first_mode_Hz": 0.1,                      # Sec. 6.1.3: "the 0.1 Hz first modal frequency"
    "hubble_in_plane_Hz": 0.4,                       # Sec. 6.2 (appendages 5, 6 by geometry)
    "hubble_out_of_plane_Hz": 0.1,                   # Sec. 6.2 (appendages 1-4)
    "mode2_over_mode1": 6.0,                         # Sec. 6.1.2: "about six times"
    "spm_axis": (1.0, -2.0, 3.0),                    # Sec. 6.1.3
    "spm_angle_rad": 2.856,                          # Sec. 6.1.3
    "t_man_s": 500.0,
    "ortho_cmg_max_norm_over_hswr": math.sqrt(6.0),  # Sec. 6.1.4, eq. 412
    "ortho_cmg_max_component_over_hswr": 2.0,        # Sec. 6.1.4, Appendix D
    "ortho_cmg_max_on_principal_axis_over_hswr": 1.0,  # Sec. 6.1.4
    "D_terms_orders_of_magnitude": 7.0,              # Sec. 5.3.4: "roughly seven orders of magnitude"
    "table3_maneuver_time_s": 50.0,                  # Sec. 5.4.2: "nearly identical at the 50 second point"
}
