#pragma once
/// @file
/// The wires file of a wire-phantom calibration (docs/calibration.md#the-wires-file): the
/// phantom's straight wires as end points in a phantom frame T, and the pose X_WT of T in the
/// robot base frame W. `bifurc calibrate` writes it for a simulated tank; for a real setup the
/// user writes it from the phantom's drawing (wire end points) and its registration in W.
///
/// @code{.yaml}
///   X_WT:                        # phantom frame T in the robot base W (as sweep.yaml's X_PI)
///     translation_mm: [-380, 0, 0]
///     rotation_wxyz: [0.7071068, 0, 0, -0.7071068]
///   wires:                       # at least 2; names unique
///     - name: n1_left
///       from_mm: [-10, -30, -20] # end points in T (mm)
///       to_mm: [-10, 30, -20]
/// @endcode

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// One straight wire, end points in T (mm).
struct WireConfig {
  std::string name;
  std::array<double, 3> from_mm{0, 0, 0};
  std::array<double, 3> to_mm{0, 0, 0};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, "wire name (unique)");
    a->Visit("from_mm", &from_mm, "first end point in phantom frame T (mm)");
    a->Visit("to_mm", &to_mm, "second end point in phantom frame T (mm)");
  }
  /// Throws ValidationError for an empty name or end points closer than 1 mm.
  void Validate() const;
};

/// The wires file.
struct WiresFile {
  CalibrationConfig X_WT;  ///< phantom frame T in the robot base W
  std::vector<WireConfig> wires;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("X_WT", &X_WT, "phantom frame T in the robot base frame W");
    a->Visit("wires", &wires, "the wires: name, from_mm, to_mm (in T)");
  }
  /// Throws ValidationError for fewer than 2 wires or a repeated name.
  void Validate() const;
};

/// A wire in the robot base frame W (metres): the segment from a_W to b_W.
struct Wire {
  std::string name;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_W = Eigen::Vector3d::UnitX();
  /// Unit direction from a_W to b_W.
  Eigen::Vector3d Direction() const { return (b_W - a_W).normalized(); }
};

/// The wires of a file in W.
std::vector<Wire> WiresInBase(const WiresFile& file);

/// Reads a wires file strictly: unknown keys, wrong types, fewer than 2 wires, a repeated
/// name, degenerate wires and a non-unit quaternion are InputErrors naming
/// `file:line:col: key` and the value.
WiresFile ReadWiresFile(const std::string& path);

/// The file's YAML text (loadable by ReadWiresFile).
std::string WiresFileToYaml(const WiresFile& file);

}  // namespace bifurc
