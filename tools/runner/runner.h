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
#include "tools/runner/run_options.h"
#include "tools/runner/stage_keys.h"
#include "tools/runner/stages.h"
#include "tools/runner/text_helpers.h"

namespace bifurc {

/// Thread-safe in-memory cache of stage outputs by stage and key (stage_keys.h). A key is
/// computed once even when several threads ask for it at the same time; the least recently
/// used entries of a stage are dropped beyond its capacity.
class StageCache {
 public:
  /// `capacity` entries per stage (anatomies, poses, frames, ...).
  explicit StageCache(size_t capacity = 64);
  ~StageCache();
  StageCache(const StageCache&) = delete;
  StageCache& operator=(const StageCache&) = delete;

  /// The cached output of stage S for `key`, or `make()`'s, stored. `*hit` tells which. A
  /// `make` that throws stores nothing: the next caller tries again.
  template <Stage S>
  std::shared_ptr<const typename StageOutput<S>::type> Get(
      uint64_t key, const std::function<std::shared_ptr<const typename StageOutput<S>::type>()>& make, bool* hit) {
    using T = typename StageOutput<S>::type;
    return std::static_pointer_cast<const T>(
        GetOrCompute(S, key, [&]() -> std::shared_ptr<const void> { return make(); }, hit));
  }
  /// Drops the entries of `key` in every stage (a caller that knows no later run needs them:
  /// a suite keeps only the stages later runs share, so its memory stays flat in the number of
  /// runs).
  void Forget(uint64_t key);

 private:
  // Type-erased storage: only Get<S> above reaches it, with S's own output type.
  std::shared_ptr<const void> GetOrCompute(Stage stage, uint64_t key,
                                           const std::function<std::shared_ptr<const void>()>& make, bool* hit);
  struct Impl;
  std::unique_ptr<Impl> impl_;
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
  /// The erosion trees the detections walked; null when the detections came from the cache.
  std::shared_ptr<const ErosionStage> erosion;
  PipelineResult pipeline;
  SweepTruth truth;      ///< in W
  SweepExtent extent;    ///< the true image planes
  Score score;
  std::vector<StageTime> timing;
  double total_seconds = 0;
};

/// The probe force each kept frame recorded (N), for frames.csv's force_n and compression
/// typing: a robot sweep's MuJoCo contact force; a straight sweep's configured force when
/// ultrasound.realism.compression modulates it (force_modulation_n > 0); else empty (not
/// recorded, as a scanner without a force sensor).
std::vector<double> RecordedForces(const Scenario& scenario, const PoseStage& poses);

/// Checks that the evidence pipeline.vessel_typing reads is simulated: colour Doppler
/// (ultrasound.doppler.enabled) for doppler and both; the veins' compression
/// (ultrasound.realism.enabled and its compression.enabled) and a recorded, changing force (a
/// straight sweep's force_modulation_n > 0, or robot poses) for compression and both. Throws
/// InputError naming both keys and the value that would make it work.
void CheckTypingEvidence(const Scenario& scenario);

/// Checks what the runner needs beyond each section's own validation (e.g. faults need robot
/// poses; a learned model must load and have the right shapes). Throws InputError naming the
/// key and value.
void ValidateForRun(const Scenario& scenario);

/// Runs the scenario. Throws InputError for impossible anatomy, unreachable robot poses and
/// inputs a backend cannot use (one line naming the key and value).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

/// The same with the stage keys already computed (they must be KeysOf(scenario, options), or
/// KeysFrom over such keys).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options, const StageKeys& keys);

/// ground_truth.json of a run (the scored truth in W, the phantom's labels, the image grid).
nlohmann::json RunGroundTruthJson(const RunResult& result);

/// The stages a run can print, in order.
const std::vector<std::string>& StageNames();

}  // namespace bifurc
