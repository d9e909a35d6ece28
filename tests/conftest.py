"""Shared test fixtures: paths to the repository's data and an optional GL context check."""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
#: UD Czech-PUD (CC BY-SA 4.0), shipped with the tests so that every clone runs them all;
#: source and licence in tests/data/corpus/README.md.
CORPUS = ROOT / "tests" / "data" / "corpus" / "cs_pud-ud-test.conllu"


@pytest.fixture(scope="session")
def corpus_path() -> Path:
    """The PUD CoNLL-U file shipped in ``tests/data/corpus/``."""
    # A missing corpus is a broken checkout, not a reason to skip: the tests it feeds are
    # the only measurement of lemmatisation and coverage on real text.
    assert CORPUS.is_file(), f"test corpus missing: {CORPUS} (see tests/data/corpus/README.md)"
    return CORPUS


@pytest.fixture(scope="session")
def signtrans_exe() -> list[str]:
    """The installed console script (``pip install -e .`` puts it on PATH)."""
    exe = shutil.which("signtrans")
    if exe is None:
        exe_dir = Path(sys.executable).parent / "signtrans"
        if exe_dir.exists():
            return [str(exe_dir)]
        pytest.skip("the signtrans console script is not installed (pip install -e .)")
    return [exe]


def pytest_configure(config):
    # Test runs keep their caches (lemma index, parsed model) out of the user's ~/.cache; the
    # subprocesses of the end-to-end tests inherit the same folder, so each is built once.
    if "SIGNTRANS_TEST_KEEP_CACHE" not in os.environ:
        cache = tempfile.mkdtemp(prefix="signtrans-test-cache-")
        os.environ["XDG_CACHE_HOME"] = cache
        config.add_cleanup(lambda: shutil.rmtree(cache, ignore_errors=True))
    # No timeline build memo on disk in this process: a test that patches a motion function
    # would leave what the patched code solved for the tests after it, and a build after
    # `_motion_memo.clear()` would not be cold. Its own tests switch it on
    # (tests/test_timeline_diskmemo.py); the command lines the tests spawn keep it.
    from signtrans.motion import memofile

    memofile.ENABLED = False
