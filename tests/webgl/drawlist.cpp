#include "tests/webgl/drawlist.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "src/analysis/generate/gltf_writer.h"
#include "src/core/shading/shading_context.h"

namespace shadelab::webgl {

namespace {

using nlohmann::json;

// Little-endian bytes of 32-bit values, whatever the host's order.
void appendBits(std::vector<std::uint8_t>& out, std::uint32_t bits) {
  for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t((bits >> (8 * k)) & 0xffu));
}

std::string floatsBase64(const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (float f : values) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, 4);
    appendBits(bytes, bits);
  }
  return generate::base64Encode(bytes);
}

std::string uintsBase64(const std::vector<std::uint32_t>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (std::uint32_t v : values) appendBits(bytes, v);
  return generate::base64Encode(bytes);
}

// Numbers as the float an application passes to GL (written as that float's exact double).
json f32(double v) {
  return double(float(v));
}
json f32(const glm::dvec3& v) {
  return json::array({f32(v.x), f32(v.y), f32(v.z)});
}
json f32(const glm::dvec4& v) {
  return json::array({f32(v.x), f32(v.y), f32(v.z), f32(v.w)});
}
json columnMajor(const glm::mat4& m) {
  json out = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(double(m[c][r]));
  return out;
}

json lightJson(const Light& l) {
  const char* type = l.type == LightType::Directional ? "directional"
                     : l.type == LightType::Spot      ? "spot"
                                                      : "point";
  return {{"name", l.name},
          {"type", type},
          {"position", f32(l.positionEye)},
          {"spotDirection", f32(l.spotDirectionEye)},
          {"ambient", f32(l.ambient)},
          {"diffuse", f32(l.diffuse)},
          {"specular", f32(l.specular)},
          {"attenuation", f32(l.attenuation)},
          {"spotExponent", f32(l.spotExponent)},
          {"spotCutoff", f32(l.spotCutoffDegrees)}};
}

json faceJson(const MaterialFace& f) {
  return {{"ambient", f32(f.ambient)},
          {"diffuse", f32(f.diffuse)},
          {"specular", f32(f.specular)},
          {"emission", f32(f.emission)},
          {"shininess", f32(f.shininess)}};
}

const char* colorMaterialName(const SceneState& state, const Mesh& mesh, Face face) {
  ColorMaterialMode mode{};
  return colorMaterialApplies(state, mesh, face, &mode) ? colorMaterialModeName(mode) : "none";
}

json stateJson(const SceneState& st) {
  const Fog& fog = st.fog;
  return {{"lighting", st.lighting},
          {"lightModelAmbient", f32(st.lightModelAmbient)},
          {"localViewer", st.localViewer},
          {"twoSide", st.twoSide},
          {"specular", st.specular == SpecularModel::Phong ? "phong" : "blinn"},
          {"normalize", st.normalize},
          {"fog",
           {{"mode", fogModeName(fog.mode)},
            {"distance", fog.distance == FogDistance::Radial ? "radial" : "eye_plane"},
            {"color", f32(fog.color)},
            {"start", f32(fog.start)},
            {"end", f32(fog.end)},
            {"density", f32(fog.density)},
            {"near", f32(fog.nearDistance)},
            {"far", f32(fog.farDistance)},
            {"nearScale", f32(fog.nearScale)},
            {"farScale", f32(fog.farScale)}}},
          {"background", f32(st.background)}};
}

json meshJson(const Scene& scene, const Mesh& mesh, const glm::mat4& eyeFromWorld) {
  const Material& mat = materialOf(scene, mesh);
  const glm::dmat4 modelFromEye = glm::inverse(mesh.eyeFromModel);
  const glm::dmat3 normalModelFromEye = glm::inverse(mesh.normalEyeFromModel);
  const glm::dmat4 worldFromModel = scene.camera.worldFromEye * mesh.eyeFromModel;
  // The application's float matrices, multiplied in float.
  const glm::mat4 worldFromModelF(worldFromModel);
  const glm::mat4 modelview = eyeFromWorld * worldFromModelF;

  std::vector<float> positions, normals, colors;
  std::vector<std::uint32_t> indices;
  auto vertex = [&](std::uint32_t v, const glm::dvec3& nEye) {
    const glm::dvec3 p = glm::dvec3(modelFromEye * glm::dvec4(mesh.positionsEye[v], 1.0));
    const glm::dvec3 n = normalModelFromEye * nEye;
    positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
    normals.insert(normals.end(), {float(n.x), float(n.y), float(n.z)});
    if (mesh.hasVertexColors()) {
      const glm::dvec4& c = mesh.colors[v];
      colors.insert(colors.end(), {float(c.x), float(c.y), float(c.z), float(c.w)});
    }
  };
  // Corner k (0..2) of triangle t in drawing order: the provoking corner last.
  auto corner = [&](const Triangle& tri, int k) { return int((tri.provoking + 1 + std::uint32_t(k)) % 3); };
  const bool indexed = mesh.hasVertexNormals();
  if (indexed) {
    for (std::uint32_t v = 0; v < mesh.positionsEye.size(); ++v) vertex(v, mesh.normalsEye[v]);
    for (const Triangle& tri : mesh.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(tri.v[corner(tri, k)]);
  } else {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int c = corner(mesh.triangles[t], k);
        vertex(mesh.triangles[t].v[c], mesh.cornerNormalEye(t, c));
      }
  }

  json out = {{"name", mesh.name},
              {"worldFromModel", columnMajor(worldFromModelF)},
              {"modelview", columnMajor(modelview)},
              {"doubleSided", mat.doubleSided},
              {"material", mat.name},
              {"front", faceJson(mat.front)},
              {"back", faceJson(mat.back)},
              {"colorMaterial",
               {{"front", colorMaterialName(scene.state, mesh, Face::Front)},
                {"back", colorMaterialName(scene.state, mesh, Face::Back)}}},
              {"normals_from", indexed ? "vertex" : "facet"},
              {"triangleCount", mesh.triangles.size()},
              {"vertexCount", positions.size() / 3},
              {"positions", floatsBase64(positions)},
              {"normals", floatsBase64(normals)}};
  if (mesh.hasVertexColors())
    out["colors"] = floatsBase64(colors);
  else
    out["currentColor"] = f32(mat.front.diffuse);  // glColor: what lighting off shows
  if (indexed) out["indices"] = uintsBase64(indices);
  return out;
}

}  // namespace

json drawList(const Scene& scene, const Viewport& viewport, const std::string& source) {
  const glm::mat4 eyeFromWorld(glm::inverse(scene.camera.worldFromEye));
  json lights = json::array();
  for (const Light& l : scene.lights) lights.push_back(lightJson(l));
  for (const AreaLight& a : scene.areaLights)
    for (const Light& l : a.emulation()) lights.push_back(lightJson(l));
  json meshes = json::array();
  for (const Mesh& m : scene.meshes) meshes.push_back(meshJson(scene, m, eyeFromWorld));
  return {{"format", kDrawListFormat},
          {"version", kDrawListVersion},
          {"source", source},
          {"width", viewport.width},
          {"height", viewport.height},
          {"clipFromEye", columnMajor(glm::mat4(scene.camera.clipFromEye(viewport)))},
          {"eyeFromWorld", columnMajor(eyeFromWorld)},
          {"state", stateJson(scene.state)},
          {"lights", lights},
          {"meshes", meshes}};
}

}  // namespace shadelab::webgl
