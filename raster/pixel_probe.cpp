// The probe: on the render's sample grid it is a sink of the scene's traversal
// (scene_traversal.h), so the fragments it reports are the ones render() generates there, with
// the quantities render() evaluates; off the grid (a fractional point, which render() never
// draws) it asks each set-up primitive whether it covers the point with the same exact edge
// tests (coversPoint) and evaluates the interpolation there directly. Either way the winner is
// then described from its set-up primitive.
#include "raster/pixel_probe.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "raster/interpolation.h"
#include "raster/polygon.h"
#include "raster/scene_traversal.h"
#include "raster/setup.h"
#include "raster/shading.h"
#include "raster/vertex_stage.h"
#include "src/core/camera/camera.h"
#include "src/core/util/error.h"

namespace shadelab::raster {

bool coversPoint(const FixedPoint* v, int n, Int128 px, Int128 py, int scaleBits, int* leftEdge,
                 int* rightEdge) {
  const Int128 s = Int128(1) << scaleBits;
  struct Edge {
    Int128 yLow, yHigh;
    int a, b;
  };
  std::vector<Edge> left, right;
  bool inside = true;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const FixedPoint& a = v[i];
    const FixedPoint& b = v[j];
    const Int128 ya = Int128(a.y) * s, yb = Int128(b.y) * s;
    if (b.y == a.y) {
      if (b.x < a.x && py == ya) return false;  // a top edge excludes its row
      continue;
    }
    const Edge e{std::min(ya, yb), std::max(ya, yb), i, j};
    if (b.y < a.y)
      left.push_back(e);
    else
      right.push_back(e);
    if (py < e.yLow || py > e.yHigh) continue;
    // E = dx (Y - ya) - dy (X - xa), times 2^scaleBits: left edges (dy < 0) hold E >= 0, right
    // edges (dy > 0) E > 0. |dx|, |dy| < 2^49 and |Y - ya| < 2^(49 + scaleBits): no overflow.
    const Int128 dx = Int128(b.x) - Int128(a.x), dy = Int128(b.y) - Int128(a.y);
    const Int128 e2 = dx * (py - ya) - dy * (px - Int128(a.x) * s);
    if (b.y < a.y ? e2 < 0 : e2 <= 0) inside = false;
  }
  // The bounding edges as SpanWalker::span picks them: sorted by their lower end, the one whose
  // half-open range holds the point, else the last holding it.
  auto byLow = [](const Edge& p, const Edge& q) {
    return p.yLow < q.yLow || (p.yLow == q.yLow && p.yHigh < q.yHigh);
  };
  std::sort(left.begin(), left.end(), byLow);
  std::sort(right.begin(), right.end(), byLow);
  auto pick = [py](const std::vector<Edge>& edges, int* out) {
    bool any = false;
    for (const Edge& e : edges) {
      if (e.yLow > py) break;
      if (e.yHigh < py) continue;
      if (out && (!any || py < e.yHigh)) out[0] = e.a, out[1] = e.b;
      any = true;
    }
    return any;
  };
  const bool anyLeft = pick(left, leftEdge), anyRight = pick(right, rightEdge);
  return inside && anyLeft && anyRight;
}

namespace {

// Where the probe point is, in both of render()'s coordinate systems.
struct Point {
  glm::dvec2 window;
  bool onGrid = false;
  int column = -1, row = -1;
  Int128 px = 0, py = 0;  // fixed-point units times 2^kProbeScaleBits
};

// What a covering fragment left: its quantities, and for native polygons its edges.
struct Hit {
  double q[kMaxQuantities] = {};
  int fan = 0;
  int leftEdge[2] = {-1, -1}, rightEdge[2] = {-1, -1};
  double leftT = 0, rightT = 0, spanT = 0;
};

std::vector<FixedPoint> fixedOf(const std::vector<RasterVertex>& v) {
  std::vector<FixedPoint> f;
  for (const RasterVertex& r : v) f.push_back(r.fixed);
  return f;
}

// Off the grid: whether fan triangle (a, b, c) covers the point, and its quantities there.
bool triangleAt(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c, const ScanContext& ctx,
                const Point& pt, Hit* hit) {
  const FixedPoint fixed[3] = {a.fixed, b.fixed, c.fixed};
  if (twiceSignedArea(fixed, 3) <= 0) return false;
  PlaneEquations planes;
  if (!planes.build(a, b, c, ctx.attributeCount, ctx.perspective)) return false;
  if (!coversPoint(fixed, 3, pt.px, pt.py, kProbeScaleBits)) return false;
  planes.at(pt.window.x, pt.window.y, hit->q);
  return true;
}

// Off the grid: whether native polygon p covers the point, and its quantities there (along the
// edges the span walker would choose, evaluated directly).
bool nativeAt(const Primitive& p, const ScanContext& ctx, const Point& pt, Hit* hit) {
  const std::vector<RasterVertex>& v = p.vertices;
  const int nv = int(v.size());
  const std::vector<FixedPoint> fixed = fixedOf(v);
  if (twiceSignedArea(fixed.data(), nv) <= 0) return false;
  const int n = quantityCount(ctx.attributeCount);
  std::vector<double> vq(v.size() * kMaxQuantities);
  for (int i = 0; i < nv; ++i)
    vertexQuantities(v[std::size_t(i)], ctx.attributeCount, ctx.perspective,
                     &vq[std::size_t(i) * kMaxQuantities]);
  int le[2] = {-1, -1}, re[2] = {-1, -1};
  if (!coversPoint(fixed.data(), nv, pt.px, pt.py, kProbeScaleBits, le, re)) return false;
  PolygonEdge left, right;
  detail::updatePolygonEdge(left, le[0], le[1], v, vq, n, pt.window.y, ctx.grid, false);
  detail::updatePolygonEdge(right, re[0], re[1], v, vq, n, pt.window.y, ctx.grid, false);
  const double width = right.xDirect - left.xDirect;
  const double t = width > 0.0 ? (pt.window.x - left.xDirect) / width : 0.0;
  for (int j = 0; j < n; ++j) hit->q[j] = left.qDirect[j] + t * (right.qDirect[j] - left.qDirect[j]);
  std::copy(le, le + 2, hit->leftEdge);
  std::copy(re, re + 2, hit->rightEdge);
  hit->leftT = left.t;
  hit->rightT = right.t;
  hit->spanT = t;
  return true;
}

// On the grid: the traversal's sink at one sample. It records every fragment generated at
// (column, row), in drawing order, with its primitive, fan triangle, quantities and (native
// polygons) the bounding edges of the row.
struct ProbeRecord {
  Primitive primitive;
  Hit hit;
};

class ProbeSink {
 public:
  ProbeSink(const Point& pt, const SampleGrid& grid, int quantities, std::vector<ProbeRecord>* records)
      : pt_(pt), grid_(grid), quantities_(quantities), records_(records) {}
  bool beginTriangle(const Primitive&, const TriangleScan& t) {
    fan_ = t.fan;
    return true;
  }
  void polygonRow(const Primitive&, int row, const PolygonEdge& left, const PolygonEdge& right) {
    if (row != pt_.row) return;
    edges_[0] = left.a, edges_[1] = left.b, edges_[2] = right.a, edges_[3] = right.b;
    leftT_ = left.t;
    rightT_ = right.t;
    const double width = right.xDirect - left.xDirect;
    spanT_ = width > 0.0 ? (grid_.sampleCentre(pt_.column) - left.xDirect) / width : 0.0;
  }
  template <typename Q>
  void sample(const Primitive& p, int column, int row, const Q* q) {
    if (column != pt_.column || row != pt_.row) return;
    ProbeRecord r{p, {}};
    for (int j = 0; j < quantities_; ++j) r.hit.q[j] = double(q[j]);
    r.hit.fan = p.native ? 0 : fan_;
    if (p.native) {
      std::copy(edges_, edges_ + 2, r.hit.leftEdge);
      std::copy(edges_ + 2, edges_ + 4, r.hit.rightEdge);
      r.hit.leftT = leftT_;
      r.hit.rightT = rightT_;
      r.hit.spanT = spanT_;
    }
    records_->push_back(std::move(r));
  }

 private:
  Point pt_;
  SampleGrid grid_;
  int quantities_;
  std::vector<ProbeRecord>* records_;
  int fan_ = 0;
  int edges_[4] = {-1, -1, -1, -1};
  double leftT_ = 0, rightT_ = 0, spanT_ = 0;
};

glm::dvec3 get3(const double* attr, int at) {
  return at < 0 ? glm::dvec3(0.0) : glm::dvec3(attr[at], attr[at + 1], attr[at + 2]);
}

// The mesh corners of primitive (mesh, primitive): vertex index and normal.
struct Corner {
  std::uint32_t v;
  glm::dvec3 normal;
};
std::vector<Corner> cornersOf(const Mesh& m, std::size_t primitive, bool native, int* provoking) {
  std::vector<Corner> corners;
  if (native) {
    const Polygon& poly = m.polygons[primitive];
    for (std::uint32_t i = 0; i < poly.count; ++i) {
      const std::uint32_t v = m.polygonVertices[poly.first + i];
      corners.push_back({v, m.hasVertexNormals() ? m.normalsEye[v] : m.facetNormalsEye[poly.firstTriangle]});
    }
    *provoking = 0;
  } else {
    const Triangle& tri = m.triangles[primitive];
    for (int c = 0; c < 3; ++c) corners.push_back({tri.v[c], m.cornerNormalEye(primitive, c)});
    *provoking = int(tri.provoking);
  }
  return corners;
}

}  // namespace

PixelProbe probeSample(const Scene& scene, const RasterOptions& options, const glm::dvec2& window) {
  validateOptions(options);
  const Viewport vp = options.viewport;
  if (!(window.x >= 0.0 && window.x < vp.width && window.y >= 0.0 && window.y < vp.height))
    throw InputError("", "--pixel",
                     "the sample point is outside the " + std::to_string(vp.width) + "x" +
                         std::to_string(vp.height) + " image");
  const SampleGrid grid = sampleGridOf(options);

  const VertexStage stage(scene, options);
  const FragmentShader shader(stage);
  ScanContext ctx;
  ctx.grid = grid;
  ctx.perspective = options.interpolation == Interpolation::Perspective;
  ctx.incremental = options.evaluation == Evaluation::Incremental;
  ctx.attributeCount = stage.layout().count;

  PixelProbe out;
  out.window = window;
  out.background = scene.state.background;
  Point pt;
  pt.window = window;
  {
    const int c = int(std::lround(window.x * grid.k - 0.5)), r = int(std::lround(window.y * grid.k - 0.5));
    if (grid.sampleCentre(c) == window.x && grid.sampleCentre(r) == window.y && c >= 0 && r >= 0 &&
        c < grid.columns() && r < grid.rows()) {
      pt.onGrid = true;
      pt.column = c;
      pt.row = r;
    }
    const double upp = double(grid.unitsPerPixel());
    pt.px = Int128(std::llround(std::ldexp(window.x * upp, kProbeScaleBits)));
    pt.py = Int128(std::llround(std::ldexp(window.y * upp, kProbeScaleBits)));
  }
  out.onSampleGrid = pt.onGrid;
  out.sampleColumn = pt.column;
  out.sampleRow = pt.row;

  // Every fragment at the point, in drawing order: (mesh, primitive within the mesh) of each.
  std::vector<ProbeRecord> records;
  std::vector<std::pair<int, std::size_t>> where;
  std::vector<std::uint32_t> meshBase(scene.meshes.size() + 1, 0);
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi)
    meshBase[mi + 1] = meshBase[mi] + std::uint32_t(scene.meshes[mi].triangles.size());
  // Back faces of single-sided materials whose snapped polygon holds the point (culled there).
  auto culledCovers = [&](const Primitive& p) {
    std::vector<FixedPoint> fixed = fixedOf(p.vertices);
    std::reverse(fixed.begin(), fixed.end());
    const Int128 u = grid.halfSampleUnits();
    return pt.onGrid ? coversPoint(fixed.data(), int(fixed.size()), (2 * Int128(pt.column) + 1) * u,
                                   (2 * Int128(pt.row) + 1) * u, 0)
                     : coversPoint(fixed.data(), int(fixed.size()), pt.px, pt.py, kProbeScaleBits);
  };
  if (pt.onGrid) {
    // render()'s own traversal, scanning only the band of the point's row.
    RasterOptions quiet = options;
    quiet.progress = false;
    quiet.sampleHitCounts = nullptr;
    struct Factory {
      const Point& pt;
      const SampleGrid& grid;
      int quantities;
      std::vector<ProbeRecord>* records;
      int* culledCovering;
      const std::function<bool(const Primitive&)>& culledCovers;
      bool wantsBand(int band) const { return band == pt.row / bandSampleRows(grid); }
      ProbeSink makeSink(int) { return ProbeSink(pt, grid, quantities, records); }
      void setUp(const Primitive& p) {
        if (p.culled && culledCovers(p)) ++*culledCovering;
      }
    };
    const std::function<bool(const Primitive&)> covers = culledCovers;
    Factory factory{pt, grid, quantityCount(ctx.attributeCount), &records, &out.culledCovering, covers};
    traverseScene(scene, quiet, stage, factory);
    for (const ProbeRecord& r : records) {
      const std::size_t mi = std::size_t(r.primitive.mesh);
      const Mesh& mesh = scene.meshes[mi];
      std::size_t index = r.primitive.primid - meshBase[mi];
      if (r.primitive.native) {
        const auto it = std::lower_bound(mesh.polygons.begin(), mesh.polygons.end(), std::uint32_t(index),
                                         [](const Polygon& poly, std::uint32_t firstTriangle) {
                                           return poly.firstTriangle < firstTriangle;
                                         });
        index = std::size_t(it - mesh.polygons.begin());
      }
      where.push_back({int(mi), index});
    }
  } else {
    // Off the grid: each primitive's own exact test at the point, in submission order.
    const PrimitiveSetup setup(stage, grid, vp, options.windowOffset);
    auto nativeFor = [&](const Mesh& m) {
      return !m.polygons.empty() && options.polygons == PolygonMode::Native;
    };
    VertexCache cache;
    std::vector<ClipVertex> work, scratch;
    Primitive prim;
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
      const Mesh& mesh = scene.meshes[mi];
      const bool native = nativeFor(mesh);
      cache.build(stage, mi);
      const std::size_t count = native ? mesh.polygons.size() : mesh.triangles.size();
      for (std::size_t p = 0; p < count; ++p) {
        prim.vertices.clear();
        if (native)
          setup.polygon(mi, p, meshBase[mi] + mesh.polygons[p].firstTriangle, cache, prim, work, scratch);
        else
          setup.triangle(mi, p, meshBase[mi] + std::uint32_t(p), cache, prim, work, scratch);
        if (prim.culled) {
          if (culledCovers(prim)) ++out.culledCovering;
          continue;
        }
        if (prim.vertices.size() < 3) continue;  // clipped away or not finite
        const int fans = prim.native ? 1 : int(prim.vertices.size()) - 2;
        for (int f = 0; f < fans; ++f) {
          Hit hit;
          hit.fan = f;
          const bool covers = prim.native ? nativeAt(prim, ctx, pt, &hit)
                                          : triangleAt(prim.vertices[0], prim.vertices[std::size_t(f) + 1],
                                                       prim.vertices[std::size_t(f) + 2], ctx, pt, &hit);
          if (!covers) continue;
          records.push_back({prim, hit});
          where.push_back({int(mi), p});
        }
      }
    }
  }
  // The depth test, as Framebuffer::depthPasses: LESS against a buffer cleared to +infinity.
  float best = std::numeric_limits<float>::infinity();
  const ProbeRecord* winnerRecord = nullptr;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const ProbeRecord& r = records[i];
    ProbeFragment frag;
    frag.primid = r.primitive.primid;
    frag.mesh = where[i].first;
    frag.primitive = where[i].second;
    frag.fanTriangle = r.hit.fan;
    frag.depth = float(r.hit.q[0]);
    frag.frontFacing = r.primitive.frontFacing;
    frag.passes = frag.depth < best;
    out.fragments.push_back(frag);
    if (frag.passes) {
      best = frag.depth;
      winnerRecord = &r;
      out.winner = frag;
      out.covered = true;
    }
  }
  if (!out.covered) return out;
  const Primitive& winner = winnerRecord->primitive;
  const Hit& winnerHit = winnerRecord->hit;

  // The winner, described.
  const Mesh& mesh = scene.meshes[std::size_t(out.winner.mesh)];
  const AttributeLayout& l = stage.layout();
  out.meshName = mesh.name;
  out.nodeIndex = mesh.nodeIndex;
  out.meshIndex = mesh.meshIndex;
  out.primitiveIndex = mesh.primitiveIndex;
  out.native = winner.native;
  out.backFaceColors = lightingFace(scene.state, winner.frontFacing) == Face::Back;
  if (!pt.onGrid)
    out.evaluation = "off the sample grid: evaluated directly in double";
  else if (ctx.incremental)
    out.evaluation = "incremental: float DDA replayed from the primitive's first sample row";
  else
    out.evaluation = "direct: in double at the sample";

  // Which raster vertices are the mesh's own (the clipper copies a vertex it keeps unchanged).
  int provoking = 0;
  const std::vector<Corner> corners = cornersOf(mesh, out.winner.primitive, winner.native, &provoking);
  std::vector<int> meshVertexOf(winner.vertices.size(), -1);
  std::vector<int> cornerOf(winner.vertices.size(), -1);
  for (std::size_t ci = 0; ci < corners.size(); ++ci) {
    const ClipVertex c = stage.vertex(std::size_t(out.winner.mesh), mesh.positionsEye[corners[ci].v],
                                      corners[ci].normal, vertexColorOf(mesh, corners[ci].v));
    const glm::dvec3 w = windowFromNdc(glm::dvec3(c.clip) / c.clip.w, vp);
    const FixedPoint f{grid.snap(w.x), grid.snap(w.y)};
    for (std::size_t ri = 0; ri < winner.vertices.size(); ++ri) {
      const RasterVertex& r = winner.vertices[ri];
      if (r.fixed.x == f.x && r.fixed.y == f.y && r.z == w.z && r.invW == 1.0 / c.clip.w) {
        meshVertexOf[ri] = int(corners[ci].v);
        cornerOf[ri] = int(ci);
      }
    }
  }
  out.clipped = winner.vertices.size() != corners.size() ||
                std::count(meshVertexOf.begin(), meshVertexOf.end(), -1) > 0;

  std::vector<std::size_t> shown;
  if (winner.native) {
    for (std::size_t i = 0; i < winner.vertices.size(); ++i) shown.push_back(i);
  } else {
    shown = {0, std::size_t(winnerHit.fan) + 1, std::size_t(winnerHit.fan) + 2};
  }
  for (std::size_t ri : shown) {
    const RasterVertex& r = winner.vertices[ri];
    ProbeVertex pv;
    pv.meshVertex = meshVertexOf[ri];
    pv.provoking = cornerOf[ri] == provoking;
    pv.x = r.x;
    pv.y = r.y;
    pv.z = r.z;
    pv.invW = r.invW;
    if (l.colorFront >= 0) {
      pv.hasColors = true;
      pv.colorFront = get3(r.attr, l.colorFront);
      pv.colorBack = l.colorBack >= 0 ? get3(r.attr, l.colorBack) : pv.colorFront;
    } else if (stage.shading() == Shading::Flat && cornerOf[ri] >= 0) {
      const Corner& c = corners[std::size_t(cornerOf[ri])];
      const VertexColors vc = stage.colors(std::size_t(out.winner.mesh), mesh.positionsEye[c.v], c.normal,
                                           vertexColorOf(mesh, c.v));
      pv.hasColors = true;
      pv.colorFront = vc.front;
      pv.colorBack = vc.back;
    }
    pv.pEye = get3(r.attr, l.pEye);
    pv.nEye = get3(r.attr, l.nEye);
    pv.vertexColor = get3(r.attr, l.vertexColor);
    out.vertices.push_back(pv);
  }
  if (winner.native) {
    std::copy(winnerHit.leftEdge, winnerHit.leftEdge + 2, out.leftEdge);
    std::copy(winnerHit.rightEdge, winnerHit.rightEdge + 2, out.rightEdge);
    out.leftT = winnerHit.leftT;
    out.rightT = winnerHit.rightT;
    out.spanT = winnerHit.spanT;
  }
  if (out.vertices.size() == 3) {
    const ProbeVertex &a = out.vertices[0], &b = out.vertices[1], &c = out.vertices[2];
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double lb = ((window.x - a.x) * (c.y - a.y) - (c.x - a.x) * (window.y - a.y)) / area;
    const double lc = ((b.x - a.x) * (window.y - a.y) - (window.x - a.x) * (b.y - a.y)) / area;
    out.screenBarycentric = {1.0 - lb - lc, lb, lc};
    const glm::dvec3 w = out.screenBarycentric * glm::dvec3(a.invW, b.invW, c.invW);
    out.perspectiveBarycentric = w / (w.x + w.y + w.z);
    out.hasBarycentrics = true;
  }

  double attr[kMaxAttributes] = {};
  attributesFromQuantities(winnerHit.q, ctx.attributeCount, ctx.perspective, attr);
  out.depth = winnerHit.q[0];
  out.invW = winnerHit.q[1];
  switch (stage.shading()) {
    case Shading::Flat: out.interpolatedColor = winner.flatColor; break;
    case Shading::Gouraud: out.interpolatedColor = get3(attr, winner.colorAttribute); break;
    case Shading::Phong: out.interpolatedColor = glm::dvec3(0.0); break;
  }
  out.pEye = get3(attr, l.pEye);
  out.nEye = get3(attr, l.nEye);
  out.nEyeNormalized = normalizeOrZero(out.nEye);
  out.vertexColor = get3(attr, l.vertexColor);
  if (l.fog >= 0) {
    out.hasFog = true;
    out.fogCoordinate = attr[l.fog];
  } else if (stage.shading() == Shading::Phong && stage.fogEnabled()) {
    out.hasFog = true;
    out.fogCoordinate = gl::fogDistance(stage.fog(), out.pEye);
  }
  const glm::dvec3 c = shader.color(winner, attr);
  out.color = glm::vec3(float(c.x), float(c.y), float(c.z));  // as Framebuffer::write
  return out;
}

}  // namespace shadelab::raster
