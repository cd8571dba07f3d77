// The artefact runs (artefact_runs.h). Shared steps live in the anonymous namespace at the top:
// write + load a generated scene, render truth and raster variants, pixel masks, images.
#include "src/analysis/artefacts/artefact_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/analysis/artefacts/measures.h"
#include "src/analysis/compare/heatmap.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/image/image_io.h"
#include "raster/rasterizer.h"
#include "src/core/scene/gltf_loader.h"
#include "tracer/tracer.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

std::string pathIn(const RunContext& c, const std::string& name) {
  return (std::filesystem::path(c.outDir) / name).string();
}

// Writes the generated glTF into the output folder and loads it back as a user's file would be.
Scene writeAndLoad(const json& gltf, const RunContext& c, const std::string& name) {
  const std::string path = pathIn(c, name + ".gltf");
  writeTextFileAtomically(path, gltf.dump(1));
  LoadOptions lo;
  lo.viewport = c.viewport;
  return loadScene(path, lo);
}

// Lighting off and no lights: the colour is the interpolated vertex value itself.
generate::CommonOptions unlitCommon() {
  generate::CommonOptions common;
  common.state.lighting = false;
  common.lights.none = true;
  return common;
}

RenderOutput renderTruth(const Scene& scene, const RunContext& c,
                         tracer::Geometry geometry = tracer::Geometry::Auto) {
  tracer::TraceOptions o;
  o.viewport = c.viewport;
  o.threads = c.threads;
  o.progress = c.progress;
  o.geometry = geometry;
  o.aovs.coverage = true;
  return tracer::render(scene, o);
}

raster::RasterOptions rasterOptions(const RunContext& c) {
  raster::RasterOptions o;
  o.viewport = c.viewport;
  o.threads = c.threads;
  o.progress = c.progress;
  o.aovs.coverage = true;
  return o;
}

RenderOutput renderRaster(const Scene& scene, const RunContext& c, raster::Shading shading,
                          raster::Interpolation interpolation = raster::Interpolation::Perspective,
                          raster::PolygonMode polygons = raster::PolygonMode::Native) {
  raster::RasterOptions o = rasterOptions(c);
  o.shading = shading;
  o.interpolation = interpolation;
  o.polygons = polygons;
  return raster::render(scene, o);
}

int coverageChannel(const RenderOutput& r) {
  const int ch = r.aovs.channelIndex("coverage");
  SHADELAB_CHECK(ch >= 0);
  return ch;
}

// Pixels fully covered in every render (spp 1: the centre sample hit in each).
std::vector<std::uint8_t> fullyCoveredInAll(const std::vector<const RenderOutput*>& renders) {
  const Image& first = renders.front()->color;
  std::vector<std::uint8_t> mask(std::size_t(first.width()) * std::size_t(first.height()), 1);
  for (const RenderOutput* r : renders) {
    const int ch = coverageChannel(*r);
    for (int y = 0; y < first.height(); ++y)
      for (int x = 0; x < first.width(); ++x)
        if (!(r->aovs.at(x, y, ch) >= 1.0f)) mask[std::size_t(y) * first.width() + x] = 0;
  }
  return mask;
}

// |a - b| of channel 0 where the mask is set, 0 elsewhere; one channel.
Image absDifference(const Image& a, const Image& b, const std::vector<std::uint8_t>& mask) {
  Image d(a.width(), a.height(), {"Y"});
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (mask[std::size_t(y) * a.width() + x]) d.at(x, y, 0) = std::abs(a.at(x, y, 0) - b.at(x, y, 0));
  return d;
}

double maxOf(const Image& single) {
  double m = 0;
  for (float v : single.data()) m = std::max(m, double(v));
  return m;
}

void writePng(const RunContext& c, const std::string& name, const Image& image) {
  if (c.writeImages) writeImage(pathIn(c, name + ".png"), image);
}

void writeHeat(const RunContext& c, const std::string& name, const Image& error,
               const std::vector<std::uint8_t>& mask, const std::string& title, double scaleMax = 0) {
  if (!c.writeImages) return;
  compare::PixelMask pm{error.width(), error.height(), mask};
  compare::HeatmapOptions ho;
  ho.title = title;
  ho.scaleMax = scaleMax;
  writeImage(pathIn(c, name + ".png"), compare::renderHeatmap(error, ho, pm));
}

std::string fmt(double v, int precision = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

// Bilinear sample of channel 0 at the continuous file position (fx, fy), pixel centres at +0.5.
double sampleBilinear(const Image& im, double fx, double fy) {
  const double px = std::clamp(fx - 0.5, 0.0, double(im.width() - 1));
  const double py = std::clamp(fy - 0.5, 0.0, double(im.height() - 1));
  const int x0 = std::min(int(px), im.width() - 2 < 0 ? 0 : im.width() - 2);
  const int y0 = std::min(int(py), im.height() - 2 < 0 ? 0 : im.height() - 2);
  const int x1 = std::min(x0 + 1, im.width() - 1), y1 = std::min(y0 + 1, im.height() - 1);
  const double tx = px - x0, ty = py - y0;
  const double top = (1 - tx) * im.at(x0, y0, 0) + tx * im.at(x1, y0, 0);
  const double bottom = (1 - tx) * im.at(x0, y1, 0) + tx * im.at(x1, y1, 0);
  return (1 - ty) * top + ty * bottom;
}

// The field of view that frames `points` seen from eye toward target, with a margin.
double framingFovDegrees(const glm::dvec3& eye, const glm::dvec3& target,
                         const std::vector<glm::dvec3>& points, double aspect) {
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 s = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0)));
  const glm::dvec3 u = glm::cross(s, f);
  double t = 0;
  for (const glm::dvec3& p : points) {
    const glm::dvec3 d = p - eye;
    const double z = glm::dot(d, f);
    SHADELAB_CHECK(z > 0);
    t = std::max({t, std::abs(glm::dot(d, u)) / z, std::abs(glm::dot(d, s)) / z / aspect});
  }
  return 2.0 * std::atan(1.1 * t) * 180.0 / kPi;
}

}  // namespace

const std::vector<std::string>& artefactKinds() {
  static const std::vector<std::string> kinds{"perspective", "silhouette", "orientation",
                                              "tvertex",     "highlight",  "machband",
                                              "normals",     "fog",        "attenuation"};
  return kinds;
}

// ==== perspective ====

PerspectiveResult runPerspective(const PerspectiveOptions& o, const RunContext& c) {
  if (o.lengths.empty()) throw InputError("", "--lengths", "give at least one floor length");
  for (double l : o.lengths)
    if (!(l > 0 && std::isfinite(l)))
      throw InputError("", "--lengths", "each length must be a positive number");
  if (!(o.cameraHeight > 0)) throw InputError("", "--camera-height", "must be positive");
  if (!(o.cameraBack >= 0)) throw InputError("", "--camera-back", "must be >= 0");
  PerspectiveResult result;
  ProgressBar bar("artefacts perspective", std::int64_t(o.lengths.size()));
  for (std::size_t k = 0; k < o.lengths.size(); ++k) {
    const double length = o.lengths[k];
    generate::RecedingOptions ro;
    ro.cellsAcross = 1;
    ro.cellsAlong = 1;
    ro.width = o.width;
    ro.length = length;
    ro.pattern = generate::Pattern::Stripes;  // row j has value j % 2: 0 near, 1 far
    ro.patternValues = {0.0, 1.0};
    generate::CommonOptions common = unlitCommon();
    const glm::dvec3 eye(0.0, o.cameraHeight, o.cameraBack), target(0.0, 0.0, -0.5 * length);
    const double hw = 0.5 * o.width;
    common.camera.position = eye;
    common.camera.lookAt = target;
    common.camera.yfovDegrees = framingFovDegrees(
        eye, target, {{-hw, 0, 0}, {hw, 0, 0}, {-hw, 0, -length}, {hw, 0, -length}}, c.viewport.aspect());
    common.camera.znear = 0.01;
    common.material.doubleSided = true;
    const std::string name = "perspective_L" + fmt(length);
    const Scene scene = writeAndLoad(generate::makeRecedingScene(ro, common), c, name);

    double wMin = std::numeric_limits<double>::infinity(), wMax = 0;
    for (const Mesh& m : scene.meshes)
      for (const glm::dvec3& p : m.positionsEye) wMin = std::min(wMin, -p.z), wMax = std::max(wMax, -p.z);

    const RenderOutput truth = renderTruth(scene, c);
    const RenderOutput screen =
        renderRaster(scene, c, raster::Shading::Gouraud, raster::Interpolation::Screen);
    const RenderOutput persp =
        renderRaster(scene, c, raster::Shading::Gouraud, raster::Interpolation::Perspective);
    const auto mask = fullyCoveredInAll({&truth, &screen, &persp});
    const Image eScreen = absDifference(screen.color, truth.color, mask);
    const Image ePersp = absDifference(persp.color, truth.color, mask);
    const Image eRaster = absDifference(screen.color, persp.color, mask);

    PerspectivePoint p;
    p.length = length;
    p.r = wMax / wMin;
    p.bound = perspectiveErrorBound(p.r);
    p.measured = maxOf(eScreen);
    p.perspectiveVsTruth = maxOf(ePersp);
    p.measuredRasterOnly = maxOf(eRaster);
    p.pixels = long(std::count(mask.begin(), mask.end(), std::uint8_t(1)));
    result.series.push_back(p);

    writePng(c, name + "_truth", truth.color);
    writePng(c, name + "_screen", screen.color);
    writePng(c, name + "_perspective", persp.color);
    writeHeat(c, name + "_screen_error", eScreen, mask, "screen vs truth", 0.5);
    bar.advance();
  }
  return result;
}

json PerspectiveResult::toJson() const {
  json j;
  j["kind"] = "perspective";
  j["description"] =
      "max |screen-space - ground truth| of a value running 0..1 from the near to the far edge of "
      "a floor, against the analytic bound (sqrt(r)-1)/(sqrt(r)+1), r = w_far / w_near";
  j["series"] = json::array();
  for (const PerspectivePoint& p : series)
    j["series"].push_back({{"length", p.length},
                           {"r", p.r},
                           {"measured", p.measured},
                           {"bound", p.bound},
                           {"perspective_vs_truth", p.perspectiveVsTruth},
                           {"screen_vs_perspective", p.measuredRasterOnly},
                           {"pixels", p.pixels}});
  return j;
}

std::string PerspectiveResult::table() const {
  std::ostringstream s;
  s << "perspective: max parameter error of screen-space interpolation\n";
  s << "  length        r   measured      bound  persp-vs-truth\n";
  for (const PerspectivePoint& p : series) {
    char line[160];
    std::snprintf(line, sizeof line, "  %6.3g %8.4g %10.4f %10.4f %15.2e\n", p.length, p.r, p.measured,
                  p.bound, p.perspectiveVsTruth);
    s << line;
  }
  return s.str();
}

// ==== orientation ====

const OrientationMethod& OrientationResult::method(const std::string& name) const {
  for (const OrientationMethod& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown orientation method");
  return methods.front();
}

OrientationResult runOrientation(const OrientationOptions& o, const RunContext& c) {
  if (o.angles < 2 || o.angles > 360) throw InputError("", "--angles", "must be in 2..360");
  if (o.gridPoints < 1 || o.gridPoints > 64) throw InputError("", "--grid-points", "must be in 1..64");
  if (o.values.size() != 4) throw InputError("", "--values", "a quad needs 4 values, e.g. 1,0,1,0");
  OrientationResult result;
  const std::vector<std::string> names{"gouraud-native", "gouraud-triangulated", "tracer"};
  // values[method][angle][point]
  std::vector<std::vector<std::vector<double>>> values(names.size());
  // Sample points in the quad's bilinear coordinates; the centre first.
  std::vector<glm::dvec2> uv{{0.5, 0.5}};
  for (int i = 0; i < o.gridPoints; ++i)
    for (int j = 0; j < o.gridPoints; ++j) {
      const double u = (i + 0.5) / o.gridPoints * 0.9 + 0.05, v = (j + 0.5) / o.gridPoints * 0.9 + 0.05;
      if (!(std::abs(u - 0.5) < 1e-12 && std::abs(v - 0.5) < 1e-12)) uv.push_back({u, v});
    }
  ProgressBar bar("artefacts orientation", o.angles);
  for (int k = 0; k < o.angles; ++k) {
    bar.advance();
    const double angle = 180.0 * k / o.angles;
    result.anglesDegrees.push_back(angle);
    generate::PolygonOptions po;
    po.sides = 4;
    po.values = o.values;
    po.rotateDegrees = angle;
    const std::string name = "orientation_" + std::to_string(k);
    const Scene scene = writeAndLoad(generate::makePolygonScene(po, unlitCommon()), c, name);
    SHADELAB_CHECK_EQ(scene.meshes.size(), std::size_t(1));
    const Mesh& mesh = scene.meshes[0];
    SHADELAB_CHECK_EQ(mesh.polygons.size(), std::size_t(1));
    std::vector<glm::dvec3> corner;
    for (std::uint32_t i = 0; i < 4; ++i) corner.push_back(mesh.positionsEye[mesh.polygonVertices[i]]);
    const RenderOutput renders[3] = {
        renderRaster(scene, c, raster::Shading::Gouraud, raster::Interpolation::Perspective,
                     raster::PolygonMode::Native),
        renderRaster(scene, c, raster::Shading::Gouraud, raster::Interpolation::Perspective,
                     raster::PolygonMode::Triangulate),
        renderTruth(scene, c)};
    for (std::size_t m = 0; m < names.size(); ++m) {
      std::vector<double> pv;
      for (const glm::dvec2& q : uv) {
        const glm::dvec3 pEye = (1 - q.x) * (1 - q.y) * corner[0] + q.x * (1 - q.y) * corner[1] +
                                q.x * q.y * corner[2] + (1 - q.x) * q.y * corner[3];
        const glm::dvec3 w = windowFromEye(scene.camera, c.viewport, pEye);
        pv.push_back(sampleBilinear(renders[m].color, w.x, double(c.viewport.height) - w.y));
      }
      values[m].push_back(pv);
      writePng(c, name + "_" + names[m], renders[m].color);
    }
  }
  for (std::size_t m = 0; m < names.size(); ++m) {
    OrientationMethod om;
    om.name = names[m];
    const std::vector<double> spread = spreadAcross(values[m]);
    om.centreSpread = spread[0];
    om.maxSpread = *std::max_element(spread.begin(), spread.end());
    double sum = 0;
    for (double s : spread) sum += s;
    om.meanSpread = sum / double(spread.size());
    for (const auto& perAngle : values[m]) om.centreValues.push_back(perAngle[0]);
    result.methods.push_back(om);
  }
  return result;
}

json OrientationResult::toJson() const {
  json j;
  j["kind"] = "orientation";
  j["description"] =
      "a quad rotated about the view axis: spread (max - min) across the rotations of the value at "
      "fixed surface points, per method";
  j["angles_degrees"] = anglesDegrees;
  j["methods"] = json::array();
  for (const OrientationMethod& m : methods)
    j["methods"].push_back({{"name", m.name},
                            {"centre_spread", m.centreSpread},
                            {"max_spread", m.maxSpread},
                            {"mean_spread", m.meanSpread},
                            {"centre_values", m.centreValues}});
  return j;
}

std::string OrientationResult::table() const {
  std::ostringstream s;
  s << "orientation: spread of the value across " << anglesDegrees.size() << " rotations\n";
  s << "  method                 centre      max     mean\n";
  for (const OrientationMethod& m : methods) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-20s %8.4f %8.4f %8.4f\n", m.name.c_str(), m.centreSpread,
                  m.maxSpread, m.meanSpread);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts

// ==== silhouette ====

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

SilhouetteResult runSilhouette(const SilhouetteOptions& o, const RunContext& c) {
  if (o.segments.empty()) throw InputError("", "--segments", "give at least one tessellation");
  for (int n : o.segments)
    if (n < 3 || n > 4096) throw InputError("", "--segments", "each must be in 3..4096");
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

    const RenderOutput exact = renderTruth(scene, c, tracer::Geometry::Exact);
    const RenderOutput tess = renderTruth(scene, c, tracer::Geometry::Mesh);
    const RenderOutput ras = renderRaster(scene, c, raster::Shading::Gouraud);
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

// ==== tvertex ====

namespace {

// Gouraud with the fragment counter; returns the counts as an image in file rows.
Image hitCountImage(const Scene& scene, const RunContext& c, int subpixelBits, RenderOutput* out) {
  raster::RasterOptions o = rasterOptions(c);
  o.shading = raster::Shading::Gouraud;
  o.subpixelBits = subpixelBits;
  std::vector<int> counts;
  o.sampleHitCounts = &counts;
  *out = raster::render(scene, o);
  const int w = c.viewport.width, h = c.viewport.height;
  SHADELAB_CHECK_EQ(counts.size(), std::size_t(w) * std::size_t(h));
  Image im(w, h, {"count"});
  for (int glRow = 0; glRow < h; ++glRow)
    for (int x = 0; x < w; ++x)
      im.at(x, fileRowFromGlRow(glRow, h), 0) = float(counts[std::size_t(glRow) * w + x]);
  return im;
}

// Against the truth's coverage shrunk by 2 pixels: a crack is a hole inside the surface, not
// the silhouette moving by the rasterizer's vertex snapping (up to half a pixel at 0 bits).
CoverageDefectsCount defectsOf(const Image& count, const RenderOutput& truth) {
  const int ch = coverageChannel(truth), w = count.width(), h = count.height();
  Image inner(w, h, {"inside"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool all = true;
      for (int dy = -2; dy <= 2 && all; ++dy)
        for (int dx = -2; dx <= 2 && all; ++dx)
          all = x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h &&
                truth.aovs.at(x + dx, y + dy, ch) > 0.5f;
      inner.at(x, y, 0) = all ? 1.0f : 0.0f;
    }
  const CoverageDefects d = coverageDefects(count, 0, inner, 0);
  return {long(d.cracks), long(d.doubleHits), long(d.covered)};
}

}  // namespace

TVertexResult runTVertex(const TVertexRunOptions& o, const RunContext& c) {
  if (!(o.tPosition > 0 && o.tPosition < 1)) throw InputError("", "--t-position", "must be in (0, 1)");
  if (o.subpixelBits < 0 || o.subpixelBits > 12) throw InputError("", "--subpixel-bits", "must be in 0..12");
  generate::CommonOptions common;
  const double roll = o.cameraRollDegrees * kPi / 180.0;
  common.camera.up = {-std::sin(roll), std::cos(roll), 0.0};
  generate::TVertexOptions to;
  to.tPosition = o.tPosition;
  const Scene scene = writeAndLoad(generate::makeTVertexScene(to, common), c, "tvertex");
  TVertexResult result;

  const RenderOutput truth = renderTruth(scene, c);
  RenderOutput gouraud;
  const Image counts = hitCountImage(scene, c, o.subpixelBits, &gouraud);
  result.tvertex = defectsOf(counts, truth);

  // The seam is the world line y = 0 across the patch: vertices 3 and 5 of the mesh.
  const Mesh& mesh = scene.meshes.at(0);
  SHADELAB_CHECK(mesh.positionsEye.size() >= 6);
  const glm::dvec3 a = windowFromEye(scene.camera, c.viewport, mesh.positionsEye[3]);
  const glm::dvec3 b = windowFromEye(scene.camera, c.viewport, mesh.positionsEye[5]);
  const auto fullyCovered = fullyCoveredInAll({&truth, &gouraud});
  const int w = c.viewport.width, h = c.viewport.height;
  double sumG = 0, sumT = 0;
  for (int x = 0; x < w; ++x) {
    const double cx = x + 0.5;
    if (cx < std::min(a.x, b.x) + 1 || cx > std::max(a.x, b.x) - 1) continue;
    const double t = (cx - a.x) / (b.x - a.x);
    const double fy = double(h) - (a.y + t * (b.y - a.y));              // the seam's file y at this column
    const int above = int(std::ceil(fy - 0.5)) - 1, below = above + 1;  // centres either side
    if (above < 0 || below >= h) continue;
    if (!fullyCovered[std::size_t(above) * w + x] || !fullyCovered[std::size_t(below) * w + x]) continue;
    const double jg = std::abs(gouraud.color.at(x, above, 0) - gouraud.color.at(x, below, 0));
    const double jt = std::abs(truth.color.at(x, above, 0) - truth.color.at(x, below, 0));
    result.gouraudJumpProfile.push_back(jg);
    result.truthJumpProfile.push_back(jt);
    result.gouraudMaxJump = std::max(result.gouraudMaxJump, jg);
    result.truthMaxJump = std::max(result.truthMaxJump, jt);
    sumG += jg, sumT += jt;
  }
  result.seamColumns = int(result.gouraudJumpProfile.size());
  if (result.seamColumns > 0) {
    result.gouraudMeanJump = sumG / result.seamColumns;
    result.truthMeanJump = sumT / result.seamColumns;
  }

  // The control: a watertight grid of the same extent and view.
  generate::GridOptions go;
  go.cellsU = 2, go.cellsV = 2;
  go.size = {to.size, to.size};
  const Scene grid = writeAndLoad(generate::makeGridScene(go, common), c, "tvertex_watertight");
  const RenderOutput gridTruth = renderTruth(grid, c);
  RenderOutput gridRaster;
  result.watertight = defectsOf(hitCountImage(grid, c, o.subpixelBits, &gridRaster), gridTruth);

  writePng(c, "tvertex_truth", truth.color);
  writePng(c, "tvertex_gouraud", gouraud.color);
  const auto all = std::vector<std::uint8_t>(std::size_t(w) * h, 1);
  writeHeat(c, "tvertex_gouraud_error", absDifference(gouraud.color, truth.color, fullyCovered), fullyCovered,
            "gouraud vs truth");
  Image countShow(w, h, {"Y"});
  for (std::size_t i = 0; i < counts.data().size(); ++i) countShow.data()[i] = counts.data()[i];
  writeHeat(c, "tvertex_fragment_counts", countShow, all, "fragments per pixel", 2.0);
  return result;
}

json TVertexResult::toJson() const {
  auto defects = [](const CoverageDefectsCount& d) {
    return json{{"cracks", d.cracks}, {"double_hits", d.doubleHits}, {"covered", d.covered}};
  };
  json j;
  j["kind"] = "tvertex";
  j["description"] =
      "a T-junction lit by a point light over the T vertex: |above - below| across the seam for "
      "Gouraud and the ground truth, and the rasterizer's cracks and double hits against the "
      "tracer's coverage (with a watertight grid as the control)";
  j["seam"] = {
      {"columns", seamColumns},
      {"gouraud",
       {{"max_jump", gouraudMaxJump}, {"mean_jump", gouraudMeanJump}, {"profile", gouraudJumpProfile}}},
      {"truth", {{"max_jump", truthMaxJump}, {"mean_jump", truthMeanJump}, {"profile", truthJumpProfile}}}};
  j["coverage"] = {{"tvertex", defects(tvertex)}, {"watertight", defects(watertight)}};
  return j;
}

std::string TVertexResult::table() const {
  std::ostringstream s;
  char line[200];
  s << "tvertex: jump across the seam (" << seamColumns << " columns)\n";
  std::snprintf(line, sizeof line, "  gouraud  max %.4f  mean %.4f\n  truth    max %.4f  mean %.4f\n",
                gouraudMaxJump, gouraudMeanJump, truthMaxJump, truthMeanJump);
  s << line;
  std::snprintf(line, sizeof line, "  cracks / double hits: tvertex %ld / %ld, watertight grid %ld / %ld\n",
                tvertex.cracks, tvertex.doubleHits, watertight.cracks, watertight.doubleHits);
  s << line;
  return s.str();
}

}  // namespace shadelab::artefacts

// ==== highlight ====

namespace shadelab::artefacts {

namespace {

struct Centroid {
  double x = 0, y = 0, weight = 0;
};
// Value-weighted centroid of channel 0 (file pixels, centres at +0.5).
Centroid centroidOf(const Image& im) {
  Centroid c;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      const double v = im.at(x, y, 0);
      c.x += v * (x + 0.5), c.y += v * (y + 0.5), c.weight += v;
    }
  if (c.weight > 0) c.x /= c.weight, c.y /= c.weight;
  return c;
}

}  // namespace

HighlightResult runHighlight(const HighlightOptions& o, const RunContext& c) {
  if (o.segments.empty() || o.shininess.empty())
    throw InputError("", "--segments/--shininess", "give at least one value each");
  for (int n : o.segments)
    if (n < 3 || n > 4096) throw InputError("", "--segments", "each must be in 3..4096");
  for (double s : o.shininess)
    if (!(s >= 0 && s <= 128 * 16)) throw InputError("", "--shininess", "each must be in [0, 2048]");
  HighlightResult result;
  ProgressBar bar("artefacts highlight", std::int64_t(o.segments.size() * o.shininess.size()));
  for (int n : o.segments)
    for (double shininess : o.shininess) {
      bar.advance();
      // Specular only: no ambient, no diffuse, no emission, no global ambient; one directional
      // light from the upper left front, so the highlight sits off the sphere's centre.
      generate::CommonOptions common;
      common.state.lightModelAmbient = {0, 0, 0, 1};
      common.material.front = MaterialFace{{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, shininess};
      generate::LightSpec light;
      light.direction = {0.6, -0.5, -1.0};
      common.lights.lights = {light};
      generate::SphereOptions so;
      so.segments = n;
      so.rings = std::max(2, n / 2);
      const std::string name = "highlight_N" + std::to_string(n) + "_s" + fmt(shininess);
      const Scene scene = writeAndLoad(generate::makeSphereScene(so, common), c, name);
      const RenderOutput truth = renderTruth(scene, c);
      const RenderOutput gouraud = renderRaster(scene, c, raster::Shading::Gouraud);
      const RenderOutput phong = renderRaster(scene, c, raster::Shading::Phong);
      HighlightPoint p;
      p.segments = n;
      p.shininess = shininess;
      auto peak = [](const Image& im) {
        double m = 0;
        for (int y = 0; y < im.height(); ++y)
          for (int x = 0; x < im.width(); ++x) m = std::max(m, double(im.at(x, y, 0)));
        return m;
      };
      p.truthPeak = peak(truth.color);
      if (p.truthPeak > 0) {
        p.gouraudPeakFraction = peak(gouraud.color) / p.truthPeak;
        p.phongPeakFraction = peak(phong.color) / p.truthPeak;
      }
      const Centroid ct = centroidOf(truth.color), cg = centroidOf(gouraud.color),
                     cp = centroidOf(phong.color);
      p.gouraudCentroidShift = std::hypot(cg.x - ct.x, cg.y - ct.y);
      p.phongCentroidShift = std::hypot(cp.x - ct.x, cp.y - ct.y);
      result.series.push_back(p);
      writePng(c, name + "_truth", truth.color);
      writePng(c, name + "_gouraud", gouraud.color);
      writePng(c, name + "_phong", phong.color);
    }
  return result;
}

json HighlightResult::toJson() const {
  json j;
  j["kind"] = "highlight";
  j["description"] =
      "a specular-only sphere: the fraction of the true peak each method keeps (method peak / truth "
      "peak) and the shift of the value-weighted highlight centroid (pixels)";
  j["series"] = json::array();
  for (const HighlightPoint& p : series)
    j["series"].push_back({{"segments", p.segments},
                           {"shininess", p.shininess},
                           {"truth_peak", p.truthPeak},
                           {"gouraud_peak_fraction", p.gouraudPeakFraction},
                           {"phong_peak_fraction", p.phongPeakFraction},
                           {"gouraud_centroid_shift", p.gouraudCentroidShift},
                           {"phong_centroid_shift", p.phongCentroidShift}});
  return j;
}

std::string HighlightResult::table() const {
  std::ostringstream s;
  s << "highlight: peak kept (fraction of the truth's) and centroid shift (px)\n";
  s << "  segments shininess  gouraud  phong   shift-g  shift-p\n";
  for (const HighlightPoint& p : series) {
    char line[160];
    std::snprintf(line, sizeof line, "  %8d %9.4g %8.3f %6.3f %8.2f %8.2f\n", p.segments, p.shininess,
                  p.gouraudPeakFraction, p.phongPeakFraction, p.gouraudCentroidShift, p.phongCentroidShift);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts

// ==== shared error helpers for machband, normals, fog, attenuation ====

namespace shadelab::artefacts {

namespace {

MethodError errorOf(const std::string& name, const Image& test, const Image& truth,
                    const std::vector<std::uint8_t>& mask) {
  MethodError e;
  e.name = name;
  double sum = 0;
  long n = 0;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x) {
      if (!mask[std::size_t(y) * truth.width() + x]) continue;
      double worst = 0;
      for (int ch = 0; ch < std::min(3, truth.channels()); ++ch)
        worst = std::max(worst, std::abs(double(test.at(x, y, ch)) - truth.at(x, y, ch)));
      sum += worst * worst, ++n;
      e.max = std::max(e.max, worst);
    }
  e.rms = n > 0 ? std::sqrt(sum / double(n)) : 0.0;
  return e;
}

json errorJson(const MethodError& e) { return json{{"name", e.name}, {"rms", e.rms}, {"max", e.max}}; }

// The mask shrunk by `radius` pixels (Chebyshev): interior pixels only.
std::vector<std::uint8_t> eroded(const std::vector<std::uint8_t>& mask, int w, int h, int radius) {
  std::vector<std::uint8_t> out(mask.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool all = true;
      for (int dy = -radius; dy <= radius && all; ++dy)
        for (int dx = -radius; dx <= radius && all; ++dx) {
          const int xx = x + dx, yy = y + dy;
          all = xx >= 0 && yy >= 0 && xx < w && yy < h && mask[std::size_t(yy) * w + xx];
        }
      out[std::size_t(y) * w + x] = all ? 1 : 0;
    }
  return out;
}

}  // namespace

// ==== machband ====

const MachbandMethod& MachbandResult::method(const std::string& name) const {
  for (const MachbandMethod& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown machband method");
  return methods.front();
}

MachbandResult runMachband(const MachbandOptions& o, const RunContext& c) {
  if (o.segments < 3 || o.segments > 4096) throw InputError("", "--segments", "must be in 3..4096");
  if (!(o.rowOffset > -0.9 && o.rowOffset < 0.9))
    throw InputError("", "--row-offset", "must be in (-0.9, 0.9)");
  if (!(o.dogSigma > 0 && o.dogSigma < 50)) throw InputError("", "--dog-sigma", "must be in (0, 50)");
  generate::CommonOptions common;
  common.material.front.specular = {0, 0, 0, 1};  // diffuse only: the smooth part Mach bands need
  generate::LightSpec light;
  light.direction = {1.0, -0.3, -0.6};  // from the left: the row runs along the gradient
  common.lights.lights = {light};
  generate::SphereOptions so;
  so.segments = o.segments;
  so.rings = std::max(2, o.segments / 2);
  const Scene scene = writeAndLoad(generate::makeSphereScene(so, common), c, "machband");
  const RenderOutput truth = renderTruth(scene, c);
  raster::RasterOptions ro = rasterOptions(c);
  ro.aovs.primid = true;
  ro.shading = raster::Shading::Gouraud;
  const RenderOutput gouraud = raster::render(scene, ro);
  ro.shading = raster::Shading::Phong;
  const RenderOutput phong = raster::render(scene, ro);
  ro.shading = raster::Shading::Flat;
  const RenderOutput flat = raster::render(scene, ro);

  const Mesh& mesh = scene.meshes.at(0);
  const glm::dvec3 centreEye = glm::dvec3(mesh.eyeFromModel * glm::dvec4(mesh.surface->center, 1.0));
  const glm::dvec3 cw = windowFromEye(scene.camera, c.viewport, centreEye);
  const double focalPixels = 0.5 * c.viewport.height / std::tan(0.5 * scene.camera.yfovRadians);
  const double radiusPx =
      focalPixels * std::tan(std::asin(std::min(1.0, mesh.surface->radius / glm::length(centreEye))));
  const int w = c.viewport.width, h = c.viewport.height;
  MachbandResult result;
  result.row = std::clamp(int(std::floor(double(h) - (cw.y + o.rowOffset * radiusPx))), 0, h - 1);
  const int y = result.row;
  const auto inside = fullyCoveredInAll({&truth, &gouraud, &phong, &flat});
  // The covered run of the row, with 3 pixels kept off the silhouette.
  int x0 = w, x1 = -1;
  for (int x = 0; x < w; ++x)
    if (inside[std::size_t(y) * w + x]) x0 = std::min(x0, x), x1 = std::max(x1, x);
  x0 += 3, x1 -= 3;
  if (x1 - x0 < 8)
    throw InputError("", "--row-offset", "the profile row misses the sphere; use a smaller offset");
  const int primCh = gouraud.aovs.channelIndex("primid");
  SHADELAB_CHECK(primCh >= 0);
  std::vector<char> edgeAfter(std::size_t(w), 0);  // an edge between x and x + 1
  for (int x = x0; x < x1; ++x)
    edgeAfter[x] = gouraud.aovs.at(x, y, primCh) != gouraud.aovs.at(x + 1, y, primCh);
  const std::vector<std::pair<std::string, const RenderOutput*>> methods{
      {"gouraud", &gouraud}, {"phong", &phong}, {"flat", &flat}, {"truth", &truth}};
  const std::vector<double> truthProfile = rowProfile(truth.color, y, 0, x0, x1);
  const std::vector<double> truthDog = differenceOfGaussians(truthProfile, o.dogSigma);
  for (const auto& [name, render] : methods) {
    const std::vector<double> p = rowProfile(render->color, y, 0, x0, x1);
    MachbandMethod m;
    m.name = name;
    int edges = 0, others = 0;
    double sumEdge = 0, sumOther = 0;
    for (std::size_t i = 1; i + 2 < p.size(); ++i) {
      // The kink across the gap between samples i and i + 1: (p[i+2]-p[i+1]) - (p[i]-p[i-1]).
      const double jump = std::abs(slopeJump(p, i) + slopeJump(p, i + 1));
      if (edgeAfter[std::size_t(x0) + i]) {
        ++edges, sumEdge += jump;
        m.maxEdgeJump = std::max(m.maxEdgeJump, jump);
      } else if (!edgeAfter[std::size_t(x0) + i - 1] && !edgeAfter[std::size_t(x0) + i + 1]) {
        ++others, sumOther += jump;
      }
    }
    result.edgeCrossings = edges;
    m.meanEdgeJump = edges ? sumEdge / edges : 0;
    m.meanOffEdgeJump = others ? sumOther / others : 0;
    const std::vector<double> dog = differenceOfGaussians(p, o.dogSigma);
    const std::size_t margin = std::size_t(std::ceil(3 * 1.6 * o.dogSigma));
    for (std::size_t i = margin; i + margin < dog.size(); ++i) {
      m.maxDog = std::max(m.maxDog, std::abs(dog[i]));
      m.maxDogMinusTruth = std::max(m.maxDogMinusTruth, std::abs(dog[i] - truthDog[i]));
    }
    result.methods.push_back(m);
  }
  // The images, with the profile row marked on a copy of the Gouraud render.
  writePng(c, "machband_truth", truth.color);
  writePng(c, "machband_gouraud", gouraud.color);
  writePng(c, "machband_phong", phong.color);
  Image marked = gouraud.color;
  for (int x = 0; x < w; ++x)
    if (x < x0 || x > x1) marked.at(x, y, 0) = 1.0f, marked.at(x, y, 1) = 0.0f, marked.at(x, y, 2) = 0.0f;
  writePng(c, "machband_profile_row", marked);
  return result;
}

json MachbandResult::toJson() const {
  json j;
  j["kind"] = "machband";
  j["description"] =
      "a diffuse sphere: the jump of the first derivative (slope) of a row profile across the "
      "triangle edges it crosses, and the difference-of-Gaussians response, per method";
  j["row"] = row;
  j["edge_crossings"] = edgeCrossings;
  j["methods"] = json::array();
  for (const MachbandMethod& m : methods)
    j["methods"].push_back({{"name", m.name},
                            {"mean_edge_slope_jump", m.meanEdgeJump},
                            {"max_edge_slope_jump", m.maxEdgeJump},
                            {"mean_off_edge_slope_jump", m.meanOffEdgeJump},
                            {"max_dog", m.maxDog},
                            {"max_dog_minus_truth", m.maxDogMinusTruth}});
  return j;
}

std::string MachbandResult::table() const {
  std::ostringstream s;
  s << "machband: slope jumps at " << edgeCrossings << " edge crossings of row " << row << "\n";
  s << "  method   edge-mean  edge-max  off-edge   maxDoG  DoG-truth\n";
  for (const MachbandMethod& m : methods) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-8s %9.5f %9.5f %9.5f %8.5f %10.5f\n", m.name.c_str(),
                  m.meanEdgeJump, m.maxEdgeJump, m.meanOffEdgeJump, m.maxDog, m.maxDogMinusTruth);
    s << line;
  }
  return s.str();
}

// ==== normals ====

const MethodError& NormalsResult::method(const std::string& name) const {
  for (const MethodError& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown normals method");
  return methods.front();
}

NormalsResult runNormals(const NormalsOptions& o, const RunContext& c) {
  if (o.quads < 1 || o.quads > 4096) throw InputError("", "--quads", "must be in 1..4096");
  generate::StripOptions so;
  so.quads = o.quads;
  so.depth = o.depth;
  const Scene scene = writeAndLoad(generate::makeStripScene(so, generate::CommonOptions{}), c, "normals");
  const RenderOutput truth = renderTruth(scene, c, tracer::Geometry::Exact);
  const RenderOutput flat = renderRaster(scene, c, raster::Shading::Flat, raster::Interpolation::Perspective,
                                         raster::PolygonMode::Triangulate);
  const RenderOutput gouraud = renderRaster(scene, c, raster::Shading::Gouraud);
  const RenderOutput phong = renderRaster(scene, c, raster::Shading::Phong);
  const auto mask =
      eroded(fullyCoveredInAll({&truth, &flat, &gouraud, &phong}), c.viewport.width, c.viewport.height, 1);
  NormalsResult r;
  r.pixels = long(std::count(mask.begin(), mask.end(), std::uint8_t(1)));
  r.methods = {errorOf("flat", flat.color, truth.color, mask),
               errorOf("gouraud", gouraud.color, truth.color, mask),
               errorOf("phong", phong.color, truth.color, mask)};
  writePng(c, "normals_truth", truth.color);
  writePng(c, "normals_gouraud", gouraud.color);
  writePng(c, "normals_phong", phong.color);
  writeHeat(c, "normals_gouraud_error", absDifference(gouraud.color, truth.color, mask), mask,
            "gouraud vs truth");
  writeHeat(c, "normals_phong_error", absDifference(phong.color, truth.color, mask), mask, "phong vs truth");
  return r;
}

json NormalsResult::toJson() const {
  json j;
  j["kind"] = "normals";
  j["description"] =
      "a corrugated strip whose vertex normals are all +Z: each method's error (max over RGB "
      "per pixel; RMS and max over the interior) against the exact facets";
  j["pixels"] = pixels;
  j["methods"] = json::array();
  for (const MethodError& m : methods) j["methods"].push_back(errorJson(m));
  return j;
}

std::string NormalsResult::table() const {
  std::ostringstream s;
  s << "normals: error against the exact corrugated surface (" << pixels << " px)\n";
  s << "  method        rms      max\n";
  for (const MethodError& m : methods) {
    char line[120];
    std::snprintf(line, sizeof line, "  %-8s %8.4f %8.4f\n", m.name.c_str(), m.rms, m.max);
    s << line;
  }
  return s.str();
}

// ==== fog ====

FogResult runFog(const FogOptions& o, const RunContext& c) {
  if (o.yawDegrees.empty()) throw InputError("", "--yaw", "give at least one angle");
  for (double yaw : o.yawDegrees)
    if (!(std::abs(yaw) <= 60)) throw InputError("", "--yaw", "each angle must be in [-60, 60] degrees");
  if (!(o.end > o.start && o.start >= 0)) throw InputError("", "--fog-range", "needs 0 <= start < end");
  FogResult r;
  std::vector<std::vector<double>> centreEye, centreRad;
  ProgressBar bar("artefacts fog", std::int64_t(o.yawDegrees.size()));
  for (std::size_t k = 0; k < o.yawDegrees.size(); ++k) {
    bar.advance();
    const double yaw = o.yawDegrees[k] * kPi / 180.0;
    // A white wall (lighting off) in z = 0, black fog: the pixel value is the fog factor. The
    // camera stands at (0, 0, 3) and turns in place.
    generate::GridOptions go;
    go.cellsU = 8, go.cellsV = 8;
    go.size = {16.0, 16.0};
    FogPoint p;
    p.yaw = o.yawDegrees[k];
    RenderOutput truths[2], gouraud[2], phong[2];
    Scene scenes[2];
    for (int d = 0; d < 2; ++d) {
      generate::CommonOptions common = unlitCommon();
      common.material.front.diffuse = {1, 1, 1, 1};
      common.camera.position = glm::dvec3(0, 0, 3);
      common.camera.lookAt = glm::dvec3(0, 0, 3) + glm::dvec3(std::sin(yaw), 0, -std::cos(yaw));
      common.camera.yfovDegrees = 60;
      common.state.fog.mode = FogMode::Linear;
      common.state.fog.start = o.start;
      common.state.fog.end = o.end;
      common.state.fog.color = {0, 0, 0};
      common.state.fog.distance = d == 0 ? FogDistance::EyePlane : FogDistance::Radial;
      const std::string name = std::string("fog_yaw") + fmt(p.yaw) + (d == 0 ? "_eyeplane" : "_radial");
      scenes[d] = writeAndLoad(generate::makeGridScene(go, common), c, name);
      truths[d] = renderTruth(scenes[d], c);
      gouraud[d] = renderRaster(scenes[d], c, raster::Shading::Gouraud);
      phong[d] = renderRaster(scenes[d], c, raster::Shading::Phong);
      writePng(c, name + "_truth", truths[d].color);
      writePng(c, name + "_gouraud", gouraud[d].color);
    }
    const auto mask =
        fullyCoveredInAll({&truths[0], &truths[1], &gouraud[0], &gouraud[1], &phong[0], &phong[1]});
    p.eyePlaneVsRadial = errorOf("", truths[0].color, truths[1].color, mask).max;
    p.gouraudEyePlane = errorOf("", gouraud[0].color, truths[0].color, mask).max;
    p.gouraudRadial = errorOf("", gouraud[1].color, truths[1].color, mask).max;
    p.phongEyePlane = errorOf("", phong[0].color, truths[0].color, mask).max;
    p.phongRadial = errorOf("", phong[1].color, truths[1].color, mask).max;
    // The wall's centre point (world origin): eye space from the camera's frame.
    const glm::dvec3 originEye =
        glm::dvec3(glm::inverse(scenes[0].camera.worldFromEye) * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 win = windowFromEye(scenes[0].camera, c.viewport, originEye);
    p.centreEyePlane = sampleBilinear(truths[0].color, win.x, c.viewport.height - win.y);
    p.centreRadial = sampleBilinear(truths[1].color, win.x, c.viewport.height - win.y);
    centreEye.push_back({p.centreEyePlane});
    centreRad.push_back({p.centreRadial});
    writeHeat(c, std::string("fog_yaw") + fmt(p.yaw) + "_eyeplane_vs_radial",
              absDifference(truths[0].color, truths[1].color, mask), mask, "eye-plane vs radial");
    r.series.push_back(p);
  }
  r.centreSpreadEyePlane = spreadAcross(centreEye)[0];
  r.centreSpreadRadial = spreadAcross(centreRad)[0];
  return r;
}

json FogResult::toJson() const {
  json j;
  j["kind"] = "fog";
  j["description"] =
      "linear black fog on a white wall, the camera turning in place: eye-plane against radial "
      "fog distance (tracer), per-vertex (Gouraud) against per-pixel (tracer) for each, and the "
      "fog at the wall's centre point across the turn";
  j["series"] = json::array();
  for (const FogPoint& p : series)
    j["series"].push_back({{"yaw_degrees", p.yaw},
                           {"eye_plane_vs_radial_max", p.eyePlaneVsRadial},
                           {"gouraud_vs_truth_eye_plane_max", p.gouraudEyePlane},
                           {"gouraud_vs_truth_radial_max", p.gouraudRadial},
                           {"phong_vs_truth_eye_plane_max", p.phongEyePlane},
                           {"phong_vs_truth_radial_max", p.phongRadial},
                           {"centre_eye_plane", p.centreEyePlane},
                           {"centre_radial", p.centreRadial}});
  j["centre_spread_eye_plane"] = centreSpreadEyePlane;
  j["centre_spread_radial"] = centreSpreadRadial;
  return j;
}

std::string FogResult::table() const {
  std::ostringstream s;
  s << "fog: eye-plane vs radial distance as the camera turns (max abs differences)\n";
  s << "  yaw  eye-vs-radial  gouraud(eye) gouraud(rad)  phong(eye) phong(rad)  centre(eye) centre(rad)\n";
  for (const FogPoint& p : series) {
    char line[200];
    std::snprintf(line, sizeof line, "  %4.0f %13.4f %13.4f %12.4f %11.4f %10.4f %12.4f %11.4f\n", p.yaw,
                  p.eyePlaneVsRadial, p.gouraudEyePlane, p.gouraudRadial, p.phongEyePlane, p.phongRadial,
                  p.centreEyePlane, p.centreRadial);
    s << line;
  }
  char line[160];
  std::snprintf(line, sizeof line, "  centre spread across the turn: eye-plane %.4f, radial %.4f\n",
                centreSpreadEyePlane, centreSpreadRadial);
  s << line;
  return s.str();
}

// ==== attenuation ====

AttenuationResult runAttenuation(const AttenuationOptions& o, const RunContext& c) {
  if (o.cells.empty()) throw InputError("", "--cells", "give at least one grid resolution");
  for (int n : o.cells)
    if (n < 1 || n > 1024) throw InputError("", "--cells", "each must be in 1..1024");
  if (!(o.attenuation.x >= 0 && o.attenuation.y >= 0 && o.attenuation.z >= 0) ||
      o.attenuation.x + o.attenuation.y + o.attenuation.z <= 0)
    throw InputError("", "--attenuation", "needs k0, k1, k2 >= 0, not all zero");
  if (!(o.lightHeight > 0)) throw InputError("", "--light-height", "must be positive");
  AttenuationResult r;
  ProgressBar bar("artefacts attenuation", std::int64_t(o.cells.size()));
  for (int n : o.cells) {
    bar.advance();
    generate::CommonOptions common;
    common.state.lightModelAmbient = {0, 0, 0, 1};
    common.material.front = MaterialFace{{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, 0.0};
    generate::LightSpec light;
    light.type = LightType::Point;
    light.position = {0.3, 0.2, o.lightHeight};
    common.lights.lights = {light};
    common.lights.attenuation = o.attenuation;
    generate::GridOptions go;
    go.cellsU = n, go.cellsV = n;
    go.size = {2.0, 2.0};
    const std::string name = "attenuation_cells" + std::to_string(n);
    const Scene scene = writeAndLoad(generate::makeGridScene(go, common), c, name);
    const RenderOutput truth = renderTruth(scene, c);
    const RenderOutput gouraud = renderRaster(scene, c, raster::Shading::Gouraud);
    const RenderOutput phong = renderRaster(scene, c, raster::Shading::Phong);
    const auto mask = fullyCoveredInAll({&truth, &gouraud, &phong});
    AttenuationPoint p;
    p.cells = n;
    p.gouraud = errorOf("gouraud", gouraud.color, truth.color, mask);
    p.phong = errorOf("phong", phong.color, truth.color, mask);
    r.series.push_back(p);
    writePng(c, name + "_truth", truth.color);
    writePng(c, name + "_gouraud", gouraud.color);
    writeHeat(c, name + "_gouraud_error", absDifference(gouraud.color, truth.color, mask), mask,
              "gouraud vs truth");
  }
  return r;
}

json AttenuationResult::toJson() const {
  json j;
  j["kind"] = "attenuation";
  j["description"] =
      "a diffuse plane under a close attenuated point light: Gouraud (attenuation per vertex) and "
      "Phong (per pixel) against the tracer, per grid resolution";
  j["series"] = json::array();
  for (const AttenuationPoint& p : series)
    j["series"].push_back(
        {{"cells", p.cells}, {"gouraud", errorJson(p.gouraud)}, {"phong", errorJson(p.phong)}});
  return j;
}

std::string AttenuationResult::table() const {
  std::ostringstream s;
  s << "attenuation: error against the per-pixel truth\n";
  s << "  cells  gouraud-rms  gouraud-max  phong-rms  phong-max\n";
  for (const AttenuationPoint& p : series) {
    char line[160];
    std::snprintf(line, sizeof line, "  %5d %12.4f %12.4f %10.5f %10.5f\n", p.cells, p.gouraud.rms,
                  p.gouraud.max, p.phong.rms, p.phong.max);
    s << line;
  }
  return s.str();
}

}  // namespace shadelab::artefacts
