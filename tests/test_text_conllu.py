"""The streaming CoNLL-U reader and the gold-lemma clean-up (signtrans.text.conllu)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from signtrans.errors import InputFileError
from signtrans.text import gold_lemma, lemma_accuracy, read_conllu

SAMPLE = (
    "# sent_id = 1\n"
    "# text = Aby šel.\n"
    "1-2\tAby\t_\t_\t_\t_\t_\t_\t_\t_\n"
    "1\tAby\taby\tSCONJ\t_\t_\t0\troot\t_\t_\n"
    "2\tby\tbýt\tAUX\t_\t_\t1\taux\t_\t_\n"
    "3\tšel\tjít\tVERB\t_\t_\t1\tdep\t_\tSpaceAfter=No\n"
    "3.1\tx\tx\tX\t_\t_\t_\t_\t_\t_\n"
    "4\t.\t.\tPUNCT\t_\t_\t3\tpunct\t_\t_\n"
    "\n"
    "1\tkm\tkm`kilometr\tNOUN\t_\t_\t0\troot\t_\tSpaceAfter=No\n"
    "2\t.\t.\tPUNCT\t_\t_\t1\tpunct\t_\t_\n"
)


def test_reads_sentences_and_syntactic_words(tmp_path):
    path = tmp_path / "s.conllu"
    path.write_text(SAMPLE, encoding="utf-8")
    sentences = list(read_conllu(path))
    assert sentences == [
        ("Aby šel.", [("Aby", "aby", "SCONJ"), ("by", "být", "AUX"), ("šel", "jít", "VERB"),
                      (".", ".", "PUNCT")]),
        ("km.", [("km", "km`kilometr", "NOUN"), (".", ".", "PUNCT")]),
    ]


def test_fallback_text_writes_a_multiword_token_once(tmp_path):
    path = tmp_path / "s.conllu"
    path.write_text(SAMPLE.replace("# text = Aby šel.\n", ""), encoding="utf-8")
    assert next(iter(read_conllu(path)))[0] == "Aby šel."


def test_errors_name_file_and_line(tmp_path):
    path = tmp_path / "bad.conllu"
    path.write_text("# text = x\n1\tx\tx\n", encoding="utf-8")
    with pytest.raises(InputFileError, match=r"bad\.conllu:2: expected 10 tab-separated columns"):
        list(read_conllu(path))
    path.write_bytes(b"1\t\xff\tx\tX\t_\t_\t_\t_\t_\t_\n")
    with pytest.raises(InputFileError, match=r"bad\.conllu:1: not UTF-8"):
        list(read_conllu(path))
    with pytest.raises(InputFileError, match="cannot read"):
        list(read_conllu(tmp_path / "missing.conllu"))


@pytest.mark.parametrize(
    ("gold", "clean"),
    [("km`kilometr", "km"), ("Curie;S_", "Curie"), ("MPS:B_", "MPS"), ("Lovingův_,S", "Lovingův"),
     ("stát-1", "stát"), ("_", "_"), ("-", "-"), (":", ":"), ("e-mail", "e-mail"), ("F-16", "F-16")],
)
def test_gold_lemma(gold, clean):
    assert gold_lemma(gold) == clean


def test_lemma_accuracy_counts_words_not_punctuation(tmp_path):
    path = tmp_path / "s.conllu"
    path.write_text(SAMPLE, encoding="utf-8")
    table = {"Aby": "aby", "šel": "jít", "km": "KM"}
    result = lemma_accuracy(path, table.get)
    assert (result.correct, result.total) == (3, 4)  # "by" is kept as written and is wrong
    assert result.ratio == 0.75


def test_the_pud_corpus_ships_with_the_tests(corpus_path):
    # A clone outside this workspace has no ../shared: the corpus the tests measure on must be
    # inside the repository, with its CC BY-SA attribution beside it.
    tests = Path(__file__).resolve().parent
    assert corpus_path.resolve().is_relative_to(tests / "data")
    readme = (corpus_path.parent / "README.md").read_text(encoding="utf-8")
    assert "UD_Czech-PUD" in readme and "CC BY-SA 4.0" in readme
    assert sum(1 for _ in read_conllu(corpus_path)) == 1000


def test_no_test_reads_data_from_outside_the_repository():
    outside = re.compile(r"""["']\.\./shared|parent\s*/\s*["']shared["']""")
    tests = Path(__file__).resolve().parent
    offenders = [p.name for p in sorted(tests.glob("*.py")) if outside.search(p.read_text("utf-8"))]
    assert not offenders, f"tests that need ../shared: {offenders}"
