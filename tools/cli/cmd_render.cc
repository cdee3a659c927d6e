/// @file
/// `bifurc render SCENARIO.yaml [--set KEY=VALUE]... --out DIR`, run in the bifurc-render
/// process (tools/cli/render_command.h): simulates the scenario's scan and renders it headless
/// through OSMesa from the `render` camera: frames/frame_NNNNN.png at render.frame_rate_hz of
/// simulated time and scan.mp4 (OpenCV VideoWriter, mp4v), then result.json with the render
/// rate. The leg is drawn translucent (render.leg_alpha).

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "phantoms/femoral_scene.h"
#include "phantoms/phantom.h"
#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "sim/robot/scan_renderer.h"
#include "sim/robot/scan_simulator.h"
#include "tools/cli/cli_common.h"
#include "tools/cli/render_command.h"
#include "tools/runner/scan_summary.h"
#include "tools/runner/scenario.h"

namespace bifurc::cli {

void RunRender(const RenderOptionsCli& o) {
  // First: a failed run never leaves an older result.json that looks like its own.
  PrepareOutputDir(o.out);
  const Scenario scenario = LoadScenario(o.scenario, o.sets);
  const RenderConfig& rc = scenario.render;
  ScanOptions options;
  options.image = ImageGridOf(scenario.probe);
  options.state_rate_hz = rc.frame_rate_hz;
  options.scene.leg_alpha = rc.leg_alpha;
  options.scene.offscreen_width_px = rc.width_px;
  options.scene.offscreen_height_px = rc.height_px;
  // The phantom's vessel trees, visual only, inside the translucent leg (both in frame L).
  int vessel_trees = 0;
  if (rc.vessels) {
    const DrawnScene drawn = MakeFemoralScene(scenario.phantom, scenario.seed);
    const Phantom phantom = Phantom::Build(drawn.scene, scenario.phantom.mesh);
    for (int i = 0; i < phantom.num_trees(); ++i) {
      LegVisualMesh m;
      m.name = "vessel_tree_" + std::to_string(i);
      m.vertices_L_m = phantom.tree_mesh(i).vertices;
      m.faces = phantom.tree_mesh(i).faces;
      const bool artery =
          phantom.structure(phantom.face_vessel_ids(i).front()).vessel_kind == VesselKind::kArtery;
      m.rgba = artery ? std::array<double, 4>{0.85, 0.1, 0.1, 1} : std::array<double, 4>{0.15, 0.3, 0.9, 1};
      options.scene.leg_meshes.push_back(std::move(m));
    }
    vessel_trees = phantom.num_trees();
  }
  const ScanResult r = SimulateScan(scenario.robot, scenario.scan, scenario.seed, options);

  const std::filesystem::path dir(o.out);
  std::error_code ec;  // a folder that cannot be made shows at the first frame's write, as one line naming it
  std::filesystem::create_directories(dir / "frames", ec);
  ScanRenderer renderer(r.mjcf, rc.width_px, rc.height_px);
  const RenderCamera camera = CameraFromConfig(rc, r.X_WL_nominal);

  // The video writer: MP4 through OpenCV's FFmpeg backend, if present.
  cv::VideoWriter video;
  std::string video_note = "disabled (render.video: false)";
  if (rc.video) {
    const std::string path = (dir / "scan.mp4").string();
    video.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), rc.frame_rate_hz,
               cv::Size(rc.width_px, rc.height_px));
    video_note = video.isOpened() ? "scan.mp4"
                                  : "not written: OpenCV's FFmpeg VideoWriter backend is missing or "
                                    "cannot encode mp4v; PNG frames only";
    if (!video.isOpened()) std::cerr << "bifurc render: warning: MP4 " << video_note << "\n";
  }

  const auto t0 = std::chrono::steady_clock::now();
  for (size_t i = 0; i < r.states.size(); ++i) {
    const cv::Mat frame = renderer.Render(r.states[i], camera);
    std::ostringstream name;
    name << "frame_" << std::setw(5) << std::setfill('0') << i << ".png";
    WritePng((dir / "frames" / name.str()).string(), frame);
    if (video.isOpened()) video.write(frame);
  }
  video.release();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json result = ScanStatsJson(r);
  result["render"] = {{"frames", r.states.size()},
                      {"width_px", rc.width_px},
                      {"height_px", rc.height_px},
                      {"wall_time_s", wall},
                      {"frames_per_s", r.states.size() / std::max(1e-9, wall)},
                      {"video", video_note},
                      {"vessel_trees_drawn", vessel_trees}};
  WriteFileAtomic((dir / "scenario.resolved.yaml").string(), ScenarioToYaml(scenario));
  WriteFileAtomic((dir / "result.json").string(), result.dump(2) + "\n");
  std::cout << "bifurc render: " << r.states.size() << " frames " << rc.width_px << "x"
            << rc.height_px << " in " << std::setprecision(3) << wall << " s ("
            << r.states.size() / std::max(1e-9, wall) << " frames/s), video " << video_note
            << " -> " << o.out << "\n";
}

}  // namespace bifurc::cli
