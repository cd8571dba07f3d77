#include "src/render/scene_summary.h"
#include "src/core/shading/features.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace shadelab {

namespace {
std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string fmt(const glm::dvec3& v) {
  return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")";
}
std::string fmt(const glm::dvec4& v) {
  return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ", " + fmt(v.w) + ")";
}
const char* surfaceName(Surface::Type t) {
  switch (t) {
    case Surface::Type::Sphere: return "sphere";
    case Surface::Type::Cylinder: return "cylinder";
    case Surface::Type::Torus: return "torus";
    case Surface::Type::Bilinear: return "bilinear";
    case Surface::Type::Subdivision: return "subdivision";
  }
  return "?";
}
void describeFace(std::ostringstream& s, const char* label, const MaterialFace& f) {
  s << "    " << label << ": ambient " << fmt(f.ambient) << " diffuse " << fmt(f.diffuse) << " specular "
    << fmt(f.specular) << " emission " << fmt(f.emission) << " shininess " << fmt(f.shininess) << "\n";
}
}  // namespace

std::string describeScene(const Scene& scene, const Viewport& vp) {
  std::ostringstream s;
  s << "scene: " << scene.sourceFile << "\n";
  std::size_t polygons = 0;
  for (const Mesh& m : scene.meshes) polygons += m.polygons.size();
  s << "counts: " << scene.meshes.size() << " primitives, " << scene.triangleCount() << " triangles, "
    << polygons << " polygons, " << scene.vertexCount() << " vertices, " << scene.lights.size() << " lights, "
    << scene.areaLights.size() << " area lights, " << scene.materials.size() << " materials\n";
  const Camera& c = scene.camera;
  s << "camera: '" << c.name << "'" << (c.isDefault ? " (default, framing the scene)" : "") << ", ";
  if (c.projection == Camera::Projection::Perspective)
    s << "perspective yfov " << fmt(c.yfovRadians * 180.0 / M_PI) << " deg, aspect "
      << fmt(c.effectiveAspect(vp)) << (c.aspectRatio > 0 ? " (camera's)" : " (image's)");
  else
    s << "orthographic xmag " << fmt(c.xmag) << " ymag " << fmt(c.ymag);
  s << ", znear " << fmt(c.znear) << ", zfar " << (c.hasFarPlane() ? fmt(c.zfar) : "infinite") << "\n";
  s << "  eye in world " << fmt(glm::dvec3(c.worldFromEye[3])) << ", image " << vp.width << "x" << vp.height
    << "\n";
  s << "lights (eye space):\n";
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    s << "  [" << i << "] '" << l.name << "' " << lightTypeName(l.type) << " position " << fmt(l.positionEye)
      << " ambient " << fmt(l.ambient) << " diffuse " << fmt(l.diffuse) << " specular " << fmt(l.specular);
    if (l.isPositional()) s << " attenuation " << fmt(l.attenuation);
    if (l.hasSpot())
      s << " spot direction " << fmt(l.spotDirectionEye) << " exponent " << fmt(l.spotExponent) << " cutoff "
        << fmt(l.spotCutoffDegrees) << " deg";
    s << "\n";
  }
  for (std::size_t i = 0; i < scene.areaLights.size(); ++i) {
    const AreaLight& a = scene.areaLights[i];
    s << "  area [" << i << "] '" << a.name << "' centre " << fmt(a.centerEye) << " edges " << fmt(a.uEye)
      << " " << fmt(a.vEye) << " facing " << fmt(a.normalEye) << " emulation " << a.emulationM << "x"
      << a.emulationN << " diffuse " << fmt(a.pointLight.diffuse) << " attenuation "
      << fmt(a.pointLight.attenuation) << "\n";
  }
  s << "materials:\n";
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    s << "  [" << i << "] '" << m.name << "'" << (m.doubleSided ? " double-sided" : "")
      << (m.hasExtension ? "" : " (plain glTF)") << "\n";
    describeFace(s, "front", m.front);
    describeFace(s, "back ", m.back);
  }
  s << "primitives:\n";
  for (const Mesh& m : scene.meshes) {
    s << "  " << m.name << ": " << m.triangles.size() << " triangles, " << m.positionsEye.size()
      << " vertices" << (m.hasVertexNormals() ? "" : ", facet normals")
      << (m.hasVertexColors() ? ", vertex colours" : "");
    if (!m.polygons.empty()) s << ", " << m.polygons.size() << " polygons";
    if (m.surface) s << ", exact " << surfaceName(m.surface->type);
    s << ", material " << m.material << "\n";
  }
  const SceneState& st = scene.state;
  s << "state: lighting " << (st.lighting ? "on" : "off") << ", light model ambient "
    << fmt(st.lightModelAmbient) << ", local viewer " << (st.localViewer ? "yes" : "no") << ", two-side "
    << (st.twoSide ? "yes" : "no") << ", specular "
    << (st.specular == SpecularModel::Blinn ? "blinn" : "phong") << ", normalize "
    << (st.normalize ? "yes" : "no") << ", provoking vertex "
    << (st.provokingVertex == ProvokingVertex::Last ? "last" : "first") << ", fog "
    << fogModeName(st.fog.mode) << ", background " << fmt(st.background) << "\n";
  s << "features: " << featuresOf(scene).describe() << "\n";
  s << "warnings: " << scene.warnings.size() << "\n";
  for (const std::string& w : scene.warnings) s << "  " << w << "\n";
  return s.str();
}

}  // namespace shadelab
