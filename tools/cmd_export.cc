/// @file
/// `bifurc export SCENARIO.yaml [--set KEY=VALUE]... [--robot] [--save-envelope] --out DIR`:
/// simulates a whole scan of the scenario's phantom with the B-mode synthesizer and writes it
/// as a recorded sweep (docs/recorded-sweep-format.md) with images and exact masks, plus the
/// ground truth: a labelled data set. The stages are the runner's (tools/runner.h) up to the
/// frames; the files are tools/run_report.h's WriteRunSweep.
///
/// Poses (scan.poses, or --robot):
///  - straight (default): a constant-speed transverse sweep: the face centre moves from
///    scan.start_in_L_mm along scan.direction_in_L (projected into the skin plane) for
///    scan.length_mm at scan.speed_mm_s, one image every 1 / scan.frame_rate_hz, the face on
///    the skin (z_L = 0). The robot base frame W of the recorded sweep is L itself.
///  - robot: the MuJoCo UR3e scan of the `robot` and `scan` sections (sim/robot, as
///    `bifurc scan`): each kept frame is rendered at its true image pose in L,
///    X_LI = X_WL_true^-1 X_WI_true; frames.csv holds the reported X_WP (with the scenario's
///    faults), true_poses.csv the true X_WI, leg_poses.csv the true X_WL.
///
/// DIR receives sweep.yaml, frames.csv, images/NNNNN.png (8-bit B-mode on the output grid),
/// masks/NNNNN.png (16-bit labels, the phantom's vessel ids), with --save-envelope
/// envelope/NNNNN.tiff (32-bit float linear envelope on the native grid, samples x
/// scanlines), with --save-native native/NNNNN.png (8-bit B-mode on the native grid),
/// true_poses.csv (true image-plane poses X_WI), ground_truth.json (in W),
/// scenario.resolved.yaml and, last, result.json.

#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/core/check.h"
#include "tools/cli_common.h"
#include "tools/commands.h"
#include "tools/run_formats.h"
#include "tools/run_report.h"
#include "tools/runner.h"

namespace bifurc::cli {

namespace {
struct ExportOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  bool save_envelope = false;
  bool robot = false;
  bool save_native = false;
  int jobs = 0;
  std::vector<std::string> formats;
  std::string out;
};

void RunExport(const ExportOptions& o) {
  PrepareOutputDir(o.out);
  const SequenceFormats formats = ParseSequenceFormats(o.formats, "--format");
  std::vector<std::string> overrides = o.overrides;
  if (o.robot) overrides.push_back("scan.poses=robot");
  const Scenario s = LoadScenario(o.scenario, overrides);
  RunOptions ro;
  ro.jobs = o.jobs;
  ro.keep_envelope = o.save_envelope;
  ro.keep_native = o.save_native;
  ro.until = RunUntil::kFrames;
  const RunResult r = RunScenario(s, ro);
  SweepFiles files;
  files.envelope = o.save_envelope;
  files.native = o.save_native;
  files.plus = formats.plus;
  files.slicer = formats.slicer;
  WriteRunSweep(o.out, r, files);
  WriteFileAtomic(o.out + "/scenario.resolved.yaml", ScenarioToYaml(s));
  const BModeTimings& tm = r.frames->timings;
  nlohmann::json timing;
  for (int st = 0; st < BModeTimings::kNumStages; ++st)
    timing[BModeTimings::Name(st)] = 1e3 * tm.seconds[st] / std::max(1, tm.frames);
  nlohmann::json stages;
  for (const StageTime& t : r.timing) stages[t.stage] = t.seconds;
  const int n = static_cast<int>(r.poses->sweep.frames.size());
  nlohmann::json result{{"command", "export"}, {"ok", true}, {"frames", n},
                        {"ms_per_frame_by_stage", timing}, {"timing_s", stages}};
  if (!r.poses->scan_stats.is_null()) result["scan"] = r.poses->scan_stats;
  WriteFileAtomic(o.out + "/result.json", result.dump(2) + "\n");
  std::cout << "bifurc export: wrote " << n << " frames to " << o.out << "\n";
}
}  // namespace

void AddExportCommand(CLI::App* app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app->add_subcommand(
      "export",
      "Simulate B-mode images and exact label masks of a sweep over the scenario's phantom\n"
      "(scan.poses: straight | robot) and write them as a recorded sweep plus ground truth.");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file");
  AddSetOption(cmd, &o->overrides, "override a dotted key: --set ultrasound.dynamic_range_db=50");
  cmd->add_flag("--save-envelope", o->save_envelope,
                "also write the linear envelope (32-bit float TIFF, native grid) of every frame");
  cmd->add_flag("--save-native", o->save_native,
                "also write the 8-bit B-mode image on the native grid (samples x scanlines)");
  cmd->add_flag("--robot", o->robot,
                "take the poses from the MuJoCo UR3e scan (same as --set scan.poses=robot)");
  AddJobsOption(cmd, &o->jobs, "frame-rendering threads (default: all cores; bytes do not depend on it)");
  cmd->add_option("--format", o->formats,
                  "folder (always) | plus (plus/bmode.mha, labels.mha: PLUS sequence files) | slicer (slicer/:\n"
                  "*.seq.nrrd, ground_truth.mrk.json, meshes): comma-separated (docs/file-formats.md)")
      ->delimiter(',');
  AddOutOption(cmd, &o->out);
  cmd->callback([o]() { RunExport(*o); });
}

}  // namespace bifurc::cli
