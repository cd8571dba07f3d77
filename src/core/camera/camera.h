// The camera, the GL projection and the window mapping: one definition, used by the loader,
// both renderers and the tests.
//
// Conventions (docs/SCENE_FORMAT.md §1), each stated here once:
//  * Eye space is OpenGL's: eye at the origin looking down -Z, +Y up.
//  * clipFromEye is the glTF projection matrix (gluPerspective / glOrtho); no zfar is an
//    infinite far plane.
//  * Window coordinates: x_w = (x_ndc + 1) W / 2, y_w = (y_ndc + 1) H / 2, z_w = (z_ndc + 1) / 2,
//    y_w up from the bottom row.
//  * Pixel (i, j) (j counted from the bottom, as GL) has its centre sample at (i + 0.5, j + 0.5);
//    supersampling uses a stratified k x k grid inside the pixel (samplePattern()).
//  * Image files store the top row first: file row r holds GL row H - 1 - r (fileRowFromGlRow).
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

struct Viewport {
  int width = 512, height = 512;
  double aspect() const { return double(width) / double(height); }
};

struct Camera {
  enum class Projection { Perspective, Orthographic };
  std::string name;  // node name, or "default"
  Projection projection = Projection::Perspective;
  double yfovRadians = 0.7853981633974483;  // 45 degrees
  double aspectRatio = 0.0;                 // 0: not given, the image's aspect is used
  double znear = 0.1;
  double zfar = std::numeric_limits<double>::infinity();  // infinity: no far plane
  double xmag = 1.0, ymag = 1.0;                          // orthographic half extents
  glm::dmat4 worldFromEye{1.0};                           // for reports; the scene is already in eye space
  bool isDefault = false;                                 // no camera in the file: framed automatically

  bool hasFarPlane() const { return std::isfinite(zfar); }
  // The aspect ratio the projection uses for an image of this viewport.
  double effectiveAspect(const Viewport& vp) const { return aspectRatio > 0.0 ? aspectRatio : vp.aspect(); }
  glm::dmat4 clipFromEye(const Viewport& vp) const;
};

// NDC and window mapping.
glm::dvec3 windowFromNdc(const glm::dvec3& ndc, const Viewport& vp);
glm::dvec3 ndcFromWindow(const glm::dvec3& window, const Viewport& vp);
// Projects an eye-space point to window coordinates (x_w, y_w, z_w); w_clip returned in *wClip.
glm::dvec3 windowFromEye(const Camera& camera, const Viewport& vp, const glm::dvec3& pEye,
                         double* wClip = nullptr);

// Whether an eye-space point lies between the near and far planes (inclusive), as GL's
// clipping against z decides: -w <= z_clip <= w.
bool insideDepthRange(const Camera& camera, const glm::dvec3& pEye);

// The primary ray through a window-space sample, in eye space. Perspective: origin at the eye,
// through the sample's point on the near plane. Orthographic: origin on the z = 0 plane,
// direction -Z. `direction` is not normalised: its z is -1, so the ray parameter t equals the
// eye-plane depth -z_eye for both projections.
struct EyeRay {
  glm::dvec3 origin;
  glm::dvec3 direction;
};
EyeRay eyeRayThroughWindow(const Camera& camera, const Viewport& vp, double xWindow, double yWindow);

// eyeRayThroughWindow for one camera and viewport, with the per-camera factors (the tangent of
// half the field of view, the aspect) computed once: what a renderer calls per sample. Gives
// bit-identical rays to eyeRayThroughWindow, which is defined through it.
class EyeRayGenerator {
 public:
  EyeRayGenerator(const Camera& camera, const Viewport& vp);
  EyeRay operator()(double xWindow, double yWindow) const {
    const double xNdc = 2.0 * xWindow / width_ - 1.0;
    const double yNdc = 2.0 * yWindow / height_ - 1.0;
    if (perspective_) return {{0.0, 0.0, 0.0}, {xNdc * aspect_ * tanHalfFov_, yNdc * tanHalfFov_, -1.0}};
    return {{xNdc * xmag_, yNdc * ymag_, 0.0}, {0.0, 0.0, -1.0}};
  }

 private:
  bool perspective_;
  double width_, height_, tanHalfFov_ = 0, aspect_ = 0, xmag_ = 0, ymag_ = 0;
};

// Sample offsets inside a pixel for `spp` samples: spp = 1 is the centre (0.5, 0.5);
// spp = k*k is the stratified grid ((a + 0.5) / k, (b + 0.5) / k), a fastest. Other counts are
// refused by isValidSampleCount().
bool isValidSampleCount(int spp);
std::vector<glm::dvec2> samplePattern(int spp);

// The limits every renderer shares, stated once. The largest image side: 32768 keeps a
// colour image (three floats a pixel) addressable and a full-size render finite in time.
inline constexpr int kMaxViewportSide = 32768;
// Throw InputError naming --size / --spp, with the fix, when a viewport or a sample count is
// outside them.
void validateViewport(const Viewport& viewport);
void validateSampleCount(int spp);

inline int fileRowFromGlRow(int glRow, int height) {
  return height - 1 - glRow;
}

}  // namespace shadelab
