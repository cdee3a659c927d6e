#include "sim/robot/insertion_reach.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "sim/robot/internal/arm_control.h"
#include "sim/robot/internal/mujoco_support.h"
#include "sim/robot/internal/robot_sweep.h"

namespace bifurc {

namespace {

using internal::kDeg;

constexpr const char* kGuideName = "needle_guide";

std::string GeomName(const mjModel* m, int geom) {
  const int adr = m->name_geomadr[geom];
  return adr >= 0 && m->names[adr] != '\0' ? std::string(m->names + adr) : "geom " + std::to_string(geom);
}

// One IK attempt from `q` to the commanded flange pose within the limits: the joints and the
// residual at them (recomputed after the last step).
struct Attempt {
  JointVector q{};
  double ep = 0, er = 0;
  bool converged() const { return ep <= kReachPositionToleranceM && er <= kReachOrientationToleranceRad; }
};

Attempt SolveFrom(const mjModel* m, mjData* d, int flange_site, const Eigen::Isometry3d& X_WF, JointVector q,
                  const arm_control::JointLimits& limits) {
  arm_control::SolveIk(m, d, flange_site, X_WF.translation(), X_WF.linear(), &q, &limits);
  for (int i = 0; i < 6; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  const Eigen::Isometry3d X = arm_control::SitePose(d, flange_site);
  return {q, (X_WF.translation() - X.translation()).norm(),
          arm_control::RotationError(X_WF.linear(), X.linear()).norm()};
}

// Places the mocap leg at X_WL.
void SetLeg(const mjModel* m, mjData* d, const Eigen::Isometry3d& X_WL) {
  const int body = mujoco_support::RequireId(m, mjOBJ_BODY, scene_names::kLegBody);
  const int mocap = m->body_mocapid[body];
  BIFURC_CHECK(mocap >= 0);
  const Eigen::Quaterniond q(X_WL.linear());
  for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = X_WL.translation()[i];
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) d->mocap_quat[4 * mocap + i] = wxyz[i];
}

}  // namespace

FlangeCapsule NeedleGuideCapsule(const InsertionReachInput& in) {
  const Eigen::Isometry3d X_FW = in.X_WF_commanded.inverse();
  const Eigen::Vector3d d = in.direction_W.normalized();
  FlangeCapsule c;
  c.name = kGuideName;
  c.from_F = X_FW * Eigen::Vector3d(in.entry_W - in.guide.standoff_m * d);
  c.to_F = X_FW * Eigen::Vector3d(in.entry_W - (in.guide.standoff_m + in.guide.length_m) * d);
  c.radius_m = in.guide.radius_m;
  return c;
}

InsertionReach ReachInsertionPose(const RobotConfig& robot, const InsertionReachInput& in) {
  // The sweep's scene with the guide on the flange, every robot geom colliding with the leg.
  SceneOptions options;
  options.flange_capsules = {NeedleGuideCapsule(in)};
  options.robot_collides_with_leg = true;
  const robot_sweep::SweepModel sim = robot_sweep::LoadSweepModel(BuildScanSceneMjcf(robot, options));
  const mjModel* m = sim.model.get();
  mjData* d = sim.data.get();
  const int flange = sim.flange_site;
  const int lens = mujoco_support::RequireId(m, mjOBJ_GEOM, scene_names::kLensGeom);
  const int leg = mujoco_support::RequireId(m, mjOBJ_GEOM, scene_names::kLegGeom);
  const int table = mujoco_support::RequireId(m, mjOBJ_GEOM, scene_names::kTableGeom);
  BIFURC_CHECK(m->nq == 6);
  SetLeg(m, d, in.X_WL);

  // The limits: the planning limits given, else the UR3e's.
  arm_control::JointLimits limits;
  for (int i = 0; i < 6; ++i) {
    const double lim = in.joint_limit_rad ? (*in.joint_limit_rad)[i] : Ur3eJoints()[i].limit_rad;
    limits[i] = {-lim, lim};
  }
  JointVector q_home;
  for (int i = 0; i < 6; ++i) q_home[i] = std::clamp(robot.home_joints_deg[i] * kDeg, limits[i].first, limits[i].second);

  // The start: the end of the path from home (the sweep's last state), else home.
  InsertionReach r;
  r.q_start_rad = q_home;
  for (const Eigen::Isometry3d& X_WF : in.X_WF_path) {
    const Attempt step = SolveFrom(m, d, flange, X_WF, r.q_start_rad, limits);
    if (!step.converged()) {
      r.q_start_rad = q_home;
      break;
    }
    r.q_start_rad = step.q;
  }
  Attempt best = SolveFrom(m, d, flange, in.X_WF_commanded, r.q_start_rad, limits);
  if (!best.converged() && r.q_start_rad != q_home) {
    const Attempt from_home = SolveFrom(m, d, flange, in.X_WF_commanded, q_home, limits);
    if (from_home.converged() || from_home.ep < best.ep) best = from_home;
  }

  // The pose reached and its contacts (kinematics and collision at the solution).
  for (int i = 0; i < 6; ++i) d->qpos[i] = best.q[i];
  mj_fwdPosition(m, d);
  r.q_rad = best.q;
  r.X_WF_reached = arm_control::SitePose(d, flange);
  r.position_error_m = (in.X_WF_commanded.translation() - r.X_WF_reached.translation()).norm();
  r.orientation_error_rad = arm_control::RotationError(in.X_WF_commanded.linear(), r.X_WF_reached.linear()).norm();
  r.converged = best.converged();
  bool within = true;
  for (int i = 0; i < 6; ++i) {
    if (best.q[i] < limits[i].first - 1e-12 || best.q[i] > limits[i].second + 1e-12) within = false;
    if (best.q[i] <= limits[i].first + 1e-6 || best.q[i] >= limits[i].second - 1e-6)
      r.joints_at_limit.push_back(scene_names::kJoints[i]);
  }
  r.reachable = r.converged && within;

  // Contacts: the lens on the skin is the probe standing on the leg (expected); any other robot
  // geom (links, probe body, guide) on the leg or the table is reported, once per geom pair.
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > 0) continue;
    const bool first_robot = m->geom_group[c.geom1] == kRobotGeomGroup;
    const int robot_geom = first_robot ? c.geom1 : c.geom2, other = first_robot ? c.geom2 : c.geom1;
    if (m->geom_group[robot_geom] != kRobotGeomGroup || (other != leg && other != table)) continue;
    if (robot_geom == lens && other == leg) {
      r.probe_on_skin = true;
      r.probe_skin_depth_m = std::max(r.probe_skin_depth_m, -c.dist);
      continue;
    }
    const std::string a = GeomName(m, robot_geom), b = GeomName(m, other);
    auto it = std::find_if(r.contacts.begin(), r.contacts.end(),
                           [&](const InsertionContact& x) { return x.robot_geom == a && x.other_geom == b; });
    if (it == r.contacts.end()) r.contacts.push_back({a, b, -c.dist});
    else it->depth_m = std::max(it->depth_m, -c.dist);
  }
  mujoco_support::TakeWarnings();
  return r;
}

}  // namespace bifurc
