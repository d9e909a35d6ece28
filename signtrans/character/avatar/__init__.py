"""The generator of Anna, the bundled signing character (``models/anna/``).

``python -m signtrans.character.avatar [--out models]`` rebuilds every file of the character
from code, byte for byte: skeleton (``anna.xsf``), mesh (``anna.xmf``, one submesh per
material), materials (``*.xrf``), ``anna.cfg``, the body sites (``sites.txt``) and the
README. Nothing is read from outside the repository; geometry is numpy.

Public API:

* :func:`build_model` → :class:`~signtrans.character.model.CoreModel` in memory;
* :func:`build_sites` → the body sites (``signtrans.character.sites``);
* :func:`generate` writes the folder and returns the paths written.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

__all__ = ["NAME", "MATERIALS", "build_model", "build_sites", "generate"]

NAME = "anna"

#: Materials in thread-id order: (name, diffuse RGB, specular RGB, shininess). A dark, plain
#: top and skin-coloured hands and face, the convention for sign language interpreters.
MATERIALS: tuple[tuple[str, tuple[int, int, int], tuple[int, int, int], float], ...] = (
    ("skin", (222, 170, 140), (40, 32, 28), 12.0),
    ("top", (36, 38, 46), (18, 18, 22), 6.0),
    ("trousers", (52, 54, 62), (14, 14, 16), 4.0),
    ("shoes", (28, 26, 25), (30, 30, 30), 20.0),
    ("hair", (62, 42, 30), (40, 34, 30), 16.0),
    ("brows", (48, 32, 24), (10, 10, 10), 4.0),
    ("eye", (236, 234, 228), (90, 90, 90), 40.0),
    ("iris", (78, 104, 128), (90, 90, 90), 40.0),
    ("pupil", (14, 14, 16), (120, 120, 120), 60.0),
    ("lips", (186, 108, 104), (40, 30, 30), 14.0),
    ("nail", (230, 182, 170), (70, 60, 60), 30.0),
    ("mouth", (86, 30, 34), (0, 0, 0), 1.0),
)

# File precision: positions to a micrometre, normals and weights to 1e-5. Enough for a 1.7 m
# figure and keeps the mesh file small; the skeleton keeps 1e-9 m so that mirror checks are
# exact to rounding.
_POS_DECIMALS = 6
_NORMAL_DECIMALS = 5
_WEIGHT_DECIMALS = 5
_SKELETON_DECIMALS = 9


def _round_weights(bones: np.ndarray, weights: np.ndarray):
    """Sort influences by weight, drop tiny ones, round so that each row sums to exactly 1."""
    order = np.argsort(-weights, axis=1, kind="stable")
    bones = np.take_along_axis(bones, order, axis=1)
    weights = np.take_along_axis(weights, order, axis=1)
    weights = np.where(weights >= 1e-3, weights, 0.0)
    weights = weights / weights.sum(axis=1, keepdims=True)
    scale = 10 ** _WEIGHT_DECIMALS
    q = np.round(weights * scale).astype(np.int64)
    q[:, 0] += scale - q.sum(axis=1)
    bones = np.where(q > 0, bones, -1)
    return bones.astype(np.int32), q / scale


def _compact(part):
    """Drop the vertices that no face uses (pieces cut out of a shared grid)."""
    used = np.zeros(len(part.positions), bool)
    used[part.faces.ravel()] = True
    if used.all():
        return part
    remap = np.cumsum(used) - 1
    part.positions = part.positions[used]
    part.normals = part.normals[used]
    part.bones = part.bones[used]
    part.weights = part.weights[used]
    part.faces = remap[part.faces]
    return part


def build_model():
    """Anna as a :class:`CoreModel` (skeleton, one mesh ``anna``, the materials)."""
    from ..model import CoreModel, Material, Mesh, Submesh
    from .body import build_parts
    from .skeleton import bone_specs, build_skeleton

    specs = bone_specs()
    skel = build_skeleton(specs)
    r = _SKELETON_DECIMALS
    skel = type(skel)(
        names=skel.names, parents=skel.parents, children=skel.children,
        translation=np.round(skel.translation, r) + 0.0,
        rotation=np.round(skel.rotation, r) + 0.0,
        inv_bind_translation=np.round(skel.inv_bind_translation, r) + 0.0,
        inv_bind_rotation=np.round(skel.inv_bind_rotation, r) + 0.0,
    )
    index = {n: i for i, n in enumerate(skel.names)}
    parts = [_compact(p) for p in build_parts(specs)]
    submeshes = []
    for thread, (material, *_rest) in enumerate(MATERIALS):
        mine = [p for p in parts if p.material == material]
        if not mine:
            continue
        pos, nrm, faces, bones, weights = [], [], [], [], []
        base = 0
        for p in mine:
            pos.append(p.positions)
            nrm.append(p.normals)
            faces.append(p.faces + base)
            bones.append(np.vectorize(lambda b: index[b] if b else -1, otypes=[np.int64])(
                p.bones))
            weights.append(p.weights)
            base += len(p.positions)
        ids, w = _round_weights(np.concatenate(bones), np.concatenate(weights))
        width = int(np.max(np.count_nonzero(ids >= 0, axis=1)))
        normals = np.concatenate(nrm)
        normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
        v = sum(len(p) for p in pos)
        submeshes.append(Submesh(
            material=thread,
            positions=np.round(np.concatenate(pos), _POS_DECIMALS) + 0.0,
            normals=np.round(normals, _NORMAL_DECIMALS) + 0.0,
            texcoords=np.zeros((v, 0, 2)),
            influence_bones=ids[:, :width],
            influence_weights=w[:, :width],
            faces=np.concatenate(faces).astype(np.int32),
            collapse_ids=np.full(v, -1, np.int32),
            collapse_counts=np.zeros(v, np.int32),
        ))
    materials = tuple(
        Material(name=name, ambient=np.array([*(int(c * 0.45) for c in diffuse), 255], np.uint8),
                 diffuse=np.array([*diffuse, 255], np.uint8),
                 specular=np.array([*spec, 255], np.uint8), shininess=float(shine))
        for name, diffuse, spec, shine in MATERIALS)
    return CoreModel(name=NAME, skeleton=skel, meshes=(Mesh(NAME, tuple(submeshes)),),
                     materials=materials)


def build_sites():
    """The body sites, placed on Anna's rest pose (bone + offset in its rest frame)."""
    from ..sites import BodySite
    from .face import MOUTH_Z
    from .skeleton import bone_specs

    spec = {s.name: s for s in bone_specs()}
    # name, side, bone, point in avatar space at rest (right side for sided sites), palm
    table = (
        ("forehead", "mid", "Hlava", (0.0, -0.108, 1.648), None),
        ("eyes", "mid", "Hlava", (0.0, -0.104, 1.583), None),
        ("nose", "mid", "Hlava", (0.0, -0.128, 1.543), None),
        ("mouth", "mid", "Hlava", (0.0, -0.110, MOUTH_Z), None),
        ("chin", "mid", "Celist", (0.0, -0.100, 1.477), None),
        ("cheek", "same", "Hlava", (-0.052, -0.090, 1.545), None),
        ("ear", "same", "Hlava", (-0.090, 0.010, 1.577), None),
        ("neck", "mid", "Krk", (0.0, -0.068, 1.470), None),
        ("chest", "mid", "Zada", (0.0, -0.128, 1.280), None),
        ("stomach", "mid", "Zada", (0.0, -0.108, 1.110), None),
        ("shoulder", "same", "PRameno", (-0.165, -0.070, 1.395), None),
        ("shoulder-other", "other", "PRameno", (-0.165, -0.070, 1.395), None),
        ("neutral", "same", "Zada", (-0.060, -0.330, 1.220), None),
        # beside the dominant shoulder at chin height, palm toward the viewer (−y)
        ("fingerspelling", "same", "Zada", (-0.210, -0.330, 1.480), (0.0, -1.0, 0.0)),
    )
    sites = {}
    for name, side, bone, point, palm in table:
        s = spec[bone]
        offset = np.round(s.frame.T @ (np.asarray(point) - s.joint), 4) + 0.0
        sites[name] = BodySite(name, side, bone, offset,
                               None if palm is None else np.asarray(palm, float))
    return sites


def generate(out: str | os.PathLike[str] = "models") -> list[Path]:
    """Write ``<out>/anna/`` (skeleton, mesh, materials, cfg, sites, README); returns paths."""
    from ...errors import OutputError
    from ..cal3d import write_cfg, write_material, write_mesh, write_skeleton
    from ..sites import SITES_FILE, format_sites
    from .readme import readme_text

    folder = Path(out) / NAME
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(f"{folder}: cannot create the model folder: {e.strerror or e}") from None
    model = build_model()
    written = []
    skel = folder / f"{NAME}.xsf"
    write_skeleton(model.skeleton, skel)
    written.append(skel)
    mesh_names = []
    for mesh in model.meshes:
        p = folder / f"{mesh.name}.xmf"
        write_mesh(mesh, p)
        written.append(p)
        mesh_names.append(p.name)
    mat_names = []
    for mat in model.materials:
        p = folder / f"{mat.name}.xrf"
        write_material(mat, p)
        written.append(p)
        mat_names.append(p.name)
    cfg = folder / f"{NAME}.cfg"
    write_cfg(cfg, skel.name, mesh_names, mat_names,
              comment="Anna, the signtrans avatar. Generated by "
                      "`python -m signtrans.character.avatar`; do not edit by hand.")
    written.append(cfg)
    sites = folder / SITES_FILE
    _write_text(sites, format_sites(build_sites(), header=(
        "Anna's body sites: bone + offset (metres) in the bone's rest frame.\n"
        "Generated by `python -m signtrans.character.avatar`; see signtrans/character/sites.py."
    )))
    written.append(sites)
    readme = folder / "README.md"
    _write_text(readme, readme_text(model))
    written.append(readme)
    return written


def _write_text(path: Path, text: str) -> None:
    """Write beside the target and rename, so an interrupted run leaves no half file."""
    from ...fileio import write_atomic

    write_atomic(path, text)
