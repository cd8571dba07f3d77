#include "src/analysis/report/scene_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "src/analysis/artefacts/measures.h"
#include "src/analysis/compare/heatmap.h"
#include "src/analysis/report/report_text.h"
#include "src/core/image/image_io.h"

namespace shadelab::report {

namespace fs = std::filesystem;

namespace {

bool hasExactSurface(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const Mesh& m) { return m.surface.has_value(); });
}

bool nonZeroRgb(const glm::dvec4& c) {
  return c.x > 0 || c.y > 0 || c.z > 0;
}

// Whether any specular term can light a pixel; when not, why (for the page).
bool hasLitSpecular(const Scene& scene, std::string& why) {
  if (!scene.state.lighting) return why = "lighting is off", false;
  std::vector<const Light*> lights;
  for (const Light& l : scene.lights) lights.push_back(&l);
  for (const AreaLight& a : scene.areaLights) lights.push_back(&a.pointLight);
  if (lights.empty()) return why = "the scene has no lights", false;
  if (std::none_of(lights.begin(), lights.end(), [](const Light* l) { return nonZeroRgb(l->specular); }))
    return why = "every light's specular colour is 0", false;
  const ColorMaterial& cm = scene.state.colorMaterial;
  for (const Mesh& m : scene.meshes) {
    const Material& mat = materialOf(scene, m);
    const bool fromColour = cm.enabled && cm.mode == ColorMaterialMode::Specular && m.hasVertexColors();
    if (fromColour || (nonZeroRgb(mat.front.specular) || nonZeroRgb(mat.back.specular))) return true;
  }
  return why = "no material has a non-zero specular colour", false;
}

// The largest of R, G, B over all pixels (the rendered float values).
double peakMaxChannel(const Image& color) {
  double peak = 0;
  for (int y = 0; y < color.height(); ++y)
    for (int x = 0; x < color.width(); ++x)
      for (int c = 0; c < std::min(3, color.channels()); ++c)
        peak = std::max(peak, double(color.at(x, y, c)));
  return peak;
}

bool covered(const RenderOutput& r, int x, int y) {
  const int ch = r.aovs.channelIndex("coverage");
  return ch >= 0 && r.aovs.at(x, y, ch) > 0.0f;
}

}  // namespace

SceneFigure silhouetteFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& raster,
                             int referenceSpp) {
  SceneFigure f;
  f.id = "silhouette";
  f.title = "silhouette: outline of the exact surface against the rasterized mesh";
  if (!hasExactSurface(scene)) {
    f.note =
        "does not apply: no exact surface declared (the ground truth traces the same triangles, so the "
        "outlines are the mesh's in both)";
    return f;
  }
  f.applies = true;
  const double h = artefacts::hausdorffDistance(truth.aovs, truth.aovs.channelIndex("coverage"), raster.aovs,
                                                raster.aovs.channelIndex("coverage"));
  long count = 0;
  for (const Mesh& m : scene.meshes) count += m.surface.has_value();
  f.values = {{"Hausdorff distance (px)", h}, {"meshes with an exact surface", double(count)}};
  f.note =
      "symmetric Hausdorff distance in pixels between the boundaries of the ground truth's coverage (exact "
      "surfaces, spp " +
      std::to_string(referenceSpp) +
      ") and the rasterizer's (Gouraud, perspective-correct); "
      "a pixel is in when its coverage is > 0.5";
  return f;
}

// |gouraud-screen - gouraud-perspective|: the largest channel difference per pixel, over the
// pixels either render covers. Measured for every camera; it applies to perspective ones.
SceneFigure perspectiveFigure(const Scene& scene, const RenderOutput& screen, const RenderOutput& persp,
                              const std::string& dir, const std::string& heatmap) {
  SceneFigure f;
  f.id = "perspective";
  f.title = "perspective-incorrect interpolation: |Gouraud screen-space - Gouraud perspective-correct|";
  const int W = screen.color.width(), H = screen.color.height();
  Image d(W, H, {"Y"});
  compare::PixelMask mask{W, H, std::vector<std::uint8_t>(std::size_t(W) * std::size_t(H), 0)};
  double maxDiff = 0, sumSq = 0;
  long n = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!covered(screen, x, y) && !covered(persp, x, y)) continue;
      double v = 0;
      for (int c = 0; c < std::min(3, screen.color.channels()); ++c)
        v = std::max(v, std::abs(double(screen.color.at(x, y, c)) - double(persp.color.at(x, y, c))));
      d.at(x, y, 0) = float(v);
      mask.include[std::size_t(y) * std::size_t(W) + std::size_t(x)] = 1;
      maxDiff = std::max(maxDiff, v);
      sumSq += v * v;
      ++n;
    }
  const double rms = n ? std::sqrt(sumSq / double(n)) : 0.0;
  f.values = {{"max", maxDiff}, {"RMS", rms}, {"pixels", double(n)}};
  if (scene.camera.projection != Camera::Projection::Perspective) {
    f.note =
        "does not apply: the camera is orthographic (w_clip = 1 at every vertex, so screen-space and "
        "perspective-correct interpolation agree); measured anyway: max " +
        num(maxDiff);
    return f;
  }
  f.applies = true;
  f.note =
      "per pixel the largest of the R, G, B differences; max and RMS over the pixels either render covers";
  compare::HeatmapOptions ho;
  ho.title = "screen vs perspective";
  writeImage((fs::path(dir) / heatmap).string(), compare::renderHeatmap(d, ho, mask));
  f.image = heatmap;
  return f;
}

SceneFigure highlightFigure(const Scene& scene, const RenderOutput& truth, const RenderOutput& gouraud,
                            const RenderOutput& phong) {
  SceneFigure f;
  f.id = "highlight";
  f.title = "lost highlight: the specular peak Gouraud and Phong keep";
  std::string why;
  if (!hasLitSpecular(scene, why)) {
    f.note = "does not apply: " + why;
    return f;
  }
  f.applies = true;
  const double t = peakMaxChannel(truth.color), g = peakMaxChannel(gouraud.color),
               p = peakMaxChannel(phong.color);
  f.values = {{"ground truth peak", t},
              {"Gouraud peak / truth peak", t > 0 ? g / t : NAN},
              {"Phong peak / truth peak", t > 0 ? p / t : NAN}};
  f.note =
      "peak = the largest of R, G, B over all pixels, as rendered (GL clamps colours to [0, 1], so a "
      "saturated highlight peaks at 1); Gouraud and Phong with perspective-correct interpolation. The peak "
      "includes the ambient and diffuse terms, so a fraction below 1 is highlight that the method lost";
  return f;
}

double SceneFigure::value(const std::string& key) const {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return NAN;
}

}  // namespace shadelab::report
