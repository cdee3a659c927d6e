#!/usr/bin/python3
"""Independent reader of the files `bifurc export --format plus,slicer` writes.

Not the project's parser: the pixels of every .mha come from VTK's vtkMetaImageReader (Debian's
python3-vtk9), the PNGs of the recorded-sweep folder from vtkPNGReader, the meshes from
vtkSTLReader; the per-frame PLUS fields, the NRRD container of every .seq.nrrd and the markups
JSON are read by the small readers below, written from the formats' documentation (PLUS
"Sequence file", teem's NRRD format page, Slicer's Sequences and markups schema pages).
Everything is compared with the folder's sweep.yaml, frames.csv, PNGs and ground_truth.json.

usage: formats_reader.py EXPORT_DIR       prints one line per checked file, exit 0 when all agree
"""
import csv
import gzip
import json
import math
import os
import re
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what)


# ---- the folder: sweep.yaml (flow-style lists), frames.csv, PNGs ----
def read_sweep_yaml(path):
    text = open(path).read()
    def numbers(key):
        m = re.search(r"^\s*" + key + r":\s*\[([^\]]*)\]", text, re.M)
        return [float(v) for v in m.group(1).split(",")]
    def number(key):
        return float(re.search(r"^\s*" + key + r":\s*(\S+)", text, re.M).group(1))
    return {"width": int(number("image_width_px")), "height": int(number("image_height_px")),
            "spacing": numbers("pixel_spacing_mm"), "t_mm": numbers("translation_mm"),
            "q": numbers("rotation_wxyz"), "offset": number("pose_time_offset_s")}


def quat_matrix(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def pose(t_mm, R):
    m = np.eye(4)
    m[:3, :3] = R
    m[:3, 3] = t_mm
    return m


def read_png(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w)
    return a[::-1, :]  # VTK's first row is the image's bottom row


# ---- PLUS sequence header (PLUS documentation: "FieldName = FieldValue" lines, ElementDataFile last) ----
def read_mha_header(path):
    fields = {}
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("latin-1").rstrip("\r\n")
            name, _, value = line.partition(" = ")
            fields[name.strip()] = value.strip()
            if name.strip() == "ElementDataFile":
                break
    return fields


def read_mha_pixels(path):
    r = vtk.vtkMetaImageReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, n = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(n, h, w)
    return a, img.GetSpacing()


def matrix16(text):
    v = [float(x) for x in text.split()]
    assert len(v) == 16, text
    return np.array(v).reshape(4, 4)


# ---- NRRD (teem's format page): magic line, "field: value", "key:=value", blank line, data ----
def read_nrrd(path):
    data = open(path, "rb").read()
    end = data.index(b"\n\n")
    header = data[:end].decode("latin-1").split("\n")
    body = data[end + 2:]
    check(header[0].startswith("NRRD000"), path + ": magic " + header[0])
    fields, keys = {}, {}
    for line in header[1:]:
        if line.startswith("#") or not line:
            continue
        if ":=" in line:
            k, _, v = line.partition(":=")
            keys[k] = v
        else:
            k, _, v = line.partition(": ")
            fields[k] = v
    sizes = [int(s) for s in fields["sizes"].split()]
    dtype = {"unsigned char": np.uint8, "uint8": np.uint8, "uchar": np.uint8,
             "unsigned short": np.uint16, "ushort": np.uint16, "uint16": np.uint16}[fields["type"]]
    if fields["encoding"] in ("gzip", "gz"):
        body = gzip.decompress(body)
    arr = np.frombuffer(body, dtype=np.dtype(dtype).newbyteorder("<"))
    check(arr.size == int(np.prod(sizes)), path + ": %d elements, sizes %s" % (arr.size, sizes))
    return fields, keys, arr.reshape(sizes[::-1])


def directions(text):
    out = []
    for tok in re.findall(r"\([^)]*\)|none", text):
        out.append(None if tok == "none" else [float(v) for v in tok.strip("()").split(",")])
    return out


def main(root):
    header = read_sweep_yaml(os.path.join(root, "sweep.yaml"))
    rows = list(csv.DictReader(open(os.path.join(root, "frames.csv"))))
    lat, ax = header["spacing"]
    X_PI = pose(header["t_mm"], quat_matrix(*header["q"]))
    image_to_probe = X_PI.copy()
    image_to_probe[:3, 0] *= lat
    image_to_probe[:3, 1] *= ax
    X_WP = [pose([float(r["px_mm"]), float(r["py_mm"]), float(r["pz_mm"])],
                 quat_matrix(float(r["qw"]), float(r["qx"]), float(r["qy"]), float(r["qz"]))) for r in rows]
    times = [float(r["time_s"]) for r in rows]
    pngs = {"bmode": [read_png(os.path.join(root, r["image"])) for r in rows],
            "labels": [read_png(os.path.join(root, r["mask"])) for r in rows]}
    n, w, h = len(rows), header["width"], header["height"]
    check(header["offset"] == 0, "the export's pose_time_offset_s is 0 (poses compared as recorded)")

    # PLUS .mha files.
    for name in ("bmode", "labels"):
        path = os.path.join(root, "plus", name + ".mha")
        fields = read_mha_header(path)
        pixels, spacing = read_mha_pixels(path)
        check(pixels.shape == (n, h, w), path + ": VTK reads %s, expected %s" % (pixels.shape, (n, h, w)))
        check(fields["NDims"] == "3" and fields["DimSize"] == "%d %d %d" % (w, h, n), path + ": DimSize " + fields["DimSize"])
        check(fields["ElementType"] == ("MET_UCHAR" if name == "bmode" else "MET_USHORT"), path + ": ElementType")
        check(fields["UltrasoundImageOrientation"] == "MF", path + ": orientation")
        check(tuple(spacing) == (1.0, 1.0, 1.0), path + ": ElementSpacing (PLUS: 1 1 1, the spacing is in ImageToProbe)")
        check(all(np.array_equal(pixels[k], pngs[name][k]) for k in range(n)), path + ": pixels equal the PNGs")
        worst = 0.0
        for k in range(n):
            f = "Seq_Frame%04d_" % k
            check(float(fields[f + "Timestamp"]) == times[k], path + ": " + f + "Timestamp")
            check(fields[f + "ImageStatus"] == "OK" and fields[f + "ProbeToReferenceTransformStatus"] == "OK", path + ": status")
            worst = max(worst, np.abs(matrix16(fields[f + "ProbeToReferenceTransform"]) - X_WP[k]).max(),
                        np.abs(matrix16(fields[f + "ImageToProbeTransform"]) - image_to_probe).max())
        check(worst < 1e-9, path + ": per-frame transforms within 1e-9 mm of frames.csv and sweep.yaml (worst %g)" % worst)
        print("ok %s: %dx%dx%d %s, ImageToProbe spacing %.7g %.7g mm, %d frames' transforms (worst %.2g mm), label values %s" % (
            path, w, h, n, fields["ElementType"], np.linalg.norm(image_to_probe[:3, 0]), np.linalg.norm(image_to_probe[:3, 1]),
            n, worst, sorted(np.unique(pixels).tolist())[:6] if name == "labels" else "-"))

    # Slicer .seq.nrrd files.
    for name, node in (("bmode", "vtkMRMLScalarVolumeNode"), ("labels", "vtkMRMLLabelMapVolumeNode")):
        path = os.path.join(root, "slicer", name + ".seq.nrrd")
        fields, keys, arr = read_nrrd(path)
        check(fields["dimension"] == "4" and fields["sizes"] == "%d %d 1 %d" % (w, h, n), path + ": sizes " + fields["sizes"])
        check(fields["kinds"].split() == ["domain", "domain", "domain", "list"], path + ": kinds")
        check(fields["space"] == "left-posterior-superior", path + ": space")
        d = directions(fields["space directions"])
        check(d[3] is None and abs(d[0][0] - lat) < 1e-12 and abs(d[1][1] - ax) < 1e-12, path + ": spacing")
        check(keys["DataNodeClassName"] == node, path + ": DataNodeClassName")
        check(keys["axis 3 index type"] == "numeric", path + ": index type")
        check([float(v) for v in keys["axis 3 index values"].split()] == times, path + ": index values are the frame times")
        check(all(np.array_equal(arr[k, 0], pngs[name][k]) for k in range(n)), path + ": pixels equal the PNGs")
        worst = 0.0
        for k in range(n):
            item = "axis 3 item %d " % k
            A = matrix16(keys[item + "ProbeToReferenceTransform"])
            B = matrix16(keys[item + "ImageToReferenceTransform"])
            worst = max(worst, np.abs(A - X_WP[k]).max(), np.abs(B - X_WP[k] @ X_PI).max())
        check(worst < 1e-9, path + ": per-item transforms within 1e-9 mm (worst %g)" % worst)
        print("ok %s: sizes %s, spacing %.7g %.7g mm, %s, %d items' transforms (worst %.2g mm), label values %s" % (
            path, fields["sizes"], d[0][0], d[1][1], keys["DataNodeClassName"], n, worst,
            sorted(np.unique(arr).tolist())[:6] if name == "labels" else "-"))

    # Markups: every truth point at its ground_truth.json position.
    truth = json.load(open(os.path.join(root, "ground_truth.json")))
    path = os.path.join(root, "slicer", "ground_truth.mrk.json")
    m = json.load(open(path))
    check("markups-schema-v1.0.3.json" in m["@schema"], path + ": @schema")
    mk = m["markups"][0]
    check(mk["type"] == "Fiducial" and mk["coordinateSystem"] == "LPS" and mk["coordinateUnits"] == "mm", path + ": type/frame/units")
    points = {p["label"]: p["position"] for p in mk["controlPoints"]}
    expected = {}
    for b in truth["bifurcations"]:
        expected[b["name"] + " carina"] = b["carina_mm"]
        expected[b["name"] + " junction"] = b["junction_mm"]
    ins = truth["insertion"]
    if ins["available"]:
        expected["insertion near (carina)"] = ins["samples"][0]["point_mm"]
        expected["insertion far (carina)"] = ins["samples"][-1]["point_mm"]
    for label, p in expected.items():
        check(label in points and np.abs(np.array(points[label]) - np.array(p)).max() < 1e-9, path + ": " + label)
    print("ok %s: %d points (%s)" % (path, len(points), ", ".join(sorted(expected))))

    # Meshes: STL in W (mm), Slicer's SPACE comment in the header.
    for f in sorted(os.listdir(os.path.join(root, "slicer"))):
        if not f.endswith(".stl"):
            continue
        p = os.path.join(root, "slicer", f)
        check(b"SPACE=LPS" in open(p, "rb").read(80), p + ": SPACE=LPS in the header")
        r = vtk.vtkSTLReader()
        r.SetFileName(p)
        r.Update()
        check(r.GetOutput().GetNumberOfCells() > 100, p + ": triangles")
        print("ok %s: %d triangles, bounds %s mm" % (p, r.GetOutput().GetNumberOfCells(),
                                                    " ".join("%.1f" % b for b in r.GetOutput().GetBounds())))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
