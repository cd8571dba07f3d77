// The highlight artefact (highlight.h): how much of the specular peak interpolated shading keeps, and
// where.
#include "src/analysis/artefacts/highlight.h"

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

void validate(const HighlightOptions& o, const RunContext& c) {
  if (o.segments.empty() || o.shininess.empty())
    throw InputError("", "--segments/--shininess", "give at least one value each");
  for (int n : o.segments)
    if (n < 3 || n > 4096) throw InputError("", "--segments", "each must be in 3..4096");
  for (double s : o.shininess)
    if (!(s >= 0 && s <= 128 * 16)) throw InputError("", "--shininess", "each must be in [0, 2048]");
  validate(c);
}

HighlightResult runHighlight(const HighlightOptions& o, const RunContext& c) {
  validate(o, c);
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
      const RenderOutput gouraud = renderRaster(scene, c, render::Method::Gouraud);
      const RenderOutput phong = renderRaster(scene, c, render::Method::Phong);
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
