/// @file
/// Methods and segmentations from Python (docs/your-method.md): `segmenter=fn` and `method=fn`
/// of bifurc.run, bifurc.suite and bifurc.detect_arrays as the library's ExternalSegmenter and
/// ExternalMethod (the backends `python`), and bifurc.score. The library calls the functions
/// from its worker thread; each call takes the GIL for as long as the function runs and its
/// arguments and result are converted, and gives it back after: the rest of the run goes on
/// without it. An exception the function raises propagates to the caller of bifurc.run.

#include <atomic>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/strict_json.h"
#include "pipeline/method/outside_method.h"
#include "pipeline/scoring/truth.h"
#include "tools/python/binding.h"
#include "tools/runner/recorded_detect.h"

namespace bifurc::python {

namespace {

std::atomic<uint64_t> g_calls{0};

// The function's name for messages and result.json: module.qualname.
std::string FunctionName(const py::object& fn) {
  std::string name;
  if (py::hasattr(fn, "__module__") && !fn.attr("__module__").is_none()) name = py::str(fn.attr("__module__")).cast<std::string>() + ".";
  if (py::hasattr(fn, "__qualname__")) name += py::str(fn.attr("__qualname__")).cast<std::string>();
  else name += py::repr(fn).cast<std::string>();
  return name;
}

// A stage-key identity for this call's function: its name, its object and a count of calls, so
// that no output of another call (or another function at the same address) is reused.
std::string TokenOf(const py::object& fn, const std::string& name) {
  return "python:" + name + "@" + std::to_string(reinterpret_cast<uintptr_t>(fn.ptr())) + "#" +
         std::to_string(++g_calls);
}

// One mask of what a segmenter returned, as a cv::Mat owning its pixels (any dtype: the
// library's check names a wrong one).
cv::Mat MaskOf(const py::array& a, const std::string& what) {
  if (a.ndim() != 2) throw InputError(what + ": must be an H x W array (got " + std::to_string(a.ndim()) + " dimensions)");
  const py::dtype dt = a.dtype();
  int type = -1;
  if (dt.is(py::dtype::of<bool>()) || dt.is(py::dtype::of<uint8_t>())) type = CV_8UC1;
  else if (dt.is(py::dtype::of<uint16_t>())) type = CV_16UC1;
  else if (dt.is(py::dtype::of<int8_t>())) type = CV_8SC1;
  else if (dt.is(py::dtype::of<int16_t>())) type = CV_16SC1;
  else if (dt.is(py::dtype::of<int32_t>())) type = CV_32SC1;
  else if (dt.is(py::dtype::of<float>())) type = CV_32FC1;
  else if (dt.is(py::dtype::of<double>())) type = CV_64FC1;
  else
    throw InputError(what + ": must be a single-channel 8- or 16-bit image, non-zero = vessel (got dtype " +
                     py::str(py::handle(dt)).cast<std::string>() + ")");
  // C-contiguous pixels (bool as 0/1 bytes). Not a default-constructed py::array, which is an
  // empty 1-D array rather than none.
  const py::array c = dt.is(py::dtype::of<bool>())
                          ? py::array(py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(a))
                          : py::array::ensure(a, py::array::c_style);
  if (!c) throw InputError(what + ": cannot be read as a C-contiguous array");
  const cv::Mat view(static_cast<int>(c.shape(0)), static_cast<int>(c.shape(1)), type, const_cast<void*>(c.data()));
  return view.clone();
}

std::vector<cv::Mat> MasksOf(const py::object& result, const std::string& name) {
  const std::string who = "segmenter " + name;
  std::vector<cv::Mat> masks;
  if (py::isinstance<py::array>(result)) {
    const py::array a = py::reinterpret_borrow<py::array>(result);
    if (a.ndim() != 3)
      throw InputError(who + ": must return an N x H x W array or a list of N H x W arrays (got an array of " +
                       std::to_string(a.ndim()) + " dimensions)");
    for (py::ssize_t k = 0; k < a.shape(0); ++k)
      masks.push_back(MaskOf(py::reinterpret_borrow<py::array>(a[py::int_(k)]), who + ": mask " + std::to_string(k)));
    return masks;
  }
  if (py::isinstance<py::list>(result) || py::isinstance<py::tuple>(result)) {
    size_t k = 0;
    for (py::handle item : result) {
      const std::string what = who + ": mask " + std::to_string(k++);
      if (!py::isinstance<py::array>(item)) throw InputError(what + ": must be a numpy array (got " + py::repr(item).cast<std::string>().substr(0, 60) + ")");
      masks.push_back(MaskOf(py::reinterpret_borrow<py::array>(item), what));
    }
    return masks;
  }
  throw InputError(who + ": must return an N x H x W array or a list of N H x W arrays (got " +
                   Printable(py::repr(result).cast<std::string>(), 60) + ")");
}

// The poses, times and geometry of a sweep as the functions get them (read_sweep's names).
void AddSweep(const RecordedSweep& sweep, py::dict* d) {
  py::dict s = SweepArrays(sweep);
  for (auto item : s) (*d)[item.first] = item.second;
  py::array_t<double> poses({static_cast<py::ssize_t>(sweep.frames.size()), py::ssize_t(4), py::ssize_t(4)});
  std::vector<double> force;
  for (size_t i = 0; i < sweep.frames.size(); ++i) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) poses.mutable_at(i, r, c) = sweep.frames[i].X_WP.matrix()(r, c);
    force.push_back(sweep.frames[i].force_n);
  }
  (*d)["poses"] = poses;
  (*d)["force_n"] = ArrayOf(force);
}

}  // namespace

nlohmann::json JsonFromPython(py::handle value, const std::string& path) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<int64_t>();
    } catch (const py::cast_error&) {
      return value.cast<double>();
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (auto item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first))
        throw InputError((path.empty() ? std::string("(top level)") : path) + ": keys must be strings (got " +
                         Printable(py::repr(item.first).cast<std::string>(), 40) + ")");
      const std::string key = item.first.cast<std::string>();
      out[key] = JsonFromPython(item.second, path.empty() ? key : path + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    size_t i = 0;
    for (auto item : value) out.push_back(JsonFromPython(item, path + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // numpy arrays and scalars: as lists and Python numbers.
  if (py::hasattr(value, "tolist")) return JsonFromPython(value.attr("tolist")(), path);
  if (py::hasattr(value, "__float__")) return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  throw InputError((path.empty() ? std::string("(top level)") : path) +
                   ": must be a dict, list, str, number, bool or None (got " +
                   Printable(py::repr(value).cast<std::string>(), 60) + ")");
}

PyOutside OutsideFunctions(const py::object& segmenter, const py::object& method) {
  PyOutside o;
  if (!segmenter.is_none()) {
    if (!PyCallable_Check(segmenter.ptr())) throw InputError("segmenter: must be a function fn(frames, info) -> masks");
    auto fn = std::make_shared<py::object>(segmenter);
    o.segmenter = std::make_shared<ExternalSegmenter>();
    o.segmenter->name = FunctionName(segmenter);
    o.segmenter_token = TokenOf(segmenter, o.segmenter->name);
    const std::string name = o.segmenter->name;
    o.segmenter->segment = [fn, name](const SegmentationInput& in) {
      py::gil_scoped_acquire gil;  // only while the function runs and its values are converted
      py::dict info;
      info["pixel_spacing_mm"] = py::make_tuple(in.pixel_x_m * 1e3, in.pixel_y_m * 1e3);
      info["name"] = in.name;
      if (in.sweep != nullptr) AddSweep(*in.sweep, &info);
      else info["frame"] = ArrayOf(in.frame_numbers);
      py::object result = (*fn)(StackFrames(in.bmode, CV_8UC1), info);
      return MasksOf(result, name);
    };
  }
  if (!method.is_none()) {
    if (!PyCallable_Check(method.ptr())) throw InputError("method: must be a function fn(sweep) -> predictions dict");
    auto fn = std::make_shared<py::object>(method);
    o.method = std::make_shared<ExternalMethod>();
    o.method->name = FunctionName(method);
    o.method_token = TokenOf(method, o.method->name);
    o.method->run = [fn](const MethodInput& in) {
      py::gil_scoped_acquire gil;
      py::dict sweep;
      AddSweep(in.sweep, &sweep);
      sweep["images"] = in.bmode.empty() ? py::object(py::none()) : py::object(StackFrames(in.bmode, CV_8UC1));
      sweep["masks"] = StackFrames(in.masks, CV_8UC1);
      sweep["doppler"] = in.doppler.empty() ? py::object(py::none()) : py::object(StackFrames(in.doppler, CV_32FC1));
      return JsonFromPython((*fn)(sweep), "");
    };
  }
  return o;
}

void PyOutside::ApplyTo(RunOptions* o) const {
  o->segmenter = segmenter.get();
  o->segmenter_token = segmenter_token;
  o->method = method.get();
  o->method_token = method_token;
}

void BindOutside(py::module_& m) {
  m.def(
      "score",
      [](const std::string& predictions_file, py::object predictions, const std::string& truth_file, py::object truth,
         const std::string& sweep_dir, double match_mm, const std::string& matching) {
        // With the GIL: the documents given as dicts.
        nlohmann::json predictions_doc;
        if (!predictions.is_none()) predictions_doc = JsonFromPython(predictions, "");
        std::string truth_text;
        if (!truth.is_none()) truth_text = JsonFromPython(truth, "").dump();
        nlohmann::json result;
        {
          py::gil_scoped_release release;
          const ScoreRequest q{predictions_file.empty() ? "predictions" : predictions_file, truth_file.empty() ? "ground_truth" : truth_file,
                               sweep_dir, match_mm, matching};
          const SweepTruth t = truth_file.empty() ? ParseTruth(truth_text, "ground_truth") : ReadTruth(truth_file);
          result = predictions_file.empty() ? ScorePredictions(predictions_doc, t, q)
                                            : ScorePredictions(ParseJsonStrict(ReadTextFile(predictions_file), predictions_file), t, q);
        }
        return JsonToPython(result);
      },
      py::arg("predictions_file"), py::arg("predictions"), py::arg("truth_file"), py::arg("truth"),
      py::arg("sweep"), py::arg("match_mm"), py::arg("matching"));
}

}  // namespace bifurc::python
