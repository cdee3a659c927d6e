#pragma once
/// @file
/// PLUS's transform repository (PLUS toolkit, "Coordinate systems" and vtkIGSIOTransformRepository;
/// docs/file-formats.md): the transforms a PLUS frame stores (`Seq_FrameNNNN_ProbeToTrackerTransform`
/// with its status) and the fixed ones of a device set (`CoordinateDefinitions`) form a graph of
/// coordinate frames; any transform between two frames of the graph is the product of the stored
/// ones along the path between them, each taken as stored or inverted. A product is INVALID when
/// one of its factors is. So a recording that stores `ProbeToTracker` and `ReferenceToTracker`
/// gives `ProbeToReference` = inverse(ReferenceToTracker) * ProbeToTracker, as PLUS computes it.
///
/// Names follow PLUS: `FromToTo`, each frame name starting with an upper-case letter; a name
/// splits at its one `To` followed by an upper-case letter (`TransducerOriginPixelToTransducerOrigin`
/// and `ToolToTracker` split once; `ImageToProbeToTracker` is ambiguous and refused, as PLUS
/// refuses it).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace bifurc::formats {

/// A transform name split into its two frames.
struct TransformName {
  std::string from, to;
  std::string Name() const { return from + "To" + to; }
};

/// Splits `name` ("ProbeToReference") into its frames; nullopt when it has no `To` followed by
/// an upper-case letter with a frame on each side, or more than one (ambiguous).
std::optional<TransformName> SplitTransformName(const std::string& name);

/// 16 numbers, row by row, separated by white space (PLUS's text of a 4x4 matrix); the last row
/// must be 0 0 0 1 (within 1e-9). @throws InputError "WHERE: must be 16 finite numbers ..."
/// or "WHERE: last row must be 0 0 0 1 (got ...)".
Eigen::Matrix4d ParseMatrixText(const std::string& text, const std::string& where);

/// The frames of one PLUS frame (or a device set) and the transforms between them.
class TransformRepository {
 public:
  /// Adds the transform FROM -> TO (a 4x4 matrix, mm; affine in general) with its status.
  /// `source` names where it came from in messages ("Seq_Frame0003_ProbeToTrackerTransform",
  /// "the device set's CoordinateDefinitions"). A second transform between the same two frames
  /// (either direction) replaces the first.
  void Set(const TransformName& name, const Eigen::Matrix4d& matrix_mm, bool ok, const std::string& source);

  /// A transform found in the repository.
  struct Found {
    Eigen::Matrix4d matrix_mm = Eigen::Matrix4d::Identity();  ///< FROM -> TO
    bool ok = true;                ///< every factor's status is OK
    std::string invalid;           ///< the first INVALID factor's name (when !ok)
    std::string path;              ///< how it was computed, e.g. "inverse(ReferenceToTracker) * ProbeToTracker"
    std::string source;            ///< the stored transform's source when the path is one of them, as stored
  };

  /// The transform `name`: stored, or the product along the shortest path of stored transforms
  /// (ties broken by the transforms' names, so the result does not depend on the order they were
  /// added); nullopt when the two frames are not connected. An identity for from == to.
  std::optional<Found> Get(const TransformName& name) const;

  /// The stored transforms' names (as stored), sorted.
  std::vector<std::string> Names() const;

 private:
  struct Edge {
    TransformName name;
    Eigen::Matrix4d matrix_mm;
    bool ok;
    std::string source;
  };
  std::vector<Edge> edges_;
};

}  // namespace bifurc::formats
