// The needle plan (pipeline/needle/needle_plan.h) and its outcome
// (pipeline/scoring/needle_outcome.h) on analytic tubes (sim/analytic_tubes.h), where the
// geometry is known in closed form: a Y (CFA dividing into SFA and PFA, known carina) and a vein.
// The tubes are traced here by bisection on their inside test, independently of the phantom's
// meshes; the site images are the tubes rasterised at the plan's poses.
#include "pipeline/needle/needle_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pipeline/core/check.h"
#include "pipeline/scoring/needle_outcome.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

constexpr double kMm = 1e-3;

// A lumen of the scene: tubes forming one lumen (a tree), each tube's vessel name by label.
struct TubeTree {
  std::vector<Tube> tubes;
  std::map<int, std::string> names;
  bool artery = true;
};

struct TubeScene {
  std::vector<TubeTree> trees;

  // The tube of tree t holding p (its label), 0 outside.
  int LabelIn(size_t t, const Eigen::Vector3d& p) const {
    for (const Tube& tube : trees[t].tubes)
      if (tube.Contains(p)) return tube.label;
    return 0;
  }
  cv::Mat Mask(const Eigen::Isometry3d& X_WI, const SiteImageGrid& g) const {
    cv::Mat m = cv::Mat::zeros(g.height_px, g.width_px, CV_8UC1);
    for (int v = 0; v < g.height_px; ++v)
      for (int u = 0; u < g.width_px; ++u) {
        const Eigen::Vector3d p = X_WI * Eigen::Vector3d(u * g.pixel_x_m, v * g.pixel_y_m, 0);
        for (size_t t = 0; t < trees.size(); ++t)
          if (LabelIn(t, p)) m.at<uint8_t>(v, u) = 255;
      }
    return m;
  }
  // Every entering and leaving crossing of the needle's axis within max_s, by bisection.
  std::vector<NeedleCrossing> Trace(const Eigen::Vector3d& e, const Eigen::Vector3d& d, double max_s) const {
    std::vector<NeedleCrossing> out;
    const double step = 0.02 * kMm;
    for (size_t t = 0; t < trees.size(); ++t) {
      bool inside = LabelIn(t, e) != 0;
      for (double s = step; s <= max_s; s += step) {
        const bool now = LabelIn(t, e + s * d) != 0;
        if (now == inside) continue;
        double lo = s - step, hi = s;
        for (int i = 0; i < 40; ++i) {
          const double mid = 0.5 * (lo + hi);
          ((LabelIn(t, e + mid * d) != 0) == inside ? lo : hi) = mid;
        }
        NeedleCrossing c;
        c.s_m = 0.5 * (lo + hi);
        c.p_W = e + c.s_m * d;
        c.tree = static_cast<int>(t);
        c.entering = now;
        c.vessel_id = LabelIn(t, e + (now ? hi + 1e-7 : lo - 1e-7) * d);
        c.vessel = trees[t].names.at(c.vessel_id);
        c.artery = trees[t].artery;
        out.push_back(c);
        inside = now;
      }
    }
    std::sort(out.begin(), out.end(), [](const NeedleCrossing& a, const NeedleCrossing& b) { return a.s_m < b.s_m; });
    return out;
  }
};

// The Y of sim/analytic_tubes.h: CFA (1) along +y (caudal) to the junction, SFA (2) and PFA (3).
YSpec Y() {
  YSpec y;
  y.depth_mm = 20;
  y.junction_y_mm = 60;
  y.parent_radius_mm = 3.5;
  y.child_radius_mm = 2.6;
  y.half_angle_deg = 30;
  y.start_y_mm = -40;
  y.end_y_mm = 160;
  return y;
}

TubeScene Scene(bool with_vein, double vein_x_mm = 0, double vein_depth_mm = 10) {
  TubeScene s;
  TubeTree arteries;
  arteries.tubes = MakeY(Y(), 1, 2);
  arteries.tubes[2].label = 3;
  arteries.names = {{1, "CFA"}, {2, "SFA"}, {3, "PFA"}};
  s.trees.push_back(arteries);
  if (with_vein) {
    TubeTree vein;
    vein.tubes = {MakeStraightTube(vein_x_mm, vein_depth_mm, 4, 3, -40, 160, 4)};
    vein.names = {{4, "CFV"}};
    vein.artery = false;
    s.trees.push_back(vein);
  }
  return s;
}

NeedleTruth Truth(double cranial_limit_mm = 50) {
  const YSpec y = Y();
  const YGeometry g = YGroundTruth(y);
  NeedleTruth t;
  t.parent = {"CFA", {Eigen::Vector3d(0, y.start_y_mm * kMm, -y.depth_mm * kMm), g.carina_W}};
  t.carina_W = g.carina_W;
  t.carina_arc_m = g.carina_W.y() - y.start_y_mm * kMm;
  const double a = y.half_angle_deg * M_PI / 180;
  for (int side : {-1, 1})
    t.branches.push_back({side < 0 ? "SFA" : "PFA",
                          {g.junction_W, g.junction_W + 0.1 * Eigen::Vector3d(side * std::sin(a), std::cos(a), 0)}});
  t.cranial_limit_m = cranial_limit_mm * kMm;
  t.cranial_limit = "ligament";
  return t;
}

SiteImageGrid Grid() {
  SiteImageGrid g;
  g.width_px = 256;
  g.height_px = 256;
  g.pixel_x_m = 38.0 / 256 * kMm;
  g.pixel_y_m = 50.0 / 256 * kMm;
  return g;
}

// A transverse sweep along +y over the Y (the analytic sweep's poses) and a bifurcation whose
// insertion point is on the parent's axis at y = insertion_y_mm.
NeedlePlanInput Input(const TubeScene& scene, double insertion_y_mm, double insertion_x_mm = 0) {
  AnalyticSweepSpec spec;
  spec.frames = 150;
  spec.start_y_mm = -30;
  NeedlePlanInput in;
  in.X_WI_sweep = MakeAnalyticSweep({MakeStraightTube(0, 20, 3, 3, -40, 160, 1)}, spec).X_WI;
  in.grid = Grid();
  in.caudal_W = Eigen::Vector3d::UnitY();
  Bifurcation b;
  b.position_W = YGroundTruth(Y()).carina_W;
  b.pair_count = 3;
  InsertionPoint ip;
  ip.point.p_W = Eigen::Vector3d(insertion_x_mm, insertion_y_mm, -20) * kMm;
  b.insertion = ip;
  in.bifurcations = {b};
  in.site_image = [&scene, g = in.grid](const Eigen::Isometry3d& X_WI) { return scene.Mask(X_WI, g); };
  return in;
}

NeedleOutcome Execute(const TubeScene& scene, const NeedlePlan& plan, const NeedleTruth& truth,
                      const NeedleConfig& c, double extra_advance_mm = 0) {
  const double advance = plan.advance_m + extra_advance_mm * kMm;
  const std::vector<NeedleCrossing> crossings = scene.Trace(plan.entry_W, plan.direction_W, advance + 0.03);
  return ClassifyNeedle(plan.entry_W, plan.direction_W, advance, crossings, truth,
                        {c.artery_tenting_mm * kMm, c.vein_tenting_mm * kMm});
}

TEST(NeedlePlan, ARetrogradeNeedleEntersTheCfaWhereTheClosedFormSays) {
  const TubeScene scene = Scene(false);
  NeedleConfig c;
  const NeedlePlan plan = PlanNeedle(Input(scene, 35), c);
  ASSERT_TRUE(plan.sent) << plan.not_sent;
  // The target is the artery's centre, the needle comes from caudal (+y) at 45 deg.
  EXPECT_NEAR(plan.target_W.x(), 0, 0.05 * kMm);
  EXPECT_NEAR(plan.target_W.z(), -20 * kMm, 0.1 * kMm);
  EXPECT_NEAR(plan.direction_W.dot(Eigen::Vector3d(0, -1, -1).normalized()), 1, 1e-9);
  EXPECT_NEAR(plan.entry_W.z(), 0, 1e-9);
  EXPECT_NEAR(plan.entry_W.y() - plan.target_W.y(), -plan.target_W.z(), 1e-9);  // 45 deg: as far caudal as deep
  const NeedleOutcome o = Execute(scene, plan, Truth(), c);
  EXPECT_TRUE(o.cannulation_success);
  EXPECT_EQ(o.lumens_entered, std::vector<std::string>{"CFA"});
  EXPECT_TRUE(o.tip_in_lumen);
  EXPECT_FALSE(o.vein_crossed || o.back_wall_crossed || o.low_stick || o.high_stick || o.needle_miss);
  // A line through the axis at 45 deg meets the wall of a tube of radius r where y is r caudal
  // of the target: the puncture lies (carina - target - r) cranial of the carina.
  const double r = Y().parent_radius_mm * kMm;
  const double expected = YGroundTruth(Y()).carina_W.y() - (plan.target_W.y() + r);
  EXPECT_NEAR(o.puncture_to_carina_m, expected, 0.1 * kMm);
  EXPECT_NEAR(o.puncture_W.y(), plan.target_W.y() + r, 0.1 * kMm);
  EXPECT_NEAR(o.puncture_to_cranial_limit_m, expected - 50 * kMm, 0.1 * kMm);
}

TEST(NeedlePlan, ANeedleThroughTheVeinOnItsPathCrossesIt) {
  // A vein above the artery, caudal of the site, where the needle's line must pass through it:
  // at 45 deg the line through T (y_t, -20 mm) is at depth 10 mm where y = y_t + 10 mm.
  const TubeScene plain = Scene(false);
  NeedleConfig c;
  const NeedlePlan plan = PlanNeedle(Input(plain, 35), c);
  ASSERT_TRUE(plan.sent);
  TubeScene scene = Scene(false);
  TubeTree vein;
  const double y_v = plan.target_W.y() / kMm + 10;
  vein.tubes = {MakeStraightTube(0, 10, 6, 2.5, y_v - 3, y_v + 3, 4)};  // a short transverse stretch
  vein.tubes[0].a_W = Eigen::Vector3d(-15, y_v, -10) * kMm;            // across the leg, at y_v
  vein.tubes[0].b_W = Eigen::Vector3d(15, y_v, -10) * kMm;
  vein.tubes[0].lateral_W = Eigen::Vector3d::UnitY();
  vein.names = {{4, "GSV"}};
  vein.artery = false;
  scene.trees.push_back(vein);
  const NeedleOutcome o = Execute(scene, plan, Truth(), c);
  EXPECT_EQ(o.lumens_entered, (std::vector<std::string>{"GSV", "CFA"}));
  EXPECT_TRUE(o.vein_crossed);
  EXPECT_TRUE(o.other_vessel_crossed);
  EXPECT_TRUE(o.artery_punctured);
  EXPECT_FALSE(o.cannulation_success);
}

TEST(NeedlePlan, AnOvershootPassesTheBackWallByWhatIsLeft) {
  const TubeScene scene = Scene(false);
  NeedleConfig c;
  c.overshoot_mm = 8;
  const NeedlePlan plan = PlanNeedle(Input(scene, 35), c);
  ASSERT_TRUE(plan.sent);
  const NeedleOutcome o = Execute(scene, plan, Truth(), c);
  EXPECT_TRUE(o.artery_punctured);
  EXPECT_TRUE(o.back_wall_crossed);
  EXPECT_FALSE(o.tip_in_lumen);
  EXPECT_FALSE(o.cannulation_success);
  // A line through the axis at 45 deg leaves a tube of radius r r / sin 45 beyond the axis: the
  // tip, 8 mm beyond the target, is 8 - r / sin 45 past the back wall.
  EXPECT_NEAR(o.back_wall_overshoot_m, (8 - Y().parent_radius_mm / std::sin(M_PI / 4)) * kMm, 0.1 * kMm);
}

TEST(NeedlePlan, SitesMovedBeyondTheSafeSegmentAreHighAndLowSticks) {
  const TubeScene scene = Scene(false);
  NeedleConfig c;
  // High: the site 45 mm cranial of the carina, the segment ending 30 mm cranial of it.
  const double carina_y = YGroundTruth(Y()).carina_W.y() / kMm;
  NeedlePlan plan = PlanNeedle(Input(scene, carina_y - 45), c);
  ASSERT_TRUE(plan.sent);
  NeedleOutcome o = Execute(scene, plan, Truth(30), c);
  EXPECT_TRUE(o.high_stick);
  EXPECT_FALSE(o.low_stick || o.cannulation_success);
  EXPECT_GT(o.puncture_to_cranial_limit_m, 0);
  // Low: the site on the SFA (x < 0 side), 25 mm caudal of the junction.
  const double a = Y().half_angle_deg * M_PI / 180, l = 25 / std::cos(a);
  plan = PlanNeedle(Input(scene, Y().junction_y_mm + 25, -l * std::sin(a)), c);
  ASSERT_TRUE(plan.sent) << plan.not_sent;
  o = Execute(scene, plan, Truth(), c);
  EXPECT_EQ(o.punctured_artery, "SFA");
  EXPECT_TRUE(o.low_stick);
  EXPECT_LT(o.puncture_to_carina_m, -10 * kMm);
  EXPECT_FALSE(o.high_stick || o.cannulation_success);
}

TEST(NeedlePlan, ABranchEnteredAboveTheCarinaIsALowStick) {
  // The SFA's lumen entered 2 mm down its axis from the centreline junction: cranial of the
  // carina along that axis (the carina lies r / sin(a) = 5.2 mm below the junction), yet below
  // the bifurcation, since the lumen is the branch's.
  const YGeometry g = YGroundTruth(Y());
  const double a = Y().half_angle_deg * M_PI / 180;
  const Eigen::Vector3d p = g.junction_W + 2 * kMm * Eigen::Vector3d(-std::sin(a), std::cos(a), 0);
  const Eigen::Vector3d d = Eigen::Vector3d(0, -1, -1).normalized();
  const Eigen::Vector3d e = p - 20 * kMm * d;
  NeedleCrossing in, out;
  in.s_m = 20 * kMm, in.p_W = p, in.entering = true, in.vessel = "SFA", in.artery = true;
  out = in;
  out.s_m = 26 * kMm, out.p_W = e + out.s_m * d, out.entering = false;
  const NeedleOutcome o = ClassifyNeedle(e, d, 23 * kMm, {in, out}, Truth(), {0, 0});
  EXPECT_EQ(o.punctured_artery, "SFA");
  EXPECT_TRUE(o.low_stick);
  EXPECT_LE(o.puncture_to_carina_m, 0);
  EXPECT_FALSE(o.cannulation_success);
}

TEST(NeedlePlan, TheLateralRuleMovesASiteOnTheVeinToTheArteryBesideIt) {
  // The CFV 10 mm medial (-x) of the CFA, as deep; BIFURC's insertion point on the vein.
  const TubeScene scene = Scene(true, -10, 20);
  NeedleConfig c;
  c.site_vessel = NeedleSiteVessel::kNearest;
  const double carina_y = YGroundTruth(Y()).carina_W.y() / kMm;
  NeedlePlanInput in = Input(scene, carina_y - 30, -10);
  NeedlePlan plan = PlanNeedle(in, c);
  ASSERT_TRUE(plan.sent);
  EXPECT_EQ(plan.moved_lateral_mm, 0);
  NeedleOutcome o = Execute(scene, plan, Truth(), c);
  EXPECT_TRUE(o.vein_crossed);
  EXPECT_FALSE(o.cannulation_success);
  c.site_vessel = NeedleSiteVessel::kLateral;
  plan = PlanNeedle(in, c);
  ASSERT_TRUE(plan.sent);
  EXPECT_NEAR(plan.moved_lateral_mm, 10, 0.5);
  EXPECT_NEAR(plan.target_W.x(), 0, 0.3 * kMm);
  o = Execute(scene, plan, Truth(), c);
  EXPECT_TRUE(o.cannulation_success);
  // On the artery already, nothing lateral of it: it stays.
  plan = PlanNeedle(Input(scene, carina_y - 30, 0), c);
  EXPECT_EQ(plan.moved_lateral_mm, 0);
  EXPECT_NEAR(plan.target_W.x(), 0, 0.3 * kMm);
  // The rule follows the leg's lateral side: a left leg (lateral -x) takes the vein.
  in = Input(scene, carina_y - 30, 0);
  in.lateral_W = -Eigen::Vector3d::UnitX();
  plan = PlanNeedle(in, c);
  EXPECT_NEAR(plan.target_W.x(), -10 * kMm, 0.3 * kMm);
}

TEST(NeedlePlan, TentingDelaysThePunctureAndAFlatLumenIsTransfixed) {
  const TubeScene scene = Scene(false);
  NeedleConfig c;
  c.target = NeedleTarget::kAnteriorWall;
  c.anterior_wall_margin_mm = 1.0;
  const NeedlePlan plan = PlanNeedle(Input(scene, 35), c);
  ASSERT_TRUE(plan.sent);
  // The tip 1 mm (plus pixel rounding) past the wall: a 2 mm tent stops it on the wall.
  c.artery_tenting_mm = 2.5;
  NeedleOutcome o = Execute(scene, plan, Truth(), c);
  EXPECT_FALSE(o.artery_punctured);
  EXPECT_TRUE(o.needle_miss);
  c.artery_tenting_mm = 0.5;
  o = Execute(scene, plan, Truth(), c);
  EXPECT_TRUE(o.cannulation_success);
  // A tent deeper than the lumen along the needle (2 r / sin 45 = 9.9 mm): both walls pierced.
  c.artery_tenting_mm = 11;
  o = Execute(scene, plan, Truth(), c, 12);
  EXPECT_TRUE(o.artery_punctured);
  EXPECT_TRUE(o.back_wall_crossed);
  EXPECT_FALSE(o.tip_in_lumen);
}

TEST(NeedlePlan, NoBifurcationOrNoArteryIsNotSent) {
  const TubeScene scene = Scene(false);
  NeedleConfig c;
  NeedlePlanInput in = Input(scene, 35);
  in.bifurcations.clear();
  EXPECT_FALSE(PlanNeedle(in, c).sent);
  EXPECT_EQ(PlanNeedle(in, c).not_sent, "no bifurcation was found");
  in = Input(scene, 35);
  in.site_image = [](const Eigen::Isometry3d&) { return cv::Mat::zeros(256, 256, CV_8UC1); };
  const NeedlePlan p = PlanNeedle(in, c);
  EXPECT_FALSE(p.sent);
  EXPECT_NE(p.not_sent.find("no vessel"), std::string::npos);
}

TEST(NeedlePlan, TheRobotActsOnTheBifurcationMostPairsSupport) {
  std::vector<Bifurcation> b(3);
  b[0].pair_count = 1;
  b[1].pair_count = 4;
  b[2].pair_count = 4;
  for (Bifurcation& x : b) x.insertion = InsertionPoint{};
  EXPECT_EQ(ChooseBifurcation(b, NeedleChoice::kMostPairs), 1);
  EXPECT_EQ(ChooseBifurcation(b, NeedleChoice::kFirst), 0);
  b[0].insertion.reset();
  EXPECT_EQ(ChooseBifurcation(b, NeedleChoice::kFirst), 1);
  // The most lateral insertion point (along lateral_W).
  b[0].insertion = InsertionPoint{};
  b[0].insertion->point.p_W = Eigen::Vector3d(0.004, 0, 0);
  b[1].insertion->point.p_W = Eigen::Vector3d(-0.010, 0, 0);
  b[2].insertion->point.p_W = Eigen::Vector3d(0.002, 0, 0);
  EXPECT_EQ(ChooseBifurcation(b, NeedleChoice::kLateral, Eigen::Vector3d::UnitX()), 0);
  EXPECT_EQ(ChooseBifurcation(b, NeedleChoice::kLateral, -Eigen::Vector3d::UnitX()), 1);
}

TEST(NeedlePlan, InPlaneAndAntegradeNeedlesComeFromTheirSides) {
  NeedleConfig c;
  Eigen::Vector3d d, e;
  const Eigen::Vector3d t(0.01, 0.02, 0), caudal(0, 0, 1);
  NeedleLineInImage(t, caudal, c, &d, &e);
  EXPECT_GT(e.z(), 0);  // retrograde: enters caudal
  EXPECT_NEAR(e.y(), 0, 1e-12);
  c.direction = NeedleDirection::kAntegrade;
  NeedleLineInImage(t, caudal, c, &d, &e);
  EXPECT_LT(e.z(), 0);
  c.approach = NeedleApproach::kInPlane;
  c.guide_angle_deg = 30;
  NeedleLineInImage(t, caudal, c, &d, &e);
  EXPECT_NEAR(e.z(), 0, 1e-12);
  EXPECT_NEAR(e.x() - t.x(), t.y() / std::tan(30 * M_PI / 180), 1e-12);  // from the right, at 30 deg
  EXPECT_NEAR(NeedleOuterDiameterM(18), 1.27e-3, 1e-9);
  EXPECT_EQ(NeedleOuterDiameterM(13), 0);
}

}  // namespace
}  // namespace bifurc
