"""Cal3D file formats: readers for XML and binary files, writers, the .cfg file, whole models.

``read_*`` choose the XML or binary reader exactly as Cal3D does, by the last three characters
of the file name (``XSF``/``XMF``/``XAF``/``XRF``, any case, are XML; anything else is binary and
must carry the binary magic). ``write_*`` choose by the extension too and refuse one that is
neither Cal3D form. XML files go through a parse cache (:mod:`.cache`; off with
``SIGNTRANS_NO_CACHE=1``) that returns bit-identical results. See ``docs/library-api.md``.
"""

from __future__ import annotations

import os
from pathlib import Path

from ...errors import ModelError, OutputError
from ..model import Animation, CoreModel, Material, Mesh, Skeleton
from .cfg import ModelCfg, read_cfg, write_cfg
from .common import BINARY_MAGIC, XML_MAGIC, is_xml_name

__all__ = [
    "ModelCfg",
    "read_cfg",
    "write_cfg",
    "read_skeleton",
    "read_mesh",
    "read_material",
    "read_animation",
    "write_skeleton",
    "write_mesh",
    "write_material",
    "write_animation",
    "load_model",
    "load_model_files",
    "write_model",
    "check_model",
]


def _read(kind: str, path):
    if is_xml_name(path, kind):
        from .cache import cached_read

        return cached_read(kind, path)
    from . import binary

    return getattr(binary, f"read_{kind}_binary")(path)


def read_skeleton(path: str | os.PathLike[str]) -> Skeleton:
    """A skeleton from a ``.xsf`` (XML) or binary (``.csf``) file."""
    return _read("skeleton", path)


def read_mesh(path: str | os.PathLike[str]) -> Mesh:
    """A mesh from a ``.xmf`` (XML) or binary (``.cmf``) file; named by the file stem."""
    return _read("mesh", path)


def read_material(path: str | os.PathLike[str]) -> Material:
    """A material from a ``.xrf`` (XML) or binary (``.crf``) file; named by the file stem."""
    return _read("material", path)


def read_animation(path: str | os.PathLike[str]) -> Animation:
    """An animation from a ``.xaf`` (XML) or binary (``.caf``) file; named by the file stem."""
    return _read("animation", path)


def _write(kind: str, obj, path) -> None:
    ext = os.fspath(path)[-3:].upper()
    if ext == XML_MAGIC[kind]:
        from . import xml

        getattr(xml, f"write_{kind}_xml")(obj, path)
    elif ext == BINARY_MAGIC[kind][:3].decode():
        from . import binary

        getattr(binary, f"write_{kind}_binary")(obj, path)
    else:
        raise OutputError(
            f"{path}: a Cal3D {kind} file must end in .{XML_MAGIC[kind].lower()} (XML) or "
            f".{BINARY_MAGIC[kind][:3].decode().lower()} (binary)"
        )


def write_skeleton(skeleton: Skeleton, path: str | os.PathLike[str]) -> None:
    """Write a skeleton: ``.xsf`` as XML (exact ``repr`` floats), ``.csf`` as binary."""
    _write("skeleton", skeleton, path)


def write_mesh(mesh: Mesh, path: str | os.PathLike[str]) -> None:
    """Write a mesh: ``.xmf`` as XML, ``.cmf`` as binary."""
    _write("mesh", mesh, path)


def write_material(material: Material, path: str | os.PathLike[str]) -> None:
    """Write a material: ``.xrf`` as XML, ``.crf`` as binary."""
    _write("material", material, path)


def write_animation(animation: Animation, path: str | os.PathLike[str]) -> None:
    """Write an animation: ``.xaf`` as XML, ``.caf`` as binary."""
    _write("animation", animation, path)


def check_model(model: CoreModel, sources: dict | None = None) -> None:
    """Refuse bone ids that the skeleton does not have.

    Cal3D range-checks neither influence ids nor track BONEIDs: it reads past its bone
    vector (a crash in the mixer or physique). ``sources`` maps a mesh or animation object's
    ``id`` to its file, for the message.
    """
    import numpy as np

    n = len(model.skeleton)
    sources = sources or {}
    for mesh in model.meshes:
        where = sources.get(id(mesh), mesh.name)
        for k, sub in enumerate(mesh.submeshes):
            bad = sub.influence_bones >= n
            if bad.any():
                v, j = (int(x) for x in np.argwhere(bad)[0])
                raise ModelError(
                    f"influence bone id {int(sub.influence_bones[v, j])} is out of range "
                    f"(the skeleton has {n} bones)", where, None, f"SUBMESH {k} VERTEX {v}")
    for anim in model.animations:
        where = sources.get(id(anim), anim.name)
        for k, tr in enumerate(anim.tracks):
            if tr.bone >= n:
                raise ModelError(
                    f"BONEID {tr.bone} is out of range (the skeleton has {n} bones)",
                    where, None, f"TRACK {k}")


def load_model_files(
    skeleton: str | os.PathLike[str],
    meshes=(),
    materials=(),
    animations=(),
    name: str | None = None,
    scale: float = 1.0,
) -> CoreModel:
    """A whole model from its files (skeleton first, as ``CalCoreModel`` needs).

    Material ``i`` in ``materials`` is material thread ``i``; ``name`` defaults to the
    skeleton file's stem.
    """
    skel = read_skeleton(skeleton)
    sources: dict[int, str] = {}
    mesh_objs = []
    for p in meshes:
        m = read_mesh(p)
        sources[id(m)] = os.fspath(p)
        mesh_objs.append(m)
    mats = tuple(read_material(p) for p in materials)
    anims = []
    for p in animations:
        a = read_animation(p)
        sources[id(a)] = os.fspath(p)
        anims.append(a)
    model = CoreModel(
        name=name if name is not None else Path(skeleton).stem,
        skeleton=skel,
        meshes=tuple(mesh_objs),
        materials=mats,
        animations=tuple(anims),
        scale=scale,
        source=os.fspath(skeleton),
    )
    check_model(model, sources)
    return model


def load_model(cfg: str | os.PathLike[str]) -> CoreModel:
    """A whole model from a ``.cfg`` file (named by the cfg's stem)."""
    c = read_cfg(cfg)
    model = load_model_files(c.skeleton, c.meshes, c.materials, c.animations,
                             name=Path(cfg).stem, scale=c.scale)
    return CoreModel(name=model.name, skeleton=model.skeleton, meshes=model.meshes,
                     materials=model.materials, animations=model.animations, scale=c.scale,
                     source=os.fspath(cfg))


def write_model(
    model: CoreModel, directory: str | os.PathLike[str], binary: bool = False
) -> Path:
    """Write every part of ``model`` into ``directory`` plus ``<name>.cfg``; returns the cfg.

    Parts are named ``<model>.xsf``, ``<mesh>.xmf``, ``<material>.xrf``, ``<animation>.xaf``
    (``.csf``/``.cmf``/``.crf``/``.caf`` with ``binary=True``); the cfg lists them relative to
    its own folder, so the directory can be moved as a whole.
    """
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    ext = {"skeleton": "csf", "mesh": "cmf", "material": "crf", "animation": "caf"} if binary \
        else {"skeleton": "xsf", "mesh": "xmf", "material": "xrf", "animation": "xaf"}
    names: dict[str, list[str]] = {"mesh": [], "material": [], "animation": []}
    skel = f"{model.name}.{ext['skeleton']}"
    write_skeleton(model.skeleton, d / skel)
    for kind, objs, writer in (("mesh", model.meshes, write_mesh),
                               ("material", model.materials, write_material),
                               ("animation", model.animations, write_animation)):
        used = set()
        for obj in objs:
            fname = f"{obj.name}.{ext[kind]}"
            if fname in used:
                raise OutputError(f"{d}: two {kind} parts named {obj.name!r}")
            used.add(fname)
            writer(obj, d / fname)
            names[kind].append(fname)
    cfg = d / f"{model.name}.cfg"
    write_cfg(cfg, skel, names["mesh"], names["material"], names["animation"],
              scale=model.scale if model.scale != 1.0 else None,
              comment=f"{model.name}: written by signtrans")
    return cfg
