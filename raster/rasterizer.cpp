// The rasterizer's driver: vertex stage and setup in parallel over primitives, scan conversion
// in parallel over bands of sample rows, in chunks of primitives to bound memory.
//
// Determinism: the chunks are processed in submission order; within a chunk, setup writes one
// slot per primitive, then each band task (a fixed band of sample rows, independent of the
// thread count) draws every primitive that touches it, in submission order, and is the only
// writer of its rows. Depth ties therefore resolve identically and the output is bit-identical
// for any number of threads.
#include "raster/rasterizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "raster/framebuffer.h"
#include "raster/polygon.h"
#include "raster/setup.h"
#include "raster/shading.h"
#include "raster/triangle.h"
#include "raster/vertex_stage.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::raster {

namespace {

// Small enough that a chunk's set-up primitives (about 0.5 KB each) stay in the L2 cache
// between the set-up and the band tasks that read them.
constexpr std::size_t kChunkPrimitives = 2048;
constexpr int kBandPixelRows = 8;
constexpr std::int64_t kMaxSamples = std::int64_t(1) << 30;

const char* name(Shading s) {
  switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
  }
  return "?";
}

}  // namespace

void validateOptions(const RasterOptions& o) {
  validateViewport(o.viewport);
  validateSampleCount(o.spp);
  if (o.subpixelBits < 0 || o.subpixelBits > 16)
    throw InputError("", "--subpixel-bits", "must be between 0 and 16");
  if (!std::isfinite(o.windowOffset.x) || !std::isfinite(o.windowOffset.y) ||
      std::abs(o.windowOffset.x) > 1.0 || std::abs(o.windowOffset.y) > 1.0)
    throw InputError("", "--window-offset", "must be finite and within one pixel (-1 to 1 on each axis)");
  // The sample buffers take 16 bytes per sample (more with AOVs): refuse what cannot fit
  // rather than fail in the allocator.
  const double samples = double(o.viewport.width) * double(o.viewport.height) * double(o.spp);
  if (samples > double(kMaxSamples))
    throw InputError("", "--spp",
                     std::to_string(o.viewport.width) + "x" + std::to_string(o.viewport.height) +
                         " pixels with " + std::to_string(o.spp) +
                         " samples each exceed the rasterizer's limit of 2^30 samples (16 GiB of "
                         "sample buffers); lower --size or --spp");
}

SampleGrid sampleGridOf(const RasterOptions& options) {
  SampleGrid grid;
  grid.width = options.viewport.width;
  grid.height = options.viewport.height;
  grid.k = int(std::lround(std::sqrt(double(options.spp))));
  grid.subpixelBits = options.subpixelBits;
  grid.ownership = options.ownership;
  return grid;
}

namespace {

RenderOutput renderInArena(const Scene& scene, const RasterOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SampleGrid grid = sampleGridOf(options);

  const VertexStage stage(scene, options);
  const PrimitiveSetup setup(stage, grid, options.viewport, options.windowOffset);
  Framebuffer framebuffer(grid, scene.state.background, options.aovs);
  const FragmentShader shader(stage);
  ScanContext ctx;
  ctx.grid = grid;
  ctx.perspective = options.interpolation == Interpolation::Perspective;
  ctx.incremental = options.evaluation == Evaluation::Incremental;
  ctx.attributeCount = stage.layout().count;

  if (options.sampleHitCounts)
    options.sampleHitCounts->assign(std::size_t(grid.columns()) * std::size_t(grid.rows()), 0);
  const int bandRows = kBandPixelRows * grid.k;
  const int bands = (grid.rows() + bandRows - 1) / bandRows;
  std::vector<Primitive> primitives(kChunkPrimitives);
  std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(bands));

  auto nativeFor = [&](const Mesh& m) {
    return !m.polygons.empty() && options.polygons == PolygonMode::Native;
  };
  std::int64_t total = 0;
  for (const Mesh& m : scene.meshes)
    total += std::int64_t(nativeFor(m) ? m.polygons.size() : m.triangles.size());
  // Progress in units of work: each primitive is kProgressUnits, a tenth for its setup and
  // the rest shared among the bands in proportion to what each band draws (its binned
  // primitives, plus one), so one chunk (a small scene at high spp) still moves the bar band
  // by band.
  constexpr std::int64_t kProgressUnits = 1000;
  std::unique_ptr<ProgressBar> progress;
  if (options.progress) progress = std::make_unique<ProgressBar>("raster", total * kProgressUnits);

  std::uint32_t primBase = 0;
  VertexCache cache;
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const Mesh& mesh = scene.meshes[mi];
    const bool native = nativeFor(mesh);
    cache.build(stage, mi);
    setup.mapToWindow(cache);
    const std::size_t count = native ? mesh.polygons.size() : mesh.triangles.size();
    for (std::size_t first = 0; first < count; first += kChunkPrimitives) {
      const std::size_t n = std::min(kChunkPrimitives, count - first);
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
            std::vector<ClipVertex> work, scratch;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
              const std::size_t p = first + i;
              if (native)
                setup.polygon(mi, p, primBase + mesh.polygons[p].firstTriangle, cache, primitives[i], work,
                              scratch);
              else
                setup.triangle(mi, p, primBase + std::uint32_t(p), cache, primitives[i], work, scratch);
            }
          });
      if (progress) progress->advance(std::int64_t(n) * kProgressUnits / 10);
      for (auto& bin : bins) bin.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const Primitive& p = primitives[i];
        if (!p.visible()) continue;
        for (int b = p.firstRow / bandRows; b <= p.lastRow / bandRows; ++b)
          bins[std::size_t(b)].push_back(std::uint32_t(i));
      }
      // The draw's share of this chunk's units, split by binned primitives per band.
      const std::int64_t drawUnits = std::int64_t(n) * kProgressUnits - std::int64_t(n) * kProgressUnits / 10;
      std::int64_t binned = 0;
      for (const auto& bin : bins) binned += std::int64_t(bin.size()) + 1;
      std::atomic<std::int64_t> drawn{0};
      tbb::parallel_for(
          tbb::blocked_range<int>(0, bands, 1),
          [&](const tbb::blocked_range<int>& range) {
            FragmentSink sink(framebuffer, shader, ctx.attributeCount, ctx.perspective);
            sink.countHits(options.sampleHitCounts);
            for (int b = range.begin(); b != range.end(); ++b) {
              const int rowBegin = b * bandRows, rowEnd = std::min(rowBegin + bandRows, grid.rows());
              for (std::uint32_t i : bins[std::size_t(b)]) {
                const Primitive& p = primitives[i];
                if (p.native)
                  drawNativePolygon(p, rowBegin, rowEnd, ctx, sink);
                else
                  drawTriangleFan(p, rowBegin, rowEnd, ctx, sink);
              }
              if (progress) {
                const std::int64_t units =
                    drawUnits * (std::int64_t(bins[std::size_t(b)].size()) + 1) / binned;
                drawn += units;
                progress->advance(units);
              }
            }
          },
          tbb::simple_partitioner());
      if (progress) progress->advance(drawUnits - drawn.load());  // the rounding remainder
    }
    primBase += std::uint32_t(mesh.triangles.size());
  }
  if (progress) {
    SHADELAB_CHECK_EQ(progress->value(), total * kProgressUnits);  // every unit accounted for
    progress->done();
  }

  RenderOutput out;
  framebuffer.resolve(&out.color, &out.aovs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[256];
  std::snprintf(line, sizeof line, "%s (%s, %s): %dx%d, spp %d, %zu triangles in %.3f s",
                name(options.shading), ctx.perspective ? "perspective" : "screen",
                ctx.incremental ? "incremental" : "direct", grid.width, grid.height, options.spp,
                scene.triangleCount(), seconds);
  out.summary = line;
  return out;
}

}  // namespace

RenderOutput render(const Scene& scene, const RasterOptions& options) {
  validateOptions(options);
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    return arena.execute([&] { return renderInArena(scene, options); });
  }
  return renderInArena(scene, options);
}

}  // namespace shadelab::raster
