#include "src/core/scene/scene_lint.h"

#include "src/core/scene/float_precision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>

namespace shadelab {

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

// Where a mesh came from, as a JSON path when it has one.
std::string meshPath(const Mesh& m) {
  if (m.meshIndex < 0 || m.primitiveIndex < 0) return m.name.empty() ? "mesh" : m.name;  // not from glTF
  std::string s =
      "meshes[" + std::to_string(m.meshIndex) + "].primitives[" + std::to_string(m.primitiveIndex) + "]";
  if (m.nodeIndex >= 0) s += " (on nodes[" + std::to_string(m.nodeIndex) + "])";
  return s;
}

std::string attributePath(const Mesh& m, const char* attribute, std::uint32_t vertex) {
  if (m.meshIndex < 0 || m.primitiveIndex < 0) return meshPath(m) + " vertex " + std::to_string(vertex);
  return "meshes[" + std::to_string(m.meshIndex) + "].primitives[" + std::to_string(m.primitiveIndex) +
         "].attributes." + attribute + "[" + std::to_string(vertex) + "]";
}

std::string triangleText(const Mesh& m, std::size_t t) {
  const Triangle& tri = m.triangles[t];
  return meshPath(m) + ": triangle " + std::to_string(t) + " (vertices " + std::to_string(tri.v[0]) + ", " +
         std::to_string(tri.v[1]) + ", " + std::to_string(tri.v[2]) + ")";
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Zero area, to the precision of the (float) positions: the cross product's length against
// the squared longest edge. A repeated index is degenerate whatever the positions.
bool degenerate(const Mesh& m, const Triangle& t) {
  if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2]) return true;
  const glm::dvec3 &a = m.positionsEye[t.v[0]], &b = m.positionsEye[t.v[1]], &c = m.positionsEye[t.v[2]];
  const double longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return glm::length(glm::cross(b - a, c - a)) <= 1e-7 * longest;
}

// The duplicates among a mesh's triangles that are not degenerate: a triangle repeats an
// earlier one when both have the same three vertices, in any order. Gives how many repeat and
// the first that does (in mesh order). The triangles are bucketed by their smallest vertex
// (a counting sort, stable, so each bucket keeps mesh order) and each bucket sorted by its
// other two vertices: two arrays of 32-bit numbers, no allocation per triangle, and memory
// read mostly in order, since neighbouring triangles share vertices.
struct Duplicates {
  std::size_t count = 0;
  std::size_t first = std::numeric_limits<std::size_t>::max();
};

Duplicates findDuplicates(const Mesh& m, const std::vector<bool>& degenerate) {
  const auto sorted = [&m](std::uint32_t t) {
    std::array<std::uint32_t, 3> k{m.triangles[t].v[0], m.triangles[t].v[1], m.triangles[t].v[2]};
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    if (k[1] > k[2]) std::swap(k[1], k[2]);
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    return k;
  };
  const std::size_t vertices = m.positionsEye.size();
  const std::uint32_t triangles = std::uint32_t(m.triangles.size());
  // start[v + 1]: the kept triangles whose smallest vertex is v; then the end of v's bucket.
  std::vector<std::uint32_t> start(vertices + 1, 0);
  std::size_t kept = 0;
  for (std::uint32_t t = 0; t < triangles; ++t)
    if (!degenerate[t]) {
      ++start[sorted(t)[0] + 1];
      ++kept;
    }
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  // Filled from the back, so each bucket keeps mesh order; start[v + 1] ends as the first
  // slot of v's bucket, which ends where v + 1's begins (the last one at `kept`).
  std::vector<std::uint32_t> order(kept);
  for (std::uint32_t t = triangles; t-- > 0;)
    if (!degenerate[t]) order[--start[sorted(t)[0] + 1]] = t;
  Duplicates d;
  for (std::size_t v = 0; v < vertices; ++v) {
    const auto begin = order.begin() + std::ptrdiff_t(start[v + 1]);
    const auto end = order.begin() + std::ptrdiff_t(v + 2 <= vertices ? start[v + 2] : kept);
    if (end - begin < 2) continue;
    // By the other two vertices, then by mesh order: the first of each run is the original.
    std::sort(begin, end, [&sorted](std::uint32_t a, std::uint32_t b) {
      const auto ka = sorted(a), kb = sorted(b);
      return ka[1] != kb[1] ? ka[1] < kb[1] : (ka[2] != kb[2] ? ka[2] < kb[2] : a < b);
    });
    for (auto it = begin + 1; it != end; ++it) {
      const auto k = sorted(*it), previous = sorted(*(it - 1));
      if (k[1] != previous[1] || k[2] != previous[2]) continue;
      ++d.count;
      d.first = std::min<std::size_t>(d.first, *it);
    }
  }
  return d;
}

void lintLights(const Scene& scene, const std::string& file, std::vector<std::string>& out) {
  std::size_t total = scene.lights.size(), emulated = 0;
  for (const AreaLight& a : scene.areaLights)
    emulated += std::size_t(a.emulationM) * std::size_t(a.emulationN);
  total += emulated;
  if (total <= std::size_t(kGlMaxLights)) return;
  // The first light past the limit, in the order a GL renderer would enable them.
  std::string example;
  if (scene.lights.size() > std::size_t(kGlMaxLights)) {
    const Light& l = scene.lights[std::size_t(kGlMaxLights)];
    example = l.source.empty() ? "light '" + l.name + "'" : l.source;
  } else {
    std::size_t count = scene.lights.size();
    for (const AreaLight& a : scene.areaLights) {
      count += std::size_t(a.emulationM) * std::size_t(a.emulationN);
      if (count > std::size_t(kGlMaxLights)) {
        example = (a.source.empty() ? "area light '" + a.name + "'" : a.source) +
                  ".extensions.SHADELAB_fixed_function.areaLight";
        break;
      }
    }
  }
  std::string what = plural(total, "light", "lights");
  if (emulated)
    what += " (" + std::to_string(emulated) + " of them the m x n emulation of " +
            plural(scene.areaLights.size(), "area light", "area lights") + ")";
  out.push_back(file + ": " + example + ": the scene has " + what +
                "; GL 2.1 guarantees only MAX_LIGHTS = 8, so a GL renderer may draw only the first 8; "
                "remove lights or lower an area light's emulation");
}

void lintMeshes(const Scene& scene, const std::string& file, std::vector<std::string>& out) {
  std::size_t zeroNormals = 0, degenerateCount = 0, duplicates = 0, unreferenced = 0;
  std::string zeroExample, degenerateExample, duplicateExample, unreferencedExample;
  for (const Mesh& m : scene.meshes) {
    for (std::size_t v = 0; v < m.normalsEye.size(); ++v) {
      if (glm::dot(m.normalsEye[v], m.normalsEye[v]) > 0.0) continue;
      if (zeroNormals++ == 0) zeroExample = attributePath(m, "NORMAL", std::uint32_t(v));
    }
    std::vector<bool> used(m.positionsEye.size(), false);
    std::vector<bool> isDegenerate(m.triangles.size(), false);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Triangle& tri = m.triangles[t];
      for (std::uint32_t v : tri.v) used[v] = true;
      if (degenerate(m, tri)) {
        isDegenerate[t] = true;
        if (degenerateCount++ == 0) degenerateExample = triangleText(m, t);
      }
    }
    const Duplicates d = findDuplicates(m, isDegenerate);
    if (d.count > 0 && duplicates == 0) duplicateExample = triangleText(m, d.first);
    duplicates += d.count;
    for (std::size_t v = 0; v < used.size(); ++v)
      if (!used[v] && unreferenced++ == 0)
        unreferencedExample = attributePath(m, "POSITION", std::uint32_t(v));
  }
  if (zeroNormals)
    out.push_back(file + ": " + zeroExample + ": " +
                  plural(zeroNormals, "vertex normal is", "vertex normals are") +
                  " zero-length: the lighting model has no direction there (shading is black or arbitrary); "
                  "give every vertex a unit normal, or drop NORMAL for facet normals");
  if (degenerateCount)
    out.push_back(file + ": " + degenerateExample + ": " +
                  plural(degenerateCount, "triangle is", "triangles are") +
                  " degenerate (zero area): GL draws no fragment of them, so their vertex values reach no "
                  "pixel; remove them (in a strip they may be deliberate restarts)");
  if (duplicates)
    out.push_back(file + ": " + duplicateExample + ": " +
                  plural(duplicates, "triangle repeats", "triangles repeat") +
                  " the vertices of an earlier one (in either winding): the copies fight in the depth "
                  "buffer; remove the duplicates");
  if (unreferenced)
    out.push_back(file + ": " + unreferencedExample + ": " +
                  plural(unreferenced, "vertex is", "vertices are") +
                  " referenced by no triangle: they cost a vertex-stage evaluation and shade nothing; "
                  "drop them from the vertex arrays");
}

void lintDepth(const Scene& scene, const std::string& file, std::vector<std::string>& out) {
  const Camera& cam = scene.camera;
  if (cam.projection != Camera::Projection::Perspective || !(cam.znear > 0.0)) return;
  double farthest = 0.0;
  for (const Mesh& m : scene.meshes)
    for (const glm::dvec3& p : m.positionsEye) farthest = std::max(farthest, -p.z);
  if (cam.hasFarPlane()) farthest = std::min(farthest, cam.zfar);
  const double bits = depthBitsLost(cam, farthest);
  if (!(bits > kDepthBitsLostWarning)) return;
  // d(window depth)/dz = n f / ((f - n) z^2) (infinite far: n / z^2); one step of 2^-24.
  const double slope = cam.hasFarPlane()
                           ? cam.znear * cam.zfar / ((cam.zfar - cam.znear) * farthest * farthest)
                           : cam.znear / (farthest * farthest);
  const double step = 1.0 / (slope * std::ldexp(1.0, kAssumedDepthBits));
  const std::string where = scene.cameraSource.empty() ? "camera '" + cam.name + "'" : scene.cameraSource;
  out.push_back(file + ": " + where + ": " +
                format("znear %.4g with geometry out to eye depth %.4g (far/near %.3g): a 24-bit depth "
                       "buffer loses about %.1f of its bits before that depth",
                       cam.znear, farthest, farthest / cam.znear, std::min(bits, double(kAssumedDepthBits))) +
                (bits >= kAssumedDepthBits
                     ? " (all of them: depth cannot separate surfaces there)"
                     : format(", resolving depth there only in steps of %.3g scene units", step)) +
                "; raise znear toward the nearest geometry");
}

void lintFloatPrecision(const Scene& scene, const std::string& file, const Viewport& viewport,
                        std::vector<std::string>& out) {
  const ScenePrecision p = floatPrecisionOf(scene, viewport, /*perVertex=*/false);
  if (!(p.maxWindowPx > kFloatErrorWarningPx) || p.worstMesh < 0) return;
  const Mesh& m = scene.meshes[std::size_t(p.worstMesh)];
  const std::string where = m.nodeIndex >= 0 ? "nodes[" + std::to_string(m.nodeIndex) + "]" : m.name;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "float32 vertex arithmetic may move vertices by up to %.3g pixels at %dx%d (GL's coarsest "
      "snapping moves them by 0.044): the geometry is %.4g units from the world origin but %.4g from "
      "the eye, and a float modelview errs by a part in 10^7 of the former; move the scene and its "
      "camera towards the origin",
      p.maxWindowPx, viewport.width, viewport.height, p.worstWorldDistance, p.worstEyeDistance);
  out.push_back(file + ": " + where + ": " + line);
}

}  // namespace

double depthBitsLost(const Camera& camera, double eyeDistance) {
  if (camera.projection != Camera::Projection::Perspective || !(camera.znear > 0.0) ||
      !(eyeDistance > camera.znear))
    return 0.0;
  return std::log2(eyeDistance / camera.znear);
}

std::vector<std::string> lintScene(const Scene& scene, const std::string& file, const Viewport& viewport) {
  std::vector<std::string> out;
  lintLights(scene, file, out);
  lintMeshes(scene, file, out);
  lintDepth(scene, file, out);
  lintFloatPrecision(scene, file, viewport, out);
  return out;
}

}  // namespace shadelab
