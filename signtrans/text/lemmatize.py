"""Lemmatisation: simplemma's Czech answers, reached through a prepared on-disk index.

simplemma keeps its Czech dictionary lzma-compressed; decoding it costs about 0.7 s, more than
the whole budget of a cold ``signtrans --gloss``. So the dictionary is decoded once, written as
a sorted, memory-mapped index file under the user's cache directory, and every later process
binary-searches that file: a handful of look-ups take a millisecond, and nothing is decoded
that is not asked for.

The index only replaces simplemma's *storage*. Answers stay simplemma's own: a word found in
the dictionary (as written, or with its first letter's case swapped, which is what simplemma
tries first) is answered straight from the index; any other word goes through simplemma's own
``DefaultStrategy`` (rules, hyphen removal, affixes, …) with the index plugged in as its
dictionary, so ``lemma(w) or w == simplemma.lemmatize(w, "cs")`` for every word (tested on the
corpus).

The index file is keyed by a digest of simplemma's data file and version (a new simplemma release
gets a new file), built atomically (written beside the target, then renamed), and, where the cache
directory cannot be written, simplemma's in-memory dictionary is used instead.
"""

from __future__ import annotations

import os
import sys
import threading
import unicodedata
from collections.abc import Iterator, Mapping
from functools import cache
from pathlib import Path
from typing import Protocol, runtime_checkable

from ..cache import cache_dir  # shared with the model cache; re-exported here

__all__ = [
    "Lemmatizer",
    "SimplemmaLemmatizer",
    "OverridingLemmatizer",
    "LemmaIndex",
    "default_lemmatizer",
    "cache_dir",
    "index_path",
    "build_index",
    "prepare_index",
]

LANG = "cs"
_MAGIC = b"SGTLEX01"
#: Bumped whenever the file layout changes, so that old files are never misread.
_FORMAT = 1
_HEADER = len(_MAGIC) + 8  # magic, byte-order tag (4), entry count (4)


@runtime_checkable
class Lemmatizer(Protocol):
    """Anything that gives a word's base form.

    ``lemma`` returns ``None`` when it does not know the word; the caller then keeps the word
    itself (which is also what simplemma does for Czech).
    """

    def lemma(self, word: str) -> str | None:
        """The base form of ``word``, or ``None`` if unknown."""
        ...


def _simplemma_data_file() -> Path | None:
    """simplemma's Czech data file, found without importing simplemma (that costs 40 ms)."""
    import importlib.util

    try:
        spec = importlib.util.find_spec("simplemma")
    except (ImportError, ValueError):
        return None
    if spec is None or spec.origin is None:
        return None
    path = Path(spec.origin).parent / "strategies" / "dictionaries" / "data" / f"{LANG}.plzma"
    return path if path.is_file() else None


@cache
def _data_digest(data_file: Path) -> str:
    import hashlib

    digest = hashlib.blake2b(digest_size=8)
    digest.update(f"format {_FORMAT}\n".encode())
    digest.update(data_file.read_bytes())
    # simplemma's version too: a release may change how the same data is read.
    metadata = data_file.parents[3] / "__metadata__.py"
    if metadata.is_file():
        digest.update(metadata.read_bytes())
    return digest.hexdigest()


def index_path(directory: Path | None = None) -> Path:
    """Where the index for the installed simplemma lives (it may not exist yet).

    Raises:
        SigntransError: if simplemma is not installed.
    """
    data_file = _simplemma_data_file()
    if data_file is None:
        from ..errors import SigntransError

        raise SigntransError("simplemma is not installed; install it with `pip install simplemma`")
    directory = cache_dir() if directory is None else Path(directory)
    return directory / f"lemmas-{LANG}-{_data_digest(data_file)}.idx"


def _encode(text: str) -> bytes:
    # Lone surrogates can reach us from arbitrary input; they never match a dictionary key but
    # must not raise.
    return text.encode("utf-8", "surrogatepass")


def _index_bytes(entries: Mapping[str, str]) -> bytes:
    """The index file's content for ``entries`` (form → lemma)."""
    from array import array

    records = sorted((_encode(k), _encode(v)) for k, v in entries.items())
    offsets = array("I", [0])
    chunks: list[bytes] = []
    position = 0
    for key, value in records:
        record = key + b"\0" + value
        chunks.append(record)
        position += len(record)
        offsets.append(position)
    tag = b"LE\0\0" if sys.byteorder == "little" else b"BE\0\0"
    count = array("I", [len(records)]).tobytes()
    return _MAGIC + tag + count + offsets.tobytes() + b"".join(chunks)


def _simplemma_dictionary() -> Mapping[str, str]:
    """simplemma's Czech dictionary, freshly decoded (not kept in simplemma's own cache)."""
    from simplemma.strategies.dictionaries.dictionary_factory import DefaultDictionaryFactory

    return DefaultDictionaryFactory(cache_max_size=1).get_dictionary(LANG)


def build_index(path: Path, entries: Mapping[str, str] | None = None) -> Path:
    """Write the index for ``entries`` (default: simplemma's Czech dictionary) to ``path``.

    The file appears atomically: it is written under a temporary name in the same directory and
    renamed, so a concurrent reader sees either no file or a complete one.

    Raises:
        OSError: if the directory cannot be written.
    """
    if entries is None:
        entries = _simplemma_dictionary()
    content = _index_bytes(entries)
    from ..fileio import atomic_file

    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_file(path, fsync=True) as handle:
        handle.write(content)
    return path


def prepare_index(directory: Path | None = None) -> Path:
    """Make sure the index exists (build it now if missing or damaged) and return its path:
    for an install step or a container image, so that no user's first run pays for it.

    Raises:
        OutputError: the index cannot be written.
    """
    path = index_path(directory)
    try:
        LemmaIndex.open(path).close()
        return path
    except (OSError, ValueError):
        pass  # missing, unreadable or damaged: (re)build it
    try:
        return build_index(path)
    except OSError as err:
        from ..errors import OutputError

        raise OutputError(f"{path}: cannot write the lemma index: {err.strerror or err}") from None


class LemmaIndex(Mapping[str, str]):
    """A read-only form → lemma mapping over a memory-mapped index file (or its bytes).

    Layout: magic, byte-order tag, ``n`` (uint32), ``n + 1`` record end offsets (uint32), then
    the records ``key \\0 value`` sorted by the UTF-8 bytes of the key. A look-up is a binary
    search; the keys met on the first levels of the search are the same for every word, so
    they are remembered.
    """

    __slots__ = ("_buffer", "_view", "_offsets", "_base", "_count", "_mmap", "_seen", "source")

    #: How many levels of the binary search keep their keys in memory (at most 2**levels keys).
    REMEMBERED_LEVELS = 11

    def __init__(self, buffer, source: str = "<memory>") -> None:
        self.source = source
        self._mmap = None
        tag = b"LE\0\0" if sys.byteorder == "little" else b"BE\0\0"
        if len(buffer) < _HEADER or buffer[: len(_MAGIC)] != _MAGIC or buffer[8:12] != tag:
            raise ValueError(f"{source}: not a lemma index for this machine")
        count = int.from_bytes(buffer[12:16], sys.byteorder)
        table_end = _HEADER + 4 * (count + 1)
        if len(buffer) < table_end:
            raise ValueError(f"{source}: truncated lemma index")
        # Checked before any memoryview exists: an exported view would keep the caller from
        # closing the mmap of a damaged file (BufferError), and the index could not be rebuilt.
        last = int.from_bytes(buffer[table_end - 4 : table_end], sys.byteorder)
        if len(buffer) - table_end != last:
            raise ValueError(f"{source}: truncated lemma index")
        self._view = memoryview(buffer)
        self._offsets = self._view[_HEADER:table_end].cast("I")
        self._base = table_end
        self._count = count
        self._buffer = buffer
        self._seen: dict[int, bytes] = {}

    @classmethod
    def open(cls, path: Path) -> LemmaIndex:
        """Memory-map the index file at ``path``, once it is known to be complete.

        The header and the end of the offset table are read first and must account for the
        file's size exactly; only then is the file mapped, and only that many bytes. A partial
        or truncated file is never mapped: touching a mapped page that lies past the end of
        its file is SIGBUS, not an exception.

        Raises:
            OSError: if the file cannot be read; ValueError: if it is not a valid index.
        """
        import mmap

        with open(path, "rb") as handle:
            fd = handle.fileno()
            size = os.fstat(fd).st_size
            expected = cls._expected_size(os.pread(fd, _HEADER, 0), fd, path)
            if size != expected:
                raise ValueError(f"{path}: truncated lemma index ({size} of {expected} bytes)")
            mapped = mmap.mmap(fd, size, access=mmap.ACCESS_READ)
        try:
            index = cls(mapped, source=os.fspath(path))
        except ValueError:
            mapped.close()
            raise
        index._mmap = mapped
        return index

    @staticmethod
    def _expected_size(header: bytes, fd: int, path) -> int:
        """The size the file must have, from its header and last record offset (read with
        ``pread``, not through a map)."""
        tag = b"LE\0\0" if sys.byteorder == "little" else b"BE\0\0"
        if len(header) < _HEADER or header[: len(_MAGIC)] != _MAGIC or header[8:12] != tag:
            raise ValueError(f"{path}: not a lemma index for this machine")
        count = int.from_bytes(header[12:16], sys.byteorder)
        table_end = _HEADER + 4 * (count + 1)
        last = os.pread(fd, 4, table_end - 4)
        if len(last) < 4:
            raise ValueError(f"{path}: truncated lemma index")
        return table_end + int.from_bytes(last, sys.byteorder)

    def _record(self, i: int) -> bytes:
        return self._buffer[self._base + self._offsets[i] : self._base + self._offsets[i + 1]]

    def get_bytes(self, key: bytes) -> bytes | None:
        """The lemma stored for ``key`` (UTF-8), or ``None``."""
        if b"\0" in key:
            return None
        buffer, offsets, base, seen = self._buffer, self._offsets, self._base, self._seen
        low, high = 0, self._count
        depth = 0
        while low < high:
            middle = (low + high) >> 1
            probe = seen.get(middle)
            if probe is None:
                record = buffer[base + offsets[middle] : base + offsets[middle + 1]]
                probe = record[: record.index(0)]
                if depth < self.REMEMBERED_LEVELS:
                    seen[middle] = probe
            if probe == key:
                start = base + offsets[middle] + len(probe) + 1
                return buffer[start : base + offsets[middle + 1]]
            if probe < key:
                low = middle + 1
            else:
                high = middle
            depth += 1
        return None

    def get(self, key: str, default=None):  # type: ignore[override]
        value = self.get_bytes(_encode(key))
        return value.decode("utf-8", "surrogatepass") if value is not None else default

    def __getitem__(self, key: str) -> str:
        value = self.get(key)
        if value is None:
            raise KeyError(key)
        return value

    def __contains__(self, key: object) -> bool:
        return isinstance(key, str) and self.get_bytes(_encode(key)) is not None

    def __iter__(self) -> Iterator[str]:
        for i in range(self._count):
            record = self._record(i)
            yield record[: record.index(0)].decode("utf-8", "surrogatepass")

    def __len__(self) -> int:
        return self._count

    def close(self) -> None:
        """Release the memory map (the index is unusable afterwards)."""
        self._offsets.release()
        self._view.release()
        if self._mmap is not None:
            self._mmap.close()
            self._mmap = None


class _IndexDictionaryFactory:
    """simplemma's ``DictionaryFactory`` protocol, answered by our index."""

    __slots__ = ("_dictionary",)

    def __init__(self, dictionary: Mapping[str, str]) -> None:
        self._dictionary = dictionary

    def get_dictionary(self, lang: str) -> Mapping[str, str]:
        if lang != LANG:
            raise ValueError(f"Unsupported language: {lang}")
        return self._dictionary


def _has_apostrophe(word: str) -> bool:
    return "'" in word or "\u2019" in word or "\u02bc" in word


class SimplemmaLemmatizer:
    """simplemma's Czech lemmatiser (``greedy=False``, its default) over the on-disk index.

    Args:
        directory: where the index file lives (default :func:`cache_dir`); ``False`` skips the
            index and uses simplemma's in-memory dictionary (about 0.7 s to load).

    ``source`` says which storage answered: ``"index"``, ``"memory"`` (the index could not be
    built or read) or ``None`` before the first look-up.
    """

    def __init__(self, directory: Path | str | None | bool = None) -> None:
        self._directory = directory
        self._dictionary: Mapping[str, str] | None = None
        self._strategy = None
        self._lock = threading.Lock()
        self.source: str | None = None

    def _load(self) -> Mapping[str, str]:
        with self._lock:
            if self._dictionary is None:
                self._dictionary = self._open()
            return self._dictionary

    def _open(self) -> Mapping[str, str]:
        if self._directory is not False:
            found = self._open_index()
            if isinstance(found, LemmaIndex):
                self.source = "index"
                return found
            if found is not None:  # decoded for an index that could not be written
                self.source = "memory"
                return found
        try:
            from simplemma.strategies.dictionaries.dictionary_factory import (
                DEFAULT_DICTIONARY_FACTORY,
            )
        except ImportError:
            from ..errors import SigntransError

            raise SigntransError(
                "simplemma is not installed; install it with `pip install simplemma`"
            ) from None
        self.source = "memory"
        return DEFAULT_DICTIONARY_FACTORY.get_dictionary(LANG)

    def _open_index(self) -> Mapping[str, str] | None:
        """The index file, built if missing or damaged. Where no cache can be used (no home
        directory, a read-only or full disk) the translation must still work: then the
        dictionary decoded for the build is returned as it is (or ``None`` if none was
        decoded), and the skipped cache is reported."""
        from ..cache import report_skipped

        directory = None if self._directory in (None, True) else Path(self._directory)
        try:
            path = index_path(directory)
        except (OSError, RuntimeError) as err:  # RuntimeError: Path.home() failed
            report_skipped(f"cannot place the lemma index ({err}); using simplemma's "
                           "in-memory dictionary (slower start)")
            return None
        try:
            return LemmaIndex.open(path)
        except (OSError, ValueError):
            pass  # missing, or damaged (a disk error, another machine's byte order): rebuild
        entries = _simplemma_dictionary()
        try:
            build_index(path, entries)
            return LemmaIndex.open(path)
        except (OSError, ValueError) as err:
            reason = err.strerror if isinstance(err, OSError) and err.strerror else err
            report_skipped(f"{path}: cannot write the lemma index ({reason}); using simplemma's "
                           "in-memory dictionary (slower start)")
            return entries

    def _full_pipeline(self, word: str) -> str | None:
        if self._strategy is None:
            from simplemma.strategies import DefaultStrategy

            self._strategy = DefaultStrategy(
                dictionary_factory=_IndexDictionaryFactory(self._load())
            )
        return self._strategy.get_lemma(word, LANG)

    def lemma(self, word: str) -> str | None:
        """simplemma's lemma for ``word``, or ``None`` where simplemma would keep the word."""
        if not word:
            return None
        word = unicodedata.normalize("NFC", word)
        if word.isnumeric():
            return word
        dictionary = self._dictionary if self._dictionary is not None else self._load()
        # The same two probes simplemma's DictionaryLookupStrategy makes first, without importing
        # simplemma at all: most words end here.
        if not _has_apostrophe(word):
            found = dictionary.get(word)
            if found is not None:
                return found
            cased = word.lower() if word[:1].isupper() else word.capitalize()
            found = dictionary.get(cased)
            if found is not None:
                return found
        return self._full_pipeline(word)


class OverridingLemmatizer:
    """A lemmatiser whose answers are corrected by a table of word forms.

    Args:
        base: the lemmatiser asked for every word the table does not list.
        overrides: lower-case word form → lemma (default: :data:`~.overrides.LEMMA_OVERRIDES`).
    """

    def __init__(self, base: Lemmatizer, overrides: Mapping[str, str] | None = None) -> None:
        if overrides is None:
            from .overrides import LEMMA_OVERRIDES

            overrides = LEMMA_OVERRIDES
        self.base = base
        self.overrides = dict(overrides)

    def lemma(self, word: str) -> str | None:
        """The table's lemma for ``word`` (any case), else the base lemmatiser's."""
        fixed = self.overrides.get(word.lower())
        if fixed is not None:
            return fixed
        return self.base.lemma(word)


@cache
def default_lemmatizer() -> OverridingLemmatizer:
    """The shared default: simplemma over the cached index, corrected by the override table."""
    return OverridingLemmatizer(SimplemmaLemmatizer())
