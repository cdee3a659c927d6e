#pragma once
/// @file
/// A score as JSON: its metrics (from the metric registry, metrics.h) and the per-truth and
/// per-detection outcomes, the insertion point and range, as result.json has them.

#include <nlohmann/json.hpp>

#include "pipeline/scoring/scoring.h"

namespace bifurc {

/// The score's metrics as result.json has them (every RunMetric of metrics.h that needs no
/// segmentation; NaN is null): RunMetricsJson(score, nullptr).
nlohmann::json ScoreMetricsJson(const Score& score);

/// The full score: metrics plus per-truth and per-detection outcomes.
nlohmann::json ScoreJson(const Score& score, const SweepTruth& truth, const ScoringConfig& config);

}  // namespace bifurc
