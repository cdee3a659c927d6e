#include "tools/report/viewer_data.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/parallel.h"
#include "sim/ultrasound/ultrasound_config.h"
#include "tools/report/jpeg_writer.h"

namespace bifurc::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// 0.01 mm (or px) is below anything the page can show: shorter files.
double Round2(double v) { return std::round(v * 100.0) / 100.0; }

json PointMm(const Eigen::Vector3d& p_m) {
  return {Round2(p_m.x() * 1e3), Round2(p_m.y() * 1e3), Round2(p_m.z() * 1e3)};
}

std::string FrameImageName(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "frames/%05d.jpg", frame);
  return buf;
}

// A pixel coordinate of a path: integers and halves only, so the shortest form is exact.
void AppendCoordinate(std::ostringstream& os, double v) {
  if (v == std::floor(v)) os << static_cast<long long>(v);
  else os << std::floor(v) << ".5";
}

// The true vessels' centrelines in W (mm) and their equivalent radii (mm).
json CentrelinesJson(const RunResult& r) {
  json vessels = json::array();
  const Eigen::Isometry3d& X_WL = r.poses->X_WL;
  for (const VesselTree& tree : r.anatomy->drawn.scene.trees)
    for (const Vessel& v : tree.vessels) {
      json points = json::array(), radii = json::array();
      for (const CentrelineNode& n : v.nodes) {
        points.push_back(PointMm(X_WL * n.p_L));
        radii.push_back(Round2(std::sqrt(n.semi_width_m * n.semi_height_m) * 1e3));
      }
      vessels.push_back({{"id", v.id}, {"name", v.name}, {"kind", EnumName(v.kind)}, {"tree", tree.name},
                         {"parent_id", v.parent_id}, {"points_mm", points}, {"radius_mm", radii}});
    }
  return {{"frame", "W (the sweep's robot base frame); millimetres; the leg pose of the first frame"},
          {"vessels", vessels}};
}

}  // namespace

std::string OutlinePath(const cv::Mat& mask, double tolerance_px) {
  BIFURC_CHECK(mask.type() == CV_8UC1);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  std::ostringstream os;
  for (const std::vector<cv::Point>& c : contours) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(c, simple, tolerance_px, true);
    if (simple.empty()) continue;
    for (size_t i = 0; i < simple.size(); ++i) {
      os << (i == 0 ? (os.tellp() > 0 ? " M" : "M") : " L");
      AppendCoordinate(os, simple[i].x + 0.5);
      os << " ";
      AppendCoordinate(os, simple[i].y + 0.5);
    }
    os << " Z";
  }
  return os.str();
}

void WriteRunViewerData(const std::string& dir, const RunResult& r, const ViewerDataOptions& options) {
  BIFURC_CHECK(r.frames != nullptr && r.segmentation != nullptr && r.poses != nullptr);
  BIFURC_CHECK(options.max_side_px >= 16);
  const fs::path data = fs::path(dir) / "report_data";
  std::error_code ec;
  fs::remove_all(data / "frames", ec);  // frames of an earlier run in this folder
  fs::create_directories(data / "frames", ec);
  if (ec) throw InputError((data / "frames").string() + ": cannot create directory: " + ec.message());

  // Which label ids are vessels (the truth outlines), with their names and kinds.
  std::map<int, json> vessels;
  for (const json& l : r.frames->label_info)
    if (l.value("in_masks", false))
      vessels[l["id"].get<int>()] = {{"name", l.value("name", "")}, {"kind", l.value("vessel_kind", "")}};
  json labels = json::object();
  for (const auto& [id, info] : vessels) labels[std::to_string(id)] = info;

  const RecordedSweep& sweep = r.poses->sweep;
  const ProbeGeometry g = MakeProbeGeometry(r.scenario.probe);
  const size_t n = sweep.frames.size();
  int width = 0, height = 0, shrink = 1;
  if (n > 0) {
    width = r.frames->bmode[0].cols;
    height = r.frames->bmode[0].rows;
    shrink = static_cast<int>(std::ceil(std::max(width, height) / static_cast<double>(options.max_side_px)));
  }
  // One frame: its JPEG written, its entry of frames.json made.
  auto frame_entry = [&](size_t k) -> json {
    const cv::Mat& bmode = r.frames->bmode[k];
    BIFURC_CHECK(bmode.cols == width && bmode.rows == height);
    cv::Mat small = bmode;
    if (shrink > 1) cv::resize(bmode, small, cv::Size(width / shrink, height / shrink), 0, 0, cv::INTER_AREA);
    const std::string image = FrameImageName(sweep.frames[k].frame);
    WriteFileAtomic((data / image).string(), EncodeJpegGray(small, options.jpeg_quality, (data / image).string()));

    // Outlines: each true vessel present in the frame, then the segmentation.
    json truth = json::array();
    const cv::Mat& label_mask = r.frames->labels[k];
    for (const auto& [id, info] : vessels) {
      cv::Mat mask = label_mask == id;
      if (cv::countNonZero(mask) == 0) continue;
      truth.push_back({{"id", id}, {"path", OutlinePath(mask)}});
    }
    cv::Mat seg = r.segmentation->output.masks[k] != 0;
    // The image's outline in W: pixel (u, v) is (u * pixel_x, v * pixel_y, 0) in I
    // (docs/frames.md), so the image spans u, v in [-0.5, size - 0.5].
    json plane = json::array();
    const double u0 = -0.5 * g.pixel_x_m, u1 = (width - 0.5) * g.pixel_x_m;
    const double v0 = -0.5 * g.pixel_y_m, v1 = (height - 0.5) * g.pixel_y_m;
    for (const auto& [u, v] : {std::pair<double, double>{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}})
      plane.push_back(PointMm(r.poses->X_WI[k] * Eigen::Vector3d(u, v, 0)));
    return {{"index", k},
            {"frame", sweep.frames[k].frame},
            {"time_s", sweep.frames[k].time_s},
            {"p_WI_mm", PointMm(r.poses->X_WI[k].translation())},
            {"p_WP_mm", PointMm(sweep.frames[k].X_WP.translation())},
            {"plane_mm", plane},
            {"image", image},
            {"truth", truth},
            {"segmentation", OutlinePath(seg)}};
  };
  // The frames on up to 4 threads: the same files and entries as one after the other; of
  // several failures, the first in frame order is thrown.
  std::vector<json> entries(n);
  ForEachIndex(n, 8, [&](size_t k) { entries[k] = frame_entry(k); });
  json frames = json::array();
  for (json& e : entries) frames.push_back(std::move(e));
  json j{{"format", "bifurc report_data/frames.json 1"},
         {"image_px", {width, height}},
         {"stored_px", {width / shrink, height / shrink}},
         {"note", "outline paths are SVG path data in pixels of image_px (pixel (u, v) covers [u, u+1] x [v, v+1])"},
         {"labels", labels},
         {"frames", frames}};
  WriteFileAtomic((data / "frames.json").string(), j.dump() + "\n");
  if (r.anatomy) WriteFileAtomic((data / "centrelines.json").string(), CentrelinesJson(r).dump() + "\n");
  else fs::remove(data / "centrelines.json", ec);
  WriteNeedleViewerData(data, r, options.jpeg_quality);
}

}  // namespace bifurc::report
