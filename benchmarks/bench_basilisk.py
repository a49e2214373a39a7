"""Per step against Basilisk: the 4-GMW (VSCMG) pyramid under constant motor torques, RK4 dt = 1e-3 s.

    python benchmarks/bench_basilisk.py                       # 5 interleaved repeats, 100 s and 1 s runs
    python benchmarks/bench_basilisk.py --repeats 7 --t-long 200

Needs Basilisk (``pip install 'flexmex[bench]'``, i.e. bsk 2.12.1); not part of the tests.

The system: the pyramid4 spacecraft (configs/pyramid4.toml: the rigid hub of Table 1 and the
four devices of the 54.74 deg pyramid, Table 1 inertias, h_swr = 1.8 N m s, Table 2's gimbal
angles) with its four CMGs made gimballed momentum wheels (kind "gmw": the rotor speed is a
state, seed eqs. 211-212), generated into a temporary folder.  Basilisk builds the same system
with ``vscmgStateEffector`` (balanced wheels): hub mass 100 kg and inertia about its mass centre
as the hub's, each device at the origin with zero mass, IW = (I_sw, I_tw, I_tw) about
(gs, w2, w3) and IG = (I_sg, I_tg, I_gg) about (gs, gt, gg), gtHat0 = gg x gs0, so that
gs(gamma) = cos(gamma) gs0 + sin(gamma) gtHat0 is flexmex's a_s(delta) (seed eqs. 25-26) with
gamma = delta; Omega (rotor rate relative to the gimbal) is flexmex's omega_swr (seed eq. 10).
Both integrate with fixed-step RK4 at dt = 1e-3 s from the same start (the attitude of seed eq.
336, at rest, the rotors at 36 rad/s) under the same constant gimbal and rotor motor torques.

Checks (before any timing): after T_CHECK s the two agree on the body rate, the gimbal angles and
rates, the rotor rates and the attitude (Basilisk's MRP turned into flexmex's quaternion) to
AGREE_REL relative to each group's scale; the script stops with exit status 1 if not.

Timing: each repeat runs, in fresh processes and alternating, ``flexmex simulate DIR --law none
--input g_g_1=... --input g_w_4=... --set dt=0.001`` (the user-facing path: start-up, the run,
trajectory.npz, summary.json and the plot) and the Basilisk scenario (imports, set-up,
InitializeSimulation, ExecuteSimulation), for T_LONG and for T_SHORT.  Per step (the headline
ratio): each tool's own integration phase of the T_LONG run divided by its steps -- flexmex
simulate's ``wall_s`` (the compiled loop with the constant inputs as a held input table, the
fast path and the 2001 output samples), Basilisk's ExecuteSimulation.  Start-up: the whole
process wall of the T_SHORT run (and Basilisk's imports + set-up + InitializeSimulation).  Also
printed: (wall(T_LONG) - wall(T_SHORT)) / (steps difference) of the whole processes, which
needs an idle machine to mean anything for flexmex (its start-up varies by more than its
whole T_LONG loop takes).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
PY = sys.executable
DT = 1e-3
T_CHECK = 10.0
AGREE_REL = 1e-9            # observed (10 s): <= 6.1e-12 relative (gimbal rates); README "Against Basilisk"
Q0 = (0.1423, 0.2645, -0.5291, 0.7936)          # seed eq. 336 (flexmex simulate's default start)
U_G = (0.01, -0.005, 0.002, 0.004)              # gimbal motor torques g_g_1..4, N m
U_S = (0.001, 0.002, -0.001, 0.0005)            # rotor spin motor torques g_w_1..4, N m
TARGET = 40.0


def med(xs):
    return statistics.median(xs)


def gmw4_config(dst: Path) -> Path:
    """configs/pyramid4.toml with its four CMGs made GMWs (name gmw4); nothing else changed."""
    text = (REPO / "configs" / "pyramid4.toml").read_text()
    text, n_kind = re.subn(r'(?m)^kind = "cmg"(\s*#.*)?$', 'kind = "gmw"', text)
    text, n_name = re.subn(r'(?m)^name = "pyramid4"$', 'name = "gmw4"', text)
    if n_kind != 4 or n_name != 1:
        raise SystemExit(f"bench_basilisk: configs/pyramid4.toml changed shape ({n_kind} devices, {n_name} name)")
    p = dst / "gmw4.toml"
    p.write_text(text)
    return p


def env():
    return dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))


def flexmex_run(model_dir: Path, t_final: float, out: Path) -> dict:
    """One ``flexmex simulate`` in a fresh process: its wall, the summary, the final samples."""
    cmd = [PY, "-m", "flexmex.runtime.cli", "simulate", str(model_dir), "--law", "none", "--t-final", repr(t_final),
           "--set", f"dt={DT!r}", "--out", str(out), "--quiet"]
    for i, v in enumerate(U_G):
        cmd += ["--input", f"g_g_{i + 1}={v!r}"]
    for i, v in enumerate(U_S):
        cmd += ["--input", f"g_w_{i + 1}={v!r}"]
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env(), cwd=str(REPO), check=True, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    d = out / "gmw4_none"
    s = json.loads((d / "summary.json").read_text())
    z = np.load(d / "trajectory.npz")
    y, x = z["y"][-1], z["x"][-1]
    yn, xn = [str(v) for v in z["output_names"]], [str(v) for v in z["state_names"]]

    def pick(names, arr, pre, keys=range(1, 5)):
        return np.array([arr[names.index(f"{pre}{k}")] for k in keys])

    q = np.array([x[xn.index(f"q_{k}")] for k in range(4)])
    return dict(wall=wall, loop_s=s["metrics"]["wall_s"], steps=s["metrics"]["steps"], t=float(z["t"][-1]),
                omega=pick(yn, y, "omega_", "xyz"), delta=pick(xn, x, "delta_"), delta_dot=pick(yn, y, "delta_dot_"),
                omega_swr=pick(yn, y, "omega_swr_"), q=q / np.linalg.norm(q))


_BSK_CHILD = r"""
import json, sys, time
t_start = time.perf_counter()
import numpy as np
from Basilisk.utilities import SimulationBaseClass, macros
from Basilisk.simulation import spacecraft, vscmgStateEffector
from Basilisk.architecture import messaging
cfg = json.loads(sys.argv[1])
sim = SimulationBaseClass.SimBaseClass()
proc = sim.CreateNewProcess("proc")
proc.addTask(sim.CreateNewTask("task", macros.sec2nano(cfg["dt"])))
sc = spacecraft.Spacecraft()
sc.ModelTag = "sc"
sc.hub.mHub = cfg["m_hub"]
sc.hub.r_BcB_B = [[0.0], [0.0], [0.0]]
sc.hub.IHubPntBc_B = cfg["I_hub"]
sc.hub.sigma_BNInit = [[s] for s in cfg["sigma0"]]
sc.hub.omega_BN_BInit = [[0.0], [0.0], [0.0]]
eff = vscmgStateEffector.VSCMGStateEffector()
eff.ModelTag = "vscmgs"
for d in cfg["devices"]:
    v = messaging.VSCMGConfigMsgPayload()
    v.gsHat0_B = [[a] for a in d["gs0"]]
    v.gtHat0_B = [[a] for a in d["gt0"]]
    v.ggHat_B = [[a] for a in d["gg"]]
    v.IW1, v.IW2, v.IW3 = d["IW"]
    v.IG1, v.IG2, v.IG3 = d["IG"]
    v.massW = v.massG = 0.0
    v.Omega, v.gamma, v.gammaDot = d["Omega0"], d["gamma0"], 0.0
    v.u_s_max = v.u_g_max = v.u_s_min = v.u_g_min = -1.0        # no saturation, no dead band
    v.Omega_max = v.gammaDot_max = -1.0
    v.u_s_f = v.u_g_f = 0.0                                        # no friction
    v.wheelLinearFrictionRatio = v.gimbalLinearFrictionRatio = -1.0
    v.VSCMGModel = vscmgStateEffector.vscmgBalancedWheels
    eff.AddVSCMG(v)
sc.addStateEffector(eff)
cmd = messaging.VSCMGArrayTorqueMsgPayload()
cmd.wheelTorque = list(cfg["u_s"])
cmd.gimbalTorque = list(cfg["u_g"])
msg = messaging.VSCMGArrayTorqueMsg().write(cmd)
eff.cmdsInMsg.subscribeTo(msg)
sim.AddModelToTask("task", eff)
sim.AddModelToTask("task", sc)
sim.InitializeSimulation()
sim.ConfigureStopTime(macros.sec2nano(cfg["t_final"]))
t_init = time.perf_counter()
sim.ExecuteSimulation()
t_run = time.perf_counter()
st = lambda name: np.asarray(sc.dynManager.getStateObject(name).getState()).ravel().tolist()
print(json.dumps(dict(sigma=st(sc.hub.nameOfHubSigma), omega=st(sc.hub.nameOfHubOmega),
                      Omega=st(eff.nameOfVSCMGOmegasState), gamma=st(eff.nameOfVSCMGGammasState),
                      gammaDot=st(eff.nameOfVSCMGGammaDotsState), setup_s=t_init - t_start, run_s=t_run - t_init)))
"""


def bsk_config(cfg_path: Path, t_final: float) -> dict:
    import tomllib
    c = tomllib.loads(cfg_path.read_text())
    q0 = np.array(Q0) / np.linalg.norm(Q0)
    devs = []
    for d in c["devices"]:
        s0, g = np.array(d["spin_axis"], float), np.array(d["gimbal_axis"], float)
        devs.append(dict(gs0=s0.tolist(), gt0=np.cross(g, s0).tolist(), gg=g.tolist(),
                         IW=[d["I_sw"], d["I_tw"], d["I_tw"]], IG=[d["I_sg"], d["I_tg"], d["I_gg"]],
                         Omega0=d["h_swr"] / d["I_sw"], gamma0=float(np.radians(d["delta0_deg"]))))
    return dict(t_final=t_final, dt=DT, m_hub=float(c["hub"]["mass"]), I_hub=c["hub"]["inertia"],
                sigma0=(q0[1:] / (1.0 + q0[0])).tolist(), devices=devs, u_g=list(U_G), u_s=list(U_S))


def bsk_run(cfg_path: Path, t_final: float) -> dict:
    t0 = time.perf_counter()
    r = subprocess.run([PY, "-c", _BSK_CHILD, json.dumps(bsk_config(cfg_path, t_final))],
                       check=True, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    o = json.loads(r.stdout.strip().splitlines()[-1])
    s = np.array(o["sigma"])
    s2 = s @ s
    q = np.concatenate([[(1.0 - s2) / (1.0 + s2)], 2.0 * s / (1.0 + s2)])      # MRP -> Euler parameters
    return dict(wall=wall, setup_s=o["setup_s"], run_s=o["run_s"], omega=np.array(o["omega"]),
                delta=np.array(o["gamma"]), delta_dot=np.array(o["gammaDot"]), omega_swr=np.array(o["Omega"]), q=q)


def agreement(f: dict, b: dict) -> dict:
    """max |flexmex - Basilisk| / max(|flexmex|, tiny) per group (the quaternion up to sign)."""
    out = {}
    for k in ("omega", "delta", "delta_dot", "omega_swr", "q"):
        a, c = f[k], b[k]
        if k == "q" and a @ c < 0:
            c = -c
        out[k] = float(np.max(np.abs(a - c)) / max(np.max(np.abs(a)), 1e-300))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--t-long", type=float, default=100.0)
    ap.add_argument("--t-short", type=float, default=1.0)
    a = ap.parse_args(argv)
    import importlib.util
    if importlib.util.find_spec("Basilisk") is None:
        print("bench_basilisk: needs Basilisk (pip install 'flexmex[bench]', bsk 2.12.1)", file=sys.stderr)
        return 2
    from importlib.metadata import version
    with tempfile.TemporaryDirectory(prefix="flexmex-bsk-") as tmp:
        tmp = Path(tmp)
        cfg = gmw4_config(tmp)
        t0 = time.perf_counter()
        subprocess.run([PY, "-m", "flexmex.runtime.cli", "generate", str(cfg), "--out", str(tmp / "gen")],
                       env=env(), cwd=str(REPO), check=True, capture_output=True, text=True)
        t_gen = time.perf_counter() - t0
        mdir = tmp / "gen" / "gmw4"
        t0 = time.perf_counter()
        flexmex_run(mdir, a.t_short, tmp / "warm")          # compiles the library into the cache
        t_warm = time.perf_counter() - t0
        print(f"gmw4 generated in {t_gen:.1f} s; first simulate (library compile + run) {t_warm:.1f} s; "
              f"Basilisk {version('bsk')}; load average {os.getloadavg()[0]:.1f}\n")

        f, b = flexmex_run(mdir, T_CHECK, tmp / "check"), bsk_run(cfg, T_CHECK)
        ag = agreement(f, b)
        print(f"## Agreement after {T_CHECK:g} s (relative max difference, tolerance {AGREE_REL:g})\n")
        print("| quantity | flexmex | Basilisk | rel. difference |")
        print("|---|---|---|---|")
        for k, v in ag.items():
            print(f"| {k} | {np.array2string(f[k], precision=9)} | {np.array2string(b[k], precision=9)} | {v:.1e} |")
        print()
        if not all(v <= AGREE_REL for v in ag.values()):
            print("bench_basilisk: flexmex and Basilisk disagree (see the table)", file=sys.stderr)
            return 1

        fl, fs, bl, bs = [], [], [], []
        for r in range(a.repeats):
            fl.append(flexmex_run(mdir, a.t_long, tmp / f"l{r}"))
            bl.append(bsk_run(cfg, a.t_long))
            fs.append(flexmex_run(mdir, a.t_short, tmp / f"s{r}"))
            bs.append(bsk_run(cfg, a.t_short))
        n_l, n_s = round(a.t_long / DT), round(a.t_short / DT)
        f_step = (med([x["wall"] for x in fl]) - med([x["wall"] for x in fs])) / (n_l - n_s)
        b_step = (med([x["wall"] for x in bl]) - med([x["wall"] for x in bs])) / (n_l - n_s)
        f_loop = med([x["loop_s"] / x["steps"] for x in fl])
        b_exec = med([x["run_s"] for x in bl]) / n_l
        print(f"## Per step (RK4, dt = {DT:g} s), {a.t_long:g} s vs {a.t_short:g} s runs, "
              f"median of {a.repeats} interleaved repeats\n")
        ratio = b_exec / f_loop
        print("| path | flexmex (us/step) | Basilisk (us/step) | Basilisk / flexmex |")
        print("|---|---|---|---|")
        print(f"| integration (simulate's wall_s; ExecuteSimulation) | {1e6 * f_loop:.2f} | {1e6 * b_exec:.2f} | "
              f"**{ratio:.1f}x** (target {TARGET:g}x: {'met' if ratio >= TARGET else 'not met'}) |")
        print(f"| whole process, wall difference {a.t_long:g} s - {a.t_short:g} s | {1e6 * f_step:.2f} | "
              f"{1e6 * b_step:.2f} | {b_step / f_step:.1f}x |")
        print()
        print("| start-up | flexmex | Basilisk |")
        print("|---|---|---|")
        print(f"| whole {a.t_short:g} s run (process wall, s) | {med([x['wall'] for x in fs]):.2f} | "
              f"{med([x['wall'] for x in bs]):.2f} |")
        print(f"| of which Basilisk imports + set-up + InitializeSimulation (s) | | "
              f"{med([x['setup_s'] for x in bs]):.2f} |")
        print(f"\nload average after the runs: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
