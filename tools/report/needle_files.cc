#include "tools/report/needle_files.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "sim/ultrasound/needle_scene.h"
#include "tools/report/jpeg_writer.h"
#include "tools/report/viewer_data.h"
#include "tools/runner/image_files.h"
#include "tools/runner/needle_frames.h"

namespace bifurc::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string Numbered(const char* folder, int k, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%s/%05d.%s", folder, k, ext);
  return buf;
}

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

void MakeDir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw InputError(p.string() + ": cannot create directory: " + ec.message());
}

}  // namespace

json WriteNeedleFrames(const std::string& dir, const RunResult& r) {
  if (!r.needle || r.needle->frames_bmode.empty()) return nullptr;
  const NeedleStage& n = *r.needle;
  const ProbeGeometry g = MakeProbeGeometry(r.scenario.probe);
  const fs::path d = fs::path(dir) / "needle";
  std::error_code ec;
  fs::remove_all(d, ec);  // an earlier run's frames
  MakeDir(d / "images");
  MakeDir(d / "labels");
  std::ostringstream csv;
  csv << "frame,advance_mm,tip_x_mm,tip_y_mm,tip_z_mm,u_px,v_px,elevation_mm,in_plane,needle_px\n";
  for (size_t k = 0; k < n.frames_bmode.size(); ++k) {
    WritePng8((d / Numbered("images", static_cast<int>(k), "png")).string(), n.frames_bmode[k]);
    WritePng16((d / Numbered("labels", static_cast<int>(k), "png")).string(), n.frames_labels[k]);
    const Eigen::Vector3d& tip = n.frames_tip_W[k];
    const TipInImage t = TipInImageOf(tip, n.X_WI_site_true, g);
    csv << k << "," << Round3(n.frames_advance_m[k] * 1e3) << "," << Round3(tip.x() * 1e3) << ","
        << Round3(tip.y() * 1e3) << "," << Round3(tip.z() * 1e3) << "," << Round3(t.u_px) << "," << Round3(t.v_px)
        << "," << Round3(t.elevation_m * 1e3) << "," << (t.in_plane ? 1 : 0) << ","
        << cv::countNonZero(n.frames_labels[k] == kNeedleLabel) << "\n";
  }
  WriteFileAtomic((d / "tips.csv").string(), csv.str());
  const Eigen::Isometry3d& X = n.X_WI_site_true;
  json pose = json::array();
  for (int i = 0; i < 4; ++i) {
    json row = json::array();
    for (int j = 0; j < 4; ++j) row.push_back(X.matrix()(i, j) * (j == 3 && i < 3 ? 1e3 : 1.0));
    pose.push_back(row);
  }
  json info = {{"format", "bifurc needle frames 1"},
               {"frames", n.frames_bmode.size()},
               {"needle_label", kNeedleLabel},
               {"image_px", {g.out_width, g.out_height}},
               {"pixel_mm", {g.pixel_x_m * 1e3, g.pixel_y_m * 1e3}},
               {"slice_fwhm_mm", g.elevation_fwhm_m * 1e3},
               {"X_WI_mm", pose},
               {"images", "images/NNNNN.png"},
               {"labels", "labels/NNNNN.png"},
               {"tips", "tips.csv"}};
  WriteFileAtomic((d / "needle.json").string(), info.dump(2) + "\n");
  return {{"count", n.frames_bmode.size()}, {"dir", "needle"}, {"tips", "needle/tips.csv"},
          {"images", "needle/images"}, {"labels", "needle/labels"}, {"info", "needle/needle.json"}};
}

void WriteNeedleViewerData(const fs::path& data, const RunResult& r, int jpeg_quality) {
  std::error_code ec;
  fs::remove_all(data / "needle", ec);
  fs::remove(data / "needle.json", ec);
  if (!r.needle || r.needle->site_bmode.empty()) return;
  const NeedleStage& n = *r.needle;
  const ProbeGeometry g = MakeProbeGeometry(r.scenario.probe);
  MakeDir(data / "needle");
  auto jpeg = [&](const cv::Mat& image, const std::string& name) {
    WriteFileAtomic((data / name).string(), EncodeJpegGray(image, jpeg_quality, (data / name).string()));
    return name;
  };
  // The site image: each true lumen's outline (label ids as frames.json names them), the
  // segmentation's.
  json site = {{"image", jpeg(n.site_bmode, "needle/site.jpg")}};
  std::set<int> ids;
  for (int v = 0; v < n.site_labels.rows; ++v)
    for (int u = 0; u < n.site_labels.cols; ++u)
      if (const int id = n.site_labels.at<uint16_t>(v, u)) ids.insert(id);
  json truth = json::array();
  for (int id : ids) truth.push_back({{"id", id}, {"path", OutlinePath(n.site_labels == id)}});
  site["truth"] = truth;
  if (!n.site_mask.empty()) site["segmentation"] = OutlinePath(n.site_mask != 0);
  json frames = json::array();
  for (size_t k = 0; k < n.frames_bmode.size(); ++k) {
    const TipInImage t = TipInImageOf(n.frames_tip_W[k], n.X_WI_site_true, g);
    frames.push_back({{"index", k},
                      {"advance_mm", Round3(n.frames_advance_m[k] * 1e3)},
                      {"image", jpeg(n.frames_bmode[k], Numbered("needle", static_cast<int>(k), "jpg"))},
                      {"needle", OutlinePath(n.frames_labels[k] == kNeedleLabel)},
                      {"tip_px", {Round3(t.u_px), Round3(t.v_px)}},
                      {"elevation_mm", Round3(t.elevation_m * 1e3)},
                      {"in_plane", t.in_plane}});
  }
  const json j = {{"format", "bifurc report_data/needle.json 1"},
                  {"image_px", {n.site_bmode.cols, n.site_bmode.rows}},
                  {"needle_label", kNeedleLabel},
                  {"site", site},
                  {"frames", frames}};
  WriteFileAtomic((data / "needle.json").string(), j.dump() + "\n");
}

}  // namespace bifurc::report
