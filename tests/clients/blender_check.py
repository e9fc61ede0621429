# Run by Blender in background mode (tests/clients/blender_import.sh):
#   blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- \
#       MOTION.glb MOTION.bvh MOTION.csv TOLERANCE_MM JOINT...
# Imports the glTF and the BVH puppet-run wrote, each into an empty scene, with the import
# options docs/formats/gltf.md and docs/formats/bvh.md give, and checks against the CSV of the
# same run: the joint count (bones), the frame count (the action's range), and the world
# position of each JOINT at a few frames. The expected positions are the CSV's root and local
# rotations composed down the skeleton with the BVH's OFFSETs (parsed here as text), then
# turned into Blender's Z-up metres as both importers do (x, -z, y) / 1000.
import builtins
import csv
import math
import sys

import bpy
from mathutils import Quaternion, Vector

glb_path, bvh_path, csv_path, tolerance_mm = sys.argv[sys.argv.index("--") + 1:][:4]
joints_checked = sys.argv[sys.argv.index("--") + 5:]
tolerance_mm = float(tolerance_mm)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def read_bvh_offsets(path):
    """Joint name -> (parent name, offset in mm), in file order, from the HIERARCHY."""
    joints, stack, pending, in_end = {}, [], None, False
    with builtins.open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] in ("ROOT", "JOINT"):
                pending = words[1]
            elif words[0] == "End":
                in_end = True
            elif words[0] == "{":
                stack.append(None if in_end else pending)
            elif words[0] == "}":
                stack.pop()
                in_end = False
            elif words[0] == "OFFSET" and not in_end:
                parents = [s for s in stack[:-1] if s is not None]
                joints[stack[-1]] = (parents[-1] if parents else None,
                                     Vector([10.0 * float(v) for v in words[1:4]]))  # cm -> mm
            elif words[0] == "MOTION":
                break
    return joints


def read_csv(path):
    with builtins.open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    names = [h[:-2] for h in header[6::4]]
    return header, names, rows[1:]


def expected_world_mm(offsets, names, row, joint):
    """The joint's world position (mm, puppet's +Y up) in one CSV row."""
    local = {}
    for j, name in enumerate(names):
        w, x, y, z = (float(v) for v in row[6 + 4 * j:10 + 4 * j])
        local[name] = Quaternion((w, x, y, z))
    root = Vector([float(v) for v in row[3:6]])
    chain = []
    name = joint
    while name is not None:
        chain.append(name)
        name = offsets[name][0]
    chain.reverse()
    position, rotation = root, local[chain[0]]
    for name in chain[1:]:
        position = position + rotation @ offsets[name][1]
        rotation = rotation @ local[name]
    return position


def to_blender_m(p_mm):
    return Vector((p_mm.x, -p_mm.z, p_mm.y)) / 1000.0


def only_armature():
    arms = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    check(len(arms) == 1, "one armature imported (%d)" % len(arms))
    return arms[0]


def check_import(label, armature, first_frame, offsets, names, rows):
    scene = bpy.context.scene
    check(len(armature.data.bones) == len(names),
          "%s: %d bones, the CSV's %d joints" % (label, len(armature.data.bones), len(names)))
    missing = [n for n in names if n not in armature.pose.bones]
    check(not missing, "%s: every CSV joint is a bone (missing: %s)" % (label, missing))
    start, end = armature.animation_data.action.frame_range
    frames = int(round(end - start)) + 1
    check(int(round(start)) == first_frame and frames == len(rows),
          "%s: frames %d..%d, %d frames, the CSV's %d" % (label, start, end, frames, len(rows)))
    check(abs(scene.render.fps / scene.render.fps_base - 30.0) < 1e-6,
          "%s: the scene at 30 fps (%g)" % (label, scene.render.fps / scene.render.fps_base))
    worst = 0.0
    for f in sorted({0, 1, len(rows) // 3, len(rows) // 2, len(rows) - 1}):
        scene.frame_set(first_frame + f)
        for joint in joints_checked:
            got = armature.matrix_world @ armature.pose.bones[joint].head
            want = to_blender_m(expected_world_mm(offsets, names, rows[f], joint))
            error_mm = (got - want).length * 1000.0
            worst = max(worst, error_mm)
            print("     %s frame %d %s: blender %s, csv %s, %.4f mm" %
                  (label, f, joint, tuple(round(v, 5) for v in got),
                   tuple(round(v, 5) for v in want), error_mm))
    check(worst <= tolerance_mm,
          "%s: world positions within %g mm of the CSV's (worst %.4f mm)" %
          (label, tolerance_mm, worst))


offsets = read_bvh_offsets(bvh_path)
header, names, rows = read_csv(csv_path)
check(list(offsets) == names, "the BVH's joints are the CSV's, in order")

# glTF: the scene at the motion's 30 fps before the import (the importer turns key times into
# frames at the scene's rate); shading FLAT, because Debian 12's Blender 3.4 fails in the
# default "Use Normal Data" shading (numpy 1.24 has no np.bool).
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.context.scene.render.fps, bpy.context.scene.render.fps_base = 30, 1.0
bpy.ops.import_scene.gltf(filepath=glb_path, import_shading="FLAT")
check_import("glTF", only_armature(), 0, offsets, names, rows)

# BVH: centimetres (scale 0.01 to Blender's metres), the scene's rate and length from the file.
# Debian 12's Blender 3.4 opens the file with mode 'rU', which its Python 3.11 no longer has:
# the importer's open is given one that drops the 'U' (the file is read the same way).
import io_anim_bvh.import_bvh as import_bvh  # noqa: E402  (needs Blender's add-ons path)

import_bvh.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=bvh_path, global_scale=0.01, update_scene_fps=True,
                        update_scene_duration=True)
check_import("BVH", only_armature(), 1, offsets, names, rows)

print("blender_check: %d checks failed" % len(failures))
sys.exit(1 if failures else 0)
