#pragma once
/// @file
/// The scenario section `calibration` (docs/calibration.md): the simulated wire phantom in its
/// water tank (`phantom`), the robot's calibration trajectory over it (`trajectory`), the
/// estimator (`estimator`, pipeline/calibration/wire_calibration.h), and which calibration the
/// anatomy scans declare in sweep.yaml (`scan_calibration`, `estimate_file`). Data only;
/// the behaviour is in wire_phantom.cc and calibration_scan.cc.
///
/// Frame T (the tank): origin on the water surface above the middle of the wires, x_T across
/// the wires (lateral in the image), y_T along the side wires (the elevation direction of the
/// probe at the start), z_T up. The wires run along y_T from -wire_length_mm / 2 to
/// +wire_length_mm / 2.

#include <array>
#include <string>
#include <vector>

#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// Which way the middle wire of an N runs.
enum class NWireDiagonal {
  kRising,   ///< from the left wire's front end (x - w/2, -L/2) to the right wire's back end
  kFalling,  ///< from the right wire's front end to the left wire's back end
};
BIFURC_ENUM_NAMES(NWireDiagonal, {NWireDiagonal::kRising, "rising"},
                  {NWireDiagonal::kFalling, "falling"});

/// An N-wire (as in PLUS fCal phantoms): two side wires along y_T, `width_mm` apart, and the
/// diagonal between their opposite ends, all at one depth. Where the image plane cuts the
/// diagonal between the sides tells the plane's position along the wires (the elevation).
struct NWireConfig {
  double centre_x_mm = 0;  ///< x_T of the middle between the side wires
  double depth_mm = 25;    ///< below the water surface (z_T = -depth)
  double width_mm = 20;    ///< distance between the side wires
  NWireDiagonal diagonal = NWireDiagonal::kRising;
  /// The diagonal's ends this far inside the side wires (PLUS's fCal phantoms: 5 mm), so that
  /// its echo never merges with a side wire's; 0: corner to corner.
  double diagonal_inset_mm = 0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("centre_x_mm", &centre_x_mm, "x_T of the middle of the N (mm)",
             Range::Closed(-500, 500).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("depth_mm", &depth_mm, "depth below the water surface (mm)",
             Range::LeftOpen(0, 300).Because("the 300 mm imaging depth limit"));
    a->Visit("width_mm", &width_mm, "distance between the side wires (mm)",
             Range::LeftOpen(0, 500).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("diagonal", &diagonal, "rising | falling: which way the middle wire runs");
    a->Visit("diagonal_inset_mm", &diagonal_inset_mm, "the diagonal's ends this far inside the side wires (mm; fCal: 5)",
             Range::RightOpen(0, 250).Because("less than half of the widest N"));
  }
};

/// A single wire along y_T.
struct ParallelWireConfig {
  double x_mm = 0;       ///< x_T
  double depth_mm = 40;  ///< below the water surface

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("x_mm", &x_mm, "x_T of the wire (mm)",
             Range::Closed(-500, 500).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("depth_mm", &depth_mm, "depth below the water surface (mm)",
             Range::LeftOpen(0, 300).Because("the 300 mm imaging depth limit"));
  }
};

/// The wire phantom in a water tank.
struct WirePhantomConfig {
  /// Origin of T in the robot base W (mm) and its orientation (roll pitch yaw, deg, Rz Ry Rx as
  /// robot.leg). The default puts T where the leg frame L is, so the same arm pose reaches it.
  std::array<double, 3> origin_in_base_mm{-380, 0, 0};
  std::array<double, 3> rpy_deg{0, 0, -90};
  double wire_length_mm = 60;
  std::vector<NWireConfig> n_wires{{-6, 16, 20, NWireDiagonal::kRising, 0},
                                   {6, 26, 20, NWireDiagonal::kFalling, 0},
                                   {0, 36, 20, NWireDiagonal::kRising, 0}};
  std::vector<ParallelWireConfig> parallel_wires{{-14, 44}, {14, 44}};
  double water_depth_mm = 100;  ///< the tank floor (a muscle-like layer below it)
  double echo_amplitude = 0.1;  ///< wire echo relative to a perfect specular reflector
  double mask_radius_mm = 0.5;  ///< label disc drawn at each wire crossing in the masks
  /// TGC slope while imaging the tank (replaces ultrasound.tgc_db_per_cm): water barely
  /// attenuates, and tissue TGC would saturate the deep wires.
  double tgc_db_per_cm = 0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("origin_in_base_mm", &origin_in_base_mm, "origin of tank frame T (water surface above the wires) in W (mm)",
             Range::Closed(-2000, 2000).Because("within the UR3e's 500 mm reach plus a tank's size"));
    a->Visit("rpy_deg", &rpy_deg, "orientation of T in W, roll pitch yaw (deg), Rz*Ry*Rx",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("wire_length_mm", &wire_length_mm, "wire length along y_T (mm)",
             Range::LeftOpen(0, 1000).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("n_wires", &n_wires, "N-wires: centre_x_mm, depth_mm, width_mm, diagonal");
    a->Visit("parallel_wires", &parallel_wires, "single wires along y_T: x_mm, depth_mm");
    a->Visit("water_depth_mm", &water_depth_mm, "tank floor below the water surface (mm)",
             Range::LeftOpen(0, 1000).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("echo_amplitude", &echo_amplitude, "wire echo relative to a perfect specular reflector",
             Range::LeftOpen(0, 1).Because("a wire reflects less than a perfect specular reflector"));
    a->Visit("mask_radius_mm", &mask_radius_mm, "label disc radius at wire crossings (mm)",
             Range::LeftOpen(0, 50).Because("a label disc about a thin wire"));
    a->Visit("tgc_db_per_cm", &tgc_db_per_cm, "TGC slope while imaging the tank (replaces ultrasound.tgc_db_per_cm)",
             Range::Closed(0, 100).Because("scanners compensate a few dB/cm"));
  }
  /// Fewer than 2 wires, or a wire below the floor, is a ValidationError.
  void Validate() const;
};

/// How a trajectory segment moves between its end poses.
enum class SegmentProfile {
  kSmooth,  ///< quintic rest-to-rest: the speed rises and falls (makes a delay observable)
  kLinear,  ///< constant velocity (a constant-speed pass cannot tell a delay from a shift)
};
BIFURC_ENUM_NAMES(SegmentProfile, {SegmentProfile::kSmooth, "smooth"},
                  {SegmentProfile::kLinear, "linear"});

/// One segment: the probe face moves from the previous segment's end to this target.
struct TrajectorySegmentConfig {
  std::array<double, 3> offset_mm{0, 0, 0};     ///< face centre relative to the start, in T
  std::array<double, 3> rotation_deg{0, 0, 0};  ///< rotation vector relative to the start face
                                                ///< frame S0 (x lateral, y beam, z elevation)
  double duration_s = 1;
  SegmentProfile profile = SegmentProfile::kSmooth;
  bool record = true;  ///< images are recorded during this segment

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("offset_mm", &offset_mm, "face centre target relative to the start, in T (mm)",
             Range::Closed(-500, 500).Because("UR3e reach 500 mm"));
    a->Visit("rotation_deg", &rotation_deg, "face orientation target: rotation vector in the start face frame (deg)",
             Range::Closed(-180, 180).Because("half a turn each way"));
    a->Visit("duration_s", &duration_s, "segment duration (s)",
             Range::LeftOpen(0, 600).Because("ten minutes: longer than any calibration move"));
    a->Visit("profile", &profile, "smooth | linear");
    a->Visit("record", &record, "record images during this segment");
  }
};

/// The robot's predefined trajectory over the phantom (paper: "the robot then follows a
/// predefined trajectory over the wire phantom"). Images at scan.frame_rate_hz.
struct CalibrationTrajectoryConfig {
  /// Face centre at the start, in T (mm): z_T < 0 is under water. At the start the face looks
  /// down (y_S = -z_T), the image's lateral axis is x_T and its elevation y_T.
  std::array<double, 3> start_in_T_mm{0, -12, -5};
  double approach_height_mm = 30;  ///< above the start before descending into the water
  double approach_time_s = 1.0;    ///< joint-space move from home to above the start
  double descend_speed_mm_s = 25;
  double settle_time_s = 0.3;
  std::vector<TrajectorySegmentConfig> segments{
      {{0, 24, 0}, {0, 0, 0}, 1.2, SegmentProfile::kSmooth, true},
      {{0, 0, 0}, {0, 0, 0}, 0.7, SegmentProfile::kSmooth, true},
      {{3, 12, -3}, {8, 0, 0}, 0.8, SegmentProfile::kSmooth, true},
      {{-3, 12, 2}, {-8, 10, 0}, 0.9, SegmentProfile::kSmooth, true},
      {{0, 12, 0}, {0, -10, 6}, 0.7, SegmentProfile::kSmooth, true},
      {{2, 6, -2}, {6, 0, -6}, 0.8, SegmentProfile::kSmooth, true},
      {{0, 12, 0}, {0, 0, 0}, 0.6, SegmentProfile::kSmooth, true}};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("start_in_T_mm", &start_in_T_mm, "face centre at the start, in tank frame T (mm)",
             Range::Closed(-500, 500).Because("a tank within the UR3e's 500 mm reach"));
    a->Visit("approach_height_mm", &approach_height_mm, "height above the start before descending (mm)",
             Range::LeftOpen(0, 500).Because("UR3e reach 500 mm"));
    a->Visit("approach_time_s", &approach_time_s, "home to above-start move duration (s)",
             Range::LeftOpen(0, 60).Because("a minute for a joint move is a stalled robot"));
    a->Visit("descend_speed_mm_s", &descend_speed_mm_s, "descent speed (mm/s)",
             Range::LeftOpen(0, 1000).Because("UR3e tool speed limit 1 m/s"));
    a->Visit("settle_time_s", &settle_time_s, "dwell at the start (s)",
             Range::Closed(0, 60).Because("a dwell longer than a minute is a stalled scan"));
    a->Visit("segments", &segments,
             "moves: offset_mm (T), rotation_deg (start face frame), duration_s, profile, record");
  }
  /// No segments, or no recorded segment, is a ValidationError.
  void Validate() const;
};

/// Which calibration an anatomy scan (`bifurc scan`, `bifurc export --robot`) declares in its
/// sweep.yaml.
enum class ScanCalibration {
  kAssumed,    ///< the CAD X_PI and pose_time_offset_s 0 (what the robot believes)
  kEstimated,  ///< the estimate: from calibration.estimate_file, or, when that is empty,
               ///< from simulating and solving this scenario's calibration first
};
BIFURC_ENUM_NAMES(ScanCalibration, {ScanCalibration::kAssumed, "assumed"},
                  {ScanCalibration::kEstimated, "estimated"});

/// How the simulated calibration recording is acquired.
enum class CalibrationAcquisition {
  kRobot,     ///< the UR3e follows the trajectory (calibration_scan.h); poses from its encoders
  kFreehand,  ///< a hand moves a tracked probe along it; a PLUS recording (freehand_calibration.h)
};
BIFURC_ENUM_NAMES(CalibrationAcquisition, {CalibrationAcquisition::kRobot, "robot"},
                  {CalibrationAcquisition::kFreehand, "freehand"});

/// A rigid pose a freehand recording's scenario gives (a marker, the tracker, the image in a
/// frame): CalibrationConfig's translation_mm and rotation_wxyz, bounded as scenario keys are.
struct TrackedPoseConfig : CalibrationConfig {
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("translation_mm", &translation_mm, "origin in the parent frame (mm)",
             Range::Closed(-3000, 3000).Because("an optical tracker sees about 3 m; what it relates lies within that"));
    a->Visit("rotation_wxyz", &rotation_wxyz, "rotation in the parent frame as a unit quaternion w, x, y, z",
             Range::Closed(-1, 1).Because("the components of a unit quaternion"));
  }
};

/// A freehand tracked calibration recording as PLUS makes one (docs/calibration.md, "A
/// simulated freehand recording"): an optical tracker sees a marker on the probe (frame P) and a
/// reference marker fixed to the phantom; each image comes with ProbeToTracker and
/// ReferenceToTracker. The true calibration is image_in_marker with scan.faults.calibration_*,
/// the pose lags as scan.faults.pose_delay_ms says (the other faults are the robot's), and the
/// image's true pixel spacing and skew differ from the nominal (probe) ones by the errors here.
struct FreehandConfig {
  /// Nominal image frame I in the probe marker frame P (what a CAD model of the marker mount says).
  TrackedPoseConfig image_in_marker{{{-20, 15, 120}, {0.9238795, 0, 0.3826834, 0}}};
  TrackedPoseConfig tracker_in_phantom{{{100, -900, 600}, {0.8660254, -0.5, 0, 0}}};  ///< the camera in T
  TrackedPoseConfig reference_in_phantom{{{-60, 0, 10}, {1, 0, 0, 0}}};               ///< the reference marker in T
  std::array<double, 2> pixel_spacing_error_percent{0, 0};  ///< true spacing = nominal * (1 + e / 100)
  double skew_deg = 0;             ///< the true image axes meet at 90 - skew
  double tracking_noise_mm = 0;    ///< per frame and marker, each axis (std)
  double tracking_noise_deg = 0;   ///< per frame and marker, each axis of a rotation vector (std)
  double invalid_tracking_fraction = 0;  ///< frames whose ReferenceToTracker is INVALID (occluded)
  /// How the hand holds the probe against the trajectory's face orientation: a rotation vector
  /// in the face frame (x lateral, y beam, z elevation; deg) applied throughout (fCal users hold
  /// the probe turned so that the N-wires cross the image obliquely).
  std::array<double, 3> hand_turn_deg{0, 0, 0};
  double tremor_mm = 0.1;          ///< hand tremor: amplitude of each of 3 sines (3-9 Hz) per axis
  double tremor_deg = 0.1;
  bool validation_recording = true;  ///< a second recording: the segments' targets in reverse order

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("image_in_marker", &image_in_marker, "nominal image frame I in the probe marker frame P");
    a->Visit("tracker_in_phantom", &tracker_in_phantom, "the tracker (camera) in the phantom frame T");
    a->Visit("reference_in_phantom", &reference_in_phantom, "the reference marker fixed to the phantom, in T");
    a->Visit("pixel_spacing_error_percent", &pixel_spacing_error_percent,
             "true pixel spacing against the nominal one, lateral and axial (%)",
             Range::Closed(-20, 20).Because("a scanner's spacing is off by a few percent at most"));
    a->Visit("skew_deg", &skew_deg, "true image axes meet at 90 - skew (deg)",
             Range::Closed(-1, 1).Because("PLUS warns beyond 1 deg of skew"));
    a->Visit("tracking_noise_mm", &tracking_noise_mm, "tracking noise per frame and marker, each axis (mm, std)",
             Range::Closed(0, 5).Because("optical and electromagnetic trackers: 0.1-1 mm"));
    a->Visit("tracking_noise_deg", &tracking_noise_deg, "tracking noise per frame and marker, each axis (deg, std)",
             Range::Closed(0, 5).Because("optical and electromagnetic trackers: 0.1-1 deg"));
    a->Visit("invalid_tracking_fraction", &invalid_tracking_fraction,
             "frames whose ReferenceToTracker is INVALID (the marker occluded)", Range::RightOpen(0, 1).Because("a fraction"));
    a->Visit("hand_turn_deg", &hand_turn_deg,
             "the probe turned in the hand throughout: rotation vector in the face frame (x lateral, y beam, z elevation; deg)",
             Range::Closed(-45, 45).Because("the image must still cut the wires"));
    a->Visit("tremor_mm", &tremor_mm, "hand tremor amplitude of each sine (mm)",
             Range::Closed(0, 10).Because("physiological tremor is below a millimetre"));
    a->Visit("tremor_deg", &tremor_deg, "hand tremor amplitude of each sine (deg)",
             Range::Closed(0, 10).Because("physiological tremor is below a degree"));
    a->Visit("validation_recording", &validation_recording, "record a second sweep (the segments' targets in reverse order) for validation");
  }
};

/// Scenario section `calibration`.
struct CalibrationSectionConfig {
  ScanCalibration scan_calibration = ScanCalibration::kAssumed;
  std::string estimate_file;  ///< calibration.yaml written by `bifurc calibrate` ("": solve)
  CalibrationAcquisition acquisition = CalibrationAcquisition::kRobot;
  WirePhantomConfig phantom;
  CalibrationTrajectoryConfig trajectory;
  FreehandConfig freehand;
  WireCalibrationConfig estimator;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("scan_calibration", &scan_calibration,
             "assumed | estimated: X_PI and pose_time_offset_s that scans write to sweep.yaml");
    a->Visit("estimate_file", &estimate_file,
             "calibration.yaml of bifurc calibrate for scan_calibration: estimated (empty: "
             "simulate and solve this scenario's calibration first)");
    a->Visit("acquisition", &acquisition,
             "robot | freehand: bifurc calibrate SCENARIO simulates the UR3e's recording or a freehand tracked "
             "PLUS recording");
    a->Visit("phantom", &phantom, "the simulated wire phantom in its water tank");
    a->Visit("trajectory", &trajectory, "the calibration trajectory over the phantom (the robot's, or the hand's)");
    a->Visit("freehand", &freehand, "the freehand tracked recording (acquisition: freehand)");
    a->Visit("estimator", &estimator, "wire echo detection and the calibration solver");
  }
};

}  // namespace bifurc
