#include "src/core/scene/gltf_polygon.h"

#include <cmath>
#include <string>

namespace shadelab::gltf {

namespace {
constexpr double kPlanarTolerance = 1e-6;  // distance off the plane / polygon size
constexpr double kDegenerateArea = 1e-12;  // |area| / size^2
constexpr double kConvexTolerance = 1e-9;  // signed area of a turn / size^2
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void validatePolygons(const std::vector<glm::dvec3>& positions,
                      const std::vector<std::uint32_t>& polygonVertices, const std::vector<Polygon>& polygons,
                      const JsonNode& where) {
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
    for (std::size_t i = 1; i + 1 < n; ++i) newell += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
    const double area2 = glm::length(newell);
    if (!(size > 0.0) || !(area2 > kDegenerateArea * size * size))
      where.fail(label +
                 " is degenerate (zero area or all vertices collinear); remove it or fix "
                 "its vertices");
    const glm::dvec3 normal = newell / area2;
    for (std::size_t i = 0; i < n; ++i) {
      if (glm::length(p[(i + 1) % n] - p[i]) <= kDegenerateArea * size)
        where.fail(label + " repeats vertex " + std::to_string(i) + " (a zero-length edge)");
      const double off = std::abs(glm::dot(p[i] - p[0], normal));
      if (off > kPlanarTolerance * size)
        where.fail(label + " is not planar: vertex " + std::to_string(i) + " lies " + std::to_string(off) +
                   " off the polygon's plane; split it into planar polygons");
    }
    // Convex and simple, in linear time: in the polygon's plane every turn is to the left
    // (or straight, within tolerance), and the turns add up to one full revolution. The sum
    // refuses star polygons, whose turns all have the same sign but wind twice.
    const glm::dvec3 u = glm::normalize(p[1] - p[0]);
    const glm::dvec3 w = glm::cross(normal, u);
    auto inPlane = [&](std::size_t i) {
      const glm::dvec3 d = p[i % n] - p[0];
      return glm::dvec2(glm::dot(d, u), glm::dot(d, w));
    };
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec2 a = inPlane(i + n - 1), b = inPlane(i), c = inPlane(i + 1);
      const glm::dvec2 e1 = b - a, e2 = c - b;
      const double cross = e1.x * e2.y - e1.y * e2.x;
      if (cross < -kConvexTolerance * size * size)
        where.fail(label + " is not convex: it turns right at vertex " + std::to_string(i) +
                   "; split it into convex polygons");
      turning += std::atan2(cross, glm::dot(e1, e2));
    }
    if (std::abs(turning - 2.0 * kPi) > 1e-6)
      where.fail(label + " is not a simple convex polygon: its edges wind " +
                 std::to_string(turning / (2.0 * kPi)) +
                 " times around it (a star or self-overlapping outline); split it into convex "
                 "polygons");
  }
}

}  // namespace shadelab::gltf
