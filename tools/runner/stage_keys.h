#pragma once
/// @file
/// What each cached stage of a run reads, declared once, and the stage keys computed from the
/// declarations (Drake's cache entries name their prerequisites). A stage's key is a hash of
/// its name and version, the keys of the stages it reads, and the resolved values of exactly
/// the scenario keys it declares (plus the few values it reads from elsewhere: a model file's
/// bytes, the part of the anatomy the scan can image, run options that change its output). A
/// scenario key that a stage reads is therefore cached correctly by being declared here, and a
/// key it does not declare never recomputes it. The test StageKeys.* (tests/tools/runner/)
/// changes every key of `bifurc keys` one at a time and checks, by recomputing every stage from
/// scratch, that a stage whose key stayed the same produced the same output.
///
/// Adding a stage or a key a stage reads: docs/contributing.md.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/runner/scenario.h"

namespace bifurc {

struct RunOptions;  // runner.h

/// The stages a run caches (StageCache), in the order a run computes them.
enum class Stage {
  kAnatomy,       ///< drawn anatomy, meshed phantom, acoustic scene, truth (AnatomyStage)
  kPoses,         ///< the sweep's probe poses (PoseStage)
  kFrames,        ///< B-mode images and exact labels (FrameStage)
  kSegmentation,  ///< the backend's masks and their quality (SegmentationStage)
  kErosion,       ///< every frame's erosion tree (ErosionStage)
  kDetection,     ///< every frame's detections (DetectionStage)
};
constexpr int kNumStages = 6;

/// A scenario key or section a stage reads, when a condition on the scenario holds.
struct StageRead {
  std::string path;                           ///< dotted key or section of the scenario ("seed", "phantom")
  std::function<bool(const Scenario&)> when;  ///< null: always. Must depend only on keys the stage reads.
};

/// A value a stage reads that is not a scenario key as written: computed from keys (the y range
/// of the anatomy the scan can image) or read elsewhere (a model file's bytes, a run option).
struct StageValue {
  std::string name;
  /// The scenario keys or sections it is computed from (for StagesThatMayRead; the value's own
  /// text decides the key).
  std::vector<std::string> from;
  std::function<std::string(const Scenario&, const RunOptions&)> text;  ///< "" leaves it out
};

/// One stage: its name (as in result.json's stage keys), version, the stages it reads, and
/// the scenario keys and values it reads.
struct StageDeclaration {
  Stage stage;
  std::string name;
  /// Bump when the stage's code changes what it produces, so that caches on disk (the anatomy
  /// cache, `bifurc sweep --cache`) never serve a stale output.
  std::string version;
  std::vector<Stage> after;  ///< the stages whose outputs it reads (their keys enter its key)
  std::vector<StageRead> reads;
  std::vector<StageValue> values;
};

/// Every cached stage, in run order (a stage comes after the stages it reads).
const std::vector<StageDeclaration>& StageDeclarations();
const StageDeclaration& DeclarationOf(Stage stage);

/// The key of every cached stage of a scenario.
struct StageKeys {
  std::array<uint64_t, kNumStages> of{};
  uint64_t operator[](Stage s) const { return of[static_cast<int>(s)]; }
  uint64_t& operator[](Stage s) { return of[static_cast<int>(s)]; }
  bool operator==(const StageKeys& o) const { return of == o.of; }
  bool operator!=(const StageKeys& o) const { return of != o.of; }
};

/// The stage keys of a scenario (what each stage's output depends on), for a run with these
/// options (default options without).
StageKeys KeysOf(const Scenario& scenario, const RunOptions& options);
StageKeys KeysOf(const Scenario& scenario);

/// The same for the stages from `first` on, over `base` for the stages before it: a caller that
/// changed only keys no earlier stage reads (StagesThatMayRead) reuses their keys.
StageKeys KeysFrom(const Scenario& scenario, const RunOptions& options, const StageKeys& base, Stage first);

/// The key of one stage over the keys of the stages it reads (`upstream`; only those are used).
uint64_t KeyOf(Stage stage, const Scenario& scenario, const RunOptions& options, const StageKeys& upstream);

/// The text a stage's key hashes (for tests and `bifurc`'s debugging): its version, name, the
/// keys of the stages it reads and the values it reads.
std::string StageKeyText(const StageDeclaration& d, const Scenario& scenario, const RunOptions& options,
                         const StageKeys& upstream);

/// The stages that read `path` (a key or a section) directly, in some scenario: a declared
/// read at, above or below it, whatever its condition, or a value computed from it. The stages
/// after them read it through their keys.
std::vector<Stage> StagesThatMayRead(const std::string& path);

}  // namespace bifurc
