// The shared steps of the artefact runs (run_support.h).
#include "src/analysis/artefacts/run_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/analysis/compare/heatmap.h"
#include "src/core/image/image_io.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/atomic_file.h"
#include "src/core/util/check.h"

namespace shadelab::artefacts {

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

render::Request requestFor(const RunContext& c, render::Method method) {
  render::Request r;
  r.method = method;
  r.viewport = c.viewport;
  r.threads = c.threads;
  r.progress = c.progress;
  r.aovs.coverage = true;
  return r;
}

RenderOutput renderTruth(const Scene& scene, const RunContext& c, render::Geometry geometry) {
  render::Request r = requestFor(c, render::Method::Trace);
  r.trace.geometry = geometry;
  return render::render(scene, r);
}

RenderOutput renderRaster(const Scene& scene, const RunContext& c, render::Method method,
                          render::Interpolation interpolation, render::PolygonMode polygons) {
  SHADELAB_CHECK(render::isRasterMethod(method));
  render::Request r = requestFor(c, method);
  r.raster.interpolation = interpolation;
  r.raster.polygons = polygons;
  return render::render(scene, r);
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
               const std::vector<std::uint8_t>& mask, const std::string& title, double scaleMax) {
  if (!c.writeImages) return;
  compare::PixelMask pm{error.width(), error.height(), mask};
  compare::HeatmapOptions ho;
  ho.title = title;
  ho.scaleMax = scaleMax;
  writeImage(pathIn(c, name + ".png"), compare::renderHeatmap(error, ho, pm));
}

std::string fmt(double v, int precision) {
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

json errorJson(const MethodError& e) {
  return json{{"name", e.name}, {"rms", e.rms}, {"max", e.max}};
}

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

}  // namespace shadelab::artefacts
