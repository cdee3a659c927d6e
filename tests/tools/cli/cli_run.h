#pragma once
// Runs the bifurc CLI (BIFURC_CLI, set by CMake) as a user would: stdout, stderr, exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace bifurc {

struct CliRun {
  int code = -1;
  std::string out, err;
};

/// Runs `bifurc ARGS` with stdin from /dev/null.
inline CliRun Cli(const std::string& args) {
  static std::atomic<int> calls{0};
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("bifurc_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(calls++));
  const std::string cmd = std::string(BIFURC_CLI) + " " + args + " 2>" + err_file.string() + " </dev/null";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

/// A test fixture with a fresh folder per test under the temp directory, removed after it:
/// P("name") is a path in it.
class CliTempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::temp_directory_path() /
            ("bifurc_" + std::string(t->test_suite_name()) + "_" + std::to_string(::getpid()) + "_" + t->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::string P(const std::string& name) const { return (root_ / name).string(); }
  std::filesystem::path root_;
};

/// Number of lines of `s`.
inline int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace bifurc
