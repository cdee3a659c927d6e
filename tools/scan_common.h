#pragma once
/// @file
/// Shared by `bifurc scan` and `bifurc render`: the image grid of the recorded sweep (from the
/// ultrasound probe section, so that the synthesizer and the poses agree) and the run summary.

#include <nlohmann/json.hpp>

#include "sim/robot/scan_simulator.h"
#include "tools/scenario.h"

namespace bifurc::cli {

/// sweep.yaml's image grid: probe.image_width_px x probe.image_height_px over
/// probe.aperture_width_mm x probe.depth_mm.
ScanImageConfig ImageGridOf(const Scenario& scenario);

/// result.json of a scan: frame counts, timing, tracking and contact statistics.
nlohmann::json ScanStatsJson(const ScanResult& result);

}  // namespace bifurc::cli
