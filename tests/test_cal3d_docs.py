"""The runnable example of docs/library-api.md runs, and the doc lists what the code exports."""

from __future__ import annotations

import re
from pathlib import Path

from signtrans.character import cal3d, kinematics, skinning

ROOT = Path(__file__).resolve().parent.parent
DOC = (ROOT / "docs" / "library-api.md").read_text(encoding="utf-8")


def test_the_example_runs(monkeypatch, capsys):
    block = re.search(r"```python\n(.*?)```", DOC, re.S).group(1)
    monkeypatch.chdir(ROOT)
    exec(compile(block, "docs/library-api.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out == ["chain 0 (9, 3) (9, 3)", "chain 1 (6, 3) (6, 3)"]


def test_every_public_function_is_documented():
    for module in (cal3d, kinematics, skinning):
        for name in module.__all__:
            assert re.search(rf"\b{name}\b", DOC), name
