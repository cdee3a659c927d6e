// Tests of the learned backend's model contract (pipeline/segmentation/learned_model.h) on ONNX files
// written here byte by byte (protobuf wire format): an Identity network whose "probability"
// is the scaled input (so the expected mask is known in closed form), and models with a wrong
// input shape, a wrong output size, a symbolic dimension, an unknown operator, garbage bytes
// and a missing file, each of which must fail with one line naming the file and the problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/segmentation/learned_model.h"
#include "pipeline/segmentation/segmentation.h"

namespace bifurc {
namespace {
namespace fs = std::filesystem;

// --- A tiny protobuf writer -------------------------------------------------------------

std::string Varint(uint64_t v) {
  std::string s;
  while (v >= 0x80) {
    s += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  s += static_cast<char>(v);
  return s;
}
std::string Int(int field, uint64_t v) { return Varint(uint64_t(field) << 3) + Varint(v); }
std::string Bytes(int field, const std::string& payload) {
  return Varint((uint64_t(field) << 3) | 2) + Varint(payload.size()) + payload;
}

// ValueInfoProto of a float tensor; a negative dim is written as a symbolic dim_param.
std::string ValueInfo(const std::string& name, const std::vector<int64_t>& dims, int elem_type = 1) {
  std::string shape;
  for (int64_t d : dims) shape += Bytes(1, d >= 0 ? Int(1, uint64_t(d)) : Bytes(2, "N"));
  const std::string tensor = Int(1, elem_type) + Bytes(2, shape);
  return Bytes(1, name) + Bytes(2, Bytes(1, tensor));
}

// AttributeProto with a list of ints (type INTS = 7).
std::string IntsAttribute(const std::string& name, const std::vector<int64_t>& v) {
  std::string a = Bytes(1, name);
  for (int64_t x : v) a += Int(8, uint64_t(x));
  return a + Int(20, 7);
}

std::string Model(const std::string& op, const std::vector<int64_t>& in_dims, const std::vector<int64_t>& out_dims,
                  const std::string& attributes = "", int elem_type = 1) {
  const std::string node = Bytes(1, "x") + Bytes(2, "y") + Bytes(4, op) + attributes;
  const std::string graph =
      Bytes(1, node) + Bytes(2, "g") + Bytes(11, ValueInfo("x", in_dims, elem_type)) + Bytes(12, ValueInfo("y", out_dims));
  return Int(1, 7) + Bytes(8, Bytes(1, "") + Int(2, 11)) + Bytes(7, graph);
}

class LearnedModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bifurc_learned_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string ErrorOf(const std::string& path) {
    try {
      LearnedSegmenter net(path, 0.5);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

// A frame whose left part is dark (50) and right part bright (200), 200 x 256 (not the
// network's 64 x 64: the backend resizes both ways).
cv::Mat HalfFrame() {
  cv::Mat f(200, 256, CV_8UC1, cv::Scalar(50));
  f.colRange(128, 256).setTo(200);
  return f;
}

TEST_F(LearnedModelTest, ReadsTheDeclaredInputAndOutputShapes) {
  const OnnxGraphInfo g = ReadOnnxGraphInfo(Write("id.onnx", Model("Identity", {1, 1, 64, 48}, {1, 1, 64, 48})));
  ASSERT_EQ(g.inputs.size(), 1u);
  EXPECT_EQ(g.inputs[0].name, "x");
  EXPECT_EQ(g.inputs[0].elem_type, 1);
  EXPECT_EQ(ShapeText(g.inputs[0].dims), "1x1x64x48");
  ASSERT_EQ(g.outputs.size(), 1u);
  EXPECT_EQ(ShapeText(g.outputs[0].dims), "1x1x64x48");
}

// Identity: probability = input / 255, so the mask is the bright half at threshold 0.5, all of
// the frame at 0.1, nothing at 0.9 (away from the resampled edge).
TEST_F(LearnedModelTest, IdentityNetworkGivesTheThresholdedScaledImage) {
  const std::string path = Write("id.onnx", Model("Identity", {1, 1, 64, 64}, {1, 1, 64, 64}));
  const cv::Mat f = HalfFrame();
  LearnedSegmenter net(path, 0.5);
  EXPECT_EQ(net.input_width(), 64);
  EXPECT_EQ(net.input_height(), 64);
  const cv::Mat p = net.Probability(f);
  ASSERT_EQ(p.size(), f.size());
  EXPECT_NEAR(p.at<float>(100, 20), 50 / 255.0, 1e-5);
  EXPECT_NEAR(p.at<float>(100, 230), 200 / 255.0, 1e-5);
  for (const auto& [threshold, left, right] :
       std::vector<std::tuple<double, int, int>>{{0.5, 0, 255}, {0.1, 255, 255}, {0.9, 0, 0}}) {
    LearnedSegmenter t(path, threshold);
    const cv::Mat m = t.Segment(f);
    ASSERT_EQ(m.type(), CV_8UC1);
    ASSERT_EQ(m.size(), f.size());
    for (int v = 0; v < f.rows; v += 7)
      for (int u = 0; u < f.cols; u += 5) {
        if (std::abs(u - 128) < 8) continue;  // the edge, blurred by the two resamplings
        ASSERT_EQ(m.at<uint8_t>(v, u), u < 128 ? left : right) << threshold << " at " << u << "," << v;
      }
  }
}

// The same through the backend interface, with no labels (the learned backend needs images only).
TEST_F(LearnedModelTest, SegmentRunsTheLearnedBackendOnEveryFrame) {
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kLearned;
  c.model = Write("id.onnx", Model("Identity", {1, 1, 32, 32}, {1, 1, 32, 32}));
  SegmentationInput in;
  in.bmode = {HalfFrame(), cv::Mat(200, 256, CV_8UC1, cv::Scalar(10))};
  const SegmentationOutput out = Segment(c, in);
  ASSERT_EQ(out.masks.size(), 2u);
  EXPECT_EQ(out.masks[0].at<uint8_t>(50, 250), 255);
  EXPECT_EQ(out.masks[0].at<uint8_t>(50, 5), 0);
  EXPECT_EQ(cv::countNonZero(out.masks[1]), 0);
  SegmentationInput labels_only;
  labels_only.labels = {cv::Mat(8, 8, CV_16UC1, cv::Scalar(0))};
  try {
    Segment(c, labels_only);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "segmentation.backend: learned needs B-mode images, which this sweep does not have");
  }
}

TEST_F(LearnedModelTest, BadModelFilesAreOneLineNamingTheFileAndTheProblem) {
  const std::string missing = (dir_ / "missing.onnx").string();
  EXPECT_EQ(ErrorOf(missing), "segmentation.model: " + missing + ": cannot open file");

  const std::string rgb = Write("rgb.onnx", Model("Identity", {1, 3, 256, 256}, {1, 3, 256, 256}));
  EXPECT_EQ(ErrorOf(rgb), "segmentation.model: " + rgb +
                              ": input 'x' is 1x3x256x256, must be 1x1xHxW with fixed H, W in [8, 4096] "
                              "(one grayscale B-mode frame)");

  const std::string symbolic = Write("sym.onnx", Model("Identity", {-1, 1, 64, 64}, {-1, 1, 64, 64}));
  EXPECT_EQ(ErrorOf(symbolic), "segmentation.model: " + symbolic +
                                   ": input 'x' is ?x1x64x64, must be 1x1xHxW with fixed H, W in [8, 4096] "
                                   "(one grayscale B-mode frame)");

  const std::string doubles = Write("f64.onnx", Model("Identity", {1, 1, 64, 64}, {1, 1, 64, 64}, "", 11));
  EXPECT_EQ(ErrorOf(doubles), "segmentation.model: " + doubles + ": input 'x' has element type 11, must be float (1)");

  // MaxPool 2x2 stride 2 halves the output: the output check runs the network.
  const std::string pool = Write(
      "pool.onnx", Model("MaxPool", {1, 1, 64, 64}, {1, 1, 32, 32},
                         Bytes(5, IntsAttribute("kernel_shape", {2, 2})) + Bytes(5, IntsAttribute("strides", {2, 2}))));
  EXPECT_EQ(ErrorOf(pool), "segmentation.model: " + pool +
                               ": outputs 1x1x32x32, must be 1x1x64x64 (one probability per input pixel)");

  const std::string garbage = Write("garbage.onnx", std::string("\xff\xff\xff\xff not a model", 17));
  EXPECT_EQ(ErrorOf(garbage).rfind("segmentation.model: " + garbage + ": not an ONNX model (", 0), 0u)
      << ErrorOf(garbage);

  const std::string unknown = Write("op.onnx", Model("NoSuchOperator", {1, 1, 64, 64}, {1, 1, 64, 64}));
  const std::string e = ErrorOf(unknown);
  EXPECT_EQ(e.rfind("segmentation.model: " + unknown + ": OpenCV DNN cannot load it: ", 0), 0u) << e;
  for (const std::string& path : {missing, rgb, symbolic, doubles, pool, garbage, unknown})
    EXPECT_EQ(ErrorOf(path).find('\n'), std::string::npos) << path;
}

}  // namespace
}  // namespace bifurc
