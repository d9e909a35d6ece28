"""Writing imported entries into a lexicon folder (``docs/signwriting.md``, "Into a lexicon").

* Each entry's keyframe file goes to ``signs/GLOSS.xml`` (``numbers/N.xml`` for a number).
* The handshapes the files name are copied from the bundled lexicon when the folder lacks
  them, so a new folder is a lexicon of its own.
* The index lines go into the import block of ``index.txt`` (:mod:`.block`): an entry
  imported again replaces its line, keeping lemmas it had gained.
* A **provisional** entry outside the block that claims the same gloss or lemma is replaced:
  its line is removed, its other lemmas move to the imported entry, its file is deleted. An
  entry with a source of its own (a sourced sign, a letter) is never replaced: the imported
  entry is refused with a problem naming it.

Every file is written atomically; the index last, so an interrupted import leaves the old
index (and at worst unused new files, which ``lexicon check`` names).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import LexiconError
from ..lexicon.lexicon import Lexicon, Problem, lemma_key
from .block import BlockLine, format_block, parse_block, split_index

if TYPE_CHECKING:
    from .fsw import ImportedEntry

__all__ = ["write_entries"]

_HEADER = ["# signtrans lexicon: index.txt (docs/lexicon-format.md)", ""]


def _folder(kind: str) -> str:
    return "numbers" if kind == "number" else "signs"


def write_entries(directory: Path, entries: list[ImportedEntry]
                  ) -> tuple[list[ImportedEntry], list[str], list[Problem]]:
    """Write ``entries`` into the lexicon ``directory``: ``(written, replaced glosses,
    problems)``; an entry refused is in ``problems`` and not written."""
    from ..fileio import write_atomic

    if directory.exists() and not directory.is_dir():
        raise LexiconError("not a folder", path=directory)
    index_path = directory / "index.txt"
    text = index_path.read_text(encoding="utf-8-sig") if index_path.is_file() else ""
    before, block, after = split_index(text)
    had_block = bool(block) or any(line.startswith("# begin import-fsw") for line in before)
    old_block = {b.gloss: b for b in parse_block(block)}
    block_lines = range(len(before) + 1, len(before) + len(block) + 3)

    outside: dict[str, object] = {}
    lex = None
    if text:
        lex = Lexicon.load(directory, strict=False)
        for gloss, e in lex.entries.items():
            if e.kind == "letter" or e.line is None or e.line not in block_lines:
                outside[gloss] = e
    lemma_owner = {k: g for g, e in outside.items() for k in getattr(e, "lemmas", ())}

    problems: list[Problem] = []
    written: list[ImportedEntry] = []
    remove_lines: set[int] = set()
    remove_files: set[Path] = set()
    replaced: list[str] = []
    new_block = dict(old_block)
    # A lemma an imported entry claims itself is never inherited by another one.
    own = {lemma_key(t): e.gloss for e in entries for t in e.lemmas}
    importing = {e.gloss for e in entries}
    for entry in entries:
        keys = [lemma_key(t) for t in entry.lemmas]
        conflicts = []
        if entry.gloss in outside:
            conflicts.append(entry.gloss)
        conflicts += [lemma_owner[k] for k in keys if k in lemma_owner]
        refusal = None
        mine: list[str] = []
        for gloss in dict.fromkeys(conflicts):
            other = outside[gloss]
            if other.kind == "letter":
                refusal = f"the gloss {gloss} is a letter of the fingerspelling alphabet"
                break
            if gloss in replaced:
                continue
            if lex.provenance(gloss) != "provisional":
                refusal = (f"{gloss} (index.txt line {other.line}) is a sourced entry; "
                           "it is not replaced")
                break
            users = [g for g, e in outside.items() if e.kind == "compound" and gloss in e.parts
                     and g not in conflicts]
            if users:
                refusal = f"replacing the provisional {gloss} would break the compound {users[0]}"
                break
            mine.append(gloss)
        if refusal is not None:
            src = entry.sources[0]
            problems.append(Problem(refusal, src[0], src[1], entry.gloss))
            continue
        lemmas = list(entry.lemmas)
        for gloss in mine:
            other = outside[gloss]
            remove_lines.add(other.line)
            if other.path is not None:
                remove_files.add(other.path)
            for k in other.lemmas:
                if other.kind == "number" and entry.kind != "number":
                    continue
                if own.get(k, entry.gloss) != entry.gloss:
                    continue
                t = " ".join(k)
                if t not in lemmas:
                    lemmas.append(t)
            replaced.append(gloss)
        previous = old_block.get(entry.gloss)
        if previous is not None:
            lemmas += [t for t in previous.lemmas if t not in lemmas]
        # an earlier import's entry that claimed one of these lemmas under another gloss is
        # superseded by this one
        for g, b in list(new_block.items()):
            if g not in importing and any(lemma_key(t) in keys for t in b.lemmas):
                del new_block[g]
                remove_files.add(directory / _folder(b.kind) / f"{g}.xml")
        new_block[entry.gloss] = BlockLine(entry.kind, entry.gloss, tuple(lemmas))
        entry.lemmas = lemmas
        written.append(entry)

    directory.mkdir(parents=True, exist_ok=True)
    keep = {directory / _folder(e.kind) / f"{e.gloss}.xml" for e in written}
    keep |= {directory / _folder(b.kind) / f"{g}.xml" for g, b in new_block.items()}
    for entry in written:
        path = directory / _folder(entry.kind) / f"{entry.gloss}.xml"
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.is_file() or path.read_bytes() != entry.clip_xml:
            write_atomic(path, entry.clip_xml)
    problems += _copy_handshapes(directory, written)

    body = [line for n, line in enumerate(before, start=1) if n not in remove_lines]
    offset = len(before) + len(block) + 2
    tail = [line for n, line in enumerate(after, start=offset + 1) if n not in remove_lines]
    if not text:
        body = list(_HEADER)
    elif not had_block and body and body[-1].strip():
        body.append("")
    lines = body + format_block(list(new_block.values())) + tail
    new_text = "\n".join(lines) + "\n"
    if new_text != text:
        write_atomic(index_path, new_text)
    for path in remove_files - keep:
        try:
            os.unlink(path)
        except FileNotFoundError:
            pass
    return written, replaced, problems


def _copy_handshapes(directory: Path, entries) -> list[Problem]:
    """Copy the handshape files the entries use from the bundled lexicon, where missing."""
    from ..fileio import write_atomic
    from ..paths import default_lexicon_dir

    bundled = Path(default_lexicon_dir()) / "handshapes"
    problems = []
    needed = sorted({h for e in entries for h in e.handshapes})
    for name in needed:
        target = directory / "handshapes" / f"{name}.xml"
        if target.is_file():
            continue
        source = bundled / f"{name}.xml"
        if not source.is_file():
            problems.append(Problem(f"the bundled lexicon has no handshape {name!r} to copy",
                                    os.fspath(target), None, name))
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(target, source.read_bytes())
    return problems
