"""Numbers: digits, decimals, dates, times and Czech number words to canonical values.

Policy (see ``docs/text.md``):

* integers: digits with optional thousands groups (``1 250``, ``1 000 000`` with a space,
  no-break or thin space; ``1.250`` with dots) → value ``"1250"``;
* decimals: ``3,5`` (Czech) or ``3.5`` → value ``"3.5"``; the lemma keeps the Czech comma;
* large numbers are not rounded or re-worded: the value is the exact digit string, and how to
  sign it (digit by digit, or with TISÍC/MILION) is the planner's decision; digits before a
  scale word are one number (``5 tisíc`` → ``"5000"``, ``2,5 milionu`` → ``"2500000"``);
* ordinals: ``21.`` before a lower-case word (or at the start of a line) → value ``"21."``;
  a Roman numeral of I, V and X with a dot after a capitalised word (``Karel IV.``) → ``"4."``;
* dates: ``1. 5. 2024`` / ``1.5.2024`` → ``"2024-05-01"``; ``1. 5.`` → ``"--05-01"`` (ISO 8601
  without year); month names stay words;
* times: ``14:30`` (``H:MM`` or ``H:MM:SS``, hours 0–24) → ``"14:30"``;
* number words: cardinals from ``nula`` to the milliards, in their common case forms, in
  sequence (``dvacet jedna``, ``tři sta dvacet``, ``dva tisíce dvacet čtyři``) or as the
  inverted compound (``jedenadvacet``) → value ``"21"``. Ordinal words (``první``) stay words.
"""

from __future__ import annotations

import re

__all__ = [
    "NUMBER_WORDS",
    "parse_number_words",
    "number_word_value",
    "group_digits",
    "decimal_value",
    "date_value",
    "time_value",
    "parse_date",
    "roman_value",
    "scale_value",
]

_UNITS = {
    0: ("nula", "nuly", "nule", "nulu", "nulou", "nul"),
    1: ("jeden", "jedna", "jedno", "jednoho", "jednomu", "jedním", "jedné", "jednu"),
    2: ("dva", "dvě", "dvou", "dvěma"),
    3: ("tři", "tří", "třem", "třemi"),
    4: ("čtyři", "čtyř", "čtyřem", "čtyřmi"),
    5: ("pět", "pěti"),
    6: ("šest", "šesti"),
    7: ("sedm", "sedmi"),
    8: ("osm", "osmi"),
    9: ("devět", "devíti"),
}
_TEENS = {
    10: "deset",
    11: "jedenáct",
    12: "dvanáct",
    13: "třináct",
    14: "čtrnáct",
    15: "patnáct",
    16: "šestnáct",
    17: "sedmnáct",
    18: "osmnáct",
    19: "devatenáct",
}
_TENS = {
    20: "dvacet",
    30: "třicet",
    40: "čtyřicet",
    50: "padesát",
    60: "šedesát",
    70: "sedmdesát",
    80: "osmdesát",
    90: "devadesát",
}
# "sto" stands alone (100); "sta", "stě", "set" only multiply a unit before them ("tři sta").
_HUNDRED_ALONE = ("sto", "sta", "stu", "stem", "stech", "sty")
_HUNDRED_AFTER_UNIT = ("sta", "stě", "set", "sty")
_SCALES = {
    1000: ("tisíc", "tisíce", "tisíci", "tisícem", "tisících", "tisícům", "tisícovky"),
    1_000_000: ("milion", "milionu", "miliony", "milionů", "milionem", "milionech",
                "milión", "miliónu", "milióny", "miliónů"),
    1_000_000_000: ("miliarda", "miliardy", "miliard", "miliardu", "miliardou", "miliardách"),
}

#: Every number word form → (kind, value); kind is ``unit``, ``teen``, ``ten``, ``compound``
#: (``jedenadvacet``), ``hundred`` or ``scale``.
NUMBER_WORDS: dict[str, tuple[str, int]] = {}
for _value, _forms in _UNITS.items():
    for _form in _forms:
        NUMBER_WORDS[_form] = ("unit", _value)
for _value, _form in _TEENS.items():
    NUMBER_WORDS[_form] = ("teen", _value)
    NUMBER_WORDS[_form + "i"] = ("teen", _value)
for _value, _form in _TENS.items():
    NUMBER_WORDS[_form] = ("ten", _value)
    NUMBER_WORDS[_form + "i"] = ("ten", _value)
    for _unit, _prefixes in {
        1: ("jedna", "jeden"), 2: ("dva",), 3: ("tři",), 4: ("čtyři",), 5: ("pět",),
        6: ("šest",), 7: ("sedm",), 8: ("osm",), 9: ("devět",),
    }.items():
        for _prefix in _prefixes:
            NUMBER_WORDS[f"{_prefix}a{_form}"] = ("compound", _value + _unit)
            NUMBER_WORDS[f"{_prefix}a{_form}i"] = ("compound", _value + _unit)
for _form in _HUNDRED_ALONE + _HUNDRED_AFTER_UNIT:
    NUMBER_WORDS[_form] = ("hundred", 100)
for _value, _forms in _SCALES.items():
    for _form in _forms:
        NUMBER_WORDS[_form] = ("scale", _value)
# "sta", "stě", "set", "sty" alone are other words too ("set" in tennis, "sty" …).
_HUNDRED_ONLY_AFTER_UNIT = frozenset(_HUNDRED_AFTER_UNIT) - {"sto"}
_HUNDRED_FORM = {1: "sto", 2: "stě", 3: "sta", 4: "sta"}
del _value, _forms, _form, _unit, _prefixes, _prefix


def number_word_value(word: str) -> tuple[str, int] | None:
    """``(kind, value)`` for a lower-case number word form, else ``None``."""
    return NUMBER_WORDS.get(word)


def parse_number_words(words: list[str]) -> tuple[int, int]:
    """The value of the longest prefix of ``words`` (lower case) that reads as one cardinal.

    Returns:
        ``(value, n_words)``; ``n_words == 0`` when ``words[0]`` does not start a number.
    """
    total = 0  # completed scale groups ("dva tisíce" → 2000)
    group = 0  # the group below the next scale (0–999)
    last_scale = None  # the last scale used: a later one must be smaller
    state = "start"  # what the group has so far: start, unit, teen, ten, tenunit, hundred
    used = 0
    for word in words:
        entry = NUMBER_WORDS.get(word)
        if entry is None:
            break
        kind, value = entry
        if kind == "unit":
            if state in ("start", "hundred") and (state == "start" or group % 100 == 0):
                group += value
                state = "unit"
            elif state == "ten":
                group += value
                state = "tenunit"
            else:
                break
        elif kind in ("teen", "ten", "compound"):
            if state in ("start", "hundred"):
                group += value
                state = {"teen": "teen", "ten": "ten", "compound": "tenunit"}[kind]
            else:
                break
        elif kind == "hundred":
            if state == "unit" and 1 <= group <= 9 and word in _HUNDRED_AFTER_UNIT:
                # "dvě stě", "tři sta", "pět set": another form after the unit is not one number.
                if word != "sty" and word != _HUNDRED_FORM.get(group, "set"):
                    break
                group *= 100
                state = "hundred"
            elif state == "start" and word not in _HUNDRED_ONLY_AFTER_UNIT:
                group = 100
                state = "hundred"
            else:
                break
        else:  # scale
            if last_scale is not None and value >= last_scale:
                break
            total += (group or 1) * value
            group = 0
            last_scale = value
            state = "start"
        used += 1
    if used == 0:
        return 0, 0
    return total + group, used


_GROUPED_DOTS = re.compile(r"\d{1,3}(?:\.\d{3})+")
_DECIMAL = re.compile(r"(\d+)[.,](\d+)")
_DATE = re.compile(r"(\d{1,2})\.(\d{1,2})\.(\d{4})?")
_TIME = re.compile(r"(\d{1,2}):(\d{2})(?::(\d{2}))?")


def group_digits(text: str) -> str | None:
    """``"1.250.000"`` → ``"1250000"`` (dot-grouped thousands), else ``None``."""
    if _GROUPED_DOTS.fullmatch(text):
        return text.replace(".", "")
    return None


def decimal_value(text: str) -> str | None:
    """``"3,5"`` or ``"3.5"`` → ``"3.5"``, else ``None``."""
    match = _DECIMAL.fullmatch(text)
    if match is None:
        return None
    return f"{_strip_zeros(match[1])}.{match[2]}"


def _strip_zeros(digits: str) -> str:
    return digits.lstrip("0") or "0"


def date_value(day: str, month: str, year: str | None) -> str | None:
    """ISO 8601 for a Czech numeric date (``"1", "5", "2024"`` → ``"2024-05-01"``; without a
    year ``"--05-01"``), or ``None`` if day or month is out of range."""
    d, m = int(day), int(month)
    if not (1 <= d <= 31 and 1 <= m <= 12):
        return None
    if m in (4, 6, 9, 11) and d > 30 or m == 2 and d > 29:
        return None
    return f"{year}-{m:02d}-{d:02d}" if year else f"--{m:02d}-{d:02d}"


def parse_date(text: str) -> str | None:
    """``"1.5.2024"`` / ``"1.5."`` as one string → ISO value, else ``None``."""
    match = _DATE.fullmatch(text)
    if match is None:
        return None
    return date_value(match[1], match[2], match[3])


def time_value(text: str) -> str | None:
    """``"14:30"`` → ``"14:30"`` (``"9:05"`` → ``"09:05"``), else ``None``."""
    match = _TIME.fullmatch(text)
    if match is None:
        return None
    hours, minutes = int(match[1]), int(match[2])
    seconds = int(match[3]) if match[3] else 0
    if hours > 24 or minutes > 59 or seconds > 59 or (hours == 24 and (minutes or seconds)):
        return None
    value = f"{hours:02d}:{minutes:02d}"
    return value + f":{seconds:02d}" if match[3] else value


_ROMAN = re.compile(r"M{0,3}(CM|CD|D?C{0,3})(XC|XL|L?X{0,3})(IX|IV|V?I{0,3})")
_ROMAN_DIGITS = {"I": 1, "V": 5, "X": 10, "L": 50, "C": 100, "D": 500, "M": 1000}


def roman_value(text: str) -> int | None:
    """The value of a well-formed Roman numeral in capitals (``"IV"`` → 4), else ``None``."""
    if not text or _ROMAN.fullmatch(text) is None:
        return None
    total = 0
    for i, letter in enumerate(text):
        value = _ROMAN_DIGITS[letter]
        following = _ROMAN_DIGITS[text[i + 1]] if i + 1 < len(text) else 0
        total += -value if value < following else value
    return total


def scale_value(value: str, factor: int) -> str:
    """``value`` (canonical digits, ``"2.5"``) times a power of ten ``factor`` (1000, 10**6, …)
    as canonical digits, exactly: ``"2.5"``, 10**6 → ``"2500000"``; ``"1.2345"``, 1000 →
    ``"1234.5"``."""
    negative = value.startswith("-")
    whole, _, fraction = value.lstrip("-").partition(".")
    shift = len(str(factor)) - 1
    digits = whole + fraction.ljust(shift, "0")
    point = len(whole) + shift
    whole, fraction = digits[:point].lstrip("0") or "0", digits[point:].rstrip("0")
    result = f"{whole}.{fraction}" if fraction else whole
    return "-" + result if negative and result != "0" else result
