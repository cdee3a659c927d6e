#include "pipeline/calibration/n_wire.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace {

using internal::kDeg;

std::string Num(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

// Closest points of the lines p + s u and q + t v (u, v unit): the point on the first line and
// the distance between the lines; false when they are parallel.
bool LineMeet(const Eigen::Vector3d& p, const Eigen::Vector3d& u, const Eigen::Vector3d& q, const Eigen::Vector3d& v,
              Eigen::Vector3d* on_first, double* gap) {
  const double b = u.dot(v), d = u.dot(p - q), e = v.dot(p - q);
  const double den = 1 - b * b;
  if (den < 1e-10) return false;
  const double s = (b * e - d) / den, t = (e - b * d) / den;
  *on_first = p + s * u;
  *gap = (p + s * u - (q + t * v)).norm();
  return true;
}

}  // namespace

std::vector<NWire> NWiresOf(const WiresFile& file, const std::vector<Wire>& wires, const std::string& where) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < wires.size(); ++i) index[wires[i].name] = static_cast<int>(i);
  std::vector<NWire> out;
  for (size_t k = 0; k < file.n_wires.size(); ++k) {
    const NWirePatternConfig& c = file.n_wires[k];
    const std::string at = where + ": n_wires[" + std::to_string(k) + "] (" + c.side_a + ", " + c.diagonal + ", " + c.side_b + ")";
    BIFURC_CHECK(index.count(c.side_a) && index.count(c.diagonal) && index.count(c.side_b));  // WiresFile::Validate
    NWire n;
    n.side_a = index.at(c.side_a);
    n.diagonal = index.at(c.diagonal);
    n.side_b = index.at(c.side_b);
    const Wire &a = wires[n.side_a], &g = wires[n.diagonal], &b = wires[n.side_b];
    const Eigen::Vector3d da = a.Direction(), db = b.Direction(), dg = g.Direction();
    const double sides_deg = std::acos(std::min(1.0, std::abs(da.dot(db)))) / kDeg;
    if (sides_deg > 1) throw InputError(at + ": side wires must be parallel (they are " + Num(sides_deg) + " deg apart)");
    if (std::acos(std::min(1.0, std::abs(da.dot(dg)))) / kDeg < 1)
      throw InputError(at + ": the middle wire must cross between the sides, not run parallel to them");
    // The pattern's plane: through side a and side b.
    const Eigen::Vector3d across = (b.a_W - a.a_W) - (b.a_W - a.a_W).dot(da) * da;
    n.width_m = across.norm();
    if (n.width_m < 1e-3) throw InputError(at + ": side wires must be at least 1 mm apart (they are " + Num(n.width_m * 1e3) + " mm)");
    n.normal_W = da.cross(across).normalized();
    const double off_plane = std::max(std::abs(n.normal_W.dot(g.a_W - a.a_W)), std::abs(n.normal_W.dot(g.b_W - a.a_W)));
    if (off_plane > 0.5e-3)
      throw InputError(at + ": the middle wire must lie in the side wires' plane (it is " + Num(off_plane * 1e3) + " mm out of it)");
    double gap = 0;
    if (!LineMeet(g.a_W, dg, a.a_W, da, &n.meet_a_W, &gap) || !LineMeet(g.a_W, dg, b.a_W, db, &n.meet_b_W, &gap))
      throw InputError(at + ": the middle wire must cross between the sides, not run parallel to them");
    out.push_back(n);
  }
  for (size_t k = 1; k < out.size(); ++k)
    if (std::acos(std::min(1.0, std::abs(out[k].normal_W.dot(out[0].normal_W)))) / kDeg > 1)
      throw InputError(where + ": n_wires[" + std::to_string(k) + "]: the N-wires' planes must be parallel (PLUS's phantom rule; " +
                       Num(std::acos(std::min(1.0, std::abs(out[k].normal_W.dot(out[0].normal_W)))) / kDeg) + " deg from n_wires[0]'s)");
  return out;
}

std::vector<NWireLine> FindNWireLines(const std::vector<WireEcho>& echoes, const std::vector<NWire>& n_wires,
                                      const std::array<double, 2>& spacing_mm, const NWireStartConfig& c) {
  const size_t n = std::min(echoes.size(), static_cast<size_t>(c.max_candidates));
  if (n_wires.empty() || n < 3 * n_wires.size()) return {};
  double min_width_mm = std::numeric_limits<double>::infinity();
  for (const NWire& w : n_wires) min_width_mm = std::min(min_width_mm, w.width_m * 1e3);
  // Candidate lines: triples whose middle echo lies on the outer ones' segment.
  struct Candidate {
    std::array<int, 3> echo;  // ordered along the line
    NWireLine line;
    Eigen::Vector2d direction_mm;
  };
  std::vector<Candidate> candidates;
  std::vector<Eigen::Vector2d> mm(n);
  for (size_t i = 0; i < n; ++i) mm[i] = Eigen::Vector2d(echoes[i].u_px * spacing_mm[0], echoes[i].v_px * spacing_mm[1]);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        // The outer pair is the farthest apart.
        std::array<int, 3> t{static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)};
        const double dij = (mm[i] - mm[j]).norm(), dik = (mm[i] - mm[k]).norm(), djk = (mm[j] - mm[k]).norm();
        if (dij >= dik && dij >= djk) t = {static_cast<int>(i), static_cast<int>(k), static_cast<int>(j)};
        else if (djk >= dik && djk >= dij) t = {static_cast<int>(j), static_cast<int>(i), static_cast<int>(k)};
        const Eigen::Vector2d a = mm[t[0]], m = mm[t[1]], b = mm[t[2]];
        const double len = (b - a).norm();
        if (len < 0.9 * min_width_mm) continue;
        const Eigen::Vector2d dir = (b - a) / len;
        const double along = (m - a).dot(dir) / len;
        if (along < 0.02 || along > 0.98) continue;
        const double off = std::abs(dir.x() * (m - a).y() - dir.y() * (m - a).x());
        if (off > c.collinear_tolerance_mm) continue;
        // Order along the line by u (then v), so that lines of one image run the same way.
        if (echoes[t[0]].u_px > echoes[t[2]].u_px ||
            (echoes[t[0]].u_px == echoes[t[2]].u_px && echoes[t[0]].v_px > echoes[t[2]].v_px))
          std::swap(t[0], t[2]);
        Candidate cand;
        cand.echo = t;
        for (int q = 0; q < 3; ++q) cand.line.uv_px[q] = Eigen::Vector2d(echoes[t[q]].u_px, echoes[t[q]].v_px);
        cand.line.collinearity_mm = off;
        cand.direction_mm = (mm[t[2]] - mm[t[0]]).normalized();
        candidates.push_back(cand);
      }
  if (candidates.size() < n_wires.size()) return {};
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.line.collinearity_mm < b.line.collinearity_mm; });
  if (candidates.size() > 40) candidates.resize(40);
  // The best set of one line per pattern: disjoint, parallel, least total collinearity error.
  const size_t want = n_wires.size();
  const double cos_max = std::cos(c.max_line_angle_deg * kDeg);
  std::vector<int> chosen, best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::function<void(size_t, double)> search = [&](size_t from, double cost) {
    if (cost >= best_cost) return;
    if (chosen.size() == want) {
      best_cost = cost;
      best = chosen;
      return;
    }
    for (size_t i = from; i < candidates.size(); ++i) {
      const Candidate& x = candidates[i];
      bool ok = true;
      for (int j : chosen) {
        const Candidate& y = candidates[j];
        if (std::abs(x.direction_mm.dot(y.direction_mm)) < cos_max) ok = false;
        for (int p : x.echo)
          for (int q : y.echo) ok = ok && p != q;
        if (!ok) break;
      }
      if (!ok) continue;
      chosen.push_back(static_cast<int>(i));
      search(i + 1, cost + x.line.collinearity_mm);
      chosen.pop_back();
    }
  };
  search(0, 0);
  if (best.empty()) return {};
  std::vector<NWireLine> lines;
  for (int i : best) lines.push_back(candidates[i].line);
  // All lines run the way the first does (they are parallel).
  const Eigen::Vector2d ref = lines[0].uv_px[2] - lines[0].uv_px[0];
  for (NWireLine& l : lines)
    if ((l.uv_px[2] - l.uv_px[0]).dot(ref) < 0) std::swap(l.uv_px[0], l.uv_px[2]);
  std::sort(lines.begin(), lines.end(), [](const NWireLine& a, const NWireLine& b) { return a.MeanV() < b.MeanV(); });
  return lines;
}

namespace {

struct Fit {
  Eigen::Matrix<double, 3, 3> A = Eigen::Matrix3d::Zero();  // p_P (mm) = A * (u, v, 1)
  double rms = std::numeric_limits<double>::infinity();
  int kept = 0, dropped = 0;
  bool ok = false;
};

// Least squares of points against pixels, one coordinate (a matrix row) at a time as PLUS's
// vtkPlusProbeCalibrationAlgo solves it: each row's equations whose residual is `factor`
// standard deviations or more from the residuals' mean are dropped and the row solved again,
// until none is (PlusMath::LSQRMinimize's rule). The rms is over the points no row dropped.
Fit FitAffine(const std::vector<Eigen::Vector2d>& uv, const std::vector<Eigen::Vector3d>& p_mm, double factor) {
  Fit fit;
  const size_t n = uv.size();
  if (n < 4) return fit;
  Eigen::MatrixXd M(n, 3);
  for (size_t i = 0; i < n; ++i) M.row(i) << uv[i].x(), uv[i].y(), 1;
  std::vector<bool> kept_all(n, true);
  for (int row = 0; row < 3; ++row) {
    std::vector<bool> use(n, true);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int round = 0; round < 100; ++round) {
      std::vector<int> idx;
      for (size_t i = 0; i < n; ++i)
        if (use[i]) idx.push_back(static_cast<int>(i));
      if (idx.size() < 4) return fit;
      Eigen::MatrixXd Mk(idx.size(), 3);
      Eigen::VectorXd bk(idx.size());
      for (size_t j = 0; j < idx.size(); ++j) {
        Mk.row(j) = M.row(idx[j]);
        bk[j] = p_mm[idx[j]][row];
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Mk);
      if (qr.rank() < 3) return fit;
      x = qr.solve(bk);
      const Eigen::VectorXd diff = Mk * x - bk;
      const double mean = diff.mean();
      const double std = std::sqrt((diff.array() - mean).square().sum() / diff.size());
      bool dropped = false;
      for (size_t j = 0; j < idx.size(); ++j)
        if (!(std::abs(diff[j] - mean) < factor * std)) use[idx[j]] = false, dropped = true;
      if (!dropped) break;
    }
    fit.A.row(row) = x.transpose();
    for (size_t i = 0; i < n; ++i) kept_all[i] = kept_all[i] && use[i];
  }
  double s = 0;
  for (size_t i = 0; i < n; ++i)
    if (kept_all[i]) s += (fit.A * Eigen::Vector3d(uv[i].x(), uv[i].y(), 1) - p_mm[i]).squaredNorm(), ++fit.kept;
  if (fit.kept == 0) return fit;
  fit.rms = std::sqrt(s / fit.kept);
  fit.dropped = static_cast<int>(n) - fit.kept;
  fit.ok = true;
  return fit;
}

}  // namespace

NWireStart SolveNWireStart(const std::vector<Eigen::Isometry3d>& X_WP, const std::vector<std::vector<WireEcho>>& echoes,
                           const std::vector<NWire>& n_wires, const std::array<double, 2>& spacing_mm,
                           const NWireStartConfig& c, const std::string& where) {
  BIFURC_CHECK(X_WP.size() == echoes.size());
  if (n_wires.empty())
    throw InputError(where + ": a calibration without a prior needs N-wire patterns in the wires file (n_wires, or a PLUS "
                     "device set's PhantomDefinition)");
  // The patterns by their planes' offset along the common normal.
  std::vector<int> by_offset(n_wires.size());
  for (size_t i = 0; i < by_offset.size(); ++i) by_offset[i] = static_cast<int>(i);
  const Eigen::Vector3d normal = n_wires[0].normal_W;
  std::sort(by_offset.begin(), by_offset.end(), [&](int a, int b) {
    return normal.dot(n_wires[a].meet_a_W) < normal.dot(n_wires[b].meet_a_W);
  });
  // Lines per image; middle points in the probe frame under every labelling: the depth order
  // (shallow pattern first or last) and, per line, which end is side a.
  if (n_wires.size() > 8) throw InputError(where + ": at most 8 N-wire patterns (got " + std::to_string(n_wires.size()) + ")");
  const int hypotheses = 2 << n_wires.size();
  std::vector<std::vector<Eigen::Vector3d>> points(hypotheses);
  std::vector<Eigen::Vector2d> pixels;
  NWireStart out;
  for (size_t k = 0; k < echoes.size(); ++k) {
    const std::vector<NWireLine> lines = FindNWireLines(echoes[k], n_wires, spacing_mm, c);
    if (lines.empty()) continue;
    ++out.frames;
    const Eigen::Isometry3d X_PW = X_WP[k].inverse();
    for (size_t i = 0; i < lines.size(); ++i) {
      pixels.push_back(lines[i].uv_px[1]);
      for (int h = 0; h < hypotheses; ++h) {
        const bool reversed = h & 1;
        const NWire& w = n_wires[by_offset[reversed ? lines.size() - 1 - i : i]];
        const bool flip = (h >> (1 + i)) & 1;
        const double alpha = flip ? 1 - lines[i].Ratio() : lines[i].Ratio();
        points[h].push_back((X_PW * w.MiddlePoint(alpha)) * 1e3);
      }
    }
  }
  if (out.frames < c.min_frames)
    throw InputError(where + ": every N-wire was found in only " + std::to_string(out.frames) + " of " +
                     std::to_string(echoes.size()) + " images (need " + std::to_string(c.min_frames) +
                     " for a calibration without a prior; see calibration.estimator.detection and n_wire_start, or give a "
                     "prior calibration)");
  int best = -1;
  Fit f;
  double second_rms = std::numeric_limits<double>::infinity();
  for (int h = 0; h < hypotheses; ++h) {
    const Fit x = FitAffine(pixels, points[h], c.outlier_factor);
    if (!x.ok) continue;
    if (best < 0 || x.rms < f.rms) {
      if (best >= 0) second_rms = std::min(second_rms, f.rms);
      f = x;
      best = h;
    } else {
      second_rms = std::min(second_rms, x.rms);
    }
  }
  if (best < 0)
    throw InputError(where + ": the N-wire points do not fix an image plane (the images' wire echoes do not span two directions)");
  out.shallow_pattern_last = best & 1;
  out.next_best_rms_mm = second_rms;
  out.rms_mm = f.rms;
  out.points = f.kept;
  out.outliers = f.dropped;
  out.image_to_probe_mm = Eigen::Matrix4d::Identity();
  out.image_to_probe_mm.block<3, 1>(0, 0) = f.A.col(0);
  out.image_to_probe_mm.block<3, 1>(0, 1) = f.A.col(1);
  out.image_to_probe_mm.block<3, 1>(0, 3) = f.A.col(2);
  const Eigen::Vector3d c1 = f.A.col(0), c2 = f.A.col(1);
  if (!(c1.norm() > 1e-9) || !(c2.norm() > 1e-9) || c1.normalized().cross(c2.normalized()).norm() < 1e-3)
    throw InputError(where + ": the N-wire fit gives degenerate image axes (the images' wire echoes do not span two directions)");
  out.image_to_probe_mm.block<3, 1>(0, 2) = c1.cross(c2).normalized() * 0.5 * (c1.norm() + c2.norm());
  out.plane = ImagePlane::FromPlusMatrix(out.image_to_probe_mm);
  return out;
}

}  // namespace bifurc
