// The framebuffer sink (sink.h): what render() does with a covered sample. The LESS depth
// test against the sample's float z_w, the attributes recovered from the quantities (the
// perspective divide of GL 2.1 eq. 3.8), the fragment colour (shading.h), the write, and the
// AOVs. Each band task owns one, and is the only writer of its sample rows (rasterizer.cpp).
//
// What this does not do: blending, stencil, alpha or scissor tests, or anything with samples
// another band owns.
#pragma once

#include <vector>

#include "raster/framebuffer.h"
#include "raster/interpolation.h"
#include "raster/shading.h"

namespace shadelab::raster {

class FramebufferSink {
 public:
  FramebufferSink(Framebuffer& framebuffer, const FragmentShader& shader, int attributeCount,
                  bool perspective)
      : fb_(framebuffer),
        shader_(shader),
        attributeCount_(attributeCount),
        perspective_(perspective),
        aovs_(framebuffer.aovs().any()),
        plainGouraud_(shader.plainGouraud() && !aovs_) {}

  // One sample (column, row) of primitive p with interpolated quantities q (interpolation.h).
  // Test hook: counts every fragment per sample (RasterOptions::sampleHitCounts).
  void countHits(std::vector<int>* counts) { hitCounts_ = counts; }

  template <typename Q>
  void sample(const Primitive& p, int column, int row, const Q* q) {
    const std::size_t i = fb_.index(column, row);
    if (hitCounts_)  // GL rows, as RasterOptions::sampleHitCounts documents (not the storage order)
      ++(*hitCounts_)[std::size_t(row) * std::size_t(fb_.grid().columns()) + std::size_t(column)];
    const float z = float(q[0]);
    if (!fb_.depthPasses(i, z)) return;
    if (plainGouraud_) {
      // FragmentShader::color's Gouraud case on the colour alone (attributesFromQuantities'
      // arithmetic for those three).
      const Q* c = q + 2 + p.colorAttribute;
      const double w = perspective_ ? 1.0 / double(q[1]) : 1.0;
      const glm::dvec3 rgb = perspective_ ? glm::dvec3(double(c[0]) * w, double(c[1]) * w, double(c[2]) * w)
                                          : glm::dvec3(double(c[0]), double(c[1]), double(c[2]));
      fb_.write(i, z, clamp01(rgb));
      return;
    }
    double attr[kMaxAttributes];
    attributesFromQuantities(q, attributeCount_, perspective_, attr);
    fb_.write(i, z, shader_.color(p, attr));
    if (aovs_)
      fb_.writeAovs(i, float(fb_.aovs().depth ? shader_.eyeDistance(attr) : 0.0),
                    fb_.aovs().normal ? shader_.normal(p, attr) : glm::dvec3(0.0), std::int32_t(p.primid));
  }

 private:
  Framebuffer& fb_;
  const FragmentShader& shader_;
  int attributeCount_;
  bool perspective_;
  bool aovs_;
  bool plainGouraud_;
  std::vector<int>* hitCounts_ = nullptr;
};

}  // namespace shadelab::raster
