/// @file
/// `bifurc run SCENARIO.yaml [--set KEY=VALUE]... --out DIR [--save images,masks,segmentation,needle]`:
/// the whole chain on one scenario, scored against its ground truth (tools/runner/runner.h); the
/// outputs are those of tools/report/run_report.h, then report.html (tools/report/report.h) with its
/// viewer data (report_data/, tools/report/viewer_data.h).

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/commands.h"
#include "tools/runner/progress.h"
#include "tools/report/report.h"
#include "tools/report/viewer_data.h"
#include "tools/report/run_report.h"
#include "tools/runner/runner.h"

namespace bifurc::cli {

namespace {
struct RunCommandOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out;
  std::vector<std::string> save;
  int jobs = 0;
  bool no_figures = false;
  bool quiet = false;
};

void Execute(const RunCommandOptions& o) {
  // Check the folder before the work, so that a bad --out fails at once.
  PrepareOutputDir(o.out);
  const Scenario s = LoadScenario(o.scenario, o.overrides);
  RunOptions ro;
  ro.jobs = o.jobs;
  // As bifurc dataset names the anatomy (the nnunet command layout's case ids).
  ro.name = std::filesystem::path(o.scenario).stem().string() + "-seed" + std::to_string(s.seed);
  ReportOptions report;
  report.figures = !o.no_figures;
  // --save needle: the needle frames (docs/needle.md), apart from the recorded sweep.
  std::vector<std::string> save;
  for (const std::string& what : o.save)
    if (what == "needle") report.save_needle = true;
    else save.push_back(what);
  if (report.save_needle && !s.needle.enabled)
    throw InputError("--save needle: writes the needle's frames, which needle.enabled: false does not send; set "
                     "needle.enabled: true");
  ro.keep_needle_frames = report.save_needle;
  if (!save.empty()) {
    report.save_sweep = true;
    report.files = SweepFiles{false, false, false, false, false};
    report.files.doppler = false;
    for (const std::string& what : save) {
      if (what == "images") report.files.images = true;
      else if (what == "masks") report.files.masks = true;
      else if (what == "segmentation") report.files.segmentation = true;
      else if (what == "plus") report.files.plus = true;
      else if (what == "slicer") report.files.slicer = true;
      else if (what == "doppler") report.files.doppler = true;
      else
        throw InputError("--save " + what + ": must be a list of images | masks | segmentation | plus | slicer | doppler | needle");
    }
    if (!report.files.masks && !report.files.segmentation) report.files.masks = true;  // detect needs masks
  }
  if (report.files.doppler && !s.ultrasound.doppler.enabled)
    throw InputError("--save doppler: writes the colour Doppler frames, which ultrasound.doppler.enabled: false does not "
                     "simulate; set ultrasound.doppler.enabled: true");
  const int total = static_cast<int>(StageNamesOf(s).size());
  int index = 0;
  // Frames done / total, elapsed and time left on a terminal (tools/runner/progress.h).
  auto progress = std::make_shared<StageProgress>("bifurc run:", Progress::Wanted(o.quiet));
  ro.on_progress = [progress](const std::string& stage, size_t done, size_t n) {
    progress->Report(stage, done, n);
  };
  if (!o.quiet)
    ro.on_stage = [&](const StageTime& t) {
      progress->Finish();
      std::ostringstream line;
      line << "bifurc run: [" << ++index << "/" << total << "] " << std::left << std::setw(12) << t.stage << " ";
      if (t.cached) line << "cached";
      else line << std::fixed << std::setprecision(3) << t.seconds << " s";
      // stdout, not stderr: stderr holds nothing but the one-line error of a failed run.
      std::cout << line.str() << std::endl;
    };
  // gnuplot draws the tracks figure while the needle, scoring, diagnosis and the run's other
  // files are made: it starts as soon as the bifurcations are known. The page's data first,
  // result.json last of the run's files, then the page drawn from them.
  std::unique_ptr<TracksFigure> tracks;
  if (report.figures)
    ro.on_bifurcations = [&](const RunResult& partial) { tracks = std::make_unique<TracksFigure>(o.out, partial); };
  const RunResult r = RunScenario(s, ro);
  bifurc::report::WriteRunViewerData(o.out, r);
  WriteRunReport(o.out, r, o.scenario, report, tracks.get());
  std::string page;
  AfterResult(o.out, [&] { page = bifurc::report::WriteReportPage(o.out); });
  if (o.quiet) return;
  std::ifstream summary(o.out + "/summary.txt");
  std::cout << summary.rdbuf();
  std::cout << "  report: " << o.out << "/result.json (summary.txt, detections.csv, tracks.csv, "
            << "segmentation.csv" << (report.save_sweep ? ", sweep/" : "") << (report.save_needle ? ", needle/" : "") << ")\n"
            << "  page: " << page << " (open it in a browser)\n";
}
}  // namespace

void AddRunCommand(CLI::App* app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app->add_subcommand(
      "run",
      "Run one scenario end to end and score it: anatomy (phantom + ground truth) -> poses\n"
      "(scan.poses: straight | robot) -> B-mode frames and exact labels -> segmentation\n"
      "(segmentation.backend: oracle | degraded | classical | learned) -> BIFURC -> score against the\n"
      "ground truth. Writes result.json (metrics, per-stage times, detections and their matches,\n"
      "ground truth, resolved scenario), summary.txt, fig_tracks.png, fig_frames.png,\n"
      "segmentation.csv and the pipeline intermediates into --out, result.json last; then\n"
      "report.html, the run's page for a browser (with its frames in report_data/).");
  AddInputArgument(cmd, "scenario", &o->scenario, "scenario YAML file");
  AddSetOption(cmd, &o->overrides, "override a dotted key: --set segmentation.backend=degraded");
  AddOutOption(cmd, &o->out);
  cmd->add_option("--save", o->save,
                  "also write the frames as a recorded sweep in OUT/sweep: images,masks,segmentation; with\n"
                  "plus and/or slicer also as PLUS (sweep/plus/*.mha) and 3D Slicer files (sweep/slicer/:\n"
                  "*.seq.nrrd, ground truth and detections as .mrk.json, meshes; docs/file-formats.md); doppler:\n"
                  "colour Doppler velocity TIFFs and overlays (needs ultrasound.doppler.enabled); needle: the needle\n"
                  "advancing at the insertion pose, OUT/needle/ (images, 16-bit labels, tips.csv; docs/needle.md)")
      ->delimiter(',')
      ->allow_extra_args(false);
  AddJobsOption(cmd, &o->jobs, "frame-rendering threads (default: all cores; results do not depend on it)");
  cmd->add_flag("--no-figures", o->no_figures, "skip fig_tracks.png and fig_frames.png");
  AddQuietFlag(cmd, &o->quiet, "print nothing on success (no progress, no summary)");
  cmd->callback([o]() { Execute(*o); });
}

}  // namespace bifurc::cli
