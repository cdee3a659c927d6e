#include "tools/report/report.h"

#include <algorithm>
#include <filesystem>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/small_helpers.h"
#include "tools/report/assets.h"
#include "tools/report/page_data.h"

namespace bifurc::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace internal {

json ReadJsonFile(const fs::path& path) {
  const std::string text = ReadTextFile(path.string());
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    if (what.size() > 100) what = what.substr(0, 100) + "...";
    throw InputError(path.string() + ": not JSON (" + what + ")");
  }
}

json ReadJsonIfPresent(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return nullptr;
  return ReadJsonFile(path);
}

std::string TextIfPresent(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "";
  return ReadTextFile(path.string());
}

json FileList(const fs::path& dir, const std::vector<std::string>& skip) {
  std::vector<std::pair<std::string, uintmax_t>> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), dir, ec);
    const std::string top = rel.begin()->string();
    if (it.depth() == 0 && it->is_directory(ec) && std::find(skip.begin(), skip.end(), top) != skip.end()) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec)) continue;
    const std::string name = rel.generic_string();
    if (name == "report.html" || name.find(".tmp") != std::string::npos) continue;
    files.emplace_back(name, it->file_size(ec));
  }
  std::sort(files.begin(), files.end());
  json list = json::array();
  for (const auto& [name, bytes] : files) list.push_back({{"path", name}, {"bytes", bytes}});
  return list;
}

}  // namespace internal

namespace {

// Reads DIR/result.json after checking the folder.
json ResultOf(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(dir.string() + ": no such folder");
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  if (!fs::exists(dir / "result.json", ec))
    throw InputError(dir.string() + ": not a bifurc output folder (no result.json; a run that failed or is " +
                     "still running has none)");
  json result = internal::ReadJsonFile(dir / "result.json");
  if (!result.is_object() || !result.contains("command") || !result["command"].is_string())
    throw InputError((dir / "result.json").string() + ": not a bifurc result (no \"command\")");
  return result;
}

PageKind KindOf(const fs::path& dir, const json& result) {
  const std::string command = result["command"].get<std::string>();
  if (command == "run") return PageKind::kRun;
  if (command == "suite") return PageKind::kSuite;
  if (command == "sweep") {
    if (result.contains("shard"))
      throw InputError(dir.string() + ": a shard of a sweep (shard " + result["shard"].dump() + " of " +
                       result.value("shards", json(nullptr)).dump() + "); combine the shards with bifurc merge, " +
                       "which writes the sweep's report.html");
    return PageKind::kSweep;
  }
  throw InputError(dir.string() + ": a `bifurc " + Printable(command, 30) +
                   "` folder; report.html is written for run, suite and sweep folders");
}

// JSON inside <script type="application/json">: no '<' may appear raw (it could close the
// element); outside strings JSON has none, inside them \u003c is the same character.
std::string ScriptJson(const json& data) {
  const std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 50);
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string EscapeHtml(const std::string& s) { return bifurc::internal::EscapeMarkup(s); }

std::string Html(PageKind kind, const json& data, const PageOptions& options) {
  const char* script = kind == PageKind::kRun ? "run.js" : kind == PageKind::kSuite ? "suite.js" : "sweep.js";
  const char* plotting = kind == PageKind::kRun ? "plotly-gl3d.js" : kind == PageKind::kSweep ? "plotly-cartesian.js" : "";
  std::string html;
  html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"bifurc " + EscapeHtml(data.value("bifurc_version", "")) + "\">\n";
  html += "<title>" + EscapeHtml(data.value("title", "bifurc report")) + "</title>\n";
  // No request leaves the folder: a favicon request would fail on file://.
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += "<style>\n" + std::string(Asset("report.css")) + "\n</style>\n</head>\n<body>\n";
  html += "<noscript><p class=\"missing\">This page draws its tables and charts with JavaScript; the files it "
          "shows are in its folder.</p></noscript>\n";
  html += "<main id=\"app\" data-kind=\"" + std::string(script).substr(0, std::string(script).find('.')) + "\"";
  if (*plotting && !options.shared_plotting.empty())
    html += " data-plotting-src=\"" + EscapeHtml(options.shared_plotting) + "\"";
  html += "></main>\n";
  html += "<script type=\"application/json\" id=\"bifurc-data\">" + ScriptJson(data) + "</script>\n";
  // The page's script builds the page; the plotting library is inline as text, and compiled
  // (common.js LoadPlotting) when the first chart is drawn: parsing it takes longer than
  // everything else on the page, and the first screen of a run has no chart.
  html += "<script>\n" + std::string(Asset("common.js")) + "\n" + std::string(Asset(script)) + "\n</script>\n";
  if (*plotting && options.shared_plotting.empty())
    html += "<script type=\"text/plain\" id=\"bifurc-plotting\">\n" + std::string(Asset(plotting)) + "\n</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace

PageKind PageKindOf(const std::string& dir) { return KindOf(dir, ResultOf(dir)); }

json ReportPageData(const std::string& dir_text, PageKind* kind_out) {
  const fs::path dir(dir_text);
  const json result = ResultOf(dir);
  const PageKind kind = KindOf(dir, result);
  if (kind_out) *kind_out = kind;
  json data = kind == PageKind::kRun     ? internal::RunPageData(dir, result)
              : kind == PageKind::kSuite ? internal::SuitePageData(dir, result)
                                         : internal::SweepPageData(dir, result);
  data["bifurc_version"] = "0.1.0";
  fs::path name = fs::absolute(dir).lexically_normal();
  if (name.filename().empty()) name = name.parent_path();
  data["folder"] = name.filename().string();
  data["plotting"] = HasPlottingLibrary();
  return data;
}

std::string ReportPageHtml(const std::string& dir, const PageOptions& options) {
  PageKind kind;
  const json data = ReportPageData(dir, &kind);
  return Html(kind, data, kind == PageKind::kRun ? options : PageOptions{});
}

std::string WriteSharedPlotting(const std::string& dir) {
  const fs::path path = fs::path(dir) / "report_assets" / "plotly-gl3d.js";
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(path.parent_path().string() + ": cannot create directory: " + ec.message());
  WriteFileAtomic(path.string(), std::string(Asset("plotly-gl3d.js")));
  return path.string();
}

PageOptions NestedRunPageOptions(const std::string& root, const std::string& run_dir) {
  PageOptions o;
  o.nested = false;
  o.shared_plotting =
      (fs::path(root) / "report_assets" / "plotly-gl3d.js").lexically_relative(fs::path(run_dir)).generic_string();
  return o;
}

std::string WriteReportPage(const std::string& dir_text, const PageOptions& options) {
  const fs::path dir(dir_text);
  const PageKind kind = PageKindOf(dir_text);
  if (options.nested && kind != PageKind::kRun) {
    const std::vector<fs::path> runs = kind == PageKind::kSuite ? internal::SuiteRunDirs(dir) : internal::SweepRunDirs(dir);
    if (!runs.empty()) WriteSharedPlotting(dir_text);
    for (const fs::path& run : runs) WriteReportPage(run.string(), NestedRunPageOptions(dir_text, run.string()));
  }
  const std::string path = (dir / "report.html").string();
  WriteFileAtomic(path, ReportPageHtml(dir_text, options));
  return path;
}

}  // namespace bifurc::report
