#include "raster/framebuffer.h"

#include <algorithm>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "src/core/camera/camera.h"
#include "src/core/image/aov_resolve.h"

namespace shadelab::raster {

Framebuffer::Framebuffer(const SampleGrid& grid, const glm::dvec3& background, const AovRequest& aovs)
    : grid_(grid), aovs_(aovs) {
  const std::size_t columns = std::size_t(grid.columns()), rows = std::size_t(grid.rows());
  const std::size_t n = columns * rows;
  const float bg[3] = {float(background.x), float(background.y), float(background.z)};
  const bool grey = bg[0] == bg[1] && bg[1] == bg[2];
  // A grey background (black, the default, included) is the Image's own fill.
  color_ = Image::rgb(grid.columns(), grid.rows(), grey ? bg[0] : 0.0f);
  depth_.resize(n);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, rows, 16), [&](const tbb::blocked_range<std::size_t>& r) {
        std::fill(depth_.begin() + std::ptrdiff_t(r.begin() * columns),
                  depth_.begin() + std::ptrdiff_t(r.end() * columns), std::numeric_limits<float>::infinity());
        if (grey) return;
        float* c = color_.data().data();
        for (std::size_t i = r.begin() * columns; i < r.end() * columns; ++i) {
          c[3 * i] = bg[0];
          c[3 * i + 1] = bg[1];
          c[3 * i + 2] = bg[2];
        }
      });
  if (aovs.depth) eyeDistance_.assign(n, std::numeric_limits<float>::infinity());
  if (aovs.normal) normal_.assign(3 * n, 0.0f);
  if (aovs.any()) primid_.assign(n, -1);  // marks hit samples for coverage, Z and N too
}

void Framebuffer::resolve(Image* color, Image* aovImage) {
  const int w = grid_.width, h = grid_.height, k = grid_.k;
  const std::vector<std::string> names = aovs_.channelNames();
  if (k == 1 && names.empty()) {
    // One sample per pixel: the mean of one value is itself, and the rows are file rows.
    *color = std::move(color_);
    *aovImage = Image();
    return;
  }
  *color = Image::rgb(w, h);
  *aovImage = names.empty() ? Image() : Image(w, h, names);
  const float* colorData = color_.data().data();
  const double inv = 1.0 / double(k * k);
  const AovLayout layout(aovs_);
  for (int j = 0; j < h; ++j) {
    const int fileRow = fileRowFromGlRow(j, h);
    for (int i = 0; i < w; ++i) {
      double rgb[3] = {0, 0, 0}, z = 0, n[3] = {0, 0, 0}, zw = 0;
      int hits = 0;
      std::int32_t id = -1;
      for (int s = 0; s < k * k; ++s) {  // pattern order (camera.h), as the tracer
        const std::size_t x = index(k * i + s % k, k * j + s / k);
        for (int c = 0; c < 3; ++c) rgb[c] += colorData[3 * x + c];
        if (names.empty()) continue;
        // The depth buffer as GL holds it: the tested z_w, clamped; 1 (cleared) where not hit.
        zw += primid_[x] < 0 ? 1.0 : std::clamp(double(depth_[x]), 0.0, 1.0);
        if (primid_[x] < 0) continue;
        ++hits;
        if (id < 0) id = primid_[x];
        if (aovs_.depth) z += eyeDistance_[x];
        if (aovs_.normal)
          for (int c = 0; c < 3; ++c) n[c] += normal_[3 * x + c];
      }
      float* out = color->pixel(i, fileRow);
      for (int c = 0; c < 3; ++c) out[c] = float(rgb[c] * inv);
      if (names.empty()) continue;
      PixelAovSums sums;
      sums.hits = hits;
      sums.eyeDistanceSum = z;
      sums.normalSum = glm::dvec3(n[0], n[1], n[2]);
      sums.firstPrimid = id;
      sums.coverage = hits * inv;
      sums.windowDepth = zw * inv;
      writePixelAovs(layout, sums, aovImage->pixel(i, fileRow));
    }
  }
}

}  // namespace shadelab::raster
