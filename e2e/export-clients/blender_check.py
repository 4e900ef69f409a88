"""Blender client check for the glTF camera export (web/headless/export/gltf.ts).

Run:  blender -b --factory-startup --python e2e/export-clients/blender_check.py -- file.glb expected.json

`expected.json` is the baked camera JSON of the same samples (web/headless/export/baked.ts:
format "optflowcam-baked-camera": fps, frames[{time, eye, up, quaternion, vfovDeg}]).

Blender is Z-up; its glTF importer converts glTF's Y-up to Z-up, (x, y, z) -> (x, -z, y).
Blender cameras, like glTF ones, look down local -Z with local +Y up, so after that axis
conversion we compare: world position, view direction (-Z column of the world matrix) and
up (+Y column). Poses are compared at the exported frames (the glTF keyframes), where the
importer's interpolation cannot matter. The importer maps glTF time t to frame
t * scene.render.fps, so the scene fps is set to the export fps before importing.

Prints one line `BLENDER_CHECK_RESULT {json}` and exits 1 on any mismatch (2 on bad usage).
The yfov animation (KHR_animation_pointer) is reported, not required: Blender 3.4 ignores
the extension, so the lens stays at the first yfov; that first yfov must match.
"""
import numpy

numpy.bool = bool  # Blender 3.4's bundled glTF importer still uses the removed numpy.bool

import json
import math
import sys

import bpy

POSITION_RELATIVE_TOLERANCE = 1e-5
ANGLE_TOLERANCE_DEG = 1e-3
FRAMES_TO_CHECK = 9


def finish(result, code):
    print("BLENDER_CHECK_RESULT " + json.dumps(result), flush=True)
    sys.stdout.flush()
    # os._exit skips Blender's own shutdown noise but keeps our exit status.
    import os

    os._exit(code)


def to_blender(v):
    """glTF / our Y-up world -> Blender Z-up, as the importer converts."""
    return (v[0], -v[2], v[1])


def angle_deg(a, b):
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    c = sum(x * y for x, y in zip(a, b)) / (na * nb)
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def rotate(q, v):
    x, y, z, w = q
    tx, ty, tz = 2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx))


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 2:
        finish({"ok": False, "error": "usage: blender -b --python blender_check.py -- file.glb expected.json"}, 2)
    glb_path, expected_path = argv
    with open(expected_path) as f:
        expected = json.load(f)
    fps = expected["fps"]
    frames = expected["frames"]

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))
    scene.render.fps_base = scene.render.fps / fps
    bpy.ops.import_scene.gltf(filepath=glb_path)

    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if len(cameras) != 1:
        finish({"ok": False, "error": "expected one camera, found %d" % len(cameras)}, 1)
    cam = cameras[0]

    picks = sorted({round(i * (len(frames) - 1) / (FRAMES_TO_CHECK - 1)) for i in range(FRAMES_TO_CHECK)})
    scale = max(1.0, max(math.sqrt(sum(c * c for c in fr["eye"])) for fr in frames))
    worst = {"position_relative": 0.0, "direction_deg": 0.0, "up_deg": 0.0}
    failures = []
    for i in picks:
        fr = frames[i]
        blender_frame = fr["time"] * scene.render.fps / scene.render.fps_base
        whole = math.floor(blender_frame)
        scene.frame_set(whole, subframe=blender_frame - whole)
        m = cam.matrix_world
        pos = (m[0][3], m[1][3], m[2][3])
        direction = (-m[0][2], -m[1][2], -m[2][2])
        up = (m[0][1], m[1][1], m[2][1])
        want_pos = to_blender(fr["eye"])
        want_dir = to_blender(rotate(fr["quaternion"], (0.0, 0.0, -1.0)))
        want_up = to_blender(fr["up"])
        err_pos = math.sqrt(sum((a - b) ** 2 for a, b in zip(pos, want_pos))) / scale
        err_dir = angle_deg(direction, want_dir)
        err_up = angle_deg(up, want_up)
        worst["position_relative"] = max(worst["position_relative"], err_pos)
        worst["direction_deg"] = max(worst["direction_deg"], err_dir)
        worst["up_deg"] = max(worst["up_deg"], err_up)
        if err_pos > POSITION_RELATIVE_TOLERANCE or err_dir > ANGLE_TOLERANCE_DEG or err_up > ANGLE_TOLERANCE_DEG:
            failures.append({"frame": i, "time": fr["time"], "position": pos, "expected_position": want_pos,
                             "direction": direction, "expected_direction": want_dir, "up": up, "expected_up": want_up})

    data = cam.data
    fov_fcurves = []
    for owner in (data, cam):
        ad = owner.animation_data
        if ad and ad.action:
            fov_fcurves += [fc.data_path for fc in ad.action.fcurves if fc.data_path in ("lens", "angle", "angle_y")]
    scene.frame_set(math.floor(frames[0]["time"] * scene.render.fps / scene.render.fps_base))
    first_yfov_deg = math.degrees(data.angle_y) if data.sensor_fit == "VERTICAL" else None
    yfov_error = None if first_yfov_deg is None else abs(first_yfov_deg - frames[0]["vfovDeg"])
    if yfov_error is None or yfov_error > ANGLE_TOLERANCE_DEG * 10:
        failures.append({"yfov": first_yfov_deg, "sensor_fit": data.sensor_fit, "expected_first_yfov": frames[0]["vfovDeg"]})
    vfovs = [fr["vfovDeg"] for fr in frames]
    result = {
        "ok": not failures,
        "blender": bpy.app.version_string,
        "frames_checked": len(picks),
        "worst": worst,
        "yfov": {
            "animated_in_blender": bool(fov_fcurves),
            "animated_paths": fov_fcurves,
            "first_yfov_deg": first_yfov_deg,
            "expected_first_yfov_deg": frames[0]["vfovDeg"],
            "expected_range_deg": [min(vfovs), max(vfovs)],
            "note": "lens animated from KHR_animation_pointer" if fov_fcurves else
                    "KHR_animation_pointer ignored by this Blender: the lens stays at the first yfov",
        },
        "failures": failures[:5],
    }
    finish(result, 0 if not failures else 1)


try:
    main()
except SystemExit:
    raise
except BaseException as e:  # report, never a bare traceback only
    finish({"ok": False, "error": "%s: %s" % (type(e).__name__, e)}, 1)
