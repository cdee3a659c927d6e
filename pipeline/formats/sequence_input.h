#pragma once
/// @file
/// A sweep given as one sequence file instead of a recorded-sweep folder: what `bifurc detect`
/// and `bifurc calibrate --sweep` accept (docs/file-formats.md). `.mha` / `.mhd` are PLUS
/// sequence files (plus_sequence.h), `.nrrd` 3D Slicer volume sequences (slicer_sequence.h).

#include <string>

#include "pipeline/formats/plus_sequence.h"

namespace bifurc::formats {

/// True when `path` names a sequence file (by its extension: .mha, .mhd, .nrrd).
bool IsSequenceFile(const std::string& path);

/// How a sequence file becomes a sweep.
struct SequenceInputOptions {
  std::string probe_to_world = "ProbeToReference";  ///< transform name of the probe pose
  std::string image_to_probe = "ImageToProbe";      ///< transform name of the calibration
  /// The calibration instead of the file's (PLUS files): calibration.yaml, or a PLUS calibration
  /// (.xml: a ProbeCalibrationResult, or a device set whose CoordinateDefinitions hold Image to
  /// Probe), which joins the frames' transform repositories as a fixed transform.
  std::string calibration_file;
  /// Fixed transforms beneath every frame's (a device set's CoordinateDefinitions); may be null.
  const TransformRepository* fixed = nullptr;
  /// false: read a PLUS file without any calibration (bifurc calibrate without a prior).
  bool require_calibration = true;
  /// The spacing when nothing states it (bifurc calibrate: a device set's nominal spacing).
  std::array<double, 2> nominal_spacing_mm{0, 0};
  std::string nominal_spacing_source;
};

/// Reads the file as a sweep (frames without files; the images in memory).
/// @throws InputError naming the file and the field.
ImportedSweep ReadSequenceSweep(const std::string& path, const SequenceInputOptions& options);

}  // namespace bifurc::formats
