// Vessel typing: detection colour and area sampling, the sweep's beam direction, Doppler
// (pulsation), compression, both and oracle typing of hand-made tracks against values worked
// out by hand, splitting of joined tracks, the pair rule, and the typing score.

#include "pipeline/method/vessel_typing.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace bifurc {
namespace {

Track MakeTrack(int id, int detection_index, int frames) {
  Track t;
  t.id = id;
  for (int k = 0; k < frames; ++k) {
    TrackPoint p;
    p.frame_index = k;
    p.detection_index = detection_index;
    t.points.push_back(p);
  }
  return t;
}

TEST(VesselTypingTest, SampleDetectionFlowAveragesColourInTheDisc) {
  cv::Mat vel(20, 20, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  // Colour -0.2 m/s in the left half of a disc of radius 3 at (10, 10); +1 far away.
  for (int v = 7; v <= 13; ++v)
    for (int u = 7; u <= 10; ++u) vel.at<float>(v, u) = -0.2f;
  vel.at<float>(0, 0) = 1;
  FrameDetections d;
  Detection det;
  det.u_px = 10, det.v_px = 10, det.radius_px = 3;
  d.detections = {det};
  const std::vector<DetectionFlow> f = SampleDetectionFlow(vel, d);
  ASSERT_EQ(f.size(), 1u);
  // Disc pixels: integer points with du^2 + dv^2 <= 9: 7 + 2 (5 + 5 + 1) = 29; coloured: those
  // with du <= 0: 7 + 5 + 5 + 1 = 18.
  EXPECT_EQ(f[0].pixels, 29);
  EXPECT_EQ(f[0].coloured, 18);
  EXPECT_NEAR(f[0].mean_velocity_m_s, -0.2, 1e-6);
}

TEST(VesselTypingTest, BeamAlongSweepIsTheSineOfTheTilt) {
  RecordedSweep s;
  s.header.X_PI = CalibrationConfig::FromPose(Eigen::Isometry3d::Identity());
  const double tilt = 12 * M_PI / 180;
  for (int k = 0; k < 3; ++k) {
    SweepFrame f;
    f.frame = k;
    // Probe P: x lateral, y = -z_W into the tissue, z = sweep (+y_W), tilted about x.
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(-1, 0, 0);
    R.col(1) = Eigen::Vector3d(0, 0, -1);
    R.col(2) = Eigen::Vector3d(0, 1, 0);
    f.X_WP.linear() = R * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
    f.X_WP.translation() = Eigen::Vector3d(0, 0.01 * k, 0);
    s.frames.push_back(f);
  }
  for (double b : BeamAlongSweep(s)) EXPECT_NEAR(b, std::sin(tilt), 1e-12);
}

// Sample standard deviation, as the typing computes it.
double Sd(const std::vector<double>& x) {
  double m = 0, ss = 0;
  for (double v : x) m += v / x.size();
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / (x.size() - 1));
}

// Evidence of frames where detection 0 carries flow speed w0[k] along the sweep and detection 1
// w1[k], seen with the beam's along-sweep component `along` (v_a = -w along).
TypingEvidence FlowEvidence(const std::vector<double>& w0, const std::vector<double>& w1, double along) {
  TypingEvidence e;
  for (size_t k = 0; k < w0.size(); ++k) {
    e.flow.push_back({{50, 40, -w0[k] * along}, {50, 45, -w1[k] * along}});
    e.beam_along_sweep.push_back(along);
    e.truth.push_back({VesselType::kArtery, VesselType::kVein});
  }
  return e;
}

TEST(VesselTypingTest, PulsatileFlowIsArterialSteadyFlowVenousForEitherTilt) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kDoppler;
  c.typing_min_colour_frames = 3;
  c.typing_pulsation_m_s = 0.13;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 8), MakeTrack(1, 1, 8)};
  // Artery: systolic 0.6 m/s with one reversal frame in four; vein: steady -0.12 +- 0.01.
  const std::vector<double> artery = {0.6, 0.6, 0.6, -0.1, 0.6, 0.6, 0.6, -0.1};
  const std::vector<double> vein = {-0.12, -0.11, -0.13, -0.12, -0.11, -0.13, -0.12, -0.12};
  for (double along : {0.25, -0.25}) {
    const TypingEvidence e = FlowEvidence(artery, vein, along);
    const std::vector<TrackTyping> t = TypeTracks(tracks, e, c);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].type, VesselType::kArtery) << along;
    EXPECT_EQ(t[1].type, VesselType::kVein) << along;
    EXPECT_EQ(t[0].doppler, VesselType::kArtery);
    EXPECT_NEAR(t[0].pulsation_m_s, Sd(artery), 1e-9);
    EXPECT_NEAR(t[1].pulsation_m_s, Sd(vein), 1e-9);
    // Confidence: |ln(sd / threshold)| / ln 2, at most 1.
    EXPECT_NEAR(t[0].confidence, std::min(1.0, std::log(Sd(artery) / 0.13) / std::log(2.0)), 1e-9);
    EXPECT_NEAR(t[1].confidence, std::min(1.0, std::log(0.13 / Sd(vein)) / std::log(2.0)), 1e-9);
    EXPECT_NEAR(t[0].downstream_velocity_m_s, (6 * 0.6 - 2 * 0.1) / 8, 1e-12);
    EXPECT_NEAR(t[1].downstream_velocity_m_s, -0.12, 1e-12);
    EXPECT_NEAR(t[0].pulsatility, 0.7 / ((6 * 0.6 - 2 * 0.1) / 8), 1e-9);
    EXPECT_NEAR(t[0].colour_fraction, 0.8, 1e-12);
    const TypingScore s = ScoreTyping(t);
    EXPECT_EQ(s.tracks, 2);
    EXPECT_EQ(s.correct, 2);
    EXPECT_DOUBLE_EQ(s.accuracy, 1);
    // A threshold close to the artery's pulsation leaves it unknown (and kept).
    PipelineConfig near = c;
    near.typing_pulsation_m_s = Sd(artery) * 0.9;
    EXPECT_EQ(TypeTracks(tracks, e, near)[0].type, VesselType::kUnknown);
    // The pair rule keeps the artery only.
    const std::vector<Track> kept = NonVenousTracks(tracks, t);
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].id, 0);
  }
}

TEST(VesselTypingTest, SteadyForwardFlowNeedsManyFramesToBeAVein) {
  // Steady flow along the arterial direction is also an artery's diastole for a few frames.
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kDoppler;
  c.typing_steady_forward_frames = 12;
  const std::vector<double> steady(8, 0.1), steady_back(8, -0.1);
  const std::vector<Track> tracks = {MakeTrack(0, 0, 8), MakeTrack(1, 1, 8)};
  std::vector<TrackTyping> t = TypeTracks(tracks, FlowEvidence(steady, steady_back, 0.3), c);
  EXPECT_EQ(t[0].type, VesselType::kUnknown);  // forward, 8 frames < 12
  EXPECT_EQ(t[1].type, VesselType::kVein);     // against the arterial direction
  c.typing_steady_forward_frames = 8;
  t = TypeTracks(tracks, FlowEvidence(steady, steady_back, 0.3), c);
  EXPECT_EQ(t[0].type, VesselType::kVein);
  // A distal-to-proximal scan (cranial: later) turns the arterial direction round.
  c.typing_steady_forward_frames = 12;
  c.cranial = CranialDirection::kLater;
  t = TypeTracks(tracks, FlowEvidence(steady, steady_back, 0.3), c);
  EXPECT_EQ(t[0].type, VesselType::kVein);
  EXPECT_EQ(t[1].type, VesselType::kUnknown);
}

TEST(VesselTypingTest, ATrackJoiningAnArteryToAVeinIsSplitWhereItsFlowTurnsSteady) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kDoppler;
  c.typing_split_min_frames = 8;
  // Track 4: 12 pulsatile frames (artery) then 14 steady ones (vein); track 7 steady throughout.
  std::vector<double> joined, steady;
  for (int k = 0; k < 26; ++k) {
    joined.push_back(k < 12 ? (k % 3 == 0 ? -0.3 : 0.7) : -0.15 + 0.005 * (k % 2));
    steady.push_back(-0.15 + 0.005 * (k % 2));
  }
  std::vector<Track> tracks = {MakeTrack(4, 0, 26), MakeTrack(7, 1, 26)};
  tracks[0].points[13].interpolated = true;  // a gap point goes with the frame it stands at
  tracks[0].points[13].detection_index = -1;
  const TypingEvidence e = FlowEvidence(joined, steady, 0.3);
  std::vector<int> from;
  const std::vector<Track> split = SplitMixedTracks(tracks, e, c, &from);
  ASSERT_EQ(split.size(), 3u);
  EXPECT_EQ(split[0].id, 4);
  EXPECT_EQ(split[1].id, 8);  // after the largest id
  EXPECT_EQ(split[2].id, 7);
  EXPECT_EQ(from, (std::vector<int>{-1, 4, -1}));
  ASSERT_EQ(split[0].points.size(), 12u);
  EXPECT_EQ(split[1].points.front().frame_index, 12);
  EXPECT_EQ(split[1].points.size(), 14u);
  const std::vector<TrackTyping> t = TypeTracks(split, e, c);
  EXPECT_EQ(t[0].type, VesselType::kArtery);
  EXPECT_EQ(t[1].type, VesselType::kVein);
  EXPECT_EQ(t[2].type, VesselType::kVein);
  // No splits when asked for none, when a side would be shorter than the minimum, or when
  // the mode does not read Doppler.
  PipelineConfig off = c;
  off.typing_split_min_frames = 0;
  EXPECT_EQ(SplitMixedTracks(tracks, e, off, &from).size(), 2u);
  off = c;
  off.typing_split_min_frames = 13;
  EXPECT_EQ(SplitMixedTracks(tracks, e, off, &from).size(), 2u);
  off = c;
  off.vessel_typing = VesselTypingMode::kOracle;
  EXPECT_EQ(SplitMixedTracks(tracks, e, off, &from).size(), 2u);
  EXPECT_EQ(from, (std::vector<int>{-1, -1}));
  // Two pulsatile halves of different strength are one artery: no split.
  std::vector<double> two_pulses = joined;
  for (int k = 12; k < 26; ++k) two_pulses[k] = k % 3 == 0 ? -0.1 : 0.3;
  EXPECT_EQ(SplitMixedTracks(tracks, FlowEvidence(two_pulses, steady, 0.3), c, &from).size(), 2u);
}

// Evidence of a swinging force (low 2 N, high 10 N, alternating in blocks of 3 frames) with
// detection 0's area `artery_px` at every frame and detection 1's `vein_low_px` at low force
// and `vein_high_px` at high force.
TypingEvidence ForceEvidence(int frames, double artery_px, double vein_low_px, double vein_high_px) {
  TypingEvidence e;
  for (int k = 0; k < frames; ++k) {
    const bool high = (k / 3) % 2 == 1;
    e.force_n.push_back(high ? 10 : 2);
    e.area_px.push_back({artery_px, high ? vein_high_px : vein_low_px});
    e.truth.push_back({VesselType::kArtery, VesselType::kVein});
  }
  return e;
}

TEST(VesselTypingTest, CompressionTypesTheVeinThatFlattensUnderForce) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kCompression;
  c.typing_compression_ratio = 0.7;
  c.typing_min_force_swing_n = 2;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 12), MakeTrack(1, 1, 12)};
  std::vector<TrackTyping> t = TypeTracks(tracks, ForceEvidence(12, 300, 200, 50), c);
  EXPECT_EQ(t[0].type, VesselType::kArtery);
  EXPECT_EQ(t[1].type, VesselType::kVein);
  EXPECT_DOUBLE_EQ(t[0].compression_ratio, 1);
  EXPECT_DOUBLE_EQ(t[1].compression_ratio, 0.25);
  EXPECT_DOUBLE_EQ(t[1].force_swing_n, 8);
  EXPECT_NEAR(t[0].confidence, 1, 1e-12);  // 1 / 0.7 > sqrt 2: certain
  EXPECT_DOUBLE_EQ(t[1].confidence, 1);  // 0.25 is more than a factor sqrt 2 below 0.7
  PipelineConfig loose = c;
  loose.typing_compression_ratio = 0.8;  // ratio 1: confidence ln(1.25) / ln(sqrt 2)
  EXPECT_NEAR(TypeTracks(tracks, ForceEvidence(12, 300, 200, 50), loose)[0].confidence,
              std::log(1.25) / std::log(std::sqrt(2.0)), 1e-12);
  // A vein that closes (no detection at the high-force frames: gap points) has ratio 0.
  std::vector<Track> closing = tracks;
  for (TrackPoint& p : closing[1].points)
    if ((p.frame_index / 3) % 2 == 1) p.interpolated = true, p.detection_index = -1;
  t = TypeTracks(closing, ForceEvidence(12, 300, 200, 50), c);
  EXPECT_EQ(t[1].type, VesselType::kVein);
  EXPECT_DOUBLE_EQ(t[1].compression_ratio, 0);
  // Too small a force swing, or no force at all: unknown.
  TypingEvidence weak = ForceEvidence(12, 300, 200, 50);
  for (double& f : weak.force_n) f = f > 5 ? 3 : 2;
  EXPECT_EQ(TypeTracks(tracks, weak, c)[1].type, VesselType::kUnknown);
  TypingEvidence none = ForceEvidence(12, 300, 200, 50);
  none.force_n.clear();
  EXPECT_EQ(TypeTracks(tracks, none, c)[1].type, VesselType::kUnknown);
  for (double& f : weak.force_n) f = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(TypeTracks(tracks, weak, c)[1].type, VesselType::kUnknown);
}

TEST(VesselTypingTest, BothTakesAgreementOrTheOneWithAVerdict) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kBoth;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 12), MakeTrack(1, 1, 12)};
  std::vector<double> artery, vein;
  for (int k = 0; k < 12; ++k) artery.push_back(k % 4 == 3 ? -0.1 : 0.6), vein.push_back(-0.12 + 0.002 * (k % 2));
  TypingEvidence e = FlowEvidence(artery, vein, 0.3);
  const TypingEvidence f = ForceEvidence(12, 300, 200, 50);
  e.force_n = f.force_n;
  e.area_px = f.area_px;
  std::vector<TrackTyping> t = TypeTracks(tracks, e, c);
  EXPECT_EQ(t[0].type, VesselType::kArtery);
  EXPECT_EQ(t[1].type, VesselType::kVein);
  EXPECT_EQ(t[1].doppler, VesselType::kVein);
  EXPECT_EQ(t[1].compression, VesselType::kVein);
  // Doppler silent (square probe): compression decides.
  TypingEvidence square = e;
  for (double& b : square.beam_along_sweep) b = 0;
  t = TypeTracks(tracks, square, c);
  EXPECT_EQ(t[1].doppler, VesselType::kUnknown);
  EXPECT_EQ(t[1].type, VesselType::kVein);
  // Disagreement: the vein keeps its section but its flow is steady: unknown (kept).
  TypingEvidence stiff = e;
  for (auto& frame : stiff.area_px) frame[1] = 200;  // ratio 1: compression says artery
  t = TypeTracks(tracks, stiff, c);
  EXPECT_EQ(t[1].doppler, VesselType::kVein);
  EXPECT_EQ(t[1].compression, VesselType::kArtery);
  EXPECT_EQ(t[1].type, VesselType::kUnknown);
}

TEST(VesselTypingTest, SampleDetectionAreaIsTheSegmentUnderTheCentre) {
  cv::Mat mask = cv::Mat::zeros(40, 60, CV_8UC1);
  cv::rectangle(mask, cv::Rect(5, 5, 10, 8), cv::Scalar(255), cv::FILLED);  // 80 px
  cv::circle(mask, cv::Point(40, 20), 6, cv::Scalar(1), cv::FILLED);
  const int disc = cv::countNonZero(mask(cv::Rect(30, 10, 21, 21)));
  FrameDetections d;
  d.detections = {{9.6, 8.4, 3}, {40, 20, 4}, {30, 35, 2}};
  const std::vector<double> a = SampleDetectionArea(mask, d);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0], 80);
  EXPECT_EQ(a[1], disc);
  EXPECT_EQ(a[2], 0);  // background under the centre
  EXPECT_TRUE(SampleDetectionArea(cv::Mat(), d) == std::vector<double>(3, 0));
}

TEST(VesselTypingTest, SquareProbeOrTooLittleColourLeavesTracksUnknown) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kDoppler;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 8)};
  TypingEvidence e;
  for (int k = 0; k < 8; ++k) {
    e.flow.push_back({{50, 40, 0.3}});
    e.beam_along_sweep.push_back(std::sin(0.5 * M_PI / 180));  // 0.5 deg: below the minimum tilt
  }
  EXPECT_EQ(TypeTracks(tracks, e, c)[0].type, VesselType::kUnknown);
  EXPECT_EQ(NonVenousTracks(tracks, TypeTracks(tracks, e, c)).size(), 1u);  // unknown is kept
  for (auto& b : e.beam_along_sweep) b = 0.3;
  for (int k = 0; k + 2 < 8; ++k) e.flow[k][0].coloured = 0;  // colour in 2 frames only
  c.typing_min_colour_frames = 3;
  EXPECT_EQ(TypeTracks(tracks, e, c)[0].type, VesselType::kUnknown);
}

TEST(VesselTypingTest, OracleAndNoneModes) {
  PipelineConfig c;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 5)};
  TypingEvidence e;
  for (int k = 0; k < 5; ++k) e.truth.push_back({k < 4 ? VesselType::kVein : VesselType::kArtery});
  c.vessel_typing = VesselTypingMode::kNone;
  EXPECT_EQ(TypeTracks(tracks, e, c)[0].type, VesselType::kUnknown);
  EXPECT_EQ(TypeTracks(tracks, e, c)[0].truth, VesselType::kVein);
  c.vessel_typing = VesselTypingMode::kOracle;
  const TrackTyping t = TypeTracks(tracks, e, c)[0];
  EXPECT_EQ(t.type, VesselType::kVein);
  EXPECT_NEAR(t.confidence, 0.8, 1e-12);
}

TEST(VesselTypingTest, OracleSplitsWhereTheTruthChanges) {
  // Vein at frames 0-3, a bridged gap at 4-5 (interpolated), artery at 6-8 with one detection
  // of unknown type at 7: one cut, at the first arterial point, the gap staying with the vein.
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kOracle;
  Track t = MakeTrack(3, 0, 9);
  for (int k : {4, 5}) t.points[k].interpolated = true, t.points[k].detection_index = -1;
  TypingEvidence e;
  for (int k = 0; k < 9; ++k)
    e.truth.push_back({k < 4 ? VesselType::kVein : k == 7 ? VesselType::kUnknown : VesselType::kArtery});
  std::vector<int> from;
  const std::vector<Track> split = SplitMixedTracks({t, MakeTrack(5, 0, 3)}, e, c, &from);
  ASSERT_EQ(split.size(), 3u);
  EXPECT_EQ(split[0].id, 3);
  EXPECT_EQ(split[0].points.size(), 6u);
  EXPECT_EQ(split[1].id, 6);
  EXPECT_EQ(split[1].points.front().frame_index, 6);
  EXPECT_EQ(split[1].points.size(), 3u);
  EXPECT_EQ(split[2].id, 5);
  EXPECT_EQ(from, (std::vector<int>{-1, 3, -1}));
  const std::vector<TrackTyping> typed = TypeTracks(split, e, c);
  EXPECT_EQ(typed[0].type, VesselType::kVein);
  EXPECT_EQ(typed[1].type, VesselType::kArtery);
  EXPECT_NEAR(typed[0].confidence, 1.0, 1e-12);
}

// A lone detection of the other type (the oracle cuts wherever the truth changes) would make a
// piece of one measured point, which no line fits: every piece keeps at least two measured
// points, and the points are the track's, in order.
TEST(VesselTypingTest, OracleSplitLeavesNoPieceTooShortForItsLine) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kOracle;
  const VesselType A = VesselType::kArtery, V = VesselType::kVein;
  // Per frame truth: artery 0-1, one vein at 2, artery 3-5, vein 6-8, one artery at 9 (the end).
  const std::vector<VesselType> truth = {A, A, V, A, A, A, V, V, V, A};
  TypingEvidence e;
  for (const VesselType t : truth) e.truth.push_back({t});
  Track t = MakeTrack(1, 0, static_cast<int>(truth.size()));
  std::vector<int> from;
  const std::vector<Track> split = SplitMixedTracks({t}, e, c, &from);
  // Cuts at 2 (A A | V ...), 3 skipped (the vein alone), 6 (... A A A | V V V), 9 skipped.
  ASSERT_EQ(split.size(), 3u);
  EXPECT_EQ(split[0].points.size(), 2u);
  EXPECT_EQ(split[1].points.front().frame_index, 2);
  EXPECT_EQ(split[1].points.size(), 4u);
  EXPECT_EQ(split[2].points.front().frame_index, 6);
  EXPECT_EQ(split[2].points.size(), 4u);
  EXPECT_EQ(from, (std::vector<int>{-1, 1, 1}));
  for (const Track& piece : split) {
    int measured = 0;
    for (const TrackPoint& p : piece.points) measured += !p.interpolated;
    EXPECT_GE(measured, 2) << "piece " << piece.id;
  }
  // A track of two points with different truths (frames 1 and 2: artery, vein) is not cut.
  Track pair = MakeTrack(4, 0, 2);
  pair.points[0].frame_index = 1, pair.points[1].frame_index = 2;
  const std::vector<Track> two = SplitMixedTracks({pair}, e, c, &from);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(two[0].points.size(), 2u);
}

}  // namespace
}  // namespace bifurc
