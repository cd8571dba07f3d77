#include "src/core/scene/retessellate.h"

#include <algorithm>
#include <cmath>

#include "src/core/math/vecmath.h"
#include "src/core/util/error.h"

namespace shadelab {

namespace {

// A point of a surface's (u, v) grid in model space, with its unit outward normal.
struct SurfacePoint {
  glm::dvec3 pModel, nModel;
};

// Two unit vectors completing `axis` to an orthonormal frame.
void frameAround(const glm::dvec3& axis, glm::dvec3& e1, glm::dvec3& e2) {
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  e1 = glm::normalize(glm::cross(helper, axis));
  e2 = glm::cross(axis, e1);
}

struct Grid {
  int around = 0, across = 0;  // cells in u (around the axis) and v
  bool poles = false;          // the v = 0 and v = 1 rows are single points (sphere)
};

Grid gridFor(Surface::Type type, int segments) {
  switch (type) {
    case Surface::Type::Sphere: return {segments, std::max(2, segments / 2), true};
    case Surface::Type::Cylinder: return {segments, 1, false};
    case Surface::Type::Torus: return {segments, std::max(3, segments / 2), false};
    default: return {};
  }
}

// u, v in [0, 1]: u around the axis, v from pole to pole (sphere), along the height
// (cylinder) or around the tube (torus).
SurfacePoint evaluate(const Surface& s, double u, double v) {
  const double kTwoPi = 2.0 * M_PI;
  if (s.type == Surface::Type::Sphere) {
    const double theta = M_PI * v, phi = kTwoPi * u;
    // The parametrisation of `shadelab scene sphere`, so N here is the generator's N.
    const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
    return {s.center + s.radius * n, n};
  }
  const glm::dvec3 axis = glm::normalize(s.axis);
  glm::dvec3 e1, e2;
  frameAround(axis, e1, e2);
  const double phi = kTwoPi * u;
  const glm::dvec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
  if (s.type == Surface::Type::Cylinder)
    return {s.center + (v - 0.5) * s.height * axis + s.radius * radial, radial};
  const double psi = kTwoPi * v;  // torus
  const glm::dvec3 n = std::cos(psi) * radial + std::sin(psi) * axis;
  return {s.center + s.majorRadius * radial + s.minorRadius * n, n};
}

bool retessellatable(const Mesh& m, std::string* why) {
  if (!m.surface) return false;
  const Surface::Type t = m.surface->type;
  if (t == Surface::Type::Bilinear || t == Surface::Type::Subdivision) {
    if (why)
      *why = m.name + ": a " + std::string(t == Surface::Type::Bilinear ? "bilinear" : "subdivision") +
             " surface's tessellation is its control mesh; kept as it is";
    return false;
  }
  for (const glm::dvec4& c : m.colors)
    if (c != m.colors.front()) {
      if (why) *why = m.name + ": its vertex colours differ, and new vertices would have none; kept as it is";
      return false;
    }
  return true;
}

Mesh retessellateMesh(const Mesh& old, int segments, const SceneState& state) {
  const Surface& s = *old.surface;
  const Grid g = gridFor(s.type, segments);
  Mesh m;
  m.name = old.name;
  m.nodeIndex = old.nodeIndex;
  m.meshIndex = old.meshIndex;
  m.primitiveIndex = old.primitiveIndex;
  m.eyeFromModel = old.eyeFromModel;
  m.normalEyeFromModel = old.normalEyeFromModel;
  m.material = old.material;
  m.vertexColorDrivesMaterial = old.vertexColorDrivesMaterial;
  m.surface = old.surface;

  // Vertices: (around + 1) x (across + 1), the seam column repeated so u runs 0 .. 1.
  std::vector<glm::dvec3> outwardEye;  // un-normalised GL normals, for the winding decision
  const auto index = [&](int i, int j) { return std::uint32_t(j * (g.around + 1) + i); };
  for (int j = 0; j <= g.across; ++j)
    for (int i = 0; i <= g.around; ++i) {
      const SurfacePoint p = evaluate(s, double(i) / g.around, double(j) / g.across);
      m.positionsEye.push_back(transformPoint(m.eyeFromModel, p.pModel));
      const glm::dvec3 nEye = m.normalEyeFromModel * p.nModel;
      outwardEye.push_back(nEye);
      if (old.hasVertexNormals()) m.normalsEye.push_back(state.normalize ? normalizeOrZero(nEye) : nEye);
      if (old.hasVertexColors()) m.colors.push_back(old.colors.front());
    }

  // Cells as corner lists in (u, v) order; a sphere's pole cells are triangles.
  std::vector<std::vector<std::uint32_t>> cells;
  for (int j = 0; j < g.across; ++j)
    for (int i = 0; i < g.around; ++i) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      if (g.poles && j == 0)
        cells.push_back({a, c, d});
      else if (g.poles && j == g.across - 1)
        cells.push_back({a, b, c});
      else
        cells.push_back({a, b, c, d});
    }
  // One orientation for the whole grid: the one whose geometric normals agree with the outward
  // normals in eye space (a mirroring eyeFromModel flips it, as it flips the loader's files).
  double agreement = 0.0;
  for (const auto& cell : cells) {
    const glm::dvec3 geometric = glm::cross(m.positionsEye[cell[1]] - m.positionsEye[cell[0]],
                                            m.positionsEye[cell[2]] - m.positionsEye[cell[0]]);
    agreement += glm::dot(geometric, outwardEye[cell[0]] + outwardEye[cell[1]] + outwardEye[cell[2]]);
  }
  if (agreement < 0.0)
    for (auto& cell : cells) std::reverse(cell.begin() + 1, cell.end());

  const std::uint32_t lastOrFirst = state.provokingVertex == ProvokingVertex::Last ? 2u : 0u;
  if (!old.polygons.empty()) {
    for (const auto& cell : cells) {
      Polygon poly;
      poly.first = std::uint32_t(m.polygonVertices.size());
      poly.count = std::uint32_t(cell.size());
      poly.firstTriangle = std::uint32_t(m.triangles.size());
      m.polygonVertices.insert(m.polygonVertices.end(), cell.begin(), cell.end());
      for (std::size_t k = 1; k + 1 < cell.size(); ++k)
        m.triangles.push_back({{cell[0], cell[k], cell[k + 1]}, 0u});  // a polygon's first vertex
      m.polygons.push_back(poly);
    }
  } else {
    for (const auto& cell : cells)
      for (std::size_t k = 1; k + 1 < cell.size(); ++k)
        m.triangles.push_back({{cell[0], cell[k], cell[k + 1]}, lastOrFirst});
  }
  m.computeFacetNormals();
  return m;
}

}  // namespace

bool hasRetessellatableSurface(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const Mesh& m) { return retessellatable(m, nullptr); });
}

Scene retessellate(const Scene& scene, int segments, RetessellationReport* report, const std::string& where) {
  if (segments < 3)
    throw InputError(
        "", where,
        "each segment count must be >= 3 (got " + std::to_string(segments) + "); write e.g. 8,16,32");
  Scene out = scene;
  RetessellationReport r;
  for (Mesh& m : out.meshes) {
    std::string why;
    if (retessellatable(m, &why)) {
      m = retessellateMesh(m, segments, scene.state);
      ++r.retessellated;
    } else if (m.surface) {
      r.kept.push_back(why);
    }
  }
  if (report) *report = r;
  return out;
}

}  // namespace shadelab
