#pragma once
/// @file
/// `report.html`: one page per output folder of `bifurc run`, `bifurc suite` and `bifurc sweep`
/// (docs/outputs.md "report.html"), drawn from the folder's own files alone, so that
/// `bifurc report DIR` redraws it for any existing folder. A page is one self-contained HTML
/// file: its data, styles and scripts (ours, and the plotting library embedded at build time
/// from npm, tools/report/README.md) are inline; besides the files it links to it loads only
/// the run's frame images (report_data/frames/) and, for the run pages of a suite or sweep,
/// the folder's one shared copy of the plotting library (PageOptions::shared_plotting). It
/// opens from the file system with no server and no network.
///
/// - run: the verdict and metrics of result.json, a frame viewer (slider and keys) over the
///   B-mode frames with the true lumen outlines, the segmentation and BIFURC's detections, the
///   tracks before and after merging with the detected bifurcations, the insertion point, the
///   true centrelines, carinas and insertion range in an interactive 3D view, the per-stage
///   times, and links to every file of the folder;
/// - suite: the runs in a sortable table with their verdict against the baseline, each linking
///   to its run's page, and the aggregate with its tolerances;
/// - sweep: the aggregate per configuration in a sortable table, the one- and two-key plots,
///   the best configurations and links to the runs that were saved (bifurc sweep --save-runs).

#include <nlohmann/json.hpp>
#include <string>

namespace bifurc::report {

/// The kinds of page.
enum class PageKind { kRun, kSuite, kSweep };

/// Options of WriteReportPage.
struct PageOptions {
  /// Also (re)write the pages of the runs a suite or sweep folder holds (runs/.../report.html).
  bool nested = true;
  /// Where the page finds the plotting library: empty, inline in the page; else a path relative
  /// to the page's folder of the copy WriteSharedPlotting wrote, which the page loads when it
  /// draws its first chart (the run pages of a suite or sweep share one copy instead of holding
  /// 1.75 MB each).
  std::string shared_plotting;
};

/// Writes DIR/report_assets/plotly-gl3d.js, the plotting library of run pages, for the run
/// pages under DIR to share. Returns its path.
std::string WriteSharedPlotting(const std::string& dir);

/// The options of the page of a run in `run_dir` under `root`, a suite or sweep folder holding
/// the shared plotting library (WriteSharedPlotting): not nested, the library's relative path.
PageOptions NestedRunPageOptions(const std::string& root, const std::string& run_dir);

/// The kind of page DIR gets, from DIR/result.json's `command`.
/// @throws InputError naming the path: "DIR: no such folder", "DIR: not a bifurc output folder
/// (no result.json)", "DIR/result.json: not JSON (...)", "DIR: a shard of a sweep (...)",
/// "DIR: a `bifurc X` folder; report.html is written for run, suite and sweep folders".
PageKind PageKindOf(const std::string& dir);

/// The HTML of DIR's page (nothing written). Throws as PageKindOf, and InputError naming a file
/// the page needs that is missing or malformed.
std::string ReportPageHtml(const std::string& dir, const PageOptions& options = {});

/// Writes DIR/report.html (atomically) and returns its path; with `options.nested`, first the
/// pages of the runs a suite or sweep folder holds. Throws as ReportPageHtml.
std::string WriteReportPage(const std::string& dir, const PageOptions& options = {});

/// The page's data as JSON (what the page's scripts draw; tests compare it with the files).
nlohmann::json ReportPageData(const std::string& dir, PageKind* kind = nullptr);

}  // namespace bifurc::report
