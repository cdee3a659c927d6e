#include "sim/robot/scan_simulator.h"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/pose.h"
#include "sim/robot/internal/arm_control.h"
#include "sim/robot/internal/mujoco_support.h"
#include "sim/robot/internal/robot_sweep.h"

namespace bifurc {

namespace {

using namespace robot_sweep;  // the shared sweep helpers (robot_sweep.h)
using internal::kDeg;
using internal::kPi;

// Integral of Smooth from 0 to s (Smooth as a velocity profile: the distance covered).
double SmoothIntegral(double s) { return s * s * s * s * (2.5 + s * (-3 + s)); }

// The random streams of the scan's faults (the calibration run's are 21, 22, 23).
constexpr robot_sweep::FaultStreams kScanFaultStreams{11, 12, 13};

// The desired face-site motion: a time-parametrised sequence of phases.
struct Target {
  bool joint_space = false;
  JointVector q{};                    // joint-space phases
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // Cartesian phases: face position
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // and velocity
  bool sweeping = false;              // in the ramps or the constant-speed part
};

struct Plan {
  JointVector q_home{}, q_above{};
  Eigen::Matrix3d R_WS;               // constant face orientation of the Cartesian phases
  Eigen::Vector3d p_above, p_contact, dir_W, up_W;
  double speed = 0, ramp_dist = 0, length = 0, descend_speed = 0;
  double lift = 0;
  // Phase end times (s).
  double t_approach = 0, t_hold = 0, t_descend = 0, t_settle = 0, t_ramp_up = 0, t_sweep = 0,
         t_ramp_down = 0, t_lift = 0;
  double press_depth = 0, press_period = 1;  // the press-and-release swing (m, s)
  int n_frames = 0;             // images of the constant-speed part
  long sweep_start_step = 0;    // the physics step of the first image
  double t_end = 0;             // the servo loop's end (s)

  Target At(double t) const {
    Target x;
    if (robot_sweep::ApproachAndDescend(t, q_home, q_above, t_approach, t_hold, t_descend, p_above,
                                        p_contact, &x))
      return x;
    if (t <= t_settle) {
      x.p_W = p_contact;
    } else if (t <= t_ramp_up) {
      // Smooth acceleration: v = speed * Smooth(tau / T), covering ramp_dist = speed T / 2.
      const double T = t_ramp_up - t_settle, s = (t - t_settle) / T;
      x.p_W = p_contact + dir_W * (speed * T * SmoothIntegral(s));
      x.v_W = dir_W * (speed * Smooth(s));
      x.sweeping = true;
    } else if (t <= t_sweep) {
      x.p_W = p_contact + dir_W * (ramp_dist + speed * (t - t_ramp_up));
      x.v_W = dir_W * speed;
      x.sweeping = true;
    } else if (t <= t_ramp_down) {
      const double T = t_ramp_down - t_sweep, s = (t - t_sweep) / T;
      x.p_W = p_contact + dir_W * (ramp_dist + length + speed * T * (s - SmoothIntegral(s)));
      x.v_W = dir_W * (speed * (1 - Smooth(s)));
      x.sweeping = true;
    } else {
      const Eigen::Vector3d p_end = p_contact + dir_W * (2 * ramp_dist + length);
      const double T = t_lift - t_ramp_down, s = std::min(1.0, (t - t_ramp_down) / T);
      x.p_W = p_end + Smooth(s) * lift * up_W;
      x.v_W = Eigen::Vector3d(SmoothRate(s) / T * lift * up_W);
    }
    if (press_depth > 0 && t > t_ramp_up && t < t_ramp_down) AddPress(t, &x);
    return x;
  }

  // The press-and-release swing, from the first image (t_ramp_up) on: d (1 - cos(2 pi tau / P)) / 2
  // into the skin, tapered out over the ramp-down so that the lift starts where it did.
  void AddPress(double t, Target* x) const {
    const double w = 2 * kPi / press_period, tau = t - t_ramp_up;
    double g = press_depth * 0.5 * (1 - std::cos(w * tau)), g_rate = press_depth * 0.5 * w * std::sin(w * tau);
    if (t > t_sweep) {
      const double T = t_ramp_down - t_sweep, s = (t - t_sweep) / T;
      g_rate = g_rate * (1 - Smooth(s)) - g * SmoothRate(s) / T;
      g *= 1 - Smooth(s);
    }
    x->p_W -= up_W * g;
    x->v_W -= up_W * g_rate;
  }
};

// Sum of normal forces of the contacts between two geoms, and whether any exists.
std::pair<bool, double> ContactBetween(const mjModel* m, const mjData* d, int g1, int g2) {
  bool any = false;
  double f = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!((c.geom1 == g1 && c.geom2 == g2) || (c.geom1 == g2 && c.geom2 == g1))) continue;
    if (c.dist > 0) continue;
    any = true;
    mjtNum f6[6];
    mj_contactForce(m, d, i, f6);
    f += f6[0];
  }
  return {any, f};
}

// The sweep's plan in W, through the nominal leg pose X_WL (the robot does not see subject
// motion): the face orientation (x_S lateral, y_S into the skin, z_S along the sweep, tilted
// about x_S), the waypoints and the phase times; q_above is left to CheckReachable.
Plan PlanSweep(const RobotConfig& robot, const ScanConfig& scan, const Eigen::Isometry3d& X_WL,
               double dt) {
  const Eigen::Vector3d dir_L = V3(scan.direction_in_L).normalized();
  Eigen::Matrix3d R_LS;
  R_LS.col(2) = dir_L;
  R_LS.col(1) = -Eigen::Vector3d::UnitZ();
  R_LS.col(0) = R_LS.col(1).cross(R_LS.col(2));
  R_LS = R_LS * Eigen::AngleAxisd(scan.tilt_deg * kDeg, Eigen::Vector3d::UnitX());

  Plan plan;
  for (int i = 0; i < 6; ++i) plan.q_home[i] = robot.home_joints_deg[i] * kDeg;
  plan.R_WS = X_WL.linear() * R_LS;
  plan.dir_W = X_WL.linear() * dir_L;
  plan.up_W = X_WL.linear() * Eigen::Vector3d::UnitZ();
  plan.speed = scan.speed_mm_s * 1e-3;
  plan.length = scan.length_mm * 1e-3;
  plan.lift = (scan.lift_height_mm + scan.contact_depth_mm) * 1e-3;
  const double ramp_time = std::ceil(scan.ramp_time_s / dt - 1e-9) * dt;
  plan.ramp_dist = 0.5 * plan.speed * ramp_time;
  const Eigen::Vector3d p_start_W = X_WL * Eigen::Vector3d(V3(scan.start_in_L_mm) * 1e-3);  // on the skin plane
  const Eigen::Vector3d p_start_contact = p_start_W - plan.up_W * scan.contact_depth_mm * 1e-3;
  plan.p_contact = p_start_contact - plan.dir_W * plan.ramp_dist;
  plan.p_above = plan.p_contact + plan.up_W * (scan.approach_height_mm + scan.contact_depth_mm) * 1e-3;
  const double descend = (scan.approach_height_mm + scan.contact_depth_mm) * 1e-3;
  const double descend_v = scan.descend_speed_mm_s * 1e-3;
  plan.t_approach = scan.approach_time_s;
  plan.t_hold = plan.t_approach + 0.2;
  plan.t_descend = plan.t_hold + 1.875 * descend / descend_v;  // quintic peak speed = descend_v
  // The constant-speed part starts on a whole step, so that every image is on a step.
  const double t_ramp_up_raw = plan.t_descend + scan.settle_time_s + ramp_time;
  plan.sweep_start_step = static_cast<long>(std::ceil(t_ramp_up_raw / dt - 1e-9));
  plan.t_ramp_up = plan.sweep_start_step * dt;
  plan.t_settle = plan.t_ramp_up - ramp_time;
  plan.n_frames =
      static_cast<int>(std::floor(scan.length_mm / scan.speed_mm_s * scan.frame_rate_hz + 1e-9)) + 1;
  plan.length = (plan.n_frames - 1) / scan.frame_rate_hz * plan.speed;  // the imaged length
  plan.t_sweep = plan.t_ramp_up + plan.length / plan.speed;
  plan.t_ramp_down = plan.t_sweep + ramp_time;
  plan.t_lift = plan.t_ramp_down + 1.875 * plan.lift / descend_v;
  plan.t_end = plan.t_lift + 0.1;
  plan.press_depth = scan.press_depth_mm * 1e-3;
  plan.press_period = scan.press_period_s;
  return plan;
}

// Reachability: IK through the waypoints (from home), each within 0.5 mm and 0.5 deg; sets
// plan->q_above. InputError naming the pose the UR3e cannot reach.
void CheckReachable(const mjModel* m, mjData* scratch, int face_site, const Eigen::Isometry3d& X_WL,
                    Plan* plan) {
  JointVector q = plan->q_home;
  auto reach = [&](const Eigen::Vector3d& p, const char* what) {
    const auto [ep, er] = SolveIk(m, scratch, face_site, p, plan->R_WS, &q);
    if (ep > 0.5e-3 || er > 0.5 * kDeg) {
      std::ostringstream os;
      os << std::setprecision(3) << "scan: the UR3e cannot reach the " << what
         << " pose: face centre at p_W = " << Mm(p) << ", p_L = " << Mm(X_WL.inverse() * p)
         << " (IK residual " << ep * 1e3 << " mm, " << er / kDeg
         << " deg); move robot.leg.origin_in_base_mm or scan.start_in_L_mm";
      throw InputError(os.str());
    }
  };
  reach(plan->p_above, "approach (above the start)");
  plan->q_above = q;
  reach(plan->p_contact, "contact (start of the lead-in)");
  const double total = 2 * plan->ramp_dist + plan->length;
  for (double s = 0.005; s < total; s += 0.005) reach(plan->p_contact + plan->dir_W * s, "sweep");
  // scan.press_depth_mm: the swing's deepest face positions too.
  if (plan->press_depth > 0)
    for (double s = 0.005; s < total; s += 0.02)
      reach(plan->p_contact + plan->dir_W * s - plan->up_W * plan->press_depth, "pressed (scan.press_depth_mm)");
  reach(plan->p_contact + plan->dir_W * total, "sweep end");
  reach(plan->p_contact + plan->dir_W * total + plan->up_W * plan->lift, "lift-off");
}

}  // namespace

ScanResult SimulateScan(const RobotConfig& robot, const ScanConfig& scan, uint64_t seed,
                        const ScanOptions& options) {
  const ScanFaultsConfig& faults = scan.faults;
  ScanResult result;

  // Rates: whole physics steps per image frame.
  const double dt = 1.0 / robot.physics_rate_hz;
  const long steps_per_frame = robot_sweep::StepsPerFrame(robot.physics_rate_hz, scan.frame_rate_hz);

  // Scene.
  result.mjcf = BuildScanSceneMjcf(robot, options.scene);
  const SweepModel sim = LoadSweepModel(result.mjcf);
  const mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  mjData* scratch = sim.scratch.get();
  const int face_site = sim.face_site, flange_site = sim.flange_site;
  const int lens_geom = mujoco_support::RequireId(m, mjOBJ_GEOM, scene_names::kLensGeom);
  const int leg_geom = mujoco_support::RequireId(m, mjOBJ_GEOM, scene_names::kLegGeom);
  const int leg_body = mujoco_support::RequireId(m, mjOBJ_BODY, scene_names::kLegBody);
  const int leg_mocap = m->body_mocapid[leg_body];
  BIFURC_CHECK(m->nq == 6 && m->nv == 6 && m->nu == 12 && leg_mocap >= 0);

  const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
  result.X_WL_nominal = X_WL;
  Plan plan = PlanSweep(robot, scan, X_WL, dt);
  CheckReachable(m, scratch, face_site, X_WL, &plan);
  const int n_frames = plan.n_frames;
  const long sweep_start_step = plan.sweep_start_step;
  const double t_end = plan.t_end;

  // Calibration: the assumed X_PI (sweep.yaml) and the true one.
  robot_sweep::SetImageCalibration(robot.probe, options.image, faults, &result);

  // Subject motion: displacement of the leg in L, zero at the first image.
  const double t_first_image = plan.t_ramp_up;
  Eigen::Vector3d motion_dir = Eigen::Vector3d::Zero();
  if (faults.subject_motion != SubjectMotion::kNone)
    motion_dir = V3(faults.motion_direction_in_L).normalized();
  auto leg_pose_at = [&](double t) {
    double s = 0;
    if (faults.subject_motion == SubjectMotion::kDrift) s = faults.drift_mm_s * (t - t_first_image);
    if (faults.subject_motion == SubjectMotion::kPeriodic)
      s = faults.amplitude_mm * std::sin(2 * kPi * (t - t_first_image) / faults.period_s);
    return Eigen::Isometry3d(X_WL * Eigen::Translation3d(motion_dir * s * 1e-3));
  };
  auto set_leg = [&](double t) {
    const Eigen::Isometry3d X = leg_pose_at(t);
    const Eigen::Quaterniond q(X.linear());
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * leg_mocap + i] = X.translation()[i];
    d->mocap_quat[4 * leg_mocap + 0] = q.w();
    d->mocap_quat[4 * leg_mocap + 1] = q.x();
    d->mocap_quat[4 * leg_mocap + 2] = q.y();
    d->mocap_quat[4 * leg_mocap + 3] = q.z();
  };

  // The servo loop: the leg moves with the subject; tracking and contact are checked while
  // sweeping, and the images taken every steps_per_frame steps from the sweep's start.
  result.frames.resize(n_frames);
  double force_sum = 0;
  robot_sweep::ServoLoop<Target> loop = robot_sweep::ServoLoopFor<Target>(
      m, d, face_site, robot, t_end, options.state_rate_hz, plan.q_home);
  loop.target_at = [&plan](double t) { return plan.At(t); };
  loop.servo_of = [&plan](const Target& target) {
    arm_control::ServoTarget servo;
    servo.joint_space = target.joint_space;
    servo.q = target.q;
    servo.p_W = target.p_W;
    servo.v_W = target.v_W;
    servo.R_WS = plan.R_WS;
    return servo;
  };
  loop.move_subject = set_leg;
  loop.subject_pose = leg_pose_at;
  loop.after_step = [&](long step, double t_next, const Target& target) {
    // Tracking and contact while sweeping (needs the kinematics of the new state).
    if (!target.sweeping) return;
    mj_fwdPosition(m, d);
    const Eigen::Isometry3d X_WS = SitePose(d, face_site);
    const double e_p = (target.p_W - X_WS.translation()).norm();
    const double e_r = RotationError(plan.R_WS, X_WS.linear()).norm();
    result.stats.max_tracking_error_mm = std::max(result.stats.max_tracking_error_mm, e_p * 1e3);
    result.stats.max_orientation_error_deg = std::max(result.stats.max_orientation_error_deg, e_r / kDeg);
    const Eigen::Isometry3d X_WL_now = leg_pose_at(t_next);
    if (e_p * 1e3 > robot.max_tracking_error_mm) {
      std::ostringstream os;
      os << std::setprecision(4) << "scan: probe tracking error " << e_p * 1e3 << " mm at t = "
         << t_next << " s exceeds robot.max_tracking_error_mm: target face centre p_W = "
         << Mm(target.p_W) << ", actual " << Mm(X_WS.translation());
      throw InputError(os.str());
    }
    const auto [in_contact, force] = ContactBetween(m, d, lens_geom, leg_geom);
    const long frame_steps = step - sweep_start_step;
    const bool imaging = frame_steps >= 0 && frame_steps % steps_per_frame == 0 &&
                         frame_steps / steps_per_frame < n_frames;
    if (!in_contact && step >= sweep_start_step && t_next <= plan.t_sweep + 1e-9) {
      std::ostringstream os;
      os << std::setprecision(4) << "scan: the probe left skin contact at t = " << t_next
         << " s: face centre at p_W = " << Mm(X_WS.translation())
         << ", p_L = " << Mm(X_WL_now.inverse() * X_WS.translation())
         << " (check scan.contact_depth_mm, scan.direction_in_L and robot.leg.size_mm)";
      throw InputError(os.str());
    }
    if (!imaging) return;
    // An image frame: the true image-plane pose (MuJoCo's flange and the true calibration).
    const int k = static_cast<int>(frame_steps / steps_per_frame);
    ScanFrame& f = result.frames[k];
    f.frame = k;
    f.image_time_s = t_next;
    f.X_WI_true = SitePose(d, flange_site) * result.X_PI_true;
    f.X_WL_true = X_WL_now;
    f.contact_force_n = force;
    f.face_depth_mm = -(X_WL_now.inverse() * X_WS.translation()).z() * 1e3;
    force_sum += force;
  };
  const std::vector<JointVector> history = robot_sweep::RunServoLoop(loop, &result);
  result.stats.mean_contact_force_n = force_sum / n_frames;

  // Reported poses: each fault from its own stream, drawn for every frame in order.
  robot_sweep::ReportPoses(faults, seed, kScanFaultStreams, history, dt, "run", &result.frames);
  return result;
}

Eigen::Isometry3d TrueImageInProbe(const RobotConfig& robot, const ScanConfig& scan, const ScanImageConfig& image) {
  ScanResult r;
  robot_sweep::SetImageCalibration(robot.probe, image, scan.faults, &r);
  return r.X_PI_true;
}

RecordedSweep ToRecordedSweep(const ScanResult& result, const std::string& dir) {
  RecordedSweep sweep;
  sweep.dir = dir;
  sweep.header = result.header;
  for (const ScanFrame& f : result.frames) {
    if (f.dropped) continue;
    SweepFrame row;
    row.frame = f.frame;
    row.time_s = f.image_time_s;
    row.X_WP = f.X_WP_reported;
    sweep.frames.push_back(row);
  }
  return sweep;
}

namespace {
// One frames.csv row per recorded (not dropped) frame, with the pose `member` of the frame.
std::vector<SweepFrame> PoseRows(const ScanResult& result, Eigen::Isometry3d ScanFrame::*member) {
  std::vector<SweepFrame> rows;
  for (const ScanFrame& f : result.frames) {
    if (f.dropped) continue;
    SweepFrame row;
    row.frame = f.frame;
    row.time_s = f.image_time_s;
    row.X_WP = f.*member;
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

std::vector<SweepFrame> TrueImagePoseRows(const ScanResult& result) {
  return PoseRows(result, &ScanFrame::X_WI_true);
}

std::vector<SweepFrame> LegPoseRows(const ScanResult& result) {
  return PoseRows(result, &ScanFrame::X_WL_true);
}

}  // namespace bifurc
