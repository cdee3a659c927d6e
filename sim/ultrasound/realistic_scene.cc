#include "sim/ultrasound/realistic_scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "pipeline/core/random.h"
#include "sim/ultrasound/realism.h"

namespace bifurc {

namespace {

constexpr double kMm = 1e-3;

// Uniform in [0, 1) from the engine's raw bits (std distributions are implementation-defined).
double Uniform(std::mt19937_64* rng) { return UniformHalfOpen01((*rng)()); }

// Depth of the bottom of the layer named `name` (0 if absent).
double LayerBottom(const PhantomScene& s, const std::string& name) {
  for (const TissueLayer& l : s.layers)
    if (l.name == name) return l.bottom_depth_m;
  return 0;
}

// The first root vessel of `kind` with a blood lumen (null if none: gel phantoms).
const Vessel* RootVessel(const PhantomScene& s, VesselKind kind) {
  for (const VesselTree& t : s.trees)
    for (const Vessel& v : t.vessels)
      if (v.kind == kind && v.parent_id == 0 && v.material == "blood") return &v;
  return nullptr;
}

// The centreline point and semi-axes of vessel v at y_L = y (clamped to its ends).
CentrelineNode NodeAtY(const Vessel& v, double y) {
  const auto& n = v.nodes;
  if (y <= n.front().p_L.y()) return n.front();
  for (size_t i = 1; i < n.size(); ++i)
    if (y <= n[i].p_L.y()) {
      const double f = (y - n[i - 1].p_L.y()) / std::max(1e-12, n[i].p_L.y() - n[i - 1].p_L.y());
      CentrelineNode c;
      c.p_L = n[i - 1].p_L + f * (n[i].p_L - n[i - 1].p_L);
      c.semi_width_m = n[i - 1].semi_width_m + f * (n[i].semi_width_m - n[i - 1].semi_width_m);
      c.semi_height_m = n[i - 1].semi_height_m + f * (n[i].semi_height_m - n[i - 1].semi_height_m);
      return c;
    }
  return n.back();
}

// True if the ellipsoid grown by `clearance` keeps clear of every lumen (sampled surface and
// centre, y-slices limited to [y0, y1]).
bool ClearOfVessels(const Phantom& ph, const LookalikeEllipsoid& e, double clearance, double y0, double y1) {
  if (ph.SignedDistance(e.centre_L) < clearance) return false;
  const double ylo = std::max(y0, e.centre_L.y() - e.semi_axes_m.y());
  const double yhi = std::min(y1, e.centre_L.y() + e.semi_axes_m.y());
  const int ny = std::max(2, static_cast<int>((yhi - ylo) / (2 * kMm)) + 1);
  for (int iy = 0; iy < ny; ++iy) {
    const double y = ylo + (yhi - ylo) * iy / (ny - 1);
    const double fy = (y - e.centre_L.y()) / e.semi_axes_m.y();
    const double r = std::sqrt(std::max(0.0, 1 - fy * fy));
    for (int k = 0; k < 12; ++k) {
      const double a = 2 * M_PI * k / 12;
      const Eigen::Vector3d p(e.centre_L.x() + r * e.semi_axes_m.x() * std::cos(a), y,
                              e.centre_L.z() + r * e.semi_axes_m.z() * std::sin(a));
      if (ph.SignedDistance(p) < clearance) return false;
    }
  }
  return true;
}

}  // namespace

bool LookalikeEllipsoid::Contains(const Eigen::Vector3d& p) const {
  return (p - centre_L).cwiseQuotient(semi_axes_m).squaredNorm() < 1;
}

Lookalikes PlaceLookalikes(const Phantom& ph, const LookalikesConfig& c, double wall_m, uint64_t seed) {
  Lookalikes out;
  const PhantomScene& s = ph.scene();
  const Vessel* artery = RootVessel(s, VesselKind::kArtery);
  if (artery == nullptr) return out;  // a gel phantom: no anatomy around the vessels
  const Vessel* vein = RootVessel(s, VesselKind::kVein);
  std::mt19937_64 rng(seed ^ 0x6c6f6f6b616c696bULL);
  const double y0 = std::max(s.scan_y_min_m, ph.mesh_extent().y_min_m);
  const double y1 = std::min(s.scan_y_max_m, ph.mesh_extent().y_max_m);
  const double ymid = 0.5 * (y0 + y1);
  const CentrelineNode a_mid = NodeAtY(*artery, ymid);
  // Medial is the vein's side of the artery (docs/frames.md: right leg, -x_L or +x_L).
  const double medial = vein != nullptr && NodeAtY(*vein, ymid).p_L.x() < a_mid.p_L.x() ? -1.0 : 1.0;
  const double skin = LayerBottom(s, "skin"), fat = LayerBottom(s, "fat");

  // Lymph nodes: hypoechoic ovals in the subcutaneous fat over and medial of the vessels, each
  // with an eccentric fatty hilum.
  for (int n = 0; n < c.lymph_nodes; ++n) {
    const Eigen::Vector3d semi(0.8 * c.node_short_axis_mm * kMm, 0.5 * c.node_long_axis_mm * kMm,
                               0.5 * c.node_short_axis_mm * kMm);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const double y = y0 + Uniform(&rng) * (y1 - y0);
      const double ref_x = vein != nullptr ? NodeAtY(*vein, y).p_L.x() : a_mid.p_L.x();
      const double x = ref_x + medial * (Uniform(&rng) * 14 - 4) * kMm;
      const double room = std::max(0.0, fat - skin - 2 * semi.z() - 1 * kMm);
      const double depth = skin + semi.z() + 0.5 * kMm + Uniform(&rng) * room;
      const LookalikeEllipsoid node{{x, y, -depth}, semi, Tissue::kLymphNode};
      bool overlaps = false;
      for (const LookalikeEllipsoid& e : out.ellipsoids)
        if (std::abs(e.centre_L.x() - x) < e.semi_axes_m.x() + semi.x() + kMm &&
            std::abs(e.centre_L.y() - y) < e.semi_axes_m.y() + semi.y() + kMm &&
            std::abs(e.centre_L.z() + depth) < e.semi_axes_m.z() + semi.z() + kMm)
          overlaps = true;
      if (overlaps || !ClearOfVessels(ph, node, wall_m + 1 * kMm, y0 - semi.y(), y1 + semi.y())) continue;
      out.ellipsoids.push_back(node);
      const Eigen::Vector3d hc(x + 0.2 * semi.x() * medial, y, -depth - 0.3 * semi.z());
      out.ellipsoids.push_back({hc, semi.cwiseProduct(Eigen::Vector3d(0.45, 0.6, 0.35)), Tissue::kNodeHilum});
      break;
    }
  }

  // Femoral nerve: a flat band lateral to the CFA at its depth, tapering (an ellipsoid) from
  // above the scan to the arterial bifurcation: the nerve divides a few centimetres below the
  // inguinal ligament, and the PFA runs laterally below it.
  if (c.femoral_nerve) {
    const double y_end = std::min(y1, artery->nodes.back().p_L.y());
    const double y_start = y0 - 0.02;
    if (y_end > y0) {
      const double yc = 0.5 * (y_start + y_end);
      const CentrelineNode a_c = NodeAtY(*artery, std::max(y0, yc));
      const Eigen::Vector3d semi(0.5 * c.nerve_width_mm * kMm, 0.5 * (y_end - y_start), 0.5 * c.nerve_thickness_mm * kMm);
      for (int attempt = 0; attempt < 6; ++attempt) {
        const double gap = (2 + 2 * attempt) * kMm;
        const double x = a_c.p_L.x() - medial * (a_c.semi_width_m + wall_m + gap + semi.x());
        const LookalikeEllipsoid nerve{{x, yc, a_c.p_L.z()}, semi, Tissue::kNerve};
        if (ClearOfVessels(ph, nerve, wall_m + 1 * kMm, y0, y1)) {
          out.ellipsoids.insert(out.ellipsoids.begin(), nerve);
          break;
        }
      }
    }
  }

  // Fascia: the fascia lata at the fat/muscle boundary and an intermuscular sheet below the CFA.
  if (c.fascia && fat > 0) {
    const double t = c.fascia_thickness_mm * kMm;
    out.sheets.push_back({fat, fat + t});
    const double deep = -a_mid.p_L.z() + a_mid.semi_height_m + 8 * kMm;
    out.sheets.push_back({deep, deep + t});
  }
  return out;
}

FrameDeformation ComputeFrameDeformation(const Phantom& ph, const RealismConfig& config,
                                         const Eigen::Isometry3d& X_LI, double t_s, double force_n,
                                         double aperture_m) {
  FrameDeformation def;
  def.X_LI = X_LI;
  def.force_n = force_n;
  if (!config.enabled) return def;
  def.artery_factor = ArterialDiameterFactor(config.pulsation, t_s);
  const Eigen::Vector3d n = X_LI.linear().col(2), p0 = X_LI.translation();
  const Eigen::Isometry3d X_IL = X_LI.inverse();
  const PhantomScene& s = ph.scene();
  struct Crossing {
    double x, y, r, bottom;
  };
  for (int ti = 0; ti < static_cast<int>(s.trees.size()); ++ti) {
    const VesselTree& tree = s.trees[ti];
    if (tree.vessels.empty() || tree.vessels[0].material != "blood") continue;  // gel phantoms
    const bool artery = tree.vessels[0].kind == VesselKind::kArtery;
    if (artery && def.artery_factor == 1) continue;
    if (!artery && !config.compression.enabled) continue;
    // Centreline crossings of the image plane.
    std::vector<Crossing> xs;
    for (const Vessel& v : tree.vessels)
      for (size_t i = 1; i < v.nodes.size(); ++i) {
        const CentrelineNode &a = v.nodes[i - 1], &b = v.nodes[i];
        const double sa = n.dot(a.p_L - p0), sb = n.dot(b.p_L - p0);
        if (sa * sb > 0 || sa == sb) continue;
        const double f = sa / (sa - sb);
        const Eigen::Vector3d p = a.p_L + f * (b.p_L - a.p_L);
        const double w = a.semi_width_m + f * (b.semi_width_m - a.semi_width_m);
        const double h = a.semi_height_m + f * (b.semi_height_m - a.semi_height_m);
        const double cosang = std::max(0.2, std::abs((b.p_L - a.p_L).normalized().dot(n)));
        const Eigen::Vector3d c_I = X_IL * p;
        xs.push_back({c_I.x(), c_I.y(), std::max(w, h) / cosang + tree.blend_m + 0.5 * kMm, c_I.y() + h});
      }
    // Clusters: crossings whose discs overlap (union-find).
    std::vector<int> parent(xs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (size_t i = 0; i < xs.size(); ++i)
      for (size_t j = i + 1; j < xs.size(); ++j)
        if (std::hypot(xs[i].x - xs[j].x, xs[i].y - xs[j].y) < xs[i].r + xs[j].r) parent[find(i)] = find(j);
    for (size_t root = 0; root < xs.size(); ++root) {
      if (find(root) != static_cast<int>(root)) continue;
      LumenCluster c;
      c.tree = ti;
      c.x_min = c.y_min = 1e9;
      c.x_max = c.y_max = -1e9;
      double sx = 0, sy = 0, bottom = -1e9;
      int count = 0;
      for (size_t i = 0; i < xs.size(); ++i) {
        if (find(i) != static_cast<int>(root)) continue;
        c.x_min = std::min(c.x_min, xs[i].x - xs[i].r);
        c.x_max = std::max(c.x_max, xs[i].x + xs[i].r);
        c.y_min = std::min(c.y_min, xs[i].y - xs[i].r);
        c.y_max = std::max(c.y_max, xs[i].y + xs[i].r);
        sx += xs[i].x;
        sy += xs[i].y;
        bottom = std::max(bottom, xs[i].bottom);
        ++count;
      }
      c.anchor_x = sx / count;
      if (artery) {
        c.anchor_y = sy / count;
        c.scale_x = c.scale_y = def.artery_factor;
      } else {
        c.anchor_y = bottom;
        const double depth = -(X_LI * Eigen::Vector3d(c.anchor_x, sy / count, 0)).z();
        const VeinShape shape = VeinCompression(config.compression, force_n, aperture_m, depth);
        c.scale_x = shape.width_factor;
        c.scale_y = std::max(shape.height_factor, 1e-3);
        c.closed = shape.closed;
      }
      if (!c.Identity()) def.clusters.push_back(c);
    }
  }
  return def;
}

RealisticScene::RealisticScene(const PhantomAcousticScene& base, const Lookalikes& lookalikes,
                               const FrameDeformation& deformation)
    : base_(base), lookalikes_(lookalikes), deformation_(deformation) {}

void RealisticScene::CastRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_dist,
                             std::vector<Interface>* out) const {
  base_.CastRayWith(&lookalikes_, &deformation_, o, d, max_dist, out);
}

Tissue RealisticScene::TissueAt(const Eigen::Vector3d& p) const {
  return base_.TissueAtWith(&lookalikes_, &deformation_, p);
}

int RealisticScene::LabelAt(const Eigen::Vector3d& p) const { return base_.LabelAtWith(&deformation_, p); }

cv::Mat RealisticScene::LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double sx,
                                  double sy) const {
  return base_.LabelMaskWith(&deformation_, X_LI, width, height, sx, sy);
}

}  // namespace bifurc
