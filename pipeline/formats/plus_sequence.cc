#include "pipeline/formats/plus_sequence.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/method/lifting.h"
#include "pipeline/core/pose.h"

namespace bifurc::formats {

namespace {

constexpr const char* kFramePrefix = "Seq_Frame";
// A header line's '=' must come at most this far in (ScanMetaHeader, containers.cc); the
// writer puts it after the name and one space.
constexpr size_t kMaxHeaderNameColumn = 200;

// "Seq_Frame0012_ProbeToReferenceTransform" -> frame 12, rest "ProbeToReferenceTransform".
bool SplitFrameField(const std::string& name, int* frame, std::string* rest) {
  if (name.rfind(kFramePrefix, 0) != 0) return false;
  size_t i = std::strlen(kFramePrefix);
  size_t j = i;
  while (j < name.size() && j - i < 9 && name[j] >= '0' && name[j] <= '9') ++j;
  if (j == i || j >= name.size() || name[j] != '_') return false;
  *frame = std::atoi(name.substr(i, j - i).c_str());
  *rest = name.substr(j + 1);
  return true;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double ParseNumber(const std::string& text, const std::string& where) {
  const std::string t = Trim(text);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
    throw InputError(where + ": must be a finite number (got " + Printable(t) + ")");
  return v;
}

bool ParseStatus(const std::string& text, const std::string& where) {
  const std::string t = Trim(text);
  if (t == "OK") return true;
  if (t == "INVALID") return false;
  throw InputError(where + ": must be OK or INVALID (got " + Printable(t) + ")");
}

// PLUS's B-mode orientations: Marked/Unmarked lateral, Far/Near axial, and for 3D images a
// third letter, Ascending (M x F) or Descending elevation.
bool ValidOrientation(const std::string& o) {
  if (o.size() != 2 && o.size() != 3) return false;
  return (o[0] == 'M' || o[0] == 'U') && (o[1] == 'F' || o[1] == 'N') && (o.size() == 2 || o[2] == 'A' || o[2] == 'D');
}

std::string FrameKey(int k) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "Seq_Frame%04d_", k);
  return buf;
}

}  // namespace

std::string MatrixText(const Eigen::Matrix4d& m) {
  std::string s;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s += (s.empty() ? "" : " ") + ExactText(m(r, c) == 0 ? 0.0 : m(r, c));
  return s;
}

Eigen::Matrix4d MatrixMm(const Eigen::Isometry3d& X) {
  Eigen::Matrix4d m = X.matrix();
  m.block<3, 1>(0, 3) *= 1e3;
  m.row(3) << 0, 0, 0, 1;
  return m;
}

PlusSequence PlusSequenceFromMetaImage(const MetaImageFile& file, const std::string& path) {
  if (file.dim_size.size() != 3)
    throw InputError(path + ": NDims: must be 3, a 2D+t sequence (got " + std::to_string(file.dim_size.size()) + ")");
  PlusSequence s;
  s.compressed = file.compressed;
  for (int i = 0; i < 3 && i < static_cast<int>(file.element_spacing.size()); ++i) s.element_spacing[i] = file.element_spacing[i];
  const int w = file.dim_size[0], h = file.dim_size[1], n = file.dim_size[2];
  const int type = file.element_type == ElementType::kUInt8 ? CV_8UC1 : CV_16UC1;
  const size_t frame_bytes = static_cast<size_t>(w) * h * ElementBytes(file.element_type);
  s.frames.resize(n);
  for (int k = 0; k < n; ++k) {
    cv::Mat m(h, w, type);
    std::memcpy(m.data, file.data.data() + frame_bytes * k, frame_bytes);
    s.frames[k].image = m;
  }
  std::vector<bool> has_time(n, false);
  bool has_orientation = false;
  std::set<std::string> seen;
  for (const auto& [name, value] : file.fields) {
    if (!seen.insert(name).second) throw InputError(path + ": " + Printable(name) + ": repeated field");
    const std::string where = path + ": " + Printable(name);
    int k = 0;
    std::string rest;
    const bool frame_field = SplitFrameField(name, &k, &rest);
    // One field per frame and name however its number is written: Seq_Frame0_FrameNumber is
    // Seq_Frame0000_FrameNumber, which the writer would write twice (fuzzing, plus_sequence).
    if (frame_field && FrameKey(k) + rest != name && !seen.insert(FrameKey(k) + rest).second)
      throw InputError(where + ": repeated field (frame " + std::to_string(k) + "'s " + Printable(rest) +
                       " is given twice)");
    if (!frame_field) {
      if (name == "UltrasoundImageOrientation") {
        s.orientation = Trim(value);
        has_orientation = true;
        if (!ValidOrientation(s.orientation))
          throw InputError(where + ": must be MF, UF, MN or UN for 2D B-mode frames, optionally followed by A or D "
                           "(the elevation axis, as PLUS writes MFA) (got " + Printable(s.orientation) + ")");
      } else if (name == "UltrasoundImageType") {
        s.image_type = Trim(value);
      }
      continue;  // other file-level fields are kept by nobody
    }
    if (k < 0 || k >= n)
      throw InputError(where + ": frame " + std::to_string(k) + " beyond DimSize's " + std::to_string(n) + " frames");
    // What the writer writes for this field must read back: its name as FrameKey(k) + rest,
    // and a transform's status field beside it, within the header's 200 characters before
    // the '=' (found by the plus_sequence fuzz target: a 195-character transform name read,
    // its written status field did not).
    const bool transform = EndsWith(rest, "Transform") && !EndsWith(rest, "TransformStatus");
    const std::string written = FrameKey(k) + rest + (transform ? "Status" : "");
    if (written.size() + 1 > kMaxHeaderNameColumn)
      throw InputError(where + ": name too long to write back (" + Printable(written.substr(0, 40)) + "... is " +
                       std::to_string(written.size()) + " characters; at most " +
                       std::to_string(kMaxHeaderNameColumn - 1) + ")");
    PlusFrame& f = s.frames[k];
    if (rest == "Timestamp") {
      f.timestamp_s = ParseNumber(value, where);
      has_time[k] = true;
    } else if (rest == "ImageStatus") {
      f.image_ok = ParseStatus(value, where);
    } else if (EndsWith(rest, "TransformStatus") && rest.size() > 15) {
      f.transforms[rest.substr(0, rest.size() - 15)].ok = ParseStatus(value, where);
    } else if (EndsWith(rest, "Transform") && rest.size() > 9) {
      PlusTransform& t = f.transforms[rest.substr(0, rest.size() - 9)];
      t.matrix_mm = ParseMatrixText(value, where);
      t.present = true;
    } else {
      f.other_fields.emplace_back(rest, value);
    }
  }
  (void)has_orientation;  // PLUS's default is MF
  for (int k = 0; k < n; ++k)
    if (!has_time[k]) throw InputError(path + ": " + FrameKey(k) + "Timestamp: missing");
  return s;
}

PlusSequence ReadPlusSequence(const std::string& path) { return PlusSequenceFromMetaImage(ReadMetaImage(path), path); }

MetaImageFile PlusSequenceToMetaImage(const PlusSequence& s) {
  BIFURC_CHECK(!s.frames.empty());
  const cv::Mat& first = s.frames[0].image;
  BIFURC_CHECK(first.type() == CV_8UC1 || first.type() == CV_16UC1);
  MetaImageFile f;
  f.dim_size = {first.cols, first.rows, static_cast<int>(s.frames.size())};
  f.element_type = first.type() == CV_8UC1 ? ElementType::kUInt8 : ElementType::kUInt16;
  f.element_spacing = {s.element_spacing[0], s.element_spacing[1], s.element_spacing[2]};
  f.offset = {0, 0, 0};
  f.transform_matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  f.anatomical_orientation = "RAI";
  f.compressed = s.compressed;
  const size_t frame_bytes = first.total() * first.elemSize();
  f.data.resize(frame_bytes * s.frames.size());
  f.fields.emplace_back("UltrasoundImageOrientation", s.orientation);
  f.fields.emplace_back("UltrasoundImageType", s.image_type);
  for (size_t k = 0; k < s.frames.size(); ++k) {
    const PlusFrame& fr = s.frames[k];
    BIFURC_CHECK(fr.image.type() == first.type() && fr.image.size() == first.size() && fr.image.isContinuous());
    std::memcpy(f.data.data() + frame_bytes * k, fr.image.data, frame_bytes);
    const std::string key = FrameKey(static_cast<int>(k));
    for (const auto& [name, value] : fr.other_fields) f.fields.emplace_back(key + name, value);
    for (const auto& [name, t] : fr.transforms) {
      if (!t.present) continue;
      f.fields.emplace_back(key + name + "Transform", MatrixText(t.matrix_mm));
      f.fields.emplace_back(key + name + "TransformStatus", t.ok ? "OK" : "INVALID");
    }
    f.fields.emplace_back(key + "Timestamp", ExactText(fr.timestamp_s));
    f.fields.emplace_back(key + "ImageStatus", fr.image_ok ? "OK" : "INVALID");
  }
  return f;
}

void WritePlusSequence(const std::string& path, const PlusSequence& s) { WriteMetaImage(path, PlusSequenceToMetaImage(s)); }

ImagePlane ImagePlaneOf(const Eigen::Matrix4d& m, double max_skew_deg, const std::string& where, const Eigen::Matrix4d& shown) {
  const Eigen::Vector3d cx = m.block<3, 1>(0, 0), cy = m.block<3, 1>(0, 1);
  if (!(cx.norm() > 1e-9) || !(cy.norm() > 1e-9) || cx.normalized().cross(cy.normalized()).norm() < 1e-6)
    throw InputError(where + ": its image axes (mm per pixel in the first two columns) must be non-zero and not parallel (got " +
                     Printable(MatrixText(shown)) + ")");
  const ImagePlane plane = ImagePlane::FromPlusMatrix(m);
  if (std::abs(plane.skew_deg) > max_skew_deg)
    throw InputError(where + ": image axes meet at " + ExactText(std::round((90 - plane.skew_deg) * 1000) / 1000) +
                     " deg, a skew of " + ExactText(std::round(plane.skew_deg * 1000) / 1000) + " deg (at most " +
                     ExactText(max_skew_deg) + " deg is read as spacing x rotation; PLUS warns beyond 1 deg too) (got " +
                     Printable(MatrixText(shown)) + ")");
  return plane;
}

TransformRepository FrameTransforms(const PlusSequence& s, size_t k, const TransformRepository* fixed,
                                    const std::string& path) {
  TransformRepository repo;
  if (fixed) repo = *fixed;
  const std::string key = FrameKey(static_cast<int>(k));
  for (const auto& [name, t] : s.frames[k].transforms) {
    if (!t.present) continue;
    const std::optional<TransformName> split = SplitTransformName(name);
    if (split) repo.Set(*split, t.matrix_mm, t.ok, path + ": " + key + name + "Transform");
  }
  return repo;
}

namespace {

// "ProbeToReference" as frames, or one line naming the option.
TransformName NameOrThrow(const std::string& name, const std::string& option) {
  const std::optional<TransformName> split = SplitTransformName(name);
  if (!split)
    throw InputError(option + " " + Printable(name) +
                     ": not a PLUS transform name FromToTo (frames starting with an upper-case letter, one 'To' "
                     "between them, e.g. ProbeToReference)");
  return *split;
}

std::string StoredNames(const PlusFrame& f) {
  std::string names;
  for (const auto& [name, t] : f.transforms)
    if (t.present) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "none" : names;
}

constexpr size_t kListedSkips = 12;  // frames named in the warning; the rest counted

}  // namespace

ImportedSweep SweepFromPlus(const PlusSequence& s, const std::string& path, const PlusImportOptions& o) {
  ImportedSweep out;
  RecordedSweep& sweep = out.sweep;
  sweep.dir = path;
  if (s.frames.empty()) throw InputError(path + ": no frames");
  const TransformName pose_name = NameOrThrow(o.probe_to_world, "--probe-to-world");
  const TransformName cal_name = o.calibration ? TransformName{} : NameOrThrow(o.image_to_probe, "--image-to-probe");
  const cv::Mat& first = s.frames[0].image;
  sweep.header.image_width_px = first.cols;
  sweep.header.image_height_px = first.rows;
  std::string skipped_text;
  bool have_calibration = false;
  Eigen::Matrix4d image_to_probe = Eigen::Matrix4d::Identity();
  int calibration_frame = -1;
  std::string calibration_where;
  double last_time = -INFINITY;
  for (size_t k = 0; k < s.frames.size(); ++k) {
    const PlusFrame& f = s.frames[k];
    const std::string key = path + ": " + FrameKey(static_cast<int>(k));
    const TransformRepository repo = FrameTransforms(s, k, o.fixed, path);
    // The pose: required in every frame, even a skipped one (a file without it is not what the
    // options name), stored or composed from the stored transforms.
    const std::optional<TransformRepository::Found> pose = repo.Get(pose_name);
    if (!pose)
      throw InputError(key + o.probe_to_world + "Transform: missing (the probe pose), and the frame's transforms (" +
                       StoredNames(f) + ") do not connect " + pose_name.from + " to " + pose_name.to +
                       "; choose another with --probe-to-world");
    if (out.pose_path.empty()) out.pose_path = pose->path;
    std::optional<TransformRepository::Found> cal;
    if (!o.calibration) cal = repo.Get(cal_name);
    // Why a frame is skipped, naming the status field (and, for a composed transform, which).
    auto invalid = [](const std::string& name, const TransformRepository::Found& t) {
      return t.invalid == name ? name + "TransformStatus INVALID" : name + " INVALID: " + t.invalid + "TransformStatus INVALID";
    };
    std::string why;
    if (!f.image_ok) why = "ImageStatus INVALID";
    else if (!pose->ok) why = invalid(o.probe_to_world, *pose);
    else if (cal && !cal->ok) why = invalid(o.image_to_probe, *cal);
    if (!why.empty()) {
      out.skipped_frames.push_back(static_cast<int>(k));
      if (out.skipped_frames.size() <= kListedSkips)
        skipped_text += (skipped_text.empty() ? "" : ", ") + std::to_string(k) + " (" + why + ")";
      continue;
    }
    if (!o.calibration) {
      if (!cal && (o.require_calibration || have_calibration))
        throw InputError(key + o.image_to_probe +
                         "Transform: missing (the image-to-probe calibration), and the frame's transforms (" +
                         StoredNames(f) + ") do not connect " + cal_name.from + " to " + cal_name.to +
                         "; name it with --image-to-probe or give --calibration calibration.yaml or a PLUS calibration "
                         "(.xml)");
      if (cal && !have_calibration) {
        if (calibration_frame >= 0)
          throw InputError(key + o.image_to_probe + "Transform: present here but not in frame " +
                           std::to_string(calibration_frame) + " (one calibration per sweep)");
        image_to_probe = cal->matrix_mm;
        calibration_frame = static_cast<int>(k);
        calibration_where = !cal->source.empty() ? cal->source : path + ": " + o.image_to_probe + " (" + cal->path + ")";
        have_calibration = true;
      } else if (cal && (cal->matrix_mm - image_to_probe).cwiseAbs().maxCoeff() > 1e-6) {
        throw InputError(key + o.image_to_probe + "Transform: differs from frame " + std::to_string(calibration_frame) +
                         "'s (one calibration per sweep)");
      }
      if (!cal && calibration_frame < 0) calibration_frame = static_cast<int>(k);  // none in the first valid frame
    }
    // X_WP from the pose (mm -> m), rigid.
    const Eigen::Matrix3d R = pose->matrix_mm.block<3, 3>(0, 0);
    const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (err > 1e-3 || R.determinant() < 0)
      throw InputError(key + o.probe_to_world + "Transform: rotation must be orthonormal and right-handed (got " +
                       Printable(MatrixText(pose->matrix_mm)) + (pose->path == o.probe_to_world ? "" : ", computed as " + pose->path) + ")");
    if (!(f.timestamp_s > last_time))
      throw InputError(key + "Timestamp: must increase over the valid frames (got " + ExactText(f.timestamp_s) +
                       " after " + ExactText(last_time) + ")");
    last_time = f.timestamp_s;
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    if (err < 1e-12) X_WP.linear() = R;  // exact as written
    X_WP.translation() = pose->matrix_mm.block<3, 1>(0, 3) * 1e-3;
    SweepFrame row;
    row.frame = static_cast<int>(k);
    row.time_s = f.timestamp_s;
    row.X_WP = X_WP;
    sweep.frames.push_back(row);
    // The image, flipped to MF (the third letter, elevation, does not move a 2D frame's pixels).
    cv::Mat img = f.image.clone();
    const bool flip_x = s.orientation[0] == 'U', flip_y = s.orientation[1] == 'N';
    if (flip_x && flip_y) cv::flip(img, img, -1);
    else if (flip_x) cv::flip(img, img, 1);
    else if (flip_y) cv::flip(img, img, 0);
    out.images.push_back(img);
  }
  if (sweep.frames.empty()) throw InputError(path + ": no valid frame (every frame's image, probe pose or calibration is INVALID)");
  if (!skipped_text.empty()) {
    const size_t n = out.skipped_frames.size();
    out.warning = path + ": skipped " + std::to_string(n) + " invalid frame" + (n == 1 ? "" : "s") + ": " + skipped_text +
                  (n > kListedSkips ? ", and " + std::to_string(n - kListedSkips) + " more" : "");
  }
  // The spacing a file states apart from a calibration: ElementSpacing, unless PLUS's 1 1.
  const bool element_spacing_stated = !(s.element_spacing[0] == 1 && s.element_spacing[1] == 1);
  const std::string element_spacing_text =
      ExactText(s.element_spacing[0]) + " " + ExactText(s.element_spacing[1]) + " " + ExactText(s.element_spacing[2]);
  if (element_spacing_stated && (!(s.element_spacing[0] > 0) || !(s.element_spacing[1] > 0)))
    throw InputError(path + ": ElementSpacing: must be positive mm per pixel, or PLUS's 1 1 1 (spacing in the calibration) (got " +
                     element_spacing_text + ")");
  // The calibration and the spacing.
  if (o.calibration) {
    sweep.header.X_PI = o.calibration->X_PI;
    sweep.header.pose_time_offset_s = o.calibration->pose_time_offset_s;
    const auto& cs = o.calibration->pixel_spacing_mm;
    if (cs[0] > 0 && cs[1] > 0) {
      sweep.header.pixel_spacing_mm = cs;
      out.spacing_source = "calibration file's pixel_spacing_mm";
    } else if (element_spacing_stated) {
      sweep.header.pixel_spacing_mm = {s.element_spacing[0], s.element_spacing[1]};
      out.spacing_source = "the file's ElementSpacing";
    } else {
      throw InputError(path + ": ElementSpacing: " + element_spacing_text +
                       " is PLUS's 'spacing in the calibration', and the calibration file has no pixel_spacing_mm "
                       "(write pixel_spacing_mm: [lateral, axial] in it, as bifurc calibrate does, or give the file's "
                       "ImageToProbe, or a PLUS calibration .xml with --calibration)");
    }
    out.image_plane.X_PI = o.calibration->X_PI.ToPose();
    out.image_plane.pixel_spacing_mm = sweep.header.pixel_spacing_mm;
  } else if (have_calibration) {
    const std::string& where = calibration_where;
    const ImagePlane plane = ImagePlaneOf(image_to_probe, o.max_skew_deg, where, image_to_probe);
    out.image_plane = plane;
    sweep.header.X_PI = CalibrationConfig::FromPose(plane.X_PI);
    sweep.header.pixel_spacing_mm = plane.pixel_spacing_mm;
    out.spacing_source = o.image_to_probe + "'s columns";
    if (std::abs(plane.skew_deg) > 1e-6) {
      ImagePlane orthogonal = plane;
      orthogonal.skew_deg = 0;
      const double moved = ImagePointDistanceMm(plane, orthogonal, first.cols, first.rows);
      out.notes.push_back(where + ": image axes " + ExactText(std::round(std::abs(plane.skew_deg) * 1000) / 1000) +
                          " deg from orthogonal: read as spacing " + ExactText(std::round(plane.pixel_spacing_mm[0] * 1e6) / 1e6) + " x " +
                          ExactText(std::round(plane.pixel_spacing_mm[1] * 1e6) / 1e6) +
                          " mm and the rotation closest to it (image corners move by at most " +
                          ExactText(std::round(moved * 1000) / 1000) + " mm)");
    }
  } else {
    // No calibration (bifurc calibrate without a prior): the spacing is the file's, or nominal.
    out.has_calibration = false;
    if (element_spacing_stated) {
      sweep.header.pixel_spacing_mm = {s.element_spacing[0], s.element_spacing[1]};
      out.spacing_source = "the file's ElementSpacing";
    } else if (o.nominal_spacing_mm[0] > 0 && o.nominal_spacing_mm[1] > 0) {
      sweep.header.pixel_spacing_mm = o.nominal_spacing_mm;
      out.spacing_stated = false;
      out.spacing_source = o.nominal_spacing_source;
    } else {
      throw InputError(path + ": ElementSpacing: " + element_spacing_text +
                       " is PLUS's 'spacing in the calibration', and there is no " + o.image_to_probe +
                       "Transform (give a device set with a nominal spacing to --wires, or "
                       "--set calibration.estimator.nominal_pixel_spacing_mm=[LATERAL,AXIAL])");
    }
    out.image_plane.pixel_spacing_mm = sweep.header.pixel_spacing_mm;
  }
  return out;
}

PlusSequence PlusFromSweep(const RecordedSweep& sweep, const std::vector<cv::Mat>& images) {
  BIFURC_CHECK(images.size() == sweep.frames.size());
  PlusSequence s;
  s.orientation = "MF";
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (const SweepFrame& f : sweep.frames) {
    times.push_back(f.time_s);
    poses.push_back(f.X_WP);
  }
  const PoseInterpolator interpolate(times, poses);
  const double offset = sweep.header.pose_time_offset_s;
  Eigen::Matrix4d image_to_probe = MatrixMm(sweep.header.X_PI.ToPose());
  image_to_probe.col(0) *= sweep.header.pixel_spacing_mm[0];
  image_to_probe.col(1) *= sweep.header.pixel_spacing_mm[1];
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    PlusFrame f;
    f.image = images[k].isContinuous() ? images[k] : images[k].clone();
    f.timestamp_s = sweep.frames[k].time_s;
    f.other_fields.emplace_back("FrameNumber", std::to_string(sweep.frames[k].frame));
    f.transforms["ImageToProbe"] = {image_to_probe, true, true};
    const Eigen::Isometry3d X_WP = offset == 0 ? sweep.frames[k].X_WP : interpolate.At(f.timestamp_s + offset);
    f.transforms["ProbeToReference"] = {MatrixMm(X_WP), true, true};
    s.frames.push_back(f);
  }
  return s;
}

}  // namespace bifurc::formats
