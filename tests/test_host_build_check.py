"""The host build is used only when it computes the portable build's bits (runtime/model.py,
``checked_library``).

Found on an AVX-512 Intel host (session 12): GCC 12.2 with ``-march=native`` (rocketlake) built
``<name>_default_params`` of tests/test_optimize.py's rigid1 wrong -- a vectorised copy of the
defaults stored the constant {1, 1, 0, 0} as four 1.0, so a_g_1 = (1, 1, 1) and the law set-up
refused the cluster (11 tests failed from a clean clone).  These tests check that such a build is
never flown: a library whose defaults are not the spacecraft file's is refused, a host build that
differs from the portable build anywhere on the probe is replaced (first by the host build with
generic tuning, then by the portable build), the verdict is cached, and the probe names what
differs.
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from flexmex.runtime import hostcheck
from flexmex.runtime import model as rmodel
from flexmex.runtime.errors import UsageError

REPO = Path(__file__).resolve().parent.parent
NAME = "pyramid4"


def _host_or_skip():
    flags, what = rmodel.isa_build(portable=False)
    if flags != rmodel.NATIVE_FLAGS:
        pytest.skip(f"no host build here: {what}")
    return what


def _copy(tmp_path) -> Path:
    d = tmp_path / NAME
    shutil.copytree(REPO / "generated" / NAME, d)
    return d


def _compile(src_dir: Path, out: Path) -> Path:
    """The cached library's portable compile command, on the sources of ``src_dir``, into ``out``
    (the callers point FLEXMEX_CACHE, which the job names, at their own folder)."""
    cmd = rmodel._library_job(src_dir, NAME, (rmodel.PORTABLE_FLAGS, ""))[1]
    proc = subprocess.run(cmd + [str(out)] + list(rmodel.LDLIBS), capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out


def _edit_c(d: Path, old: str, new: str, nth: int = 0) -> None:
    """Replace the nth occurrence of ``old`` in the copied <name>.c."""
    c = d / f"{NAME}.c"
    parts = c.read_text().split(old)
    assert len(parts) > nth + 1, old
    c.write_text(old.join(parts[:nth + 1]) + new + old.join(parts[nth + 1:]))


def test_the_rigid1_cluster_loads_with_the_spacecraft_files_axes(tmp_path, monkeypatch):
    """The case that failed: every build load() picks gives rigid1 the file's unit axes (and
    the parameter defaults bit for bit), and a short Lyapunov run is set up and flies."""
    from flexmex.derive.emit.pipeline import generate
    from flexmex.runtime import sim
    from test_optimize import RIGID
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    (tmp_path / "rigid1.toml").write_text(RIGID)
    generate([tmp_path / "rigid1.toml"], out_dir=tmp_path / "gen")
    for portable in (False, True):
        m = rmodel.load(tmp_path / "gen" / "rigid1", portable=portable)
        want = np.array([e["default"] for e in m.manifest["parameters"]], dtype=float)
        assert m.default_params.tobytes() == want.tobytes()
        for k in (1, 2, 3):
            a = m.vector_param(f"a_g_{k}")
            assert abs(float(a @ a) - 1.0) < 1e-15 and np.count_nonzero(a) == 1
        x0 = m.initial_state(omega=[0.01, -0.02, 0.005])
        r = sim.simulate(m, "lyapunov", dict(k0=5.0), x0, 1.0, dt=0.01, t_out=0.1)
        assert np.ptp(r.u, axis=0).max() > 0


def test_a_library_with_other_defaults_is_refused(tmp_path, monkeypatch):
    """The manifest says one default, the compiled library gives another: load() raises a
    ModelError naming the library, the parameter and both values (here the manifest is edited;
    the generated C, which the manifest's hashes verify, is not)."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv(rmodel.PORTABLE_ENV, "1")
    d = _copy(tmp_path)
    man = json.loads((d / "manifest.json").read_text())
    entry = next(e for e in man["parameters"] if e["name"] == "I_yy")
    original = entry["default"]
    entry["default"] = float(np.nextafter(original, np.inf))       # one ulp: bit for bit, not to rounding
    (d / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(rmodel.ModelError) as ei:
        rmodel.load(d)
    msg = str(ei.value)
    assert "I_yy" in msg and "default_params" in msg and "manifest.json" in msg and repr(entry["default"]) in msg
    entry["default"] = original
    (d / "manifest.json").write_text(json.dumps(man))
    assert rmodel.load(d).default_params.tobytes() == np.array(
        [e["default"] for e in man["parameters"]]).tobytes()


@pytest.mark.parametrize("old,new,nth,where", [
    # a default: the probe's first entry
    ("p[0] = 100.0;", "p[0] = 2.0 * 100.0;", 0, "default_params: m is 200.0 "),
    # the prepared rhs program (<name>_rhs_core_, behind <name>_rhs_prepared: the driver's): the runs
    ("xdot[0] = o0;", "xdot[0] = 2.0 * o0;", 0, "RK4 run, no law: entry "),
    # the direct rhs program (<name>_rhs_direct_, behind <name>_rhs): the first probe state
    ("xdot[0] = o0;", "xdot[0] = 2.0 * o0;", 1, "rhs at state 0: entry 0 "),
])
def test_the_probe_names_what_differs(tmp_path, monkeypatch, old, new, nth, where):
    """_disagreement finds a changed default, a changed prepared rhs and a changed direct rhs
    and says where; the unchanged build agrees with a second compile of the same sources."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    d = _copy(tmp_path)
    ref = _compile(d, tmp_path / "ref.so")
    same = _compile(d, tmp_path / "same.so")
    assert rmodel._disagreement(d, same, ref) == ("", True)
    _edit_c(d, old, new, nth)
    bad = _compile(d, tmp_path / "bad.so")
    why, cacheable = rmodel._disagreement(REPO / "generated" / NAME, bad, ref)
    assert why.startswith(where) and cacheable, why
    assert "in the host build" in why and "in the portable build" in why


def test_a_crashing_host_build_is_rejected_not_fatal(tmp_path, monkeypatch):
    """A host build that crashes (here: its direct rhs reads address 0) takes only the probe's
    child interpreter down; the verdict names the signal, and the caller goes on."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    d = _copy(tmp_path)
    ref = _compile(d, tmp_path / "ref.so")
    _edit_c(d, "xdot[0] = o0;", "xdot[0] = o0 + *(volatile const double *)(x - x);", 1)
    bad = _compile(d, tmp_path / "bad.so")
    assert rmodel._disagreement(REPO / "generated" / NAME, bad, ref) == (
        "the host build crashed the probe (signal 11)", True)


def test_a_probe_killed_from_outside_is_no_verdict(tmp_path, monkeypatch):
    """A child killed by a signal a library does not raise itself (here SIGKILL, as the OOM killer
    sends) says nothing about the library: no verdict to cache."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    d = _copy(tmp_path)
    ref = _compile(d, tmp_path / "ref.so")
    c = d / f"{NAME}.c"
    c.write_text("#include <signal.h>\n" + c.read_text())
    _edit_c(d, "xdot[0] = o0;", "xdot[0] = o0 + (double)raise(9);", 1)
    bad = _compile(d, tmp_path / "bad.so")
    assert rmodel._disagreement(REPO / "generated" / NAME, bad, ref) == ("the probe was killed (signal 9)", False)


RUNS = ["RK4 run, no law", "DP5(4) run, no law", "RK4 run, Lyapunov law", "RK4 run, direct law",
        "RK4 run, SPM law", "RK4 run, Lyapunov law, SR inverse", "RK4 run, torque law"]


@pytest.mark.parametrize("name,n_runs", [("pyramid4", 7), ("smallsat_mw", 5), ("smallsat_cmg", 7)])
def test_probe_covers_every_part_of_the_library(name, n_runs):
    """The probe calls the model functions at 4 states and runs the driver and integrators
    open loop and under each law the cluster flies (gimballed: also the SR inverse and the
    torque law): 4 x 6 entries and the runs after the defaults, all of them numbers on a valid
    model (no error recorded), every law run different from the open-loop one (the law acted)."""
    m = rmodel.load(name, portable=True)
    out = hostcheck.probe(m)
    labels = [k for k, _ in out]
    assert labels[0] == "default_params" and len(out) == 1 + 4 * 6 + n_runs
    assert labels[-n_runs:] == RUNS[:n_runs]
    assert all(isinstance(v, bytes) for _, v in out), [v for _, v in out if not isinstance(v, bytes)]
    runs = [np.frombuffer(v) for _, v in out[-n_runs:]]
    assert all(np.all(np.isfinite(r)) for r in runs)
    assert len({r.tobytes() for r in runs[1:]} | {runs[0].tobytes()}) == n_runs


def test_a_disagreeing_host_build_is_replaced_and_the_verdict_cached(tmp_path, monkeypatch):
    """checked_library with a host build that 'disagrees' (the probe replaced by one that says
    so): the host build with -mtune=generic is used, the two verdicts are written beside the
    libraries, and a second load reads them without probing again; when the generic build
    disagrees too, the portable build is used and its description says why."""
    _host_or_skip()
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    calls = []

    def first_disagrees(gen_dir, host, reference):
        calls.append(host.name)
        return ("rhs at state 0: entry 3 differs (test)" if "-n" in host.name else ""), True
    monkeypatch.setattr(rmodel, "_disagreement", first_disagrees)
    with pytest.warns(RuntimeWarning, match=r"pyramid4: the host build \(-march=native\) was not used: rhs at "
                                            r"state 0: entry 3 differs \(test\); using the native, -mtune=generic"):
        m = rmodel.load(NAME)
    assert m.library.name.startswith(f"{NAME}-g") and m.isa.startswith("native, -mtune=generic (")
    assert [c[len(NAME) + 1] for c in calls] == ["n", "g"]
    verdicts = sorted((tmp_path / "cache").glob("*.agrees.json"))
    assert [json.loads(v.read_text())["agrees"] for v in verdicts] == [True, False]     # g, then n
    assert all(json.loads(v.read_text())["reference"].startswith(f"{NAME}-p") for v in verdicts)

    def no_probe(*a):
        raise AssertionError("probed again")
    monkeypatch.setattr(rmodel, "_disagreement", no_probe)
    with pytest.warns(RuntimeWarning, match="was not used: rhs at state 0"):      # from the cached verdict
        again = rmodel.load(NAME)
    assert again.library == m.library and not again.compiled_now

    for v in verdicts:
        v.unlink()
    monkeypatch.setattr(rmodel, "_disagreement", lambda g, h, r: (f"{h.name[len(NAME) + 1]} differs (test)", True))
    with pytest.warns(RuntimeWarning, match="was not used: n differs .test.; using the portable build"):
        p = rmodel.load(NAME)
    assert p.library.name.startswith(f"{NAME}-p")
    assert p.isa == "portable (the host build disagreed with it: n differs (test); with -mtune=generic: g differs (test))"


def test_a_failing_compile_leaves_nothing_behind(tmp_path, monkeypatch):
    """Two builds compiled at once, one of them failing (a flag the compiler rejects): a
    UsageError naming the compiler; the other build is in the cache, no temporary file is."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    d = REPO / "generated" / NAME
    with pytest.raises(UsageError, match="compiling pyramid4 with .* failed"):
        rmodel._build_libraries(d, NAME, [(rmodel.PORTABLE_FLAGS, ""), (("-fno-such-flag-here",), "x")])
    left = sorted(p.name for p in (tmp_path / "cache").iterdir())
    assert len(left) == 1 and left[0].startswith(f"{NAME}-p") and left[0].endswith(".so"), left


def test_a_probe_that_cannot_run_is_not_cached(tmp_path, monkeypatch):
    """A child interpreter that cannot start says nothing about the library: load() uses the
    portable build for now and writes no verdict, so the next load (with a working interpreter)
    probes again and takes the host build."""
    _host_or_skip()
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    real = rmodel.sys.executable
    monkeypatch.setattr(rmodel.sys, "executable", str(tmp_path / "no-such-python"))
    with pytest.warns(RuntimeWarning, match="was not used: the probe could not run"):
        m = rmodel.load(NAME)
    assert m.library.name.startswith(f"{NAME}-p") and "the probe could not run" in m.isa
    assert list((tmp_path / "cache").glob("*.agrees.json")) == []
    monkeypatch.setattr(rmodel.sys, "executable", real)
    again = rmodel.load(NAME)
    assert again.library.name.startswith(f"{NAME}-n")
    assert [json.loads(v.read_text())["agrees"] for v in (tmp_path / "cache").glob("*.agrees.json")] == [True]


def test_a_verdict_of_another_probe_is_not_trusted(tmp_path, monkeypatch):
    """A cached verdict written by another version of the probe is ignored: the library is probed
    again (here the probe is replaced by one that rejects) and the new verdict replaces it."""
    _host_or_skip()
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    m = rmodel.load(NAME)
    v = rmodel._verdict_path(m.library)
    old = json.loads(v.read_text())
    assert old["agrees"] and old["probe"] == rmodel.PROBE_VERSION
    v.write_text(json.dumps(dict(old, probe=rmodel.PROBE_VERSION - 1)))
    monkeypatch.setattr(rmodel, "_disagreement", lambda g, h, r: ("test: rejected", True))
    with pytest.warns(RuntimeWarning, match="was not used: test: rejected"):
        p = rmodel.load(NAME)
    assert not p.library.name.startswith(f"{NAME}-n")
    assert json.loads(v.read_text()) == dict(old, agrees=False, why="test: rejected")


def test_the_old_defaults_loop_is_caught_where_the_compiler_breaks_it(tmp_path, monkeypatch):
    """rigid1 with <name>_default_params written as before session 12 (a loop over a constant
    array, the form GCC 12.2 -march=native broke on an AVX-512 Intel host) and the manifest's
    hash updated: whatever the host, the library load() uses gives the spacecraft file's defaults
    bit for bit (on that host the host build is rejected, and its verdict names default_params)."""
    import hashlib
    from flexmex.derive.emit.pipeline import generate
    from test_optimize import RIGID
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv(rmodel.PORTABLE_ENV, raising=False)
    (tmp_path / "rigid1.toml").write_text(RIGID)
    generate([tmp_path / "rigid1.toml"], out_dir=tmp_path / "gen")
    d = tmp_path / "gen" / "rigid1"
    c = d / "rigid1.c"
    text = c.read_text()
    a = text.index("void rigid1_default_params(double *restrict p)\n{\n")
    b = text.index("}\n", a) + 2
    vals = [ln.split("=", 1)[1].split(";", 1)[0].strip() for ln in text[a:b].splitlines() if "p[" in ln]
    old_form = ("static const double rigid1_defaults_[RIGID1_NP] = {\n    " + ",\n    ".join(vals) + "\n};\n\n"
                "void rigid1_default_params(double *restrict p)\n{\n    int i;\n"
                "    for (i = 0; i < RIGID1_NP; ++i) p[i] = rigid1_defaults_[i];\n}\n")
    c.write_text(text[:a] + old_form + text[b:])
    man = json.loads((d / "manifest.json").read_text())
    data = c.read_bytes()
    man["files"]["rigid1.c"] = {"bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}
    (d / "manifest.json").write_text(json.dumps(man))
    import warnings
    want = np.array([e["default"] for e in man["parameters"]], dtype=float)
    own = [f for f in rmodel._compiler()[1:] if f.startswith(("-march", "-mtune", "-mavx", "-mcpu"))]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            m = rmodel.load(d)
        except rmodel.ModelError as e:
            # a CC that carries its own instruction-set flags puts them on every build (they come
            # last and win), the portable reference too: then no build is right, and load refuses
            # the library with the parameter named, never flies it (README "Where the suite was run")
            assert own and "a_g_1_y = 1.0" in str(e) and "manifest.json" in str(e), (own, str(e))
            return
    said = [w for w in caught if issubclass(w.category, RuntimeWarning)
            and "host build (-march=native) was not used" in str(w.message)]
    assert len(vals) == m.np and m.default_params.tobytes() == want.tobytes()
    for v in (tmp_path / "cache").glob("rigid1-n*.agrees.json"):
        verdict = json.loads(v.read_text())
        assert verdict["agrees"] or verdict["why"].startswith("default_params: a_g_1_y is 1.0"), verdict
        # the user is told when the host build was not used, and why
        assert verdict["agrees"] == (not said) and all("a_g_1_y" in str(w.message) for w in said), said


@pytest.mark.parametrize("args,says", [
    ([], "usage: python -m flexmex.runtime.hostcheck"),
    (["{gen}", "{tmp}/none.so", "{tmp}/none.so"], "hostcheck: error: HOST_LIB"),
    (["{tmp}/no_model", "{tmp}/text.so", "{tmp}/text.so"], "cannot read manifest"),
    (["{gen}", "{tmp}/text.so", "{tmp}/text.so"], "hostcheck: error:"),
    (["{gen}", "{tmp}/other.so", "{tmp}/other.so"], "hostcheck: error: AttributeError"),   # no model's library
])
def test_the_probe_program_refuses_bad_input(tmp_path, args, says):
    """python -m flexmex.runtime.hostcheck with missing arguments, a missing library, a folder
    that is no model, or a file that is no library: one line on stderr, exit status 2, nothing on
    stdout (so the caller never reads it as a verdict)."""
    import sys
    (tmp_path / "text.so").write_text("not a library\n")
    (tmp_path / "other.c").write_text("int other(void) { return 0; }\n")
    cc = rmodel._compiler()
    subprocess.run(cc + ["-shared", "-fPIC", str(tmp_path / "other.c"), "-o", str(tmp_path / "other.so")], check=True)
    argv = [a.format(gen=REPO / "generated" / NAME, tmp=tmp_path) for a in args]
    proc = subprocess.run([sys.executable, "-P", "-m", "flexmex.runtime.hostcheck", *argv],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and proc.stdout == "", (proc.returncode, proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and says in lines[0], proc.stderr
