// The rasterizer's explanation of one sample point: which primitive render() draws there, its
// vertices in window space, the barycentrics, the interpolated quantities and the colour the
// framebuffer receives. `shadelab inspect --method flat|gouraud|phong --pixel` prints it.
//
// On the render's sample grid (a sample centre: the pixel centre for spp 1) the probe is a sink
// of render()'s own traversal (scene_traversal.h, sink.h): the same vertex stage with its
// vertex cache, the same set-up (clipping, snapping, facing, culling, colour choice), the same
// span walk, fill rule and evaluation (--eval incremental: the float DDA from the primitive's
// first row along the same spans; direct: the planes in double; native polygons along the same
// edges), scanning only the band of the point's row. It records every fragment generated at
// the sample in drawing order; the one that wins is the first with the smallest float depth
// (LESS against a buffer cleared to +infinity, framebuffer.h), as render() decides, and its
// colour is the float the framebuffer stores, so for spp 1 it equals the rendered pixel bit
// for bit.
//
// A point off the grid (a fractional position) is never drawn by render(); the probe tells
// what would be drawn there: each set-up primitive, in submission order, is asked whether it
// covers the point by the same edge tests evaluated at the point (the point quantised to
// 2^-kProbeScaleBits of a fixed-point unit, every comparison exact in 128 bits: coversPoint),
// and the quantities are evaluated directly in double there, whatever --eval says.
//
// Barycentrics are given for the covering triangle (a fan triangle, or a native polygon that
// has three vertices): screen-space from the snapped window positions, perspective-correct
// from those and 1/w (GL 2.1 eq. 3.8). A native polygon with more vertices is interpolated
// along its left and right edges instead (polygon.h); the probe gives those edges and the
// parameters along them and along the span.
//
// What this does not do: resolve several samples of a pixel (spp > 1 gives the one sample at
// the point), or explain the lighting terms of a vertex (the tracer's inspectPixel does that for
// the ground truth).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/rasterizer.h"
#include "raster/scanline.h"

namespace shadelab::raster {

// The probe point is quantised to 2^-kProbeScaleBits of a fixed-point unit (scanline.h).
inline constexpr int kProbeScaleBits = 20;

// One vertex of the covering triangle (or native polygon), after clipping and snapping.
struct ProbeVertex {
  int meshVertex = -1;     // the mesh's vertex index; -1 when the clipper made the vertex
  bool provoking = false;  // flat shading: the vertex whose colour the primitive takes
  double x = 0, y = 0;     // snapped window position, pixels (y up, GL rows)
  double z = 0;            // window depth z_w = (z_ndc + 1) / 2
  double invW = 1;         // 1 / w_clip
  // Lit (or unlit) colours: Gouraud the carried attributes; flat the colours of the mesh vertex
  // (hasColors false for a clipper-made vertex under flat shading).
  bool hasColors = false;
  glm::dvec3 colorFront{0.0}, colorBack{0.0};
  // Phong: the attributes carried to the fragments.
  glm::dvec3 pEye{0.0}, nEye{0.0}, vertexColor{0.0};
};

// One fragment generated at the point, in drawing order.
struct ProbeFragment {
  std::uint32_t primid = 0;  // global triangle index (a native polygon: its first triangle)
  int mesh = -1;
  std::size_t primitive = 0;  // triangle (or native polygon) index within the mesh
  int fanTriangle = 0;        // which fan triangle of the clipped polygon (0 for native)
  float depth = 0;            // the float z_w the depth test compares
  bool frontFacing = true;
  bool passes = false;  // passed LESS against what was drawn before it
};

struct PixelProbe {
  glm::dvec2 window{0.0};  // the point, window pixels (y up)
  bool onSampleGrid = false;
  int sampleColumn = -1, sampleRow = -1;  // its sample when on the grid (GL rows)
  glm::dvec3 background{0.0};
  std::vector<ProbeFragment> fragments;  // every fragment at the point, in drawing order
  int culledCovering = 0;  // back faces (single-sided material) whose snapped area holds the point

  bool covered = false;  // false: the background stays
  // The winner (covered only):
  ProbeFragment winner;
  std::string meshName;
  int nodeIndex = -1, meshIndex = -1, primitiveIndex = -1;  // the glTF node, mesh and primitive
  bool native = false;  // a native polygon (PolygonMode::Native on a polygon mesh)
  bool clipped = false;
  bool backFaceColors = false;        // two-sided lighting took the back colours
  std::vector<ProbeVertex> vertices;  // of the covering triangle, or the whole native polygon
  bool hasBarycentrics = false;
  glm::dvec3 screenBarycentric{0.0}, perspectiveBarycentric{0.0};  // of vertices[0..2]
  // Native polygons: the edges (vertex indices into `vertices`) bounding the span, and the
  // parameters along them and along the span (direct evaluation).
  int leftEdge[2] = {-1, -1}, rightEdge[2] = {-1, -1};
  double leftT = 0, rightT = 0, spanT = 0;
  std::string evaluation;  // how the quantities were evaluated, for the printout
  double depth = 0;        // interpolated z_w (before rounding to float)
  double invW = 0;         // interpolated 1/w (perspective; 1 for screen interpolation)
  // The interpolated attributes: Gouraud the colour, Phong the inputs of the model.
  glm::dvec3 interpolatedColor{0.0};
  glm::dvec3 pEye{0.0}, nEye{0.0}, nEyeNormalized{0.0}, vertexColor{0.0};
  bool hasFog = false;
  double fogCoordinate = 0;
  // What the framebuffer stores for the sample (float, as Framebuffer::write rounds it).
  glm::vec3 color{0.0f};
};

// The sample point `window` (pixels, y up; a pixel centre is (i + 0.5, j + 0.5)) for `scene`
// rendered with `options`. Throws InputError for options render() refuses, and for a point
// outside the viewport.
PixelProbe probeSample(const Scene& scene, const RasterOptions& options, const glm::dvec2& window);

// Whether the counter-clockwise polygon v (fixed point, as SpanWalker takes it) covers the
// point (px, py), given in fixed-point units times 2^scaleBits, by the span walker's rules:
// the edges whose closed y-range holds the point, left edges inclusive, right edges
// exclusive, horizontal top edges excluding their row. For a sample centre (scaleBits 0,
// px = (2c + 1) U, py = (2r + 1) U) it agrees with SpanWalker::span. leftEdge/rightEdge
// (optional) receive the bounding edges as SpanWalker::span gives them.
bool coversPoint(const FixedPoint* v, int n, Int128 px, Int128 py, int scaleBits, int* leftEdge = nullptr,
                 int* rightEdge = nullptr);

}  // namespace shadelab::raster
