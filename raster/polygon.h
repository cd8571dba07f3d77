// Native polygon scan conversion (PolygonMode::Native): a convex polygon drawn whole, the way
// many fixed-function rasterizers of the 1990s did. On each sample row the quantities
// (interpolation.h) are interpolated along the left and the right edge bounding the span, by
// the row's position between the edge's two vertices, and then along the span, by the
// sample's position between the two edge points. For a triangle this reproduces its plane;
// for a polygon with more vertices the result is not a function of the polygon alone: it
// depends on which edges bound each row, i.e. on the polygon's orientation on screen (the
// orientation dependence of polygon interpolation: rotate a quad with values (1, 0, 1, 0) and
// its centre changes colour).
//
// Incremental: each edge's quantities and x are stepped per sample row in float from the row
// where the edge first bounds a span (set directly there), and each span's per sample.
// Direct: the two linear interpolations are evaluated in double at every sample.
//
// Coverage is the span walker's, with the same fill rule as triangles. The polygon's primid is
// its first fan triangle's.
//
// What this does not do: concave or self-intersecting polygons.
#pragma once

#include "raster/triangle.h"

namespace shadelab::raster {

// The part of native primitive p that lies in sample rows [rowBegin, rowEnd).
void drawNativePolygon(const Primitive& p, int rowBegin, int rowEnd, const ScanContext& ctx,
                       FragmentSink& sink);

}  // namespace shadelab::raster
