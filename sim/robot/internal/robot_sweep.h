#pragma once
/// @file
/// What every robot sweep shares, the anatomy scan (sim/robot/scan_simulator.cc) and the
/// calibration trajectory (sim/calibration/calibration_scan.cc): the image rate in whole physics
/// steps, the image calibration (assumed and true X_PI), the servo loop over MuJoCo, and the
/// reported poses with their faults (lag, jitter, encoder noise, drops). Each sweep brings its own
/// plan, and its own checks and imaging in the loop's per-step callback. Internal to sim/.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "sim/robot/internal/arm_control.h"
#include "sim/robot/internal/mujoco_support.h"
#include "sim/robot/robot_config.h"
#include "sim/robot/scan_result.h"
#include "sim/robot/scan_scene.h"

namespace bifurc::robot_sweep {

// What a sweep's code uses of the MuJoCo and arm-control helpers (`using namespace robot_sweep`).
using arm_control::RotationError;
using arm_control::SitePose;
using arm_control::SolveIk;
using mujoco_support::DataPtr;
using mujoco_support::ModelPtr;

/// A sweep's MuJoCo model of its scene (BuildScanSceneMjcf), its state, a scratch state for IK
/// and the probe's face and flange sites.
struct SweepModel {
  ModelPtr model;
  DataPtr data, scratch;
  int face_site = -1, flange_site = -1;
};
SweepModel LoadSweepModel(const std::string& mjcf);

Eigen::Vector3d V3(const std::array<double, 3>& a);

/// "(x, y, z) mm" with one decimal, values that round to zero as 0.0.
std::string Mm(const Eigen::Vector3d& p_m);

/// Smoothstep of order 5 on [0, 1] and its rate.
inline double Smooth(double s) { return s * s * s * (10 + s * (-15 + 6 * s)); }
inline double SmoothRate(double s) { return 30 * s * s * (1 - s) * (1 - s); }

/// The phases every robot trajectory opens with, into `x` (a Target with joint_space, q, p_W and
/// v_W): joint space from `q_home` to `q_above` until `t_approach`, holding `p_above` until
/// `t_hold`, then a smooth descent to `p_contact` until `t_descend`. False after `t_descend`.
template <typename Target>
bool ApproachAndDescend(double t, const JointVector& q_home, const JointVector& q_above,
                        double t_approach, double t_hold, double t_descend,
                        const Eigen::Vector3d& p_above, const Eigen::Vector3d& p_contact, Target* x) {
  if (t <= t_approach) {
    const double s = Smooth(std::clamp(t / t_approach, 0.0, 1.0));
    x->joint_space = true;
    for (int i = 0; i < 6; ++i) x->q[i] = q_home[i] + s * (q_above[i] - q_home[i]);
  } else if (t <= t_hold) {
    x->p_W = p_above;
  } else if (t <= t_descend) {
    const double T = t_descend - t_hold, s = (t - t_hold) / T;
    x->p_W = p_above + Smooth(s) * (p_contact - p_above);
    x->v_W = SmoothRate(s) / T * (p_contact - p_above);
  } else {
    return false;
  }
  return true;
}

/// The rotation exp([w]x) (identity for |w| below 1e-15 rad).
Eigen::Matrix3d ExpRot(const Eigen::Vector3d& w);

/// Physics steps per image frame; InputError unless physics_rate_hz is a whole multiple of
/// frame_rate_hz.
long StepsPerFrame(int physics_rate_hz, double frame_rate_hz);

/// The assumed X_PI (from the probe body and the image grid, into the header) and the true one
/// (with scan.faults' calibration error), and the header's image grid.
void SetImageCalibration(const ProbeBodyConfig& probe, const ScanImageConfig& image, const ScanFaultsConfig& faults,
                         ScanResult* result);

/// The servo loop: `total_steps` physics steps of `dt` from `q_home` at rest. Each step runs
/// mj_step1, servoes the face site towards `target_at(t)` (arm_control::ServoStep), moves the
/// subject (`move_subject`, before mj_step2; may be empty), mj_step2, then records the joints
/// (the returned history: index i at time i * dt), a state sample every `state_every` steps
/// (`subject_pose` for its X_WL) and calls `after_step(step, t, target)`, where the sweep checks
/// tracking and contact and takes its images. Fills the stats' times, step count and warnings.
template <typename Target>
struct ServoLoop {
  const mjModel* m = nullptr;
  mjData* d = nullptr;
  int face_site = -1;
  double dt = 0, gain = 0, damping = 0;
  long total_steps = 0, state_every = 0;
  JointVector q_home{};
  std::function<Target(double)> target_at;
  std::function<arm_control::ServoTarget(const Target&)> servo_of;
  std::function<void(double)> move_subject;
  std::function<Eigen::Isometry3d(double)> subject_pose;
  std::function<void(long, double, const Target&)> after_step;
};

/// A loop of `robot`'s physics rate and servo gains over [0, t_end] from `q_home`, sampling the
/// state at `state_rate_hz` (0: never); the sweep sets the callbacks.
template <typename Target>
ServoLoop<Target> ServoLoopFor(const mjModel* m, mjData* d, int face_site, const RobotConfig& robot, double t_end,
                               double state_rate_hz, const JointVector& q_home) {
  ServoLoop<Target> loop;
  loop.m = m;
  loop.d = d;
  loop.face_site = face_site;
  loop.dt = 1.0 / robot.physics_rate_hz;
  loop.gain = robot.ik_gain_per_s;
  loop.damping = robot.ik_damping;
  loop.total_steps = static_cast<long>(std::ceil(t_end / loop.dt));
  loop.state_every = state_rate_hz > 0 ? std::max(1L, std::lround(robot.physics_rate_hz / state_rate_hz)) : 0;
  loop.q_home = q_home;
  return loop;
}

/// Places the arm at q_home at rest (and the subject at t = 0), as the loop starts.
void StartAtHome(const mjModel* m, mjData* d, const JointVector& q_home, const std::function<void(double)>& move_subject);

template <typename Target>
std::vector<JointVector> RunServoLoop(const ServoLoop<Target>& loop, ScanResult* result) {
  StartAtHome(loop.m, loop.d, loop.q_home, loop.move_subject);
  JointVector q_cmd = loop.q_home;
  std::vector<JointVector> history;  // joint angles after step i, at time i * dt
  history.reserve(loop.total_steps + 1);
  history.push_back(loop.q_home);
  if (loop.state_every) result->states.push_back({0.0, loop.q_home, loop.subject_pose(0)});
  const auto wall_start = std::chrono::steady_clock::now();
  for (long step = 1; step <= loop.total_steps; ++step) {
    const double t_next = step * loop.dt;
    // Positions, velocities and bias forces of the current state.
    mj_step1(loop.m, loop.d);
    const Target target = loop.target_at(t_next);
    arm_control::ServoStep(loop.m, loop.d, loop.face_site, loop.servo_of(target), loop.gain, loop.damping, loop.dt,
                           &q_cmd);
    if (loop.move_subject) loop.move_subject(t_next);
    mj_step2(loop.m, loop.d);
    mujoco_support::CheckWarnings(loop.d);
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = loop.d->qpos[i];
    history.push_back(q);
    if (loop.state_every && step % loop.state_every == 0)
      result->states.push_back({t_next, q, loop.subject_pose(t_next)});
    loop.after_step(step, t_next, target);
  }
  result->stats.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result->stats.simulated_time_s = loop.total_steps * loop.dt;
  result->stats.physics_steps = loop.total_steps;
  result->stats.warnings = mujoco_support::TakeWarnings();
  return history;
}

/// The random streams of one sweep's faults (distinct per kind of sweep, so that a calibration
/// and a scan of one scenario draw independent noise).
struct FaultStreams {
  uint32_t jitter = 0, encoder = 0, drop = 0;
};

/// The reported poses of every frame: each fault from its own stream of `seed`, drawn for every
/// frame in order (drop, lag + jitter, encoder noise), the joints interpolated from `history`
/// at the pose time and the DH forward kinematics of the measured joints. `run` names the run
/// in the error for a pose time outside it.
void ReportPoses(const ScanFaultsConfig& faults, uint64_t seed, const FaultStreams& streams,
                 const std::vector<JointVector>& history, double dt, const std::string& run,
                 std::vector<ScanFrame>* frames);

}  // namespace bifurc::robot_sweep
