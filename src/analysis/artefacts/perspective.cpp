// The perspective artefact (perspective.h): screen-space vs perspective-correct interpolation on a receding
// floor.
#include "src/analysis/artefacts/perspective.h"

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

void validate(const PerspectiveOptions& o, const RunContext& c) {
  if (o.lengths.empty()) throw InputError("", "--lengths", "give at least one floor length");
  for (double l : o.lengths)
    if (!(l > 0 && std::isfinite(l)))
      throw InputError("", "--lengths", "each length must be a positive number");
  if (!(o.cameraHeight > 0)) throw InputError("", "--camera-height", "must be positive");
  if (!(o.cameraBack >= 0)) throw InputError("", "--camera-back", "must be >= 0");
  validate(c);
}

PerspectiveResult runPerspective(const PerspectiveOptions& o, const RunContext& c) {
  validate(o, c);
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
        renderRaster(scene, c, render::Method::Gouraud, render::Interpolation::Screen);
    const RenderOutput persp =
        renderRaster(scene, c, render::Method::Gouraud, render::Interpolation::Perspective);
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

}  // namespace shadelab::artefacts
