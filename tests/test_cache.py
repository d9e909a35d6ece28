"""Caches on a disk that cannot take them: skipped, reported under --verbose, never a crash."""

from __future__ import annotations

import os
import shutil
import subprocess

import pytest

from signtrans import cache, cli

#: Runs inside a private mount namespace (the mount disappears with it): a 256 KiB tmpfs,
#: filled to the last byte, is the cache folder of one render.
_ON_A_FULL_DISK = """
set -e
mount -t tmpfs -o size=256k tmpfs "$FULL"
echo mounted >&2
mkdir "$FULL/cache"
dd if=/dev/zero of="$FULL/filler" bs=4k 2>/dev/null || true
export XDG_CACHE_HOME="$FULL/cache"
exec "$@"
"""


def _namespace() -> list[str] | None:
    exe = shutil.which("unshare")
    if exe is None:
        return None
    return [exe, "--mount"] if os.geteuid() == 0 else [exe, "--user", "--map-root-user",
                                                        "--mount"]


@pytest.mark.slow
@pytest.mark.gl
def test_a_full_cache_disk_renders_and_warns_instead_of_sigbus(signtrans_exe, tmp_path):
    # Mesa 22.3 memory-maps its shader cache index, grown with ftruncate: on a full disk the
    # first write into it was SIGBUS (exit 135) before the render started.
    prefix = _namespace()
    if prefix is None:
        pytest.skip("needs unshare(1) to mount a private tmpfs")
    full = tmp_path / "full"
    full.mkdir()
    out = tmp_path / "ahoj.mp4"
    env = {**os.environ, "FULL": str(full)}
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    r = subprocess.run(prefix + ["sh", "-c", _ON_A_FULL_DISK, "sh", *signtrans_exe, "ahoj",
                                 "-o", str(out), "--size", "64x48", "-v"],
                       env=env, capture_output=True, text=True, timeout=300)
    if "mounted" not in r.stderr:
        pytest.skip(f"cannot mount a tmpfs in a private namespace here: {r.stderr.strip()}")
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 0
    warnings = [line for line in r.stderr.splitlines() if line.startswith("Warning: ")]
    assert any("Mesa's shader cache is off" in w for w in warnings), r.stderr
    assert any("cannot write the lemma index (No space left on device)" in w
               for w in warnings), r.stderr
    assert any("cannot write the model cache (No space left on device)" in w
               for w in warnings), r.stderr
    assert "Error" not in r.stderr


def test_skipped_caches_show_only_under_verbose(capsys, monkeypatch):
    def translate(argv):
        cache.report_skipped(f"cache test {len(argv)}")
        return cli.EXIT_OK

    monkeypatch.setattr(cli, "_cmd_translate", translate)
    monkeypatch.setattr(cache, "_reported", set())
    assert cli.main(["ahoj"]) == 0
    assert capsys.readouterr().err == ""  # a warning nobody asked for is not printed
    monkeypatch.setattr(cache, "_reported", set())
    assert cli.main(["-v", "ahoj"]) == 0
    assert capsys.readouterr().err == "Warning: cache test 2\n"
    monkeypatch.setattr(cache, "_reported", set())
    assert cli.main(["-v", "x"]) == 0  # one handler per call: not printed twice
    assert capsys.readouterr().err == "Warning: cache test 2\n"


def test_each_skipped_cache_is_reported_once(caplog):
    with caplog.at_level("WARNING", logger=cache.LOGGER):
        for _ in range(3):
            cache.report_skipped("the same folder, three models")
    assert [r.getMessage() for r in caplog.records] == ["the same folder, three models"]


def test_trim_removes_the_least_recently_used_beyond_the_size_and_stale_temporaries(tmp_path):
    import time

    files = []
    for age in range(4):
        p = tmp_path / f"entry-{age}.npz"
        p.write_bytes(b"x" * 100)
        os.utime(p, (1_000_000 + age, 1_000_000 + age))
        files.append(p)
    # what atomic_file leaves when its writer is killed, an hour old and a fresh one
    stale = tmp_path / ".entry-9.npz.1a2b3c4d.partial"
    stale.write_bytes(b"x")
    old = time.time() - 2 * 3600
    os.utime(stale, (old, old))
    fresh = tmp_path / ".entry-8.npz.5e6f7a8b.partial"
    fresh.write_bytes(b"x")
    other = tmp_path / "notes.txt"
    other.write_bytes(b"x" * 1000)
    keep = files[0]  # the oldest, but just written: never trimmed
    cache.trim(tmp_path, keep, 250)
    assert [p.exists() for p in files] == [True, False, False, True]
    assert not stale.exists() and fresh.exists() and other.exists()


# The motion memo and the parsed-avatar cache each hashed their sources with a copy of the same
# loop; both keys now come from cache.source_digest: the header, each file's path and bytes
def test_source_digest_follows_the_header_the_bytes_and_the_names_of_its_sources(tmp_path):
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "a.py").write_text("a = 1\n")
    (tmp_path / "pkg" / "b.py").write_text("b = 2\n")
    (tmp_path / "top.py").write_text("t = 3\n")
    root = tmp_path / "pkg"
    base = cache.source_digest("v1", root, ["*.py", "../top.py"])
    assert base == cache.source_digest("v1", root, ["*.py", "../top.py"])
    assert base != cache.source_digest("v2", root, ["*.py", "../top.py"])
    (tmp_path / "top.py").write_text("t = 4\n")
    assert base != cache.source_digest("v1", root, ["*.py", "../top.py"])
    (tmp_path / "top.py").write_text("t = 3\n")
    (root / "b.py").rename(root / "c.py")  # same bytes under another name
    assert base != cache.source_digest("v1", root, ["*.py", "../top.py"])
    with pytest.raises(FileNotFoundError, match="gone.py: no cache source"):
        cache.source_digest("v1", root, ["gone.py"])
