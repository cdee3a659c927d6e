#include "pipeline/formats/sequence_input.h"

#include <filesystem>

#include "pipeline/core/check.h"
#include "pipeline/formats/slicer_sequence.h"

namespace bifurc::formats {

bool IsSequenceFile(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".mha" || ext == ".mhd" || ext == ".nrrd";
}

ImportedSweep ReadSequenceSweep(const std::string& path, const SequenceInputOptions& o) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".nrrd") {
    if (!o.calibration_file.empty())
      throw InputError("--calibration " + o.calibration_file + ": only for PLUS files (.mha/.mhd); a .seq.nrrd carries ImageToProbeTransform");
    return ReadSlicerSequence(path, o.probe_to_world);
  }
  PlusImportOptions plus;
  plus.probe_to_world = o.probe_to_world;
  plus.image_to_probe = o.image_to_probe;
  SweepCalibration calibration;
  if (!o.calibration_file.empty()) {
    calibration = ReadSweepCalibration(o.calibration_file);
    plus.calibration = &calibration;
  }
  return SweepFromPlus(ReadPlusSequence(path), path, plus);
}

}  // namespace bifurc::formats
