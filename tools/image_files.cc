#include "tools/image_files.h"

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"

namespace bifurc {

void WritePng8(const std::string& path, const cv::Mat& image) {
  BIFURC_CHECK(image.depth() == CV_8U);
  WritePng(path, image);
}
void WritePng16(const std::string& path, const cv::Mat& image) {
  BIFURC_CHECK(image.type() == CV_16UC1);
  WritePng(path, image);
}
void WriteTiffFloat(const std::string& path, const cv::Mat& image) { WriteFloatTiff(path, image); }

}  // namespace bifurc
