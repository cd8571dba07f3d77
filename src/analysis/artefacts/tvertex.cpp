// The tvertex artefact (artefact_runs.h): the shading jump and the coverage defects of a T-junction.
#include "src/analysis/artefacts/artefact_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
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
