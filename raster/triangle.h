// Triangle scan conversion: the span walker (scanline.h) gives each sample row's covered
// columns, the triangle's plane equations (interpolation.h) give the quantities at each
// sample, evaluated directly or by the float DDA. A clipped triangle is a convex polygon; it is
// drawn as the fan (v0, vi, vi+1), each with its own planes (identical planes in exact
// arithmetic under perspective interpolation, since clipping interpolates in clip space); the
// fan's inner edges follow the fill rule like any shared edge.
//
// T-vertices: nothing special. A vertex of one triangle lying on the edge of another is
// snapped to the grid like every vertex, so it generally lies a fraction of 2^-B pixel off
// that edge: samples in the sliver between the edge and the snapped T-vertex are covered twice
// or not at all (cracks one sample wide at most), and the attributes on the two sides of the
// T-junction differ (the long edge interpolates its own end values, the split side the
// T-vertex's). The rasterizer is watertight only for meshes whose triangles share whole edges.
#pragma once

#include "raster/scanline.h"
#include "raster/setup.h"
#include "raster/shading.h"

namespace shadelab::raster {

struct ScanContext {
  SampleGrid grid;
  bool perspective = true;
  bool incremental = true;
  int attributeCount = 0;
};

// The part of primitive p (not native) that lies in sample rows [rowBegin, rowEnd).
void drawTriangleFan(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx,
                     FragmentSink& sink);

}  // namespace shadelab::raster
