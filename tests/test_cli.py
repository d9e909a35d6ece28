"""The command line in-process: exit codes and the one-line ``Error:`` messages."""

from __future__ import annotations

import json

import pytest

from signtrans import cli


def run(capsys, *argv, stdin=None, monkeypatch=None):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("Error: "), err
    assert "Traceback" not in err
    return lines[0]


def test_version(capsys):
    code, out, err = run(capsys, "--version")
    assert code == 0 and out.startswith("signtrans ")


def test_help_has_examples(capsys):
    code, out, _ = run(capsys, "--help")
    assert code == 0
    assert 'signtrans "Jedu do Jihlavy" -o out.mp4' in out
    assert "batch" in out and "exit codes" in out


@pytest.mark.parametrize("argv", [
    ["--bogus", "Ahoj", "-o", "x.mp4"],
    ["Ahoj"],  # no -o and no --gloss
    ["Ahoj", "-o", "x.mp4", "--size", "big"],
    ["Ahoj", "-o", "x.mp4", "--size", "1281x720"],
    ["Ahoj", "-o", "x.mp4", "--fps", "0"],
    ["Ahoj", "-o", "x.mp4", "--speed", "-1"],
    ["Ahoj", "-o", "x.mp4", "--mode", "asl"],
    ["batch"],
    ["batch", "t.txt", "-o", "d", "-j", "0"],
    ["lexicon"],
    ["lexicon", "frobnicate"],
])
def test_usage_errors_exit_2(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2, err
    one_error_line(err)


def test_no_text_on_a_terminal_is_a_usage_error(capsys, monkeypatch):
    class Tty:
        def isatty(self):
            return True

    monkeypatch.setattr("sys.stdin", Tty())
    code, out, err = run(capsys, "--gloss")
    assert code == 2
    assert "no text given" in one_error_line(err)


def test_empty_text_is_bad_input(capsys, tmp_path):
    code, out, err = run(capsys, "   ", "-o", str(tmp_path / "x.mp4"))
    assert code == 1
    assert "nothing to sign" in one_error_line(err)
    assert not (tmp_path / "x.mp4").exists()


def test_missing_lexicon(capsys, tmp_path):
    code, out, err = run(capsys, "--gloss", "Ahoj", "--lexicon", str(tmp_path / "nope"))
    assert code == 1
    assert str(tmp_path / "nope") in one_error_line(err)


def test_unreadable_model(capsys, tmp_path):
    bad = tmp_path / "bad.cfg"
    bad.write_text("skeleton=missing.xsf\n")
    code, out, err = run(capsys, "Ahoj", "-o", str(tmp_path / "x.mp4"), "--model", str(bad))
    assert code == 1
    line = one_error_line(err)
    assert "missing.xsf" in line or "bad.cfg" in line
    assert not (tmp_path / "x.mp4").exists()


def test_unwritable_output(capsys, tmp_path):
    target = tmp_path / "no" / "such" / "dir" / "x.mp4"
    code, out, err = run(capsys, "Ahoj", "-o", str(target))
    assert code == 1
    assert "no" in one_error_line(err)
    assert not target.exists()


def test_unknown_output_extension(capsys, tmp_path):
    code, out, err = run(capsys, "Ahoj", "-o", str(tmp_path / "x.docx"))
    assert code == 2
    assert ".docx" in one_error_line(err)


def test_gloss_and_json(capsys):
    code, out, err = run(capsys, "--gloss", "Jedu do Jihlavy")
    assert code == 0, err
    assert "JET" in out and "JIHLAVA" in out
    code, out, err = run(capsys, "--json", "Jedu do Jihlavy")
    assert code == 0, err
    doc = json.loads(out)
    kinds = {i["gloss"]: i["kind"] for i in doc["plan"]}
    assert kinds["JIHLAVA"] == "compound"
    assert doc["duration"] > 0 and doc["glosses"] and doc["words"]


def test_lexicon_check_bundled(capsys):
    code, out, err = run(capsys, "lexicon", "check")
    assert code == 0, out + err


def test_coverage_top_zero_and_negative(capsys, corpus_path):
    code, out, err = run(capsys, "lexicon", "coverage", str(corpus_path), "--top", "0")
    assert code == 0, err
    assert "signed" in out and "most frequent" not in out
    code, out, err = run(capsys, "lexicon", "coverage", str(corpus_path), "--top", "-1")
    assert code == 2
    one_error_line(err)
