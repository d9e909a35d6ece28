"""The clearance checks' broad phase (issue 16): a sphere about each hand, bounded through
the skeleton so that no pose breaks it, lets a check whose answer is certain (hands far
apart, a hand beyond the body surface's reach) skip skinning the hand and the tree
queries. The answers, and so the timeline, stay the same to the bit."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from signtrans import rotation
from signtrans.character.kinematics import absolute_transforms, local_rotations
from signtrans.motion import clearance
from signtrans.pipeline import Pipeline


@cache
def _pipe() -> Pipeline:
    return Pipeline()


def _random_poses(skeleton, count: int, seed: int, spread: float) -> np.ndarray:
    """``(count, n, 4)`` keyframe-relative rotations: every bone turned at random, by up
    to ``spread`` radians about a random axis (fingers curled, wrists bent any way)."""
    rng = np.random.default_rng(seed)
    n = len(skeleton.names)
    axes = rng.normal(size=(count, n, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    return rotation.from_axis_angle(axes, rng.uniform(0.0, spread, size=(count, n)))


def _posed(skeleton, pose):
    abs_t, abs_q, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, pose))
    return abs_t, abs_q


def test_the_hand_sphere_holds_the_hand_in_any_pose():
    pipe = _pipe()
    sites, sk = pipe.sites, pipe.model.skeleton
    worst = 0.0
    for pose in _random_poses(sk, 40, 1, np.pi):
        abs_t, abs_q = _posed(sk, pose)
        for hand in ("P", "L"):
            centre, radius = clearance._hand_bound(sites, sk, hand)
            w = sk.index(f"{hand}Zapesti")
            c = abs_t[w] + rotation.rotate(abs_q[w], centre)
            pts, _, _ = clearance.hand_points(sites, sk, abs_t, abs_q, hand)
            worst = max(worst, float(np.linalg.norm(pts - c, axis=1).max()) / radius)
    assert worst <= 1.0
    # and it is not a sphere that holds everything: the hand fills most of it
    assert worst > 0.8


def test_certain_answers_are_the_exact_ones():
    """Where the broad phase answers, the exact test agrees: hands certainly apart are at
    least HANDS_GAP apart (and not in each other), a hand certainly far from the body has
    no surface point within reach. Both cases, and the uncertain one, occur."""
    pipe = _pipe()
    sites, sk = pipe.sites, pipe.model.skeleton
    seen = {"apart": 0, "near": 0, "far": 0, "close": 0}
    for pose in _random_poses(sk, 60, 2, 1.6):
        abs_t, abs_q = _posed(sk, pose)
        if clearance._hands_apart(sites, sk, abs_t, abs_q):
            seen["apart"] += 1
            assert clearance.hands_gap(sites, sk, abs_t, abs_q)[0] >= clearance.HANDS_GAP
        else:
            seen["near"] += 1
        for hand in ("P", "L"):
            if clearance._far_from_body(sites, sk, abs_t, abs_q, hand):
                seen["far"] += 1
                pts, _, _ = clearance.hand_points(sites, sk, abs_t, abs_q, hand)
                d, _, _, _ = sites.surface.nearest(pts, sk, abs_t, abs_q)
                assert np.isinf(d).all()
            else:
                seen["close"] += 1
    assert all(seen.values()), seen


@pytest.mark.slow
def test_a_timeline_is_the_same_to_the_bit_without_the_broad_phase(monkeypatch):
    pipe = _pipe()
    items = pipe.plan("Zítra bude pršet a v Praze bude zima.")
    hits = []
    for name in ("_hands_apart", "_far_from_body"):
        real = getattr(clearance, name)
        monkeypatch.setattr(clearance, name,
                            lambda *a, _real=real, **k: hits.append(_real(*a, **k)) or hits[-1])
    pipe._motion_memo.clear()
    fast = pipe.timeline(items)
    assert any(hits) and not all(hits)  # the broad phase answered some checks, not all
    for name in ("_hands_apart", "_far_from_body"):
        monkeypatch.setattr(clearance, name, lambda *a, **k: False)
    pipe._motion_memo.clear()
    exact = pipe.timeline(items)
    np.testing.assert_array_equal(fast.times, exact.times)
    np.testing.assert_array_equal(fast.key_poses, exact.key_poses)
    np.testing.assert_array_equal(fast.sample(25.0), exact.sample(25.0))


def test_forward_kinematics_of_a_pose_asked_again_is_kept_read_only():
    """The checks pose the same pose again (a halfway pose checked, then routed): its
    forward kinematics is kept, as read-only arrays so that no caller changes the next
    caller's, and equals a fresh computation to the bit."""
    pipe = _pipe()
    sk = pipe.model.skeleton
    pose, other = _random_poses(sk, 2, 3, 1.0)
    t1, q1 = clearance._forward(sk, pose)
    t2, q2 = clearance._forward(sk, pose.copy())
    assert t2 is t1 and q2 is q1
    assert not t1.flags.writeable and not q1.flags.writeable
    fresh_t, fresh_q = _posed(sk, pose)
    np.testing.assert_array_equal(t1, fresh_t)
    np.testing.assert_array_equal(q1, fresh_q)
    t3, _ = clearance._forward(sk, other)
    assert t3 is not t1 and not np.array_equal(t3, t1)
    for i in range(clearance._FORWARD_KEEP + 1):  # it keeps only the last poses
        clearance._forward(sk, _random_poses(sk, 1, 100 + i, 1.0)[0])
    assert len(clearance._forwarded) <= clearance._FORWARD_KEEP
    assert clearance._forward(sk, pose)[0] is not t1
    # several poses in one batched pass: each the same to the bit as posed alone, a kept
    # one taken as kept
    many = list(_random_poses(sk, 5, 7, 2.0))
    kept = clearance._forward(sk, many[2])
    got = clearance._forward_all(sk, many)
    assert got[2][0] is kept[0]
    for p, (t, q) in zip(many, got, strict=True):
        fresh_t, fresh_q = _posed(sk, p)
        np.testing.assert_array_equal(t, fresh_t)
        np.testing.assert_array_equal(q, fresh_q)
        assert not t.flags.writeable


def _tilt_cases():
    from pathlib import Path

    data = np.load(Path(__file__).parent / "data" / "tilt" / "cases.npz")
    count = len({k.split("_")[0] for k in data.files})
    return [{k.split("_", 1)[1]: data[k] for k in data.files if k.split("_")[0] == str(i)}
            for i in range(count)]


def _given(v):
    return None if np.isnan(v).all() else v


@pytest.mark.parametrize("which", [0, pytest.param("all", marks=pytest.mark.slow)])
def test_tilts_are_solved_in_one_ik_call_with_the_same_choice(monkeypatch, which):
    """tilt_to_touch solves all its candidate tilts in one vectorised IK call (the calls
    recorded in tests/data/tilt needed two or three of the old two-angle batches) and
    chooses the directions it chose before (to 1e-12: recorded on another CPU)."""
    from signtrans.motion import contact, ik

    pipe = _pipe()
    sk, sites = pipe.model.skeleton, pipe.sites
    cases = _tilt_cases()
    calls = []
    real = ik.solve_arms
    monkeypatch.setattr(ik, "solve_arms", lambda *a, **k: calls.append(1) or real(*a, **k))
    for case in cases if which == "all" else [cases[which]]:
        hand, part = str(case["hand"]), str(case["contact"])
        palm, fingers = _given(case["palm"]), _given(case["fingers"])
        # the untilted solve as the calls were recorded, before the IK's bounds on the
        # upper arm's twist and the settled elbow (ik._within_twist, _within_shoulder):
        # bound, case 2's arm starts elsewhere and its tilt differs by 0.014 (the candidates
        # themselves are judged unbound, as recorded)
        solution = ik.solve_arms(sk, case["pose"][None], hand, case["target"][None], palm=palm,
                                 fingers=fingers, hand_point=case["hand_point"],
                                 twist_bound=False, elbow_bound=False
                                 ).solution(0, sk, with_point=True)
        calls.clear()
        got = contact.tilt_to_touch(sk, case["pose"], hand, case["target"],
                                    case["hand_point"], case["normal"], palm, fingers,
                                    solution, sites, part)
        assert len(calls) == 1
        # the same directions; recorded on another CPU, whose linear algebra rounds the last
        # bit differently (an AMD EPYC here: 1.8e-16 apart), so to 1e-12, not to the bit
        np.testing.assert_allclose(got[0], case["out_palm"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got[1], case["out_fingers"], rtol=0, atol=1e-12)
