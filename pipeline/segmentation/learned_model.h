#pragma once
/// @file
/// The `learned` segmentation backend: an ONNX network (tools/train_segmentation.py makes one;
/// a trained U-Net ships in pipeline/segmentation/models/) run by OpenCV DNN on each frame.
///
/// Model contract (checked when the model loads, each failure one InputError line naming
/// `segmentation.model`, the file and what is wrong):
///  - one graph input, float, fixed shape 1 x 1 x H x W: the 8-bit B-mode frame scaled to
///    [0, 1] and resized (area interpolation) to W x H;
///  - first output 1 x 1 x H x W: the vessel probability in [0, 1] (the sigmoid is part of the
///    graph). It is resized (bilinear) back to the frame's grid and thresholded at
///    `segmentation.threshold`.
///
/// OpenCV DNN lives in the plugin libbifurc_learned.so (pipeline/segmentation/learned_plugin.h), opened with
/// dlopen on first use, so that commands that do not segment with the network never load it.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/segmentation/segmentation_config.h"

namespace bifurc {

/// One graph input or output of an ONNX file as its header declares it.
struct OnnxTensorInfo {
  std::string name;
  int elem_type = 0;          ///< ONNX TensorProto.DataType (1 = float)
  std::vector<int64_t> dims;  ///< -1 for a symbolic or missing dimension
};

/// The declared inputs (initializers excluded) and outputs of an ONNX model's graph, read from
/// the file's protobuf encoding (no ONNX library). Throws InputError
/// ("PATH: cannot open file", "PATH: not an ONNX model (...)").
struct OnnxGraphInfo {
  std::vector<OnnxTensorInfo> inputs, outputs;
};
OnnxGraphInfo ReadOnnxGraphInfo(const std::string& path);

/// "1x3x256x256" ("?" for a symbolic dimension).
std::string ShapeText(const std::vector<int64_t>& dims);

/// The shipped model (pipeline/segmentation/models/vessels_unet_all.onnx): found beside the executable's
/// source tree (build/bin/../../pipeline/segmentation/models) or at the source path the build recorded.
std::string ShippedModelPath();

/// The model file a config names: `config.model`, or the shipped model when empty.
std::string ModelPathOf(const SegmentationConfig& config);

/// A loaded network that segments frames. Not thread-safe: one per thread.
class LearnedSegmenter {
 public:
  /// Loads and checks the model (see the file comment); throws InputError naming
  /// `segmentation.model`, the file and what is wrong, also when the plugin is missing.
  LearnedSegmenter(const std::string& model_path, double threshold);
  ~LearnedSegmenter();
  LearnedSegmenter(const LearnedSegmenter&) = delete;
  LearnedSegmenter& operator=(const LearnedSegmenter&) = delete;

  int input_width() const { return width_; }
  int input_height() const { return height_; }

  /// The vessel probability of a CV_8UC1 frame: CV_32FC1 of the frame's size.
  cv::Mat Probability(const cv::Mat& bmode);
  /// The binary mask (CV_8UC1, 255 vessel): probability > threshold.
  cv::Mat Segment(const cv::Mat& bmode);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  double threshold_;
  int width_ = 0, height_ = 0;
};

}  // namespace bifurc
