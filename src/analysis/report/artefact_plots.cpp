#include "src/analysis/report/artefact_plots.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/analysis/artefacts/measures.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string spreadText(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// kAnalyticSamples points from lo to hi, evenly in log space (the plots' x axes are log).
std::vector<double> logSamples(double lo, double hi) {
  std::vector<double> x;
  for (int i = 0; i < kAnalyticSamples; ++i)
    x.push_back(lo * std::pow(hi / lo, double(i) / double(kAnalyticSamples - 1)));
  return x;
}

void writeJson(const std::string& path, nlohmann::json j, const Viewport& vp) {
  j["size"] = {vp.width, vp.height};
  writeTextFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace

std::string perspectiveImageStem(double length) {
  // artefact_runs.cpp names the floors with "%.4g" of the length.
  char b[64];
  std::snprintf(b, sizeof b, "perspective_L%.4g", length);
  return b;
}
std::string orientationImageStem(int angleIndex) {
  return "orientation_" + std::to_string(angleIndex);
}
std::string silhouetteImageStem(int segments) {
  return "silhouette_N" + std::to_string(segments);
}

Plot perspectivePlot(const artefacts::PerspectiveResult& r) {
  Plot plot;
  plot.title = "perspective: screen-space interpolation error against depth ratio";
  plot.x = Axis{"depth ratio r = w_far / w_near", true, 0.0, 0.0};
  plot.y = Axis{"max |screen-space - ground truth|", false, 0.0, 0.0};
  Series measured{"measured (Gouraud, screen-space)", {}, {}, {}, {}, true, true, false, ""};
  for (const artefacts::PerspectivePoint& p : r.series) {
    measured.x.push_back(p.r);
    measured.y.push_back(p.measured);
  }
  Series bound{"(sqrt(r)-1)/(sqrt(r)+1)", {}, {}, {}, {}, true, false, true, "#000000"};
  if (!measured.x.empty()) {
    const auto [lo, hi] = std::minmax_element(measured.x.begin(), measured.x.end());
    const double a = std::max(1.0, *lo), b = std::max(a * 1.0001, *hi);
    for (double x : logSamples(a, b)) {
      bound.x.push_back(x);
      bound.y.push_back(artefacts::perspectiveErrorBound(x));
    }
  }
  plot.series = {measured, bound};
  // The error grows with r: the top-left corner is free for the legend.
  plot.legendLeft = true;
  plot.legendWidth = 240;
  if (!measured.x.empty())
    plot.x.max = 1.25 * *std::max_element(measured.x.begin(), measured.x.end()), plot.x.min = 1.0;
  return plot;
}

Plot orientationPlot(const artefacts::OrientationResult& r) {
  Plot plot;
  plot.title = "orientation: value at the quad's centre against its rotation";
  plot.x = Axis{"rotation about the view axis (degrees)", false, 0.0, 180.0};
  plot.y = Axis{"value at the centre", false, 0.0, 0.0};
  double lo = 0.0, hi = 1.0;
  for (const artefacts::OrientationMethod& m : r.methods) {
    Series s{m.name + " (spread " + spreadText(m.centreSpread) + ")",
             r.anglesDegrees,
             m.centreValues,
             {},
             {},
             true,
             true,
             false,
             ""};
    plot.series.push_back(s);
    for (double v : m.centreValues)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // Room above the data for the legend (a method that ignores the turn runs along the top).
  plot.y.min = lo - 0.02 * (hi - lo);
  plot.y.max = hi + 0.45 * (hi - lo);
  plot.legendWidth = 260;
  return plot;
}

Plot silhouettePlot(const artefacts::SilhouetteResult& r) {
  Plot plot;
  plot.title = "silhouette: Hausdorff distance to the exact sphere against tessellation";
  plot.x = Axis{"segments N", true, 0.0, 0.0};
  plot.y = Axis{"Hausdorff distance (px)", false, 0.0, 0.0};
  Series raster{"raster (Gouraud)", {}, {}, {}, {}, true, true, false, ""};
  Series mesh{"tracer on the mesh", {}, {}, {}, {}, true, true, false, ""};
  Series hull{"predicted: hull inset", {}, {}, {}, {}, true, true, true, "#777777"};
  for (const artefacts::SilhouettePoint& p : r.series) {
    raster.x.push_back(p.segments);
    raster.y.push_back(p.raster);
    mesh.x.push_back(p.segments);
    mesh.y.push_back(p.tracerMesh);
    hull.x.push_back(p.segments);
    hull.y.push_back(p.hullInset);
  }
  // The run frames every tessellation with the same camera, so R is one number; the curve is
  // drawn for continuous N between the measured extremes.
  Series bound{"R(1-cos(pi/N))", {}, {}, {}, {}, true, false, true, "#000000"};
  if (!r.series.empty()) {
    const double R = r.series.front().radiusPixels;
    const auto [lo, hi] = std::minmax_element(raster.x.begin(), raster.x.end());
    const double a = *lo, b = std::max(a * 1.0001, *hi);
    for (double n : logSamples(a, b)) {
      bound.x.push_back(n);
      bound.y.push_back(R * (1.0 - std::cos(kPi / n)));
    }
  }
  plot.series = {raster, mesh, bound, hull};
  plot.legendWidth = 170;
  if (!raster.x.empty()) {
    const auto [lo, hi] = std::minmax_element(raster.x.begin(), raster.x.end());
    plot.x.min = 0.8 * *lo;
    plot.x.max = 1.25 * *hi;
  }
  return plot;
}

ArtefactSection runArtefactSection(const std::string& dir, const ArtefactSectionOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  ArtefactSection s;
  s.viewport = o.viewport;
  s.orientationValues = o.orientation.values;
  const fs::path folder = fs::path(dir) / s.folder;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw InputError(folder.string(), "-o", "cannot create the artefacts folder: " + ec.message());
  artefacts::RunContext c;
  c.outDir = folder.string();
  c.viewport = o.viewport;
  c.progress = false;
  s.perspective = artefacts::runPerspective(o.perspective, c);
  s.orientation = artefacts::runOrientation(o.orientation, c);
  s.silhouette = artefacts::runSilhouette(o.silhouette, c);
  writeJson((folder / "perspective.json").string(), s.perspective.toJson(), o.viewport);
  writeJson((folder / "orientation.json").string(), s.orientation.toJson(), o.viewport);
  writeJson((folder / "silhouette.json").string(), s.silhouette.toJson(), o.viewport);
  writeTextFileAtomically((fs::path(dir) / s.perspectiveSvg).string(), perspectiveSvg(s.perspective));
  writeTextFileAtomically((fs::path(dir) / s.orientationSvg).string(), orientationSvg(s.orientation));
  writeTextFileAtomically((fs::path(dir) / s.silhouetteSvg).string(), silhouetteSvg(s.silhouette));
  s.ran = true;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace shadelab::report
