"""Import time of signtrans: cold ``python3 -c "import signtrans"`` wall time and the top
offenders of ``python -X importtime``. Target: under 0.3 s (design §7: data and heavy
dependencies load lazily).

    python3 benchmarks/bench_import.py
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET_S = 0.3
RUNS = 9


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


def wall_time(code: str, runs: int = RUNS) -> float:
    """Median wall time of ``python3 -c code`` in a fresh process."""
    env = _env()
    subprocess.run([sys.executable, "-c", code], env=env, check=True)  # warm the .pyc files
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], env=env, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def import_offenders(module: str, top: int = 8) -> list[tuple[int, int, str]]:
    """``(self µs, cumulative µs, name)`` of the slowest imports, by cumulative time."""
    out = subprocess.run([sys.executable, "-X", "importtime", "-c", f"import {module}"],
                         env=_env(), check=True, capture_output=True, text=True).stderr
    rows = []
    for line in out.splitlines():
        if not line.startswith("import time:") or "self [us]" in line:
            continue
        self_us, cum_us, name = (part.strip() for part in line[len("import time:"):].split("|"))
        rows.append((int(self_us), int(cum_us), name.strip()))
    rows.sort(key=lambda r: -r[1])
    return rows[:top]


def main() -> None:
    bare = wall_time("pass")
    full = wall_time("import signtrans")
    print(f"python3 startup (-c pass):          {bare * 1000:7.1f} ms (median of {RUNS})")
    print(f"python3 -c 'import signtrans':      {full * 1000:7.1f} ms "
          f"(signtrans adds {(full - bare) * 1000:.1f} ms; target < {TARGET_S * 1000:.0f} ms: "
          f"{'OK' if full < TARGET_S else 'OVER'})")
    for module in ("signtrans.character.kinematics", "signtrans.character.cal3d"):
        t = wall_time(f"import {module}", runs=5)
        print(f"import {module + ':':34s}{t * 1000:7.1f} ms (numpy included)")
    print("top imports of 'import signtrans' by cumulative time (self µs, cumulative µs):")
    for self_us, cum_us, name in import_offenders("signtrans"):
        print(f"  {self_us:8d} {cum_us:8d}  {name}")


if __name__ == "__main__":
    main()
