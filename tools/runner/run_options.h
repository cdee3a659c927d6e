#pragma once
/// @file
/// The options of a run (tools/runner/runner.h): how far it goes, threads, caches, callbacks.
/// Not part of the scenario: they do not change its results, except the images a run keeps
/// (keep_envelope, keep_native), which the frames stage declares it reads (stage_keys.h).

#include <atomic>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace bifurc {

class StageCache;            // runner.h
struct RunResult;            // runner.h
struct ExternalSegmenter;    // pipeline/segmentation/segmentation.h
struct ExternalMethod;       // pipeline/method/outside_method.h

/// Wall-clock seconds of one stage of a run, and whether it came from the cache.
struct StageTime {
  std::string stage;
  double seconds = 0;
  bool cached = false;
};

/// How far a run goes.
enum class RunUntil { kFrames, kScore };

/// Options of a run (not part of the scenario: they do not change its results).
struct RunOptions {
  int jobs = 0;                 ///< frame-rendering threads; 0: all cores. Bytes do not depend on it.
  bool keep_envelope = false;   ///< FrameStage::envelope
  bool keep_native = false;     ///< FrameStage::native
  bool keep_needle_frames = false;  ///< NeedleStage::frames_* (the needle advancing in the images)
  RunUntil until = RunUntil::kScore;
  StageCache* cache = nullptr;  ///< share stages between runs (null: none)
  /// Diagnose the run (RunResult::diagnosis, docs/diagnosis.md): the stage that lost a missed
  /// target, each false positive's cause. False leaves it out (its metrics are then null): for
  /// measuring what it costs.
  bool diagnose = true;
  /// Keep simulated scans (poses + frames) on disk, keyed by the frames key, and start from them
  /// when present (bifurc sweep --cache). Empty: no disk cache.
  std::string disk_cache_dir;
  /// Called when a stage ends (progress lines); may be empty.
  std::function<void(const StageTime&)> on_stage;
  /// Called once the run's bifurcations are known (after the pipeline stage or an outside
  /// method), before the needle, scoring and diagnosis, with the result so far (poses, frames,
  /// truth, segmentation, pipeline set): `bifurc run` starts drawing its tracks figure there,
  /// beside the rest of the run. May be empty.
  std::function<void(const RunResult&)> on_bifurcations;
  /// Called from any thread as a long stage advances: ("frames" | "segmentation", done, total)
  /// (tools/runner/progress.h); may be empty. Must be thread-safe.
  std::function<void(const std::string&, size_t, size_t)> on_progress;
  /// Cancellation (the Python module's KeyboardInterrupt, tools/python/): when another thread
  /// sets it, the run throws RunCancelled before its next frame is rendered or after the stage
  /// that is running ends; a stage it stops is not cached. May be null.
  const std::atomic<bool>* cancel = nullptr;
  /// The run's name, LABEL-seedN as `bifurc dataset` names an anatomy (a suite run's label, a
  /// scenario file's stem): the case ids of segmentation.command_layout nnunet. Empty:
  /// "sweep-seedN". Not part of any stage key (a command's masks do not depend on file names).
  std::string name;
  /// segmentation.backend: python: the caller's function (the Python module's segmenter=fn), and
  /// its identity for the segmentation stage's key (a new one for every call that passes a
  /// function, so that nothing it segmented is taken for another function's). The caller keeps
  /// it alive through the run.
  const ExternalSegmenter* segmenter = nullptr;
  std::string segmenter_token;
  /// method.backend: python: the caller's function (method=fn) and its identity for the method stage's key.
  const ExternalMethod* method = nullptr;
  std::string method_token;
};

/// Thrown by RunScenario when RunOptions::cancel was set.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("the run was cancelled") {}
};

}  // namespace bifurc
