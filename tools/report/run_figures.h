#pragma once
/// @file
/// The figures of a run: the paper's Fig. 1 in simulation (vessel tracks in 3D before and
/// after merging, detected and true bifurcations, the insertion point and range, in a top and a
/// side projection; drawn by gnuplot from data files it leaves beside the script, so a user can
/// restyle it) and a strip of B-mode frames around the bifurcation with the segmentation
/// (green) and the truth (red) outlined (OpenCV).

#include <string>
#include <thread>

#include "tools/runner/runner.h"

namespace bifurc {

/// Paths of the figures a report wrote (empty when not made) and why one is missing.
struct ReportFigures {
  std::string tracks, frames, note;
};

/// The tracks figure being drawn: made, it writes DIR/figures/ (the data and fig_tracks.gp)
/// and starts gnuplot on them in the background (about 0.1 s, a process of its own), so that
/// the caller can write the run's other files meanwhile; Wait (or the destructor) waits for it.
/// A missing gnuplot is not an error: the figure is skipped and the note says why.
class TracksFigure {
 public:
  /// @throws InputError when DIR/figures cannot be created.
  TracksFigure(const std::string& dir, const RunResult& result);
  ~TracksFigure();
  TracksFigure(const TracksFigure&) = delete;
  TracksFigure& operator=(const TracksFigure&) = delete;
  /// Waits for gnuplot: DIR/fig_tracks.png when it was drawn (else empty), and the note.
  void Wait(std::string* tracks, std::string* note);

 private:
  std::string dir_, tracks_note_;
  bool drawn_ = false;
  std::thread plot_;
};

/// Writes DIR/fig_tracks.png (with DIR/figures/: data, fig_tracks.gp) and DIR/fig_frames.png;
/// the tracks figure from `tracks` when it was started earlier (else started here), drawn
/// while this thread draws the frame strip.
ReportFigures WriteRunFigures(const std::string& dir, const RunResult& result, TracksFigure* tracks = nullptr);

}  // namespace bifurc
