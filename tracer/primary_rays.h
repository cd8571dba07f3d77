// Ray generation for the ground truth: the primary ray of a window sample as a float Embree ray
// plus its exact double record (RayRecord), and the rays of one tile row, as pbrt-v4's
// camera-ray step of its pixel sample evaluation.
//
// Frames: window coordinates are GL's (x from the left, y from the bottom, pixel centres at
// +0.5); rays are in eye space, direction z = -1, so t is the eye-plane depth and GL's near and
// far planes are t bounds.
//
// What it does not do: trace or resolve hits (primary_hits.h), choose the sample positions
// (samplePattern, src/core/camera/camera.h).
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "src/core/camera/camera.h"
#include "tracer/embree_scene.h"

namespace shadelab::tracer {

// The primary ray through window point (xWindow, yWindow), with Embree id `id`.
void makePrimaryRay(const Camera& camera, const EyeRayGenerator& eyeRay, double xWindow, double yWindow,
                    unsigned id, RTCRayHit* rayhit, RayRecord* record);

// The rays of `pixels` pixels from window column x0 on GL row glRow, each with the samples of
// `pattern`, in pixel-then-pattern order: ray px * pattern.size() + s, which is also its id.
void makeRowRays(const Camera& camera, const EyeRayGenerator& eyeRay, const std::vector<glm::dvec2>& pattern,
                 int x0, int pixels, int glRow, RTCRayHit* rays, RayRecord* records);

}  // namespace shadelab::tracer
