"""Methods and segmentations from outside (docs/your-method.md): Python functions and commands
through the harness, scored as BIFURC is, against answers computed here independently; the two
example methods of tools/examples/ through both paths and through bifurc.score directly."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import DEFAULT, SOURCE, cli, load_json

sys.path.insert(0, os.path.join(SOURCE, "tools/examples"))
import segment_threshold  # noqa: E402
import split_baseline  # noqa: E402

# A sweep over the bifurcation (the default scenario's target lies about 30 mm along it).
SWEEP = {"scan.length_mm": 60}
SEGMENT_CMD = ["tools/examples/segment_threshold.py", "$IN", "$OUT", "--spacing-mm", "$SPACING_X_MM", "$SPACING_Y_MM"]
METHOD_CMD = ["tools/examples/split_baseline.py", "$IN", "$OUT"]


@pytest.fixture(scope="module")
def base(bifurc):
    """The default scenario with the oracle segmentation and BIFURC: frames, labels, truth."""
    return bifurc.run(DEFAULT, set=SWEEP, jobs=2)


def target_of(result):
    truth = result["ground_truth"]
    return next(b for b in truth["bifurcations"] if b["name"] == truth["target"])


def shifted(mask, k):
    """mask moved k pixels to the right (columns), zeros coming in."""
    out = np.zeros_like(mask)
    out[:, k:] = mask[:, : mask.shape[1] - k]
    return out


def assert_same_json(a, b, tol, path="predictions"):
    """a == b, numbers within tol (absolute), everything else exactly."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), path
        for k in a:
            assert_same_json(a[k], b[k], tol, f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_json(x, y, tol, f"{path}[{i}]")
    elif isinstance(a, float) and not isinstance(a, bool):
        assert isinstance(b, (int, float)) and abs(a - b) <= tol, f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def assert_same_metrics(a, b, tol):
    assert_same_json(a, b, tol, "metrics")


def test_a_segmenter_of_shifted_labels_gives_the_iou_computed_here(bifurc, base):
    exact = base.labels() > 0  # segmentation.classes: vessels
    k = 3
    calls = []

    def segmenter(frames, info):
        calls.append((frames.shape, frames.dtype, info["pixel_spacing_mm"]))
        return np.stack([shifted(m, k) for m in exact]).astype(np.uint8) * 255

    # This segmenter answers with the sweep's own labels whatever it is given, so the needle (which
    # segments its two site images with the same function) is left out here.
    no_needle = {**SWEEP, "needle.enabled": False}
    r = bifurc.run(DEFAULT, set=no_needle, jobs=2, segmenter=segmenter)
    assert len(calls) == 1 and calls[0][0] == base.frames().shape and calls[0][1] == np.uint8
    assert calls[0][2] == pytest.approx(tuple(base.sweep()["pixel_spacing_mm"]))
    expected = []
    for m in exact:
        p = shifted(m, k)
        union = np.count_nonzero(p | m)
        expected.append(1.0 if union == 0 else np.count_nonzero(p & m) / union)
    assert np.allclose(r.iou(), expected, rtol=0, atol=1e-12)
    assert r.metrics["mean_iou"] == pytest.approx(np.mean(expected), abs=1e-12)
    assert r.result["segmentation"]["backend"] == "python"
    assert r.result["segmentation"]["function"].endswith("segmenter")
    # The same masks as bool, as uint16 labels and as a list give the same run.
    for convert in (lambda m: m, lambda m: m.astype(np.uint16) * 7, list):
        r2 = bifurc.run(DEFAULT, set=no_needle, jobs=2,
                        segmenter=lambda f, i: convert(np.stack([shifted(m, k) for m in exact])))
        assert np.array_equal(r2.iou(), r.iou())


def test_the_needle_segments_its_site_images_with_the_same_function(bifurc, base):
    shapes = []

    def segmenter(frames, info):  # the exact vessel mask of each frame it is given, found by its bytes
        shapes.append(frames.shape)
        by_bytes = {f.tobytes(): m for f, m in zip(base.frames(), base.labels() > 0)}
        return np.stack([by_bytes.get(f.tobytes(), np.zeros(f.shape, bool)) for f in frames]).astype(np.uint8)

    r = bifurc.run(DEFAULT, set=SWEEP, jobs=2, segmenter=segmenter)
    h, w = base.frames().shape[1:]
    assert shapes[0] == base.frames().shape and shapes[1:] == [(1, h, w)]  # site image 1 only: no artery there
    # Site images are new images (no sweep frame has their bytes): all-background masks, so the
    # robot finds no artery there and sends no needle, and says so.
    assert r.metrics["needle_sent"] is False
    assert "no vessel" in r.result["needle"]["plan"]["not_sent"]


def test_a_method_returning_the_carina_moved_by_an_offset_scores_that_offset(bifurc, base):
    carina = np.array(target_of(base.result)["carina_mm"])
    offset = np.array([3.0, 0.0, 4.0])  # 5 mm
    seen = {}

    def method(sweep):
        seen.update({k: np.asarray(v).shape for k, v in sweep.items() if k in ("masks", "images", "poses")})
        return {"bifurcations": [{"position_mm": (carina + offset).tolist(), "confidence": 0.5}],
                "insertion_point_mm": None}

    r = bifurc.run(DEFAULT, set=SWEEP, jobs=2, method=method)
    n = base.frames().shape[0]
    assert seen["masks"][0] == n and seen["images"][0] == n and seen["poses"] == (n, 4, 4)
    assert r.metrics["target_found"] and r.metrics["false_positives"] == 0 and r.metrics["success"]
    assert r.metrics["target_bifurcation_error_mm"] == pytest.approx(5.0, abs=1e-9)
    assert r.detections[0]["confidence"] == 0.5
    assert r.result["method"]["backend"] == "python"
    assert "detection" not in r.result["stage_keys"] and "method" in r.result["stage_keys"]
    # Moved beyond the match tolerance (20 mm), the same point is a false positive.
    far = bifurc.run(DEFAULT, set=SWEEP, jobs=2,
                     method=lambda s: {"bifurcations": [{"position_mm": (carina + [0, 0, 25.0]).tolist()}]})
    assert not far.metrics["target_found"] and far.metrics["false_positives"] == 1


def test_a_method_given_the_true_insertion_range_hits_it(bifurc, base):
    """The insertion point in the middle of the true range (its centreline sample) is a hit; 5 mm
    beyond its far end is a miss 5 mm from the range."""
    truth = base.result["ground_truth"]
    carina = target_of(base.result)["carina_mm"]
    samples = truth["insertion"]["samples"]
    middle = samples[len(samples) // 2]["point_mm"]
    hit = bifurc.run(DEFAULT, set=SWEEP, jobs=2,
                     method=lambda s: {"bifurcations": [{"position_mm": carina}], "insertion_point_mm": middle})
    assert hit.metrics["insertion_hit"] and hit.metrics["insertion_distance_to_range_mm"] == 0
    assert hit.result["detections"][0]["insertion_point_mm"] == pytest.approx(middle)


def test_detect_segments_a_recorded_sweep_with_the_function(bifurc, tmp_path):
    """bifurc.detect and detect_arrays with segmenter=fn: the function gets the B-mode images and
    BIFURC runs on its masks, as on the same masks given directly."""
    out = tmp_path / "run"
    cli("run", DEFAULT, "--set", "scan.length_mm=60", "--out", str(out), "--save", "images,segmentation",
        "--no-figures", "--quiet")
    s = bifurc.read_sweep(str(out / "sweep"))
    masks = np.stack([segment_threshold.segment_frame(f, s["pixel_spacing_mm"]) for f in s["images"]])
    seen = []

    def segmenter(frames, info):
        seen.append(frames.shape)
        assert np.array_equal(frames, s["images"])
        return segment_threshold.segment(frames, info)

    args = dict(image_to_probe=s["image_to_probe"], pose_time_offset_s=s["pose_time_offset_s"], frame_numbers=s["frame"])
    direct = bifurc.detect_arrays(masks, s["poses"], s["time_s"], s["pixel_spacing_mm"], **args)
    arrays = bifurc.detect_arrays(s["images"], s["poses"], s["time_s"], s["pixel_spacing_mm"], segmenter=segmenter,
                                  **args)
    folder = bifurc.detect(str(out / "sweep"), segmenter=segmenter)
    assert len(seen) == 2 and seen[0] == s["images"].shape
    assert arrays.bifurcations == direct.bifurcations == folder.bifurcations


def test_exceptions_of_the_functions_propagate_and_bad_answers_are_refused(bifurc):
    class Boom(RuntimeError):
        pass

    def segmenter(frames, info):
        raise Boom("no GPU")

    with pytest.raises(Boom, match="no GPU"):
        bifurc.run(DEFAULT, set=SWEEP, segmenter=segmenter)
    with pytest.raises(Boom):
        bifurc.run(DEFAULT, set=SWEEP, method=lambda s: (_ for _ in ()).throw(Boom("method")))
    with pytest.raises(bifurc.InputError, match=r"returned 1 mask for \d+ frames"):
        bifurc.run(DEFAULT, set=SWEEP, segmenter=lambda f, i: f[:1])
    with pytest.raises(bifurc.InputError, match=r"mask 0: must be a single-channel 8- or 16-bit image.*32-bit float"):
        bifurc.run(DEFAULT, set=SWEEP, segmenter=lambda f, i: f.astype(np.float32))
    with pytest.raises(bifurc.InputError, match=r"mask 0: must be \d+x\d+ like its frame \(got 10x10\)"):
        bifurc.run(DEFAULT, set=SWEEP, segmenter=lambda f, i: [np.zeros((10, 10), np.uint8)] * len(f))
    with pytest.raises(bifurc.InputError, match=r"bifurcations\[0\]\.position_mm\[1\]: must be a finite number \(got NaN\)"):
        bifurc.run(DEFAULT, set=SWEEP, method=lambda s: {"bifurcations": [{"position_mm": [0, float("nan"), 0]}]})
    with pytest.raises(bifurc.InputError, match=r"bifurcations\[0\]\.place: unknown field"):
        bifurc.run(DEFAULT, set=SWEEP, method=lambda s: {"bifurcations": [{"position_mm": [0, 0, 0], "place": 1}]})
    with pytest.raises(bifurc.InputError, match=r"lies outside the scene"):
        bifurc.run(DEFAULT, set=SWEEP, method=lambda s: {"bifurcations": [{"position_mm": [0, 9000, 0]}]})
    with pytest.raises(bifurc.InputError, match=r"segmentation.backend: python segments with a Python function"):
        bifurc.run(DEFAULT, set={**SWEEP, "segmentation.backend": "python"})


def test_the_gil_is_free_while_the_harness_works(bifurc):
    """Another Python thread runs while a run simulates and segments: only the function holds the GIL."""
    import threading
    import time
    ticks, done = [], threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    try:
        bifurc.run(DEFAULT, set={**SWEEP, "seed": 5}, jobs=1, segmenter=lambda f, i: (f < 40).astype(np.uint8))
    finally:
        done.set()
        t.join()
    # The counting thread went on through the run: no gap of a second (the run takes several).
    assert len(ticks) > 100 and max(np.diff(ticks)) < 1.0


def test_the_example_segmentation_gives_the_same_masks_as_a_command_in_both_layouts_and_in_python(bifurc):
    py = bifurc.run(DEFAULT, set=SWEEP, jobs=2, segmenter=segment_threshold.segment)
    png = bifurc.run(DEFAULT, set={**SWEEP, "segmentation.backend": "command", "segmentation.command": SEGMENT_CMD},
                     jobs=2)
    nnunet = bifurc.run(DEFAULT, set={**SWEEP, "segmentation.backend": "command", "segmentation.command": SEGMENT_CMD,
                                      "segmentation.command_layout": "nnunet"}, jobs=2)
    assert np.array_equal(py.segmentation(), png.segmentation())
    assert np.array_equal(py.segmentation(), nnunet.segmentation())
    assert py.metrics == png.metrics == nnunet.metrics
    # A real segmentation, not an empty one: the default scenario's vessels are found.
    assert py.metrics["mean_iou"] > 0.7
    assert png.result["segmentation"]["command"] == SEGMENT_CMD


def test_the_example_method_scores_the_same_through_the_command_python_and_bifurc_score(bifurc, tmp_path):
    cmd = bifurc.run(DEFAULT, set={**SWEEP, "method.backend": "command", "method.command": METHOD_CMD}, jobs=2)
    py = bifurc.run(DEFAULT, set=SWEEP, jobs=2, method=split_baseline.method)
    # The command reads the poses from frames.csv's millimetre text, the function gets the doubles:
    # the same up to the rounding of that text (1e-12 mm here, far below anything scored).
    assert_same_metrics(cmd.metrics, py.metrics, tol=1e-9)
    assert_same_json(cmd.predictions(), py.predictions(), tol=1e-9)
    assert py.predictions()["bifurcations"], "the baseline finds a split on the default scenario"
    # The same code on the recorded sweep `bifurc run --save` writes, scored by bifurc score.
    out = tmp_path / "run"
    cli("run", DEFAULT, "--set", "scan.length_mm=60", "--out", str(out), "--save", "images,segmentation", "--no-figures",
        "--quiet")
    predictions = split_baseline.method(split_baseline.read_sweep(str(out / "sweep")))
    direct = bifurc.score(predictions, str(out / "ground_truth.json"), sweep=str(out / "sweep"))
    # bifurc score has predictions only: no masks, no anatomy for the needle, no stages to diagnose.
    needle = {"needle_sent", "cannulation_success", "low_stick", "high_stick", "vein_crossed", "back_wall_crossed",
              "needle_miss", "puncture_to_carina_mm", "puncture_over_femoral_head"}

    def scored(metrics):
        return {k: v for k, v in metrics.items() if k not in ("mean_iou", "mean_dice") and k not in needle
                and not k.startswith(("fp_", "error_")) and k not in ("failure_cause", "target_lost_at")}
    harness = scored(py.metrics)
    assert_same_metrics(scored(direct["metrics"]), harness, tol=1e-9)
    # And the run's own predictions.json (BIFURC's) through bifurc score equal the run's metrics.
    run_metrics = load_json(out / "result.json")["metrics"]
    again = bifurc.score(str(out / "predictions.json"), str(out / "ground_truth.json"), sweep=str(out / "sweep"))
    assert_same_metrics(scored(again["metrics"]), scored(run_metrics), tol=1e-9)


def test_a_suite_of_two_methods_compares_them_on_the_same_anatomies(bifurc, tmp_path):
    suite = tmp_path / "compare.yaml"
    scenario = os.path.relpath(DEFAULT, tmp_path)
    suite.write_text(json.dumps({
        "name": "compare", "runs": [
            {"scenario": scenario, "seeds": "1..3", "label": "bifurc", "set": SWEEP},
            {"scenario": scenario, "seeds": "1..3", "label": "baseline",
             "set": {**SWEEP, "method.backend": "python"}}]}))
    s = bifurc.suite(str(suite), jobs=2, method=split_baseline.method)
    c = s["comparison"]
    assert c is not None and len(c["arms"]) == 2 and c["anatomies"] == 3
    assert c["arms"][1]["name"] == "method.backend=python"
    success = next(m for m in c["metrics"] if m["name"] == "success")
    assert success["paired"][0] is None and success["paired"][1]["n"] == 3
    assert success["paired"][1]["test"] == "mcnemar_exact"
    ref = [r["metrics"]["success"] for r in s["runs"] if r["label"] == "bifurc"]
    arm = [r["metrics"]["success"] for r in s["runs"] if r["label"] == "baseline"]
    assert success["arms"][0]["mean"] == pytest.approx(np.mean(ref))
    assert success["paired"][1]["mean_difference"] == pytest.approx(np.mean(arm) - np.mean(ref))
    with pytest.raises(bifurc.InputError, match="no run of suite compare has segmentation.backend: python"):
        bifurc.suite(str(suite), segmenter=segment_threshold.segment, method=split_baseline.method)
