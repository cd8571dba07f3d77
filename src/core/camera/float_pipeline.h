// How far a float32 GL vertex pipeline may move a vertex: a forward error bound, from the
// operands' magnitudes, of the window position an implementation computes in IEEE single
// precision (unit roundoff u = 2^-24) from a model-space position.
//
// GL 2.1 §2.1.1 asks only that floating-point results be accurate to "about 1 part in 10^5";
// every implementation this project knows (Mesa's llvmpipe and softpipe, SwiftShader, GPUs'
// vertex shaders) computes in float32, which is what is bounded here. The pipeline modelled,
// as an application drives GL:
//   modelview  MV = eyeFromWorld * worldFromModel, formed in float (glLoadMatrix + glMultMatrix,
//              or a shader's two matrices: the bound covers either order)
//   eye        pEye = MV pModel                         (§2.11)
//   clip       pClip = clipFromEye pEye
//   divide     pNdc = pClip.xyz / pClip.w               (§2.11)
//   viewport   x_w = (x_ndc + 1) W / 2, y_w likewise, z_w = (z_ndc + 1) / 2   (§2.11.1)
// Each float dot product of n terms errs by at most gamma_n = n u / (1 - n u) times the sum of
// the terms' magnitudes (Higham 2002, §3.1), so a product of matrices that cancel (an object
// 3700 units from the origin seen from 0.3 units away) errs by u times the *operands'*
// magnitudes, not the result's: that is the error that matters far from the origin.
//
// What this does not do: bound double-precision pipelines (shadelab's own renderers, which do
// not err measurably), or the error of the lighting arithmetic (verify's +-1 step absorbs it).
#pragma once

#include <glm/glm.hpp>

#include "src/core/camera/camera.h"

namespace shadelab {

inline constexpr double kFloatUnitRoundoff = 0x1p-24;

// gamma_n of Higham 2002 (§3.1) for float32.
inline double floatGamma(int n) {
  return n * kFloatUnitRoundoff / (1.0 - n * kFloatUnitRoundoff);
}

struct FloatVertexError {
  double eyeUnits = 0;  // |error of pEye|, eye-space units
  double windowPx = 0;  // |error of (x_w, y_w)|, pixels
  double depth = 0;     // |error of z_w|
};

// The bound for a vertex at pModel drawn with these transforms into `viewport`. A vertex on or
// behind the eye plane (w_clip <= 0, which clipping removes) gets an infinite window error.
FloatVertexError floatVertexError(const glm::dmat4& eyeFromWorld, const glm::dmat4& worldFromModel,
                                  const glm::dvec3& pModel, const glm::dmat4& clipFromEye,
                                  const Viewport& viewport);

// The bound on a light's eye-space position (eye-space units) when the application specifies
// it in world space under the view matrix (glLightfv with GL_MODELVIEW = eyeFromWorld).
double floatLightError(const glm::dmat4& eyeFromWorld, const glm::dvec4& positionWorld);

}  // namespace shadelab
