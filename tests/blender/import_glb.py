"""Run inside Blender (``blender -b --factory-startup --python import_glb.py -- IN.glb OUT.json
[SECONDS...]``): import a glb with Blender's own glTF importer and write what it made as JSON:
the armatures' bone names, the actions' frame ranges, the scene's frame rate, the meshes, and
the bones' world positions at the given times."""

import json
import sys

import bpy
import numpy

# Debian 12 ships Blender 3.4.1 with numpy 1.24, which removed the `numpy.bool` alias that
# Blender 3.4's glTF importer still uses (set_poly_smoothing: "module 'numpy' has no attribute
# 'bool'"); later Blender releases use `bool`. Restore the alias so the stock importer runs.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
src, out, times = args[0], args[1], [float(t) for t in args[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=src)
scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
report = {
    "fps": fps,
    "armatures": [{"name": o.name, "bones": [b.name for b in o.data.bones]}
                  for o in bpy.data.objects if o.type == "ARMATURE"],
    "actions": [{"name": a.name, "frame_range": list(a.frame_range),
                 "fcurves": len(a.fcurves)} for a in bpy.data.actions],
    "meshes": [{"name": o.name, "vertices": len(o.data.vertices),
                "materials": [m.name for m in o.data.materials if m]}
               for o in bpy.data.objects if o.type == "MESH"],
    "cameras": [o.name for o in bpy.data.objects if o.type == "CAMERA"],
}
# bone heads (joint positions) in Blender's world at the given times (seconds): Blender's
# importer turns glTF's Y-up back into Z-up, so they are in signtrans's own space
heads = {}
armature = next((o for o in bpy.data.objects if o.type == "ARMATURE"), None)
if armature is not None:
    for t in times:
        frame = t * fps
        scene.frame_set(int(frame), subframe=frame - int(frame))
        heads[str(t)] = {pb.name: list(armature.matrix_world @ pb.head)
                         for pb in armature.pose.bones}
report["heads"] = heads
with open(out, "w", encoding="utf-8") as f:
    json.dump(report, f)
