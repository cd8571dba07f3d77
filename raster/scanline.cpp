#include "raster/scanline.h"

#include <algorithm>
#include <cmath>

#include "src/core/util/check.h"

namespace shadelab::raster {

std::int64_t SampleGrid::snapOutOfRange(double scaled) const {
  return std::int64_t(std::llround(scaled)) * 2 * std::int64_t(k);
}

SpanWalker::SpanWalker(const SampleGrid& grid, const FixedPoint* v, int n) : grid_(grid) {
  // The sample centres reach (2 rows + 1) U and (2 columns + 1) U.
  const std::int64_t u = grid.halfSampleUnits();
  small_ =
      isSmall((2 * std::int64_t(grid.rows()) + 1) * u) && isSmall((2 * std::int64_t(grid.columns()) + 1) * u);
  for (int i = 0; i < n; ++i) small_ = small_ && isSmall(v[i].x) && isSmall(v[i].y);
  std::int64_t yMin = v[0].y, yMax = v[0].y;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const FixedPoint& a = v[i];
    const FixedPoint& b = v[j];
    yMin = std::min(yMin, a.y);
    yMax = std::max(yMax, a.y);
    const Edge e{a.x, a.y, b.x, b.y, std::min(a.y, b.y), std::max(a.y, b.y), i, j};
    if (b.y < a.y)
      left_.push_back(e);  // going down: the interior is to its right
    else if (b.y > a.y)
      right_.push_back(e);  // going up: the interior is to its left
    else if ((b.x < a.x) == (grid_.ownership == EdgeOwnership::LeftBottom) && b.x != a.x)
      excludedRowY_.push_back(a.y);  // LeftBottom: a top edge (interior below) is excluded
    // The other horizontal edges own their row (no constraint); b == a is a repeated vertex.
  }
  // The vertices sorted by y, as the edges' lower ends: each side is walked bottom to top.
  auto byLow = [](const Edge& p, const Edge& q) {
    return p.yLow < q.yLow || (p.yLow == q.yLow && p.yHigh < q.yHigh);
  };
  std::sort(left_.begin(), left_.end(), byLow);
  std::sort(right_.begin(), right_.end(), byLow);

  sampleRowRange(grid_, yMin, yMax, &firstRow_, &lastRow_);
}

namespace {
// The sample indices c with lo <= (2c + 1) U <= hi, clamped to [0, count). (Snapped values are
// far inside 64 bits: the clipper's guard band bounds them.)
void sampleRange(const SampleGrid& grid, std::int64_t lo, std::int64_t hi, int count, int* first, int* last) {
  const std::int64_t u = grid.halfSampleUnits();
  const std::int64_t f = ceilDiv64(ceilDiv64(lo, u) - 1, 2);
  const std::int64_t l = floorDiv64(floorDiv64(hi, u) - 1, 2);
  *first = int(std::clamp<std::int64_t>(f, 0, count));
  *last = int(std::clamp<std::int64_t>(l, -1, count - 1));
}
}  // namespace

void sampleRowRange(const SampleGrid& grid, std::int64_t yMin, std::int64_t yMax, int* first, int* last) {
  sampleRange(grid, yMin, yMax, grid.rows(), first, last);
}

void sampleColumnRange(const SampleGrid& grid, std::int64_t xMin, std::int64_t xMax, int* first, int* last) {
  sampleRange(grid, xMin, xMax, grid.columns(), first, last);
}

// Left edge (dy < 0, inclusive under LeftBottom): the sample X = (2c + 1) U is inside when
// E = dx (Y - ya) - dy (X - xa) >= 0, i.e. D X >= D xa - dx (Y - ya) with D = -dy > 0.
// The same arithmetic in int64 when every value is small (small_), else in Int128.
std::int64_t SpanWalker::leftBound(const Edge& e, std::int64_t ys) const {
  const bool owns = grid_.ownership == EdgeOwnership::LeftBottom;
  if (small_) {
    const std::int64_t u = grid_.halfSampleUnits();
    const std::int64_t d = e.ya - e.yb;
    const std::int64_t m = d * e.xa - (e.xb - e.xa) * (ys - e.ya);
    const std::int64_t q = owns ? ceilDiv64(m, d * u) : floorDiv64(m, d * u) + 1;
    const std::int64_t c = ceilDiv64(q - 1, 2);
    return std::clamp<std::int64_t>(c, 0, grid_.columns());
  }
  const Int128 u = grid_.halfSampleUnits();
  const Int128 d = Int128(e.ya) - Int128(e.yb);
  const Int128 m = d * Int128(e.xa) - Int128(e.xb - e.xa) * Int128(ys - e.ya);
  // The smallest 2c + 1 allowed: >= m / (d u) when the left edge owns its samples, > otherwise.
  const Int128 q = owns ? ceilDiv(m, d * u) : floorDiv(m, d * u) + 1;
  const Int128 c = ceilDiv(q - 1, 2);
  return std::int64_t(std::clamp<Int128>(c, 0, grid_.columns()));
}

// Right edge (dy > 0, exclusive under LeftBottom): inside when E > 0, i.e. dy X < dy xa + dx (Y - ya).
std::int64_t SpanWalker::rightBound(const Edge& e, std::int64_t ys) const {
  const bool owns = grid_.ownership != EdgeOwnership::LeftBottom;
  if (small_) {
    const std::int64_t u = grid_.halfSampleUnits();
    const std::int64_t dy = e.yb - e.ya;
    const std::int64_t m = dy * e.xa + (e.xb - e.xa) * (ys - e.ya);
    const std::int64_t limit = owns ? floorDiv64(m, dy * u) : ceilDiv64(m, dy * u) - 1;
    const std::int64_t end = floorDiv64(limit - 1, 2) + 1;
    return std::clamp<std::int64_t>(end, 0, grid_.columns());
  }
  const Int128 u = grid_.halfSampleUnits();
  const Int128 dy = Int128(e.yb) - Int128(e.ya);
  const Int128 m = dy * Int128(e.xa) + Int128(e.xb - e.xa) * Int128(ys - e.ya);
  // 2c + 1 must be < m / (dy u) when the right edge does not own its samples, <= otherwise.
  const Int128 limit = owns ? floorDiv(m, dy * u) : ceilDiv(m, dy * u) - 1;
  const Int128 end = floorDiv(limit - 1, 2) + 1;
  return std::int64_t(std::clamp<Int128>(end, 0, grid_.columns()));
}

Span SpanWalker::span(int row, int* leftEdge, int* rightEdge) {
  const std::int64_t ys = (2 * std::int64_t(row) + 1) * grid_.halfSampleUnits();
  for (std::size_t i = 0; i < excludedRowY_.size(); ++i)
    if (excludedRowY_[i] == ys) return {};
  while (leftNext_ < left_.size() && left_[leftNext_].yHigh < ys) ++leftNext_;
  while (rightNext_ < right_.size() && right_[rightNext_].yHigh < ys) ++rightNext_;

  std::int64_t begin = 0, end = grid_.columns();
  bool anyLeft = false, anyRight = false;
  for (std::size_t j = leftNext_; j < left_.size() && left_[j].yLow <= ys; ++j) {
    const Edge& e = left_[j];
    if (e.yHigh < ys) continue;
    begin = std::max(begin, leftBound(e, ys));
    if (leftEdge && (!anyLeft || ys < e.yHigh)) leftEdge[0] = e.a, leftEdge[1] = e.b;
    anyLeft = true;
  }
  for (std::size_t j = rightNext_; j < right_.size() && right_[j].yLow <= ys; ++j) {
    const Edge& e = right_[j];
    if (e.yHigh < ys) continue;
    end = std::min(end, rightBound(e, ys));
    if (rightEdge && (!anyRight || ys < e.yHigh)) rightEdge[0] = e.a, rightEdge[1] = e.b;
    anyRight = true;
  }
  if (!anyLeft || !anyRight) return {};
  return {int(begin), int(end)};
}

ConservativeSpans::ConservativeSpans(const SampleGrid& grid, const glm::dvec2* v, int n, double radius)
    : grid_(grid), radius_(radius) {
  xMin_ = xMax_ = v[0].x;
  yMin_ = yMax_ = v[0].y;
  for (int i = 0; i < n; ++i) {
    xMin_ = std::min(xMin_, v[i].x);
    xMax_ = std::max(xMax_, v[i].x);
    yMin_ = std::min(yMin_, v[i].y);
    yMax_ = std::max(yMax_, v[i].y);
  }
  manyEdges_ = n > 16;
  if (!manyEdges_)
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 d = v[(i + 1) % n] - v[i];
      const double length = std::sqrt(d.x * d.x + d.y * d.y);
      if (!(length > 0.0)) continue;  // a repeated vertex bounds nothing
      edges_[edgeCount_++] = {v[i], d, radius * length, d.y != 0.0 ? 1.0 / d.y : 0.0};
    }
  // Rows whose centres (r + 0.5) / k lie in [yMin - radius, yMax + radius] (with a margin of
  // 1e-6 sample against the rounding of these doubles, whose errors are ~1e-13 of a pixel).
  const double k = grid.k;
  const double lo = std::ceil((yMin_ - radius) * k - 0.5 - 1e-6),
               hi = std::floor((yMax_ + radius) * k - 0.5 + 1e-6);
  firstRow_ = int(std::clamp(lo, 0.0, double(grid.rows())));
  lastRow_ = int(std::clamp(hi, -1.0, double(grid.rows() - 1)));
  if (!(yMax_ + radius >= 0.0) || !(yMin_ - radius <= grid.height)) lastRow_ = firstRow_ - 1;
}

Span ConservativeSpans::span(int row) const {
  const double y = grid_.sampleCentre(row);
  double lo = xMin_ - radius_, hi = xMax_ + radius_;
  for (int i = 0; i < edgeCount_ && lo <= hi; ++i) {
    // Inside (counter-clockwise: interior to the left of a -> a + d), moved out by the radius:
    // cross(d, p - a) >= -radius |d|, i.e. -d.y (x - a.x) >= -outset - d.x (y - a.y).
    const Edge& e = edges_[i];
    const double rhs = -e.outset - e.d.x * (y - e.a.y);
    if (e.d.y > 0.0)
      hi = std::min(hi, e.a.x - rhs * e.invDy);
    else if (e.d.y < 0.0)
      lo = std::max(lo, e.a.x - rhs * e.invDy);
    else if (!(0.0 >= rhs))
      return {};  // a horizontal edge more than the radius beyond this row
  }
  if (!(lo <= hi)) return {};
  const double k = grid_.k;
  const double first = std::ceil(lo * k - 0.5 - 1e-6), last = std::floor(hi * k - 0.5 + 1e-6);
  const int begin = int(std::clamp(first, 0.0, double(grid_.columns())));
  const int end = int(std::clamp(last + 1.0, 0.0, double(grid_.columns())));
  return {begin, end};
}

std::vector<int> coverageCounts(const std::vector<std::vector<glm::dvec2>>& windowPolygons, int width,
                                int height, int subpixelBits, int spp, EdgeOwnership ownership) {
  SampleGrid grid;
  grid.width = width;
  grid.height = height;
  grid.k = int(std::lround(std::sqrt(double(spp))));
  SHADELAB_CHECK_EQ(grid.k * grid.k, spp);
  grid.subpixelBits = subpixelBits;
  grid.ownership = ownership;
  std::vector<int> counts(std::size_t(grid.columns()) * std::size_t(grid.rows()), 0);
  std::vector<FixedPoint> v;
  for (const std::vector<glm::dvec2>& polygon : windowPolygons) {
    v.clear();
    for (const glm::dvec2& p : polygon) v.push_back({grid.snap(p.x), grid.snap(p.y)});
    const Int128 area = twiceSignedArea(v.data(), int(v.size()));
    if (area == 0) continue;
    if (area < 0) std::reverse(v.begin(), v.end());
    SpanWalker walker(grid, v.data(), int(v.size()));
    for (int r = walker.firstRow(); r <= walker.lastRow(); ++r) {
      const Span s = walker.span(r);
      for (int c = s.begin; c < s.end; ++c)
        ++counts[std::size_t(r) * std::size_t(grid.columns()) + std::size_t(c)];
    }
  }
  return counts;
}

}  // namespace shadelab::raster
