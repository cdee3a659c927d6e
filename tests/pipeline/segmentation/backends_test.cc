// The segmentation backend table (pipeline/segmentation/backends.h): one entry per backend kind,
// names that read back as their kinds, the dispatch by what a backend segments from, and the
// stage-key inputs of the learned backend's model file.
#include "pipeline/segmentation/backends.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <set>

#include "pipeline/core/check.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {
namespace {

TEST(Backends, EveryKindHasOneEntryWhoseNameReadsBack) {
  std::set<std::string> names;
  std::set<int> kinds;
  for (const SegmentationBackend& b : SegmentationBackends()) {
    EXPECT_TRUE(names.insert(b.name).second) << b.name;
    EXPECT_TRUE(kinds.insert(static_cast<int>(b.kind)).second) << b.name;
    EXPECT_TRUE(b.segment) << b.name;
    EXPECT_FALSE(b.doc.empty()) << b.name;
    EXPECT_EQ(&SegmentationBackendOf(b.kind), &b);
    // The YAML name of the kind is the table's, and it reads back as the kind.
    EXPECT_EQ(EnumName(b.kind), b.name);
    SegmentationConfig c;
    YamlSource source{"test", {}, {}};
    ReadConfig(ParseYamlText("backend: " + b.name, "test"), "segmentation", &source, &c);
    EXPECT_EQ(c.backend, b.kind) << b.name;
  }
  // The four the project ships, and the kinds are the enum's values 0..3 without a gap.
  EXPECT_EQ(names, (std::set<std::string>{"oracle", "degraded", "classical", "learned"}));
  EXPECT_EQ(kinds, (std::set<int>{0, 1, 2, 3}));
  // An unknown name is refused with the table's names.
  SegmentationConfig c;
  YamlSource source{"test", {}, {}};
  try {
    ReadConfig(ParseYamlText("backend: unet", "test"), "segmentation", &source, &c);
    FAIL() << "accepted an unknown backend";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be one of oracle | degraded | classical | learned (got unet)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Backends, TheDispatchChecksWhatTheBackendSegmentsFrom) {
  cv::Mat labels = cv::Mat::zeros(32, 32, CV_16UC1);
  cv::circle(labels, cv::Point(16, 16), 6, cv::Scalar(1), cv::FILLED);
  SegmentationInput with_labels;
  with_labels.labels = {labels};
  with_labels.artery_ids = {1};
  SegmentationConfig oracle;
  oracle.backend = SegmentationBackendKind::kOracle;
  // The oracle's masks are the exact ones (counted here pixel by pixel).
  const SegmentationOutput out = Segment(oracle, with_labels);
  ASSERT_EQ(out.masks.size(), 1u);
  EXPECT_EQ(cv::countNonZero(out.masks[0]), cv::countNonZero(labels));
  EXPECT_EQ(cv::countNonZero(out.masks[0] != (labels > 0)), 0);
  // A label backend on B-mode alone, and a B-mode backend on labels alone, are refused.
  SegmentationInput bmode_only;
  bmode_only.bmode = {cv::Mat::zeros(32, 32, CV_8UC1)};
  for (const SegmentationBackend& b : SegmentationBackends()) {
    SegmentationConfig c;
    c.backend = b.kind;
    const SegmentationInput& wrong = b.input == BackendInput::kLabels ? bmode_only : with_labels;
    try {
      Segment(c, wrong);
      ADD_FAILURE() << b.name << " ran without what it segments from";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("segmentation.backend: " + b.name), std::string::npos) << e.what();
    }
  }
}

TEST(Backends, TheLearnedModelFileEntersItsExternalInputsByContent) {
  const SegmentationBackend& learned = SegmentationBackendOf(SegmentationBackendKind::kLearned);
  ASSERT_TRUE(learned.external_inputs);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bifurc-backends-test";
  std::filesystem::create_directories(dir);
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kLearned;
  c.model = (dir / "a.onnx").string();
  std::ofstream(c.model, std::ios::binary) << "model one";
  const std::string one = learned.external_inputs(c);
  std::ofstream(c.model, std::ios::binary) << "model two";
  const std::string two = learned.external_inputs(c);
  std::filesystem::remove(c.model);
  const std::string missing = learned.external_inputs(c);
  EXPECT_NE(one, two);  // a retrained model in the same place is another segmentation
  EXPECT_NE(one, missing);
  EXPECT_NE(missing.find("model-missing"), std::string::npos);
  std::filesystem::remove_all(dir);
  // The label backends read nothing outside the scenario.
  EXPECT_FALSE(SegmentationBackendOf(SegmentationBackendKind::kOracle).external_inputs);
}

}  // namespace
}  // namespace bifurc
