/// @file
/// `bifurc phantom SCENARIO.yaml [--set KEY=VALUE]... --out DIR`: draws the scenario's femoral
/// anatomy (phantom section, seed), meshes every vessel tree over the y_L range the scan section
/// can image (ScanMeshExtent, tools/runner/scenario.h) and writes, into DIR:
/// `<tree>.stl` and `<tree>.ply` (binary, millimetres in frame L, for 3D Slicer / MeshLab),
/// `ground_truth.json` (junctions, carinas, insertion range, structure ids; millimetres),
/// `phantom_parameters.yaml` (the drawn values), `scenario.resolved.yaml`, and last
/// `result.json` (the completion marker).

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "tools/runner/anatomy_cache.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/scenario.h"

namespace bifurc::cli {

namespace {
struct PhantomOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet = false;
};

using internal::PointMmJson;

void RunPhantom(const PhantomOptions& o) {
  // First: a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const Scenario s = LoadScenario(o.scenario, o.overrides);
  // Only what the scan can image is meshed (ScanMeshExtent); from the anatomy cache when it
  // holds it (tools/runner/anatomy_cache.h).
  const MeshedAnatomy anatomy = LoadOrBuildAnatomy(s, AnatomyCacheSettings::FromEnvironment());
  const DrawnScene& drawn = anatomy.drawn;
  const MeshExtent& extent = anatomy.extent;
  const GroundTruth& gt = anatomy.truth_L;
  const Phantom& phantom = *anatomy.phantom;
  const std::filesystem::path dir(o.out);

  nlohmann::json truth = PhantomGroundTruthJson(s, drawn, phantom, gt, extent);

  // Meshes, in millimetres.
  for (int i = 0; i < phantom.num_trees(); ++i) {
    const std::string name = drawn.scene.trees[i].name;
    const TriangleMesh& mesh = phantom.tree_mesh(i);
    const std::string header = "bifurc phantom " + name + " (mm, frame L)";
    WriteFileAtomic((dir / (name + ".stl")).string(), BinaryStl(mesh, header, 1e3));
    WriteFileAtomic((dir / (name + ".ply")).string(), BinaryPly(mesh, header, 1e3));
    nlohmann::json entry = MeshSummaryJson(phantom, drawn, i);
    entry["stl"] = name + ".stl";
    entry["ply"] = name + ".ply";
    truth["meshes"].push_back(entry);
  }
  WriteFileAtomic((dir / "ground_truth.json").string(), truth.dump(2) + "\n");
  WriteFileAtomic((dir / "phantom_parameters.yaml").string(),
                  EmitYaml(YamlWriter::Write(drawn.parameters)) + "\n");
  WriteFileAtomic((dir / "scenario.resolved.yaml").string(), ScenarioToYaml(s));
  WriteFileAtomic((dir / "result.json").string(),
                  nlohmann::json{{"command", "phantom"}, {"ok", true}}.dump(2) + "\n");
  if (!o.quiet)
    std::cout << "bifurc phantom: wrote " << phantom.num_trees() << " vessel trees and "
            << "ground_truth.json to " << o.out << "\n";
}
}  // namespace

void AddPhantomCommand(CLI::App* app) {
  auto o = std::make_shared<PhantomOptions>();
  CLI::App* cmd = app->add_subcommand(
      "phantom",
      "Draw the scenario's femoral anatomy and write each vessel tree, over the y_L range the\n"
      "scan can image, as binary STL and PLY (mm, frame L) plus ground_truth.json (junctions,\n"
      "carinas, insertion range).");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file");
  AddSetOption(cmd, &o->overrides, "override a dotted key: --set phantom.preset=pig");
  AddOutOption(cmd, &o->out);
  AddQuietFlag(cmd, &o->quiet);
  cmd->callback([o]() { RunPhantom(*o); });
}

}  // namespace bifurc::cli
