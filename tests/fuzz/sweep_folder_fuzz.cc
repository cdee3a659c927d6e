// A recorded sweep folder (pipeline/core/recorded_sweep.h ReadSweep, LoadSweepMasks): the input
// is its frames.csv, beside a fixed sweep.yaml (8 x 6 images) and masks (masks/0000.png to
// 0003.png and masks/00000.png to 00003.png; masks/big.png is 16 x 12, masks/rgb.png has three
// channels, masks/text.png is not a PNG). The mask paths come from the input, so this is where a
// path the system refuses, a folder, a device or a file outside the sweep is met as it is in
// use. Property: the folder loads, or is refused with one line (InputError, no line break); a
// loaded sweep has one mask per frame, of the header's size, one channel.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/recorded_sweep.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

namespace fs = std::filesystem;

// The sweep folder of this process, made once and removed at exit.
struct SweepFolder {
  SweepFolder() {
    const char* tmp = std::getenv("TMPDIR");
    dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/bifurc_fuzz_sweep_folder_" + std::to_string(::getpid());
    fs::remove_all(dir);
    fs::create_directories(fs::path(dir) / "masks");
    std::ofstream(fs::path(dir) / "sweep.yaml")
        << "image_width_px: 8\nimage_height_px: 6\npixel_spacing_mm: [0.2, 0.2]\n"
           "X_PI: {translation_mm: [0, 0, 0], rotation_wxyz: [1, 0, 0, 0]}\nframes: frames.csv\n";
    cv::Mat mask(6, 8, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(2, 1, 3, 3)).setTo(255);
    for (const char* name : {"0000", "0001", "0002", "0003", "00000", "00001", "00002", "00003"})
      bifurc::WritePng((fs::path(dir) / "masks" / (std::string(name) + ".png")).string(), mask);
    bifurc::WritePng((fs::path(dir) / "masks/big.png").string(), cv::Mat(12, 16, CV_8UC1, cv::Scalar(1)));
    bifurc::WritePng((fs::path(dir) / "masks/rgb.png").string(), cv::Mat(6, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
    std::ofstream(fs::path(dir) / "masks/text.png") << "not a picture\n";
  }
  ~SweepFolder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string dir;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  static const SweepFolder folder;
  std::ofstream(fs::path(folder.dir) / "frames.csv", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  RecordedSweep sweep;
  std::vector<cv::Mat> masks;
  try {
    sweep = ReadSweep(folder.dir);
    masks = LoadSweepMasks(sweep);
  } catch (const InputError& e) {
    const std::string what = e.what();
    FUZZ_CHECK(what.find('\n') == std::string::npos && what.find('\r') == std::string::npos,
               "a refusal of more than one line: " + what);
    FUZZ_CHECK(!what.empty(), "an empty refusal");
    return 0;
  }
  FUZZ_CHECK(masks.size() == sweep.frames.size(), "masks and frames differ in number");
  for (const cv::Mat& m : masks)
    FUZZ_CHECK(m.rows == 6 && m.cols == 8 && m.channels() == 1, "a mask of another size or more channels");
  return 0;
}
