"""Named body sites: where on (or in front of) the body a hand is placed.

A site is a bone plus an offset in that bone's rest frame, so it follows the body when the
trunk or head moves. Each avatar ships its own sites in ``sites.txt`` beside its ``.cfg``
(the bundled one is written by ``python -m signtrans.character.avatar``), one site a line::

    # name          side    bone      x       y       z       [palm=x,y,z]
    chin            mid     Celist    0.0     0.052   -0.038
    cheek           same    Hlava     ...

``side`` says where the site is for each hand: ``mid`` (on the midline, the same for both
hands), ``same`` (on the hand's own side: the file gives the right-side site, and the left
hand uses its mirror image: the mirrored bone, ``P…`` → ``L…``, and the mirrored offset; a
midline bone such as ``Hlava`` stays, only its offset is mirrored), ``other`` (on the
opposite side, e.g. ``shoulder-other``). Offsets are
metres in the bone's rest frame (``signtrans.character.anatomy``); a left-side offset is the
right one with x negated, which is the mirror image because left frames are mirrored with X
negated. ``palm`` (optional) is the direction the palm faces at that site for the right hand,
in avatar space at rest (mirrored for the left).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..xmlsafe import parse_float, read_bytes
from .bones import mirror_name, side_of

__all__ = ["BodySite", "SITE_NAMES", "SITES_FILE", "load_sites", "read_sites", "site_position",
           "site_palm", "format_sites"]

SITES_FILE = "sites.txt"
#: A sites file is a few dozen lines; anything bigger is not one.
MAX_SITES_BYTES = 1024 * 1024

#: The sites every avatar must define (docs/lexicon-format.md).
SITE_NAMES = ("forehead", "eyes", "nose", "mouth", "chin", "cheek", "ear", "neck", "chest",
              "stomach", "shoulder", "shoulder-other", "neutral", "fingerspelling")

_SIDES = ("mid", "same", "other")
_MIRROR = np.array([-1.0, 1.0, 1.0])


@dataclass(frozen=True, eq=False)
class BodySite:
    """One named site.

    Attributes:
        name: the site's name (``chin``).
        side: ``"mid"``, ``"same"`` or ``"other"`` (which hand's side the bone is on).
        bone: the bone as written in the file (the right-side bone for sided sites).
        offset: ``(3,) float64`` metres in the bone's rest frame (right side).
        palm: ``(3,) float64`` unit palm direction for the right hand at rest, or ``None``.
    """

    name: str
    side: str
    bone: str
    offset: np.ndarray
    palm: np.ndarray | None = None

    def bone_for(self, hand: str) -> str:
        """The bone that carries this site for ``hand`` (``"P"`` or ``"L"``)."""
        if self.side == "mid" or side_of(self.bone) is None:
            # a midline bone carries both sides; only the offset is mirrored
            return self.bone
        own = self.bone if hand == "P" else mirror_name(self.bone)
        return own if self.side == "same" else mirror_name(own)

    def offset_for(self, hand: str) -> np.ndarray:
        """``(3,)`` offset in the rest frame of :meth:`bone_for` ``(hand)``."""
        if self.side == "mid":
            return self.offset.copy()
        mirrored = (hand == "L") != (self.side == "other")
        return self.offset * _MIRROR if mirrored else self.offset.copy()


def read_sites(path: str | os.PathLike[str]) -> dict[str, BodySite]:
    """Parse a sites file. Raises :class:`ModelError` naming the file and line."""
    path = Path(path)
    if not path.exists() and not path.is_symlink():
        raise ModelError("body-sites file not found", path)
    data = read_bytes(path, MAX_SITES_BYTES, error=ModelError, too_large=ModelError)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ModelError(f"not UTF-8 text (byte {e.start})", path) from None
    sites: dict[str, BodySite] = {}
    for n, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        palm = None
        if words[-1].startswith("palm="):
            palm = _numbers(words.pop()[5:].split(","), 3, path, n, "palm")
            length = float(np.linalg.norm(palm))
            if length == 0.0:
                raise ModelError("palm direction must not be zero", path, n,
                                 words[0] if words else None)
            palm = palm / length
        if len(words) != 6:
            raise ModelError("expected: name side bone x y z [palm=x,y,z]", path, n,
                             words[0] if words else None)
        name, side, bone = words[:3]
        if side not in _SIDES:
            raise ModelError(f"side must be one of {', '.join(_SIDES)}, not {side!r}", path, n,
                             name)
        if side == "mid" and side_of(bone) is not None:
            raise ModelError(f"a midline site needs a midline bone, not {bone!r}", path, n, name)
        if side != "mid" and side_of(bone) == "L":
            raise ModelError(f"a sided site names the right-side bone (P…), not {bone!r}", path,
                             n, name)
        if name in sites:
            raise ModelError("site defined twice", path, n, name)
        sites[name] = BodySite(name, side, bone, _numbers(words[3:], 3, path, n, name), palm)
    missing = [s for s in SITE_NAMES if s not in sites]
    if missing:
        raise ModelError(f"missing sites: {', '.join(missing)}", path)
    return sites


def _numbers(words, count, path, line, item) -> np.ndarray:
    try:
        values = np.array([parse_float(w) for w in words])
    except ValueError:
        raise ModelError(f"expected {count} numbers, not {' '.join(words)!r}", path, line,
                         item) from None
    if len(values) != count or not np.all(np.isfinite(values)):
        raise ModelError(f"expected {count} finite numbers, not {' '.join(words)!r}", path,
                         line, item)
    return values


def format_sites(sites: dict[str, BodySite], header: str = "") -> str:
    """The text of a sites file (what :func:`read_sites` reads back)."""
    lines = [f"# {h}" if h else "#" for h in header.splitlines()]
    lines.append("# name           side   bone        x          y          z   [palm=x,y,z]")
    for s in sites.values():
        nums = " ".join(f"{v:10.4f}" for v in s.offset)
        extra = "" if s.palm is None else "  palm=" + ",".join(f"{v:g}" for v in s.palm)
        lines.append(f"{s.name:<16} {s.side:<6} {s.bone:<10} {nums}{extra}")
    return "\n".join(lines) + "\n"


def load_sites(model_or_cfg) -> dict[str, BodySite]:
    """The sites of an avatar: a :class:`CoreModel` (loaded from a cfg) or a ``.cfg`` path.

    The file is ``sites.txt`` in the cfg's folder. Sites whose bone the model's skeleton lacks
    are refused.
    """
    from .model import CoreModel

    skeleton = None
    if isinstance(model_or_cfg, CoreModel):
        if model_or_cfg.source is None:
            raise ModelError("the model was not loaded from a file, so it has no sites file",
                             item=model_or_cfg.name)
        cfg = Path(model_or_cfg.source)
        skeleton = model_or_cfg.skeleton
    else:
        cfg = Path(model_or_cfg)
    path = cfg.parent / SITES_FILE
    sites = read_sites(path)
    if skeleton is not None:
        names = set(skeleton.names)
        for s in sites.values():
            for hand in ("P", "L"):
                if s.bone_for(hand) not in names:
                    raise ModelError(f"bone {s.bone_for(hand)!r} is not in the skeleton", path,
                                     item=s.name)
    return sites


def _bone_state(skeleton, pose, bone: str):
    from .. import rotation
    from .kinematics import absolute_transforms, local_rotations

    q = local_rotations(skeleton, {} if pose is None else pose)
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation, q)
    try:
        i = skeleton.index(bone)
    except KeyError:
        raise ModelError("the site's bone is not in the skeleton", item=bone) from None
    return abs_t[..., i, :], abs_q[..., i, :], rotation


def site_position(site: BodySite, side: str, skeleton, pose=None) -> np.ndarray:
    """``(3,)`` avatar-space position of ``site`` for the hand on ``side`` (``"P"``/``"L"``).

    ``pose``: bone → keyframe rotation (``w x y z``), or a ``(n, 4)`` array, as
    :func:`signtrans.character.kinematics.local_rotations` takes; ``None`` is the rest pose.
    """
    if side not in ("P", "L"):
        raise ValueError(f"side must be 'P' or 'L', not {side!r}")
    t, q, rotation = _bone_state(skeleton, pose, site.bone_for(side))
    return t + rotation.rotate(q, site.offset_for(side))


def site_palm(site: BodySite, side: str) -> np.ndarray | None:
    """``(3,)`` palm direction at ``site`` for the hand on ``side`` (rest pose), or ``None``."""
    if site.palm is None:
        return None
    return site.palm * _MIRROR if side == "L" else site.palm.copy()
