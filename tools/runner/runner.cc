#include "tools/runner/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <future>
#include <list>
#include <map>
#include <mutex>
#include <thread>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/image_io.h"
#include "pipeline/method/outside_method.h"
#include "pipeline/segmentation/backends.h"
#include "sim/robot/scan_simulator.h"
#include "sim/ultrasound/doppler.h"
#include "sim/ultrasound/phantom_flow.h"
#include "sim/ultrasound/probe_pose.h"
#include "sim/ultrasound/realism.h"
#include "sim/ultrasound/realistic_scene.h"
#include "tools/runner/anatomy_cache.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/runner/scan_calibration.h"
#include "tools/runner/scan_summary.h"
#include "tools/runner/run_diagnosis.h"
#include "tools/runner/scan_file.h"
#include "tools/runner/stage_make.h"

namespace bifurc {

namespace {

using internal::SecondsSince;

bool AnyFault(const ScanFaultsConfig& f) {
  auto nonzero = [](const std::array<double, 3>& a) { return a[0] != 0 || a[1] != 0 || a[2] != 0; };
  return nonzero(f.calibration_translation_mm) || nonzero(f.calibration_rotation_deg) ||
         f.pose_delay_ms != 0 || f.pose_jitter_ms != 0 || f.encoder_noise_deg != 0 ||
         f.subject_motion != SubjectMotion::kNone || f.drop_probability != 0;
}

}  // namespace


// --- StageCache ---------------------------------------------------------------------------

struct StageCache::Impl {
  struct Entry {
    std::shared_future<std::shared_ptr<const void>> value;
    std::list<uint64_t>::iterator lru;
  };
  size_t capacity;
  std::mutex mutex;
  std::map<Stage, std::map<uint64_t, Entry>> entries;
  std::map<Stage, std::list<uint64_t>> lru;  // most recent first
};

StageCache::StageCache(size_t capacity) : impl_(std::make_unique<Impl>()) {
  impl_->capacity = std::max<size_t>(1, capacity);
}
StageCache::~StageCache() = default;

void StageCache::Forget(uint64_t key) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& [kind, table] : impl_->entries) {
    auto it = table.find(key);
    if (it == table.end()) continue;
    impl_->lru[kind].erase(it->second.lru);
    table.erase(it);
  }
}

std::shared_ptr<const void> StageCache::GetOrCompute(Stage kind, uint64_t key,
                                                     const std::function<std::shared_ptr<const void>()>& make,
                                                     bool* hit) {
  std::promise<std::shared_ptr<const void>> promise;
  std::shared_future<std::shared_ptr<const void>> future;
  bool mine = false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto& table = impl_->entries[kind];
    auto& order = impl_->lru[kind];
    auto it = table.find(key);
    if (it != table.end()) {
      order.erase(it->second.lru);
      order.push_front(key);
      it->second.lru = order.begin();
      future = it->second.value;
    } else {
      future = promise.get_future().share();
      order.push_front(key);
      table[key] = {future, order.begin()};
      mine = true;
      while (table.size() > impl_->capacity) {
        table.erase(order.back());
        order.pop_back();
      }
    }
  }
  if (hit) *hit = !mine;
  if (mine) {
    try {
      promise.set_value(make());
    } catch (...) {
      // A failed computation is not cached: the next caller tries again.
      promise.set_exception(std::current_exception());
      std::lock_guard<std::mutex> lock(impl_->mutex);
      auto& table = impl_->entries[kind];
      auto it = table.find(key);
      if (it != table.end()) {
        impl_->lru[kind].erase(it->second.lru);
        table.erase(it);
      }
    }
  }
  return future.get();
}

// --- The run ------------------------------------------------------------------------------

const std::vector<std::string>& StageNames() {
  static const std::vector<std::string> k = {"anatomy", "poses",  "frames", "segmentation", "detection",
                                             "method",  "pipeline", "needle", "scoring", "diagnosis"};
  return k;
}

std::vector<std::string> StageNamesOf(const Scenario& s) {
  std::vector<std::string> names = {"anatomy", "poses", "frames", "segmentation"};
  if (s.method.backend == MethodBackendKind::kBifurc)
    names.insert(names.end(), {"detection", "pipeline"});
  else
    names.push_back("method");
  if (s.needle.enabled) names.push_back("needle");
  names.push_back("scoring");
  if (s.method.backend == MethodBackendKind::kBifurc) names.push_back("diagnosis");  // with RunOptions::diagnose
  return names;
}

void ValidateForRun(const Scenario& s) {
  if (s.scan.poses == ScanPoses::kStraight && AnyFault(s.scan.faults))
    throw InputError("scan.faults: faults act on the robot's recording; set scan.poses: robot "
                     "(got scan.poses: straight with a fault set)");
  if (s.scan.poses == ScanPoses::kStraight && s.calibration.scan_calibration != ScanCalibration::kAssumed)
    throw InputError("calibration.scan_calibration: estimated needs scan.poses: robot (the estimate is "
                     "X_PI in the robot's flange frame; got scan.poses: straight)");
  CheckTypingEvidence(s);
  CheckNeedleKeys(s);
  // What the backend needs beyond its keys (a learned model that loads) fails before anything
  // is simulated.
  const SegmentationBackend& backend = SegmentationBackendOf(s.segmentation.backend);
  if (backend.check) backend.check(s.segmentation);
  // A method from outside: a command that can run; BIFURC's own options do not apply to it.
  const MethodBackend& method = MethodBackendOf(s.method.backend);
  if (method.check) method.check(s.method);
  if (s.method.backend != MethodBackendKind::kBifurc && s.pipeline.vessel_typing != VesselTypingMode::kNone)
    throw InputError(std::string("pipeline.vessel_typing: ") + EnumName(s.pipeline.vessel_typing) +
                     " types BIFURC's tracks, which method.backend: " + method.name +
                     " does not make; set pipeline.vessel_typing: none (or method.backend: bifurc)");
}

void ValidateForRun(const Scenario& s, const RunOptions& o) {
  ValidateForRun(s);
  // The python backends take their function from the run (the Python module).
  const bool python_segmentation = s.segmentation.backend == SegmentationBackendKind::kPython;
  if (python_segmentation && o.segmenter == nullptr)
    throw InputError("segmentation.backend: python segments with a Python function: bifurc.run(..., segmenter=fn) or "
                     "bifurc.suite(..., segmenter=fn); on the command line use segmentation.backend: command");
  const bool python_method = s.method.backend == MethodBackendKind::kPython;
  if (python_method && o.method == nullptr)
    throw InputError("method.backend: python runs a Python function: bifurc.run(..., method=fn) or "
                     "bifurc.suite(..., method=fn); on the command line use method.backend: command");
}

void CheckNeedleKeys(const Scenario& s) {
  const NeedleConfig& n = s.needle;
  if (!n.enabled) return;
  if (n.approach == NeedleApproach::kInPlane && n.direction == NeedleDirection::kAntegrade)
    throw InputError("needle.direction: antegrade points an out-of-plane needle caudally, which needle.approach: "
                     "in_plane does not have (it enters from the image's side); set needle.approach: out_of_plane "
                     "or needle.direction: retrograde");
}

void CheckTypingEvidence(const Scenario& s) {
  const VesselTypingMode mode = s.pipeline.vessel_typing;
  const std::string typing = std::string("pipeline.vessel_typing: ") + EnumName(mode);
  const bool doppler = mode == VesselTypingMode::kDoppler || mode == VesselTypingMode::kBoth;
  const bool compression = mode == VesselTypingMode::kCompression || mode == VesselTypingMode::kBoth;
  if (doppler && !s.ultrasound.doppler.enabled)
    throw InputError(typing + " reads each track's colour Doppler flow, which ultrasound.doppler.enabled: false does "
                     "not simulate; set ultrasound.doppler.enabled: true (or pipeline.vessel_typing: none)");
  if (!compression) return;
  const RealismConfig& realism = s.ultrasound.realism;
  if (!realism.enabled || !realism.compression.enabled) {
    const std::string key = realism.enabled ? "ultrasound.realism.compression.enabled" : "ultrasound.realism.enabled";
    throw InputError(typing + " reads veins flattening under the probe, which " + key +
                     ": false does not simulate; set " + key + ": true (or pipeline.vessel_typing: none)");
  }
  if (s.scan.poses == ScanPoses::kStraight && realism.compression.force_modulation_n == 0)
    throw InputError(typing + " reads the probe force as it changes, which a straight sweep with "
                     "ultrasound.realism.compression.force_modulation_n: 0 neither changes nor records; set it to "
                     "at least pipeline.typing_min_force_swing_n (" +
                     ValidationError::ToText(s.pipeline.typing_min_force_swing_n) +
                     " N), or use scan.poses: robot with scan.press_depth_mm");
}

RunResult RunScenario(const Scenario& s, const RunOptions& o) { return RunScenario(s, o, KeysOf(s, o)); }

namespace {

// Records each stage's time as a run ends it (progress lines through RunOptions::on_stage) and
// stops a cancelled run between stages.
struct StageRecorder {
  const RunOptions& o;
  RunResult* r;
  void operator()(const std::string& name, double seconds, bool cached) const {
    r->timing.push_back({name, seconds, cached});
    if (o.on_stage) o.on_stage(r->timing.back());
    if (o.cancel && o.cancel->load()) throw RunCancelled();
  }
};

// The simulated scan (anatomy, poses, frames): from memory, else from the disk cache (bifurc
// sweep --cache), else simulated. A cached stage reports 0 s, unless it was loaded from the disk
// cache (the load time).
void AcquireScan(const Scenario& s, const RunOptions& o, const StageKeys& keys, StageCache* cache, RunResult* r,
                 const StageRecorder& record) {
  bool hit = false, simulated = false, from_disk = false;
  double anatomy_s = 0, poses_s = 0, load_s = 0;
  bool anatomy_hit = true, poses_hit = true;
  std::shared_ptr<const PoseStage> disk_poses;
  // The .scan disk cache does not hold Doppler frames: a scan with colour is not cached on disk.
  const std::string disk_file = o.disk_cache_dir.empty() || s.ultrasound.doppler.enabled
                                    ? std::string()
                                    : o.disk_cache_dir + "/" + HashHex(keys[Stage::kFrames]) + ".scan";
  r->frames = cache->Get<Stage::kFrames>(
      keys[Stage::kFrames],
      [&]() -> std::shared_ptr<const FrameStage> {
        if (!disk_file.empty()) {
          const auto t0 = std::chrono::steady_clock::now();
          auto poses = std::make_shared<PoseStage>();
          auto frames = std::make_shared<FrameStage>();
          if (LoadScanFile(disk_file, keys[Stage::kPoses], keys[Stage::kFrames], poses.get(), frames.get())) {
            disk_poses = poses;
            from_disk = true;
            load_s = SecondsSince(t0);
            return frames;
          }
        }
        simulated = true;
        r->anatomy = cache->Get<Stage::kAnatomy>(
            keys[Stage::kAnatomy], [&] { return MakeAnatomy(s, keys[Stage::kAnatomy], o.cancel); }, &anatomy_hit);
        anatomy_s = anatomy_hit ? 0 : r->anatomy->seconds;
        anatomy_hit = anatomy_hit || r->anatomy->loaded;  // reported as cached, with its load time
        r->poses = cache->Get<Stage::kPoses>(keys[Stage::kPoses], [&] { return MakePoses(s, keys[Stage::kPoses]); },
                                             &poses_hit);
        poses_s = poses_hit ? 0 : r->poses->seconds;
        auto frames = MakeFrames(s, *r->anatomy, *r->poses, o, keys[Stage::kFrames]);
        if (!disk_file.empty()) SaveScanFile(disk_file, *r->poses, *frames);
        return frames;
      },
      &hit);
  if (!r->poses)
    r->poses = cache->Get<Stage::kPoses>(
        keys[Stage::kPoses], [&] { return disk_poses ? disk_poses : MakePoses(s, keys[Stage::kPoses]); }, &poses_hit);
  if (!poses_hit && !disk_poses) poses_s = r->poses->seconds;
  record("anatomy", anatomy_s, !simulated || anatomy_hit);
  record("poses", from_disk ? 0.0 : poses_s, from_disk || poses_hit);
  record("frames", from_disk ? load_s : (hit ? 0.0 : r->frames->seconds), hit || from_disk);
}

// The truth in W (with the experts' labels when scoring.label_* model their uncertainty) and
// what the sweep imaged.
void SetTruthAndExtent(const Scenario& s, RunResult* r) {
  r->truth = ToSweepTruth(r->frames->truth_L, r->poses->X_WL,
                          ResolveInsertionClip(s.scoring.insertion_clip, s.phantom.preset));
  r->extent.X_WI = r->poses->X_WI;
  if (r->extent.X_WI.size() >= 2)
    r->truth = WithLabelNoise(r->truth, r->extent.X_WI.back().translation() - r->extent.X_WI.front().translation(),
                              s.scoring, s.seed);
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  r->extent.width_m = (g.out_width - 1) * g.pixel_x_m;
  r->extent.depth_m = (g.out_height - 1) * g.pixel_y_m;
}

// BIFURC after segmentation: the cached detection stage (over the erosion trees), then the
// pipeline after detection (milliseconds, not cached).
void DetectAndRunBifurc(const Scenario& s, const RunOptions& o, const StageKeys& keys, StageCache* cache,
                        RunResult* r, const StageRecorder& record) {
  bool hit = false;
  // Detection walks the frames' erosion trees, which rows that differ only in delta_s_px or
  // delta_n_px share; its time includes building them when they were not cached.
  r->detection = cache->Get<Stage::kDetection>(
      keys[Stage::kDetection],
      [&]() -> std::shared_ptr<const DetectionStage> {
        bool erosion_hit = false;
        r->erosion = cache->Get<Stage::kErosion>(
            keys[Stage::kErosion], [&] { return MakeErosion(s, *r->poses, *r->segmentation, keys[Stage::kErosion]); },
            &erosion_hit);
        std::shared_ptr<DetectionStage> d = MakeDetection(s, *r->erosion, keys[Stage::kDetection]);
        if (!erosion_hit) d->seconds += r->erosion->seconds;
        return d;
      },
      &hit);
  record("detection", hit ? 0.0 : r->detection->seconds, hit);
  const auto t0 = std::chrono::steady_clock::now();
  r->pipeline =
      RunBifurc(s, *r->poses, *r->frames, *r->segmentation, *r->detection, hit ? 0.0 : r->detection->seconds * 1e3);
  record("pipeline", SecondsSince(t0), false);
}

}  // namespace

RunResult RunScenario(const Scenario& s, const RunOptions& o, const StageKeys& keys) {
  ValidateForRun(s, o);
  const auto t_run = std::chrono::steady_clock::now();
  StageCache local(1);
  StageCache* cache = o.cache ? o.cache : &local;
  RunResult r;
  r.scenario = s;
  const StageRecorder record{o, &r};
  AcquireScan(s, o, keys, cache, &r, record);
  SetTruthAndExtent(s, &r);
  if (o.until == RunUntil::kFrames) {
    r.total_seconds = SecondsSince(t_run);
    return r;
  }

  bool hit = false;
  r.segmentation = cache->Get<Stage::kSegmentation>(
      keys[Stage::kSegmentation],
      [&] { return MakeSegmentation(s, *r.poses, *r.frames, keys[Stage::kSegmentation], o); }, &hit);
  record("segmentation", hit ? 0.0 : r.segmentation->seconds, hit);
  if (s.method.backend == MethodBackendKind::kBifurc) {
    DetectAndRunBifurc(s, o, keys, cache, &r, record);
  } else {
    // A method from outside: its predictions become the bifurcations BIFURC would have reported.
    r.method = cache->Get<Stage::kMethod>(
        keys[Stage::kMethod],
        [&] {
          return MakeMethod(s, *r.poses, *r.frames, *r.segmentation, RecordedForces(s, *r.poses),
                            keys[Stage::kMethod], o);
        },
        &hit);
    record("method", hit ? 0.0 : r.method->seconds, hit);
    r.pipeline = PipelineResultOf(r.poses->sweep, r.method->predictions);
  }
  if (o.on_bifurcations) o.on_bifurcations(r);
  // The needle from the chosen site: needs the anatomy, which a scan from the disk cache lacks.
  bool hit_needle = false;
  if (s.needle.enabled) {
    if (!r.anatomy)
      r.anatomy = cache->Get<Stage::kAnatomy>(
          keys[Stage::kAnatomy], [&] { return MakeAnatomy(s, keys[Stage::kAnatomy], o.cancel); }, &hit_needle);
    r.needle = cache->Get<Stage::kNeedle>(
        keys[Stage::kNeedle],
        [&] { return MakeNeedle(s, *r.anatomy, *r.poses, *r.segmentation, r.pipeline, o, keys[Stage::kNeedle]); },
        &hit_needle);
    record("needle", hit_needle ? 0.0 : r.needle->seconds, hit_needle);
  }
  auto t0 = std::chrono::steady_clock::now();
  r.score = ScoreDetections(r.pipeline.bifurcations.bifurcations, r.truth, &r.extent, s.scoring);
  if (s.pipeline.vessel_typing != VesselTypingMode::kNone) r.score.typing_accuracy = r.pipeline.typing_score.accuracy;
  if (r.needle) r.score.needle = ScoreNeedle(*r.needle, r.score.insertion_range, s);
  record("scoring", SecondsSince(t0), false);
  // Why it failed: from the exact labels, after the score (docs/diagnosis.md).
  if (o.diagnose && r.detection) {  // BIFURC's stages (an outside method has none to attribute)
    t0 = std::chrono::steady_clock::now();
    const std::vector<cv::Mat>& masks = r.segmentation->output.masks;
    const RunStages stages{&r.scenario,     r.poses.get(), r.frames.get(), r.segmentation.get(), r.erosion.get(),
                           &r.pipeline,     &r.truth,      &r.extent,      &r.score};
    r.diagnosis = DiagnoseRun(stages, [&](const std::vector<FrameDetections>& detections) {
      return TypingEvidenceOf(s, *r.poses, *r.frames, masks, detections);
    });
    if (r.diagnosis->diagnosed) r.score.causes = r.diagnosis->causes;
    record("diagnosis", SecondsSince(t0), false);
  }
  r.total_seconds = SecondsSince(t_run);
  return r;
}

nlohmann::json RunGroundTruthJson(const RunResult& r) {
  nlohmann::json truth = GroundTruthJson(r.frames->truth_L, r.poses->X_WL, r.frames->label_info,
                               ResolveInsertionClip(r.scenario.scoring.insertion_clip, r.scenario.phantom.preset));
  truth["poses"] = std::string(EnumName(r.scenario.scan.poses));
  truth["seed"] = r.scenario.seed;
  truth["preset"] = EnumName(r.scenario.phantom.preset);
  truth["frames"] = r.poses->sweep.frames.size();
  truth["true_poses"] = "true_poses.csv: true image-plane poses X_WI (columns of frames.csv)";
  const ProbeGeometry g = MakeProbeGeometry(r.scenario.probe);
  nlohmann::json grid;
  grid["output_px"] = {g.out_width, g.out_height};
  grid["output_spacing_mm"] = {g.pixel_x_m * 1e3, g.pixel_y_m * 1e3};
  grid["native_lines_samples"] = {g.num_lines, g.num_samples};
  grid["native_spacing_mm"] = {g.line_spacing_m * 1e3, g.sample_spacing_m * 1e3};
  grid["resolution_fwhm_mm"] = {{"axial", g.axial_fwhm_m * 1e3},
                                {"lateral", g.lateral_fwhm_m * 1e3},
                                {"elevation", g.elevation_fwhm_m * 1e3}};
  truth["image_grid"] = grid;
  return truth;
}

}  // namespace bifurc
