"""Writes a capture's cameras with pycolmap (COLMAP 4's own writers), for the importer's tests.

usage: python colmap_capture.py SPEC.json OUT_DIR

SPEC.json: {"camera": {"model": "PINHOLE", "width": 640, "height": 480, "params": [...]},
            "images": [{"name": "frame_0001.png", "eye": [x, y, z], "target": [x, y, z], "up": [x, y, z]}, ...],
            "rig": false}
Each image looks from `eye` at `target` with `up` as the screen's up. The pose is built in
COLMAP's convention (world-to-camera, OpenCV camera: x right, y down, z forward) and then
*checked with COLMAP's own projection*: the target lands on the principal point, a point
above the target (along up) above it in the image (smaller v), a point to the right of the
view to the right (larger u). So the files hold what the spec says, whatever our importer
believes about conventions.

Writes OUT_DIR/text (write_text: cameras/images/rigs/frames/points3D .txt), OUT_DIR/binary
(write_binary) and OUT_DIR/transforms.json, the same cameras as nerfstudio's
`colmap_to_json(..., keep_original_world_coordinate=True)` writes them (c2w = inverse of
world-to-camera with the y and z axes flipped to OpenGL's; intrinsics fl_x, fl_y, cx, cy,
w, h). With "rig": true a second camera is mounted on a rig beside the first (COLMAP 4 rigs).
Prints COLMAP_CAPTURE_RESULT {json} with the projections it checked.
"""
import json
import os
import sys

import numpy as np
import pycolmap


def world_to_camera(eye, target, up):
    eye, target, up = (np.asarray(v, dtype=float) for v in (eye, target, up))
    z = target - eye
    z /= np.linalg.norm(z)
    down = -(up - np.dot(up, z) * z)
    y = down / np.linalg.norm(down)
    x = np.cross(y, z)
    rotation = np.stack([x, y, z])  # rows: the camera axes in world coordinates
    return rotation, -rotation @ eye


def main(spec_path, out_dir):
    with open(spec_path) as f:
        spec = json.load(f)
    c = spec["camera"]
    reconstruction = pycolmap.Reconstruction()
    model = getattr(pycolmap.CameraModelId, c["model"])
    camera = pycolmap.Camera(camera_id=1, model=model, width=c["width"], height=c["height"], params=c["params"])
    checks = []
    if spec.get("rig"):
        second = pycolmap.Camera(camera_id=2, model=model, width=c["width"], height=c["height"], params=c["params"])
        reconstruction.add_camera(camera)
        reconstruction.add_camera(second)
        rig = pycolmap.Rig(rig_id=1)
        rig.add_ref_sensor(camera.sensor_id)
        beside = pycolmap.Rigid3d(pycolmap.Rotation3d(np.array([0.0, 0.0, 0.0, 1.0])), np.array([-0.1, 0.0, 0.0]))
        rig.add_sensor(second.sensor_id, beside)
        reconstruction.add_rig(rig)
    else:
        reconstruction.add_camera_with_trivial_rig(camera)
    for i, im in enumerate(spec["images"], start=1):
        rotation, translation = world_to_camera(im["eye"], im["target"], im["up"])
        cam_from_world = pycolmap.Rigid3d(pycolmap.Rotation3d(rotation), translation)
        if spec.get("rig"):
            frame = pycolmap.Frame(frame_id=i, rig_id=1)
            frame.rig_from_world = cam_from_world
            frame.add_data_id(pycolmap.data_t(camera.sensor_id, 2 * i - 1))
            frame.add_data_id(pycolmap.data_t(second.sensor_id, 2 * i))
            reconstruction.add_frame(frame)
            for image_id, camera_id, prefix in ((2 * i - 1, 1, "left"), (2 * i, 2, "right")):
                image = pycolmap.Image(name=f"{prefix}/{im['name']}", camera_id=camera_id, image_id=image_id)
                image.frame_id = i
                reconstruction.add_image(image)
            reconstruction.register_frame(i)
        else:
            image = pycolmap.Image(name=im["name"], camera_id=1, image_id=i)
            reconstruction.add_image_with_trivial_frame(image, cam_from_world)
        # COLMAP's own projection of known points (reads the pose back from the reconstruction).
        image = reconstruction.image(2 * i - 1 if spec.get("rig") else i)
        pose = image.cam_from_world()
        eye, target, up = (np.asarray(v, dtype=float) for v in (im["eye"], im["target"], im["up"]))
        forward = (target - eye) / np.linalg.norm(target - eye)
        right = np.cross(forward, up)
        right /= np.linalg.norm(right)
        distance = np.linalg.norm(target - eye)
        project = lambda p: camera.img_from_cam(pose * p)
        centre, above, beside_right = project(target), project(target + 0.1 * distance * up), project(target + 0.1 * distance * right)
        cx, cy = camera.principal_point_x, camera.principal_point_y
        checks.append({
            "name": im["name"],
            "centre": [float(centre[0]), float(centre[1])],
            "above_is_up": bool(above[1] < cy - 1e-6),
            "right_is_right": bool(beside_right[0] > cx + 1e-6),
            "centre_ok": bool(abs(centre[0] - cx) < 1e-6 and abs(centre[1] - cy) < 1e-6),
        })
    for kind in ("text", "binary"):
        path = os.path.join(out_dir, kind)
        os.makedirs(path, exist_ok=True)
        (reconstruction.write_text if kind == "text" else reconstruction.write_binary)(path)
    # transforms.json as nerfstudio's colmap_to_json writes it (keep_original_world_coordinate=True).
    frames = []
    for image_id in sorted(reconstruction.images):
        image = reconstruction.image(image_id)
        w2c = np.eye(4)
        w2c[:3, :] = image.cam_from_world().matrix()
        c2w = np.linalg.inv(w2c)
        c2w[0:3, 1:3] *= -1
        frames.append({"file_path": f"images/{image.name}", "transform_matrix": c2w.tolist()})
    fx, fy = (camera.params[0], camera.params[0]) if camera.model_name.startswith("SIMPLE") else (camera.params[0], camera.params[1])
    transforms = {
        "w": camera.width, "h": camera.height, "fl_x": float(fx), "fl_y": float(fy),
        "cx": camera.principal_point_x, "cy": camera.principal_point_y, "k1": 0.0, "k2": 0.0, "p1": 0.0, "p2": 0.0,
        "camera_model": "OPENCV", "frames": frames, "applied_transform": np.eye(4)[:3, :].tolist(),
    }
    with open(os.path.join(out_dir, "transforms.json"), "w") as f:
        json.dump(transforms, f, indent=4)
    print("COLMAP_CAPTURE_RESULT " + json.dumps({"pycolmap": pycolmap.__version__, "checks": checks, "files": sorted(os.listdir(os.path.join(out_dir, "text")))}))
    ok = all(c["centre_ok"] and c["above_is_up"] and c["right_is_right"] for c in checks)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
