// PNG images (pipeline/core/image_io.h ReadPng: the recorded sweeps' masks and images, through
// the project's own decoder for plain grayscale files and libpng for the rest): the input is the
// file's bytes. An accepted image equals what OpenCV's decoder gives for the same file whenever
// that accepts it too, and a grayscale one written (WritePng) and read back has the same pixels.
#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  static const fuzz::ScratchFile input("png", ".png"), back("png_back", ".png");
  std::ofstream(input.path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  cv::Mat image;
  try {
    image = ReadPng(input.path);
  } catch (const InputError& e) {
    FUZZ_CHECK(std::string(e.what()).rfind(input.path + ": ", 0) == 0, std::string("error not naming the file: ") + e.what());
    return 0;
  }
  FUZZ_CHECK(!image.empty() && image.dims == 2, "empty image accepted");
  // Differential: OpenCV's libpng-based reader on the same file (it may refuse what libpng
  // merely warns about, and the other way round; only agreement on accepted files is required).
  cv::Mat theirs;
  try {
    theirs = cv::imread(input.path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
  }
  if (!theirs.empty()) {
    FUZZ_CHECK(theirs.type() == image.type() && theirs.size() == image.size(), "type or size differs from OpenCV's");
    FUZZ_CHECK(cv::norm(theirs, image, cv::NORM_INF) == 0, "pixels differ from OpenCV's");
  }
  if (image.channels() == 1) {
    WritePng(back.path, image);
    const cv::Mat again = ReadPng(back.path);
    FUZZ_CHECK(again.type() == image.type() && again.size() == image.size() && cv::countNonZero(again != image) == 0,
               "a written image does not read back");
  }
  return 0;
}
