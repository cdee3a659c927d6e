#include "sim/ultrasound/phantom_scene.h"

#include <algorithm>
#include <cmath>

#include "phantoms/scanline_labeller.h"
#include "pipeline/core/check.h"
#include "sim/ultrasound/frame_deformation.h"

namespace bifurc {

Tissue TissueFromPhantomMaterial(const std::string& material, const std::string& context) {
  if (material == "calcified_plaque") return Tissue::kPlaque;
  return TissueFromName(material, context);
}

PhantomAcousticScene::PhantomAcousticScene(const Phantom& phantom, double wall_m, double gel_layer_m)
    : phantom_(phantom), wall_m_(wall_m), gel_layer_m_(gel_layer_m) {
  for (const StructureInfo& s : phantom_.structures())
    tissue_of_structure_[s.id] =
        TissueFromPhantomMaterial(s.material, "phantom structure " + std::to_string(s.id) + " (" + s.name + ")");
  // Points outside the vessel bounds (grown by the wall) need no mesh queries.
  const Eigen::AlignedBox3d b = phantom_.vessel_bounds();
  if (!b.isEmpty()) {
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(wall_m_ + 1e-4);
    vessel_box_ = Eigen::AlignedBox3d(b.min() - grow, b.max() + grow);
  }
}

Tissue PhantomAcousticScene::StructureTissue(int id) const {
  const auto it = tissue_of_structure_.find(id);
  BIFURC_CHECK_MSG(it != tissue_of_structure_.end(), "no structure " << id);
  return it->second;
}

Tissue PhantomAcousticScene::SurroundingTissueAt(const Eigen::Vector3d& p, const Lookalikes* look) const {
  const PhantomScene& scene = phantom_.scene();
  for (const SphereStructure& s : scene.plaques)
    if ((p - s.centre_L).squaredNorm() < s.radius_m * s.radius_m) return StructureTissue(s.id);
  for (const SphereStructure& s : scene.bones)
    if ((p - s.centre_L).squaredNorm() < s.radius_m * s.radius_m) return StructureTissue(s.id);
  const double depth = -p.z();
  if (depth < 0) return depth >= -gel_layer_m_ ? Tissue::kGel : Tissue::kAir;
  if (look != nullptr) {
    for (auto it = look->ellipsoids.rbegin(); it != look->ellipsoids.rend(); ++it)
      if (it->Contains(p)) return it->tissue;
    for (const FasciaSheet& f : look->sheets)
      if (depth >= f.top_depth_m && depth < f.bottom_depth_m) return Tissue::kFascia;
  }
  for (const TissueLayer& l : scene.layers)
    if (depth >= l.top_depth_m && depth < l.bottom_depth_m) return StructureTissue(l.id);
  return scene.layers.empty() ? Tissue::kMuscle : StructureTissue(scene.layers.back().id);
}

bool PhantomAcousticScene::NearVessels(const Eigen::Vector3d& p) const {
  return vessel_box_.contains(p);
}

Tissue PhantomAcousticScene::TissueAt(const Eigen::Vector3d& p) const {
  return TissueAtWith(nullptr, nullptr, p);
}

Tissue PhantomAcousticScene::TissueAtWith(const Lookalikes* look, const FrameDeformation* def,
                                          const Eigen::Vector3d& p) const {
  if (def != nullptr && def->Any()) {
    const int label = LabelAtWith(def, p);
    if (label != 0) return StructureTissue(label);
    if (wall_m_ > 0 && NearVessels(p)) {
      const double sd = phantom_.SignedDistance(p);
      if (sd >= 0 && sd < wall_m_) return Tissue::kVesselWall;
    }
    return SurroundingTissueAt(p, look);
  }
  if (!NearVessels(p)) return SurroundingTissueAt(p, look);
  const int label = phantom_.LabelAt(p);
  if (label != 0) return StructureTissue(label);
  if (wall_m_ > 0) {
    const double sd = phantom_.SignedDistance(p);
    if (sd >= 0 && sd < wall_m_) return Tissue::kVesselWall;
  }
  return SurroundingTissueAt(p, look);
}

namespace {
// One event along the ray: a structure surface, a wall boundary or the gel/air plane.
struct Event {
  double t;
  Eigen::Vector3d n;
  int lumen_delta = 0;  // +1 entering a lumen, -1 leaving
  int wall_delta = 0;   // +1 entering wall tissue, -1 leaving
  Tissue lumen_tissue = Tissue::kBlood;
};
}  // namespace

void PhantomAcousticScene::CastRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_dist,
                                   std::vector<Interface>* out) const {
  CastRayWith(nullptr, nullptr, o, d, max_dist, out);
}

void PhantomAcousticScene::CastRayWith(const Lookalikes* look, const FrameDeformation* def,
                                       const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_dist,
                                       std::vector<Interface>* out) const {
  out->clear();
  // Every phantom surface (plus wall boundaries a little beyond the range).
  const double reach = max_dist + 3 * wall_m_;
  const std::vector<RayHit> hits = VesselHits(def, o, d, reach, kRayAll);
  std::vector<Event> events;
  events.reserve(hits.size() * 2 + 1);
  for (size_t k = 0; k < hits.size(); ++k) {
    const RayHit& h = hits[k];
    Event e{h.distance_m, h.normal_L};
    const StructureInfo& info = phantom_.structure(h.structure_id);
    if (info.kind == StructureKind::kVessel) {
      e.lumen_delta = h.entering ? 1 : -1;
      e.lumen_tissue = StructureTissue(h.structure_id);
      if (wall_m_ > 0) {
        // The wall lies outside the lumen: before an entry, after an exit, clipped halfway to
        // the neighbouring crossing.
        const double c = std::max(std::abs(h.normal_L.dot(d)), 1.0 / 3);
        const double w = wall_m_ / c;
        Event wall{0, h.normal_L};
        if (h.entering) {
          const double prev = k > 0 ? hits[k - 1].distance_m : 0.0;
          wall.t = std::max(h.distance_m - w, 0.5 * (prev + h.distance_m));
          wall.wall_delta = 1;
          e.wall_delta = -1;
        } else {
          const double next = k + 1 < hits.size() ? hits[k + 1].distance_m : h.distance_m + w;
          wall.t = std::min(h.distance_m + w, 0.5 * (h.distance_m + next));
          wall.wall_delta = -1;
          e.wall_delta = 1;
        }
        events.push_back(wall);
      }
    }
    events.push_back(e);
  }
  // The gel/air plane above the skin.
  if (std::abs(d.z()) > 1e-12) {
    const double t = (gel_layer_m_ - o.z()) / d.z();
    if (t > 0) events.push_back({t, Eigen::Vector3d::UnitZ()});
  }
  // Look-alike surfaces: ellipsoids (x' = (p - c) / semi-axes: a unit sphere) and fascia planes.
  if (look != nullptr) {
    for (const LookalikeEllipsoid& e : look->ellipsoids) {
      const Eigen::Vector3d oc = (o - e.centre_L).cwiseQuotient(e.semi_axes_m);
      const Eigen::Vector3d dd = d.cwiseQuotient(e.semi_axes_m);
      const double A = dd.squaredNorm(), B = oc.dot(dd), C = oc.squaredNorm() - 1;
      const double disc = B * B - A * C;
      if (disc <= 0) continue;
      const double sq = std::sqrt(disc);
      for (const double t : {(-B - sq) / A, (-B + sq) / A}) {
        if (t <= 0 || t > reach) continue;
        const Eigen::Vector3d q = (oc + t * dd).cwiseQuotient(e.semi_axes_m);
        events.push_back({t, q.normalized()});
      }
    }
    if (std::abs(d.z()) > 1e-12)
      for (const FasciaSheet& f : look->sheets)
        for (const double depth : {f.top_depth_m, f.bottom_depth_m}) {
          const double t = (-depth - o.z()) / d.z();
          if (t > 0 && t <= reach) events.push_back({t, Eigen::Vector3d::UnitZ()});
        }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });

  // Initial state at the origin, then one tissue per segment between events.
  const int label0 = NearVessels(o) ? LabelAtWith(def, o) : 0;
  int lumen = label0 != 0 ? 1 : 0;
  Tissue lumen_tissue = lumen ? StructureTissue(label0) : Tissue::kBlood;
  int wall = 0;
  if (!lumen && wall_m_ > 0 && NearVessels(o)) {
    const double sd = phantom_.SignedDistance(o);
    wall = sd >= 0 && sd < wall_m_ ? 1 : 0;
  }
  auto tissue_of = [&](double t) {
    if (lumen > 0) return lumen_tissue;
    if (wall > 0) return Tissue::kVesselWall;
    return SurroundingTissueAt(o + t * d, look);
  };
  Tissue current = tissue_of(1e-9);
  for (size_t k = 0; k < events.size(); ++k) {
    const Event& e = events[k];
    if (e.t > max_dist) break;
    lumen = std::max(0, lumen + e.lumen_delta);
    wall = std::max(0, wall + e.wall_delta);
    if (e.lumen_delta > 0) lumen_tissue = e.lumen_tissue;
    if (k + 1 < events.size() && events[k + 1].t - e.t < 1e-9) continue;  // coincident events
    const double next = k + 1 < events.size() ? std::min(events[k + 1].t, max_dist) : max_dist;
    const Tissue after = tissue_of(0.5 * (e.t + std::max(next, e.t + 1e-9)));
    if (after != current && e.t > 0) out->push_back({e.t, e.n, current, after});
    current = after;
  }
}


namespace {

// The inverse of a cluster's image-plane affine map: deformed -> rest (image coordinates).
Eigen::Vector3d Undeform(const LumenCluster& c, const Eigen::Vector3d& p_I) {
  return {c.anchor_x + (p_I.x() - c.anchor_x) / c.scale_x, c.anchor_y + (p_I.y() - c.anchor_y) / c.scale_y, p_I.z()};
}

// The first deformed cluster of `tree` whose rest bounds hold the rest point p_I, else -1.
int OwnerCluster(const FrameDeformation& def, int tree, const Eigen::Vector3d& p_I) {
  for (size_t k = 0; k < def.clusters.size(); ++k)
    if (def.clusters[k].tree == tree && def.clusters[k].Holds(p_I.x(), p_I.y())) return static_cast<int>(k);
  return -1;
}

}  // namespace

std::vector<RayHit> PhantomAcousticScene::VesselHits(const FrameDeformation* def, const Eigen::Vector3d& o,
                                                     const Eigen::Vector3d& d, double max_dist, unsigned targets,
                                                     std::vector<int>* cluster) const {
  std::vector<RayHit> hits = phantom_.CastRay(o, d, max_dist, targets);
  if (def == nullptr || !def->Any()) {
    if (cluster != nullptr) cluster->assign(hits.size(), -1);
    return hits;
  }
  const Eigen::Isometry3d X_IL = def->X_LI.inverse();
  const Eigen::Matrix3d R = def->X_LI.linear();
  std::vector<std::pair<RayHit, int>> kept;
  kept.reserve(hits.size() + 8);
  // Rest crossings outside every deformed cluster.
  for (const RayHit& h : hits)
    if (h.tree < 0 || OwnerCluster(*def, h.tree, X_IL * h.point_L) < 0) kept.push_back({h, -1});
  // Each deformed cluster: the rest crossings along the mapped ray, mapped back.
  const Eigen::Vector3d o_I = X_IL * o, d_I = R.transpose() * d;
  for (size_t k = 0; k < def->clusters.size(); ++k) {
    const LumenCluster& c = def->clusters[k];
    if (c.closed || !(targets & kRayVessels)) continue;
    const Eigen::Vector3d o_r_I = Undeform(c, o_I);
    const Eigen::Vector3d d_r_I(d_I.x() / c.scale_x, d_I.y() / c.scale_y, d_I.z());
    // A scanline (along y_I) that misses the cluster's rest bounds needs no cast.
    if (std::abs(d_r_I.x()) < 1e-12 && (o_r_I.x() < c.x_min || o_r_I.x() > c.x_max)) continue;
    const double len = d_r_I.norm();
    const Eigen::Vector3d o_r = def->X_LI * o_r_I, d_r = R * (d_r_I / len);
    const double reach = std::isfinite(max_dist) ? max_dist * len : max_dist;
    for (RayHit h : phantom_.CastRay(o_r, d_r, reach, kRayVessels, c.tree)) {
      if (h.tree != c.tree || OwnerCluster(*def, h.tree, X_IL * h.point_L) != static_cast<int>(k)) continue;
      const double t = h.distance_m / len;
      if (t <= 0 || t > max_dist) continue;
      Eigen::Vector3d n_I = R.transpose() * h.normal_L;
      n_I = Eigen::Vector3d(n_I.x() / c.scale_x, n_I.y() / c.scale_y, n_I.z()).normalized();
      h.normal_L = R * n_I;
      h.distance_m = t;
      h.point_L = o + t * d;
      kept.push_back({h, static_cast<int>(k)});
    }
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto& a, const auto& b) { return a.first.distance_m < b.first.distance_m; });
  hits.clear();
  if (cluster != nullptr) cluster->clear();
  for (const auto& [h, k] : kept) {
    hits.push_back(h);
    if (cluster != nullptr) cluster->push_back(k);
  }
  return hits;
}

int PhantomAcousticScene::LabelAtWith(const FrameDeformation* def, const Eigen::Vector3d& p) const {
  if (def == nullptr || !def->Any()) return phantom_.LabelAt(p);
  const Eigen::Isometry3d X_IL = def->X_LI.inverse();
  const Eigen::Vector3d p_I = X_IL * p;
  // Inside a deformed lumen: the label of its rest point.
  for (size_t k = 0; k < def->clusters.size(); ++k) {
    const LumenCluster& c = def->clusters[k];
    if (c.closed) continue;
    const Eigen::Vector3d q_I = Undeform(c, p_I);
    if (!c.Holds(q_I.x(), q_I.y())) continue;
    const int label = phantom_.LabelAt(def->X_LI * q_I);
    if (label != 0 && phantom_.structure(label).tree == c.tree &&
        OwnerCluster(*def, c.tree, q_I) == static_cast<int>(k))
      return label;
  }
  // Elsewhere the rest label, unless that lumen belongs to a deformed cluster.
  const int label = phantom_.LabelAt(p);
  if (label == 0 || OwnerCluster(*def, phantom_.structure(label).tree, p_I) >= 0) return 0;
  return label;
}

cv::Mat PhantomAcousticScene::LabelMaskWith(const FrameDeformation* def, const Eigen::Isometry3d& X_LI,
                                            int width, int height, double sx, double sy) const {
  if (def == nullptr || !def->Any()) return phantom_.LabelMask(X_LI, width, height, sx, sy);
  BIFURC_CHECK_MSG(width > 0 && height > 0 && sx > 0 && sy > 0, "mask size or spacing");
  cv::Mat mask(height, width, CV_16UC1, cv::Scalar(0));
  const Eigen::Vector3d d = X_LI.linear().col(1).normalized();
  const Eigen::Isometry3d X_IL = def->X_LI.inverse();
  phantom_.PrepareSlice(X_LI);
  ScanlineLabeller labeller(phantom_.scene(), height, sy);
  std::vector<int> owner;
  for (int u = 0; u < width; ++u) {
    const Eigen::Vector3d o = X_LI * Eigen::Vector3d(u * sx, 0, 0);
    // The same crossings as the image's scanlines (the whole ray, as Phantom::LabelMask).
    const std::vector<RayHit> hits =
        VesselHits(def, o, d, std::numeric_limits<double>::infinity(), kRayVessels, &owner);
    if (hits.empty()) continue;
    labeller.Walk(hits, [&](const ScanlineRun& run) {
      // The deformed cluster the ray entered the tree through (-1: none).
      const int kc = run.entry_hit >= 0 ? owner[run.entry_hit] : -1;
      for (int v = run.v0; v <= run.v1; ++v) {
        int label = run.entry_label;
        if (!run.single || label == 0) {
          // The label of the rest point (junction lumens: the nearest vessel there).
          Eigen::Vector3d q_I = X_IL * (o + (v * sy) * d);
          if (kc >= 0) q_I = Undeform(def->clusters[kc], q_I);
          const int rest = phantom_.LabelAt(def->X_LI * q_I);
          if (rest != 0) label = rest;
          if (label == 0)
            label = run.exit_label != 0 ? run.exit_label : phantom_.scene().trees[run.tree].vessels[0].id;
        }
        mask.at<uint16_t>(v, u) = static_cast<uint16_t>(label);
      }
    });
  }
  return mask;
}

}  // namespace bifurc
