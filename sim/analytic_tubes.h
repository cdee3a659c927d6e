#pragma once
/// @file
/// Analytic tube sweeps: vessels as tubes around known straight centreline segments (circular
/// or elliptical cross-section, capsule ends), imaged by a straight constant-speed sweep with
/// exact label masks. A pixel is vessel iff its 3D point lies inside a tube, so every oblique
/// cross-section is the exact conic of the tube. Used by the pipeline's end-to-end tests, its
/// benchmark and the demo (`bifurc tubes`); the ground truth (junction, carina) is known in
/// closed form.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"

namespace bifurc {

/// One tube: the set of points whose elliptical distance to segment [a, b] is below 1.
struct Tube {
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< metres
  Eigen::Vector3d b_W = Eigen::Vector3d::Zero();
  double radius_lateral_m = 0.003;  ///< semi-axis along `lateral_W` (projected normal to the axis)
  double radius_depth_m = 0.003;    ///< semi-axis normal to the axis and the lateral direction
  Eigen::Vector3d lateral_W = Eigen::Vector3d::UnitX();
  int label = 1;                    ///< mask value

  /// Whether p_W lies inside the tube (capsule-like rounded ends).
  bool Contains(const Eigen::Vector3d& p_W) const;
};

/// The imaging: a straight sweep in W along +y at constant speed, probe face on the skin
/// plane z = 0, image plane transverse to the sweep.
struct AnalyticSweepSpec {
  int frames = 90;
  double fps = 30;
  double speed_mm_s = 50;
  int width_px = 256;
  int height_px = 256;
  double aperture_mm = 38;   ///< lateral field of view (pixel spacing = aperture / width)
  double depth_mm = 50;      ///< axial field of view
  double start_y_mm = 0;     ///< probe position at the first image
  double probe_x_mm = 0;     ///< lateral position of the probe centre
  double pose_time_offset_s = 0;  ///< image-to-pose clock offset written to sweep.yaml
  double tilt_deg = 0;       ///< probe rotation about the sweep axis (lateral tilt)
  std::vector<int> empty_frames;  ///< frames whose masks are blanked (vessel not seen)
};

/// A generated sweep: the recorded-sweep description and its masks (CV_16UC1).
struct AnalyticSweep {
  RecordedSweep sweep;
  std::vector<cv::Mat> masks;
  std::vector<Eigen::Isometry3d> X_WI;  ///< true image-plane pose per frame
};

/// Images `tubes` along the sweep. Frame i is at image time i / fps; the pose rows hold the
/// probe pose sampled at those times on the pose clock, and each image is rasterised at the
/// pose of time t + pose_time_offset_s, so a reader that applies the offset recovers the plane.
AnalyticSweep MakeAnalyticSweep(const std::vector<Tube>& tubes, const AnalyticSweepSpec& spec);

/// Writes the sweep (sweep.yaml, frames.csv, masks/NNNN.png) into `dir`.
void WriteAnalyticSweep(const std::string& dir, const AnalyticSweep& s);

/// Ground truth of a Y made of a parent and two children in a plane of constant depth.
struct YGeometry {
  Eigen::Vector3d junction_W;  ///< centreline junction
  Eigen::Vector3d carina_W;    ///< first transverse (y) plane where the child lumens separate
};

/// Scene presets for tests and the demo. Depth and spacing in mm, angles in degrees.
struct YSpec {
  double depth_mm = 20;
  double junction_y_mm = 60;
  double parent_radius_mm = 3.5;
  double child_radius_mm = 2.6;
  double half_angle_deg = 30;   ///< each child's angle to the parent axis (symmetric Y)
  double start_y_mm = -20;
  double end_y_mm = 200;
  double x_mm = 0;
};
/// A symmetric Y in the plane z = -depth: parent along +y, children at +-half_angle.
std::vector<Tube> MakeY(const YSpec& spec, int parent_label = 1, int child_label = 1);
/// Junction and carina of MakeY(spec) in closed form.
YGeometry YGroundTruth(const YSpec& spec);

/// A straight tube along +y at lateral x and depth (mm), radii (mm), over [y0, y1].
Tube MakeStraightTube(double x_mm, double depth_mm, double radius_lateral_mm,
                      double radius_depth_mm, double y0_mm, double y1_mm, int label);

}  // namespace bifurc
