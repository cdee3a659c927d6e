#pragma once
/// @file
/// calibration.yaml, the result of `bifurc calibrate` in the form sweep.yaml takes it: the
/// probe-to-image calibration X_PI and the pose/image time offset, nothing else, so that its
/// two keys can be pasted into a sweep.yaml (docs/recorded-sweep-format.md) or named by a
/// scenario (calibration.scan_calibration: estimated, calibration.estimate_file).
///
/// @code{.yaml}
///   X_PI:
///     translation_mm: [-18.93, 0, 150]
///     rotation_wxyz: [0.7071068, 0.7071068, 0, 0]
///   pose_time_offset_s: -0.05
/// @endcode

#include <string>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

struct SweepCalibration {
  CalibrationConfig X_PI;
  double pose_time_offset_s = 0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("X_PI", &X_PI, "image plane I in probe frame P");
    a->Visit("pose_time_offset_s", &pose_time_offset_s, "added to image times to get pose times",
             Range::Closed(-10, 10));
  }
};

/// Reads calibration.yaml strictly (both keys required; errors name file:line:col and key).
SweepCalibration ReadSweepCalibration(const std::string& path);

/// The file's text.
std::string SweepCalibrationToYaml(const SweepCalibration& c);

}  // namespace bifurc
