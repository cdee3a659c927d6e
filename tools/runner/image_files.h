#pragma once
/// @file
/// Image files the runner writes (one place, so that the codec behind them can change).
/// Each throws InputError naming the path when the file cannot be written.

#include <opencv2/core.hpp>
#include <string>

namespace bifurc {

void WritePng8(const std::string& path, const cv::Mat& image);   ///< CV_8UC1 or CV_8UC3 (BGR)
void WritePng16(const std::string& path, const cv::Mat& image);  ///< CV_16UC1
void WriteTiffFloat(const std::string& path, const cv::Mat& image);  ///< CV_32FC1

}  // namespace bifurc
