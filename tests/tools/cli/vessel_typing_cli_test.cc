// Vessel typing end to end (docs/pipeline.md, "Vessel typing"): a default pig anatomy with its
// vein open beside the artery, scanned with a heel-toe tilt and colour Doppler. `bifurc run`
// types the vein out (its false positive goes, the target stays), and `bifurc detect` on the
// sweep the run saved (masks + Doppler TIFFs, or masks + force_n) types the same tracks the
// same way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/cli/cli_run.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CliVesselTyping : public CliTempDir {};

json TypingJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// The typing of each track without its truth (a recorded sweep has none).
json WithoutTruth(json tracks) {
  for (json& t : tracks) t.erase("truth");
  return tracks;
}

// Seed 4 of the default pig: with the paper's single class its vein pairs with the artery (one
// false positive); the Doppler types it out.
const std::string kPig = "run scenarios/pig.yaml --set seed=4 --set scan.tilt_deg=15 --no-figures --quiet ";

TEST_F(CliVesselTyping, DopplerTypesTheVeinOutAndDetectOnTheSavedSweepAgrees) {
  const CliRun none = Cli(kPig + "--set ultrasound.doppler.enabled=true --out " + P("none"));
  ASSERT_EQ(none.code, 0) << none.err;
  const json n = TypingJson(P("none/result.json"));
  EXPECT_EQ(n["metrics"]["false_positives"], 1);
  EXPECT_FALSE(n["pipeline"].contains("vessel_typing"));  // none: the paper, nothing added

  const CliRun run = Cli(kPig + "--set ultrasound.doppler.enabled=true --set pipeline.vessel_typing=doppler "
                                "--save masks,doppler --out " + P("doppler"));
  ASSERT_EQ(run.code, 0) << run.err;
  const json r = TypingJson(P("doppler/result.json"));
  EXPECT_EQ(r["metrics"]["false_positives"], 0);
  EXPECT_TRUE(r["metrics"]["target_found"].get<bool>());
  const json& vt = r["pipeline"]["vessel_typing"];
  EXPECT_GE(vt["vein_tracks_left_out"].get<int>(), 1);
  EXPECT_GE(vt["accuracy"].get<double>(), 0.75);
  EXPECT_EQ(r["metrics"]["typing_accuracy"], vt["accuracy"]);
  for (const json& t : vt["tracks"]) {
    if (t["type"] != "unknown") {
      EXPECT_EQ(t["type"], t["truth"]) << t.dump();
    }
  }

  const CliRun det = Cli("detect " + P("doppler/sweep") + " --set pipeline.vessel_typing=doppler --quiet --truth " +
                         P("doppler/ground_truth.json") + " --out " + P("detect"));
  ASSERT_EQ(det.code, 0) << det.err;
  const json d = TypingJson(P("detect/result.json"));
  EXPECT_EQ(WithoutTruth(d["vessel_typing"]["tracks"]), WithoutTruth(vt["tracks"]));
  EXPECT_EQ(d["score"]["metrics"]["false_positives"], 0);
  EXPECT_EQ(d["bifurcations"].size(), r["detections"].size());
}

TEST_F(CliVesselTyping, ModulatedForceIsRecordedAndCompressionTypingReadsItBack) {
  const std::string force = "--set ultrasound.realism.compression.force_modulation_n=10 "
                            "--set ultrasound.realism.compression.force_modulation_period_s=1.5 ";
  const CliRun run = Cli(kPig + force + "--set pipeline.vessel_typing=compression --save masks --out " + P("run"));
  ASSERT_EQ(run.code, 0) << run.err;
  std::ifstream csv(P("run/sweep/frames.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image,force_n");
  const json r = TypingJson(P("run/result.json"));
  const json& vt = r["pipeline"]["vessel_typing"];
  ASSERT_GE(vt["tracks"].size(), 1u);
  // A track that spans a modulation period sees the whole 10 N swing; a shorter one (a vein piece
  // near the top of the 160 mm sweep) sees part of it, never more.
  int full = 0;
  for (const json& t : vt["tracks"]) {
    const double swing = t["force_swing_n"].get<double>();
    EXPECT_LE(swing, 10.5) << t.dump();
    full += std::abs(swing - 10) <= 0.5;
  }
  EXPECT_GE(full, 1);

  const CliRun det = Cli("detect " + P("run/sweep") + " --set pipeline.vessel_typing=compression --quiet --out " +
                         P("detect"));
  ASSERT_EQ(det.code, 0) << det.err;
  EXPECT_EQ(WithoutTruth(TypingJson(P("detect/result.json"))["vessel_typing"]["tracks"]), WithoutTruth(vt["tracks"]));
  // Without the modulation a straight sweep records no force: compression typing is refused
  // before anything runs, naming both keys; a sweep saved without force is refused by detect.
  const CliRun still = Cli(kPig + "--set pipeline.vessel_typing=compression --save masks --out " + P("still"));
  EXPECT_EQ(still.code, 2) << still.err;
  EXPECT_NE(still.err.find("pipeline.vessel_typing: compression"), std::string::npos) << still.err;
  EXPECT_NE(still.err.find("ultrasound.realism.compression.force_modulation_n: 0"), std::string::npos) << still.err;
  EXPECT_FALSE(std::filesystem::exists(P("still/result.json")));
  const CliRun plain = Cli(kPig + "--save masks --out " + P("plain"));
  ASSERT_EQ(plain.code, 0) << plain.err;
  std::ifstream csv2(P("plain/sweep/frames.csv"));
  std::getline(csv2, header);
  EXPECT_EQ(header, "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image");
  const CliRun no_force = Cli("detect " + P("plain/sweep") + " --set pipeline.vessel_typing=compression --quiet --out " +
                              P("no_force"));
  EXPECT_EQ(no_force.code, 2) << no_force.err;
  EXPECT_NE(no_force.err.find("no force_n column"), std::string::npos) << no_force.err;
}

}  // namespace
}  // namespace bifurc
