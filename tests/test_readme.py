"""The README's promises: its Python example runs, its commands exist, its links resolve."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from signtrans import cli

README = Path(__file__).resolve().parent.parent / "README.md"
TEXT = README.read_text(encoding="utf-8")


@pytest.mark.gl
def test_python_example_runs(tmp_path, monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", TEXT, flags=re.S)
    assert blocks, "the README has a library example"
    monkeypatch.chdir(tmp_path)
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {})
    assert (tmp_path / "out.mp4").stat().st_size > 0


def test_linked_files_exist():
    root = README.parent
    for target in re.findall(r"\]\(((?:docs|models|lexicon)/[^)#]+)\)", TEXT):
        assert (root / target).exists(), target


def test_every_command_in_the_readme_parses(capsys):
    """Each `signtrans …` example is accepted by the argument parser (usage errors exit 2)."""
    commands = re.findall(r"^signtrans (.+?)(?:\s{2,}#.*)?$", TEXT, flags=re.M)
    assert len(commands) >= 8
    for line in commands:
        line = line.split(" | ")[0]
        import shlex

        argv = shlex.split(line)
        parser_for = {"batch": cli._batch_parser, "lexicon": cli._lexicon_parser}
        if argv[0] in parser_for:
            parser_for[argv[0]]().parse_args(argv[1:])
        elif argv[0] in ("pose", "preview"):
            continue  # their parsers live in signtrans.authoring and are tested there
        else:
            cli._main_parser().parse_args(argv)
