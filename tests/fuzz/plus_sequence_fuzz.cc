// PLUS sequence files (pipeline/formats/plus_sequence.h, through ITK's MetaIO): the input is
// the file's bytes. An accepted file is turned into a sweep (the default transform names and
// ProbeToTracker); an accepted sequence written and read back has the same frames, pixels,
// timestamps, statuses and transforms.
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/formats/plus_sequence.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  using namespace bifurc::formats;
  static const fuzz::ScratchFile input("plus", ".mha"), back("plus_back", ".mha");
  const std::string& path = input.path;
  const std::string& back_path = back.path;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  PlusSequence s;
  try {
    s = ReadPlusSequence(path);
  } catch (const InputError&) {
    return 0;
  }
  for (const char* probe : {"ProbeToReference", "ProbeToTracker"}) {
    PlusImportOptions o;
    o.probe_to_world = probe;
    try {
      const ImportedSweep sweep = SweepFromPlus(s, path, o);
      FUZZ_CHECK(!sweep.sweep.frames.empty() && sweep.images.size() == sweep.sweep.frames.size(), "empty sweep accepted");
      for (size_t k = 1; k < sweep.sweep.frames.size(); ++k)
        FUZZ_CHECK(sweep.sweep.frames[k].time_s > sweep.sweep.frames[k - 1].time_s, "times do not increase");
    } catch (const InputError&) {
    }
  }
  try {
    WritePlusSequence(back_path, s);
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("an accepted sequence does not write: ") + e.what());
  }
  PlusSequence b;
  try {
    b = ReadPlusSequence(back_path);
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("a written sequence does not read back: ") + e.what());
  }
  FUZZ_CHECK(b.frames.size() == s.frames.size() && b.orientation == s.orientation, "frames or orientation changed");
  for (size_t k = 0; k < s.frames.size(); ++k) {
    const PlusFrame &x = s.frames[k], &y = b.frames[k];
    FUZZ_CHECK(x.timestamp_s == y.timestamp_s && x.image_ok == y.image_ok, "timestamp or status changed");
    FUZZ_CHECK(x.image.size() == y.image.size() && cv::countNonZero(x.image != y.image) == 0, "pixels changed");
    for (const auto& [name, t] : x.transforms) {
      if (!t.present) continue;
      const auto it = y.transforms.find(name);
      FUZZ_CHECK(it != y.transforms.end() && it->second.present, "transform lost: " + name);
      FUZZ_CHECK(it->second.ok == t.ok && it->second.matrix_mm == t.matrix_mm, "transform changed: " + name);
    }
  }
  return 0;
}
