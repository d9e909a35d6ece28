"""Onto a touch and off it (issue 15 item 2): the hand comes onto the body and leaves it
without dipping under the skin, measured on the CPU-skinned avatar."""

from __future__ import annotations

import numpy as np
from motion_support import bundled_pipeline, skin_probe


def _timeline(*glosses, nonmanual=False):
    from signtrans.lexicon.plan import PlanItem
    from signtrans.motion import Timeline

    p = bundled_pipeline()
    items = []
    for k, gloss in enumerate(glosses):
        item = PlanItem(gloss=gloss, kind="sign", span=(k, k + 1), surface=gloss,
                        lemma=gloss, clips=(gloss,))
        items.append((item, p.lexicon.clips_for(item)))
    return Timeline.build(items, p.model.skeleton, sites=p.sites, nonmanual=nonmanual)


def test_leaving_a_touch_and_landing_for_a_brush_stay_out_of_the_chest():
    # PRAHA's thumb lands on the chest, brushes down it and leaves for ZIMA's fists: the
    # joint-space move off the chest cut 0.9 cm into it, and the landing's speed carried
    # into the turn along the skin 0.7 cm; now the hand comes onto the skin and leaves it
    # along the normal (a via a little off the surface), and lands before it brushes
    tl = _timeline("PRAHA", "ZIMA")
    d = skin_probe().depths(tl.sample(25.0))
    assert d.body.max() <= 0.004


def test_a_lift_via_leaves_the_touch_along_the_surface_normal():
    from signtrans.motion.clearance import CLEARANCE, _forward, body_gap, lift_via

    p = bundled_pipeline()
    sk = p.model.skeleton
    tl = _timeline("PRAHA")
    keys = [r.key for r in tl.keys if r.role == "keyframe"]
    touch, rest = tl.key_poses[keys[-1]], tl.key_poses[-1]
    via = lift_via(p.sites, sk, touch, rest, 0.3, touch, ["P", "L"])
    assert via is not None
    gap, _, _ = body_gap(p.sites, sk, *_forward(sk, via), "P")
    assert gap >= CLEARANCE - 1e-3  # off the skin, clear
    # ... and above the touch, not somewhere on the way to rest: the palm moved about the
    # lift, along the normal
    w = sk.index("PZapesti")
    moved = _forward(sk, via)[0][w] - _forward(sk, touch)[0][w]
    assert np.linalg.norm(moved) < 0.04
    # a hand that touches nothing gets no lift
    assert lift_via(p.sites, sk, rest, touch, 0.7, rest, ["P", "L"]) is None


def test_the_shoulder_does_not_carry_a_touching_hand_into_the_head():
    # HLAVA's index touches the forehead: the keys had it on the skin, but the non-manual
    # shoulder rise (the hands work high) lifted the whole arm 0.5 cm and the fingers went
    # 0.75 cm into the forehead around the touch
    tl = _timeline("HLAVA", nonmanual=True)
    touch = [float(tl.times[r.key]) for r in tl.keys if r.role == "keyframe"][1]
    d = skin_probe().depths(tl.poses_at(touch + np.linspace(-0.06, 0.06, 13)))
    assert d.body[:, 0].max() <= 0.004
