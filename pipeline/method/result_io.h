#pragma once
/// @file
/// Writes a pipeline run to a folder: result.json (bifurcations with position_mm in W and
/// time_s, insertion points, counts, per-stage timings), config.resolved.yaml, and the
/// intermediates detections.csv, tracks.csv, merges.csv, bifurcations.csv. result.json is
/// written last and atomically: a folder without it is not a result.
/// Column meanings: docs/outputs.md.

#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/method/pipeline.h"

namespace bifurc {

/// Extra facts about the run for result.json (input folder, load time, tool version).
struct RunInfo {
  std::string sweep_dir;
  double load_ms = 0;
  std::string version = "0.1.0";
  std::string score_json;  ///< optional JSON object stored as result.json "score" (detect --truth)
};

/// Writes every output file into `dir` (which must exist).
void WritePipelineOutputs(const std::string& dir, const RecordedSweep& sweep,
                          const PipelineConfig& config, const PipelineResult& result,
                          const RunInfo& info);

/// config.resolved.yaml and the intermediates (detections, tracks, merges, bifurcations CSVs)
/// alone: the scenario runner writes its own result.json.
void WritePipelineIntermediates(const std::string& dir, const RecordedSweep& sweep,
                                const PipelineConfig& config, const PipelineResult& result);

/// result.json's content as JSON (the runner embeds it as "pipeline").
nlohmann::json PipelineResultJsonObject(const RecordedSweep& sweep, const PipelineConfig& config,
                                        const PipelineResult& result, const RunInfo& info);

/// The result.json text alone (tests).
std::string PipelineResultJson(const RecordedSweep& sweep, const PipelineConfig& config,
                               const PipelineResult& result, const RunInfo& info);

}  // namespace bifurc
