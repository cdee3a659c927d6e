"""bifurc: the BIFURC simulation and test harness from Python (docs/python.md).

The same C++ library as the `bifurc` command (tools/runner/runner.h), over values:

    import bifurc
    s = bifurc.scenario("scenarios/default.yaml", set={"seed": 3})
    r = bifurc.run(s)
    r.metrics                       # result.json's "metrics"
    r.frames()                      # uint8 N x H x W B-mode frames
    d = bifurc.detect_arrays(masks, poses, times_s, pixel_spacing_mm=(0.15, 0.2))
    for frame in bifurc.stream("scenarios/default.yaml", params={"phantom.seed": ...}): ...

Units and frames: SI inside, millimetres where a name says `_mm`; poses are 4 x 4 rigid
transforms in metres (X_WP: probe P in world W; docs/frames.md). Bad input raises
bifurc.InputError (a ValueError) with the CLI's one-line message.
"""

import os as _os

from . import _bifurc
from ._errors import InputError, UnknownKeyError, _make as _make_error

_bifurc._set_error_factory(_make_error)

__version__ = _bifurc.__version__
StageCache = _bifurc.StageCache
Scenario = _bifurc.Scenario

__all__ = [
    "InputError", "UnknownKeyError", "Scenario", "StageCache", "RunResult", "DetectResult", "Stream",
    "scenario", "keys", "run", "detect", "detect_arrays", "read_sweep", "phantom", "suite", "sweep",
    "score", "stream", "__version__",
]


# --- scenarios -----------------------------------------------------------------------------

def _override_text(value, inside=False):
    """A Python value as the VALUE of a KEY=VALUE override (YAML flow text); strings inside a list
    are quoted (a command's arguments may hold spaces, commas or brackets)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_override_text(v, True) for v in value) + "]"
    if hasattr(value, "item") and not isinstance(value, str):  # numpy scalars
        return _override_text(value.item(), inside)
    if inside and isinstance(value, str):
        import json
        return json.dumps(value)  # a JSON string is a YAML flow scalar
    return str(value)


def _overrides(set):
    """`set` (a dict KEY -> value, a list of "KEY=VALUE", or None) as override strings."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_override_text(v)}" for k, v in set.items()]
    if isinstance(set, str):
        return [set]
    return [str(s) for s in set]


def scenario(source, set=None, *, name="<dict>"):
    """A resolved, validated scenario.

    source: a scenario YAML file (str or path-like), a dict with the file's structure, or a
    Scenario (more overrides are applied after its own). set: overrides after the file, as a
    dict {"seed": 3, "pipeline.delta_s_px": 5} or a list ["seed=3", ...] (the CLI's --set).
    name: how a dict is named in messages and result.json.
    Raises InputError (UnknownKeyError for an unknown key) with the CLI's message.
    """
    overrides = _overrides(set)
    if isinstance(source, Scenario):
        return _bifurc.with_overrides(source, overrides)
    if isinstance(source, dict):
        return _bifurc.scenario_from_dict(source, name, overrides)
    return _bifurc.load_scenario(_os.fspath(source), overrides)


def keys():
    """Every scenario key as data: a list of dicts {key, type, default, default_text, allowed,
    doc} in `bifurc keys` order (docs/scenario-keys.md)."""
    return _bifurc.keys()


# --- runs ----------------------------------------------------------------------------------

class RunResult:
    """A finished run (bifurc.run). The documents are those `bifurc run` writes into result.json
    (docs/outputs.md); the arrays are made when asked for.

    Attributes (dicts and lists, as json.load gives them):
      result        the whole result.json document (timing_s holds this run's times)
      metrics       result["metrics"]; score: result["score"]; detections: result["detections"]
      diagnosis     result["diagnosis"]: why the run failed (docs/diagnosis.md); None when not diagnosed
      needle        result["needle"]: the needle's plan, execution and outcome (docs/needle.md;
                    needle["outcome"]["cannulation_success"], ...); None when needle.enabled is false
      ground_truth  ground_truth.json of the run (frame W, millimetres)
      times         per-stage wall-clock seconds {"anatomy": ..., "total": ...}
      stage_keys    the stage keys (hex)
    """

    def __init__(self, native):
        self._r = native
        self.result = native.result_json()
        self.metrics = self.result["metrics"]
        self.score = self.result["score"]
        self.detections = self.result["detections"]
        self.diagnosis = self.result.get("diagnosis")
        self.needle = self.result.get("needle")
        self.times = self.result["timing_s"]
        self.stage_keys = self.result["stage_keys"]
        self._truth = None

    @property
    def ground_truth(self):
        if self._truth is None:
            self._truth = self._r.ground_truth()
        return self._truth

    def summary(self):
        """summary.txt's text."""
        return self._r.summary()

    def scenario_yaml(self):
        """The resolved scenario (scenario.resolved.yaml): loadable with bifurc.scenario."""
        return self._r.scenario_yaml()

    # Arrays: frames stacked into one new array each (the library keeps one buffer per frame);
    # poses are read-only views of the library's memory (no copy).
    def frames(self):
        """B-mode frames, uint8 N x H x W, index [k, v, u] (rows v down from the probe, columns
        u lateral; docs/frames.md, frame I), on the segmentation grid: the bytes of `bifurc run
        --save images` (sweep/images/*.png)."""
        return self._r.frames()

    def labels(self):
        """Exact labels, uint16 N x H x W: 0 background, else a vessel id (labels_info() names
        them): the bytes of `--save masks` (sweep/masks/*.png)."""
        return self._r.labels()

    def segmentation(self):
        """The backend's vessel masks, uint8 N x H x W, 0 or 255 (`--save segmentation`)."""
        return self._r.segmentation()

    def envelope(self):
        """Native-grid envelopes, float32 N x samples x scanlines (run(..., envelope=True))."""
        return self._r.envelope()

    def native(self):
        """Native-grid B-mode, uint8 N x samples x scanlines (run(..., native=True))."""
        return self._r.native()

    def doppler(self):
        """Colour Doppler velocity along the beam, float32 N x H x W (m/s, + toward the probe,
        NaN where no colour), or None unless ultrasound.doppler.enabled."""
        return self._r.doppler()

    def needle_frames(self):
        """The needle advancing at the insertion pose (run(..., needle_frames=True); docs/needle.md),
        or None (not kept, or no needle sent): a dict of bmode (uint8 N x H x W), labels (uint16
        N x H x W, the needle's pixels needle_label = 401), advance_mm (N), tip_W_mm (N x 3, the
        true tip in W), tip_px (N x 2, its pixel u, v in the image), elevation_mm (N, its distance
        from the image plane), in_plane (N bool: in the image and within half the slice
        thickness), image_pose_W (X_WI of the insertion image, 4 x 4, metres): the bytes of
        `bifurc run --save needle` (needle/)."""
        return self._r.needle_frames()

    def iou(self):
        """Per-frame IoU of the segmentation against the exact mask (float64 N)."""
        return self._r.iou()

    def dice(self):
        """Per-frame Dice (float64 N)."""
        return self._r.dice()

    def poses_reported(self):
        """Probe poses X_WP as the tracker reported them, float64 N x 4 x 4, metres (read-only
        view): frames.csv's pose columns. The image plane is X_WP @ image_to_probe."""
        return self._r.poses_reported()

    def poses_true(self):
        """True image-plane poses X_WI (image I: x_I along the columns, y_I down the rows,
        origin at the centre of the top-left pixel), float64 N x 4 x 4, metres: true_poses.csv."""
        return self._r.poses_true()

    def poses_true_L(self):
        """True image-plane poses in the leg frame L, X_LI (N x 4 x 4, metres)."""
        return self._r.poses_true_L()

    def sweep(self):
        """The recorded sweep's frame numbers, times (s), pixel spacing (mm, lateral then
        axial), image size (px, width then height), image_to_probe X_PI (4 x 4, metres) and
        pose time offset (s)."""
        return self._r.sweep()

    def tracks(self):
        """tracks.csv as columns (numpy arrays): track, source_track, frame, time_s, x_mm,
        y_mm, z_mm (frame W), depth_mm, interpolated."""
        return self._r.tracks()

    def frame_detections(self):
        """detections.csv as columns: frame, time_s, u_px, v_px, radius_px, label,
        erosion_iterations, converged, x_mm, y_mm, z_mm (frame W)."""
        return self._r.frame_detections()

    def labels_info(self):
        """What each label id is (ground_truth.json's "labels")."""
        return self._r.labels_info()

    def contact_force_n(self):
        """Robot sweeps: the probe-skin force per frame (N); else empty."""
        return self._r.contact_force_n()

    def predictions(self):
        """The method's predictions as predictions.json has them (docs/your-method.md): an
        outside method's as it gave them, BIFURC's bifurcations and insertion point."""
        return self._r.predictions()

    def __repr__(self):
        m = self.metrics
        return (f"<bifurc.RunResult frames={self.result.get('frames')} success={m.get('success')} "
                f"target_found={m.get('target_found')} false_positives={m.get('false_positives')}>")


def _run_name(s):
    """A run's name as `bifurc dataset` names its anatomy: the scenario file's stem and the seed."""
    stem = _os.path.splitext(_os.path.basename(s.name))[0] if s.name and not s.name.startswith("<") else "sweep"
    return f"{stem}-seed{s.seed}"


def run(scenario_or_path, set=None, *, cache=None, jobs=0, envelope=False, native=False, progress=None,
        segmenter=None, method=None, needle_frames=False):
    """Runs a scenario end to end as `bifurc run` does (no files): anatomy -> poses -> frames
    -> segmentation -> BIFURC (or another method) -> score.

    segmenter: fn(frames, info) -> masks, your segmentation (segmentation.backend: python): frames
    is the N x H x W uint8 B-mode, info has pixel_spacing_mm (lateral, axial), frame, time_s,
    poses, image_to_probe, name; it returns N x H x W masks (uint8, uint16 or bool; non-zero is
    vessel) or a list of H x W arrays. method: fn(sweep) -> predictions dict, your whole method
    (method.backend: python): sweep has what bifurc.read_sweep gives (images, masks = the
    segmentation, poses, time_s, frame, pixel_spacing_mm, image_to_probe, force_n, doppler); it
    returns predictions.json's document (docs/your-method.md). An exception either raises
    propagates; the GIL is held only while they run.

    scenario_or_path: a Scenario, a file, or a dict (see scenario()); set: more overrides.
    cache: a StageCache shared between runs (only stages downstream of a changed key are
    recomputed). jobs: frame-rendering threads (0: all cores; results do not depend on it).
    envelope, native: keep those arrays; needle_frames: render the needle advancing at the
    insertion pose (RunResult.needle_frames(), as `--save needle`). progress: called with a dict per finished stage
    {"stage", "seconds", "cached", "index", "total"}; an exception it raises cancels the run.
    The GIL is released while C++ simulates; Ctrl-C cancels the run (before its next frame,
    or at the end of the stage running) and KeyboardInterrupt is then raised.
    """
    s = scenario_or_path if isinstance(scenario_or_path, Scenario) and set is None \
        else scenario(scenario_or_path, set)
    backends = ([] if segmenter is None else ["segmentation.backend=python"]) + \
        ([] if method is None else ["method.backend=python"])
    if backends:
        s = _bifurc.with_overrides(s, backends)
    return RunResult(_bifurc.run(s, cache, jobs, envelope, native, progress, segmenter, method, _run_name(s),
                                 needle_frames))


# --- detection -----------------------------------------------------------------------------

class DetectResult:
    """BIFURC on one recorded sweep (bifurc.detect, bifurc.detect_arrays): `result` is the
    result.json document `bifurc detect` writes (bifurcations, insertion points, tracks'
    summary, the configuration, a score when a truth was given)."""

    def __init__(self, native):
        self._d = native
        self.result = native.result_json()
        self.bifurcations = self.result.get("bifurcations", [])
        self.score = self.result.get("score")
        self.warning = native.warning

    def tracks(self):
        """tracks.csv as columns (see RunResult.tracks)."""
        return self._d.tracks()

    def frame_detections(self):
        """detections.csv as columns (see RunResult.frame_detections)."""
        return self._d.frame_detections()

    def poses(self):
        """The sweep's probe poses X_WP (N x 4 x 4, metres; read-only view)."""
        return self._d.poses()

    def sweep(self):
        """Frame numbers, times, pixel spacing, image size, X_PI, time offset."""
        return self._d.sweep()

    def config(self):
        """The resolved pipeline section (dict)."""
        return self._d.config()

    def config_yaml(self):
        return self._d.config_yaml()

    def __repr__(self):
        return f"<bifurc.DetectResult bifurcations={len(self.bifurcations)}>"


def _truth_args(truth):
    """A truth given as a file, a dict (ground_truth.json's document) or None."""
    import json
    if truth is None:
        return "", ""
    if isinstance(truth, dict):
        return "", json.dumps(truth)
    return _os.fspath(truth), ""


def _with_segmenter(set, segmenter):
    return _overrides(set) + ([] if segmenter is None else ["segmentation.backend=python"])


def detect(path, *, preset="pigs", config=None, set=None, truth=None, match_mm=20.0, matching="hungarian",
           probe_to_world="", image_to_probe="", calibration="", progress=None, segmenter=None):
    """`bifurc detect` on a recorded sweep folder (docs/recorded-sweep-format.md) or a sequence
    file (PLUS .mha/.mhd, Slicer .seq.nrrd): returns a DetectResult.

    preset: pigs | phantom | pig4; config: a YAML file with a `pipeline:` section; set:
    pipeline.KEY / segmentation.KEY overrides (with segmentation.* the images are B-mode and
    are segmented by that backend); truth: a ground_truth.json file or dict to score against.
    segmenter: fn(frames, info) -> masks segments the sweep's B-mode images (as run()'s).
    """
    truth_file, truth_text = _truth_args(truth)
    return DetectResult(_bifurc.detect_file(
        _os.fspath(path), preset, _os.fspath(config) if config else "", _with_segmenter(set, segmenter), truth_file,
        truth_text, float(match_mm), matching, probe_to_world, image_to_probe,
        _os.fspath(calibration) if calibration else "", progress, segmenter))


def detect_arrays(frames, poses, times_s, pixel_spacing_mm, *, image_to_probe=None, pose_time_offset_s=0.0,
                  frame_numbers=None, preset="pigs", config=None, set=None, truth=None, match_mm=20.0,
                  matching="hungarian", progress=None, segmenter=None):
    """BIFURC on a sweep in memory (your own data): the same as detect() on a folder holding
    the same frames and poses.

    frames: N x H x W, uint16 label masks (0 background, else a vessel id; or 0/255 uint8
    binary masks), or uint8 B-mode with set={"segmentation.backend": ...}. C-contiguous;
    read in place (no copy). poses: N x 4 x 4 probe poses X_WP (metres). times_s: N increasing
    times (s). pixel_spacing_mm: (lateral, axial) mm per pixel. image_to_probe: X_PI (4 x 4,
    metres; default identity). frame_numbers: N increasing ints (default 0..N-1). segmenter:
    fn(frames, info) -> masks segments uint8 B-mode frames (as run()'s).
    """
    import numpy as np
    frames = np.ascontiguousarray(frames)
    truth_file, truth_text = _truth_args(truth)
    times = [float(t) for t in np.asarray(times_s, dtype=float).ravel()]
    numbers = [] if frame_numbers is None else [int(k) for k in np.asarray(frame_numbers).ravel()]
    spacing = [float(v) for v in pixel_spacing_mm]
    if len(spacing) != 2:
        raise InputError(f"pixel_spacing_mm: must be two numbers, lateral and axial (got {len(spacing)})")
    return DetectResult(_bifurc.detect_arrays(
        frames, poses, times, spacing, image_to_probe, float(pose_time_offset_s), numbers, preset,
        _os.fspath(config) if config else "", _with_segmenter(set, segmenter), truth_file, truth_text,
        float(match_mm), matching, progress, segmenter))


def read_sweep(path, *, images=True, probe_to_world="", image_to_probe="", calibration=""):
    """A recorded sweep (folder or sequence file) as arrays: {"masks": uint16 N x H x W or None,
    "images": uint8 N x H x W or None, "poses": N x 4 x 4 X_WP (metres), "time_s", "frame",
    "pixel_spacing_mm", "image_size_px", "image_to_probe", "pose_time_offset_s", "warning"}:
    what detect_arrays takes. A PLUS file is read as PLUS writes it (docs/file-formats.md): the
    probe pose `probe_to_world` stored or composed from the stored transforms (ProbeToReference =
    inverse(ReferenceToTracker) * ProbeToTracker), frames with an INVALID needed transform skipped
    (named in "warning"), an affine ImageToProbe read as spacing x rotation; `calibration` is a
    calibration.yaml or a PLUS calibration (.xml) replacing the file's."""
    return _bifurc.read_sweep(_os.fspath(path), images, probe_to_world, image_to_probe,
                              _os.fspath(calibration) if calibration else "")


# --- phantoms, suites, sweeps --------------------------------------------------------------

def phantom(scenario_or_path, set=None, *, progress=None):
    """The scenario's anatomy as `bifurc phantom` builds it: {"meshes": [{"tree", "vertices_mm"
    (float64 V x 3, frame L), "faces" (int32 F x 3, outward), "face_vessel_ids" (F), "closed",
    "manifold", "self_intersecting", "components", "volume_mm3"}], "ground_truth" (the
    ground_truth.json document), "parameters_yaml" (the drawn values)}."""
    s = scenario(scenario_or_path, set) if not isinstance(scenario_or_path, Scenario) or set else scenario_or_path
    return _bifurc.phantom(s, progress)


def suite(path, set=None, *, jobs=0, progress=None, segmenter=None, method=None):
    """A suite's runs (docs/suites.md) in memory: {"name", "file", "runs": [{"id", "label",
    "scenario", "seed", "overrides", "seconds", "metrics"}], "aggregate", "comparison"}: the
    metrics of results.csv and aggregate.json of `bifurc suite` (with its "causes": why runs
    failed, per label, docs/diagnosis.md), and its methods side by side
    (comparison.json; None when every run uses one method and segmentation). progress: called
    per run. segmenter, method: the functions of the runs whose segmentation.backend or
    method.backend is python (see run())."""
    return _bifurc.suite(_os.fspath(path), _overrides(set), jobs, progress, segmenter, method)


def score(predictions, ground_truth, *, sweep=None, match_mm=20.0, matching="hungarian"):
    """`bifurc score`: predictions made anywhere scored against a ground truth with a run's
    matching, metrics and insertion rule (docs/your-method.md). predictions: predictions.json's
    document (a dict) or its file; ground_truth: a ground_truth.json file or its dict; sweep: the
    recorded sweep folder the predictions were made on (coverage and the scanned insertion range
    from its image planes; without it every true bifurcation counts as covered). Returns the
    result.json document of `bifurc score`: {"metrics", "score", "detections", ...}."""
    p_file, p_doc = ("", predictions) if isinstance(predictions, dict) else (_os.fspath(predictions), None)
    t_file, t_doc = ("", ground_truth) if isinstance(ground_truth, dict) else (_os.fspath(ground_truth), None)
    return _bifurc.score(p_file, p_doc, t_file, t_doc, _os.fspath(sweep) if sweep else "", float(match_mm), matching)


def _number(text):
    if text == "":
        return None
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text, text)


def _read_json(path):
    import json
    with open(path) as f:
        return json.load(f)


def _read_csv(path):
    import csv
    with open(path, newline="") as f:
        return [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]


def sweep(base, out, params, *, set=None, random=0, random_seed=1, objective="success_rate", jobs=0,
          figures=False, progress=None):
    """`bifurc sweep` (docs/sweeps.md) into the folder `out` (resumable: a rerun continues).
    params: {"pipeline.delta_s_px": "4:8:1", ...} or ["KEY=SPEC", ...]. Returns {"rows":
    results.csv as a list of dicts, "aggregate": aggregate.csv as a list of dicts, "causes":
    causes.json (why runs failed, per configuration: docs/diagnosis.md), "dir": out}.
    A KeyboardInterrupt stops the rows running and starts no more; the rows done stay in the
    folder's journal, so the same call again resumes the sweep."""
    specs = [f"{k}={v}" for k, v in params.items()] if isinstance(params, dict) else list(params)
    _bifurc.sweep(_os.fspath(base), _os.fspath(out), _overrides(set), specs, int(random), int(random_seed),
                  objective, jobs, figures, progress)
    out = _os.fspath(out)
    agg = _os.path.join(out, "aggregate.csv")
    causes = _os.path.join(out, "causes.json")
    return {"rows": _read_csv(_os.path.join(out, "results.csv")),
            "aggregate": _read_csv(agg) if _os.path.exists(agg) else [],
            "causes": _read_json(causes) if _os.path.exists(causes) else None, "dir": out}


# --- the training stream -------------------------------------------------------------------

from .data import Stream, stream  # noqa: E402  (needs the names above)
