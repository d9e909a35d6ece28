"""Fault injection for every writer: a full disk, a failing sync, SIGKILL and SIGINT.

Each case shows the same three things: the failure is reported (an ``OutputError`` naming the
file, or a non-zero exit), the previous file is byte-identical, and no temporary file is left
behind (after a SIGKILL: once a later run has cleaned the leftover).

The full-disk cases run on a real 2 MB tmpfs mounted for the test (root only); where mounting
is not permitted they skip with the reason, and the OSError-shim cases below them, which make
the sync before every rename (or our own write call) fail, still run everywhere.
"""

from __future__ import annotations

import errno
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from signtrans.errors import OutputError
from signtrans.output.sink import TEMP_MARK

ROOT = Path(__file__).resolve().parents[1]
W, H = 128, 96


def noise(n: int, seed: int = 0, w: int = W, h: int = H) -> list[np.ndarray]:
    """Frames that no codec can compress much, so that a few of them fill a small disk."""
    rng = np.random.default_rng(seed)
    return [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for _ in range(n)]


def snapshot(directory: Path) -> dict[str, bytes | None]:
    """Every entry under ``directory`` (hidden ones too): file contents, ``None`` for folders."""
    out: dict[str, bytes | None] = {}
    for p in sorted(directory.rglob("*")):
        out[str(p.relative_to(directory))] = None if p.is_dir() else p.read_bytes()
    return out


class Disk:
    """A mounted tmpfs of 2 MB and a filler file that leaves a chosen number of bytes free."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.filler = root / "filler"

    def free(self) -> int:
        st = os.statvfs(self.root)
        return st.f_bavail * st.f_frsize

    def fill(self, leave: int = 0) -> None:
        """Take all free space but ``leave`` bytes (0: to the last block)."""
        with open(self.filler, "ab") as f:
            chunk = b"\0" * 65536
            while self.free() > leave:
                try:
                    f.write(chunk[: max(min(len(chunk), self.free() - leave), 1)])
                    f.flush()
                except OSError as e:
                    assert e.errno == errno.ENOSPC
                    break

    def contents(self) -> dict[str, bytes | None]:
        """What the disk holds besides the filler."""
        return {k: v for k, v in snapshot(self.root).items() if k != "filler"}


def _umount(path: Path) -> None:
    for args in (["umount", str(path)], ["umount", "-l", str(path)]):
        if subprocess.run(args, capture_output=True).returncode == 0:
            return


@pytest.fixture
def disk(tmp_path):
    """A 2 MB tmpfs, unmounted afterwards whatever the test did."""
    root = tmp_path / "disk"
    root.mkdir()
    why = None
    if not hasattr(os, "geteuid") or os.geteuid() != 0 or shutil.which("mount") is None:
        why = "not running as root"
    else:
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(root)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            why = r.stderr.strip() or f"mount exited {r.returncode}"
    if why:
        pytest.skip(f"cannot mount a small tmpfs here ({why}); the OSError-shim tests still run")
    try:
        yield Disk(root)
    finally:
        _umount(root)


def _previous(disk_root: Path, target: str) -> None:
    """Put a 'previous run' where ``target`` will write (a few frames for a sequence)."""
    path = disk_root / target
    path.parent.mkdir(parents=True, exist_ok=True)
    if "%" in path.name:
        for i in range(3):
            (path.parent / (path.name % i)).write_bytes(f"previous frame {i}".encode())
    else:
        path.write_bytes(b"previous " + path.name.encode())


SINK_TARGETS = ["seq/%04d.png", "seq/%04d.jpg", "seq/%04d.tif", "seq/%04d.exr", "a.gif",
                "a.mp4", "a.webm", "a.mkv", "a.mov"]


def _write_sink(target: str, n: int = 60) -> None:
    from signtrans.output import open_sink

    with open_sink(target, fps=25, width=W, height=H) as sink:
        for f in noise(n):
            sink.write(f)


# -- a full disk --------------------------------------------------------------------------


@pytest.mark.parametrize("leave", [0, 100_000], ids=["full", "100KB-free"])
@pytest.mark.parametrize("target", SINK_TARGETS)
def test_full_disk_sink(disk, target, leave):
    _previous(disk.root, target)
    before = disk.contents()
    disk.fill(leave)
    with pytest.raises(OutputError, match="No space left on device") as err:
        _write_sink(str(disk.root / target))
    named = str(disk.root / target) if "%" not in target else str(disk.root / "seq" / "00")
    assert named in str(err.value)
    assert disk.contents() == before


@pytest.mark.parametrize("name", ["s.png", "s.jpg", "s.tif", "s.exr"])
def test_full_disk_still(disk, name):
    from signtrans.output import write_still

    _previous(disk.root, name)
    before = disk.contents()
    disk.fill(20_000)
    big = noise(1, w=640, h=480)[0]  # ~900 KB of noise: no format packs it into 20 KB
    with pytest.raises(OutputError, match=f"{name}: cannot write .No space left"):
        write_still(big, disk.root / name)
    assert disk.contents() == before


@pytest.mark.parametrize("stream_format", ["y4m", "matroska"])
def test_full_disk_stream(disk, stream_format):
    """``-o - > file`` on a full disk: the stream cannot be taken back, but it is reported."""
    from signtrans.output import open_sink

    disk.fill(50_000)
    with open(disk.root / "out", "wb") as stdout:
        with pytest.raises(OutputError, match="-: cannot write the stream .No space left"):
            with open_sink("-", fps=25, width=W, height=H, stdout=stdout,
                           stream_format=stream_format) as sink:
                for f in noise(40):
                    sink.write(f)
        try:
            stdout.close()
        except OSError:
            pass  # what is still buffered cannot be written either


def _cues(n: int):
    from signtrans.motion import Cue

    return [Cue(i * 0.5, i * 0.5 + 0.4, f"slovo{i}") for i in range(n)]


def _synthetic_timeline():
    from motion_support import clip, flex, keyframe, sign, synthetic_skeleton

    from signtrans.motion import Timeline

    sk = synthetic_skeleton()
    wave = clip("MAVAT", keyframe(0, PZapesti=flex("PZapesti", 30)),
                keyframe(400, PZapesti=flex("PZapesti", -30)))
    return Timeline.build([(sign("MAVAT", "mávat"), [wave])] * 2, sk), sk


def _side_writers():
    """``name → write(path)`` for every writer of whole files besides the frame sinks."""
    from signtrans.character import cal3d
    from signtrans.fileio import atomic_file, write_atomic
    from signtrans.output.subtitles import write_srt, write_vtt

    data = ROOT / "tests" / "data" / "cal3d"

    def xaf(path):
        from signtrans.motion import export_xaf

        timeline, skeleton = _synthetic_timeline()
        export_xaf(timeline, skeleton, path)

    def cal3d_part(read, write, source):
        return lambda path: write(read(data / source), path)

    def model(path):
        m = cal3d.load_model(data / "chain.cfg")
        cal3d.write_model(m, path.parent)

    def raw(path):
        with atomic_file(path) as out:
            out.write(os.urandom(300_000))

    return {
        "a.srt": lambda p: write_srt(_cues(3000), p),
        "a.vtt": lambda p: write_vtt(_cues(3000), p),
        "a.xaf": xaf,
        "a.xsf": cal3d_part(cal3d.read_skeleton, cal3d.write_skeleton, "chain.xsf"),
        "a.csf": cal3d_part(cal3d.read_skeleton, cal3d.write_skeleton, "chain.xsf"),
        "a.xmf": cal3d_part(cal3d.read_mesh, cal3d.write_mesh, "chain.xmf"),
        "a.cmf": cal3d_part(cal3d.read_mesh, cal3d.write_mesh, "chain.xmf"),
        "a.xrf": cal3d_part(cal3d.read_material, cal3d.write_material, "skin.xrf"),
        "a.crf": cal3d_part(cal3d.read_material, cal3d.write_material, "skin.xrf"),
        "a.xaf-cal3d": cal3d_part(cal3d.read_animation, cal3d.write_animation, "wave.xaf"),
        "a.caf": cal3d_part(cal3d.read_animation, cal3d.write_animation, "wave.xaf"),
        "a.cfg": lambda p: cal3d.write_cfg(p, "a.xsf", ["a.xmf"] * 20000, [], []),
        "model/chain.cfg": model,
        "a.bin": lambda p: write_atomic(p, os.urandom(300_000)),
        "b.bin": raw,
    }


SIDE_FILES = list(_side_writers())


def _side_path(root: Path, name: str) -> Path:
    return root / name.replace("-cal3d", "")


@pytest.mark.parametrize("name", SIDE_FILES)
def test_full_disk_side_files(disk, name):
    path = _side_path(disk.root, name)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"previous")
    before = disk.contents()
    disk.fill(0)
    with pytest.raises((OutputError, OSError)) as err:
        _side_writers()[name](path)
    assert isinstance(err.value, OutputError) or name == "b.bin"  # atomic_file raises OSError
    if isinstance(err.value, OutputError):
        assert str(disk.root) in str(err.value) and "No space left" in str(err.value)
    assert disk.contents() == before


def test_full_disk_model_cache_is_skipped_not_broken(disk, monkeypatch):
    """The parsed-model cache is optional: a full disk leaves no entry and no temporary
    file, and the model is still read."""
    from signtrans.character.cal3d import cache, read_skeleton

    monkeypatch.setenv("XDG_CACHE_HOME", str(disk.root))
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    src = ROOT / "models" / "anna" / "anna.xsf"
    assert src.stat().st_size >= cache.MIN_SOURCE_BYTES
    (disk.root / "signtrans" / "cal3d").mkdir(parents=True)
    before = disk.contents()
    disk.fill(0)
    skeleton = cache.cached_read("skeleton", src)
    assert skeleton.names == read_skeleton(src).names
    assert disk.contents() == before


def test_full_disk_lemma_index(disk):
    from signtrans.text.lemmatize import build_index

    (disk.root / "lemmas.idx").write_bytes(b"previous")
    before = disk.contents()
    disk.fill(0)
    with pytest.raises(OSError, match="No space left"):
        build_index(disk.root / "lemmas.idx", {f"slovo{i}": f"slovo{i % 7}" for i in range(50_000)})
    assert disk.contents() == before


# -- the same, with an OSError shim (runs without mounting anything) -----------------------


def _failing_fsync(fd):
    raise OSError(errno.EIO, "Input/output error")


@pytest.mark.parametrize("target", SINK_TARGETS)
def test_failing_sync_sink(tmp_path, monkeypatch, target):
    _previous(tmp_path, target)
    before = snapshot(tmp_path)
    monkeypatch.setattr(os, "fsync", _failing_fsync)
    with pytest.raises(OutputError, match="Input/output error"):
        _write_sink(str(tmp_path / target), n=5)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("target", ["seq/%04d.png", "seq/%04d.jpg", "a.gif"])
def test_failing_write_call_sink(tmp_path, monkeypatch, target):
    """Our own write of the encoded bytes fails part-way (the shim of a full disk)."""
    _previous(tmp_path, target)
    before = snapshot(tmp_path)
    real_write = os.write
    device = tmp_path.stat().st_dev
    budget = [20_000]

    def filling_write(fd, data):
        st = os.fstat(fd)
        if st.st_dev == device and fd > 2:
            n = min(len(data), budget[0])
            if n == 0:
                raise OSError(errno.ENOSPC, "No space left on device")
            budget[0] -= n
            return real_write(fd, memoryview(data)[:n])
        return real_write(fd, data)

    monkeypatch.setattr(os, "write", filling_write)
    with pytest.raises(OutputError, match="No space left on device"):
        _write_sink(str(tmp_path / target), n=20)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("name", ["s.png", "s.jpg", "s.tif", "s.exr"])
def test_failing_sync_still(tmp_path, monkeypatch, name):
    from signtrans.output import write_still

    _previous(tmp_path, name)
    before = snapshot(tmp_path)
    monkeypatch.setattr(os, "fsync", _failing_fsync)
    with pytest.raises(OutputError, match=f"{name}: cannot write .Input/output error"):
        write_still(noise(1)[0], tmp_path / name)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("name", SIDE_FILES)
def test_failing_sync_side_files(tmp_path, monkeypatch, name):
    path = _side_path(tmp_path, name)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"previous")
    writer = _side_writers()[name]
    before = snapshot(tmp_path)
    monkeypatch.setattr(os, "fsync", _failing_fsync)
    with pytest.raises((OutputError, OSError), match="Input/output error"):
        writer(path)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("stream_format", ["y4m", "matroska"])
def test_failing_stream_write(stream_format):
    import io

    from signtrans.output import open_sink

    class FullFile(io.RawIOBase):
        def writable(self):
            return True

        def write(self, data):
            raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OutputError, match="-: cannot write the stream .No space left"):
        with open_sink("-", fps=25, width=W, height=H, stdout=FullFile(),
                       stream_format=stream_format) as sink:
            for f in noise(10):
                sink.write(f)


# -- SIGKILL and SIGINT in the middle of a write ------------------------------------------

_WRITER = textwrap.dedent(
    """
    import sys, time, numpy as np
    target = sys.argv[1]
    if target.endswith(".bin"):
        from signtrans.fileio import atomic_file
        with atomic_file(target) as out:
            out.write(b"x" * 100000)
            out.flush()
            print("writing", flush=True)
            time.sleep(60)
    else:
        from signtrans.output import open_sink
        with open_sink(target, fps=25, width=64, height=48) as s:
            f = np.zeros((48, 64, 3), np.uint8)
            for i in range(100000):
                f[..., 0] = i % 256
                s.write(f)
                if i == 20:
                    print("writing", flush=True)
    """
)

# A subprocess each (a second or two): the quick ones always, the rest with the slow tests.
KILL_TARGETS = ["seq/%04d.png", "a.bin"] + [
    pytest.param(t, marks=pytest.mark.slow) for t in ("a.mp4", "a.webm", "a.gif", "seq/%04d.exr")
]


def _env() -> dict[str, str]:
    """This checkout's code first, for the subprocesses."""
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))


def _start_writer(target: Path) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", _WRITER, str(target)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, cwd=ROOT, env=_env())
    line = proc.stdout.readline()
    if line != b"writing\n":
        proc.kill()
        pytest.fail(f"the writer did not start: {proc.communicate()[1].decode()}")
    time.sleep(0.2)
    return proc


def _temporaries(directory: Path) -> list[Path]:
    return [p for p in directory.iterdir() if TEMP_MARK in p.name]


@pytest.mark.parametrize("target", KILL_TARGETS)
def test_sigint_mid_write_leaves_nothing(tmp_path, target):
    _previous(tmp_path, target)
    before = snapshot(tmp_path)
    proc = _start_writer(tmp_path / target)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode != 0, err
    assert b"KeyboardInterrupt" in err
    assert snapshot(tmp_path) == before


_LATER_RUN = textwrap.dedent(
    """
    import sys, numpy as np
    target = sys.argv[1]
    if target.endswith(".bin"):
        from signtrans.fileio import write_atomic
        write_atomic(target, b"the later run")
    else:
        from signtrans.output import open_sink
        with open_sink(target, fps=25, width=64, height=48) as s:
            for i in range(3):
                s.write(np.full((48, 64, 3), i, np.uint8))
    """
)


@pytest.mark.parametrize("target", KILL_TARGETS)
def test_sigkill_mid_write_is_cleaned_by_a_later_run(tmp_path, target):
    _previous(tmp_path, target)
    before = snapshot(tmp_path)
    directory = (tmp_path / target).parent
    proc = _start_writer(tmp_path / target)
    proc.kill()
    proc.communicate(timeout=60)
    assert proc.returncode == -signal.SIGKILL
    left = _temporaries(directory)
    assert left, "the killed writer left no temporary file: nothing was tested"
    assert {k: v for k, v in snapshot(tmp_path).items()
            if not any(p.name in k for p in left)} == before
    # The next run in the folder removes the leftover, once it has been still for a moment
    # (what protects a live writer is its lock, not the age; see the next test).
    for p in left:
        os.utime(p, (time.time() - 60, time.time() - 60))
    r = subprocess.run([sys.executable, "-c", _LATER_RUN, str(tmp_path / target)],
                       capture_output=True, text=True, cwd=ROOT, env=_env(), timeout=120)
    assert r.returncode == 0, r.stderr
    assert _temporaries(directory) == []
    assert sorted(snapshot(tmp_path)) == sorted(before)  # the same names, new contents


def test_a_live_writers_temporary_is_never_cleaned(tmp_path):
    from signtrans.fileio import remove_stale_temporaries

    target = tmp_path / "a.mp4"
    proc = _start_writer(target)
    try:
        left = _temporaries(tmp_path)
        assert len(left) == 1
        old = time.time() - 3600
        os.utime(left[0], (old, old))  # however old it looks
        assert remove_stale_temporaries(tmp_path, force=True) == 0
        assert left[0].exists()
    finally:
        proc.kill()
        proc.communicate(timeout=60)


# -- the command line on a full disk (the cases of the issue) ------------------------------

SMALL = ["--size", "160x120", "--samples", "0", "--no-shadows", "-q"]


def _signtrans(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "signtrans", *args], capture_output=True,
                          text=True, env=_env(), cwd=ROOT, timeout=600)


def _one_error(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: "), err
    return lines[0]


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.parametrize(("args", "target", "leave"), [
    (["ahoj", "--still", "0.5"], "x.png", 0),
    (["Dobrý den. Jedu do Jihlavy a pak domů."], "f%04d.png", 150_000),
    (["Jedu do Jihlavy"], "a.gif", 100_000),
    (["Jedu do Jihlavy"], "a.mp4", 0),
], ids=["still", "sequence", "gif", "mp4"])
def test_cli_on_a_full_disk(disk, args, target, leave):
    _previous(disk.root, target)
    before = disk.contents()
    disk.fill(leave)
    r = _signtrans(*args, "-o", str(disk.root / target), *SMALL)
    assert r.returncode == 1, r.stderr
    line = _one_error(r.stderr)
    assert str(disk.root) in line and "No space left on device" in line
    assert r.stdout == ""
    assert disk.contents() == before
