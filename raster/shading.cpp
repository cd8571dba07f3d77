#include "raster/shading.h"

namespace shadelab::raster {

namespace {
glm::dvec3 get3(const double* attr, int at) { return {attr[at], attr[at + 1], attr[at + 2]}; }
}  // namespace

glm::dvec3 FragmentShader::color(const Primitive& p, const double* attr) const {
  const AttributeLayout& l = stage_.layout();
  const gl::FogParams<double>& fog = stage_.fog();
  glm::dvec3 c(0.0);
  switch (stage_.shading()) {
    case Shading::Flat: c = p.flatColor; break;
    case Shading::Gouraud: c = get3(attr, p.colorAttribute); break;
    case Shading::Phong: {
      const glm::dvec3 pEye = get3(attr, l.pEye);
      const glm::dvec3 vertexColor = get3(attr, l.vertexColor);
      if (!stage_.lightingEnabled()) {
        c = vertexColor;
      } else {
        glm::dvec3 n = normalizeOrZero(get3(attr, l.nEye));
        const Face face = lightingFace(stage_.scene().state, p.frontFacing);
        if (face == Face::Back) n = -n;
        const gl::MaterialParams<double> m = stage_.material(std::size_t(p.mesh), face, vertexColor);
        c = stage_.shadeFunction()(stage_.lighting(), m, pEye, n);
      }
      if (stage_.fogEnabled())
        c = gl::applyFog(fog, clamp01(c), gl::fogFactor(fog, gl::fogDistance(fog, pEye)));
      return clamp01(c);
    }
  }
  if (l.fog >= 0) c = gl::applyFog(fog, clamp01(c), clamp01(attr[l.fog]));
  return clamp01(c);
}

glm::dvec3 FragmentShader::normal(const Primitive& p, const double* attr) const {
  glm::dvec3 n = normalizeOrZero(get3(attr, stage_.layout().nEye));
  if (lightingFace(stage_.scene().state, p.frontFacing) == Face::Back) n = -n;
  return n;
}

double FragmentShader::eyeDistance(const double* attr) const {
  return glm::length(get3(attr, stage_.layout().pEye));
}

}  // namespace shadelab::raster
