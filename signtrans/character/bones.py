"""The canonical pose bones (design §2) and the left/right naming rule.

Keyframes address bones by these names. ``L`` = levá (left), ``P`` = pravá (right), the
avatar's own sides; A/B/C are a finger's joints from the knuckle outwards (for the thumb:
A = CMC, B = MCP, C = IP). An avatar may add helper bones named in the same style.
"""

from __future__ import annotations

__all__ = ["SIDES", "FINGERS", "ARM_BONES", "POSE_BONES", "HELPER_BONES", "mirror_name", "side_of"]

SIDES = ("L", "P")
FINGERS = ("Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek")
ARM_BONES = ("Rameno", "Paze", "Predlokti", "Zapesti")


def _side_bones(side: str) -> tuple[str, ...]:
    arm = tuple(side + b for b in ARM_BONES)
    fingers = tuple(f"{side}{f}{j}" for f in FINGERS for j in "ABC")
    return arm + fingers


#: Every bone a keyframe of the seed program may name, in a stable order.
POSE_BONES: tuple[str, ...] = ("Zada", "Hlava") + _side_bones("L") + _side_bones("P")

#: Helper bones of the bundled avatar (same naming style); keyframes may address them too.
HELPER_BONES: tuple[str, ...] = (
    "Panev",  # pelvis, the skeleton root
    "Krk",  # neck
    "Celist",  # jaw
    "LVicko", "PVicko",  # upper eyelids
    "LOboci", "POboci",  # brows
    "LOko", "POko",  # eyeballs (gaze)
    "HorniRet", "DolniRet",  # upper and lower lip
    "LKoutek", "PKoutek",  # mouth corners
)


def side_of(name: str) -> str | None:
    """``"L"`` or ``"P"`` for a sided bone name (``LPaze``), ``None`` for a midline one."""
    if len(name) > 1 and name[0] in SIDES and name[1].isupper():
        return name[0]
    return None


def mirror_name(name: str) -> str:
    """The bone on the other side: ``LPaze`` ↔ ``PPaze``; midline bones map to themselves."""
    side = side_of(name)
    if side is None:
        return name
    return ("P" if side == "L" else "L") + name[1:]
