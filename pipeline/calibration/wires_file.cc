#include "pipeline/calibration/wires_file.h"

#include <cmath>
#include <set>

#include "pipeline/core/check.h"

namespace bifurc {

void WireConfig::Validate() const {
  if (name.empty()) throw ValidationError("name", "must not be empty", "''");
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += (to_mm[i] - from_mm[i]) * (to_mm[i] - from_mm[i]);
  if (std::sqrt(d2) < 1.0)
    throw ValidationError("to_mm", "must be at least 1 mm from from_mm (a wire is a segment)",
                          ValidationError::ToText(std::sqrt(d2)) + " mm apart");
}

void WiresFile::Validate() const {
  if (wires.size() < 2)
    throw ValidationError("wires", "must list at least 2 wires", std::to_string(wires.size()));
  std::set<std::string> names;
  for (size_t i = 0; i < wires.size(); ++i)
    if (!names.insert(wires[i].name).second)
      throw ValidationError("wires[" + std::to_string(i) + "].name", "must be unique",
                            wires[i].name);
  std::set<std::string> in_pattern;
  for (size_t i = 0; i < n_wires.size(); ++i) {
    const NWirePatternConfig& p = n_wires[i];
    const std::string at = "n_wires[" + std::to_string(i) + "].";
    for (const auto& [key, name] : {std::pair<const char*, const std::string*>{"side_a", &p.side_a},
                                    {"diagonal", &p.diagonal},
                                    {"side_b", &p.side_b}}) {
      if (!names.count(*name))
        throw ValidationError(at + key, "must name a wire of the wires list", *name);
      if (!in_pattern.insert(*name).second)
        throw ValidationError(at + key, "names a wire already in an N-wire (each wire is in at most one)", *name);
    }
  }
}

std::vector<Wire> WiresInBase(const WiresFile& file) {
  const Eigen::Isometry3d X_WT = file.X_WT.ToPose();
  std::vector<Wire> out;
  for (const WireConfig& w : file.wires) {
    Wire x;
    x.name = w.name;
    x.a_W = X_WT * (Eigen::Vector3d(w.from_mm[0], w.from_mm[1], w.from_mm[2]) * 1e-3);
    x.b_W = X_WT * (Eigen::Vector3d(w.to_mm[0], w.to_mm[1], w.to_mm[2]) * 1e-3);
    out.push_back(x);
  }
  return out;
}

WiresFile ReadWiresFile(const std::string& path) {
  YamlSource source{path, {}, {}};
  const YAML::Node root = ParseYamlFile(path);
  if (!root || root.IsNull() || !root.IsMap())
    throw InputError(path + ": a wires file must be a mapping with keys X_WT and wires");
  if (!root["wires"])
    throw InputError(path + ": wires: missing (the list of wires: name, from_mm, to_mm)");
  WiresFile file;
  ReadConfig(root, "", &source, &file);
  return file;
}

std::string WiresFileToYaml(const WiresFile& file) {
  return "# Wire phantom for bifurc calibrate (docs/calibration.md): end points in frame T (mm),\n"
         "# X_WT places T in the robot base frame W.\n" +
         EmitYaml(YamlWriter::Write(file)) + "\n";
}

}  // namespace bifurc
