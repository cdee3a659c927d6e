#include "pipeline/calibration/wire_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/pose.h"

namespace bifurc {
namespace {

using internal::kDeg;

// Wires in W (mm): three N-wires at three depths and two parallel wires, along y_W.
std::vector<Wire> TestWires() {
  std::vector<Wire> w;
  auto add = [&](const std::string& name, Eigen::Vector3d a, Eigen::Vector3d b) {
    w.push_back({name, a * 1e-3, b * 1e-3});
  };
  const double L = 30;
  const double n[3][2] = {{-6, -16}, {6, -26}, {0, -36}};  // centre x, z
  for (int i = 0; i < 3; ++i) {
    const double x = n[i][0], z = n[i][1];
    add("l" + std::to_string(i), {x - 10, -L, z}, {x - 10, L, z});
    add("d" + std::to_string(i),
        i == 1 ? Eigen::Vector3d(x + 10, -L, z) : Eigen::Vector3d(x - 10, -L, z),
        i == 1 ? Eigen::Vector3d(x - 10, L, z) : Eigen::Vector3d(x + 10, L, z));
    add("r" + std::to_string(i), {x + 10, -L, z}, {x + 10, L, z});
  }
  add("p0", {-14, -L, -44}, {-14, L, -44});
  add("p1", {14, -L, -44}, {14, L, -44});
  return w;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  return w.norm() < 1e-15 ? Eigen::Matrix3d::Identity()
                          : Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
}

// The assumed X_PI of the default UR3e probe: I at (-18.93, 0, 150) mm, Rx(90 deg).
Eigen::Isometry3d AssumedXpi() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(-18.926e-3, 0, 150e-3);
  return X;
}

// The nominal image pose at time t of a motion; the flange follows as X_WI * X_PI_assumed^-1.
using MotionFn = Eigen::Isometry3d (*)(double);

// The start orientation: x_I = x_W (lateral), y_I = -z_W (down), z_I = y_W (along the wires).
Eigen::Matrix3d StartRotation() {
  Eigen::Matrix3d R0;
  R0.col(0) = Eigen::Vector3d::UnitX();
  R0.col(1) = -Eigen::Vector3d::UnitZ();
  R0.col(2) = Eigen::Vector3d::UnitY();
  return R0;
}

// The image pose for a face centre (mm) and orientation: the face centre is 18.93 mm along x_I
// from the image origin.
Eigen::Isometry3d ImagePose(const Eigen::Vector3d& face_mm, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = face_mm * 1e-3 - R * Eigen::Vector3d(18.926e-3, 0, 0);
  return X;
}

// Varying speed along and across the wires, up and down, tilts about all three axes.
Eigen::Isometry3d RichMotion(double t) {
  const Eigen::Vector3d ang(8 * std::sin(1.1 * t), 10 * std::sin(0.9 * t + 1),
                            6 * std::sin(1.5 * t + 2));
  return ImagePose({3 * std::sin(2.3 * t), 12 * std::sin(1.3 * t) + 4 * std::sin(3.1 * t),
                    -5 + 2 * std::sin(1.7 * t)},
                   StartRotation() * Exp(ang * kDeg));
}

// One straight pass along the wires at 8 mm/s, orientation fixed.
Eigen::Isometry3d ConstantSpeedMotion(double t) {
  return ImagePose({0, -12 + 8 * t, -5}, StartRotation());
}

struct Synthetic {
  WireCalibrationInput input;
  std::vector<std::vector<WireEcho>> echoes;
  Eigen::Isometry3d X_PI_true;
  double offset_true_s;
};

// Frames at 30 Hz over [0, duration]: the robot reports the flange pose of t + delay at t; the
// image at t shows the wires where the true image plane X_WP(t) X_PI_true cuts them, plus
// Gaussian pixel noise.
Synthetic Make(MotionFn motion, double duration_s, const CalibrationVector& error,
               double delay_s, double noise_px, uint64_t seed) {
  Synthetic s;
  const std::vector<Wire> wires = TestWires();
  s.input.pixel_spacing_mm = {38.0 / 256, 50.0 / 256};
  s.input.X_PI_prior = AssumedXpi();
  s.X_PI_true = ApplyCalibrationDelta(AssumedXpi(), error);
  s.offset_true_s = -delay_s;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, noise_px);
  for (int k = 0; k / 30.0 <= duration_s; ++k) {
    const double t = k / 30.0;
    auto flange = [&](double tt) { return Eigen::Isometry3d(motion(tt) * AssumedXpi().inverse()); };
    s.input.times_s.push_back(t);
    s.input.X_WP.push_back(flange(t + delay_s));
    const Eigen::Isometry3d X_WI = flange(t) * s.X_PI_true;
    std::vector<WireEcho> frame;
    for (const Wire& w : wires) {
      Eigen::Vector2d uv;
      if (!WireCrossingPx(w, X_WI, s.input.pixel_spacing_mm, &uv)) continue;
      if (uv.x() < 0 || uv.y() < 0 || uv.x() > 255 || uv.y() > 255) continue;
      WireEcho e;
      e.u_px = uv.x() + n(rng);
      e.v_px = uv.y() + n(rng);
      frame.push_back(e);
    }
    s.echoes.push_back(frame);
  }
  return s;
}

CalibrationVector Error(double tx, double ty, double tz, double rx, double ry,
                                  double rz) {
  CalibrationVector e = CalibrationVector::Zero();
  e.head<6>() << tx, ty, tz, rx, ry, rz;
  return e;
}

// Injected errors of 5 mm, 5 deg and 50 ms are recovered from exact crossings with 0.1 px noise,
// and the reported standard deviations cover the actual errors.
TEST(SolveWireCalibration, RecoversInjectedCalibrationAndDelay) {
  const auto err = Error(3, -3, 2.236, 2.5, -3, 2.9);  // 5 mm, ~5 deg
  const Synthetic s = Make(RichMotion, 6, err, 0.05, 0.1, 3);
  const WireCalibrationResult r = SolveWireCalibration(s.input, TestWires(), s.echoes,
                                                       WireCalibrationSolverConfig{}, "synthetic");
  const double e_t = (r.X_PI.translation() - s.X_PI_true.translation()).norm() * 1e3;
  const double e_r = RotationDistance(r.X_PI, s.X_PI_true) / kDeg;
  const double e_o = (r.pose_time_offset_s - s.offset_true_s) * 1e3;
  EXPECT_LT(e_t, 0.1) << "mm";
  EXPECT_LT(e_r, 0.1) << "deg";
  EXPECT_LT(std::abs(e_o), 1.0) << "ms";
  EXPECT_TRUE(r.all_observable);
  EXPECT_LT(r.rms_mm, 0.05);
  // Each parameter's error against the injected truth within 5 standard deviations.
  CalibrationVector truth = CalibrationDelta(AssumedXpi(), s.X_PI_true);
  truth[kOffsetParam] = s.offset_true_s * 1e3;
  for (int i = 0; i <= kOffsetParam; ++i) {  // the pixel spacing and skew are the sweep's (held)
    EXPECT_TRUE(r.params[i].observable) << r.params[i].name;
    EXPECT_GT(r.params[i].std, 0) << r.params[i].name;
    EXPECT_LT(std::abs(r.delta[i] - truth[i]), 5 * r.params[i].std + 1e-3) << r.params[i].name;
  }
}

// Without noise the estimate is limited only by the pose interpolation between 30 Hz samples.
TEST(SolveWireCalibration, ExactCrossingsGiveAnExactEstimate) {
  const Synthetic s = Make(RichMotion, 6, Error(-4, 2, 2.2, -3, 3, 2.2), 0.03, 0.0, 4);
  const WireCalibrationResult r = SolveWireCalibration(s.input, TestWires(), s.echoes,
                                                       WireCalibrationSolverConfig{}, "synthetic");
  EXPECT_LT((r.X_PI.translation() - s.X_PI_true.translation()).norm() * 1e3, 0.02);
  EXPECT_LT(RotationDistance(r.X_PI, s.X_PI_true) / kDeg, 0.02);
  EXPECT_LT(std::abs(r.pose_time_offset_s - s.offset_true_s) * 1e3, 0.2);
}

// Done-means: a constant-speed straight pass cannot tell a delay from an elevation shift; the
// solver says so instead of returning a confident wrong offset.
TEST(SolveWireCalibration, ConstantSpeedReportsTheDelayUnobservable) {
  const Synthetic s = Make(ConstantSpeedMotion, 3, Error(1, -1, 1, 1, 1, -1), 0.05, 0.1, 5);
  const WireCalibrationResult r = SolveWireCalibration(s.input, TestWires(), s.echoes,
                                                       WireCalibrationSolverConfig{}, "synthetic");
  const CalibrationParam& offset = r.params[6];
  EXPECT_EQ(offset.name, "pose_time_offset");
  EXPECT_FALSE(offset.observable);
  EXPECT_TRUE(offset.held);
  EXPECT_FALSE(r.all_observable);
  EXPECT_GT(offset.std, 100.0) << "ms";
  EXPECT_DOUBLE_EQ(r.pose_time_offset_s, 0.0);  // held at the prior
  EXPECT_NE(
      std::find(offset.correlated_with.begin(), offset.correlated_with.end(), "translation_z"),
      offset.correlated_with.end());
}

TEST(SolveWireCalibration, NoEchoesIsOneClearError) {
  Synthetic s = Make(RichMotion, 1, Error(0, 0, 0, 0, 0, 0), 0, 0.1, 6);
  for (auto& e : s.echoes) e.clear();
  try {
    SolveWireCalibration(s.input, TestWires(), s.echoes, WireCalibrationSolverConfig{},
                         "sweep/frames.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sweep/frames.csv: no wire echoes found in 31 images (is this a wire-phantom sweep? "
              "see calibration.estimator.detection; the pixel spacing 0.1484 x 0.1953 mm sets the echo sizes searched "
              "for)");
  }
}

TEST(SolveWireCalibration, EchoesThatMatchNoWireAreOneClearError) {
  Synthetic s = Make(RichMotion, 1, Error(0, 0, 0, 0, 0, 0), 0, 0.1, 7);
  // Move the phantom 40 mm away: no echo lies near a wire.
  std::vector<Wire> far = TestWires();
  for (Wire& w : far) w.a_W.x() += 0.04, w.b_W.x() += 0.04;
  try {
    SolveWireCalibration(s.input, far, s.echoes, WireCalibrationSolverConfig{}, "sweep/frames.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep/frames.csv: only 0 of "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("wire echoes match a wire of the wires file"),
              std::string::npos);
  }
}

// The spacing and skew as unknowns: echoes of an image whose true spacing is 1 % wider and
// 0.5 % shorter than the sweep states, and whose axes meet at 89.7 deg, are fitted with the
// spacing and skew solved (pose, delay, spacing and skew recovered), or with them held, which
// the report flags with where the data would put them.
TEST(SolveWireCalibration, SpacingAndSkewSolvedOrHeldAndReported) {
  const std::vector<Wire> wires = TestWires();
  WireCalibrationInput input;
  input.pixel_spacing_mm = {38.0 / 256, 50.0 / 256};
  input.X_PI_prior = AssumedXpi();
  ImagePlane truth;
  truth.X_PI = ApplyCalibrationDelta(AssumedXpi(), Error(2, -1, 1, 1.5, -2, 1));
  truth.pixel_spacing_mm = {input.pixel_spacing_mm[0] * 1.01, input.pixel_spacing_mm[1] * 0.995};
  truth.skew_deg = 0.3;
  const double delay = 0.04;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 0.1);
  std::vector<std::vector<WireEcho>> echoes;
  for (int k = 0; k / 30.0 <= 6; ++k) {
    const double t = k / 30.0;
    auto flange = [&](double tt) { return Eigen::Isometry3d(RichMotion(tt) * AssumedXpi().inverse()); };
    input.times_s.push_back(t);
    input.X_WP.push_back(flange(t + delay));
    const Eigen::Isometry3d X_WI = flange(t) * truth.X_PI;
    std::vector<WireEcho> frame;
    for (const Wire& w : wires) {
      Eigen::Vector2d uv;
      if (!WireCrossingPx(w, X_WI, truth, &uv) || uv.x() < 0 || uv.y() < 0 || uv.x() > 255 || uv.y() > 255) continue;
      WireEcho e;
      e.u_px = uv.x() + n(rng);
      e.v_px = uv.y() + n(rng);
      frame.push_back(e);
    }
    echoes.push_back(frame);
  }
  WireCalibrationSolverConfig solve;
  solve.pixel_spacing = SolveChoice::kSolve;
  const WireCalibrationResult r = SolveWireCalibration(input, wires, echoes, solve, "synthetic");
  EXPECT_TRUE(r.spacing_solved && r.skew_solved);  // skew auto: as the spacing
  EXPECT_NEAR(r.plane.pixel_spacing_mm[0] / truth.pixel_spacing_mm[0], 1, 2e-4);
  EXPECT_NEAR(r.plane.pixel_spacing_mm[1] / truth.pixel_spacing_mm[1], 1, 2e-4);
  EXPECT_NEAR(r.plane.skew_deg, 0.3, 0.02);
  EXPECT_LT(ImagePointDistanceMm(r.plane, truth, 256, 256), 0.05);
  EXPECT_NEAR(r.pose_time_offset_s, -delay, 0.5e-3);
  EXPECT_TRUE(r.held_confounding.empty());
  // Held (auto: the sweep states its spacing): the estimate is off, and the report says by how much
  // the data would move the spacing and the skew.
  const WireCalibrationResult h = SolveWireCalibration(input, wires, echoes, WireCalibrationSolverConfig{}, "synthetic");
  EXPECT_FALSE(h.spacing_solved);
  ASSERT_EQ(h.held_confounding.size(), 2u);
  const HeldConfounding& spacing = h.held_confounding[0];
  ASSERT_EQ(spacing.names, (std::vector<std::string>{"pixel_spacing_x", "pixel_spacing_y"}));
  EXPECT_TRUE(spacing.significant);
  EXPECT_NEAR(spacing.preferred[0], 1.0, 0.05);
  EXPECT_NEAR(spacing.preferred[1], -0.5, 0.05);
  EXPECT_EQ(h.held_confounding[1].names, (std::vector<std::string>{"skew"}));
  EXPECT_NEAR(h.held_confounding[1].preferred[0], 0.3, 0.05);
  EXPECT_GT(ImagePointDistanceMm(h.plane, truth, 256, 256), 0.2);
}

TEST(CalibrationDelta, InvertsApplyCalibrationDelta) {
  const CalibrationVector d = Error(1.5, -2, 0.3, 4, -1, 2);
  const Eigen::Isometry3d X = ApplyCalibrationDelta(AssumedXpi(), d);
  const CalibrationVector back = CalibrationDelta(AssumedXpi(), X);
  EXPECT_LT((back - d).norm(), 1e-9);
}

}  // namespace
}  // namespace bifurc
