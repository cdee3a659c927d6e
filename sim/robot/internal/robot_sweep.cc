#include "sim/robot/internal/robot_sweep.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc::robot_sweep {

using internal::kDeg;

SweepModel LoadSweepModel(const std::string& mjcf) {
  SweepModel s;
  s.model = mujoco_support::LoadModelFromString(mjcf);
  s.data = mujoco_support::MakeData(s.model.get());
  s.scratch = mujoco_support::MakeData(s.model.get());
  s.face_site = mujoco_support::RequireId(s.model.get(), mjOBJ_SITE, scene_names::kFaceSite);
  s.flange_site = mujoco_support::RequireId(s.model.get(), mjOBJ_SITE, scene_names::kFlangeSite);
  return s;
}

Eigen::Vector3d V3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

std::string Mm(const Eigen::Vector3d& p_m) {
  const Eigen::Vector3d p = p_m.unaryExpr([](double v) { return std::abs(v) < 5e-5 ? 0.0 : v; });
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "(" << p.x() * 1e3 << ", " << p.y() * 1e3 << ", " << p.z() * 1e3
     << ") mm";
  return os.str();
}

Eigen::Matrix3d ExpRot(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a < 1e-15 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

long StepsPerFrame(int physics_rate_hz, double frame_rate_hz) {
  const double spf_real = physics_rate_hz / frame_rate_hz;
  const long steps_per_frame = std::lround(spf_real);
  if (std::abs(spf_real - steps_per_frame) > 1e-9 || steps_per_frame < 1)
    throw InputError("robot.physics_rate_hz: must be a multiple of scan.frame_rate_hz (got " +
                     std::to_string(physics_rate_hz) + " and " + std::to_string(frame_rate_hz) + ")");
  return steps_per_frame;
}

void SetImageCalibration(const ProbeBodyConfig& probe, const ScanImageConfig& image, const ScanFaultsConfig& faults,
                         ScanResult* result) {
  const Eigen::Isometry3d X_PI_assumed = NominalImageInProbe(probe, image);
  Eigen::Isometry3d X_err = Eigen::Isometry3d::Identity();
  X_err.translation() = V3(faults.calibration_translation_mm) * 1e-3;
  X_err.linear() = ExpRot(V3(faults.calibration_rotation_deg) * kDeg);
  result->X_PI_true = X_PI_assumed * X_err;
  result->header.image_width_px = image.width_px;
  result->header.image_height_px = image.height_px;
  result->header.pixel_spacing_mm = {image.lateral_spacing_mm(), image.axial_spacing_mm()};
  result->header.X_PI = CalibrationConfig::FromPose(X_PI_assumed);
  result->header.pose_time_offset_s = 0;
}

void StartAtHome(const mjModel* m, mjData* d, const JointVector& q_home, const std::function<void(double)>& move_subject) {
  for (int i = 0; i < 6; ++i) d->qpos[i] = q_home[i];
  if (move_subject) move_subject(0);
  mj_forward(m, d);
}

namespace {

std::mt19937_64 Stream(uint64_t seed, uint32_t stream) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), stream};
  return std::mt19937_64(seq);
}

// Interpolated joint angles at time t from the per-step history (time i * dt).
JointVector JointsAt(const std::vector<JointVector>& history, double dt, double t, const std::string& run) {
  const double x = t / dt;
  const long i = static_cast<long>(std::floor(x));
  if (i < 0 || i + 1 >= static_cast<long>(history.size()))
    throw InputError("scan.faults: pose sample time " + std::to_string(t) + " s is outside the simulated " + run +
                     " (check pose_delay_ms and pose_jitter_ms)");
  const double s = x - i;
  JointVector q;
  for (int j = 0; j < 6; ++j) q[j] = (1 - s) * history[i][j] + s * history[i + 1][j];
  return q;
}

}  // namespace

void ReportPoses(const ScanFaultsConfig& faults, uint64_t seed, const FaultStreams& streams,
                 const std::vector<JointVector>& history, double dt, const std::string& run,
                 std::vector<ScanFrame>* frames) {
  std::mt19937_64 jitter_rng = Stream(seed, streams.jitter);
  std::mt19937_64 encoder_rng = Stream(seed, streams.encoder);
  std::mt19937_64 drop_rng = Stream(seed, streams.drop);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (ScanFrame& f : *frames) {
    const double jitter = unit_normal(jitter_rng);
    JointVector noise;
    for (double& n : noise) n = unit_normal(encoder_rng);
    f.dropped = uniform(drop_rng) < faults.drop_probability;
    f.pose_time_s = f.image_time_s + (faults.pose_delay_ms + faults.pose_jitter_ms * jitter) * 1e-3;
    f.q_true_rad = JointsAt(history, dt, f.pose_time_s, run);
    for (int i = 0; i < 6; ++i) f.q_measured_rad[i] = f.q_true_rad[i] + faults.encoder_noise_deg * kDeg * noise[i];
    f.X_WP_reported = Ur3eForwardKinematics(f.q_measured_rad);
  }
}

}  // namespace bifurc::robot_sweep
