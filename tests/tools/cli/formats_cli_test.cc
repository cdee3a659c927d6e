// The field's file formats as a user meets them: export and
// run write PLUS and 3D Slicer files that an independent reader (tests/tools/cli/formats_reader.py,
// VTK) opens; detect gives the same detections on them as on the folder; a hand-made PLUS file
// (another program's) is read, its invalid frame skipped, and detected; bad files are one line,
// exit 2, no result.json; calibrate --sweep takes a PLUS file; dataset writes nnU-Net and MONAI
// layouts. (calibrate --sweep on a PLUS file: tests/tools/cli/cli_calibrate_test.cc.)
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "pipeline/formats/plus_sequence.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/recorded_sweep.h"
#include "sim/analytic_tubes.h"
#include "pipeline/calibration/calibration_file.h"
#include "pipeline/core/file_io.h"
#include "tests/tools/cli/cli_run.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CliFormats : public CliTempDir {};

json Json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Same detections: positions to 1e-9 mm, the same times and counts.
void ExpectSameDetections(const json& a, const json& b, const std::string& what) {
  ASSERT_EQ(a["bifurcations"].size(), b["bifurcations"].size()) << what;
  EXPECT_GE(a["bifurcations"].size(), 1u) << what;
  for (size_t i = 0; i < a["bifurcations"].size(); ++i) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a["bifurcations"][i]["position_mm"][c].get<double>(), b["bifurcations"][i]["position_mm"][c].get<double>(),
                  1e-9)
          << what;
    EXPECT_EQ(a["bifurcations"][i]["time_s"], b["bifurcations"][i]["time_s"]) << what;
  }
  EXPECT_EQ(a["counts"], b["counts"]) << what;
}

bool PythonHasVtk() { return std::system("/usr/bin/python3 -c 'import vtk, numpy' >/dev/null 2>&1") == 0; }

// export --format plus,slicer (robot poses: rotated, off-origin): the independent reader checks
// every file against the folder; detect on the PLUS and the Slicer label sequences gives the
// folder's detections.
TEST_F(CliFormats, ExportedFilesReadIndependentlyAndDetectAsTheFolder) {
  for (const std::string scenario : {"scenarios/robot.yaml --set scan.length_mm=60"}) {
    const std::string out = P("export");
    fs::remove_all(out);
    const CliRun e = Cli("export " + scenario + " --format plus,slicer --out " + out);
    ASSERT_EQ(e.code, 0) << e.err;
    for (const char* f : {"plus/bmode.mha", "plus/labels.mha", "slicer/bmode.seq.nrrd", "slicer/labels.seq.nrrd",
                          "slicer/ground_truth.mrk.json", "slicer/arterial_tree.stl", "result.json"})
      EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
    if (PythonHasVtk()) {
      const int rc = std::system(("/usr/bin/python3 tests/tools/cli/formats_reader.py " + out + " > " + P("reader.txt")).c_str());
      std::ifstream log(P("reader.txt"));
      const std::string text(std::istreambuf_iterator<char>(log), {});
      EXPECT_EQ(rc, 0) << text;
      EXPECT_EQ(Lines(text), 7) << text;  // 2 .mha, 2 .seq.nrrd, markups, 2 meshes
    } else {
      ADD_FAILURE() << "/usr/bin/python3 cannot import vtk: install python3-vtk9 (tools/setup.sh does)";
    }
    const CliRun f = Cli("detect " + out + " --quiet --out " + P("d_folder"));
    const CliRun p = Cli("detect " + out + "/plus/labels.mha --quiet --out " + P("d_plus"));
    const CliRun s = Cli("detect " + out + "/slicer/labels.seq.nrrd --quiet --out " + P("d_slicer"));
    ASSERT_EQ(f.code + p.code + s.code, 0) << f.err << p.err << s.err;
    EXPECT_EQ(p.err + s.err, "");
    const json jf = Json(P("d_folder/result.json"));
    ExpectSameDetections(jf, Json(P("d_plus/result.json")), scenario + " plus");
    ExpectSameDetections(jf, Json(P("d_slicer/result.json")), scenario + " slicer");
    // A B-mode sequence with a backend: the folder's images segmented the same way.
    const std::string classical = " --set segmentation.backend=classical --quiet --out ";
    const CliRun fb = Cli("detect " + out + classical + P("b_folder"));
    const CliRun pb = Cli("detect " + out + "/plus/bmode.mha" + classical + P("b_plus"));
    ASSERT_EQ(fb.code + pb.code, 0) << fb.err << pb.err;
    ExpectSameDetections(Json(P("b_folder/result.json")), Json(P("b_plus/result.json")), scenario + " B-mode, classical");
  }
}

// A label sequence as a tracked PLUS recording stores it (MFA, ElementSpacing 1 1 1,
// ProbeToTracker and ReferenceToTracker, no ImageToProbe) and the calibration as bifurc
// calibrate writes it (calibration.yaml with pixel_spacing_mm): detect composes ProbeToReference
// and finds the folder's bifurcations; without the spacing in calibration.yaml it says why.
TEST_F(CliFormats, TrackedPlusRecordingIsDetectedAsTheFolder) {
  const std::string out = P("export");
  const CliRun e = Cli("export scenarios/robot.yaml --set scan.length_mm=60 --format plus --out " + out);
  ASSERT_EQ(e.code, 0) << e.err;
  formats::PlusSequence seq = formats::ReadPlusSequence(out + "/plus/labels.mha");
  Eigen::Matrix4d reference_to_tracker = Eigen::Matrix4d::Identity();
  reference_to_tracker.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -2, 0.3).normalized()).toRotationMatrix();
  reference_to_tracker.block<3, 1>(0, 3) = Eigen::Vector3d(250, -80, 900);
  seq.orientation = "MFA";
  for (formats::PlusFrame& f : seq.frames) {
    const Eigen::Matrix4d probe_to_reference = f.transforms.at("ProbeToReference").matrix_mm;
    f.transforms.clear();
    f.transforms["ProbeToTracker"] = {reference_to_tracker * probe_to_reference, true, true};
    f.transforms["ReferenceToTracker"] = {reference_to_tracker, true, true};
  }
  formats::WritePlusSequence(P("tracked.mha"), seq);
  const RecordedSweep folder = ReadSweep(out);
  SweepCalibration cal;
  cal.X_PI = folder.header.X_PI;
  cal.pose_time_offset_s = folder.header.pose_time_offset_s;
  WriteFileAtomic(P("no_spacing.yaml"), SweepCalibrationToYaml(cal));
  cal.pixel_spacing_mm = folder.header.pixel_spacing_mm;
  WriteFileAtomic(P("calibration.yaml"), SweepCalibrationToYaml(cal));
  const CliRun f = Cli("detect " + out + " --quiet --out " + P("d_folder"));
  const CliRun t = Cli("detect " + P("tracked.mha") + " --calibration " + P("calibration.yaml") + " --quiet --out " + P("d_tracked"));
  ASSERT_EQ(f.code + t.code, 0) << f.err << t.err;
  const json a = Json(P("d_folder/result.json")), b = Json(P("d_tracked/result.json"));
  ASSERT_EQ(a["bifurcations"].size(), b["bifurcations"].size());
  ASSERT_GE(a["bifurcations"].size(), 1u);
  for (size_t i = 0; i < a["bifurcations"].size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a["bifurcations"][i]["position_mm"][c].get<double>(), b["bifurcations"][i]["position_mm"][c].get<double>(), 1e-6);
  EXPECT_EQ(a["counts"], b["counts"]);
  const CliRun bad = Cli("detect " + P("tracked.mha") + " --calibration " + P("no_spacing.yaml") + " --out " + P("d_bad"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "bifurc: " + P("tracked.mha") +
                         ": ElementSpacing: 1 1 1 is PLUS's 'spacing in the calibration', and the calibration file has no "
                         "pixel_spacing_mm (write pixel_spacing_mm: [lateral, axial] in it, as bifurc calibrate does, or give "
                         "the file's ImageToProbe, or a PLUS calibration .xml with --calibration)\n");
}

// run --save images,masks,plus,slicer: the sweep's sequences and the detections as markups.
TEST_F(CliFormats, RunSavesSequencesAndDetectionMarkups) {
  const CliRun r = Cli("run scenarios/default.yaml --save images,masks,plus,slicer --no-figures --quiet --out " + P("run"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"sweep/plus/bmode.mha", "sweep/plus/labels.mha", "sweep/slicer/labels.seq.nrrd"})
    EXPECT_TRUE(fs::exists(P("run/" + std::string(f)))) << f;
  const json dets = Json(P("run/sweep/slicer/detections.mrk.json"));
  const json result = Json(P("run/result.json"));
  const json& points = dets["markups"][0]["controlPoints"];
  int matched = 0;
  for (const json& d : result["detections"])
    for (const json& p : points)
      if (p["label"].get<std::string>().rfind("detection ", 0) == 0 && p["position"] == d["position_mm"]) ++matched;
  EXPECT_EQ(matched, static_cast<int>(result["detections"].size()));
  EXPECT_GE(matched, 1);
}

// Another program's PLUS file, written here from PLUS's documentation of the sequence file (not
// through the project's writer): ProbeToTracker and ImageToProbe, MF, frame 9 INVALID.
void WriteHandMadePlus(const std::string& path, const AnalyticSweep& s) {
  const RecordedSweep& sweep = s.sweep;
  const int w = sweep.header.image_width_px, h = sweep.header.image_height_px, n = static_cast<int>(s.masks.size());
  std::ostringstream os;
  os.precision(17);
  os << "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
     << "CenterOfRotation = 0 0 0\nCompressedData = False\nDimSize = " << w << " " << h << " " << n
     << "\nElementNumberOfChannels = 1\nElementSpacing = 1 1 1\nOffset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\n"
     << "ElementType = MET_USHORT\nUltrasoundImageOrientation = MF\nUltrasoundImageType = BRIGHTNESS\n";
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  for (int k = 0; k < n; ++k) {
    char f[32];
    std::snprintf(f, sizeof(f), "Seq_Frame%04d_", k);
    Eigen::Matrix4d cal = X_PI.matrix(), probe = sweep.frames[k].X_WP.matrix();
    cal.block<3, 1>(0, 3) *= 1e3;
    probe.block<3, 1>(0, 3) *= 1e3;
    cal.col(0) *= sweep.header.pixel_spacing_mm[0];
    cal.col(1) *= sweep.header.pixel_spacing_mm[1];
    auto row_major = [](const Eigen::Matrix4d& m) {
      std::ostringstream t;
      t.precision(17);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) t << (r + c ? " " : "") << m(r, c);
      return t.str();
    };
    os << f << "FrameNumber = " << k << "\n"
       << f << "ImageToProbeTransform = " << row_major(cal) << "\n" << f << "ImageToProbeTransformStatus = OK\n"
       << f << "ProbeToTrackerTransform = " << row_major(probe) << "\n" << f << "ProbeToTrackerTransformStatus = OK\n"
       << f << "Timestamp = " << sweep.frames[k].time_s << "\n" << f << "ImageStatus = " << (k == 9 ? "INVALID" : "OK")
       << "\n";
  }
  os << "ElementDataFile = LOCAL\n";
  std::string bytes = os.str();
  for (const cv::Mat& m : s.masks) bytes.append(reinterpret_cast<const char*>(m.data), m.total() * 2);
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST_F(CliFormats, HandMadePlusFileIsDetectedWithItsInvalidFrameSkipped) {
  AnalyticSweepSpec spec;
  spec.frames = 60;
  const YSpec y;
  const AnalyticSweep s = MakeAnalyticSweep(MakeY(y), spec);
  WriteHandMadePlus(P("fixture.mha"), s);
  // The default transform name is not in the file: one line, exit 2, and a stale result goes.
  fs::create_directories(P("out"));
  std::ofstream(P("out/result.json")) << "{}";
  const CliRun bad = Cli("detect " + P("fixture.mha") + " --out " + P("out"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "bifurc: " + P("fixture.mha") +
                         ": Seq_Frame0000_ProbeToReferenceTransform: missing (the probe pose), and the frame's "
                         "transforms (ImageToProbe, ProbeToTracker) do not connect Probe to Reference; choose another with "
                         "--probe-to-world\n");
  EXPECT_FALSE(fs::exists(P("out/result.json")));
  const CliRun r = Cli("detect " + P("fixture.mha") + " --probe-to-world ProbeToTracker --image-to-probe ImageToProbe --out " +
                       P("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "bifurc detect: warning: " + P("fixture.mha") + ": skipped 1 invalid frame: 9 (ImageStatus INVALID)\n");
  const json j = Json(P("out/result.json"));
  ASSERT_GE(j["bifurcations"].size(), 1u);
  // Near the analytic Y's carina (closed form, sim/analytic_tubes.h).
  const YGeometry g = YGroundTruth(y);
  const Eigen::Vector3d p(j["bifurcations"][0]["position_mm"][0], j["bifurcations"][0]["position_mm"][1],
                          j["bifurcations"][0]["position_mm"][2]);
  EXPECT_LT((p - g.carina_W * 1e3).norm(), 10) << p.transpose();
  EXPECT_EQ(j["frames"], 59);
}

// Bad PLUS and NRRD input: one line naming the file and the field, exit 2, no result.json.
TEST_F(CliFormats, BadSequenceFilesAreOneLineExitTwoNoResult) {
  ASSERT_EQ(Cli("export scenarios/default.yaml --set scan.length_mm=8 --format plus,slicer --out " + P("e")).code, 0);
  // An uncompressed PLUS file to cut: the label sequence rewritten through the library.
  formats::PlusSequence seq = formats::ReadPlusSequence(P("e/plus/labels.mha"));
  seq.compressed = false;
  formats::WritePlusSequence(P("raw.mha"), seq);
  std::ifstream in(P("raw.mha"), std::ios::binary);
  const std::string good(std::istreambuf_iterator<char>(in), {});
  std::ifstream nin(P("e/slicer/labels.seq.nrrd"), std::ios::binary);
  const std::string nrrd(std::istreambuf_iterator<char>(nin), {});
  auto with = [](std::string s, const std::string& a, const std::string& b) {
    const size_t at = s.find(a);
    if (at != std::string::npos) s.replace(at, a.size(), b);
    return s;
  };
  const std::string dims = "DimSize = 256 256 " + std::to_string(seq.frames.size());
  struct Case {
    std::string name, bytes, field;
  };
  const std::vector<Case> cases{
      {"truncated.mha", good.substr(0, good.size() - 1000), "ElementDataFile: "},
      {"lying.mha", with(good, dims, "DimSize = 256 256 " + std::to_string(seq.frames.size() + 1)), "ElementDataFile: "},
      {"type.mha", with(good, "ElementType = MET_USHORT", "ElementType = MET_FLOAT"), "ElementType: "},
      {"transform.mha", with(good, "Seq_Frame0003_ProbeToReferenceTransform =", "Seq_Frame0003_ProbeToNowhere ="),
       "Seq_Frame0003_ProbeToReferenceTransform: missing"},
      {"truncated.seq.nrrd", nrrd.substr(0, nrrd.size() - 100), "data: "},
      {"lying.seq.nrrd", with(nrrd, "sizes: 256 256 1 ", "sizes: 256 257 1 "), "data: "},
      {"type.seq.nrrd", with(nrrd, "type: unsigned short", "type: float"), "type: must be uint8 or uint16 (got float)"},
      {"transform.seq.nrrd",
       with(with(nrrd, "axis 3 item 2 ProbeToReferenceTransform:=", "axis 3 item 2 Nothing:="),
            "axis 3 item 2 ImageToReferenceTransform:=", "axis 3 item 2 Other:="),
       "axis 3 item 2 ProbeToReferenceTransform: missing"},
  };
  for (const Case& c : cases) {
    ASSERT_NE(c.bytes, good) << c.name;
    std::ofstream(P(c.name), std::ios::binary) << c.bytes;
    fs::create_directories(P("out"));
    std::ofstream(P("out/result.json")) << "{}";
    const CliRun r = Cli("detect " + P(c.name) + " --out " + P("out"));
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_EQ(Lines(r.err), 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("bifurc: " + P(c.name) + ": " + c.field, 0), 0u) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(P("out/result.json"))) << c.name;
  }
}

// dataset --layout nnunet,monai: nnU-Net v2's raw layout and MONAI's decathlon datalist, both
// with the manifest's anatomy splits.
TEST_F(CliFormats, DatasetWritesNnUnetAndMonaiLayouts) {
  const CliRun r = Cli("dataset scenarios/default.yaml --seeds 1..3 --set scan.length_mm=20 --every 4 --val-fraction 0.34 "
                       "--test-fraction 0.34 "
                       "--layout nnunet,monai --quiet --out " + P("data"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string nn = P("data/nnunet/Dataset501_BifurcVessels");
  const json d = Json(nn + "/dataset.json");
  for (const char* k : {"channel_names", "labels", "numTraining", "file_ending"}) EXPECT_TRUE(d.contains(k)) << k;
  EXPECT_EQ(d["file_ending"], ".png");
  // The manifest's rows per split.
  std::ifstream m(P("data/manifest.csv"));
  std::string line;
  std::getline(m, line);
  std::map<std::string, std::set<std::string>> anatomies_of_split;
  int train_val = 0, test = 0;
  while (std::getline(m, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    anatomies_of_split[cells[9]].insert(cells[3]);
    (cells[9] == "test" ? test : train_val) += 1;
  }
  EXPECT_EQ(anatomies_of_split.size(), 3u);
  EXPECT_EQ(d["numTraining"], train_val);
  int images = 0;
  for (const auto& e : fs::directory_iterator(nn + "/imagesTr")) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(std::regex_match(name, std::regex(R"(.+_f\d{5}_0000\.png)"))) << name;
    EXPECT_TRUE(fs::exists(nn + "/labelsTr/" + name.substr(0, name.size() - 9) + ".png")) << name;
    ++images;
  }
  EXPECT_EQ(images, train_val);
  int test_images = 0;
  for (const auto& e : fs::directory_iterator(nn + "/imagesTs")) {
    (void)e;
    ++test_images;
  }
  EXPECT_EQ(test_images, test);
  const json splits = Json(nn + "/splits_final.json");
  for (const json& c : splits[0]["val"]) {
    const std::string id = c.get<std::string>();
    EXPECT_TRUE(anatomies_of_split["val"].count(id.substr(0, id.rfind("_f")))) << id;
  }
  const json monai = Json(P("data/monai_datalist.json"));
  EXPECT_EQ(monai["training"].size() + monai["validation"].size(), static_cast<size_t>(train_val));
  EXPECT_EQ(monai["test"].size(), static_cast<size_t>(test));
  for (const char* key : {"training", "validation", "test"})
    for (const json& item : monai[key]) {
      EXPECT_TRUE(fs::exists(P("data/" + item["image"].get<std::string>())));
      EXPECT_TRUE(fs::exists(P("data/" + item["label"].get<std::string>())));
    }
  EXPECT_EQ(Cli("dataset scenarios/default.yaml --layout coco --out " + P("bad")).err,
            "bifurc: --layout coco: must be a list of manifest | nnunet | monai\n");
}

}  // namespace
}  // namespace bifurc
