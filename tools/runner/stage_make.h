#pragma once
/// @file
/// The cached stages of a run as functions over values (CONVENTIONS.md): each computes one
/// stage's output from the scenario and the outputs of the stages it reads, reads of the
/// scenario only what its declaration lists (stage_keys.h), and stores the key it is given.
/// RunScenario (runner.h) calls them through the StageCache; tests call them directly to check
/// that a stage whose key did not change produces the same output (StageKeys.*).

#include <atomic>
#include <cstdint>
#include <memory>

#include "tools/runner/run_options.h"
#include "tools/runner/scenario.h"
#include "tools/runner/stages.h"

namespace bifurc {

/// The anatomy: drawn trees, meshed where the scan can image them (from the on-disk anatomy
/// cache when it holds them), the acoustic scene, the truth in L. Throws RunCancelled when
/// `cancel` is set while meshing, InputError for an impossible anatomy.
std::shared_ptr<const AnatomyStage> MakeAnatomy(const Scenario& s, uint64_t key, const std::atomic<bool>* cancel);

/// The sweep's poses: a straight constant-speed transverse sweep (W = L), or the MuJoCo UR3e
/// scan with its faults and the calibration the scan declares. Throws InputError for an
/// unreachable pose or a sweep that kept no frame.
std::shared_ptr<const PoseStage> MakePoses(const Scenario& s, uint64_t key);

/// The B-mode frames and exact labels (and, when enabled, colour Doppler) at every kept pose,
/// rendered on `options.jobs` threads; the bytes do not depend on the thread count.
std::shared_ptr<const FrameStage> MakeFrames(const Scenario& s, const AnatomyStage& anatomy, const PoseStage& poses,
                                             const RunOptions& options, uint64_t key);

/// The configured backend's masks (pipeline/segmentation/backends.h) and their quality against
/// the exact masks of `segmentation.classes`.
std::shared_ptr<const SegmentationStage> MakeSegmentation(const Scenario& s, const PoseStage& poses,
                                                          const FrameStage& frames, uint64_t key,
                                                          const RunOptions& options);

/// Every frame's erosion tree (pipeline/method/erosion_tree.h).
std::shared_ptr<const ErosionStage> MakeErosion(const Scenario& s, const PoseStage& poses,
                                                const SegmentationStage& segmentation, uint64_t key);

/// Every frame's detections: the walk over the erosion trees with delta_s_px and delta_n_px.
std::shared_ptr<DetectionStage> MakeDetection(const Scenario& s, const ErosionStage& erosion, uint64_t key);

}  // namespace bifurc
