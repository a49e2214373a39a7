"""The state programs' pivot tests deferred to the end of the body (derive/emit/c.py
``print_program(defer_pivots=True)``, switch ``DEFER_PIVOTS``): one branch-free test of every
state-dependent pivot, 0 < d < +Inf, after the last statement and before the output check,
instead of ``if (!(d > 0.0) || !isfinite(d)) return 2;`` right after each pivot.

The claim is "the same codes, the same outputs, nothing written on failure".  Tested as an
A/B of the generator: the same model rendered with the switch on and off, both compiled and
called through ctypes at valid states, at parameters that make Phi indefinite (a hub pivot,
state-dependent, and the device / modal ones, parameter-only), and at hostile finite states
and parameters (each entry in turn made huge, so that pivots and results overflow to Inf or
NaN; smallsat_cmg's rhs then meets a pivot of +Inf whose reciprocal 0 leaves xdot finite): every
prepared function (rhs_jac_prepared included: its program defers its pivot tests the same way,
print_jac_program), rhs_prepared_vbar and rhs give the same code and, on 0, bit-identical
outputs in both builds; on failure neither build writes anything.  It fails if the deferred
test drops the sign (a negative state-dependent pivot leaves every output finite) or the
finiteness (an overflowed pivot whose reciprocal is 0 can leave the outputs finite), and
if the Jacobian program's test drops the sign (rhs_jac_prepared 0 instead of 2).  (The
test placed after the output check instead would give the same codes: a failed pivot with
non-finite outputs gives 3 first, and the wrappers' recompute without the output check still
tests the pivots and returns 2.)
"""
from __future__ import annotations

import ctypes
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive.emit import c as cemit
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft

ROOT = Path(__file__).resolve().parents[1]
GCC = shutil.which("gcc")
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not found")
_DP = ctypes.POINTER(ctypes.c_double)
SENTINEL = -7.0


def _ptr(a):
    return a.ctypes.data_as(_DP)


def _lib(model, cfg, sha, d, defer):
    old = cemit.DEFER_PIVOTS
    cemit.DEFER_PIVOTS = defer
    try:
        files = cemit.render(cemit.build(model, f"configs/{cfg}.toml", sha))
    finally:
        cemit.DEFER_PIVOTS = old
    d.mkdir()
    for k, b in files.items():
        (d / k).write_bytes(b)
    src = files[f"{model.name}.c"].decode()
    assert ("< HUGE_VAL)" in src) == defer
    assert ("< HUGE_VAL)" in files[f"{model.name}_jac.c"].decode()) == defer
    # -O1: the A/B is of the C semantics (codes, bits, what is written), the same flags for both
    subprocess.run([GCC, "-std=c99", "-O1", "-shared", "-fPIC", "-o", "lib.so", f"{model.name}.c",
                    f"{model.name}_jac.c", "-lm"], cwd=d, check=True, capture_output=True)
    lib = ctypes.CDLL(str(d / "lib.so"))
    N = model.name.upper()
    hdr = files[f"{model.name}.h"].decode()
    sizes = {k: int(hdr.split(f"#define {N}_{k} ")[1].split()[0]) for k in ("NPD", "NWORK", "JX_NNZ", "JU_NNZ")}
    return lib, sizes


class _Build:
    def __init__(self, lib, sizes, name, nx, nu, nv):
        self.lib, self.npd, self.nwork = lib, sizes["NPD"], sizes["NWORK"]
        self.njx, self.nju = sizes["JX_NNZ"], sizes["JU_NNZ"]
        self.nx, self.nu, self.nv = nx, nu, nv
        for f in ("prepare", "rhs_prepared", "rhs_prepared_vbar", "rhs_vbar_check", "velocities_prepared", "rhs",
                  "rhs_jac_prepared"):
            fn = getattr(lib, f"{name}_{f}")
            fn.restype = ctypes.c_int
            setattr(self, f, fn)

    def all(self, x, u, p):
        """{function: (code, outputs or None)}; outputs are returned only on 0, and on any
        other code the output buffer must hold the sentinel still (nothing written)."""
        out = {}
        pd = np.zeros(self.npd)
        out["prepare"] = (self.prepare(_ptr(p), _ptr(pd)), None)
        work = np.full(max(self.nwork, 1), np.nan)

        def res(tag, rc, buf):
            if rc != 0:
                assert np.all(buf == SENTINEL), (tag, rc)
                out[tag] = (rc, None)
            else:
                out[tag] = (rc, buf.copy())

        xd = np.full(self.nx, SENTINEL)
        res("rhs_prepared", self.rhs_prepared(_ptr(x), _ptr(u), _ptr(pd), _ptr(xd), _ptr(work)), xd)
        vb = np.full(self.nv, SENTINEL)
        res("velocities_prepared", self.velocities_prepared(_ptr(x), _ptr(pd), _ptr(vb), _ptr(work)), vb)
        xd = np.full(self.nx, SENTINEL)
        res("rhs", self.rhs(_ptr(x), _ptr(u), _ptr(p), _ptr(xd), _ptr(work)), xd)
        jx, ju = np.full(self.njx, SENTINEL), np.full(self.nju, SENTINEL)
        rc = self.rhs_jac_prepared(_ptr(x), _ptr(u), _ptr(pd), _ptr(jx), _ptr(ju), _ptr(work))
        res("rhs_jac_prepared", rc, np.concatenate([jx, ju]))
        chk = self.rhs_vbar_check(_ptr(u), _ptr(pd))
        out["rhs_vbar_check"] = (chk, None)
        if chk == 0:
            xd, vb = np.full(self.nx, SENTINEL), np.full(self.nv, SENTINEL)
            rc = self.rhs_prepared_vbar(_ptr(x), _ptr(u), _ptr(pd), _ptr(xd), _ptr(vb))
            res("rhs_prepared_vbar", rc, np.concatenate([xd, vb]) if rc else xd)
        return out


@pytest.mark.parametrize("cfg", ["smallsat_mw", "smallsat_cmg"])
def test_deferred_pivot_tests_give_the_codes_and_outputs_of_inline_ones(cfg, tmp_path):
    sc = load_spacecraft(ROOT / "configs" / f"{cfg}.toml")
    model = derive(sc)
    num = model.numeric()
    nx, nu, nv = len(model.states), len(model.inputs), len(model.velocities)
    builds = [_Build(*_lib(model, cfg, sc.sha256, tmp_path / tag, defer), model.name, nx, nu, nv)
              for tag, defer in (("inline", False), ("deferred", True))]
    p0 = num.default_params()
    idx = {v.name: i for i, v in enumerate(model.params)}
    rng = np.random.default_rng(21)
    gim = [d for d in model.devices if d.gimballed]
    nmod = sum(len(a.nu) for a in model.appendages)

    def state():
        return num.state_from(p=p0, q=rng.standard_normal(4), omega=0.01 * rng.standard_normal(3),
                              delta=rng.uniform(-1, 1, len(gim)), delta_dot=0.1 * rng.standard_normal(len(gim)),
                              nu=0.01 * rng.standard_normal(nmod), mu=0.01 * rng.standard_normal(nmod))

    u = 0.1 * rng.standard_normal(nu)
    cases = [(state(), u, p0) for _ in range(4)]
    bad_p = []
    p = p0.copy()
    p[idx["I_xx"]] = -abs(p0[idx["I_xx"]])
    bad_p.append(p)
    if model.appendages:
        p = p0.copy()
        p[idx["rho_1"]] = -p0[idx["rho_1"]]
        bad_p.append(p)
    for p in bad_p:
        cases += [(state(), u, p) for _ in range(2)]
    x0 = state()
    for k in range(nx):
        for val in (1e150, 1e300, -1e300):
            x = x0.copy()
            x[k] = val
            cases.append((x, u, p0))
    for k in range(len(p0)):                  # huge parameters: pivots that overflow to +-Inf
        for val in (1e308, -1e308):
            p = p0.copy()
            p[k] = val
            cases.append((x0, u, p))
    seen = {"ok": 0, "state_pivot": 0}
    for x, uu, p in cases:
        a, b = (bd.all(x, uu, p) for bd in builds)
        assert a.keys() == b.keys()
        for f in a:
            assert a[f][0] == b[f][0], (f, a[f][0], b[f][0])
            if a[f][1] is not None:
                np.testing.assert_array_equal(a[f][1], b[f][1])     # bit for bit
        if a["rhs_prepared"][0] == 0:
            seen["ok"] += 1
        if a["prepare"][0] == 0 and a["rhs_prepared"][0] == 2:
            seen["state_pivot"] += 1
    # the cases reach what the deferral changes: a state-dependent pivot failing (prepare 0,
    # rhs_prepared 2) and valid results
    assert seen["ok"] >= 4 and seen["state_pivot"] >= 2, seen
