#include "tools/anatomy_truth.h"

#include <cmath>

#include "phantoms/femoral_scene.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/pose.h"

namespace bifurc {

namespace {
using internal::PointMmJson;

InsertionRange ToRange(const InsertionRangeTruth& r, const std::string& vessel,
                       const Eigen::Isometry3d& X_WL, InsertionClip clip) {
  InsertionRange out;
  out.vessel = vessel;
  out.reference = r.reference;
  out.requested_m = r.requested_m;
  out.far_m = r.far_m;
  out.clipped = r.clipped;
  out.clipped_by = r.clipped ? "vessel_end" : "";
  out.available = r.available;
  out.clip = clip;
  for (const InsertionSample& s : r.samples)
    out.samples.push_back({s.cranial_distance_m, X_WL * s.p_L, s.radius_m});
  if (clip != InsertionClip::kLigament) return out;
  const Eigen::Isometry3d X_LW = X_WL.inverse();
  return ClipRange(
      out, [&X_LW](const Eigen::Vector3d& p_W) { return (X_LW * p_W).y() >= kInguinalLigamentY_L; }, "ligament");
}
}  // namespace

InsertionClip ResolveInsertionClip(InsertionClipChoice choice, PhantomPreset preset) {
  switch (choice) {
    case InsertionClipChoice::kLigament: return InsertionClip::kLigament;
    case InsertionClipChoice::kVesselEnd: return InsertionClip::kVesselEnd;
    case InsertionClipChoice::kScanned: return InsertionClip::kScanned;
    case InsertionClipChoice::kAuto: break;
  }
  return preset == PhantomPreset::kHuman ? InsertionClip::kLigament : InsertionClip::kScanned;
}

SweepTruth ToSweepTruth(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL, InsertionClip clip) {
  SweepTruth t;
  for (const BifurcationTruth& b : truth_L.bifurcations)
    t.bifurcations.push_back({b.name, b.tree, X_WL * b.carina_L, X_WL * b.junction_L});
  if (!t.bifurcations.empty()) t.target = t.bifurcations[0].name;
  t.insertion = ToRange(truth_L.insertion, truth_L.insertion_vessel, X_WL, clip);
  t.insertion_from_junction = ToRange(truth_L.insertion_from_junction, truth_L.insertion_vessel, X_WL, clip);
  return t;
}

nlohmann::json PhantomLabelsJson(const Phantom& phantom) {
  nlohmann::json labels = nlohmann::json::array();
  for (const StructureInfo& st : phantom.structures()) {
    nlohmann::json l{{"id", st.id}, {"name", st.name}, {"kind", EnumName(st.kind)},
                     {"material", st.material}, {"in_masks", st.kind == StructureKind::kVessel}};
    if (st.kind == StructureKind::kVessel) {
      l["tree"] = phantom.scene().trees[st.tree].name;
      l["vessel_kind"] = EnumName(st.vessel_kind);
    }
    labels.push_back(l);
  }
  return labels;
}

nlohmann::json GroundTruthJson(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL,
                               const nlohmann::json& labels, InsertionClip clip) {
  nlohmann::json j = TruthToJson(ToSweepTruth(truth_L, X_WL, clip));
  for (size_t i = 0; i < truth_L.bifurcations.size(); ++i) {
    const BifurcationTruth& b = truth_L.bifurcations[i];
    auto& e = j["bifurcations"][i];
    e["parent"] = b.parent;
    e["branches"] = {b.branches[0], b.branches[1]};
    e["carina_offset_mm"] = b.carina_offset_m * 1e3;
  }
  const Eigen::Vector3d p = X_WL.translation() * 1e3;
  const Eigen::Quaterniond q = CanonicalQuaternion(X_WL);
  j["X_WL_of_phantom"] = {{"translation_mm", {p.x(), p.y(), p.z()}},
                          {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                          {"note", "the points above are already in W; this is the leg pose used"}};
  j["labels"] = labels;
  return j;
}

nlohmann::json PhantomGroundTruthJson(const Scenario& scenario, const DrawnScene& drawn, const Phantom& phantom,
                                      const GroundTruth& truth_L, const MeshExtent& extent) {
  nlohmann::json truth = GroundTruthJson(truth_L, Eigen::Isometry3d::Identity(), PhantomLabelsJson(phantom),
                                         ResolveInsertionClip(scenario.scoring.insertion_clip, scenario.phantom.preset));
  truth["frame"] = "L (docs/frames.md) = W; millimetres";
  truth["seed"] = scenario.seed;
  truth["preset"] = EnumName(scenario.phantom.preset);
  truth["draw_attempts"] = drawn.attempts;
  truth["scan_y_range_mm"] = {drawn.scene.scan_y_min_m * 1e3, drawn.scene.scan_y_max_m * 1e3};
  truth["mesh_y_range_mm"] = {extent.y_min_m * 1e3, extent.y_max_m * 1e3};
  for (const TissueLayer& l : drawn.scene.layers)
    truth["layers"].push_back({{"id", l.id}, {"name", l.name}, {"top_depth_mm", l.top_depth_m * 1e3},
                               {"bottom_depth_mm", std::isfinite(l.bottom_depth_m)
                                                       ? nlohmann::json(l.bottom_depth_m * 1e3)
                                                       : nlohmann::json(nullptr)}});
  for (const auto* list : {&drawn.scene.bones, &drawn.scene.plaques})
    for (const SphereStructure& b : *list)
      truth["spheres"].push_back({{"id", b.id}, {"name", b.name}, {"centre_mm", PointMmJson(b.centre_L)},
                                  {"radius_mm", b.radius_m * 1e3}});

  return truth;
}

nlohmann::json MeshSummaryJson(const Phantom& phantom, const DrawnScene& drawn, int i) {
  const TriangleMesh& mesh = phantom.tree_mesh(i);
  const MeshCheck c = phantom.CheckTreeMesh(i);
  return {{"tree", drawn.scene.trees[i].name},
          {"vertices", mesh.vertices.size()},
          {"faces", mesh.faces.size()},
          {"closed", c.closed},
          {"manifold", c.manifold},
          {"self_intersecting", c.self_intersecting},
          {"components", c.components},
          {"volume_mm3", c.volume_m3 * 1e9}};
}

}  // namespace bifurc
