/// @file
/// bifurc.Stream (docs/python.md, "Training stream"): labelled frames from fresh anatomies,
/// simulated by the runner (tools/runner/runner.h, up to the frames) on background threads while
/// Python consumes the previous ones.
///
/// The stream is a list of anatomies by scenario seed: seed_start, seed_start + seed_step, ...
/// (`count` of them, or unbounded). Anatomy with seed S is the base scenario with `set`, then
/// the randomised keys drawn by IndependentSample(params, key_seed, S) (tools/studies/sweep_spec.h),
/// then `seed=S`, then (straight sweeps) the frame rate that gives frames_per_anatomy frames
/// over the sweep. So its frames are a function of (base, set, params, key_seed, S,
/// frames_per_anatomy) only: the same whatever the thread count, the prefetch depth, or which
/// DataLoader worker asks for it; shards with disjoint seeds give disjoint anatomies.
///
/// Threads: `threads` producers each simulate whole anatomies (RunOptions::jobs = 1: one
/// core each, so that the single-threaded meshing of one anatomy overlaps another's rendering),
/// at most `prefetch` anatomies ahead of the consumer. They never touch Python.

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "pipeline/segmentation/segmentation.h"
#include "tools/python/binding.h"
#include "tools/runner/runner.h"
#include "tools/studies/sweep_spec.h"

namespace bifurc::python {

namespace {

// The stream's definition (everything its frames depend on, and how it is produced).
struct StreamSpec {
  PyScenario base;
  std::vector<ParamSpec> params;
  uint64_t key_seed = 1;
  uint64_t seed_start = 1;
  uint64_t seed_step = 1;
  int64_t count = -1;  ///< anatomies; < 0: unbounded
  int frames_per_anatomy = 100;
  int threads = 0;   ///< producers; 0: all cores
  int prefetch = 0;  ///< anatomies ahead of the consumer; 0: 2 x threads
  bool skip_invalid = false;
};

// One simulated anatomy (or why it could not be).
struct StreamItem {
  uint64_t seed = 0;
  std::vector<std::string> overrides;  ///< the drawn keys, KEY=VALUE
  std::shared_ptr<const FrameStage> frames;
  std::shared_ptr<const PoseStage> poses;
  std::vector<cv::Mat> masks;  ///< binary 0/1 for segmentation.classes
  std::string classes;
  std::vector<StageTime> timing;  ///< of the anatomy's run (seconds per stage)
  nlohmann::json truth;           ///< ground_truth.json's document (RunGroundTruthJson)
  std::exception_ptr error;
  bool skipped = false;  ///< an InputError with skip_invalid
  std::string skip_reason;
};

class Stream {
 public:
  explicit Stream(StreamSpec spec) : spec_(std::move(spec)) {
    if (spec_.frames_per_anatomy < 2)
      throw InputError("frames_per_anatomy: must be at least 2 (got " + std::to_string(spec_.frames_per_anatomy) + ")");
    if (spec_.seed_step < 1) throw InputError("seed_step: must be at least 1 (got 0)");
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads_ = spec_.threads > 0 ? spec_.threads : hw;
    if (spec_.count >= 0) threads_ = static_cast<int>(std::max<int64_t>(1, std::min<int64_t>(threads_, spec_.count)));
    window_ = spec_.prefetch > 0 ? spec_.prefetch : 2 * threads_;
    // A dict's document is read by every producer: parsed from its own text, not shared.
    if (!spec_.base.from_file) base_text_ = EmitYaml(spec_.base.root);
    // The first anatomy's scenario here, so that a bad key is raised by the constructor.
    ScenarioOf(spec_.seed_start, nullptr);
    for (int t = 0; t < threads_; ++t) workers_.emplace_back([this] { Produce(); });
  }
  ~Stream() {
    Cancel();
    Close();
  }

  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    for (std::thread& t : workers_)
      if (t.joinable()) t.join();
    workers_.clear();
  }

  // The next anatomy (GIL released while waiting; KeyboardInterrupt raised from here).
  std::shared_ptr<StreamItem> Next() {
    while (true) {
      if (spec_.count >= 0 && static_cast<int64_t>(consumed_) >= spec_.count) throw py::stop_iteration();
      std::shared_ptr<StreamItem> item;
      {
        py::gil_scoped_release release;
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait_for(lock, std::chrono::milliseconds(50), [&] { return ready_.count(consumed_) > 0 || stop_; });
        if (stop_ && ready_.count(consumed_) == 0) {
          lock.unlock();
          item = nullptr;
        } else if (ready_.count(consumed_)) {
          item = ready_[consumed_];
          ready_.erase(consumed_);
          ++consumed_;
        }
      }
      cv_.notify_all();
      if (item) {
        if (item->error) std::rethrow_exception(item->error);
        return item;
      }
      if (stop_) throw py::stop_iteration();
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }

  // Stops a running simulation too (Close alone lets it finish).
  void Cancel() { cancel_ = true; }

  int threads() const { return threads_; }
  int window() const { return static_cast<int>(window_); }

  // The scenario of the anatomy with seed `seed`; its drawn keys in `*drawn`.
  Scenario ScenarioOf(uint64_t seed, std::vector<std::string>* drawn) const {
    std::vector<std::string> overrides = spec_.base.overrides;
    const std::vector<std::string> values = IndependentSample(spec_.params, spec_.key_seed, seed);
    std::vector<std::string> keys;
    for (size_t p = 0; p < spec_.params.size(); ++p) keys.push_back(spec_.params[p].key + "=" + values[p]);
    overrides.insert(overrides.end(), keys.begin(), keys.end());
    overrides.push_back("seed=" + std::to_string(seed));
    Scenario s = spec_.base.from_file ? LoadScenario(spec_.base.name, overrides)
                                      : ScenarioFromYaml(YAML::Load(base_text_), spec_.base.name, overrides);
    // frames_per_anatomy frames over a straight sweep: n = floor(duration * rate) + 1 (runner).
    if (s.scan.poses == ScanPoses::kStraight)
      s.scan.frame_rate_hz = (spec_.frames_per_anatomy - 0.5) * s.scan.speed_mm_s / s.scan.length_mm;
    if (drawn) *drawn = keys;
    return s;
  }

 private:
  void Produce() {
    while (true) {
      uint64_t job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] {
          return stop_ || (next_job_ < consumed_ + window_ &&
                           (spec_.count < 0 || static_cast<int64_t>(next_job_) < spec_.count));
        });
        if (stop_) return;
        job = next_job_++;
      }
      auto item = std::make_shared<StreamItem>();
      item->seed = spec_.seed_start + job * spec_.seed_step;
      try {
        const Scenario s = ScenarioOf(item->seed, &item->overrides);
        RunOptions o;
        o.jobs = 1;
        o.until = RunUntil::kFrames;
        o.cancel = &cancel_;
        const RunResult r = RunScenario(s, o);
        item->frames = r.frames;
        item->poses = r.poses;
        item->classes = EnumName(s.segmentation.classes);
        item->timing = r.timing;
        item->truth = RunGroundTruthJson(r);  // computed by the anatomy stage anyway
        // The 0/1 masks in one block too, so that they reach numpy without a copy.
        const std::vector<cv::Mat>& labels = r.frames->labels;
        if (!labels.empty()) item->masks = ImageSlab(labels.size(), labels[0].rows, labels[0].cols, CV_8UC1);
        for (size_t k = 0; k < labels.size(); ++k) {
          cv::Mat& mask = item->masks[k];
          mask = ExactVesselMask(labels[k], s.segmentation.classes, r.frames->artery_ids) / 255;  // in place
          BIFURC_CHECK(mask.data == item->masks[0].data + k * mask.total());
        }
      } catch (const RunCancelled&) {
        return;
      } catch (const InputError& e) {
        if (spec_.skip_invalid) {
          item->skipped = true;
          item->skip_reason = e.what();
        } else {
          item->error = std::current_exception();
        }
      } catch (...) {
        item->error = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ready_[job] = std::move(item);
      }
      cv_.notify_all();
    }
  }

  StreamSpec spec_;
  std::string base_text_;
  int threads_ = 1;
  uint64_t window_ = 2;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::atomic<bool> cancel_{false};
  uint64_t next_job_ = 0;  ///< the next job a producer takes
  uint64_t consumed_ = 0;  ///< the next job the consumer takes
  std::map<uint64_t, std::shared_ptr<StreamItem>> ready_;
};

py::dict ItemDict(const std::shared_ptr<StreamItem>& held) {
  const StreamItem& item = *held;
  py::dict d;
  d["seed"] = item.seed;
  d["overrides"] = item.overrides;
  d["skipped"] = item.skipped;
  if (item.skipped) {
    d["reason"] = item.skip_reason;
    return d;
  }
  const FrameStage& f = *item.frames;
  // The stacks are views of the anatomy's own blocks (no copy), kept alive by this capsule.
  // They are writable, as copies were: after Next() only this dict's arrays see the item (its
  // run had a stage cache of its own), and torch.from_numpy warns on read-only arrays.
  const py::capsule owner(new std::shared_ptr<StreamItem>(held),
                          [](void* p) { delete static_cast<std::shared_ptr<StreamItem>*>(p); });
  d["images"] = StackFrames(f.bmode, CV_8UC1, 1, owner, true);
  d["masks"] = StackFrames(item.masks, CV_8UC1, 1, owner, true);
  d["labels"] = StackFrames(f.labels, CV_16UC1, 1, owner, true);
  d["classes"] = item.classes;
  py::dict times;
  for (const StageTime& t : item.timing) times[py::str(t.stage)] = t.seconds;
  d["times"] = times;
  // The renderer's own split of the frames stage (BModeTimings, summed over the frames).
  py::dict render;
  for (int st = 0; st < BModeTimings::kNumStages; ++st) render[BModeTimings::Name(st)] = f.timings.seconds[st];
  d["render_times"] = render;
  d["artery_ids"] = f.artery_ids;
  d["ground_truth"] = JsonToPython(item.truth);
  const RecordedSweep& sweep = item.poses->sweep;
  std::vector<int> frame;
  std::vector<double> time_s;
  for (const SweepFrame& s : sweep.frames) {
    frame.push_back(s.frame);
    time_s.push_back(s.time_s);
  }
  d["frame"] = ArrayOf(frame);
  d["time_s"] = ArrayOf(time_s);
  d["pixel_spacing_mm"] = py::make_tuple(sweep.header.pixel_spacing_mm[0], sweep.header.pixel_spacing_mm[1]);
  py::array_t<double> poses({static_cast<py::ssize_t>(item.poses->X_WI.size()), py::ssize_t(4), py::ssize_t(4)});
  for (size_t i = 0; i < item.poses->X_WI.size(); ++i)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) poses.mutable_at(i, r, c) = item.poses->X_WI[i].matrix()(r, c);
  d["poses_true"] = poses;
  return d;
}

}  // namespace

void BindStream(py::module_& m) {
  py::class_<Stream>(m, "_Stream", "Anatomies of a training stream (use bifurc.stream)")
      .def(py::init([](const PyScenario& base, const std::vector<std::string>& params, uint64_t key_seed,
                       uint64_t seed_start, uint64_t seed_step, int64_t count, int frames_per_anatomy, int threads,
                       int prefetch, bool skip_invalid) {
             StreamSpec spec;
             spec.base = base;
             for (const std::string& p : params) spec.params.push_back(ParseParam(p));
             spec.key_seed = key_seed;
             spec.seed_start = seed_start;
             spec.seed_step = seed_step;
             spec.count = count;
             spec.frames_per_anatomy = frames_per_anatomy;
             spec.threads = threads;
             spec.prefetch = prefetch;
             spec.skip_invalid = skip_invalid;
             return std::make_unique<Stream>(std::move(spec));
           }),
           py::arg("base"), py::arg("params"), py::arg("key_seed"), py::arg("seed_start"), py::arg("seed_step"),
           py::arg("count"), py::arg("frames_per_anatomy"), py::arg("threads"), py::arg("prefetch"),
           py::arg("skip_invalid"))
      .def("next_anatomy", [](Stream& s) { return ItemDict(s.Next()); })
      .def("close",
           [](Stream& s) {
             s.Cancel();
             py::gil_scoped_release release;
             s.Close();
           })
      .def("scenario_yaml",
           [](const Stream& s, uint64_t seed) { return ScenarioToYaml(s.ScenarioOf(seed, nullptr)); },
           py::arg("seed"))
      .def_property_readonly("threads", &Stream::threads)
      .def_property_readonly("prefetch", &Stream::window);
}

}  // namespace bifurc::python
