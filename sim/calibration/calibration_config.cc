#include "sim/calibration/calibration_config.h"

namespace bifurc {

void CalibrationTrajectoryConfig::Validate() const {
  if (segments.empty()) throw ValidationError("segments", "must list at least one segment", "[]");
  bool any = false;
  for (const auto& s : segments) any = any || s.record;
  if (!any)
    throw ValidationError("segments", "at least one segment must have record: true", "none");
}

}  // namespace bifurc
