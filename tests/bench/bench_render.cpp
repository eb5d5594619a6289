// SPDX-License-Identifier: MIT
// Renderer throughput: milliseconds per frame of N ellipses at a size,
// including upload and readback; with PNG encoding as a separate case.
// Not part of ctest. Run: build/bin/bench_render

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "render/ellipse_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "solver/random.hpp"

namespace ovaldem::render {
namespace {

GlContext& context() {
  static GlContext gl;
  return gl;
}

std::vector<EllipseInstance> random_ellipses(int n, int width, int height) {
  solver::Random rng(42);
  // Sizes like the paper's specimen: n elements filling ~80% of the frame.
  const double mean_a = std::sqrt(0.8 * width * height / (n * 3.14159 * 0.5));
  std::vector<EllipseInstance> out;
  for (int k = 0; k < n; ++k) {
    const double th = rng.uniform(0.0, 3.14159);
    out.push_back({static_cast<float>(rng.uniform(0, width)), static_cast<float>(rng.uniform(0, height)),
                   static_cast<float>(mean_a), static_cast<float>(0.5 * mean_a), static_cast<float>(std::cos(th)),
                   static_cast<float>(std::sin(th)), static_cast<float>(rng.uniform()), 0.5f, 0.3f});
  }
  return out;
}

void BM_Frame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), w = static_cast<int>(state.range(1)),
            h = static_cast<int>(state.range(2));
  const bool png = state.range(3) != 0;
  static EllipseRenderer renderer(context());
  const auto ellipses = random_ellipses(n, w, h);
  const std::string path = (std::filesystem::temp_directory_path() / "ovaldem_bench.png").string();
  for (auto _ : state) {
    Image img = renderer.draw(w, h, {255, 255, 255}, ellipses, {0, 0, w, h}, 1.0f, {40, 40, 40});
    if (png) write_png(path, img, {{"Software", "ovaldem bench"}});
    benchmark::DoNotOptimize(img.rgb.data());
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Frame)
    ->ArgNames({"ellipses", "w", "h", "png"})
    ->Args({1000, 1920, 1080, 0})
    ->Args({1000, 1920, 1080, 1})
    ->Args({1000, 3840, 2160, 0})
    ->Args({1000, 3840, 2160, 1})
    ->Args({100000, 1920, 1080, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace ovaldem::render

BENCHMARK_MAIN();
