"""The one exception hierarchy of signtrans.

Every error that bad input can cause is a :class:`SigntransError`; its message names the file,
line or item at fault, so that ``cli.py`` can print it as one ``Error: …`` line. Anything else
escaping the library is a bug.
"""

from __future__ import annotations

import os

__all__ = [
    "SigntransError",
    "InputFileError",
    "XMLSecurityError",
    "ModelError",
    "KeyframeError",
    "LexiconError",
    "TextError",
    "OptionError",
    "RenderError",
    "OutputError",
]


class SigntransError(Exception):
    """Base of every error that signtrans reports to its user."""


class InputFileError(SigntransError):
    """A file that signtrans reads is missing, unreadable or malformed.

    ``str(err)`` is ``"<path>:<line>: <item>: <message>"``, with the parts that are unknown
    left out, so that editors and terminals can jump to the place.
    """

    def __init__(
        self,
        message: str,
        path: str | os.PathLike[str] | None = None,
        line: int | None = None,
        item: str | None = None,
    ) -> None:
        self.message = message
        self.path = os.fspath(path) if path is not None else None
        self.line = line
        self.item = item
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.path is not None:
            where = self.path
            if self.line is not None:
                where += f":{self.line}"
        parts = [p for p in (where, self.item) if p]
        parts.append(self.message)
        return ": ".join(parts)


class XMLSecurityError(InputFileError):
    """An XML file uses a construct that is refused for safety (DTD, entities, too large)."""


class ModelError(InputFileError):
    """A Cal3D model file (cfg, skeleton, mesh, material, animation) is invalid."""


class KeyframeError(InputFileError):
    """A keyframe (sign clip) file is invalid."""


class LexiconError(InputFileError):
    """The lexicon (index, entries, handshapes, references) is invalid."""


class TextError(SigntransError):
    """Input text cannot be processed (empty, unreadable, undecodable)."""


class OptionError(SigntransError):
    """An option or argument has a value that signtrans cannot use."""


class RenderError(SigntransError):
    """Rendering failed, for example because no OpenGL context can be created."""


class OutputError(SigntransError):
    """An output cannot be written (unwritable path, unknown format, encoder failure)."""
