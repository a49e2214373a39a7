"""Spacecraft files -> ``<out>/<name>/`` (C, CasADi, manifest, equations), atomically.

``generate`` first renders every spacecraft into a temporary sibling directory
``<out>/.<name>.tmp-*`` (all of them, before touching any committed output), then swaps each
into place: on Linux with ``renameat2(RENAME_EXCHANGE)`` -- one atomic step, the old
directory is never missing -- elsewhere by renaming the old directory aside, renaming the
new one in and deleting the old one (restored if the second rename fails).  A failed or
interrupted run therefore leaves the previous files intact (at worst a stray hidden
``.<name>.tmp-*`` / ``.<name>.old-*`` directory).

Nothing of the user's is replaced: before anything is rendered, ``<out>`` must be a writable
directory (or creatable) outside any generated model directory, and every ``<out>/<name>/``
that exists must be flexmex output -- a ``manifest.json`` of ours, and nothing in it but that
manifest, the files it lists and the files the new generation writes
(:func:`flexmex.derive.outdirs.model_dir_problem`); otherwise :class:`GenerateError` (the CLI: one
line, exit 2) and nothing is touched.  The staging directories carry the generating
process's id (``.<name>.tmp-<pid>-*``, ``.<name>.old-<pid>-*``); a run removes those that an
interrupted run left behind (its process gone; an ``.old-`` one is moved back if ``<name>/``
is missing), never one holding files generation does not write.

``check_up_to_date`` renders into a temporary directory and compares byte for byte.

Output is machine independent: the spacecraft's path is written relative to the repository
(``configs/hubble.toml``), nothing depends on time, host, hash seed or absolute paths.
"""
from __future__ import annotations

import ctypes
import errno
import gc
import os
import re
import shutil
import tempfile
from pathlib import Path

from .. import integrity
from ..outdirs import model_dir_problem, read_manifest, target_problem
from . import c as c_emit
from . import casadi as casadi_emit
from . import equations_md
from . import manifest

REPO = Path(__file__).resolve().parents[2]
CONFIG_DIR = REPO / "configs"

MANIFEST = integrity.MANIFEST


class GenerateError(RuntimeError):
    pass


def source_path(path) -> str:
    """The spacecraft file's path as written into the outputs: relative to the repository
    (POSIX separators), else relative to the working directory, else the bare file name."""
    p = Path(path).resolve()
    for base in (REPO, Path.cwd().resolve()):
        try:
            return p.relative_to(base).as_posix()
        except ValueError:
            continue
    return p.name


def default_configs() -> list[Path]:
    return sorted(CONFIG_DIR.glob("*.toml"))


# ----------------------------------------------------------------------------- rendering

def render(model, source: str, sha256: str) -> dict[str, bytes]:
    """All files of one spacecraft: name -> bytes (manifest last, it hashes the others)."""
    files: dict[str, bytes] = {}
    cm = casadi_emit.build(model)
    files[f"{model.name}.casadi"] = casadi_emit.serialize(cm.functions)
    c_files = c_emit.emit(model, source, sha256)
    expected = set(c_emit.file_names(model.name))
    if not isinstance(c_files, dict) or set(c_files) != expected:
        raise GenerateError(f"C emitter returned {sorted(c_files) if isinstance(c_files, dict) else c_files!r}, "
                            f"expected {sorted(expected)}")
    files.update(c_files)
    files.update(equations_md.emit(model, source, sha256))
    for k, v in files.items():
        if not isinstance(v, bytes):
            raise GenerateError(f"{k}: emitter returned {type(v).__name__}, expected bytes")
    man = manifest.build(model, source, sha256, files=files, casadi_functions=cm.functions)
    files[MANIFEST] = manifest.render(man)
    return files


def output_names(name: str) -> set[str]:
    """The files :func:`render` writes for spacecraft ``name``."""
    return {f"{name}.h", f"{name}.c", f"{name}.casadi", "equations.md", MANIFEST}


def render_config(path, modes: int | None = None, allow_large: bool = False) -> tuple[str, dict[str, bytes]]:
    from ..model import derive
    from ..spec import load_spacecraft

    # the collector paused for the derivation and every emitter, as for the C build
    # (c_emit.gc_paused): reference counting frees their objects; the collector finds little
    with c_emit.gc_paused():
        sc = load_spacecraft(path, modes_override=modes, allow_large=allow_large)
        model = derive(sc)
        return sc.name, render(model, source_path(path), sc.sha256)


# ----------------------------------------------------------------------------- writing

def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _write_tree(dest: Path, files: dict[str, bytes]) -> None:
    for name, data in sorted(files.items()):
        if "/" in name or "\\" in name or name.startswith("."):
            raise GenerateError(f"bad output file name {name!r}")
        with open(dest / name, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
    os.chmod(dest, 0o755)
    _fsync_dir(dest)


_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths (Linux renameat2); False if unsupported here."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EXDEV):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _swap_in(tmp: Path, dest: Path) -> None:
    """Make ``tmp`` be ``dest``; the previous ``dest`` (if any) is removed."""
    if dest.is_symlink() or (dest.exists() and not dest.is_dir()):
        raise GenerateError(f"{dest} exists and is not a directory")
    if not dest.exists():
        os.rename(tmp, dest)
        return
    if _exchange(tmp, dest):
        shutil.rmtree(tmp)              # tmp now holds the previous output
        return
    old = Path(tempfile.mkdtemp(prefix=f".{dest.name}.old-{os.getpid()}-", dir=dest.parent))
    os.rmdir(old)
    os.rename(dest, old)
    try:
        os.rename(tmp, dest)
    except BaseException:
        os.rename(old, dest)
        raise
    shutil.rmtree(old)


def preflight(names, out_dir) -> None:
    """Raise GenerateError unless generating ``names`` into ``out_dir`` loses nothing (see the
    module docstring); touches nothing."""
    out = Path(out_dir)
    prob = target_problem(out, "--out")
    if prob:
        raise GenerateError(prob)
    for name in names:
        prob = model_dir_problem(out / name, output_names(name))
        if prob:
            raise GenerateError(prob)


def spacecraft_names(config_paths, modes=None, allow_large: bool = False) -> list[str]:
    """The spacecraft names of the files (read and validated, not derived); the files that
    cannot be read are skipped (rendering reports them)."""
    from ..spec import SpecError, load_spacecraft

    names = []
    for p in config_paths or default_configs():
        try:
            names.append(load_spacecraft(p, modes_override=modes, allow_large=allow_large).name)
        except SpecError:
            break
    return names


def _load_all(config_paths, modes, allow_large=False, out_dir=None):
    paths = [Path(p) for p in (config_paths or default_configs())]
    if out_dir is not None:                       # refuse before the (slow) derivation
        preflight(spacecraft_names(paths, modes, allow_large), out_dir)
    rendered: list[tuple[str, dict[str, bytes]]] = []
    seen: dict[str, Path] = {}
    for k, p in enumerate(paths):
        if k and not gc.isenabled():
            gc.collect()       # the previous spacecraft's cyclic garbage (closures over memos), which
            #                    a generate with the collector off (cli) would otherwise keep to the end
        name, files = render_config(p, modes, allow_large=True) if allow_large else render_config(p, modes)
        if name in seen:
            raise GenerateError(f"{p}: spacecraft name {name!r} already used by {seen[name]}")
        seen[name] = p
        rendered.append((name, files))
    return rendered


_LEFTOVER = re.compile(r"^\.(?P<name>[a-z][a-z0-9_]*)\.(?P<kind>tmp|old)-(?:(?P<pid>\d+)-)?[A-Za-z0-9_]+$")


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:                      # EPERM: it exists, owned by someone else
        return True
    return True


def clean_leftovers(out_dir) -> list[Path]:
    """Remove the staging directories an interrupted generate left in ``out_dir`` (see the
    module docstring); returns what was removed or restored."""
    out = Path(out_dir)
    done: list[Path] = []
    try:
        entries = sorted(os.listdir(out))
    except OSError:
        return done
    for e in entries:
        m = _LEFTOVER.match(e)
        d = out / e
        if not m or d.is_symlink() or not d.is_dir():
            continue
        if m["pid"] and _alive(int(m["pid"])):
            continue                      # a generate running now
        name = m["name"]
        man = read_manifest(d)
        listed = man.get("files") if man else None
        allowed = output_names(name) | {k for k in (listed if isinstance(listed, dict) else ()) if isinstance(k, str)}
        try:
            inside = os.listdir(d)
        except OSError:
            continue
        if any(x not in allowed or not (d / x).is_file() or (d / x).is_symlink() for x in inside):
            continue                      # not only generated files: not ours to delete
        dest = out / name
        if m["kind"] == "old" and not os.path.lexists(dest) and man is not None:
            os.rename(d, dest)            # the previous output, renamed aside when the run stopped
        else:
            shutil.rmtree(d, ignore_errors=True)
        done.append(d)
    return done


def write(rendered, out_dir) -> list[Path]:
    """Write already rendered outputs (name, files) into ``out_dir`` atomically per spacecraft."""
    out = Path(out_dir)
    prob = target_problem(out, "--out")
    if prob:
        raise GenerateError(prob)
    for name, files in rendered:                  # again, just before replacing anything
        prob = model_dir_problem(out / name, set(files))
        if prob:
            raise GenerateError(prob)
    out.mkdir(parents=True, exist_ok=True)
    clean_leftovers(out)
    staged: list[tuple[Path, Path]] = []
    written: list[Path] = []
    try:
        for name, files in rendered:
            tmp = Path(tempfile.mkdtemp(prefix=f".{name}.tmp-{os.getpid()}-", dir=out))
            staged.append((tmp, out / name))
            _write_tree(tmp, files)
        for tmp, dest in staged:
            _swap_in(tmp, dest)
            written += [dest / f for f in sorted(os.listdir(dest))]
        _fsync_dir(out)
    finally:
        for tmp, _ in staged:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
    return written


def generate(config_paths, out_dir="generated", modes: int | None = None, allow_large: bool = False) -> list[Path]:
    """Generate ``<out_dir>/<name>/`` for every spacecraft file (all files of the repo's
    configs/ when ``config_paths`` is empty); returns the files written.

    Every spacecraft is rendered before any output directory is replaced, so an error in
    one leaves all previous outputs untouched; a directory that is not flexmex output is
    refused before anything is rendered (GenerateError).  ``allow_large`` lifts the size
    limits of :mod:`flexmex.derive.rules`.
    """
    return write(_load_all(config_paths, modes, allow_large, out_dir=out_dir), out_dir)


def check_up_to_date(config_paths, out_dir="generated", modes: int | None = None,
                     allow_large: bool = False) -> list[Path]:
    """Regenerate into a temporary directory and compare byte for byte with ``out_dir``.

    Returns the stale files as paths under ``out_dir``: differing, missing from
    ``out_dir``, or present there but no longer generated.  Empty when up to date.
    """
    return check(config_paths, out_dir, modes, allow_large)[0]


def check(config_paths, out_dir="generated", modes: int | None = None,
          allow_large: bool = False) -> tuple[list[Path], list[str]]:
    """``(stale, corrupt)``: the stale files of :func:`check_up_to_date`, and one line per
    code file of an existing ``out_dir/<name>/`` that is not the file its own manifest
    describes (edited or truncated since generation) -- :func:`flexmex.derive.integrity.problems`,
    the verification the runtime's loader applies."""
    out = Path(out_dir)
    stale: list[Path] = []
    corrupt: list[str] = []
    with tempfile.TemporaryDirectory(prefix="flexmex-check-") as tmpd:
        tmp = Path(tmpd)
        rendered = _load_all(config_paths, modes, allow_large)
        write(rendered, tmp)
        for name, _ in rendered:
            new_dir, old_dir = tmp / name, out / name
            new = set(os.listdir(new_dir))
            old = set(os.listdir(old_dir)) if old_dir.is_dir() else set()
            if MANIFEST in old:
                corrupt += integrity.problems(old_dir)
            for f in sorted(new | old):
                if f not in new or f not in old:
                    stale.append(old_dir / f)
                elif (new_dir / f).read_bytes() != (old_dir / f).read_bytes():
                    stale.append(old_dir / f)
    return stale, corrupt
