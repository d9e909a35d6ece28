"""Exit codes are the same for the same mistake, whatever the command (issue 11, item 19):
0 success, 1 bad input or a failed item (a text with nothing to sign, a missing file or folder),
2 usage (an unknown option, a bad option value, options that cannot go together)."""

from __future__ import annotations

import pytest

from signtrans import cli


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: "), err
    return lines[0]


@pytest.mark.parametrize("text", ["😀", "a .", "​"])  # emoji; a dropped word; invisible
def test_nothing_to_sign_is_exit_1_with_or_without_a_render(capsys, tmp_path, text):
    lines = set()
    for how in (["--gloss"], ["--json"], ["-o", str(tmp_path / "x.mp4"), "--size", "32x32"]):
        code, out, err = run(capsys, *how, text)
        assert code == 1, (how, err)
        lines.add(error_line(err))
    assert len(lines) == 1 and "nothing to sign" in lines.pop()
    assert list(tmp_path.iterdir()) == []


def test_the_plan_is_still_printed_when_nothing_can_be_signed(capsys):
    code, out, err = run(capsys, "--gloss", "😀")
    assert code == 1 and out == "[😀]\n"
    code, out, err = run(capsys, "--gloss", "😀 Ahoj")
    assert code == 0 and err == ""


@pytest.mark.parametrize("argv", [
    ["Ahoj", "-o", "x.mp4", "--transparent"],
    ["Ahoj", "-o", "x.avi"],
    ["Ahoj", "-o", "x.png"],  # a sequence needs a frame number
    ["Ahoj", "-o", "x.mp4", "--still", "1"],
    ["Ahoj", "-o", "x.mp4", "--export-xaf", "x.txt"],
    ["Ahoj", "-o", "x.mp4", "--subtitles", "x.txt"],
    ["pose", "--handshape", "B", "-o", "x.mp4"],
    ["lexicon", "sheet", "-o", "x.gif"],
])
def test_an_impossible_name_or_combination_is_a_usage_error(capsys, tmp_path, monkeypatch,
                                                             argv):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *argv)
    assert code == 2, err
    error_line(err)
    assert out == "" and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv", [
    ["Ahoj", "-o", "nodir/x.mp4"],
    ["Ahoj", "-o", "adir.png", "--still", "0"],  # a folder is in the way
    ["Ahoj", "--lexicon", "nolexicon", "--gloss"],
])
def test_a_good_name_in_a_bad_place_is_exit_1(capsys, tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "adir.png").mkdir()
    code, out, err = run(capsys, *argv)
    assert code == 1, err
    error_line(err)
