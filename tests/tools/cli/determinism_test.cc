// Same inputs, same bytes: `bifurc run` as two processes with 1 and 2 frame-rendering jobs
// writes identical files (images, masks, segmentation, frames.csv, ground truth, detections,
// figures) and the same result.json once its timings are removed; and a run killed with SIGKILL
// at random moments leaves either no result.json or a complete one equal to an uninterrupted
// run's. (Mesh bytes: tests/phantoms/phantom_test.cc and CliPhantom; sweep CSVs with 1 and 2
// jobs: sweep_test.cc.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "tests/tools/cli/cli_run.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// result.json without what legitimately differs between runs: the times (stage times, the
// pipeline's step times, the robot scan's wall time and real-time factor), which stages came
// from a cache (the on-disk anatomy cache: the first of two runs may mesh, the second read) and
// the output folder's name.
nlohmann::json Comparable(const fs::path& result, const fs::path& out) {
  nlohmann::json j = nlohmann::json::parse(Bytes(result));
  j.erase("timing_s");
  j.erase("cached_stages");
  if (j.contains("pipeline")) j["pipeline"].erase("timings_ms");
  if (j.contains("scan") && j["scan"].is_object()) {
    j["scan"].erase("wall_time_s");
    j["scan"].erase("real_time_factor");
  }
  std::string text = j.dump();
  for (size_t at; (at = text.find(out.string())) != std::string::npos;) text.replace(at, out.string().size(), "OUT");
  return nlohmann::json::parse(text);
}

// Every file under `dir` but result.json, summary.txt (which print the times) and report.html
// (which shows both), by relative path.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "result.json" || rel == "summary.txt" || rel == "report.html") continue;
    files[rel] = Bytes(e.path());
  }
  return files;
}

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("bifurc_determinism_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

void ExpectSameRun(const fs::path& a, const fs::path& b) {
  const auto fa = Files(a), fb = Files(b);
  ASSERT_GT(fa.size(), 10u);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [rel, bytes] : fa) {
    ASSERT_TRUE(fb.count(rel)) << rel;
    EXPECT_TRUE(fb.at(rel) == bytes) << rel << " differs";
  }
  EXPECT_EQ(Comparable(a / "result.json", a), Comparable(b / "result.json", b));
}

TEST_F(Determinism, RunWritesTheSameBytesInTwoProcessesWithOneAndTwoJobs) {
  const std::string run = "run scenarios/default.yaml --set scan.length_mm=40 --set segmentation.backend=degraded "
                          "--save images,masks,segmentation --quiet";
  ASSERT_EQ(Cli(run + " --jobs 1 --out " + (root_ / "a").string()).code, 0);
  ASSERT_EQ(Cli(run + " --jobs 2 --out " + (root_ / "b").string()).code, 0);
  ExpectSameRun(root_ / "a", root_ / "b");
  EXPECT_TRUE(fs::exists(root_ / "a/sweep/masks") && fs::exists(root_ / "a/sweep/images"));
}

TEST_F(Determinism, RobotRunWritesTheSameBytesInTwoProcesses) {
  const std::string run = "run scenarios/robot.yaml --set scan.length_mm=30 --save images,masks --no-figures --quiet";
  ASSERT_EQ(Cli(run + " --jobs 2 --out " + (root_ / "a").string()).code, 0);
  ASSERT_EQ(Cli(run + " --jobs 1 --out " + (root_ / "b").string()).code, 0);
  ExpectSameRun(root_ / "a", root_ / "b");
}

// SIGKILL at random moments of a run (seeded, printed): result.json is absent or complete.
TEST_F(Determinism, KilledRunLeavesNoResultOrACompleteOne) {
  const std::string args = "run scenarios/default.yaml --set scan.length_mm=40 --quiet --out ";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(Cli(args + (root_ / "ref").string()).code, 0);
  const double whole_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json ref = Comparable(root_ / "ref/result.json", root_ / "ref");

  const unsigned seed = std::random_device{}();
  std::mt19937 rng(seed);
  // Most kills land inside the run; a few near its end, where result.json is being written.
  std::uniform_real_distribution<double> when(0.0, 1.1 * whole_s);
  int without = 0, complete = 0;
  const int kills = testing_size::Size(8, 4);  // fewer under the sanitizers
  for (int k = 0; k < kills; ++k) {
    const fs::path out = root_ / ("kill" + std::to_string(k));
    const double delay = k < 6 ? when(rng) : whole_s * (0.9 + 0.05 * (k - 6));
    SCOPED_TRACE("seed " + std::to_string(seed) + ", kill " + std::to_string(k) + " after " +
                 std::to_string(delay) + " s of a " + std::to_string(whole_s) + " s run");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string cmd = std::string("exec ") + BIFURC_CLI + " " + args + out.string() + " >/dev/null 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const fs::path result = out / "result.json";
    if (!fs::exists(result)) {
      ++without;
      continue;
    }
    ++complete;
    nlohmann::json j;
    ASSERT_NO_THROW(j = Comparable(result, out)) << "a partial result.json";
    EXPECT_EQ(j, ref);
  }
  std::cout << "killed runs: " << without << " without result.json, " << complete << " complete\n";
  EXPECT_GT(without, 0);
}

}  // namespace
}  // namespace bifurc
