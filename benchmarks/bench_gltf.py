"""glTF export and web player: export time (CPU), keys, file and folder sizes.

Targets (issue 17): the player folder of a 10-second text under 5 MB, three.js included; the
animation within 1 mm at the skin (the keys this costs are what is printed). CPU time is given
beside wall time because the wall clock is unreliable on a shared machine.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

TEXTS = {
    "Jedu do Jihlavy": "Jedu do Jihlavy",
    "10 s text": "Dobrý den, jedu vlakem do Jihlavy a potom do Prahy. Jak se máš?",
}


def main() -> None:
    from signtrans.output.gltf import export_gltf
    from signtrans.pipeline import Pipeline
    from signtrans.player import write_player

    with Pipeline() as pipe, tempfile.TemporaryDirectory() as tmp:
        for label, text in TEXTS.items():
            timeline = pipe.timeline(pipe.plan(text))
            glb = Path(tmp) / "a.glb"
            w0, c0 = time.perf_counter(), time.process_time()
            result = export_gltf(timeline, pipe.model, glb)
            w1, c1 = time.perf_counter(), time.process_time()
            player = write_player(glb, Path(tmp) / "player")
            w2 = time.perf_counter()
            print(f"{label}: {timeline.duration:.2f} s of signing, {result.keys} keys x "
                  f"{result.channels} bones, glb {result.bytes / 1e6:.2f} MB; export "
                  f"{c1 - c0:.2f} s CPU ({w1 - w0:.2f} s wall); player folder "
                  f"{player.bytes / 1e6:.2f} MB (target < 5 MB for 10 s) in {w2 - w1:.2f} s")


if __name__ == "__main__":
    main()
