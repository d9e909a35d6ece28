"""The command line: the only module that parses arguments, prints and picks exit codes.

Exit codes, the same for the same mistake whatever the command:

* 0: success (warnings, such as text that does not look like Czech, do not change it);
* 1: bad input or a failed item: a text with nothing to sign (also for ``--gloss`` and
  ``--json``, which still print the plan), a file or lexicon that is missing or malformed, an
  output folder that is missing or not writable, a failed render, any failed batch item;
* 2: usage: an unknown option, a bad option value, a missing argument, or an output name or
  option combination that can never work (``-o a.avi``, ``--transparent`` with ``.mp4``,
  ``--still`` with a video name, ``--subtitles a.txt``);
* 130, 128 + N: interrupted by Ctrl-C, stopped by signal N.

Errors are one ``Error: …`` line on stderr, never a traceback (``-v`` shows one for internal
errors, which are bugs).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

from . import __version__
from .errors import OptionError, OutputError, SigntransError, TextError

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2
COMMANDS = ("batch", "lexicon", "player", "pose", "preview")

#: Largest text read from stdin or a batch file line set; bigger input is refused up front.
MAX_TEXT_BYTES = 64 * 1024 * 1024


class UsageError(Exception):
    """A usage error found while parsing arguments (exit code 2)."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one ``Error:`` line and exit code 2."""

    def error(self, message: str):  # noqa: D401 - argparse API
        raise UsageError(f"{message} (see '{self.prog} --help')")


EPILOG_MAIN = """\
examples:
  signtrans "Jedu do Jihlavy" -o out.mp4          one sentence to a video
  signtrans "Dobrý den" -o - | mpv -              stream into a video player
  signtrans --gloss "Jmenuji se Jan Novák."       print the plan, render nothing
  echo "Ahoj" | signtrans -o ahoj.gif             text from stdin, an animated GIF
  signtrans "Ahoj" -o frames/%04d.png --transparent
  signtrans batch texts.txt -o videos/ -j 2       one video per line

other commands:
  signtrans batch FILE... -o DIR      many texts, one video each (resumable, parallel)
  signtrans lexicon check [DIR]       validate a lexicon
  signtrans lexicon coverage FILE     what share of a text is signed / fingerspelled
  signtrans lexicon list [--json]     the vocabulary: gloss, lemmas, source, confidence
  signtrans lexicon sheet -o S.png    contact sheet of every handshape, letter and sign
  signtrans lexicon import-fsw SRC -o DIR  SignWriting (SPML, TSV, …) into a lexicon
  signtrans lexicon import-pose CLIP.pose --gloss G -o DIR  a recording into a lexicon
  signtrans pose ...                  pose the avatar, print keyframe XML, render a still
  signtrans preview FILE.xml -o C.gif play one sign file on its own
  signtrans player OUT.glb -o DIR/    a web page that plays a glTF export (offline)

output formats by extension: .mp4 .webm .mkv .mov (video), .gif, .png/.jpg/.tif/.exr
sequences (with %04d or a directory ending in /), '-' for a y4m/matroska stream on stdout,
.glb/.gltf for the avatar and its signing as glTF 2.0 (Blender, three.js, game engines).
exit codes: 0 success; 1 bad input or a failed item (a text with nothing to sign, also with
--gloss/--json; a missing file or folder); 2 usage error (unknown option, bad value, an output
name or option combination that cannot work, e.g. --transparent with .mp4).
"""


def _add_translate_options(p: argparse.ArgumentParser, *, stream: bool = True) -> None:
    g = p.add_argument_group("translation")
    g.add_argument("--mode", choices=("simplified", "signed"), default="simplified",
                   help="simplified (default) drops function words ČZJ does not sign; "
                        "signed = signed Czech, every word in order")
    g.add_argument("--spell", choices=("lemma", "surface"), default="lemma",
                   help="fingerspell a word's base form (default) or the word as written")
    g.add_argument("--speed", type=float, default=1.0, help="signing speed factor (default 1.0)")
    g.add_argument("--left-handed", action="store_true", help="sign with the left hand dominant")
    g.add_argument("--no-mouthing", dest="mouthing", action="store_false",
                   help="keep the jaw and lips neutral (no mouthed words; eyes, brows, head and "
                        "body still move)")
    g.add_argument("--alphabet", choices=("one-handed", "two-handed"), default="one-handed",
                   help="fingerspell with the Czech one-handed (default) or two-handed alphabet")
    g.add_argument("--lexicon", metavar="DIR", help="use this lexicon folder instead of the bundled one")
    g.add_argument("--model", metavar="CFG", help="use this Cal3D avatar (.cfg) instead of the bundled one")
    r = p.add_argument_group("rendering")
    r.add_argument("--size", help="WIDTHxHEIGHT (default 1280x720; for '-o -' 640x360, "
                                  "which keeps up with real time on two CPU cores)")
    r.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    r.add_argument("--camera", default="front",
                   help="front (default), three-quarter-left, three-quarter-right, side")
    r.add_argument("--azimuth", type=float, help="camera azimuth in degrees (0 = front, + = to the avatar's left)")
    r.add_argument("--elevation", type=float, help="camera elevation in degrees")
    r.add_argument("--distance", type=float, help="camera distance in metres")
    r.add_argument("--framing", help="signing (default), face, hands, full")
    r.add_argument("--background", default="#d9dde3", help="background colour, #rrggbb")
    r.add_argument("--transparent", action="store_true",
                   help="transparent background (PNG/TIFF/EXR sequences, WebM, MOV)")
    r.add_argument("--samples", type=int, default=4, help="anti-aliasing samples: 0, 2, 4 (default) or 8")
    r.add_argument("--no-shadows", action="store_true", help="switch the soft hand shadows off")
    if not stream:  # batch writes files only: a stream format would mean nothing there
        return
    r.add_argument("--stream-format", choices=("y4m", "matroska"),
                   help="format of '-o -' (default y4m; matroska keeps transparency)")
    r.add_argument("--every-frame", action="store_true",
                   help="with '-o -': render every frame even when slower than real time "
                        "(by default a pipe gets the last frame again, so a player never waits)")


def _add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.add_argument("-v", "--verbose", action="store_true", help="more detail on stderr")


def _main_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="signtrans",
        description="Translate Czech text into sign language and render a 3-D avatar signing it.",
        epilog=EPILOG_MAIN,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("text", nargs="*", help="the Czech text (read from stdin when none is given)")
    p.add_argument("-o", "--output", metavar="PATH", help="where to write the video or images; '-' = stdout")
    p.add_argument("--gloss", action="store_true", help="print the plan as glosses and render nothing")
    p.add_argument("--json", action="store_true", help="print the plan (and gloss track) as JSON and render nothing")
    p.add_argument("--subtitles", metavar="FILE", help="also write the word timings as .srt or .vtt")
    p.add_argument("--still", type=float, metavar="SECONDS",
                   help="write one image of the signing at this time instead of a video")
    p.add_argument("--export-xaf", metavar="FILE", help="also write the motion as a Cal3D animation (.xaf)")
    p.add_argument("--export-gltf", metavar="FILE",
                   help="also write the avatar and the motion as glTF 2.0 (.glb or .gltf)")
    p.add_argument("--version", action="version", version=f"signtrans {__version__}")
    _add_translate_options(p)
    _add_common(p)
    return p


def _batch_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="signtrans batch",
        description="Translate many texts: one video per line (or per file with --per-file).",
        epilog="""\
examples:
  signtrans batch texts.txt -o videos/
  signtrans batch a.txt b.txt -o out/ --per-file -j 2 --format webm

Each line's video is named by its first words and a hash of its text and settings
(DIR/texts-dobry-den-3f9a1c2e07.mp4), so a changed line is redone, an inserted line leaves the
others alone, and a killed or interrupted batch resumes where it stopped: an output is skipped
when the manifest recorded it finished and it is still there, unchanged in size. The manifest
(DIR/manifest.jsonl) gets one JSON line per item: key, text_hash, input, output, status
(finished, skipped, failed, interrupted) and error. Ctrl-C starts nothing new and discards the
items in flight (exit 130). Exit status 1 if any item failed. See docs/batch.md.""",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("files", nargs="+", metavar="FILE", help="text files (UTF-8)")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")
    p.add_argument("--per-file", action="store_true", help="one video per file instead of per line")
    p.add_argument("-j", "--jobs", type=int, default=1, help="parallel workers, each with its own GL context")
    p.add_argument("--format", default="mp4", help="output extension: mp4 (default), webm, mkv, mov, gif")
    p.add_argument("--manifest", metavar="PATH", help="manifest file (default DIR/manifest.jsonl)")
    p.add_argument("--subtitles", choices=("srt", "vtt"), help="also write a subtitle file per item")
    _add_cluster_option(p)
    _add_translate_options(p, stream=False)
    _add_common(p)
    return p


def _add_cluster_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--cluster", metavar="ADDRESS",
                   help="run the items on a Dask cluster: tcp://SCHEDULER:8786, or local:N "
                        "for N workers on this machine (pip install 'signtrans[cluster]'; "
                        "workers need EGL; see docs/batch.md)")


def _cluster_message(args):
    """What to tell about the cluster once connected: its workers and dashboard."""
    if args.quiet or not args.cluster:
        return None

    def tell(info) -> None:
        dashboard = f", dashboard {info.dashboard}" if info.dashboard else ""
        print(f"cluster {info.address}: {info.workers} workers{dashboard}", file=sys.stderr)

    return tell


def _lexicon_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="signtrans lexicon", description="Work on a sign lexicon.")
    sub = p.add_subparsers(dest="action", metavar="ACTION", parser_class=_Parser)
    sub.required = True
    c = sub.add_parser("check", help="validate a lexicon; exit 1 if it has problems")
    c.add_argument("directory", nargs="?", metavar="DIR", help="lexicon folder (default: the bundled one)")
    c.add_argument("-q", "--quiet", action="store_true")
    cov = sub.add_parser("coverage", help="shares of words signed, fingerspelled and dropped")
    cov.add_argument("file", metavar="FILE", help="plain UTF-8 text or CoNLL-U (.conllu)")
    cov.add_argument("--lexicon", metavar="DIR")
    cov.add_argument("--mode", choices=("simplified", "signed"), default="simplified")
    cov.add_argument("--top", type=int, default=30, help="how many frequent fingerspelled lemmas to list")
    cov.add_argument("--json", action="store_true", help="print the report as JSON")
    ls = sub.add_parser("list", help="the vocabulary: every entry's gloss, lemmas, source and "
                                     "confidence",
                        description="List the lexicon's entries: gloss, kind, confidence "
                                    "(H/M/L), lemmas and where the form comes from.")
    ls.add_argument("--lexicon", metavar="DIR", help="lexicon folder (default: the bundled one)")
    ls.add_argument("--kind", action="append", choices=("sign", "compound", "number", "letter"),
                    help="only entries of this kind (repeatable; default: all)")
    ls.add_argument("--json", action="store_true", help="print a JSON list instead of a table")
    im = sub.add_parser(
        "import-fsw", help="import SignWriting signs (SPML, TSV/CSV/JSON Lines of FSW or SWU)",
        description="Import SignWriting signs into a lexicon folder: keyframe files, the "
                    "handshapes they use and index lines (docs/signwriting.md). A problem "
                    "with one sign is one line naming it; the others are still imported. "
                    "Exit 1 if any failed.")
    im.add_argument("sources", nargs="+", metavar="SOURCE",
                    help=".spml/.xml (SignPuddle export), .tsv, .csv, .jsonl or .json")
    im.add_argument("-o", "--output", required=True, metavar="LEXDIR",
                    help="lexicon folder to write (created if missing; an existing one is "
                         "merged into)")
    im.add_argument("--source", metavar="TEXT", dest="source_label",
                    help="where the signs come from, for each file's source= (default: the "
                         "SPML puddle, else the file name)")
    im.add_argument("--license", metavar="TEXT",
                    help="licence of the signs, for each file's license= (default: CC BY-SA "
                         "3.0 for SPML, else none)")
    im.add_argument("--format", choices=("spml", "tsv", "csv", "jsonl", "json"),
                    help="source format (default: by the file's suffix)")
    im.add_argument("-q", "--quiet", action="store_true", help="print only the problems")
    ip = sub.add_parser(
        "import-pose", help="import signs from recordings (.pose landmark clips, or videos "
                            "with the capture extra)",
        description="Retarget MediaPipe Holistic recordings (.pose, pose-format) onto the "
                    "avatar and write each as a sign into a lexicon folder "
                    "(docs/pose-import.md). A clip that fails is one line naming it; nothing "
                    "is written for it. Exit 1 if any failed.")
    ip.add_argument("clips", nargs="+", metavar="CLIP",
                    help=".pose files, or .mp4/.webm/.mov videos (MediaPipe Holistic runs on "
                         "them first: pip install 'signtrans[capture]'), one sign each")
    ip.add_argument("--gloss", action="append", required=True, metavar="G",
                    help="the sign's gloss, once per clip in order")
    ip.add_argument("-o", "--output", required=True, metavar="LEXDIR",
                    help="lexicon folder to write (created if missing; merged into)")
    ip.add_argument("--source", metavar="TEXT", dest="source_label",
                    help="where the recordings come from, for each file's source=")
    ip.add_argument("--license", metavar="TEXT", help="licence of the recordings (license=)")
    ip.add_argument("-q", "--quiet", action="store_true", help="print only the problems")
    sh = sub.add_parser("sheet", help="contact sheet of every handshape, letter and sign")
    sh.add_argument("-o", "--output", required=True, metavar="PNG")
    sh.add_argument("--lexicon", metavar="DIR")
    sh.add_argument("--model", metavar="CFG")
    sh.add_argument("--only", choices=("handshapes", "letters", "letters-two-handed", "numbers",
                                       "signs", "imported"),
                    help="only one group of entries; 'imported': each sign imported from "
                         "SignWriting as its SignWriting picture beside the avatar's frames")
    sh.add_argument("--gloss", action="append", metavar="GLOSS",
                    help="with --only imported: only these entries, in this order (repeat)")
    return p


# -- helpers ----------------------------------------------------------------------------------
class ProgressBar:
    """A one-line progress bar on stderr, drawn only when stderr is a terminal."""

    def __init__(self, label: str, enabled: bool) -> None:
        self.label = label
        self.enabled = enabled and sys.stderr.isatty()
        self._last = 0.0
        self._open = False  # a bar is drawn and not yet ended by a newline

    def __call__(self, done: int, total: int, video_s: float | None = None,
                 eta_s: float | None = None) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if done < total and now - self._last < 0.1:
            return
        self._last = now
        width = 30
        filled = int(width * done / max(total, 1))
        sys.stderr.write(f"\r{self.label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}"
                         + _progress_extra(video_s, eta_s if done < total else None))
        self._open = done < total
        if done >= total:
            sys.stderr.write("\n")
        sys.stderr.flush()

    def end(self) -> None:
        """End a bar that was cut short (Ctrl-C), so that the next message starts a line."""
        if self._open:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self._open = False


def _progress_extra(video_s: float | None, eta_s: float | None) -> str:
    """A batch's seconds of video so far and the time it expects to need for the rest."""
    out = f", {video_s:.0f} s of video" if video_s is not None else ""
    if eta_s is not None:
        m, sec = divmod(int(eta_s + 0.5), 60)
        out += f", about {m} min {sec:02d} s left" if m else f", about {sec} s left"
    # Erases what a longer earlier line left at its end.
    return out + "\x1b[K" if out else out


def _read_text(args) -> str:
    if args.text:
        text = " ".join(args.text)
        try:
            # Python hands undecodable argv bytes over as lone surrogates; they would be
            # printed back as raw bytes. Refuse them as stdin's invalid UTF-8 is refused.
            text.encode("utf-8")
        except UnicodeEncodeError as e:
            raise TextError(f"text argument: not UTF-8 text (character {e.start})") from None
        return text
    if sys.stdin is None or sys.stdin.isatty():
        raise UsageError("no text given: pass it as arguments or on stdin (see 'signtrans --help')")
    data = sys.stdin.buffer.read(MAX_TEXT_BYTES + 1)
    if len(data) > MAX_TEXT_BYTES:
        raise TextError(f"stdin: text is larger than {MAX_TEXT_BYTES // (1024 * 1024)} MB")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise TextError(f"stdin: not UTF-8 text (byte {e.start})") from None


def _settings(args, output: str | None = None):
    from .pipeline import RenderSettings, parse_size

    stream_format = getattr(args, "stream_format", None)
    if stream_format is not None and output != "-":
        raise OptionError(f"--stream-format {stream_format}: only for '-o -' (stdout); a "
                          "file's format comes from its extension")
    every_frame = getattr(args, "every_frame", False)
    if every_frame and output != "-":
        raise OptionError("--every-frame: only for '-o -' (stdout); a file always gets "
                          "every frame")
    width, height = parse_size(args.size or _default_size(output))
    s = RenderSettings(
        width=width, height=height, fps=args.fps, camera=args.camera, azimuth=args.azimuth,
        elevation=args.elevation, distance=args.distance, framing=args.framing,
        background=args.background, transparent=args.transparent, samples=args.samples,
        shadows=not args.no_shadows, stream_format=stream_format or "y4m",
        realtime=False if every_frame else None,
    )
    s.validate()
    return s


def _default_size(output: str | None) -> str:
    """A live stream's default is smaller: at 1280x720 a two-core machine without a GPU
    renders fewer than 25 frames a second and the player would wait (issue 16)."""
    return STREAM_SIZE if output == "-" else "1280x720"


#: The default ``--size`` of ``-o -``.
STREAM_SIZE = "640x360"


def _options(args):
    from .pipeline import TranslateOptions

    o = TranslateOptions(mode=args.mode, spell=args.spell, speed=args.speed,
                         left_handed=args.left_handed, mouthing=args.mouthing,
                         alphabet=args.alphabet)
    o.validate()
    return o


def _pipeline(args):
    from .pipeline import Pipeline

    return Pipeline(args.lexicon, args.model, _options(args))


def _log(args, message: str) -> None:
    if getattr(args, "verbose", False):
        print(message, file=sys.stderr)


# -- commands ---------------------------------------------------------------------------------
def _cmd_translate(argv: list[str]) -> int:
    args = _main_parser().parse_args(argv)
    printing = args.gloss or args.json
    if not printing and _is_gltf_name(args.output):
        return _translate_to_gltf(args)
    if not printing and not args.output:
        raise UsageError("-o/--output is required (or use --gloss / --json to print the plan)")
    settings = None
    if not printing:
        from .pipeline import check_animation_path, check_subtitles_path, check_target

        # Every option and target is checked before the text is read or anything rendered,
        # so a mistake costs nothing and leaves no partial outputs.
        settings = _settings(args, args.output)
        check_target(args.output, settings, still=args.still is not None)
        if args.subtitles:
            check_subtitles_path(args.subtitles)
        if args.export_xaf:
            check_animation_path(args.export_xaf)
        if args.export_gltf:
            from .output.gltf import check_gltf_path

            check_gltf_path(args.export_gltf)
    elif args.still is not None or args.subtitles or args.export_xaf or args.export_gltf:
        raise UsageError("--still, --subtitles, --export-xaf and --export-gltf need a render "
                         "(-o), not --gloss / --json")
    text = _read_text(args)
    if not text.strip():
        raise TextError("nothing to sign: the text is empty")
    _warn_if_not_czech(text)
    pipe = _pipeline(args)
    if printing:
        if sys.stdout is None:
            raise OutputError("standard output is closed; nowhere to print the plan")
        from .pipeline import require_signable

        if args.gloss and not args.json:
            return _print_gloss(pipe, text)
        code = _print_json(pipe, text, args.mode)
        _log_motion_memo(args, pipe)
        return code
    from .pipeline import require_signable

    t0 = time.monotonic()
    with pipe:
        items = pipe.plan(text)
        require_signable(items)
        timeline = pipe.timeline(items)
        if args.still is not None:
            pipe.render_still(timeline, args.still, args.output, settings)
            result = None
        else:
            bar = ProgressBar("frames", enabled=not args.quiet and args.output != "-")
            result = pipe.render_timeline(timeline, args.output, settings, progress=bar)
        # Side outputs only after the main one is complete: a failed render leaves none.
        if args.subtitles:
            from .pipeline import write_subtitles

            write_subtitles(timeline, args.subtitles)
        if args.export_xaf:
            from .motion import export_xaf

            export_xaf(timeline, pipe.model.skeleton, args.export_xaf, fps=settings.fps,
                       model=pipe.model)
        if args.export_gltf:
            _write_gltf(pipe, timeline, args.export_gltf, settings)
    if result is None:
        _log(args, f"wrote {args.output}")
    else:
        _log(args, f"wrote {result.output}: {result.frames} frames, {result.duration:.2f} s of "
                   f"signing in {time.monotonic() - t0:.2f} s")
        _log(args, f"rendered on {result.device}"
                   + (f"; {result.repeated} frames repeated to keep real time"
                      if result.repeated else ""))
    _log_motion_memo(args, pipe)
    return EXIT_OK


def _log_motion_memo(args, pipe) -> None:
    """``--verbose``: what the timeline build memo on disk gave and took (motion/memofile.py)."""
    report = pipe.motion_memo_report()
    if report:
        _log(args, report)


# -- glTF (output kind .glb/.gltf, --export-gltf) and the web player ----------------------------
def _is_gltf_name(path) -> bool:
    from pathlib import Path

    return bool(path) and path != "-" and Path(path).suffix.lower() in (".glb", ".gltf")


def _write_gltf(pipe, timeline, path: str, settings) -> None:
    """The avatar and ``timeline`` as glTF at ``path``, with the camera ``settings`` name."""
    from .output.gltf import export_gltf

    # the render's camera, framed for this signing (Pipeline.camera)
    camera = pipe.camera(settings, timeline)
    export_gltf(timeline, pipe.model, path, camera=camera, aspect=settings.width / settings.height,
                fps=settings.fps)


def _translate_to_gltf(args) -> int:
    """``-o out.glb`` / ``-o out.gltf``: the avatar and its signing as a glTF asset, no
    render. The camera options still apply (the asset carries the render's camera)."""
    from .output.gltf import check_gltf_path
    from .pipeline import require_signable

    if args.still is not None:
        raise UsageError(f"--still writes an image; {args.output!r} is a glTF file")
    if args.transparent:
        raise UsageError("--transparent is for images and videos; a glTF asset has no "
                         "background")
    if args.export_gltf:
        raise UsageError("--export-gltf goes with a video or images; -o already names a glTF "
                         "file")
    settings = _settings(args, "out.png")
    check_gltf_path(args.output, "-o")
    if args.subtitles:
        from .pipeline import check_subtitles_path

        check_subtitles_path(args.subtitles)
    if args.export_xaf:
        from .pipeline import check_animation_path

        check_animation_path(args.export_xaf)
    text = _read_text(args)
    if not text.strip():
        raise TextError("nothing to sign: the text is empty")
    _warn_if_not_czech(text)
    with _pipeline(args) as pipe:
        items = pipe.plan(text)
        require_signable(items)
        timeline = pipe.timeline(items)
        _write_gltf(pipe, timeline, args.output, settings)
        if args.subtitles:
            from .pipeline import write_subtitles

            write_subtitles(timeline, args.subtitles)
        if args.export_xaf:
            from .motion import export_xaf

            export_xaf(timeline, pipe.model.skeleton, args.export_xaf, fps=settings.fps,
                       model=pipe.model)
    _log(args, f"wrote {args.output}: {timeline.duration:.2f} s of signing")
    _log_motion_memo(args, pipe)
    return EXIT_OK


def _player_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="signtrans player",
        description="Write a self-contained web page that plays a glTF export of signtrans in "
                    "the browser: play/pause, speed, replay of one sign, an orbiting camera, "
                    "captions. It works opened from the disk (file://) or from any static host, "
                    "with no network request.",
        epilog="examples:\n"
               "  signtrans \"Jedu do Jihlavy\" -o jedu.glb && signtrans player jedu.glb -o jedu/\n"
               "  signtrans player jedu.glb -o site/jedu --title \"Jedu do Jihlavy\"",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("asset", metavar="ASSET.glb", help="a .glb (or .gltf) that signtrans wrote")
    p.add_argument("-o", "--output", metavar="DIR", required=True,
                   help="the folder to write (created; a player folder written before is "
                        "replaced)")
    p.add_argument("--title", help="the page's title (default: the signed words)")
    p.add_argument("--background", default="#d9dde3", help="background colour, #rrggbb")
    _add_common(p)
    return p


def _cmd_player(argv: list[str]) -> int:
    args = _player_parser().parse_args(argv)
    from .player import write_player
    from .render.renderer import parse_background

    try:
        parse_background(args.background)
    except OptionError:
        raise OptionError(f"--background {args.background!r}: use a colour like '#d9dde3' "
                          "(#rrggbb or #rgb)") from None
    result = write_player(args.asset, args.output, title=args.title, background=args.background)
    _log(args, f"wrote {result.path}/: {len(result.files)} files, "
               f"{result.bytes / 1e6:.2f} MB; open {result.path / 'index.html'}")
    return EXIT_OK


def _warn_if_not_czech(text: str) -> None:
    """Say so when the text is probably not Czech: it is still translated (a Czech text may
    quote English), but every word without a sign comes out fingerspelled."""
    from .text.language import probably_not_czech

    share = probably_not_czech(text)
    if share is not None:
        print(f"Warning: the text does not look like Czech ({share.known} of {share.sampled} "
              "common words known to the Czech dictionary); signtrans translates Czech, so "
              "words it has no sign for are fingerspelled letter by letter", file=sys.stderr)
def _item_json(pipe, item) -> dict:
    """A plan item's JSON, with ``"form"``: whether a sign's form is ``sourced`` (a real
    sign, from a dictionary) or ``provisional`` (a placeholder), design §3.1."""
    doc = item.to_json()
    if item.kind in ("sign", "compound", "number"):
        forms = {pipe.lexicon.provenance(c) for c in (
            (item.gloss,) if item.gloss in pipe.lexicon.entries else item.clips)}
        doc["form"] = "sourced" if forms == {"sourced"} else "provisional"
    return doc


def _print_json(pipe, text: str, mode: str) -> int:
    """Print the plan and its timing as one JSON document, planned and timed sentence by
    sentence (``Pipeline.timelines``): a book-sized text needs the keys of one sentence at a
    time, and only the small plan and cue records of the whole. Nothing is printed before
    every sentence is timed, so a sign that fails leaves no half document."""
    from dataclasses import replace

    from .pipeline import require_signable

    plan: list[dict] = []
    timed: dict[str, list] = {"glosses": [], "words": [], "nonmanual": [], "mouthing": [],
                              "blinks": []}
    signable = False
    unsigned: list = []  # the first items, while none is signable: the error names them
    face = False
    duration = 0.0

    def planned():
        nonlocal signable
        for item in pipe.planner.plan(text):
            plan.append(_item_json(pipe, item))
            if not signable:
                signable = item.kind not in ("dropped", "skipped", "pause")
                # enough for require_signable's message: it names the first five skipped
                if not unsigned or (item.kind == "skipped" and len(unsigned) < 7):
                    unsigned.append(item)
            yield item

    def shifted(cues, offset: float) -> list[dict]:
        return [replace(c, start=c.start + offset, end=c.end + offset).to_json() for c in cues]

    # The same clips, checks and errors as a render: a plan that could not be signed is not
    # printed as if it could.
    for tl in pipe.timelines(planned()):
        duration = tl.offset + tl.duration
        timed["glosses"] += shifted(tl.glosses, tl.offset)
        timed["words"] += shifted(tl.words, tl.offset)
        if tl.nonmanual is not None:
            face = True
            timed["nonmanual"] += shifted(tl.nonmanual.spans, tl.offset)
            timed["mouthing"] += shifted(tl.nonmanual.mouthing, tl.offset)
            timed["blinks"] += [round(tl.offset + float(t), 4) for t in tl.nonmanual.blinks]
    if not plan:  # a plan of skipped items is still worth printing; an empty one is not
        require_signable([])
    doc = {"text": text, "mode": mode, "alphabet": pipe.lexicon.alphabet, "plan": plan}
    if signable:
        doc["duration"] = duration
        doc["glosses"], doc["words"] = timed["glosses"], timed["words"]
        if face:
            for key in ("nonmanual", "mouthing", "blinks"):
                doc[key] = timed[key]
    print(json.dumps(doc, ensure_ascii=False, indent=2))
    # Printed, because it says what was skipped and why; but a text with nothing to sign
    # fails here as its render would (exit 1), not only when rendered.
    if not signable:
        require_signable(unsigned)
    return EXIT_OK


def _print_gloss(pipe, text: str) -> int:
    """Print the plan's glosses sentence by sentence as the planner streams them, so that a
    book-sized text needs memory for one sentence, not for its whole plan."""
    from itertools import groupby

    from .lexicon import format_gloss
    from .pipeline import require_signable

    signable = False
    unsigned: list = []  # the first items, while none is signable: the error names them
    for _, sentence in groupby(pipe.planner.plan(text), key=lambda item: item.sentence):
        sentence = list(sentence)
        if not signable:
            try:
                require_signable(sentence)
                signable = True
            except TextError:
                unsigned.extend(sentence[:8 - len(unsigned)])
        line = format_gloss(sentence, alphabet=pipe.lexicon.alphabet)
        if line:
            print(line)
    if not signable:
        # As the render of the same text would: exit 1, after the glosses that show why.
        require_signable(unsigned)
    return EXIT_OK


def _cmd_batch(argv: list[str]) -> int:
    args = _batch_parser().parse_args(argv)
    if args.jobs < 1 or args.jobs > 64:
        raise OptionError(f"-j {args.jobs}: must be between 1 and 64")
    if args.cluster is not None and args.jobs != 1:
        raise UsageError(f"-j {args.jobs} with --cluster: the cluster's workers do the work; "
                         "give one of them")
    from . import batch

    if args.cluster is not None:
        from .cluster import check_cluster

        check_cluster(args.cluster)
    from .pipeline import check_target

    settings = _settings(args)
    options = _options(args)
    # The format's limits (transparency) once for the whole batch, not once per failed item.
    fmt = args.format.lower().lstrip(".")
    if fmt in batch.FORMATS:
        check_target(os.path.join(args.output, f"*.{fmt}"), settings, folders=False)
    manifest = args.manifest or os.path.join(args.output, "manifest.jsonl")
    for name in args.files:
        if os.path.realpath(name) == os.path.realpath(manifest):
            raise UsageError(f"--manifest {manifest!r}: is the input {name}; the manifest is "
                             "appended to")
    jobs = batch.collect_jobs(args.files, args.output, per_file=args.per_file, ext=args.format,
                              subtitles=args.subtitles, settings=settings, options=options,
                              lexicon_dir=args.lexicon, model_cfg=args.model)
    bar = ProgressBar("items", enabled=not args.quiet)
    summary = batch.BatchSummary()
    try:
        batch.run_batch(
            jobs, manifest=manifest, settings=settings, options=options,
            lexicon_dir=args.lexicon, model_cfg=args.model, workers=args.jobs, progress=bar,
            summary=summary, cluster=args.cluster, on_cluster=_cluster_message(args),
            verbose=args.verbose,
        )
    except (KeyboardInterrupt, _Terminated) as e:
        import signal

        _discard_temporaries()
        bar.end()
        for rec in summary.failed:
            print(f"Error: {rec['input']}: {rec['error']}", file=sys.stderr)
        how = ("interrupted" if isinstance(e, KeyboardInterrupt)
               else f"stopped by {signal.Signals(e.signum).name}")
        print(f"Error: {how}: {_in_flight(summary)}; {_counts(summary)}, "
              f"{summary.not_started} not started; run the same command again to resume "
              f"(manifest: {manifest})", file=sys.stderr)
        return 130 if isinstance(e, KeyboardInterrupt) else 128 + e.signum
    for rec in summary.failed:
        print(f"Error: {rec['input']}: {rec['error']}", file=sys.stderr)
    if not args.quiet:
        retried = (f"; {summary.retried} retried in a fresh worker after a worker died"
                   if summary.retried else "")
        print(f"{_counts(summary)}{retried} (manifest: {manifest})", file=sys.stderr)
    return EXIT_FAILED if summary.failed else EXIT_OK


def _counts(summary) -> str:
    """The summary's counts in the manifest's status words."""
    return (f"{summary.finished} finished, {summary.skipped} skipped, "
            f"{len(summary.failed)} failed, {len(summary.interrupted)} interrupted")


def _in_flight(summary) -> str:
    """What became of the items in flight when a batch was stopped."""
    names = [rec["input"] for rec in summary.interrupted]
    if not names:
        return "no item was in flight"
    shown = ", ".join(names[:4]) + (", …" if len(names) > 4 else "")
    what = "the item" if len(names) == 1 else f"the {len(names)} items"
    return f"{what} in flight discarded, no output written ({shown})"


def _print_vocabulary(entries) -> None:
    """One aligned line per entry: gloss, kind, confidence, lemmas, source."""
    rows = [("GLOSS", "KIND", "CONF", "LEMMAS", "SOURCE")]
    rows += [(e.gloss, e.kind, e.confidence or "-", ", ".join(e.lemmas) or "-",
              e.source or "-") for e in entries]
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    lemma_width = min(40, max(len(r[3]) for r in rows))
    for r in rows:
        head = "  ".join(c.ljust(w) for c, w in zip(r[:3], widths, strict=True))
        print(f"{head}  {r[3].ljust(lemma_width)}  {r[4]}")


def _cmd_lexicon(argv: list[str]) -> int:
    args = _lexicon_parser().parse_args(argv)
    from . import paths
    from .lexicon import Lexicon

    if args.action == "check":
        directory = args.directory or paths.default_lexicon_dir()
        problems = Lexicon.load(directory, strict=False).check()
        for p in problems:
            print(str(p))
        if problems:
            print(f"{len(problems)} problem(s) in {directory}", file=sys.stderr)
            return EXIT_FAILED
        if not args.quiet:
            print(f"{directory}: no problems", file=sys.stderr)
        return EXIT_OK
    if args.action == "coverage":
        from .lexicon import coverage

        if args.top < 0:
            raise UsageError(f"--top {args.top}: must be 0 or more")
        lex = Lexicon.load(args.lexicon or paths.default_lexicon_dir())
        report = coverage(args.file, lexicon=lex, mode=args.mode)
        if report.words == 0:
            # Shares of nothing are no report; most likely the wrong file.
            raise TextError(f"{args.file}: no words to measure (the file is empty or blank)")
        if args.json:
            print(json.dumps(report.to_json(top=args.top), ensure_ascii=False, indent=2))
        else:
            print(report.format(top=args.top))
        return EXIT_OK
    if args.action == "list":
        from .authoring import VOCABULARY_KINDS, vocabulary

        lex = Lexicon.load(args.lexicon or paths.default_lexicon_dir())
        entries = vocabulary(lex, tuple(args.kind) if args.kind else VOCABULARY_KINDS)
        if args.json:
            print(json.dumps([e.to_json() for e in entries], ensure_ascii=False, indent=2))
        else:
            _print_vocabulary(entries)
        return EXIT_OK
    if args.action == "import-fsw":
        from .importers.fsw import import_fsw

        report = import_fsw(args.sources, args.output, source_label=args.source_label,
                            license=args.license, fmt=args.format)
        for p in report.problems:
            print(f"Error: {p}", file=sys.stderr)
        if not args.quiet:
            replaced = (f"; replaced {len(report.replaced)} provisional: "
                        f"{', '.join(report.replaced)}" if report.replaced else "")
            print(f"{args.output}: imported {report.imported} of {report.signs} signs as "
                  f"{len(report.entries)} entries, {len(report.problems)} problem(s)"
                  f"{replaced}", file=sys.stderr)
        return EXIT_FAILED if report.problems else EXIT_OK
    if args.action == "import-pose":
        from .importers.pose import import_pose

        if len(args.gloss) != len(args.clips):
            raise UsageError(f"give one --gloss per clip ({len(args.clips)} clips, "
                             f"{len(args.gloss)} glosses)")
        report = import_pose(args.clips, args.gloss, args.output,
                             source_label=args.source_label, license=args.license)
        for p in report.problems:
            print(f"Error: {p}", file=sys.stderr)
        if not args.quiet:
            print(f"{args.output}: imported {len(report.entries)} of {report.clips} clips, "
                  f"{len(report.problems)} problem(s)", file=sys.stderr)
        return EXIT_FAILED if report.problems else EXIT_OK
    if args.action == "sheet":
        from .authoring import contact_sheet
        from .pipeline import RenderSettings, check_target

        check_target(args.output, RenderSettings(), still=True)
        lex = Lexicon.load(args.lexicon or paths.default_lexicon_dir())
        if args.only == "imported":
            from .authoring import signwriting_sheet

            signwriting_sheet(lex, args.output, glosses=args.gloss, model_cfg=args.model)
            return EXIT_OK
        if args.gloss:
            raise UsageError("--gloss goes with --only imported")
        contact_sheet(lex, args.output, model_cfg=args.model, only=args.only)
        return EXIT_OK
    raise UsageError(f"unknown lexicon action {args.action!r}")




def _pose_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="signtrans pose",
        description="Pose the avatar from the command line, print the keyframe XML to paste "
                    "into a sign file, and optionally render a still.",
        epilog="examples:\n"
               "  signtrans pose --handshape C --hand P -o c.png\n"
               "  signtrans pose --handshape V --place fingerspelling --palm forward -o v.png\n"
               "  signtrans pose --angles PUKazovacekA:40 --angles PZapesti:20:0:-30\n"
               "  signtrans pose --from lexicon/signs/HLAVA.xml --camera side -o hlava.png\n"
               "  signtrans pose --handshape B --framing hand -o b-close.png",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--from", dest="base", metavar="FILE.xml",
                   help="start from this keyframe file's pose (its keys merged)")
    p.add_argument("--handshape", action="append", default=[], metavar="[HAND:]NAME",
                   help="a named handshape, for --hand unless prefixed P: or L:; without "
                        "--place it is shown at the fingerspelling place")
    p.add_argument("--angles", action="append", default=[], metavar="BONE:FLEX[:SPREAD[:TWIST]]",
                   help="joint angles in degrees (repeatable)")
    p.add_argument("--place", metavar="SITE", help="body site for the hand (e.g. chin)")
    p.add_argument("--hand", default="P", choices=("P", "L"),
                   help="the hand posed: P right (default) or L left, for --place, "
                        "--handshape and --framing hand")
    p.add_argument("--offset", metavar="X,Y,Z", help="metres from the site (avatar space)")
    p.add_argument("--palm", help="palm direction: forward back left right up down or X,Y,Z")
    p.add_argument("--fingers", help="finger direction, as --palm")
    p.add_argument("--time", type=float, default=300.0, help="the keyframe's time in ms")
    p.add_argument("-o", "--output", metavar="IMAGE", help="also render a still here")
    p.add_argument("--size", default="640x480", help="WIDTHxHEIGHT of the still (default 640x480)")
    p.add_argument("--camera", default="front",
                   help="front (default), three-quarter-left, three-quarter-right, side")
    p.add_argument("--framing", default="signing",
                   help="signing (default), face, hands, full, or hand (a close-up of the "
                        "posed hand)")
    p.add_argument("--azimuth", type=float,
                   help="camera azimuth in degrees (0 = front, + = to the avatar's left)")
    p.add_argument("--elevation", type=float, help="camera elevation in degrees")
    p.add_argument("--distance", type=float, help="camera distance in metres")
    p.add_argument("--lexicon", metavar="DIR", help="use this lexicon folder (handshapes, sites)")
    p.add_argument("--model", metavar="CFG", help="render this Cal3D avatar (.cfg)")
    return p


def _cmd_pose(argv: list[str]) -> int:
    """``signtrans pose``: print the keyframe XML of a pose, render a still with ``-o``."""
    from . import paths
    from .authoring import HAND_CLOSE_UP, keyframe_xml, pose_keyframe, render_pose_still
    from .lexicon import Lexicon
    from .lexicon.keyframes import read_keyframes
    from .pipeline import parse_size

    args = _pose_parser().parse_args(argv)
    if not (math.isfinite(args.time) and args.time >= 0):
        raise UsageError(f"--time {args.time:g}: milliseconds, 0 or more")
    if args.output:
        # The still's options and target before anything is printed: a bad -o must not
        # come after the XML, as if the command had half worked.
        from .pipeline import RenderSettings, check_target

        w, h = parse_size(args.size)
        # The hand close-up is this tool's own camera, not a renderer framing.
        framing = None if args.framing == HAND_CLOSE_UP else args.framing
        still = RenderSettings(width=w, height=h, camera=args.camera, framing=framing,
                               azimuth=args.azimuth, elevation=args.elevation,
                               distance=args.distance)
        still.validate()
        check_target(args.output, still, still=True)
    shapes = {}
    for spec in args.handshape:
        hand, _, name = spec.rpartition(":")
        shapes[hand or args.hand] = name
    angles = []
    for spec in args.angles:
        parts = spec.split(":")
        try:
            values = [float(v) for v in parts[1:]]
        except ValueError:
            raise UsageError(f"--angles {spec!r}: BONE:FLEX[:SPREAD[:TWIST]] in degrees") from None
        if not 1 <= len(values) <= 3 or not all(math.isfinite(v) for v in values):
            raise UsageError(f"--angles {spec!r}: BONE:FLEX[:SPREAD[:TWIST]] in degrees")
        angles.append((parts[0], *(values + [0.0] * (3 - len(values)))))
    places = []
    if args.place or args.offset:
        places.append({"hand": args.hand, "location": args.place,
                       "offset": args.offset.replace(",", " ") if args.offset else None,
                       "palm": args.palm.replace(",", " ") if args.palm else None,
                       "fingers": args.fingers.replace(",", " ") if args.fingers else None})
    lexicon = Lexicon.load(args.lexicon or paths.default_lexicon_dir())
    for name in shapes.values():
        if name not in lexicon.handshapes:
            raise OptionError(f"unknown handshape {name!r}; one of "
                              f"{', '.join(sorted(lexicon.handshapes))}")
    base = read_keyframes(args.base) if args.base else None
    clip = pose_keyframe(handshapes=shapes, angles=angles, places=places, base=base,
                         time_ms=args.time)
    sys.stdout.write(keyframe_xml(clip))
    if args.output:
        render_pose_still(clip, args.output, lexicon=lexicon, model_cfg=args.model,
                          size=parse_size(args.size), camera=args.camera,
                          framing=args.framing, azimuth=args.azimuth,
                          elevation=args.elevation, distance=args.distance,
                          hand=args.hand if args.place or args.offset else None)
    return EXIT_OK


def _cmd_preview(argv: list[str]) -> int:
    """``signtrans preview FILE.xml -o clip.gif``: play one sign file on its own."""
    from .authoring import preview_clip
    from .pipeline import RenderSettings, TranslateOptions, check_target, parse_size

    p = _Parser(prog="signtrans preview",
                   description="Play one keyframe file on its own (from rest and back).")
    p.add_argument("file", metavar="FILE.xml")
    p.add_argument("-o", "--output", required=True, metavar="PATH")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    p.add_argument("-v", "--verbose", action="store_true", help="more detail on stderr")
    _add_translate_options(p)
    args = p.parse_args(argv)
    if args.stream_format is not None and args.output != "-":
        raise OptionError(f"--stream-format {args.stream_format}: only for '-o -' (stdout); a "
                          "file's format comes from its extension")
    w, h = parse_size(args.size or _default_size(args.output))
    settings = RenderSettings(width=w, height=h, fps=args.fps, camera=args.camera,
                              azimuth=args.azimuth, elevation=args.elevation,
                              distance=args.distance, framing=args.framing,
                              background=args.background, transparent=args.transparent,
                              samples=args.samples, shadows=not args.no_shadows,
                              stream_format=args.stream_format or "y4m",
                              realtime=False if args.every_frame else None)
    if args.every_frame and args.output != "-":
        raise OptionError("--every-frame: only for '-o -' (stdout); a file always gets "
                          "every frame")
    settings.validate()
    TranslateOptions(speed=args.speed).validate()
    check_target(args.output, settings)
    preview_clip(args.file, args.output, lexicon_dir=args.lexicon, model_cfg=args.model,
                 settings=settings, speed=args.speed)
    return EXIT_OK


def _stdout_name() -> str:
    return "standard output"


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the interpreter's final flush of what could not be
    written does not print a second error."""
    try:
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - lives until the process exits
    except OSError:
        pass


def _flush_stdout() -> None:
    # Printed text sits in a buffer until exit; flush it here so that a failure (a full disk,
    # a closed pipe) is reported like any other instead of by the interpreter at exit.
    if sys.stdout is not None:
        sys.stdout.flush()


def _discard_temporaries() -> None:
    """An interrupt can land between a writer creating its temporary file and the block that
    aborts it; whatever this process still has open is removed before it exits."""
    from .fileio import discard_live_temporaries

    discard_live_temporaries()


class _Terminated(BaseException):
    """SIGTERM or SIGHUP arrived; raised in the main thread so that open outputs are aborted
    (their temporary files removed) exactly as on Ctrl-C."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


def _raise_terminated(signum, frame):
    raise _Terminated(signum)


def _catch_termination() -> dict:
    """Route SIGTERM/SIGHUP to :class:`_Terminated`; returns the handlers to restore."""
    import signal

    previous = {}
    for name in ("SIGTERM", "SIGHUP"):
        signum = getattr(signal, name, None)
        if signum is None:
            continue
        try:
            previous[signum] = signal.signal(signum, _raise_terminated)
        except (ValueError, OSError):  # not the main thread, or not allowed here
            pass
    return previous


def _reserve_standard_fds() -> None:
    """Started with descriptor 0, 1 or 2 closed (``2>&-``), the next file opened would get
    that number: C libraries would write their diagnostics into a video being written, and
    print() with ``sys.stderr`` None writes to stdout, into a ``-o -`` stream. Closed ones are
    pointed at /dev/null; a closed stderr then swallows the ``Error:`` line (the exit code
    still tells), while a closed stdin or stdout stays None, so that ``-o -`` and reading
    stdin are still refused."""
    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
        except OSError:
            try:
                null = os.open(os.devnull, os.O_RDWR)
            except OSError:
                return
            if null != fd:
                os.dup2(null, fd)
                os.close(null)
    if sys.stderr is None:
        sys.stderr = open(os.devnull, "w")  # noqa: SIM115 - lives until the process exits


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``signtrans`` console script; returns the exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    _reserve_standard_fds()
    previous = _catch_termination()
    try:
        return _main(argv)
    finally:
        import signal

        for signum, handler in previous.items():
            signal.signal(signum, handler)


def _show_library_warnings():
    """Print what the library reports on its loggers (a skipped cache, …) as ``Warning:``
    lines on stderr, for ``--verbose``: none of it changes the result. Returns a function
    that removes the handler again (``main`` may be called more than once in a process)."""
    import logging

    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("Warning: %(message)s"))
    logger = logging.getLogger("signtrans")
    logger.addHandler(handler)
    return lambda: logger.removeHandler(handler)


def _main(argv: list[str]) -> int:
    verbose = "-v" in argv or "--verbose" in argv
    remove_handler = _show_library_warnings() if verbose else None
    try:
        return _run(argv, verbose)
    finally:
        if remove_handler is not None:
            remove_handler()


def _run(argv: list[str], verbose: bool) -> int:
    try:
        if argv and argv[0] in COMMANDS:
            handler = {"batch": _cmd_batch, "lexicon": _cmd_lexicon, "pose": _cmd_pose,
                       "preview": _cmd_preview, "player": _cmd_player}[argv[0]]
            code = handler(argv[1:])
        else:
            if argv and argv[0] == "--":
                argv = argv[1:]
            code = _cmd_translate(argv)
        _flush_stdout()
        return code
    except UsageError as e:
        print(f"Error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except OptionError as e:
        print(f"Error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except SigntransError as e:
        print(f"Error: {e}", file=sys.stderr)
        return EXIT_FAILED
    except BrokenPipeError:
        # The reader of our stdout (a player, head, …) went away: nothing more to say.
        _silence_stdout()
        print("Error: output pipe closed by the reader", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        _discard_temporaries()
        print("Error: interrupted", file=sys.stderr)
        return 130
    except _Terminated as e:
        import signal

        _discard_temporaries()
        print(f"Error: stopped by {signal.Signals(e.signum).name}", file=sys.stderr)
        return 128 + e.signum
    except OSError as e:
        # An I/O failure the library did not wrap (a full disk under stdout, a device error):
        # bad circumstances rather than a bug, so say what failed without a traceback.
        if verbose:
            import traceback

            traceback.print_exc()
        where = e.filename if e.filename is not None else _stdout_name()
        _silence_stdout()
        print(f"Error: {where}: {e.strerror or e}", file=sys.stderr)
        return EXIT_FAILED
    except SystemExit as e:  # argparse --help / --version
        return int(e.code or 0) if not isinstance(e.code, str) else EXIT_USAGE
    except Exception as e:  # a bug: say so plainly, show the traceback only with -v
        if verbose:
            import traceback

            traceback.print_exc()
        print(f"Error: internal error ({type(e).__name__}: {e}); please report it, "
              "run with -v for details", file=sys.stderr)
        return EXIT_FAILED
