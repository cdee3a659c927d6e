#pragma once
/// @file
/// Files of a run (docs/outputs.md): result.json (metrics, per-stage times, detections with
/// their matches, the ground truth, the resolved scenario; written last), summary.txt, the
/// pipeline intermediates, per-frame segmentation quality, figures, and optionally the frames
/// as a recorded sweep that `bifurc detect` reads.

#include <nlohmann/json.hpp>
#include <string>

#include "tools/report/run_figures.h"
#include "tools/runner/runner.h"

namespace bifurc {

/// Which per-frame images a recorded sweep of a run holds.
struct SweepFiles {
  bool images = true;         ///< images/NNNNN.png: 8-bit B-mode
  bool masks = true;          ///< masks/NNNNN.png: 16-bit exact labels (vessel ids)
  bool segmentation = false;  ///< segmentation/NNNNN.png: the backend's binary mask
  bool envelope = false;      ///< envelope/NNNNN.tiff: 32-bit float native envelope
  bool native = false;        ///< native/NNNNN.png: 8-bit native-grid B-mode
  /// doppler/NNNNN.tiff: 32-bit float velocity (m/s, + toward the probe, NaN no colour) and
  /// doppler/NNNNN_overlay.png: the colour overlay (red toward, blue away); needs
  /// ultrasound.doppler.enabled. frames.csv gains the doppler column.
  bool doppler = false;
  bool plus = false;          ///< plus/*.mha: the written sequences as PLUS files (tools/report/run_formats.h)
  bool slicer = false;        ///< slicer/: the same as 3D Slicer files, markups and meshes
};

/// Writes the run's frames into `dir` as a recorded sweep (docs/recorded-sweep-format.md):
/// sweep.yaml, frames.csv (mask column: the segmentation when written, else the exact labels),
/// true_poses.csv (true X_WI), leg_poses.csv (robot poses), ground_truth.json. Needs
/// `result.frames` (and `result.segmentation` for SweepFiles::segmentation).
void WriteRunSweep(const std::string& dir, const RunResult& result, const SweepFiles& files);

/// result.json `method` of a run: the backend, its command or function, predictions.json.
nlohmann::json MethodJson(const RunResult& result);

/// The run's predictions in predictions.json's form (pipeline/method/outside_method.h): an outside
/// method's as it gave them, BIFURC's bifurcations and insertion point.
Predictions RunPredictions(const RunResult& result);

/// result.json of a run (without writing it).
nlohmann::json RunResultJson(const RunResult& result, const std::string& scenario_file);

/// What a person reads first: scenario, target outcome, false positives, insertion point,
/// segmentation quality, success, stage times.
std::string RunSummary(const RunResult& result, const std::string& scenario_file);

/// Options of WriteRunReport.
struct ReportOptions {
  bool figures = true;     ///< fig_tracks.png (gnuplot) and fig_frames.png
  bool save_sweep = false; ///< a recorded sweep in DIR/sweep with `files`
  SweepFiles files;
  bool save_needle = false; ///< the needle frames in DIR/needle (needle_files.h; the run must keep them)
};

/// Writes every output of a run into `dir` (created; a stale result.json is removed first),
/// result.json last. Returns the figures written; the tracks figure from `tracks` when the
/// caller started it earlier (run_figures.h), else started here.
ReportFigures WriteRunReport(const std::string& dir, const RunResult& result,
                             const std::string& scenario_file, const ReportOptions& options,
                             TracksFigure* tracks = nullptr);

}  // namespace bifurc
