"""The avatar and a timeline as a glTF 2.0 asset (``.glb`` or ``.gltf``), written by pygltflib.

glTF is the format Blender, three.js, Babylon.js, Unity and Unreal import. The asset holds:

* **the mesh**, skinned: one primitive per Cal3D submesh (POSITION, NORMAL, JOINTS_0,
  WEIGHTS_0 and the triangle indices), at most four influences per vertex, as the bundled
  avatar has; weights are renormalised to sum to 1 (glTF requires it, Cal3D does not) and
  stored as normalised bytes;
* **the materials**, metallic-roughness: the base colour is the renderer's linear diffuse
  colour (the Cal3D sRGB diffuse through the renderer's sRGB-to-linear curve), metallic 0 (skin and cloth are dielectrics), and the roughness that gives the
  renderer's Blinn-Phong shininess ``s`` about the same highlight: ``sqrt(2 / (s + 2))``
  (the usual Blinn-Phong ↔ GGX correspondence, alpha² = 2 / (s + 2));
* **the skeleton** as one node per bone (the Cal3D rest translation and rotation) with the
  skin's inverse bind matrices taken from the skeleton's own inverse bind transforms, i.e.
  the ones the renderer's skinning uses;
* **the signing** as one animation named ``signing``: a rotation channel for every bone that
  moves (the face's bones included, so the mouthing, blinks, gaze and brows travel too), LINEAR
  samplers (glTF's LINEAR is a spherical linear interpolation of rotations) sharing one time
  accessor. The keys are placed by :func:`signtrans.motion.export.timeline_animation`, which
  checks the slerp between keys against the timeline at the skin and adds keys until the
  error bound is under ``tolerance`` (1 mm by default) for every vertex at every time; the
  same adaptive keying serves the Cal3D export, whose interpolation is the same slerp.
  Quaternions are made sign-continuous along each channel, so an importer that interpolates
  components (Blender's f-curves) follows the same arc;
* **a camera**, the renderer's for the chosen preset and framing (perspective, vertical
  field of view, aspect, clipping), so a viewer can start from the offline render's view; its
  node's extras hold the point it looks at (``target``) for orbit controls;
* **the subtitles' timings** as the animation's ``extras``: ``words`` (the subtitle cues),
  ``glosses`` (one per signed item and pause, with its kind) and ``clips`` (one per played
  sign or letter), each ``{"start", "end", "text", "kind"}`` in seconds, plus ``duration``.

Space: the project is Z-up, the avatar facing −Y; glTF is Y-up with the front facing +Z. One
root node, ``signtrans``, rotates by −90° about X (which maps +Z to +Y and −Y to +Z) and carries
the model's scale; the skeleton and the camera hang under it. The skinned mesh node is a root
without a transform, as the glTF specification recommends (a skinned mesh is placed by its
joints alone).

The file is written atomically (:func:`signtrans.fileio.write_atomic`): an interrupted export
never leaves a truncated asset where a good one was.
"""

from __future__ import annotations

import base64
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import rotation
from ..errors import ModelError, OptionError, OutputError

__all__ = [
    "GLTF_EXTENSIONS",
    "SKIN_TOLERANCE",
    "GltfExport",
    "check_gltf_path",
    "build_gltf",
    "export_gltf",
    "read_glb_json",
]

#: Output names this module writes: binary glTF, or JSON glTF with its buffer embedded.
GLTF_EXTENSIONS = (".glb", ".gltf")

#: Largest distance (metres) between a skinned vertex of the exported animation, as a glTF
#: player interpolates it, and the timeline's, at any time (the issue's bar: under 1 mm).
SKIN_TOLERANCE = 0.001

#: Root rotation from the project's Z-up space to glTF's Y-up: −90° about X, ``x y z w``.
_Z_UP_TO_Y_UP = (-math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5))

# glTF enums (spec §3.6.2.2 and §3.7.2.1)
_FLOAT, _USHORT, _UINT, _UBYTE = 5126, 5123, 5125, 5121
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_TRIANGLES = 4


@dataclass(frozen=True)
class GltfExport:
    """What an export wrote.

    Attributes:
        path: the file.
        joints: number of joints in the skin (the skeleton's bones).
        keys: number of animation keys (shared by every channel).
        channels: number of animated bones.
        duration: the animation's length, seconds.
        bytes: the file's size.
    """

    path: Path
    joints: int
    keys: int
    channels: int
    duration: float
    bytes: int


def check_gltf_path(path: str | os.PathLike[str], option: str = "--export-gltf") -> None:
    """OptionError unless ``path`` ends in .glb or .gltf; OutputError unless it can be created
    (checked before anything is rendered, as the asset is written last)."""
    from ..pipeline import check_side_output

    text = os.fspath(path)
    if Path(text).suffix.lower() not in GLTF_EXTENSIONS:
        raise OptionError(f"{option} {text!r}: a glTF file name must end in .glb (binary) or "
                          ".gltf (JSON)")
    check_side_output(path, option)


def _roughness(shininess: float) -> float:
    """The GGX roughness whose highlight matches Blinn-Phong with this exponent."""
    return float(min(1.0, max(0.05, math.sqrt(2.0 / (max(float(shininess), 0.0) + 2.0)))))


def _matrix(q: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``(..., 4, 4)`` ``[R(q) | t]`` for ``w x y z`` quaternions ``(..., 4)``, ``t (..., 3)``."""
    q = np.asarray(q, dtype=np.float64)
    m = np.zeros(q.shape[:-1] + (4, 4))
    m[..., :3, :3] = rotation.to_matrix(q)
    m[..., :3, 3] = t
    m[..., 3, 3] = 1.0
    return m


def _continuous(q: np.ndarray) -> np.ndarray:
    """``(k, 4)`` quaternions with each one's sign chosen to agree with the one before."""
    q = np.array(q, dtype=np.float64)
    for i in range(1, len(q)):
        if float(np.dot(q[i - 1], q[i])) < 0.0:
            q[i] = -q[i]
    return q


def _xyzw(q: np.ndarray) -> np.ndarray:
    return np.asarray(q, dtype=np.float64)[..., [1, 2, 3, 0]]


class _Blob:
    """The one binary buffer, built view by view (each 4-byte aligned, as glTF requires)."""

    def __init__(self, gltf) -> None:
        self.gltf = gltf
        self.data = bytearray()

    def accessor(self, array: np.ndarray, component: int, kind: str, *, target: int | None = None,
                 minmax: bool = False, normalized: bool = False) -> int:
        from pygltflib import Accessor, BufferView

        raw = np.ascontiguousarray(array).tobytes()
        while len(self.data) % 4:
            self.data.append(0)
        view = BufferView(buffer=0, byteOffset=len(self.data), byteLength=len(raw), target=target)
        self.data.extend(raw)
        self.gltf.bufferViews.append(view)
        acc = Accessor(bufferView=len(self.gltf.bufferViews) - 1, componentType=component,
                       count=int(len(array)), type=kind, normalized=normalized or None)
        if minmax:
            flat = np.asarray(array).reshape(len(array), -1)
            acc.min = [float(v) if component == _FLOAT else int(v) for v in flat.min(axis=0)]
            acc.max = [float(v) if component == _FLOAT else int(v) for v in flat.max(axis=0)]
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1


def _cues(cues) -> list[dict]:
    return [{"start": round(float(c.start), 4), "end": round(float(c.end), 4),
             "text": str(c.text), "kind": str(getattr(c, "kind", ""))} for c in cues]


def build_gltf(model, timeline=None, *, camera=None, aspect: float = 16 / 9, fps: float = 25.0,
               tolerance: float = SKIN_TOLERANCE, name: str = "signing"):
    """The avatar ``model`` (a :class:`~signtrans.character.model.CoreModel`) and, when given,
    the ``timeline`` as its animation, as a ``pygltflib.GLTF2`` with its binary blob set
    (see the module docstring). ``camera`` is a :class:`~signtrans.render.camera.Camera`
    (default: the front preset's for ``aspect``); ``fps`` sets where the keys start (every
    frame time, so a player stepping at that rate is exact before refinement).

    Raises:
        ModelError: the timeline is for another skeleton, a submesh has more than four
            influences per vertex, or a face or influence points outside the mesh/skeleton.
    """
    from pygltflib import (
        GLTF2,
        Animation,
        AnimationChannel,
        AnimationChannelTarget,
        AnimationSampler,
        Asset,
        Attributes,
        Buffer,
        Camera,
        Material,
        Mesh,
        Node,
        PbrMetallicRoughness,
        Perspective,
        Primitive,
        Scene,
        Skin,
    )

    from .. import __version__
    from ..render.camera import Camera as ViewCamera
    from ..render.renderer import _srgb_to_linear  # the renderer's own curve (no GL import)

    skeleton = model.skeleton
    n = len(skeleton)
    gltf = GLTF2(asset=Asset(version="2.0", generator=f"signtrans {__version__} (pygltflib)"))
    blob = _Blob(gltf)

    # -- materials ----------------------------------------------------------------------------
    for m in model.materials:
        base = _srgb_to_linear(np.asarray(m.diffuse[:3], float) / 255.0)
        alpha = float(m.diffuse[3]) / 255.0
        gltf.materials.append(Material(
            name=m.name,
            pbrMetallicRoughness=PbrMetallicRoughness(
                baseColorFactor=[*(round(float(v), 6) for v in base), round(alpha, 6)],
                metallicFactor=0.0, roughnessFactor=round(_roughness(m.shininess), 6)),
            alphaMode="BLEND" if alpha < 1.0 else None,
        ))

    # -- skeleton: node i is bone i; the mesh node and the root follow ----------------------
    for b in range(n):
        gltf.nodes.append(Node(
            name=skeleton.names[b],
            translation=[float(v) for v in skeleton.translation[b]],
            rotation=[float(v) for v in _xyzw(rotation.normalize(skeleton.rotation[b]))],
            children=[int(c) for c in skeleton.children[b]] or None,
        ))
    roots = [int(b) for b in np.nonzero(np.asarray(skeleton.parents) < 0)[0]]
    ibm = _matrix(skeleton.inv_bind_rotation, skeleton.inv_bind_translation)
    # glTF stores matrices column-major: the transpose of a row-major array, written C-order
    ibm_acc = blob.accessor(np.ascontiguousarray(ibm.transpose(0, 2, 1)).astype(np.float32),
                            _FLOAT, "MAT4")
    gltf.skins.append(Skin(name=f"{model.name}-skeleton", joints=list(range(n)),
                           inverseBindMatrices=ibm_acc, skeleton=roots[0] if roots else None))

    # -- mesh -------------------------------------------------------------------------------
    primitives = []
    for mesh in model.meshes:
        for s, sub in enumerate(mesh.submeshes):
            pos = np.asarray(sub.positions, dtype=np.float64).reshape(-1, 3)
            v = len(pos)
            faces = np.asarray(sub.faces, dtype=np.int64).reshape(-1, 3)
            if v == 0 or not len(faces):
                continue  # nothing to draw (Cal3D allows empty submeshes)
            where = f"model {model.name!r}: mesh {mesh.name!r} submesh {s}"
            if faces.min() < 0 or faces.max() >= v:
                raise ModelError(f"{where} has a face index outside its {v} vertices")
            ids = np.asarray(sub.influence_bones, dtype=np.int64).reshape(v, -1)
            w = np.asarray(sub.influence_weights, dtype=np.float64).reshape(v, -1)
            if ids.shape[1] > 4:
                raise ModelError(f"{where} has {ids.shape[1]} influences per vertex; glTF "
                                 "export handles at most 4")
            if np.any(ids >= n):
                raise ModelError(f"{where} names a bone beyond the skeleton's {n}")
            used = (ids >= 0) & (w > 0)
            w = np.where(used, w, 0.0)
            total = w.sum(axis=1)
            if np.any(total <= 0):
                raise ModelError(f"{where}: {int(np.sum(total <= 0))} vertices have no "
                                 "bone influence; a skinned glTF mesh needs one for each")
            joints = np.zeros((v, 4), np.uint16)
            joints[:, :ids.shape[1]] = np.where(used, ids, 0)
            # Weights as normalised unsigned bytes (core glTF): a quarter of float32's size,
            # which keeps the web player small; the rounding (under 1/510 per weight) moves a
            # vertex by well under 0.1 mm in any pose of the avatar. The largest weight takes
            # the remainder, so each vertex's weights sum to exactly 255 (= 1).
            weights = np.zeros((v, 4), np.int64)
            weights[:, :ids.shape[1]] = np.rint(w / total[:, None] * 255.0)
            big = np.argmax(weights, axis=1)
            weights[np.arange(v), big] += 255 - weights.sum(axis=1)
            weights = weights.astype(np.uint8)
            joints[weights == 0] = 0  # a weight rounded to nothing names no joint (validator)
            normals = np.asarray(sub.normals, dtype=np.float64).reshape(v, 3)
            length = np.linalg.norm(normals, axis=1, keepdims=True)
            normals = np.where(length > 0, normals / np.where(length > 0, length, 1.0),
                               [0.0, 0.0, 1.0])
            joint_type = _UBYTE if n <= 256 else _USHORT
            attrs = Attributes(
                POSITION=blob.accessor(pos.astype(np.float32), _FLOAT, "VEC3",
                                       target=_ARRAY_BUFFER, minmax=True),
                NORMAL=blob.accessor(normals.astype(np.float32), _FLOAT, "VEC3",
                                     target=_ARRAY_BUFFER),
                JOINTS_0=blob.accessor(joints.astype(np.uint8 if joint_type == _UBYTE
                                                     else np.uint16),
                                       joint_type, "VEC4", target=_ARRAY_BUFFER),
                WEIGHTS_0=blob.accessor(weights, _UBYTE, "VEC4", target=_ARRAY_BUFFER,
                                        normalized=True),
            )
            index_type, dtype = (_USHORT, np.uint16) if v <= 65535 else (_UINT, np.uint32)
            indices = blob.accessor(faces.reshape(-1).astype(dtype), index_type, "SCALAR",
                                    target=_ELEMENT_ARRAY_BUFFER)
            material = sub.material if 0 <= sub.material < len(gltf.materials) else None
            primitives.append(Primitive(attributes=attrs, indices=indices, material=material,
                                        mode=_TRIANGLES))
    if not primitives:
        raise ModelError(f"model {model.name!r} has no mesh to export")
    gltf.meshes.append(Mesh(name=model.name, primitives=primitives))
    mesh_node = len(gltf.nodes)
    gltf.nodes.append(Node(name=model.name, mesh=0, skin=0))

    # -- camera -----------------------------------------------------------------------------
    if camera is None:
        camera = ViewCamera.preset("front", model, aspect=aspect)
    world = np.linalg.inv(camera.view_matrix())  # camera → Z-up world; looks down its −Z
    cam_q = rotation.normalize(rotation.from_matrix(world[:3, :3]))
    gltf.cameras.append(Camera(type="perspective", name="signtrans", perspective=Perspective(
        yfov=math.radians(float(camera.fov)), aspectRatio=float(aspect),
        znear=float(camera.near), zfar=float(camera.far))))
    cam_node = len(gltf.nodes)
    gltf.nodes.append(Node(name="camera", camera=0,
                           translation=[float(v) for v in world[:3, 3]],
                           rotation=[float(v) for v in _xyzw(cam_q)],
                           extras={"target": [float(v) for v in camera.target]}))

    root = len(gltf.nodes)
    scale = float(model.scale or 1.0)
    gltf.nodes.append(Node(name="signtrans", rotation=list(_Z_UP_TO_Y_UP),
                           scale=None if scale == 1.0 else [scale] * 3,
                           children=roots + [cam_node]))
    gltf.scenes.append(Scene(name=model.name, nodes=[root, mesh_node]))
    gltf.scene = 0

    # -- animation --------------------------------------------------------------------------
    if timeline is not None:
        from ..motion.export import timeline_animation

        anim = timeline_animation(timeline, skeleton, fps, name=name, model=model,
                                  tolerance=tolerance)
        times = anim.tracks[0].times
        t_acc = blob.accessor(times.astype(np.float32), _FLOAT, "SCALAR", minmax=True)
        samplers, channels = [], []
        for track in anim.tracks:
            q = _xyzw(_continuous(rotation.normalize(track.rotations)))
            out = blob.accessor(q.astype(np.float32), _FLOAT, "VEC4")
            samplers.append(AnimationSampler(input=t_acc, output=out, interpolation="LINEAR"))
            channels.append(AnimationChannel(
                sampler=len(samplers) - 1,
                target=AnimationChannelTarget(node=int(track.bone), path="rotation")))
        extras = {
            "duration": round(float(timeline.duration), 4),
            "words": _cues(timeline.words),
            "glosses": _cues(timeline.glosses),
            "clips": _cues(timeline.clip_cues),
            "tolerance_m": tolerance,
        }
        gltf.animations.append(Animation(name=name, samplers=samplers, channels=channels,
                                         extras=extras))

    gltf.buffers.append(Buffer(byteLength=len(blob.data)))
    gltf.set_binary_blob(bytes(blob.data))
    return gltf


def _encode(gltf, binary: bool) -> bytes:
    if binary:
        return b"".join(gltf.save_to_bytes())
    # JSON glTF: the buffer travels inside as a data URI, so the .gltf is one self-contained
    # file (a separate .bin could be left behind or lost on its own).
    data = gltf.binary_blob()
    gltf.buffers[0].uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return gltf.to_json(separators=(",", ":")).encode("utf-8")


def export_gltf(timeline, model, path: str | os.PathLike[str], *, camera=None,
                aspect: float = 16 / 9, fps: float = 25.0,
                tolerance: float = SKIN_TOLERANCE) -> GltfExport:
    """Write the avatar signing ``timeline`` as glTF 2.0 at ``path`` (``.glb`` binary or
    ``.gltf`` JSON with the buffer embedded), atomically. See :func:`build_gltf`.

    Raises:
        OptionError: ``path`` does not end in .glb or .gltf.
        ModelError: see :func:`build_gltf`.
        OutputError: the file cannot be written (nothing is left behind).
    """
    from ..fileio import write_atomic

    text = os.fspath(path)
    ext = Path(text).suffix.lower()
    if ext not in GLTF_EXTENSIONS:
        raise OptionError(f"{text}: a glTF file name must end in .glb or .gltf")
    gltf = build_gltf(model, timeline, camera=camera, aspect=aspect, fps=fps,
                      tolerance=tolerance)
    anim = gltf.animations[0] if gltf.animations else None
    keys = gltf.accessors[anim.samplers[0].input].count if anim else 0
    raw = _encode(gltf, ext == ".glb")
    write_atomic(path, raw)
    return GltfExport(path=Path(text), joints=len(model.skeleton), keys=int(keys),
                      channels=len(anim.channels) if anim else 0,
                      duration=float(timeline.duration) if timeline is not None else 0.0,
                      bytes=len(raw))


def read_glb_json(data: bytes, source: str = "glb") -> tuple[dict, bytes]:
    """The JSON chunk (parsed) and the BIN chunk of a binary glTF, checked against the GLB
    container layout (spec §4.4). Raises OutputError naming ``source`` when it is not one."""
    import struct

    if len(data) < 20 or data[:4] != b"glTF":
        raise OutputError(f"{source}: not a binary glTF file (no 'glTF' header)")
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2 or length != len(data):
        raise OutputError(f"{source}: glTF version {version}, length {length} of "
                          f"{len(data)} bytes: not a complete glTF 2.0 file")
    offset, doc, binary = 12, None, b""
    while offset + 8 <= len(data):
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        if len(chunk) != size:
            raise OutputError(f"{source}: a chunk runs past the end of the file")
        if kind == 0x4E4F534A and doc is None:
            try:
                doc = json.loads(chunk.decode("utf-8"))
            except (UnicodeDecodeError, ValueError) as e:
                raise OutputError(f"{source}: its JSON chunk does not parse: {e}") from None
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + size
    if not isinstance(doc, dict):
        raise OutputError(f"{source}: no JSON chunk")
    return doc, binary
