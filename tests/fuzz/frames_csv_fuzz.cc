// frames.csv (pipeline/core/recorded_sweep.h ParseFramesCsv): strict rows, and what WriteFramesCsv
// writes of the frames reads back to the same frames (times exactly: they order the sweep; the
// optional Doppler paths and forces too).
#include <cmath>

#include "pipeline/core/check.h"
#include "pipeline/core/recorded_sweep.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  std::vector<SweepFrame> frames;
  try {
    frames = ParseFramesCsv(fuzz::Text(data, size), "frames.csv");
  } catch (const InputError&) {
    return 0;
  }
  const std::string written = FramesCsvText(frames);
  std::vector<SweepFrame> back;
  try {
    back = ParseFramesCsv(written, "written frames.csv");
  } catch (const InputError& e) {
    FUZZ_CHECK(false, std::string("written frames do not read back: ") + e.what());
  }
  FUZZ_CHECK(back.size() == frames.size(), "frame count changed");
  for (size_t i = 0; i < frames.size(); ++i) {
    FUZZ_CHECK(back[i].frame == frames[i].frame, "frame number changed");
    FUZZ_CHECK(back[i].time_s == frames[i].time_s, "time changed: " + std::to_string(frames[i].time_s));
    FUZZ_CHECK(back[i].mask == frames[i].mask && back[i].image == frames[i].image &&
                   back[i].doppler == frames[i].doppler,
               "paths changed");
    FUZZ_CHECK(back[i].force_n == frames[i].force_n || (std::isnan(back[i].force_n) && std::isnan(frames[i].force_n)),
               "force changed");
    FUZZ_CHECK(back[i].X_WP.isApprox(frames[i].X_WP, 1e-9) ||
                   (back[i].X_WP.translation() - frames[i].X_WP.translation()).norm() <=
                       1e-12 * (1 + frames[i].X_WP.translation().norm()),
               "pose changed");
  }
  return 0;
}
