#include "pipeline/formats/transform_repository.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "pipeline/core/check.h"

namespace bifurc::formats {
namespace transform_repository_test {

Eigen::Matrix4d Pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t_mm) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  m.block<3, 1>(0, 3) = t_mm;
  return m;
}

TEST(SplitTransformName, SplitsAtTheOneToBeforeAnUpperCaseLetter) {
  EXPECT_EQ(SplitTransformName("ProbeToReference")->from, "Probe");
  EXPECT_EQ(SplitTransformName("ProbeToReference")->to, "Reference");
  const auto t = SplitTransformName("TransducerOriginPixelToTransducerOrigin");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->from, "TransducerOriginPixel");
  EXPECT_EQ(t->to, "TransducerOrigin");
  EXPECT_EQ(SplitTransformName("StylusTipToStylus")->from, "StylusTip");
  EXPECT_EQ(SplitTransformName("ToolToTracker")->from, "Tool");  // "To" + lower case does not split
  EXPECT_FALSE(SplitTransformName("ImageToProbeToTracker"));      // two split points: ambiguous
  EXPECT_FALSE(SplitTransformName("AToBToC"));
  EXPECT_FALSE(SplitTransformName("ProbeTo"));
  EXPECT_FALSE(SplitTransformName("Probetoreference"));
  EXPECT_FALSE(SplitTransformName("probeToReference"));  // a frame starts with an upper-case letter
  EXPECT_EQ(SplitTransformName("ImageToProbe")->Name(), "ImageToProbe");
}

// PLUS's rule for a tracked recording: ProbeToReference = inverse(ReferenceToTracker) *
// ProbeToTracker, and a fixed transform below joins the chain.
TEST(TransformRepository, ComposesAlongThePathAndInvertsBackwardSteps) {
  const Eigen::Matrix4d probe_to_tracker = Pose(0.7, {1, 2, 3}, {250, 16, -9});
  const Eigen::Matrix4d reference_to_tracker = Pose(-1.2, {0, 1, -1}, {249, 82, -42});
  Eigen::Matrix4d image_to_probe = Pose(0.3, {3, -1, 2}, {11, 46, -7});
  image_to_probe.col(0) *= 0.08;
  image_to_probe.col(1) *= 0.07;  // affine, as PLUS's calibration
  TransformRepository repo;
  repo.Set({"Probe", "Tracker"}, probe_to_tracker, true, "p");
  repo.Set({"Reference", "Tracker"}, reference_to_tracker, true, "r");
  repo.Set({"Image", "Probe"}, image_to_probe, true, "fixed");
  const auto p = repo.Get({"Probe", "Reference"});
  ASSERT_TRUE(p);
  EXPECT_LT((p->matrix_mm - reference_to_tracker.inverse() * probe_to_tracker).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(p->path, "inverse(ReferenceToTracker) * ProbeToTracker");
  EXPECT_TRUE(p->ok);
  const auto i = repo.Get({"Image", "Reference"});
  ASSERT_TRUE(i);
  EXPECT_LT((i->matrix_mm - reference_to_tracker.inverse() * probe_to_tracker * image_to_probe).cwiseAbs().maxCoeff(), 1e-10);
  const auto back = repo.Get({"Reference", "Probe"});
  EXPECT_LT((back->matrix_mm - probe_to_tracker.inverse() * reference_to_tracker).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(repo.Get({"Probe", "Probe"})->path, "identity");
  EXPECT_FALSE(repo.Get({"Probe", "Stylus"}));
  EXPECT_EQ(repo.Names(), (std::vector<std::string>{"ImageToProbe", "ProbeToTracker", "ReferenceToTracker"}));
}

TEST(TransformRepository, AnInvalidFactorMakesTheProductInvalidAndIsNamed) {
  TransformRepository repo;
  repo.Set({"Probe", "Tracker"}, Eigen::Matrix4d::Identity(), true, "p");
  repo.Set({"Reference", "Tracker"}, Eigen::Matrix4d::Identity(), false, "r");
  const auto p = repo.Get({"Probe", "Reference"});
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->ok);
  EXPECT_EQ(p->invalid, "ReferenceToTracker");
  EXPECT_TRUE(repo.Get({"Probe", "Tracker"})->ok);
  // A second transform between the same frames replaces the first (here: the other direction).
  repo.Set({"Tracker", "Reference"}, Pose(0, {1, 0, 0}, {1, 2, 3}), true, "again");
  EXPECT_TRUE(repo.Get({"Probe", "Reference"})->ok);
  EXPECT_EQ(repo.Names().size(), 2u);
}

// The shortest chain wins; an affine map without an inverse is not walked backwards.
TEST(TransformRepository, ShortestPathAndNoBackwardStepThroughASingularMap) {
  TransformRepository repo;
  repo.Set({"A", "B"}, Pose(0, {1, 0, 0}, {1, 0, 0}), true, "");
  repo.Set({"B", "C"}, Pose(0, {1, 0, 0}, {0, 1, 0}), true, "");
  repo.Set({"A", "C"}, Pose(0, {1, 0, 0}, {5, 5, 5}), true, "");
  EXPECT_EQ(repo.Get({"A", "C"})->path, "AToC");
  Eigen::Matrix4d flat = Eigen::Matrix4d::Identity();
  flat(2, 2) = 0;  // a projection: no inverse
  TransformRepository p;
  p.Set({"Image", "Probe"}, flat, true, "");
  EXPECT_TRUE(p.Get({"Image", "Probe"}));
  EXPECT_FALSE(p.Get({"Probe", "Image"}));
}

TEST(ParseMatrixText, SixteenNumbersAndTheLastRow) {
  const Eigen::Matrix4d m = ParseMatrixText("1 0 0 5\n 0 1 0 6\t0 0 1 7 0 0 0 1", "F");
  EXPECT_EQ(m(1, 3), 6);
  auto error = [](const std::string& text) {
    try {
      ParseMatrixText(text, "F");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("1 0 0 5"), "F: must be 16 finite numbers, a 4x4 matrix row by row (got 1 0 0 5)");
  EXPECT_EQ(error("1 0 0 x 0 1 0 0 0 0 1 0 0 0 0 1"), "F: must be 16 finite numbers (got 1 0 0 x 0 1 0 0 0 0 1 0 0 0 0 1)");
  EXPECT_EQ(error("1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1"), "F: last row must be 0 0 0 1 (got 1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1)");
}

}  // namespace transform_repository_test
}  // namespace bifurc::formats
