#pragma once
/// @file
/// The boundary between the `learned` segmentation backend (pipeline/segmentation/learned_model.h, in
/// bifurc::pipeline) and the plugin that runs the network (learned_plugin.cc, built as the
/// module `libbifurc_learned.so`, the only target linking opencv_dnn). The backend dlopens the
/// plugin when a scan is segmented with `segmentation.backend: learned`, so that no command
/// pays for loading opencv_dnn (protobuf, BLAS/LAPACK, ...) at start-up (docs/segmentation.md,
/// "Start-up cost").
///
/// Both sides are built by this project with the same compiler and link the same opencv_core,
/// so the interface is a C++ abstract class; the one exported symbol is `extern "C"` so that
/// dlsym finds it by a plain name. Its name carries the interface version.

#include <opencv2/core.hpp>
#include <string>

namespace bifurc::learned_plugin {

/// A network loaded by OpenCV DNN.
class Net {
 public:
  virtual ~Net() = default;
  /// Runs the network on a 4-D float blob (N x C x H x W). Returns the first output (a 4-D
  /// blob owned by the caller). Throws std::runtime_error with OpenCV's message on failure.
  virtual cv::Mat Forward(const cv::Mat& blob) = 0;
};

/// Signature of the exported factory: a network from an ONNX file, or null with `*error` set
/// (one line: what OpenCV said).
using OpenFunction = Net* (*)(const char* onnx_path, std::string* error);

/// Name of the exported factory.
constexpr const char* kOpenSymbol = "bifurc_learned_open_v1";

}  // namespace bifurc::learned_plugin
