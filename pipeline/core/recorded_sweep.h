#pragma once
/// @file
/// The recorded-sweep interchange format (docs/recorded-sweep-format.md): a folder with
/// `sweep.yaml` (image geometry, calibration X_PI, pose/image time offset) and `frames.csv`
/// (one row per frame: image time, probe pose X_WP in the robot base frame W, mask and image
/// paths). Real robot recordings and the simulator both produce it; `bifurc detect` reads it.

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <limits>
#include <string>
#include <vector>

namespace bifurc {

/// The probe-to-image calibration as written in sweep.yaml.
struct CalibrationConfig {
  std::array<double, 3> translation_mm{0, 0, 0};
  std::array<double, 4> rotation_wxyz{1, 0, 0, 0};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("translation_mm", &translation_mm, "origin of image frame I in probe frame P (mm)");
    a->Visit("rotation_wxyz", &rotation_wxyz, "rotation of I in P as a quaternion w, x, y, z");
  }
  void Validate() const;
  /// X_PI in metres.
  Eigen::Isometry3d ToPose() const;
  static CalibrationConfig FromPose(const Eigen::Isometry3d& X_PI);
};

/// sweep.yaml.
struct SweepHeader {
  int image_width_px = 256;
  int image_height_px = 256;
  std::array<double, 2> pixel_spacing_mm{0.15, 0.195};  ///< lateral, axial
  CalibrationConfig X_PI;
  double pose_time_offset_s = 0;  ///< added to image times to get pose times
  std::string frames = "frames.csv";

  template <typename Archive>
  void Serialize(Archive* a);
  void Validate() const;
};

/// One row of frames.csv.
struct SweepFrame {
  int frame = 0;
  double time_s = 0;                                    ///< pose sample time (= image time)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  ///< probe pose in W, metres
  std::string mask;   ///< path relative to the sweep folder
  std::string image;  ///< path relative to the sweep folder, may be empty
  /// Optional colour Doppler frame: path of a 32-bit float TIFF, velocity along the
  /// beam in m/s, + toward the probe, NaN where no colour (docs/recorded-sweep-format.md).
  /// Empty when the sweep has no Doppler column or the frame has none.
  std::string doppler;
  /// Optional probe contact force at the frame (N), NaN where not measured; a sweep whose
  /// frames all have NaN has no force_n column. Compression typing reads it.
  double force_n = std::numeric_limits<double>::quiet_NaN();
};

/// A recorded sweep: the header, the frame rows, and the folder they were read from.
struct RecordedSweep {
  std::string dir;
  SweepHeader header;
  std::vector<SweepFrame> frames;
};

/// Reads sweep.yaml and frames.csv (not the PNGs). Validates every field and row: missing
/// file, bad number, NaN, non-monotonic time, non-unit-convertible quaternion are
/// `InputError`s naming the file, the row/key and the value.
RecordedSweep ReadSweep(const std::string& dir);

/// Parses sweep.yaml text (tests, fuzzing); `name` is the file name used in messages. An empty
/// document, an unknown key, a duplicate key, a wrong type or an out-of-range value is an
/// `InputError` naming `name:line:col`, the key and the value.
SweepHeader ParseSweepHeader(const std::string& text, const std::string& name);

/// Parses frames.csv text (tests, fuzzing); `name` is the file name used in messages. Every
/// malformed row is an `InputError` naming `name:row`, the column and the value.
std::vector<SweepFrame> ParseFramesCsv(const std::string& text, const std::string& name);

/// Loads frame `i`'s mask as CV_16UC1 label image (0 background). 8- or 16-bit single-channel
/// PNGs are accepted; a missing/unreadable file or a size mismatch is an `InputError`.
cv::Mat LoadSweepMask(const RecordedSweep& sweep, size_t i);

/// The path of the file that frame `f`'s `column` (image, doppler) names, `name`, checked to be
/// a regular file (CheckRegularFile, file_io.h); else an InputError "DIR/frames.csv: frame N:
/// COLUMN PATH: reason".
std::string SweepFramePath(const RecordedSweep& sweep, const SweepFrame& f, const std::string& column,
                           const std::string& name);

/// Loads every mask (in frame order).
std::vector<cv::Mat> LoadSweepMasks(const RecordedSweep& sweep);

/// Writes sweep.yaml and frames.csv into `dir` (created if needed). Masks and images are the
/// caller's to write at the paths the frames name.
void WriteSweep(const std::string& dir, const RecordedSweep& sweep);

/// `rows` as frames.csv text: every number in the shortest form that reads back exactly.
std::string FramesCsvText(const std::vector<SweepFrame>& rows);

/// Writes `rows` as a frames.csv-format file (also used for true_poses.csv by the simulator).
void WriteFramesCsv(const std::string& path, const std::vector<SweepFrame>& rows);

}  // namespace bifurc
