// The attenuation artefact (attenuation.h): a point light close to a plane, per-vertex vs per-pixel.
#include "src/analysis/artefacts/attenuation.h"

#include <cstdio>
#include <sstream>

#include "src/analysis/artefacts/run_support.h"
#include "src/analysis/artefacts/measures.h"
#include "src/analysis/generate/scenes.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"
#include "src/core/util/progress.h"

namespace shadelab::artefacts {

void validate(const AttenuationOptions& o, const RunContext& c) {
  if (o.cells.empty()) throw InputError("", "--cells", "give at least one grid resolution");
  for (int n : o.cells)
    if (n < 1 || n > 1024) throw InputError("", "--cells", "each must be in 1..1024");
  if (!(o.attenuation.x >= 0 && o.attenuation.y >= 0 && o.attenuation.z >= 0) ||
      o.attenuation.x + o.attenuation.y + o.attenuation.z <= 0)
    throw InputError("", "--attenuation", "needs k0, k1, k2 >= 0, not all zero");
  if (!(o.lightHeight > 0)) throw InputError("", "--light-height", "must be positive");
  validate(c);
}

AttenuationResult runAttenuation(const AttenuationOptions& o, const RunContext& c) {
  validate(o, c);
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
    const RenderOutput gouraud = renderRaster(scene, c, render::Method::Gouraud);
    const RenderOutput phong = renderRaster(scene, c, render::Method::Phong);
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
