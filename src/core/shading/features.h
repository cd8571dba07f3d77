// The feature mask: which terms of the fixed-function model any part of a scene uses.
//
// featuresOf(scene) derives it from the scene's content each time a renderer is set up: it is
// never stored with the scene, so it cannot go stale when a caller edits one. The lighting model
// is compiled in a few specialisations keyed by the bits that cost work per evaluation
// (gl::ModelBit in lighting_model.h, the same values as here), so a diffuse-only directional
// scene does no attenuation, spot, specular or fog work.
#pragma once

#include <cstdint>
#include <string>

#include "src/core/shading/lighting_model.h"

namespace shadelab {

struct Scene;

enum Feature : std::uint32_t {
  kFeatureNone = 0,
  kFeatureSpecular = gl::kModelSpecular,            // some material and light both have non-zero specular
  kFeatureAttenuation = gl::kModelAttenuation,      // some positional light has attenuation != (1, 0, 0)
  kFeatureSpot = gl::kModelSpot,                    // some light has spotCutoff != 180
  kFeatureLocalViewer = gl::kModelLocalViewer,      // lightModel.localViewer
  kFeaturePositional = gl::kModelPositional,        // some light is point or spot (needs VP per point)
  kFeatureFog = 1u << 5,                            // fog of any mode
  kFeatureTwoSide = 1u << 6,                        // lightModel.twoSide
  kFeatureColorMaterial = 1u << 7,                  // colorMaterial, or the plain-glTF vertex colour rule
  kFeatureAreaLights = 1u << 8,                     // SHADELAB areaLight nodes
  kFeatureEmission = 1u << 9,                       // some material has non-zero emission
  kFeatureVertexColor = 1u << 10,                   // some primitive has COLOR_0
  kFeatureLighting = 1u << 11,                      // lighting on (off: vertex colours only)
  kFeaturePhongSpecular = gl::kModelPhongSpecular,  // specular model "phong" rather than "blinn"
  kFeatureExactSurfaces = 1u << 13,                 // some node declares an exact surface
  kFeaturePolygons = 1u << 14,                      // some primitive has the polygons extension
  kFeatureUnnormalized = 1u << 15,                  // normalize: false
};

struct FeatureMask {
  std::uint32_t bits = kFeatureNone;
  bool has(Feature f) const { return (bits & f) != 0; }
  void set(Feature f) { bits |= f; }
  // "specular attenuation spot ..." for inspect and reports.
  std::string describe() const;
};

// Which terms any part of `scene` uses, computed from its content now.
FeatureMask featuresOf(const Scene& scene);

}  // namespace shadelab
