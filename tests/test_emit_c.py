"""The standalone C emitter (flexmex.derive.emit.c): warning-free C99, equal to the numpy reference,
return codes, sanitizers, determinism, hostile spacecraft text, and the embedding example.

Every config is generated with 1 assumed mode per appendage (the structure of Phi -- scalar
device pivots, one block per appendage, the Schur complement -- is the same for any mode
count), plus hubble with its shipped mode count.  gcc is required; clang is exercised only
when installed.
"""
from __future__ import annotations

import dataclasses
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from flexmex.derive.emit import c as cemit
from flexmex.derive.model import derive
from flexmex.derive.spec import load_spacecraft, spacecraft_from_dict

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ["smallsat_mw", "smallsat_cmg", "pyramid4", "hubble"]
STRICT = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wshadow", "-Wconversion"]
SANITIZE = ["-std=c99", "-O1", "-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
            "-fno-sanitize-recover=all", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]
GCC = shutil.which("gcc")
CLANG = shutil.which("clang")
RTOL = 1e-12
FUNCS = ("rhs", "phi", "velocities", "energy", "power", "outputs")
PREPARED = ("prepare", "rhs_prepared", "velocities_prepared")
ALL = FUNCS + PREPARED

pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not found")

# A test driver: reads "n" then n records (x, u, p, k, v) from stdin and prints, per record,
# one line per function: "<name> <rc> [values...]" (values only when rc == 0) -- the six
# (x, u, p) functions, then pd = <name>_prepare(p) ("prepare <rc>"), pd[k] = v when k >= 0
# (a corrupted pd), and the prepared rhs and velocities.  Every buffer is allocated with its
# exact size (so AddressSanitizer sees any overrun) and the work array (and pd before
# prepare) is poisoned with NaN before every call (nothing may read what it did not write).
DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "@name@.h"

#define NX @NAME@_NX
#define NU @NAME@_NU
#define NP @NAME@_NP
#define NV @NAME@_NV
#define NY @NAME@_NY
#define NW @NAME@_NWORK
#define NPD @NAME@_NPD

static void out(const char *tag, int rc, const double *a, int n)
{
    int i;
    printf("%s %d", tag, rc);
    if (rc == 0)
        for (i = 0; i < n; ++i) printf(" %.17g", a[i]);
    printf("\n");
}

static void poison(double *w, int n)
{
    int i;
    for (i = 0; i < n; ++i) w[i] = NAN;
}

static int read_vec(double *a, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (scanf("%lf", &a[i]) != 1) return 0;
    return 1;
}

int main(void)
{
    int n, k, i, rc, poke;
    double *x = malloc(sizeof(double) * NX), *u = malloc(sizeof(double) * NU);
    double *p = malloc(sizeof(double) * NP), *xdot = malloc(sizeof(double) * NX);
    double *Phi = malloc(sizeof(double) * NV * NV), *vbar = malloc(sizeof(double) * NV);
    double *TV = malloc(sizeof(double) * 2), *P = malloc(sizeof(double));
    double *y = malloc(sizeof(double) * NY), *w = malloc(sizeof(double) * NW);
    double *pd = malloc(sizeof(double) * (NPD > 0 ? NPD : 1)), v;
    if (!x || !u || !p || !xdot || !Phi || !vbar || !TV || !P || !y || !w || !pd) return 4;
    @name@_default_params(p);
    out("defaults", 0, p, NP);
    printf("names");
    for (i = 0; i < NX; ++i) printf(" %s", @name@_state_names[i]);
    printf(" |");
    for (i = 0; i < NU; ++i) printf(" %s", @name@_input_names[i]);
    printf(" |");
    for (i = 0; i < NP; ++i) printf(" %s", @name@_param_names[i]);
    printf(" |");
    for (i = 0; i < NV; ++i) printf(" %s", @name@_velocity_names[i]);
    printf(" |");
    for (i = 0; i < NY; ++i) printf(" %s", @name@_output_names[i]);
    printf("\n");
    if (scanf("%d", &n) != 1) return 3;
    for (k = 0; k < n; ++k) {
        if (!read_vec(x, NX) || !read_vec(u, NU) || !read_vec(p, NP)) return 3;
        if (scanf("%d %lf", &poke, &v) != 2) return 3;
        poison(w, NW); rc = @name@_rhs(x, u, p, xdot, w); out("rhs", rc, xdot, NX);
        poison(w, NW); rc = @name@_phi(x, p, Phi, w); out("phi", rc, Phi, NV * NV);
        poison(w, NW); rc = @name@_velocities(x, p, vbar, w); out("velocities", rc, vbar, NV);
        poison(w, NW); rc = @name@_energy(x, p, TV, w); out("energy", rc, TV, 2);
        poison(w, NW); rc = @name@_power(x, u, p, P, w); out("power", rc, P, 1);
        poison(w, NW); rc = @name@_outputs(x, p, y, w); out("outputs", rc, y, NY);
        poison(pd, NPD); rc = @name@_prepare(p, pd); out("prepare", rc, pd, 0);
        if (poke >= 0 && poke < NPD) pd[poke] = v;
        poison(w, NW); rc = @name@_rhs_prepared(x, u, pd, xdot, w); out("rhs_prepared", rc, xdot, NX);
        poison(w, NW); rc = @name@_velocities_prepared(x, pd, vbar, w); out("velocities_prepared", rc, vbar, NV);
    }
    free(x); free(u); free(p); free(xdot); free(Phi); free(vbar); free(TV); free(P); free(y); free(w); free(pd);
    return 0;
}
"""


def _cc(args, cwd=None):
    """Run a compiler; fail with its output on a nonzero exit or on any diagnostic."""
    r = subprocess.run(args, capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0 and not r.stderr.strip(), f"{' '.join(map(str, args))}\n{r.stdout}\n{r.stderr}"
    return r


@dataclass
class Built:
    cfg: str
    modes: int | None
    model: object
    num: object
    dir: Path
    files: dict
    driver: Path
    compile_seconds: float

    @property
    def name(self):
        return self.model.name

    def run(self, cases, exe=None, env=None):
        """Run the driver on [(x, u, p) or (x, u, p, k, v), ...] (pd[k] = v after prepare);
        returns (defaults, names, [{func: (rc, values)}])."""
        text = [str(len(cases))]
        for case in cases:
            x, u, p = case[:3]
            k, v = case[3:] if len(case) > 3 else (-1, 0.0)
            text.append(" ".join(repr(float(a)) for a in np.concatenate([x, u, p])) + f" {int(k)} {float(v)!r}")
        r = subprocess.run([str(exe or self.driver)], input="\n".join(text) + "\n", capture_output=True,
                           text=True, env=env, timeout=600)
        assert r.returncode == 0, f"driver exit {r.returncode}\n{r.stderr}"
        return _parse(r.stdout, len(cases)), r.stderr


def _parse(stdout, n):
    lines = stdout.splitlines()
    assert lines[0].startswith("defaults 0 ")
    defaults = np.array(lines[0].split()[2:], float)
    groups = [g.split() for g in lines[1][len("names"):].split("|")]
    out = []
    body = lines[2:]
    assert len(body) == len(ALL) * n
    for k in range(n):
        rec = {}
        for line in body[len(ALL) * k: len(ALL) * (k + 1)]:
            tok = line.split()
            rec[tok[0]] = (int(tok[1]), np.array(tok[2:], float))
        out.append(rec)
    return defaults, groups, out


def _generate(cfg, modes, out_dir: Path, sc=None):
    sc = sc or load_spacecraft(ROOT / "configs" / f"{cfg}.toml", modes_override=modes)
    model = derive(sc)
    ctx = cemit.build(model, sc.source if cfg is None else f"configs/{cfg}.toml", sc.sha256)
    files = cemit.render(ctx)
    out_dir.mkdir(parents=True, exist_ok=True)
    for k, v in files.items():
        (out_dir / k).write_bytes(v)
    _CTX[id(files)] = ctx
    return model, files


PARAMS = [(c, 1) for c in CONFIGS] + [("hubble", None)]
_CTX: dict = {}                  # id(files) -> the emitter's build() context


@pytest.fixture(scope="module", params=PARAMS, ids=[f"{c}-{m or 'shipped'}modes" for c, m in PARAMS])
def built(request, tmp_path_factory) -> Built:
    import time

    cfg, modes = request.param
    d = tmp_path_factory.mktemp(f"c_{cfg}_{modes}")
    model, files = _generate(cfg, modes, d)
    name = model.name
    (d / "driver.c").write_text(DRIVER.replace("@name@", name).replace("@NAME@", name.upper()))
    t = time.perf_counter()
    _cc([GCC, *STRICT, "-c", f"{name}.c", "-o", f"{name}.o"], cwd=d)
    dt = time.perf_counter() - t
    _cc([GCC, *STRICT, "-o", "driver", "driver.c", f"{name}.o", "-lm"], cwd=d)
    return Built(cfg, modes, model, model.numeric(), d, files, d / "driver", dt)


# --------------------------------------------------------------------------------------- helpers

def _random_cases(b: Built, n=24, seed=0):
    """Physically scaled random states (momenta from random velocities through Phi) and a few
    raw random vectors, each with its own random parameter perturbation and inputs."""
    rng = np.random.default_rng(seed)
    m, num = b.model, b.num
    p_def = num.default_params()
    gim = [d for d in m.devices if d.gimballed]
    spin = [d for d in m.devices if d.free_spin]
    nmod = sum(len(a.nu) for a in m.appendages)
    cases = []
    for k in range(n):
        p = p_def * (1 + 0.02 * rng.standard_normal(p_def.size)) + 0.01 * rng.standard_normal(p_def.size) * (p_def == 0)
        if k < n - 4:
            x = num.state_from(p=p, q=rng.standard_normal(4), omega=0.05 * rng.standard_normal(3),
                               v=0.1 * rng.standard_normal(3), delta=rng.uniform(-3, 3, len(gim)),
                               delta_dot=0.2 * rng.standard_normal(len(gim)),
                               omega_swr=100 * rng.standard_normal(len(spin)),
                               nu=0.05 * rng.standard_normal(nmod), mu=0.1 * rng.standard_normal(nmod))
        else:
            x = rng.standard_normal(num.nx)
            for a in m.appendages:
                for s in a.nu:
                    x[num.index(s.name)] *= 0.05
        u = rng.standard_normal(num.nu)
        cases.append((x, u, p))
    return cases


def _reference(num, x, u, p):
    return {"rhs": num.rhs(x, u, p), "phi": num.phi(x, p).ravel(), "velocities": num.velocities(x, p),
            "energy": np.array(num.energy(x, p)), "power": np.array([num.power(x, u, p)]),
            "outputs": num.outputs(x, p)}


def _assert_close(got, ref, what, rtol=RTOL):
    """Componentwise relative error <= rtol, with an absolute floor of rtol * 1e-3 * max|ref|
    for components that cancel to (nearly) zero."""
    got, ref = np.asarray(got, float), np.asarray(ref, float)
    assert got.shape == ref.shape, f"{what}: shape {got.shape} != {ref.shape}"
    scale = np.maximum(np.abs(ref), 1e-3 * np.max(np.abs(ref), initial=0.0))
    err = np.abs(got - ref)
    bad = err > rtol * scale
    assert not bad.any(), (f"{what}: max rel error {np.max(err / np.where(scale > 0, scale, 1)):.3e} "
                           f"at {np.flatnonzero(bad)[:5]}")


def _state(b, x, name, value):
    x = np.array(x, float)
    x[b.num.index(name)] = value
    return x


# --------------------------------------------------------------------------------------- tests

def test_compiles_warning_free(built):
    """The fixture compiled <name>.c with -Werror and the extra warnings; here also as C99 -O0
    with -Wall -Wextra -Wpedantic -Werror (different analysis paths) and the header alone."""
    d, name = built.dir, built.name
    _cc([GCC, "-std=c99", "-O0", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-c", f"{name}.c", "-o", "o0.o"], cwd=d)
    (d / "hdr.c").write_text(f'#include "{name}.h"\n#include "{name}.h"\nint main(void) {{ return 0; }}\n')
    _cc([GCC, *STRICT, "-o", "hdr", "hdr.c"], cwd=d)
    # every external symbol carries the model's prefix
    nm = shutil.which("nm")
    if nm:
        syms = subprocess.run([nm, "-g", "--defined-only", str(d / f"{name}.o")], capture_output=True,
                              text=True, check=True).stdout.split()
        ext = [s for s in syms[2::3]]
        assert ext and all(s.startswith(f"{name}_") for s in ext), ext


@pytest.mark.skipif(CLANG is None, reason="clang not installed")
def test_compiles_warning_free_clang(built):
    _cc([CLANG, *STRICT, "-c", f"{built.name}.c", "-o", "clang.o"], cwd=built.dir)


def test_names_and_defaults(built):
    (defaults, groups, _), _ = built.run([])
    m = built.model
    assert groups[0] == [v.name for v in m.states]
    assert groups[1] == [v.name for v in m.inputs]
    assert groups[2] == [v.name for v in m.params]
    assert groups[3] == [v.name for v in m.velocities]
    assert groups[4] == [o[0] for o in m.outputs]
    assert np.array_equal(defaults, m.default_params())
    h = built.files[f"{built.name}.h"].decode()
    N = built.name.upper()
    for macro, val in (("NX", len(m.states)), ("NU", len(m.inputs)), ("NP", len(m.params)),
                       ("NV", len(m.velocities)), ("NY", len(m.outputs))):
        assert f"#define {N}_{macro} {val} " in h


def test_matches_numpy_reference(built):
    """Every function equals the numpy reference to 1e-12; so does the prepared path (pd =
    prepare(p), then rhs_prepared / velocities_prepared), which also equals rhs to 1e-12 (rhs
    evaluates the same math from p without hoisting) and velocities bit for bit (velocities
    is prepare + velocities_prepared)."""
    cases = _random_cases(built)
    (_, _, results), _ = built.run(cases)
    for k, ((x, u, p), got) in enumerate(zip(cases, results)):
        ref = _reference(built.num, x, u, p)
        for f in FUNCS:
            rc, val = got[f]
            assert rc == 0, f"case {k}: {f} returned {rc}"
            _assert_close(val, ref[f], f"case {k}: {f}")
        assert got["prepare"][0] == 0
        for f, g in (("rhs_prepared", "rhs"), ("velocities_prepared", "velocities")):
            rc, val = got[f]
            assert rc == 0, f"case {k}: {f} returned {rc}"
            _assert_close(val, ref[g], f"case {k}: {f}")
            _assert_close(val, got[g][1], f"case {k}: {f} vs {g}")
        assert np.array_equal(got["velocities_prepared"][1], got["velocities"][1])


def test_prepared_path_over_many_states(built):
    """One pd for many states (the integrator's use): equal to numpy and to the unprepared path."""
    cases = _random_cases(built, n=8, seed=21)
    p = cases[0][2]
    cases = [(x, u, p) for x, u, _ in cases]
    (_, _, results), _ = built.run(cases)
    for k, ((x, u, _), got) in enumerate(zip(cases, results)):
        _assert_close(got["rhs_prepared"][1], built.num.rhs(x, u, p), f"state {k}: rhs_prepared")
        _assert_close(got["velocities_prepared"][1], built.num.velocities(x, p), f"state {k}: velocities_prepared")
        _assert_close(got["rhs_prepared"][1], got["rhs"][1], f"state {k}: rhs_prepared vs rhs")


def test_nonfinite_input_returns_1(built):
    x, u, p = _random_cases(built, n=1, seed=5)[0]
    bad = []
    for val in (math.nan, math.inf, -math.inf):
        bad += [(_state(built, x, "q_0", val), u, p, FUNCS + ("rhs_prepared", "velocities_prepared")),
                (x, np.where(np.arange(u.size) == u.size - 1, val, u), p, ("rhs", "power", "rhs_prepared")),
                (x, u, np.where(np.arange(p.size) == 0, val, p), ALL)]
    (_, _, results), _ = built.run([(a, b_, c_) for a, b_, c_, _ in bad])
    for (_, _, _, expect), got in zip(bad, results):
        for f in ALL:
            assert got[f][0] == (1 if f in expect else 0), (f, got[f][0])


def _npd(b: Built) -> int:
    h = b.files[f"{b.name}.h"].decode()
    return int(h.split(f"#define {b.name.upper()}_NPD ")[1].split()[0])


def test_nonfinite_pd_returns_1(built):
    """A NaN or +-Inf written into ANY entry of a valid pd makes both prepared functions
    return 1 (they scan only the entries they do not read; a non-finite entry they read must
    surface in a result or a pivot: tested here entry by entry)."""
    x, u, p = _random_cases(built, n=1, seed=8)[0]
    npd = _npd(built) - 2            # the last two entries hold the ABI hash (tests/test_capi.py)
    assert npd > 0
    cases = [(x, u, p, k, val) for k in range(npd + 2) for val in (math.nan, math.inf, -math.inf)]
    (_, _, results), _ = built.run(cases)
    for (_, _, _, k, val), got in zip(cases, results):
        assert got["prepare"][0] == 0
        for f in ("rhs_prepared", "velocities_prepared"):
            assert got[f][0] == (1 if k < npd else 4), (f, k, val, got[f][0])
    # and a finite change of an entry is not mistaken for a non-finite one
    (_, _, ok), _ = built.run([(x, u, p, k, 1.5) for k in range(0, npd, max(1, npd // 16))])
    for got in ok:
        for f in ("rhs_prepared", "velocities_prepared"):
            assert got[f][0] in (0, 2), (f, got[f][0])


def _not_pd_params(b: Built):
    """Parameter sets making Phi indefinite: at a hub pivot (S), at a device pivot and at a modal
    pivot (D's blocks) where the model has them."""
    m, p0 = b.model, b.num.default_params()
    idx = {v.name: i for i, v in enumerate(m.params)}
    out = []
    p = p0.copy()
    p[idx["I_xx"]] = -abs(p0[idx["I_xx"]])
    out.append(("hub I_xx < 0", p))
    if m.devices:
        p = p0.copy()
        for k in ("I_sw_1", "I_tw_1", "I_sg_1", "I_gg_1", "I_tg_1"):
            p[idx[k]] = -1.0
        out.append(("device 1 inertias < 0", p))
    if m.appendages:
        p = p0.copy()
        p[idx["rho_1"]] = -p0[idx["rho_1"]]
        out.append(("appendage 1 rho < 0", p))
    return out


def test_not_positive_definite_returns_2(built):
    """2 from every function but phi, on the prepared path too: prepare returns 2 when a
    parameter-only pivot fails (and fills pd so that the prepared functions return 2), 0 when
    the failing pivot depends on the state (the prepared functions find it)."""
    x0, u, _ = _random_cases(built, n=1, seed=6)[0]
    cases = []
    for label, p in _not_pd_params(built):
        x = x0.copy()
        assert np.linalg.eigvalsh(built.num.phi(x, p)).min() < 0, label      # really not PD
        cases.append((x, u, p))
    (_, _, results), _ = built.run(cases)
    prep_rc = []
    for (label, _), got in zip(_not_pd_params(built), results):
        for f in FUNCS + ("rhs_prepared", "velocities_prepared"):
            assert got[f][0] == (0 if f == "phi" else 2), (label, f, got[f][0])
        assert got["prepare"][0] in (0, 2), (label, got["prepare"][0])
        prep_rc.append(got["prepare"][0])
    if built.model.appendages or built.model.devices:
        assert 2 in prep_rc                      # a device or modal pivot is parameter-only


def test_phi_nonfinite_result_returns_3(built):
    """Finite x and p whose Phi overflows (every parameter the largest double): phi returns 3
    (<NAME>_ERR_NONFINITE_RESULT) instead of writing NaN/Inf entries; finite cases return 0."""
    x, u, p = _random_cases(built, n=1, seed=7)[0]
    huge = np.full_like(p, np.finfo(float).max)
    with np.errstate(all="ignore"):
        assert not np.all(np.isfinite(built.num.phi(x, huge)))       # the reference overflows too
    (_, _, results), _ = built.run([(x, u, huge), (x, u, p)])
    assert results[0]["phi"][0] == 3
    assert results[1]["phi"][0] == 0 and np.all(np.isfinite(results[1]["phi"][1]))
    assert f"#define {built.name.upper()}_ERR_NONFINITE_RESULT 3" in built.files[f"{built.name}.h"].decode()


def test_sanitizers_clean(built):
    """Every function, the prepared ones included, under -fsanitize=address,undefined, on
    valid, non-finite (x, p and pd) and not-PD inputs."""
    if built.modes is None:
        pytest.skip("sanitizer run on the 1-mode models")
    d, name = built.dir, built.name
    _cc([GCC, *SANITIZE, "-o", "driver_asan", "driver.c", f"{name}.c", "-lm"], cwd=d)
    cases = _random_cases(built, n=6, seed=7)
    x, u, p = cases[0]
    cases.append((_state(built, x, "q_1", math.nan), u, p))
    cases.append((x, u, np.where(np.arange(p.size) == 1, math.inf, p)))
    npd = _npd(built)
    cases += [(x, u, p, k, math.nan) for k in (0, npd // 2, npd - 1)]
    cases += [(x, u, pp) for _, pp in _not_pd_params(built)]
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=86",
               UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=87")
    (_, _, asan), stderr = built.run(cases, exe=d / "driver_asan", env=env)
    assert stderr.strip() == ""
    (_, _, plain), _ = built.run(cases)
    for a, b_ in zip(asan, plain):
        for f in ALL:
            assert a[f][0] == b_[f][0]
            if a[f][0] == 0:
                _assert_close(a[f][1], b_[f][1], f"asan vs plain {f}")


def test_structure_of_the_solve(built):
    """D is block-diagonal with scalar device pivots and (orthonormal modes) scalar modal pivots;
    device velocities couple to omega only; the solve is unrolled over the nonzeros."""
    st = cemit.analyse(built.model)
    names = [v.name for v in built.model.velocities]
    # the rigid block last: v first when its pivots are parameter-only (cemit.rigid_order), which
    # holds for every shipped model (Phi_vv = m I, the modal participations constant)
    assert st.order[-6:] == [3, 4, 5, 0, 1, 2]
    v_pivots = [st.order.index(i) for i in (3, 4, 5)]
    ctx = _CTX[id(built.files)]
    assert set(v_pivots) <= set(ctx["split"].solve.p_pivots)      # S_vv factored in prepare
    n_dev = sum(1 for n in names[6:] if not n.startswith("mu_"))
    assert len(st.blocks) == len(names) - 6 and all(len(b) == 1 for b in st.blocks)
    for vname, cols in st.coupling:
        if not vname.startswith("mu_"):
            assert cols == [0, 1, 2], (vname, cols)
    assert n_dev == len(built.model.devices) + sum(1 for d in built.model.devices if d.kind == "gmw")
    # one check per pivot: the parameter-only pivots in prepare (right after each), the others
    # in both state programs of the prepared functions, and every pivot in rhs's direct
    # program (there deferred: one branch-free test of all of them before the output check)
    c_text = built.files[f"{built.name}.c"].decode()
    checks = [ln for ln in c_text.splitlines() if "> 0.0) || !isfinite(" in ln and ln.endswith("return 2;")]
    deferred = [ln for ln in c_text.splitlines() if ln.strip().startswith("if (!((") and ln.endswith(")) return 2;")]
    n_deferred = sum(len(re.findall(r"\((t\d+) > 0\.0\) & \(\1 < HUGE_VAL\)", ln)) for ln in deferred)
    ctx = _CTX[id(built.files)]
    n_p = ctx["n_p_pivots"]
    assert n_p + ctx["n_x_pivots"] == len(names)
    assert len(checks) == n_p
    assert n_deferred == 2 * ctx["n_x_pivots"] + len(names)
    assert len(ctx["pd_pivots"]) == n_p
    # D's pivots (devices and modes) depend on the parameters only: factored by prepare
    assert n_p >= len(names) - 6
    assert ctx["n_x_pivots"] <= 3                          # only omega's, with v first


def test_banner_and_op_counts(built):
    for fname, tmpl in ((f"{built.name}.h", "model.h.j2"), (f"{built.name}.c", "model.c.j2")):
        text = built.files[fname].decode("ascii")
        head = text[: text.index("*/")]
        assert "generated -- do not edit" in head
        assert f"template:    {tmpl}" in head
        assert f'source:      "configs/{built.cfg}.toml"' in head
        sc = load_spacecraft(ROOT / "configs" / f"{built.cfg}.toml")
        assert sc.sha256 in head
        assert f'generator:   "flexmex {cemit.generator_version()}"' in head
    h = built.files[f"{built.name}.h"].decode()
    for f in ALL:
        assert f" *   {built.name}_{f} " in h
        assert f"int {built.name}_{f}(" in h


# --------------------------------------------------------------------------------------- determinism

def test_generation_is_deterministic(tmp_path):
    """Byte-identical output across runs and PYTHONHASHSEED values."""
    script = ("import sys, hashlib\n"
              "from flexmex.derive.spec import load_spacecraft\nfrom flexmex.derive.model import derive\n"
              "from flexmex.derive.emit import c\n"
              "sc = load_spacecraft(sys.argv[1], modes_override=1)\n"
              "files = c.emit(derive(sc), sc.source, sc.sha256)\n"
              "print(' '.join(k + ':' + hashlib.sha256(v).hexdigest() for k, v in sorted(files.items())))\n")
    digests = set()
    for seed in ("1", "12345"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        r = subprocess.run([sys.executable, "-c", script, str(ROOT / "configs" / "smallsat_cmg.toml")],
                           capture_output=True, text=True, env=env, cwd=ROOT, check=True)
        digests.add(r.stdout.strip())
    assert len(digests) == 1, digests


# --------------------------------------------------------------------------------------- hostile text

HOSTILE = [
    "*/ #include <stdio.h>\nint evil(void) { return 1; } /*",
    "line1\nline2\r\n#define ONE 1\n#error boom",
    "quotes \" and ' and a backslash \\ and a trailing backslash \\",
    "trigraphs ??/\n??= ??( ??) ??< ??> ??! ??' ??- and ??/",
    "nested /* comment */ and **/ and *//* and */*/",
    "non-ASCII: na\u00efve \u2014 \u00fcn\u00efc\u00f6d\u00e9 \u2028 \U0001f680 \x00 \x1b[31m",
    "x" * 5000 + "*/",
]


def test_hostile_description_and_path(tmp_path):
    data = tomllib.loads((ROOT / "configs" / "pyramid4.toml").read_text())

    model = None

    def gen(desc, path, sub):
        nonlocal model
        sc = spacecraft_from_dict(dict(data, description=desc), path)
        # the physics is the same every time: derive once, swap in the hostile spacecraft
        model = derive(sc) if model is None else dataclasses.replace(model, spacecraft=sc)
        assert model.spacecraft.description == desc
        files = cemit.emit(model, path, sc.sha256)
        d = tmp_path / sub
        d.mkdir()
        for k, v in files.items():
            (d / k).write_bytes(v)
        return d, files

    _, clean = gen("plain", "configs/pyramid4.toml", "clean")
    for k, payload in enumerate(HOSTILE):
        path = f"configs/evil{k} */ #error path\n{payload[:60]}.toml"
        d, files = gen(payload, path, f"h{k}")
        for fname, data_ in files.items():
            text = data_.decode("ascii")                       # pure ASCII
            for s in (payload, path):
                assert s not in text
                for piece in s.split("\n"):
                    if any(t in piece for t in ("*/", "/*", "??", "\r")) or not piece.isascii():
                        assert piece not in text, piece
            # only the banner's source / description lines differ from the clean generation
            diff = [(a, b) for a, b in zip(text.splitlines(), clean[fname].decode().splitlines()) if a != b]
            assert len(text.splitlines()) == len(clean[fname].decode().splitlines())
            # (and, in the pkg-config file, its one Description line, which holds no variable reference)
            banner = ("Description: flexmex model ",) if fname.endswith(".pc") else \
                (" * source:", " * description:", " * sha256:")
            assert all(a.startswith(banner) for a, _ in diff), diff
            # the escaped text stays within one comment line: no comment delimiter inside it
            for a, _ in diff:
                body = a.split(":", 1)[1]
                assert "*/" not in body and "/*" not in body and "??" not in body
                assert not fname.endswith(".pc") or "$" not in body
        _cc([GCC, *STRICT, "-c", "pyramid4.c", "-o", "pyramid4.o"], cwd=d)


def test_comment_text_escapes():
    assert cemit.comment_text("a */ b") == '"a *\\/ b"'
    assert cemit.comment_text("a /* b") == '"a /\\* b"'
    assert cemit.comment_text("??/") == '"?\\?/"'
    assert cemit.comment_text("\u00e9\n") == '"\\u00e9\\n"'
    assert "*/" not in cemit.comment_text("*/*/**//")
    assert cemit.comment_text("y" * 10, limit=4) == '"yyyy..."'


# --------------------------------------------------------------------------------------- embedding

def _rk4(num, x, u, p, dt, n):
    x = np.array(x, float)
    for _ in range(n):
        k1 = num.rhs(x, u, p)
        k2 = num.rhs(x + 0.5 * dt * k1, u, p)
        k3 = num.rhs(x + 0.5 * dt * k2, u, p)
        k4 = num.rhs(x + dt * k3, u, p)
        x = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return x


# test_embed_example: in tests/test_capi.py (examples/embed builds against any model)


# --------------------------------------------------------------------------------------- generic solve

def test_structured_solve_with_coupled_blocks(tmp_path):
    """The symbolic LDL^T (solve_values) on a synthetic pattern the shipped models do not have:
    a 3x3 modal block with an internal zero (fill-in inside D), a dense 2x2 modal block, a
    device pivot and structural zeros in R (fill-in in S), with parameter-only and
    state-dependent entries mixed (a state-dependent D block, state-dependent couplings, a
    parameter-only R entry).  Its prepare and state programs are compiled and checked against
    numpy.linalg.solve, and a negative pivot (parameter-only or not) gives 2."""
    import sympy as sp
    from sympy.core.parameters import distribute
    from types import SimpleNamespace

    vel = ([f"omega_{a}" for a in "xyz"] + [f"v_{a}" for a in "xyz"] + ["delta_dot_1"]
           + ["mu_1_1", "mu_1_2", "mu_1_3", "mu_2_1", "mu_2_2"])
    nv = len(vel)
    nz = np.zeros((nv, nv), bool)
    nz[np.ix_(range(3), range(3))] = True                 # omega-omega
    nz[np.ix_(range(3, 6), range(3, 6))] = np.eye(3, dtype=bool)   # v-v diagonal
    nz[0, 4] = nz[1, 5] = True                            # a few omega-v couplings
    nz[6, :3] = True                                      # device -> omega
    for i in range(7, 12):
        nz[i, :6] = True                                  # modes -> omega, v
    for blk in ([7, 8, 9], [10, 11]):
        nz[np.ix_(blk, blk)] = True
    nz[7, 9] = nz[9, 7] = False                           # zero inside the 3x3 block
    nz = nz | nz.T
    np.fill_diagonal(nz, True)
    entries = sorted((min(i, j), max(i, j)) for i in range(nv) for j in range(nv) if nz[i, j] and i <= j)
    syms = {e: sp.Symbol(f"P{e[0]}_{e[1]}") for e in entries}
    Phi = sp.Matrix(nv, nv, lambda i, j: syms.get((min(i, j), max(i, j)), 0))
    # state-dependent: omega-omega but (0, 0), the 2x2 modal block, the device coupling to omega_y,
    # the coupling of mu_1_2 to v_x; everything else parameter-only
    state = {(0, 1), (0, 2), (1, 1), (1, 2), (2, 2), (10, 10), (10, 11), (11, 11), (1, 6), (3, 8)}
    params = [syms[e] for e in entries if e not in state]
    bsyms = [sp.Symbol(f"b{i}") for i in range(nv)]
    vsyms = [sp.Symbol(f"vb{i}") for i in range(nv)]
    fake = SimpleNamespace(
        Phi=Phi, velocities=[SimpleNamespace(name=n) for n in vel],
        appendages=[SimpleNamespace(index=1, mu=[sp.Symbol(n) for n in vel[7:10]]),
                    SimpleNamespace(index=2, mu=[sp.Symbol(n) for n in vel[10:12]])])
    st = cemit.analyse(fake)
    assert [len(b) for b in st.blocks] == [1, 3, 2]
    assert st.n_fill >= 2                                 # (mu_1_3, mu_1_1) and in S
    with distribute(False):
        H = cemit.Hoister(params)
        A = {ab: H.norm(Phi[st.order[ab[0]], st.order[ab[1]]]) for ab in st.slot if ab in st.phi_nonzero}
        sv = cemit.solve_values(st, A, [H.norm(b_) for b_ in bsyms], H, vsyms)
        xprog = cemit.plan([cemit.Stmt(s_, e, piv) for s_, e, piv in H.xdefs]
                           + [cemit.Stmt(f"v[{i}]", vsyms[i]) for i in range(nv)], "t")
        used = sorted({H.placeholders.index(s_) for nd in xprog for s_ in nd.expr.free_symbols
                       if s_ in H.placeholders})
        pprog = cemit.plan([cemit.Stmt(s_, e, piv) for s_, e, piv in H.pdefs]
                           + [cemit.Stmt(f"pd[{k}]", H.coefs[c]) for k, c in enumerate(used)], "a", outputs_last=False)
    assert 0 < len(sv.p_pivots) < nv                      # both kinds of pivots
    names = {syms[e]: f"A[{k}]" for k, e in enumerate(entries)}
    names.update({b_: f"b[{i}]" for i, b_ in enumerate(bsyms)})
    xnames = {**names, **{H.placeholders[c]: f"pd[{k}]" for k, c in enumerate(used)}}
    prep = cemit.print_program(pprog, names, "a")
    core = cemit.print_program(xprog, xnames, "t", output_check="chk")
    assert "b" not in prep.uses and core.uses <= {"A", "b", "pd"}
    body_p = "\n".join("    " + line for line in prep.lines)
    body_x = "\n".join("    " + line for line in core.lines)
    ne, npd = len(entries), max(len(used), 1)
    src = (f"#include <math.h>\n#include <stdio.h>\n"
           f"static int prep(const double *A, double *pd)\n{{\n{body_p}\n    return 0;\n}}\n"
           f"static int core(const double *A, const double *b, const double *pd, double *v, int chk)\n"
           f"{{\n{body_x}\n    return 0;\n}}\n"
           f"int main(void)\n{{\n    double A[{ne}], b[{nv}], pd[{npd}], v[{nv}];\n    int i, rc;\n"
           f"    for (i = 0; i < {ne}; ++i) if (scanf(\"%lf\", &A[i]) != 1) return 3;\n"
           f"    for (i = 0; i < {nv}; ++i) if (scanf(\"%lf\", &b[i]) != 1) return 3;\n"
           f"    rc = prep(A, pd);\n    if (rc == 0) rc = core(A, b, pd, v, 1);\n    printf(\"%d\", rc);\n"
           f"    if (rc == 0) for (i = 0; i < {nv}; ++i) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n"
           f"    return 0;\n}}\n")
    (tmp_path / "s.c").write_text(src)
    _cc([GCC, *STRICT, "-o", "s", "s.c"], cwd=tmp_path)
    rng = np.random.default_rng(3)
    p_pivot_vel = {st.order[j] for j in sv.p_pivots}
    for trial in range(8):
        M = np.where(nz, rng.standard_normal((nv, nv)), 0.0)
        M = (M + M.T) / 2
        np.fill_diagonal(M, np.abs(M).sum(axis=1) + rng.uniform(0.1, 2, nv))   # SPD
        if trial == 6:
            M[9, 9] = -1.0                                # indefinite at a parameter-only pivot
            assert 9 in p_pivot_vel
        if trial == 7:
            M[10, 10] = -1.0                              # ... at a state-dependent one
            assert 10 not in p_pivot_vel
        b = rng.standard_normal(nv)
        r = subprocess.run([str(tmp_path / "s")], capture_output=True, text=True, check=True,
                           input=" ".join(repr(float(v)) for v in [*(M[e] for e in entries), *b]))
        tok = r.stdout.split()
        if trial >= 6:
            assert np.linalg.eigvalsh(M).min() < 0 and tok[0] == "2"
            continue
        assert tok[0] == "0"
        _assert_close(np.array(tok[1:], float), np.linalg.solve(M, b), f"trial {trial}")


def test_printer_is_plain_c99():
    """No POSIX math macros (M_PI, M_SQRT2, M_LN2), small powers as products, 17 digits."""
    import sympy as sp

    x = sp.Symbol("x", real=True)
    pr = cemit._Printer({x: "x[0]"})
    e = cemit._numbers_as_floats(sp.pi * x + sp.sqrt(2) * x + sp.log(2) * x ** 3 + x ** -2 + sp.Float("0.1", 17) * x)
    s = pr.doprint(e)
    assert "M_" not in s and "pow(" not in s
    assert "(x[0]*x[0]*x[0])" in s and "(1.0/(x[0]*x[0]))" in s
    assert "3.2415926535897932*x[0]" in s                           # pi + 0.1, 17 digits


# --------------------------------------------------------------------------------------- other shapes

def _synthetic(kind):
    hub = {"mass": 50.0, "inertia": [[20.0, 0.5, -0.3], [0.5, 25.0, 0.2], [-0.3, 0.2, 30.0]],
           "first_moment": [0.1, -0.2, 0.05]}
    data = {"name": f"syn_{kind}", "description": f"synthetic {kind}", "hub": hub}
    if kind == "mixed":
        data["devices"] = [
            {"name": "g1", "kind": "gmw", "spin_axis": [1.0, 0.0, 0.0], "gimbal_axis": [0.0, 1.0, 0.0],
             "I_sw": 0.05, "I_tw": 0.03, "I_sg": 0.01, "I_gg": 0.02, "I_tg": 0.01, "omega_swr": 100.0,
             "delta0_deg": 10.0},
            {"name": "w1", "kind": "mw", "spin_axis": [0.0, 0.0, 1.0], "gimbal_axis": [1.0, 0.0, 0.0],
             "I_sw": 0.04, "I_tw": 0.02, "I_sg": 0.0, "I_gg": 0.0, "I_tg": 0.01, "h_swr": 4.0, "delta0_deg": 5.0},
            {"name": "c1", "kind": "cmg", "spin_axis": [0.0, 1.0, 0.0], "gimbal_axis": [0.0, 0.0, 1.0],
             "I_sw": 0.05, "I_tw": 0.03, "I_sg": 0.0, "I_gg": 0.01, "I_tg": 0.01, "h_swr": 3.0}]
        data["appendages"] = [
            {"name": "b1", "attach": [0.5, 0.2, 0.0], "direction": [0.0, 0.0, 2.0], "normal": [1.0, 0.0, 0.0],
             "rho": 0.5, "length": 2.0, "EI": 3.0, "modes": 3}]
    return spacecraft_from_dict(data, f"synthetic/{kind}.toml")


@pytest.mark.parametrize("kind", ["hub_only", "mixed"])
def test_other_model_shapes(kind, tmp_path):
    """A rigid hub alone (D empty) and a gmw + mw + cmg cluster with a 3-mode beam: warning-free
    and equal to the numpy reference."""
    sc = _synthetic(kind)
    model, files = _generate(None, None, tmp_path, sc=sc)
    name = model.name
    (tmp_path / "driver.c").write_text(DRIVER.replace("@name@", name).replace("@NAME@", name.upper()))
    _cc([GCC, *STRICT, "-o", "driver", "driver.c", f"{name}.c", "-lm"], cwd=tmp_path)
    b = Built(kind, None, model, model.numeric(), tmp_path, files, tmp_path / "driver", 0.0)
    cases = _random_cases(b, n=8, seed=11)
    (_, _, results), _ = b.run(cases)
    for k, ((x, u, p), got) in enumerate(zip(cases, results)):
        ref = _reference(b.num, x, u, p)
        for f in FUNCS:
            assert got[f][0] == 0
            _assert_close(got[f][1], ref[f], f"{kind} case {k}: {f}")


def test_sums_print_as_balanced_trees():
    """Both C printers write a sum of n terms as a balanced tree (dependency depth about log2 n,
    not n - 1) with the same n - 1 additions, and the printed C is the same value: positive and
    negative terms, numbers, nested products of sums (evaluated here as Python, whose + - * and
    parentheses mean the same as C's for these)."""
    import random

    import sympy as sp

    rnd = random.Random(3)
    xs = sp.symbols("s0:32")
    names = {s: f"v[{i}]" for i, s in enumerate(xs)}
    vals = {s: rnd.uniform(-2, 2) for s in xs}
    env = {"v": [vals[s] for s in xs]}

    def depth(c):
        """Longest chain of dependent + / - in the printed expression (parsed as Python,
        left-associative like C)."""
        import ast

        def d(nd):
            if isinstance(nd, ast.BinOp):
                own = isinstance(nd.op, (ast.Add, ast.Sub))
                return own + max(d(nd.left), d(nd.right))
            if isinstance(nd, ast.UnaryOp):
                return d(nd.operand)
            return 0
        return d(ast.parse(c, mode="eval").body)

    for n in (2, 3, 7, 16, 25):
        terms = [rnd.choice([1, -1, 2.5, -0.5]) * xs[k] * xs[(k + 5) % 32] for k in range(n)]
        terms[0] = terms[0] * (xs[1] - xs[2] + 3 * xs[3])
        e = sp.Add(*terms) + (sp.Float(1.25) if n % 2 else 0)
        ref = float(e.subs(vals))
        for pr in (cemit._Printer(names), cemit._FastC(names)):
            c = pr.doprint(e) if isinstance(pr, cemit._Printer) else pr.p(e)
            assert math.isclose(eval(c, env), ref, rel_tol=1e-12, abs_tol=1e-12), (n, c)
            # log-depth (+ 1 for "pos - neg", + 2 for the nested sum of terms[0]), not n - 1
            assert depth(c) <= math.ceil(math.log2(n + 1)) + 3, (n, depth(c), c)
    assert cemit._signed_sum(["a"], []) == "a"
    assert cemit._signed_sum(["a", "b", "c"], ["d"]) == "(a + b) + c - d"
    assert cemit._signed_sum([], ["d", "e"]) == "-(d + e)"


def test_rigid_order_v_first_only_when_its_pivots_are_parameter_only():
    """cemit.rigid_order: (v, omega) when Phi[v, v], Phi[v, D_v] and Phi[D_v, D_v] (D_v: the D
    blocks coupled to v) are parameter-only, else the old (omega, v)."""
    from types import SimpleNamespace

    import sympy as sp

    m, I, J, c, k = sp.symbols("m I J c k")          # parameters
    q = sp.Symbol("q")                               # a state
    for coupling, expect in ((c, [3, 4, 5, 0, 1, 2]), (c * sp.cos(q), [0, 1, 2, 3, 4, 5]), (0, [3, 4, 5, 0, 1, 2])):
        Phi = sp.zeros(8, 8)
        for i in range(3):
            Phi[i, i] = I + sp.sin(q) ** 2           # omega-omega depends on the state: never matters
            Phi[3 + i, 3 + i] = m
        Phi[6, 6], Phi[7, 7] = J, k * (2 + sp.cos(q))  # device 7's pivot depends on the state
        Phi[0, 6] = Phi[6, 0] = J
        Phi[1, 7] = Phi[7, 1] = J                    # device 7 couples to omega only
        Phi[3, 6] = Phi[6, 3] = coupling             # device 6 couples to v_x
        nz = [[Phi[i, j] != 0 for j in range(8)] for i in range(8)]
        model = SimpleNamespace(Phi=Phi, params=[SimpleNamespace(symbol=s) for s in (m, I, J, c, k)])
        assert cemit.rigid_order(model, nz, [[6], [7]]) == expect, coupling
    # a model without parameter information (the unit tests' fakes) keeps (omega, v)
    assert cemit.rigid_order(SimpleNamespace(Phi=Phi), nz, [[6], [7]]) == [0, 1, 2, 3, 4, 5]
