"""Hardened XML parsing shared by every reader (Cal3D files, keyframes, the lexicon index).

Parsing never resolves entities, never loads a DTD and never touches the network. A document
with a DOCTYPE or an entity declaration is refused outright (no XXE, no billion laughs), and
sizes are bounded before any parsing work is done.
"""

from __future__ import annotations

import os
import re
from typing import TYPE_CHECKING

from .errors import InputFileError, XMLSecurityError

if TYPE_CHECKING:  # lxml is imported lazily: importing signtrans stays fast
    from lxml import etree

#: Largest XML file any reader accepts. The bundled avatar mesh is the largest file we write
#: (a few MB); 64 MB leaves room for denser user models and still bounds memory.
MAX_XML_BYTES = 64 * 1024 * 1024

_DTD_RE = re.compile(rb"<!\s*(DOCTYPE|ENTITY|ELEMENT|ATTLIST|NOTATION)", re.IGNORECASE)
_XML_DECL_RE = re.compile(rb"^\s*(\xef\xbb\xbf)?\s*<\?xml[^>]*\?>")


def read_bytes(path: str | os.PathLike[str], max_bytes: int = MAX_XML_BYTES) -> bytes:
    """Read a whole file, refusing one larger than ``max_bytes`` before reading it."""
    try:
        size = os.stat(path).st_size
        if size > max_bytes:
            raise XMLSecurityError(
                f"file is {size} bytes, more than the limit of {max_bytes}", path=path
            )
        with open(path, "rb") as f:
            # read(n) allocates n bytes up front: ask for what stat promised, and only a
            # file that grew (or a device) gets a second, bounded read.
            data = f.read(size + 1)
            if len(data) > size:
                data += f.read(max_bytes + 1 - len(data))
    except FileNotFoundError:
        raise InputFileError("no such file", path=path) from None
    except IsADirectoryError:
        raise InputFileError("is a directory, not a file", path=path) from None
    except PermissionError:
        raise InputFileError("permission denied", path=path) from None
    except OSError as e:
        raise InputFileError(f"cannot read: {e.strerror or e}", path=path) from None
    if len(data) > max_bytes:  # grew while we read it, or a device file
        raise XMLSecurityError(f"file is larger than the limit of {max_bytes} bytes", path=path)
    return data


def _parser() -> etree.XMLParser:
    from lxml import etree

    return etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        dtd_validation=False,
        huge_tree=False,
        remove_comments=True,
        remove_pis=True,
    )


def parse_xml(
    data: bytes,
    source: str | os.PathLike[str],
    *,
    wrap: bool = False,
    max_bytes: int = MAX_XML_BYTES,
) -> etree._Element:
    """Parse ``data`` (from ``source``, used in messages) into an lxml element.

    ``wrap=True`` puts the document inside a dummy root element, for Cal3D files, which have
    two top-level elements (HEADER and the main one) and so are not well-formed XML on their
    own. Line numbers stay those of the file.

    Raises:
        XMLSecurityError: the document declares a DTD or entities, or is too large.
        InputFileError: the document is not well-formed (with the line of the error).
    """
    from lxml import etree

    if len(data) > max_bytes:
        raise XMLSecurityError(
            f"document is {len(data)} bytes, more than the limit of {max_bytes}", path=source
        )
    m = _DTD_RE.search(data)
    if m:
        line = data.count(b"\n", 0, m.start()) + 1
        raise XMLSecurityError(
            f"document type / entity declarations are not allowed ({m.group(1).decode().upper()})",
            path=source,
            line=line,
        )
    if wrap:
        decl = _XML_DECL_RE.match(data)
        head = b""
        if decl:
            # The declaration stays first (its encoding= decides how names decode), and the
            # newlines before it move after it, so that line numbers do not move.
            text = decl.group(0)
            start = text.index(b"<?xml")
            head = text[start:] + b"\n" * text[:start].count(b"\n")
            data = data[decl.end():]
        data = head + b"<signtrans-wrapper>" + data + b"</signtrans-wrapper>"
    try:
        root = etree.fromstring(data, parser=_parser())
    except etree.XMLSyntaxError as e:
        line = e.lineno if getattr(e, "lineno", None) else None
        msg = str(e.msg if hasattr(e, "msg") else e)
        msg = re.sub(r",? line \d+, column \d+.*$", "", msg)
        if wrap:
            msg = msg.replace("signtrans-wrapper", "end of file")
        raise InputFileError(f"malformed XML: {msg}", path=source, line=line) from None
    except ValueError as e:  # e.g. unicode strings with encoding declarations
        raise InputFileError(f"malformed XML: {e}", path=source) from None
    # The byte scan above cannot see a DOCTYPE in UTF-16 or UTF-32; the parsed document can.
    info = root.getroottree().docinfo
    if info.doctype or info.internalDTD is not None or info.externalDTD is not None:
        raise XMLSecurityError(
            "document type / entity declarations are not allowed (DOCTYPE)", path=source, line=1
        )
    return root


def parse_xml_file(
    path: str | os.PathLike[str], *, wrap: bool = False, max_bytes: int = MAX_XML_BYTES
) -> etree._Element:
    """Read and parse an XML file with the limits of :func:`parse_xml`."""
    return parse_xml(read_bytes(path, max_bytes), path, wrap=wrap, max_bytes=max_bytes)
