// Frame time of the rasterizer at 1024x1024 for flat, Gouraud and Phong shading on ~100k and
// ~1M triangles (a finely tessellated sphere filling most of the frame, one point light with
// specular), and the same frame with screen-space interpolation and direct evaluation, so the
// cost ratios perspective/screen and Phong/Gouraud can be read off one run.
#include <benchmark/benchmark.h>

#include <map>

#include "raster/rasterizer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace shadelab;
using namespace shadelab::raster;

const Scene& benchScene(int stacks) {
  static std::map<int, Scene> cache;
  auto it = cache.find(stacks);
  if (it != cache.end()) return it->second;
  Scene s = testing::emptyScene();
  Light l;
  l.positionEye = {3, 3, 0, 1};
  s.lights.push_back(l);
  Material m;
  m.front.specular = {0.6, 0.6, 0.6, 1};
  m.front.shininess = 30;
  s.materials.push_back(m);
  Mesh sphere =
      test::sphereMesh({.center = {0, 0, -4}, .radius = 1.5, .stacks = stacks, .slices = 2 * stacks}, 0);
  s.meshes.push_back(sphere);
  return cache.emplace(stacks, std::move(s)).first->second;
}

// Arguments: stacks (158: ~100k triangles, 500: ~1M), shading, interpolation, evaluation.
void BM_Raster(benchmark::State& state) {
  const Scene& s = benchScene(int(state.range(0)));
  RasterOptions o = testing::options(1024, 1024, Shading(state.range(1)));
  o.interpolation = Interpolation(state.range(2));
  o.evaluation = Evaluation(state.range(3));
  for (auto _ : state) {
    RenderOutput out = render(s, o);
    benchmark::DoNotOptimize(out.color.data().data());
  }
  state.counters["triangles"] = double(s.triangleCount());
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int stacks : {158, 500}) {
    for (int shading : {0, 1, 2}) b->Args({stacks, shading, 0, 0});  // perspective, incremental
    b->Args({stacks, 1, 1, 0});                                      // Gouraud, screen
    b->Args({stacks, 2, 1, 0});                                      // Phong, screen
    b->Args({stacks, 1, 0, 1});                                      // Gouraud, direct
  }
  // CPU time of the whole process (all TBB workers), besides wall time: the machine is shared.
  b->ArgNames({"stacks", "shading", "interp", "eval"})
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
}

BENCHMARK(BM_Raster)->Apply(arguments);

}  // namespace

BENCHMARK_MAIN();
