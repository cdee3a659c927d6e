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
///   n_wires:                     # optional: N-wire patterns (for a calibration without a prior)
///     - {side_a: n1_left, diagonal: n1_diagonal, side_b: n1_right}
/// @endcode
///
/// An N-wire (PLUS's Pattern Type="NWire") is two parallel side wires and a middle wire between
/// them in their plane: where an image cuts the three tells the 3D point of the middle wire's
/// crossing (n_wire.h), which needs no prior calibration.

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

/// An N-wire pattern: the names of its three wires.
struct NWirePatternConfig {
  std::string side_a, diagonal, side_b;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("side_a", &side_a, "one side wire (name)");
    a->Visit("diagonal", &diagonal, "the middle wire between the sides (name)");
    a->Visit("side_b", &side_b, "the other side wire, parallel to side_a (name)");
  }
};

/// The wires file.
struct WiresFile {
  CalibrationConfig X_WT;  ///< phantom frame T in the robot base W
  std::vector<WireConfig> wires;
  std::vector<NWirePatternConfig> n_wires;  ///< optional N-wire patterns over `wires`

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("X_WT", &X_WT, "phantom frame T in the robot base frame W");
    a->Visit("wires", &wires, "the wires: name, from_mm, to_mm (in T)");
    a->Visit("n_wires", &n_wires, "N-wire patterns: side_a, diagonal, side_b (wire names; optional)");
  }
  /// Throws ValidationError for fewer than 2 wires, a repeated name, an N-wire naming a wire
  /// that is not listed or one wire twice, or a wire in two N-wires.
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
