#include "tests/oracle/oracle_scenes.h"

#include <cmath>

#include "tests/support/scene_builders.h"

namespace shadelab::oracle {

using namespace test;  // tests/support/scene_builders.h

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec4 smoothColor(const glm::dvec3& p) {
  return {0.5 + 0.45 * std::sin(1.7 * p.x + 0.3), 0.5 + 0.45 * std::sin(2.3 * p.y + 1.1 * p.z),
          0.5 + 0.45 * std::cos(0.9 * p.z - 1.3 * p.x), 1.0};
}

// A colour that changes from vertex to vertex, so flat shading shows which vertex provokes.
glm::dvec4 hashColor(std::uint32_t i) {
  std::uint32_t h = i * 2654435761u + 0x9e3779b9u;
  h ^= h >> 15;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  return {double(h & 0xff) / 255.0, double((h >> 8) & 0xff) / 255.0, double((h >> 16) & 0xff) / 255.0, 1.0};
}

Light directional(const std::string& name, const glm::dvec3& toLight, const glm::dvec3& diffuse,
                  const glm::dvec3& specular, const glm::dvec3& ambient = glm::dvec3(0.0)) {
  Light l;
  l.name = name;
  l.type = LightType::Directional;
  l.positionEye = glm::dvec4(glm::normalize(toLight), 0.0);
  l.diffuse = glm::dvec4(diffuse, 1.0);
  l.specular = glm::dvec4(specular, 1.0);
  l.ambient = glm::dvec4(ambient, 1.0);
  return l;
}

Light point(const std::string& name, const glm::dvec3& pEye, const glm::dvec3& diffuse,
            const glm::dvec3& specular, const glm::dvec3& attenuation,
            const glm::dvec3& ambient = glm::dvec3(0.0)) {
  Light l;
  l.name = name;
  l.type = LightType::Point;
  l.positionEye = glm::dvec4(pEye, 1.0);
  l.diffuse = glm::dvec4(diffuse, 1.0);
  l.specular = glm::dvec4(specular, 1.0);
  l.ambient = glm::dvec4(ambient, 1.0);
  l.attenuation = attenuation;
  return l;
}

Light spot(const std::string& name, const glm::dvec3& pEye, const glm::dvec3& targetEye, double cutoffDegrees,
           double exponent, const glm::dvec3& diffuse, const glm::dvec3& specular,
           const glm::dvec3& attenuation = {1.0, 0.0, 0.0}) {
  Light l = point(name, pEye, diffuse, specular, attenuation);
  l.type = LightType::Spot;
  l.spotDirectionEye = glm::normalize(targetEye - pEye);
  l.spotCutoffDegrees = cutoffDegrees;
  l.spotExponent = exponent;
  return l;
}

Material material(const std::string& name, const glm::dvec3& diffuse, const glm::dvec3& specular,
                  double shininess, const glm::dvec3& ambientScale = glm::dvec3(0.25),
                  const glm::dvec3& emission = glm::dvec3(0.0)) {
  Material m;
  m.name = name;
  m.hasExtension = true;
  m.front.diffuse = glm::dvec4(diffuse, 1.0);
  m.front.ambient = glm::dvec4(ambientScale * diffuse, 1.0);
  m.front.specular = glm::dvec4(specular, 1.0);
  m.front.emission = glm::dvec4(emission, 1.0);
  m.front.shininess = shininess;
  m.back = m.front;
  return m;
}

int addMaterial(Scene& scene, const Material& m) {
  scene.materials.push_back(m);
  return int(scene.materials.size()) - 1;
}

Mesh newMesh(const std::string& name, int material) {
  Mesh m;
  m.name = name;
  m.material = material;
  return m;
}

void addMesh(Scene& scene, Mesh mesh) {
  computeFacetNormals(mesh);
  scene.meshes.push_back(std::move(mesh));
}

// Drops the triangles whose centroid lies beyond `keepBelow` along `axis` from `center`: an
// opening through which the sphere's inside (its back faces) shows.
void cutOpen(Mesh& mesh, const glm::dvec3& center, const glm::dvec3& axis, double keepBelow) {
  std::vector<Triangle> kept;
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 c =
        (mesh.positionsEye[t.v[0]] + mesh.positionsEye[t.v[1]] + mesh.positionsEye[t.v[2]]) / 3.0;
    if (glm::dot(c - center, axis) < keepBelow) kept.push_back(t);
  }
  mesh.triangles = std::move(kept);
}

Scene baseScene() {
  Scene s;
  s.sourceFile = "(oracle scene built in code)";
  s.camera = oracleCamera();
  s.state.background = {0.05, 0.07, 0.1};
  return s;
}

// The receding floor most scenes stand on: y = -1.2, x in [-4, 4], z in [-2, -14].
void addFloor(Scene& scene, int material, int n, const ColorFunction& color = nullptr) {
  Mesh floor = newMesh("floor", material);
  appendGrid(floor, {-4.0, -1.2, -2.0}, {8.0, 0.0, 0.0}, {0.0, 0.0, -12.0}, n, n, color);
  addMesh(scene, std::move(floor));
}

OracleScene finish(std::string name, Scene scene) {
  return {std::move(name), std::move(scene), Viewport{320, 240}};
}

OracleScene directionalScene() {
  Scene s = baseScene();
  s.lights.push_back(directional("key", {-1.0, 1.5, 1.0}, {0.85, 0.8, 0.75}, {1.0, 1.0, 1.0}));
  s.lights.push_back(
      directional("fill", {1.5, -0.2, 0.6}, {0.15, 0.2, 0.45}, {0.3, 0.3, 0.5}, {0.05, 0.05, 0.05}));
  const int red = addMaterial(s, material("red", {0.8, 0.2, 0.15}, {0.6, 0.6, 0.6}, 40.0));
  const int gold = addMaterial(s, material("gold", {0.7, 0.55, 0.2}, {0.9, 0.8, 0.5}, 128.0));
  const int grey = addMaterial(s, material("grey", {0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}, 10.0));
  Mesh a = newMesh("sphere", red);
  appendSphere(a, {.center = {0.3, 0.0, -5.0},
                   .radius = 1.0,
                   .stacks = 24,
                   .slices = 48,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(a));
  Mesh b = newMesh("small sphere", gold);
  appendSphere(b, {.center = {-2.2, 0.4, -7.5},
                   .radius = 0.8,
                   .stacks = 16,
                   .slices = 32,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(b));
  addFloor(s, grey, 24);
  return finish("directional", std::move(s));
}

OracleScene pointAttenuationScene() {
  Scene s = baseScene();
  s.state.localViewer = true;
  s.state.lightModelAmbient = {0.1, 0.1, 0.1, 1.0};
  s.lights.push_back(point("constant", {-2.0, 1.5, -3.0}, {1.0, 0.9, 0.8}, {1.0, 1.0, 1.0}, {2.0, 0.0, 0.0},
                           {0.05, 0.05, 0.05}));
  s.lights.push_back(point("linear", {2.5, 1.0, -6.0}, {0.3, 0.9, 0.4}, {0.5, 1.0, 0.5}, {0.2, 0.35, 0.0}));
  s.lights.push_back(
      point("quadratic", {0.0, 0.3, -9.5}, {0.9, 0.3, 1.0}, {1.0, 0.5, 1.0}, {0.5, 0.0, 0.15}));
  const int white = addMaterial(s, material("white", {0.8, 0.8, 0.8}, {0.7, 0.7, 0.7}, 25.0));
  const int floorMat = addMaterial(s, material("floor", {0.6, 0.6, 0.55}, {0.4, 0.4, 0.4}, 60.0));
  Mesh a = newMesh("sphere", white);
  appendSphere(a, {.center = {0.0, -0.1, -6.0},
                   .radius = 1.0,
                   .stacks = 24,
                   .slices = 48,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(a));
  Mesh b = newMesh("far sphere", white);
  appendSphere(b, {.center = {-1.8, -0.3, -10.5},
                   .radius = 0.8,
                   .stacks = 16,
                   .slices = 32,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(b));
  addFloor(s, floorMat, 32);
  return finish("point_attenuation_local_viewer", std::move(s));
}

OracleScene spotScene() {
  Scene s = baseScene();
  s.state.lightModelAmbient = {0.05, 0.05, 0.05, 1.0};
  s.lights.push_back(
      spot("wide soft", {-1.5, 2.0, -5.0}, {-1.5, -1.2, -6.5}, 25.0, 0.0, {1.0, 0.8, 0.5}, {1.0, 1.0, 1.0}));
  s.lights.push_back(spot("narrow", {1.5, 2.5, -7.0}, {1.6, -1.2, -7.5}, 40.0, 30.0, {0.5, 0.7, 1.0},
                          {0.5, 0.7, 1.0}, {0.6, 0.05, 0.01}));
  s.lights.push_back(
      spot("cone 90", {0.0, 0.5, -2.0}, {0.0, -0.3, -6.0}, 90.0, 128.0, {0.9, 0.9, 0.9}, {0.5, 0.5, 0.5}));
  const int matte = addMaterial(s, material("matte", {0.8, 0.8, 0.8}, {0.3, 0.3, 0.3}, 8.0));
  const int shiny = addMaterial(s, material("shiny", {0.3, 0.6, 0.8}, {0.8, 0.8, 0.8}, 90.0));
  Mesh a = newMesh("sphere", shiny);
  appendSphere(a, {.center = {0.1, -0.3, -6.0},
                   .radius = 0.8,
                   .stacks = 20,
                   .slices = 40,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(a));
  addFloor(s, matte, 48);
  return finish("spot", std::move(s));
}

OracleScene twoSideScene() {
  Scene s = baseScene();
  s.state.twoSide = true;
  s.lights.push_back(directional("key", {-0.5, 1.0, 1.0}, {0.8, 0.8, 0.8}, {1.0, 1.0, 1.0}));
  s.lights.push_back(point("inside", {0.8, 0.2, -5.0}, {0.9, 0.6, 0.3}, {0.8, 0.8, 0.8}, {1.0, 0.1, 0.05}));
  Material open = material("open shell", {0.9, 0.5, 0.1}, {0.5, 0.5, 0.5}, 30.0);
  open.doubleSided = true;
  open.back.diffuse = {0.1, 0.4, 0.9, 1.0};
  open.back.ambient = {0.05, 0.1, 0.3, 1.0};
  open.back.specular = {0.9, 0.9, 0.2, 1.0};
  open.back.shininess = 12.0;
  open.back.emission = {0.05, 0.0, 0.08, 1.0};
  const int openMat = addMaterial(s, open);
  Material culled = material("culled shell", {0.3, 0.8, 0.3}, {0.2, 0.2, 0.2}, 5.0);
  culled.back.diffuse = {1.0, 0.0, 1.0, 1.0};  // must never show: back faces are culled
  const int culledMat = addMaterial(s, culled);
  Material card = open;
  card.name = "back-facing card";
  const int cardMat = addMaterial(s, card);
  const int grey = addMaterial(s, material("grey", {0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, 0.0));

  Mesh a = newMesh("open double-sided sphere", openMat);
  const glm::dvec3 ca{0.8, 0.0, -5.5};
  appendSphere(a, {.center = ca, .radius = 1.1, .stacks = 24, .slices = 48, .style = SphereStyle::Unwelded});
  cutOpen(a, ca, glm::normalize(glm::dvec3(-0.3, 0.2, 1.0)), 0.45);
  addMesh(s, std::move(a));
  Mesh b = newMesh("open culled sphere", culledMat);
  const glm::dvec3 cb{-2.0, 0.2, -7.0};
  appendSphere(b, {.center = cb, .radius = 0.9, .stacks = 20, .slices = 40, .style = SphereStyle::Unwelded});
  cutOpen(b, cb, glm::normalize(glm::dvec3(0.4, 0.1, 1.0)), 0.3);
  addMesh(s, std::move(b));
  // A card whose front faces away from the viewer: seen only by its back.
  Mesh c = newMesh("card", cardMat);
  appendGrid(c, {-3.5, 1.6, -9.0}, {2.2, 0.0, 0.6}, {0.0, -2.0, -0.5}, 8, 8);
  addMesh(s, std::move(c));
  addFloor(s, grey, 20);
  return finish("two_side_culling", std::move(s));
}

OracleScene colorMaterialScene() {
  Scene s = baseScene();
  s.state.colorMaterial.enabled = true;
  s.state.colorMaterial.face = Face::FrontAndBack;
  s.state.colorMaterial.mode = ColorMaterialMode::Diffuse;
  s.lights.push_back(directional("key", {-1.0, 1.0, 1.2}, {0.9, 0.9, 0.9}, {1.0, 1.0, 1.0}));
  s.lights.push_back(point("warm", {2.0, 1.5, -4.0}, {0.5, 0.35, 0.2}, {0.5, 0.4, 0.3}, {1.0, 0.0, 0.03}));
  const int glossy =
      addMaterial(s, material("glossy", {0.5, 0.5, 0.5}, {0.7, 0.7, 0.7}, 50.0, glm::dvec3(0.4)));
  const int plain =
      addMaterial(s, material("plain (no vertex colours)", {0.2, 0.7, 0.3}, {0.1, 0.1, 0.1}, 5.0));
  Mesh a = newMesh("coloured sphere", glossy);
  appendSphere(a, {.center = {0.4, 0.0, -5.5},
                   .radius = 1.1,
                   .stacks = 24,
                   .slices = 48,
                   .style = SphereStyle::Unwelded,
                   .color = smoothColor});
  addMesh(s, std::move(a));
  Mesh b = newMesh("uncoloured sphere", plain);
  appendSphere(b, {.center = {-2.2, 0.2, -7.5},
                   .radius = 0.8,
                   .stacks = 16,
                   .slices = 32,
                   .style = SphereStyle::Unwelded});
  addMesh(s, std::move(b));
  addFloor(s, glossy, 24, smoothColor);
  return finish("color_material_diffuse", std::move(s));
}

// The plain-glTF rule (vertex colour drives ambient and diffuse of both faces) with two-sided
// lighting, so the back faces show it too.
OracleScene gltfVertexColorScene() {
  Scene s = baseScene();
  s.state.twoSide = true;
  s.lights.push_back(directional("key", {-0.6, 1.0, 1.0}, {0.8, 0.8, 0.8}, {0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}));
  s.lights.push_back(point("inside", {0.4, 0.1, -5.3}, {0.7, 0.7, 0.7}, {0.0, 0.0, 0.0}, {1.0, 0.2, 0.1}));
  Material m;  // no SHADELAB_fixed_function extension: glTF's material
  m.name = "gltf default";
  m.hasExtension = false;
  m.doubleSided = true;
  m.front.ambient = m.back.ambient = {1.0, 1.0, 1.0, 1.0};
  m.front.diffuse = m.back.diffuse = {1.0, 1.0, 1.0, 1.0};
  m.front.specular = m.back.specular = {0.0, 0.0, 0.0, 1.0};
  const int mat = addMaterial(s, m);
  Mesh a = newMesh("open vertex-coloured sphere", mat);
  const glm::dvec3 ca{0.3, 0.0, -5.5};
  appendSphere(a, {.center = ca,
                   .radius = 1.1,
                   .stacks = 24,
                   .slices = 48,
                   .style = SphereStyle::Unwelded,
                   .color = smoothColor});
  cutOpen(a, ca, glm::normalize(glm::dvec3(0.2, 0.3, 1.0)), 0.5);
  a.vertexColorDrivesMaterial = true;
  addMesh(s, std::move(a));
  Mesh f = newMesh("floor", mat);
  appendGrid(f, {-4.0, -1.2, -2.0}, {8.0, 0.0, 0.0}, {0.0, 0.0, -12.0}, 24, 24, smoothColor);
  f.vertexColorDrivesMaterial = true;
  addMesh(s, std::move(f));
  return finish("gltf_vertex_color_two_side", std::move(s));
}

// Colour material on the specular colour of front faces only, with two-sided lighting: the
// back faces keep their own material untouched by the vertex colours.
OracleScene colorMaterialSpecularScene() {
  Scene s = baseScene();
  s.state.twoSide = true;
  s.state.localViewer = true;
  s.state.colorMaterial.enabled = true;
  s.state.colorMaterial.face = Face::Front;
  s.state.colorMaterial.mode = ColorMaterialMode::Specular;
  s.lights.push_back(directional("key", {-0.8, 1.0, 1.0}, {0.7, 0.7, 0.7}, {1.0, 1.0, 1.0}));
  s.lights.push_back(point("rim", {1.5, 1.0, -4.0}, {0.4, 0.4, 0.6}, {1.0, 1.0, 1.0}, {1.0, 0.0, 0.05}));
  Material m = material("specular from colour", {0.4, 0.4, 0.45}, {1.0, 1.0, 1.0}, 20.0);
  m.doubleSided = true;
  m.back.diffuse = {0.7, 0.2, 0.2, 1.0};
  m.back.specular = {0.3, 0.3, 0.3, 1.0};
  m.back.shininess = 4.0;
  const int mat = addMaterial(s, m);
  Mesh a = newMesh("open sphere", mat);
  const glm::dvec3 ca{0.2, 0.0, -5.0};
  appendSphere(a, {.center = ca,
                   .radius = 1.1,
                   .stacks = 24,
                   .slices = 48,
                   .style = SphereStyle::Unwelded,
                   .color = smoothColor});
  cutOpen(a, ca, glm::normalize(glm::dvec3(-0.2, 0.4, 1.0)), 0.4);
  addMesh(s, std::move(a));
  addFloor(s, mat, 24, smoothColor);
  return finish("color_material_specular_front", std::move(s));
}

OracleScene unlitStripsFansScene() {
  Scene s = baseScene();
  s.state.lighting = false;
  const int plain = addMaterial(s, material("plain", {0.3, 0.5, 0.9}, {0.0, 0.0, 0.0}, 0.0));
  Material ds = material("double-sided", {0.9, 0.6, 0.2}, {0.0, 0.0, 0.0}, 0.0);
  ds.doubleSided = true;
  const int dsMat = addMaterial(s, ds);
  std::uint32_t counter = 1;
  auto hashed = [&counter](const glm::dvec3&) { return hashColor(counter++); };

  // A zig-zag strip receding in depth: vertices alternate left and right.
  Mesh strip = newMesh("strip", dsMat);
  std::vector<std::uint32_t> idx;
  for (int i = 0; i < 14; ++i) {
    const double z = -3.0 - 0.6 * i;
    const double x = (i % 2 == 0) ? -2.4 : -0.9;
    idx.push_back(addVertex(strip, {x, -1.0 + 0.12 * i, z}, {0.0, 0.0, 1.0}, hashed));
  }
  appendStrip(strip, idx);
  addMesh(s, std::move(strip));

  // A fan around a centre, in a plane tilted toward the viewer.
  Mesh fan = newMesh("fan", dsMat);
  idx.clear();
  const glm::dvec3 c{1.4, 0.3, -6.0};
  idx.push_back(addVertex(fan, c, {0.0, 0.0, 1.0}, hashed));
  for (int i = 0; i <= 10; ++i) {
    const double a = 2.0 * kPi * i / 11.0;
    idx.push_back(addVertex(fan, c + glm::dvec3(1.5 * std::cos(a), 1.2 * std::sin(a), 0.8 * std::cos(a)),
                            {0.0, 0.0, 1.0}, hashed));
  }
  appendFan(fan, idx);
  addMesh(s, std::move(fan));

  // A fan without vertex colours: unlit, it takes the material's diffuse colour.
  Mesh flatFan = newMesh("uncoloured fan", plain);
  idx.clear();
  const glm::dvec3 c2{-0.2, 1.2, -8.0};
  idx.push_back(addVertex(flatFan, c2, {0.0, 0.0, 1.0}));
  for (int i = 0; i <= 6; ++i) {
    const double a = 2.0 * kPi * i / 7.0;
    idx.push_back(
        addVertex(flatFan, c2 + glm::dvec3(0.9 * std::cos(a), 0.7 * std::sin(a), 0.0), {0.0, 0.0, 1.0}));
  }
  appendFan(flatFan, idx);
  addMesh(s, std::move(flatFan));

  // A vertex-coloured sphere drawn as triangles: Gouraud shows the interpolation.
  Mesh ball = newMesh("unlit sphere", plain);
  appendSphere(ball, {.center = {0.8, -0.5, -9.0},
                      .radius = 0.9,
                      .stacks = 12,
                      .slices = 24,
                      .style = SphereStyle::Unwelded,
                      .color = hashed});
  addMesh(s, std::move(ball));
  return finish("unlit_strips_fans", std::move(s));
}

// Unlit squares of 4 x 4 pixels whose edges all run exactly through pixel centres (exact in
// float under this orthographic camera at 256 x 256): a quarter of the pixels lie on an edge,
// so any difference in the fill rule shows on thousands of pixels.
OracleScene fillRuleScene() {
  Scene s = baseScene();
  s.camera.projection = Camera::Projection::Orthographic;
  s.camera.xmag = s.camera.ymag = 1.0;
  s.camera.znear = 0.5;
  s.camera.zfar = 10.0;
  s.state.lighting = false;
  const int a = addMaterial(s, material("a", {0.9, 0.2, 0.1}, {0, 0, 0}, 0.0));
  const int b = addMaterial(s, material("b", {0.1, 0.6, 0.9}, {0, 0, 0}, 0.0));
  const int n = 62;  // squares per side, starting at window 2.5
  Mesh meshes[2] = {newMesh("squares a", a), newMesh("squares b", b)};
  auto eye = [](double w) { return w / 128.0 - 1.0; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Mesh& m = meshes[(i + j) % 2];
      const double x0 = eye(2.5 + 4 * i), x1 = eye(6.5 + 4 * i), y0 = eye(2.5 + 4 * j), y1 = eye(6.5 + 4 * j);
      const std::uint32_t v0 = addVertex(m, {x0, y0, -2.0}, {0, 0, 1}),
                          v1 = addVertex(m, {x1, y0, -2.0}, {0, 0, 1}),
                          v2 = addVertex(m, {x1, y1, -2.0}, {0, 0, 1}),
                          v3 = addVertex(m, {x0, y1, -2.0}, {0, 0, 1});
      // Alternate the diagonal, so both diagonal directions meet pixel centres too.
      if ((i + 2 * j) % 3 == 0) {
        m.triangles.push_back({{v0, v1, v2}, 2});
        m.triangles.push_back({{v0, v2, v3}, 2});
      } else {
        m.triangles.push_back({{v0, v1, v3}, 2});
        m.triangles.push_back({{v1, v2, v3}, 2});
      }
    }
  addMesh(s, std::move(meshes[0]));
  addMesh(s, std::move(meshes[1]));
  return {"fill_rule_pixel_centre_edges", std::move(s), Viewport{256, 256}};
}

// Large triangles that cross the near plane (behind the eye) and the far plane: clipping
// makes new vertices whose colours GL interpolates, and whose provoking colour flat shading
// must keep.
OracleScene clippingScene() {
  Scene s = baseScene();
  s.state.lightModelAmbient = {0.3, 0.3, 0.3, 1.0};
  s.lights.push_back(point("lamp", {0.5, 1.5, -3.0}, {0.9, 0.9, 0.8}, {0.5, 0.5, 0.5}, {1.0, 0.05, 0.01}));
  Material m = material("vertex colour", {1, 1, 1}, {0.3, 0.3, 0.3}, 20.0, glm::dvec3(1.0));
  m.hasExtension = false;
  m.doubleSided = true;
  const int mat = addMaterial(s, m);
  std::uint32_t counter = 7;
  auto hashed = [&counter](const glm::dvec3&) { return hashColor(counter++); };
  Mesh floor = newMesh("floor through near and far", mat);
  appendGrid(floor, {-6.0, -1.0, 1.5}, {12.0, 0.0, 0.0}, {0.0, 0.0, -80.0}, 5, 6, hashed);
  floor.vertexColorDrivesMaterial = true;
  addMesh(s, std::move(floor));
  Mesh wall = newMesh("wall through the near plane", mat);
  appendGrid(wall, {1.2, -1.0, 2.0}, {0.0, 0.0, -9.0}, {0.0, 3.0, 0.0}, 3, 2, hashed);
  wall.vertexColorDrivesMaterial = true;
  addMesh(s, std::move(wall));
  return finish("near_far_clipping", std::move(s));
}

OracleScene fogScene(FogMode mode, const std::string& name) {
  Scene s = baseScene();
  s.state.fog.mode = mode;
  s.state.fog.color = {0.6, 0.65, 0.7};
  s.state.fog.start = 3.0;
  s.state.fog.end = 14.0;
  s.state.fog.density = mode == FogMode::Exp ? 0.15 : 0.11;
  s.state.fog.distance = FogDistance::EyePlane;
  s.state.background = {0.6, 0.65, 0.7};
  s.lights.push_back(directional("key", {-1.0, 1.5, 1.0}, {0.85, 0.8, 0.75}, {1.0, 1.0, 1.0}));
  const int red = addMaterial(s, material("red", {0.8, 0.2, 0.15}, {0.6, 0.6, 0.6}, 30.0));
  const int blue = addMaterial(s, material("blue", {0.2, 0.3, 0.9}, {0.6, 0.6, 0.6}, 30.0));
  const int grey = addMaterial(s, material("grey", {0.45, 0.45, 0.4}, {0.1, 0.1, 0.1}, 10.0));
  for (int i = 0; i < 4; ++i) {
    Mesh m = newMesh("sphere " + std::to_string(i), i % 2 ? blue : red);
    appendSphere(m, {.center = {-2.0 + 1.4 * i, -0.4, -3.5 - 3.0 * i},
                     .radius = 0.7,
                     .stacks = 16,
                     .slices = 32,
                     .style = SphereStyle::Unwelded});
    addMesh(s, std::move(m));
  }
  addFloor(s, grey, 32);
  return finish(name, std::move(s));
}

// Fog over a few large triangles receding from z = -1 to z = -40: where the fog factor is
// evaluated (per fragment, as Mesa does, or per vertex and interpolated) shows here, unlike on
// finely tessellated meshes.
// `end` beyond the farthest vertex (40) keeps linear fog unclamped at every vertex.
OracleScene largeTriangleFogScene(FogMode mode, const std::string& name, double end = 30.0) {
  Scene s = baseScene();
  s.state.fog.mode = mode;
  s.state.fog.color = {0.7, 0.75, 0.8};
  s.state.fog.start = 0.5;
  s.state.fog.end = end;
  s.state.fog.density = mode == FogMode::Exp ? 0.12 : 0.07;
  s.state.background = {0.7, 0.75, 0.8};
  s.lights.push_back(directional("key", {-0.5, 1.0, 0.6}, {0.8, 0.8, 0.8}, {0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}));
  const int red = addMaterial(s, material("red", {0.8, 0.15, 0.1}, {0.0, 0.0, 0.0}, 1.0));
  const int blue = addMaterial(s, material("blue", {0.1, 0.2, 0.8}, {0.0, 0.0, 0.0}, 1.0));
  Mesh floor = newMesh("floor", red);
  appendGrid(floor, {-8.0, -1.5, -1.0}, {16.0, 0.0, 0.0}, {0.0, 0.0, -39.0}, 2, 2);
  addMesh(s, std::move(floor));
  Mesh wall = newMesh("wall", blue);
  appendGrid(wall, {2.0, -1.5, -1.0}, {0.0, 6.0, 0.0}, {0.0, 0.0, -39.0}, 1, 1);  // faces -x, the eye
  addMesh(s, std::move(wall));
  return finish(name, std::move(s));
}

// Convex planar polygons (the polygons extension): Mesa draws their fan triangles (as it
// draws GL_POLYGON), the rasterizer by default scan-converts each polygon whole.
OracleScene polygonScene() {
  Scene s = baseScene();
  s.lights.push_back(directional("key", {-0.5, 0.8, 1.0}, {0.8, 0.8, 0.8}, {0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}));
  Material m = material("vertex colour", {1, 1, 1}, {0.2, 0.2, 0.2}, 10.0, glm::dvec3(1.0));
  m.hasExtension = false;
  m.doubleSided = true;
  const int mat = addMaterial(s, m);
  Mesh mesh = newMesh("polygons", mat);
  std::uint32_t counter = 3;
  auto hashed = [&counter](const glm::dvec3&) { return hashColor(counter++); };
  for (int k = 0; k < 6; ++k) {
    const int n = 5 + k % 3;  // pentagons to heptagons
    const glm::dvec3 c{-2.4 + 1.6 * (k % 3), k < 3 ? 0.9 : -0.9, -5.0 - 0.8 * k};
    // A tilted plane through c (normal mostly toward the eye), vertices on an ellipse in it.
    const glm::dvec3 u = glm::normalize(glm::dvec3(1.0, 0.0, 0.3 * (k % 2 ? 1 : -1)));
    const glm::dvec3 v = glm::normalize(glm::dvec3(0.0, 1.0, 0.4));
    const glm::dvec3 nrm = glm::normalize(glm::cross(u, v));
    Polygon poly;
    poly.first = std::uint32_t(mesh.polygonVertices.size());
    poly.count = std::uint32_t(n);
    poly.firstTriangle = std::uint32_t(mesh.triangles.size());
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n + 0.3 * k;
      mesh.polygonVertices.push_back(
          addVertex(mesh, c + 0.75 * std::cos(a) * u + 0.55 * std::sin(a) * v, nrm, hashed));
    }
    const std::uint32_t* pv = mesh.polygonVertices.data() + poly.first;
    for (int i = 1; i + 1 < n; ++i)
      mesh.triangles.push_back({{pv[0], pv[i], pv[i + 1]}, 0});  // first vertex provokes
    mesh.polygons.push_back(poly);
  }
  mesh.vertexColorDrivesMaterial = true;
  addMesh(s, std::move(mesh));
  return finish("polygons_native_vs_fan", std::move(s));
}

}  // namespace

void appendStrip(Mesh& mesh, const std::vector<std::uint32_t>& idx) {
  for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
    if (i % 2 == 0)
      mesh.triangles.push_back({{idx[i], idx[i + 1], idx[i + 2]}, 2});
    else
      mesh.triangles.push_back({{idx[i + 1], idx[i], idx[i + 2]}, 2});
  }
}

void appendFan(Mesh& mesh, const std::vector<std::uint32_t>& idx) {
  for (std::size_t i = 0; i + 2 < idx.size(); ++i)
    mesh.triangles.push_back({{idx[0], idx[i + 1], idx[i + 2]}, 2});
}

Camera oracleCamera() {
  Camera c;
  c.name = "oracle";
  c.projection = Camera::Projection::Perspective;
  c.yfovRadians = 45.0 * kPi / 180.0;
  c.znear = 0.5;
  c.zfar = 50.0;
  return c;
}

std::vector<OracleScene> oracleScenes() {
  std::vector<OracleScene> all;
  all.push_back(directionalScene());
  all.push_back(pointAttenuationScene());
  all.push_back(spotScene());
  all.push_back(twoSideScene());
  all.push_back(colorMaterialScene());
  all.push_back(gltfVertexColorScene());
  all.push_back(colorMaterialSpecularScene());
  all.push_back(unlitStripsFansScene());
  all.push_back(fogScene(FogMode::Linear, "fog_linear"));
  all.push_back(fogScene(FogMode::Exp, "fog_exp"));
  all.push_back(fogScene(FogMode::Exp2, "fog_exp2"));
  all.push_back(largeTriangleFogScene(FogMode::Linear, "fog_linear_unclamped_large_triangles", 45.0));
  // Large triangles where the fog factor is far from linear between vertices: they check that
  // the rasterizer, like Mesa (GL 2.1 section 3.10), interpolates the fog coordinate and computes
  // the factor per fragment.
  all.push_back(largeTriangleFogScene(FogMode::Linear, "fog_linear_clamped_large_triangles", 30.0));
  all.push_back(largeTriangleFogScene(FogMode::Exp, "fog_exp_large_triangles"));
  all.push_back(largeTriangleFogScene(FogMode::Exp2, "fog_exp2_large_triangles"));
  all.push_back(clippingScene());
  all.push_back(polygonScene());
  all.push_back(fillRuleScene());
  return all;
}

Scene timingScene(int triangles) {
  Scene s = baseScene();
  s.lights.push_back(point("key", {0.0, 3.0, -2.0}, {0.9, 0.9, 0.9}, {1.0, 1.0, 1.0}, {1.0, 0.02, 0.0}));
  const int mat = addMaterial(s, material("white", {0.8, 0.7, 0.6}, {0.5, 0.5, 0.5}, 30.0));
  // 7 x 7 spheres filling the view at depth 8; 2 slices (stacks - 1) triangles each.
  const int perSphere = triangles / 49;
  const int slices = 40;
  const int stacks = std::max(3, (perSphere + 2 * slices - 1) / (2 * slices) + 1);
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      Mesh m = newMesh("sphere", mat);
      appendSphere(m, {.center = {-3.0 + i * 1.0, -2.25 + j * 0.75, -8.0},
                       .radius = 0.55,
                       .stacks = stacks,
                       .slices = slices,
                       .style = SphereStyle::Unwelded});
      addMesh(s, std::move(m));
    }
  return s;
}

}  // namespace shadelab::oracle
