#pragma once
/// @file
/// Shared by `bifurc scan` and `bifurc render`: the run summary. (The image grid of the recorded
/// sweep is ImageGridOf(scenario.probe), sim/calibration/wire_calibration_sim.h.)

#include <nlohmann/json.hpp>

#include "sim/calibration/wire_calibration_sim.h"
#include "sim/robot/scan_simulator.h"
#include "tools/runner/scenario.h"

namespace bifurc {

/// result.json of a scan: frame counts, timing, tracking and contact statistics.
nlohmann::json ScanStatsJson(const ScanResult& result);

}  // namespace bifurc
