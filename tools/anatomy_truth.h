#pragma once
/// @file
/// The bridge from a phantom's ground truth (phantoms/, frame L) to the scored truth
/// (pipeline/scoring/truth.h, frame W) and to ground_truth.json: one place for every command that
/// writes or scores truth (phantom, export, run, suite).

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "phantoms/ground_truth.h"
#include "phantoms/phantom_config.h"
#include "phantoms/phantom.h"
#include "pipeline/scoring/scoring.h"
#include "pipeline/scoring/truth.h"
#include "phantoms/femoral_scene.h"
#include "tools/scenario.h"

namespace bifurc {

/// What clips the insertion range of an anatomy: `scoring.insertion_clip`, with `auto` resolved
/// by the anatomy kind (human: the inguinal ligament; pig and phantom: the part of the parent
/// artery the sweep imaged; docs/scoring.md).
InsertionClip ResolveInsertionClip(InsertionClipChoice choice, PhantomPreset preset);

/// The scored truth in W, given the leg pose X_WL (identity when W = L). The phantom's ranges
/// end at the parent vessel's end; `clip` = kLigament also ends them at the inguinal ligament
/// (y_L = kInguinalLigamentY_L); kScanned is recorded and applied when scoring, against the
/// sweep (ClipRangeToSweep).
SweepTruth ToSweepTruth(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL, InsertionClip clip);

/// The labels of a phantom's masks: per structure id, name, kind, material, tree, vessel kind.
nlohmann::json PhantomLabelsJson(const Phantom& phantom);

/// ground_truth.json: the scored truth in W (pipeline/scoring/truth.h's form, readable by
/// ReadTruth) plus what the phantom knows besides: per bifurcation its parent, branches and
/// carina offset; the labels of the masks (PhantomLabelsJson); X_WL.
nlohmann::json GroundTruthJson(const GroundTruth& truth_L, const Eigen::Isometry3d& X_WL,
                               const nlohmann::json& labels, InsertionClip clip);

/// ground_truth.json of `bifurc phantom` (docs/phantoms.md), without its `meshes` list (the
/// files the command writes): GroundTruthJson in L = W plus the seed, preset, draw attempts, the
/// scanned and meshed y_L ranges, the tissue layers and the spheres (bones, plaques).
nlohmann::json PhantomGroundTruthJson(const Scenario& scenario, const DrawnScene& drawn, const Phantom& phantom,
                                      const GroundTruth& truth_L, const MeshExtent& extent);

/// One entry of ground_truth.json's `meshes` list: tree `i`'s name, vertex and face counts and
/// its mesh check (closed, manifold, self-intersecting, components, volume in mm^3).
nlohmann::json MeshSummaryJson(const Phantom& phantom, const DrawnScene& drawn, int i);

}  // namespace bifurc
