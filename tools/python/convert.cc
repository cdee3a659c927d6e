/// @file
/// Value conversions of the extension (binding.h): JSON and YAML documents, arrays, scenarios.

#include <cmath>
#include <cstdio>
#include <cstring>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "tools/python/binding.h"

namespace bifurc::python {

py::object JsonToPython(const nlohmann::json& j) {
  using V = nlohmann::json::value_t;
  switch (j.type()) {
    case V::null:
    case V::discarded:
      return py::none();
    case V::boolean:
      return py::bool_(j.get<bool>());
    case V::number_integer:
      return py::int_(j.get<int64_t>());
    case V::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case V::number_float:
      return py::float_(j.get<double>());
    case V::string:
      return py::str(j.get_ref<const std::string&>());
    case V::array: {
      py::list out;
      for (const auto& x : j) out.append(JsonToPython(x));
      return std::move(out);
    }
    case V::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = JsonToPython(it.value());
      return std::move(out);
    }
    case V::binary:
      break;
  }
  throw std::logic_error("JsonToPython: a binary JSON value");
}

namespace {
// The shortest text that reads back as exactly `v` (as Python's repr of a float).
std::string ShortestDouble(double v) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace

YAML::Node YamlFromPython(py::handle value, const std::string& path) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (!std::isfinite(v)) return YAML::Node(std::isnan(v) ? ".nan" : v > 0 ? ".inf" : "-.inf");
    return YAML::Node(ShortestDouble(v));
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node out(YAML::NodeType::Map);
    for (auto item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw InputError(path + ": keys must be strings (got " + py::repr(item.first).cast<std::string>() + ")");
      const std::string key = item.first.cast<std::string>();
      out[key] = YamlFromPython(item.second, path.empty() ? key : path + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node out(YAML::NodeType::Sequence);
    size_t i = 0;
    for (auto item : value) out.push_back(YamlFromPython(item, path + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // numpy scalars and other numbers: through float() or int() when they have one.
  if (py::hasattr(value, "__index__")) return YAML::Node(py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>());
  if (py::hasattr(value, "__float__")) return YamlFromPython(py::float_(py::reinterpret_borrow<py::object>(value)), path);
  throw InputError((path.empty() ? std::string("document") : path) +
                   ": must be a dict, list, str, number, bool or None (got " +
                   Printable(py::repr(value).cast<std::string>()) + ")");
}

py::array StackFrames(const std::vector<cv::Mat>& frames, int empty_type, int scale, py::handle owner,
                      bool writable) {
  const int type = frames.empty() ? empty_type : frames.front().type();
  const py::ssize_t n = static_cast<py::ssize_t>(frames.size());
  const py::ssize_t h = frames.empty() ? 0 : frames.front().rows, w = frames.empty() ? 0 : frames.front().cols;
  py::dtype dtype = type == CV_8UC1    ? py::dtype::of<uint8_t>()
                    : type == CV_16UC1 ? py::dtype::of<uint16_t>()
                    : type == CV_32FC1 ? py::dtype::of<float>()
                                       : throw std::logic_error("StackFrames: unsupported frame type");
  if (owner && scale == 1 && IsImageSlab(frames)) {
    const py::ssize_t elem = static_cast<py::ssize_t>(CV_ELEM_SIZE(type));
    py::array view(dtype, {n, h, w}, {h * w * elem, w * elem, elem}, frames.front().data, owner);
    if (!writable) view.attr("setflags")(py::arg("write") = false);
    return view;
  }
  py::array out(dtype, {n, h, w});
  char* dst = static_cast<char*>(out.mutable_data());
  const size_t row_bytes = static_cast<size_t>(w) * CV_ELEM_SIZE(type);
  for (py::ssize_t k = 0; k < n; ++k) {
    const cv::Mat& f = frames[k];
    BIFURC_CHECK(f.type() == type && f.rows == h && f.cols == w);
    for (int r = 0; r < h; ++r) {
      char* row = dst + (static_cast<size_t>(k) * h + r) * row_bytes;
      std::memcpy(row, f.ptr(r), row_bytes);
      if (scale != 1 && type == CV_8UC1)
        for (size_t c = 0; c < row_bytes; ++c) row[c] = static_cast<char>(static_cast<uint8_t>(row[c]) / scale);
    }
  }
  return out;
}

py::array PosesView(const Eigen::Isometry3d* first, size_t n, size_t stride_bytes, py::handle owner) {
  static_assert(sizeof(Eigen::Isometry3d) == 16 * sizeof(double), "an Isometry3d is its 4x4 matrix");
  // Element [i, r, c] is M_i(r, c): Eigen stores column-major, so rows step 8 bytes, columns 32.
  static const Eigen::Isometry3d kNone = Eigen::Isometry3d::Identity();
  const double* data = n ? first->data() : kNone.data();
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(n), py::ssize_t(4), py::ssize_t(4)},
              {static_cast<py::ssize_t>(stride_bytes), py::ssize_t(sizeof(double)), py::ssize_t(4 * sizeof(double))},
              data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

std::vector<Eigen::Isometry3d> PosesFromPython(py::handle poses, const std::string& what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(poses);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 3 || a.shape(1) != 4 || a.shape(2) != 4)
    throw InputError(what + ": must be an N x 4 x 4 array of poses (metres)");
  std::vector<Eigen::Isometry3d> out(a.shape(0));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = p[i * 16 + r * 4 + c];
    if (!m.allFinite())
      throw InputError(what + "[" + std::to_string(i) + "]: must be finite");
    if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
      throw InputError(what + "[" + std::to_string(i) + "]: the last row must be 0 0 0 1 (a rigid pose)");
    const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
      throw InputError(what + "[" + std::to_string(i) + "]: the rotation is not orthonormal (a rigid pose)");
    out[i].matrix() = m;
  }
  return out;
}

std::vector<cv::Mat> FramesFromArray(const py::array& frames, const std::string& what) {
  const bool u8 = frames.dtype().is(py::dtype::of<uint8_t>());
  const bool u16 = frames.dtype().is(py::dtype::of<uint16_t>());
  if (!u8 && !u16)
    throw InputError(what + ": must be uint8 or uint16 (got " + py::str(frames.dtype()).cast<std::string>() + ")");
  if (frames.ndim() != 3) throw InputError(what + ": must be an N x H x W array (got " + std::to_string(frames.ndim()) + " dimensions)");
  if (!(frames.flags() & py::array::c_style))
    throw InputError(what + ": must be C-contiguous (numpy.ascontiguousarray)");
  const int n = static_cast<int>(frames.shape(0)), h = static_cast<int>(frames.shape(1)),
            w = static_cast<int>(frames.shape(2));
  if (h <= 0 || w <= 0) throw InputError(what + ": frames must not be empty");
  std::vector<cv::Mat> out;
  out.reserve(n);
  const size_t frame_bytes = static_cast<size_t>(h) * w * (u8 ? 1 : 2);
  auto* base = static_cast<uint8_t*>(const_cast<void*>(frames.data()));
  for (int k = 0; k < n; ++k) out.emplace_back(h, w, u8 ? CV_8UC1 : CV_16UC1, base + k * frame_bytes);
  return out;
}

PyScenario LoadPyScenario(const std::string& path, const std::vector<std::string>& overrides) {
  PyScenario s;
  s.value = LoadScenario(path, overrides);
  s.name = path;
  s.from_file = true;
  s.overrides = overrides;
  return s;
}

PyScenario PyScenarioFromDict(py::handle dict, const std::string& name, const std::vector<std::string>& overrides) {
  PyScenario s;
  s.root = YamlFromPython(dict, "");
  s.value = ScenarioFromYaml(s.root, name, overrides);
  s.name = name;
  s.overrides = overrides;
  return s;
}

PyScenario WithOverrides(const PyScenario& base, const std::vector<std::string>& more) {
  std::vector<std::string> all = base.overrides;
  all.insert(all.end(), more.begin(), more.end());
  // A file is read again, so that every message names its line and column as the CLI's do.
  if (base.from_file) return LoadPyScenario(base.name, all);
  PyScenario s = base;
  s.overrides = all;
  s.value = ScenarioFromYaml(base.root, base.name, all);
  return s;
}

}  // namespace bifurc::python
