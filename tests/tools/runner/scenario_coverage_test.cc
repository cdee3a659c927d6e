// Every shipped scenario covers what it scores (issue 41): on 50 anatomies of its preset, the
// sweep images the target's insertion range (every sample of it, or at least its first
// kMinScannedMm where the range is the scanned part, scoring.insertion_clip scanned), and the
// needle sent from anywhere in that range enters the skin on the modelled leg. The anatomies are
// drawn as a run draws them (MakeFemoralScene, TruthOf) without meshing them; the sweep is the
// scenario's own poses stage (MakePoses). A scenario whose point is that the target is not
// imaged says so in kNotCovering, and is checked to be so.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "phantoms/femoral_scene.h"
#include "pipeline/scoring/scoring.h"
#include "tools/runner/anatomy_cache.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/runner/stage_make.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

// 50 anatomies; 5 under the sanitizers (tests/test_size.h), the same code on fewer draws.
const int kAnatomies = testing_size::Size(50, 5);
constexpr uint64_t kFirstSeed = 2001;  // the populations' seeds (docs/results.md, "Seeds")
constexpr double kMinScannedMm = 10;

// Scenarios whose sweep is meant to miss the target, with what they say about it.
const std::map<std::string, std::string> kNotCovering = {
    {"no_bifurcation", "the sweep ends above the bifurcation: there is nothing to find"}};

struct Coverage {
  int covered_target = 0;
  std::vector<std::string> failures;
};

Coverage CoverageOf(const std::filesystem::path& file,
                    std::map<std::string, std::pair<DrawnScene, GroundTruth>>* anatomies) {
  Coverage c;
  Scenario s = LoadScenario(file.string(), {});
  // The poses of a straight sweep do not depend on the anatomy; a robot sweep's differ by its
  // servo noise only (sub-millimetre), so one scan stands for the population.
  s.seed = kFirstSeed;
  const std::shared_ptr<const PoseStage> poses = MakePoses(s, 0);
  SweepExtent extent;
  extent.X_WI = poses->X_WI;
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  extent.width_m = (g.out_width - 1) * g.pixel_x_m;
  extent.depth_m = (g.out_height - 1) * g.pixel_y_m;
  const InsertionClip clip = ResolveInsertionClip(s.scoring.insertion_clip, s.phantom.preset);
  const double tan_a = std::tan(s.needle.guide_angle_deg * M_PI / 180);
  for (int i = 0; i < kAnatomies; ++i) {
    s.seed = kFirstSeed + i;
    auto [it, fresh] = anatomies->try_emplace(AnatomyEntryName(s) + EnumName(s.phantom.preset));
    if (fresh) it->second = {MakeFemoralScene(s.phantom, s.seed), {}};
    if (fresh) it->second.second = AnatomyTruthOf(s, it->second.first);
    const DrawnScene& drawn = it->second.first;
    const SweepTruth truth = ToSweepTruth(it->second.second, poses->X_WL, clip);
    const std::string at = file.stem().string() + " seed " + std::to_string(s.seed) + ": ";
    if (truth.bifurcations.empty() || !Covers(extent, truth.bifurcations[0].carina_W)) continue;
    ++c.covered_target;
    const InsertionRange& r = truth.insertion;
    if (!r.available || r.samples.size() < 2) {
      c.failures.push_back(at + "the target has no insertion range");
      continue;
    }
    const InsertionRange scored = clip == InsertionClip::kScanned ? ClipRangeToSweep(r, extent) : r;
    const double needed_m = clip == InsertionClip::kScanned
                                ? std::min(r.far_m, r.requested_m[0] + kMinScannedMm * 1e-3)
                                : r.far_m;
    if (!scored.available || scored.far_m < needed_m - 1e-4)
      c.failures.push_back(at + "the sweep images the range to " +
                           std::to_string((scored.available ? scored.far_m : r.requested_m[0]) * 1e3) +
                           " mm cranial of the carina, short of " + std::to_string(needed_m * 1e3) + " mm");
    // The needle's skin entry for a site anywhere in the range: depth / tan(angle) caudal of it
    // (retrograde) or cranial (antegrade), along the leg; inside the modelled leg.
    const double sign = s.needle.direction == NeedleDirection::kRetrograde ? 1 : -1;
    for (const RangeSample& p : scored.samples) {
      const Eigen::Vector3d p_L = poses->X_WL.inverse() * p.p_W;
      const double y_entry = p_L.y() + sign * (-p_L.z()) / tan_a;
      if (y_entry < drawn.scene.scan_y_min_m || y_entry > drawn.scene.scan_y_max_m) {
        c.failures.push_back(at + "a needle from " + std::to_string(p.cranial_distance_m * 1e3) +
                             " mm cranial of the carina enters the skin at y_L = " + std::to_string(y_entry * 1e3) +
                             " mm, outside the modelled leg");
        break;
      }
    }
  }
  return c;
}

std::vector<std::filesystem::path> ShippedScenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator("scenarios"))
    if (e.path().extension() == ".yaml" && e.path().stem() != "calibration_freehand") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// One test over every scenario, so that scenarios drawing the same anatomies (the same
// phantom section: AnatomyEntryName) draw them once.
TEST(ScenarioCoverage, EveryShippedSweepImagesItsInsertionRangeAndTheNeedlesPath) {
  std::map<std::string, std::pair<DrawnScene, GroundTruth>> anatomies;
  const std::vector<std::filesystem::path> files = ShippedScenarios();
  ASSERT_GE(files.size(), 10u);
  for (const std::filesystem::path& file : files) {
    const Coverage c = CoverageOf(file, &anatomies);
    const auto exempt = kNotCovering.find(file.stem().string());
    if (exempt != kNotCovering.end()) {
      EXPECT_EQ(c.covered_target, 0) << file << ": " << exempt->second;
      continue;
    }
    EXPECT_EQ(c.covered_target, kAnatomies) << file << ": the sweep misses the target on some anatomies";
    for (const std::string& f : c.failures) ADD_FAILURE() << f;
  }
}

}  // namespace
}  // namespace bifurc
