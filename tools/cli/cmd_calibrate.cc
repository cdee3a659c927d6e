/// @file
/// `bifurc calibrate`: the paper's wire-phantom calibration of the probe-to-image transform
/// X_PI and the pose/image time offset (docs/calibration.md).
///
///  - `bifurc calibrate SCENARIO.yaml [--set K=V]... --out DIR`: simulates the calibration
///    (the UR3e's trajectory over the scenario's wire tank with the scenario's scan.faults,
///    B-mode images), solves it, and writes DIR as a recorded sweep (sweep.yaml, frames.csv,
///    images/, masks/ with the wire labels) plus true_poses.csv, wire_truth.csv (true crossing
///    pixels), wires.yaml (the phantom as a wires file), calibration.yaml (the estimate:
///    sweep.yaml's X_PI and pose_time_offset_s), observations.csv, scenario.resolved.yaml and,
///    last, result.json (estimate, uncertainty, observability, residuals, truth and error).
///  - `bifurc calibrate --sweep SWEEP --wires WIRES.yaml [--truth SCENARIO.yaml] [--set
///    calibration.estimator.K=V]... --out DIR`: the same estimator on a recorded calibration
///    sweep (real or simulated): calibration.yaml, observations.csv, result.json; with
///    --truth the error against the scenario's injected calibration and delay.

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include "pipeline/core/image_io.h"
#include <optional>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/core/check.h"
#include "pipeline/formats/sequence_input.h"
#include "pipeline/core/recorded_sweep.h"
#include "sim/calibration/wire_calibration_sim.h"
#include "tools/runner/scan_calibration.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/scenario.h"

namespace bifurc::cli {

namespace {

namespace fs = std::filesystem;

struct CalibrateOptions {
  std::string scenario;
  std::string sweep;
  std::string wires;
  std::string truth;
  std::vector<std::string> sets;
  std::string out;
  bool quiet = false;
  formats::SequenceInputOptions sequence;
};

std::string WireTruthCsv(const WireCalibrationSim& sim, const std::vector<Wire>& wires) {
  std::ostringstream os;
  os.precision(10);
  os << "frame,wire,name,u_px,v_px\n";
  for (size_t k = 0; k < sim.truth.size(); ++k)
    for (const WireCrossing& c : sim.truth[k])
      os << sim.sweep.frames[k].frame << "," << c.wire << "," << wires[c.wire].name << ","
         << c.uv_px.x() << "," << c.uv_px.y() << "\n";
  return os.str();
}

void Report(const WireCalibrationResult& r, const std::vector<Wire>& wires,
            const std::optional<TrueCalibration>& truth, const RecordedSweep& sweep,
            nlohmann::json extra, const std::string& out, bool quiet) {
  const fs::path dir(out);
  WriteFileAtomic((dir / "calibration.yaml").string(),
                  SweepCalibrationToYaml(ToSweepCalibration(r)));
  WriteFileAtomic((dir / "observations.csv").string(), ObservationsCsv(r, wires, sweep));
  nlohmann::json j = CalibrationReportJson(r, wires, truth);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  WriteFileAtomic((dir / "result.json").string(), j.dump(2) + "\n");
  for (const std::string& w : CalibrationWarnings(r))
    std::cerr << "bifurc calibrate: warning: " << w << "\n";
  if (!quiet) std::cout << "bifurc calibrate: " << CalibrationSummary(r, truth) << " -> " << out << "\n";
}

void RunScenario(const CalibrateOptions& o) {
  const Scenario s = LoadScenario(o.scenario, o.sets);
  PrepareOutputDir(o.out);
  const fs::path dir(o.out);
  std::error_code ec;  // a folder that cannot be made shows at the first write, as one line naming it
  fs::create_directories(dir / "images", ec);
  fs::create_directories(dir / "masks", ec);
  auto sink = [&](size_t, const SweepFrame& row, const cv::Mat& bmode, const cv::Mat& mask) {
    WritePng((dir / row.image).string(), bmode);
    WritePng((dir / row.mask).string(), mask);
  };
  WireCalibrationSim sim = SimulateWireCalibration(
      s.robot, s.scan, s.probe, s.ultrasound, s.calibration, s.seed, o.out + "/frames.csv", sink);
  sim.sweep.dir = o.out;
  WriteSweep(o.out, sim.sweep);
  std::vector<SweepFrame> true_rows = TrueImagePoseRows(sim.scan);
  for (size_t k = 0; k < true_rows.size(); ++k) {
    true_rows[k].image = sim.sweep.frames[k].image;
    true_rows[k].mask = sim.sweep.frames[k].mask;
  }
  WriteFramesCsv((dir / "true_poses.csv").string(), true_rows);
  const std::vector<Wire> wires = WiresInBase(sim.wires);
  WriteFileAtomic((dir / "wires.yaml").string(), WiresFileToYaml(sim.wires));
  WriteFileAtomic((dir / "wire_truth.csv").string(), WireTruthCsv(sim, wires));
  WriteFileAtomic((dir / "scene.xml").string(), sim.scan.mjcf);
  WriteFileAtomic((dir / "scenario.resolved.yaml").string(), ScenarioToYaml(s));
  nlohmann::json extra;
  extra["mode"] = "simulated";
  extra["frames"] = sim.sweep.frames.size();
  extra["timing_s"] = {{"robot_simulation", sim.simulate_s},
                       {"bmode_rendering", sim.render_s},
                       {"echo_detection", sim.detect_s},
                       {"solve", sim.result.solve_time_s}};
  extra["robot"] = {{"max_tracking_error_mm", sim.scan.stats.max_tracking_error_mm},
                    {"max_orientation_error_deg", sim.scan.stats.max_orientation_error_deg}};
  Report(sim.result, wires, TrueCalibrationOf(s.robot, s.scan, s.probe), sim.sweep, extra, o.out, o.quiet);
}

void RunSweep(const CalibrateOptions& o) {
  if (o.wires.empty())
    throw InputError("--wires: required with --sweep (the wires file, docs/calibration.md)");
  for (const std::string& set : o.sets)
    if (set.rfind("calibration.estimator.", 0) != 0)
      throw InputError("--set " + set + ": with --sweep only calibration.estimator.* keys apply");
  const Scenario defaults = ParseScenario("", "<defaults>", o.sets);
  std::optional<TrueCalibration> truth;
  if (!o.truth.empty()) {
    const Scenario t = LoadScenario(o.truth, {});
    truth = TrueCalibrationOf(t.robot, t.scan, t.probe);
  }
  // A recorded-sweep folder, or a sequence file (PLUS .mha/.mhd, Slicer .seq.nrrd) whose
  // image-to-probe transform is the prior.
  const bool sequence = formats::IsSequenceFile(o.sweep);
  formats::ImportedSweep imported;
  if (sequence) imported = formats::ReadSequenceSweep(o.sweep, o.sequence);
  const RecordedSweep sweep = sequence ? imported.sweep : ReadSweep(o.sweep);
  const WiresFile wires_file = ReadWiresFile(o.wires);
  const std::vector<Wire> wires = WiresInBase(wires_file);
  PrepareOutputDir(o.out);
  if (!imported.warning.empty()) std::cerr << "bifurc calibrate: warning: " << imported.warning << "\n";
  const WireCalibrationResult r =
      sequence ? CalibrateFromImages(sweep, imported.images, wires, defaults.calibration.estimator, o.sweep)
               : CalibrateFromSweep(sweep, wires, defaults.calibration.estimator);
  nlohmann::json extra;
  extra["mode"] = "recorded sweep";
  extra["sweep"] = o.sweep;
  extra["wires"] = o.wires;
  extra["frames"] = sweep.frames.size();
  Report(r, wires, truth, sweep, extra, o.out, o.quiet);
}

void RunCalibrate(const CalibrateOptions& o) {
  if (o.scenario.empty() == o.sweep.empty())
    throw InputError("calibrate: give either a SCENARIO file or --sweep DIR (got " +
                     std::string(o.scenario.empty() ? "neither" : "both") + ")");
  if (!o.scenario.empty()) {
    if (!o.wires.empty())
      throw InputError("--wires " + o.wires +
                       ": only with --sweep (a scenario defines its phantom)");
    if (!o.truth.empty())
      throw InputError("--truth " + o.truth + ": only with --sweep (a scenario is its own truth)");
    RunScenario(o);
  } else {
    RunSweep(o);
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App* app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app->add_subcommand(
      "calibrate",
      "Wire-phantom calibration of the probe-to-image transform X_PI and the pose/image time\n"
      "offset (docs/calibration.md). With SCENARIO: simulates the robot's calibration\n"
      "trajectory over the scenario's wire tank (with its scan.faults), images it, solves, and\n"
      "writes the calibration sweep, calibration.yaml (sweep.yaml keys X_PI and\n"
      "pose_time_offset_s), the error against the injected truth and result.json. With --sweep:\n"
      "the same estimator on a recorded calibration sweep and a wires file.");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file (simulated calibration)", /*required=*/false);
  cmd->add_option("--sweep", o->sweep,
                  "recorded calibration sweep folder (B-mode images required), or a B-mode sequence file:\n"
                  "PLUS .mha/.mhd or Slicer .seq.nrrd (docs/file-formats.md; its ImageToProbe is the prior)");
  cmd->add_option("--probe-to-world", o->sequence.probe_to_world,
                  "sequence file: transform NAME of the probe pose (NAMETransform; default ProbeToReference)");
  cmd->add_option("--image-to-probe", o->sequence.image_to_probe,
                  "PLUS file: transform NAME of the calibration prior (default ImageToProbe)");
  cmd->add_option("--calibration", o->sequence.calibration_file,
                  "PLUS file: calibration.yaml as the prior instead of the file's image-to-probe transform");
  cmd->add_option("--wires", o->wires, "wires file of the phantom, in W (with --sweep)");
  cmd->add_option(
      "--truth", o->truth,
      "scenario whose scan.faults are the true calibration of the sweep (with --sweep)");
  AddSetOption(cmd, &o->sets,
               "override a key: section.KEY=VALUE (repeatable; with --sweep only "
               "calibration.estimator.*)");
  AddOutOption(cmd, &o->out);
  AddQuietFlag(cmd, &o->quiet);
  cmd->callback([o]() { RunCalibrate(*o); });
}

}  // namespace bifurc::cli
