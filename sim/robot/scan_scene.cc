#include "sim/robot/scan_scene.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {

namespace {

using internal::kDeg;
using internal::kPi;

std::string Num(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}
std::string Vec(std::initializer_list<double> v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + Num(x);
  return s;
}
std::string Vec(const Eigen::Vector3d& v) { return Vec({v.x(), v.y(), v.z()}); }
std::string Quat(const Eigen::Quaterniond& q) { return Vec({q.w(), q.x(), q.y(), q.z()}); }

// Diagonal inertia of a solid cylinder of mass m, radius r, length l along `axis` (0 x, 1 y,
// 2 z), as "ixx iyy izz".
std::string CylinderInertia(double m, double r, double l, int axis) {
  const double along = m * r * r / 2;
  const double across = m * (3 * r * r + l * l) / 12;
  double i[3] = {across, across, across};
  i[axis] = along;
  return Vec({i[0], i[1], i[2]});
}

// Rotation from F to S (and I): x_S = x_F, y_S = z_F, z_S = -y_F, a rotation of +90 deg about x.
Eigen::Quaterniond FaceRotationInFlange() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
}

}  // namespace

Eigen::Isometry3d LegPoseInBase(const LegConfig& leg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(leg.origin_in_base_mm[0], leg.origin_in_base_mm[1],
                                    leg.origin_in_base_mm[2]) * 1e-3;
  X.linear() = (Eigen::AngleAxisd(leg.rpy_deg[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(leg.rpy_deg[1] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(leg.rpy_deg[0] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

Eigen::Isometry3d FaceSiteInFlange(const ProbeBodyConfig& probe) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = FaceRotationInFlange().toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, 0, probe.length_mm * 1e-3);
  return X;
}

Eigen::Isometry3d NominalImageInProbe(const ProbeBodyConfig& probe, const ScanImageConfig& image) {
  const double half_span_m = 0.5 * (image.width_px - 1) * image.lateral_spacing_mm() * 1e-3;
  return FaceSiteInFlange(probe) * Eigen::Translation3d(-half_span_m, 0, 0);
}

namespace {

// Servo and drive parameters per joint: PD servo position gain (N m/rad) and velocity gain
// (N m s/rad), joint friction-like damping (N m s/rad), reflected rotor inertia (kg m^2).
constexpr double kServoKp[6] = {2000, 2000, 1000, 300, 300, 300};
constexpr double kServoKv[6] = {50, 50, 25, 5, 5, 5};
constexpr double kJointDamping[6] = {1, 1, 0.5, 0.1, 0.1, 0.1};
constexpr double kJointArmature[6] = {0.1, 0.1, 0.05, 0.02, 0.02, 0.02};

// The scene's dimensions (metres), from the UR3e's DH table, the probe and the leg.
struct SceneDimensions {
  double d1, a2, a3, d4, d5, d6;
  double shoulder_offset, elbow_offset, wrist1_offset;
  double L, A, T, r_lens;
  double leg_w, leg_l, leg_h, cx, cy, table_t;
  int condim;
  Eigen::Vector3d p_WL;
  Eigen::Quaterniond q_WL;
  Eigen::Vector3d p_W_table_top;
};

SceneDimensions DimensionsOf(const RobotConfig& robot) {
  const auto& joints = Ur3eJoints();
  SceneDimensions g;
  // Kinematic constants from the DH table (metres). The MJCF places the links in the zero
  // configuration, all body frames aligned with W: the arm stretches along -x, joint 1 and
  // wrist 2 turn about z, the others about y (see docs/robot.md for the derivation).
  g.d1 = joints[0].dh.d_m, g.a2 = joints[1].dh.a_m, g.a3 = joints[2].dh.a_m;
  g.d4 = joints[3].dh.d_m, g.d5 = joints[4].dh.d_m, g.d6 = joints[5].dh.d_m;
  // Lateral offsets of the real links (ROS description): shoulder 0.120, elbow 0.093; the wrist
  // 1 offset closes the sum to d4. They move links along their joint axes only.
  g.shoulder_offset = 0.120, g.elbow_offset = 0.093;
  g.wrist1_offset = g.d4 - g.shoulder_offset + g.elbow_offset;
  const ProbeBodyConfig& p = robot.probe;
  g.L = p.length_mm * 1e-3, g.A = p.aperture_mm * 1e-3, g.T = p.thickness_mm * 1e-3;
  g.r_lens = p.lens_radius_mm * 1e-3;
  const LegConfig& leg = robot.leg;
  const Eigen::Isometry3d X_WL = LegPoseInBase(leg);
  g.leg_w = leg.size_mm[0] * 1e-3, g.leg_l = leg.size_mm[1] * 1e-3, g.leg_h = leg.size_mm[2] * 1e-3;
  g.cx = leg.top_centre_in_L_mm[0] * 1e-3, g.cy = leg.top_centre_in_L_mm[1] * 1e-3;
  g.table_t = leg.table_thickness_mm * 1e-3;
  // Frictionless (gel) contact when friction is 0: normal force only.
  g.condim = leg.friction > 0 ? 3 : 1;
  g.p_WL = X_WL.translation();
  g.q_WL = Eigen::Quaterniond(X_WL.linear());
  // Table top (under the leg) height in W, for the pedestal under the robot.
  g.p_W_table_top = X_WL * Eigen::Vector3d(g.cx, g.cy, -g.leg_h);
  return g;
}

// Collision bits: the probe's lens against the leg (the sweeps' only contact), and every robot
// geom against the leg and the table (SceneOptions::robot_collides_with_leg).
constexpr int kLensContype = 1;
constexpr int kRobotContype = 2;

// The model's options, visual settings and assets (the leg's visual meshes), and the floor.
void WriteHeader(std::ostringstream& x, const RobotConfig& robot, const SceneOptions& options,
                 const SceneDimensions& g) {
  const Eigen::Vector3d p_W_table_top = g.p_W_table_top;
  const double table_t = g.table_t;
  x << "<mujoco model=\"bifurc_ur3e_scan\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << Num(1.0 / robot.physics_rate_hz)
    << "\" integrator=\"Euler\" gravity=\"0 0 -9.81\"/>\n"
    << "  <size njmax=\"200\" nconmax=\"50\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << options.offscreen_width_px << "\" offheight=\""
    << options.offscreen_height_px << "\"/>\n"
    << "    <quality shadowsize=\"2048\" offsamples=\"4\"/>\n"
    << "    <map znear=\"0.01\"/>\n"
    << "  </visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.25 0.27 0.3\" "
       "rgb2=\"0.3 0.32 0.35\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"floor\" texture=\"grid\" texrepeat=\"8 8\"/>\n";
  for (const LegVisualMesh& m : options.leg_meshes) {
    BIFURC_CHECK_MSG(!m.vertices_L_m.empty() && !m.faces.empty(), "empty mesh " << m.name);
    x << "    <mesh name=\"" << m.name << "\" vertex=\"";
    for (const auto& v : m.vertices_L_m) x << Vec(v) << " ";
    x << "\" face=\"";
    for (const auto& f : m.faces) x << f[0] << " " << f[1] << " " << f[2] << " ";
    x << "\"/>\n";
  }
  x << "  </asset>\n"
    << "  <default>\n"
    << "    <geom contype=\"" << (options.robot_collides_with_leg ? kRobotContype : 0)
    << "\" conaffinity=\"0\" group=\"1\" rgba=\"0.7 0.72 0.75 1\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\" diffuse=\"0.6 0.6 0.6\"/>\n"
    << "    <light pos=\"1 1 2\" dir=\"-0.4 -0.4 -1\" diffuse=\"0.3 0.3 0.3\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" group=\"0\" contype=\"0\" material=\"floor\" size=\"3 3 0.1\" "
       "pos=\"0 0 "
    << Num(p_W_table_top.z() - table_t - 0.75) << "\"/>\n";
}

// The table under the leg (visual only), a pedestal to the robot base, and the leg.
void WriteTableAndLeg(std::ostringstream& x, const RobotConfig& robot, const SceneOptions& options,
                      const SceneDimensions& g) {
  const LegConfig& leg = robot.leg;
  const Eigen::Vector3d p_WL = g.p_WL, p_W_table_top = g.p_W_table_top;
  const Eigen::Quaterniond q_WL = g.q_WL;
  const double cx = g.cx, cy = g.cy, leg_w = g.leg_w, leg_l = g.leg_l, leg_h = g.leg_h, table_t = g.table_t;
  const int condim = g.condim;
  // Table under the leg (visual only), and a pedestal from the table top to the robot base.
  x << "    <body name=\"table\" pos=\"" << Vec(p_WL) << "\" quat=\"" << Quat(q_WL) << "\">\n"
    << "      <geom name=\"" << scene_names::kTableGeom << "\" type=\"box\" group=\"0\" contype=\"0\" conaffinity=\""
    << (options.robot_collides_with_leg ? kRobotContype : 0) << "\" rgba=\"0.55 0.45 0.35 1\" pos=\""
    << Vec({cx, cy, -leg_h - table_t / 2}) << "\" size=\""
    << Vec({leg_w / 2 + 0.25, leg_l / 2 + 0.1, table_t / 2}) << "\"/>\n"
    << "    </body>\n";
  if (p_W_table_top.z() < -0.01)
    x << "    <geom name=\"pedestal\" type=\"cylinder\" group=\"0\" contype=\"0\" rgba=\"0.4 0.4 0.42 1\" "
         "fromto=\"0 0 "
      << Num(p_W_table_top.z()) << " 0 0 0\" size=\"0.07\"/>\n";

  // The leg: a mocap body at X_WL (moved by the subject-motion fault); its top face is z_L = 0.
  x << "    <body name=\"" << scene_names::kLegBody << "\" mocap=\"true\" pos=\"" << Vec(p_WL)
    << "\" quat=\"" << Quat(q_WL) << "\">\n"
    << "      <geom name=\"" << scene_names::kLegGeom << "\" type=\"box\" group=\"2\" "
    << "contype=\"0\" conaffinity=\"" << (options.robot_collides_with_leg ? kLensContype | kRobotContype : kLensContype)
    << "\" condim=\"" << condim << "\" rgba=\"0.87 0.68 0.58 "
    << Num(options.leg_alpha) << "\" pos=\"" << Vec({cx, cy, -leg_h / 2}) << "\" size=\""
    << Vec({leg_w / 2, leg_l / 2, leg_h / 2}) << "\" friction=\"" << Num(leg.friction)
    << " 0.005 0.0001\" solref=\"" << Vec({leg.solref[0], leg.solref[1]}) << "\" solimp=\""
    << Vec({leg.solimp[0], leg.solimp[1], leg.solimp[2], leg.solimp[3], leg.solimp[4]})
    << "\"/>\n";
  for (const LegVisualMesh& m : options.leg_meshes)
    x << "      <geom name=\"" << m.name << "_geom\" type=\"mesh\" mesh=\"" << m.name
      << "\" group=\"3\" contype=\"0\" rgba=\""
      << Vec({m.rgba[0], m.rgba[1], m.rgba[2], m.rgba[3]}) << "\"/>\n";
  x << "    </body>\n";
}

// The UR3e from its base to the flange site (the bodies stay open: the probe goes inside).
void WriteArm(std::ostringstream& x, const SceneDimensions& g) {
  const auto& joints = Ur3eJoints();
  const double* damping = kJointDamping;
  const double* armature = kJointArmature;
  const double d1 = g.d1, a2 = g.a2, a3 = g.a3, d5 = g.d5, d6 = g.d6;
  const double shoulder_offset = g.shoulder_offset, elbow_offset = g.elbow_offset, wrist1_offset = g.wrist1_offset;
  // The UR3e. Each link: a body at its joint, an explicit inertial (link mass from the UR
  // table, inertia of a cylinder of the link's size), visual capsules/cylinders.
  auto joint = [&](int i, const char* axis) {
    std::ostringstream j;
    const double lim = joints[i].limit_rad;
    j << "<joint name=\"" << scene_names::kJoints[i] << "\" axis=\"" << axis
      << "\" limited=\"true\" range=\"" << Num(-lim) << " " << Num(lim) << "\" damping=\""
      << Num(damping[i]) << "\" armature=\"" << Num(armature[i]) << "\"/>";
    return j.str();
  };
  x << "    <body name=\"base\">\n"
    << "      <inertial pos=\"0 0 0.04\" mass=\"" << Num(kUr3eBaseMassKg) << "\" diaginertia=\""
    << CylinderInertia(kUr3eBaseMassKg, 0.064, 0.09, 2) << "\"/>\n"
    << "      <geom name=\"base_link\" type=\"cylinder\" fromto=\"0 0 0 0 0 0.09\" size=\"0.064\" "
       "rgba=\"0.25 0.3 0.4 1\"/>\n"
    // Shoulder: joint 1 about z at height d1.
    << "      <body name=\"shoulder_link\" pos=\"" << Vec({0, 0, d1}) << "\">\n"
    << "        <inertial pos=\"0 0 -0.02\" mass=\"" << Num(joints[0].link_mass_kg)
    << "\" diaginertia=\"" << CylinderInertia(joints[0].link_mass_kg, 0.045, 0.12, 2) << "\"/>\n"
    << "        " << joint(0, "0 0 1") << "\n"
    << "        <geom name=\"shoulder_link\" type=\"cylinder\" fromto=\"0 0 -0.065 0 0 0.03\" size=\"0.045\"/>\n"
    << "        <geom name=\"shoulder_joint\" type=\"cylinder\" fromto=\"0 0.03 0 0 " << Num(-shoulder_offset + 0.03)
    << " 0\" size=\"0.045\" rgba=\"0.25 0.3 0.4 1\"/>\n"
    // Upper arm: joint 2 about -y (DH z1 = -y_W at zero), link along x to a2.
    << "        <body name=\"upper_arm_link\" pos=\"" << Vec({0, -shoulder_offset, 0}) << "\">\n"
    << "          <inertial pos=\"" << Vec({a2 / 2, 0, 0}) << "\" mass=\""
    << Num(joints[1].link_mass_kg) << "\" diaginertia=\""
    << CylinderInertia(joints[1].link_mass_kg, 0.045, -a2, 0) << "\"/>\n"
    << "          " << joint(1, "0 -1 0") << "\n"
    << "          <geom name=\"upper_arm_link\" type=\"capsule\" fromto=\"0 0 0 " << Num(a2) << " 0 0\" size=\"0.04\"/>\n"
    << "          <geom name=\"elbow_joint\" type=\"cylinder\" fromto=\"" << Vec({a2, 0.035, 0}) << " "
    << Vec({a2, -0.035, 0}) << "\" size=\"0.04\" rgba=\"0.25 0.3 0.4 1\"/>\n"
    // Forearm: joint 3 about -y at x = a2.
    << "          <body name=\"forearm_link\" pos=\"" << Vec({a2, elbow_offset, 0}) << "\">\n"
    << "            <inertial pos=\"" << Vec({a3 / 2, 0, 0}) << "\" mass=\""
    << Num(joints[2].link_mass_kg) << "\" diaginertia=\""
    << CylinderInertia(joints[2].link_mass_kg, 0.035, -a3, 0) << "\"/>\n"
    << "            " << joint(2, "0 -1 0") << "\n"
    << "            <geom name=\"forearm_link\" type=\"capsule\" fromto=\"0 0 0 " << Num(a3)
    << " 0 0\" size=\"0.032\"/>\n"
    // Wrist 1: joint 4 about -y at x = a2 + a3, y = -d4.
    << "            <body name=\"wrist_1_link\" pos=\"" << Vec({a3, -wrist1_offset, 0}) << "\">\n"
    << "              <inertial pos=\"0 0 0\" mass=\"" << Num(joints[3].link_mass_kg)
    << "\" diaginertia=\"" << CylinderInertia(joints[3].link_mass_kg, 0.032, 0.08, 1) << "\"/>\n"
    << "              " << joint(3, "0 -1 0") << "\n"
    << "              <geom name=\"wrist_1_link\" type=\"cylinder\" fromto=\"0 " << Num(wrist1_offset - 0.01)
    << " 0 0 -0.035 0\" size=\"0.032\" rgba=\"0.25 0.3 0.4 1\"/>\n"
    // Wrist 2: joint 5 about -z (DH z4 = -z_W at zero), d5 below wrist 1.
    << "              <body name=\"wrist_2_link\" pos=\"" << Vec({0, 0, -d5}) << "\">\n"
    << "                <inertial pos=\"0 0 0\" mass=\"" << Num(joints[4].link_mass_kg)
    << "\" diaginertia=\"" << CylinderInertia(joints[4].link_mass_kg, 0.032, 0.08, 2)
    << "\"/>\n"
    << "                " << joint(4, "0 0 -1") << "\n"
    << "                <geom name=\"wrist_2_link\" type=\"cylinder\" fromto=\"0 0 " << Num(d5 - 0.032)
    << " 0 0 -0.035\" size=\"0.032\"/>\n"
    // Wrist 3: joint 6 about -y, the flange d6 further along -y.
    << "                <body name=\"wrist_3_link\" pos=\"" << Vec({0, -d6, 0}) << "\">\n"
    << "                  <inertial pos=\"0 0.01 0\" mass=\"" << Num(joints[5].link_mass_kg)
    << "\" diaginertia=\"" << CylinderInertia(joints[5].link_mass_kg, 0.032, 0.03, 1)
    << "\"/>\n"
    << "                  " << joint(5, "0 -1 0") << "\n"
    << "                  <geom name=\"wrist_3_link\" type=\"cylinder\" fromto=\"0 " << Num(d6 - 0.035)
    << " 0 0 0 0\" size=\"0.032\" rgba=\"0.25 0.3 0.4 1\"/>\n"
    // The flange frame F = DH frame 6: x_F = x, y_F = z, z_F = -y at zero (Rx(+90 deg)).
    << "                  <site name=\"" << scene_names::kFlangeSite << "\" quat=\""
    << Quat(FaceRotationInFlange()) << "\" size=\"0.005\"/>\n";
}

// The probe in the flange frame, then the arm's bodies closed.
void WriteProbe(std::ostringstream& x, const RobotConfig& robot, const SceneOptions& options,
                const SceneDimensions& g) {
  const ProbeBodyConfig& p = robot.probe;
  const LegConfig& leg = robot.leg;
  const double L = g.L, A = g.A, T = g.T, r_lens = g.r_lens;
  const int condim = g.condim;
  // The probe, in F: a holder, the housing and the cylindrical lens whose lowest line is the
  // transducer face; the face-centre site S (axes x_F, z_F, -y_F). MuJoCo combines the friction
  // of two geoms by their maximum: the lens carries the skin's value too.
  const double holder = 0.03;
  const double housing_len = L - r_lens - holder;
  x << "                  <body name=\"probe\" quat=\"" << Quat(FaceRotationInFlange()) << "\">\n"
    << "                    <inertial pos=\"" << Vec({0, 0, L / 2}) << "\" mass=\""
    << Num(p.mass_kg) << "\" diaginertia=\""
    << Vec({p.mass_kg * (T * T + L * L) / 12, p.mass_kg * (A * A + L * L) / 12,
            p.mass_kg * (A * A + T * T) / 12})
    << "\"/>\n"
    << "                    <geom name=\"probe_holder\" type=\"cylinder\" fromto=\"0 0 0 0 0 " << Num(holder)
    << "\" size=\"0.03\" rgba=\"0.2 0.2 0.2 1\"/>\n"
    << "                    <geom name=\"probe_housing\" type=\"box\" pos=\"" << Vec({0, 0, holder + housing_len / 2})
    << "\" size=\"" << Vec({A / 2 * 0.9, T / 2, housing_len / 2})
    << "\" rgba=\"0.92 0.92 0.9 1\"/>\n"
    << "                    <geom name=\"" << scene_names::kLensGeom
    << "\" type=\"capsule\" contype=\"" << (options.robot_collides_with_leg ? kLensContype | kRobotContype : kLensContype)
    << "\" conaffinity=\"0\" condim=\"" << condim
    << "\" friction=\""
    << Num(leg.friction) << " 0.005 0.0001\" fromto=\""
    << Vec({-(A / 2 - r_lens), 0, L - r_lens}) << " " << Vec({A / 2 - r_lens, 0, L - r_lens})
    << "\" size=\"" << Num(r_lens) << "\" rgba=\"0.3 0.5 0.8 1\"/>\n"
    << "                    <site name=\"" << scene_names::kFaceSite << "\" pos=\""
    << Vec({0, 0, L}) << "\" quat=\"" << Quat(FaceRotationInFlange()) << "\" size=\"0.003\"/>\n";
  // Capsules on the flange (the probe body's frame is F): massless, the robot's collision bits.
  for (const FlangeCapsule& c : options.flange_capsules)
    x << "                    <geom name=\"" << c.name << "\" type=\"capsule\" fromto=\"" << Vec(c.from_F) << " "
      << Vec(c.to_F) << "\" size=\"" << Num(c.radius_m) << "\" rgba=\"0.75 0.6 0.2 1\"/>\n";
  x << "                  </body>\n"
    << "                </body>\n              </body>\n            </body>\n"
    << "          </body>\n        </body>\n      </body>\n    </body>\n"
    << "  </worldbody>\n";
}

// The joints' PD servos.
void WriteActuators(std::ostringstream& x) {
  const auto& joints = Ur3eJoints();
  const double* kp = kServoKp;
  const double* kv = kServoKv;
  // PD servos: position actuators (ctrl 0-5: target angle) with the UR3e's torque limits and
  // velocity actuators (ctrl 6-11: target joint velocity, the controller's feedforward).
  x << "  <actuator>\n";
  for (int i = 0; i < 6; ++i)
    x << "    <position name=\"" << scene_names::kJoints[i] << "_servo\" joint=\""
      << scene_names::kJoints[i] << "\" kp=\"" << Num(kp[i])
      << "\" ctrllimited=\"true\" ctrlrange=\"" << Num(-joints[i].limit_rad) << " "
      << Num(joints[i].limit_rad) << "\" forcelimited=\"true\" forcerange=\""
      << Num(-joints[i].max_torque_nm) << " " << Num(joints[i].max_torque_nm) << "\"/>\n";
  for (int i = 0; i < 6; ++i)
    x << "    <velocity name=\"" << scene_names::kJoints[i] << "_damper\" joint=\""
      << scene_names::kJoints[i] << "\" kv=\"" << Num(kv[i]) << "\" forcelimited=\"true\" forcerange=\""
      << Num(-joints[i].max_torque_nm) << " " << Num(joints[i].max_torque_nm) << "\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
}

}  // namespace

std::string BuildScanSceneMjcf(const RobotConfig& robot, const SceneOptions& options) {
  const SceneDimensions g = DimensionsOf(robot);
  std::ostringstream x;
  WriteHeader(x, robot, options, g);
  WriteTableAndLeg(x, robot, options, g);
  WriteArm(x, g);
  WriteProbe(x, robot, options, g);
  WriteActuators(x);
  return x.str();
}

}  // namespace bifurc
