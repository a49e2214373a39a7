"""The rhs entry of the constant-input path (issue 13, goal 4): NAME_rhs_prepared_vbar.

``flexmex simulate --law none --input ...`` evaluates per stage rhs(x, u) and the power
sum_i u_i vbar_k (seed eqs. 105-108).  The generated NAME_rhs_prepared_vbar is rhs_prepared
for a caller that checked (u, pd) once (NAME_rhs_vbar_check): per call only x is checked, and
it also hands out the velocities the rhs solves for on its way to xdot (omega, v, delta_dot,
omega_swr: seed eq. 10's omega_swr with the rhs's own a_s(delta)), so that the driver needs no
second solve and no sin/cos of its own.  Here, through the library the runtime builds:

* the same code and xdot, bit for bit, as rhs_prepared at every x tried (finite, NaN, Inf);
* vbar equal to velocities_prepared's to rounding (the two programs are CSE'd separately);
* NAME_rhs_vbar_check gives the code rhs_prepared gives for bad (u, pd) at a finite x;
* a run on the constant-input path that fails reports what session 6's driver reported (the
  messages and counts below were observed with /work/main's runtime at 59b94cf, which has no
  such entry: the stage whose x is not finite fails with rhs code 1, Phi's pivot with code 2).
"""
from __future__ import annotations

import ctypes
import re

import numpy as np
import pytest

from flexmex.runtime import inputs as inmod
from flexmex.runtime import model as rmodel
from flexmex.runtime import runs, sim

_DP = ctypes.POINTER(ctypes.c_double)


def _ptr(a):
    return a.ctypes.data_as(_DP)


class _C:
    """The model's C entries, from the runtime's cached library."""

    def __init__(self, m):
        self.m = m
        hdr = (m.dir / f"{m.name}.h").read_text()
        N = m.name.upper()
        self.npd = int(re.search(rf"#define {N}_NPD (\d+)", hdr).group(1))
        self.nvbar = int(re.search(rf"#define {N}_RHS_NVBAR (\d+)", hdr).group(1))
        L, n = m._lib, m.name
        self.slot = list((ctypes.c_int * (self.nvbar + 1)).in_dll(L, f"{n}_rhs_vbar_slot"))
        self.prepare = getattr(L, f"{n}_prepare")
        self.rhs_p = getattr(L, f"{n}_rhs_prepared")
        self.rhs_v = getattr(L, f"{n}_rhs_prepared_vbar")
        self.vel_p = getattr(L, f"{n}_velocities_prepared")
        self.check = getattr(L, f"{n}_rhs_vbar_check")
        for f in (self.prepare, self.rhs_p, self.rhs_v, self.vel_p, self.check):
            f.restype = ctypes.c_int
        self.work = np.zeros(max(m.nwork, 1))

    def pd(self, p):
        pd = np.zeros(self.npd)
        rc = self.prepare(_ptr(np.ascontiguousarray(p, float)), _ptr(pd))
        return rc, pd

    def rhs_prepared(self, x, u, pd):
        xd = np.full(self.m.nx, -7.0)
        rc = self.rhs_p(_ptr(x), _ptr(u), _ptr(pd), _ptr(xd), _ptr(self.work))
        return rc, xd

    def rhs_vbar(self, x, u, pd):
        xd, vb = np.full(self.m.nx, -7.0), np.full(self.m.nv, np.nan)
        rc = self.rhs_v(_ptr(x), _ptr(u), _ptr(pd), _ptr(xd), _ptr(vb))
        return rc, xd, vb

    def velocities(self, x, pd):
        vb = np.zeros(self.m.nv)
        rc = self.vel_p(_ptr(x), _ptr(pd), _ptr(vb), _ptr(self.work))
        return rc, vb


def _states(m, rng, n):
    """n states from initial_state at random rates, gimbal angles and rotor speeds, then all
    momenta perturbed (so that every term of the rhs is exercised)."""
    xs = []
    for _ in range(n):
        kw = {}
        if m.gimballed:
            kw["delta"] = rng.uniform(-np.pi, np.pi, len(m.gimballed))
        x = m.initial_state(q=runs.Q0_EQ336, omega=rng.normal(0.0, 0.05, 3), **kw)
        xs.append(x * (1.0 + 0.01 * rng.standard_normal(x.size)))
    return xs


@pytest.mark.parametrize("name", ["smallsat_mw", "smallsat_cmg"])
def test_rhs_prepared_vbar_is_rhs_prepared_and_hands_out_the_velocities(name):
    m = rmodel.load(name)
    c = _C(m)
    sl = c.slot[:-1]                       # ascending velocity slots, then -1
    assert c.slot[-1] == -1 and sl == sorted(set(sl)) and 0 < len(sl) <= m.nv and 0 <= sl[0] and sl[-1] < m.nv
    assert {m.velocity_index(f"omega_{a}") for a in "xyz"} <= set(sl)
    if m.gimballed:
        assert {m.velocity_index(f"delta_dot_{d.index}") for d in m.gimballed} <= set(sl)
    rest = [k for k in range(m.nv) if k not in sl]
    rc, pd = c.pd(m.params)
    assert rc == 0
    rng = np.random.default_rng(13)
    u = rng.normal(0.0, 0.01, m.nu)
    assert c.check(_ptr(u), _ptr(pd)) == 0
    worst = 0.0
    for x in _states(m, rng, 20):
        r1, xd1 = c.rhs_prepared(x, u, pd)
        r2, xd2, vb = c.rhs_vbar(x, u, pd)
        assert r1 == r2 == 0
        np.testing.assert_array_equal(xd1, xd2)                  # the same program: bit for bit
        r3, v3 = c.velocities(x, pd)
        assert r3 == 0
        assert np.all(np.isnan(vb[rest]))                       # the other entries not written
        worst = max(worst, float(np.abs(vb[sl] - v3[sl]).max() / np.abs(v3).max()))
    assert worst <= 1e-13, worst          # observed 0 on both models (separately CSE'd programs: not guaranteed)
    # a non-finite x: code 1 from both, xdot not written
    x = _states(m, rng, 1)[0]
    for bad in (np.nan, np.inf, -np.inf):
        for k in (0, m.nx - 1, m.state_index("q_0")):
            xb = x.copy()
            xb[k] = bad
            r1, xd1 = c.rhs_prepared(xb, u, pd)
            r2, xd2, _ = c.rhs_vbar(xb, u, pd)
            assert r1 == r2 == 1
            assert np.all(xd1 == -7.0) and np.all(xd2 == -7.0)


@pytest.mark.parametrize("name", ["smallsat_mw", "smallsat_cmg"])
def test_rhs_vbar_check_gives_the_code_rhs_prepared_gives(name):
    m = rmodel.load(name)
    c = _C(m)
    x = m.initial_state(q=runs.Q0_EQ336, omega=[0.01, -0.005, 0.002])
    rc, pd = c.pd(m.params)
    assert rc == 0
    u = np.zeros(m.nu)
    cases = []
    ub = u.copy()
    ub[0] = np.nan
    cases.append((ub, pd, 1))                         # a non-finite input
    for k in (0, c.npd // 2, c.npd - 3):              # a non-finite entry of pd, wherever it is
        pb = pd.copy()
        pb[k] = np.inf
        cases.append((u, pb, 1))
    pb = pd.copy()
    pb[-1] += 1.0                                     # not this file's ABI hash
    cases.append((u, pb, 4))
    p = np.array(m.params, float)
    p[m.param_index(m.param_names[0])] = -abs(p[m.param_index(m.param_names[0])]) - 1.0
    rcp, pneg = c.pd(p)                               # a parameter-only pivot not > 0 (prepare: 2)
    if rcp == 2:
        cases.append((u, pneg, 2))
    assert len(cases) >= 5
    for uu, pp, code in cases:
        assert c.check(_ptr(uu), _ptr(pp)) == code
        assert c.rhs_prepared(x, uu, pp)[0] == code


# (input, value) -> what session 6's constant-input path reported (observed with /work/main)
_FAILS = [
    ("smallsat_mw", "g_w_1", 1e100, 2, 4),
    ("smallsat_mw", "g_w_1", 1e150, 1, 4),
    ("smallsat_mw", "g_w_1", 1e300, 1, 3),
    ("smallsat_cmg", "g_g_1", 1e100, 2, 4),
    ("smallsat_cmg", "g_g_1", 1e150, 1, 4),
]


@pytest.mark.parametrize("name,key,value,code,calls", _FAILS)
def test_a_failing_constant_input_run_reports_as_before(name, key, value, code, calls):
    m = rmodel.load(name)
    x0 = m.initial_state(q=runs.Q0_EQ336, omega=[0.01, -0.005, 0.002])
    s = inmod.for_run(inmod.build(m.name, m.input_names, {key: value, "g_e_y": 0.003}), "rk4", 0.01, 0.0, 1.0,
                      "stage")
    with pytest.raises(sim.SimulationError) as ei:
        sim.simulate(m, "none", None, x0, 1.0, dt=0.01, t_out=0.1, inputs=s)
    what = {1: "non-finite input", 2: "Phi not positive definite"}[code]
    assert str(ei.value) == (f"{name}/none: simulation stopped at t = 0 s: the model's rhs failed "
                             f"(rhs code {code}: {what})")
    st = ei.value.result.stats
    assert (st["rc"], st["rhs_calls"], st["law_calls"], st["steps"], st["fast_path"]) == (-5, calls, 0, 0, True)


@pytest.mark.skipif(__import__("shutil").which("gcc") is None, reason="gcc not found")
def test_constant_input_path_under_sanitizers(tmp_path):
    """The constant-input path (driver.c cst_setup / aug_rhs_const with NAME_rhs_prepared_vbar,
    integrate.c's RK4 updates) built with -fsanitize=address,undefined (and -Werror) into
    test_servo_c's C main: clean, and the final state and counters of the library run."""
    import os
    import subprocess

    from test_servo_c import HARNESS

    m = rmodel.load("smallsat_cmg")
    x0 = m.initial_state(q=runs.Q0_EQ336, omega=[0.01, -0.005, 0.002])
    n, dt = 200, 0.01
    sched = inmod.for_run(inmod.build(m.name, m.input_names, {"g_g_1": 0.02, "g_g_3": -0.01, "g_e_x": 0.004}),
                          "rk4", dt, 0.0, n * dt, "stage")
    ref = sim.simulate(m, "none", None, x0, n * dt, dt=dt, t_out=n * dt, inputs=sched)
    assert ref.stats["law_calls"] == 0 and ref.stats["fast_path"]
    pk = sim.pack_law(m, "none", {}, x0, inputs=sched)
    naux = sim.AUX_BASE + 2 * len(m.devices)
    head = f"{m.params.size} {pk.cl.size} {pk.ip.size} {pk.dp.size} {n} {dt!r} {naux}"
    body = [np.asarray(a, float).reshape(-1) for a in (m.params, pk.I_body, pk.cl, pk.ip, pk.dp, x0)]
    text = head + "\n" + "\n".join(" ".join(repr(float(v)) for v in a) for a in body) + "\n"
    (tmp_path / "harness.c").write_text(HARNESS)
    gdir = m.dir
    srcs = [str(gdir / f"{m.name}.c")] + [str(rmodel.CSRC / f) for f in rmodel.RUNTIME_SOURCES]
    cmd = ["gcc", "-std=c99", "-O1", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
           "-fno-sanitize-recover=all", "-Wall", "-Wextra", "-Wpedantic", "-Werror", *rmodel._defines(m.name),
           f"-I{gdir}", f"-I{rmodel.CSRC}", "-o", "h", "harness.c", *srcs, "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0 and not r.stderr.strip(), r.stderr
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0", UBSAN_OPTIONS="print_stacktrace=1")
    r = subprocess.run([str(tmp_path / "h")], input=text, capture_output=True, text=True, cwd=tmp_path, env=env,
                       timeout=300)
    assert r.returncode == 0 and not r.stderr.strip(), r.stderr[-3000:]
    rc_line, st_line, x_line = r.stdout.splitlines()
    st = np.array(st_line.split(), float)
    xf = np.array(x_line.split(), float)
    assert int(rc_line) == 0
    assert (int(st[0]), int(st[3]), int(st[4]), int(st[10])) == (n, 4 * n, 0, 1)   # steps, rhs, law, fast
    own = [f for f in rmodel._compiler()[1:] if f.startswith(("-march", "-mfma", "-mavx", "-ffp-contract",
                                                                "-ffast-math", "-Ofast", "-funsafe-math"))]
    if own:     # a user's CC with its own contraction / ISA flags built the library: equal to rounding
        assert np.abs(xf[:m.nx] - ref.x[-1]).max() <= 1e-12 * np.abs(ref.x[-1]).max(), own
    else:       # the same IEEE operations in both builds: the same bits
        np.testing.assert_array_equal(xf[:m.nx], ref.x[-1])
    assert xf[m.nx] == pytest.approx(ref.W[-1], rel=1e-12 if own else 1e-15, abs=0.0)


@pytest.mark.parametrize("name", ["smallsat_mw", "smallsat_cmg"])
def test_rhs_prepared_vbar_deferred_x_check(name):
    """The deferred x check (templates/model.c.j2, derive/emit/c.py check_cover): where the
    generator proves it (xu_deferred) NAME_rhs_prepared_vbar scans x only when its program
    fails, the program's output check (chk 2) summing only outputs whose inputs hold every
    entry of x.  Every entry of x set to NaN, +Inf and -Inf in turn: code 1 from both entries,
    neither xdot nor vbar written; u at the edge of the double range (overflow, finite x):
    the same code and xdot from both."""
    m = rmodel.load(name)
    c = _C(m)
    src = (m.dir / f"{m.name}.c").read_text()
    body = src[src.index(f"int {m.name}_rhs_prepared_vbar("):]
    body = body[: body.index("\n}\n")]
    # no scan up front: the program first, x scanned after it fails
    assert f"{m.name}_rhs_core_(x, u, pd, xdot, 2, vbar)" in body
    assert body.index(f"{m.name}_finite_(x,") > body.index(f"{m.name}_rhs_core_(")
    assert "if (chk == 2) { const double osum" in src
    rc, pd = c.pd(m.params)
    assert rc == 0
    rng = np.random.default_rng(5)
    u = rng.normal(0.0, 0.01, m.nu)
    x0 = _states(m, rng, 1)[0]
    for k in range(m.nx):
        for bad in (np.nan, np.inf, -np.inf):
            xb = x0.copy()
            xb[k] = bad
            r1, xd1 = c.rhs_prepared(xb, u, pd)
            r2, xd2, vb = c.rhs_vbar(xb, u, pd)
            assert r1 == r2 == 1, (k, bad, r1, r2)
            assert np.all(xd1 == -7.0) and np.all(xd2 == -7.0), (k, bad)
            assert np.all(np.isnan(vb)), (k, bad)
    for ub in (np.full(m.nu, 1.7e308), np.concatenate([[1.0e308, 1.0e308], np.zeros(m.nu - 2)])):
        assert c.check(_ptr(ub), _ptr(pd)) == 0
        r1, xd1 = c.rhs_prepared(x0, ub, pd)
        r2, xd2, _ = c.rhs_vbar(x0, ub, pd)
        assert r1 == r2
        np.testing.assert_array_equal(xd1, xd2)
