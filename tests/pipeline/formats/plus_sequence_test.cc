#include "pipeline/formats/plus_sequence.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/formats/sequence_input.h"
#include "tests/pipeline/formats/test_sweep.h"

namespace bifurc::formats {
namespace {

namespace fs = std::filesystem;

// Round trip through every variant of the container: same pixels, poses to 1e-9 mm, times.
TEST(PlusSequence, RoundTripKeepsPixelsPosesAndTimes) {
  const TestSweep t = MakeTestSweep();
  const std::string dir = TestDir("roundtrip");
  for (const std::string name : {"b.mha", "b.mhd", "z.mha"}) {
    for (const auto* images : {&t.bmode, &t.labels}) {
      PlusSequence s = PlusFromSweep(t.sweep, *images);
      s.compressed = name[0] == 'z';
      const std::string path = dir + "/" + name;
      WritePlusSequence(path, s);
      const ImportedSweep back = SweepFromPlus(ReadPlusSequence(path), path, {});
      ASSERT_EQ(back.images.size(), images->size());
      EXPECT_EQ(back.warning, "");
      for (size_t k = 0; k < images->size(); ++k) {
        EXPECT_TRUE(SameImage(back.images[k], (*images)[k])) << name << " frame " << k;
        EXPECT_EQ(back.sweep.frames[k].time_s, t.sweep.frames[k].time_s);
        EXPECT_LT((back.sweep.frames[k].X_WP.matrix() - t.sweep.frames[k].X_WP.matrix()).cwiseAbs().maxCoeff(), 1e-12);
      }
      const Eigen::Isometry3d a = back.sweep.header.X_PI.ToPose(), b = t.sweep.header.X_PI.ToPose();
      EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_NEAR(back.sweep.header.pixel_spacing_mm[0], 0.1484375, 1e-14);
      EXPECT_NEAR(back.sweep.header.pixel_spacing_mm[1], 0.1953125, 1e-14);
      EXPECT_EQ(back.sweep.header.image_width_px, 17);
      EXPECT_EQ(back.sweep.header.image_height_px, 11);
    }
  }
  EXPECT_TRUE(fs::exists(dir + "/b.raw"));
  fs::remove_all(dir);
}

// A PLUS file as another program writes it, from PLUS's documentation of the sequence file
// (text header, Seq_FrameNNNN_ fields, ElementDataFile = LOCAL last, raw bytes after it):
// ProbeToTracker and ImageToProbe, frame 1 INVALID, orientation `orientation`.
std::string HandMadePlus(const std::string& orientation, const std::string& frame1_status = "INVALID") {
  std::string h =
      "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\n"
      "BinaryDataByteOrderMSB = False\nCenterOfRotation = 0 0 0\nCompressedData = False\n"
      "DimSize = 4 3 3\nElementNumberOfChannels = 1\nElementSpacing = 1 1 1\nOffset = 0 0 0\n"
      "TransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = " +
      orientation + "\nUltrasoundImageType = BRIGHTNESS\n";
  for (int k = 0; k < 3; ++k) {
    const std::string f = "Seq_Frame000" + std::to_string(k) + "_";
    // Image pixels 0.2 mm lateral, 0.3 mm axial; image x = probe y, image y = -probe x.
    h += f + "ImageToProbeTransform = 0 0.3 0 5 0.2 0 0 -7 0 0 -1 2 0 0 0 1\n";
    h += f + "ImageToProbeTransformStatus = OK\n";
    h += f + "ProbeToTrackerTransform = 1 0 0 " + std::to_string(10 * k) + " 0 1 0 100 0 0 1 -50 0 0 0 1\n";
    h += f + "ProbeToTrackerTransformStatus = " + (k == 1 ? frame1_status : "OK") + "\n";
    h += f + "FrameNumber = " + std::to_string(40 + k) + "\n";
    h += f + "Timestamp = " + std::to_string(12.5 + 0.1 * k) + "\n";
    h += f + "UnfilteredTimestamp = " + std::to_string(12.5 + 0.1 * k) + "\n";
    h += f + "ImageStatus = OK\n";
  }
  h += "ElementDataFile = LOCAL\n";
  for (int k = 0; k < 3; ++k)
    for (int v = 0; v < 3; ++v)
      for (int u = 0; u < 4; ++u) h += static_cast<char>(100 * k + 10 * v + u);
  return h;
}

void WriteBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(PlusSequence, HandMadeFileIsReadWithItsNamesAndTheInvalidFrameSkipped) {
  const std::string dir = TestDir("handmade");
  const std::string path = dir + "/fixture.mha";
  WriteBytes(path, HandMadePlus("MF"));
  PlusImportOptions o;
  o.probe_to_world = "ProbeToTracker";
  const ImportedSweep s = SweepFromPlus(ReadPlusSequence(path), path, o);
  ASSERT_EQ(s.sweep.frames.size(), 2u);
  EXPECT_EQ(s.sweep.frames[0].frame, 0);
  EXPECT_EQ(s.sweep.frames[1].frame, 2);
  EXPECT_EQ(s.warning, path + ": skipped 1 invalid frame: 1 (ProbeToTrackerTransformStatus INVALID)");
  EXPECT_DOUBLE_EQ(s.sweep.frames[1].time_s, 12.7);
  // Closed form: spacing = column norms, X_PI = normalised columns, translation mm -> m.
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[0], 0.2);
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[1], 0.3);
  Eigen::Matrix3d R;
  R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Isometry3d X_PI = s.sweep.header.X_PI.ToPose();
  EXPECT_LT((X_PI.linear() - R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((X_PI.translation() - Eigen::Vector3d(5e-3, -7e-3, 2e-3)).norm(), 1e-15);
  EXPECT_LT((s.sweep.frames[1].X_WP.translation() - Eigen::Vector3d(0.02, 0.1, -0.05)).norm(), 1e-15);
  EXPECT_EQ(s.images[1].at<uint8_t>(2, 3), 223);  // frame 2, v 2, u 3
  // The default name is not in the file: one line naming the field.
  EXPECT_EQ(Throws([&] { SweepFromPlus(ReadPlusSequence(path), path, {}); }),
            path + ": Seq_Frame0000_ProbeToReferenceTransform: missing (the probe pose), and the frame's transforms "
                   "(ImageToProbe, ProbeToTracker) do not connect Probe to Reference; choose another with --probe-to-world");
  fs::remove_all(dir);
}

TEST(PlusSequence, OrientationsAreFlippedToMarkedFar) {
  const std::string dir = TestDir("orientation");
  PlusImportOptions o;
  o.probe_to_world = "ProbeToTracker";
  const std::string mf = dir + "/mf.mha";
  WriteBytes(mf, HandMadePlus("MF", "OK"));
  const ImportedSweep ref = SweepFromPlus(ReadPlusSequence(mf), mf, o);
  // PLUS writes a third letter for the elevation axis (MFA, MFD): 2D frames lie at z = 0, so only
  // the first two letters flip the pixels.
  for (const std::string orientation : {"UF", "MN", "UN", "MFA", "MFD", "UFA", "MND", "UNA", "UND"}) {
    const std::string path = dir + "/" + orientation + ".mha";
    WriteBytes(path, HandMadePlus(orientation, "OK"));
    const ImportedSweep s = SweepFromPlus(ReadPlusSequence(path), path, o);
    for (int v = 0; v < 3; ++v)
      for (int u = 0; u < 4; ++u) {
        const int su = orientation[0] == 'U' ? 3 - u : u, sv = orientation[1] == 'N' ? 2 - v : v;
        EXPECT_EQ(s.images[2].at<uint8_t>(v, u), ref.images[2].at<uint8_t>(sv, su)) << orientation;
      }
  }
  for (const std::string bad : {"FM", "MFX", "MFAA", "mf"}) {
    const std::string path = dir + "/bad.mha";
    WriteBytes(path, HandMadePlus(bad, "OK"));
    EXPECT_EQ(Throws([&] { ReadPlusSequence(path); }),
              path + ": UltrasoundImageOrientation: must be MF, UF, MN or UN for 2D B-mode frames, optionally followed by A "
                     "or D (the elevation axis, as PLUS writes MFA) (got " + bad + ")");
  }
  fs::remove_all(dir);
}

// A tracked recording as PLUS's fCal writes it (MFA, ElementSpacing 1 1 1, ProbeToTracker and
// ReferenceToTracker, no ImageToProbe), the reference marker occluded in frame `occluded`.
std::string TrackedPlus(int occluded, const std::string& image_to_probe = "") {
  std::string h =
      "ObjectType = Image\nNDims = 3\nAnatomicalOrientation = RAI\nBinaryData = True\n"
      "BinaryDataByteOrderMSB = False\nCompressedData = False\nDimSize = 4 3 3\nElementSpacing = 1 1 1\n"
      "Offset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_UCHAR\nUltrasoundImageOrientation = MFA\n";
  const std::vector<std::string> probe = {
      "-0.0215859 0.20331 0.978876 264.765 -0.156876 0.966287 -0.204155 16.5199 -0.987382 -0.157969 0.0110363 -8.81807 0 0 0 1",
      "-0.0212408 0.203836 0.978775 264.877 -0.156974 0.966173 -0.204618 16.5199 -0.987374 -0.157988 0.0114746 -8.81807 0 0 0 1",
      "-0.0208243 0.204424 0.978661 264.877 -0.157086 0.966046 -0.205132 16.4083 -0.987365 -0.158006 0.011995 -8.81807 0 0 0 1"};
  const std::vector<std::string> reference = {
      "-0.106169 0.984401 -0.140294 249.585 -0.076174 -0.148729 -0.98594 82.5996 -0.991426 -0.0939896 0.0907762 -42.0812 0 0 0 1",
      "-0.105917 0.984393 -0.140544 249.696 -0.0759356 -0.148934 -0.985927 82.7112 -0.991471 -0.0937538 0.0905251 -42.0812 0 0 0 1",
      "-0.105665 0.984393 -0.14073 249.696 -0.0757039 -0.149075 -0.985924 82.5996 -0.991516 -0.0935239 0.0902744 -41.9695 0 0 0 1"};
  for (int k = 0; k < 3; ++k) {
    const std::string f = "Seq_Frame000" + std::to_string(k) + "_";
    h += f + "ProbeToTrackerTransform = " + probe[k] + "\n" + f + "ProbeToTrackerTransformStatus = OK\n";
    h += f + "ReferenceToTrackerTransform = " + reference[k] + "\n" + f + "ReferenceToTrackerTransformStatus = " +
         (k == occluded ? "INVALID" : "OK") + "\n";
    if (!image_to_probe.empty()) h += f + "ImageToProbeTransform = " + image_to_probe + "\n";
    h += f + "Timestamp = " + std::to_string(425.4 + 0.08 * k) + "\n" + f + "ImageStatus = OK\n";
  }
  h += "ElementDataFile = LOCAL\n" + std::string(36, 'x');
  return h;
}

// ProbeToReference is not stored: PLUS's transform repository computes it as
// inverse(ReferenceToTracker) * ProbeToTracker; a frame whose reference marker is INVALID is
// skipped and named.
TEST(PlusSequence, ProbeToReferenceIsComposedFromTheTrackerTransformsAsPlusDoes) {
  const std::string dir = TestDir("tracked");
  const std::string path = dir + "/tracked.mha";
  WriteBytes(path, TrackedPlus(1));
  const PlusSequence seq = ReadPlusSequence(path);
  EXPECT_EQ(seq.orientation, "MFA");
  PlusImportOptions o;
  o.require_calibration = false;
  o.nominal_spacing_mm = {0.078, 0.078};
  o.nominal_spacing_source = "test";
  const ImportedSweep s = SweepFromPlus(seq, path, o);
  ASSERT_EQ(s.sweep.frames.size(), 2u);
  EXPECT_EQ(s.warning, path + ": skipped 1 invalid frame: 1 (ProbeToReference INVALID: ReferenceToTrackerTransformStatus INVALID)");
  EXPECT_EQ(s.pose_path, "inverse(ReferenceToTracker) * ProbeToTracker");
  EXPECT_FALSE(s.has_calibration);
  EXPECT_FALSE(s.spacing_stated);
  EXPECT_EQ(s.sweep.header.pixel_spacing_mm[0], 0.078);
  for (const SweepFrame& f : s.sweep.frames) {
    const PlusFrame& raw = seq.frames[f.frame];
    const Eigen::Matrix4d expected =
        raw.transforms.at("ReferenceToTracker").matrix_mm.inverse() * raw.transforms.at("ProbeToTracker").matrix_mm;
    EXPECT_LT((f.X_WP.linear() - expected.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-5) << f.frame;
    EXPECT_LT((f.X_WP.translation() * 1e3 - expected.block<3, 1>(0, 3)).norm(), 1e-9) << f.frame;
  }
  // Without a calibration and ElementSpacing 1: the spacing is the calibration's, none is given.
  o.nominal_spacing_mm = {0, 0};
  EXPECT_EQ(Throws([&] { SweepFromPlus(seq, path, o); }),
            path + ": ElementSpacing: 1 1 1 is PLUS's 'spacing in the calibration', and there is no ImageToProbeTransform "
                   "(give a device set with a nominal spacing to --wires, or "
                   "--set calibration.estimator.nominal_pixel_spacing_mm=[LATERAL,AXIAL])");
  // bifurc detect needs a calibration: one line naming it and what would do.
  EXPECT_EQ(Throws([&] { SweepFromPlus(seq, path, {}); }),
            path + ": Seq_Frame0000_ImageToProbeTransform: missing (the image-to-probe calibration), and the frame's "
                   "transforms (ProbeToTracker, ReferenceToTracker) do not connect Image to Probe; name it with "
                   "--image-to-probe or give --calibration calibration.yaml or a PLUS calibration (.xml)");
  PlusImportOptions tracker;
  tracker.probe_to_world = "ProbeToTrackr";
  EXPECT_EQ(Throws([&] { SweepFromPlus(seq, path, tracker); }),
            path + ": Seq_Frame0000_ProbeToTrackrTransform: missing (the probe pose), and the frame's transforms "
                   "(ProbeToTracker, ReferenceToTracker) do not connect Probe to Trackr; choose another with --probe-to-world");
  tracker.probe_to_world = "probe";
  EXPECT_EQ(Throws([&] { SweepFromPlus(seq, path, tracker); }),
            "--probe-to-world probe: not a PLUS transform name FromToTo (frames starting with an upper-case letter, one "
            "'To' between them, e.g. ProbeToReference)");
  fs::remove_all(dir);
}

// PLUS's calibration is affine: its columns carry the spacing and a little skew. It is read as
// spacing x rotation (the closest one) with the skew reported, and refused beyond 1 deg.
TEST(PlusSequence, AffineImageToProbeIsReadAsSpacingTimesTheClosestRotation) {
  const std::string dir = TestDir("affine");
  const std::string path = dir + "/affine.mha";
  // FreehandCalibration3NWires.results.xml's Image to Probe (fCal 1.2): 0.008 deg of skew.
  WriteBytes(path, TrackedPlus(-1, "0.00183186 0.0729281 -0.0100928 11.1551 -0.0777188 0.00280788 0.00822424 45.9713 "
                                  "0.008793 0.00953226 0.0747944 -7.35909 0 0 0 1"));
  const ImportedSweep s = SweepFromPlus(ReadPlusSequence(path), path, {});
  EXPECT_NEAR(s.sweep.header.pixel_spacing_mm[0], std::sqrt(0.00183186 * 0.00183186 + 0.0777188 * 0.0777188 + 0.008793 * 0.008793), 1e-12);
  EXPECT_NEAR(s.sweep.header.pixel_spacing_mm[1], std::sqrt(0.0729281 * 0.0729281 + 0.00280788 * 0.00280788 + 0.00953226 * 0.00953226), 1e-12);
  const Eigen::Vector3d c1(0.00183186, -0.0777188, 0.008793), c2(0.0729281, 0.00280788, 0.00953226);
  const double skew = 90 - std::acos(c1.normalized().dot(c2.normalized())) * 180 / 3.14159265358979323846;
  EXPECT_NEAR(s.image_plane.skew_deg, skew, 1e-9);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0], path + ": Seq_Frame0000_ImageToProbeTransform: image axes 0.008 deg from orthogonal: read as spacing "
                         "0.078236 x 0.073602 mm and the rotation closest to it (image corners move by at most 0 mm)");
  const Eigen::Matrix3d R = s.sweep.header.X_PI.ToPose().linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  // 2 deg of skew: refused, naming the field, the value and what is accepted.
  const double a = 1 * 3.14159265358979323846 / 180;  // each axis 1 deg towards the other
  char matrix[256];
  std::snprintf(matrix, sizeof(matrix), "%.12g %.12g 0 0 %.12g %.12g 0 0 0 0 1 0 0 0 0 1", 0.1 * std::cos(a), 0.1 * std::sin(a),
                0.1 * std::sin(a), 0.1 * std::cos(a));
  WriteBytes(path, TrackedPlus(-1, matrix));
  const std::string error = Throws([&] { SweepFromPlus(ReadPlusSequence(path), path, {}); });
  EXPECT_EQ(error.rfind(path + ": Seq_Frame0000_ImageToProbeTransform: image axes meet at 88 deg, a skew of 2 deg (at most 1 deg "
                               "is read as spacing x rotation; PLUS warns beyond 1 deg too) (got ", 0), 0u) << error;
  fs::remove_all(dir);
}

TEST(PlusSequence, BadFilesAreOneLineNamingTheFileAndField) {
  const std::string dir = TestDir("bad");
  const std::string good = HandMadePlus("MF");
  PlusImportOptions o;
  o.probe_to_world = "ProbeToTracker";
  auto error_of = [&](const std::string& bytes) {
    const std::string path = dir + "/bad.mha";
    WriteBytes(path, bytes);
    return Throws([&] { SweepFromPlus(ReadPlusSequence(path), path, o); });
  };
  const std::string p = dir + "/bad.mha";
  auto replace = [&](std::string s, const std::string& a, const std::string& b) {
    s.replace(s.find(a), a.size(), b);
    return s;
  };
  // A data file name the system refuses (found by the fuzz campaign: it used to escape as a
  // std::filesystem_error and end the process).
  const std::string long_name(5000, 'x');
  EXPECT_EQ(error_of(replace(good, "ElementDataFile = LOCAL", "ElementDataFile = " + long_name)),
            p + ": ElementDataFile: " + Printable(long_name) + ": File name too long");
  EXPECT_EQ(error_of(replace(good, "ElementDataFile = LOCAL", "ElementDataFile = missing.raw")),
            p + ": ElementDataFile: missing.raw: file missing");
  // Truncated pixel data.
  EXPECT_EQ(error_of(good.substr(0, good.size() - 5)),
            p + ": ElementDataFile: 31 bytes of pixel data, DimSize 4 3 3 MET_UCHAR needs 36");
  // A header that claims fewer frames than the data holds.
  EXPECT_EQ(error_of(replace(good, "DimSize = 4 3 3", "DimSize = 4 3 2")),
            p + ": ElementDataFile: 36 bytes of pixel data, DimSize 4 3 2 MET_UCHAR needs 24");
  // ... or more: and a frame field beyond them.
  EXPECT_EQ(error_of(replace(good, "DimSize = 4 3 3", "DimSize = 4 3 4")),
            p + ": ElementDataFile: 36 bytes of pixel data, DimSize 4 3 4 MET_UCHAR needs 48");
  EXPECT_EQ(error_of(replace(good, "ElementType = MET_UCHAR", "ElementType = MET_FLOAT")),
            p + ": ElementType: must be MET_UCHAR or MET_USHORT (got MET_FLOAT)");
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0002_ProbeToTrackerTransform = ", "Seq_Frame0002_Other = ")),
            p + ": Seq_Frame0002_ProbeToTrackerTransform: missing (the probe pose), and the frame's transforms "
                "(ImageToProbe) do not connect Probe to Tracker; choose another with --probe-to-world");
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0002_ProbeToTrackerTransform = 1 0 0 20", "Seq_Frame0002_ProbeToTrackerTransform = 1 0 0 x")),
            p + ": Seq_Frame0002_ProbeToTrackerTransform: must be 16 finite numbers (got 1 0 0 x 0 1 0 100 0 0 1 -50 0 0 0 1)");
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0002_Timestamp = 12.700000", "Seq_Frame0002_Timestamp = 12.000000")),
            p + ": Seq_Frame0002_Timestamp: must increase over the valid frames (got 12 after 12.5)");
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0002_ImageStatus = OK", "Seq_Frame0002_ImageStatus = MAYBE")),
            p + ": Seq_Frame0002_ImageStatus: must be OK or INVALID (got MAYBE)");
  EXPECT_EQ(error_of(replace(good, "NDims = 3", "NDims = 2")),
            p + ": DimSize: must be 2 positive sizes (got 4 3 3)");
  EXPECT_EQ(error_of(replace(good, "ElementDataFile = LOCAL", "ElementDataFile = gone.raw")),
            p + ": ElementDataFile: gone.raw: file missing");
  EXPECT_EQ(error_of(""), p + ": empty file (not a MetaImage)");
  // Compressed pixels that are not one zlib stream of the pixel bytes (ITK 5.2's MetaIO loops for
  // ever in inflate() on some: corpus/plus_sequence/regression-compressed-data-that-loops-metaio.mha).
  {
    const std::string header_end = "ElementDataFile = LOCAL\n";
    const std::string head = replace(good.substr(0, good.find(header_end)), "CompressedData = False", "CompressedData = True");
    EXPECT_EQ(error_of(head + header_end + std::string(36, 'z')),
              p + ": ElementDataFile: the compressed pixel data is not a complete zlib stream (zlib: incorrect header "
                  "check), DimSize and ElementType need 36 bytes");
  }
  EXPECT_EQ(error_of("ObjectType = Image\nNDims = 3\n" + std::string(20000, 'x') + "\n"),
            p + ":3: header line of 20000 characters (at most 10000)");
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0001_ProbeToTrackerTransform", "Seq_Frame0009_ProbeToTrackerTransform")),
            p + ": Seq_Frame0009_ProbeToTrackerTransform: frame 9 beyond DimSize's 3 frames");
  // Fuzzing found: one frame's field under two spellings of its number (written once, it
  // would be written twice and not read back).
  EXPECT_EQ(error_of(replace(good, "Seq_Frame0002_Timestamp = 12.700000",
                             "Seq_Frame0002_Timestamp = 12.700000\nSeq_Frame2_Timestamp = 12.8")),
            p + ": Seq_Frame2_Timestamp: repeated field (frame 2's Timestamp is given twice)");
  // Fuzzing found: a transform name that fits the header (195 characters) whose status field,
  // written beside it, would not (201): refused when read, so that what is read writes back.
  {
    const std::string name = "Seq_Frame0001_ImageToProbe" + std::string(160, 'H') + "Transform";
    ASSERT_EQ(name.size(), 195u);
    const std::string long_transform =
        error_of(replace(good, "Seq_Frame0001_ProbeToTrackerTransform = 1 0 0 10",
                         "Seq_Frame0001_ProbeToTrackerTransform = 1 0 0 10 0 1 0 100 0 0 1 -50 0 0 0 1\n" + name +
                             " = 1 0 0 10"));
    EXPECT_EQ(long_transform.rfind(p + ": Seq_Frame0001_ImageToProbeHHHH", 0), 0u) << long_transform;
    const std::string why = ": name too long to write back (Seq_Frame0001_ImageToProbeHHHHHHHHHHHHHH... is 201 characters; "
                            "at most 199)";
    EXPECT_EQ(long_transform.substr(long_transform.size() - std::min(long_transform.size(), why.size())), why);
    EXPECT_EQ(long_transform.find('\n'), std::string::npos);
    // A frame number written shorter than the writer's four digits counts as four.
    const std::string short_key = "Seq_Frame1_" + std::string(187, 'x');  // 198 read, 201 written
    EXPECT_NE(error_of(replace(good, "Seq_Frame0002_ImageStatus = OK", "Seq_Frame0002_ImageStatus = OK\n" + short_key + " = 1"))
                  .find(": name too long to write back (Seq_Frame0001_xxx"),
              std::string::npos);
  }
  fs::remove_all(dir);
}

// ElementSpacing 1 1 1 is PLUS's "spacing in the calibration": with a calibration.yaml, its
// pixel_spacing_mm (what bifurc calibrate writes) is the spacing, and without one the line
// says so instead of reading 1 mm per pixel.
TEST(SequenceInput, ElementSpacingOneMeansTheCalibrationsSpacing) {
  const std::string dir = TestDir("spacing_one");
  const std::string path = dir + "/fixture.mha";
  WriteBytes(path, HandMadePlus("MF", "OK"));
  const std::string cal = dir + "/calibration.yaml";
  WriteBytes(cal, "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0\n");
  SequenceInputOptions o;
  o.probe_to_world = "ProbeToTracker";
  o.calibration_file = cal;
  EXPECT_EQ(Throws([&] { ReadSequenceSweep(path, o); }),
            path + ": ElementSpacing: 1 1 1 is PLUS's 'spacing in the calibration', and the calibration file has no "
                   "pixel_spacing_mm (write pixel_spacing_mm: [lateral, axial] in it, as bifurc calibrate does, or give "
                   "the file's ImageToProbe, or a PLUS calibration .xml with --calibration)");
  WriteBytes(cal, "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0\n"
                  "pixel_spacing_mm: [0.0788, 0.0744]\n");
  const ImportedSweep s = ReadSequenceSweep(path, o);
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[0], 0.0788);
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[1], 0.0744);
  WriteBytes(cal, "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0\n"
                  "pixel_spacing_mm: [0.0788, 0]\n");
  EXPECT_EQ(Throws([&] { ReadSequenceSweep(path, o); }), cal + ": pixel_spacing_mm: both or neither must be given (got 0.0788, 0)");
  fs::remove_all(dir);
}

// A PLUS calibration result (.xml) as --calibration: its Image to Probe replaces the file's.
TEST(SequenceInput, PlusCalibrationResultGivesTheImageToProbe) {
  SequenceInputOptions o;
  o.calibration_file = "tests/data/plus/FreehandCalibration3NWires.results.xml";
  o.probe_to_world = "ProbeToTracker";
  const ImportedSweep s = ReadSequenceSweep("tests/data/plus/fCal_Test_Validation_3NWires.igs.mha", o);
  EXPECT_EQ(s.sweep.frames.size(), 94u);
  EXPECT_NEAR(s.sweep.header.pixel_spacing_mm[0], 0.078236, 1e-6);
  EXPECT_NEAR(s.sweep.header.pixel_spacing_mm[1], 0.073602, 1e-6);
  EXPECT_EQ(s.sweep.header.image_width_px, 820);
  EXPECT_EQ(s.sweep.header.image_height_px, 616);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0].rfind(o.calibration_file + ": Image to Probe: image axes 0.008 deg from orthogonal", 0), 0u) << s.notes[0];
}

TEST(SequenceInput, CalibrationFileReplacesTheFilesTransformAndSpacingComesFromTheHeader) {
  const std::string dir = TestDir("calfile");
  const std::string path = dir + "/fixture.mha";
  std::string bytes = HandMadePlus("MF", "OK");
  bytes.replace(bytes.find("ElementSpacing = 1 1 1"), 22, "ElementSpacing = 0.25 0.5 1");
  WriteBytes(path, bytes);
  WriteBytes(dir + "/calibration.yaml",
             "X_PI:\n  translation_mm: [1, 2, 3]\n  rotation_wxyz: [1, 0, 0, 0]\npose_time_offset_s: 0.004\n");
  SequenceInputOptions o;
  o.probe_to_world = "ProbeToTracker";
  o.image_to_probe = "Nowhere";  // not read with a calibration file
  o.calibration_file = dir + "/calibration.yaml";
  const ImportedSweep s = ReadSequenceSweep(path, o);
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[0], 0.25);
  EXPECT_DOUBLE_EQ(s.sweep.header.pixel_spacing_mm[1], 0.5);
  EXPECT_DOUBLE_EQ(s.sweep.header.pose_time_offset_s, 0.004);
  EXPECT_DOUBLE_EQ(s.sweep.header.X_PI.translation_mm[2], 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bifurc::formats
