#include "pipeline/calibration/calibration_validation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/calibration/wire_calibration.h"
#include "tests/pipeline/calibration/plus_recordings.h"

namespace bifurc {
namespace calibration_validation_test {

// One N-wire in the plane z = 0 of W: sides along y at x = 0 and x = 30 mm, the middle wire from
// (5, 0) to (25, 40) mm.
struct OneNWire {
  WiresFile file;
  std::vector<Wire> wires;
  std::vector<NWire> n_wires;
};

OneNWire MakeOneNWire() {
  OneNWire o;
  o.file.wires = {{"a", {0, 0, 0}, {0, 40, 0}}, {"m", {5, 0, 0}, {25, 40, 0}}, {"b", {30, 0, 0}, {30, 40, 0}}};
  o.file.n_wires = {{"a", "m", "b"}};
  o.wires = WiresInBase(o.file);
  o.n_wires = NWiresOf(o.file, o.wires, "test");
  return o;
}

// Image planes crossing the wires: x_I along x_W, y_I down (-z_W), the plane at y = y_k; the
// echoes where the wires cross it under `truth`.
struct Recorded {
  CalibrationRecording rec;
  std::vector<LabelledNWireFrame> frames;
};

Recorded Record(const OneNWire& p, const ImagePlane& truth) {
  Recorded r;
  for (int k = 0; k < 5; ++k) {
    Eigen::Isometry3d X_WI = Eigen::Isometry3d::Identity();
    X_WI.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_I = x_W, y_I = -z_W, z_I = y_W
    X_WI.translation() = Eigen::Vector3d(-0.005, 0.008 + 0.006 * k, 0.010);
    r.rec.times_s.push_back(0.1 * k);
    r.rec.X_WP.push_back(X_WI * truth.X_PI.inverse());
    LabelledNWireFrame f;
    f.frame_index = k;
    f.patterns = {0};
    std::array<Eigen::Vector2d, 3> uv;
    for (int q = 0; q < 3; ++q) {
      const int id = q == 0 ? p.n_wires[0].side_a : q == 1 ? p.n_wires[0].diagonal : p.n_wires[0].side_b;
      EXPECT_TRUE(WireCrossingPx(p.wires[id], X_WI, truth, &uv[q]));
    }
    f.uv_px = {uv};
    r.frames.push_back(f);
  }
  return r;
}

// Exact echoes: no error; the calibration shifted by d within the image plane: every 3D error
// is |d| (the N-wire point does not move, the lifted echo does), every point is |d_perp| from
// its wire, and the 2D error is d_x / spacing on the side wires (they run along the plane normal).
TEST(EvaluateCalibration, ClosedFormsOfAnInPlaneShift) {
  const OneNWire p = MakeOneNWire();
  ImagePlane truth;
  truth.pixel_spacing_mm = {0.1, 0.12};
  truth.skew_deg = 0.4;
  truth.X_PI.translation() = Eigen::Vector3d(0.003, -0.002, 0.05);
  truth.X_PI.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Recorded r = Record(p, truth);
  const CalibrationErrors exact = EvaluateCalibration(truth, 0, r.rec, r.frames, p.wires, p.n_wires);
  EXPECT_EQ(exact.reprojection_3d_points, 5);
  EXPECT_LT(exact.reprojection_3d_mean_mm, 1e-9);
  EXPECT_LT(exact.point_to_wire_mean_mm, 1e-9);
  for (const WireReprojection2d& w : exact.per_wire_2d) EXPECT_LT(std::hypot(w.mean_px[0], w.mean_px[1]), 1e-9) << w.name;

  ImagePlane shifted = truth;
  const double dx = 0.4e-3;  // 0.4 mm along the image's lateral axis
  shifted.X_PI.translation() += truth.X_PI.linear() * Eigen::Vector3d(dx, 0, 0);
  const CalibrationErrors e = EvaluateCalibration(shifted, 0, r.rec, r.frames, p.wires, p.n_wires);
  // PLUS keeps the smallest 95 % of 5 errors: all 5 here (round(4.75) = 5).
  EXPECT_NEAR(e.reprojection_3d_mean_mm, 0.4, 1e-9);
  EXPECT_NEAR(e.reprojection_3d_std_mm, 0, 1e-9);
  // Lateral x_I is x_W, perpendicular to the side wires (along y_W); the middle wire runs at
  // atan(20/40) from y_W, so the perpendicular part of a shift along x_W is 0.4 * cos(atan(0.5)).
  const double mid = 0.4 * std::cos(std::atan(0.5));
  EXPECT_NEAR(e.point_to_wire_mean_mm, (0.4 + mid + 0.4) / 3, 1e-9);
  // The image now sits 0.4 mm to the +x side: the wires appear 0.4 mm further to -x in it... as
  // the echoes stay, echo minus computed crossing is +0.4 mm of lateral pixels (skew: the
  // in-plane map, not just the spacing).
  const Eigen::Vector2d expected_px = shifted.PixelToPlaneMm().inverse() * Eigen::Vector2d(0.4, 0);
  EXPECT_NEAR(e.per_wire_2d[0].mean_px[0], expected_px.x(), 1e-6);
  EXPECT_NEAR(e.per_wire_2d[0].mean_px[1], expected_px.y(), 1e-6);
  EXPECT_NEAR(e.per_wire_2d[2].mean_px[0], expected_px.x(), 1e-6);
}

// PLUS's own numbers: its calibration evaluated on its own segmented validation points gives
// the 3D reprojection error and the per-wire 2D errors it reports (FreehandCalibration3NWires
// results, fCal 1.2 and 2.0: 1.24684 +- 0.493905 mm and 0.539932 +- 0.223536 mm).
TEST(EvaluateCalibration, ReproducesPlusReportedErrorsOnItsOwnPoints) {
  for (const test::PlusDataSet& set : {test::PlusFcal12(), test::PlusFcal20()}) {
    const test::PlusPhantom phantom = test::ReadPlusPhantom(set.device_set);
    const formats::ImportedSweep val = test::ReadPlusRecording(set.validation, phantom);
    const formats::PlusCalibrationFile plus = formats::ReadPlusCalibration(set.result);
    ASSERT_TRUE(plus.report.has_value());
    const std::vector<LabelledNWireFrame> frames = test::PlusLabelledFrames(*plus.report, val.sweep, phantom);
    EXPECT_EQ(frames.size(), plus.report->validation_frames.size()) << set.result;
    const ImagePlane plane = ImagePlane::FromPlusMatrix(plus.image_to_probe_mm);
    const CalibrationErrors e =
        EvaluateCalibration(plane, 0, test::RecordingOf(val.sweep), frames, phantom.wires, phantom.n_wires);
    // PLUS prints its numbers with 6 digits; the recordings' transforms too.
    EXPECT_NEAR(e.reprojection_3d_mean_mm, plus.report->validation_mean_mm, 2e-3 * plus.report->validation_mean_mm) << set.result;
    EXPECT_NEAR(e.reprojection_3d_std_mm, plus.report->validation_std_mm, 5e-3 * plus.report->validation_std_mm) << set.result;
    ASSERT_EQ(e.per_wire_2d.size(), plus.report->wires_2d.size());
    for (const auto& w : plus.report->wires_2d) {
      const auto it = std::find_if(e.per_wire_2d.begin(), e.per_wire_2d.end(),
                                   [&](const WireReprojection2d& x) { return x.name == w.name; });
      ASSERT_NE(it, e.per_wire_2d.end()) << w.name;
      for (int axis = 0; axis < 2; ++axis) {
        EXPECT_NEAR(it->mean_px[axis], w.validation_mean_px[axis], 0.02) << set.result << " " << w.name;
        EXPECT_NEAR(it->std_px[axis], w.validation_std_px[axis], 0.02) << set.result << " " << w.name;
      }
    }
  }
}

}  // namespace calibration_validation_test
}  // namespace bifurc
