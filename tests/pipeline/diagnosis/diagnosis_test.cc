// The diagnosis on constructed cases whose cause is known by construction (issue 43): analytic
// tube sweeps of a Y (CFA -> SFA + PFA, each its own label) with exact labels, each case
// changing one thing that must make exactly its cause.
#include "pipeline/diagnosis/diagnosis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

constexpr int kCfa = 1, kSfa = 2, kPfa = 3, kVein = 4;

VesselCatalogue Catalogue() {
  return VesselCatalogueFromLabels(nlohmann::json::parse(R"([
    {"id": 1, "name": "CFA", "kind": "vessel", "tree": "arterial", "vessel_kind": "artery"},
    {"id": 2, "name": "SFA", "kind": "vessel", "tree": "arterial", "vessel_kind": "artery"},
    {"id": 3, "name": "PFA", "kind": "vessel", "tree": "arterial", "vessel_kind": "artery"},
    {"id": 4, "name": "FV", "kind": "vessel", "tree": "venous", "vessel_kind": "vein"},
    {"id": 9, "name": "skin", "kind": "layer"}])"));
}

// A Y whose children have their own labels (MakeY gives both the same).
std::vector<Tube> LabelledY(const YSpec& y) {
  std::vector<Tube> tubes = MakeY(y, kCfa, kSfa);
  tubes[2].label = kPfa;
  return tubes;
}

// One constructed run: the sweep, exact labels, masks (0/255), and what the method and the
// score made of it.
struct Case {
  AnalyticSweep sweep;
  std::vector<cv::Mat> labels, masks;
  PipelineConfig config;
  ScoringConfig scoring;
  SweepTruth truth;
  std::vector<ErosionTree> trees;
  PipelineResult pipeline;
  Score score;
  SweepExtent extent;
  std::function<std::string(int, double, double)> structure_at;

  Case(const std::vector<Tube>& tubes, const AnalyticSweepSpec& spec, const YSpec& y) {
    sweep = MakeAnalyticSweep(tubes, spec);
    AnalyticSweepSpec full = spec;
    full.empty_frames.clear();
    for (const cv::Mat& m : MakeAnalyticSweep(tubes, full).masks) labels.push_back(m.clone());
    for (const cv::Mat& m : sweep.masks) masks.push_back(Binary(m));
    const YGeometry g = YGroundTruth(y);
    truth.bifurcations.push_back({"femoral_bifurcation", "arterial", g.carina_W, g.junction_W});
    truth.target = "femoral_bifurcation";
    extent.X_WI = sweep.X_WI;
    extent.width_m = (spec.width_px - 1) * spec.aperture_mm * 1e-3 / spec.width_px;
    extent.depth_m = (spec.height_px - 1) * spec.depth_mm * 1e-3 / spec.height_px;
  }
  static cv::Mat Binary(const cv::Mat& m) {
    cv::Mat b = m != 0;
    return b;
  }
  // The method and the score.
  void Run() {
    trees = BuildErosionTrees(sweep.sweep, masks, config);
    pipeline = RunPipelineOnDetections(sweep.sweep, DetectAllFrames(trees, config), config);
    Rescore();
  }
  void Rescore() { score = ScoreDetections(pipeline.bifurcations.bifurcations, truth, &extent, scoring); }
  DiagnosisInput Input() const {
    DiagnosisInput in;
    in.sweep = &sweep.sweep;
    in.X_WI = sweep.X_WI;
    in.labels = &labels;
    in.masks = &masks;
    in.trees = &trees;
    in.pipeline = &pipeline;
    in.truth = &truth;
    in.score = &score;
    in.extent = &extent;
    in.config = config;
    in.scoring = scoring;
    in.catalogue = Catalogue();
    in.truth_vessels = {{kCfa, {kSfa, kPfa}}};
    in.structure_at = structure_at;
    return in;
  }
  Diagnosis Diagnose() const { return bifurc::Diagnose(Input()); }
  // Frames whose image plane lies within `mm` of the carina.
  std::vector<int> FramesNearCarina(double mm) const {
    std::vector<int> out;
    for (size_t k = 0; k < sweep.X_WI.size(); ++k)
      if (std::abs((sweep.X_WI[k].inverse() * truth.bifurcations[0].carina_W).z()) * 1e3 <= mm)
        out.push_back(static_cast<int>(k));
    return out;
  }
};

AnalyticSweepSpec Spec() {
  AnalyticSweepSpec s;
  s.frames = 90;
  return s;
}

int Count(const std::map<std::string, int>& m, const std::string& k) { return m.count(k) ? m.at(k) : 0; }

TEST(Diagnosis, AFoundTargetGetsTheTrailOfItsErrorAndEveryTrackItsVessel) {
  const YSpec y;
  Case c(LabelledY(y), Spec(), y);
  c.Run();
  ASSERT_TRUE(c.score.target_found);
  const Diagnosis d = c.Diagnose();
  ASSERT_TRUE(d.diagnosed);
  EXPECT_EQ(d.target.stage, "found");
  EXPECT_TRUE(d.causes.target.empty());
  EXPECT_TRUE(d.false_positives.empty());
  // The parts are projections on the error vector: they sum to the error.
  ASSERT_TRUE(d.target.error.has_value());
  const ErrorParts& e = *d.target.error;
  EXPECT_NEAR(e.pair_time_mm + e.segmentation_mm + e.erosion_mm + e.track_fit_mm + e.pose_mm + e.label_mm,
              c.score.target_error_mm, 1e-6);
  // Exact masks: the segmented lumen is the true one; the planes are the reported ones.
  EXPECT_NEAR(e.segmentation_mm, 0, 1e-9);
  EXPECT_NEAR(e.pose_mm, 0, 1e-6);
  // Every detection's vessel is the label under its centre (an independent reading).
  for (size_t k = 0; k < c.pipeline.detections.size(); ++k)
    for (size_t i = 0; i < c.pipeline.detections[k].detections.size(); ++i) {
      const Detection& det = c.pipeline.detections[k].detections[i];
      const int under = c.labels[k].at<uint16_t>(static_cast<int>(std::lround(det.v_px)), static_cast<int>(std::lround(det.u_px)));
      const Attribution& a = d.frames[k].OfDetection(static_cast<int>(i));
      if (a.share() > 0.9) EXPECT_EQ(a.vessel(), under) << "frame " << k << " detection " << i;
    }
  // The branch that starts a track of its own is one of the children; the first track carries the CFA.
  ASSERT_FALSE(d.tracking_tracks.empty());
  EXPECT_EQ(d.tracking_tracks[0].of.vessels[0].vessel, kCfa);
  bool child_track = false;
  for (const TrackAttribution& t : d.tracking_tracks)
    child_track = child_track || (t.of.vessel() == kSfa || t.of.vessel() == kPfa);
  EXPECT_TRUE(child_track);
}

TEST(Diagnosis, ABranchRemovedFromTheMasksNearTheCarinaIsLostAtSegmentation) {
  const YSpec y;
  Case c(LabelledY(y), Spec(), y);
  for (int k : c.FramesNearCarina(25)) c.masks[k].setTo(0, c.labels[k] == kPfa);
  c.Run();
  ASSERT_FALSE(c.score.target_found);
  const Diagnosis d = c.Diagnose();
  EXPECT_EQ(d.target.stage, "segmentation") << d.target.why;
  EXPECT_EQ(d.causes.target, "segmentation");
  ASSERT_FALSE(d.target.frames.empty());
  for (const TrailFrame& f : d.target.frames) {
    EXPECT_EQ(f.lost_at, "segmentation");
    EXPECT_EQ(f.branches[1].state, "missing");
    EXPECT_EQ(f.branches[1].coverage, 0);
    EXPECT_EQ(f.branches[0].state, "detected");
  }
}

TEST(Diagnosis, AThinBranchThatErodesAwayIsLostAtErosionAndKeepLastFindsIt) {
  // The PFA as a flat band (1 mm thick, 7 mm wide: an oblique branch seen as a sliver): gone
  // after two erosion steps while its MEC radius is still far above delta_s.
  const YSpec y;
  std::vector<Tube> tubes = LabelledY(y);
  tubes[2].radius_depth_m = 0.4e-3;
  tubes[2].radius_lateral_m = 3.0e-3;
  tubes[2].lateral_W = Eigen::Vector3d(std::cos(y.half_angle_deg * M_PI / 180), -std::sin(y.half_angle_deg * M_PI / 180), 0);
  Case c(tubes, Spec(), y);
  c.Run();
  ASSERT_FALSE(c.score.target_found);
  const Diagnosis d = c.Diagnose();
  EXPECT_EQ(d.target.stage, "erosion") << d.target.why;
  bool eroded_away = false;
  for (const TrailFrame& f : d.target.frames) {
    if (f.lost_at.empty()) continue;
    EXPECT_EQ(f.lost_at, "erosion");
    eroded_away = eroded_away || f.branches[1].state == "eroded_away";
    EXPECT_GT(f.branches[1].coverage, 0.99);  // exact masks: every pixel is there
  }
  EXPECT_TRUE(eroded_away);
  // Running the detection again with keep_last finds it.
  bool fixed = false;
  for (const Probe& p : d.target.fixes)
    if (p.key == "pipeline.erosion_vanishing" && p.value == "keep_last") fixed = p.target_found;
  EXPECT_TRUE(fixed);
  // And so does the pipeline itself with keep_last (an independent run, not a probe).
  c.config.erosion_vanishing = ErosionVanishing::kKeepLast;
  c.Run();
  EXPECT_TRUE(c.score.target_found);
}

TEST(Diagnosis, FramesDroppedSoThatABranchTrackIsTooShortAreLostAtTracking) {
  const YSpec y;
  Case probe(LabelledY(y), Spec(), y);
  // The first frame past the carina, and every frame three after it dropped.
  int first = -1;
  for (size_t k = 0; k < probe.sweep.X_WI.size() && first < 0; ++k)
    if ((probe.sweep.X_WI[k].inverse() * probe.truth.bifurcations[0].carina_W).z() < 0) first = static_cast<int>(k);
  ASSERT_GT(first, 0);
  AnalyticSweepSpec spec = Spec();
  for (int k = first + 3; k < spec.frames; ++k) spec.empty_frames.push_back(k);
  Case c(LabelledY(y), spec, y);
  c.Run();
  ASSERT_FALSE(c.score.target_found);
  const Diagnosis d = c.Diagnose();
  EXPECT_EQ(d.target.stage, "tracking") << d.target.why;
  // Its fix: min_track_points down to the branch track's length finds it.
  bool fixed = false;
  for (const Probe& p : d.target.fixes) fixed = fixed || (p.key == "pipeline.min_track_points" && p.target_found);
  EXPECT_TRUE(fixed);
}

TEST(Diagnosis, AnOpenVeinBesideTheArteryWithinDeltaBdIsAnArteryVeinFalsePositive) {
  // A vein 7 mm below the CFA, appearing in the sweep's 10th frame: its track starts beside the
  // artery (a branch start to the rule), 7 mm < delta_bd_mm 10.
  const YSpec y;
  std::vector<Tube> tubes = LabelledY(y);
  tubes.push_back(MakeStraightTube(0, y.depth_mm + 7, 3, 3, 15, 200, kVein));
  Case c(tubes, Spec(), y);
  c.Run();
  ASSERT_GE(c.score.false_positives, 1);
  const Diagnosis d = c.Diagnose();
  ASSERT_EQ(d.false_positives.size(), static_cast<size_t>(c.score.false_positives));
  EXPECT_EQ(Count(d.causes.false_positives, "artery_vein"), c.score.false_positives);
  const FalsePositiveDiagnosis& f = d.false_positives[0];
  EXPECT_EQ(f.cause, "artery_vein") << f.why;
  EXPECT_NEAR(f.distance_mm, 7, 1.0);
  // The smallest change that removes it: delta_bd_mm just below the pair's distance, verified
  // by an independent run of the bifurcation stage.
  ASSERT_GE(f.smallest, 0);
  const Probe& p = f.changes[f.smallest];
  EXPECT_EQ(p.key, "pipeline.delta_bd_mm");
  EXPECT_LE(std::stod(p.value), f.distance_mm);
  EXPECT_GT(std::stod(p.value), f.distance_mm - 0.02);
  PipelineConfig k = c.config;
  k.delta_bd_mm = std::stod(p.value);
  const BifurcationResult r = FindBifurcations(c.pipeline.merging.merged, k);
  const Score s = ScoreDetections(r.bifurcations, c.truth, &c.extent, c.scoring);
  EXPECT_LT(s.false_positives, c.score.false_positives);
}

TEST(Diagnosis, ASpuriousBlobBesideTheArteryIsASpuriousFalsePositiveOrALookalike) {
  const YSpec y;
  Case c(LabelledY(y), Spec(), y);
  // A blob in the masks only (no vessel in the labels), 8 mm lateral of the CFA, frames 10-24.
  const double sx = 38.0 / 256, sy = 50.0 / 256;
  const cv::Point centre(static_cast<int>((19 + 8) / sx), static_cast<int>(y.depth_mm / sy));
  for (int k = 10; k < 25; ++k) cv::circle(c.masks[k], centre, 14, cv::Scalar(255), cv::FILLED);
  c.Run();
  ASSERT_GE(c.score.false_positives, 1);
  Diagnosis d = c.Diagnose();
  EXPECT_EQ(d.false_positives[0].cause, "spurious") << d.false_positives[0].why;
  EXPECT_EQ(Count(d.causes.false_positives, "spurious"), c.score.false_positives);
  // The same blob on a structure the frame knows (a lymph node): a look-alike.
  c.structure_at = [&](int k, double u, double v) {
    return k >= 10 && k < 25 && std::hypot(u - centre.x, v - centre.y) <= 14 ? std::string("lymph node") : std::string();
  };
  d = c.Diagnose();
  EXPECT_EQ(d.false_positives[0].cause, "lookalike");
  EXPECT_EQ(d.false_positives[0].structure, "lymph node");
}

TEST(Diagnosis, ADetectionMovedPastTheMatchToleranceIsLostAtMatching) {
  const YSpec y;
  Case c(LabelledY(y), Spec(), y);
  c.Run();
  ASSERT_EQ(c.pipeline.bifurcations.bifurcations.size(), 1u);
  c.pipeline.bifurcations.bifurcations[0].position_W += Eigen::Vector3d(0, 0, -0.025);  // 25 mm deeper
  c.Rescore();
  ASSERT_FALSE(c.score.target_found);
  const Diagnosis d = c.Diagnose();
  EXPECT_EQ(d.target.stage, "matching") << d.target.why;
  EXPECT_EQ(d.target.bifurcation, 0);
  ASSERT_EQ(d.false_positives.size(), 1u);
  EXPECT_EQ(d.false_positives[0].cause, "duplicate");
}

TEST(Diagnosis, AnOutsideMethodIsJudgedOnlyAtTheMatching) {
  const YSpec y;
  Case c(LabelledY(y), Spec(), y);
  c.pipeline = PipelineResult{};
  c.pipeline.detections.resize(c.masks.size());
  Bifurcation b;
  b.position_W = c.truth.bifurcations[0].carina_W + Eigen::Vector3d(0.05, 0, 0);  // 50 mm off
  c.pipeline.bifurcations.bifurcations = {b};
  c.Rescore();
  DiagnosisInput in = c.Input();
  in.method_stages = false;
  in.trees = nullptr;
  const Diagnosis d = Diagnose(in);
  EXPECT_EQ(d.target.stage, "method") << d.target.why;
  ASSERT_EQ(d.false_positives.size(), 1u);
  EXPECT_EQ(d.false_positives[0].cause, "spurious");  // nothing within 3 mm of it
}

TEST(Attribution, RegionsPiecesAndVesselsOfAConstructedFrame) {
  // Two discs (labels 1 and 2) that the mask joins with a bridge, a thin band of label 1 far
  // away, a spurious blob: every count below is computed by hand from the drawing.
  cv::Mat labels = cv::Mat::zeros(120, 200, CV_16UC1);
  cv::circle(labels, {40, 60}, 12, cv::Scalar(1), cv::FILLED);
  cv::circle(labels, {75, 60}, 12, cv::Scalar(2), cv::FILLED);
  cv::rectangle(labels, cv::Rect(120, 20, 60, 3), cv::Scalar(3), cv::FILLED);  // 3 px thick band
  cv::Mat mask = labels != 0;
  cv::rectangle(mask, cv::Rect(50, 58, 16, 5), cv::Scalar(255), cv::FILLED);  // the bridge
  cv::circle(mask, {150, 90}, 8, cv::Scalar(255), cv::FILLED);               // spurious
  PipelineConfig cfg;
  const ErosionTree tree = ErosionTree::Build(mask, cfg);
  const FrameDetections dets = DetectVessels(tree, cfg);
  const FrameAttribution f = AttributeFrame(labels, mask, &tree, dets, cfg);
  ASSERT_EQ(f.regions.size(), 3u);
  const VesselInFrame* v1 = f.Vessel(1);
  const VesselInFrame* v2 = f.Vessel(2);
  ASSERT_TRUE(v1 && v2);
  EXPECT_EQ(v1->true_pixels, cv::countNonZero(labels == 1));
  EXPECT_EQ(v1->covered, v1->true_pixels);
  EXPECT_EQ(v1->region, v2->region);                    // the mask joins them
  EXPECT_NE(v1->exact_component, v2->exact_component);  // the exact mask does not
  // The joined region's IoU with vessel 1: its pixels of 1 over the union.
  const int region_px = f.regions[v1->region].of.pixels;
  cv::Mat fill = mask.clone();
  EXPECT_EQ(region_px, cv::floodFill(fill, {40, 60}, cv::Scalar(128), nullptr, 0, 0, 8));
  EXPECT_NEAR(v1->region_iou, double(v1->true_pixels) / region_px, 1e-12);
  // The spurious blob's region is none.
  bool none = false;
  for (const RegionAttribution& r : f.regions) none = none || (r.of.vessel() == 0 && r.of.share() == 1.0);
  EXPECT_TRUE(none);
  // The band erodes away (drop): a vanished piece of vessel 3, and no detection of it.
  bool vanished = false;
  for (const PieceAttribution& p : f.pieces) {
    if (p.fate == PieceFate::kVanished) vanished = vanished || p.of.vessel() == 3;
    if (p.fate == PieceFate::kDetected) EXPECT_NE(p.of.vessel(), 3);
  }
  EXPECT_TRUE(vanished);
  EXPECT_EQ(f.detection_piece.size(), dets.detections.size());
}

}  // namespace
}  // namespace bifurc
