// Mesa (OSMesa; llvmpipe, or GALLIUM_DRIVER's) against shadelab's rasterizer on the same
// ~100k-triangle Gouraud scene at 1024 x 1024 (tests/oracle/oracle_scenes.h timingScene: 7 x 7
// lit spheres filling the view), the figure the report quotes for Mesa. One iteration of the
// Mesa benchmark is a whole renderWithMesa: context creation and state (counter setup_ms) and
// the frame (clear, vertex submission, glFinish; counter draw_ms). The rasterizer's frame is its
// peer, measured in the same run. LP_NUM_THREADS sets llvmpipe's threads (default: one per CPU).
#include <benchmark/benchmark.h>

#include "raster/rasterizer.h"
#include "tests/oracle/mesa_renderer.h"
#include "tests/oracle/oracle_scenes.h"

namespace {

using namespace shadelab;

const Scene& timingScene() {
  static const Scene s = oracle::timingScene(100000);
  return s;
}

constexpr Viewport kViewport{1024, 1024};

void BM_MesaGouraud(benchmark::State& state) {
  const Scene& s = timingScene();
  double setup = 0, draw = 0;
  for (auto _ : state) {
    oracle::MesaTiming t;
    const Image img = oracle::renderWithMesa(s, kViewport, /*flat=*/false, &t);
    benchmark::DoNotOptimize(img.data().data());
    setup += t.setupSeconds;
    draw += t.drawSeconds;
  }
  state.counters["triangles"] = double(s.triangleCount());
  state.counters["setup_ms"] = benchmark::Counter(1e3 * setup, benchmark::Counter::kAvgIterations);
  state.counters["draw_ms"] = benchmark::Counter(1e3 * draw, benchmark::Counter::kAvgIterations);
  state.SetLabel(oracle::mesaDescription());
}

void BM_RasterGouraud(benchmark::State& state) {
  const Scene& s = timingScene();
  raster::RasterOptions options;
  options.viewport = kViewport;
  options.shading = raster::Shading::Gouraud;
  options.progress = false;
  for (auto _ : state) {
    const RenderOutput out = raster::render(s, options);
    benchmark::DoNotOptimize(out.color.data().data());
  }
  state.counters["triangles"] = double(s.triangleCount());
}

// CPU time of the whole process (llvmpipe's and TBB's threads), besides wall time: the machine
// is shared.
BENCHMARK(BM_MesaGouraud)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RasterGouraud)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
