#include "pipeline/calibration/n_wire.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/small_helpers.h"
#include <random>

#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/check.h"
#include "tests/pipeline/calibration/plus_recordings.h"

namespace bifurc {
namespace n_wire_test {

using internal::kDeg;

// Three stacked N-wires (fCal-like) in W: side wires along y at x = 0 and 30 mm, diagonals 5 mm
// inside them, at z = 0, -10, -20 mm.
WiresFile ThreeNWires() {
  WiresFile f;
  for (int i = 0; i < 3; ++i) {
    const double z = -10.0 * i;
    const std::string n = std::to_string(i);
    f.wires.push_back({"a" + n, {0, 0, z}, {0, 40, z}});
    if (i % 2) f.wires.push_back({"m" + n, {5, 0, z}, {25, 40, z}});
    else f.wires.push_back({"m" + n, {25, 0, z}, {5, 40, z}});
    f.wires.push_back({"b" + n, {30, 0, z}, {30, 40, z}});
    f.n_wires.push_back({"a" + n, "m" + n, "b" + n});
  }
  return f;
}

// The true image plane: spacing, skew, and a probe whose images cut the wires.
ImagePlane TruePlane() {
  ImagePlane p;
  p.pixel_spacing_mm = {0.15, 0.19};
  p.skew_deg = 0.3;
  p.X_PI.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  p.X_PI.translation() = Eigen::Vector3d(-0.02, 0.01, 0.12);
  return p;
}

// Image k: x_I along x_W (+ a turn), y_I down, at y = 8 ... 32 mm, tilted.
Eigen::Isometry3d ImagePose(int k) {
  Eigen::Isometry3d X_WI = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  X_WI.linear() = R * Eigen::AngleAxisd((k % 7 - 3) * 3 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                  Eigen::AngleAxisd((k % 5 - 2) * 4 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WI.translation() = Eigen::Vector3d(-0.004, 0.008 + 0.0008 * k, 0.008);
  return X_WI;
}

// Exact crossings of every wire (in a shuffled order, with two stray echoes) for 30 images.
struct Synthetic {
  std::vector<Wire> wires;
  std::vector<NWire> n_wires;
  std::vector<Eigen::Isometry3d> X_WP;
  std::vector<std::vector<WireEcho>> echoes;
};

Synthetic MakeSynthetic(const ImagePlane& truth) {
  Synthetic s;
  const WiresFile file = ThreeNWires();
  s.wires = WiresInBase(file);
  s.n_wires = NWiresOf(file, s.wires, "test");
  std::mt19937_64 rng(7);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Isometry3d X_WI = ImagePose(k);
    s.X_WP.push_back(X_WI * truth.X_PI.inverse());
    std::vector<WireEcho> frame;
    for (const Wire& w : s.wires) {
      Eigen::Vector2d uv;
      EXPECT_TRUE(WireCrossingPx(w, X_WI, truth, &uv)) << k << " " << w.name;
      frame.push_back({uv.x(), uv.y(), 100, 1, 1, 0});
    }
    frame.push_back({5, 250, 80, 1, 1, 0});
    frame.push_back({230, 10, 80, 1, 1, 0});
    std::shuffle(frame.begin(), frame.end(), rng);
    s.echoes.push_back(frame);
  }
  return s;
}

TEST(FindNWireLines, FindsEveryPatternsThreeEchoesAmongStrayOnes) {
  const Synthetic s = MakeSynthetic(TruePlane());
  const std::vector<NWireLine> lines = FindNWireLines(s.echoes[0], s.n_wires, {0.15, 0.19}, {});
  ASSERT_EQ(lines.size(), 3u);
  // Ordered by depth; each line's middle echo between the others and on their line.
  EXPECT_LT(lines[0].MeanV(), lines[1].MeanV());
  EXPECT_LT(lines[1].MeanV(), lines[2].MeanV());
  for (const NWireLine& l : lines) {
    EXPECT_LT(l.collinearity_mm, 1e-6);
    EXPECT_GT(l.Ratio(), 0.1);
    EXPECT_LT(l.Ratio(), 0.9);
  }
  // Two N-wires' echoes only: not every pattern, no lines.
  std::vector<WireEcho> two(s.echoes[0].begin(), s.echoes[0].end());
  two.erase(std::remove_if(two.begin(), two.end(), [&](const WireEcho& e) { return e.v_px > lines[2].MeanV() - 5; }),
            two.end());
  EXPECT_TRUE(FindNWireLines(two, s.n_wires, {0.15, 0.19}, {}).empty());
}

// From exact crossings the closed form is exact: the affine with its spacing and skew, without a
// prior, whichever way the echoes come.
TEST(SolveNWireStart, ExactCrossingsGiveTheAffineCalibrationExactly) {
  const ImagePlane truth = TruePlane();
  const Synthetic s = MakeSynthetic(truth);
  const NWireStart start = SolveNWireStart(s.X_WP, s.echoes, s.n_wires, {0.15, 0.19}, {}, "synthetic");
  EXPECT_EQ(start.frames, 30);
  EXPECT_EQ(start.points, 90);
  EXPECT_LT(start.rms_mm, 1e-9);
  EXPECT_GT(start.next_best_rms_mm, 0.5);  // a wrong labelling is millimetres off
  EXPECT_LT(ImagePointDistanceMm(start.plane, truth, 256, 256), 1e-9);
  EXPECT_NEAR(start.plane.skew_deg, 0.3, 1e-9);
  EXPECT_NEAR(start.plane.pixel_spacing_mm[0], 0.15, 1e-12);
  // Too few images with every N-wire: one line saying so.
  const std::vector<std::vector<WireEcho>> few(s.echoes.begin(), s.echoes.begin() + 5);
  const std::vector<Eigen::Isometry3d> poses(s.X_WP.begin(), s.X_WP.begin() + 5);
  try {
    SolveNWireStart(poses, few, s.n_wires, {0.15, 0.19}, {}, "S");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "S: every N-wire was found in only 5 of 5 images (need 8 for a calibration without a prior; see "
              "calibration.estimator.detection and n_wire_start, or give a prior calibration)");
  }
}

// PLUS's own segmented points of its calibration frames and its recording's poses: the closed
// form gives PLUS's Image to Probe (measured: 0.037 mm and 0.004 mm apart over the image's
// corners and centre, fCal 1.2 and 2.0).
TEST(SolveNWireStart, PlussSegmentedPointsGivePlussCalibration) {
  for (const test::PlusDataSet& set : {test::PlusFcal12(), test::PlusFcal20()}) {
    const test::PlusPhantom phantom = test::ReadPlusPhantom(set.device_set);
    const formats::ImportedSweep cal = test::ReadPlusRecording(set.calibration, phantom);
    const formats::PlusCalibrationFile plus = formats::ReadPlusCalibration(set.result);
    ASSERT_TRUE(plus.report);
    std::vector<Eigen::Isometry3d> poses;
    std::vector<std::vector<WireEcho>> echoes;
    for (const auto& f : plus.report->calibration_frames) {
      for (const SweepFrame& fr : cal.sweep.frames)
        if (std::abs(fr.time_s - f.timestamp_s) < 1e-3) {
          poses.push_back(fr.X_WP);
          std::vector<WireEcho> e;
          for (const auto& [name, uv] : f.points) e.push_back({uv[0], uv[1], 100, 1, 1, 0});
          echoes.push_back(e);
        }
    }
    EXPECT_GT(echoes.size(), 0.9 * plus.report->calibration_frames.size()) << set.result;
    const NWireStart start = SolveNWireStart(poses, echoes, phantom.n_wires, {0.078, 0.078}, {}, set.result);
    const ImagePlane theirs = ImagePlane::FromPlusMatrix(plus.image_to_probe_mm);
    EXPECT_LT(ImagePointMeanDistanceMm(start.plane, theirs, 820, 616), 0.05) << set.result;
    EXPECT_LT(ImagePointDistanceMm(start.plane, theirs, 820, 616), 0.1) << set.result;
  }
}

TEST(NWiresOf, RefusesPatternsThatAreNotNWires) {
  WiresFile f = ThreeNWires();
  f.wires[2].to_mm = {31, 40, 0};  // b0 no longer parallel to a0
  const std::vector<Wire> wires = WiresInBase(f);
  try {
    NWiresOf(f, wires, "W");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "W: n_wires[0] (a0, m0, b0): side wires must be parallel (they are 1.43 deg apart)");
  }
}

}  // namespace n_wire_test
}  // namespace bifurc
