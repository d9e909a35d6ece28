"""The shared atomic writer."""

from __future__ import annotations

import os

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
