"""Batch translation: many texts, one output each, in parallel worker processes.

**Keys and names.** Each output is keyed on what decides its content: the text, the settings
that change the picture (size, fps, camera, background, samples, shadows, the format) and the
translation options, plus a fingerprint of the lexicon and avatar files. One line's output is
named ``<file stem>-<first words>-<hash>.<ext>`` (the hash covers the text and the settings),
so a changed line gets a new output, an inserted line leaves every other name alone, and
identical lines share one output. With ``per_file`` the output is ``<file stem>.<ext>``, redone
when the file's text or the settings change.

**Done.** An item is skipped when the manifest's latest record for its key says it was
finished (or skipped) and its output is still a regular file (not a symbolic link) of the size
that was recorded, and the same for its subtitles when they are asked for. Anything else is
redone; outputs are written atomically (temp file + rename), so an interrupted item left
nothing under its name.

**Manifest.** The parent process is the only writer: one JSON line per item and run, with the
status words the summary uses (``finished``, ``skipped``, ``failed``, ``interrupted``). It is
locked while a batch runs and never written through a symbolic link.

**Workers.** Each worker process owns one :class:`~signtrans.pipeline.Pipeline` (one lexicon,
one avatar, one GL context) and is given one item at a time, so a worker that dies (killed,
out of memory, a crash in a driver) costs only the item it had; that item is retried once, in
a fresh worker. On Ctrl-C or SIGTERM nothing new is started, the items in flight are
interrupted and discarded (their outputs never appear), and the batch stops within about two
seconds.

**Elsewhere.** With ``cluster=`` the same jobs, records and resume rule run as tasks on a Dask
cluster (:mod:`signtrans.cluster`), and outputs (and the manifest) may be fsspec URLs.
"""

from __future__ import annotations

import contextlib
import dataclasses
import errno
import hashlib
import json
import os
import re
import signal
import stat
import time
import unicodedata
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from .errors import OptionError, OutputError, SigntransError, TextError
from .pipeline import Pipeline, RenderSettings, TranslateOptions

__all__ = ["Job", "BatchSummary", "STATUSES", "collect_jobs", "run_batch", "output_key"]

#: Output extensions a batch can write (one file per item).
FORMATS = ("mp4", "webm", "mkv", "mov", "gif")

#: The words for an item's outcome, in the manifest and in the summary alike.
STATUSES = ("finished", "skipped", "failed", "interrupted")

#: Largest batch input file, read whole: bigger ones are refused with a clear error.
MAX_BATCH_FILE_BYTES = 64 * 1024 * 1024

#: Longest manifest line read back; longer ones (not written by signtrans) are ignored.
MAX_MANIFEST_LINE = 1024 * 1024

#: Most further lines with the same text that one manifest record lists by name.
MAX_LISTED_DUPLICATES = 100

#: Hex digits of the hash in an output's name: 40 bits, so that two different lines with the
#: same first words collide with odds of about 1 in 10^12.
NAME_HASH_DIGITS = 10

#: Most characters of a line's first words in its output's name.
SLUG_CHARS = 40

#: How long the items in flight get to stop on Ctrl-C before their workers are killed.
STOP_GRACE_S = 1.2

#: Suffixes of the lexicon files that can change a rendering (index, keyframe files).
_LEXICON_SUFFIXES = (".txt", ".xml")


@dataclass(frozen=True)
class Job:
    """One item of a batch: where its text came from, the text, and where it goes.

    ``key`` decides whether a finished output is still the one asked for (see the module
    docstring); ``duplicates`` are further lines with the same text, served by this output.
    """

    input: str  # "texts.txt:12" or "texts.txt"
    text: str
    output: str
    subtitles: str | None = None
    key: str = ""
    text_hash: str = ""
    duplicates: tuple[str, ...] = ()


@dataclass
class BatchSummary:
    """What a batch did: counts per status, and the records of failed and interrupted items.

    ``not_started`` counts the items that an interrupt kept from starting; ``retried`` the
    items whose worker died and which were run again in a fresh one.
    """

    finished: int = 0
    skipped: int = 0
    failed: list[dict] = field(default_factory=list)
    interrupted: list[dict] = field(default_factory=list)
    not_started: int = 0
    retried: int = 0
    video_seconds: float = 0.0  # of the finished and skipped items


    @property
    def recorded(self) -> int:
        return self.finished + self.skipped + len(self.failed) + len(self.interrupted)


# -- keys and names -----------------------------------------------------------------------
def _settings_document(settings: RenderSettings, options: TranslateOptions, ext: str) -> dict:
    """The settings that change an output's content, in a canonical form: spellings of the
    same camera or colour (``three_quarter_left``, ``#DDD``) give the same key."""
    from .render.renderer import parse_background

    camera = (settings.camera or "front").strip().lower().replace("_", "-").replace(" ", "-")
    return {
        "format": ext, "width": settings.width, "height": settings.height,
        "fps": float(settings.fps), "camera": camera, "azimuth": settings.azimuth,
        "elevation": settings.elevation, "distance": settings.distance,
        "framing": settings.framing,
        "background": [round(c, 6) for c in parse_background(settings.background)],
        "transparent": settings.transparent, "samples": settings.samples,
        "shadows": settings.shadows, "mode": options.mode, "spell": options.spell,
        "speed": float(options.speed), "left_handed": options.left_handed,
        # named only when off, so that the default key keeps its form
        **({} if options.mouthing else {"mouthing": False}),
        # only when not the default, so that outputs cached before the option stay valid
        **({"alphabet": options.alphabet} if options.alphabet != "one-handed" else {}),
    }


def data_fingerprint(lexicon_dir=None, model_cfg=None) -> str:
    """A digest of the lexicon's files and the avatar's files: editing a sign (or the avatar)
    changes every key, so that a batch redoes what the edit may have changed.

    Reads the lexicon folder's ``.txt``/``.xml`` files (hidden folders skipped) and the files
    the avatar's ``.cfg`` names, about 8 MB for the bundled data. A missing folder counts as
    empty here; the workers report it for each item.
    """
    from . import paths
    from .character.cal3d.cfg import read_cfg

    h = hashlib.sha256(b"signtrans-batch-data 1\n")
    lexicon = Path(lexicon_dir) if lexicon_dir else paths.default_lexicon_dir()
    files: list[tuple[str, Path]] = []
    for root, dirs, names in os.walk(lexicon):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for name in names:
            if name.endswith(_LEXICON_SUFFIXES) and not name.startswith("."):
                full = Path(root, name)
                files.append(("lexicon/" + full.relative_to(lexicon).as_posix(), full))
    cfg_path = Path(model_cfg) if model_cfg else paths.default_model_cfg()
    cfg = read_cfg(cfg_path)
    from .character.sites import SITES_FILE

    for part in (cfg.source, cfg.skeleton, *cfg.meshes, *cfg.materials, *cfg.animations,
                 cfg_path.resolve().parent / SITES_FILE):
        files.append(("model/" + Path(part).name, Path(part)))
    for label, path in sorted(files):
        h.update(label.encode("utf-8", "surrogateescape") + b"\0")
        try:
            data = path.read_bytes()
        except OSError:
            data = b"\xff(unreadable)"  # the worker reports the file; here it only keys
        h.update(len(data).to_bytes(8, "little") + hashlib.sha256(data).digest())
    return h.hexdigest()


def output_key(text: str, settings_doc: dict | str, data: str = "") -> tuple[str, str, str]:
    """``(name hash, key, text hash)`` of one text under the given settings (a document from
    :func:`_settings_document`, or its canonical JSON).

    The name hash covers the text and the settings; the key adds the data fingerprint, so a
    lexicon edit redoes an output under the same name instead of adding another beside it.
    """
    settings = settings_doc if isinstance(settings_doc, str) else _canonical(settings_doc)
    text_hash = hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()
    name_hash = hashlib.sha256(f"{settings}\n{text_hash}".encode()).hexdigest()
    key = hashlib.sha256(f"{name_hash}\n{data}".encode()).hexdigest()
    return name_hash, key, text_hash


def _canonical(doc: dict) -> str:
    return json.dumps(doc, sort_keys=True, separators=(",", ":"))


_MARKS = re.compile("[\u0300-\u036f]")


def slug(text: str, limit: int = SLUG_CHARS) -> str:
    """A line's first words for a file name: ``"Dobrý den, jak se máš?"`` → ``dobry-den-jak-se-mas``.

    Letters lose their diacritics, everything but ASCII letters and digits separates words,
    and whole words are kept up to ``limit`` characters ("" when nothing is left, e.g. emoji).
    """
    head = text[: limit * 4]  # the words past the limit do not matter, however long the line
    if not head.isascii():
        # Marks go (á → a); any other character outside ASCII separates words, as a space does.
        head = _MARKS.sub("", unicodedata.normalize("NFKD", head))
    words = re.findall(r"[a-z0-9]+", head.lower())
    out = ""
    for word in words:
        longer = f"{out}-{word}" if out else word
        if len(longer) > limit:
            break
        out = longer
    return out or (words[0][:limit] if words else "")


def collect_jobs(
    files: Iterable[str], out_dir: str, *, per_file: bool = False, ext: str = "mp4",
    subtitles: str | None = None, settings: RenderSettings | None = None,
    options: TranslateOptions | None = None, lexicon_dir=None, model_cfg=None,
) -> list[Job]:
    """One job per distinct non-blank line of each file (or per file with ``per_file``).

    Lines are numbered as an editor counts them. Identical lines of one file become one job
    (the others are its ``duplicates``): they would render the same video. ``out_dir`` may
    be a URL that fsspec opens (``s3://bucket/videos``); ``file://`` means the local folder.
    """
    files = list(files)
    out_dir = local_target(os.fspath(out_dir))
    remote = _is_url(out_dir)
    ext = ext.lower().lstrip(".")
    if ext not in FORMATS:
        raise OptionError(f"--format {ext!r}: choose mp4, webm, mkv, mov or gif")
    texts = [(name, _read_text_file(name)) for name in files]
    if not any(text.strip() for _, text in texts):
        raise TextError(f"{', '.join(files)}: no text to translate (only blank lines)")
    doc = _canonical(_settings_document(settings or RenderSettings(),
                                        options or TranslateOptions(), ext))
    data = data_fingerprint(lexicon_dir, model_cfg)
    out = Path(out_dir)
    sub_ext = f".{subtitles}" if subtitles else None
    jobs: list[Job] = []
    by_output: dict[str, int] = {}
    by_text: dict[tuple[str, str], int] = {}  # (stem, line): a repeated line costs no hashing
    duplicates: dict[int, list[str]] = {}

    # A URL keeps its "//" (a Path would fold it); a local folder is spelled as Path does.
    base = out_dir.rstrip("/") if remote else str(out)

    def add(source: str, text: str, name_of: Callable[[str], str]) -> int:
        """Add a job, or the source to the job with the same output; its index."""
        name_hash, key, text_hash = output_key(text, doc, data)
        target = os.path.join(base, name_of(name_hash))
        subs = os.path.splitext(target)[0] + sub_ext if sub_ext else None
        job = Job(source, text, target, subs, key, text_hash)
        first = by_output.get(job.output)
        if first is None:
            by_output[job.output] = len(jobs)
            jobs.append(job)
            return len(jobs) - 1
        earlier = jobs[first]
        if per_file or earlier.text != text:
            # Per file, outputs are named by the input's stem: a/t.txt and b/t.txt (or one
            # file given twice) would write one video over the other.
            raise OptionError(f"{source}: its output {job.output} is also that of "
                              f"{earlier.input}; give input files different names, each once")
        duplicates.setdefault(first, []).append(source)
        return first

    for name, text in texts:
        stem = Path(name).stem or "text"
        if per_file:
            if text.strip():
                add(name, text, lambda _h, stem=stem: f"{stem}.{ext}")
            continue
        # Lines as an editor counts them: str.splitlines also breaks at form feeds, U+2028 …
        for lineno, line in enumerate(text.split("\n"), start=1):
            line = line.removesuffix("\r")
            if not line.strip():
                continue
            seen = by_text.get((stem, line))
            if seen is not None:
                duplicates.setdefault(seen, []).append(f"{name}:{lineno}")
                continue
            words = slug(line)
            by_text[(stem, line)] = add(
                f"{name}:{lineno}", line,
                lambda h, stem=stem, words=words: "-".join(
                    p for p in (stem, words, h[:NAME_HASH_DIGITS]) if p) + f".{ext}")
    for index, sources in duplicates.items():
        jobs[index] = dataclasses.replace(jobs[index], duplicates=tuple(sources))
    # The folder is made only once every input has been read and named: a typo in a file
    # name or a clash of names must not leave an empty output folder behind.
    if remote:
        from .cluster import make_remote_folder

        make_remote_folder(out_dir)
        return jobs
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out_dir}: is a file; the output (-o) of a batch is a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(f"{out_dir}: cannot create the output folder ({e.strerror or e})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise OutputError(f"{out_dir}: output folder is not writable")
    return jobs


def _read_text_file(name: str) -> str:
    path = Path(name)
    try:
        # A bounded read, not stat(): a pipe (<(cmd)) or a device reports size 0, and
        # /dev/zero would otherwise be read until memory runs out.
        with open(path, "rb") as fh:
            data = fh.read(MAX_BATCH_FILE_BYTES + 1)
        if len(data) > MAX_BATCH_FILE_BYTES:
            raise TextError(f"{name}: larger than {MAX_BATCH_FILE_BYTES // 2**20} MB")
    except FileNotFoundError:
        raise TextError(f"{name}: no such file") from None
    except IsADirectoryError:
        raise TextError(f"{name}: is a directory, not a text file") from None
    except OSError as e:
        raise TextError(f"{name}: cannot read ({e.strerror or e})") from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise TextError(f"{name}: not UTF-8 text (byte {e.start})") from None


# -- the manifest ---------------------------------------------------------------------------
class Manifest:
    """The batch's JSON-lines record, opened for reading back and appending.

    The file is opened without following a symbolic link (a link planted at the name would
    make the batch append to whatever it points at), must be a regular file, and is locked
    for the run, so that two batches on one folder do not render the same items twice.

    Raises:
        OutputError: naming the manifest.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = os.fspath(path)
        self._failed = False
        flags = (os.O_RDWR | os.O_CREAT | os.O_APPEND | getattr(os, "O_NOFOLLOW", 0)
                 | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
        try:
            fd = os.open(self.path, flags, 0o666)
        except OSError as e:
            if e.errno == errno.ELOOP:
                raise OutputError(f"{self.path}: the manifest is a symbolic link; refusing to "
                                  "write through it (remove the link or give --manifest a "
                                  "file)") from None
            raise OutputError(f"{self.path}: cannot write the manifest "
                              f"({e.strerror or e})") from None
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                raise OutputError(f"{self.path}: the manifest is not a regular file")
            try:
                import fcntl

                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except ImportError:  # not POSIX: no lock
                pass
            except OSError as e:
                if e.errno in (errno.EAGAIN, errno.EWOULDBLOCK, errno.EACCES):
                    raise OutputError(f"{self.path}: another batch is using this manifest; "
                                      "wait for it to end or give another output folder") from None
                # a file system without locks (some network mounts): run unlocked
            self._fh = os.fdopen(fd, "r+b")
        except BaseException:
            os.close(fd)
            raise
        try:
            self.latest = self._read()
        except BaseException:
            self._fh.close()
            raise

    def _read(self) -> dict[str, dict]:
        """The latest record of each key. Lines that are not such records (an older
        manifest's, one cut short by a kill, an overlong one) are passed over: their items
        are redone."""
        latest: dict[str, dict] = {}
        fh = self._fh
        fh.seek(0)
        while line := fh.readline(MAX_MANIFEST_LINE + 1):
            if not line.endswith(b"\n"):
                while line and not line.endswith(b"\n"):  # the rest of an overlong line
                    line = fh.readline(MAX_MANIFEST_LINE)
                continue
            try:
                rec = json.loads(line)
            except ValueError:
                continue
            if isinstance(rec, dict) and isinstance(rec.get("key"), str) \
                    and rec.get("status") in STATUSES:
                latest[rec["key"]] = rec
        end = fh.seek(0, os.SEEK_END)
        if end:
            fh.seek(end - 1)
            if fh.read(1) != b"\n":
                # A run killed in mid-line left a fragment: end it, so the next record is
                # a line of its own.
                fh.write(b"\n")
                fh.flush()
        return latest

    def append(self, record: dict) -> None:
        """Add one record. A failed write (a full disk) is an OutputError once; after it,
        the records of the batch's wind-down are dropped rather than raising again."""
        if self._failed:
            return
        try:
            self._fh.write(json.dumps(record, ensure_ascii=False).encode("utf-8") + b"\n")
            self._fh.flush()
        except OSError as e:
            self._failed = True
            raise OutputError(f"{self.path}: cannot write the manifest "
                              f"({e.strerror or e})") from None

    def close(self) -> None:
        try:
            self._fh.close()  # releases the lock
        except OSError:
            pass  # the failed write was reported by append


def _regular_size(path: str) -> int | None:
    """The size of ``path`` if it is a regular file itself (a symbolic link is not)."""
    try:
        st = os.lstat(path)
    except OSError:
        return None
    return st.st_size if stat.S_ISREG(st.st_mode) else None


def _is_url(path: str | None) -> bool:
    """Whether an output is a URL (``s3://…``), written through fsspec (signtrans.cluster)."""
    return bool(path) and _URL.match(path) is not None


_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")


def local_target(out: str) -> str:
    """``out`` with a ``file://`` URL turned into the local path it names (which the batch
    treats as any folder: locked manifest, symbolic links refused); other URLs unchanged.

    Raises:
        OutputError: a ``file://`` URL naming another host.
    """
    if not out.lower().startswith("file://"):
        return out
    from urllib.parse import unquote, urlsplit

    parts = urlsplit(out)
    if parts.netloc not in ("", "localhost"):
        raise OutputError(f"{out}: a file:// URL of another host ({parts.netloc}); mount it "
                          "and give the folder")
    return unquote(parts.path) or "/"


def output_size(path: str) -> int | None:
    """The size of an output: a regular local file's (a symbolic link is not one), or the
    file's at a URL; ``None`` when there is none."""
    if _is_url(path):
        from .cluster import remote_size

        return remote_size(path)
    return _regular_size(path)


def _still_finished(job: Job, rec: dict | None) -> bool:
    """Whether ``rec`` (the manifest's latest for the job's key) proves the output is done."""
    if rec is None or rec.get("status") not in ("finished", "skipped"):
        return False
    size = rec.get("bytes")
    if not isinstance(size, int) or output_size(job.output) != size:
        return False
    if job.subtitles:
        sub_size = rec.get("subtitles_bytes")
        recorded = rec.get("subtitles")
        if not isinstance(recorded, str) or Path(recorded).name != Path(job.subtitles).name \
                or not isinstance(sub_size, int) or output_size(job.subtitles) != sub_size:
            return False
    return True


def _record(job: Job, status: str, **fields) -> dict:
    rec = {"key": job.key, "text_hash": job.text_hash, "input": job.input,
           "output": job.output, "status": status, "error": None}
    if job.duplicates:
        # A bounded list: a file of one line repeated a million times must not make a record
        # too long to be read back (MAX_MANIFEST_LINE).
        rec["duplicates"] = list(job.duplicates[:MAX_LISTED_DUPLICATES])
        if len(job.duplicates) > MAX_LISTED_DUPLICATES:
            rec["more_duplicates"] = len(job.duplicates) - MAX_LISTED_DUPLICATES
    if job.subtitles:
        rec["subtitles"] = job.subtitles
    rec.update(fields)
    return rec


def _file_identity(path: str | None) -> tuple | None:
    """Which file ``path`` is now (device, inode, mtime, size), or ``None`` where no regular
    local file is there. An output is committed by a rename, so a new identity means a new file."""
    if not path or _is_url(path):
        return None
    try:
        info = os.stat(path, follow_symlinks=False)
    except (OSError, ValueError):
        return None
    if not stat.S_ISREG(info.st_mode):
        return None
    return (info.st_dev, info.st_ino, info.st_mtime_ns, info.st_size)


def _outputs_identity(job: Job) -> tuple:
    """:func:`_file_identity` of the job's output and subtitles, taken before it is given out."""
    return (_file_identity(job.output), _file_identity(job.subtitles))


def _remove_partials(job: Job, before: tuple | None = None) -> None:
    """Remove what an item that ended without a record left for ``job``: the temporary files
    of a killed worker (an interrupted one removes its own; SIGKILL gives it no chance; its
    locks died with it, and a live writer's temporaries stay locked and are left alone), and,
    given ``before`` (:func:`_outputs_identity` when the item was given out), an output or
    subtitles file that this attempt put in place: a stop that lands between the rename that
    commits the video and the result reaching this process would otherwise leave a file that
    the manifest does not list (and a video without its subtitles)."""
    from .fileio import remove_temporaries_of

    for target, was in zip((job.output, job.subtitles), before or (None, None), strict=True):
        if not target:
            continue
        remove_temporaries_of(target)
        if before is not None:
            now = _file_identity(target)
            if now is not None and now != was:
                with contextlib.suppress(OSError):
                    os.unlink(target)


# -- the worker side ------------------------------------------------------------------------
_worker_pipeline: Pipeline | None = None
_worker_settings: RenderSettings | None = None

#: What stops a batch (cli.py turns SIGTERM and SIGHUP into an exception, as Ctrl-C is one).
_STOP_SIGNALS = tuple(s for s in (getattr(signal, "SIGINT", None), getattr(signal, "SIGTERM", None),
                                  getattr(signal, "SIGHUP", None)) if s is not None)


def _exit_with_parent(parent: int, interval: float = 0.5) -> None:
    """End this worker soon after the batch process dies (killed, crashed).

    A worker whose parent was SIGKILLed is re-parented and would otherwise go on rendering the
    item it has, for nobody, on the cores the rerun needs.
    """
    import threading

    def watch() -> None:
        while True:
            time.sleep(interval)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="signtrans-parent-watch", daemon=True).start()


def _init_worker(lexicon_dir, model_cfg, options: TranslateOptions, settings: RenderSettings,
                 parent: int | None = None):
    global _worker_pipeline, _worker_settings
    if parent is not None:
        _exit_with_parent(parent)
    _worker_pipeline = Pipeline(lexicon_dir, model_cfg, options)
    _worker_settings = settings


def _stop_once(signum, frame):
    # The first Ctrl-C or SIGTERM interrupts the item (its sink removes its temporary file);
    # a second one, from the parent passing it on, must not interrupt that clean-up.
    for s in _STOP_SIGNALS:
        signal.signal(s, signal.SIG_IGN)
    raise KeyboardInterrupt


def _worker_main(conn, lexicon_dir, model_cfg, options, settings, parent) -> None:
    """A worker process: one item at a time from ``conn``, its result back; ``None`` ends."""
    try:
        for s in _STOP_SIGNALS:
            signal.signal(s, _stop_once)
        # Started with these signals blocked (see _signals_blocked): one that came while the
        # interpreter started is delivered here, where it ends the worker quietly.
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _STOP_SIGNALS)
        _serve(conn, lexicon_dir, model_cfg, options, settings, parent)
    except (KeyboardInterrupt, EOFError, OSError):
        pass  # interrupted, or the parent went away: the parent records what happened


def _serve(conn, lexicon_dir, model_cfg, options, settings, parent) -> None:
    _init_worker(lexicon_dir, model_cfg, options, settings, parent)
    try:
        while True:
            job = conn.recv()
            if job is None:
                break
            conn.send(_run_job(job))
    finally:
        if _worker_pipeline is not None:
            _worker_pipeline.close()


def _run_job(job: Job) -> dict:
    """Translate one job with this worker process's pipeline (see :func:`run_job`)."""
    assert _worker_pipeline is not None and _worker_settings is not None
    return run_job(job, _worker_pipeline, _worker_settings)


def run_job(job: Job, pipeline: Pipeline, settings: RenderSettings, *,
            should_stop: Callable[[], None] | None = None) -> dict:
    """Translate one job with ``pipeline``; returns the record's fields. Never raises for a
    failed item (a failure is a record); KeyboardInterrupt passes through.

    ``should_stop`` is called as frames are rendered and may raise to abandon the item (its
    sink then discards what it wrote). An output at a URL is rendered into a local temporary
    folder and uploaded whole (:func:`signtrans.cluster.upload_atomic`), subtitles after it.
    """
    t0 = time.monotonic()
    fields: dict = {"status": "failed", "error": None, "duration": None}
    staging = None
    try:
        from .pipeline import require_signable

        output, subtitles = job.output, job.subtitles
        remote = _is_url(output)
        if remote:
            import tempfile

            staging = tempfile.mkdtemp(prefix="signtrans-item-")
            output = os.path.join(staging, "video" + os.path.splitext(job.output)[1])
            subtitles = (os.path.join(staging, "subtitles" + os.path.splitext(job.subtitles)[1])
                         if job.subtitles else None)
        items = pipeline.plan(job.text)
        require_signable(items)
        timeline = pipeline.timeline(items)
        progress = (lambda _done, _n: should_stop()) if should_stop else None
        result = pipeline.render_timeline(timeline, output, settings, progress=progress)
        if subtitles:  # after the video, so a failed render leaves no orphan subtitles
            from .pipeline import write_subtitles

            write_subtitles(timeline, subtitles)
        size = _regular_size(output)
        sub_size = _regular_size(subtitles) if subtitles else None
        if size is None or (subtitles and sub_size is None):
            raise OutputError(f"{job.output}: the output vanished as soon as it was written")
        if remote:
            from .cluster import upload_atomic

            upload_atomic(output, job.output)
            if subtitles:
                upload_atomic(subtitles, job.subtitles)
        fields.update(status="finished", duration=round(result.duration, 3),
                      frames=result.frames, bytes=size)
        if job.subtitles:
            fields["subtitles_bytes"] = sub_size
    except SigntransError as e:
        fields["error"] = str(e)
    except Exception as e:  # a bug: keep the batch going, say what happened
        fields["error"] = f"internal error ({type(e).__name__}: {e})"
    finally:
        if staging is not None:
            import shutil

            shutil.rmtree(staging, ignore_errors=True)
    fields["seconds"] = round(time.monotonic() - t0, 3)
    return fields


# -- the parent side ------------------------------------------------------------------------
@contextlib.contextmanager
def _signals_blocked(signals=_STOP_SIGNALS) -> Iterator[None]:
    """Hold the stop signals for a moment: while a worker is spawned (the child inherits the
    mask, so a Ctrl-C during its start-up waits for _worker_main instead of printing a
    traceback from the middle of an import), and while a finished item is recorded. The
    signal is delivered as soon as the block ends."""
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, signals)
    except (AttributeError, ValueError, OSError):
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def _signals_ignored() -> Iterator[None]:
    """Ignore further stop signals while an interrupted batch stops (at most a couple of
    seconds): a second press must not leave workers or temporary files behind."""
    previous = {}
    for s in _STOP_SIGNALS:
        try:
            previous[s] = signal.signal(s, signal.SIG_IGN)
        except (ValueError, OSError):  # not the main thread: nothing to ignore
            pass
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def _death(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exited with status {exitcode}"


class _Worker:
    """One worker process and the item it is working on (``task``: job, attempt, note)."""

    def __init__(self, ctx, initargs: tuple) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.process = ctx.Process(target=_worker_main, args=(child, *initargs), daemon=True,
                                   name="signtrans-batch-worker")
        with _signals_blocked():
            self.process.start()
        child.close()
        self.task: tuple[Job, int, str | None] | None = None
        self.before: tuple | None = None  # the task's outputs as they were when it was given

    def give(self, task) -> None:
        self.task = task
        self.before = _outputs_identity(task[0])
        try:
            self.conn.send(task[0])
        except OSError:
            pass  # it died already: its sentinel says so, and the item is retried

    def result(self) -> dict | None:
        """The finished item's fields, if the worker sent them (else it died)."""
        try:
            if self.conn.poll():
                return self.conn.recv()
        except (EOFError, OSError):
            pass
        return None

    def retire(self) -> None:
        with contextlib.suppress(OSError):
            self.conn.send(None)

    def kill(self) -> None:
        with contextlib.suppress(OSError, AttributeError, ValueError):
            self.process.kill()

    def reap(self, timeout: float | None = None) -> None:
        self.process.join(timeout)
        if self.process.exitcode is None:
            self.kill()
            self.process.join()
        self.conn.close()


#: ``progress(done, total, video_seconds, eta_seconds)``: items recorded of all, seconds of
#: video finished or skipped, and the estimated seconds left (``None`` until an item has run).
BatchProgress = Callable[[int, int, float, "float | None"], None]


class _Runner:
    """Runs the items not already finished and records each outcome once."""

    def __init__(self, manifest: Manifest, summary: BatchSummary, total: int,
                 progress: BatchProgress | None) -> None:
        self.manifest = manifest
        self.summary = summary
        self.total = total
        self.progress = progress
        self.started = time.monotonic()
        self.ran = 0  # items that ended in this run (not skipped)

    def record(self, rec: dict) -> None:
        self.manifest.append(rec)
        status = rec["status"]
        if status == "finished":
            self.summary.finished += 1
        elif status == "skipped":
            self.summary.skipped += 1
        elif status == "interrupted":
            self.summary.interrupted.append(rec)
        else:
            self.summary.failed.append(rec)
        if rec.get("attempts", 1) > 1:
            self.summary.retried += 1
        if status in ("finished", "skipped") and isinstance(rec.get("duration"), (int, float)):
            self.summary.video_seconds += rec["duration"]
        if status != "skipped":
            self.ran += 1
        if self.progress:
            done = self.summary.recorded
            # Items so far took this long each, with all the workers together: the rest at
            # the same pace (skipped items cost nothing and do not count).
            eta = ((time.monotonic() - self.started) / self.ran * (self.total - done)
                   if self.ran else None)
            self.progress(done, self.total, self.summary.video_seconds, eta)

    def record_result(self, task, fields: dict, worker: int) -> None:
        job, attempt, note = task
        extra = {"retried_after": note} if note else {}
        self.record(_record(job, attempts=attempt, worker=worker, **extra, **fields))

    # -- in this process ------------------------------------------------------------------
    def run_here(self, todo: list[Job], initargs: tuple) -> None:
        global _worker_pipeline
        _init_worker(*initargs)
        current: Job | None = None
        before: tuple | None = None
        try:
            for job in todo:
                current, before = job, _outputs_identity(job)
                fields = _run_job(job)
                with _signals_blocked():  # a stop now comes after the item is recorded
                    current = None
                    self.record_result((job, 1, None), fields, os.getpid())
        except BaseException:
            with _signals_ignored():
                if current is not None:  # Ctrl-C in the middle of an item: its sink discarded it
                    _remove_partials(current, before)  # or it landed just after the commit
                    self.record(_record(current, "interrupted", attempts=1, worker=os.getpid()))
            raise
        finally:
            if _worker_pipeline is not None:
                _worker_pipeline.close()
                _worker_pipeline = None

    # -- in worker processes --------------------------------------------------------------
    def run_workers(self, todo: list[Job], workers: int, initargs: tuple) -> None:
        import multiprocessing as mp
        from multiprocessing.connection import wait

        # spawn, not fork: a GL context or encoder threads must not be inherited half-made.
        ctx = mp.get_context("spawn")
        # The first spawn starts multiprocessing's resource tracker, which unblocks SIGINT and
        # SIGTERM when done (instead of restoring the mask): started now, before _signals_blocked, so
        # that the workers really start with them blocked.
        with contextlib.suppress(Exception):
            from multiprocessing import resource_tracker

            resource_tracker.ensure_running()
        initargs = (*initargs, os.getpid())
        pending: deque = deque((job, 1, None) for job in todo)
        pool: list[_Worker] = []
        retired: list[_Worker] = []
        size = min(workers, len(todo))
        try:
            while pending or pool:
                # One item per worker at a time: an item never waits in a queue it cannot be
                # taken back from, and a dead worker's item is known.
                for w in list(pool):
                    if w.task is None and pending:
                        if not w.process.is_alive():  # died between items: costs no item
                            pool.remove(w)
                            w.reap()
                            continue
                        w.give(pending.popleft())
                while len(pool) < size and pending:
                    w = _Worker(ctx, initargs)
                    pool.append(w)
                    w.give(pending.popleft())
                for w in [w for w in pool if w.task is None]:
                    w.retire()  # nothing left for it: free its GL context and memory now
                    pool.remove(w)
                    retired.append(w)
                if not pool:
                    break
                ready = set(wait([w.conn for w in pool] + [w.process.sentinel for w in pool]))
                for w in list(pool):
                    if w.conn not in ready and w.process.sentinel not in ready:
                        continue
                    # A stop that lands between taking the result and recording it would lose
                    # a finished item (its video on disk, unlisted): it waits until recorded.
                    with _signals_blocked():
                        fields = w.result()
                        if fields is not None:
                            task, w.task = w.task, None
                            self.record_result(task, fields, w.process.pid)
                    if fields is not None:
                        continue
                    # The worker died with the item: it alone pays, with one retry.
                    pool.remove(w)
                    w.reap(timeout=5)
                    job, attempt, note = w.task
                    _remove_partials(job, w.before)
                    why = f"worker {w.process.pid} {_death(w.process.exitcode)}"
                    if attempt == 1:
                        fresh = _Worker(ctx, initargs)
                        pool.append(fresh)
                        fresh.give((job, 2, why))
                    else:
                        self.record(_record(job, "failed", attempts=attempt,
                                            worker=w.process.pid, retried_after=note,
                                            error=f"the worker died twice ({note}; then {why})"))
        except BaseException:
            with _signals_ignored():
                self._stop(pool, retired, pending)
            raise
        for w in retired:
            w.reap(timeout=10)

    def _stop(self, pool: list[_Worker], retired: list[_Worker], pending: deque) -> None:
        """Ctrl-C or SIGTERM: start nothing more, interrupt the items in flight, and give
        their workers a moment to discard them before they are killed."""
        from multiprocessing.connection import wait

        pending.clear()
        deadline = time.monotonic() + STOP_GRACE_S
        for w in retired + [w for w in pool if w.task is None]:
            w.kill()  # nothing in flight: nothing to clean up
        busy = [w for w in pool if w.task is not None]
        for w in busy:
            # A Ctrl-C at the terminal reached the workers already (their process group);
            # `kill -INT` or SIGTERM reached only this process. A second signal is ignored.
            with contextlib.suppress(OSError):
                os.kill(w.process.pid, signal.SIGINT)
        ended: list[tuple] = []  # (task, fields or None, worker pid), recorded once all stopped
        while busy:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy],
                             timeout=left))
            for w in list(busy):
                if w.conn in ready or w.process.sentinel in ready:
                    busy.remove(w)
                    # fields: it finished just before the signal reached it
                    ended.append((w.task, w.result(), w.process.pid, w.before))
        for w in busy:
            ended.append((w.task, None, w.process.pid, w.before))
        for w in pool + retired:
            w.kill()
            w.reap(timeout=1)
        for task, fields, pid, before in ended:
            job, attempt, note = task
            try:
                if fields is not None:
                    self.record_result(task, fields, pid)
                    continue
                _remove_partials(job, before)
                extra = {"retried_after": note} if note else {}
                self.record(_record(job, "interrupted", attempts=attempt, worker=pid, **extra))
            except OutputError:
                pass  # the manifest failed (reported once); the interrupt is what is reported


def run_batch(
    jobs: list[Job],
    *,
    manifest: str,
    settings: RenderSettings,
    options: TranslateOptions,
    lexicon_dir=None,
    model_cfg=None,
    workers: int = 1,
    progress: BatchProgress | None = None,
    summary: BatchSummary | None = None,
    cluster: str | None = None,
    on_cluster: Callable | None = None,
    verbose: bool = False,
) -> BatchSummary:
    """Run the jobs, skipping finished outputs; append one manifest line per item.

    ``summary`` (filled in as items end) lets a caller report an interrupted batch: on
    KeyboardInterrupt (or another BaseException) the items in flight are recorded as
    ``interrupted``, ``summary.not_started`` counts the rest, and the exception propagates.

    ``cluster`` (``"local:N"`` or a scheduler's address) runs the items as tasks on a Dask
    cluster instead of ``workers`` local processes (:mod:`signtrans.cluster`); ``on_cluster``
    is then given its :class:`~signtrans.cluster.ClusterInfo` (the dashboard's link) once it
    is connected. ``manifest`` (and the jobs' outputs) may be fsspec URLs.

    Raises:
        OutputError: the manifest cannot be used (a symbolic link, not a file, locked).
        OptionError: ``cluster`` is malformed or Dask is not installed; ``memory://``
            outputs with worker processes, which cannot share it.
    """
    summary = summary if summary is not None else BatchSummary()
    if cluster is not None:
        from .cluster import parse_cluster

        parse_cluster(cluster)  # a malformed address before anything is read or written
    if (cluster is not None or workers > 1) and jobs and _is_url(jobs[0].output) \
            and jobs[0].output.lower().startswith("memory://"):
        raise OptionError(f"{jobs[0].output}: memory:// lives inside one process, which "
                          "worker processes cannot share; use -j 1 or a URL that every "
                          "worker reaches")
    manifest = local_target(os.fspath(manifest))
    if _is_url(manifest):
        from .cluster import RemoteManifest

        mf = RemoteManifest(manifest)
    else:
        mf = Manifest(manifest)
    try:
        runner = _Runner(mf, summary, len(jobs), progress)
        todo = []
        for job in jobs:
            previous = mf.latest.get(job.key)
            if _still_finished(job, previous):
                kept = {k: previous[k] for k in ("duration", "frames", "bytes",
                                                  "subtitles_bytes") if k in previous}
                runner.record(_record(job, "skipped", **kept))
            else:
                todo.append(job)
        if not todo:
            return summary
        initargs = (lexicon_dir, model_cfg, options, settings)
        if cluster is not None:
            from .cluster import run_on_cluster

            run_on_cluster(runner, todo, initargs, cluster, on_cluster=on_cluster,
                           verbose=verbose)
        elif workers <= 1 or len(todo) == 1:
            runner.run_here(todo, initargs)
        else:
            runner.run_workers(todo, workers, initargs)
    except BaseException:
        summary.not_started = len(jobs) - summary.recorded
        raise
    finally:
        mf.close()
    return summary
