#include "src/analysis/verify/envelope.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include <tbb/parallel_for.h>

#include "src/core/util/error.h"

namespace shadelab::verify {

double snappingRadius(int minSubpixelBits) {
  return std::sqrt(2.0) * std::ldexp(1.0, -(minSubpixelBits + 1));
}

std::vector<glm::dvec2> envelopeOffsets(int minSubpixelBits) {
  const double length = 2.0 * snappingRadius(minSubpixelBits);
  std::vector<glm::dvec2> offsets{{0.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    const double a = (90.0 + 120.0 * i) * 3.14159265358979323846 / 180.0;
    offsets.push_back({length * std::cos(a), length * std::sin(a)});
  }
  return offsets;
}

const char* envelopeKindName(EnvelopeKind kind) {
  return kind == EnvelopeKind::Traversal ? "traversal" : "renders";
}

EnvelopeKind parseEnvelopeKind(const std::string& name, const std::string& option) {
  for (EnvelopeKind k : {EnvelopeKind::Traversal, EnvelopeKind::Renders})
    if (name == envelopeKindName(k)) return k;
  throw InputError("", option, "unknown envelope '" + name + "'; use traversal (the default) or renders");
}

void validateEnvelopeOptions(const EnvelopeOptions& o) {
  if (!render::isRasterMethod(o.method))
    throw InputError("", "--method", "verify judges rasterized images: use flat, gouraud or phong");
  render::validate(envelopeRequest(o, {0.0, 0.0}));
}

render::Request envelopeRequest(const EnvelopeOptions& o, glm::dvec2 offset) {
  render::Request r;
  r.method = o.method;
  r.viewport = o.viewport;
  r.spp = o.spp;
  r.threads = o.threads;
  r.progress = o.progress;
  r.raster.evaluation = render::Evaluation::Direct;
  r.raster.interpolation = render::Interpolation::Perspective;
  r.onlyRows = o.onlyRows;
  if (offset != glm::dvec2(0.0)) r.raster.windowOffset = offset;
  return r;
}

Image renderAsDrawn(const Scene& scene, const EnvelopeOptions& options) {
  render::Request request = envelopeRequest(options, {0.0, 0.0});
  request.progress = false;
  return render::render(scene, request).color;
}

namespace {

// The traversal envelope (raster/envelope.h) in 8-bit codes.
Envelope fromTraversal(const Scene& scene, const EnvelopeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  render::Request request;
  request.method = options.method;
  request.viewport = options.viewport;
  request.spp = options.spp;
  request.threads = options.threads;
  request.progress = options.progress;
  render::EnvelopeFreedoms freedoms;
  freedoms.snappingRadius = snappingRadius();
  freedoms.floatPipeline = options.floatPipeline;
  freedoms.allowAffine = options.allowAffine;
  render::SampleEnvelope s = render::conformanceEnvelope(scene, request, freedoms);
  Envelope e;
  e.kind = EnvelopeKind::Traversal;
  e.width = s.width;
  e.height = s.height;
  e.renders = 0;
  e.ambiguousPixels = s.ambiguousPixels;
  e.maxRadiusPx = s.maxRadiusPx;
  e.floatWindowPx = s.maxFloatWindowPx;
  e.colorSlack = s.colorSlack;
  e.candidates = s.candidates;
  e.ranges = std::move(s);
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

Envelope fromRenders(const Scene& scene, const EnvelopeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Envelope e;
  e.kind = EnvelopeKind::Renders;
  e.maxRadiusPx = snappingRadius();
  e.width = options.viewport.width;
  e.height = options.viewport.height;
  const std::size_t n = std::size_t(e.width) * std::size_t(e.height) * 3;
  // The rendered range of each pixel and channel, before quantisation.
  std::vector<float> lo(n, 1.0f), hi(n, 0.0f);
  std::vector<render::Interpolation> rules{render::Interpolation::Perspective};
  if (options.allowAffine) rules.push_back(render::Interpolation::Screen);
  // A polygon may take any convex combination of its vertex values: both the scanline
  // interpolation of the whole polygon and its fan from the first vertex (Mesa's) are admitted,
  // and only scenes with polygons pay for the second.
  std::vector<render::PolygonMode> polygonModes{render::PolygonMode::Native};
  if (std::any_of(scene.meshes.begin(), scene.meshes.end(),
                  [](const Mesh& m) { return !m.polygons.empty(); }))
    polygonModes.push_back(render::PolygonMode::Triangulate);
  // Per pixel: the primitive id and coverage of the first render, and whether any render saw
  // another (an ownership-ambiguous pixel).
  const std::size_t pixels = std::size_t(e.width) * std::size_t(e.height);
  std::vector<float> firstId(pixels), firstCoverage(pixels);
  std::vector<char> ambiguous(pixels, 0);
  for (render::Interpolation rule : rules)
    for (render::PolygonMode polygons : polygonModes)
      for (const glm::dvec2& offset : envelopeOffsets()) {
        render::Request request = envelopeRequest(options, offset);
        request.raster.interpolation = rule;
        request.raster.polygons = polygons;
        // The owner: the primitive id, and with several samples per pixel the coverage too.
        request.aovs.primid = true;
        request.aovs.coverage = options.spp > 1;
        const RenderOutput out = render::render(scene, request);
        const Image& img = out.color;
        const int idChannel = out.aovs.channelIndex("primid"),
                  coverageChannel = out.aovs.channelIndex("coverage");
        const bool hasCoverage = coverageChannel >= 0;
        const bool first = e.renders == 0;
        if (first) e.asDrawn = img;  // offset 0, perspective, polygons native
        tbb::parallel_for(0, e.height, [&](int y) {
          for (int x = 0; x < e.width; ++x) {
            const float* v = img.pixel(x, y);
            const std::size_t i = e.index(x, y, 0);
            for (int c = 0; c < 3; ++c) {
              lo[i + std::size_t(c)] = std::min(lo[i + std::size_t(c)], v[c]);
              hi[i + std::size_t(c)] = std::max(hi[i + std::size_t(c)], v[c]);
            }
            const std::size_t p = std::size_t(y) * std::size_t(e.width) + std::size_t(x);
            const float* a = out.aovs.pixel(x, y);
            const float id = a[idChannel];
            const float coverage = hasCoverage ? a[coverageChannel] : 0.0f;
            if (first) {
              firstId[p] = id;
              firstCoverage[p] = coverage;
            } else if (id != firstId[p] || coverage != firstCoverage[p]) {
              ambiguous[p] = 1;
            }
          }
        });
        ++e.renders;
      }
  // A sample within eps of a projected vertex: the tip of a narrow primitive there may hold
  // the centre under some snapping though none of the moved renders hits it (a wedge narrower
  // than the offsets' 120 degrees).
  {
    const int k = int(std::lround(std::sqrt(double(options.spp))));
    const double eps = snappingRadius();
    const glm::dmat4 clipFromEye = scene.camera.clipFromEye(options.viewport);
    for (const Mesh& m : scene.meshes)
      for (const glm::dvec3& pEye : m.positionsEye) {
        const glm::dvec4 clip = clipFromEye * glm::dvec4(pEye, 1.0);
        if (!(clip.w > 0.0)) continue;
        const glm::dvec3 w = windowFromNdc(glm::dvec3(clip) / clip.w, options.viewport);
        if (!(w.x > -1.0 && w.y > -1.0 && w.x < e.width + 1.0 && w.y < e.height + 1.0)) continue;
        // Sample column c sits at (c + 0.5) / k: those within eps of the vertex.
        const int c0 = int(std::ceil((w.x - eps) * k - 0.5)), c1 = int(std::floor((w.x + eps) * k - 0.5));
        const int r0 = int(std::ceil((w.y - eps) * k - 0.5)), r1 = int(std::floor((w.y + eps) * k - 0.5));
        for (int r = r0; r <= r1; ++r)
          for (int c = c0; c <= c1; ++c) {
            const int x = c / k, glRow = r / k;
            if (c < 0 || r < 0 || x >= e.width || glRow >= e.height) continue;
            ambiguous[std::size_t(fileRowFromGlRow(glRow, e.height)) * std::size_t(e.width) +
                      std::size_t(x)] = 1;
          }
      }
  }
  // Where the moved renders disagree on the owner, any primitive within the snapping radius
  // may own the sample: a vertex where more than three primitives meet, or primitives smaller
  // than the radius (a plane near its horizon). There the envelope takes every value of the
  // 3 x 3 neighbourhood ("either neighbour's value, or the background"), a conservative
  // superset of the owners' values at the centre.
  std::vector<float> lowest = lo, highest = hi;
  for (char a : ambiguous) e.ambiguousPixels += a;
  tbb::parallel_for(0, e.height, [&](int y) {
    for (int x = 0; x < e.width; ++x) {
      if (!ambiguous[std::size_t(y) * std::size_t(e.width) + std::size_t(x)]) continue;
      for (int ny = std::max(0, y - 1); ny <= std::min(e.height - 1, y + 1); ++ny)
        for (int nx = std::max(0, x - 1); nx <= std::min(e.width - 1, x + 1); ++nx)
          for (int c = 0; c < 3; ++c) {
            const std::size_t i = e.index(x, y, c), j = e.index(nx, ny, c);
            lowest[i] = std::min(lowest[i], lo[j]);
            highest[i] = std::max(highest[i], hi[j]);
          }
    }
  });
  e.lowCodes.resize(n);
  e.highCodes.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    e.lowCodes[i] = std::int16_t(eightBitCode(lowest[i]) - 1);
    e.highCodes[i] = std::int16_t(eightBitCode(highest[i]) + 1);
  });
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

}  // namespace

Envelope buildEnvelope(const Scene& scene, const EnvelopeOptions& options) {
  validateEnvelopeOptions(options);
  return options.kind == EnvelopeKind::Traversal ? fromTraversal(scene, options)
                                                 : fromRenders(scene, options);
}

}  // namespace shadelab::verify
