"""Blender as a real producer of camera animations, for the importer (web/headless/import).

Run:  python -- out.glb expected.json [flight]   (with the `bpy` module: Blender 4.2+ as a Python package)

Builds a scene with a cube and a camera animated in location, rotation and lens (Bézier
keys, Blender's defaults: `four` keys at frames 1–61, or the `five`-key flight at frames
1, 31, …, 121 whose rotation also rolls), exports it with Blender's own glTF exporter —
"Scene" animation mode with KHR_animation_pointer, so the lens becomes an animated yfov —
and writes, per frame, the camera as Blender evaluates it, in glTF's Y-up axes:
{"blender", "fps", "frames": [{"frame", "time", "eye", "forward", "up", "yfov"}]}.

Blender is Z-up; its exporter maps (x, y, z) -> (x, z, -y). Cameras look down local -Z
with local +Y up in both. yfov follows the exporter for sensor fit AUTO on a landscape
frame: hfov = 2 atan(sensor_width / 2 / lens), tan(yfov/2) = tan(hfov/2) / aspect.
Prints `BLENDER_EXPORT_RESULT {json}`; exit 1 on failure.
"""
import json
import math
import os
import sys

import bpy

KEYS = [  # frame, location (Blender, Z up), rotation (XYZ Euler, rad), lens (mm)
    (1, (6.0, -6.0, 3.0), (1.2, 0.0, 0.8), 35.0),
    (21, (2.0, -7.0, 2.0), (1.3, 0.1, 0.3), 50.0),
    (41, (-4.0, -5.0, 4.0), (1.0, -0.1, -0.6), 80.0),
    (61, (-6.0, 2.0, 3.0), (1.25, 0.0, -1.6), 28.0),
]
FLIGHTS = {
    "four": KEYS,
    "five": [  # a roll (Y of the XYZ Euler) at every key
        (1, (7.0, -7.0, 3.5), (1.2, 0.0, 0.78), 35.0),
        (31, (2.5, -8.0, 2.0), (1.35, 0.25, 0.3), 55.0),
        (61, (-5.0, -5.5, 4.5), (1.05, -0.3, -0.65), 85.0),
        (91, (-7.0, 1.5, 3.0), (1.3, 0.15, -1.55), 30.0),
        (121, (-2.0, 6.5, 5.0), (1.1, -0.2, -2.6), 45.0),
    ],
}
FPS = 30
WIDTH, HEIGHT = 1920, 1080


def to_gltf(v):
    return [v[0], v[2], -v[1]]


def main():
    args = sys.argv[sys.argv.index("--") + 1 :]
    out, expected = args[:2]
    keys = FLIGHTS[args[2] if len(args) > 2 else "four"]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = FPS
    scene.frame_start, scene.frame_end = keys[0][0], keys[-1][0]
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    data = bpy.data.cameras.new("ShotCamera")
    camera = bpy.data.objects.new("Shot", data)
    scene.collection.objects.link(camera)
    scene.camera = camera
    bpy.ops.mesh.primitive_cube_add(size=1)
    for frame, location, rotation, lens in keys:
        camera.location = location
        camera.rotation_euler = rotation
        data.lens = lens
        camera.keyframe_insert("location", frame=frame)
        camera.keyframe_insert("rotation_euler", frame=frame)
        data.keyframe_insert("lens", frame=frame)
    bpy.ops.export_scene.gltf(
        filepath=out, export_format="GLB", export_cameras=True, export_animations=True,
        export_animation_mode="SCENE", export_pointer_animation=True,
    )
    aspect = WIDTH / HEIGHT
    frames = []
    for frame in range(scene.frame_start, scene.frame_end + 1):
        scene.frame_set(frame)
        m = camera.matrix_world
        hfov = 2 * math.atan(data.sensor_width / 2 / data.lens)
        frames.append({
            "frame": frame,
            "time": frame / FPS,
            "eye": to_gltf(m.col[3][:3]),
            "forward": to_gltf([-c for c in m.col[2][:3]]),
            "up": to_gltf(m.col[1][:3]),
            "yfov": 2 * math.atan(math.tan(hfov / 2) / aspect),
        })
    with open(expected, "w") as f:
        json.dump({"blender": bpy.app.version_string, "fps": FPS, "frames": frames}, f)
    print("BLENDER_EXPORT_RESULT " + json.dumps({"ok": True, "blender": bpy.app.version_string, "frames": len(frames)}), flush=True)


try:
    main()
except Exception as error:  # report, then fail
    print("BLENDER_EXPORT_RESULT " + json.dumps({"ok": False, "error": repr(error)}), flush=True)
    sys.stdout.flush()
    os._exit(1)
