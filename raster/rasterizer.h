// The scanline rasterizer: flat, Gouraud and Phong shading as an OpenGL 2.1 implementation
// draws them, for comparison against the tracer's ground truth.
//
// The pieces, by file: vertex_stage.h (transform, per-vertex lighting and fog), clipper.h
// (homogeneous clipping), setup.h (snapping, facing, culling, colour choice), scanline.h (fixed
// point, fill rule, spans), interpolation.h (perspective vs screen, incremental vs direct),
// triangle.h and polygon.h (scan conversion of triangles and native polygons), shading.h
// (fragment colour), framebuffer.h (samples, depth, resolve, AOVs).
//
// Pipeline: per-vertex lighting in eye space with the shared model (flat, Gouraud), clipping in
// homogeneous coordinates, window mapping, facing from the signed area, culling, scanline scan
// conversion with B subpixel bits and llvmpipe's top-left fill rule (scanline.h), perspective-correct or
// screen-space interpolation, evaluated incrementally or directly, float depth buffer with LESS, spp samples
// per pixel (samplePattern) shaded per sample and box-filtered. Bit-identical output for any thread count
// (rasterizer.cpp says how).
//
// Memory: colour (3 floats) and depth (1 float) per sample, i.e. 16 spp W H bytes, plus 4 per
// sample for primid and 4 per AOV channel when AOVs are requested.
//
// What this does not do: textures, lines and points, blending or alpha (opaque surfaces only),
// stencil, polygon offset, shadows.
#pragma once

#include <vector>

#include "raster/scanline.h"
#include "src/core/image/aov.h"
#include "src/core/image/image.h"
#include "src/core/scene/scene.h"

namespace shadelab::raster {

enum class Shading { Flat, Gouraud, Phong };
enum class Interpolation { Perspective, Screen };
enum class Evaluation { Incremental, Direct };
enum class PolygonMode { Native, Triangulate };
// What flat and Gouraud fragments interpolate for fog: GL 2.1 §3.10's fog coordinate c, whose
// factor each fragment computes (Coordinate, the default), or the factor f computed per
// vertex (Factor: a known shortcut, wrong wherever f is not linear in c). Phong ignores it.
enum class FogInterpolation { Coordinate, Factor };

struct RasterOptions {
  Viewport viewport;
  Shading shading = Shading::Gouraud;
  Interpolation interpolation = Interpolation::Perspective;
  Evaluation evaluation = Evaluation::Incremental;
  PolygonMode polygons = PolygonMode::Native;
  int spp = 1;
  int subpixelBits = 8;
  // Variant switches, for `verify` (src/analysis/verify): the owner of samples on shared edges
  // (scanline.h), the fog quantity interpolated, and an offset in pixels added to every window
  // position before snapping (the whole image moved by a sub-pixel amount, as a different
  // viewport rounding would).
  EdgeOwnership ownership = EdgeOwnership::LeftBottom;
  FogInterpolation fogInterpolation = FogInterpolation::Coordinate;
  glm::dvec2 windowOffset{0.0, 0.0};
  int threads = 0;  // 0: TBB's current limit (the caller may set it); > 0: that many
  // Empty: every row. Else one entry per pixel row, in file order (top first): the bands of
  // rows (8 pixel rows each) holding no 1 are not scanned and keep the background, so a caller
  // that needs only some rows (verify's diagnosis) pays for little elsewhere: only the
  // positions of the vertices there are computed (mapped to window space to find which
  // triangles touch a scanned band), not their lighting or their primitives' set-up.
  std::vector<char> onlyRows;
  AovRequest aovs;
  bool progress = true;
  // Test hook (fill rule through the whole pipeline): when set, receives the number of
  // fragments generated at each sample before the depth test, row-major over the
  // (k W) x (k H) sample grid in GL rows (raster/scanline.h). Resized by render().
  std::vector<int>* sampleHitCounts = nullptr;
};

// Throws InputError, naming the option and the fix, for options render() refuses (size, spp,
// subpixel bits, a sample count beyond the sample buffers' limit). render() calls it first.
void validateOptions(const RasterOptions& options);

RenderOutput render(const Scene& scene, const RasterOptions& options);

// The fixed-point sample grid render() uses for these options (size, spp, bits, edge owner).
SampleGrid sampleGridOf(const RasterOptions& options);

}  // namespace shadelab::raster
