#include "scene/scene.h"

namespace shadelab {

std::vector<Light> AreaLight::emulation() const {
  std::vector<Light> lights;
  const double weight = 1.0 / double(emulationM * emulationN);
  for (int j = 0; j < emulationN; ++j)
    for (int i = 0; i < emulationM; ++i) {
      Light l = pointLight;
      l.name = name + "[" + std::to_string(i) + "," + std::to_string(j) + "]";
      l.type = l.hasSpot() ? LightType::Spot : LightType::Point;
      l.positionEye = glm::dvec4(pointEye((i + 0.5) / emulationM, (j + 0.5) / emulationN), 1.0);
      l.spotDirectionEye = normalEye;
      // Weighting the colours weights the whole term: att and spot multiply all of it.
      l.ambient = glm::dvec4(glm::dvec3(l.ambient) * weight, l.ambient.w);
      l.diffuse = glm::dvec4(glm::dvec3(l.diffuse) * weight, l.diffuse.w);
      l.specular = glm::dvec4(glm::dvec3(l.specular) * weight, l.specular.w);
      lights.push_back(l);
    }
  return lights;
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangles.size();
  return n;
}

std::size_t Scene::vertexCount() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.positionsEye.size();
  return n;
}

const Material& materialOf(const Scene& scene, const Mesh& mesh) {
  static const Material kGlDefault = [] {
    Material m;
    m.name = "(GL default)";
    return m;
  }();
  if (mesh.material < 0 || std::size_t(mesh.material) >= scene.materials.size()) return kGlDefault;
  return scene.materials[std::size_t(mesh.material)];
}

namespace {
bool nonZero(const glm::dvec4& c) { return c.x != 0.0 || c.y != 0.0 || c.z != 0.0; }
}  // namespace

void updateFeatureMask(Scene& scene) {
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
    if (s.colorMaterial.enabled && m.hasVertexColors() &&
        s.colorMaterial.mode == ColorMaterialMode::Specular)
      anyMaterialSpecular = true;
    if (s.colorMaterial.enabled && m.hasVertexColors() &&
        s.colorMaterial.mode == ColorMaterialMode::Emission)
      f.set(kFeatureEmission);
  }
  if (anyLightSpecular && anyMaterialSpecular) f.set(kFeatureSpecular);
  scene.features = f;
}

}  // namespace shadelab
