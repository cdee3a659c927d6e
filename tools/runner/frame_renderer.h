#pragma once
/// @file
/// What the frames stage and the needle stage render images with (tools/runner/stage_make.cc):
/// the synthesizer over an anatomy, the realism's look-alikes (placed once per anatomy), the
/// lumen deformation of each image from its time and contact force, and the trees' flow for
/// colour Doppler. An image's bytes depend on its pose, time, force and index only.

#include <Eigen/Geometry>
#include <functional>
#include <memory>

#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/doppler.h"
#include "sim/ultrasound/phantom_flow.h"
#include "sim/ultrasound/realism.h"
#include "sim/ultrasound/realistic_scene.h"
#include "tools/runner/run_options.h"
#include "tools/runner/scenario.h"
#include "tools/runner/stages.h"

namespace bifurc {

// What every frame of a sweep is rendered with (MakeFrames): the synthesizer, the realism's
// look-alikes (once per anatomy) and the trees' flow for colour Doppler. A frame's bytes depend
// on its pose, time, force and index only, so frames can be rendered in any order.
class FrameRenderer {
 public:
  FrameRenderer(const Scenario& s, const AnatomyStage& anatomy, const PoseStage& poses, const RunOptions& o)
      : s_(s), anatomy_(anatomy), poses_(poses), sim_(s.probe, s.ultrasound, s.seed), realism_(s.ultrasound.realism) {
    options_.envelope = o.keep_envelope;
    options_.mask = true;
    options_.native = o.keep_native;
    if (realism_.enabled)
      lookalikes_ = PlaceLookalikes(*anatomy.phantom, realism_.lookalikes, s.ultrasound.vessel_wall_mm * 1e-3, s.seed);
    // Colour Doppler (ultrasound.doppler): the flow of the anatomy's trees; the B-mode is not touched.
    if (s.ultrasound.doppler.enabled)
      flow_ = std::make_unique<const TreeFlowField>(anatomy.drawn.scene, s.ultrasound.doppler.flow, realism_.pulsation,
                                                    realism_.enabled && realism_.pulsation.enabled);
  }

  bool doppler() const { return flow_ != nullptr; }
  const Lookalikes& lookalikes() const { return lookalikes_; }

  // Frame k: its B-mode, label mask (and envelope, native image when kept). The lumen
  // deformation from its time and contact force (robot: MuJoCo's; straight sweep: the
  // configured force).
  void Render(int k, BModeWorkspace* workspace, BModeFrame* frame) const {
    const double force_n = k < static_cast<int>(poses_.contact_force_n.size())
                               ? poses_.contact_force_n[k]
                               : StraightSweepForce(realism_.compression, poses_.sweep.frames[k].time_s);
    RenderAt(poses_.X_LI[k], poses_.sweep.frames[k].time_s, force_n,
             static_cast<uint64_t>(poses_.sweep.frames[k].frame), workspace, frame);
  }

  // An image at any plane X_LI (the needle's site images), at time t with contact force
  // force_n; `index` seeds the frame's speckle (distinct from the sweep's frame numbers).
  // `scene_of`, when given, wraps the anatomy's scene (the needle in the images).
  void RenderAt(const Eigen::Isometry3d& X_LI, double time_s, double force_n, uint64_t index,
                BModeWorkspace* workspace, BModeFrame* frame,
                const std::function<void(const AcousticScene&, const std::function<void(const AcousticScene&)>&)>&
                    scene_of = {}) const {
    auto render = [&](const AcousticScene& scene) {
      if (!scene_of) return sim_.Render(scene, X_LI, index, options_, workspace, frame);
      scene_of(scene, [&](const AcousticScene& wrapped) { sim_.Render(wrapped, X_LI, index, options_, workspace, frame); });
    };
    if (!realism_.enabled) {
      render(*anatomy_.acoustic);
      return;
    }
    const FrameDeformation def = ComputeFrameDeformation(*anatomy_.phantom, realism_, X_LI, time_s, force_n,
                                                         s_.probe.aperture_width_mm * 1e-3);
    const RealisticScene scene(*anatomy_.acoustic, lookalikes_, def);
    render(scene);
  }

  // Frame k's colour Doppler velocity from its label mask (CV_32FC1).
  cv::Mat Doppler(int k, const cv::Mat& labels) const {
    return SimulateDoppler(s_.ultrasound.doppler, sim_.geometry(), labels, poses_.X_LI[k], *flow_,
                           poses_.sweep.frames[k].time_s, s_.seed, static_cast<uint64_t>(poses_.sweep.frames[k].frame))
        .velocity;
  }

 private:
  const Scenario& s_;
  const AnatomyStage& anatomy_;
  const PoseStage& poses_;
  const BModeSimulator sim_;
  const RealismConfig& realism_;
  RenderOptions options_;
  Lookalikes lookalikes_;
  std::unique_ptr<const TreeFlowField> flow_;
};

}  // namespace bifurc
