"""Czech number words and numeric formats (signtrans.text.numbers)."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from signtrans.text.numbers import (
    date_value,
    decimal_value,
    group_digits,
    parse_number_words,
    roman_value,
    scale_value,
    time_value,
)

UNITS = ["", "jedna", "dva", "tři", "čtyři", "pět", "šest", "sedm", "osm", "devět"]
TEENS = ["deset", "jedenáct", "dvanáct", "třináct", "čtrnáct", "patnáct", "šestnáct",
         "sedmnáct", "osmnáct", "devatenáct"]
TENS = ["", "", "dvacet", "třicet", "čtyřicet", "padesát", "šedesát", "sedmdesát",
        "osmdesát", "devadesát"]
HUNDREDS = ["", "sto", "dvě stě", "tři sta", "čtyři sta", "pět set", "šest set", "sedm set",
            "osm set", "devět set"]


def czech_below_thousand(n: int) -> list[str]:
    """An independent spelling of 0 < n < 1000, as Czech writes it."""
    words = HUNDREDS[n // 100].split()
    rest = n % 100
    if 10 <= rest < 20:
        words.append(TEENS[rest - 10])
    else:
        if rest >= 20:
            words.append(TENS[rest // 10])
        if rest % 10:
            words.append(UNITS[rest % 10])
    return words


def czech(n: int) -> list[str]:
    if n == 0:
        return ["nula"]
    words: list[str] = []
    millions, rest = divmod(n, 1_000_000)
    thousands, units = divmod(rest, 1000)
    if millions:
        words += (["milion"] if millions == 1 else czech_below_thousand(millions)
                  + ["miliony" if 2 <= millions <= 4 else "milionů"])
    if thousands:
        if thousands == 1:
            words.append("tisíc")
        else:
            words += czech_below_thousand(thousands)
            words.append("tisíce" if 2 <= thousands <= 4 else "tisíc")
    if units:
        words += czech_below_thousand(units)
    return words


@given(st.integers(min_value=0, max_value=999_999_999))
def test_number_words_read_back(n):
    words = czech(n)
    assert parse_number_words(words) == (n, len(words))


@given(st.integers(min_value=0, max_value=999_999), st.integers(min_value=0, max_value=999_999))
def test_two_numbers_in_a_row_are_not_one(a, b):
    first, second = czech(a), czech(b)
    value, used = parse_number_words(first + ["a"] + second)
    assert (value, used) == (a, len(first))


def test_inverted_compounds_and_cases():
    assert parse_number_words(["pětadvacet"]) == (25, 1)
    assert parse_number_words(["jedenadvaceti"]) == (21, 1)
    assert parse_number_words(["třemi", "stům"]) == (3, 1)  # "stům" is no hundred form here
    assert parse_number_words(["dvou", "tisíc"]) == (2000, 2)
    assert parse_number_words(["pět", "sta"]) == (5, 1)  # wrong form: not one number
    assert parse_number_words(["set"]) == (0, 0)
    assert parse_number_words(["pes"]) == (0, 0)
    assert parse_number_words(["dvacet", "dvacet"]) == (20, 1)


def test_formats():
    assert group_digits("1.250.000") == "1250000"
    assert group_digits("1.25") is None
    assert decimal_value("003,50") == "3.50"
    assert date_value("31", "4", "2024") is None
    assert date_value("29", "2", None) == "--02-29"
    assert time_value("24:00") == "24:00"
    assert time_value("24:01") is None
    assert time_value("7:5") is None


def to_roman(n: int) -> str:
    out = ""
    for value, letters in ((1000, "M"), (900, "CM"), (500, "D"), (400, "CD"), (100, "C"),
                           (90, "XC"), (50, "L"), (40, "XL"), (10, "X"), (9, "IX"), (5, "V"),
                           (4, "IV"), (1, "I")):
        while n >= value:
            out += letters
            n -= value
    return out


@given(st.integers(min_value=1, max_value=3999))
def test_roman_numerals_read_back(n):
    assert roman_value(to_roman(n)) == n


def test_malformed_roman_numerals():
    for text in ("", "IIII", "VV", "IC", "MMMM", "ABC", "iv"):
        assert roman_value(text) is None


def test_scale_value():
    assert scale_value("5", 1000) == "5000"
    assert scale_value("2.5", 10**6) == "2500000"
    assert scale_value("1.2345", 1000) == "1234.5"
    assert scale_value("0.001", 1000) == "1"
    assert scale_value("-1.5", 10**9) == "-1500000000"


@given(st.integers(min_value=0, max_value=10**12), st.integers(min_value=0, max_value=6),
       st.sampled_from([1000, 10**6, 10**9]))
def test_scale_value_is_exact(mantissa, decimals, factor):
    from fractions import Fraction

    text = str(mantissa)
    if decimals:
        text = text.rjust(decimals + 1, "0")
        text = f"{text[:-decimals]}.{text[-decimals:]}"
    expected = Fraction(mantissa, 10**decimals) * factor
    assert Fraction(scale_value(text, factor)) == expected
