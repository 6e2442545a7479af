"""Forward-kinematics check of cpgwalk's BVH and glTF exports in Blender's stock importers.

Run headless:  blender -b --python-exit-code 1 --python blender_fk.py -- CASES.json RESULT.json

CASES.json is a list of {"kind": "bvh"|"glb", "file", "csv", "fps", "scale", "in_place",
"name"}. For every case the script imports the file with Blender's own importer and its default
axes (for BVH -Z forward, Y up; glTF is Y-up by definition; both become Blender's Z-up), steps
through every frame, and compares the world positions of the Hips, both feet (the toes: the
shank ends), both knees and both hands with the simulation's positions from the reference
trajectory (a full-rate trajectory.csv, linearly interpolated at the frame time).
Expected, in the file's axes divided by the scale: Z = sim x (minus the hip's x in place),
Y = sim y, X = the constant lateral offset of the joint (left side +X).

For BVH it also checks the leaf bones, which end at the file's end sites: the feet stay level
and point forward, the hands point along the forearm (within 1e-6 rad).

Writes RESULT.json ({"cases": [{name, frames, max_error_m, max_error_on_rows_m, worst, ...}]})
and exits 1 if any error is 0.25 mm or more (35 µm at frames that fall on a trajectory row, where
the reference needs no interpolation), or if a case cannot be imported. The tolerances are about
10x the worst measured (Blender 3.4, the paper walkers and three variants: 22 µm, 3.3 µm at
rows, leaf bones 0 rad).
"""

import builtins
import bisect
import csv
import json
import sys

import bpy
from mathutils import Vector

# Blender 3.4's BVH importer opens files with mode 'rU', which Python 3.11 rejects.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str) and "U" in mode:
        mode = mode.replace("U", "") or "r"
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u

# Blender 3.4's glTF importer uses numpy.bool, which Debian 12's numpy 1.24 no longer has.
try:
    import numpy

    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:  # then only the BVH cases can pass
    pass

# About 10x the worst measured, 2.2e-5 m (fig13_uneven; the reference is interpolated linearly
# between full-rate rows, the files store f32).
TOLERANCE_M = 2.5e-4
# At frames whose time is a trajectory row's, no interpolation of the reference is involved:
# only the export and Blender's single-precision arithmetic.
ROW_TOLERANCE_M = 3.5e-5
# Direction of the BVH leaf bones (feet, hands), rad (measured 0).
LEAF_TOLERANCE_RAD = 1e-6
# Lateral offsets of the skeleton (crates/cpgwalk-export/src/skeleton.rs), metres.
HIP_HALF_WIDTH = 0.09
SHOULDER_HALF_WIDTH = 0.18
# bone -> (trajectory.csv point, lateral offset X)
CHECKS = {
    "Hips": ("hip", 0.0),
    "LeftLeg": ("knee_l", HIP_HALF_WIDTH),
    "RightLeg": ("knee_r", -HIP_HALF_WIDTH),
    "LeftFoot": ("toe_l", HIP_HALF_WIDTH),
    "RightFoot": ("toe_r", -HIP_HALF_WIDTH),
    "LeftHand": ("hand_l", SHOULDER_HALF_WIDTH),
    "RightHand": ("hand_r", -SHOULDER_HALF_WIDTH),
}


def read_csv(path):
    with _open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = {name: i for i, name in enumerate(header)}
    data = {}
    for name in ["t", "elbow_l_x", "elbow_l_y", "elbow_r_x", "elbow_r_y"] + [p + "_" + a for p, _ in CHECKS.values() for a in ("x", "y")]:
        data[name] = [float(r[cols[name]]) for r in rows[1:]]
    return data


def at(data, name, t):
    ts = data["t"]
    j = min(max(bisect.bisect_right(ts, t) - 1, 0), len(ts) - 2)
    u = min(max((t - ts[j]) / (ts[j + 1] - ts[j]), 0.0), 1.0)
    v = data[name]
    return v[j] + (v[j + 1] - v[j]) * u


def import_file(case):
    """Imports the case's file with Blender's stock importer; returns the armature."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    if case["kind"] == "bvh":
        result = bpy.ops.import_anim.bvh(filepath=case["file"], update_scene_fps=True, update_scene_duration=True)
    else:
        # glTF has times, not frames: the importer keys at time × the scene's frame rate.
        scene.render.fps, scene.render.fps_base = case["fps"], 1.0
        result = bpy.ops.import_scene.gltf(filepath=case["file"])
    if result != {"FINISHED"}:
        raise RuntimeError("import failed: %s" % result)
    if abs(scene.render.fps / scene.render.fps_base - case["fps"]) > 1e-3:
        raise RuntimeError("scene fps %s/%s, expected %s" % (scene.render.fps, scene.render.fps_base, case["fps"]))
    return next(o for o in scene.objects if o.type == "ARMATURE")


def check(case):
    arm = import_file(case)
    missing = [b for b in CHECKS if b not in arm.pose.bones]
    if missing:
        raise RuntimeError("bones missing after import: %s" % missing)
    sim = read_csv(case["csv"])
    scene = bpy.context.scene
    fps, scale = case["fps"], case["scale"]
    expected_frames = int((sim["t"][-1] - sim["t"][0]) * fps + 1e-9) + 1
    # The BVH importer sets frame_end one past the last frame (and the glTF one starts at
    # frame 0): count the action's keyframes instead.
    first, last = arm.animation_data.action.frame_range
    frames = int(round(last - first)) + 1
    if frames != expected_frames:
        raise RuntimeError("%d frames imported, expected %d" % (frames, expected_frames))
    worst, on_rows, leaf_angle = (0.0, None), 0.0, 0.0
    row_times = set(round(t * 1e6) for t in sim["t"])
    for i in range(frames):
        scene.frame_set(int(round(first)) + i)
        t = sim["t"][0] + i / fps
        hip_x = at(sim, "hip_x", t) if case["in_place"] else 0.0
        for bone, (point, lateral) in CHECKS.items():
            w = arm.matrix_world @ arm.pose.bones[bone].head
            # Blender (x, y, z) = file (X, -Z, Y) with either importer's default axes: back
            # to the file's axes, then to metres.
            got = (w.x / scale, w.z / scale, -w.y / scale)
            want = (lateral, at(sim, point + "_y", t), at(sim, point + "_x", t) - hip_x)
            err = max(abs(g - e) for g, e in zip(got, want))
            if err > worst[0]:
                worst = (err, {"frame": i, "t": t, "bone": bone, "got": got, "want": want})
            if round(t * 1e6) in row_times:
                on_rows = max(on_rows, err)
        if case["kind"] == "bvh":
            # The leaves' orientation (their bones end at the BVH end sites): feet level and
            # pointing forward, hands along the forearm.
            for bone, want in LEAVES(sim, t).items():
                b = arm.pose.bones[bone]
                d = arm.matrix_world.to_3x3() @ (b.tail - b.head)
                got = Vector((d.x, d.z, -d.y))
                leaf_angle = max(leaf_angle, got.angle(Vector(want)))
    result = {"name": case["name"], "frames": frames, "max_error_m": worst[0], "max_error_on_rows_m": on_rows, "worst": worst[1]}
    if case["kind"] == "bvh":
        result["max_leaf_angle_rad"] = leaf_angle
    return result


def LEAVES(sim, t):
    """Expected directions (file axes) of the leaf bones at time t."""
    hand = {}
    for side in ("l", "r"):
        dx = at(sim, "hand_%s_x" % side, t) - at(sim, "elbow_%s_x" % side, t)
        dy = at(sim, "hand_%s_y" % side, t) - at(sim, "elbow_%s_y" % side, t)
        hand[side] = (0.0, dy, dx)
    return {"LeftFoot": (0.0, 0.0, 1.0), "RightFoot": (0.0, 0.0, 1.0), "LeftHand": hand["l"], "RightHand": hand["r"]}


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    cases_path, result_path = argv[0], argv[1]
    with _open(cases_path) as f:
        cases = json.load(f)
    results, failed = [], 0
    for case in cases:
        try:
            r = check(case)
            r["ok"] = r["max_error_m"] < TOLERANCE_M and r["max_error_on_rows_m"] < ROW_TOLERANCE_M and r.get("max_leaf_angle_rad", 0.0) < LEAF_TOLERANCE_RAD
        except Exception as e:  # report every case, then fail
            r = {"name": case["name"], "ok": False, "error": repr(e)}
        failed += not r["ok"]
        results.append(r)
        r["kind"] = case["kind"]
        if r["ok"]:
            leaf = ", leaf bones within %.1e rad" % r["max_leaf_angle_rad"] if "max_leaf_angle_rad" in r else ""
            print("ok blender-%s %s: %d frames, max error %.2e m (%.2e m at trajectory rows)%s" % (case["kind"], r["name"], r["frames"], r["max_error_m"], r["max_error_on_rows_m"], leaf))
        else:
            print("FAIL blender-%s %s: %s" % (case["kind"], r["name"], r.get("error") or r))
    with _open(result_path, "w") as f:
        json.dump({"cases": results}, f, indent=1)
    sys.exit(1 if failed else 0)


main()
