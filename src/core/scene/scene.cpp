#include "src/core/scene/scene.h"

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

void Mesh::computeFacetNormals() {
  facetNormalsEye.clear();
  facetNormalsEye.reserve(triangles.size());
  for (const Triangle& t : triangles) {
    const glm::dvec3& a = positionsEye[t.v[0]];
    const glm::dvec3& b = positionsEye[t.v[1]];
    const glm::dvec3& c = positionsEye[t.v[2]];
    facetNormalsEye.push_back(normalizeOrZero(glm::cross(b - a, c - a)));
  }
}

std::optional<std::array<std::uint32_t, 4>> quadOfTrianglePair(const Triangle& first,
                                                               const Triangle& second) {
  const auto& A = first.v;
  const auto& B = second.v;
  // The rotation (a, b, c) of the first triangle whose closing edge c -> a the second runs
  // as a -> c; the second's remaining vertex is d.
  for (int r = 0; r < 3; ++r) {
    const std::uint32_t a = A[r], b = A[(r + 1) % 3], c = A[(r + 2) % 3];
    for (int s = 0; s < 3; ++s)
      if (B[s] == a && B[(s + 1) % 3] == c) return std::array<std::uint32_t, 4>{a, b, c, B[(s + 2) % 3]};
  }
  return std::nullopt;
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

const char* faceName(Face f) {
  switch (f) {
    case Face::Front: return "front";
    case Face::Back: return "back";
    case Face::FrontAndBack: return "front_and_back";
  }
  return "front_and_back";
}

const char* colorMaterialModeName(ColorMaterialMode m) {
  switch (m) {
    case ColorMaterialMode::Ambient: return "ambient";
    case ColorMaterialMode::Diffuse: return "diffuse";
    case ColorMaterialMode::Specular: return "specular";
    case ColorMaterialMode::Emission: return "emission";
    case ColorMaterialMode::AmbientAndDiffuse: return "ambient_and_diffuse";
  }
  return "ambient_and_diffuse";
}

const char* fogModeName(FogMode m) {
  switch (m) {
    case FogMode::None: return "none";
    case FogMode::Linear: return "linear";
    case FogMode::Exp: return "exp";
    case FogMode::Exp2: return "exp2";
    case FogMode::DepthCue: return "depthcue";
  }
  return "none";
}

const char* lightTypeName(LightType t) {
  switch (t) {
    case LightType::Directional: return "directional";
    case LightType::Point: return "point";
    case LightType::Spot: return "spot";
  }
  return "point";
}

}  // namespace shadelab
