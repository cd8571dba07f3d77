// The tvertex artefact (tvertex.h): the shading jump and the coverage defects of a T-junction.
#include "src/analysis/artefacts/tvertex.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/shading/surface_shading.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

namespace {

// Gouraud with the snapping bits: the rasterizer's own option, so render::validate has its
// limits (as `shadelab render --subpixel-bits`).
render::Request countingRequest(const RunContext& c, int subpixelBits) {
  render::Request r = requestFor(c, render::Method::Gouraud);
  r.raster.subpixelBits = subpixelBits;
  return r;
}

// Gouraud with the fragment counter; returns the counts as an image in file rows.
Image hitCountImage(const Scene& scene, const RunContext& c, int subpixelBits, RenderOutput* out) {
  render::Request r = countingRequest(c, subpixelBits);
  std::vector<int> counts;
  r.sampleHitCounts = &counts;
  *out = render::render(scene, r);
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

// The lit Gouraud value (channel 0) of vertex v of the scene's mesh 0, as the rasterizer's
// vertex stage lights it (raster/vertex_stage.cpp): shadeSurfacePoint on the vertex's eye-space
// position, normal and colour, front facing, no fog (GL fogs fragments), clamped.
double litVertexValue(const Scene& scene, std::uint32_t v) {
  const Mesh& mesh = scene.meshes.at(0);
  const SurfaceShader<double> shader(scene, /*includeAreaEmulation=*/true);
  // Without vertex normals, a facet's (the patch is planar).
  const glm::dvec3 n = mesh.hasVertexNormals() ? mesh.normalsEye.at(v) : mesh.facetNormalsEye.at(0);
  const glm::dvec4 colour = mesh.hasVertexColors() ? mesh.colors.at(v) : glm::dvec4(1.0);
  const SurfacePoint<double> p{&mesh, mesh.positionsEye.at(v), n, /*frontFacing=*/true, colour};
  return shadeSurfacePoint(shader, p, FogHere::No).color.x;
}

// Distance from p to the segment [a, b].
double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// The seam's offsets (pixels, along its normal): the two samples each side, extrapolated
// linearly to the seam as 2 v(d1) - v(d2), which removes each side's own gradient. d1 = 1.5 puts
// every pixel centre of the bilinear footprint (within sqrt 2 of the point along any normal)
// on the point's side of the seam.
constexpr double kOffset1 = 1.5, kOffset2 = 3.0;
static_assert(kOffset2 == 2.0 * kOffset1, "sideValue's 2 v(d1) - v(d2) is the line through both, at 0");
// How far (pixels) every offset point stays from any edge but the seam's: the bilinear
// footprint (sqrt 2) and a margin for the rasterizer's vertex snapping.
constexpr double kEdgeClearance = 2.0;

// The least-squares line through (x, y), evaluated at x0; false with fewer than two points.
bool lineAt(const std::vector<double>& x, const std::vector<double>& y, double x0, double* out) {
  const double n = double(x.size());
  if (x.size() < 2) return false;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double det = n * sxx - sx * sx;
  if (!(std::abs(det) > 1e-18)) return false;
  const double slope = (n * sxy - sx * sy) / det, intercept = (sy - slope * sx) / n;
  *out = intercept + slope * x0;
  return true;
}

// The jump across the seam, the long edge 3-5 (the world line y = 0 across the patch), sampled
// along it in window space whatever its direction in the image (tvertex.h).
void measureSeam(const Scene& scene, const RunContext& c, const RenderOutput& truth,
                 const RenderOutput& gouraud, TVertexResult* r) {
  const Mesh& mesh = scene.meshes.at(0);
  SHADELAB_CHECK(mesh.positionsEye.size() >= 8);
  const int w = c.viewport.width, h = c.viewport.height;
  // File positions (x right, y down) of the vertices, and each one's clip w.
  std::vector<glm::dvec2> at(mesh.positionsEye.size());
  std::vector<double> clipW(mesh.positionsEye.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const glm::dvec3 win = windowFromEye(scene.camera, c.viewport, mesh.positionsEye[i], &clipW[i]);
    at[i] = {win.x, double(h) - win.y};
  }
  const glm::dvec2 a = at[3], b = at[5];
  const double length = glm::length(b - a);
  r->seamLengthPixels = length;

  // The prediction from the lit vertex values; t is the T vertex's place on the edge in the
  // world (perspective-correct interpolation interpolates in the world's parameter).
  const glm::dvec3 e3 = mesh.positionsEye[3], e4 = mesh.positionsEye[4], e5 = mesh.positionsEye[5];
  const double t = glm::dot(e4 - e3, e5 - e3) / glm::dot(e5 - e3, e5 - e3);
  const double c3 = litVertexValue(scene, 3), c4 = litVertexValue(scene, 4), c5 = litVertexValue(scene, 5);
  r->vertexValue3 = c3, r->vertexValue4 = c4, r->vertexValue5 = c5, r->tOnEdge = t;
  r->predictedJumpAtT = std::abs(c4 - ((1 - t) * c3 + t * c5));
  auto predicted = [&](double u) {  // lower minus upper at the world parameter u
    const double lower = u <= t ? c3 + (c4 - c3) * u / t : c4 + (c5 - c4) * (u - t) / (1 - t);
    return lower - ((1 - u) * c3 + u * c5);
  };
  if (!(length > 1.0)) return;  // the edge projects to (almost) a point: nothing to sample

  const glm::dvec2 along = (b - a) / length;
  glm::dvec2 normal(-along.y, along.x);
  // Toward the upper quad (triangle 3-5-7), whatever the roll or the mirror of the projection.
  if (glm::dot(at[7] - a, normal) < 0) normal = -normal;
  // Every edge but the seam's (3-5 above, 3-4 and 4-5 below).
  std::vector<std::pair<glm::dvec2, glm::dvec2>> others;
  auto onSeam = [](std::uint32_t v) { return v == 3 || v == 4 || v == 5; };
  for (const Triangle& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = tri.v[k], q = tri.v[(k + 1) % 3];
      if (!(onSeam(p) && onSeam(q))) others.push_back({at[p], at[q]});
    }
  const auto covered = fullyCoveredInAll({&truth, &gouraud});
  // The bilinear footprint of a point inside the image, on covered pixels, clear of other edges.
  auto usable = [&](const glm::dvec2& p) {
    const int x0 = int(std::floor(p.x - 0.5)), y0 = int(std::floor(p.y - 0.5));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= w || y0 + 1 >= h) return false;
    for (int dy = 0; dy <= 1; ++dy)
      for (int dx = 0; dx <= 1; ++dx)
        if (!covered[std::size_t(y0 + dy) * w + std::size_t(x0 + dx)]) return false;
    for (const auto& [p0, p1] : others)
      if (distanceToSegment(p, p0, p1) < kEdgeClearance) return false;
    return true;
  };
  // Each side's value extrapolated to the seam point p.
  auto sideValue = [](const Image& im, const glm::dvec2& p, const glm::dvec2& n) {
    const glm::dvec2 p1 = p + kOffset1 * n, p2 = p + kOffset2 * n;
    return 2.0 * sampleBilinear(im, p1.x, p1.y) - sampleBilinear(im, p2.x, p2.y);
  };

  // Samples one pixel apart, one of them at the T vertex's projection, strictly inside the
  // edge; the world parameter u of each from its window parameter s (perspective).
  const double sT = glm::dot(at[4] - a, along) / length;
  std::vector<double> measured, uLeft, jLeft, uRight, jRight;
  double sumG = 0, sumT = 0, sumP = 0;
  for (int k = -int(std::ceil(length)) - 1; k <= int(std::ceil(length)) + 1; ++k) {
    const double s = sT + double(k) / length;
    if (!(s > 0.0 && s < 1.0)) continue;
    const glm::dvec2 p = a + s * length * along;
    bool ok = true;
    for (double side : {1.0, -1.0})
      for (double d : {kOffset1, kOffset2}) ok = ok && usable(p + side * d * normal);
    if (!ok) continue;
    const double u = s * clipW[3] / ((1 - s) * clipW[5] + s * clipW[3]);
    const double jg = sideValue(gouraud.color, p, -normal) - sideValue(gouraud.color, p, normal);
    const double jt = sideValue(truth.color, p, -normal) - sideValue(truth.color, p, normal);
    const double jp = predicted(u);
    r->sampleParameters.push_back(u);
    r->gouraudJumpProfile.push_back(std::abs(jg));
    r->truthJumpProfile.push_back(std::abs(jt));
    r->predictedJumpProfile.push_back(std::abs(jp));
    r->gouraudMaxJump = std::max(r->gouraudMaxJump, std::abs(jg));
    r->truthMaxJump = std::max(r->truthMaxJump, std::abs(jt));
    r->predictedMaxJump = std::max(r->predictedMaxJump, std::abs(jp));
    r->maxDeviation = std::max(r->maxDeviation, std::abs(jg - jp));
    sumG += std::abs(jg), sumT += std::abs(jt), sumP += std::abs(jp);
    (u < t ? uLeft : uRight).push_back(u);
    (u < t ? jLeft : jRight).push_back(jg);
  }
  r->seamSamples = int(r->gouraudJumpProfile.size());
  r->seamMeasurable = r->seamSamples >= kMinSeamSamples;
  if (!r->seamMeasurable) {
    r->gouraudMaxJump = r->truthMaxJump = r->predictedMaxJump = r->maxDeviation = 0;
    return;
  }
  r->gouraudMeanJump = sumG / r->seamSamples;
  r->truthMeanJump = sumT / r->seamSamples;
  r->predictedMeanJump = sumP / r->seamSamples;
  double left = 0, right = 0;
  const bool hasLeft = lineAt(uLeft, jLeft, t, &left), hasRight = lineAt(uRight, jRight, t, &right);
  if (hasLeft || hasRight)
    r->gouraudJumpAtT = std::abs(hasLeft && hasRight ? 0.5 * (left + right) : hasLeft ? left : right);
}

}  // namespace

void validate(const TVertexRunOptions& o, const RunContext& c) {
  if (!(o.tPosition > 0 && o.tPosition < 1)) throw InputError("", "--t-position", "must be in (0, 1)");
  validate(c);
  render::validate(countingRequest(c, o.subpixelBits));
}

TVertexResult runTVertex(const TVertexRunOptions& o, const RunContext& c) {
  validate(o, c);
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

  measureSeam(scene, c, truth, gouraud, &result);

  // The control: a watertight grid of the same extent and view.
  generate::GridOptions go;
  go.cellsU = 2, go.cellsV = 2;
  go.size = {to.size, to.size};
  const Scene grid = writeAndLoad(generate::makeGridScene(go, common), c, "tvertex_watertight");
  const RenderOutput gridTruth = renderTruth(grid, c);
  RenderOutput gridRaster;
  result.watertight = defectsOf(hitCountImage(grid, c, o.subpixelBits, &gridRaster), gridTruth);

  const auto fullyCovered = fullyCoveredInAll({&truth, &gouraud});
  const int w = c.viewport.width, h = c.viewport.height;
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
  // Not measurable: the jumps are null, not 0 (no jump was seen, none was ruled out).
  auto number = [this](double v) { return seamMeasurable ? json(v) : json(nullptr); };
  json j;
  j["kind"] = "tvertex";
  j["description"] =
      "a T-junction lit by a point light over the T vertex: |lower - upper| across the seam, sampled "
      "along it in window space (each side extrapolated to the seam along its normal), for Gouraud "
      "and the ground truth, against the jump the lit vertex values predict; and the rasterizer's "
      "cracks and double hits against the tracer's coverage (with a watertight grid as the control)";
  j["seam"] = {
      {"samples", seamSamples},
      {"measurable", seamMeasurable},
      {"min_samples", kMinSeamSamples},
      {"length_px", seamLengthPixels},
      {"offsets_px", {kOffset1, kOffset2}},
      {"parameter", sampleParameters},
      {"gouraud",
       {{"max_jump", number(gouraudMaxJump)},
        {"mean_jump", number(gouraudMeanJump)},
        {"at_t_vertex", number(gouraudJumpAtT)},
        {"profile", gouraudJumpProfile}}},
      {"truth",
       {{"max_jump", number(truthMaxJump)},
        {"mean_jump", number(truthMeanJump)},
        {"profile", truthJumpProfile}}},
      {"predicted",
       {{"at_t_vertex", predictedJumpAtT},
        {"max_jump", number(predictedMaxJump)},
        {"mean_jump", number(predictedMeanJump)},
        {"profile", predictedJumpProfile},
        {"vertex_values", {{"v3", vertexValue3}, {"v4_t_vertex", vertexValue4}, {"v5", vertexValue5}}},
        {"t", tOnEdge}}},
      {"max_deviation", number(maxDeviation)}};
  j["coverage"] = {{"tvertex", defects(tvertex)}, {"watertight", defects(watertight)}};
  return j;
}

std::string TVertexResult::table() const {
  std::ostringstream s;
  char line[240];
  if (!seamMeasurable) {
    std::snprintf(line, sizeof line,
                  "tvertex: jump across the seam NOT MEASURABLE: %d samples along the seam (need %d; "
                  "the seam projects to %.1f px)\n  predicted at the T vertex %.4f\n",
                  seamSamples, kMinSeamSamples, seamLengthPixels, predictedJumpAtT);
    s << line;
  } else {
    s << "tvertex: jump across the seam (" << seamSamples << " samples along the seam, "
      << fmt(seamLengthPixels, 4) << " px long)\n";
    std::snprintf(line, sizeof line,
                  "  gouraud    max %.4f  mean %.4f  at T vertex %.4f\n"
                  "  predicted  max %.4f  mean %.4f  at T vertex %.4f  (max deviation %.4f)\n"
                  "  truth      max %.4f  mean %.4f\n",
                  gouraudMaxJump, gouraudMeanJump, gouraudJumpAtT, predictedMaxJump, predictedMeanJump,
                  predictedJumpAtT, maxDeviation, truthMaxJump, truthMeanJump);
    s << line;
  }
  std::snprintf(line, sizeof line, "  cracks / double hits: tvertex %ld / %ld, watertight grid %ld / %ld\n",
                tvertex.cracks, tvertex.doubleHits, watertight.cracks, watertight.doubleHits);
  s << line;
  return s.str();
}

}  // namespace shadelab::artefacts
