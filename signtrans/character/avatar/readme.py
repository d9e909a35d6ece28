"""The text of ``models/anna/README.md`` (generated with the model, so it never goes stale)."""

from __future__ import annotations

import numpy as np

__all__ = ["readme_text"]

_AXIS_NAMES = {(1, 0, 0): "+x (avatar's left)", (-1, 0, 0): "−x (avatar's right)",
               (0, 1, 0): "+y (back)", (0, -1, 0): "−y (forward)", (0, 0, 1): "+z (up)",
               (0, 0, -1): "−z (down)"}


def _axis(v: np.ndarray) -> str:
    key = tuple(int(round(c)) for c in v)
    # the skeleton file keeps 9 decimals, so an axis is exact to about 1e-9
    if np.allclose(v, key, atol=1e-6) and key in _AXIS_NAMES:
        return _AXIS_NAMES[key]
    return "(" + ", ".join(f"{round(c, 2) + 0.0:+.2f}" for c in v) + ")"


def readme_text(model) -> str:
    from ... import rotation
    from ..kinematics import absolute_transforms

    sk = model.skeleton
    _, abs_q, _ = absolute_transforms(sk, sk.translation, sk.rotation)
    frames = rotation.to_matrix(abs_q)
    tris = sum(len(s.faces) for m in model.meshes for s in m.submeshes)
    verts = sum(len(s.positions) for m in model.meshes for s in m.submeshes)
    rows = []
    for i, name in enumerate(sk.names):
        parent = sk.names[sk.parents[i]] if sk.parents[i] >= 0 else "—"
        x, y, z = (frames[i][:, k] for k in range(3))
        rows.append(f"| `{name}` | {parent} | {_axis(x)} | {_axis(y)} | {_axis(z)} |")
    mats = ", ".join(f"`{m.name}`" for m in model.materials)
    return "\n".join([
        "# Anna: the signtrans avatar",
        "",
        "A signing character generated entirely by code in this repository "
        "(`signtrans/character/avatar/`), written as Cal3D XML: `anna.cfg`, the skeleton "
        "`anna.xsf`, the mesh `anna.xmf` (one submesh per material) and one `.xrf` per "
        f"material ({mats}). `sites.txt` holds the named body sites for hand placement "
        "(`signtrans.character.sites`).",
        "",
        "An adult of 1.70 m standing at the origin, Z up, metres, facing −Y, her left at +X; "
        "rest pose: standing, arms hanging at the sides, palms toward the thighs, thumbs "
        "forward, fingers straight and together. A dark, plain long-sleeved top and "
        "skin-coloured hands and face, as sign language interpreters wear, so that the hands "
        "stand out; the sleeves end in a fitted cuff 3 cm above the wrist, so that the hand "
        "bends to its limits without meeting the cloth. Hands come first: a palm with a thenar pad, four fingers and a thumb in "
        "three segments each, knuckles, joint creases and nails, fingers separate so that "
        "spread fingers show no webbing. The face has eyes with irises and pupils turning on "
        "`L/POko`, upper lids on `L/PVicko`, brows on `L/POboci`, a jaw on `Celist` with a "
        "mouth opening, lips on `HorniRet` and `DolniRet` with mouth corners on `L/PKoutek` "
        "(for mouthing), a nose, ears and hair with a bun. The legs are plain and carried by "
        "`Panev`.",
        "",
        f"Size: {verts} vertices, {tris} triangles (the budget is 60 000). Skin weights: at "
        "most 4 influences per vertex (2 along a limb, 3 at the top of the trunk), summing to "
        "1, never mixing two limbs.",
        "",
        "## Regenerate",
        "",
        "    python -m signtrans.character.avatar          # or: make avatar",
        "    python -m signtrans.character.avatar --out /tmp/models",
        "",
        "The generator is deterministic; `tests/test_avatar.py` checks that the files here "
        "are exactly what it writes. Never edit them by hand: change the generator.",
        "",
        "## Joint frames",
        "",
        "Each bone's rest (bind) orientation is its anatomical frame: **Y** along the bone "
        "toward the next joint, **X** the flexion axis (positive rotation = flexion: fingers "
        "curl toward the palm, the elbow brings the forearm forward, the spine and head bend "
        "forward, the jaw opens, a lid closes, a brow rises), **Z** = X × Y. Left frames are "
        "the mirror images of the right ones with X negated. Keyframe rotations are relative "
        "to these frames (identity = rest pose); `signtrans.character.anatomy` turns "
        "flexion/spread/twist degrees into them, with signs so that positive spread is "
        "abduction and positive twist is inward rotation (pronation). Axes in avatar space "
        "at rest:",
        "",
        "| bone | parent | X (flexion axis) | Y (along the bone) | Z |",
        "| --- | --- | --- | --- | --- |",
        *rows,
        "",
        "## Licence",
        "",
        "Authored here, as code, by the signtrans developers; the generated files are part of "
        "signtrans and under its licence (MIT). No external assets were used.",
        "",
    ])
