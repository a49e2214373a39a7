"""The driver's flat-array layout, read from the one place it is written: the X-macro lists of
``runtime/csrc/driver.c`` (``FX_IP_SLOTS``, ``FX_DP_SLOTS``, ``CL_STRIDE``, ``AUX_BASE``) and
``FX_NMAX`` of ``laws.h``.

The C side makes its enums from those lists; this module makes the Python tables (slot name ->
index in ``ip``, slot name -> offset in ``dp``) from the same text, so an offset exists once.
:func:`flexmex.runtime.sim.check_slot_tables` still compares them with the compiled library's own
``fx_drv_slots`` (a stale build cannot pass)."""
from __future__ import annotations

import re
from pathlib import Path

CSRC = Path(__file__).resolve().parent / "csrc"


def _macro_body(text: str, name: str) -> str:
    m = re.search(rf"#define\s+{name}\(X\)((?:[^\n]*\\\n)*[^\n]*)", text)
    if not m:
        raise RuntimeError(f"runtime/csrc: #define {name}(X) not found")
    return m.group(1).replace("\\\n", " ")


def _int_define(text: str, name: str) -> int:
    m = re.search(rf"#define\s+{name}\s+(\d+)", text)
    if not m:
        raise RuntimeError(f"runtime/csrc: #define {name} <integer> not found")
    return int(m.group(1))


def read_tables(csrc: Path = CSRC) -> tuple[dict[str, int], dict[str, int], int, int, int, int]:
    """(IP, DP, N_DP, NMAX, CL_STRIDE, AUX_BASE) from driver.c and laws.h."""
    drv = (csrc / "driver.c").read_text()
    nmax = _int_define((csrc / "laws.h").read_text(), "FX_NMAX")
    ip_names = re.findall(r"X\((\w+)\)", _macro_body(drv, "FX_IP_SLOTS"))
    ip = {n: i for i, n in enumerate(ip_names)}
    dp, off = {}, 0
    for name, length in re.findall(r"X\((\w+),\s*(\w+)\)", _macro_body(drv, "FX_DP_SLOTS")):
        dp[name] = off
        off += nmax if length == "FX_NMAX" else int(length)
    return ip, dp, off, nmax, _int_define(drv, "CL_STRIDE"), _int_define(drv, "AUX_BASE")


IP, DP, N_DP, NMAX, CL_STRIDE, AUX_BASE = read_tables()
