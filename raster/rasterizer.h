// The scanline rasterizer: flat, Gouraud and Phong shading as an OpenGL 2.1 implementation
// draws them, for comparison against the tracer's ground truth.
//
// Pipeline: per-vertex lighting in eye space with the shared model (flat, Gouraud), clipping in
// homogeneous coordinates, window mapping, facing from the signed area, culling, scanline scan
// conversion with B subpixel bits and a top-left fill rule, perspective-correct or screen-space
// interpolation, evaluated incrementally or directly, float depth buffer with LESS.
#pragma once

#include "image/aov.h"
#include "image/image.h"
#include "scene/scene.h"

namespace shadelab::raster {

enum class Shading { Flat, Gouraud, Phong };
enum class Interpolation { Perspective, Screen };
enum class Evaluation { Incremental, Direct };
enum class PolygonMode { Native, Triangulate };

struct RasterOptions {
  Viewport viewport;
  Shading shading = Shading::Gouraud;
  Interpolation interpolation = Interpolation::Perspective;
  Evaluation evaluation = Evaluation::Incremental;
  PolygonMode polygons = PolygonMode::Native;
  int spp = 1;
  int subpixelBits = 8;
  int threads = 0;
  AovRequest aovs;
  bool progress = true;
};

RenderOutput render(const Scene& scene, const RasterOptions& options);

}  // namespace shadelab::raster
