// render(): the scene's traversal (scene_traversal.h: vertex stage, set-up and scan conversion
// in parallel, in submission order) into framebuffer sinks (framebuffer_sink.h), then the
// resolve. The traversal's ordering makes the output bit-identical for any number of threads.
#include "raster/rasterizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <tbb/task_arena.h>

#include "raster/framebuffer.h"
#include "raster/framebuffer_sink.h"
#include "raster/scene_traversal.h"
#include "raster/shading.h"
#include "src/core/util/error.h"

namespace shadelab::raster {

namespace {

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
  if (!o.onlyRows.empty() && o.onlyRows.size() != std::size_t(o.viewport.height))
    throw InputError("", "rows", "one entry per pixel row of the image is needed");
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
  Framebuffer framebuffer(grid, scene.state.background, options.aovs);
  const FragmentShader shader(stage);
  if (options.sampleHitCounts)
    options.sampleHitCounts->assign(std::size_t(grid.columns()) * std::size_t(grid.rows()), 0);
  // The bands holding a wanted row (all of them without RasterOptions::onlyRows).
  std::vector<char> bands(std::size_t(bandCount(grid)), options.onlyRows.empty() ? 1 : 0);
  for (std::size_t fileRow = 0; fileRow < options.onlyRows.size(); ++fileRow)
    if (options.onlyRows[fileRow]) bands[std::size_t((grid.height - 1 - int(fileRow)) / kBandPixelRows)] = 1;
  struct Factory {
    Framebuffer& framebuffer;
    const FragmentShader& shader;
    const VertexStage& stage;
    bool perspective;
    std::vector<int>* hitCounts;
    const std::vector<char>& bands;
    bool wantsBand(int band) const { return bands[std::size_t(band)] != 0; }
    FramebufferSink makeSink(int) {
      FramebufferSink sink(framebuffer, shader, stage.layout().count, perspective);
      sink.countHits(hitCounts);
      return sink;
    }
  } factory{framebuffer,
            shader,
            stage,
            options.interpolation == Interpolation::Perspective,
            options.sampleHitCounts,
            bands};
  traverseScene(scene, options, stage, factory);

  RenderOutput out;
  framebuffer.resolve(&out.color, &out.aovs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char line[256];
  std::snprintf(line, sizeof line, "%s (%s, %s): %dx%d, spp %d, %zu triangles in %.3f s",
                name(options.shading),
                options.interpolation == Interpolation::Perspective ? "perspective" : "screen",
                options.evaluation == Evaluation::Incremental ? "incremental" : "direct", grid.width,
                grid.height, options.spp, scene.triangleCount(), seconds);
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
