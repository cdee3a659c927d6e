#include "sim/robot/robot_config.h"

#include <cmath>

namespace bifurc {

namespace {
double Norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
}  // namespace

void ProbeBodyConfig::Validate() const {
  if (2 * lens_radius_mm >= thickness_mm)
    throw ValidationError("lens_radius_mm", "must be less than half of thickness_mm",
                          lens_radius_mm);
  if (length_mm <= lens_radius_mm)
    throw ValidationError("length_mm", "must exceed lens_radius_mm", length_mm);
}

void LegConfig::Validate() const {
  if (solimp[0] <= 0 || solimp[0] >= 1 || solimp[1] <= 0 || solimp[1] >= 1 ||
      solimp[0] > solimp[1])
    throw ValidationError("solimp", "dmin and dmax must satisfy 0 < dmin <= dmax < 1",
                          std::to_string(solimp[0]) + ", " + std::to_string(solimp[1]));
  if (solimp[2] <= 0) throw ValidationError("solimp", "width must be > 0", solimp[2]);
}

void ScanFaultsConfig::Validate() const {
  if (subject_motion != SubjectMotion::kNone && Norm(motion_direction_in_L) < 1e-9)
    throw ValidationError("motion_direction_in_L", "must not be the zero vector", "[0, 0, 0]");
}

void ScanConfig::Validate() const {
  const double n = Norm(direction_in_L);
  if (n < 1e-9) throw ValidationError("direction_in_L", "must not be the zero vector", "[0, 0, 0]");
  if (std::abs(direction_in_L[2]) > 1e-6 * n)
    throw ValidationError("direction_in_L", "must lie in the skin plane (z component 0)",
                          direction_in_L[2]);
  if (approach_height_mm <= contact_depth_mm)
    throw ValidationError("approach_height_mm", "must be above the skin", approach_height_mm);
  if (contact_depth_mm + press_depth_mm > 20)
    throw ValidationError("press_depth_mm", "contact_depth_mm + press_depth_mm must be at most 20 mm (a sweep's skin indentation)",
                          press_depth_mm);
}

}  // namespace bifurc
