#include "raster/shading.h"

#include <algorithm>

namespace shadelab::raster {

namespace {
glm::dvec3 get3(const double* attr, int at) {
  return {attr[at], attr[at + 1], attr[at + 2]};
}
}  // namespace

glm::dvec3 FragmentShader::color(const Primitive& p, const double* attr) const {
  const AttributeLayout& l = stage_.layout();
  const gl::FogParams<double>& fog = stage_.fog();
  glm::dvec3 c(0.0);
  switch (stage_.shading()) {
    case Shading::Flat: c = p.flatColor; break;
    case Shading::Gouraud: c = get3(attr, p.colorAttribute); break;
    case Shading::Phong: {
      // The model per fragment, at the interpolated eye position with the interpolated normal
      // renormalised, fogged at the fragment's own distance.
      const SurfacePoint<double> point{&stage_.scene().meshes[std::size_t(p.mesh)], get3(attr, l.pEye),
                                       normalizeOrZero(get3(attr, l.nEye)), p.frontFacing,
                                       glm::dvec4(get3(attr, l.vertexColor), 1.0)};
      return shadeSurfacePoint(stage_.shader(), point, FogHere::Yes).color;
    }
  }
  if (l.fog >= 0) {
    const double f =
        stage_.fogAttributeIsFactor() ? std::clamp(attr[l.fog], 0.0, 1.0) : gl::fogFactor(fog, attr[l.fog]);
    c = gl::applyFog(fog, clamp01(c), f);
  }
  return clamp01(c);
}

glm::dvec3 FragmentShader::normal(const Primitive& p, const double* attr) const {
  glm::dvec3 n = normalizeOrZero(get3(attr, stage_.layout().nEye));
  if (stage_.lightingEnabled() && lightingFace(stage_.scene().state, p.frontFacing) == Face::Back) n = -n;
  return n;
}

double FragmentShader::eyeDistance(const double* attr) const {
  return glm::length(get3(attr, stage_.layout().pEye));
}

}  // namespace shadelab::raster
