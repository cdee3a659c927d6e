#include "pipeline/calibration/wire_calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include "pipeline/core/image_io.h"
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>

#include "pipeline/calibration/pose_spline.h"
#include "pipeline/core/check.h"
#include "pipeline/method/hungarian.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace {

using Vec7 = CalibrationVector;  // every parameter (the name predates spacing and skew)
using Mat7 = CalibrationMatrix;
using internal::kDeg;
using internal::kPi;
constexpr int kOffset = kOffsetParam;

Eigen::Matrix3d ExpRot(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// A pose in millimetres (the solver's length unit: residuals and parameters are O(1)).
Eigen::Isometry3d ToMm(const Eigen::Isometry3d& X_m) {
  Eigen::Isometry3d X = X_m;
  X.translation() *= 1e3;
  return X;
}

// Where a wire (end points a, b; same length unit as X_WI and `px_per_unit`, the inverse of the
// in-plane pixel map) crosses the plane z_I = 0; with `segment`, only between its end points.
bool Crossing(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Isometry3d& X_WI,
              const Eigen::Matrix2d& px_per_unit, Eigen::Vector2d* uv, bool segment = true) {
  const Eigen::Isometry3d X_IW = X_WI.inverse();
  const Eigen::Vector3d a_I = X_IW * a, b_I = X_IW * b;
  const Eigen::Vector3d d_I = b_I - a_I;
  const double len = d_I.norm();
  // Within about 3 degrees of the plane a wire is a line in the image, not a point.
  if (std::abs(d_I.z()) < 0.05 * len) return false;
  const double s = -a_I.z() / d_I.z();
  if (segment && (s < 0 || s > 1)) return false;
  const Eigen::Vector3d q = a_I + s * d_I;
  *uv = px_per_unit * Eigen::Vector2d(q.x(), q.y());
  return true;
}

// The wires in mm with two unit vectors spanning the plane normal to each.
struct WireMm {
  Eigen::Vector3d a, b, e1, e2;
};

std::vector<WireMm> WiresMm(const std::vector<Wire>& wires) {
  std::vector<WireMm> out;
  for (const Wire& w : wires) {
    WireMm x;
    x.a = w.a_W * 1e3;
    x.b = w.b_W * 1e3;
    const Eigen::Vector3d d = (x.b - x.a).normalized();
    const Eigen::Vector3d helper =
        std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x.e1 = d.cross(helper).normalized();
    x.e2 = d.cross(x.e1);
    out.push_back(x);
  }
  return out;
}

// The least-squares problem: observations sorted by frame.
struct Problem {
  const WireCalibrationInput* in = nullptr;
  const PoseSpline* spline = nullptr;  // mm
  std::vector<WireMm> wires;
  Eigen::Isometry3d X_PI0;  // mm
  ImagePlane plane0;        // the prior's spacing and skew
  // Pose noise against the rest (variance ratio) for the residual weights; 0: unweighted.
  double pose_noise_ratio = 0;

  // The weight of frame `frame`'s residuals at d: 1 at a sample, more between samples, where
  // the interpolated pose carries less of the pose noise.
  double FrameWeight(const Vec7& d, int frame) const {
    if (pose_noise_ratio == 0) return 1;
    const double t = in->times_s[frame] + in->pose_time_offset_prior_s + d[kOffset] * 1e-3;
    return std::sqrt((1 + pose_noise_ratio) / (1 + pose_noise_ratio * spline->NoiseGain(t)));
  }

  Eigen::Isometry3d ImagePose(const Vec7& d, int frame) const {
    Eigen::Isometry3d X_err = Eigen::Isometry3d::Identity();
    X_err.linear() = ExpRot(d.segment<3>(3) * kDeg);
    X_err.translation() = d.head<3>();
    const double t = in->times_s[frame] + in->pose_time_offset_prior_s + d[kOffset] * 1e-3;
    return spline->At(t) * X_PI0 * X_err;
  }

  // Pixels -> mm in the image plane at d.
  Eigen::Matrix2d PixelMatrix(const Vec7& d) const {
    ImagePlane q = plane0;
    q.pixel_spacing_mm = {plane0.pixel_spacing_mm[0] * (1 + d[kSpacingXParam] * 1e-2),
                          plane0.pixel_spacing_mm[1] * (1 + d[kSpacingYParam] * 1e-2)};
    q.skew_deg = plane0.skew_deg + d[kSkewParam];
    return q.PixelToPlaneMm();
  }

  // Residuals (2 per observation, mm) of `obs` for parameters d; `weighted`: as the least
  // squares sees them (FrameWeight).
  void Residuals(const Vec7& d, const std::vector<const WireObservation*>& obs,
                 Eigen::VectorXd* f, bool weighted = true) const {
    const Eigen::Matrix2d M = PixelMatrix(d);
    int frame = -1;
    Eigen::Isometry3d X_WI;
    double weight = 1;
    for (size_t i = 0; i < obs.size(); ++i) {
      const WireObservation& o = *obs[i];
      if (o.frame_index != frame) {
        frame = o.frame_index;
        X_WI = ImagePose(d, frame);
        weight = weighted ? FrameWeight(d, frame) : 1;
      }
      const WireMm& w = wires[o.wire];
      const Eigen::Vector2d q = M * Eigen::Vector2d(o.u_px, o.v_px);
      const Eigen::Vector3d r = X_WI * Eigen::Vector3d(q.x(), q.y(), 0) - w.a;
      (*f)[2 * i] = weight * w.e1.dot(r);
      (*f)[2 * i + 1] = weight * w.e2.dot(r);
    }
  }
};

// The functor over the free parameters (the others fixed at `base`).
// With `prior_weight` (per parameter, mm per unit) it appends one residual
// prior_weight[i] * x_i per free parameter: a weak prior at the prior calibration (delta 0)
// that keeps directions the data cannot see bounded while solving.
struct Functor : Eigen::DenseFunctor<double> {
  Functor(const Problem* p, std::vector<int> free, const Vec7& base,
          std::vector<const WireObservation*> obs, const Vec7& prior_weight = Vec7::Zero())
      : Eigen::DenseFunctor<double>(
            static_cast<int>(free.size()),
            static_cast<int>(2 * obs.size() + (prior_weight.any() ? free.size() : 0))),
        problem(p),
        free_(std::move(free)),
        base_(base),
        obs_(std::move(obs)),
        prior_weight_(prior_weight) {}

  Vec7 Full(const InputType& x) const {
    Vec7 d = base_;
    for (size_t i = 0; i < free_.size(); ++i) d[free_[i]] = x[i];
    return d;
  }
  int operator()(const InputType& x, ValueType& f) const {
    problem->Residuals(Full(x), obs_, &f);
    if (prior_weight_.any())
      for (size_t i = 0; i < free_.size(); ++i)
        f[2 * obs_.size() + i] = prior_weight_[free_[i]] * x[i];
    return 0;
  }

  const Problem* problem;
  std::vector<int> free_;
  Vec7 base_;
  std::vector<const WireObservation*> obs_;
  Vec7 prior_weight_;
};
using NumericFunctor = Eigen::NumericalDiff<Functor, Eigen::Central>;
constexpr double kDiffEpsfcn = 1e-10;  // central differences with steps ~1e-5 * |x|

std::vector<const WireObservation*> Used(const std::vector<WireObservation>& obs) {
  std::vector<const WireObservation*> out;
  for (const auto& o : obs)
    if (o.used) out.push_back(&o);
  return out;
}

// Solves for the free parameters from d; returns the iterations.
int Solve(const Problem& p, const std::vector<int>& free, const std::vector<WireObservation>& obs,
          int max_fev, const Vec7& prior_weight, Vec7* d) {
  if (free.empty()) return 0;
  NumericFunctor f(Functor(&p, free, *d, Used(obs), prior_weight), kDiffEpsfcn);
  Eigen::LevenbergMarquardt<NumericFunctor> lm(f);
  lm.setMaxfev(max_fev);
  lm.setXtol(1e-12);
  lm.setFtol(1e-12);
  Eigen::VectorXd x(free.size());
  for (size_t i = 0; i < free.size(); ++i) x[i] = (*d)[free[i]];
  lm.minimize(x);
  for (size_t i = 0; i < free.size(); ++i) (*d)[free[i]] = x[i];
  return static_cast<int>(lm.iterations());
}

// Distance (mm) of every observation to its wire at d.
void UpdateResiduals(const Problem& p, const Vec7& d, std::vector<WireObservation>* obs) {
  std::vector<const WireObservation*> all;
  for (const auto& o : *obs) all.push_back(&o);
  Eigen::VectorXd f(2 * all.size());
  p.Residuals(d, all, &f, /*weighted=*/false);
  for (size_t i = 0; i < obs->size(); ++i)
    (*obs)[i].residual_mm = std::hypot(f[2 * i], f[2 * i + 1]);
}

double Rms(const std::vector<WireObservation>& obs) {
  double s = 0;
  int n = 0;
  for (const auto& o : obs)
    if (o.used) s += o.residual_mm * o.residual_mm, ++n;
  return n ? std::sqrt(s / n) : 0;
}

// Predicted crossings of every wire in frame k at d (pixel coordinates; false if not visible).
std::vector<std::pair<int, Eigen::Vector2d>> Predict(const Problem& p, const Vec7& d, int k) {
  std::vector<std::pair<int, Eigen::Vector2d>> out;
  const Eigen::Isometry3d X_WI = p.ImagePose(d, k);
  const Eigen::Matrix2d inverse = p.PixelMatrix(d).inverse();
  const double margin = 10;  // px beyond the image edge
  for (size_t w = 0; w < p.wires.size(); ++w) {
    Eigen::Vector2d uv;
    if (!Crossing(p.wires[w].a, p.wires[w].b, X_WI, inverse, &uv)) continue;
    if (uv.x() < -margin || uv.y() < -margin || uv.x() > p.in->image_width_px + margin ||
        uv.y() > p.in->image_height_px + margin)
      continue;
    out.emplace_back(static_cast<int>(w), uv);
  }
  return out;
}

// Frames whose pose time lies inside the recorded span at d.
bool PoseTimeInside(const Problem& p, const Vec7& d, int k) {
  const double t = p.in->times_s[k] + p.in->pose_time_offset_prior_s + d[kOffset] * 1e-3;
  return t >= p.spline->start_s() && t <= p.spline->end_s();
}

// The common in-image shift (mm) of echoes against their predictions: the densest cell of
// all echo-minus-prediction vectors within `range` (0.25 mm cells, summed over 1 mm).
Eigen::Vector2d VoteShift(const Problem& p, const Vec7& d,
                          const std::vector<std::vector<WireEcho>>& echoes, double range) {
  const double cell = 0.25;
  const int n = static_cast<int>(std::ceil(range / cell));
  const int size = 2 * n + 1;
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(size, size);
  std::vector<Eigen::Vector2d> offsets;
  const Eigen::Matrix2d M = p.PixelMatrix(d);
  for (size_t k = 0; k < echoes.size(); ++k) {
    if (echoes[k].empty() || !PoseTimeInside(p, d, static_cast<int>(k))) continue;
    for (const auto& [w, uv] : Predict(p, d, static_cast<int>(k)))
      for (const WireEcho& e : echoes[k]) {
        const Eigen::Vector2d o = M * Eigen::Vector2d(e.u_px - uv.x(), e.v_px - uv.y());
        if (std::abs(o.x()) > range || std::abs(o.y()) > range) continue;
        hist(static_cast<int>(std::lround(o.x() / cell)) + n,
             static_cast<int>(std::lround(o.y() / cell)) + n) += 1;
        offsets.push_back(o);
      }
  }
  if (offsets.empty()) return Eigen::Vector2d::Zero();
  // Box sum over +-4 cells (1 mm) and its maximum.
  const int r = 4;
  double best = -1;
  Eigen::Vector2d peak = Eigen::Vector2d::Zero();
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const int i0 = std::max(0, i - r), i1 = std::min(size - 1, i + r);
      const int j0 = std::max(0, j - r), j1 = std::min(size - 1, j + r);
      const double s = hist.block(i0, j0, i1 - i0 + 1, j1 - j0 + 1).sum();
      if (s > best) best = s, peak = Eigen::Vector2d((i - n) * cell, (j - n) * cell);
    }
  // Refine: mean of the offsets within 1 mm of the peak.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (const auto& o : offsets)
    if ((o - peak).norm() <= 1.0) sum += o, ++count;
  return count ? Eigen::Vector2d(sum / count) : peak;
}

// Assigns echoes to predicted wire crossings frame by frame (minimum total distance), keeping
// pairs closer than `gate` mm after shifting the predictions by `shift` mm.
std::vector<WireObservation> Associate(const Problem& p, const Vec7& d,
                                       const std::vector<std::vector<WireEcho>>& echoes,
                                       double gate, const Eigen::Vector2d& shift) {
  std::vector<WireObservation> out;
  const Eigen::Matrix2d M = p.PixelMatrix(d);
  for (size_t k = 0; k < echoes.size(); ++k) {
    const std::vector<WireEcho>& es = echoes[k];
    if (es.empty() || !PoseTimeInside(p, d, static_cast<int>(k))) continue;
    const auto pred = Predict(p, d, static_cast<int>(k));
    if (pred.empty()) continue;
    Eigen::MatrixXd cost(es.size(), pred.size());
    for (size_t i = 0; i < es.size(); ++i)
      for (size_t j = 0; j < pred.size(); ++j) {
        const Eigen::Vector2d o = M * Eigen::Vector2d(es[i].u_px - pred[j].second.x(), es[i].v_px - pred[j].second.y()) - shift;
        cost(i, j) = std::min(o.norm(), 10 * gate);
      }
    const std::vector<int> match = SolveAssignment(cost);
    for (size_t i = 0; i < es.size(); ++i) {
      const int j = match[i];
      if (j < 0 || cost(i, j) >= gate) continue;
      WireObservation o;
      o.frame_index = static_cast<int>(k);
      o.wire = pred[j].first;
      o.u_px = es[i].u_px;
      o.v_px = es[i].v_px;
      out.push_back(o);
    }
  }
  return out;
}

// Column-scaled SVD covariance of the parameters `cols` (indices into the parameters) for residual sigma.
// Directions with singular value below 1e-10 of the largest get a variance of 1e20 (scaled).
struct Covariance {
  Mat7 cov = Mat7::Zero();
  double condition = 0;
};
Covariance CovarianceOf(const Problem& p, const Vec7& d, const std::vector<WireObservation>& obs,
                        const std::vector<int>& cols, double sigma) {
  Covariance c;
  if (cols.empty()) return c;
  NumericFunctor f(Functor(&p, cols, d, Used(obs)), kDiffEpsfcn);
  Eigen::VectorXd x(cols.size());
  for (size_t i = 0; i < cols.size(); ++i) x[i] = d[cols[i]];
  Eigen::MatrixXd J(f.values(), f.inputs());
  f.df(x, J);
  Eigen::VectorXd scale(cols.size());
  for (int j = 0; j < J.cols(); ++j) {
    scale[j] = std::max(1e-300, J.col(j).norm());
    J.col(j) /= scale[j];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const double smax = s[0];
  Eigen::VectorXd inv2(s.size());
  for (int i = 0; i < s.size(); ++i) inv2[i] = s[i] > 1e-10 * smax ? 1.0 / (s[i] * s[i]) : 1e20;
  c.condition =
      s[s.size() - 1] > 0 ? smax / s[s.size() - 1] : std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd V = svd.matrixV();
  const Eigen::MatrixXd cs = V * inv2.asDiagonal() * V.transpose();
  for (size_t i = 0; i < cols.size(); ++i)
    for (size_t j = 0; j < cols.size(); ++j)
      c.cov(cols[i], cols[j]) = sigma * sigma * cs(i, j) / (scale[i] * scale[j]);
  return c;
}

// Parameter i's value of a per-group setting (translation, rotation, offset, spacing, skew).
double ByGroup(int i, double translation, double rotation, double offset, double spacing, double skew) {
  return i < 3 ? translation : i < 6 ? rotation : i == kOffset ? offset : i == kSkewParam ? skew : spacing;
}

double Limit(const WireCalibrationSolverConfig& c, int i) {
  return ByGroup(i, c.max_std_translation_mm, c.max_std_rotation_deg, c.max_std_offset_ms, c.max_std_spacing_percent,
                 c.max_std_skew_deg);
}

double PriorStd(const WireCalibrationSolverConfig& c, int i) {
  return ByGroup(i, c.prior_std_translation_mm, c.prior_std_rotation_deg, c.prior_std_offset_ms,
                 c.prior_std_spacing_percent, c.prior_std_skew_deg);
}

std::string Format(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

}  // namespace

void WireCalibrationSolverConfig::Validate() const {
  if (association_gates_mm.empty())
    throw ValidationError("association_gates_mm", "must list at least one gate", "[]");
}

const std::array<const char*, kNumCalibrationParams>& CalibrationParamNames() {
  static const std::array<const char*, kNumCalibrationParams> kNames = {
      "translation_x", "translation_y", "translation_z", "rotation_x", "rotation_y",
      "rotation_z",    "pose_time_offset", "pixel_spacing_x", "pixel_spacing_y", "skew"};
  return kNames;
}

const std::array<const char*, kNumCalibrationParams>& CalibrationParamUnits() {
  static const std::array<const char*, kNumCalibrationParams> kUnits = {"mm", "mm", "mm", "deg", "deg",
                                                                        "deg", "ms", "%",  "%",   "deg"};
  return kUnits;
}

Eigen::Isometry3d ApplyCalibrationDelta(const Eigen::Isometry3d& X_PI_prior, const Vec7& delta) {
  Eigen::Isometry3d X_err = Eigen::Isometry3d::Identity();
  X_err.linear() = ExpRot(delta.segment<3>(3) * kDeg);
  X_err.translation() = delta.head<3>() * 1e-3;
  return X_PI_prior * X_err;
}

ImagePlane ApplyCalibrationDelta(const ImagePlane& prior, const Vec7& delta) {
  ImagePlane q;
  q.X_PI = ApplyCalibrationDelta(prior.X_PI, delta);
  q.pixel_spacing_mm = {prior.pixel_spacing_mm[0] * (1 + delta[kSpacingXParam] * 1e-2),
                        prior.pixel_spacing_mm[1] * (1 + delta[kSpacingYParam] * 1e-2)};
  q.skew_deg = prior.skew_deg + delta[kSkewParam];
  return q;
}

Vec7 CalibrationDelta(const Eigen::Isometry3d& X_PI_a, const Eigen::Isometry3d& X_PI_b) {
  const Eigen::Isometry3d X_err = X_PI_a.inverse() * X_PI_b;
  const Eigen::AngleAxisd aa(X_err.linear());
  Vec7 d = Vec7::Zero();
  d.head<3>() = X_err.translation() * 1e3;
  d.segment<3>(3) = aa.angle() * aa.axis() / kDeg;
  return d;
}

Vec7 CalibrationDelta(const ImagePlane& a, const ImagePlane& b) {
  Vec7 d = CalibrationDelta(a.X_PI, b.X_PI);
  d[kSpacingXParam] = (b.pixel_spacing_mm[0] / a.pixel_spacing_mm[0] - 1) * 1e2;
  d[kSpacingYParam] = (b.pixel_spacing_mm[1] / a.pixel_spacing_mm[1] - 1) * 1e2;
  d[kSkewParam] = b.skew_deg - a.skew_deg;
  return d;
}

WireCalibrationInput WireCalibrationInput::FromSweep(const RecordedSweep& sweep) {
  WireCalibrationInput in;
  for (const SweepFrame& f : sweep.frames) {
    in.times_s.push_back(f.time_s);
    in.X_WP.push_back(f.X_WP);
  }
  in.pixel_spacing_mm = sweep.header.pixel_spacing_mm;
  in.image_width_px = sweep.header.image_width_px;
  in.image_height_px = sweep.header.image_height_px;
  in.X_PI_prior = sweep.header.X_PI.ToPose();
  in.pose_time_offset_prior_s = sweep.header.pose_time_offset_s;
  return in;
}

bool WireCrossingPx(const Wire& w, const Eigen::Isometry3d& X_WI,
                    const std::array<double, 2>& spacing_mm, Eigen::Vector2d* uv_px) {
  const Eigen::Matrix2d px_per_m = Eigen::Vector2d(1e3 / spacing_mm[0], 1e3 / spacing_mm[1]).asDiagonal();
  return Crossing(w.a_W, w.b_W, X_WI, px_per_m, uv_px);
}

bool WireCrossingPx(const Wire& w, const Eigen::Isometry3d& X_WI, const ImagePlane& plane, Eigen::Vector2d* uv_px,
                    bool segment) {
  const Eigen::Matrix2d px_per_m = plane.PixelToPlaneMm().inverse() * 1e3;
  return Crossing(w.a_W, w.b_W, X_WI, px_per_m, uv_px, segment);
}

namespace {

// Each parameter's value, standard deviation, whether it was held at the prior or is
// unobservable, and the parameters it correlates with (|rho| >= 0.95 in the full covariance).
void DescribeParams(const Vec7& d, const std::vector<int>& free, const std::vector<int>& held,
                    const Covariance& full, WireCalibrationResult* out) {
  WireCalibrationResult& r = *out;
  for (int i = 0; i < kNumCalibrationParams; ++i) {
    CalibrationParam& q = r.params[i];
    q.name = CalibrationParamNames()[i];
    q.unit = CalibrationParamUnits()[i];
    q.value = d[i];
    const bool estimated = std::find(free.begin(), free.end(), i) != free.end();
    q.held = !estimated || std::find(held.begin(), held.end(), i) != held.end();
    q.observable = !estimated || std::find(held.begin(), held.end(), i) == held.end();
    q.std = estimated ? std::sqrt(std::max(0.0, r.covariance(i, i))) : 0.0;
    if (estimated)
      for (int j : free) {
        if (j == i) continue;
        const double rho = full.cov(i, j) / std::sqrt(full.cov(i, i) * full.cov(j, j));
        if (std::abs(rho) >= 0.95) q.correlated_with.push_back(CalibrationParamNames()[j]);
      }
    if (!q.observable) r.all_observable = false;
  }
}

// The largest residual and each wire's RMS and count over the used observations (NaN RMS for a
// wire without any).
void SummariseResidualsPerWire(const std::vector<WireObservation>& obs, size_t n_wires,
                               WireCalibrationResult* out) {
  WireCalibrationResult& r = *out;
  r.wire_rms_mm.assign(n_wires, 0);
  r.wire_observations.assign(n_wires, 0);
  for (const auto& o : obs) {
    if (!o.used) continue;
    r.max_mm = std::max(r.max_mm, o.residual_mm);
    r.wire_rms_mm[o.wire] += o.residual_mm * o.residual_mm;
    ++r.wire_observations[o.wire];
  }
  for (size_t w = 0; w < n_wires; ++w)
    r.wire_rms_mm[w] = r.wire_observations[w] ? std::sqrt(r.wire_rms_mm[w] / r.wire_observations[w])
                                              : std::numeric_limits<double>::quiet_NaN();
}

bool Solved(SolveChoice c, bool stated) { return c == SolveChoice::kSolve || (c == SolveChoice::kAuto && !stated); }

// What holding the parameters `group` at d costs: where the fit with them free too (`freed`,
// its covariance `with`) puts them, and how far it moves the free ones.
HeldConfounding Confounding(const std::vector<int>& group, const Vec7& d, const Vec7& freed, const Covariance& with,
                            const std::vector<int>& free, const WireCalibrationSolverConfig& config) {
  HeldConfounding c;
  for (int h : group) {
    c.names.push_back(CalibrationParamNames()[h]);
    c.units.push_back(CalibrationParamUnits()[h]);
    c.preferred.push_back(freed[h]);
    c.std.push_back(std::sqrt(std::max(0.0, with.cov(h, h))));
    if (std::abs(freed[h]) > 3 * c.std.back() && std::abs(freed[h]) > Limit(config, h)) c.significant = true;
  }
  for (int j : free) {
    HeldConfounding::Moved m;
    m.name = CalibrationParamNames()[j];
    m.unit = CalibrationParamUnits()[j];
    m.shift = freed[j] - d[j];
    m.std = std::sqrt(std::max(0.0, with.cov(j, j)));
    for (int h : group) {
      const double rho = with.cov(j, h) / std::sqrt(with.cov(j, j) * with.cov(h, h));
      if (std::isfinite(rho) && std::abs(rho) > std::abs(m.correlation)) {
        m.correlation = rho;
        m.against = CalibrationParamNames()[h];
        m.per_unit = with.cov(j, h) / with.cov(h, h);
      }
    }
    // A move that matters: beyond 3 std and beyond half the parameter's observability limit.
    m.significant = m.std > 0 && std::abs(m.shift) > 3 * m.std && std::abs(m.shift) > 0.5 * Limit(config, j);
    if (!m.significant && std::abs(m.correlation) < 0.5) continue;
    if (m.significant) c.significant = true;
    c.moved.push_back(m);
  }
  std::sort(c.moved.begin(), c.moved.end(), [](const HeldConfounding::Moved& a, const HeldConfounding::Moved& b) {
    return std::abs(a.shift) / std::max(a.std, 1e-12) > std::abs(b.shift) / std::max(b.std, 1e-12);
  });
  return c;
}

}  // namespace

WireCalibrationResult SolveWireCalibration(const WireCalibrationInput& input_in,
                                           const std::vector<Wire>& wires,
                                           const std::vector<std::vector<WireEcho>>& echoes,
                                           const WireCalibrationSolverConfig& config,
                                           const std::string& where, const std::vector<NWire>& n_wires,
                                           const NWireStartConfig& n_wire_config) {
  const auto t0 = std::chrono::steady_clock::now();
  BIFURC_CHECK(echoes.size() == input_in.times_s.size() && input_in.X_WP.size() == input_in.times_s.size());
  BIFURC_CHECK(!wires.empty());
  WireCalibrationResult r;
  const bool n_wire_start = config.start == CalibrationStart::kNWire ||
                            (config.start == CalibrationStart::kAuto && !input_in.has_prior);
  if (n_wire_start && n_wires.empty())
    throw InputError(where + ": " + (input_in.has_prior ? std::string("calibration.estimator.solver.start is n_wire")
                                                         : std::string("the sweep has no calibration")) +
                     ": a calibration without a prior needs N-wire patterns in the wires file (n_wires, or a PLUS "
                     "device set's PhantomDefinition)");
  for (const auto& e : echoes) {
    r.echoes += static_cast<int>(e.size());
    r.frames_with_echoes += !e.empty();
  }
  if (r.echoes == 0)
    throw InputError(where + ": no wire echoes found in " + std::to_string(echoes.size()) +
                     " images (is this a wire-phantom sweep? see calibration.estimator.detection; the pixel spacing " +
                     Format(input_in.pixel_spacing_mm[0]) + " x " + Format(input_in.pixel_spacing_mm[1]) +
                     " mm sets the echo sizes searched for)");
  if (input_in.times_s.size() < 2)
    throw InputError(where + ": a calibration needs at least 2 frames (got " +
                     std::to_string(input_in.times_s.size()) + ")");

  // The start: the prior, or the N-wire closed form.
  WireCalibrationInput input = input_in;
  if (config.start == CalibrationStart::kPrior && !input.has_prior)
    throw InputError(where + ": calibration.estimator.solver.start is prior, but the sweep has no calibration (use auto or "
                     "n_wire with a wires file of N-wires)");
  // What is estimated: the pose always; the offset, spacing and skew as configured (auto: the
  // spacing and skew when the sweep does not state its spacing).
  r.spacing_solved = Solved(config.pixel_spacing, input_in.spacing_stated);
  r.skew_solved = config.skew == SolveChoice::kAuto ? r.spacing_solved : config.skew == SolveChoice::kSolve;
  if (n_wire_start) {
    // Each image with its recorded pose (PLUS stores it synchronised to the image); the time
    // offset is the refinement's.
    r.start.kind = "n_wire";
    r.start.n_wire = SolveNWireStart(input.X_WP, echoes, n_wires, input.pixel_spacing_mm, n_wire_config, where);
    input.X_PI_prior = r.start.n_wire.plane.X_PI;
    // A held spacing or skew stays the sweep's (its stated or nominal value), not the fit's.
    if (r.spacing_solved) input.pixel_spacing_mm = r.start.n_wire.plane.pixel_spacing_mm;
    if (r.skew_solved) input.skew_prior_deg = r.start.n_wire.plane.skew_deg;
  }
  r.X_PI_prior = input.X_PI_prior;
  r.pose_time_offset_prior_s = input.pose_time_offset_prior_s;
  r.image_width_px = input.image_width_px;
  r.image_height_px = input.image_height_px;
  r.prior_plane.X_PI = input.X_PI_prior;
  r.prior_plane.pixel_spacing_mm = input.pixel_spacing_mm;
  r.prior_plane.skew_deg = input.skew_prior_deg;

  // The problem in millimetres.
  std::vector<Eigen::Isometry3d> poses_mm;
  for (const auto& X : input.X_WP) poses_mm.push_back(ToMm(X));
  const PoseSpline spline(input.times_s, poses_mm);
  Problem p;
  p.in = &input;
  p.spline = &spline;
  p.wires = WiresMm(wires);
  p.X_PI0 = ToMm(input.X_PI_prior);
  p.plane0 = r.prior_plane;

  std::vector<int> free;
  for (int i = 0; i < kNumCalibrationParams; ++i) {
    if (i == kOffset && !config.estimate_time_offset) continue;
    if ((i == kSpacingXParam || i == kSpacingYParam) && !r.spacing_solved) continue;
    if (i == kSkewParam && !r.skew_solved) continue;
    free.push_back(i);
  }
  // The weak prior: a residual of min_noise_mm at one prior standard deviation.
  Vec7 prior_weight;
  for (int i = 0; i < kNumCalibrationParams; ++i) prior_weight[i] = config.min_noise_mm / PriorStd(config, i);

  // Association rounds: shift vote, then each gate: associate, solve, trim outliers, re-solve.
  Vec7 d = Vec7::Zero();
  std::vector<WireObservation> obs;
  const int min_obs = config.min_observations;
  // The pose noise against the rest of the residual (its variance less the pose noise's).
  const double pose_var = config.pose_noise_mm * config.pose_noise_mm;
  auto update_noise_ratio = [&](const std::vector<WireObservation>& o) {
    if (pose_var == 0) return;
    const double rest = std::max(Rms(o) * Rms(o) - pose_var, config.min_noise_mm * config.min_noise_mm);
    p.pose_noise_ratio = pose_var / rest;
  };
  if (pose_var > 0) p.pose_noise_ratio = pose_var / std::max(pose_var, config.min_noise_mm * config.min_noise_mm);
  auto solve_trimmed = [&](const std::vector<int>& cols, Vec7* x, std::vector<WireObservation>* o) {
    r.iterations += Solve(p, cols, *o, config.max_function_evaluations, prior_weight, x);
    UpdateResiduals(p, *x, o);
    update_noise_ratio(*o);
    const double cut = config.outlier_factor * std::max(Rms(*o), config.min_noise_mm);
    bool dropped = false;
    for (auto& ob : *o)
      if (ob.used && ob.residual_mm > cut) ob.used = false, dropped = true;
    if (dropped) {
      r.iterations += Solve(p, cols, *o, config.max_function_evaluations, prior_weight, x);
      UpdateResiduals(p, *x, o);
    }
  };
  for (size_t round = 0; round < config.association_gates_mm.size(); ++round) {
    const Eigen::Vector2d shift =
        round == 0 ? VoteShift(p, d, echoes, config.shift_search_mm) : Eigen::Vector2d::Zero();
    obs = Associate(p, d, echoes, config.association_gates_mm[round], shift);
    if (static_cast<int>(obs.size()) < min_obs)
      throw InputError(
          where + ": only " + std::to_string(obs.size()) + " of " + std::to_string(r.echoes) +
          " wire echoes match a wire of the wires file within " +
          Format(config.association_gates_mm[round]) + " mm (need " + std::to_string(min_obs) +
          "; check the wires file's X_WT, the sweep's X_PI prior, its pixel spacing (" + Format(p.plane0.pixel_spacing_mm[0]) +
          " x " + Format(p.plane0.pixel_spacing_mm[1]) + " mm) and calibration.estimator.solver.association_gates_mm)");
    solve_trimmed(free, &d, &obs);
    ++r.rounds;
  }

  // Observability: the covariance of the free parameters; hold the worst-determined one at
  // the prior (the time offset first) until every remaining one is within its limit.
  const double sigma = std::max(Rms(obs), config.min_noise_mm);
  const Covariance full = CovarianceOf(p, d, obs, free, sigma);
  std::vector<int> solved = free;
  std::vector<int> held;
  while (!solved.empty()) {
    const Covariance c = CovarianceOf(p, d, obs, solved, sigma);
    int worst = -1;
    double worst_ratio = 1;
    for (int i : solved) {
      const double ratio = std::sqrt(c.cov(i, i)) / Limit(config, i);
      if (ratio > 1 && (worst < 0 || (i == kOffset && worst != kOffset) ||
                        (worst != kOffset && ratio > worst_ratio)))
        worst = i, worst_ratio = ratio;
    }
    if (worst < 0) break;
    held.push_back(worst);
    solved.erase(std::find(solved.begin(), solved.end(), worst));
  }
  if (!held.empty()) {
    for (int i : held) d[i] = 0;
    for (auto& o : obs) o.used = true;
    solve_trimmed(solved, &d, &obs);
  }
  const double sigma_final = std::max(Rms(obs), config.min_noise_mm);
  const Covariance fin = CovarianceOf(p, d, obs, solved, sigma_final);

  // Held spacings (together) and a held skew (by configuration or unobservable): what freeing
  // them would change.
  for (const std::vector<int>& candidates : {std::vector<int>{kSpacingXParam, kSpacingYParam}, std::vector<int>{kSkewParam}}) {
    std::vector<int> group;
    for (int h : candidates)
      if (std::find(solved.begin(), solved.end(), h) == solved.end()) group.push_back(h);
    if (group.empty()) continue;
    std::vector<int> with = solved;
    with.insert(with.end(), group.begin(), group.end());
    std::sort(with.begin(), with.end());
    Vec7 freed = d;
    std::vector<WireObservation> freed_obs = obs;
    r.iterations += Solve(p, with, freed_obs, config.max_function_evaluations, prior_weight, &freed);
    const Covariance cov = CovarianceOf(p, freed, freed_obs, with, sigma_final);
    r.held_confounding.push_back(Confounding(group, d, freed, cov, solved, config));
  }

  // The result.
  r.delta = d;
  r.X_PI = ApplyCalibrationDelta(input.X_PI_prior, d);
  r.pose_time_offset_s = input.pose_time_offset_prior_s + d[kOffset] * 1e-3;
  r.plane = ApplyCalibrationDelta(r.prior_plane, d);
  r.pixel_spacing_mm = r.plane.pixel_spacing_mm;
  r.skew_deg = r.plane.skew_deg;
  r.covariance = fin.cov;
  for (int i : held)
    for (int j = 0; j < kNumCalibrationParams; ++j) {
      r.covariance(i, j) = full.cov(i, j);
      r.covariance(j, i) = full.cov(j, i);
    }
  r.condition_number = full.condition;
  DescribeParams(d, free, held, full, &r);
  UpdateResiduals(p, d, &obs);
  r.rms_mm = Rms(obs);
  SummariseResidualsPerWire(obs, wires.size(), &r);
  r.observations = std::move(obs);
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<std::vector<WireEcho>> DetectSweepEchoes(const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                                                     const WireDetectionConfig& config, const std::string& where) {
  BIFURC_CHECK(images.size() == sweep.frames.size());
  std::vector<std::vector<WireEcho>> echoes;
  for (size_t k = 0; k < images.size(); ++k) {
    const cv::Mat& img = images[k];
    if (img.channels() != 1 || (img.depth() != CV_8U && img.depth() != CV_16U) ||
        img.cols != sweep.header.image_width_px || img.rows != sweep.header.image_height_px)
      throw InputError(where + ": frame " + std::to_string(sweep.frames[k].frame) +
                       ": image must be 8 or 16 bit, one channel, of the sweep's size");
    echoes.push_back(DetectWireEchoes(img, sweep.header.pixel_spacing_mm, config));
  }
  return echoes;
}

std::vector<cv::Mat> LoadCalibrationImages(const RecordedSweep& sweep) {
  namespace fs = std::filesystem;
  const std::string csv = (fs::path(sweep.dir) / sweep.header.frames).string();
  std::vector<cv::Mat> images;
  for (const SweepFrame& f : sweep.frames) {
    const std::string where = csv + ": frame " + std::to_string(f.frame);
    if (f.image.empty())
      throw InputError(where + ": image: empty (bifurc calibrate needs the B-mode images)");
    const std::string path = SweepFramePath(sweep, f, "image", f.image);
    cv::Mat img;
    try {
      img = ReadPng(path);
    } catch (const ImageFileError& e) {
      throw InputError(where + ": image " + path + ": " + e.reason());
    }
    if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
    if (img.channels() == 4) cv::cvtColor(img, img, cv::COLOR_BGRA2GRAY);
    if (img.cols != sweep.header.image_width_px || img.rows != sweep.header.image_height_px)
      throw InputError(where + ": image " + path + ": size " + std::to_string(img.cols) + "x" +
                       std::to_string(img.rows) + " does not match sweep.yaml " +
                       std::to_string(sweep.header.image_width_px) + "x" +
                       std::to_string(sweep.header.image_height_px));
    if (img.depth() != CV_8U && img.depth() != CV_16U)
      throw InputError(where + ": image " + path + ": must be 8 or 16 bit");
    images.push_back(img);
  }
  return images;
}

WireCalibrationResult CalibrateFromSweep(const RecordedSweep& sweep, const std::vector<Wire>& wires,
                                         const WireCalibrationConfig& config, const std::vector<NWire>& n_wires) {
  const std::string csv = (std::filesystem::path(sweep.dir) / sweep.header.frames).string();
  return CalibrateFromImages(sweep, LoadCalibrationImages(sweep), wires, config, csv, n_wires);
}

WireCalibrationResult CalibrateFromImages(const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                                          const std::vector<Wire>& wires, const WireCalibrationConfig& config,
                                          const std::string& where, const std::vector<NWire>& n_wires,
                                          const WireCalibrationInput* input) {
  const std::vector<std::vector<WireEcho>> echoes = DetectSweepEchoes(sweep, images, config.detection, where);
  return SolveWireCalibration(input ? *input : WireCalibrationInput::FromSweep(sweep), wires, echoes, config.solver, where,
                              n_wires, config.n_wire_start);
}

}  // namespace bifurc
