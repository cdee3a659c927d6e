#include "pipeline/formats/slicer_sequence.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>


#include "pipeline/core/check.h"
#include "pipeline/formats/markups.h"
#include "tests/pipeline/formats/test_sweep.h"

namespace bifurc::formats {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SlicerSequence, RoundTripKeepsPixelsPosesAndTimes) {
  const TestSweep t = MakeTestSweep();
  const std::string dir = TestDir("seqnrrd");
  for (const bool labels : {false, true}) {
    const std::string path = dir + (labels ? "/labels.seq.nrrd" : "/bmode.seq.nrrd");
    WriteSlicerSequence(path, t.sweep, labels ? t.labels : t.bmode, labels);
    const ImportedSweep back = ReadSlicerSequence(path);
    ASSERT_EQ(back.images.size(), t.bmode.size());
    for (size_t k = 0; k < back.images.size(); ++k) {
      EXPECT_TRUE(SameImage(back.images[k], labels ? t.labels[k] : t.bmode[k]));
      EXPECT_EQ(back.sweep.frames[k].time_s, t.sweep.frames[k].time_s);
      EXPECT_LT((back.sweep.frames[k].X_WP.matrix() - t.sweep.frames[k].X_WP.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_NEAR(back.sweep.header.pixel_spacing_mm[1], 0.1953125, 1e-15);
    // The header as the Sequences module documents it (read as text, not through NrrdIO).
    const std::string text = ReadAll(path);
    const std::string header = text.substr(0, text.find("\n\n"));
    for (const std::string& line : std::vector<std::string>{"dimension: 4", "sizes: 17 11 1 5", "kinds: domain domain domain list", "space: left-posterior-superior",
          "encoding: gzip", "axis 3 index type:=numeric",
          std::string("DataNodeClassName:=") + (labels ? "vtkMRMLLabelMapVolumeNode" : "vtkMRMLScalarVolumeNode")})
      EXPECT_NE(header.find("\n" + line + "\n"), std::string::npos) << line << "\n" << header.substr(0, 600);
    EXPECT_NE(header.find("\naxis 3 item 4 ProbeToReferenceTransform:="), std::string::npos);
  }
  fs::remove_all(dir);
}

// Items' transforms are composed as PLUS's repository composes a frame's: without
// ProbeToReference, ImageToReference * inverse(ImageToProbe) gives it; an item whose needed
// transform's status attribute is INVALID is skipped; an affine ImageToProbe (spacing and skew
// in it, unit space directions) is read as spacing x rotation.
TEST(SlicerSequence, ItemTransformsAreComposedAndStatusesApply) {
  const TestSweep t = MakeTestSweep();
  const std::string dir = TestDir("seqcompose");
  const std::string path = dir + "/s.seq.nrrd";
  NrrdFile f = SlicerSequenceFromSweep(t.sweep, t.bmode, false);
  std::vector<std::pair<std::string, std::string>> kv;
  for (const auto& [k, v] : f.key_values)
    if (k.find("ProbeToReferenceTransform") == std::string::npos) kv.emplace_back(k, v);
  kv.emplace_back("axis 3 item 3 ImageToReferenceTransformStatus", "INVALID");
  f.key_values = kv;
  WriteNrrd(path, f);
  const ImportedSweep back = ReadSlicerSequence(path);
  ASSERT_EQ(back.sweep.frames.size(), t.sweep.frames.size() - 1);
  EXPECT_EQ(back.warning, path + ": skipped 1 invalid item: 3 (ProbeToReference INVALID)");
  for (const SweepFrame& fr : back.sweep.frames)
    EXPECT_LT((fr.X_WP.matrix() - t.sweep.frames[fr.frame].X_WP.matrix()).cwiseAbs().maxCoeff(), 1e-9) << fr.frame;
  // The spacing in ImageToProbe instead of the space directions, with 0.2 deg of skew.
  NrrdFile g = SlicerSequenceFromSweep(t.sweep, t.bmode, false);
  g.space_directions[0] = Eigen::Vector3d(1, 0, 0);
  g.space_directions[1] = Eigen::Vector3d(0, 1, 0);
  const double a = 0.1 * 3.14159265358979323846 / 180;
  Eigen::Matrix4d image_to_probe = MatrixMm(t.sweep.header.X_PI.ToPose());
  const Eigen::Matrix3d R = image_to_probe.topLeftCorner<3, 3>();
  image_to_probe.block<3, 1>(0, 0) = 0.15 * R * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  image_to_probe.block<3, 1>(0, 1) = 0.2 * R * Eigen::Vector3d(std::sin(a), std::cos(a), 0);
  for (auto& [k, v] : g.key_values)
    if (k.find("ImageToProbeTransform") != std::string::npos) v = MatrixText(image_to_probe);
  WriteNrrd(path, g);
  const ImportedSweep skewed = ReadSlicerSequence(path);
  EXPECT_NEAR(skewed.sweep.header.pixel_spacing_mm[0], 0.15, 1e-12);
  EXPECT_NEAR(skewed.sweep.header.pixel_spacing_mm[1], 0.2, 1e-12);
  EXPECT_NEAR(skewed.image_plane.skew_deg, 0.2, 1e-9);
  EXPECT_LT((skewed.sweep.header.X_PI.ToPose().linear() - R).cwiseAbs().maxCoeff(), 1e-9);
  fs::remove_all(dir);
}

TEST(SlicerSequence, BadFilesAreOneLineNamingTheFileAndField) {
  const TestSweep t = MakeTestSweep();
  const std::string dir = TestDir("seqbad");
  const std::string path = dir + "/s.seq.nrrd";
  NrrdFile good = SlicerSequenceFromSweep(t.sweep, t.bmode, false);
  good.gzip = false;
  WriteNrrd(path, good);
  const std::string bytes = ReadAll(path);
  auto error_of = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary) << b;
    return Throws([&] { ReadSlicerSequence(path); });
  };
  auto replace = [&](std::string s, const std::string& a, const std::string& b) {
    const size_t at = s.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) s.replace(at, a.size(), b);
    return s;
  };
  // Truncated data and a header that claims more items: NrrdIO's read fails, named.
  const std::string truncated = error_of(bytes.substr(0, bytes.size() - 10));
  EXPECT_EQ(truncated.rfind(path + ": ", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("read"), std::string::npos) << truncated;
  EXPECT_EQ(truncated.find('\n'), std::string::npos);
  const std::string lying = error_of(replace(bytes, "sizes: 17 11 1 5", "sizes: 17 11 1 6"));
  EXPECT_EQ(lying.rfind(path + ": ", 0), 0u) << lying;
  // Sizes whose product passes 2^64 (found by the seq_nrrd fuzz target: the byte count was
  // cast to an integer it does not fit).
  const std::string huge = error_of(replace(bytes, "sizes: 17 11 1 5", "sizes: 1 18446744073709551615 1 1"));
  EXPECT_EQ(huge, path + ": sizes: 1 18446744073709551615 1 1 need 1.84467e+19 bytes, more than the file can hold");
  EXPECT_EQ(error_of("NRRD0004\ntype: float\ndimension: 1\nsizes: 2\nencoding: raw\nendian: little\n\n12345678"),
            path + ": type: must be uint8 or uint16 (got float)");
  EXPECT_EQ(error_of(replace(replace(bytes, "axis 3 item 2 ProbeToReferenceTransform:=", "axis 3 item 2 Other:="),
                             "axis 3 item 2 ImageToReferenceTransform:=", "axis 3 item 2 Another:=")),
            path + ": axis 3 item 2 ProbeToReferenceTransform: missing, and the item's transforms do not connect Probe to "
                   "Reference");
  EXPECT_EQ(error_of(replace(bytes, "kinds: domain domain domain list", "kinds: domain domain domain domain")),
            path + ": kinds: must be domain domain domain list (got domain domain domain domain)");
  // Detached data files that are not regular files (NrrdIO would wait on a FIFO, or read "-"
  // from standard input), and numbered data files.
  const std::string detached = "NRRD0004\ntype: uint8\ndimension: 1\nsizes: 4\nencoding: raw\ndata file: ";
  EXPECT_EQ(error_of(detached + "missing.raw\n\n"), path + ": data file: missing.raw: file missing");
  EXPECT_EQ(error_of(detached + ".\n\n"), path + ": data file: .: is a directory, not a file");
  EXPECT_EQ(error_of(detached + "-\n\n"), path + ": data file: - (standard input) is not read; name a file");
  ASSERT_EQ(::mkfifo((dir + "/pipe.raw").c_str(), 0600), 0);
  EXPECT_EQ(error_of(detached + "pipe.raw\n\n"),
            path + ": data file: pipe.raw: not a regular file (a FIFO, socket or device)");
  EXPECT_EQ(error_of(detached + "d%03d.raw 1 4 1\n\n"),
            path + ": data file: d%03d.raw 1 4 1: numbered data files are not read (one data file, a LIST of them, or the "
                   "data in the header file)");
  std::ofstream(dir + "/four.raw", std::ios::binary) << "abcd";
  EXPECT_EQ(error_of(detached + "four.raw\n\n").find("data file"), std::string::npos) << "a regular data file is read";
  // Fewer index values than items.
  NrrdFile few = good;
  for (auto& [k, v] : few.key_values)
    if (k == "axis 3 index values") v = v.substr(0, v.rfind(' '));
  WriteNrrd(path, few);
  EXPECT_EQ(Throws([&] { ReadSlicerSequence(path); }), path + ": axis 3 index values: fewer values than the 5 items");
  fs::remove_all(dir);
}

TEST(Markups, PointListFollowsTheSlicerSchema) {
  const nlohmann::json j = MarkupsJson("truth", {{"carina", "apex", Eigen::Vector3d(1, 2, 3)}});
  EXPECT_NE(j["@schema"].get<std::string>().find("markups-schema-v1.0.3.json"), std::string::npos);
  const auto& m = j["markups"][0];
  EXPECT_EQ(m["type"], "Fiducial");
  EXPECT_EQ(m["coordinateSystem"], "LPS");
  EXPECT_EQ(m["coordinateUnits"], "mm");
  EXPECT_EQ(m["controlPoints"][0]["label"], "carina");
  EXPECT_EQ(m["controlPoints"][0]["position"], nlohmann::json({1.0, 2.0, 3.0}));
  EXPECT_EQ(m["controlPoints"][0]["positionStatus"], "defined");
}

}  // namespace
}  // namespace bifurc::formats
