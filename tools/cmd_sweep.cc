/// @file
/// `bifurc sweep SCENARIO_OR_SUITE --param KEY=SPEC [--param ...] --out DIR [--jobs N]
/// [--shard K/N] [--random N] [--objective NAME | --match METRIC=VALUE/SCALE...] [--cv leave-one-out]
/// [--cache DIR]` and
/// `bifurc merge DIR... --out DIR` (tools/sweep.h, docs/sweeps.md). A whole sweep (or a merge)
/// ends with report.html (tools/report/report.h); `--save-runs N` first runs the N best
/// configurations again on every anatomy and keeps their run folders, each with its page.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "pipeline/core/check.h"
#include "tools/cli_common.h"
#include "tools/commands.h"
#include "tools/report/csv_table.h"
#include "tools/report/report.h"
#include "tools/report/sweep_rank.h"
#include "tools/report/viewer_data.h"
#include "tools/run_report.h"
#include "tools/sweep.h"

namespace bifurc::cli {

namespace {
struct SweepCommandOptions {
  SweepDefinition definition;
  SweepOptions options;
  std::string out, shard = "1/1", cv;
  std::vector<std::string> match;
  int save_runs = 0;
};

// --save-runs N: the N best configurations (by the objective, as the summary ranks them) run
// again on every anatomy, each into OUT/runs/configC/LABEL/seedN with all of a run's outputs and
// its page. A row's scenario is built as the sweep builds it (the member's overrides, its seed,
// then the swept values), so a saved run's metrics are its row's in results.csv.
void SaveBestRuns(const SweepPlan& plan, const std::string& out, const SweepOptions& options, int count) {
  namespace fs = std::filesystem;
  const bifurc::report::CsvTable aggregate = bifurc::report::ReadCsv((fs::path(out) / "aggregate.csv").string());
  const std::vector<size_t> rank = bifurc::report::RankConfigurations(aggregate, options.objective);
  std::error_code ec;
  fs::remove_all(fs::path(out) / "runs", ec);
  bifurc::report::WriteSharedPlotting(out);  // one copy for the saved runs' pages
  StageCache cache(16);
  const size_t configs = std::min<size_t>(static_cast<size_t>(count), rank.size());
  size_t done = 0;
  for (size_t i = 0; i < configs; ++i) {
    const std::string config = aggregate.rows[rank[i]][aggregate.Column("config")];
    const size_t c = std::stoul(config);
    for (const PopulationMember& m : plan.population) {
      std::vector<std::string> overrides = m.overrides;
      overrides.push_back("seed=" + std::to_string(m.seed));
      for (size_t p = 0; p < plan.config_params.size(); ++p)
        overrides.push_back(plan.config_params[p].key + "=" + plan.configs.at(c)[p]);
      RunOptions ro;
      ro.jobs = options.jobs;
      ro.cache = &cache;
      const RunResult r = RunScenario(LoadScenario(m.file, overrides), ro);
      const std::string dir =
          (fs::path(out) / "runs" / ("config" + config) / m.label / ("seed" + std::to_string(m.seed))).string();
      bifurc::report::WriteRunViewerData(dir, r);
      ReportOptions report;
      report.figures = options.figures;
      WriteRunReport(dir, r, m.file, report);
      bifurc::report::WriteReportPage(dir, bifurc::report::NestedRunPageOptions(out, dir));
      if (!options.quiet)
        std::cerr << "bifurc sweep: saved run " << ++done << "/" << configs * plan.population.size() << ": " << dir
                  << "\n";
    }
  }
}

void ParseShard(const std::string& text, SweepOptions* o) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t a = 0, b = 0;
    o->shard = std::stoi(text.substr(0, slash), &a);
    o->shards = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("--shard " + text + ": must be K/N with 1 <= K <= N (e.g. 2/8)");
  }
  if (o->shards < 1 || o->shard < 1 || o->shard > o->shards)
    throw InputError("--shard " + text + ": must be K/N with 1 <= K <= N (e.g. 2/8)");
}

std::string ObjectiveNames() {
  std::string names;
  for (const auto& [name, higher] : SweepObjectives())
    names += (names.empty() ? "" : " | ") + name + (higher ? " (max)" : " (min)");
  return names;
}
}  // namespace

void AddSweepCommand(CLI::App* app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app->add_subcommand(
      "sweep",
      "Sweep scenario keys (thresholds, anatomy seeds, segmentation, faults) over a scenario or\n"
      "a suite: one row per (configuration, anatomy) in results.csv, one per configuration in\n"
      "aggregate.csv, the best configurations for --objective, a figure for one or two keys.\n"
      "Only stages downstream of the swept keys are recomputed; resumable (rerun the same\n"
      "command); --shard K/N runs one of N disjoint parts, bifurc merge combines them.\n"
      "SPEC: A:B:STEP | A..B (integers) | V1,V2,... | V; with --random N: uniform(A,B) |\n"
      "loguniform(A,B) | randint(A,B) | choice(V1,...). `seed` sweeps the anatomy population.");
  AddInputArgument(cmd, "base", &o->definition.base, "scenario or suite YAML file");
  cmd->add_option("--param", o->definition.params, "KEY=SPEC (repeatable), e.g. pipeline.delta_bd_mm=5:40:5")
      ->allow_extra_args(false)->required();
  AddSetOption(cmd, &o->definition.overrides, "override a key in every row (before the parameters)");
  AddOutOption(cmd, &o->out, "output folder (rerun with the same one to resume)");
  AddJobsOption(cmd, &o->options.jobs, "rows in parallel (default: all cores; results do not depend on it)");
  cmd->add_option("--shard", o->shard, "run the K-th of N disjoint parts: K/N");
  cmd->add_option("--random", o->definition.random, "N configurations by a Latin hypercube over the specs")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--random-seed", o->definition.random_seed, "seed of --random");
  cmd->add_option("--objective", o->options.objective, "rank configurations by: " + ObjectiveNames());
  cmd->add_option("--match", o->match,
                  "METRIC=VALUE/SCALE (repeatable): rank by match_chi2, the sum of squared residuals of "
                  "aggregates against targets in units of SCALE, e.g. --match success_rate=0.857/0.13")
      ->allow_extra_args(false);
  cmd->add_option("--cv", o->cv, "leave-one-out: tune on all anatomies but one, score the held-out one")
      ->check(CLI::IsMember({"leave-one-out"}));
  cmd->add_option("--cache", o->options.cache_dir, "keep simulated scans here; a later sweep starts from them");
  cmd->add_flag("--no-figures", [o](int64_t) { o->options.figures = false; }, "skip the figure");
  cmd->add_option("--save-runs", o->save_runs,
                  "run the N best configurations again on every anatomy and keep their run folders "
                  "(OUT/runs/configC/LABEL/seedN, each with its report.html)")
      ->check(CLI::Range(0, 1000));
  AddQuietFlag(cmd, &o->options.quiet, "no progress, no summary");
  cmd->callback([o]() {
    ParseShard(o->shard, &o->options);
    if (o->save_runs > 0 && o->options.shards > 1)
      throw InputError("--save-runs " + std::to_string(o->save_runs) +
                       ": needs the whole sweep, not a shard (run the sweep again without --shard to save runs)");
    for (const std::string& m : o->match) o->options.match.push_back(ParseMatchTarget(m));
    if (!o->options.match.empty() && o->options.objective == "success_rate") o->options.objective = "match_chi2";
    o->options.cv_leave_one_out = o->cv == "leave-one-out";
    ValidateSweepOptions(o->options);
    const SweepPlan plan = PlanSweep(o->definition);
    if (!o->options.quiet)
      std::cerr << "bifurc sweep: " << plan.configs.size() << " configuration(s) x " << plan.population.size()
                << " anatom" << (plan.population.size() == 1 ? "y" : "ies") << " = " << plan.rows() << " rows\n";
    RunSweep(plan, o->out, o->options);
    if (o->options.shards > 1) return;  // a shard has no aggregate: bifurc merge writes the page
    std::string page;
    AfterResult(o->out, [&] {
      if (o->save_runs > 0) SaveBestRuns(plan, o->out, o->options, o->save_runs);
      page = bifurc::report::WriteReportPage(o->out, {false, ""});
    });
    if (!o->options.quiet) std::cout << "page: " << page << " (open it in a browser)\n";
  });
}

void AddMergeCommand(CLI::App* app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app->add_subcommand(
      "merge", "Combine the shards of one sweep (bifurc sweep --shard K/N) into the whole sweep's outputs.");
  cmd->add_option("shards", *dirs, "shard output folders")->required();
  AddOutOption(cmd, out.get());
  auto match = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--objective", options->objective, "rank configurations by: " + ObjectiveNames());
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
