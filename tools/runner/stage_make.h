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
#include <vector>

#include "tools/runner/run_options.h"
#include "tools/runner/scenario.h"
#include "pipeline/method/pipeline.h"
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

/// The probe force each kept frame recorded (N), for frames.csv's force_n and compression
/// typing: a robot sweep's MuJoCo contact force; a straight sweep's configured force when
/// ultrasound.realism.compression modulates it (force_modulation_n > 0); else empty (not
/// recorded, as a scanner without a force sensor).
std::vector<double> RecordedForces(const Scenario& scenario, const PoseStage& poses);

/// Vessel typing evidence (pipeline.vessel_typing): each detection's colour and segment area,
/// the beam along the sweep, the recorded force per frame, and the truth type under each
/// detection centre (oracle and scoring). Empty for none.
TypingEvidence TypingEvidenceOf(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                                const std::vector<cv::Mat>& masks, const std::vector<FrameDetections>& detections);

/// BIFURC after detection (pipeline/method/pipeline.h): tracking to bifurcations and the
/// insertion point, with the vessel-typing evidence pipeline.vessel_typing reads (Doppler,
/// forces, areas, the truth for oracle typing). Not cached: milliseconds.
PipelineResult RunBifurc(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                         const SegmentationStage& segmentation, const DetectionStage& detection,
                         double detection_ms = 0);

/// A method from outside (method.backend command or python): its predictions on the recorded
/// sweep of the poses (with `forces`, RecordedForces, in the force_n column), the B-mode frames,
/// colour Doppler and the segmentation's masks. Throws InputError for a command or function that
/// fails or predicts what predictions.json does not allow (outside_method.h), RunCancelled.
std::shared_ptr<const MethodStage> MakeMethod(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                                              const SegmentationStage& segmentation, const std::vector<double>& forces,
                                              uint64_t key, const RunOptions& options);

/// Every frame's erosion tree (pipeline/method/erosion_tree.h).
std::shared_ptr<const ErosionStage> MakeErosion(const Scenario& s, const PoseStage& poses,
                                                const SegmentationStage& segmentation, uint64_t key);

/// Every frame's detections: the walk over the erosion trees with delta_s_px and delta_n_px.
std::shared_ptr<DetectionStage> MakeDetection(const Scenario& s, const ErosionStage& erosion, uint64_t key);

/// The needle's outcome (pipeline/scoring/needle_outcome.h) from its stage: the safe segment
/// ends where scoring.insertion_clip (resolved for the anatomy kind) says: the inguinal ligament
/// (human), the far end of the insertion range scored (`range`: pig, phantom; the experts' range
/// on the sweep), or the parent's cranial end. Not sent: the plan's reason.
NeedleOutcome ScoreNeedle(const NeedleStage& needle, const InsertionRange& scored_range, const Scenario& s);

/// The needle (docs/needle.md): the plan the robot makes from `bifurc`'s chosen site, in the
/// frame it believes, with site images rendered where the image truly is and segmented as the
/// sweep was; executed in the true frame (depth-control error drawn from the seed, the leg where
/// it is at the insertion); its crossings with the anatomy traced on the trees' implicit lumens
/// and the bone. Throws InputError when the planned skin entry lies outside the modelled leg.
std::shared_ptr<const NeedleStage> MakeNeedle(const Scenario& s, const AnatomyStage& anatomy, const PoseStage& poses,
                                              const SegmentationStage& segmentation, const PipelineResult& bifurc,
                                              const RunOptions& options, uint64_t key);

}  // namespace bifurc
