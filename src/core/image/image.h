// A float image with named channels, rows stored top row first (as files store them). Its
// samples live in a LargeAllocator buffer (src/core/util/large_allocator.h): a frame-sized image
// is its own huge-page mapping, reused from one frame to the next.
//
// Renderers write GL row j (counted from the bottom) to image row fileRowFromGlRow(j, H)
// (camera.h); everything downstream (I/O, comparison, heatmaps) works in file rows.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "src/core/util/large_allocator.h"

namespace shadelab {

class Image {
 public:
  using Buffer = std::vector<float, LargeAllocator<float>>;
  Image() = default;
  Image(int width, int height, std::vector<std::string> channelNames, float fill = 0.0f);
  static Image rgb(int width, int height, float fill = 0.0f) {
    return Image(width, height, {"R", "G", "B"}, fill);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return int(names_.size()); }
  bool empty() const { return data_.empty(); }
  const std::vector<std::string>& channelNames() const { return names_; }
  int channelIndex(const std::string& name) const;  // -1 when absent

  // (x, y) with y the file row (0 = top).
  float& at(int x, int y, int c) { return data_[index(x, y, c)]; }
  float at(int x, int y, int c) const { return data_[index(x, y, c)]; }
  float* pixel(int x, int y) { return &data_[index(x, y, 0)]; }
  const float* pixel(int x, int y) const { return &data_[index(x, y, 0)]; }
  Buffer& data() { return data_; }
  const Buffer& data() const { return data_; }

 private:
  std::size_t index(int x, int y, int c) const {
    return (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * names_.size() + std::size_t(c);
  }
  int width_ = 0, height_ = 0;
  std::vector<std::string> names_;
  Buffer data_;
};

// What a renderer produces: the colour image, and the AOVs it was asked for, each a
// single- or multi-channel image of the same size. AOV channel names:
//   depth: "Z" (eye distance |pEye| to the visible surface; +inf where nothing is hit)
//   normal: "N.X", "N.Y", "N.Z" (eye-space unit shading normal, facing the viewer's side used)
//   primid: "primid" (triangle index within the scene's concatenated meshes, -1 background)
//   coverage: "coverage" (fraction of the pixel's samples that hit geometry)
//   windowdepth: "windowdepth" (GL's depth buffer: window z = (z_ndc + 1) / 2 in [0, 1], the mean
//     over the pixel's samples with 1, the cleared depth, for a sample that hits nothing)
struct RenderOutput {
  Image color;
  Image aovs;           // all requested AOV channels together; empty when none were requested
  std::string summary;  // one line for stderr: method, size, samples, time, rays or triangles
};

}  // namespace shadelab
