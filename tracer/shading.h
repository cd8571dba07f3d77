// From an Embree hit to a colour: the hit re-solved in double, the normal, facing, material,
// then the shared lighting model (shading/lighting_model.h via shading/shading_context.h) and
// fog. No lighting formula lives here: per-light terms come from gl::evaluateLight, the
// punctual sum from gl::evaluateUnclamped, area lights from area_light.h; without area lights
// the punctual sum is the prepared model (shading/prepared_lighting.h: the same sum with the
// per-light and per-material constants computed once per render, and integer exponents in
// [1, 128] by squaring, within 1.5e-14 relative of std::pow), evaluated per hit
// (shadeSample) or per batch of hits sharing a material (shadeSamples -> shade_batch.h, the
// same bits lane by lane).
//
// Order of operations at a visible hit (GL 2.1 §2.14.1 and §3.10): facing from the geometric
// normal against the ray (front = CCW), then shadeSurfacePoint
// (src/core/shading/surface_shading.h, the sequence the rasterizer uses too): lighting off ->
// face -> normal -> material (colour material from the barycentric vertex colour) -> shade ->
// clamp -> fog from the exact eye-space point. The tracer's own part is the lit colour:
// unclamped = punctual terms (shadowed lights darkened) + integrated area lights.
//
// What this does not do: tracing primary rays (primary_rays.h, primary_hits.h) or building
// geometry.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "src/core/shading/prepared_lighting.h"
#include "src/core/shading/surface_shading.h"
#include "tracer/area_light.h"
#include "tracer/embree_scene.h"
#include "tracer/tracer.h"

namespace shadelab::tracer {

// A visible hit, resolved in double.
struct SurfaceSample {
  const GeomInfo* geom = nullptr;
  unsigned geomID = 0, primID = 0;
  double t = 0.0;  // ray parameter = eye-plane depth for primary rays
  glm::dvec3 pEye{0.0};
  glm::dvec3 nEye{0.0};             // unit shading normal of the front side (zero if degenerate)
  bool front = true;                // the ray sees the front (CCW) side
  glm::dvec4 vertexColor{1.0};      // barycentric vertex colour (triangles with COLOR_0)
  std::int64_t sceneTriangle = -1;  // primid AOV
  glm::dvec3 barycentric{0.0};      // triangles: weights of v0, v1, v2; patches: (u, v, 0)
};

// False when the ray hit nothing.
bool resolveHit(const EmbreeScene& es, const RTCRayHit& rayhit, const RayRecord& record, SurfaceSample* out);

template <typename T>
struct ShadingSetup {
  const Scene* scene = nullptr;
  const EmbreeScene* embree = nullptr;
  // The scene's punctual lights only (area lights are integrated), its specialised model
  // (selectShade of featuresOf(scene), derived here at setup), materials and fog.
  SurfaceShader<T> shader;
  std::vector<AreaLightSetup<T>> areas;
  double areaTolerance = 1e-4;
  bool shadows = false;
  // The punctual model prepared once (prepared_lighting.h, integer exponents by squaring) and
  // each geometry's two faces under it, by geomID; perVertex: colour material applies, so the
  // material is prepared per sample instead.
  gl::PreparedLighting<T> prepared;
  struct GeomMaterials {
    bool perVertex = false;
    gl::PreparedMaterial<T> front, back;
  };
  std::vector<GeomMaterials> materials;
};

template <typename T>
ShadingSetup<T> makeShadingSetup(const Scene& scene, const EmbreeScene& es, const TraceOptions& o);

// Everything that went into one sample's colour, for `inspect`.
struct ShadeLog {
  bool lighting = true;
  Face face = Face::Front;
  glm::dvec3 normalUsed{0.0};
  gl::MaterialParams<double> material;
  std::vector<gl::LightTerms<double>> lights;  // per punctual light
  std::vector<bool> lightVisible;              // with --shadows
  std::vector<AreaIntegral> areas;
  glm::dvec3 unclamped{0.0}, clamped{0.0};
  double fogDistance = 0.0, fogFactor = 1.0;
  glm::dvec3 color{0.0};
};

// Per-thread scratch: reused between samples, never shared.
template <typename T>
struct ShadingScratch {
  gl::LightingParams<T> params;  // punctual lights with shadowed ones darkened
  std::unique_ptr<AreaScratch, AreaScratchDeleter> area{newAreaScratch()};
  RayRecord shadowRecord;
  gl::PreparedMaterial<T> material;   // colour material: the sample's own
  std::vector<std::uint8_t> visible;  // with shadows: per punctual light
  // shadeSamples' batch (shade_batch.h): points, normals and colours by component, and each
  // batched hit's index and material.
  std::vector<double> batch[9];
  std::vector<std::size_t> batchIndex;
  std::vector<const gl::PreparedMaterial<T>*> batchMaterial;
  std::int64_t shadowRays = 0;
  std::int64_t unconvergedAreaSamples = 0;
};

struct ShadeResult {
  glm::dvec3 color{0.0};
  glm::dvec3 normalUsed{0.0};  // after two-sided negation: the normal the model saw
};

template <typename T>
ShadeResult shadeSample(const ShadingSetup<T>& setup, const SurfaceSample& hit, ShadingScratch<T>& scratch,
                        ShadeLog* log = nullptr);

// shadeSample for every i < count with isHit[i] != 0, into results[i] (others untouched):
// bit-identical to calling shadeSample per hit, but hits sharing a material are shaded as one
// batch (shade_batch.h) where the scene allows (double precision, no shadows, no area lights,
// lighting on, no colour material).
template <typename T>
void shadeSamples(const ShadingSetup<T>& setup, const SurfaceSample* hits, const std::uint8_t* isHit,
                  std::size_t count, ShadingScratch<T>& scratch, ShadeResult* results);

// A shadow ray from pEye along `direction` for t in [tMin, tMax]: true when blocked.
bool occluded(const EmbreeScene& es, RayRecord& record, const glm::dvec3& pEye, const glm::dvec3& direction,
              double tMin, double tMax);

}  // namespace shadelab::tracer
