#include "shading/features.h"

namespace shadelab {

std::string FeatureMask::describe() const {
  static const struct {
    Feature f;
    const char* name;
  } kNames[] = {
      {kFeatureLighting, "lighting"},         {kFeatureSpecular, "specular"},
      {kFeaturePhongSpecular, "phong-specular"}, {kFeaturePositional, "positional"},
      {kFeatureAttenuation, "attenuation"},   {kFeatureSpot, "spot"},
      {kFeatureLocalViewer, "local-viewer"},  {kFeatureTwoSide, "two-side"},
      {kFeatureColorMaterial, "color-material"}, {kFeatureVertexColor, "vertex-color"},
      {kFeatureEmission, "emission"},         {kFeatureFog, "fog"},
      {kFeatureAreaLights, "area-lights"},    {kFeatureExactSurfaces, "exact-surfaces"},
      {kFeaturePolygons, "polygons"},         {kFeatureUnnormalized, "unnormalized"},
  };
  std::string s;
  for (const auto& n : kNames)
    if (has(n.f)) s += (s.empty() ? "" : " ") + std::string(n.name);
  return s.empty() ? "none" : s;
}

}  // namespace shadelab
