/// @file
/// `bifurc scan SCENARIO.yaml [--set KEY=VALUE]... --out DIR`: simulates the robotic sweep of
/// the scenario (MuJoCo UR3e, docs/robot.md) and writes it as a recorded sweep.
///
/// Output folder: sweep.yaml + frames.csv (reported probe poses X_WP; masks and images empty),
/// true_poses.csv (true image-plane poses X_WI, same columns), leg_poses.csv (true X_WL per
/// frame), joints.csv (true and measured joint angles), scene.xml (the simulated MJCF),
/// scenario.resolved.yaml, and result.json last.

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/core/check.h"
#include "sim/robot/scan_simulator.h"
#include "tools/calibration_common.h"
#include "tools/cli_common.h"
#include "tools/commands.h"
#include "tools/scan_common.h"
#include "tools/scenario.h"

namespace bifurc::cli {

namespace {
struct ScanOptionsCli {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
};

std::string JointsCsv(const ScanResult& r) {
  std::ostringstream os;
  os << std::setprecision(12) << "frame,image_time_s,pose_time_s,dropped";
  for (const char* kind : {"true", "measured"})
    for (int j = 1; j <= 6; ++j) os << ",q" << j << "_" << kind << "_rad";
  os << "\n";
  for (const ScanFrame& f : r.frames) {
    os << f.frame << "," << f.image_time_s << "," << f.pose_time_s << "," << (f.dropped ? 1 : 0);
    for (double q : f.q_true_rad) os << "," << q;
    for (double q : f.q_measured_rad) os << "," << q;
    os << "\n";
  }
  return os.str();
}

void RunScan(const ScanOptionsCli& o) {
  // First: a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const Scenario scenario = LoadScenario(o.scenario, o.sets);
  ScanOptions options;
  options.image = ImageGridOf(scenario.probe);
  const ScanResult r = SimulateScan(scenario.robot, scenario.scan, scenario.seed, options);

  const std::filesystem::path dir(o.out);
  RecordedSweep sweep = ToRecordedSweep(r, o.out);
  // calibration.scan_calibration: the X_PI and time offset sweep.yaml declares.
  const std::string calibration_note = ApplyScanCalibration(scenario, &sweep.header);
  WriteSweep(o.out, sweep);
  WriteFramesCsv((dir / "true_poses.csv").string(), TrueImagePoseRows(r));
  WriteFramesCsv((dir / "leg_poses.csv").string(), LegPoseRows(r));
  WriteFileAtomic((dir / "joints.csv").string(), JointsCsv(r));
  WriteFileAtomic((dir / "scene.xml").string(), r.mjcf);
  WriteFileAtomic((dir / "scenario.resolved.yaml").string(), ScenarioToYaml(scenario));

  nlohmann::json result = ScanStatsJson(r);
  WriteFileAtomic((dir / "result.json").string(), result.dump(2) + "\n");
  for (const std::string& w : r.stats.warnings) std::cerr << "bifurc scan: MuJoCo warning: " << w << "\n";
  if (!calibration_note.empty()) std::cout << "bifurc scan: " << calibration_note << "\n";
  std::cout << "bifurc scan: " << result["frames_recorded"] << " frames over "
            << std::setprecision(3) << r.frames.back().image_time_s - r.frames.front().image_time_s
            << " s, simulated " << r.stats.simulated_time_s << " s in " << r.stats.wall_time_s
            << " s wall (" << std::setprecision(3) << r.stats.simulated_time_s / r.stats.wall_time_s
            << "x real time); max tracking error " << r.stats.max_tracking_error_mm
            << " mm, mean contact force " << r.stats.mean_contact_force_n << " N -> " << o.out
            << "\n";
}
}  // namespace

void AddScanCommand(CLI::App* app) {
  auto o = std::make_shared<ScanOptionsCli>();
  CLI::App* cmd = app->add_subcommand(
      "scan",
      "Simulate the robotic sweep of a scenario (MuJoCo UR3e over the leg, 0.05 m/s, 30 fps)\n"
      "and write it as a recorded sweep: sweep.yaml + frames.csv (reported probe poses),\n"
      "true_poses.csv (true image-plane poses), leg_poses.csv, joints.csv, scene.xml,\n"
      "scenario.resolved.yaml and result.json (written last).");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file");
  AddSetOption(cmd, &o->sets, "override one key: section.KEY=VALUE (repeatable)");
  AddOutOption(cmd, &o->out);
  cmd->callback([o]() { RunScan(*o); });
}

}  // namespace bifurc::cli
