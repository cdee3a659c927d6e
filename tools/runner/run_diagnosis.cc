#include "tools/runner/run_diagnosis.h"


namespace bifurc {

std::vector<BifurcationVessels> TruthVesselsOf(const GroundTruth& truth_L, const VesselCatalogue& catalogue) {
  std::vector<BifurcationVessels> out;
  for (const BifurcationTruth& b : truth_L.bifurcations)
    out.push_back({catalogue.IdOf(b.parent), {catalogue.IdOf(b.branches[0]), catalogue.IdOf(b.branches[1])}});
  return out;
}

std::shared_ptr<const Diagnosis> DiagnoseRun(
    const RunStages& r, const std::function<TypingEvidence(const std::vector<FrameDetections>&)>& evidence_for) {
  DiagnosisInput in;
  in.sweep = &r.poses->sweep;
  in.X_WI = r.poses->X_WI;
  in.labels = &r.frames->labels;
  in.masks = r.segmentation ? &r.segmentation->output.masks : nullptr;
  in.trees = r.erosion ? &r.erosion->trees : nullptr;
  in.pipeline = r.pipeline;
  in.truth = r.truth;
  in.score = r.score;
  in.extent = r.extent;
  in.config = r.scenario->pipeline;
  in.scoring = r.scenario->scoring;
  in.catalogue = VesselCatalogueFromLabels(r.frames->label_info);
  in.truth_vessels = TruthVesselsOf(r.frames->truth_L, in.catalogue);
  in.evidence_for = evidence_for;
  const FrameStage& frames = *r.frames;
  if (!frames.lookalikes.empty()) {
    const PoseStage& poses = *r.poses;
    const double sx = poses.sweep.header.pixel_spacing_mm[0] * 1e-3, sy = poses.sweep.header.pixel_spacing_mm[1] * 1e-3;
    in.structure_at = [&frames, &poses, sx, sy](int k, double u, double v) -> std::string {
      const Eigen::Vector3d p_L = poses.X_LI[k] * Eigen::Vector3d(u * sx, v * sy, 0);
      // Later ellipsoids lie inside earlier ones and win there (a hilum inside its node).
      std::string name;
      for (const LookalikeEllipsoid& e : frames.lookalikes)
        if (e.Contains(p_L))
          name = e.tissue == Tissue::kNerve ? "femoral nerve" : e.tissue == Tissue::kNodeHilum ? "lymph node (hilum)"
                                                                                               : "lymph node";
      return name;
    };
  }
  return std::make_shared<const Diagnosis>(Diagnose(in));
}

}  // namespace bifurc
