"""Shared test fixtures: paths to the repository's data and an optional GL context check."""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
CORPUS = SHARED / "corpus" / "cs_pud-ud-test.conllu"


@pytest.fixture(scope="session")
def corpus_path() -> Path:
    """The PUD CoNLL-U file (skips where ../shared is absent)."""
    if not CORPUS.exists():
        pytest.skip(f"corpus not found at {CORPUS}")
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
