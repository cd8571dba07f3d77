// Validation of the polygons extension (docs/SCENE_FORMAT.md §2.1): every polygon must be planar,
// convex and non-degenerate, so that scan-converting it whole and drawing its fan agree.
//
// Tolerances are relative to each polygon's size (its largest vertex distance from the first
// vertex), so the same shape passes or fails at any scale. The check runs in model space: an
// affine node transform preserves planarity and convexity.
#pragma once

#include <cstdint>
#include <vector>

#include "src/core/scene/gltf_json.h"
#include "src/core/scene/scene.h"

namespace shadelab::gltf {

// Throws InputError at `where` (the primitive's polygons path) naming the first bad polygon.
void validatePolygons(const std::vector<glm::dvec3>& positions,
                      const std::vector<std::uint32_t>& polygonVertices, const std::vector<Polygon>& polygons,
                      const JsonNode& where);

}  // namespace shadelab::gltf
