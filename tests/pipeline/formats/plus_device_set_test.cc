#include "pipeline/formats/plus_device_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/calibration/n_wire.h"
#include "pipeline/core/check.h"
#include "tests/pipeline/formats/test_sweep.h"

namespace bifurc::formats {
namespace plus_device_set_test {

namespace fs = std::filesystem;

const char* kFcal12 = "tests/data/plus/PlusDeviceSet_fCal_Sim_SpatialCalibration_1.2.xml";
const char* kFcal20 = "tests/data/plus/PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";

// PLUS's fCal 1.2 device set as PLUS ships it: its phantom (three N-wires in the phantom frame),
// its registration in the reference frame, its segmentation hints.
TEST(PlusDeviceSet, ReadsPlussFcalDeviceSets) {
  const PlusDeviceSet d = ReadPlusDeviceSet(kFcal12);
  ASSERT_TRUE(d.has_phantom);
  EXPECT_EQ(d.phantom_name, "fCAL 1.2");
  ASSERT_EQ(d.phantom.wires.size(), 9u);
  ASSERT_EQ(d.phantom.n_wires.size(), 3u);
  EXPECT_EQ(d.phantom.wires[1].name, "2:I2_f2");
  EXPECT_EQ(d.phantom.wires[1].from_mm, (std::array<double, 3>{40, 0, 10}));
  EXPECT_EQ(d.phantom.wires[1].to_mm, (std::array<double, 3>{25, 40, 10}));
  EXPECT_EQ(d.phantom.n_wires[2].side_a, "7:E4_e4");
  EXPECT_EQ(d.phantom.n_wires[2].diagonal, "8:J4_f4");
  EXPECT_EQ(d.phantom.n_wires[2].side_b, "9:K4_k4");
  EXPECT_DOUBLE_EQ(d.approximate_spacing_mm, 0.078);
  EXPECT_EQ(d.clip_rectangle_px, (std::array<int, 4>{27, 27, 766, 562}));
  EXPECT_EQ(d.transducer_spacing_mm, (std::array<double, 2>{0, 0}));  // 1.2 has no TransducerOrigin scale
  EXPECT_EQ(d.reference_frame, "Reference");
  // X_WT is the file's Phantom to Reference (mm -> m), its rotation as written within 1e-6.
  const Eigen::Isometry3d X = d.phantom.X_WT.ToPose();
  Eigen::Matrix3d R;
  R << 0.00898765, -0.0136951, -0.999866, 0.0246163, -0.9996, 0.0139127, -0.999657, -0.024738, -0.00864693;
  EXPECT_LT((X.linear() - R).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((X.translation() - Eigen::Vector3d(9.59137e-3, 36.0012e-3, 87.8909e-3)).norm(), 1e-12);
  // The N-wire geometry: the middle wire (40, 0)-(25, 40) meets the side wires' lines x = 20 and
  // x = 45 at y = 160/3 and y = -40/3 (z = 10), in the phantom frame.
  const std::vector<Wire> wires = WiresInBase(d.phantom);
  const std::vector<NWire> n = NWiresOf(d.phantom, wires, kFcal12);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_LT((X.inverse() * n[0].meet_a_W * 1e3 - Eigen::Vector3d(20, 160.0 / 3, 10)).norm(), 1e-9);
  EXPECT_LT((X.inverse() * n[0].meet_b_W * 1e3 - Eigen::Vector3d(45, -40.0 / 3, 10)).norm(), 1e-9);
  EXPECT_NEAR(n[0].width_m, 0.025, 1e-12);
  // fCal 2.0 states the nominal spacing in TransducerOriginPixel to TransducerOrigin.
  const PlusDeviceSet d20 = ReadPlusDeviceSet(kFcal20);
  EXPECT_EQ(d20.transducer_spacing_mm, (std::array<double, 2>{0.0796446, 0.0744856}));
  EXPECT_EQ(d20.phantom_name, "fCAL 2.0");
}

TEST(PlusDeviceSet, WrittenDeviceSetReadsBack) {
  PlusDeviceSetSpec spec;
  spec.phantom.wires = {{"a<1>", {0, 0, 0}, {0, 40, 0}}, {"m&1", {5, 0, 0}, {25, 40, 0}}, {"b\"1", {30, 0, 0}, {30, 40, 0}}};
  spec.phantom.n_wires = {{"a<1>", "m&1", "b\"1"}};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.01, -0.02, 0.3);
  spec.phantom.X_WT = CalibrationConfig::FromPose(X);
  spec.nominal_spacing_mm = {0.1484375, 0.1953125};
  const PlusDeviceSet d = PlusDeviceSetFromXml(ParseXml(PlusDeviceSetXml(spec), "spec.xml"), "spec.xml");
  ASSERT_EQ(d.phantom.wires.size(), 3u);
  EXPECT_EQ(d.phantom.wires[0].name, "a<1>");
  EXPECT_EQ(d.phantom.wires[2].to_mm, (std::array<double, 3>{30, 40, 0}));
  EXPECT_EQ(d.phantom.n_wires[0].diagonal, "m&1");
  EXPECT_LT((d.phantom.X_WT.ToPose().matrix() - spec.phantom.X_WT.ToPose().matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(d.transducer_spacing_mm, spec.nominal_spacing_mm);
  EXPECT_DOUBLE_EQ(d.approximate_spacing_mm, 0.1484375);
}

TEST(PlusCalibration, ReadsPlussResultAndItsReport) {
  const PlusCalibrationFile c = ReadPlusCalibration("tests/data/plus/FreehandCalibration3NWires.results.xml");
  EXPECT_DOUBLE_EQ(c.image_to_probe_mm(0, 0), 0.00183186);
  EXPECT_DOUBLE_EQ(c.image_to_probe_mm(2, 3), -7.35909);
  ASSERT_TRUE(c.report);
  EXPECT_DOUBLE_EQ(c.report->validation_mean_mm, 1.24684);
  EXPECT_DOUBLE_EQ(c.report->validation_std_mm, 0.493905);
  EXPECT_EQ(c.report->wires_2d.size(), 9u);
  EXPECT_EQ(c.report->validation_frames.size(), 94u);
  EXPECT_DOUBLE_EQ(c.report->validation_frames[0].timestamp_s, 440.323414);  // the frame field, not the rounded attribute
  EXPECT_EQ(c.report->validation_frames[0].points.size(), 9u);
  EXPECT_EQ(c.report->validation_frames[0].points[0].first, "1:E2_e2");
}

TEST(PlusDeviceSet, BadFilesAreOneLineNamingTheFileTheElementAndTheValue) {
  const std::string dir = TestDir("devset");
  const std::string path = dir + "/d.xml";
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    return Throws([&] { ReadPlusDeviceSet(path); });
  };
  const std::string wire_a = R"(<Wire Name="a" EndPointFront="0 0 0" EndPointBack="0 40 0" />)";
  const std::string wire_m = R"(<Wire Name="m" EndPointFront="5 0 0" EndPointBack="25 40 0" />)";
  const std::string wire_b = R"(<Wire Name="b" EndPointFront="30 0 0" EndPointBack="30 40 0" />)";
  auto devset = [&](const std::string& pattern, const std::string& defs) {
    return "<PlusConfiguration>\n<CoordinateDefinitions>" + defs + "</CoordinateDefinitions>\n<PhantomDefinition><Geometry>\n" +
           pattern + "\n</Geometry></PhantomDefinition></PlusConfiguration>\n";
  };
  const std::string reg = R"(<Transform From="Phantom" To="Reference" Matrix="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1" />)";
  const std::string good = "<Pattern Type=\"NWire\">" + wire_a + wire_m + wire_b + "</Pattern>";
  std::ofstream(path) << devset(good, reg);
  EXPECT_EQ(ReadPlusDeviceSet(path).phantom.wires.size(), 3u);
  EXPECT_EQ(error_of("<PlusConfiguration><x></PlusConfiguration>"),
            path + ":1: not well-formed XML: mismatched tag");
  EXPECT_EQ(error_of("<ProbeCalibrationResult/>"),
            path + ":1: root element must be PlusConfiguration, a PLUS device set (got ProbeCalibrationResult)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"CIRS5\">" + wire_a + wire_m + wire_b + "</Pattern>", reg)),
            path + ":4: Pattern Type: must be NWire, the only pattern a freehand calibration reads (got CIRS5)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"NWire\">" + wire_a + wire_m + "</Pattern>", reg)),
            path + ":4: Pattern: an NWire pattern must have 3 Wire elements (got 2)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"NWire\">" + wire_a + R"(<Wire Name="m" EndPointFront="5 0" EndPointBack="25 40 0" />)" +
                                wire_b + "</Pattern>",
                            reg)),
            path + ":4: Wire EndPointFront: must be 3 numbers (got 5 0)");
  EXPECT_EQ(error_of(devset(good, "")),
            path + ": CoordinateDefinitions: no Phantom to Reference transform (the phantom registration the wires need)");
  EXPECT_EQ(error_of(devset(good, R"(<Transform From="Phantom" To="Reference" Matrix="2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1" />)")),
            path + ": CoordinateDefinitions PhantomToReference: must be rigid (orthonormal rotation) (got PhantomToReference)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"NWire\">" + wire_a + wire_m +
                                R"(<Wire Name="b" EndPointFront="30 0 0" EndPointBack="35 40 0" />)" + "</Pattern>",
                            reg)),
            path + ":3: PhantomDefinition: n_wires[0] (a, m, b): side wires must be parallel (they are 7.13 deg apart)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"NWire\">" + wire_a + R"(<Wire Name="m" EndPointFront="5 0 3" EndPointBack="25 40 0" />)" +
                                wire_b + "</Pattern>",
                            reg)),
            path + ":3: PhantomDefinition: n_wires[0] (a, m, b): the middle wire must lie in the side wires' plane (it is 3 mm "
                   "out of it)");
  EXPECT_EQ(error_of(devset("<Pattern Type=\"NWire\">" + wire_a + wire_a + wire_b + "</Pattern>", reg)),
            path + ":4: Wire Name: a is used twice");
  EXPECT_EQ(error_of(devset(good, R"(<Transform From="Phantom" To="Reference" Matrix="1 0 0" />)")),
            path + ":2: Transform PhantomToReference Matrix: must be 16 finite numbers, a 4x4 matrix row by row (got 1 0 0)");
  // No entity expansion: a DOCTYPE is refused before its entities are read.
  EXPECT_EQ(error_of("<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY a \"aaaa\">]>\n<PlusConfiguration>&a;</PlusConfiguration>"),
            path + ":2: not read: a DOCTYPE declaration (PLUS's files have none; entities are not read)");
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += "<a>";
  EXPECT_EQ(error_of(deep), path + ":1: not read: elements nested deeper than 64");
  EXPECT_EQ(Throws([&] { ReadPlusDeviceSet(dir + "/missing.xml"); }), dir + "/missing.xml: file missing");
  // --calibration with a device set that holds no calibration.
  std::ofstream(path) << devset(good, reg);
  EXPECT_EQ(Throws([&] { ReadPlusCalibration(path); }),
            path + ": CoordinateDefinitions: no Image to Probe transform (the calibration; a device set holds one after "
                   "PLUS's probe calibration)");
  fs::remove_all(dir);
}

}  // namespace plus_device_set_test
}  // namespace bifurc::formats
