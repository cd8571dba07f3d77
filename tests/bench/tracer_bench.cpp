// Tracer throughput: primary rays per second with full shading (traceImage) against the same
// rays through Embree with trivial shading (hit or miss), on a ~1M-triangle tessellated sphere
// and on exact spheres, at 1 and 16 spp. The goal: full <= 1.3 x traversal time.
//
// Three timings per scene and spp (BVH build excluded from all of them):
//   Full          traceImage: double re-solve, shared lighting model, fog, AOVs off
//   TracerScene   the tracer's Embree scene (double filters / user geometry), trivial shading
//   PlainEmbree   a bare Embree triangle scene, no filter, trivial shading (mesh only)
// Memory: Embree's memory monitor (peak bytes during the build) and getrusage maxrss growth,
// both per million triangles, as counters of the build benchmark.
//
// Image size: 1024 x 1024, or SHADELAB_BENCH_SIZE (e.g. 256) for quick runs.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/scene_builders.h"
#include "tracer/embree_scene.h"
#include "tracer/render_loop.h"

namespace shadelab::tracer {
namespace {

constexpr double kPi = 3.14159265358979323846;

int imageSize() {
  const char* env = std::getenv("SHADELAB_BENCH_SIZE");
  const int n = env ? std::atoi(env) : 1024;
  return n > 0 ? n : 1024;
}

Scene litScene() {
  Scene s;
  s.camera.yfovRadians = 45.0 * kPi / 180.0;
  Material mat;
  mat.front.specular = mat.back.specular = glm::dvec4(0.5, 0.5, 0.5, 1);
  mat.front.shininess = mat.back.shininess = 30.0;
  s.materials.push_back(mat);
  Light point;
  point.positionEye = glm::dvec4(2, 2, 0, 1);
  point.attenuation = {1, 0.05, 0.01};
  s.lights.push_back(point);
  Light dir;
  dir.positionEye = glm::dvec4(-1, 1, 1, 0);
  s.lights.push_back(dir);
  s.state.fog.mode = FogMode::Exp;
  s.state.fog.density = 0.05;
  return s;
}

const Scene& meshScene() {
  static const Scene s = [] {
    Scene sc = litScene();
    sc.meshes.push_back(
        test::sphereMesh({.radius = 1.0,
                          .stacks = 500,
                          .slices = 1000,  // 998,000 triangles
                          .style = test::SphereStyle::OpenPoles,
                          .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -3))},
                         0));
    return sc;
  }();
  return s;
}

const Scene& exactScene() {
  static const Scene s = [] {
    Scene sc = litScene();
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        sc.meshes.push_back(test::sphereMesh(
            {.radius = 0.45,
             .stacks = 8,
             .slices = 16,
             .style = test::SphereStyle::OpenPoles,
             .eyeFromModel = glm::translate(glm::dmat4(1.0), glm::dvec3(-1.5 + i, -1.5 + j, -4.5)),
             .exactSurface = true},
            0));
    return sc;
  }();
  return s;
}

long maxRssKiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// The primary rays of the image, exactly as the tracer makes them (the same EyeRayGenerator,
// the same bits), through `scene` with
// `records` (nullptr: a plain scene without filters), shading = hit or miss.
std::int64_t traceTrivially(RTCScene scene, const Camera& cam, int W, int H, int spp, bool withRecords) {
  const std::vector<glm::dvec2> pattern = samplePattern(spp);
  const Viewport vp{W, H};
  // One generator for the image, as traceImage has (eyeRayThroughWindow builds one, with its
  // tan, per call: that cost no traversal pays).
  const EyeRayGenerator eyeRay(cam, vp);
  const int tiles = ((W + 15) / 16) * ((H + 15) / 16);
  std::atomic<std::int64_t> hits{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles), [&](const tbb::blocked_range<int>& r) {
    std::vector<RTCRayHit> rays(16 * std::size_t(spp));
    std::vector<RayRecord> records(rays.size());
    std::int64_t local = 0;
    for (int tile = r.begin(); tile != r.end(); ++tile) {
      const int x0 = (tile % ((W + 15) / 16)) * 16, y0 = (tile / ((W + 15) / 16)) * 16;
      const int x1 = std::min(W, x0 + 16), y1 = std::min(H, y0 + 16);
      for (int y = y0; y < y1; ++y) {
        unsigned m = 0;
        for (int x = x0; x < x1; ++x)
          for (const glm::dvec2& off : pattern) {
            const EyeRay e = eyeRay(x + off.x, y + off.y);
            RTCRayHit& rh = rays[m];
            rh.ray.org_x = float(e.origin.x);
            rh.ray.org_y = float(e.origin.y);
            rh.ray.org_z = float(e.origin.z);
            rh.ray.dir_x = float(e.direction.x);
            rh.ray.dir_y = float(e.direction.y);
            rh.ray.dir_z = float(e.direction.z);
            rh.ray.tnear = float(cam.znear);
            rh.ray.tfar = std::numeric_limits<float>::infinity();
            rh.ray.time = 0.0f;
            rh.ray.mask = 0xFFFFFFFFu;
            rh.ray.id = m;
            rh.ray.flags = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            records[m] = RayRecord{};
            records[m].eye = {e.origin, e.direction};
            records[m].tMin = cam.znear;
            records[m].tMax = cam.zfar;
            ++m;
          }
        TraceContext ctx;
        initTraceContext(&ctx, withRecords ? records.data() : nullptr, true);
        rtcIntersect1M(scene, &ctx.rtc, rays.data(), m, sizeof(RTCRayHit));
        for (unsigned k = 0; k < m; ++k) local += rays[k].hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    hits += local;
  });
  return hits.load();
}

// A bare Embree triangle scene of the mesh: the traversal floor.
struct PlainEmbree {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = nullptr;
  explicit PlainEmbree(const Scene& s) {
    scene = rtcNewScene(device);
    for (const Mesh& mesh : s.meshes) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            12, mesh.positionsEye.size()));
      for (std::size_t i = 0; i < mesh.positionsEye.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = float(mesh.positionsEye[i][k]);
      auto* idx = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, mesh.triangles.size()));
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) idx[3 * t + k] = mesh.triangles[t].v[k];
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
  }
  ~PlainEmbree() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

void setRayCounters(benchmark::State& state, int W, int spp) {
  const double rays = double(W) * W * spp;
  state.counters["Mrays/s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Full(benchmark::State& state, bool mesh) {
  const Scene& s = mesh ? meshScene() : exactScene();
  const int W = imageSize(), spp = int(state.range(0));
  static std::unique_ptr<EmbreeScene> cached[2];
  auto& es = cached[mesh ? 1 : 0];
  if (!es) es = std::make_unique<EmbreeScene>(s, !mesh, 16);
  TraceOptions o;
  o.viewport = {W, W};
  o.spp = spp;
  o.progress = false;
  o.geometry = mesh ? Geometry::Mesh : Geometry::Exact;
  for (auto _ : state) benchmark::DoNotOptimize(traceImage(s, o, *es).color.data().data());
  setRayCounters(state, W, spp);
}

void BM_TracerSceneTrivialShading(benchmark::State& state, bool mesh) {
  const Scene& s = mesh ? meshScene() : exactScene();
  const int W = imageSize(), spp = int(state.range(0));
  static std::unique_ptr<EmbreeScene> cached[2];
  auto& es = cached[mesh ? 1 : 0];
  if (!es) es = std::make_unique<EmbreeScene>(s, !mesh, 16);
  for (auto _ : state) benchmark::DoNotOptimize(traceTrivially(es->handle(), s.camera, W, W, spp, true));
  setRayCounters(state, W, spp);
}

void BM_PlainEmbreeTrivialShading(benchmark::State& state) {
  const Scene& s = meshScene();
  const int W = imageSize(), spp = int(state.range(0));
  static std::unique_ptr<PlainEmbree> plain;
  if (!plain) plain = std::make_unique<PlainEmbree>(s);
  for (auto _ : state) benchmark::DoNotOptimize(traceTrivially(plain->scene, s.camera, W, W, spp, false));
  setRayCounters(state, W, spp);
}

void BM_BuildMemory(benchmark::State& state) {
  const Scene& s = meshScene();
  const double mtri = double(s.triangleCount()) * 1e-6;
  double embreePeak = 0, embreeNow = 0, rss = 0;
  for (auto _ : state) {
    const long before = maxRssKiB();
    EmbreeScene es(s, false, 16);
    embreePeak = double(es.peakBytes());
    embreeNow = double(es.currentBytes());
    rss = double(maxRssKiB() - before) * 1024.0;
  }
  state.counters["Mtri"] = mtri;
  state.counters["embree_peak_MB_per_Mtri"] = embreePeak / 1e6 / mtri;
  state.counters["embree_kept_MB_per_Mtri"] = embreeNow / 1e6 / mtri;
  state.counters["maxrss_growth_MB_per_Mtri"] = rss / 1e6 / mtri;
}

BENCHMARK(BM_BuildMemory)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Full, mesh1M, true)
    ->Arg(1)
    ->Arg(16)
    ->Iterations(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TracerSceneTrivialShading, mesh1M, true)
    ->Arg(1)
    ->Arg(16)
    ->Iterations(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlainEmbreeTrivialShading)
    ->Name("BM_PlainEmbreeTrivialShading/mesh1M")
    ->Arg(1)
    ->Arg(16)
    ->Iterations(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Full, exactSpheres, false)
    ->Arg(1)
    ->Arg(16)
    ->Iterations(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TracerSceneTrivialShading, exactSpheres, false)
    ->Arg(1)
    ->Arg(16)
    ->Iterations(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shadelab::tracer

BENCHMARK_MAIN();
