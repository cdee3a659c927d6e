#include "pipeline/method/circle.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"

namespace bifurc {

Circle MinEnclosingCircle(const std::vector<cv::Point>& points) {
  BIFURC_CHECK(!points.empty());
  if (points.size() == 1) return {double(points[0].x), double(points[0].y), 0.0};
  cv::Point2f c;
  float r = 0;
  cv::minEnclosingCircle(points, c, r);
  // OpenCV inflates the radius slightly (about 1e-5 relative) to be safe; recompute the exact
  // radius about its centre so that results match a direct computation.
  double r2 = 0;
  for (const auto& p : points) {
    const double du = p.x - double(c.x), dv = p.y - double(c.y);
    r2 = std::max(r2, du * du + dv * dv);
  }
  return {double(c.x), double(c.y), std::sqrt(r2)};
}

Circle MinEnclosingCircleOfMask(const cv::Mat& binary, cv::Point offset) {
  BIFURC_CHECK(binary.type() == CV_8UC1);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, offset);
  std::vector<cv::Point> all;
  for (const auto& c : contours) all.insert(all.end(), c.begin(), c.end());
  return MinEnclosingCircle(all);
}

}  // namespace bifurc
