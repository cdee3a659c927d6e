"""bifurc.phantom: the meshes and ground truth `bifurc phantom` writes."""

import _thread
import struct
import threading
import time

import numpy as np
import pytest

from conftest import DEFAULT, SHORT, SHORT_SET, cli, load_json


def read_binary_stl(path):
    data = open(path, "rb").read()
    n = struct.unpack_from("<I", data, 80)[0]
    tri = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                        count=n, offset=84)
    return tri["v"]


def test_meshes_and_truth_equal_the_command_files(bifurc, tmp_path):
    cli("phantom", DEFAULT, *sum((["--set", s] for s in SHORT_SET), []), "--out", str(tmp_path))
    p = bifurc.phantom(DEFAULT, set=SHORT)
    truth = load_json(tmp_path / "ground_truth.json")
    # The document without the file names of the meshes.
    for m in truth["meshes"]:
        del m["stl"], m["ply"]
    assert p["ground_truth"] == truth
    assert p["parameters_yaml"] == (tmp_path / "phantom_parameters.yaml").read_text()
    assert [m["tree"] for m in p["meshes"]] == [m["tree"] for m in truth["meshes"]]
    for m in p["meshes"]:
        v, f = m["vertices_mm"], m["faces"]
        assert v.dtype == np.float64 and v.ndim == 2 and v.shape[1] == 3
        assert f.dtype == np.int32 and f.shape[1] == 3 and f.min() >= 0 and f.max() < len(v)
        assert m["face_vessel_ids"].shape == (len(f),)
        assert m["closed"] and m["volume_mm3"] > 0
        # The STL's triangles (float32 mm) are these faces' vertices.
        stl = read_binary_stl(tmp_path / f"{m['tree']}.stl")
        assert stl.shape == (len(f), 3, 3)
        assert np.allclose(stl, v[f].astype(np.float32), atol=1e-3)


def test_a_keyboard_interrupt_stops_the_meshing(bifurc, monkeypatch):
    # Meshed here (not read from the anatomy cache), finely: about 3 s when not interrupted.
    monkeypatch.setenv("BIFURC_CACHE", "off")
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        bifurc.phantom(DEFAULT, set={"phantom.mesh.facet_distance_mm": 0.01})
    elapsed = time.monotonic() - t0
    timer.cancel()
    assert elapsed < 1.5, f"the meshing went on {elapsed:.1f} s after Ctrl-C"
    assert bifurc.phantom(DEFAULT, set=SHORT)["meshes"]
