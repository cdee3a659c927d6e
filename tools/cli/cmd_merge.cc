/// @file
/// `bifurc merge SHARD_DIR... --out DIR [--objective NAME | --match METRIC=VALUE/SCALE...]`: the
/// shards of one sweep (`bifurc sweep --shard K/N`) combined into the whole sweep's outputs, as
/// if it had run in one process (tools/studies/sweep.h, docs/sweeps.md), ending with report.html.

#include <iostream>

#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/report/report.h"
#include "tools/studies/sweep.h"

namespace bifurc::cli {

void AddMergeCommand(CLI::App* app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app->add_subcommand(
      "merge", "Combine the shards of one sweep (bifurc sweep --shard K/N) into the whole sweep's outputs.");
  cmd->add_option("shards", *dirs, "shard output folders")->required();
  AddOutOption(cmd, out.get());
  auto match = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--objective", options->objective, "rank configurations by: " + SweepObjectiveNames());
  cmd->add_option("--match", *match, "METRIC=VALUE/SCALE (repeatable): rank by match_chi2 (as bifurc sweep)")
      ->allow_extra_args(false);
  cmd->add_flag("--cv-leave-one-out", options->cv_leave_one_out, "also the leave-one-out result");
  cmd->add_flag("--no-figures", [options](int64_t) { options->figures = false; }, "skip the figure");
  AddQuietFlag(cmd, &options->quiet, "no summary");
  cmd->callback([=]() {
    for (const std::string& m : *match) options->match.push_back(ParseMatchTarget(m));
    if (!options->match.empty() && options->objective == "success_rate") options->objective = "match_chi2";
    MergeSweeps(*dirs, *out, *options);
    std::string page;
    AfterResult(*out, [&] { page = bifurc::report::WriteReportPage(*out, {false, ""}); });
    if (!options->quiet) std::cout << "page: " << page << " (open it in a browser)\n";
  });
}

}  // namespace bifurc::cli
