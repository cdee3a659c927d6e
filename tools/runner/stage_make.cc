#include "tools/runner/stage_make.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "pipeline/core/check.h"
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

// What every frame of a sweep is rendered with (MakeFrames): the synthesizer, the realism's
// look-alikes (once per anatomy) and the trees' flow for colour Doppler. A frame's bytes depend
// on its pose, time, force and index only, so frames can be rendered in any order.
class FrameRenderer {
 public:
  FrameRenderer(const Scenario& s, const AnatomyStage& anatomy, const PoseStage& poses, const RunOptions& o)
      : s_(s), anatomy_(anatomy), poses_(poses), sim_(s.probe, s.ultrasound, s.seed), realism_(s.ultrasound.realism) {
    options_.envelope = o.keep_envelope;
    options_.mask = true;
    options_.native = o.keep_native;
    if (realism_.enabled)
      lookalikes_ = PlaceLookalikes(*anatomy.phantom, realism_.lookalikes, s.ultrasound.vessel_wall_mm * 1e-3, s.seed);
    // Colour Doppler (ultrasound.doppler): the flow of the anatomy's trees; the B-mode is not touched.
    if (s.ultrasound.doppler.enabled)
      flow_ = std::make_unique<const TreeFlowField>(anatomy.drawn.scene, s.ultrasound.doppler.flow, realism_.pulsation,
                                                    realism_.enabled && realism_.pulsation.enabled);
  }

  bool doppler() const { return flow_ != nullptr; }

  // Frame k: its B-mode, label mask (and envelope, native image when kept).
  void Render(int k, BModeWorkspace* workspace, BModeFrame* frame) const {
    const uint64_t index = static_cast<uint64_t>(poses_.sweep.frames[k].frame);
    if (!realism_.enabled) {
      sim_.Render(*anatomy_.acoustic, poses_.X_LI[k], index, options_, workspace, frame);
      return;
    }
    // The lumen deformation of the frame from its time and contact force (robot: MuJoCo's;
    // straight sweep: the configured force).
    const double force_n = k < static_cast<int>(poses_.contact_force_n.size())
                               ? poses_.contact_force_n[k]
                               : StraightSweepForce(realism_.compression, poses_.sweep.frames[k].time_s);
    const FrameDeformation def = ComputeFrameDeformation(*anatomy_.phantom, realism_, poses_.X_LI[k],
                                                         poses_.sweep.frames[k].time_s, force_n,
                                                         s_.probe.aperture_width_mm * 1e-3);
    const RealisticScene scene(*anatomy_.acoustic, lookalikes_, def);
    sim_.Render(scene, poses_.X_LI[k], index, options_, workspace, frame);
  }

  // Frame k's colour Doppler velocity from its label mask (CV_32FC1).
  cv::Mat Doppler(int k, const cv::Mat& labels) const {
    return SimulateDoppler(s_.ultrasound.doppler, sim_.geometry(), labels, poses_.X_LI[k], *flow_,
                           poses_.sweep.frames[k].time_s, s_.seed, static_cast<uint64_t>(poses_.sweep.frames[k].frame))
        .velocity;
  }

 private:
  const Scenario& s_;
  const AnatomyStage& anatomy_;
  const PoseStage& poses_;
  const BModeSimulator sim_;
  const RealismConfig& realism_;
  RenderOptions options_;
  Lookalikes lookalikes_;
  std::unique_ptr<const TreeFlowField> flow_;
};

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
