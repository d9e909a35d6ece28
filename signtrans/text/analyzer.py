"""Czech text → tokens: scanning, merging (numbers, abbreviations), sentences, normalisation, lemmas.

Three generator stages, so that any amount of text streams through in bounded memory:

1. **scan**: a regular expression cuts the text into raw pieces (words, digit runs, URLs,
   e-mail addresses, punctuation, emoji clusters, single other characters); whitespace and
   invisible characters between them are only measured (adjacent, one space, a line break, a
   blank line). Nothing else is ever dropped.
2. **merge**: a small look-ahead joins pieces that are one token to a signer: ``1 250``,
   ``1. 5. 2024``, ``21.`` (ordinal), ``dvacet jedna``, ``tj.``, ``s. r. o.``, ``J.``.
3. **sentences and normalisation**: sentence boundaries (after . ! ? … unless a lower-case word
   follows; never after a listed abbreviation or an initial; always at a blank line), then each
   token's ``norm``, ``lemma`` and ``is_proper``.
"""

from __future__ import annotations

import re
import unicodedata
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import replace
from functools import cache, lru_cache

from ..errors import TextError
from . import normalize as nz
from . import numbers as nb
from .lemmatize import Lemmatizer
from .pronouns import TY_CLITICS, is_pronoun_ty
from .tokens import Token

__all__ = ["Analyzer", "tokenize", "sentences", "MAX_LEMMATIZED_LENGTH"]

#: Longer words are not lemmatised: their lemma is their normalised form. The longest Czech
#: words have about 30 letters ("nejneobhospodařovávatelnějšími"), and simplemma's fallback
#: strategies cost time in proportion to the length of an unknown word.
MAX_LEMMATIZED_LENGTH = 40
#: Text is scanned in pieces that end at whitespace; a piece without any whitespace is cut at
#: this many characters.
_MAX_PIECE = 1 << 20

# Gap classes: what separates a raw piece from the one before it.
_ADJACENT, _SPACE, _WIDE, _NEWLINE, _BLANK = range(5)
_SINGLE_SPACES = frozenset(" \u00a0\u2009\u202f")

_MARKS = "\u0300-\u036f\u0483-\u0489\u0591-\u05c7\u0610-\u061a\u064b-\u065f\u0670\u06d6-\u06ed" \
    "\u0900-\u0903\u093a-\u094f\u0951-\u0957\u0962\u0963\u0981-\u0983\u09bc-\u09d7\u0e31" \
    "\u0e34-\u0e3a\u0e47-\u0e4e\u1ab0-\u1aff\u1dc0-\u1dff\u20d0-\u20ff\u3099\u309a\ufe20-\ufe2f"
_EXTEND = "\ufe0e\ufe0f\u20e3\U0001f3fb-\U0001f3ff\U000e0020-\U000e007f" + _MARKS


@cache
def _scanner() -> re.Pattern[str]:
    # Every part that could run on is bounded (the e-mail's local part, as RFC 5321 does), so
    # a long run like "a.a.a.…" costs linear time, not a scan to its end at every position.
    inner = f"[\\w{_MARKS}{nz.INVISIBLE}]"
    return re.compile(
        rf"""
        (?P<url>(?:(?:https?|ftp)://|www\.)[^\s<>"„“”«»]*[^\s<>"„“”«».,;:!?)'’])
        |(?P<email>[\w.+-]{{1,64}}@[\w-]{{1,63}}(?:\.[\w-]{{1,63}}){{1,8}})
        |(?P<num>[0-9]+(?:[.,:][0-9]+)*)
        |(?P<word>[^\W\d_]{inner}*(?:['’ʼ\-‐‑]{inner}+)*)
        |(?P<run>\.{{2,}}|[?!]{{2,}}|[-‐‑‒–—―]{{2,}})
        |(?P<other>[\U0001f1e6-\U0001f1ff]{{2}}|[^\s{nz.INVISIBLE}{nz.CONTROLS}](?:[{_EXTEND}]|\u200d[^\s{nz.CONTROLS}])*)
        """,
        re.VERBOSE,
    )


def _newlines(gap: str) -> int:
    # "\r\n" and "\n" count once per line; a lone "\r" (old Mac files) too; U+2029 separates
    # paragraphs.
    return (gap.count("\n") or gap.count("\r")) + gap.count("\u2028") + 2 * gap.count("\u2029")


def _gap_class(gap: str) -> int:
    if not gap:
        return _ADJACENT
    if len(gap) == 1 and gap in _SINGLE_SPACES:
        return _SPACE
    newlines = _newlines(gap)
    if newlines >= 2:
        return _BLANK
    return _NEWLINE if newlines else _WIDE


class _Raw:
    """A raw piece from the scanner (``kind``: url, email, num, word, run, other).

    ``gap`` is the class of the whitespace before it; ``space`` that whitespace itself when it
    is short (merged tokens spanning it keep their exact surface), else ``None``.
    """

    __slots__ = ("kind", "start", "end", "text", "gap", "space")

    def __init__(self, kind: str, start: int, end: int, text: str, gap: int, space) -> None:
        self.kind, self.start, self.end, self.text = kind, start, end, text
        self.gap, self.space = gap, space


def _scan(source: str | Iterable[str]) -> Iterator[_Raw]:
    pattern = _scanner()
    pieces: Iterable[str] = (source,) if isinstance(source, str) else source
    base = 0  # offset of buffer[0] in the whole text
    buffer = ""
    tail = ""  # whitespace after the last piece, carried into the next buffer (shortened)
    first = True
    iterator = iter(pieces)
    done = False
    while not done:
        try:
            chunk = next(iterator)
        except StopIteration:
            done = True
            chunk = ""
        if not isinstance(chunk, str):
            raise TextError(f"text must be str, got {type(chunk).__name__}")
        buffer += chunk
        if done:
            cut = len(buffer)
        else:
            cut = max(buffer.rfind(" "), buffer.rfind("\n"), buffer.rfind("\t"))
            if cut <= 0:
                if len(buffer) < _MAX_PIECE:
                    continue
                cut = len(buffer)
        block = buffer[:cut] if cut < len(buffer) else buffer
        last = 0
        for match in pattern.finditer(block):
            start = match.start()
            gap = block[last:start]
            if tail:
                gap = tail + gap
                tail = ""
            if first:
                first = False
                gap_class = _gap_class(gap) if gap else _NEWLINE  # the text's start is a line start
            else:
                gap_class = _gap_class(gap)
            last = match.end()
            yield _Raw(match.lastgroup or "other", base + start, base + last, match[0], gap_class,
                       gap if len(gap) <= 8 else None)
        rest = block[last:]
        tail = tail + rest if len(tail) + len(rest) <= 64 else _shorten_gap(tail + rest)
        buffer = buffer[cut:]
        base += cut


def _shorten_gap(gap: str) -> str:
    """A short stand-in for a long run of whitespace, of the same gap class."""
    return "  " + "\n" * min(_newlines(gap), 2)


class _Item:
    """A merged token before normalisation."""

    __slots__ = ("kind", "subkind", "start", "end", "surface", "gap", "norm", "lemma", "value")

    def __init__(self, kind, subkind, start, end, surface, gap, norm=None, lemma=None, value=None):
        self.kind, self.subkind = kind, subkind
        self.start, self.end, self.surface, self.gap = start, end, surface, gap
        self.norm, self.lemma, self.value = norm, lemma, value


_MONTHS = frozenset(
    "ledna února března dubna května června července srpna září října listopadu prosince".split()
)
_DAY_MONTH = re.compile(r"\d{1,2}\.\d{1,2}")
_SHORT = re.compile(r"\d{1,2}")
_YEAR = re.compile(r"\d{4}")
_DIGITS3 = re.compile(r"\d{3}")
_LAST_GROUP = re.compile(r"\d{3}(?:,\d+)?")
_MINUS = frozenset("-−")


def _merge(raws: Iterator[_Raw], expand: bool, number_words: bool) -> Iterator[_Item]:
    window: deque[_Raw] = deque()

    def take(n: int) -> list[_Raw]:
        return [window.popleft() for _ in range(n)]

    previous_word = ""  # the word just before, lower-cased ("" after anything else)
    previous_name = False  # the word just before is capitalised (a name, for "Karel IV.")
    while True:
        while len(window) < 10:
            nxt = next(raws, None)
            if nxt is None:
                break
            window.append(nxt)
        if not window:
            return
        t = window[0]
        item: _Item | None = None
        if t.kind == "num":
            item = _merge_number(window, take, previous_word)
        elif t.kind == "word":
            item = _merge_word(window, take, expand, number_words, previous_name)
        elif (
            t.kind == "other"
            and t.text in _MINUS
            and t.gap != _ADJACENT  # "1990-2000" is a range, "a -5" a negative number
            and len(window) > 1
            and window[1].kind == "num"
            and window[1].gap == _ADJACENT
        ):
            minus = window.popleft()
            item = _merge_number(window, take, "")
            if item.subkind in ("cardinal", "decimal"):
                item.start, item.surface, item.gap = minus.start, minus.text + item.surface, minus.gap
                item.value = "-" + item.value
                item.norm = item.lemma = "-" + item.norm
            else:
                yield _simple_item(minus, window)
        if item is None:
            item = _simple_item(take(1)[0], window)
        previous_word = item.surface.lower() if item.kind == "word" else ""
        previous_name = item.kind == "word" and item.surface[:1].isupper()
        yield item


def _simple_item(raw: _Raw, window: deque[_Raw]) -> _Item:
    text = raw.text
    if raw.kind in ("url", "email"):
        return _Item("symbol", raw.kind, raw.start, raw.end, text, raw.gap, text, text)
    if raw.kind == "word":
        return _Item("word", "", raw.start, raw.end, text, raw.gap)
    if raw.kind == "run":
        norm = nz.normalize_punct(text)
        return _Item("punct", nz.punct_subkind(norm), raw.start, raw.end, text, raw.gap, norm, norm)
    # a single character or an emoji cluster
    if text == "°" and window and window[0].kind == "word" and window[0].text == "C" \
            and window[0].gap == _ADJACENT:
        c = window.popleft()
        norm, lemma = nz.SYMBOL_WORDS["°C"]
        return _Item("word", "symbol", raw.start, c.end, text + "C", raw.gap, norm, lemma)
    if text in nz.SYMBOL_WORDS:
        norm, lemma = nz.SYMBOL_WORDS[text]
        return _Item("word", "symbol", raw.start, raw.end, text, raw.gap, norm, lemma)
    category = unicodedata.category(text[0])
    if category[0] == "P":
        norm = nz.normalize_punct(text)
        return _Item("punct", nz.punct_subkind(norm), raw.start, raw.end, text, raw.gap, norm, norm)
    if text in nz.DASHES:  # the minus sign is a symbol (Sm) but reads as a dash between words
        return _Item("punct", "pause", raw.start, raw.end, text, raw.gap, "–", "–")
    code = ord(text[0])
    emoji = category == "So" and (code >= 0x1F000 or 0x2600 <= code <= 0x27BF) or (
        0x1F1E6 <= code <= 0x1F1FF
    )
    norm = unicodedata.normalize("NFC", text)
    return _Item("symbol", "emoji" if emoji else "other", raw.start, raw.end, text, raw.gap,
                 norm, norm)


def _is_dot(raw: _Raw | None) -> bool:
    return raw is not None and raw.kind == "other" and raw.text == "." and raw.gap == _ADJACENT


def _at(window: deque[_Raw], i: int) -> _Raw | None:
    return window[i] if i < len(window) else None


# Czech writes times with a dot too ("ve 14.30", "14.30 hod."): read H.MM as a time after
# these words or before these units.
_TIME_BEFORE = frozenset({"v", "ve", "od", "do", "kolem", "před", "po", "okolo", "mezi"})
_TIME_AFTER = frozenset({"hod", "h", "hodin", "hodiny"})
_DOT_TIME = re.compile(r"\d{1,2}\.\d{2}")


def _merge_number(
    window: deque[_Raw], take: Callable[[int], list[_Raw]], previous_word: str
) -> _Item:
    t = window[0]
    text = t.text
    n1, n2, n3, n4, n5 = (_at(window, i) for i in range(1, 6))

    def done(count: int, subkind: str, norm: str, value: str) -> _Item:
        parts = take(count)
        if subkind in ("cardinal", "decimal") and window:
            # "5 tisíc", "2,5 milionu": the scale word belongs to the number.
            scale = window[0]
            entry = nb.NUMBER_WORDS.get(scale.text.lower()) if scale.kind == "word" else None
            if entry is not None and entry[0] == "scale" and scale.gap in (_SPACE, _WIDE) \
                    and scale.space is not None and len(value) < 30:
                parts.append(window.popleft())
                value = nb.scale_value(value, entry[1])
                subkind = "decimal" if "." in value else "cardinal"
                norm = value.replace(".", ",")
        item = _Item("number", subkind, parts[0].start, parts[-1].end, "", parts[0].gap, norm,
                     norm, value)
        item.surface = _join(parts)
        return item

    # Dates: 1.5.2024 | 1.5. 2024 | 1. 5. 2024 | 1. 5.
    if _DAY_MONTH.fullmatch(text) and _is_dot(n1):
        day, month = text.split(".")
        year = None
        if n2 is not None and n2.kind == "num" and n2.gap == _SPACE and _YEAR.fullmatch(n2.text):
            year = n2.text
        value = nb.date_value(day, month, year)
        if value:
            return done(3 if year else 2, "date", _date_norm(day, month, year), value)
    if "." in text and text.count(".") == 2:
        day, month, year = text.split(".")
        if _SHORT.fullmatch(day) and _SHORT.fullmatch(month) and _YEAR.fullmatch(year):
            value = nb.date_value(day, month, year)
            if value:
                return done(1, "date", _date_norm(day, month, year), value)
    if (
        _SHORT.fullmatch(text)
        and _is_dot(n1)
        and n2 is not None
        and n2.kind == "num"
        and n2.gap in (_ADJACENT, _SPACE)
        and _SHORT.fullmatch(n2.text)
        and _is_dot(n3)
    ):
        year = None
        if (
            n4 is not None
            and n4.kind == "num"
            and n4.gap in (_ADJACENT, _SPACE)
            and _YEAR.fullmatch(n4.text)
            and not _is_dot(n5)
        ):
            year = n4.text
        value = nb.date_value(text, n2.text, year)
        if value:
            return done(5 if year else 4, "date", _date_norm(text, n2.text, year), value)
    if _DOT_TIME.fullmatch(text) and not _is_dot(n1):
        after = n1.text.lower() if n1 is not None and n1.kind == "word" else ""
        if previous_word in _TIME_BEFORE or after in _TIME_AFTER:
            value = nb.time_value(text.replace(".", ":"))
            if value:
                return done(1, "time", text.replace(".", ":"), value)
    if ":" in text:
        value = nb.time_value(text)
        if value:
            return done(1, "time", text, value)
        return done(1, "ratio", text, text)
    # Thousands in groups of three: 1 250 | 1 250 000 | 1 250,5
    if _SHORT.fullmatch(text) or len(text) == 3 and text.isdigit():
        count = 1
        while True:
            nxt = _at(window, count)
            if nxt is None or nxt.kind != "num" or nxt.gap != _SPACE:
                break
            if _DIGITS3.fullmatch(nxt.text):
                count += 1
                continue
            if _LAST_GROUP.fullmatch(nxt.text):
                count += 1
            break
        if count > 1:
            parts = list(window)[:count]
            digits = "".join(p.text for p in parts)
            if "," in digits:
                value = nb.decimal_value(digits)
                return done(count, "decimal", digits, value or digits)
            return done(count, "cardinal", digits, _strip_zeros(digits))
    grouped = nb.group_digits(text)
    if grouped is not None:
        return done(1, "cardinal", grouped, _strip_zeros(grouped))
    if "." in text or "," in text:
        value = nb.decimal_value(text)
        if value:
            return done(1, "decimal", text.replace(".", ","), value)
        # 1.2.3 (a section number): keep it as written
        return done(1, "cardinal", text, text)
    # Ordinal: "21." before a lower-case word or a month, or a list number at a line start.
    if _is_dot(n1) and len(text) <= 9:
        after = n2
        ordinal = False
        if after is not None and after.kind == "word" and after.gap != _BLANK:
            ordinal = after.text[:1].islower() or after.text.lower() in _MONTHS
        if not ordinal and t.gap >= _NEWLINE and after is not None and after.gap in (_SPACE, _WIDE):
            ordinal = True
        if ordinal:
            return done(2, "ordinal", text + ".", _strip_zeros(text) + ".")
    return done(1, "cardinal", text, _strip_zeros(text))


def _date_norm(day: str, month: str, year: str | None) -> str:
    return f"{int(day)}. {int(month)}. {year}" if year else f"{int(day)}. {int(month)}."


def _strip_zeros(digits: str) -> str:
    return digits.lstrip("0") or "0"


def _join(parts: list[_Raw]) -> str:
    """The text the pieces cover (merges only span gaps short enough to be kept)."""
    out = [parts[0].text]
    for part in parts[1:]:
        out.append((part.space or "") + part.text)
    return "".join(out)


def _merge_word(
    window: deque[_Raw],
    take: Callable[[int], list[_Raw]],
    expand: bool,
    number_words: bool,
    after_name: bool = False,
) -> _Item | None:
    t = window[0]
    # A regnal number: "Karel IV.", "Richarda III.". Two letters at least ("V." is an initial),
    # and only I, V, X: the acronyms that are also numerals use the others (CD, MD, DC).
    if (
        after_name
        and len(t.text) >= 2
        and t.gap == _SPACE
        and _is_dot(_at(window, 1))
        and not t.text.strip("IVX")
    ):
        value = nb.roman_value(t.text)
        if value is not None:
            parts = take(2)
            return _Item("number", "ordinal", t.start, parts[1].end, _join(parts), t.gap,
                         f"{value}.", f"{value}.", f"{value}.")
    # Abbreviations with dots, possibly several parts (s.r.o. / s. r. o. / př. n. l.)
    if _is_dot(_at(window, 1)):
        best = 0
        key = ""
        parts_key = t.text + "."
        candidates = []
        count = 2
        candidates.append((count, parts_key))
        while count + 1 < len(window) and count < 8:
            w, dot = window[count], _at(window, count + 1)
            if w.kind != "word" or w.gap not in (_ADJACENT, _SPACE) or not _is_dot(dot) or len(w.text) > 3:
                break
            parts_key += w.text + "."
            count += 2
            candidates.append((count, parts_key))
        for count, candidate in reversed(candidates):
            found = _abbreviation(candidate)
            if found is not None:
                best, key = count, found
                break
        after = _at(window, best) if best else None
        if best and key in nz.WORD_ABBREVIATIONS and not (
            after is not None and after.gap < _NEWLINE and after.kind == "word"
            and after.text[:1].isupper()
        ):
            # "nám." is the square only before its name ("nám. Míru"); otherwise it is the
            # pronoun and a full stop ("Dej to nám.").
            best = 0
        if best:
            final = key in nz.SENTENCE_FINAL_ABBREVIATIONS and (
                after is None
                or after.gap >= _NEWLINE
                or (after.kind == "word" and after.text[:1].isupper())
            )
            parts = take(best)
            entry = nz.ABBREVIATIONS[key]
            if final:
                # The dot is the full stop too: give it back as its own token.
                dot = parts.pop()
                window.appendleft(dot)
            surface = _join(parts)
            if entry is None or not expand:
                norm = lemma = surface
            else:
                norm, lemma = entry
            return _Item("word", "abbreviation", parts[0].start, parts[-1].end, surface,
                         parts[0].gap, norm, lemma)
        if len(t.text) == 1 and t.text.isupper():
            parts = take(2)
            return _Item("word", "initial", t.start, parts[1].end, t.text + ".", t.gap,
                         t.text + ".", t.text)
    if expand and t.text in nz.SYMBOL_WORDS:
        take(1)
        norm, lemma = nz.SYMBOL_WORDS[t.text]
        return _Item("word", "abbreviation", t.start, t.end, t.text, t.gap, norm, lemma)
    if number_words:
        lowered = t.text.lower()
        if lowered in nb.NUMBER_WORDS:
            words = [lowered]
            for i in range(1, len(window)):
                w = window[i]
                if w.kind != "word" or w.gap not in (_SPACE, _WIDE) or w.space is None:
                    break
                low = w.text.lower()
                if low not in nb.NUMBER_WORDS:
                    break
                words.append(low)
            value, used = nb.parse_number_words(words)
            if used:
                parts = take(used)
                digits = str(value)
                return _Item("number", "cardinal", parts[0].start, parts[-1].end, _join(parts),
                             parts[0].gap, digits, digits, digits)
    return None


def _abbreviation(candidate: str) -> str | None:
    if candidate in nz.ABBREVIATIONS:
        return candidate
    lowered = candidate[:1].lower() + candidate[1:]
    if lowered in nz.ABBREVIATIONS:
        return lowered
    return None


_CLOSERS = frozenset('"\')')
_OPENERS = frozenset('"\'(–')
_OPENERS_AFTER = frozenset('"\'(–:')


# A letter of another script than Latin (Cyrillic, Greek, CJK, …): such a word cannot be
# fingerspelled with the Czech alphabet, so it is a symbol, reported rather than signed.
_FOREIGN_LETTER = re.compile(r"[^\W\d_\x00-\u024f\u1e00-\u1eff]")


def _is_foreign(word: str) -> bool:
    return not word.isascii() and _FOREIGN_LETTER.search(word) is not None


class Analyzer:
    """Turns Czech text into :class:`~signtrans.text.tokens.Token` objects.

    Args:
        lemmatizer: anything with ``lemma(word) -> str | None`` (the :class:`Lemmatizer`
            protocol); default :func:`~.lemmatize.default_lemmatizer` (simplemma through the
            cached index, plus the override table), created on first use.
        expand_abbreviations: write ``"č."`` as ``norm="číslo"`` and ``"tj."`` as the two
            words ``"to"``, ``"jest"`` (otherwise an abbreviation is kept as written, still as
            one token that does not end a sentence).
        number_words: read ``"dvacet jedna"`` as the number 21.
    """

    def __init__(
        self,
        lemmatizer: Lemmatizer | None = None,
        *,
        expand_abbreviations: bool = True,
        number_words: bool = True,
    ) -> None:
        self._lemmatizer = lemmatizer
        self.expand_abbreviations = expand_abbreviations
        self.number_words = number_words
        self._lemma_cached: Callable[[str], str | None] | None = None

    @property
    def lemmatizer(self) -> Lemmatizer:
        """The lemmatiser in use (the default one is created on first access)."""
        if self._lemmatizer is None:
            from .lemmatize import default_lemmatizer

            self._lemmatizer = default_lemmatizer()
        return self._lemmatizer

    def _lemma(self, word: str) -> str | None:
        if self._lemma_cached is None:
            # Running text repeats its words; a bounded cache keeps memory flat on any input.
            self._lemma_cached = lru_cache(maxsize=1 << 16)(self.lemmatizer.lemma)
        return self._lemma_cached(word)

    def tokens(self, text: str | Iterable[str]) -> Iterator[Token]:
        """Tokens of ``text``, in order, each with its sentence index.

        ``text`` may be one string or an iterable of strings (an open text file, read line by
        line), which is processed in bounded memory; offsets count characters from the start of
        the whole input.

        Raises:
            TextError: ``text`` is not text (bytes, ``None``, …).
        """
        if isinstance(text, (bytes, bytearray, memoryview)):
            raise TextError("text must be str, got bytes: decode it first (UTF-8)")
        if not isinstance(text, str) and not isinstance(text, Iterable):
            raise TextError(f"text must be str, got {type(text).__name__}")
        return self._tokens(text)

    def _tokens(self, text: str | Iterable[str]) -> Iterator[Token]:
        return _resolve_ty(self._raw_tokens(text))

    def _raw_tokens(self, text: str | Iterable[str]) -> Iterator[Token]:
        items = _merge(_scan(text), self.expand_abbreviations, self.number_words)
        sentence = 0
        started = False  # the sentence has a token
        at_start = True  # no word or number yet in this sentence
        after_end = False  # a sentence-ending mark was seen; closers may still follow
        previous_norm = ""
        for item in items:
            if started:
                if item.gap == _BLANK or (
                    item.subkind == "ordinal" and item.gap >= _NEWLINE and item.kind == "number"
                ):
                    # A blank line, or a numbered list item at a line start.
                    new_sentence = True
                elif after_end:
                    closer = item.kind == "punct" and (
                        item.subkind == "end" or item.norm in _CLOSERS and item.gap == _ADJACENT
                    )
                    new_sentence = not closer and self._starts_sentence(item)
                    after_end = closer
                else:
                    new_sentence = False
                if new_sentence:
                    sentence += 1
                    at_start = True
                    after_end = False
            initial = at_start or previous_norm in _OPENERS_AFTER
            token = self._finish(item, sentence, initial)
            started = True
            if token.kind == "word" or token.kind == "number" and not (
                token.subkind == "ordinal" and item.gap >= _NEWLINE
            ):
                # A list number at a line start ("1. Úvod") leaves the next word initial.
                at_start = False
            if token.kind == "punct" and token.subkind == "end":
                after_end = True
            previous_norm = token.norm if token.kind == "punct" else ""
            if (
                " " in token.norm
                and token.subkind in ("abbreviation", "symbol")
                and token.norm != token.surface  # "s. r. o." kept as written stays one token
            ):
                # A multi-word expansion ("atd." → a tak dále) becomes one token per word, all
                # over the abbreviation's span, so that the lexicon sees ordinary words.
                for norm, lemma in zip(token.norm.split(" "), token.lemma.split(" "), strict=True):
                    yield Token(token.surface, norm, lemma, "word", token.start, token.end,
                                sentence, False, None, token.subkind)
            else:
                yield token

    @staticmethod
    def _starts_sentence(item: _Item) -> bool:
        if item.gap >= _NEWLINE:
            return True
        if item.kind == "word":
            first = item.surface[:1]
            return not first.islower()
        if item.kind == "punct":
            # An opening quote, bracket or dash may start the next sentence; a comma may not.
            return item.norm in _OPENERS and item.gap != _ADJACENT
        return True

    def _finish(self, item: _Item, sentence: int, initial: bool) -> Token:
        if item.kind != "word" or item.norm is not None:
            norm = item.norm if item.norm is not None else item.surface
            lemma = item.lemma if item.lemma is not None else norm
            proper = item.subkind == "initial"
            return Token(item.surface, norm, lemma, item.kind, item.start, item.end, sentence,
                         proper, item.value, item.subkind)
        base = nz.clean_word(item.surface)
        if _is_foreign(base):
            return Token(item.surface, base, base, "symbol", item.start, item.end, sentence,
                         False, None, "foreign")
        capital = base[:1].isupper()
        found = None
        if len(base) <= MAX_LEMMATIZED_LENGTH:
            if capital and initial and not base.isupper():
                # At a sentence start the capital says nothing: the common word wins over a
                # name spelled the same ("Nový odstavec"; +11 words on the PUD treebank).
                found = self._lemma(base.lower())
            if found is None:
                found = self._lemma(base)
        if capital and len(base) > 1 and base.isupper():
            # An acronym (ČR, NATO, COVID-19) is a name, spelled as written.
            norm, lemma, proper = base, found or base, True
        elif found is not None and found[:1].isupper():
            norm, lemma, proper = base, found, True
        elif capital and (not initial or found is None):
            # Capitalised inside a sentence, or unknown to the dictionary at a sentence start:
            # on PUD such an unknown word is a name (capitalised gold lemma) 66 times in 92.
            norm, lemma, proper = base, found or base, True
        else:
            norm = base.lower()
            lemma, proper = found or norm, False
        return Token(item.surface, norm, lemma, "word", item.start, item.end, sentence, proper,
                     None, "")

    def sentences(self, text: str) -> Iterator[str]:
        """The sentences of ``text`` as substrings (from the first token to the last)."""
        if not isinstance(text, str):
            raise TextError(f"text must be str, got {type(text).__name__}")
        start = end = None
        current = 0
        for token in self.tokens(text):
            if token.sentence != current and start is not None:
                yield text[start:end]
                start = None
            current = token.sentence
            if start is None:
                start = token.start
            end = token.end
        if start is not None:
            yield text[start:end]


def _resolve_ty(tokens: Iterator[Token]) -> Iterator[Token]:
    """The tokens, with the lemma of the pronoun *ty* (you) set to ``ty``: the dictionary
    answers ``ten`` (*ty knihy*, those books) for every *ty*. The context rule is
    :func:`~.pronouns.is_pronoun_ty`; a *ty* waits for at most three tokens to be decided."""
    held: list[Token] = []  # a "ty" and the tokens after it, until it is decided

    def decide(end: bool) -> Iterator[Token]:
        first = held[0]
        following: list = [t for t in held[1:] if t.sentence == first.sentence]
        if end or len(following) < len(held) - 1:
            following.append(None)
        if is_pronoun_ty(following):
            first = replace(first, lemma="ty")
        yield first
        rest = held[1:]
        held.clear()
        for tok in rest:  # another "ty" among them is decided in turn
            yield from push(tok)

    def push(tok: Token) -> Iterator[Token]:
        if held:
            held.append(tok)
            if len(held) > 3 or tok.kind != "word" or tok.sentence != held[0].sentence \
                    or tok.norm not in TY_CLITICS:
                yield from decide(False)
        elif tok.kind == "word" and tok.norm == "ty" and tok.lemma != "ty":
            held.append(tok)
        else:
            yield tok

    for token in tokens:
        yield from push(token)
    while held:
        yield from decide(True)


@cache
def _default_analyzer() -> Analyzer:
    return Analyzer()


def tokenize(text: str | Iterable[str]) -> Iterator[Token]:
    """Tokens of ``text`` with the default :class:`Analyzer` (see :meth:`Analyzer.tokens`)."""
    return _default_analyzer().tokens(text)


def sentences(text: str) -> Iterator[str]:
    """The sentences of ``text`` with the default :class:`Analyzer`."""
    return _default_analyzer().sentences(text)
