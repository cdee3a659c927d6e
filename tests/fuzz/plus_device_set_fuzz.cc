// PLUS's XML files (pipeline/formats/plus_device_set.h, through Expat): the input is the file's
// bytes, read as a device set (PlusDeviceSetFromXml: coordinate definitions, the phantom and its
// N-wires, segmentation hints) and as a calibration (ReadPlusCalibration: a ProbeCalibrationResult
// or a device set's Image to Probe). An accepted phantom written back (PlusDeviceSetXml) reads
// back with the same wires, patterns and registration.
#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/formats/plus_device_set.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  using namespace bifurc::formats;
  static const fuzz::ScratchFile input("devset", ".xml");
  std::ofstream(input.path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    ReadPlusCalibration(input.path);
  } catch (const InputError&) {
  }
  PlusDeviceSet d;
  try {
    d = ReadPlusDeviceSet(input.path);
  } catch (const InputError&) {
    return 0;
  }
  if (!d.has_phantom) return 0;
  FUZZ_CHECK(!d.phantom.wires.empty() && d.phantom.wires.size() == 3 * d.phantom.n_wires.size(), "phantom without N-wires");
  PlusDeviceSetSpec spec;
  spec.phantom = d.phantom;
  spec.nominal_spacing_mm = {0.1, 0.1};
  PlusDeviceSet back;
  try {
    back = PlusDeviceSetFromXml(ParseXml(PlusDeviceSetXml(spec), "written"), "written");
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("an accepted phantom does not read back: ") + e.what());
  }
  FUZZ_CHECK(back.phantom.wires.size() == d.phantom.wires.size(), "wires changed");
  for (size_t i = 0; i < d.phantom.wires.size(); ++i)
    FUZZ_CHECK(back.phantom.wires[i].name == d.phantom.wires[i].name && back.phantom.wires[i].from_mm == d.phantom.wires[i].from_mm &&
                   back.phantom.wires[i].to_mm == d.phantom.wires[i].to_mm,
               "wire changed: " + d.phantom.wires[i].name);
  const Eigen::Matrix4d a = d.phantom.X_WT.ToPose().matrix(), b = back.phantom.X_WT.ToPose().matrix();
  FUZZ_CHECK((a - b).cwiseAbs().maxCoeff() < 1e-9, "registration changed");
  return 0;
}
