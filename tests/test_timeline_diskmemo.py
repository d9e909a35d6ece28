"""The build memo on disk (signtrans/motion/memofile.py): a new process starts warm, and a warm
start gives the same timeline to the bit as a cold one; anything that could make a stored
entry wrong for this build (another skeleton, other sites, other code) is another file, and
a damaged file, a disabled or unwritable cache only cost speed."""

from __future__ import annotations

import copy
import logging
import os
import subprocess
from dataclasses import replace
from functools import cache

import numpy as np
import pytest
from motion_support import clip, flex, keyframe, pause, place, sign, synthetic_skeleton

import signtrans.motion.timeline as timeline
from signtrans.motion import Timeline, memofile
from signtrans.motion.memofile import DiskMemo

SK = synthetic_skeleton()


@pytest.fixture(autouse=True)
def cache_home(tmp_path, monkeypatch):
    home = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    monkeypatch.delenv("SIGNTRANS_NO_CACHE", raising=False)
    monkeypatch.setattr(memofile, "ENABLED", True)  # off elsewhere in the suite (conftest)
    return home


def _items(offset=(-0.25, -0.35, 1.35)):
    """A X A . A: the placed sign A three times (the transitions into it get via keys, the
    pause a settle), X with the other hand."""
    a = clip("A", keyframe(0, placements=[place("P", offset, palm=(0, -1, 0))],
                           PUKazovacekA=flex("PUKazovacekA", 30)),
             keyframe(300, placements=[place("P", (-0.2, -0.35, 1.4))]))
    x = clip("X", keyframe(0, LUKazovacekA=flex("LUKazovacekA", 40)),
             keyframe(300, LUKazovacekA=flex("LUKazovacekA", 10)))
    return [(sign("A", "a", 0), [a]), (sign("X", "x", 1), [x]), (sign("A", "a", 2), [a]),
            (pause(".", 3), []), (sign("A", "a", 4), [a])]


def _counting(monkeypatch):
    """Count the placement and via solves from here on."""
    calls = {"place": 0, "via": 0}
    real_place, real_via = timeline._place, timeline._add_via

    def place_(*a):
        calls["place"] += 1
        return real_place(*a)

    def via(*a, **k):
        calls["via"] += 1
        return real_via(*a, **k)

    monkeypatch.setattr(timeline, "_place", place_)
    monkeypatch.setattr(timeline, "_add_via", via)
    return calls


def _same(a: Timeline, b: Timeline) -> None:
    assert a.keys == b.keys
    np.testing.assert_array_equal(a.times, b.times)
    np.testing.assert_array_equal(a.key_poses, b.key_poses)
    np.testing.assert_array_equal(a.sample(25.0), b.sample(25.0))


OTHER = (-0.22, -0.33, 1.33)  # A's first placement moved


@cache
def _cold(offset=None) -> Timeline:
    """The timeline built without any memo (kept: the tests only read it)."""
    return Timeline.build(_items() if offset is None else _items(offset), SK)


@cache
def _built_memo(offset=None) -> dict:
    """The memo one build of the items leaves (kept: saving only reads it)."""
    memo: dict = {}
    Timeline.build(_items() if offset is None else _items(offset), SK, memo=memo)
    return memo


def _warm_process(offset=None) -> DiskMemo:
    """What a process does: load what the file holds, build, save."""
    disk = DiskMemo(SK, None)
    disk.load({})
    assert disk.save(_built_memo(offset))
    return disk


def test_a_new_process_starts_warm_and_builds_the_same_timeline_to_the_bit(monkeypatch):
    items = _items()
    cold = _cold()
    disk = _warm_process()
    assert disk.path.is_file() and disk.path.parent.name == "motion"
    # a later process: its own skeleton object, equal in content, and an empty memo
    skeleton = copy.deepcopy(SK)
    memo: dict = {}
    later = DiskMemo(skeleton, None)
    assert later.path == disk.path
    assert later.load(memo) > 0 and memo["ready"] is not None
    calls = _counting(monkeypatch)
    warm = Timeline.build(items, skeleton, memo=memo)
    assert calls == {"place": 0, "via": 0}
    _same(warm, cold)
    # nothing new: nothing written
    assert not later.save(memo)


def test_a_changed_entry_misses_and_builds_what_a_cold_build_gives(monkeypatch):
    _warm_process()
    changed = _items(OTHER)
    cold = _cold(OTHER)
    memo: dict = {}
    DiskMemo(SK, None).load(memo)
    calls = _counting(monkeypatch)
    warm = Timeline.build(changed, SK, memo=memo)
    assert calls["place"] >= 1  # the moved placement is solved, not taken from the file
    _same(warm, cold)


def test_another_skeleton_other_sites_or_other_code_is_another_file(monkeypatch):
    first = _warm_process()
    moved = replace(SK, translation=SK.translation + np.array([0.0, 0.0, 1e-9]))
    assert DiskMemo(moved, None).path != first.path
    assert DiskMemo(moved, None).load({}) == 0
    assert DiskMemo(SK, {"chest": np.zeros(3)}).path != first.path
    assert DiskMemo(SK, {"chest": np.zeros(3)}).path != DiskMemo(SK, {"chest": np.ones(3)}).path
    monkeypatch.setattr(memofile, "_code_digest", lambda: b"other code")
    assert DiskMemo(SK, None).path != first.path
    assert DiskMemo(SK, None).load({}) == 0


def test_the_code_digest_covers_the_motion_and_character_sources():
    package = memofile.Path(memofile.__file__).resolve().parent.parent
    covered = {p.relative_to(package).as_posix() for pattern in memofile._SOURCES
               for p in package.glob(pattern)}
    for name in ("motion/timeline.py", "motion/ik.py", "motion/clearance.py",
                 "motion/contact.py", "motion/posture.py", "character/kinematics.py",
                 "character/sites.py", "character/skinning.py", "rotation.py", "spatial.py"):
        assert name in covered


@pytest.mark.parametrize("damage", ["garbage", "truncated", "flipped", "foreign", "empty"])
def test_a_damaged_file_is_ignored_and_rewritten(monkeypatch, damage):
    items = _items()
    cold = _cold()
    path = _warm_process().path
    data = path.read_bytes()
    if damage == "garbage":
        path.write_bytes(b"not a zip at all")
    elif damage == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "flipped":
        # a byte in the middle of the stored poses: the zip's CRC-32 catches it
        at = len(data) // 3
        path.write_bytes(data[:at] + bytes([data[at] ^ 0x10]) + data[at + 1:])
    elif damage == "foreign":
        np.savez(path, meta=np.frombuffer(b'{"format": 2, "key": "x"}', np.uint8),
                 blob=np.zeros(3, np.uint8), poses=np.zeros((1, len(SK), 4)))
    else:
        path.write_bytes(b"")
    memo: dict = {}
    disk = DiskMemo(SK, None)
    assert disk.load(memo) == 0
    _same(Timeline.build(items, SK, memo=memo), cold)
    assert disk.save(memo)  # rewritten whole
    assert DiskMemo(SK, None).load({}) > 0


def test_a_file_with_poses_that_are_not_finite_is_ignored():
    # a well-formed file (its CRCs right) whose poses are NaN: not taken as solved poses
    path = _warm_process().path
    with np.load(path) as npz:
        members = dict(npz)
    members["poses"][..., 0] = np.nan
    np.savez(path, **members)
    assert DiskMemo(SK, None).load({}) == 0


def test_no_cache_writes_nothing(monkeypatch, cache_home):
    monkeypatch.setenv("SIGNTRANS_NO_CACHE", "1")
    memo: dict = {}
    disk = DiskMemo(SK, None)
    assert disk.path is None and disk.load(memo) == 0
    Timeline.build(_items(), SK, memo=memo)
    assert not disk.save(memo)
    assert not cache_home.exists()


def test_an_unwritable_folder_only_costs_speed(monkeypatch, tmp_path, caplog):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    # a cache "folder" under a plain file cannot be created, even by root
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker / "cache"))
    items = _items()
    memo: dict = {}
    disk = DiskMemo(SK, None)
    assert disk.load(memo) == 0
    built = Timeline.build(items, SK, memo=memo)
    with caplog.at_level(logging.WARNING, logger="signtrans.cache"):
        assert not disk.save(memo)
    assert any("cannot write the motion memo" in r.getMessage() for r in caplog.records)
    _same(built, _cold())


def test_two_workers_saving_at_once_keep_both_their_entries():
    one, other = _items(), _items(OTHER)
    memos = [{}, {}]
    disks = [DiskMemo(SK, None), DiskMemo(SK, None)]
    for disk, memo in zip(disks, memos, strict=True):
        disk.load(memo)  # both start before either saves
    for disk, memo, items in zip(disks, memos, (one, other), strict=True):
        Timeline.build(items, SK, memo=memo)
        assert disk.save(memo)
    merged: dict = {}
    DiskMemo(SK, None).load(merged)
    for memo in memos:
        assert set(memo["placed"]) <= set(merged["placed"])
        assert set(memo["routed"]) <= set(merged["routed"])


def test_the_file_stays_bounded(monkeypatch):
    monkeypatch.setattr(timeline, "_MEMO_SIZE", 2)
    _warm_process()
    _warm_process(OTHER)
    memo: dict = {}
    DiskMemo(SK, None).load(memo)
    assert 0 < len(memo["placed"]) <= 2 and 0 < len(memo["routed"]) <= 2


def test_old_files_are_trimmed_least_recently_used_first(monkeypatch):
    first = _warm_process().path
    os.utime(first, (1_000_000, 1_000_000))
    monkeypatch.setattr(memofile, "MAX_CACHE_BYTES", first.stat().st_size + 1)
    monkeypatch.setattr(memofile, "_code_digest", lambda: b"newer code")
    second = _warm_process().path
    assert second.is_file() and not first.exists()


@pytest.mark.slow
def test_the_command_line_starts_warm_from_the_disk_memo(signtrans_exe, tmp_path):
    """Two runs of ``--json``: the second loads what the first solved, says so under
    ``--verbose``, and prints the same timing to the character."""
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache")}
    env.pop("SIGNTRANS_NO_CACHE", None)
    runs = [subprocess.run(signtrans_exe + ["--json", "-v", "Jedu do Jihlavy."], env=env,
                           capture_output=True, text=True, timeout=300) for _ in range(2)]
    for r in runs:
        assert r.returncode == 0, r.stderr
    reports = [[line for line in r.stderr.splitlines() if line.startswith("motion memo ")]
               for r in runs]
    assert len(reports[0]) == len(reports[1]) == 1, [r.stderr for r in runs]
    assert ": 0 placements and vias loaded" in reports[0][0]
    assert ": 0 placements" not in reports[1][0]
    assert runs[0].stdout == runs[1].stdout
    files = list((tmp_path / "cache" / "signtrans" / "motion").glob("memo-*.npz"))
    assert len(files) == 1
    # switched off: nothing loaded, nothing written, and the same timing
    off = subprocess.run(signtrans_exe + ["--json", "-v", "Jedu do Jihlavy."],
                         env={**env, "SIGNTRANS_NO_CACHE": "1",
                              "XDG_CACHE_HOME": str(tmp_path / "off")},
                         capture_output=True, text=True, timeout=300)
    assert off.returncode == 0 and off.stdout == runs[0].stdout
    assert "motion memo: off" in off.stderr
    assert not (tmp_path / "off" / "signtrans" / "motion").exists()


def test_a_full_memo_drops_its_oldest_half_not_all_of_it(monkeypatch):
    # a memo loaded full from disk, and one more sentence: the next build must still find
    # the loaded entries it meets (a full memo used to start afresh)
    monkeypatch.setattr(timeline, "_MEMO_SIZE", 4)
    memo: dict = {}
    placed, routed = timeline._memo(memo, SK, None)
    placed.update({("old", i): i for i in range(5)})
    routed.update({("old", i): i for i in range(3)})
    placed, routed = timeline._memo(memo, SK, None)
    assert list(placed) == [("old", 3), ("old", 4)]  # the newest half of the size
    assert len(routed) == 3  # not over the size: untouched


def test_every_field_of_a_placement_is_in_its_memo_key(monkeypatch):
    # a field added to the placement later (as contact was) must tell two placements apart
    # in the memo, which now outlives the process, without anyone extending a list of fields
    from dataclasses import dataclass

    from signtrans.lexicon.keyframes import HandPlacement

    @dataclass(frozen=True, eq=False)
    class Wider(HandPlacement):
        reach: float = 0.0

    solved = []
    monkeypatch.setattr(timeline, "_place", lambda sk, pose, placement, *a: solved.append(
        placement.reach))
    placed: dict = {}
    pose = np.zeros((len(SK), 4))
    for reach in (0.0, 0.1, 0.0):
        timeline._place_once(placed, SK, pose, Wider("P", None, np.zeros(3), reach=reach),
                             None, None, None)
    assert solved == [0.0, 0.1]
    # the source line is not part of it: the same placement on another line is a hit
    timeline._place_once(placed, SK, pose, Wider("P", None, np.zeros(3), line=7), None, None,
                         None)
    assert solved == [0.0, 0.1]
