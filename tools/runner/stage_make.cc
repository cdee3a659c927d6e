#include "tools/runner/stage_make.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "pipeline/core/check.h"
#include "pipeline/core/command.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/image_io.h"
#include "pipeline/method/pipeline.h"
#include "sim/robot/scan_simulator.h"
#include "sim/ultrasound/doppler.h"
#include "sim/ultrasound/phantom_flow.h"
#include "sim/ultrasound/probe_pose.h"
#include "sim/ultrasound/realism.h"
#include "sim/ultrasound/realistic_scene.h"
#include "tools/runner/anatomy_cache.h"
#include "tools/runner/scan_calibration.h"
#include "tools/runner/frame_renderer.h"
#include "tools/runner/scan_summary.h"

namespace bifurc {

namespace {

using internal::SecondsSince;

// Mean distance between consecutive true image planes (0 for fewer than two).
double MeanFrameSpacing(const std::vector<Eigen::Isometry3d>& X_WI) {
  if (X_WI.size() < 2) return 0;
  double sum = 0;
  for (size_t i = 1; i < X_WI.size(); ++i) sum += (X_WI[i].translation() - X_WI[i - 1].translation()).norm();
  return sum / static_cast<double>(X_WI.size() - 1);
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

PipelineResult RunBifurc(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                         const SegmentationStage& segmentation, const DetectionStage& detection, double detection_ms) {
  const TypingEvidence evidence = TypingEvidenceOf(s, poses, frames, segmentation.output.masks, detection.detections);
  return RunPipelineOnDetections(poses.sweep, detection.detections, s.pipeline, evidence, detection_ms);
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

namespace {

// Runs work(j) for j in [0, jobs), j = 0 on this thread, and waits for all; rethrows the first
// exception any of them threw.
void RunWorkers(int jobs, const std::function<void(int)>& work) {
  std::vector<std::thread> threads;
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&](int j) {
    try {
      work(j);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  for (int j = 1; j < jobs; ++j) threads.emplace_back(guarded, j);
  guarded(0);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::shared_ptr<const FrameStage> MakeFrames(const Scenario& s, const AnatomyStage& anatomy,
                                             const PoseStage& poses, const RunOptions& o, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto fs = std::make_shared<FrameStage>();
  fs->key = key;
  const FrameRenderer renderer(s, anatomy, poses, o);
  const int n = static_cast<int>(poses.X_LI.size());
  fs->bmode.resize(n);
  fs->labels.resize(n);
  if (o.keep_envelope) fs->envelope.resize(n);
  if (o.keep_native) fs->native.resize(n);
  if (renderer.doppler()) fs->doppler.resize(n);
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
    if (renderer.doppler()) fs->doppler = ImageSlab(fs->doppler.size(), frame.mask.rows, frame.mask.cols, CV_32FC1);
  };
  // Frames in parallel, frame k on worker k mod jobs: the bytes do not depend on the job count.
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min(o.jobs > 0 ? o.jobs : hw, n));
  std::vector<BModeWorkspace> workspaces(jobs);
  std::atomic<size_t> rendered{0};
  RunWorkers(jobs, [&](int j) {
    BModeFrame frame;
    for (int k = j; k < n; k += jobs) {
      if (o.cancel && o.cancel->load()) throw RunCancelled();
      renderer.Render(k, &workspaces[j], &frame);
      std::call_once(slabs, allocate, frame);
      into(fs->bmode, k, frame.bmode);
      into(fs->labels, k, frame.mask);
      if (renderer.doppler()) into(fs->doppler, k, renderer.Doppler(k, fs->labels[k]));
      if (o.keep_envelope) into(fs->envelope, k, frame.envelope);
      if (o.keep_native) into(fs->native, k, frame.bmode_native);
      if (o.on_progress) o.on_progress("frames", ++rendered, static_cast<size_t>(n));
    }
  });
  for (const BModeWorkspace& w : workspaces) {
    for (int st = 0; st < BModeTimings::kNumStages; ++st) fs->timings.seconds[st] += w.timings.seconds[st];
    fs->timings.frames += w.timings.frames;
  }
  fs->truth_L = anatomy.truth_L;
  fs->artery_ids = anatomy.artery_ids;
  fs->label_info = PhantomLabelsJson(*anatomy.phantom);
  fs->lookalikes = renderer.lookalikes().ellipsoids;
  fs->seconds = SecondsSince(t0);
  return fs;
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
  // What the backends from outside also get (segmentation_command.h).
  in.name = o.name.empty() ? "sweep-seed" + std::to_string(s.seed) : o.name;
  for (const SweepFrame& f : poses.sweep.frames) in.frame_numbers.push_back(f.frame);
  in.sweep = &poses.sweep;
  in.external = o.segmenter;
  in.cancel = o.cancel;
  std::function<void(size_t, size_t)> on_frame;
  if (o.on_progress) on_frame = [&o](size_t done, size_t total) { o.on_progress("segmentation", done, total); };
  try {
    seg->output = Segment(s.segmentation, in, on_frame);
  } catch (const CommandCancelled&) {
    throw RunCancelled();  // RunOptions::cancel was set while the command ran
  }
  std::vector<cv::Mat> exact;
  exact.reserve(frames.labels.size());
  for (const cv::Mat& l : frames.labels)
    exact.push_back(ExactVesselMask(l, s.segmentation.classes, frames.artery_ids));
  seg->quality = EvaluateSegmentation(seg->output.masks, exact);
  seg->seconds = SecondsSince(t0);
  return seg;
}


std::shared_ptr<const MethodStage> MakeMethod(const Scenario& s, const PoseStage& poses, const FrameStage& frames,
                                              const SegmentationStage& segmentation, const std::vector<double>& forces,
                                              uint64_t key, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto m = std::make_shared<MethodStage>();
  m->key = key;
  // The recorded sweep a robot would have written: reported poses, B-mode, the segmentation,
  // colour Doppler when simulated, the force when recorded; no truth.
  MethodInput in;
  in.sweep = poses.sweep;
  for (size_t k = 0; k < in.sweep.frames.size() && k < forces.size(); ++k) in.sweep.frames[k].force_n = forces[k];
  in.bmode = frames.bmode;
  in.masks = segmentation.output.masks;
  in.doppler = frames.doppler;
  in.external = o.method;
  in.cancel = o.cancel;
  try {
    m->predictions = RunOutsideMethod(s.method, in);
  } catch (const CommandCancelled&) {
    throw RunCancelled();
  }
  if (o.method != nullptr) m->function = o.method->name;
  m->seconds = SecondsSince(t0);
  return m;
}

std::shared_ptr<const ErosionStage> MakeErosion(const Scenario& s, const PoseStage& poses,
                                                const SegmentationStage& segmentation, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto e = std::make_shared<ErosionStage>();
  e->key = key;
  e->trees = BuildErosionTrees(poses.sweep, segmentation.output.masks, s.pipeline);
  e->seconds = SecondsSince(t0);
  return e;
}

std::shared_ptr<DetectionStage> MakeDetection(const Scenario& s, const ErosionStage& erosion, uint64_t key) {
  const auto t0 = std::chrono::steady_clock::now();
  auto d = std::make_shared<DetectionStage>();
  d->key = key;
  d->detections = DetectAllFrames(erosion.trees, s.pipeline);
  d->seconds = SecondsSince(t0);
  return d;
}

}  // namespace bifurc
