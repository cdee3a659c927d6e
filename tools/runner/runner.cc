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
#include "pipeline/core/image_io.h"
#include "pipeline/segmentation/learned_model.h"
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
#include "tools/runner/scan_file.h"

namespace bifurc {

namespace {

// Bump when a stage's code changes what it produces, so that caches on disk (bifurc sweep
// --cache) never serve stale stages.
constexpr const char* kStageVersion = "stages-v4";  // v4 (issue 45): meshes enclose the lumen and its crossings are projected onto the field; the synthesizer's frames changed (docs/benchmarks.md)
// v3: the truth's ranges are no longer clipped at the ligament

enum StageKind { kAnatomy, kPoses, kFrames, kSegmentation, kDetection, kErosion };

template <typename T>
std::string YamlOf(const T& value) {
  return EmitYaml(YamlWriter::Write(value));
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The erosion and detection keys of the pipeline section: the only ones detection reads.
std::string DetectionKeysText(const PipelineConfig& p) {
  std::string text = std::string(EnumName(p.erosion_rule)) + "|" + EnumName(p.erosion_stop) + "|" +
                     std::to_string(p.max_erosion_iterations) + "|" + ValidationError::ToText(p.delta_s_px) +
                     "|" + ValidationError::ToText(p.delta_n_px);
  // Appended only when it is not the default, so that the stage keys of earlier runs hold.
  if (p.erosion_vanishing != ErosionVanishing::kDrop) text += std::string("|") + EnumName(p.erosion_vanishing);
  return text;
}

// The keys the erosion trees read (delta_s_px and delta_n_px are applied when walking them).
std::string ErosionKeysText(const PipelineConfig& p) {
  return std::string(EnumName(p.erosion_rule)) + "|" + EnumName(p.erosion_stop) + "|" +
         std::to_string(p.max_erosion_iterations);
}

// The learned backend's stage key includes the model file's bytes (a retrained model in the
// same place is another segmentation); a missing file hashes as such and fails when loaded.
std::string ModelKeyText(const SegmentationConfig& c) {
  if (c.backend != SegmentationBackendKind::kLearned) return "";
  const std::string path = ModelPathOf(c);
  std::ifstream in(path, std::ios::binary);
  if (!in) return "|model-missing:" + path;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "|model:" + HashHex(HashText(bytes));
}

bool AnyFault(const ScanFaultsConfig& f) {
  auto nonzero = [](const std::array<double, 3>& a) { return a[0] != 0 || a[1] != 0 || a[2] != 0; };
  return nonzero(f.calibration_translation_mm) || nonzero(f.calibration_rotation_deg) ||
         f.pose_delay_ms != 0 || f.pose_jitter_ms != 0 || f.encoder_noise_deg != 0 ||
         f.subject_motion != SubjectMotion::kNone || f.drop_probability != 0;
}

std::shared_ptr<const AnatomyStage> MakeAnatomy(const Scenario& s, uint64_t key, const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  auto a = std::make_shared<AnatomyStage>();
  a->key = key;
  // Only the part of each tree the scan can image is meshed (ScanMeshExtent); from the on-disk
  // anatomy cache when it holds it.
  MeshedAnatomy m;
  try {
    m = LoadOrBuildAnatomy(s, AnatomyCacheSettings::FromEnvironment(), cancel);
  } catch (const PhantomBuildCancelled&) {
    throw RunCancelled();  // RunOptions::cancel was set while the trees were meshed
  }
  a->drawn = std::move(m.drawn);
  a->phantom = std::move(m.phantom);
  a->truth_L = std::move(m.truth_L);
  a->loaded = m.source == AnatomySource::kCache;
  a->acoustic = std::make_unique<const PhantomAcousticScene>(*a->phantom, s.ultrasound.vessel_wall_mm * 1e-3);
  for (const StructureInfo& st : a->phantom->structures())
    if (st.kind == StructureKind::kVessel && st.vessel_kind == VesselKind::kArtery) a->artery_ids.push_back(st.id);
  a->seconds = SecondsSince(t0);
  return a;
}

std::shared_ptr<const PoseStage> MakePoses(const Scenario& s, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto p = std::make_shared<PoseStage>();
  p->key = key;
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  if (s.scan.poses == ScanPoses::kRobot) {
    ScanOptions options;
    options.image = ImageGridOf(s.probe);
    const ScanResult r = SimulateScan(s.robot, s.scan, s.seed, options);
    p->sweep = ToRecordedSweep(r, "");
    // calibration.scan_calibration: the X_PI and time offset sweep.yaml declares
    // (docs/calibration.md).
    const std::string calibration_note = ApplyScanCalibration(s, &p->sweep.header);
    p->leg_rows = LegPoseRows(r);
    for (const ScanFrame& f : r.frames) {
      if (f.dropped) continue;
      p->X_LI.push_back(f.X_WL_true.inverse() * f.X_WI_true);
      p->X_WI.push_back(f.X_WI_true);
      p->contact_force_n.push_back(f.contact_force_n);
    }
    if (!p->leg_rows.empty()) p->X_WL = p->leg_rows.front().X_WP;
    p->scan_stats = ScanStatsJson(r);
    if (!calibration_note.empty()) p->scan_stats["declared_calibration"] = calibration_note;
  } else {
    // A straight constant-speed transverse sweep on the skin; W = L.
    const Eigen::Vector3d start(s.scan.start_in_L_mm[0] * 1e-3, s.scan.start_in_L_mm[1] * 1e-3, 0);
    const Eigen::Vector3d dir_raw(s.scan.direction_in_L[0], s.scan.direction_in_L[1], s.scan.direction_in_L[2]);
    const Eigen::Vector3d step_dir = Eigen::Vector3d(dir_raw.x(), dir_raw.y(), 0).normalized();
    const Eigen::Isometry3d X_PI = ImageInProbe(g);
    const double duration_s = s.scan.length_mm / s.scan.speed_mm_s;
    const int n = static_cast<int>(std::floor(duration_s * s.scan.frame_rate_hz + 1e-9)) + 1;
    RecordedSweep& sw = p->sweep;
    sw.header.image_width_px = g.out_width;
    sw.header.image_height_px = g.out_height;
    sw.header.pixel_spacing_mm = {g.pixel_x_m * 1e3, g.pixel_y_m * 1e3};
    sw.header.X_PI = CalibrationConfig::FromPose(X_PI);
    sw.header.pose_time_offset_s = 0;
    for (int k = 0; k < n; ++k) {
      const double t = k / s.scan.frame_rate_hz;
      // scan.tilt_deg: heel-toe tilt about the probe's lateral axis (0: the plain pose, bit for bit).
      const Eigen::Isometry3d X_LP = TransverseProbePose(start + (s.scan.speed_mm_s * 1e-3 * t) * step_dir, dir_raw,
                                                         s.scan.tilt_deg * M_PI / 180);
      sw.frames.push_back({k, t, X_LP, "", "", ""});
      p->X_LI.push_back(X_LP * X_PI);
      p->X_WI.push_back(X_LP * X_PI);
    }
  }
  if (p->sweep.frames.empty()) throw InputError("scan: the sweep recorded no frame (every frame dropped)");
  p->seconds = SecondsSince(t0);
  return p;
}

std::shared_ptr<const FrameStage> MakeFrames(const Scenario& s, const AnatomyStage& anatomy,
                                             const PoseStage& poses, const RunOptions& o, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto fs = std::make_shared<FrameStage>();
  fs->key = key;
  const BModeSimulator sim(s.probe, s.ultrasound, s.seed);
  const int n = static_cast<int>(poses.X_LI.size());
  fs->bmode.resize(n);
  fs->labels.resize(n);
  if (o.keep_envelope) fs->envelope.resize(n);
  if (o.keep_native) fs->native.resize(n);
  RenderOptions ro;
  ro.envelope = o.keep_envelope;
  ro.mask = true;
  ro.native = o.keep_native;
  // Realism: look-alikes once per anatomy, the lumen deformation per frame from its
  // time and contact force (robot: MuJoCo's; straight sweep: the configured force).
  const RealismConfig& realism = s.ultrasound.realism;
  const double wall_m = s.ultrasound.vessel_wall_mm * 1e-3;
  const Lookalikes lookalikes = realism.enabled
                                    ? PlaceLookalikes(*anatomy.phantom, realism.lookalikes, wall_m, s.seed)
                                    : Lookalikes{};
  auto force_of = [&](int k) {
    return k < static_cast<int>(poses.contact_force_n.size())
               ? poses.contact_force_n[k]
               : StraightSweepForce(realism.compression, poses.sweep.frames[k].time_s);
  };
  // Colour Doppler (ultrasound.doppler): the flow of the anatomy's trees, per frame from its
  // label mask, pose and time; the B-mode is not touched.
  const DopplerConfig& doppler = s.ultrasound.doppler;
  std::unique_ptr<const TreeFlowField> flow;
  if (doppler.enabled) {
    flow = std::make_unique<const TreeFlowField>(anatomy.drawn.scene, doppler.flow, realism.pulsation,
                                                 realism.enabled && realism.pulsation.enabled);
    fs->doppler.resize(n);
  }
  // Frames in parallel: each frame's bytes depend on its pose, time, force and index only.
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min(o.jobs > 0 ? o.jobs : hw, n));
  std::vector<BModeWorkspace> workspaces(jobs);
  std::atomic<size_t> rendered{0};
  // Each kind of frame goes into one block (ImageSlab), sized by the first frame rendered:
  // the Python module hands them to numpy without copying.
  std::once_flag slabs;
  auto into = [](std::vector<cv::Mat>& slab, size_t k, const cv::Mat& m) {
    if (slab[k].size() == m.size() && slab[k].type() == m.type()) m.copyTo(slab[k]);
    else slab[k] = m.clone();  // not the first frame's size (never, for one probe)
  };
  auto allocate = [&](const BModeFrame& frame) {
    const auto slab = [&](std::vector<cv::Mat>& v, const cv::Mat& m) {
      if (!v.empty()) v = ImageSlab(v.size(), m.rows, m.cols, m.type());
    };
    slab(fs->bmode, frame.bmode);
    slab(fs->labels, frame.mask);
    if (o.keep_envelope) slab(fs->envelope, frame.envelope);
    if (o.keep_native) slab(fs->native, frame.bmode_native);
    if (flow) fs->doppler = ImageSlab(fs->doppler.size(), frame.mask.rows, frame.mask.cols, CV_32FC1);
  };
  auto work = [&](int j) {
    BModeFrame frame;
    for (int k = j; k < n; k += jobs) {
      if (o.cancel && o.cancel->load()) throw RunCancelled();
      const uint64_t index = static_cast<uint64_t>(poses.sweep.frames[k].frame);
      if (realism.enabled) {
        const FrameDeformation def =
            ComputeFrameDeformation(*anatomy.phantom, realism, poses.X_LI[k], poses.sweep.frames[k].time_s,
                                    force_of(k), s.probe.aperture_width_mm * 1e-3);
        const RealisticScene scene(*anatomy.acoustic, lookalikes, def);
        sim.Render(scene, poses.X_LI[k], index, ro, &workspaces[j], &frame);
      } else {
        sim.Render(*anatomy.acoustic, poses.X_LI[k], index, ro, &workspaces[j], &frame);
      }
      std::call_once(slabs, allocate, frame);
      into(fs->bmode, k, frame.bmode);
      into(fs->labels, k, frame.mask);
      if (flow)
        into(fs->doppler, k,
             SimulateDoppler(doppler, sim.geometry(), fs->labels[k], poses.X_LI[k], *flow,
                             poses.sweep.frames[k].time_s, s.seed, index)
                 .velocity);
      if (o.keep_envelope) into(fs->envelope, k, frame.envelope);
      if (o.keep_native) into(fs->native, k, frame.bmode_native);
      if (o.on_progress) o.on_progress("frames", ++rendered, static_cast<size_t>(n));
    }
  };
  std::vector<std::thread> threads;
  std::exception_ptr error;
  std::mutex error_mutex;
  for (int j = 1; j < jobs; ++j)
    threads.emplace_back([&, j]() {
      try {
        work(j);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    });
  try {
    work(0);
  } catch (...) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = std::current_exception();
  }
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  for (const BModeWorkspace& w : workspaces) {
    for (int st = 0; st < BModeTimings::kNumStages; ++st) fs->timings.seconds[st] += w.timings.seconds[st];
    fs->timings.frames += w.timings.frames;
  }
  fs->truth_L = anatomy.truth_L;
  fs->artery_ids = anatomy.artery_ids;
  fs->label_info = PhantomLabelsJson(*anatomy.phantom);
  fs->seconds = SecondsSince(t0);
  return fs;
}

// Vessel typing evidence (pipeline.vessel_typing): each detection's colour and segment area,
// the beam along the sweep, the recorded force per frame, and the truth type under each
// detection centre (oracle and scoring). Empty for none.
TypingEvidence TypingEvidenceOf(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                                const std::vector<cv::Mat>& masks, const std::vector<FrameDetections>& detections) {
  const PipelineConfig& p = s.pipeline;
  TypingEvidence e;
  if (p.vessel_typing == VesselTypingMode::kNone) return e;
  e.beam_along_sweep = BeamAlongSweep(poses.sweep);
  const bool compression = p.vessel_typing == VesselTypingMode::kCompression || p.vessel_typing == VesselTypingMode::kBoth;
  if (compression) e.force_n = RecordedForces(s, poses);
  for (size_t k = 0; k < detections.size(); ++k) {
    e.flow.push_back(SampleDetectionFlow(k < frames.doppler.size() ? frames.doppler[k] : cv::Mat(), detections[k]));
    if (compression) e.area_px.push_back(SampleDetectionArea(masks[k], detections[k]));
    std::vector<VesselType> truth;
    for (const Detection& d : detections[k].detections) {
      const cv::Mat& labels = frames.labels[k];
      const int u = std::clamp(static_cast<int>(std::lround(d.u_px)), 0, labels.cols - 1);
      const int v = std::clamp(static_cast<int>(std::lround(d.v_px)), 0, labels.rows - 1);
      const int label = labels.at<uint16_t>(v, u);
      const bool artery = std::find(frames.artery_ids.begin(), frames.artery_ids.end(), label) != frames.artery_ids.end();
      truth.push_back(label == 0 ? VesselType::kUnknown : artery ? VesselType::kArtery : VesselType::kVein);
    }
    e.truth.push_back(truth);
  }
  return e;
}

// Mean distance between consecutive true image planes (0 for fewer than two).
double MeanFrameSpacing(const std::vector<Eigen::Isometry3d>& X_WI) {
  if (X_WI.size() < 2) return 0;
  double sum = 0;
  for (size_t i = 1; i < X_WI.size(); ++i) sum += (X_WI[i].translation() - X_WI[i - 1].translation()).norm();
  return sum / static_cast<double>(X_WI.size() - 1);
}

std::shared_ptr<const SegmentationStage> MakeSegmentation(const Scenario& s, const PoseStage& poses,
                                                          const FrameStage& frames, uint64_t key,
                                                          const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seg = std::make_shared<SegmentationStage>();
  seg->key = key;
  SegmentationInput in;
  in.bmode = frames.bmode;
  in.labels = frames.labels;
  in.artery_ids = frames.artery_ids;
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  in.pixel_x_m = g.pixel_x_m;
  in.pixel_y_m = g.pixel_y_m;
  in.seed = s.seed;
  in.frame_spacing_m = MeanFrameSpacing(poses.X_WI);
  std::function<void(size_t, size_t)> on_frame;
  if (o.on_progress) on_frame = [&o](size_t done, size_t total) { o.on_progress("segmentation", done, total); };
  seg->output = Segment(s.segmentation, in, on_frame);
  std::vector<cv::Mat> exact;
  exact.reserve(frames.labels.size());
  for (const cv::Mat& l : frames.labels)
    exact.push_back(ExactVesselMask(l, s.segmentation.classes, frames.artery_ids));
  seg->quality = EvaluateSegmentation(seg->output.masks, exact);
  seg->seconds = SecondsSince(t0);
  return seg;
}

}  // namespace

std::vector<double> RecordedForces(const Scenario& s, const PoseStage& poses) {
  if (s.scan.poses == ScanPoses::kRobot) return poses.contact_force_n;
  const CompressionConfig& c = s.ultrasound.realism.compression;
  if (!s.ultrasound.realism.enabled || c.force_modulation_n == 0) return {};
  std::vector<double> out;
  for (const SweepFrame& f : poses.sweep.frames) out.push_back(StraightSweepForce(c, f.time_s));
  return out;
}

// --- StageCache ---------------------------------------------------------------------------

struct StageCache::Impl {
  struct Entry {
    std::shared_future<std::shared_ptr<const void>> value;
    std::list<uint64_t>::iterator lru;
  };
  size_t capacity;
  std::mutex mutex;
  std::map<int, std::map<uint64_t, Entry>> entries;
  std::map<int, std::list<uint64_t>> lru;  // most recent first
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

std::shared_ptr<const void> StageCache::GetOrCompute(int kind, uint64_t key,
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
  static const std::vector<std::string> k = {"anatomy", "poses",    "frames", "segmentation",
                                             "detection", "pipeline", "scoring"};
  return k;
}

StageKeys KeysOf(const Scenario& s, const RunOptions& o) {
  StageKeys k;
  const std::string seed = std::to_string(s.seed);
  const MeshExtent extent = ScanMeshExtent(s);
  k.anatomy = HashText(std::string(kStageVersion) + "|anatomy|" + seed + "|" + YamlOf(s.phantom) + "|" +
                       ValidationError::ToText(s.ultrasound.vessel_wall_mm) + "|" +
                       ValidationError::ToText(extent.y_min_m) + "," + ValidationError::ToText(extent.y_max_m));
  // The robot section matters only to robot poses; the probe's grid to both.
  const std::string robot = s.scan.poses == ScanPoses::kRobot ? YamlOf(s.robot) : std::string();
  k.poses = HashText(std::string(kStageVersion) + "|poses|" + seed + "|" + YamlOf(s.scan) + "|" + robot +
                     "|" + YamlOf(s.probe) + ScanCalibrationKeyText(s));
  k.frames = HashText(std::string(kStageVersion) + "|frames|" + HashHex(k.anatomy) + HashHex(k.poses) + "|" +
                      YamlOf(s.probe) + "|" + YamlOf(s.ultrasound) + "|" + (o.keep_envelope ? "e" : "") +
                      (o.keep_native ? "n" : ""));
  k.segmentation = HashText(std::string(kStageVersion) + "|segmentation|" + HashHex(k.frames) + "|" +
                            YamlOf(s.segmentation) + ModelKeyText(s.segmentation));
  k.detection = DetectionKey(k.segmentation, s.pipeline);
  k.erosion = ErosionKey(k.segmentation, s.pipeline);
  return k;
}

uint64_t ErosionKey(uint64_t segmentation_key, const PipelineConfig& pipeline) {
  return HashText(std::string(kStageVersion) + "|erosion|" + HashHex(segmentation_key) + "|" +
                  ErosionKeysText(pipeline));
}

uint64_t DetectionKey(uint64_t segmentation_key, const PipelineConfig& pipeline) {
  return HashText(std::string(kStageVersion) + "|detection|" + HashHex(segmentation_key) + "|" +
                  DetectionKeysText(pipeline));
}

void ValidateForRun(const Scenario& s) {
  if (s.scan.poses == ScanPoses::kStraight && AnyFault(s.scan.faults))
    throw InputError("scan.faults: faults act on the robot's recording; set scan.poses: robot "
                     "(got scan.poses: straight with a fault set)");
  if (s.scan.poses == ScanPoses::kStraight && s.calibration.scan_calibration != ScanCalibration::kAssumed)
    throw InputError("calibration.scan_calibration: estimated needs scan.poses: robot (the estimate is "
                     "X_PI in the robot's flange frame; got scan.poses: straight)");
  // A learned model that does not load fails before anything is simulated.
  if (s.segmentation.backend == SegmentationBackendKind::kLearned)
    LearnedSegmenter(ModelPathOf(s.segmentation), s.segmentation.threshold);
}

RunResult RunScenario(const Scenario& s, const RunOptions& o) { return RunScenario(s, o, KeysOf(s, o)); }

RunResult RunScenario(const Scenario& s, const RunOptions& o, const StageKeys& keys) {
  ValidateForRun(s);
  const auto t_run = std::chrono::steady_clock::now();
  StageCache local(1);
  StageCache* cache = o.cache ? o.cache : &local;
  RunResult r;
  r.scenario = s;
  // A cached stage reports 0 s, unless it was loaded from the disk cache (the load time).
  auto record = [&](const std::string& name, double seconds, bool cached) {
    r.timing.push_back({name, seconds, cached});
    if (o.on_stage) o.on_stage(r.timing.back());
    if (o.cancel && o.cancel->load()) throw RunCancelled();
  };
  bool hit = false;

  // The simulated scan: from memory, else from the disk cache, else anatomy + poses + frames.
  bool simulated = false, from_disk = false;
  double anatomy_s = 0, poses_s = 0, load_s = 0;
  bool anatomy_hit = true, poses_hit = true;
  std::shared_ptr<const PoseStage> disk_poses;
  // The .scan disk cache does not hold Doppler frames: a scan with colour is not cached on disk.
  const std::string disk_file = o.disk_cache_dir.empty() || s.ultrasound.doppler.enabled
                                    ? std::string()
                                    : o.disk_cache_dir + "/" + HashHex(keys.frames) + ".scan";
  r.frames = cache->Get<FrameStage>(
      kFrames, keys.frames,
      [&]() -> std::shared_ptr<const FrameStage> {
        if (!disk_file.empty()) {
          const auto t0 = std::chrono::steady_clock::now();
          auto poses = std::make_shared<PoseStage>();
          auto frames = std::make_shared<FrameStage>();
          if (LoadScanFile(disk_file, keys.poses, keys.frames, poses.get(), frames.get())) {
            disk_poses = poses;
            from_disk = true;
            load_s = SecondsSince(t0);
            return frames;
          }
        }
        simulated = true;
        r.anatomy = cache->Get<AnatomyStage>(kAnatomy, keys.anatomy, [&] { return MakeAnatomy(s, keys.anatomy, o.cancel); },
                                             &anatomy_hit);
        anatomy_s = anatomy_hit ? 0 : r.anatomy->seconds;
        anatomy_hit = anatomy_hit || r.anatomy->loaded;  // reported as cached, with its load time
        r.poses = cache->Get<PoseStage>(kPoses, keys.poses, [&] { return MakePoses(s, keys.poses); }, &poses_hit);
        poses_s = poses_hit ? 0 : r.poses->seconds;
        auto frames = MakeFrames(s, *r.anatomy, *r.poses, o, keys.frames);
        if (!disk_file.empty()) SaveScanFile(disk_file, *r.poses, *frames);
        return frames;
      },
      &hit);
  if (!r.poses)
    r.poses = cache->Get<PoseStage>(
        kPoses, keys.poses, [&] { return disk_poses ? disk_poses : MakePoses(s, keys.poses); }, &poses_hit);
  if (!poses_hit && !disk_poses) poses_s = r.poses->seconds;
  record("anatomy", anatomy_s, !simulated || anatomy_hit);
  record("poses", from_disk ? 0.0 : poses_s, from_disk || poses_hit);
  record("frames", from_disk ? load_s : (hit ? 0.0 : r.frames->seconds), hit || from_disk);

  // The truth in W and what the sweep imaged.
  r.truth = ToSweepTruth(r.frames->truth_L, r.poses->X_WL,
                         ResolveInsertionClip(s.scoring.insertion_clip, s.phantom.preset));
  r.extent.X_WI = r.poses->X_WI;
  // The experts' labels, when the scenario models their uncertainty (scoring.label_*).
  if (r.extent.X_WI.size() >= 2)
    r.truth = WithLabelNoise(r.truth, r.extent.X_WI.back().translation() - r.extent.X_WI.front().translation(),
                             s.scoring, s.seed);
  const ProbeGeometry g = MakeProbeGeometry(s.probe);
  r.extent.width_m = (g.out_width - 1) * g.pixel_x_m;
  r.extent.depth_m = (g.out_height - 1) * g.pixel_y_m;
  if (o.until == RunUntil::kFrames) {
    r.total_seconds = SecondsSince(t_run);
    return r;
  }

  r.segmentation = cache->Get<SegmentationStage>(
      kSegmentation, keys.segmentation, [&] { return MakeSegmentation(s, *r.poses, *r.frames, keys.segmentation, o); }, &hit);
  record("segmentation", hit ? 0.0 : r.segmentation->seconds, hit);
  // Detection walks the frames' erosion trees, which rows that differ only in delta_s_px or
  // delta_n_px share; its time includes building them when they were not cached.
  r.detection = cache->Get<DetectionStage>(
      kDetection, keys.detection,
      [&] {
        const auto t0 = std::chrono::steady_clock::now();
        bool erosion_hit = false;
        const auto erosion = cache->Get<ErosionStage>(
            kErosion, keys.erosion,
            [&] {
              const auto t1 = std::chrono::steady_clock::now();
              auto e = std::make_shared<ErosionStage>();
              e->key = keys.erosion;
              e->trees = BuildErosionTrees(r.poses->sweep, r.segmentation->output.masks, s.pipeline);
              e->seconds = SecondsSince(t1);
              return std::shared_ptr<const ErosionStage>(e);
            },
            &erosion_hit);
        auto d = std::make_shared<DetectionStage>();
        d->key = keys.detection;
        d->detections = DetectAllFrames(erosion->trees, s.pipeline);
        d->seconds = SecondsSince(t0);
        return std::shared_ptr<const DetectionStage>(d);
      },
      &hit);
  record("detection", hit ? 0.0 : r.detection->seconds, hit);

  auto t0 = std::chrono::steady_clock::now();
  const TypingEvidence evidence =
      TypingEvidenceOf(s, *r.poses, *r.frames, r.segmentation->output.masks, r.detection->detections);
  r.pipeline = RunPipelineOnDetections(r.poses->sweep, r.detection->detections, s.pipeline, evidence,
                                       hit ? 0.0 : r.detection->seconds * 1e3);
  record("pipeline", SecondsSince(t0), false);
  t0 = std::chrono::steady_clock::now();
  r.score = ScoreDetections(r.pipeline.bifurcations.bifurcations, r.truth, &r.extent, s.scoring);
  if (s.pipeline.vessel_typing != VesselTypingMode::kNone) r.score.typing_accuracy = r.pipeline.typing_score.accuracy;
  record("scoring", SecondsSince(t0), false);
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
