#include "pipeline/calibration/wires_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/core/check.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

class WiresFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("bifurc_wires_" + std::to_string(::getpid()) +
                                                    "_" + std::to_string(n_++) + ".yaml");
    std::ofstream(p) << text;
    files_.push_back(p);
    return p.string();
  }
  std::string ErrorOf(const std::string& text) {
    const std::string path = Write(text);
    try {
      ReadWiresFile(path);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.rfind(path, 0) == 0 ? "FILE" + m.substr(path.size()) : m;
    }
    return "no error";
  }
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
  }
  int n_ = 0;
  std::vector<fs::path> files_;
};

constexpr const char* kTwoWires = R"(X_WT:
  translation_mm: [-380, 0, 0]
  rotation_wxyz: [0, 0, 0, 1]
wires:
  - name: a
    from_mm: [-10, -30, -20]
    to_mm: [-10, 30, -20]
  - name: b
    from_mm: [10, -30, -20]
    to_mm: [10, 30, -25]
)";

TEST_F(WiresFileTest, ReadsWiresIntoTheRobotBase) {
  const WiresFile f = ReadWiresFile(Write(kTwoWires));
  const std::vector<Wire> w = WiresInBase(f);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].name, "b");
  // X_WT: 180 deg about z, then (-380, 0, 0) mm.
  EXPECT_LT((w[0].a_W - Eigen::Vector3d(-0.370, 0.030, -0.020)).norm(), 1e-12);
  EXPECT_LT((w[1].b_W - Eigen::Vector3d(-0.390, -0.030, -0.025)).norm(), 1e-12);
}

TEST_F(WiresFileTest, SaveLoadSave) {
  const WiresFile f = ReadWiresFile(Write(kTwoWires));
  const std::string text = WiresFileToYaml(f);
  EXPECT_EQ(WiresFileToYaml(ReadWiresFile(Write(text))), text);
}

TEST_F(WiresFileTest, BadFilesAreOneLineNamingFileKeyAndValue) {
  EXPECT_EQ(ErrorOf("wires: []\n"), "FILE:1:8: wires: must list at least 2 wires (got 0)");
  EXPECT_EQ(ErrorOf("X_WT: {translation_mm: [0, 0, 0]}\n"),
            "FILE: wires: missing (the list of wires: name, from_mm, to_mm)");
  EXPECT_EQ(ErrorOf(std::string(kTwoWires) + "colour: red\n"),
            "FILE:11:1: colour: unknown key (known keys here: X_WT, wires, n_wires)");
  EXPECT_EQ(ErrorOf("wires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 0, 0.5]}\n"
                    "  - {name: b, from_mm: [0, 0, 0], to_mm: [0, 9, 0]}\n"),
            "FILE:2:42: wires[0].to_mm: must be at least 1 mm from from_mm (a wire is a segment) "
            "(got 0.5 mm apart)");
  EXPECT_EQ(ErrorOf("wires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 9, 0]}\n"
                    "  - {name: a, from_mm: [1, 0, 0], to_mm: [1, 9, 0]}\n"),
            "FILE:3:12: wires[1].name: must be unique (got a)");
  EXPECT_EQ(ErrorOf("wires:\n  - {name: a, from_mm: [0, 0], to_mm: [0, 9, 0]}\n"
                    "  - {name: b, from_mm: [1, 0, 0], to_mm: [1, 9, 0]}\n"),
            "FILE:2:24: wires[0].from_mm: must be a list of 3 numbers (got [0, 0])");
  EXPECT_EQ(ErrorOf("X_WT: {rotation_wxyz: [1, 1, 0, 0]}\nwires:\n  - {name: a, from_mm: [0, 0, "
                    "0], to_mm: [0, 9, 0]}\n"
                    "  - {name: b, from_mm: [1, 0, 0], to_mm: [1, 9, 0]}\n"),
            "FILE:1:23: X_WT.rotation_wxyz: must be a unit quaternion (norm within 1e-3 of 1) (got "
            "1.41421 = norm)");
  EXPECT_EQ(ErrorOf("- a\n- b\n"), "FILE: a wires file must be a mapping with keys X_WT and wires");
}

TEST_F(WiresFileTest, CalibrationFileRoundTripAndMissingKey) {
  SweepCalibration c;
  c.X_PI.translation_mm = {-18.9, 0.5, 150.2};
  c.X_PI.rotation_wxyz = {0.7071067811865476, 0.7071067811865476, 0, 0};
  c.pose_time_offset_s = -0.0491;
  const std::string path = Write(SweepCalibrationToYaml(c));
  const SweepCalibration back = ReadSweepCalibration(path);
  EXPECT_EQ(back.X_PI.translation_mm, c.X_PI.translation_mm);
  EXPECT_DOUBLE_EQ(back.pose_time_offset_s, c.pose_time_offset_s);
  const std::string bad = Write("X_PI: {translation_mm: [0, 0, 0]}\n");
  try {
    ReadSweepCalibration(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              bad + ": pose_time_offset_s: missing (written by bifurc calibrate)");
  }
}

}  // namespace
}  // namespace bifurc
