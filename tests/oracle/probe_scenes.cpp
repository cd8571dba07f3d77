#include "tests/oracle/probe_scenes.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "tests/oracle/oracle_scenes.h"
#include "tests/support/scene_builders.h"

namespace shadelab::oracle {

using namespace test;  // tests/support/scene_builders.h

namespace {

double pick(Random& r, std::initializer_list<double> values) {
  const std::size_t i = std::min(values.size() - 1, std::size_t(r.uniform() * double(values.size())));
  return *(values.begin() + i);
}

MaterialFace randomFace(Random& r, const ProbeConfig& cfg) {
  MaterialFace f;
  f.diffuse = glm::dvec4(r.color(), 1.0);
  f.ambient = glm::dvec4(r.color(0.0, 0.5), 1.0);
  f.specular = glm::dvec4(r.color(), 1.0);
  f.emission = cfg.emission ? glm::dvec4(r.color(0.0, 0.3), 1.0) : glm::dvec4(0, 0, 0, 1);
  f.shininess = r.chance(0.15) ? pick(r, {0.5, 1.0, 128.0}) : r.uniform(0.5, 128.0);
  if (cfg.shininessZero) f.shininess = 0.0;
  return f;
}

}  // namespace

Scene probeScene(Random& r, const ProbeConfig& cfg, std::vector<Probe>* probes) {
  Scene s;
  s.sourceFile = "(probe scene)";
  s.camera = oracleCamera();
  s.camera.znear = 0.5;
  s.camera.zfar = 40.0;
  s.state.lighting = cfg.lighting;
  s.state.localViewer = cfg.localViewer;
  s.state.twoSide = cfg.twoSide;
  s.state.normalize = !cfg.unnormalized;
  s.state.lightModelAmbient = glm::dvec4(r.color(0.0, 0.3), 1.0);
  s.state.background = {0.0, 0.0, 0.0};
  if (cfg.colorMaterial) {
    s.state.colorMaterial.enabled = true;
    s.state.colorMaterial.face = Face(int(r.uniform(0, 3)));
    s.state.colorMaterial.mode = ColorMaterialMode(int(r.uniform(0, 5)));
    if (cfg.colorMaterialFace >= 0) s.state.colorMaterial.face = Face(cfg.colorMaterialFace);
  }
  if (cfg.fog != FogMode::None) {
    Fog& f = s.state.fog;
    f.mode = cfg.fog;
    f.color = r.color();
    f.start = r.uniform(0.0, 4.0);
    f.end = f.start + r.uniform(3.0, 12.0);
    f.density = r.uniform(0.03, 0.3);
  }
  auto lightColors = [&](Light& l) {
    l.diffuse = glm::dvec4(r.color(0.2, 1.0), 1.0);
    l.specular = glm::dvec4(r.color(0.2, 1.0), 1.0);
    l.ambient = glm::dvec4(r.color(0.0, 0.2), 1.0);
  };
  for (int i = 0; i < cfg.directional; ++i) {
    Light l;
    l.name = "directional " + std::to_string(i);
    l.type = LightType::Directional;
    glm::dvec3 d = r.unit();
    d.z = std::abs(d.z) + 0.2;  // mostly toward the viewer's side, so the probes are lit
    l.positionEye = glm::dvec4(glm::normalize(d), 0.0);
    lightColors(l);
    s.lights.push_back(l);
  }
  for (int i = 0; i < cfg.point + cfg.spot; ++i) {
    Light l;
    l.name = (i < cfg.point ? "point " : "spot ") + std::to_string(i);
    l.type = i < cfg.point ? LightType::Point : LightType::Spot;
    const glm::dvec3 p{r.uniform(-4, 4), r.uniform(-3, 3), r.uniform(-8, 1)};
    l.positionEye = glm::dvec4(p, 1.0);
    lightColors(l);
    if (cfg.attenuation)
      l.attenuation = {r.uniform(0.2, 2.0), r.chance(0.7) ? r.uniform(0.0, 0.5) : 0.0,
                       r.chance(0.7) ? r.uniform(0.0, 0.2) : 0.0};
    if (l.type == LightType::Spot) {
      // Aim at a random point of the probes' volume: some probes in the cone, some outside.
      const glm::dvec3 target{r.uniform(-3, 3), r.uniform(-2, 2), r.uniform(-10, -2)};
      l.spotDirectionEye = glm::normalize(target - p);
      l.spotCutoffDegrees = r.chance(0.1) ? 90.0 : r.uniform(5.0, 89.0);
      l.spotExponent = r.chance(0.15) ? pick(r, {0.0, 128.0}) : r.uniform(0.0, 128.0);
    }
    s.lights.push_back(l);
  }

  const double tanHalf = std::tan(0.5 * s.camera.yfovRadians);
  const Viewport vp{kSize, kSize};
  for (int cj = 0; cj < kCells; ++cj)
    for (int ci = 0; ci < kCells; ++ci) {
      Material m;
      m.name = "probe " + std::to_string(ci) + "," + std::to_string(cj);
      m.hasExtension = !cfg.gltfRule;
      m.front = randomFace(r, cfg);
      m.back = cfg.twoSide ? randomFace(r, cfg) : m.front;
      if (cfg.frontShininessZero) m.front.shininess = 0.0;
      m.doubleSided = cfg.backFacing;
      s.materials.push_back(m);

      Mesh mesh;
      mesh.name = m.name;
      mesh.material = int(s.materials.size()) - 1;
      const bool front = !cfg.backFacing || r.chance(0.5);
      const double depth = r.uniform(1.5, 12.0);
      // Window position of the provoking corner, and the pixel read inside the triangle.
      const double xw = ci * kCellPixels + 4.0, yw = cj * kCellPixels + 4.0;
      auto eyeAt = [&](double x, double y) {
        const double xNdc = 2.0 * x / vp.width - 1.0, yNdc = 2.0 * y / vp.height - 1.0;
        return glm::dvec3(xNdc * tanHalf * vp.aspect() * depth, yNdc * tanHalf * depth, -depth);
      };
      glm::dvec3 n = r.unit();
      if (!cfg.unnormalized || r.chance(0.2))
        n = glm::normalize(n);
      else
        n *= r.uniform(0.5, 1.6);
      // Normals toward the viewer's half mostly, so diffuse and specular are exercised.
      if (n.z < 0.0 && r.chance(0.7)) n.z = -n.z;
      if (!front) n = -n;  // the back side's lighting uses -n: keep it lit as often
      const glm::dvec4 vc(r.color(), r.uniform());
      auto color = [&](const glm::dvec3&) { return vc; };
      const ColorFunction cf = cfg.vertexColors ? ColorFunction(color) : ColorFunction();
      const std::uint32_t a = addVertex(mesh, eyeAt(xw, yw), n, cf);
      const std::uint32_t b = addVertex(mesh, eyeAt(xw + kLegPixels, yw), r.unit(), cf);
      const std::uint32_t c = addVertex(mesh, eyeAt(xw, yw + kLegPixels), r.unit(), cf);
      if (cfg.vertexColors) {  // the other corners' colours must not matter
        mesh.colors[b] = glm::dvec4(r.color(), 1.0);
        mesh.colors[c] = glm::dvec4(r.color(), 1.0);
      }
      if (front)
        mesh.triangles.push_back({{a, b, c}, 0});
      else
        mesh.triangles.push_back({{a, c, b}, 0});
      mesh.vertexColorDrivesMaterial = cfg.gltfRule && cfg.vertexColors && !cfg.colorMaterial;
      computeFacetNormals(mesh);
      probes->push_back({s.meshes.size(), ci * kCellPixels + 12, cj * kCellPixels + 12, front});
      s.meshes.push_back(std::move(mesh));
    }
  return s;
}

}  // namespace shadelab::oracle
