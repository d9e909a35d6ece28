"""``signtrans lexicon import-pose``: retargeting recorded pose landmarks onto the avatar.

The clips in ``tests/data/czj-two-handed-alphabet/`` are the Czech two-handed alphabet as
MediaPipe Holistic landmarks (MIT, © ZurichNLP; from the spoken-to-signed 0.4.0 wheel, see
the LICENSE and index.csv beside them).
"""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pose_format")

from signtrans.importers.pose import (  # noqa: E402
    Retargeter,
    import_pose,
    landmark_angles,
    read_pose,
)
from signtrans.lexicon.lexicon import Lexicon  # noqa: E402

DATA = Path(__file__).parent / "data" / "czj-two-handed-alphabet"
ROWS = list(csv.DictReader((DATA / "index.csv").open(encoding="utf-8")))
CLIP = {r["words"]: DATA / r["path"] for r in ROWS}


@pytest.fixture(scope="module")
def retargeter():
    return Retargeter()


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "signtrans", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_read_pose_converts_to_avatar_axes():
    rec = read_pose(CLIP["A"])
    assert rec.fps == 25 and rec.hands["P"].shape[1:] == (21, 3)
    # the signer's left shoulder is on the avatar's left (+x), the head above the shoulders
    b = rec.body
    assert np.nanmean(b[:, 11, 0]) > np.nanmean(b[:, 12, 0])
    assert np.nanmean(b[:, 0, 2]) > np.nanmean(b[:, 11, 2])


def test_one_letter_imports_as_a_checked_lexicon_entry(tmp_path, retargeter):
    out = tmp_path / "lex"
    report = import_pose([CLIP["B"]], ["PISMENO-B"], out, license="MIT",
                         retargeter=retargeter)
    assert not report.problems
    lex = Lexicon.load(out)
    assert "PISMENO-B" in lex.entries
    text = (out / "signs" / "PISMENO-B.xml").read_text(encoding="utf-8")
    # the original is kept: the clip's name and the frame range
    assert CLIP["B"].name in text and "frames" in text and 'license="MIT"' in text


@pytest.mark.slow
def test_finger_flexion_of_all_letters_matches_the_recording(retargeter):
    """Bar: over all 34 letters and fingers, the avatar's flexion at the hold is within 15°
    (mean absolute difference) of the recording's, by the same landmark-angle formula."""
    report = import_pose([CLIP[r["words"]] for r in ROWS], [r["words"].upper() for r in ROWS],
                         None, retargeter=retargeter)
    assert not report.problems and len(report.results) == 34
    diffs = []
    for res in report.results.values():
        for h in res.hands:
            # per finger: the mean of its three joints' angles
            rec = res.recorded_angles[h].mean(axis=1)
            av = res.avatar_angles[h].mean(axis=1)
            diffs += list(np.abs(rec - av))
    assert np.mean(diffs) <= 15.0


def _posed_hand(retargeter, hand, values):
    """The avatar's pose with finger ``values`` ``{finger: (A, B, C)}`` degrees of flexion
    (the thumb's A: ``(flexion, abduction)``), and its hand landmarks."""
    from signtrans.character.anatomy import anatomical_rotation

    pose = retargeter.rest.copy()
    for finger, (a, b, c) in values.items():
        for bone, v in (("B", b), ("C", c)):
            name = f"{hand}{finger}{bone}"
            pose[retargeter.skeleton.index(name)] = anatomical_rotation(name, flex=v)
        name = f"{hand}{finger}A"
        flex, spread = a if finger == "Palec" else (a, 0.0)
        pose[retargeter.skeleton.index(name)] = anatomical_rotation(name, flex=flex,
                                                                    spread=spread)
    return pose, retargeter.landmarks(pose, hand)


FIST = {"Palec": ((30.0, 10.0), 10.0, 10.0), "UKazovacek": (88.0, 105.0, 65.0),
        "Prostrednicek": (88.0, 105.0, 65.0), "Prstenicek": (85.0, 100.0, 60.0),
        "Malicek": (85.0, 100.0, 60.0)}


@pytest.mark.parametrize("hand", ["P", "L"])
def test_a_fist_seen_from_the_front_is_a_fist_though_the_depth_is_flat(retargeter, hand):
    """The tracker's image positions are good, its depth of fingers curled toward the
    camera is a fraction of the true one. Read as angles of the landmarks, a fist seen from
    the front came back with its knuckles bent 30-40° (want 88°); fitted with the avatar's
    own finger lengths, the foreshortening gives the bend back."""
    pose, true = _posed_hand(retargeter, hand, FIST)
    seen = true.copy()
    seen[:, 1] = true[0, 1] + 0.3 * (true[:, 1] - true[0, 1])  # a third of the depth
    seen = 500.0 * seen  # in the recording's own units (pixels)
    shape = retargeter.hand_rotations(seen, hand)
    back = retargeter.rest.copy()
    for name, q in shape.items():
        back[retargeter.skeleton.index(name)] = q
    want = landmark_angles(true)
    got = landmark_angles(retargeter.landmarks(back, hand))
    assert np.abs(got - want).max() <= 10.0


@pytest.mark.parametrize("hand", ["P", "L"])
def test_a_thumb_folded_across_the_palm_keeps_its_opposition(retargeter, hand):
    """The thumb's metacarpal twists as it opposes (the handshapes of H, R, U, V, W: 37°):
    the twist turns the plane its MCP and IP joints bend in. A fit without it matched the
    joints' positions with the wrong bends: the IP joint came back 29° off."""
    from signtrans.character.anatomy import anatomical_rotation

    # handshape H (lexicon/handshapes/H.xml): thumb folded across the ring and little
    # fingers, which are curled
    pose, _ = _posed_hand(retargeter, hand, {
        "UKazovacek": (0.0, 0.0, 0.0), "Prostrednicek": (0.0, 0.0, 0.0),
        "Prstenicek": (88.0, 105.0, 65.0), "Malicek": (88.0, 105.0, 65.0),
        "Palec": ((27.0, 22.7), 54.5, 53.7)})
    name = f"{hand}PalecA"
    pose[retargeter.skeleton.index(name)] = anatomical_rotation(name, flex=27.0, spread=22.7,
                                                                twist=36.9)
    true = retargeter.landmarks(pose, hand)
    shape = retargeter.hand_rotations(500.0 * true, hand)
    back = retargeter.rest.copy()
    for bone, q in shape.items():
        back[retargeter.skeleton.index(bone)] = q
    error = np.abs(landmark_angles(retargeter.landmarks(back, hand)) - landmark_angles(true))
    assert error[0].max() <= 10.0, error[0]  # the thumb's three joints
    assert error.max() <= 10.0


def test_finger_rotations_are_anatomical_angles(retargeter):
    """The fast single-angle quaternions are the anatomical convention's (both sides): a
    pose of known flexions (the thumb's CMC also abducted) comes back as those angles."""
    from signtrans.character.anatomy import to_angles

    values = {"Palec": ((20.0, 40.0), 30.0, 20.0), "UKazovacek": (10.0, 20.0, 10.0),
              "Prostrednicek": (40.0, 60.0, 30.0), "Prstenicek": (60.0, 80.0, 50.0),
              "Malicek": (0.0, 10.0, 0.0)}
    for hand in ("P", "L"):
        _, pts = _posed_hand(retargeter, hand, values)
        shape = retargeter.hand_rotations(pts, hand)
        flex, spread, twist = to_angles(f"{hand}ProstrednicekB", shape[f"{hand}ProstrednicekB"])
        assert flex == pytest.approx(60.0, abs=3.0)
        assert spread == pytest.approx(0, abs=1e-6) and twist == pytest.approx(0, abs=1e-6)
        flex, spread, twist = to_angles(f"{hand}PalecA", shape[f"{hand}PalecA"])
        assert (flex, spread) == pytest.approx((20.0, 40.0), abs=3.0)
        assert twist == pytest.approx(0, abs=1e-6)


@pytest.mark.parametrize("content,why", [
    (b"", "not a readable .pose file"),
    (b"<keyframes/>", "not a readable .pose file"),
    (None, "not a readable .pose file"),  # a real clip cut in half
])
def test_bad_clip_is_one_line_exit_1_and_nothing_written(tmp_path, content, why):
    bad = tmp_path / "bad.pose"
    bad.write_bytes(content if content is not None else CLIP["A"].read_bytes()[:5000])
    out = tmp_path / "lex"
    r = _cli("lexicon", "import-pose", str(bad), "--gloss", "X", "-o", str(out), "-q",
             cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and r.stderr.startswith(f"Error: {bad}: {why}")
    assert "Traceback" not in r.stderr and not out.exists()


def test_clip_without_hands_is_refused(tmp_path, retargeter):
    from pose_format import Pose

    pose = Pose.read(CLIP["C"].read_bytes())
    start = sum(len(c.points) for c in pose.header.components[:2])
    pose.body.confidence[:, :, start:start + 42] = 0
    bad = tmp_path / "nohands.pose"
    with bad.open("wb") as f:
        pose.write(f)
    report = import_pose([bad], ["X"], tmp_path / "lex", retargeter=retargeter)
    assert [p.message for p in report.problems] == ["no hand detected in any frame"]
    assert not (tmp_path / "lex").exists()


def test_a_hold_the_tracker_did_not_see_is_refused(tmp_path, retargeter):
    """Gaps are filled by straight lines, which are slow, so the hold was found in a gap:
    a palm-down letter seen only on its way up and down became a sign made of the
    tracker's silence. Now it is one problem naming the frames."""
    from pose_format import Pose

    pose = Pose.read(CLIP["C"].read_bytes())
    start = sum(len(c.points) for c in pose.header.components[:2])
    n = pose.body.data.shape[0]
    # only the first and last few frames show the hands
    pose.body.confidence[4:n - 4, :, start:start + 42] = 0
    bad = tmp_path / "gap.pose"
    with bad.open("wb") as f:
        pose.write(f)
    report = import_pose([bad], ["X"], tmp_path / "lex", retargeter=retargeter)
    assert len(report.problems) == 1
    assert report.problems[0].message.startswith("the hand is not tracked while held (frames ")
    assert not (tmp_path / "lex").exists()


def test_one_gloss_per_clip_is_a_usage_error(tmp_path):
    r = _cli("lexicon", "import-pose", str(CLIP["A"]), str(CLIP["B"]), "--gloss", "X",
             "-o", str(tmp_path / "lex"), cwd=tmp_path)
    assert r.returncode == 2 and "one --gloss per clip" in r.stderr


def _direct_fit(joints, dofs, turn, target):
    """The finger fit as first written: every grid pose posed, turned and scored, then the
    finer steps round the best (``FIT_STEPS``), one frame at a time."""
    from signtrans.importers.pose import DEPTH_WEIGHT, FIT_STEPS, _chain_points

    weight = np.array([1.0, DEPTH_WEIGHT, 1.0])
    centre = None
    for step in FIT_STEPS:
        if centre is None:
            values = [np.arange(lo, hi + 1e-9, step) for _, _, lo, hi in dofs]
        else:
            values = [np.unique(np.clip([c - step, c, c + step], lo, hi))
                      for c, (_, _, lo, hi) in zip(centre, dofs, strict=True)]
        model = _chain_points(joints, dofs, values) @ turn.T
        cost = (((model - target) ** 2) * weight).sum(axis=(-2, -1))
        best = np.unravel_index(int(np.argmin(cost)), cost.shape)[::-1]
        centre = np.array([v[i] for v, i in zip(values, best, strict=True)])
    return centre


@pytest.mark.parametrize("finger", ["Palec", "UKazovacek", "Malicek"])
def test_the_batched_finger_fit_finds_what_the_direct_search_finds(retargeter, finger):
    """The fit scores its coarse grid by features computed once per finger and all frames'
    finer steps together (two thirds of the import's time before); per frame, it must find
    the pose that posing and scoring every candidate finds."""
    from signtrans.importers.pose import _chain_points, _fit_chain

    rng = np.random.default_rng(7)
    joints, dofs, grid = retargeter._finger_models("P")[finger]
    frames = []
    for _ in range(8):
        # a random palm turn and a posed finger (random values in range) seen with noise
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        turn = q * np.sign(np.linalg.det(q))
        values = [np.array([rng.uniform(lo, hi)]) for _, _, lo, hi in dofs]
        pts = _chain_points(joints, dofs, values).reshape(3, 3) @ turn.T
        frames.append((turn, pts + rng.normal(scale=0.003, size=(3, 3))))
    turns = np.array([t for t, _ in frames])
    targets = np.array([p for _, p in frames])
    got = _fit_chain(joints, dofs, turns, targets, grid)
    want = np.array([_direct_fit(joints, dofs, t, p) for t, p in frames])
    np.testing.assert_allclose(got, want)


def test_the_frames_of_a_clip_are_posed_together_as_one_by_one(retargeter):
    """``hand_shapes`` (all keys' fingers in one fit) and ``solve_many`` (all keys' arms in
    one batched IK) give each frame what :meth:`hand_rotations` and per-arm ``solve_arm``
    give it alone."""
    from signtrans.motion.ik import solve_arm

    rec = read_pose(CLIP["B"])
    frames = [f for f in range(rec.frames) if np.isfinite(rec.hands["P"][f]).all()][::4][:4]
    pts = rec.hands["P"][frames] * 0.001
    shapes = retargeter.hand_shapes(pts, "P")
    targets, orients = [], []
    for k in range(len(frames)):
        alone = retargeter.hand_rotations(pts[k], "P")
        assert alone.keys() == shapes[k].keys()
        for name, q in alone.items():
            np.testing.assert_allclose(shapes[k][name], q, atol=1e-12)
        targets.append({"P": retargeter.shoulders["P"] + [0.05 * k, -0.3, -0.1],
                        "L": retargeter.shoulders["L"] + [0.0, -0.25, -0.2 + 0.03 * k]})
        orients.append({h: retargeter.hand_orientation(pts[k], "P") for h in "PL"})
    both = [{"P": s, "L": {}} for s in shapes]
    poses = retargeter.solve_many(targets, both, orients)
    sk = retargeter.skeleton
    for pose, tgt, shp, ori in zip(poses, targets, both, orients, strict=True):
        one = retargeter.rest.copy()
        for name, q in shp["P"].items():
            one[sk.index(name)] = q
        for hand in ("P", "L"):
            palm, fingers, reach = ori[hand]
            sol = solve_arm(sk, one, hand, tgt[hand] - reach, palm=palm, fingers=fingers)
            for name, q in sol.rotations.items():
                one[sk.index(name)] = q
        np.testing.assert_allclose(pose, one, atol=1e-9)


def test_contact_rounds_of_many_frames_are_each_frame_alone(retargeter):
    """The contact rounds run side by side for a clip's keys (one batched IK a round); a
    frame that has touched stops moving while the others go on."""
    from signtrans.importers import pose as module

    rec = read_pose(CLIP["G"])
    _, res = module.retarget_clip(rec, retargeter, "G", {})
    # two of the clip's touching frames, their hands seen as the importer sees them
    av = retargeter.landmarks_both(res.pose)
    shapes = {h: retargeter.hand_rotations(av[h], h) for h in "PL"}
    orient = {h: retargeter.hand_orientation(av[h], h) for h in "PL"}
    centre = {h: 0.5 * (av[h][0] + av[h][9]) for h in "PL"}
    starts = [{"P": centre["P"] + [0.02, 0, 0], "L": centre["L"] - [0.02, 0, 0]},
              {"P": centre["P"] + [0.0, 0, 0.01], "L": centre["L"]}]
    recorded = [(av["P"], av["L"])] * 2
    together = module._make_contacts(retargeter, starts, [shapes] * 2, [orient] * 2,
                                     recorded)
    for i in range(2):
        (alone,) = module._make_contacts(retargeter, [starts[i]], [shapes], [orient],
                                         [recorded[i]])
        np.testing.assert_allclose(together[i][0], alone[0], atol=1e-12)
        gap, into = module.hand_gap(*retargeter.landmarks_both(alone[0]).values())
        assert gap <= 0.015 and into <= 0.005


@pytest.mark.slow
def test_contact_letters_touch_on_the_avatar(retargeter):
    """Bar: where the recording's hands touch at the hold (fingertip within 2 cm of the
    other hand after scaling), the avatar's are within 1.5 cm there, and no finger passes
    more than 0.5 cm into the other hand."""
    two = [r for r in ROWS if r["words"] not in ("C", "Č", "I", "J", "L", "O", "V")]
    report = import_pose([CLIP[r["words"]] for r in two], [r["words"].upper() for r in two],
                         None, retargeter=retargeter)
    touching = {g: r for g, r in report.results.items() if r.contact}
    assert len(touching) >= 23  # measured: all but Ch, U, Z, Ž (docs/pose-import.md)
    for gloss, res in touching.items():
        gap, into = res.gap
        assert gap <= 0.015, gloss
        assert into <= 0.005, gloss


@pytest.mark.parametrize("letter", ["G", "R"])
def test_touching_hands_are_brought_together(retargeter, monkeypatch, letter):
    """Without the contact rounds the avatar's hands are apart (G: 4.5 cm) or one passes into
    the other (R: 1.2 cm), since its hands are not the signer's; with them they touch."""
    from signtrans.importers import pose as module

    rec = read_pose(CLIP[letter])
    _, res = module.retarget_clip(rec, retargeter, letter, {})
    assert res.contact and res.gap[0] <= 0.015 and res.gap[1] <= 0.005
    monkeypatch.setattr(module, "CONTACT_ROUNDS", 0)
    _, raw = module.retarget_clip(rec, retargeter, letter, {})
    assert raw.gap[0] > 0.015 or raw.gap[1] > 0.005


def _has_mediapipe() -> bool:
    try:
        import mediapipe

        return hasattr(mediapipe, "solutions")
    except ImportError:
        return False


@pytest.mark.skipif(_has_mediapipe(), reason="the capture extra is installed")
def test_video_without_the_capture_extra_says_what_to_install(tmp_path):
    video = tmp_path / "me.mp4"
    video.write_bytes(b"\x00" * 64)
    out = tmp_path / "lex"
    r = _cli("lexicon", "import-pose", str(video), "--gloss", "AHOJ", "-o", str(out),
             cwd=tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith("Error: reading a video needs MediaPipe Holistic: pip install "
                               "'signtrans[capture]'")
    assert not out.exists()


class _FakeLandmark:
    def __init__(self, x, y, z):
        self.x, self.y, self.z = x, y, z


class _FakeLandmarks:
    def __init__(self, points):
        self.landmark = [_FakeLandmark(*p) for p in points]


def test_video_frames_go_through_the_tracker_and_hands_follow_their_wrists(tmp_path):
    """read_video decodes every frame, scales the tracker's normalised landmarks to pixels,
    and gives each hand to the nearer body wrist (the tracker can swap them)."""
    import av

    from signtrans.importers.pose import read_video

    video = tmp_path / "clip.mp4"
    with av.open(str(video), "w") as f:
        s = f.add_stream("mpeg4", rate=10)
        s.width, s.height = 64, 48
        for _ in range(3):
            f.mux(s.encode(av.VideoFrame.from_ndarray(np.zeros((48, 64, 3), np.uint8),
                                                      format="rgb24")))
        f.mux(s.encode())
    body = np.full((33, 3), 0.5)
    body[15] = (0.8, 0.5, 0)  # the left wrist, on the image's right
    body[16] = (0.2, 0.5, 0)
    near_left = np.tile([0.8, 0.5, 0.0], (21, 1))
    near_right = np.tile([0.2, 0.5, 0.0], (21, 1))
    calls = []

    class Tracker:
        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

        def process(self, image):
            calls.append(image.shape)
            r = type("R", (), {})()
            r.pose_landmarks = _FakeLandmarks(body)
            # swapped by the tracker: "left" is the hand at the right wrist
            r.left_hand_landmarks = _FakeLandmarks(near_right)
            r.right_hand_landmarks = _FakeLandmarks(near_left)
            return r

    rec = read_video(video, holistic_factory=Tracker)
    assert calls == [(48, 64, 3)] * 3 and rec.frames == 3 and rec.fps == 10
    # avatar axes: x is the image's x in pixels; the avatar's left hand is at x = 0.8 * 64
    assert rec.hands["L"][0, 0, 0] == pytest.approx(0.8 * 64)
    assert rec.hands["P"][0, 0, 0] == pytest.approx(0.2 * 64)


@pytest.mark.parametrize("label", ["right", "left"])
def test_one_hand_goes_to_the_wrist_it_is_at_in_the_picture_whatever_the_depth(tmp_path,
                                                                                label):
    """A raised hand is well in front of the body (the body's z is the depth from the hips)
    while a hand's own z is 0 at its wrist: compared in 3-D, a rendered letter's right hand
    went to the resting left wrist in most frames of its approach."""
    import av

    from signtrans.importers.pose import read_video

    video = tmp_path / "clip.mp4"
    with av.open(str(video), "w") as f:
        s = f.add_stream("mpeg4", rate=10)
        s.width, s.height = 64, 48
        for _ in range(2):
            f.mux(s.encode(av.VideoFrame.from_ndarray(np.zeros((48, 64, 3), np.uint8),
                                                      format="rgb24")))
        f.mux(s.encode())
    body = np.full((33, 3), 0.5)
    body[15] = (0.6, 0.6, 0.0)  # the left wrist, resting lower on the image's right
    body[16] = (0.3, 0.3, -0.8)  # the right wrist, raised and in front of the body
    hand = np.tile([0.3, 0.3, 0.0], (21, 1))  # at the right wrist in the picture

    class Tracker:
        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

        def process(self, image):
            r = type("R", (), {})()
            r.pose_landmarks = _FakeLandmarks(body)
            # whichever hand the tracker calls it
            r.left_hand_landmarks = _FakeLandmarks(hand) if label == "left" else None
            r.right_hand_landmarks = _FakeLandmarks(hand) if label == "right" else None
            return r

    rec = read_video(video, holistic_factory=Tracker)
    assert np.isfinite(rec.hands["P"][:, 0]).all()
    assert not np.isfinite(rec.hands["L"]).any()


@pytest.mark.slow
@pytest.mark.skipif(not _has_mediapipe(), reason="needs the capture extra (mediapipe<=0.10.14); "
                    "CI runs it in a venv of its own (scripts/ci-capture.sh)")
@pytest.mark.parametrize("letter,mean,largest", [("B", 8.0, 20.0), ("A", 20.0, None),
                                                  ("H", 11.0, None)])
def test_round_trip_through_a_video_signtrans_renders(tmp_path, retargeter, letter, mean,
                                                      largest):
    """A letter rendered by ``signtrans preview``, read back by MediaPipe Holistic and
    imported: a checked entry whose right hand is the original's. The open hand B comes
    back closely; the fist A came back at 32.6° on average (knuckles bent 30-40° instead
    of 88°) before the fingers were fitted to the foreshortening, 14.7° since
    (docs/pose-import.md: the tracker's landmarks of the avatar's curled fingers are
    themselves 2 cm off, so the bar of 20° at every joint is met for B only)."""
    from signtrans import paths
    from signtrans.authoring import clip_pose
    from signtrans.character.sites import load_sites
    from signtrans.render.camera import Camera

    # the front preset's fixed distance: the webcam picture these bounds were measured on
    # (the default camera is fitted to each clip since issue 15, nearer for a held letter;
    # through MediaPipe that moved H from 9.4° to 12.2°)
    cam = Camera.preset("front", retargeter.model, aspect=640 / 480)
    distance = float(np.linalg.norm(cam.target - cam.eye))
    video = tmp_path / f"{letter}.mp4"
    r = _cli("preview", str(paths.default_lexicon_dir() / "letters" / f"{letter}.xml"), "-o",
             str(video), "--size", "640x480", "--distance", f"{distance:.6f}", "-q",
             cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "lex"
    report = import_pose([video], ["XX"], out, retargeter=retargeter)
    assert not report.problems and Lexicon.load(out).check() == []
    res = report.results["XX"]
    assert res.hands == ("P",)
    original = Lexicon.load(paths.default_lexicon_dir()).clip(letter)
    pose = clip_pose(original, retargeter.skeleton, load_sites(retargeter.model),
                     key=len(original.keyframes) - 1)
    want = landmark_angles(retargeter.landmarks(pose, "P"))
    got = landmark_angles(retargeter.landmarks(res.pose, "P"))
    assert np.abs(want - got).mean() <= mean
    # B meets the bar, every joint within 20° (10° measured); H, whose thumb is folded
    # across the palm, came back at 12.0° on average before the fit modelled the thumb's
    # twist, 9.4° since
    if largest is not None:
        assert np.abs(want - got).max() <= largest


def test_clip_without_frames_is_one_line_and_nothing_written(tmp_path):
    from pose_format import Pose

    pose = Pose.read(CLIP["A"].read_bytes())
    pose.body.data = pose.body.data[:0]
    pose.body.confidence = pose.body.confidence[:0]
    empty = tmp_path / "empty.pose"
    with empty.open("wb") as f:
        pose.write(f)
    out = tmp_path / "lex"
    r = _cli("lexicon", "import-pose", str(empty), "--gloss", "X", "-o", str(out), "-q",
             cwd=tmp_path)
    assert r.returncode == 1 and r.stderr == f"Error: {empty}: the clip has no frame\n"
    assert not out.exists()


def test_a_fifo_clip_is_refused_not_waited_on(tmp_path):
    """Clips go through the project's bounded reader: a named pipe blocked the import (stat
    says 0 bytes, then the read waits for a writer)."""
    import os
    import subprocess
    import sys

    fifo = tmp_path / "a.pose"
    os.mkfifo(fifo)
    r = subprocess.run([sys.executable, "-m", "signtrans", "lexicon", "import-pose", str(fifo),
                        "--gloss", "X", "-o", str(tmp_path / "lex")], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert f"{fifo}: is a FIFO" in r.stderr
    assert not (tmp_path / "lex").exists()


def test_the_hand_at_rest_is_not_the_hold(retargeter):
    """A clip that starts and ends with the hand still by the hip, where the tracker sees it
    (a letter that signtrans renders): the rest is the stillest part, and was imported as
    the sign (the round trip's letters came back as the resting hand, 31.5° off on
    average). The hold is the raised hand's."""
    from dataclasses import replace

    from signtrans.importers import pose as module

    rec = read_pose(CLIP["C"])
    _, plain = module.retarget_clip(rec, retargeter, "C", {})
    assert plain.hands == ("P",)
    body, hand = rec.body.copy(), rec.hands["P"].copy()
    first = int(np.flatnonzero(np.isfinite(hand).all(axis=(1, 2)))[0])
    s, e, w = body[:, 12], body[:, 14], body[:, 16]
    upper = np.nanmedian(np.linalg.norm(e - s, axis=-1))
    fore = np.nanmedian(np.linalg.norm(w - e, axis=-1))
    # the arm hanging, the elbow a little forward; the hand where the wrist is
    rest_body = body[first].copy()
    rest_body[14] = rest_body[12] + [0.0, -0.1 * upper, -upper]
    rest_body[16] = rest_body[14] + [0.0, -0.6 * fore, -0.5 * fore]
    rest_hand = hand[first] - hand[first, 0] + rest_body[16]
    pad = 10
    rested = replace(rec, body=np.concatenate([[rest_body] * pad, body, [rest_body] * pad]),
                     hands={"P": np.concatenate([[rest_hand] * pad, hand, [rest_hand] * pad]),
                            "L": np.concatenate([[rec.hands["L"][0]] * pad, rec.hands["L"],
                                                 [rec.hands["L"][0]] * pad])})
    _, res = module.retarget_clip(rested, retargeter, "C", {})
    assert res.hold == (plain.hold[0] + pad, plain.hold[1] + pad)
    np.testing.assert_allclose(res.avatar_angles["P"], plain.avatar_angles["P"], atol=1.0)


def test_a_hand_resting_throughout_is_not_one_the_sign_uses(retargeter):
    """A one-handed letter that signtrans renders: the other hand rests by the hip all the
    time, where the tracker sees it; it made the letter two-handed (the round trip's
    ``res.hands == ("P",)`` failed). Only the signing hand is imported."""
    from dataclasses import replace

    from signtrans.importers import pose as module

    rec = read_pose(CLIP["C"])
    body = rec.body.copy()
    s = body[:, 11]
    upper = np.nanmedian(np.linalg.norm(body[:, 13] - s, axis=-1))
    fore = np.nanmedian(np.linalg.norm(body[:, 15] - body[:, 13], axis=-1))
    body[:, 13] = s + [0.0, -0.1 * upper, -upper]
    body[:, 15] = body[:, 13] + [0.0, -0.6 * fore, -0.5 * fore]
    shape = rec.hands["P"][np.isfinite(rec.hands["P"]).all(axis=(1, 2))][0]
    shape = (shape - shape[0]) * [-1.0, 1.0, 1.0]  # a left hand, mirrored
    left = shape[None] + body[:, 15, None, :]
    _, res = module.retarget_clip(replace(rec, body=body, hands={"P": rec.hands["P"],
                                                                  "L": left}),
                                  retargeter, "C", {})
    assert res.hands == ("P",)
