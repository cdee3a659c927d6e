#pragma once
/// @file
/// Why a run failed (docs/diagnosis.md): the harness knows the truth at every stage, so it says
/// which stage lost a missed target and what made each false positive.
///
///  - **Attribution** (attribution.h): every mask region, erosion piece and detection gets the
///    true vessels under its pixels; every tracking point its detection's vessel; every track,
///    merged track and bifurcation the majority of its points' vessels with its share.
///  - **The target's trail**: in the frames that show the target's two branches apart within the
///    match tolerance of its carina, the first stage at which the bifurcation is no longer
///    represented: `segmentation` (a branch missing from the mask, or merged with a vessel the
///    exact mask keeps apart), `erosion` (a branch has mask pixels but no detection: eroded away,
///    below delta_n, or never separated from a neighbour the exact mask already joins),
///    `tracking` (its detections sit on tracks shorter than min_track_points), `denoising`
///    (DBSCAN removed them), `typing` (its track was typed vein), `merging` (the branches' tracks
///    are in different merged tracks: the failing merge tests), `pairing` (no pair of them meets
///    delta_bd / delta_t, or the pair rule rejects their group), `grouping` (their pairs form no
///    bifurcation of their own), `matching` (a bifurcation of them lies beyond the match
///    tolerance, or the matching gave it to another truth). With the stage: the evidence (per
///    frame coverage, region IoU, what erosion did; the tracks, their lengths, merge tests, pair
///    distances) and the fixes tried (the same run again from that stage with one key changed).
///    A found target gets the trail of its error instead (causes.h ErrorParts).
///  - **Every false positive's cause**: the vessels of the two points of its earliest pair and
///    of their tracks (artery-vein, one vessel split in two, spurious, look-alike, parallel, a
///    true bifurcation's vessels away from it), the distance and time that let the pair through,
///    and the smallest change of each responsible threshold that removes it (found by running the
///    stages after it again: delta_bd_mm, delta_t_s, the merge thresholds, min_track_points,
///    delta_n_px), with what that change does to the target and the other false positives.
///
/// Values in, values out: nothing here reads files or a simulator. When the bifurcations came
/// from an outside method (DiagnosisInput::method_stages false) only the segmentation (when there
/// are masks) and the matching are attributed.

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/diagnosis/attribution.h"
#include "pipeline/method/pipeline.h"
#include "pipeline/scoring/causes.h"
#include "pipeline/scoring/scoring.h"

namespace bifurc {

/// One true vessel of the labels.
struct VesselInfo {
  int id = 0;
  std::string name;  ///< e.g. "CFA", "PFA"
  std::string tree;  ///< e.g. "arterial"
  VesselType kind = VesselType::kUnknown;
};

/// The labels' vessels, by id.
struct VesselCatalogue {
  std::vector<VesselInfo> vessels;
  const VesselInfo* Find(int id) const;
  /// Its name, "none" for 0, "label N" for an id not in the catalogue.
  std::string Name(int id) const;
  VesselType Kind(int id) const;
  /// The id of the vessel named `name`, 0 when there is none.
  int IdOf(const std::string& name) const;
};

/// The catalogue from ground_truth.json's `labels` (or a frame stage's label info): entries
/// {id, name, kind: vessel, tree, vessel_kind: artery | vein}; other kinds are left out.
VesselCatalogue VesselCatalogueFromLabels(const nlohmann::json& labels);

/// The vessels of one true bifurcation, as label ids (0: unknown).
struct BifurcationVessels {
  int parent = 0;
  std::array<int, 2> branches{0, 0};
};

/// Everything the diagnosis reads.
struct DiagnosisInput {
  const RecordedSweep* sweep = nullptr;  ///< the sweep the method ran on (reported poses, image grid)
  /// True image-plane poses per frame (X_WI); empty: the reported ones (sweep poses and X_PI).
  std::vector<Eigen::Isometry3d> X_WI;
  const std::vector<cv::Mat>* labels = nullptr;     ///< exact vessel labels per frame (CV_16UC1); null: none
  const std::vector<cv::Mat>* masks = nullptr;      ///< the segmentation per frame (CV_8UC1); null: none
  const std::vector<ErosionTree>* trees = nullptr;  ///< per frame; null: masks are eroded again
  const PipelineResult* pipeline = nullptr;
  const SweepTruth* truth = nullptr;
  const Score* score = nullptr;
  const SweepExtent* extent = nullptr;
  PipelineConfig config;
  ScoringConfig scoring;
  VesselCatalogue catalogue;
  std::vector<BifurcationVessels> truth_vessels;  ///< per truth->bifurcations entry
  /// False when the bifurcations came from an outside method (no detections or tracks of BIFURC).
  bool method_stages = true;
  /// The typing evidence of a set of detections (for the reruns of the fixes and threshold
  /// changes); may be empty when pipeline.vessel_typing is none.
  std::function<TypingEvidence(const std::vector<FrameDetections>&)> evidence_for;
  /// The non-vessel structure at a pixel of a frame ("lymph node", "femoral nerve"), "" when
  /// none or unknown; may be empty.
  std::function<std::string(int frame, double u_px, double v_px)> structure_at;
};

/// A track's vessels: the majority of its measured points' vessels (pixels = points).
struct TrackAttribution {
  int track = 0;
  Attribution of;
  int first_frame = 0, last_frame = 0;  ///< frame indices of its measured points
};

/// One branch of the target in one frame of its trail.
struct BranchInFrame {
  int vessel = 0;
  double coverage = 0;     ///< of its true pixels by the mask
  double region_iou = 0;   ///< IoU of the mask region holding it with its true pixels
  /// detected | missing (segmentation) | merged (segmentation: with a vessel the exact mask keeps
  /// apart) | eroded_away | below_delta_n | not_separated (erosion: inside a piece of another vessel)
  std::string state;
  int with = 0;                 ///< the vessel it is merged with or not separated from
  std::vector<int> detections;  ///< its detections in the frame
};

/// One frame of the target's trail.
struct TrailFrame {
  int frame = 0;               ///< index in the sweep
  double distance_mm = 0;      ///< of the carina from the image plane (along its normal)
  std::array<BranchInFrame, 2> branches;
  std::string lost_at;         ///< "" when both branches are detected, else segmentation | erosion
};

/// The same run again from the stage that lost the target (or made a false positive) with one
/// key changed.
struct Probe {
  std::string key;    ///< scenario key, e.g. "pipeline.erosion_vanishing"
  std::string value;  ///< as written in a scenario
  bool removes = false;       ///< false positives: it removes this one; targets: it finds it
  bool target_found = false;  ///< the target is found with the change
  double target_error_mm = 0; ///< then (NaN when not found)
  int false_positives = 0;    ///< then
  double relative_change = 0; ///< |new - old| / |old| for numbers (0 for words)
};

/// The target's trail.
struct TargetTrail {
  /// found | not_covered | a TargetStages() word.
  std::string stage;
  std::string why;                 ///< one sentence with the evidence
  std::vector<TrailFrame> frames;  ///< frames showing the branches apart near the carina, nearest first
  std::vector<int> tracks;         ///< tracking tracks involved
  std::vector<int> merged;         ///< merged tracks involved
  int bifurcation = -1;            ///< the detection involved (found, or matching/grouping)
  double nearest_mm = -1;          ///< nearest detection to the carina (-1: none)
  std::vector<Probe> fixes;
  std::optional<ErrorParts> error;  ///< a found target's error by part
};

/// One false positive's cause.
struct FalsePositiveDiagnosis {
  int detection = 0;       ///< index in the run's detections
  std::string cause;       ///< a FalsePositiveCauses() word
  std::string why;         ///< one sentence
  std::array<int, 2> vessels{0, 0};       ///< of the earliest pair's points
  std::array<double, 2> shares{0, 0};
  std::array<int, 2> tracks{-1, -1};      ///< their tracking tracks
  std::array<TrackAttribution, 2> track_vessels;
  std::array<int, 2> frames{-1, -1};      ///< frame indices of the pair's points
  double distance_mm = 0;  ///< of the earliest pair
  double dt_s = 0;         ///< its time difference
  int merged_track = -1;
  std::string structure;   ///< a look-alike under a spurious point
  int truth = -1;          ///< duplicate: the true bifurcation whose vessels it paired
  double truth_distance_mm = 0;
  std::vector<Probe> changes;  ///< threshold changes tried; `removes` marks those that remove it
  int smallest = -1;           ///< the removing change of smallest relative size (-1: none)
};

/// A run's diagnosis.
struct Diagnosis {
  bool diagnosed = false;  ///< false: no labels (nothing known); `note` says why
  std::string note;
  VesselCatalogue catalogue;
  std::vector<int> frame_numbers;             ///< per frame index
  std::vector<FrameAttribution> frames;       ///< per frame (empty without labels)
  std::vector<TrackAttribution> tracking_tracks;  ///< raw tracks, by id
  std::vector<TrackAttribution> tracks;           ///< kept tracks (after denoising and typing)
  std::vector<TrackAttribution> merged;           ///< merged tracks, by id
  std::vector<std::array<int, 2>> bifurcation_vessels;  ///< per detection: its earliest pair's vessels
  TargetTrail target;
  std::vector<FalsePositiveDiagnosis> false_positives;
  RunCauses causes;
};

/// Diagnoses a run. Cheap next to the run (docs/diagnosis.md, "Cost").
Diagnosis Diagnose(const DiagnosisInput& in);

/// result.json's `diagnosis`: the target's trail, the false positives' causes, the tracks' and
/// bifurcations' vessels, with frame numbers (as in the sweep's frames.csv) and vessel names.
nlohmann::json DiagnosisJson(const Diagnosis& d);

/// The per-frame attribution as CSV (attribution.csv): frame,kind,index,fate,detection,u_px,
/// v_px,radius_px,pixels,vessel,share,vessel2,share2 (kind region or piece).
std::string AttributionCsv(const Diagnosis& d);

/// One line for summary.txt ("diagnosis: target lost at erosion: ...; false positives: ...").
std::string DiagnosisLine(const Diagnosis& d);

}  // namespace bifurc
