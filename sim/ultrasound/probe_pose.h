#pragma once
/// @file
/// Probe and image-plane poses of the synthesizer. The probe frame P used here has its origin
/// at the centre of the transducer face and the axes of the image frame I (x lateral across the
/// array, y into the tissue, z elevation); I is P shifted by half the image width so that its
/// origin is the centre of the top-left output pixel (ultrasound_config.h).

#include <Eigen/Geometry>

#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// X_PI: the image frame in the probe frame (translation (-(w - 1) / 2 * pixel_x, 0, 0)).
Eigen::Isometry3d ImageInProbe(const ProbeGeometry& geometry);

/// A transverse probe pose on the skin: face centre at `face_centre_L`, elevation z_P along
/// `sweep_direction_L` (projected into the skin plane and normalised), y_P = -z_L into the
/// tissue, x_P = y_P x z_P.
/// @throws InputError if the direction has no component in the skin plane.
Eigen::Isometry3d TransverseProbePose(const Eigen::Vector3d& face_centre_L,
                                      const Eigen::Vector3d& sweep_direction_L);

/// The transverse pose above tilted heel-toe by `tilt_rad` about its lateral axis x_P (the
/// robot sweep's `scan.tilt_deg`, sim/robot/scan_simulator.cc): + turns the beam y_P toward the
/// sweep direction z_P, so the beam is cos(tilt) y_P + sin(tilt) z_P and makes the angle
/// 90 deg - tilt with a vessel along the sweep (colour Doppler needs tilt != 0). tilt_rad = 0
/// is the plain transverse pose, bit for bit.
/// @throws InputError as TransverseProbePose.
Eigen::Isometry3d TransverseProbePose(const Eigen::Vector3d& face_centre_L, const Eigen::Vector3d& sweep_direction_L,
                                      double tilt_rad);

}  // namespace bifurc
