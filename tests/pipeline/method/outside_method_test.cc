// Methods from outside (pipeline/method/outside_method.h): predictions.json as the pipeline takes
// it (positions, insertion point, times, vessel centres), every refused document, the method
// table, and a command run on the recorded sweep folder it is given.
#include "pipeline/method/outside_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/core/command.h"
#include "pipeline/core/recorded_sweep.h"

namespace bifurc {
namespace {

using json = nlohmann::json;

// A straight sweep along z of W: frame k's image plane is z = 2k mm (X_WP a translation, the
// calibration the identity, so pixel (u, v) of frame k is (0.5 u, 0.5 v, 2 k) mm), images 64 x 48
// px of 0.5 mm, frame numbers from 100, 0.1 s apart.
RecordedSweep OutsideSweep(int n = 11) {
  RecordedSweep s;
  s.dir = "(test)";
  s.header.image_width_px = 64;
  s.header.image_height_px = 48;
  s.header.pixel_spacing_mm = {0.5, 0.5};
  for (int k = 0; k < n; ++k) {
    SweepFrame f;
    f.frame = 100 + k;
    f.time_s = 0.1 * k;
    f.X_WP = Eigen::Isometry3d::Identity();
    f.X_WP.translation() = Eigen::Vector3d(0, 0, 0.002 * k);  // the planes z = 0, 2, ... 20 mm
    s.frames.push_back(f);
  }
  return s;
}

std::string PredictionsErrorOf(const std::string& text, const RecordedSweep* sweep) {
  try {
    ParsePredictions(text, "p.json", sweep);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Predictions, ADocumentBecomesTheBifurcationsBifurcReports) {
  const RecordedSweep s = OutsideSweep();
  const Predictions p = ParsePredictions(
      R"({"method": "mine v2",
          "bifurcations": [{"position_mm": [10, 5, 7.1], "confidence": 0.75}, {"position_mm": [1, 2, 19], "time_s": 0.55}],
          "insertion_point_mm": [10, 5, 15.9],
          "vessel_centres": [{"frame": 103, "u_px": 20.5, "v_px": 10, "radius_px": 4}, {"frame": 103, "u_px": 1, "v_px": 2}]})",
      "p.json", &s);
  EXPECT_EQ(p.method, "mine v2");
  ASSERT_EQ(p.bifurcations.size(), 2u);
  EXPECT_TRUE(p.bifurcations[0].position_W.isApprox(Eigen::Vector3d(0.010, 0.005, 0.0071)));
  EXPECT_EQ(*p.bifurcations[0].confidence, 0.75);
  // No time given: the frame whose plane is closest (z = 7.1 mm: frame 4 at 8 mm, 0.9 mm away
  // against frame 3's 1.1 mm; at 0.4 s).
  EXPECT_DOUBLE_EQ(p.bifurcations[0].time_s, 0.4);
  EXPECT_DOUBLE_EQ(p.bifurcations[1].time_s, 0.55);
  EXPECT_FALSE(p.bifurcations[1].confidence.has_value());
  // The insertion point belongs to the first bifurcation (the method's choice).
  ASSERT_TRUE(p.bifurcations[0].insertion.has_value());
  EXPECT_FALSE(p.bifurcations[1].insertion.has_value());
  EXPECT_TRUE(p.bifurcations[0].insertion->point.p_W.isApprox(Eigen::Vector3d(0.010, 0.005, 0.0159)));
  EXPECT_NEAR(p.bifurcations[0].insertion->distance_to_bifurcation_mm, 8.8, 1e-9);
  EXPECT_EQ(p.bifurcations[0].insertion->point.frame_index, 8);  // the plane at 16 mm
  EXPECT_NEAR(p.bifurcations[0].insertion->point.depth_mm, 5, 1e-9);  // y_I of the point
  // Vessel centres by frame index.
  ASSERT_EQ(p.centres.size(), s.frames.size());
  ASSERT_EQ(p.centres[3].detections.size(), 2u);
  EXPECT_EQ(p.centres[3].detections[0].u_px, 20.5);
  EXPECT_EQ(p.centres[3].detections[0].radius_px, 4);
  EXPECT_TRUE(p.centres[0].detections.empty());
  // Back to a document and read again: the same values.
  const Predictions q = PredictionsFromJson(PredictionsJson(p, &s), "again", &s);
  ASSERT_EQ(q.bifurcations.size(), 2u);
  EXPECT_EQ(q.bifurcations[0].position_W, p.bifurcations[0].position_W);
  EXPECT_EQ(q.bifurcations[0].time_s, p.bifurcations[0].time_s);
  EXPECT_EQ(q.bifurcations[0].insertion->point.p_W, p.bifurcations[0].insertion->point.p_W);
  EXPECT_EQ(q.centres[3].detections.size(), 2u);
  // The pipeline result holds them as BIFURC's: bifurcations, the centres lifted per frame.
  const PipelineResult r = PipelineResultOf(s, p);
  EXPECT_EQ(r.bifurcations.bifurcations.size(), 2u);
  ASSERT_EQ(r.lifted.size(), s.frames.size());
  ASSERT_EQ(r.lifted[3].size(), 2u);
  EXPECT_TRUE(r.lifted[3][0].p_W.isApprox(Eigen::Vector3d(0.01025, 0.005, 0.006)));
}

TEST(Predictions, EveryMalformedDocumentIsOneLineNamingTheField) {
  const RecordedSweep s = OutsideSweep();
  EXPECT_EQ(PredictionsErrorOf("{\"bifurcations\": [", &s).rfind("p.json:", 0), 0u);  // malformed JSON names the file
  EXPECT_EQ(PredictionsErrorOf("[]", &s), "p.json: (top level): must be a JSON object {bifurcations, insertion_point_mm, ...}");
  EXPECT_EQ(PredictionsErrorOf("{}", &s),
            "p.json: bifurcations: missing or not a list (expected [{position_mm, time_s, confidence}, ...], [] for none)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [], "insertion": [1, 2, 3]})", &s),
            "p.json: insertion: unknown field (predictions.json has bifurcations, insertion_point_mm, method, "
            "vessel_centres)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [1, 2, 3], "pos": 1}]})", &s),
            "p.json: bifurcations[0].pos: unknown field (bifurcations[0] has confidence, position_mm, time_s)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"time_s": 1}]})", &s),
            "p.json: bifurcations[0].position_mm: missing (a list of 3 numbers, mm in frame W)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [1, 2]}]})", &s),
            "p.json: bifurcations[0].position_mm: must be a list of 3 numbers, mm in frame W (got [1, 2])");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [1, "2", 3]}]})", &s),
            "p.json: bifurcations[0].position_mm[1]: must be a finite number (got \"2\")");
  // A number JSON cannot hold is malformed JSON (nlohmann refuses it); a NaN token too.
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [1, 2, 1e999]}]})", &s),
            "p.json: invalid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [], "insertion_point_mm": [1, 2, 3]})", &s),
            "p.json: insertion_point_mm: given without a bifurcation (it is the insertion point of bifurcations[0], "
            "the method's choice)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [0.01, 0.02, 0.003]}], "vessel_centres": [{"frame": 7, "u_px": 1, "v_px": 1}]})", &s),
            "p.json: vessel_centres[0].frame: is not a frame of the sweep (got 7)");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [], "vessel_centres": [{"frame": 101, "u_px": 64, "v_px": 1}]})", &s),
            "p.json: vessel_centres[0]: (u_px, v_px) must lie in the 64x48 image (got {\"frame\":101,\"u_px\":64,\"v_px\":1})");
  // Out of the scene: the planes span x 0..31.5, y 0..23.5, z 0..20 mm; 50 mm beyond is refused.
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [0, 0, 70.5]}]})", &s),
            "p.json: bifurcations[0].position_mm: lies outside the scene: more than 50 mm outside the box of the "
            "sweep's image planes (0..31.5, 0..23.5, 0..20 mm in W; got [0, 0, 70.5]): positions are millimetres in the "
            "frame of frames.csv's poses");
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [0, 0, 69.5]}]})", &s), "");
  // Without a sweep (bifurc score with no --sweep): no scene, no frames to check against.
  EXPECT_EQ(PredictionsErrorOf(R"({"bifurcations": [{"position_mm": [0, 0, 7000]}], "vessel_centres": [{"frame": 7, "u_px": 1, "v_px": 1}]})",
                    nullptr),
            "");
  // A NaN or an infinity from a parsed document (a Python dict) is named as such.
  for (const auto& [v, text] : {std::pair<double, const char*>{std::nan(""), "NaN"}, {HUGE_VAL, "Infinity"}}) {
    json doc = {{"bifurcations", json::array({{{"position_mm", {1.0, v, 3.0}}}})}};
    try {
      PredictionsFromJson(doc, "fn", &s);
      ADD_FAILURE() << "a " << text << " was taken";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("fn: bifurcations[0].position_mm[1]: must be a finite number (got ") + text + ")");
    }
  }
}

TEST(OutsideMethod, TheTableNamesEveryBackendAndACommandRunsOnTheSweepFolder) {
  EXPECT_EQ(MethodBackendOf(MethodBackendKind::kBifurc).name, "bifurc");
  EXPECT_EQ(MethodBackendOf(MethodBackendKind::kCommand).name, "command");
  EXPECT_EQ(MethodBackendOf(MethodBackendKind::kPython).name, "python");
  // A command that checks the folder it got and answers with the first frame's plane.
  MethodInput in;
  in.sweep = OutsideSweep(4);
  for (int k = 0; k < 4; ++k) {
    in.masks.push_back(cv::Mat(48, 64, CV_8UC1, cv::Scalar(k ? 255 : 0)));
    in.bmode.push_back(cv::Mat(48, 64, CV_8UC1, cv::Scalar(40)));
  }
  MethodConfig c;
  c.backend = MethodBackendKind::kCommand;
  c.command = {"/bin/sh", "-c",
               "test -f \"$$0/sweep.yaml\" && test -f \"$$0/masks/00103.png\" && test -f \"$$0/images/00100.png\" && "
               "head -1 \"$$0/frames.csv\" > /dev/null && "
               "echo '{\"bifurcations\": [{\"position_mm\": [1, 2, 4]}]}' > \"$$1/predictions.json\"",
               "$IN", "$OUT"};
  const Predictions p = RunOutsideMethod(c, in);
  ASSERT_EQ(p.bifurcations.size(), 1u);
  EXPECT_DOUBLE_EQ(p.bifurcations[0].time_s, 0.2);  // the plane at 4 mm
  // No predictions.json.
  c.command = {"/bin/sh", "-c", "true", "$IN", "$OUT"};
  try {
    RunOutsideMethod(c, in);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "method.command: [/bin/sh -c true $IN $OUT] wrote no predictions.json ($OUT/predictions.json: file missing)");
  }
  // The written sweep reads back as a recorded sweep with its masks.
  const TempFolder dir("method-test");
  WriteMethodSweep(dir.path() + "/s", in);
  const RecordedSweep back = ReadSweep(dir.path() + "/s");
  ASSERT_EQ(back.frames.size(), 4u);
  EXPECT_EQ(back.frames[2].frame, 102);
  EXPECT_EQ(cv::countNonZero(LoadSweepMask(back, 0)), 0);
  EXPECT_EQ(cv::countNonZero(LoadSweepMask(back, 1)), 64 * 48);
}

}  // namespace
}  // namespace bifurc
