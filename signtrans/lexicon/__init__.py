"""Stage 2: tokens → plan (lexicon files, index, lookup, fingerspelling fallback).

Public API::

    lex = Lexicon.load(directory)            # index.txt now, keyframe files on first use
    problems = lex.check()                   # every problem, with file and line
    planner = Planner(lex, mode="simplified", spell="lemma")
    items = list(planner.plan("Jedu do Jihlavy"))
    print(format_gloss(items))               # JET (do) JIHLAVA
    clips = lex.clips_for(items[0])          # resolved Clips for the motion stage
    report = coverage("text.conllu", lexicon=lex)
"""

from .coverage import CoverageReport, coverage
from .fingerspell import Spelling, spell
from .keyframes import (
    Clip,
    HandPlacement,
    Keyframe,
    format_keyframes,
    parse_keyframes,
    read_keyframes,
    validate_keyframes,
    write_keyframes,
)
from .lexicon import Entry, Lexicon, Problem, check_lexicon
from .plan import PLAN_KINDS, PlanItem
from .planner import Planner, format_gloss

__all__ = [
    "Clip",
    "CoverageReport",
    "Entry",
    "HandPlacement",
    "Keyframe",
    "Lexicon",
    "PLAN_KINDS",
    "PlanItem",
    "Planner",
    "Problem",
    "Spelling",
    "check_lexicon",
    "coverage",
    "format_gloss",
    "format_keyframes",
    "parse_keyframes",
    "read_keyframes",
    "spell",
    "validate_keyframes",
    "write_keyframes",
]
