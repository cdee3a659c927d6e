#pragma once
/// @file
/// Progress lines of long stages on a terminal: `bifurc sweep`'s rows, `bifurc run`'s
/// frame synthesis and segmentation, `bifurc suite`'s runs, `bifurc dataset`'s anatomies.
///
///   bifurc run: frames 118/240, 3.1 s elapsed, 3.2 s left
///
/// One line rewritten in place (`\r`) at most once a second (the environment variable
/// BIFURC_PROGRESS_INTERVAL_S sets another interval: tests use 0), ended by a newline when the stage
/// is done. Only when stderr is a terminal and the command is not `--quiet`: a pipe or a log file
/// gets nothing (stderr holds nothing but the one-line error of a failed command). Thread-safe:
/// the frame threads of a run all report to one Progress.

#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>

namespace bifurc {

class Progress {
 public:
  /// `label` starts the line ("bifurc run: frames"); `unit` follows the counts ("rows", "" for
  /// none); `total` may be 0 (unknown: no ETA). Prints nothing unless `enabled`.
  Progress(std::string label, size_t total, std::string unit, bool enabled);
  /// Ends the line if one was printed.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Whether progress lines are wanted: not --quiet and stderr a terminal.
  static bool Wanted(bool quiet);

  /// `done` of `total` finished (`offset` earlier ones, e.g. resumed sweep rows, count in the
  /// total but not in the rate). Prints when a second has passed since the last line.
  void Update(size_t done);
  /// One more finished.
  void Add(size_t n = 1);
  /// Prints the final line (with a newline) if anything was printed, or always if `always`.
  void Finish(bool always = false);

  /// Items done before this process started (resumed rows): shown, not in the rate.
  void SetOffset(size_t offset) { offset_ = offset; }
  /// Appended to the label's counts, e.g. " of shard 1/4".
  void SetSuffix(std::string suffix) { suffix_ = std::move(suffix); }

  /// The line for `done` items after `elapsed_s` seconds (tests).
  std::string Line(size_t done, double elapsed_s) const;

 private:
  void Print(bool final_line);

  std::string label_, unit_, suffix_;
  size_t total_ = 0, offset_ = 0, done_ = 0;
  bool enabled_ = false, printed_ = false, finished_ = false;
  double interval_s_ = 1.0;  ///< between lines; BIFURC_PROGRESS_INTERVAL_S (tests) overrides
  std::chrono::steady_clock::time_point t0_, last_;
  std::mutex mutex_;
};

}  // namespace bifurc

namespace bifurc {

/// RunOptions::on_progress of a command: one Progress line per stage ("bifurc run: frames
/// 12/240, ..."), the previous one ended when the next stage starts. Thread-safe.
class StageProgress {
 public:
  StageProgress(std::string command, bool enabled) : command_(std::move(command)), enabled_(enabled) {}
  void Report(const std::string& stage, size_t done, size_t total);
  /// Ends the current line, if any.
  void Finish();

 private:
  std::string command_, stage_;
  bool enabled_;
  std::unique_ptr<Progress> current_;
  std::mutex mutex_;
};

}  // namespace bifurc
