/// @file
/// Benchmarks of the wire-phantom calibration (docs/calibration.md): the whole simulated
/// calibration of the default scenario (robot, B-mode images, echoes, solve), the solve alone
/// on its echoes, and the echo detection of one image.
/// Run: taskset -c 1 build/bin/bifurc_bench_calibration --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include "sim/calibration/wire_calibration_sim.h"

namespace bifurc {
namespace {

ScanConfig FaultyScan() {
  ScanConfig scan;
  scan.faults.calibration_translation_mm = {3, -3, 2.236};
  scan.faults.calibration_rotation_deg = {2.5, -3, 2.9};
  scan.faults.pose_delay_ms = 50;
  return scan;
}

const WireCalibrationSim& Reference() {
  static const WireCalibrationSim sim =
      SimulateWireCalibration(RobotConfig{}, FaultyScan(), ProbeConfig{}, UltrasoundConfig{},
                              CalibrationSectionConfig{}, 1, "bench");
  return sim;
}

void BM_SimulatedCalibration(benchmark::State& state) {
  double sim_s = 0, render_s = 0, detect_s = 0, solve_s = 0;
  size_t frames = 0;
  for (auto _ : state) {
    const WireCalibrationSim s =
        SimulateWireCalibration(RobotConfig{}, FaultyScan(), ProbeConfig{}, UltrasoundConfig{},
                                CalibrationSectionConfig{}, 1, "bench");
    sim_s += s.simulate_s;
    render_s += s.render_s;
    detect_s += s.detect_s;
    solve_s += s.result.solve_time_s;
    frames = s.sweep.frames.size();
    benchmark::DoNotOptimize(s.result.delta.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["robot_s"] = sim_s / n;
  state.counters["render_s"] = render_s / n;
  state.counters["detect_s"] = detect_s / n;
  state.counters["solve_s"] = solve_s / n;
}
BENCHMARK(BM_SimulatedCalibration)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Solve(benchmark::State& state) {
  const WireCalibrationSim& ref = Reference();
  const WireCalibrationInput input = WireCalibrationInput::FromSweep(ref.sweep);
  const std::vector<Wire> wires = WiresInBase(ref.wires);
  int observations = 0;
  for (auto _ : state) {
    const WireCalibrationResult r =
        SolveWireCalibration(input, wires, ref.echoes, WireCalibrationSolverConfig{}, "bench");
    observations = static_cast<int>(r.observations.size());
    benchmark::DoNotOptimize(r.delta.data());
  }
  state.counters["observations"] = observations;
}
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
