// The envelope (envelope.h): the scene's conservative traversal into envelope sinks, which keep
// every candidate of every sample (its depth and colour ranges, and the edges it lies near),
// then, once every primitive's edges are known, the resolve: components of candidates joined
// across shared edges, what surely covers each sample, what may win its depth test.
#include "raster/envelope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include "raster/scene_traversal.h"
#include "raster/shading.h"
#include "src/core/scene/float_precision.h"
#include "src/core/util/large_allocator.h"
#include "src/core/util/check.h"

namespace shadelab::raster {

namespace {

// The traversal snaps to 16 bits, so the envelope's own positions are within sqrt(2) 2^-17
// pixel of the exact ones.
constexpr int kEnvelopeSubpixelBits = 16;
const double kOwnSnapping = std::sqrt(2.0) * std::ldexp(1.0, -(kEnvelopeSubpixelBits + 1));
constexpr std::uint32_t kNoKey = ~std::uint32_t(0);
constexpr std::uint32_t kAmbiguousKey = kNoKey - 1;
constexpr int kMaxNearEdges = 3;
// An attribute range this narrow (0.05 of an 8-bit step) needs no exact width.
constexpr double kNegligible = 2e-4;
// More admitted ranges than this at one pixel are merged into their hull (a superset).
constexpr std::size_t kMaxRangesPerPixel = 8;

// A primitive's fan triangle, as resolve names it: its primid and fan index (a clipped
// triangle has at most 9 vertices, 7 fan triangles), with a bit to spare for Record's flag.
constexpr std::uint32_t kOpenBit = 1u << 3;
std::uint32_t keyOf(std::uint32_t primid, int fan) {
  SHADELAB_CHECK_LT(primid, (1u << 28) - 1);
  return (primid << 4) | std::uint32_t(fan & 7);
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64's finaliser over the running value.
  std::uint64_t z = h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The directed edge a -> b between two snapped vertices. Two primitives share an edge when one
// has a -> b and the other b -> a (GL's "common edge with identical endpoints", §3.5.1). A 64-bit
// hash stands for the pair; a collision (odds ~2^-64 per pair) could only join two unrelated
// candidates.
std::uint64_t edgeHash(const FixedPoint& a, const FixedPoint& b) {
  std::uint64_t h = 0x243f6a8885a308d3ull;
  h = mix(h, std::uint64_t(a.x));
  h = mix(h, std::uint64_t(a.y));
  h = mix(h, std::uint64_t(b.x));
  h = mix(h, std::uint64_t(b.y));
  return h;
}

// |(x, y)| (no hypot: its care for overflow costs, and these never overflow).
inline double length(double x, double y) {
  return std::sqrt(x * x + y * y);
}

// Colours in [0, 1] kept as 16-bit fixed point, rounded to nearest: 0.002 of an 8-bit step at
// most, which moves an 8-bit code only for a value within that of a half step (rounding outward
// instead would admit one more code there for every exact value on a half step, such as 0.5).
std::uint16_t lowUnit(double v) {
  return std::uint16_t(std::clamp(v, 0.0, 1.0) * 65535.0 + 0.5);
}
std::uint16_t highUnit(double v) {
  return lowUnit(v);
}

// One candidate at one sample: 32 bytes, since there is one for nearly every covered sample.
struct Record {
  float zLo = 0, zHi = 0;
  // keyOf(primid, fan), with kOpenBit set when the candidate is near an edge that cannot be
  // shared (a fragile primitive's, or more edges than kMaxNearEdges).
  std::uint32_t key = 0;
  std::int32_t next = -1;
  // The edges within r of the sample (most samples have none): an index into the band's
  // NearEdges, or -1.
  std::int32_t nearAt = -1;
  std::uint16_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  std::uint32_t primitive() const { return key & ~kOpenBit; }
  bool open() const { return (key & kOpenBit) != 0; }
};
static_assert(sizeof(Record) == 32);

// The hash of each near edge's reversed direction (what a neighbour sharing it has).
struct NearEdges {
  std::uint64_t twinQuery[kMaxNearEdges];
  int count = 0;
};

// One band's candidates: a slice of the envelope's arena, then, past it, its own vector.
struct BandRecords {
  Record* slice = nullptr;
  std::size_t capacity = 0, count = 0;
  std::vector<Record> overflow;
  std::vector<NearEdges> near;

  const Record& operator[](std::size_t i) const { return i < capacity ? slice[i] : overflow[i - capacity]; }
  std::int32_t push(const Record& r) {
    if (count < capacity)
      slice[count] = r;
    else
      overflow.push_back(r);
    return std::int32_t(count++);
  }
};

struct Range {
  double lo = 0, hi = 0;
  void widen(double d) { lo -= d, hi += d; }
  void clampTo(double a, double b) { lo = std::max(lo, a), hi = std::min(hi, b); }
};

// Per sample: its newest candidate (an index into its band's records, -1: none) and the
// nearest far depth of a candidate that surely covers it (candidates behind it are not kept).
struct SampleHead {
  std::int32_t head = -1;
  float surely = std::numeric_limits<float>::infinity();
};

// What every sink of one envelope shares.
struct Shared {
  const VertexStage* stage = nullptr;
  const FragmentShader* shader = nullptr;
  SampleGrid grid;
  bool allowAffine = false;
  double depthSlack = 0;
  double colorSlack = 0;
  double fogSlack = 0;  // the fog coordinate's float error (an eye distance)
  std::vector<BandRecords>* bandRecords = nullptr;
  std::vector<SampleHead, LargeAllocator<SampleHead>>* heads = nullptr;  // per sample (GL rows)
};

// The envelope sink: every candidate of its band's samples.
class EnvelopeSink {
 public:
  EnvelopeSink(const Shared& shared, int band)
      : s_(shared), band_(&(*shared.bandRecords)[std::size_t(band)]) {}

  bool beginTriangle(const Primitive& p, const TriangleScan& t) {
    n_ = 3;
    polygon_ = false;
    for (int i = 0; i < 3; ++i) vertex_[i] = t.v[i];
    planes_ = t.planes;
    fan_ = t.fan;
    hasScreen_ = false;
    if (planes_ && s_.allowAffine)
      hasScreen_ = screen_.build(*t.v[0], *t.v[1], *t.v[2], s_.stage->layout().count, false);
    prepare(p);
    return true;
  }
  void beginPolygon(const Primitive& p) {
    n_ = int(p.vertices.size());
    polygon_ = true;
    planes_ = nullptr;
    fan_ = 0;
    hasScreen_ = false;
    polygonVertices_.clear();
    for (const RasterVertex& v : p.vertices) polygonVertices_.push_back(&v);
    prepare(p);
  }

  // The exact decision for a sample the conservative traversal offers.
  void nearSample(const Primitive& p, int column, int row) {
    const glm::dvec2 at(s_.grid.sampleCentre(column), s_.grid.sampleCentre(row));
    const double r = p.dilation;
    bool inside = !degenerate_;
    double deepest = std::numeric_limits<double>::infinity();  // least inside distance
    double nearest = std::numeric_limits<double>::infinity();  // distance to the boundary
    Record rec;
    rec.key = keyOf(p.primid, fan_) | (p.fragile ? kOpenBit : 0u);
    NearEdges near;
    for (int i = 0; i < n_; ++i) {
      const Edge& e = edges_[std::size_t(i)];
      if (!(e.length > 0.0)) continue;
      const glm::dvec2 w = at - e.a;
      const double inward = (e.d.x * w.y - e.d.y * w.x) * e.invLength;
      if (inward < 0.0) inside = false;
      deepest = std::min(deepest, inward);
      if (inward > r) continue;  // farther than r from this edge's line
      // The distance to the edge segment.
      const double t = std::clamp((w.x * e.d.x + w.y * e.d.y) * e.invLength * e.invLength, 0.0, 1.0);
      const glm::dvec2 off = w - t * e.d;
      const double dist = std::sqrt(off.x * off.x + off.y * off.y);
      nearest = std::min(nearest, dist);
      if (dist <= r) {
        if (near.count < kMaxNearEdges)
          near.twinQuery[near.count++] = e.twinQuery;
        else
          rec.key |= kOpenBit;
      }
    }
    if (!inside && !(nearest <= r)) return;  // farther than r from the primitive
    const bool certain = inside && deepest > r && !p.fragile && !degenerate_;

    Range z;
    double q[kMaxQuantities];
    const bool evaluated = planes_ != nullptr;
    if (evaluated) {
      planes_->at(at.x, at.y, q);
      z = {q[0] - zWidth_, q[0] + zWidth_};
      z.clampTo(hullZ_.lo, hullZ_.hi);
    } else {
      z = hullZ_;
    }
    z.widen(s_.depthSlack);
    rec.zLo = float(z.lo);  // (depthSlack covers the rounding to float)
    rec.zHi = float(z.hi);

    const std::size_t sample = std::size_t(row) * std::size_t(s_.grid.columns()) + std::size_t(column);
    SampleHead& slot = (*s_.heads)[sample];
    float& surely = slot.surely;
    if (rec.zLo > surely) return;  // behind something that surely covers the sample
    if (certain) surely = std::min(surely, rec.zHi);
    if (near.count > 0) {
      rec.nearAt = std::int32_t(band_->near.size());
      band_->near.push_back(near);
    }

    for (int f = 0; f < faceCount_; ++f) {
      const int face = faces_[f];
      Range c[3];
      colorAt(p, face, at, evaluated ? q : nullptr, r, c);
      for (int k = 0; k < 3; ++k) {
        c[k].widen(s_.colorSlack);
        rec.lo[k] = lowUnit(c[k].lo);
        rec.hi[k] = highUnit(c[k].hi);
      }
      std::int32_t& head = slot.head;
      rec.next = head;
      head = band_->push(rec);
    }
  }

 private:
  struct Edge {
    glm::dvec2 a, d;
    double length = 0, invLength = 0;
    std::uint64_t twinQuery = 0;
  };

  const RasterVertex& vertexAt(int i) const {
    return polygon_ ? *polygonVertices_[std::size_t(i)] : *vertex_[i];
  }

  // Per triangle or polygon: its edges, hulls and faces.
  void prepare(const Primitive& p) {
    auto v = [&](int i) -> const RasterVertex& { return vertexAt(i); };
    edges_.resize(std::size_t(n_));
    double twiceArea = 0;
    for (int i = 0; i < n_; ++i) {
      const RasterVertex& a = v(i);
      const RasterVertex& b = v((i + 1) % n_);
      Edge& e = edges_[std::size_t(i)];
      e.a = {a.x, a.y};
      e.d = {b.x - a.x, b.y - a.y};
      e.length = std::sqrt(e.d.x * e.d.x + e.d.y * e.d.y);
      e.invLength = e.length > 0.0 ? 1.0 / e.length : 0.0;
      e.twinQuery = edgeHash(b.fixed, a.fixed);
      twiceArea += a.x * b.y - b.x * a.y;
    }
    degenerate_ = !(twiceArea > 0.0) || (!polygon_ && planes_ == nullptr);
    const AttributeLayout& l = s_.stage->layout();
    hullZ_ = {v(0).z, v(0).z};
    for (int i = 0; i < n_; ++i) hullZ_ = {std::min(hullZ_.lo, v(i).z), std::max(hullZ_.hi, v(i).z)};
    for (int a = 0; a < l.count; ++a) {
      hull_[a] = {v(0).attr[a], v(0).attr[a]};
      for (int i = 1; i < n_; ++i)
        hull_[a] = {std::min(hull_[a].lo, v(i).attr[a]), std::max(hull_[a].hi, v(i).attr[a])};
    }
    // What attributeRange needs of the triangle, and the width of depth (screen-linear:
    // |grad z| r).
    perspectiveBound_ = false;
    if (planes_) {
      const PlaneEquations& pl = *planes_;
      const double r = p.dilation;
      zWidth_ = r * length(pl.dfdx[0], pl.dfdy[0]);
      double dMin = v(0).invW;
      for (int i = 1; i < n_; ++i) dMin = std::min(dMin, v(i).invW);
      if (dMin > 0.0) {
        perspectiveBound_ = true;
        radius_ = r;
        invMinD_ = 1.0 / dMin;
        width2_ = r * length(pl.dfdx[1], pl.dfdy[1]) * invMinD_;
        for (int a = 0; a < l.count; ++a) {
          width1_[a] = r * length(pl.dfdx[2 + a], pl.dfdy[2 + a]) * invMinD_;
          // |f| within the hull, or a little past it where the sample is outside the triangle.
          const double most = std::max(std::abs(hull_[a].lo), std::abs(hull_[a].hi)) + 1.0;
          negligible_[a] = width1_[a] + width2_ * most <= kNegligible;
        }
      }
      if (hasScreen_)
        for (int a = 0; a < l.count; ++a)
          screenWidth_[a] = r * length(screen_.dfdx[2 + a], screen_.dfdy[2 + a]);
    }
    // A primitive thin enough to turn over may be drawn with either facing's colours when its
    // material is double-sided; a single-sided one only ever with its front colours (set-up
    // keeps one that is back-facing as drawn, with the back colours as face 0).
    faces_[0] = 0, faceCount_ = 1;
    if (p.fragile && differentFaces(p)) {
      if (s_.stage->doubleSided(std::size_t(p.mesh)))
        faces_[1] = 1, faceCount_ = 2;
      else if (!p.frontFacing)
        faces_[0] = 1;
    }
  }

  bool differentFaces(const Primitive& p) const {
    const AttributeLayout& l = s_.stage->layout();
    switch (s_.stage->shading()) {
      case Shading::Flat: return p.flatColorOtherFace != p.flatColor;
      case Shading::Gouraud: return l.colorBack >= 0;
      case Shading::Phong: return s_.stage->lightingEnabled() && s_.stage->scene().state.twoSide;
    }
    return false;
  }

  // What every attribute's range at one sample shares: the sample, its quantities, 1 / D and
  // r D(p) / D_min (D_min the least vertex value of D on the triangle).
  struct AtSample {
    glm::dvec2 at;
    const double* q = nullptr;
    double invD = 0, scale = 0;
  };
  AtSample atSample(const glm::dvec2& at, const double* q) const {
    AtSample a;
    a.at = at;
    a.q = q;
    if (q) {
      a.invD = 1.0 / q[1];
      a.scale = perspectiveBound_ ? radius_ * q[1] * invMinD_ : 0.0;
    }
    return a;
  }

  // The range of interpolated attribute a at the sample (its quantity 2 + a),
  // perspective-correct (and affine when admitted), within the hull of its vertex values. With
  // f = N / D, N and D linear: f(q) - f(p) = grad f(p) . (q - p) D(p) / D(q) exactly, and D(q)
  // is at least D's least vertex value on the triangle, so |f(q) - f(p)| <= |grad f(p)| r D(p)
  // / D_min, with grad f = (grad N - f grad D) / D.
  //
  // Where a looser bound is already below kNegligible, it is used instead (no square root):
  // |grad f| <= (|grad N| + |f| |grad D|) / D, so |f(q) - f(p)| <= c1 + c2 |f(p)|.
  Range attributeRange(int a, const AtSample& x) const {
    if (!x.q || !perspectiveBound_) return hull_[a];
    const PlaneEquations& pl = *planes_;
    const int j = 2 + a;
    const double f = x.q[j] * x.invD;
    double h;
    if (negligible_[a]) {
      h = width1_[a] + width2_ * std::abs(f);
    } else {
      const double gx = (pl.dfdx[j] - f * pl.dfdx[1]) * x.invD, gy = (pl.dfdy[j] - f * pl.dfdy[1]) * x.invD;
      h = length(gx, gy) * x.scale;
    }
    Range out{f - h, f + h};
    out.clampTo(hull_[a].lo, hull_[a].hi);
    if (hasScreen_) {
      double qs[kMaxQuantities];
      screen_.at(x.at.x, x.at.y, qs);
      Range affine{qs[j] - screenWidth_[a], qs[j] + screenWidth_[a]};
      affine.clampTo(hull_[a].lo, hull_[a].hi);
      out = {std::min(out.lo, affine.lo), std::max(out.hi, affine.hi)};
    }
    return out;
  }

  // The fogged colour range of channel-wise colour range c (already clamped to [0, 1]).
  void fog(const Range& fogCoordinate, Range* c) const {
    const gl::FogParams<double>& fp = s_.stage->fog();
    Range coord = fogCoordinate;
    coord.widen(s_.fogSlack);
    const double f0 = gl::fogFactor(fp, coord.lo), f1 = gl::fogFactor(fp, coord.hi);
    const double fLo = std::min(f0, f1), fHi = std::max(f0, f1);
    const double fogColor[3] = {fp.color.x, fp.color.y, fp.color.z};
    for (int k = 0; k < 3; ++k) {
      double lo = 1.0, hi = 0.0;
      for (double f : {fLo, fHi})
        for (double v : {c[k].lo, c[k].hi}) {
          const double out = f * v + (1.0 - f) * fogColor[k];
          lo = std::min(lo, out);
          hi = std::max(hi, out);
        }
      c[k] = {std::max(lo, 0.0), std::min(hi, 1.0)};
    }
  }

  void colorAt(const Primitive& p, int face, const glm::dvec2& at, const double* q, double r,
               Range* c) const {
    const AttributeLayout& l = s_.stage->layout();
    const AtSample x = atSample(at, q);
    switch (s_.stage->shading()) {
      case Shading::Flat: {
        const glm::dvec3 flat = clamp01(face == 0 ? p.flatColor : p.flatColorOtherFace);
        for (int k = 0; k < 3; ++k) c[k] = {flat[k], flat[k]};
        break;
      }
      case Shading::Gouraud: {
        int attribute = p.colorAttribute;
        if (face == 1) attribute = attribute == l.colorFront ? l.colorBack : l.colorFront;
        for (int k = 0; k < 3; ++k) {
          c[k] = attributeRange(attribute + k, x);
          c[k].clampTo(0.0, 1.0);
        }
        break;
      }
      case Shading::Phong: phongAt(p, face, at, r, c); return;
    }
    if (l.fog >= 0) fog(attributeRange(l.fog, x), c);
  }

  // The fragment colour of Phong at window point x (attributes clamped to their hull).
  glm::dvec3 phongColor(const Primitive& p, const double* q) const {
    const int count = s_.stage->layout().count;
    double attr[kMaxAttributes];
    attributesFromQuantities(q, count, true, attr);
    for (int a = 0; a < count; ++a) attr[a] = std::clamp(attr[a], hull_[a].lo, hull_[a].hi);
    return s_.shader->color(p, attr);
  }

  void phongAt(const Primitive& p, int face, const glm::dvec2& at, double r, Range* c) const {
    Primitive flipped;
    const Primitive* shaded = &p;
    if (face == 1) {
      flipped = p;
      flipped.frontFacing = !p.frontFacing;
      shaded = &flipped;
    }
    const int count = s_.stage->layout().count;
    if (!planes_) {
      // No plane equations (a polygon, or a triangle of zero area): any convex combination of
      // the vertex values; the model at the vertices and at the centroid.
      double centroid[kMaxAttributes] = {};
      for (int k = 0; k < 3; ++k) c[k] = {1.0, 0.0};
      auto take = [&](const glm::dvec3& v) {
        for (int k = 0; k < 3; ++k) c[k] = {std::min(c[k].lo, v[k]), std::max(c[k].hi, v[k])};
      };
      for (int i = 0; i < n_; ++i) {
        const RasterVertex& v = vertexAt(i);
        take(s_.shader->color(*shaded, v.attr));
        for (int a = 0; a < count; ++a) centroid[a] += v.attr[a] / n_;
      }
      take(s_.shader->color(*shaded, centroid));
      return;
    }
    // The model at the sample and at eight points on the circle of radius r about it. A
    // function linear over the disc reaches its extremes on the circle, at most 1 / cos(pi/8)
    // times farther from the centre's value than the nearest of eight samples 45 degrees apart;
    // the curvature the opposite samples show (their mean against the centre) is added on top.
    constexpr int kRing = 8;
    constexpr double kRingFactor = 1.0823922002923940;  // 1 / cos(pi / 8)
    double q[kMaxQuantities];
    glm::dvec3 v[kRing + 1];
    planes_->at(at.x, at.y, q);
    v[0] = phongColor(*shaded, q);
    for (int i = 0; i < kRing; ++i) {
      const double a = i * (6.283185307179586 / kRing);
      planes_->at(at.x + r * std::cos(a), at.y + r * std::sin(a), q);
      v[i + 1] = phongColor(*shaded, q);
    }
    for (int k = 0; k < 3; ++k) {
      double deviation = 0, curvature = 0;
      for (int i = 1; i <= kRing; ++i) deviation = std::max(deviation, std::abs(v[i][k] - v[0][k]));
      for (int i = 1; i <= kRing / 2; ++i)
        curvature = std::max(curvature, std::abs(0.5 * (v[i][k] + v[i + kRing / 2][k]) - v[0][k]));
      const double h = deviation * kRingFactor + 2.0 * curvature;
      c[k] = {std::max(v[0][k] - h, 0.0), std::min(v[0][k] + h, 1.0)};
    }
  }

  const Shared& s_;
  BandRecords* band_;
  int n_ = 3;
  const RasterVertex* vertex_[3] = {nullptr, nullptr, nullptr};
  std::vector<const RasterVertex*> polygonVertices_;
  const PlaneEquations* planes_ = nullptr;
  PlaneEquations screen_;
  bool hasScreen_ = false;
  int fan_ = 0;
  std::vector<Edge> edges_;
  bool degenerate_ = false;
  Range hullZ_;
  Range hull_[kMaxAttributes];
  bool perspectiveBound_ = false;
  double zWidth_ = 0, radius_ = 0, invMinD_ = 0, width2_ = 0;
  double width1_[kMaxAttributes] = {}, screenWidth_[kMaxAttributes] = {};
  bool negligible_[kMaxAttributes] = {};
  bool polygon_ = false;
  int faces_[2] = {0, 1};  // 0: the facing set-up chose, 1: the other
  int faceCount_ = 1;
};

// The directed edges of every drawn primitive that cannot turn over, for resolve's components:
// an open-addressing table from the edge's hash (already uniformly distributed) to the key of
// the primitive that has it.
struct EdgeTable {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;  // (edge hash, primitive key)
  std::vector<std::pair<std::uint64_t, std::uint32_t>> slots;
  std::uint64_t mask = 0;

  void add(const Primitive& p) {
    if (!p.visible() || p.fragile) return;
    const std::vector<RasterVertex>& v = p.vertices;
    const std::size_t n = v.size();
    if (p.native) {
      for (std::size_t i = 0; i < n; ++i)
        entries.push_back({edgeHash(v[i].fixed, v[(i + 1) % n].fixed), keyOf(p.primid, 0)});
      return;
    }
    for (std::size_t f = 0; f + 2 < n; ++f) {
      const std::uint32_t key = keyOf(p.primid, int(f));
      const FixedPoint a = v[0].fixed, b = v[f + 1].fixed, c = v[f + 2].fixed;
      entries.push_back({edgeHash(a, b), key});
      entries.push_back({edgeHash(b, c), key});
      entries.push_back({edgeHash(c, a), key});
    }
  }
  // An edge that two primitives both have in the same direction (a non-manifold edge,
  // coincident geometry) is nobody's to share. Slot 0 of a pair is the hash, 0 meaning empty
  // (a hash of 0 is stored as 1: a one-in-2^64 merge).
  void finish() {
    std::size_t capacity = 16;
    while (capacity < 2 * entries.size()) capacity *= 2;
    slots.assign(capacity, {0, 0});
    mask = capacity - 1;
    for (const auto& [hash, key] : entries) {
      const std::uint64_t h = hash ? hash : 1;
      for (std::uint64_t i = h & mask;; i = (i + 1) & mask) {
        if (slots[i].first == 0) {
          slots[i] = {h, key};
          break;
        }
        if (slots[i].first == h) {
          slots[i].second = kAmbiguousKey;
          break;
        }
      }
    }
    std::vector<std::pair<std::uint64_t, std::uint32_t>>().swap(entries);
  }
  std::uint32_t find(std::uint64_t hash) const {
    const std::uint64_t h = hash ? hash : 1;
    for (std::uint64_t i = h & mask;; i = (i + 1) & mask) {
      if (slots[i].first == h) return slots[i].second;
      if (slots[i].first == 0) return kNoKey;
    }
  }
};

// Resolve at one sample: the admitted ranges (background included where nothing surely covers).
// Appends them to `out`.
void resolveSample(const BandRecords& band, std::int32_t head, const EdgeTable& edges,
                   const glm::dvec3& background, std::vector<ColorRange>& out) {
  const BandRecords& records = band;
  constexpr std::size_t kInline = 32;
  const Record* list[kInline];
  std::size_t n = 0;
  bool overflow = false;
  for (std::int32_t i = head; i >= 0; i = records[std::size_t(i)].next) {
    if (n == kInline) {
      overflow = true;
      break;
    }
    list[n++] = &records[std::size_t(i)];
  }
  auto range = [](const Record& r) {
    ColorRange c;
    for (int k = 0; k < 3; ++k) c.lo[k] = r.lo[k], c.hi[k] = r.hi[k];
    return c;
  };
  auto backgroundRange = [&] {
    ColorRange c;
    for (int k = 0; k < 3; ++k) c.lo[k] = lowUnit(background[k]), c.hi[k] = highUnit(background[k]);
    return c;
  };
  if (overflow) {
    // More candidates than resolve keeps at once: all of them, and the background.
    for (std::int32_t i = head; i >= 0; i = records[std::size_t(i)].next)
      out.push_back(range(records[std::size_t(i)]));
    out.push_back(backgroundRange());
    return;
  }
  // Components: candidates joined across the edges they share near the sample.
  int parent[kInline];
  bool open[kInline];
  for (std::size_t i = 0; i < n; ++i) parent[i] = int(i), open[i] = list[i]->open();
  auto findRoot = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // The common case: one candidate, surely covering (no edge near): itself alone.
  if (n == 1 && list[0]->nearAt < 0 && !list[0]->open()) {
    out.push_back(range(*list[0]));
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int e = 0; list[i]->nearAt >= 0 && e < band.near[std::size_t(list[i]->nearAt)].count; ++e) {
      const std::uint32_t twin = edges.find(band.near[std::size_t(list[i]->nearAt)].twinQuery[e]);
      bool joined = false;
      if (twin != kNoKey && twin != kAmbiguousKey)
        for (std::size_t j = 0; j < n; ++j)
          if (j != i && list[j]->primitive() == twin) {
            parent[findRoot(int(i))] = findRoot(int(j));
            joined = true;
          }
      if (!joined) open[i] = true;
    }
  bool componentOpen[kInline];
  float componentFar[kInline];
  for (std::size_t i = 0; i < n; ++i)
    componentOpen[i] = false, componentFar[i] = -std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const int root = findRoot(int(i));
    componentOpen[root] = componentOpen[root] || open[i];
    componentFar[root] = std::max(componentFar[root], list[i]->zHi);
  }
  float surely = std::numeric_limits<float>::infinity();
  bool covered = false;
  for (std::size_t i = 0; i < n; ++i)
    if (findRoot(int(i)) == int(i) && !componentOpen[i]) {
      covered = true;
      surely = std::min(surely, componentFar[i]);
    }
  for (std::size_t i = 0; i < n; ++i)
    if (list[i]->zLo <= surely) out.push_back(range(*list[i]));
  if (!covered) out.push_back(backgroundRange());
}

bool sameRange(const ColorRange& a, const ColorRange& b) {
  return std::equal(a.lo, a.lo + 3, b.lo) && std::equal(a.hi, a.hi + 3, b.hi);
}

bool rangeBefore(const ColorRange& a, const ColorRange& b) {
  for (int k = 0; k < 3; ++k) {
    if (a.lo[k] != b.lo[k]) return a.lo[k] < b.lo[k];
    if (a.hi[k] != b.hi[k]) return a.hi[k] < b.hi[k];
  }
  return false;
}

// Ranges [begin, end) of `ranges` sorted, without duplicates, at most kMaxRangesPerPixel (else
// their hull); returns the new end.
std::size_t tidy(std::vector<ColorRange>& ranges, std::size_t begin) {
  const auto first = ranges.begin() + long(begin);
  if (ranges.size() - begin <= 1) return ranges.size();
  std::sort(first, ranges.end(), rangeBefore);
  ranges.erase(std::unique(first, ranges.end(), sameRange), ranges.end());
  if (ranges.size() - begin <= kMaxRangesPerPixel) return ranges.size();
  ColorRange hull = *first;
  for (auto it = first; it != ranges.end(); ++it)
    for (int k = 0; k < 3; ++k)
      hull.lo[k] = std::min(hull.lo[k], it->lo[k]), hull.hi[k] = std::max(hull.hi[k], it->hi[k]);
  ranges.resize(begin);
  ranges.push_back(hull);
  return ranges.size();
}

// Each vertex's float32 colour error: the vertex model at positions moved by the vertex's and
// the lights' eye-space error bound, along each axis, the largest change (times sqrt 3, for
// moves off the axes to first order). Only where eye positions matter (positional lights, the
// local viewer) and the move can matter: the model's colour changes by at most about
// (2 + shininess + spot exponent) times the move's angle at the light or the eye, and below
// 1e-4 (a fortieth of an 8-bit step) the evaluation is skipped.
double colorSlackOf(const Scene& scene, const VertexStage& stage, const ScenePrecision& precision) {
  const SceneState& st = scene.state;
  bool positional = st.localViewer || !scene.areaLights.empty();
  double exponents = 2.0;
  double lightSpot = 0;
  for (const Light& l : scene.lights) {
    positional = positional || l.isPositional();
    lightSpot = std::max(lightSpot, l.spotExponent);
  }
  for (const AreaLight& a : scene.areaLights) lightSpot = std::max(lightSpot, a.pointLight.spotExponent);
  double shininess = 0;
  for (const Material& m : scene.materials)
    shininess = std::max({shininess, m.front.shininess, m.back.shininess});
  exponents += lightSpot + shininess;
  if (!st.lighting || !positional) return 0.0;
  // The nearest the eye and the positional lights come to any vertex bounds the angles.
  std::vector<glm::dvec3> points;
  if (st.localViewer) points.push_back(glm::dvec3(0.0));
  for (const Light& l : scene.lights)
    if (l.isPositional()) points.push_back(glm::dvec3(l.positionEye) / l.positionEye.w);
  for (const AreaLight& a : scene.areaLights)
    for (const Light& l : a.emulation()) points.push_back(glm::dvec3(l.positionEye));
  double worst = 0;
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const Mesh& m = scene.meshes[mi];
    // Per vertex where the normals are per vertex, else per triangle corner.
    const bool perVertex = m.hasVertexNormals();
    const std::size_t count = perVertex ? m.positionsEye.size() : 3 * m.triangles.size();
    std::vector<double> change(count, 0.0);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1024), [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const std::uint32_t v = perVertex ? std::uint32_t(i) : m.triangles[i / 3].v[i % 3];
            const glm::dvec3 p = m.positionsEye[v];
            const double move = precision.vertices[mi][v].eyeUnits + precision.maxLightEyeUnits;
            double nearest = std::numeric_limits<double>::infinity();
            for (const glm::dvec3& q : points) nearest = std::min(nearest, glm::length(p - q));
            if (!(move * exponents < 1e-4 * nearest)) {
              const glm::dvec3 n = perVertex ? m.normalsEye[v] : m.cornerNormalEye(i / 3, int(i % 3));
              const glm::dvec4 color = vertexColorOf(m, v);
              const VertexColors base = stage.colors(mi, p, n, color);
              double most = 0;
              for (int axis = 0; axis < 3; ++axis)
                for (double sign : {-1.0, 1.0}) {
                  glm::dvec3 moved = p;
                  moved[axis] += sign * move;
                  const VertexColors c = stage.colors(mi, moved, n, color);
                  for (int k = 0; k < 3; ++k)
                    most = std::max(
                        {most, std::abs(c.front[k] - base.front[k]), std::abs(c.back[k] - base.back[k])});
                }
              change[i] = most * std::sqrt(3.0);
            }
          }
        });
    for (double d : change) worst = std::max(worst, d);
  }
  return worst;
}

SampleEnvelope buildInArena(const Scene& scene, const RasterOptions& requested,
                            const EnvelopeFreedoms& freedoms) {
  RasterOptions options = requested;
  options.subpixelBits = kEnvelopeSubpixelBits;
  options.evaluation = Evaluation::Direct;
  options.interpolation = Interpolation::Perspective;
  options.polygons = PolygonMode::Native;
  options.ownership = EdgeOwnership::LeftBottom;
  options.fogInterpolation = FogInterpolation::Coordinate;
  options.windowOffset = {0.0, 0.0};
  options.aovs = AovRequest{};
  options.sampleHitCounts = nullptr;
  const SampleGrid grid = sampleGridOf(options);
  const VertexStage stage(scene, options);
  const FragmentShader shader(stage);

  SampleEnvelope out;
  out.width = grid.width;
  out.height = grid.height;

  // Each vertex's radius: the snapping freedom, the traversal's own snapping, and the float32
  // pipeline's bound.
  ConservativeSetup conservative;
  conservative.radius = freedoms.snappingRadius + kOwnSnapping;
  std::vector<std::vector<float>> vertexRadius;
  Shared shared;
  // Two steps of the depth buffer, and the rounding of depths in [0, 1] to float (2^-25).
  shared.depthSlack = 2.0 * std::ldexp(1.0, -freedoms.depthBits) + std::ldexp(1.0, -24);
  if (freedoms.floatPipeline) {
    const ScenePrecision precision = floatPrecisionOf(scene, options.viewport);
    vertexRadius.resize(scene.meshes.size());
    double depthError = 0;
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
      vertexRadius[mi].resize(precision.vertices[mi].size());
      for (std::size_t v = 0; v < vertexRadius[mi].size(); ++v) {
        const FloatVertexError& e = precision.vertices[mi][v];
        // Behind the eye the bound is infinite; clipping decides those vertices' fate, and the
        // clipper's new vertices take the primitive's radius from the others.
        const double px = std::isfinite(e.windowPx) ? e.windowPx : 0.0;
        vertexRadius[mi][v] = float(px * (1.0 + 1e-6));
        if (std::isfinite(e.depth)) depthError = std::max(depthError, e.depth);
      }
    }
    conservative.vertexRadius = &vertexRadius;
    out.maxFloatWindowPx = precision.maxWindowPx;
    shared.depthSlack += depthError;
    shared.colorSlack = colorSlackOf(scene, stage, precision);
    shared.fogSlack = precision.maxEyeUnits;
  }
  out.maxRadiusPx = conservative.radius + out.maxFloatWindowPx;
  out.colorSlack = shared.colorSlack;

  const std::size_t samples = std::size_t(grid.columns()) * std::size_t(grid.rows());
  // Each band's candidates in a slice of one arena, room for 1.25 a sample (more go to the
  // band's own vector): huge pages, and no copying as the bands fill.
  std::vector<BandRecords> bandRecords(std::size_t(bandCount(grid)));
  const std::size_t perBand = std::size_t(bandSampleRows(grid)) * std::size_t(grid.columns());
  const std::size_t slice = perBand + perBand / 4;
  LargeBlock<Record> arena(slice * bandRecords.size());
  for (std::size_t b = 0; b < bandRecords.size(); ++b) {
    bandRecords[b].slice = arena.data() + b * slice;
    bandRecords[b].capacity = slice;
  }
  std::vector<SampleHead, LargeAllocator<SampleHead>> heads(samples);
  shared.stage = &stage;
  shared.shader = &shader;
  shared.grid = grid;
  shared.allowAffine = freedoms.allowAffine;
  shared.bandRecords = &bandRecords;
  shared.heads = &heads;

  EdgeTable edges;
  struct Factory {
    const Shared& shared;
    EdgeTable& edges;
    EnvelopeSink makeSink(int band) { return EnvelopeSink(shared, band); }
    void setUp(const Primitive& p) { edges.add(p); }
  } factory{shared, edges};
  traverseScene(scene, options, stage, factory, &conservative);
  edges.finish();

  // Resolve, pixel row by pixel row (file rows), each row's ranges gathered on its own.
  const int k = grid.k;
  out.allocate(grid.width, grid.height, std::size_t(grid.width) + std::size_t(grid.width) / 2 + 8);
  std::vector<long> rowAmbiguous(std::size_t(grid.height), 0);
  const int bandRows = bandSampleRows(grid);
  // By bands of pixel rows: a band's candidates (a few hundred kilobytes) stay in the cache
  // while its samples, which reach them in no particular order, are resolved.
  const int bandPixelRows = bandRows / k;
  auto resolveRow = [&](int y, std::vector<ColorRange>& ranges, std::vector<ColorRange>& sampleRanges) {
    const int glRow = grid.height - 1 - y;
    std::uint32_t* first = out.rowFirst(y);
    first[0] = 0;
    ranges.clear();
    for (int x = 0; x < grid.width; ++x) {
      const std::size_t begin = ranges.size();
      if (k == 1) {
        const std::size_t sample = std::size_t(glRow) * std::size_t(grid.columns()) + std::size_t(x);
        resolveSample(bandRecords[std::size_t(glRow / bandRows)], heads[sample].head, edges,
                      scene.state.background, ranges);
      } else {
        // Several samples: each one's hull, averaged over the pixel (rounded outward).
        std::uint32_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (int sy = 0; sy < k; ++sy)
          for (int sx = 0; sx < k; ++sx) {
            const int sampleRow = glRow * k + sy, column = x * k + sx;
            const std::size_t sample =
                std::size_t(sampleRow) * std::size_t(grid.columns()) + std::size_t(column);
            sampleRanges.clear();
            resolveSample(bandRecords[std::size_t(sampleRow / bandRows)], heads[sample].head, edges,
                          scene.state.background, sampleRanges);
            for (int c = 0; c < 3; ++c) {
              std::uint16_t l = 65535, h = 0;
              for (const ColorRange& r : sampleRanges) l = std::min(l, r.lo[c]), h = std::max(h, r.hi[c]);
              lo[c] += l;
              hi[c] += h;
            }
          }
        ColorRange mean;
        const std::uint32_t samplesPerPixel = std::uint32_t(k * k);
        for (int c = 0; c < 3; ++c) {
          mean.lo[c] = std::uint16_t(lo[c] / samplesPerPixel);
          mean.hi[c] = std::uint16_t((hi[c] + samplesPerPixel - 1) / samplesPerPixel);
        }
        ranges.push_back(mean);
      }
      const std::size_t end = tidy(ranges, begin);
      if (end - begin > 1) ++rowAmbiguous[std::size_t(y)];
      first[x + 1] = std::uint32_t(end);
    }
    // Into the row's slice of the arena, or its own vector when it does not fit.
    if (ranges.size() <= out.rowCapacity())
      std::copy(ranges.begin(), ranges.end(), out.rowSlice(y));
    else
      out.spill(y) = ranges;
  };
  std::vector<std::int32_t> touched(std::size_t(bandCount(grid)), 0);
  tbb::parallel_for(0, bandCount(grid), [&](int band) {
    // The band's candidates were written chunk by chunk, long before: read them in order once
    // (memory streams sequentially) so that the samples' jumps among them hit the cache.
    std::int32_t sum = 0;
    const BandRecords& records = bandRecords[std::size_t(band)];
    for (std::size_t i = 0; i < records.count; ++i) sum += records[i].next;
    touched[std::size_t(band)] = sum;
    std::vector<ColorRange> ranges, sampleRanges;
    // Band b holds GL pixel rows [b R, (b + 1) R): file rows H - 1 - glRow.
    for (int glRow = band * bandPixelRows; glRow < std::min(grid.height, (band + 1) * bandPixelRows); ++glRow)
      resolveRow(grid.height - 1 - glRow, ranges, sampleRanges);
  });
  for (long a : rowAmbiguous) out.ambiguousPixels += a;
  for (const auto& band : bandRecords) out.candidates += long(band.count);
  return out;
}

}  // namespace

void SampleEnvelope::allocate(int w, int h, std::size_t rowCapacity) {
  width = w;
  height = h;
  rowCapacity_ = rowCapacity;
  first_ = LargeBlock<std::uint32_t>(std::size_t(h) * (std::size_t(w) + 1));
  arena_ = LargeBlock<ColorRange>(std::size_t(h) * rowCapacity);
  spill_.assign(std::size_t(h), {});
}

SampleEnvelope buildSampleEnvelope(const Scene& scene, const RasterOptions& options,
                                   const EnvelopeFreedoms& freedoms) {
  validateOptions(options);
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    return arena.execute([&] { return buildInArena(scene, options, freedoms); });
  }
  return buildInArena(scene, options, freedoms);
}

}  // namespace shadelab::raster
