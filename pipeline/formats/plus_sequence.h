#pragma once
/// @file
/// PLUS sequence files (PLUS toolkit, "Sequence file"; docs/file-formats.md): a 2D+t
/// MetaImage (`.mha`, or `.mhd` + `.raw`) whose third axis is the frame, with per-frame header
/// fields `Seq_FrameNNNN_Timestamp`, `Seq_FrameNNNN_ImageStatus` and, for every transform
/// NAME (`ImageToProbe`, `ProbeToReference`, `ProbeToTracker`, ...),
/// `Seq_FrameNNNN_NAMETransform` (16 numbers, a 4x4 matrix row by row, mm) with
/// `Seq_FrameNNNN_NAMETransformStatus` (OK | INVALID), and the file-level
/// `UltrasoundImageOrientation` (MF, UF, MN, UN, or with a third letter, A or D, for the
/// elevation axis: PLUS writes MFA for sequences; 2D frames lie at z = 0, so it changes nothing).
///
/// A transform the pipeline needs (the probe pose, the calibration) is looked up in each frame's
/// transform repository (transform_repository.h): stored, or composed from the stored ones and a
/// device set's fixed transforms, as PLUS does (ProbeToReference = inverse(ReferenceToTracker) *
/// ProbeToTracker). An affine ImageToProbe is read as spacing x skew x rigid (image_plane.h).
///
/// PLUS's frames: Image (pixels, origin at the first pixel of the MF-oriented image, x towards
/// the marked side, y away from the transducer) -> Probe -> Reference/Tracker, transforms in mm;
/// an ImageToProbe matrix therefore carries the pixel spacing in its first two columns. The
/// harness's image frame I (docs/frames.md) is PLUS's MF image frame in millimetres, so
/// ImageToProbe = X_PI (mm) * diag(lateral, axial, 1, 1).

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/calibration/image_plane.h"
#include "pipeline/formats/containers.h"
#include "pipeline/formats/transform_repository.h"
#include "pipeline/core/recorded_sweep.h"

namespace bifurc::formats {

/// One transform of a frame.
struct PlusTransform {
  Eigen::Matrix4d matrix_mm = Eigen::Matrix4d::Identity();  ///< FROM -> TO, translation in mm
  bool ok = true;                                            ///< ...TransformStatus
  bool present = false;  ///< the matrix field was in the file (a status alone is not a transform)
};

/// One frame of a sequence file.
struct PlusFrame {
  cv::Mat image;            ///< CV_8UC1 or CV_16UC1, as stored (in the file's orientation)
  double timestamp_s = 0;   ///< Seq_FrameNNNN_Timestamp
  bool image_ok = true;     ///< Seq_FrameNNNN_ImageStatus (absent: OK)
  std::map<std::string, PlusTransform> transforms;  ///< by name without "Transform", e.g. "ImageToProbe"
  std::vector<std::pair<std::string, std::string>> other_fields;  ///< other Seq_FrameNNNN_ fields (FrameNumber, ...)
};

/// A sequence file.
struct PlusSequence {
  std::string orientation = "MF";     ///< UltrasoundImageOrientation (2 letters, or 3 with A/D)
  std::string image_type = "BRIGHTNESS";  ///< UltrasoundImageType
  std::array<double, 3> element_spacing{1, 1, 1};  ///< ElementSpacing (PLUS: not used, typically 1)
  bool compressed = false;
  std::vector<PlusFrame> frames;
};

/// Reads a PLUS sequence file. @throws InputError naming the file, the field and the value: a
/// container problem (containers.h), NDims other than 3 (2D+t), a frame field of a frame the
/// file does not have, a transform that is not 16 finite numbers or whose last row is not
/// 0 0 0 1, a status other than OK/INVALID, a missing or non-finite timestamp, an orientation
/// other than MF/UF/MN/UN (optionally followed by A or D).
PlusSequence ReadPlusSequence(const std::string& path);

/// Parses the MetaImage a sequence file holds (fuzzing, tests); `path` names it in messages.
PlusSequence PlusSequenceFromMetaImage(const MetaImageFile& file, const std::string& path);

/// Writes a PLUS sequence file (`.mha`, or `.mhd` + `.raw`). Every frame must have an image of
/// the same size and type. Numbers are written so that they read back exactly.
void WritePlusSequence(const std::string& path, const PlusSequence& sequence);

/// The MetaImage of a sequence (tests).
MetaImageFile PlusSequenceToMetaImage(const PlusSequence& sequence);

/// How a sequence's frames become a recorded sweep.
struct PlusImportOptions {
  std::string probe_to_world = "ProbeToReference";  ///< the transform giving X_WP (mm)
  std::string image_to_probe = "ImageToProbe";      ///< the calibration (pixels -> mm)
  /// When set, X_PI and pose_time_offset_s come from here (calibration.yaml) instead of the
  /// file's image-to-probe transform; the pixel spacing is then its pixel_spacing_mm, or the
  /// file's ElementSpacing when that is not PLUS's 1 1 (spacing in the calibration).
  const SweepCalibration* calibration = nullptr;
  /// Fixed transforms added to every frame's repository (a device set's CoordinateDefinitions,
  /// or a PLUS calibration result's Image to Probe); a frame's own transforms come first.
  const TransformRepository* fixed = nullptr;
  /// false: a sweep without any calibration is read (bifurc calibrate without a prior): X_PI is
  /// the identity and ImportedSweep::has_calibration false.
  bool require_calibration = true;
  /// The spacing to use when neither a calibration nor ElementSpacing states it (a device set's
  /// nominal spacing, bifurc calibrate only; 0: none) and what it is, for messages.
  std::array<double, 2> nominal_spacing_mm{0, 0};
  std::string nominal_spacing_source;
  /// Largest skew of an affine ImageToProbe read as spacing x rigid (PLUS warns beyond 1 deg).
  double max_skew_deg = 1.0;
};

/// A sequence as the pipeline sees it.
struct ImportedSweep {
  RecordedSweep sweep;             ///< frames without files (mask/image paths empty)
  std::vector<cv::Mat> images;     ///< per kept frame, MF orientation, CV_8UC1 or CV_16UC1
  std::vector<int> skipped_frames; ///< file frame indices skipped (invalid image, pose or calibration)
  std::string warning;             ///< one line naming them (empty when none)
  std::vector<std::string> notes;  ///< other lines for the log: a skew dropped, a nominal spacing used
  bool has_calibration = true;     ///< X_PI came from the file, a fixed transform or --calibration
  bool spacing_stated = true;      ///< the spacing came from a calibration or a real ElementSpacing
  std::string spacing_source;      ///< where the spacing came from, in words
  ImagePlane image_plane;          ///< the calibration as read, with its skew (has_calibration)
  std::string pose_path;           ///< how the probe pose is computed, e.g. "inverse(ReferenceToTracker) * ProbeToTracker"
};

/// The recorded sweep of a sequence: frames whose ImageStatus, probe pose or calibration is
/// INVALID (composed poses: any factor INVALID) are skipped (listed in `warning`); images are
/// flipped to MF; X_WP is the probe-to-world transform of each frame's repository (mm -> m; its
/// rotation must be orthonormal within 1e-3); X_PI and the pixel spacing are the image-to-probe
/// transform's spacing x skew x rigid decomposition, the skew dropped (one per sweep: every valid
/// frame must carry the same matrix within 1e-6), or `options.calibration`.
/// @throws InputError naming the file, the field and the value: a transform missing and not
/// computable from the stored ones, a non-rigid pose, a skew beyond max_skew_deg, no spacing,
/// non-increasing timestamps, no valid frame.
ImportedSweep SweepFromPlus(const PlusSequence& sequence, const std::string& path, const PlusImportOptions& options);

/// An affine pixels-to-probe map (mm per pixel in its first two columns, mm in its translation) as
/// spacing x skew x rigid (image_plane.h). @throws InputError "WHERE: ..." (`shown`, the matrix as
/// the file gives it, in the message) for image axes that are zero or parallel, or a skew beyond
/// `max_skew_deg`.
ImagePlane ImagePlaneOf(const Eigen::Matrix4d& pixel_to_probe_mm, double max_skew_deg, const std::string& where,
                        const Eigen::Matrix4d& shown);

/// The transforms of frame `k` of `sequence` with `fixed` ones (may be null) beneath them; each
/// stored one's source is "PATH: Seq_FrameNNNN_NAMETransform".
TransformRepository FrameTransforms(const PlusSequence& sequence, size_t k, const TransformRepository* fixed,
                                    const std::string& path);

/// A sequence of `images` (CV_8UC1 or CV_16UC1, one per frame of `sweep`), MF orientation, with
/// per frame Timestamp = time_s, ImageToProbe = X_PI * spacing and ProbeToReference = the probe
/// pose at the image's pose time (time_s + pose_time_offset_s, interpolated as bifurc detect
/// does; the recorded X_WP when the offset is 0).
PlusSequence PlusFromSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& images);

/// 16 numbers, row by row, as PLUS writes a transform.
std::string MatrixText(const Eigen::Matrix4d& m);

/// X (metres) as a 4x4 matrix in millimetres.
Eigen::Matrix4d MatrixMm(const Eigen::Isometry3d& X);

}  // namespace bifurc::formats
