"""Start-up of the runtime commands (issue 13, goal 4: simulate's per-run overhead).

``flexmex simulate`` runs a generated model: it must not import the generator (and with it
sympy, about 1 s of start-up on an idle machine), while the generator's errors stay one line
and exit 2 for the commands that do use it.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from flexmex.runtime.cli import main

REPO = Path(__file__).resolve().parent.parent

_CHILD = """
import json, sys
from flexmex.runtime.cli import main
rc = main(sys.argv[1:])
print(json.dumps(dict(rc=rc, mods=sorted(m for m in ("sympy", "flexmex.derive.emit.pipeline", "flexmex.derive.emit.c")
                                         if m in sys.modules))))
"""


def test_simulate_with_inputs_starts_without_the_generator(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-c", _CHILD, "simulate", "smallsat_mw", "--law", "none", "--t-final", "1",
                        "--set", "dt=0.01", "--input", "g_w_1=0.01", "--out", str(out), "--quiet"],
                       cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    assert res == {"rc": 0, "mods": []}
    d = out / "smallsat_mw_none"
    assert (d / "trajectory.npz").is_file() and (d / "summary.json").is_file()
    s = json.loads((d / "summary.json").read_text())
    assert s["inputs"]["columns"] == ["g_w_1"] and s["metrics"]["steps"] == 100


def test_generate_error_is_still_one_line(tmp_path, capsys):
    f = tmp_path / "afile"
    f.write_text("not a directory")
    assert main(["generate", str(REPO / "configs" / "pyramid4.toml"), "--out", str(f)]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("flexmex: error: ") and "not a directory" in lines[0], err
    assert f.read_text() == "not a directory"
    assert "flexmex.derive.emit.pipeline" in sys.modules      # the error came from the generator
