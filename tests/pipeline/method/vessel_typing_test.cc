// Vessel typing: detection colour sampling, the sweep's beam direction, Doppler and
// oracle typing of hand-made tracks against the sign rule worked out by hand, the pair rule,
// and the typing score.

#include "pipeline/method/vessel_typing.h"

#include <gtest/gtest.h>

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

TEST(VesselTypingTest, DopplerSignRuleTypesArteryAndVeinForEitherTilt) {
  PipelineConfig c;
  c.vessel_typing = VesselTypingMode::kDoppler;
  c.typing_min_colour_frames = 3;
  c.typing_min_confidence = 0.5;
  const std::vector<Track> tracks = {MakeTrack(0, 0, 8), MakeTrack(1, 1, 8)};
  for (double along : {0.25, -0.25}) {
    // Artery: blood along the sweep, v_a = -v (b . d) with v > 0; vein: v < 0.
    TypingEvidence e;
    for (int k = 0; k < 8; ++k) {
      const double v_artery = k % 4 == 3 ? -0.1 : 0.6;  // one reversal frame in four
      e.flow.push_back({{50, 40, -v_artery * along}, {50, 45, 0.12 * along}});
      e.beam_along_sweep.push_back(along);
      e.truth.push_back({VesselType::kArtery, VesselType::kVein});
    }
    const std::vector<TrackTyping> t = TypeTracks(tracks, e, c);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].type, VesselType::kArtery) << along;
    EXPECT_EQ(t[1].type, VesselType::kVein) << along;
    EXPECT_NEAR(t[0].confidence, 0.5, 1e-12);  // 6 forward, 2 reversed frames
    EXPECT_NEAR(t[1].confidence, 1, 1e-12);
    EXPECT_NEAR(t[0].downstream_velocity_m_s, (6 * 0.6 - 2 * 0.1) / 8, 1e-12);
    EXPECT_NEAR(t[1].downstream_velocity_m_s, -0.12, 1e-12);
    EXPECT_NEAR(t[0].pulsatility, 0.7 / ((6 * 0.6 - 2 * 0.1) / 8), 1e-9);
    EXPECT_NEAR(t[0].colour_fraction, 0.8, 1e-12);
    const TypingScore s = ScoreTyping(t);
    EXPECT_EQ(s.tracks, 2);
    EXPECT_EQ(s.correct, 2);
    EXPECT_DOUBLE_EQ(s.accuracy, 1);
    // Demanding more agreement than the artery's 0.5 leaves it unknown (and kept).
    PipelineConfig strict = c;
    strict.typing_min_confidence = 0.75;
    EXPECT_EQ(TypeTracks(tracks, e, strict)[0].type, VesselType::kUnknown);
    EXPECT_EQ(TypeTracks(tracks, e, strict)[1].type, VesselType::kVein);
    // The pair rule keeps the artery only.
    const std::vector<Track> kept = NonVenousTracks(tracks, t);
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].id, 0);
  }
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

}  // namespace
}  // namespace bifurc
