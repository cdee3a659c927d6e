#pragma once
/// @file
/// What the binding files of the `bifurc._bifurc` extension share (docs/python.md): value
/// conversions between the C++ library and Python (JSON documents, config structs, YAML
/// documents, numpy arrays), the scenario as Python holds it, and Job, which runs a long call on
/// a worker thread while the calling thread keeps Python responsive (progress callbacks,
/// KeyboardInterrupt, cancellation).
///
/// Threading: the worker never touches a Python object and never holds the GIL; every Python
/// object is made or called on the calling thread with the GIL held.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "pipeline/method/pipeline.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"
#include "tools/runner/scenario.h"

namespace bifurc::python {

namespace py = pybind11;

// --- Values ---------------------------------------------------------------------------------

/// A JSON document as Python values (dict, list, str, int, float, bool, None). Doubles keep
/// their exact value, so json.dumps of the result equals json.dumps(json.load(file)) of the
/// document as a file.
py::object JsonToPython(const nlohmann::json& j);

/// A Python value (dict, list, tuple, str, bool, int, float, None) as a YAML node: a scenario
/// given as a dict. Numbers are written in the shortest form that reads back exactly.
/// @throws InputError naming `path` for other types.
YAML::Node YamlFromPython(py::handle value, const std::string& path);

/// Visits a config struct (its Serialize) into a Python dict with typed values: numbers as
/// float or int, enums as their names, lists, nested dicts.
using bifurc::internal::IsList;  // pipeline/core/yaml_archive.h

class PyWriter {
 public:
  /// Ranges only matter for readers; writers visit a struct's fields without them.
  static Range ParentRange() { return {}; }
  template <typename T>
  static py::dict Write(const T& value) {
    PyWriter w;
    const_cast<T&>(value).Serialize(&w);
    return w.dict_;
  }
  template <typename T>
  void Visit(const char* key, T* value, const char* = "", Range = Range::Any()) {
    dict_[key] = ToPy(*value);
  }
  template <typename T>
  static py::object ToPy(const T& v) {
    if constexpr (std::is_enum_v<T>) {
      return py::str(EnumName(v));
    } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, uint64_t> ||
                         std::is_same_v<T, double> || std::is_same_v<T, std::string>) {
      return py::cast(v);
    } else if constexpr (IsList<T>::value) {
      py::list out;
      for (const auto& x : v) out.append(ToPy(x));
      return std::move(out);
    } else {
      return Write(v);
    }
  }

 private:
  py::dict dict_;
};

/// The same flattened to dotted keys as `bifurc keys` lists them (nested structs recursed,
/// lists of structs kept as lists of dicts): {"pipeline.delta_s_px": 5.0, ...}.
class PyFlatWriter {
 public:
  /// Ranges only matter for readers; writers visit a struct's fields without them.
  static Range ParentRange() { return {}; }
  template <typename T>
  static void Write(const T& value, const std::string& prefix, py::dict* out) {
    PyFlatWriter w{prefix, out};
    const_cast<T&>(value).Serialize(&w);
  }
  template <typename T>
  void Visit(const char* key, T* value, const char* = "", Range = Range::Any()) {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if constexpr (bifurc::internal::IsConfigStruct<T>()) {
      Write(*value, path, out_);
    } else {
      (*out_)[py::str(path)] = PyWriter::ToPy(*value);
    }
  }

 private:
  PyFlatWriter(std::string prefix, py::dict* out) : prefix_(std::move(prefix)), out_(out) {}
  std::string prefix_;
  py::dict* out_;
};

// --- Arrays ---------------------------------------------------------------------------------

/// Frames of one type and size (CV_8UC1, CV_16UC1 or CV_32FC1) as an N x H x W array: a
/// view without a copy when they lie in one block (ImageSlab: a run's frames, labels,
/// envelopes and Doppler) and `owner` keeps it alive, else stacked into a new array (one
/// copy). The view is read-only unless `writable` (memory that only the array's holder sees,
/// such as a training stream's anatomy). `scale` divides the values (1: as they are; another
/// value always copies). An empty list gives a 0 x 0 x 0 array of `empty_type`.
py::array StackFrames(const std::vector<cv::Mat>& frames, int empty_type, int scale = 1,
                      py::handle owner = py::handle(), bool writable = false);

/// A read-only N x 4 x 4 float64 view (no copy) of N poses whose 4x4 column-major matrices
/// start at `first` and follow each other every `stride_bytes`, kept alive by `owner`.
py::array PosesView(const Eigen::Isometry3d* first, size_t n, size_t stride_bytes, py::handle owner);

/// A read-only view (no copy) of contiguous memory kept alive by `owner`.
template <typename T>
py::array ReadOnlyView(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array_t<T> a(shape, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return std::move(a);
}

/// A new 1-D array holding `v`.
template <typename T>
py::array_t<T> ArrayOf(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// A new 1-D bool array from 0/1 bytes.
inline py::array_t<bool> BoolArrayOf(const std::vector<uint8_t>& v) {
  py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
  bool* out = a.mutable_data();
  for (size_t i = 0; i < v.size(); ++i) out[i] = v[i] != 0;
  return a;
}

/// A new 4 x 4 array of a pose.
py::array Matrix4(const Eigen::Isometry3d& X);

/// N x 4 x 4 poses (metres) from an array-like; `what` names it in messages.
std::vector<Eigen::Isometry3d> PosesFromPython(py::handle poses, const std::string& what);

/// Wraps each frame of a C-contiguous N x H x W uint8 or uint16 array as a cv::Mat header over
/// its memory (no copy; the array must outlive the headers and not change meanwhile).
/// @throws InputError naming `what` for another dtype, rank or layout.
std::vector<cv::Mat> FramesFromArray(const py::array& frames, const std::string& what);

// --- Pipeline results as tables ------------------------------------------------------------

/// tracks.csv as columns (numpy arrays): track, source_track, frame, time_s, x_mm, y_mm, z_mm,
/// depth_mm, interpolated (docs/outputs.md).
py::dict TracksTable(const RecordedSweep& sweep, const PipelineResult& result);

/// detections.csv as columns: frame, time_s, u_px, v_px, radius_px, label, erosion_iterations,
/// converged, x_mm, y_mm, z_mm.
py::dict DetectionsTable(const RecordedSweep& sweep, const PipelineResult& result);

/// The sweep's reported probe poses X_WP as a read-only N x 4 x 4 view kept alive by `owner`.
py::array ReportedPoses(const RecordedSweep& sweep, py::handle owner);

/// The sweep's frame numbers and times, pixel spacing, image size, X_PI and time offset.
py::dict SweepArrays(const RecordedSweep& sweep);

// --- The scenario as Python holds it --------------------------------------------------------

/// A resolved scenario with where it came from, so that more overrides can be applied later.
struct PyScenario {
  Scenario value;
  std::string name;                    ///< the file, or "<dict>": named in messages and result.json
  bool from_file = false;              ///< else a dict, kept in `root`
  YAML::Node root;                     ///< a dict's document before overrides
  std::vector<std::string> overrides;  ///< KEY=VALUE, in order
};

/// Loads a scenario file with overrides (LoadScenario: the CLI's messages).
PyScenario LoadPyScenario(const std::string& path, const std::vector<std::string>& overrides);

/// A scenario from a dict (messages name `name`).
PyScenario PyScenarioFromDict(py::handle dict, const std::string& name, const std::vector<std::string>& overrides);

/// `base` with more overrides after its own.
PyScenario WithOverrides(const PyScenario& base, const std::vector<std::string>& more);

// --- Long calls -----------------------------------------------------------------------------

/// The shared state of one long call: a cancellation flag for the worker and a queue of
/// progress events (JSON) for the calling thread.
class Job {
 public:
  std::atomic<bool> cancel{false};
  /// From the worker: an event for the progress callback.
  void Post(nlohmann::json event);
  /// From the worker: the work has ended.
  void Finish();
  /// From the caller (GIL released): waits up to `ms` for events or the end; takes the events.
  bool Wait(int ms, std::deque<nlohmann::json>* events);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<nlohmann::json> events_;
  bool done_ = false;
};

/// The calling thread's side of a long call: until `job` finishes, waits with the GIL
/// released, hands events to `progress` (None: none) and checks for signals every 50 ms. A
/// KeyboardInterrupt, or an exception the callback raises, sets job->cancel; the worker is then
/// waited for and the Python exception raised. Returns normally when the work ended and no
/// Python exception is pending.
void Supervise(Job* job, const py::object& progress);

/// Runs `work(Job&)` on a worker thread under Supervise and returns its value; an exception of
/// the work is rethrown here (InputError becomes bifurc.InputError).
template <typename F>
auto RunJob(const py::object& progress, F&& work) -> decltype(work(std::declval<Job&>())) {
  using R = decltype(work(std::declval<Job&>()));
  Job job;
  std::optional<std::conditional_t<std::is_void_v<R>, bool, R>> value;
  std::exception_ptr error;
  std::thread worker([&]() {
    try {
      if constexpr (std::is_void_v<R>) {
        work(job);
        value.emplace(true);
      } else {
        value.emplace(work(job));
      }
    } catch (...) {
      error = std::current_exception();
    }
    job.Finish();
  });
  try {
    Supervise(&job, progress);
  } catch (...) {
    job.cancel = true;
    {
      py::gil_scoped_release release;
      worker.join();
    }
    throw;
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (error) std::rethrow_exception(error);
  if constexpr (!std::is_void_v<R>) return std::move(*value);
}

// --- Registration (one function per binding file) ---------------------------------------------

void BindRun(py::module_& m);
void BindDetect(py::module_& m);
void BindPhantom(py::module_& m);
void BindBatch(py::module_& m);
void BindStream(py::module_& m);

}  // namespace bifurc::python
