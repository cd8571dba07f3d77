#include "tests/webgl/scene_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "src/analysis/generate/gltf_writer.h"
#include "src/core/shading/shading_context.h"

namespace shadelab::webgl {

namespace {

using generate::GltfWriter;
using generate::jsonArray;
using generate::kFixedFunctionExtension;
using generate::kLightsExtension;
using nlohmann::json;

json faceJson(const MaterialFace& f) {
  return {{"ambient", jsonArray(f.ambient)},
          {"diffuse", jsonArray(f.diffuse)},
          {"specular", jsonArray(f.specular)},
          {"emission", jsonArray(f.emission)},
          {"shininess", f.shininess}};
}

bool sameFace(const MaterialFace& a, const MaterialFace& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.emission == b.emission && a.shininess == b.shininess;
}

// A material that a plain glTF material (no extension, docs/SCENE_FORMAT.md §3) loads as.
bool plainExpressible(const Material& m) {
  const MaterialFace& f = m.front;
  return sameFace(m.front, m.back) && f.ambient == f.diffuse &&
         f.specular == glm::dvec4(0.0, 0.0, 0.0, 1.0) && f.shininess == 0.0 && f.emission.w == 1.0;
}

json quatJson(const glm::dquat& q) {
  return {q.x, q.y, q.z, q.w};
}

// The node rotation taking `from` (a unit axis of the node) to the unit vector `to`.
glm::dquat rotationTaking(const glm::dvec3& from, const glm::dvec3& to) {
  return glm::normalize(glm::dquat(from, glm::normalize(to)));
}

void addLight(GltfWriter& writer, const Light& l) {
  json ext = {{"ambient", jsonArray(l.ambient)},   {"diffuse", jsonArray(l.diffuse)},
              {"specular", jsonArray(l.specular)}, {"attenuation", jsonArray(l.attenuation)},
              {"spotExponent", l.spotExponent},    {"spotCutoff", l.spotCutoffDegrees}};
  json light = {{"name", l.name}, {"extensions", {{kFixedFunctionExtension, ext}}}};
  json node = {{"name", l.name}};
  if (l.isPositional()) {
    if (l.positionEye.w != 1.0)
      throw std::invalid_argument("light '" + l.name + "': a position with w other than 0 or 1");
    node["translation"] = jsonArray(glm::dvec3(l.positionEye));
    light["type"] = l.hasSpot() ? "spot" : "point";
    if (l.hasSpot()) {
      light["spot"] = json::object();
      node["rotation"] = quatJson(rotationTaking({0.0, 0.0, -1.0}, l.spotDirectionEye));
    }
  } else {
    light["type"] = "directional";
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(l.positionEye));
    // The file ties a directional light's spot direction to -(its direction): only that can go.
    if (l.hasSpot() && glm::length(l.spotDirectionEye + toLight) > 1e-12)
      throw std::invalid_argument("light '" + l.name + "': a directional spot not along -(its direction)");
    node["rotation"] = quatJson(rotationTaking({0.0, 0.0, 1.0}, toLight));
  }
  node["extensions"] = {{kLightsExtension, {{"light", writer.addLight(light)}}}};
  writer.addNode(node);
}

}  // namespace

json sceneAsGltf(const Scene& scene, const std::string& generator) {
  if (!scene.areaLights.empty()) throw std::invalid_argument("area lights are not written");
  if (scene.camera.isDefault) throw std::invalid_argument("a default camera is not written");
  if (scene.camera.worldFromEye != glm::dmat4(1.0))
    throw std::invalid_argument("the camera must be at the world origin (an eye-space scene)");
  GltfWriter writer(generator);

  // Colour material: the plain-glTF rule as plain materials, or as the scene's colorMaterial.
  std::vector<bool> plain(scene.materials.size(), false);
  bool ruleAsState = false;
  for (const Mesh& m : scene.meshes) {
    if (!m.vertexColorDrivesMaterial) continue;
    const std::size_t k = std::size_t(m.material);
    if (m.material >= 0 && plainExpressible(scene.materials[k]))
      plain[k] = true;
    else
      ruleAsState = true;
  }
  if (ruleAsState) {
    bool every = !scene.state.colorMaterial.enabled;
    for (const Mesh& m : scene.meshes) every = every && (m.vertexColorDrivesMaterial || !m.hasVertexColors());
    if (!every)
      throw std::invalid_argument(
          "the plain-glTF colour-material rule on some coloured meshes and not on others, with a material "
          "that is not a plain glTF one: no file expresses it");
    std::fill(plain.begin(), plain.end(), false);
  }

  std::vector<int> materialIndex(scene.materials.size(), -1);
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    const Material& m = scene.materials[k];
    json mat = {{"name", m.name}, {"doubleSided", m.doubleSided}};
    if (plain[k]) {
      mat["pbrMetallicRoughness"] = {{"baseColorFactor", jsonArray(m.front.diffuse)}};
      mat["emissiveFactor"] = jsonArray(glm::dvec3(m.front.emission));
    } else {
      mat["extensions"] = {
          {kFixedFunctionExtension, {{"front", faceJson(m.front)}, {"back", faceJson(m.back)}}}};
    }
    materialIndex[k] = writer.addMaterial(mat);
  }

  const Camera& cam = scene.camera;
  json camera;
  if (cam.projection == Camera::Projection::Perspective) {
    json p = {{"yfov", cam.yfovRadians}, {"znear", cam.znear}};
    if (cam.hasFarPlane()) p["zfar"] = cam.zfar;
    if (cam.aspectRatio > 0.0) p["aspectRatio"] = cam.aspectRatio;
    camera = {{"type", "perspective"}, {"perspective", p}};
  } else {
    camera = {
        {"type", "orthographic"},
        {"orthographic", {{"xmag", cam.xmag}, {"ymag", cam.ymag}, {"znear", cam.znear}, {"zfar", cam.zfar}}}};
  }
  writer.addNode(
      {{"name", cam.name.empty() ? std::string("camera") : cam.name}, {"camera", writer.addCamera(camera)}});

  for (const Mesh& m : scene.meshes) {
    if (m.surface) throw std::invalid_argument(m.name + ": exact surfaces are not written");
    if (m.eyeFromModel != glm::dmat4(1.0))
      throw std::invalid_argument(m.name + ": eyeFromModel must be the identity");
    json attributes = {{"POSITION", writer.addPositions(m.positionsEye)}};
    if (m.hasVertexNormals()) attributes["NORMAL"] = writer.addNormals(m.normalsEye);
    if (m.hasVertexColors()) attributes["COLOR_0"] = writer.addColors(m.colors);
    std::vector<std::uint32_t> indices;
    json primitive = {{"attributes", attributes}, {"mode", 4}};
    if (!m.polygons.empty()) {
      // The fans as stored (each polygon's first vertex provokes, §2.14.7).
      std::vector<std::uint32_t> counts;
      for (const Polygon& p : m.polygons) {
        counts.push_back(p.count);
        for (std::uint32_t i = 0; i + 2 < p.count; ++i) {
          const Triangle& t = m.triangles[p.firstTriangle + i];
          indices.insert(indices.end(), {t.v[0], t.v[1], t.v[2]});
        }
      }
      if (indices.size() != 3 * m.triangles.size())
        throw std::invalid_argument(m.name + ": triangles outside its polygons");
      primitive["extensions"] = {{kFixedFunctionExtension, {{"polygons", writer.addScalarUints(counts)}}}};
    } else {
      for (const Triangle& t : m.triangles)
        for (std::uint32_t k = 0; k < 3; ++k) indices.push_back(t.v[(t.provoking + 1 + k) % 3]);
    }
    primitive["indices"] = writer.addIndices(indices);
    if (m.material >= 0) primitive["material"] = materialIndex[std::size_t(m.material)];
    writer.addNode(
        {{"name", m.name}, {"mesh", writer.addMesh({{"name", m.name}, {"primitives", {primitive}}})}});
  }

  for (const Light& l : scene.lights) addLight(writer, l);

  const SceneState& st = scene.state;
  json& root = writer.rootFixedFunction();
  root["lighting"] = st.lighting;
  root["lightModel"] = {
      {"ambient", jsonArray(st.lightModelAmbient)}, {"localViewer", st.localViewer}, {"twoSide", st.twoSide}};
  root["specular"] = st.specular == SpecularModel::Phong ? "phong" : "blinn";
  if (st.colorMaterial.enabled)
    root["colorMaterial"] = {{"face", faceName(st.colorMaterial.face)},
                             {"mode", colorMaterialModeName(st.colorMaterial.mode)}};
  else if (ruleAsState)
    root["colorMaterial"] = {{"face", "front_and_back"}, {"mode", "ambient_and_diffuse"}};
  root["normalize"] = st.normalize;
  // provokingVertex stays "last": the triangles above already carry the scene's choice.
  const Fog& f = st.fog;
  if (f.mode != FogMode::None)
    root["fog"] = {{"mode", fogModeName(f.mode)},
                   {"color", jsonArray(f.color)},
                   {"start", f.start},
                   {"end", f.end},
                   {"density", f.density},
                   {"near", f.nearDistance},
                   {"far", f.farDistance},
                   {"nearScale", f.nearScale},
                   {"farScale", f.farScale},
                   {"distance", f.distance == FogDistance::Radial ? "radial" : "eye_plane"}};
  root["background"] = jsonArray(st.background);
  return writer.finish();
}

namespace {

std::string str(const glm::dvec3& v) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

bool near(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  return glm::length(a - b) <= tolerance * (1.0 + glm::length(a));
}

bool sameMaterialParams(const gl::MaterialParams<double>& a, const gl::MaterialParams<double>& b) {
  auto f = [](const glm::dvec3& x) { return glm::dvec3(glm::vec3(x)); };  // the file holds floats
  return f(a.ambient) == f(b.ambient) && f(a.diffuse) == f(b.diffuse) && f(a.specular) == f(b.specular) &&
         f(a.emission) == f(b.emission) && a.shininess == b.shininess;
}

}  // namespace

std::string sceneDifference(const Scene& a, const Scene& b, const Viewport& vp) {
  // Float rounding of a stored value, relative (positions, normals, colours go through float).
  constexpr double kFloat = 1e-6;
  const glm::dmat4 pa = a.camera.clipFromEye(vp), pb = b.camera.clipFromEye(vp);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(pa[c][r] - pb[c][r]) > 1e-12 * (1.0 + std::abs(pa[c][r]))) return "the projection differs";
  if (glm::dmat4(1.0) != b.camera.worldFromEye) return "the camera is not at the origin";

  const SceneState &sa = a.state, &sb = b.state;
  if (sa.lighting != sb.lighting || sa.lightModelAmbient != sb.lightModelAmbient ||
      sa.localViewer != sb.localViewer || sa.twoSide != sb.twoSide || sa.specular != sb.specular ||
      sa.normalize != sb.normalize || sa.background != sb.background)
    return "the scene state differs";
  const Fog &fa = sa.fog, &fb = sb.fog;
  if (fa.mode != fb.mode ||
      (fa.mode != FogMode::None &&
       (fa.color != fb.color || fa.start != fb.start || fa.end != fb.end || fa.density != fb.density ||
        fa.distance != fb.distance || fa.nearDistance != fb.nearDistance ||
        fa.farDistance != fb.farDistance || fa.nearScale != fb.nearScale || fa.farScale != fb.farScale)))
    return "the fog differs";

  if (a.lights.size() != b.lights.size() || !b.areaLights.empty()) return "the number of lights differs";
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    const Light &la = a.lights[i], &lb = b.lights[i];
    const std::string at = "light " + std::to_string(i) + " ('" + la.name + "')";
    if (la.isPositional() != lb.isPositional() || la.hasSpot() != lb.hasSpot())
      return at + ": its kind differs";
    if (!near(glm::dvec3(la.positionEye), glm::dvec3(lb.positionEye), 1e-12))
      return at + ": the position differs";
    if (la.hasSpot() && !near(la.spotDirectionEye, lb.spotDirectionEye, 1e-12))
      return at + ": the spot direction differs";
    if (la.ambient != lb.ambient || la.diffuse != lb.diffuse || la.specular != lb.specular ||
        la.attenuation != lb.attenuation || la.spotExponent != lb.spotExponent ||
        la.spotCutoffDegrees != lb.spotCutoffDegrees)
      return at + ": its parameters differ";
  }

  if (a.meshes.size() != b.meshes.size()) return "the number of meshes differs";
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    const Mesh &ma = a.meshes[i], &mb = b.meshes[i];
    const std::string at = "mesh " + std::to_string(i) + " (" + ma.name + ")";
    if (ma.triangles.size() != mb.triangles.size()) return at + ": the number of triangles differs";
    if (ma.hasVertexNormals() != mb.hasVertexNormals() || ma.hasVertexColors() != mb.hasVertexColors())
      return at + ": its attributes differ";
    if (ma.polygons.size() != mb.polygons.size()) return at + ": the number of polygons differs";
    if (materialOf(a, ma).doubleSided != materialOf(b, mb).doubleSided) return at + ": doubleSided differs";
    for (Face face : {Face::Front, Face::Back}) {
      ColorMaterialMode qa{}, qb{};
      const bool ta = colorMaterialApplies(sa, ma, face, &qa), tb = colorMaterialApplies(sb, mb, face, &qb);
      if (ta != tb || (ta && qa != qb))
        return at + ": colour material differs on the " + faceName(face) + " face";
      const glm::dvec4 probe(0.3, 0.55, 0.7, 1.0);
      if (!sameMaterialParams(resolveMaterial<double>(a, ma, face, probe),
                              resolveMaterial<double>(b, mb, face, probe)))
        return at + ": the " + std::string(faceName(face)) + " material differs";
    }
    for (std::size_t t = 0; t < ma.triangles.size(); ++t) {
      const Triangle &ta = ma.triangles[t], &tb = mb.triangles[t];
      for (std::uint32_t k = 0; k < 3; ++k) {
        // Corners in drawing order, the provoking one last.
        const int ca = int((ta.provoking + 1 + k) % 3), cb = int((tb.provoking + 1 + k) % 3);
        const std::uint32_t va = ta.v[ca], vb = tb.v[cb];
        const std::string where = at + ", triangle " + std::to_string(t) + ", corner " + std::to_string(k);
        if (!near(ma.positionsEye[va], mb.positionsEye[vb], kFloat))
          return where + ": position " + str(ma.positionsEye[va]) + " vs " + str(mb.positionsEye[vb]);
        if (!near(ma.cornerNormalEye(t, ca), mb.cornerNormalEye(t, cb), kFloat))
          return where + ": normal " + str(ma.cornerNormalEye(t, ca)) + " vs " +
                 str(mb.cornerNormalEye(t, cb));
        if (ma.hasVertexColors() && !near(glm::dvec3(ma.colors[va]), glm::dvec3(mb.colors[vb]), kFloat))
          return where + ": colour differs";
      }
    }
  }
  return "";
}

}  // namespace shadelab::webgl
