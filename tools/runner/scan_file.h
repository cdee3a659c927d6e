#pragma once
/// @file
/// A simulated scan on disk (the runner's disk cache, `bifurc sweep --cache DIR`): the pose and
/// frame stages of one scan, exactly (doubles round-trip, images as raw bytes), keyed by their
/// stage keys, with a checksum. A file that is missing, of another key, truncated or corrupt is
/// not loaded (the scan is simulated again and the file rewritten), so a cache can never serve a
/// wrong scan.

#include <cstdint>
#include <string>

#include "tools/runner/stages.h"

namespace bifurc {

/// The ground truth in L as JSON that round-trips exactly (doubles keep every bit): the form
/// the scan files and the anatomy cache (anatomy_cache.h) store. TruthFromJson throws
/// nlohmann::json's exceptions on a missing key or a wrong type.
nlohmann::json TruthToJson(const GroundTruth& truth_L);
GroundTruth TruthFromJson(const nlohmann::json& truth_json);

/// Writes `poses` and `frames` to `path` atomically (a temporary file and a rename). Frames with
/// envelopes or native images are not cached (nothing is written).
void SaveScanFile(const std::string& path, const PoseStage& poses, const FrameStage& frames);

/// Loads `path` if it holds the scan of these keys intact; false otherwise.
bool LoadScanFile(const std::string& path, uint64_t poses_key, uint64_t frames_key, PoseStage* poses,
                  FrameStage* frames);

}  // namespace bifurc
