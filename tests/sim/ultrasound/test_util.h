#pragma once
// Helpers shared by the ultrasound tests: configs with chosen physics, transverse image poses.

#include <cmath>
#include <opencv2/core.hpp>

#include <string>

#include "pipeline/core/check.h"
#include "pipeline/core/yaml_archive.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/probe_pose.h"

namespace bifurc::testing {

/// Every physics term off; tests switch on what they measure.
inline UltrasoundConfig AllPhysicsOff() {
  UltrasoundConfig c;
  c.physics.attenuation = c.physics.tgc = c.physics.interface_echoes = false;
  c.physics.transmission_loss = c.physics.speckle = c.physics.elevation = c.physics.noise = false;
  c.realism.enabled = false;  // the issue-13 texture and artefacts have their own tests
  return c;
}

/// X_LI of a transverse image whose probe face centre is at (x, y) on the skin.
inline Eigen::Isometry3d TransverseImage(const ProbeGeometry& g, double x_m, double y_m) {
  return TransverseProbePose(Eigen::Vector3d(x_m, y_m, 0), Eigen::Vector3d::UnitY()) * ImageInProbe(g);
}

/// Index of the native scanline nearest lateral position x_L (transverse image centred on 0).
inline int LineAt(const ProbeGeometry& g, double x_m) {
  const double x_I = x_m + 0.5 * (g.out_width - 1) * g.pixel_x_m;
  return static_cast<int>(std::lround((x_I + 0.5 * g.pixel_x_m) / g.line_spacing_m - 0.5));
}
/// Index of the native sample nearest depth d (m).
inline int SampleAt(const ProbeGeometry& g, double depth_m) {
  return static_cast<int>(std::lround((depth_m + 0.5 * g.pixel_y_m) / g.sample_spacing_m - 0.5));
}

/// 8-bit image back to dB with the display mapping of `c`.
inline double GrayToDb(const UltrasoundConfig& c, double gray) {
  return c.display_max_db - c.dynamic_range_db + gray * c.dynamic_range_db / 255.0;
}

/// A config section `section` read from YAML text (errors name file "t.yaml").
template <typename T>
T Load(const std::string& text, const std::string& section) {
  YamlSource source{"t.yaml", {}, {}};
  const YAML::Node root = ParseYamlText(text, "t.yaml");
  T value;
  ReadConfig(root[section], section, &source, &value);
  return value;
}

/// `a` written as the `ultrasound` section, read back and written again (equal to a's YAML when
/// the round trip loses nothing).
inline std::string UltrasoundRoundTripYaml(const UltrasoundConfig& a) {
  YAML::Node saved;
  saved["ultrasound"] = YamlWriter::Write(a);
  return EmitYaml(YamlWriter::Write(Load<UltrasoundConfig>(EmitYaml(saved), "ultrasound")));
}

/// The error of loading `text`'s ultrasound section, or "no error".
inline std::string UltrasoundLoadError(const std::string& text) {
  try {
    Load<UltrasoundConfig>(text, "ultrasound");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

}  // namespace bifurc::testing
