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

A case with "loop": true is a looped clip (cpgwalk run --loop) instead: its first and last
frame must be the same pose, every bone's head within 1 mm relative to the Root bone; its
"contacts" sidecar (and, for a glb, the intervals in the animation's extras, read from the
file) must equal the reference trajectory's contact_l/contact_r columns over the cycle.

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
# bone -> (trajectory.csv point, lateral offset X), point feet: LeftFoot is the shank's end,
# the toe (= heel = ankle).
CHECKS = {
    "Hips": ("hip", 0.0),
    "LeftLeg": ("knee_l", HIP_HALF_WIDTH),
    "RightLeg": ("knee_r", -HIP_HALF_WIDTH),
    "LeftFoot": ("toe_l", HIP_HALF_WIDTH),
    "RightFoot": ("toe_r", -HIP_HALF_WIDTH),
    "LeftHand": ("hand_l", SHOULDER_HALF_WIDTH),
    "RightHand": ("hand_r", -SHOULDER_HALF_WIDTH),
}
# With feet (the armature has LeftToeBase): LeftFoot is the ankle, LeftToeBase the toe.
FEET_CHECKS = dict(CHECKS, LeftFoot=("ankle_l", HIP_HALF_WIDTH), RightFoot=("ankle_r", -HIP_HALF_WIDTH), LeftToeBase=("toe_l", HIP_HALF_WIDTH), RightToeBase=("toe_r", -HIP_HALF_WIDTH))
# The heel and the toe must be within 1 cm of the trajectory's heel and toe points (issue 10).
# With feet the heel is no joint: it is the trajectory's heel at the first frame, carried by the
# foot bone's deformation (rest to pose) to every other frame. With point feet the heel is the
# toe, LeftFoot's head.
FOOT_TOLERANCE_M = 0.01
HEELS = {"LeftFoot": ("heel_l", HIP_HALF_WIDTH), "RightFoot": ("heel_r", -HIP_HALF_WIDTH)}


def read_csv(path):
    with _open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = {name: i for i, name in enumerate(header)}
    data = {}
    points = set(p for p, _ in FEET_CHECKS.values()) | set(p for p, _ in HEELS.values())
    for name in ["t", "elbow_l_x", "elbow_l_y", "elbow_r_x", "elbow_r_y"] + [p + "_" + a for p in points for a in ("x", "y")]:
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
        # A loop's frame rate is not a whole number: fps / fps_base.
        scene.render.fps = int(round(case["fps"]))
        scene.render.fps_base = scene.render.fps / case["fps"]
        result = bpy.ops.import_scene.gltf(filepath=case["file"])
    if result != {"FINISHED"}:
        raise RuntimeError("import failed: %s" % result)
    if abs(scene.render.fps / scene.render.fps_base - case["fps"]) > 1e-3:
        raise RuntimeError("scene fps %s/%s, expected %s" % (scene.render.fps, scene.render.fps_base, case["fps"]))
    return next(o for o in scene.objects if o.type == "ARMATURE")


def heel_error(arm, sim, t, hip_x, scale, rest, first):
    """The largest distance (m) of a heel from the trajectory's at time t; `rest` holds each
    heel's rest-pose position (filled at the first frame)."""
    worst = 0.0
    for bone, (point, lateral) in HEELS.items():
        want = Vector((lateral, -(at(sim, point + "_x", t) - hip_x), at(sim, point + "_y", t))) * scale
        b = arm.pose.bones[bone]
        deform = arm.matrix_world @ b.matrix @ b.bone.matrix_local.inverted()
        if first:
            rest[bone] = deform.inverted() @ want
        worst = max(worst, ((deform @ rest[bone]) - want).length / scale)
    return worst


def check(case):
    arm = import_file(case)
    feet = "LeftToeBase" in arm.pose.bones
    checks = FEET_CHECKS if feet else CHECKS
    missing = [b for b in checks if b not in arm.pose.bones]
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
    worst, on_rows, leaf_angle, foot_err, rest = (0.0, None), 0.0, 0.0, 0.0, {}
    row_times = set(round(t * 1e6) for t in sim["t"])
    for i in range(frames):
        scene.frame_set(int(round(first)) + i)
        t = sim["t"][0] + i / fps
        hip_x = at(sim, "hip_x", t) if case["in_place"] else 0.0
        for bone, (point, lateral) in checks.items():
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
            if bone.endswith("ToeBase") or (bone.endswith("Foot") and not feet):
                foot_err = max(foot_err, err)
        if feet:
            foot_err = max(foot_err, heel_error(arm, sim, t, hip_x, scale, rest, i == 0))
        else:
            # Point feet: the heel is the toe, LeftFoot's head.
            for bone, (point, lateral) in HEELS.items():
                w = arm.matrix_world @ arm.pose.bones[bone].head
                want = (lateral, at(sim, point + "_y", t), at(sim, point + "_x", t) - hip_x)
                foot_err = max(foot_err, max(abs(g - e) for g, e in zip((w.x / scale, w.z / scale, -w.y / scale), want)))
        if case["kind"] == "bvh":
            # The leaves' orientation (their bones end at the BVH end sites): feet level and
            # pointing forward, hands along the forearm.
            for bone, want in LEAVES(sim, t, feet).items():
                b = arm.pose.bones[bone]
                d = arm.matrix_world.to_3x3() @ (b.tail - b.head)
                got = Vector((d.x, d.z, -d.y))
                leaf_angle = max(leaf_angle, got.angle(Vector(want)))
    result = {"name": case["name"], "frames": frames, "max_error_m": worst[0], "max_error_on_rows_m": on_rows, "worst": worst[1], "feet": feet, "max_heel_toe_error_m": foot_err}
    if case["kind"] == "bvh":
        result["max_leaf_angle_rad"] = leaf_angle
    return result


LOOP_TOLERANCE_M = 0.001


def check_loop(case):
    """A looped clip: first frame = last frame (relative to Root); contacts = trajectory."""
    arm = import_file(case)
    scene = bpy.context.scene
    first, last = arm.animation_data.action.frame_range
    names = [b.name for b in arm.pose.bones]
    if "Root" not in names:
        raise RuntimeError("no Root bone after import: %s" % names)

    def relative(frame):
        # At the keyframe itself: a loop's keys need not fall on whole frames.
        whole = int(frame // 1)
        scene.frame_set(whole, subframe=frame - whole)
        root = arm.matrix_world @ arm.pose.bones["Root"].head
        return {n: (arm.matrix_world @ arm.pose.bones[n].head) - root for n in names}

    a, b = relative(first), relative(last)
    closure = max((a[n] - b[n]).length for n in names) / case["scale"]
    with _open(case["contacts"]) as f:
        sidecar = json.load(f)
    if case["kind"] == "glb":
        with _open(case["file"], "rb") as f:
            data = f.read()
        n = int.from_bytes(data[12:16], "little")
        extras = json.loads(data[20:20 + n])["animations"][0]["extras"]
        if extras["contacts"] != sidecar["contacts"]:
            raise RuntimeError("glb extras contacts differ from the sidecar")
    rows = contact_rows(case["csv"], sidecar)
    frames = int(round(last - first)) + 1
    if frames != sidecar["frames"]:
        raise RuntimeError("%d frames imported, the sidecar says %d" % (frames, sidecar["frames"]))
    return {"name": case["name"], "frames": frames, "closure_m": closure, "contact_rows": rows, "max_error_m": closure, "max_error_on_rows_m": 0.0}


def contact_rows(csv_path, sidecar):
    """Checks every reference row of the cycle against the sidecar's intervals (start <= t <
    end; the loop's last instant is its first); returns the number of rows checked."""
    with _open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    cols = {name: i for i, name in enumerate(rows[0])}
    t0, period = sidecar["start_s"], sidecar["loop"]["period_s"]
    checked = 0
    for r in rows[1:]:
        c = float(r[cols["t"]]) - t0
        if c < -1e-9 or c > period + 1e-9:
            continue
        if c > period - 1e-9:
            c = 0.0
        checked += 1
        for foot, col in (("left", "contact_l"), ("right", "contact_r")):
            want = float(r[cols[col]]) != 0.0
            got = any(a - 1e-9 <= c < b - 1e-9 for a, b in sidecar["contacts"][foot])
            if got != want:
                raise RuntimeError("%s at clip time %.6f s: trajectory %s, intervals %s" % (col, c, want, sidecar["contacts"][foot]))
    if checked < 100:
        raise RuntimeError("only %d reference rows in the cycle" % checked)
    return checked


def LEAVES(sim, t, feet=False):
    """Expected directions (file axes) of the leaf bones at time t (with feet the toe bases,
    whose direction the heel check covers, are not listed)."""
    hand = {}
    for side in ("l", "r"):
        dx = at(sim, "hand_%s_x" % side, t) - at(sim, "elbow_%s_x" % side, t)
        dy = at(sim, "hand_%s_y" % side, t) - at(sim, "elbow_%s_y" % side, t)
        hand[side] = (0.0, dy, dx)
    leaves = {"LeftHand": hand["l"], "RightHand": hand["r"]}
    if not feet:
        leaves.update({"LeftFoot": (0.0, 0.0, 1.0), "RightFoot": (0.0, 0.0, 1.0)})
    return leaves


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    cases_path, result_path = argv[0], argv[1]
    with _open(cases_path) as f:
        cases = json.load(f)
    results, failed = [], 0
    for case in cases:
        try:
            if case.get("loop"):
                r = check_loop(case)
                r["ok"] = r["closure_m"] < LOOP_TOLERANCE_M
            else:
                r = check(case)
                r["ok"] = r["max_error_m"] < TOLERANCE_M and r["max_error_on_rows_m"] < ROW_TOLERANCE_M and r.get("max_leaf_angle_rad", 0.0) < LEAF_TOLERANCE_RAD and r["max_heel_toe_error_m"] < FOOT_TOLERANCE_M
        except Exception as e:  # report every case, then fail
            r = {"name": case["name"], "ok": False, "error": repr(e)}
        failed += not r["ok"]
        results.append(r)
        r["kind"] = case["kind"]
        if r["ok"] and case.get("loop"):
            print("ok blender-%s %s: %d frames, first and last frame %.2e m apart (relative to Root), contacts equal the trajectory at %d rows" % (case["kind"], r["name"], r["frames"], r["closure_m"], r["contact_rows"]))
        elif r["ok"]:
            leaf = ", leaf bones within %.1e rad" % r["max_leaf_angle_rad"] if "max_leaf_angle_rad" in r else ""
            print("ok blender-%s %s: %d frames, max error %.2e m (%.2e m at trajectory rows)%s, heel and toe within %.1e m (%s)" % (case["kind"], r["name"], r["frames"], r["max_error_m"], r["max_error_on_rows_m"], leaf, r["max_heel_toe_error_m"], "feet" if r["feet"] else "point feet"))
        else:
            print("FAIL blender-%s %s: %s" % (case["kind"], r["name"], r.get("error") or r))
    with _open(result_path, "w") as f:
        json.dump({"cases": results}, f, indent=1)
    sys.exit(1 if failed else 0)


main()
