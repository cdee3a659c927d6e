#pragma once
/// @file
/// Vessel typing: labels each track artery or vein, so that bifurcation pairs are
/// sought among arterial tracks only. The paper segments one class ("vessels") and names this
/// as its limitation: "differentiation between the arteries and veins [is] a complex task. We
/// recommend using Doppler US and pressure sensing"; `pipeline.vessel_typing: none` is the
/// paper and changes nothing.
///
/// Doppler typing reads each detection's colour (SampleDetectionFlow) and the sweep's geometry:
/// the scan runs proximal -> distal (the paper's sweep), so arterial blood flows along the sweep
/// direction d and venous blood against it (`pipeline.cranial: later`, a distal-to-proximal
/// scan, swaps them). A colour pixel shows v_a = -v . b (b the beam,
/// positive toward the probe), so the flow speed along d is w = -v_a / (b . d): positive for an
/// artery, negative for a vein, whatever the sign of the heel-toe tilt; with the probe square
/// (b . d = 0) there is no evidence. A track's type is the sign of the mean of its per-frame w,
/// its confidence the agreement |sum sign(w)| / n over its n coloured frames; below
/// `typing_min_confidence` the track stays unknown (kept: an artery's reversal frames lower its
/// agreement, noise-only colour gives about 0, a vein's steady flow about 1).
///
/// Stages over value types; the pipeline (pipeline.h) runs them between gap interpolation and
/// merging when evidence is given.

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

/// The typing evidence of a sweep, per frame and detection (either part may be empty).
struct TypingEvidence {
  std::vector<std::vector<DetectionFlow>> flow;   ///< from Doppler frames
  std::vector<double> beam_along_sweep;           ///< BeamAlongSweep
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
  double pulsatility = 0;            ///< (max w - min w) / |mean w| over the coloured frames
  VesselType truth = VesselType::kUnknown;  ///< majority truth type of its detections (if given)
};

/// Types every track (measured points only) by `config.vessel_typing`: doppler from
/// evidence.flow and evidence.beam_along_sweep, oracle from evidence.truth (the majority type
/// of the track's detections, confidence the majority's share); none, and compression (not
/// simulated yet), give unknown. `both` is doppler. A track needs
/// `typing_min_colour_frames` coloured frames with |b . d| >= sin(typing_min_tilt_deg) to be
/// typed by Doppler. Evidence indexed by frame position and detection index of each point.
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
