// The on-disk anatomy cache (tools/runner/anatomy_cache.h): an entry gives the anatomy of a
// fresh build bit for bit; processes and threads filling it at once agree and leave one entry;
// a corrupt entry is rebuilt with one warning line; the size limit drops the least recently
// used; the settings come from the environment; `bifurc cache` shows and clears it.
#include "tools/runner/anatomy_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "pipeline/core/check.h"
#include "tests/tools/cli/cli_run.h"
#include "tools/runner/runner.h"
#include "tools/runner/scan_file.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

// A short sweep: a small extent keeps the meshing (and the test) short.
Scenario Small(uint64_t seed = 3) {
  Scenario s = LoadScenario("scenarios/default.yaml", {"scan.length_mm=40"});
  s.seed = seed;
  return s;
}

class AnatomyCache : public CliTempDir {
 protected:
  // The environment the cache reads, restored after each test.
  static constexpr const char* kVars[] = {"BIFURC_CACHE", "BIFURC_CACHE_DIR", "BIFURC_CACHE_MAX_MB", "HOME",
                                          "XDG_CACHE_HOME"};
  void SetUp() override {
    CliTempDir::SetUp();
    for (const char* v : kVars) saved_.emplace_back(std::getenv(v) ? std::optional<std::string>(std::getenv(v))
                                                                   : std::nullopt);
    ::unsetenv("BIFURC_CACHE");
    ::unsetenv("BIFURC_CACHE_MAX_MB");
  }
  void TearDown() override {
    for (size_t i = 0; i < saved_.size(); ++i)
      saved_[i] ? ::setenv(kVars[i], saved_[i]->c_str(), 1) : ::unsetenv(kVars[i]);
    CliTempDir::TearDown();
  }
  std::vector<std::optional<std::string>> saved_;
  AnatomyCacheSettings Settings() const {
    AnatomyCacheSettings c;
    c.dir = P("cache");
    return c;
  }
  std::vector<fs::path> Files() const {
    std::vector<fs::path> f;
    if (fs::exists(P("cache")))
      for (const auto& e : fs::directory_iterator(P("cache"))) f.push_back(e.path());
    return f;
  }
};

// Every query the simulators and the scores use answers the same on both phantoms.
void ExpectSameAnatomy(const MeshedAnatomy& a, const MeshedAnatomy& b) {
  ASSERT_EQ(a.phantom->num_trees(), b.phantom->num_trees());
  for (int i = 0; i < a.phantom->num_trees(); ++i) {
    const TriangleMesh& ma = a.phantom->tree_mesh(i);
    const TriangleMesh& mb = b.phantom->tree_mesh(i);
    ASSERT_EQ(ma.vertices.size(), mb.vertices.size());
    ASSERT_EQ(ma.faces, mb.faces);
    EXPECT_EQ(std::memcmp(ma.vertices.data(), mb.vertices.data(), ma.vertices.size() * sizeof(ma.vertices[0])), 0);
    EXPECT_EQ(a.phantom->face_vessel_ids(i), b.phantom->face_vessel_ids(i));
    const auto na = a.phantom->tree_surface(i).vertex_normals, nb = b.phantom->tree_surface(i).vertex_normals;
    ASSERT_EQ(na.size(), nb.size());
    EXPECT_EQ(std::memcmp(na.data(), nb.data(), na.size() * sizeof(na[0])), 0);
  }
  EXPECT_EQ(TruthToJson(a.truth_L).dump(), TruthToJson(b.truth_L).dump());
  EXPECT_EQ(a.phantom->structures().size(), b.phantom->structures().size());
  const Eigen::AlignedBox3d box = a.phantom->vessel_bounds();
  for (int k = 0; k < 40; ++k) {
    const double f = (k + 0.5) / 40;
    const Eigen::Vector3d o(box.min().x() + f * box.sizes().x(), box.min().y() + f * box.sizes().y(), -0.001);
    const auto ha = a.phantom->CastRay(o, Eigen::Vector3d(0.1, 0.05, 1), 0.08);
    const auto hb = b.phantom->CastRay(o, Eigen::Vector3d(0.1, 0.05, 1), 0.08);
    ASSERT_EQ(ha.size(), hb.size());
    for (size_t j = 0; j < ha.size(); ++j) {
      EXPECT_EQ(ha[j].distance_m, hb[j].distance_m);
      EXPECT_EQ(ha[j].normal_L, hb[j].normal_L);
      EXPECT_EQ(ha[j].structure_id, hb[j].structure_id);
    }
    const Eigen::Vector3d p = box.min() + f * box.sizes();
    EXPECT_EQ(a.phantom->SignedDistance(p), b.phantom->SignedDistance(p));
    EXPECT_EQ(a.phantom->LabelAt(p), b.phantom->LabelAt(p));
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_I lateral, y_I down
  X.translation() = Eigen::Vector3d(box.min().x() - 0.01, box.center().y(), 0);
  const cv::Mat la = a.phantom->LabelMask(X, 128, 128, 3e-4, 3e-4), lb = b.phantom->LabelMask(X, 128, 128, 3e-4, 3e-4);
  EXPECT_EQ(cv::countNonZero(la != lb), 0);
  EXPECT_GT(cv::countNonZero(la), 0);  // the plane cuts a vessel
}

TEST_F(AnatomyCache, AnEntryGivesTheAnatomyOfAFreshBuildBitForBit) {
  const Scenario s = Small();
  const MeshedAnatomy fresh = LoadOrBuildAnatomy(s, AnatomyCacheSettings{});  // no cache
  EXPECT_EQ(fresh.source, AnatomySource::kBuilt);
  EXPECT_TRUE(fresh.entry.empty());
  const MeshedAnatomy stored = LoadOrBuildAnatomy(s, Settings());
  EXPECT_EQ(stored.source, AnatomySource::kBuilt);
  ASSERT_TRUE(fs::exists(stored.entry));
  EXPECT_EQ(fs::path(stored.entry).filename().string(), AnatomyEntryName(s));
  const MeshedAnatomy loaded = LoadOrBuildAnatomy(s, Settings());
  EXPECT_EQ(loaded.source, AnatomySource::kCache);
  ExpectSameAnatomy(fresh, loaded);
  ExpectSameAnatomy(fresh, stored);
  // Another seed, another phantom setting or another extent is another entry.
  Scenario other = s;
  other.seed = 4;
  EXPECT_NE(AnatomyEntryName(other), AnatomyEntryName(s));
  other = s;
  other.phantom.mesh.facet_size_mm *= 1.1;
  EXPECT_NE(AnatomyEntryName(other), AnatomyEntryName(s));
  other = s;
  other.scan.length_mm = 41;
  EXPECT_NE(AnatomyEntryName(other), AnatomyEntryName(s));
}

TEST_F(AnatomyCache, ThreadsFillingItAtOnceAgreeAndLeaveOneEntry) {
  const Scenario s = Small(5);
  std::vector<MeshedAnatomy> got(3);
  std::vector<std::thread> threads;
  for (int k = 0; k < 3; ++k) threads.emplace_back([&, k] { got[k] = LoadOrBuildAnatomy(s, Settings()); });
  for (auto& t : threads) t.join();
  for (int k = 1; k < 3; ++k) ExpectSameAnatomy(got[0], got[k]);
  const auto files = Files();
  ASSERT_EQ(files.size(), 1u);  // no temporary file is left
  EXPECT_EQ(files[0].filename().string(), AnatomyEntryName(s));
}

TEST_F(AnatomyCache, TwoProcessesFillingItAtOnceAgreeWithARunWithoutIt) {
  const std::string args = " run scenarios/default.yaml --set scan.length_mm=40 --jobs 1 --quiet --out ";
  ::setenv("BIFURC_CACHE_DIR", P("root").c_str(), 1);
  CliRun r1, r2;
  std::thread t1([&] { r1 = Cli(args + P("a")); });
  std::thread t2([&] { r2 = Cli(args + P("b")); });
  t1.join();
  t2.join();
  ASSERT_EQ(r1.code, 0) << r1.err;
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(r1.err, "");
  EXPECT_EQ(r2.err, "");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(P("root") + "/anatomy")) {
    EXPECT_EQ(e.path().extension(), ".anatomy") << e.path();
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  const CliRun warm = Cli(args + P("c"));
  ASSERT_EQ(warm.code, 0) << warm.err;
  ::setenv("BIFURC_CACHE", "off", 1);
  const CliRun off = Cli(args + P("d"));
  ::unsetenv("BIFURC_CACHE");
  ASSERT_EQ(off.code, 0) << off.err;
  auto read = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  auto results = [&](const std::string& dir) {
    nlohmann::json j = nlohmann::json::parse(read(dir + "/result.json"));
    const bool cached = std::find(j["cached_stages"].begin(), j["cached_stages"].end(), "anatomy") !=
                        j["cached_stages"].end();
    return std::make_pair(cached, j["score"].dump());
  };
  EXPECT_TRUE(results(P("c")).first) << "the third run reads the anatomy from the cache";
  EXPECT_FALSE(results(P("d")).first);
  for (const char* d : {"a", "b", "c"}) {
    EXPECT_EQ(results(P(d)).second, results(P("d")).second) << d;
    for (const char* f : {"detections.csv", "tracks.csv", "bifurcations.csv", "ground_truth.json"})
      EXPECT_EQ(read(P(d) + "/" + f), read(P("d") + "/" + f)) << d << "/" << f;
  }
}

TEST_F(AnatomyCache, ACorruptEntryIsRebuiltWithOneWarningLine) {
  const Scenario s = Small(6);
  const MeshedAnatomy first = LoadOrBuildAnatomy(s, Settings());
  const std::string entry = first.entry;
  const auto size = fs::file_size(entry);
  auto damage = [&](const std::string& how) {
    std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
    if (how == "flip") {
      f.seekg(static_cast<std::streamoff>(size / 2));
      char c;
      f.get(c);
      f.seekp(static_cast<std::streamoff>(size / 2));
      f.put(static_cast<char>(c ^ 0x10));
    }
    f.close();
    if (how == "truncate") fs::resize_file(entry, size / 3);
    if (how == "garbage") std::ofstream(entry, std::ios::binary | std::ios::trunc) << "not an anatomy";
  };
  for (const std::string how : {"flip", "truncate", "garbage"}) {
    damage(how);
    ::testing::internal::CaptureStderr();
    const MeshedAnatomy again = LoadOrBuildAnatomy(s, Settings());
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(again.source, AnatomySource::kRebuilt) << how;
    EXPECT_EQ(Lines(err), 1) << how << ": " << err;
    EXPECT_NE(err.find("warning: anatomy cache: " + entry + " "), std::string::npos) << err;
    EXPECT_NE(err.find("; rebuilt"), std::string::npos) << err;
    ExpectSameAnatomy(first, again);
    // Rewritten: the next read is a hit again, with nothing said.
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(LoadOrBuildAnatomy(s, Settings()).source, AnatomySource::kCache) << how;
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  }
}

TEST_F(AnatomyCache, AnUnwritableFolderCostsOnlyTheSpeed) {
  const Scenario s = Small(7);
  std::ofstream(P("file")) << "x";  // the cache "folder" is a file: nothing can be written in it
  AnatomyCacheSettings c;
  c.dir = P("file") + "/anatomy";
  ::testing::internal::CaptureStderr();
  const MeshedAnatomy a = LoadOrBuildAnatomy(s, c);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(a.source, AnatomySource::kBuilt);
  ASSERT_TRUE(a.phantom);
  EXPECT_EQ(Lines(err), 1) << err;
  EXPECT_NE(err.find("cannot write " + c.dir), std::string::npos) << err;
}

TEST_F(AnatomyCache, TheSizeLimitDropsTheLeastRecentlyUsed) {
  fs::create_directories(P("cache"));
  const auto now = fs::file_time_type::clock::now();
  for (int k = 0; k < 5; ++k) {
    const std::string f = P("cache") + "/" + std::to_string(k) + ".anatomy";
    std::ofstream(f) << std::string(1000, 'x');
    fs::last_write_time(f, now - std::chrono::minutes(10 * (5 - k)));  // 0 is the oldest
  }
  std::ofstream(P("cache") + "/notes.txt") << "not ours";
  const std::string old_tmp = P("cache") + "/a.anatomy.tmp1.0";
  std::ofstream(old_tmp) << "killed writer";
  fs::last_write_time(old_tmp, now - std::chrono::hours(2));
  const std::string new_tmp = P("cache") + "/b.anatomy.tmp2.0";
  std::ofstream(new_tmp) << "live writer";
  TrimAnatomyCache(P("cache"), 3000);
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(fs::exists(P("cache") + "/" + std::to_string(k) + ".anatomy"), k >= 2) << k;
  EXPECT_TRUE(fs::exists(P("cache") + "/notes.txt"));
  EXPECT_FALSE(fs::exists(old_tmp));
  EXPECT_TRUE(fs::exists(new_tmp));
  const AnatomyCacheUsage u = AnatomyCacheUsageOf(P("cache"));
  EXPECT_EQ(u.entries, 3);
  EXPECT_EQ(u.temporary, 1);
  const AnatomyCacheUsage removed = ClearAnatomyCache(P("cache"));
  EXPECT_EQ(removed.entries, 3);
  EXPECT_EQ(removed.temporary, 1);
  EXPECT_EQ(removed.bytes, 3000u + std::strlen("live writer"));
  EXPECT_TRUE(fs::exists(P("cache") + "/notes.txt"));  // only the cache's own files go
}

TEST_F(AnatomyCache, SettingsComeFromTheEnvironment) {
  for (const char* v : {"BIFURC_CACHE", "BIFURC_CACHE_DIR", "BIFURC_CACHE_MAX_MB"}) ::unsetenv(v);
  ::setenv("HOME", "/home/someone", 1);
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().dir, "/home/someone/.cache/bifurc/anatomy");
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().max_bytes, uint64_t{1024} << 20);
  ::setenv("XDG_CACHE_HOME", "/xdg", 1);
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().dir, "/xdg/bifurc/anatomy");
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // the XDG spec: a relative path is ignored
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().dir, "/home/someone/.cache/bifurc/anatomy");
  ::setenv("BIFURC_CACHE_DIR", "/elsewhere", 1);
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().dir, "/elsewhere/anatomy");
  ::setenv("BIFURC_CACHE_MAX_MB", "12", 1);
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().max_bytes, uint64_t{12} << 20);
  ::setenv("BIFURC_CACHE", "off", 1);
  EXPECT_EQ(AnatomyCacheSettings::FromEnvironment().dir, "");
  ::setenv("BIFURC_CACHE", "maybe", 1);
  EXPECT_THROW(
      {
        try {
          AnatomyCacheSettings::FromEnvironment();
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "BIFURC_CACHE: must be on or off (got 'maybe')");
          throw;
        }
      },
      InputError);
  ::setenv("BIFURC_CACHE", "on", 1);
  for (const char* bad : {"-1", "12MB", "", "1e3"}) {
    ::setenv("BIFURC_CACHE_MAX_MB", bad, 1);
    if (*bad == '\0') continue;  // empty: the default
    EXPECT_THROW(AnatomyCacheSettings::FromEnvironment(), InputError) << bad;
  }
}

TEST_F(AnatomyCache, TheCacheCommandShowsAndClearsIt) {
  ::setenv("BIFURC_CACHE_DIR", P("root").c_str(), 1);
  const CliRun empty = Cli("cache");
  EXPECT_EQ(empty.code, 0) << empty.err;
  EXPECT_NE(empty.out.find("anatomy cache: " + P("root") + "/anatomy\n  entries: 0 (0.0 MB, limit 1024.0 MB)"),
            std::string::npos) << empty.out;
  ASSERT_EQ(Cli("phantom scenarios/default.yaml --set scan.length_mm=40 --quiet --out " + P("p")).code, 0);
  const CliRun one = Cli("cache");
  EXPECT_NE(one.out.find("  entries: 1 ("), std::string::npos) << one.out;
  const CliRun cleared = Cli("cache --clear");
  EXPECT_EQ(cleared.code, 0) << cleared.err;
  EXPECT_NE(cleared.out.find("anatomy cache: removed 1 entries ("), std::string::npos) << cleared.out;
  EXPECT_EQ(AnatomyCacheUsageOf(P("root") + "/anatomy").entries, 0);
  ::setenv("BIFURC_CACHE_MAX_MB", "lots", 1);
  const CliRun bad = Cli("cache");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("BIFURC_CACHE_MAX_MB: must be a whole number of megabytes (got 'lots')"), std::string::npos)
      << bad.err;
  ::setenv("BIFURC_CACHE", "off", 1);
  ::unsetenv("BIFURC_CACHE_MAX_MB");
  EXPECT_NE(Cli("cache").out.find("anatomy cache: off"), std::string::npos);
}

}  // namespace
}  // namespace bifurc
