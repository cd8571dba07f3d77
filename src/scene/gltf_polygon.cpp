#include "scene/gltf_polygon.h"

#include <cmath>
#include <string>

namespace shadelab::gltf {

namespace {
constexpr double kPlanarTolerance = 1e-6;   // distance off the plane / polygon size
constexpr double kDegenerateArea = 1e-12;   // |area| / size^2
constexpr double kConvexTolerance = 1e-9;   // signed area of a turn / size^2
}  // namespace

void validatePolygons(const std::vector<glm::dvec3>& positions,
                      const std::vector<std::uint32_t>& polygonVertices,
                      const std::vector<Polygon>& polygons, const JsonNode& where) {
  std::vector<glm::dvec3> p;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const Polygon& poly = polygons[k];
    const std::size_t n = poly.count;
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = positions[polygonVertices[poly.first + i]];
    const std::string label = "polygon " + std::to_string(k) + " (" + std::to_string(n) + " vertices)";

    double size = 0.0;
    for (std::size_t i = 1; i < n; ++i) size = std::max(size, glm::length(p[i] - p[0]));
    // Newell's normal: twice the vector area, robust for any planar polygon.
    glm::dvec3 newell(0.0);
    for (std::size_t i = 0; i < n; ++i) newell += glm::cross(p[i], p[(i + 1) % n]);
    const double area2 = glm::length(newell);
    if (!(size > 0.0) || !(area2 > kDegenerateArea * size * size))
      where.fail(label + " is degenerate (zero area or all vertices collinear); remove it or fix "
                         "its vertices");
    const glm::dvec3 normal = newell / area2;
    for (std::size_t i = 0; i < n; ++i) {
      if (glm::length(p[(i + 1) % n] - p[i]) <= kDegenerateArea * size)
        where.fail(label + " repeats vertex " + std::to_string(i) + " (a zero-length edge)");
      const double off = std::abs(glm::dot(p[i] - p[0], normal));
      if (off > kPlanarTolerance * size)
        where.fail(label + " is not planar: vertex " + std::to_string(i) + " lies " +
                   std::to_string(off) + " off the polygon's plane; split it into planar polygons");
    }
    // Convex (and simple): every vertex lies on the inner side of every edge. This also
    // refuses star polygons, whose turns all have the same sign.
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 a = p[i], e = p[(i + 1) % n] - a;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || j == (i + 1) % n) continue;
        const double side = glm::dot(glm::cross(e, p[j] - a), normal);
        if (side < -kConvexTolerance * size * size)
          where.fail(label + " is not convex: vertex " + std::to_string(j) +
                     " lies outside its edge " + std::to_string(i) + "-" +
                     std::to_string((i + 1) % n) + "; split it into convex polygons");
      }
    }
  }
}

}  // namespace shadelab::gltf
