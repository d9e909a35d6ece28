"""Personal and possessive pronouns: the word the lexicon is searched by, and the pronoun *ty*.

**Lexemes.** The UD/PDT lemma of a Czech pronoun keeps its person but not its number: the
gold lemma of *nás* (us) is *já*, of *naše* (our) *můj*, of *jejich* (their) *jeho*, of *oni*
(they) *on*, and simplemma, trained on that convention, answers the same (and *ty* for *vy*
and *vás*). A signer signs *we*, *our*, *they* and *their* differently from *I*, *my*, *he*
and *his*, so the lexicon is searched by the pronoun's own nominative (its lexeme):
:data:`PRONOUN_LEXEMES` maps each inflected form whose lemma merges it with another pronoun to
that nominative. :attr:`Token.lemma <signtrans.text.tokens.Token.lemma>` stays the dictionary
lemma (so that the lemma accuracy on UD treebanks is unchanged); :attr:`Token.lexeme
<signtrans.text.tokens.Token.lexeme>` applies this table. Forms that are also another word
are left out: *je* (them / is), *ona* (she / those things), *má* (my / has), *ně*; the
singular forms need no entry (*ho*, *jí*, *jeho*, *její* take ON and JEHO as they are).

**ty.** *ty* is the pronoun *you* and the plural of *ten* (*ty knihy*, those books); simplemma
always answers *ten*, which is right for news text (PUD has 9 *ty*, all demonstrative) and
wrong for *Ty jsi můj přítel*. :func:`is_pronoun_ty` reads it as the pronoun where a verb in
the second person singular follows (after at most two clitics: *ty se máš*, *ty už víš*) or
where the clause ends right after it (*A ty?*).
"""

from __future__ import annotations

__all__ = ["PRONOUN_LEXEMES", "SECOND_PERSON_WORDS", "TY_CLITICS", "is_pronoun_ty"]


def _forms(lexeme: str, forms: str) -> dict[str, str]:
    return {form: lexeme for form in forms.split()}


#: Lower-case form → the pronoun whose sign it takes, where the dictionary lemma says another.
PRONOUN_LEXEMES: dict[str, str] = {
    # 1st person plural: lemma já in UD and simplemma.
    **_forms("my", "my nás nám námi"),
    # 2nd person plural (also the polite "Vy"): simplemma answers ty for vy, vás, vám.
    **_forms("vy", "vy vás vám vámi"),
    # 3rd person plural: lemma on. jich, nich, jim, nim, jimi, nimi are plural only.
    **_forms("oni", "oni ony jich nich jim nim jimi nimi"),
    # Possessives of the plural persons: lemma můj, tvůj (vašem) and jeho (jejich).
    **_forms("náš", "náš našeho našemu našem naším naše naši naší našich našim našimi"),
    **_forms("váš", "váš vašeho vašemu vašem vaším vaše vaši vaší vašich vašim vašimi"),
    "jejich": "jejich",
}

#: Second person singular forms that do not end in -š (which every present tense form does).
SECOND_PERSON_WORDS = frozenset({"jsi", "jseš", "seš", "sis", "ses", "bys"})

#: Short words that may stand between *ty* and its verb (*ty se máš*, *ty už víš*).
TY_CLITICS = frozenset({
    "se", "si", "mi", "mě", "ti", "ho", "mu", "jí", "ji", "nám", "jim", "to", "tam", "tady",
    "už", "ještě", "taky", "také", "přece", "snad", "asi", "opravdu", "teď", "pak", "sám",
    "sama", "vždycky", "nikdy", "ne", "prostě", "zase",
})


def _second_person_verb(norm: str) -> bool:
    return norm in SECOND_PERSON_WORDS or (len(norm) > 2 and norm.endswith("š"))


def is_pronoun_ty(following: list) -> bool:
    """Whether *ty* is the pronoun, given what follows it.

    Args:
        following: the next tokens of the same sentence, in order, up to three, with
            ``None`` in place of the sentence's (or the text's) end.
    """
    for tok in following[:3]:
        if tok is None:
            return True  # "… jako ty" at the end of the text
        if tok.kind == "punct":
            # "A ty?", "Ty!", "… jako ty." – but "ty, které …" is the demonstrative.
            return tok.subkind == "end"
        if tok.kind != "word":
            return False
        if _second_person_verb(tok.norm):
            return True
        if tok.norm not in TY_CLITICS:
            return False
    return False
