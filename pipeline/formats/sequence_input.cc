#include "pipeline/formats/sequence_input.h"

#include <filesystem>

#include "pipeline/core/check.h"
#include "pipeline/formats/plus_device_set.h"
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
    SlicerImportOptions slicer;
    slicer.probe_to_world = o.probe_to_world;
    slicer.image_to_probe = o.image_to_probe;
    slicer.fixed = o.fixed;
    return ReadSlicerSequence(path, slicer);
  }
  PlusImportOptions plus;
  plus.probe_to_world = o.probe_to_world;
  plus.image_to_probe = o.image_to_probe;
  plus.fixed = o.fixed;
  plus.require_calibration = o.require_calibration;
  plus.nominal_spacing_mm = o.nominal_spacing_mm;
  plus.nominal_spacing_source = o.nominal_spacing_source;
  SweepCalibration calibration;
  TransformRepository fixed;
  if (!o.calibration_file.empty() && IsXmlFile(o.calibration_file)) {
    // A PLUS calibration: its Image to Probe joins the fixed transforms, under the name the
    // options look up.
    const PlusCalibrationFile c = ReadPlusCalibration(o.calibration_file);
    if (o.fixed) fixed = *o.fixed;
    const std::optional<TransformName> name = SplitTransformName(o.image_to_probe);
    if (!name)
      throw InputError("--image-to-probe " + Printable(o.image_to_probe) + ": not a PLUS transform name FromToTo (e.g. ImageToProbe)");
    fixed.Set(*name, c.image_to_probe_mm, true, o.calibration_file + ": " + c.image_frame + " to " + c.probe_frame);
    plus.fixed = &fixed;
    // The file's own calibration (if any) must not compete with the one given.
    PlusSequence s = ReadPlusSequence(path);
    for (PlusFrame& f : s.frames) f.transforms.erase(o.image_to_probe);
    return SweepFromPlus(s, path, plus);
  }
  if (!o.calibration_file.empty()) {
    calibration = ReadSweepCalibration(o.calibration_file);
    plus.calibration = &calibration;
  }
  return SweepFromPlus(ReadPlusSequence(path), path, plus);
}

}  // namespace bifurc::formats
