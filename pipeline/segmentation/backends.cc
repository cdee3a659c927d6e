#include "pipeline/segmentation/backends.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>

#include "pipeline/core/check.h"
#include "pipeline/core/hash.h"
#include "pipeline/segmentation/learned_model.h"

namespace bifurc {

namespace {

std::vector<cv::Mat> ExactMasks(const SegmentationConfig& config, const SegmentationInput& in) {
  std::vector<cv::Mat> exact;
  exact.reserve(in.labels.size());
  for (const cv::Mat& l : in.labels) exact.push_back(ExactVesselMask(l, config.classes, in.artery_ids));
  return exact;
}

// A per-frame backend over the B-mode images: `segment_one` per frame, progress after each.
template <typename F>
SegmentationOutput PerFrame(const SegmentationInput& in, const OnFrame& on_frame, F segment_one) {
  SegmentationOutput out;
  out.masks.reserve(in.bmode.size());
  for (const cv::Mat& b : in.bmode) {
    out.masks.push_back(segment_one(b));
    if (on_frame) on_frame(out.masks.size(), in.bmode.size());
  }
  return out;
}

// The learned backend's model file as stage-key text: its bytes' hash (a retrained model in the
// same place is another segmentation); a missing file hashes as such and fails when loaded.
std::string ModelFileText(const SegmentationConfig& c) {
  const std::string path = ModelPathOf(c);
  std::ifstream in(path, std::ios::binary);
  if (!in) return "|model-missing:" + path;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "|model:" + HashHex(HashText(bytes));
}

std::vector<SegmentationBackend> MakeBackends() {
  std::vector<SegmentationBackend> list;
  {
    SegmentationBackend b;
    b.kind = SegmentationBackendKind::kOracle;
    b.name = "oracle";
    b.doc = "the exact labels as a binary mask";
    b.input = BackendInput::kLabels;
    b.segment = [](const SegmentationConfig& c, const SegmentationInput& in, const OnFrame&) {
      SegmentationOutput out;
      out.masks = ExactMasks(c, in);
      return out;
    };
    list.push_back(std::move(b));
  }
  {
    SegmentationBackend b;
    b.kind = SegmentationBackendKind::kDegraded;
    b.name = "degraded";
    b.doc = "the exact mask with the paper's kinds of error, calibrated to target_iou";
    b.input = BackendInput::kLabels;
    b.reads = {"target_iou", "degraded"};
    b.describe = [](const SegmentationConfig& c, const SegmentationOutput&, nlohmann::json* j) {
      (*j)["target_iou"] = c.target_iou;
    };
    b.segment = [](const SegmentationConfig& c, const SegmentationInput& in, const OnFrame&) {
      return SegmentDegraded(in, c);
    };
    list.push_back(std::move(b));
  }
  {
    SegmentationBackend b;
    b.kind = SegmentationBackendKind::kClassical;
    b.name = "classical";
    b.doc = "from the B-mode image alone: speckle reduction, dark regions, morphology, filters";
    b.input = BackendInput::kBmode;
    b.reads = {"classical"};
    b.segment = [](const SegmentationConfig& c, const SegmentationInput& in, const OnFrame& on_frame) {
      return PerFrame(in, on_frame,
                      [&](const cv::Mat& frame) { return ClassicalSegment(frame, c.classical, in.pixel_x_m, in.pixel_y_m); });
    };
    list.push_back(std::move(b));
  }
  {
    SegmentationBackend b;
    b.kind = SegmentationBackendKind::kLearned;
    b.name = "learned";
    b.doc = "from the B-mode image alone: an ONNX network (a U-Net) run by OpenCV DNN";
    b.input = BackendInput::kBmode;
    b.reads = {"model", "threshold"};
    // A model that does not load fails before anything is simulated (once per model file and
    // version of it in a process: a suite or sweep checks every run before the first).
    b.check = [](const SegmentationConfig& c) {
      static std::mutex mutex;
      static std::set<std::string> loaded;
      const std::string path = ModelPathOf(c);
      std::error_code ec;
      const auto size = std::filesystem::file_size(path, ec);
      const auto time = std::filesystem::last_write_time(path, ec);
      const std::string id = ec ? std::string() : path + "|" + std::to_string(size) + "|" +
                                                      std::to_string(time.time_since_epoch().count());
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!id.empty() && loaded.count(id)) return;
      }
      LearnedSegmenter(path, c.threshold);
      std::lock_guard<std::mutex> lock(mutex);
      if (!id.empty()) loaded.insert(id);
    };
    b.external_inputs = ModelFileText;
    b.describe = [](const SegmentationConfig& c, const SegmentationOutput&, nlohmann::json* j) {
      (*j)["model"] = ModelPathOf(c);
      (*j)["threshold"] = c.threshold;
    };
    b.segment = [](const SegmentationConfig& c, const SegmentationInput& in, const OnFrame& on_frame) {
      LearnedSegmenter net(ModelPathOf(c), c.threshold);
      return PerFrame(in, on_frame, [&](const cv::Mat& frame) { return net.Segment(frame); });
    };
    list.push_back(std::move(b));
  }
  return list;
}

}  // namespace

SegmentationOutput Segment(const SegmentationConfig& config, const SegmentationInput& in,
                           const std::function<void(size_t, size_t)>& on_frame) {
  const SegmentationBackend& backend = SegmentationBackendOf(config.backend);
  const bool needs_labels = backend.input == BackendInput::kLabels;
  if (needs_labels && in.labels.empty() && !in.bmode.empty())
    throw InputError("segmentation.backend: " + backend.name +
                     " needs exact labels, which this sweep does not have (use classical)");
  if (!needs_labels && in.bmode.empty() && !in.labels.empty())
    throw InputError("segmentation.backend: " + backend.name + " needs B-mode images, which this sweep does not have");
  return backend.segment(config, in, on_frame);
}

const std::vector<SegmentationBackend>& SegmentationBackends() {
  static const std::vector<SegmentationBackend> kList = MakeBackends();
  return kList;
}

const SegmentationBackend& SegmentationBackendOf(SegmentationBackendKind kind) {
  for (const SegmentationBackend& b : SegmentationBackends())
    if (b.kind == kind) return b;
  BIFURC_CHECK_MSG(false, "a segmentation backend without an entry in SegmentationBackends()");
}

const std::vector<std::pair<SegmentationBackendKind, const char*>>& EnumNames<SegmentationBackendKind>::Get() {
  static const std::vector<std::pair<SegmentationBackendKind, const char*>> kNames = [] {
    std::vector<std::pair<SegmentationBackendKind, const char*>> names;
    for (const SegmentationBackend& b : SegmentationBackends()) names.emplace_back(b.kind, b.name.c_str());
    return names;
  }();
  return kNames;
}

}  // namespace bifurc
