"""Batch on a Dask cluster, and outputs at fsspec URLs that any worker can write.

``signtrans batch … --cluster tcp://SCHEDULER:8786`` (or ``--cluster local:N``, a
:class:`distributed.LocalCluster` of N worker processes started here) runs the items of
:func:`signtrans.batch.run_batch` as Dask tasks instead of in the batch's own worker pool.
Everything else is the batch's: the jobs and their keyed names (:func:`~signtrans.batch.
collect_jobs`), what counts as done, the manifest (written by this process alone, the
client), the records and the summary. This module adds only:

- **the client side** (:func:`run_on_cluster`): one task per item, submitted longest text
  first (so that the long items do not finish last), each record written as its task ends;
  a worker that dies with an item in hand (reported by the scheduler as ``KilledWorker``)
  has its item resubmitted once, to whichever worker the scheduler picks, and recorded with
  ``attempts: 2`` and ``retried_after``, as ``-j`` does; Ctrl-C cancels every pending task
  and discards the items in flight;
- **the worker side** (:func:`render_item`): one :class:`~signtrans.pipeline.Pipeline` per
  worker thread (one lexicon, avatar and GL context, loaded on the first item and kept), and
  a check, once per worker, that its lexicon and avatar files are the client's (their
  fingerprint is part of every key);
- **remote outputs**: an output folder given as a URL (``s3://…``, ``gs://…``, ``memory://``
  and any other fsspec protocol) is written through fsspec: each item is rendered into a
  local temporary folder, uploaded under a hidden temporary name beside its target and then
  moved over it (an object store's upload commits whole on close), and the manifest is kept
  in a local copy that is uploaded whole, the same way, every few seconds and at the end.

Dask, distributed and fsspec are optional (``pip install 'signtrans[cluster]'``) and imported
only here, inside the functions that need them.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import secrets
import shutil
import signal
import tempfile
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from .errors import OptionError, OutputError, SigntransError

__all__ = ["ClusterInfo", "parse_cluster", "run_on_cluster", "render_item", "is_url",
           "remote_size", "RemoteManifest", "INSTALL_HINT"]

INSTALL_HINT = "pip install 'signtrans[cluster]'"

#: Most workers ``--cluster local:N`` starts (as ``-j``).
MAX_LOCAL_WORKERS = 64

#: How often (seconds) a remote manifest's local copy is uploaded while a batch runs; a killed
#: client loses at most this much of its records (their items are redone on resume).
MANIFEST_SYNC_S = 5.0

#: How long Ctrl-C waits for the items in flight to discard their outputs.
CANCEL_GRACE_S = 2.0

#: How often a running item checks whether its task was cancelled.
CANCEL_POLL_S = 0.25

#: Dask settings for the workers of ``--cluster local:N`` (and the ones docs/batch.md
#: recommends for a cluster's own workers): no statistical profiler, no GIL sampling, the
#: system monitor every few seconds instead of twice a second; the memory monitor, which
#: pauses a worker before it runs out of memory, keeps a short interval.
WORKER_QUIET = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.system-monitor.gil.enabled": False,
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}

_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")


@dataclass(frozen=True)
class ClusterInfo:
    """What the batch runs on, for the command line to show: the scheduler's address, the
    number of workers when the batch started, and the dashboard's link (``None`` without
    one: the dashboard needs ``bokeh`` on the scheduler)."""

    address: str
    workers: int
    dashboard: str | None


# -- the optional dependency ------------------------------------------------------------------
def _distributed():
    try:
        import distributed
    except ImportError:
        raise SigntransError("--cluster needs Dask's distributed scheduler, which is not "
                             f"installed: {INSTALL_HINT}") from None
    return distributed


def _fsspec(url: str):
    try:
        import fsspec
    except ImportError:
        raise SigntransError(f"{url}: an output URL needs fsspec, which is not installed: "
                             f"{INSTALL_HINT}") from None
    return fsspec


def check_cluster(spec: str) -> None:
    """Refuse, before anything is read or written, a malformed ``--cluster`` or one that
    cannot run here (Dask not installed).

    Raises:
        OptionError: a malformed value.
        SigntransError: Dask is not installed (with the install hint).
    """
    parse_cluster(spec)
    _distributed()


def parse_cluster(spec: str) -> tuple[str, int | None]:
    """``("local", N)`` for ``local:N``, or ``(address, None)`` for a scheduler's address
    (``tcp://host:8786``, ``tls://…``, or ``host:port``, which means tcp).

    Raises:
        OptionError: naming the value.
    """
    text = spec.strip()
    m = re.fullmatch(r"local(?::(\d+))?", text)
    if m:
        n = int(m.group(1)) if m.group(1) else 2
        if not 1 <= n <= MAX_LOCAL_WORKERS:
            raise OptionError(f"--cluster {spec}: local:N needs N between 1 and "
                              f"{MAX_LOCAL_WORKERS}")
        return "local", n
    if re.fullmatch(r"(tcp|tls|ucx|inproc|ws|wss)://[^\s/]+", text):
        return text, None
    if re.fullmatch(r"[A-Za-z0-9.\-\[\]:]+:\d+", text):
        return f"tcp://{text}", None
    raise OptionError(f"--cluster {spec!r}: give local:N (N workers on this machine) or a "
                      "scheduler's address, tcp://HOST:8786")


# -- remote outputs -----------------------------------------------------------------------------
def is_url(path: str) -> bool:
    """Whether ``path`` is a URL (``proto://…``) rather than a local path."""
    return bool(_URL.match(os.fspath(path)))


def _fs(url: str):
    fsspec = _fsspec(url)
    try:
        return fsspec.core.url_to_fs(url)
    except (ImportError, ValueError) as e:  # an unknown protocol, or its package missing
        raise OptionError(f"{url}: fsspec cannot open this URL ({e})") from None


def remote_size(url: str) -> int | None:
    """The size of the file at ``url`` if one is there, else ``None`` (never raises for a
    missing or unreachable file: the item is then redone)."""
    try:
        fs, path = _fs(url)
        info = fs.info(path)
    except (OSError, ValueError, OptionError):
        return None
    except Exception:  # a backend's own errors (credentials, network): not proved done
        return None
    if info.get("type") not in ("file", None):
        return None
    size = info.get("size")
    return size if isinstance(size, int) else None


def make_remote_folder(url: str) -> None:
    """Create the output folder at ``url`` (a no-op on object stores, which have none)."""
    fs, path = _fs(url)
    try:
        fs.makedirs(path, exist_ok=True)
    except Exception as e:
        raise OutputError(f"{url}: cannot create the output folder ({e})") from None


def upload_atomic(local: str | os.PathLike[str], url: str) -> None:
    """Put the local file at ``url`` whole or not at all: upload under a hidden temporary name
    beside the target, then move it over the target.

    Raises:
        OutputError: naming the URL.
    """
    from .fileio import TEMP_MARK

    fs, path = _fs(url)
    head, _, name = path.rpartition("/")
    stem, dot, ext = name.rpartition(".")
    stem, ext = (stem, dot + ext) if stem else (name, "")
    temp = f"{head}/.{stem}.{secrets.token_hex(4)}{TEMP_MARK}{ext}" if head else \
        f".{stem}.{secrets.token_hex(4)}{TEMP_MARK}{ext}"
    try:
        fs.put_file(os.fspath(local), temp)
        fs.mv(temp, path)
    except BaseException as e:
        with contextlib.suppress(Exception):
            if fs.exists(temp):
                fs.rm(temp)
        if not isinstance(e, Exception):
            raise
        raise OutputError(f"{url}: cannot write ({e})") from None


class RemoteManifest:
    """The batch's manifest at a URL: the local :class:`~signtrans.batch.Manifest` on a
    copy downloaded at the start, uploaded whole (temporary name, then move) at most every
    :data:`MANIFEST_SYNC_S` seconds and at the end.

    Object stores have no locks: two batches run at once on one remote folder are not
    detected (each would redo the other's items, and the later upload wins).
    """

    def __init__(self, url: str) -> None:
        from .batch import Manifest

        self.url = url
        self.path = url
        fs, path = _fs(url)
        self._dir = tempfile.mkdtemp(prefix="signtrans-manifest-")
        local = Path(self._dir, "manifest.jsonl")
        try:
            try:
                data = fs.cat_file(path)
            except FileNotFoundError:
                data = b""
            except Exception as e:
                raise OutputError(f"{url}: cannot read the manifest ({e})") from None
            local.write_bytes(data)
            self._local = Manifest(local)
        except BaseException:
            shutil.rmtree(self._dir, ignore_errors=True)
            raise
        self.latest = self._local.latest
        self._synced = time.monotonic()
        self._dirty = False

    def append(self, record: dict) -> None:
        self._local.append(record)
        self._dirty = True
        if time.monotonic() - self._synced >= MANIFEST_SYNC_S:
            self.sync()

    def sync(self) -> None:
        if self._dirty:
            upload_atomic(self._local.path, self.url)
            self._dirty = False
        self._synced = time.monotonic()

    def close(self) -> None:
        try:
            self.sync()
        finally:
            self._local.close()
            shutil.rmtree(self._dir, ignore_errors=True)


# -- the worker side ------------------------------------------------------------------------
_local = threading.local()
_checked_data: dict[tuple, str] = {}
_checked_lock = threading.Lock()


class _Cancelled(SigntransError):
    """The item's task was cancelled (the client stopped the batch) while it rendered."""


def _cancel_check() -> Callable[[], None]:
    """A function that raises :class:`_Cancelled` once this task is cancelled: the worker
    marks a cancelled task in its own state, so checking costs no message."""
    try:
        from distributed import get_worker

        worker = get_worker()
        key = worker.get_current_task()
    except (ImportError, ValueError, AttributeError):
        return lambda: None
    last = [0.0]

    def check() -> None:
        now = time.monotonic()
        if now - last[0] < CANCEL_POLL_S:
            return
        last[0] = now
        ts = worker.state.tasks.get(key)
        if ts is None or ts.state in ("cancelled", "released", "forgotten"):
            raise _Cancelled("cancelled")

    return check


def _worker_pipeline(config: tuple):
    """This thread's pipeline for ``config`` (made on first use and kept: the lexicon, the
    avatar and the GL context are loaded once per worker, not once per item)."""
    from .pipeline import Pipeline

    lexicon_dir, model_cfg, options, _settings, data = config
    key = (lexicon_dir and os.fspath(lexicon_dir), model_cfg and os.fspath(model_cfg),
           repr(options))
    with _checked_lock:
        if key not in _checked_data:
            from .batch import data_fingerprint

            _checked_data[key] = data_fingerprint(lexicon_dir, model_cfg)
    if _checked_data[key] != data:
        raise OptionError("this worker's lexicon or avatar files differ from the client's "
                          "(install the same signtrans and data on every worker, or give "
                          "--lexicon/--model paths that all of them share)")
    held = getattr(_local, "pipeline", None)
    if held is None or held[0] != key:
        if held is not None:
            held[1].close()
        _local.pipeline = (key, Pipeline(lexicon_dir, model_cfg, options))
    return _local.pipeline[1]


def render_item(job, config: tuple) -> dict:
    """A Dask task: render one job on this worker; the record's fields, with the worker's
    address and process id. A failed item is a record (``status: failed``), not an
    exception, so that a deterministic failure is not run again on other workers."""
    from .batch import run_job

    t0 = time.monotonic()
    try:
        pipeline = _worker_pipeline(config)
    except SigntransError as e:
        fields = {"status": "failed", "error": str(e), "duration": None}
    except Exception as e:  # a bug, or a broken installation on this worker
        fields = {"status": "failed", "error": f"internal error ({type(e).__name__}: {e})",
                  "duration": None}
    else:
        fields = run_job(job, pipeline, config[3], should_stop=_cancel_check())
    # The render's own time; the worker's first item also loaded its pipeline.
    fields.setdefault("seconds", round(time.monotonic() - t0, 3))
    try:
        from distributed import get_worker

        fields["worker"] = get_worker().address
    except (ImportError, ValueError):
        fields["worker"] = None
    fields["pid"] = os.getpid()
    return fields


# -- the client side --------------------------------------------------------------------------
@contextlib.contextmanager
def _sigint_blocked() -> Iterator[None]:
    """Start local workers with SIGINT blocked (they inherit the mask): a Ctrl-C at the
    terminal reaches the whole process group, and the client alone decides what stops; the
    workers are closed by it."""
    # Multiprocessing's resource tracker, on its first start, unblocks SIGINT in the thread
    # that started it instead of restoring the mask: started first, outside the block.
    with contextlib.suppress(Exception):
        from multiprocessing import resource_tracker

        resource_tracker.ensure_running()
    from .batch import _signals_blocked

    with _signals_blocked({signal.SIGINT}):
        yield


@contextlib.contextmanager
def open_client(spec: str, *, verbose: bool = False) -> Iterator[tuple]:
    """``(client, info, close)``: a connected :class:`distributed.Client`, its
    :class:`ClusterInfo`, and a function that ends both early; a local cluster is started
    for ``local:N`` and shut down at the end.

    Raises:
        OptionError: dask is not installed, or the spec is malformed.
        OutputError: the scheduler cannot be reached.
    """
    address, n = parse_cluster(spec)
    distributed = _distributed()
    import dask

    quiet = logging.DEBUG if verbose else logging.CRITICAL
    if not verbose:
        # A killed worker, a closing cluster: Dask logs them as warnings and errors on stderr,
        # where the batch's own records and one-line errors say it already.
        for name in ("distributed", "distributed.nanny", "distributed.scheduler",
                     "distributed.worker", "distributed.core", "distributed.client"):
            logging.getLogger(name).setLevel(logging.CRITICAL)
    cluster = None
    try:
        if n is not None:
            # No silent reruns on the scheduler: the client's one retry after a worker died
            # is what the manifest records (as with -j). Workers get this process's own
            # environment, as -j workers do: Dask's default MALLOC_TRIM_THRESHOLD_=65536
            # hands freed frame buffers back to the kernel at once, measured at +1 to 1.7 s
            # of system CPU per 640x360 sentence (0.4 s without), and its OMP/MKL limits
            # would make its renders differ from -j in speed. The workers' statistical
            # profiler (every thread's stack sampled each 10 ms) and the system monitors
            # (twice a second) cost 14 % more CPU per second of video than -j in the
            # 40-sentence benchmark; the batch keeps its own per-item timings instead.
            with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                                  "distributed.nanny.pre-spawn-environ": {},
                                  **WORKER_QUIET}), \
                    _sigint_blocked():
                cluster = distributed.LocalCluster(
                    n_workers=n, threads_per_worker=1, processes=True,
                    dashboard_address=":0", silence_logs=quiet)
            client = distributed.Client(cluster, set_as_default=False)
        else:
            try:
                client = distributed.Client(address, timeout=10, set_as_default=False)
            except (OSError, TimeoutError) as e:
                raise OutputError(f"--cluster {spec}: cannot reach the scheduler "
                                  f"({e})") from None
    except BaseException:
        if cluster is not None:
            with contextlib.suppress(Exception):
                cluster.close()
        raise
    def close(now: bool = False) -> None:
        """Disconnect, and shut a local cluster's workers down (idempotent); ``now`` kills
        them first (after Ctrl-C: a cancelled item may still be in a step that does not
        look at its task's state, and a graceful close would wait 4 s for it)."""
        if now and cluster is not None:
            for nanny in list(getattr(cluster, "workers", {}).values()):
                with contextlib.suppress(Exception):
                    nanny.auto_restart = False
                    os.kill(nanny.process.process.pid, signal.SIGKILL)
        with contextlib.suppress(Exception):
            client.close()
        if cluster is not None:
            with contextlib.suppress(Exception):
                cluster.close()

    try:
        info = client.scheduler_info()
        dashboard = (client.dashboard_link
                     if "dashboard" in info.get("services", {}) and _has_bokeh(client) else None)
        yield client, ClusterInfo(client.scheduler.address, len(info.get("workers", {})),
                                  dashboard), close
    finally:
        close()


def _bokeh_importable() -> bool:
    import importlib.util

    return importlib.util.find_spec("bokeh") is not None


def _has_bokeh(client) -> bool:
    """Whether the scheduler serves a dashboard (without bokeh its link shows only a page
    that says to install it)."""
    try:
        return bool(client.run_on_scheduler(_bokeh_importable))
    except Exception:
        return True  # cannot ask: the link is the best guess


def run_on_cluster(runner, todo: list, initargs: tuple, spec: str, *,
                   on_cluster: Callable[[ClusterInfo], None] | None = None,
                   verbose: bool = False) -> None:
    """Run ``todo`` (jobs not already done) as Dask tasks; ``runner`` (the batch's) records
    each outcome. ``initargs`` is the batch's ``(lexicon_dir, model_cfg, options, settings)``.
    """
    from .batch import _record, _remove_partials, data_fingerprint

    lexicon_dir, model_cfg, options, settings = initargs
    config = (lexicon_dir, model_cfg, options, settings, data_fingerprint(lexicon_dir, model_cfg))
    with open_client(spec, verbose=verbose) as (client, info, close):
        if on_cluster:
            on_cluster(info)
        from distributed import as_completed
        from distributed.scheduler import KilledWorker

        # Longest text first: a long item started last would finish alone, long after the rest.
        waiting = deque(sorted(todo, key=lambda j: len(j.text), reverse=True))
        tasks: dict = {}  # the futures in flight → (job, attempt, note)
        batch_id = secrets.token_hex(4)

        def submit(job, attempt: int, note: str | None):
            future = client.submit(render_item, job, config, pure=False,
                                   key=f"signtrans-{batch_id}-{job.key[:12]}-{attempt}")
            tasks[future] = (job, attempt, note)
            pending.add(future)

        def top_up() -> None:
            """As many items in flight as the cluster has threads now (workers may come and
            go), and no more: the scheduler would hand a worker a second item to hold
            behind the one it renders, and a worker that dies would take both with it."""
            try:
                slots = sum(client.nthreads().values())
            except Exception:
                slots = 0
            while waiting and len(tasks) < max(slots, 1):
                submit(waiting.popleft(), 1, None)

        pending = as_completed([], loop=client.loop)
        top_up()

        def end(future) -> None:
            """Record the item of a task that ended (or resubmit it once its worker died)."""
            job, attempt, note = tasks[future]
            try:
                fields = future.result()
            except KilledWorker as e:
                worker = getattr(getattr(e, "last_worker", None), "address", "a worker")
                why = f"worker {worker} died"
                _remove_partials(job)
                if attempt == 1:
                    submit(job, 2, why)
                    return
                runner.record(_record(job, "failed", attempts=attempt, worker=worker,
                                      retried_after=note,
                                      error=f"the worker died twice ({note}; then {why})"))
                return
            except Exception as e:  # the task could not run there (unpicklable, import)
                runner.record(_record(job, "failed", attempts=attempt, worker=None,
                                      error=f"the cluster could not run it "
                                            f"({type(e).__name__}: {e})"))
                return
            if fields.get("status") == "finished":
                _check_visible(job, fields)
            extra = {"retried_after": note} if note else {}
            runner.record(_record(job, attempts=attempt, **extra, **fields))

        try:
            for future in pending:
                end(future)
                # only now: an interrupt while it was being recorded finds it still in flight
                del tasks[future]
                top_up()
        except BaseException:
            from .batch import _signals_ignored

            with _signals_ignored():
                in_flight = _cancel(client, tasks)
                ended = []  # items that finished before the signal, not yet recorded
                for future in list(tasks):
                    with contextlib.suppress(Exception):
                        if future.status == "finished":
                            ended.append((tasks[future], future.result(timeout=1)))
                            if future in in_flight:
                                in_flight.remove(future)
                close(now=True)  # a local cluster's workers end: their temporaries unlocked
                for (job, attempt, note), fields in ended:
                    extra = {"retried_after": note} if note else {}
                    with contextlib.suppress(OutputError):
                        runner.record(_record(job, attempts=attempt, **extra, **fields))
                for job, attempt, note in (tasks[f] for f in in_flight):
                    _remove_partials(job)
                    extra = {"retried_after": note} if note else {}
                    with contextlib.suppress(OutputError):
                        runner.record(_record(job, "interrupted", attempts=attempt,
                                              worker=None, **extra))
            raise


def _check_visible(job, fields: dict) -> None:
    """A finished output must be where this machine (which checks "done" on the next run)
    sees it: a worker on another machine writing into its own local folder is a failure."""
    from .batch import output_size

    for target, key in ((job.output, "bytes"), (job.subtitles, "subtitles_bytes")):
        if target and output_size(target) != fields.get(key):
            fields.update(status="failed", error=(
                f"written by worker {fields.get('worker')} but not found here: the output "
                "folder must be one that every worker and this machine share (a shared "
                "folder or a URL such as s3://…)"))
            return


def _cancel(client, tasks: dict) -> list:
    """Ctrl-C: cancel every task not finished and give the items in flight a moment to
    discard their outputs; returns the futures of those items."""
    futures = list(tasks)
    try:
        processing = {k for keys in client.processing().values() for k in keys}
    except Exception:
        processing = set()
    with contextlib.suppress(Exception):
        # not the finished ones: their results (items just done) are still to be recorded
        client.cancel([f for f in futures if not f.done()], force=True)
    in_flight = [f for f in futures if f.key in processing]
    deadline = time.monotonic() + CANCEL_GRACE_S
    while in_flight and time.monotonic() < deadline:
        try:
            still = {k for keys in client.processing().values() for k in keys}
        except Exception:
            break
        if not any(f.key in still for f in in_flight):
            break
        time.sleep(0.1)
    return in_flight
