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
///  - `bifurc calibrate --sweep SWEEP --wires WIRES.yaml|DEVICESET.xml [--validation SWEEP]
///    [--compare CALIBRATION] [--truth SCENARIO.yaml] [--set calibration.estimator.K=V]... --out DIR`:
///    the same estimator on a recorded calibration sweep (real or simulated; a folder, or a PLUS
///    or Slicer sequence file, with or without a prior calibration: without one, the N-wire
///    closed form starts it): calibration.yaml, observations.csv, result.json; with --validation
///    PLUS's errors on a second recording, with --compare the distance to another calibration
///    (a PLUS result) and its errors, with --truth the error against the scenario's injected
///    calibration and delay.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include "pipeline/core/image_io.h"
#include <optional>
#include <sstream>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/calibration/calibration_validation.h"
#include "pipeline/calibration/n_wire.h"
#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/core/check.h"
#include "pipeline/core/pose.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/formats/plus_device_set.h"
#include "pipeline/formats/sequence_input.h"
#include "pipeline/core/recorded_sweep.h"
#include "sim/calibration/freehand_calibration.h"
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
  std::string validation;
  std::string compare;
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
            nlohmann::json extra, const std::string& out, bool quiet, const std::vector<std::string>& lines = {}) {
  const fs::path dir(out);
  WriteFileAtomic((dir / "calibration.yaml").string(),
                  SweepCalibrationToYaml(ToSweepCalibration(r)));
  WriteFileAtomic((dir / "observations.csv").string(), ObservationsCsv(r, wires, sweep));
  nlohmann::json j = CalibrationReportJson(r, wires, truth);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  WriteFileAtomic((dir / "result.json").string(), j.dump(2) + "\n");
  for (const std::string& w : CalibrationWarnings(r))
    std::cerr << "bifurc calibrate: warning: " << w << "\n";
  if (quiet) return;
  std::cout << "bifurc calibrate: " << CalibrationSummary(r, truth) << " -> " << out << "\n";
  for (const std::string& line : lines) std::cout << "  " << line << "\n";
}

void RunFreehand(const CalibrateOptions& o, const Scenario& s);

void RunScenario(const CalibrateOptions& o) {
  const Scenario s = LoadScenario(o.scenario, o.sets);
  if (s.calibration.acquisition == CalibrationAcquisition::kFreehand) return RunFreehand(o, s);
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

// The phantom: a wires file, or a PLUS device set (its PhantomDefinition and registration).
struct Phantom {
  WiresFile file;
  std::vector<Wire> wires;
  std::vector<NWire> n_wires;
  std::optional<formats::PlusDeviceSet> device_set;
};

Phantom ReadPhantom(const std::string& path) {
  Phantom p;
  if (formats::IsXmlFile(path)) {
    p.device_set = formats::ReadPlusDeviceSet(path);
    if (!p.device_set->has_phantom)
      throw InputError(path + ": PhantomDefinition: missing (--wires needs the calibration phantom's wires)");
    p.file = p.device_set->phantom;
  } else {
    p.file = ReadWiresFile(path);
  }
  p.wires = WiresInBase(p.file);
  p.n_wires = NWiresOf(p.file, p.wires, path);
  return p;
}

// A calibration recording as the estimator reads it.
struct Recording {
  RecordedSweep sweep;
  std::vector<cv::Mat> images;
  formats::ImportedSweep imported;  // a sequence file's
  bool sequence = false;
  WireCalibrationInput input;
};

Recording ReadRecording(const std::string& path, const CalibrateOptions& o, const Phantom& phantom,
                        const WireCalibrationConfig& config) {
  Recording rec;
  rec.sequence = formats::IsSequenceFile(path);
  // The device set's wires are in its reference frame: the probe pose must be given in it.
  if (phantom.device_set && rec.sequence) {
    const auto name = formats::SplitTransformName(o.sequence.probe_to_world);
    if (name && name->to != phantom.device_set->reference_frame)
      throw InputError("--probe-to-world " + o.sequence.probe_to_world + ": the device set's wires are in " +
                       phantom.device_set->reference_frame + " (" + phantom.device_set->phantom_frame + " to " +
                       phantom.device_set->reference_frame + "); name the probe pose in it, e.g. " + phantom.device_set->probe_frame +
                       "To" + phantom.device_set->reference_frame);
  }
  if (rec.sequence) {
    formats::SequenceInputOptions so = o.sequence;
    so.require_calibration = false;
    if (phantom.device_set) so.fixed = &phantom.device_set->coordinate_definitions;
    // The spacing when the file states none: the key, or the device set's nominal spacing.
    if (config.nominal_pixel_spacing_mm[0] > 0) {
      so.nominal_spacing_mm = config.nominal_pixel_spacing_mm;
      so.nominal_spacing_source = "calibration.estimator.nominal_pixel_spacing_mm";
    } else if (phantom.device_set && phantom.device_set->transducer_spacing_mm[0] > 0) {
      so.nominal_spacing_mm = phantom.device_set->transducer_spacing_mm;
      so.nominal_spacing_source = phantom.device_set->path + ": TransducerOriginPixel to TransducerOrigin";
    } else if (phantom.device_set && phantom.device_set->approximate_spacing_mm > 0) {
      so.nominal_spacing_mm = {phantom.device_set->approximate_spacing_mm, phantom.device_set->approximate_spacing_mm};
      so.nominal_spacing_source = phantom.device_set->path + ": Segmentation ApproximateSpacingMmPerPixel";
    }
    rec.imported = formats::ReadSequenceSweep(path, so);
    rec.sweep = rec.imported.sweep;
    rec.images = rec.imported.images;
  } else {
    rec.sweep = ReadSweep(path);
    rec.images = LoadCalibrationImages(rec.sweep);
  }
  rec.input = WireCalibrationInput::FromSweep(rec.sweep);
  if (rec.sequence) {
    rec.input.has_prior = rec.imported.has_calibration;
    rec.input.spacing_stated = rec.imported.spacing_stated;
    rec.input.skew_prior_deg = rec.imported.image_plane.skew_deg;
  }
  return rec;
}

CalibrationRecording RecordingOf(const RecordedSweep& sweep) {
  CalibrationRecording r;
  for (const SweepFrame& f : sweep.frames) {
    r.times_s.push_back(f.time_s);
    r.X_WP.push_back(f.X_WP);
  }
  return r;
}

std::string Num(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string ErrorsLine(const CalibrationErrors& e) {
  return "3D reprojection " + Num(e.reprojection_3d_mean_mm) + " mm (std " + Num(e.reprojection_3d_std_mm) + ", " +
         std::to_string(e.reprojection_3d_points) + " middle wires in " + std::to_string(e.labelled_frames) + " of " +
         std::to_string(e.frames) + " images), point to wire " + Num(e.point_to_wire_mean_mm) + " mm";
}

// A calibration to compare with: a PLUS calibration (.xml) or calibration.yaml.
struct Compared {
  ImagePlane plane;
  double pose_time_offset_s = 0;
  std::optional<formats::PlusCalibrationReport> report;
};

Compared ReadCompared(const std::string& path, const WireCalibrationResult& r) {
  Compared c;
  if (formats::IsXmlFile(path)) {
    const formats::PlusCalibrationFile f = formats::ReadPlusCalibration(path);
    const Eigen::Vector3d cx = f.image_to_probe_mm.block<3, 1>(0, 0), cy = f.image_to_probe_mm.block<3, 1>(0, 1);
    if (!(cx.norm() > 1e-9) || !(cy.norm() > 1e-9) || cx.normalized().cross(cy.normalized()).norm() < 1e-6)
      throw InputError(path + ": ImageToProbe: its first two columns must be non-zero and not parallel");
    c.plane = ImagePlane::FromPlusMatrix(f.image_to_probe_mm);
    c.report = f.report;
  } else {
    const SweepCalibration s = ReadSweepCalibration(path);
    c.plane.X_PI = s.X_PI.ToPose();
    c.plane.pixel_spacing_mm = s.pixel_spacing_mm[0] > 0 ? s.pixel_spacing_mm : r.plane.pixel_spacing_mm;
    c.pose_time_offset_s = s.pose_time_offset_s;
  }
  return c;
}

// Solves the recordings o.sweep (with o.validation, o.compare) against the phantom o.wires and
// writes the outputs into o.out: what `--sweep` does, and the simulated freehand run after it
// wrote its PLUS files.
void SolveRecordings(const CalibrateOptions& o, WireCalibrationConfig config, const std::optional<TrueCalibration>& truth,
                     nlohmann::json extra) {
  // First, so that a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const Phantom phantom = ReadPhantom(o.wires);
  if (!o.validation.empty() && phantom.n_wires.empty())
    throw InputError("--validation " + o.validation + ": PLUS's validation errors need N-wires (n_wires in the wires file " +
                     o.wires + ", or a PLUS device set)");
  // A device set's clip rectangle bounds the echo search unless the key does.
  if (phantom.device_set && config.detection.roi_px[2] == 0 && phantom.device_set->clip_rectangle_px[2] > 0)
    for (int i = 0; i < 4; ++i) config.detection.roi_px[i] = phantom.device_set->clip_rectangle_px[i];
  // The calibration recording: a folder or a sequence file (its calibration, if any, the prior).
  const Recording rec = ReadRecording(o.sweep, o, phantom, config);
  std::optional<Recording> val;
  if (!o.validation.empty()) val = ReadRecording(o.validation, o, phantom, config);
  for (const Recording* x : std::initializer_list<const Recording*>{&rec, val ? &*val : nullptr}) {
    if (!x) continue;
    if (!x->imported.warning.empty()) std::cerr << "bifurc calibrate: warning: " << x->imported.warning << "\n";
    for (const std::string& note : x->imported.notes) std::cerr << "bifurc calibrate: note: " << note << "\n";
  }
  const std::string where = rec.sequence ? o.sweep : (std::filesystem::path(rec.sweep.dir) / rec.sweep.header.frames).string();
  const std::vector<std::vector<WireEcho>> echoes = DetectSweepEchoes(rec.sweep, rec.images, config.detection, where);
  const WireCalibrationResult r =
      SolveWireCalibration(rec.input, phantom.wires, echoes, config.solver, where, phantom.n_wires, config.n_wire_start);
  extra["sweep"] = o.sweep;
  extra["wires"] = o.wires;
  extra["frames"] = rec.sweep.frames.size();
  if (rec.sequence) {
    extra["frames_skipped"] = rec.imported.skipped_frames.size();
    extra["probe_pose"] = {{"name", o.sequence.probe_to_world}, {"computed_as", rec.imported.pose_path}};
    extra["spacing_source"] = rec.imported.spacing_source;
  }
  if (phantom.device_set) extra["phantom"] = phantom.device_set->phantom_name;
  std::vector<std::string> lines;
  // PLUS's errors on the calibration recording and, with --validation, on the second one.
  if (!phantom.n_wires.empty()) {
    const CalibrationErrors own = ValidateCalibration(r.plane, r.pose_time_offset_s, RecordingOf(rec.sweep), echoes,
                                                      phantom.wires, phantom.n_wires, r.plane.pixel_spacing_mm, config.n_wire_start);
    extra["calibration_errors"] = CalibrationErrorsJson(own);
    lines.push_back("calibration recording: " + ErrorsLine(own));
  }
  std::vector<LabelledNWireFrame> val_frames;
  std::vector<std::vector<WireEcho>> val_echoes;
  if (val) {
    RecordedSweep vs = val->sweep;
    vs.header.pixel_spacing_mm = r.plane.pixel_spacing_mm;  // echo sizes at the estimated spacing
    val_echoes = DetectSweepEchoes(vs, val->images, config.detection, o.validation);
    const CalibrationErrors v = ValidateCalibration(r.plane, r.pose_time_offset_s, RecordingOf(vs), val_echoes, phantom.wires,
                                                    phantom.n_wires, r.plane.pixel_spacing_mm, config.n_wire_start, &val_frames);
    extra["validation"] = CalibrationErrorsJson(v);
    extra["validation"]["recording"] = o.validation;
    extra["validation"]["frames_skipped"] = val->imported.skipped_frames.size();
    lines.push_back("validation (" + o.validation + "): " + ErrorsLine(v));
  }
  if (!o.compare.empty()) {
    const Compared c = ReadCompared(o.compare, r);
    nlohmann::json cj;
    cj["calibration"] = o.compare;
    cj["image_to_probe_mm"] = nlohmann::json::array();
    const Eigen::Matrix4d m = c.plane.ToPlusMatrix();
    for (int i = 0; i < 4; ++i) cj["image_to_probe_mm"].push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
    cj["pixel_spacing_mm"] = c.plane.pixel_spacing_mm;
    cj["skew_deg"] = c.plane.skew_deg;
    const double mean = ImagePointMeanDistanceMm(r.plane, c.plane, r.image_width_px, r.image_height_px);
    const double max = ImagePointDistanceMm(r.plane, c.plane, r.image_width_px, r.image_height_px);
    cj["image_point_mean_mm"] = mean;
    cj["image_point_max_mm"] = max;
    cj["rotation_deg"] = RotationDistance(r.plane.X_PI, c.plane.X_PI) / internal::kDeg;
    std::string line = "compared with " + o.compare + ": image corners and centre " + Num(mean) + " mm apart (mean; max " +
                       Num(max) + " mm)";
    if (val) {
      const CalibrationErrors cv = EvaluateCalibration(c.plane, c.pose_time_offset_s, RecordingOf(val->sweep), val_frames,
                                                       phantom.wires, phantom.n_wires);
      cj["validation"] = CalibrationErrorsJson(cv);
      line += "; its validation on the same echoes: " + ErrorsLine(cv);
    }
    if (c.report) {
      cj["reported"] = {{"validation_3d_mean_mm", c.report->validation_mean_mm},
                        {"validation_3d_std_mm", c.report->validation_std_mm},
                        {"calibration_3d_mean_mm", c.report->calibration_mean_mm},
                        {"calibration_3d_std_mm", c.report->calibration_std_mm}};
      line += "; it reports validation " + Num(c.report->validation_mean_mm) + " mm";
    }
    extra["comparison"] = cj;
    lines.push_back(line);
  }
  Report(r, phantom.wires, truth, rec.sweep, extra, o.out, o.quiet, lines);
}

void RunSweep(const CalibrateOptions& o) {
  PrepareOutputDir(o.out);
  if (o.wires.empty())
    throw InputError("--wires: required with --sweep (a wires file or a PLUS device set, docs/calibration.md)");
  for (const std::string& set : o.sets)
    if (set.rfind("calibration.estimator.", 0) != 0)
      throw InputError("--set " + set + ": with --sweep only calibration.estimator.* keys apply");
  const Scenario defaults = ParseScenario("", "<defaults>", o.sets);
  std::optional<TrueCalibration> truth;
  if (!o.truth.empty()) {
    const Scenario t = LoadScenario(o.truth, {});
    truth = TrueCalibrationOf(t.robot, t.scan, t.probe);
  }
  SolveRecordings(o, defaults.calibration.estimator, truth, {{"mode", "recorded sweep"}});
}

// A freehand recording as PLUS writes it: MFA, ElementSpacing 1 1 1 (the spacing is the
// calibration's), zlib, ProbeToTracker and ReferenceToTracker with their statuses, no
// ImageToProbe (there is no calibration yet).
formats::PlusSequence PlusOf(const FreehandRecording& r) {
  formats::PlusSequence s;
  s.orientation = "MFA";
  s.compressed = true;
  for (size_t k = 0; k < r.images.size(); ++k) {
    formats::PlusFrame f;
    f.image = r.images[k];
    f.timestamp_s = r.times_s[k];
    f.other_fields.emplace_back("FrameNumber", std::to_string(k));
    f.transforms["ProbeToTracker"] = {r.probe_to_tracker_mm[k], true, true};
    f.transforms["ReferenceToTracker"] = {r.reference_to_tracker_mm[k], static_cast<bool>(r.reference_ok[k]), true};
    s.frames.push_back(f);
  }
  return s;
}

// calibrate SCENARIO with calibration.acquisition: freehand: the simulated recordings as PLUS
// files and a device set in DIR/plus, then solved as --sweep solves real ones.
void RunFreehand(const CalibrateOptions& o, const Scenario& s) {
  PrepareOutputDir(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const FreehandCalibrationSim sim = SimulateFreehandCalibration(s.scan, s.probe, s.ultrasound, s.calibration, s.seed);
  const double simulate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fs::path plus = fs::path(o.out) / "plus";
  std::error_code ec;
  fs::create_directories(plus, ec);  // a folder that cannot be made shows at the first write
  CalibrateOptions run = o;
  run.sweep = (plus / "calibration.igs.mha").string();
  run.wires = (plus / "PlusDeviceSet_bifurc_freehand.xml").string();
  formats::WritePlusSequence(run.sweep, PlusOf(sim.calibration));
  if (!sim.validation.images.empty()) {
    run.validation = (plus / "validation.igs.mha").string();
    formats::WritePlusSequence(run.validation, PlusOf(sim.validation));
  }
  formats::PlusDeviceSetSpec spec;
  spec.phantom = sim.phantom;
  spec.nominal_spacing_mm = sim.nominal_spacing_mm;
  WriteFileAtomic(run.wires, formats::PlusDeviceSetXml(spec));
  WriteFileAtomic((fs::path(o.out) / "scenario.resolved.yaml").string(), ScenarioToYaml(s));
  run.sequence.probe_to_world = "ProbeToReference";
  nlohmann::json extra;
  extra["mode"] = "simulated freehand (PLUS files)";
  extra["timing_s"] = {{"simulation", simulate_s}, {"bmode_rendering", sim.render_s}};
  SolveRecordings(run, s.calibration.estimator, sim.truth, extra);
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
    if (!o.validation.empty())
      throw InputError("--validation " + o.validation + ": only with --sweep (a scenario simulates its own)");
    if (!o.compare.empty())
      throw InputError("--compare " + o.compare + ": only with --sweep");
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
                  "PLUS .mha/.mhd or Slicer .seq.nrrd (docs/file-formats.md; its ImageToProbe is the prior;\n"
                  "without one the N-wire closed form starts the solve)");
  cmd->add_option("--validation", o->validation,
                  "a second recording of the phantom (folder or sequence file): PLUS's 3D and 2D reprojection\n"
                  "errors of the estimate on it (with --sweep)");
  cmd->add_option("--compare", o->compare,
                  "another calibration (a PLUS result or device set .xml, or calibration.yaml): its distance to the\n"
                  "estimate and its errors on the validation recording (with --sweep)");
  cmd->add_option("--probe-to-world", o->sequence.probe_to_world,
                  "sequence file: transform NAME of the probe pose (NAMETransform; default ProbeToReference)");
  cmd->add_option("--image-to-probe", o->sequence.image_to_probe,
                  "PLUS file: transform NAME of the calibration prior (default ImageToProbe)");
  cmd->add_option("--calibration", o->sequence.calibration_file,
                  "PLUS file: calibration.yaml or a PLUS calibration .xml as the prior instead of the file's\n"
                  "image-to-probe transform");
  cmd->add_option("--wires", o->wires,
                  "wires file of the phantom, in W, or a PLUS device set .xml (its PhantomDefinition N-wires and\n"
                  "Phantom to Reference registration) (with --sweep)");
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
