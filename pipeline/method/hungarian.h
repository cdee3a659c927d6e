#pragma once
/// @file
/// Minimum-cost assignment on a rectangular cost matrix (Kuhn 1955; shortest augmenting path
/// form, O(n^2 m)). Used by tracking to assign detections to tracks (paper "Vessel Tracking").

#include <Eigen/Core>
#include <vector>

namespace bifurc {

/// Assigns each row to a distinct column (or each column to a distinct row when there are
/// more rows than columns) minimising the total cost; exactly min(rows, cols) pairs.
/// Returns, per row, its column or -1. Costs must be finite.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost);

}  // namespace bifurc
