// The sample framebuffer: colour, a float depth buffer with the LESS test, and the AOVs, one
// entry per sample of the (k W) x (k H) sample grid (scanline.h), then the box-filter resolve.
//
//  * Depth is window z (z_ndc + 1) / 2, stored as float, tested with LESS. The buffer clears
//    to +infinity rather than GL's 1.0, so a fragment whose depth rounds to 1.0f in float (a
//    far object under a huge far/near ratio) is still drawn; otherwise as GL.
//  * Colour clears to scene.state.background.
//  * Resolve (box filter): colour = mean of the pixel's samples; the AOVs by the rules the
//    tracer's film shares (src/core/image/aov_resolve.h: coverage, Z, N, primid, windowdepth),
//    so masks built from either agree; the depth buffer's value of a sample is the tested z_w
//    clamped to [0, 1], GL's 1.0 where no fragment was written.
//    GL rows become file rows (top first).
//
// Storage: sample row r (GL rows, from the bottom) is stored at row rows - 1 - r, i.e. the
// sample grid in file-row order, and the colour buffer is an RGB Image of the sample grid; at
// 1 spp without AOVs that is the output image itself, so the resolve moves it out instead of
// copying. The buffers are cleared in parallel (by rows: each value is written once,
// whatever the thread count).
//
// Each sample is written by exactly one band task (rasterizer.cpp), so no locking.
#pragma once

#include <cstdint>
#include <vector>

#include "src/core/image/aov.h"
#include "src/core/image/image.h"
#include "raster/scanline.h"

namespace shadelab::raster {

class Framebuffer {
 public:
  Framebuffer(const SampleGrid& grid, const glm::dvec3& background, const AovRequest& aovs);

  std::size_t index(int column, int row) const {
    return std::size_t(grid_.rows() - 1 - row) * std::size_t(grid_.columns()) + std::size_t(column);
  }
  // The LESS test; on success the caller writes the sample.
  bool depthPasses(std::size_t i, float z) const { return z < depth_[i]; }
  void write(std::size_t i, float z, const glm::dvec3& color) {
    depth_[i] = z;
    float* c = &color_.data()[3 * i];
    c[0] = float(color.x);
    c[1] = float(color.y);
    c[2] = float(color.z);
  }
  // Only when some AOV was requested.
  void writeAovs(std::size_t i, float eyeDistance, const glm::dvec3& normal, std::int32_t primid) {
    if (aovs_.depth) eyeDistance_[i] = eyeDistance;
    if (aovs_.normal) {
      normal_[3 * i] = float(normal.x);
      normal_[3 * i + 1] = float(normal.y);
      normal_[3 * i + 2] = float(normal.z);
    }
    primid_[i] = primid;  // kept for any AOV: it also marks the hit samples
  }
  const AovRequest& aovs() const { return aovs_; }
  const SampleGrid& grid() const { return grid_; }

  // The box-filtered colour image and the AOV image (empty when none were requested). Once:
  // the colour buffer may be moved out.
  void resolve(Image* color, Image* aovs);

 private:
  SampleGrid grid_;
  AovRequest aovs_;
  Image color_;  // the sample grid, RGB, file-row order
  std::vector<float> depth_, eyeDistance_, normal_;
  std::vector<std::int32_t> primid_;
};

}  // namespace shadelab::raster
