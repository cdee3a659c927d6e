#pragma once
// A small tracked sweep with poses that exercise every digit: rotated, off-origin, uneven times.
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <random>
#include <unistd.h>
#include <string>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/recorded_sweep.h"

namespace bifurc::formats {

struct TestSweep {
  RecordedSweep sweep;
  std::vector<cv::Mat> bmode;   // CV_8UC1
  std::vector<cv::Mat> labels;  // CV_16UC1
};

inline TestSweep MakeTestSweep(int frames = 5, int width = 17, int height = 11) {
  TestSweep t;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  t.sweep.header.image_width_px = width;
  t.sweep.header.image_height_px = height;
  t.sweep.header.pixel_spacing_mm = {0.1484375, 0.1953125};
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();
  X_PI.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_PI.translation() = Eigen::Vector3d(-18.93e-3, 1.234567e-3, 3.3e-3);
  t.sweep.header.X_PI = CalibrationConfig::FromPose(X_PI);
  for (int k = 0; k < frames; ++k) {
    SweepFrame f;
    f.frame = k;
    f.time_s = 1234.5 + k / 30.0 + 1e-4 * u(rng);
    f.X_WP = Eigen::Isometry3d::Identity();
    f.X_WP.linear() = Eigen::AngleAxisd(1 + 0.1 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    f.X_WP.translation() = Eigen::Vector3d(0.3 + 0.01 * u(rng), -0.2 + 0.05 * k, 0.1 * u(rng));
    t.sweep.frames.push_back(f);
    cv::Mat b(height, width, CV_8UC1), l(height, width, CV_16UC1);
    for (int v = 0; v < height; ++v)
      for (int c = 0; c < width; ++c) {
        b.at<uint8_t>(v, c) = static_cast<uint8_t>((v * 31 + c * 7 + k * 13) % 256);
        l.at<uint16_t>(v, c) = static_cast<uint16_t>(((v + c + k) % 5 == 0) ? 1000 + k : (c > width / 2 ? 3 : 0));
      }
    t.bmode.push_back(b);
    t.labels.push_back(l);
  }
  return t;
}

inline std::string TestDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("bifurc_formats_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// The one-line message `f` throws, or "(no error)".
inline std::string Throws(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

inline bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::countNonZero(a != b) == 0;
}

}  // namespace bifurc::formats
