// Area lights for the ground truth: the exact area average of the point-light term over the
// rectangle (docs/SCENE_FORMAT.md §4.1), integrated adaptively to an absolute tolerance.
//
// The integrand at rectangle point (s, t) in [0, 1]^2 is gl::evaluateLight for a point light
// at AreaLight::pointEye(s, t), with the area light's colours, attenuation and spot, spot
// direction normalEye. Since the parametrisation is uniform, the area average is the integral
// over the unit square.
//
// Scheme: global adaptive cubature. Every cell is estimated twice, with the tensor 3-point
// Gauss-Legendre rule on the cell (Q1) and on its four quarters (Q2); |Q2 - Q1| (the largest
// colour component of the whole contribution) is the cell's error estimate. The cell with the
// largest estimate is split until the sum of estimates is <= tolerance, or the evaluation cap
// is reached (then `converged` is false and the caller reports it). The quarters of a split
// cell already have their Q1 (their parent's Q2 pieces), so each split costs 4 x 36 points.
//
// What this does not do: importance sampling or Monte Carlo; shadows unless the caller passes
// a visibility test (each integration point then sees the light or not).
#pragma once

#include <cstdint>
#include <vector>

#include "src/core/scene/scene.h"
#include "src/core/shading/lighting_model.h"

namespace shadelab::tracer {

// The tolerance below which an integration cannot finish in reasonable time (or is lost in
// rounding); render() refuses smaller tolerances up front.
inline constexpr double kMinAreaTolerance = 1e-7;
// Integrand evaluations one area light may spend on one sample before giving up (a few ms).
// Smooth integrands converge in a few hundred; a jump across the rectangle (a spot cone edge,
// or the specular gate at n.L = 0 with low shininess) converges only linearly in the cell
// size and may reach the cap: such samples keep the best estimate and are counted in the
// render summary, never silently passed off as converged.
inline constexpr std::int64_t kMaxAreaEvaluations = std::int64_t(1) << 16;

template <typename T>
struct AreaLightSetup {
  const AreaLight* light = nullptr;
  gl::LightParams<T> base;  // a positional light; positionEye set per integration point
};

template <typename T>
AreaLightSetup<T> makeAreaLightSetup(const AreaLight& light);

// The integrated (area-averaged) terms, each already weighted by att * spot.
struct AreaIntegral {
  glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
  double errorEstimate = 0.0;
  std::int64_t evaluations = 0;
  bool converged = true;
  glm::dvec3 contribution() const { return ambient + diffuse + specular; }
};

// Visibility of the point pLightEye from the shaded point; nullptr: always visible.
struct Visibility {
  bool (*visible)(void* context, const glm::dvec3& pLightEye) = nullptr;
  void* context = nullptr;
};

struct AreaScratch;  // per-thread work space, reused between samples
struct AreaScratchDeleter {
  void operator()(AreaScratch*) const;
};
AreaScratch* newAreaScratch();

template <typename T>
AreaIntegral integrateAreaLight(const AreaLightSetup<T>& setup, const gl::MaterialParams<T>& m,
                                const gl::LightingParams<T>& params, const Vec3<T>& pEye, const Vec3<T>& nEye,
                                const Vec3<T>& vEye, double tolerance, std::int64_t maxEvaluations,
                                const Visibility& visibility, AreaScratch& scratch);

}  // namespace shadelab::tracer
