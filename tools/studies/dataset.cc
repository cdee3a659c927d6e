#include "tools/studies/dataset.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/formats/dataset_layouts.h"
#include "tools/runner/image_files.h"
#include "tools/runner/progress.h"
#include "tools/runner/runner.h"
#include "tools/studies/suite.h"

namespace bifurc {

namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

// True when the YAML file is a suite (a top-level `runs:`); a file that does not parse is
// left to the scenario loader, whose message names the line.
bool InputIsSuite(const std::string& path) {
  try {
    const YAML::Node n = YAML::LoadFile(path);
    return n.IsMap() && n["runs"].IsDefined();
  } catch (const std::exception&) {
    return false;
  }
}

struct DatasetAnatomy {
  std::string id;     // LABEL-seedN
  std::string label;  // the run's label
  SuiteRun run;
  Scenario scenario;
  StageKeys keys;
  std::string split;
};

std::string DatasetFrameName(int k) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%05d.png", k);
  return buf;
}

// The split of each anatomy. Anatomies (grouped by anatomy key: the same phantom and seed with
// other image settings stays in one split) are ordered by a hash of the split seed and the
// key; the first round(n * test) go to test, the next round(n * val) to val, the rest to train.
void AssignDatasetSplits(std::vector<DatasetAnatomy>* anatomies, const DatasetOptions& o) {
  if (o.split != "auto") {
    for (DatasetAnatomy& a : *anatomies) a.split = o.split;
    return;
  }
  std::map<uint64_t, std::vector<DatasetAnatomy*>> groups;
  for (DatasetAnatomy& a : *anatomies) groups[a.keys[Stage::kAnatomy]].push_back(&a);
  std::vector<std::pair<uint64_t, uint64_t>> order;  // (hash, anatomy key)
  for (const auto& [key, members] : groups)
    order.push_back({HashText(std::to_string(o.split_seed) + "|" + std::to_string(key)), key});
  std::sort(order.begin(), order.end());
  const int n = static_cast<int>(order.size());
  int n_test = static_cast<int>(std::lround(n * o.test_fraction));
  int n_val = static_cast<int>(std::lround(n * o.val_fraction));
  if (o.test_fraction > 0 && n_test == 0 && n >= 3) n_test = 1;
  if (o.val_fraction > 0 && n_val == 0 && n >= 2) n_val = 1;
  while (n_test + n_val > std::max(0, n - 1) && (n_test > 0 || n_val > 0)) {
    if (n_test >= n_val && n_test > 0) --n_test;
    else --n_val;
  }
  for (int i = 0; i < n; ++i) {
    const char* split = i < n_test ? "test" : i < n_test + n_val ? "val" : "train";
    for (DatasetAnatomy* a : groups[order[i].second]) a->split = split;
  }
}

// Which layouts beside the manifest; every option checked before anything is simulated.
struct DatasetLayouts {
  bool nnunet = false, monai = false;
};

DatasetLayouts CheckDatasetOptions(const DatasetOptions& o) {
  DatasetLayouts layouts;
  if (o.split != "auto" && o.split != "train" && o.split != "val" && o.split != "test")
    throw InputError("--split " + o.split + ": must be auto | train | val | test");
  for (const std::string& l : o.layouts) {
    if (l == "nnunet") layouts.nnunet = true;
    else if (l == "monai") layouts.monai = true;
    else if (l != "manifest") throw InputError("--layout " + l + ": must be a list of manifest | nnunet | monai");
  }
  if (o.val_fraction + o.test_fraction >= 1)
    throw InputError("--val-fraction " + ValidationError::ToText(o.val_fraction) + " + --test-fraction " +
                     ValidationError::ToText(o.test_fraction) + ": must leave a train split (sum below 1)");
  return layouts;
}

// The runs: a suite's, or one scenario over --seeds.
Suite DatasetRuns(const DatasetOptions& o) {
  Suite suite;
  if (InputIsSuite(o.input)) {
    if (!o.seeds.empty())
      throw InputError("--seeds " + o.seeds + ": " + o.input + " is a suite, which lists its own seeds");
    suite = LoadSuite(o.input, o.overrides);
  } else {
    if (const FileProblem p = CheckRegularFile(o.input))
      throw InputError(o.input + ": " + (p.missing ? std::string("cannot open file") : p.reason));
    const std::string seeds = o.seeds.empty() ? std::string("1") : o.seeds;
    if (seeds.find_first_not_of("0123456789., []") != std::string::npos)
      throw InputError("--seeds " + seeds + ": must be N, A..B or [N, M, ...]");
    const std::string text = "name: dataset\nruns:\n  - {scenario: " + json(fs::absolute(o.input).string()).dump() +
                             ", seeds: " + seeds + ", label: " +
                             json(fs::path(o.input).stem().string()).dump() + "}\n";
    try {
      suite = ParseSuite(text, "--seeds", ".", o.overrides);
    } catch (const InputError& e) {
      std::string m = e.what();
      // "--seeds:L:C: runs[0].seeds: ..." -> "--seeds A..B: ..."
      const size_t colon = m.find(".seeds: ");
      throw InputError("--seeds " + seeds + ": " + (colon == std::string::npos ? m : m.substr(colon + 8)));
    }
  }
  return suite;
}

// Every scenario loaded first (every bad key fails before any work), each distinct set of
// frames kept once; the duplicates in `skipped`.
std::vector<DatasetAnatomy> DatasetAnatomies(const Suite& suite, std::vector<std::string>* skipped) {
  std::vector<DatasetAnatomy> anatomies;
  std::map<uint64_t, std::string> seen;  // frames key -> anatomy id
  for (const SuiteRun& run : suite.runs) {
    DatasetAnatomy a;
    a.run = run;
    a.label = run.label;
    a.id = run.label + "-seed" + std::to_string(run.seed);
    try {
      a.scenario = LoadScenario(run.scenario_file, run.overrides);
      ValidateForRun(a.scenario);
    } catch (const InputError& e) {
      throw InputError("run " + run.id + " (" + run.scenario_file + "): " + e.what());
    }
    a.keys = KeysOf(a.scenario);
    if (seen.count(a.keys[Stage::kFrames])) {
      skipped->push_back(run.id + " = " + seen[a.keys[Stage::kFrames]]);
      continue;
    }
    seen[a.keys[Stage::kFrames]] = a.id;
    anatomies.push_back(std::move(a));
  }
  return anatomies;
}

// What the anatomies add to the data set's index files, as they are written.
struct DatasetIndex {
  std::ostringstream manifest;
  json anatomies = json::array();
  std::map<std::string, int> frames_per_split, anatomies_per_split;
  std::vector<formats::DatasetFrame> layout_frames;  // --layout nnunet / monai
};

// Simulates anatomy `index` of `count` up to its frames and writes them into `out`.
void WriteDatasetAnatomy(const DatasetOptions& o, const DatasetAnatomy& a, const std::string& scenario_name,
                         bool nnunet, int index, size_t count, DatasetIndex* x) {
  const fs::path out(o.out);
  const std::string nnunet_root = (out / formats::kNnUnetDataset).string();
  std::error_code ec;
  RunOptions ro;
  ro.jobs = o.jobs;
  ro.until = RunUntil::kFrames;
  // The anatomy's frames on a terminal: "bifurc dataset: anatomy 3/50 frames 40/72, ..."
  auto progress = std::make_shared<StageProgress>(
      "bifurc dataset: anatomy " + std::to_string(index) + "/" + std::to_string(count),
      Progress::Wanted(o.quiet));
  ro.on_progress = [progress](const std::string& stage, size_t done, size_t n) {
    progress->Report(stage, done, n);
  };
  RunResult r;
  try {
    r = RunScenario(a.scenario, ro);
  } catch (const InputError& e) {
    progress->Finish();
    throw InputError("run " + a.run.id + " (" + a.run.scenario_file + "): " + e.what());
  }
  progress->Finish();
  for (const char* sub : {"images", "masks", "labels"}) fs::create_directories(out / sub / a.id, ec);
  if (ec) throw InputError((out / "labels" / a.id).string() + ": cannot create directory: " + ec.message());
  const std::string preset(EnumName(a.scenario.phantom.preset));
  int written = 0;
  for (size_t k = 0; k < r.frames->bmode.size(); k += o.every) {
    const SweepFrame& row = r.poses->sweep.frames[k];
    const std::string name = a.id + "/" + DatasetFrameName(row.frame);
    const cv::Mat mask = ExactVesselMask(r.frames->labels[k], a.scenario.segmentation.classes, r.frames->artery_ids);
    WritePng8((out / "images" / name).string(), r.frames->bmode[k]);
    WritePng8((out / "masks" / name).string(), mask);
    WritePng16((out / "labels" / name).string(), r.frames->labels[k]);
    x->manifest << "images/" << name << ",masks/" << name << ",labels/" << name << "," << CsvCell(a.id) << ","
             << CsvCell(scenario_name) << "," << preset << "," << a.scenario.seed << "," << row.frame << ","
             << row.time_s << "," << a.split << "," << double(cv::countNonZero(mask)) / double(mask.total())
             << "\n";
    const formats::DatasetFrame frame{a.id, row.frame, a.split, "images/" + name, "masks/" + name};
    if (nnunet) formats::WriteNnUnetFrame(nnunet_root, frame, r.frames->bmode[k], mask);
    x->layout_frames.push_back(frame);
    ++written;
  }
  WriteFileAtomic((out / "scenarios" / (a.id + ".yaml")).string(), ScenarioToYaml(a.scenario));
  json vessels = json::array();  // the label ids that are vessels (what labels/ holds)
  for (const json& l : r.frames->label_info)
    if (l.value("in_masks", false)) vessels.push_back(l);
  const std::string key = HashHex(a.keys[Stage::kAnatomy]);
  const std::string fkey = HashHex(a.keys[Stage::kFrames]);
  x->anatomies.push_back({{"id", a.id},
                       {"split", a.split},
                       {"run", a.run.id},
                       {"scenario_file", scenario_name},
                       {"overrides", a.run.overrides},
                       {"resolved_scenario", "scenarios/" + a.id + ".yaml"},
                       {"preset", preset},
                       {"seed", a.scenario.seed},
                       {"classes", EnumName(a.scenario.segmentation.classes)},
                       {"frames", written},
                       {"frames_in_scan", r.frames->bmode.size()},
                       {"anatomy_key", key},
                       {"frames_key", fkey},
                       {"vessels", vessels}});
  x->frames_per_split[a.split] += written;
  x->anatomies_per_split[a.split] += 1;
  if (!o.quiet)
    std::cerr << "bifurc dataset: [" << index << "/" << count << "] " << a.id << " (" << preset
              << ", " << a.split << "): " << written << " frames, " << std::fixed << std::setprecision(1)
              << r.total_seconds << " s\n";
}

}  // namespace

void WriteDataset(const DatasetOptions& o) {
  // A stale result.json goes first: a failure below leaves no result behind.
  PrepareOutputDir(o.out);
  const DatasetLayouts layouts = CheckDatasetOptions(o);
  const bool nnunet = layouts.nnunet, monai = layouts.monai;
  const Suite suite = DatasetRuns(o);
  std::vector<std::string> skipped;
  std::vector<DatasetAnatomy> anatomies = DatasetAnatomies(suite, &skipped);
  AssignDatasetSplits(&anatomies, o);

  const fs::path out(o.out);
  std::error_code ec;
  for (const char* sub : {"images", "masks", "labels", "scenarios"}) fs::create_directories(out / sub, ec);
  DatasetIndex index;
  index.manifest << "image,mask,labels,anatomy,scenario,preset,seed,frame,time_s,split,vessel_fraction\n";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string nnunet_root = (out / formats::kNnUnetDataset).string();
  // The scenario as the user named it (a suite's entries: resolved against the suite file).
  const bool from_suite = InputIsSuite(o.input);
  for (size_t i = 0; i < anatomies.size(); ++i)
    WriteDatasetAnatomy(o, anatomies[i], from_suite ? anatomies[i].run.scenario_file : o.input, nnunet,
                        static_cast<int>(i + 1), anatomies.size(), &index);
  WriteFileAtomic((out / "manifest.csv").string(), index.manifest.str());
  WriteFileAtomic((out / "anatomies.json").string(), index.anatomies.dump(2) + "\n");
  const std::string classes = anatomies.empty() ? "vessels" : EnumName(anatomies[0].scenario.segmentation.classes);
  if (nnunet) {
    fs::create_directories(nnunet_root, ec);
    WriteFileAtomic(nnunet_root + "/dataset.json", formats::NnUnetDatasetJson(index.layout_frames, classes).dump(2) + "\n");
    WriteFileAtomic(nnunet_root + "/splits_final.json", formats::NnUnetSplitsJson(index.layout_frames).dump(2) + "\n");
  }
  if (monai)
    WriteFileAtomic((out / "monai_datalist.json").string(),
                    formats::MonaiDatalistJson(index.layout_frames, classes).dump(2) + "\n");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json result{{"command", "dataset"},
              {"ok", true},
              {"bifurc_version", "0.1.0"},
              {"input", o.input},
              {"suite", suite.name},
              {"overrides", o.overrides},
              {"every", o.every},
              {"split", {{"mode", o.split},
                         {"val_fraction", o.val_fraction},
                         {"test_fraction", o.test_fraction},
                         {"split_seed", o.split_seed}}},
              {"anatomies", anatomies.size()},
              {"anatomies_per_split", index.anatomies_per_split},
              {"frames_per_split", index.frames_per_split},
              {"duplicates_skipped", skipped},
              {"layouts", o.layouts},
              {"seconds", seconds}};
  WriteFileAtomic((out / "result.json").string(), result.dump(2) + "\n");  // last
  if (!o.quiet) {
    std::cout << "bifurc dataset: " << anatomies.size() << " anatomies (";
    bool first = true;
    for (const auto& [split, n] : index.anatomies_per_split) {
      std::cout << (first ? "" : ", ") << split << " " << n << " / " << index.frames_per_split[split] << " frames";
      first = false;
    }
    std::cout << ") in " << o.out << " (manifest.csv)\n";
  }
}

}  // namespace bifurc
