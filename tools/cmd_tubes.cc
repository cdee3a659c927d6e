/// @file
/// `bifurc tubes --scene y --out DIR`: writes an analytic tube sweep (exact masks of known
/// centrelines) as a recorded sweep, with its closed-form ground truth.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pipeline/core/check.h"
#include "sim/analytic_tubes.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

namespace bifurc::cli {

namespace {
struct TubesOptions {
  std::string scene = "y";
  std::string out;
  int frames = 120;
  double half_angle_deg = 30;
  double depth_mm = 20;
};

void RunTubes(const TubesOptions& o) {
  YSpec y;
  y.depth_mm = o.depth_mm;
  y.half_angle_deg = o.half_angle_deg;
  std::vector<Tube> tubes;
  nlohmann::json truth;
  truth["scene"] = o.scene;
  auto mm = [](const Eigen::Vector3d& p) {
    return nlohmann::json{p.x() * 1e3, p.y() * 1e3, p.z() * 1e3};
  };
  if (o.scene == "y" || o.scene == "y_vein") {
    tubes = MakeY(y, 1, 2);
    const YGeometry g = YGroundTruth(y);
    truth["bifurcations"] = {{{"junction_mm", mm(g.junction_W)}, {"carina_mm", mm(g.carina_W)}}};
    if (o.scene == "y_vein") tubes.push_back(MakeStraightTube(-14, 31, 5, 3.5, -20, 200, 3));
  } else if (o.scene == "parallel") {
    tubes = {MakeStraightTube(-6, 20, 3, 3, -20, 200, 1), MakeStraightTube(6, 22, 3, 3, -20, 200, 2)};
    truth["bifurcations"] = nlohmann::json::array();
  } else {
    throw InputError("--scene " + o.scene + ": must be one of y | y_vein | parallel");
  }
  AnalyticSweepSpec spec;
  spec.frames = o.frames;
  PrepareOutputDir(o.out);
  const AnalyticSweep s = MakeAnalyticSweep(tubes, spec);
  WriteAnalyticSweep(o.out, s);
  WriteFileAtomic((std::filesystem::path(o.out) / "ground_truth.json").string(),
                  truth.dump(2) + "\n");
  std::cout << "bifurc tubes: wrote " << s.sweep.frames.size() << "-frame '" << o.scene
            << "' sweep to " << o.out << "\n";
}
}  // namespace

void AddTubesCommand(CLI::App* app) {
  auto o = std::make_shared<TubesOptions>();
  CLI::App* cmd = app->add_subcommand(
      "tubes",
      "Write an analytic tube sweep: exact masks of known straight centrelines imaged by a\n"
      "straight 0.05 m/s, 30 fps sweep (256x256, 38 x 50 mm), with ground_truth.json.");
  cmd->add_option("--scene", o->scene, "y | y_vein | parallel")
      ->check(CLI::IsMember({"y", "y_vein", "parallel"}));
  cmd->add_option("--frames", o->frames, "number of frames")->check(CLI::Range(2, 100000));
  cmd->add_option("--half-angle-deg", o->half_angle_deg, "Y: each child's angle to the parent")
      ->check(CLI::Range(1.0, 80.0));
  cmd->add_option("--depth-mm", o->depth_mm, "vessel depth below the skin")
      ->check(CLI::Range(5.0, 45.0));
  AddOutOption(cmd, &o->out);
  cmd->callback([o]() { RunTubes(*o); });
}

}  // namespace bifurc::cli
