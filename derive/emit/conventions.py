"""The frame and sign conventions of a generated model, said where a user looks: the
manifest's ``conventions`` section and a comment block of ``<name>.h``.

Each statement is what the derivation does (checked against the code it describes):

* quaternion: ``derive/kinematics.py`` quaternion_rate_matrix (q_dot = 1/2 q (x) (0, omega),
  Hamilton product, scalar first); the runtime's C_bi(q) (``runtime/laws_ref.py`` quat_dcm,
  seed eq. 366) is the transpose of the rotation R(q) that takes body components to inertial;
* gimbal: ``derive/kinematics.py`` device_axes (a right-handed rotation by delta about a_g);
* hub: ``derive/spec.py`` (the hub includes the device masses, seed eq. 2) and
  ``derive/energy.py`` (devices and appendages are bodies of their own; beam_body integrates
  the appendage's mass elements, rigid motion included).

ASCII only (the header is ASCII); tests/test_simulate_cli.py checks both outputs carry it.
"""
from __future__ import annotations

import textwrap

CONVENTIONS = (
    ("frames",
     "Every vector and matrix is in body-frame components (the hub frame F_b), SI units; moments and "
     "angular momenta are about the body origin (not necessarily the mass centre)."),
    ("quaternion",
     "q = (q_0, q_1, q_2, q_3), scalar first, Hamilton product (i j = k): the attitude of the body frame "
     "relative to the inertial frame, v_inertial = R(q) v_body with R(q) = (q_0^2 - e.e) 1 + 2 e e^T "
     "+ 2 q_0 e^x, e = (q_1, q_2, q_3); kinematics q_dot = 1/2 q (x) (0, omega), omega the body angular "
     "velocity in body components (seed eqs. 61-62). C_bi(q) of seed eq. 366 is R(q)^T. The model does "
     "not normalise q: |q| drifts with the integration error."),
    ("gimbal",
     "Device axes at gimbal angle delta: a_s = cos(delta) a_s0 - sin(delta) a_t0, a_t = cos(delta) a_t0 "
     "+ sin(delta) a_s0, a_g fixed, with a_t0 = a_s0 x a_g: a right-handed rotation by delta about a_g "
     "(seed eqs. 25-30). a_s0, a_g are the spacecraft file's spin_axis, gimbal_axis."),
    ("hub",
     "The hub's mass m, first moment c and inertia I (about the body origin) include the translational "
     "(parallel-axis) contribution of the device masses (seed eq. 2) and nothing else: the devices' own "
     "inertias (I_sw, I_tw, I_sg, I_gg, I_tg, about their mass centres) and the appendages' rigid mass "
     "and inertia are not in them; they are added by the derivation (each device and each appendage is "
     "a body of its own; an appendage's kinetic energy is the integral over its mass elements, rigid "
     "motion included)."),
)


def manifest_section() -> dict:
    """The manifest's ``conventions``: {topic: statement}."""
    return {k: v for k, v in CONVENTIONS}


def header_lines(width: int = 92) -> list[str]:
    """The statements wrapped for the comment block of ``<name>.h`` (ASCII, no comment delimiters)."""
    out = []
    for key, text in CONVENTIONS:
        assert text.isascii() and "*/" not in text and "/*" not in text and "??" not in text
        out += textwrap.wrap(f"{key}: {text}", width=width, subsequent_indent="  ", break_on_hyphens=False)
    return out
