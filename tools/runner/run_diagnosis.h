#pragma once
/// @file
/// The diagnosis of a run (pipeline/diagnosis/diagnosis.h, docs/diagnosis.md) from its stages:
/// the exact labels and their catalogue, the true image planes, the segmentation, the erosion
/// trees, the pipeline's intermediates, the truth and the score, and what a frame shows that is
/// no vessel (the realism's look-alikes).

#include <functional>
#include <memory>
#include <vector>

#include "phantoms/ground_truth.h"
#include "pipeline/diagnosis/diagnosis.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/scoring/truth.h"
#include "tools/runner/scenario.h"
#include "tools/runner/stages.h"

namespace bifurc {

/// A scored run's stages, as the diagnosis reads them (RunResult's, tools/runner/runner.h);
/// `segmentation` and `erosion` may be null.
struct RunStages {
  const Scenario* scenario = nullptr;
  const PoseStage* poses = nullptr;
  const FrameStage* frames = nullptr;
  const SegmentationStage* segmentation = nullptr;
  const ErosionStage* erosion = nullptr;
  const PipelineResult* pipeline = nullptr;
  const SweepTruth* truth = nullptr;
  const SweepExtent* extent = nullptr;
  const Score* score = nullptr;
};

/// Diagnoses a scored run. `evidence_for` gives the typing evidence of a set of detections (the
/// runner's, for the reruns); may be empty when the run does not type vessels.
std::shared_ptr<const Diagnosis> DiagnoseRun(
    const RunStages& run, const std::function<TypingEvidence(const std::vector<FrameDetections>&)>& evidence_for);

/// The label ids of each true bifurcation's parent and branches (by the vessels' names).
std::vector<BifurcationVessels> TruthVesselsOf(const GroundTruth& truth_L, const VesselCatalogue& catalogue);

}  // namespace bifurc
