#include "sim/robot/robot_config.h"

#include <gtest/gtest.h>

#include "tools/runner/scenario.h"

namespace bifurc {
namespace {

std::string ErrorOf(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    ParseScenario(yaml, "test.yaml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotConfigTest, LoadSaveLoadRoundTrip) {
  const std::string yaml = R"(
robot:
  physics_rate_hz: 900
  probe: {length_mm: 140}
  leg: {origin_in_base_mm: [-350, 10, 5], rpy_deg: [0, 0, -80]}
scan:
  length_mm: 80
  tilt_deg: 5
  faults: {pose_delay_ms: 12, subject_motion: periodic, amplitude_mm: 1.5}
render: {width_px: 320, video: false}
)";
  const Scenario a = ParseScenario(yaml, "test.yaml", {});
  EXPECT_EQ(a.robot.physics_rate_hz, 900);
  EXPECT_EQ(a.scan.faults.subject_motion, SubjectMotion::kPeriodic);
  const std::string text = ScenarioToYaml(a);
  const Scenario b = ParseScenario(text, "resolved.yaml", {});
  EXPECT_EQ(ScenarioToYaml(b), text);
  EXPECT_DOUBLE_EQ(b.robot.probe.length_mm, 140);
  EXPECT_DOUBLE_EQ(b.robot.leg.rpy_deg[2], -80);
  EXPECT_DOUBLE_EQ(b.scan.faults.pose_delay_ms, 12);
  EXPECT_DOUBLE_EQ(b.scan.faults.amplitude_mm, 1.5);
  EXPECT_EQ(b.render.width_px, 320);
  EXPECT_FALSE(b.render.video);
}

TEST(RobotConfigTest, ValidationErrorsNameKeyAndValue) {
  EXPECT_EQ(ErrorOf("scan:\n  direction_in_L: [0, 1, 0.5]\n"),
            "test.yaml:2:19: scan.direction_in_L: must lie in the skin plane (z component 0) "
            "(got 0.5)");
  EXPECT_EQ(ErrorOf("scan:\n  speed_mm_s: -5\n"),
            "test.yaml:2:15: scan.speed_mm_s: must be in (0, 1000] (got -5)");
  EXPECT_EQ(ErrorOf("scan:\n  faults: {subject_motion: sideways}\n"),
            "test.yaml:2:28: scan.faults.subject_motion: must be one of none | drift | periodic "
            "(got sideways)");
  EXPECT_EQ(ErrorOf("robot:\n  probe: {lens_radius_mm: 7}\n"),
            "test.yaml:2:27: robot.probe.lens_radius_mm: must be less than half of thickness_mm "
            "(got 7)");
  EXPECT_EQ(ErrorOf("robot:\n  leg: {sise_mm: [1, 2, 3]}\n"),
            "test.yaml:2:9: robot.leg.sise_mm: unknown key (known keys here: origin_in_base_mm, "
            "rpy_deg, size_mm, top_centre_in_L_mm, solref, solimp, friction, table_thickness_mm)");
}

}  // namespace
}  // namespace bifurc
