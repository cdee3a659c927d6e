// Benchmarks of phantoms/: building the default phantom (scene draw, CGAL surfaces, AABB and
// inside-test structures) and one 256 x 256 label mask of a transverse plane over the
// bifurcation (aims from issue 3: < 1 s and < 1 ms).
#include <benchmark/benchmark.h>

#include "phantoms/femoral_scene.h"
#include "phantoms/phantom.h"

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
