"""Helpers of bench_rhs.py / bench_jac.py: the flop count of a generated C function, the
core clock measured on this machine, and the two-multiply-pipe bound (issue 13).

* :func:`c_flops` counts the floating-point operations of one C function's body as written
  (binary ``+ - * /``; a unary minus is a sign flip, not counted; a division of two literals
  is folded by the compiler, not counted) and the libm calls (sqrt, sin, cos, ...) apart.
  The generated straight-line code has literal array indices only, so every operator in it is
  one double operation executed once per call.
* :func:`clock_hz` times a chain of dependent integer adds (1 cycle each on every x86-64 core
  since the Pentium 4) in inline assembly, in process CPU time (like the benchmarks' loops, so
  time the process is not running does not count); elsewhere, or if that fails,
  /proc/cpuinfo's ``cpu MHz``.  It is the clock the timed code runs at, turbo included.
* bound = flops / 2 per cycle at that clock: two multiply (FMA) pipes kept busy by scalar
  code, the yardstick of the issue; the multiple is the measured median / bound.
"""
from __future__ import annotations

import os
import re
import statistics
import subprocess
import tempfile
from pathlib import Path

CALLS = ("sqrt", "sin", "cos", "tan", "exp", "log", "atan2", "asin", "acos", "atan", "pow", "fabs")

_TOKEN = re.compile(r"\s*(?:(0[xX][0-9a-fA-F]*\.?[0-9a-fA-F]*[pP][-+]?\d+|\d+\.\d*(?:[eE][-+]?\d+)?"
                    r"|\d+(?:[eE][-+]?\d+)?)|([A-Za-z_]\w*)|(\S))")      # hex floats (0x1.8p52) too


def function_body(c_text: str, fname: str) -> str:
    """The body of ``fname`` (its definition, not a prototype) in ``c_text``."""
    m = re.search(rf"^[^\n;]*\b{re.escape(fname)}\([^)]*\)\s*\{{[ \t]*\n", c_text, re.M)
    if not m:
        raise KeyError(fname)
    end = re.compile(r"\n\}[^\n]*\n").search(c_text, m.end())
    return c_text[m.end():end.start() if end else len(c_text)]


def c_flops(c_text: str, fname: str) -> dict:
    """{'add': n, 'mul': n, 'div': n, 'calls': {name: n}, 'flops': add + mul + div} of one
    function body (see the module docstring)."""
    out = {"add": 0, "mul": 0, "div": 0}
    calls: dict = {}
    body = re.sub(r"/\*.*?\*/|//[^\n]*", " ", function_body(c_text, fname), flags=re.S)
    for stmt in body.split(";"):                     # statements, not lines: some span lines
        s = " ".join(stmt.split())
        s = s.lstrip("{} ")
        if s.startswith(("for ", "for(", "return")) or not s:
            continue
        if s.startswith("if ") and "0.0" not in s:
            continue
        # expressions only: from the '=' of an assignment (or the condition of an if)
        if "=" in s and not s.startswith("if"):
            s = s.split("=", 1)[1]
        toks = []
        for num, ident, op in _TOKEN.findall(s):
            toks.append(("n", num) if num else ("i", ident) if ident else ("o", op))
        for k, (kind, val) in enumerate(toks):
            if kind == "i" and val in CALLS and k + 1 < len(toks) and toks[k + 1] == ("o", "("):
                calls[val] = calls.get(val, 0) + 1
            if kind != "o" or val not in "+-*/":
                continue
            prev = toks[k - 1] if k else ("o", "=")
            if prev[0] == "o" and prev[1] not in ")]":
                continue                                     # unary sign
            if val in "&|<>=!":
                continue
            nxt = toks[k + 1] if k + 1 < len(toks) else ("o", "")
            if val == "/" and prev[0] == "n" and nxt[0] == "n":
                continue                                     # a literal folded at compile time
            # a comparison like '> 0.0' never reaches here ('>' is not in '+-*/')
            out["add" if val in "+-" else "mul" if val == "*" else "div"] += 1
    out["calls"] = calls
    out["flops"] = out["add"] + out["mul"] + out["div"]
    return out



def program_flops(c_text: str, fname: str) -> dict:
    """c_flops of ``fname`` plus those of the static parts it is cut into, ``fname`` + ``k_``
    for k = 0, 1, ... (the emitter splits a long ``<name>_prepare_`` into 400-statement functions
    that the outer one calls); the same keys as c_flops."""
    parts = [fname] + [f"{fname}{k}_" for k in range(10_000)
                       if re.search(rf"\b{re.escape(fname)}{k}_\(", c_text)]
    out = {"add": 0, "mul": 0, "div": 0, "calls": {}}
    for f in parts:
        d = c_flops(c_text, f)
        for key in ("add", "mul", "div"):
            out[key] += d[key]
        for name, n in d["calls"].items():
            out["calls"][name] = out["calls"].get(name, 0) + n
    out["flops"] = out["add"] + out["mul"] + out["div"]
    return out

def own_trig_flops(c_text: str, name: str) -> int:
    """Floating-point operations per angle of the model's own sin/cos (``<name>_sincos_``,
    templates/sincos.c.j2) on its path for |x| <= 2^20: the Cody-Waite reduction, both kernels
    and their tails, counted as :func:`c_flops` counts (``<name>_sincos4_`` does the same
    operations lane by lane).  Not counted: the range test, the libm fallback beyond 2^20 and
    the quadrant selects (integer tests and sign flips)."""
    body = function_body(c_text, f"{name}_sincos_")
    body = "\n".join(line for line in body.splitlines() if "?" not in line)
    return c_flops(f"void fx_trig_(void)\n{{\n{body}\n}}\n", "fx_trig_")["flops"]


def trig_angles(c_text: str, fname: str) -> int:
    """How many angles one call of ``fname`` puts through the model's own sin/cos: 4 per
    ``<name>_sincos4_`` call (padding lanes are computed too), 1 per ``<name>_sincos_`` call."""
    body = re.sub(r"/\*.*?\*/|//[^\n]*", " ", function_body(c_text, fname), flags=re.S)
    return 4 * len(re.findall(r"\b\w+_sincos4_\(", body)) + len(re.findall(r"\b\w+_sincos_\(", body))


_PROBE = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
int main(void)
{
    long i, n = 20000000;
    unsigned long a = 1, b = 3;
    int r;
    for (r = 0; r < 7; ++r) {
        double t0 = now();
        for (i = 0; i < n; ++i)
            __asm__ volatile("add %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\t"
                             "add %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\tadd %1, %0\n\tadd %1, %0"
                             : "+r"(a) : "r"(b));
        printf("%.6g\n", 10.0 * (double)n / (now() - t0));
    }
    return (int)(a & 1u) * 0;
}
"""


def clock_hz(cc: str = "gcc") -> tuple[float, str]:
    """(Hz, how it was found): the median of 7 timed chains of 2e8 dependent adds."""
    if os.uname().machine in ("x86_64", "amd64"):
        with tempfile.TemporaryDirectory(prefix="clock_") as d:
            src, exe = Path(d) / "probe.c", Path(d) / "probe"
            src.write_text(_PROBE)
            try:
                subprocess.run([cc, "-std=gnu99", "-O1", str(src), "-o", str(exe)], check=True, capture_output=True)
                out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split()
                return statistics.median(float(v) for v in out), "dependent integer adds (1 cycle each)"
            except (OSError, subprocess.CalledProcessError):
                pass
    try:
        mhz = [float(ln.split(":")[1]) for ln in Path("/proc/cpuinfo").read_text().splitlines()
               if ln.startswith("cpu MHz")]
        return statistics.median(mhz) * 1e6, "/proc/cpuinfo cpu MHz"
    except (OSError, ValueError, IndexError):
        return float("nan"), "unknown"


def bound_s(flops: int, hz: float) -> float:
    """Seconds of the two-multiply-pipe bound: flops / 2 per cycle."""
    return flops / 2.0 / hz


def load() -> str:
    a, b, c = os.getloadavg()
    return f"{a:.1f} / {b:.1f} / {c:.1f} (1 / 5 / 15 min) on {os.cpu_count()} cores"
