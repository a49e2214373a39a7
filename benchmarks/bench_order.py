"""Statement order of the prepared rhs program against gcc's register allocation: an A/B of
orderings of the SAME program (benchmarks only; the emitter ships the demand-driven order of
flexmex.derive.emit.c._schedule).

Each variant reorders the planned statements of ``<name>_rhs_core_`` (only independent
statements change places: the same operations on the same operands, so the results are
bit-identical, checked with ``%a`` at 16 random states against the shipped order), is
rendered as the whole generated ``<name>.c`` and compiled with the same flags; the table gives,
side by side in interleaved rounds, the median time per call of ``<name>_rhs_prepared``,
its instructions per call (``--callgrind``), and from the object's disassembly (objdump) the
instructions of ``<name>_rhs_core_``, its stack-slot accesses (spills and reloads: operands
``(%rsp)``), register-to-register moves of doubles, and packed / shuffle instructions (gcc's
SLP vectoriser, on at -O2 since gcc 12).

Orders:

* ``demand``   -- the shipped one (each temporary just before its first reader, depth first);
* ``greedy``   -- a list scheduler: next the ready statement that frees the most live
                  temporaries (the last reader of each) less the one it defines, libm calls first;
* ``su``       -- Sethi-Ullman: depth first, the operand needing the most registers first,
                  libm calls first;
* ``height``   -- critical-path list scheduling (the ready statement with the longest path
                  to the end first);
* ``calls``    -- the shipped order with the sin/cos calls moved to the front (every vector
                  register is caller-saved: a value live across a call is spilled);
* ``demand-noslp`` -- the shipped order compiled with ``-fno-tree-slp-vectorize`` (a
                  measurement only: is gcc's pairing what costs?).

    python benchmarks/bench_order.py [--config hubble] [--rounds 40] [--flags "-O2"] [--callgrind]
"""
from __future__ import annotations

import argparse
import dataclasses
import heapq
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from flexmex.derive.emit import c as cemit                      # noqa: E402
from flexmex.derive.model import derive                         # noqa: E402
from flexmex.derive.spec import load_spacecraft                 # noqa: E402


def _graph(order):
    defined = {nd.lhs: i for i, nd in enumerate(order) if not isinstance(nd.lhs, str)}
    deps = [sorted({defined[s] for s in nd.expr.free_symbols if s in defined}) for nd in order]
    users = [[] for _ in order]
    for i, ds in enumerate(deps):
        for j in ds:
            users[j].append(i)
    return deps, users


def _is_call(e) -> bool:
    return isinstance(e, sp.Function)


def _check(order, out):
    assert sorted(out) == list(range(len(order)))
    pos = {i: k for k, i in enumerate(out)}
    deps, _ = _graph(order)
    assert all(pos[j] < pos[i] for i, ds in enumerate(deps) for j in ds)
    return [order[i] for i in out]


def order_greedy(order):
    deps, users = _graph(order)
    n = len(order)
    left = [len(u) for u in users]
    waiting = [len(d) for d in deps]

    def key(i):
        if _is_call(order[i].expr):
            return (-10 ** 9, i)
        return (-(sum(1 for j in deps[i] if left[j] == 1) - (1 if users[i] else 0)), i)

    stamp = [None] * n
    ready = []
    for i in range(n):
        if not waiting[i]:
            stamp[i] = key(i)
            ready.append((stamp[i], i))
    heapq.heapify(ready)
    out = []
    while ready:
        k, i = heapq.heappop(ready)
        if stamp[i] != k:
            continue
        stamp[i] = "done"
        out.append(i)
        touched = set()
        for j in deps[i]:
            left[j] -= 1
            if left[j] == 1:
                touched.update(u for u in users[j] if not waiting[u] and stamp[u] != "done")
        for u in users[i]:
            waiting[u] -= 1
            if not waiting[u]:
                touched.add(u)
        for u in touched:
            ku = key(u)
            if stamp[u] != ku:
                stamp[u] = ku
                heapq.heappush(ready, (ku, u))
    return _check(order, out)


def order_su(order):
    deps, _ = _graph(order)
    n = len(order)
    su = [0] * n
    for i in range(n):
        ds = sorted((su[j] for j in deps[i]), reverse=True)
        su[i] = max([1] + [v + k for k, v in enumerate(ds)])
    done, out = set(), []
    for i, nd in enumerate(order):
        if _is_call(nd.expr) and not deps[i]:
            done.add(i)
            out.append(i)
    kids = [sorted(d, key=lambda j: (-su[j], j)) for d in deps]
    for root in (i for i, nd in enumerate(order) if isinstance(nd.lhs, str) or nd.pivot):
        stack = [(root, iter(kids[root]))]
        while stack:
            i, it = stack[-1]
            j = next(it, None)
            if j is None:
                stack.pop()
                if i not in done:
                    done.add(i)
                    out.append(i)
            elif j not in done:
                stack.append((j, iter(kids[j])))
    return _check(order, out)


def order_height(order):
    deps, users = _graph(order)
    n = len(order)
    h = [0] * n
    for i in reversed(range(n)):
        c = 20 if _is_call(order[i].expr) else max(1, cemit.count_ops(order[i].expr))
        h[i] = c + max([h[u] for u in users[i]], default=0)
    waiting = [len(d) for d in deps]
    ready = [(-h[i], i) for i in range(n) if not waiting[i]]
    heapq.heapify(ready)
    out = []
    while ready:
        _, i = heapq.heappop(ready)
        out.append(i)
        for u in users[i]:
            waiting[u] -= 1
            if not waiting[u]:
                heapq.heappush(ready, (-h[u], u))
    return _check(order, out)


def order_calls(order):
    deps, _ = _graph(order)
    first = [i for i, nd in enumerate(order) if _is_call(nd.expr) and not deps[i]]
    fs = set(first)
    return _check(order, first + [i for i in range(len(order)) if i not in fs])


ORDERS = {"demand": None, "greedy": order_greedy, "su": order_su, "height": order_height,
          "calls": order_calls, "demand-noslp": None}

HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "NAME.h"
static double p[UP_NP], pd[UP_NPD], work[UP_NWORK], xs[16][UP_NX], u[UP_NU], xdot[UP_NX];
int main(int argc, char **argv) {
    long n = atol(argv[1]);
    unsigned long long s = 12345;
    double acc = 0;
    struct timespec a, b;
    NAME_default_params(p);
    if (NAME_prepare(p, pd)) return 1;
    for (int k = 0; k < 16; k++) for (int i = 0; i < UP_NX; i++) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        xs[k][i] = ((double)(s >> 11) / 9007199254740992.0 - 0.5) * 0.2;
    }
    for (int i = 0; i < UP_NU; i++) u[i] = 0.01 * (i + 1);
    if (argc > 2) {
        for (int k = 0; k < 16; k++) {
            printf("rc %d\n", NAME_rhs_prepared(xs[k], u, pd, xdot, work));
            for (int i = 0; i < UP_NX; i++) printf("%a\n", xdot[i]);
        }
        return 0;
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
    for (long r = 0; r < n; r++) { NAME_rhs_prepared(xs[r & 15], u, pd, xdot, work); acc += xdot[r % UP_NX]; }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
    printf("%.6f %g\n", ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / n / 1000.0, acc);
    return 0;
}
"""


def asm_counts(obj: Path, fn: str) -> dict:
    dis = subprocess.run(["objdump", "-d", "--no-show-raw-insn", str(obj)], capture_output=True,
                         text=True, check=True).stdout
    body = dis.split(f"<{fn}>:\n", 1)[1].split("\n\n", 1)[0].splitlines()
    return {"insns": len(body),
            "rsp": sum("(%rsp)" in ln for ln in body),
            "copies": sum(bool(re.search(r"mov(ap|s)d\s+%xmm\d+,%xmm", ln)) for ln in body),
            "packed": sum(bool(re.search(r"(add|sub|mul|div)pd", ln)) for ln in body),
            "shuffles": sum(bool(re.search(r"unpck|shufpd|movhpd|movlpd|movhlps", ln)) for ln in body)}


def callgrind(exe: Path) -> int:
    def refs(n):
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", str(exe), str(n)],
                           capture_output=True, text=True, check=True)
        return int(re.search(r"refs:\s+([\d,]+)", r.stderr).group(1).replace(",", ""))
    return (refs(4000) - refs(2000)) // 2000


def compile_variant(d: Path, cc: str, flags: list, name: str) -> dict:
    """Compile ``d``'s ``<name>.c`` with ``flags`` and its ``main.c`` harness at ``-O2``; the
    harness's ``%a`` dump (for the same-results check) and the static counts of ``rhs_core_``."""
    subprocess.run([cc, "-std=c99", *flags, "-c", f"{name}.c", "-o", "m.o"], cwd=d, check=True)
    subprocess.run([cc, "-std=c99", "-O2", "main.c", "m.o", "-lm", "-o", "bench"], cwd=d, check=True)
    dump = subprocess.run([str(d / "bench"), "1", "dump"], capture_output=True, text=True, check=True).stdout
    return {"dump": dump, "asm": asm_counts(d / "m.o", f"{name}_rhs_core_"), "t": []}


def time_interleaved(build: Path, names: list, rows: dict, rounds: int, calls: int) -> None:
    """``rounds`` rounds of every variant's harness, the order rotated each round (A B C, B C A,
    ...); each run's time per call appended to ``rows[v]["t"]``."""
    for r in range(rounds):
        for k in range(len(names)):
            v = names[(k + r) % len(names)]
            out = subprocess.run([str(build / v / "bench"), str(calls)], capture_output=True, text=True,
                                 check=True).stdout
            rows[v]["t"].append(float(out.split()[0]))


def print_rows(names: list, rows: dict, build: Path, use_callgrind: bool, cols: list) -> None:
    """One table row per variant: median and min per call, the ratio to the first, instructions
    per call (callgrind, or -), the static counts named in ``cols`` and the same-results check."""
    ref = rows[names[0]]["dump"]
    m0 = statistics.median(rows[names[0]]["t"])
    for v in names:
        rw, a = rows[v], rows[v]["asm"]
        m = statistics.median(rw["t"])
        cg = callgrind(build / v / "bench") if use_callgrind else "-"
        counts = "".join(f" {a[c]} |" for c in cols)
        print(f"| {v} | {m:.4f} us | {min(rw['t']):.4f} us | {m / m0:.3f} | {cg} |{counts} "
              f"{'yes' if rw['dump'] == ref else 'NO'} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="hubble")
    ap.add_argument("--rounds", type=int, default=40)
    ap.add_argument("--calls", type=int, default=100000, help="calls per timed run")
    ap.add_argument("--flags", default="-O2")
    ap.add_argument("--cc", default=shutil.which("gcc") or "cc")
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--only", action="append", default=None, help="a subset of the orders")
    args = ap.parse_args(argv)
    sc = load_spacecraft(ROOT / "configs" / f"{args.config}.toml")
    model = derive(sc)
    name, NAME = model.name, model.name.upper()
    build = Path(tempfile.mkdtemp(prefix="bench_order_"))
    shipped = cemit.prepared_split
    names = args.only or list(ORDERS)
    rows = {}
    try:
        harness = HARNESS.replace("NAME", name).replace("UP_", f"{NAME}_")
        for v in names:
            f = ORDERS[v]
            if f is not None:
                def reordered(m, st, f=f):
                    sp_ = shipped(m, st)
                    return dataclasses.replace(sp_, rhs=f(sp_.rhs))
                cemit.prepared_split = reordered
            try:
                ctx = cemit.build(model, f"configs/{args.config}.toml", sc.sha256)
            finally:
                cemit.prepared_split = shipped
            d = build / v
            d.mkdir()
            for k, b in cemit.render(ctx).items():
                (d / k).write_bytes(b)
            (d / "main.c").write_text(harness)
            flags = args.flags.split() + (["-fno-tree-slp-vectorize"] if v.endswith("-noslp") else [])
            rows[v] = compile_variant(d, args.cc, flags, name)
        time_interleaved(build, names, rows, args.rounds, args.calls)
        print(f"{name}: {args.cc} -std=c99 {args.flags}; median of {args.rounds} interleaved runs of "
              f"{args.calls} calls of {name}_rhs_prepared; asm counts of {name}_rhs_core_ (objdump)")
        print("| order | median/call | min | vs first | instr/call | insns | (%rsp) | xmm copies | packed | shuffles | bit-identical |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        print_rows(names, rows, build, args.callgrind, ["insns", "rsp", "copies", "packed", "shuffles"])
    finally:
        shutil.rmtree(build, ignore_errors=True)


if __name__ == "__main__":
    main()
