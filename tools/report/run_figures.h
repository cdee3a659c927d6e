#pragma once
/// @file
/// The figures of a run: the paper's Fig. 1 in simulation (vessel tracks in 3D before and
/// after merging, detected and true bifurcations, the insertion point and range, in a top and a
/// side projection; drawn by gnuplot from data files it leaves beside the script, so a user can
/// restyle it) and a strip of B-mode frames around the bifurcation with the segmentation
/// (green) and the truth (red) outlined (OpenCV).

#include <string>

#include "tools/runner/runner.h"

namespace bifurc {

/// Paths of the figures a report wrote (empty when not made) and why one is missing.
struct ReportFigures {
  std::string tracks, frames, note;
};

/// Writes DIR/fig_tracks.png (with DIR/figures/: data, fig_tracks.gp) and DIR/fig_frames.png.
/// A missing gnuplot is not an error: the tracks figure is skipped and `note` says why.
ReportFigures WriteRunFigures(const std::string& dir, const RunResult& result);

}  // namespace bifurc
