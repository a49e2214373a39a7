"""The flop counter behind the benchmarks' "x bound" columns (benchmarks/_machine.py): binary
+ - * / as written, unary signs and literal folds not counted, hex float literals read as
numbers (a hex exponent's sign is not a subtraction), and the model's own sin/cos counted per
angle from the generated file."""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import _machine  # noqa: E402


def test_counts_binary_operators_only():
    c = ("static int f_(const double *restrict x, double *restrict y)\n{\n"
         "    const double t0 = -x[0]*x[1] + x[2];\n"
         "    const double t1 = (x[0] - 1.0/3.0)*t0;   /* 1.0/3.0 folds */\n"
         "    y[0] = t1/t0 - -t0;\n    return 0;\n}\n")
    d = _machine.c_flops(c, "f_")
    assert (d["mul"], d["add"], d["div"]) == (2, 3, 1)


def test_hex_float_literals_are_numbers():
    c = ("void g_(double x, double *y)\n{\n"
         "    const double kd = (x * 0x1.45f306dc9c883p-1 + 0x1.8p52) - 0x1.8p52;\n"
         "    *y = kd * 0x1.0b4611a600000p-34;\n}\n")
    d = _machine.c_flops(c, "g_")
    assert (d["mul"], d["add"], d["div"]) == (2, 2, 0)


def test_own_sincos_per_angle_and_angles_per_call():
    name = "smallsat_cmg"
    c = (ROOT / "generated" / name / f"{name}.c").read_text()
    per = _machine.own_trig_flops(c, name)
    # the reduction (16), x^2, x^4, x^8 (3), -S and C Estrin-wise (12 + 10), 0.5 x^2 (1),
    # sin and cos with their tails (6 + 1 + 7): 56; a template change must change this on purpose
    assert per == 56
    # three gimbal angles, padded to one call of the four-lane routine
    assert _machine.trig_angles(c, f"{name}_rhs_core_") == 4
    mw = (ROOT / "generated" / "smallsat_mw" / "smallsat_mw.c").read_text()
    assert _machine.trig_angles(mw, "smallsat_mw_rhs_core_") == 0
