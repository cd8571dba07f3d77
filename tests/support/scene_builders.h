// Meshes built in code for the tests, in eye space: a mesh from positions and indices, a quad,
// a grid, a UV sphere (SphereStyle: the three tessellations the tests are written against),
// vertices with a colour function, and facet normals the way the glTF loader computes them.
//
// What this does not offer: lights, materials, cameras or whole scenes (each area's tests set
// those up with their own values: tests/raster/test_scenes.h, tests/tracer/test_scenes.h,
// tests/oracle/oracle_scenes.h), GL strips and fans (tests/oracle/oracle_scenes.h), or glTF
// files (tests/scene/gltf_builder.h). Every builder makes counter-clockwise front faces with
// the provoking vertex at corner 2 (GL's "last").
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "src/core/math/vecmath.h"
#include "src/core/scene/scene.h"
#include "src/core/util/check.h"

namespace shadelab::test {

// Vertex colour as a function of the eye-space position (for meshes with COLOR_0).
using ColorFunction = std::function<glm::dvec4(const glm::dvec3& pEye)>;

// Recomputes Mesh::facetNormalsEye from the triangles: unit, zero for a degenerate triangle
// (normalizeOrZero, as the glTF loader does).
inline void computeFacetNormals(Mesh& mesh) {
  mesh.facetNormalsEye.clear();
  for (const Triangle& t : mesh.triangles) {
    const glm::dvec3 a = mesh.positionsEye[t.v[0]], b = mesh.positionsEye[t.v[1]],
                     c = mesh.positionsEye[t.v[2]];
    mesh.facetNormalsEye.push_back(normalizeOrZero(glm::cross(b - a, c - a)));
  }
}

// A mesh from positions and counter-clockwise triangles (three indices each), with optional
// vertex normals and colours, and its facet normals.
inline Mesh makeMesh(std::vector<glm::dvec3> positions, const std::vector<std::uint32_t>& indices,
                     std::vector<glm::dvec3> normals = {}, std::vector<glm::dvec4> colors = {}) {
  Mesh m;
  m.name = "test mesh";
  m.positionsEye = std::move(positions);
  m.normalsEye = std::move(normals);
  m.colors = std::move(colors);
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
    m.triangles.push_back({{indices[i], indices[i + 1], indices[i + 2]}, 2});
  computeFacetNormals(m);
  return m;
}

// Adds a vertex (its normal, and its colour when `color` is given); returns its index. A mesh
// has colours on every vertex or on none.
inline std::uint32_t addVertex(Mesh& mesh, const glm::dvec3& pEye, const glm::dvec3& nEye,
                               const ColorFunction& color = nullptr) {
  mesh.positionsEye.push_back(pEye);
  mesh.normalsEye.push_back(nEye);
  if (color) mesh.colors.push_back(color(pEye));
  SHADELAB_CHECK(mesh.colors.empty() || mesh.colors.size() == mesh.positionsEye.size());
  return std::uint32_t(mesh.positionsEye.size() - 1);
}

// A rectangle: corner + a u + b v for (a, b) in [0, 1]^2, vertices corner, corner + u,
// corner + u + v, corner + v, triangles (0, 1, 2) and (0, 2, 3), front side the one u x v
// points to.
struct QuadSpec {
  glm::dvec3 corner{0.0};
  glm::dvec3 u{1.0, 0.0, 0.0}, v{0.0, 1.0, 0.0};
  bool vertexNormals = true;         // normalize(u x v) at every vertex; false: facet normals only
  std::vector<glm::dvec4> colors{};  // none, or one per vertex in the order above
};
inline Mesh quadMesh(const QuadSpec& q, int material = -1) {
  Mesh m;
  m.name = "quad";
  m.material = material;
  m.positionsEye = {q.corner, q.corner + q.u, q.corner + q.u + q.v, q.corner + q.v};
  if (q.vertexNormals) {
    const glm::dvec3 n = glm::normalize(glm::cross(q.u, q.v));
    m.normalsEye = {n, n, n, n};
  }
  m.colors = q.colors;
  m.triangles = {{{0, 1, 2}, 2}, {{0, 2, 3}, 2}};
  computeFacetNormals(m);
  return m;
}

// A grid of nu x nv quads spanning origin + [0, 1] u + [0, 1] v, normal normalize(u x v) at
// every vertex (the front side), two triangles per quad; appended to `mesh` (facet normals are
// the caller's: computeFacetNormals once the mesh is complete).
inline void appendGrid(Mesh& mesh, const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v, int nu,
                       int nv, const ColorFunction& color = nullptr) {
  const glm::dvec3 n = glm::normalize(glm::cross(u, v));
  const std::uint32_t base = std::uint32_t(mesh.positionsEye.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      addVertex(mesh, origin + (double(i) / nu) * u + (double(j) / nv) * v, n, color);
  auto at = [&](int i, int j) { return base + std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      mesh.triangles.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, 2});
      mesh.triangles.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}, 2});
    }
}

// How a UV sphere's latitude-longitude grid becomes triangles. Vertex (s, k) sits at polar angle
// theta = pi s / stacks from +Y and azimuth phi = 2 pi k / slices from +X, ring by ring from the
// top; each grid quad has corners A = (s, k), B = (s, k + 1), C = (s + 1, k + 1), D = (s + 1, k).
// The styles differ in ways tests depend on (a watertight count, pixel-exact images, the
// provoking vertex), so each is kept exactly as the tests were written against it.
enum class SphereStyle {
  // phi turns from +X toward +Z; the poles and the seam (k = slices) are welded to shared exact
  // positions, so the mesh is closed; quads are cut into (A, B, D) and (B, C, D), none at the
  // degenerate pole corners. The rasterizer tests' sphere (Watertight.* counts on it).
  Closed,
  // Closed's grid and cut, but unwelded (the bottom pole and the seam are computed, a rounding
  // error apart) and the second triangle listed (D, B, C), so its provoking vertex is C. The
  // Mesa oracle scenes' sphere.
  Unwelded,
  // phi turns from +X toward -Z (the mirror image); unwelded; quads cut along A-C into (A, D, C)
  // and (A, C, B), with the first band's (A, D, C) and the last band's (A, C, B) left out. Those
  // are the pole caps: this sphere is open at both poles (one band's width), its first and last
  // bands being degenerate slivers. The tracer tests' sphere.
  OpenPoles,
};

struct SphereSpec {
  glm::dvec3 center{0.0};
  double radius = 1.0;
  int stacks = 8;   // latitude bands, pole to pole (eye Y)
  int slices = 16;  // sectors around the axis
  SphereStyle style = SphereStyle::Closed;
  // center and radius are then in model space: positions are eyeFromModel applied to them,
  // normals normalize(normalMatrix n), and the mesh's eyeFromModel and normalEyeFromModel set.
  std::optional<glm::dmat4> eyeFromModel{};
  bool exactSurface = false;  // declare Surface::Type::Sphere (center, radius; model space)
  ColorFunction color{};      // vertex colours, when given
};

// Appends the sphere's vertices (smooth normals) and triangles to `mesh`; facet normals are the
// caller's (computeFacetNormals once the mesh is complete).
inline void appendSphere(Mesh& mesh, const SphereSpec& s) {
  constexpr double kPi = std::numbers::pi;
  const bool welded = s.style == SphereStyle::Closed;
  if (s.eyeFromModel) {
    mesh.eyeFromModel = *s.eyeFromModel;
    mesh.normalEyeFromModel = glm::transpose(glm::inverse(glm::dmat3(*s.eyeFromModel)));
  }
  const std::uint32_t base = std::uint32_t(mesh.positionsEye.size());
  for (int i = 0; i <= s.stacks; ++i) {
    const double theta = kPi * i / s.stacks;
    for (int j = 0; j <= s.slices; ++j) {
      const double phi = 2.0 * kPi * (welded ? j % s.slices : j) / s.slices;
      const double z = std::sin(theta) * std::sin(phi);
      glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                   s.style == SphereStyle::OpenPoles ? -z : z);
      if (welded && i == 0) n = glm::dvec3(0, 1, 0);
      if (welded && i == s.stacks) n = glm::dvec3(0, -1, 0);
      if (s.eyeFromModel)
        addVertex(mesh, glm::dvec3(*s.eyeFromModel * glm::dvec4(s.center + s.radius * n, 1.0)),
                  glm::normalize(mesh.normalEyeFromModel * n), s.color);
      else
        addVertex(mesh, s.center + s.radius * n, n, s.color);
    }
  }
  auto at = [&](int i, int j) { return base + std::uint32_t(i * (s.slices + 1) + j); };
  for (int i = 0; i < s.stacks; ++i)
    for (int j = 0; j < s.slices; ++j) {
      const std::uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      const bool first = i == 0, last = i == s.stacks - 1;
      switch (s.style) {
        case SphereStyle::Closed:
          if (!first) mesh.triangles.push_back({{a, b, d}, 2});
          if (!last) mesh.triangles.push_back({{b, c, d}, 2});
          break;
        case SphereStyle::Unwelded:
          if (!first) mesh.triangles.push_back({{a, b, d}, 2});
          if (!last) mesh.triangles.push_back({{d, b, c}, 2});
          break;
        case SphereStyle::OpenPoles:
          if (!first) mesh.triangles.push_back({{a, d, c}, 2});
          if (!last) mesh.triangles.push_back({{a, c, b}, 2});
          break;
      }
    }
  if (s.exactSurface) {
    Surface surface;
    surface.type = Surface::Type::Sphere;
    surface.center = s.center;
    surface.radius = s.radius;
    mesh.surface = surface;
  }
}

// The sphere as a mesh of its own, named "sphere", with its facet normals.
inline Mesh sphereMesh(const SphereSpec& s, int material = -1) {
  Mesh m;
  m.name = "sphere";
  m.material = material;
  appendSphere(m, s);
  computeFacetNormals(m);
  return m;
}

}  // namespace shadelab::test
