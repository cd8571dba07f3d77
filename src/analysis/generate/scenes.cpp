#include "src/analysis/generate/scenes.h"

#include <algorithm>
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

// The triangle mesh of a kind, in world space, before it becomes glTF.
struct MeshData {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::dvec3> colors;  // COLOR_0, empty = none
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> polygonCounts;  // the polygons extension, empty = none
};

// What the camera and the default lights are fitted to.
struct Framing {
  glm::dvec3 center{0.0};
  double radius = 1.0;
  std::optional<glm::dvec3> cameraPosition;  // the kind's own default, else on +Z
  std::vector<LightSpec> defaultLights;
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

void addLights(GltfWriter& writer, const LightsSpec& spec, const Framing& framing) {
  if (spec.none) return;
  const std::vector<LightSpec>& lights = spec.lights.empty() ? framing.defaultLights : spec.lights;
  const glm::dvec3 attenuation = spec.attenuation.value_or(glm::dvec3(1.0, 0.0, 0.0));
  if (!(attenuation.x >= 0.0 && attenuation.y >= 0.0 && attenuation.z >= 0.0) ||
      attenuation == glm::dvec3(0.0))
    badOption("--light-attenuation", "k0, k1, k2 must be >= 0 and not all zero; write K0,K1,K2, e.g. 1,0,0");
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

// Assembles the whole asset around one mesh.
json buildScene(const std::string& kind, const MeshData& mesh, const json& surface, const Framing& framing,
                const CommonOptions& common) {
  SHADELAB_CHECK(!mesh.positions.empty());
  SHADELAB_CHECK_EQ(mesh.positions.size(), mesh.normals.size());
  SHADELAB_CHECK(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
  SHADELAB_CHECK_EQ(mesh.indices.size() % 3, std::size_t(0));
  validateMaterial(common.material);
  validateFog(common.state.fog);

  GltfWriter writer("shadelab scene " + kind);
  const bool hasColors = !mesh.colors.empty();
  SceneState state = common.state;
  // Vertex colours with a fixed-function material show only through colorMaterial (§3).
  if (hasColors && state.lighting && !common.colorMaterialExplicit)
    state.colorMaterial = ColorMaterial{true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};

  json attributes = {{"POSITION", writer.addPositions(mesh.positions)},
                     {"NORMAL", writer.addNormals(mesh.normals)}};
  if (hasColors) attributes["COLOR_0"] = writer.addColors(mesh.colors);
  json primitive = {{"attributes", attributes},
                    {"indices", writer.addIndices(mesh.indices)},
                    {"material", writer.addMaterial(materialJson(common.material, hasColors))},
                    {"mode", 4}};
  if (!mesh.polygonCounts.empty())
    primitive["extensions"] = {
        {kFixedFunctionExtension, {{"polygons", writer.addScalarUints(mesh.polygonCounts)}}}};
  const int meshIndex = writer.addMesh({{"name", kind}, {"primitives", json::array({primitive})}});
  json object = {{"name", kind}, {"mesh", meshIndex}};
  if (!surface.is_null()) object["extensions"] = {{kFixedFunctionExtension, {{"surface", surface}}}};
  writer.addNode(object);

  addCamera(writer, common.camera, framing);
  addLights(writer, common.lights, framing);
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
  static const std::vector<std::string> kinds = {"sphere", "grid", "polygon", "tvertex", "strip", "receding"};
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

}  // namespace shadelab::generate
