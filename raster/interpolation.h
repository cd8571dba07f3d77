// Attribute interpolation across a primitive: perspective-correct or screen-affine, evaluated
// directly (plane equations in double at every sample) or incrementally (float DDA along the
// left edge and along each span, as fixed-function hardware of the 1990s accumulated).
//
// Every primitive carries a vector of "quantities" that are exactly linear in window space:
//   q[0] = z_w                 depth, always screen-linear (GL 2.1 §3.5.1)
//   q[1] = 1/w_c               Perspective; the constant 1 for Screen
//   q[2 + i] = a_i / w_c       Perspective (GL 2.1 eq. 3.8: interpolate a/w and 1/w, divide);
//              a_i             Screen (affine in window space; wrong under perspective, which
//                              is the point of offering it)
// so the attribute at a sample is q[2 + i] / q[1]. A triangle's quantities are planes
// f(x, y) = f0 + dfdx (x - x0) + dfdy (y - y0) through its three snapped vertices.
//
// Incremental evaluation starts each primitive at its first sample row inside the viewport
// with a direct (double) value rounded to float, then per row adds ddy + (column change) * ddx
// and per sample adds ddx, all in float: the error grows with the distance walked. Its start
// row depends only on the primitive, never on the band or thread that draws it.
#pragma once

#include "raster/scanline.h"
#include "raster/setup.h"

namespace shadelab::raster {

inline constexpr int kMaxQuantities = kMaxAttributes + 2;

inline int quantityCount(int attributeCount) {
  return attributeCount + 2;
}

inline void vertexQuantities(const RasterVertex& v, int attributeCount, bool perspective, double* q) {
  q[0] = v.z;
  const double s = perspective ? v.invW : 1.0;
  q[1] = s;
  for (int i = 0; i < attributeCount; ++i) q[2 + i] = v.attr[i] * s;
}

// The attributes from interpolated quantities (the perspective divide of eq. 3.8).
template <typename Q>
inline void attributesFromQuantities(const Q* q, int attributeCount, bool perspective, double* attr) {
  if (perspective) {
    const double w = 1.0 / double(q[1]);
    for (int i = 0; i < attributeCount; ++i) attr[i] = double(q[2 + i]) * w;
  } else {
    for (int i = 0; i < attributeCount; ++i) attr[i] = double(q[2 + i]);
  }
}

// The plane equations of a triangle's quantities, in window pixels.
struct PlaneEquations {
  int n = 0;
  double x0 = 0, y0 = 0;
  double f0[kMaxQuantities], dfdx[kMaxQuantities], dfdy[kMaxQuantities];

  // False for a degenerate (zero-area) triangle.
  bool build(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c, int attributeCount,
             bool perspective) {
    n = quantityCount(attributeCount);
    const double x1 = b.x - a.x, y1 = b.y - a.y, x2 = c.x - a.x, y2 = c.y - a.y;
    const double area = x1 * y2 - x2 * y1;
    if (!(area != 0.0)) return false;
    const double inv = 1.0 / area;
    double qa[kMaxQuantities], qb[kMaxQuantities], qc[kMaxQuantities];
    vertexQuantities(a, attributeCount, perspective, qa);
    vertexQuantities(b, attributeCount, perspective, qb);
    vertexQuantities(c, attributeCount, perspective, qc);
    x0 = a.x;
    y0 = a.y;
    for (int j = 0; j < n; ++j) {
      const double d1 = qb[j] - qa[j], d2 = qc[j] - qa[j];
      f0[j] = qa[j];
      dfdx[j] = (d1 * y2 - d2 * y1) * inv;
      dfdy[j] = (d2 * x1 - d1 * x2) * inv;
    }
    return true;
  }
  void at(double x, double y, double* q) const {
    const double dx = x - x0, dy = y - y0;
    for (int j = 0; j < n; ++j) q[j] = f0[j] + dfdx[j] * dx + dfdy[j] * dy;
  }
};

// Float DDA over a triangle's planes: one accumulator at the left end of the current span.
struct IncrementalPlanes {
  int n = 0;
  float ddx[kMaxQuantities], ddy[kMaxQuantities], row[kMaxQuantities];
  int column = 0;
  bool started = false;

  void init(const PlaneEquations& p, const SampleGrid& grid) {
    n = p.n;
    const double step = 1.0 / grid.k;  // one sample to the next
    for (int j = 0; j < n; ++j) {
      ddx[j] = float(p.dfdx[j] * step);
      ddy[j] = float(p.dfdy[j] * step);
    }
    started = false;
  }
  // Moves the accumulator to (newColumn, sampleRow): directly for the first row, then by one
  // row step plus the column change along the edge.
  void advance(const PlaneEquations& p, const SampleGrid& grid, int newColumn, int sampleRow) {
    if (!started) {
      double q[kMaxQuantities];
      p.at(grid.sampleCentre(newColumn), grid.sampleCentre(sampleRow), q);
      for (int j = 0; j < n; ++j) row[j] = float(q[j]);
      started = true;
    } else {
      const float dc = float(newColumn - column);
      for (int j = 0; j < n; ++j) row[j] += ddy[j] + dc * ddx[j];
    }
    column = newColumn;
  }
};

}  // namespace shadelab::raster
