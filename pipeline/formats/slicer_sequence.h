#pragma once
/// @file
/// 3D Slicer's volume sequence files (`.seq.nrrd`, the Sequences module; docs/file-formats.md):
/// a 4-D NRRD, sizes W H 1 N, kinds `domain domain domain list`, the list axis (3) labelled
/// with the index name, and key/value fields `DataNodeClassName:=vtkMRMLScalarVolumeNode` (or
/// `vtkMRMLLabelMapVolumeNode` for label maps), `axis 3 index type:=numeric`,
/// `axis 3 index values:=t0 t1 ...` and per item `axis 3 item K NAME:=VALUE`.
///
/// Every item of a Slicer volume sequence shares one geometry, so the volume's space is the
/// image frame I (mm: x lateral, y depth, z elevation, origin at the centre of pixel (0, 0)),
/// declared as Slicer's LPS, and each item carries its pose as attributes (4x4, row by row,
/// mm, in the same LPS-declared coordinates): `ImageToReferenceTransform` (X_WI),
/// `ProbeToReferenceTransform` (X_WP at the image's pose time), `ImageToProbeTransform` (X_PI,
/// rigid: the spacing is in the space directions), and `Timestamp`.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/formats/containers.h"
#include "pipeline/formats/plus_sequence.h"
#include "pipeline/core/recorded_sweep.h"

namespace bifurc::formats {

/// The NRRD space every Slicer file of the harness declares (its coordinates are W's, or I's
/// for the volume; docs/file-formats.md "One frame").
constexpr const char* kSlicerSpace = "left-posterior-superior";

/// A tracked image sequence as a `.seq.nrrd`. `label_map`: DataNodeClassName
/// vtkMRMLLabelMapVolumeNode (labels), else vtkMRMLScalarVolumeNode.
NrrdFile SlicerSequenceFromSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& images, bool label_map);

/// Writes it. @throws InputError naming the path.
void WriteSlicerSequence(const std::string& path, const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                         bool label_map);

/// How a `.seq.nrrd`'s items become a sweep.
struct SlicerImportOptions {
  std::string probe_to_world = "ProbeToReference";  ///< the item transform giving X_WP
  std::string image_to_probe = "ImageToProbe";      ///< the item transform of the calibration
  const TransformRepository* fixed = nullptr;       ///< fixed transforms beneath every item's
  double max_skew_deg = 1.0;                        ///< as PlusImportOptions
};

/// Reads a `.seq.nrrd` this harness (or another program following the same fields) wrote, as
/// a sweep: times from the index values, X_WP from the items' `ProbeToReferenceTransform` (or the
/// name given; stored, or composed from the item's other `...Transform` attributes as PLUS's
/// transform repository does, transform_repository.h), X_PI and the spacing from
/// `ImageToProbeTransform` (rigid, or affine: spacing x skew x rigid, image_plane.h) times the
/// space directions. An item whose `...TransformStatus` attribute of a needed transform is
/// INVALID is skipped (listed in the warning, as a PLUS file's frames).
/// @throws InputError naming the file and the field: not 4-D, sizes[2] != 1, kinds other than
/// `domain domain domain list`, index values fewer than the items, an item transform missing and
/// not computable, a skew beyond max_skew_deg.
ImportedSweep ReadSlicerSequence(const std::string& path, const SlicerImportOptions& options = {});

/// The same from an already read NRRD (fuzzing, tests).
ImportedSweep SweepFromSlicerSequence(const NrrdFile& file, const std::string& path, const SlicerImportOptions& options = {});

}  // namespace bifurc::formats
