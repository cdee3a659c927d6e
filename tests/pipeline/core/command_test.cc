// Commands from outside (pipeline/core/command.h): templates, running without a shell, exit
// statuses, the stderr tail, timeouts that kill the whole process group, cancellation, and the
// stage-key text of the files a command names.
#include "pipeline/core/command.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pipeline/core/check.h"

namespace bifurc {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kKnown = {"IN", "OUT", "SPACING_X_MM"};

std::string CommandErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Command, PlaceholdersAreReplacedAndDollarDollarIsADollar) {
  const std::vector<std::string> argv = {"prog", "$IN", "--out=$OUT/x", "$$HOME", "a$SPACING_X_MM.b", "$!", "$$1"};
  EXPECT_EQ(ExpandCommand(argv, {{"IN", "/i"}, {"OUT", "/o"}, {"SPACING_X_MM", "0.15"}}),
            (std::vector<std::string>{"prog", "/i", "--out=/o/x", "$HOME", "a0.15.b", "$!", "$1"}));
}

TEST(Command, ATemplateIsCheckedBeforeAnythingRuns) {
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({}, "k", kKnown, {"IN"}); }),
            "k: empty: give the command as a list of arguments, e.g. [my_program, $IN, $OUT] (placeholders $IN, "
            "$OUT, $SPACING_X_MM)");
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({"/bin/true", "$IN", "$OUT", "$INPUT"}, "k", kKnown, {"IN"}); }),
            "k: unknown placeholder $INPUT in [/bin/true $IN $OUT $INPUT] (known: $IN, $OUT, $SPACING_X_MM; $$ is a "
            "literal $)");
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({"/bin/true", "$IN"}, "k", kKnown, {"IN", "OUT"}); }),
            "k: [/bin/true $IN] does not name $OUT (the harness's folders are made for each run: the command must take "
            "them as arguments)");
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({"no-such-program-xyz", "$IN", "$OUT"}, "k", kKnown, {"IN"}); }),
            "k: [no-such-program-xyz $IN $OUT]: cannot run no-such-program-xyz: no executable of that name on PATH");
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({"./nothing/here", "$IN", "$OUT"}, "k", kKnown, {"IN"}); }),
            "k: [./nothing/here $IN $OUT]: cannot run ./nothing/here: not an executable file");
  EXPECT_EQ(CommandErrorOf([] { CheckCommandTemplate({"sh", "$IN", "$OUT"}, "k", kKnown, {"IN", "OUT"}); }), "");
}

class CommandRun : public ::testing::Test {
 protected:
  TempFolder dir{"command-test"};
};

TEST_F(CommandRun, AnExitStatusAndTheTailOfStderrAreReported) {
  const CommandResult ok = RunCommand({"/bin/sh", "-c", "echo hi; exit 0"}, 10, dir.path(), "k");
  EXPECT_TRUE(ok.ok());
  std::ifstream out(dir.path() + "/stdout.txt");
  std::string line;
  std::getline(out, line);
  EXPECT_EQ(line, "hi");
  const std::vector<std::string> failing = {"/bin/sh", "-c", "echo one >&2; echo two >&2; echo three >&2; echo four >&2; exit 3",
                                           "$IN"};
  EXPECT_EQ(CommandErrorOf([&] { RunCommandOrThrow(failing, {{"IN", "/x"}}, 10, dir.path(), "k"); }),
            "k: [/bin/sh -c \"echo one >&2; echo two >&2; echo three >&2; echo four >&2; exit 3\" $IN] exited with "
            "status 3 (stderr ends: two | three | four)");
  EXPECT_EQ(CommandErrorOf([&] { RunCommandOrThrow({"/bin/sh", "-c", "kill -9 $$$$"}, {}, 10, dir.path(), "k"); }),
            "k: [/bin/sh -c \"kill -9 $$$$\"] was killed by signal 9 (Killed) (nothing on stderr)");
}

TEST_F(CommandRun, ACommandThatOutlivesItsTimeoutIsKilledWithItsProcessGroup) {
  // The command leaves a child in the background (its pid in a file) and waits: both must go.
  const std::string pid_file = dir.path() + "/child.pid";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string error = CommandErrorOf([&] {
    RunCommandOrThrow({"/bin/sh", "-c", "sleep 60 & echo $! > " + pid_file + "; echo waiting >&2; wait"}, {}, 0.5,
                      dir.path(), "segmentation.command");
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(error.find("outlived its timeout of 0.5 s (segmentation.command_timeout_s) and was killed with its process "
                       "group (stderr ends: waiting)"),
            std::string::npos)
      << error;
  EXPECT_LT(seconds, 30);  // not the 60 s of the sleep (a bound for a hang, not a timing goal)
  std::ifstream in(pid_file);
  pid_t child = 0;
  in >> child;
  ASSERT_GT(child, 0);
  // The background child is gone too (killed with the group; reaped by init).
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = ::kill(child, 0) != 0 || fs::exists("/proc/" + std::to_string(child)) == false;
    if (!gone) {
      std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
      std::string pid, name, state;
      stat >> pid >> name >> state;
      gone = state == "Z" || state == "X";  // killed, not yet reaped
    }
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "the background child " << child << " outlived the command";
}

TEST_F(CommandRun, ACancelledCommandIsKilledAndThrows) {
  std::atomic<bool> cancel{false};
  std::thread stop([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  EXPECT_THROW(RunCommand({"/bin/sh", "-c", "sleep 60"}, 100, dir.path(), "k", &cancel), CommandCancelled);
  stop.join();
}

TEST_F(CommandRun, AProgramThatCannotBeExecutedIsOneLine) {
  const std::string script = dir.path() + "/not-executable.sh";
  std::ofstream(script) << "#!/bin/sh\n";
  fs::permissions(script, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(CommandErrorOf([&] { RunCommand({script}, 10, dir.path(), "k"); }),
            "k: [" + script + "]: cannot run " + script + ": no such executable");
}

TEST_F(CommandRun, TheKeyTextChangesWithTheBytesOfTheFilesTheCommandNames) {
  const std::string model = dir.path() + "/model.onnx";
  std::ofstream(model) << "weights 1";
  const std::vector<std::string> argv = {"/bin/sh", "run.sh", "--model=" + model, "$IN"};
  const std::string before = CommandInputsText(argv);
  EXPECT_EQ(CommandInputsText(argv), before);
  EXPECT_NE(before.find("|file:" + model + "="), std::string::npos) << before;
  EXPECT_NE(before.find("|file:/bin/sh="), std::string::npos) << before;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // another modification time
  std::ofstream(model) << "weights 2";
  EXPECT_NE(CommandInputsText(argv), before);
  // A name that is not a file adds nothing but the argument itself.
  EXPECT_EQ(CommandInputsText({"/bin/sh", "no/such/file"}).find("no/such/file="), std::string::npos);
}

}  // namespace
}  // namespace bifurc
