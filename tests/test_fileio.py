"""The shared atomic writer."""

from __future__ import annotations

import os
import time

import pytest

from signtrans.errors import OutputError
from signtrans.fileio import write_atomic


def test_writes_text_and_bytes_with_umask_permissions(tmp_path):
    p = write_atomic(tmp_path / "a.txt", "čau\n")
    assert p.read_bytes() == "čau\n".encode()
    write_atomic(p, b"\x00\x01")
    assert p.read_bytes() == b"\x00\x01"
    umask = os.umask(0)
    os.umask(umask)
    assert p.stat().st_mode & 0o777 == 0o666 & ~umask
    assert sorted(x.name for x in tmp_path.iterdir()) == ["a.txt"]


def test_failure_keeps_the_old_file_and_leaves_nothing(tmp_path):
    old = tmp_path / "keep.txt"
    old.write_text("old")
    (tmp_path / "dir").mkdir()
    with pytest.raises(OutputError, match="dir: cannot write"):
        write_atomic(tmp_path / "dir", "x")  # renaming a file over a directory fails
    with pytest.raises(OutputError, match="cannot write"):
        write_atomic(tmp_path / "missing" / "x.txt", "x")
    assert old.read_text() == "old"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["dir", "keep.txt"]


def test_interrupt_leaves_no_temporary_file(tmp_path, monkeypatch):
    def interrupted(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(tmp_path / "a.txt", "x")
    assert list(tmp_path.iterdir()) == []


# -- temporary names, locks and leftovers ---------------------------------------------------


@pytest.mark.parametrize("name", ["a" * 251 + ".srt", "ž" * 123 + ".xaf", "b" * 255])
def test_the_longest_legal_name_can_be_written(tmp_path, name):
    # The temporary name used to add 30 characters: ENAMETOOLONG for any name over 225.
    assert len(os.fsencode(name)) <= 255
    target = write_atomic(tmp_path / name, "x")
    assert target.read_text() == "x"
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]


def test_temp_names_are_short_hidden_and_keep_the_extension(tmp_path):
    from signtrans.fileio import TEMP_MARK, temp_name

    t = temp_name(tmp_path / ("ž" * 127 + ".mp4"))
    assert t.parent == tmp_path
    assert t.name.startswith(".ž") and t.name.endswith(TEMP_MARK + ".mp4")
    assert len(os.fsencode(t.name)) <= 255
    t.name.encode("utf-8")  # cut on a whole character, not in the middle of one


def test_a_name_longer_than_the_file_system_allows_is_refused(tmp_path):
    from signtrans.fileio import check_name_length

    check_name_length(tmp_path / ("a" * 255))
    with pytest.raises(OutputError, match=r"file name is too long \(256 bytes"):
        check_name_length(tmp_path / ("a" * 256), "the target")


def _leftover(directory, name, age):
    p = directory / name
    p.write_bytes(b"left by a killed run")
    os.utime(p, (time.time() - age, time.time() - age))
    return p


def test_only_unlocked_still_leftovers_of_ours_are_removed(tmp_path):
    import fcntl

    from signtrans.fileio import remove_stale_temporaries

    old = _leftover(tmp_path, ".a.1a2b3c4d.partial.mp4", 60)
    fresh = _leftover(tmp_path, ".b.1a2b3c4d.partial.mp4", 0)  # may be about to be locked
    held = _leftover(tmp_path, ".c.1a2b3c4d.partial.png", 3600)
    other = _leftover(tmp_path, ".d.notatoken.partial.mp4", 3600)  # not our name
    mine = _leftover(tmp_path, "e.1a2b3c4d.partial.mp4", 3600)  # not hidden: a user's file
    frames = tmp_path / ".0000.5e6f7a8b.partial"
    frames.mkdir()
    _leftover(frames, "0000.png", 60)
    os.utime(frames, (time.time() - 60, time.time() - 60))
    link = tmp_path / ".f.1a2b3c4d.partial.mp4"
    link.symlink_to(mine)
    fd = os.open(held, os.O_RDONLY)
    fcntl.flock(fd, fcntl.LOCK_EX)  # a live writer (another open file: the lock conflicts)
    try:
        assert remove_stale_temporaries(tmp_path, force=True) == 2
    finally:
        os.close(fd)
    assert not old.exists() and not frames.exists()
    assert fresh.exists() and held.exists() and other.exists() and mine.exists()
    assert link.is_symlink()


def test_a_folder_with_anything_but_plain_files_is_not_removed(tmp_path):
    from signtrans.fileio import remove_stale_temporaries

    odd = tmp_path / ".0000.5e6f7a8b.partial"
    (odd / "sub").mkdir(parents=True)
    os.utime(odd, (time.time() - 60, time.time() - 60))
    assert remove_stale_temporaries(tmp_path, force=True) == 0
    assert (odd / "sub").is_dir()


def test_atomic_file_syncs_before_the_rename(tmp_path, monkeypatch):
    from signtrans.fileio import atomic_file

    order = []
    real_fsync, real_replace = os.fsync, os.replace
    monkeypatch.setattr(os, "fsync", lambda fd: (order.append("fsync"), real_fsync(fd)))
    monkeypatch.setattr(os, "replace", lambda a, b: (order.append("replace"), real_replace(a, b)))
    with atomic_file(tmp_path / "a.bin") as out:
        out.write(b"data")
    assert order == ["fsync", "replace"]
    assert (tmp_path / "a.bin").read_bytes() == b"data"


def test_a_file_being_written_never_looks_finished_to_a_glob(tmp_path):
    # The model cache trims "*.npz" by age and size: a temporary "....partial.npz" of another
    # process would be counted, and deleted, as an entry.
    from signtrans.fileio import atomic_file

    with atomic_file(tmp_path / "skeleton-1234.npz") as out:
        out.write(b"x")
        assert [p.suffix for p in tmp_path.iterdir()] == [".partial"]
        assert list(tmp_path.glob("*.npz")) == []


def test_a_dead_writers_temporaries_of_one_target_are_removed_at_once(tmp_path):
    """What a batch does when it sees a worker killed: that target's unlocked temporaries go,
    however recent; a live writer's (locked) and another target's stay."""
    from signtrans.fileio import TempFile, remove_temporaries_of, temp_name

    target = tmp_path / ("v" * 240 + ".mp4")  # a long name: the temporaries' is shortened
    dead_sink = temp_name(target)
    dead_atomic = temp_name(target, suffix="")
    for p in (dead_sink, dead_atomic):
        p.write_bytes(b"half a video")
    other = temp_name(tmp_path / "other.mp4")
    other.write_bytes(b"x")
    live = TempFile(target)
    try:
        assert remove_temporaries_of(target) == 2
        assert not dead_sink.exists() and not dead_atomic.exists()
        assert live.path.exists() and other.exists()
    finally:
        live.discard()


def test_an_interrupt_while_a_temporary_is_being_created_leaves_nothing(tmp_path, monkeypatch):
    """SIGTERM used to land between a writer's temporary file appearing and the block that
    would abort it (the search for stale leftovers runs there): the file stayed (CI run)."""
    import signtrans.fileio as fileio

    def interrupted(_directory, **_):
        raise KeyboardInterrupt

    monkeypatch.setattr(fileio, "remove_stale_temporaries", interrupted)
    for make in (fileio.TempFile, fileio.TempDir):
        with pytest.raises(KeyboardInterrupt):
            make(tmp_path / "a.mp4")
    assert list(tmp_path.iterdir()) == []


def test_the_command_line_discards_what_an_interrupt_left_open(tmp_path):
    """Whatever temporaries are still open when the process stops on an interrupt (created,
    but the ``with`` block that aborts them not entered yet) are removed."""
    import signtrans.fileio as fileio

    kept = fileio.TempFile(tmp_path / "a.mp4")
    folder = fileio.TempDir(tmp_path / "f%04d.png")
    assert fileio.discard_live_temporaries() >= 2
    assert list(tmp_path.iterdir()) == [] and kept.fd is None and folder.fd is None
    done = fileio.TempFile(tmp_path / "b.srt")
    done.commit()
    assert fileio.discard_live_temporaries() == 0
    assert [p.name for p in tmp_path.iterdir()] == ["b.srt"]
