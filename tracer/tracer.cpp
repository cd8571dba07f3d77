// The tile loop of the ground truth, split as pbrt-v4 splits ImageTileIntegrator::Render,
// its pixel sample evaluation and Film::AddSample (cpu/integrators.cpp, film.h): primary rays
// per 16 x 16 tile (primary_rays.h), traced as Embree streams, one call per tile row, and
// resolved per sample (primary_hits.h), shaded in batches of up to 256 samples (shadeSamples in
// shading.h: one tile row, or several at low spp), box-filtered per pixel by the film (film.h).
// Also inspectPixel and traceWindowSample: one primary ray through the same steps.
//
// Determinism: every pixel is computed from its own samples only, in the fixed order of
// samplePattern(), with no cross-pixel reduction, so the output is bit-identical for any
// thread count and any tile schedule. The ray count is an integer sum (order-free).
//
// Floating-point environment: every tile task (and inspectPixel) runs with flush-to-zero and
// denormals-are-zero set, as Embree recommends for speed, and restores the caller's MXCSR
// afterwards, so all workers use one denormal policy.
#include "tracer/tracer.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "src/core/camera/camera.h"
#include "src/core/shading/features.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"
#include "tracer/embree_scene.h"
#include "tracer/film.h"
#include "tracer/primary_hits.h"
#include "tracer/primary_rays.h"
#include "tracer/render_loop.h"
#include "tracer/shading.h"

namespace shadelab::tracer {

namespace {

constexpr int kTileSize = 16;
constexpr unsigned kBatchRays = 256;  // rays shaded per batch (at least one tile row)

// One denormal policy for every worker; the caller's state is restored on exit.
class ScopedFlushDenormals {
 public:
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

}  // namespace

void validateTraceOptions(const TraceOptions& o) {
  validateViewport(o.viewport);
  validateSampleCount(o.spp);
  if (!(o.areaTolerance >= kMinAreaTolerance) || !(o.areaTolerance <= 1.0)) {
    std::ostringstream s;
    s << "area tolerance " << o.areaTolerance << " cannot be met: use a value in [" << kMinAreaTolerance
      << ", 1] (below that the adaptive integration would need more than " << kMaxAreaEvaluations
      << " evaluations per sample, or drown in rounding)";
    throw InputError("", "--area-tolerance", s.str());
  }
  if (o.subdivisionLevel < 1 || o.subdivisionLevel > 256)
    throw InputError("", "--subdivision-level", "use a tessellation rate in [1, 256]");
}

namespace {

template <typename T>
struct ThreadScratch {
  std::vector<RTCRayHit> rays;
  std::vector<RayRecord> records;
  std::vector<SurfaceSample> hits;
  std::vector<std::uint8_t> isHit;
  std::vector<ShadeResult> shaded;
  ShadingScratch<T> shading;

  void resize(std::size_t samples) {
    rays.resize(samples);
    records.resize(samples);
    hits.resize(samples);
    isHit.resize(samples);
    shaded.resize(samples);
  }
};

// What every tile of one render reads, and the film they all write.
template <typename T>
struct TracePass {
  const Scene& scene;
  const EmbreeScene& es;
  const ShadingSetup<T>& setup;
  const std::vector<glm::dvec2>& pattern;
  const EyeRayGenerator& eyeRay;
  Film& film;
};

// A tile's pixels [x0, x1) x [y0, y1), in window coordinates (GL rows, from the bottom).
struct TileBounds {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

TileBounds tileBounds(int tile, int tilesX, const Viewport& vp) {
  TileBounds b;
  b.x0 = (tile % tilesX) * kTileSize;
  b.y0 = (tile / tilesX) * kTileSize;
  b.x1 = std::min(vp.width, b.x0 + kTileSize);
  b.y1 = std::min(vp.height, b.y0 + kTileSize);
  return b;
}

// One tile, as pbrt-v4's ImageTileIntegrator::Render runs its pixels, but in batches: each row
// is traced as one Embree stream, and the rays are shaded kBatchRays at a time (several rows at
// low spp) so the shading batches stay long; then the film takes each pixel's samples. Returns
// the rays re-traced past a rejected hit.
template <typename T>
std::int64_t renderTile(const TracePass<T>& pass, const TileBounds& tile, ThreadScratch<T>& scratch) {
  const int spp = int(pass.pattern.size());
  const int rowPixels = tile.x1 - tile.x0;
  const unsigned m = unsigned(rowPixels * spp);  // rays per row
  const int rowsPerBatch = std::max(1, int(kBatchRays / m));
  scratch.resize(std::size_t(rowsPerBatch) * m);
  std::int64_t retraces = 0;
  for (int batchRow = tile.y0; batchRow < tile.y1; batchRow += rowsPerBatch) {
    const int rows = std::min(rowsPerBatch, tile.y1 - batchRow);
    for (int r = 0; r < rows; ++r) {
      RTCRayHit* rays = scratch.rays.data() + std::size_t(r) * m;
      RayRecord* records = scratch.records.data() + std::size_t(r) * m;
      makeRowRays(pass.scene.camera, pass.eyeRay, pass.pattern, tile.x0, rowPixels, batchRow + r, rays,
                  records);
      retraces += traceStream(pass.es, rays, records, m);
    }
    // The batch's hits, then their colours (batched by material), then the pixels.
    const std::size_t n = std::size_t(rows) * m;
    resolveHits(pass.es, scratch.rays.data(), scratch.records.data(), n, scratch.hits.data(),
                scratch.isHit.data());
    shadeSamples(pass.setup, scratch.hits.data(), scratch.isHit.data(), n, scratch.shading,
                 scratch.shaded.data());
    for (int r = 0; r < rows; ++r)
      for (int px = 0; px < rowPixels; ++px) {
        const std::size_t first = std::size_t(r) * m + std::size_t(px * spp);
        pass.film.addPixel(tile.x0 + px, batchRow + r, scratch.hits.data() + first,
                           scratch.isHit.data() + first, scratch.shaded.data() + first);
      }
  }
  return retraces;
}

// The summary line of a render: size, samples, geometry, precision, the rays traced (primary,
// shadow and re-traced past rejected triangle hits) and their rate.
std::string traceSummary(const Scene& scene, const TraceOptions& o, const EmbreeScene& es, int spp,
                         std::int64_t rays, double seconds, std::int64_t unconverged) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "trace: %dx%d, spp %d, geometry %s, precision %s, %lld rays in %.3f s (%.2f Mrays/s)",
                o.viewport.width, o.viewport.height, spp,
                es.usesExactSurfaces() || es.usesSubdivision() ? "exact" : "mesh",
                o.precision == Precision::Float ? "float" : "double", static_cast<long long>(rays), seconds,
                seconds > 0.0 ? double(rays) / seconds * 1e-6 : 0.0);
  std::string summary = buf;
  if (es.usesSubdivision()) summary += ", subdivision level " + std::to_string(o.subdivisionLevel);
  if (!scene.areaLights.empty()) {
    std::snprintf(buf, sizeof buf, ", area tolerance %g", o.areaTolerance);
    summary += buf;
  }
  if (unconverged > 0)
    summary += "; warning: " + std::to_string(unconverged) +
               " samples stopped at the area-integration cap before reaching the tolerance";
  return summary;
}

// The tile loop: tiles in parallel, each with its thread's scratch.
template <typename T>
RenderOutput renderWith(const Scene& scene, const TraceOptions& o, const EmbreeScene& es) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const ShadingSetup<T> setup = makeShadingSetup<T>(scene, es, o);
  const Viewport vp = o.viewport;
  const std::vector<glm::dvec2> pattern = samplePattern(o.spp);
  const int spp = int(pattern.size());
  const EyeRayGenerator eyeRay(scene.camera, vp);
  Film film(scene, o);
  const TracePass<T> pass{scene, es, setup, pattern, eyeRay, film};

  const int tilesX = (vp.width + kTileSize - 1) / kTileSize, tilesY = (vp.height + kTileSize - 1) / kTileSize;
  std::unique_ptr<ProgressBar> progress;
  if (o.progress) progress = std::make_unique<ProgressBar>("trace", std::int64_t(tilesX) * tilesY);
  tbb::enumerable_thread_specific<ThreadScratch<T>> scratchPerThread;
  std::atomic<std::int64_t> shadowRays{0}, unconverged{0}, retracedRays{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& range) {
    ScopedFlushDenormals denormals;
    ThreadScratch<T>& scratch = scratchPerThread.local();
    const std::int64_t shadowBefore = scratch.shading.shadowRays;
    const std::int64_t unconvergedBefore = scratch.shading.unconvergedAreaSamples;
    std::int64_t retraces = 0;
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      retraces += renderTile(pass, tileBounds(tile, tilesX, vp), scratch);
      if (progress) progress->advance();
    }
    shadowRays += scratch.shading.shadowRays - shadowBefore;
    unconverged += scratch.shading.unconvergedAreaSamples - unconvergedBefore;
    retracedRays += retraces;
  });
  if (progress) progress->done();

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const std::int64_t rays =
      std::int64_t(vp.width) * vp.height * spp + shadowRays.load() + retracedRays.load();
  RenderOutput out = film.takeOutput();
  out.summary = traceSummary(scene, o, es, spp, rays, seconds, unconverged.load());
  return out;
}

std::string fmt(const glm::dvec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <typename T>
std::string inspectWith(const Scene& scene, const TraceOptions& o, const EmbreeScene& es, int x, int y) {
  ScopedFlushDenormals denormals;
  const Viewport vp = o.viewport;
  const int glRow = fileRowFromGlRow(y, vp.height);
  std::ostringstream s;
  s << "pixel (" << x << ", " << y << ") file row, GL row " << glRow << ": centre sample at window ("
    << x + 0.5 << ", " << glRow + 0.5 << ")\n";
  RTCRayHit rh;
  RayRecord rec;
  makePrimaryRay(scene.camera, EyeRayGenerator(scene.camera, vp), x + 0.5, glRow + 0.5, 0, &rh, &rec);
  s << "ray: origin " << fmt(rec.eye.origin) << " direction " << fmt(rec.eye.direction) << ", t in ["
    << fmt(rec.tMin) << ", " << fmt(rec.tMax) << "]\n";
  TraceContext ctx;
  initTraceContext(&ctx, &rec, false);
  rtcIntersect1(es.handle(), &ctx.rtc, &rh);
  finishClosestHit(es, rh, rec, &ctx.rtc);
  SurfaceSample hit;
  if (!resolveHit(es, rh, rec, &hit)) {
    s << "no hit: background " << fmt(scene.state.background) << "\n";
    return s.str();
  }
  const ShadingSetup<T> setup = makeShadingSetup<T>(scene, es, o);
  ShadingScratch<T> scratch;
  ShadeLog log;
  const ShadeResult r = shadeSample(setup, hit, scratch, &log);
  const GeomInfo& g = *hit.geom;
  s << "hit: " << g.mesh->name << ", " << geomKindName(g.kind) << " " << hit.primID << " (primid "
    << hit.sceneTriangle << "), t " << fmt(hit.t) << "\n";
  s << "  pEye " << fmt(hit.pEye) << ", |pEye| " << fmt(glm::length(hit.pEye)) << "\n";
  s << "  nEye " << fmt(hit.nEye) << " (front side), facing " << (hit.front ? "front" : "back") << "\n";
  if (g.kind == GeomKind::Triangles) s << "  barycentrics " << fmt(hit.barycentric) << "\n";
  if (g.mesh->hasVertexColors() && g.kind == GeomKind::Triangles)
    s << "  vertex colour " << fmt(glm::dvec3(hit.vertexColor)) << " alpha " << hit.vertexColor.w << "\n";
  s << "precision " << (o.precision == Precision::Float ? "float" : "double") << ", features "
    << featuresOf(scene).describe() << "\n";
  if (!log.lighting) {
    s << "lighting off: unlit colour " << fmt(log.unclamped) << ", clamped " << fmt(log.clamped) << "\n";
  } else {
    const Material& mat = materialOf(scene, *g.materialMesh);
    s << "material '" << mat.name << "', face " << (log.face == Face::Back ? "back" : "front")
      << (mat.doubleSided ? ", double-sided" : "") << "; normal used " << fmt(log.normalUsed) << "\n";
    s << "  ambient " << fmt(log.material.ambient) << " diffuse " << fmt(log.material.diffuse) << "\n";
    s << "  specular " << fmt(log.material.specular) << " emission " << fmt(log.material.emission)
      << " shininess " << fmt(log.material.shininess) << "\n";
    s << "global: emission + ambient * lightModelAmbient = "
      << fmt(log.material.emission + log.material.ambient * glm::dvec3(scene.state.lightModelAmbient))
      << "\n";
    for (std::size_t i = 0; i < log.lights.size(); ++i) {
      const gl::LightTerms<double>& t = log.lights[i];
      s << "light " << i << " '" << (i < scene.lights.size() ? scene.lights[i].name : "") << "'";
      if (i < log.lightVisible.size()) s << (log.lightVisible[i] ? " (visible)" : " (shadowed)");
      s << ": distance " << fmt(t.distance) << ", att " << fmt(t.attenuation) << ", spot " << fmt(t.spot)
        << ", nDotL " << fmt(t.nDotL) << ", specular factor " << fmt(t.specularFactor) << "\n";
      s << "  ambient " << fmt(t.ambient) << " diffuse " << fmt(t.diffuse) << " specular " << fmt(t.specular)
        << "\n";
      s << "  contribution " << fmt(t.contribution()) << "\n";
    }
    for (std::size_t i = 0; i < log.areas.size(); ++i) {
      const AreaIntegral& a = log.areas[i];
      s << "area light " << i << " '" << scene.areaLights[i].name << "' (integrated, tolerance "
        << o.areaTolerance << "): ambient " << fmt(a.ambient) << " diffuse " << fmt(a.diffuse) << " specular "
        << fmt(a.specular) << "\n";
      s << "  contribution " << fmt(a.contribution()) << ", error estimate " << fmt(a.errorEstimate) << ", "
        << a.evaluations << " evaluations" << (a.converged ? "" : " (CAP REACHED, not converged)") << "\n";
    }
    s << "unclamped " << fmt(log.unclamped) << ", clamped " << fmt(log.clamped) << "\n";
  }
  if (setup.shader.fogEnabled())
    s << "fog: distance " << fmt(log.fogDistance) << " ("
      << (setup.shader.fog().radial ? "radial" : "eye plane") << "), factor " << fmt(log.fogFactor) << "\n";
  else
    s << "fog: none\n";
  s << "colour " << fmt(r.color) << "\n";
  return s.str();
}

}  // namespace

RenderOutput traceImage(const Scene& scene, const TraceOptions& options, const EmbreeScene& es) {
  RenderOutput out = options.precision == Precision::Float ? renderWith<float>(scene, options, es)
                                                           : renderWith<double>(scene, options, es);
  es.checkNoError("tracing the image");
  return out;
}

RenderOutput render(const Scene& scene, const TraceOptions& options) {
  validateTraceOptions(options);
  const EmbreeScene es(scene, options.geometry != Geometry::Mesh, options.subdivisionLevel);
  return traceImage(scene, options, es);
}

namespace {

void validatePixel(const TraceOptions& options, int x, int y) {
  if (x < 0 || y < 0 || x >= options.viewport.width || y >= options.viewport.height)
    throw InputError("", "--pixel",
                     "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                         std::to_string(options.viewport.width) + "x" +
                         std::to_string(options.viewport.height) + " image");
}

}  // namespace

std::string inspectPixel(const Scene& scene, const TraceOptions& options, const EmbreeScene& es, int x,
                         int y) {
  validatePixel(options, x, y);
  std::string text = options.precision == Precision::Float ? inspectWith<float>(scene, options, es, x, y)
                                                           : inspectWith<double>(scene, options, es, x, y);
  es.checkNoError("inspecting the pixel");
  return text;
}

std::string inspectPixel(const Scene& scene, const TraceOptions& options, int x, int y) {
  validateTraceOptions(options);
  validatePixel(options, x, y);  // before the build: a wrong pixel costs no BVH
  const EmbreeScene es(scene, options.geometry != Geometry::Mesh, options.subdivisionLevel);
  return inspectPixel(scene, options, es, x, y);
}

namespace {

template <typename T>
SampleTruth sampleWith(const Scene& scene, const TraceOptions& o, const EmbreeScene& es, double xw,
                       double yw) {
  ScopedFlushDenormals denormals;
  RTCRayHit rh;
  RayRecord rec;
  makePrimaryRay(scene.camera, EyeRayGenerator(scene.camera, o.viewport), xw, yw, 0, &rh, &rec);
  TraceContext ctx;
  initTraceContext(&ctx, &rec, false);
  rtcIntersect1(es.handle(), &ctx.rtc, &rh);
  finishClosestHit(es, rh, rec, &ctx.rtc);
  SampleTruth truth;
  SurfaceSample hit;
  glm::dvec3 color = scene.state.background;
  if (resolveHit(es, rh, rec, &hit)) {
    const ShadingSetup<T> setup = makeShadingSetup<T>(scene, es, o);
    ShadingScratch<T> scratch;
    color = shadeSample(setup, hit, scratch).color;
    truth.hit = true;
    truth.primid = hit.sceneTriangle;
    truth.meshName = hit.geom->mesh->name;
    truth.pEye = hit.pEye;
    truth.windowDepth = windowDepthOf(scene.camera.clipFromEye(o.viewport), o.viewport, hit.pEye);
  }
  truth.color = glm::vec3(float(color.x), float(color.y), float(color.z));  // as the image stores it
  return truth;
}

}  // namespace

SampleTruth traceWindowSample(const Scene& scene, const TraceOptions& options, double xWindow,
                              double yWindow) {
  validateTraceOptions(options);
  if (!(xWindow >= 0.0 && xWindow < options.viewport.width && yWindow >= 0.0 &&
        yWindow < options.viewport.height))
    throw InputError("", "--pixel",
                     "the sample point is outside the " + std::to_string(options.viewport.width) + "x" +
                         std::to_string(options.viewport.height) + " image");
  const EmbreeScene es(scene, options.geometry != Geometry::Mesh, options.subdivisionLevel);
  SampleTruth truth = options.precision == Precision::Float
                          ? sampleWith<float>(scene, options, es, xWindow, yWindow)
                          : sampleWith<double>(scene, options, es, xWindow, yWindow);
  es.checkNoError("tracing the sample");
  return truth;
}

}  // namespace shadelab::tracer
