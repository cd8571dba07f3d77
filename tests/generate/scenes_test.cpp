// Geometry facts of every generated kind, read back from the glTF text with an independent
// reader (gltf_reader.h): counts, unit normals, winding, the exact-surface declarations, the
// polygons accessor, the T-junction, the strip's equal normals, the receding floor's pattern.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "src/analysis/generate/scenes.h"
#include "tests/generate/gltf_reader.h"
#include "src/core/util/error.h"

namespace shadelab {
namespace {

using generate::CommonOptions;
using test::GltfDoc;
using test::Json;

bool contains(const Json& array, const std::string& s) {
  return std::find(array.begin(), array.end(), s) != array.end();
}

// Facts every generated scene must have, whatever the kind.
void expectWellFormed(const GltfDoc& doc) {
  const Json& j = doc.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_TRUE(j.contains("extensionsUsed"));
  EXPECT_TRUE(contains(j["extensionsUsed"], "SHADELAB_fixed_function"));
  EXPECT_FALSE(j.contains("extensionsRequired"));
  const bool hasLights = j.contains("extensions") && j["extensions"].contains("KHR_lights_punctual");
  EXPECT_EQ(hasLights, contains(j["extensionsUsed"], "KHR_lights_punctual"));

  const std::vector<glm::dvec3> p = doc.attribute("POSITION");
  const std::vector<glm::dvec3> n = doc.attribute("NORMAL");
  ASSERT_FALSE(p.empty());
  ASSERT_EQ(p.size(), n.size());
  // POSITION min/max are the exact bounds of the stored floats.
  const Json& acc = doc.accessor(doc.primitive()["attributes"]["POSITION"].get<int>());
  for (int c = 0; c < 3; ++c) {
    double lo = p[0][c], hi = p[0][c];
    for (const glm::dvec3& v : p) lo = std::min(lo, v[c]), hi = std::max(hi, v[c]);
    EXPECT_EQ(acc["min"][c].get<double>(), lo) << "component " << c;
    EXPECT_EQ(acc["max"][c].get<double>(), hi) << "component " << c;
  }
  for (std::size_t i = 0; i < n.size(); ++i) EXPECT_NEAR(glm::length(n[i]), 1.0, 1e-6) << "normal " << i;

  const std::vector<std::uint32_t> idx = doc.indices();
  ASSERT_EQ(idx.size() % 3, 0u);
  for (std::size_t t = 0; t < idx.size(); t += 3) {
    for (int c = 0; c < 3; ++c) ASSERT_LT(idx[t + c], p.size());
    // Counter-clockwise seen from the side the vertex normals point to, and not degenerate.
    const glm::dvec3 g = glm::cross(p[idx[t + 1]] - p[idx[t]], p[idx[t + 2]] - p[idx[t]]);
    EXPECT_GT(glm::length(g), 0.0) << "triangle " << t / 3 << " is degenerate";
    EXPECT_GT(glm::dot(g, n[idx[t]] + n[idx[t + 1]] + n[idx[t + 2]]), 0.0)
        << "triangle " << t / 3 << " winds against its normals";
  }

  EXPECT_EQ(doc.primitive().value("mode", 4), 4);
  EXPECT_EQ(doc.primitive()["material"], 0);
  const Json* camera = doc.nodeNamed("camera");
  ASSERT_NE(camera, nullptr);
  ASSERT_TRUE(camera->contains("camera"));
  const Json& q = (*camera)["rotation"];
  EXPECT_NEAR(std::sqrt(q[0].get<double>() * q[0].get<double>() + q[1].get<double>() * q[1].get<double>() +
                        q[2].get<double>() * q[2].get<double>() + q[3].get<double>() * q[3].get<double>()),
              1.0, 1e-12);
  ASSERT_TRUE(doc.rootState().contains("lighting"));
}

// The default camera looks at `target`.
void expectCameraLooksAt(const GltfDoc& doc, const glm::dvec3& target) {
  const Json& camera = *doc.nodeNamed("camera");
  const glm::dvec3 eye = test::vec3Of(camera["translation"]);
  const glm::dvec3 forward = test::nodeForward(camera);
  EXPECT_NEAR(glm::dot(forward, glm::normalize(target - eye)), 1.0, 1e-9);
}

// ---- sphere ----

TEST(GenerateSphere, DefaultTessellationAndExactSurface) {
  const GltfDoc doc(generate::makeSphereScene({}, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  const auto n = doc.attribute("NORMAL");
  EXPECT_EQ(p.size(), 2u + 15u * 32u);  // two poles + (rings - 1) rings of `segments`
  EXPECT_EQ(doc.indices().size(), 3u * 2u * 32u * 15u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(glm::length(p[i]), 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(n[i], glm::normalize(p[i])), 1.0, 1e-6) << "smooth normal " << i;
  }
  const Json& surface = doc.json["nodes"][0]["extensions"]["SHADELAB_fixed_function"]["surface"];
  EXPECT_EQ(surface["type"], "sphere");
  EXPECT_EQ(surface["radius"], 1.0);
  EXPECT_EQ(surface["center"], Json({0.0, 0.0, 0.0}));
  expectCameraLooksAt(doc, glm::dvec3(0.0));
  // The default framing sees the whole sphere inside the 45-degree field.
  const glm::dvec3 eye = test::vec3Of((*doc.nodeNamed("camera"))["translation"]);
  EXPECT_GT(glm::length(eye), 1.0 / std::sin(22.5 * 3.14159265358979 / 180.0));
}

TEST(GenerateSphere, CoarseLargeSphere) {
  generate::SphereOptions o;
  o.segments = 5;
  o.rings = 3;
  o.radius = 2.5;
  const GltfDoc doc(generate::makeSphereScene(o, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  EXPECT_EQ(p.size(), 2u + 2u * 5u);
  EXPECT_EQ(doc.indices().size(), 3u * 2u * 5u * 2u);
  for (const auto& v : p) EXPECT_NEAR(glm::length(v), 2.5, 1e-6);
  EXPECT_EQ(doc.json["nodes"][0]["extensions"]["SHADELAB_fixed_function"]["surface"]["radius"], 2.5);
  // Every vertex is used.
  const auto idx = doc.indices();
  EXPECT_EQ(std::set<std::uint32_t>(idx.begin(), idx.end()).size(), p.size());
}

TEST(GenerateSphere, RefusesTooFewSegments) {
  generate::SphereOptions o;
  o.segments = 2;
  try {
    generate::makeSphereScene(o, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--segments");
  }
  o.segments = 8;
  o.radius = -1.0;
  EXPECT_THROW(generate::makeSphereScene(o, {}), InputError);
}

// ---- grid ----

TEST(GenerateGrid, DefaultFacesTheCamera) {
  const GltfDoc doc(generate::makeGridScene({}, {}));
  expectWellFormed(doc);
  EXPECT_EQ(doc.attribute("POSITION").size(), 81u);
  EXPECT_EQ(doc.indices().size(), 3u * 128u);
  for (const auto& n : doc.attribute("NORMAL")) EXPECT_EQ(n, glm::dvec3(0.0, 0.0, 1.0));
  for (const auto& p : doc.attribute("POSITION")) {
    EXPECT_EQ(p.z, 0.0);
    EXPECT_LE(std::max(std::abs(p.x), std::abs(p.y)), 1.0);
  }
  expectCameraLooksAt(doc, glm::dvec3(0.0));
}

TEST(GenerateGrid, TiltedRectangularGrid) {
  generate::GridOptions o;
  o.cellsU = 3;
  o.cellsV = 5;
  o.size = {4.0, 2.0};
  o.normal = {1.0, 1.0, 0.0};
  const GltfDoc doc(generate::makeGridScene(o, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  EXPECT_EQ(p.size(), 4u * 6u);
  EXPECT_EQ(doc.indices().size(), 3u * 2u * 15u);
  const glm::dvec3 expected = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  for (const auto& n : doc.attribute("NORMAL")) EXPECT_NEAR(glm::length(n - expected), 0.0, 1e-7);
  for (const auto& v : p) EXPECT_NEAR(glm::dot(v, expected), 0.0, 1e-6) << "off the plane";
  // The extents survive the rotation: the largest distance from the centre is the half diagonal.
  double far = 0.0;
  for (const auto& v : p) far = std::max(far, glm::length(v));
  EXPECT_NEAR(far, std::sqrt(5.0), 1e-6);
}

TEST(GenerateGrid, RotateTurnsTheNormal) {
  generate::GridOptions o;
  o.rotateDegrees = {90.0, 0.0, 0.0};  // +Z about X by 90 degrees goes to -Y
  const GltfDoc doc(generate::makeGridScene(o, {}));
  for (const auto& n : doc.attribute("NORMAL")) EXPECT_NEAR(glm::length(n - glm::dvec3(0, -1, 0)), 0.0, 1e-7);
  o.rotateDegrees = {0.0, 0.0, 0.0};
  o.normal = {0.0, 0.0, -2.0};  // the opposite of +Z: a half turn
  const GltfDoc back(generate::makeGridScene(o, {}));
  expectWellFormed(back);
  for (const auto& n : back.attribute("NORMAL"))
    EXPECT_NEAR(glm::length(n - glm::dvec3(0, 0, -1)), 0.0, 1e-7);
}

// ---- polygon ----

TEST(GeneratePolygon, DefaultQuadWithPolygonsAccessor) {
  const GltfDoc doc(generate::makePolygonScene({}, {}));
  expectWellFormed(doc);
  EXPECT_EQ(doc.attribute("POSITION").size(), 4u);
  EXPECT_EQ(doc.indices(), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  const int polygons = doc.primitive()["extensions"]["SHADELAB_fixed_function"]["polygons"];
  EXPECT_EQ(doc.uints(polygons), std::vector<std::uint32_t>{4});
  EXPECT_FALSE(doc.hasAttribute("COLOR_0"));
  EXPECT_FALSE(doc.rootState().contains("colorMaterial"));
}

TEST(GeneratePolygon, RotatedHexagonFan) {
  generate::PolygonOptions o;
  o.sides = 6;
  o.rotateDegrees = 30.0;
  o.radius = 2.0;
  const GltfDoc doc(generate::makePolygonScene(o, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  ASSERT_EQ(p.size(), 6u);
  EXPECT_NEAR(p[0].x, 2.0 * std::cos(30.0 * 3.14159265358979 / 180.0), 1e-6);
  EXPECT_NEAR(p[0].y, 1.0, 1e-6);
  const auto idx = doc.indices();
  ASSERT_EQ(idx.size(), 12u);
  for (std::size_t t = 0; t < 4; ++t) {  // the fan (v0, vi, vi+1)
    EXPECT_EQ(idx[3 * t], 0u);
    EXPECT_EQ(idx[3 * t + 1], t + 1);
    EXPECT_EQ(idx[3 * t + 2], t + 2);
  }
  const int polygons = doc.primitive()["extensions"]["SHADELAB_fixed_function"]["polygons"];
  EXPECT_EQ(doc.uints(polygons), std::vector<std::uint32_t>{6});
}

TEST(GeneratePolygon, GivenVerticesWithValues) {
  generate::PolygonOptions o;
  o.vertices = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  o.values = {1, 0, 1, 0};
  const GltfDoc doc(generate::makePolygonScene(o, {}));
  expectWellFormed(doc);
  const auto colors = doc.attribute("COLOR_0");
  ASSERT_EQ(colors.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(colors[i], glm::dvec3(o.values[i]));
  // Vertex colours show through colorMaterial, and are not tinted by the base colour.
  EXPECT_EQ(doc.rootState()["colorMaterial"]["mode"], "ambient_and_diffuse");
  EXPECT_EQ(doc.json["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"], Json({1.0, 1.0, 1.0, 1.0}));
  // An explicit choice is kept.
  CommonOptions common;
  common.colorMaterialExplicit = true;
  EXPECT_FALSE(GltfDoc(generate::makePolygonScene(o, common)).rootState().contains("colorMaterial"));
}

TEST(GeneratePolygon, RefusesBadPolygons) {
  const auto whereOf = [](const generate::PolygonOptions& o) -> std::string {
    try {
      generate::makePolygonScene(o, {});
    } catch (const InputError& e) {
      return e.where() + ": " + e.problem();
    }
    return "no error";
  };
  generate::PolygonOptions o;
  o.vertices = {{0, 0}, {0, 1}, {1, 0}};  // clockwise
  EXPECT_NE(whereOf(o).find("--vertices: "), std::string::npos) << whereOf(o);
  EXPECT_NE(whereOf(o).find("clockwise"), std::string::npos);
  o.vertices = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}};  // not convex
  EXPECT_NE(whereOf(o).find("--vertices: "), std::string::npos);
  o.vertices = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};  // collinear
  EXPECT_NE(whereOf(o).find("collinear"), std::string::npos);
  o.vertices = {{0, 0}, {1, 0}, {0, 1}};
  o.values = {1, 0};
  EXPECT_NE(whereOf(o).find("--values: "), std::string::npos);
  o.values = {1, 0, 2};
  EXPECT_NE(whereOf(o).find("--values: "), std::string::npos);
}

// ---- tvertex ----

// Vertices lying strictly inside some triangle edge (not at its ends): T-junctions.
std::vector<std::uint32_t> tJunctions(const GltfDoc& doc) {
  const auto p = doc.attribute("POSITION");
  const auto idx = doc.indices();
  std::set<std::uint32_t> found;
  for (std::uint32_t v = 0; v < p.size(); ++v)
    for (std::size_t t = 0; t < idx.size(); t += 3)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = idx[t + e], b = idx[t + (e + 1) % 3];
        if (v == a || v == b) continue;
        const glm::dvec3 ab = p[b] - p[a], av = p[v] - p[a];
        const double s = glm::dot(av, ab) / glm::dot(ab, ab);
        if (s > 0.0 && s < 1.0 && glm::length(av - s * ab) < 1e-9) found.insert(v);
      }
  return {found.begin(), found.end()};
}

TEST(GenerateTVertex, OneVertexOnTheLargeQuadsEdge) {
  const GltfDoc doc(generate::makeTVertexScene({}, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  EXPECT_EQ(p.size(), 8u);
  EXPECT_EQ(doc.indices().size(), 18u);
  const auto t = tJunctions(doc);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(p[t[0]], glm::dvec3(0.0, 0.0, 0.0));  // the midpoint of the shared edge
  for (const auto& n : doc.attribute("NORMAL")) EXPECT_EQ(n, glm::dvec3(0, 0, 1));
  // The default light is a point light above the T vertex.
  const Json& light = doc.json["extensions"]["KHR_lights_punctual"]["lights"][0];
  EXPECT_EQ(light["type"], "point");
  const glm::dvec3 lightPos = test::vec3Of((*doc.nodeNamed("light0"))["translation"]);
  EXPECT_EQ(lightPos.x, p[t[0]].x);
  EXPECT_GT(lightPos.z, 0.0);
}

TEST(GenerateTVertex, OffCentreJunctionWithValues) {
  generate::TVertexOptions o;
  o.size = 4.0;
  o.tPosition = 0.25;
  o.tValue = 1.0;
  o.baseValue = 0.2;
  const GltfDoc doc(generate::makeTVertexScene(o, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  const auto t = tJunctions(doc);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(p[t[0]], glm::dvec3(-1.0, 0.0, 0.0));  // a quarter along the 4-wide edge
  const auto c = doc.attribute("COLOR_0");
  for (std::size_t i = 0; i < c.size(); ++i)
    EXPECT_NEAR(c[i].x, i == t[0] ? 1.0 : 0.2, 1e-7) << "vertex " << i;
  o.tPosition = 1.0;
  EXPECT_THROW(generate::makeTVertexScene(o, {}), InputError);
}

// ---- strip ----

TEST(GenerateStrip, EqualNormalsOverFacetedSurface) {
  const GltfDoc doc(generate::makeStripScene({}, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  const auto n = doc.attribute("NORMAL");
  const auto idx = doc.indices();
  EXPECT_EQ(p.size(), 18u);
  EXPECT_EQ(idx.size(), 3u * 16u);
  for (const auto& v : n) EXPECT_EQ(v, n[0]);
  EXPECT_EQ(n[0], glm::dvec3(0, 0, 1));
  const int polygons = doc.primitive()["extensions"]["SHADELAB_fixed_function"]["polygons"];
  EXPECT_EQ(doc.uints(polygons), std::vector<std::uint32_t>(8, 4));
  EXPECT_EQ(doc.json["nodes"][0]["extensions"]["SHADELAB_fixed_function"]["surface"]["type"], "bilinear");
  // Each quad (two consecutive fan triangles) is planar, and the facets alternate in tilt:
  // the shape the equal vertex normals lose.
  const double slope = std::atan2(0.25, 0.5);
  for (std::size_t q = 0; q < 8; ++q) {
    const std::uint32_t* t = &idx[6 * q];
    const glm::dvec3 f0 = glm::normalize(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
    const glm::dvec3 f1 = glm::normalize(glm::cross(p[t[4]] - p[t[3]], p[t[5]] - p[t[3]]));
    EXPECT_NEAR(glm::length(f0 - f1), 0.0, 1e-6) << "quad " << q << " is not planar";
    EXPECT_EQ(t[0], t[3]);  // the fan of the quad's first vertex
    EXPECT_NEAR(std::acos(f0.z), slope, 1e-6);
    EXPECT_EQ(f0.x > 0.0, q % 2 == 0) << "quad " << q;
  }
}

TEST(GenerateStrip, DeeperLongerStrip) {
  generate::StripOptions o;
  o.quads = 3;
  o.quadSize = 1.0;
  o.depth = 1.0;
  const GltfDoc doc(generate::makeStripScene(o, {}));
  expectWellFormed(doc);
  EXPECT_EQ(doc.attribute("POSITION").size(), 8u);
  const int polygons = doc.primitive()["extensions"]["SHADELAB_fixed_function"]["polygons"];
  EXPECT_EQ(doc.uints(polygons).size(), 3u);
  std::set<double> heights;
  for (const auto& v : doc.attribute("POSITION")) heights.insert(v.z);
  EXPECT_EQ(heights, (std::set<double>{0.0, 1.0}));
}

// ---- receding ----

TEST(GenerateReceding, GrazingViewOfAStripedFloor) {
  const GltfDoc doc(generate::makeRecedingScene({}, {}));
  expectWellFormed(doc);
  const auto p = doc.attribute("POSITION");
  EXPECT_EQ(p.size(), 5u * 41u);
  EXPECT_EQ(doc.indices().size(), 3u * 2u * 4u * 40u);
  for (const auto& n : doc.attribute("NORMAL")) EXPECT_EQ(n, glm::dvec3(0, 1, 0));
  for (const auto& v : p) EXPECT_EQ(v.y, 0.0);
  const Json& camera = *doc.nodeNamed("camera");
  const glm::dvec3 eye = test::vec3Of(camera["translation"]);
  const glm::dvec3 forward = test::nodeForward(camera);
  // Grazing: the view direction is within a few degrees of the floor, the eye just above it.
  EXPECT_GT(eye.y, 0.0);
  EXPECT_LT(std::asin(std::abs(forward.y)) * 180.0 / 3.14159265358979, 5.0);
  EXPECT_LT(forward.z, 0.0);
  // Stripes: the rows alternate along the floor's length.
  const auto c = doc.attribute("COLOR_0");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int row = int(std::lround(-p[i].z));  // 1-unit rows by default
    EXPECT_EQ(c[i].x, row % 2 == 0 ? 0.0 : 1.0) << "vertex " << i;
  }
}

TEST(GenerateReceding, LookAtKeepsTheGrazingEye) {
  CommonOptions c;
  c.camera.lookAt = glm::dvec3(1.0, 0.0, -10.0);
  const GltfDoc doc(generate::makeRecedingScene({}, c));
  EXPECT_EQ(test::vec3Of((*doc.nodeNamed("camera"))["translation"]), glm::dvec3(0.0, 0.3, 0.5));
  expectCameraLooksAt(doc, glm::dvec3(1.0, 0.0, -10.0));
}

TEST(GenerateReceding, CheckerAndPlain) {
  generate::RecedingOptions o;
  o.pattern = generate::Pattern::Checker;
  o.cellsAcross = 2;
  o.cellsAlong = 3;
  o.patternValues = {0.25, 0.75};
  const GltfDoc doc(generate::makeRecedingScene(o, {}));
  expectWellFormed(doc);
  const auto c = doc.attribute("COLOR_0");
  ASSERT_EQ(c.size(), 12u);
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 2; ++i) EXPECT_EQ(c[j * 3 + i].x, (i + j) % 2 ? 0.75 : 0.25);
  o.pattern = generate::Pattern::None;
  const GltfDoc plain(generate::makeRecedingScene(o, {}));
  EXPECT_FALSE(plain.hasAttribute("COLOR_0"));
  EXPECT_FALSE(plain.rootState().contains("colorMaterial"));
}

// ---- common options ----

TEST(GenerateCommon, LightsCameraMaterialAndState) {
  CommonOptions c;
  generate::LightSpec spot;
  spot.type = LightType::Spot;
  spot.position = {0, 0, 3};
  spot.direction = {0, 0, -2};
  spot.spotCutoffDegrees = 30;
  spot.spotExponent = 2;
  generate::LightSpec point;
  point.type = LightType::Point;
  point.position = {1, 2, 3};
  generate::LightSpec sun;
  sun.direction = {0, -1, 0};
  c.lights.lights = {spot, point, sun};
  c.lights.attenuation = glm::dvec3(1, 0.5, 0.25);
  c.lights.diffuse = {0.5, 0.6, 0.7, 1};
  c.camera.position = glm::dvec3(1, 1, 5);
  c.camera.lookAt = glm::dvec3(0, 0.5, 0);
  c.camera.zfar = 50.0;
  c.camera.yfovDegrees = 30.0;
  c.material.front.shininess = 100;
  c.material.backDiffuse = glm::dvec4(0, 0, 1, 1);
  c.material.doubleSided = true;
  c.state.twoSide = true;
  c.state.localViewer = true;
  c.state.specular = SpecularModel::Phong;
  c.state.fog.mode = FogMode::DepthCue;
  c.state.fog.nearDistance = 2;
  c.state.fog.farDistance = 8;
  c.state.fog.distance = FogDistance::Radial;
  c.state.provokingVertex = ProvokingVertex::First;
  c.state.lighting = true;
  c.state.background = {0.1, 0.2, 0.3};
  const GltfDoc doc(generate::makeSphereScene({}, c));
  expectWellFormed(doc);
  const Json& lights = doc.json["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(lights[0]["type"], "spot");
  EXPECT_EQ(lights[1]["type"], "point");
  EXPECT_EQ(lights[2]["type"], "directional");
  const Json& ff = lights[0]["extensions"]["SHADELAB_fixed_function"];
  EXPECT_EQ(ff["spotCutoff"], 30.0);
  EXPECT_EQ(ff["spotExponent"], 2.0);
  EXPECT_EQ(ff["attenuation"], Json({1.0, 0.5, 0.25}));
  EXPECT_EQ(ff["diffuse"], Json({0.5, 0.6, 0.7, 1.0}));
  EXPECT_EQ(lights[1]["extensions"]["SHADELAB_fixed_function"]["spotCutoff"], 180.0);
  EXPECT_NEAR(lights[0]["spot"]["outerConeAngle"].get<double>(), 30.0 * 3.14159265358979 / 180.0, 1e-12);
  // Light nodes point their -Z along the light's travel.
  EXPECT_NEAR(glm::length(test::nodeForward(*doc.nodeNamed("light0")) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_EQ(test::vec3Of((*doc.nodeNamed("light0"))["translation"]), glm::dvec3(0, 0, 3));
  EXPECT_EQ(test::vec3Of((*doc.nodeNamed("light1"))["translation"]), glm::dvec3(1, 2, 3));
  EXPECT_NEAR(glm::length(test::nodeForward(*doc.nodeNamed("light2")) - glm::dvec3(0, -1, 0)), 0.0, 1e-12);

  expectCameraLooksAt(doc, glm::dvec3(0, 0.5, 0));
  const Json& persp = doc.json["cameras"][0]["perspective"];
  EXPECT_EQ(persp["zfar"], 50.0);
  EXPECT_NEAR(persp["yfov"].get<double>(), 30.0 * 3.14159265358979 / 180.0, 1e-12);
  const Json& mat = doc.json["materials"][0];
  EXPECT_EQ(mat["doubleSided"], true);
  EXPECT_EQ(mat["extensions"]["SHADELAB_fixed_function"]["front"]["shininess"], 100.0);
  EXPECT_EQ(mat["extensions"]["SHADELAB_fixed_function"]["back"]["diffuse"], Json({0.0, 0.0, 1.0, 1.0}));
  const Json& s = doc.rootState();
  EXPECT_EQ(s["lightModel"]["twoSide"], true);
  EXPECT_EQ(s["lightModel"]["localViewer"], true);
  EXPECT_EQ(s["specular"], "phong");
  EXPECT_EQ(s["provokingVertex"], "first");
  EXPECT_EQ(s["fog"]["mode"], "depthcue");
  EXPECT_EQ(s["fog"]["near"], 2.0);
  EXPECT_EQ(s["fog"]["far"], 8.0);
  EXPECT_EQ(s["fog"]["distance"], "radial");
  EXPECT_EQ(s["background"], Json({0.1, 0.2, 0.3}));
}

TEST(GenerateCommon, DefaultsAreExplicitInTheFile) {
  const GltfDoc doc(generate::makeGridScene({}, {}));
  const Json& s = doc.rootState();
  EXPECT_EQ(s["lighting"], true);
  EXPECT_EQ(s["normalize"], true);
  EXPECT_EQ(s["specular"], "blinn");
  EXPECT_EQ(s["provokingVertex"], "last");
  EXPECT_FALSE(s.contains("fog"));
  const Json& persp = doc.json["cameras"][0]["perspective"];
  EXPECT_FALSE(persp.contains("zfar")) << "no --zfar: an infinite far plane";
  const Json& front = doc.json["materials"][0]["extensions"]["SHADELAB_fixed_function"]["front"];
  EXPECT_EQ(front["specular"], Json({1.0, 1.0, 1.0, 1.0}));
  const Json& lights = doc.json["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0]["type"], "directional");
}

TEST(GenerateCommon, OrthographicAndNoLights) {
  CommonOptions c;
  c.camera.orthoMag = glm::dvec2(1.5, 1.25);
  c.lights.none = true;
  const GltfDoc doc(generate::makePolygonScene({}, c));
  expectWellFormed(doc);
  const Json& cam = doc.json["cameras"][0];
  EXPECT_EQ(cam["type"], "orthographic");
  EXPECT_EQ(cam["orthographic"]["xmag"], 1.5);
  EXPECT_EQ(cam["orthographic"]["ymag"], 1.25);
  EXPECT_GT(cam["orthographic"]["zfar"].get<double>(), cam["orthographic"]["znear"].get<double>());
  EXPECT_FALSE(doc.json["extensions"].contains("KHR_lights_punctual"));
  EXPECT_FALSE(contains(doc.json["extensionsUsed"], "KHR_lights_punctual"));
}

TEST(GenerateCommon, RefusesImpossibleCameraAndLights) {
  const auto where = [](const CommonOptions& c) -> std::string {
    try {
      generate::makeSphereScene({}, c);
    } catch (const InputError& e) {
      return e.where();
    }
    return "no error";
  };
  CommonOptions c;
  c.camera.position = glm::dvec3(0.0);
  c.camera.lookAt = glm::dvec3(0.0);
  EXPECT_EQ(where(c), "--camera-pos");
  c = {};
  c.camera.yfovDegrees = 180.0;
  EXPECT_EQ(where(c), "--yfov");
  c = {};
  c.camera.znear = 1.0;
  c.camera.zfar = 0.5;
  EXPECT_EQ(where(c), "--zfar");
  c = {};
  c.lights.attenuation = glm::dvec3(0.0);
  EXPECT_EQ(where(c), "--light-attenuation");
  c = {};
  c.material.front.shininess = -1.0;
  EXPECT_EQ(where(c), "--shininess");
  c = {};
  c.state.fog.mode = FogMode::Linear;
  c.state.fog.start = c.state.fog.end = 3.0;
  EXPECT_EQ(where(c), "--fog");
}

}  // namespace
}  // namespace shadelab
