#pragma once
/// @file
/// PLUS's XML files that a calibration needs (PLUS toolkit, "Device set configuration",
/// "Probe calibration algorithm"; docs/calibration.md, docs/file-formats.md):
///
///  - the device set (`PlusDeviceSet_*.xml`, root `PlusConfiguration`): its
///    `CoordinateDefinitions` (fixed transforms: `Phantom` to `Reference` from the phantom
///    registration, `TransducerOriginPixel` to `TransducerOrigin` with the nominal spacing,
///    after a calibration `Image` to `Probe`), its `PhantomDefinition` (N-wire `Pattern`s of three
///    `Wire`s with `EndPointFront` and `EndPointBack` in the phantom frame, mm), the frame names
///    of `vtkPlusProbeCalibrationAlgo` (Image, Probe, Phantom, Reference) and the hints of
///    `Segmentation` (`ApproximateSpacingMmPerPixel`, `ClipRectangleOrigin` / `Size`);
///  - a calibration result (`ProbeCalibrationResult`, what PLUS's ProbeCalibration and fCal
///    write): `CalibrationResults/Transform From="Image" To="Probe"` and its error report.
///
/// A wire phantom becomes the harness's wires (wires_file.h): the wires in the phantom frame T,
/// X_WT = the Phantom-to-Reference transform (W is the Reference frame the probe pose is given
/// in: `--probe-to-world ProbeToReference`), one N-wire pattern per PLUS Pattern.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/calibration/wires_file.h"
#include "pipeline/formats/transform_repository.h"
#include "pipeline/formats/xml_document.h"

namespace bifurc::formats {

/// A device set as the calibration reads it.
struct PlusDeviceSet {
  std::string path;
  TransformRepository coordinate_definitions;  ///< every CoordinateDefinitions/Transform (status OK)
  /// Frame names of vtkPlusProbeCalibrationAlgo (its defaults when the element is absent).
  std::string image_frame = "Image", probe_frame = "Probe", phantom_frame = "Phantom", reference_frame = "Reference";
  WiresFile phantom;  ///< the PhantomDefinition's wires in the phantom frame, X_WT = Phantom to Reference
  bool has_phantom = false;
  std::string phantom_name;  ///< Description Name and Version, e.g. "fCAL 1.2"
  /// Segmentation hints (0 / empty when absent).
  double approximate_spacing_mm = 0;
  std::array<int, 4> clip_rectangle_px{0, 0, 0, 0};  ///< origin x, y, size x, y
  /// The nominal spacing of TransducerOriginPixel to TransducerOrigin (0 0 when absent or not a scale).
  std::array<double, 2> transducer_spacing_mm{0, 0};
};

/// Reads a device set. @throws InputError naming the file, the line, the element and the value:
/// not well-formed XML, a root other than PlusConfiguration, a Transform without From/To/Matrix
/// or with a matrix that is not 16 numbers, a Pattern of another Type than NWire, a pattern without
/// exactly three wires, an end point that is not three numbers, side wires that are not parallel,
/// a middle wire not in their plane or parallel to them, a repeated wire name, a phantom without a
/// Phantom-to-Reference transform or with one that is not rigid.
PlusDeviceSet ReadPlusDeviceSet(const std::string& path);

/// The same from a parsed document (fuzzing, tests).
PlusDeviceSet PlusDeviceSetFromXml(const XmlElement& root, const std::string& path);

/// PLUS's reported errors of a calibration (ProbeCalibrationResult/ErrorReport).
struct PlusCalibrationReport {
  double validation_mean_mm = 0, validation_std_mm = 0;    ///< ReprojectionError3DStatistics
  double calibration_mean_mm = 0, calibration_std_mm = 0;
  struct Wire2d {
    std::string name;
    std::array<double, 2> validation_mean_px{0, 0}, validation_std_px{0, 0};
  };
  std::vector<Wire2d> wires_2d;  ///< ReprojectionError2DStatistics, in file order
  /// ValidationData: per segmented frame (SegmentationStatus OK) its timestamp (s) and segmented
  /// points (wire name, u, v px).
  struct SegmentedFrame {
    double timestamp_s = 0;
    std::vector<std::pair<std::string, std::array<double, 2>>> points;
  };
  std::vector<SegmentedFrame> validation_frames;
  std::vector<SegmentedFrame> calibration_frames;  ///< CalibrationData, the same
};

/// A PLUS calibration as an Image-to-Probe matrix (mm per pixel): from a calibration result
/// (`ProbeCalibrationResult`) or a device set whose CoordinateDefinitions hold Image to Probe.
struct PlusCalibrationFile {
  Eigen::Matrix4d image_to_probe_mm = Eigen::Matrix4d::Identity();
  std::string image_frame = "Image", probe_frame = "Probe";
  std::optional<PlusCalibrationReport> report;  ///< for a ProbeCalibrationResult
};

/// Reads either. @throws InputError naming the file and what is missing or malformed.
PlusCalibrationFile ReadPlusCalibration(const std::string& path);

/// What a device set written for a calibration recording states (PlusDeviceSetXml).
struct PlusDeviceSetSpec {
  std::string name = "bifurc: simulated freehand N-wire calibration";
  WiresFile phantom;  ///< its N-wire patterns (wires outside them are not written); X_WT = Phantom to Reference
  std::array<double, 2> nominal_spacing_mm{0, 0};  ///< TransducerOriginPixel to TransducerOrigin, and ApproximateSpacingMmPerPixel (lateral)
};

/// A PLUS device set (PlusConfiguration 2.3) with CoordinateDefinitions (Phantom to Reference,
/// TransducerOriginPixel to TransducerOrigin), Segmentation's approximate spacing, the
/// PhantomDefinition's NWire patterns (wires in the phantom frame, mm) and the
/// vtkPlusProbeCalibrationAlgo frames: what ReadPlusDeviceSet reads back.
std::string PlusDeviceSetXml(const PlusDeviceSetSpec& spec);

/// True when the file's name ends in .xml (PLUS's XML files, as opposed to YAML).
bool IsXmlFile(const std::string& path);

}  // namespace bifurc::formats
