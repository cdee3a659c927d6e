// The bad-input catalogue: every row of tests/tools/cli/bad_inputs.yaml is a bad input to a
// reader or a command, run through the bifurc CLI as a user runs it. Each must exit with code 2,
// print exactly one line on stderr — the row's line, naming the file, key and value — and leave
// no result.json in --out (a stale one from an earlier run is removed). docs/bad-inputs.md is
// generated from the same file (tools/scripts/update-docs.sh) and must be current.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/tools/cli/cli_run.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

const char* kData = "tests/tools/cli/bad_inputs.yaml";
const char* kDoc = "docs/bad-inputs.md";

struct Case {
  std::string id, area, what, run, expect, out = "{dir}/out";
  std::vector<std::string> names;
  bool sweep = false, stale = true;
  YAML::Node edits;
};

std::vector<Case> LoadCases() {
  const YAML::Node root = YAML::LoadFile(kData);
  std::vector<Case> cases;
  for (const YAML::Node& n : root["cases"]) {
    Case c;
    c.id = n["id"].as<std::string>();
    c.area = n["area"].as<std::string>();
    c.what = n["case"].as<std::string>();
    c.run = n["run"].as<std::string>();
    c.expect = n["expect"].as<std::string>();
    if (n["out"]) c.out = n["out"].as<std::string>();
    if (n["names"])
      for (const YAML::Node& x : n["names"]) c.names.push_back(x.as<std::string>());
    c.sweep = n["sweep"] && n["sweep"].as<bool>();
    c.stale = !n["stale"] || n["stale"].as<bool>();
    if (n["edit"]) c.edits.reset(n["edit"]);
    cases.push_back(c);
  }
  return cases;
}

std::string Substitute(std::string s, const std::string& dir) {
  const std::string src = fs::current_path().string();
  // {long}: a name longer than a file name may be (NAME_MAX is 255 on Linux's file systems).
  const std::string long_name(300, 'x');
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{dir}", dir}, {"{src}", src}, {"{long}", long_name}}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
      s.replace(at, key.size(), value);
  }
  return s;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

// One edit of the case's files: write, append, replace (regex, optionally on one line), copy (from
// another file), remove, mkdir (a folder where a file was), fifo (a named pipe where a file was),
// image (a picture of a size and type).
void ApplyEdit(const YAML::Node& e, const std::string& dir) {
  const fs::path file = Substitute(e["file"].as<std::string>(), dir);
  if (e["write"]) {
    WriteFile(file, Substitute(e["write"].as<std::string>(), dir));
  } else if (e["append"]) {
    WriteFile(file, ReadFile(file) + Substitute(e["append"].as<std::string>(), dir));
  } else if (e["replace"]) {
    const std::regex from(e["replace"][0].as<std::string>());
    const std::string to = Substitute(e["replace"][1].as<std::string>(), dir);
    const int only = e["line"] ? e["line"].as<int>() : 0;
    std::istringstream in(ReadFile(file));
    std::string line, out;
    bool changed = false;
    for (int n = 1; std::getline(in, line); ++n) {
      if (only == 0 || n == only) {
        const std::string after = std::regex_replace(line, from, to, std::regex_constants::format_first_only);
        changed |= after != line;
        line = after;
      }
      out += line + "\n";
    }
    ASSERT_TRUE(changed) << file << ": " << e["replace"][0].as<std::string>() << " matched nothing";
    WriteFile(file, out);
  } else if (e["copy"]) {
    fs::create_directories(file.parent_path());
    fs::copy_file(Substitute(e["copy"].as<std::string>(), dir), file, fs::copy_options::overwrite_existing);
  } else if (e["remove"]) {
    ASSERT_TRUE(fs::remove_all(file) > 0) << file;
  } else if (e["mkdir"]) {
    fs::remove_all(file);
    fs::create_directories(file);
  } else if (e["fifo"]) {
    fs::remove_all(file);
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0) << file;
  } else if (e["image"]) {
    const YAML::Node im = e["image"];
    const std::string type = im["type"].as<std::string>();
    const int t = type == "8UC1" ? CV_8UC1 : type == "8UC3" ? CV_8UC3 : type == "16UC1" ? CV_16UC1 : CV_32FC1;
    const cv::Mat m(im["height"].as<int>(), im["width"].as<int>(), t, cv::Scalar::all(1));
    fs::create_directories(file.parent_path());
    ASSERT_TRUE(cv::imwrite(file.string(), m)) << file;
  } else {
    FAIL() << "unknown edit in " << kData;
  }
}

struct Outcome {
  CliRun run;
  bool result_left = false;
  double seconds = 0;  // the row's wall time (BIFURC_PRINT_BAD_INPUTS prints it)
};

class BadInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("bifurc_bad_inputs_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    // The valid recorded sweep the sweep rows start from: 6 frames of the analytic Y.
    const CliRun r = Cli("tubes --frames 6 --out " + (root_ / "template").string());
    ASSERT_EQ(r.code, 0) << r.err;
    fs::remove(root_ / "template" / "result.json");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static Outcome RunCase(const Case& c) {
    const std::string dir = (root_ / c.id).string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    if (c.sweep) fs::copy(root_ / "template", fs::path(dir) / "sweep", fs::copy_options::recursive);
    if (c.edits)
      for (const YAML::Node& e : c.edits) ApplyEdit(e, dir);
    const fs::path out = Substitute(c.out, dir);
    if (c.stale) WriteFile(out / "result.json", "{\"stale\": true}\n");
    Outcome o;
    const auto start = std::chrono::steady_clock::now();
    o.run = Cli(Substitute(c.run, dir));
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::error_code ec;
    o.result_left = fs::exists(out / "result.json", ec);
    return o;
  }

  static fs::path root_;
};
fs::path BadInputs::root_;

std::string Cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}
std::string Code(const std::string& s) {
  const std::string t = Cell(s);
  return t.find('`') == std::string::npos ? "`" + t + "`" : "`` " + t + " ``";
}

// docs/bad-inputs.md from the data file.
std::string CatalogueMarkdown(const std::vector<Case>& cases) {
  std::ostringstream os;
  os << "# Bad-input catalogue\n\n"
     << "Every row is a bad input to one of bifurc's readers or commands and the exact line bifurc prints\n"
     << "(on stderr, the only line there; exit code 2; no `result.json` is left in `--out`, a stale one\n"
     << "from an earlier run is removed). Generated from `tests/tools/cli/bad_inputs.yaml` by\n"
     << "`tools/scripts/update-docs.sh`; `tests/tools/cli/bad_inputs_test.cc` runs every row and fails when this file\n"
     << "is stale. `{dir}` is the row's folder, `{src}` the source tree, `{long}` a name of 300 characters\n"
     << "(longer than a file name may be); rows marked *sweep* start from\n"
     << "a valid 6-frame recorded sweep in `{dir}/sweep` (`bifurc tubes --frames 6`), with the change the\n"
     << "row describes. Rows marked *parse* fail in the command line itself, before any folder is known,\n"
     << "so there is no `--out` to clean.\n\n"
     << cases.size() << " rows.\n\n"
     << "| # | reads | bad input | command | first line printed |\n|---|---|---|---|---|\n";
  int i = 0;
  for (const Case& c : cases) {
    std::string what = c.what;
    if (c.sweep) what += " *(sweep)*";
    if (!c.stale) what += " *(parse)*";
    os << "| " << ++i << " | " << Cell(c.area) << " | " << Cell(what) << " | " << Code("bifurc " + c.run)
       << " | " << Code(c.expect) << " |\n";
  }
  return os.str();
}

TEST_F(BadInputs, EveryRowFailsWithItsOneLineExitTwoAndNoResult) {
  const std::vector<Case> cases = LoadCases();
  ASSERT_GE(cases.size(), 40u);
  std::vector<Outcome> outcomes(cases.size());
  // Two rows at a time: each is a process of its own.
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < cases.size(); i = next++) outcomes[i] = RunCase(cases[i]);
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  const bool print = std::getenv("BIFURC_PRINT_BAD_INPUTS") != nullptr;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome& o = outcomes[i];
    const std::string dir = (root_ / c.id).string();
    if (print) std::cout << c.id << " (" << o.seconds << " s)\n  exit " << o.run.code << "\n  " << o.run.err << "\n";
    SCOPED_TRACE(c.id + ": bifurc " + Substitute(c.run, dir));
    EXPECT_EQ(o.run.code, 2);
    EXPECT_EQ(Lines(o.run.err), 1) << o.run.err;
    EXPECT_EQ(o.run.err, Substitute(c.expect, dir) + "\n");
    EXPECT_FALSE(c.names.empty()) << "a row names what its line must name (file, key, value)";
    for (const std::string& n : c.names)
      EXPECT_NE(o.run.err.find(Substitute(n, dir)), std::string::npos) << "does not name " << n;
    EXPECT_FALSE(o.result_left) << "result.json left in " << Substitute(c.out, dir);
  }
}

TEST(BadInputsDoc, IsCurrent) {
  const std::string doc = CatalogueMarkdown(LoadCases());
  if (std::getenv("BIFURC_UPDATE_DOCS")) {
    std::ofstream(kDoc) << doc;
    return;
  }
  EXPECT_EQ(ReadFile(kDoc), doc) << kDoc << " is stale: run tools/scripts/update-docs.sh";
}

}  // namespace
}  // namespace bifurc
