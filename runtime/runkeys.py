"""The keys of a custom run (``flexmex simulate --set``): initial conditions and integration keys,
with what ``--help`` / ``--list`` say of each.  A leaf shared by :mod:`flexmex.runtime.runs` (which
reads the values) and :mod:`flexmex.runtime.simhelp` (which renders the tables)."""
from __future__ import annotations

Q0_EQ336 = (0.1423, 0.2645, -0.5291, 0.7936)     # seed eq. 336 (scalar first, eq. 363): the default start

INITIAL_KEYS = {"q0": 4, "omega0": 3, "delta0": None, "delta_dot0": None, "omega_swr0": None, "nu0": None,
                "mu0": None}
_INIT_ARG = {"q0": "q", "omega0": "omega", "delta0": "delta", "delta_dot0": "delta_dot", "omega_swr0": "omega_swr",
             "nu0": "nu", "mu0": "mu"}
RUN_KEYS = ("dt", "t_out", "rtol", "atol")
# what `flexmex simulate --help` / `--list` say about them (runtime/simhelp.py):
# base -> (unit, default, how the key is indexed, meaning)
INITIAL_DOC = {
    "q0": ("1", "seed eq. 336: " + ", ".join(f"{v:g}" for v in Q0_EQ336), "q0_0..q0_3",
           "attitude quaternion, body relative to inertial, scalar first (normalised)"),
    "omega0": ("rad/s", "0 (at rest)", "omega0_x, omega0_y, omega0_z", "body angular velocity"),
    "delta0": ("rad", "the spacecraft file's delta0", "delta0_1.. (gimballed devices in order)", "gimbal angle"),
    "delta_dot0": ("rad/s", "0", "delta_dot0_1.. (gimballed devices in order)", "gimbal rate"),
    "omega_swr0": ("rad/s", "the spacecraft file's rotor rate", "omega_swr0_1.. (free-spin devices in order)",
                   "rotor rate relative to the gimbal"),
    "nu0": ("m", "0 (undeformed)", "nu0_0.. (0-based over all modes, appendage by appendage)", "modal amplitude"),
    "mu0": ("m/s", "0", "mu0_0.. (as nu0)", "modal rate"),
}
RUN_DOC = {
    "dt": ("s", "0.01", "step (rk4) or control interval (cvodes)"),
    "t_out": ("s", "t_final/2000 rounded to dt (at least dt)", "sample interval of the trajectory"),
    "rtol": ("1", "1e-8", "relative tolerance (dp54, cvodes)"),
    "atol": ("1", "1e-10", "absolute tolerance (dp54, cvodes)"),
}
DEFAULT_START = ("the attitude of seed eq. 336 (q0 = " + ", ".join(f"{v:g}" for v in Q0_EQ336) + ") at rest "
                 "(omega0 = 0, v = 0), the gimbals at the spacecraft file's initial angles (delta0_deg), the "
                 "rotors at its rates (omega_swr / h_swr), the appendages undeformed and at rest")
