// The tile loop of the ground truth: primary rays per 16 x 16 tile, traced as Embree streams
// (rtcIntersect1M, one call per tile row), resolved per sample, shaded in batches of up to 256
// samples (shadeSamples: one tile row, or several at low spp), box-filtered per pixel.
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
#include "tracer/embree_scene.h"
#include "tracer/render_loop.h"
#include "tracer/shading.h"
#include "src/core/util/error.h"
#include "src/core/shading/features.h"
#include "src/core/util/progress.h"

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

// The primary ray of window sample (xw, yw) as a float Embree ray plus its exact record.
void makePrimaryRay(const Camera& camera, const EyeRayGenerator& eyeRay, double xw, double yw, unsigned id,
                    RTCRayHit* rh, RayRecord* rec) {
  const EyeRay eye = eyeRay(xw, yw);
  *rec = RayRecord{};
  rec->eye = {eye.origin, eye.direction};
  // direction.z = -1: t is the eye-plane depth, so GL's near and far planes are t bounds.
  rec->tMin = camera.znear;
  rec->tMax = camera.zfar;
  RTCRay& r = rh->ray;
  r.org_x = float(eye.origin.x);
  r.org_y = float(eye.origin.y);
  r.org_z = float(eye.origin.z);
  r.dir_x = float(eye.direction.x);
  r.dir_y = float(eye.direction.y);
  r.dir_z = float(eye.direction.z);
  // A little wider than [znear, zfar] in float: the filters and exact intersectors decide the
  // bounds in double.
  r.tnear = float(camera.znear * (1.0 - 1e-6));
  r.tfar = camera.hasFarPlane() ? float(camera.zfar * (1.0 + 1e-6)) : std::numeric_limits<float>::infinity();
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = id;
  r.flags = 0;
  rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

template <typename T>
struct ThreadScratch {
  std::vector<RTCRayHit> rays;
  std::vector<RayRecord> records;
  std::vector<SurfaceSample> hits;
  std::vector<std::uint8_t> isHit;
  std::vector<ShadeResult> shaded;
  ShadingScratch<T> shading;
};

struct Channels {
  int z = -1, nx = -1, primid = -1, coverage = -1, windowDepth = -1;
};

// GL's depth-buffer value of an eye-space point: window z of its clip-space position, clamped
// to [0, 1] as a depth buffer stores it (the windowdepth AOV).
double windowDepthOf(const glm::dmat4& clipFromEye, const Viewport& vp, const glm::dvec3& pEye) {
  const glm::dvec4 clip = clipFromEye * glm::dvec4(pEye, 1.0);
  return std::clamp(windowFromNdc(glm::dvec3(clip) / clip.w, vp).z, 0.0, 1.0);
}

template <typename T>
RenderOutput renderWith(const Scene& scene, const TraceOptions& o, const EmbreeScene& es) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const ShadingSetup<T> setup = makeShadingSetup<T>(scene, es, o);
  const Viewport vp = o.viewport;
  const int W = vp.width, H = vp.height;
  const std::vector<glm::dvec2> pattern = samplePattern(o.spp);
  const int spp = int(pattern.size());

  RenderOutput out;
  out.color = Image::rgb(W, H);
  Channels ch;
  if (o.aovs.any()) {
    out.aovs = Image(W, H, o.aovs.channelNames());
    ch.z = out.aovs.channelIndex("Z");
    ch.nx = out.aovs.channelIndex("N.X");
    ch.primid = out.aovs.channelIndex("primid");
    ch.coverage = out.aovs.channelIndex("coverage");
    ch.windowDepth = out.aovs.channelIndex("windowdepth");
  }
  const glm::dmat4 clipFromEye = scene.camera.clipFromEye(vp);

  if (o.colorDouble) o.colorDouble->assign(std::size_t(W) * H, glm::dvec3(0.0));
  const int tilesX = (W + kTileSize - 1) / kTileSize, tilesY = (H + kTileSize - 1) / kTileSize;
  std::unique_ptr<ProgressBar> progress;
  if (o.progress) progress = std::make_unique<ProgressBar>("trace", std::int64_t(tilesX) * tilesY);
  tbb::enumerable_thread_specific<ThreadScratch<T>> scratchPerThread;
  std::atomic<std::int64_t> shadowRays{0}, unconverged{0}, retracedRays{0};
  const EyeRayGenerator eyeRay(scene.camera, vp);

  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& range) {
    ScopedFlushDenormals denormals;
    ThreadScratch<T>& scratch = scratchPerThread.local();
    const std::int64_t shadowBefore = scratch.shading.shadowRays;
    const std::int64_t unconvergedBefore = scratch.shading.unconvergedAreaSamples;
    std::int64_t retraces = 0;
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
      const int x1 = std::min(W, x0 + kTileSize), y1 = std::min(H, y0 + kTileSize);
      const int rowPixels = x1 - x0;
      const unsigned m = unsigned(rowPixels * spp);
      // Rows are traced one Embree stream each and shaded kBatchRays at a time (several rows
      // at low spp), so the shading batches stay long.
      const int rowsPerBatch = std::max(1, int(kBatchRays / m));
      const std::size_t batchRays = std::size_t(rowsPerBatch) * m;
      scratch.rays.resize(batchRays);
      scratch.records.resize(batchRays);
      scratch.hits.resize(batchRays);
      scratch.isHit.resize(batchRays);
      scratch.shaded.resize(batchRays);
      for (int batchRow = y0; batchRow < y1; batchRow += rowsPerBatch) {
        const int rows = std::min(rowsPerBatch, y1 - batchRow);
        for (int r = 0; r < rows; ++r) {
          RTCRayHit* rays = scratch.rays.data() + std::size_t(r) * m;
          RayRecord* records = scratch.records.data() + std::size_t(r) * m;
          for (int px = 0; px < rowPixels; ++px)
            for (int s = 0; s < spp; ++s) {
              const unsigned id = unsigned(px * spp + s);
              makePrimaryRay(scene.camera, eyeRay, x0 + px + pattern[s].x, batchRow + r + pattern[s].y, id,
                             &rays[id], &records[id]);
            }
          TraceContext ctx;
          initTraceContext(&ctx, records, true);
          rtcIntersect1M(es.handle(), &ctx.rtc, rays, m, sizeof(RTCRayHit));
          for (unsigned k = 0; k < m; ++k) retraces += finishClosestHit(es, rays[k], records[k], &ctx.rtc);
        }
        // The batch's hits, then their colours (batched by material), then the pixels.
        const std::size_t n = std::size_t(rows) * m;
        for (std::size_t k = 0; k < n; ++k) {
          scratch.hits[k] = SurfaceSample{};
          scratch.isHit[k] = resolveHit(es, scratch.rays[k], scratch.records[k], &scratch.hits[k]) ? 1 : 0;
        }
        shadeSamples(setup, scratch.hits.data(), scratch.isHit.data(), n, scratch.shading,
                     scratch.shaded.data());

        for (int r = 0; r < rows; ++r) {
          const int glRow = batchRow + r;
          const std::size_t rowBase = std::size_t(r) * m;
          const int fileRow = fileRowFromGlRow(glRow, H);
          for (int px = 0; px < rowPixels; ++px) {
            glm::dvec3 colorSum(0.0), normalSum(0.0);
            double depthSum = 0.0, windowDepthSum = 0.0;
            int hits = 0;
            std::int64_t primid = -1;
            for (int s = 0; s < spp; ++s) {
              const std::size_t id = rowBase + std::size_t(px * spp + s);
              if (!scratch.isHit[id]) {
                colorSum += scene.state.background;
                windowDepthSum += 1.0;  // the cleared depth
                continue;
              }
              const SurfaceSample& hit = scratch.hits[id];
              const ShadeResult& r = scratch.shaded[id];
              colorSum += r.color;
              normalSum += r.normalUsed;
              if (ch.z >= 0) depthSum += glm::length(hit.pEye);
              if (ch.windowDepth >= 0) windowDepthSum += windowDepthOf(clipFromEye, vp, hit.pEye);
              if (hits == 0) primid = hit.sceneTriangle;
              ++hits;
            }
            const int x = x0 + px;
            float* c = out.color.pixel(x, fileRow);
            const glm::dvec3 mean = colorSum / double(spp);
            c[0] = float(mean.x);
            c[1] = float(mean.y);
            c[2] = float(mean.z);
            if (o.colorDouble) (*o.colorDouble)[std::size_t(fileRow) * W + x] = mean;
            if (!out.aovs.empty()) {
              float* a = out.aovs.pixel(x, fileRow);
              if (ch.z >= 0) a[ch.z] = hits ? float(depthSum / hits) : std::numeric_limits<float>::infinity();
              if (ch.nx >= 0) {
                const glm::dvec3 n = normalizeOrZero(normalSum);
                a[ch.nx] = float(n.x);
                a[ch.nx + 1] = float(n.y);
                a[ch.nx + 2] = float(n.z);
              }
              if (ch.primid >= 0) a[ch.primid] = float(primid);
              if (ch.coverage >= 0) a[ch.coverage] = float(double(hits) / double(spp));
              if (ch.windowDepth >= 0) a[ch.windowDepth] = float(windowDepthSum / double(spp));
            }
          }
        }
      }
      if (progress) progress->advance();
    }
    shadowRays += scratch.shading.shadowRays - shadowBefore;
    unconverged += scratch.shading.unconvergedAreaSamples - unconvergedBefore;
    retracedRays += retraces;
  });
  if (progress) progress->done();

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Re-traces past rejected triangle hits count as rays too.
  const std::int64_t rays = std::int64_t(W) * H * spp + shadowRays.load() + retracedRays.load();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "trace: %dx%d, spp %d, geometry %s, precision %s, %lld rays in %.3f s (%.2f Mrays/s)", W, H,
                spp, es.usesExactSurfaces() || es.usesSubdivision() ? "exact" : "mesh",
                o.precision == Precision::Float ? "float" : "double", static_cast<long long>(rays), seconds,
                seconds > 0.0 ? double(rays) / seconds * 1e-6 : 0.0);
  out.summary = buf;
  if (es.usesSubdivision()) out.summary += ", subdivision level " + std::to_string(o.subdivisionLevel);
  if (!scene.areaLights.empty()) {
    std::snprintf(buf, sizeof buf, ", area tolerance %g", o.areaTolerance);
    out.summary += buf;
  }
  if (unconverged.load() > 0)
    out.summary += "; warning: " + std::to_string(unconverged.load()) +
                   " samples stopped at the area-integration cap before reaching the tolerance";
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
