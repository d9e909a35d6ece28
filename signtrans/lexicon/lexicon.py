"""The lexicon: ``index.txt``, the entries it names, letters, numbers and handshapes.

Loading is lazy where it helps start-up: :meth:`Lexicon.load` parses ``index.txt`` (small) and
lists the ``letters/`` and ``handshapes/`` folders; a keyframe file is read the first time its
clip is needed and cached (and read again when the file changes on disk, so an authoring
loop sees its edits). :meth:`Lexicon.check` reads everything and reports **every** problem.

The format is ``docs/lexicon-format.md``.
"""

from __future__ import annotations

import os
import re
import unicodedata
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputFileError, LexiconError
from .keyframes import (
    MAX_CLIP_SECONDS,
    MAX_KEYFRAME_BYTES,
    MAX_KEYFRAMES,
    Clip,
    Keyframe,
    finger_bones,
    validate_keyframes,
)

if TYPE_CHECKING:
    import numpy as np

    from .plan import PlanItem

__all__ = ["Entry", "Problem", "Lexicon", "ENTRY_KINDS", "REPEAT", "ALPHABETS", "check_lexicon"]

#: Fingerspelling alphabets: name → the lexicon folder of its letters. The two-handed
#: alphabet's folder holds only the letters it has; the others (digits, the vowels with
#: accents, the repeat movements) come from ``letters/``.
ALPHABETS = {"one-handed": "letters", "two-handed": "letters-two-handed"}

#: ``letter`` and ``number`` entries come from their folders; ``sign`` and ``compound`` from
#: ``index.txt`` (a ``number`` line also names a file in ``numbers/``).
ENTRY_KINDS = ("sign", "compound", "number", "letter")

#: Suffix of a repeated letter's gloss in a plan (``"L+"``: the second L of "ALLA"); the clip is
#: ``letters/L+.xml`` if the lexicon has it, else the generic ``letters/+.xml`` movement (it
#: omits the finger bones, so the hand keeps the letter), else the letter again.
REPEAT = "+"

#: A transition into a compound's part whose first keyframe says 0 ms (reach from wherever the
#: previous sign ended): inside a joined clip someone has to choose, and this is the choice.
PART_TRANSITION = 0.15

#: Bounds on compounds: the signs one expands to (its leaves) and how deep compounds may nest
#: inside compounds. The bundled lexicon's longest compound has 8 signs and nests 2 deep; 21
#: lines of "B_i = B_(i-1) B_(i-1)" would otherwise expand to two million signs.
MAX_COMPOUND_SIGNS = 64
MAX_COMPOUND_DEPTH = 16

#: A sanity bound on ``index.txt`` (a 100,000-entry index is about 5 MB).
MAX_INDEX_BYTES = 64 * 1024 * 1024

_GLOSS_RE = re.compile(r"^[^\s/\\:=,#.][^\s/\\:=,#]*$")
_NUMBER_RE = re.compile(r"^[0-9]+$")
_STATEMENT_RE = re.compile(r"^(sign|compound|number|drop)(?=[\s:]|$)\s*(.*)$")


def nfc(text: str) -> str:
    return unicodedata.normalize("NFC", text)


def lemma_key(words: str) -> tuple[str, ...]:
    """A lemma or lemma sequence as an index key: NFC, split on white space."""
    return tuple(nfc(words).split())


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a lexicon, as ``path:line: item: message``."""

    message: str
    path: str | None = None
    line: int | None = None
    item: str | None = None

    def __str__(self) -> str:
        return str(self.error())

    def error(self) -> LexiconError:
        """The problem as an exception (for a caller that wants to raise it)."""
        return LexiconError(self.message, path=self.path, line=self.line, item=self.item)

    @classmethod
    def from_error(cls, e: InputFileError) -> Problem:
        return cls(e.message, e.path, e.line, e.item)


@dataclass(frozen=True)
class Entry:
    """One lexicon entry.

    Attributes:
        gloss: the gloss in capitals (``"HLAVA"``, ``"JIHLAVA"``, ``"Š"``, ``"5"``).
        kind: one of :data:`ENTRY_KINDS`.
        lemmas: the lemmas (or lemma sequences) that map to it, as index keys.
        parts: a compound's part glosses, in order; empty otherwise.
        path: the entry's keyframe file (``None`` for a compound).
        line: the ``index.txt`` line that defines it (``None`` for letters).
    """

    gloss: str
    kind: str
    lemmas: tuple[tuple[str, ...], ...] = ()
    parts: tuple[str, ...] = ()
    path: Path | None = None
    line: int | None = None


@dataclass
class _Index:
    entries: dict[str, Entry] = field(default_factory=dict)
    lemmas: dict[tuple[str, ...], str] = field(default_factory=dict)
    lemma_lines: dict[tuple[str, ...], int] = field(default_factory=dict)
    drop: set[str] = field(default_factory=set)
    problems: list[Problem] = field(default_factory=list)


def _list_folder(folder: Path) -> dict[str, Path]:
    """Gloss → file for every ``*.xml`` in ``folder`` (names NFC: macOS stores them NFD)."""
    out: dict[str, Path] = {}
    try:
        names = os.listdir(folder)
    except FileNotFoundError:
        return out
    except OSError as e:
        raise LexiconError(f"cannot list: {e.strerror or e}", path=folder) from None
    for name in sorted(names):
        if name.endswith(".xml") and not name.startswith("."):
            out[nfc(name[:-4])] = folder / name
    return out


def _parse_index(text: str, path: Path, directory: Path, letters: dict[str, Path]) -> _Index:
    idx = _Index()
    src = os.fspath(path)

    def problem(message: str, line: int, item: str | None = None) -> None:
        idx.problems.append(Problem(message, src, line, item))

    for gloss, file in letters.items():
        idx.entries[gloss] = Entry(gloss, "letter", path=file)

    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = nfc(raw.split("#", 1)[0]).strip()
        if not line:
            continue
        m = _STATEMENT_RE.match(line)
        if not m:
            word = line.split()[0]
            problem(
                f"unknown statement {word!r} (expected sign, compound, number or drop)", lineno
            )
            continue
        kind, rest = m.group(1), m.group(2)
        if kind == "drop":
            if not rest.startswith(":"):
                problem("expected 'drop: lemma, …'", lineno)
                continue
            words = [w.strip() for w in rest[1:].split(",")]
            if not any(words) or not all(words):
                problem("empty lemma in the drop list", lineno)
            for w in words:
                if w:
                    idx.drop.add(w)
            continue
        head, colon, lemma_text = rest.partition(":")
        parts: tuple[str, ...] = ()
        if kind == "compound":
            gloss_text, eq, parts_text = head.partition("=")
            if not eq:
                problem("expected 'compound GLOSS = PART PART …: lemma, …'", lineno)
                continue
            gloss = gloss_text.strip()
            parts = tuple(parts_text.split())
            if not parts:
                problem("a compound needs at least one part", lineno, gloss or None)
                continue
        else:
            gloss = head.strip()
        if not gloss or not _GLOSS_RE.match(gloss):
            problem(f"{gloss!r} is not a valid gloss (no spaces, '/', ':', '=', ',')", lineno)
            continue
        if kind == "number" and not _NUMBER_RE.match(gloss):
            problem("a number gloss is its value in digits", lineno, gloss)
            continue
        lemmas: list[tuple[str, ...]] = []
        if colon:
            items = [w.strip() for w in lemma_text.split(",")]
            if not all(items):
                problem("empty lemma in the list", lineno, gloss)
            lemmas = [lemma_key(w) for w in items if w]
        if gloss in idx.entries:
            first = idx.entries[gloss]
            where = f"line {first.line}" if first.line else f"{first.path}"
            problem(f"duplicate gloss (first defined by {where})", lineno, gloss)
            continue
        file = None
        if kind == "sign":
            file = directory / "signs" / f"{gloss}.xml"
        elif kind == "number":
            file = directory / "numbers" / f"{gloss}.xml"
        entry = Entry(gloss, kind, tuple(lemmas), parts, file, lineno)
        idx.entries[gloss] = entry
        for key in lemmas:
            if key in idx.lemmas:
                other = idx.lemmas[key]
                if other != gloss:
                    problem(
                        f"lemma {' '.join(key)!r} already belongs to {other} "
                        f"(line {idx.lemma_lines[key]})",
                        lineno,
                        gloss,
                    )
                else:
                    problem(f"lemma {' '.join(key)!r} listed twice", lineno, gloss)
                continue
            idx.lemmas[key] = gloss
            idx.lemma_lines[key] = lineno
    return idx


class Lexicon:
    """A lexicon folder, loaded. Use :meth:`load`.

    Attributes:
        directory: the folder.
        entries: gloss → :class:`Entry` (signs, compounds, numbers, letters).
        letters: gloss → entry of every file in ``letters/`` (repeat movements ``+``, ``N+``
            included).
        numbers: gloss (the value in digits) → number entry.
        handshapes: handshape name → its file.
        drop: lemmas the simplified mode leaves out.
        index_problems: problems found in ``index.txt`` while loading.
        max_words: the longest multi-word lemma sequence (for the planner's look-ahead).
        multiword_starts: first words (lower case) of the multi-word entries.
    """

    def __init__(
        self,
        directory: Path,
        index: _Index,
        handshapes: dict[str, Path],
        index_path: Path,
    ) -> None:
        self.directory = directory
        self.index_path = index_path
        self.entries = index.entries
        self.letters = {g: e for g, e in index.entries.items() if e.kind == "letter"}
        self.numbers = {g: e for g, e in index.entries.items() if e.kind == "number"}
        self.handshapes = handshapes
        self.drop = frozenset(index.drop)
        self._drop_lower = frozenset(w.lower() for w in index.drop)
        self.index_problems = list(index.problems)
        self._lemmas = index.lemmas
        self._lemmas_lower: dict[tuple[str, ...], str] = {}
        for key, gloss in index.lemmas.items():
            self._lemmas_lower.setdefault(tuple(w.lower() for w in key), gloss)
        # The planner asks about every word: single words get str-keyed dicts, and only a
        # word that starts some multi-word entry is worth a multi-word try.
        self._words = {k[0]: g for k, g in self._lemmas.items() if len(k) == 1}
        self._words_lower = {k[0]: g for k, g in self._lemmas_lower.items() if len(k) == 1}
        self.multiword_starts = frozenset(k[0] for k in self._lemmas_lower if len(k) > 1)
        self.max_words = max((len(k) for k in index.lemmas), default=1)
        self._clips: dict[Path, tuple[tuple[int, int], Clip]] = {}
        self.alphabet = "one-handed"

    def with_alphabet(self, alphabet: str) -> Lexicon:
        """This lexicon, fingerspelling with ``alphabet`` (one of :data:`ALPHABETS`): a copy
        whose letters are that alphabet's files where it has them (the parsed clips are
        shared).

        Raises:
            LexiconError: an unknown alphabet, or one the lexicon has no letters for.
        """
        import copy

        if alphabet not in ALPHABETS:
            raise LexiconError(f"unknown alphabet {alphabet!r}: choose one of "
                               f"{', '.join(ALPHABETS)}")
        if alphabet == self.alphabet:
            return self
        folder = self.directory / ALPHABETS[alphabet]
        files = _list_folder(folder)
        if not files:
            raise LexiconError(f"the lexicon has no {alphabet} alphabet (no letter files)",
                               path=folder)
        other = copy.copy(self)
        other.entries = dict(self.entries)
        other.letters = dict(self.letters)
        for gloss, path in files.items():
            other.entries[gloss] = other.letters[gloss] = Entry(gloss, "letter", path=path)
        other.alphabet = alphabet
        return other

    # ----------------------------------------------------------------------------- loading

    @classmethod
    def load(cls, directory: str | os.PathLike[str], *, strict: bool = True) -> Lexicon:
        """Load the lexicon in ``directory`` (its ``index.txt``; the clips later, on use).

        With ``strict`` (the default) a problem in ``index.txt`` raises; ``strict=False``
        keeps them in :attr:`index_problems` for :meth:`check` to report with the rest.

        Raises:
            LexiconError: the folder or its ``index.txt`` is missing or unreadable, or (strict)
                the index has problems.
        """
        directory = Path(directory)
        if not directory.is_dir():
            what = "no such lexicon folder" if not directory.exists() else "not a folder"
            raise LexiconError(what, path=directory)
        index_path = directory / "index.txt"
        if not index_path.exists() and not index_path.is_symlink():
            raise LexiconError("the lexicon has no index.txt", path=index_path)
        from ..xmlsafe import read_bytes

        raw = read_bytes(index_path, MAX_INDEX_BYTES, error=LexiconError, too_large=LexiconError)
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError as e:
            line = raw.count(b"\n", 0, e.start) + 1
            raise LexiconError("not UTF-8 text", path=index_path, line=line) from None
        if "\0" in text:
            # A NUL would reach a file name (os.stat refuses it) or hide in a lemma: the index
            # is text, and a NUL means it is not.
            line = text.count("\n", 0, text.index("\0")) + 1
            raise LexiconError("a NUL byte: not a text file", path=index_path, line=line)
        letters = _list_folder(directory / "letters")
        index = _parse_index(text, index_path, directory, letters)
        handshapes = _list_folder(directory / "handshapes")
        lex = cls(directory, index, handshapes, index_path)
        if strict and lex.index_problems:
            first = lex.index_problems[0]
            more = len(lex.index_problems) - 1
            suffix = f" (and {more} more; run 'signtrans lexicon check')" if more else ""
            raise LexiconError(first.message + suffix, first.path, first.line, first.item)
        return lex

    def __repr__(self) -> str:
        return f"Lexicon({os.fspath(self.directory)!r}, {len(self.entries)} entries)"

    # ------------------------------------------------------------------------------ lookup

    def lookup(self, lemmas: tuple[str, ...] | str) -> Entry | None:
        """The entry a lemma (or lemma sequence) maps to: exact first, then ignoring case."""
        key = lemma_key(lemmas) if isinstance(lemmas, str) else tuple(nfc(w) for w in lemmas)
        gloss = self._lemmas.get(key)
        if gloss is None:
            gloss = self._lemmas_lower.get(tuple(w.lower() for w in key))
        return self.entries.get(gloss) if gloss is not None else None

    def lookup_word(self, word: str, *, exact: bool = False) -> Entry | None:
        """:meth:`lookup` of one word, faster (the planner's hot path); ``exact`` skips the
        case-insensitive second try."""
        if not word.isascii():
            word = nfc(word)
        gloss = self._words.get(word)
        if gloss is None:
            if exact:
                return None
            gloss = self._words_lower.get(word.lower())
            if gloss is None:
                return None
        return self.entries[gloss]

    def is_dropped(self, lemma: str) -> bool:
        """Whether the simplified mode leaves ``lemma`` out."""
        if not lemma.isascii():
            lemma = nfc(lemma)
        return lemma in self.drop or lemma.lower() in self._drop_lower

    def leaves(self, gloss: str) -> tuple[str, ...]:
        """The glosses a gloss plays, in order: a compound's resolved parts, else itself.

        Expanded iteratively, so that no nesting can exhaust Python's stack, and bounded: at
        most :data:`MAX_COMPOUND_SIGNS` signs and :data:`MAX_COMPOUND_DEPTH` levels.

        Raises:
            LexiconError: an unknown gloss, a compound that contains itself, or one that
                nests too deep or expands to too many signs (naming ``gloss``'s index line).
        """
        entry = self._entry(gloss)
        if entry is None or entry.kind != "compound":
            return (gloss,)  # a sign, letter or number; or a repeated letter, for clip()
        index = self.index_path
        out: list[str] = []
        path = [gloss]
        parts = [iter(entry.parts)]
        while parts:
            part = next(parts[-1], None)
            if part is None:
                parts.pop()
                path.pop()
                continue
            sub = self._entry(part)
            if sub is None or sub.kind != "compound":
                if len(out) == MAX_COMPOUND_SIGNS:
                    raise LexiconError(f"compound expands to more than {MAX_COMPOUND_SIGNS} "
                                       "signs", index, entry.line, gloss)
                out.append(part)
                continue
            if part in path:
                cycle = " → ".join(path[path.index(part):] + [part])
                raise LexiconError(f"compound cycle {cycle}", index, sub.line, part)
            if len(path) == MAX_COMPOUND_DEPTH:
                raise LexiconError(f"compounds nest more than {MAX_COMPOUND_DEPTH} deep "
                                   f"({' → '.join(path[:2])} → … → {part})",
                                   index, entry.line, gloss)
            path.append(part)
            parts.append(iter(sub.parts))
        return tuple(out)

    def _entry(self, gloss: str) -> Entry | None:
        """The entry of ``gloss``; ``None`` for a repeated letter; raises when unknown."""
        entry = self.entries.get(gloss)
        if entry is not None:
            return entry
        if gloss.endswith(REPEAT) and gloss[: -len(REPEAT)] in self.letters:
            return None
        raise LexiconError("unknown gloss", path=self.directory, item=gloss)

    # ------------------------------------------------------------------------------- clips

    def _read(self, path: Path, name: str) -> Clip:
        """A file's clip as written (handshapes not expanded), cached until the file changes."""
        try:
            st = os.stat(path)
        except FileNotFoundError:
            raise LexiconError("file missing", path=path, item=name) from None
        except OSError as e:
            raise LexiconError(f"cannot read: {e.strerror or e}", path=path, item=name) from None
        stamp = (st.st_mtime_ns, st.st_size)
        cached = self._clips.get(path)
        if cached is not None and cached[0] == stamp:
            return cached[1]
        from ..xmlsafe import read_bytes

        clip, errors = validate_keyframes(read_bytes(path, MAX_KEYFRAME_BYTES), path, name=name)
        if errors:
            first = errors[0]
            more = f" (and {len(errors) - 1} more problems)" if len(errors) > 1 else ""
            raise type(first)(first.message + more, first.path, first.line, first.item)
        clip = replace(clip, name=name)
        self._clips[path] = (stamp, clip)
        return clip

    def handshape(self, name: str, hand: str = "P") -> dict[str, np.ndarray]:
        """The finger rotations of a named handshape for ``hand``: ``(4,) float64 w x y z``
        for each of the hand's 15 finger bones (those the file omits are straight: identity).

        The file is the right hand's; the left hand gets the mirror image (``mirror_name`` +
        ``mirror_rotation``).

        Raises:
            LexiconError: no such handshape, or the file sets bones other than the right
                hand's fingers.
            KeyframeError: the file is invalid.
        """
        import numpy as np

        from ..character.anatomy import mirror_rotation
        from ..character.bones import mirror_name
        from ..errors import OptionError

        if hand not in ("P", "L"):
            raise OptionError(f"hand must be 'P' or 'L', not {hand!r}")
        path = self.handshapes.get(name)
        if path is None:
            raise LexiconError("unknown handshape", path=self.directory / "handshapes", item=name)
        clip = self._read(path, name)
        problems = _handshape_problems(clip, path)
        if problems:
            raise problems[0].error()
        shape = {b: np.array([1.0, 0.0, 0.0, 0.0]) for b in finger_bones("P")}
        for k in clip.keyframes:
            shape.update(k.rotations)
        if hand == "P":
            return {b: q.copy() for b, q in shape.items()}
        return {mirror_name(b): mirror_rotation(q) for b, q in shape.items()}

    def resolve(self, clip: Clip) -> Clip:
        """``clip`` (read from any file) with its named handshapes expanded from this lexicon,
        as :meth:`clip` resolves the lexicon's own entries: one path, one set of checks, for
        every command that plays a clip (``preview`` and ``pose --from`` included).

        Raises:
            LexiconError: an unknown or invalid handshape, naming the clip's file and line.
        """
        keyframes = []
        for k in clip.keyframes:
            if not k.handshapes:
                keyframes.append(k)
                continue
            rotations: dict[str, np.ndarray] = {}
            for hand, name in k.handshapes.items():
                try:
                    rotations.update(self.handshape(name, hand))
                except LexiconError as e:
                    raise LexiconError(e.message, clip.source, k.line, clip.name) from None
            rotations.update(k.rotations)
            keyframes.append(replace(k, rotations=rotations))
        return replace(clip, keyframes=tuple(keyframes), resolved=True)

    def clip(self, gloss: str) -> Clip:
        """The fully resolved clip of a gloss: handshapes expanded into finger rotations; a
        compound's parts joined in order (a part's 0 ms first transition becomes
        :data:`PART_TRANSITION`); a repeated letter (``"L+"``) as :data:`REPEAT` says.

        Raises:
            LexiconError: an unknown gloss, a missing file, a cycle, an unknown handshape.
            KeyframeError: an invalid keyframe file.
        """
        entry = self._entry(gloss)
        if entry is None:  # repeated letter
            base = gloss[: -len(REPEAT)]
            for candidate in (gloss, REPEAT):
                if candidate in self.letters:
                    clip = self.resolve(self._read(self.letters[candidate].path, candidate))
                    return replace(clip, name=gloss)
            return replace(self.clip(base), name=gloss)
        if entry.kind == "compound":
            keyframes: list[Keyframe] = []
            for i, part in enumerate(self.leaves(gloss)):
                part_clip = self.clip(part)
                for j, k in enumerate(part_clip.keyframes):
                    if i > 0 and j == 0 and k.time == 0:
                        k = replace(k, time=PART_TRANSITION)
                    keyframes.append(k)
            # A compound is a sign too: the bounds of one keyframe file hold for the join.
            where = (self.index_path, entry.line, gloss)
            if len(keyframes) > MAX_KEYFRAMES:
                raise LexiconError(f"compound joins {len(keyframes)} keyframes, more than the "
                                   f"limit of {MAX_KEYFRAMES}", *where)
            duration = sum(k.time + k.hold for k in keyframes)
            if duration > MAX_CLIP_SECONDS:
                raise LexiconError(f"compound lasts {duration:g} s, more than the limit of "
                                   f"{MAX_CLIP_SECONDS:g} s", *where)
            return Clip(gloss, tuple(keyframes), os.fspath(self.index_path), {}, True)
        return self.resolve(self._read(entry.path, gloss))

    def provenance(self, gloss: str) -> str:
        """``"sourced"`` or ``"provisional"``: whether an entry's form comes from a source
        (design §3.1).

        A sign, number or letter file is provisional when its ``note`` or ``source`` says so
        (``note="provisional"``, ``source="provisional: …"``) or it names no source; a
        compound is sourced only if every part it plays is a sourced sign or number (a
        spelled name is not a sign). Reads the entry's file (cached like its clip).

        Raises:
            LexiconError: an unknown gloss, or a file that cannot be read.
        """
        entry = self._entry(gloss)
        if entry is None:  # a repeated letter
            return "provisional"
        if entry.kind == "compound":
            leaves = self.leaves(gloss)
            ok = all(self.entries.get(g) is not None and self.entries[g].kind != "letter"
                     and self.provenance(g) == "sourced" for g in leaves)
            return "sourced" if ok else "provisional"
        meta = self._read(entry.path, gloss).metadata
        note, source = meta.get("note", ""), meta.get("source", "")
        if not source or source.startswith("provisional") or note.startswith("provisional"):
            return "provisional"
        return "sourced"

    def clips_for(self, item: PlanItem) -> list[Clip]:
        """The resolved clips a plan item plays, in order (empty for pauses, dropped, skipped)."""
        return [self.clip(g) for g in item.clips]

    # ------------------------------------------------------------------------------- check

    def check(self) -> list[Problem]:
        """Read everything and return every problem (an empty list for a sound lexicon).

        Checks: ``index.txt`` syntax, duplicate glosses and lemmas; missing sign and number
        files; compounds' unknown parts and cycles; every keyframe file (letters, numbers,
        signs, handshapes) and its handshape references; handshape files that set anything but
        the right hand's fingers; files in ``signs/`` and ``numbers/`` that no index line names.
        """
        problems = list(self.index_problems)
        index = os.fspath(self.index_path)
        for name, path in self.handshapes.items():
            clip = self._check_file(path, name, problems)
            if clip is not None:
                problems += _handshape_problems(clip, path)
        for gloss, entry in self.entries.items():
            if entry.kind == "compound":
                for part in entry.parts:
                    if part not in self.entries and not (
                        part.endswith(REPEAT) and part[: -len(REPEAT)] in self.letters
                    ):
                        problems.append(Problem(f"unknown part {part!r}", index, entry.line, gloss))
                continue
            if entry.path is None:
                continue
            # Only a name that is not there is missing; a FIFO or a directory in its place is
            # reported by the reader, with what it is.
            if not entry.path.exists() and not entry.path.is_symlink():
                problems.append(
                    Problem(f"file missing: {_rel(entry.path, self.directory)}", index, entry.line, gloss)
                )
                continue
            clip = self._check_file(entry.path, gloss, problems)
            if clip is None:
                continue
            for k in clip.keyframes:
                for name in k.handshapes.values():
                    if name not in self.handshapes:
                        problems.append(
                            Problem(f"unknown handshape {name!r}", clip.source, k.line, gloss)
                        )
        # the other alphabets' letters are read too (they are played only on request)
        for folder in ALPHABETS.values():
            if folder == "letters":
                continue
            for gloss, path in _list_folder(self.directory / folder).items():
                self._check_file(path, gloss, problems)
        problems += self._compound_problems()
        for folder, kind in (("signs", "sign"), ("numbers", "number")):
            for gloss, path in _list_folder(self.directory / folder).items():
                entry = self.entries.get(gloss)
                if entry is None or entry.kind != kind:
                    problems.append(
                        Problem(f"no '{kind} {gloss}' line in index.txt names this file",
                                os.fspath(path), None, gloss)
                    )
                    self._check_file(path, gloss, problems)
        # Grouped by file, in line order: the order an editor walks through them.
        problems.sort(key=lambda p: (p.path or "", p.line or 0))
        return problems

    def _check_file(self, path: Path, name: str, problems: list[Problem]) -> Clip | None:
        from ..xmlsafe import read_bytes

        try:
            data = read_bytes(path, MAX_KEYFRAME_BYTES)
        except InputFileError as e:
            problems.append(Problem(e.message, e.path, e.line, name))
            return None
        try:
            clip, errors = validate_keyframes(data, path, name=name)
        except InputFileError as e:  # XMLSecurityError from the parser
            problems.append(Problem(e.message, e.path, e.line, name))
            return None
        problems += [Problem.from_error(e) for e in errors]
        return clip

    def _compound_problems(self) -> list[Problem]:
        """Cycles, compounds that nest too deep or expand to too many signs, and joins that
        break a sign's bounds: what :meth:`leaves` and :meth:`clip` would raise at run time.

        One walk over the compound graph, iterative (a 2,000-deep chain must not exhaust the
        stack), gives every compound its size in signs and its depth, both capped just above
        their limits. A compound over a limit is reported only where its own parts are within
        them: the compounds that use it fail for the same reason and are fixed with it.
        """
        index = os.fspath(self.index_path)
        problems: list[Problem] = []
        state: dict[str, int] = {}  # 1 = on the path, 2 = done
        shape: dict[str, tuple[int, int] | None] = {}  # signs, depth; None in or over a cycle
        reported: set[frozenset[str]] = set()
        cap_size, cap_depth = MAX_COMPOUND_SIGNS + 1, MAX_COMPOUND_DEPTH + 1

        def compound(gloss: str) -> Entry | None:
            entry = self.entries.get(gloss)
            return entry if entry is not None and entry.kind == "compound" else None

        for root, root_entry in self.entries.items():
            if root_entry.kind != "compound" or root in state:
                continue
            state[root] = 1
            path = [root]
            walk = [(root, iter(root_entry.parts))]
            acc = {root: [0, 0, False]}  # signs, deepest part, through a cycle
            while walk:
                gloss, parts = walk[-1]
                part = next(parts, None)
                if part is None:
                    walk.pop()
                    path.pop()
                    state[gloss] = 2
                    size, depth, cyclic = acc.pop(gloss)
                    shape[gloss] = None if cyclic else (size, min(depth + 1, cap_depth))
                    if walk:
                        self._merge(acc[walk[-1][0]], shape[gloss], cap_size)
                    continue
                sub = compound(part)
                if sub is None:
                    acc[gloss][0] = min(acc[gloss][0] + 1, cap_size)
                elif state.get(part) == 1:
                    cycle = path[path.index(part):] + [part]
                    key = frozenset(cycle)
                    if key not in reported:
                        reported.add(key)
                        problems.append(Problem(f"compound cycle {' → '.join(cycle)}", index,
                                                sub.line, part))
                    acc[gloss][2] = True
                elif state.get(part) == 2:
                    self._merge(acc[gloss], shape[part], cap_size)
                else:
                    state[part] = 1
                    path.append(part)
                    acc[part] = [0, 0, False]
                    walk.append((part, iter(sub.parts)))

        def over(gloss: str) -> bool:
            s = shape.get(gloss)
            return s is not None and (s[0] > MAX_COMPOUND_SIGNS or s[1] > MAX_COMPOUND_DEPTH)

        for gloss, s in shape.items():
            if s is None:
                continue
            entry = self.entries[gloss]
            if over(gloss):
                if any(over(p) for p in entry.parts if compound(p) is not None):
                    continue
                size, depth = s
                if size > MAX_COMPOUND_SIGNS:
                    exact = sum(shape[p][0] if compound(p) else 1 for p in entry.parts)
                    problems.append(Problem(f"compound expands to {exact} signs, more than the "
                                            f"limit of {MAX_COMPOUND_SIGNS}", index, entry.line,
                                            gloss))
                if depth > MAX_COMPOUND_DEPTH:
                    problems.append(Problem(f"compounds nest more than {MAX_COMPOUND_DEPTH} "
                                            "deep here", index, entry.line, gloss))
                continue
            try:
                self.clip(gloss)  # the join's own bounds (keyframes, duration)
            except InputFileError as e:
                # Only what is wrong with the compound itself: a part's file reports its own.
                if e.path == index and e.item == gloss:
                    problems.append(Problem.from_error(e))
        return problems

    @staticmethod
    def _merge(acc: list, part: tuple[int, int] | None, cap_size: int) -> None:
        """Add a compound part's (signs, depth) to its parent's running total."""
        if part is None:
            acc[2] = True
        else:
            acc[0] = min(acc[0] + part[0], cap_size)
            acc[1] = max(acc[1], part[1])


def _rel(path: Path, directory: Path) -> str:
    try:
        return os.fspath(path.relative_to(directory))
    except ValueError:
        return os.fspath(path)


def _handshape_problems(clip: Clip, path: Path) -> list[Problem]:
    """A handshape file sets the right hand's finger bones, in one keyframe, and nothing else."""
    allowed = set(finger_bones("P"))
    src = os.fspath(path)
    problems = []
    if len(clip.keyframes) != 1:
        problems.append(
            Problem(f"a handshape has one keyframe, not {len(clip.keyframes)}", src,
                    clip.keyframes[1].line if len(clip.keyframes) > 1 else None, clip.name)
        )
    for k in clip.keyframes:
        for bone in k.rotations:
            if bone not in allowed:
                problems.append(
                    Problem(f"a handshape sets only the right hand's fingers, not {bone!r}",
                            src, k.lines.get(bone, k.line), clip.name)
                )
        if k.handshapes or k.placements:
            problems.append(
                Problem("a handshape cannot use <handshape> or <place>", src, k.line, clip.name)
            )
    return problems


def check_lexicon(directory: str | os.PathLike[str]) -> list[Problem]:
    """Every problem of the lexicon in ``directory`` (``signtrans lexicon check``).

    A folder that cannot be loaded at all gives one problem.
    """
    try:
        return Lexicon.load(directory, strict=False).check()
    except LexiconError as e:
        return [Problem.from_error(e)]
