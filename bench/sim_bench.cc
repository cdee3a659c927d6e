/// @file
/// Benchmarks of the simulated robotic scan (docs/robot.md): a 4 s sweep (200 mm at 50 mm/s,
/// with approach, descent and lift-off) against real time, and OSMesa rendering at 640x480.
/// Run: build/bin/bifurc_bench_sim

#include <benchmark/benchmark.h>

#include "sim/robot/scan_renderer.h"
#include "sim/robot/scan_simulator.h"

namespace bifurc {
namespace {

void BM_Sweep4s(benchmark::State& state) {
  RobotConfig robot;
  ScanConfig scan;
  scan.length_mm = 200;  // 4 s of sweeping at 50 mm/s
  double simulated = 0, sweeping = 0, wall = 0;
  for (auto _ : state) {
    const ScanResult r = SimulateScan(robot, scan, 1);
    simulated += r.stats.simulated_time_s;
    sweeping += r.frames.back().image_time_s - r.frames.front().image_time_s;
    wall += r.stats.wall_time_s;
    benchmark::DoNotOptimize(r.frames.data());
  }
  // Real-time factors: whole run (approach to lift-off), and the 4 s sweep alone would take
  // wall * sweeping / simulated.
  state.counters["sim_s_per_wall_s"] = simulated / wall;
  state.counters["simulated_s"] = simulated / state.iterations();
  state.counters["sweep_s"] = sweeping / state.iterations();
}
BENCHMARK(BM_Sweep4s)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderFrame640x480(benchmark::State& state) {
  RobotConfig robot;
  SceneOptions scene;
  scene.leg_alpha = 0.35;
  ScanRenderer renderer(BuildScanSceneMjcf(robot, scene), 640, 480);
  const RenderCamera camera = CameraFromConfig(RenderConfig{}, LegPoseInBase(robot.leg));
  ScanStateSample sample;
  sample.q_rad = {0, -1.5708, 1.5708, -1.5708, -1.5708, 0};
  sample.X_WL = LegPoseInBase(robot.leg);
  for (auto _ : state) {
    sample.q_rad[0] += 1e-3;
    const cv::Mat frame = renderer.Render(sample, camera);
    benchmark::DoNotOptimize(frame.data);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
