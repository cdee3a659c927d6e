// The `bifurc` front (tools/cli/front_main.cc) answers --help, --version, COMMAND --help and
// `keys [SECTION]` from text recorded at build time: byte for byte what bifurc-full prints for
// the same command line (run with the front's argv[0]: the help names the program), the same
// exit code; every other command line reaches bifurc-full unchanged.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Output {
  int code = -1;
  std::string out, err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Runs `program` with argv[0] = `argv0` and `args`; stdout and stderr to files.
Output RunAs(const std::string& program, const std::string& argv0, const std::vector<std::string>& args) {
  const fs::path dir = fs::temp_directory_path() / ("bifurc_front_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "out").string(), err = (dir / "err").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> storage = {argv0};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  Output o;
  if (posix_spawn(&pid, program.c_str(), &fa, nullptr, argv.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  posix_spawn_file_actions_destroy(&fa);
  o.out = Slurp(out);
  o.err = Slurp(err);
  fs::remove_all(dir);
  return o;
}

const std::string kFront = BIFURC_CLI;
const std::string kFull = (fs::path(BIFURC_CLI).parent_path() / "bifurc-full").string();

void ExpectSame(const std::vector<std::string>& args, const std::string& argv0) {
  std::string line = argv0;
  for (const auto& a : args) line += " '" + a + "'";
  SCOPED_TRACE(line);
  const Output front = RunAs(kFront, argv0, args), full = RunAs(kFull, argv0, args);
  EXPECT_EQ(front.code, full.code);
  EXPECT_EQ(front.out, full.out);
  EXPECT_EQ(front.err, full.err);
}

std::vector<std::string> Commands() {
  // From the help: every line of the "Subcommands:" list indented by two spaces starts with one.
  const Output help = RunAs(kFront, kFront, {"--help"});
  std::vector<std::string> names;
  const size_t at = help.out.find("Subcommands:\n");
  EXPECT_NE(at, std::string::npos) << help.out;
  if (at == std::string::npos) return names;
  std::istringstream lines(help.out.substr(at + 13));
  for (std::string l; std::getline(lines, l);) {
    if (l.empty()) break;
    if (l.size() > 2 && l[0] == ' ' && l[1] == ' ' && l[2] != ' ') names.push_back(l.substr(2, l.find(' ', 2) - 2));
  }
  return names;
}

TEST(Front, StaticAnswersAreWhatBifurcFullPrints) {
  const std::vector<std::string> commands = Commands();
  ASSERT_GE(commands.size(), 12u);
  // Two program names of different lengths: the usage lines carry argv[0].
  for (const std::string& argv0 : {kFront, std::string("bifurc")}) {
    ExpectSame({"--help"}, argv0);
    ExpectSame({"-h"}, argv0);
    ExpectSame({"--version"}, argv0);
    for (const std::string& c : commands) {
      ExpectSame({c, "--help"}, argv0);
      ExpectSame({c, "-h"}, argv0);
    }
  }
  for (const char* section : {"", "pipeline", "pipeline.delta", "ultrasound.realism", "seed", "scan.", "p"})
    ExpectSame({"keys", section}, kFront);
  ExpectSame({"keys"}, kFront);
}

TEST(Front, EverythingElseReachesBifurcFull) {
  // Errors of the parse, a section that is no section, a misspelt command, no command, and a
  // command that runs: the same bytes and exit codes as bifurc-full.
  ExpectSame({}, kFront);
  ExpectSame({"keys", "nosuch"}, kFront);
  ExpectSame({"keys", "run"}, kFront);
  ExpectSame({"keys", "--bogus"}, kFront);
  ExpectSame({"keys", "a", "b"}, kFront);
  ExpectSame({"runn"}, kFront);
  ExpectSame({"run"}, kFront);
  ExpectSame({"--help", "extra"}, kFront);
  ExpectSame({"detect", "/nonexistent/sweep", "--out", "/nonexistent/out"}, kFront);
  const Output keys = RunAs(kFront, kFront, {"keys", "pipeline"});
  EXPECT_EQ(keys.code, 0);
  EXPECT_NE(keys.out.find("| `pipeline.delta_bd_mm` |"), std::string::npos) << keys.out;
  EXPECT_EQ(keys.out.find("| `ultrasound."), std::string::npos);
}

}  // namespace
