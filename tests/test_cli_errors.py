"""Bad input from a hostile user, in-process: every mistake is one ``Error:`` line with the right
exit code (1 bad input, 2 usage), checked before any work, and leaves no output behind."""

from __future__ import annotations

import errno
import io
import sys

import pytest

from signtrans import cli
from signtrans.errors import OutputError

SMALL = ["--size", "64x36", "--fps", "5", "--samples", "0", "--no-shadows"]


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("Error: "), err
    assert "Traceback" not in err and "internal error" not in err, err
    return lines[0]


class _Terminal(io.TextIOWrapper):
    """A text stdout whose binary buffer says it is a terminal."""

    def __init__(self):
        class Tty(io.BytesIO):
            def isatty(self):
                return True

        super().__init__(Tty(), encoding="utf-8")

    def isatty(self):
        return True


# -- options are checked before anything is read, rendered or written ------------------------
@pytest.mark.parametrize(("option", "named"), [
    (["--camera", "nonsense"], "--camera 'nonsense'"),
    (["--framing", "x"], "--framing 'x'"),
    (["--background", "notacolour"], "--background 'notacolour'"),
    (["--azimuth", "nan"], "--azimuth nan"),
    (["--elevation", "inf"], "--elevation inf"),
    (["--elevation", "95"], "elevation 95"),
    (["--distance", "0"], "distance 0"),
    (["--stream-format", "matroska"], "--stream-format matroska"),
    (["--subtitles", "x.txt"], "x.txt"),
])
def test_bad_option_is_a_usage_error_and_writes_nothing(capsys, tmp_path, option, named):
    srt, xaf, video = tmp_path / "a.srt", tmp_path / "a.xaf", tmp_path / "a.mp4"
    argv = ["Ahoj", "-o", str(video), *SMALL, "--subtitles", str(srt), "--export-xaf", str(xaf)]
    code, out, err = run(capsys, *argv, *option)
    assert code == 2, err
    assert named in one_error(err)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("target", "still", "named"), [
    ("a.mp4", False, ".mp4 cannot carry"),
    ("frames/%04d.jpg", False, "JPEG has no alpha"),
    ("a.jpg", True, ".jpg cannot carry"),
    ("-", False, "y4m has no alpha"),
])
def test_transparency_where_the_format_has_none_is_refused_up_front(
        capsys, tmp_path, monkeypatch, target, still, named):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "frames").mkdir()
    argv = ["Ahoj", "-o", target, *SMALL, "--transparent"] + (["--still", "0.1"] if still else [])
    code, out, err = run(capsys, *argv)
    assert code == 2  # options that cannot go together: a usage error
    assert named in one_error(err)
    assert out == ""
    assert list((tmp_path / "frames").iterdir()) == []


@pytest.mark.parametrize(("target", "named", "exit_code"), [
    ("frames/%n%04d.png", "one frame number conversion", 2),  # no output has such a name
    # A missing folder of a sequence is created, but not a missing folder above it: a good
    # name in a missing place.
    ("nodir/sub/%04d.png", "does not exist", 1),
    ("nodir/a.mp4", "does not exist", 1),
    ("a.avi", "unknown output extension", 2),
    ("noext", "unknown output extension", 2),
])
def test_bad_targets_fail_before_rendering(capsys, tmp_path, monkeypatch, target, named,
                                           exit_code):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "frames").mkdir()
    code, out, err = run(capsys, "Ahoj", "-o", target, *SMALL)
    assert code == exit_code
    line = one_error(err)
    assert target in line and named in line


@pytest.mark.parametrize("target", ["a.mp4", "a.gif", "-", "adir"])
def test_still_needs_an_image_file_name(capsys, tmp_path, monkeypatch, target):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "adir").mkdir()
    code, out, err = run(capsys, "Ahoj", "-o", target, "--still", "0.1", *SMALL)
    assert code == 2
    assert "image file name" in one_error(err)
    assert out == ""


def test_side_output_into_a_missing_folder_fails_first(capsys, tmp_path):
    video = tmp_path / "a.mp4"
    code, out, err = run(capsys, "Ahoj", "-o", str(video), *SMALL,
                         "--export-xaf", str(tmp_path / "nodir" / "a.xaf"))
    assert code == 1
    assert "nodir" in one_error(err)
    assert not video.exists()


def test_print_only_commands_refuse_render_options(capsys):
    code, out, err = run(capsys, "--gloss", "Ahoj", "--still", "1")
    assert code == 2
    one_error(err)


# -- text ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("text", ["", "   \n\t", "\u200f\u200e"])
def test_empty_or_invisible_text_is_bad_input_even_for_gloss(capsys, text):
    code, out, err = run(capsys, "--gloss", "--", text)
    assert code == 1
    assert "nothing to sign" in one_error(err)


def test_gloss_never_prints_control_characters(capsys):
    code, out, err = run(capsys, "--gloss", "ahoj\x1b[31m dům\x07 \u202eden")
    assert code == 0, err
    assert "\x1b" not in out and "\x07" not in out and "\u202e" not in out
    assert out.split()[0] == "AHOJ"


# -- stdout ---------------------------------------------------------------------------------
def test_video_to_a_terminal_is_refused(capsys, monkeypatch):
    monkeypatch.setattr(sys, "stdout", _Terminal())
    code = cli.main(["Ahoj", "-o", "-", *SMALL])
    err = capsys.readouterr().err
    assert code == 1
    assert "refusing to write video to a terminal" in one_error(err)
    assert sys.stdout.buffer.getvalue() == b""


@pytest.mark.parametrize("argv", [["Ahoj", "-o", "-", *SMALL], ["--gloss", "Ahoj"]])
def test_closed_stdout_is_one_error_line(capsys, monkeypatch, argv):
    monkeypatch.setattr(sys, "stdout", None)
    code = cli.main(argv)
    err = capsys.readouterr().err
    assert code == 1
    assert "standard output is closed" in one_error(err)


def test_full_disk_under_stdout_is_one_error_line(capsys, monkeypatch):
    class Full(io.StringIO):
        def flush(self):
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(sys, "stdout", Full())
    code = cli.main(["--gloss", "Ahoj"])
    monkeypatch.undo()
    err = capsys.readouterr().err
    assert code == 1
    assert "No space left on device" in one_error(err)


# -- a failing run leaves what was there ------------------------------------------------------
def test_failed_run_keeps_the_old_file_and_writes_no_side_outputs(capsys, tmp_path, monkeypatch):
    video = tmp_path / "a.mp4"
    video.write_bytes(b"an earlier, good video")

    def fail(self, *args, **kwargs):
        raise OutputError(f"{video}: encoding failed (disk on fire)")

    monkeypatch.setattr("signtrans.pipeline.Pipeline.render_timeline", fail)
    code, out, err = run(capsys, "Ahoj", "-o", str(video), *SMALL,
                         "--subtitles", str(tmp_path / "a.srt"),
                         "--export-xaf", str(tmp_path / "a.xaf"))
    assert code == 1
    assert "disk on fire" in one_error(err)
    assert video.read_bytes() == b"an earlier, good video"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.mp4"]


# -- batch ------------------------------------------------------------------------------------
def test_batch_with_a_missing_input_creates_no_output_folder(capsys, tmp_path):
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "batch", str(tmp_path / "none.txt"), "-o", str(out_dir), *SMALL)
    assert code == 1
    assert "no such file" in one_error(err)
    assert not out_dir.exists()


def test_batch_of_blank_files_is_bad_input(capsys, tmp_path):
    (tmp_path / "blank.txt").write_text("\n  \n", encoding="utf-8")
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "batch", str(tmp_path / "blank.txt"), "-o", str(out_dir), *SMALL)
    assert code == 1
    assert "no text to translate" in one_error(err)
    assert not out_dir.exists()


def test_batch_output_that_is_a_file(capsys, tmp_path):
    (tmp_path / "t.txt").write_text("Ahoj\n", encoding="utf-8")
    (tmp_path / "out").write_text("mine", encoding="utf-8")
    code, out, err = run(capsys, "batch", str(tmp_path / "t.txt"), "-o", str(tmp_path / "out"),
                         *SMALL)
    assert code == 1
    assert "is a file" in one_error(err)
    assert (tmp_path / "out").read_text(encoding="utf-8") == "mine"


def test_batch_transparency_in_mp4_is_one_error_not_one_per_item(capsys, tmp_path):
    (tmp_path / "t.txt").write_text("Ahoj\nDobrý den\n", encoding="utf-8")
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "batch", str(tmp_path / "t.txt"), "-o", str(out_dir), *SMALL,
                         "--transparent")
    assert code == 2
    assert ".mp4 cannot carry a transparent background" in one_error(err)
    assert not out_dir.exists()


def test_batch_refuses_stream_format(capsys, tmp_path):
    (tmp_path / "t.txt").write_text("Ahoj\n", encoding="utf-8")
    code, out, err = run(capsys, "batch", str(tmp_path / "t.txt"), "-o", str(tmp_path / "o"),
                         "--stream-format", "y4m")
    assert code == 2
    one_error(err)


# -- lexicon, pose, preview -----------------------------------------------------------------------
def test_coverage_of_an_empty_file_is_bad_input(capsys, tmp_path):
    (tmp_path / "empty.txt").write_text("", encoding="utf-8")
    code, out, err = run(capsys, "lexicon", "coverage", str(tmp_path / "empty.txt"))
    assert code == 1
    assert "no words" in one_error(err)


@pytest.mark.parametrize("argv", [
    ["--angles", "PUKazovacekA:nan"],
    ["--angles", "PUKazovacekA:inf:0"],
    ["--time", "-5"],
    ["--time", "nan"],
    ["--handshape", "B", "-o", "x.png", "--camera", "bad"],
])
def test_pose_bad_numbers_are_usage_errors(capsys, argv):
    code, out, err = run(capsys, "pose", *argv)
    assert code == 2, err
    one_error(err)
    assert out == ""


@pytest.mark.parametrize("target", ["x.mp4", "adir"])
def test_pose_still_target_is_checked_before_the_xml_is_printed(capsys, tmp_path, monkeypatch,
                                                                target):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "adir").mkdir()
    code, out, err = run(capsys, "pose", "--handshape", "B", "-o", target, "--size", "64x36")
    assert code == 2
    assert target in one_error(err)
    assert out == ""


def test_preview_refuses_stream_format_for_a_file(capsys, tmp_path):
    clip = tmp_path / "X.xml"
    clip.write_text('<keyframes><keyframe time="300"/></keyframes>', encoding="utf-8")
    code, out, err = run(capsys, "preview", str(clip), "-o", str(tmp_path / "p.gif"),
                         "--stream-format", "y4m")
    assert code == 2
    one_error(err)


@pytest.mark.parametrize("same_file", [False, True])
def test_batch_inputs_whose_outputs_clash_are_refused(capsys, tmp_path, same_file):
    for d in ("a", "b"):
        (tmp_path / d).mkdir()
        (tmp_path / d / "t.txt").write_text("Ahoj\n", encoding="utf-8")
    second = tmp_path / ("a" if same_file else "b") / "t.txt"
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "batch", str(tmp_path / "a" / "t.txt"), str(second),
                         "-o", str(out_dir), "--per-file", *SMALL)
    assert code == 2
    assert "is also that of" in one_error(err)
    assert not out_dir.exists()


@pytest.mark.parametrize("option", ["--lexicon", "--model"])
def test_empty_data_path_is_not_the_bundled_one(capsys, option):
    code, out, err = run(capsys, "--gloss", "Ahoj", option, "")
    assert code == 2
    assert f"{option} ''" in one_error(err)


@pytest.mark.slow
@pytest.mark.gl
@pytest.mark.parametrize("signame", ["SIGTERM", "SIGINT"])
def test_killed_render_leaves_no_partial_file(tmp_path, signtrans_exe, signame):
    import signal
    import subprocess
    import time

    target = tmp_path / "a.mp4"
    text = "Jedu do Jihlavy a pak domů. " * 40
    proc = subprocess.Popen([*signtrans_exe, text, "-o", str(target), *SMALL, "--fps", "25"],
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not any(".partial" in p.name for p in tmp_path.iterdir()):
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            pytest.skip(f"the render ended before it could be stopped: {proc.stderr.read()}")
        time.sleep(0.05)
    proc.send_signal(getattr(signal, signame))
    err = proc.communicate(timeout=60)[1]
    assert proc.returncode == 128 + getattr(signal, signame), err
    assert one_error(err)
    assert list(tmp_path.iterdir()) == []


def test_gloss_streams_sentence_by_sentence(capsys, monkeypatch):
    # A 10 MB text must not be held as one plan: each sentence is printed before the planner
    # has read the next one (memory for a sentence, not for the book).
    from signtrans.pipeline import Pipeline

    real_plan = Pipeline(None, None).planner.__class__.plan
    seen_before_second: list[str] = []

    def watching(self, text):
        for item in real_plan(self, text):
            yield item
            # Resumed after handing over the second sentence's first item: by now the first
            # sentence's line must be out.
            if item.sentence == 1 and not seen_before_second:
                seen_before_second.append(capsys.readouterr().out)

    monkeypatch.setattr("signtrans.lexicon.Planner.plan", watching)
    code = cli.main(["--gloss", "Dobrý den. Jedu do Jihlavy."])
    out = capsys.readouterr().out
    assert code == 0
    assert seen_before_second == ["DOBRÝ-DEN.\n"]
    assert out.strip().endswith(".") and "JIHLAVA" in out


@pytest.mark.skipif(not __import__("os").path.exists("/dev/zero"), reason="needs /dev/zero")
def test_batch_input_without_end_is_refused_not_read_forever(capsys, tmp_path):
    # stat() says 0 bytes for a device or a pipe; only a bounded read stops /dev/zero.
    code, out, err = run(capsys, "batch", "/dev/zero", "-o", str(tmp_path / "out"), *SMALL)
    assert code == 1
    assert "/dev/zero: larger than" in one_error(err)
    assert not (tmp_path / "out").exists()


def test_animation_with_a_wrong_extension_fails_before_the_video(capsys, tmp_path):
    video = tmp_path / "a.mp4"
    code, out, err = run(capsys, "Ahoj", "-o", str(video), *SMALL,
                         "--export-xaf", str(tmp_path / "a.txt"))
    assert code == 2  # as --subtitles a.txt
    assert ".xaf" in one_error(err)
    assert list(tmp_path.iterdir()) == []


def test_batch_manifest_that_is_an_input_is_refused(capsys, tmp_path):
    texts = tmp_path / "t.txt"
    texts.write_text("Ahoj\n", encoding="utf-8")
    code, out, err = run(capsys, "batch", str(texts), "-o", str(tmp_path / "out"), *SMALL,
                         "--manifest", str(texts))
    assert code == 2
    assert "is the input" in one_error(err)
    assert texts.read_text(encoding="utf-8") == "Ahoj\n"
    assert not (tmp_path / "out").exists()


def test_undecodable_argument_bytes_are_refused_like_stdin(capsys):
    # os.fsdecode(b"\xff") is what sys.argv holds for a byte that is not UTF-8.
    code, out, err = run(capsys, "--gloss", "ahoj \udcff")
    assert code == 1
    assert "not UTF-8" in one_error(err)
    assert out == ""


@pytest.mark.slow
@pytest.mark.gl
def test_stopped_parallel_batch_stops_soon_and_its_manifest_matches_its_folder(tmp_path,
                                                                               signtrans_exe):
    import json
    import signal
    import subprocess
    import time

    texts = tmp_path / "t.txt"
    texts.write_text("".join(f"Jedu do Jihlavy a pak domů {i}.\n" for i in range(20)),
                     encoding="utf-8")
    out_dir = tmp_path / "out"
    manifest = out_dir / "manifest.jsonl"
    proc = subprocess.Popen([*signtrans_exe, "batch", str(texts), "-o", str(out_dir), "-j", "2",
                             *SMALL, "--fps", "25"], stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    while not (manifest.exists() and manifest.stat().st_size > 0):
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"no item finished: {proc.stderr.read()}")
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    err = proc.communicate(timeout=120)[1]
    assert proc.returncode == 128 + signal.SIGTERM, err
    recs = [json.loads(line) for line in manifest.read_text().splitlines()]
    done = {r["output"] for r in recs if r["status"] == "finished"}
    videos = {str(p) for p in out_dir.glob("*.mp4")}
    assert videos == done
    assert {r["status"] for r in recs} <= {"finished", "interrupted"}
    assert len(videos) < 20  # the queued items never started
    assert not [p for p in out_dir.iterdir() if ".partial" in p.name]


def test_with_stderr_closed_the_error_never_goes_to_stdout():
    # `2>&-`: Python starts with sys.stderr None, and print(file=None) writes to stdout, into
    # whatever `-o -` is sending there.
    import os
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run([sys.executable, "-m", "signtrans", "--gloss", ""], stdout=subprocess.PIPE,
                       preexec_fn=lambda: os.close(2), env=env, cwd=root, timeout=120)
    assert r.returncode == 1
    assert r.stdout == b""


def test_closed_standard_descriptors_are_not_handed_to_output_files():
    # With fd 2 closed, the next file opened (a video being written) would become "stderr"
    # for every C library that reports something there.
    import os
    import subprocess
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    code = ("import os, sys; from signtrans.cli import _reserve_standard_fds; "
            "_reserve_standard_fds(); fd = os.open('/dev/zero', os.O_RDONLY); "
            "print(fd > 2, os.path.realpath('/proc/self/fd/2'), sys.stderr is not None)")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                       preexec_fn=lambda: os.close(2), env=env, cwd=root, timeout=120)
    assert r.stdout.split() == ["True", os.devnull, "True"]


def test_a_name_too_long_is_refused_before_rendering(capsys, tmp_path):
    target = tmp_path / ("a" * 300 + ".mp4")
    code, out, err = run(capsys, "Ahoj", "-o", str(target), *SMALL)
    assert code == 1
    assert "file name is too long (304 bytes" in one_error(err)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.gl
@pytest.mark.parametrize("still", [False, True])
def test_a_244_character_output_name_is_written(capsys, tmp_path, still):
    name = "a" * 240 + (".png" if still else ".mp4")
    argv = ["Ahoj", "-o", str(tmp_path / name), *SMALL] + (["--still", "0.2"] if still else [])
    code, out, err = run(capsys, *argv)
    assert code == 0, err
    assert [p.name for p in tmp_path.iterdir()] == [name]


@pytest.mark.gl
def test_the_readme_sequence_example_creates_its_folder(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, "Ahoj", "-o", "frames/%04d.png", "--transparent", *SMALL)
    assert code == 0, err
    names = sorted(p.name for p in (tmp_path / "frames").iterdir())
    assert names and names[0] == "0000.png"
    assert all(n.endswith(".png") and not n.startswith(".") for n in names)
