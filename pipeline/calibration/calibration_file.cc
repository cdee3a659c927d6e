#include "pipeline/calibration/calibration_file.h"

#include "pipeline/core/check.h"

namespace bifurc {

SweepCalibration ReadSweepCalibration(const std::string& path) {
  YamlSource source{path, {}, {}};
  const YAML::Node root = ParseYamlFile(path);
  if (!root || !root.IsMap())
    throw InputError(
        path + ": a calibration file must be a mapping with keys X_PI, pose_time_offset_s (and pixel_spacing_mm)");
  for (const char* key : {"X_PI", "pose_time_offset_s"})
    if (!root[key]) throw InputError(path + ": " + key + ": missing (written by bifurc calibrate)");
  SweepCalibration c;
  ReadConfig(root, "", &source, &c);
  if ((c.pixel_spacing_mm[0] > 0) != (c.pixel_spacing_mm[1] > 0))
    throw InputError(path + ": pixel_spacing_mm: both or neither must be given (got " + ValidationError::ToText(c.pixel_spacing_mm[0]) +
                     ", " + ValidationError::ToText(c.pixel_spacing_mm[1]) + ")");
  return c;
}

std::string SweepCalibrationToYaml(const SweepCalibration& c) {
  return "# Estimated by bifurc calibrate (docs/calibration.md); sweep.yaml keys.\n" +
         EmitYaml(YamlWriter::Write(c)) + "\n";
}

}  // namespace bifurc
