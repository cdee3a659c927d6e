// Every phantom preset through every command that takes a scenario: exit code 0 and
// non-empty outputs. Presets come from the PhantomPreset enum, so a preset added later is
// covered; a command added later is one more row of kCommands.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "phantoms/phantom_config.h"
#include "tests/tools/cli/cli_run.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

struct CommandCase {
  std::string name;
  std::string args;                 ///< the command, then its own options (the scenario goes between)
  std::vector<std::string> outputs; ///< files that must exist and be non-empty under --out
};

// Each preset through its shipped scenario file (scenarios/PRESET.yaml; the human preset is
// scenarios/default.yaml), with the preset set explicitly, and a short sweep (20 mm) to keep
// the matrix fast.
std::string ScenarioOf(const std::string& preset) {
  const std::string file = "scenarios/" + preset + ".yaml";
  return (std::filesystem::exists(file) ? file : std::string("scenarios/default.yaml")) +
         " --set scan.length_mm=20 --set phantom.preset=" + preset;
}

const std::vector<CommandCase>& Commands() {
  static const std::vector<CommandCase> k = {
      {"phantom", "phantom", {"ground_truth.json", "result.json"}},
      {"scan", "scan", {"sweep.yaml", "frames.csv", "true_poses.csv", "result.json"}},
      {"export", "export", {"sweep.yaml", "frames.csv", "images/00000.png", "masks/00000.png",
                            "ground_truth.json", "result.json"}},
      {"export_robot", "export --robot", {"sweep.yaml", "frames.csv", "masks/00000.png",
                                         "ground_truth.json", "result.json"}},
      {"render", "render --set render.frame_rate_hz=5 --set render.video=false "
                 "--set render.width_px=64 --set render.height_px=48",
       {"result.json"}},
  };
  return k;
}

std::vector<std::string> Presets() {
  std::vector<std::string> names;
  for (const auto& [value, name] : EnumNames<PhantomPreset>::Get()) names.push_back(name);
  return names;
}

void ExpectNonEmpty(const fs::path& dir, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    const fs::path p = dir / f;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 0u) << p;
  }
}

class PresetMatrix : public ::testing::TestWithParam<std::tuple<std::string, size_t>> {};

TEST_P(PresetMatrix, CommandSucceedsWithNonEmptyOutputs) {
  const auto& [preset, index] = GetParam();
  const CommandCase& c = Commands()[index];
  const fs::path out = fs::temp_directory_path() /
                       ("bifurc_matrix_" + std::to_string(::getpid()) + "_" + preset + "_" + c.name);
  fs::remove_all(out);
  const std::string scenario = ScenarioOf(preset);
  // The command, the scenario, then the command's own overrides.
  const size_t space = c.args.find(' ');
  const std::string command = c.args.substr(0, space);
  const std::string extra = space == std::string::npos ? "" : c.args.substr(space);
  const CliRun r = Cli(command + " " + scenario + extra + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << c.args << " (" << preset << "): " << r.err;
  ExpectNonEmpty(out, c.outputs);
  // detect on the export's masks (oracle segmentation), with the preset's thresholds.
  if (c.name.rfind("export", 0) == 0) {
    const fs::path det = out / "detect";
    const std::string pipeline_preset = preset == "phantom" ? "phantom" : "pigs";
    const CliRun d = Cli("detect " + out.string() + " --preset " + pipeline_preset + " --truth " +
                         (out / "ground_truth.json").string() + " --out " + det.string());
    ASSERT_EQ(d.code, 0) << "detect on " << c.name << " (" << preset << "): " << d.err;
    ExpectNonEmpty(det, {"result.json", "detections.csv", "tracks.csv", "config.resolved.yaml"});
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    AllPresetsAllCommands, PresetMatrix,
    ::testing::Combine(::testing::ValuesIn(Presets()),
                       ::testing::Range<size_t>(0, Commands().size())),
    [](const ::testing::TestParamInfo<PresetMatrix::ParamType>& info) {
      return std::get<0>(info.param) + "_" + Commands()[std::get<1>(info.param)].name;
    });

}  // namespace
}  // namespace bifurc
