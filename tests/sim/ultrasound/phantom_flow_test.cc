// The phantom's flow field: arteries flow proximal -> distal along their centreline,
// veins the other way, with the profile across the elliptical lumen; against closed forms on a
// hand-built scene (two straight vessels, one tree each; no meshing needed).

#include "sim/ultrasound/phantom_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "phantoms/femoral_scene.h"
#include "sim/ultrasound/flow_model.h"
#include "sim/ultrasound/realism.h"

namespace bifurc {
namespace {

Vessel Straight(int id, VesselKind kind, double x, double depth, double aw, double ah, double slope) {
  Vessel v;
  v.id = id;
  v.kind = kind;
  v.name = kind == VesselKind::kArtery ? "A" : "V";
  for (int i = 0; i <= 4; ++i) {
    const double y = 0.02 * i;
    v.nodes.push_back({Eigen::Vector3d(x + slope * y, y, -depth), aw, ah});
  }
  return v;
}

PhantomScene Scene() {
  PhantomScene s;
  VesselTree a, v;
  a.vessels.push_back(Straight(1, VesselKind::kArtery, 0, 0.015, 3e-3, 2e-3, 0.2));
  v.vessels.push_back(Straight(2, VesselKind::kVein, -0.01, 0.015, 4e-3, 4e-3, 0));
  s.trees = {a, v};
  return s;
}

TEST(TreeFlowFieldTest, DirectionSpeedAndProfileFollowTheCentrelines) {
  FlowConfig flow;
  flow.profile_exponent = 2;
  PulsationConfig pulse;
  pulse.heart_rate_bpm = 60;
  pulse.phase_at_start = 0;
  const TreeFlowField field(Scene(), flow, pulse, false);
  // Systolic peak at t = systole_fraction / 2 (1 s cycle): PSV along the artery's tangent.
  const double t_peak = pulse.systole_fraction / 2;
  const Eigen::Vector3d tangent = Eigen::Vector3d(0.2, 1, 0).normalized();
  const Eigen::Vector3d on_axis(0.2 * 0.03, 0.03, -0.015);
  const Eigen::Vector3d v0 = field.VelocityAt(on_axis, 1, t_peak);
  EXPECT_NEAR((v0 - flow.arterial_psv_cm_s * 1e-2 * tangent).norm(), 0, 1e-9);
  // Halfway to the wall along the semi-height (h, about z_L): rho = 1/2, factor 3/4.
  const Eigen::Vector3d w = tangent.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d h = w.cross(tangent);
  EXPECT_NEAR(field.VelocityAt(on_axis + 1e-3 * h, 1, t_peak).norm(), 0.75 * v0.norm(), 1e-9);
  // Along the semi-width (3 mm): 1.5 mm is rho = 1/2 too.
  EXPECT_NEAR(field.VelocityAt(on_axis + 1.5e-3 * w, 1, t_peak).norm(), 0.75 * v0.norm(), 1e-9);
  // The vein flows toward the heart (-y_L) at the venous speed.
  const Eigen::Vector3d vv = field.VelocityAt(Eigen::Vector3d(-0.01, 0.05, -0.015), 2, 1.0);
  EXPECT_NEAR((vv - Eigen::Vector3d(0, -VenousSpeed(flow, 1.0), 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(VenousSpeed(flow, 1.0), flow.venous_mean_cm_s * 1e-2 * (1 + flow.venous_phasic_fraction), 1e-12);
  // Unknown labels carry no flow; kinds are reported.
  EXPECT_EQ(field.VelocityAt(on_axis, 7, t_peak).norm(), 0);
  VesselKind kind;
  ASSERT_TRUE(field.KindOf(2, &kind));
  EXPECT_EQ(kind, VesselKind::kVein);
  EXPECT_FALSE(field.KindOf(3, &kind));
  // Pulsating lumen: in systole the profile is stretched by the diameter factor.
  pulse.diameter_change_percent = 10;
  const TreeFlowField pulsing(Scene(), flow, pulse, true);
  const double rho = 0.5 / 1.1;
  EXPECT_NEAR(pulsing.VelocityAt(on_axis + 1e-3 * h, 1, t_peak).norm(), (1 - rho * rho) * v0.norm(), 1e-9);
}

// VelocityAt ranks the segments by x^2 + y^2 before taking hypot (phantom_flow.cc): the same
// velocity, bit for bit, as taking hypot for every segment (the reference below, the former
// code), at random points of femoral phantoms' vessels, with and without a pulsating lumen.
Eigen::Vector3d ReferenceVelocity(const PhantomScene& scene, const FlowConfig& flow, const PulsationConfig& pulse,
                                  bool pulsating, const Eigen::Vector3d& p, int label, double t_s) {
  for (const VesselTree& tree : scene.trees)
    for (const Vessel& vessel : tree.vessels) {
      if (vessel.id != label) continue;
      double best_rho = std::numeric_limits<double>::infinity();
      Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
      for (size_t i = 0; i + 1 < vessel.nodes.size(); ++i) {
        const CentrelineNode &a = vessel.nodes[i], &b = vessel.nodes[i + 1];
        const Eigen::Vector3d seg = b.p_L - a.p_L;
        const double length = seg.norm();
        if (!(length > 0)) continue;
        const Eigen::Vector3d t = seg / length;
        const Eigen::Vector3d wx = t.cross(Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d w = wx.norm() > 1e-9 ? wx.normalized() : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d h = w.cross(t);
        const Eigen::Vector3d d = p - a.p_L;
        const double along = std::clamp(d.dot(t), 0.0, length);
        const double f = along / length;
        const Eigen::Vector3d off = d - along * t;
        const double aw = a.semi_width_m + f * (b.semi_width_m - a.semi_width_m);
        const double ah = a.semi_height_m + f * (b.semi_height_m - a.semi_height_m);
        const double rho = std::hypot(off.dot(w) / aw, off.dot(h) / ah);
        if (rho < best_rho) best_rho = rho, best_t = t;
      }
      if (vessel.kind == VesselKind::kArtery) {
        if (pulsating) best_rho /= ArterialDiameterFactor(pulse, t_s);
        const double v = ArterialVelocity(flow, pulse.systole_fraction, CardiacPhase(pulse, t_s));
        return v * ProfileFactor(best_rho, flow.profile_exponent) * best_t;
      }
      return -VenousSpeed(flow, t_s) * ProfileFactor(best_rho, flow.profile_exponent) * best_t;
    }
  return Eigen::Vector3d::Zero();
}

TEST(TreeFlowFieldTest, RankingBySquaresGivesTheVelocityOfHypotForEverySegment) {
  FlowConfig flow;
  PulsationConfig pulse;
  pulse.diameter_change_percent = 8;
  std::mt19937 rng(11);
  int compared = 0;
  for (const PhantomPreset preset : {PhantomPreset::kHuman, PhantomPreset::kPig}) {
    for (uint64_t seed : {1, 2, 3}) {
      const PhantomScene scene = MakeFemoralScene(PresetPhantomConfig(preset), seed).scene;
      for (const bool pulsating : {false, true}) {
        const TreeFlowField field(scene, flow, pulse, pulsating);
        for (const VesselTree& tree : scene.trees)
          for (const Vessel& vessel : tree.vessels)
            for (size_t i = 0; i + 1 < vessel.nodes.size(); ++i) {
              // Points around the segment's start: inside the lumen, near its wall and outside.
              const CentrelineNode& a = vessel.nodes[i];
              std::uniform_real_distribution<double> off(-1.5, 1.5), t_s(0, 2);
              for (int k = 0; k < 4; ++k) {
                const Eigen::Vector3d p =
                    a.p_L + Eigen::Vector3d(off(rng) * a.semi_width_m, off(rng) * 1e-3, off(rng) * a.semi_height_m);
                const double t = t_s(rng);
                const Eigen::Vector3d got = field.VelocityAt(p, vessel.id, t);
                const Eigen::Vector3d want = ReferenceVelocity(scene, flow, pulse, pulsating, p, vessel.id, t);
                ASSERT_EQ(got.x(), want.x()) << vessel.name << " node " << i;
                ASSERT_EQ(got.y(), want.y()) << vessel.name << " node " << i;
                ASSERT_EQ(got.z(), want.z()) << vessel.name << " node " << i;
                ++compared;
              }
            }
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

// The vectorised segment loop (phantom_flow.cc) against the reference at the points a colour
// frame asks for: the pixels of tilted image planes across the sweep of femoral phantoms (each
// pixel with the label of every vessel, so lumen, wall and far points of every vessel), points
// in the lumen anywhere along every vessel, and points around every branch point (a child's
// first node) with the labels of both the parent and the child; random times, both presets,
// pulsating lumen or not. Exact equality of the vectors.
TEST(TreeFlowFieldTest, VelocityIsBitForBitTheReferenceAtFramePixelsLumenAndBranchPoints) {
  FlowConfig flow;
  PulsationConfig pulse;
  pulse.diameter_change_percent = 6;
  std::mt19937 rng(45);
  std::uniform_real_distribution<double> unit(0, 1), t_s(0, 3);
  int compared = 0;
  auto expect_same = [&](const TreeFlowField& field, const PhantomScene& scene, bool pulsating,
                         const Eigen::Vector3d& p, int label, double t) {
    const Eigen::Vector3d got = field.VelocityAt(p, label, t);
    const Eigen::Vector3d want = ReferenceVelocity(scene, flow, pulse, pulsating, p, label, t);
    ++compared;
    return got.x() == want.x() && got.y() == want.y() && got.z() == want.z();
  };
  for (const PhantomPreset preset : {PhantomPreset::kHuman, PhantomPreset::kPig}) {
    for (const uint64_t seed : {4, 5}) {
      const DrawnScene drawn = MakeFemoralScene(PresetPhantomConfig(preset), seed);
      const PhantomScene& scene = drawn.scene;
      for (const bool pulsating : {false, true}) {
        const TreeFlowField field(scene, flow, pulse, pulsating);
        std::vector<int> labels;
        for (const VesselTree& tree : scene.trees)
          for (const Vessel& vessel : tree.vessels) labels.push_back(vessel.id);
        // Image planes: x across, depth down, tilted heel-toe about x by up to 20 deg, at five
        // places of the scan; a 0.25 mm grid over 40 mm x 40 mm.
        for (int k = 0; k < 5; ++k) {
          const double y = drawn.scene.scan_y_min_m + (k + 0.5) / 5 * (drawn.scene.scan_y_max_m - drawn.scene.scan_y_min_m);
          const double tilt = (unit(rng) - 0.5) * 40 * M_PI / 180;
          const double t = t_s(rng);
          for (int v = 0; v < 160; v += 3)
            for (int u = 0; u < 160; u += 3) {
              const double depth = v * 0.25e-3;
              const Eigen::Vector3d p(-20e-3 + u * 0.25e-3, y + depth * std::sin(tilt), -depth * std::cos(tilt));
              const int label = labels[(u + v) % labels.size()];
              ASSERT_TRUE(expect_same(field, scene, pulsating, p, label, t)) << "plane " << k << " px " << u << "," << v;
            }
        }
        for (const VesselTree& tree : scene.trees)
          for (const Vessel& vessel : tree.vessels) {
            // Lumen points anywhere along the vessel (within its interpolated ellipse).
            for (size_t i = 0; i + 1 < vessel.nodes.size(); ++i) {
              const CentrelineNode &a = vessel.nodes[i], &b = vessel.nodes[i + 1];
              const Eigen::Vector3d d = b.p_L - a.p_L;
              if (!(d.norm() > 0)) continue;
              const Eigen::Vector3d t = d.normalized();
              const Eigen::Vector3d w = t.cross(Eigen::Vector3d::UnitZ()).normalized(), h = w.cross(t);
              for (int j = 0; j < 3; ++j) {
                const double f = unit(rng), r = std::sqrt(unit(rng)), phi = 2 * M_PI * unit(rng);
                const double aw = a.semi_width_m + f * (b.semi_width_m - a.semi_width_m);
                const double ah = a.semi_height_m + f * (b.semi_height_m - a.semi_height_m);
                const Eigen::Vector3d p = a.p_L + f * d + r * (aw * std::cos(phi) * w + ah * std::sin(phi) * h);
                ASSERT_TRUE(expect_same(field, scene, pulsating, p, vessel.id, t_s(rng))) << vessel.name << " " << i;
              }
            }
            // Around the branch point of a child: its first node, with its own and every other
            // label of the tree (the parent's among them).
            const Eigen::Vector3d start = vessel.nodes.front().p_L;
            const double a = std::max(vessel.nodes.front().semi_width_m, vessel.nodes.front().semi_height_m);
            for (int j = 0; j < 20; ++j) {
              const Eigen::Vector3d p =
                  start + 2 * a * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
              for (const Vessel& other : tree.vessels)
                ASSERT_TRUE(expect_same(field, scene, pulsating, p, other.id, t_s(rng))) << vessel.name << "/" << other.name;
            }
          }
      }
    }
  }
  EXPECT_GT(compared, 20000);
}

// VelocityAt keeps the waveforms of its last time per thread: a field made after another one
// (here at the same stack address) with other waveforms, asked at the same time, gives its own.
TEST(TreeFlowFieldTest, AFieldMadeAfterAnotherUsesItsOwnWaveforms) {
  const PhantomScene scene = MakeFemoralScene(PresetPhantomConfig(PhantomPreset::kHuman), 1).scene;
  PulsationConfig pulse;
  const Vessel& vessel = scene.trees.front().vessels.front();
  const Eigen::Vector3d p = vessel.nodes[1].p_L;
  for (const double psv : {100.0, 60.0, 140.0}) {
    FlowConfig flow;
    flow.arterial_psv_cm_s = psv;
    flow.venous_mean_cm_s = psv / 10;
    const TreeFlowField field(scene, flow, pulse, false);
    const Eigen::Vector3d want = ReferenceVelocity(scene, flow, pulse, false, p, vessel.id, 0.1);
    const Eigen::Vector3d got = field.VelocityAt(p, vessel.id, 0.1);
    EXPECT_EQ(got.x(), want.x()) << psv;
    EXPECT_EQ(got.y(), want.y()) << psv;
    EXPECT_EQ(got.z(), want.z()) << psv;
    EXPECT_GT(got.norm(), 0) << psv;
  }
}

}  // namespace
}  // namespace bifurc
