"""bifurc.detect and bifurc.detect_arrays: the same result as `bifurc detect` on the folder."""

import json

import numpy as np
import pytest

from conftest import DEFAULT, SHORT_SET, cli, load_json

# The field of detect's result.json that times the call (wall-clock).
VOLATILE = ("timings_ms",)


def clean(doc, drop=()):
    if isinstance(doc, dict):
        return {k: clean(v) for k, v in doc.items() if k not in VOLATILE and k not in drop}
    if isinstance(doc, list):
        return [clean(v) for v in doc]
    return doc


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    # The long default sweep, so that there is a bifurcation to detect.
    cli("run", DEFAULT, "--out", str(out), "--save", "images,masks", "--no-figures", "--quiet", "--jobs", "2")
    return out / "sweep"


@pytest.fixture(scope="module")
def cli_detect(sweep_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("detect")
    cli("detect", str(sweep_dir), "--truth", str(sweep_dir / "ground_truth.json"), "--out", str(out), "--quiet")
    return load_json(out / "result.json")


def test_detect_on_the_folder_equals_the_cli(bifurc, sweep_dir, cli_detect):
    d = bifurc.detect(sweep_dir, truth=sweep_dir / "ground_truth.json")
    assert json.dumps(clean(d.result), sort_keys=True) == json.dumps(clean(cli_detect), sort_keys=True)
    assert d.score is not None and len(d.bifurcations) >= 1


def test_detect_on_arrays_equals_detect_on_the_folder(bifurc, sweep_dir, cli_detect):
    s = bifurc.read_sweep(sweep_dir)
    n = len(s["frame"])
    assert s["masks"].dtype == np.uint16 and s["masks"].shape[0] == n
    assert s["images"].dtype == np.uint8 and s["images"].shape == s["masks"].shape
    assert s["poses"].shape == (n, 4, 4)
    truth = load_json(sweep_dir / "ground_truth.json")
    d = bifurc.detect_arrays(s["masks"], s["poses"], s["time_s"], s["pixel_spacing_mm"],
                             image_to_probe=s["image_to_probe"], pose_time_offset_s=s["pose_time_offset_s"],
                             frame_numbers=s["frame"], truth=truth)
    # The same document but the input's name ("sweep": the folder, or "(arrays)").
    assert d.result["sweep"] == "(arrays)"
    assert json.dumps(clean(d.result, ["sweep"]), sort_keys=True) == json.dumps(clean(cli_detect, ["sweep"]), sort_keys=True)
    # Column tables agree with the folder's detection too.
    f = bifurc.detect(sweep_dir)
    for k, v in f.tracks().items():
        assert np.array_equal(v, d.tracks()[k]), k
    assert d.poses().shape == (n, 4, 4) and not d.poses().flags.writeable


def test_bad_arrays_raise_input_errors(bifurc):
    masks = np.zeros((3, 8, 8), np.uint16)
    poses = np.tile(np.eye(4), (3, 1, 1))
    with pytest.raises(bifurc.InputError, match="poses: must hold one pose per frame"):
        bifurc.detect_arrays(masks, poses[:2], [0, 1, 2], (0.1, 0.1))
    with pytest.raises(bifurc.InputError, match=r"times_s\[2\]: must increase"):
        bifurc.detect_arrays(masks, poses, [0, 1, 1], (0.1, 0.1))
    with pytest.raises(bifurc.InputError, match="must be uint8 or uint16"):
        bifurc.detect_arrays(masks.astype(np.float32), poses, [0, 1, 2], (0.1, 0.1))
    bad = poses.copy()
    bad[1, 0, 0] = 2
    with pytest.raises(bifurc.InputError, match=r"poses\[1\]: the rotation is not orthonormal"):
        bifurc.detect_arrays(masks, bad, [0, 1, 2], (0.1, 0.1))
    with pytest.raises(bifurc.InputError) as e:
        bifurc.detect_arrays(masks, poses, [0, 1, 2], (0.1, 0.1), set={"pipeline.nope": 1})
    assert isinstance(e.value, bifurc.UnknownKeyError)


def test_bad_detect_keys_raise_the_cli_message(bifurc, sweep_dir, tmp_path):
    p = cli("detect", str(sweep_dir), "--set", "pipeline.delta_s_px=-1", "--out", str(tmp_path / "x"), check=False)
    assert p.returncode == 2
    with pytest.raises(bifurc.InputError) as e:
        bifurc.detect(sweep_dir, set={"pipeline.delta_s_px": -1})
    assert p.stderr == f"bifurc: {e.value}\n"
    assert e.value.key == "pipeline.delta_s_px" and e.value.value == "-1"


def _plus_header_transforms(path, name):
    """A PLUS file's per-frame NAMETransform matrices (4x4, mm), read from its text header."""
    header = open(path, "rb").read().split(b"ElementDataFile", 1)[0].decode()
    out = {}
    for line in header.splitlines():
        key, _, value = line.partition(" = ")
        if key.startswith("Seq_Frame") and key.endswith("_" + name + "Transform"):
            out[int(key[9:13])] = np.array([float(x) for x in value.split()]).reshape(4, 4)
    return [out[k] for k in sorted(out)]


def test_read_sweep_of_a_plus_recording_composes_probe_to_reference(bifurc):
    # PLUS's own fCal recording: ProbeToTracker and ReferenceToTracker, MFA, no calibration; with
    # PLUS's calibration result as --calibration, ProbeToReference = inv(ReferenceToTracker) *
    # ProbeToTracker, as PLUS's transform repository computes it.
    import os
    from conftest import SOURCE
    data = os.path.join(SOURCE, "tests/data/plus")
    path = os.path.join(data, "fCal_Test_Validation_3NWires.igs.mha")
    s = bifurc.read_sweep(path, calibration=os.path.join(data, "FreehandCalibration3NWires.results.xml"))
    probe = _plus_header_transforms(path, "ProbeToTracker")
    reference = _plus_header_transforms(path, "ReferenceToTracker")
    assert s["poses"].shape == (len(probe), 4, 4) and s["images"].shape == (len(probe), 616, 820)
    for k in (0, 40, len(probe) - 1):
        expected = np.linalg.inv(reference[k]) @ probe[k]
        assert np.allclose(s["poses"][k][:3, 3] * 1e3, expected[:3, 3], atol=1e-9)
        assert np.allclose(s["poses"][k][:3, :3], expected[:3, :3], atol=1e-5)
    assert np.allclose(s["pixel_spacing_mm"], (0.078236, 0.073602), atol=1e-6)
