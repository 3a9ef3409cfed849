// What the image metrics cost: compare_images (max_abs, RMSE, PSNR, SSIM, ...) against LDR-FLIP
// (flip.hpp), at 800x450 and 1920x1080, on a course golden against a perturbed copy of itself
// (the images' content does not change the work: every filter runs over every pixel).
// Run: build/bin/metrics_bench (a Release build: cmake -DCMAKE_BUILD_TYPE=Release). CPU is
// the process's CPU time, all threads (compute_flip prepares the two images on two threads):
// on a shared machine it tells the work apart from the waiting that inflates the wall time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "toyrun/flip.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/metrics.hpp"

namespace toyrun {
namespace {

const int kSizes[][2] = {{800, 450}, {1920, 1080}};

// The envmap golden (800x450, t0) tiled to w x h, and a copy with every 7th byte +3 levels.
std::pair<Image, Image> images(int w, int h) {
  auto src =
      read_image(std::string(TOYRUN_SOURCE_DIR) + "/golden/envmap/800x450/t0.png", ReadAs::kRGBA8);
  if (!src) std::abort();
  Image a = Image::make(w, h, PixelFormat::kRGBA8);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) {
        a.bytes[(static_cast<size_t>(y) * w + x) * 4 + c] =
            src->bytes[(static_cast<size_t>(y % src->height) * src->width + x % src->width) * 4 +
                       c];
      }
    }
  }
  Image b = a;
  for (size_t i = 0; i < b.bytes.size(); i += 7) {
    if (i % 4 != 3) b.bytes[i] = static_cast<uint8_t>(std::min(255, b.bytes[i] + 3));
  }
  return {std::move(a), std::move(b)};
}

void BM_CompareImages(benchmark::State& state) {
  const int* size = kSizes[state.range(0)];
  auto [a, b] = images(size[0], size[1]);
  for (auto _ : state) benchmark::DoNotOptimize(compare_images(a, b));
  state.SetLabel(std::to_string(size[0]) + "x" + std::to_string(size[1]));
}
BENCHMARK(BM_CompareImages)
    ->DenseRange(0, 1)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_Flip(benchmark::State& state) {
  const int* size = kSizes[state.range(0)];
  auto [a, b] = images(size[0], size[1]);
  for (auto _ : state) benchmark::DoNotOptimize(compute_flip(a, b));
  state.SetLabel(std::to_string(size[0]) + "x" + std::to_string(size[1]));
}
BENCHMARK(BM_Flip)->DenseRange(0, 1)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_FlipPercentile(benchmark::State& state) {
  const int* size = kSizes[state.range(0)];
  auto [a, b] = images(size[0], size[1]);
  auto flip = compute_flip(a, b);
  for (auto _ : state) benchmark::DoNotOptimize(flip_percentile(*flip, 95));
  state.SetLabel(std::to_string(size[0]) + "x" + std::to_string(size[1]));
}
BENCHMARK(BM_FlipPercentile)
    ->DenseRange(0, 1)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace toyrun

BENCHMARK_MAIN();
