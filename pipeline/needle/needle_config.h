#pragma once
/// @file
/// Scenario section `needle`: how the robot sends a needle from BIFURC's insertion site
/// (docs/needle.md). After the sweep, the robot puts the probe over the chosen insertion point
/// (a transverse image centred on the artery), measures the artery in that image's segmentation
/// and drives a needle from a guide on the flange at a fixed angle to the skin: out of plane
/// through the transverse image (the usual way with a transverse probe) or in plane, entering
/// caudal of the site and pointing cranially (retrograde, as femoral arterial access does) or the
/// other way. Data only; the plan is in needle_plan.h, the outcome in
/// pipeline/scoring/needle_outcome.h. Units in the names, converted once where they are read.

#include <array>
#include <string>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// How the needle meets the image plane.
enum class NeedleApproach {
  kOutOfPlane,  ///< through the transverse image plane at the target (seen as a bright dot)
  kInPlane,     ///< in the image plane, entering from the image's right (+x_I) side
};
BIFURC_ENUM_NAMES(NeedleApproach, {NeedleApproach::kOutOfPlane, "out_of_plane"},
                  {NeedleApproach::kInPlane, "in_plane"});

/// Which way an out-of-plane needle points along the leg.
enum class NeedleDirection {
  kRetrograde,  ///< entering caudal of the site, pointing cranially (femoral arterial access)
  kAntegrade,   ///< entering cranial of the site, pointing caudally
};
BIFURC_ENUM_NAMES(NeedleDirection, {NeedleDirection::kRetrograde, "retrograde"},
                  {NeedleDirection::kAntegrade, "antegrade"});

/// Where in the measured artery the tip is sent.
enum class NeedleTarget {
  kCentre,        ///< the centre of the artery's cross-section in the site image
  kAnteriorWall,  ///< just inside its anterior (near) wall: anterior_wall_margin_mm below it
};
BIFURC_ENUM_NAMES(NeedleTarget, {NeedleTarget::kCentre, "centre"}, {NeedleTarget::kAnteriorWall, "anterior_wall"});

/// Which of BIFURC's bifurcations the robot acts on when it reports several.
enum class NeedleChoice {
  kMostPairs,  ///< the one most track pairs support (ties: the earliest)
  kFirst,      ///< the earliest in the sweep
  kLateral,    ///< the most lateral insertion point: the artery lies lateral of the vein (NAVeL)
};
BIFURC_ENUM_NAMES(NeedleChoice, {NeedleChoice::kMostPairs, "most_pairs"}, {NeedleChoice::kFirst, "first"},
                  {NeedleChoice::kLateral, "lateral"});

/// Which vessel of the site image the robot takes for the artery.
enum class NeedleSiteVessel {
  kNearest,  ///< the region holding the insertion point (or the nearest to it)
  /// That region, unless a vessel of at least a third of its area lies beside it on the lateral
  /// side (within lateral_search_mm, depth within half that): then the nearest such one. In the
  /// femoral triangle the artery lies lateral of the vein, so an insertion point BIFURC put on
  /// the vein (a saphenofemoral junction taken for the bifurcation) moves to the artery.
  kLateral,
};
BIFURC_ENUM_NAMES(NeedleSiteVessel, {NeedleSiteVessel::kNearest, "nearest"}, {NeedleSiteVessel::kLateral, "lateral"});

/// Outer diameter of a needle of `gauge` (ISO 9626 nominal, regular wall), metres; 0 when the
/// gauge has no entry (14 to 27 G have).
double NeedleOuterDiameterM(int gauge);

/// The section.
struct NeedleConfig {
  bool enabled = true;  ///< send a needle after BIFURC (needs a bifurcation with an insertion point)
  double guide_angle_deg = 45;  ///< angle of the needle to the skin
  NeedleApproach approach = NeedleApproach::kOutOfPlane;
  NeedleDirection direction = NeedleDirection::kRetrograde;
  NeedleTarget target = NeedleTarget::kCentre;
  double anterior_wall_margin_mm = 1.5;  ///< target anterior_wall: this far below the wall
  int gauge = 18;                        ///< 18 G: 1.27 mm, the usual for femoral access
  double depth_error_sd_mm = 0.5;        ///< sd of the executed advance about the planned one
  double overshoot_mm = 0;               ///< advance beyond the target (negative: short of it)
  /// Anterior wall indentation before the tip punctures it (docs/needle.md, "Tenting").
  double artery_tenting_mm = 1.0;
  double vein_tenting_mm = 3.0;
  // Both lateral: chosen on anatomies 2001-2030 and confirmed on 4001-4030 (docs/results.md,
  // "The needle"), against most_pairs + nearest.
  NeedleChoice choose = NeedleChoice::kLateral;
  NeedleSiteVessel site_vessel = NeedleSiteVessel::kLateral;
  double lateral_search_mm = 20;  ///< site_vessel lateral: how far beside the region to look
  /// Where the leg is at the insertion against where it was at the end of the sweep (subject
  /// motion between scan and insertion), mm in the leg's frame L.
  std::array<double, 3> leg_shift_mm{0, 0, 0};
  int frames = 12;  ///< images at the insertion pose while the needle advances (--save needle)
  /// The guide on the flange (robot sweeps: the arm's contacts at the insertion pose,
  /// sim/robot/insertion_reach.h): a capsule on the needle's line from `guide_standoff_mm` above
  /// the planned skin entry (along the line) for `guide_length_mm` towards the flange.
  double guide_standoff_mm = 20;
  double guide_length_mm = 60;
  double guide_radius_mm = 4;
  double insertion_speed_mm_s = 5;  ///< how fast the needle advances (the frames' times)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled, "send a needle from BIFURC's insertion site and score its outcome");
    a->Visit("guide_angle_deg", &guide_angle_deg, "angle of the needle to the skin (deg)",
             Range::Closed(20, 70).Because("the flange guide's range; femoral access is done at 30-45 deg"));
    a->Visit("approach", &approach, "out_of_plane (through the transverse image) | in_plane");
    a->Visit("direction", &direction,
             "retrograde (enters caudal, points cranially: arterial access) | antegrade (out of plane)");
    a->Visit("target", &target, "centre | anterior_wall: where in the measured artery the tip is sent");
    a->Visit("anterior_wall_margin_mm", &anterior_wall_margin_mm, "target anterior_wall: depth below the wall (mm)",
             Range::Closed(0, 10).Because("within a lumen: the CFA is 4-10 mm wide"));
    a->Visit("gauge", &gauge, "needle gauge (G); 18 G is 1.27 mm wide",
             Range::Closed(14, 27).Because("ISO 9626 gauges of vascular access needles (14 G 2.1 mm to 27 G 0.41 mm)"));
    a->Visit("depth_error_sd_mm", &depth_error_sd_mm, "sd of the executed advance about the planned one (mm)",
             Range::Closed(0, 20).Because("insertion stages are repeatable to tenths of a mm; tissue slip to a few mm"));
    a->Visit("overshoot_mm", &overshoot_mm, "advance beyond the planned target (mm; negative: short of it)",
             Range::Closed(-30, 30).Because("within the depth of the femoral artery below the skin"));
    a->Visit("artery_tenting_mm", &artery_tenting_mm, "anterior arterial wall indentation before puncture (mm)",
             Range::Closed(0, 20).Because("a few mm at most: the artery rolls away beyond that"));
    a->Visit("vein_tenting_mm", &vein_tenting_mm, "anterior venous wall indentation before puncture (mm)",
             Range::Closed(0, 30).Because("a vein at 5-15 mmHg can be pressed flat (its whole height)"));
    a->Visit("choose", &choose,
             "most_pairs | first | lateral (the most lateral insertion point): which detected bifurcation the "
             "robot acts on");
    a->Visit("site_vessel", &site_vessel,
             "nearest (the region at the insertion point) | lateral (a vessel beside it on the lateral side, when "
             "there is one: the artery lies lateral of the vein): the artery in the site image");
    a->Visit("lateral_search_mm", &lateral_search_mm, "site_vessel lateral: how far beside the region to look (mm)",
             Range::Closed(2, 40).Because("the CFV lies 6-16 mm medial of the CFA (centres)"));
    a->Visit("leg_shift_mm", &leg_shift_mm, "leg displacement between the end of the sweep and the insertion (mm, frame L)",
             Range::Closed(-100, 100).Because("a patient shifting on the table moves cm, not dm"));
    a->Visit("frames", &frames, "images at the insertion pose while the needle advances (--save needle)",
             Range::Closed(2, 200).Because("a few per mm of advance; the frames stay in memory"));
    a->Visit("guide_standoff_mm", &guide_standoff_mm,
             "robot: the needle guide's near end, along the needle from the planned skin entry (mm)",
             Range::Closed(0, 100).Because("a flange guide holds the needle a few cm above the skin"));
    a->Visit("guide_length_mm", &guide_length_mm, "robot: the needle guide's length along the needle (mm)",
             Range::Closed(5, 200).Because("a guide sleeve is cm long; it must fit between the skin and the flange"));
    a->Visit("guide_radius_mm", &guide_radius_mm, "robot: the needle guide's radius about the needle (mm)",
             Range::Closed(1, 30).Because("a sleeve or clamp around the needle, mm to a few cm wide"));
    a->Visit("insertion_speed_mm_s", &insertion_speed_mm_s,
             "speed of the needle's advance (mm/s): the needle frames' times, so pulsation moves between them",
             Range::LeftOpen(0, 100).Because("manual and robotic insertions advance a few mm/s; 100 mm/s is a stab"));
  }
  /// Checks the gauge has an entry (NeedleOuterDiameterM); the in-plane / antegrade contradiction
  /// is refused with the other cross-key checks (tools/runner/runner.h, CheckNeedleKeys).
  void Validate() const;
};

}  // namespace bifurc
