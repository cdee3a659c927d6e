/// @file
/// Benchmarks of the simulated robotic scan (docs/robot.md): a 4 s sweep (200 mm at 50 mm/s,
/// with approach, descent and lift-off) against real time, OSMesa rendering at 640x480, and the
/// needle's insertion-pose check (sim/robot/insertion_reach.h) after the default sweep.
/// Run: build/bin/bifurc_bench_sim

#include <benchmark/benchmark.h>

#include "sim/robot/insertion_reach.h"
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

// The insertion check as the needle stage calls it after the default sweep: the scene with the
// guide compiled, IK from home through the sweep's first and last reported poses to a
// retrograde 45 deg insertion 60 mm along the sweep, the contacts there.
void BM_InsertionReach(benchmark::State& state) {
  RobotConfig robot;
  const ScanResult sweep = SimulateScan(robot, ScanConfig{}, 1);
  const Eigen::Isometry3d X_WL = LegPoseInBase(robot.leg);
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  X_LS.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_S = x_L, y_S = -z_L, z_S = y_L
  X_LS.translation() = Eigen::Vector3d(0, 0.060, -0.003);
  InsertionReachInput in;
  in.X_WL = X_WL;
  in.X_WF_commanded = X_WL * X_LS * FaceSiteInFlange(robot.probe).inverse();
  in.direction_W = (X_WL * X_LS).linear() * Eigen::Vector3d(0, 1, -1).normalized();
  in.entry_W = X_WL * X_LS * Eigen::Vector3d(0, 0, 0.020);
  in.X_WF_path = {sweep.frames.front().X_WP_reported, sweep.frames.back().X_WP_reported};
  for (auto _ : state) {
    const InsertionReach r = ReachInsertionPose(robot, in);
    if (!r.reachable) state.SkipWithError("the insertion pose is unreachable");
    benchmark::DoNotOptimize(r.q_rad.data());
  }
}
BENCHMARK(BM_InsertionReach)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
