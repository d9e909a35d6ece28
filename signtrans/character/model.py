"""Pure data of an avatar: skeleton, meshes, materials, animations (no GL, no I/O).

All rotations are in the project's convention (``w x y z``, Hamilton, active; see
:mod:`signtrans.rotation`); the Cal3D readers convert the files' conjugated ``x y z w``
quaternions at the boundary and nowhere else. Lengths are in the file's units (metres for the
bundled avatar), times in seconds.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

__all__ = ["Skeleton", "Submesh", "Mesh", "Material", "Track", "Animation", "CoreModel"]


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A Cal3D core skeleton: bones in file order (their index is their id).

    Attributes:
        names: ``(n,)`` bone names.
        parents: ``(n,) int32`` parent index, ``-1`` for a root (PARENTID).
        children: ``n`` tuples of child indices as listed by CHILDID, in file order. Cal3D
            propagates state only along these lists (reference/cal3d.md §5).
        translation: ``(n, 3) float64`` rest translation relative to the parent (TRANSLATION).
        rotation: ``(n, 4) float64`` rest rotation relative to the parent, ``w x y z``.
        inv_bind_translation: ``(n, 3) float64`` LOCALTRANSLATION (model space → bone space).
        inv_bind_rotation: ``(n, 4) float64`` LOCALROTATION, ``w x y z``.
    """

    names: tuple[str, ...]
    parents: np.ndarray
    children: tuple[tuple[int, ...], ...]
    translation: np.ndarray
    rotation: np.ndarray
    inv_bind_translation: np.ndarray
    inv_bind_rotation: np.ndarray

    def __len__(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        """The id of the bone called ``name`` (the last one if duplicated, as Cal3D does)."""
        return self._ids[name]

    @cached_property
    def _ids(self) -> dict[str, int]:
        # name -> id, built once: a timeline build asks about 28,000 times, and the scan
        # over the names it replaces was 0.6 s of a long sentence's build. The later of two
        # equal names overwrites the earlier one, so a duplicate gives the last id
        return {name: i for i, name in enumerate(self.names)}


@dataclass(frozen=True, eq=False)
class Submesh:
    """One submesh of a Cal3D mesh (v vertices, f faces, t texture coordinate sets, k
    influence slots, s springs).

    Attributes:
        material: thread id of the material (MATERIAL attribute).
        positions: ``(v, 3) float64`` bind-pose vertex positions.
        normals: ``(v, 3) float64`` bind-pose vertex normals (as stored; not normalised).
        texcoords: ``(v, t, 2) float64``.
        influence_bones: ``(v, k) int32`` bone ids, ``-1`` in unused slots (in file order).
        influence_weights: ``(v, k) float64`` weights as stored (Cal3D never normalises), ``0``
            in unused slots.
        faces: ``(f, 3) int32`` vertex indices as stored in the file.
        collapse_ids: ``(v,) int32`` (default -1); collapse_counts: ``(v,) int32`` (default 0).
        lod_count: NUMLODSTEPS.
        physique: ``(v,) float64`` PHYSIQUE weights, or ``None`` when there are no springs.
        springs: ``(s, 2) int32`` vertex pairs; spring_coefficients, spring_lengths ``(s,)``.
    """

    material: int
    positions: np.ndarray
    normals: np.ndarray
    texcoords: np.ndarray
    influence_bones: np.ndarray
    influence_weights: np.ndarray
    faces: np.ndarray
    collapse_ids: np.ndarray
    collapse_counts: np.ndarray
    lod_count: int = 0
    physique: np.ndarray | None = None
    springs: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int32))
    spring_coefficients: np.ndarray = field(default_factory=lambda: np.zeros(0))
    spring_lengths: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def influence_counts(self) -> np.ndarray:
        """``(v,) int`` number of influences of each vertex."""
        return np.count_nonzero(self.influence_bones >= 0, axis=1)


@dataclass(frozen=True, eq=False)
class Mesh:
    """A Cal3D core mesh: a name (the file stem) and its submeshes."""

    name: str
    submeshes: tuple[Submesh, ...]


@dataclass(frozen=True, eq=False)
class Material:
    """A Cal3D material. Colours are ``(4,) uint8`` RGBA in 0..255, as in the files."""

    name: str
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    shininess: float
    maps: tuple[str, ...] = ()


@dataclass(frozen=True, eq=False)
class Track:
    """One bone's keyframes (sorted by time, as Cal3D re-sorts them on load).

    Attributes:
        bone: bone id (BONEID).
        times: ``(k,) float64`` seconds.
        translations: ``(k, 3) float64`` the bone's full relative translation.
        rotations: ``(k, 4) float64`` the bone's full relative rotation, ``w x y z``.
    """

    bone: int
    times: np.ndarray
    translations: np.ndarray
    rotations: np.ndarray


@dataclass(frozen=True, eq=False)
class Animation:
    """A Cal3D core animation: duration in seconds and one track per animated bone."""

    name: str
    duration: float
    tracks: tuple[Track, ...]


@dataclass(frozen=True, eq=False)
class CoreModel:
    """A whole character: what a ``.cfg`` file names, loaded.

    ``materials`` are indexed by material thread id (their order in the cfg, as the Cal3D demos
    assign them); ``animations`` keep the cfg's order; ``scale`` is the cfg's ``scale=``
    (applied only when rendering, as the demos do).
    """

    name: str
    skeleton: Skeleton
    meshes: tuple[Mesh, ...] = ()
    materials: tuple[Material, ...] = ()
    animations: tuple[Animation, ...] = ()
    scale: float = 1.0
    source: str | None = None

    def animation(self, name: str) -> Animation:
        """The animation called ``name`` (its file stem)."""
        for a in self.animations:
            if a.name == name:
                return a
        known = ", ".join(a.name for a in self.animations) or "none"
        raise KeyError(f"no animation {name!r} in model {self.name!r} (has: {known})")
