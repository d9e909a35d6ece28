"""How long a clean refusal of hostile input takes, and its peak memory (issue 11: < 1 s and
< 300 MB each, items 5 to 13).

Each case of ``tests/data/hostile/`` (and the FIFO, ``/dev/zero`` and big-file cases that
``tests/test_hostile.py`` makes) runs through the cold console script; the figures are the
median wall and CPU time of three runs and the child's peak resident memory (on a shared
machine the CPU time is the steadier figure). For scale, two baselines:
``signtrans --version`` (start-up and argument parsing only) and a successful ``--json`` of the
same word with the sound test lexicon and the bundled avatar.
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HOSTILE = ROOT / "tests" / "data" / "hostile"
LEXICON = ROOT / "tests" / "data" / "lexicon"
ANNA = ROOT / "models" / "anna"


def _signtrans() -> list[str]:
    exe = shutil.which("signtrans")
    return [exe] if exe else [sys.executable, "-m", "signtrans"]


_TIME = shutil.which("time", path="/usr/bin:/bin")  # GNU time: the child's own peak RSS


def _once(cmd: list[str]) -> tuple[float, float, float, int]:
    """Wall seconds, CPU seconds (user + system), peak RSS in MB and exit status of one run.

    The peak comes from GNU time where there is one: the rusage of a child forked from this
    process starts from this process's own peak, which would hide a small child's.
    """
    with tempfile.NamedTemporaryFile("r") as rss:
        wrapped = [_TIME, "-f", "%U %S %M", "-o", rss.name, *cmd] if _TIME else cmd
        t0 = time.perf_counter()
        p = subprocess.Popen(wrapped, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        if _TIME:
            user, system, kb = (float(x) for x in rss.read().split()[-3:])
        else:
            user, system, kb = usage.ru_utime, usage.ru_stime, usage.ru_maxrss
    return wall, user + system, kb / 1024, p.returncode


def _measure(cmd: list[str], runs: int = 3) -> tuple[float, float, float, int]:
    results = [_once(cmd) for _ in range(runs)]
    return (statistics.median(r[0] for r in results), statistics.median(r[1] for r in results),
            max(r[2] for r in results), results[-1][3])


def _lexicon(tmp: Path, name: str, sign: Path | None = None, index: Path | None = None) -> Path:
    lex = tmp / name
    shutil.copytree(LEXICON, lex)
    if sign is not None:
        shutil.copyfile(sign, lex / "signs" / "AHOJ.xml")
    if index is not None:
        shutil.copyfile(index, lex / "index.txt")
    return lex


def _model(tmp: Path, name: str, part: Path) -> Path:
    d = tmp / name
    d.mkdir()
    for f in ANNA.iterdir():
        (d / f.name).symlink_to(f)
    shutil.copyfile(part, d / part.name)
    if part.suffix == ".cfg":
        return d / part.name
    skeleton = part.name if part.suffix in (".xsf", ".csf") else "anna.xsf"
    mesh = "anna.xmf" if part.suffix in (".xsf", ".csf") else part.name
    materials = "".join(f"material={m.name}\n" for m in sorted(ANNA.glob("*.xrf")))
    cfg = d / "case.cfg"
    cfg.write_text(f"skeleton={skeleton}\nmesh={mesh}\n{materials}", encoding="utf-8")
    return cfg


def main() -> None:
    st = _signtrans()
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        cases: list[tuple[str, list[str]]] = []
        sound = _lexicon(tmp, "sound")
        _once(st + ["--json", "--lexicon", str(sound), "ahoj"])  # caches (lemmas, avatar)
        baselines = [("signtrans --version", st + ["--version"]),
                     ("--json ahoj (sound lexicon, bundled avatar)",
                      st + ["--json", "--lexicon", str(sound), "ahoj"])]
        for i, sign in enumerate(sorted((HOSTILE / "signs").glob("*.xml"))):
            lex = _lexicon(tmp, f"s{i}", sign=sign)
            cases.append((f"sign {sign.name}: --json", st + ["--json", "--lexicon", str(lex),
                                                           "ahoj"]))
        lex = _lexicon(tmp, "fifo")
        (lex / "signs" / "AHOJ.xml").unlink()
        os.mkfifo(lex / "signs" / "AHOJ.xml")
        cases.append(("sign FIFO: --json", st + ["--json", "--lexicon", str(lex), "ahoj"]))
        for n in (100_000, 1_000_000):
            lex = _lexicon(tmp, f"big{n}")
            (lex / "signs" / "AHOJ.xml").write_bytes(
                b'<keyframes gloss="AHOJ">' + b'<keyframe time="20"/>' * n + b"</keyframes>")
            cases.append((f"sign of {n:,} keyframes: --json",
                          st + ["--json", "--lexicon", str(lex), "ahoj"]))
            cases.append((f"sign of {n:,} keyframes: lexicon check",
                          st + ["lexicon", "check", str(lex)]))
        for index, word in (("compound-doubling.txt", "bomba"),
                            ("compound-chain-2000.txt", "hloubka"), ("nul-in-gloss.txt", "bomba")):
            lex = _lexicon(tmp, index, index=HOSTILE / "index" / index)
            cases.append((f"index {index}: --gloss", st + ["--gloss", "--lexicon", str(lex), word]))
            cases.append((f"index {index}: lexicon check", st + ["lexicon", "check", str(lex)]))
        lex = _lexicon(tmp, "zero")
        (lex / "index.txt").unlink()
        (lex / "index.txt").symlink_to("/dev/zero")
        cases.append(("index.txt -> /dev/zero: --gloss",
                      st + ["--gloss", "--lexicon", str(lex), "ahoj"]))
        for i, part in enumerate(sorted((HOSTILE / "cal3d").iterdir())):
            if part.name.startswith("empty-submesh"):
                continue  # valid: loads
            cfg = _model(tmp, f"m{i}", part)
            cases.append((f"model {part.name}: --json",
                          st + ["--json", "--model", str(cfg), "ahoj"]))
        print(f"{'case':<58} {'wall':>7} {'CPU':>7} {'peak RSS':>9}  exit")
        for label, cmd in baselines + cases:
            wall, cpu, rss, code = _measure(cmd)
            print(f"{label:<58} {wall:6.2f}s {cpu:6.2f}s {rss:7.0f}MB  {code}")


if __name__ == "__main__":
    main()
