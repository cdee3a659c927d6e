// The stage declarations (tools/runner/stage_keys.h) against what the stages do. For every key
// of `bifurc keys`, changed alone to another valid value in a small scenario:
//  - a stage whose key stayed the same is computed again from scratch with the changed
//    scenario (over the unchanged outputs of the stages it reads) and must give the same output,
//    byte for byte: no stage reads a key it does not declare, so a cached output is never stale;
//  - a stage whose key changed must be one that declares the key (or reads a stage that does):
//    no stage is recomputed for a key it does not read.
// Three small scenarios (a straight sweep with the degraded backend and compression typing, a
// robot sweep with faults and the classical backend, a tilted Doppler sweep with the learned
// backend and Doppler typing) cover the conditional reads; each section of keys is its own
// test case, so that ctest runs them side by side. A declaration removed from stage_keys.cc
// makes a case fail (StageKeysCheck.ADroppedDeclarationIsCaught shows it for several).
#include "tools/runner/stage_keys.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/yaml_archive.h"
#include "pipeline/scoring/truth.h"
#include "tests/test_size.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/runner/runner.h"
#include "tools/runner/scan_file.h"
#include "tools/runner/stage_make.h"

namespace bifurc {
namespace {

// ---- Digests of the stages' outputs: everything a later stage or a result reads of them ------

void Add(std::string* d, const cv::Mat& m) {
  *d += std::to_string(m.rows) + "x" + std::to_string(m.cols) + ":" + std::to_string(m.type()) + ":";
  if (m.empty()) return;
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  d->append(reinterpret_cast<const char*>(c.data), c.total() * c.elemSize());
}
void Add(std::string* d, const std::vector<cv::Mat>& v) {
  *d += "[" + std::to_string(v.size()) + "]";
  for (const cv::Mat& m : v) Add(d, m);
}
template <typename T>
void AddPod(std::string* d, const T& v) {
  d->append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void Add(std::string* d, const Eigen::Isometry3d& X) {
  for (int i = 0; i < 16; ++i) AddPod(d, X.matrix().data()[i]);
}

std::string Digest(const AnatomyStage& a) {
  std::string d;
  for (int i = 0; i < a.phantom->num_trees(); ++i) {
    const TriangleMesh& m = a.phantom->tree_mesh(i);
    for (const Eigen::Vector3d& v : m.vertices) d.append(reinterpret_cast<const char*>(v.data()), 24);
    for (const auto& f : m.faces) d.append(reinterpret_cast<const char*>(f.data()), 12);
    for (int id : a.phantom->face_vessel_ids(i)) AddPod(&d, id);
  }
  d += PhantomLabelsJson(*a.phantom).dump() + TruthToJson(a.truth_L).dump();
  for (int id : a.artery_ids) AddPod(&d, id);
  AddPod(&d, a.acoustic->wall_m());
  return HashHex(HashText(d));
}

std::string Digest(const PoseStage& p) {
  std::string d = EmitYaml(YamlWriter::Write(p.sweep.header)) + FramesCsvText(p.sweep.frames);
  for (const auto& X : p.X_LI) Add(&d, X);
  for (const auto& X : p.X_WI) Add(&d, X);
  for (double f : p.contact_force_n) AddPod(&d, f);
  d += FramesCsvText(p.leg_rows);
  Add(&d, p.X_WL);
  nlohmann::json stats = p.scan_stats;  // without the scan's wall time
  if (stats.is_object()) {
    stats.erase("wall_time_s");
    stats.erase("real_time_factor");
  }
  d += stats.dump();
  return HashHex(HashText(d));
}

std::string Digest(const FrameStage& f) {
  std::string d;
  Add(&d, f.bmode);
  Add(&d, f.labels);
  Add(&d, f.envelope);
  Add(&d, f.native);
  Add(&d, f.doppler);
  d += TruthToJson(f.truth_L).dump() + f.label_info.dump();
  for (int id : f.artery_ids) AddPod(&d, id);
  return HashHex(HashText(d));
}

std::string Digest(const SegmentationStage& s) {
  std::string d;
  Add(&d, s.output.masks);
  AddPod(&d, s.output.degraded_strength);
  for (double v : s.quality.iou) AddPod(&d, v);
  for (double v : s.quality.dice) AddPod(&d, v);
  return HashHex(HashText(d));
}

// Erosion caps a tree can be asked about (the alternatives tried are within a few of a value).
const std::vector<int>& Caps() {
  static const std::vector<int> k = [] {
    std::vector<int> c;
    for (int i = 0; i <= 140; ++i) c.push_back(i);
    for (int i : {5000, 5001, 9999, 10000}) c.push_back(i);
    return c;
  }();
  return k;
}

std::string Digest(const ErosionStage& e) {
  std::string d;
  for (const ErosionTree& t : e.trees) {
    AddPod(&d, t.exact());
    AddPod(&d, t.segments_before());
    for (const ErosionTree::Node& n : t.nodes())
      for (int v : {n.level, n.hi, static_cast<int>(n.capped), n.levels_begin, n.children_begin, n.children_end,
                    n.segment, n.seed})
        AddPod(&d, v);
    for (const ErosionTree::Level& l : t.levels()) {
      AddPod(&d, l.mec.u_px);
      AddPod(&d, l.mec.v_px);
      AddPod(&d, l.mec.radius_px);
      AddPod(&d, l.label);
    }
    // A tree without the hierarchy keeps its mask and the erosion keys it was built for.
    Add(&d, t.mask());
    for (ErosionRule rule : {ErosionRule::kErode, ErosionRule::kBoxThreshold})
      for (ErosionStop stop : {ErosionStop::kPerSegment, ErosionStop::kGlobal})
        for (int cap : Caps()) {
          PipelineConfig c;
          c.erosion_rule = rule;
          c.erosion_stop = stop;
          c.max_erosion_iterations = cap;
          if (t.BuiltFor(c)) d += std::to_string(static_cast<int>(rule)) + std::to_string(static_cast<int>(stop)) +
                                  "/" + std::to_string(cap) + ";";
        }
  }
  return HashHex(HashText(d));
}

std::string Digest(const DetectionStage& s) {
  std::string d;
  for (const FrameDetections& f : s.detections) {
    AddPod(&d, f.segments_before_erosion);
    AddPod(&d, f.dropped_as_noise);
    for (const Detection& x : f.detections) {
      for (double v : {x.u_px, x.v_px, x.radius_px}) AddPod(&d, v);
      for (int v : {x.label, x.erosion_iterations, static_cast<int>(x.converged)}) AddPod(&d, v);
    }
  }
  return HashHex(HashText(d));
}

// ---- A scenario's stages, computed with the stage functions themselves ------------------------

struct Outputs {
  std::shared_ptr<const AnatomyStage> anatomy;
  std::shared_ptr<const PoseStage> poses;
  std::shared_ptr<const FrameStage> frames;
  std::shared_ptr<const SegmentationStage> segmentation;
  std::shared_ptr<const ErosionStage> erosion;
  std::shared_ptr<const DetectionStage> detection;

  std::string DigestOf(Stage st) const {
    switch (st) {
      case Stage::kAnatomy: return Digest(*anatomy);
      case Stage::kPoses: return Digest(*poses);
      case Stage::kFrames: return Digest(*frames);
      case Stage::kSegmentation: return Digest(*segmentation);
      case Stage::kErosion: return Digest(*erosion);
      case Stage::kDetection: return Digest(*detection);
    }
    return "";
  }
};

// Computes the stages in `which` for `s`, over `base`'s outputs for the others (a stage in
// `which` reads only stages in `which` or outputs of `base` whose keys it shares).
Outputs Compute(const Scenario& s, const StageKeys& k, const std::set<Stage>& which, const Outputs& base) {
  Outputs o = base;
  RunOptions ro;
  ro.jobs = 1;
  if (which.count(Stage::kAnatomy)) o.anatomy = MakeAnatomy(s, k[Stage::kAnatomy], nullptr);
  if (which.count(Stage::kPoses)) o.poses = MakePoses(s, k[Stage::kPoses]);
  if (which.count(Stage::kFrames)) o.frames = MakeFrames(s, *o.anatomy, *o.poses, ro, k[Stage::kFrames]);
  if (which.count(Stage::kSegmentation))
    o.segmentation = MakeSegmentation(s, *o.poses, *o.frames, k[Stage::kSegmentation], ro);
  if (which.count(Stage::kErosion)) o.erosion = MakeErosion(s, *o.poses, *o.segmentation, k[Stage::kErosion]);
  if (which.count(Stage::kDetection)) o.detection = MakeDetection(s, *o.erosion, k[Stage::kDetection]);
  return o;
}

std::set<Stage> AllStages() {
  std::set<Stage> all;
  for (const StageDeclaration& d : StageDeclarations()) all.insert(d.stage);
  return all;
}

// The stages a change of `path` may recompute: those that may read it and every stage after them.
std::set<Stage> MayRecompute(const std::string& path) {
  std::set<Stage> out;
  for (Stage st : StagesThatMayRead(path)) out.insert(st);
  for (const StageDeclaration& d : StageDeclarations())
    for (Stage a : d.after)
      if (out.count(a)) out.insert(d.stage);
  return out;
}

// ---- Other valid values of a key --------------------------------------------------------------

std::string Num(double v, bool integer) {
  std::ostringstream os;
  os.precision(12);
  if (integer) os << static_cast<long long>(std::llround(v));
  else os << v;
  return os.str();
}

// Numbers near `v` inside `r`, other than `v`.
std::vector<std::string> NumberCandidates(double v, const Range& r, bool integer) {
  const double lo = std::isfinite(r.lo) ? r.lo : v - 10, hi = std::isfinite(r.hi) ? r.hi : v + 10;
  std::vector<double> c;
  if (integer) {
    c = {v + 1, v - 1, v + 2, std::round((lo + hi) / 2), lo, hi};
  } else {
    const double w = hi - lo;
    c = {v * 1.2, v * 0.8, v + 0.05 * w, v - 0.05 * w, v + 0.3 * w, (lo + hi) / 2, v + 1, v - 1};
    if (v == 0) c.insert(c.begin(), {0.1 * hi, 0.01 * hi, 0.5 * lo});
  }
  std::vector<std::string> out;
  for (double x : c) {
    if (!std::isfinite(x) || !r.Contains(x)) continue;
    const std::string t = Num(x, integer);
    if (std::stod(t) == v) continue;
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  }
  return out;
}

YAML::Node At(YAML::Node root, const std::string& path) {
  YAML::Node n = root;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) n = n[part];
  return n;
}

// Other values of a key, as YAML text; empty for strings and lists of structs (not tried: the
// reason is reported).
std::vector<std::string> Alternatives(const KeyDoc& row, const YAML::Node& current) {
  std::vector<std::string> out;
  if (row.type == "bool") {
    out.push_back(current.as<bool>() ? "false" : "true");
  } else if (row.type == "enum") {
    std::stringstream ss(row.allowed);
    std::string choice;
    while (std::getline(ss, choice, '|')) {
      choice.erase(0, choice.find_first_not_of(' '));
      choice.erase(choice.find_last_not_of(' ') + 1);
      if (choice != current.as<std::string>()) out.push_back(choice);
    }
  } else if (row.type == "number" || row.type == "integer") {
    out = NumberCandidates(current.as<double>(), row.range, row.integer);
  } else if (row.numeric && current.IsSequence()) {
    // A list of numbers: each of its first two elements moved in turn.
    std::vector<double> v;
    for (const auto& x : current) v.push_back(x.as<double>());
    if (v.empty()) v.push_back(row.range.IsBounded() ? (row.range.lo + row.range.hi) / 2 : 1);
    for (size_t i = 0; i < std::min<size_t>(2, v.size()); ++i)
      for (const std::string& c : NumberCandidates(v[i], row.range, false)) {
        std::string t = "[";
        for (size_t j = 0; j < v.size(); ++j) t += (j ? ", " : "") + (j == i ? c : Num(v[j], false));
        out.push_back(t + "]");
      }
  }
  return out;
}

// ---- The check ---------------------------------------------------------------------------------

struct Base {
  std::string name, file;
  std::vector<std::string> sets;
};

const std::vector<Base>& Bases() {
  static const std::vector<Base> k = {
      // Straight sweep, realism on, the degraded backend, compression typing on a modulated force.
      {"straight", "scenarios/default.yaml",
       {"scan.length_mm=10", "probe.num_scanlines=64", "probe.samples_per_line=128", "probe.image_width_px=64",
        "probe.image_height_px=64", "segmentation.backend=degraded", "segmentation.target_iou=0.8",
        "pipeline.vessel_typing=compression", "ultrasound.realism.compression.force_modulation_n=2"}},
      // The MuJoCo robot with faults, the classical backend.
      {"robot", "scenarios/robot.yaml",
       {"scan.length_mm=8", "probe.num_scanlines=64", "probe.samples_per_line=128", "probe.image_width_px=64",
        "probe.image_height_px=64", "segmentation.backend=classical", "scan.faults.pose_delay_ms=20",
        "scan.faults.calibration_rotation_deg=[1, 0, 0]", "scan.faults.encoder_noise_deg=0.01"}},
      // A tilted pig sweep with colour Doppler, the learned network (its 256 x 256 grid), Doppler typing.
      {"doppler", "scenarios/pig.yaml",
       {"scan.length_mm=8", "probe.samples_per_line=256", "scan.tilt_deg=15",
        "ultrasound.doppler.enabled=true", "segmentation.backend=learned", "pipeline.vessel_typing=doppler"}},
  };
  return k;
}

struct CheckResult {
  std::vector<std::string> failures;  ///< what went wrong, one line each
  int tested = 0;                     ///< keys changed to another accepted value
  int all_changed = 0;                ///< keys that changed every stage's key (nothing to recompute)
  int recomputed = 0;                 ///< stage recomputations the check made
  std::vector<std::string> untried;   ///< keys with no other value this scenario accepts
};

// One key changed alone to its first value the scenario accepts.
struct Change {
  std::string key, value;
  StageKeys keys;
};

class Checker {
 public:
  Checker(const Base& base, std::function<StageKeys(const Scenario&)> keys_of)
      : base_(base), keys_of_(std::move(keys_of)) {
    s0_ = LoadScenario(base.file, base.sets);
    k0_ = keys_of_(s0_);
    o0_ = Compute(s0_, k0_, AllStages(), Outputs{});
    for (Stage st : AllStages()) d0_[st] = o0_.DigestOf(st);
    resolved_ = YamlWriter::Write(s0_);
    // The resolved scenario reads back to the same keys.
    BIFURC_CHECK(keys_of_(ScenarioFromYaml(resolved_, base.name, {})) == k0_);
  }

  CheckResult Check(const std::vector<KeyDoc>& rows) {
    CheckResult r;
    // Each key alone: its first other value the scenario accepts, and which stage keys change.
    std::vector<Change> changes;
    for (const KeyDoc& row : rows) {
      bool tried = false;
      for (const std::string& value : Alternatives(row, At(YAML::Clone(resolved_), row.key))) {
        Scenario s1;
        if (!Accepts({{row.key, value}}, &s1)) continue;
        tried = true;
        changes.push_back({row.key, value, keys_of_(s1)});
        break;
      }
      if (!tried) r.untried.push_back(row.key + " (" + row.type + ")");
    }
    r.tested = static_cast<int>(changes.size());
    // A stage whose key changes must read the key.
    for (const Change& c : changes) {
      const std::set<Stage> allowed = MayRecompute(c.key);
      bool any_same = false;
      for (Stage st : AllStages()) {
        if (c.keys[st] == k0_[st]) any_same = true;
        else if (!allowed.count(st))
          r.failures.push_back(base_.name + ": " + c.key + "=" + c.value + " recomputes " + DeclarationOf(st).name +
                               ", which does not read it");
      }
      if (!any_same) ++r.all_changed;
    }
    // A stage whose key stays the same gives the same output: for each stage, the keys that
    // leave its key alone are changed together and the stage computed once over the base's
    // outputs of the stages it reads; a difference is narrowed down to the key by halves.
    for (Stage st : AllStages()) {
      std::vector<const Change*> group;
      for (const Change& c : changes)
        if (c.keys[st] == k0_[st]) group.push_back(&c);
      Verify(st, group, &r);
    }
    return r;
  }

 private:
  // The base with `sets` applied, if the scenario accepts it (loading and ValidateForRun).
  bool Accepts(const std::vector<std::pair<std::string, std::string>>& sets, Scenario* out) const {
    std::vector<std::string> overrides;
    for (const auto& [k, v] : sets) overrides.push_back(k + "=" + v);
    try {
      *out = ScenarioFromYaml(resolved_, base_.name, overrides);
      ValidateForRun(*out);
      return true;
    } catch (const InputError&) {
      return false;
    }
  }

  // The changes of `group` together: accepted by the scenario and leaving the stage's key as
  // it is, the stage is computed once and compared; otherwise (or when it differs) the group is
  // split in halves, down to the one key that changes the output.
  void Verify(Stage st, const std::vector<const Change*>& group, CheckResult* r) {
    if (group.empty()) return;
    std::vector<std::pair<std::string, std::string>> sets;
    for (const Change* c : group) sets.push_back({c->key, c->value});
    Scenario joint;
    const bool accepted = Accepts(sets, &joint) && keys_of_(joint)[st] == k0_[st];
    std::string digest, internal_error;
    bool failed_to_compute = !accepted;
    if (accepted) {
      try {
        ++r->recomputed;
        digest = Compute(joint, keys_of_(joint), {st}, o0_).DigestOf(st);
      } catch (const InputError&) {
        failed_to_compute = true;  // e.g. an anatomy the values make impossible together
      } catch (const std::exception& e) {
        internal_error = e.what();  // the stage refused the outputs it was given: stale, too
      }
    }
    if (!failed_to_compute && internal_error.empty() && digest == d0_[st]) return;
    if (group.size() > 1) {
      const size_t half = group.size() / 2;
      Verify(st, {group.begin(), group.begin() + half}, r);
      Verify(st, {group.begin() + half, group.end()}, r);
      return;
    }
    const std::string what = group[0]->key + "=" + group[0]->value;
    if (!internal_error.empty())
      r->failures.push_back(base_.name + ": " + what + " makes " + DeclarationOf(st).name +
                            " fail over the outputs of the stages it reads, whose keys did not change: " +
                            internal_error + " (a read missing from a declaration)");
    else if (!failed_to_compute)
      r->failures.push_back(base_.name + ": " + what + " changes the output of " + DeclarationOf(st).name +
                            " but not its key (a read missing from its declaration)");
  }

  const Base& base_;
  std::function<StageKeys(const Scenario&)> keys_of_;
  Scenario s0_;
  StageKeys k0_;
  Outputs o0_;
  std::map<Stage, std::string> d0_;
  YAML::Node resolved_;
};

const Base& BaseNamed(const std::string& name) {
  for (const Base& b : Bases())
    if (b.name == name) return b;
  BIFURC_CHECK_MSG(false, "no base " << name);
}

class StageKeysEveryKey : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { ::setenv("BIFURC_CACHE", "off", 1); }  // every anatomy meshed afresh
};

TEST_P(StageKeysEveryKey, AStageWhoseKeyStaysTheSameGivesTheSameOutput) {
  const std::vector<KeyDoc> rows = KeyDocWriter::List(Scenario{}, "");
  Checker checker(BaseNamed(GetParam()), [](const Scenario& s) { return KeysOf(s); });
  const CheckResult r = checker.Check(rows);
  for (const std::string& f : r.failures) ADD_FAILURE() << f;
  std::cout << GetParam() << ": " << rows.size() << " keys, " << r.tested << " changed and checked (" << r.all_changed
            << " change every stage's key), " << r.recomputed << " stage recomputations, " << r.untried.size()
            << " untried here\n";
  RecordProperty("keys_checked", r.tested);
  EXPECT_GT(r.tested, static_cast<int>(rows.size()) * 3 / 4);
}

INSTANTIATE_TEST_SUITE_P(All, StageKeysEveryKey, ::testing::Values("straight", "robot", "doppler"),
                         [](const auto& info) { return info.param; });

// Every key but the strings (file paths) and lists of structs has another value that one of
// the scenarios accepts, so that the check above changes it somewhere.
TEST(StageKeysCheck, EveryKeyIsChangedInSomeScenario) {
  std::set<std::string> changed;
  for (const Base& base : Bases()) {
    const Scenario s0 = LoadScenario(base.file, base.sets);
    const YAML::Node resolved = YamlWriter::Write(s0);
    for (const KeyDoc& row : KeyDocWriter::List(Scenario{}, ""))
      for (const std::string& value : Alternatives(row, At(YAML::Clone(resolved), row.key))) {
        try {
          ValidateForRun(ScenarioFromYaml(resolved, base.name, {row.key + "=" + value}));
          changed.insert(row.key);
          break;
        } catch (const InputError&) {
        }
      }
  }
  std::vector<std::string> never;
  for (const KeyDoc& row : KeyDocWriter::List(Scenario{}, ""))
    if (!changed.count(row.key) && row.type != "string" && row.type != "list") never.push_back(row.key);
  EXPECT_TRUE(never.empty()) << "never changed: " << ::testing::PrintToString(never);
}

// The check catches a missing declaration: each of these reads, dropped from its stage's
// declaration, leaves a key change that changes the stage's output under an unchanged key.
TEST(StageKeysCheck, ADroppedDeclarationIsCaught) {
  ::setenv("BIFURC_CACHE", "off", 1);
  struct Drop {
    Stage stage;
    std::string read;  ///< the declared path dropped
    std::string key;   ///< a key under it
    std::string base;
  };
  const std::vector<Drop> drops = {
      {Stage::kDetection, "pipeline.delta_s_px", "pipeline.delta_s_px", "straight"},
      {Stage::kErosion, "pipeline.max_erosion_iterations", "pipeline.max_erosion_iterations", "straight"},
      {Stage::kSegmentation, "segmentation.degraded", "segmentation.degraded.boundary_noise_px", "straight"},
      {Stage::kFrames, "ultrasound", "ultrasound.tgc_db_per_cm", "straight"},
      {Stage::kPoses, "scan", "scan.speed_mm_s", "straight"},
      {Stage::kPoses, "robot", "robot.probe.length_mm", "robot"},
      {Stage::kAnatomy, "ultrasound.vessel_wall_mm", "ultrasound.vessel_wall_mm", "straight"},
  };
  for (const Drop& drop : drops) {
    // The declarations' key text without the dropped read.
    auto keys_without = [&](const Scenario& s) {
      StageKeys k;
      for (const StageDeclaration& d : StageDeclarations()) {
        StageDeclaration copy = d;
        if (d.stage == drop.stage)
          copy.reads.erase(std::remove_if(copy.reads.begin(), copy.reads.end(),
                                          [&](const StageRead& r) { return r.path == drop.read; }),
                           copy.reads.end());
        k[d.stage] = HashText(StageKeyText(copy, s, RunOptions{}, k));
      }
      return k;
    };
    std::vector<KeyDoc> rows;
    for (const KeyDoc& k : KeyDocWriter::List(Scenario{}, ""))
      if (k.key == drop.key) rows.push_back(k);
    ASSERT_EQ(rows.size(), 1u) << drop.key;
    const CheckResult r = Checker(BaseNamed(drop.base), keys_without).Check(rows);
    bool caught = false;
    for (const std::string& f : r.failures)
      caught = caught || f.find(DeclarationOf(drop.stage).name) != std::string::npos;
    EXPECT_TRUE(caught) << "dropping " << drop.read << " from " << DeclarationOf(drop.stage).name << " went unnoticed";
  }
}

// A run through the StageCache recomputes exactly the stages whose keys changed: one key of
// each kind, the stages each recomputes named (the rest come from the cache).
TEST(StageKeysCheck, ARunRecomputesExactlyTheStagesWhoseKeysChanged) {
  ::setenv("BIFURC_CACHE", "off", 1);
  const Base& base = Bases()[0];
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  const Scenario s0 = LoadScenario(base.file, base.sets);
  RunScenario(s0, o);
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"pipeline.delta_bd_mm=9", {}},
      {"scoring.match_tolerance_mm=12", {}},
      {"pipeline.delta_s_px=7", {"detection"}},
      {"pipeline.erosion_stop=global", {"detection"}},  // the erosion trees are part of detection's time
      {"segmentation.target_iou=0.7", {"segmentation", "detection"}},
      {"segmentation.classical.median_px=7", {}},  // not read by the degraded backend
      {"ultrasound.tgc_db_per_cm=1", {"frames", "segmentation", "detection"}},
      {"scan.speed_mm_s=40", {"poses", "frames", "segmentation", "detection"}},
      {"robot.probe.length_mm=160", {}},  // a straight sweep reads no robot key
      {"phantom.artery.cfa_diameter_mm.mean=7", {"anatomy", "frames", "segmentation", "detection"}},
  };
  for (const auto& [set, expected] : cases) {
    std::vector<std::string> sets = base.sets;
    sets.push_back(set);
    const RunResult r = RunScenario(LoadScenario(base.file, sets), o);
    std::vector<std::string> recomputed;
    for (const StageTime& t : r.timing)
      if (!t.cached && t.stage != "pipeline" && t.stage != "scoring") recomputed.push_back(t.stage);
    EXPECT_EQ(recomputed, expected) << set;
  }
}

}  // namespace
}  // namespace bifurc
