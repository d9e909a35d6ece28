"""Coverage reports on CoNLL-U and plain text."""

from __future__ import annotations

import json

import pytest
from lexicon_tokens import LEXICON, toy_tokenize

from signtrans.errors import InputFileError
from signtrans.lexicon import Lexicon, coverage
from signtrans.lexicon.coverage import COVERAGE_CLASSES, conllu_tokens

CONLLU = """\
# sent_id = 1
# text = Jedu do Jihlavy.
1\tJedu\tjet\tVERB\t_\t_\t0\troot\t_\t_
2\tdo\tdo\tADP\t_\t_\t3\tcase\t_\t_
3\tJihlavy\tJihlava\tPROPN\t_\t_\t1\tobl\t_\tSpaceAfter=No
4\t.\t.\tPUNCT\t_\t_\t1\tpunct\t_\t_

# sent_id = 2
# text = Eva a Eva jedou 5 dní 😀
1\tEva\tEva\tPROPN\t_\t_\t4\tnsubj\t_\t_
2\ta\ta\tCCONJ\t_\t_\t3\tcc\t_\t_
3\tEva\tEva\tPROPN\t_\t_\t1\tconj\t_\t_
4\tjedou\tjet\tVERB\t_\t_\t0\troot\t_\t_
5\t5\t5\tNUM\t_\t_\t6\tnummod\t_\t_
6\tdní\tden`day\tNOUN\t_\t_\t4\tobl\t_\t_
7\t😀\t😀\tSYM\t_\t_\t4\tpunct\t_\t_
8\tЖ\tЖ\tX\t_\t_\t4\tdep\t_\t_
"""


@pytest.fixture(scope="module")
def lex():
    return Lexicon.load(LEXICON)


def test_conllu_counts(tmp_path, lex):
    path = tmp_path / "t.conllu"
    path.write_text(CONLLU, encoding="utf-8")
    report = coverage(path, lexicon=lex)
    # Words: Jedu do Jihlavy | Eva a Eva jedou 5 dní Ж (punctuation and the emoji are not words).
    assert report.words == 10 and report.sentences == 2
    assert report.counts == {"signed": 3, "number": 1, "fingerspelled": 3, "dropped": 2,
                             "skipped": 1}
    assert report.top() == [("Eva", 2), ("den", 1)]  # gold lemmas, technical suffix removed
    assert report.skipped_chars["😀"] == 1 and report.skipped_chars["Ж"] == 1
    assert sum(report.share(c) for c in COVERAGE_CLASSES) == pytest.approx(1.0)
    signed = coverage(path, lexicon=lex, mode="signed")
    assert signed.counts["dropped"] == 0 and signed.counts["fingerspelled"] == 5
    text = report.format(top=5)
    assert "10 words in 2 sentences (simplified mode)" in text
    assert "fingerspelled" in text and "Eva" in text
    doc = json.loads(json.dumps(report.to_json(top=1), ensure_ascii=False))
    assert doc["top_fingerspelled"] == [{"lemma": "Eva", "count": 2}]
    assert doc["shares"]["signed"] == pytest.approx(0.3)


def test_conllu_is_detected_by_content(tmp_path, lex):
    path = tmp_path / "t.txt"
    path.write_text(CONLLU, encoding="utf-8")
    assert coverage(path, lexicon=lex).words == 10


def test_plain_text(tmp_path, lex):
    path = tmp_path / "t.txt"
    path.write_text("Jedu do Jihlavy.\n\nDobrý den, Evo!\n", encoding="utf-8")
    report = coverage(path, lexicon=lex, analyzer=toy_tokenize)
    assert report.words == 6
    assert report.counts["signed"] == 4 and report.counts["dropped"] == 1  # DOBRÝ-DEN is 2
    assert report.counts["fingerspelled"] == 1 and report.top() == [("Evo", 1)]


def test_plain_text_in_chunks_counts_like_one_piece(tmp_path, lex, monkeypatch):
    import importlib

    cov = importlib.import_module("signtrans.lexicon.coverage")  # the name is the function

    path = tmp_path / "t.txt"
    path.write_text("Jedu do Jihlavy.\n" * 200, encoding="utf-8")
    whole = coverage(path, lexicon=lex, analyzer=toy_tokenize)
    monkeypatch.setattr(cov, "_CHUNK", 64)
    chunked = coverage(path, lexicon=lex, analyzer=toy_tokenize)
    assert chunked.counts == whole.counts and whole.words == 600


def test_bad_files(tmp_path, lex):
    with pytest.raises(InputFileError, match="no such file"):
        coverage(tmp_path / "none.txt", lexicon=lex)
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"ok\n\xff\xfe\n")
    with pytest.raises(InputFileError, match="UTF-8"):
        coverage(bad, lexicon=lex, analyzer=toy_tokenize)
    broken = tmp_path / "b.conllu"
    broken.write_text("1\tx\tx\n", encoding="utf-8")
    with pytest.raises(InputFileError) as info:
        coverage(broken, lexicon=lex)
    assert info.value.line == 1


def test_pud_coverage_with_the_test_lexicon(lex, corpus_path):
    report = coverage(corpus_path, lexicon=lex)
    words = sum(1 for t in conllu_tokens(corpus_path) if t.kind in ("word", "number"))
    assert report.sentences == 1000 and report.words == words
    assert report.counts["dropped"] > 0.15 * words  # the test lexicon drops v, na, se, a, do, být
    assert report.top(1)[0][1] > 10
