#include "sim/calibration/calibration_scan.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <random>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "sim/calibration/face_path.h"
#include "sim/calibration/wire_phantom.h"
#include "sim/robot/internal/arm_control.h"
#include "sim/robot/internal/mujoco_support.h"
#include "sim/robot/internal/robot_sweep.h"

namespace bifurc {

namespace {

using namespace robot_sweep;  // the shared sweep helpers (robot_sweep.h)
using internal::kDeg;
using internal::kPi;

// Random streams of the calibration recording's faults: distinct from the anatomy scan's
// (11, 12, 13), so a calibration and a scan of one scenario draw independent noise.
constexpr robot_sweep::FaultStreams kCalibrationFaultStreams{21, 22, 23};
// A face pose of the plan.
struct Waypoint {
  Eigen::Vector3d p_W;
  Eigen::Matrix3d R_WS;
};

// The servo's target (joint-space or face pose, velocity and angular velocity) and where it is.
struct Target : arm_control::ServoTarget {
  int segment = -1;  // index of the trajectory segment, -1 outside
};

// The desired face motion at time t: approach and descent, then the face path's segments.
struct Plan {
  JointVector q_home{}, q_above{};
  Waypoint above, start;
  std::optional<FacePath> path;
  double t_approach = 0, t_hold = 0, t_descend = 0;

  Target At(double t) const {
    Target x;
    x.R_WS = start.R_WS;
    if (robot_sweep::ApproachAndDescend(t, q_home, q_above, t_approach, t_hold, t_descend, above.p_W,
                                        start.p_W, &x))
      return x;
    const FacePose f = path->At(t);
    x.p_W = f.p;
    x.R_WS = f.R;
    x.v_W = f.v;
    x.w_W = f.w;
    x.segment = f.segment;
    return x;
  }
};

}  // namespace

ScanResult SimulateCalibrationScan(const RobotConfig& robot, const CalibrationSectionConfig& cal,
                                   const ScanConfig& scan, uint64_t seed,
                                   const ScanOptions& options) {
  const CalibrationTrajectoryConfig& tr = cal.trajectory;
  const ScanFaultsConfig& faults = scan.faults;
  ScanResult result;

  // Rates: whole physics steps per image frame.
  const double dt = 1.0 / robot.physics_rate_hz;
  const long steps_per_frame = robot_sweep::StepsPerFrame(robot.physics_rate_hz, scan.frame_rate_hz);

  // Scene: the scan scene with the leg box moved down to be the tank floor (never touched).
  const Eigen::Isometry3d X_WT = TankPoseInBase(cal.phantom);
  RobotConfig scene_robot = robot;
  const Eigen::Vector3d floor_W = X_WT * Eigen::Vector3d(0, 0, -cal.phantom.water_depth_mm * 1e-3);
  scene_robot.leg.origin_in_base_mm = {floor_W.x() * 1e3, floor_W.y() * 1e3, floor_W.z() * 1e3};
  scene_robot.leg.rpy_deg = cal.phantom.rpy_deg;
  scene_robot.leg.top_centre_in_L_mm = {0, 0};
  scene_robot.leg.size_mm = {200, 200, 40};
  result.mjcf = BuildScanSceneMjcf(scene_robot, options.scene);
  const SweepModel sim = LoadSweepModel(result.mjcf);
  const mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  mjData* scratch = sim.scratch.get();
  const int face_site = sim.face_site, flange_site = sim.flange_site;
  BIFURC_CHECK(m->nq == 6 && m->nv == 6 && m->nu == 12);
  result.X_WL_nominal = X_WT;

  // Waypoints: the start face frame S0 looks down (y_S = -z_T), lateral x_T, elevation y_T.
  Plan plan;
  for (int i = 0; i < 6; ++i) plan.q_home[i] = robot.home_joints_deg[i] * kDeg;
  const Eigen::Vector3d start_T = V3(tr.start_in_T_mm) * 1e-3;
  const Eigen::Vector3d up_W = X_WT.linear() * Eigen::Vector3d::UnitZ();
  plan.start = {X_WT * start_T, X_WT.linear() * StartFaceRotation()};
  plan.above = {plan.start.p_W + up_W * tr.approach_height_mm * 1e-3, plan.start.R_WS};

  // Times: approach, hold, descend, settle, then the segments from a whole step.
  plan.t_approach = tr.approach_time_s;
  plan.t_hold = plan.t_approach + 0.2;
  plan.t_descend = plan.t_hold + 1.875 * tr.approach_height_mm / tr.descend_speed_mm_s;
  const long first_step =
      static_cast<long>(std::ceil((plan.t_descend + tr.settle_time_s) / dt - 1e-9));
  plan.path.emplace(tr, X_WT, first_step * dt);
  const FacePath& path = *plan.path;
  const double t_end = path.end_s() + 0.5;

  // Reachability: IK from home through above, start and 8 points of every segment.
  {
    JointVector q = plan.q_home;
    auto reach = [&](const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const std::string& what) {
      const auto [ep, er] = SolveIk(m, scratch, face_site, p, R, &q);
      if (ep > 0.5e-3 || er > 0.5 * kDeg) {
        std::ostringstream os;
        os << std::setprecision(3) << "calibration.trajectory: the UR3e cannot reach the " << what
           << " pose: face centre at p_W = " << Mm(p) << ", p_T = " << Mm(X_WT.inverse() * p)
           << " (IK residual " << ep * 1e3 << " mm, " << er / kDeg
           << " deg); move calibration.phantom.origin_in_base_mm or change the segment";
        throw InputError(os.str());
      }
    };
    reach(plan.above.p_W, plan.above.R_WS, "approach (above the start)");
    plan.q_above = q;
    reach(plan.start.p_W, plan.start.R_WS, "start");
    for (int i = 0; i < path.segments(); ++i)
      for (int k = 1; k <= 8; ++k) {
        const Target x = plan.At(path.SegmentStart(i) + path.SegmentDuration(i) * k / 8.0);
        reach(x.p_W, x.R_WS, "segments[" + std::to_string(i) + "]");
      }
  }

  // Calibration: the assumed X_PI (sweep.yaml) and the true one, as in SimulateScan.
  robot_sweep::SetImageCalibration(robot.probe, options.image, faults, &result);

  // Image frames: every steps_per_frame steps from the first segment, in recorded segments.
  std::vector<long> image_steps;
  for (long k = 0;; ++k) {
    const long step = first_step + k * steps_per_frame;
    const double ti = step * dt;
    if (ti > path.end_s() + 1e-9) break;
    const Target x = plan.At(ti);
    const int seg = x.segment >= 0 ? x.segment : static_cast<int>(tr.segments.size()) - 1;
    if (tr.segments[seg].record) image_steps.push_back(step);
  }
  if (image_steps.empty())
    throw InputError(
        "calibration.trajectory.segments: no image falls in a segment with record: true");
  result.frames.resize(image_steps.size());

  // The servo loop over the fixed tank: tracking checked during the segments, the images
  // taken at their steps.
  size_t next_image = 0;
  robot_sweep::ServoLoop<Target> loop = robot_sweep::ServoLoopFor<Target>(
      m, d, face_site, robot, t_end, options.state_rate_hz, plan.q_home);
  loop.target_at = [&plan](double t) { return plan.At(t); };
  loop.servo_of = [](const Target& target) { return static_cast<const arm_control::ServoTarget&>(target); };
  loop.subject_pose = [&X_WT](double) { return X_WT; };
  loop.after_step = [&](long step, double t_next, const Target& target) {
    // Tracking during the segments; images at their steps.
    const bool image_now = next_image < image_steps.size() && step == image_steps[next_image];
    if (target.segment < 0 && !image_now) return;
    mj_fwdPosition(m, d);
    const Eigen::Isometry3d X_WS = SitePose(d, face_site);
    if (target.segment >= 0) {
      const double e_p = (target.p_W - X_WS.translation()).norm();
      const double e_r = RotationError(target.R_WS, X_WS.linear()).norm();
      result.stats.max_tracking_error_mm = std::max(result.stats.max_tracking_error_mm, e_p * 1e3);
      result.stats.max_orientation_error_deg = std::max(result.stats.max_orientation_error_deg, e_r / kDeg);
      if (e_p * 1e3 > robot.max_tracking_error_mm) {
        std::ostringstream os;
        os << std::setprecision(4) << "calibration.trajectory: probe tracking error " << e_p * 1e3
           << " mm at t = " << t_next << " s (segments[" << target.segment
           << "]) exceeds robot.max_tracking_error_mm: target face centre p_T = "
           << Mm(X_WT.inverse() * target.p_W) << "; slow the segment down";
        throw InputError(os.str());
      }
    }
    if (image_now) {
      ScanFrame& f = result.frames[next_image];
      f.frame = static_cast<int>(next_image);
      f.image_time_s = t_next;
      f.X_WI_true = SitePose(d, flange_site) * result.X_PI_true;
      f.X_WL_true = X_WT;
      f.face_depth_mm = -(X_WT.inverse() * X_WS.translation()).z() * 1e3;
      ++next_image;
    }
  };
  const std::vector<JointVector> history = robot_sweep::RunServoLoop(loop, &result);
  BIFURC_CHECK(next_image == image_steps.size());

  // Reported poses with the faults, each from its own stream, drawn for every frame in order.
  robot_sweep::ReportPoses(faults, seed, kCalibrationFaultStreams, history, dt, "calibration run", &result.frames);
  return result;
}

}  // namespace bifurc
