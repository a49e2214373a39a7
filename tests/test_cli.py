"""The command line: bad input gives exit status 2, a message naming file, field and rule, and no output."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from flexmex.runtime.cli import main

REPO = Path(__file__).resolve().parent.parent


def _bad_config(tmp_path: Path) -> Path:
    good = (REPO / "configs" / "smallsat_mw.toml").read_text()
    bad = re.sub(r"(?m)^EI = 0\.0031935", "EI = -1.0", good, count=1)
    assert bad != good, "fixture: the replacement must hit"
    path = tmp_path / "bad.toml"
    path.write_text(bad)
    return path


def test_derive_summary(capsys):
    assert main(["derive", str(REPO / "configs" / "pyramid4.toml")]) == 0
    out = capsys.readouterr().out
    assert "pyramid4" in out and "states 18" in out


def test_bad_spacecraft_file_exit_2(tmp_path, capsys):
    path = _bad_config(tmp_path)
    assert main(["derive", str(path)]) == 2
    err = capsys.readouterr().err
    assert "bad.toml" in err and "EI" in err and "positive" in err


def test_generate_bad_file_writes_nothing(tmp_path, capsys):
    path = _bad_config(tmp_path)
    out = tmp_path / "out"
    assert main(["generate", str(path), "--out", str(out)]) == 2
    assert not out.exists() or not any(out.iterdir())


def test_unknown_subcommand_exit_2():
    proc = subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", "fly-to-the-moon"], cwd=REPO,
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "invalid choice" in proc.stderr


def test_missing_file_exit_2(tmp_path, capsys):
    assert main(["derive", str(tmp_path / "nope.toml")]) == 2
    assert "nope.toml" in capsys.readouterr().err


def test_bad_set_value_exit_2(capsys):
    assert main(["simulate", "smallsat_mw", "--law", "lyapunov", "--set", "k0=abc", "--quiet"]) == 2
    assert "k0" in capsys.readouterr().err


def test_generate_duplicate_spacecraft_names_exit_2(tmp_path, capsys):
    a = tmp_path / "a.toml"
    b = tmp_path / "b.toml"
    text = (REPO / "configs" / "pyramid4.toml").read_text()
    a.write_text(text)
    b.write_text(text)
    out = tmp_path / "out"
    assert main(["generate", str(a), str(b), "--out", str(out)]) == 2
    assert "already used" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("argv", [["check", "--samples", "0"], ["derive", "configs/pyramid4.toml", "--modes", "-1"]])
def test_nonpositive_counts_exit_2(argv):
    proc = subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", *argv], cwd=REPO, capture_output=True, text=True)
    assert proc.returncode == 2, proc.stderr
    assert "must be >= 1" in proc.stderr


def test_unknown_spacecraft_under_python_m_exit_2():
    """UsageError raised deep in the runtime is the CLI's class also under ``python -m flexmex.runtime.cli``."""
    proc = subprocess.run([sys.executable, "-m", "flexmex.runtime.cli", "simulate", "nosuch", "--law", "lyapunov", "--quiet"],
                          cwd=REPO, capture_output=True, text=True)
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr and "nosuch" in proc.stderr
