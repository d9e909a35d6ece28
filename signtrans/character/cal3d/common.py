"""What the XML and binary Cal3D codecs share: version rules, limits, checks, file reading.

The checks here are where signtrans deliberately refuses files that the Cal3D 0.11 library
accepts, crashes on, or silently corrupts (reference/cal3d.md §1, §2, §9); each refusal says
why in its message, and ``docs/library-api.md`` lists them.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from ...errors import ModelError

#: Lowest file version Cal3D accepts (XML and binary); XML has no upper bound.
MIN_VERSION = 699
#: Highest binary file version the 0.11 layout covers (and that the library accepts).
MAX_BINARY_VERSION = 1100
#: Version written into the files signtrans writes (the 0.11 library's own).
WRITE_VERSION = 1100

#: Largest model file (XML or binary) any reader accepts: refused before it is read.
MAX_FILE_BYTES = 64 * 1024 * 1024

#: Bounds that Cal3D does not have, so that a count cannot ask for gigabytes: a vertex's
#: influences become a dense ``(vertices, most influences)`` array, and a submesh's texture
#: coordinate sets a ``(vertices, sets, 2)`` one. Exporters write 4 influences or fewer and
#: one set; the renderer uses the 8 largest influences and the first set.
MAX_INFLUENCES = 16
MAX_TEXCOORD_SETS = 8

#: The largest float32. Cal3D stores every number as a C float: a larger one in an XML file is
#: infinite to Cal3D, and a float32 cast here (for the binary files and the GPU) overflows.
FLOAT32_MAX = float(np.finfo(np.float32).max)

#: The four file kinds, keyed by the magic of their XML / binary form.
XML_MAGIC = {"skeleton": "XSF", "mesh": "XMF", "animation": "XAF", "material": "XRF"}
BINARY_MAGIC = {"skeleton": b"CSF\0", "mesh": b"CMF\0", "animation": b"CAF\0", "material": b"CRF\0"}


def is_xml_name(path: str | os.PathLike[str], kind: str) -> bool:
    """Cal3D's dispatch: XML iff the last three characters of the name are the XML magic.

    Case-insensitive, exactly as ``CalLoader`` does: ``chain.XSF`` is XML, an XML skeleton
    called ``x.xml`` goes to the binary reader (and fails there on its magic).
    """
    return os.fspath(path)[-3:].upper() == XML_MAGIC[kind]


def atoi(text: str) -> int:
    """C ``atoi``: optional whitespace and sign, then leading digits; no digits gives 0."""
    s = text.lstrip()
    sign = 1
    if s[:1] in ("+", "-"):
        sign = -1 if s[0] == "-" else 1
        s = s[1:]
    n = 0
    for ch in s:
        if not ("0" <= ch <= "9"):
            break
        n = n * 10 + ord(ch) - 48
    return sign * n


def check_xml_version(text: str, path, line, item) -> int:
    """The XML version rule: ``atoi(VERSION) >= 699``, no upper bound (§1.2)."""
    v = atoi(text)
    if v < MIN_VERSION:
        raise ModelError(
            f"incompatible file version {text!r} (Cal3D needs at least {MIN_VERSION})",
            path, line, item,
        )
    return v


def check_binary_version(v: int, path) -> int:
    """The binary version rule: 699 <= version <= 1100 (§2)."""
    if not MIN_VERSION <= v <= MAX_BINARY_VERSION:
        raise ModelError(
            f"incompatible file version {v} (binary Cal3D files must be "
            f"{MIN_VERSION}..{MAX_BINARY_VERSION})",
            path, None, "header",
        )
    return v


def read_file_bytes(path: str | os.PathLike[str], max_bytes: int = MAX_FILE_BYTES) -> bytes:
    """A whole model file, refusing one over ``max_bytes`` (or one that is not a regular file:
    a FIFO, a device) before reading any of it."""
    from ...xmlsafe import read_bytes

    return read_bytes(path, max_bytes, error=ModelError, too_large=ModelError)


def stem(path: str | os.PathLike[str]) -> str:
    """A model part's name: its file name without the extension."""
    return Path(path).stem


def check_finite(values: np.ndarray, path, line, item) -> None:
    """Refuse NaN and infinities: Cal3D would propagate them into every vertex."""
    if not np.all(np.isfinite(values)):
        raise ModelError("non-finite number (NaN or infinity)", path, line, item)


def check_skeleton_links(
    parents: np.ndarray, children: tuple[tuple[int, ...], ...], path, lines=None, names=None
) -> None:
    """Refuse PARENTID/CHILDID links that Cal3D would crash on or evaluate from stale state.

    Cal3D trusts both lists: an out-of-range id indexes past its bone vector, and a CHILDID
    whose bone names a different PARENTID is computed from that other bone's *previous*
    state (``CalBone::calculateState`` reads the parent by PARENTID). Requiring every
    CHILDID to point back by PARENTID, once per parent, keeps the propagation a tree, so
    the result does not depend on history. PARENTID loops are refused (below). Bones
    reachable from no root by CHILDID stay legal: Cal3D
    leaves them unposed with zero skinning matrices (§5, surprise 8), and so do we.
    """
    n = len(parents)

    def where(i):
        line = lines[i] if lines is not None else None
        name = names[i] if names is not None else str(i)
        return line, f"bone {i} ({name!r})"

    for i in range(n):
        p = int(parents[i])
        if p < -1 or p >= n:
            line, item = where(i)
            raise ModelError(f"PARENTID {p} is out of range (-1..{n - 1})", path, line, item)
        if p == i:
            line, item = where(i)
            raise ModelError("bone is its own parent", path, line, item)
    # Every PARENTID chain must end at a root (-1). A loop (bone 0's parent 1, 1's parent 0)
    # leaves its bones with no root to pose them from: Cal3D would leave them unposed, and
    # walking up from a bone to its root would never end. Refused; each bone is visited once.
    state = [0] * n  # 0 = not seen, 1 = on the current walk, 2 = leads to a root
    for start in range(n):
        walk = []
        b = start
        while b >= 0 and state[b] == 0:
            state[b] = 1
            walk.append(b)
            b = int(parents[b])
        if b >= 0 and state[b] == 1:  # came back to this walk: a loop
            loop = walk[walk.index(b):]
            line, item = where(b)
            chain = " → ".join(str(x) for x in loop + [b])
            raise ModelError(f"PARENTID links form a loop ({chain}): these bones have no root",
                             path, line, item)
        for x in walk:
            state[x] = 2
    for i in range(n):
        seen = set()
        for c in children[i]:
            line, item = where(i)
            if c < 0 or c >= n:
                raise ModelError(f"CHILDID {c} is out of range (0..{n - 1})", path, line, item)
            if c in seen:
                raise ModelError(f"CHILDID {c} is listed twice", path, line, item)
            if int(parents[c]) != i:
                raise ModelError(
                    f"CHILDID {c} names bone {c} whose PARENTID is {int(parents[c])}, not {i} "
                    "(Cal3D would pose it from stale state; refused)",
                    path, line, item,
                )
            seen.add(c)


def finite_float(x: float) -> str:
    """The shortest text that reads back as exactly ``x`` (``repr``), refusing non-finite
    numbers and those beyond the float range Cal3D reads (which it would read as infinite)."""
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write the non-finite number {x!r} to a Cal3D file")
    if abs(x) > FLOAT32_MAX:
        raise ValueError(f"cannot write {x!r} to a Cal3D file: beyond the float range")
    return repr(x)
