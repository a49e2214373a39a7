"""The reproduction's figures drawn in a process pool (runtime/reproduction/render.py): the same
PNG bytes as the serial path, the Figs. 5-6 group drawn once, a serial fallback."""
from __future__ import annotations

import json
import os
import signal
from concurrent.futures import Future, wait
from pathlib import Path

import pytest

from flexmex.runtime import plots
from flexmex.runtime.reproduction import render, scenarios

REPO = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.skipif(not (REPO / "generated" / "pyramid4" / "manifest.json").is_file(),
                                reason="generated/ not present (run 'flexmex generate')")

GROUP = ["fig5_6_avoidance_case1", "fig5_6_avoidance_case2", "fig5_6_avoidance_case3"]


@pytest.fixture(scope="module")
def flown():
    """fig4 (2 runs) and the three Table 3 cases (one run each): (scenario, model, data, group)."""
    out = {}
    group: dict = {}
    for n in ["fig4_sda_vs_sr"] + GROUP:
        out[n] = scenarios.run_scenario(n)
    for n in GROUP:
        group.update(out[n][2])
    return {n: (*v, group if n in GROUP else None) for n, v in out.items()}


def _draw_all(renderer, flown, root: Path) -> dict:
    jobs = {n: renderer.submit(scen, model, data, group) for n, (scen, model, data, group) in flown.items()}
    files = {}
    for n, j in jobs.items():
        paths, _ = renderer.write(j, root / n)
        files.update({f"{n}/{p.name}": p.read_bytes() for p in paths})
    return jobs, files


def test_pool_draws_the_bytes_of_the_serial_path(flown, tmp_path):
    with render.Renderer(2) as pool:
        assert pool.workers == 2
        jobs, drawn = _draw_all(pool, flown, tmp_path / "pool")
        handles = [h for j in jobs.values() for _, h in j]
        assert all(isinstance(h[0], Future) for h in handles)            # drawn by the workers
        assert len({id(h) for h in handles}) == 3 and len(handles) == 7   # fig4 + fig5 + fig6: the group once
    # the serial path (flexmex simulate's, and reproduce's before the pool): plot_scenario with the model
    direct = {}
    for n in ("fig4_sda_vs_sr", "fig5_6_avoidance_case2"):
        scen, model, data, group = flown[n]
        direct.update({f"{n}/{p.name}": p.read_bytes()
                       for p in plots.plot_scenario(scen, model, data, tmp_path / "direct" / n, group=group)})
    assert sorted(drawn) == sorted(
        ["fig4_sda_vs_sr/fig4_torques.png"] + [f"{n}/{f}" for n in GROUP for f in ("fig5_torques.png",
                                                                                  "fig6_reorientation.png")])
    for name, png in drawn.items():
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        n, f = name.split("/")
        assert png == direct["fig4_sda_vs_sr/" + f if n == "fig4_sda_vs_sr" else "fig5_6_avoidance_case2/" + f], name
    assert not list(tmp_path.rglob("*.tmp"))


def test_a_dead_worker_costs_only_time(flown, tmp_path):
    scen, model, data, group = flown["fig4_sda_vs_sr"]
    here = render.Renderer(1)                                  # the serial fallback: drawn in this process
    assert here.workers == 1 and here._pool is None
    (ref,), _ = here.write(here.submit(scen, model, data), tmp_path / "ref")
    assert ref.read_bytes() == plots.png(plots.figures(scen, model, data)[0][1]())
    with render.Renderer(2) as pool:
        jobs = pool.submit(scen, model, data)
        for pid in list(pool._pool._processes):                # killed while drawing (a draw takes > 0.1 s)
            os.kill(pid, signal.SIGKILL)
        wait([jobs[0][1][0]])                                  # the pool has seen it: BrokenProcessPool
        (p,), _ = pool.write(jobs, tmp_path / "pool")
        assert pool._pool is None                              # the broken pool was dropped; drawn here
    assert p.read_bytes() == ref.read_bytes()


def test_one_cpu_or_no_pool_draws_here(monkeypatch):
    monkeypatch.setattr(render, "default_workers", lambda: 1)
    r = render.Renderer()
    assert r.workers == 1 and r._pool is None

    def no_semaphores(*a, **k):
        raise OSError(38, "Function not implemented")

    monkeypatch.setattr(render, "ProcessPoolExecutor", no_semaphores)
    r = render.Renderer(4)
    assert r.workers == 1 and r._pool is None


def test_default_pool_size_is_the_cpus_this_process_may_use():
    n = render.default_workers()
    assert n >= 1
    if hasattr(os, "sched_getaffinity"):
        assert n == len(os.sched_getaffinity(0))


def test_reproduce_workers_must_be_positive(tmp_path, capsys):
    from flexmex.runtime.cli import main

    assert main(["reproduce", "fig4_sda_vs_sr", "--workers", "0", "--quiet", "--out", str(tmp_path / "o")]) == 2
    cap = capsys.readouterr()
    assert cap.out == "" and cap.err.splitlines() == [
        "flexmex: error: --workers 0: must be at least 1 (1: everything in this process)"]
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("workers", [1, 2])
def test_summary_records_the_figures_in_order(tmp_path, workers):
    """reproduce (runs flown in threads, figures in the pool; or both here) lists the files as the
    serial path wrote them: the npz, then the figures in plots.figures order."""
    summ = scenarios.reproduce(["fig4_sda_vs_sr"], out=tmp_path, workers=workers)
    js = json.loads((tmp_path / "fig4_sda_vs_sr" / "summary.json").read_text())
    assert js["files"] == summ["fig4_sda_vs_sr"]["files"] == ["sr.npz", "sda.npz", "fig4_torques.png"]
    assert all(c["verdict"] == "agrees" for c in js["claims"])
