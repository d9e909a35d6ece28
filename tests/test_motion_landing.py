"""The hand lands on a touch: it comes to rest over it at the lift key and goes onto it
along the normal (timeline._landings), in a stroke of its own that is not a few
milliseconds long."""

from __future__ import annotations

import numpy as np
from motion_support import bundled_pipeline
from tempo_support import acceleration_jumps


def _built(text):
    p = bundled_pipeline()
    plan = p.plan(text)
    return p, plan, p.timeline(plan)


def test_the_short_way_down_onto_rici_s_touch_does_not_jump_the_acceleration():
    # after CO's hold the way into ŘÍCI is short: its way down from the lift key, at rest
    # there, onto the touch took 31 ms, and the wrist's acceleration jumped 11.5 m/s² at
    # both of its ends (a PUD sentence's figure; bar 10)
    p, plan, tl = _built("Co říci.")
    assert "ŘÍCI" in [getattr(it, "gloss", "") for it in plan]
    jumps = acceleration_jumps(tl, p.model.skeleton)
    assert jumps.max() <= 10.0, (int(np.argmax(jumps)), float(jumps.max()))


def test_the_hand_is_at_rest_over_dceras_touch_and_on_it():
    # the lift key onto the cheek and the touch are stops: the spline's velocity is zero
    # there, so the way in is not rounded under the skin beside the touch
    from tempo_support import wrist_positions

    p, plan, tl = _built("Dcera.")
    touch = next(r.key for r in tl.keys if r.role == "keyframe")
    assert tl.keys[[r.key for r in tl.keys].index(touch - 1)].role == "via"
    sk = p.model.skeleton
    for key in (touch - 1, touch):
        t = float(tl.times[key])
        w = wrist_positions(tl, sk, np.array([t - 1e-4, t + 1e-4]))
        assert np.linalg.norm(w[1] - w[0], axis=-1).max() / 2e-4 < 0.01  # m/s
    # the way down takes time of its own (not a few ms: the acceleration would jump)
    assert tl.times[touch] - tl.times[touch - 1] >= 0.06 - 1e-9
