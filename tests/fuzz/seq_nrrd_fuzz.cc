// 3D Slicer volume sequences (pipeline/formats/slicer_sequence.h, through ITK's NrrdIO): the
// input is the file's bytes. An accepted file's sweep written as a .seq.nrrd and read back has
// the same pixels, times and poses.
#include <unistd.h>

#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/formats/slicer_sequence.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  using namespace bifurc::formats;
  static const fuzz::ScratchFile input("nrrd", ".seq.nrrd"), back("nrrd_back", ".seq.nrrd");
  const std::string& path = input.path;
  const std::string& back_path = back.path;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  ImportedSweep s;
  try {
    s = ReadSlicerSequence(path);
  } catch (const InputError&) {
    return 0;
  }
  FUZZ_CHECK(!s.images.empty() && s.images.size() == s.sweep.frames.size(), "empty sequence accepted");
  try {
    WriteSlicerSequence(back_path, s.sweep, s.images, false);
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("an accepted sequence does not write: ") + e.what());
  }
  ImportedSweep b;
  try {
    b = ReadSlicerSequence(back_path);
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("a written sequence does not read back: ") + e.what());
  }
  FUZZ_CHECK(b.images.size() == s.images.size(), "item count changed");
  for (size_t k = 0; k < s.images.size(); ++k) {
    FUZZ_CHECK(cv::countNonZero(b.images[k] != s.images[k]) == 0, "pixels changed");
    FUZZ_CHECK(b.sweep.frames[k].time_s == s.sweep.frames[k].time_s, "time changed");
    FUZZ_CHECK((b.sweep.frames[k].X_WP.matrix() - s.sweep.frames[k].X_WP.matrix()).cwiseAbs().maxCoeff() <=
                   1e-9 * (1 + s.sweep.frames[k].X_WP.translation().norm()),
               "pose changed");
  }
  return 0;
}
