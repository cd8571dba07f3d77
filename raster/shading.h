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

#include "raster/interpolation.h"
#include "raster/setup.h"
#include "raster/vertex_stage.h"

namespace shadelab::raster {

class FragmentShader {
 public:
  explicit FragmentShader(const VertexStage& stage) : stage_(stage) {}
  glm::dvec3 color(const Primitive& p, const double* attr) const;
  // Gouraud without fog: the colour is the primitive's interpolated colour, clamped, so a
  // fragment needs only those three attributes (FramebufferSink's fast path; the same values).
  bool plainGouraud() const { return stage_.shading() == Shading::Gouraud && stage_.layout().fog < 0; }
  glm::dvec3 normal(const Primitive& p, const double* attr) const;
  double eyeDistance(const double* attr) const;

 private:
  const VertexStage& stage_;
};

}  // namespace shadelab::raster
