"""Hardened reading and XML parsing shared by every reader (Cal3D files, keyframes, the lexicon
index, the model's cfg and sites).

Parsing never resolves entities, never loads a DTD and never touches the network. A document
with a DOCTYPE or an entity declaration is refused outright (no XXE, no billion laughs), and
sizes are bounded before any parsing work is done.
"""

from __future__ import annotations

import os
import re
import stat
from typing import TYPE_CHECKING

from .errors import InputFileError, XMLSecurityError

if TYPE_CHECKING:  # lxml is imported lazily: importing signtrans stays fast
    from lxml import etree

#: Largest XML file any reader accepts. The bundled avatar mesh is the largest file we write
#: (a few MB); 64 MB leaves room for denser user models and still bounds memory.
MAX_XML_BYTES = 64 * 1024 * 1024

_O_NONBLOCK = getattr(os, "O_NONBLOCK", 0)  # absent on Windows, where FIFOs do not exist
_O_CLOEXEC = getattr(os, "O_CLOEXEC", 0)

# Numbers in data files are ASCII decimals, as C's strtod and atoi read them: Python's float()
# and int() also take other scripts' digits ("٣٠٠" is 300) and underscores ("1_000").
_FLOAT_RE = re.compile(
    r"[+-]?(?:(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:e[+-]?[0-9]+)?|inf|infinity|nan)",
    re.IGNORECASE | re.ASCII,
)
_INT_RE = re.compile(r"[+-]?[0-9]+", re.ASCII)
_SPACE = " \t\r\n"

_DTD_RE = re.compile(rb"<!\s*(DOCTYPE|ENTITY|ELEMENT|ATTLIST|NOTATION)", re.IGNORECASE)
_XML_DECL_RE = re.compile(rb"^\s*(\xef\xbb\xbf)?\s*<\?xml[^>]*\?>")


def _kind_of(mode: int) -> str:
    """What a file that is not a regular file is, for a message."""
    for test, name in ((stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "a special file"


def read_bytes(
    path: str | os.PathLike[str],
    max_bytes: int = MAX_XML_BYTES,
    *,
    error: type[InputFileError] = InputFileError,
    too_large: type[InputFileError] = XMLSecurityError,
) -> bytes:
    """Read a whole regular file, refusing one larger than ``max_bytes`` before reading it.

    Every file signtrans reads as data (keyframe and Cal3D files, ``index.txt``, a ``.cfg``,
    ``sites.txt``) comes through here, so the same rules hold for all: only a regular file is
    read (a FIFO would block for ever, ``/dev/zero`` never ends), and never more than
    ``max_bytes``. The file is opened without blocking and checked on the open descriptor, so
    a name swapped between the check and the read cannot get round it.

    Raises:
        ``error`` (an :class:`InputFileError` subclass): missing, unreadable, not a regular
            file, or a name with a NUL byte. ``too_large``: bigger than ``max_bytes``.
    """
    try:
        # Non-blocking, or opening a FIFO would wait for a writer before any check could run.
        fd = os.open(path, os.O_RDONLY | _O_NONBLOCK | _O_CLOEXEC)
    except FileNotFoundError:
        raise error("no such file", path=path) from None
    except IsADirectoryError:
        raise error("is a directory, not a file", path=path) from None
    except PermissionError:
        raise error("permission denied", path=path) from None
    except OSError as e:
        raise error(f"cannot read: {e.strerror or e}", path=path) from None
    except ValueError:  # os.open's "embedded null byte"
        shown = os.fsdecode(path).replace("\0", "\\0")
        raise error("the file name contains a NUL byte", path=shown) from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise error("is a directory, not a file", path=path)
        if not stat.S_ISREG(st.st_mode):
            raise error(f"is {_kind_of(st.st_mode)}, not a regular file", path=path)
        size = st.st_size
        if size > max_bytes:
            raise too_large(f"file is {size} bytes, more than the limit of {max_bytes}",
                            path=path)
        with os.fdopen(fd, "rb") as f:
            fd = -1  # the file object closes it now
            # read(n) allocates n bytes up front: ask for what fstat promised, and only a
            # file that grew while we read it gets a second, bounded read.
            data = f.read(size + 1)
            if len(data) > size:
                data += f.read(max_bytes + 1 - len(data))
    except OSError as e:
        raise error(f"cannot read: {e.strerror or e}", path=path) from None
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > max_bytes:  # grew while we read it
        raise too_large(f"file is larger than the limit of {max_bytes} bytes", path=path)
    return data


def parse_float(text: str) -> float:
    """``float(text)`` for an ASCII decimal (``"-1.5e3"``, also ``inf``/``nan``, which the
    caller refuses as non-finite), surrounded by at most ASCII white space.

    Raises:
        ValueError: anything else: other scripts' digits, underscores, hexadecimal.
    """
    t = text.strip(_SPACE)
    if not _FLOAT_RE.fullmatch(t):
        raise ValueError(f"not an ASCII decimal number: {text!r}")
    return float(t)


def parse_int(text: str) -> int:
    """``int(text)`` for ASCII digits with an optional sign; ValueError for anything else."""
    t = text.strip(_SPACE)
    if not _INT_RE.fullmatch(t):
        raise ValueError(f"not an ASCII integer: {text!r}")
    return int(t)  # more than 4300 digits: ValueError too


_PARSER_OPTIONS = dict(
    resolve_entities=False,
    no_network=True,
    load_dtd=False,
    dtd_validation=False,
    huge_tree=False,
    remove_comments=True,
    remove_pis=True,
)
#: Bytes fed to the counting parser at a time.
_CHUNK = 64 * 1024


def _parser() -> etree.XMLParser:
    from lxml import etree

    return etree.XMLParser(**_PARSER_OPTIONS)


def _parse_counting(data: bytes, source, limit: int) -> etree._Element:
    """:func:`parse_xml`'s parse, refusing a root with more than ``limit`` child elements
    as soon as the parser reaches the first one too many."""
    from lxml import etree

    parser = etree.XMLPullParser(events=("start", "end"), **_PARSER_OPTIONS)
    depth = children = 0
    for at in range(0, len(data), _CHUNK):
        parser.feed(data[at:at + _CHUNK])
        for event, element in parser.read_events():
            if event == "end":
                depth -= 1
                continue
            depth += 1
            if depth == 1:
                tag = element.tag
            elif depth == 2:
                children += 1
                if children > limit:
                    raise InputFileError(f"<{tag}> has more than {limit} child elements (the "
                                         "limit for this file)", path=source,
                                         line=element.sourceline)
    return parser.close()


def parse_xml(
    data: bytes,
    source: str | os.PathLike[str],
    *,
    wrap: bool = False,
    max_bytes: int = MAX_XML_BYTES,
    max_children: int | None = None,
) -> etree._Element:
    """Parse ``data`` (from ``source``, used in messages) into an lxml element.

    ``wrap=True`` puts the document inside a dummy root element, for Cal3D files, which have
    two top-level elements (HEADER and the main one) and so are not well-formed XML on their
    own. Line numbers stay those of the file. ``max_children`` bounds the root's child
    elements: the document is then parsed piece by piece and refused at the first one too
    many, before the rest is parsed (100,000 keyframes would take longer to parse than to
    refuse).

    Raises:
        XMLSecurityError: the document declares a DTD or entities, or is too large.
        InputFileError: the document is not well-formed (with the line of the error), or its
            root has more than ``max_children`` child elements.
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
        if max_children is None:
            root = etree.fromstring(data, parser=_parser())
        else:
            root = _parse_counting(data, source, max_children)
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
