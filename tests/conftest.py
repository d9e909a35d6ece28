"""Shared test fixtures: paths to the repository's data and an optional GL context check."""

from __future__ import annotations

import shutil
import sys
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
