// 32-bit float TIFF images (pipeline/core/image_io.h ReadFloatTiff: the recorded sweeps' colour
// Doppler velocity frames, through libtiff): the input is the file's bytes. An accepted image is
// CV_32FC1, and written (WriteFloatTiff) and read back it has the same bits (NaN included).
#include <cstring>
#include <fstream>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  using namespace bifurc;
  static const fuzz::ScratchFile input("tiff", ".tiff"), back("tiff_back", ".tiff");
  std::ofstream(input.path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  cv::Mat image;
  try {
    image = ReadFloatTiff(input.path);
  } catch (const InputError& e) {
    FUZZ_CHECK(std::string(e.what()).rfind(input.path + ": ", 0) == 0, std::string("error not naming the file: ") + e.what());
    return 0;
  }
  FUZZ_CHECK(!image.empty() && image.type() == CV_32FC1 && image.isContinuous(), "not a CV_32FC1 image");
  WriteFloatTiff(back.path, image);
  const cv::Mat again = ReadFloatTiff(back.path);
  FUZZ_CHECK(again.type() == CV_32FC1 && again.size() == image.size() && again.isContinuous() &&
                 std::memcmp(again.data, image.data, image.total() * sizeof(float)) == 0,
             "a written image does not read back bit for bit");
  return 0;
}
