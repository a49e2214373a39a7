"""The runtime's cached library built for the host's instruction set (issue 13, goal 2).

``runtime/model.py`` compiles the generated C with ``-march=native -ffp-contract=off`` (no
fast-math): wider instructions, but no a*b+c fused into an FMA, so every result must be the
portable build's bit for bit.  These tests build both (the small pyramid4 model: 18 states) and
compare rhs, rhs_prepared, outputs, energy, velocities and the exact Jacobians (rhs_jac,
rhs_jac_prepared, outputs_jac of ``<name>_jac.c``, compiled here with the same two flag sets)
at random states, and check the cache key, the ``FLEXMEX_PORTABLE`` switch and the fallback.
"""
from __future__ import annotations

import ctypes
import subprocess

import numpy as np
import pytest

from flexmex.runtime import model as rmodel

NAME = "pyramid4"
_DP = ctypes.POINTER(ctypes.c_double)


def _native_or_skip():
    own = [f for f in rmodel._compiler()[1:] if f.startswith(("-march", "-mfma", "-mavx", "-ffp-contract", "-ffast-math",
                                                                "-Ofast", "-funsafe-math"))]
    if own:     # a user's CC flags come after ours and win: e.g. the FMA run of README "Where the suite was run"
        pytest.skip(f"CC carries its own instruction-set / contraction flags {own}, which override the build's")
    flags, what = rmodel.isa_build(portable=False)
    if flags != rmodel.NATIVE_FLAGS:
        assert what.startswith("portable (") and "cannot build -march=native" in what
        pytest.skip(f"this compiler cannot do -march=native: {what}")
    return what


def _states(m, n, rng):
    xs = []
    for _ in range(n):
        x = rng.normal(size=m.nx) * 0.5
        q = rng.normal(size=4)
        x[m.state_index("q_0"):m.state_index("q_0") + 4] = q / np.linalg.norm(q)
        xs.append(x)
    return xs


def _bits(a) -> bytes:
    a = np.ascontiguousarray(a, dtype=np.float64)
    assert np.all(np.isfinite(a))
    return a.tobytes()


def _call(lib, fname, *arrays):
    f = getattr(lib, f"{NAME}_{fname}")
    f.argtypes = [_DP] * len(arrays)
    f.restype = ctypes.c_int
    rc = f(*[a.ctypes.data_as(_DP) for a in arrays])
    assert rc == 0, (fname, rc)


def _jac_library(tmp_path, d, native: bool):
    """``<name>.c`` + ``<name>_jac.c`` as one shared library, with the cached library's flags."""
    cc = rmodel._compiler()
    isa = rmodel.NATIVE_FLAGS if native else rmodel.PORTABLE_FLAGS
    out = tmp_path / f"jac_{'native' if native else 'portable'}.so"
    cmd = cc[:1] + list(isa) + cc[1:] + list(rmodel.CFLAGS) + [f"-I{d}", str(d / f"{NAME}.c"),
                                                               str(d / f"{NAME}_jac.c"), "-o", str(out), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return ctypes.CDLL(str(out))


def test_native_library_is_bit_identical_to_portable(tmp_path, monkeypatch):
    what = _native_or_skip()
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    nat = rmodel.load(NAME)                       # the default: the host's instruction set
    por = rmodel.load(NAME, portable=True)
    # the host build itself: it passed the runtime's probe (tests/test_host_build_check.py); a
    # fallback to -mtune=generic or portable here would be a compiler finding to look into
    assert nat.isa == what and nat.isa.startswith("native (-march="), nat.isa
    assert por.isa.startswith("portable (forced")
    assert nat.library != por.library and nat.library.name.startswith(f"{NAME}-n")
    assert por.library.name.startswith(f"{NAME}-p")
    # the portable switch of the environment gives the portable library, from the cache
    monkeypatch.setenv(rmodel.PORTABLE_ENV, "1")
    env = rmodel.load(NAME)
    assert env.library == por.library and not env.compiled_now and env.isa.startswith("portable")
    monkeypatch.setenv(rmodel.PORTABLE_ENV, "0")
    assert rmodel.load(NAME).library == nat.library

    d = nat.dir
    jn, jp = _jac_library(tmp_path, d, True), _jac_library(tmp_path, d, False)
    hdr = (d / f"{NAME}.h").read_text()

    def macro(m):
        for ln in hdr.splitlines():
            if ln.startswith(f"#define {NAME.upper()}_{m} "):
                return int(ln.split()[2])
        raise AssertionError(m)
    njx, nju, njy, npd, nwork = (macro(k) for k in ("JX_NNZ", "JU_NNZ", "JY_NNZ", "NPD", "NWORK"))

    rng = np.random.default_rng(20261217)
    p = nat.default_params * (1 + 0.05 * rng.uniform(-1, 1, size=nat.np))
    por.params[:] = nat.params[:] = p
    compared = 0
    for x in _states(nat, 12, rng):
        u = rng.normal(size=nat.nu)
        for fn in ("rhs", "outputs", "velocities", "energy"):
            args = (x, u) if fn == "rhs" else (x,)
            a, b = getattr(nat, fn)(*args), getattr(por, fn)(*args)
            assert _bits(a) == _bits(b), fn
            compared += 1
        res = {}
        for tag, lib, jlib in (("n", nat._lib, jn), ("p", por._lib, jp)):
            pd, w = np.zeros(npd), np.zeros(max(nwork, 1))
            xd, jx, ju, jx2, ju2, jy = (np.zeros(k) for k in (nat.nx, njx, nju, njx, nju, njy))
            _call(lib, "prepare", p, pd)
            _call(lib, "rhs_prepared", x, u, pd, xd, w)
            _call(jlib, "rhs_jac", x, u, p, jx, ju, w)
            _call(jlib, "rhs_jac_prepared", x, u, pd, jx2, ju2, w)
            _call(jlib, "outputs_jac", x, p, jy, w)
            res[tag] = [_bits(v) for v in (pd, xd, jx, ju, jx2, ju2, jy)]
        assert res["n"] == res["p"]
        compared += 1
    assert compared == 12 * 5
    # not vacuous: the two libraries are different machine code
    assert nat.library.read_bytes() != por.library.read_bytes()


def test_portable_fallback_when_the_compiler_cannot(monkeypatch):
    """A compiler that rejects -march=native gives the portable build and says why."""
    monkeypatch.setattr(rmodel, "_ISA", {})
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    flags, what = rmodel.isa_build(["false"])          # a 'compiler' that fails every probe
    assert flags == rmodel.PORTABLE_FLAGS
    assert what.startswith("portable (false cannot build -march=native")
    assert "-march=native" not in flags and "-ffp-contract=off" in flags
    monkeypatch.setenv(rmodel.PORTABLE_ENV, "yes")
    assert rmodel.isa_build(["gcc"])[0] == rmodel.PORTABLE_FLAGS


def test_the_cache_key_names_the_cpu(monkeypatch):
    """Another CPU (another /proc/cpuinfo) gives another native build description, which is
    part of the library's cache key: a shared FLEXMEX_CACHE never hands one CPU's library to
    another."""
    _native_or_skip()
    seen = set()
    for cpu in ("model name: A; flags: avx2 fma", "model name: B; flags: sse2"):
        monkeypatch.setattr(rmodel, "_ISA", {})
        monkeypatch.setattr(rmodel, "_cpu_id", lambda cpu=cpu: cpu)
        flags, what = rmodel.isa_build(portable=False)
        assert flags == rmodel.NATIVE_FLAGS
        seen.add(what)
    assert len(seen) == 2


def test_native_closed_loop_run_is_bit_identical_to_portable(tmp_path, monkeypatch):
    """The whole cached library -- the model, the driver (driver.c: the fast path's velocities
    read off rhs(x, 0): omega from q_dot, seed eq. 62, and omega_swr = h_swa / I_sw - a_s . omega,
    seed eq. 10), the integrator and the laws -- built for the host and portable: a closed-loop
    smallsat_mw run (momentum wheels, Lyapunov law of seed eqs. 232-235, and the work integral W
    of seed eqs. 105-108, whose power g_w . omega_swr reads those velocities) gives the same bits
    in every sample, with RK4 (one law-and-rhs call per stage) and with DP5(4) (the law
    callback, then the rhs).  (The FMSUBADD that GCC 12 made of driver.c's omega, see
    test_native_library_has_no_fused_multiply_add, sat in a copy of vbar_from_xdot whose omega
    does not reach these runs' results: this test did not see it; the next one does.)"""
    from flexmex.runtime import sim
    _native_or_skip()
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    nat, por = rmodel.load("smallsat_mw"), rmodel.load("smallsat_mw", portable=True)
    assert nat.library != por.library
    runs = []
    for m in (nat, por):
        x0 = m.initial_state(q=[np.cos(0.15), 0.0, np.sin(0.15) * 0.6, np.sin(0.15) * 0.8],
                             omega=[0.01, -0.02, 0.005])
        for kw in (dict(dt=0.01), dict(method="dp54", rtol=1e-9, atol=1e-12)):
            r = sim.simulate(m, "lyapunov", dict(k0=5.0), x0, 2.0, t_out=0.05, **kw)
            assert r.stats["fast_path"]
            runs.append(r)
    for a, b in ((runs[0], runs[2]), (runs[1], runs[3])):       # RK4, then DP5(4), native vs portable
        assert np.abs(a.W).max() > 0 and np.ptp(a.u, axis=0).max() > 0     # the law acted, work was done
        for f in ("t", "x", "u", "y", "TV", "W"):
            assert _bits(getattr(a, f)) == _bits(getattr(b, f)), f


def test_native_library_has_no_fused_multiply_add(tmp_path, monkeypatch):
    """-ffp-contract=off means no a*b+c rounded once: the host build's machine code has no FMA
    instruction at all (x86-64: vfmadd/vfmsub/vfnmadd/vfnmsub/vfmaddsub/vfmsubadd).  GCC 12 still
    made one vfmsubadd231pd of driver.c's omega = 2 G(q)^T q_dot / |q|^2 (a vectorised pair that
    subtracts in one lane and adds in the other) until its terms were written as sums of signed
    products; this test fails on that form."""
    import platform
    import re
    import shutil
    _native_or_skip()
    if platform.machine() not in ("x86_64", "AMD64"):
        pytest.skip(f"the FMA mnemonics checked are x86-64's; this is {platform.machine()}")
    objdump = shutil.which("objdump")
    if objdump is None:
        pytest.skip("no objdump to disassemble the library")
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    for name in (NAME, "smallsat_mw"):
        lib = rmodel.load(name).library
        asm = subprocess.run([objdump, "-d", "--no-show-raw-insn", str(lib)], capture_output=True, text=True,
                             check=True).stdout
        assert asm.count("\n") > 1000 and re.search(r"\bv(add|mul)[ps]d\b", asm)     # it disassembled
        fused = re.findall(r"\bvf(?:n?m(?:add|sub)|maddsub|msubadd)\w*", asm)
        assert not fused, (name, sorted(set(fused)))
