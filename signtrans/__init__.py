"""signtrans: Czech text to a 3-D avatar signing it.

Importing this package is cheap: the stages (``signtrans.text``, ``signtrans.lexicon``,
``signtrans.motion``, ``signtrans.character``, ``signtrans.render``, ``signtrans.output``) and their
heavy dependencies load when first used.
"""

from __future__ import annotations

from .errors import SigntransError

__version__ = "0.1.0"
__all__ = ["SigntransError", "__version__"]
