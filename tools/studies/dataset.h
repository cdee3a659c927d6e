#pragma once
/// @file
/// Labelled segmentation data sets from the simulation (`bifurc dataset`, docs/segmentation.md,
/// "Data sets"). The runs are a suite's (scenarios x seeds, suite.h) or one scenario's over
/// `seeds`. Each distinct anatomy is simulated through the runner up to the frames (RunScenario
/// with RunUntil::kFrames) and written as
///
///   images/ID/NNNNN.png   8-bit B-mode on the segmentation grid
///   masks/ID/NNNNN.png    8-bit binary vessel mask (255 vessel) for segmentation.classes
///   labels/ID/NNNNN.png   16-bit per-vessel label ids (anatomies.json names them)
///
/// with manifest.csv (one row per frame: image, mask, labels, anatomy, scenario, preset, seed,
/// frame, time_s, split, vessel_fraction), anatomies.json (per anatomy: split, stage keys,
/// vessel ids and names, the resolved scenario in scenarios/ID.yaml), the nnU-Net and MONAI
/// layouts on request and, last, result.json. Splits are by anatomy, never by frame: every
/// frame of one anatomy (one phantom + seed) is in one split, chosen from a hash of the anatomy
/// key and `split_seed` (reproducible, and the same anatomy keeps its split when other
/// anatomies are added).

#include <cstdint>
#include <string>
#include <vector>

namespace bifurc {

struct DatasetOptions {
  std::string input;                       ///< a scenario or a suite file
  std::string out;                         ///< the data set's folder
  std::vector<std::string> overrides;      ///< --set, applied to every run
  std::string seeds;                       ///< a scenario's seeds: N, A..B or [N, M]; empty = 1
  int every = 1;                           ///< keep every N-th frame of each scan
  std::string split = "auto";              ///< auto | train | val | test
  double val_fraction = 0.2;
  double test_fraction = 0.0;
  uint64_t split_seed = 1;
  int jobs = 0;                            ///< frame-rendering threads (0: all cores)
  bool quiet = false;                      ///< no progress and no summary
  std::vector<std::string> layouts;        ///< beside the manifest: nnunet, monai
};

/// Writes the data set (result.json last). Bad options, a bad suite or scenario are InputErrors
/// naming the option or file, thrown before any anatomy is simulated.
void WriteDataset(const DatasetOptions& options);

}  // namespace bifurc
