#include "pipeline/formats/slicer_sequence.h"

#include <cmath>
#include <cstdlib>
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

Eigen::Isometry3d PoseOf(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = m.block<3, 3>(0, 0);
  X.translation() = m.block<3, 1>(0, 3) * 1e-3;
  return X;
}

bool IsRigid(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d R = m.block<3, 3>(0, 0);
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-3 && R.determinant() > 0;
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

ImportedSweep SweepFromSlicerSequence(const NrrdFile& f, const std::string& path, const SlicerImportOptions& o) {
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
  const std::optional<TransformName> pose_name = SplitTransformName(o.probe_to_world);
  if (!pose_name)
    throw InputError("--probe-to-world " + Printable(o.probe_to_world) + ": not a PLUS transform name FromToTo (e.g. ProbeToReference)");
  const std::optional<TransformName> cal_name = SplitTransformName(o.image_to_probe);
  if (!cal_name)
    throw InputError("--image-to-probe " + Printable(o.image_to_probe) + ": not a PLUS transform name FromToTo (e.g. ImageToProbe)");
  // The pixel map of the volume: space directions (mm per pixel along each image axis).
  const Eigen::Vector3d dir_x = *f.space_directions[0], dir_y = *f.space_directions[1];
  const int type = f.type == ElementType::kUInt8 ? CV_8UC1 : CV_16UC1;
  const size_t frame_bytes = f.sizes[0] * f.sizes[1] * ElementBytes(f.type);
  // Item transforms: every "axis 3 item K NAMETransform" (and its status, if any).
  std::vector<TransformRepository> items(n);
  std::vector<std::map<std::string, bool>> status(n);
  const std::string item_prefix = "axis " + std::to_string(kListAxis) + " item ";
  for (const auto& [key, value] : f.key_values) {
    if (key.rfind(item_prefix, 0) != 0) continue;
    const size_t space = key.find(' ', item_prefix.size());
    if (space == std::string::npos) continue;
    char* end = nullptr;
    const std::string index_text = key.substr(item_prefix.size(), space - item_prefix.size());
    const unsigned long k = std::strtoul(index_text.c_str(), &end, 10);
    if (index_text.empty() || end != index_text.c_str() + index_text.size() || k >= n || index_text.size() > 9) continue;
    const std::string name = key.substr(space + 1);
    const auto ends = [&](const std::string& suffix) {
      return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends("TransformStatus")) {
      const std::string t = value.substr(0, value.find_last_not_of(" \t\r") + 1);
      if (t != "OK" && t != "INVALID") throw InputError(path + ": " + key + ": must be OK or INVALID (got " + Printable(t) + ")");
      status[k][name.substr(0, name.size() - 15)] = t == "OK";
    } else if (ends("Transform")) {
      const std::string base = name.substr(0, name.size() - 9);
      const std::optional<TransformName> split = SplitTransformName(base);
      if (!split) continue;
      items[k].Set(*split, ParseMatrixText(value, path + ": " + key), true, path + ": " + key);
    }
  }
  Eigen::Matrix4d image_to_probe = Eigen::Matrix4d::Identity();
  int calibration_item = -1;
  std::string skipped_text;
  double last_time = -INFINITY;
  for (size_t k = 0; k < n; ++k) {
    const int item = static_cast<int>(k);
    // Statuses of the stored transforms apply as PLUS's do.
    TransformRepository repo = o.fixed ? *o.fixed : TransformRepository{};
    for (const std::string& name : items[k].Names()) {
      const auto t = items[k].Get(*SplitTransformName(name));
      const auto st = status[k].find(name);
      repo.Set(*SplitTransformName(name), t->matrix_mm, st == status[k].end() || st->second, ItemKey(item, name + "Transform"));
    }
    const auto pose = repo.Get(*pose_name);
    if (!pose)
      throw InputError(path + ": " + ItemKey(item, o.probe_to_world + "Transform") + ": missing, and the item's transforms do not connect " +
                       pose_name->from + " to " + pose_name->to);
    const auto cal = repo.Get(*cal_name);
    if (!cal)
      throw InputError(path + ": " + ItemKey(item, o.image_to_probe + "Transform") + ": missing, and the item's transforms do not connect " +
                       cal_name->from + " to " + cal_name->to);
    if (!pose->ok || !cal->ok) {
      out.skipped_frames.push_back(item);
      skipped_text += (skipped_text.empty() ? "" : ", ") + std::to_string(item) + " (" +
                      (!pose->ok ? o.probe_to_world : o.image_to_probe) + " INVALID)";
      continue;
    }
    if (!IsRigid(pose->matrix_mm))
      throw InputError(path + ": " + ItemKey(item, o.probe_to_world + "Transform") +
                       ": must be a rigid transform (orthonormal rotation, last row 0 0 0 1; got " +
                       Printable(MatrixText(pose->matrix_mm)) + ")");
    if (calibration_item < 0) {
      image_to_probe = cal->matrix_mm;
      calibration_item = item;
    } else if ((cal->matrix_mm - image_to_probe).cwiseAbs().maxCoeff() > 1e-6) {
      throw InputError(path + ": " + ItemKey(item, o.image_to_probe + "Transform") + ": differs from item " +
                       std::to_string(calibration_item) + "'s (one calibration per sweep)");
    }
    if (!(times[k] > last_time))
      throw InputError(path + ": axis 3 index values: must increase (got " + ExactText(times[k]) + " after " +
                       ExactText(last_time) + ")");
    last_time = times[k];
    SweepFrame row;
    row.frame = item;
    row.time_s = times[k];
    row.X_WP = PoseOf(pose->matrix_mm);
    sweep.frames.push_back(row);
    cv::Mat m(static_cast<int>(f.sizes[1]), static_cast<int>(f.sizes[0]), type);
    std::memcpy(m.data, f.data.data() + frame_bytes * k, frame_bytes);
    out.images.push_back(m);
  }
  if (sweep.frames.empty()) throw InputError(path + ": no valid item (every item's probe pose or calibration is INVALID)");
  if (!skipped_text.empty())
    out.warning = path + ": skipped " + std::to_string(out.skipped_frames.size()) + " invalid item" +
                  (out.skipped_frames.size() == 1 ? "" : "s") + ": " + skipped_text;
  // Pixels -> probe: the calibration times the space directions, read as spacing x skew x rigid.
  Eigen::Matrix4d pixel_to_probe = image_to_probe;
  pixel_to_probe.block<3, 1>(0, 0) = image_to_probe.topLeftCorner<3, 3>() * dir_x;
  pixel_to_probe.block<3, 1>(0, 1) = image_to_probe.topLeftCorner<3, 3>() * dir_y;
  const std::string where = path + ": " + ItemKey(calibration_item, o.image_to_probe + "Transform");
  const ImagePlane plane = ImagePlaneOf(pixel_to_probe, o.max_skew_deg, where, image_to_probe);
  out.image_plane = plane;
  sweep.header.X_PI = CalibrationConfig::FromPose(plane.X_PI);
  sweep.header.pixel_spacing_mm = plane.pixel_spacing_mm;
  out.spacing_source = "the space directions and " + o.image_to_probe;
  return out;
}

ImportedSweep ReadSlicerSequence(const std::string& path, const SlicerImportOptions& o) {
  return SweepFromSlicerSequence(ReadNrrd(path), path, o);
}

}  // namespace bifurc::formats
