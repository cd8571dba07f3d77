// The silhouette artefact (silhouette.h): a tessellated sphere's outline against the exact sphere's.
#include "src/analysis/artefacts/silhouette.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

namespace {

// Andrew's monotone chain: the convex hull, counter-clockwise, no collinear points.
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(),
            [](const glm::dvec2& a, const glm::dvec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  auto cross = [](const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double distanceToSegment(const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(q - (a + t * ab));
}

}  // namespace

void validate(const SilhouetteOptions& o, const RunContext& c) {
  if (o.segments.empty()) throw InputError("", "--segments", "give at least one tessellation");
  for (int n : o.segments)
    if (n < 3 || n > 4096) throw InputError("", "--segments", "each must be in 3..4096");
  validate(c);
}

SilhouetteResult runSilhouette(const SilhouetteOptions& o, const RunContext& c) {
  validate(o, c);
  SilhouetteResult result;
  ProgressBar bar("artefacts silhouette", std::int64_t(o.segments.size()));
  for (int n : o.segments) {
    bar.advance();
    generate::SphereOptions so;
    so.segments = n;
    so.rings = std::max(2, n / 2);
    const std::string name = "silhouette_N" + std::to_string(n);
    const Scene scene = writeAndLoad(generate::makeSphereScene(so, generate::CommonOptions{}), c, name);
    SHADELAB_CHECK(!scene.meshes.empty() && scene.meshes[0].surface.has_value());
    const Mesh& mesh = scene.meshes[0];
    const glm::dvec3 centreEye = glm::dvec3(mesh.eyeFromModel * glm::dvec4(mesh.surface->center, 1.0));
    const double distance = glm::length(centreEye);
    const double focalPixels = 0.5 * c.viewport.height / std::tan(0.5 * scene.camera.yfovRadians);
    const double angular = std::asin(std::min(1.0, mesh.surface->radius / distance));

    const RenderOutput exact = renderTruth(scene, c, render::Geometry::Exact);
    const RenderOutput tess = renderTruth(scene, c, render::Geometry::Mesh);
    const RenderOutput ras = renderRaster(scene, c, render::Method::Gouraud);
    SilhouettePoint p;
    p.segments = n;
    p.radiusPixels = focalPixels * std::tan(angular);
    p.bound = polygonalSilhouetteBound(p.radiusPixels, n);
    {
      std::vector<glm::dvec2> projected;
      for (const glm::dvec3& v : mesh.positionsEye) {
        const glm::dvec3 w = windowFromEye(scene.camera, c.viewport, v);
        projected.push_back({w.x, w.y});
      }
      const std::vector<glm::dvec2> hull = convexHull(projected);
      const glm::dvec3 cw = windowFromEye(scene.camera, c.viewport, centreEye);
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < hull.size(); ++i)
        nearest = std::min(nearest, distanceToSegment({cw.x, cw.y}, hull[i], hull[(i + 1) % hull.size()]));
      p.hullInset = p.radiusPixels - nearest;
    }
    p.tracerMesh = hausdorffDistance(tess.aovs, coverageChannel(tess), exact.aovs, coverageChannel(exact));
    p.raster = hausdorffDistance(ras.aovs, coverageChannel(ras), exact.aovs, coverageChannel(exact));
    Image diff(c.viewport.width, c.viewport.height, {"Y"});
    const int ce = coverageChannel(exact), ct = coverageChannel(tess);
    for (int y = 0; y < diff.height(); ++y)
      for (int x = 0; x < diff.width(); ++x) {
        diff.at(x, y, 0) = std::abs(exact.aovs.at(x, y, ce) - tess.aovs.at(x, y, ct));
        if (diff.at(x, y, 0) > 0.5f) ++p.coverageDifference;
      }
    result.series.push_back(p);
    writePng(c, name + "_exact", exact.color);
    writePng(c, name + "_mesh", tess.color);
    writeHeat(c, name + "_coverage_difference", diff, {}, "coverage mesh vs exact", 1.0);
  }
  return result;
}

json SilhouetteResult::toJson() const {
  json j;
  j["kind"] = "silhouette";
  j["description"] =
      "Hausdorff distance (pixels) between the coverage of a UV sphere of N segments and the exact "
      "sphere, against R (1 - cos(pi / N)) with R the projected radius in pixels, and against "
      "hull_inset: R minus the distance from the projected centre to the hull of the projected "
      "vertices (the prediction at this finite camera distance)";
  j["series"] = json::array();
  for (const SilhouettePoint& p : series)
    j["series"].push_back({{"segments", p.segments},
                           {"radius_pixels", p.radiusPixels},
                           {"bound", p.bound},
                           {"hull_inset", p.hullInset},
                           {"hausdorff_tracer_mesh", p.tracerMesh},
                           {"hausdorff_raster", p.raster},
                           {"coverage_difference_pixels", p.coverageDifference}});
  return j;
}

std::string SilhouetteResult::table() const {
  std::ostringstream s;
  s << "silhouette: Hausdorff distance to the exact sphere (px)\n";
  s << "  segments  R(px)   bound  hull-inset  tracer-mesh  raster  diff-px\n";
  for (const SilhouettePoint& p : series) {
    char line[160];
    std::snprintf(line, sizeof line, "  %8d %6.1f %7.3f %11.3f %12.3f %7.3f %8ld\n", p.segments,
                  p.radiusPixels, p.bound, p.hullInset, p.tracerMesh, p.raster, p.coverageDifference);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts
