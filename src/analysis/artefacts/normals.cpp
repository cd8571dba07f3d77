// The normals artefact (normals.h): a corrugated strip whose vertex normals all agree.
#include "src/analysis/artefacts/normals.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

const MethodError& NormalsResult::method(const std::string& name) const {
  for (const MethodError& m : methods)
    if (m.name == name) return m;
  SHADELAB_CHECK(false && "unknown normals method");
  return methods.front();
}

void validate(const NormalsOptions& o, const RunContext& c) {
  if (o.quads < 1 || o.quads > 4096) throw InputError("", "--quads", "must be in 1..4096");
  validate(c);
}

NormalsResult runNormals(const NormalsOptions& o, const RunContext& c) {
  validate(o, c);
  generate::StripOptions so;
  so.quads = o.quads;
  so.depth = o.depth;
  const Scene scene = writeAndLoad(generate::makeStripScene(so, generate::CommonOptions{}), c, "normals");
  const RenderOutput truth = renderTruth(scene, c, render::Geometry::Exact);
  const RenderOutput flat = renderRaster(scene, c, render::Method::Flat, render::Interpolation::Perspective,
                                         render::PolygonMode::Triangulate);
  const RenderOutput gouraud = renderRaster(scene, c, render::Method::Gouraud);
  const RenderOutput phong = renderRaster(scene, c, render::Method::Phong);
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

}  // namespace shadelab::artefacts
