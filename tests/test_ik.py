"""Arm IK: reach to 1 mm, nearest reach for unreachable targets, a natural elbow, hand facing."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from motion_support import synthetic_skeleton

from signtrans import rotation
from signtrans.character.kinematics import absolute_transforms, joint_positions, local_rotations
from signtrans.errors import ModelError
from signtrans.motion.ik import ELBOW_MAX_FLEX, solve_arm

SK = synthetic_skeleton()
N = len(SK)
IDX = {name: i for i, name in enumerate(SK.names)}


def _apply(solution, pose=None):
    pose = rotation.identity(N) if pose is None else pose.copy()
    for bone, q in solution.rotations.items():
        pose[IDX[bone]] = q
    return pose


def _arm(pose, hand):
    j = joint_positions(SK, pose)
    return (j[IDX[f"{hand}Paze"]], j[IDX[f"{hand}Predlokti"]], j[IDX[f"{hand}Zapesti"]])


def _elbow_below_line(shoulder, elbow, wrist):
    axis = wrist - shoulder
    foot = shoulder + np.dot(elbow - shoulder, axis) / np.dot(axis, axis) * axis
    return elbow[2] - foot[2]


points = st.tuples(st.floats(-0.35, 0.35), st.floats(-0.55, -0.1), st.floats(0.95, 1.6))


@settings(max_examples=80, deadline=None)
@given(points, st.sampled_from("PL"), st.floats(-0.3, 0.3))
def test_reachable_targets_are_reached_to_a_millimetre(point, hand, lean):
    pose = rotation.identity(N)
    pose[IDX["Zada"]] = rotation.from_axis_angle(np.array([1.0, 0, 0]), np.float64(lean))
    target = np.array(point)
    sol = solve_arm(SK, pose, hand, target)
    shoulder, elbow, wrist = _arm(_apply(sol, pose), hand)
    if sol.reachable:
        assert np.linalg.norm(wrist - target) < 1e-3
        assert np.linalg.norm(wrist - target) < 1e-9  # in fact exact
    # the elbow is a hinge within its range
    axis, angle = rotation.to_axis_angle(sol.rotations[f"{hand}Predlokti"])
    assert angle <= ELBOW_MAX_FLEX + 1e-9
    assert np.allclose(wrist, sol.wrist, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(points, st.sampled_from("PL"))
def test_elbow_below_the_shoulder_wrist_line_in_front_of_the_chest(point, hand):
    target = np.array(point)
    sol = solve_arm(SK, rotation.identity(N), hand, target)
    shoulder, elbow, wrist = _arm(_apply(sol), hand)
    straight = np.linalg.norm(wrist - shoulder) > 0.999 * (0.30 + 0.26)
    if not straight:
        assert _elbow_below_line(shoulder, elbow, wrist) < 0.0
        # and turned outward (the swivel) from the vertical plane through that line
        axis = (wrist - shoulder) / np.linalg.norm(wrist - shoulder)
        side = np.cross(axis, [0, 0, -1.0])
        outward = np.array([-1.0 if hand == "P" else 1.0, 0, 0])
        if np.linalg.norm(side) > 0.1:
            side *= np.sign(side @ outward)
            assert np.dot(elbow - shoulder, side) > -1e-9


@pytest.mark.parametrize("hand", "PL")
def test_unreachable_targets_get_as_close_as_the_arm_allows(hand):
    sign = -1.0 if hand == "P" else 1.0
    shoulder = joint_positions(SK, rotation.identity(N))[IDX[f"{hand}Paze"]]
    reach = 0.30 + 0.26
    for direction in ([0, -1, 0], [sign, -1, 0.5], [0, -0.2, 1]):
        d = np.array(direction, float) / np.linalg.norm(direction)
        target = shoulder + 1.5 * reach * d
        sol = solve_arm(SK, rotation.identity(N), hand, target)
        assert not sol.reachable
        # the girdle moves the shoulder joint with the arm: measure from where it went
        posed, _, wrist = _arm(_apply(sol), hand)
        assert np.linalg.norm(wrist - posed) == pytest.approx(reach, abs=1e-9)
        # on the line to the target
        assert sol.error == pytest.approx(np.linalg.norm(target - posed) - reach, abs=1e-9)
    # too close to the shoulder: the elbow bends as far as it can
    target = shoulder + np.array([0.0, -0.01, -0.01])
    sol = solve_arm(SK, rotation.identity(N), hand, target)
    _, angle = rotation.to_axis_angle(sol.rotations[f"{hand}Predlokti"])
    assert angle == pytest.approx(ELBOW_MAX_FLEX)
    closest = np.sqrt(0.30**2 + 0.26**2 + 2 * 0.30 * 0.26 * np.cos(ELBOW_MAX_FLEX))
    posed = _arm(_apply(sol), hand)[0]
    assert sol.error == pytest.approx(closest - np.linalg.norm(target - posed), abs=1e-9)


def _hand_axes(pose, hand):
    _, q, _ = absolute_transforms(SK, SK.translation, local_rotations(SK, pose))
    h = q[IDX[f"{hand}Zapesti"]]
    return rotation.rotate(h, np.array([0, 1.0, 0])), rotation.rotate(h, np.array([0, 0, 1.0]))


@pytest.mark.parametrize("hand", "PL")
@pytest.mark.parametrize("palm,fingers", [((0, -1, 0), (0, 0, 1)), ((1, 0, 0), (0, -1, 0)),
                                          ((0, 0, -1), (0, -1, 0)), ((0, 1, 0), None),
                                          (None, (0, 0, 1)), ((0, 0.3, 1), (0, -1, 0.2))])
def test_palm_and_fingers_face_where_asked_within_the_wrist_limits(hand, palm, fingers):
    """The hand faces exactly where asked when the wrist can; otherwise as near as its limits
    allow, and says so (``limited``)."""
    from signtrans.motion.posture import WRIST_EXTEND, WRIST_FLEX, anatomical_angles

    target = np.array([0.0, -0.3, 1.25]) * [1 if hand == "P" else -1, 1, 1] + [
        -0.12 if hand == "P" else 0.12, 0, 0]
    sol = solve_arm(SK, rotation.identity(N), hand, target,
                    palm=None if palm is None else np.array(palm, float),
                    fingers=None if fingers is None else np.array(fingers, float))
    pose = _apply(sol)
    f, p = _hand_axes(pose, hand)
    flex, dev, _ = anatomical_angles(f"{hand}Zapesti", sol.rotations[f"{hand}Zapesti"])
    assert -WRIST_EXTEND - 1e-6 <= flex <= WRIST_FLEX + 1e-6 and -30 - 1e-6 <= dev <= 20 + 1e-6
    want = [np.array(v, float) / np.linalg.norm(v) for v in (fingers, palm) if v is not None]
    got = [v for v, w in ((f, fingers), (p, palm)) if w is not None]
    if sol.limited:
        assert min(float(g @ w) for g, w in zip(got, want, strict=True)) > np.cos(np.radians(60))
    else:
        for g, w in zip(got, want, strict=True):
            assert np.allclose(g, w, atol=1e-9)
    _, _, wrist = _arm(pose, hand)
    assert np.linalg.norm(wrist - target) < 1e-9  # the forearm twist leaves the wrist in place


@pytest.mark.parametrize("hand", "PL")
def test_hand_orientations_in_front_of_the_body(hand):
    """Orientations the wrist can give are met exactly; the others (a palm turned out with
    the fingers up needs more than the 80° of pronation) come as near as the limits allow."""
    sx = -1.0 if hand == "P" else 1.0
    cases = [((-sx, 0, 0), (0, -1, 0), True), ((0, 0, -1), (0, -1, 0), True),
             ((0, -1, 0), (0, 0, 1), False), ((0, 1, 0), (0, 0, 1), False)]
    for palm, fingers, exact in cases:
        target = np.array([sx * 0.15, -0.32, 1.2])
        sol = solve_arm(SK, rotation.identity(N), hand, target, palm=np.array(palm, float),
                        fingers=np.array(fingers, float))
        f, p = _hand_axes(_apply(sol), hand)
        assert sol.limited != exact
        miss = max(np.degrees(np.arccos(np.clip(f @ fingers, -1, 1))),
                   np.degrees(np.arccos(np.clip(p @ palm, -1, 1))))
        assert miss < (1e-4 if exact else 45.0), (palm, fingers, miss)


def test_swivel_turns_the_elbow_outward():
    target = np.array([-0.05, -0.3, 1.2])
    low = _arm(_apply(solve_arm(SK, rotation.identity(N), "P", target, swivel=0.0)), "P")[1]
    out = _arm(_apply(solve_arm(SK, rotation.identity(N), "P", target, swivel=0.6)), "P")[1]
    assert out[0] < low[0]  # the right elbow moves to the avatar's right (−x)


def test_bad_chain():
    with pytest.raises(ModelError):
        solve_arm(SK, rotation.identity(N), "X", np.zeros(3))


@pytest.mark.parametrize("palm,fingers", [((0, -1, 0), (0, 0, 1)), ((1, 0, 0), None), (None, None)])
def test_a_point_of_the_hand_is_placed(palm, fingers):
    from signtrans.motion.ik import palm_centre

    centre = palm_centre(SK, "P")
    assert centre is not None and 0.03 < np.linalg.norm(centre) < 0.07
    target = np.array([-0.05, -0.3, 1.3])
    sol = solve_arm(SK, rotation.identity(N), "P", target,
                    palm=None if palm is None else np.array(palm, float),
                    fingers=None if fingers is None else np.array(fingers, float),
                    hand_point=centre)
    pose = _apply(sol)
    _, q, _ = absolute_transforms(SK, SK.translation, local_rotations(SK, pose))
    t = joint_positions(SK, pose)
    placed = t[IDX["PZapesti"]] + rotation.rotate(q[IDX["PZapesti"]], centre)
    assert sol.reachable
    assert np.linalg.norm(placed - target) < 1e-9
    assert np.allclose(sol.point, placed, atol=1e-12)
    far = solve_arm(SK, rotation.identity(N), "P", np.array([-0.2, -2.0, 1.4]), hand_point=centre)
    assert not far.reachable and far.error > 1.0


def test_every_body_site_of_the_bundled_avatar_is_reached():
    from pathlib import Path

    cfg = Path(__file__).resolve().parents[1] / "models" / "anna" / "anna.cfg"
    if not cfg.exists():
        pytest.skip("the bundled avatar models/anna is not there")
    from signtrans.character.cal3d import load_model
    from signtrans.character.sites import SITE_NAMES, load_sites
    from signtrans.motion.ik import palm_centre, resolve_site

    model = load_model(cfg)
    sk = model.skeleton
    sites = load_sites(model)
    rest = rotation.identity(len(sk))
    abs_t, abs_q, _ = absolute_transforms(sk, sk.translation, local_rotations(sk, rest))
    reached = 0
    for hand in "PL":
        centre = palm_centre(sk, hand)
        for name in SITE_NAMES:
            target, _ = resolve_site(sites, name, hand, sk, abs_t, abs_q)
            # the hand in front of the site, palm toward the body, fingers up
            target = target + np.array([0.0, -0.03, 0.0])
            sol = solve_arm(sk, rest, hand, target, palm=np.array([0, 1.0, 0]),
                            fingers=np.array([0, 0, 1.0]), hand_point=centre)
            # the hand's own shoulder, and the ear right above it, need more than the elbow's
            # 145° for a palm held in front: those get as close as the arm allows
            if sol.reachable:
                reached += 1
                assert sol.error < 1e-3, (hand, name)
            else:
                assert name in ("shoulder", "ear"), (hand, name)
            pose = rest.copy()
            for bone, q in sol.rotations.items():
                pose[sk.index(bone)] = q
            j = joint_positions(sk, pose)
            s, e, w = (j[sk.index(f"{hand}{b}")] for b in ("Paze", "Predlokti", "Zapesti"))
            assert _elbow_below_line(s, e, w) < 0.0, (hand, name)
    assert reached >= 2 * len(SITE_NAMES) - 4


# The swivel is chosen at the first pass and held while the passes settle the hand point;
# where the wrist's limits clamp the hand, the settle moves the wrist's target and raised the
# elbow under the held swivel above the shoulder, the hand below the head (these hands, drawn
# at random before the face: 7.15, 0.94, 1.21, 0.43 and 5.21 cm above; INFORMACE's fist on
# the forehead 0.59). ik._within_shoulder holds such an elbow at the shoulder, and the hand
# still reaches its target.
@pytest.mark.parametrize("target,palm,fingers", [
    ((0.008, -0.098, 1.504), (-0.757, 0.419, 0.501), (-0.031, -0.993, 0.117)),
    ((-0.076, -0.16, 1.578), (-0.199, -0.951, -0.237), (-0.491, 0.819, -0.297)),
    ((-0.065, -0.211, 1.462), (-0.317, 0.713, 0.626), (-0.046, -0.909, -0.415)),
    ((0.053, -0.15, 1.519), (0.026, -0.997, 0.066), (0.885, -0.292, 0.362)),
    ((0.026, -0.055, 1.559), (-0.409, -0.749, 0.521), (-0.686, -0.536, 0.493)),
])
def test_the_settled_hand_keeps_the_elbow_at_the_shoulder(target, palm, fingers):
    from motion_support import bundled_pipeline

    from signtrans.motion import posture
    from signtrans.motion.ik import palm_centre, solve_arms

    sk = bundled_pipeline().model.skeleton
    rest = rotation.identity(len(sk))
    sols = solve_arms(sk, rest, "P", np.array([target]), palm=np.array(palm),
                      fingers=np.array(fingers), hand_point=palm_centre(sk, "P"))
    a = posture.arm_angles(sk, sols.apply(rest), "P")
    assert not a.hand_above_head[0]
    assert a.elbow_height[0] <= 0.0, a.elbow_height[0]
    assert np.linalg.norm(sols.point[0] - sols.target[0]) < 1e-6


# The bound turns the swivel under a settle that may then swing about it: in 3,000 random
# hands before the face two settled 1.1 and 9.5 mm off their targets; those rows are solved
# again without the bound, so every hand the solve without it reaches, it reaches too
def test_the_elbow_bound_never_costs_the_reach():
    from motion_support import bundled_pipeline

    from signtrans.motion import ik

    sk = bundled_pipeline().model.skeleton
    rest = rotation.identity(len(sk))
    rng = np.random.default_rng(3)
    n = 3000
    targets = np.c_[rng.uniform(-0.15, 0.1, n), rng.uniform(-0.25, -0.05, n),
                    rng.uniform(1.338, 1.588, n)]
    palm, fingers = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    palm /= np.linalg.norm(palm, axis=1, keepdims=True)
    fingers /= np.linalg.norm(fingers, axis=1, keepdims=True)
    centre = ik.palm_centre(sk, "P")
    sols = ik.solve_arms(sk, rest, "P", targets, palm=palm, fingers=fingers, hand_point=centre)
    miss = np.linalg.norm(sols.point - targets, axis=1)
    arm = ik._arm(sk, "P")
    unbound = ik._solve_rows(arm, sk, np.broadcast_to(rest, (n,) + rest.shape), targets, palm,
                             fingers, np.full(n, ik.DEFAULT_SWIVEL), centre, np.zeros(n, bool),
                             False, True, False)
    miss_unbound = np.linalg.norm(unbound[2] - targets, axis=1)
    assert np.all(miss <= np.maximum(miss_unbound, 1e-6) + 1e-9), miss.max()
