// Primitive setup: the perspective divide, the window mapping, snapping to the fixed-point
// grid, facing, culling and the choice of colours.
//
//  * Facing is the sign of the window-space signed area (GL 2.1 eq. 2.6) of the snapped
//    vertices, computed exactly in integers: counter-clockwise (area > 0, y up) is a front face.
//    A zero-area primitive draws nothing.
//  * Back faces are culled unless the material is doubleSided (glTF). A back face that is drawn
//    is reversed to counter-clockwise order, so the scan converter sees one orientation and the
//    fill rule is a property of the geometric edge, not of the winding.
//  * Two-sided lighting: a back face takes the back colours (lightingFace).
//  * Flat shading takes the provoking vertex's colour (Triangle::provoking; a native polygon's
//    first vertex). It is computed before clipping and before any reordering (reversal here,
//    sorting by y in the span walker), so neither can lose it: GL's flat colour belongs to the
//    primitive, not to the clipped vertices.
//
// What this does not do: polygon offset, polygon stipple, GL_CULL_FACE modes other than
// "cull back faces of single-sided materials".
#pragma once

#include <cstdint>
#include <vector>

#include "raster/clipper.h"
#include "raster/scanline.h"
#include "raster/vertex_stage.h"

namespace shadelab::raster {

struct RasterVertex {
  FixedPoint fixed;     // snapped, in fixed-point units (scanline.h)
  double x = 0, y = 0;  // the snapped position in window pixels
  double z = 0;         // window depth (z_ndc + 1) / 2
  double invW = 1;      // 1 / w_clip
  double attr[kMaxAttributes] = {};
};

// A primitive ready for scan conversion: a convex CCW polygon in window space.
struct Primitive {
  std::vector<RasterVertex> vertices;
  bool native = false;  // scan-convert whole (polygon mode native) instead of as a fan
  bool frontFacing = true;
  int mesh = -1;
  std::uint32_t primid = 0;        // global triangle index (a native polygon: its first triangle)
  glm::dvec3 flatColor{0.0};       // flat shading: the provoking vertex's colour for this facing
  int colorAttribute = -1;         // Gouraud: the attribute offset of the colour this facing uses
  int firstRow = 0, lastRow = -1;  // sample rows its y-range touches
  bool culled = false;             // a back face of a single-sided material, not drawn
  bool visible() const { return firstRow <= lastRow; }

  // Conservative set-up only (ConservativeSetup, for the envelope of envelope_sink.h):
  double dilation = 0;                 // how far (pixels) any of its vertices may move: the coverage radius
  bool fragile = false;                // moving its vertices by `dilation` may flatten or turn it over
  glm::dvec3 flatColorOtherFace{0.0};  // flat shading: the provoking colour of the other facing
};

// Set-up for conservative coverage (sink.h): every vertex may move by `radius` pixels plus
// its own `vertexRadius` (per mesh, per vertex; empty: none), so a primitive's dilation is the
// largest of its vertices'; a primitive that such moves may turn over (fragile) is kept
// whatever its facing, and one of zero area too, since a conforming implementation may draw
// either.
struct ConservativeSetup {
  double radius = 0;
  const std::vector<std::vector<float>>* vertexRadius = nullptr;
};

class PrimitiveSetup {
 public:
  // windowOffset (pixels) is added to every window position before snapping
  // (RasterOptions::windowOffset).
  PrimitiveSetup(const VertexStage& stage, const SampleGrid& grid, const Viewport& viewport,
                 glm::dvec2 windowOffset = {0.0, 0.0}, const ConservativeSetup* conservative = nullptr);

  // Triangle t of mesh `mesh` (as one of the fan triangles, not a native polygon). `cache`
  // holds the mesh's per-vertex results when its normals are per vertex (else empty).
  void triangle(std::size_t mesh, std::size_t t, std::uint32_t primid, const VertexCache& cache,
                Primitive& out, std::vector<ClipVertex>& work, std::vector<ClipVertex>& scratch) const;
  // Polygon p of mesh `mesh`, scan-converted whole.
  void polygon(std::size_t mesh, std::size_t p, std::uint32_t primid, const VertexCache& cache,
               Primitive& out, std::vector<ClipVertex>& work, std::vector<ClipVertex>& scratch) const;

  void finish(std::vector<ClipVertex>& polygon, const VertexColors& provoking, std::size_t mesh,
              Primitive& out, std::vector<ClipVertex>& scratch) const;
  // Maps every vertex of a built cache to window space (VertexCache::window), once per vertex:
  // triangle() then takes a triangle whose three vertices are inside every clip plane straight
  // from there. In parallel; each vertex is computed as a corner would be, so the results are
  // the same either way.
  void mapToWindow(VertexCache& cache) const;

  // For a traversal that scans only some bands of sample rows and watches no set-up
  // (RasterOptions::onlyRows): band b holds rows [b bandRows, (b + 1) bandRows) and is scanned
  // when scanned[b] != 0. A primitive touching no scanned band then comes out invisible, before
  // any of its attributes is read. Null (the default): every band.
  void onlyBands(const std::vector<char>* scanned, int bandRows) {
    scanned_ = scanned;
    bandRows_ = bandRows;
  }
  // Mesh `mesh`'s vertices whose attributes set-up may read (needed[v] = 1, else 0): those of
  // every triangle that needs clipping or whose sample rows touch a scanned band. `cache`
  // holds the mesh's positions mapped to window space (VertexCache::buildPositions, then
  // mapToWindow); the mesh is drawn as triangles.
  void neededVertices(std::size_t mesh, const VertexCache& cache, std::vector<unsigned char>& needed) const;

 private:
  // One vertex's window mapping from its clip coordinates (x, y, z, w).
  WindowVertex toWindow(const double* clip) const;
  // Facing, culling, the sample-range test and the colour choice of a polygon that needs no
  // clipping: vertex i is window[i] with attributes attr[i].
  void emit(int n, const WindowVertex* const* window, const double* const* attr,
            const VertexColors& provoking, std::size_t mesh, Primitive& out) const;
  // Whether every vertex is finite and inside every clip plane, so that clipPolygon would
  // return the polygon unchanged (the common case, taken without building ClipVertex copies).
  bool triviallyInside(int n, const double* const* clip) const;

  // The dilation of a primitive with these mesh vertices (conservative set-up only).
  double dilationOf(std::size_t mesh, const std::uint32_t* vertices, std::size_t n) const;

  // Whether sample rows [firstRow, lastRow] touch a scanned band (onlyBands).
  bool touchesScannedBand(int firstRow, int lastRow) const {
    if (!scanned_) return true;
    for (int b = firstRow / bandRows_; b <= lastRow / bandRows_; ++b)
      if ((*scanned_)[std::size_t(b)]) return true;
    return false;
  }
  // The same for a triangle of window vertices that needs no clipping.
  bool touchesScannedBand(const WindowVertex* const* window) const;

  const VertexStage& stage_;
  const ConservativeSetup* conservative_ = nullptr;
  const std::vector<char>* scanned_ = nullptr;
  int bandRows_ = 1;
  SampleGrid grid_;
  Viewport viewport_;
  glm::dvec2 windowOffset_;
  std::vector<ClipPlane> planes_;
};

}  // namespace shadelab::raster
