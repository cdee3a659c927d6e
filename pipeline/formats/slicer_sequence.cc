#include "pipeline/formats/slicer_sequence.h"

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/method/lifting.h"

namespace bifurc::formats {

namespace {

constexpr int kListAxis = 3;

std::string ItemKey(int k, const std::string& name) {
  return "axis " + std::to_string(kListAxis) + " item " + std::to_string(k) + " " + name;
}

Eigen::Matrix4d ParseRigid(const std::string& text, const std::string& where) {
  std::istringstream is(text);
  std::vector<double> v;
  std::string tok;
  while (is >> tok && v.size() <= 16) {
    char* end = nullptr;
    const double d = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || !std::isfinite(d))
      throw InputError(where + ": must be 16 finite numbers (got " + Printable(text) + ")");
    v.push_back(d);
  }
  if (v.size() != 16) throw InputError(where + ": must be 16 finite numbers, a 4x4 matrix row by row (got " + Printable(text) + ")");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  const Eigen::Matrix3d R = m.block<3, 3>(0, 0);
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 || R.determinant() < 0 ||
      (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw InputError(where + ": must be a rigid transform (orthonormal rotation, last row 0 0 0 1; got " + Printable(text) + ")");
  return m;
}

Eigen::Isometry3d PoseOf(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = m.block<3, 3>(0, 0);
  X.translation() = m.block<3, 1>(0, 3) * 1e-3;
  return X;
}

}  // namespace

NrrdFile SlicerSequenceFromSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& images, bool label_map) {
  BIFURC_CHECK(!images.empty() && images.size() == sweep.frames.size());
  const cv::Mat& first = images[0];
  BIFURC_CHECK(first.type() == CV_8UC1 || first.type() == CV_16UC1);
  NrrdFile f;
  f.sizes = {static_cast<size_t>(first.cols), static_cast<size_t>(first.rows), 1, images.size()};
  f.type = first.type() == CV_8UC1 ? ElementType::kUInt8 : ElementType::kUInt16;
  f.space = kSlicerSpace;
  const double lat = sweep.header.pixel_spacing_mm[0], ax = sweep.header.pixel_spacing_mm[1];
  // The slice thickness is not the file's to know; the elevation step is a nominal 1 mm.
  f.space_directions = {Eigen::Vector3d(lat, 0, 0), Eigen::Vector3d(0, ax, 0), Eigen::Vector3d(0, 0, 1), std::nullopt};
  f.space_origin = Eigen::Vector3d::Zero();
  f.kinds = {"domain", "domain", "domain", "list"};
  f.labels = {"", "", "", "time"};
  f.gzip = true;
  const size_t frame_bytes = first.total() * first.elemSize();
  f.data.resize(frame_bytes * images.size());
  for (size_t k = 0; k < images.size(); ++k) {
    BIFURC_CHECK(images[k].type() == first.type() && images[k].size() == first.size());
    const cv::Mat m = images[k].isContinuous() ? images[k] : images[k].clone();
    std::memcpy(f.data.data() + frame_bytes * k, m.data, frame_bytes);
  }
  f.key_values.emplace_back("DataNodeClassName", label_map ? "vtkMRMLLabelMapVolumeNode" : "vtkMRMLScalarVolumeNode");
  f.key_values.emplace_back("axis 3 index type", "numeric");
  std::string values;
  for (const SweepFrame& fr : sweep.frames) values += (values.empty() ? "" : " ") + ExactText(fr.time_s);
  f.key_values.emplace_back("axis 3 index values", values);
  // Per item: the poses at each image's pose time (as the PLUS export).
  const PlusSequence plus = PlusFromSweep(sweep, images);
  const Eigen::Matrix4d X_PI = MatrixMm(sweep.header.X_PI.ToPose());
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    const Eigen::Matrix4d X_WP = plus.frames[k].transforms.at("ProbeToReference").matrix_mm;
    const int item = static_cast<int>(k);
    f.key_values.emplace_back(ItemKey(item, "Timestamp"), ExactText(sweep.frames[k].time_s));
    f.key_values.emplace_back(ItemKey(item, "FrameNumber"), std::to_string(sweep.frames[k].frame));
    f.key_values.emplace_back(ItemKey(item, "ProbeToReferenceTransform"), MatrixText(X_WP));
    f.key_values.emplace_back(ItemKey(item, "ImageToProbeTransform"), MatrixText(X_PI));
    Eigen::Matrix4d X_WI = X_WP * X_PI;
    X_WI.row(3) << 0, 0, 0, 1;
    f.key_values.emplace_back(ItemKey(item, "ImageToReferenceTransform"), MatrixText(X_WI));
  }
  return f;
}

void WriteSlicerSequence(const std::string& path, const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                         bool label_map) {
  WriteNrrd(path, SlicerSequenceFromSweep(sweep, images, label_map));
}

ImportedSweep SweepFromSlicerSequence(const NrrdFile& f, const std::string& path, const std::string& probe_to_world) {
  if (f.sizes.size() != 4) throw InputError(path + ": dimension: must be 4, a volume sequence (got " + std::to_string(f.sizes.size()) + ")");
  if (f.sizes[2] != 1) throw InputError(path + ": sizes: the third axis must be 1, 2D frames (got " + std::to_string(f.sizes[2]) + ")");
  const std::vector<std::string> kinds{"domain", "domain", "domain", "list"};
  if (f.kinds != kinds) {
    std::string got;
    for (const auto& k : f.kinds) got += (got.empty() ? "" : " ") + (k.empty() ? std::string("???") : k);
    throw InputError(path + ": kinds: must be domain domain domain list (got " + got + ")");
  }
  if (f.sizes[0] > 100000 || f.sizes[1] > 100000) throw InputError(path + ": sizes: frames over 100000 pixels wide");
  std::map<std::string, std::string> kv;
  for (const auto& [k, v] : f.key_values) kv[k] = v;
  const size_t n = f.sizes[3];
  // Index values: the times.
  const auto values = kv.find("axis 3 index values");
  if (values == kv.end()) throw InputError(path + ": axis 3 index values: missing (the frame times)");
  std::vector<double> times;
  {
    std::istringstream is(values->second);
    std::string tok;
    while (is >> tok && times.size() <= n) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end != tok.c_str() + tok.size() || !std::isfinite(d))
        throw InputError(path + ": axis 3 index values: must be numbers (got " + Printable(tok) + ")");
      times.push_back(d);
    }
  }
  if (times.size() != n)
    throw InputError(path + ": axis 3 index values: " + std::string(times.size() > n ? "more" : "fewer") + " values than the " +
                     std::to_string(n) + " items");
  for (int a = 0; a < 2; ++a)
    if (!f.space_directions[a] || !(f.space_directions[a]->norm() > 0))
      throw InputError(path + ": space directions: axis " + std::to_string(a) + " must have a direction (mm per pixel)");
  ImportedSweep out;
  RecordedSweep& sweep = out.sweep;
  sweep.dir = path;
  sweep.header.image_width_px = static_cast<int>(f.sizes[0]);
  sweep.header.image_height_px = static_cast<int>(f.sizes[1]);
  sweep.header.pixel_spacing_mm = {f.space_directions[0]->norm(), f.space_directions[1]->norm()};
  const int type = f.type == ElementType::kUInt8 ? CV_8UC1 : CV_16UC1;
  const size_t frame_bytes = f.sizes[0] * f.sizes[1] * ElementBytes(f.type);
  Eigen::Matrix4d X_PI = Eigen::Matrix4d::Identity();
  for (size_t k = 0; k < n; ++k) {
    const int item = static_cast<int>(k);
    auto get = [&](const std::string& name) {
      const auto it = kv.find(ItemKey(item, name));
      if (it == kv.end()) throw InputError(path + ": " + ItemKey(item, name) + ": missing");
      return it->second;
    };
    const Eigen::Matrix4d pose = ParseRigid(get(probe_to_world + "Transform"), path + ": " + ItemKey(item, probe_to_world + "Transform"));
    const Eigen::Matrix4d cal = ParseRigid(get("ImageToProbeTransform"), path + ": " + ItemKey(item, "ImageToProbeTransform"));
    if (k == 0) X_PI = cal;
    else if ((cal - X_PI).cwiseAbs().maxCoeff() > 1e-6)
      throw InputError(path + ": " + ItemKey(item, "ImageToProbeTransform") + ": differs from item 0's (one calibration per sweep)");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw InputError(path + ": axis 3 index values: must increase (got " + ExactText(times[k]) + " after " +
                       ExactText(times[k - 1]) + ")");
    SweepFrame row;
    row.frame = item;
    row.time_s = times[k];
    row.X_WP = PoseOf(pose);
    sweep.frames.push_back(row);
    cv::Mat m(static_cast<int>(f.sizes[1]), static_cast<int>(f.sizes[0]), type);
    std::memcpy(m.data, f.data.data() + frame_bytes * k, frame_bytes);
    out.images.push_back(m);
  }
  sweep.header.X_PI = CalibrationConfig::FromPose(PoseOf(X_PI));
  return out;
}

ImportedSweep ReadSlicerSequence(const std::string& path, const std::string& probe_to_world) {
  return SweepFromSlicerSequence(ReadNrrd(path), path, probe_to_world);
}

}  // namespace bifurc::formats
