#include "sim/ultrasound/phantom_scene.h"

#include <algorithm>
#include <cmath>

#include "pipeline/check.h"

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

Tissue PhantomAcousticScene::SurroundingTissueAt(const Eigen::Vector3d& p) const {
  const PhantomScene& scene = phantom_.scene();
  for (const SphereStructure& s : scene.plaques)
    if ((p - s.centre_L).squaredNorm() < s.radius_m * s.radius_m) return StructureTissue(s.id);
  for (const SphereStructure& s : scene.bones)
    if ((p - s.centre_L).squaredNorm() < s.radius_m * s.radius_m) return StructureTissue(s.id);
  const double depth = -p.z();
  if (depth < 0) return depth >= -gel_layer_m_ ? Tissue::kGel : Tissue::kAir;
  for (const TissueLayer& l : scene.layers)
    if (depth >= l.top_depth_m && depth < l.bottom_depth_m) return StructureTissue(l.id);
  return scene.layers.empty() ? Tissue::kMuscle : StructureTissue(scene.layers.back().id);
}

bool PhantomAcousticScene::NearVessels(const Eigen::Vector3d& p) const {
  return vessel_box_.contains(p);
}

Tissue PhantomAcousticScene::TissueAt(const Eigen::Vector3d& p) const {
  if (!NearVessels(p)) return SurroundingTissueAt(p);
  const int label = phantom_.LabelAt(p);
  if (label != 0) return StructureTissue(label);
  if (wall_m_ > 0) {
    const double sd = phantom_.SignedDistance(p);
    if (sd >= 0 && sd < wall_m_) return Tissue::kVesselWall;
  }
  return SurroundingTissueAt(p);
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
  out->clear();
  // Every phantom surface (plus wall boundaries a little beyond the range).
  const double reach = max_dist + 3 * wall_m_;
  const std::vector<RayHit> hits = phantom_.CastRay(o, d, reach, kRayAll);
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
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });

  // Initial state at the origin, then one tissue per segment between events.
  const int label0 = NearVessels(o) ? phantom_.LabelAt(o) : 0;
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
    return SurroundingTissueAt(o + t * d);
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

}  // namespace bifurc
