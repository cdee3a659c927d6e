#include "tools/scenario.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pipeline/core/check.h"

namespace bifurc {

namespace {
Scenario ReadScenarioNode(YAML::Node root, YamlSource* source,
                          const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) ApplyOverride(&root, o, source);
  Scenario s;
  if (root && !root.IsNull() && !root.IsMap())
    throw InputError(source->file_name + ": a scenario must be a mapping of sections");
  // The pipeline section starts from the preset it names before its own keys apply.
  YAML::Node pipeline_node = root && root.IsMap() ? root["pipeline"] : YAML::Node();
  s.pipeline = ReadPipelineConfig(pipeline_node, "pipeline", "pigs", source);
  ReadConfig(root, "", source, &s);
  return s;
}
}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  YamlSource source{path, {}, {}};
  const YAML::Node root = ParseYamlFile(path);
  // An empty file is more likely a truncated copy than a wish for every default.
  if (!root || root.IsNull())
    throw InputError(path + ": empty file (a scenario names at least one section; {} keeps every default)");
  return ReadScenarioNode(root, &source, overrides);
}

Scenario ParseScenario(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides) {
  YamlSource source{name, {}, {}};
  return ReadScenarioNode(ParseYamlText(text, name), &source, overrides);
}

Scenario ScenarioFromYaml(const YAML::Node& root, const std::string& name,
                          const std::vector<std::string>& overrides) {
  YamlSource source{name, {}, {}};
  return ReadScenarioNode(YAML::Clone(root), &source, overrides);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  return EmitYaml(YamlWriter::Write(scenario)) + "\n";
}

void Scenario::Validate() const {
  // Frames of the sweep as the straight and the robot scan record them (one per 1 / rate).
  const double frames = std::floor(scan.length_mm / scan.speed_mm_s * scan.frame_rate_hz) + 1;
  const double bytes = frames * probe.image_width_px * probe.image_height_px * kBytesPerPixel;
  std::ostringstream what;
  what.precision(3);
  if (frames > kMaxFrames) {
    what << "the sweep would record " << static_cast<long long>(frames) << " frames (length_mm / speed_mm_s * frame_rate_hz = "
         << scan.length_mm << " / " << scan.speed_mm_s << " * " << scan.frame_rate_hz
         << "), more than " << static_cast<long long>(kMaxFrames) << "; shorten it, scan faster or lower the frame rate";
    throw ValidationError("scan.length_mm", what.str(), scan.length_mm);
  }
  if (bytes > kMaxFrameBytes) {
    what << "the sweep's " << static_cast<long long>(frames) << " frames of " << probe.image_width_px << " x "
         << probe.image_height_px << " px need " << bytes / (1024.0 * 1024 * 1024)
         << " GiB in memory, more than " << kMaxFrameBytes / (1024.0 * 1024 * 1024)
         << " GiB; shorten the sweep, scan faster, or lower the frame rate or image size";
    throw ValidationError("scan.length_mm", what.str(), scan.length_mm);
  }
}

MeshExtent ScanMeshExtent(const Scenario& s) {
  const ScanConfig& scan = s.scan;
  const ScanFaultsConfig& faults = scan.faults;
  const double deg = M_PI / 180;
  // The face centre's sweep in the skin plane.
  const double dx = scan.direction_in_L[0], dy = scan.direction_in_L[1];
  const double dn = std::hypot(dx, dy);
  const double uy = dn > 0 ? dy / dn : 0, ux = dn > 0 ? dx / dn : 0;
  const double y0 = scan.start_in_L_mm[1] * 1e-3;
  const double y1 = y0 + uy * scan.length_mm * 1e-3;
  // How far an image reaches from its face centre along y_L, and the faults.
  const double rotation_error_deg =
      std::sqrt(faults.calibration_rotation_deg[0] * faults.calibration_rotation_deg[0] +
                faults.calibration_rotation_deg[1] * faults.calibration_rotation_deg[1] +
                faults.calibration_rotation_deg[2] * faults.calibration_rotation_deg[2]);
  const double translation_error_mm =
      std::sqrt(faults.calibration_translation_mm[0] * faults.calibration_translation_mm[0] +
                faults.calibration_translation_mm[1] * faults.calibration_translation_mm[1] +
                faults.calibration_translation_mm[2] * faults.calibration_translation_mm[2]);
  const double duration_s = scan.length_mm / scan.speed_mm_s;
  const double reach_m =
      0.5 * s.probe.aperture_width_mm * 1e-3 * std::abs(ux) +
      (s.probe.depth_mm + scan.contact_depth_mm) * 1e-3 *
          std::sin(std::min(90.0, std::abs(scan.tilt_deg) + rotation_error_deg) * deg) +
      translation_error_mm * 1e-3 +
      (faults.subject_motion == SubjectMotion::kDrift ? std::abs(faults.drift_mm_s) * duration_s : 0) * 1e-3 +
      (faults.subject_motion == SubjectMotion::kPeriodic ? faults.amplitude_mm : 0) * 1e-3 + 0.005;
  return MeshExtent{std::min(y0, y1) - reach_m, std::max(y0, y1) + reach_m};
}

}  // namespace bifurc
