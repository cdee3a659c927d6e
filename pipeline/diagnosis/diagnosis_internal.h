#pragma once
/// @file
/// Internal to pipeline/diagnosis: what the parts of a diagnosis share (diagnosis.cc builds it;
/// diagnosis_trail.cc and diagnosis_fp.cc read it).

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/small_helpers.h"
#include "pipeline/diagnosis/diagnosis.h"

namespace bifurc::diagnosis_internal {

/// Where one measured tracking point (a detection) went.
struct PointFate {
  int raw_track = -1;   ///< its tracking track
  int raw_points = 0;   ///< that track's points before denoising
  bool kept = false;    ///< in a kept track (after DBSCAN and discarding)
  int track = -1;       ///< that track's id (after typing splits)
  bool vein = false;    ///< that track was typed vein
  int merged = -1;      ///< its merged track
};

/// The outcome of the stages after some point run again with a changed config.
struct Rerun {
  std::vector<Bifurcation> bifurcations;
  BifurcationResult pairs;  ///< the bifurcation stage's pairs and bifurcations
  Score score;
};

/// What the parts of a diagnosis share.
class Context {
 public:
  Context(const DiagnosisInput& in, Diagnosis* d);

  const DiagnosisInput& in;
  Diagnosis* d;
  const PipelineResult& p;
  int target = -1;                     ///< index of the target in truth->bifurcations (-1: none)
  std::vector<Eigen::Isometry3d> X_WI; ///< true planes per frame
  double sx_m = 0, sy_m = 0;           ///< pixel spacing (m)

  /// The fate of detection `i` of frame `k` (null when it is in no track: never).
  const PointFate* Fate(int k, int i) const;
  /// The vessel of a track point: its detection's majority, or for an interpolated point the
  /// vessel of the nearest measured point of its source track.
  int VesselOf(const TrackPoint& q) const;
  /// A pixel of frame k on its true image plane, in W.
  Eigen::Vector3d Lift(int k, double u_px, double v_px) const;
  /// Signed distance (mm) of a point from frame k's true image plane.
  double PlaneDistanceMm(int k, const Eigen::Vector3d& p_W) const;
  /// The frame whose true plane is nearest to a point.
  int NearestFrame(const Eigen::Vector3d& p_W) const;

  /// The scored outcome of a set of bifurcations.
  Score ScoreOf(const std::vector<Bifurcation>& found) const;
  /// The stages after detection again, from these detections, with `config`.
  Rerun FromDetections(const PipelineConfig& config, const std::vector<FrameDetections>& detections) const;
  /// Merging and bifurcations again, over the run's kept tracks.
  Rerun FromMerging(const PipelineConfig& config) const;
  /// The bifurcation stage again, over the run's merged tracks.
  Rerun FromBifurcations(const PipelineConfig& config) const;
  /// A probe of one changed key: its outcome on the target.
  Probe ProbeOf(const std::string& key, const std::string& value, const Rerun& r, double from, double to) const;

  /// Vessels of a true bifurcation (parent and branches, non-zero).
  std::vector<int> TruthVessels(int truth) const;

 private:
  std::map<std::pair<int, int>, PointFate> fates_;
  std::map<int, std::vector<std::pair<int, int>>> source_points_;  // source track -> (frame, vessel), by frame
};

/// Numbers as a scenario would hold them: %.10g.
std::string Number(double v);
/// A number with `digits` decimals, for sentences.
using internal::Fixed;

/// The target's trail (diagnosis_trail.cc).
TargetTrail TrailOf(const Context& c);
/// A found target's error by part (diagnosis_trail.cc).
std::optional<ErrorParts> ErrorPartsOf(const Context& c, int detection);
/// One false positive's cause (diagnosis_fp.cc).
FalsePositiveDiagnosis FalsePositiveOf(const Context& c, int detection);

}  // namespace bifurc::diagnosis_internal
