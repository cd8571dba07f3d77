// What scan conversion hands to whoever needs to know what it did: the sink interface.
//
// There is one traversal of a primitive (triangle.h for triangles and the fans of clipped
// polygons, polygon.h for native polygons, scene_traversal.h for the whole scene in submission
// order): snapping, the fill rule, the span walk, direct or incremental evaluation. Everything
// that needs its results plugs in as a sink, as softpipe's set-up hands quads to its quad
// pipeline; nobody replays the walk:
//   FramebufferSink (framebuffer_sink.h)  depth test, shading, writes: what render() draws
//   ProbeSink       (pixel_probe.cpp)     records the fragments at one sample, for inspect --pixel
//   EnvelopeSink    (envelope_sink.h)     every primitive near each sample, for verify
//
// A sink is any class with these members (the optional ones are detected at compile time):
//   template <typename Q> void sample(const Primitive& p, int column, int row, const Q* q);
//       exact coverage: sample (column, row) of the sample grid (GL rows) is covered by p under
//       the fill rule; q holds its interpolated quantities (interpolation.h), float for the
//       incremental evaluation, double for the direct one.
//   bool beginTriangle(const Primitive& p, const TriangleScan& t);                  (optional)
//       a fan triangle of p is about to be scanned; false skips it.
//   void beginPolygon(const Primitive& p);                                          (optional)
//       a native polygon is about to be scanned.
//   void polygonRow(const Primitive& p, int row, const PolygonEdge& left, const PolygonEdge& right);
//       (optional) a native polygon's sample row, with the edges that bound it.
//   void nearSample(const Primitive& p, int column, int row);                       (conservative)
//       conservative coverage (ScanContext::dilation > 0): the sample may lie within the
//       dilation radius of p (a superset: the sink decides exactly). No quantities are
//       evaluated for it: the sink evaluates what it needs from the TriangleScan or the
//       primitive's vertices.
//
// What this does not do: decide anything about a sample. Depth, shading and storage are the
// sinks' business.
#pragma once

#include <type_traits>

#include "raster/interpolation.h"
#include "raster/scanline.h"
#include "raster/setup.h"

namespace shadelab::raster {

struct ScanContext {
  SampleGrid grid;
  bool perspective = true;
  bool incremental = true;
  int attributeCount = 0;
  // 0: exact coverage (the fill rule), the sink's sample(). > 0: conservative coverage, every
  // sample within Primitive::dilation pixels of the primitive goes to the sink's nearSample()
  // (with some farther ones).
  bool conservative = false;
};

// A fan triangle as the scan converter sees it. planes is null when the triangle has no plane
// equations (zero area, which only conservative coverage draws).
struct TriangleScan {
  int fan = 0;  // which triangle of the primitive's fan (v0, v_fan+1, v_fan+2)
  const RasterVertex* v[3] = {nullptr, nullptr, nullptr};
  const PlaneEquations* planes = nullptr;
};

// One side of a native polygon's span at a sample row: the bounding edge (a, b) (indices into
// Primitive::vertices), the row's parameter t along it, and the quantities there, in double
// (direct) and in float (the incremental DDA's running values).
struct PolygonEdge {
  int a = -1, b = -1;
  double t = 0;
  double xDirect = 0;
  double qDirect[kMaxQuantities];
  float x = 0, dx = 0;
  float q[kMaxQuantities], dq[kMaxQuantities];
};

// The optional hooks, detected. A sink with nearSample() is a conservative sink: the traversal
// gives it conservative coverage only (and requires ScanContext::conservative), the others
// exact coverage only.
template <typename S>
inline constexpr bool kSinkIsConservative = requires(S& s, const Primitive& p) {
  s.nearSample(p, 0, 0);
};
template <typename S>
inline constexpr bool kSinkWantsTriangles = requires(S& s, const Primitive& p, const TriangleScan& t) {
  s.beginTriangle(p, t);
};
template <typename S>
inline constexpr bool kSinkWantsPolygons = requires(S& s, const Primitive& p) {
  s.beginPolygon(p);
};
template <typename S>
inline constexpr bool kSinkWantsPolygonRows = requires(S& s, const Primitive& p, const PolygonEdge& e) {
  s.polygonRow(p, 0, e, e);
};

}  // namespace shadelab::raster
