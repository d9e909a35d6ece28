"""The non-manual channels: mouthing, eyes, brows, head and body (design §3.2).

The manual channel (arms, hands, fingers) is the timeline's rotation spline. This module
builds the other channels on their own tracks, each with its own timing rules, as smooth
curves of anatomical angles (degrees; :func:`~signtrans.character.anatomy.anatomical_rotation`
conventions) per bone:

* **mouth** (``Celist``, ``HorniRet``, ``DolniRet``, ``L/PKoutek``): each mouthed word
  (:func:`mouthed_word`) becomes visemes (:mod:`signtrans.text.phonemes`) spread over its
  sign, from just before the sign's first keyframe to the end of its hold; every viseme is a
  target shape (:data:`VISEME_SHAPES`) and the curve through the targets (monotone cubic,
  so it never overshoots a closure) gives the coarticulation. Neutral consonants (t, k, s, …)
  set only the jaw: the lips keep moving between the vowels around them. A lexicon entry's
  ``mouth`` gesture replaces the mouthing with a fixed shape (:data:`MOUTH_GESTURES`);
* **eyes** (``L/POko``, ``L/PVicko``): gaze at the viewer, a glance at the hands at the start
  of each fingerspelled word and of a sign whose entry says ``gaze="hands"``; blinks of
  :data:`BLINK_LENGTH` at sign boundaries and pauses, one every 2–5.5 s; the upper lids
  follow the gaze down;
* **brows and head** (``L/POboci``, ``Krk``, ``Hlava``): the planner's marks
  (:mod:`signtrans.lexicon.nonmanual`): raised brows and a forward head tilt over a yes/no
  question, lowered, drawn brows over a question-word question, a head shake over a negated
  sign, a nod over an affirmation; an entry's own ``brows`` and ``head``;
* **body** (``Panev``, ``Zada``, ``L/PRameno``): breathing and a slow weight shift all the
  time (so that no stretch of frames is frozen), the torso (and the head on it) turning a little
  toward the active hand, the shoulders rising when the hands work high.

Every curve has continuous velocity (C¹: monotone cubic Hermite pieces, sin² bumps and
sinusoids), so nothing pops. A channel's rotation is composed after the manual pose of the
same bone (``pose ⊗ q``), so a sign that sets the head itself keeps it; the mouth track alone
is what ``mouthing=False`` leaves out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .. import rotation

if TYPE_CHECKING:
    from ..character.model import Skeleton
    from ..lexicon.plan import PlanItem

__all__ = ["NonManualTrack", "ItemTiming", "VISEME_SHAPES", "MOUTH_GESTURES", "BLINK_LENGTH",
           "MOUTH_BONES", "NONMANUAL_ATTRS", "mouthed_word", "check_nonmanual_attrs",
           "viseme_pose"]

#: Mouth channels: (bone, axis); flexion of Celist opens the jaw, of a corner rounds the
#: mouth, of HorniRet draws the upper lip back (negative: protrudes it), of DolniRet pouts the
#: lower lip (negative: tucks it up to the upper teeth).
_MOUTH_CHANNELS = ("jaw", "corner", "upper", "lower")
MOUTH_BONES = ("Celist", "HorniRet", "DolniRet", "LKoutek", "PKoutek")

#: Target shape of each viseme class, degrees per mouth channel (jaw, corner, upper, lower);
#: ``None``: the viseme leaves that channel to its neighbours (coarticulation).
VISEME_SHAPES: dict[str, tuple[float | None, ...]] = {
    "closed": (0.0, 0.0, 2.0, -2.5),  # p b m: the lips pressed together
    "labiodental": (3.0, -1.5, -1.0, -14.0),  # f v: the lower lip up under the upper teeth
    "open": (13.0, -1.0, 0.0, 4.0),  # a á (the lower lip kept forward as the jaw swings)
    "spread": (5.5, -4.5, 1.5, 2.0),  # e é i í y ý (the upper lip drawn back a little)
    "rounded": (8.0, 6.0, -4.0, 5.0),  # o ó
    "protruded": (3.5, 9.0, -8.0, 9.0),  # u ú ů
    "postalveolar": (3.5, 6.5, -7.0, 7.0),  # š ž č ř
    "neutral": (4.5, None, None, None),  # the rest: the jaw only
}

#: Mouth gestures a lexicon entry may give instead of mouthing (held over the sign).
MOUTH_GESTURES: dict[str, tuple[float, float, float, float]] = {
    "closed": (0.0, 0.0, 1.5, -2.0),
    "open": (13.0, -1.0, 0.0, 0.0),
    "pursed": (1.0, 9.0, -8.0, 9.0),  # lips pushed forward ("oo")
    "spread": (2.0, -6.0, 0.0, 0.0),  # lips stretched, teeth together ("ee")
    "puffed": (1.5, 2.0, -3.0, 3.0),  # cheeks held full: closed lips pushed out
    "tongue": (9.0, -1.0, -1.0, 2.0),  # mouth open for the tongue ("lala")
}

#: Non-manual attributes of a ``<keyframes>`` root and their allowed values (``mouthing``
#: also takes the word to mouth).
NONMANUAL_ATTRS: dict[str, tuple[str, ...]] = {
    "mouthing": ("yes", "no"),
    "mouth": tuple(MOUTH_GESTURES),
    "brows": ("raised", "lowered", "neutral"),
    "head": ("nod", "shake", "tilt-forward", "tilt-back", "tilt-left", "tilt-right"),
    "gaze": ("viewer", "hands", "up", "down", "left", "right"),
}

#: A blink: seconds from the lids starting down to fully open again.
BLINK_LENGTH = 0.2
_BLINK_CLOSED = 58.0  # Vicko flexion that covers the pupil (avatar test: 50° already does)
_BLINK_MIN_GAP, _BLINK_NOMINAL, _BLINK_MAX_GAP = 2.0, 4.0, 5.5

_PRONOUNS = frozenset({"já", "ty", "on", "ona", "ono", "my", "vy", "oni", "ony", "se", "si",
                       "můj", "tvůj", "jeho", "její", "náš", "váš", "jejich", "svůj"})
_VERB_ENDINGS = ("t", "ci")


@dataclass(frozen=True)
class ItemTiming:
    """When a signed plan item plays (seconds).

    Attributes:
        index: the item's index in the plan.
        start: the start of the transition into the item.
        sign_start: the time of its first keyframe (the sign itself begins).
        end: the end of its last keyframe's hold.
    """

    index: int
    start: float
    sign_start: float
    end: float


def check_nonmanual_attrs(attrs: dict[str, str]) -> list[str]:
    """Problems with a ``<keyframes>`` root's non-manual attributes (one message each)."""
    problems = []
    for name, allowed in NONMANUAL_ATTRS.items():
        value = attrs.get(name)
        if value is None:
            continue
        if name == "mouthing" and value not in allowed:
            if not value.strip() or not any(c.isalpha() for c in value):
                problems.append(f"mouthing={value!r} is not yes, no or a word to mouth")
            continue
        if value not in allowed:
            problems.append(f"{name}={value!r} is not one of {', '.join(allowed)}")
    if "mouth" in attrs and attrs.get("mouthing") not in (None, "no"):
        problems.append("mouth= gives a mouth gesture instead of mouthing; mouthing= must be "
                        "absent or no beside it")
    return problems


def mouthed_word(item: PlanItem, attrs: dict[str, str] | None = None) -> str | None:
    """The word the avatar mouths with ``item``, or ``None`` (documented defaults, docs/motion.md).

    A lexicon entry's ``mouthing`` decides where it is given (``no``, ``yes``, or the word).
    Otherwise: a fingerspelled word is mouthed as written; a number as written; a sign or
    compound by its base form (a multi-word entry by its words as written), unless it is a
    verb (the lemma is an infinitive, ``-t``/``-ci``) or a personal or possessive pronoun:
    nouns, adjectives, adverbs, question words, ANO and NE are mouthed.
    """
    attrs = attrs or {}
    choice = attrs.get("mouthing")
    if attrs.get("mouth") or choice == "no":
        return None
    if choice not in (None, "yes"):
        return choice
    if item.kind == "fingerspelled" or item.kind == "number":
        return item.surface or item.gloss
    if item.kind not in ("sign", "compound"):
        return None
    lemma = item.lemma.lower()
    if " " in lemma.strip():
        return item.surface or lemma
    if choice == "yes":
        return lemma or item.surface
    if lemma in _PRONOUNS or lemma.endswith(_VERB_ENDINGS):
        return None
    return lemma or None


# ----------------------------------------------------------------------------- curves

class _Curve:
    """A C¹ curve through keys ``(t, value)``: monotone cubic (PCHIP) pieces, constant
    outside the keys (zero slope at the end keys, so it joins the constant smoothly)."""

    def __init__(self, times: Sequence[float], values: Sequence[float]) -> None:
        t = np.asarray(times, dtype=np.float64)
        v = np.asarray(values, dtype=np.float64)
        order = np.argsort(t, kind="stable")
        t, v = t[order], v[order]
        keep = np.concatenate([[True], np.diff(t) > 1e-4])
        self.t, self.v = t[keep], v[keep]
        self.m = _pchip_slopes(self.t, self.v)
        self.first, self.last = float(self.t[0]), float(self.t[-1])

    def __call__(self, times: np.ndarray) -> np.ndarray:
        t, v, m = self.t, self.v, self.m
        if len(t) == 1:
            return np.full(times.shape, v[0])
        x = np.clip(times, t[0], t[-1])
        i = np.clip(np.searchsorted(t, x, side="right") - 1, 0, len(t) - 2)
        h = t[i + 1] - t[i]
        s = (x - t[i]) / h
        h00 = (1 + 2 * s) * (1 - s) ** 2
        h10 = s * (1 - s) ** 2
        h01 = s * s * (3 - 2 * s)
        h11 = s * s * (s - 1)
        return h00 * v[i] + h10 * h * m[i] + h01 * v[i + 1] + h11 * h * m[i + 1]


class _Shifted:
    """A curve of the previous sentence's track that runs on into this one (a question's
    brows easing out after its pause): ``curve(t + shift)``."""

    def __init__(self, curve, shift: float) -> None:
        self.curve, self.shift = curve, shift
        self.first, self.last = curve.first - shift, curve.last - shift

    def __call__(self, times: np.ndarray) -> np.ndarray:
        return self.curve(times + self.shift)


def _pchip_slopes(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Fritsch–Carlson slopes; zero at both ends (the curve leaves and joins a hold)."""
    n = len(t)
    m = np.zeros(n)
    if n < 3:
        return m
    h = np.diff(t)
    d = np.diff(v) / h
    w1 = 2 * h[1:] + h[:-1]
    w2 = h[1:] + 2 * h[:-1]
    same = (d[:-1] * d[1:]) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        harm = (w1 + w2) / (w1 / d[:-1] + w2 / d[1:])
    m[1:-1] = np.where(same, harm, 0.0)
    return m


def smoothstep(x: np.ndarray) -> np.ndarray:
    """0 below 0, 1 above 1, the cubic 3x² − 2x³ between (C¹)."""
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


@dataclass
class _Channels:
    """Per bone, per anatomical axis (flex, spread, twist): the curves whose sum it is."""

    curves: dict[tuple[str, int], list] = field(default_factory=dict)

    def add(self, bone: str, axis: int, curve) -> None:
        self.curves.setdefault((bone, axis), []).append(curve)

    def bones(self) -> list[str]:
        return sorted({b for b, _ in self.curves})


class NonManualTrack:
    """The non-manual channels of a timeline (see the module docstring).

    Attributes:
        bones: ``(n,)`` skeleton indices of the bones the track writes, in :attr:`names` order.
        names: their names.
        spans: the non-manual spans with times (:class:`~signtrans.motion.timeline.Cue`,
            ``text`` = the mark, ``kind`` = ``"nonmanual"``).
        mouthing: one cue per mouthed word (``text`` = the word, ``kind`` = ``"mouthing"``
            or ``"gesture"`` for a mouth gesture), also when mouthing is off (then not played).
        blinks: ``(k,) float64`` start times of the blinks.
        mouthing_on: whether the mouth channels play.
    """

    def __init__(self, names, bones, channels: _Channels, spans, mouthing, blinks,
                 mouthing_on: bool, blink_state: tuple | None = None) -> None:
        self.names = tuple(names)
        self.bones = np.asarray(bones, dtype=np.int64)
        self._channels = channels
        self.spans = spans
        self.mouthing = mouthing
        self.blinks = np.asarray(blinks, dtype=np.float64)
        self.mouthing_on = mouthing_on
        #: the blink schedule's state at the end, for the next sentence's track (``blinks``
        #: of :meth:`build`)
        self.blink_state = blink_state
        #: ``(bone, axis, curve)`` of the curves that run on past the end (the next
        #: sentence's track goes on with them: :meth:`build`'s ``carry``)
        self.carry: tuple = ()

    def angles(self, times: np.ndarray) -> np.ndarray:
        """``(..., n, 3) float64`` degrees (flex, spread, twist) of each track bone."""
        times = np.asarray(times, dtype=np.float64)
        out = np.zeros(times.shape + (len(self.names), 3))
        for j, name in enumerate(self.names):
            for axis in range(3):
                for curve in self._channels.curves.get((name, axis), ()):
                    out[..., j, axis] += curve(times)
        return out

    def rotations(self, times: np.ndarray) -> np.ndarray:
        """``(..., n, 4) float64`` keyframe-relative rotations (``w x y z``) of the track bones."""
        from ..character.anatomy import axis_signs, mirror_rotation
        from ..character.bones import side_of

        a = self.angles(times)
        signs = np.array([axis_signs(n) for n in self.names])  # (n, 2): spread, twist
        zxy = np.stack([signs[:, 0] * a[..., 1], a[..., 0], signs[:, 1] * a[..., 2]], axis=-1)
        q = rotation.from_euler("ZXY", zxy)
        left = np.array([side_of(n) == "L" for n in self.names])
        if left.any():
            q[..., left, :] = mirror_rotation(q[..., left, :])
        return q

    def apply(self, poses: np.ndarray, times: np.ndarray) -> np.ndarray:
        """The manual ``poses`` ``(..., n_bones, 4)`` at ``times`` ``(...)`` with the track
        composed onto its bones (``pose ⊗ q``); other bones are untouched."""
        if not len(self.bones):
            return poses
        q = self.rotations(times)
        out = np.array(poses, dtype=np.float64, copy=True)
        out[..., self.bones, :] = rotation.multiply(out[..., self.bones, :], q)
        return out

    # ------------------------------------------------------------------------ building
    @classmethod
    def build(
        cls,
        items: Sequence[PlanItem],
        timings: Sequence[ItemTiming],
        pauses: Sequence[tuple[float, float]],
        duration: float,
        skeleton: Skeleton,
        manual,
        *,
        attrs: Sequence[dict[str, str]] | None = None,
        mouthing: bool = True,
        speed: float = 1.0,
        touches: dict[str, Sequence[tuple[float, float]]] | None = None,
        offset: float = 0.0,
        blinks: tuple | None = None,
        final: bool = True,
        rest: np.ndarray | None = None,
        carry: Sequence[tuple] = (),
    ) -> NonManualTrack:
        """The track of a timed plan.

        Args:
            items: the plan items (indexed by :attr:`ItemTiming.index`).
            timings: when each signed item plays.
            pauses: ``(start, end)`` of each pause.
            duration: the timeline's length (s).
            skeleton: the avatar's skeleton (bones it lacks are not animated).
            manual: ``times (k,) → poses (k, n_bones, 4)``: the manual channel (for where the
                hands are).
            attrs: per item, the non-manual attributes of its (first) clip.
            mouthing: play the mouth channels.
            speed: the tempo factor (the mouthing pace follows it; blinks do not).
            touches: per side (``"P"``, ``"L"``), the ``(start, end)`` times at which that
                hand touches the body: its shoulder does not rise then (the rise carries
                the whole arm, and a touching hand would go into the skin).
            offset: seconds of the text before this track's time 0 (a later sentence's
                timeline, built on its own: ``Timeline.build``'s ``start``).
            blinks: the previous sentence's :attr:`blink_state` (``None``: the text's start).
            final: whether the text ends here; ``False`` leaves the blinks whose choice
                depends on what comes next to the next sentence's track (its
                :attr:`blink_state`), so that the blinks are those of one track for the
                whole text.
            rest: ``(1, n_bones, 4)`` the ready pose, where the hands rest (``None``: the
                manual pose at time 0, which is the ready pose at a text's start).
            carry: the previous sentence's :attr:`carry` (curves that run on into this one);
                their times are the previous track's, so ``offset`` must be where it ended.
        """
        from ..lexicon.nonmanual import NONMANUAL_MARKS
        from .timeline import Cue

        names = set(skeleton.names)
        ch = _Channels()
        for bone, axis, curve, shift in carry:
            ch.add(bone, axis, _Shifted(curve, shift))
        attrs = list(attrs) if attrs is not None else [{} for _ in items]
        mouth_cues = _mouth(ch, items, timings, attrs, speed)
        if not mouthing:
            for key in [k for k in ch.curves if k[0] in MOUTH_BONES]:
                del ch.curves[key]
        spans = []
        for mark in NONMANUAL_MARKS:
            for a, z in _mark_runs(items, timings, mark):
                spans.append(Cue(a, z, mark, "nonmanual"))
        spans.sort(key=lambda c: (c.start, c.text))
        for cue in spans:
            _sentence_feature(ch, cue.text, cue.start, cue.end)
        for timing in timings:
            _entry_features(ch, attrs[timing.index], timing)
        sample = _HandSampler(skeleton, manual, duration, rest)
        glances = [t for t in timings if items[t.index].kind == "fingerspelled"
                   or attrs[t.index].get("gaze") == "hands"]
        _gaze(ch, glances, attrs, sample)
        blink_times, blink_state = _blinks(
            ch, timings, pauses, duration,
            [(t.sign_start - 0.08, t.sign_start + min(0.55, max(0.3, t.end - t.sign_start))
              + 0.15) for t in glances] if sample.ok else [],
            offset=offset, state=blinks, final=final)
        _body(ch, sample, duration, offset, touches or {})
        written = [n for n in ch.bones() if n in names]
        for key in [k for k in ch.curves if k[0] not in names]:
            del ch.curves[key]
        order = sorted(written, key=skeleton.names.index)
        track = cls(order, [skeleton.names.index(n) for n in order], ch, spans, mouth_cues,
                    blink_times, mouthing, blink_state)
        if not final:
            # (a curve that came from another sentence's track is that track's; it is not
            # passed on again)
            track.carry = tuple((bone, axis, c, duration) for (bone, axis), curves
                                in ch.curves.items() for c in curves
                                if isinstance(c, _Curve) and c.last > duration)
        return track

    def join_next(self, following: NonManualTrack, duration: float, skeleton: Skeleton) -> None:
        """Take in the curves of the next sentence's track that begin before it does (the
        brows of a question rising during this sentence's closing pause, a blink the next
        track chose here): ``duration`` is this track's length, ``following`` starts there."""
        early = [(bone, axis, _Shifted(c, -duration))
                 for (bone, axis), curves in following._channels.curves.items()
                 for c in curves if isinstance(c, _Curve) and c.first < 0.0]
        if not early:
            return
        for bone, axis, curve in early:
            self._channels.add(bone, axis, curve)
        order = sorted(set(self.names) | {bone for bone, _, _ in early},
                       key=skeleton.names.index)
        self.names = tuple(order)
        self.bones = np.asarray([skeleton.names.index(n) for n in order], dtype=np.int64)


def _mark_runs(items, timings, mark: str) -> list[tuple[float, float]]:
    """Time spans of consecutive signed items of one sentence that carry ``mark``."""
    runs: list[list[float]] = []
    prev = None
    for t in timings:
        item = items[t.index]
        if mark not in item.nonmanual:
            prev = None
            continue
        if prev is not None and items[prev.index].sentence == item.sentence and (
                mark not in ("negation", "affirmation")):
            runs[-1][1] = t.end
        else:
            runs.append([t.start if mark.endswith("question") else t.sign_start, t.end])
        prev = t
    return [(a, z) for a, z in runs]


def _plateau(ch: _Channels, bone: str, axis: int, value: float, a: float, z: float,
             ramp: float = 0.2) -> None:
    """Hold ``value`` over ``[a, z]``, easing in over ``ramp`` before and out after."""
    ch.add(bone, axis, _Curve([a - ramp, a, z, z + ramp], [0.0, value, value, 0.0]))


def _both(bone: str) -> tuple[str, str]:
    return "L" + bone, "P" + bone


def _sentence_feature(ch: _Channels, mark: str, a: float, z: float) -> None:
    if mark == "yn-question":
        for b in _both("Oboci"):
            _plateau(ch, b, 0, 7.0, a, z + 0.25)
        _plateau(ch, "Hlava", 0, 5.0, a, z + 0.25, 0.3)  # a slight forward tilt
        _plateau(ch, "Krk", 0, 2.0, a, z + 0.25, 0.3)
    elif mark == "wh-question":
        for b in _both("Oboci"):
            _plateau(ch, b, 0, -6.5, a, z + 0.25)  # lowered
            _plateau(ch, b, 2, 8.0, a, z + 0.25)  # drawn: the inner ends down and together
        _plateau(ch, "Hlava", 0, 2.5, a, z + 0.25, 0.3)
    elif mark == "negation":
        _shake(ch, a, z)
    elif mark == "affirmation":
        _nod(ch, a, z)


def _shake(ch: _Channels, a: float, z: float, amplitude: float = 11.0) -> None:
    """A head shake: at least two swings to each side over ``[a, z]`` (stretched past ``z``
    when the sign is too short for them at a natural pace)."""
    swing = 0.17  # seconds from one side to the other
    n = max(4, int((z - a) / swing))
    step = max(swing * 0.8, min(swing * 1.3, (z - a) / (n + 1)))
    times = [a - 0.05] + [a + step * (k + 0.5) for k in range(n)]
    times.append(times[-1] + step * 0.9)
    values = [0.0] + [amplitude * (1 if k % 2 == 0 else -1) * (0.8 if k in (0, n - 1) else 1.0)
                      for k in range(n)] + [0.0]
    ch.add("Hlava", 2, _Curve(times, values))


def _nod(ch: _Channels, a: float, z: float, amplitude: float = 9.0) -> None:
    span = max(z - a, 0.5)
    t = [a, a + 0.25 * span, a + 0.5 * span, a + 0.75 * span, a + span]
    ch.add("Hlava", 0, _Curve(t, [0.0, amplitude, 2.0, 0.7 * amplitude, 0.0]))


def _entry_features(ch: _Channels, attrs: dict[str, str], t: ItemTiming) -> None:
    a, z = t.sign_start, t.end
    brows = attrs.get("brows")
    if brows in ("raised", "lowered"):
        for b in _both("Oboci"):
            _plateau(ch, b, 0, 7.0 if brows == "raised" else -5.0, a, z, 0.15)
    head = attrs.get("head")
    if head == "nod":
        _nod(ch, a, z)
    elif head == "shake":
        _shake(ch, a, z)
    elif head in ("tilt-forward", "tilt-back"):
        _plateau(ch, "Hlava", 0, 7.0 if head == "tilt-forward" else -7.0, a, z, 0.2)
    elif head in ("tilt-left", "tilt-right"):
        _plateau(ch, "Hlava", 1, 7.0 if head == "tilt-left" else -7.0, a, z, 0.2)
    gaze = attrs.get("gaze")
    if gaze in ("up", "down"):
        for b in _both("Oko"):
            _plateau(ch, b, 0, -12.0 if gaze == "up" else 18.0, a, z, 0.12)
        for b in _both("Vicko"):
            _plateau(ch, b, 0, -6.0 if gaze == "up" else 9.0, a, z, 0.12)
    elif gaze in ("left", "right"):
        s = 1.0 if gaze == "right" else -1.0  # the avatar's right: the right eye looks out
        _plateau(ch, "POko", 1, 18.0 * s, a, z, 0.12)
        _plateau(ch, "LOko", 1, -18.0 * s, a, z, 0.12)


def _mouth(ch: _Channels, items, timings, attrs, speed: float) -> list:
    """Lay the mouthing and the mouth gestures on the mouth channels; returns their cues."""
    from ..text.phonemes import visemes
    from .timeline import Cue

    keys: dict[str, list[tuple[float, float]]] = {c: [] for c in _MOUTH_CHANNELS}
    cues = []
    plans = []
    for t in timings:
        item, at = items[t.index], attrs[t.index]
        gesture = at.get("mouth")
        if gesture in MOUTH_GESTURES:
            plans.append((t, gesture, None))
            continue
        word = mouthed_word(item, at)
        if word:
            v = [x for w in word.split() for x in visemes(w)]
            if v:
                plans.append((t, word, v))
    for k, (t, word, v) in enumerate(plans):
        nxt = plans[k + 1][0].sign_start - 0.12 if k + 1 < len(plans) else math.inf
        start = max(t.start, t.sign_start - 0.1 / speed)
        if cues and start < cues[-1].end + 0.1:
            start = cues[-1].end + 0.1
        if v is None:  # a mouth gesture, held over the sign
            end = max(t.end, start + 0.3)
            for c, value in zip(_MOUTH_CHANNELS, MOUTH_GESTURES[word], strict=True):
                keys[c] += [(start - 0.12, 0.0), (start, value), (end, value), (end + 0.15, 0.0)]
            cues.append(Cue(start, end, word, "gesture"))
            continue
        units = sum(length for _, length in v)
        span = max(t.end - start, 0.05)
        room = max(min(nxt, t.end + 0.6 / speed) - start, 0.05)
        # a fingerspelled word is mouthed slowly, over its letters; a sign's word at speech pace
        slowest = 0.22 if items[t.index].kind == "fingerspelled" else 0.14
        unit = min(max(span / units, 0.06 / speed), slowest / speed)
        unit = min(unit, room / units)
        used = unit * units
        # a word shorter than its sign sits early in it: the mouth leads the hands' hold
        t0 = start + 0.25 * max(0.0, span - used)
        for c in _MOUTH_CHANNELS:
            keys[c].append((t0 - 0.1, 0.0))
        at_t = t0
        for name, length in v:
            shape = VISEME_SHAPES[name]
            d = unit * length
            places = [at_t + 0.5 * d] if d < 0.12 else [at_t + 0.3 * d, at_t + 0.7 * d]
            for c, value in zip(_MOUTH_CHANNELS, shape, strict=True):
                if value is not None:
                    keys[c] += [(p, value) for p in places]
            at_t += d
        for c in _MOUTH_CHANNELS:
            keys[c].append((at_t + 0.1, 0.0))
        cues.append(Cue(t0, at_t, word, "mouthing"))
    for c, ks in keys.items():
        if not ks:
            continue
        curve = _Curve([k[0] for k in ks], [k[1] for k in ks])
        if c == "jaw":
            ch.add("Celist", 0, curve)
        elif c == "upper":
            ch.add("HorniRet", 0, curve)
        elif c == "lower":
            ch.add("DolniRet", 0, curve)
        else:
            for b in _both("Koutek"):
                ch.add(b, 0, curve)
    return cues


class _HandSampler:
    """Where the wrists are (model space) over the timeline, sampled at 10 Hz."""

    rate = 10.0

    def __init__(self, skeleton: Skeleton, manual, duration: float,
                 ready: np.ndarray | None = None) -> None:
        from ..character.kinematics import absolute_transforms, local_rotations

        self.times = np.linspace(0.0, duration, max(2, int(duration * self.rate) + 1))
        self.ok = all(n in skeleton.names for n in ("LZapesti", "PZapesti", "Hlava"))
        if not self.ok:
            return
        poses = manual(self.times)
        abs_t, _, _ = absolute_transforms(skeleton, skeleton.translation,
                                          local_rotations(skeleton, poses))
        abs_t_posed = abs_t
        rest, _, _ = absolute_transforms(skeleton, skeleton.translation,
                                         local_rotations(skeleton, rotation.identity(
                                             len(skeleton))))
        self.wrists = {s: abs_t[:, skeleton.index(f"{s}Zapesti")] for s in ("L", "P")}
        # a hand at rest is where the timeline starts (the ready pose, hands in front), not
        # the skeleton's rest pose with the arms hanging
        if ready is not None:
            abs_t, _, _ = absolute_transforms(skeleton, skeleton.translation,
                                              local_rotations(skeleton, ready))
        self.rest = {s: abs_t[0, skeleton.index(f"{s}Zapesti")] for s in ("L", "P")}
        self.shoulders = {s: rest[skeleton.index(f"{s}Paze")] if f"{s}Paze" in skeleton.names
                          else rest[skeleton.index("Hlava")] for s in ("L", "P")}
        self.eye = rest[skeleton.index("Hlava")] + np.array([0.0, -0.07, 0.032])
        self.rise_room = {s: self._rise_room(skeleton, poses, abs_t_posed, s)
                          for s in ("L", "P")}

    def _rise_room(self, skeleton: Skeleton, poses: np.ndarray, abs_t: np.ndarray,
                   side: str) -> np.ndarray:
        """``(k,)`` degrees of the shoulder's rise (``{side}Rameno``'s spread) that leave
        the elbow :data:`RISE_ELBOW_MARGIN` below the shoulder joint at each sample (``inf``
        where the rise lowers the elbow or the skeleton lacks the bones).

        The rise turns the clavicle about its inner end: an elbow out to the side of the
        shoulder rises with it faster than the shoulder joint (about 4 mm per degree for
        a hand before the face), and one the arm left just below the shoulder came up
        above it (Ň 0.2 cm, the two-handed A 0.3 cm)."""
        from ..character.anatomy import axis_signs, mirror_rotation
        from ..character.kinematics import absolute_transforms, local_rotations

        names = (f"{side}Rameno", f"{side}Paze", f"{side}Predlokti")
        if not all(n in skeleton.names for n in names):
            return np.full(len(self.times), np.inf)
        g, s, e = (skeleton.index(n) for n in names)
        gap = abs_t[:, s, 2] - abs_t[:, e, 2]
        # one degree more rise, composed as the track composes it (NonManualTrack.apply)
        q = rotation.from_euler("ZXY", np.array([axis_signs(names[0])[0] * 1.0, 0.0, 0.0]))
        if side == "L":
            q = mirror_rotation(q)
        lifted = np.array(poses, dtype=np.float64, copy=True)
        lifted[:, g] = rotation.multiply(lifted[:, g], q)
        t1, _, _ = absolute_transforms(skeleton, skeleton.translation,
                                       local_rotations(skeleton, lifted))
        per_degree = gap - (t1[:, s, 2] - t1[:, e, 2])
        room = np.maximum(gap - RISE_ELBOW_MARGIN, 0.0) / np.maximum(per_degree, 1e-12)
        return np.where(per_degree > 1e-9, room, np.inf)

    def active(self, side: str) -> np.ndarray:
        """``(k,)`` 0..1: how far the hand is out of its rest place (a hand in use)."""
        d = np.linalg.norm(self.wrists[side] - self.rest[side], axis=-1)
        return smoothstep((d - 0.05) / 0.15)

    def at(self, side: str, t: float) -> np.ndarray:
        i = int(np.clip(round(t * self.rate), 0, len(self.times) - 1))
        return self.wrists[side][i]


def _gaze(ch: _Channels, glances: Sequence[ItemTiming], attrs, sample: _HandSampler) -> None:
    """A glance at the hands at the start of each listed item, then back to the viewer."""
    if not sample.ok:
        return
    for t in glances:
        a = t.sign_start
        # the hand that is more in use is the one looked at
        side = max(("P", "L"), key=lambda s: float(np.linalg.norm(
            sample.at(s, a + 0.1) - sample.rest[s])))
        d = sample.at(side, a + 0.1) - sample.eye
        ahead = max(-d[1], 0.05)
        down = float(np.clip(np.degrees(math.atan2(-d[2], ahead)), -10.0, 28.0))
        right = float(np.clip(np.degrees(math.atan2(-d[0], ahead)), -22.0, 22.0))
        length = min(0.55, max(0.3, t.end - a))
        for bone, axis, value in (("POko", 0, down), ("LOko", 0, down),
                                  ("POko", 1, right), ("LOko", 1, -right),
                                  ("PVicko", 0, 0.45 * down), ("LVicko", 0, 0.45 * down)):
            ch.add(bone, axis, _Curve([a - 0.08, a + 0.04, a + length, a + length + 0.15],
                                      [0.0, value, value, 0.0]))


def _blinks(ch: _Channels, timings, pauses, duration: float,
            avoid: Sequence[tuple[float, float]] = (), *, offset: float = 0.0,
            state: tuple | None = None, final: bool = True) -> tuple[list[float], tuple]:
    """Blinks at sign boundaries and pauses, one every 2–5.5 s (about 15 a minute), not
    during a glance at the hands (``avoid``: (start, end) windows), whose lowered lids would
    run into the blink. Returns their times and the schedule's state for the next sentence.

    The schedule runs in text seconds (this track's times + ``offset``) and goes on from
    ``state`` (the last blink and the candidates not yet passed, from the previous sentence).
    Unless ``final``, a blink whose window of candidates runs past this track's end is left
    to the next track: it picks from candidates that lie in both, as one track would."""
    candidates = sorted({round(offset + t.end + 0.02, 3) for t in timings}
                        | {round(offset + a + 0.05, 3) for a, z in pauses if z - a > 0.25}
                        | ({round(offset + t.start, 3) for t in timings[:1]}
                           if state is None else set()))
    candidates = [c for c in candidates
                  if not any(offset + a - BLINK_LENGTH < c < offset + z for a, z in avoid)]
    last = -1.5  # the first blink comes 1–4 s in
    if state is not None:
        last = state[0]
        candidates = sorted(set(state[1]) | set(candidates))
    blinks: list[float] = []
    # a track that the text goes on from has no end of its own: the next one's decides
    end = offset + duration - BLINK_LENGTH - 0.05 if final else math.inf
    while last + _BLINK_MIN_GAP <= end:
        if not final and last + _BLINK_MAX_GAP > offset + duration:
            break  # the window reaches into the next sentence: its track chooses
        window = [c for c in candidates
                  if last + _BLINK_MIN_GAP <= c <= min(last + _BLINK_MAX_GAP, end)]
        if window:
            t = min(window, key=lambda c: abs(c - (last + _BLINK_NOMINAL)))
        elif last + _BLINK_MAX_GAP <= end:
            t = last + _BLINK_MAX_GAP  # a long sign without a boundary: blink anyway
        else:
            break
        blinks.append(t)
        last = t
    local = [t - offset for t in blinks]
    for t0 in local:
        for b in _both("Vicko"):
            # the lid comes down faster than it goes up: a skewed bump
            ch.add(b, 0, _Curve([t0, t0 + 0.4 * BLINK_LENGTH, t0 + BLINK_LENGTH],
                                [0.0, _BLINK_CLOSED, 0.0]))
    return local, (last, tuple(c for c in candidates if c >= last + _BLINK_MIN_GAP))


#: How far below the shoulder joint (m) the shoulder's rise leaves the elbow, at least
#: (:meth:`_HandSampler._rise_room`): the rise's curve is a spline through 10 Hz samples.
RISE_ELBOW_MARGIN = 0.001
#: The breath's swing of the shoulders (degrees of ``Rameno``'s spread, each way).
_BREATH_RISE = 0.8
#: The shoulder's rise is held off this long (s) before and after a touch of its hand: the
#: first 0.5 s smoothing of the channel then leaves none of it at the touch; the second,
#: after the elbow's cap (:func:`_body`), reaches one sample farther and can bring back a
#: little of the rise at a touch's ends (a fraction of a degree, under 1 mm of the hand).
_TOUCH_MARGIN = 0.3


def _body(ch: _Channels, sample: _HandSampler, duration: float, offset: float = 0.0,
          touches: dict[str, Sequence[tuple[float, float]]] | None = None) -> None:
    """Breathing and weight shift (always), torso and head toward the active hand, shoulders
    up when the hands work high, except around a touch of that hand (``touches``: per side,
    ``(start, end)`` times).

    The rise turns the clavicle and so carries the whole arm: 2° lifts the hand 0.5 cm, and
    a hand touching the forehead (HLAVA) went 0.75 cm into it while the keys had it on the
    skin."""
    breath = 4.2  # seconds per breath
    shift = 9.0  # seconds per weight shift, side to side and back

    def wave(period, amplitude, phase=0.0):
        # in text seconds: the breath goes on through the sentences of a text built piecewise
        return lambda t: amplitude * np.sin(2.0 * np.pi * (t + offset) / period + phase)

    ch.add("Zada", 0, wave(breath, 0.7))
    for b in _both("Rameno"):
        ch.add(b, 1, wave(breath, _BREATH_RISE, -0.5))
    ch.add("Panev", 1, wave(shift, 0.8))
    ch.add("Krk", 1, wave(shift, -0.6))  # the head stays level over the shifting hips
    if not sample.ok:
        return
    t = sample.times
    lead = np.zeros_like(t)
    for s in ("L", "P"):
        lead += sample.active(s) * sample.wrists[s][:, 0]
    # smooth the 10 Hz samples (a 0.5 s moving average), then a C¹ curve through them
    kernel = np.ones(5) / 5.0
    lead = np.convolve(np.pad(lead, 2, mode="edge"), kernel, mode="valid")
    # the torso turns and carries the head with it; the head does not turn on the neck by
    # itself, or a hand placed at the face would slide over it
    ch.add("Zada", 2, _Curve(t, np.clip(16.0 * lead, -4.0, 4.0)))
    for s in ("L", "P"):
        high = smoothstep((sample.wrists[s][:, 2] - (sample.shoulders[s][2] - 0.28)) / 0.25)
        for a, z in (touches or {}).get(s, ()):
            high[(t >= a - _TOUCH_MARGIN) & (t <= z + _TOUCH_MARGIN)] = 0.0
        rise = np.convolve(np.pad(2.0 * high * sample.active(s), 2, mode="edge"), kernel,
                           mode="valid")
        # never so high that the elbow comes above the shoulder (with the breath's share on
        # top): capped by the least room of the five samples about each, then smoothed as
        # the rise is, the capped curve stays within every sample's room
        room = np.maximum(sample.rise_room[s] - _BREATH_RISE, 0.0)
        room = np.min(np.lib.stride_tricks.sliding_window_view(
            np.pad(room, 2, mode="edge"), 5), axis=-1)
        rise = np.convolve(np.pad(np.minimum(rise, room), 2, mode="edge"), kernel,
                           mode="valid")
        ch.add(f"{s}Rameno", 1, _Curve(t, rise))


def viseme_pose(skeleton: Skeleton, viseme: str | None) -> np.ndarray:
    """``(n_bones, 4) float64`` the rest pose with the mouth in one viseme's shape
    (:data:`VISEME_SHAPES`; ``None``: the neutral, closed rest mouth), for close-ups and
    tests. Channels the viseme leaves to its neighbours stay at rest."""
    from ..character.anatomy import anatomical_rotation

    pose = rotation.identity(len(skeleton))
    if viseme is None:
        return pose
    if viseme not in VISEME_SHAPES:
        raise KeyError(viseme)
    jaw, corner, upper, lower = (0.0 if v is None else v for v in VISEME_SHAPES[viseme])
    for bone, flex in (("Celist", jaw), ("HorniRet", upper), ("DolniRet", lower),
                       ("LKoutek", corner), ("PKoutek", corner)):
        if bone in skeleton.names:
            pose[skeleton.index(bone)] = anatomical_rotation(bone, flex=flex)
    return pose
