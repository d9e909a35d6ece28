"""A timeline's build made cheaper without changing it (issue 16 item 1): the clearance
checks skin a hand with the transforms of only the bones that move it, several poses in
one call, and the body surface's nearest-point query skips the poses whose points are all
out of a region's reach. The answers, and so the timelines, stay the same to the bit."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from signtrans import rotation
from signtrans.character import kinematics
from signtrans.character import sites as sites_mod
from signtrans.character.kinematics import absolute_transforms, local_rotations
from signtrans.character.skinning import skin
from signtrans.motion import clearance
from signtrans.pipeline import Pipeline


@cache
def _pipe() -> Pipeline:
    return Pipeline()


def _posed(skeleton, count: int, seed: int, spread: float):
    """``(abs_t (count, n, 3), abs_q (count, n, 4))`` of random poses: every bone turned by
    up to ``spread`` radians about a random axis."""
    rng = np.random.default_rng(seed)
    n = len(skeleton.names)
    axes = rng.normal(size=(count, n, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    pose = rotation.from_axis_angle(axes, rng.uniform(0.0, spread, size=(count, n)))
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, pose))
    return abs_t, abs_q


def test_a_hand_is_skinned_with_its_own_bones_only_and_the_same_to_the_bit(monkeypatch):
    pipe = _pipe()
    sk = pipe.model.skeleton
    abs_t, abs_q = _posed(sk, 4, 5, 1.5)
    asked = []
    real = kinematics.skinning_transforms
    monkeypatch.setattr(kinematics, "skinning_transforms",
                        lambda *a, **k: asked.append(k.get("bones")) or real(*a, **k))
    for hand in ("P", "L"):
        sample = pipe.sites.hands[hand]
        asked.clear()
        pos, nrm = sample.posed(sk, abs_t[0], abs_q[0])
        # the wrist, the fingers and the forearm, not the whole skeleton
        assert asked and asked[0] is not None and 0 < len(asked[0]) < len(sk) / 2
        full_pos, full_nrm = skin(sample, real(sk, abs_t[0], abs_q[0]))
        np.testing.assert_array_equal(pos, full_pos)
        np.testing.assert_array_equal(nrm, full_nrm)
        # several poses in one call: each the same as alone, positions without normals too
        many = sample.skinned(sk, abs_t, abs_q)
        assert many.shape == (4,) + full_pos.shape
        for i in range(4):
            np.testing.assert_array_equal(many[i], skin(sample, real(sk, abs_t[i],
                                                                     abs_q[i]))[0])


def test_the_bone_subset_of_the_skinning_transforms_is_the_full_ones_rows():
    sk = _pipe().model.skeleton
    abs_t, abs_q = _posed(sk, 3, 6, 2.0)
    bones = np.array([3, 0, len(sk) - 1, 7])
    np.testing.assert_array_equal(kinematics.skinning_transforms(sk, abs_t, abs_q,
                                                                 bones=bones),
                                  kinematics.skinning_transforms(sk, abs_t, abs_q)[:, bones])


def _nearest_of_every_pose(surface, points, skeleton, abs_t, abs_q):
    """``BodySurface.nearest`` with every pose's points turned into every region's frame
    (the code before the sphere test)."""
    real = sites_mod._poses_near
    try:
        sites_mod._poses_near = lambda spheres, q_b, *a: np.ones(q_b.shape[:2], bool)
        return surface.nearest(points, skeleton, abs_t, abs_q)
    finally:
        sites_mod._poses_near = real


def test_nearest_skips_the_poses_far_from_a_region_with_the_same_answers(monkeypatch):
    pipe = _pipe()
    sk, surface = pipe.model.skeleton, pipe.sites.surface
    abs_t, abs_q = _posed(sk, 12, 8, 1.2)
    # each hand's skin in each pose: some near the body, some far from some regions
    pts = np.concatenate([pipe.sites.hands[h].skinned(sk, abs_t, abs_q) for h in "PL"],
                         axis=1)
    got = surface.nearest(pts, sk, abs_t, abs_q)
    want = _nearest_of_every_pose(surface, pts, sk, abs_t, abs_q)
    for g, w in zip(got, want, strict=True):
        np.testing.assert_array_equal(g, w)
    assert np.isfinite(got[0]).any() and np.isinf(got[0]).any()  # both cases occur
    # one hand's skin three metres in front of the body: nothing is turned into any
    # region's frame but the poses' sphere centres
    rotated = []
    real = rotation.rotate
    monkeypatch.setattr(rotation, "rotate",
                        lambda q, v: rotated.append(np.shape(v)[:-1]) or real(q, v))
    far = pipe.sites.hands["P"].skinned(sk, abs_t, abs_q) + np.array([0.0, 0.0, 3.0])
    d, _, _, _ = surface.nearest(far, sk, abs_t, abs_q)
    assert np.isinf(d).all()
    assert sum(int(np.prod(s)) for s in rotated) <= len(surface.regions) * len(far)


def _far_from_body_region_by_region(sites, skeleton, abs_t, abs_q, hand):
    """``clearance._far_from_body`` as it was: one region's box at a time."""
    from signtrans.character.sites import REACH

    bound = clearance._hand_bound(sites, skeleton, hand)
    if bound is None:
        return False
    w = skeleton.index(f"{hand}Zapesti")
    centre = abs_t[w] + rotation.rotate(abs_q[w], bound[0])
    grow = REACH + bound[1]
    for r in sites.surface.regions:
        b = skeleton.index(r[1])
        local = rotation.rotate(rotation.conjugate(abs_q[b]), centre - abs_t[b])
        if np.all((local > r[2].min(axis=0) - grow) & (local < r[2].max(axis=0) + grow)):
            return False
    return True


def test_far_from_body_in_one_rotation_answers_as_region_by_region():
    pipe = _pipe()
    sk = pipe.model.skeleton
    abs_t, abs_q = _posed(sk, 60, 9, 1.6)
    seen = set()
    for t, q in zip(abs_t, abs_q, strict=True):
        for hand in "PL":
            answer = clearance._far_from_body(pipe.sites, sk, t, q, hand)
            assert answer == _far_from_body_region_by_region(pipe.sites, sk, t, q, hand)
            seen.add(answer)
    assert seen == {True, False}


def _sentences() -> list[str]:
    """The issue's three, "Britský, žena." and four PUD sentences up to the longest (by
    characters; a quarter, half and three quarters of the way up the corpus' lengths)."""
    from pathlib import Path

    from tempo_support import SENTENCES

    corpus = Path(__file__).parent / "data" / "corpus" / "cs_pud-ud-test.conllu"
    texts = sorted((line[9:].strip() for line in corpus.read_text(encoding="utf-8")
                    .splitlines() if line.startswith("# text = ")), key=len)
    pud = [texts[int(f * (len(texts) - 1))] for f in (0.25, 0.5, 0.75, 1.0)]
    return list(SENTENCES) + ["Britský, žena."] + pud


@pytest.mark.slow
@pytest.mark.parametrize("sentence", _sentences())
def test_a_timeline_is_the_same_to_the_bit_with_the_full_skinning_and_queries(
        monkeypatch, sentence):
    """With the old paths (each hand skinned with all the skeleton's transforms, pose by
    pose; every pose's points turned into every region's frame; the body's regions asked
    one by one) the timeline's keys, key times and frames are the same to the bit."""
    pipe = _pipe()
    items = pipe.plan(sentence)
    pipe._motion_memo.clear()
    fast = pipe.timeline(items)

    def full_skin(self, skeleton, abs_t, abs_q, normals):
        abs_t, abs_q = np.asarray(abs_t), np.asarray(abs_q)
        if abs_t.ndim == 3:
            out = [full_skin(self, skeleton, t, q, normals) for t, q in zip(abs_t, abs_q,
                                                                            strict=True)]
            return np.stack([o[0] for o in out]), (np.stack([o[1] for o in out])
                                                    if normals else None)
        return skin(self, kinematics.skinning_transforms(skeleton, abs_t, abs_q))

    monkeypatch.setattr(sites_mod.HandSkin, "_skin", full_skin)
    monkeypatch.setattr(sites_mod, "_poses_near",
                        lambda spheres, q_b, *a: np.ones(q_b.shape[:2], bool))
    monkeypatch.setattr(clearance, "_far_from_body", _far_from_body_region_by_region)
    pipe._motion_memo.clear()
    clearance._forwarded.clear()
    old = pipe.timeline(items)
    np.testing.assert_array_equal(fast.times, old.times)
    np.testing.assert_array_equal(fast.key_poses, old.key_poses)
    np.testing.assert_array_equal(fast.sample(25.0), old.sample(25.0))


def test_a_pose_skinned_again_is_taken_as_kept_read_only():
    pipe = _pipe()
    sk = pipe.model.skeleton
    sample = pipe.sites.hands["P"]
    abs_t, abs_q = _posed(sk, 3, 11, 1.0)
    first = sample.skinned(sk, abs_t[0], abs_q[0])
    again = sample.skinned(sk, abs_t[0].copy(), abs_q[0].copy())
    assert again is first and not first.flags.writeable
    # in a batch: the kept pose as kept, the others skinned, each as a fresh skinning
    many = sample.skinned(sk, abs_t, abs_q)
    np.testing.assert_array_equal(many[0], first)
    for i in range(3):
        np.testing.assert_array_equal(many[i], sample._skin_all(sk, abs_t[i], abs_q[i],
                                                                False)[0])
    # a bone that does not move the hand changes nothing; one that does is skinned anew
    other_t = abs_t[0].copy()
    other_t[sk.index("LZapesti")] += 1.0
    assert sample.skinned(sk, other_t, abs_q[0]) is first
    other_t[sk.index("PZapesti")] += 0.01
    moved = sample.skinned(sk, other_t, abs_q[0])
    assert moved is not first and not np.array_equal(moved, first)
    for i in range(sites_mod.SKIN_KEEP + 1):  # it keeps only the last poses
        sample.skinned(sk, *(a[0] for a in _posed(sk, 1, 200 + i, 1.0)))
    assert len(sample._kept_skins) <= sites_mod.SKIN_KEEP
    assert sample.skinned(sk, abs_t[0], abs_q[0]) is not first


class _CountedNames(tuple):
    """Bone names that count how often they are read item by item."""

    reads = 0

    def __getitem__(self, i):
        type(self).reads += 1
        return super().__getitem__(i)


def test_skeleton_index_is_a_lookup_not_a_scan_with_the_last_of_duplicates():
    import dataclasses

    sk = _pipe().model.skeleton
    names = _CountedNames(sk.names + ("PZapesti",))  # a duplicate: the last id wins
    dup = dataclasses.replace(sk, names=names)
    _CountedNames.reads = 0
    for _ in range(50):
        assert dup.index("PZapesti") == len(names) - 1
        assert dup.index(sk.names[0]) == 0
    # the scan read the names one by one on every call (tens of thousands per build)
    assert _CountedNames.reads == 0
    with pytest.raises(KeyError):
        dup.index("NoSuchBone")
    for i, name in enumerate(sk.names):
        if name != "PZapesti":
            assert sk.index(name) == i
