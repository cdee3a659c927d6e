#include "sim/calibration/wire_phantom.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace {
using internal::kDeg;
using internal::kPi;
constexpr double kSampleStepM = 0.02e-3;  // wire sampling along its length
constexpr double kSliceSigmas = 3.5;      // sampled half-width of the slice, in sigma_e
}  // namespace

void WirePhantomConfig::Validate() const {
  if (n_wires.size() * 3 + parallel_wires.size() < 2)
    throw ValidationError("n_wires", "the phantom needs at least 2 wires (n_wires, parallel_wires)",
                          std::to_string(n_wires.size() * 3 + parallel_wires.size()) + " wires");
  for (size_t i = 0; i < n_wires.size(); ++i)
    if (2 * n_wires[i].diagonal_inset_mm >= n_wires[i].width_mm)
      throw ValidationError("n_wires[" + std::to_string(i) + "].diagonal_inset_mm",
                            "must be less than half the width (" + ValidationError::ToText(n_wires[i].width_mm) + " mm)",
                            n_wires[i].diagonal_inset_mm);
  for (size_t i = 0; i < n_wires.size(); ++i)
    if (n_wires[i].depth_mm >= water_depth_mm)
      throw ValidationError("n_wires[" + std::to_string(i) + "].depth_mm",
                            "must be above the tank floor (water_depth_mm " +
                                ValidationError::ToText(water_depth_mm) + ")",
                            n_wires[i].depth_mm);
  for (size_t i = 0; i < parallel_wires.size(); ++i)
    if (parallel_wires[i].depth_mm >= water_depth_mm)
      throw ValidationError("parallel_wires[" + std::to_string(i) + "].depth_mm",
                            "must be above the tank floor (water_depth_mm " +
                                ValidationError::ToText(water_depth_mm) + ")",
                            parallel_wires[i].depth_mm);
}

Eigen::Isometry3d TankPoseInBase(const WirePhantomConfig& c) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      Eigen::Vector3d(c.origin_in_base_mm[0], c.origin_in_base_mm[1], c.origin_in_base_mm[2]) *
      1e-3;
  X.linear() = (Eigen::AngleAxisd(c.rpy_deg[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(c.rpy_deg[1] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(c.rpy_deg[0] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

WiresFile MakeWiresFile(const WirePhantomConfig& c) {
  WiresFile file;
  file.X_WT = CalibrationConfig::FromPose(TankPoseInBase(c));
  const double y0 = -0.5 * c.wire_length_mm, y1 = 0.5 * c.wire_length_mm;
  for (size_t i = 0; i < c.n_wires.size(); ++i) {
    const NWireConfig& n = c.n_wires[i];
    const double xl = n.centre_x_mm - 0.5 * n.width_mm, xr = n.centre_x_mm + 0.5 * n.width_mm;
    const double z = -n.depth_mm;
    const std::string base = "n" + std::to_string(i + 1) + "_";
    const double in = n.diagonal_inset_mm;
    file.wires.push_back({base + "left", {xl, y0, z}, {xl, y1, z}});
    if (n.diagonal == NWireDiagonal::kRising)
      file.wires.push_back({base + "diagonal", {xl + in, y0, z}, {xr - in, y1, z}});
    else
      file.wires.push_back({base + "diagonal", {xr - in, y0, z}, {xl + in, y1, z}});
    file.wires.push_back({base + "right", {xr, y0, z}, {xr, y1, z}});
    file.n_wires.push_back({base + "left", base + "diagonal", base + "right"});
  }
  for (size_t i = 0; i < c.parallel_wires.size(); ++i) {
    const ParallelWireConfig& w = c.parallel_wires[i];
    file.wires.push_back(
        {"p" + std::to_string(i + 1), {w.x_mm, y0, -w.depth_mm}, {w.x_mm, y1, -w.depth_mm}});
  }
  return file;
}

std::vector<Wire> WiresInTank(const WiresFile& file) {
  WiresFile local = file;
  local.X_WT = CalibrationConfig{};
  return WiresInBase(local);
}

AnalyticScene WireSceneForPlane(const std::vector<Wire>& wires_T, const Eigen::Isometry3d& X_TI,
                                const WirePhantomConfig& c, const ProbeGeometry& g) {
  AnalyticScene scene(Tissue::kWater);
  scene.AddHalfSpace(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), Tissue::kAir);
  scene.AddLayerBelow(c.water_depth_mm * 1e-3, Tissue::kMuscle);
  const double sigma_e = g.elevation_fwhm_m * kFwhmToSigma;
  const Eigen::Vector3d n_T = X_TI.linear().col(2);  // image plane normal (elevation axis)
  const double z0 = n_T.dot(X_TI.translation());
  for (const Wire& w : wires_T) {
    const Eigen::Vector3d d = w.b_W - w.a_W;
    const double len = d.norm();
    const Eigen::Vector3d u = d / len;
    // Elevation of the point at arc length l: e(l) = n . (a + l u) - z0.
    const double e0 = n_T.dot(w.a_W) - z0, de = n_T.dot(u);
    if (std::abs(de) < 1e-6) continue;  // in the plane: a line, not a point target (not modelled)
    const double l_star = -e0 / de;
    const double half = kSliceSigmas * sigma_e / std::abs(de);
    const double l_lo = std::max(0.0, l_star - half), l_hi = std::min(len, l_star + half);
    if (l_lo >= l_hi) continue;
    // Each sample stands for kSampleStepM of wire: amplitudes sum to echo_amplitude.
    const double amp =
        c.echo_amplitude * kSampleStepM * std::abs(de) / (std::sqrt(2 * kPi) * sigma_e);
    const long n0 = static_cast<long>(std::ceil((l_lo - l_star) / kSampleStepM));
    const long n1 = static_cast<long>(std::floor((l_hi - l_star) / kSampleStepM));
    for (long k = n0; k <= n1; ++k)
      scene.AddPointTarget(w.a_W + (l_star + k * kSampleStepM) * u, amp);
  }
  return scene;
}

std::vector<WireCrossing> WireCrossingsInImage(const std::vector<Wire>& wires_T,
                                               const Eigen::Isometry3d& X_TI,
                                               const ProbeGeometry& g) {
  std::vector<WireCrossing> out;
  const std::array<double, 2> spacing_mm{g.pixel_x_m * 1e3, g.pixel_y_m * 1e3};
  for (size_t i = 0; i < wires_T.size(); ++i) {
    Eigen::Vector2d uv;
    if (!WireCrossingPx(wires_T[i], X_TI, spacing_mm, &uv)) continue;
    if (uv.x() < -0.5 || uv.y() < -0.5 || uv.x() > g.out_width - 0.5 || uv.y() > g.out_height - 0.5)
      continue;
    out.push_back({static_cast<int>(i), uv});
  }
  return out;
}

cv::Mat WireLabelMask(const std::vector<WireCrossing>& crossings, const WirePhantomConfig& c,
                      const ProbeGeometry& g) {
  cv::Mat mask = cv::Mat::zeros(g.out_height, g.out_width, CV_16UC1);
  const double rx = c.mask_radius_mm * 1e-3 / g.pixel_x_m,
               ry = c.mask_radius_mm * 1e-3 / g.pixel_y_m;
  for (const WireCrossing& x : crossings) {
    const int u0 = static_cast<int>(std::floor(x.uv_px.x() - rx)),
              u1 = static_cast<int>(std::ceil(x.uv_px.x() + rx));
    const int v0 = static_cast<int>(std::floor(x.uv_px.y() - ry)),
              v1 = static_cast<int>(std::ceil(x.uv_px.y() + ry));
    for (int v = std::max(0, v0); v <= std::min(g.out_height - 1, v1); ++v)
      for (int u = std::max(0, u0); u <= std::min(g.out_width - 1, u1); ++u) {
        const double a = (u - x.uv_px.x()) / rx, b = (v - x.uv_px.y()) / ry;
        if (a * a + b * b <= 1) mask.at<uint16_t>(v, u) = static_cast<uint16_t>(x.wire + 1);
      }
  }
  return mask;
}

}  // namespace bifurc
