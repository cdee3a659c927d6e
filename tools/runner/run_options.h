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

class StageCache;  // runner.h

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
  RunUntil until = RunUntil::kScore;
  StageCache* cache = nullptr;  ///< share stages between runs (null: none)
  /// Keep simulated scans (poses + frames) on disk, keyed by the frames key, and start from them
  /// when present (bifurc sweep --cache). Empty: no disk cache.
  std::string disk_cache_dir;
  /// Called when a stage ends (progress lines); may be empty.
  std::function<void(const StageTime&)> on_stage;
  /// Called from any thread as a long stage advances: ("frames" | "segmentation", done, total)
  /// (tools/runner/progress.h); may be empty. Must be thread-safe.
  std::function<void(const std::string&, size_t, size_t)> on_progress;
  /// Cancellation (the Python module's KeyboardInterrupt, tools/python/): when another thread
  /// sets it, the run throws RunCancelled before its next frame is rendered or after the stage
  /// that is running ends; a stage it stops is not cached. May be null.
  const std::atomic<bool>* cancel = nullptr;
};

/// Thrown by RunScenario when RunOptions::cancel was set.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("the run was cancelled") {}
};

}  // namespace bifurc
