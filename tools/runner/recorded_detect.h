#pragma once
/// @file
/// What `bifurc detect` does between reading a sweep and writing its outputs, as calls over
/// values, so that the command and the Python module (tools/python/) detect the same way: the
/// pipeline configuration from a preset, a config file and `--set` overrides; the optional
/// segmentation of B-mode frames; the pipeline; the score against a ground truth.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/method/pipeline.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/segmentation/segmentation_config.h"
#include "pipeline/scoring/truth.h"

namespace bifurc {

/// The pipeline section of `bifurc detect`: defaults, then `preset` (pigs | phantom | pig4),
/// then the `pipeline:` section of `config_file` (may be empty: none), then the
/// `pipeline.KEY=VALUE` entries of `sets` (`segmentation.KEY=VALUE` entries are skipped: see
/// DetectSegmentationOf). Any other key is an InputError naming it.
PipelineConfig ResolveDetectConfig(const std::string& preset, const std::string& config_file,
                                   const std::vector<std::string>& sets);

/// The segmentation section when `sets` holds `segmentation.KEY=VALUE` entries (the sweep's
/// images are then B-mode, segmented by that backend, instead of masks); nullopt without.
std::optional<SegmentationConfig> DetectSegmentationOf(const std::vector<std::string>& sets);

/// The sweep's B-mode images (a folder's image column, as 8-bit grey); a frame without an
/// image is an InputError naming frames.csv and the frame.
std::vector<cv::Mat> LoadSweepImages(const RecordedSweep& sweep);

/// Segments a sweep's B-mode frames (CV_8UC1, one per frame; `source` names them in messages)
/// with `config`'s backend at the sweep's pixel spacing: binary masks (0/255).
std::vector<cv::Mat> SegmentSweepImages(const RecordedSweep& sweep, std::vector<cv::Mat> bmode,
                                        const SegmentationConfig& config, const std::string& source);

/// Checks that the sweep has the evidence `config.vessel_typing` reads: a Doppler column for
/// doppler and both, a force_n column for compression and both; oracle (the exact labels) is
/// for simulated runs only. Throws InputError naming the key, its value, what the sweep lacks
/// (`source` names the sweep) and what would make it work.
void CheckRecordedTyping(const RecordedSweep& sweep, const PipelineConfig& config, const std::string& source);

/// BIFURC on a recorded sweep's masks (one per frame, CV_8U or CV_16U), with vessel typing from
/// the sweep's Doppler TIFFs and force_n column when `config.vessel_typing` asks for it
/// (CheckRecordedTyping first). `bifurc detect` and the Python module's detect are this call.
PipelineResult DetectRecordedSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& masks,
                                   const PipelineConfig& config, const std::string& source);

/// The sweep's image planes as recorded (reported poses, the declared calibration): what it
/// covered, for scoring.
SweepExtent RecordedExtent(const RecordedSweep& sweep);

/// The score of `bifurcations` against `truth` as result.json's "score": matching within
/// `match_mm` by `matching` (hungarian | nearest_first), coverage from RecordedExtent.
nlohmann::json ScoreRecordedSweep(const RecordedSweep& sweep, const std::vector<Bifurcation>& bifurcations,
                                  const SweepTruth& truth, double match_mm, const std::string& matching);

}  // namespace bifurc
