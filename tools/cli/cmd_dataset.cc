/// @file
/// `bifurc dataset SCENARIO_OR_SUITE --out DIR [--seeds A..B] [--set KEY=VALUE]... [--every N]
/// [--split auto|train|val|test] [--val-fraction F] [--test-fraction F] [--split-seed N]`:
/// labelled segmentation data sets from the simulation (docs/segmentation.md, "Data sets";
/// the library: tools/studies/dataset.h).

#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/studies/dataset.h"

namespace bifurc::cli {

void AddDatasetCommand(CLI::App* app) {
  auto o = std::make_shared<DatasetOptions>();
  CLI::App* cmd = app->add_subcommand(
      "dataset",
      "Write a labelled segmentation data set: the B-mode frames, binary vessel masks and\n"
      "per-vessel label masks of every anatomy of a suite (scenarios x seeds) or of one\n"
      "scenario over --seeds, with manifest.csv (file, anatomy, preset, seed, frame, split).\n"
      "Splits are by anatomy, never by frame, reproducible from --split-seed.");
  AddInputArgument(cmd, "input", &o->input, "scenario or suite YAML file");
  AddOutOption(cmd, &o->out);
  cmd->add_option("--seeds", o->seeds, "a scenario's seeds: N, A..B or [N, M]; default 1 (a suite lists its own)");
  AddSetOption(cmd, &o->overrides, "override a key in every run: --set ultrasound.dynamic_range_db=50");
  cmd->add_option("--every", o->every, "keep every N-th frame of each scan (default 1: all)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--split", o->split, "auto (by the fractions) | train | val | test (every anatomy in one split)");
  cmd->add_option("--val-fraction", o->val_fraction, "fraction of anatomies in val (auto; default 0.2)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--test-fraction", o->test_fraction, "fraction of anatomies in test (auto; default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--split-seed", o->split_seed, "seed of the split assignment (default 1)");
  AddJobsOption(cmd, &o->jobs, "frame-rendering threads (default: all cores; bytes do not depend on it)");
  cmd->add_option("--layout", o->layouts,
                  "also these layouts beside manifest.csv: nnunet (nnunet/Dataset501_BifurcVessels: imagesTr,\n"
                  "labelsTr, imagesTs, dataset.json, splits_final.json) | monai (monai_datalist.json);\n"
                  "comma-separated (docs/segmentation.md)")
      ->delimiter(',');
  AddQuietFlag(cmd, &o->quiet);
  cmd->callback([o]() { WriteDataset(*o); });
}

}  // namespace bifurc::cli
