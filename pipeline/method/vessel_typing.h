#pragma once
/// @file
/// Vessel typing: labels each track artery or vein, so that bifurcation pairs are
/// sought among arterial tracks only. The paper segments one class ("vessels") and names this
/// as its limitation: "differentiation between the arteries and veins [is] a complex task. We
/// recommend using Doppler US and pressure sensing"; `pipeline.vessel_typing: none` is the
/// paper and changes nothing.
///
/// Doppler typing reads each detection's colour (SampleDetectionFlow) and the sweep's geometry:
/// a colour pixel shows v_a = -v . b (b the beam, positive toward the probe), so the flow speed
/// along the sweep direction d is w = -v_a / (b . d), whatever the sign of the heel-toe tilt;
/// with the probe square (b . d = 0) there is no evidence. Arterial flow is **pulsatile** (the
/// cardiac cycle swings w from its systolic peak through early-diastolic reversal), venous flow
/// **steady**: a track whose w has a standard deviation over its coloured frames of at least
/// `typing_pulsation_m_s` is an artery, below it a vein, with a confidence from the ratio (a
/// factor 2 from the threshold is full confidence). Direction is a second clue, not a rule
/// (tributaries drain both ways): steady flow along the arterial direction (along the sweep in a
/// proximal-to-distal scan, `pipeline.cranial: earlier`) is also what an artery's diastole looks
/// like for a few frames, so such a track needs `typing_steady_forward_frames` coloured frames
/// to be typed vein. A track the tracker joined across an artery and a vein is split where its
/// flow changes between pulsatile and steady (SplitMixedTracks) before it is typed.
///
/// Compression typing reads each detection's segment area (SampleDetectionArea) and the probe
/// force per frame (frames.csv `force_n`): veins flatten under the probe and recover, arteries
/// keep their section. A track's ratio is its mean area over its high-force frames (the top
/// third of the force range its frames saw) to that over its low-force frames (the bottom third),
/// a frame where the track has no detection counting as area 0 (a closed lumen); at most
/// `typing_compression_ratio` is a vein, above it an artery (confidence as for Doppler but a factor
/// sqrt 2 from the threshold is certain: an artery's ratio is about 1), given a
/// force swing of at least `typing_min_force_swing_n` over the track. `both`: the two agree or
/// one is unknown; where they disagree the track stays unknown.
///
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
#include "pipeline/method/detection.h"
#include "pipeline/method/pipeline_config.h"
#include "pipeline/method/tracking.h"

namespace bifurc {

/// What a track is.
enum class VesselType { kUnknown, kArtery, kVein };
BIFURC_ENUM_NAMES(VesselType, {VesselType::kUnknown, "unknown"}, {VesselType::kArtery, "artery"},
                  {VesselType::kVein, "vein"});

/// The colour inside one detection's disc (centre (u_px, v_px), radius radius_px).
struct DetectionFlow {
  int pixels = 0;                 ///< pixels of the disc inside the image
  int coloured = 0;               ///< of which with a velocity
  double mean_velocity_m_s = 0;   ///< mean axial velocity of the coloured ones (+ toward the probe)
};

/// Samples a frame's velocity map (CV_32FC1, m/s, NaN where no colour) in every detection's
/// disc; one entry per detection, in order.
std::vector<DetectionFlow> SampleDetectionFlow(const cv::Mat& velocity, const FrameDetections& detections);

/// b . d per frame: the beam direction's (image y axis in W, through X_WP and the header's
/// X_PI) component along the sweep direction d (first to last probe position, unit). Zero for a
/// sweep with fewer than two frames or no motion.
std::vector<double> BeamAlongSweep(const RecordedSweep& sweep);

/// The pixel area of the mask segment (8-connected non-zero pixels) under each detection's
/// centre, 0 where the centre pixel is background; one entry per detection, in order.
std::vector<double> SampleDetectionArea(const cv::Mat& mask, const FrameDetections& detections);

/// The typing evidence of a sweep, per frame and detection (any part may be empty).
struct TypingEvidence {
  std::vector<std::vector<DetectionFlow>> flow;   ///< from Doppler frames
  std::vector<double> beam_along_sweep;           ///< BeamAlongSweep
  std::vector<std::vector<double>> area_px;       ///< SampleDetectionArea (compression)
  std::vector<double> force_n;                    ///< probe force per frame, NaN unknown (compression)
  std::vector<std::vector<VesselType>> truth;     ///< the truth's type of each detection (oracle, scoring)
};

/// The type of one track.
struct TrackTyping {
  int track_id = 0;
  VesselType type = VesselType::kUnknown;
  double confidence = 0;             ///< in [0, 1]
  int frames_with_colour = 0;        ///< measured points whose disc had colour (and a usable tilt)
  double colour_fraction = 0;        ///< coloured / disc pixels over the track's measured points
  double downstream_velocity_m_s = 0;  ///< mean w (+ along the sweep: arterial)
  double pulsation_m_s = 0;          ///< standard deviation of w over the coloured frames
  double pulsatility = 0;            ///< (max w - min w) / |mean w| over the coloured frames
  VesselType doppler = VesselType::kUnknown;      ///< the Doppler rule's verdict
  double compression_ratio = 0;      ///< mean area at high force / at low force (0: not measured)
  double force_swing_n = 0;          ///< force range over the track's frames
  VesselType compression = VesselType::kUnknown;  ///< the compression rule's verdict
  int split_from = -1;               ///< the track it was split from (SplitMixedTracks), else -1
  VesselType truth = VesselType::kUnknown;  ///< majority truth type of its detections (if given)
};

/// Splits each track where its along-sweep flow w changes between pulsatile and steady (an
/// artery and a vein joined by the tracker): the split maximising the gain in Gaussian
/// log-likelihood of two segments (each its own mean and variance, the variance floored at
/// (1 cm/s)^2) over one, accepted when the gain exceeds 3 ln n, each side has at least
/// `typing_split_min_frames` coloured frames and the two sides' pulsations fall on either side
/// of `typing_pulsation_m_s`; then again within each side. Points before the first frame of the
/// second segment stay with the first. New tracks get ids after the largest one; their
/// `split_from` is in `split_from` (same order as the result, -1 for unsplit tracks). Returns
/// the tracks unchanged unless the mode reads Doppler and `typing_split_min_frames` > 0.
/// The oracle splits at the truth instead: wherever the truth type of consecutive measured
/// points changes (the upper bound of typing after the tracker's joins).
std::vector<Track> SplitMixedTracks(const std::vector<Track>& tracks, const TypingEvidence& evidence,
                                    const PipelineConfig& config, std::vector<int>* split_from);

/// Types every track by `config.vessel_typing`: doppler from evidence.flow and
/// evidence.beam_along_sweep (measured points only; a track needs `typing_min_colour_frames`
/// coloured frames with |b . d| >= sin(typing_min_tilt_deg)), compression from evidence.area_px
/// and evidence.force_n, both from the two, oracle from evidence.truth (the majority type of the
/// track's detections, confidence the majority's share); none gives unknown. A verdict whose
/// confidence is below `typing_min_confidence` stays unknown. Evidence indexed by frame
/// position and detection index of each point.
std::vector<TrackTyping> TypeTracks(const std::vector<Track>& tracks, const TypingEvidence& evidence,
                                    const PipelineConfig& config);

/// The pair rule: the tracks that are not typed vein (arteries and unknown ones), in order.
std::vector<Track> NonVenousTracks(const std::vector<Track>& tracks, const std::vector<TrackTyping>& typing);

/// Typing accuracy against the truth: over tracks with a truth type, the share typed right
/// (unknown counts as wrong); `typed` the share with a type at all.
struct TypingScore {
  int tracks = 0, typed = 0, correct = 0;
  double accuracy = 0, coverage = 0;
};
TypingScore ScoreTyping(const std::vector<TrackTyping>& typing);

}  // namespace bifurc
