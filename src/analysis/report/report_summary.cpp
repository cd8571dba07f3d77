#include "src/analysis/report/report_summary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "src/analysis/compare/heatmap.h"
#include "src/analysis/compare/idiff.h"
#include "src/analysis/compare/metrics.h"
#include "src/analysis/report/requests.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"
#include "src/core/util/error.h"

namespace shadelab::report {

namespace fs = std::filesystem;

std::vector<std::reference_wrapper<const ReportImage>> ReportPage::images() const {
  return {truth, flat, gouraud.perspective, gouraud.screen, phong.perspective, phong.screen};
}

std::vector<std::reference_wrapper<const ReportImage>> ReportPage::compared() const {
  return {flat, gouraud.perspective, gouraud.screen, phong.perspective, phong.screen};
}

const SceneFigure& ReportPage::figure(const std::string& id) const {
  for (const SceneFigure& f : figures)
    if (f.id == id) return f;
  SHADELAB_CHECK(false && "unknown scene figure");
  return figures.front();
}

namespace {

// ---- planning ----

render::Request pageRequest(const ReportOptions& o, render::Method method, int spp) {
  render::Request r = quietRequest(method, o.viewport, spp, o.threads);
  r.aovs.coverage = true;  // the silhouette and perspective figures
  return r;
}

render::Request rasterRequest(const ReportOptions& o, render::Method method,
                              render::Interpolation interpolation) {
  render::Request r = pageRequest(o, method, o.spp);
  r.raster.interpolation = interpolation;
  return r;
}

PageRequests pageRequests(const ReportOptions& o) {
  using render::Interpolation;
  using render::Method;
  PageRequests p;
  p.truth = pageRequest(o, Method::Trace, o.referenceSpp);  // the tracer's default: exact where declared
  p.flat = rasterRequest(o, Method::Flat, Interpolation::Perspective);
  p.gouraud = rasterRequest(o, Method::Gouraud, Interpolation::Perspective);
  p.gouraudScreen = rasterRequest(o, Method::Gouraud, Interpolation::Screen);
  p.phong = rasterRequest(o, Method::Phong, Interpolation::Perspective);
  p.phongScreen = rasterRequest(o, Method::Phong, Interpolation::Screen);
  return p;
}

// ---- building ----

double metricValue(const compare::MetricResult& m, const std::string& key) {
  for (const auto& [k, v] : m.values)
    if (k == key) return v;
  return NAN;
}

// Renders one rasterized image of a page, writes it, and measures it against the truth; its
// abs-error map goes to `absMap` (the heatmaps share one scale, drawn when all are measured).
RenderOutput renderImage(const Scene& scene, const render::Request& request, const RenderOutput& truth,
                         const std::string& dir, const std::string& sceneName, const char* id,
                         const char* title, ReportImage& image, compare::MetricResult& absMap) {
  RenderOutput out = render::render(scene, request);
  const compare::DiffStats s = compare::compareImages(truth.color, out.color, compare::Thresholds{});
  image.id = id;
  image.title = title;
  image.file = sceneName + "/" + id + ".png";
  image.heatmap = sceneName + "/" + id + "-error.png";
  image.mean = s.meanError;
  image.rms = s.rmsError;
  image.max = s.maxError;
  image.psnr = s.psnr;
  image.flipMean = metricValue(compare::computeMetric("flip", truth.color, out.color, {}, s), "mean");
  image.deltaE = metricValue(compare::computeMetric("deltae2000", truth.color, out.color, {}, s), "mean");
  absMap = compare::computeMetric("abs", truth.color, out.color, {}, s);
  writeImage((fs::path(dir) / image.file).string(), out.color);
  return out;
}

ReportPage buildPage(const PlannedScene& in, const Scene& scene, const ReportPlan& plan,
                     const std::string& dir, const std::function<void(const std::string&)>& say) {
  const ReportOptions& o = plan.options;
  const PageRequests& q = plan.requests;
  ReportPage page;
  page.name = in.name;
  page.html = in.name + ".html";
  page.scene = in.path;
  page.gallerySphere = in.gallerySphere;
  fs::create_directories(fs::path(dir) / in.name);

  const RenderOutput truth = render::render(scene, q.truth);
  page.truth.id = "truth";
  page.truth.title = "ground truth (tracer, exact surfaces, spp " + std::to_string(o.referenceSpp) + ")";
  page.truth.file = in.name + "/truth.png";
  writeImage((fs::path(dir) / page.truth.file).string(), truth.color);

  compare::MetricResult absFlat, absGouraud, absGouraudScreen, absPhong, absPhongScreen;
  const auto image = [&](const render::Request& request, const char* id, const char* title, ReportImage& im,
                         compare::MetricResult& absMap) {
    return renderImage(scene, request, truth, dir, in.name, id, title, im, absMap);
  };
  image(q.flat, "flat", "flat", page.flat, absFlat);
  const RenderOutput gouraud = image(q.gouraud, "gouraud-perspective", "Gouraud, perspective-correct",
                                     page.gouraud.perspective, absGouraud);
  const RenderOutput gouraudScreen = image(q.gouraudScreen, "gouraud-screen", "Gouraud, screen-space",
                                           page.gouraud.screen, absGouraudScreen);
  const RenderOutput phong =
      image(q.phong, "phong-perspective", "Phong, perspective-correct", page.phong.perspective, absPhong);
  image(q.phongScreen, "phong-screen", "Phong, screen-space", page.phong.screen, absPhongScreen);

  // One scale per scene, so the heatmaps of the methods can be compared with each other.
  const std::pair<const ReportImage*, const compare::MetricResult*> maps[] = {
      {&page.flat, &absFlat},
      {&page.gouraud.perspective, &absGouraud},
      {&page.gouraud.screen, &absGouraudScreen},
      {&page.phong.perspective, &absPhong},
      {&page.phong.screen, &absPhongScreen}};
  double scaleMax = 0;
  for (const auto& [im, map] : maps)
    if (std::isfinite(im->max)) scaleMax = std::max(scaleMax, im->max);
  for (const auto& [im, map] : maps) {
    compare::HeatmapOptions ho;
    ho.scaleMax = scaleMax > 0 ? scaleMax : 1.0;
    ho.title = "abs error";
    writeImage((fs::path(dir) / im->heatmap).string(), compare::renderHeatmap(map->errorMap, ho));
  }

  page.figures.push_back(silhouetteFigure(scene, truth, gouraud, o.referenceSpp));
  page.figures.push_back(
      perspectiveFigure(scene, gouraudScreen, gouraud, dir, in.name + "/gouraud-screen-vs-perspective.png"));
  page.figures.push_back(highlightFigure(scene, truth, gouraud, phong));

  if (o.tradeoff && !in.gallerySphere) {
    say(in.name + ": trade-off sweep");
    // The file's own mesh, and its declared surfaces re-tessellated at the gallery's counts.
    TradeoffGroup g{in.name, {in.path}, {0}, o.galleryTessellations};
    page.tradeoff = runTradeoff(g, plan.sweep);
    page.tradeoffSvg = in.name + "/tradeoff.svg";
    writeTextFileAtomically((fs::path(dir) / page.tradeoffSvg).string(), tradeoffSvg(*page.tradeoff));
    writeTextFileAtomically((fs::path(dir) / in.name / "tradeoff.json").string(),
                            tradeoffJson({*page.tradeoff}));
  }
  if (o.tradeoff && in.gallerySphere) page.tradeoffSvg = "tradeoff.svg";
  return page;
}

}  // namespace

ReportPlan planReport(const std::vector<std::string>& sceneArgs, const ReportOptions& o) {
  ReportPlan plan;
  plan.options = o;
  plan.requests = pageRequests(o);
  const PageRequests& q = plan.requests;
  validateRequest(q.truth, "--reference-spp");
  for (const render::Request* r : {&q.flat, &q.gouraud, &q.gouraudScreen, &q.phong, &q.phongScreen})
    validateRequest(*r, "--spp");
  for (int n : o.galleryTessellations)
    if (n < 3)
      throw InputError("", "--tessellations",
                       "each segment count must be >= 3 (got " + std::to_string(n) + "); write e.g. 8,16,32");
  if (o.tradeoff) {
    plan.sweep = o.sweep;
    plan.sweep.viewport = o.viewport;
    plan.sweep.referenceSpp = o.referenceSpp;
    plan.sweep.threads = o.threads;
    plan.sweep.tessellations = o.galleryTessellations;
    validateTradeoff(plan.sweep, "--sweep-spp", "--sweep-repeat");
  }

  // The scene list: files, and the name sphere-gallery (also what no scene at all means) for
  // the generated spheres at galleryTessellations, whose sweep gives the index's plots.
  const auto addScene = [&](std::string stem, const std::string& path, bool gallerySphere) -> PlannedScene& {
    for (char& c : stem)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    std::string name = stem;
    for (int k = 2; std::any_of(plan.scenes.begin(), plan.scenes.end(),
                                [&](const PlannedScene& e) { return e.name == name; });
         ++k)
      name = stem + "-" + std::to_string(k);
    plan.scenes.push_back({name, path, gallerySphere, std::nullopt});
    return plan.scenes.back();
  };
  LoadOptions lo;
  lo.viewport = o.viewport;
  lo.sceneStatePath = o.sceneStatePath;
  for (const std::string& s : sceneArgs.empty() ? std::vector<std::string>{kSphereGallery} : sceneArgs) {
    if (s == kSphereGallery) {
      if (plan.gallery) continue;  // named twice
      plan.gallery = true;
      for (int n : o.galleryTessellations)
        addScene("sphere-" + std::to_string(n), "scenes/sphere-" + std::to_string(n) + ".gltf", true);
    } else {
      if (!fs::exists(s))
        throw InputError(
            s, "SCENE",
            "no such file; give .gltf/.glb scenes, meshes (.obj, .ply, .stl, .off), sphere-gallery, or none "
            "for the default gallery");
      addScene(fs::path(s).stem().string(), s, false).scene = loadScene(s, lo);
    }
  }
  return plan;
}

ReportSummary buildReport(const ReportPlan& plan, const std::string& dir,
                          const std::function<void(const std::string&)>& progress) {
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const ReportOptions& o = plan.options;
  ReportSummary summary;
  summary.viewport = o.viewport;
  summary.referenceSpp = o.referenceSpp;
  summary.rasterSpp = o.spp;

  TradeoffGroup gallery;
  if (plan.gallery) {
    fs::create_directories(fs::path(dir) / "scenes");
    gallery = makeSphereGallery(o.galleryTessellations, (fs::path(dir) / "scenes").string());
    // planReport named the spheres' files as makeSphereGallery writes them.
    for (const std::string& p : gallery.paths)
      SHADELAB_CHECK(std::any_of(plan.scenes.begin(), plan.scenes.end(), [&](const PlannedScene& s) {
        return s.gallerySphere && fs::path(dir) / s.path == fs::path(p);
      }));
  }
  LoadOptions lo;
  lo.viewport = o.viewport;
  for (const PlannedScene& in : plan.scenes) {
    say(in.name + ": rendering");
    const Scene scene = in.scene ? *in.scene : loadScene((fs::path(dir) / in.path).string(), lo);
    summary.pages.push_back(buildPage(in, scene, plan, dir, say));
  }

  if (o.tradeoff && plan.gallery) {
    say("gallery: trade-off sweep");
    GallerySweep g;
    g.result = runTradeoff(gallery, plan.sweep);
    writeTextFileAtomically((fs::path(dir) / g.tradeoffSvg).string(), tradeoffSvg(g.result));
    writeTextFileAtomically((fs::path(dir) / g.tessellationSvg).string(), errorVsTessellationSvg(g.result));
    writeTextFileAtomically((fs::path(dir) / g.json).string(), tradeoffJson({g.result}));
    summary.gallery = std::move(g);
  }

  if (o.artefacts) {
    say("artefacts: perspective, orientation, silhouette");
    ArtefactSectionOptions ao = o.artefactRuns;
    ao.viewport = o.viewport;
    summary.artefacts = runArtefactSection(dir, ao);
  }
  return summary;
}

}  // namespace shadelab::report
