#pragma once
/// @file
/// The needle's files (docs/outputs.md, "needle/"; docs/needle.md): the needle frames a run
/// kept (`bifurc run --save needle`) as images, exact labels and the true tip per frame. What
/// the run page's needle section shows (report_data/needle.json) is declared with the other
/// viewer data (viewer_data.h, WriteNeedleViewerData) and written in needle_files.cc.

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


}  // namespace bifurc::report
