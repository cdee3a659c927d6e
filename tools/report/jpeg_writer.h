#pragma once
/// @file
/// Baseline JPEG encoding of 8-bit grey frames for the report pages (tools/report/README.md):
/// a B-mode frame is speckle, which PNG compresses poorly (about 3x the bytes at the sizes the
/// viewer shows).

#include <opencv2/core.hpp>
#include <string>

namespace bifurc::report {

/// The JPEG bytes of `gray` (CV_8UC1, non-empty) at `quality` in [1, 100], baseline, 4:0:0.
/// libjpeg is loaded with dlopen on first use (as libtiff in pipeline/core/image_io.cc), so that it
/// does not load with every command.
/// @throws InputError naming `what` when libjpeg cannot be loaded or fails.
std::string EncodeJpegGray(const cv::Mat& gray, int quality, const std::string& what);

}  // namespace bifurc::report
