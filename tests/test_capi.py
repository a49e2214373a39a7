"""The C API completion of every generated model (issue 9 sec. 1): momenta, p0 and the initial
state from velocities; the exact Jacobians (rhs and outputs) against CasADi's AD Jacobian of
the model's .casadi functions; the ABI hash in pd; the index macros against the manifest; a
program written from the header alone, built through the generated CMakeLists.txt and the
pkg-config file; examples/embed for two models.

The committed generated/ files are compiled (tests/test_generated.py checks they are what the
emitter writes).  <name>_jac.c is compiled at -O0 here (gcc's register allocator needs
~30 s CPU for it at -O1/-O2 on smallsat_cmg, see benchmarks/bench_jac.py): the results are
checked to 1e-12, which no optimization level changes by more than rounding.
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

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
GCC = shutil.which("gcc")
WARN = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]
SANITIZE = ["-g", "-fno-omit-frame-pointer", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not found")

# reads records "x u p vbar poke" and prints, per record, one line per function:
# "<tag> <rc> [values]" (values only on rc 0).  Buffers have their exact sizes and work is
# poisoned with NaN before every call.
DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "@name@.h"
#define N(d) @NAME@_##d
static void out(const char *tag, int rc, const double *a, int n)
{
    int i;
    printf("%s %d", tag, rc);
    if (rc == 0)
        for (i = 0; i < n; ++i) printf(" %.17g", a[i]);
    printf("\n");
}
static double *vec(int n) { return malloc(sizeof(double) * (size_t)(n > 0 ? n : 1)); }
static void poison(double *w, int n) { int i; for (i = 0; i < n; ++i) w[i] = NAN; }
static int rd(double *a, int n) { int i; for (i = 0; i < n; ++i) if (scanf("%lf", &a[i]) != 1) return 0; return 1; }
int main(void)
{
    int n, k, rc, poke;
    double *x = vec(N(NX)), *u = vec(N(NU)), *p = vec(N(NP)), *vb = vec(N(NV)), *o = vec(N(NX));
    double *xs = vec(N(NX)), *w = vec(N(NWORK_JAC)), *pd = vec(N(NPD)), *v2 = vec(N(NV));
    double *jx = vec(N(JX_NNZ)), *ju = vec(N(JU_NNZ)), *jy = vec(N(JY_NNZ)), *jx2 = vec(N(JX_NNZ)), *ju2 = vec(N(JU_NNZ));
    double val;
    if (scanf("%d", &n) != 1) return 3;
    for (k = 0; k < n; ++k) {
        if (!rd(x, N(NX)) || !rd(u, N(NU)) || !rd(p, N(NP)) || !rd(vb, N(NV)) || scanf("%d %lf", &poke, &val) != 2) return 3;
        poison(w, N(NWORK_JAC)); rc = @name@_momenta(x, vb, p, o, w); out("momenta", rc, o, N(NV));
        poison(w, N(NWORK_JAC)); rc = @name@_p0(x, p, o, w); out("p0", rc, o, N(NV));
        poison(w, N(NWORK_JAC)); rc = @name@_initial_state(x, vb, p, xs, w); out("initial_state", rc, xs, N(NX));
        if (rc == 0) { poison(w, N(NWORK_JAC)); rc = @name@_velocities(xs, p, v2, w); }
        out("roundtrip", rc, v2, N(NV));
        poison(w, N(NWORK_JAC)); rc = @name@_rhs_jac(x, u, p, jx, ju, w); out("jx", rc, jx, N(JX_NNZ)); out("ju", rc, ju, N(JU_NNZ));
        poison(w, N(NWORK_JAC)); rc = @name@_outputs_jac(x, p, jy, w); out("jy", rc, jy, N(JY_NNZ));
        poison(pd, N(NPD)); rc = @name@_prepare(p, pd); out("prepare", rc, pd, 0);
        if (poke >= 0 && poke < N(NPD)) pd[poke] = val;
        poison(w, N(NWORK_JAC)); rc = @name@_rhs_jac_prepared(x, u, pd, jx2, ju2, w); out("jxp", rc, jx2, N(JX_NNZ)); out("jup", rc, ju2, N(JU_NNZ));
        poison(w, N(NWORK_JAC)); rc = @name@_rhs_prepared(x, u, pd, o, w); out("rhsp", rc, o, N(NX));
        poison(w, N(NWORK_JAC)); rc = @name@_velocities_prepared(x, pd, v2, w); out("velp", rc, v2, N(NV));
    }
    free(x); free(u); free(p); free(vb); free(o); free(xs); free(w); free(pd); free(v2);
    free(jx); free(ju); free(jy); free(jx2); free(ju2);
    return 0;
}
"""
TAGS = ("momenta", "p0", "initial_state", "roundtrip", "jx", "ju", "jy", "prepare", "jxp", "jup", "rhsp", "velp")


def _cc(args, cwd):
    r = subprocess.run(args, capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0 and not r.stderr.strip(), f"{' '.join(map(str, args))}\n{r.stdout}\n{r.stderr}"


class Model:
    def __init__(self, name, tmp: Path, sanitize=False):
        from flexmex.derive.emit import casadi as ce

        self.name, self.dir = name, GEN / name
        self.man = json.loads((self.dir / "manifest.json").read_text())
        self.header = (self.dir / f"{name}.h").read_text()
        self.fns = ce.load(self.dir / f"{name}.casadi")
        d = self.d = tmp
        (d / "driver.c").write_text(DRIVER.replace("@name@", name).replace("@NAME@", name.upper()))
        inc = f"-I{self.dir}"
        extra = SANITIZE if sanitize else []
        _cc([GCC, *WARN, *extra, "-O1" if sanitize else "-O2", inc, "-c", str(self.dir / f"{name}.c"), "-o", "m.o"], d)
        _cc([GCC, *WARN, *extra, "-O0", inc, "-c", str(self.dir / f"{name}_jac.c"), "-o", "j.o"], d)
        _cc([GCC, *WARN, *extra, "-O0", inc, "-o", "driver", "driver.c", "m.o", "j.o", "-lm"], d)
        self.nx, self.nu, self.np, self.nv, self.ny = (self.man["dimensions"][k] for k in ("nx", "nu", "np", "nv", "ny"))
        self.npd = self.macro("NPD")

    def macro(self, what):
        return int(re.search(rf"#define {self.name.upper()}_{what} (\d+)", self.header).group(1))

    def pattern(self, which, ncols):
        vals = []
        for arr in ("COLPTR", "ROWIND"):
            m = re.search(rf"const int {self.name}_{which.lower()}_{arr.lower()}\[[^\]]*\] = \{{([^}}]*)\}}",
                          (self.dir / f"{self.name}_jac.c").read_text())
            vals.append([int(t) for t in m.group(1).replace("\n", " ").split(",")])
        colptr, rowind = vals
        assert len(colptr) == ncols + 1
        return colptr, rowind[: colptr[-1]]

    def run(self, cases, env=None):
        text = [str(len(cases))]
        for c in cases:
            x, u, p, vb = c[:4]
            k, v = c[4:] if len(c) > 4 else (-1, 0.0)
            text.append(" ".join(repr(float(a)) for a in np.concatenate([x, u, p, vb])) + f" {int(k)} {float(v)!r}")
        r = subprocess.run([str(self.d / "driver")], input="\n".join(text) + "\n", capture_output=True, text=True,
                           timeout=600, env=env)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        assert len(lines) == len(TAGS) * len(cases)
        out = []
        for k in range(len(cases)):
            rec = {}
            for line in lines[len(TAGS) * k: len(TAGS) * (k + 1)]:
                t = line.split()
                rec[t[0]] = (int(t[1]), np.array(t[2:], float))
            out.append(rec)
        return out, r.stderr

    def cases(self, n, seed):
        """Random configurations, momenta, inputs, perturbed parameters and velocities."""
        rng = np.random.default_rng(seed)
        p0 = np.array([q["default"] for q in self.man["parameters"]])
        names = [s["name"] for s in self.man["states"]]
        out = []
        for _ in range(n):
            p = p0 * (1 + 0.02 * rng.standard_normal(p0.size))
            x = rng.standard_normal(self.nx)
            for i, s in enumerate(names):
                if s.startswith("nu_"):
                    x[i] *= 0.05
                if s.startswith("delta_"):
                    x[i] = rng.uniform(-3, 3)
            vb = 0.1 * rng.standard_normal(self.nv)
            out.append((x, rng.standard_normal(self.nu), p, vb))
        return out

    def dense(self, vals, pattern, nrows, ncols):
        colptr, rowind = pattern
        J = np.zeros((nrows, ncols))
        for j in range(ncols):
            for k in range(colptr[j], colptr[j + 1]):
                J[rowind[k], j] = vals[k]
        return J


def _close(got, ref, what, rtol=1e-12):
    got, ref = np.asarray(got, float), np.asarray(ref, float)
    assert got.shape == ref.shape, (what, got.shape, ref.shape)
    scale = np.maximum(np.abs(ref), 1e-3 * np.max(np.abs(ref), initial=0.0))
    err = np.abs(got - ref)
    bad = err > rtol * scale
    assert not bad.any(), f"{what}: max rel error {np.max(err / np.where(scale > 0, scale, 1)):.3e} at {np.argwhere(bad)[:5].tolist()}"


_MODELS: dict = {}


@pytest.fixture(scope="module", params=["smallsat_mw", "smallsat_cmg"])
def model(request, tmp_path_factory):
    return Model(request.param, tmp_path_factory.mktemp(f"capi_{request.param}"))


@pytest.fixture(scope="module")
def hubble(tmp_path_factory):
    return Model("hubble", tmp_path_factory.mktemp("capi_hubble"))


def _casadi_jacobians(m: Model):
    import casadi as ca

    x, u, p = ca.SX.sym("x", m.nx), ca.SX.sym("u", m.nu), ca.SX.sym("p", m.np)
    f, y = m.fns["rhs"](x, u, p), m.fns["outputs"](x, p)
    return ca.Function("J", [x, u, p], [ca.jacobian(f, x), ca.jacobian(f, u), ca.jacobian(y, x)])


def _check_momenta(m: Model, cases, res):
    mom = {r["name"]: r for r in m.man["momenta"]}
    states = [r["state_index"] for r in m.man["momenta"]]
    assert list(mom) == [m.man["states"][i]["name"] for i in states]
    for (x, u, p, vb), got in zip(cases, res):
        Phi = np.array(m.fns["phi"](x, p)).reshape(m.nv, m.nv)
        p0 = np.array(m.fns["p0"](x, p)).ravel()
        assert got["momenta"][0] == 0 and got["p0"][0] == 0 and got["initial_state"][0] == 0
        _close(got["p0"][1], p0, "p0", rtol=1e-12) if np.any(p0) else np.testing.assert_array_equal(got["p0"][1], 0.0)
        pbar = Phi @ vb + p0
        _close(got["momenta"][1], pbar, "momenta")
        xs = got["initial_state"][1]
        config = [i for i in range(m.nx) if i not in states]
        np.testing.assert_array_equal(xs[config], x[config])       # the configuration is copied
        _close(xs[states], pbar, "initial_state momenta")
        # and the velocities of the state built are the velocities given
        assert got["roundtrip"][0] == 0
        _close(got["roundtrip"][1], vb, "initial_state -> velocities", rtol=1e-10)
        _close(np.array(m.fns["velocities"](xs, p)).ravel(), vb, "casadi velocities of initial_state", rtol=1e-10)


def test_momenta_p0_initial_state(model):
    """pbar = Phi vbar + p0 (seed eq. 186), p0 and the initial state agree with the model's
    CasADi functions at random configurations; velocities(initial_state(x, vbar)) = vbar;
    the momentum entries of x_config are ignored (NaN there is fine)."""
    cases = model.cases(6, seed=1)
    res, _ = model.run(cases)
    _check_momenta(model, cases, res)
    states = [r["state_index"] for r in model.man["momenta"]]
    x, u, p, vb = cases[0]
    xn = x.copy()
    xn[states] = np.nan
    (got,), _ = model.run([(xn, u, p, vb)])
    assert got["initial_state"][0] == 0
    np.testing.assert_array_equal(got["initial_state"][1], res[0]["initial_state"][1])
    # a NaN in the configuration or the velocities: 1, nothing written
    xq = x.copy()
    xq[model.man["states"].index(next(s for s in model.man["states"] if s["name"] == "q_1"))] = np.nan
    (bad1, bad2), _ = model.run([(xq, u, p, vb), (x, u, p, np.where(np.arange(model.nv) == 0, np.nan, vb))])
    for b in (bad1, bad2):
        assert b["momenta"][0] == 1 and b["initial_state"][0] == 1


def _check_jacobians(m: Model, cases, res, zero_seen=None):
    J = _casadi_jacobians(m)
    pats = {"jx": m.pattern("JX", m.nx), "ju": m.pattern("JU", m.nu), "jy": m.pattern("JY", m.nx)}
    for (x, u, p, vb), got in zip(cases, res):
        ref = [np.array(a) for a in J(x, u, p)]
        for tag, R, (nr, nc) in (("jx", ref[0], (m.nx, m.nx)), ("ju", ref[1], (m.nx, m.nu)), ("jy", ref[2], (m.ny, m.nx))):
            rc, vals = got[tag]
            assert rc == 0, (tag, rc)
            D = m.dense(vals, pats[tag], nr, nc)
            # every nonzero CasADi finds is in the pattern
            mask = np.zeros((nr, nc), bool)
            colptr, rowind = pats[tag]
            for j in range(nc):
                mask[rowind[colptr[j]:colptr[j + 1]], j] = True
            assert not np.any((R != 0) & ~mask), (tag, np.argwhere((R != 0) & ~mask)[:5].tolist())
            _close(D, R, f"{m.name} {tag}")
            if zero_seen is not None:
                zero_seen.setdefault(tag, np.ones(len(vals), bool))
                zero_seen[tag] &= vals == 0.0
        # the prepared Jacobian is the same program from the same pd: bit-identical
        for a, b in (("jx", "jxp"), ("ju", "jup")):
            assert got[b][0] == 0
            np.testing.assert_array_equal(got[a][1], got[b][1])


def test_rhs_and_output_jacobians_match_casadi(model):
    """Jx = d xdot/dx, Ju = d xdot/du and Jy = d y/dx (CCS) agree with casadi.jacobian of the
    .casadi rhs and outputs to 1e-12 at random states; the pattern holds every nonzero CasADi
    finds, and no entry of it is zero at every state (a structural pattern, not dense)."""
    cases = model.cases(8, seed=2)
    res, _ = model.run(cases)
    zero = {}
    _check_jacobians(model, cases, res, zero)
    for tag in ("jx", "ju"):
        assert not zero[tag].any(), f"{tag}: pattern entries {np.flatnonzero(zero[tag])[:8].tolist()} are zero at every state"
    # d y/dx: a few entries vanish at every state by cancellations the program does not show
    # (the cluster momentum h_c of wheels through the solved velocities; inertia entries J_*
    # of CMGs whose gimbal terms cancel): bounded here, listed in docs/INTERFACES.md
    frac = zero["jy"].mean()
    assert frac < 0.1, f"jy: {frac:.1%} of the pattern is zero at every state"
    nnz = model.macro("JX_NNZ")
    assert nnz < model.nx * model.nx                     # not dense


def test_hubble_jacobians_and_momenta(hubble):
    """The same on the shipped hubble (4 CMGs, 6 appendages with 2 modes each)."""
    cases = hubble.cases(3, seed=3)
    res, _ = hubble.run(cases)
    _check_momenta(hubble, cases, res)
    _check_jacobians(hubble, cases, res)


def test_abi_hash_in_pd(model):
    """prepare writes NAME_ABI_HASH into pd's last two slots; a pd with either altered (or one
    written by another model) makes every _prepared function return NAME_ERR_ABI (4)."""
    NAME = model.name.upper()
    h = re.search(rf"#define {NAME}_ABI_HASH 0x([0-9A-F]{{16}})ULL", model.header).group(1)
    assert int(re.search(rf"#define {NAME}_ABI_HASH_HI (\d+)UL", model.header).group(1)) == int(h[:8], 16)
    assert f"#define {NAME}_ERR_ABI 4" in model.header
    assert model.man["c"]["abi_hash"] == "0x" + h
    x, u, p, vb = model.cases(1, seed=4)[0]
    other = Model.__new__(Model)
    o_hdr = (GEN / "pyramid4" / "pyramid4.h").read_text()
    o_lo = int(re.search(r"#define PYRAMID4_ABI_HASH_LO (\d+)UL", o_hdr).group(1))
    cases = [(x, u, p, vb), (x, u, p, vb, model.npd - 1, 0.0), (x, u, p, vb, model.npd - 2, 1.0),
             (x, u, p, vb, model.npd - 1, float(o_lo)), (x, u, p, vb, model.npd - 1, np.nan)]
    res, _ = model.run(cases)
    assert all(res[0][t][0] == 0 for t in ("jxp", "rhsp", "velp"))
    for got in res[1:]:
        for t in ("jxp", "rhsp", "velp"):
            assert got[t][0] == 4, (t, got[t][0])
    del other


def test_abi_hash_tracks_layout_not_numbers():
    """The hash changes with the names/sizes of the layout, not with the parameter values."""
    from flexmex.derive.emit import c as ce

    base = {"x": ["a", "b"], "npd": 3}
    assert ce.abi_hash(base) == ce.abi_hash(dict(base))
    assert ce.abi_hash(base) != ce.abi_hash({"x": ["b", "a"], "npd": 3})
    assert ce.abi_hash(base) != ce.abi_hash({"x": ["a", "b"], "npd": 4})
    hashes = {json.loads((GEN / n / "manifest.json").read_text())["c"]["abi_hash"] for n in
              ("smallsat_mw", "smallsat_cmg", "pyramid4", "hubble")}
    assert len(hashes) == 4
    # the committed files were generated from configs with their own numbers; the hash is a
    # hash of the layout only: the same structure with other numbers keeps it
    from flexmex.derive.model import derive
    from flexmex.derive.spec import load_spacecraft, spacecraft_from_dict
    import tomllib

    data = tomllib.loads((ROOT / "configs" / "pyramid4.toml").read_text())
    data["hub"]["mass"] = data["hub"]["mass"] * 1.5
    sc = spacecraft_from_dict(data, ROOT / "configs" / "pyramid4.toml")
    ctx = ce.build(derive(sc), "configs/pyramid4.toml", sc.sha256)
    ref = json.loads((GEN / "pyramid4" / "manifest.json").read_text())["c"]["abi_hash"]
    assert "0x" + ctx["abi_hash"] == ref
    del load_spacecraft


def test_index_macros_match_manifest(model):
    """<NAME>_X_/U_/P_/V_/Y_<name> for every entry, in the manifest's order; names that map to
    one macro are an emitter error."""
    from flexmex.derive.emit import c as ce

    NAME = model.name.upper()
    for letter, key in (("X", "states"), ("U", "inputs"), ("P", "parameters"), ("V", "velocities"), ("Y", "outputs")):
        for i, row in enumerate(model.man[key]):
            macro = f"{NAME}_{letter}_{re.sub(r'[^A-Za-z0-9_]', '_', row['name']).upper()}"
            assert re.search(rf"^#define {macro} {i}$", model.header, re.M), macro
    assert f'#define {NAME}_FLEXMEX_VERSION "{model.man["generator"]["version"]}"' in model.header
    with pytest.raises(ValueError, match="would name both"):
        ce.index_macros("M", [("P", ["EI_3", "ei_3"])])
    with pytest.raises(ValueError, match="would name both"):
        ce.index_macros("M", [("Y", ["a-b", "a_b"])])


def test_sanitizers_clean_new_functions(tmp_path):
    """momenta, p0, initial_state, the Jacobians and the ABI check under ASan/UBSan."""
    m = Model("smallsat_cmg", tmp_path, sanitize=True)
    cases = m.cases(3, seed=5)
    x, u, p, vb = cases[0]
    cases += [(x, u, p, vb, m.npd - 1, 0.0), (x, u, p, vb, 0, np.nan),
              (np.where(np.arange(m.nx) == 0, np.inf, x), u, p, vb)]
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=86",
               UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=87")
    res, stderr = m.run(cases, env=env)
    assert stderr.strip() == ""
    _check_jacobians(m, cases[:3], res[:3])
    assert res[3]["jxp"][0] == 4 and res[4]["jxp"][0] == 1 and res[5]["jx"][0] == 1


# --------------------------------------------------------------------------------------- embedding

# A program that is not ours: written from the header's documented API alone.
USER_PROGRAM = r"""
#include <math.h>
#include <stdio.h>
#include "@name@.h"
#define M(d) @NAME@_##d
int main(void)
{
    double p[M(NP)], xc[M(NX)], x[M(NX)], vb[M(NV)], u[M(NU)], w[M(NWORK_JAC)], pd[M(NPD)];
    double k1[M(NX)], k2[M(NX)], xt[M(NX)], jx[M(JX_NNZ) > 0 ? M(JX_NNZ) : 1], ju[M(JU_NNZ) > 0 ? M(JU_NNZ) : 1];
    double h0, h;
    int i, s;
    @name@_default_params(p);
    for (i = 0; i < M(NX); ++i) xc[i] = 0.0;
    for (i = 0; i < M(NV); ++i) vb[i] = 0.0;
    for (i = 0; i < M(NU); ++i) u[i] = 0.0;
    xc[M(X_Q_0)] = 1.0;
    vb[M(V_OMEGA_X)] = 0.01; vb[M(V_OMEGA_Y)] = -0.02; vb[M(V_OMEGA_Z)] = 0.005;
    if (@name@_initial_state(xc, vb, p, x, w) != M(OK)) return 1;
    if (@name@_prepare(p, pd) != M(OK)) return 1;
    if (@name@_rhs_jac_prepared(x, u, pd, jx, ju, w) != M(OK)) return 1;
    if (M(JX_COLPTR)[M(NX)] != M(JX_NNZ)) return 1;
    h0 = sqrt(x[M(X_H_X)] * x[M(X_H_X)] + x[M(X_H_Y)] * x[M(X_H_Y)] + x[M(X_H_Z)] * x[M(X_H_Z)]);
    for (s = 0; s < 200; ++s) {            /* midpoint rule, dt = 0.01 s */
        if (@name@_rhs_prepared(x, u, pd, k1, w)) return 2;
        for (i = 0; i < M(NX); ++i) xt[i] = x[i] + 0.005 * k1[i];
        if (@name@_rhs_prepared(xt, u, pd, k2, w)) return 2;
        for (i = 0; i < M(NX); ++i) x[i] += 0.01 * k2[i];
    }
    h = sqrt(x[M(X_H_X)] * x[M(X_H_X)] + x[M(X_H_Y)] * x[M(X_H_Y)] + x[M(X_H_Z)] * x[M(X_H_Z)]);
    printf("%s %.17g %.17g %.17g\n", M(FLEXMEX_VERSION), h0, h, jx[0]);
    return 0;
}
"""


def _check_user_run(out: str, name: str):
    ver, h0, h, _ = out.split()
    assert ver == json.loads((GEN / name / "manifest.json").read_text())["generator"]["version"]
    assert float(h0) > 0


def _tool(name: str) -> str:
    """A build tool of the test environment: the project's test extra installs cmake and
    pkg-config (pkgconf) into the virtual environment beside this Python; else from PATH."""
    here = Path(sys.executable).parent / name
    found = str(here) if here.exists() else shutil.which(name)
    assert found, f"{name} not found (pip install -e '.[test]' installs it)"
    return found


def test_user_program_cmake_route(tmp_path):
    """add_subdirectory(<generated>/<name>) + target_link_libraries(app flexmex::<name>)."""
    name = "smallsat_mw"
    (tmp_path / "app.c").write_text(USER_PROGRAM.replace("@name@", name).replace("@NAME@", name.upper()))
    (tmp_path / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.10)\nproject(app C)\n"
        f'set(CMAKE_C_FLAGS "{" ".join(WARN)}")\n'
        "add_executable(app app.c)\n"
        f"add_subdirectory({GEN / name} flexmex_{name})\n"
        f"target_link_libraries(app PRIVATE flexmex::{name})\n")
    b = tmp_path / "build"
    r = subprocess.run([_tool("cmake"), "-S", str(tmp_path), "-B", str(b), f"-DCMAKE_C_COMPILER={GCC}"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([_tool("cmake"), "--build", str(b)], capture_output=True, text=True)
    assert r.returncode == 0 and "warning" not in (r.stdout + r.stderr).lower(), r.stdout + r.stderr
    run = subprocess.run([str(b / "app")], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    _check_user_run(run.stdout, name)


def test_user_program_pkg_config_route(tmp_path):
    """cc app.c $(pkg-config --variable=sources NAME) $(pkg-config --cflags --libs NAME)."""
    name = "smallsat_cmg"
    (tmp_path / "app.c").write_text(USER_PROGRAM.replace("@name@", name).replace("@NAME@", name.upper()))
    env = dict(os.environ, PKG_CONFIG_PATH=str(GEN / name))

    def pc(*a):
        r = subprocess.run([_tool("pkg-config"), *a, name], capture_output=True, text=True, env=env)
        assert r.returncode == 0, r.stderr
        return r.stdout.split()

    srcs = pc("--variable=sources")
    assert [Path(s).resolve() for s in srcs] == [(GEN / name / f).resolve() for f in (f"{name}.c", f"{name}_jac.c")]
    _cc([GCC, *WARN, "-O0", "-o", "app", "app.c", *srcs, *pc("--cflags", "--libs")], tmp_path)
    run = subprocess.run([str(tmp_path / "app")], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    _check_user_run(run.stdout, name)


@pytest.mark.skipif(shutil.which("make") is None, reason="make not found")
@pytest.mark.parametrize("name", ["smallsat_mw", "hubble"])
def test_embed_example(name, tmp_path):
    """examples/embed builds with `make MODEL=<name>` for any model, starts from velocities
    through <name>_initial_state (its x0 has exactly those velocities, by the model's CasADi
    functions), and keeps the inertial angular momentum R h + r x R p to 1e-9 while it
    integrates (it checks that itself: exit 0); the final state matches the CasADi rhs
    integrated the same way."""
    import casadi as ca
    from flexmex.derive.emit import casadi as ce

    r = subprocess.run(["make", "-C", str(ROOT / "examples" / "embed"), f"MODEL={name}", f"BUILD={tmp_path}",
                        f"CC={GCC}", "CFLAGS=" + " ".join(WARN + ["-O2"])], capture_output=True, text=True)
    assert r.returncode == 0 and "warning" not in r.stderr, r.stdout + r.stderr
    run = subprocess.run([str(tmp_path / "embed")], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    v0, x0, xf, drift = {}, {}, {}, None
    for line in run.stdout.splitlines():
        t = line.split()
        if t[0] in ("v0", "x0", "x"):
            {"v0": v0, "x0": x0, "x": xf}[t[0]][t[1]] = float(t[2])
        elif t[0] == "drift":
            drift = float(t[1])
    man = json.loads((GEN / name / "manifest.json").read_text())
    assert list(x0) == [s["name"] for s in man["states"]] and list(v0) == [v["name"] for v in man["velocities"]]
    assert drift is not None and 0 <= drift <= 1e-9
    fns = ce.load(GEN / name / f"{name}.casadi")
    p = np.array([q["default"] for q in man["parameters"]])
    x = np.array(list(x0.values()))
    _close(np.array(fns["velocities"](x, p)).ravel(), np.array(list(v0.values())), "velocities of x0", rtol=1e-10)
    # the same RK4 with CasADi's rhs (100 of the 1000 steps would not be the same run: all of them)
    u = np.array([0.0 if n["name"].startswith(("g_e_", "f_e_")) else 0.002 * ((i % 3) - 1.0) + 0.001
                  for i, n in enumerate(man["inputs"])])
    X = ca.SX.sym("x", x.size)
    f = fns["rhs"]
    dt = 0.01
    k1 = f(X, u, p)
    k2 = f(X + 0.5 * dt * k1, u, p)
    k3 = f(X + 0.5 * dt * k2, u, p)
    k4 = f(X + dt * k3, u, p)
    step = ca.Function("step", [X], [X + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)])
    xs = ca.DM(x)
    for _ in range(1000):
        xs = step(xs)
    _close(list(xf.values()), np.array(xs).ravel(), "final state vs CasADi RK4", rtol=1e-8)
    assert abs(xf["q_0"] - 1.0) > 1e-6
