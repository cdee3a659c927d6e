// bifurc sweep as a user and a cluster run it: the same bytes with 1 and 2 jobs, a
// sweep killed at a random row and resumed equals an uninterrupted one, shards merged equal
// the unsharded sweep, a disk-cache hit gives the rows of a cold run, bad specs and keys.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "tests/tools/cli/cli_run.h"

extern char** environ;

namespace bifurc {
namespace {

namespace fs = std::filesystem;

// Two anatomies x two thresholds on a short sweep: 4 rows.
const std::string kSweep =
    "sweep scenarios/default.yaml --set scan.length_mm=50 --param pipeline.delta_bd_mm=6,12 "
    "--param seed=1..2 --no-figures --quiet";

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bifurc_sweep_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Out(const std::string& name) const { return (root_ / name).string(); }
  // The uninterrupted one-job sweep every other run is compared with.
  std::string Reference() {
    const CliRun r = Cli(kSweep + " --jobs 1 --out " + Out("ref"));
    EXPECT_EQ(r.code, 0) << r.err;
    return Read(root_ / "ref/results.csv");
  }
  fs::path root_;
};

TEST_F(SweepCli, SameBytesWithOneAndTwoJobs) {
  const std::string ref = Reference();
  EXPECT_EQ(std::count(ref.begin(), ref.end(), '\n'), 5);  // header + 4 rows
  const CliRun r = Cli(kSweep + " --jobs 2 --out " + Out("two"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Read(root_ / "two/results.csv"), ref);
  EXPECT_EQ(Read(root_ / "two/aggregate.csv"), Read(root_ / "ref/aggregate.csv"));
}

TEST_F(SweepCli, KilledAtARandomRowAndResumedEqualsUninterrupted) {
  const std::string ref = Reference();
  // The kill lands at a random moment while the second anatomy is simulated: after the first
  // anatomy's 2 rows, plus 0-400 ms. The whole sweep takes about a second, so when the random
  // moment falls after its end (the run finished first), the attempt is repeated with half the
  // range, up to 6 times; one of them must have killed the sweep before it finished.
  std::mt19937 rng(static_cast<unsigned>(::getpid()));
  const int kill_after = 2;
  int extra_ms = 0;
  bool killed = false;
  const fs::path out = root_ / "killed";
  for (int attempt = 0; attempt < 6 && !killed; ++attempt) {
    fs::remove_all(out);
    extra_ms = static_cast<int>(rng() % (400u >> attempt));
    const std::string cmd = std::string(BIFURC_CLI) + " " + kSweep + " --jobs 1 --out " + out.string();
    pid_t pid = 0;
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    // Wait until the journal holds kill_after rows (or the run ends), then SIGKILL the group.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    bool reached = false;
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string j = Read(out / "rows.journal");
      if (std::count(j.begin(), j.end(), '\n') >= kill_after) {
        reached = true;
        break;
      }
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        pid = 0;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_TRUE(reached) << "the sweep ended or hung before writing " << kill_after << " rows";
    const auto kill_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(extra_ms);
    int status = 0;
    while (pid != 0 && std::chrono::steady_clock::now() < kill_at) {
      if (waitpid(pid, &status, WNOHANG) == pid) pid = 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (pid != 0) {
      ::system(("pkill -KILL -f -- '--out " + out.string() + "'").c_str());
      waitpid(pid, &status, 0);
      // The run may still have finished in the moment before the signal (then its results are
      // whole, and the attempt is repeated).
      if (fs::exists(out / "results.csv")) {
        EXPECT_EQ(Read(out / "results.csv"), ref) << "killed " << extra_ms << " ms after " << kill_after << " rows";
      } else {
        killed = true;
      }
    }
  }
  ASSERT_TRUE(killed) << "every attempt finished before its kill";
  // A torn trailing line, as a kill in the middle of a write leaves.
  std::ofstream(out / "rows.journal", std::ios::app) << "3\tdefault/seed2,def";
  const CliRun r = Cli(kSweep + " --jobs 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Read(out / "results.csv"), ref) << "killed " << extra_ms << " ms after " << kill_after << " rows";
  // Rerunning a finished sweep changes nothing.
  ASSERT_EQ(Cli(kSweep + " --jobs 2 --out " + out.string()).code, 0);
  EXPECT_EQ(Read(out / "results.csv"), ref);
}

TEST_F(SweepCli, ShardsMergedEqualTheUnshardedSweep) {
  const std::string ref = Reference();
  for (int k = 1; k <= 2; ++k) {
    const CliRun r = Cli(kSweep + " --shard " + std::to_string(k) + "/2 --out " + Out("s" + std::to_string(k)));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // Incomplete, overlapping and foreign shard sets are refused.
  const CliRun one = Cli("merge " + Out("s1") + " --out " + Out("m"));
  EXPECT_EQ(one.code, 2);
  EXPECT_EQ(one.err, "bifurc: bifurc merge: shards 2 of 2 are missing\n");
  const CliRun twice = Cli("merge " + Out("s1") + " " + Out("s1") + " --out " + Out("m"));
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("overlaps"), std::string::npos) << twice.err;
  const CliRun foreign = Cli("merge " + Out("s1") + " " + Out("ref") + " --out " + Out("m"));
  EXPECT_EQ(foreign.code, 2);
  EXPECT_NE(foreign.err.find("is a shard of another sweep"), std::string::npos) << foreign.err;
  const CliRun m = Cli("merge " + Out("s1") + " " + Out("s2") + " --quiet --no-figures --out " + Out("m"));
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(Read(root_ / "m/results.csv"), ref);
  EXPECT_EQ(Read(root_ / "m/aggregate.csv"), Read(root_ / "ref/aggregate.csv"));
}

TEST_F(SweepCli, ADiskCacheHitGivesTheRowsOfAColdRun) {
  const std::string ref = Reference();
  const std::string cache = Out("cache");
  ASSERT_EQ(Cli(kSweep + " --cache " + cache + " --out " + Out("c1")).code, 0);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(cache)) files += e.path().extension() == ".scan";
  EXPECT_EQ(files, 2u) << "one scan per anatomy";
  // A second sweep of other thresholds over the same anatomies starts from the cached scans.
  const CliRun r = Cli(kSweep + " --cache " + cache + " --out " + Out("c2"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Read(root_ / "c1/results.csv"), ref);
  EXPECT_EQ(Read(root_ / "c2/results.csv"), ref);
  // A corrupt cache file is not served: the scan is simulated again, the rows are the same.
  for (const auto& e : fs::directory_iterator(cache)) {
    std::fstream f(e.path(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  ASSERT_EQ(Cli(kSweep + " --cache " + cache + " --out " + Out("c3")).code, 0);
  EXPECT_EQ(Read(root_ / "c3/results.csv"), ref);
}

TEST_F(SweepCli, BadSpecsKeysAndFoldersAreOneLineExitTwo) {
  struct Case {
    std::string args, err;
  };
  const std::vector<Case> cases = {
      {"--param pipeline.delta_s_px=5:x", "bifurc: --param pipeline.delta_s_px=5:x: A:B:STEP needs numbers (got 5:x)\n"},
      {"--param pipeline.no_such_key=1:2:1",
       "bifurc: --param pipeline.no_such_key=1:2:1: pipeline.no_such_key: unknown key"},
      {"--param pipeline.delta_bd_mm=-5,5",
       "bifurc: --param pipeline.delta_bd_mm=-5,5: pipeline.delta_bd_mm: must be in (0, 1000] (got -5)\n"},
      {"--param pipeline.delta_bd_mm=5 --shard 3/2",
       "bifurc: --shard 3/2: must be K/N with 1 <= K <= N (e.g. 2/8)\n"},
      {"--param pipeline.delta_bd_mm=5 --objective speed", "bifurc: --objective speed: must be one of"},
  };
  for (const Case& c : cases) {
    const CliRun r = Cli("sweep scenarios/default.yaml " + c.args + " --out " + Out("bad"));
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind(c.err, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "bad/result.json"));
  }
  // A folder of another sweep is refused.
  ASSERT_EQ(Cli("sweep scenarios/default.yaml --set scan.length_mm=20 --param pipeline.delta_bd_mm=6 --quiet "
                "--no-figures --out " + Out("one")).code, 0);
  const CliRun other = Cli("sweep scenarios/default.yaml --set scan.length_mm=20 --param pipeline.delta_bd_mm=7 "
                           "--quiet --out " + Out("one"));
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("holds another sweep"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace bifurc
