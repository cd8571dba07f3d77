#include "src/core/camera/camera.h"

#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab {

glm::dmat4 Camera::clipFromEye(const Viewport& vp) const {
  glm::dmat4 m(0.0);  // column-major: m[col][row]
  const double n = znear;
  if (projection == Projection::Perspective) {
    const double t = std::tan(0.5 * yfovRadians);
    const double a = effectiveAspect(vp);
    m[0][0] = 1.0 / (a * t);
    m[1][1] = 1.0 / t;
    m[2][3] = -1.0;
    if (hasFarPlane()) {
      m[2][2] = (zfar + n) / (n - zfar);
      m[3][2] = 2.0 * zfar * n / (n - zfar);
    } else {
      m[2][2] = -1.0;
      m[3][2] = -2.0 * n;
    }
  } else {
    m[0][0] = 1.0 / xmag;
    m[1][1] = 1.0 / ymag;
    m[2][2] = 2.0 / (n - zfar);
    m[3][2] = (zfar + n) / (n - zfar);
    m[3][3] = 1.0;
  }
  return m;
}

glm::dvec3 windowFromNdc(const glm::dvec3& ndc, const Viewport& vp) {
  return {(ndc.x + 1.0) * 0.5 * vp.width, (ndc.y + 1.0) * 0.5 * vp.height, (ndc.z + 1.0) * 0.5};
}

glm::dvec3 ndcFromWindow(const glm::dvec3& w, const Viewport& vp) {
  return {2.0 * w.x / vp.width - 1.0, 2.0 * w.y / vp.height - 1.0, 2.0 * w.z - 1.0};
}

glm::dvec3 windowFromEye(const Camera& camera, const Viewport& vp, const glm::dvec3& pEye, double* wClip) {
  const glm::dvec4 clip = camera.clipFromEye(vp) * glm::dvec4(pEye, 1.0);
  if (wClip) *wClip = clip.w;
  return windowFromNdc(glm::dvec3(clip) / clip.w, vp);
}

bool insideDepthRange(const Camera& camera, const glm::dvec3& pEye) {
  const double depth = -pEye.z;  // eye-plane distance in front of the eye
  return depth >= camera.znear && depth <= camera.zfar;
}

EyeRayGenerator::EyeRayGenerator(const Camera& camera, const Viewport& vp)
    : perspective_(camera.projection == Camera::Projection::Perspective),
      width_(vp.width),
      height_(vp.height) {
  if (perspective_) {
    tanHalfFov_ = std::tan(0.5 * camera.yfovRadians);
    aspect_ = camera.effectiveAspect(vp);
  } else {
    xmag_ = camera.xmag;
    ymag_ = camera.ymag;
  }
}

EyeRay eyeRayThroughWindow(const Camera& camera, const Viewport& vp, double xw, double yw) {
  return EyeRayGenerator(camera, vp)(xw, yw);
}

bool isValidSampleCount(int spp) {
  if (spp < 1 || spp > 4096) return false;
  const int k = int(std::lround(std::sqrt(double(spp))));
  return k * k == spp;
}

void validateViewport(const Viewport& vp) {
  if (vp.width < 1 || vp.height < 1 || vp.width > kMaxViewportSide || vp.height > kMaxViewportSide)
    throw InputError("", "--size",
                     std::to_string(vp.width) + "x" + std::to_string(vp.height) +
                         ": width and height must be 1 to " + std::to_string(kMaxViewportSide) + " pixels");
}

void validateSampleCount(int spp) {
  if (!isValidSampleCount(spp))
    throw InputError("", "--spp",
                     std::to_string(spp) + " samples: use 1 or a square k*k up to 4096 (4, 9, 16, ...)");
}

std::vector<glm::dvec2> samplePattern(int spp) {
  SHADELAB_CHECK(isValidSampleCount(spp));
  const int k = int(std::lround(std::sqrt(double(spp))));
  std::vector<glm::dvec2> offsets;
  offsets.reserve(spp);
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) offsets.push_back({(a + 0.5) / k, (b + 0.5) / k});
  return offsets;
}

}  // namespace shadelab
