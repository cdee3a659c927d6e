#pragma once
/// @file
/// The needle in the images (docs/needle.md, "The needle in the images"): frames at the
/// insertion pose while the needle advances from the skin to its executed advance, with the
/// needle's steel shaft in the anatomy (sim/ultrasound/needle_scene.h), and where its true tip
/// lies in each frame's image.

#include <Eigen/Geometry>

#include "sim/ultrasound/ultrasound_config.h"
#include "tools/runner/frame_renderer.h"
#include "tools/runner/scenario.h"
#include "tools/runner/stages.h"

namespace bifurc {

/// Speckle and noise index of needle frame k: kNeedleFrameIndex + k, apart from the sweep's
/// frame numbers and the site images' (needle_stage.cc, from 2^30).
constexpr uint64_t kNeedleFrameIndex = (1ull << 30) + (1ull << 20);

/// Fills n->frames_* (needle.frames images; frame k with the tip advanced k / (frames - 1) of
/// n->advance_m from the skin entry, at time time_s + that advance / needle.insertion_speed_mm_s)
/// at the true insertion image n->X_WI_site_true, with the leg at n->X_WL and contact force
/// force_n, by `renderer` (the scan's synthesizer and seed). Does nothing for a needle not sent.
void RenderNeedleFrames(const Scenario& s, const FrameRenderer& renderer, double time_s, double force_n,
                        NeedleStage* n);

/// Where a needle tip lies in the image of X_WI: pixel (u, v) as output pixels are numbered
/// (docs/ultrasound.md: (u px, v py, 0) in I), its elevation z_I, and whether it lies in the image:
/// inside the image rectangle and within half the slice's FWHM of the plane.
struct TipInImage {
  double u_px = 0, v_px = 0;
  double elevation_m = 0;
  bool in_plane = false;
};
TipInImage TipInImageOf(const Eigen::Vector3d& tip_W, const Eigen::Isometry3d& X_WI, const ProbeGeometry& g);

}  // namespace bifurc
