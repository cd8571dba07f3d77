// The traversal envelope against the four-render one it replaced, pixel by pixel, on every
// gallery scene and raster method (`make bench` runs it; arguments: [size] [scene files...]).
// For each image size and scene it prints how many pixels each admits that the other does not:
//   looser: some colour the traversal admits lies outside the renders' per-channel range;
//   tighter: the renders' per-channel range holds a colour no traversal range admits (tested
//            on the range's corners and centre);
// split by where the pixel is: an edge pixel (within a pixel of a primitive boundary in the
// as-drawn render: its primitive id differs from a neighbour's, or it is background next to a
// primitive) or an interior one. Where they differ GL allows it (the traversal's argument,
// raster/envelope.h): near edges the renders' 3 x 3 neighbourhood is both looser and tighter
// than the primitives within the snapping radius; inside polygons of more than three edges
// the traversal admits any convex combination of the vertex values; far from the origin the
// float32 bound.
//
// Then the verdicts of both on images conforming implementations drew: shadelab's own at GL's
// minimum precision (4 subpixel bits, direct evaluation) and at 16 bits moved by the largest
// window offset the snapping radius leaves, and, where the oracle is built, Mesa's (llvmpipe, or
// GALLIUM_DRIVER's) flat and Gouraud images: violating pixels under each envelope.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <vector>

#include "src/analysis/verify/envelope.h"
#include "src/analysis/verify/verdict.h"
#include "src/core/scene/gltf_loader.h"
#include "src/core/util/error.h"
#ifdef SHADELAB_ENVELOPE_COMPARE_MESA
#include "tests/oracle/mesa_renderer.h"
#endif

namespace {

using namespace shadelab;

struct Counts {
  long pixels = 0, looserEdge = 0, looserInterior = 0, tighterEdge = 0, tighterInterior = 0;
};

bool inside(const int* low, const int* high, const int* v) {
  for (int c = 0; c < 3; ++c)
    if (v[c] < low[c] || v[c] > high[c]) return false;
  return true;
}

Counts compareOne(const Scene& scene, render::Method method, const Viewport& vp) {
  verify::EnvelopeOptions o;
  o.method = method;
  o.viewport = vp;
  o.kind = verify::EnvelopeKind::Traversal;
  const verify::Envelope traversal = verify::buildEnvelope(scene, o);
  o.kind = verify::EnvelopeKind::Renders;
  const verify::Envelope renders = verify::buildEnvelope(scene, o);
  // Edge pixels from the as-drawn render's primitive ids.
  render::Request r = verify::envelopeRequest(o, {0.0, 0.0});
  r.aovs.primid = true;
  r.progress = false;
  const RenderOutput drawn = render::render(scene, r);
  const int id = drawn.aovs.channelIndex("primid");
  Counts n;
  for (int y = 0; y < vp.height; ++y)
    for (int x = 0; x < vp.width; ++x) {
      ++n.pixels;
      const float self = drawn.aovs.at(x, y, id);
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < vp.width && ny < vp.height && drawn.aovs.at(nx, ny, id) != self)
            edge = true;
        }
      const int oldLow[3] = {renders.lowCode(x, y, 0), renders.lowCode(x, y, 1), renders.lowCode(x, y, 2)};
      const int oldHigh[3] = {renders.highCode(x, y, 0), renders.highCode(x, y, 1),
                              renders.highCode(x, y, 2)};
      bool looser = false;
      std::vector<std::array<int, 6>> boxes;
      for (const raster::ColorRange* c = traversal.ranges.begin(x, y); c != traversal.ranges.end(x, y); ++c) {
        int lo[3], hi[3];
        verify::rangeCodes(*c, lo, hi);
        boxes.push_back({lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
        if (!inside(oldLow, oldHigh, lo) || !inside(oldLow, oldHigh, hi)) looser = true;
      }
      // The renders' range: its 8 corners and centre, each admitted by some traversal range?
      bool tighter = false;
      for (int corner = 0; corner < 9 && !tighter; ++corner) {
        int v[3];
        for (int c = 0; c < 3; ++c)
          v[c] = corner == 8 ? (oldLow[c] + oldHigh[c]) / 2 : ((corner >> c) & 1) ? oldHigh[c] : oldLow[c];
        const bool admitted = std::any_of(boxes.begin(), boxes.end(), [&](const std::array<int, 6>& b) {
          return inside(b.data(), b.data() + 3, v);
        });
        if (!admitted) tighter = true;
      }
      if (looser) ++(edge ? n.looserEdge : n.looserInterior);
      if (tighter) ++(edge ? n.tighterEdge : n.tighterInterior);
    }
  return n;
}

struct Verdicts {
  long images = 0, traversal = 0, renders = 0, traversalImages = 0, rendersImages = 0;
};

void judgeBoth(const Scene& scene, render::Method m, const Viewport& vp, const Image& image, Verdicts& v) {
  verify::EnvelopeOptions o;
  o.method = m;
  o.viewport = vp;
  const long t = verify::judge(verify::buildEnvelope(scene, o), image).violating;
  o.kind = verify::EnvelopeKind::Renders;
  const long r = verify::judge(verify::buildEnvelope(scene, o), image).violating;
  ++v.images;
  v.traversal += t;
  v.renders += r;
  v.traversalImages += t > 0;
  v.rendersImages += r > 0;
}

Image shadelabImage(const Scene& scene, render::Method m, const Viewport& vp, int bits, glm::dvec2 offset) {
  render::Request r;
  r.method = m;
  r.viewport = vp;
  r.progress = false;
  r.raster.subpixelBits = bits;
  r.raster.evaluation = render::Evaluation::Direct;
  if (offset != glm::dvec2(0.0)) r.raster.windowOffset = offset;
  return render::render(scene, r).color;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 128;
  std::vector<std::string> files;
  if (argc > 1) size = std::atoi(argv[1]);
  for (int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if (files.empty())
    for (const auto& e : std::filesystem::directory_iterator(std::string(SHADELAB_SOURCE_DIR) + "/scenes"))
      if (e.path().extension() == ".gltf") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::printf(
      "envelope_compare: traversal vs renders at %dx%d; pixels admitting what the other refuses "
      "(edge / interior)\n",
      size, size);
  std::printf("%-34s %-8s %9s %15s %15s\n", "scene", "method", "pixels", "looser e/i", "tighter e/i");
  Counts total;
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const std::string& file : files) {
    LoadOptions load;
    load.viewport = {size, size};
    Scene scene;
    try {
      scene = loadScene(file, load);
    } catch (const InputError& e) {
      std::printf("%-34s skipped: %s\n", std::filesystem::path(file).filename().c_str(), e.what());
      continue;
    }
    scenes.push_back({std::filesystem::path(file).stem().string(), scene});
    for (render::Method m : {render::Method::Flat, render::Method::Gouraud, render::Method::Phong}) {
      const Counts c = compareOne(scene, m, {size, size});
      std::printf("%-34s %-8s %9ld %7ld/%-7ld %7ld/%-7ld\n", std::filesystem::path(file).stem().c_str(),
                  render::methodName(m), c.pixels, c.looserEdge, c.looserInterior, c.tighterEdge,
                  c.tighterInterior);
      total.pixels += c.pixels;
      total.looserEdge += c.looserEdge;
      total.looserInterior += c.looserInterior;
      total.tighterEdge += c.tighterEdge;
      total.tighterInterior += c.tighterInterior;
    }
  }
  std::printf("%-34s %-8s %9ld %7ld/%-7ld %7ld/%-7ld\n", "total", "", total.pixels, total.looserEdge,
              total.looserInterior, total.tighterEdge, total.tighterInterior);

  const Viewport vp{size, size};
  const double room = verify::snappingRadius() - std::sqrt(2.0) * std::ldexp(1.0, -17);
  struct Source {
    std::string name;
    std::function<Image(const Scene&, render::Method)> draw;
    bool phong = true;
  };
  std::vector<Source> sources{
      {"shadelab, 4 bits",
       [&](const Scene& s, render::Method m) {
         return shadelabImage(s, m, vp, 4, {0, 0});
       }},
      {"shadelab, 16 bits, offset",
       [&](const Scene& s, render::Method m) {
         return shadelabImage(s, m, vp, 16, {0.999 * room * 0.6, 0.999 * room * 0.8});
       }},
  };
#ifdef SHADELAB_ENVELOPE_COMPARE_MESA
  sources.push_back({"Mesa (" + oracle::mesaDescription() + ")",
                     [&](const Scene& s, render::Method m) {
                       return oracle::renderWithMesa(s, vp, m == render::Method::Flat);
                     },
                     false});
#endif
  std::printf("\nverdicts on conforming images: violating pixels (images with any) under each envelope\n");
  std::printf("%-48s %7s %20s %20s\n", "images", "count", "traversal", "renders");
  for (const Source& source : sources) {
    Verdicts v;
    for (const auto& [name, scene] : scenes)
      for (render::Method m : {render::Method::Flat, render::Method::Gouraud, render::Method::Phong}) {
        if (m == render::Method::Phong && !source.phong) continue;
        Image image;
        try {
          image = source.draw(scene, m);
        } catch (const std::invalid_argument&) {
          continue;  // not fixed-function GL (Mesa): Phong's specular model, depth cue
        }
        judgeBoth(scene, m, vp, image, v);
      }
    std::printf("%-48s %7ld %12ld (%5ld) %12ld (%5ld)\n", source.name.c_str(), v.images, v.traversal,
                v.traversalImages, v.renders, v.rendersImages);
  }
  return 0;
}
