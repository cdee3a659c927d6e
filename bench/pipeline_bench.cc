// Benchmark of the BIFURC stages after segmentation (erosion and detection, lifting, tracking,
// denoising, interpolation, merging, bifurcations) on analytic Y + vein sweeps of 256x256
// masks. Run on one core: build/bin/bifurc_bench_pipeline --benchmark_counters_tabular=true
// The paper reports 2.61 s per identification (Python); the goal here is < 10 ms at 120 frames,
// growing linearly with the number of frames.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "pipeline/method/pipeline.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

AnalyticSweep MakeSweep(int frames) {
  YSpec y;
  y.end_y_mm = 20 + frames * 50.0 / 30;
  std::vector<Tube> tubes = MakeY(y, 1, 2);
  tubes.push_back(MakeStraightTube(-14, 31, 5, 3.5, -20, y.end_y_mm, 3));
  AnalyticSweepSpec spec;
  spec.frames = frames;
  // Longer sweeps repeat the 120-frame scene so that the work per frame stays comparable.
  AnalyticSweep s = MakeAnalyticSweep(tubes, spec);
  return s;
}

void BM_PipelineAfterSegmentation(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const AnalyticSweep base = MakeSweep(120);
  // Tile the 120-frame sweep's masks over the requested length; poses continue the sweep.
  AnalyticSweepSpec spec;
  spec.frames = frames;
  AnalyticSweep s = MakeAnalyticSweep({}, spec);
  for (int i = 0; i < frames; ++i) s.masks[i] = base.masks[i % 120];
  const PipelineConfig config;
  StageTimings sum;
  for (auto _ : state) {
    PipelineResult r = RunPipeline(s.sweep, s.masks, config);
    benchmark::DoNotOptimize(r.bifurcations.bifurcations.size());
    sum.detection_ms += r.timings.detection_ms;
    sum.tracking_ms += r.timings.tracking_ms + r.timings.denoising_ms;
    sum.merging_ms += r.timings.merging_ms + r.timings.line_fit_ms;
    sum.bifurcation_ms += r.timings.bifurcation_ms;
    sum.lifting_ms += r.timings.lifting_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["frames"] = frames;
  state.counters["detect_ms"] = sum.detection_ms / n;
  state.counters["lift_ms"] = sum.lifting_ms / n;
  state.counters["track_ms"] = sum.tracking_ms / n;
  state.counters["merge_ms"] = sum.merging_ms / n;
  state.counters["bif_ms"] = sum.bifurcation_ms / n;
  state.counters["us_per_frame"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetComplexityN(frames);
}
BENCHMARK(BM_PipelineAfterSegmentation)
    ->Arg(30)->Arg(60)->Arg(120)->Arg(240)->Arg(480)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// Erosion and detection of a 120-frame sweep three ways: directly from the masks (what one run
// without trees costs per delta_s), building the frames' erosion trees (once per segmentation
// and erosion rule), and walking built trees for one delta_s (what each further delta_s_px or
// delta_n_px row of a sweep costs).
void BM_DetectFromMasks(benchmark::State& state) {
  const AnalyticSweep s = MakeSweep(120);
  const PipelineConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(DetectAllFrames(s.sweep, s.masks, config).size());
  state.counters["us_per_frame"] =
      benchmark::Counter(120, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DetectFromMasks)->Unit(benchmark::kMillisecond);

void BM_ErosionTreeBuild(benchmark::State& state) {
  const AnalyticSweep s = MakeSweep(120);
  const PipelineConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(BuildErosionTrees(s.sweep, s.masks, config).size());
  state.counters["us_per_frame"] =
      benchmark::Counter(120, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ErosionTreeBuild)->Unit(benchmark::kMillisecond);

void BM_ErosionTreeQuery(benchmark::State& state) {
  const AnalyticSweep s = MakeSweep(120);
  PipelineConfig config;
  const std::vector<ErosionTree> trees = BuildErosionTrees(s.sweep, s.masks, config);
  // delta_s_px from 4 to 12 px in 0.01 px steps, as bench/sweep_bench.sh sweeps it.
  int k = 0;
  for (auto _ : state) {
    config.delta_s_px = 4 + 0.01 * (k++ % 801);
    benchmark::DoNotOptimize(DetectAllFrames(trees, config).size());
  }
  state.counters["us_per_frame"] =
      benchmark::Counter(120, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ErosionTreeQuery)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bifurc

int main(int argc, char** argv) {
  cv::setNumThreads(0);  // one core: no OpenCV worker threads
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
