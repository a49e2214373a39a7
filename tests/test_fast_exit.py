"""``flexmex generate`` ends its process without the interpreter's teardown (runtime/cli.py
``run``): after the atexit handlers and a flush of stdout and stderr, ``os._exit``.  What that
may not lose: any output file (byte-identical to a normal run's, here generated/'s), any line
printed, the exit status, an atexit handler.  ``FLEXMEX_FULL_EXIT=1`` keeps the full teardown."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# a program that is the flexmex command (run() on sys.argv) with two probes: an atexit
# handler, which must run, and an object freed only by the interpreter's teardown
PROBE = r"""
import atexit, sys
flag = sys.argv.pop()
atexit.register(lambda: open(flag, "w").write("atexit ran"))
class Teardown:
    def __del__(self):
        sys.stderr.write("teardown ran\n")
keep = Teardown()
sys.argv = ["flexmex"] + sys.argv[1:]
from flexmex.runtime.cli import run
run()
"""


def _flexmex(args, env=None, probe_file=None):
    cmd = [sys.executable, "-m", "flexmex", *map(str, args)] if probe_file is None else \
        [sys.executable, "-c", PROBE, *map(str, args), str(probe_file)]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True,
                          env=dict(os.environ, **(env or {})), timeout=600)


def test_generate_writes_and_prints_everything(tmp_path):
    out = tmp_path / "gen"
    proc = _flexmex(["generate", "configs/smallsat_mw.toml", "--out", out])
    assert proc.returncode == 0, proc.stderr
    written = sorted(line.split(" ", 1)[1] for line in proc.stdout.splitlines() if line.startswith("wrote "))
    files = sorted(str(p) for p in (out / "smallsat_mw").iterdir())
    assert written == files and len(files) >= 5
    for p in (out / "smallsat_mw").iterdir():
        assert p.read_bytes() == (ROOT / "generated" / "smallsat_mw" / p.name).read_bytes(), p.name


def test_fast_exit_runs_atexit_and_skips_teardown(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    flag = tmp_path / "flag"
    proc = _flexmex(["generate", bad, "--out", tmp_path / "o"], probe_file=flag)
    assert proc.returncode == 2
    assert proc.stderr.startswith("flexmex: error: ") and str(bad) in proc.stderr
    assert flag.read_text() == "atexit ran"
    assert "teardown ran" not in proc.stderr          # os._exit: no teardown
    assert not (tmp_path / "o").exists()


def test_full_exit_keeps_the_teardown(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    flag = tmp_path / "flag"
    proc = _flexmex(["generate", bad, "--out", tmp_path / "o"], env={"FLEXMEX_FULL_EXIT": "1"}, probe_file=flag)
    assert proc.returncode == 2
    assert flag.read_text() == "atexit ran"
    assert "teardown ran" in proc.stderr


def test_a_profiler_gets_its_output(tmp_path):
    """python -m cProfile -o F writes F after the command returns: the fast exit must not
    skip that."""
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    prof = tmp_path / "prof.out"
    proc = subprocess.run([sys.executable, "-m", "cProfile", "-o", str(prof), "-m", "flexmex", "generate",
                           str(bad), "--out", str(tmp_path / "o")], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert "flexmex: error: " in proc.stderr           # (cProfile itself swallows the exit status)
    assert prof.is_file() and prof.stat().st_size > 0


def test_closed_stdout_and_stderr(tmp_path):
    """Started with stdout or stderr closed (the shell's ``>&-``: sys.stdout or sys.stderr is
    None), generate writes its model and ends with status 0, as the full exit does."""
    for fd in (1, 2):
        out = tmp_path / f"o{fd}"
        proc = subprocess.run(f"'{sys.executable}' -m flexmex generate configs/smallsat_mw.toml --out '{out}' {fd}>&-",
                              shell=True, cwd=ROOT, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, (fd, proc.stdout, proc.stderr)
        assert (out / "smallsat_mw" / "manifest.json").is_file()
