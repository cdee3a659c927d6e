/// @file
/// The module `libbifurc_learned.so`: OpenCV DNN behind pipeline/segmentation/learned_plugin.h. Loaded with
/// dlopen by the learned backend (pipeline/segmentation/learned_model.cc) only when a scan uses it.

#include "pipeline/segmentation/learned_plugin.h"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>

namespace bifurc::learned_plugin {
namespace {

// First line of an OpenCV error (its what() spans several lines with the source location).
std::string FirstLine(const cv::Exception& e) {
  std::string m = e.msg.empty() ? e.what() : e.msg;
  const size_t nl = m.find('\n');
  if (nl != std::string::npos) m.resize(nl);
  return m;
}

class DnnNet final : public Net {
 public:
  explicit DnnNet(cv::dnn::Net net) : net_(std::move(net)) {}
  cv::Mat Forward(const cv::Mat& blob) override {
    try {
      net_.setInput(blob);
      return net_.forward().clone();
    } catch (const cv::Exception& e) {
      throw std::runtime_error("OpenCV DNN forward failed: " + FirstLine(e));
    }
  }

 private:
  cv::dnn::Net net_;
};

}  // namespace
}  // namespace bifurc::learned_plugin

extern "C" __attribute__((visibility("default"))) bifurc::learned_plugin::Net* bifurc_learned_open_v1(
    const char* onnx_path, std::string* error) {
  // OpenCV's importer logs its errors on stderr as well: the caller reports one line instead.
  struct QuietLog {
    cv::utils::logging::LogLevel previous =
        cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    ~QuietLog() { cv::utils::logging::setLogLevel(previous); }
  } quiet;
  try {
    cv::dnn::Net net = cv::dnn::readNetFromONNX(onnx_path);
    if (net.empty()) {
      *error = "OpenCV DNN read no layers from it";
      return nullptr;
    }
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    return new bifurc::learned_plugin::DnnNet(std::move(net));
  } catch (const cv::Exception& e) {
    *error = "OpenCV DNN cannot load it: " + bifurc::learned_plugin::FirstLine(e);
  } catch (const std::exception& e) {
    *error = std::string("OpenCV DNN cannot load it: ") + e.what();
  }
  return nullptr;
}
