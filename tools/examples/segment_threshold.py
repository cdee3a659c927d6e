#!/usr/bin/python3
"""A classical segmentation from outside (docs/your-method.md): OpenCV in Python, usable both ways
the harness takes a segmentation network.

As a command (segmentation.backend: command, command_layout png or nnunet):

    tools/examples/segment_threshold.py IN OUT --spacing-mm SX SY

reads every 8-bit B-mode PNG in IN and writes a 0/255 mask of the same size into OUT: the same
file name (png layout), or NAME.png for nnU-Net's NAME_0000.png (nnunet layout).

As a Python function (bifurc.run(..., segmenter=segment)): segment(frames, info) takes the
N x H x W uint8 frames and info["pixel_spacing_mm"] and returns N x H x W uint8 masks.

The method (not the harness's own classical backend): speckle reduction by a median and a
bilateral filter; lumens as pixels darker than the local mean (OpenCV's adaptive threshold over a
window of about 8 mm); an opening and a closing; holes filled; connected regions kept when their
area, depth, circularity and contrast look like a vessel's cross-section; each kept region grown
by 2 px (the threshold lies inside the blurred edge).
"""

import argparse
import os
import sys

import cv2
import numpy as np


DARK_RATIO = 0.7
LOCAL_MM = 10.0


def _odd(n):
    n = max(3, int(round(n)))
    return n if n % 2 else n + 1


def segment_frame(bmode, spacing_mm):
    """One 8-bit B-mode frame (H x W) -> a 0/255 uint8 mask of its vessels."""
    sx, sy = float(spacing_mm[0]), float(spacing_mm[1])
    smooth = cv2.medianBlur(bmode, 5)
    smooth = cv2.bilateralFilter(smooth, 7, 30, 5)
    # Lumens: darker than DARK_RATIO of the local mean (a window of about LOCAL_MM), where the
    # local mean is tissue (not a shadow or the gel).
    local = cv2.blur(smooth.astype(np.float32), (_odd(LOCAL_MM / sx), _odd(LOCAL_MM / sy)))
    dark = ((smooth.astype(np.float32) < DARK_RATIO * local) & (local > 15)).astype(np.uint8) * 255
    dark = cv2.morphologyEx(dark, cv2.MORPH_OPEN, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5)))
    dark = cv2.morphologyEx(dark, cv2.MORPH_CLOSE, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (7, 7)))
    # Fill holes: what the border cannot reach through the background is inside a region.
    flood = dark.copy()
    h, w = dark.shape
    cv2.floodFill(flood, np.zeros((h + 2, w + 2), np.uint8), (0, 0), 255)
    dark = dark | cv2.bitwise_not(flood)
    count, labels, stats, centroids = cv2.connectedComponentsWithStats(dark, connectivity=8)
    out = np.zeros_like(dark)
    for i in range(1, count):
        x, y, cw, ch, area = stats[i]
        area_mm2 = area * sx * sy
        depth_mm = centroids[i][1] * sy
        if not (3.0 <= area_mm2 <= 250.0) or not (3.0 <= depth_mm <= 45.0) or y + ch >= h:
            continue
        region = (labels == i).astype(np.uint8)
        contours, _ = cv2.findContours(region, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        perimeter = cv2.arcLength(contours[0], True)
        if perimeter <= 0 or 4 * np.pi * area / (perimeter * perimeter) < 0.45:
            continue
        ring = cv2.dilate(region, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (15, 15))) - region
        inside, around = smooth[region > 0].mean(), smooth[ring > 0].mean()
        if around <= 0 or 1 - inside / around < 0.35:
            continue
        out[region > 0] = 255
    return cv2.dilate(out, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5)))


def segment(frames, info):
    """bifurc's segmenter=fn: N x H x W uint8 frames -> N x H x W uint8 masks (0/255)."""
    spacing = info["pixel_spacing_mm"]
    return np.stack([segment_frame(np.ascontiguousarray(f), spacing) for f in frames])


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input", help="folder of 8-bit B-mode PNGs")
    p.add_argument("output", help="folder for the masks")
    p.add_argument("--spacing-mm", nargs=2, type=float, default=(0.15, 0.195), metavar=("SX", "SY"),
                   help="lateral and axial pixel spacing (mm)")
    a = p.parse_args(argv)
    names = sorted(n for n in os.listdir(a.input) if n.endswith(".png"))
    if not names:
        sys.exit(f"segment_threshold.py: no PNG in {a.input}")
    for name in names:
        bmode = cv2.imread(os.path.join(a.input, name), cv2.IMREAD_UNCHANGED)
        if bmode is None or bmode.ndim != 2 or bmode.dtype != np.uint8:
            sys.exit(f"segment_threshold.py: {name}: not an 8-bit grey PNG")
        out = name[: -len("_0000.png")] + ".png" if name.endswith("_0000.png") else name
        cv2.imwrite(os.path.join(a.output, out), segment_frame(bmode, a.spacing_mm))


if __name__ == "__main__":
    main(sys.argv[1:])
