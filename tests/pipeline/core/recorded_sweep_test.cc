#include "pipeline/core/recorded_sweep.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "pipeline/core/check.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("bifurc_sweep_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    AnalyticSweepSpec spec;
    spec.frames = 4;
    spec.width_px = 32;
    spec.height_px = 24;
    WriteAnalyticSweep(dir_, MakeAnalyticSweep({MakeStraightTube(0, 20, 3, 3, -10, 100, 1)}, spec));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Read(const std::string& name) {
    std::ifstream in(fs::path(dir_) / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(fs::path(dir_) / name) << text;
  }
  // Replaces the n-th data row (1-based) of frames.csv.
  void ReplaceRow(int n, const std::string& row) {
    std::istringstream in(Read("frames.csv"));
    std::string line, out;
    for (int i = 0; std::getline(in, line); ++i) out += (i == n ? row : line) + "\n";
    Write("frames.csv", out);
  }
  std::string ErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "<no error>";
  }
  std::string LoadError() {
    return ErrorOf([&] { LoadSweepMasks(ReadSweep(dir_)); });
  }

  std::string dir_;
};

TEST_F(SweepFiles, RoundTripsHeaderAndPoses) {
  const RecordedSweep s = ReadSweep(dir_);
  ASSERT_EQ(s.frames.size(), 4u);
  EXPECT_EQ(s.header.image_width_px, 32);
  EXPECT_NEAR(s.header.pixel_spacing_mm[0], 38.0 / 32, 1e-12);
  EXPECT_NEAR(s.frames[3].time_s, 0.1, 1e-12);
  EXPECT_NEAR(s.frames[3].X_WP.translation().y(), 0.005, 1e-12);
  const auto masks = LoadSweepMasks(s);
  EXPECT_EQ(masks[0].type(), CV_16UC1);
  EXPECT_GT(cv::countNonZero(masks[0]), 0);
  // Write it again and read it back: identical.
  const std::string again = dir_ + "_again";
  RecordedSweep copy = s;
  WriteSweep(again, copy);
  const RecordedSweep s2 = ReadSweep(again);
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(s2.frames[i].X_WP.isApprox(s.frames[i].X_WP, 1e-12));
  fs::remove_all(again);
}

TEST_F(SweepFiles, OptionalDopplerColumnRoundTripsAndIsOmittedWhenUnused) {
  // Without Doppler files the header stays the 11-column one (old sweeps keep their bytes).
  const std::string plain = Read("frames.csv");
  EXPECT_EQ(plain.substr(0, plain.find('\n')), "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image");
  RecordedSweep s = ReadSweep(dir_);
  for (const SweepFrame& f : s.frames) EXPECT_TRUE(f.doppler.empty());
  s.frames[1].doppler = "doppler/00001.tiff";
  const std::string text = FramesCsvText(s.frames);
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,doppler");
  Write("frames.csv", text);
  const RecordedSweep back = ReadSweep(dir_);
  ASSERT_EQ(back.frames.size(), 4u);
  EXPECT_EQ(back.frames[0].doppler, "");
  EXPECT_EQ(back.frames[1].doppler, "doppler/00001.tiff");
  EXPECT_EQ(FramesCsvText(back.frames), text);
}

TEST_F(SweepFiles, OptionalForceColumnRoundTripsBesideDopplerAndRejectsBadForces) {
  RecordedSweep s = ReadSweep(dir_);
  for (const SweepFrame& f : s.frames) EXPECT_TRUE(std::isnan(f.force_n));
  s.frames[0].force_n = 2;
  s.frames[2].force_n = 7.25;  // frames 1 and 3: not measured (empty cells)
  std::string text = FramesCsvText(s.frames);
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,force_n");
  Write("frames.csv", text);
  RecordedSweep back = ReadSweep(dir_);
  EXPECT_EQ(back.frames[0].force_n, 2);
  EXPECT_TRUE(std::isnan(back.frames[1].force_n));
  EXPECT_EQ(back.frames[2].force_n, 7.25);
  EXPECT_EQ(FramesCsvText(back.frames), text);
  // With Doppler too: doppler, then force_n.
  s.frames[1].doppler = "doppler/00001.tiff";
  text = FramesCsvText(s.frames);
  EXPECT_EQ(text.substr(0, text.find('\n')), "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,doppler,force_n");
  Write("frames.csv", text);
  back = ReadSweep(dir_);
  EXPECT_EQ(back.frames[1].doppler, "doppler/00001.tiff");
  EXPECT_EQ(back.frames[2].force_n, 7.25);
  EXPECT_EQ(FramesCsvText(back.frames), text);
  // A negative, non-numeric or infinite force is one line naming the row and column; so is a
  // header with the optional columns in the other order.
  const std::string header = "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,force_n\n";
  for (const char* bad : {"-1", "2N", "inf", " 3"}) {
    try {
      ParseFramesCsv(header + "0,0,0,0,0,1,0,0,0,m.png,," + bad + "\n", "f.csv");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("f.csv:2: force_n: must be empty or a finite number >= 0 (N) (got '") + bad + "')");
    }
  }
  try {
    ParseFramesCsv("frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,force_n,doppler\n", "f.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:1: header must be 'frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image', "
                                         "optionally followed by ',doppler' and/or ',force_n'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SweepFiles, MissingMask) {
  fs::remove(fs::path(dir_) / "masks/0002.png");
  EXPECT_EQ(LoadError(), dir_ + "/masks/0002.png (frame 2): mask file missing");
}

// Mask names come from frames.csv, so they are input: a name the system refuses, a folder and a
// FIFO are each one line (no std::filesystem_error escaping, no read waiting for a writer).
TEST_F(SweepFiles, MaskPathsThatAreNotReadableFiles) {
  const std::string csv = Read("frames.csv");
  const std::string long_name(5000, 'x');
  Write("frames.csv", std::regex_replace(csv, std::regex("masks/0002\\.png"), long_name));
  EXPECT_EQ(LoadError(), dir_ + "/" + long_name + " (frame 2): mask unreadable (File name too long)");
  Write("frames.csv", csv);
  fs::remove(fs::path(dir_) / "masks/0002.png");
  fs::create_directory(fs::path(dir_) / "masks/0002.png");
  EXPECT_EQ(LoadError(), dir_ + "/masks/0002.png (frame 2): mask unreadable (is a directory, not a file)");
  fs::remove(fs::path(dir_) / "masks/0002.png");
  ASSERT_EQ(::mkfifo((fs::path(dir_) / "masks/0002.png").c_str(), 0600), 0);
  EXPECT_EQ(LoadError(),
            dir_ + "/masks/0002.png (frame 2): mask unreadable (not a regular file (a FIFO, socket or device))");
}

TEST_F(SweepFiles, UnreadableMask) {
  Write("masks/0001.png", "not a png");
  EXPECT_EQ(LoadError(), dir_ + "/masks/0001.png (frame 1): mask unreadable (not a PNG file)");
}

TEST_F(SweepFiles, TruncatedColourAnd8BitMasks) {
  const std::string good = Read("masks/0001.png");
  Write("masks/0001.png", good.substr(0, good.size() / 2));
  const std::string e = LoadError();
  EXPECT_EQ(e.rfind(dir_ + "/masks/0001.png (frame 1): mask unreadable (corrupt PNG (libpng: ", 0), 0u) << e;
  Write("masks/0001.png", good);
  cv::imwrite((fs::path(dir_) / "masks/0002.png").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(LoadError(), dir_ + "/masks/0002.png (frame 2): mask must be single-channel (got 3 channels)");
  // An 8-bit mask is widened to 16 bits, values kept, in the middle of the sweep's block.
  cv::Mat labels(24, 32, CV_8UC1, cv::Scalar(0));
  labels(cv::Rect(3, 4, 10, 5)) = 7;
  cv::imwrite((fs::path(dir_) / "masks/0002.png").string(), labels);
  const auto masks = LoadSweepMasks(ReadSweep(dir_));
  ASSERT_EQ(masks.size(), 4u);
  ASSERT_EQ(masks[2].type(), CV_16UC1);
  cv::Mat expected;
  labels.convertTo(expected, CV_16U);
  EXPECT_EQ(cv::norm(masks[2], expected, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(masks[1], LoadSweepMask(ReadSweep(dir_), 1), cv::NORM_INF), 0);
}

// Masks are decoded on several threads: the pixels are those of reading them one by one, and of
// several bad masks the first in frame order is the one reported.
TEST(SweepMasks, ParallelLoadEqualsOneByOneAndReportsTheFirstBadFrame) {
  const std::string dir = (fs::temp_directory_path() / ("bifurc_sweep_par_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  AnalyticSweepSpec spec;
  spec.frames = 64;
  WriteAnalyticSweep(dir, MakeAnalyticSweep(MakeY(YSpec{}, 1, 2), spec));
  const RecordedSweep s = ReadSweep(dir);
  const std::vector<cv::Mat> masks = LoadSweepMasks(s);
  ASSERT_EQ(masks.size(), 64u);
  for (size_t i = 0; i < masks.size(); ++i)
    ASSERT_EQ(cv::norm(masks[i], LoadSweepMask(s, i), cv::NORM_INF), 0) << "frame " << i;
  for (const int bad : {45, 17, 33}) std::ofstream(fs::path(dir) / s.frames[bad].mask) << "not a png";
  fs::remove(fs::path(dir) / s.frames[50].mask);
  for (int k = 0; k < 5; ++k) {
    try {
      LoadSweepMasks(s);
      ADD_FAILURE() << "bad masks were accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), dir + "/masks/0017.png (frame 17): mask unreadable (not a PNG file)");
    }
  }
  fs::remove_all(dir);
}

TEST_F(SweepFiles, SizeMismatch) {
  cv::imwrite((fs::path(dir_) / "masks/0003.png").string(), cv::Mat::zeros(10, 12, CV_8U));
  EXPECT_EQ(LoadError(), dir_ + "/masks/0003.png (frame 3): mask size 12x10 does not match "
                                "sweep.yaml image_width_px x image_height_px 32x24");
}

TEST_F(SweepFiles, NonMonotonicTime) {
  ReplaceRow(3, "2,0.01,0,1,0,0.7071067811865476,-0.7071067811865476,0,0,masks/0002.png,");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv:4: time_s: must increase (got 0.01 after 0.0333333333333)");
}

TEST_F(SweepFiles, NanInPose) {
  ReplaceRow(2, "1,0.0333,nan,1,0,0.7071067811865476,-0.7071067811865476,0,0,masks/0001.png,");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv:3: px_mm: must be finite (got 'nan')");
}

TEST_F(SweepFiles, BadNumberAndColumns) {
  ReplaceRow(1, "0,0,0,abc,0,1,0,0,0,masks/0000.png,");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv:2: py_mm: not a number (got 'abc')");
  ReplaceRow(1, "0,0,0,0,0,1,0,0,0");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv:2: expected 11 columns (got 9)");
  ReplaceRow(1, "0,0,0,0,0,2,0,0,0,masks/0000.png,");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv:2: qw,qx,qy,qz: must be a unit quaternion (got norm 2)");
}

TEST_F(SweepFiles, UnknownIllTypedAndOutOfRangeYamlKeys) {
  const std::string yaml = Read("sweep.yaml");
  Write("sweep.yaml", yaml + "colour: blue\n");
  EXPECT_EQ(LoadError(), dir_ + "/sweep.yaml:10:1: colour: unknown key (known keys here: "
                                "image_width_px, image_height_px, pixel_spacing_mm, X_PI, "
                                "pose_time_offset_s, frames)");
  Write("sweep.yaml", std::regex_replace(yaml, std::regex("image_width_px: 32"), "image_width_px: wide"));
  EXPECT_EQ(LoadError(), dir_ + "/sweep.yaml:2:17: image_width_px: must be an integer (got 'wide')");
  Write("sweep.yaml", std::regex_replace(yaml, std::regex("image_height_px: 24"), "image_height_px: 0"));
  EXPECT_EQ(LoadError(), dir_ + "/sweep.yaml:3:18: image_height_px: must be in [1, 16384] (got 0)");
  Write("sweep.yaml", std::regex_replace(yaml, std::regex("rotation_wxyz: \\[1, 0, 0, 0\\]"),
                                         "rotation_wxyz: [1, 1, 0, 0]"));
  EXPECT_EQ(LoadError(), dir_ + "/sweep.yaml:7:18: X_PI.rotation_wxyz: must be a unit quaternion "
                                "(norm within 1e-3 of 1) (got 1.41421 = norm)");
}

// A robot clock in epoch seconds at 30 fps: 16 significant digits tell the frames apart. The
// written table reads back to exactly the same times (12 digits made them equal: a sweep that
// bifurc wrote and could not read).
TEST(FramesCsv, EpochTimesRoundTripExactly) {
  std::vector<SweepFrame> frames(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].frame = i;
    frames[i].time_s = 1733000000.0 + i / 30.0;
    frames[i].X_WP.translation() = Eigen::Vector3d(-0.3805, 0.0121 + 1e-4 * i, 0.3);
    frames[i].mask = "masks/" + std::to_string(i) + ".png";
  }
  const std::vector<SweepFrame> back = ParseFramesCsv(FramesCsvText(frames), "frames.csv");
  ASSERT_EQ(back.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].time_s, frames[i].time_s) << i;
    EXPECT_EQ(back[i].X_WP.translation(), frames[i].X_WP.translation()) << i;
  }
  // Subnormal numbers are numbers (std::stod throws on them).
  const std::string header = "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image\n";
  EXPECT_EQ(ParseFramesCsv(header + "0,0,1e-310,0,0,1,0,0,0,m.png,\n", "f.csv")[0].X_WP.translation().x(), 1e-313);
}

TEST_F(SweepFiles, MissingFolderAndFiles) {
  EXPECT_EQ(ErrorOf([&] { ReadSweep(dir_ + "/nope"); }),
            dir_ + "/nope: not a directory (expected a recorded sweep)");
  fs::remove(fs::path(dir_) / "frames.csv");
  EXPECT_EQ(LoadError(), dir_ + "/frames.csv: missing (named by " + dir_ + "/sweep.yaml: frames)");
}

}  // namespace
}  // namespace bifurc
