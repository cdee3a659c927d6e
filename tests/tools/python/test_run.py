"""bifurc.scenario, bifurc.keys, bifurc.run: the same documents and bytes as the CLI."""

import csv
import gc
import json
import os
import threading
import time
import _thread

import numpy as np
import pytest
from PIL import Image

from conftest import DEFAULT, SHORT, SHORT_SET, cli, load_json

# result.json keys that differ between two identical runs (wall-clock times; which stages came
# from a cache, e.g. the on-disk anatomy cache) or that only the command's files have (figures).
VOLATILE = ("timing_s", "timings_ms", "figures", "cached_stages")


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_run")
    cli("run", DEFAULT, *sum((["--set", s] for s in SHORT_SET), []), "--out", str(out), "--save",
        "images,masks,segmentation", "--no-figures", "--quiet", "--jobs", "2")
    return out


@pytest.fixture(scope="module")
def py_run(bifurc):
    return bifurc.run(DEFAULT, set=SHORT, jobs=2)


def stripped(doc):
    if isinstance(doc, dict):
        return {k: stripped(v) for k, v in doc.items() if k not in VOLATILE}
    if isinstance(doc, list):
        return [stripped(v) for v in doc]
    return doc


def test_result_json_equals_the_cli_after_a_json_round_trip(cli_run, py_run):
    on_disk = load_json(cli_run / "result.json")
    assert json.dumps(py_run.metrics, sort_keys=True) == json.dumps(on_disk["metrics"], sort_keys=True)
    assert json.dumps(stripped(py_run.result), sort_keys=True) == json.dumps(stripped(on_disk), sort_keys=True)
    assert set(py_run.times) == set(on_disk["timing_s"])
    assert py_run.ground_truth == load_json(cli_run / "ground_truth.json")
    # The diagnosis: the target's stage agrees with the score, one cause per false positive.
    d = py_run.diagnosis
    assert d == on_disk["diagnosis"] and d["diagnosed"]
    assert (d["target"]["stage"] == "found") == py_run.metrics["target_found"]
    assert len(d["false_positives"]) == py_run.metrics["false_positives"]


def png_stack(folder):
    names = sorted(os.listdir(folder))
    return np.stack([np.asarray(Image.open(os.path.join(folder, n))) for n in names])


def test_frames_labels_and_masks_equal_the_saved_pngs(cli_run, py_run):
    n = py_run.result["frames"]
    frames, labels, seg = py_run.frames(), py_run.labels(), py_run.segmentation()
    h, w = frames.shape[1:]
    assert frames.dtype == np.uint8 and frames.shape == (n, h, w) and (w, h) == (256, 256)
    assert labels.dtype == np.uint16 and labels.shape == (n, h, w)
    assert seg.dtype == np.uint8 and seg.shape == (n, h, w) and set(np.unique(seg)) <= {0, 255}
    assert np.array_equal(frames, png_stack(cli_run / "sweep/images"))
    assert np.array_equal(labels, png_stack(cli_run / "sweep/masks").astype(np.uint16))
    assert np.array_equal(seg, png_stack(cli_run / "sweep/segmentation"))
    # The oracle's masks are the exact vessels.
    assert np.array_equal(seg > 0, labels > 0)
    assert py_run.iou().shape == (n,) and np.all(py_run.iou() == 1.0)


def test_frame_stacks_are_read_only_views_that_keep_the_run_alive(bifurc):
    run = bifurc.run(DEFAULT, set=SHORT, jobs=2)
    frames, labels = run.frames(), run.labels()
    for a in (frames, labels):
        assert not a.flags.owndata and not a.flags.writeable and a.flags.c_contiguous
    # Two calls view the same memory: no copy was made.
    assert np.shares_memory(frames, run.frames()) and np.shares_memory(labels, run.labels())
    expected = frames.copy()
    del run
    gc.collect()
    assert np.array_equal(frames, expected)  # the view kept the result alive
    with pytest.raises(ValueError):
        frames[0, 0, 0] = 1
    # A writable copy is the caller's: np.array(view).
    mine = np.array(frames)
    mine[0, 0, 0] ^= 1
    assert mine.flags.owndata and mine[0, 0, 0] != frames[0, 0, 0]


def test_poses_are_read_only_rigid_and_equal_the_sweep_files(cli_run, py_run):
    n = py_run.result["frames"]
    X_WP, X_WI = py_run.poses_reported(), py_run.poses_true()
    for X in (X_WP, X_WI):
        assert X.dtype == np.float64 and X.shape == (n, 4, 4) and not X.flags.writeable
        assert np.allclose(X[:, 3], [0, 0, 0, 1])
        R = X[:, :3, :3]
        assert np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-9)
    # A view of the library's memory, not a copy.
    assert X_WP.base is not None
    sweep = py_run.sweep()
    assert sweep["frame"].shape == (n,) and np.all(np.diff(sweep["time_s"]) > 0)
    # The image plane is X_WP @ X_PI; for a straight sweep the reported poses are true.
    assert np.allclose(X_WP @ sweep["image_to_probe"], X_WI, atol=1e-12)
    with open(cli_run / "sweep/frames.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["frame"]) for r in rows] == list(sweep["frame"])
    assert np.allclose([float(r["time_s"]) for r in rows], sweep["time_s"], rtol=0, atol=1e-9)


def test_tracks_and_detections_are_the_csv_files(cli_run, py_run):
    tracks = py_run.tracks()
    with open(cli_run / "tracks.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(tracks["track"]) == len(rows)
    if rows:
        assert np.allclose(tracks["x_mm"], [float(r["x_mm"]) for r in rows], atol=1e-6)
    dets = py_run.frame_detections()
    with open(cli_run / "detections.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(dets["frame"]) == len(rows)


def test_scenario_from_dict_and_overrides(bifurc):
    a = bifurc.scenario(DEFAULT, set={"seed": 7, "pipeline.delta_s_px": 5})
    assert a.seed == 7 and a.to_dict()["pipeline"]["delta_s_px"] == 5
    b = bifurc.scenario({"seed": 7, "phantom": {"preset": "human", "insertion_range_mm": [20, 50]},
                         "pipeline": {"preset": "pigs", "delta_s_px": 5}})
    assert a.yaml() == b.yaml()
    c = bifurc.scenario(a, set=["seed=8"])
    assert c.seed == 8 and c.overrides == ["seed=7", "pipeline.delta_s_px=5", "seed=8"]


def test_the_resolved_yaml_loads_back(bifurc, tmp_path):
    a = bifurc.scenario(DEFAULT, set={"seed": 7, "pipeline.delta_s_px": 5})
    f = tmp_path / "resolved.yaml"
    f.write_text(a.yaml())
    assert bifurc.scenario(f).yaml() == a.yaml()


def test_keys_are_the_cli_reference(bifurc):
    keys = bifurc.keys()
    table = cli("keys").stdout.splitlines()
    cli_keys = [line.split("|")[1].strip().strip("`") for line in table[2:] if line.startswith("| `")]
    assert [k["key"] for k in keys] == cli_keys
    by = {k["key"]: k for k in keys}
    assert by["seed"]["default"] == 1 and by["seed"]["type"] == "integer"
    assert by["pipeline.erosion_rule"]["allowed"].startswith("erode")


@pytest.mark.parametrize("override", ["pipeline.nope=1", "seed=-1", "phantom.preset=martian", "scan.length_mm=abc"])
def test_bad_overrides_raise_with_the_cli_message(bifurc, tmp_path, override):
    p = cli("run", DEFAULT, "--set", override, "--out", str(tmp_path / "x"), check=False)
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        bifurc.scenario(DEFAULT, set=[override])
    assert isinstance(e.value, bifurc.InputError)
    assert p.stderr == f"bifurc: {e.value}\n"
    key = override.split("=")[0]
    assert e.value.key == key
    if "nope" in override:
        assert isinstance(e.value, bifurc.UnknownKeyError)
    else:
        assert e.value.value == override.split("=")[1]


def test_a_bad_file_raises_with_its_location(bifurc, tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("seed: 1\nphantom:\n  preset: human\n  insertion_range_mm: [50, 20]\n")
    p = cli("run", str(f), "--out", str(tmp_path / "x"), check=False)
    with pytest.raises(bifurc.InputError) as e:
        bifurc.scenario(f)
    assert p.stderr == f"bifurc: {e.value}\n"
    assert e.value.file == str(f) and e.value.line is not None


def test_keyboard_interrupt_stops_a_long_run_cleanly(bifurc):
    stages = []
    timer = threading.Timer(0.5, _thread.interrupt_main)
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # About 400 frames: many seconds when not interrupted.
        bifurc.run(DEFAULT, set={"scan.length_mm": 600}, jobs=2, progress=stages.append)
    elapsed = time.monotonic() - t0
    timer.cancel()
    assert elapsed < 4.0, f"the run went on {elapsed:.1f} s after Ctrl-C"
    assert all(s["stage"] != "frames" for s in stages)
    # The module works on after it.
    assert bifurc.run(DEFAULT, set={**SHORT, "seed": 2}, jobs=1).result["frames"] > 0


def test_a_progress_callback_that_raises_cancels_the_run(bifurc):
    def stop(event):
        raise RuntimeError("stop at " + event["stage"])
    with pytest.raises(RuntimeError, match="stop at anatomy"):
        bifurc.run(DEFAULT, set=SHORT, progress=stop)


def test_two_threads_give_the_results_of_one(bifurc, py_run):
    seeds = [1, 2]
    alone = {1: py_run}
    alone[2] = bifurc.run(DEFAULT, set={**SHORT, "seed": 2}, jobs=2)
    together = {}
    def work(seed):
        together[seed] = bifurc.run(DEFAULT, set={**SHORT, "seed": seed}, jobs=1)
    threads = [threading.Thread(target=work, args=(s,)) for s in seeds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in seeds:
        assert stripped(together[s].result) == stripped(alone[s].result)
        assert np.array_equal(together[s].frames(), alone[s].frames())
    assert not np.array_equal(together[1].frames()[:1], together[2].frames()[:1])


def test_doppler_is_none_without_it_and_equals_the_saved_tiffs_with_it(bifurc, py_run, tmp_path):
    assert py_run.doppler() is None
    sets = list(SHORT_SET) + ["scan.tilt_deg=15", "ultrasound.doppler.enabled=true"]
    cli("run", DEFAULT, *sum((["--set", s] for s in sets), []), "--out", str(tmp_path), "--save", "doppler",
        "--no-figures", "--quiet", "--jobs", "2")
    doppler = bifurc.run(DEFAULT, set=sets, jobs=2).doppler()
    names = sorted(n for n in os.listdir(tmp_path / "sweep/doppler") if n.endswith(".tiff"))
    saved = np.stack([np.asarray(Image.open(tmp_path / "sweep/doppler" / n), dtype=np.float32) for n in names])
    assert doppler.dtype == np.float32 and doppler.shape == saved.shape
    assert np.array_equal(doppler, saved, equal_nan=True)
    coloured = ~np.isnan(doppler)
    assert coloured.any() and np.all(np.abs(doppler[coloured]) < 2.0)  # m/s along the beam


# --- The needle in the images (docs/needle.md) ----------------------------------------------------

# The whole default sweep (73 frames): BIFURC finds the target and sends the needle (the short
# sweep's does not).
@pytest.fixture(scope="module")
def needle_cli(tmp_path_factory):
    out = tmp_path_factory.mktemp("needle_cli")
    cli("run", DEFAULT, "--out", str(out), "--save", "needle", "--no-figures", "--quiet", "--jobs", "2")
    return out


@pytest.fixture(scope="module")
def needle_run(bifurc):
    return bifurc.run(DEFAULT, jobs=2, needle_frames=True)


def test_the_needle_outcome_is_in_the_result_as_the_cli_writes_it(bifurc, needle_cli, needle_run, py_run):
    doc = load_json(needle_cli / "result.json")
    assert needle_run.needle is not None and needle_run.needle["sent"], "the default run sends a needle"
    assert stripped(needle_run.needle) == stripped({k: v for k, v in doc["needle"].items() if k != "frames"})
    for k in ("cannulation_success", "low_stick", "high_stick", "needle_miss"):
        assert needle_run.needle["outcome"][k] == doc["needle"]["outcome"][k]
        assert needle_run.metrics[k] == doc["metrics"][k]
    assert doc["needle"]["frames"]["tips"] == "needle/tips.csv"
    # Without needle_frames: the same outcome, no frames; the sweep's frames do not depend on it.
    plain = bifurc.run(DEFAULT, jobs=2)
    assert plain.needle_frames() is None
    assert plain.needle == needle_run.needle
    assert np.array_equal(plain.frames(), needle_run.frames())
    # A run that sends no needle says why (the short sweep misses the target).
    assert py_run.needle_frames() is None
    assert py_run.needle["sent"] is False and py_run.needle["plan"]["not_sent"]


def test_the_needle_frames_are_the_saved_files(needle_cli, needle_run):
    f = needle_run.needle_frames()
    n = f["bmode"].shape[0]
    assert n == load_json(needle_cli / "result.json")["needle"]["frames"]["count"] == 12
    assert f["bmode"].dtype == np.uint8 and f["labels"].dtype == np.uint16 and f["bmode"].shape == f["labels"].shape
    images = np.stack([np.asarray(Image.open(needle_cli / "needle/images" / f"{k:05d}.png")) for k in range(n)])
    labels = np.stack([np.asarray(Image.open(needle_cli / "needle/labels" / f"{k:05d}.png")).astype(np.uint16)
                       for k in range(n)])
    assert np.array_equal(images, f["bmode"])
    assert np.array_equal(labels, f["labels"])
    with open(needle_cli / "needle/tips.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == n
    for k, row in enumerate(rows):
        assert float(row["advance_mm"]) == pytest.approx(f["advance_mm"][k], abs=1e-3)
        assert [float(row[c]) for c in ("tip_x_mm", "tip_y_mm", "tip_z_mm")] == pytest.approx(f["tip_W_mm"][k], abs=1e-3)
        assert [float(row["u_px"]), float(row["v_px"])] == pytest.approx(f["tip_px"][k], abs=1e-3)
        assert bool(int(row["in_plane"])) == f["in_plane"][k]
        assert int(row["needle_px"]) == int(np.count_nonzero(f["labels"][k] == f["needle_label"]))


def test_the_tip_advances_on_the_executed_line_and_is_where_the_labels_put_the_needle(needle_run):
    f = needle_run.needle_frames()
    ex = needle_run.needle["executed"]
    entry, direction = np.array(ex["entry_mm"]), np.array(ex["direction"])
    n = len(f["advance_mm"])
    # From the skin to the executed advance in equal steps; the tip on entry + advance * direction.
    assert f["advance_mm"] == pytest.approx(np.linspace(0, ex["advance_mm"], n), abs=1e-9)
    assert f["tip_W_mm"] == pytest.approx(entry + f["advance_mm"][:, None] * direction, abs=1e-6)
    # The tip in the image, from the image pose and the pixel spacing (mm) of the sweep.
    X = f["image_pose_W"]
    p_I = (np.linalg.inv(X) @ np.c_[f["tip_W_mm"] * 1e-3, np.ones(n)].T).T[:, :3]
    sx, sy = needle_run.sweep()["pixel_spacing_mm"]
    assert f["tip_px"] == pytest.approx(np.c_[p_I[:, 0] * 1e3 / sx, p_I[:, 1] * 1e3 / sy], abs=1e-6)
    assert f["elevation_mm"] == pytest.approx(p_I[:, 2] * 1e3, abs=1e-6)
    # The needle is labelled only once the shaft reaches the plane: none while the tip is more than
    # the shaft's radius short of it (on the entry's side), some once it is that far beyond.
    radius = 0.5 * 1.27
    entry_side = np.sign(((np.linalg.inv(X) @ np.r_[entry * 1e-3, 1])[2]))
    count = [int(np.count_nonzero(lab == f["needle_label"])) for lab in f["labels"]]
    for k in range(n):
        z = f["elevation_mm"][k] * entry_side
        if z > radius:
            assert count[k] == 0, f"frame {k}: tip {z:.2f} mm short of the plane, {count[k]} needle pixels"
        elif z < -radius:
            assert count[k] > 0, f"frame {k}: tip {-z:.2f} mm past the plane, no needle pixels"
    assert count[0] == 0  # at the skin
    # The needle's echo (its near wall, at the labelled region's upper edge): in the last frame the
    # shaft lies in the CFA's lumen (the outcome says the tip is in it), and within 2 pixels of
    # the labelled pixels the image is far brighter than anywhere else in that lumen.
    k = n - 1
    assert needle_run.needle["tip_in_lumen"] and count[k] > 0
    def grown(mask, px):
        out = mask.copy()
        for dy in range(-px, px + 1):
            for dx in range(-px, px + 1):
                out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
        return out

    near = grown(f["labels"][k] == f["needle_label"], 2)
    # The CFA's lumen (docs/phantoms.md, "Ids") 4 pixels inside its wall (whose echo the PSF
    # spreads), away from the needle and from the columns of its tail and shadow.
    cfa = f["labels"][k] == 1
    inner = ~grown(~cfa, 4)
    columns = np.zeros_like(cfa)
    columns[:, np.nonzero(near.any(axis=0))[0]] = True
    lumen = inner & ~grown(columns, 2)
    assert lumen.sum() > 30
    assert int(f["bmode"][k][near].max()) >= 250 > np.percentile(f["bmode"][k][lumen], 99)
