// Benchmark of the learned segmentation backend (pipeline/segmentation/learned_model.h): OpenCV DNN forward
// of one 256x256 B-mode frame through the shipped model (or BIFURC_BENCH_MODEL=FILE.onnx),
// including the resize to the network's grid and back and the threshold, plus the model load.
// Goal: <= 30 ms per frame on one core (the probe's 30 fps). Run on one core:
//   OPENCV_FOR_THREADS_NUM=1 taskset -c 1 build/bin/bifurc_bench_learned
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/core.hpp>

#include "pipeline/segmentation/learned_model.h"

namespace bifurc {
namespace {

std::string ModelPath() {
  const char* env = std::getenv("BIFURC_BENCH_MODEL");
  return env ? env : ShippedModelPath();
}

// A speckle-like frame with two dark discs (the content does not change the cost).
cv::Mat Frame() {
  cv::Mat f(256, 256, CV_8UC1);
  cv::RNG rng(1);
  rng.fill(f, cv::RNG::UNIFORM, 40, 200);
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u)
      if ((u - 90) * (u - 90) + (v - 100) * (v - 100) < 400 || (u - 170) * (u - 170) + (v - 110) * (v - 110) < 300)
        f.at<uint8_t>(v, u) = 10;
  return f;
}

void BM_LearnedSegmentFrame(benchmark::State& state) {
  LearnedSegmenter net(ModelPath(), 0.5);
  const cv::Mat f = Frame();
  for (auto _ : state) {
    cv::Mat m = net.Segment(f);
    benchmark::DoNotOptimize(m.data);
  }
  state.counters["input_px"] = net.input_width();
  state.SetLabel(ModelPath());
}
BENCHMARK(BM_LearnedSegmentFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LearnedLoadModel(benchmark::State& state) {
  for (auto _ : state) {
    LearnedSegmenter net(ModelPath(), 0.5);
    benchmark::DoNotOptimize(net.input_width());
  }
}
BENCHMARK(BM_LearnedLoadModel)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bifurc

BENCHMARK_MAIN();
