#pragma once
/// @file
/// calibration.yaml, the result of `bifurc calibrate` in the form sweep.yaml takes it: the
/// probe-to-image calibration X_PI, the pose/image time offset and the pixel spacing, nothing
/// else, so that its keys can be pasted into a sweep.yaml (docs/recorded-sweep-format.md) or named by a
/// scenario (calibration.scan_calibration: estimated, calibration.estimate_file).
///
/// @code{.yaml}
///   X_PI:
///     translation_mm: [-18.93, 0, 150]
///     rotation_wxyz: [0.7071068, 0.7071068, 0, 0]
///   pose_time_offset_s: -0.05
///   pixel_spacing_mm: [0.1484, 0.1953]   # optional (older files: absent, 0 0)
/// @endcode

#include <array>
#include <string>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

struct SweepCalibration {
  CalibrationConfig X_PI;
  double pose_time_offset_s = 0;
  /// Lateral, axial (mm per pixel); 0 0: not stated (the sweep's own spacing applies).
  std::array<double, 2> pixel_spacing_mm{0, 0};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("X_PI", &X_PI, "image plane I in probe frame P");
    a->Visit("pose_time_offset_s", &pose_time_offset_s, "added to image times to get pose times",
             Range::Closed(-10, 10));
    a->Visit("pixel_spacing_mm", &pixel_spacing_mm, "[lateral, axial] pixel size (mm); 0 0: not stated",
             Range::Closed(0, 100).Because("no ultrasound pixel is larger than 100 mm"));
  }
};

/// Reads calibration.yaml strictly (both keys required; errors name file:line:col and key).
SweepCalibration ReadSweepCalibration(const std::string& path);

/// The file's text.
std::string SweepCalibrationToYaml(const SweepCalibration& c);

}  // namespace bifurc
