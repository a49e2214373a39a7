"""The templates' bytecode cache (flexmex.derive.emit.c.template_cache): templates are compiled once
per source, a changed template is compiled again, and a damaged or unwritable cache only costs time."""
from __future__ import annotations

import jinja2

from flexmex.derive.emit import c as c_emit
from flexmex.derive.emit import equations_md


def _render(tdir, text_expected):
    env = equations_md.environment(tdir)
    assert env.bytecode_cache is not None
    assert env.get_template("t.j2").render(x=1) == text_expected


def test_a_changed_template_is_compiled_again(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    _render(tdir, "A 1\n")
    entries = sorted((tmp_path / "cache" / "templates").rglob("*.jinja"))
    assert len(entries) == 1                       # compiled once, stored
    stored = entries[0].read_bytes()
    compiled = []
    real = jinja2.Environment.compile
    monkeypatch.setattr(jinja2.Environment, "compile", lambda self, *a, **k: compiled.append(a) or real(self, *a, **k))
    _render(tdir, "A 1\n")                         # from the cache: not compiled
    assert compiled == []
    assert entries[0].read_bytes() == stored
    (tdir / "t.j2").write_text("B {{ x }}\n")      # same name and path, new source
    _render(tdir, "B 1\n")
    assert len(compiled) == 1                      # compiled again
    assert entries[0].read_bytes() != stored       # the entry was replaced
    _render(tdir, "B 1\n")


def test_a_damaged_entry_is_compiled_again(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    _render(tdir, "A 1\n")
    (entry,) = (tmp_path / "cache" / "templates").rglob("*.jinja")
    good = entry.read_bytes()
    entry.write_bytes(good[: len(good) // 2])      # truncated: magic and checksum fine, code cut
    _render(tdir, "A 1\n")
    assert entry.read_bytes() == good


def test_an_unwritable_cache_only_costs_time(tmp_path, monkeypatch):
    import jinja2.bccache

    def refuse(*a, **k):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(jinja2.bccache.tempfile, "NamedTemporaryFile", refuse)
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    _render(tdir, "A 1\n")
    assert not list((tmp_path / "cache" / "templates").rglob("*.jinja"))


def test_no_cache_when_the_directory_cannot_be_made(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("")
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "file"))
    assert c_emit.template_cache(equations_md.environment()) is None
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    assert equations_md.environment(tdir).get_template("t.j2").render(x=1) == "A 1\n"


def test_other_syntax_options_do_not_share_entries(tmp_path, monkeypatch):
    """trim_blocks changes the compiled code but not jinja2's own key: a warm cache made by one
    environment must not serve another's (a stale template, found in review)."""
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("{% if true %}\nA\n{% endif %}\nB")

    def render(trim):
        env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(tdir)), trim_blocks=trim)
        env.bytecode_cache = c_emit.template_cache(env)
        return env.get_template("t.j2").render()
    assert render(True) == "A\nB"
    assert render(False) == "\nA\n\nB"
    assert render(True) == "A\nB"
    assert len(list((tmp_path / "cache" / "templates").iterdir())) == 2
