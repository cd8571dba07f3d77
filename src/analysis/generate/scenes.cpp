#include "src/analysis/generate/scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "src/analysis/generate/gltf_writer.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::generate {

namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxTessellation = 4096;  // per direction; keeps files and renders reasonable

double radians(double degrees) {
  return degrees * kPi / 180.0;
}

[[noreturn]] void badOption(const std::string& option, const std::string& what) {
  throw InputError("", option, what);
}

void requireRange(int value, int lo, int hi, const std::string& option) {
  if (value < lo || value > hi)
    badOption(option, std::to_string(value) + " is out of range; write a whole number from " +
                          std::to_string(lo) + " to " + std::to_string(hi));
}

void requirePositive(double value, const std::string& option) {
  if (!(value > 0.0) || !std::isfinite(value)) badOption(option, "must be a positive finite number");
}

// The triangle mesh of a kind, in the object node's local frame, before it becomes glTF.
struct MeshData {
  std::vector<glm::dvec3> positions, normals;  // normals: one per position, or none (makeMeshScene)
  std::vector<glm::dvec3> colors;              // COLOR_0 VEC3, empty = none
  std::vector<glm::dvec4> colorsRgba;          // COLOR_0 VEC4 (makeMeshScene), empty = none
  std::vector<std::uint32_t> indices;          // empty: the vertices in order (makeMeshScene)
  std::vector<std::uint32_t> polygonCounts;    // the polygons extension, empty = none
  int mode = 4;                                // TRIANGLES; 5, 6 strip and fan (makeMeshScene)
};

// What the camera and the default lights are fitted to, in the frame the kind gives them
// (local to the object node; worldFraming carries them through the node transform).
struct Framing {
  glm::dvec3 center{0.0};
  double radius = 1.0;
  std::optional<glm::dvec3> cameraPosition;  // the kind's own default, else on +Z
  std::vector<LightSpec> defaultLights;
  // center and radius are the bounding sphere of the mesh positions (framingOf), so after a
  // transform they are recomputed from the transformed positions; else the kind's own sphere,
  // carried through the transform.
  bool fromPositions = false;
};

LightSpec defaultDirectionalLight() {
  LightSpec light;
  light.type = LightType::Directional;
  light.direction = glm::dvec3(-1.0, -1.0, -1.0);
  return light;
}

Framing framingOf(const std::vector<glm::dvec3>& positions) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  Framing f;
  f.center = 0.5 * (lo + hi);
  f.radius = 0.0;
  for (const glm::dvec3& p : positions) f.radius = std::max(f.radius, glm::length(p - f.center));
  if (!(f.radius > 0.0)) f.radius = 1.0;
  f.defaultLights = {defaultDirectionalLight()};
  f.fromPositions = true;
  return f;
}

// ---- the object node's transform ----

glm::dquat nodeRotation(const TransformSpec& t) {
  const glm::dvec3 r = t.rotationDegrees;
  return glm::normalize(glm::angleAxis(radians(r.z), glm::dvec3(0, 0, 1)) *
                        glm::angleAxis(radians(r.y), glm::dvec3(0, 1, 0)) *
                        glm::angleAxis(radians(r.x), glm::dvec3(1, 0, 0)));
}

// world-from-local = T * R * S, as the loader composes a node's TRS (§2).
glm::dmat4 worldFromLocal(const TransformSpec& t) {
  glm::dmat4 m = glm::mat4_cast(nodeRotation(t));
  for (int c = 0; c < 3; ++c) m[c] *= t.scale[c];
  m[3] = glm::dvec4(t.translation, 1.0);
  return m;
}

glm::dvec3 transformPoint(const glm::dmat4& m, const glm::dvec3& p) {
  return glm::dvec3(m * glm::dvec4(p, 1.0));
}

void validateTransform(const TransformSpec& t) {
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(t.translation[c])) badOption("--translate", "must be finite numbers X,Y,Z");
    if (!std::isfinite(t.rotationDegrees[c])) badOption("--rotate", "must be finite angles in degrees");
    if (!(std::isfinite(t.scale[c]) && t.scale[c] != 0.0))
      badOption("--scale",
                "every factor must be a finite non-zero number (a zero scale flattens the object); "
                "write S or SX,SY,SZ, e.g. 0.5 or 1,2,1");
  }
}

// The kind's framing after the object node's transform: the bounding sphere of the transformed
// positions (or the kind's sphere moved and scaled by the largest factor), and its default
// camera position and positional default lights carried along. The default directional light
// stays in world space, like the default camera's view axis (+Z).
Framing worldFraming(const Framing& local, const MeshData& mesh, const TransformSpec& t) {
  if (t.isIdentity()) return local;
  const glm::dmat4 m = worldFromLocal(t);
  Framing f = local;
  if (local.fromPositions) {
    std::vector<glm::dvec3> world;
    world.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) world.push_back(transformPoint(m, p));
    const Framing w = framingOf(world);
    f.center = w.center;
    f.radius = w.radius;
  } else {
    f.center = transformPoint(m, local.center);
    f.radius = local.radius * std::max({std::abs(t.scale.x), std::abs(t.scale.y), std::abs(t.scale.z)});
  }
  if (f.cameraPosition) f.cameraPosition = transformPoint(m, *f.cameraPosition);
  const glm::dmat3 rotation = glm::mat3_cast(nodeRotation(t));
  for (LightSpec& l : f.defaultLights) {
    if (l.type == LightType::Directional) continue;
    l.position = transformPoint(m, l.position);
    if (l.type == LightType::Spot) l.direction = rotation * l.direction;
  }
  return f;
}

// The rotation whose -Z axis points along `forward` and whose +Y leans toward `up` (the glTF
// camera and light convention). Falls back to another up when forward is parallel to it.
glm::dquat rotationLookingAlong(const glm::dvec3& forward, glm::dvec3 up) {
  const glm::dvec3 f = glm::normalize(forward);
  glm::dvec3 right = glm::cross(f, up);
  if (glm::length(right) < 1e-9 * glm::length(up)) {
    up = std::abs(f.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, -1);
    right = glm::cross(f, up);
  }
  right = glm::normalize(right);
  const glm::dvec3 trueUp = glm::cross(right, f);
  const glm::dmat3 worldFromLocal(right, trueUp, -f);  // columns: local X, Y, Z
  return glm::normalize(glm::quat_cast(worldFromLocal));
}

json quatJson(const glm::dquat& q) {
  return {q.x, q.y, q.z, q.w};
}

json rgbClamped(const glm::dvec4& c) {
  return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

json materialFaceJson(const MaterialFace& m) {
  return {{"ambient", jsonArray(m.ambient)},
          {"diffuse", jsonArray(m.diffuse)},
          {"specular", jsonArray(m.specular)},
          {"emission", jsonArray(m.emission)},
          {"shininess", m.shininess}};
}

void validateMaterial(const MaterialSpec& m) {
  if (!(m.front.shininess >= 0.0 && m.front.shininess <= 1e6))
    badOption("--shininess", "must be in [0, 1e6] (OpenGL itself stops at 128)");
}

json materialJson(const MaterialSpec& m, bool hasVertexColors) {
  json ff = {{"front", materialFaceJson(m.front)}};
  if (m.backDiffuse) ff["back"] = {{"diffuse", jsonArray(*m.backDiffuse)}};
  // The core glTF part is for plain viewers; shadelab reads the extension. With COLOR_0 the
  // base colour stays white, because the vertex colour is baseColorFactor * COLOR_0.
  json baseColor = hasVertexColors ? json{1.0, 1.0, 1.0, 1.0} : rgbClamped(m.front.diffuse);
  if (!hasVertexColors) baseColor.push_back(std::clamp(m.front.diffuse.w, 0.0, 1.0));
  json material = {{"name", "material"},
                   {"pbrMetallicRoughness",
                    {{"baseColorFactor", baseColor}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}},
                   {"extensions", {{kFixedFunctionExtension, ff}}}};
  const json emissive = rgbClamped(m.front.emission);
  if (emissive != json{0.0, 0.0, 0.0}) material["emissiveFactor"] = emissive;
  if (m.doubleSided) material["doubleSided"] = true;
  return material;
}

void validateFog(const Fog& fog) {
  switch (fog.mode) {
    case FogMode::None: break;
    case FogMode::Linear:
      if (fog.start == fog.end)
        badOption("--fog", "linear fog needs end != start; write linear:START:END, e.g. linear:1:10");
      break;
    case FogMode::Exp:
    case FogMode::Exp2:
      if (!(fog.density >= 0.0))
        badOption("--fog", "the density must be >= 0; write exp:DENSITY, e.g. exp:0.2");
      break;
    case FogMode::DepthCue:
      if (!(fog.farDistance > fog.nearDistance))
        badOption("--fog", "depthcue needs far > near; write depthcue:NEAR:FAR:NEARSCALE:FARSCALE");
      break;
  }
}

json stateJson(const SceneState& s) {
  json state = {
      {"lighting", s.lighting},
      {"lightModel",
       {{"ambient", jsonArray(s.lightModelAmbient)}, {"localViewer", s.localViewer}, {"twoSide", s.twoSide}}},
      {"specular", s.specular == SpecularModel::Blinn ? "blinn" : "phong"},
      {"normalize", s.normalize},
      {"provokingVertex", s.provokingVertex == ProvokingVertex::Last ? "last" : "first"},
      {"background", jsonArray(s.background)}};
  if (s.colorMaterial.enabled)
    state["colorMaterial"] = {{"face", faceName(s.colorMaterial.face)},
                              {"mode", colorMaterialModeName(s.colorMaterial.mode)}};
  const Fog& f = s.fog;
  if (f.mode != FogMode::None) {
    json fog = {{"color", jsonArray(f.color)},
                {"distance", f.distance == FogDistance::EyePlane ? "eye_plane" : "radial"}};
    switch (f.mode) {
      case FogMode::Linear:
        fog["mode"] = "linear";
        fog["start"] = f.start;
        fog["end"] = f.end;
        break;
      case FogMode::Exp:
      case FogMode::Exp2:
        fog["mode"] = f.mode == FogMode::Exp ? "exp" : "exp2";
        fog["density"] = f.density;
        break;
      case FogMode::DepthCue:
        fog["mode"] = "depthcue";
        fog["near"] = f.nearDistance;
        fog["far"] = f.farDistance;
        fog["nearScale"] = f.nearScale;
        fog["farScale"] = f.farScale;
        break;
      case FogMode::None: break;
    }
    state["fog"] = fog;
  }
  return state;
}

void addCamera(GltfWriter& writer, const CameraSpec& spec, const Framing& framing) {
  const bool ortho = spec.orthoMag.has_value();
  if (!ortho && !(spec.yfovDegrees > 0.0 && spec.yfovDegrees < 180.0))
    badOption("--yfov", "must be between 0 and 180 degrees (exclusive), e.g. 45");
  if (ortho && !(spec.orthoMag->x > 0.0 && spec.orthoMag->y > 0.0))
    badOption("--ortho", "xmag and ymag must be positive; write XMAG,YMAG, e.g. 1.2,1.2");

  const glm::dvec3 target = spec.lookAt.value_or(framing.center);
  glm::dvec3 position;
  if (spec.position) {
    position = *spec.position;
  } else if (framing.cameraPosition) {
    position = *framing.cameraPosition;
  } else {
    // Far enough on +Z that the bounding sphere fits the vertical field of view, with a margin.
    const double distance =
        ortho ? 3.0 * framing.radius : 1.1 * framing.radius / std::sin(radians(spec.yfovDegrees) / 2.0);
    position = target + glm::dvec3(0.0, 0.0, distance);
  }
  if (!(glm::length(target - position) > 0.0))
    badOption(spec.position ? "--camera-pos" : "--look-at",
              "the camera stands on the point it looks at; give --camera-pos and --look-at apart");
  if (!(glm::length(spec.up) > 0.0)) badOption("--up", "must not be the zero vector");

  const double gap = glm::length(framing.center - position) - framing.radius;
  const double znear = spec.znear.value_or(gap > 0.0 ? std::clamp(0.5 * gap, 1e-3, 0.1) : 0.01);
  if (ortho ? !(znear >= 0.0) : !(znear > 0.0))
    badOption("--znear", ortho ? "must be >= 0 for an orthographic camera" : "must be > 0");
  json camera;
  if (ortho) {
    const double zfar = spec.zfar.value_or(glm::length(framing.center - position) + 2.0 * framing.radius);
    if (!(zfar > znear)) badOption("--zfar", "must be greater than --znear");
    camera = {{"name", "camera"},
              {"type", "orthographic"},
              {"orthographic",
               {{"xmag", spec.orthoMag->x}, {"ymag", spec.orthoMag->y}, {"znear", znear}, {"zfar", zfar}}}};
  } else {
    json perspective = {{"yfov", radians(spec.yfovDegrees)}, {"znear", znear}};
    if (spec.zfar) {
      if (!(*spec.zfar > znear)) badOption("--zfar", "must be greater than --znear");
      perspective["zfar"] = *spec.zfar;
    }
    camera = {{"name", "camera"}, {"type", "perspective"}, {"perspective", perspective}};
  }
  const int cameraIndex = writer.addCamera(camera);
  writer.addNode({{"name", "camera"},
                  {"camera", cameraIndex},
                  {"translation", jsonArray(position)},
                  {"rotation", quatJson(rotationLookingAlong(target - position, spec.up))}});
}

glm::dvec3 attenuationOf(const LightsSpec& spec) {
  const glm::dvec3 attenuation = spec.attenuation.value_or(glm::dvec3(1.0, 0.0, 0.0));
  if (!(attenuation.x >= 0.0 && attenuation.y >= 0.0 && attenuation.z >= 0.0) ||
      attenuation == glm::dvec3(0.0))
    badOption("--light-attenuation", "k0, k1, k2 must be >= 0 and not all zero; write K0,K1,K2, e.g. 1,0,0");
  return attenuation;
}

void addLights(GltfWriter& writer, const LightsSpec& spec, bool withAreaLights, const Framing& framing) {
  if (spec.none) return;
  const std::vector<LightSpec> none;
  const std::vector<LightSpec>& lights = !spec.lights.empty() ? spec.lights
                                         : withAreaLights     ? none
                                                              : framing.defaultLights;
  const glm::dvec3 attenuation = attenuationOf(spec);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const LightSpec& l = lights[i];
    const bool directed = l.type != LightType::Point;
    if (directed && !(glm::length(l.direction) > 0.0))
      badOption("--light", "the direction of light " + std::to_string(i) + " is the zero vector");
    if (l.type == LightType::Spot) {
      if (!(l.spotCutoffDegrees >= 0.0 && l.spotCutoffDegrees <= 90.0))
        badOption("--light", "a spot cutoff must be in [0, 90] degrees");
      if (!(l.spotExponent >= 0.0 && l.spotExponent <= 1e6))
        badOption("--light", "a spot exponent must be in [0, 1e6]");
    }
    const char* type = l.type == LightType::Directional ? "directional"
                       : l.type == LightType::Point     ? "point"
                                                        : "spot";
    json ff = {{"ambient", jsonArray(spec.ambient)},
               {"diffuse", jsonArray(spec.diffuse)},
               {"specular", jsonArray(spec.specular)},
               {"attenuation", jsonArray(attenuation)},
               {"spotExponent", l.type == LightType::Spot ? l.spotExponent : 0.0},
               {"spotCutoff", l.type == LightType::Spot ? l.spotCutoffDegrees : 180.0}};
    const std::string name = "light" + std::to_string(i);
    // colour and intensity are for plain viewers only; the extension overrides them.
    json light = {{"name", name},
                  {"type", type},
                  {"color", rgbClamped(spec.diffuse)},
                  {"intensity", 1.0},
                  {"extensions", {{kFixedFunctionExtension, ff}}}};
    if (l.type == LightType::Spot)
      light["spot"] = {{"innerConeAngle", 0.0},
                       {"outerConeAngle", std::max(radians(l.spotCutoffDegrees), 1e-4)}};
    const int lightIndex = writer.addLight(light);
    json node = {{"name", name}, {"extensions", {{kLightsExtension, {{"light", lightIndex}}}}}};
    if (l.type == LightType::Directional) {
      // Where a directional light stands does not matter to GL; a viewer shows it upstream.
      const glm::dvec3 d = glm::normalize(l.direction);
      node["translation"] = jsonArray(framing.center - 2.0 * framing.radius * d);
    } else {
      node["translation"] = jsonArray(l.position);
    }
    if (directed) node["rotation"] = quatJson(rotationLookingAlong(l.direction, {0.0, 1.0, 0.0}));
    writer.addNode(node);
  }
}

// The §4.1 rectangle lights, each facing the object's centre.
void addAreaLights(GltfWriter& writer, const std::vector<AreaLightSpec>& areaLights, const LightsSpec& spec,
                   const Framing& framing) {
  for (std::size_t i = 0; i < areaLights.size(); ++i) {
    const AreaLightSpec& a = areaLights[i];
    const std::string usage = "; write X,Y,Z:W,H[:M,N], e.g. 0,0,1.5:1,1:4,4";
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(a.position[c])) badOption("--area-light", "the position must be finite" + usage);
    if (!(a.size.x > 0.0 && a.size.y > 0.0 && std::isfinite(a.size.x) && std::isfinite(a.size.y)))
      badOption("--area-light", "the rectangle's width and height must be positive" + usage);
    if (a.emulation.x < 1 || a.emulation.y < 1 || a.emulation.x > 4096 || a.emulation.y > 4096)
      badOption("--area-light", "the emulation grid M,N must be whole numbers from 1 to 4096" + usage);
    const glm::dvec3 toObject = framing.center - a.position;
    if (!(glm::length(toObject) > 1e-9 * std::max(1.0, framing.radius)))
      badOption("--area-light",
                "the light stands on the object's centre, so it cannot face it; place it apart" + usage);
    json ff = {{"size", {a.size.x, a.size.y}},
               {"emulation", {a.emulation.x, a.emulation.y}},
               {"ambient", jsonArray(spec.ambient)},
               {"diffuse", jsonArray(spec.diffuse)},
               {"specular", jsonArray(spec.specular)},
               {"attenuation", jsonArray(attenuationOf(spec))},
               {"spotExponent", 0.0},
               {"spotCutoff", 180.0}};
    writer.addNode({{"name", i == 0 ? std::string("area-light") : "area-light-" + std::to_string(i)},
                    {"translation", jsonArray(a.position)},
                    {"rotation", quatJson(rotationLookingAlong(toObject, {0.0, 1.0, 0.0}))},
                    {"extensions", {{kFixedFunctionExtension, {{"areaLight", ff}}}}}});
  }
}

// Assembles the whole asset around one mesh (in the object node's local frame).
json buildScene(const std::string& kind, const MeshData& mesh, const json& surface,
                const Framing& localFraming, const CommonOptions& common,
                const std::string& generator = std::string()) {
  SHADELAB_CHECK(!mesh.positions.empty());
  SHADELAB_CHECK(mesh.normals.empty() || mesh.normals.size() == mesh.positions.size());
  SHADELAB_CHECK(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
  SHADELAB_CHECK(mesh.colorsRgba.empty() || mesh.colorsRgba.size() == mesh.positions.size());
  SHADELAB_CHECK(mesh.mode == 4 || mesh.mode == 5 || mesh.mode == 6);
  SHADELAB_CHECK(mesh.mode != 4 || mesh.indices.size() % 3 == 0);
  validateMaterial(common.material);
  validateFog(common.state.fog);
  validateTransform(common.transform);
  const Framing framing = worldFraming(localFraming, mesh, common.transform);

  GltfWriter writer(generator.empty() ? "shadelab scene " + kind : generator);
  const bool hasColors = !mesh.colors.empty() || !mesh.colorsRgba.empty();
  SceneState state = common.state;
  // Vertex colours with a fixed-function material show only through colorMaterial (§3).
  if (hasColors && state.lighting && !common.colorMaterialExplicit)
    state.colorMaterial = ColorMaterial{true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};

  json attributes = {{"POSITION", writer.addPositions(mesh.positions)}};
  if (!mesh.normals.empty()) attributes["NORMAL"] = writer.addNormals(mesh.normals);
  if (!mesh.colors.empty()) attributes["COLOR_0"] = writer.addColors(mesh.colors);
  if (!mesh.colorsRgba.empty()) attributes["COLOR_0"] = writer.addColors(mesh.colorsRgba);
  json primitive = {{"attributes", attributes},
                    {"material", writer.addMaterial(materialJson(common.material, hasColors))},
                    {"mode", mesh.mode}};
  if (!mesh.indices.empty()) primitive["indices"] = writer.addIndices(mesh.indices);
  if (!mesh.polygonCounts.empty())
    primitive["extensions"] = {
        {kFixedFunctionExtension, {{"polygons", writer.addScalarUints(mesh.polygonCounts)}}}};
  const int meshIndex = writer.addMesh({{"name", kind}, {"primitives", json::array({primitive})}});
  json object = {{"name", kind}, {"mesh", meshIndex}};
  const TransformSpec& t = common.transform;
  if (t.translation != glm::dvec3(0.0)) object["translation"] = jsonArray(t.translation);
  if (t.rotationDegrees != glm::dvec3(0.0)) object["rotation"] = quatJson(nodeRotation(t));
  if (t.scale != glm::dvec3(1.0)) object["scale"] = jsonArray(t.scale);
  if (!surface.is_null()) object["extensions"] = {{kFixedFunctionExtension, {{"surface", surface}}}};
  writer.addNode(object);

  addCamera(writer, common.camera, framing);
  addLights(writer, common.lights, !common.areaLights.empty(), framing);
  addAreaLights(writer, common.areaLights, common.lights, framing);
  writer.rootFixedFunction() = stateJson(state);
  return writer.finish();
}

// Rotation matrices (right-handed, angles counter-clockwise looking down the axis).
glm::dmat3 rotationAbout(int axis, double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  glm::dmat3 r(1.0);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  r[a][a] = c;
  r[a][b] = s;
  r[b][a] = -s;
  r[b][b] = c;
  return r;
}

// The shortest rotation taking +Z to the unit vector n.
glm::dmat3 rotationFromZTo(const glm::dvec3& n) {
  const glm::dvec3 z(0.0, 0.0, 1.0);
  const glm::dvec3 axis = glm::cross(z, n);
  const double s = glm::length(axis), c = glm::dot(z, n);
  if (s < 1e-12) return c > 0.0 ? glm::dmat3(1.0) : rotationAbout(0, 180.0);
  const glm::dvec3 k = axis / s;
  // Rodrigues: R = I + sin K + (1 - cos) K^2.
  const glm::dmat3 K(glm::dvec3(0.0, k.z, -k.y), glm::dvec3(-k.z, 0.0, k.x), glm::dvec3(k.y, -k.x, 0.0));
  return glm::dmat3(1.0) + s * K + (1.0 - c) * (K * K);
}

// The indices of a (nu x nv)-cell grid of (nu + 1) x (nv + 1) vertices, u fastest, each cell
// split along its (i, j) - (i + 1, j + 1) diagonal, counter-clockwise in (u, v).
std::vector<std::uint32_t> gridIndices(int nu, int nv) {
  std::vector<std::uint32_t> indices;
  indices.reserve(std::size_t(nu) * nv * 6);
  const auto at = [nu](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      indices.insert(indices.end(), {a, b, c, a, c, d});
    }
  return indices;
}

}  // namespace

const std::vector<std::string>& sceneKinds() {
  static const std::vector<std::string> kinds = {"sphere",   "grid",       "polygon",  "tvertex",
                                                 "strip",    "receding",   "cylinder", "torus",
                                                 "bilinear", "subdivision"};
  return kinds;
}

// ---- sphere ----

json makeSphereScene(const SphereOptions& o, const CommonOptions& common) {
  requireRange(o.segments, 3, kMaxTessellation, "--segments");
  requireRange(o.rings, 2, kMaxTessellation, "--rings");
  requirePositive(o.radius, "--radius");
  // Latitude rings from the +Y pole down; one vertex per pole, so no triangle is degenerate.
  MeshData m;
  m.positions.push_back({0.0, o.radius, 0.0});
  for (int k = 1; k < o.rings; ++k) {
    const double theta = kPi * k / o.rings;
    for (int j = 0; j < o.segments; ++j) {
      const double phi = 2.0 * kPi * j / o.segments;
      m.positions.push_back(o.radius * glm::dvec3(std::sin(theta) * std::sin(phi), std::cos(theta),
                                                  std::sin(theta) * std::cos(phi)));
    }
  }
  m.positions.push_back({0.0, -o.radius, 0.0});
  for (const glm::dvec3& p : m.positions) m.normals.push_back(glm::normalize(p));

  const std::uint32_t bottom = std::uint32_t(m.positions.size() - 1);
  const auto ring = [&](int k, int j) {  // k = 1 .. rings - 1
    return std::uint32_t(1 + (k - 1) * o.segments + (j % o.segments));
  };
  for (int j = 0; j < o.segments; ++j) m.indices.insert(m.indices.end(), {0u, ring(1, j), ring(1, j + 1)});
  for (int k = 1; k + 1 < o.rings; ++k)
    for (int j = 0; j < o.segments; ++j) {
      const std::uint32_t a = ring(k, j), b = ring(k, j + 1), c = ring(k + 1, j + 1), d = ring(k + 1, j);
      m.indices.insert(m.indices.end(), {a, d, c, a, c, b});
    }
  for (int j = 0; j < o.segments; ++j)
    m.indices.insert(m.indices.end(), {ring(o.rings - 1, j), bottom, ring(o.rings - 1, j + 1)});

  Framing framing;
  framing.center = glm::dvec3(0.0);
  framing.radius = o.radius;
  framing.defaultLights = {defaultDirectionalLight()};
  const json surface = {{"type", "sphere"}, {"center", {0.0, 0.0, 0.0}}, {"radius", o.radius}};
  return buildScene("sphere", m, surface, framing, common);
}

// ---- grid ----

json makeGridScene(const GridOptions& o, const CommonOptions& common) {
  requireRange(o.cellsU, 1, kMaxTessellation, "--cells");
  requireRange(o.cellsV, 1, kMaxTessellation, "--cells");
  requirePositive(o.size.x, "--size");
  requirePositive(o.size.y, "--size");
  if (!(glm::length(o.normal) > 0.0)) badOption("--normal", "must not be the zero vector; e.g. 0,0,1");
  const glm::dmat3 worldFromPlane =
      rotationAbout(2, o.rotateDegrees.z) * rotationAbout(1, o.rotateDegrees.y) *
      rotationAbout(0, o.rotateDegrees.x) * rotationFromZTo(glm::normalize(o.normal));
  const glm::dvec3 normal = glm::normalize(worldFromPlane * glm::dvec3(0.0, 0.0, 1.0));
  MeshData m;
  for (int j = 0; j <= o.cellsV; ++j)
    for (int i = 0; i <= o.cellsU; ++i) {
      const glm::dvec3 local((double(i) / o.cellsU - 0.5) * o.size.x, (double(j) / o.cellsV - 0.5) * o.size.y,
                             0.0);
      m.positions.push_back(worldFromPlane * local);
      m.normals.push_back(normal);
    }
  m.indices = gridIndices(o.cellsU, o.cellsV);
  return buildScene("grid", m, json(), framingOf(m.positions), common);
}

// ---- polygon ----

json makePolygonScene(const PolygonOptions& o, const CommonOptions& common) {
  std::vector<glm::dvec2> vertices = o.vertices;
  if (vertices.empty()) {
    requireRange(o.sides, 3, kMaxTessellation, "--sides");
    requirePositive(o.radius, "--radius");
    for (int k = 0; k < o.sides; ++k) {
      const double a = 2.0 * kPi * k / o.sides;
      vertices.push_back(o.radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
  } else if (vertices.size() < 3 || vertices.size() > std::size_t(kMaxTessellation)) {
    badOption("--vertices", "a polygon needs 3 to 4096 vertices; write \"x,y;x,y;x,y\"");
  }
  const double c = std::cos(radians(o.rotateDegrees)), s = std::sin(radians(o.rotateDegrees));
  for (glm::dvec2& v : vertices) v = glm::dvec2(c * v.x - s * v.y, s * v.x + c * v.y);

  // The contract wants planar convex polygons; a front face winds counter-clockwise.
  const std::size_t n = vertices.size();
  double extent = 0.0;
  for (const glm::dvec2& v : vertices) extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec2 a = vertices[k], b = vertices[(k + 1) % n], d = vertices[(k + 2) % n];
    const double cross = (b.x - a.x) * (d.y - b.y) - (b.y - a.y) * (d.x - b.x);
    if (!(cross > 1e-12 * extent * extent))
      badOption("--vertices",
                "the polygon must be strictly convex and counter-clockwise (seen from "
                "+Z); vertex " +
                    std::to_string((k + 1) % n) +
                    (cross < 0.0 ? " turns clockwise: list the vertices in the "
                                   "other order, or fix that vertex"
                                 : " is collinear with its neighbours: remove it"));
  }
  if (!o.values.empty()) {
    if (o.values.size() != n)
      badOption("--values", "needs one value per vertex: " + std::to_string(n) + " values, got " +
                                std::to_string(o.values.size()));
    for (double v : o.values)
      if (!(v >= 0.0 && v <= 1.0)) badOption("--values", "each value must be in [0, 1]");
  }

  MeshData m;
  for (std::size_t k = 0; k < n; ++k) {
    m.positions.push_back({vertices[k].x, vertices[k].y, 0.0});
    m.normals.push_back({0.0, 0.0, 1.0});
    if (!o.values.empty()) m.colors.push_back(glm::dvec3(o.values[k]));
  }
  // The fan triangulation the polygons extension prescribes: (v0, vi, vi+1).
  for (std::uint32_t i = 1; i + 1 < n; ++i) m.indices.insert(m.indices.end(), {0u, i, i + 1});
  m.polygonCounts = {std::uint32_t(n)};
  return buildScene("polygon", m, json(), framingOf(m.positions), common);
}

// ---- tvertex ----

json makeTVertexScene(const TVertexOptions& o, const CommonOptions& common) {
  requirePositive(o.size, "--size");
  if (!(o.tPosition > 0.0 && o.tPosition < 1.0))
    badOption("--t-position", "must be strictly between 0 and 1 (0.5 is the edge's midpoint)");
  if (o.tValue && !(*o.tValue >= 0.0 && *o.tValue <= 1.0)) badOption("--t-value", "must be in [0, 1]");
  if (!(o.baseValue >= 0.0 && o.baseValue <= 1.0)) badOption("--base-value", "must be in [0, 1]");
  const double h = 0.5 * o.size;
  const double xT = -h + o.tPosition * o.size;
  // Two small quads (bottom row) below one large quad (top row). Vertex 4 is the T vertex: it
  // lies on the large quad's bottom edge 3-5 but none of the large quad's triangles uses it.
  //   6 ------------ 7
  //   |              |
  //   3 ---- 4 ----- 5
  //   |      |       |
  //   0 ---- 1 ----- 2
  MeshData m;
  m.positions = {{-h, -h, 0.0},  {xT, -h, 0.0}, {h, -h, 0.0}, {-h, 0.0, 0.0},
                 {xT, 0.0, 0.0}, {h, 0.0, 0.0}, {-h, h, 0.0}, {h, h, 0.0}};
  m.normals.assign(m.positions.size(), glm::dvec3(0.0, 0.0, 1.0));
  m.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 5, 7, 3, 7, 6};
  if (o.tValue) {
    m.colors.assign(m.positions.size(), glm::dvec3(o.baseValue));
    m.colors[4] = glm::dvec3(*o.tValue);
  }
  Framing framing = framingOf(m.positions);
  // A point light just above the T vertex: Gouraud values there differ from the large quad's
  // interpolation along the shared edge, so the junction shows.
  LightSpec point;
  point.type = LightType::Point;
  point.position = {xT, 0.0, 0.5 * h};
  framing.defaultLights = {point};
  return buildScene("tvertex", m, json(), framing, common);
}

// ---- strip ----

json makeStripScene(const StripOptions& o, const CommonOptions& common) {
  requireRange(o.quads, 1, kMaxTessellation, "--quads");
  requirePositive(o.quadSize, "--quad-size");
  if (!std::isfinite(o.depth)) badOption("--depth", "must be a finite number");
  // A zig-zag of flat quads along X, raised columns alternating, seen from +Z. All vertex
  // normals are +Z, so interpolated normals see a flat plane; the true shape is in the facets,
  // which the node declares as its exact surface (each quad a - planar - bilinear patch, the
  // quads given by the polygons extension).
  const int columns = o.quads + 1;
  const double x0 = -0.5 * o.quads * o.quadSize;
  MeshData m;
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < columns; ++i) {
      m.positions.push_back({x0 + i * o.quadSize, (row - 0.5) * o.quadSize, i % 2 == 0 ? o.depth : 0.0});
      m.normals.push_back({0.0, 0.0, 1.0});
    }
  for (int i = 0; i < o.quads; ++i) {
    const std::uint32_t a = i, b = i + 1, c = columns + i + 1, d = columns + i;
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    m.polygonCounts.push_back(4);
  }
  Framing framing = framingOf(m.positions);
  const json surface = {{"type", "bilinear"}};
  return buildScene("strip", m, surface, framing, common);
}

// ---- receding ----

json makeRecedingScene(const RecedingOptions& o, const CommonOptions& common) {
  requireRange(o.cellsAcross, 1, kMaxTessellation, "--cells");
  requireRange(o.cellsAlong, 1, kMaxTessellation, "--cells");
  requirePositive(o.width, "--size");
  requirePositive(o.length, "--size");
  for (int k = 0; k < 2; ++k)
    if (!(o.patternValues[k] >= 0.0 && o.patternValues[k] <= 1.0))
      badOption("--pattern-values", "both values must be in [0, 1]; write LO,HI, e.g. 0,1");
  // A floor in y = 0 from z = 0 away to z = -length; i runs along +X, j along -Z, so the grid
  // winds counter-clockwise seen from +Y.
  MeshData m;
  for (int j = 0; j <= o.cellsAlong; ++j)
    for (int i = 0; i <= o.cellsAcross; ++i) {
      m.positions.push_back(
          {(double(i) / o.cellsAcross - 0.5) * o.width, 0.0, -double(j) / o.cellsAlong * o.length});
      m.normals.push_back({0.0, 1.0, 0.0});
      if (o.pattern != Pattern::None) {
        const int cls = o.pattern == Pattern::Checker ? (i + j) % 2 : j % 2;
        m.colors.push_back(glm::dvec3(o.patternValues[cls]));
      }
    }
  m.indices = gridIndices(o.cellsAcross, o.cellsAlong);
  Framing framing = framingOf(m.positions);
  // A grazing view: the eye a little above the near edge, looking down the floor.
  framing.cameraPosition = glm::dvec3(0.0, 0.3, 0.5);
  return buildScene("receding", m, json(), framing, common);
}

// ---- cylinder ----

json makeCylinderScene(const CylinderOptions& o, const CommonOptions& common) {
  requireRange(o.segments, 3, kMaxTessellation, "--segments");
  requireRange(o.rings, 1, kMaxTessellation, "--rings");
  requirePositive(o.radius, "--radius");
  requirePositive(o.height, "--height");
  // Circles k = 0 .. rings from y = -h/2 up; meridian j at angle phi from +Z toward +X (the
  // sphere's parametrisation), so j then k runs counter-clockwise seen from outside.
  MeshData m;
  for (int k = 0; k <= o.rings; ++k) {
    const double y = (double(k) / o.rings - 0.5) * o.height;
    for (int j = 0; j < o.segments; ++j) {
      const double phi = 2.0 * kPi * j / o.segments;
      const glm::dvec3 radial(std::sin(phi), 0.0, std::cos(phi));
      m.positions.push_back(o.radius * radial + glm::dvec3(0.0, y, 0.0));
      m.normals.push_back(radial);
    }
  }
  const auto at = [&](int k, int j) { return std::uint32_t(k * o.segments + (j % o.segments)); };
  for (int k = 0; k < o.rings; ++k)
    for (int j = 0; j < o.segments; ++j) {
      const std::uint32_t a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  Framing framing;
  framing.center = glm::dvec3(0.0);
  framing.radius = std::hypot(o.radius, 0.5 * o.height);
  framing.defaultLights = {defaultDirectionalLight()};
  const json surface = {{"type", "cylinder"},
                        {"center", {0.0, 0.0, 0.0}},
                        {"axis", {0.0, 1.0, 0.0}},
                        {"radius", o.radius},
                        {"height", o.height}};
  return buildScene("cylinder", m, surface, framing, common);
}

// ---- torus ----

json makeTorusScene(const TorusOptions& o, const CommonOptions& common) {
  requireRange(o.segments, 3, kMaxTessellation, "--segments");
  requireRange(o.rings, 3, kMaxTessellation, "--rings");
  requirePositive(o.major, "--major");
  requirePositive(o.minor, "--minor");
  if (!(o.minor < o.major))
    badOption("--minor", "must be smaller than --major (a ring torus; a larger tube intersects itself)");
  // phi around the +Z axis from +X, psi around the tube from the outer equator toward +Z: the
  // point (R + r cos psi) radial + r sin psi z. dP/dphi x dP/dpsi points outward, so j then k
  // runs counter-clockwise seen from outside.
  MeshData m;
  for (int k = 0; k < o.rings; ++k) {
    const double psi = 2.0 * kPi * k / o.rings;
    for (int j = 0; j < o.segments; ++j) {
      const double phi = 2.0 * kPi * j / o.segments;
      const glm::dvec3 radial(std::cos(phi), std::sin(phi), 0.0);
      const glm::dvec3 n = std::cos(psi) * radial + std::sin(psi) * glm::dvec3(0.0, 0.0, 1.0);
      m.positions.push_back(o.major * radial + o.minor * n);
      m.normals.push_back(n);
    }
  }
  const auto at = [&](int k, int j) { return std::uint32_t((k % o.rings) * o.segments + (j % o.segments)); };
  for (int k = 0; k < o.rings; ++k)
    for (int j = 0; j < o.segments; ++j) {
      const std::uint32_t a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  Framing framing;
  framing.center = glm::dvec3(0.0);
  framing.radius = o.major + o.minor;
  framing.defaultLights = {defaultDirectionalLight()};
  const json surface = {{"type", "torus"},
                        {"center", {0.0, 0.0, 0.0}},
                        {"axis", {0.0, 0.0, 1.0}},
                        {"major", o.major},
                        {"minor", o.minor}};
  return buildScene("torus", m, surface, framing, common);
}

// ---- bilinear ----

json makeBilinearScene(const BilinearOptions& o, const CommonOptions& common) {
  requireRange(o.cellsU, 1, kMaxTessellation, "--cells");
  requireRange(o.cellsV, 1, kMaxTessellation, "--cells");
  const glm::dvec3 &p00 = o.corners[0], &p10 = o.corners[1], &p11 = o.corners[2], &p01 = o.corners[3];
  double extent = 0.0;
  for (const glm::dvec3& c : o.corners) {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(c[k])) badOption("--corners", "the corners must be finite");
    extent = std::max(extent, glm::length(c - p00));
  }
  if (!(extent > 0.0)) badOption("--corners", "the four corners coincide");
  MeshData m;
  for (int j = 0; j <= o.cellsV; ++j)
    for (int i = 0; i <= o.cellsU; ++i) {
      const double u = double(i) / o.cellsU, v = double(j) / o.cellsV;
      m.positions.push_back((1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01);
      // The patch's own normal dP/du x dP/dv at the vertex.
      const glm::dvec3 du = (1 - v) * (p10 - p00) + v * (p11 - p01);
      const glm::dvec3 dv = (1 - u) * (p01 - p00) + u * (p11 - p10);
      const glm::dvec3 n = glm::cross(du, dv);
      if (!(glm::length(n) > 1e-9 * extent * extent))
        badOption("--corners", "the patch is degenerate at (u, v) = (" + std::to_string(u) + ", " +
                                   std::to_string(v) +
                                   "): its tangents are parallel there; give four corners counter-clockwise "
                                   "around a quadrilateral, e.g. \"-1,-1,-0.5;1,-1,0.5;1,1,-0.5;-1,1,0.5\"");
      m.normals.push_back(glm::normalize(n));
    }
  // Each cell as the triangle pair (a, b, c), (a, c, d): the quads the loader pairs (§2.2).
  m.indices = gridIndices(o.cellsU, o.cellsV);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 g = glm::cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                                    m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
    if (!(glm::length(g) > 1e-12 * extent * extent))
      badOption("--corners", "the patch folds onto itself: triangle " + std::to_string(t / 3) +
                                 " of its mesh is degenerate; list the corners counter-clockwise");
  }
  return buildScene("bilinear", m, json{{"type", "bilinear"}}, framingOf(m.positions), common);
}

// ---- subdivision ----

json makeSubdivisionScene(const SubdivisionOptions& o, const CommonOptions& common) {
  requirePositive(o.size, "--size");
  const double h = 0.5 * o.size;
  MeshData m;
  for (int i = 0; i < 8; ++i)  // vertex i: x, y, z from bits 0, 1, 2
    m.positions.push_back({i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h});
  // The six faces, each a cycle around its face; oriented below to wind counter-clockwise
  // seen from outside.
  std::vector<std::array<std::uint32_t, 4>> faces = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  std::vector<glm::dvec3> sum(8, glm::dvec3(0.0));
  for (auto& f : faces) {
    glm::dvec3 n = glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]);
    const glm::dvec3 centre =
        0.25 * (m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]] + m.positions[f[3]]);
    if (glm::dot(n, centre) < 0.0) {
      std::swap(f[1], f[3]);
      n = -n;
    }
    for (std::uint32_t v : f) sum[v] += glm::normalize(n);
    // The fan of the polygons extension (§2.1).
    m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    m.polygonCounts.push_back(4);
  }
  for (const glm::dvec3& n : sum) m.normals.push_back(glm::normalize(n));
  Framing framing = framingOf(m.positions);
  return buildScene("subdivision", m, json{{"type", "subdivision"}}, framing, common);
}

// ---- a user's mesh ----

json makeMeshScene(const MeshGeometry& g, const CommonOptions& common) {
  const auto fail = [](const std::string& where, const std::string& what) {
    throw InputError("", where, what);
  };
  const std::size_t n = g.positions.size();
  if (n == 0) fail("positions", "the mesh has no vertices");
  if (n > std::size_t(std::numeric_limits<std::uint32_t>::max()))
    fail("positions", "the mesh has more than 2^32 - 1 vertices");
  const auto finite = [](const auto& v) {
    for (int k = 0; k < v.length(); ++k)
      if (!std::isfinite(v[k])) return false;
    return true;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(g.positions[i])) fail("positions[" + std::to_string(i) + "]", "is not finite");
  if (!g.normals.empty()) {
    if (g.normals.size() != n)
      fail("normals", std::to_string(g.normals.size()) + " normals for " + std::to_string(n) +
                          " vertices; give one per vertex, or none");
    for (std::size_t i = 0; i < n; ++i)
      if (!finite(g.normals[i])) fail("normals[" + std::to_string(i) + "]", "is not finite");
  }
  if (!g.colors.empty()) {
    if (g.colors.size() != n)
      fail("colors", std::to_string(g.colors.size()) + " colours for " + std::to_string(n) +
                         " vertices; give one per vertex, or none");
    for (std::size_t i = 0; i < n; ++i)
      if (!finite(g.colors[i])) fail("colors[" + std::to_string(i) + "]", "is not finite");
  }
  if (g.mode != 4 && g.mode != 5 && g.mode != 6)
    fail("mode", std::to_string(g.mode) +
                     " is not a triangle mode; use 4 (TRIANGLES), 5 (TRIANGLE_STRIP) or "
                     "6 (TRIANGLE_FAN)");
  const std::size_t elements = g.indices.empty() ? n : g.indices.size();
  if (elements < 3 || (g.mode == 4 && elements % 3 != 0))
    fail(g.indices.empty() ? "positions" : "indices",
         "has " + std::to_string(elements) + " elements; " +
             (g.mode == 4 ? "triangles need a multiple of 3 (at least 3)"
                          : "a strip or fan needs at least 3"));
  if (!g.polygonCounts.empty()) {
    if (g.mode != 4)
      fail("polygonCounts", "polygons are stored as fan triangles: they need mode 4 (TRIANGLES)");
    std::size_t fanElements = 0;
    for (std::size_t k = 0; k < g.polygonCounts.size(); ++k) {
      if (g.polygonCounts[k] < 3)
        fail("polygonCounts[" + std::to_string(k) + "]", "a polygon needs at least 3 vertices");
      fanElements += 3 * (std::size_t(g.polygonCounts[k]) - 2);
    }
    if (fanElements != elements)
      fail("polygonCounts", "the polygons' fans have " + std::to_string(fanElements) +
                                " elements, the mesh " + std::to_string(elements));
  }
  for (std::size_t i = 0; i < g.indices.size(); ++i)
    if (g.indices[i] >= n)
      fail("indices[" + std::to_string(i) + "]",
           "is " + std::to_string(g.indices[i]) + ", past the " + std::to_string(n) + " vertices");

  MeshData m;
  m.positions = g.positions;
  m.normals = g.normals;
  m.colorsRgba = g.colors;
  m.indices = g.indices;
  m.mode = g.mode;
  m.polygonCounts = g.polygonCounts;
  const std::string name = g.name.empty() ? "mesh" : g.name;
  return buildScene(name, m, json(), framingOf(m.positions), common, "shadelab scene wrap");
}

}  // namespace shadelab::generate
