// Fragment colour: flat, Gouraud or Phong, then fog, then the depth-tested write.
//
//  * Flat: the primitive's provoking-vertex colour (setup.h), fogged by the factor of the
//    fragment's interpolated fog coordinate.
//  * Gouraud: the interpolated vertex colour of the primitive's facing (front or back), fogged
//    by the factor of the interpolated fog coordinate.
//  * Phong: the interpolated eye-space normal (normalizeOrZero: a zero interpolated normal
//    lights only ambient and emission, never NaN) and eye position go through the shared model
//    (selectShade<double>) per fragment, the material resolved with colour material from the
//    interpolated vertex colour; two-sided lighting negates the normal and takes the back
//    material on back faces. Fog per fragment from the exact eye distance of the interpolated
//    eye position. Lighting off: the interpolated unlit colour.
// The result is clamped to [0, 1] (GL's fixed-point colour buffer; interpolation drift could
// step slightly outside).
//
// AOVs per sample: Z = |pEye| of the interpolated eye position; N = the normalised
// interpolated normal, negated on back faces under two-sided lighting with lighting on (the
// normal the model saw, as the tracer's);
// primid = the primitive's global triangle index.
#pragma once

#include "raster/framebuffer.h"
#include "raster/interpolation.h"
#include "raster/setup.h"
#include "raster/vertex_stage.h"

namespace shadelab::raster {

class FragmentShader {
 public:
  explicit FragmentShader(const VertexStage& stage) : stage_(stage) {}
  glm::dvec3 color(const Primitive& p, const double* attr) const;
  // Gouraud without fog: the colour is the primitive's interpolated colour, clamped, so a
  // fragment needs only those three attributes (FragmentSink's fast path; the same values).
  bool plainGouraud() const { return stage_.shading() == Shading::Gouraud && stage_.layout().fog < 0; }
  glm::dvec3 normal(const Primitive& p, const double* attr) const;
  double eyeDistance(const double* attr) const;

 private:
  const VertexStage& stage_;
};

// Where the scan converters send samples: depth test, attribute recovery, shading, writes.
class FragmentSink {
 public:
  FragmentSink(Framebuffer& framebuffer, const FragmentShader& shader, int attributeCount, bool perspective)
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
