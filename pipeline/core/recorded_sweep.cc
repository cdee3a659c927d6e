#include "pipeline/core/recorded_sweep.h"

#include "pipeline/core/parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/pose.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFramesHeader = "frame,time_s,px_mm,py_mm,pz_mm,qw,qx,qy,qz,mask,image";
// The same with the optional colour Doppler column.
// The optional columns, in this order after the fixed ones.
constexpr const char* kDopplerColumn = "doppler";
constexpr const char* kForceColumn = "force_n";

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// The shortest decimal text that reads back to exactly `v` (at most 17 significant digits): a
// robot clock in epoch seconds needs 16 digits to keep its frames apart.
std::string ShortestDouble(double v) {
  for (int p = 12; p < 17; ++p) {
    std::ostringstream t;
    t << std::setprecision(p) << v;
    if (std::strtod(t.str().c_str(), nullptr) == v) return t.str();
  }
  std::ostringstream t;
  t << std::setprecision(17) << v;
  return t.str();
}

std::string FormatDouble(double v, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}
}  // namespace

void CalibrationConfig::Validate() const {
  double n2 = 0;
  for (double c : rotation_wxyz) n2 += c * c;
  if (std::abs(std::sqrt(n2) - 1.0) > 1e-3)
    throw ValidationError("rotation_wxyz", "must be a unit quaternion (norm within 1e-3 of 1)",
                          FormatDouble(std::sqrt(n2), 6) + " = norm");
}

Eigen::Isometry3d CalibrationConfig::ToPose() const {
  const Eigen::Quaterniond q(rotation_wxyz[0], rotation_wxyz[1], rotation_wxyz[2],
                             rotation_wxyz[3]);
  return MakePose(Eigen::Vector3d(translation_mm[0], translation_mm[1], translation_mm[2]) * 1e-3,
                  q);
}

CalibrationConfig CalibrationConfig::FromPose(const Eigen::Isometry3d& X_PI) {
  CalibrationConfig c;
  const Eigen::Vector3d p = X_PI.translation() * 1e3;
  const Eigen::Quaterniond q = CanonicalQuaternion(X_PI);
  c.translation_mm = {p.x(), p.y(), p.z()};
  c.rotation_wxyz = {q.w(), q.x(), q.y(), q.z()};
  return c;
}

template <typename Archive>
void SweepHeader::Serialize(Archive* a) {
  a->Visit("image_width_px", &image_width_px, "mask/image width", Range::Closed(1, 16384));
  a->Visit("image_height_px", &image_height_px, "mask/image height", Range::Closed(1, 16384));
  a->Visit("pixel_spacing_mm", &pixel_spacing_mm, "[lateral, axial] pixel size",
           Range::Positive());
  a->Visit("X_PI", &X_PI, "image plane I in probe frame P");
  a->Visit("pose_time_offset_s", &pose_time_offset_s, "added to image times to get pose times",
           Range::Closed(-10, 10));
  a->Visit("frames", &frames, "frames table, relative to the sweep folder");
}
template void SweepHeader::Serialize(YamlReader*);
template void SweepHeader::Serialize(YamlWriter*);
template void SweepHeader::Serialize(KeyDocWriter*);

void SweepHeader::Validate() const {
  if (frames.empty()) throw ValidationError("frames", "must name the frames table", "''");
}

SweepHeader ParseSweepHeader(const std::string& text, const std::string& name) {
  const YAML::Node root = ParseYamlText(text, name);
  if (!root || root.IsNull())
    throw InputError(name + ": empty file (expected the sweep header: image_width_px, "
                     "image_height_px, pixel_spacing_mm, X_PI, frames)");
  SweepHeader header;
  YamlSource source{name, {}, {}};
  ReadConfig(root, "", &source, &header);
  return header;
}

namespace {
// A force_n cell: empty (not measured: NaN) or a finite number >= 0 (N).
double ParseForce(const std::string& cell, const std::string& where) {
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  const char* begin = cell.c_str();
  char* end = nullptr;
  const double v = std::isspace(static_cast<unsigned char>(cell[0])) ? 0 : std::strtod(begin, &end);
  if (end != begin + cell.size() || !std::isfinite(v) || v < 0)
    throw InputError(where + ": " + kForceColumn + ": must be empty or a finite number >= 0 (N) (got '" +
                     Printable(cell) + "')");
  return v;
}
}  // namespace

std::vector<SweepFrame> ParseFramesCsv(const std::string& text, const std::string& csv_path) {
  // Strict header, one row per frame, monotonic times and frame numbers, finite poses.
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv_path + ": empty file (expected header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string fixed = kFramesHeader;
  const std::string extra = line.compare(0, fixed.size(), fixed) == 0 ? line.substr(fixed.size()) : "?";
  const std::string doppler = std::string(",") + kDopplerColumn, force = std::string(",") + kForceColumn;
  if (extra != "" && extra != doppler && extra != force && extra != doppler + force)
    throw InputError(csv_path + ":1: header must be '" + fixed + "', optionally followed by '" + doppler +
                     "' and/or '" + force + "' (got '" + Printable(line) + "')");
  const bool with_doppler = extra.compare(0, doppler.size(), doppler) == 0;
  const bool with_force = extra.size() >= force.size() && extra.compare(extra.size() - force.size(), force.size(), force) == 0;
  const std::vector<std::string> names = SplitCsvLine(line);
  std::vector<SweepFrame> frames;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line == "\r") continue;
    const auto cells = SplitCsvLine(line);
    const std::string where = csv_path + ":" + std::to_string(row);
    if (cells.size() != names.size())
      throw InputError(where + ": expected " + std::to_string(names.size()) + " columns (got " +
                       std::to_string(cells.size()) + ")");
    double v[9];
    for (int c = 0; c < 9; ++c) {
      // strtod, not stod: stod throws on subnormal values, which are numbers.
      const char* begin = cells[c].c_str();
      char* end = nullptr;
      const bool ok = !cells[c].empty() && !std::isspace(static_cast<unsigned char>(cells[c][0]));
      if (ok) v[c] = std::strtod(begin, &end);
      if (!ok || end != begin + cells[c].size())
        throw InputError(where + ": " + names[c] + ": not a number (got '" + Printable(cells[c]) + "')");
      if (!std::isfinite(v[c]))
        throw InputError(where + ": " + names[c] + ": must be finite (got '" + Printable(cells[c]) + "')");
    }
    SweepFrame f;
    if (v[0] != std::floor(v[0]) || v[0] < 0 || v[0] > std::numeric_limits<int>::max())
      throw InputError(where + ": frame: must be a non-negative integer below 2^31 (got '" +
                       Printable(cells[0]) + "')");
    f.frame = static_cast<int>(v[0]);
    f.time_s = v[1];
    const Eigen::Quaterniond q(v[5], v[6], v[7], v[8]);
    if (!std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-3)
      throw InputError(where + ": qw,qx,qy,qz: must be a unit quaternion (got norm " +
                       FormatDouble(q.norm(), 6) + ")");
    f.X_WP = MakePose(Eigen::Vector3d(v[2], v[3], v[4]) * 1e-3, q);
    f.mask = cells[9];
    f.image = cells[10];
    if (with_doppler) f.doppler = cells[11];
    if (with_force) f.force_n = ParseForce(cells.back(), where);
    if (f.mask.empty()) throw InputError(where + ": mask: empty (every frame needs a mask)");
    if (!frames.empty()) {
      const SweepFrame& prev = frames.back();
      if (!(f.time_s > prev.time_s))
        throw InputError(where + ": time_s: must increase (got " + cells[1] + " after " +
                         FormatDouble(prev.time_s, 12) + ")");
      if (f.frame <= prev.frame)
        throw InputError(where + ": frame: must increase (got " + cells[0] + " after " +
                         std::to_string(prev.frame) + ")");
    }
    frames.push_back(f);
  }
  if (frames.empty()) throw InputError(csv_path + ": no frames (a header and no rows)");
  return frames;
}

RecordedSweep ReadSweep(const std::string& dir) {
  RecordedSweep sweep;
  sweep.dir = dir;
  const std::string yaml_path = (fs::path(dir) / "sweep.yaml").string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a directory (expected a recorded sweep)");
  if (!fs::exists(yaml_path, ec)) throw InputError(yaml_path + ": missing (a recorded sweep needs sweep.yaml)");
  sweep.header = ParseSweepHeader(ReadTextFile(yaml_path), yaml_path);
  const std::string csv_path = (fs::path(dir) / sweep.header.frames).string();
  if (!fs::exists(csv_path, ec))
    throw InputError(csv_path + ": missing (named by " + yaml_path + ": frames)");
  sweep.frames = ParseFramesCsv(ReadTextFile(csv_path), csv_path);
  return sweep;
}

std::string SweepFramePath(const RecordedSweep& sweep, const SweepFrame& f, const std::string& column,
                           const std::string& name) {
  const std::string path = (fs::path(sweep.dir) / name).string();
  if (const FileProblem p = CheckRegularFile(path))
    throw InputError((fs::path(sweep.dir) / sweep.header.frames).string() + ": frame " + std::to_string(f.frame) +
                     ": " + column + " " + path + ": " + p.reason);
  return path;
}

namespace {
// LoadSweepMask into *m, reusing its buffer when it already has the frame's size and type.
void LoadSweepMaskInto(const RecordedSweep& sweep, size_t i, cv::Mat* m) {
  BIFURC_CHECK(i < sweep.frames.size());
  const SweepFrame& f = sweep.frames[i];
  const std::string path = (fs::path(sweep.dir) / f.mask).string();
  const std::string where = path + " (frame " + std::to_string(f.frame) + ")";
  if (const FileProblem p = CheckRegularFile(path))
    throw InputError(where + (p.missing ? ": mask file missing" : ": mask unreadable (" + p.reason + ")"));
  cv::Mat decoded = *m;
  try {
    ReadPngInto(path, &decoded);
  } catch (const ImageFileError& e) {
    throw InputError(where + ": mask unreadable (" + e.reason() + ")");
  }
  if (decoded.channels() != 1)
    throw InputError(where + ": mask must be single-channel (got " +
                     std::to_string(decoded.channels()) + " channels)");
  if (decoded.cols != sweep.header.image_width_px || decoded.rows != sweep.header.image_height_px)
    throw InputError(where + ": mask size " + std::to_string(decoded.cols) + "x" +
                     std::to_string(decoded.rows) + " does not match sweep.yaml image_width_px x " +
                     "image_height_px " + std::to_string(sweep.header.image_width_px) + "x" +
                     std::to_string(sweep.header.image_height_px));
  if (decoded.depth() == CV_8U) {
    decoded.convertTo(*m, CV_16U);  // into *m's buffer when its size and type fit
  } else if (decoded.depth() == CV_16U) {
    if (decoded.data != m->data) *m = decoded;
  } else {
    throw InputError(where + ": mask must be 8 or 16 bit");
  }
}
}  // namespace

cv::Mat LoadSweepMask(const RecordedSweep& sweep, size_t i) {
  cv::Mat m;
  LoadSweepMaskInto(sweep, i, &m);
  return m;
}

std::vector<cv::Mat> LoadSweepMasks(const RecordedSweep& sweep) {
  // One block for all frames (ImageSlab, in huge pages): one allocation instead of one per frame.
  const size_t n = sweep.frames.size();
  std::vector<cv::Mat> masks = ImageSlab(n, sweep.header.image_height_px, sweep.header.image_width_px, CV_16UC1);
  // Decoded on up to 4 threads: the same pixels whatever their number. Of several unreadable
  // masks, the error of the first in frame order is the one reported, as when they were read
  // one after the other.
  ForEachIndex(n, 16, [&](size_t i) {
    cv::Mat m = masks[i];
    LoadSweepMaskInto(sweep, i, &m);
    if (m.data != masks[i].data) m.copyTo(masks[i]);
  });
  return masks;
}

std::string FramesCsvText(const std::vector<SweepFrame>& rows) {
  std::ostringstream os;
  // The optional columns only when some frame has a value: other sweeps keep their bytes.
  const bool with_doppler =
      std::any_of(rows.begin(), rows.end(), [](const SweepFrame& f) { return !f.doppler.empty(); });
  const bool with_force =
      std::any_of(rows.begin(), rows.end(), [](const SweepFrame& f) { return !std::isnan(f.force_n); });
  os << kFramesHeader << (with_doppler ? std::string(",") + kDopplerColumn : "")
     << (with_force ? std::string(",") + kForceColumn : "") << "\n";
  for (const SweepFrame& f : rows) {
    const Eigen::Vector3d p = f.X_WP.translation() * 1e3;
    const Eigen::Quaterniond q = CanonicalQuaternion(f.X_WP);
    os << f.frame << "," << ShortestDouble(f.time_s) << "," << ShortestDouble(p.x()) << ","
       << ShortestDouble(p.y()) << "," << ShortestDouble(p.z()) << "," << ShortestDouble(q.w())
       << "," << ShortestDouble(q.x()) << "," << ShortestDouble(q.y()) << ","
       << ShortestDouble(q.z()) << "," << f.mask << "," << f.image;
    if (with_doppler) os << "," << f.doppler;
    if (with_force) os << "," << (std::isnan(f.force_n) ? "" : ShortestDouble(f.force_n));
    os << "\n";
  }
  return os.str();
}

void WriteFramesCsv(const std::string& path, const std::vector<SweepFrame>& rows) {
  WriteFileAtomic(path, FramesCsvText(rows));
}

void WriteSweep(const std::string& dir, const RecordedSweep& sweep) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create directory: " + ec.message());
  WriteFramesCsv((fs::path(dir) / sweep.header.frames).string(), sweep.frames);
  const std::string yaml_path = (fs::path(dir) / "sweep.yaml").string();
  WriteFileAtomic(yaml_path, "# BIFURC recorded sweep (docs/recorded-sweep-format.md)\n" +
                                 EmitYaml(YamlWriter::Write(sweep.header)) + "\n");
}

}  // namespace bifurc
