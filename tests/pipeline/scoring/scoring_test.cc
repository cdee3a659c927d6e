// Scoring against constructed detections and truth: one-to-one matching, truth the
// sweep did not cover, the insertion range's lumen edge and ends, the truth file.
#include "pipeline/scoring/score_json.h"
#include "pipeline/scoring/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/check.h"

namespace bifurc {
namespace {

Bifurcation At(double x_mm, double y_mm, double z_mm) {
  Bifurcation b;
  b.position_W = Eigen::Vector3d(x_mm, y_mm, z_mm) * 1e-3;
  return b;
}

TrueBifurcation Truth(const std::string& name, double y_mm) {
  return {name, "t", Eigen::Vector3d(0, y_mm * 1e-3, -0.02), Eigen::Vector3d(0, (y_mm - 5) * 1e-3, -0.02)};
}

// A straight range along -y from y = 40 mm (the carina) cranially, 20 to 50 mm, radius 3 mm.
InsertionRange StraightRange() {
  InsertionRange r;
  r.reference = "carina";
  r.requested_m = {0.02, 0.05};
  r.far_m = 0.05;
  for (int k = 20; k <= 50; ++k) r.samples.push_back({k * 1e-3, Eigen::Vector3d(0, (40 - k) * 1e-3, -0.02), 0.003});
  return r;
}

TEST(Scoring, MatchingIsOneToOne) {
  SweepTruth t;
  t.bifurcations = {Truth("target", 40)};
  t.target = "target";
  t.insertion = StraightRange();
  // Two detections near the one truth: the nearer matches, the other is a false positive.
  const Score s = ScoreDetections({At(0, 43, -20), At(0, 41, -20)}, t, nullptr, ScoringConfig{});
  EXPECT_EQ(s.true_positives, 1);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_EQ(s.detections[1].truth, 0);
  EXPECT_EQ(s.detections[0].truth, -1);
  EXPECT_NEAR(s.target_error_mm, 1.0, 1e-9);
  EXPECT_NEAR(s.junction_error_mm, std::hypot(6.0, 0.0), 1e-9);
  EXPECT_FALSE(s.success);
}

TEST(Scoring, HungarianMaximisesMatchesWhereNearestFirstDoesNot) {
  // Truths at y = 0 and 10 mm, detections at 6 and 16 mm, tolerance 7 mm. Nearest first takes
  // (6, b) at 4 mm, and 16 is then 16 mm from a: one match. The Hungarian assignment pairs
  // (6, a) and (16, b), 6 mm each: two.
  SweepTruth t;
  t.target = "a";
  ScoringConfig c;
  t.bifurcations = {Truth("a", 0), Truth("b", 10)};
  c.match_tolerance_mm = 7;
  const std::vector<Bifurcation> found = {At(0, 6, -20), At(0, 16, -20)};
  const Score h = ScoreDetections(found, t, nullptr, c);
  EXPECT_EQ(h.true_positives, 2);
  EXPECT_EQ(h.false_positives, 0);
  c.matching = Matching::kNearestFirst;
  const Score g = ScoreDetections(found, t, nullptr, c);
  EXPECT_EQ(g.true_positives, 1);
  EXPECT_EQ(g.false_positives, 1);
  EXPECT_EQ(g.false_negatives, 1);
}

TEST(Scoring, UncoveredTruthIsNeitherFoundNorMissed) {
  SweepTruth t;
  t.bifurcations = {Truth("target", 40), Truth("far", 200)};
  t.target = "target";
  // Planes every 2 mm from y = 0 to 100 mm, image 40 x 50 mm centred on x = 0 below the skin.
  SweepExtent e;
  for (int k = 0; k <= 50; ++k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_I = x_W, y_I = -z_W (down), z_I = y_W
    X.translation() = Eigen::Vector3d(-0.02, k * 2e-3, 0);
    e.X_WI.push_back(X);
  }
  e.width_m = 0.04;
  e.depth_m = 0.05;
  EXPECT_TRUE(Covers(e, t.bifurcations[0].carina_W));
  EXPECT_FALSE(Covers(e, t.bifurcations[1].carina_W));
  EXPECT_FALSE(Covers(e, Eigen::Vector3d(0.03, 0.04, -0.02)));  // beside the image
  const Score s = ScoreDetections({At(0, 41, -20)}, t, &e, ScoringConfig{});
  EXPECT_EQ(s.false_negatives, 0);
  EXPECT_TRUE(s.success);
  EXPECT_FALSE(s.truth[1].covered);
  // A sweep that covers neither: no detections is a success, the target not covered.
  SweepExtent none = e;
  for (auto& X : none.X_WI) X.translation().y() += 0.3;
  const Score n = ScoreDetections({}, t, &none, ScoringConfig{});
  EXPECT_FALSE(n.target_covered);
  EXPECT_TRUE(n.success);
  EXPECT_EQ(n.false_negatives, 0);
}

TEST(Scoring, InsertionHitAtTheLumenEdgeAndTheRangeEnds) {
  const InsertionRange r = StraightRange();
  // 30 mm cranial of the carina: y = 10 mm; 2.99 mm off the centreline hits, 3.01 misses.
  InsertionScore in = ScoreInsertionPoint(Eigen::Vector3d(0.00299, 0.010, -0.02), r);
  EXPECT_TRUE(in.hit);
  EXPECT_EQ(in.distance_to_range_mm, 0);
  EXPECT_NEAR(in.cranial_distance_mm, 30, 1e-9);
  InsertionScore out = ScoreInsertionPoint(Eigen::Vector3d(0.00301, 0.010, -0.02), r);
  EXPECT_FALSE(out.hit);
  EXPECT_NEAR(out.distance_to_range_mm, 0.01, 1e-6);
  // On the centreline, 19 mm cranial of the carina: before the near end, 1 mm out.
  InsertionScore near = ScoreInsertionPoint(Eigen::Vector3d(0, 0.021, -0.02), r);
  EXPECT_FALSE(near.hit);
  EXPECT_NEAR(near.distance_to_range_mm, 1.0, 1e-6);
  // 52 mm cranial and 4 mm off the axis: 2 mm beyond the far end, 1 mm outside the lumen.
  InsertionScore far = ScoreInsertionPoint(Eigen::Vector3d(0.004, -0.012, -0.02), r);
  EXPECT_FALSE(far.hit);
  EXPECT_NEAR(far.distance_to_range_mm, std::hypot(2.0, 1.0), 1e-6);
  // No safe range: never a hit.
  InsertionRange none = r;
  none.available = false;
  EXPECT_FALSE(ScoreInsertionPoint(Eigen::Vector3d(0, 0.01, -0.02), none).hit);
}

TEST(Scoring, SystemInsertionPointIsTheEarliestDetections) {
  SweepTruth t;
  t.bifurcations = {Truth("target", 40)};
  t.target = "target";
  t.insertion = StraightRange();
  Bifurcation b = At(0, 40, -20);
  b.insertion = InsertionPoint{};
  b.insertion->point.p_W = Eigen::Vector3d(0, 0.015, -0.02);  // 25 mm cranial: in range
  const Score s = ScoreDetections({b}, t, nullptr, ScoringConfig{});
  ASSERT_TRUE(s.insertion.has_value());
  EXPECT_TRUE(s.insertion->hit);
  EXPECT_TRUE(ScoreMetricsJson(s)["insertion_hit"].get<bool>());
  EXPECT_TRUE(ScoreMetricsJson(s)["target_bifurcation_error_mm"].is_number());
  EXPECT_TRUE(ScoreMetricsJson(ScoreDetections({}, t, nullptr, ScoringConfig{}))["target_bifurcation_error_mm"].is_null());
}

// Planes every 2 mm from y = y0 to y1 (mm), image 40 x 50 mm centred on x = 0 below the skin.
SweepExtent PlanesAlongY(int y0_mm, int y1_mm) {
  SweepExtent e;
  for (int y = y0_mm; y <= y1_mm; y += 2) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_I = x_W, y_I = -z_W (down), z_I = y_W
    X.translation() = Eigen::Vector3d(-0.02, y * 1e-3, 0);
    e.X_WI.push_back(X);
  }
  e.width_m = 0.04;
  e.depth_m = 0.05;
  return e;
}

TEST(Scoring, ClipRangeEndsAtTheFirstFailingPointFoundByBisection) {
  // The straight range runs from y = 20 mm (20 mm cranial) to y = -10 mm (50 mm cranial); a
  // plane at y = 3.3 mm cuts it 36.7 mm cranial of the carina (closed form: 40 - 3.3).
  const InsertionRange r = StraightRange();
  const InsertionRange c = ClipRange(r, [](const Eigen::Vector3d& p) { return p.y() >= 0.0033; }, "ligament");
  EXPECT_TRUE(c.available);
  EXPECT_TRUE(c.clipped);
  EXPECT_EQ(c.clipped_by, "ligament");
  EXPECT_NEAR(c.far_m, 0.0367, 1e-9);
  EXPECT_NEAR(c.samples.back().p_W.y(), 0.0033, 1e-9);
  EXPECT_EQ(c.samples.size(), 18u);  // 20..36 mm and the end point
  // Nothing fails: the range is unchanged.
  const InsertionRange same = ClipRange(r, [](const Eigen::Vector3d&) { return true; }, "x");
  EXPECT_FALSE(same.clipped);
  EXPECT_EQ(same.samples.size(), r.samples.size());
  // The near end fails: empty.
  const InsertionRange empty = ClipRange(r, [](const Eigen::Vector3d& p) { return p.y() >= 0.025; }, "sweep");
  EXPECT_FALSE(empty.available);
  EXPECT_TRUE(empty.samples.empty());
}

TEST(Scoring, ScannedRangesAreClippedToTheSweepAndAnEmptyRangeIsItsOwnOutcome) {
  SweepTruth t;
  t.bifurcations = {Truth("target", 40)};
  t.target = "target";
  t.insertion = StraightRange();
  t.insertion.clip = InsertionClip::kScanned;
  Bifurcation b = At(0, 40, -20);
  b.insertion = InsertionPoint{};
  b.insertion->point.p_W = Eigen::Vector3d(0, 0.015, -0.02);  // 25 mm cranial
  // A sweep from y = 6 mm on: the range is 20 to 34 mm cranial, the point inside.
  const SweepExtent from6 = PlanesAlongY(6, 100);
  const Score s = ScoreDetections({b}, t, &from6, ScoringConfig{});
  EXPECT_TRUE(s.insertion_range.clipped);
  EXPECT_EQ(s.insertion_range.clipped_by, "sweep");
  EXPECT_NEAR(s.insertion_range.far_m, 0.034, 1e-6);
  ASSERT_TRUE(s.insertion.has_value());
  EXPECT_TRUE(s.insertion->hit);
  EXPECT_FALSE(ScoreMetricsJson(s)["insertion_range_empty"].get<bool>());
  // A sweep from y = 22 mm on: nothing 20 mm cranial was imaged, the range is empty.
  const SweepExtent from22 = PlanesAlongY(22, 100);
  const Score e = ScoreDetections({b}, t, &from22, ScoringConfig{});
  EXPECT_FALSE(e.insertion_range_available);
  EXPECT_TRUE(ScoreMetricsJson(e)["insertion_range_empty"].get<bool>());
  EXPECT_FALSE(ScoreMetricsJson(e)["insertion_hit"].get<bool>());
  EXPECT_TRUE(ScoreJson(e, t, ScoringConfig{})["insertion_range"]["empty"].get<bool>());
  // The same truth clipped at the vessel end only is not cut by the sweep.
  t.insertion.clip = InsertionClip::kVesselEnd;
  EXPECT_TRUE(ScoreDetections({b}, t, &from22, ScoringConfig{}).insertion_range_available);
}

TEST(Scoring, LabelNoiseHasTheConfiguredSpreadAlongAndAcrossTheSweep) {
  // One target and another bifurcation per truth, 4000 seeds.
  SweepTruth t;
  t.bifurcations = {Truth("target", 40), Truth("other", 60)};
  t.target = "target";
  t.insertion = StraightRange();
  t.insertion_from_junction = StraightRange();
  t.insertion_from_junction.reference = "junction";
  const Eigen::Vector3d d = Eigen::Vector3d(0, 3, 4).normalized();  // a tilted sweep direction
  ScoringConfig c;
  EXPECT_EQ((WithLabelNoise(t, d, c, 5).bifurcations[0].carina_W - t.bifurcations[0].carina_W).norm(), 0.0);
  c.label_along_sweep_sd_mm = 3;
  c.label_in_plane_sd_mm = 1;
  double along2 = 0, across2 = 0, mean_along = 0;
  const int seeds = 4000;
  for (int seed = 0; seed < seeds; ++seed) {
    const SweepTruth n = WithLabelNoise(t, d, c, seed);
    EXPECT_FALSE(n.bifurcations[1].labelled);  // only the target is labelled
    ASSERT_TRUE(n.bifurcations[0].labelled);
    EXPECT_EQ(n.bifurcations[0].carina_W, t.bifurcations[0].carina_W);  // matching stays exact
    const Eigen::Vector3d o = (n.bifurcations[0].label_W - t.bifurcations[0].carina_W) * 1e3;
    const double along = o.dot(d);
    mean_along += along;
    along2 += along * along;
    across2 += (o - along * d).squaredNorm() / 2;  // two in-plane axes
  }
  const double m = seeds;
  // Standard errors over 4000 draws: mean 0.05 mm, sd about 1.1 %.
  EXPECT_NEAR(mean_along / m, 0.0, 0.2);
  EXPECT_NEAR(std::sqrt(along2 / m), 3.0, 0.15);
  EXPECT_NEAR(std::sqrt(across2 / m), 1.0, 0.05);
  // Deterministic in the seed, different across seeds.
  EXPECT_EQ(WithLabelNoise(t, d, c, 5).bifurcations[0].label_W, WithLabelNoise(t, d, c, 5).bifurcations[0].label_W);
  EXPECT_NE(WithLabelNoise(t, d, c, 6).bifurcations[0].label_W, WithLabelNoise(t, d, c, 5).bifurcations[0].label_W);
  // Errors go to the label, matching to the carina: a detection on the carina has the label's
  // offset as its error and is still the target's.
  const SweepTruth n = WithLabelNoise(t, d, c, 9);
  Bifurcation on = At(0, 40, -20);
  const Score sc = ScoreDetections({on}, n, nullptr, ScoringConfig{});
  EXPECT_TRUE(sc.target_found);
  EXPECT_NEAR(sc.target_error_mm, (n.bifurcations[0].label_W - n.bifurcations[0].carina_W).norm() * 1e3, 1e-9);
  // And the label survives the file.
  const SweepTruth back = ParseTruth(TruthToJson(n).dump(), "gt.json");
  EXPECT_TRUE(back.bifurcations[0].labelled);
  EXPECT_LT((back.bifurcations[0].label_W - n.bifurcations[0].label_W).norm(), 1e-12);
}

TEST(Truth, JsonRoundTripAndStrictErrors) {
  SweepTruth t;
  t.bifurcations = {Truth("target", 40), Truth("other", 60)};
  t.target = "target";
  t.insertion = StraightRange();
  t.insertion_from_junction = StraightRange();
  t.insertion_from_junction.reference = "junction";
  t.insertion_from_junction.clipped = true;
  t.insertion_from_junction.clipped_by = "ligament";
  t.insertion_from_junction.clip = InsertionClip::kLigament;
  t.insertion.clip = InsertionClip::kScanned;
  const SweepTruth back = ParseTruth(TruthToJson(t).dump(), "gt.json");
  EXPECT_EQ(back.insertion.clip, InsertionClip::kScanned);
  EXPECT_EQ(back.insertion_from_junction.clip, InsertionClip::kLigament);
  EXPECT_EQ(back.insertion_from_junction.clipped_by, "ligament");
  ASSERT_EQ(back.bifurcations.size(), 2u);
  EXPECT_LT((back.bifurcations[1].carina_W - t.bifurcations[1].carina_W).norm(), 1e-12);
  EXPECT_EQ(back.target, "target");
  EXPECT_EQ(back.insertion.samples.size(), 31u);
  EXPECT_TRUE(back.insertion_from_junction.clipped);
  auto error = [](const std::string& text) {
    try {
      ParseTruth(text, "gt.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("{").rfind("gt.json: invalid JSON: ", 0), 0u);
  EXPECT_EQ(error("{\"bifurcations\": 3}").rfind("gt.json: bifurcations: missing", 0), 0u);
  EXPECT_EQ(error("{\"bifurcations\": [{\"carina_mm\": [0, 0, \"x\"], \"junction_mm\": [0, 0, 0]}]}"),
            "gt.json: bifurcations[0].carina_mm[2]: must be a number (got \"x\")");
  EXPECT_EQ(error("{\"bifurcations\": [{\"carina_mm\": [0, 0, 0]}]}"),
            "gt.json: bifurcations[0].junction_mm: missing (expected a list of 3 numbers, mm)");
  EXPECT_EQ(error("{\"bifurcations\": [{\"name\": \"a\", \"carina_mm\": [0, 0, 0], \"junction_mm\": [0, 0, 0]}], "
                  "\"target\": \"b\"}"),
            "gt.json: target: names no bifurcation of the file (got b)");
  EXPECT_EQ(error("{\"bifurcations\": [], \"insertion\": {\"range_mm\": [50, 20], \"samples\": []}}"),
            "gt.json: insertion.range_mm: must satisfy 0 <= near < far (got [50,20])");
  EXPECT_EQ(error("{\"bifurcations\": [], \"insertion\": {\"range_mm\": [20, 50], \"clip\": \"knee\", \"samples\": []}}"),
            "gt.json: insertion.clip: must be ligament, vessel_end or scanned (got knee)");
}

}  // namespace
}  // namespace bifurc
