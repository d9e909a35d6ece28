"""Stage 2: tokens → plan (lexicon files, index, lookup, fingerspelling fallback)."""
