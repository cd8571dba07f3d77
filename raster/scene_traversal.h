// The scene's traversal, generic over its sinks (sink.h): the vertex stage and set-up in
// parallel over primitives, scan conversion in parallel over bands of sample rows, in chunks of
// primitives to bound memory. render() draws through it with the framebuffer sink, the pixel
// probe records one sample through it, the envelope collects every sample's candidates.
//
// Determinism: the chunks are processed in submission order; within a chunk, set-up writes one
// slot per primitive, then each band task (a fixed band of sample rows, independent of the
// thread count) scans every primitive that touches it, in submission order, and is the only
// writer of its rows. Whatever a sink does with the samples of its band therefore happens in
// the same order for any number of threads (depth ties resolve identically).
//
// The factory says what the traversal feeds:
//   Sink makeSink(int band)                        one sink per band task (required)
//   bool wantsBand(int band) const                 (optional) false: the band is not scanned
//   void setUp(const Primitive& p)                 (optional) every primitive after set-up
//                                                  (culled, invisible or drawn), in submission
//                                                  order, before its chunk is scanned
// The caller must run it inside the task arena whose thread count it wants (rasterizer.cpp).
//
// What this does not do: own any storage for the samples; the sinks do.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include "raster/polygon.h"
#include "raster/rasterizer.h"
#include "raster/setup.h"
#include "raster/vertex_stage.h"
#include "src/core/util/check.h"
#include "src/core/util/progress.h"

namespace shadelab::raster {

// Small enough that a chunk's set-up primitives (about 0.5 KB each) stay in the L2 cache
// between the set-up and the band tasks that read them.
inline constexpr std::size_t kChunkPrimitives = 2048;
inline constexpr int kBandPixelRows = 8;

// The sample rows of band b (and the band count) for a grid.
inline int bandSampleRows(const SampleGrid& grid) {
  return kBandPixelRows * grid.k;
}
inline int bandCount(const SampleGrid& grid) {
  return (grid.rows() + bandSampleRows(grid) - 1) / bandSampleRows(grid);
}

template <typename F>
inline constexpr bool kFactoryFiltersBands = requires(const F& f) {
  f.wantsBand(0);
};
template <typename F>
inline constexpr bool kFactoryWatchesSetUp = requires(F& f, const Primitive& p) {
  f.setUp(p);
};

// The scene drawn with `options` (viewport, spp, subpixel bits, ownership, interpolation,
// evaluation, polygon mode, window offset, progress) into the factory's sinks. `conservative`
// (null: exact coverage) switches set-up and scan conversion to conservative coverage.
template <typename Factory>
void traverseScene(const Scene& scene, const RasterOptions& options, const VertexStage& stage,
                   Factory& factory, const ConservativeSetup* conservative = nullptr) {
  const SampleGrid grid = sampleGridOf(options);
  PrimitiveSetup setUpWith(stage, grid, options.viewport, options.windowOffset, conservative);
  const PrimitiveSetup& setup = setUpWith;
  ScanContext ctx;
  ctx.grid = grid;
  ctx.perspective = options.interpolation == Interpolation::Perspective;
  ctx.incremental = options.evaluation == Evaluation::Incremental;
  ctx.attributeCount = stage.layout().count;
  ctx.conservative = conservative != nullptr;

  const int bandRows = bandSampleRows(grid);
  const int bands = bandCount(grid);
  std::vector<Primitive> primitives(kChunkPrimitives);
  std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(bands));
  std::vector<char> scanned(std::size_t(bands), 1);
  if constexpr (kFactoryFiltersBands<Factory>)
    for (int b = 0; b < bands; ++b) scanned[std::size_t(b)] = factory.wantsBand(b) ? 1 : 0;
  // With bands left out and nobody watching set-up, the primitives that only the left-out
  // bands would draw are not set up; and when at most a quarter of the bands are scanned, the
  // vertices only they use are not lit either (choosing them costs a pass over the mesh's
  // triangles: measured on a 99k-triangle sphere at 1024x1024, a fifth of the render saved
  // with 12 bands of 128 scanned, nothing gained with 48).
  bool skipUnscanned = false, lightOnlyNeeded = false;
  if constexpr (kFactoryFiltersBands<Factory> && !kFactoryWatchesSetUp<Factory>) {
    const long scannedBands = long(std::count(scanned.begin(), scanned.end(), char(1)));
    skipUnscanned = scannedBands < bands;
    lightOnlyNeeded = 4 * scannedBands <= bands;
  }
  if (skipUnscanned) setUpWith.onlyBands(&scanned, bandRows);
  std::vector<unsigned char> needed;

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
    if (lightOnlyNeeded && !native) {
      cache.buildPositions(stage, mi);
      setup.mapToWindow(cache);
      if (!cache.empty()) {
        setup.neededVertices(mi, cache, needed);
        cache.shade(stage, mi, &needed);
      }
    } else {
      cache.build(stage, mi);
      setup.mapToWindow(cache);
    }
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
        if constexpr (kFactoryWatchesSetUp<Factory>) factory.setUp(p);
        if (!p.visible()) continue;
        for (int b = p.firstRow / bandRows; b <= p.lastRow / bandRows; ++b)
          if (scanned[std::size_t(b)]) bins[std::size_t(b)].push_back(std::uint32_t(i));
      }
      // The draw's share of this chunk's units, split by binned primitives per band.
      const std::int64_t drawUnits = std::int64_t(n) * kProgressUnits - std::int64_t(n) * kProgressUnits / 10;
      std::int64_t binned = 0;
      for (const auto& bin : bins) binned += std::int64_t(bin.size()) + 1;
      std::atomic<std::int64_t> drawn{0};
      tbb::parallel_for(
          tbb::blocked_range<int>(0, bands, 1),
          [&](const tbb::blocked_range<int>& range) {
            for (int b = range.begin(); b != range.end(); ++b) {
              if (scanned[std::size_t(b)]) {
                auto sink = factory.makeSink(b);
                const int rowBegin = b * bandRows, rowEnd = std::min(rowBegin + bandRows, grid.rows());
                for (std::uint32_t i : bins[std::size_t(b)])
                  scanPrimitive(primitives[i], rowBegin, rowEnd, ctx, sink);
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
}

}  // namespace shadelab::raster
