#pragma once
/// @file
/// Configuration of the simulated robotic scan (docs/robot.md): the UR3e, its probe, the leg on
/// the table (`robot` section), the sweep and its faults (`scan` section) and the headless
/// rendering (`render` section). Data only; validation is in robot_config.cc, the behaviour in
/// scan_scene.cc (the MJCF), scan_simulator.cc (the controller) and scan_renderer.cc (OSMesa).
///
/// Units: config fields carry their unit in the name (mm, deg, s, Hz, kg, N); the code converts
/// them to SI once, when it builds the scene.

#include <array>
#include <string>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// The linear ultrasound probe held by the flange (a point-of-care linear transducer).
struct ProbeBodyConfig {
  double length_mm = 150;     ///< flange plane to the transducer face along the flange z axis
  double aperture_mm = 40;    ///< width of the transducer face (lateral, x_I)
  double thickness_mm = 12;   ///< size of the face along the elevation (z_I, the sweep direction)
  double lens_radius_mm = 4;  ///< the face is a half-cylinder (capsule) of this radius
  double mass_kg = 0.25;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("length_mm", &length_mm, "flange to transducer face along the tool axis (mm)",
             Range::LeftOpen(0, 500).Because("no longer than the UR3e's 500 mm reach"));
    a->Visit("aperture_mm", &aperture_mm, "transducer face width, lateral (mm)",
             Range::LeftOpen(0, 200).Because("linear arrays are 2.5-6 cm wide, curved ones up to 10"));
    a->Visit("thickness_mm", &thickness_mm, "transducer face size along the elevation (mm)",
             Range::LeftOpen(0, 100).Because("a hand-held probe head"));
    a->Visit("lens_radius_mm", &lens_radius_mm, "radius of the cylindrical face lens (mm)",
             Range::LeftOpen(0, 100).Because("a hand-held probe head"));
    a->Visit("mass_kg", &mass_kg, "probe and holder mass (kg)",
             Range::LeftOpen(0, 3).Because("UR3e payload 3 kg"));
  }
  void Validate() const;
};

/// The leg (a box whose top face is the skin plane z_L = 0) and the table below it.
struct LegConfig {
  /// Origin of the phantom frame L in the robot base frame W (mm).
  std::array<double, 3> origin_in_base_mm{-380, 0, 0};
  /// Orientation of L in W as roll, pitch, yaw (deg): R_WL = Rz(yaw) Ry(pitch) Rx(roll).
  std::array<double, 3> rpy_deg{0, 0, -90};
  /// Box size: width along x_L, length along y_L, thickness along z_L (mm).
  std::array<double, 3> size_mm{160, 400, 140};
  /// Centre of the box's top face in L (x_L, y_L; mm). The top face is at z_L = 0.
  std::array<double, 2> top_centre_in_L_mm{20, 100};
  /// Skin contact softness: MuJoCo solref (time constant s, damping ratio).
  std::array<double, 2> solref{0.2, 1.0};
  /// Skin contact impedance: MuJoCo solimp (dmin, dmax, width m, midpoint, power).
  std::array<double, 5> solimp{0.5, 0.95, 0.01, 0.5, 2};  // about 5 N at 3 mm
  /// Sliding friction probe-skin. 0 (default): gel-lubricated, frictionless contact (condim 1).
  /// > 0 uses MuJoCo's soft pyramidal friction (condim 3), which in this setup makes the contact
  /// force vary strongly (docs/robot.md).
  double friction = 0;
  double table_thickness_mm = 40;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("origin_in_base_mm", &origin_in_base_mm, "origin of phantom frame L in W (mm)",
             Range::Closed(-2000, 2000).Because("within the UR3e's 500 mm reach plus a leg's length"));
    a->Visit("rpy_deg", &rpy_deg, "orientation of L in W, roll pitch yaw (deg), Rz*Ry*Rx",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("size_mm", &size_mm, "leg box width (x_L), length (y_L), thickness (z_L) (mm)",
             Range::LeftOpen(0, 1000).Because("a leg, groin to ankle, is under 1 m"));
    a->Visit("top_centre_in_L_mm", &top_centre_in_L_mm, "centre of the leg's top face (the skin, z_L = 0) in L, x and y (mm)",
             Range::Closed(-1000, 1000).Because("within a leg's length of L"));
    a->Visit("solref", &solref, "skin contact MuJoCo solref: time constant (s), damping ratio",
             Range::LeftOpen(0, 10).Because("MuJoCo solref: a time constant or damping ratio above 10 is no contact"));
    a->Visit("solimp", &solimp, "skin contact MuJoCo solimp: dmin dmax width(m) midpoint power",
             Range::Closed(0, 10).Because("MuJoCo solimp: dmin, dmax, midpoint in [0, 1], width (m) and power small"));
    a->Visit("friction", &friction, "sliding friction coefficient probe-skin",
             Range::Closed(0, 2).Because("gel 0.01-0.1, dry rubber on skin about 1"));
    a->Visit("table_thickness_mm", &table_thickness_mm, "table slab below the leg (mm)",
             Range::LeftOpen(0, 500).Because("a table slab"));
  }
  void Validate() const;
};

/// The UR3e, its servo loop and the simulation settings.
struct RobotConfig {
  /// Joint angles the robot starts from (deg): pan, lift, elbow, wrist 1, 2, 3.
  std::array<double, 6> home_joints_deg{0, -90, 90, -90, -90, 0};
  int physics_rate_hz = 600;       ///< MuJoCo time step = 1 / physics_rate_hz
  double ik_damping = 0.01;        ///< damped least squares lambda (m or rad)
  double ik_gain_per_s = 30;       ///< task-space error feedback gain of the differential IK
  double max_tracking_error_mm = 5;  ///< larger tracking error during the sweep is an error
  ProbeBodyConfig probe;
  LegConfig leg;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("home_joints_deg", &home_joints_deg, "start joint angles (deg)",
             Range::Closed(-360, 360).Because("UR3e joint limits +-360 deg"));
    a->Visit("physics_rate_hz", &physics_rate_hz, "physics steps per second (multiple of frame rate)",
             Range::Closed(100, 10000).Because("slower is unstable for contact; faster only costs"));
    a->Visit("ik_damping", &ik_damping, "damped-least-squares lambda",
             Range::LeftOpen(0, 10).Because("lambda in m or rad: beyond 10 the arm stops moving"));
    a->Visit("ik_gain_per_s", &ik_gain_per_s, "differential IK error gain (1/s)",
             Range::LeftOpen(0, 500).Because("at most the UR3e's 500 Hz control rate"));
    a->Visit("max_tracking_error_mm", &max_tracking_error_mm, "probe tracking error that aborts the sweep (mm)",
             Range::LeftOpen(0, 100).Because("larger errors miss the leg"));
    a->Visit("probe", &probe, "the probe on the flange");
    a->Visit("leg", &leg, "the leg and table; places phantom frame L");
  }
};

/// How the subject moves during the sweep (the robot does not know about it).
enum class SubjectMotion {
  kNone,
  kDrift,     ///< constant velocity drift_mm_s along direction_in_L
  kPeriodic,  ///< amplitude_mm * sin(2 pi t / period_s) along direction_in_L
};
BIFURC_ENUM_NAMES(SubjectMotion, {SubjectMotion::kNone, "none"}, {SubjectMotion::kDrift, "drift"},
                  {SubjectMotion::kPeriodic, "periodic"});

/// Realism and faults of the recording. Every fault is off by default. Each one acts on exactly
/// one thing (docs/robot.md#faults); each draws from its own random stream derived from the
/// scenario seed, so turning one on does not change another's draws.
struct ScanFaultsConfig {
  /// Error of the true probe-to-image calibration against the assumed X_PI written to
  /// sweep.yaml: X_PI_true = X_PI_assumed * X_err, X_err = (translation, rotation vector), in I.
  std::array<double, 3> calibration_translation_mm{0, 0, 0};
  std::array<double, 3> calibration_rotation_deg{0, 0, 0};  ///< rotation vector (deg), in I
  double pose_delay_ms = 0;       ///< pose sample time - image time (constant part)
  double pose_jitter_ms = 0;      ///< std. dev. of the per-frame random part of that lag
  double encoder_noise_deg = 0;   ///< std. dev. of per-joint noise on reported joint angles
  SubjectMotion subject_motion = SubjectMotion::kNone;
  std::array<double, 3> motion_direction_in_L{0, 0, 1};  ///< normalised when applied
  double drift_mm_s = 0;
  double amplitude_mm = 0;
  double period_s = 4;
  double drop_probability = 0;  ///< chance that a frame is lost (absent from the recording)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("calibration_translation_mm", &calibration_translation_mm, "true X_PI = assumed X_PI * error; error translation in I (mm)",
             Range::Closed(-100, 100).Because("a calibration 10 cm off puts the image beside the probe"));
    a->Visit("calibration_rotation_deg", &calibration_rotation_deg, "error rotation vector in I (deg)",
             Range::Closed(-180, 180).Because("half a turn each way"));
    a->Visit("pose_delay_ms", &pose_delay_ms, "pose time minus image time, constant (ms)",
             Range::Closed(-1000, 1000).Because("tracking lags are tens of ms; 1 s is a lost clock"));
    a->Visit("pose_jitter_ms", &pose_jitter_ms, "std. dev. of per-frame pose time jitter (ms)",
             Range::Closed(0, 1000).Because("tracking lags are tens of ms; 1 s is a lost clock"));
    a->Visit("encoder_noise_deg", &encoder_noise_deg, "std. dev. of joint angle noise (deg)",
             Range::Closed(0, 10).Because("UR3e repeatability 0.03 mm: encoder noise is far below a degree"));
    a->Visit("subject_motion", &subject_motion, "none | drift | periodic");
    a->Visit("motion_direction_in_L", &motion_direction_in_L, "direction of subject motion in L",
             Range::Closed(-1000, 1000).Because("a direction, normalised when applied: components past 1000 are a typo"));
    a->Visit("drift_mm_s", &drift_mm_s, "drift speed (mm/s)",
             Range::Closed(-100, 100).Because("a subject moving 10 cm/s is getting up"));
    a->Visit("amplitude_mm", &amplitude_mm, "periodic motion amplitude (mm)",
             Range::Closed(0, 100).Because("breathing and fidgeting move the leg mm to cm"));
    a->Visit("period_s", &period_s, "periodic motion period (s)",
             Range::LeftOpen(0, 3600).Because("an hour: longer than any sweep"));
    a->Visit("drop_probability", &drop_probability, "probability that a frame is dropped",
             Range::RightOpen(0, 1).Because("a probability; 1 would drop every frame"));
  }
  void Validate() const;
};

/// The image grid the recorded sweep declares (sweep.yaml). Not a scenario section of its own:
/// the CLI fills it from the ultrasound probe's grid (`probe.image_width_px`, ...), so that the
/// synthesizer and the recorded poses agree.
struct ScanImageConfig {
  int width_px = 256;
  int height_px = 256;
  double width_mm = 38;  ///< lateral extent of the image (the aperture imaged)
  double depth_mm = 50;  ///< axial extent

  double lateral_spacing_mm() const { return width_mm / width_px; }
  double axial_spacing_mm() const { return depth_mm / height_px; }
};

/// Where the probe poses of a simulated sweep come from (bifurc run, bifurc export).
enum class ScanPoses {
  kStraight,  ///< a straight constant-speed transverse sweep on the skin, W = L, no faults
  kRobot,     ///< the MuJoCo UR3e scan of the robot and scan sections, with the faults
};
BIFURC_ENUM_NAMES(ScanPoses, {ScanPoses::kStraight, "straight"}, {ScanPoses::kRobot, "robot"});

/// The sweep (paper section "Experiments": transverse, proximal to distal, 0.05 m/s, 30 fps).
struct ScanConfig {
  ScanPoses poses = ScanPoses::kStraight;
  std::array<double, 3> start_in_L_mm{0, 0, 0};    ///< transducer-face centre at the first frame
  std::array<double, 3> direction_in_L{0, 1, 0};   ///< sweep direction, in the skin plane
  double length_mm = 120;
  double speed_mm_s = 50;
  double frame_rate_hz = 30;
  double contact_depth_mm = 3;    ///< commanded face depth below the skin plane
  double tilt_deg = 0;            ///< probe tilt about its lateral axis (+ leans the face forward)
  double approach_height_mm = 40; ///< above the start (skin plane) before descending
  double approach_time_s = 1.0;   ///< joint-space move from home to above the start
  double descend_speed_mm_s = 25;
  double settle_time_s = 0.5;     ///< dwell in contact before the sweep
  double ramp_time_s = 0.3;       ///< smooth acceleration to sweep speed, ends at the start
  double lift_height_mm = 40;
  double press_depth_mm = 0;      ///< robot: extra face depth at the peak of a press-and-release swing
  double press_period_s = 1.5;    ///< robot: period of the swing
  ScanFaultsConfig faults;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("poses", &poses,
             "straight (constant-speed sweep on the skin, W = L, faults off) | robot (MuJoCo UR3e)");
    a->Visit("start_in_L_mm", &start_in_L_mm, "face centre at the first frame, in L (mm)",
             Range::Closed(-1000, 1000).Because("on a leg under 1 m long"));
    a->Visit("direction_in_L", &direction_in_L, "sweep direction in L (normalised)",
             Range::Closed(-1000, 1000).Because("a direction, normalised when applied: components past 1000 are a typo"));
    a->Visit("length_mm", &length_mm, "recorded sweep length (mm)",
             Range::LeftOpen(0, 1000).Because("a leg, groin to ankle, is under 1 m"));
    a->Visit("speed_mm_s", &speed_mm_s, "sweep speed (mm/s)",
             Range::LeftOpen(0, 1000).Because("UR3e tool speed limit 1 m/s"));
    a->Visit("frame_rate_hz", &frame_rate_hz, "image frame rate (Hz)",
             Range::LeftOpen(0, 1000).Because("B-mode runs at tens to a few hundred frames per second"));
    a->Visit("contact_depth_mm", &contact_depth_mm, "commanded face depth below skin (mm)",
             Range::Closed(0, 20).Because("skin indentation of a sweep, a few mm"));
    a->Visit("tilt_deg", &tilt_deg, "probe tilt about its lateral axis (deg)",
             Range::Closed(-30, 30).Because("beyond 30 deg the face loses contact"));
    a->Visit("approach_height_mm", &approach_height_mm, "height above start before descent (mm)",
             Range::LeftOpen(0, 500).Because("UR3e reach 500 mm"));
    a->Visit("approach_time_s", &approach_time_s, "home to above-start move duration (s)",
             Range::LeftOpen(0, 60).Because("a minute for a joint move is a stalled robot"));
    a->Visit("descend_speed_mm_s", &descend_speed_mm_s, "descent speed (mm/s)",
             Range::LeftOpen(0, 1000).Because("UR3e tool speed limit 1 m/s"));
    a->Visit("settle_time_s", &settle_time_s, "dwell in contact before sweeping (s)",
             Range::Closed(0, 60).Because("a dwell longer than a minute is a stalled scan"));
    a->Visit("ramp_time_s", &ramp_time_s, "acceleration time to sweep speed (s)",
             Range::LeftOpen(0, 60).Because("a dwell longer than a minute is a stalled scan"));
    a->Visit("lift_height_mm", &lift_height_mm, "lift-off height after the sweep (mm)",
             Range::LeftOpen(0, 500).Because("UR3e reach 500 mm"));
    a->Visit("press_depth_mm", &press_depth_mm,
             "robot: extra face depth at the peak of a press-and-release swing from the first image to the end of the "
             "sweep, so that veins flatten and recover under MuJoCo's contact force (mm); 0 holds the contact depth",
             Range::Closed(0, 20).Because("skin indentation of a sweep, a few mm"));
    a->Visit("press_period_s", &press_period_s, "robot: period of the press-and-release swing (s)",
             Range::Closed(0.1, 60).Because("a press-release takes a fraction of a second to seconds"));
    a->Visit("faults", &faults, "faults and realism of the recording");
  }
  void Validate() const;
};

/// Headless rendering (bifurc render): an orbit camera looking at a point given in L.
struct RenderConfig {
  int width_px = 640;
  int height_px = 480;
  std::array<double, 3> lookat_in_L_mm{0, 40, 80};
  double distance_mm = 1100;
  double azimuth_deg = 135;   ///< MuJoCo free-camera azimuth, in W
  double elevation_deg = -25;
  double fovy_deg = 45;
  double leg_alpha = 0.35;    ///< leg opacity (vessels show through when < 1)
  double frame_rate_hz = 30;  ///< rendered frames per simulated second
  bool video = true;          ///< also write scan.mp4
  bool vessels = true;        ///< draw the phantom's vessel trees inside the leg

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("width_px", &width_px, "image width (px)",
             Range::Closed(16, 4096).Because("an OSMesa buffer of at most 4096 px a side"));
    a->Visit("height_px", &height_px, "image height (px)",
             Range::Closed(16, 4096).Because("an OSMesa buffer of at most 4096 px a side"));
    a->Visit("lookat_in_L_mm", &lookat_in_L_mm, "camera target in L (mm)",
             Range::Closed(-2000, 2000).Because("within the robot's scene"));
    a->Visit("distance_mm", &distance_mm, "camera distance from the target (mm)",
             Range::LeftOpen(0, 10000).Because("the scene is about a metre across"));
    a->Visit("azimuth_deg", &azimuth_deg, "camera azimuth (deg)",
             Range::Closed(-360, 360).Because("one turn either way"));
    a->Visit("elevation_deg", &elevation_deg, "camera elevation (deg)",
             Range::Closed(-90, 90).Because("straight down to straight up"));
    a->Visit("fovy_deg", &fovy_deg, "vertical field of view (deg)",
             Range::Open(0, 180).Because("a perspective camera"));
    a->Visit("leg_alpha", &leg_alpha, "leg opacity",
             Range::Closed(0, 1).Because("an opacity"));
    a->Visit("frame_rate_hz", &frame_rate_hz, "rendered frames per simulated second",
             Range::LeftOpen(0, 1000).Because("a video; the simulation steps at most 10 kHz"));
    a->Visit("video", &video, "write scan.mp4 besides the PNG frames");
    a->Visit("vessels", &vessels, "draw the phantom's vessel trees (arteries red, veins blue)");
  }
};

}  // namespace bifurc
