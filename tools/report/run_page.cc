// The data of a run's page: result.json, the pipeline's CSV files, the viewer data
// (report_data/, viewer_data.h) and the folder's files.
#include <filesystem>

#include "pipeline/scoring/metrics.h"
#include "pipeline/core/check.h"
#include "tools/report/csv_table.h"
#include "tools/report/page_data.h"
#include "tools/runner/runner.h"

namespace bifurc::report::internal {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The named columns of a CSV file, column-wise (ColumnsJson), in the order asked.
json Columns(const fs::path& file, const std::vector<std::string>& names) {
  const CsvTable t = ReadCsv(file.string());
  json out = json::object();
  for (const std::string& n : names) {
    const int c = t.Column(n);
    json column = json::array();
    for (const auto& row : t.rows) column.push_back(CellJson(row[c]));
    out[n] = column;
  }
  return out;
}

}  // namespace

json RunPageData(const fs::path& dir, const json& result) {
  json d;
  d["kind"] = "run";
  const std::string scenario = result.value("scenario_file", "");
  d["title"] = "bifurc run " + fs::path(scenario).filename().string();
  json r = result;
  r.erase("resolved_scenario");
  d["result"] = r;
  d["resolved_scenario"] = result.value("resolved_scenario", "");
  d["summary"] = TextIfPresent(dir / "summary.txt");
  d["stage_order"] = StageNames();  // timing_s in the runner's order (its JSON object is sorted)
  d["tracks"] = Columns(dir / "tracks.csv",
                        {"track", "source_track", "frame", "time_s", "x_mm", "y_mm", "z_mm", "interpolated"});
  d["detections"] = Columns(dir / "detections.csv",
                            {"frame", "time_s", "u_px", "v_px", "radius_px", "label", "x_mm", "y_mm", "z_mm"});
  d["segmentation"] = Columns(dir / "segmentation.csv", {"frame", "time_s", "iou", "dice"});
  const json truth = ReadJsonIfPresent(dir / "ground_truth.json");
  d["labels"] = truth.is_object() && truth.contains("labels") ? truth["labels"] : json::array();
  d["image_grid"] = truth.is_object() && truth.contains("image_grid") ? truth["image_grid"] : json(nullptr);
  json frames = ReadJsonIfPresent(dir / "report_data" / "frames.json");
  if (frames.is_object()) frames.erase("note");
  d["frames"] = frames;
  d["centrelines"] = ReadJsonIfPresent(dir / "report_data" / "centrelines.json");
  d["needle"] = ReadJsonIfPresent(dir / "report_data" / "needle.json");  // the site image, the needle frames
  d["files"] = FileList(dir);
  d["metric_registry"] = MetricRegistryJson();  // labels, headings, order, decimals
  return d;
}

}  // namespace bifurc::report::internal
