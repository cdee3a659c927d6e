// Benchmarks of phantoms/: building the default phantom (scene draw, CGAL surfaces, AABB and
// inside-test structures) for the whole scene and for the part the default scan can image (what
// `bifurc phantom` meshes), its ground truth (carina searches), and one 256 x 256 label mask of
// a transverse plane over the bifurcation. Aims (issues 3 and 11): build <= 0.5 s on one core,
// mask < 1 ms. Run pinned: taskset -c 1 build/bin/bifurc_bench_phantoms
#include <benchmark/benchmark.h>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "tools/scenario.h"

namespace bifurc {
namespace {

void BM_BuildDefaultPhantom(benchmark::State& state) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  for (auto _ : state) {
    const DrawnScene d = MakeFemoralScene(c, 1);
    Phantom p = Phantom::Build(d.scene, c.mesh);
    benchmark::DoNotOptimize(p.num_trees());
  }
}
BENCHMARK(BM_BuildDefaultPhantom)->Unit(benchmark::kMillisecond)->Iterations(3);

// The default scenario's scan extent (ScanMeshExtent), as `bifurc phantom` meshes it.
void BM_BuildDefaultPhantomScanExtent(benchmark::State& state) {
  const Scenario s = ParseScenario("seed: 1\n", "default", {});
  const MeshExtent extent = ScanMeshExtent(s);
  for (auto _ : state) {
    const DrawnScene d = MakeFemoralScene(s.phantom, s.seed);
    Phantom p = Phantom::Build(d.scene, s.phantom.mesh, extent);
    benchmark::DoNotOptimize(p.num_trees());
  }
  state.counters["y_min_mm"] = extent.y_min_m * 1e3;
  state.counters["y_max_mm"] = extent.y_max_m * 1e3;
}
BENCHMARK(BM_BuildDefaultPhantomScanExtent)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DefaultGroundTruth(benchmark::State& state) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const DrawnScene d = MakeFemoralScene(c, 1);
  for (auto _ : state) {
    const GroundTruth gt = ComputeGroundTruth(d.scene, {0.02, 0.05}, 0.001);
    benchmark::DoNotOptimize(gt.bifurcations.data());
  }
}
BENCHMARK(BM_DefaultGroundTruth)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LabelMask256(benchmark::State& state) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const DrawnScene d = MakeFemoralScene(c, 1);
  const Phantom p = Phantom::Build(d.scene, c.mesh);
  const double y = d.scene.trees[0].vessels[0].nodes.back().p_L.y() - 0.005;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // x_I = x_L, y_I = -z_L (transverse plane)
  X.translation() << -0.025, y, 0;
  for (auto _ : state) {
    cv::Mat m = p.LabelMask(X, 256, 256, 0.05 / 256, 0.05 / 256);
    benchmark::DoNotOptimize(m.data);
  }
}
BENCHMARK(BM_LabelMask256)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
