"""Hostile input to the command line (issue 8, secs. 2 and 4), run as a user would.

Every case asserts the exit status, the one line ``flexmex: error: ...`` (no traceback) with
the input and the rule it names, and that nothing of the user's was lost: the files of the
user's directory are still there, byte for byte.  Everything here is fast: refusals happen
before any derivation or simulation, the simulations that run are a few steps of the smallest
models (pyramid4, smallsat_mw, smallsat_cmg), and one generation (pyramid4) checks the clean-up.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive import rules
from flexmex.derive import spec
from flexmex.runtime import cli
from flexmex.runtime import fileio
from flexmex.runtime import laws_ref as lr
from flexmex.runtime import sim

REPO = Path(__file__).resolve().parent.parent
GEN = REPO / "generated"
PYRAMID = REPO / "configs" / "pyramid4.toml"
SMALLSAT_MW = REPO / "configs" / "smallsat_mw.toml"

needs_generated = pytest.mark.skipif(not (GEN / "pyramid4" / "manifest.json").is_file(),
                                     reason="generated/ not present (run 'flexmex generate')")


# ------------------------------------------------------------------------------ helpers

def run_cli(*argv, cwd=None, env=None) -> subprocess.CompletedProcess:
    """``python -m flexmex.runtime.cli ARGV`` in a fresh interpreter with this tree first on the path."""
    e = dict(os.environ, PYTHONPATH=str(REPO), **(env or {}))
    return subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", *map(str, argv)], cwd=cwd or REPO, env=e,
                          capture_output=True, text=True, timeout=300)


def one_line_error(proc: subprocess.CompletedProcess, status: int, *needles: str) -> str:
    """The process exited with ``status`` and said exactly one line ``flexmex: error: ...``
    holding every needle; returns that line."""
    assert proc.returncode == status, (proc.returncode, proc.stderr[-2000:])
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("flexmex: error: "), proc.stderr[-2000:]
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def in_process(capsys, *argv) -> tuple[int, str]:
    """flexmex.runtime.cli.main(ARGV) in this process: (status, the one error line or '')."""
    rc = cli.main([str(a) for a in argv])
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("\r")]
    if rc:
        assert len(lines) == 1 and lines[0].startswith("flexmex: error: "), err
        return rc, lines[0]
    return rc, ""


def tree(d: Path) -> dict[str, bytes]:
    """Every file under d (hidden ones too) -> its bytes; directories as b'<dir>'."""
    out = {}
    for p in sorted(Path(d).rglob("*")):
        out[p.relative_to(d).as_posix()] = b"<dir>" if p.is_dir() else p.read_bytes()
    return out


def user_dir(path: Path, files: dict[str, str]) -> dict[str, bytes]:
    for name, text in files.items():
        f = path / name
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(text)
    return tree(path)


def dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


# ============================================================================ sec. 2: nothing lost

def test_generate_refuses_a_directory_that_is_not_flexmex_output(tmp_path):
    out = tmp_path / "models"
    before = user_dir(out, {"pyramid4/thesis.tex": "my thesis\n", "pyramid4/data/run1.csv": "1,2\n"})
    line = one_line_error(run_cli("generate", PYRAMID, "--out", out), 2, str(out / "pyramid4"), "not flexmex output")
    assert "manifest" in line
    assert tree(out) == before


@needs_generated
def test_generate_refuses_a_model_directory_holding_other_files(tmp_path):
    """A directory of ours with a file generation would not write: refused, the file kept."""
    out = tmp_path / "models"
    shutil.copytree(GEN / "pyramid4", out / "pyramid4")
    (out / "pyramid4" / "my_notes.txt").write_text("tuning notes\n")
    before = tree(out)
    one_line_error(run_cli("generate", PYRAMID, "--out", out), 2, str(out / "pyramid4"), "my_notes.txt",
                   "did not generate")
    assert tree(out) == before


@needs_generated
def test_generate_out_inside_a_model_directory_at_a_file_or_uncreatable(tmp_path):
    snapshot = tree(GEN / "pyramid4")
    one_line_error(run_cli("generate", PYRAMID, "--out", GEN / "pyramid4"), 2, "inside the generated model directory")
    one_line_error(run_cli("generate", PYRAMID, "--out", GEN / "pyramid4" / "sub"), 2,
                   "inside the generated model directory")
    assert tree(GEN / "pyramid4") == snapshot
    f = tmp_path / "afile"
    f.write_bytes(b"keep me")
    one_line_error(run_cli("generate", PYRAMID, "--out", f), 2, str(f), "not a directory")
    one_line_error(run_cli("generate", PYRAMID, "--out", f / "below"), 2, str(f / "below"), "is a file")
    assert f.read_bytes() == b"keep me"


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root writes into read-only directories")
def test_read_only_out_directory(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    (ro / "keep.txt").write_text("x")
    ro.chmod(0o555)
    try:
        one_line_error(run_cli("generate", PYRAMID, "--out", ro / "models"), 2, "not writable")
        one_line_error(run_cli("simulate", "pyramid4", "--law", "none", "--t-final", "0.1", "--quiet",
                               "--out", ro / "sim"), 2, "not writable")
    finally:
        ro.chmod(0o755)
    assert tree(ro) == {"keep.txt": b"x"}


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux /proc (a tree no one can write)")
def test_uncreatable_out_directory(tmp_path, capsys):
    """A path where no directory can be created (under /proc, refused even to root): one line,
    exit 2, before any work (check --json would otherwise fail after the whole check)."""
    for argv in (["generate", PYRAMID, "--out", "/proc/flexmex-test"],
                 ["simulate", "pyramid4", "--law", "none", "--t-final", "0.1", "--quiet", "--out", "/proc/flexmex-test"],
                 ["reproduce", "fig4_sda_vs_sr", "--quiet", "--out", "/proc/flexmex-test"],
                 ["check", "--json", "/proc/flexmex-test/check.json"]):
        rc, line = in_process(capsys, *argv)
        assert rc == 2 and "/proc/flexmex-test" in line and "cannot write there" in line, line
    one_line_error(run_cli("run", "--out", "/proc/flexmex-test"), 2, "cannot write there")


@needs_generated
def test_simulate_refuses_a_run_directory_that_is_not_flexmex_output(tmp_path, capsys):
    out = tmp_path / "runs"
    before = user_dir(out, {"pyramid4_none/summary.json": '{"mine": true}\n', "elsewhere.txt": "x"})
    one_line_error(run_cli("simulate", "pyramid4", "--law", "none", "--t-final", "0.1", "--quiet", "--out", out),
                   2, str(out / "pyramid4_none"), "not flexmex output")
    assert tree(out) == before
    # the parent directory is the user's to share: a new run directory beside their files is fine,
    # and the run directory, now marked, may be written again
    for _ in range(2):
        rc, _ = in_process(capsys, "simulate", "smallsat_mw", "--law", "none", "--t-final", "0.1", "--quiet",
                           "--out", out)
        assert rc == 0
    assert (out / "smallsat_mw_none" / fileio.OUTPUT_MARKER).is_file()
    assert {k: v for k, v in tree(out).items() if not k.startswith("smallsat_mw_none")} == before


@needs_generated
def test_simulate_out_inside_a_model_directory_or_at_a_file(tmp_path):
    snapshot = tree(GEN / "pyramid4")
    one_line_error(run_cli("simulate", "pyramid4", "--law", "none", "--t-final", "0.1", "--quiet",
                           "--out", GEN / "pyramid4"), 2, "inside the generated model directory")
    assert tree(GEN / "pyramid4") == snapshot
    f = tmp_path / "afile"
    f.write_bytes(b"keep me")
    one_line_error(run_cli("simulate", "pyramid4", "--law", "none", "--t-final", "0.1", "--quiet", "--out", f),
                   2, "is a file")
    assert f.read_bytes() == b"keep me"


def test_reproduce_and_run_refuse_a_directory_that_is_not_flexmex_output(tmp_path):
    out = tmp_path / "mine"
    before = user_dir(out, {"REPORT.md": "# my report\n", "check.json": "{}\n"})
    for argv in (["reproduce", "fig4_sda_vs_sr", "--quiet"], ["run"]):
        one_line_error(run_cli(*argv, "--out", out), 2, f"--out {out}", "not flexmex output", "REPORT.md")
    assert tree(out) == before
    # a marked directory whose scenario (or generated model) directory is the user's
    marked = tmp_path / "marked"
    before = user_dir(marked, {fileio.OUTPUT_MARKER: fileio.OUTPUT_MARKER_TEXT,
                               "fig4_sda_vs_sr/figure.png": "not a png",
                               "fig19_20_hubble_lyapunov_spw/x.txt": "x", "generated/hubble/notes.txt": "n"})
    one_line_error(run_cli("reproduce", "fig4_sda_vs_sr", "--quiet", "--out", marked), 2,
                   str(marked / "fig4_sda_vs_sr"), "not flexmex output")
    one_line_error(run_cli("run", "--out", marked), 2, str(marked / "fig19_20_hubble_lyapunov_spw"))
    shutil.rmtree(marked / "fig19_20_hubble_lyapunov_spw")
    before = tree(marked)
    one_line_error(run_cli("run", "--out", marked), 2, str(marked / "generated" / "hubble"), "not flexmex output")
    assert tree(marked) == before


@needs_generated
def test_staging_leftovers_are_not_models_and_are_cleaned_up(tmp_path):
    """An interrupted generate leaves .<name>.tmp-<pid>-* beside the models: never listed, and
    the next generate removes it (not a hidden directory holding anything else)."""
    root = tmp_path / "gen"
    shutil.copytree(GEN / "pyramid4", root / "pyramid4")
    pid = dead_pid()
    stale = root / f".pyramid4.tmp-{pid}-abc12345"
    shutil.copytree(GEN / "pyramid4", stale)
    (stale / "pyramid4.c").write_bytes(b"half written")
    legacy = root / ".hubble.tmp-k2j4h5g6"                      # an older flexmex's name (no pid)
    legacy.mkdir()
    (legacy / "manifest.json").write_text("{")
    foreign = root / f".pyramid4.tmp-{pid}-keepme00"           # looks alike, holds the user's file
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    env = {"FLEXMEX_GENERATED": str(root)}
    line = one_line_error(run_cli("simulate", "nosuch", "--law", "none", "--quiet", env=env), 2, "available: pyramid4")
    assert "tmp" not in line.split("available:")[1]
    p = run_cli("generate", PYRAMID, "--out", root)
    assert p.returncode == 0, p.stderr
    assert not stale.exists() and not legacy.exists()
    assert (foreign / "notes.txt").read_text() == "mine"
    assert tree(root / "pyramid4") == tree(GEN / "pyramid4")
    assert sorted(os.listdir(root)) == sorted(["pyramid4", foreign.name])


# ============================================================================ sec. 4: spacecraft files

def _edit(src: Path, tmp_path: Path, old: str, new: str, name="hostile.toml") -> Path:
    text = src.read_text()
    assert text.count(old) >= 1, old
    p = tmp_path / name
    p.write_text(text.replace(old, new, 1))
    return p


def _cluster_file(tmp_path: Path, n: int) -> Path:
    row = lambda v: "[" + ", ".join([v] * n) + "]"        # noqa: E731
    text = "\n".join([
        'name = "many"', "[hub]", "mass = 100.0", "inertia = [[86.2, 0, 0], [0, 85.1, 0], [0, 0, 113.6]]",
        "first_moment = [0.0, 0.0, 0.0]", "[cluster]", f"kind = {row(chr(34) + 'mw' + chr(34))}",
        f"spin_axes = {row('[1.0, 0.0, 0.0]')}", f"gimbal_axes = {row('[0.0, 1.0, 0.0]')}",
        *(f"{k} = {row('0.01')}" for k in ("I_sw", "I_tw", "I_sg", "I_gg", "I_tg")), f"omega_swr = {row('10.0')}", ""])
    p = tmp_path / "many.toml"
    p.write_text(text)
    return p


HOSTILE_FILES = {
    # id: (source, old, new, field, rule words)
    "400-digit mass": (PYRAMID, "mass = 100.0", "mass = " + "9" * 400, "hub.mass", "too large for a double"),
    "1e308 inertia": (PYRAMID, "[[86.215,", "[[1e308,", "hub.inertia[0][0]", "beyond the limit 1e+12"),
    "subnormal mass": (PYRAMID, "mass = 100.0", "mass = 5e-324", "hub.mass", "at least 1e-12"),
    "deep nesting": (PYRAMID, "first_moment = [0.0, 0.0, 0.0]", "first_moment = " + "[" * 100000 + "]" * 100000,
                     "(toml)", "nested too deeply"),
    "modes 1000": (SMALLSAT_MW, "modes = 2", "modes = 1000", "appendages[0].modes", "--allow-large"),
    "modes 10**18": (SMALLSAT_MW, "modes = 2", "modes = 1000000000000000000", "appendages[0].modes",
                     "more than the limit 20"),
    "huge h_swr": (PYRAMID, "\nh_swr = 1.8 ", "\nh_swr = 1e11 ", "devices[0].h_swr", "omega_swr"),
}


@pytest.mark.parametrize("case", sorted(HOSTILE_FILES))
def test_hostile_spacecraft_file(tmp_path, capsys, case):
    src, old, new, field, rule = HOSTILE_FILES[case]
    f = _edit(src, tmp_path, old, new)
    before = tree(tmp_path)
    out = tmp_path / "out"
    for argv in (["derive", f], ["generate", f, "--out", out]):
        rc, line = in_process(capsys, *argv)
        assert rc == 2 and f"{f}: {field}: " in line and rule in line, line
    assert not out.exists() and tree(tmp_path) == before


def test_hostile_file_under_python_m_is_one_line(tmp_path):
    """The same as a user runs it: a fresh interpreter, no traceback."""
    f = _edit(PYRAMID, tmp_path, "mass = 100.0", "mass = " + "9" * 400)
    one_line_error(run_cli("generate", f, "--out", tmp_path / "out"), 2, f"{f}: hub.mass: ", "too large for a double")


def test_a_50_mb_file_is_refused_unread(tmp_path, capsys):
    f = tmp_path / "big.toml"
    with open(f, "wb") as fh:
        fh.write(PYRAMID.read_bytes() + b"#" + b"x" * (50 << 20) + b"\n")
    rc, line = in_process(capsys, "derive", f)
    assert rc == 2 and f"{f}: (file): " in line and "1048576 bytes (1 MiB)" in line


def test_mode_override_and_device_count_limits(tmp_path, capsys):
    rc, line = in_process(capsys, "derive", SMALLSAT_MW, "--modes", "1000")
    assert rc == 2 and "--modes: 1000 modes" in line and "--allow-large" in line
    rc, line = in_process(capsys, "generate", SMALLSAT_MW, "--modes", str(10 ** 18), "--out", tmp_path / "o")
    assert rc == 2 and "--modes: " in line and "more than the limit 20" in line
    f = _cluster_file(tmp_path, 50)
    rc, line = in_process(capsys, "generate", f, "--out", tmp_path / "o")
    assert rc == 2 and f"{f}: cluster.kind: 50 devices" in line and f"at most {rules.MAX_DEVICES}" in line
    assert "FX_NMAX" in line and "--allow-large" in line
    assert not (tmp_path / "o").exists()
    # within the limit the same file is accepted (so the count is what is refused)
    assert spec.load_spacecraft(_cluster_file(tmp_path, 16)).devices.__len__() == 16


@pytest.mark.parametrize("name", ["nan", "null", "nx", "inf", "infinity", "np", "int", "bool", "sqrt", "fx_drv",
                                  "flexmex_laws", "aug", "m_pi", "huge_val"])
def test_reserved_spacecraft_names(tmp_path, capsys, name):
    f = _edit(PYRAMID, tmp_path, 'name = "pyramid4"', f'name = "{name}"')
    rc, line = in_process(capsys, "generate", f, "--out", tmp_path / "o")
    assert rc == 2 and f"{f}: name: '{name}'" in line, line
    assert not (tmp_path / "o").exists()


def test_reserved_names_cover_the_runtime_c():
    """The reserved set is recomputed from the C: every object-like macro of runtime/csrc (its
    lower-case form would be FX_UPPER) and every runtime identifier <prefix>_<suffix> with a
    suffix the generated code appends to the name (generated/pyramid4) must be refused."""
    def strip(s):
        s = re.sub(r"/\*.*?\*/", " ", s, flags=re.S)
        return re.sub(r'"(\\.|[^"\\])*"', '""', s)

    csrc = REPO / "runtime" / "csrc"
    text = "".join(strip(p.read_text()) for p in sorted(csrc.iterdir()) if p.suffix in (".c", ".h"))
    macros = set(re.findall(r"#\s*define\s+([A-Za-z_][A-Za-z0-9_]*)", text))
    idents = set(re.findall(r"\b[A-Za-z_][A-Za-z0-9_]*\b", text))
    gen = (GEN / "pyramid4" / "pyramid4.c").read_text() + (GEN / "pyramid4" / "pyramid4.h").read_text()
    lower = set(re.findall(r"\bpyramid4_([A-Za-z0-9_]+)", gen))          # <name>_<suffix>
    upper = set(re.findall(r"\bPYRAMID4_([A-Za-z0-9_]+)", gen))          # <NAME>_<SUFFIX>
    assert {"rhs", "velocities"} <= lower and {"NX", "H"} <= upper
    must = {m.lower() for m in macros if m in (m.upper(), m.lower())}    # FX_UPPER / FX_NAME expand them
    must |= {i[: -len(s) - 1] for i in idents for s in lower if i.endswith("_" + s) and len(i) > len(s) + 1}
    must |= {i[: -len(s) - 1].lower() for i in idents for s in upper if i.endswith("_" + s) and len(i) > len(s) + 1
             and i[: -len(s) - 1].isupper()}
    must = {n for n in must if spec.NAME_RE.match(n)}
    assert {"nx", "aug", "fake"} <= must
    unrefused = sorted(n for n in must if spec.c_prefix_problem(n) is None and n not in spec.C99_KEYWORDS)
    assert not unrefused, unrefused
    for n in ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble", "nxsat", "fxsat"):
        assert spec.c_prefix_problem(n) is None, n


def test_device_and_appendage_names_never_reach_c():
    """Why the reserved rule is on the spacecraft name only: no device or appendage name of the
    reference spacecraft occurs in its generated C."""
    for name in ("pyramid4", "smallsat_mw", "smallsat_cmg", "hubble"):
        sc = spec.load_spacecraft(REPO / "configs" / f"{name}.toml")
        code = (GEN / name / f"{name}.c").read_text() + (GEN / name / f"{name}.h").read_text()
        for obj in (*sc.devices, *sc.appendages):
            assert not re.search(rf"\b{obj.name}\b", code), (name, obj.name)


# ============================================================================ sec. 4: simulate

SIM = ("simulate", "smallsat_mw", "--law", "none", "--quiet")


@needs_generated
@pytest.mark.parametrize("extra,needles", [
    (["--set", "dt=0", "--t-final", "1"], ["dt = 0", "positive"]),
    (["--set", "dt=-0.01", "--t-final", "1"], ["dt = -0.01", "positive"]),
    (["--set", "dt=0.03", "--set", "t_out=0.1", "--t-final", "0.9"], ["dt = 0.03", "t_out = 0.1"]),
    (["--set", "dt=0.03", "--t-final", "1"], ["dt = 0.03", "whole number of steps"]),
    (["--method", "dp54", "--set", "rtol=1e-300", "--t-final", "1"], ["rtol = 1e-300", "at least 1e-13"]),
    (["--method", "cvodes", "--set", "rtol=1e-300", "--t-final", "1"], ["rtol = 1e-300", "at least 1e-13"]),
    (["--t-final", "1e12"], ["1e+14 steps", "max_steps = 1000000", "--max-steps"]),
    (["--t-final", "1e12", "--set", "dt=1e-300"], ["steps", "--max-steps"]),
    (["--t-final", "2", "--max-steps", "100"], ["200 steps", "max_steps = 100", "--max-steps"]),
    (["--t-final", "3000", "--set", "t_out=0.01"], ["300001 samples", "--max-samples"]),
    (["--method", "dp54", "--t-final", "1e4", "--set", "t_out=0.01"], ["samples", "--max-samples"]),
    (["--t-final", "1", "--set", "t_out=nan"], ["t_out", "finite"]),
    (["--t-final", "1", "--set", "t_out=abc"], ["t_out", "not a number"]),
    (["--t-final", "1", "--set", "t_out=1e300"], ["t_out = 1e+300 s is longer than"]),
    (["--t-final", "nan"], ["t_final", "finite"]),
    (["--t-final", "-1"], ["t_final = -1", "positive"]),
    (["--t-final", "1", "--set", "nu0_1=1e200"], ["nu0_1", "beyond the limit 1e+12"]),
    (["--t-final", "1", "--set", "omega0_x=1e300"], ["omega0_x", "beyond the limit"]),
    (["--t-final", "1", "--set", "delta0_1=1"], ["delta0_1", "no gimballed devices"]),
    (["--t-final", "1", "--set", "I_xx=1e308"], ["I_xx", "beyond the limit"]),
])
def test_bad_run_settings(tmp_path, capsys, extra, needles):
    rc, line = in_process(capsys, *SIM, "--out", tmp_path / "o", *extra)
    assert rc == 2
    for n in needles:
        assert n in line, (n, line)
    assert not (tmp_path / "o").exists()


@needs_generated
def test_law_parameter_beyond_the_magnitude_limit(tmp_path, capsys):
    rc, line = in_process(capsys, "simulate", "smallsat_mw", "--law", "lyapunov", "--quiet", "--t-final", "1",
                          "--set", "k0=1e308", "--out", tmp_path / "o")
    assert rc == 2 and "law parameter k0" in line and "beyond the limit" in line
    assert not (tmp_path / "o").exists()


@needs_generated
def test_the_step_limit_is_lifted_by_its_flag(tmp_path, capsys):
    rc, _ = in_process(capsys, *SIM, "--out", tmp_path / "o", "--t-final", "2", "--max-steps", "200")
    assert rc == 0


def test_limits_have_one_definition():
    text = (REPO / "runtime" / "csrc" / "laws.h").read_text()
    assert int(re.search(r"#define\s+FX_NMAX\s+(\d+)", text).group(1)) == rules.MAX_DEVICES == lr.NMAX == sim.NMAX
    assert (cli.DEFAULT_MAX_STEPS, cli.DEFAULT_MAX_SAMPLES) == (sim.DEFAULT_MAX_STEPS, sim.DEFAULT_MAX_SAMPLES)


@needs_generated
def test_generate_and_simulate_apply_the_same_size_limits(tmp_path, capsys, monkeypatch):
    """Lower the shared limits (flexmex.derive.rules) and both commands refuse the same model by the
    same number: generate the file, simulate the generated model."""
    monkeypatch.setattr(rules, "MAX_DEVICES", 3)
    rc, g = in_process(capsys, "generate", PYRAMID, "--out", tmp_path / "o")
    rc2, s = in_process(capsys, "simulate", "pyramid4", "--law", "none", "--quiet", "--t-final", "0.1",
                        "--out", tmp_path / "s")
    assert (rc, rc2) == (2, 2)
    assert "4 devices, more than 3" in g and "4 devices, more than 3" in s and "no flag lifts it" in s
    monkeypatch.undo()
    monkeypatch.setattr(rules, "MAX_MODES", 1)
    rc, g = in_process(capsys, "derive", SMALLSAT_MW)
    rc2, s = in_process(capsys, *SIM, "--t-final", "0.1", "--out", tmp_path / "s")
    assert (rc, rc2) == (2, 2)
    assert "2 modes, more than the limit 1" in g and "2 modes, more than the limit 1" in s
    assert "--allow-large" in g and "--allow-large" in s
    rc, _ = in_process(capsys, *SIM, "--t-final", "0.1", "--out", tmp_path / "s", "--allow-large")
    assert rc == 0
    assert not (tmp_path / "o").exists()


# ============================================================================ sec. 4: a law at a singular cluster

@needs_generated
def test_exact_inverse_needs_three_cmgs_table2(tmp_path):
    """The seed's Table 2 start (pyramid4's delta0, singular about [1,1,1]) with the exact inverse
    (eq. 247): four CMGs have no D^-1 -- refused before flying, naming the law and the rule
    (it said 'the control law failed (bad argument)')."""
    p = run_cli("simulate", "pyramid4", "--law", "torque", "--set", "inverse=exact", "--set", "l_r_y=-0.5",
                "--set", "l_r_z=0.5", "--t-final", "1", "--quiet", "--out", tmp_path / "o")
    line = one_line_error(p, 2, "inverse='exact'", "eq. 247", "3 CMGs", "pyramid4 has 4")
    assert "bad argument" not in line
    assert not (tmp_path / "o").exists()


@needs_generated
def test_law_failing_at_a_singular_cluster_names_law_time_singularity(tmp_path):
    """Three CMGs started at an exactly singular configuration (delta = 90, 0, 0 deg: a_t1 = a_t2,
    no torque about z): the exact inverse fails at t = 0.  Exit 3, one line naming the law, the
    time and the singularity (sigma33, the singular direction z); the state reached is saved."""
    out = tmp_path / "o"
    for law in ("torque", "lyapunov"):
        p = run_cli("simulate", "smallsat_cmg", "--law", law, "--set", "inverse=exact", "--set",
                    "delta0_1=1.5707963267948966", "--set", "l_r_z=1" if law == "torque" else "k0=1",
                    "--t-final", "1", "--quiet", "--out", out)
        line = one_line_error(p, 3, f"smallsat_cmg/{law}", "stopped at t = 0 s", f"control law '{law}'",
                              "inverse 'exact', eq. 247", "singular", "sigma33 = ", "u3 = [0.000, 0.000, 1.000]",
                              "gimbal angles [90, 0, 0] deg", str(out / f"smallsat_cmg_{law}"))
        assert "bad argument" not in line and "rhs failed" not in line
        d = out / f"smallsat_cmg_{law}"
        summ = json.loads((d / "summary.json").read_text())
        assert summ["failure"]["t_fail_s"] == 0.0
        assert summ["failure"]["cluster_at_failure"]["sigma33"] < 1e-12
        assert summ["failure"]["state_at_failure"]["delta_1"] == pytest.approx(np.pi / 2, abs=1e-15)
        npz = np.load(d / "trajectory.npz")
        assert float(npz["t_fail"]) == 0.0 and npz["x"].shape[0] == 0
        assert npz["x_fail"][list(npz["state_names"]).index("delta_1")] == pytest.approx(np.pi / 2, abs=1e-15)


@needs_generated
def test_run_stopped_while_running_saves_samples_and_state(tmp_path):
    """DP5 out of its step budget mid-run: exit 3, the time in the message, the samples up to
    that time and the state reached saved (and the budget's flag named)."""
    out = tmp_path / "o"
    p = run_cli("simulate", "smallsat_mw", "--law", "lyapunov", "--method", "dp54", "--max-steps", "20",
                "--t-final", "100", "--quiet", "--out", out)
    line = one_line_error(p, 3, "smallsat_mw/lyapunov: simulation stopped at t = ", "maximum number of steps",
                          "--max-steps", "samples (up to t = ")
    t_msg = float(re.search(r"stopped at t = ([0-9.e+-]+) s", line).group(1))
    d = out / "smallsat_mw_lyapunov"
    npz = np.load(d / "trajectory.npz")
    summ = json.loads((d / "summary.json").read_text())
    assert 0 < t_msg < 100 and float(npz["t_fail"]) == pytest.approx(t_msg, rel=1e-5)
    assert npz["t"].size >= 2 and npz["t"][-1] <= float(npz["t_fail"]) + 1e-12
    assert np.all(np.isfinite(npz["x_fail"])) and summ["failure"]["samples_saved"] == npz["t"].size
    assert (d / fileio.OUTPUT_MARKER).is_file()


@needs_generated
def test_rk4_failure_state_is_the_step_that_failed(tmp_path):
    """The driver leaves the state reached in the row after the last sample (stats[11]): at a
    singular start the law fails before the first sample is stored, and x_fail is x0."""
    from flexmex.runtime import model as rmodel

    m = rmodel.load("smallsat_cmg")
    x0 = m.initial_state(delta=[np.pi / 2, 0.0, 0.0])
    with pytest.raises(sim.SimulationError) as ei:
        sim.simulate(m, "torque", dict(inverse="exact", l_r=[0, 0, 1.0]), x0, 1.0, dt=0.01, t_out=0.1)
    e = ei.value
    assert e.t_fail == 0.0 and np.array_equal(e.x_fail, x0) and e.result.t.size == 0
    assert "singular" in e.reason and "sigma33" in e.reason


def test_exit_codes_are_documented():
    assert "3 when a simulation started and failed while" in cli.__doc__
    readme = (REPO / "README.md").read_text()
    assert "exit status 3" in readme.lower() or "exit 3" in readme.lower()


@needs_generated
def test_inverses_refuse_a_cluster_singular_to_rounding():
    """At delta = (90, 0, 0) deg the three CMGs of smallsat_cmg are singular to rounding
    (sigma33 ~ 4e-17): the exact and pseudo inverses return 'singular' (3) in the compiled law
    and in laws_ref, instead of gimbal rates ~1e15 deg/s (what they returned before); SR and
    SDA, regularised, still steer; away from it nothing changes."""
    from flexmex.runtime import model as rmodel

    m = rmodel.load("smallsat_cmg")
    x_sing = m.initial_state(delta=[np.pi / 2, 0.0, 0.0])
    x_ok = m.initial_state(delta=[np.pi / 2 - 0.3, 0.0, 0.0])
    for inv, code in (("exact", lr.ESINGULAR), ("pinv", lr.ESINGULAR), ("sr", 0), ("sda", 0)):
        _, aux = sim.eval_law(m, "torque", dict(inverse=inv, l_r=[0.0, 0.0, 1.0]), x_sing)
        assert aux["rc"] == code, (inv, aux["rc"])
        _, aux = sim.eval_law(m, "torque", dict(inverse=inv, l_r=[0.0, 0.0, 1.0]), x_ok)
        assert aux["rc"] == 0, inv
    pk = sim.pack_law(m, "torque", dict(l_r=[0.0, 0.0, 1.0]), x_sing)
    D = -(lr.axes(pk.cluster, np.array([np.pi / 2, 0.0, 0.0]))[1] * pk.cluster.h_swr)
    for inv in (lr.INV_EXACT, lr.INV_PINV):
        with pytest.raises(lr.LawError) as ei:
            lr.cmg_invert(D, inv, 0.0, np.array([0.0, 0.0, 1.0]))
        assert ei.value.code == lr.ESINGULAR
    Dn = -(lr.axes(pk.cluster, np.array([np.pi / 2 - 0.3, 0.0, 0.0]))[1] * pk.cluster.h_swr)
    assert np.allclose(Dn @ lr.cmg_invert(Dn, lr.INV_EXACT, 0.0, np.array([0.0, 0.0, 1.0])), [0, 0, 1])


@needs_generated
def test_an_interrupted_swap_is_restored_and_a_live_run_left_alone(tmp_path, monkeypatch):
    """The fallback swap renames the old output to .<name>.old-<pid>-*: if the run died there
    (<name>/ missing), the next run puts it back; a staging directory of a live process (this
    one) is not touched."""
    from flexmex.derive.emit import pipeline

    root = tmp_path / "gen"
    root.mkdir()
    old = root / f".pyramid4.old-{dead_pid()}-zz9"
    shutil.copytree(GEN / "pyramid4", old)
    live = root / f".smallsat_mw.tmp-{os.getpid()}-live0000"
    shutil.copytree(GEN / "smallsat_mw", live)
    pipeline.clean_leftovers(root)
    assert tree(root / "pyramid4") == tree(GEN / "pyramid4") and not old.exists()
    assert live.is_dir()
    from flexmex.runtime import model as rmodel

    monkeypatch.setenv("FLEXMEX_GENERATED", str(root))
    assert rmodel.available() == ["pyramid4"]


def test_allow_large_still_has_a_ceiling(tmp_path, capsys):
    """--allow-large lifts the working limits, not every bound: modes = 10**18 with the flag is
    refused before any work (a ceiling no flag lifts), and nothing is written."""
    rc, line = in_process(capsys, "generate", SMALLSAT_MW, "--modes", str(10 ** 18), "--allow-large",
                          "--out", tmp_path / "o")
    assert rc == 2 and f"more than the ceiling {rules.HARD_MAX_MODES} per appendage" in line
    assert "no flag lifts this ceiling" in line and not (tmp_path / "o").exists()
    assert rules.size_problems(3, [rules.HARD_MAX_MODES] * 3, allow_large=True) == []       # at the ceiling: fine
    assert rules.size_problems(3, [rules.HARD_MAX_MODES + 1], allow_large=True)
    assert rules.size_problems(rules.HARD_MAX_DEVICES + 1, [2], allow_large=True)


def test_a_fifo_or_directory_as_spacecraft_file_is_refused_unread(tmp_path, capsys):
    """A named pipe would block the reader forever, a directory is not a file: both refused at once."""
    fifo = tmp_path / "sc.toml"
    os.mkfifo(fifo)
    rc, line = in_process(capsys, "derive", fifo)
    assert rc == 2 and f"{fifo}: (file): not a regular file" in line
    rc, line = in_process(capsys, "generate", tmp_path, "--out", tmp_path / "o")
    assert rc == 2 and "not a regular file" in line and not (tmp_path / "o").exists()


def test_only_the_manifests_code_is_compiled(tmp_path, capsys):
    """A .c or .h a user keeps beside a generated model is never compiled into it (it is not
    verified by the manifest): a copy with a broken notes.c still flies, and the file is kept."""
    d = tmp_path / "smallsat_mw"
    shutil.copytree(GEN / "smallsat_mw", d)
    (d / "notes.c").write_text("this is not C\n")
    (d / "extra.h").write_text("#error never included\n")
    rc, _ = in_process(capsys, "simulate", d, "--law", "none", "--t-final", "0.1", "--out", tmp_path / "s", "--quiet")
    assert rc == 0
    assert (d / "notes.c").read_text() == "this is not C\n"
