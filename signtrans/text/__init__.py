"""Stage 1: text → tokens (sentence split, tokenise, normalise, numbers, lemmas)."""
