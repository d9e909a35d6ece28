"""Lemmas: the on-disk index gives exactly simplemma's answers; overrides; accuracy on PUD."""

from __future__ import annotations

import unicodedata
from collections import Counter, defaultdict
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signtrans.errors import OutputError
from signtrans.text import (
    Lemmatizer,
    OverridingLemmatizer,
    SimplemmaLemmatizer,
    default_lemmatizer,
    gold_lemma,
    lemma_accuracy,
    read_conllu,
)
from signtrans.text.lemmatize import (
    LemmaIndex,
    _index_bytes,
    build_index,
    index_path,
    prepare_index,
)
from signtrans.text.overrides import LEMMA_OVERRIDES

simplemma = pytest.importorskip("simplemma")


@pytest.fixture(scope="module")
def index_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("cache")


@pytest.fixture(scope="module")
def indexed(index_dir) -> SimplemmaLemmatizer:
    lemmatizer = SimplemmaLemmatizer(index_dir)
    assert lemmatizer.lemma("Jihlavy") == "Jihlava"
    assert lemmatizer.source == "index"
    return lemmatizer


def reference(word: str) -> str:
    return simplemma.lemmatize(word, lang="cs")


def test_default_lemmatizer_is_a_lemmatizer():
    assert isinstance(default_lemmatizer(), Lemmatizer)
    assert isinstance(SimplemmaLemmatizer(False), Lemmatizer)


def test_index_answers_exactly_as_simplemma_on_the_corpus(indexed, corpus_path):
    forms = {form for _, words in read_conllu(corpus_path) for form, _, _ in words}
    forms |= {form.lower() for form in forms} | {form.upper() for form in forms}
    mismatches = [f for f in sorted(forms) if (indexed.lemma(f) or unicodedata.normalize("NFC", f)) != reference(f)]
    assert mismatches == []


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="aábcčdďeéěfghiíjklmnňoóprřsštťuúůvyýzžAČJNPŠ'’-0123", min_size=1, max_size=14))
def test_index_answers_as_simplemma_on_made_up_words(indexed, word):
    # Made-up words take simplemma's slow paths (rules, affixes, hyphens, apostrophes).
    assert (indexed.lemma(word) or unicodedata.normalize("NFC", word)) == reference(word)


@settings(max_examples=100, deadline=None)
@given(st.dictionaries(st.text(min_size=1, max_size=8).filter(lambda k: "\0" not in k),
                       st.text(max_size=8), max_size=40))
def test_index_format_round_trips_any_mapping(entries):
    index = LemmaIndex(_index_bytes(entries))
    assert len(index) == len(entries)
    assert dict(index.items()) == entries
    for key in entries:
        assert index.get(key + "\x01") == entries.get(key + "\x01")
    assert index.get("\0") is None


def test_index_is_built_once_and_reused(indexed, index_dir):
    path = index_path(index_dir)
    stamp = path.stat().st_mtime_ns
    again = SimplemmaLemmatizer(index_dir)
    assert again.lemma("psa") == "pes"
    assert again.source == "index"
    assert path.stat().st_mtime_ns == stamp
    assert [p.name for p in index_dir.iterdir()] == [path.name]  # no temporary files left


def test_damaged_index_is_rebuilt(tmp_path):
    path = index_path(tmp_path)
    path.write_bytes(b"SGTLEX01 garbage")
    lemmatizer = SimplemmaLemmatizer(tmp_path)
    assert lemmatizer.lemma("psa") == "pes"
    assert lemmatizer.source == "index"
    assert len(LemmaIndex.open(path)) > 100_000


def test_truncated_index_is_rebuilt(indexed, index_dir, tmp_path):
    """A good index cut short (a full disk, a killed copy) is rebuilt, not a BufferError."""
    good = index_path(index_dir).read_bytes()
    path = index_path(tmp_path)
    path.write_bytes(good[:-100])
    lemmatizer = SimplemmaLemmatizer(tmp_path)
    assert lemmatizer.lemma("psa") == "pes"
    assert lemmatizer.source == "index"
    assert path.read_bytes() == good


def test_a_short_index_is_never_memory_mapped(indexed, index_dir, tmp_path, monkeypatch):
    """A mapped page past the end of its file is SIGBUS, not an exception: a file that does
    not hold every byte its header promises is refused before anything is mapped."""
    import mmap

    good = index_path(index_dir).read_bytes()
    mapped = []
    real_mmap = mmap.mmap

    def spy(fd, length, *args, **kwargs):
        mapped.append(length)
        return real_mmap(fd, length, *args, **kwargs)

    monkeypatch.setattr(mmap, "mmap", spy)
    for cut in (len(good) - 1, len(good) // 2, 20, 0):
        path = tmp_path / f"cut{cut}.idx"
        path.write_bytes(good[:cut])
        with pytest.raises(ValueError, match="lemma index"):
            LemmaIndex.open(path)
    assert mapped == []
    path = tmp_path / "whole.idx"
    path.write_bytes(good)
    LemmaIndex.open(path).close()
    assert mapped == [len(good)]  # exactly the verified length


def test_a_full_disk_skips_the_index_decodes_once_and_says_so(tmp_path, monkeypatch, caplog):
    import errno

    from signtrans.text import lemmatize

    decoded = []
    real = lemmatize._simplemma_dictionary

    def counting():
        decoded.append(1)
        return real()

    def full(path, entries=None):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr(lemmatize, "_simplemma_dictionary", counting)
    monkeypatch.setattr(lemmatize, "build_index", full)
    with caplog.at_level("WARNING", logger="signtrans.cache"):
        lemmatizer = SimplemmaLemmatizer(tmp_path / "full")
        assert lemmatizer.lemma("Jedu") == "jet" and lemmatizer.lemma("psa") == "pes"
    assert lemmatizer.source == "memory"
    assert decoded == [1]  # the dictionary decoded for the build serves the look-ups
    assert any("cannot write the lemma index (No space left on device)" in r.getMessage()
               for r in caplog.records)


def test_prepare_index(indexed, index_dir, tmp_path):
    path = index_path(index_dir)
    stamp = path.stat().st_mtime_ns
    assert prepare_index(index_dir) == path
    assert path.stat().st_mtime_ns == stamp  # present and valid: left alone
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    with pytest.raises(OutputError, match="cannot write the lemma index"):
        prepare_index(blocker / "cache")


def test_unwritable_cache_falls_back_to_memory(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    lemmatizer = SimplemmaLemmatizer(blocker / "cache")
    assert lemmatizer.lemma("Jedu") == "jet"
    assert lemmatizer.source == "memory"


def test_no_home_directory_falls_back_to_memory(monkeypatch):
    def no_home():
        raise RuntimeError("Could not determine home directory.")

    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setattr(Path, "home", staticmethod(no_home))
    lemmatizer = SimplemmaLemmatizer()
    assert lemmatizer.lemma("psa") == "pes"
    assert lemmatizer.source == "memory"


def test_cache_dir_follows_xdg(tmp_path, monkeypatch):
    from signtrans.text.lemmatize import cache_dir

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache_dir() == tmp_path / "signtrans"
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/ignored")
    assert cache_dir() == Path.home() / ".cache" / "signtrans"


def test_build_index_writes_atomically(tmp_path):
    path = build_index(tmp_path / "x.idx", {"a": "b", "č": "ř"})
    index = LemmaIndex.open(path)
    assert dict(index.items()) == {"a": "b", "č": "ř"}
    index.close()


def test_odd_words_never_raise(indexed):
    for word in ("", "\ud800", "a\x00b", "123", "٣", "x" * 500, "'", "-", "’s"):
        result = indexed.lemma(word)
        assert result is None or isinstance(result, str)


def test_overrides_win_and_fall_through():
    class Base:
        def lemma(self, word):
            return "base:" + word

    lemmatizer = OverridingLemmatizer(Base(), {"je": "on"})
    assert lemmatizer.lemma("Je") == "on"
    assert lemmatizer.lemma("psa") == "base:psa"
    assert OverridingLemmatizer(Base()).lemma("trochu") == "trochu"


def test_every_override_helps_on_the_corpus(indexed, corpus_path):
    gold_by_form: dict[str, Counter] = defaultdict(Counter)
    for _, words in read_conllu(corpus_path):
        for form, lemma, upos in words:
            if upos != "PUNCT":
                gold_by_form[form.lower()][gold_lemma(lemma).lower()] += 1
    total = 0
    for form, fixed in LEMMA_OVERRIDES.items():
        counts = gold_by_form.get(form, Counter())
        base = (indexed.lemma(form) or form).lower()
        gain = counts[fixed.lower()] - counts[base]
        assert gain >= 0, (form, fixed, base, dict(counts))
        assert fixed.lower() != base, f"override {form!r} repeats simplemma"
        total += gain
    assert total > 50


def test_accuracy_on_pud_at_least_simplemma(indexed, corpus_path):
    plain = lemma_accuracy(corpus_path, indexed.lemma)
    fixed = lemma_accuracy(corpus_path, OverridingLemmatizer(indexed).lemma)
    assert plain.total == fixed.total > 15_000
    assert plain.ratio == pytest.approx(0.9391, abs=0.0005)  # simplemma's published figure
    assert fixed.ratio >= 0.939
    assert fixed.correct > plain.correct
