#pragma once
/// @file
/// The segmentation backends, declared once (the shape of the metric registry,
/// pipeline/scoring/metrics.h): each entry is a backend's YAML name, what it reads of a scan,
/// the `segmentation.*` keys it reads, the checks it needs before anything is simulated, what
/// it reads outside the scenario (a model file) for the stage cache, what it adds to
/// result.json, and the function that segments. `segmentation.backend`'s allowed names, the
/// dispatch in Segment(), the runner's stage key and checks, and the reports read this list.
/// Adding a backend: docs/contributing.md.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/segmentation/segmentation.h"

namespace bifurc {

/// What a backend segments from.
enum class BackendInput {
  kLabels,  ///< the exact labels (simulated scans only): oracle, degraded
  kBmode,   ///< the B-mode images (simulated or recorded): classical, learned
};

/// Called after each frame of a per-frame backend (progress lines); may be empty.
using OnFrame = std::function<void(size_t done, size_t total)>;

struct SegmentationBackend {
  SegmentationBackendKind kind;
  std::string name;  ///< the `segmentation.backend` value
  std::string doc;   ///< one line: what it is
  BackendInput input = BackendInput::kLabels;
  /// The keys of the `segmentation` section it reads besides `backend` and `classes` (which
  /// every run reads: the quality is measured against the exact masks of `classes`), as paths
  /// relative to the section: the segmentation stage's cache key reads exactly these
  /// (tools/runner/stage_declarations.cc).
  std::vector<std::string> reads;
  /// Checks that need more than the config's own validation (a model that loads with the
  /// right shapes); throws InputError naming the key and value. May be empty.
  std::function<void(const SegmentationConfig&)> check;
  /// What it reads outside the scenario, as text for the stage key (the model file's bytes, as
  /// a hash): a retrained model in the same place is another segmentation. May be empty.
  std::function<std::string(const SegmentationConfig&)> external_inputs;
  /// Fields it adds to result.json `segmentation` (a model path, a chosen strength). May be empty.
  std::function<void(const SegmentationConfig&, const SegmentationOutput&, nlohmann::json*)> describe;
  /// The masks of a scan (one CV_8UC1 0/255 per frame); `input` has what `input` above says.
  std::function<SegmentationOutput(const SegmentationConfig&, const SegmentationInput&, const OnFrame&)> segment;
};

/// Every backend, in the order `bifurc keys` lists them.
const std::vector<SegmentationBackend>& SegmentationBackends();

/// The entry of `kind` (every kind has one: a test checks it).
const SegmentationBackend& SegmentationBackendOf(SegmentationBackendKind kind);

}  // namespace bifurc
