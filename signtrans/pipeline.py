"""Wires the stages: text → plan → timeline → poses → frames → sink.

``Pipeline`` holds what is expensive to set up (the lexicon, the avatar, a GL renderer) and
creates each lazily, so ``--gloss`` never loads the avatar and a batch worker reuses one GL
context for all its items. The library never prints: progress goes to a callback.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import OptionError, OutputError, TextError

if TYPE_CHECKING:
    from .character.model import CoreModel
    from .lexicon.plan import PlanItem

__all__ = ["RenderSettings", "TranslateOptions", "RenderResult", "Pipeline", "parse_size",
           "check_target", "check_side_output", "check_subtitles_path", "check_animation_path",
           "stdout_stream",
           "require_signable", "write_subtitles",
           "MODES", "SPELLINGS"]

MODES = ("simplified", "signed")
SPELLINGS = ("lemma", "surface")

#: Called with (frames done, frames in all) while a video is written.
Progress = Callable[[int, int], None]


def parse_size(text: str) -> tuple[int, int]:
    """``"1280x720"`` → ``(1280, 720)``; both sides even and between 16 and 7680."""
    parts = text.lower().replace("×", "x").split("x")
    try:
        w, h = (int(p) for p in parts)
    except ValueError:
        raise OptionError(f"--size {text!r}: expected WIDTHxHEIGHT, e.g. 1280x720") from None
    if not (16 <= w <= 7680 and 16 <= h <= 7680):
        raise OptionError(f"--size {text!r}: each side must be between 16 and 7680 pixels")
    if w % 2 or h % 2:
        raise OptionError(f"--size {text!r}: video needs even sides (try {w + w % 2}x{h + h % 2})")
    return w, h


@dataclass
class RenderSettings:
    """How frames look and are written (design §4 defaults)."""

    width: int = 1280
    height: int = 720
    fps: float = 25.0
    camera: str = "front"
    azimuth: float | None = None
    elevation: float | None = None
    distance: float | None = None
    framing: str | None = None
    background: str = "#d9dde3"
    transparent: bool = False
    samples: int = 4
    shadows: bool = True
    stream_format: str = "y4m"
    #: With ``-o -``: keep the stream in real time when rendering is slower than the frame
    #: rate, by sending the previous frame again instead of rendering a late one (a player
    #: never waits; the motion is coarser, its timing right). ``None``: when the stream is a
    #: pipe or socket, not when it is a regular file (``-o - > x.y4m`` gets every frame).
    realtime: bool | None = None

    def validate(self) -> None:
        """Check every setting now, before any work: a bad camera or colour found only when
        the renderer is made would come after side outputs (subtitles, xaf) were written."""
        import math

        from .render.camera import FRAMINGS, PRESETS, Camera
        from .render.renderer import parse_background

        if not (1 <= self.fps <= 240):
            raise OptionError(f"--fps {self.fps:g}: must be between 1 and 240")
        if self.samples not in (0, 1, 2, 4, 8):
            raise OptionError(f"--samples {self.samples}: must be 0, 1, 2, 4 or 8")
        key = (self.camera or "front").strip().lower().replace("_", "-").replace(" ", "-")
        if key not in PRESETS:
            raise OptionError(f"--camera {self.camera!r}: choose one of {', '.join(PRESETS)}")
        if self.framing is not None and self.framing not in FRAMINGS:
            raise OptionError(f"--framing {self.framing!r}: choose one of {', '.join(FRAMINGS)}")
        for name, value in (("azimuth", self.azimuth), ("elevation", self.elevation),
                            ("distance", self.distance)):
            if value is not None and not math.isfinite(value):
                raise OptionError(f"--{name} {value:g}: must be a finite number")
        # The camera's own rules for angles and distance, on a stand-in target.
        Camera.orbit(
            (0.0, 0.0, 0.0),
            1.0 if self.distance is None else self.distance,
            PRESETS[key][0] if self.azimuth is None else self.azimuth,
            PRESETS[key][1] if self.elevation is None else self.elevation,
        )
        try:
            parse_background(self.background)
        except OptionError:
            raise OptionError(f"--background {self.background!r}: use a colour like "
                              "'#d9dde3' (#rrggbb or #rgb)") from None
        if self.stream_format not in ("y4m", "matroska"):
            raise OptionError(f"--stream-format {self.stream_format!r}: choose y4m or matroska")


def stdout_stream(stdout=None):
    """The binary stream that ``-o -`` writes to: ``stdout`` or this process's standard output.

    Raises:
        OutputError: standard output is closed, or is a terminal (binary video would only
            garble it).
    """
    import sys

    stream = stdout
    if stream is None:
        if sys.stdout is None:
            raise OutputError("-: standard output is closed")
        stream = getattr(sys.stdout, "buffer", None)
        if stream is None:
            raise OutputError("-: standard output cannot take binary data")
    isatty = getattr(stream, "isatty", None)
    try:
        tty = bool(isatty()) if isatty else False
    except (OSError, ValueError):  # closed under us
        raise OutputError("-: standard output is closed") from None
    if tty:
        raise OutputError("-: refusing to write video to a terminal; pipe it into a player "
                          "(-o - | mpv -) or give a file name")
    return stream


class RealTimePacer:
    """Says which frames of a live stream are late: frame i is due ``i / fps`` seconds after
    the first one was sent.

    ``clock``: seconds of a monotonic clock (``time.monotonic``).
    """

    def __init__(self, fps: float, clock: Callable[[], float]) -> None:
        self.fps = float(fps)
        self.clock = clock
        self.t0: float | None = None

    def start(self) -> None:
        """The first frame has been sent: the stream's clock starts now."""
        self.t0 = self.clock()

    def late(self, index: int) -> bool:
        """Whether frame ``index`` is already overdue (rendering it would stall a player)."""
        if self.t0 is None:
            return False
        return self.clock() - self.t0 > index / self.fps


def _wants_realtime(realtime: bool | None, stdout) -> bool:
    """Pace a stream: as asked, or by default when it goes to a pipe, socket or character
    device, where a player reads it (a regular file wants every frame)."""
    if realtime is not None:
        return bool(realtime)
    import stat

    try:
        mode = os.fstat(stdout.fileno()).st_mode
    except (AttributeError, OSError, ValueError):  # an in-memory stream: no player on it
        return False
    return stat.S_ISFIFO(mode) or stat.S_ISSOCK(mode) or stat.S_ISCHR(mode)


def check_target(
    target: str | os.PathLike[str], settings: RenderSettings, *, still: bool = False,
    stdout=None, folders: bool = True,
) -> None:
    """Refuse, before any work is done, an output that cannot be written as asked: an unknown
    extension, transparency in a format without alpha, a missing or unwritable folder, a
    terminal as the stream. The sinks check the same when they open; checking first means a
    bad ``-o`` costs no rendering and leaves no side outputs behind. ``folders=False`` checks
    only the format (for targets whose folder is yet to be made).

    Raises:
        OptionError: a name or option combination that no output can satisfy (an extension
            without the picture or the transparency asked for): a usage error.
        OutputError: where the name is fine but the place is not (a missing or unwritable
            folder, an existing directory, a terminal); both name the target.
    """
    from .fileio import check_name_length
    from .output import output_kind
    from .output.images import IMAGE_EXTENSIONS, sequence_paths
    from .output.sink import check_file_target, check_writable_dir, is_directory
    from .output.video import VIDEO_FORMATS

    text = os.fspath(target)
    path = Path(text)
    if still:
        ext = path.suffix.lower()
        if text == "-" or ext not in IMAGE_EXTENSIONS:
            raise OptionError(f"{text}: one picture needs an image file name ending in "
                              + ", ".join(IMAGE_EXTENSIONS))
        if settings.transparent and not IMAGE_EXTENSIONS[ext]:
            raise OptionError(f"{text}: {ext} cannot carry a transparent background; use "
                              ".png, .tif or .exr")
        if is_directory(path):
            raise OutputError(f"{text}: is a directory; give an image file name")
        if folders:
            check_file_target(path, text)
        return
    try:
        kind = output_kind(text)
    except OutputError as err:
        if path.is_dir():
            raise  # an existing directory: the place is the problem, not the name
        # A name no output can have (an unknown extension, no frame number): a usage error.
        raise OptionError(str(err)) from None
    if kind == "stream":
        if settings.transparent and settings.stream_format == "y4m":
            raise OptionError("-: y4m has no alpha channel; use --stream-format matroska for a "
                              "transparent background")
        stdout_stream(stdout)
        return
    if kind == "video":
        ext = path.suffix.lower()
        if settings.transparent and VIDEO_FORMATS[ext].alpha_codec is None:
            raise OptionError(f"{text}: {ext} cannot carry a transparent background; use "
                              ".webm or .mov (or a .png sequence)")
        if folders:
            check_file_target(path, text)
        return
    if kind == "gif":
        if folders:
            check_file_target(path, text)
        return
    directory, pattern, ext = sequence_paths(text)
    if ext not in IMAGE_EXTENSIONS:
        raise OptionError(f"{text}: unknown image extension {ext or '(none)'!r}; use "
                          + ", ".join(IMAGE_EXTENSIONS))
    if settings.transparent and not IMAGE_EXTENSIONS[ext]:
        raise OptionError(f"{text}: JPEG has no alpha channel; use .png, .tif or .exr for a "
                          "transparent background")
    if not folders:
        return
    # A missing folder of a sequence is made by the sink, for frames/%04d.png as for frames/.
    if not os.path.exists(directory):
        check_writable_dir(directory.parent if str(directory.parent) else Path("."), text)
    else:
        check_writable_dir(directory, text)
    check_name_length(directory / (pattern % 0), text)


def check_side_output(path: str | os.PathLike[str], option: str) -> None:
    """OutputError unless ``path`` (a subtitle or animation file) can be created."""
    from .output.sink import check_file_target, is_directory

    text = os.fspath(path)
    p = Path(text)
    if is_directory(p):
        raise OutputError(f"{text}: {option} names a directory; give a file name")
    check_file_target(p, text)


@dataclass
class TranslateOptions:
    """How text becomes signing."""

    mode: str = "simplified"
    spell: str = "lemma"
    speed: float = 1.0
    left_handed: bool = False
    #: mouth the words (``--no-mouthing``: the jaw and lips stay neutral, all else the same)
    mouthing: bool = True
    alphabet: str = "one-handed"

    def validate(self) -> None:
        if self.mode not in MODES:
            raise OptionError(f"--mode {self.mode!r}: choose one of {', '.join(MODES)}")
        if self.spell not in SPELLINGS:
            raise OptionError(f"--spell {self.spell!r}: choose one of {', '.join(SPELLINGS)}")
        from .lexicon.lexicon import ALPHABETS

        if self.alphabet not in ALPHABETS:
            raise OptionError(f"--alphabet {self.alphabet!r}: choose one of "
                              f"{', '.join(ALPHABETS)}")
        if not (0.1 <= self.speed <= 10):
            raise OptionError(f"--speed {self.speed:g}: must be between 0.1 and 10")


@dataclass
class RenderResult:
    """What one translation produced."""

    output: str
    frames: int
    duration: float
    fps: float
    plan: list[Any] = field(default_factory=list)
    #: Frames of a real-time stream sent again because rendering fell behind (see
    #: :attr:`RenderSettings.realtime`); 0 for files.
    repeated: int = 0
    #: The GL renderer and EGL device that drew the frames, in words (for ``--verbose``).
    device: str = ""


class Pipeline:
    """Text to signing video with one lexicon, one avatar and (lazily) one GL renderer.

    Args:
        lexicon_dir: a lexicon folder (default: the bundled one).
        model_cfg: an avatar's ``.cfg`` (default: the bundled avatar).
        options: translation options.
    """

    def __init__(
        self,
        lexicon_dir: str | os.PathLike[str] | None = None,
        model_cfg: str | os.PathLike[str] | None = None,
        options: TranslateOptions | None = None,
    ) -> None:
        from . import paths

        self.options = options or TranslateOptions()
        self.options.validate()
        # An empty path (an unset shell variable) must not quietly mean the bundled data.
        for option, value in (("--lexicon", lexicon_dir), ("--model", model_cfg)):
            if value is not None and not os.fspath(value).strip():
                raise OptionError(f"{option} '': an empty path")
        self.lexicon_dir = Path(lexicon_dir) if lexicon_dir else paths.default_lexicon_dir()
        self.model_cfg = Path(model_cfg) if model_cfg else paths.default_model_cfg()
        self._lexicon = None
        self._planner = None
        self._model: CoreModel | None = None
        self._sites = None
        #: Solved placements and via keys remembered from one timeline to the next
        #: (``Timeline.build``'s ``memo``): a text's sentences repeat letters and signs.
        self._motion_memo: dict = {}
        #: Its copy on disk (motion/memofile.py), opened at the first timeline.
        self._disk_memo = None
        self._renderer = None
        #: Seconds of a monotonic clock, for keeping a stream in real time (tests pass a fake).
        self.clock = time.monotonic
        self._renderer_key: tuple | None = None

    # -- stages, created on first use ------------------------------------------------------
    @property
    def lexicon(self):
        if self._lexicon is None:
            from .lexicon import Lexicon

            self._lexicon = Lexicon.load(self.lexicon_dir).with_alphabet(self.options.alphabet)
        return self._lexicon

    @property
    def planner(self):
        if self._planner is None:
            from .lexicon import Planner

            self._planner = Planner(self.lexicon, mode=self.options.mode, spell=self.options.spell)
        return self._planner

    @property
    def model(self) -> CoreModel:
        if self._model is None:
            from .character.cal3d import load_model

            self._model = load_model(self.model_cfg)
        return self._model

    @property
    def sites(self):
        if self._sites is None:
            from .character.sites import load_sites

            self._sites = load_sites(self.model_cfg)
        return self._sites

    # -- text → plan → timeline ------------------------------------------------------------
    def plan(self, text: str) -> list[PlanItem]:
        """The plan of ``text`` (no avatar, no GL)."""
        return list(self.planner.plan(text))

    def timeline(self, items: Iterable[PlanItem], *, start=None, final: bool = True):
        """The timeline of a plan on this pipeline's avatar (``start``, ``final``: a piece of
        a longer text, as in ``Timeline.build``)."""
        from .motion import Timeline

        items = list(items)
        resolved = [(item, self.lexicon.clips_for(item)) for item in items]
        disk = self._open_disk_memo()
        built = Timeline.build(
            resolved,
            self.model.skeleton,
            sites=self.sites,
            speed=self.options.speed,
            left_handed=self.options.left_handed,
            nonmanual=True,
            mouthing=self.options.mouthing,
            memo=self._motion_memo,
            start=start,
            final=final,
        )
        if final:  # the end of a text: what it solved is there for the next process
            disk.save(self._motion_memo)
        return built

    def motion_memo_report(self) -> str:
        """One line on the build memo's disk copy (for ``--verbose``), ``""`` before the
        first timeline."""
        disk = self._disk_memo
        if disk is None:
            return ""
        if disk.path is None:
            return "motion memo: off (SIGNTRANS_NO_CACHE, or no cache folder to put it in)"
        return (f"motion memo {disk.path}: {disk.loaded} placements and vias loaded, "
                f"{disk.written} written")

    def _open_disk_memo(self):
        """The build memo's disk copy for this avatar, loaded into the memo at the first
        timeline, so that a new process starts warm (``SIGNTRANS_NO_CACHE=1``: none)."""
        if self._disk_memo is None:
            from .motion.memofile import DiskMemo

            self._disk_memo = DiskMemo(self.model.skeleton, self.sites)
            self._disk_memo.load(self._motion_memo)
        return self._disk_memo

    def timelines(self, items: Iterable[PlanItem]) -> Iterator:
        """The timeline of a plan sentence by sentence, each going on from where the one
        before ended (its ``offset`` is where it starts in the text), so that a long text
        needs memory for one sentence's keys, not for all of them. ``items`` may be a stream
        (the planner's): a sentence is built once the next one begins, and given out once
        the next one is built (the face may begin its next sentence during its closing pause).

        Together the pieces are the one-piece :meth:`timeline` of the plan (its keys, times
        and cues; ``Timeline.build``): a piece ends only where the motion stops, after a
        sentence's closing pause; a sentence without one is built with the next."""
        from itertools import groupby

        pending: list[PlanItem] = []
        start = None
        built = None  # a piece is given out once the next one is built (_join)
        for _, sentence in groupby(items, key=lambda item: item.sentence):
            sentence = list(sentence)
            # a sentence that opens with punctuation (a bracket, a quote) has it joined to
            # the words before it (Timeline.words): then it is built with them
            if pending and pending[-1].kind == "pause" and sentence[0].kind != "pause":
                piece = self.timeline(pending, start=start, final=False)
                # a pause of no length is no stop: then the next sentence joins this one
                if piece.end.stop:
                    if built is not None:
                        yield self._join(built, piece)
                    built, start, pending = piece, piece.end, []
            pending.extend(sentence)
        if pending or start is None:
            piece = self.timeline(pending, start=start, final=True)
            if built is not None:
                yield self._join(built, piece)
            yield piece

    def _join(self, piece, following):
        """``piece`` with the non-manual curves of ``following`` that begin before it does
        (the brows rising into a question during the pause before it)."""
        if piece.nonmanual is not None and following.nonmanual is not None:
            piece.nonmanual.join_next(following.nonmanual, piece.duration,
                                      self.model.skeleton)
        return piece

    # -- timeline → frames → sink ------------------------------------------------------------
    def renderer(self, settings: RenderSettings, timeline=None):
        """A renderer for these settings, reused while they stay the same; its camera is
        :meth:`camera`'s for ``timeline`` (without one, the framing for any signing)."""
        key = (settings.width, settings.height, settings.camera, settings.azimuth,
               settings.elevation, settings.distance, settings.framing, settings.background,
               settings.transparent, settings.samples, settings.shadows)
        if self._renderer is not None and self._renderer_key == key:
            # the last output's camera was fitted to its own signing
            self._renderer.camera = self.camera(settings, timeline)
            return self._renderer
        self.close()
        from .render import Renderer

        self._renderer = Renderer(
            self.model,
            settings.width,
            settings.height,
            camera=self.camera(settings, timeline),
            samples=settings.samples,
            background=settings.background,
            transparent=settings.transparent,
            shadows=settings.shadows,
        )
        self._renderer_key = key
        return self._renderer

    def camera(self, settings: RenderSettings, timeline=None):
        """The camera of ``settings``. With the ``signing`` framing (the default) and no
        ``distance``, it is fitted to ``timeline``: to where its arms (to every fingertip
        vertex) and head go at the frames that ``settings.fps`` renders, seen from this very
        angle, so that no fingertip leaves the picture and the signer is as large as that
        allows; one camera for the whole output (it never zooms during a clip)."""
        from .render.camera import Camera

        kwargs = dict(aspect=settings.width / settings.height, azimuth=settings.azimuth,
                      elevation=settings.elevation, distance=settings.distance,
                      framing=settings.framing)
        if timeline is None:
            return Camera.preset(settings.camera, self.model, **kwargs)
        return Camera.for_timeline(settings.camera, self.model, timeline, settings.fps, **kwargs)

    def render_timeline(
        self,
        timeline,
        target: str | os.PathLike[str],
        settings: RenderSettings,
        *,
        progress: Progress | None = None,
        stdout=None,
    ) -> RenderResult:
        """Render ``timeline`` into ``target`` (a path whose extension picks the format, or
        ``"-"`` for a raw stream on ``stdout``)."""
        from .character.kinematics import pose_transforms
        from .output import open_sink

        settings.validate()
        if os.fspath(target) == "-":
            stdout = stdout_stream(stdout)
        renderer = self.renderer(settings, timeline)
        times = timeline.frame_times(settings.fps)
        n = len(times)
        skeleton = self.model.skeleton
        pacer = None
        if os.fspath(target) == "-" and _wants_realtime(settings.realtime, stdout):
            pacer = RealTimePacer(settings.fps, clock=self.clock)
        sink = open_sink(
            os.fspath(target) if target != "-" else "-",
            fps=settings.fps,
            width=settings.width,
            height=settings.height,
            alpha=settings.transparent,
            stream_format=settings.stream_format,
            stdout=stdout,
        )
        with sink:
            # Times → poses → bone transforms in chunks: vectorised, but bounded in memory for
            # any length of text (a whole timeline's poses are ~0.2 GB per hour of signing).
            chunk = 64
            done = 0
            frame = None
            repeated = 0
            for start in range(0, n, chunk):
                poses = timeline.poses_at(times[start:start + chunk])
                transforms = pose_transforms(skeleton, poses)
                for t in transforms:
                    if pacer is not None and frame is not None and pacer.late(done):
                        repeated += 1  # behind real time: the player gets the last frame again
                    else:
                        frame = renderer.render(t)
                    sink.write(frame)
                    if pacer is not None and done == 0:
                        pacer.start()
                    done += 1
                    if progress:
                        progress(done, n)
        info = renderer.gl_info
        return RenderResult(os.fspath(target), n, timeline.duration, settings.fps,
                            repeated=repeated,
                            device=f"{info['GL_RENDERER']}, {info['device']}")

    def render_still(
        self, timeline, t: float, target: str | os.PathLike[str], settings: RenderSettings
    ) -> None:
        """One image of the signing at time ``t`` (seconds), for quick looks: framed as the
        video of ``timeline`` is (:meth:`camera`), so the still is that video's frame."""
        import numpy as np

        from .character.kinematics import pose_transforms
        from .output import write_still

        settings.validate()
        if not (0.0 <= t <= timeline.duration):
            raise OptionError(f"--still {t:g}: must be between 0 and {timeline.duration:.2f} s")
        pose = np.asarray(timeline.pose_at(t))
        frame = self.renderer(settings, timeline).render(
            pose_transforms(self.model.skeleton, pose))
        write_still(frame, target)

    def translate(
        self,
        text: str,
        target: str | os.PathLike[str],
        settings: RenderSettings | None = None,
        *,
        subtitles: str | os.PathLike[str] | None = None,
        progress: Progress | None = None,
        stdout=None,
    ) -> RenderResult:
        """Text → a video (or image sequence, GIF, stream) at ``target``."""
        settings = settings or RenderSettings()
        items = self.plan(text)
        timeline = self.timeline(items)
        result = self.render_timeline(timeline, target, settings, progress=progress, stdout=stdout)
        if subtitles:  # side outputs after the main one, as the CLI does
            write_subtitles(timeline, subtitles)
        result.plan = items
        return result

    def close(self) -> None:
        """Release the GL renderer (idempotent)."""
        if self._renderer is not None:
            self._renderer.release()
            self._renderer = None
            self._renderer_key = None

    def __enter__(self) -> Pipeline:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


#: Plan item kinds that produce no signing.
_UNSIGNED = ("dropped", "skipped", "pause")


def require_signable(items: Iterable[PlanItem]) -> None:
    """TextError unless the plan signs something; the message says what was skipped and why
    (an emoji, a script without letters to fingerspell) or that the text was empty."""
    items = list(items)
    if any(i.kind not in _UNSIGNED for i in items):
        return
    if not items:
        raise TextError("nothing to sign: the text holds only invisible or control characters")
    skipped = [i.note or i.surface for i in items if i.kind == "skipped"]
    why = f" (skipped: {'; '.join(skipped[:5])}{' …' if len(skipped) > 5 else ''})" if skipped else ""
    raise TextError(f"nothing to sign in the text{why}")


def check_subtitles_path(path: str | os.PathLike[str]) -> None:
    """OptionError unless ``path`` ends in .srt or .vtt; OutputError if it cannot be created."""
    if Path(path).suffix.lower() not in (".srt", ".vtt"):
        raise OptionError(f"--subtitles {os.fspath(path)!r}: use a .srt or .vtt file name")
    check_side_output(path, "--subtitles")


def check_animation_path(path: str | os.PathLike[str]) -> None:
    """OptionError unless ``path`` names a Cal3D animation (.xaf / .caf), OutputError unless it
    can be created: checked before the render, as the animation is written after it."""
    from .character.cal3d import BINARY_MAGIC, XML_MAGIC

    text = os.fspath(path)
    kinds = (XML_MAGIC["animation"], BINARY_MAGIC["animation"][:3].decode())
    if text[-3:].upper() not in kinds:
        raise OptionError(f"{text}: a Cal3D animation file must end in "
                          f".{kinds[0].lower()} (XML) or .{kinds[1].lower()} (binary)")
    check_side_output(path, "--export-xaf")


def write_subtitles(timeline, path: str | os.PathLike[str]) -> None:
    """The timeline's word cues as SRT or WebVTT, chosen by the extension."""
    from .output import subtitles

    ext = Path(path).suffix.lower()
    if ext == ".srt":
        subtitles.write_srt(timeline.words, path)
    elif ext == ".vtt":
        subtitles.write_vtt(timeline.words, path)
    else:
        raise OptionError(f"--subtitles {os.fspath(path)!r}: use a .srt or .vtt file name")
