"""The sleeve's cuff and the wrist's skin on the CPU-skinned avatar (issue 15, item 2).

Bars: no hand vertex more than 0.5 cm inside the sleeve, and no skin vertex of the wrist
closer to its bone's axis than half its rest distance, at every pose the wrist can take
(flexion/extension ±75°, deviation −30°/+20°, pronation/supination 80°) and at the keys of
every lexicon entry and letter.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from signtrans.character.anatomy import anatomical_rotation, to_angles
from signtrans.character.avatar import cuff
from signtrans.character.kinematics import pose_transforms
from signtrans.paths import default_model_cfg

DEPTH_BAR = 0.005
COMPRESSION_BAR = 0.5
#: the wrist's range that the arm's IK keeps (issue 15 item 1): flexion, deviation
FLEX, DEVIATION = (-75.0, 75.0), (-30.0, 20.0)


@cache
def model():
    from signtrans.character.cal3d import load_model

    return load_model(default_model_cfg())


@cache
def gauge(sides=("L", "P")):
    return cuff.CuffGauge(model(), sides)


# --------------------------------------------------------------------------- the gauge itself


def _box(lo=-1.0, hi=1.0):
    """``(12, 3, 3)`` the triangles of a cube, outward."""
    v = np.array([[x, y, z] for x in (lo, hi) for y in (lo, hi) for z in (lo, hi)])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return v[np.array(faces)], np.array(faces)


def test_winding_number_tells_inside_from_outside():
    tri, _ = _box()
    pts = np.array([[0, 0, 0], [0.9, -0.9, 0.5], [1.1, 0, 0], [0, 0, -3], [5, 5, 5]], float)
    w = cuff._winding(pts, tri)
    np.testing.assert_allclose(w, [1, 1, 0, 0, 0], atol=1e-9)


def test_triangle_distance_is_the_distance_to_the_surface():
    tri, _ = _box()
    pts = np.array([[0, 0, 0], [0.9, 0, 0], [2, 0, 0], [2, 2, 0], [2, 2, 2], [0.5, 0.2, -0.7]])
    want = [1.0, 0.1, 1.0, np.sqrt(2), np.sqrt(3), 0.3]
    np.testing.assert_allclose(cuff._triangle_distance(pts, tri), want, atol=1e-12)


def test_closing_fan_closes_an_open_tube():
    _, faces = _box()
    verts = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    # drop the top (+z) face: an open box; the fan closes it again
    top = [i for i, f in enumerate(faces) if np.all(verts[f][:, 2] == 1)]
    open_faces = np.delete(faces, top, axis=0)
    fan = cuff._closing_fan(open_faces)
    assert len(fan) == 4
    extra = verts[np.unique(fan)].mean(axis=0)
    closed = np.concatenate([verts[open_faces],
                             np.concatenate([verts[fan], np.broadcast_to(extra, (4, 1, 3))], 1)])
    np.testing.assert_allclose(cuff._winding(np.array([[0, 0, 0.5], [0, 0, 1.5]]), closed),
                               [1, 0], atol=1e-9)


def test_gauge_finds_a_hand_pushed_into_the_sleeve():
    """Moving the hand bodily back into the forearm (a translation no joint can make) puts
    it centimetres inside the sleeve, and the gauge says so; at rest nothing is inside."""
    sk = model().skeleton
    rest = pose_transforms(sk, {})
    assert gauge().measure(rest).depth.max() == 0.0
    pushed = rest.copy()
    wrist = sk.index("PZapesti")
    back = np.array([0.0, 0.0, 0.06])  # 6 cm up the hanging forearm (the cuff is at 3)
    for b, name in enumerate(sk.names):
        if name == "PZapesti" or (sk.parents[b] >= 0 and _under(sk, b, wrist)):
            pushed[b, :, 3] += back
    f = gauge().measure(pushed)
    assert 0.01 < f.depth[0, 1] < 0.03 and f.depth[0, 0] == 0.0


def _under(sk, bone, ancestor):
    while bone >= 0:
        if bone == ancestor:
            return True
        bone = sk.parents[bone]
    return False


# --------------------------------------------------------------------------- the bars


def test_the_wrist_at_its_limits_stays_out_of_the_sleeve_and_keeps_its_skin():
    """Every combination of the wrist's limits (and the forearm's twist): the right hand, the
    left being its exact mirror image (test_avatar checks the mesh's symmetry)."""
    poses = cuff.wrist_limit_poses("P")
    sk = model().skeleton
    f = gauge(("P",)).measure(np.stack([pose_transforms(sk, p) for p in poses.values()]))
    names = list(poses)
    worst = int(np.argmax(f.depth[:, 0]))
    assert f.depth[worst, 0] <= DEPTH_BAR, (names[worst], float(f.depth[worst, 0]))
    worst = int(np.argmin(f.compression[:, 0]))
    assert f.compression[worst, 0] >= COMPRESSION_BAR, (names[worst],
                                                        float(f.compression[worst, 0]))
    # the bar is not met by a loose fit: at the limits the hand comes near the cuff
    assert f.compression.min() < 0.9


def test_the_left_wrist_at_a_limit_mirrors_the_right():
    sk = model().skeleton
    pose = {s + "Zapesti": anatomical_rotation(s + "Zapesti", flex=75, spread=20, twist=-80)
            for s in "LP"}
    f = gauge().measure(pose_transforms(sk, pose))
    np.testing.assert_allclose(f.depth[0, 0], f.depth[0, 1], atol=1e-6)
    np.testing.assert_allclose(f.compression[0, 0], f.compression[0, 1], atol=1e-6)


@pytest.mark.slow
def test_random_wrist_poses_within_the_limits():
    rng = np.random.default_rng(15)
    sk = model().skeleton
    poses = []
    for _ in range(150):
        fl, dv, tw, ftw = (rng.uniform(*FLEX), rng.uniform(*DEVIATION), rng.uniform(-80, 80),
                           rng.uniform(-80, 80))
        poses.append({
            "PPredlokti": anatomical_rotation("PPredlokti", flex=rng.uniform(0, 140), twist=ftw),
            "PZapesti": anatomical_rotation("PZapesti", flex=fl, spread=dv, twist=tw)})
    f = gauge(("P",)).measure(np.stack([pose_transforms(sk, p) for p in poses]))
    assert f.depth.max() <= DEPTH_BAR
    assert f.compression.min() >= COMPRESSION_BAR


def _lexicon_key_poses():
    """``(k, n_bones, 4)`` every key of every lexicon entry and letter of both alphabets, as
    the timeline places it (IK included), one item at a time."""
    from signtrans.character.sites import load_sites
    from signtrans.lexicon import Lexicon
    from signtrans.lexicon.lexicon import ALPHABETS
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline
    from signtrans.paths import default_lexicon_dir

    sk = model().skeleton
    sites = load_sites(default_model_cfg())
    keys = []
    for alphabet in ALPHABETS:
        lex = Lexicon.load(default_lexicon_dir()).with_alphabet(alphabet)
        items = [PlanItem(x, "fingerspelled", (0, 1), x, x, (x,)) for x in lex.letters]
        if alphabet == "one-handed":
            items += [PlanItem(x, "sign", (0, 1), x, x, (x,)) for x in lex.entries]
        for item in items:
            keys.append(Timeline.build([(item, lex.clips_for(item))], sk, sites=sites).key_poses)
    return np.concatenate(keys)


def _within_wrist_limits(poses, skeleton):
    """The poses with each wrist's flexion and deviation clamped into the IK's limits (the
    lexicon's keys as the arm's IK of issue 15 item 1 keeps them)."""
    out = poses.copy()
    for s in "LP":
        b = skeleton.index(s + "Zapesti")
        for i, q in enumerate(poses[:, b]):
            fl, dv, tw = to_angles(s + "Zapesti", q)
            out[i, b] = anatomical_rotation(s + "Zapesti", flex=np.clip(fl, *FLEX),
                                            spread=np.clip(dv, *DEVIATION), twist=tw)
    return out


def _hand_configurations(poses, skeleton):
    """``(k, n_bones, 4)`` the distinct configurations of each hand relative to its forearm
    (wrist and finger rotations), the rest of the body at rest. The cuff and the wrist skin
    ride on the forearm and the hand alone, so this measures exactly what the full poses
    would, on far fewer poses."""
    out = []
    for s in "LP":
        rows = [skeleton.index(n) for n in skeleton.names
                if n == s + "Zapesti" or _under(skeleton, skeleton.index(n),
                                                 skeleton.index(s + "Zapesti"))]
        hands = np.unique(np.round(poses[:, rows], 6), axis=0)
        full = np.broadcast_to(np.array([1.0, 0.0, 0.0, 0.0]),
                               (len(hands), len(skeleton), 4)).copy()
        full[:, rows] = hands
        out.append(full)
    return np.concatenate(out)


@pytest.mark.slow
def test_every_lexicon_key_within_the_wrist_limits():
    """Each key of every sign and letter: fingers, thumb and wrist twist as the lexicon and
    IK give them, the wrist's bend within its limits (keys beyond them are the arm's IK's
    to fix: issue 15 item 1)."""
    sk = model().skeleton
    poses = _hand_configurations(_within_wrist_limits(_lexicon_key_poses(), sk), sk)
    assert len(poses) > 500
    f = gauge().measure(pose_transforms(sk, poses))
    assert f.depth.max() <= DEPTH_BAR, float(f.depth.max())
    assert f.compression.min() >= COMPRESSION_BAR, float(f.compression.min())


def test_the_hand_pieces_skipped_could_not_have_reached_the_box():
    """The gauge skins only the hand pieces whose bound meets the sleeve's box: in wild poses
    (joints far past their limits), every hand vertex that is in the box is among them."""
    from signtrans.character.skinning import skin

    sk = model().skeleton
    rng = np.random.default_rng(3)
    pieces = gauge(("P",))._sides[0][4]
    fore = sk.index("PPredlokti")
    from signtrans.character.bones import ARM_BONES as ARM

    reached = 0
    for _ in range(4):
        # the hand folded back over its forearm, the fingers anyhow
        pose = {b: anatomical_rotation(b, *rng.uniform(-90, 120, 3))
                for b in sk.names if b.startswith("P") and b[1:] not in ARM}
        pose["PZapesti"] = anatomical_rotation("PZapesti", rng.choice([-1, 1]) * 160,
                                               rng.uniform(-40, 40), rng.uniform(-90, 90))
        m = pose_transforms(sk, pose)
        rot, trans = m[fore, :, :3], m[fore, :, 3]
        # the forearm's box, in the rest pose's space (where the skinning transform of the
        # forearm takes it from)
        lo, hi = np.array([-0.23, -0.05, 0.84]), np.array([-0.13, 0.05, 1.08])
        every = skin(pieces.sub, m)[0]
        local = (every - trans) @ rot
        want = every[np.all((local >= lo) & (local <= hi), axis=1)]
        got = pieces.near(m, rot, trans, lo, hi)
        assert len(got) < len(every)
        got_set = {tuple(p) for p in np.round(got, 9)}
        assert all(tuple(p) in got_set for p in np.round(want, 9))
        reached += len(want)
    assert reached > 0


def test_the_fitted_cuff_covers_the_forearm_skin_under_it():
    """The cuff is fitted, not tight: the forearm's skin that runs on under the sleeve stays
    inside it, at least 2 mm from the cloth, at rest and at the wrist's limits."""
    from signtrans.character.avatar.body import CUFF_ABOVE_WRIST
    from signtrans.character.kinematics import joint_positions
    from signtrans.character.skinning import skin

    m = model()
    sk = m.skeleton
    sub = {m.materials[s.material].name: s for s in m.meshes[0].submeshes}["skin"]
    wrist = joint_positions(sk, {})[sk.index("PZapesti")]
    main = cuff._main_bone(sub)
    p = sub.positions
    under = (main == sk.index("PPredlokti")) & (p[:, 2] > wrist[2] + CUFF_ABOVE_WRIST + 0.005)
    under &= p[:, 2] < wrist[2] + 0.15
    covered = cuff._subset(sub, np.nonzero(under)[0])
    assert len(covered.positions) > 100
    _, sleeve, faces, fan, *_ = gauge(("P",))._sides[0]
    poses = [{}, *list(cuff.wrist_limit_poses("P").values())[::4]]
    for pose in poses:
        t = pose_transforms(sk, pose)
        sp = skin(sleeve, t)[0]
        closed = np.concatenate([sp[faces], np.concatenate(
            [sp[fan], np.broadcast_to(sp[np.unique(fan)].mean(axis=0), (len(fan), 1, 3))], 1)])
        pts = skin(covered, t)[0]
        assert np.all(cuff._winding(pts, closed) > 0.5)
        assert cuff._triangle_distance(pts, sp[faces]).min() >= 0.002
