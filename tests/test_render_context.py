"""The one GL context creator: Mesa's shader cache is switched off where it would crash."""

from __future__ import annotations

import os

import pytest

from signtrans.render import context
from signtrans.render.context import (
    MESA_INDEX_BYTES,
    MESA_MIN_FREE_BYTES,
    mesa_cache_dir,
    mesa_cache_problem,
)


def test_mesa_cache_dir_is_found_as_mesa_finds_it(tmp_path):
    assert mesa_cache_dir({"XDG_CACHE_HOME": "/x"}) == context.Path("/x/mesa_shader_cache")
    assert mesa_cache_dir({"XDG_CACHE_HOME": "/x", "MESA_SHADER_CACHE_DIR": "/m"}) \
        == context.Path("/m/mesa_shader_cache")
    assert mesa_cache_dir({"MESA_GLSL_CACHE_DIR": "/g"}) == context.Path("/g/mesa_shader_cache")
    assert mesa_cache_dir({"XDG_CACHE_HOME": "/x", "MESA_DISK_CACHE_SINGLE_FILE": "1"}) \
        == context.Path("/x/mesa_shader_cache_sf")
    home = mesa_cache_dir({})
    assert home is not None and home.parts[-2:] == (".cache", "mesa_shader_cache")


def _free(monkeypatch, free):
    monkeypatch.setattr(context, "free_bytes", lambda folder: free)


def test_a_full_or_unwritable_cache_folder_switches_mesa_off(tmp_path, monkeypatch):
    env = {"XDG_CACHE_HOME": str(tmp_path)}
    _free(monkeypatch, 10**12)
    assert mesa_cache_problem(env) is None
    _free(monkeypatch, 0)
    assert "0 KiB free" in mesa_cache_problem(env)
    _free(monkeypatch, MESA_INDEX_BYTES + MESA_MIN_FREE_BYTES - 1)  # the index would not fit
    assert mesa_cache_problem(env) is not None
    _free(monkeypatch, None)
    assert "cannot be written" in mesa_cache_problem(env)
    for off in ("MESA_SHADER_CACHE_DISABLE", "MESA_GLSL_CACHE_DISABLE"):
        assert mesa_cache_problem({**env, off: "true"}) is None  # the user's choice stands


def test_only_the_unallocated_part_of_an_existing_index_needs_room(tmp_path, monkeypatch):
    env = {"XDG_CACHE_HOME": str(tmp_path)}
    index = tmp_path / "mesa_shader_cache" / "index"
    index.parent.mkdir()
    with open(index, "wb") as f:  # sparse, as Mesa's ftruncate leaves it
        f.truncate(MESA_INDEX_BYTES)
    _free(monkeypatch, MESA_MIN_FREE_BYTES)
    if os.stat(index).st_blocks * 512 < MESA_INDEX_BYTES:
        assert mesa_cache_problem(env) is not None
    index.write_bytes(b"\1" * MESA_INDEX_BYTES)  # every page on disk
    assert mesa_cache_problem(env) is None


def test_free_bytes_of_a_folder_still_to_be_made(tmp_path):
    from signtrans.cache import free_bytes

    assert free_bytes(tmp_path / "a" / "b") == free_bytes(tmp_path) > 0
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert free_bytes(blocker / "cache") is None


def test_the_context_gets_mesa_switched_off_and_the_environment_back(monkeypatch, caplog):
    moderngl = pytest.importorskip("moderngl")
    seen = []

    def fake_create_context(**kwargs):
        seen.append(os.environ.get("MESA_SHADER_CACHE_DISABLE"))
        return "ctx"

    monkeypatch.setattr(moderngl, "create_context", fake_create_context)
    monkeypatch.setattr(context, "mesa_cache_problem", lambda: "only 0 KiB free under /full")
    monkeypatch.delenv("MESA_SHADER_CACHE_DISABLE", raising=False)
    with caplog.at_level("WARNING", logger="signtrans.cache"):
        assert context.create_context() == "ctx"
    assert seen == ["true"]
    assert "MESA_SHADER_CACHE_DISABLE" not in os.environ
    assert any("Mesa's shader cache is off" in r.getMessage() for r in caplog.records)
