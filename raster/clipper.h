// Clipping in homogeneous coordinates, before the perspective divide (GL 2.1 §2.12).
//
// A primitive is clipped as a polygon (Sutherland-Hodgman) against, in this order:
//   near   z_c + w_c >= 0       always (so every surviving vertex has w_c > 0 in perspective)
//   far    w_c - z_c >= 0       only when the camera has a far plane (no zfar: infinite far)
//   guard  g w_c -+ x_c >= 0, g w_c -+ y_c >= 0, with g chosen so that |x_w|, |y_w| stay below
//          SampleGrid::kMaxWindowCoordinate: x and y are not clipped at the viewport (spans are
//          clamped to it instead), only far outside it, so fixed-point snapping cannot overflow.
// Attributes are interpolated linearly in clip space, as GL does. A new vertex on an edge is
// computed from the edge's inside end towards its outside end whatever the traversal order, so
// two primitives sharing the edge get the bit-identical vertex (watertight after clipping).
// Triangles through w = 0 and entirely behind the eye are handled by the near plane alone.
//
// What this does not do: user clip planes, line and point clipping.
#pragma once

#include <vector>

#include "src/core/camera/camera.h"
#include "raster/vertex_stage.h"

namespace shadelab::raster {

struct ClipPlane {
  glm::dvec4 coefficients;  // inside when dot(coefficients, clip) >= 0
};

std::vector<ClipPlane> clipPlanes(const Camera& camera, const Viewport& viewport);

// Clips the convex polygon `polygon` (attributes 0..attributeCount) in place; returns false if
// nothing remains. `scratch` is reused storage.
bool clipPolygon(std::vector<ClipVertex>& polygon, const std::vector<ClipPlane>& planes, int attributeCount,
                 std::vector<ClipVertex>& scratch);

}  // namespace shadelab::raster
