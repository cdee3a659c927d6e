#pragma once
/// @file
/// The best configurations of a finished sweep, read back from its aggregate.csv.

#include <string>
#include <vector>

#include "tools/report/csv_table.h"

namespace bifurc::report {

/// The rows of `aggregate` (aggregate.csv: one per configuration) from best to worst by
/// `objective`, as bifurc sweep ranks them for its summary (docs/sweeps.md): the objective in its
/// direction (tools/studies/sweep.h SweepObjectives), ties by higher success rate, then fewer false
/// positives per scan, then lower mean error; an empty (null) value ranks last; equal rows keep
/// their order. tools/studies/sweep.cc keeps its ranking to itself, so this is a second implementation
/// of the documented rule; the report tests check that its first row is result.json's
/// best_config.
/// @throws InputError naming the file for an unknown objective or a missing column.
std::vector<size_t> RankConfigurations(const CsvTable& aggregate, const std::string& objective);

}  // namespace bifurc::report
