#include "pipeline/core/small_helpers.h"
#include "sim/calibration/wire_phantom.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/calibration/wire_echoes.h"
#include "sim/ultrasound/bmode_simulator.h"

namespace bifurc {
namespace {

using internal::kDeg;

// The image frame of a probe whose face centre is at `face_T_mm`, looking down (y_I = -z_T),
// lateral x_T, elevation y_T, then turned by `rot_deg` (rotation vector in that face frame).
Eigen::Isometry3d ImageInTank(const ProbeGeometry& g, const Eigen::Vector3d& face_T_mm,
                              const Eigen::Vector3d& rot_deg = Eigen::Vector3d::Zero()) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitY();
  if (rot_deg.norm() > 0)
    R = R * Eigen::AngleAxisd(rot_deg.norm() * kDeg, rot_deg.normalized()).toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() =
      face_T_mm * 1e-3 - R * Eigen::Vector3d(0.5 * (g.out_width - 1) * g.pixel_x_m, 0, 0);
  return X;
}

TEST(MakeWiresFile, NWiresAndParallelWiresFromTheLayout) {
  WirePhantomConfig c;
  c.n_wires = {{-6, 16, 20, NWireDiagonal::kRising}, {5, 30, 12, NWireDiagonal::kFalling}};
  c.parallel_wires = {{14, 44}};
  c.wire_length_mm = 60;
  const WiresFile f = MakeWiresFile(c);
  ASSERT_EQ(f.wires.size(), 7u);
  EXPECT_EQ(f.wires[0].name, "n1_left");
  EXPECT_EQ(f.wires[1].name, "n1_diagonal");
  EXPECT_EQ(f.wires[5].name, "n2_right");
  EXPECT_EQ(f.wires[6].name, "p1");
  using A = std::array<double, 3>;
  // Rising: left front (x - w/2, -L/2) to right back (x + w/2, +L/2).
  EXPECT_EQ(f.wires[1].from_mm, (A{-16, -30, -16}));
  EXPECT_EQ(f.wires[1].to_mm, (A{4, 30, -16}));
  EXPECT_EQ(f.wires[2].from_mm, (A{4, -30, -16}));
  // Falling: right front to left back.
  EXPECT_EQ(f.wires[4].from_mm, (A{11, -30, -30}));
  EXPECT_EQ(f.wires[4].to_mm, (A{-1, 30, -30}));
  EXPECT_EQ(f.wires[6].from_mm, (A{14, -30, -44}));
  // X_WT of the default placement: origin (-380, 0, 0) mm, yaw -90 deg.
  const Eigen::Isometry3d X_WT = TankPoseInBase(c);
  EXPECT_LT((X_WT * Eigen::Vector3d(0, 0.01, 0) - Eigen::Vector3d(-0.37, 0, 0)).norm(), 1e-12);
}

TEST(WireCrossingsInImage, TransversePlaneCutsWiresWhereTheGeometrySays) {
  WirePhantomConfig c;
  const std::vector<Wire> wires = WiresInTank(MakeWiresFile(c));
  const ProbeGeometry g = MakeProbeGeometry(ProbeConfig{});
  const double y = 6;  // mm, the plane y_T = 6
  const auto crossings = WireCrossingsInImage(wires, ImageInTank(g, {0, y, -5}), g);
  ASSERT_EQ(crossings.size(), wires.size());
  const double x0 = -0.5 * (g.out_width - 1) * g.pixel_x_m * 1e3;  // x_T of pixel column 0
  // n1 (rising, centre -6, width 20, depth 16): the diagonal is at x = -16 + 20 (y + 30) / 60.
  const double x_diag = -16 + 20 * (y + 30) / 60;
  EXPECT_NEAR(crossings[1].uv_px.x(), (x_diag - x0) / (g.pixel_x_m * 1e3), 1e-9);
  EXPECT_NEAR(crossings[1].uv_px.y(), (16 - 5) / (g.pixel_y_m * 1e3), 1e-9);
  EXPECT_NEAR(crossings[0].uv_px.x(), (-16 - x0) / (g.pixel_x_m * 1e3), 1e-9);
}

// A rendered wire echo is centred on the true crossing, for a transverse plane and planes
// turned about every axis (oblique crossings, elongated echoes): each Gaussian-fitted centre
// within the synthesizer's own quantisation (it deposits point targets at the nearest native
// scanline and sample: up to half a line, 0.074 mm, and half a sample, 0.049 mm, per point),
// and without bias: the mean signed error over all wires and planes below 0.02 mm per axis (a
// half-pixel convention error would be 0.07 mm).
TEST(WireSceneForPlane, EchoesAreCentredOnTheTrueCrossings) {
  WirePhantomConfig c;
  const std::vector<Wire> wires = WiresInTank(MakeWiresFile(c));
  UltrasoundConfig u;
  u.tgc_db_per_cm = 0;
  const BModeSimulator sim(ProbeConfig{}, u, 3);
  const ProbeGeometry& g = sim.geometry();
  BModeWorkspace ws;
  BModeFrame f;
  RenderOptions opt;
  opt.mask = false;
  double sum_du = 0, sum_dv = 0;
  int n = 0;
  for (const Eigen::Vector3d& rot : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(12, 0, 0),
                                    Eigen::Vector3d(0, 10, 5), Eigen::Vector3d(-8, -6, -4)}) {
    const Eigen::Isometry3d X_TI = ImageInTank(g, {0.37, 1.13, -5}, rot);
    sim.Render(WireSceneForPlane(wires, X_TI, c, g), X_TI, 0, opt, &ws, &f);
    const auto truth = WireCrossingsInImage(wires, X_TI, g);
    ASSERT_GE(truth.size(), 9u);
    const auto echoes =
        DetectWireEchoes(f.bmode, {g.pixel_x_m * 1e3, g.pixel_y_m * 1e3}, WireDetectionConfig{});
    EXPECT_EQ(echoes.size(), truth.size()) << "rotation " << rot.transpose();
    for (const WireCrossing& x : truth) {
      double best = 1e9, du = 0, dv = 0;
      for (const WireEcho& e : echoes) {
        const double a = (e.u_px - x.uv_px.x()) * g.pixel_x_m * 1e3,
                     b = (e.v_px - x.uv_px.y()) * g.pixel_y_m * 1e3;
        if (std::hypot(a, b) < best) best = std::hypot(a, b), du = a, dv = b;
      }
      EXPECT_LT(std::abs(du), g.line_spacing_m * 1e3)
          << "wire " << x.wire << ", rotation " << rot.transpose();
      EXPECT_LT(std::abs(dv), g.sample_spacing_m * 1e3)
          << "wire " << x.wire << ", rotation " << rot.transpose();
      sum_du += du;
      sum_dv += dv;
      ++n;
    }
  }
  EXPECT_LT(std::abs(sum_du / n), 0.02) << "mm";
  EXPECT_LT(std::abs(sum_dv / n), 0.02) << "mm";
}

TEST(WireLabelMask, DiscOfTheWireIdAtEachCrossing) {
  WirePhantomConfig c;
  const ProbeGeometry g = MakeProbeGeometry(ProbeConfig{});
  const cv::Mat m = WireLabelMask({{0, {40.2, 60.7}}, {4, {200.0, 100.0}}}, c, g);
  EXPECT_EQ(m.at<uint16_t>(61, 40), 1);
  EXPECT_EQ(m.at<uint16_t>(100, 200), 5);
  EXPECT_EQ(m.at<uint16_t>(100, 205), 0);  // 0.74 mm away: outside the 0.5 mm disc
}

}  // namespace
}  // namespace bifurc
