# blender -b --python tests/export/blender_check.py -- FILE.glb EXPECT.json
# Imports an ndrender glTF export with Blender's own glTF importer (io_scene_gltf2) and checks it
# against gltf_expect's expectations: one mesh object per node, targets + 1 shape keys (Basis and
# one per morph target), a shape-key action lasting duration × the scene's fps, and the last
# expected frame's positions after frame_set() (Blender is z-up: (x, y, z)_glTF = (x, z, −y)_Blender).
# Tolerance 1e-4 × extent, as three_check.mjs. Triangles (faces, tubes, ribbons) must arrive as
# Blender polygons, one per triangle, and the file's camera as a camera object.
# Exit 0 = pass, 1 = mismatch.
import json
import sys

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Debian 12's Blender 3.4 importer still uses np.bool, gone in numpy 1.24

import bpy

path, expect_path = sys.argv[sys.argv.index("--") + 1:][:2]
expect = json.load(open(expect_path))
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
scene = bpy.context.scene
problems = []
objects = {o.name: o for o in scene.objects if o.type == "MESH"}
fps = scene.render.fps / scene.render.fps_base
for node in expect["nodes"]:
    ob = objects.get(node["name"])
    if ob is None:
        problems.append(f"no mesh object '{node['name']}' (have {sorted(objects)})")
        continue
    keys = ob.data.shape_keys
    n_keys = len(keys.key_blocks) if keys else 0
    want_keys = expect["targets"] + 1 if expect["targets"] > 0 else 0
    if n_keys != want_keys:
        problems.append(f"'{ob.name}': {n_keys} shape keys, expected {want_keys}")
    if expect["targets"] > 0:
        action = keys.animation_data.action if keys and keys.animation_data else None
        if action is None:
            problems.append(f"'{ob.name}': no shape-key animation")
        else:
            # Blender puts t seconds at frame t × fps; one frame of slack for its rounding.
            length = action.frame_range[1] - action.frame_range[0]
            if abs(length - expect["duration"] * fps) > 1.0:
                problems.append(f"'{ob.name}': action spans {length:.2f} frames, expected {expect['duration'] * fps:.2f}")

    triangles = sum(p["indices"] // 3 for p in node["primitives"] if p["mode"] == "TRIANGLES")
    if len(ob.data.polygons) != triangles:
        problems.append(f"'{ob.name}': {len(ob.data.polygons)} polygons, expected {triangles} triangles")

if "camera" in expect:
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if len(cameras) != 1:
        problems.append(f"{len(cameras)} camera objects, expected 1")

last = expect["frames"][-1]
frame = last["time"] * fps  # Blender's importer puts t = 0 at frame 0
scene.frame_set(int(frame), subframe=frame - int(frame))
depsgraph = bpy.context.evaluated_depsgraph_get()
for node in last["nodes"]:
    ob = objects.get(node["name"])
    if ob is None or not node["primitives"] or "positions" not in node["primitives"][0]:
        continue
    # The first primitive's vertices are the mesh's first vertices (the importer appends primitives).
    want = node["primitives"][0]["positions"]
    mesh = ob.evaluated_get(depsgraph).data
    extent = max([1.0] + [abs(v) for v in want])
    worst = 0.0
    for i in range(len(want) // 3):
        co = mesh.vertices[i].co
        got = (co.x, co.z, -co.y)
        worst = max(worst, max(abs(got[c] - want[3 * i + c]) for c in range(3)))
    if worst > 1e-4 * extent:
        problems.append(f"'{ob.name}' at t={last['time']} s: positions off by {worst:.2e}")

for p in problems:
    print(f"{path}: Blender: {p}")
print(f"{path}: Blender {bpy.app.version_string} import " + ("FAILED" if problems else
      f"OK: {len(expect['nodes'])} objects, {expect['targets']} morph targets as shape keys, last frame matches"))
sys.exit(1 if problems else 0)
