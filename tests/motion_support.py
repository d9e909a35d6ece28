"""In-memory skeletons, meshes and clips for the motion tests (no files, no avatar needed).

:func:`synthetic_skeleton` builds a human-sized skeleton whose rest frames follow the
anatomical rule of ``signtrans.character.anatomy`` (Y along the bone, X the flexion axis, left
frames the mirror images of the right ones with X negated), from absolute rest frames and joint
positions, the way an avatar generator would. Its rest-local rotations are therefore far from
the identity, which exercises the ``rest_local ⊗ q`` convention.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from signtrans import rotation
from signtrans.character.bones import FINGERS
from signtrans.character.model import Skeleton, Submesh
from signtrans.lexicon.keyframes import Clip, HandPlacement, Keyframe
from signtrans.lexicon.plan import PlanItem

_MIRROR = np.diag([-1.0, 1.0, 1.0])


def _frame(x, y, z) -> np.ndarray:
    return np.stack([x, y, z], axis=1).astype(float)


# Right-side (P, at -x) and midline frames, columns X Y Z in model space.
_TRUNK = _frame((1, 0, 0), (0, 0, 1), (0, -1, 0))  # Y up, +flex bends forward
_CLAVICLE_P = _frame((0, 1, 0), (-1, 0, 0), (0, 0, 1))  # Y outward to the shoulder
_ARM_P = _frame((-1, 0, 0), (0, 0, -1), (0, -1, 0))  # Y down, +flex brings the limb forward
_HAND_P = _frame((0, -1, 0), (0, 0, -1), (1, 0, 0))  # palm (+Z) toward the thigh


def _left(frame: np.ndarray) -> np.ndarray:
    out = _MIRROR @ frame
    out[:, 0] = -out[:, 0]
    return out


def synthetic_skeleton(asymmetric: bool = False) -> Skeleton:
    """Every pose bone (``POSE_BONES``) plus a pelvis root, human proportions in metres.

    With ``asymmetric`` the left forearm is 2 cm longer, so that mirror tests can fail.
    """
    bones: list[tuple[str, str | None, np.ndarray, np.ndarray]] = []  # name, parent, pos, frame

    def add(name, parent, pos, frame):
        bones.append((name, parent, np.asarray(pos, float), frame))

    add("Panev", None, (0, 0, 1.0), _TRUNK)
    add("Zada", "Panev", (0, 0.0, 1.05), _TRUNK)
    add("Krk", "Zada", (0, 0.0, 1.45), _TRUNK)
    add("Hlava", "Krk", (0, 0.0, 1.55), _TRUNK)
    for side in ("P", "L"):
        sx = -1.0 if side == "P" else 1.0
        fix = (lambda f: f) if side == "P" else _left
        extra = 0.02 if (asymmetric and side == "L") else 0.0
        add(f"{side}Rameno", "Zada", (sx * 0.03, 0.0, 1.42), fix(_CLAVICLE_P))
        add(f"{side}Paze", f"{side}Rameno", (sx * 0.18, 0.0, 1.40), fix(_ARM_P))
        add(f"{side}Predlokti", f"{side}Paze", (sx * 0.18, 0.0, 1.10), fix(_ARM_P))
        add(f"{side}Zapesti", f"{side}Predlokti", (sx * 0.18, 0.0, 0.84 - extra), fix(_HAND_P))
        wrist_z = 0.84 - extra
        for k, finger in enumerate(FINGERS):
            # knuckles across the palm, thumb forward (−y) at the wrist
            y = -0.03 + 0.015 * k if finger != "Palec" else -0.03
            z = wrist_z - (0.10 if finger != "Palec" else 0.03)
            lengths = (0.04, 0.025, 0.018) if finger != "Palec" else (0.045, 0.03, 0.022)
            parent = f"{side}Zapesti"
            for j, seg in zip("ABC", (0.0, *np.cumsum(lengths)[:2]), strict=True):
                name = f"{side}{finger}{j}"
                add(name, parent, (sx * 0.18, y, z - seg), fix(_HAND_P))
                parent = name
    names = tuple(b[0] for b in bones)
    idx = {n: i for i, n in enumerate(names)}
    parents = np.array([idx[p] if p else -1 for _, p, _, _ in bones], dtype=np.int32)
    abs_q = rotation.from_matrix(np.stack([b[3] for b in bones]))
    abs_p = np.stack([b[2] for b in bones])
    n = len(bones)
    translation = np.zeros((n, 3))
    rot = np.zeros((n, 4))
    for i in range(n):
        p = parents[i]
        if p < 0:
            translation[i] = abs_p[i]
            rot[i] = abs_q[i]
        else:
            inv = rotation.conjugate(abs_q[p])
            translation[i] = rotation.rotate(inv, abs_p[i] - abs_p[p])
            rot[i] = rotation.multiply(inv, abs_q[i])
    inv_q = rotation.conjugate(abs_q)
    inv_t = -rotation.rotate(inv_q, abs_p)
    children = tuple(tuple(int(c) for c in np.nonzero(parents == i)[0]) for i in range(n))
    return Skeleton(names, parents, children, translation, rot, inv_t, inv_q)


def synthetic_submesh(skeleton: Skeleton, seed: int = 0) -> Submesh:
    """Three vertices per bone near its joint, each bound to the bone and its parent."""
    from signtrans.character.kinematics import joint_positions

    rng = np.random.default_rng(seed)
    joints = joint_positions(skeleton, rotation.identity(len(skeleton)))
    pos, bones, weights = [], [], []
    for i in range(len(skeleton)):
        parent = max(int(skeleton.parents[i]), 0)
        for _ in range(3):
            pos.append(joints[i] + rng.normal(scale=0.02, size=3))
            w = rng.uniform(0.5, 1.0)
            bones.append((i, parent))
            weights.append((w, 1.0 - w))
    v = len(pos)
    normals = rng.normal(size=(v, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return Submesh(
        material=0,
        positions=np.array(pos),
        normals=normals,
        texcoords=np.zeros((v, 0, 2)),
        influence_bones=np.array(bones, dtype=np.int32),
        influence_weights=np.array(weights),
        faces=np.array([[i, i + 1, i + 2] for i in range(0, v - 2, 3)], dtype=np.int32),
        collapse_ids=np.full(v, -1, np.int32),
        collapse_counts=np.zeros(v, np.int32),
    )


def keyframe(time_ms: float, hold_ms: float = 0.0, ease=None, placements=(), **rotations):
    """A keyframe from milliseconds and ``bone=quaternion`` keywords."""
    return Keyframe(time=time_ms / 1000.0,
                    rotations={k: np.asarray(v, float) for k, v in rotations.items()},
                    hold=hold_ms / 1000.0, ease=ease, placements=tuple(placements))


def clip(name: str, *keyframes: Keyframe) -> Clip:
    return Clip(name=name, keyframes=tuple(keyframes), source=f"signs/{name}.xml")


def sign(gloss: str, surface: str, k: int = 0, kind: str = "sign", clips=None) -> PlanItem:
    return PlanItem(gloss=gloss, kind=kind, span=(k, k + 1), surface=surface, lemma=surface,
                    clips=tuple(clips) if clips else (gloss,))


#: Pause lengths the test plans carry (the planner's job in real plans).
TEST_PAUSES = {".": 0.6, ",": 0.25, "?": 0.8}


def pause(punct: str, k: int = 0) -> PlanItem:
    return PlanItem(gloss=punct, kind="pause", span=(k, k + 1), surface=punct,
                    pause=TEST_PAUSES.get(punct, 0.4))


def flex(bone: str, degrees: float, spread: float = 0.0, twist: float = 0.0) -> np.ndarray:
    from signtrans.character.anatomy import anatomical_rotation

    return anatomical_rotation(bone, degrees, spread, twist)


def place(hand: str, point, palm=None, fingers=None) -> HandPlacement:
    return HandPlacement(hand=hand, location=None, offset=np.asarray(point, float),
                         palm=None if palm is None else np.asarray(palm, float),
                         fingers=None if fingers is None else np.asarray(fingers, float))


@cache
def bundled_pipeline():
    """One :class:`~signtrans.pipeline.Pipeline` of the bundled lexicon and avatar, shared by
    the motion tests that measure on the skinned avatar."""
    from signtrans.pipeline import Pipeline

    return Pipeline()


@cache
def skin_probe():
    """The :class:`~signtrans.motion.contact.SkinProbe` of :func:`bundled_pipeline`'s avatar."""
    from signtrans.motion.contact import SkinProbe

    return SkinProbe(bundled_pipeline().model)
