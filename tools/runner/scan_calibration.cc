#include "tools/runner/scan_calibration.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <iomanip>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/pose.h"

namespace bifurc {

namespace {

using internal::kPi;

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const CalibrationConfig c = CalibrationConfig::FromPose(X);
  return {{"translation_mm", c.translation_mm}, {"rotation_wxyz", c.rotation_wxyz}};
}

nlohmann::json DeltaJson(const Eigen::Matrix<double, 7, 1>& d) {
  return {{"translation_mm", {d[0], d[1], d[2]}},
          {"rotation_deg", {d[3], d[4], d[5]}},
          {"pose_time_offset_ms", d[6]}};
}

// JSON has no infinity: large or non-finite standard deviations become null.
nlohmann::json Finite(double v) {
  return std::isfinite(v) && std::abs(v) < 1e12 ? nlohmann::json(v) : nlohmann::json();
}

struct Errors {
  double translation_mm = 0, rotation_deg = 0, offset_ms = 0, image_point_max_mm = 0;
};

Errors ErrorsOf(const WireCalibrationResult& r, const TrueCalibration& t) {
  Errors e;
  e.translation_mm = (r.X_PI.translation() - t.X_PI.translation()).norm() * 1e3;
  e.rotation_deg = RotationDistance(r.X_PI, t.X_PI) * 180 / kPi;
  e.offset_ms = (r.pose_time_offset_s - t.pose_time_offset_s) * 1e3;
  // Where the estimate puts image points against where they are: corners and centre.
  const double w = (r.image_width_px - 1) * r.pixel_spacing_mm[0] * 1e-3;
  const double h = (r.image_height_px - 1) * r.pixel_spacing_mm[1] * 1e-3;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(w, 0, 0), Eigen::Vector3d(0, h, 0),
        Eigen::Vector3d(w, h, 0), Eigen::Vector3d(w / 2, h / 2, 0)})
    e.image_point_max_mm = std::max(e.image_point_max_mm, (r.X_PI * p - t.X_PI * p).norm() * 1e3);
  return e;
}

std::string Num(double v, int precision = 3) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace

std::string ApplyScanCalibration(const Scenario& s, SweepHeader* header) {
  if (s.calibration.scan_calibration == ScanCalibration::kAssumed) return "";
  SweepCalibration c;
  std::string source;
  if (!s.calibration.estimate_file.empty()) {
    try {
      c = ReadSweepCalibration(s.calibration.estimate_file);
    } catch (const InputError& e) {
      throw InputError(std::string("calibration.estimate_file: ") + e.what());
    }
    source = s.calibration.estimate_file;
  } else {
    const WireCalibrationSim sim = SimulateWireCalibration(
        s.robot, s.scan, s.probe, s.ultrasound, s.calibration, s.seed, "calibration (simulated)");
    c = ToSweepCalibration(sim.result);
    source =
        "the scenario's simulated calibration (residual rms " + Num(sim.result.rms_mm) + " mm)";
  }
  header->X_PI = c.X_PI;
  header->pose_time_offset_s = c.pose_time_offset_s;
  return "sweep.yaml declares the estimated calibration from " + source;
}

SweepCalibration ToSweepCalibration(const WireCalibrationResult& r) {
  SweepCalibration c;
  c.X_PI = CalibrationConfig::FromPose(r.X_PI);
  c.pose_time_offset_s = r.pose_time_offset_s;
  return c;
}

nlohmann::json CalibrationReportJson(const WireCalibrationResult& r, const std::vector<Wire>& wires,
                                     const std::optional<TrueCalibration>& truth) {
  nlohmann::json j;
  j["command"] = "calibrate";
  j["ok"] = true;
  j["estimate"] = {{"X_PI", PoseJson(r.X_PI)},
                   {"pose_time_offset_s", r.pose_time_offset_s},
                   {"delta_from_prior", DeltaJson(r.delta)}};
  j["prior"] = {{"X_PI", PoseJson(r.X_PI_prior)},
                {"pose_time_offset_s", r.pose_time_offset_prior_s}};
  j["parameters_frame"] =
      "delta_from_prior: X_PI = X_PI_prior * (translation, rotation vector) in the prior image "
      "frame; pose_time_offset_s = prior + pose_time_offset_ms";
  std::vector<std::string> unobservable;
  for (const CalibrationParam& p : r.params) {
    j["parameters"].push_back({{"name", p.name},
                               {"unit", p.unit},
                               {"value", p.value},
                               {"std", Finite(p.std)},
                               {"observable", p.observable},
                               {"held_at_prior", p.held},
                               {"correlated_with", p.correlated_with}});
    if (!p.observable) unobservable.push_back(p.name);
  }
  j["all_observable"] = r.all_observable;
  j["unobservable"] = unobservable;
  nlohmann::json cov = nlohmann::json::array();
  for (int i = 0; i < kNumCalibrationParams; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < kNumCalibrationParams; ++k) row.push_back(Finite(r.covariance(i, k)));
    cov.push_back(row);
  }
  j["covariance"] = {
      {"order", CalibrationParamNames()}, {"units", CalibrationParamUnits()}, {"matrix", cov}};
  j["condition_number"] = Finite(r.condition_number);
  nlohmann::json per_wire = nlohmann::json::array();
  for (size_t w = 0; w < wires.size(); ++w)
    per_wire.push_back({{"name", wires[w].name},
                        {"observations", r.wire_observations[w]},
                        {"rms_mm", Finite(r.wire_rms_mm[w])}});
  j["residuals_mm"] = {{"rms", r.rms_mm}, {"max", r.max_mm}, {"per_wire", per_wire}};
  int used = 0;
  for (const auto& o : r.observations) used += o.used;
  j["counts"] = {{"frames_with_echoes", r.frames_with_echoes},
                 {"echoes", r.echoes},
                 {"observations", r.observations.size()},
                 {"observations_used", used},
                 {"rounds", r.rounds},
                 {"iterations", r.iterations}};
  j["solve_time_s"] = r.solve_time_s;
  if (truth) {
    const Errors e = ErrorsOf(r, *truth);
    Eigen::Matrix<double, 7, 1> true_delta = CalibrationDelta(r.X_PI_prior, truth->X_PI);
    true_delta[6] = (truth->pose_time_offset_s - r.pose_time_offset_prior_s) * 1e3;
    j["truth"] = {{"X_PI", PoseJson(truth->X_PI)},
                  {"pose_time_offset_s", truth->pose_time_offset_s},
                  {"delta_from_prior", DeltaJson(true_delta)},
                  {"source",
                   "scenario scan.faults: calibration_translation_mm, "
                   "calibration_rotation_deg, pose_delay_ms (offset = -delay)"}};
    std::vector<double> delta_error;
    for (int i = 0; i < kNumCalibrationParams; ++i)
      delta_error.push_back(r.delta[i] - true_delta[i]);
    j["error"] = {{"translation_mm", e.translation_mm},
                  {"rotation_deg", e.rotation_deg},
                  {"pose_time_offset_ms", e.offset_ms},
                  {"image_point_max_mm", e.image_point_max_mm},
                  {"delta_error", delta_error},
                  {"note",
                   "translation: |origin of I| difference in P; rotation: angle between "
                   "the rotations; image_point_max: corners and centre of the image"}};
  }
  return j;
}

std::string ObservationsCsv(const WireCalibrationResult& r, const std::vector<Wire>& wires,
                            const RecordedSweep& sweep) {
  std::ostringstream os;
  os << std::setprecision(10) << "frame,time_s,wire,name,u_px,v_px,residual_mm,used\n";
  for (const WireObservation& o : r.observations) {
    const SweepFrame& f = sweep.frames[o.frame_index];
    os << f.frame << "," << f.time_s << "," << o.wire << "," << wires[o.wire].name << "," << o.u_px
       << "," << o.v_px << "," << o.residual_mm << "," << (o.used ? 1 : 0) << "\n";
  }
  return os.str();
}

std::string CalibrationSummary(const WireCalibrationResult& r,
                               const std::optional<TrueCalibration>& truth) {
  int used = 0;
  for (const auto& o : r.observations) used += o.used;
  std::ostringstream os;
  os << r.frames_with_echoes << " frames with echoes, " << r.echoes << " echoes, " << used
     << " used; residual rms " << Num(r.rms_mm) << " mm (max " << Num(r.max_mm) << "); solved in "
     << Num(r.solve_time_s) << " s";
  if (truth) {
    const Errors e = ErrorsOf(r, *truth);
    os << "; error vs truth: X_PI " << Num(e.translation_mm) << " mm, " << Num(e.rotation_deg)
       << " deg (image points <= " << Num(e.image_point_max_mm) << " mm), time offset "
       << Num(e.offset_ms) << " ms";
  }
  return os.str();
}

std::vector<std::string> CalibrationWarnings(const WireCalibrationResult& r) {
  std::vector<std::string> out;
  for (const CalibrationParam& p : r.params) {
    if (p.observable) continue;
    std::string corr;
    for (const auto& c : p.correlated_with) corr += (corr.empty() ? "" : ", ") + c;
    out.push_back(p.name + " is not observable from this sweep (std " +
                  (std::isfinite(p.std) && p.std < 1e12 ? Num(p.std) + " " + p.unit : "unbounded") +
                  (corr.empty() ? "" : "; confounded with " + corr) +
                  "): held at its prior; the parameters confounded with it assume that prior "
                  "(add speed changes and tilts to the trajectory)");
  }
  return out;
}

}  // namespace bifurc
