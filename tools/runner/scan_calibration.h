#pragma once
/// @file
/// The calibration a scenario's anatomy scans declare in sweep.yaml
/// (calibration.scan_calibration, docs/calibration.md#using-an-estimate), shared by
/// `bifurc scan` and the runner's robot poses, and the calibration report of `bifurc calibrate`.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "pipeline/calibration/calibration_file.h"
#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/recorded_sweep.h"
#include "sim/calibration/wire_calibration_sim.h"
#include "tools/runner/scenario.h"

namespace bifurc {

/// Sets header.X_PI and header.pose_time_offset_s as calibration.scan_calibration says:
/// `assumed` leaves them (the CAD X_PI, offset 0); `estimated` takes them from
/// calibration.estimate_file, or, when it is empty, from simulating and solving the scenario's
/// calibration first (as `bifurc calibrate SCENARIO`). Returns a one-line note for the log
/// (empty for `assumed`).
/// @throws InputError naming calibration.estimate_file for a missing or bad file.
std::string ApplyScanCalibration(const Scenario& scenario, SweepHeader* header);

/// The calibration report (result.json of bifurc calibrate): estimate, parameters with their
/// standard deviations and observability, covariance, residuals, counts; with `truth`, the
/// true values and the estimate's error.
nlohmann::json CalibrationReportJson(const WireCalibrationResult& r, const std::vector<Wire>& wires,
                                     const std::optional<TrueCalibration>& truth);

/// observations.csv: frame, time, wire, pixel, residual, used.
std::string ObservationsCsv(const WireCalibrationResult& r, const std::vector<Wire>& wires,
                            const RecordedSweep& sweep);

/// The estimate as calibration.yaml.
SweepCalibration ToSweepCalibration(const WireCalibrationResult& r);

/// The one-line summary and, per unobservable parameter, a warning line (for stdout/stderr).
std::string CalibrationSummary(const WireCalibrationResult& r,
                               const std::optional<TrueCalibration>& truth);
std::vector<std::string> CalibrationWarnings(const WireCalibrationResult& r);

}  // namespace bifurc
