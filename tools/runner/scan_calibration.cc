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

nlohmann::json DeltaJson(const CalibrationVector& d) {
  return {{"translation_mm", {d[0], d[1], d[2]}},
          {"rotation_deg", {d[3], d[4], d[5]}},
          {"pose_time_offset_ms", d[kOffsetParam]},
          {"pixel_spacing_percent", {d[kSpacingXParam], d[kSpacingYParam]}},
          {"skew_deg", d[kSkewParam]}};
}

// JSON has no infinity: large or non-finite standard deviations become null.
nlohmann::json Finite(double v) {
  return std::isfinite(v) && std::abs(v) < 1e12 ? nlohmann::json(v) : nlohmann::json();
}

struct Errors {
  double translation_mm = 0, rotation_deg = 0, offset_ms = 0, image_point_max_mm = 0, image_point_mean_mm = 0;
  double spacing_x_percent = 0, spacing_y_percent = 0, skew_deg = 0;
};

// The true image plane: the truth's X_PI with its spacing and skew, or the estimate's spacing
// when the truth is the sweep's own.
ImagePlane TruePlane(const WireCalibrationResult& r, const TrueCalibration& t) {
  ImagePlane p;
  p.X_PI = t.X_PI;
  p.pixel_spacing_mm = t.pixel_spacing_mm[0] > 0 ? t.pixel_spacing_mm : r.prior_plane.pixel_spacing_mm;
  p.skew_deg = t.pixel_spacing_mm[0] > 0 ? t.skew_deg : 0;
  return p;
}

Errors ErrorsOf(const WireCalibrationResult& r, const TrueCalibration& t) {
  Errors e;
  e.translation_mm = (r.X_PI.translation() - t.X_PI.translation()).norm() * 1e3;
  e.rotation_deg = RotationDistance(r.X_PI, t.X_PI) * 180 / kPi;
  e.offset_ms = (r.pose_time_offset_s - t.pose_time_offset_s) * 1e3;
  const ImagePlane truth = TruePlane(r, t);
  e.spacing_x_percent = (r.plane.pixel_spacing_mm[0] / truth.pixel_spacing_mm[0] - 1) * 1e2;
  e.spacing_y_percent = (r.plane.pixel_spacing_mm[1] / truth.pixel_spacing_mm[1] - 1) * 1e2;
  e.skew_deg = r.plane.skew_deg - truth.skew_deg;
  // Where the estimate puts image points against where they are: corners and centre.
  e.image_point_max_mm = ImagePointDistanceMm(r.plane, truth, r.image_width_px, r.image_height_px);
  e.image_point_mean_mm = ImagePointMeanDistanceMm(r.plane, truth, r.image_width_px, r.image_height_px);
  return e;
}

nlohmann::json MatrixJson(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2), m(i, 3)});
  return rows;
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
  if (c.pixel_spacing_mm[0] > 0) header->pixel_spacing_mm = c.pixel_spacing_mm;
  return "sweep.yaml declares the estimated calibration from " + source;
}

SweepCalibration ToSweepCalibration(const WireCalibrationResult& r) {
  SweepCalibration c;
  c.X_PI = CalibrationConfig::FromPose(r.X_PI);
  c.pose_time_offset_s = r.pose_time_offset_s;
  c.pixel_spacing_mm = r.plane.pixel_spacing_mm;
  return c;
}

nlohmann::json CalibrationErrorsJson(const CalibrationErrors& e) {
  nlohmann::json wires = nlohmann::json::array();
  for (const WireReprojection2d& w : e.per_wire_2d)
    wires.push_back({{"name", w.name}, {"count", w.count}, {"mean_px", w.mean_px}, {"std_px", w.std_px}});
  return {{"frames", e.frames},
          {"labelled_frames", e.labelled_frames},
          {"reprojection_3d_mm",
           {{"mean", e.reprojection_3d_mean_mm},
            {"std", e.reprojection_3d_std_mm},
            {"max", e.reprojection_3d_max_mm},
            {"points", e.reprojection_3d_points},
            {"definition",
             "PLUS's 3D reprojection error: middle wire's echo lifted by the calibration vs its N-wire crossing from "
             "the three echoes' ratio; mean and std of the smallest 95 %"}}},
          {"point_to_wire_mm",
           {{"mean", e.point_to_wire_mean_mm},
            {"rms", e.point_to_wire_rms_mm},
            {"points", e.point_to_wire_points},
            {"definition", "every labelled echo lifted into the phantom frame, distance to its wire's line"}}},
          {"reprojection_2d_px",
           {{"per_wire", wires},
            {"definition", "PLUS's 2D reprojection error: echo pixel minus the wire's crossing of the image plane"}}}};
}

nlohmann::json CalibrationReportJson(const WireCalibrationResult& r, const std::vector<Wire>& wires,
                                     const std::optional<TrueCalibration>& truth) {
  nlohmann::json j;
  j["command"] = "calibrate";
  j["ok"] = true;
  j["estimate"] = {{"X_PI", PoseJson(r.X_PI)},
                   {"pose_time_offset_s", r.pose_time_offset_s},
                   {"pixel_spacing_mm", r.plane.pixel_spacing_mm},
                   {"skew_deg", r.plane.skew_deg},
                   {"image_to_probe_mm", MatrixJson(r.plane.ToPlusMatrix())},
                   {"delta_from_prior", DeltaJson(r.delta)}};
  j["prior"] = {{"X_PI", PoseJson(r.X_PI_prior)},
                {"pose_time_offset_s", r.pose_time_offset_prior_s},
                {"pixel_spacing_mm", r.prior_plane.pixel_spacing_mm},
                {"skew_deg", r.prior_plane.skew_deg},
                {"source", r.start.kind == "n_wire" ? "N-wire closed form" : "the sweep's calibration"}};
  j["solved"] = {{"pixel_spacing", r.spacing_solved}, {"skew", r.skew_solved}};
  if (r.start.kind == "n_wire") {
    const NWireStart& n = r.start.n_wire;
    j["start"] = {{"kind", "n_wire"},
                  {"frames", n.frames},
                  {"middle_points", n.points},
                  {"outliers", n.outliers},
                  {"rms_mm", n.rms_mm},
                  {"next_best_labelling_rms_mm", Finite(n.next_best_rms_mm)},
                  {"shallow_pattern_last", n.shallow_pattern_last},
                  {"image_to_probe_mm", MatrixJson(n.image_to_probe_mm)}};
  } else {
    j["start"] = {{"kind", "prior"}};
  }
  j["parameters_frame"] =
      "delta_from_prior: X_PI = X_PI_prior * (translation, rotation vector) in the prior image "
      "frame; pose_time_offset_s = prior + pose_time_offset_ms; pixel spacing = prior * (1 + percent / 100); "
      "skew = prior + skew_deg (image axes at 90 - skew deg); image_to_probe_mm: PLUS's ImageToProbe (pixels -> mm)";
  nlohmann::json held = nlohmann::json::array();
  for (const HeldConfounding& h : r.held_confounding) {
    nlohmann::json moved = nlohmann::json::array();
    for (const auto& m : h.moved)
      moved.push_back({{"name", m.name},
                       {"unit", m.unit},
                       {"shift_if_freed", Finite(m.shift)},
                       {"std_if_freed", Finite(m.std)},
                       {"significant", m.significant},
                       {"correlated_most_with", m.against},
                       {"per_unit", Finite(m.per_unit)},
                       {"correlation", Finite(m.correlation)}});
    nlohmann::json members = nlohmann::json::array();
    for (size_t i = 0; i < h.names.size(); ++i)
      members.push_back({{"name", h.names[i]},
                         {"unit", h.units[i]},
                         {"preferred_if_freed", Finite(h.preferred[i])},
                         {"std_if_freed", Finite(h.std[i])}});
    held.push_back({{"parameters", members}, {"significant", h.significant}, {"moves", moved}});
  }
  j["held_parameters"] = held;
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
    CalibrationVector true_delta = CalibrationDelta(r.X_PI_prior, truth->X_PI);
    true_delta[kOffsetParam] = (truth->pose_time_offset_s - r.pose_time_offset_prior_s) * 1e3;
    const ImagePlane true_plane = TruePlane(r, *truth);
    true_delta[kSpacingXParam] = (true_plane.pixel_spacing_mm[0] / r.prior_plane.pixel_spacing_mm[0] - 1) * 1e2;
    true_delta[kSpacingYParam] = (true_plane.pixel_spacing_mm[1] / r.prior_plane.pixel_spacing_mm[1] - 1) * 1e2;
    true_delta[kSkewParam] = true_plane.skew_deg - r.prior_plane.skew_deg;
    j["truth"] = {{"X_PI", PoseJson(truth->X_PI)},
                  {"pose_time_offset_s", truth->pose_time_offset_s},
                  {"pixel_spacing_mm", true_plane.pixel_spacing_mm},
                  {"skew_deg", true_plane.skew_deg},
                  {"image_to_probe_mm", MatrixJson(true_plane.ToPlusMatrix())},
                  {"delta_from_prior", DeltaJson(true_delta)},
                  {"source", truth->source}};
    std::vector<double> delta_error;
    for (int i = 0; i < kNumCalibrationParams; ++i)
      delta_error.push_back(r.delta[i] - true_delta[i]);
    j["error"] = {{"translation_mm", e.translation_mm},
                  {"rotation_deg", e.rotation_deg},
                  {"pose_time_offset_ms", e.offset_ms},
                  {"pixel_spacing_percent", {e.spacing_x_percent, e.spacing_y_percent}},
                  {"skew_deg", e.skew_deg},
                  {"image_point_max_mm", e.image_point_max_mm},
                  {"image_point_mean_mm", e.image_point_mean_mm},
                  {"delta_error", delta_error},
                  {"note",
                   "translation: |origin of I| difference in P; rotation: angle between "
                   "the rotations; image_point_max / mean: corners and centre of the image"}};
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
  if (r.start.kind == "n_wire")
    os << "; started from the N-wire closed form (" << r.start.n_wire.frames << " images, rms "
       << Num(r.start.n_wire.rms_mm) << " mm)";
  if (r.spacing_solved)
    os << "; pixel spacing " << Num(r.plane.pixel_spacing_mm[0], 5) << " x " << Num(r.plane.pixel_spacing_mm[1], 5) << " mm";
  if (r.skew_solved) os << ", skew " << Num(r.plane.skew_deg) << " deg";
  if (truth) {
    const Errors e = ErrorsOf(r, *truth);
    os << "; error vs truth: X_PI " << Num(e.translation_mm) << " mm, " << Num(e.rotation_deg)
       << " deg (image points <= " << Num(e.image_point_max_mm) << " mm), time offset "
       << Num(e.offset_ms) << " ms";
    if (truth->pixel_spacing_mm[0] > 0)
      os << ", spacing " << Num(e.spacing_x_percent) << " % / " << Num(e.spacing_y_percent) << " %, skew "
         << Num(e.skew_deg) << " deg";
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
                  (r.start.kind == "n_wire" ? "): held at its start (the N-wire closed form's; the time offset: the sweep's); the parameters confounded with it assume that value "
                                              : "): held at its prior; the parameters confounded with it assume that prior ") +
                  std::string("(add speed changes and tilts to the trajectory)"));
  }
  // Held spacings (or skew) and the parameters they drag: what a wrong held value costs.
  for (const HeldConfounding& h : r.held_confounding) {
    if (!h.significant) continue;
    std::string held;
    for (size_t i = 0; i < h.names.size(); ++i)
      held += (held.empty() ? "" : ", ") + h.names[i] + " by " + Num(h.preferred[i]) + " " + h.units[i] + " (std " +
              Num(h.std[i]) + ")";
    std::string moved;
    for (const auto& m : h.moved) {
      if (!m.significant && std::abs(m.correlation) < 0.7) continue;
      moved += (moved.empty() ? "" : "; ") + m.name + " by " + Num(m.shift) + " " + m.unit + " (std " + Num(m.std) +
               (m.against.empty() ? "" : "; " + Num(m.per_unit) + " " + m.unit + " per " + m.against + " unit, correlation " +
                                             Num(m.correlation, 2)) +
               ")";
    }
    const bool skew = h.names.size() == 1 && h.names[0] == "skew";
    out.push_back(std::string(skew ? "skew" : "pixel spacing") + " held: freed, the data would move " + held +
                  (moved.empty() ? "" : ", and with it " + moved) + " (solve it: --set calibration.estimator.solver." +
                  (skew ? "skew" : "pixel_spacing") + "=solve)");
  }
  return out;
}

}  // namespace bifurc
