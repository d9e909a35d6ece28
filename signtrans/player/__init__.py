"""The web player: a self-contained folder that plays a signtrans glTF asset in the browser.

``write_player("out.glb", "player/")`` writes, into one flat folder:

* ``index.html``, ``player.css``, ``player.js``: the page (play/pause, speed 0.5–1.5×, a
  position slider, one button per sign that replays it, an orbiting camera, keyboard control,
  labelled controls and captions in a live region);
* ``three.bundle.min.js`` and ``three.LICENSE.txt``: three.js with its GLTFLoader and
  OrbitControls, vendored in this package (``vendor/``, made from the npm package by
  ``scripts/vendor-three.sh``), so writing a player needs neither npm nor the network;
* the glb itself, for download or for another viewer, and ``signing.js``, the same glb as
  base64 with the word and sign timings: browsers refuse ``fetch()`` and module scripts on
  ``file://`` pages, and a classic script that defines the data is what works both from the
  disk and from any static host;
* ``captions.vtt``: the words as WebVTT.

The page makes no network request. The folder is written beside its target under a hidden
temporary name and renamed into place when complete; a folder that a previous run wrote (it
holds the marker file ``.signtrans-player``) is replaced, any other non-empty folder is refused.
"""

from __future__ import annotations

import base64
import html
import json
import os
import shutil
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from ..errors import InputFileError, OutputError

__all__ = ["PlayerResult", "write_player", "PAGE_FILES", "MARKER"]

#: The files of the page, copied from this package.
PAGE_FILES = ("index.html", "player.css", "player.js")
_VENDOR_FILES = ("three.bundle.min.js", "three.LICENSE.txt")
#: Written into every player folder, so that a rerun knows it may replace the folder.
MARKER = ".signtrans-player"
#: Largest glb accepted (a signtrans asset of an hour of signing is far below this).
MAX_GLB_BYTES = 256 * 1024 * 1024


@dataclass(frozen=True)
class PlayerResult:
    """What :func:`write_player` wrote: the folder, its files' names and their total size."""

    path: Path
    files: tuple[str, ...]
    bytes: int


def _asset_bytes(source: Path) -> bytes:
    """The asset as glb bytes (a ``.gltf`` with embedded buffers is converted)."""
    try:
        size = source.stat().st_size
        if size > MAX_GLB_BYTES:
            raise InputFileError(f"larger than {MAX_GLB_BYTES // 2**20} MB", source)
        data = source.read_bytes()
    except FileNotFoundError:
        raise InputFileError("no such file", source) from None
    except IsADirectoryError:
        raise InputFileError("is a folder, not a glTF file", source) from None
    except OSError as e:
        raise InputFileError(f"cannot read: {e.strerror or e}", source) from None
    if data[:4] == b"glTF":
        return data
    if source.suffix.lower() == ".gltf":
        from pygltflib import GLTF2, BufferFormat

        try:
            gltf = GLTF2.gltf_from_json(data.decode("utf-8"))
            if any(b.uri and not b.uri.startswith("data:") for b in gltf.buffers):
                raise InputFileError("refers to an external buffer; give a .glb or a .gltf "
                                     "with embedded buffers", source)
            gltf.convert_buffers(BufferFormat.BINARYBLOB)
            return b"".join(gltf.save_to_bytes())
        except InputFileError:
            raise
        except Exception as e:  # pygltflib raises whatever its JSON/dataclass layers raise
            raise InputFileError(f"not a glTF file: {e}", source) from None
    raise InputFileError("not a glTF file (give the .glb or .gltf that signtrans wrote)",
                         source)


def _timings(doc: dict, source: Path) -> dict:
    anims = doc.get("animations") or []
    if not anims:
        raise InputFileError("has no animation to play", source)
    extras = anims[0].get("extras") or {}

    def cues(key):
        out = []
        for c in extras.get(key) or []:
            try:
                out.append({"start": float(c["start"]), "end": float(c["end"]),
                            "text": str(c["text"]), "kind": str(c.get("kind", ""))})
            except (KeyError, TypeError, ValueError):
                raise InputFileError(f"animation extras: a malformed {key} cue {c!r}",
                                     source) from None
        return out

    return {"words": cues("words"), "glosses": cues("glosses")}


def _package_file(name: str) -> bytes:
    here = resources.files(__name__)
    path = here / name if name in PAGE_FILES else here / "vendor" / name
    try:
        return path.read_bytes()
    except OSError:
        raise OutputError(f"the player file {name} is missing from the signtrans package "
                          "(a broken install; scripts/vendor-three.sh makes the three.js bundle)"
                          ) from None


def write_player(glb: str | os.PathLike[str], out_dir: str | os.PathLike[str], *,
                 title: str | None = None, background: str = "#d9dde3") -> PlayerResult:
    """Write the web player for the asset ``glb`` into the folder ``out_dir`` (see the module).

    Raises:
        InputFileError: ``glb`` is missing, unreadable, not glTF, or has no animation.
        OutputError: the folder's parent is missing or not writable, or ``out_dir`` is a
            non-empty folder that is not a player, or a file; nothing is left behind.
    """
    from ..fileio import TempDir, temp_name
    from ..output.gltf import read_glb_json
    from ..output.sink import check_writable_dir, is_directory
    from ..output.subtitles import format_vtt
    from ..render.renderer import parse_background

    source = Path(os.fspath(glb))
    target = Path(os.fspath(out_dir).rstrip("/") or "/")
    text = os.fspath(out_dir)
    parse_background(background)
    if target.exists() and not is_directory(target):
        raise OutputError(f"{text}: exists and is not a folder; the player is a folder")
    if is_directory(target) and any(target.iterdir()) and not (target / MARKER).exists():
        raise OutputError(f"{text}: a folder with other files in it; give a new or empty "
                          "folder (a player folder written before is replaced)")
    check_writable_dir(target.parent if str(target.parent) else Path("."), text)

    data = _asset_bytes(source)
    doc, _ = read_glb_json(data, os.fspath(source))
    timings = _timings(doc, source)
    name = source.stem + ".glb"
    if name in PAGE_FILES + _VENDOR_FILES or name in ("signing.js", "captions.vtt"):
        name = "signing.glb"
    if title is None:
        title = " ".join(w["text"] for w in timings["words"]).strip() or source.stem
        if len(title) > 80:  # the words of a long text make a heading, not a title
            title = title[:80].rsplit(" ", 1)[0] + " …"
    page = _package_file("index.html").decode("utf-8")
    page = page.replace("{title}", html.escape(title)).replace("{glb}", html.escape(name))
    payload = {"glb": base64.b64encode(data).decode("ascii"), "background": background,
               "title": title, **timings}
    script = ("/* signtrans player data: the glTF asset (base64) and its word and sign timings."
              " */\nwindow.SIGNTRANS_DATA = "
              + json.dumps(payload, ensure_ascii=True, separators=(",", ":")) + ";\n")

    class _Cue:
        def __init__(self, c):
            self.start, self.end, self.text = c["start"], c["end"], c["text"]

    files = {
        "index.html": page.encode("utf-8"),
        "player.css": _package_file("player.css"),
        "player.js": _package_file("player.js"),
        "three.bundle.min.js": _package_file("three.bundle.min.js"),
        "three.LICENSE.txt": _package_file("three.LICENSE.txt"),
        "signing.js": script.encode("utf-8"),
        "captions.vtt": format_vtt([_Cue(c) for c in timings["words"]]).encode("utf-8"),
        name: data,
        MARKER: b"written by signtrans player; this folder is replaced when it is written again\n",
    }
    try:
        stage = TempDir(target)
    except OSError as e:
        raise OutputError(f"{text}: cannot create the folder: {e.strerror or e}") from None
    try:
        for fname, raw in files.items():
            stage.write_file(fname, raw)
        old = None
        if is_directory(target):
            old = temp_name(target, suffix=".old")
            os.rename(target, old)
        try:
            os.rename(stage.path, target)
        except OSError:
            if old is not None:
                os.rename(old, target)  # put the previous player back
            raise
        stage.remove()  # the folder is in place now: this only releases the lock
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except OSError as e:
        stage.remove()
        raise OutputError(f"{text}: cannot write the player: {e.strerror or e}") from None
    except BaseException:
        stage.remove()
        raise
    return PlayerResult(path=target, files=tuple(sorted(files)),
                        bytes=sum(len(v) for v in files.values()))
