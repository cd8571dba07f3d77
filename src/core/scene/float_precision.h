// The float32 vertex pipeline's error bound (src/core/camera/float_pipeline.h) for every vertex
// and light of a scene, as an application would draw it: each mesh's vertices in model space
// (the inverse of Mesh::eyeFromModel applied to the eye-space positions), GL_MODELVIEW the
// view matrix (the inverse of Camera::worldFromEye) times the node's worldFromModel, lights
// specified in world space under the view matrix.
//
// verify's envelope widens each vertex's displacement radius, and what depends on eye-space
// positions, by these bounds; the lint warns when they exceed GL's coarsest snapping step.
//
// What this does not do: know how a particular application really forms its matrices (it bounds
// every order of the float products), or bound anything in double precision.
#pragma once

#include <vector>

#include "src/core/camera/float_pipeline.h"
#include "src/core/scene/scene.h"

namespace shadelab {

struct ScenePrecision {
  // Per mesh, per vertex (Mesh::positionsEye order).
  std::vector<std::vector<FloatVertexError>> vertices;
  // Per punctual light, then per emulation light of each area light: the eye-space position
  // error (0 for directional lights, whose direction's error is relative, ~u).
  std::vector<double> lightEyeUnits;
  double maxWindowPx = 0;  // over the vertices in front of the eye
  double maxEyeUnits = 0;
  double maxLightEyeUnits = 0;
  // The vertex with the largest window error: its mesh and index, and its distance from the
  // world origin and from the eye (for messages).
  int worstMesh = -1;
  std::size_t worstVertex = 0;
  double worstWorldDistance = 0, worstEyeDistance = 0;
};

// perVertex false: only the maxima and the worst vertex (ScenePrecision::vertices empty).
ScenePrecision floatPrecisionOf(const Scene& scene, const Viewport& viewport, bool perVertex = true);

// Past this window error (pixels, GL's coarsest snapping step: 4 subpixel bits) the lint warns
// and verify calls its envelope wide.
inline constexpr double kFloatErrorWarningPx = 0.0625;

}  // namespace shadelab
