#include "src/analysis/suite/corpus.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>

#include "src/analysis/generate/scenes.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::suite {

namespace {

using generate::CommonOptions;
using generate::LightSpec;
using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kCaselistFile = "caselist.txt";
constexpr const char* kCasesFolder = "cases";

// ---- what every case shares ----

// A lit, specular material with a distinct back diffuse, lights dimmer than white so that a
// few of them together rarely saturate, and GL's state otherwise. Vertex colours are never
// switched on implicitly: each case says its colour material.
CommonOptions baseOptions() {
  CommonOptions c;
  c.lights.ambient = {0.05, 0.05, 0.05, 1.0};
  c.lights.diffuse = {0.65, 0.6, 0.55, 1.0};
  c.lights.specular = {0.6, 0.6, 0.6, 1.0};
  c.material.front = MaterialFace{
      {0.25, 0.2, 0.2, 1.0}, {0.7, 0.55, 0.4, 1.0}, {0.5, 0.5, 0.5, 1.0}, {0.0, 0.0, 0.0, 1.0}, 10.0};
  c.material.backDiffuse = glm::dvec4(0.25, 0.45, 0.75, 1.0);
  c.state.lightModelAmbient = {0.12, 0.12, 0.12, 1.0};
  c.state.specular = SpecularModel::Blinn;
  c.state.normalize = true;
  c.state.provokingVertex = ProvokingVertex::Last;
  c.state.background = {0.04, 0.04, 0.08};
  c.colorMaterialExplicit = true;
  c.camera.zfar = 50.0;  // a finite far plane: glFrustum has no infinite one
  return c;
}

LightSpec directional(const glm::dvec3& travel) {
  LightSpec l;
  l.type = LightType::Directional;
  l.direction = travel;
  return l;
}

LightSpec point(const glm::dvec3& position) {
  LightSpec l;
  l.type = LightType::Point;
  l.position = position;
  return l;
}

LightSpec spot(const glm::dvec3& position, const glm::dvec3& target, double exponent, double cutoffDegrees) {
  LightSpec l;
  l.type = LightType::Spot;
  l.position = position;
  l.direction = target - position;
  l.spotExponent = exponent;
  l.spotCutoffDegrees = cutoffDegrees;
  return l;
}

Fog fogOf(FogMode mode, double start, double end, double density) {
  Fog f;
  f.mode = mode;
  f.color = {0.55, 0.6, 0.7};
  f.start = start;
  f.end = end;
  f.density = density;
  return f;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// ---- the arch: the core's and several groups' geometry ----

// z = kArchHeight (1 - x^2) over x in [-1, 1], y in [-kArchHalfY, kArchHalfY]: curved along x
// only, so each grid cell is a planar quad (the polygons extension needs planar polygons).
// The vertex normals lean along y as well, as a dome's do, so Gouraud shading varies in both
// directions; the vertex colours vary over it so every colour material mode shows.
constexpr double kArchHeight = 0.6;
constexpr double kArchHalfY = 0.75;

enum class Primitive { Triangles, Strip, Fan, Polygons };

glm::dvec3 archPoint(double x, double y) {
  return {x, y, kArchHeight * (1.0 - x * x)};
}
glm::dvec3 archNormal(double x, double y) {
  return glm::normalize(glm::dvec3(2.0 * kArchHeight * x, 0.5 * y, 1.0));
}
glm::dvec4 archColor(double x, double y) {
  return {0.55 + 0.4 * x, 0.5 + 0.6 * y, 0.6 - 0.3 * x, 1.0};
}

generate::MeshGeometry archMesh(Primitive primitive) {
  generate::MeshGeometry g;
  g.name = "arch";
  const auto add = [&g](double x, double y) {
    g.positions.push_back(archPoint(x, y));
    g.normals.push_back(archNormal(x, y));
    g.colors.push_back(archColor(x, y));
    return std::uint32_t(g.positions.size() - 1);
  };
  if (primitive == Primitive::Strip) {
    // One strip along x: top, bottom, top, bottom, ... (GL §2.6.1), every triangle
    // counter-clockwise as the strip's alternation prescribes.
    const int columns = 16;
    for (int i = 0; i <= columns; ++i) {
      const double x = -1.0 + 2.0 * i / columns;
      add(x, kArchHalfY);
      add(x, -kArchHalfY);
    }
    g.mode = 5;
    return g;
  }
  const int nx = 6, ny = 4;
  const auto xAt = [](int i) { return -1.0 + 2.0 * i / nx; };
  const auto yAt = [](int j) { return kArchHalfY * (-1.0 + 2.0 * j / ny); };
  if (primitive == Primitive::Fan) {
    // The centre, then the rim of the grid counter-clockwise, closed on its first vertex.
    g.indices.push_back(add(0.0, 0.0));
    std::vector<std::uint32_t> rim;
    for (int i = 0; i <= nx; ++i) rim.push_back(add(xAt(i), yAt(0)));
    for (int j = 1; j <= ny; ++j) rim.push_back(add(xAt(nx), yAt(j)));
    for (int i = nx - 1; i >= 0; --i) rim.push_back(add(xAt(i), yAt(ny)));
    for (int j = ny - 1; j >= 1; --j) rim.push_back(add(xAt(0), yAt(j)));
    g.indices.insert(g.indices.end(), rim.begin(), rim.end());
    g.indices.push_back(rim.front());
    g.mode = 6;
    return g;
  }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) add(xAt(i), yAt(j));
  const auto at = [](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      g.indices.insert(g.indices.end(), {a, b, c, a, c, d});
      if (primitive == Primitive::Polygons) g.polygonCounts.push_back(4);
    }
  return g;
}

// The arch's camera: above and to the right of its front, looking at its middle.
void archCamera(CommonOptions& c, bool ortho) {
  c.camera.position = glm::dvec3(0.25, 0.45, 2.6);
  c.camera.lookAt = glm::dvec3(0.0, 0.0, 0.25);
  if (ortho) c.camera.orthoMag = glm::dvec2(1.1, 1.1);
}

// Seen from the back: the arch turned 120 degrees about Y, so the camera sees its back faces
// and, near one edge where the arch is steep, front faces. The lights stand up and to the
// left, where both the front and this back side face them.
constexpr double kBackTurnDegrees = 120.0;
const glm::dvec3 kKeyTravel{0.35, -0.45, -1.0};
const glm::dvec3 kKeyPosition{-0.9, 1.0, 1.4};
const glm::dvec3 kSpotPosition{-0.7, 0.9, 1.8};
const glm::dvec3 kArchCentre{0.0, 0.0, 0.3};

// ---- the core ----

enum CoreAxis { kLight, kAtten, kViewer, kSides, kColor, kNormals, kFog, kShade, kProvoking, kPrim, kProj };

const std::vector<CorpusAxis>& coreAxesTable() {
  static const std::vector<CorpusAxis> axes = {
      {"light",
       {"directional", "point", "spot-exp0-cutoff90", "spot-exp20-cutoff25", "spot-exp128-cutoff60"}},
      {"attenuation", {"atten-const", "atten-linear", "atten-quadratic"}},
      {"viewer", {"viewer-infinite", "viewer-local"}},
      {"sides", {"front", "back-twoside"}},
      {"colormaterial", {"cm-off", "cm-ambient", "cm-diffuse", "cm-specular", "cm-emission", "cm-ambdiff"}},
      {"normals", {"unit-normals", "scaled-normalize", "scaled-raw"}},
      {"fog", {"fog-none", "fog-linear", "fog-exp", "fog-exp2"}},
      {"shade", {"flat", "smooth"}},
      {"provoking", {"pv-last", "pv-first"}},
      {"primitive", {"triangles", "strip", "fan", "polygons"}},
      {"projection", {"persp", "ortho"}},
  };
  return axes;
}

const ColorMaterialMode kColorModes[] = {ColorMaterialMode::Ambient, ColorMaterialMode::Diffuse,
                                         ColorMaterialMode::Specular, ColorMaterialMode::Emission,
                                         ColorMaterialMode::AmbientAndDiffuse};

glm::dvec3 attenuationOf(int value) {
  switch (value) {
    case 1: return {0.3, 0.45, 0.0};
    case 2: return {0.4, 0.0, 0.3};
    default: return {1.0, 0.0, 0.0};
  }
}

CorpusCase coreCase(const DesignRow& row) {
  CommonOptions c = baseOptions();
  archCamera(c, row[kProj] == 1);
  switch (row[kLight]) {
    case 0: c.lights.lights = {directional(kKeyTravel)}; break;
    case 1: c.lights.lights = {point(kKeyPosition)}; break;
    case 2: c.lights.lights = {spot(kSpotPosition, kArchCentre, 0.0, 90.0)}; break;
    case 3: c.lights.lights = {spot(kSpotPosition, kArchCentre, 20.0, 25.0)}; break;
    default: c.lights.lights = {spot(kSpotPosition, kArchCentre, 128.0, 60.0)}; break;
  }
  c.lights.attenuation = attenuationOf(row[kAtten]);
  c.state.localViewer = row[kViewer] == 1;
  if (row[kSides] == 1) {
    c.transform.rotationDegrees.y = kBackTurnDegrees;
    c.material.doubleSided = true;
    c.state.twoSide = true;
  }
  if (row[kColor] > 0)
    c.state.colorMaterial = ColorMaterial{true, Face::FrontAndBack, kColorModes[row[kColor] - 1]};
  // GL_NORMALIZE on a non-uniform scale; off on a uniform one, so the normals come out
  // 1 / 0.7 long and light too brightly, as GL draws them.
  if (row[kNormals] == 1) c.transform.scale = {1.3, 0.8, 0.7};
  if (row[kNormals] == 2) c.transform.scale = glm::dvec3(0.7);
  c.state.normalize = row[kNormals] == 1;
  switch (row[kFog]) {
    case 1: c.state.fog = fogOf(FogMode::Linear, 1.6, 4.0, 0.0); break;
    case 2: c.state.fog = fogOf(FogMode::Exp, 0.0, 1.0, 0.35); break;
    case 3: c.state.fog = fogOf(FogMode::Exp2, 0.0, 1.0, 0.35); break;
    default: break;
  }
  c.state.provokingVertex = row[kProvoking] == 1 ? ProvokingVertex::First : ProvokingVertex::Last;

  CorpusCase k;
  k.group = "core";
  k.name = "core";
  for (std::size_t a = 0; a < row.size(); ++a) k.name += "." + coreAxesTable()[a].values[row[a]];
  k.method = row[kShade] == 0 ? "flat" : "gouraud";
  k.gltf = generate::makeMeshScene(archMesh(Primitive(row[kPrim])), c);
  k.core = row;
  return k;
}

// ---- the groups ----

CorpusCase makeCase(const std::string& name, const std::string& method, json gltf, int width = 64,
                    int height = 64) {
  CorpusCase k;
  k.name = name;
  k.group = name.substr(0, name.find('.'));
  k.method = method;
  k.width = width;
  k.height = height;
  k.gltf = std::move(gltf);
  return k;
}

const char* const kMethods[] = {"flat", "gouraud"};

// A plane of 8 x 8 cells facing +Z, two units across.
json gridScene(const CommonOptions& c, int cells = 8, double size = 2.0) {
  generate::GridOptions g;
  g.cellsU = g.cellsV = cells;
  g.size = glm::dvec2(size);
  return generate::makeGridScene(g, c);
}

json sphereScene(const CommonOptions& c, int segments = 24, int rings = 12, double radius = 1.0) {
  generate::SphereOptions s;
  s.segments = segments;
  s.rings = rings;
  s.radius = radius;
  return generate::makeSphereScene(s, c);
}

// Spot exponent x cutoff (GL §2.14.1: the spotlight effect), the spot straight above a plane,
// its axis meeting the plane between vertices so no vertex sits on the axis.
void spotGroup(std::vector<CorpusCase>& out) {
  for (double exponent : {0.0, 1.0, 20.0, 128.0})
    for (double cutoff : {0.0, 10.0, 25.0, 45.0, 90.0})
      for (const char* method : kMethods) {
        CommonOptions c = baseOptions();
        const glm::dvec3 hit(0.13, 0.07, 0.0);
        c.lights.lights = {spot(hit + glm::dvec3(0.0, 0.0, 1.2), hit, exponent, cutoff)};
        out.push_back(makeCase("spot.exp" + fmt(exponent) + ".cutoff" + fmt(cutoff) + "." + method, method,
                               gridScene(c)));
      }
}

// Light type x attenuation x local viewer on a sphere (GL §2.14.1: attenuation applies to
// positional lights only; a directional light ignores it).
void attenuationGroup(std::vector<CorpusCase>& out) {
  const std::pair<const char*, glm::dvec3> attenuations[] = {{"const", {1.0, 0.0, 0.0}},
                                                             {"linear", {0.2, 0.6, 0.0}},
                                                             {"quadratic", {0.3, 0.0, 0.5}},
                                                             {"mixed", {0.5, 0.3, 0.2}}};
  const glm::dvec3 position(1.2, 1.0, 1.5);
  int n = 0;
  for (const char* type : {"directional", "point", "spot"})
    for (const auto& [attenName, attenuation] : attenuations)
      for (bool local : {false, true}) {
        CommonOptions c = baseOptions();
        const std::string t = type;
        c.lights.lights = {t == "directional" ? directional(-position)
                           : t == "point"     ? point(position)
                                              : spot(position, glm::dvec3(0.0), 5.0, 40.0)};
        c.lights.attenuation = attenuation;
        c.state.localViewer = local;
        const char* method = kMethods[n++ % 2];
        out.push_back(makeCase(std::string("atten.") + type + "." + attenName + "." +
                                   (local ? "viewer-local" : "viewer-infinite") + "." + method,
                               method, sphereScene(c)));
      }
}

// Fog mode x fog distance x projection (GL §3.10) over a floor receding from the camera.
void fogGroup(std::vector<CorpusCase>& out) {
  const std::pair<const char*, Fog> fogs[] = {{"linear", fogOf(FogMode::Linear, 1.0, 30.0, 0.0)},
                                              {"exp", fogOf(FogMode::Exp, 0.0, 1.0, 0.08)},
                                              {"exp2", fogOf(FogMode::Exp2, 0.0, 1.0, 0.06)}};
  for (const auto& [fogName, fog] : fogs)
    for (FogDistance distance : {FogDistance::EyePlane, FogDistance::Radial})
      for (bool ortho : {false, true})
        for (const char* method : kMethods) {
          CommonOptions c = baseOptions();
          c.state.fog = fog;
          c.state.fog.distance = distance;
          c.state.colorMaterial =
              ColorMaterial{true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
          c.lights.lights = {directional({0.3, -1.0, -0.5})};
          c.camera.position = glm::dvec3(0.0, 2.5, 2.0);
          c.camera.lookAt = glm::dvec3(0.0, 0.0, -8.0);
          c.camera.zfar = 60.0;
          if (ortho) c.camera.orthoMag = glm::dvec2(5.0, 5.0);
          generate::RecedingOptions r;
          r.cellsAlong = 20;
          out.push_back(makeCase(std::string("fog.") + fogName + "." +
                                     (distance == FogDistance::Radial ? "radial" : "eye-plane") + "." +
                                     (ortho ? "ortho" : "persp") + "." + method,
                                 method, generate::makeRecedingScene(r, c), 96, 64));
        }
}

// Colour material mode x face (GL §2.14.3), two-sided lighting, seen from the front and from
// the back.
void colorMaterialGroup(std::vector<CorpusCase>& out) {
  const Face faces[] = {Face::Front, Face::Back, Face::FrontAndBack};
  for (ColorMaterialMode mode : kColorModes)
    for (Face face : faces)
      for (bool back : {false, true}) {
        CommonOptions c = baseOptions();
        archCamera(c, false);
        c.lights.lights = {point(kKeyPosition)};
        c.material.doubleSided = true;
        c.state.twoSide = true;
        c.state.colorMaterial = ColorMaterial{true, face, mode};
        if (back) c.transform.rotationDegrees.y = kBackTurnDegrees;
        std::string modeName = colorMaterialModeName(mode), faceName = shadelab::faceName(face);
        std::replace(modeName.begin(), modeName.end(), '_', '-');
        std::replace(faceName.begin(), faceName.end(), '_', '-');
        out.push_back(makeCase("colormaterial." + modeName + ".face-" + faceName + ".twoside." +
                                   (back ? "seen-back" : "seen-front") + ".gouraud",
                               "gouraud", generate::makeMeshScene(archMesh(Primitive::Triangles), c)));
      }
}

// Primitive type (GL §2.6.1) x provoking vertex (GL §2.14.7) x shade model, lit and unlit: the
// flat-shaded colour comes from the provoking vertex, which differs between the types.
void primitiveGroup(std::vector<CorpusCase>& out) {
  const char* const prims[] = {"triangles", "strip", "fan", "polygons", "hexagon"};
  for (int p = 0; p < 5; ++p)
    for (bool first : {false, true})
      for (bool lit : {true, false})
        for (const char* method : kMethods) {
          CommonOptions c = baseOptions();
          c.lights.lights = {point(kKeyPosition)};
          c.state.lighting = lit;
          c.state.colorMaterial =
              ColorMaterial{true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
          c.state.provokingVertex = first ? ProvokingVertex::First : ProvokingVertex::Last;
          json gltf;
          if (p < 4) {
            archCamera(c, false);
            gltf = generate::makeMeshScene(archMesh(Primitive(p)), c);
          } else {
            generate::PolygonOptions o;
            o.sides = 6;
            o.values = {1.0, 0.1, 0.7, 0.3, 0.9, 0.0};
            gltf = generate::makePolygonScene(o, c);
          }
          out.push_back(makeCase(std::string("prim.") + prims[p] + "." + (first ? "pv-first" : "pv-last") +
                                     "." + (lit ? "lit" : "unlit") + "." + method,
                                 method, std::move(gltf)));
        }
}

// Facing x light type x shade model (GL §2.14.1 two-sided lighting, §3.5.1 culling): the arch
// seen from the back, one-sided (its back faces culled), double-sided with one-sided lighting
// (back faces lit as front faces, with the front normal), and two-sided lighting (the back
// material, the normal reversed); and seen from the front with two-sided lighting on. A key
// light on the camera's side and a second light on the far side make every one of them differ:
// the far light reaches the back faces only through the unreversed normal. (Kept out of the
// core: culled and one-side-lit back faces would hide most of what the core's other axes set.)
void sidesGroup(std::vector<CorpusCase>& out) {
  const char* const sides[] = {"back-culled", "back-oneside", "back-twoside", "front-twoside"};
  for (int side = 0; side < 4; ++side)
    for (const char* type : {"directional", "point", "spot"})
      for (const char* method : kMethods) {
        CommonOptions c = baseOptions();
        archCamera(c, false);
        const std::string t = type;
        // The far light stands behind the turned arch's front side.
        const glm::dvec3 farPosition(1.8, 0.6, -1.2);
        c.lights.lights = {t == "directional" ? directional(kKeyTravel)
                           : t == "point"     ? point(kKeyPosition)
                                              : spot(kSpotPosition, kArchCentre, 4.0, 50.0),
                           point(farPosition)};
        if (side < 3) c.transform.rotationDegrees.y = kBackTurnDegrees;
        c.material.doubleSided = side > 0;
        c.state.twoSide = side >= 2;
        out.push_back(makeCase(std::string("sides.") + sides[side] + "." + type + "." + method, method,
                               generate::makeMeshScene(archMesh(Primitive::Triangles), c)));
      }
}

// Scale x GL_NORMALIZE (GL §2.11.3) on a sphere: without it a scaled model's normals keep the
// length the inverse transpose gives them.
void normalsGroup(std::vector<CorpusCase>& out) {
  const std::pair<const char*, glm::dvec3> scales[] = {
      {"uniform0.5", glm::dvec3(0.5)}, {"uniform2", glm::dvec3(2.0)}, {"nonuniform", {1.6, 1.0, 0.6}}};
  for (const auto& [scaleName, scale] : scales)
    for (bool normalize : {true, false})
      for (const char* method : kMethods) {
        CommonOptions c = baseOptions();
        c.lights.lights = {directional(kKeyTravel)};
        c.transform.scale = scale;
        c.state.normalize = normalize;
        out.push_back(makeCase(std::string("normals.scale-") + scaleName + "." +
                                   (normalize ? "normalize" : "raw") + "." + method,
                               method, sphereScene(c)));
      }
}

// The cases that break implementations, one each (in both shade models where the two differ).
void extremeGroup(std::vector<CorpusCase>& out) {
  const auto both = [&out](const std::string& name, const std::function<json()>& make) {
    for (const char* method : kMethods) out.push_back(makeCase(name + "." + method, method, make()));
  };
  // Light at 1.1 degrees above the plane: n . l near 0, the specular half vector near the plane.
  both("extreme.grazing.directional", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {directional({1.0, 0.2, -0.02})};
    return gridScene(c);
  });
  both("extreme.grazing.point", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({-1.3, 0.1, 0.04})};
    return gridScene(c);
  });
  for (double shininess : {0.0, 128.0})
    both("extreme.shininess" + fmt(shininess), [shininess] {
      CommonOptions c = baseOptions();
      c.material.front.shininess = shininess;
      c.material.front.specular = {0.6, 0.6, 0.6, 1.0};
      c.lights.lights = {directional(kKeyTravel)};
      c.state.localViewer = true;
      return sphereScene(c, 48, 24);
    });
  // Triangles far smaller than a pixel, and slivers 200 times longer than they are high.
  both("extreme.tiny-triangles", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point(kKeyPosition)};
    return gridScene(c, 96);
  });
  both("extreme.tiny-object", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {directional(kKeyTravel)};
    c.camera.position = glm::dvec3(0.0, 0.0, 1.5);
    return sphereScene(c, 12, 6, 0.02);
  });
  both("extreme.sliver-triangles", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point(kKeyPosition)};
    generate::GridOptions g;
    g.cellsU = 1;
    g.cellsV = 200;
    g.rotateDegrees = {0.0, 0.0, 17.0};
    return generate::makeGridScene(g, c);
  });
  // Far from the origin: the modelview carries a large translation, the eye-space numbers are
  // small; float32 vertex arithmetic loses the low bits of the object coordinates.
  for (double far : {1e3, 1e4})
    both("extreme.far-from-origin." + fmt(far), [far] {
      CommonOptions c = baseOptions();
      const glm::dvec3 t(far, -0.5 * far, -far);
      c.transform.translation = t;
      c.lights.lights = {point(t + kKeyPosition)};
      return sphereScene(c);
    });
  // A near plane 1e-3 from the eye: a floor passing under the camera is clipped by it.
  both("extreme.near-plane.floor", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.0, 1.0, -3.0})};
    c.state.colorMaterial = ColorMaterial{true, Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse};
    c.camera.position = glm::dvec3(0.0, 0.3, -2.0);
    c.camera.lookAt = glm::dvec3(0.0, 0.0, -20.0);
    c.camera.znear = 1e-3;
    generate::RecedingOptions r;
    r.cellsAlong = 20;
    return generate::makeRecedingScene(r, c);
  });
  both("extreme.near-plane.close-object", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({-0.02, 0.03, 0.05})};
    c.camera.position = glm::dvec3(0.0, 0.0, 0.03);
    c.camera.znear = 1e-3;
    return sphereScene(c, 24, 12, 0.01);
  });
  // GL's guaranteed maximum of 8 lights, every type.
  both("extreme.lights8", [] {
    CommonOptions c = baseOptions();
    c.lights.diffuse = {0.3, 0.28, 0.25, 1.0};
    c.lights.specular = {0.3, 0.3, 0.3, 1.0};
    c.lights.lights = {directional({0.35, -0.45, -1.0}),
                       directional({-0.8, 0.1, -0.5}),
                       directional({0.0, 1.0, -0.3}),
                       point({1.5, 0.0, 1.0}),
                       point({-1.2, -1.2, 1.2}),
                       point({0.0, 1.6, 0.8}),
                       spot({0.0, 0.0, 2.5}, glm::dvec3(0.0), 10.0, 30.0),
                       spot({-1.5, 1.5, 1.5}, glm::dvec3(0.0), 2.0, 20.0)};
    return sphereScene(c);
  });
  // Area lights as GL draws them: their m x n point-light emulation, up to 8 lights.
  both("extreme.area-light.2x2", [] {
    CommonOptions c = baseOptions();
    c.areaLights = {generate::AreaLightSpec{{0.4, 0.3, 1.0}, {1.0, 1.0}, {2, 2}}};
    return gridScene(c);
  });
  both("extreme.area-light.2x4", [] {
    CommonOptions c = baseOptions();
    c.areaLights = {generate::AreaLightSpec{{-0.3, 0.5, 0.8}, {0.6, 1.2}, {2, 4}}};
    return gridScene(c);
  });
  both("extreme.area-light.2x2.point4", [] {
    CommonOptions c = baseOptions();
    c.lights.diffuse = {0.4, 0.4, 0.4, 1.0};
    c.lights.lights = {point({1.0, 1.0, 1.0}), point({-1.0, 1.0, 1.0}), point({1.0, -1.0, 1.0}),
                       point({-1.0, -1.0, 1.0})};
    c.areaLights = {generate::AreaLightSpec{{0.0, 0.0, 1.2}, {0.8, 0.8}, {2, 2}}};
    return sphereScene(c);
  });
  // A light inside the sphere (every outside face turned away from it: ambient only), behind
  // a plane, and in the plane itself between its vertices (n . l = 0 at every vertex).
  both("extreme.light-inside.sphere", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.05, 0.03, 0.02})};
    return sphereScene(c);
  });
  both("extreme.light-inside.sphere.twoside", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.05, 0.03, 0.02})};
    c.material.doubleSided = true;
    c.state.twoSide = true;
    return sphereScene(c);
  });
  both("extreme.light-behind.grid", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.13, 0.07, -1e-3})};
    return gridScene(c);
  });
  both("extreme.light-in-plane.grid", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.13, 0.07, 0.0})};
    return gridScene(c);
  });
  // Attenuation with no constant term, the light close to the surface: it saturates.
  both("extreme.atten-quadratic-only.close", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.13, 0.07, 0.3})};
    c.lights.attenuation = glm::dvec3(0.0, 0.0, 1.0);
    return gridScene(c);
  });
  both("extreme.lighting-off", [] {
    CommonOptions c = baseOptions();
    c.state.lighting = false;
    return sphereScene(c);
  });
  both("extreme.no-lights.emission", [] {
    CommonOptions c = baseOptions();
    c.lights.none = true;
    c.material.front.emission = {0.3, 0.1, 0.4, 1.0};
    return sphereScene(c);
  });
  both("extreme.local-viewer.close", [] {
    CommonOptions c = baseOptions();
    c.lights.lights = {point({0.0, 0.0, 0.6})};
    c.state.localViewer = true;
    c.material.front.shininess = 64.0;
    c.camera.position = glm::dvec3(0.0, 0.0, 0.5);
    c.camera.yfovDegrees = 100.0;
    return gridScene(c, 16);
  });
}

bool validVersion(const std::string& v) {
  return isValidCaseName(v) && v.size() <= 64;
}

}  // namespace

const std::vector<CorpusAxis>& coreAxes() {
  return coreAxesTable();
}

std::vector<DesignRow> coreDesign() {
  std::vector<int> sizes;
  for (const CorpusAxis& a : coreAxesTable()) sizes.push_back(int(a.values.size()));
  return pairwiseDesign(sizes);
}

bool isValidCaseName(const std::string& name) {
  if (name.empty()) return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '.' || ch == '_' || ch == '-';
    if (!ok) return false;
  }
  return true;
}

void validateCorpusOptions(const CorpusOptions& options) {
  if (!validVersion(options.version))
    throw InputError("", "--corpus-version",
                     "'" + options.version +
                         "': a corpus version is 1 to 64 letters, digits, '.', '_' or '-', e.g. 1 or 2b");
}

std::vector<CorpusCase> generateCorpus(const CorpusOptions& options) {
  validateCorpusOptions(options);
  std::vector<CorpusCase> cases;
  for (const DesignRow& row : coreDesign()) cases.push_back(coreCase(row));
  spotGroup(cases);
  attenuationGroup(cases);
  fogGroup(cases);
  sidesGroup(cases);
  colorMaterialGroup(cases);
  primitiveGroup(cases);
  normalsGroup(cases);
  extremeGroup(cases);
  std::set<std::string> names;
  for (CorpusCase& k : cases) {
    SHADELAB_CHECK(isValidCaseName(k.name));
    SHADELAB_CHECK(names.insert(k.name).second);
    json& asset = k.gltf["asset"];
    asset["generator"] = "shadelab suite generate";
    asset["extras"] = {{"shadelab_corpus_version", options.version}, {"shadelab_case", k.name}};
  }
  return cases;
}

std::string caseScenePath(const CorpusCase& c) {
  return std::string(kCasesFolder) + "/" + c.name + ".gltf";
}

std::string caseSceneText(const CorpusCase& c) {
  return c.gltf.dump(1) + "\n";
}

std::vector<SuiteCase> caselistOf(const std::vector<CorpusCase>& cases) {
  std::vector<SuiteCase> list;
  list.reserve(cases.size());
  for (const CorpusCase& c : cases) {
    SuiteCase s;
    s.name = c.name;
    s.scene = caseScenePath(c);
    s.width = c.width;
    s.height = c.height;
    s.method = c.method;
    list.push_back(s);
  }
  return list;
}

void checkCorpusFolder(const std::string& dir) {
  std::error_code ec;
  const fs::path root(dir);
  if (!fs::exists(root, ec)) return;
  if (!fs::is_directory(root, ec))
    throw InputError(dir, "", "exists and is not a folder; give a new or empty folder, or an earlier corpus");
  if (fs::is_empty(root, ec)) return;
  const fs::path list = root / kCaselistFile;
  bool corpus = false;
  if (fs::is_regular_file(list, ec)) {
    try {
      corpus = !readCaselist(list.string()).corpusVersion.empty();
    } catch (const InputError&) {
      corpus = false;
    }
  }
  if (!corpus)
    throw InputError(
        dir, "",
        "is not empty and holds no corpus (no caselist.txt with a '# shadelab-corpus-version:' "
        "line); give a new or empty folder, or the folder of an earlier `shadelab suite generate`");
}

std::vector<CorpusCase> writeCorpus(const std::string& dir, const CorpusOptions& options) {
  checkCorpusFolder(dir);
  std::vector<CorpusCase> cases = generateCorpus(options);
  const fs::path root(dir), folder = root / kCasesFolder;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder.string(), "", "cannot create the folder: " + ec.message());
  std::set<std::string> written;
  for (const CorpusCase& c : cases) {
    writeTextFileAtomically((root / caseScenePath(c)).string(), caseSceneText(c));
    written.insert(c.name + ".gltf");
  }
  // An earlier corpus's cases that this one no longer has would otherwise linger beside it.
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().extension() == ".gltf" &&
        !written.count(e.path().filename().string()))
      stale.push_back(e.path());
  for (const fs::path& p : stale) fs::remove(p, ec);
  writeTextFileAtomically((root / kCaselistFile).string(),
                          formatCaselist(caselistOf(cases), options.version));
  return cases;
}

}  // namespace shadelab::suite
