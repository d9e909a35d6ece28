"""Live streams (issue 16, item 4): ``signtrans TEXT -o - --every-frame`` at the stream
default size (640x360), read as fast as possible from the pipe.

Figures: seconds from the process's start to the whole first frame on the pipe, and the
sustained frame rate from the first frame to the last (every frame rendered: the real-time
pacing that repeats frames is off, so this is what the renderer keeps up with), with the
process's CPU time per frame.

Targets: ≥ 30 frames/s sustained (real time is 25); first frame < 0.3 s after start-up.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_cli import _children_cpu, _signtrans  # noqa: E402

TEXT = "Dobrý den. Jmenuji se Jan Novák a jedu do Jihlavy."
WIDTH, HEIGHT = 640, 360


def main() -> None:
    frame = len(b"FRAME\n") + WIDTH * HEIGHT * 3 // 2
    c0 = _children_cpu()
    t0 = time.perf_counter()
    proc = subprocess.Popen(_signtrans() + ["-q", TEXT, "-o", "-", "--every-frame"],
                            stdout=subprocess.PIPE)
    header = proc.stdout.readline()
    arrivals = []
    buf = 0
    while True:
        chunk = proc.stdout.read1(1 << 20)
        if not chunk:
            break
        buf += len(chunk)
        while buf >= frame:
            buf -= frame
            arrivals.append(time.perf_counter())
    proc.wait()
    cpu = _children_cpu() - c0
    if not header.startswith(b"YUV4MPEG2") or len(arrivals) < 2:
        print(f"stream: FAILED (exit {proc.returncode})")
        return
    rate = (len(arrivals) - 1) / (arrivals[-1] - arrivals[0])
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"-o - at {WIDTH}x{HEIGHT}: first frame {arrivals[0] - t0:.2f} s after the process "
          f"started; {len(arrivals)} frames at {rate:.1f} frames/s sustained "
          f"(target ≥ 30), {1000 * cpu / len(arrivals):.1f} CPU-ms/frame for the whole run")


if __name__ == "__main__":
    main()
