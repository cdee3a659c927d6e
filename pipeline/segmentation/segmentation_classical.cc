// The classical segmentation backend (docs/segmentation.md): vessel lumens are dark, roundish
// regions surrounded by brighter tissue. From the B-mode image alone: speckle reduction
// (median, then Gaussian), dark regions relative to the local tissue brightness, morphology,
// then per-region size, depth, shape and contrast filters. No ground truth is used.
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/segmentation/segmentation.h"

namespace bifurc {

cv::Mat ClassicalSegment(const cv::Mat& bmode, const ClassicalConfig& c, double pixel_x_m,
                         double pixel_y_m) {
  BIFURC_CHECK(bmode.type() == CV_8UC1);
  // Speckle reduction.
  cv::Mat smooth;
  cv::medianBlur(bmode, smooth, c.median_px);
  if (c.smooth_sigma_px > 0) cv::GaussianBlur(smooth, smooth, cv::Size(), c.smooth_sigma_px);
  // Local tissue brightness, and the pixels much darker than it.
  cv::Mat smooth_f, background;
  smooth.convertTo(smooth_f, CV_32F);
  cv::GaussianBlur(smooth_f, background, cv::Size(), c.background_sigma_px);
  cv::Mat dark = (smooth_f < background * c.dark_ratio) & (background > c.min_tissue_level);
  // Morphology: open away thin bridges, close speckle holes inside lumens.
  if (c.open_px > 1)
    cv::morphologyEx(dark, dark, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(c.open_px, c.open_px)));
  if (c.close_px > 1)
    cv::morphologyEx(dark, dark, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(c.close_px, c.close_px)));
  // Region filters.
  const double px_mm2 = pixel_x_m * pixel_y_m * 1e6;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::Mat out = cv::Mat::zeros(bmode.size(), CV_8UC1);
  const cv::Mat ring_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(11, 11));
  for (size_t k = 0; k < contours.size(); ++k) {
    const std::vector<cv::Point>& ct = contours[k];
    const double area_px = cv::contourArea(ct);
    const double area_mm2 = area_px * px_mm2;
    if (area_mm2 < c.min_area_mm2 || area_mm2 > c.max_area_mm2 || ct.size() < 5) continue;
    const cv::Rect box = cv::boundingRect(ct);
    if (c.reject_bottom && box.y + box.height >= bmode.rows) continue;
    const cv::Moments mo = cv::moments(ct);
    const double depth_mm = mo.m01 / std::max(1e-9, mo.m00) * pixel_y_m * 1e3;
    if (depth_mm < c.min_depth_mm || depth_mm > c.max_depth_mm) continue;
    // Shape, in millimetres (pixels are not square).
    std::vector<cv::Point2f> ct_mm;
    for (const cv::Point& p : ct)
      ct_mm.emplace_back(static_cast<float>(p.x * pixel_x_m * 1e3), static_cast<float>(p.y * pixel_y_m * 1e3));
    const cv::RotatedRect e = cv::fitEllipse(ct_mm);
    const double major = std::max(e.size.width, e.size.height), minor = std::min(e.size.width, e.size.height);
    if (minor <= 0 || major / minor > c.max_aspect_ratio) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(ct, hull);
    const double hull_area = cv::contourArea(hull);
    if (hull_area <= 0 || area_px / hull_area < c.min_solidity) continue;
    // Contrast against a ring of surrounding tissue.
    cv::Mat region = cv::Mat::zeros(bmode.size(), CV_8UC1);
    cv::drawContours(region, contours, static_cast<int>(k), cv::Scalar(255), cv::FILLED);
    cv::Mat grown;
    cv::dilate(region, grown, ring_kernel);
    const double inside = cv::mean(smooth, region)[0];
    const double ring = cv::mean(smooth, grown & ~region)[0];
    if (ring <= 0 || 1 - inside / ring < c.min_contrast) continue;
    out |= region;
  }
  if (c.grow_px > 0) {
    const int k = 2 * static_cast<int>(std::ceil(c.grow_px)) + 1;
    cv::Mat disc = cv::Mat::zeros(k, k, CV_8UC1);
    const int h = k / 2;
    for (int y = -h; y <= h; ++y)
      for (int x = -h; x <= h; ++x)
        if (x * x + y * y <= c.grow_px * c.grow_px + 1e-9) disc.at<uint8_t>(y + h, x + h) = 1;
    cv::dilate(out, out, disc);
  }
  return out;
}

}  // namespace bifurc
