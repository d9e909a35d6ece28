"""Tempo, speed-profile and framing figures of a timeline (issue 15 items 5–6).

Shared by ``tests/test_tempo.py`` and ``benchmarks/bench_tempo.py``; every figure is computed
from the timeline itself (the wrist joints in model space, from the poses it gives, the
non-manual channels included) and, for framing, from the CPU-skinned mesh projected by the
default camera.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: The three sentences the issue measured.
SENTENCES = ("Dobrý den, jmenuji se Kateřina.", "Jedu do Jihlavy.",
             "Zítra bude pršet a v Praze bude zima.")

_WRISTS = ("PZapesti", "LZapesti")


def wrist_positions(timeline, skeleton, times: np.ndarray) -> np.ndarray:
    """``(len(times), 2, 3)`` model-space positions (m) of the right and left wrist joints."""
    from signtrans.character.kinematics import joint_positions

    idx = [skeleton.index(w) for w in _WRISTS]
    out = []
    for lo in range(0, len(times), 2048):
        out.append(joint_positions(skeleton, timeline.poses_at(times[lo:lo + 2048]))[:, idx])
    return np.concatenate(out) if out else np.zeros((0, 2, 3))


def peak_wrist_speed(timeline, skeleton, rate: float = 500.0) -> float:
    """The fastest either wrist moves (m/s), from samples ``1 / rate`` s apart."""
    t = np.arange(0.0, timeline.duration, 1.0 / rate)
    p = wrist_positions(timeline, skeleton, t)
    if len(p) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(p, axis=0), axis=-1).max() * rate)


def end_still(timeline, skeleton, threshold: float = 0.01, angular_threshold: float = 0.1,
              rate: float = 200.0) -> float:
    """The frozen end hold as a viewer sees it (s): the longest stretch, from the start of
    the last sign to the end, in which neither wrist moves faster than ``threshold`` (m/s)
    and no joint turns faster than ``angular_threshold`` (rad/s) in the manual channel. It
    counts a held last pose, a pause before the way back to rest and the rest pose at the end
    alike (the old timelines: 0.8 s, the last hold and the sentence's closing pause)."""
    from signtrans.character.kinematics import joint_positions
    from signtrans.motion.interpolate import angular_speed

    signs = [c for c in timeline.glosses if c.kind != "pause"]
    start = signs[-1].start if signs else 0.0
    t = np.arange(start, timeline.duration + 0.5 / rate, 1.0 / rate)
    if len(t) < 2:
        return 0.0
    idx = [skeleton.index(w) for w in _WRISTS]
    poses = timeline.spline.evaluate(t)
    p = joint_positions(skeleton, poses)[:, idx]
    turning = angular_speed(poses, 1.0 / rate).max(axis=-1)  # the fastest bone, rad/s
    still = ((np.linalg.norm(np.diff(p, axis=0), axis=-1).max(axis=-1) * rate <= threshold)
             & (turning <= angular_threshold))
    longest = run = 0
    for s in still:
        run = run + 1 if s else 0
        longest = max(longest, run)
    return longest / rate


def acceleration_jumps(timeline, skeleton, h: float = 1e-3) -> np.ndarray:
    """``(K,)`` the jump of either wrist's acceleration (m/s²) across each key (0 at the ends).

    The acceleration on each side of a key comes from one-sided second-order differences
    (``(2p0 - 5p1 + 4p2 - p3) / h²``) of samples inside the segment on that side, so a kink
    at the key is not smeared over it.
    """
    times = timeline.times
    inner = times[1:-1]
    jumps = np.zeros(len(times))
    if len(inner) == 0:
        return jumps
    gaps = np.minimum(np.diff(times)[:-1], np.diff(times)[1:])
    step = np.minimum(h, gaps / 4.0)[:, None]
    k = np.arange(4)[None, :]
    before = inner[:, None] - k * step
    after = inner[:, None] + k * step
    pb = wrist_positions(timeline, skeleton, before.reshape(-1)).reshape(len(inner), 4, 2, 3)
    pa = wrist_positions(timeline, skeleton, after.reshape(-1)).reshape(len(inner), 4, 2, 3)
    coef = np.array([2.0, -5.0, 4.0, -1.0])[None, :, None, None]
    s2 = (step * step)[:, :, None, None]
    acc_b = np.sum(coef * pb, axis=1) / s2[:, 0]
    acc_a = np.sum(coef * pa, axis=1) / s2[:, 0]
    jumps[1:-1] = np.linalg.norm(acc_a - acc_b, axis=-1).max(axis=-1)
    return jumps


@dataclass(frozen=True)
class Tempo:
    """Tempo figures of one timeline.

    Attributes:
        duration: seconds, first frame to last.
        letters_per_s: fingerspelling rate inside words of 3 or more letters: letters after the
            first / time from the end of the first letter's hold to the end of the last's
            (``nan`` without such a word).
        signs_per_s: signs (plan items of kind ``sign`` or ``number``) per second of the time
            they take, each from the start of the transition into it to the end of its hold
            (pauses, the lead-in and the way back to rest are not counted).
        end_hold: seconds the pose stays frozen at the end (the last key's stop to the end).
        start_still: seconds before anything moves.
    """

    duration: float
    letters_per_s: float
    signs_per_s: float
    end_hold: float
    start_still: float


def tempo(timeline, plan) -> Tempo:
    """The :class:`Tempo` of a timeline built from ``plan``."""
    letters = 0
    spelled = 0.0
    for _item, cue in _spelled_words(timeline, plan):
        letters += len(cue) - 1
        spelled += cue[-1].end - cue[0].end
    # each sign's own stretch: the transition into it, its movement and its hold
    signs = [c for c in timeline.glosses if c.kind in ("sign", "number")]
    span = sum(c.end - c.start for c in signs)
    times = timeline.times
    # the frozen end: the stretch after the last key whose pose differs from the final one
    final = timeline.key_poses[-1]
    same = np.all(np.isclose(np.abs(np.sum(timeline.key_poses * final, axis=-1)), 1.0,
                             rtol=0, atol=1e-12), axis=-1)
    last_moving = int(np.nonzero(~same)[0][-1]) + 1 if (~same).any() else 0
    first = timeline.key_poses[0]
    same0 = np.all(np.isclose(np.abs(np.sum(timeline.key_poses * first, axis=-1)), 1.0,
                              rtol=0, atol=1e-12), axis=-1)
    first_moving = int(np.nonzero(~same0)[0][0]) - 1 if (~same0).any() else 0
    return Tempo(
        duration=timeline.duration,
        letters_per_s=letters / spelled if spelled > 0 else float("nan"),
        signs_per_s=len(signs) / span if span > 0 else float("nan"),
        end_hold=float(times[-1] - times[last_moving]),
        start_still=float(times[max(first_moving, 0)]),
    )


def _spelled_words(timeline, plan):
    """``(item, [clip cues of its letters])`` for each fingerspelled word of 3+ letters."""
    cues = iter(timeline.clip_cues)
    by_item = []
    for g in timeline.glosses:
        if g.kind == "pause":
            continue
        mine = []
        for c in cues:
            mine.append(c)
            if c.end >= g.end - 1e-12:
                break
        by_item.append((g, mine))
    return [(g, c) for g, c in by_item if g.kind == "fingerspelled" and len(c) >= 3]


def fingertip_vertices(model) -> list[np.ndarray]:
    """Per submesh, the indices of the vertices whose main bone is a fingertip segment (C)."""
    names = model.skeleton.names
    tips = np.array([n[0] in "PL" and n.endswith("C") and n[1:-1] in (
        "Palec", "UKazovacek", "Prostrednicek", "Prstenicek", "Malicek") for n in names])
    out = []
    for mesh in model.meshes:
        for sub in mesh.submeshes:
            ids = np.asarray(sub.influence_bones)
            w = np.where(ids >= 0, np.asarray(sub.influence_weights, float), -1.0)
            if ids.shape[1] == 0:
                out.append(np.zeros(0, int))
                continue
            top = ids[np.arange(len(ids)), np.argmax(w, axis=1)]
            out.append(np.nonzero((top >= 0) & tips[np.maximum(top, 0)])[0])
    return out


def fingertips_outside(timeline, model, camera, width: int = 1280, height: int = 720,
                       fps: float = 25.0) -> tuple[int, int, float]:
    """``(frames with a fingertip vertex outside the picture, frames, worst overshoot px)``."""
    subs = [s for m in model.meshes for s in m.submeshes]
    parts = [vertex_subset(sub, pick) for sub, pick in zip(subs, fingertip_vertices(model),
                                                      strict=True) if len(pick)]
    out, worst, _ = parts_outside(timeline, model.skeleton, parts, camera, width, height, fps)
    return int(out.sum()), len(out), worst


def parts_outside(timeline, skeleton, parts, camera, width: int, height: int,
                  fps: float) -> tuple[np.ndarray, float, float]:
    """Where the vertices of ``parts`` (submeshes) go in the picture at each frame at ``fps``:
    ``(frames,) bool`` one is outside it, the farthest one is outside (px, 0 when none is)
    and the nearest one comes to an edge (px, negative when outside)."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin

    times = timeline.frame_times(fps)
    out = np.zeros(len(times), bool)
    worst, clearance = 0.0, np.inf
    for lo in range(0, len(times), 32):
        tr = pose_transforms(skeleton, timeline.poses_at(times[lo:lo + 32]))
        for part in parts:
            pos, _ = skin(part, tr)
            px, _ = camera.project(pos, width, height)
            over = np.maximum.reduce([-px[..., 0], px[..., 0] - width, -px[..., 1],
                                      px[..., 1] - height])
            out[lo:lo + 32] |= (over > 0).any(axis=-1)
            worst = max(worst, float(over.max()))
            clearance = min(clearance, float(-over.max()))
    return out, worst, clearance


def vertex_subset(sub, pick):
    """``sub`` reduced to its vertices ``pick`` (for skinning only those)."""
    import dataclasses

    return dataclasses.replace(
        sub, positions=np.asarray(sub.positions)[pick], normals=np.asarray(sub.normals)[pick],
        influence_bones=np.asarray(sub.influence_bones)[pick],
        influence_weights=np.asarray(sub.influence_weights)[pick])


def figure_width(timeline, model, camera, width: int = 1280, height: int = 720,
                 fps: float = 5.0) -> float:
    """The widest the skinned figure is on screen, as a fraction of the picture's width."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin

    subs = [s for m in model.meshes for s in m.submeshes]
    widest = 0.0
    times = timeline.frame_times(fps)
    tr = pose_transforms(model.skeleton, timeline.poses_at(times))
    for i in range(len(times)):
        xs = []
        for sub in subs:
            pos, _ = skin(sub, tr[i])
            px, _ = camera.project(pos, width, height)
            inside = (px[:, 1] >= 0) & (px[:, 1] <= height)
            xs.append(px[inside, 0])
        x = np.concatenate(xs)
        widest = max(widest, float((np.clip(x, 0, width).max() - np.clip(x, 0, width).min())
                                   / width))
    return widest


def pud_sentences(n: int = 50) -> list[str]:
    """The first ``n`` sentences of the Czech PUD test corpus shipped in ``tests/data``."""
    from pathlib import Path

    path = Path(__file__).resolve().parent / "data" / "corpus" / "cs_pud-ud-test.conllu"
    out: list[str] = []
    if n <= 0:
        return out
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("# text = "):
                out.append(line[len("# text = "):].strip())
                if len(out) == n:
                    break
    return out


def fingertip_extent(timeline, model, fps: float = 25.0) -> tuple[np.ndarray, np.ndarray]:
    """``(lo, hi)`` model-space corners of every fingertip vertex at every frame."""
    from signtrans.character.kinematics import pose_transforms
    from signtrans.character.skinning import skin

    picks = fingertip_vertices(model)
    subs = [s for m in model.meshes for s in m.submeshes]
    times = timeline.frame_times(fps)
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for start in range(0, len(times), 32):
        tr = pose_transforms(model.skeleton, timeline.poses_at(times[start:start + 32]))
        for sub, pick in zip(subs, picks, strict=True):
            if len(pick):
                pos, _ = skin(vertex_subset(sub, pick), tr)
                lo = np.minimum(lo, pos.reshape(-1, 3).min(axis=0))
                hi = np.maximum(hi, pos.reshape(-1, 3).max(axis=0))
    return lo, hi
