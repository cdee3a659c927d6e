#pragma once
/// @file
/// A calibration's errors as PLUS reports them (vtkPlusProbeCalibrationAlgo's error report;
/// docs/calibration.md, "Validation"), on a recording of N-wires, usually a second one (the
/// validation recording) and the calibration's own:
///
///  - **3D reprojection error** (PLUS's "OPE"): per image and N-wire, the distance between the
///    middle wire's echo lifted by the calibration and the middle wire's crossing computed from
///    the three echoes' ratio (n_wire.h), mean and standard deviation over the smallest 95 % (as
///    PLUS keeps them);
///  - **point-to-wire distance**: every labelled echo lifted into the phantom frame, its distance
///    to its wire's line (mean, rms);
///  - **2D reprojection error per wire** (PLUS's "IPE"): the echo's pixel minus where the wire's
///    line crosses the image plane under the calibration, mean and standard deviation per wire
///    (px, lateral and axial).
///
/// The echoes are labelled without the calibration, as PLUS's segmentation does: the N-wire
/// lines of each image (FindNWireLines); which pattern each line is and which of its ends is
/// side a is the labelling that fits the calibration best over the whole recording.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/calibration/image_plane.h"
#include "pipeline/calibration/n_wire.h"
#include "pipeline/calibration/wire_echoes.h"
#include "pipeline/calibration/wires_file.h"

namespace bifurc {

/// The N-wire echoes of one image, per pattern (in the n_wires' order): side a, middle, side b
/// in pixels.
struct LabelledNWireFrame {
  int frame_index = 0;  ///< into the recording's frames
  std::vector<int> patterns;                              ///< which n_wires are present
  std::vector<std::array<Eigen::Vector2d, 3>> uv_px;      ///< per present pattern
};

/// PLUS's 2D reprojection error of one wire.
struct WireReprojection2d {
  std::string name;
  int count = 0;
  std::array<double, 2> mean_px{0, 0}, std_px{0, 0};
};

/// The errors of a calibration on a recording.
struct CalibrationErrors {
  int frames = 0;                 ///< images of the recording
  int labelled_frames = 0;        ///< with every N-wire found
  int reprojection_3d_points = 0; ///< middle wires (before PLUS's 95 % cut)
  double reprojection_3d_mean_mm = 0, reprojection_3d_std_mm = 0, reprojection_3d_max_mm = 0;  ///< of the 95 %
  int point_to_wire_points = 0;
  double point_to_wire_mean_mm = 0, point_to_wire_rms_mm = 0;
  std::vector<WireReprojection2d> per_wire_2d;  ///< every wire of the n_wires
};

/// A recording to evaluate on: frame times, recorded probe poses (W = the wires' frame).
struct CalibrationRecording {
  std::vector<double> times_s;
  std::vector<Eigen::Isometry3d> X_WP;
};

/// The errors of `plane` and `pose_time_offset_s` on labelled frames (poses interpolated at
/// time + offset as the solver does; at the samples when the offset is 0).
CalibrationErrors EvaluateCalibration(const ImagePlane& plane, double pose_time_offset_s, const CalibrationRecording& recording,
                                      const std::vector<LabelledNWireFrame>& frames, const std::vector<Wire>& wires,
                                      const std::vector<NWire>& n_wires);

/// Labels the echoes of every image (module comment) and evaluates. `spacing_mm` is the
/// approximate spacing the lines are searched with.
CalibrationErrors ValidateCalibration(const ImagePlane& plane, double pose_time_offset_s, const CalibrationRecording& recording,
                                      const std::vector<std::vector<WireEcho>>& echoes, const std::vector<Wire>& wires,
                                      const std::vector<NWire>& n_wires, const std::array<double, 2>& spacing_mm,
                                      const NWireStartConfig& config, std::vector<LabelledNWireFrame>* labelled = nullptr);

}  // namespace bifurc
