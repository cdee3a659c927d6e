#pragma once
/// @file
/// The bridge from a phantom's ground truth (phantoms/, frame L) to the scored truth
/// (pipeline/truth.h, frame W) and to ground_truth.json: one place for every command that
/// writes or scores truth (phantom, export, run, suite).

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "pipeline/truth.h"

namespace bifurc {

/// The scored truth in W, given the leg pose X_WL (identity when W = L).
SweepTruth ToSweepTruth(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL);

/// The labels of a phantom's masks: per structure id, name, kind, material, tree, vessel kind.
nlohmann::json PhantomLabelsJson(const Phantom& phantom);

/// ground_truth.json: the scored truth in W (pipeline/truth.h's form, readable by
/// ReadTruth) plus what the phantom knows besides: per bifurcation its parent, branches and
/// carina offset; the labels of the masks (PhantomLabelsJson); X_WL.
nlohmann::json GroundTruthJson(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL,
                               const nlohmann::json& labels);

}  // namespace bifurc
