// The conformance envelope of a scene, per pixel: every colour a conforming OpenGL 2.1
// implementation may write there for this scene and method, as a short list of colour ranges
// (a pixel is admitted when its colour lies in one of them, all three channels at once), built
// in one conservative traversal of the scene (scene_traversal.h) with the envelope sink.
//
// The argument, freedom by freedom (verify's src/analysis/verify/envelope.h prints the table):
//
//  * Vertex positions. GL 2.1 §3.5.1 rasterizes window coordinates of finite precision
//    (SUBPIXEL_BITS >= 4, §6.2), and a float32 vertex pipeline computes them with rounding
//    error (§2.1.1; src/core/camera/float_pipeline.h bounds it per vertex). So each vertex may sit
//    anywhere within r_v of its exact window position: r_v = the snapping radius (sqrt(2) 2^-5
//    pixel for 4 bits) + its float32 bound (EnvelopeFreedoms::floatPipeline), + sqrt(2) 2^-17
//    for the traversal's own 16-bit snapping. A primitive's radius r is its vertices' largest.
//  * Coverage. If every vertex of a triangle T moves by at most r, the moved triangle T' covers a
//    sample p only if p lies within r of T, and surely covers it if the disc of radius r about p
//    lies inside T (a line separating p from T' would separate the disc's far point from T).
//    So the candidates at p are the primitives within r of it (the traversal's conservative
//    coverage, decided exactly by the sink), and a candidate is certain when p is farther than r
//    inside every edge. Near a shared edge neither owner is certain, but GL's rule that exactly
//    one of two polygons sharing an edge produces its fragments (§3.5.1) makes the pair certain
//    together: candidates linked across their shared edges (the same two snapped endpoints, in
//    opposite directions, both drawn) form a component, and a component none of whose members
//    lies within r of an unshared edge (a silhouette, a clipped or T-junction edge, the edge of
//    a primitive thin enough to turn over) surely covers p. The background is a candidate only
//    where no component surely covers.
//  * Values. The moved triangle's value at p is the original's at some point q of T within r
//    of p: p = sum l'_i (v_i + d_i) gives q = sum l'_i v_i = p - sum l'_i d_i, |q - p| <= r, and
//    the moved triangle's barycentrics l' are the original's at q, for screen-linear data and
//    for perspective-correct ones alike (numerator a/w and denominator 1/w use the same l',
//    eq. 3.8). So a datum ranges over its values on T within r of p: for f = N / D with N and D
//    linear, f(q) - f(p) = grad f(p) . (q - p) D(p) / D(q), i.e. at most |grad f(p)| r D(p) /
//    (D(p) - |grad D| r), intersected with the hull of its vertex values (which holds every
//    value a perspective-correct interpolation takes inside T). Fog's factor is monotone in the
//    fog coordinate, and the fogged colour is bilinear in factor and colour: its range is the
//    hull of the four corners. Phong lights per fragment: its colour is evaluated at p and at
//    the four points r away along the axes, and widened by the linear and quadratic terms those
//    values give.
//  * Clipping. An implementation may clip against the view volume's sides too (§2.12; shadelab
//    clips only near and far and keeps a guard band): the new vertices lie on the primitive's
//    edges and are snapped like any other, so the clipped polygon's vertices are within r of
//    points of T, and the coverage and value arguments above hold for it unchanged.
//  * Depth. The window depth of each candidate ranges likewise (linear in window space,
//    eq. 3.9), widened by two steps of a 24-bit depth buffer and the float32 bound. A candidate
//    is hidden only when a component that surely covers p is surely nearer (its farthest depth
//    below the candidate's nearest); every other candidate may win the LESS test.
//  * Polygons of more than three edges may take any convex combination of their vertex values
//    (§3.5.1): a native polygon's candidates range over the hull of its vertices' values (and
//    depths). Phong on such polygons (not a GL 2.1 model) takes the hull of the model at its
//    vertices and centroid.
//  * Primitives that moving their vertices by r may turn over (twice their area at most r times
//    their perimeter + 4 r^2) are kept whatever their facing: a single-sided one may be drawn
//    with its front colours, a double-sided one with either; they never cover surely.
//  * Affine interpolation (EnvelopeFreedoms::allowAffine, GL_FASTEST of §5.6): each candidate
//    also ranges over its screen-linear values.
//  * Colours that depend on eye-space positions (positional and spot lights, the local viewer,
//    fog) are widened by what the float32 error of the vertex and light positions can change
//    them (EnvelopeFreedoms::floatPipeline; measured by evaluating the vertex model at positions
//    moved by that error).
// With spp > 1 a pixel is the mean of its k x k samples (the rasterizer's pattern): each
// sample's candidates are merged into one range per channel and the pixel's range is their mean.
//
// Not admitted: depth buffers of fewer than 24 bits, dithering, blending, multisample filters
// other than the box over spp samples, and anything GL does not have. Quantisation to the
// framebuffer (§2.14.9) and the arithmetic of lighting are verify's +-1 step
// (src/analysis/verify/envelope.h), not this.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/rasterizer.h"
#include "src/core/util/large_allocator.h"

namespace shadelab::raster {

struct EnvelopeFreedoms {
  double snappingRadius = 0;  // pixels: how far snapping may move a vertex
  bool floatPipeline = true;  // add each vertex's float32 pipeline bound to its radius
  bool allowAffine = false;   // also admit screen-space interpolation (GL_FASTEST)
  int depthBits = 24;         // depth within two steps of a buffer this deep may tie
};

// One admitted colour range: lo <= colour <= hi on each of R, G, B, in units of 1/65535
// (rounded to nearest: within 0.002 of an 8-bit step).
struct ColorRange {
  std::uint16_t lo[3], hi[3];
};
inline constexpr double kColorRangeUnit = 1.0 / 65535.0;

struct SampleEnvelope {
  int width = 0, height = 0;
  long ambiguousPixels = 0;     // pixels admitting more than one range
  double maxRadiusPx = 0;       // the largest vertex radius used
  double maxFloatWindowPx = 0;  // the float32 pipeline's part of it
  double colorSlack = 0;        // the widening of every colour for eye-position error
  long candidates = 0;          // candidate records kept

  // Pixel (x, y) (file rows, top first) admits the ranges [begin, end).
  const ColorRange* begin(int x, int y) const { return rowData(y) + first_[index(x, y)]; }
  const ColorRange* end(int x, int y) const { return rowData(y) + first_[index(x, y) + 1]; }
  std::size_t count(int x, int y) const { return std::size_t(end(x, y) - begin(x, y)); }

  // Storage, filled by buildSampleEnvelope: each row's ranges in its slice of one arena (room
  // for rowCapacity ranges, huge pages where offered), or, past that, in its own vector.
  void allocate(int w, int h, std::size_t rowCapacity);
  ColorRange* rowSlice(int y) const { return arena_.data() + std::size_t(y) * rowCapacity_; }
  std::size_t rowCapacity() const { return rowCapacity_; }
  std::vector<ColorRange>& spill(int y) { return spill_[std::size_t(y)]; }
  std::uint32_t* rowFirst(int y) const { return first_.data() + index(0, y); }

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * (std::size_t(width) + 1) + std::size_t(x); }
  const ColorRange* rowData(int y) const {
    const std::vector<ColorRange>& s = spill_[std::size_t(y)];
    return s.empty() ? rowSlice(y) : s.data();
  }
  LargeBlock<std::uint32_t> first_;  // (width + 1) per row, offsets into the row's ranges
  LargeBlock<ColorRange> arena_;
  std::size_t rowCapacity_ = 0;
  std::vector<std::vector<ColorRange>> spill_;
};

// `options`: the viewport, spp, shading (flat, Gouraud, Phong), threads and progress of the
// images judged; the rest (subpixel bits, evaluation, interpolation, polygon mode, variant
// switches) is the envelope's own.
SampleEnvelope buildSampleEnvelope(const Scene& scene, const RasterOptions& options,
                                   const EnvelopeFreedoms& freedoms);

}  // namespace shadelab::raster
