#pragma once
/// @file
/// suite.json of a suite folder (docs/outputs.md): what a suite's page needs that results.csv,
/// aggregate.json and result.json do not hold: the suite's file, description, runs and their
/// folders, the tolerances, and, with a baseline, its aggregate and every run's verdict against it.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/studies/suite.h"

namespace bifurc::report {

/// suite.json for `runs` of `suite`. `baseline` (null: none) is the baseline file's content,
/// read from `baseline_file`; `regressions` are the aggregate's (CompareWithBaseline), and each
/// run's are computed here (RunRegressions).
nlohmann::json SuiteDescriptionJson(const Suite& suite, const std::vector<SuiteRunResult>& runs,
                                    const nlohmann::json* baseline, const std::string& baseline_file,
                                    const std::vector<Regression>& regressions);

/// The folder of a suite run inside the suite's output folder: runs/LABEL/seedN.
std::string SuiteRunDir(const SuiteRun& run);

}  // namespace bifurc::report
