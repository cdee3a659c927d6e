#include "pipeline/segmentation/learned_model.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/lazy_library.h"
#include "pipeline/segmentation/learned_plugin.h"

namespace bifurc {

namespace {
namespace fs = std::filesystem;

constexpr const char* kShippedModelName = "vessels_unet_all.onnx";

// --- A minimal protobuf reader (wire format) for the ONNX header --------------------------

struct ProtoError {
  std::string what;
};

class ProtoReader {
 public:
  ProtoReader(const uint8_t* p, size_t n) : p_(p), end_(p + n) {}
  bool done() const { return p_ >= end_; }
  uint64_t Varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (p_ >= end_) throw ProtoError{"truncated varint"};
      const uint8_t b = *p_++;
      v |= uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    throw ProtoError{"varint too long"};
  }
  // Next field: its number and wire type; for length-delimited fields the payload.
  bool Next(int* field, int* wire, ProtoReader* sub, uint64_t* value) {
    if (done()) return false;
    const uint64_t tag = Varint();
    *field = static_cast<int>(tag >> 3);
    *wire = static_cast<int>(tag & 7);
    switch (*wire) {
      case 0: *value = Varint(); break;
      case 1: Skip(8); break;
      case 5: Skip(4); break;
      case 2: {
        const uint64_t len = Varint();
        if (len > size_t(end_ - p_)) throw ProtoError{"length beyond the end of the file"};
        *sub = ProtoReader(p_, len);
        p_ += len;
        break;
      }
      default: throw ProtoError{"unknown wire type " + std::to_string(*wire)};
    }
    if (*field == 0) throw ProtoError{"field number 0"};
    return true;
  }
  std::string Text() const { return std::string(reinterpret_cast<const char*>(p_), end_ - p_); }

 private:
  void Skip(size_t n) {
    if (n > size_t(end_ - p_)) throw ProtoError{"truncated field"};
    p_ += n;
  }
  const uint8_t* p_;
  const uint8_t* end_;
};

// ValueInfoProto { name = 1; type = 2 { tensor_type = 1 { elem_type = 1; shape = 2 { dim = 1
// { dim_value = 1; dim_param = 2 } } } } }
OnnxTensorInfo ReadValueInfo(ProtoReader r) {
  OnnxTensorInfo info;
  int f, w;
  uint64_t v;
  ProtoReader sub(nullptr, 0);
  while (r.Next(&f, &w, &sub, &v)) {
    if (f == 1 && w == 2) info.name = sub.Text();
    if (f != 2 || w != 2) continue;
    ProtoReader type = sub;
    while (type.Next(&f, &w, &sub, &v)) {
      if (f != 1 || w != 2) continue;
      ProtoReader tensor = sub;
      while (tensor.Next(&f, &w, &sub, &v)) {
        if (f == 1 && w == 0) info.elem_type = static_cast<int>(v);
        if (f != 2 || w != 2) continue;
        ProtoReader shape = sub;
        while (shape.Next(&f, &w, &sub, &v)) {
          if (f != 1 || w != 2) continue;
          ProtoReader dim = sub;
          int64_t d = -1;
          ProtoReader unused(nullptr, 0);
          while (dim.Next(&f, &w, &unused, &v))
            if (f == 1 && w == 0) d = static_cast<int64_t>(v);
          info.dims.push_back(d);
        }
      }
    }
  }
  return info;
}

// TensorProto.name = 8.
std::string TensorName(ProtoReader r) {
  int f, w;
  uint64_t v;
  ProtoReader sub(nullptr, 0);
  while (r.Next(&f, &w, &sub, &v))
    if (f == 8 && w == 2) return sub.Text();
  return "";
}

// --- The plugin -----------------------------------------------------------------------------

std::string ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

learned_plugin::OpenFunction OpenPlugin() {
  static std::once_flag once;
  static learned_plugin::OpenFunction open = nullptr;
  static std::string error;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("BIFURC_LEARNED_PLUGIN")) candidates.push_back(env);
    const std::string dir = ExecutableDir();
    if (!dir.empty()) {
      candidates.push_back(dir + "/libbifurc_learned.so");
      candidates.push_back(dir + "/../bin/libbifurc_learned.so");
    }
#ifdef BIFURC_LEARNED_PLUGIN_PATH
    candidates.push_back(BIFURC_LEARNED_PLUGIN_PATH);
#endif
    std::string tried;
    for (const std::string& c : candidates) {
      std::error_code ec;
      if (!fs::exists(c, ec)) {
        tried += (tried.empty() ? "" : ", ") + c;
        continue;
      }
      static const LazyLibrary plugin(c);  // stays open for the process
      if (!plugin.loaded()) {
        error = "cannot load the OpenCV DNN plugin " + c + ": " + plugin.error();
        return;
      }
      open = reinterpret_cast<learned_plugin::OpenFunction>(plugin.Symbol(learned_plugin::kOpenSymbol));
      if (!open) error = "the OpenCV DNN plugin " + c + " has no " + learned_plugin::kOpenSymbol;
      return;
    }
    error = "the OpenCV DNN plugin libbifurc_learned.so is missing (looked for " + tried +
            "; set BIFURC_LEARNED_PLUGIN)";
  });
  if (!open) throw InputError("segmentation.backend: learned: " + error);
  return open;
}

}  // namespace

OnnxGraphInfo ReadOnnxGraphInfo(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  OnnxGraphInfo info;
  try {
    // ModelProto { ir_version = 1; graph = 7 { initializer = 5; input = 11; output = 12 } }
    ProtoReader model(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    int f, w;
    uint64_t v;
    ProtoReader sub(nullptr, 0);
    bool have_ir = false, have_graph = false;
    std::vector<OnnxTensorInfo> inputs;
    std::vector<std::string> initializers;
    while (model.Next(&f, &w, &sub, &v)) {
      if (f == 1 && w == 0) have_ir = true;
      if (f != 7 || w != 2) continue;
      have_graph = true;
      ProtoReader graph = sub;
      while (graph.Next(&f, &w, &sub, &v)) {
        if (w != 2) continue;
        if (f == 5) initializers.push_back(TensorName(sub));
        if (f == 11) inputs.push_back(ReadValueInfo(sub));
        if (f == 12) info.outputs.push_back(ReadValueInfo(sub));
      }
    }
    if (!have_ir || !have_graph) throw ProtoError{"no ir_version or no graph"};
    for (OnnxTensorInfo& t : inputs)
      if (std::find(initializers.begin(), initializers.end(), t.name) == initializers.end())
        info.inputs.push_back(std::move(t));
  } catch (const ProtoError& e) {
    throw InputError(path + ": not an ONNX model (" + e.what + ")");
  }
  return info;
}

std::string ShapeText(const std::vector<int64_t>& dims) {
  if (dims.empty()) return "a scalar or no shape";
  std::string s;
  for (size_t i = 0; i < dims.size(); ++i)
    s += (i ? "x" : "") + (dims[i] < 0 ? std::string("?") : std::to_string(dims[i]));
  return s;
}

std::string ShippedModelPath() {
  const std::string dir = ExecutableDir();
  std::error_code ec;
  if (!dir.empty()) {
    const fs::path beside = fs::path(dir) / ".." / ".." / "pipeline" / "segmentation" / "models" / kShippedModelName;
    if (fs::exists(beside, ec)) return fs::weakly_canonical(beside, ec).string();
  }
#ifdef BIFURC_MODEL_DIR
  return std::string(BIFURC_MODEL_DIR) + "/" + kShippedModelName;
#else
  return std::string("pipeline/segmentation/models/") + kShippedModelName;
#endif
}

std::string ModelPathOf(const SegmentationConfig& config) {
  return config.model.empty() ? ShippedModelPath() : config.model;
}

struct LearnedSegmenter::Impl {
  std::unique_ptr<learned_plugin::Net> net;
  cv::Mat blob;  // 1 x 1 x H x W float, reused
};

LearnedSegmenter::LearnedSegmenter(const std::string& model_path, double threshold)
    : impl_(std::make_unique<Impl>()), path_(model_path), threshold_(threshold) {
  const std::string where = "segmentation.model: " + model_path + ": ";
  OnnxGraphInfo g;
  try {
    g = ReadOnnxGraphInfo(model_path);
  } catch (const InputError& e) {
    throw InputError("segmentation.model: " + std::string(e.what()));
  }
  // The declared input: one float 1 x 1 x H x W.
  if (g.inputs.size() != 1)
    throw InputError(where + "has " + std::to_string(g.inputs.size()) +
                     " graph inputs, must have one (the 1x1xHxW B-mode frame)");
  const OnnxTensorInfo& in = g.inputs.front();
  if (in.elem_type != 1)
    throw InputError(where + "input '" + in.name + "' has element type " + std::to_string(in.elem_type) +
                     ", must be float (1)");
  const std::vector<int64_t>& d = in.dims;
  if (d.size() != 4 || d[0] != 1 || d[1] != 1 || d[2] < 8 || d[3] < 8 || d[2] > 4096 || d[3] > 4096)
    throw InputError(where + "input '" + in.name + "' is " + ShapeText(d) +
                     ", must be 1x1xHxW with fixed H, W in [8, 4096] (one grayscale B-mode frame)");
  height_ = static_cast<int>(d[2]);
  width_ = static_cast<int>(d[3]);
  if (g.outputs.empty()) throw InputError(where + "has no graph output");

  // Load it through the plugin, then check what it really computes on one blank frame.
  std::string error;
  learned_plugin::Net* net = OpenPlugin()(model_path.c_str(), &error);
  if (!net) throw InputError(where + error);
  impl_->net.reset(net);
  const int shape[4] = {1, 1, height_, width_};
  impl_->blob.create(4, shape, CV_32F);
  impl_->blob.setTo(0);
  cv::Mat out;
  try {
    out = impl_->net->Forward(impl_->blob);
  } catch (const std::exception& e) {
    throw InputError(where + e.what());
  }
  std::vector<int64_t> got;
  for (int i = 0; i < out.dims; ++i) got.push_back(out.size[i]);
  if (out.dims != 4 || got[0] != 1 || got[1] != 1 || got[2] != height_ || got[3] != width_ || out.type() != CV_32F)
    throw InputError(where + "outputs " + ShapeText(got) + ", must be 1x1x" + std::to_string(height_) + "x" +
                     std::to_string(width_) + " (one probability per input pixel)");
}

LearnedSegmenter::~LearnedSegmenter() = default;

cv::Mat LearnedSegmenter::Probability(const cv::Mat& bmode) {
  BIFURC_CHECK(bmode.type() == CV_8UC1 && !bmode.empty());
  // The frame on the network's grid, scaled to [0, 1], written into the blob.
  cv::Mat plane(height_, width_, CV_32F, impl_->blob.ptr<float>());
  if (bmode.cols == width_ && bmode.rows == height_) {
    bmode.convertTo(plane, CV_32F, 1.0 / 255.0);
  } else {
    cv::Mat resized;
    cv::resize(bmode, resized, cv::Size(width_, height_), 0, 0, cv::INTER_AREA);
    resized.convertTo(plane, CV_32F, 1.0 / 255.0);
  }
  cv::Mat out;
  try {
    out = impl_->net->Forward(impl_->blob);
  } catch (const std::exception& e) {
    throw InputError("segmentation.model: " + path_ + ": " + e.what());
  }
  const cv::Mat prob(height_, width_, CV_32F, out.ptr<float>());
  cv::Mat result;
  if (bmode.cols == width_ && bmode.rows == height_) result = prob.clone();
  else cv::resize(prob, result, bmode.size(), 0, 0, cv::INTER_LINEAR);
  return result;
}

cv::Mat LearnedSegmenter::Segment(const cv::Mat& bmode) {
  cv::Mat mask;
  cv::threshold(Probability(bmode), mask, threshold_, 255, cv::THRESH_BINARY);
  mask.convertTo(mask, CV_8U);
  return mask;
}

}  // namespace bifurc
