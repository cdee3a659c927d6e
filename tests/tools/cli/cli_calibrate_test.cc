// bifurc calibrate as a user runs it: the simulated calibration, the same estimator on the
// recorded sweep, a scan declaring the estimate, and one-line errors with exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/formats/plus_sequence.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"
#include "sim/analytic_tubes.h"
#include "tests/tools/cli/cli_run.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

nlohmann::json Json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

class CliCalibrate : public CliTempDir {};

constexpr const char* kFaults =
    " --set scan.faults.calibration_translation_mm=[3,-3,2.236]"
    " --set scan.faults.calibration_rotation_deg=[2.5,-3,2.9] --set scan.faults.pose_delay_ms=50";

// The simulated calibration recovers the injected errors; the recorded sweep it writes,
// calibrated again with --sweep, gives the same estimate; a scan with
// calibration.scan_calibration: estimated declares it in sweep.yaml.
TEST_F(CliCalibrate, SimulatesSolvesRecalibratesAndScansWithTheEstimate) {
  const std::string cal = P("cal");
  const CliRun r = Cli("calibrate scenarios/default.yaml" + std::string(kFaults) + " --out " + cal);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* f :
       {"sweep.yaml", "frames.csv", "true_poses.csv", "wire_truth.csv", "wires.yaml",
        "calibration.yaml", "observations.csv", "scenario.resolved.yaml", "result.json"})
    EXPECT_TRUE(fs::exists(fs::path(cal) / f)) << f;
  const nlohmann::json j = Json(fs::path(cal) / "result.json");
  EXPECT_LT(j["error"]["translation_mm"].get<double>(), 0.1);
  EXPECT_LT(j["error"]["rotation_deg"].get<double>(), 0.15);
  EXPECT_LT(std::abs(j["error"]["pose_time_offset_ms"].get<double>()), 0.5);
  EXPECT_TRUE(j["all_observable"].get<bool>());
  EXPECT_NEAR(j["truth"]["pose_time_offset_s"].get<double>(), -0.05, 1e-12);
  const SweepCalibration est = ReadSweepCalibration(cal + "/calibration.yaml");
  EXPECT_NEAR(est.pose_time_offset_s, -0.05, 0.5e-3);

  // The same estimator on the written sweep (lossless PNGs): the same estimate.
  const std::string again = P("again");
  const CliRun s = Cli("calibrate --sweep " + cal + " --wires " + cal + "/wires.yaml --truth " +
                       cal + "/scenario.resolved.yaml --out " + again);
  ASSERT_EQ(s.code, 0) << s.err;
  const SweepCalibration est2 = ReadSweepCalibration(again + "/calibration.yaml");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(est2.X_PI.translation_mm[i], est.X_PI.translation_mm[i], 1e-6);
  EXPECT_NEAR(est2.pose_time_offset_s, est.pose_time_offset_s, 1e-9);
  EXPECT_LT(Json(fs::path(again) / "result.json")["error"]["translation_mm"].get<double>(), 0.1);

  // The same sweep as a PLUS sequence file (docs/file-formats.md): the same estimate.
  {
    const RecordedSweep sweep = ReadSweep(cal);
    std::vector<cv::Mat> images;
    for (const SweepFrame& f : sweep.frames) images.push_back(ReadPng(cal + "/" + f.image));
    formats::WritePlusSequence(P("wires.mha"), formats::PlusFromSweep(sweep, images));
    const CliRun p = Cli("calibrate --sweep " + P("wires.mha") + " --wires " + cal + "/wires.yaml --out " + P("plus"));
    ASSERT_EQ(p.code, 0) << p.err;
    const SweepCalibration est3 = ReadSweepCalibration(P("plus/calibration.yaml"));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(est3.X_PI.translation_mm[i], est2.X_PI.translation_mm[i], 1e-6);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(est3.X_PI.rotation_wxyz[i], est2.X_PI.rotation_wxyz[i], 1e-9);
    EXPECT_NEAR(est3.pose_time_offset_s, est2.pose_time_offset_s, 1e-9);
  }

  // A scan declaring the estimate.
  const std::string scan = P("scan");
  const CliRun sc =
      Cli("scan scenarios/default.yaml --set scan.length_mm=10" + std::string(kFaults) +
          " --set calibration.scan_calibration=estimated --set calibration.estimate_file=" + cal +
          "/calibration.yaml --out " + scan);
  ASSERT_EQ(sc.code, 0) << sc.err;
  EXPECT_NE(sc.out.find("sweep.yaml declares the estimated calibration from " + cal +
                        "/calibration.yaml"),
            std::string::npos)
      << sc.out;
  // bifurc scan writes poses only (no masks), so read its sweep.yaml alone.
  SweepHeader header;
  YamlSource source{scan + "/sweep.yaml", {}, {}};
  ReadConfig(ParseYamlFile(scan + "/sweep.yaml"), "", &source, &header);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(header.X_PI.translation_mm[i], est.X_PI.translation_mm[i], 1e-6);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(header.X_PI.rotation_wxyz[i], est.X_PI.rotation_wxyz[i], 1e-9);
  EXPECT_NEAR(header.pose_time_offset_s, est.pose_time_offset_s, 1e-12);
}

// With an empty estimate_file, `estimated` simulates and solves the scenario's calibration
// first: the scan's sweep.yaml then carries the injected delay as its offset.
TEST_F(CliCalibrate, EstimatedWithoutAFileCalibratesInline) {
  const std::string scan = P("scan");
  const CliRun r =
      Cli("scan scenarios/default.yaml --set scan.length_mm=10" + std::string(kFaults) +
          " --set calibration.scan_calibration=estimated --out " + scan);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("from the scenario's simulated calibration"), std::string::npos) << r.out;
  SweepHeader header;
  YamlSource source{scan + "/sweep.yaml", {}, {}};
  ReadConfig(ParseYamlFile(scan + "/sweep.yaml"), "", &source, &header);
  EXPECT_NEAR(header.pose_time_offset_s, -0.05, 0.5e-3);
  // The assumed X_PI's origin is (-18.93, 0, 150) mm; the injected translation is in I, which is
  // P turned by Rx(90 deg): (3, -3, 2.236) in I is (3, -2.236, -3) in P.
  EXPECT_NEAR(header.X_PI.translation_mm[0], -18.926 + 3, 0.1);
  EXPECT_NEAR(header.X_PI.translation_mm[1], -2.236, 0.1);
  EXPECT_NEAR(header.X_PI.translation_mm[2], 150 - 3, 0.1);
}

// PLUS's own recordings as PLUS wrote them (tests/data/plus): MFA, ElementSpacing 1 1 1,
// ProbeToTracker and ReferenceToTracker, no calibration; the device set's N-wires and
// registration; no prior. The estimate's Image to Probe lies within 1 mm of PLUS's over the
// image's corners and centre and its validation error (PLUS's definition, on the validation
// recording) within 10 % of the one PLUS reports. Measured (docs/calibration.md): 0.34 / 0.59 mm,
// 1.28 vs 1.25 mm and 0.554 vs 0.540 mm for fCal 1.2 / 2.0.
TEST_F(CliCalibrate, PlusRecordingsCalibrateWithoutAPriorAsPlusDoes) {
  const std::string d = "tests/data/plus/";
  struct Set {
    std::string tag, calibration, validation, device_set, result;
    int frames;
  };
  std::vector<Set> sets = {
      Set{"fcal12", "fCal_Test_Calibration_3NWires", "fCal_Test_Validation_3NWires",
          "PlusDeviceSet_fCal_Sim_SpatialCalibration_1.2", "FreehandCalibration3NWires", 188},
      Set{"fcal20", "fCal_Test_Calibration_3NWires_fCal2.0", "fCal_Test_Validation_3NWires_fCal2.0",
          "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0", "FreehandCalibration3NWires_fCal2.0", 190}};
  // Under the sanitizers (tests/test_size.h) the fCal 2.0 recording only: the same code on one
  // of PLUS's two recordings (85 s of the ASan ctest for both).
  if (testing_size::Reduced()) sets.erase(sets.begin());
  for (const Set& set : sets) {
    const std::string out = P(set.tag);
    const CliRun r = Cli("calibrate --sweep " + d + set.calibration + ".igs.mha --wires " + d + set.device_set +
                         ".xml --validation " + d + set.validation + ".igs.mha --compare " + d + set.result +
                         ".results.xml --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = Json(fs::path(out) / "result.json");
    EXPECT_EQ(j["frames"].get<int>(), set.frames) << set.tag;
    EXPECT_EQ(j["probe_pose"]["computed_as"], "inverse(ReferenceToTracker) * ProbeToTracker") << set.tag;
    EXPECT_EQ(j["start"]["kind"], "n_wire") << set.tag;
    EXPECT_TRUE(j["solved"]["pixel_spacing"].get<bool>()) << set.tag;
    EXPECT_LT(j["comparison"]["image_point_mean_mm"].get<double>(), 1.0) << set.tag;
    EXPECT_LT(j["comparison"]["image_point_max_mm"].get<double>(), 1.0) << set.tag;
    const double ours = j["validation"]["reprojection_3d_mm"]["mean"].get<double>();
    const double plus = j["comparison"]["reported"]["validation_3d_mean_mm"].get<double>();
    EXPECT_NEAR(ours / plus, 1, 0.1) << set.tag << ": " << ours << " vs PLUS's " << plus;
    EXPECT_EQ(j["validation"]["reprojection_2d_px"]["per_wire"].size(), 9u);
    // calibration.yaml carries the spacing: the recording reads with it, ElementSpacing 1 being
    // PLUS's "spacing in the calibration".
    const SweepCalibration c = ReadSweepCalibration(out + "/calibration.yaml");
    EXPECT_NEAR(c.pixel_spacing_mm[0], j["estimate"]["pixel_spacing_mm"][0].get<double>(), 1e-9);
    EXPECT_GT(c.pixel_spacing_mm[0], 0.07);
    EXPECT_LT(c.pixel_spacing_mm[0], 0.09);
  }
  // The run: the fCal 2.0 recording with the spacing held at the device set's nominal one:
  // the estimate tilts about the beam, and the report says the tilt follows the lateral spacing.
  const std::string held = P("held");
  const CliRun h = Cli("calibrate --sweep " + d + "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha --wires " + d +
                       "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml --set calibration.estimator.solver.pixel_spacing=hold "
                       "--set calibration.estimator.solver.skew=hold --out " + held);
  ASSERT_EQ(h.code, 0) << h.err;
  EXPECT_NE(h.err.find("warning: pixel spacing held: freed, the data would move pixel_spacing_x by -0.4"), std::string::npos) << h.err;
  EXPECT_NE(h.err.find("rotation_y by 1.2"), std::string::npos) << h.err;
  EXPECT_NE(h.err.find("per pixel_spacing_x unit"), std::string::npos) << h.err;
}

// The simulated freehand recording (scenarios/calibration_freehand.yaml: spacing 1 % off,
// 0.3 deg of skew, 40 ms delay, no prior) goes through the PLUS files it writes: spacing to
// 0.1 %, pose to 0.1 mm and 0.1 deg, delay to 1 ms. With the hand turned 15 deg about the beam
// and the spacing held at the wrong nominal value, the report names the tilt it confounds.
TEST_F(CliCalibrate, FreehandPlusRecordingRecoversSpacingSkewPoseAndDelay) {
  const CliRun r = Cli("calibrate scenarios/calibration_freehand.yaml --out " + P("fh"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"plus/calibration.igs.mha", "plus/validation.igs.mha", "plus/PlusDeviceSet_bifurc_freehand.xml",
                        "calibration.yaml", "observations.csv", "scenario.resolved.yaml"})
    EXPECT_TRUE(fs::exists(P("fh") + "/" + f)) << f;
  const formats::PlusSequence seq = formats::ReadPlusSequence(P("fh/plus/calibration.igs.mha"));
  EXPECT_EQ(seq.orientation, "MFA");
  EXPECT_EQ(seq.element_spacing[0], 1);
  EXPECT_TRUE(seq.frames[0].transforms.count("ProbeToTracker") && seq.frames[0].transforms.count("ReferenceToTracker"));
  EXPECT_FALSE(seq.frames[0].transforms.count("ImageToProbe"));
  EXPECT_NE(r.err.find("(ProbeToReference INVALID: ReferenceToTrackerTransformStatus INVALID)"), std::string::npos) << r.err;
  const nlohmann::json j = Json(P("fh/result.json"));
  const nlohmann::json& e = j["error"];
  EXPECT_LT(e["translation_mm"].get<double>(), 0.1);
  EXPECT_LT(e["rotation_deg"].get<double>(), 0.1);
  EXPECT_LT(std::abs(e["pose_time_offset_ms"].get<double>()), 1.0);
  EXPECT_LT(std::abs(e["pixel_spacing_percent"][0].get<double>()), 0.1);
  EXPECT_LT(std::abs(e["pixel_spacing_percent"][1].get<double>()), 0.1);
  EXPECT_LT(std::abs(e["skew_deg"].get<double>()), 0.05);
  EXPECT_EQ(j["start"]["kind"], "n_wire");
  EXPECT_LT(j["validation"]["reprojection_3d_mm"]["mean"].get<double>(), 0.2);
  const CliRun held = Cli("calibrate scenarios/calibration_freehand.yaml --set calibration.freehand.hand_turn_deg=[0,15,0] "
                          "--set calibration.estimator.solver.pixel_spacing=hold --set calibration.estimator.solver.skew=solve "
                          "--out " + P("held"));
  ASSERT_EQ(held.code, 0) << held.err;
  EXPECT_NE(held.err.find("warning: pixel spacing held: freed, the data would move pixel_spacing_x by 1."), std::string::npos)
      << held.err;
  EXPECT_NE(held.err.find("rotation_y by 1."), std::string::npos) << held.err;
  const nlohmann::json h = Json(P("held/result.json"));
  EXPECT_GT(h["error"]["rotation_deg"].get<double>(), 1.0);  // what holding the wrong spacing costs
}

TEST_F(CliCalibrate, HelpExplainsEveryOption) {
  const CliRun r = Cli("calibrate --help");
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"scenario", "--sweep", "--wires", "--truth", "--set", "--out"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  EXPECT_NE(Cli("--help").out.find("calibrate"), std::string::npos);
}

TEST_F(CliCalibrate, BadInputIsOneLineExitTwoAndNoResult) {
  // A recorded sweep without images (analytic tubes: masks only) and one with dark images.
  const std::string tubes = P("tubes");
  AnalyticSweepSpec spec;
  spec.frames = 6;
  WriteAnalyticSweep(tubes, MakeAnalyticSweep(MakeY(YSpec{}), spec));
  const std::string dark = P("dark");
  RecordedSweep d = ReadSweep(tubes);
  d.dir = dark;
  fs::create_directories(fs::path(dark) / "images");
  fs::copy(fs::path(tubes) / "masks", fs::path(dark) / "masks");
  for (SweepFrame& f : d.frames) {
    f.image = "images/" + std::to_string(f.frame) + ".png";
    cv::imwrite((fs::path(dark) / f.image).string(),
                cv::Mat::zeros(d.header.image_height_px, d.header.image_width_px, CV_8UC1));
  }
  WriteSweep(dark, d);
  const std::string one_wire = P("one_wire.yaml");
  std::ofstream(one_wire) << "wires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 9, 0]}\n";
  const std::string wires = P("wires.yaml");
  std::ofstream(wires) << "wires:\n  - {name: a, from_mm: [0, 0, 0], to_mm: [0, 9, 0]}\n"
                          "  - {name: b, from_mm: [5, 0, 0], to_mm: [5, 9, 0]}\n";
  const std::string out = P("out");
  struct Case {
    std::string args, err;
  } cases[] = {
      {"calibrate --sweep " + dark + " --wires " + one_wire + " --out " + out,
       "bifurc: " + one_wire + ":2:3: wires: must list at least 2 wires (got 1)\n"},
      {"calibrate --sweep " + tubes + " --wires " + wires + " --out " + out,
       "bifurc: " + tubes +
           "/frames.csv: frame 0: image: empty (bifurc calibrate needs the B-mode images)\n"},
      {"calibrate --sweep " + dark + " --wires " + wires + " --out " + out,
       "bifurc: " + dark +
           "/frames.csv: no wire echoes found in 6 images (is this a wire-phantom sweep? "
           "see calibration.estimator.detection; the pixel spacing 0.1484 x 0.1953 mm sets the echo sizes searched "
           "for)\n"},
      {"calibrate --sweep " + dark + " --out " + out,
       "bifurc: --wires: required with --sweep (a wires file or a PLUS device set, docs/calibration.md)\n"},
      {"calibrate scenarios/default.yaml --sweep " + dark + " --out " + out,
       "bifurc: calibrate: give either a SCENARIO file or --sweep DIR (got both)\n"},
      {"calibrate --out " + out,
       "bifurc: calibrate: give either a SCENARIO file or --sweep DIR (got neither)\n"},
      {"calibrate --sweep " + dark + " --wires " + wires + " --set pipeline.delta_n_px=3 --out " +
           out,
       "bifurc: --set pipeline.delta_n_px=3: with --sweep only calibration.estimator.* keys "
       "apply\n"},
      {"calibrate --sweep " + dark + " --wires " + wires +
           " --set calibration.estimator.detection.min_peak_grey=-1 --out " + out,
       "bifurc: --set calibration.estimator.detection.min_peak_grey=-1: "
       "calibration.estimator.detection.min_peak_grey: must be in [0, 255] (got -1)\n"},
      {"calibrate scenarios/default.yaml '--set=calibration.trajectory.segments=[{offset_mm: [0, "
       "450, 0]}]' --out " +
           out,
       "bifurc: calibration.trajectory: the UR3e cannot reach the segments[0] pose"},
      {"scan scenarios/default.yaml --set calibration.scan_calibration=estimated "
       "--set calibration.estimate_file=" +
           P("missing.yaml") + " --out " + out,
       "bifurc: calibration.estimate_file: " + P("missing.yaml") + ": cannot open file\n"},
      {"export scenarios/default.yaml --set calibration.scan_calibration=estimated --out " + out,
       "bifurc: calibration.scan_calibration: estimated needs scan.poses: robot"},
  };
  for (const auto& c : cases) {
    const CliRun r = Cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.substr(0, c.err.size()), c.err) << c.args;
    EXPECT_FALSE(fs::exists(fs::path(out) / "result.json")) << c.args;
  }
}

}  // namespace
}  // namespace bifurc
