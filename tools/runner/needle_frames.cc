#include "tools/runner/needle_frames.h"

#include "pipeline/needle/needle_config.h"
#include "sim/ultrasound/needle_scene.h"

namespace bifurc {

void RenderNeedleFrames(const Scenario& s, const FrameRenderer& renderer, double time_s, double force_n,
                        NeedleStage* n) {
  if (!n->plan.sent) return;
  const int count = s.needle.frames;
  const Eigen::Isometry3d X_LW = n->X_WL.inverse();
  const Eigen::Isometry3d X_LI = X_LW * n->X_WI_site_true;
  const double radius = 0.5 * NeedleOuterDiameterM(s.needle.gauge);
  const double advance = std::max(0.0, n->advance_m);
  BModeWorkspace workspace;
  for (int k = 0; k < count; ++k) {
    const double a = advance * k / (count - 1);
    const Eigen::Vector3d tip_W = n->entry_W + a * n->direction_W;
    const NeedleShaft shaft{X_LW * n->entry_W, X_LW * tip_W, radius};
    BModeFrame frame;
    renderer.RenderAt(X_LI, time_s + a * 1e3 / s.needle.insertion_speed_mm_s, force_n, kNeedleFrameIndex + k,
                      &workspace, &frame, [&](const AcousticScene& base, const std::function<void(const AcousticScene&)>& render) {
                        render(NeedleScene(base, shaft));
                      });
    n->frames_bmode.push_back(frame.bmode);
    n->frames_labels.push_back(frame.mask);
    n->frames_tip_W.push_back(tip_W);
    n->frames_advance_m.push_back(a);
  }
}

TipInImage TipInImageOf(const Eigen::Vector3d& tip_W, const Eigen::Isometry3d& X_WI, const ProbeGeometry& g) {
  const Eigen::Vector3d p_I = X_WI.inverse() * tip_W;
  TipInImage t;
  t.u_px = p_I.x() / g.pixel_x_m;
  t.v_px = p_I.y() / g.pixel_y_m;
  t.elevation_m = p_I.z();
  t.in_plane = t.u_px >= -0.5 && t.u_px <= g.out_width - 0.5 && t.v_px >= -0.5 && t.v_px <= g.out_height - 0.5 &&
               std::abs(t.elevation_m) <= 0.5 * g.elevation_fwhm_m;
  return t;
}

}  // namespace bifurc
