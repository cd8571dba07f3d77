#include "raster/clipper.h"

#include "raster/scanline.h"

namespace shadelab::raster {

std::vector<ClipPlane> clipPlanes(const Camera& camera, const Viewport& viewport) {
  std::vector<ClipPlane> planes;
  planes.push_back({{0.0, 0.0, 1.0, 1.0}});  // near
  if (camera.hasFarPlane() || camera.projection == Camera::Projection::Orthographic)
    planes.push_back({{0.0, 0.0, -1.0, 1.0}});  // far
  // x_w = (x/w + 1) W / 2 <= L  <=>  x/w <= 2L/W - 1 = g; and x_w >= W - L >= -L for x/w >= -g.
  const double limit = SampleGrid::kMaxWindowCoordinate * 0.5;
  const double gx = 2.0 * limit / viewport.width - 1.0;
  const double gy = 2.0 * limit / viewport.height - 1.0;
  planes.push_back({{-1.0, 0.0, 0.0, gx}});
  planes.push_back({{1.0, 0.0, 0.0, gx}});
  planes.push_back({{0.0, -1.0, 0.0, gy}});
  planes.push_back({{0.0, 1.0, 0.0, gy}});
  return planes;
}

namespace {
ClipVertex intersect(const ClipVertex& inside, double dIn, const ClipVertex& outside, double dOut,
                     int attributeCount) {
  const double t = dIn / (dIn - dOut);
  ClipVertex v;
  v.clip = inside.clip + t * (outside.clip - inside.clip);
  for (int i = 0; i < attributeCount; ++i)
    v.attr[i] = inside.attr[i] + t * (outside.attr[i] - inside.attr[i]);
  return v;
}
}  // namespace

bool clipPolygon(std::vector<ClipVertex>& polygon, const std::vector<ClipPlane>& planes, int attributeCount,
                 std::vector<ClipVertex>& scratch) {
  for (const ClipPlane& plane : planes) {
    bool allInside = true, allOutside = true;
    for (const ClipVertex& v : polygon) {
      const double d = glm::dot(plane.coefficients, v.clip);
      if (d >= 0.0)
        allOutside = false;
      else
        allInside = false;
    }
    if (allOutside) return false;
    if (allInside) continue;
    scratch.clear();
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
      const ClipVertex& a = polygon[i];
      const ClipVertex& b = polygon[(i + 1) % n];
      const double da = glm::dot(plane.coefficients, a.clip);
      const double db = glm::dot(plane.coefficients, b.clip);
      if (da >= 0.0) scratch.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) {
        // From the inside end, whichever end the traversal met first.
        scratch.push_back(da >= 0.0 ? intersect(a, da, b, db, attributeCount)
                                    : intersect(b, db, a, da, attributeCount));
      }
    }
    polygon.swap(scratch);
    if (polygon.size() < 3) return false;
  }
  return true;
}

}  // namespace shadelab::raster
