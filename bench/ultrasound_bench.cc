// B-mode synthesizer benchmark: 256 scanlines x 512 samples, one core, an analytic
// femoral-like scene (skin, fat, muscle, artery, vein, femoral head). Reports frames per second,
// the time of each pipeline stage, and the cost of each physics term (the frame time with the
// term switched off, to subtract from the all-on time).
//   build/bin/bifurc_bench_ultrasound

#include <benchmark/benchmark.h>

#include <cmath>

#include "phantoms/femoral_scene.h"
#include "sim/ultrasound/analytic_scene.h"
#include "sim/ultrasound/bmode_simulator.h"
#include "sim/ultrasound/doppler.h"
#include "sim/ultrasound/phantom_flow.h"
#include "sim/ultrasound/phantom_scene.h"
#include "sim/ultrasound/probe_pose.h"

namespace bifurc {
namespace {

AnalyticScene FemoralLikeScene() {
  AnalyticScene s(Tissue::kGel);
  s.AddLayerBelow(0, Tissue::kSkin).AddLayerBelow(0.0015, Tissue::kFat).AddLayerBelow(0.008, Tissue::kMuscle);
  s.AddVessel({0.002, 0, -0.02}, Eigen::Vector3d(0.05, 1, -0.1), 0.004, 0.0006, 1);  // artery
  s.AddVessel({-0.009, 0, -0.022}, Eigen::Vector3d(0, 1, -0.1), 0.005, 0.0004, 4);  // vein
  s.AddSphere({0.004, 0.0, -0.045}, 0.012, Tissue::kBone);                          // femoral head
  return s;
}

void RunScene(benchmark::State& state, const UltrasoundConfig& cfg, const AcousticScene& scene, double y_m) {
  ProbeConfig probe;  // 256 x 512, 38 x 50 mm
  const BModeSimulator sim(probe, cfg, 1);
  BModeWorkspace ws;
  BModeFrame frame;
  const Eigen::Isometry3d X_LI =
      TransverseProbePose({0, y_m, 0}, Eigen::Vector3d::UnitY()) * ImageInProbe(sim.geometry());
  uint64_t k = 0;
  for (auto _ : state) {
    sim.Render(scene, X_LI, k++, RenderOptions{}, &ws, &frame);
    benchmark::DoNotOptimize(frame.bmode.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  for (int s = 0; s < BModeTimings::kNumStages; ++s)
    state.counters[std::string("ms_") + BModeTimings::Name(s)] = 1e3 * ws.timings.seconds[s] / ws.timings.frames;
}

void Run(benchmark::State& state, const UltrasoundConfig& cfg) {
  RunScene(state, cfg, FemoralLikeScene(), 0);
}

void BM_AllPhysics(benchmark::State& state) { Run(state, UltrasoundConfig{}); }
BENCHMARK(BM_AllPhysics)->Unit(benchmark::kMillisecond);

// Frame time with one term off; its cost is BM_AllPhysics minus this.
void BM_Without(benchmark::State& state) {
  UltrasoundConfig cfg;
  auto& p = cfg.physics;
  bool* terms[] = {&p.attenuation, &p.tgc, &p.interface_echoes, &p.transmission_loss,
                   &p.speckle, &p.elevation, &p.noise};
  static const char* names[] = {"attenuation", "tgc", "interface_echoes", "transmission_loss",
                                "speckle", "elevation", "noise"};
  *terms[state.range(0)] = false;
  state.SetLabel(std::string("without ") + names[state.range(0)]);
  Run(state, cfg);
}
BENCHMARK(BM_Without)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

// Everything off: geometry, PSF, envelope, compression and resampling only.
void BM_NoPhysics(benchmark::State& state) {
  UltrasoundConfig cfg;
  auto& p = cfg.physics;
  p.attenuation = p.tgc = p.interface_echoes = p.transmission_loss = p.speckle = p.elevation = p.noise = false;
  Run(state, cfg);
}
BENCHMARK(BM_NoPhysics)->Unit(benchmark::kMillisecond);

// The meshed CGAL femoral phantom (default config, seed 3) through the adapter, mid scan. The
// pose repeats, so every frame after the first reuses the workspace's texture (as a straight
// sweep does; BM_PhantomStraightSweep).
void BM_PhantomAllPhysics(benchmark::State& state) {
  const DrawnScene drawn = MakeFemoralScene(PhantomConfig{}, 3);
  const Phantom phantom = Phantom::Build(drawn.scene, PhantomConfig{}.mesh);
  const PhantomAcousticScene scene(phantom, 0.6e-3);
  RunScene(state, UltrasoundConfig{}, scene, 0.5 * (drawn.scene.scan_y_min_m + drawn.scene.scan_y_max_m));
}
BENCHMARK(BM_PhantomAllPhysics)->Unit(benchmark::kMillisecond);

// A straight sweep over the same phantom as `bifurc run` renders it on one thread: one
// workspace, the probe 1.667 mm further along y_L each frame (0.05 m/s at 30 Hz), wrapping over
// the scan range. With `doppler`, each frame also gets its colour Doppler frame (default
// ultrasound.doppler, the probe tilted 15 deg heel-toe, the phantom's flow), as `bifurc run`
// does with ultrasound.doppler.enabled.
void StraightSweep(benchmark::State& state, bool doppler) {
  const DrawnScene drawn = MakeFemoralScene(PhantomConfig{}, 3);
  const Phantom phantom = Phantom::Build(drawn.scene, PhantomConfig{}.mesh);
  const PhantomAcousticScene scene(phantom, 0.6e-3);
  ProbeConfig probe;
  UltrasoundConfig us;
  us.doppler.enabled = doppler;
  const BModeSimulator sim(probe, us, 1);
  const TreeFlowField flow(drawn.scene, us.doppler.flow, us.realism.pulsation, false);
  const double tilt = doppler ? 15 * M_PI / 180 : 0;
  BModeWorkspace ws;
  BModeFrame frame;
  const double y0 = drawn.scene.scan_y_min_m, length = drawn.scene.scan_y_max_m - y0;
  uint64_t k = 0;
  for (auto _ : state) {
    const double y = y0 + std::fmod(k * 0.05 / 30, length);
    const Eigen::Isometry3d X_LI =
        TransverseProbePose({0, y, 0}, Eigen::Vector3d::UnitY(), tilt) * ImageInProbe(sim.geometry());
    sim.Render(scene, X_LI, k, RenderOptions{}, &ws, &frame);
    benchmark::DoNotOptimize(frame.bmode.data);
    if (doppler) {
      const DopplerFrame colour = SimulateDoppler(us.doppler, sim.geometry(), frame.mask, X_LI, flow, k / 30.0, 1, k);
      benchmark::DoNotOptimize(colour.velocity.data);
    }
    ++k;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  for (int s = 0; s < BModeTimings::kNumStages; ++s)
    state.counters[std::string("ms_") + BModeTimings::Name(s)] = 1e3 * ws.timings.seconds[s] / ws.timings.frames;
}
void BM_PhantomStraightSweep(benchmark::State& state) { StraightSweep(state, false); }
BENCHMARK(BM_PhantomStraightSweep)->Unit(benchmark::kMillisecond);
void BM_PhantomStraightSweepDoppler(benchmark::State& state) { StraightSweep(state, true); }
BENCHMARK(BM_PhantomStraightSweepDoppler)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
