#pragma once
/// @file
/// Every parameter of the BIFURC pipeline (paper section METHODS, Table "Empirically determined
/// hyper-parameters"), with units in the field names, and every ambiguity listed in
/// `../shared/facts/bifurc-method.md` exposed as a named option. Data only; the presets and
/// checks are in pipeline_config.cc, the stages in their own files.
///
/// Units: the paper states none. We read delta_n and delta_s as pixels of the segmentation
/// mask, delta_t as seconds, and the distances delta_td, delta_h, delta_sd, delta_bd as
/// millimetres in the robot base frame W (see docs/pipeline.md).

#include <string>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// How one erosion step is computed (paper section "Erosion").
enum class ErosionRule {
  kErode,         ///< true 3x3 erosion: removes every boundary pixel (the text's intent)
  kBoxThreshold,  ///< the paper's formula: 3x3 box sum / 9 thresholded at 0.5 (a majority filter)
};
BIFURC_ENUM_NAMES(ErosionRule, {ErosionRule::kErode, "erode"},
                  {ErosionRule::kBoxThreshold, "box_threshold"});

/// When erosion stops.
enum class ErosionStop {
  kPerSegment,  ///< each segment (and each piece it splits into) stops once its MEC radius < delta_s
  kGlobal,      ///< the whole frame is eroded until every segment's MEC radius < delta_s (literal)
};
BIFURC_ENUM_NAMES(ErosionStop, {ErosionStop::kPerSegment, "per_segment"},
                  {ErosionStop::kGlobal, "global"});

/// What per-segment erosion does with a piece that erodes away (a thin or elongated section:
/// an oblique branch, a flattened vein) before its MEC radius falls below delta_s.
enum class ErosionVanishing {
  kDrop,      ///< the piece is gone: no detection (the literal loop)
  kKeepLast,  ///< the piece's last non-empty level is its eroded segment (converged = false)
};
BIFURC_ENUM_NAMES(ErosionVanishing, {ErosionVanishing::kDrop, "drop"},
                  {ErosionVanishing::kKeepLast, "keep_last"});

/// How the tracking gate delta_td is applied to the Hungarian assignment.
enum class TrackGating {
  kRejectAfter,   ///< solve on plain distances, then reject pairs farther than delta_td (paper)
  kForbidInCost,  ///< pairs beyond delta_td get a prohibitive cost before solving
};
BIFURC_ENUM_NAMES(TrackGating, {TrackGating::kRejectAfter, "reject_after"},
                  {TrackGating::kForbidInCost, "forbid_in_cost"});

/// What is compared with delta_sd in the merge test.
enum class ClosestDistance {
  kPlain,    ///< ||P1(t1*) - P2(t2*)|| < delta_sd (mm)
  kSquared,  ///< ||P1(t1*) - P2(t2*)||^2 < delta_sd (mm^2), as the paper writes it
};
BIFURC_ENUM_NAMES(ClosestDistance, {ClosestDistance::kPlain, "plain"},
                  {ClosestDistance::kSquared, "squared"});

/// Which point of a group of qualifying bifurcation pairs is reported.
enum class BifurcationPoint {
  kEarliestPair,  ///< midpoint of the earliest (most proximal) qualifying pair
  kMeanOfPairs,   ///< mean of the midpoints of all pairs in the group
};
BIFURC_ENUM_NAMES(BifurcationPoint, {BifurcationPoint::kEarliestPair, "earliest_pair"},
                  {BifurcationPoint::kMeanOfPairs, "mean_of_pairs"});

/// How qualifying bifurcation pairs are grouped into bifurcations. Every rule except
/// single_linkage guarantees that the pairs of one bifurcation have midpoints closer than
/// bifurcation_group_mm to each other (docs/pipeline.md).
enum class BifurcationGrouping {
  /// Pairs of one pair of source tracks in runs of consecutive frames; one bifurcation per run,
  /// made of the run's earliest pairs that are all within bifurcation_group_mm of each other
  /// (the rest of the run is the two vessels staying close, not a new bifurcation).
  kSourcePairRuns,
  /// Complete linkage in time order over all pairs of a merged track: a pair joins the earliest
  /// group all of whose pairs are within bifurcation_group_mm, else starts a new group.
  kCompleteLinkage,
  /// Single linkage: chains along vessels that run close together
  /// and can swallow real bifurcations into one reported at the earliest pair. Kept only to
  /// compare against.
  kSingleLinkage,
};
BIFURC_ENUM_NAMES(BifurcationGrouping, {BifurcationGrouping::kSourcePairRuns, "source_pair_runs"},
                  {BifurcationGrouping::kCompleteLinkage, "complete_linkage"},
                  {BifurcationGrouping::kSingleLinkage, "single_linkage"});

/// Which groups of qualifying pairs are bifurcations (docs/pipeline.md).
enum class BifurcationPairs {
  /// Every group (the paper: any pair of points of different tracks closer than delta_t and
  /// delta_bd). Two vessels that run close together from the sweep's first frame, or a new
  /// branch that starts near two other vessels, give a bifurcation each.
  kAny,
  /// A bifurcation is a branch appearing: a group counts only if its earliest pair holds the
  /// first point of one of its two tracks, that point is not in the sweep's first frame (every
  /// vessel "starts" there: the sweep cannot tell where vessels already together parted), and
  /// of the groups that share that branch start, only the nearest partner's counts.
  kBranchStart,
};
BIFURC_ENUM_NAMES(BifurcationPairs, {BifurcationPairs::kAny, "any"},
                  {BifurcationPairs::kBranchStart, "branch_start"});

/// Which scan direction is cranial.
enum class CranialDirection {
  kEarlier,  ///< proximal-to-distal scan (the paper): earlier frames are cranial
  kLater,    ///< distal-to-proximal scan
};
BIFURC_ENUM_NAMES(CranialDirection, {CranialDirection::kEarlier, "earlier"},
                  {CranialDirection::kLater, "later"});

/// Vessel typing before merging (pipeline/method/vessel_typing.h): none is the
/// paper (one vessel class); otherwise tracks typed vein are left out of merging and
/// bifurcations, so that pairs are sought among arterial (and untyped) tracks only.
enum class VesselTypingMode {
  kNone,         ///< the paper: no typing
  kDoppler,      ///< from the colour Doppler inside each detection (pulsatile or steady flow)
  kCompression,  ///< from the segment area ratio under high and low probe force
  kBoth,         ///< Doppler and compression: agreement, or the one that has a verdict
  kOracle,       ///< from the truth labels (an upper bound no real scan has)
};
BIFURC_ENUM_NAMES(VesselTypingMode, {VesselTypingMode::kNone, "none"}, {VesselTypingMode::kDoppler, "doppler"},
                  {VesselTypingMode::kCompression, "compression"}, {VesselTypingMode::kBoth, "both"},
                  {VesselTypingMode::kOracle, "oracle"});

/// The whole pipeline's configuration. Defaults are the `pigs` preset.
struct PipelineConfig {
  /// Preset the other values started from: pigs | phantom | pig4 (see ApplyPreset).
  std::string preset = "pigs";

  // Erosion and detection (pixels of the mask grid).
  ErosionRule erosion_rule = ErosionRule::kErode;
  ErosionStop erosion_stop = ErosionStop::kPerSegment;
  int max_erosion_iterations = 64;
  ErosionVanishing erosion_vanishing = ErosionVanishing::kDrop;
  double delta_s_px = 6;
  double delta_n_px = 3;

  // Tracking.
  double delta_td_mm = 100;
  TrackGating gating = TrackGating::kRejectAfter;
  int max_missed_frames = 5;
  int min_track_points = 5;
  double dbscan_eps_mm = 5;
  int dbscan_min_points = 3;

  // Merging.
  double delta_h_mm = 200;
  double delta_theta_deg = 10;
  double delta_sd_mm = 10;
  ClosestDistance closest_distance = ClosestDistance::kPlain;
  double parallel_tolerance = 1e-6;
  double bbox_margin_mm = 10;

  // Bifurcations and insertion point.
  double delta_t_s = 0.01;
  double delta_bd_mm = 10;
  BifurcationPoint bifurcation_point = BifurcationPoint::kEarliestPair;
  BifurcationGrouping bifurcation_grouping = BifurcationGrouping::kSourcePairRuns;
  double bifurcation_group_mm = 10;
  // Not the paper's rule (kAny): branch starts succeed more often on held-out anatomies of every
  // preset but the human-like one, where they tie (docs/results.md, "Branch starts").
  BifurcationPairs bifurcation_pairs = BifurcationPairs::kBranchStart;
  double insertion_offset_mm = 20;
  CranialDirection cranial = CranialDirection::kEarlier;
  VesselTypingMode vessel_typing = VesselTypingMode::kNone;
  int typing_min_colour_frames = 3;    ///< coloured frames a track needs to be typed by Doppler
  double typing_min_tilt_deg = 2;      ///< frames whose beam is squarer to the sweep give no evidence
  double typing_min_confidence = 0.6;  ///< a verdict below this confidence stays unknown
  double typing_pulsation_m_s = 0.13;  ///< sd of the along-sweep flow speed: artery at or above, vein below
  int typing_steady_forward_frames = 12;  ///< steady flow along the arterial direction needs this many frames to be a vein
  int typing_split_min_frames = 8;     ///< coloured frames each side of a pulsatile/steady split needs (0: no splits)
  double typing_compression_ratio = 0.7;  ///< area at high / low force: vein at or below, artery above
  double typing_min_force_swing_n = 2;    ///< force range a track's frames need for compression typing (N)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("preset", &preset, "values start from this preset: pigs | phantom | pig4");
    a->Visit("erosion_rule", &erosion_rule,
             "erode = true 3x3 erosion (text); box_threshold = 3x3 box/9 > 0.5 (formula)");
    a->Visit("erosion_stop", &erosion_stop,
             "per_segment = each segment stops below delta_s; global = whole frame (literal)");
    a->Visit("erosion_vanishing", &erosion_vanishing,
             "a segment that erodes away before its MEC radius is below delta_s: drop (no detection) or "
             "keep_last (its last level is detected)");
    a->Visit("max_erosion_iterations", &max_erosion_iterations, "cap on erosion steps so erosion always terminates",
             Range::Closed(0, 10000).Because("more steps than half the 4096 px image side erode nothing more"));
    a->Visit("delta_s_px", &delta_s_px, "erosion stops when the MEC radius is below this (px)",
             Range::LeftOpen(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("delta_n_px", &delta_n_px, "segments whose MEC radius is below this are noise (px)",
             Range::Closed(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("delta_td_mm", &delta_td_mm, "max distance from a track's last point to join it",
             Range::LeftOpen(0, 1000).Because("no farther than the longest sweep (scan.length_mm)"));
    a->Visit("gating", &gating, "reject_after | forbid_in_cost: how delta_td gates the assignment");
    a->Visit("max_missed_frames", &max_missed_frames, "a track unassigned this many consecutive frames terminates",
             Range::Closed(1, 1000).Because("a track lost longer than 1000 frames is another vessel"));
    a->Visit("min_track_points", &min_track_points, "tracks with fewer points are discarded",
             Range::Closed(1, 100000).Because("more than any sweep's frames (scan.length_mm)"));
    a->Visit("dbscan_eps_mm", &dbscan_eps_mm, "DBSCAN neighbourhood radius per track (mm)",
             Range::LeftOpen(0, 1000).Because("no larger than the longest sweep"));
    a->Visit("dbscan_min_points", &dbscan_min_points, "DBSCAN core-point threshold (neighbours incl. the point)",
             Range::Closed(1, 100000).Because("more than any sweep's frames"));
    a->Visit("delta_h_mm", &delta_h_mm, "max difference of mean depth below the skin to merge",
             Range::LeftOpen(0, 300).Because("no deeper than the 300 mm imaging depth limit"));
    a->Visit("delta_theta_deg", &delta_theta_deg, "min angle between track lines to merge",
             Range::Closed(0, 90).Because("the angle between two lines"));
    a->Visit("delta_sd_mm", &delta_sd_mm, "max closest distance between track lines to merge (mm, or mm^2 if squared)",
             Range::LeftOpen(0, 1000000).Because("1000 mm, the longest sweep, or its square when squared"));
    a->Visit("closest_distance", &closest_distance,
             "plain = distance < delta_sd; squared = distance^2 < delta_sd (paper's text)");
    a->Visit("parallel_tolerance", &parallel_tolerance, "lines are parallel when |(V1.V2)^2 - |V1|^2|V2|^2| <= this (unit V: sin^2 angle)",
             Range::Closed(0, 1).Because("sin^2 of an angle"));
    a->Visit("bbox_margin_mm", &bbox_margin_mm, "padding of the all-tracks bounding box the intersection must lie in",
             Range::Closed(0, 1000).Because("no larger than the longest sweep"));
    a->Visit("delta_t_s", &delta_t_s, "max time difference of a bifurcation pair (s)",
             Range::LeftOpen(0, 3600).Because("an hour: longer than any sweep"));
    a->Visit("delta_bd_mm", &delta_bd_mm, "max distance of a bifurcation pair",
             Range::LeftOpen(0, 1000).Because("no larger than the longest sweep"));
    a->Visit("bifurcation_point", &bifurcation_point,
             "earliest_pair | mean_of_pairs: how a group of pairs becomes one point");
    a->Visit("bifurcation_grouping", &bifurcation_grouping,
             "source_pair_runs | complete_linkage | single_linkage (chains: old rule, compare only)");
    a->Visit("bifurcation_group_mm", &bifurcation_group_mm, "pairs of one bifurcation have midpoints closer than this to each other",
             Range::LeftOpen(0, 1000).Because("no larger than the longest sweep"));
    a->Visit("bifurcation_pairs", &bifurcation_pairs,
             "any (paper: every group of close pairs) | branch_start (only where a branch appears, "
             "not at the sweep's first frame, nearest partner)");
    a->Visit("insertion_offset_mm", &insertion_offset_mm, "insertion point distance cranial of the bifurcation",
             Range::Closed(0, 500).Because("within phantom.insertion_range_mm's bounds; the paper uses 20"));
    a->Visit("cranial", &cranial, "earlier (proximal-to-distal scan, paper) | later");
    a->Visit("vessel_typing", &vessel_typing,
             "none (paper) | doppler | compression | both | oracle (truth); "
             "typed veins are left out of merging and bifurcations");
    a->Visit("typing_min_colour_frames", &typing_min_colour_frames, "coloured frames a track needs to be typed by Doppler",
             Range::Closed(1, 100000).Because("at most every frame of the longest sweep"));
    a->Visit("typing_min_tilt_deg", &typing_min_tilt_deg, "frames with a heel-toe tilt below this give no Doppler evidence (deg)",
             Range::Closed(0, 30).Because("scan.tilt_deg is at most 30 deg"));
    a->Visit("typing_min_confidence", &typing_min_confidence,
             "a Doppler or compression verdict with a confidence below this stays unknown (and is kept)",
             Range::Closed(0, 1).Because("a confidence"));
    a->Visit("typing_pulsation_m_s", &typing_pulsation_m_s,
             "standard deviation of a track's along-sweep flow speed over its coloured frames at or above which it is "
             "pulsatile (artery), below which steady (vein) (m/s)",
             Range::LeftOpen(0, 10).Because("blood speeds are below a few m/s"));
    a->Visit("typing_steady_forward_frames", &typing_steady_forward_frames,
             "coloured frames a steady track flowing in the arterial direction needs to be typed vein (an artery's diastole "
             "is steady for a few frames)",
             Range::Closed(1, 100000).Because("at most every frame of the longest sweep"));
    a->Visit("typing_split_min_frames", &typing_split_min_frames,
             "coloured frames each side needs when a track is split where its flow turns between pulsatile and steady "
             "(0: never split)",
             Range::Closed(0, 100000).Because("at most every frame of the longest sweep"));
    a->Visit("typing_compression_ratio", &typing_compression_ratio,
             "a track's segment area at high force over that at low force at or below which it is a vein (compressible)",
             Range::LeftOpen(0, 1).Because("an area ratio below 1"));
    a->Visit("typing_min_force_swing_n", &typing_min_force_swing_n,
             "probe force range a track's frames need for compression typing (N)",
             Range::Closed(0, 100).Because("sweeps press 1-20 N; the UR3e carries 30 N"));
  }

  /// Cross-field checks; throws ValidationError.
  void Validate() const;
};

/// Names of the presets.
std::vector<std::string> PipelinePresetNames();

/// The configuration of a preset (paper Table "hyper-parameters"); throws InputError naming the
/// preset if unknown.
PipelineConfig PipelinePreset(const std::string& name);

/// Reads a `pipeline:` node: starts from the preset it names (or `default_preset`), then the
/// node's keys, then Validate(). `path` is the dotted path of the node ("pipeline").
PipelineConfig ReadPipelineConfig(const YAML::Node& node, const std::string& path,
                                  const std::string& default_preset, YamlSource* source);

}  // namespace bifurc
