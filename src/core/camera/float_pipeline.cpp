#include "src/core/camera/float_pipeline.h"

#include <cmath>
#include <limits>

namespace shadelab {

namespace {

glm::dmat4 absOf(const glm::dmat4& m) {
  glm::dmat4 a;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a[c][r] = std::abs(m[c][r]);
  return a;
}

glm::dvec4 absOf(const glm::dvec4& v) {
  return {std::abs(v.x), std::abs(v.y), std::abs(v.z), std::abs(v.w)};
}

}  // namespace

FloatVertexError floatVertexError(const glm::dmat4& eyeFromWorld, const glm::dmat4& worldFromModel,
                                  const glm::dvec3& pModel, const glm::dmat4& clipFromEye,
                                  const Viewport& viewport) {
  FloatVertexError e;
  const glm::dvec4 p(pModel, 1.0);
  // Eye: each component is a sum over the products V_ik M_kj p_j. Rounding V and M to float
  // (u each), their float product (gamma_4) and the float product with p (gamma_4) err by at
  // most gamma_10 times the sum of |V_ik| |M_kj| |p_j|, in either order of evaluation. The w
  // row of an affine modelview is exactly (0, 0, 0, 1).
  const glm::dvec4 eyeTerms = absOf(eyeFromWorld) * (absOf(worldFromModel) * absOf(p));
  const double gEye = floatGamma(10);
  const glm::dvec4 dEye(gEye * eyeTerms.x, gEye * eyeTerms.y, gEye * eyeTerms.z, 0.0);
  e.eyeUnits = std::sqrt(dEye.x * dEye.x + dEye.y * dEye.y + dEye.z * dEye.z);

  // Clip: clipFromEye rounded to float and its float product with the (erroneous) eye position.
  const glm::dvec4 pEye = eyeFromWorld * (worldFromModel * p);
  const glm::dvec4 pClip = clipFromEye * pEye;
  const glm::dmat4 absP = absOf(clipFromEye);
  const glm::dvec4 dClip = floatGamma(5) * (absP * absOf(pEye)) + (1.0 + floatGamma(5)) * (absP * dEye);
  const double w = pClip.w;
  if (!(w > 0.0) || !std::isfinite(w)) {
    e.windowPx = e.depth = std::numeric_limits<double>::infinity();
    return e;
  }
  // The divide: d(c / w) = (dc - (c / w) dw) / w to first order, plus the quotient's rounding;
  // (1 + 1e-6) covers the second-order terms for any error below a part in 10^4 of w.
  const double slack = 1.0 + 1e-6;
  auto ndcError = [&](double c, double dc) {
    const double ndc = c / w;
    return slack * ((dc + std::abs(ndc) * dClip.w) / w + kFloatUnitRoundoff * std::abs(ndc));
  };
  const double dx = ndcError(pClip.x, dClip.x), dy = ndcError(pClip.y, dClip.y),
               dz = ndcError(pClip.z, dClip.z);
  // The viewport: (ndc + 1) * (W / 2) (+ the origin, 0 here): an add and a multiply.
  const double halfW = 0.5 * viewport.width, halfH = 0.5 * viewport.height;
  const double xNdc = std::abs(pClip.x / w), yNdc = std::abs(pClip.y / w), zNdc = std::abs(pClip.z / w);
  const double dxw = halfW * dx + floatGamma(2) * (xNdc + 1.0) * halfW;
  const double dyw = halfH * dy + floatGamma(2) * (yNdc + 1.0) * halfH;
  e.windowPx = std::sqrt(dxw * dxw + dyw * dyw);
  e.depth = 0.5 * dz + floatGamma(2) * (zNdc + 1.0) * 0.5;
  return e;
}

double floatLightError(const glm::dmat4& eyeFromWorld, const glm::dvec4& positionWorld) {
  // Rounding the view matrix and the position to float, and their float product.
  const glm::dvec4 terms = absOf(eyeFromWorld) * absOf(positionWorld);
  const double g = floatGamma(6);
  return g * std::sqrt(terms.x * terms.x + terms.y * terms.y + terms.z * terms.z);
}

}  // namespace shadelab
