// The best configurations of a sweep (sweep_rank.h) and the data of a sweep's page:
// result.json, sweep.json, aggregate.csv, results.csv and the saved runs.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "pipeline/scoring/metrics.h"
#include "pipeline/core/check.h"
#include "tools/report/csv_table.h"
#include "tools/report/page_data.h"
#include "tools/report/sweep_rank.h"
#include "tools/studies/sweep.h"

namespace bifurc::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::vector<size_t> RankConfigurations(const CsvTable& aggregate, const std::string& objective) {
  bool known = false, higher = true;
  for (const auto& [name, h] : SweepObjectives())
    if (name == objective) known = true, higher = h;
  if (!known) throw InputError(aggregate.path + ": unknown objective " + Printable(objective, 40));
  const int o = aggregate.Column(objective), s = aggregate.Column("success_rate"),
            f = aggregate.Column("false_positives_per_scan"), e = aggregate.Column("target_error_mean_mm");
  // A column's value oriented so that larger is better; null (empty) is the worst.
  auto key = [&](size_t row, int column, bool hi) {
    const json v = CellJson(aggregate.rows[row][column]);
    if (!v.is_number()) return -std::numeric_limits<double>::infinity();
    const double x = v.get<double>();
    return hi ? x : -x;
  };
  std::vector<size_t> order(aggregate.rows.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    for (const auto& [column, hi] : {std::pair<int, bool>{o, higher}, {s, true}, {f, false}, {e, false}}) {
      const double ka = key(a, column, hi), kb = key(b, column, hi);
      if (ka != kb) return ka > kb;
    }
    return false;
  });
  return order;
}

namespace internal {

std::vector<fs::path> SweepRunDirs(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path runs = dir / "runs";
  if (!fs::is_directory(runs, ec)) return out;
  // runs/configC/LABEL/seedN/result.json
  for (auto it = fs::recursive_directory_iterator(runs, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it.depth() >= 3) it.disable_recursion_pending();
    if (it->path().filename() == "result.json" && it.depth() == 3) out.push_back(it->path().parent_path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

json SweepPageData(const fs::path& dir, const json& result) {
  json d;
  d["kind"] = "sweep";
  const json meta = ReadJsonFile(dir / "sweep.json");
  const std::string base = meta.value("definition", json::object()).value("base", std::string("?"));
  d["title"] = "bifurc sweep " + fs::path(base).filename().string();
  d["result"] = result;
  d["meta"] = meta;
  const CsvTable aggregate = ReadCsv((dir / "aggregate.csv").string());
  d["aggregate"] = ColumnsJson(aggregate);
  const std::string objective = result.value("objective", std::string("success_rate"));
  const std::vector<size_t> rank = RankConfigurations(aggregate, objective);
  json rank_json = json::array();
  for (size_t r : rank) rank_json.push_back(CellJson(aggregate.rows[r][aggregate.Column("config")]));
  d["rank"] = rank_json;
  json objectives = json::object();
  for (const auto& [name, higher] : SweepObjectives()) objectives[name] = higher;
  d["objectives"] = objectives;
  // The rows, a few columns of each (the whole table is results.csv).
  const CsvTable results = ReadCsv((dir / "results.csv").string());
  json rows = json::object();
  for (const char* c : {"row", "config", "run", "seed", "target_covered", "target_found", "target_bifurcation_error_mm",
                        "false_positives", "success", "insertion_hit", "mean_iou"}) {
    const int i = results.Find(c);
    if (i < 0) continue;
    json column = json::array();
    for (const auto& row : results.rows) column.push_back(CellJson(row[i]));
    rows[c] = column;
  }
  d["rows"] = rows;
  // The saved runs (bifurc sweep --save-runs).
  json saved = json::array();
  std::error_code ec;
  for (const fs::path& run : SweepRunDirs(dir)) {
    const fs::path rel = fs::relative(run, dir, ec);
    const std::string config_dir = rel.begin() == rel.end() ? "" : std::next(rel.begin())->string();
    const json r = ReadJsonFile(run / "result.json");
    json config = nullptr;
    if (config_dir.rfind("config", 0) == 0) config = CellJson(config_dir.substr(6));
    saved.push_back({{"dir", rel.generic_string()},
                     {"config", config},
                     {"member", (std::next(rel.begin(), 2)->string() + "/" + std::next(rel.begin(), 3)->string())},
                     {"page", fs::exists(run / "report.html", ec) ? json(rel.generic_string() + "/report.html")
                                                                  : json(nullptr)},
                     {"metrics", r.value("metrics", json::object())}});
  }
  d["saved_runs"] = saved;
  json figures = json::array();
  for (const char* f : {"sweep_lines.png", "sweep_heatmap.png"})
    if (fs::exists(dir / f, ec)) figures.push_back(f);
  d["figures"] = figures;
  d["summary"] = TextIfPresent(dir / "summary.txt");
  d["files"] = FileList(dir, {"runs"});
  d["metric_registry"] = MetricRegistryJson();  // labels, headings, order, decimals
  return d;
}

}  // namespace internal
}  // namespace bifurc::report
