"""Framing figures of a timeline under a camera (issue 15 item 6), from the CPU-skinned mesh.

Shared by ``tests/test_camera_framing.py`` and ``benchmarks/bench_framing.py``. Independent of
:func:`signtrans.render.camera.hand_reach` (which the camera is fitted with): the hand
vertices are found here by their main bone (each wrist's subtree: palm, fingers, fingertips)
and projected with :meth:`Camera.project` at every rendered frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from tempo_support import parts_outside, vertex_subset

#: The three sentences the issue measured, and the greeting whose fingertips left the top.
SENTENCES = ("Dobrý den, jmenuji se Kateřina.", "Jedu do Jihlavy.",
             "Zítra bude pršet a v Praze bude zima.", "Ahoj")


@dataclass(frozen=True)
class Framing:
    """What one camera shows of one timeline.

    Attributes:
        frames: frames rendered (at the ``fps`` measured).
        out: frames with a hand vertex outside the picture.
        worst: the farthest a hand vertex is outside, pixels (0 when none is).
        clearance: the nearest a hand vertex comes to an edge, pixels (negative: outside).
        fill_width, fill_height: the largest fraction of the picture's width and height
            the skinned figure covers at a frame (what is inside the picture).
    """

    frames: int
    out: int
    worst: float
    clearance: float
    fill_width: float
    fill_height: float


def hand_parts(model) -> list:
    """The submeshes reduced to the vertices whose main bone is in a wrist's subtree."""
    sk = model.skeleton
    hand = np.zeros(len(sk), bool)
    for wrist in ("LZapesti", "PZapesti"):
        hand[sk.index(wrist)] = True
    parents = np.asarray(sk.parents)
    for _ in range(len(sk)):
        hand |= (parents >= 0) & hand[np.maximum(parents, 0)]
    parts = []
    for mesh in model.meshes:
        for sub in mesh.submeshes:
            ids = np.asarray(sub.influence_bones)
            if ids.shape[1] == 0 or len(ids) == 0:
                continue
            w = np.where(ids >= 0, np.asarray(sub.influence_weights, float), -1.0)
            top = ids[np.arange(len(ids)), np.argmax(w, axis=1)]
            keep = np.nonzero((top >= 0) & hand[np.maximum(top, 0)])[0]
            if len(keep):
                parts.append(vertex_subset(sub, keep))
    return parts


def framing(timeline, model, camera, width: int = 1280, height: int = 720, fps: float = 25.0,
            fill_fps: float = 5.0) -> Framing:
    """The :class:`Framing` figures: hands at every frame at ``fps``, the figure's fill at
    ``fill_fps`` (every mesh vertex skinned: the dearer measurement)."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin

    out, worst, clearance = parts_outside(timeline, model.skeleton, hand_parts(model), camera,
                                          width, height, fps)
    subs = [s for m in model.meshes for s in m.submeshes]
    fill_w = fill_h = 0.0
    ft = timeline.frame_times(fill_fps)
    tr = pose_transforms(model.skeleton, timeline.poses_at(ft))
    for i in range(len(ft)):
        px = np.concatenate([camera.project(skin(s, tr[i])[0], width, height)[0] for s in subs])
        inside = ((px[:, 0] >= 0) & (px[:, 0] <= width) & (px[:, 1] >= 0)
                  & (px[:, 1] <= height))
        px = px[inside]
        if len(px):
            fill_w = max(fill_w, float(np.ptp(px[:, 0]) / width))
            fill_h = max(fill_h, float(np.ptp(px[:, 1]) / height))
    return Framing(len(out), int(out.sum()), worst, clearance, fill_w, fill_h)


def pud_sentences(n: int = 50) -> list[str]:
    """The first ``n`` sentences of the Czech PUD corpus in ``tests/data`` (as the other bars
    pick them: ``tests/test_clearance.py``, ``tests/tempo_support.py``)."""
    from tempo_support import pud_sentences as first

    return first(n)
