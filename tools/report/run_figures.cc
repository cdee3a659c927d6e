#include "tools/report/run_figures.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <memory>
#include <thread>
#include <unistd.h>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/image_io.h"
#include "tools/runner/text_helpers.h"

namespace bifurc {

namespace fs = std::filesystem;

namespace {

// Points in the phantom frame L (mm): the anatomy's own axes, whatever the robot base is.
struct ToL {
  Eigen::Isometry3d X_LW;
  Eigen::Vector3d operator()(const Eigen::Vector3d& p_W) const { return X_LW * p_W * 1e3; }
};

void Row(std::ostringstream& os, const Eigen::Vector3d& p, double tag) {
  os << p.x() << " " << p.y() << " " << p.z() << " " << tag << "\n";
}

// The data files and the script of the tracks figure; returns the script's name.
std::string WriteTracksData(const fs::path& fig, const RunResult& r) {
  const ToL L{r.poses->X_WL.inverse()};
  std::ostringstream raw, merged, det, carina, junction, ins, range;
  for (const Track& t : r.pipeline.tracks) {
    for (const TrackPoint& p : t.points) Row(raw, L(p.p_W), t.id);
    raw << "\n\n";
  }
  for (const MergedTrack& m : r.pipeline.merging.merged) {
    // One block per source track, coloured by the merged track.
    for (int src : m.source_tracks) {
      for (const TrackPoint& p : m.points)
        if (p.source_track == src) Row(merged, L(p.p_W), m.id);
      merged << "\n\n";
    }
  }
  for (const Bifurcation& b : r.pipeline.bifurcations.bifurcations) Row(det, L(b.position_W), 0);
  for (const TrueBifurcation& b : r.truth.bifurcations) {
    Row(carina, L(b.carina_W), 0);
    Row(junction, L(b.junction_W), 0);
  }
  const auto& found = r.pipeline.bifurcations.bifurcations;
  if (!found.empty() && found[0].insertion) Row(ins, L(found[0].insertion->point.p_W), 0);
  for (const RangeSample& s : r.truth.insertion.samples) Row(range, L(s.p_W), s.radius_m * 1e3);
  const std::pair<const char*, std::ostringstream*> files[] = {
      {"tracks_before.dat", &raw}, {"tracks_after.dat", &merged}, {"detections.dat", &det},
      {"carina.dat", &carina},     {"junction.dat", &junction},   {"insertion.dat", &ins},
      {"range.dat", &range}};
  for (const auto& [name, text] : files) {
    std::string t = text->str();
    if (t.empty()) t = "NaN NaN NaN 0\n";  // gnuplot needs a point to plot an empty set
    WriteFileAtomic((fig / name).string(), t);
  }
  std::ostringstream gp;
  gp << "# Fig. 1 of the paper in simulation: bifurc run, gnuplot " << "script (edit and rerun: "
     << "gnuplot fig_tracks.gp)\n"
     << "set terminal pngcairo size 1400,1000 font 'Sans,10'\n"
     << "set output '../fig_tracks.png'\n"
     << "set multiplot layout 2,2 title 'Vessel tracks in the phantom frame L (mm): before and after merging'\n"
     << "set key outside bottom center horizontal maxcols 3 box opaque font 'Sans,9'\n"
     << "set grid\n"
     << "set palette defined (0 '#1f77b4', 1 '#ff7f0e', 2 '#2ca02c', 3 '#9467bd', 4 '#8c564b', "
        "5 '#e377c2', 6 '#7f7f7f', 7 '#bcbd22', 8 '#17becf')\n"
     << "set cbrange [0:8]\nunset colorbox\n"
     << "tc(x) = x - 9 * floor(x / 9)\n";
  auto panel = [&](const char* title, const char* data, const char* xcol, const char* ycol, const char* xl,
                   const char* yl, bool flip_y) {
    gp << "set title '" << title << "'\n"
       << "set xlabel '" << xl << "'\nset ylabel '" << yl << "'\n"
       << (flip_y ? "set yrange [*:*] reverse\n" : "set yrange [*:*] noreverse\n")
       << "plot '" << data << "' using " << xcol << ":" << ycol
       << ":(tc($4)) with points pt 7 ps 0.5 lc palette title 'track points (colour: track)', \\\n"
       << "  'range.dat' using " << xcol << ":" << ycol << " with lines lw 6 lc rgb '#80ff80' title 'true insertion range', \\\n"
       << "  'carina.dat' using " << xcol << ":" << ycol << " with points pt 3 ps 2.5 lc rgb 'red' title 'true carina', \\\n"
       << "  'junction.dat' using " << xcol << ":" << ycol << " with points pt 6 ps 2 lc rgb 'red' title 'true junction', \\\n"
       << "  'detections.dat' using " << xcol << ":" << ycol << " with points pt 2 ps 3 lw 2 lc rgb 'black' title 'detected bifurcation', \\\n"
       << "  'insertion.dat' using " << xcol << ":" << ycol << " with points pt 9 ps 2.5 lc rgb '#008000' title 'insertion point'\n";
  };
  panel("before merging: top view", "tracks_before.dat", "2", "1", "y_L along the leg (mm)", "x_L lateral (mm)", false);
  gp << "unset key\n";
  panel("before merging: side view", "tracks_before.dat", "2", "3", "y_L along the leg (mm)", "z_L (mm, up)", false);
  panel("after merging: top view", "tracks_after.dat", "2", "1", "y_L along the leg (mm)", "x_L lateral (mm)", false);
  panel("after merging: side view", "tracks_after.dat", "2", "3", "y_L along the leg (mm)", "z_L (mm, up)", false);
  gp << "unset multiplot\n";
  WriteFileAtomic((fig / "fig_tracks.gp").string(), gp.str());
  return "fig_tracks.gp";
}

// The frame nearest to the target: its matched detection's time, else the carina's plane.
int CentreFrame(const RunResult& r) {
  const auto& frames = r.poses->sweep.frames;
  int best = 0;
  for (const TruthOutcome& t : r.score.truth) {
    if (!t.target) continue;
    if (t.detection >= 0) {
      const double time = r.pipeline.bifurcations.bifurcations[t.detection].time_s;
      for (size_t k = 0; k < frames.size(); ++k)
        if (std::abs(frames[k].time_s - time) < std::abs(frames[best].time_s - time)) best = static_cast<int>(k);
      return best;
    }
    for (const TrueBifurcation& b : r.truth.bifurcations) {
      if (b.name != t.name) continue;
      double dmin = 1e9;
      for (size_t k = 0; k < r.extent.X_WI.size(); ++k) {
        const double d = std::abs((r.extent.X_WI[k].inverse() * b.carina_W).z());
        if (d < dmin) dmin = d, best = static_cast<int>(k);
      }
    }
  }
  return best;
}

std::string WriteFrameStrip(const fs::path& dir, const RunResult& r) {
  const int n = static_cast<int>(r.frames->bmode.size());
  if (n == 0) return "";
  const int c = CentreFrame(r);
  std::vector<int> picks;
  for (int off : {-6, -3, 0, 3, 6, 9}) {
    const int k = std::clamp(c + off, 0, n - 1);
    if (picks.empty() || picks.back() != k) picks.push_back(k);
  }
  // Each tile (a 26-row caption over the frame at twice its size) drawn in place in the strip,
  // the legend in the 28 rows below: no tile or row is copied.
  const int tile_w = 2 * r.frames->bmode[0].cols, tile_h = 26 + 2 * r.frames->bmode[0].rows;
  cv::Mat strip(tile_h + 28, tile_w * static_cast<int>(picks.size()), CV_8UC3, cv::Scalar(0, 0, 0));
  const Eigen::Isometry3d X_LW = r.poses->X_WL.inverse();
  for (size_t i = 0; i < picks.size(); ++i) {
    const int k = picks[i];
    BIFURC_CHECK(2 * r.frames->bmode[k].cols == tile_w && 26 + 2 * r.frames->bmode[k].rows == tile_h);
    cv::Mat whole = strip(cv::Rect(static_cast<int>(i) * tile_w, 0, tile_w, tile_h));
    cv::Mat header = whole.rowRange(0, 26), tile = whole.rowRange(26, tile_h);
    cv::Mat grey;
    cv::resize(r.frames->bmode[k], grey, cv::Size(), 2, 2, cv::INTER_NEAREST);
    cv::cvtColor(grey, tile, cv::COLOR_GRAY2BGR);
    auto outline = [&](const cv::Mat& mask, const cv::Scalar& colour) {
      cv::Mat big;
      cv::resize(mask != 0, big, cv::Size(), 2, 2, cv::INTER_NEAREST);
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(big, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
      cv::drawContours(tile, contours, -1, colour, 1);
    };
    outline(ExactVesselMask(r.frames->labels[k], r.scenario.segmentation.classes, r.frames->artery_ids),
            cv::Scalar(0, 0, 255));
    outline(r.segmentation->output.masks[k], cv::Scalar(0, 255, 0));
    for (const Detection& d : r.pipeline.detections[k].detections)
      cv::drawMarker(tile, cv::Point(static_cast<int>(2 * d.u_px), static_cast<int>(2 * d.v_px)),
                     cv::Scalar(0, 255, 255), cv::MARKER_CROSS, 12, 2);
    const Eigen::Vector3d o = X_LW * r.extent.X_WI[k].translation() * 1e3;
    char text[96];
    std::snprintf(text, sizeof(text), "frame %d  t %.2f s  y_L %.1f mm", r.poses->sweep.frames[k].frame,
                  r.poses->sweep.frames[k].time_s, o.y());
    cv::putText(header, text, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    cv::rectangle(whole, cv::Rect(0, 0, whole.cols, whole.rows), cv::Scalar(64, 64, 64), 1);
  }
  cv::Mat legend = strip.rowRange(tile_h, tile_h + 28);
  cv::putText(legend, "red: true vessel outline   green: segmentation   yellow +: BIFURC detections (MEC centres)",
              cv::Point(8, 19), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  const std::string path = (dir / "fig_frames.png").string();
  PngWriteOptions png;
  png.fast_figure = true;  // a 3 000 x 560 colour image: less than half the encoding time
  WritePng(path, strip, png);
  return path;
}

// Whether an executable `name` lies on the PATH (what `command -v` answers, without a shell).
bool OnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs(path);
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string file = dir + "/" + name;
    std::error_code ec;
    if (::access(file.c_str(), X_OK) == 0 && !fs::is_directory(file, ec)) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

TracksFigure::TracksFigure(const std::string& dir, const RunResult& r) : dir_(dir) {
  const fs::path fig = fs::path(dir) / "figures";
  std::error_code ec;
  fs::create_directories(fig, ec);
  if (ec) throw InputError(fig.string() + ": cannot create directory: " + ec.message());
  const std::string script = WriteTracksData(fig, r);
  plot_ = std::thread([this, fig, script]() {
    if (!OnPath("gnuplot")) {
      tracks_note_ = "fig_tracks.png skipped: gnuplot not found (tools/setup.sh installs gnuplot-nox); "
                     "data and script are in figures/";
      return;
    }
    const std::string cmd = "cd " + ShellQuote(fig.string()) + " && gnuplot " + script + " > gnuplot.log 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::ifstream log(fig / "gnuplot.log");
      std::string first;
      std::getline(log, first);
      tracks_note_ = "fig_tracks.png failed: gnuplot: " + first + " (figures/gnuplot.log)";
      return;
    }
    std::error_code remove_error;
    fs::remove(fig / "gnuplot.log", remove_error);
    drawn_ = true;
  });
}

TracksFigure::~TracksFigure() {
  if (plot_.joinable()) plot_.join();
}

void TracksFigure::Wait(std::string* tracks, std::string* note) {
  if (plot_.joinable()) plot_.join();
  *tracks = drawn_ ? (fs::path(dir_) / "fig_tracks.png").string() : std::string();
  *note = tracks_note_;
}

ReportFigures WriteRunFigures(const std::string& dir_text, const RunResult& r, TracksFigure* tracks) {
  ReportFigures out;
  const fs::path dir(dir_text);
  // gnuplot draws the tracks (a process of its own) while this thread draws the frame strip;
  // the two write different files.
  std::unique_ptr<TracksFigure> own;
  if (tracks == nullptr) {
    own = std::make_unique<TracksFigure>(dir_text, r);
    tracks = own.get();
  }
  out.frames = WriteFrameStrip(dir, r);
  tracks->Wait(&out.tracks, &out.note);
  return out;
}

}  // namespace bifurc
