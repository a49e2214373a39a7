"""The templates' bytecode cache (flexmex.derive.emit.c.template_cache): templates are compiled once
per source, a changed template is compiled again, and a damaged or unwritable cache only costs time."""
from __future__ import annotations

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
    entries = sorted((tmp_path / "cache" / "templates").iterdir())
    assert len(entries) == 1                       # compiled once, stored
    stored = entries[0].read_bytes()
    _render(tdir, "A 1\n")                         # from the cache
    assert entries[0].read_bytes() == stored
    (tdir / "t.j2").write_text("B {{ x }}\n")      # same name and path, new source
    _render(tdir, "B 1\n")
    assert entries[0].read_bytes() != stored       # the entry was replaced
    _render(tdir, "B 1\n")


def test_a_damaged_entry_is_compiled_again(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "cache"))
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    _render(tdir, "A 1\n")
    (entry,) = (tmp_path / "cache" / "templates").iterdir()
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
    assert not list((tmp_path / "cache" / "templates").iterdir())


def test_no_cache_when_the_directory_cannot_be_made(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("")
    monkeypatch.setenv("FLEXMEX_CACHE", str(tmp_path / "file"))
    assert c_emit.template_cache() is None
    tdir = tmp_path / "tpl"
    tdir.mkdir()
    (tdir / "t.j2").write_text("A {{ x }}\n")
    assert equations_md.environment(tdir).get_template("t.j2").render(x=1) == "A 1\n"
