// The feature mask: which terms of the fixed-function model any part of a scene uses.
//
// The loader computes it (updateFeatureMask in scene.h); the lighting model is compiled in a
// few specialisations keyed by the bits that cost work per evaluation (lighting_model.h), so a
// diffuse-only directional scene does no attenuation, spot, specular or fog work.
#pragma once

#include <cstdint>
#include <string>

namespace shadelab {

enum Feature : std::uint32_t {
  kFeatureNone = 0,
  kFeatureSpecular = 1u << 0,       // some material and light both have non-zero specular
  kFeatureAttenuation = 1u << 1,    // some positional light has attenuation != (1, 0, 0)
  kFeatureSpot = 1u << 2,           // some light has spotCutoff != 180
  kFeatureLocalViewer = 1u << 3,    // lightModel.localViewer
  kFeaturePositional = 1u << 4,     // some light is point or spot (needs VP per point)
  kFeatureFog = 1u << 5,            // fog of any mode
  kFeatureTwoSide = 1u << 6,        // lightModel.twoSide
  kFeatureColorMaterial = 1u << 7,  // colorMaterial, or the plain-glTF vertex colour rule
  kFeatureAreaLights = 1u << 8,     // SHADELAB areaLight nodes
  kFeatureEmission = 1u << 9,       // some material has non-zero emission
  kFeatureVertexColor = 1u << 10,   // some primitive has COLOR_0
  kFeatureLighting = 1u << 11,      // lighting on (off: vertex colours only)
  kFeaturePhongSpecular = 1u << 12, // specular model "phong" rather than "blinn"
  kFeatureExactSurfaces = 1u << 13, // some node declares an exact surface
  kFeaturePolygons = 1u << 14,      // some primitive has the polygons extension
  kFeatureUnnormalized = 1u << 15,  // normalize: false
};

struct FeatureMask {
  std::uint32_t bits = kFeatureNone;
  bool has(Feature f) const { return (bits & f) != 0; }
  void set(Feature f) { bits |= f; }
  // "specular attenuation spot ..." for inspect and reports.
  std::string describe() const;
};

}  // namespace shadelab
