"""What ``flexmex simulate --help`` and ``flexmex simulate SPACECRAFT --list`` print: every law,
every ``--set`` key with its unit and default, the inputs, and the default start.

Rendered from the tables where the keys are defined: the laws and their parameters
(``runtime/sim.py``: LAWS, LAW_DOC, LAW_PARAM_DOC), the initial conditions and run keys
(``runtime/runkeys.py``: INITIAL_KEYS, INITIAL_DOC, RUN_KEYS, RUN_DOC, DEFAULT_START) and,
for ``--list``, the spacecraft's own manifest (``generated/<name>/manifest.json``: model
parameters and inputs with units and defaults; devices and appendages by name).  Reading a
manifest compiles nothing.
"""
from __future__ import annotations

import difflib
import json
from pathlib import Path
from typing import Mapping

from .errors import UsageError

KINDS = ("law parameters", "initial conditions", "run keys", "model parameters")


def _tables():
    from . import runkeys, sim

    return sim, runkeys


def _fmt_rows(rows, indent="  ") -> list[str]:
    """Aligned columns; the last column is free text."""
    if not rows:
        return []
    n = len(rows[0])
    w = [max(len(str(r[i])) for r in rows) for i in range(n - 1)]
    return [indent + "  ".join(str(c).ljust(w[i]) for i, c in enumerate(r[:-1])) + "  " + str(r[-1])
            for r in rows]


def _laws(sim) -> list[str]:
    rows = [(name, sim.LAW_DOC.get(name, "")) for name in sim.LAWS]
    return ["Laws (--law):"] + _fmt_rows(rows)


def _wrap(head: str, words: list[str], width: int = 96, indent: str = "  ") -> list[str]:
    out, cur = [], indent + head
    pad = " " * len(cur)
    for w in words:
        if len(cur) + 1 + len(w) > width and cur.strip() != head.strip():
            out.append(cur)
            cur = pad
        cur += ("" if cur.endswith(" ") else " ") + w
    out.append(cur)
    return out


def _law_params(sim, kinds=None) -> list[str]:
    """The law parameters by law: for any cluster (``kinds`` None: the union over clusters), or
    the ones each law reads on a cluster of these device kinds (sim.LAW_PARAMS)."""
    lines = ["Law parameters (--set NAME=VALUE), by law" + ("" if kinds is None else " on this cluster") + ":"]
    w = max(len(n) for n in sim.LAWS)
    for law in sim.LAWS:
        if kinds is None:
            names = sorted((n for n, d in sim.LAW_PARAM_DOC.items() if law in d[2]), key=str.lower)
        else:
            own = sim.law_param_names(law, kinds)
            if own is None:
                lines.append(f"  {law.ljust(w)}  (does not fly this cluster)")
                continue
            names = sorted(own, key=str.lower) or ["(none)"]
        lines += _wrap(f"{law.ljust(w)} ", names)
    rows = []
    used = None if kinds is None else {n for law in sim.LAWS for n in (sim.law_param_names(law, kinds) or ())}
    for name in sorted(sim.LAW_PARAM_DOC, key=str.lower):
        if used is not None and name not in used:          # --list: only what some law reads on this cluster
            continue
        unit, default, laws, meaning = sim.LAW_PARAM_DOC[name]
        short = len(default) <= 24
        rows.append((name, unit, default if short else "see meaning",
                     meaning + ("" if short else f" (default: {default})")))
    return (lines + ["  name  unit  default  meaning:"] + _fmt_rows(rows)
            + ["  vectors by component: q_f_0..q_f_3, omega_f_x, l_r_y, h_final_z, K1_z (diagonal), "
               "K_delta_2 / delta_final_2 (device 2)"])


def _run_keys(scn) -> list[str]:
    rows = [(k, *scn.RUN_DOC[k]) for k in scn.RUN_KEYS]
    return ["Run keys (--set NAME=VALUE; name  unit  default  meaning):"] + _fmt_rows(rows)


def _inputs_text() -> list[str]:
    return ["Open-loop inputs (added to the law's; with --law none they drive the model alone):",
            "  --input NAME=VALUE        a constant input (repeatable), NAME an input of the manifest",
            "  --inputs FILE.csv         a table: header 't' (s) and input names, then rows of numbers",
            "  --hold (default) | --linear   zero-order hold or linear interpolation between the rows;",
            "                            after the last row its values are held (the summary says so)",
            "  rk4 / cvodes: a held table's times must be multiples of dt; cvodes takes held tables only"]


def help_text() -> str:
    """The epilog of ``flexmex simulate --help`` (no spacecraft: the model's own keys are
    listed by ``--list``)."""
    sim, scn = _tables()
    init_rows = [(f"{b}_*", scn.INITIAL_DOC[b][0], scn.INITIAL_DOC[b][1],
                  f"{scn.INITIAL_DOC[b][3]}; keys {scn.INITIAL_DOC[b][2]}") for b in scn.INITIAL_KEYS]
    lines = (_laws(sim) + [""] + _law_params(sim) + [""]
             + ["Initial conditions (--set NAME=VALUE; key  unit  default  meaning):"] + _fmt_rows(init_rows)
             + [f"  default start: {scn.DEFAULT_START}", ""]
             + _run_keys(scn) + [""]
             + ["Model parameters (--set NAME=VALUE): every parameter of the spacecraft's manifest, e.g.",
                "  I_tw_2 [kg m^2] rotor transverse inertia of device 2, EI_1 [N m^2] bending stiffness of",
                "  appendage 1; 'flexmex simulate SPACECRAFT --list' lists them with units and defaults.", ""]
             + _inputs_text())
    return "\n".join(lines)


# ------------------------------------------------------------------------------------ per spacecraft

def _manifest(spacecraft: str) -> tuple[Path, dict]:
    from .model import find

    d = find(spacecraft)
    path = d / "manifest.json"
    try:
        return d, json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise UsageError(f"{path}: cannot read manifest: {e}") from None


def _structure(man: dict) -> tuple[list, list]:
    st = man.get("structure") if isinstance(man.get("structure"), Mapping) else {}
    devs = [d for d in st.get("devices", []) if isinstance(d, Mapping)]
    apps = [a for a in st.get("appendages", []) if isinstance(a, Mapping)]
    return devs, apps


def initial_keys(man: dict) -> list[tuple[str, str, str, str]]:
    """The concrete initial-condition keys of a spacecraft: (key, unit, default, meaning)."""
    _, scn = _tables()
    devs, apps = _structure(man)
    init = {int(d["index"]): d for d in (man.get("initial") or {}).get("devices", []) if isinstance(d, Mapping)}
    doc = scn.INITIAL_DOC
    rows = [(f"q0_{i}", "1", f"{v:g}", f"{doc['q0'][3]}" if i == 0 else "") for i, v in enumerate(scn.Q0_EQ336)]
    rows += [(f"omega0_{a}", "rad/s", "0", doc["omega0"][3] if a == "x" else "") for a in "xyz"]
    gim = [d for d in devs if d.get("gimballed")]
    spin = [d for d in devs if d.get("free_spin")]
    for j, d in enumerate(gim, 1):
        d0 = init.get(int(d.get("index", 0)), {}).get("delta0", 0.0)
        rows.append((f"delta0_{j}", "rad", f"{float(d0):g}", f"gimbal angle of {d.get('name')} (device {d.get('index')})"))
    for j, d in enumerate(gim, 1):
        rows.append((f"delta_dot0_{j}", "rad/s", "0", f"gimbal rate of {d.get('name')}"))
    for j, d in enumerate(spin, 1):
        w = init.get(int(d.get("index", 0)), {}).get("omega_swr", 0.0)
        rows.append((f"omega_swr0_{j}", "rad/s", f"{float(w):g}", f"rotor rate of {d.get('name')} (relative to its gimbal)"))
    k = 0
    for a in apps:
        for i in range(1, int(a.get("modes", 0)) + 1):
            rows.append((f"nu0_{k}", "m", "0", f"modal amplitude nu_{a.get('index')}_{i}: {a.get('name')}, mode {i}"))
            k += 1
    for kk in range(k):
        rows.append((f"mu0_{kk}", "m/s", "0", f"modal rate (as nu0_{kk})"))
    return rows


def list_text(spacecraft: str) -> str:
    """``flexmex simulate SPACECRAFT --list``: every key of this spacecraft."""
    sim, scn = _tables()
    d, man = _manifest(spacecraft)
    name = str((man.get("spacecraft") or {}).get("name") or d.name)
    devs, apps = _structure(man)
    kinds = sorted({str(x.get("kind")) for x in devs}) or ["none"]
    dl = ", ".join(f"{x.get('name')}:{x.get('kind')}" for x in devs) or "none"
    al = ", ".join(f"{a.get('name')}:{a.get('modes')} modes" for a in apps) or "none"
    lines = [f"{name}: {len(devs)} device(s) ({dl}), {len(apps)} appendage(s) ({al}); from {d / 'manifest.json'}", ""]
    lines += _laws(sim)
    lines += [f"  (lyapunov, direct and spm need an all-MW or all-CMG cluster, torque a CMG cluster; "
              f"this one: {', '.join(kinds)})", ""]
    lines += _law_params(sim, {str(x.get("kind")) for x in devs}) + [""]
    lines += ["Initial conditions (--set NAME=VALUE; key  unit  default  meaning):"]
    lines += _fmt_rows(initial_keys(man))
    lines += [f"  default start: {scn.DEFAULT_START}", ""]
    lines += _run_keys(scn) + [""]
    prm = [(p["name"], p.get("unit", ""), f"{float(p.get('default', 0.0)):g}", p.get("meaning", ""))
           for p in man.get("parameters", []) if isinstance(p, Mapping)]
    lines += [f"Model parameters (--set NAME=VALUE; the manifest's; name  unit  default  meaning):"]
    lines += _fmt_rows(prm) + [""]
    ins = [(p["name"], p.get("unit", ""), p.get("meaning", "")) for p in man.get("inputs", []) if isinstance(p, Mapping)]
    lines += ["Inputs (--input NAME=VALUE, or columns of --inputs FILE.csv; name  unit  meaning):"]
    lines += _fmt_rows(ins) + [""] + _inputs_text()[1:]
    return "\n".join(lines)


def all_keys(model) -> dict[str, list[str]]:
    """The concrete --set keys of a loaded model, by kind (for the nearest matches)."""
    sim, scn = _tables()
    law = list(sim.LAW_PARAM_NAMES) + [f"q_f_{i}" for i in range(4)]
    law += [f"{b}_{a}" for b in sorted(sim.VECTORS) if b != "q_f" for a in "xyz"]
    law += [f"K1_{a}" for a in "xyz"] + [f"{b}_{j}" for b in sim.PER_DEVICE for j in range(1, len(model.devices) + 1)]
    init = [r[0] for r in initial_keys(model.manifest)]
    return {"law parameters": law, "initial conditions": init, "run keys": list(scn.RUN_KEYS),
            "model parameters": list(model.param_names)}


def unknown_key(key: str, model) -> UsageError:
    """One line: the key is none of the kinds; the nearest keys; where the full list is."""
    keys = all_keys(model)
    flat = [k for ks in keys.values() for k in ks]
    near = difflib.get_close_matches(key, flat, n=4, cutoff=0.6)
    if not near:
        near = [k for k in flat if k.lower() == key.lower()][:4]
    firsts: dict[str, str] = {}                  # the first key of each initial condition
    for k in keys["initial conditions"]:
        firsts.setdefault(k.rpartition("_")[0], k)
    ex = {"law parameters": "k0, K1, q_f_0, t_man, inverse, ...",
          "initial conditions": ", ".join(firsts.values()) + ", ...",
          "run keys": ", ".join(keys["run keys"]),
          "model parameters": ", ".join(keys["model parameters"][:3]) + ", ... (the manifest's, e.g. "
          + ", ".join(k for k in ("I_tw_2", "EI_1") if k in keys["model parameters"]) + ")"}
    kinds = "; ".join(f"{k}: {ex[k]}" for k in KINDS)
    return UsageError(f"unknown --set key {key!r}" + (f" (nearest: {', '.join(near)})" if near else "")
                      + f"; the keys are {kinds}; 'flexmex simulate {model.name} --list' lists them all")
