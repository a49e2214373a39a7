"""Load a generated spacecraft model (``generated/<name>/``) as a compiled shared library.

:func:`load` reads ``manifest.json``, compiles the generated C together with the runtime's C
(control laws, integrators and the simulation driver, ``runtime/csrc/``) ONCE into a shared
library cached by the content hash of every C source, the compiler flags and the host CPU, under
``$FLEXMEX_CACHE`` or ``~/.cache/flexmex``, and binds it with :mod:`ctypes`.  The library is
built for the host's instruction set (``-march=native -ffp-contract=off``, no fast-math: results
bit-identical to the portable build) unless ``$FLEXMEX_PORTABLE`` or ``portable=True`` asks for
the portable one, or the compiler cannot (:func:`isa_build`); and a host build is used only once it
has computed the portable build's bits on a probe (:func:`checked_library`: a compiler can build
it wrong).  Nothing here
imports sympy: a simulation only touches numpy, ctypes and the compiled code.

The returned :class:`LoadedModel` exposes the manifest's names, an editable parameter vector
(validated with the rules of :mod:`flexmex.derive.rules`, the functions :mod:`flexmex.derive.spec` applies to the
file), the model functions of the C ABI
(docs/INTERFACES.md) as numpy calls, and :meth:`LoadedModel.initial_state`, which builds a
state from physical quantities with the momenta through Phi (seed eq. 209):
``pbar = Phi vbar + p0``, where ``p0`` is read off the C itself (``velocities`` at zero
momenta gives ``vbar0 = -Phi^-1 p0``), so no extra generated function is needed.
"""
from __future__ import annotations

import ctypes
import hashlib
import json
import math
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from flexmex.derive import integrity       # a leaf module: stdlib only (the check 'generate --check' applies too)
from flexmex.derive import rules           # a leaf module: numpy only (no sympy, no other derive module)
from flexmex.derive.rules import TOL_REL, TOL_UNIT  # noqa: F401  (re-exported: the tolerances of the rules)

from .errors import UsageError
from .fileio import is_model_dir
from flexmex.derive.outdirs import DATA_ROOT, default_generated_dir, is_checkout  # a leaf: the standard library only

REPO = Path(__file__).resolve().parent.parent
CSRC = Path(__file__).resolve().parent / "csrc"

#: runtime C sources compiled with every model (those that exist are used)
RUNTIME_SOURCES = ("laws.c", "integrate.c", "driver.c")
RUNTIME_HEADERS = ("laws.h", "integrate.h")
#: the project's C rules (C99, warning-free); -fno-strict-aliasing: the driver carves its
#: caller-owned double work buffer into structs
CFLAGS = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fPIC", "-shared",
          "-fno-strict-aliasing")
LDLIBS = ("-lm",)
#: the cached library is built for the host's instruction set (issue 13): -march=native for the
#: wider registers and instructions, -ffp-contract=off so that no a*b+c is fused into an FMA and
#: no fast-math, so every result is bit-identical to the portable build (tests/test_native_isa.py).
#: They go right after the compiler's name, before any flags a user's CC carries (which win).
NATIVE_FLAGS = ("-march=native", "-ffp-contract=off")
PORTABLE_FLAGS = ("-ffp-contract=off",)
#: set (to anything but '', '0', 'no', 'false') to force the portable build
PORTABLE_ENV = "FLEXMEX_PORTABLE"

#: parameter validation: the rules (and TOL_UNIT, TOL_REL) are those of flexmex.derive.rules, shared
#: with flexmex.derive.spec; these name the run-time parameters they apply to
HUB_INERTIA = "I_xx..I_zz"
HUB_FIRST_MOMENT = "c_x..c_z"
BEAM_PARAM = {"rho": "rho", "length": "l", "EI": "EI"}     # flexmex.derive.rules.BEAM_POSITIVE -> parameter

_DP = ctypes.POINTER(ctypes.c_double)

#: return codes of the generated C (the manifest's c.return_codes, docs/INTERFACES.md)
RC_MEANING = {1: "non-finite input", 2: "Phi not positive definite",
              3: "non-finite result at finite inputs (overflow)"}


class ModelError(RuntimeError):
    """A compiled model function returned a non-zero code (RC_MEANING: non-finite input, Phi
    not PD, non-finite result)."""


# --------------------------------------------------------------------------- locating

def generated_root() -> Path:
    """Where generated models are looked up first: $FLEXMEX_GENERATED, else the checkout's
    generated/, else (an installed package) ./generated, the default of ``flexmex generate``."""
    env = os.environ.get("FLEXMEX_GENERATED")
    return Path(env) if env else default_generated_dir()


def generated_roots() -> list[Path]:
    """Every place a model is looked up, in order: generated_root(), then (an installed package
    without $FLEXMEX_GENERATED) the reference models shipped inside the package."""
    roots = [generated_root()]
    if not os.environ.get("FLEXMEX_GENERATED") and not is_checkout():
        roots.append(REPO / "generated")
    return roots


def available() -> list[str]:
    """The generated models under generated_root(): directories ``<name>/`` with a flexmex
    manifest.  Hidden entries (``.<name>.tmp-*``: the staging directories of a generate
    running now or interrupted) are never models."""
    names = set()
    for root in generated_roots():
        if root.is_dir():
            names.update(p.name for p in root.iterdir() if not p.name.startswith(".") and is_model_dir(p))
    return sorted(names)


def find(name_or_dir) -> Path:
    """The generated directory of a spacecraft name, a directory holding manifest.json, or a
    spacecraft file (``configs/<x>.toml``: its generated directory, which must be current)."""
    p = Path(str(name_or_dir))
    if p.is_dir() and (p / "manifest.json").is_file():
        return p.resolve()
    if p.suffix == ".toml" and p.is_file():
        from flexmex.derive.spec import load_spacecraft          # numpy + tomllib only

        sc = load_spacecraft(p, allow_large=True)       # the size limits: simulate checks the model
        d = next((r / sc.name for r in generated_roots() if (r / sc.name / "manifest.json").is_file()),
                 generated_root() / sc.name)
        man = d / "manifest.json"
        if not man.is_file():
            raise UsageError(f"{p}: no generated code for spacecraft {sc.name!r} under {generated_root()} "
                             f"(run 'flexmex generate {p}')")
        try:
            sha = json.loads(man.read_text()).get("spacecraft", {}).get("sha256")
        except ValueError:
            sha = None
        if sha and sha != sc.sha256:
            raise UsageError(f"{p}: generated/{sc.name} was generated from a different version of this file "
                             f"(run 'flexmex generate {p}')")
        return d.resolve()
    name = p.stem if p.suffix == ".toml" else p.name
    d = generated_root() / name
    for root in generated_roots():
        if not name.startswith(".") and (root / name / "manifest.json").is_file():
            return (root / name).resolve()
    avail = available()
    hint = f"available: {', '.join(avail)}" if avail else \
        f"no generated models under {generated_root()} (run 'flexmex generate')"
    raise UsageError(f"unknown spacecraft {str(name_or_dir)!r}: no {d / 'manifest.json'} ({hint})")


def cache_dir() -> Path:
    env = os.environ.get("FLEXMEX_CACHE")
    d = Path(env) if env else Path.home() / ".cache" / "flexmex"
    os.makedirs(d, exist_ok=True)          # race-safe: concurrent creators all succeed
    return d


def _names(items) -> list[str]:
    out = []
    for it in items or []:
        out.append(it["name"] if isinstance(it, Mapping) else str(it))
    return out


# --------------------------------------------------------------------------- compiling

def _compiler() -> list[str]:
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or "gcc"
    return shlex.split(cc)


def _compiler_id(cc: list[str]) -> str:
    try:
        out = subprocess.run(cc + ["--version"], capture_output=True, text=True, timeout=30)
        return out.stdout.splitlines()[0] if out.stdout else " ".join(cc)
    except (OSError, subprocess.SubprocessError):
        return " ".join(cc)


_CC_ID: dict[str, str] = {}
_ISA: dict[str, tuple[tuple[str, ...], str]] = {}


def portable_forced() -> bool:
    """True when ``$FLEXMEX_PORTABLE`` asks for the portable build."""
    return os.environ.get(PORTABLE_ENV, "").strip().lower() not in ("", "0", "no", "false")


def _cpu_id() -> str:
    """The host CPU as /proc/cpuinfo names it (model name and feature flags of the first CPU)."""
    try:
        text = Path("/proc/cpuinfo").read_text(errors="replace")
    except OSError:
        return ""
    keep = {}
    for ln in text.splitlines():
        k, _, v = ln.partition(":")
        k = k.strip()
        if k in ("model name", "flags", "Features", "CPU implementer", "CPU part") and k not in keep:
            keep[k] = " ".join(sorted(v.split())) if k in ("flags", "Features") else v.strip()
        if not ln.strip() and keep:
            break
    return "; ".join(f"{k}: {keep[k]}" for k in sorted(keep))


def isa_build(cc: list[str] | None = None, portable: bool | None = None) -> tuple[tuple[str, ...], str]:
    """(flags, description) of the instruction-set part of the cached library's build.

    Native (:data:`NATIVE_FLAGS`) when the compiler accepts ``-march=native`` and the portable
    build is not forced (``portable=True`` or ``$FLEXMEX_PORTABLE``); else :data:`PORTABLE_FLAGS`.
    The description names the host (what ``-march=native`` resolves to, ``cc -march=native -Q
    --help=target``, and /proc/cpuinfo's model name and flags) and goes into the cache key, so a
    cache directory shared between machines never hands one CPU's library to another; for the
    portable build it says why (forced, or the compiler cannot do -march=native)."""
    cc = _compiler() if cc is None else cc
    if portable is None:
        portable = portable_forced()
    if portable:
        return PORTABLE_FLAGS, f"portable (forced: {PORTABLE_ENV} or portable=True)"
    key = " ".join(cc)
    if key not in _ISA:
        cpu = _cpu_id()
        try:
            probe = subprocess.run(cc[:1] + list(NATIVE_FLAGS) + cc[1:] + ["-E", "-x", "c", os.devnull],
                                   capture_output=True, text=True, timeout=60)
            ok = probe.returncode == 0
            why = (probe.stderr.strip().splitlines() or ["rejected"])[0] if not ok else ""
        except (OSError, subprocess.SubprocessError) as e:
            ok, why = False, str(e)
        if ok:
            try:
                q = subprocess.run(cc[:1] + list(NATIVE_FLAGS) + cc[1:] + ["-Q", "--help=target"],
                                   capture_output=True, text=True, timeout=60)
                target = q.stdout if q.returncode == 0 else ""
            except (OSError, subprocess.SubprocessError):
                target = ""
            march = next((ln.split()[-1] for ln in target.splitlines()
                          if ln.strip().startswith("-march=") and len(ln.split()) > 1), "native")
            digest = hashlib.sha256((target + "\0" + cpu).encode()).hexdigest()[:16]
            _ISA[key] = (NATIVE_FLAGS, f"native (-march={march}, host {digest})")
        else:
            _ISA[key] = (PORTABLE_FLAGS, f"portable ({cc[0]} cannot build -march=native: {why})")
    return _ISA[key]


def _sources(gen_dir: Path, name: str) -> tuple[list[Path], list[Path]]:
    c_files = [gen_dir / f"{name}.c"]
    h_files = [gen_dir / f"{name}.h"]
    for f in RUNTIME_SOURCES:
        if (CSRC / f).is_file():
            c_files.append(CSRC / f)
    for f in RUNTIME_HEADERS:
        if (CSRC / f).is_file():
            h_files.append(CSRC / f)
    # only the generated files the manifest describes (and verifies) are compiled: another .c or
    # .h a user keeps beside them is never linked into the model
    for p in c_files[:1] + h_files[:1]:
        if not p.is_file():
            raise UsageError(f"{gen_dir}: missing generated file {p.name} (run 'flexmex generate')")
    return c_files, h_files


def _defines(name: str) -> list[str]:
    return [f"-DFX_NAME={name}", f"-DFX_UPPER={name.upper()}", f'-DFX_HEADER="{name}.h"']


def verify(gen_dir: Path, manifest: Mapping | None = None) -> None:
    """Refuse a model whose ``<name>.c``, ``.h`` or ``.casadi`` is not the file its manifest
    describes (SHA-256 recorded at generation; :func:`flexmex.derive.integrity.problems`, the same
    verification ``flexmex generate --check`` applies): an edited or truncated file is a
    UsageError naming the file, never a simulation with other numbers."""
    bad = integrity.problems(gen_dir, None if manifest is None else dict(manifest))
    if bad:
        more = f" (and {len(bad) - 1} more: {'; '.join(bad[1:])})" if len(bad) > 1 else ""
        raise UsageError(bad[0] + more)


def _library_job(gen_dir: Path, name: str, isa: tuple[tuple[str, ...], str]) -> tuple[Path, list[str]]:
    """(cached library path, compile command) of one build of a model directory: the cache key
    holds the compiler, every flag (the instruction-set flags ``isa[0]`` too), the host's
    description for a host build (``isa[1]``) and every C source."""
    c_files, h_files = _sources(gen_dir, name)
    cc = _compiler()
    key = " ".join(cc)
    if key not in _CC_ID:
        _CC_ID[key] = _compiler_id(cc)
    isa_flags, isa_what = isa
    cc = cc[:1] + list(isa_flags) + cc[1:]
    flags = list(CFLAGS) + _defines(name) + [f"-I{gen_dir}", f"-I{CSRC}"]
    h = hashlib.sha256()
    native = isa_flags != PORTABLE_FLAGS
    h.update(f"flexmex-lib-v2\0{_CC_ID[key]}\0{' '.join(cc)}\0{isa_what if native else ''}\0".encode())
    h.update(" ".join(CFLAGS + tuple(_defines(name)) + LDLIBS).encode())
    for p in c_files + h_files:
        h.update(b"\0" + p.name.encode() + b"\0")
        h.update(p.read_bytes())
    digest = h.hexdigest()[:20]
    lib = cache_dir() / f"{name}-{_ISA_TAG.get(tuple(isa_flags), 'n')}{digest}.so"
    return lib, cc + flags + [str(p) for p in c_files] + ["-o"]


def _build_libraries(gen_dir: Path, name: str, isas) -> list[tuple[Path, bool]]:
    """Compile (or reuse) one library per instruction-set build in ``isas`` (a list of
    (flags, description)), the missing ones at the same time (one compiler process each);
    returns [(path, compiled_now)] in that order.  Each goes to a temporary file first and is
    renamed into the cache, so readers see the old or the complete file."""
    jobs = [_library_job(gen_dir, name, isa) for isa in isas]
    running = []
    try:
        for lib, cmd in jobs:
            if lib.is_file() or any(lib == r[0] for r in running):
                continue
            fd, tmp = tempfile.mkstemp(dir=lib.parent, prefix=f".{lib.stem}.", suffix=".so.tmp")
            os.close(fd)
            full = cmd + [tmp] + list(LDLIBS)
            try:
                proc = subprocess.Popen(full, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            except OSError as e:
                os.unlink(tmp)
                raise UsageError(f"{gen_dir}: cannot run the compiler {full[0]!r} ({e}); set CC") from None
            running.append((lib, tmp, full, proc))
        failed = None
        for lib, tmp, full, proc in running:
            err = proc.communicate()[1]
            if proc.returncode != 0 and failed is None:
                first = next((ln for ln in err.splitlines() if "error" in ln), err.strip()[:200])
                failed = UsageError(f"{gen_dir}: compiling {name} with {full[0]} failed: {first.strip()} "
                                    f"(is the compiler (CC) a C99 compiler?)")
            elif proc.returncode == 0:
                os.replace(tmp, lib)
        if failed is not None:
            raise failed
    finally:
        for _, tmp, _, proc in running:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
            if os.path.exists(tmp):
                os.unlink(tmp)
    built = {r[0] for r in running}
    return [(lib, lib in built) for lib, _ in jobs]


def build_library(gen_dir: Path, name: str, manifest: Mapping | None = None,
                  portable: bool | None = None,
                  isa: tuple[tuple[str, ...], str] | None = None) -> tuple[Path, bool]:
    """Compile (or reuse) the shared library of a verified model directory (:func:`verify`;
    ``manifest``: its parsed manifest.json, read here when None); returns (path, compiled_now).
    Built for the host's instruction set unless ``portable`` (or ``$FLEXMEX_PORTABLE``) says
    otherwise (:func:`isa_build`), or with the (flags, description) ``isa``; the cache key holds
    the compiler, every flag and the CPU.  This builds only: :func:`checked_library` is what
    :func:`load` uses (a host build is used only when it agrees with the portable one)."""
    verify(gen_dir, manifest)
    return _build_libraries(gen_dir, name, [isa or isa_build(None, portable)])[0]


# --------------------------------------------------------------------------- the host build's check
#
# The host build is the portable build's program with wider instructions: it must give the same
# bits (no contraction, no fast-math).  A compiler can still get it wrong: GCC 12.2 (Debian
# 12.2.0-14) with -march=native on an AVX-512 Intel host (-march=rocketlake, icelake-server,
# skylake-avx512, cascadelake, tigerlake: any of their -mtune with AVX enabled) vectorises the
# copy loop of <name>_default_params into 256-bit stores and builds the constant {1, 1, 0, 0} as
# a broadcast of 1.0 (a_g_1 of tests/test_optimize.py's rigid1 became (1, 1, 1)); -mtune=generic
# or the portable build give the right values.  So a host build is used only after it has given
# the portable build's results bit for bit on a probe (:func:`_disagreement`), and the verdict is
# cached beside the library.  A rejected host build is retried with -mtune=generic
# (NATIVE_RETRY_FLAGS); if that disagrees too, the portable build is used.

#: the second host build tried when the first disagrees with the portable build
NATIVE_RETRY_FLAGS = ("-march=native", "-mtune=generic", "-ffp-contract=off")
#: the letter after the model's name in a cached library's file name
_ISA_TAG = {NATIVE_FLAGS: "n", NATIVE_RETRY_FLAGS: "g", PORTABLE_FLAGS: "p"}
_VERDICT_SUFFIX = ".agrees.json"
#: what the probe compares (runtime/hostcheck.py); a verdict of another version is not trusted
PROBE_VERSION = 2
#: a probe that has not finished after this long says nothing (it takes ~0.2 s for hubble)
PROBE_TIMEOUT_S = 300
#: the signals by which a library kills the probe's child itself (a verdict); any other signal
#: came from outside (the OOM killer, a scheduler) and says nothing about the library
_CRASH_SIGNALS = frozenset(int(getattr(signal, n)) for n in ("SIGSEGV", "SIGBUS", "SIGILL", "SIGFPE", "SIGABRT",
                                                             "SIGSYS") if hasattr(signal, n))


def _verdict_path(lib: Path) -> Path:
    return lib.with_name(lib.stem + _VERDICT_SUFFIX)


def _read_verdict(lib: Path) -> str | None:
    """'' (agrees), the reason it disagrees, or None (no verdict yet, or one of another probe)."""
    try:
        v = json.loads(_verdict_path(lib).read_text())
        if v.get("probe") != PROBE_VERSION:
            return None
        return "" if v["agrees"] else str(v["why"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def _write_verdict(lib: Path, why: str, reference: Path) -> None:
    """The verdict beside the library (temporary file, then rename); a cache that cannot be
    written to (read-only, full) only means the probe runs again next time."""
    path = _verdict_path(lib)
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        with os.fdopen(fd, "w") as fh:
            json.dump({"agrees": not why, "why": why, "probe": PROBE_VERSION, "reference": reference.name}, fh)
        os.replace(tmp, path)
        tmp = None
    except OSError:
        pass
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


def _disagreement(gen_dir: Path, host: Path, reference: Path) -> tuple[str, bool]:
    """('', True) when the host build ``host`` computes the portable build ``reference``'s bits on
    the probe (:mod:`flexmex.runtime.hostcheck`); else (the first difference, named, and whether
    that is a verdict on the library, to be cached).  The probe runs in a child interpreter, so a
    host build that crashes takes only the child down: death by a signal is a verdict (rejected);
    a child that cannot start, cannot import flexmex, times out or prints no verdict says nothing
    about the library (not cached: the next load probes again)."""
    # -P: the child does not put its working directory first on sys.path; from a checkout
    # (derive.outdirs.is_checkout) its root, which holds flexmex/, goes on PYTHONPATH
    cmd = [sys.executable, "-P", "-m", "flexmex.runtime.hostcheck", str(gen_dir), str(host), str(reference)]
    env = dict(os.environ)
    if is_checkout():
        env["PYTHONPATH"] = os.pathsep.join([str(DATA_ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=PROBE_TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired:
        return f"the probe did not finish in {PROBE_TIMEOUT_S} s", False
    except (OSError, subprocess.SubprocessError) as e:
        return f"the probe could not run ({e})", False
    if -proc.returncode in _CRASH_SIGNALS:
        return f"the host build crashed the probe (signal {-proc.returncode})", True
    if proc.returncode < 0:                     # killed from outside (SIGKILL of the OOM killer, ...)
        return f"the probe was killed (signal {-proc.returncode})", False
    last = (proc.stdout.strip().splitlines() or [""])[-1]
    try:
        v = json.loads(last) if proc.returncode == 0 else {}
        why = v["why"] if v.get("probe") == PROBE_VERSION else None    # the child ran this probe
    except (ValueError, KeyError, TypeError, AttributeError):
        why = None
    if not isinstance(why, str):
        err = (proc.stderr.strip().splitlines() or [""])[-1]
        return f"the probe gave no verdict (exit status {proc.returncode}: {err or last[:200]})", False
    return why, True


def checked_library(gen_dir: Path, name: str, manifest: Mapping | None = None,
                    portable: bool | None = None) -> tuple[Path, bool, str]:
    """(library, compiled_now, description) of the build :func:`load` uses.

    The portable build when it is asked for (``portable``, ``$FLEXMEX_PORTABLE``) or the compiler
    cannot build for the host (:func:`isa_build`).  Otherwise the host build (NATIVE_FLAGS), once
    it has computed the portable build's bits on the probe (:mod:`flexmex.runtime.hostcheck`;
    both are compiled at the same time the first time, and the verdict is cached beside the
    library); if it does not, the host build
    with generic tuning (NATIVE_RETRY_FLAGS), checked alike; if that does not either, the portable
    build, whose description then says what differed."""
    verify(gen_dir, manifest)
    flags, what = isa_build(None, portable)
    if flags != NATIVE_FLAGS:
        lib, now = _build_libraries(gen_dir, name, [(flags, what)])[0]
        return lib, now, what
    ref_isa = (PORTABLE_FLAGS, "portable (the reference of the host build's check)")
    whys, compiled = [], False
    for cand, desc in ((NATIVE_FLAGS, what),
                       (NATIVE_RETRY_FLAGS, what.replace("native (", "native, -mtune=generic (", 1))):
        lib = _library_job(gen_dir, name, (cand, what))[0]
        why = _read_verdict(lib)
        if why is None or (why == "" and not lib.is_file()):
            try:
                (lib, now), (ref, now_ref) = _build_libraries(gen_dir, name, [(cand, what), ref_isa])
            except UsageError as e:     # the host build did not compile: the portable one must
                ref, now_ref = _build_libraries(gen_dir, name, [ref_isa])[0]
                compiled = compiled or now_ref
                whys.append(f"it did not compile ({e})")
                continue
            compiled = compiled or now or now_ref
            why, cacheable = _disagreement(gen_dir, lib, ref)
            if cacheable:
                _write_verdict(lib, why, ref)
            else:                       # no verdict: no host build is used unchecked (the next load probes again)
                lib, now = _build_libraries(gen_dir, name, [ref_isa])[0]
                _warn_fallback(name, why, "portable")
                return lib, compiled or now, f"portable (the host build was not checked: {why})"
        if not why:
            if whys:
                _warn_fallback(name, whys[0], desc)
            return lib, compiled, desc
        whys.append(why)            # (the rejected library stays: another process may be reading it)
    lib, now = _build_libraries(gen_dir, name, [ref_isa])[0]
    desc = f"portable (the host build disagreed with it: {whys[0]}; with -mtune=generic: {whys[1]})"
    _warn_fallback(name, whys[0], "portable")
    return lib, compiled or now, desc


def _warn_fallback(name: str, why: str, used: str) -> None:
    """Say (once per process and model, Python's default warning filter) that the host build was
    not used: the results are right, the compiler was not (or the probe could not run)."""
    import warnings
    warnings.warn(f"{name}: the host build (-march=native) was not used: {why}; using the {used} build "
                  f"(LoadedModel.isa; README 'Runtime and control laws')", RuntimeWarning, stacklevel=4)


# --------------------------------------------------------------------------- the model

@dataclass(frozen=True)
class DeviceInfo:
    index: int          # 1-based device number (as in the parameter names)
    kind: str           # 'gmw' | 'mw' | 'cmg'
    name: str = ""

    @property
    def gimballed(self) -> bool:
        return self.kind in ("gmw", "cmg")

    @property
    def free_spin(self) -> bool:
        return self.kind in ("gmw", "mw")


def _momentum_name(vname: str) -> str:
    """The momentum state conjugate to a velocity (seed eq. 209 ordering, flexmex.derive.model)."""
    if vname.startswith("omega_swr_"):
        return "h_swa_" + vname[len("omega_swr_"):]
    if vname.startswith("omega_"):
        return "h_" + vname[len("omega_"):]
    if vname.startswith("v_"):
        return "p_" + vname[2:]
    if vname.startswith("delta_dot_"):
        return "h_ga_" + vname[len("delta_dot_"):]
    if vname.startswith("mu_"):
        return "h_nu_" + vname[3:]
    raise ValueError(f"no momentum for velocity {vname!r}")


class LoadedModel:
    """A compiled spacecraft model (see module docstring)."""

    def __init__(self, gen_dir: Path, portable: bool | None = None,
                 _library: tuple[Path, str] | None = None):
        self.dir = Path(gen_dir)
        man_path = self.dir / "manifest.json"
        try:
            self.manifest = json.loads(man_path.read_text())
        except (OSError, ValueError) as e:
            raise UsageError(f"{man_path}: cannot read manifest: {e}") from None
        m = self.manifest
        sc = m.get("spacecraft") if isinstance(m.get("spacecraft"), Mapping) else {}
        self.name = str(sc.get("name") or m.get("name") or self.dir.name)
        self.description = str(sc.get("description", ""))
        self.source = sc.get("source") or m.get("source")
        self.states = _names(m.get("states"))
        self.inputs = _names(m.get("inputs"))
        self.param_names = _names(m.get("parameters", m.get("params")))
        self.velocity_names = _names(m.get("velocities"))
        self.output_names = _names(m.get("outputs"))
        self.state_names, self.input_names = self.states, self.inputs
        if _library is None:       # verifies first; a host build only when it agrees with the portable one
            self.library, self.compiled_now, isa = checked_library(self.dir, self.name, m, portable)
        else:                      # the host build's check (checked_library) binds a given library
            (self.library, isa), self.compiled_now = _library, False
        #: 'native (-march=..., host ...)', 'native, -mtune=generic (...)' or 'portable (why)': the
        #: instruction set of the library
        self.isa = isa
        self._lib = ctypes.CDLL(str(self.library))
        self._bind()
        if self.states and len(self.states) != self.nx:
            raise RuntimeError(f"{self.name}: manifest lists {len(self.states)} states, C has {self.nx}")
        self._sidx = {n: i for i, n in enumerate(self.states)}
        self._iidx = {n: i for i, n in enumerate(self.inputs)}
        self._pidx = {n: i for i, n in enumerate(self.param_names)}
        self._vidx = {n: i for i, n in enumerate(self.velocity_names)}
        self._oidx = {n: i for i, n in enumerate(self.output_names)}
        mom = m.get("momenta") or m.get("pbar")
        self.momenta = _names(mom) if mom else [_momentum_name(v) for v in self.velocity_names]
        self._mom_idx = np.array([self._sidx[n] for n in self.momenta], dtype=int)
        self.devices = self._device_info()
        self.n_appendages, self.modes = self._appendage_info()
        self.default_params = np.zeros(self.np)
        self._default_params_fn(self.default_params.ctypes.data_as(_DP))
        if _library is None:
            self._check_defaults()
        self.params = self.default_params.copy()
        self._work = np.zeros(max(self.nwork, 1))
        self._spec_defaults = None
        self._casadi = None

    def _check_defaults(self) -> None:
        """The library's ``<name>_default_params`` against the manifest's defaults (the spacecraft
        file's numbers, written at generation), bit for bit: a library that a compiler built wrong
        (see the host build's check above) is refused, never flown with other parameters."""
        entries = self.manifest.get("parameters")
        if not isinstance(entries, list):
            return
        for i, e in enumerate(entries):
            if not isinstance(e, Mapping) or not isinstance(e.get("default"), (int, float)):
                continue
            want, got = float(e["default"]), float(self.default_params[i])
            if np.float64(want).tobytes() != np.float64(got).tobytes():
                raise ModelError(f"{self.library}: {self.name}_default_params gives {self.param_names[i]} = "
                                 f"{got!r}, but {self.dir / 'manifest.json'} (the spacecraft file) says {want!r}: "
                                 f"the library and the manifest disagree -- the compiler built the library "
                                 f"wrong ({self.isa}; {PORTABLE_ENV}=1 or another CC may build it right), or "
                                 f"manifest.json was edited (run 'flexmex generate')")

    # ---- binding ---------------------------------------------------------------------
    def _bind(self):
        L, n = self._lib, self.name
        dims = (ctypes.c_int * 6)()
        info = L.fx_info                         # runtime/csrc/driver.c, compiled with the model
        info.argtypes = [ctypes.POINTER(ctypes.c_int)]
        info.restype = None
        info(dims)
        self.nx, self.nu, self.np, self.nv, self.ny, self.nwork = (int(d) for d in dims)
        m = self.manifest.get("dimensions", {})
        if any(int(m.get(k, -1)) != v for k, v in (("nx", self.nx), ("nu", self.nu), ("np", self.np),
                                                    ("nv", self.nv), ("ny", self.ny))):
            raise ModelError(f"{self.dir / 'manifest.json'}: dimensions {m} differ from the compiled "
                             f"{self.name}.h (nx {self.nx}, nu {self.nu}, np {self.np}, nv {self.nv}, "
                             f"ny {self.ny}): run 'flexmex generate'")

        def fn(suffix, nargs):
            f = getattr(L, f"{n}_{suffix}")
            f.argtypes = [_DP] * nargs
            f.restype = ctypes.c_int
            return f

        self._rhs = fn("rhs", 5)
        self._phi = fn("phi", 4)
        self._vel = fn("velocities", 4)
        self._energy = fn("energy", 4)
        self._power = fn("power", 5)
        self._outputs = fn("outputs", 4)
        self._default_params_fn = getattr(L, f"{n}_default_params")
        self._default_params_fn.argtypes = [_DP]
        self._default_params_fn.restype = None

    def _device_info(self) -> list[DeviceInfo]:
        devs = []
        j = 1
        while f"I_sw_{j}" in self._pidx:
            if f"omega_swr_{j}" in self._pidx:
                kind = "cmg"
            elif f"delta_lock_{j}" in self._pidx:
                kind = "mw"
            else:
                kind = "gmw"
            devs.append(DeviceInfo(j, kind))
            j += 1
        struct = self.manifest.get("structure")
        named = struct.get("devices") if isinstance(struct, Mapping) else self.manifest.get("devices")
        if isinstance(named, list) and len(named) == len(devs):
            out = []
            for d, e in zip(devs, named):
                if isinstance(e, Mapping):
                    kind = str(e.get("kind", d.kind))
                    if kind != d.kind and not (d.kind == "gmw" and kind not in ("mw", "cmg")):
                        raise RuntimeError(f"{self.name}: manifest says device {d.index} is {kind!r}, "
                                           f"its parameters say {d.kind!r}")
                    out.append(DeviceInfo(d.index, kind, str(e.get("name", ""))))
                else:
                    out.append(DeviceInfo(d.index, d.kind, str(e)))
            devs = out
        return devs

    @property
    def appendage_names(self) -> list[str]:
        struct = self.manifest.get("structure")
        apps = struct.get("appendages") if isinstance(struct, Mapping) else None
        if isinstance(apps, list) and len(apps) == self.n_appendages:
            return [str(a.get("name", f"appendage{k}")) if isinstance(a, Mapping) else str(a)
                    for k, a in enumerate(apps, 1)]
        return [f"appendage{k}" for k in range(1, self.n_appendages + 1)]

    def _appendage_info(self) -> tuple[int, list[int]]:
        modes = []
        k = 1
        while f"l_{k}" in self._pidx:          # every appendage has its length (EI_k: not a stepped one)
            modes.append(sum(1 for s in self.states if s.startswith(f"nu_{k}_")))
            k += 1
        return len(modes), modes

    # ---- names ------------------------------------------------------------------------
    @property
    def names(self) -> dict[str, list[str]]:
        """The manifest's names: states, inputs, params, velocities, outputs (and momenta)."""
        return {"states": list(self.states), "inputs": list(self.inputs), "params": list(self.param_names),
                "velocities": list(self.velocity_names), "outputs": list(self.output_names),
                "momenta": list(self.momenta)}

    def state_index(self, name: str) -> int:
        try:
            return self._sidx[name]
        except KeyError:
            raise UsageError(f"{self.name}: unknown state {name!r}") from None

    def input_index(self, name: str) -> int:
        try:
            return self._iidx[name]
        except KeyError:
            raise UsageError(f"{self.name}: unknown input {name!r}") from None

    def velocity_index(self, name: str) -> int:
        try:
            return self._vidx[name]
        except KeyError:
            raise UsageError(f"{self.name}: unknown velocity {name!r}") from None

    def output_index(self, name: str) -> int:
        try:
            return self._oidx[name]
        except KeyError:
            raise UsageError(f"{self.name}: unknown output {name!r}") from None

    def param_index(self, name: str) -> int:
        try:
            return self._pidx[name]
        except KeyError:
            raise UsageError(f"{self.name}: unknown parameter {name!r} "
                             f"(parameters: {', '.join(self.param_names)})") from None

    @property
    def gimballed(self) -> list[DeviceInfo]:
        return [d for d in self.devices if d.gimballed]

    @property
    def free_spin(self) -> list[DeviceInfo]:
        return [d for d in self.devices if d.free_spin]

    @property
    def cluster_kind(self) -> str:
        kinds = sorted({d.kind for d in self.devices})
        return kinds[0] if len(kinds) == 1 else "mixed" if kinds else "none"

    # ---- parameters ---------------------------------------------------------------------
    def param(self, name: str) -> float:
        return float(self.params[self.param_index(name)])

    def vector_param(self, prefix: str, p=None) -> np.ndarray:
        p = self.params if p is None else p
        return np.array([p[self.param_index(f"{prefix}_{a}")] for a in "xyz"])

    def set_param(self, name: str, value) -> None:
        """Set one parameter (or a 3-vector ``prefix`` such as ``a_g_1``), validated."""
        self.set_params({name: value})

    def set_params(self, values: Mapping[str, object]) -> None:
        """Set several parameters at once, then validate (all or nothing)."""
        p = self.params.copy()
        for name, value in values.items():
            if name in self._pidx:
                p[self._pidx[name]] = _scalar(name, value)
            elif all(f"{name}_{a}" in self._pidx for a in "xyz"):
                vec = np.asarray(value, dtype=float).reshape(-1) if not isinstance(value, str) else None
                if vec is None or vec.size != 3:
                    raise UsageError(f"{self.name}: parameter {name!r} is a 3-vector: give 3 numbers, got {value!r}")
                for a, v in zip("xyz", vec):
                    p[self._pidx[f"{name}_{a}"]] = _scalar(f"{name}_{a}", v)
            else:
                self.param_index(name)          # raises the UsageError
        self.validate_params(p)
        self.params = p

    def reset_params(self) -> None:
        self.params = self.default_params.copy()

    def validate_params(self, p=None) -> None:
        """The physical rules of :mod:`flexmex.derive.rules` (the same functions flexmex.derive.spec applies to
        the spacecraft file) on a parameter vector; raises UsageError naming the parameter(s)
        and the rule.  Includes the mass-centre rule on (m, c, I) when the first moment
        c_x..c_z is a parameter."""
        p = self.params if p is None else np.asarray(p, float)
        nm = self.name
        bad = [name for name, x in zip(self.param_names, p) if rules.finite_problem(x)]
        if bad:
            raise UsageError(f"{nm}: parameters must be finite: {', '.join(bad)}")
        for name, x in zip(self.param_names, p):
            if rules.magnitude_problem(x):
                raise UsageError(f"{nm}: {name}: {rules.magnitude_problem(x)}")

        def g(k):
            return float(p[self._pidx[k]])

        def check(where: str, problem: str | None, hint: str = "") -> None:
            if problem:
                raise UsageError(f"{nm}: {where}: {problem}{hint}")

        has = self._pidx.__contains__
        if has("m"):
            check("m", rules.hub_mass_problem(g("m")))
        if has("I_xx"):
            I = self.hub_inertia(p)
            check(HUB_INERTIA, rules.hub_inertia_problem(I))
            if has("m") and all(has(f"c_{a}") for a in "xyz"):
                check(HUB_FIRST_MOMENT, rules.mass_centre_inertia_problem(g("m"), I, self.vector_param("c", p)),
                      " (set c, m and I together)")
        for d in self.devices:
            j = d.index
            a_s = self.vector_param(f"a_s0_{j}", p)
            a_g = self.vector_param(f"a_g_{j}", p)
            for label, a in ((f"a_s0_{j}", a_s), (f"a_g_{j}", a_g)):
                check(label, rules.unit_vector_problem(a),
                      "; axes are not re-normalised: set all three components")
            check(f"a_g_{j}, a_s0_{j}", rules.spin_gimbal_orthogonal_problem(a_s, a_g))
            for k in rules.ROTOR_INERTIAS:
                check(f"{k}_{j}", rules.nonnegative_problem(g(f"{k}_{j}")))
            check(f"I_sw_{j}", rules.spin_inertia_problem(g(f"I_sw_{j}")))
            check(f"I_gg_{j}", rules.gimbal_inertia_problem(d.kind, g(f"I_gg_{j}"), g(f"I_tw_{j}")))
        for k in range(1, self.n_appendages + 1):
            for q in rules.BEAM_POSITIVE:
                if has(f"{BEAM_PARAM[q]}_{k}"):     # a stepped appendage has rho, EI per section
                    check(f"{BEAM_PARAM[q]}_{k}", rules.positive_problem(g(f"{BEAM_PARAM[q]}_{k}")))
            # issue 10: second plane, stepped sections, tip body
            extra = [f"EI_n_{k}"] + [f"{q}_{k}_{s}" for s in range(1, rules.MAX_SEGMENTS + 1)
                                      for q in ("rho", "EI", "EI_n")]
            for name in extra:
                if has(name):
                    check(name, rules.positive_problem(g(name)))
            if has(f"m_tip_{k}"):
                check(f"m_tip_{k}", rules.tip_mass_problem(g(f"m_tip_{k}")))
                ax = "xyz"
                J = np.array([[g(f"J_tip_{k}_{ax[min(i, j)]}{ax[max(i, j)]}") for j in range(3)] for i in range(3)])
                check(f"J_tip_{k}", rules.tip_inertia_problem(J), " (set the components together)")
            n = self.vector_param(f"n_{k}", p)
            r0 = self.vector_param(f"r0_{k}", p)
            check(f"n_{k}", rules.unit_vector_problem(n, "n"), "; set all three components")
            check(f"r0_{k}, l_{k}", rules.beam_length_problem(r0, g(f"l_{k}")), "; set r0 and l together")
            check(f"n_{k}, r0_{k}", rules.beam_normal_problem(n, r0))

    def hub_inertia(self, p=None) -> np.ndarray:
        """The hub inertia matrix (symmetric, from I_xx, I_xy, I_xz, I_yy, I_yz, I_zz)."""
        p = self.params if p is None else p
        ax = "xyz"
        return np.array([[float(p[self.param_index(f"I_{ax[min(i, j)]}{ax[max(i, j)]}")]) for j in range(3)]
                         for i in range(3)])

    # ---- model functions -----------------------------------------------------------------
    def _vec(self, a, n, what) -> np.ndarray:
        a = np.ascontiguousarray(a, dtype=float).reshape(-1)
        if a.size != n:
            raise UsageError(f"{self.name}: {what} must have {n} entries, got {a.size}")
        return a

    def _p(self, p) -> np.ndarray:
        return self.params if p is None else self._vec(p, self.np, "p")

    def _check(self, rc: int, fn: str) -> None:
        if rc != 0:
            raise ModelError(f"{self.name}_{fn} returned {rc} ({RC_MEANING.get(rc, 'error')})")

    def rhs(self, x, u=None, p=None) -> np.ndarray:
        x = self._vec(x, self.nx, "x")
        u = np.zeros(self.nu) if u is None else self._vec(u, self.nu, "u")
        out = np.empty(self.nx)
        self._check(self._rhs(_ptr(x), _ptr(u), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "rhs")
        return out

    def phi(self, x, p=None) -> np.ndarray:
        x = self._vec(x, self.nx, "x")
        out = np.empty(self.nv * self.nv)
        self._check(self._phi(_ptr(x), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "phi")
        return out.reshape(self.nv, self.nv)

    def velocities(self, x, p=None) -> np.ndarray:
        x = self._vec(x, self.nx, "x")
        out = np.empty(self.nv)
        self._check(self._vel(_ptr(x), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "velocities")
        return out

    def energy(self, x, p=None) -> np.ndarray:
        """[T, V]."""
        x = self._vec(x, self.nx, "x")
        out = np.empty(2)
        self._check(self._energy(_ptr(x), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "energy")
        return out

    def power(self, x, u=None, p=None) -> float:
        x = self._vec(x, self.nx, "x")
        u = np.zeros(self.nu) if u is None else self._vec(u, self.nu, "u")
        out = np.empty(1)
        self._check(self._power(_ptr(x), _ptr(u), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "power")
        return float(out[0])

    def outputs(self, x, p=None) -> np.ndarray:
        x = self._vec(x, self.nx, "x")
        out = np.empty(self.ny)
        self._check(self._outputs(_ptr(x), _ptr(self._p(p)), _ptr(out), _ptr(self._work)), "outputs")
        return out

    def output(self, name: str, x, p=None) -> float:
        return float(self.outputs(x, p)[self.output_index(name)])

    def p0(self, x, p=None) -> np.ndarray:
        """Momenta at zero velocities (pbar = Phi vbar + p0), from the C: p0 = -Phi vbar(pbar = 0)."""
        x0 = self._vec(x, self.nx, "x").copy()
        x0[self._mom_idx] = 0.0
        return -self.phi(x0, p) @ self.velocities(x0, p)

    # ---- building a state ------------------------------------------------------------------
    def _spec(self):
        """The spacecraft file's delta0 and omega_swr per device (1-based index), from the
        manifest's ``initial`` section (written at generation; the file is not re-read)."""
        if self._spec_defaults is None:
            init = self.manifest.get("initial")
            devs = init.get("devices") if isinstance(init, Mapping) else None
            if not isinstance(devs, list):
                raise UsageError(f"{self.dir / 'manifest.json'}: no 'initial' section "
                                 f"(generated by an older flexmex: run 'flexmex generate')")
            self._spec_defaults = {"delta0": {int(d["index"]): float(d["delta0"]) for d in devs},
                                   "omega_swr": {int(d["index"]): float(d["omega_swr"]) for d in devs}}
        return self._spec_defaults

    def default_delta(self) -> np.ndarray:
        d0 = self._spec()["delta0"]
        return np.array([d0.get(d.index, 0.0) for d in self.gimballed])

    def default_omega_swr(self) -> np.ndarray:
        w0 = self._spec()["omega_swr"]
        return np.array([w0.get(d.index, 0.0) for d in self.free_spin])

    def initial_state(self, q=(1.0, 0.0, 0.0, 0.0), omega=(0.0, 0.0, 0.0), v=(0.0, 0.0, 0.0), delta=None,
                      delta_dot=None, omega_swr=None, nu=None, mu=None, p=None,
                      zero_linear_momentum: bool = False) -> np.ndarray:
        """x from physical quantities; momenta pbar = Phi vbar + p0 (seed eq. 209).

        ``delta`` (gimballed devices, rad) defaults to the spacecraft file's delta0,
        ``omega_swr`` (free-spin devices, rad/s) to the file's rotor rate; ``nu``, ``mu``
        (all modes, appendage-major) default to zero.  q is normalised.  With
        ``zero_linear_momentum`` the origin velocity v is solved for instead so that the
        system's linear momentum p is zero (the mass centre at rest).
        """
        p = self._p(p)
        ng, ns = len(self.gimballed), len(self.free_spin)
        nm = sum(self.modes)
        delta = self.default_delta() if delta is None else self._vec(delta, ng, "delta")
        delta_dot = np.zeros(ng) if delta_dot is None else self._vec(delta_dot, ng, "delta_dot")
        omega_swr = self.default_omega_swr() if omega_swr is None else self._vec(omega_swr, ns, "omega_swr")
        nu = np.zeros(nm) if nu is None else self._vec(nu, nm, "nu")
        mu = np.zeros(nm) if mu is None else self._vec(mu, nm, "mu")
        q = self._vec(q, 4, "q")
        nq = float(np.linalg.norm(q))
        if not nq > 0 or not math.isfinite(nq):
            raise UsageError(f"{self.name}: q must be a non-zero finite quaternion, got {q.tolist()}")
        x = np.zeros(self.nx)
        for d, val in zip(self.gimballed, delta):
            x[self._sidx[f"delta_{d.index}"]] = val
        k = 0
        for a, nmodes in enumerate(self.modes, start=1):
            for i in range(1, nmodes + 1):
                x[self._sidx[f"nu_{a}_{i}"]] = nu[k]
                k += 1
        for i in range(4):
            x[self._sidx[f"q_{i}"]] = q[i] / nq
        vbar = np.concatenate([self._vec(omega, 3, "omega"), self._vec(v, 3, "v"), delta_dot, omega_swr, mu])
        x[self._mom_idx] = 0.0
        vbar0 = self.velocities(x, p)              # = -Phi^-1 p0
        Phi = self.phi(x, p)
        if zero_linear_momentum:                   # rows of p (velocity slots 3..5 are v)
            iv = [self._vidx[f"v_{a}"] for a in "xyz"]
            rest = [k for k in range(self.nv) if k not in iv]
            d = vbar - vbar0
            rhs = -(Phi[np.ix_(iv, rest)] @ d[rest]) + Phi[np.ix_(iv, iv)] @ vbar0[iv]
            vbar[iv] = np.linalg.solve(Phi[np.ix_(iv, iv)], rhs)
        x[self._mom_idx] = Phi @ (vbar - vbar0)
        return x

    # ---- CasADi ---------------------------------------------------------------------------------
    def casadi_functions(self, jacobians: bool = True) -> dict:
        """name -> casadi.Function from ``<name>.casadi`` (empty if the file is absent).

        ``rhs_jac_x`` / ``rhs_jac_u`` are stored in the file (CasADi AD at generation); a file
        of an older generation without them gets them rebuilt here (``jacobians``) by CasADi AD
        from the loaded ``rhs``, as flexmex.derive.emit.casadi.load does (that module imports sympy,
        this one does not)."""
        if self._casadi is None:
            path = self.dir / f"{self.name}.casadi"
            if not path.is_file():
                self._casadi = {}
            else:
                import casadi as ca

                fns = ca.FileDeserializer(str(path)).unpack()
                if not isinstance(fns, (list, tuple)):
                    fns = [fns]
                self._casadi = {f.name(): f for f in fns}
        if jacobians and "rhs" in self._casadi and "rhs_jac_x" not in self._casadi:
            import casadi as ca

            rhs = self._casadi["rhs"]
            x, u, p = rhs.sx_in()
            xdot = rhs(x, u, p)
            names = ["x", "u", "p"]
            self._casadi["rhs_jac_x"] = ca.Function("rhs_jac_x", [x, u, p], [ca.densify(ca.jacobian(xdot, x))],
                                                    names, ["A"])
            self._casadi["rhs_jac_u"] = ca.Function("rhs_jac_u", [x, u, p], [ca.densify(ca.jacobian(xdot, u))],
                                                    names, ["B"])
        return self._casadi

    def __repr__(self) -> str:
        return (f"LoadedModel({self.name!r}, nx={self.nx}, nu={self.nu}, np={self.np}, nv={self.nv}, "
                f"ny={self.ny}, library={self.library.name})")


def _scalar(name: str, value) -> float:
    if isinstance(value, bool):
        raise UsageError(f"parameter {name!r}: value must be a number, not a boolean")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise UsageError(f"parameter {name!r}: value {value!r} is not a number") from None
    if not math.isfinite(v):
        raise UsageError(f"parameter {name!r}: value must be finite, got {value!r}")
    return v


def _ptr(a: np.ndarray):
    return a.ctypes.data_as(_DP)


def load(name_or_dir, portable: bool | None = None) -> LoadedModel:
    """The compiled model of a spacecraft name (``generated/<name>``) or a generated directory.

    The shared library is compiled at most once per content hash (and cached on disk); a
    second :func:`load` in the same process returns a new LoadedModel (own parameters) bound
    to the same library.  ``portable=True`` (or ``$FLEXMEX_PORTABLE``) forces the portable
    build; the default builds for the host's instruction set (:func:`isa_build`).
    """
    d = find(name_or_dir)
    return LoadedModel(d, portable)
