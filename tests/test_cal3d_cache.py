"""The parse cache of XML model files: exact, atomic, never trusted blindly, optional."""

from __future__ import annotations

import os
import shutil
from dataclasses import fields, is_dataclass
from pathlib import Path

import numpy as np
import pytest

from signtrans.character import cal3d
from signtrans.character.cal3d import cache, xml
from signtrans.errors import ModelError

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "cal3d"
ANNA = ROOT / "models" / "anna" / "anna.cfg"

CHAIN = [("chain.xsf", "skeleton"), ("chain.xmf", "mesh"), ("wave.xaf", "animation"),
         ("skin.xrf", "material")]


@pytest.fixture
def cache_home(tmp_path, monkeypatch) -> Path:
    """A private, enabled cache that takes files of any size; returns the cal3d directory."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    monkeypatch.setattr(cache, "MIN_SOURCE_BYTES", 0)
    return tmp_path / "xdg" / "signtrans" / "cal3d"


def assert_identical(a, b, where="") -> None:
    """Same types, same values, and arrays with the same dtype, shape and bytes."""
    assert type(a) is type(b), where
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, where
        assert a.tobytes() == b.tobytes(), where
    elif is_dataclass(a):
        for f in fields(a):
            assert_identical(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, tuple):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_identical(x, y, f"{where}[{i}]")
    elif isinstance(a, float):
        assert a.hex() == b.hex(), where
    else:
        assert a == b, where


def reader(kind: str):
    return getattr(cal3d, f"read_{kind}")


def parse(kind: str, path):
    return getattr(xml, f"read_{kind}_xml")(path)


def forbid_parse(monkeypatch) -> None:
    def fail(*args):
        raise AssertionError("parsed although the cache holds the file")

    monkeypatch.setattr(cache, "_parse", fail)


def entries(directory: Path) -> list[Path]:
    return sorted(directory.glob("*.npz")) if directory.exists() else []


@pytest.mark.parametrize("name,kind", CHAIN)
def test_chain_parts_come_back_bit_identical(cache_home, monkeypatch, name, kind):
    expected = parse(kind, DATA / name)
    assert_identical(reader(kind)(DATA / name), expected)
    assert len(entries(cache_home)) == 1
    forbid_parse(monkeypatch)
    assert_identical(reader(kind)(DATA / name), expected)


def test_chain_model_cached_equals_uncached(cache_home, monkeypatch):
    monkeypatch.setenv("SIGNTRANS_NO_CACHE", "1")
    expected = cal3d.load_model(DATA / "chain.cfg")
    assert entries(cache_home) == []
    monkeypatch.delenv("SIGNTRANS_NO_CACHE")
    cal3d.load_model(DATA / "chain.cfg")
    forbid_parse(monkeypatch)
    assert_identical(cal3d.load_model(DATA / "chain.cfg"), expected)


@pytest.mark.skipif(not ANNA.exists(), reason="the bundled avatar is not in this checkout")
def test_avatar_cached_is_bit_identical(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    mesh_file = cal3d.read_cfg(ANNA).meshes[0]
    expected = xml.read_mesh_xml(mesh_file)
    cal3d.load_model(ANNA)  # parses and stores at the real size threshold
    forbid_parse_of = {os.fspath(mesh_file)}
    real_parse = cache._parse

    def parse_small_only(kind, path, data):
        assert os.fspath(path) not in forbid_parse_of, "the avatar mesh was parsed again"
        return real_parse(kind, path, data)

    monkeypatch.setattr(cache, "_parse", parse_small_only)
    model = cal3d.load_model(ANNA)
    assert_identical(model.meshes[0], expected)
    assert len(mesh_file.read_bytes()) >= cache.MIN_SOURCE_BYTES


def test_same_bytes_under_another_name_share_the_entry(cache_home, tmp_path, monkeypatch):
    cal3d.read_mesh(DATA / "chain.xmf")
    copy = tmp_path / "sleeve.XMF"
    shutil.copyfile(DATA / "chain.xmf", copy)
    forbid_parse(monkeypatch)
    mesh = cal3d.read_mesh(copy)
    assert mesh.name == "sleeve"
    assert len(entries(cache_home)) == 1


def test_small_files_are_not_cached_at_the_default_threshold(cache_home, monkeypatch):
    monkeypatch.setattr(cache, "MIN_SOURCE_BYTES", 8 * 1024)
    cal3d.read_material(DATA / "skin.xrf")
    assert entries(cache_home) == []


def test_a_changed_file_is_parsed_again_even_with_the_same_size_and_mtime(cache_home, tmp_path):
    path = tmp_path / "m.xmf"
    shutil.copyfile(DATA / "chain.xmf", path)
    st = path.stat()
    cal3d.read_mesh(path)
    text = path.read_text()
    bad = text.replace("<POS>", "<POS>x", 1)[:-1]  # one character longer, so trim one newline
    assert len(bad) == len(text) and bad != text
    path.write_text(bad)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    with pytest.raises(ModelError) as cached:
        cal3d.read_mesh(path)
    with pytest.raises(ModelError) as direct:
        xml.read_mesh_xml(path)
    assert str(cached.value) == str(direct.value)
    assert "not a number" in str(cached.value)


def test_a_bad_file_is_never_stored(cache_home, tmp_path):
    path = tmp_path / "s.xsf"
    path.write_text((DATA / "chain.xsf").read_text().replace("</SKELETON>", ""))
    with pytest.raises(ModelError):
        cal3d.read_skeleton(path)
    assert entries(cache_home) == []


def test_missing_file_error_is_unchanged(cache_home, tmp_path):
    with pytest.raises(ModelError) as cached:
        cal3d.read_mesh(tmp_path / "none.xmf")
    with pytest.raises(ModelError) as direct:
        xml.read_mesh_xml(tmp_path / "none.xmf")
    assert str(cached.value) == str(direct.value)


def _damage(entry: Path, how: str) -> None:
    data = bytearray(entry.read_bytes())
    if how == "truncated":
        entry.write_bytes(bytes(data[: len(data) // 2]))
    elif how == "empty":
        entry.write_bytes(b"")
    elif how == "garbage":
        entry.write_bytes(os.urandom(len(data)))
    elif how == "flipped":
        # inside the float64 buffer: only the zip CRC can tell
        at = data.index(b"b0.npy") + 200
        data[at] ^= 0x10
        entry.write_bytes(bytes(data))
    elif how == "directory":
        entry.unlink()
        entry.mkdir()


@pytest.mark.parametrize("how", ["truncated", "empty", "garbage", "flipped"])
def test_damaged_entry_is_ignored_and_rebuilt(cache_home, monkeypatch, how):
    expected = parse("mesh", DATA / "chain.xmf")
    cal3d.read_mesh(DATA / "chain.xmf")
    (entry,) = entries(cache_home)
    good = entry.read_bytes()
    _damage(entry, how)
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), expected)
    assert entry.read_bytes() == good  # rewritten
    forbid_parse(monkeypatch)
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), expected)


def test_a_directory_in_place_of_the_entry_is_harmless(cache_home):
    expected = parse("mesh", DATA / "chain.xmf")
    cal3d.read_mesh(DATA / "chain.xmf")
    (entry,) = entries(cache_home)
    _damage(entry, "directory")
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), expected)


def test_no_flipped_byte_anywhere_gives_wrong_data(cache_home):
    expected = parse("skeleton", DATA / "chain.xsf")
    cal3d.read_skeleton(DATA / "chain.xsf")
    (entry,) = entries(cache_home)
    key = entry.stem.split("-", 1)[1]
    good = entry.read_bytes()
    loaded = 0
    for at in range(len(good)):
        data = bytearray(good)
        data[at] ^= 0x41
        entry.write_bytes(bytes(data))
        obj = cache._load(entry, "skeleton", key)
        if obj is not None:
            assert_identical(obj, expected, f"byte {at}")
            loaded += 1
    # a flip in zip bookkeeping no reader uses is harmless; most flips must be noticed
    assert loaded < len(good) // 4
    for size in range(0, len(good), 37):
        entry.write_bytes(good[:size])
        assert cache._load(entry, "skeleton", key) is None


def test_an_entry_for_other_bytes_is_not_used(cache_home):
    cal3d.read_mesh(DATA / "chain.xmf")
    (mesh_entry,) = entries(cache_home)
    key = mesh_entry.stem.split("-", 1)[1]
    assert cache._load(mesh_entry, "mesh", key) is not None
    assert cache._load(mesh_entry, "mesh", "0" * 32) is None
    assert cache._load(mesh_entry, "skeleton", key) is None
    # an entry of another file, renamed to this file's key, is refused by its recorded key
    cal3d.read_skeleton(DATA / "chain.xsf")
    skel_entry = next(p for p in entries(cache_home) if p.name.startswith("skeleton-"))
    fake = cache_home / f"skeleton-{'1' * 32}.npz"
    shutil.copyfile(skel_entry, fake)
    assert cache._load(fake, "skeleton", "1" * 32) is None


def test_entries_hold_no_pickles_and_only_numbers(cache_home):
    for name, kind in CHAIN:
        reader(kind)(DATA / name)
    for entry in entries(cache_home):
        with np.load(entry, allow_pickle=False) as npz:
            for member in npz.files:
                assert npz[member].dtype.kind in "biuf"


def test_unwritable_cache_directory_falls_back_silently(tmp_path, monkeypatch, capfd):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache directory should be")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    monkeypatch.setattr(cache, "MIN_SOURCE_BYTES", 0)
    expected = parse("mesh", DATA / "chain.xmf")
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), expected)
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), expected)
    assert capfd.readouterr() == ("", "")
    assert blocker.read_text().startswith("a file")


def test_no_home_directory_falls_back_silently(monkeypatch, capfd):
    def no_home():
        raise RuntimeError("Could not determine home directory.")

    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    monkeypatch.setattr(Path, "home", staticmethod(no_home))
    monkeypatch.setattr(cache, "MIN_SOURCE_BYTES", 0)
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), parse("mesh", DATA / "chain.xmf"))
    assert capfd.readouterr() == ("", "")


def test_failed_write_leaves_nothing_behind(cache_home, monkeypatch):
    def refuse(*args):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(cache.os, "replace", refuse)
    assert_identical(cal3d.read_mesh(DATA / "chain.xmf"), parse("mesh", DATA / "chain.xmf"))
    assert list(cache_home.iterdir()) == []


def test_written_atomically_without_temporaries(cache_home):
    for name, kind in CHAIN:
        reader(kind)(DATA / name)
    assert sorted(p.suffix for p in cache_home.iterdir()) == [".npz"] * len(CHAIN)


@pytest.mark.parametrize("value,used", [("1", False), ("yes", False), ("0", True), ("", True)])
def test_signtrans_no_cache(cache_home, monkeypatch, value, used):
    cal3d.read_mesh(DATA / "chain.xmf")  # an entry exists
    (entry,) = entries(cache_home)
    entry.unlink()
    monkeypatch.setenv("SIGNTRANS_NO_CACHE", value)
    cal3d.read_mesh(DATA / "chain.xmf")
    assert entry.exists() == used  # neither written ...
    if not used:
        cal3d.read_mesh(DATA / "chain.xmf")
        monkeypatch.delenv("SIGNTRANS_NO_CACHE")
        cal3d.read_mesh(DATA / "chain.xmf")
        (entry,) = entries(cache_home)
        calls = []
        real = cache._parse
        monkeypatch.setattr(cache, "_parse", lambda *a: calls.append(a) or real(*a))
        monkeypatch.setenv("SIGNTRANS_NO_CACHE", value)
        cal3d.read_mesh(DATA / "chain.xmf")
        assert len(calls) == 1  # ... nor read


def test_cache_directory_follows_xdg(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache.cache_directory() == tmp_path / "signtrans" / "cal3d"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert cache.cache_directory() == Path.home() / ".cache" / "signtrans" / "cal3d"


def test_trimmed_least_recently_used_first(cache_home, monkeypatch):
    files = {kind: DATA / name for name, kind in CHAIN}
    for kind, path in files.items():
        reader(kind)(path)
    found = entries(cache_home)
    for age, p in enumerate(found):
        os.utime(p, (1_000_000 + age, 1_000_000 + age))
    monkeypatch.setattr(cache, "MAX_CACHE_BYTES", sum(p.stat().st_size for p in found) - 1)
    first, second, last = found[0], found[1], found[-1]
    reader(first.name.split("-")[0])(files[first.name.split("-")[0]])  # a hit: now recent
    last.unlink()
    reader(last.name.split("-")[0])(files[last.name.split("-")[0]])  # stored again: trims
    remaining = entries(cache_home)
    assert first in remaining and last in remaining
    assert second not in remaining and len(remaining) == len(found) - 1


def test_another_signtrans_version_or_parser_does_not_reuse_entries(cache_home, monkeypatch):
    import signtrans

    cal3d.read_mesh(DATA / "chain.xmf")
    calls = []
    real = cache._parse
    monkeypatch.setattr(cache, "_parse", lambda *a: calls.append(a) or real(*a))
    cache._code_digest.cache_clear()
    monkeypatch.setattr(signtrans, "__version__", "99.0")
    try:
        cal3d.read_mesh(DATA / "chain.xmf")
        assert len(calls) == 1
        cache._code_digest.cache_clear()
        monkeypatch.setattr(cache, "_SOURCES", cache._SOURCES[:-1])  # a different parser
        cal3d.read_mesh(DATA / "chain.xmf")
        assert len(calls) == 2
    finally:
        cache._code_digest.cache_clear()
    assert len(entries(cache_home)) == 3
