#pragma once
/// @file
/// The scenario runner: the whole chain as one call over values,
///
///   anatomy (phantom + ground truth) -> poses (straight sweep or MuJoCo UR3e) ->
///   frames (B-mode + labels) -> segmentation -> detection -> BIFURC -> score,
///
/// with no files between stages (writing them is optional: run_report.h). Each stage's output
/// is immutable, shared, and keyed by a hash of exactly the configuration that produced it
/// (its own sections and its upstream stage's key), so a caller that changes only downstream
/// keys reuses upstream results through a StageCache: a pipeline-threshold sweep never
/// re-simulates, keys after detection reuse the erosion and detection results, and
/// delta_s_px / delta_n_px reuse the erosion trees (only the cheap walk over them is redone).
/// `bifurc run`, `suite`, `export` and `sweep` are thin commands over this.

#include <Eigen/Geometry>
#include <atomic>
#include <functional>
#include <stdexcept>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "pipeline/method/pipeline.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/segmentation/segmentation.h"
#include "pipeline/scoring/truth.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/phantom_scene.h"
#include "tools/runner/scenario.h"
#include "tools/runner/stages.h"
#include "tools/runner/text_helpers.h"

namespace bifurc {

/// Thread-safe in-memory cache of stage outputs by key. A key is computed once even when
/// several threads ask for it at the same time; the least recently used entries of a stage
/// kind are dropped beyond its capacity.
class StageCache {
 public:
  /// `capacity` entries per stage kind (anatomies, poses, frames, ...).
  explicit StageCache(size_t capacity = 64);
  ~StageCache();
  StageCache(const StageCache&) = delete;
  StageCache& operator=(const StageCache&) = delete;

  /// The cached value of (kind, key), or `make()`'s, stored. `*hit` tells which.
  std::shared_ptr<const void> GetOrCompute(int kind, uint64_t key,
                                           const std::function<std::shared_ptr<const void>()>& make,
                                           bool* hit);
  /// Drops the entries of `key` in every stage kind (a caller that knows no later run needs
  /// them: bifurc suite keeps only the stages later runs share, so its memory stays flat in
  /// the number of runs).
  void Forget(uint64_t key);
  /// Typed wrapper.
  template <typename T>
  std::shared_ptr<const T> Get(int kind, uint64_t key, const std::function<std::shared_ptr<const T>()>& make,
                               bool* hit) {
    return std::static_pointer_cast<const T>(GetOrCompute(
        kind, key, [&]() -> std::shared_ptr<const void> { return make(); }, hit));
  }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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

/// Everything a run computed.
struct RunResult {
  Scenario scenario;
  /// Null when the scan came from the disk cache (the frames stage carries the truth).
  std::shared_ptr<const AnatomyStage> anatomy;
  std::shared_ptr<const PoseStage> poses;
  std::shared_ptr<const FrameStage> frames;
  std::shared_ptr<const SegmentationStage> segmentation;  ///< null when until = kFrames
  std::shared_ptr<const DetectionStage> detection;        ///< null when until = kFrames
  PipelineResult pipeline;
  SweepTruth truth;      ///< in W
  SweepExtent extent;    ///< the true image planes
  Score score;
  std::vector<StageTime> timing;
  double total_seconds = 0;
};

/// Stage keys of a scenario (what each stage's output depends on). `erosion` (the erosion
/// trees) covers the segmentation and erosion_rule, erosion_stop, max_erosion_iterations;
/// `detection` covers the segmentation and those keys plus delta_s_px and delta_n_px, so
/// whatever changes the erosion key changes the detection key.
struct StageKeys {
  uint64_t anatomy = 0, poses = 0, frames = 0, segmentation = 0, detection = 0;
  uint64_t erosion = 0;
};
StageKeys KeysOf(const Scenario& scenario, const RunOptions& options = {});

/// The detection key of a pipeline section over a segmentation key (KeysOf's last step): a
/// caller that changed only `pipeline` or `scoring` keys reuses the other keys.
uint64_t DetectionKey(uint64_t segmentation_key, const PipelineConfig& pipeline);

/// The erosion-tree key of a pipeline section over a segmentation key (KeysOf's erosion key):
/// it reads only erosion_rule, erosion_stop and max_erosion_iterations.
uint64_t ErosionKey(uint64_t segmentation_key, const PipelineConfig& pipeline);

/// The probe force each kept frame recorded (N), for frames.csv's force_n and compression
/// typing: a robot sweep's MuJoCo contact force; a straight sweep's configured force when
/// ultrasound.realism.compression modulates it (force_modulation_n > 0); else empty (not
/// recorded, as a scanner without a force sensor).
std::vector<double> RecordedForces(const Scenario& scenario, const PoseStage& poses);

/// Checks what the runner needs beyond each section's own validation (e.g. faults need robot
/// poses; a learned model must load and have the right shapes). Throws InputError naming the
/// key and value.
void ValidateForRun(const Scenario& scenario);

/// Runs the scenario. Throws InputError for impossible anatomy, unreachable robot poses and
/// inputs a backend cannot use (one line naming the key and value).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

/// The same with the stage keys already computed (they must be KeysOf(scenario, options)).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options, const StageKeys& keys);

/// The stages a run can print, in order.
/// ground_truth.json of a run (the scored truth in W, the phantom's labels, the image grid).
nlohmann::json RunGroundTruthJson(const RunResult& result);

const std::vector<std::string>& StageNames();

}  // namespace bifurc
