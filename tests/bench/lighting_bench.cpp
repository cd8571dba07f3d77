// Cost of one evaluation of the shared lighting model for a minimal and a full feature set,
// and for the general (unspecialised) variant on the same minimal scene: the price a scene
// would pay for terms it does not use if the model were not specialised.
#include <benchmark/benchmark.h>

#include <vector>

#include "src/core/shading/lighting_model.h"
#include "src/core/shading/features.h"

namespace {

using namespace shadelab;

template <typename T>
struct Workload {
  gl::LightingParams<T> params;
  gl::MaterialParams<T> material;
  std::vector<Vec3<T>> points, normals;
  FeatureMask features;
};

template <typename T>
Workload<T> makeWorkload(bool full) {
  Workload<T> w;
  const int kLights = 2;
  for (int i = 0; i < kLights; ++i) {
    gl::LightParams<T> l;
    if (full) {
      l.positional = true;
      l.positionEye = Vec4<T>(T(i), T(1), T(1), T(1));
      l.k0 = T(1);
      l.k1 = T(0.1);
      l.k2 = T(0.01);
      l.hasSpot = true;
      l.spotDirectionEye = glm::normalize(Vec3<T>(0, -1, -1));
      l.spotCosCutoff = cosDegrees(T(60));
      l.spotExponent = T(8);
    } else {
      l.positionEye = Vec4<T>(glm::normalize(Vec3<T>(T(i), 1, 1)), T(0));
      l.directionToLightEye = Vec3<T>(l.positionEye);
    }
    w.params.lights.push_back(l);
  }
  w.params.localViewer = full;
  w.material.specular = full ? Vec3<T>(1) : Vec3<T>(0);
  w.material.shininess = T(32);
  for (int i = 0; i < 1024; ++i) {
    const T a = T(i) * T(0.01);
    w.points.push_back(Vec3<T>(std::sin(a), std::cos(a), T(-3) - a));
    w.normals.push_back(glm::normalize(Vec3<T>(std::cos(a), std::sin(a), T(1))));
  }
  if (full)
    w.features.bits =
        kFeatureSpecular | kFeatureAttenuation | kFeatureSpot | kFeatureLocalViewer | kFeaturePositional;
  return w;
}

template <typename T>
void run(benchmark::State& state, const Workload<T>& w, gl::ShadeFunction<T> shade) {
  for (auto _ : state) {
    Vec3<T> sum(0);
    for (std::size_t i = 0; i < w.points.size(); ++i)
      sum += shade(w.params, w.material, w.points[i], w.normals[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(w.points.size()));
}

template <typename T>
void BM_Minimal(benchmark::State& s) {
  const auto w = makeWorkload<T>(false);
  run<T>(s, w, gl::selectShade<T>(w.features.bits));
}
template <typename T>
void BM_MinimalThroughGeneral(benchmark::State& s) {
  const auto w = makeWorkload<T>(false);
  run<T>(s, w, &gl::shade<gl::kAllFeatures, T>);
}
template <typename T>
void BM_Full(benchmark::State& s) {
  const auto w = makeWorkload<T>(true);
  run<T>(s, w, gl::selectShade<T>(w.features.bits));
}

BENCHMARK(BM_Minimal<float>);
BENCHMARK(BM_MinimalThroughGeneral<float>);
BENCHMARK(BM_Full<float>);
BENCHMARK(BM_Minimal<double>);
BENCHMARK(BM_MinimalThroughGeneral<double>);
BENCHMARK(BM_Full<double>);

}  // namespace

BENCHMARK_MAIN();
