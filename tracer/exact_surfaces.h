// Ray intersection with the exact surfaces of docs/SCENE_FORMAT.md §2.2, in double precision.
//
// Each intersector takes a ray o + t d in the surface's own frame (model space for sphere,
// cylinder and torus; eye space for a bilinear patch, whose corners the scene gives in eye
// space) and returns every root with t in [tMin, tMax], nearest first, with the outward
// (un-normalised) normal at each. The parameter t is the caller's: d need not be unit, so a ray
// carried into model space by an affine map keeps the eye ray's t.
//
// Robustness: every solve is re-centred on the point of the ray nearest the surface (or on a
// patch corner), so a small surface far from the origin is solved as accurately as one at the
// origin. The torus quartic is solved by recursive root isolation on its derivatives (each
// monotonic piece bracketed and bisected), then polished with Newton on the unexpanded implicit.
//
// What this does not do: culling, transforms, or Embree; see embree_scene.h for the glue.
#pragma once

#include <glm/glm.hpp>

#include "src/core/scene/scene.h"

namespace shadelab::tracer {

struct RayD {
  glm::dvec3 origin;
  glm::dvec3 direction;  // not necessarily unit
  glm::dvec3 at(double t) const { return origin + t * direction; }
};

struct SurfaceRoot {
  double t = 0.0;
  glm::dvec3 normal{0.0};   // outward, un-normalised, in the ray's frame
  double u = 0.0, v = 0.0;  // bilinear patch parameters (0 for the other surfaces)
};

// At most four roots (the torus); fewer for the others. Returns how many were written.
constexpr int kMaxSurfaceRoots = 4;

int intersectSphere(const glm::dvec3& center, double radius, const RayD& ray, double tMin, double tMax,
                    SurfaceRoot roots[kMaxSurfaceRoots]);

// Open cylinder: the lateral surface from center - axis h/2 to center + axis h/2 (axis unit).
int intersectCylinder(const glm::dvec3& center, const glm::dvec3& axis, double radius, double height,
                      const RayD& ray, double tMin, double tMax, SurfaceRoot roots[kMaxSurfaceRoots]);

// Torus around `axis` (unit) through `center`, major radius R, minor radius r.
int intersectTorus(const glm::dvec3& center, const glm::dvec3& axis, double majorRadius, double minorRadius,
                   const RayD& ray, double tMin, double tMax, SurfaceRoot roots[kMaxSurfaceRoots]);

// The bilinear patch P(u, v) = (1-u)(1-v) p00 + u(1-v) p10 + u v p11 + (1-u) v p01 with
// (u, v) in [0, 1]^2. For a quad (q0, q1, q2, q3) in counter-clockwise order pass
// p00 = q0, p10 = q1, p11 = q2, p01 = q3: the normal dP/du x dP/dv is then the front side.
int intersectBilinear(const glm::dvec3& p00, const glm::dvec3& p10, const glm::dvec3& p11,
                      const glm::dvec3& p01, const RayD& ray, double tMin, double tMax,
                      SurfaceRoot roots[kMaxSurfaceRoots]);

// Model-space axis-aligned bounds of a sphere, cylinder or torus surface.
void surfaceBoundsModel(const Surface& surface, glm::dvec3* lo, glm::dvec3* hi);

// The real roots of the polynomial sum c[i] x^i (degree n <= 4, c[n] != 0 not required) in
// [lo, hi], ascending. Exposed for tests. Returns how many were written (at most n).
int polynomialRootsInInterval(const double* c, int n, double lo, double hi, double* roots);

}  // namespace shadelab::tracer
