#include "pipeline/calibration/calibration_file.h"

#include "pipeline/core/check.h"

namespace bifurc {

SweepCalibration ReadSweepCalibration(const std::string& path) {
  YamlSource source{path, {}, {}};
  const YAML::Node root = ParseYamlFile(path);
  if (!root || !root.IsMap())
    throw InputError(
        path + ": a calibration file must be a mapping with keys X_PI and pose_time_offset_s");
  for (const char* key : {"X_PI", "pose_time_offset_s"})
    if (!root[key]) throw InputError(path + ": " + key + ": missing (written by bifurc calibrate)");
  SweepCalibration c;
  ReadConfig(root, "", &source, &c);
  return c;
}

std::string SweepCalibrationToYaml(const SweepCalibration& c) {
  return "# Estimated by bifurc calibrate (docs/calibration.md); sweep.yaml keys.\n" +
         EmitYaml(YamlWriter::Write(c)) + "\n";
}

}  // namespace bifurc
