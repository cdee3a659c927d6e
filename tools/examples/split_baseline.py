#!/usr/bin/python3
"""A baseline landmark method that is not BIFURC (docs/your-method.md): the bifurcation is where one
vessel cross-section becomes two along the sweep, the insertion point 20 mm cranial of it on the
parent vessel. Usable both ways the harness takes a whole method.

As a command (method.backend: command):

    tools/examples/split_baseline.py IN OUT

reads the recorded sweep folder IN (docs/recorded-sweep-format.md: sweep.yaml, frames.csv, the
masks) and writes OUT/predictions.json.

As a Python function (bifurc.run(..., method=method)): method(sweep) takes the dict the harness
gives (the arrays of bifurc.read_sweep: masks, poses, time_s, frame, pixel_spacing_mm,
image_to_probe, pose_time_offset_s) and returns the predictions dict.

The method:
 1. each frame's cross-sections: 8-connected regions of the mask of at least 2 mm^2;
 2. regions of consecutive frames are linked where they overlap (by at least a tenth of the
    smaller one);
 3. a split: a region of frame k linked to two or more regions of frame k + 1 that are linked to
    it alone, both of which go on for at least 5 frames;
 4. each split is a bifurcation at the midpoint of the two children's centres in frame k + 1 (the
    first plane where the lumens are apart), lifted to the world frame through the frame's pose
    and calibration; its confidence is the balance of the two children (smaller area / larger),
    and the most balanced split is the method's choice (listed first);
 5. the insertion point: the parent's centres followed back to earlier frames (cranial in a
    proximal-to-distal sweep) until they lie 20 mm from the bifurcation along the vessel,
    interpolated between the two frames around 20 mm; none when the parent ends sooner.
Every region's centre is reported as a vessel centre of its frame.
"""

import argparse
import csv
import json
import os
import sys

import cv2
import numpy as np

MIN_AREA_MM2 = 2.0
MIN_OVERLAP = 0.1
PERSIST_FRAMES = 5
INSERTION_OFFSET_MM = 20.0


def _quaternion_matrix(w, x, y, z):
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def read_sweep(folder):
    """A recorded sweep folder as the dict the harness gives a Python method (metres)."""
    import yaml  # python3-yaml
    with open(os.path.join(folder, "sweep.yaml")) as f:
        header = yaml.safe_load(f)
    X_PI = np.eye(4)
    X_PI[:3, :3] = _quaternion_matrix(*header["X_PI"]["rotation_wxyz"])
    X_PI[:3, 3] = np.array(header["X_PI"]["translation_mm"], float) / 1e3
    poses, times, frames, masks = [], [], [], []
    with open(os.path.join(folder, header.get("frames", "frames.csv"))) as f:
        for row in csv.DictReader(f):
            X = np.eye(4)
            X[:3, :3] = _quaternion_matrix(*(float(row[k]) for k in ("qw", "qx", "qy", "qz")))
            X[:3, 3] = np.array([float(row["px_mm"]), float(row["py_mm"]), float(row["pz_mm"])]) / 1e3
            poses.append(X)
            times.append(float(row["time_s"]))
            frames.append(int(row["frame"]))
            mask = cv2.imread(os.path.join(folder, row["mask"]), cv2.IMREAD_UNCHANGED)
            if mask is None:
                sys.exit(f"split_baseline.py: {row['mask']}: cannot read")
            masks.append(mask)
    return {"masks": np.stack(masks), "poses": np.stack(poses), "time_s": np.array(times), "frame": np.array(frames),
            "pixel_spacing_mm": tuple(header["pixel_spacing_mm"]), "image_to_probe": X_PI,
            "pose_time_offset_s": float(header.get("pose_time_offset_s", 0))}


def _image_planes(sweep):
    """X_WI per frame: the probe pose at the image's pose time (positions interpolated linearly,
    the rotation of the nearest recorded pose) times the calibration."""
    poses, t = np.asarray(sweep["poses"]), np.asarray(sweep["time_s"], float)
    offset = float(sweep.get("pose_time_offset_s", 0))
    planes = []
    for k in range(len(t)):
        X = poses[k].copy()
        if offset != 0:
            tp = t[k] + offset
            X[:3, 3] = [np.interp(tp, t, poses[:, i, 3]) for i in range(3)]
            X[:3, :3] = poses[int(np.argmin(np.abs(t - tp)))][:3, :3]
        planes.append(X @ np.asarray(sweep["image_to_probe"]))
    return planes


def method(sweep):
    """bifurc's method=fn: the sweep dict -> the predictions dict (predictions.json)."""
    sx, sy = (float(v) for v in sweep["pixel_spacing_mm"])
    masks = np.asarray(sweep["masks"])
    planes = _image_planes(sweep)
    frame_numbers = [int(f) for f in sweep["frame"]]

    def lift(k, u, v):
        return (planes[k] @ np.array([u * sx * 1e-3, v * sy * 1e-3, 0.0, 1.0]))[:3] * 1e3  # mm

    # 1. Cross-sections per frame.
    regions, labels = [], []
    for m in masks:
        count, lab, stats, centroids = cv2.connectedComponentsWithStats((m > 0).astype(np.uint8), connectivity=8)
        keep = [i for i in range(1, count) if stats[i, cv2.CC_STAT_AREA] * sx * sy >= MIN_AREA_MM2]
        regions.append([{"label": i, "area": int(stats[i, cv2.CC_STAT_AREA]), "u": float(centroids[i][0]),
                         "v": float(centroids[i][1])} for i in keep])
        labels.append(lab)
    # 2. Links between consecutive frames.
    succ = [[[] for _ in regions[k]] for k in range(len(regions))]
    pred = [[[] for _ in regions[k]] for k in range(len(regions))]
    for k in range(len(regions) - 1):
        for a, ra in enumerate(regions[k]):
            inside = labels[k] == ra["label"]
            for b, rb in enumerate(regions[k + 1]):
                overlap = int(np.count_nonzero(inside & (labels[k + 1] == rb["label"])))
                if overlap >= MIN_OVERLAP * min(ra["area"], rb["area"]):
                    succ[k][a].append(b)
                    pred[k + 1][b].append(a)

    def persists(k, b):
        n = 1
        while k + 1 < len(regions) and len(succ[k][b]) == 1 and len(pred[k + 1][succ[k][b][0]]) == 1:
            k, b, n = k + 1, succ[k][b][0], n + 1
        return n

    # 3-4. Splits.
    candidates = []
    for k in range(len(regions) - 1):
        for a in range(len(regions[k])):
            children = [b for b in succ[k][a] if pred[k + 1][b] == [a] and persists(k + 1, b) >= PERSIST_FRAMES]
            if len(children) < 2:
                continue
            children.sort(key=lambda b: -regions[k + 1][b]["area"])
            b1, b2 = regions[k + 1][children[0]], regions[k + 1][children[1]]
            p = (lift(k + 1, b1["u"], b1["v"]) + lift(k + 1, b2["u"], b2["v"])) / 2
            candidates.append({"k": k, "a": a, "position": p, "balance": b2["area"] / b1["area"]})
    candidates.sort(key=lambda c: (-c["balance"], c["k"]))
    bifurcations = [{"position_mm": [float(x) for x in c["position"]], "time_s": float(sweep["time_s"][c["k"] + 1]),
                     "confidence": float(c["balance"])} for c in candidates]
    # 5. The insertion point of the choice: back along its parent.
    insertion = None
    if candidates:
        c = candidates[0]
        k, a = c["k"], c["a"]
        prev_point, along = c["position"], 0.0
        while True:
            r = regions[k][a]
            point = lift(k, r["u"], r["v"])
            step = float(np.linalg.norm(point - prev_point))
            if along + step >= INSERTION_OFFSET_MM and step > 0:
                f = (INSERTION_OFFSET_MM - along) / step
                insertion = [float(x) for x in prev_point + f * (point - prev_point)]
                break
            along += step
            prev_point = point
            if k == 0 or len(pred[k][a]) != 1 or len(succ[k - 1][pred[k][a][0]]) != 1:
                break  # the parent ends (or merges) before 20 mm
            k, a = k - 1, pred[k][a][0]
    centres = [{"frame": frame_numbers[k], "u_px": r["u"], "v_px": r["v"], "radius_px": float(np.sqrt(r["area"] / np.pi))}
               for k in range(len(regions)) for r in regions[k]]
    return {"method": "split baseline (tools/examples/split_baseline.py)", "bifurcations": bifurcations,
            "insertion_point_mm": insertion, "vessel_centres": centres}


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="recorded sweep folder")
    p.add_argument("output", help="folder to write predictions.json into")
    a = p.parse_args(argv)
    predictions = method(read_sweep(a.input))
    with open(os.path.join(a.output, "predictions.json"), "w") as f:
        json.dump(predictions, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1:])
