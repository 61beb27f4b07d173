# The Blender read-back of issue #18, run by tests/viewer/blender_test.cpp as
#   blender -b --factory-startup --python blender_readback.py -- KIND FILE FRAMES FIGURE TOL_M
# KIND: gltf (labansim run --gltf) or bvh (labansim run's BVH). Imports FILE into an empty
# scene, evaluates the animation at every frame, takes every joint's world position and
# compares it with the frames file (JSON Lines, docs/outputs.md). Blender is Z up: its
# importers map glTF's and BVH's Y up to it, Blender (x, y, z) = room (y, -x, z).
# Prints one JSON line {"frames","joints","max_error_m","worst"}; exits 0 within TOL_M, 1 not,
# 2 on bad input.
import builtins
import json
import math
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
if len(argv) != 5:
    print("usage: blender -b --python blender_readback.py -- gltf|bvh FILE FRAMES FIGURE TOL_M")
    sys.exit(2)
kind, path, frames_path, figure, tolerance = argv[0], argv[1], argv[2], argv[3], float(argv[4])
with open(frames_path) as f:
    frames = [json.loads(line) for line in f if line.strip()]


def figure_frame(frame):
    return frame["figures"][figure] if "figures" in frame else frame


bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
points = {}  # joint name -> a function giving its world position now
if kind == "gltf":
    # Debian 12's Blender 3.4.1 glTF importer uses `numpy.bool`, which its numpy (1.24) no
    # longer has; the alias it meant is the builtin bool (docs/outputs.md, "Blender").
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
    bpy.ops.import_scene.gltf(filepath=path)
    for obj in scene.objects:
        # The nodes' extras are the objects' custom properties.
        if obj.get("joint") and obj.get("figure") == figure:
            points[obj["joint"]] = (lambda o: lambda: o.matrix_world.translation.copy())(obj)
    fps = scene.render.fps / scene.render.fps_base
    frame_of = lambda i: frames[i]["t"] * fps  # the importer keys seconds * the scene's rate
elif kind == "bvh":
    # Debian's Blender 3.4.1 opens BVH files with mode 'rU', which Python 3.11 refuses
    # (ValueError: invalid mode: 'rU'): the workaround of docs/outputs.md, 'U' dropped.
    plain_open = builtins.open
    builtins.open = lambda file, mode="r", *a, **k: plain_open(file, mode.replace("U", ""), *a, **k)
    bpy.ops.import_anim.bvh(filepath=path, global_scale=0.01, frame_start=1,
                            use_fps_scale=False, update_scene_fps=False, update_scene_duration=True,
                            rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
    builtins.open = plain_open
    armature = next(o for o in scene.objects if o.type == "ARMATURE")
    for bone in armature.pose.bones:
        points[bone.name] = (lambda b: lambda: (armature.matrix_world @ b.head).copy())(bone)
    frame_of = lambda i: 1 + i
else:
    print(f"unknown kind {kind}")
    sys.exit(2)

max_error = 0.0
worst = None
joints = 0
for i, frame in enumerate(frames):
    at = frame_of(i)
    scene.frame_set(int(math.floor(at)), subframe=at - math.floor(at))
    bpy.context.view_layer.update()
    joints = 0
    for name, expected in figure_frame(frame)["joints"].items():
        if name == "center_of_gravity":
            continue
        if name not in points:
            print(f"blender_readback: no joint {name} in {path}")
            sys.exit(2)
        b = points[name]()
        room = (-b.y, b.x, b.z)
        error = math.dist(room, expected)
        joints += 1
        if worst is None or error > max_error:
            max_error = max(max_error, error)
            worst = {"frame": i, "joint": name, "error": error}
print(json.dumps({"frames": len(frames), "joints": joints, "max_error_m": max_error, "worst": worst}))
sys.exit(0 if max_error <= tolerance else 1)
