"""One-way data flow, checked on the import graph (AST, every module of derive/ and runtime/).

* the derivation and the emitters never read the transcription of the print (flexmex.derive.seed);
* the transcription never reads the derivation (it is the print, nothing else);
* nothing reads the check but the CLI, the main job and the tests;
* the runtime does not import sympy or the derivation (a simulation runs on generated code).
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def _module_name(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(["flexmex", *parts])       # the import name: derive/ is flexmex.derive


def _imports(path: Path) -> set[str]:
    """Absolute names of every module imported anywhere in the file (also inside functions)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    pkg = _module_name(path).split(".")
    if path.name != "__init__.py":
        pkg = pkg[:-1]
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg[: len(pkg) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.add(mod)
            out.update(f"{mod}.{a.name}" for a in node.names)
    return out


MODULES = {_module_name(p): p for d in ("derive", "runtime") for p in sorted((REPO / d).rglob("*.py"))}


def _hits(module: str, forbidden: str) -> list[str]:
    return sorted(i for i in _imports(MODULES[module]) if i == forbidden or i.startswith(forbidden + "."))


def test_the_graph_is_not_empty():
    # every parametrized rule below has modules to check (a filter that matches nothing is a test
    # that cannot fail)
    assert sum(m.startswith("flexmex.runtime.") for m in MODULES) > 20
    assert sum(m.startswith("flexmex.derive.") for m in MODULES) > 20
    assert "flexmex.derive.model" in MODULES and "flexmex.derive.seed.ch3" in MODULES and "flexmex.runtime.sim" in MODULES
    assert "flexmex.derive.modes" in _imports(MODULES["flexmex.derive.energy"])      # the parser sees relative imports


@pytest.mark.parametrize("module", sorted(m for m in MODULES if not m.startswith(("flexmex.derive.seed", "flexmex.derive.check"))))
def test_derivation_emitters_runtime_never_read_the_print(module):
    assert not _hits(module, "flexmex.derive.seed"), module


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("flexmex.derive.seed")))
def test_the_print_reads_nothing_of_flexmex(module):
    own = [i for i in _imports(MODULES[module]) if i.startswith(("flexmex.derive", "flexmex.runtime", "derive", "runtime"))
           and not i.startswith("flexmex.derive.seed")]
    assert not own, (module, own)


@pytest.mark.parametrize("module", sorted(m for m in MODULES if not m.startswith("flexmex.derive.check")))
def test_only_cli_and_mainjob_read_the_check(module):
    if module in ("flexmex.runtime.cli", "flexmex.runtime.mainjob"):
        return
    assert not _hits(module, "flexmex.derive.check"), module


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("flexmex.runtime")
                                          and m not in ("flexmex.runtime.cli", "flexmex.runtime.mainjob")))
def test_runtime_needs_no_sympy_nor_the_derivation(module):
    assert not _hits(module, "sympy"), module
    for part in ("flexmex.derive.model", "flexmex.derive.energy", "flexmex.derive.numeric", "flexmex.derive.emit"):
        assert not _hits(module, part), (module, part)


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("flexmex.derive")))
def test_the_derivation_never_imports_the_runtime(module):
    """Data flows one way: spacecraft file -> derive -> generated -> runtime."""
    assert not _hits(module, "flexmex.runtime"), module


@pytest.mark.parametrize("module", sorted(m for m in MODULES if m.startswith("flexmex.runtime")
                                          and not m.startswith("flexmex.runtime.reproduction")
                                          and m not in ("flexmex.runtime.cli", "flexmex.runtime.mainjob")))
def test_the_general_runtime_can_be_read_without_the_reproduction(module):
    assert not _hits(module, "flexmex.runtime.reproduction"), module


def _flexmex_graph() -> dict[str, set[str]]:
    """module -> the flexmex modules it imports (anywhere in the file), names resolved to modules."""
    g = {}
    for m, p in MODULES.items():
        deps = set()
        for i in _imports(p):
            while i and i not in MODULES:
                i = i.rpartition(".")[0]
            if i and i != m:
                deps.add(i)
        g[m] = deps
    return g


def test_no_import_cycles():
    """No two modules import each other, directly or round a longer circle (imports inside
    functions count: they are circles too, only deferred).  A package imports its own
    __init__ implicitly, which is not a circle."""
    g = _flexmex_graph()
    for m in g:
        g[m] = {d for d in g[m] if not m.startswith(d + ".")}
    state: dict[str, int] = {}
    cycles = []

    def visit(m, stack):
        state[m] = 1
        for d in sorted(g[m]):
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d])
            elif d not in state:
                visit(d, stack + [d])
        state[m] = 2

    for m in sorted(g):
        if m not in state:
            visit(m, [m])
    assert not cycles, cycles


def test_the_cycle_test_can_fail(monkeypatch):
    fake = {"a": {"b"}, "b": {"a"}}
    monkeypatch.setattr(__import__(__name__), "_flexmex_graph", lambda: {k: set(v) for k, v in fake.items()})
    with pytest.raises(AssertionError):
        test_no_import_cycles()


@pytest.mark.parametrize("module", sorted(MODULES))
def test_one_import_name(module):
    """Every project import goes through the one package ``flexmex`` (issue 9): a bare ``derive`` or
    ``runtime`` import would load a second copy of a module from a checkout and fail in a wheel."""
    bad = sorted(i for i in _imports(MODULES[module]) if i.split(".")[0] in ("derive", "runtime"))
    assert not bad, (module, bad)


def test_tests_and_benchmarks_use_the_one_import_name():
    offenders = []
    for d in ("tests", "benchmarks", "examples", "scripts"):
        for p in sorted((REPO / d).rglob("*.py")):
            for node in ast.walk(ast.parse(p.read_text(), filename=str(p))):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                    [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else []
                offenders += [f"{p.relative_to(REPO)}: {n}" for n in names if n.split(".")[0] in ("derive", "runtime")]
    assert not offenders, offenders
