// GL-limit and mesh-hygiene findings on a loaded scene: what a GL 2.1 implementation need not
// draw as the file says, and what makes interpolated shading meaningless or depth-fighting. The
// loader appends them to Scene::warnings, so `inspect`, `render` and `verify` print them; none
// stops a render (shadelab's own renderers draw all of it).
//
// Each finding is one line: "<file>: <JSON path of one example>: <what>, <count>; <what to do>".
// The checks:
//   - lights: more than MAX_LIGHTS = 8, the least GL 2.1 allows an implementation (§2.14.1, §6.2); an
//     area light counts as its m x n emulation lights (docs/SCENE_FORMAT.md §4.1), which is how
//     a local-model renderer draws it;
//   - normals: zero-length vertex normals (the model has no direction to light; non-finite
//     ones are refused by the loader);
//   - triangles: degenerate ones (zero area: GL draws no fragment, §3.5.1, so their vertex
//     values reach no pixel) and duplicates (the same three vertices, in either winding: they
//     fight in the depth buffer); and unreferenced vertices;
//   - depth precision: with a perspective camera, the window depth of a point at eye distance z
//     is about 1 - n/z, so a 24-bit depth buffer (the common case; GL requires none in
//     particular) resolves depth near the farthest geometry d in steps of about d^2 / (n 2^24):
//     log2(d / n) of its bits are spent before it. Reported when more than 10 bits are lost;
//   - float32 vertex arithmetic: far from the origin, a float32 GL pipeline's modelview
//     product errs by u times the operands' magnitudes (float_precision.h), which can move
//     vertices by more than GL's coarsest snapping step (1/16 pixel) at the viewport's size.
//     Reported with the largest bound and where it is.
//
// What it does not do: change the scene, check anything the loader already refuses, or guess
// intent (a degenerate triangle in a strip is usually a deliberate restart; it is still
// reported, counted).
#pragma once

#include <string>
#include <vector>

#include "src/core/scene/scene.h"

namespace shadelab {

inline constexpr int kGlMaxLights = 8;        // GL 2.1 minimum of MAX_LIGHTS
inline constexpr int kAssumedDepthBits = 24;  // the depth buffer the precision finding assumes
inline constexpr double kDepthBitsLostWarning = 10.0;

// log2(d / near): the bits of the depth buffer a perspective camera spends before eye distance
// d (0 for orthographic cameras, whose window depth is linear in eye depth).
double depthBitsLost(const Camera& camera, double eyeDistance);

// The findings, one warning line each, in a fixed order (lights, normals, triangles, vertices,
// depth, float precision). `file` prefixes every line; `viewport` is the image size the
// pixel figures are for.
std::vector<std::string> lintScene(const Scene& scene, const std::string& file,
                                   const Viewport& viewport = {});

}  // namespace shadelab
