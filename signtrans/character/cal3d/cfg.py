"""The ``.cfg`` model file of the Cal3D demos (reference/cal3d.md §3).

The library does not parse it; the demos (cally, the miniviewer) read one ``key=value`` per
line, whitespace allowed around ``=``; ``#`` starts a comment line; blank lines are skipped.
Keys: ``path`` (a folder for the file names that follow), ``scale``, ``skeleton``, ``mesh``,
``animation``, ``material``; files load in line order, the skeleton first.

Differences from the demos, for a friendlier tool: ``path=`` is a folder joined to the names
(the demos concatenate strings, so ``path=data`` + ``a.xsf`` gave ``dataa.xsf``) and it is
resolved against the cfg file's folder first, then the current directory; unknown keys do not
print a warning (library code never prints) but are kept in :attr:`ModelCfg.unknown` for the
caller to report; a second ``skeleton``, a part before the skeleton, a line without ``=`` and a
bad ``scale`` are refused with the line number.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

from ...errors import ModelError, OutputError
from ...fileio import write_atomic
from ...xmlsafe import parse_float
from .common import read_file_bytes

__all__ = ["ModelCfg", "read_cfg", "write_cfg"]

_KEYS = ("path", "scale", "skeleton", "mesh", "animation", "material")
#: A cfg file is a short list of names; anything bigger is not one.
MAX_CFG_BYTES = 1024 * 1024


@dataclass(frozen=True)
class ModelCfg:
    """What a ``.cfg`` file says, with every file name resolved to a path.

    Attributes:
        source: the cfg file.
        skeleton: the skeleton file.
        meshes, materials, animations: files in line order (material ``i`` is thread id ``i``).
        scale: ``scale=`` (1.0 when absent), applied only when rendering, as the demos do.
        unknown: ``(line, key)`` of keys the demos would warn about (e.g. ``morphanim``).
    """

    source: Path
    skeleton: Path
    meshes: tuple[Path, ...] = ()
    materials: tuple[Path, ...] = ()
    animations: tuple[Path, ...] = ()
    scale: float = 1.0
    unknown: tuple[tuple[int, str], ...] = ()


def _resolve(name: str, prefix: str, base: Path) -> Path:
    p = Path(prefix) / name if prefix else Path(name)
    if p.is_absolute():
        return p
    first = base / p
    if first.exists() or not p.exists():
        return first
    return p.resolve()


def read_cfg(path: str | os.PathLike[str]) -> ModelCfg:
    """Parse a ``.cfg`` file; the named files are resolved, not yet read."""
    path = Path(path)
    data = read_file_bytes(path, MAX_CFG_BYTES)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise ModelError(f"not UTF-8 text (byte {e.start})", path) from None
    base = path.resolve().parent
    prefix = ""
    skeleton: Path | None = None
    parts: dict[str, list[Path]] = {"mesh": [], "material": [], "animation": []}
    scale = 1.0
    unknown = []
    for number, raw in enumerate(text.splitlines(), start=1):
        if any(ord(c) < 32 and c != "\t" for c in raw):
            # A NUL would reach os.stat as a file name ("embedded null byte"); no control
            # character belongs in a cfg line.
            bad = next(c for c in raw if ord(c) < 32 and c != "\t")
            raise ModelError(f"control character {bad!r} in the line (a cfg file is text)",
                             path, number)
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if "=" not in line:
            raise ModelError(f"expected key=value, found {line!r}", path, number)
        key, value = (s.strip() for s in line.split("=", 1))
        if key not in _KEYS:
            unknown.append((number, key))
            continue
        if key == "path":
            prefix = value
            continue
        if key == "scale":
            try:
                scale = parse_float(value)
            except ValueError:
                scale = math.nan
            if not (math.isfinite(scale) and scale > 0):
                raise ModelError(f"scale must be a positive number, found {value!r}", path,
                                 number, "scale")
            continue
        if not value:
            raise ModelError(f"{key}= names no file", path, number, key)
        resolved = _resolve(value, prefix, base)
        if key == "skeleton":
            if skeleton is not None:
                raise ModelError("a second skeleton (a model has one)", path, number, key)
            skeleton = resolved
        else:
            if skeleton is None:  # CalCoreModel needs the skeleton before any other part
                raise ModelError(f"{key} before the skeleton", path, number, key)
            parts[key].append(resolved)
    if skeleton is None:
        raise ModelError("no skeleton= line", path)
    return ModelCfg(
        source=path, skeleton=skeleton, meshes=tuple(parts["mesh"]),
        materials=tuple(parts["material"]), animations=tuple(parts["animation"]),
        scale=scale, unknown=tuple(unknown),
    )


def write_cfg(
    path: str | os.PathLike[str],
    skeleton: str | os.PathLike[str],
    meshes=(),
    materials=(),
    animations=(),
    scale: float | None = None,
    comment: str | None = None,
) -> None:
    """Write a ``.cfg`` file; file names are written as given (relative to the cfg's folder
    is what :func:`read_cfg` resolves first)."""
    out = []
    if comment:
        out.extend("# " + c for c in comment.splitlines())
    if scale is not None:
        if not (math.isfinite(scale) and scale > 0):
            raise OutputError(f"{path}: scale must be a positive number, not {scale!r}")
        out.append(f"scale={scale!r}")
    for key, names in (("skeleton", [skeleton]), ("mesh", meshes), ("material", materials),
                       ("animation", animations)):
        for n in names:
            n = os.fspath(n)
            if "\n" in n or "\r" in n or not n.strip() or n != n.strip():
                raise OutputError(f"{path}: cannot write the file name {n!r}")
            out.append(f"{key}={n}")
    write_atomic(path, "\n".join(out) + "\n")
