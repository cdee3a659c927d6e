#pragma once
/// @file
/// The needle's files (docs/file-formats.md, "needle/"; docs/needle.md): the needle frames a run
/// kept (`bifurc run --save needle`) as images, exact labels and the true tip per frame, and
/// what the run page's needle section shows (report_data/needle.json).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/runner/runner.h"

namespace bifurc::report {

/// Writes DIR/needle/: images/NNNNN.png (8-bit B-mode), labels/NNNNN.png (16-bit exact labels,
/// the needle kNeedleLabel), tips.csv (per frame: advance, true tip in W, its pixel and elevation
/// in the image, in_plane, the needle's pixel count) and needle.json (the image pose, grid and
/// files). Returns result.json's `needle.frames` (null, and nothing written, when the run kept
/// no needle frames).
/// @throws InputError naming the file when one cannot be written.
nlohmann::json WriteNeedleFrames(const std::string& dir, const RunResult& result);

/// Writes report_data/needle.json and report_data/needle/*.jpg under `data`: the site image
/// with the true lumens' and the segmentation's outlines, and the needle frames (when kept)
/// with the needle's outline and the true tip. Without a needle stage, removes them.
void WriteNeedleViewerData(const std::filesystem::path& data, const RunResult& result, int jpeg_quality);

}  // namespace bifurc::report
