// suite.json (suite_data.h) and the data of a suite's page: result.json, results.csv,
// aggregate.json, suite.json and the run pages.
#include <filesystem>

#include "pipeline/scoring/metrics.h"
#include "pipeline/core/check.h"
#include "tools/report/csv_table.h"
#include "tools/report/page_data.h"
#include "tools/report/suite_data.h"

namespace bifurc::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
json RegressionJson(const Regression& r) {
  return {{"metric", r.metric}, {"baseline", r.baseline}, {"now", r.now}, {"tolerance", r.tolerance},
          {"text", r.Describe()}};
}
}  // namespace

std::string SuiteRunDir(const SuiteRun& run) { return "runs/" + run.label + "/seed" + std::to_string(run.seed); }

json SuiteDescriptionJson(const Suite& suite, const std::vector<SuiteRunResult>& runs, const json* baseline,
                          const std::string& baseline_file, const std::vector<Regression>& regressions) {
  json j;
  j["format"] = "bifurc suite.json 1";
  j["suite"] = suite.name;
  j["file"] = suite.file;
  j["description"] = suite.description;
  json tolerances = json::array();
  for (const Tolerance& t : suite.tolerances)
    tolerances.push_back({{"metric", t.metric}, {"higher_is_worse", t.higher_is_worse}, {"tolerance", t.tolerance}});
  j["tolerances"] = tolerances;
  json list = json::array();
  for (const SuiteRunResult& r : runs)
    list.push_back({{"id", r.run.id}, {"label", r.run.label}, {"seed", r.run.seed},
                    {"scenario", r.run.scenario_file}, {"overrides", r.run.overrides},
                    {"dir", SuiteRunDir(r.run)}});
  j["runs"] = list;
  if (baseline == nullptr || baseline->is_null()) {
    j["baseline"] = nullptr;
    return j;
  }
  json b;
  b["file"] = baseline_file;
  b["aggregate"] = baseline->value("aggregate", json::object());
  json aggregate_regressions = json::array();
  for (const Regression& r : regressions) aggregate_regressions.push_back(RegressionJson(r));
  b["regressions"] = aggregate_regressions;
  json per_run = json::object();
  for (const SuiteRunResult& r : runs) {
    const json base = baseline->contains("runs") && (*baseline)["runs"].contains(r.run.id)
                          ? (*baseline)["runs"][r.run.id]
                          : json::object();
    json regs = json::array();
    for (const Regression& reg : RunRegressions(r, base, suite)) regs.push_back(RegressionJson(reg));
    per_run[r.run.id] = {{"metrics", base}, {"regressions", regs}};
  }
  b["runs"] = per_run;
  j["baseline"] = b;
  return j;
}

namespace internal {

namespace {
// The run folder of results.csv's row `i` (run id LABEL/seedN: runs/LABEL/seedN).
std::string RunDirOf(const CsvTable& t, size_t i) { return "runs/" + t.rows[i][t.Column("run")]; }
}  // namespace

std::vector<fs::path> SuiteRunDirs(const fs::path& dir) {
  const CsvTable t = ReadCsv((dir / "results.csv").string());
  std::vector<fs::path> out;
  std::error_code ec;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const fs::path run = dir / RunDirOf(t, i);
    if (fs::exists(run / "result.json", ec)) out.push_back(run);
  }
  return out;
}

json SuitePageData(const fs::path& dir, const json& result) {
  json d;
  d["kind"] = "suite";
  d["title"] = "bifurc suite " + result.value("suite", std::string("?"));
  d["result"] = result;
  const CsvTable t = ReadCsv((dir / "results.csv").string());
  d["results"] = ColumnsJson(t);
  d["aggregate"] = ReadJsonFile(dir / "aggregate.json");
  d["description"] = ReadJsonIfPresent(dir / "suite.json");
  d["summary"] = TextIfPresent(dir / "summary.txt");
  // Each run's folder and page (when written).
  json runs = json::array();
  std::error_code ec;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string rel = RunDirOf(t, i);
    runs.push_back({{"dir", rel},
                    {"page", fs::exists(dir / rel / "report.html", ec) ? json(rel + "/report.html") : json(nullptr)},
                    {"result", fs::exists(dir / rel / "result.json", ec) ? json(rel + "/result.json") : json(nullptr)}});
  }
  d["runs"] = runs;
  d["files"] = FileList(dir, {"runs"});
  d["metric_registry"] = MetricRegistryJson();  // labels, headings, order, decimals
  return d;
}

}  // namespace internal
}  // namespace bifurc::report
