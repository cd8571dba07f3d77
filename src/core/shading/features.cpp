#include "src/core/shading/features.h"

#include "src/core/scene/scene.h"

namespace shadelab {

std::string FeatureMask::describe() const {
  static const struct {
    Feature f;
    const char* name;
  } kNames[] = {
      {kFeatureLighting, "lighting"},
      {kFeatureSpecular, "specular"},
      {kFeaturePhongSpecular, "phong-specular"},
      {kFeaturePositional, "positional"},
      {kFeatureAttenuation, "attenuation"},
      {kFeatureSpot, "spot"},
      {kFeatureLocalViewer, "local-viewer"},
      {kFeatureTwoSide, "two-side"},
      {kFeatureColorMaterial, "color-material"},
      {kFeatureVertexColor, "vertex-color"},
      {kFeatureEmission, "emission"},
      {kFeatureFog, "fog"},
      {kFeatureAreaLights, "area-lights"},
      {kFeatureExactSurfaces, "exact-surfaces"},
      {kFeaturePolygons, "polygons"},
      {kFeatureUnnormalized, "unnormalized"},
  };
  std::string s;
  for (const auto& n : kNames)
    if (has(n.f)) s += (s.empty() ? "" : " ") + std::string(n.name);
  return s.empty() ? "none" : s;
}

namespace {
bool nonZero(const glm::dvec4& c) {
  return c.x != 0.0 || c.y != 0.0 || c.z != 0.0;
}
}  // namespace

FeatureMask featuresOf(const Scene& scene) {
  FeatureMask f;
  const SceneState& s = scene.state;
  if (s.lighting) f.set(kFeatureLighting);
  if (s.localViewer) f.set(kFeatureLocalViewer);
  if (s.twoSide) f.set(kFeatureTwoSide);
  if (s.specular == SpecularModel::Phong) f.set(kFeaturePhongSpecular);
  if (s.fog.mode != FogMode::None) f.set(kFeatureFog);
  if (!s.normalize) f.set(kFeatureUnnormalized);
  if (s.colorMaterial.enabled) f.set(kFeatureColorMaterial);
  if (!scene.areaLights.empty()) f.set(kFeatureAreaLights);

  bool anyLightSpecular = false;
  auto noteLight = [&](const Light& l) {
    if (l.isPositional()) f.set(kFeaturePositional);
    if (l.isPositional() && l.attenuation != glm::dvec3(1.0, 0.0, 0.0)) f.set(kFeatureAttenuation);
    if (l.hasSpot()) f.set(kFeatureSpot);
    if (nonZero(l.specular)) anyLightSpecular = true;
  };
  for (const Light& l : scene.lights) noteLight(l);
  for (const AreaLight& a : scene.areaLights) {
    Light l = a.pointLight;
    l.positionEye = glm::dvec4(a.centerEye, 1.0);
    noteLight(l);
  }

  bool anyMaterialSpecular = false;
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    if (m.hasVertexColors()) f.set(kFeatureVertexColor);
    if (m.vertexColorDrivesMaterial) f.set(kFeatureColorMaterial);
    if (m.surface) f.set(kFeatureExactSurfaces);
    if (!m.polygons.empty()) f.set(kFeaturePolygons);
    for (const MaterialFace* face : {&mat.front, &mat.back}) {
      if (nonZero(face->specular)) anyMaterialSpecular = true;
      if (nonZero(face->emission)) f.set(kFeatureEmission);
    }
    // Colour material may write the specular colour from vertex colours.
    if (s.colorMaterial.enabled && m.hasVertexColors() && s.colorMaterial.mode == ColorMaterialMode::Specular)
      anyMaterialSpecular = true;
    if (s.colorMaterial.enabled && m.hasVertexColors() && s.colorMaterial.mode == ColorMaterialMode::Emission)
      f.set(kFeatureEmission);
  }
  if (anyLightSpecular && anyMaterialSpecular) f.set(kFeatureSpecular);
  return f;
}

}  // namespace shadelab
