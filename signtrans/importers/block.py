"""The imported entries' block of ``index.txt``.

An import writes its index lines between two marker comments, so that a later import (and
the bundled lexicon's generator, ``signtrans.authoring_data``) can find them again and
replace exactly them::

    # begin import-fsw …
    sign SESTRA: sestra
    number 16
    # end import-fsw

Everything outside the block is left as it was, except the lines of provisional entries that
an imported sign replaces (``docs/signwriting.md``). This module only reads and writes text.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["BEGIN", "END", "BlockLine", "split_index", "parse_block", "format_block"]

BEGIN = ("# begin import-fsw: sourced signs written by `signtrans lexicon import-fsw` "
         "(docs/signwriting.md); re-run the import instead of editing these lines")
END = "# end import-fsw"
_LINE_RE = re.compile(r"^(sign|number)\s+(\S+)\s*(?::\s*(.*))?$")


@dataclass(frozen=True)
class BlockLine:
    """One index line of the block: ``kind`` (``sign``/``number``), gloss, lemma texts."""

    kind: str
    gloss: str
    lemmas: tuple[str, ...]

    def text(self) -> str:
        head = f"{self.kind} {self.gloss}"
        return f"{head}: {', '.join(self.lemmas)}" if self.lemmas else head


def split_index(text: str) -> tuple[list[str], list[str], list[str]]:
    """``(before, block, after)`` lines of an index; the block without its markers (empty
    lists when there is none). A begin marker without an end runs to the end of the file."""
    lines = text.splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith("# begin import-fsw"))
    except StopIteration:
        return lines, [], []
    end = next((i for i in range(start + 1, len(lines)) if lines[i].strip() == END),
               len(lines))
    return lines[:start], lines[start + 1:end], lines[end + 1:]


def parse_block(lines: list[str]) -> list[BlockLine]:
    """The block's entries (comment and blank lines skipped; other lines are ignored too:
    the loader reports them if they are wrong)."""
    out = []
    for raw in lines:
        line = raw.split("#", 1)[0].strip()
        m = _LINE_RE.match(line)
        if not m:
            continue
        lemmas = tuple(w.strip() for w in (m.group(3) or "").split(",") if w.strip())
        out.append(BlockLine(m.group(1), m.group(2), lemmas))
    return out


def format_block(entries: list[BlockLine]) -> list[str]:
    """The block's lines, markers included, entries sorted by gloss (so that an import gives
    the same file whatever the order of its sources' lines)."""
    body = [e.text() for e in sorted(entries, key=lambda e: (e.kind, e.gloss))]
    return [BEGIN, *body, END]
