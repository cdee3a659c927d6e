#include "sim/calibration/calibration_config.h"

#include <gtest/gtest.h>

#include "pipeline/core/check.h"

namespace bifurc {
namespace {

CalibrationSectionConfig Parse(const std::string& text) {
  YamlSource source{"s.yaml", {}, {}};
  CalibrationSectionConfig c;
  ReadConfig(ParseYamlText(text, "s.yaml")["calibration"], "calibration", &source, &c);
  return c;
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CalibrationSectionConfig, LoadSaveLoad) {
  const CalibrationSectionConfig c = Parse(R"(calibration:
  scan_calibration: estimated
  estimate_file: out/cal/calibration.yaml
  phantom:
    n_wires: [{centre_x_mm: 2, depth_mm: 20, width_mm: 15, diagonal: falling}]
    parallel_wires: []
  trajectory:
    segments:
      - {offset_mm: [0, 20, 0], duration_s: 1.5, profile: linear}
      - {offset_mm: [0, 0, 0], rotation_deg: [5, 0, 0], duration_s: 0.5, record: false}
  estimator:
    solver: {association_gates_mm: [4, 1], max_std_offset_ms: 1}
)");
  EXPECT_EQ(c.scan_calibration, ScanCalibration::kEstimated);
  ASSERT_EQ(c.phantom.n_wires.size(), 1u);
  EXPECT_EQ(c.phantom.n_wires[0].diagonal, NWireDiagonal::kFalling);
  ASSERT_EQ(c.trajectory.segments.size(), 2u);
  EXPECT_EQ(c.trajectory.segments[0].profile, SegmentProfile::kLinear);
  EXPECT_FALSE(c.trajectory.segments[1].record);
  EXPECT_EQ(c.estimator.solver.association_gates_mm, (std::vector<double>{4, 1}));
  YAML::Node root;
  root["calibration"] = YamlWriter::Write(c);
  const std::string text = EmitYaml(root);
  const CalibrationSectionConfig again = Parse(text);
  YAML::Node root2;
  root2["calibration"] = YamlWriter::Write(again);
  EXPECT_EQ(EmitYaml(root2), text);
}

TEST(CalibrationSectionConfig, ValidationErrorsNameKeyAndValue) {
  EXPECT_EQ(
      ErrorOf("calibration: {scan_calibration: best}\n"),
      "s.yaml:1:33: calibration.scan_calibration: must be one of assumed | estimated (got best)");
  EXPECT_EQ(
      ErrorOf("calibration:\n  trajectory:\n    segments: [{duration_s: 1, record: false}]\n"),
      "s.yaml:3:15: calibration.trajectory.segments: at least one segment must have record: "
      "true (got none)");
  EXPECT_EQ(
      ErrorOf("calibration:\n  phantom: {n_wires: [], parallel_wires: [{x_mm: 0}]}\n"),
      "s.yaml:2:22: calibration.phantom.n_wires: the phantom needs at least 2 wires (n_wires, "
      "parallel_wires) (got 1 wires)");
  EXPECT_EQ(ErrorOf("calibration:\n  phantom: {water_depth_mm: 30}\n"),
            "s.yaml: calibration.phantom.n_wires[2].depth_mm: must be above the tank floor "
            "(water_depth_mm 30) (got 36)");
  EXPECT_EQ(
      ErrorOf("calibration:\n  estimator: {solver: {association_gates_mm: []}}\n"),
      "s.yaml:2:46: calibration.estimator.solver.association_gates_mm: must list at least one "
      "gate (got [])");
  EXPECT_EQ(ErrorOf("calibration:\n  trajectory: {segments: [{duration_s: 0}]}\n"),
            "s.yaml:2:40: calibration.trajectory.segments[0].duration_s: must be in (0, 600] (got 0)");
}

}  // namespace
}  // namespace bifurc
