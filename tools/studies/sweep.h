#pragma once
/// @file
/// `bifurc sweep` (docs/sweeps.md): thresholds, anatomy populations, backends and
/// faults swept over a scenario or a suite, on the runner with a shared stage cache (only what
/// lies downstream of the swept keys is recomputed), in parallel, deterministic whatever the
/// job count, resumable, shardable across machines and merged back.
///
/// Rows: one per (configuration, population member). A configuration is a value of every swept
/// key except `seed`; the population is the base's runs (a scenario: one; a suite: its runs)
/// crossed with the `seed` values when `seed` is swept. Row index = configuration *
/// population size + member.

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/studies/sweep_spec.h"

namespace bifurc {

/// What a sweep is (its identity: a rerun into the same folder must be the same sweep).
struct SweepDefinition {
  std::string base;                     ///< scenario or suite file
  std::vector<std::string> overrides;   ///< --set, applied to every row before the parameters
  std::vector<std::string> params;      ///< --param KEY=SPEC, as given
  int random = 0;                       ///< --random N: Latin hypercube of N configurations
  uint64_t random_seed = 1;             ///< its seed
};

/// One anatomy of the population.
struct PopulationMember {
  std::string id;     ///< LABEL/seedN
  std::string label;
  std::string file;   ///< the scenario file
  uint64_t seed = 1;
  std::vector<std::string> overrides;  ///< the suite entry's set, then --set
};

/// An expanded, validated sweep.
struct SweepPlan {
  SweepDefinition definition;
  std::vector<ParamSpec> config_params;              ///< every swept key but seed, in order
  std::vector<std::vector<std::string>> configs;     ///< configs[c][p]
  std::vector<PopulationMember> population;
  std::string hash;  ///< of the canonical definition (hex)
  size_t rows() const { return configs.size() * population.size(); }
};

/// Expands the definition and loads every row's scenario once (a bad spec, an unknown key or a
/// bad value is an InputError naming the option, key and value: nothing runs).
SweepPlan PlanSweep(const SweepDefinition& definition);

/// A target for an aggregate metric (`--match METRIC=VALUE/SCALE`): configurations are ranked by
/// match_chi2 = sum over targets of ((aggregate - VALUE) / SCALE)^2, lower is better; a target
/// whose aggregate is null (e.g. no error when nothing was found) makes it infinite.
struct MatchTarget {
  std::string metric;
  double value = 0;
  double scale = 1;
};

/// Parses `METRIC=VALUE/SCALE` (InputError naming --match, the text and what is wrong: an
/// unknown metric, a value that is not a number, a scale <= 0).
MatchTarget ParseMatchTarget(const std::string& text);

/// Adds match_chi2 and match_z.METRIC (the signed residuals in units of SCALE) to an aggregate.
void AddMatch(const std::vector<MatchTarget>& targets, nlohmann::json* aggregate);

/// Options that do not change a sweep's rows.
struct SweepOptions {
  /// --match targets; when given, the objective is match_chi2 (lower is better).
  std::vector<MatchTarget> match;
  int jobs = 0;               ///< rows in parallel; 0: all cores
  std::string cache_dir;      ///< keep simulated scans here and start from them (--cache)
  int shard = 1, shards = 1;  ///< run the shard-th of `shards` disjoint parts (1-based)
  std::string objective = "success_rate";
  bool cv_leave_one_out = false;
  bool quiet = false;
  bool figures = true;
  /// Cancellation (the Python module's KeyboardInterrupt): when another thread sets it, no
  /// new row starts and the rows running stop (RunOptions::cancel); RunSweep then throws
  /// RunCancelled, leaving the journal of the rows done, so that a rerun resumes. May be null.
  const std::atomic<bool>* cancel = nullptr;
};

/// The objectives, each with whether higher is better.
const std::vector<std::pair<std::string, bool>>& SweepObjectives();

/// The objectives as help text: "success_rate (max) | ...".
std::string SweepObjectiveNames();

/// Checks the shard and the objective (InputError naming the option).
void ValidateSweepOptions(const SweepOptions& options);

/// Runs (or resumes) the sweep into `dir`: rows.journal (one line per finished row, appended as
/// it finishes, with a checksum; a torn trailing line is redone), then, when every row of the
/// shard is done, results.csv (canonical order), and for a whole sweep aggregate.csv, the
/// best configurations, figures, cv.csv, summary.txt; result.json last.
void RunSweep(const SweepPlan& plan, const std::string& dir, const SweepOptions& options);

/// `bifurc merge`: combines the results of complete, disjoint shards covering all of one sweep
/// into `out` as the unsharded sweep would have written them. Overlapping, incomplete or
/// foreign shards are an InputError naming the folder.
void MergeSweeps(const std::vector<std::string>& dirs, const std::string& out, const SweepOptions& options);

}  // namespace bifurc
