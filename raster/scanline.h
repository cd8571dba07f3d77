// Scan conversion: the fixed-point sample grid, the fill rule and the per-scanline spans.
//
// Conventions, stated once here:
//  * The sample grid. With spp = k*k samples per pixel (camera.h samplePattern: a stratified
//    k x k grid, a fastest), the framebuffer is a (k W) x (k H) grid of samples; sample column c
//    belongs to pixel c / k and sits at x_w = (c + 0.5) / k, likewise rows (GL rows, from the
//    bottom). spp = 1 is the pixel centre (+0.5).
//  * Fixed point. A vertex is snapped to B subpixel bits (RasterOptions::subpixelBits), i.e. to
//    a multiple of 2^-B pixel, and stored in integer units of 2^-B / (2k) pixel, so that the
//    vertex is X = round(x_w 2^B) * 2k and sample column c is exactly (2c + 1) 2^B. Every
//    coverage decision is then an exact integer comparison (products in 128 bits).
//  * Fill rule: top-left in GL's framebuffer row order, as llvmpipe applies it. GL stores row
//    0 at the bottom of the window (y up) and llvmpipe rasterizes in that memory order, so its
//    "top" rows are GL's lowest: a sample exactly on an edge belongs to the primitive when the
//    edge is a left edge (interior to its right, +x; for counter-clockwise order an edge going
//    down, dy < 0) or a bottom edge in window coordinates (horizontal with the interior above
//    it, dx > 0). Right edges and top edges exclude their samples. (Seen in an image file, top
//    row first, that is a bottom-left rule; tests/oracle checks it against Mesa pixel for pixel
//    on edges through pixel centres.) Two primitives sharing an edge see it with opposite
//    directions, so exactly one of them owns its samples: no cracks, no double hits. A sample
//    exactly on a vertex follows the two edges that meet there.
//
// The span walker is an active edge table: the polygon's non-horizontal edges are split into
// left edges and right edges, each list sorted by its lower end (the vertices sorted by y), and
// walked upwards scanline by scanline; at each sample row every edge whose closed y-range holds
// the row bounds the span, so a row through a vertex uses both edges meeting there.
//
// What this does not do: non-convex polygons (a polygon is the intersection of its edges'
// half-planes; the snapped image of a convex polygon may be slightly non-convex, and then
// coverage is that intersection), anti-aliasing beyond the sample grid, line or point
// primitives.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab::raster {

__extension__ typedef __int128 Int128;

// floor(a / b) and ceil(a / b) for b > 0.
inline Int128 floorDiv(Int128 a, Int128 b) {
  Int128 q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}
inline Int128 ceilDiv(Int128 a, Int128 b) {
  Int128 q = a / b;
  if ((a % b != 0) && (a > 0)) ++q;
  return q;
}

// The same in 64 bits (b > 0), for values whose quotient cannot overflow.
inline std::int64_t floorDiv64(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}
inline std::int64_t ceilDiv64(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && (a > 0)) ++q;
  return q;
}

// Which primitive owns a sample exactly on a shared edge. GL 2.1 §3.5.1 requires only that
// exactly one of two polygons sharing the edge produces the fragment; LeftBottom is llvmpipe's
// top-left rule in GL rows (the header comment), the default. RightTop is its mirror (right
// and top edges own their samples), the other rule a conforming implementation may use: a
// variant for `verify`'s catalogue, never needed for GL's images.
enum class EdgeOwnership { LeftBottom, RightTop };

// The fixed-point sample grid of one render.
struct SampleGrid {
  int width = 0, height = 0;  // in pixels
  int k = 1;                  // samples per pixel along each axis (spp = k * k)
  int subpixelBits = 8;
  EdgeOwnership ownership = EdgeOwnership::LeftBottom;

  int columns() const { return width * k; }
  int rows() const { return height * k; }
  // 2^B: half the distance between two sample centres, in fixed-point units.
  std::int64_t halfSampleUnits() const { return std::int64_t(1) << subpixelBits; }
  std::int64_t unitsPerPixel() const { return 2 * std::int64_t(k) * halfSampleUnits(); }
  // A window coordinate (pixels) snapped to B bits, in fixed-point units: llround of x 2^B
  // (halves away from zero), times 2k. Inline, without libm: x 2^B is exact (a power of two),
  // and so is its fraction after truncation.
  std::int64_t snap(double windowCoordinate) const {
    const double scaled = windowCoordinate * double(halfSampleUnits());
    if (!(std::abs(scaled) < 0x1p62)) return snapOutOfRange(scaled);
    std::int64_t units = std::int64_t(scaled);
    const double fraction = scaled - double(units);
    if (fraction >= 0.5)
      ++units;
    else if (fraction <= -0.5)
      --units;
    return units * 2 * std::int64_t(k);
  }
  std::int64_t snapOutOfRange(double scaled) const;
  // Fixed-point units back to window pixels.
  double toWindow(std::int64_t units) const { return double(units) / double(unitsPerPixel()); }
  // The window coordinate of sample column (or row) c.
  double sampleCentre(int c) const { return (double(c) + 0.5) / double(k); }
  // The largest |window coordinate| the fixed-point path accepts; the clipper keeps every
  // vertex inside it (a guard band), so no product overflows.
  static constexpr double kMaxWindowCoordinate = double(1 << 24);
};

struct FixedPoint {
  std::int64_t x, y;
};

// Fixed-point values below this magnitude keep every product of the coverage arithmetic
// (areas, edge functions, span bounds) within 64 bits, so it runs in int64 instead of Int128
// with the same exact results. The snapped coordinates of anything on or near the screen are
// far below it (2^20 units for 1024 pixels at 8 bits); only the guard band's far corners are
// not.
inline constexpr std::int64_t kSmallFixed = std::int64_t(1) << 29;
inline bool isSmall(std::int64_t units) {
  return units > -kSmallFixed && units < kSmallFixed;
}

// Twice the signed area of a fixed-point polygon (> 0: counter-clockwise in y-up window space,
// a front face in GL's default CCW convention). `at(i)` gives vertex i's FixedPoint.
template <typename At>
Int128 twiceSignedAreaOf(int n, At at) {
  bool small = true;
  for (int i = 0; i < n; ++i) small = small && isSmall(at(i).x) && isSmall(at(i).y);
  if (small && n <= 8) {  // each product < 2^58, n of them < 2^61
    std::int64_t sum = 0;
    for (int i = 0; i < n; ++i) {
      const FixedPoint a = at(i), b = at(i + 1 == n ? 0 : i + 1);
      sum += a.x * b.y - b.x * a.y;
    }
    return sum;
  }
  Int128 sum = 0;
  for (int i = 0; i < n; ++i) {
    const FixedPoint a = at(i), b = at(i + 1 == n ? 0 : i + 1);
    sum += Int128(a.x) * Int128(b.y) - Int128(b.x) * Int128(a.y);
  }
  return sum;
}
inline Int128 twiceSignedArea(const FixedPoint* v, int n) {
  return twiceSignedAreaOf(n, [v](int i) { return v[i]; });
}

// The sample rows whose centres lie in [yMin, yMax] (fixed point), clamped to the grid; none
// when *first > *last.
void sampleRowRange(const SampleGrid& grid, std::int64_t yMin, std::int64_t yMax, int* first, int* last);
// The same for sample columns and [xMin, xMax]: a polygon whose x-range holds no sample column
// covers no sample (its samples lie inside its bounding box).
void sampleColumnRange(const SampleGrid& grid, std::int64_t xMin, std::int64_t xMax, int* first, int* last);

// [begin, end) sample columns covered on one sample row; empty when begin >= end.
struct Span {
  int begin = 0, end = 0;
  bool empty() const { return begin >= end; }
};

// The active edge table of one counter-clockwise convex polygon (see the header comment).
class SpanWalker {
 public:
  SpanWalker(const SampleGrid& grid, const FixedPoint* v, int n);

  // The sample rows the polygon's y-range touches, clamped to the grid; empty if first > last.
  int firstRow() const { return firstRow_; }
  int lastRow() const { return lastRow_; }

  // The covered columns of sample row `row`, clamped to [0, columns). Rows must be visited in
  // increasing order. leftEdge/rightEdge (optional) receive the vertex indices (a, b) of the
  // edge bounding the span on each side (the one whose half-open y-range [low, high) holds the
  // row, else the last one holding it), for native polygon interpolation.
  Span span(int row, int* leftEdge = nullptr, int* rightEdge = nullptr);

 private:
  struct Edge {
    std::int64_t xa, ya, xb, yb;  // in polygon order a -> b
    std::int64_t yLow, yHigh;
    int a, b;
  };
  // First column at or right of a left edge, one past the last column left of a right edge.
  std::int64_t leftBound(const Edge& e, std::int64_t ys) const;
  std::int64_t rightBound(const Edge& e, std::int64_t ys) const;

  // A vector with inline room for the common case (a triangle, a clipped one, a quad), so
  // building a walker per primitive does not allocate.
  template <typename T>
  class SmallList {
   public:
    void push_back(const T& v) {
      if (size_ < kInline)
        inline_[size_] = v;
      else {
        if (size_ == kInline) heap_.assign(inline_, inline_ + kInline);
        heap_.push_back(v);
      }
      ++size_;
    }
    std::size_t size() const { return size_; }
    T* begin() { return size_ <= kInline ? inline_ : heap_.data(); }
    T* end() { return begin() + size_; }
    const T& operator[](std::size_t i) const { return size_ <= kInline ? inline_[i] : heap_[i]; }

   private:
    static constexpr std::size_t kInline = 8;
    T inline_[kInline];
    std::vector<T> heap_;
    std::size_t size_ = 0;
  };

  SampleGrid grid_;
  bool small_ = false;  // every product of leftBound/rightBound fits in 64 bits (kSmallFixed)
  SmallList<Edge> left_, right_;
  SmallList<std::int64_t> excludedRowY_;  // horizontal edges that do not own their row
  std::size_t leftNext_ = 0, rightNext_ = 0;
  int firstRow_ = 0, lastRow_ = -1;
};

// Conservative coverage, for sinks that need every sample near a primitive (sink.h): the
// sample rows and, per row, the columns whose centres may lie within `radius` pixels of the
// convex polygon v (window pixels, y up, counter-clockwise; a zero-area polygon is fine). Each
// row's span is the intersection of the polygon's edges moved outward by `radius` (closed
// half-planes) with its bounding box grown by `radius`, with a margin of 1e-6 sample against
// rounding: a superset of the samples within `radius`, never a subset. Which of them
// really are within the radius is the sink's exact decision.
class ConservativeSpans {
 public:
  ConservativeSpans(const SampleGrid& grid, const glm::dvec2* v, int n, double radius);
  int firstRow() const { return firstRow_; }
  int lastRow() const { return lastRow_; }
  Span span(int row) const;

 private:
  struct Edge {
    glm::dvec2 a, d;  // from a along d (the next vertex minus a)
    double outset;    // radius |d|
    double invDy;     // 1 / d.y (0 for a horizontal edge)
  };
  SampleGrid grid_;
  double radius_;
  double xMin_, xMax_, yMin_, yMax_;
  Edge edges_[16];
  int edgeCount_ = 0;
  bool manyEdges_ = false;  // more than 16 edges: the bounding box alone (still a superset)
  int firstRow_ = 0, lastRow_ = -1;
};

// Test hook for the fill rule: draws window-space triangles (either orientation; pixels) with
// additive counting and returns the number of times each sample was covered, row-major over
// the (k W) x (k H) sample grid, GL rows (row 0 at the bottom). Uses the renderer's snapping and
// span walker.
std::vector<int> coverageCounts(const std::vector<std::vector<glm::dvec2>>& windowPolygons, int width,
                                int height, int subpixelBits, int spp,
                                EdgeOwnership ownership = EdgeOwnership::LeftBottom);

}  // namespace shadelab::raster
