#include "pipeline/scoring/score_json.h"

#include <cmath>

#include "pipeline/core/small_helpers.h"

#include "pipeline/scoring/metrics.h"

namespace bifurc {

namespace {
using json = nlohmann::json;

using internal::NumberOrNull;

json InsertionJson(const std::optional<InsertionScore>& s) {
  if (!s) return nullptr;
  return {{"available", s->available},
          {"hit", s->hit},
          {"distance_to_range_mm", NumberOrNull(s->distance_to_range_mm)},
          {"distance_to_centreline_mm", NumberOrNull(s->distance_to_centreline_mm)},
          {"lumen_radius_mm", NumberOrNull(s->lumen_radius_mm)},
          {"cranial_distance_mm", NumberOrNull(s->cranial_distance_mm)}};
}

}  // namespace

json ScoreMetricsJson(const Score& s) { return RunMetricsJson(s, nullptr); }

json ScoreJson(const Score& s, const SweepTruth& truth, const ScoringConfig& config) {
  json j;
  j["match_tolerance_mm"] = config.match_tolerance_mm;
  j["metrics"] = ScoreMetricsJson(s);
  j["truth"] = json::array();
  for (const TruthOutcome& o : s.truth)
    j["truth"].push_back({{"name", o.name}, {"target", o.target}, {"covered", o.covered},
                          {"detection", o.detection >= 0 ? json(o.detection) : json(nullptr)}});
  j["detections"] = json::array();
  for (size_t i = 0; i < s.detections.size(); ++i) {
    const DetectionOutcome& d = s.detections[i];
    j["detections"].push_back(
        {{"index", i},
         {"truth", d.truth >= 0 ? json(truth.bifurcations[d.truth].name) : json(nullptr)},
         {"false_positive", d.truth < 0},
         {"error_to_carina_mm", NumberOrNull(d.error_to_carina_mm)},
         {"error_to_junction_mm", NumberOrNull(d.error_to_junction_mm)},
         {"insertion", InsertionJson(d.insertion)}});
  }
  j["insertion_point"] = InsertionJson(s.insertion);
  j["insertion_point_vs_junction_range"] = InsertionJson(s.insertion_vs_junction_range);
  const InsertionRange& r = s.insertion_range;
  j["insertion_range"] = {{"reference", r.reference},
                          {"vessel", r.vessel},
                          {"clip", EnumName(r.clip)},
                          {"available", r.available},
                          {"empty", !r.available},
                          {"clipped", r.clipped},
                          {"clipped_by", r.clipped ? json(r.clipped_by) : json(nullptr)},
                          {"requested_mm", {r.requested_m[0] * 1e3, r.requested_m[1] * 1e3}},
                          {"range_mm", r.available ? json{r.requested_m[0] * 1e3, r.far_m * 1e3} : json(nullptr)}};
  return j;
}

}  // namespace bifurc
