#pragma once
/// @file
/// The simulated wire phantom (docs/calibration.md): wires from the scenario's layout, the
/// acoustic scene of one image plane for the B-mode synthesizer, the label mask and the true
/// crossing pixels. All in tank frame T (the AcousticScene's frame L is T here).
///
/// A wire is a line of point reflectors: the synthesizer weights a point target by the slice
/// profile exp(-e^2 / 2 sigma_e^2) of its elevation distance e, so the wire is sampled every
/// 0.02 mm along its length within +-3.5 sigma_e of the plane, each sample's amplitude scaled so
/// that the samples sum to `echo_amplitude` for any crossing angle. A wire crossing the plane
/// obliquely then shows the elongated, tilted echo a real slice thickness produces. Water
/// (no speckle) fills the tank below z_T = 0, air is above, a muscle-like floor below
/// water_depth_mm.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/calibration/wires_file.h"
#include "sim/calibration/calibration_config.h"
#include "sim/ultrasound/analytic_scene.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// X_WT from the phantom's placement (metres).
Eigen::Isometry3d TankPoseInBase(const WirePhantomConfig& phantom);

/// The wires file of the layout: every N-wire (left, diagonal, right, named n<i>_left,
/// n<i>_diagonal, n<i>_right) then every parallel wire (p<i>), end points in T, X_WT.
WiresFile MakeWiresFile(const WirePhantomConfig& phantom);

/// The wires in T (metres): WiresInBase of the file with X_WT = identity.
std::vector<Wire> WiresInTank(const WiresFile& file);

/// The acoustic scene of the image plane X_TI: water, air above, floor, and the wires sampled
/// near the plane as point targets (slice sigma from the probe geometry's elevation FWHM).
AnalyticScene WireSceneForPlane(const std::vector<Wire>& wires_T, const Eigen::Isometry3d& X_TI,
                                const WirePhantomConfig& phantom, const ProbeGeometry& geometry);

/// A wire's true crossing of an image plane.
struct WireCrossing {
  int wire = 0;
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
};

/// Crossings of the plane X_TI inside the output image (pixel centres at integers).
std::vector<WireCrossing> WireCrossingsInImage(const std::vector<Wire>& wires_T,
                                               const Eigen::Isometry3d& X_TI,
                                               const ProbeGeometry& geometry);

/// Label mask (CV_16UC1, output grid): a disc of mask_radius_mm of value wire + 1 at each
/// crossing.
cv::Mat WireLabelMask(const std::vector<WireCrossing>& crossings, const WirePhantomConfig& phantom,
                      const ProbeGeometry& geometry);

}  // namespace bifurc
