"""Batch translation: many texts, one output each, in parallel worker processes.

Each worker owns one :class:`~signtrans.pipeline.Pipeline` (so one lexicon, one avatar and one GL
context) for all its items. The batch is resumable: outputs are written atomically (temp file +
rename), so an output that exists is complete and is skipped on a rerun, and an item that was
interrupted left nothing under its name and is redone. The parent process is the only writer of
the manifest, one JSON line per item as it finishes.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from .errors import OptionError, OutputError, SigntransError, TextError
from .pipeline import Pipeline, RenderSettings, TranslateOptions

__all__ = ["Job", "BatchSummary", "collect_jobs", "run_batch"]

#: Output extensions a batch can write (one file per item).
FORMATS = ("mp4", "webm", "mkv", "mov", "gif")

#: Largest batch input file, read whole: bigger ones are refused with a clear error.
MAX_BATCH_FILE_BYTES = 64 * 1024 * 1024


@dataclass(frozen=True)
class Job:
    """One item of a batch: where its text came from, the text, and where it goes."""

    input: str  # "texts.txt:12" or "texts.txt"
    text: str
    output: str
    subtitles: str | None = None


@dataclass
class BatchSummary:
    """Counts and the failed records of a finished batch."""

    done: int = 0
    skipped: int = 0
    failed: list[dict] = field(default_factory=list)


def collect_jobs(
    files: Iterable[str], out_dir: str, *, per_file: bool = False, ext: str = "mp4",
    subtitles: str | None = None,
) -> list[Job]:
    """One job per non-blank line of each file (or per file with ``per_file``)."""
    ext = ext.lower().lstrip(".")
    if ext not in FORMATS:
        raise OptionError(f"--format {ext!r}: choose mp4, webm, mkv, mov or gif")
    texts = [(name, _read_text_file(name)) for name in files]
    if not any(text.strip() for _, text in texts):
        raise TextError(f"{', '.join(files)}: no text to translate (only blank lines)")
    out = Path(out_dir)
    jobs: list[Job] = []
    for name, text in texts:
        path = Path(name)
        stem = path.stem or "text"
        sub_ext = f".{subtitles}" if subtitles else None
        if per_file:
            if not text.strip():
                continue
            target = out / f"{stem}.{ext}"
            jobs.append(Job(name, text, str(target),
                            str(target.with_suffix(sub_ext)) if sub_ext else None))
            continue
        # Lines as an editor counts them: str.splitlines also breaks at form feeds, U+2028 …
        for lineno, line in enumerate(text.split("\n"), start=1):
            line = line.removesuffix("\r")
            if not line.strip():
                continue
            target = out / f"{stem}-{lineno:04d}.{ext}"
            jobs.append(Job(f"{name}:{lineno}", line, str(target),
                            str(target.with_suffix(sub_ext)) if sub_ext else None))
    # Outputs are named by the input's stem: a/t.txt and b/t.txt (or one file given twice)
    # would write one video over the other, and a rerun would skip the loser as done.
    seen: dict[str, str] = {}
    for job in jobs:
        if job.output in seen:
            raise OptionError(f"{job.input}: its output {job.output} is also that of "
                              f"{seen[job.output]}; give input files different names, each once")
        seen[job.output] = job.input
    # The folder is made only once every input has been read and named: a typo in a file
    # name or a clash of names must not leave an empty output folder behind.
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


# -- the worker side ------------------------------------------------------------------------
_worker_pipeline: Pipeline | None = None
_worker_settings: RenderSettings | None = None


def _exit_with_parent(parent: int, interval: float = 0.5) -> None:
    """End this worker soon after the batch process dies (killed, crashed).

    A worker whose parent was SIGKILLed is re-parented and would otherwise go on rendering the
    items already queued to it, for nobody, on the cores the rerun needs.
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


def _run_job(job: Job) -> dict:
    """Translate one job in this worker; never raises (a failure is a record)."""
    t0 = time.monotonic()
    record = {"input": job.input, "output": job.output, "duration": None, "status": "failed",
              "error": None}
    try:
        assert _worker_pipeline is not None and _worker_settings is not None
        from .pipeline import require_signable

        items = _worker_pipeline.plan(job.text)
        require_signable(items)
        timeline = _worker_pipeline.timeline(items)
        result = _worker_pipeline.render_timeline(timeline, job.output, _worker_settings)
        if job.subtitles:  # after the video, so a failed render leaves no orphan subtitles
            from .pipeline import write_subtitles

            write_subtitles(timeline, job.subtitles)
        record.update(status="done", duration=round(result.duration, 3), frames=result.frames)
    except SigntransError as e:
        record["error"] = str(e)
    except Exception as e:  # a bug: keep the batch going, say what happened
        record["error"] = f"internal error ({type(e).__name__}: {e})"
    record["seconds"] = round(time.monotonic() - t0, 3)
    return record


def run_batch(
    jobs: list[Job],
    *,
    manifest: str,
    settings: RenderSettings,
    options: TranslateOptions,
    lexicon_dir=None,
    model_cfg=None,
    workers: int = 1,
    progress: Callable[[int, int], None] | None = None,
) -> BatchSummary:
    """Run the jobs, skipping finished outputs; append one manifest line per item."""
    summary = BatchSummary()
    todo = []
    try:
        mf = open(manifest, "a", encoding="utf-8")  # noqa: SIM115 - closed below
    except OSError as e:
        raise OutputError(f"{manifest}: cannot write the manifest ({e.strerror or e})") from None

    def record(rec: dict) -> None:
        mf.write(json.dumps(rec, ensure_ascii=False) + "\n")
        mf.flush()
        if rec["status"] == "done":
            summary.done += 1
        elif rec["status"] == "skipped":
            summary.skipped += 1
        else:
            summary.failed.append(rec)
        if progress:
            progress(summary.done + summary.skipped + len(summary.failed), len(jobs))

    with mf:
        for job in jobs:
            # Finished means the (atomically written) output and, if asked for, its subtitles
            # are there; anything else is redone.
            if os.path.isfile(job.output) and (not job.subtitles or os.path.isfile(job.subtitles)):
                record({"input": job.input, "output": job.output, "duration": None,
                        "status": "skipped", "error": None})
            else:
                todo.append(job)
        if not todo:
            return summary
        if workers <= 1 or len(todo) == 1:
            _init_worker(lexicon_dir, model_cfg, options, settings)
            try:
                for job in todo:
                    record(_run_job(job))
            finally:
                if _worker_pipeline is not None:
                    _worker_pipeline.close()
            return summary
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor, as_completed

        # spawn, not fork: a GL context or encoder threads must not be inherited half-made.
        ctx = mp.get_context("spawn")
        pool = ProcessPoolExecutor(
            max_workers=min(workers, len(todo)), mp_context=ctx, initializer=_init_worker,
            initargs=(lexicon_dir, model_cfg, options, settings, os.getpid()),
        )
        futures: dict = {}
        recorded: set = set()
        try:
            futures.update({pool.submit(_run_job, job): job for job in todo})
            for fut in as_completed(futures):
                recorded.add(fut)
                try:
                    rec = fut.result()
                except Exception as e:  # the worker process died (killed, out of memory)
                    job = futures[fut]
                    rec = {"input": job.input, "output": job.output, "duration": None,
                           "status": "failed", "error": f"worker died ({type(e).__name__})"}
                record(rec)
        except BaseException:
            # Ctrl-C or SIGTERM: the items being rendered finish (their outputs are atomic),
            # the queued ones never start; the context manager's plain shutdown would run the
            # whole rest of the batch before the interrupt took effect.
            pool.shutdown(wait=True, cancel_futures=True)
            # What finished meanwhile goes into the manifest too, so it matches the folder.
            for fut in futures:
                if fut not in recorded and fut.done() and not fut.cancelled() \
                        and fut.exception() is None:
                    record(fut.result())
            raise
        pool.shutdown(wait=True)
    return summary
