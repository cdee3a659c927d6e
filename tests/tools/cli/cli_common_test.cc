// The options every scenario command shares (tools/cli/cli_common.h), parsed by the real app
// (tools/cli/cli_app.h MakeApp(parse_only)): a repeated --set never swallows the positional argument
// that follows it, whatever the command.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "tools/cli/cli_app.h"

namespace bifurc::cli {
namespace {

// Parses `args` (after argv[0]) with a parse-only app; returns the app for inspection. Fails
// the test unless the command line parsed.
std::unique_ptr<CLI::App> Parse(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"bifurc"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  auto app = MakeApp(/*parse_only=*/true);
  try {
    app->parse(static_cast<int>(argv.size()), argv.data());
    ADD_FAILURE() << "a parse-only command line ran to the end";
  } catch (const ParsedOnly&) {
  } catch (const CLI::ParseError& e) {
    std::string line;
    for (const std::string& a : args) line += " " + a;
    ADD_FAILURE() << "bifurc" << line << ": " << e.what();
  }
  return app;
}

// A command that takes --set, the name of its positional argument and any other option it
// requires.
struct SetCommand {
  std::string command;
  std::string positional;
  std::vector<std::string> required;
};

const std::vector<SetCommand>& SetCommands() {
  static const std::vector<SetCommand> commands = {
      {"run", "scenario", {}},
      {"export", "scenario", {}},
      {"phantom", "scenario", {}},
      {"scan", "scenario", {}},
      {"render", "scenario", {}},
      {"calibrate", "scenario", {}},
      {"detect", "sweep_dir", {}},
      {"suite", "suite", {}},
      {"dataset", "input", {}},
      {"sweep", "base", {"--param", "seed=1..2"}},
  };
  return commands;
}

// Every subcommand with a --set option is listed above: a new one joins the test.
TEST(CliOptionsTest, EveryCommandWithSetIsListed) {
  const auto app = MakeApp(/*parse_only=*/true);
  std::vector<std::string> with_set;
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_option_no_throw("--set") != nullptr) with_set.push_back(sub->get_name());
  std::vector<std::string> listed;
  for (const SetCommand& c : SetCommands()) listed.push_back(c.command);
  std::sort(with_set.begin(), with_set.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(with_set, listed);
}

// `bifurc CMD --set A --set B POSITIONAL --out DIR`: the positional is the input, not a third
// override; likewise with one --set and with --set after the positional.
TEST(CliOptionsTest, SetBeforeThePositionalLeavesItPositional) {
  const std::string input = "scenarios/default.yaml";
  const std::vector<std::vector<std::string>> orders = {
      {"--set", "seed=2", "--set", "phantom.preset=pig", input, "--out", "/tmp/x"},
      {"--set", "seed=2", input, "--set", "phantom.preset=pig", "--out", "/tmp/x"},
      {input, "--set", "seed=2", "--set", "phantom.preset=pig", "--out", "/tmp/x"},
      {"--out", "/tmp/x", "--set", "seed=2", "--set", "phantom.preset=pig", input},
  };
  for (const SetCommand& c : SetCommands()) {
    for (const std::vector<std::string>& order : orders) {
      std::vector<std::string> args{c.command};
      args.insert(args.end(), order.begin(), order.end());
      args.insert(args.end(), c.required.begin(), c.required.end());
      const auto app = Parse(args);
      const CLI::App* sub = app->get_subcommand(c.command);
      SCOPED_TRACE(c.command + " order starting " + order.front());
      EXPECT_EQ(sub->get_option(c.positional)->as<std::string>(), input);
      EXPECT_EQ(sub->get_option("--set")->as<std::vector<std::string>>(),
                (std::vector<std::string>{"seed=2", "phantom.preset=pig"}));
      EXPECT_EQ(sub->get_option("--out")->as<std::string>(), "/tmp/x");
    }
  }
}

// The shared options carry the same settings in every command: --out is required, --jobs is a
// count in [0, 1024].
TEST(CliOptionsTest, SharedOptionsHaveTheSameSettingsEverywhere) {
  const auto app = MakeApp(/*parse_only=*/true);
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
    SCOPED_TRACE(sub->get_name());
    if (const CLI::Option* out = sub->get_option_no_throw("--out")) {
      EXPECT_TRUE(out->get_required());
    }
    if (const CLI::Option* set = sub->get_option_no_throw("--set")) {
      EXPECT_FALSE(set->get_allow_extra_args());
    }
  }
  for (const char* command : {"run", "export", "suite", "dataset"}) {
    std::vector<std::string> args{command, "in.yaml", "--out", "/tmp/x", "--jobs", "1025"};
    std::vector<const char*> argv{"bifurc"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    const auto bad = MakeApp(/*parse_only=*/true);
    EXPECT_THROW(bad->parse(static_cast<int>(argv.size()), argv.data()), CLI::ValidationError) << command;
  }
}

}  // namespace
}  // namespace bifurc::cli
