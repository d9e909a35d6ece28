"""Help texts and the vocabulary listing (issue 11, item 20)."""

from __future__ import annotations

import json

import pytest

from signtrans import cli


def run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_pose_help_keeps_one_example_per_line(capsys):
    code, out, err = run(capsys, "pose", "--help")
    assert code == 0
    examples = out.split("examples:\n", 1)[1].splitlines()
    assert examples and all(line.startswith("  signtrans pose ") for line in examples)


def _lexicon_action(name: str):
    import argparse

    sub = next(a for a in cli._lexicon_parser()._actions
               if isinstance(a, argparse._SubParsersAction))
    return sub.choices[name]


@pytest.mark.parametrize("parser", [cli._pose_parser, cli._main_parser,
                                    lambda: _lexicon_action("list")],
                         ids=["pose", "main", "lexicon list"])
def test_every_option_has_help_text(parser):
    for action in parser()._actions:
        assert action.help, "/".join(action.option_strings) or action.dest


def test_lexicon_list_shows_gloss_lemmas_source_and_confidence(capsys):
    code, out, err = run(capsys, "lexicon", "list")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].split() == ["GLOSS", "KIND", "CONF", "LEMMAS", "SOURCE"]
    ahoj = next(line for line in lines if line.startswith("AHOJ "))
    assert ahoj.split()[1:3] == ["sign", "L"] and "ahoj, čau, nazdar" in ahoj
    assert "provisional" in ahoj
    assert any(line.startswith("JIHLAVA ") and "compound of J I HLAVA" in line for line in lines)


def test_lexicon_list_json_and_kind(capsys):
    code, out, err = run(capsys, "lexicon", "list", "--json", "--kind", "compound",
                         "--kind", "number")
    assert code == 0
    entries = json.loads(out)
    assert {e["kind"] for e in entries} == {"compound", "number"}
    jihlava = next(e for e in entries if e["gloss"] == "JIHLAVA")
    assert jihlava["lemmas"] == ["Jihlava"] and jihlava["parts"] == ["J", "I", "HLAVA"]
    assert jihlava["confidence"] == "L"  # its least sure part (the provisional HLAVA)
    five = next(e for e in entries if e["gloss"] == "5")
    assert five["file"] == "numbers/5.xml" and five["lemmas"] == ["pět"] and five["source"]


def test_lexicon_list_refuses_an_unknown_kind(capsys):
    code, out, err = run(capsys, "lexicon", "list", "--kind", "verb")
    assert code == 2 and err.startswith("Error: ")
