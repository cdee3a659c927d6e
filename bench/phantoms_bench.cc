// Benchmarks of phantoms/: building the default phantom (scene draw, CGAL surfaces, AABB and
// inside-test structures) for the whole scene and for the part the default scan can image (what
// `bifurc phantom` meshes), its ground truth (carina searches), and one 256 x 256 label mask of
// a transverse plane over the bifurcation, and the tree field near the lumen surface (the query
// that meshing and the ground truth repeat). Aims: build <= 0.5 s on one core,
// mask < 1 ms. Run pinned: taskset -c 1 build/bin/bifurc_bench_phantoms
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "phantoms/femoral_scene.h"
#include "phantoms/ground_truth.h"
#include "phantoms/phantom.h"
#include "phantoms/vessel_tree.h"
#include "tools/runner/scenario.h"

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

// The same phantom from the surfaces a Build made (Phantom::FromSurfaces: what an anatomy-cache
// hit costs besides reading the file): the triangle data, AABB and inside-test structures; no
// meshing, no field queries.
void BM_DefaultPhantomFromSurfaces(benchmark::State& state) {
  const Scenario s = ParseScenario("seed: 1\n", "default", {});
  const MeshExtent extent = ScanMeshExtent(s);
  const DrawnScene d = MakeFemoralScene(s.phantom, s.seed);
  const Phantom built = Phantom::Build(d.scene, s.phantom.mesh, extent);
  std::vector<TreeSurface> surfaces;
  for (int i = 0; i < built.num_trees(); ++i) surfaces.push_back(built.tree_surface(i));
  for (auto _ : state) {
    Phantom p = Phantom::FromSurfaces(d.scene, extent, surfaces);
    benchmark::DoNotOptimize(p.num_trees());
  }
}
BENCHMARK(BM_DefaultPhantomFromSurfaces)->Unit(benchmark::kMillisecond);

// Drawing the default anatomy (MakeFemoralScene), which a cache hit still does.
void BM_DrawDefaultScene(benchmark::State& state) {
  const Scenario s = ParseScenario("seed: 1\n", "default", {});
  for (auto _ : state) {
    const DrawnScene d = MakeFemoralScene(s.phantom, s.seed);
    benchmark::DoNotOptimize(d.scene.trees.data());
  }
}
BENCHMARK(BM_DrawDefaultScene)->Unit(benchmark::kMillisecond);

void BM_DefaultGroundTruth(benchmark::State& state) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const DrawnScene d = MakeFemoralScene(c, 1);
  for (auto _ : state) {
    const GroundTruth gt = ComputeGroundTruth(d.scene, {0.02, 0.05}, 0.001);
    benchmark::DoNotOptimize(gt.bifurcations.data());
  }
}
BENCHMARK(BM_DefaultGroundTruth)->Unit(benchmark::kMillisecond)->Iterations(3);

// The arterial tree's implicit function at points near its lumen surface (the mesher's and the
// ground truth's queries): the centreline nodes pushed out along a rotating radial direction to
// 0.5-1.5 lumen radii, 20 000 points per iteration.
void BM_TreeFieldNearSurface(benchmark::State& state) {
  const PhantomConfig c = PresetPhantomConfig(PhantomPreset::kHuman);
  const DrawnScene d = MakeFemoralScene(c, 1);
  const TreeField field(d.scene.trees[0]);
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; points.size() < 20000; ++k)
    for (const Vessel& v : d.scene.trees[0].vessels)
      for (size_t i = 0; i + 1 < v.nodes.size() && points.size() < 20000; ++i) {
        const double s = (k % 7) / 7.0, a = 2.399 * k, r = 0.5 + (k % 11) / 10.0;
        const Eigen::Vector3d p = v.nodes[i].p_L + s * (v.nodes[i + 1].p_L - v.nodes[i].p_L);
        points.push_back(p + r * v.nodes[i].semi_width_m * Eigen::Vector3d(std::cos(a), 0, std::sin(a)));
      }
  for (auto _ : state) {
    double sum = 0;
    for (const Eigen::Vector3d& p : points) sum += field(p);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(points.size()),
                                                      benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TreeFieldNearSurface)->Unit(benchmark::kMillisecond);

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
