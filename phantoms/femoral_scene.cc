#include "phantoms/femoral_scene.h"

#include <cmath>
#include <sstream>
#include <type_traits>

#include "phantoms/vessel_tree.h"
#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {
namespace {

constexpr double kMm = 1e-3;
using internal::kDeg;

double Uniform01(std::mt19937_64* rng) { return UniformNonzero01((*rng)()); }  // in (0, 1)

template <typename T, typename A, typename = void>
struct HasSerialize : std::false_type {};
template <typename T, typename A>
struct HasSerialize<T, A, std::void_t<decltype(std::declval<T&>().Serialize(std::declval<A*>()))>>
    : std::true_type {};

// Visits every Distribution of a config in declaration order.
template <typename Fn>
class DistributionVisitor {
 public:
  explicit DistributionVisitor(Fn fn) : fn_(fn) {}
  static Range ParentRange() { return {}; }
  template <typename T>
  void Visit(const char*, T* value, const char* = "", Range = Range::Any()) {
    if constexpr (std::is_same_v<T, Distribution>) {
      fn_(value);
    } else if constexpr (HasSerialize<T, DistributionVisitor>::value) {
      value->Serialize(this);
    }
  }

 private:
  Fn fn_;
};

template <typename Fn>
void ForEachDistribution(PhantomConfig* c, Fn fn) {
  DistributionVisitor<Fn> v(fn);
  c->Serialize(&v);
}

std::string Mm(double m) {
  std::ostringstream os;
  os.precision(4);
  os << m / kMm;
  return os.str();
}

// Frame helpers: the deviation direction of a branch around axis t (0 deep, 90 lateral,
// 180 anterior, 270 medial; lateral is +x_L in the right-leg scene).
Eigen::Vector3d Deviation(const Eigen::Vector3d& t, double azimuth_rad) {
  Eigen::Vector3d deep = -Eigen::Vector3d::UnitZ();
  deep = (deep - deep.dot(t) * t).normalized();
  const Eigen::Vector3d lateral = t.cross(deep).normalized() * -1.0;  // = +x_L for t = +y_L
  return std::cos(azimuth_rad) * deep + std::sin(azimuth_rad) * lateral;
}

Eigen::Vector3d Branch(const Eigen::Vector3d& t, double angle_rad, double azimuth_rad) {
  return (std::cos(angle_rad) * t + std::sin(angle_rad) * Deviation(t, azimuth_rad)).normalized();
}

// A straight vessel from a to b, nodes every `step` (so the tortuosity field can bend it).
Vessel StraightVessel(int id, const std::string& name, VesselKind kind, const std::string& mat,
                      int parent, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double semi_w, double semi_h, double step) {
  Vessel v{id, name, kind, mat, parent, {}};
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = 0; i <= n; ++i) v.nodes.push_back({a + (b - a) * (double(i) / n), semi_w, semi_h});
  return v;
}

// Samples of a vessel's lumen surface: every `step` along each segment, `k` angles.
struct SurfaceSample {
  Eigen::Vector3d p;
  int vessel_id;
};
std::vector<SurfaceSample> LumenSamples(const VesselTree& tree, double step, int k) {
  std::vector<SurfaceSample> out;
  for (const Vessel& v : tree.vessels) {
    for (size_t i = 0; i + 1 < v.nodes.size(); ++i) {
      const CentrelineNode& a = v.nodes[i];
      const CentrelineNode& b = v.nodes[i + 1];
      const Eigen::Vector3d t = (b.p_L - a.p_L).normalized();
      const Eigen::Vector3d w = t.cross(Eigen::Vector3d::UnitZ()).normalized();
      const Eigen::Vector3d h = w.cross(t);
      const int n = std::max(1, static_cast<int>(std::ceil((b.p_L - a.p_L).norm() / step)));
      for (int s = 0; s < n; ++s) {
        const double f = double(s) / n;
        const Eigen::Vector3d c = a.p_L + f * (b.p_L - a.p_L);
        const double aw = a.semi_width_m + f * (b.semi_width_m - a.semi_width_m);
        const double ah = a.semi_height_m + f * (b.semi_height_m - a.semi_height_m);
        for (int j = 0; j < k; ++j) {
          const double ang = 2 * M_PI * j / k;
          out.push_back({c + aw * std::cos(ang) * w + ah * std::sin(ang) * h, v.id});
        }
      }
    }
  }
  return out;
}

const Vessel& VesselById(const VesselTree& tree, int id) {
  for (const Vessel& v : tree.vessels)
    if (v.id == id) return v;
  BIFURC_CHECK_MSG(false, "no vessel " << id);
}

}  // namespace

std::mt19937_64 PhantomRng(uint64_t scenario_seed) {
  return std::mt19937_64(SplitMix64(scenario_seed ^ 0x7068616e746f6d73ull /* "phantoms" */));
}

double Draw(const Distribution& d, std::mt19937_64* rng) {
  if (d.sd <= 0 || d.min >= d.max) return std::clamp(d.mean, d.min, d.max);
  for (int i = 0; i < 1000; ++i) {
    const double u1 = Uniform01(rng), u2 = Uniform01(rng);
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    const double x = d.mean + d.sd * z;
    if (x >= d.min && x <= d.max) return x;
  }
  return std::clamp(d.mean, d.min, d.max);
}

PhantomConfig DrawParameters(const PhantomConfig& config, std::mt19937_64* rng) {
  PhantomConfig out = config;
  ForEachDistribution(&out, [rng](Distribution* d) { *d = Distribution::Fixed(Draw(*d, rng)); });
  return out;
}

bool HasRandomParameters(const PhantomConfig& config) {
  PhantomConfig copy = config;
  bool any = false;
  ForEachDistribution(&copy, [&any](Distribution* d) { any = any || (d->sd > 0 && d->min < d->max); });
  return any;
}

namespace {

// The venous tree: CFV parallel to the CFA, medial (-x_L) and deeper; FV continues it past the
// saphenofemoral junction S; the GSV leaves S anteromedially and levels off subcutaneously.
// `p_lig` is the CFA at the ligament, `t_cfa` its direction, `junction` the arterial junction.
VesselTree VenousTree(const PhantomConfig& c, const Eigen::Vector3d& p_lig, const Eigen::Vector3d& t_cfa,
                      const Eigen::Vector3d& junction, double y0, double y1, double step) {
  const VeinConfig& vc = c.vein;
  const GeometryConfig& gc = c.geometry;
  const double vw = 0.5 * vc.cfv_width_mm.mean * kMm;
  const double vh = vw * vc.aspect_ratio.mean;
  const Eigen::Vector3d v_lig =
      p_lig + Eigen::Vector3d(-vc.medial_offset_mm.mean * kMm, 0, -vc.depth_offset_mm.mean * kMm);
  const Eigen::Vector3d cfv_start = v_lig + t_cfa * (y0 / t_cfa.y());
  const double sfj_y = junction.y() + vc.sfj_offset_mm.mean * kMm;
  if (sfj_y <= y0 + 10 * kMm || sfj_y >= y1 - 10 * kMm)
    throw InputError("phantom.vein.sfj_offset_mm: the saphenofemoral junction must lie at "
                     "least 10 mm inside the scene's y_L range (got " +
                     ValidationError::ToText(vc.sfj_offset_mm.mean) + ")");
  const Eigen::Vector3d sfj = v_lig + t_cfa * (sfj_y / t_cfa.y());
  const Eigen::Vector3d fv_end = v_lig + t_cfa * (y1 / t_cfa.y());
  const std::string& vmat = c.tissue.vein_material;
  VesselTree veins{"venous_tree", {}, {}, gc.junction_blend_mm * kMm};
  veins.vessels.push_back(StraightVessel(kCfvId, "CFV", VesselKind::kVein, vmat, 0, cfv_start,
                                         sfj, vw, vh, step));
  const double fr = vc.fv_width_ratio.mean, gr = vc.gsv_width_ratio.mean;
  veins.vessels.push_back(StraightVessel(kFvId, "FV", VesselKind::kVein, vmat, kCfvId, sfj,
                                         fv_end, vw * fr, vh * fr, step));
  // GSV: a rising segment to gsv_depth, then along +y_L to the distal end.
  const Eigen::Vector3d t_gsv =
      Branch(t_cfa, vc.gsv_angle_deg.mean * kDeg, vc.gsv_azimuth_deg.mean * kDeg);
  const double level_z = -vc.gsv_depth_mm.mean * kMm;
  if (t_gsv.z() <= 0.01 || sfj.z() >= level_z)
    throw InputError("phantom.vein.gsv_azimuth_deg: the great saphenous vein must rise from "
                     "the junction toward the skin (got " +
                     ValidationError::ToText(vc.gsv_azimuth_deg.mean) + ")");
  double rise_len = (level_z - sfj.z()) / t_gsv.z();
  rise_len = std::min(rise_len, (y1 - sfj.y()) / t_gsv.y());
  const Eigen::Vector3d bend = sfj + rise_len * t_gsv;
  Vessel gsv = StraightVessel(kGsvId, "GSV", VesselKind::kVein, vmat, kCfvId, sfj, bend,
                              vw * gr, vh * gr, step);
  if (bend.y() < y1 - step) {
    const Vessel tail = StraightVessel(0, "", VesselKind::kVein, vmat, 0, bend,
                                       Eigen::Vector3d(bend.x(), y1, bend.z()), vw * gr, vh * gr,
                                       step);
    gsv.nodes.insert(gsv.nodes.end(), tail.nodes.begin() + 1, tail.nodes.end());
  }
  veins.vessels.push_back(gsv);
  veins.junctions.push_back({"saphenofemoral_junction", kCfvId, {kFvId, kGsvId}});
  return veins;
}

// Tortuosity: one smooth displacement field of y_L applied to every node (zero at y_L = 0, so
// the frame-L origin stays above the CFA centreline).
struct Tortuosity {
  double amp = 0, lambda = 1;
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    return Eigen::Vector3d(p.x() + amp * std::sin(2 * M_PI * p.y() / lambda), p.y(),
                           p.z() + 0.5 * amp * std::sin(2 * M_PI * p.y() / (1.6 * lambda)));
  }
};

Tortuosity TortuosityOf(const GeometryConfig& gc) {
  return {gc.tortuosity_mm.mean * kMm, gc.tortuosity_wavelength_mm * kMm};
}

void ApplyTortuosity(const Tortuosity& displace, PhantomScene* scene) {
  if (displace.amp > 0)
    for (VesselTree& tree : scene->trees)
      for (Vessel& v : tree.vessels)
        for (CentrelineNode& n : v.nodes) n.p_L = displace(n.p_L);
}

}  // namespace

namespace {

// The CFA's axis: it passes the ligament point (0, 0, -depth) with its slope and ends at the
// junction J; its lumen's half-width and half-height.
struct ArterialAxis {
  Eigen::Vector3d p_lig, t_cfa, junction;
  double aw = 0, ah = 0;
};

// The arterial tree: CFA to the junction, SFA and PFA from it, ending at y1 (or the PFA's length).
VesselTree ArterialTree(const PhantomConfig& c, double y0, double y1, double step, ArterialAxis* axis) {
  const ArteryConfig& ac = c.artery;
  const double slope = ac.cfa_slope_deg.mean * kDeg;
  const Eigen::Vector3d t_cfa(0, std::cos(slope), -std::sin(slope));
  const Eigen::Vector3d p_lig(0, 0, -ac.cfa_depth_mm.mean * kMm);
  const Eigen::Vector3d cfa_start = p_lig + t_cfa * (y0 / t_cfa.y());
  const Eigen::Vector3d junction = p_lig + t_cfa * (ac.cfa_length_mm.mean * kMm);
  if (junction.y() >= y1)
    throw InputError("phantom.artery.cfa_length_mm: the bifurcation lies beyond "
                     "geometry.distal_extent_mm = " + Mm(y1) + " mm (got " +
                     Mm(ac.cfa_length_mm.mean * kMm) + ")");
  const double aw = 0.5 * ac.cfa_diameter_mm.mean * kMm;
  const double ah = aw * ac.aspect_ratio.mean;
  *axis = {p_lig, t_cfa, junction, aw, ah};
  const std::string& amat = c.tissue.artery_material;
  VesselTree arteries{"arterial_tree", {}, {}, c.geometry.junction_blend_mm * kMm};
  arteries.vessels.push_back(StraightVessel(kCfaId, "CFA", VesselKind::kArtery, amat, 0,
                                            cfa_start, junction, aw, ah, step));
  const Eigen::Vector3d t_sfa =
      Branch(t_cfa, ac.sfa_angle_deg.mean * kDeg, ac.sfa_azimuth_deg.mean * kDeg);
  const Eigen::Vector3d t_pfa =
      Branch(t_cfa, ac.pfa_angle_deg.mean * kDeg, ac.pfa_azimuth_deg.mean * kDeg);
  if (t_sfa.y() < 0.2 || t_pfa.y() < 0.2)
    throw InputError("phantom.artery.sfa_angle_deg: a branch must run distally (got " +
                     ValidationError::ToText(ac.sfa_angle_deg.mean) + ")");
  const double sfa_len = (y1 - junction.y()) / t_sfa.y();
  const double pfa_len = std::min(ac.pfa_length_mm.mean * kMm, (y1 - junction.y()) / t_pfa.y());
  const double rs = ac.sfa_diameter_ratio.mean, rp = ac.pfa_diameter_ratio.mean;
  arteries.vessels.push_back(StraightVessel(kSfaId, "SFA", VesselKind::kArtery, amat, kCfaId,
                                            junction, junction + sfa_len * t_sfa, aw * rs, ah * rs,
                                            step));
  arteries.vessels.push_back(StraightVessel(kPfaId, "PFA", VesselKind::kArtery, amat, kCfaId,
                                            junction, junction + pfa_len * t_pfa, aw * rp, ah * rp,
                                            step));
  arteries.junctions.push_back({"femoral_bifurcation", kCfaId, {kSfaId, kPfaId}});
  return arteries;
}

// The femoral head beneath the CFA, cranial of the bifurcation, and the plaque on the outside
// of the CFA wall, each when enabled.
void AddBoneAndPlaque(const PhantomConfig& c, const ArterialAxis& a, const Tortuosity& displace, PhantomScene* scene) {
  if (c.bone.enabled) {
    const double radius = 0.5 * c.bone.head_diameter_mm.mean * kMm;
    const double yh = a.junction.y() - c.bone.above_bifurcation_mm.mean * kMm;
    const Eigen::Vector3d above = displace(a.p_lig + a.t_cfa * (yh / a.t_cfa.y()));
    const Eigen::Vector3d centre(above.x(), yh,
                                 above.z() - c.bone.gap_below_artery_mm.mean * kMm - radius);
    scene->bones.push_back({kBoneId, "femoral_head", c.bone.material, centre, radius, 0});
  }
  if (c.plaque.enabled) {
    const double s = c.plaque.position_mm.mean * kMm;
    const double az = c.plaque.azimuth_deg.mean * kDeg;
    const Eigen::Vector3d axis = displace(a.junction + s * a.t_cfa);
    const Eigen::Vector3d dev = Deviation(a.t_cfa, az);
    // Lumen boundary along dev: the ellipse (aw along x_L, ah along the other normal).
    const double cx = std::sin(az), cz = std::cos(az);
    const double rb = 1.0 / std::sqrt((cx / a.aw) * (cx / a.aw) + (cz / a.ah) * (cz / a.ah));
    const double pr = 0.5 * c.plaque.diameter_mm.mean * kMm;
    scene->plaques.push_back(
        {kFirstPlaqueId, "plaque", c.plaque.material, axis + (rb + pr) * dev, pr, kCfaId});
  }
}

// Feasibility: the trees keep their distance, no lumen reaches the skin layer or the bone, the
// bifurcation (and the insertion range above it) lies within the imaging depth. Throws
// InputError naming the key that places the offending structure.
void CheckFeasible(const PhantomConfig& c, const PhantomScene& scene, const ArterialAxis& a,
                   const Tortuosity& displace) {
  const GeometryConfig& gc = c.geometry;
  const double y0 = scene.scan_y_min_m, y1 = scene.scan_y_max_m;
  const double step_check = 2 * kMm;
  if (scene.trees.size() == 2) {
    const TreeField fa(scene.trees[0]), fv(scene.trees[1]);
    double worst = std::numeric_limits<double>::infinity();
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    for (const auto& s : LumenSamples(scene.trees[1], step_check, 24)) {
      const double d = fa(s.p);
      if (d < worst) worst = d, where = s.p;
    }
    for (const auto& s : LumenSamples(scene.trees[0], step_check, 24)) {
      const double d = fv(s.p);
      if (d < worst) worst = d, where = s.p;
    }
    if (worst < gc.min_vessel_gap_mm * kMm)
      throw InputError("phantom.vein.medial_offset_mm: the arterial and venous lumen walls come " +
                       Mm(worst) + " mm close at y_L = " + Mm(where.y()) +
                       " mm, less than geometry.min_vessel_gap_mm = " +
                       ValidationError::ToText(gc.min_vessel_gap_mm) + " (got " +
                       ValidationError::ToText(c.vein.medial_offset_mm.mean) + ")");
  }
  const double skin = c.tissue.skin_thickness_mm.mean * kMm;
  const double top_allowed = -(skin + gc.min_depth_mm * kMm);
  for (const VesselTree& tree : scene.trees) {
    for (const auto& s : LumenSamples(tree, step_check, 24)) {
      if (s.p.y() < y0 || s.p.y() > y1) continue;
      if (s.p.z() > top_allowed) {
        const char* key = s.vessel_id == kGsvId   ? "phantom.vein.gsv_depth_mm"
                          : s.vessel_id >= kCfvId ? "phantom.vein.depth_offset_mm"
                                                  : "phantom.artery.cfa_depth_mm";
        const double got = s.vessel_id == kGsvId   ? c.vein.gsv_depth_mm.mean
                           : s.vessel_id >= kCfvId ? c.vein.depth_offset_mm.mean
                                                   : c.artery.cfa_depth_mm.mean;
        throw InputError(std::string(key) + ": the " + VesselById(tree, s.vessel_id).name +
                         " lumen comes within " + Mm(-s.p.z()) + " mm of the skin surface at y_L = " +
                         Mm(s.p.y()) + " mm, above the skin layer plus geometry.min_depth_mm = " +
                         Mm(-top_allowed) + " mm (got " + ValidationError::ToText(got) + ")");
      }
      for (const SphereStructure& b : scene.bones) {
        if ((s.p - b.centre_L).norm() < b.radius_m)
          throw InputError("phantom.bone.gap_below_artery_mm: the femoral head cuts the " +
                           VesselById(tree, s.vessel_id).name + " lumen at y_L = " + Mm(s.p.y()) +
                           " mm (got " + ValidationError::ToText(c.bone.gap_below_artery_mm.mean) +
                           ")");
      }
    }
  }
  const double deepest = -(displace(a.junction).z() - a.ah);
  const double far_z = -(displace(a.junction - a.t_cfa * (c.insertion_range_mm[1] * kMm)).z() - a.ah);
  if (std::max(deepest, far_z) > gc.imaging_depth_mm * kMm)
    throw InputError("phantom.artery.cfa_depth_mm: the CFA lumen at the bifurcation or "
                     "insertion range reaches " + Mm(std::max(deepest, far_z)) +
                     " mm deep, below geometry.imaging_depth_mm = " +
                     ValidationError::ToText(gc.imaging_depth_mm) + " (got " +
                     ValidationError::ToText(c.artery.cfa_depth_mm.mean) + ")");
}

}  // namespace

PhantomScene BuildFemoralScene(const PhantomConfig& c) {
  const GeometryConfig& gc = c.geometry;
  const double step = 5 * kMm;
  const double y0 = -gc.cranial_extent_mm * kMm;
  const double y1 = gc.distal_extent_mm * kMm;
  PhantomScene scene;
  scene.scan_y_min_m = y0;
  scene.scan_y_max_m = y1;
  // The trees: arterial, then venous when enabled; both displaced by the tortuosity.
  ArterialAxis axis;
  scene.trees.push_back(ArterialTree(c, y0, y1, step, &axis));
  if (c.vein.enabled) scene.trees.push_back(VenousTree(c, axis.p_lig, axis.t_cfa, axis.junction, y0, y1, step));
  const Tortuosity displace = TortuosityOf(gc);
  ApplyTortuosity(displace, &scene);
  // Tissue layers.
  const double skin = c.tissue.skin_thickness_mm.mean * kMm;
  const double fat = c.tissue.fat_thickness_mm.mean * kMm;
  scene.layers.push_back({kFirstLayerId, "skin", c.tissue.skin_material, 0, skin});
  scene.layers.push_back({kFirstLayerId + 1, "fat", c.tissue.fat_material, skin, skin + fat});
  scene.layers.push_back({kFirstLayerId + 2, "muscle", c.tissue.muscle_material, skin + fat,
                          std::numeric_limits<double>::infinity()});
  AddBoneAndPlaque(c, axis, displace, &scene);
  CheckFeasible(c, scene, axis, displace);
  return scene;
}

DrawnScene MakeFemoralScene(const PhantomConfig& config, uint64_t seed) {
  std::mt19937_64 rng = PhantomRng(seed);
  const bool random = HasRandomParameters(config);
  const int max_attempts = random ? 200 : 1;
  std::string last_error;
  for (int attempt = 1; attempt <= max_attempts; ++attempt) {
    PhantomConfig drawn = DrawParameters(config, &rng);
    try {
      return DrawnScene{BuildFemoralScene(drawn), drawn, attempt};
    } catch (const InputError& e) {
      if (!random) throw;
      last_error = e.what();
    }
  }
  throw InputError("phantom: no feasible anatomy in " + std::to_string(max_attempts) +
                   " draws of seed " + std::to_string(seed) + "; the last: " + last_error);
}

}  // namespace bifurc
