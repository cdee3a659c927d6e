// The needle stage (stage_make.h, MakeNeedle; docs/needle.md): the robot's plan from BIFURC's
// site in the frame it believes, executed in the true one, traced through the anatomy.
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "phantoms/line_trace.h"
#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/segmentation/backends.h"
#include "pipeline/core/command.h"
#include "sim/calibration/wire_calibration_sim.h"
#include "sim/robot/insertion_reach.h"
#include "sim/robot/scan_simulator.h"
#include "tools/runner/frame_renderer.h"
#include "tools/runner/needle_frames.h"
#include "tools/runner/stage_make.h"

namespace bifurc {

namespace {

constexpr uint64_t kNeedleStream = 0x6e6565646c65ull;  // "needle"
// Speckle indices of the site images and needle frames: beyond any sweep's frame numbers.
constexpr uint64_t kSiteImageIndex = 1u << 30;

const Vessel* VesselNamed(const PhantomScene& scene, const std::string& name, int* tree = nullptr) {
  for (size_t t = 0; t < scene.trees.size(); ++t)
    for (const Vessel& v : scene.trees[t].vessels)
      if (v.name == name) {
        if (tree) *tree = static_cast<int>(t);
        return &v;
      }
  return nullptr;
}

std::vector<Eigen::Vector3d> CentrelineW(const Vessel& v, const Eigen::Isometry3d& X_WL) {
  std::vector<Eigen::Vector3d> out;
  for (const CentrelineNode& n : v.nodes) out.push_back(X_WL * n.p_L);
  return out;
}

// The truth the needle is judged against, at the leg's pose at the insertion: the target's
// parent artery (its centreline carried on to the carina) and branches, the carina, the arc
// lengths to the inguinal ligament (y_L = 0) and to the parent's cranial end, the femoral head.
void NeedleTruthOf(const AnatomyStage& anatomy, const Eigen::Isometry3d& X_WL, NeedleStage* out) {
  const PhantomScene& scene = anatomy.phantom->scene();
  const GroundTruth& g = anatomy.truth_L;
  NeedleTruth& t = out->truth;
  t.up_W = X_WL.linear() * Eigen::Vector3d::UnitZ();
  out->ligament_arc_m = std::numeric_limits<double>::infinity();
  if (g.bifurcations.empty()) return;
  t.carina_W = X_WL * g.bifurcations[0].carina_L;
  const Vessel* parent = VesselNamed(scene, g.bifurcations[0].parent);
  if (parent == nullptr) return;
  t.parent = {parent->name, CentrelineW(*parent, X_WL)};
  t.parent.points_W.push_back(t.carina_W);  // the carina lies a little beyond the junction
  t.carina_arc_m = ArcOfNearest(t.parent.points_W, t.carina_W);
  out->parent_end_arc_m = t.carina_arc_m;
  for (const std::string& b : g.bifurcations[0].branches)
    if (const Vessel* v = VesselNamed(scene, b)) t.branches.push_back({v->name, CentrelineW(*v, X_WL)});
  // The ligament: where the parent's centreline crosses y_L = 0, cranial to caudal.
  double arc = 0;
  for (size_t i = 0; i + 1 < parent->nodes.size(); ++i) {
    const Eigen::Vector3d& a = parent->nodes[i].p_L;
    const Eigen::Vector3d& b = parent->nodes[i + 1].p_L;
    const double len = (b - a).norm();
    if (a.y() <= 0 && b.y() > 0) {
      out->ligament_arc_m = t.carina_arc_m - (arc + len * (-a.y()) / (b.y() - a.y()));
      break;
    }
    arc += len;
  }
  for (const SphereStructure& bone : scene.bones)
    if (bone.name == "femoral_head") {
      t.has_femoral_head = true;
      t.head_centre_W = X_WL * bone.centre_L;
      t.head_radius_m = bone.radius_m;
    }
}

// Crossings of the true needle line with the anatomy, in W, named by the phantom's structures.
std::vector<NeedleCrossing> CrossingsOf(const AnatomyStage& anatomy, const Eigen::Isometry3d& X_WL,
                                        const Eigen::Vector3d& entry_W, const Eigen::Vector3d& dir_W, double length_m,
                                        double radius_m) {
  const PhantomScene& scene = anatomy.phantom->scene();
  std::vector<TreeField> fields;
  fields.reserve(scene.trees.size());
  for (const VesselTree& tree : scene.trees) fields.emplace_back(tree);
  const Eigen::Isometry3d X_LW = X_WL.inverse();
  std::vector<NeedleCrossing> out;
  for (const LineCrossing& c : TraceLine(scene, fields, X_LW * entry_W, X_LW.linear() * dir_W, length_m, radius_m)) {
    NeedleCrossing n;
    n.s_m = c.s_m;
    n.p_W = X_WL * c.p_L;
    n.entering = c.entering;
    n.graze = c.graze;
    n.tree = c.tree;
    n.vessel_id = c.structure_id;
    const StructureInfo& st = anatomy.phantom->structure(c.structure_id);
    n.vessel = st.name;
    n.kind = st.kind == StructureKind::kBone ? NeedleCrossing::Kind::kBone : NeedleCrossing::Kind::kLumen;
    n.artery = st.kind == StructureKind::kVessel && st.vessel_kind == VesselKind::kArtery;
    out.push_back(n);
  }
  return out;
}

// Robot sweeps: the UR3e at the insertion pose (sim/robot/insertion_reach.h; docs/needle.md, "The
// robot at the insertion"): the flange pose the plan commands (site image 2 through the calibration
// the robot believes), the guide on the planned line, IK from the sweep's last reported pose, the leg
// where it is at the insertion. Fills n->robot and the flange's pose error; an unreachable pose is a
// needle not sent (NeedlePlan::not_sent says why).
void ReachInsertion(const Scenario& s, const PoseStage& poses, const Eigen::Isometry3d& X_PI_believed,
                    const Eigen::Isometry3d& X_WL, NeedleStage* n) {
  InsertionReachInput in;
  in.X_WF_commanded = n->plan.X_WI_site * X_PI_believed.inverse();
  in.X_WL = X_WL;
  in.entry_W = n->plan.entry_W;
  in.direction_W = n->plan.direction_W;
  in.guide = {s.needle.guide_standoff_mm * 1e-3, s.needle.guide_length_mm * 1e-3, s.needle.guide_radius_mm * 1e-3};
  if (!poses.sweep.frames.empty()) in.X_WF_path = {poses.sweep.frames.front().X_WP, poses.sweep.frames.back().X_WP};
  const InsertionReach r = ReachInsertionPose(s.robot, in);
  InsertionReachResult& out = n->robot;
  out.checked = true;
  out.reachable = r.reachable;
  out.position_error_mm = r.position_error_m * 1e3;
  out.orientation_error_deg = r.orientation_error_rad * 180 / M_PI;
  for (const InsertionContact& c : r.contacts) out.contacts.push_back(c.robot_geom + "/" + c.other_geom);
  out.joints_at_limit = r.joints_at_limit;
  out.probe_on_skin = r.probe_on_skin;
  out.q_rad = r.q_rad;
  if (!r.reachable) {
    std::string limits;
    for (const std::string& j : r.joints_at_limit) limits += (limits.empty() ? "; at its limit: " : ", ") + j;
    n->plan.sent = false;
    n->plan.not_sent = "the UR3e cannot reach the insertion pose (the flange stays " +
                       internal::Fixed(out.position_error_mm, 2) + " mm, " + internal::Fixed(out.orientation_error_deg, 2) +
                       " deg off" + limits + ")";
    return;
  }
  n->X_reach_error = r.X_WF_reached * in.X_WF_commanded.inverse();
}

}  // namespace

std::shared_ptr<const NeedleStage> MakeNeedle(const Scenario& s, const AnatomyStage& anatomy, const PoseStage& poses,
                                              const SegmentationStage& segmentation, const PipelineResult& bifurc,
                                              const RunOptions& o, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto n = std::make_shared<NeedleStage>();
  n->key = key;
  const bool robot = s.scan.poses == ScanPoses::kRobot;
  // The calibration the robot believes (sweep.yaml's) and the true one.
  const Eigen::Isometry3d X_PI_believed = poses.sweep.header.X_PI.ToPose();
  const Eigen::Isometry3d X_PI_true =
      robot ? TrueImageInProbe(s.robot, s.scan, ImageGridOf(s.probe)) : X_PI_believed;
  // The leg at the insertion: where it was at the end of the sweep, then shifted.
  Eigen::Isometry3d X_WL = robot && !poses.leg_rows.empty() ? poses.leg_rows.back().X_WP : poses.X_WL;
  X_WL = X_WL * Eigen::Translation3d(Eigen::Vector3d(s.needle.leg_shift_mm[0], s.needle.leg_shift_mm[1],
                                                     s.needle.leg_shift_mm[2]) * 1e-3);
  n->X_WL = X_WL;
  // The site images: rendered where the image truly is when the robot puts it where it believes,
  // and segmented as the sweep was.
  const FrameRenderer renderer(s, anatomy, poses, o);
  const double time_s = (poses.sweep.frames.empty() ? 0 : poses.sweep.frames.back().time_s) + 1.0;
  const double force_n =
      robot && poses.scan_stats.is_object() && poses.scan_stats.contains("mean_contact_force_n")
          ? poses.scan_stats["mean_contact_force_n"].get<double>()
          : s.ultrasound.realism.compression.straight_sweep_force_n;
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  BModeWorkspace workspace;
  uint64_t index = kSiteImageIndex;
  NeedlePlanInput in;
  in.bifurcations = bifurc.bifurcations.bifurcations;
  for (const SweepFrame& f : poses.sweep.frames) in.X_WI_sweep.push_back(f.X_WP * X_PI_believed);
  in.grid = {g.out_width, g.out_height, g.pixel_x_m, g.pixel_y_m};
  in.caudal_W = poses.X_WL.linear() * Eigen::Vector3d::UnitY();
  in.lateral_W = poses.X_WL.linear() * Eigen::Vector3d::UnitX();  // a right leg (docs/frames.md)
  in.site_image = [&](const Eigen::Isometry3d& X_WI_believed) {
    const Eigen::Isometry3d X_WF = X_WI_believed * X_PI_believed.inverse();
    n->X_WI_site_true = X_WF * X_PI_true;
    BModeFrame frame;
    renderer.RenderAt(X_WL.inverse() * n->X_WI_site_true, time_s, force_n, index++, &workspace, &frame);
    SegmentationInput si;
    si.bmode = {frame.bmode};
    si.labels = {frame.mask};
    si.artery_ids = anatomy.artery_ids;
    si.pixel_x_m = g.pixel_x_m;
    si.pixel_y_m = g.pixel_y_m;
    si.seed = s.seed ^ kNeedleStream;
    // A backend from outside segments the site image as it segmented the sweep: the same
    // function, or its command run on a folder of this one image (frame number `index`).
    si.external = o.segmenter;
    si.name = (o.name.empty() ? "sweep-seed" + std::to_string(s.seed) : o.name) + "-needle-site";
    si.frame_numbers = {static_cast<int>(index - 1)};
    si.cancel = o.cancel;
    n->site_bmode = frame.bmode.clone();
    n->site_labels = frame.mask.clone();
    try {
      n->site_mask = SegmentMore(s.segmentation, si, segmentation.output).at(0);
    } catch (const CommandCancelled&) {
      throw RunCancelled();
    }
    return n->site_mask;
  };
  n->plan = PlanNeedle(in, s.needle);
  NeedleTruthOf(anatomy, X_WL, n.get());
  if (robot && n->plan.sent) ReachInsertion(s, poses, X_PI_believed, X_WL, n.get());
  if (n->plan.sent) {
    // Executed: the planned advance with the depth-control error; the line as the guide holds it,
    // carried by the flange's pose error at the insertion (robot sweeps; else none).
    const double u1 = UniformNonzero01(SplitMix64(SplitMix64(s.seed ^ kNeedleStream) ^ 1));
    const double u2 = UniformNonzero01(SplitMix64(SplitMix64(s.seed ^ kNeedleStream) ^ 2));
    n->depth_error_m = s.needle.depth_error_sd_mm * 1e-3 * BoxMuller(u1, u2);
    const Eigen::Vector3d d = n->X_reach_error.linear() * n->plan.direction_W;
    const Eigen::Vector3d guide_entry_W = n->X_reach_error * n->plan.entry_W;
    const Eigen::Vector3d tip = guide_entry_W + (n->plan.advance_m + n->depth_error_m) * d;
    // The true skin entry: where the line meets the skin plane z_L = 0 at the insertion.
    const Eigen::Vector3d up = X_WL.linear() * Eigen::Vector3d::UnitZ();
    const double s_skin = (X_WL.translation() - guide_entry_W).dot(up) / d.dot(up);
    n->entry_W = guide_entry_W + s_skin * d;
    n->direction_W = d;
    n->advance_m = (tip - n->entry_W).dot(d);
    // The entry must lie on the modelled leg: where BIFURC's site puts it beyond the phantom's
    // ends, the needle is not sent (and the run says why), as a robot refuses a path it cannot see.
    const Eigen::Vector3d entry_L = X_WL.inverse() * n->entry_W;
    const PhantomScene& scene = anatomy.phantom->scene();
    if (entry_L.y() < scene.scan_y_min_m || entry_L.y() > scene.scan_y_max_m) {
      n->plan.sent = false;
      n->plan.not_sent = "the needle's skin entry would lie at y_L = " + internal::Fixed(entry_L.y() * 1e3, 1) +
                         " mm, beyond the modelled leg (" + internal::Fixed(scene.scan_y_min_m * 1e3, 0) + " to " +
                         internal::Fixed(scene.scan_y_max_m * 1e3, 0) +
                         " mm): a steeper needle.guide_angle_deg enters closer to the site; "
                         "phantom.geometry.cranial_extent_mm / distal_extent_mm lengthen the leg";
      n->seconds = internal::SecondsSince(t0);
      return n;
    }
    const double radius = 0.5 * NeedleOuterDiameterM(s.needle.gauge);
    n->crossings = CrossingsOf(anatomy, X_WL, n->entry_W, d, std::max(0.0, n->advance_m) + 0.04, radius);
    // The needle in the images (needle_frames.h), when the run keeps them.
    if (o.keep_needle_frames) RenderNeedleFrames(s, renderer, time_s, force_n, n.get());
  }
  n->seconds = internal::SecondsSince(t0);
  return n;
}

NeedleOutcome ScoreNeedle(const NeedleStage& n, const InsertionRange& range, const Scenario& s) {
  if (!n.plan.sent) {
    NeedleOutcome o;
    o.not_sent = n.plan.not_sent;
    o.robot = n.robot;
    return o;
  }
  NeedleTruth truth = n.truth;
  switch (ResolveInsertionClip(s.scoring.insertion_clip, s.phantom.preset)) {
    case InsertionClip::kLigament:
      truth.cranial_limit_m = std::min(n.ligament_arc_m, n.parent_end_arc_m);
      truth.cranial_limit = n.ligament_arc_m <= n.parent_end_arc_m ? "ligament" : "vessel_end";
      break;
    case InsertionClip::kVesselEnd:
      truth.cranial_limit_m = n.parent_end_arc_m;
      truth.cranial_limit = "vessel_end";
      break;
    case InsertionClip::kScanned:
      truth.cranial_limit_m = range.far_m;
      truth.cranial_limit = "range";
      break;
  }
  const NeedleTenting tenting{s.needle.artery_tenting_mm * 1e-3, s.needle.vein_tenting_mm * 1e-3};
  NeedleOutcome o = ClassifyNeedle(n.entry_W, n.direction_W, n.advance_m, n.crossings, truth, tenting);
  o.robot = n.robot;
  return o;
}

}  // namespace bifurc
